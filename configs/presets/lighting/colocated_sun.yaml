# Lighting preset: full sun, Earthshine and the light beside the camera (ICRA 2025 hardest set).
extends: ../../../scenes/leo_bench.yaml
name: colocated_sun
lights:
  sun: {enabled: true}
  earthshine:
    panels: {below: {enabled: true}, left: {enabled: true}, right: {enabled: true}}
  colocated: {enabled: true}
