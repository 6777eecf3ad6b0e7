# Tilt sweep at 0.5 m, 25 degrees, yawed -10 degrees, the sun alone.
extends: [../../../scenes/leo_bench.yaml, ../../presets/lighting/sun_only.yaml, ../../sensors/davis346.yaml, quality.yaml]
name: bm_tilt_sweep_close_sun
seed: 107
trajectory:
  generator: tilt_sweep
  tilt_sweep: {range_m: 0.5, amplitude_deg: 25.0, cycles: 1.0, yaw_deg: -10.0, duration_s: 8.0, steps: 24}
run: {start_s: 4.0, end_s: 5.0}
