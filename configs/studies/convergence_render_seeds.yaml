# How much of a scenario's events is render noise: the scenario's own quality rendered with two
# render seeds, each sensed by the same DVS (the sensor's seed is the scenario's either way), and
# compared pixel by pixel. A converged render gives the same events whatever its seed.
#   leosim study convergence SCENARIO --out DIR --qualities configs/studies/convergence_render_seeds.yaml \
#     --own-time-sampling --rate-hz 40
reference: {name: render_seed_2, render_seed: 2}
qualities:
  render_seed_1: {render_seed: 1}
