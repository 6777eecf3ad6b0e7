# The sun's glint crosses the port: the mock-up turns about the vertical through the angle at which
# its face mirrors the sun lamp into the camera. With the sun towards [-0.5, 0.85, 0.25] and the
# camera looking along +x, the mirror normal bisects the two directions: about 30° of yaw and 8° of
# tilt. The sweep passes ±30° slowly, so the APS frames white out while the events keep the ring.
extends: ../../scenes/leo_bench.yaml
name: full_reflect
trajectory:
  generator: fly_around
  fly_around: {range_m: 0.6, from_deg: -40.0, to_deg: 40.0, tilt_deg: 8.0, duration_s: 8.0, steps: 16}
