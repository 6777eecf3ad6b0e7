# The quality leosim shipped before the converged-events quality became the `run:` defaults
# (CHANGELOG.md, 2026-12-24): 4 independent samples a pixel, one light picked by power, frames paced
# at 100-400 a second by the predicted log change, each APS exposure rendered at its start and end.
# Its Monte Carlo noise becomes events (against a 256-spp render, 0.73 per-pixel count correlation
# on the full-reflect window; docs/render-quality.md), and the paced frames make it no faster a
# simulated second than the default. For reproducing earlier results, and the base of the tests'
# short runs, which set their own samples and rates on top. It sets every key whose default changed.
# Use: extends: [your_scenario.yaml, .../configs/presets/quality/legacy_4spp.yaml]
run:
  sampler: independent
  light_sampling: power
  diffuse_filter_radius_px: 0
  diffuse_filter_path_share: 1.0
  adaptive_sampling:
    enabled: false
    max_samples_per_pixel: 64
  time_sampling: adaptive
  render_rate_hz: 200
  min_rate_hz: 100
  max_rate_hz: 400
  max_log_change: 0.1
  samples_per_pixel: 4
sensor:
  aps:
    sub_frames_per_exposure: 1
