# Training data for the ring filter on converged frames (issue 17): the sequences of default.yaml,
# each rendered at configs/presets/quality/converged_events.yaml's quality and frame rate instead of
# 2 samples per pixel at 100 frames/s: 1,409 windows from the 52 simulated seconds, 77 minutes on 2
# cores; `leosim dataset` resumes where it stopped, sequence by sequence, and `--shard K/N` splits
# it over machines.
dataset:
  events_per_window: 20000
  label_thickness_px: 3
  sequences:
    - {name: approach_colocated_sun_0, scenario: ../scenarios/matrix/approach__colocated_sun.yaml, start_s: 0, end_s: 2,
       time_sampling: fixed, render_rate_hz: 40, sampler: sobol, light_sampling: estimated, diffuse_filter_radius_px: 8, diffuse_filter_path_share: 0.25, adaptive_sampling: {enabled: true, min_samples_per_pixel: 4, max_samples_per_pixel: 32, target_log_error: 0.05}}
    - {name: approach_sun_only_2, scenario: ../scenarios/matrix/approach__sun_only.yaml, start_s: 2, end_s: 4,
       time_sampling: fixed, render_rate_hz: 40, sampler: sobol, light_sampling: estimated, diffuse_filter_radius_px: 8, diffuse_filter_path_share: 0.25, adaptive_sampling: {enabled: true, min_samples_per_pixel: 4, max_samples_per_pixel: 32, target_log_error: 0.05}}
    - {name: approach_colocated_only_4, scenario: ../scenarios/matrix/approach__colocated_only.yaml, start_s: 4, end_s: 6,
       time_sampling: fixed, render_rate_hz: 40, sampler: sobol, light_sampling: estimated, diffuse_filter_radius_px: 8, diffuse_filter_path_share: 0.25, adaptive_sampling: {enabled: true, min_samples_per_pixel: 4, max_samples_per_pixel: 32, target_log_error: 0.05}}
    - {name: approach_colocated_earthshine_7, scenario: ../scenarios/matrix/approach__colocated_earthshine.yaml, start_s: 7, end_s: 9,
       time_sampling: fixed, render_rate_hz: 40, sampler: sobol, light_sampling: estimated, diffuse_filter_radius_px: 8, diffuse_filter_path_share: 0.25, adaptive_sampling: {enabled: true, min_samples_per_pixel: 4, max_samples_per_pixel: 32, target_log_error: 0.05}}
    - {name: fly_around_sun_only_0, scenario: ../scenarios/matrix/fly_around__sun_only.yaml, start_s: 0, end_s: 2,
       time_sampling: fixed, render_rate_hz: 40, sampler: sobol, light_sampling: estimated, diffuse_filter_radius_px: 8, diffuse_filter_path_share: 0.25, adaptive_sampling: {enabled: true, min_samples_per_pixel: 4, max_samples_per_pixel: 32, target_log_error: 0.05}}
    - {name: fly_around_colocated_sun_2.5, scenario: ../scenarios/matrix/fly_around__colocated_sun.yaml, start_s: 2.5, end_s: 4.5,
       time_sampling: fixed, render_rate_hz: 40, sampler: sobol, light_sampling: estimated, diffuse_filter_radius_px: 8, diffuse_filter_path_share: 0.25, adaptive_sampling: {enabled: true, min_samples_per_pixel: 4, max_samples_per_pixel: 32, target_log_error: 0.05}}
    - {name: fly_around_colocated_only_5, scenario: ../scenarios/matrix/fly_around__colocated_only.yaml, start_s: 5, end_s: 7,
       time_sampling: fixed, render_rate_hz: 40, sampler: sobol, light_sampling: estimated, diffuse_filter_radius_px: 8, diffuse_filter_path_share: 0.25, adaptive_sampling: {enabled: true, min_samples_per_pixel: 4, max_samples_per_pixel: 32, target_log_error: 0.05}}
    - {name: fly_around_colocated_earthshine_7.5, scenario: ../scenarios/matrix/fly_around__colocated_earthshine.yaml, start_s: 7.5, end_s: 9.5,
       time_sampling: fixed, render_rate_hz: 40, sampler: sobol, light_sampling: estimated, diffuse_filter_radius_px: 8, diffuse_filter_path_share: 0.25, adaptive_sampling: {enabled: true, min_samples_per_pixel: 4, max_samples_per_pixel: 32, target_log_error: 0.05}}
    - {name: tilt_sweep_colocated_earthshine_0, scenario: ../scenarios/matrix/tilt_sweep__colocated_earthshine.yaml, start_s: 0, end_s: 2,
       time_sampling: fixed, render_rate_hz: 40, sampler: sobol, light_sampling: estimated, diffuse_filter_radius_px: 8, diffuse_filter_path_share: 0.25, adaptive_sampling: {enabled: true, min_samples_per_pixel: 4, max_samples_per_pixel: 32, target_log_error: 0.05}}
    - {name: tilt_sweep_colocated_sun_2, scenario: ../scenarios/matrix/tilt_sweep__colocated_sun.yaml, start_s: 2, end_s: 4,
       time_sampling: fixed, render_rate_hz: 40, sampler: sobol, light_sampling: estimated, diffuse_filter_radius_px: 8, diffuse_filter_path_share: 0.25, adaptive_sampling: {enabled: true, min_samples_per_pixel: 4, max_samples_per_pixel: 32, target_log_error: 0.05}}
    - {name: tilt_sweep_sun_only_4, scenario: ../scenarios/matrix/tilt_sweep__sun_only.yaml, start_s: 4, end_s: 6,
       time_sampling: fixed, render_rate_hz: 40, sampler: sobol, light_sampling: estimated, diffuse_filter_radius_px: 8, diffuse_filter_path_share: 0.25, adaptive_sampling: {enabled: true, min_samples_per_pixel: 4, max_samples_per_pixel: 32, target_log_error: 0.05}}
    - {name: tilt_sweep_colocated_only_6, scenario: ../scenarios/matrix/tilt_sweep__colocated_only.yaml, start_s: 6, end_s: 8,
       time_sampling: fixed, render_rate_hz: 40, sampler: sobol, light_sampling: estimated, diffuse_filter_radius_px: 8, diffuse_filter_path_share: 0.25, adaptive_sampling: {enabled: true, min_samples_per_pixel: 4, max_samples_per_pixel: 32, target_log_error: 0.05}}
    - {name: random_smooth_colocated_only_0, scenario: ../scenarios/matrix/random_smooth__colocated_only.yaml, start_s: 0, end_s: 2,
       time_sampling: fixed, render_rate_hz: 40, sampler: sobol, light_sampling: estimated, diffuse_filter_radius_px: 8, diffuse_filter_path_share: 0.25, adaptive_sampling: {enabled: true, min_samples_per_pixel: 4, max_samples_per_pixel: 32, target_log_error: 0.05}}
    - {name: random_smooth_colocated_sun_3, scenario: ../scenarios/matrix/random_smooth__colocated_sun.yaml, start_s: 3, end_s: 5,
       time_sampling: fixed, render_rate_hz: 40, sampler: sobol, light_sampling: estimated, diffuse_filter_radius_px: 8, diffuse_filter_path_share: 0.25, adaptive_sampling: {enabled: true, min_samples_per_pixel: 4, max_samples_per_pixel: 32, target_log_error: 0.05}}
    - {name: random_smooth_colocated_earthshine_6, scenario: ../scenarios/matrix/random_smooth__colocated_earthshine.yaml, start_s: 6, end_s: 8,
       time_sampling: fixed, render_rate_hz: 40, sampler: sobol, light_sampling: estimated, diffuse_filter_radius_px: 8, diffuse_filter_path_share: 0.25, adaptive_sampling: {enabled: true, min_samples_per_pixel: 4, max_samples_per_pixel: 32, target_log_error: 0.05}}
    - {name: full_reflect_colocated_sun_2, scenario: ../scenarios/matrix/full_reflect__colocated_sun.yaml, start_s: 2, end_s: 4,
       time_sampling: fixed, render_rate_hz: 40, sampler: sobol, light_sampling: estimated, diffuse_filter_radius_px: 8, diffuse_filter_path_share: 0.25, adaptive_sampling: {enabled: true, min_samples_per_pixel: 4, max_samples_per_pixel: 32, target_log_error: 0.05}}
    - {name: full_reflect_sun_only_4, scenario: ../scenarios/matrix/full_reflect__sun_only.yaml, start_s: 4, end_s: 6,
       time_sampling: fixed, render_rate_hz: 40, sampler: sobol, light_sampling: estimated, diffuse_filter_radius_px: 8, diffuse_filter_path_share: 0.25, adaptive_sampling: {enabled: true, min_samples_per_pixel: 4, max_samples_per_pixel: 32, target_log_error: 0.05}}
    - {name: full_reflect_colocated_earthshine_5, scenario: ../scenarios/matrix/full_reflect__colocated_earthshine.yaml, start_s: 5, end_s: 7,
       time_sampling: fixed, render_rate_hz: 40, sampler: sobol, light_sampling: estimated, diffuse_filter_radius_px: 8, diffuse_filter_path_share: 0.25, adaptive_sampling: {enabled: true, min_samples_per_pixel: 4, max_samples_per_pixel: 32, target_log_error: 0.05}}
    - {name: approach_colocated_sun_checker_1, scenario: ../scenarios/matrix/approach__colocated_sun.yaml, start_s: 1, end_s: 3, augmentation: printed_checker,
       time_sampling: fixed, render_rate_hz: 40, sampler: sobol, light_sampling: estimated, diffuse_filter_radius_px: 8, diffuse_filter_path_share: 0.25, adaptive_sampling: {enabled: true, min_samples_per_pixel: 4, max_samples_per_pixel: 32, target_log_error: 0.05}}
    - {name: fly_around_colocated_sun_gold_foil_1, scenario: ../scenarios/matrix/fly_around__colocated_sun.yaml, start_s: 1, end_s: 3, augmentation: gold_foil, augmentation_placement: replace_mylar,
       time_sampling: fixed, render_rate_hz: 40, sampler: sobol, light_sampling: estimated, diffuse_filter_radius_px: 8, diffuse_filter_path_share: 0.25, adaptive_sampling: {enabled: true, min_samples_per_pixel: 4, max_samples_per_pixel: 32, target_log_error: 0.05}}
    - {name: tilt_sweep_colocated_earthshine_kapton_3, scenario: ../scenarios/matrix/tilt_sweep__colocated_earthshine.yaml, start_s: 3, end_s: 5, augmentation: kapton_tape,
       time_sampling: fixed, render_rate_hz: 40, sampler: sobol, light_sampling: estimated, diffuse_filter_radius_px: 8, diffuse_filter_path_share: 0.25, adaptive_sampling: {enabled: true, min_samples_per_pixel: 4, max_samples_per_pixel: 32, target_log_error: 0.05}}
    - {name: random_smooth_sun_only_fabric_1, scenario: ../scenarios/matrix/random_smooth__sun_only.yaml, start_s: 1, end_s: 3, augmentation: fabric, augmentation_placement: replace_mylar,
       time_sampling: fixed, render_rate_hz: 40, sampler: sobol, light_sampling: estimated, diffuse_filter_radius_px: 8, diffuse_filter_path_share: 0.25, adaptive_sampling: {enabled: true, min_samples_per_pixel: 4, max_samples_per_pixel: 32, target_log_error: 0.05}}
    - {name: full_reflect_colocated_sun_noise_0, scenario: ../scenarios/matrix/full_reflect__colocated_sun.yaml, start_s: 0, end_s: 2, augmentation: noise,
       time_sampling: fixed, render_rate_hz: 40, sampler: sobol, light_sampling: estimated, diffuse_filter_radius_px: 8, diffuse_filter_path_share: 0.25, adaptive_sampling: {enabled: true, min_samples_per_pixel: 4, max_samples_per_pixel: 32, target_log_error: 0.05}}
    - {name: approach_colocated_earthshine_paint_3, scenario: ../scenarios/matrix/approach__colocated_earthshine.yaml, start_s: 3, end_s: 5, augmentation: white_paint,
       time_sampling: fixed, render_rate_hz: 40, sampler: sobol, light_sampling: estimated, diffuse_filter_radius_px: 8, diffuse_filter_path_share: 0.25, adaptive_sampling: {enabled: true, min_samples_per_pixel: 4, max_samples_per_pixel: 32, target_log_error: 0.05}}
    - {name: fly_around_colocated_sun_no_port_4, scenario: ../scenarios/matrix/fly_around__colocated_sun.yaml, start_s: 4, end_s: 6, port: false,
       time_sampling: fixed, render_rate_hz: 40, sampler: sobol, light_sampling: estimated, diffuse_filter_radius_px: 8, diffuse_filter_path_share: 0.25, adaptive_sampling: {enabled: true, min_samples_per_pixel: 4, max_samples_per_pixel: 32, target_log_error: 0.05}}
    - {name: tilt_sweep_sun_only_no_port_1, scenario: ../scenarios/matrix/tilt_sweep__sun_only.yaml, start_s: 1, end_s: 3, port: false,
       time_sampling: fixed, render_rate_hz: 40, sampler: sobol, light_sampling: estimated, diffuse_filter_radius_px: 8, diffuse_filter_path_share: 0.25, adaptive_sampling: {enabled: true, min_samples_per_pixel: 4, max_samples_per_pixel: 32, target_log_error: 0.05}}
