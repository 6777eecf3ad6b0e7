# Tilt sweep at 0.7 m, 30 degrees, yawed 12 degrees, one and a half cycles.
extends: [../../../scenes/leo_bench.yaml, ../../presets/lighting/colocated_earthshine.yaml, ../../sensors/davis346.yaml, quality.yaml]
name: bm_tilt_sweep_yawed
seed: 106
trajectory:
  generator: tilt_sweep
  tilt_sweep: {range_m: 0.7, amplitude_deg: 30.0, cycles: 1.5, yaw_deg: 12.0, duration_s: 9.0, steps: 24}
run: {start_s: 1.5, end_s: 2.5}
