# Training data for the default ring-filter model (assets/models/ring_filter.pt): every shipped motion
# under the lighting presets, rendered at 100 frames/s with 2 samples per pixel.
dataset:
  events_per_window: 20000
  label_thickness_px: 3
  sequences:
    - {name: approach_sun, scenario: ../scenarios/default.yaml, start_s: 0.0, end_s: 2.5, render_rate_hz: 100, samples_per_pixel: 2}
    - {name: approach_late, scenario: ../scenarios/default.yaml, start_s: 4.0, end_s: 6.5, render_rate_hz: 100, samples_per_pixel: 2}
    - {name: fly_around, scenario: ../scenarios/fly_around.yaml, start_s: 1.0, end_s: 3.5, render_rate_hz: 100, samples_per_pixel: 2}
    - {name: tilt_sweep, scenario: ../scenarios/tilt_sweep.yaml, start_s: 1.0, end_s: 3.5, render_rate_hz: 100, samples_per_pixel: 2}
    - {name: random_smooth, scenario: ../scenarios/random_smooth.yaml, start_s: 0.0, end_s: 2.5, render_rate_hz: 100, samples_per_pixel: 2}
