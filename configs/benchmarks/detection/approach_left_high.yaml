# Approach from the left and above, 0.95 m to 0.5 m, full lighting.
extends: [../../../scenes/leo_bench.yaml, ../../presets/lighting/colocated_sun.yaml, ../../sensors/davis346.yaml, quality.yaml]
name: bm_approach_left_high
seed: 101
trajectory:
  generator: approach
  approach: {from_range_m: 0.95, to_range_m: 0.5, duration_s: 9.0, yaw_deg: -20.0, tilt_deg: 12.0, steps: 12}
run: {start_s: 1.0, end_s: 2.0}
