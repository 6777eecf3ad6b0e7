# Lighting preset: the light beside the camera and the Earthshine panels.
extends: ../../../scenes/leo_bench.yaml
name: colocated_earthshine
lights:
  sun: {enabled: false}
  earthshine:
    panels: {below: {enabled: true}, left: {enabled: true}, right: {enabled: true}}
  colocated: {enabled: true}
