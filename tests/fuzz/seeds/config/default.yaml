# What the README runs: an oblique approach from 1.0 m to 0.45 m under full sun, Earthshine and the
# light beside the camera.
extends: [../../scenes/leo_bench.yaml, ../presets/lighting/colocated_sun.yaml, ../sensors/davis346.yaml]
name: default
seed: 1
trajectory:
  generator: approach
  approach: {from_range_m: 1.0, to_range_m: 0.45, duration_s: 8.0, yaw_deg: 15.0, tilt_deg: 10.0, steps: 12}
run:                 # the first 1.5 s of the approach at 4 samples per pixel
  start_s: 0.0
  end_s: 1.5
  time_sampling: adaptive   # render when the predicted log change reaches max_log_change (ESIM)
  min_rate_hz: 100
  max_rate_hz: 400
  max_log_change: 0.1
  samples_per_pixel: 4
  max_depth: 4
detect:              # the committed model (assets/models/README.md says how it was made)
  model: ../../assets/models/ring_filter.pt
  events_per_window: 20000
