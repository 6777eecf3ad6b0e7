# Physical augmentation: the gold_foil panel, placed replace_mylar (scenes/leo_bench.yaml describes the panels).
# Not a scenario by itself: combine it, e.g. extends: [scenarios/default.yaml, presets/augmentation/gold_foil.yaml].
mockup:
  augmentation: {panel: gold_foil, placement: replace_mylar}
