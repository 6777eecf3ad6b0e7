# Lighting preset: only the light beside the camera.
extends: ../../../scenes/leo_bench.yaml
name: colocated_only
lights:
  sun: {enabled: false}
  earthshine:
    panels: {below: {enabled: false}, left: {enabled: false}, right: {enabled: false}}
  colocated: {enabled: true}
