# What the first ring filter (v1, 9ec638e, replaced in 777a483; see assets/models/README.md) was trained on
# (fixed-rate sampling, DVS of that time).
# The shipped motions
# under full sun, Earthshine and the light beside the camera, rendered at 100 frames/s with 2 samples
# per pixel, cut into windows of 20,000 events.
dataset:
  events_per_window: 20000
  label_thickness_px: 3
  sequences:
    - {name: approach_sun, scenario: ../scenarios/default.yaml, start_s: 0.0, end_s: 2.5, time_sampling: fixed, render_rate_hz: 100, samples_per_pixel: 2}
    - {name: approach_mid, scenario: ../scenarios/default.yaml, start_s: 2.5, end_s: 4.0, time_sampling: fixed, render_rate_hz: 100, samples_per_pixel: 2}
    - {name: approach_late, scenario: ../scenarios/default.yaml, start_s: 4.0, end_s: 6.5, time_sampling: fixed, render_rate_hz: 100, samples_per_pixel: 2}
    - {name: fly_around, scenario: ../scenarios/fly_around.yaml, start_s: 1.0, end_s: 3.5, time_sampling: fixed, render_rate_hz: 100, samples_per_pixel: 2}
    - {name: fly_around_late, scenario: ../scenarios/fly_around.yaml, start_s: 5.0, end_s: 7.5, time_sampling: fixed, render_rate_hz: 100, samples_per_pixel: 2}
    - {name: tilt_sweep, scenario: ../scenarios/tilt_sweep.yaml, start_s: 1.0, end_s: 3.5, time_sampling: fixed, render_rate_hz: 100, samples_per_pixel: 2}
    - {name: tilt_sweep_late, scenario: ../scenarios/tilt_sweep.yaml, start_s: 4.5, end_s: 7.0, time_sampling: fixed, render_rate_hz: 100, samples_per_pixel: 2}
    - {name: random_smooth, scenario: ../scenarios/random_smooth.yaml, start_s: 0.0, end_s: 2.5, time_sampling: fixed, render_rate_hz: 100, samples_per_pixel: 2}
    - {name: random_smooth_late, scenario: ../scenarios/random_smooth.yaml, start_s: 6.0, end_s: 8.5, time_sampling: fixed, render_rate_hz: 100, samples_per_pixel: 2}
