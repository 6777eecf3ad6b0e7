# Lighting preset: everything off (a dark-room reference: only sensor noise).
extends: ../../../scenes/leo_bench.yaml
name: no_light
lights:
  sun: {enabled: false}
  earthshine:
    panels: {below: {enabled: false}, left: {enabled: false}, right: {enabled: false}}
  colocated: {enabled: false}
