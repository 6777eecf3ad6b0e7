# Render quality whose events match a 256-spp render's (docs/render-quality.md): Owen-scrambled
# Sobol' samples, one shadow ray a diffuse vertex to the lamp that lights it, the walls' light from
# the foil and the panels averaged over 8 px of the same wall (a quarter of those samples traced past
# the wall), and 4 to 32 samples a pixel by the error of what is not averaged. About 11 samples a
# pixel on the default window, most of them on the foil.
# Frames at 40 a second: the events' counts, polarities and 10 ms timing on the default and
# fly-around windows are those of 400 frames a second (linear log interpolation between frames is
# exact for a pixel whose brightness changes one way). The APS holds each exposure's start (0.5 ms
# exposures, shorter than anything on the bench moves a pixel in), which falls on every other frame.
# These are the `run:` keys' defaults (CHANGELOG.md, 2026-12-24): a scenario renders at this quality
# without the preset. Extending it last still brings them back over a file that set others.
# Use: extends: [your_scenario.yaml, .../configs/presets/quality/converged_events.yaml]
run:
  sampler: sobol
  light_sampling: estimated
  diffuse_filter_radius_px: 8
  diffuse_filter_path_share: 0.25
  adaptive_sampling:
    enabled: true
    min_samples_per_pixel: 4
    max_samples_per_pixel: 32
    target_log_error: 0.05
  time_sampling: fixed
  render_rate_hz: 40
sensor:
  aps:
    sub_frames_per_exposure: 0
