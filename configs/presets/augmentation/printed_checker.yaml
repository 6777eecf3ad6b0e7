# Physical augmentation: the printed_checker panel, placed around_port (scenes/leo_bench.yaml describes the panels).
# Not a scenario by itself: combine it, e.g. extends: [scenarios/default.yaml, presets/augmentation/printed_checker.yaml].
mockup:
  augmentation: {panel: printed_checker, placement: around_port}
