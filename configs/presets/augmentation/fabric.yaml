# Physical augmentation: the fabric panel, placed replace_mylar (scenes/leo_bench.yaml describes the panels).
# Not a scenario by itself: combine it, e.g. extends: [scenarios/default.yaml, presets/augmentation/fabric.yaml].
mockup:
  augmentation: {panel: fabric, placement: replace_mylar}
