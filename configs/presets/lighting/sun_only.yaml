# Lighting preset: the sun alone, deep shadows.
extends: ../../../scenes/leo_bench.yaml
name: sun_only
lights:
  sun: {enabled: true}
  earthshine:
    panels: {below: {enabled: false}, left: {enabled: false}, right: {enabled: false}}
  colocated: {enabled: false}
