# A hard case of the real bench (Le Gentil et al., ICRA 2025): the sun lamp's reflection on the port
# (there the RGB frames found the ellipse in 0.84 % of frames, the events in 79.8 %). As the shipped
# full_reflect.yaml, every light at the measured DAVIS346, but along a fly-around of its own at
# 0.66 m and half the speed: full_reflect.yaml's motion is in the training sets' scenario matrix.
# The window is the second in which the yaw passes -30°, where that scenario's glint whites out the
# mock-up in the APS frames.
extends: [../../../scenes/leo_bench.yaml, ../../presets/lighting/colocated_sun.yaml, ../../sensors/davis346.yaml, quality.yaml]
name: bm_hard_full_reflect
seed: 131
trajectory:
  generator: fly_around
  fly_around: {range_m: 0.66, from_deg: -38.0, to_deg: -22.0, tilt_deg: 8.0, duration_s: 3.2, steps: 8}
run: {start_s: 1.1, end_s: 2.1}
