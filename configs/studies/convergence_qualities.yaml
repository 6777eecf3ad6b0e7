# The render qualities the README's "Render quality" table compares (leosim study convergence
# configs/scenarios/default.yaml --out DIR --qualities configs/studies/convergence_qualities.yaml).
qualities:
  scenario: {}
  spp16: {samples_per_pixel: 16}
  spp4_sobol: {samples_per_pixel: 4, sampler: sobol}
  spp4_all: {samples_per_pixel: 4, light_sampling: all}
  spp4_sobol_all: {samples_per_pixel: 4, sampler: sobol, light_sampling: all}
  spp4_sobol_first: {samples_per_pixel: 4, sampler: sobol, light_sampling: all_at_first_vertex}
  spp2_sobol_all: {samples_per_pixel: 2, sampler: sobol, light_sampling: all}
  adapt_first_4_32: {sampler: sobol, light_sampling: all_at_first_vertex, adaptive_sampling: {min_samples_per_pixel: 4, max_samples_per_pixel: 32, target_log_error: 0.05}}
