# Far range, 0.98 m to 0.8 m, Earthshine and the light beside the camera.
extends: [../../../scenes/leo_bench.yaml, ../../presets/lighting/colocated_earthshine.yaml, ../../sensors/davis346.yaml, quality.yaml]
name: bm_approach_far_earthshine
seed: 103
trajectory:
  generator: approach
  approach: {from_range_m: 0.98, to_range_m: 0.8, duration_s: 6.0, yaw_deg: 15.0, tilt_deg: 14.0, steps: 12}
run: {start_s: 0.5, end_s: 1.5}
