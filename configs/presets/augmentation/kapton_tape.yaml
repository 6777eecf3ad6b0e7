# Physical augmentation: the kapton_tape panel, placed around_port (scenes/leo_bench.yaml describes the panels).
# Not a scenario by itself: combine it, e.g. extends: [scenarios/default.yaml, presets/augmentation/kapton_tape.yaml].
mockup:
  augmentation: {panel: kapton_tape, placement: around_port}
