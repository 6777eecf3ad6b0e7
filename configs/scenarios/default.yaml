# What the README runs: an oblique approach from 1.0 m to 0.45 m under full sun, Earthshine and the
# light beside the camera, at the converged-events quality (its events are a 256-spp render's;
# docs/render-quality.md). For the 4-spp quality shipped before, extend
# ../presets/quality/legacy_4spp.yaml last.
extends: [../../scenes/leo_bench.yaml, ../presets/lighting/colocated_sun.yaml, ../sensors/davis346.yaml, ../presets/quality/converged_events.yaml]
name: default
seed: 1
trajectory:
  generator: approach
  approach: {from_range_m: 1.0, to_range_m: 0.45, duration_s: 8.0, yaw_deg: 15.0, tilt_deg: 10.0, steps: 12}
run:                 # the first 1.5 s of the approach
  start_s: 0.0
  end_s: 1.5
  max_depth: 4
detect:              # the committed model (assets/models/README.md says how it was made)
  model: ../../assets/models/ring_filter.pt
  events_per_window: 20000
