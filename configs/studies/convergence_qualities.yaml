# The render qualities docs/render-quality.md's first table compares (leosim study convergence
# configs/scenarios/default.yaml --out DIR --qualities configs/studies/convergence_qualities.yaml).
# Its figures were measured against 256 spp with lights picked by power (the study's
# default reference now sends a shadow ray to every light, which converges the ring's light).
reference: {name: reference_spp256, samples_per_pixel: 256, sampler: independent, light_sampling: power}
qualities:
  scenario: {}
  spp16: {samples_per_pixel: 16}
  spp4_sobol: {samples_per_pixel: 4, sampler: sobol}
  spp4_all: {samples_per_pixel: 4, light_sampling: all}
  spp4_sobol_all: {samples_per_pixel: 4, sampler: sobol, light_sampling: all}
  spp4_sobol_first: {samples_per_pixel: 4, sampler: sobol, light_sampling: all_at_first_vertex}
  spp2_sobol_all: {samples_per_pixel: 2, sampler: sobol, light_sampling: all}
  adapt_first_4_32: {sampler: sobol, light_sampling: all_at_first_vertex, adaptive_sampling: {min_samples_per_pixel: 4, max_samples_per_pixel: 32, target_log_error: 0.05}}
