# What every held-out benchmark scenario shares: the default run's render quality and time sampling,
# and its detection settings. Not a scenario by itself; each scenario here extends it last. The suite
# (suite.yaml) names the model, so a new model is scored on the same events.
run:
  time_sampling: adaptive
  min_rate_hz: 100
  max_rate_hz: 400
  max_log_change: 0.1
  samples_per_pixel: 4
  max_depth: 4
detect:
  events_per_window: 20000
