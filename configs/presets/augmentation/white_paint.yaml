# Physical augmentation: the white_paint panel, placed around_port (scenes/leo_bench.yaml describes the panels).
# Not a scenario by itself: combine it, e.g. extends: [scenarios/default.yaml, presets/augmentation/white_paint.yaml].
mockup:
  augmentation: {panel: white_paint, placement: around_port}
