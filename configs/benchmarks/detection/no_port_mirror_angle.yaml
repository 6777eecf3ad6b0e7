# Negative: a port-less mock-up turning through the sun's mirror angle (glints everywhere).
extends: [../../../scenes/leo_bench.yaml, ../../presets/lighting/colocated_sun.yaml, ../../sensors/davis346.yaml, quality.yaml]
name: bm_no_port_mirror_angle
seed: 120
trajectory:
  generator: fly_around
  fly_around: {range_m: 0.6, from_deg: 18.0, to_deg: 42.0, tilt_deg: 8.0, duration_s: 6.0, steps: 16}
mockup: {port: {present: false}}
run: {start_s: 2.5, end_s: 3.5}
