# What every held-out benchmark scenario shares: the default run's render quality and time sampling
# (the converged-events preset), and its detection settings. Not a scenario by itself; each scenario
# here extends it last. The suite (suite.yaml) names the model, so a new model is scored on the same
# events.
extends: [../../presets/quality/converged_events.yaml]
detect:
  events_per_window: 20000
