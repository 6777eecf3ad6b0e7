# Approach along the camera axis from 1.0 m to 0.45 m, slightly oblique.
extends: ../../scenes/leo_bench.yaml
name: approach
trajectory:
  generator: approach
  approach: {from_range_m: 1.0, to_range_m: 0.45, duration_s: 10.0, yaw_deg: 15.0, tilt_deg: 10.0, steps: 12}
