# Physical augmentation: the noise panel, placed around_port (scenes/leo_bench.yaml describes the panels).
# Not a scenario by itself: combine it, e.g. extends: [scenarios/default.yaml, presets/augmentation/noise.yaml].
mockup:
  augmentation: {panel: noise, placement: around_port}
