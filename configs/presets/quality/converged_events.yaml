# Render quality whose events match a 256-spp render's on the default window (README, "Render
# quality"): Owen-scrambled Sobol' samples, one shadow ray a diffuse vertex to the lamp that lights
# it, the walls' light from the foil and the panels averaged over 8 px of the same wall (a quarter
# of those samples traced past the wall), and 4 to 32 samples a pixel by the error of what is not
# averaged. About 11 samples a pixel on the default window, most of them on the foil.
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
