# The render rates docs/render-quality.md's "Fewer frames" table compares, at converged_events.yaml's render
# quality, each against the study's 400 frames/s reference:
#   leosim study convergence configs/scenarios/default.yaml --out DIR --own-time-sampling \
#     --qualities configs/studies/convergence_rates.yaml
# (fly-around: the same; full reflect: --start-s 6.9 --end-s 7.1, where the sun's glint crosses the
# face). `scenario` is the scenario's own quality and pace.
qualities:
  scenario: {}
  preset: {sampler: sobol, light_sampling: estimated, diffuse_filter_radius_px: 8, diffuse_filter_path_share: 0.25, time_sampling: fixed, render_rate_hz: 400,
           adaptive_sampling: {enabled: true, min_samples_per_pixel: 4, max_samples_per_pixel: 32, target_log_error: 0.05}}
  preset_100hz: {sampler: sobol, light_sampling: estimated, diffuse_filter_radius_px: 8, diffuse_filter_path_share: 0.25, time_sampling: fixed, render_rate_hz: 100,
                 adaptive_sampling: {enabled: true, min_samples_per_pixel: 4, max_samples_per_pixel: 32, target_log_error: 0.05}}
  preset_40hz: {sampler: sobol, light_sampling: estimated, diffuse_filter_radius_px: 8, diffuse_filter_path_share: 0.25, time_sampling: fixed, render_rate_hz: 40,
                adaptive_sampling: {enabled: true, min_samples_per_pixel: 4, max_samples_per_pixel: 32, target_log_error: 0.05}}
  preset_20hz: {sampler: sobol, light_sampling: estimated, diffuse_filter_radius_px: 8, diffuse_filter_path_share: 0.25, time_sampling: fixed, render_rate_hz: 20,
                adaptive_sampling: {enabled: true, min_samples_per_pixel: 4, max_samples_per_pixel: 32, target_log_error: 0.05}}
  preset_paced: {sampler: sobol, light_sampling: estimated, diffuse_filter_radius_px: 8, diffuse_filter_path_share: 0.25, time_sampling: adaptive,
                 min_rate_hz: 100, max_rate_hz: 400,
                 adaptive_sampling: {enabled: true, min_samples_per_pixel: 4, max_samples_per_pixel: 32, target_log_error: 0.05}}
