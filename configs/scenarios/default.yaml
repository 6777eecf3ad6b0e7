# What the README runs: an oblique approach from 1.0 m to 0.45 m under full sun, Earthshine and the
# light beside the camera.
extends: [../../scenes/leo_bench.yaml, ../presets/lighting/colocated_sun.yaml]
name: default
seed: 1
trajectory:
  generator: approach
  approach: {from_range_m: 1.0, to_range_m: 0.45, duration_s: 8.0, yaw_deg: 15.0, tilt_deg: 10.0, steps: 12}
