# The default approach with a mock-up that has no docking port: every event window is a negative, so
# the run's detection.false_positive_rate says how often the detector sees a ring that is not there.
extends: default.yaml
name: no_port
mockup:
  port:
    present: false
