# The seed paper's larger event window: 35,000 events per detection instead of 20,000. Extend it
# after a scenario: extends: [../../scenarios/default.yaml, ../presets/detection/window_35k.yaml]
detect:
  window: events
  events_per_window: 35000
