# Negative: gold foil without the port, tilt sweep under the sun.
extends: [../../../scenes/leo_bench.yaml, ../../presets/lighting/sun_only.yaml, ../../sensors/davis346.yaml, ../../presets/augmentation/gold_foil.yaml, quality.yaml]
name: bm_no_port_gold_foil
seed: 121
trajectory:
  generator: tilt_sweep
  tilt_sweep: {range_m: 0.55, amplitude_deg: 30.0, cycles: 1.0, yaw_deg: -15.0, duration_s: 8.0, steps: 24}
mockup: {port: {present: false}}
run: {start_s: 1.0, end_s: 2.0}
