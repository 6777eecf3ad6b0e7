# Fly-around at 0.75 m, -50 to 30 degrees, tilted down.
extends: [../../../scenes/leo_bench.yaml, ../../presets/lighting/colocated_sun.yaml, ../../sensors/davis346.yaml, quality.yaml]
name: bm_fly_around_wide
seed: 104
trajectory:
  generator: fly_around
  fly_around: {range_m: 0.75, from_deg: -50.0, to_deg: 30.0, tilt_deg: -6.0, duration_s: 9.0, steps: 16}
run: {start_s: 2.0, end_s: 3.0}
