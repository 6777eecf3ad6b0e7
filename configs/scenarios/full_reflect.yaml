# The sun's glint crosses the port: the mock-up turns about the vertical through the angle at which
# its face mirrors the sun lamp into the camera. With the sun towards [-0.5, 0.85, 0.25] and the
# camera looking along +x, the mirror normal bisects the two directions: about 30° of yaw and 8° of
# tilt. The sweep passes ±30° slowly, so the APS frames white out while the events keep the ring.
# A hard case of the real bench (Le Gentil et al., ICRA 2025): the RGB frames found the ellipse in
# 0.84 % of frames, the events in 79.8 %. Under every light, at the measured DAVIS346; the scenario
# matrix (matrix/full_reflect__*.yaml) puts this motion under each lighting preset instead.
extends: [../../scenes/leo_bench.yaml, ../presets/lighting/colocated_sun.yaml, ../sensors/davis346.yaml]
name: full_reflect
trajectory:
  generator: fly_around
  fly_around: {range_m: 0.6, from_deg: -40.0, to_deg: 40.0, tilt_deg: 8.0, duration_s: 8.0, steps: 16}
detect:
  model: ../../assets/models/ring_filter.pt
