# The chaser orbits the port at 0.6 m: the ring turns from -45° to +45° about the vertical.
extends: ../../scenes/leo_bench.yaml
name: fly_around
trajectory:
  generator: fly_around
  fly_around: {range_m: 0.6, from_deg: -45.0, to_deg: 45.0, tilt_deg: 5.0, duration_s: 10.0, steps: 16}
