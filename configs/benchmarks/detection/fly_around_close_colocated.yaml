# Fly-around at 0.45 m, 20 to -30 degrees, the light beside the camera only.
extends: [../../../scenes/leo_bench.yaml, ../../presets/lighting/colocated_only.yaml, ../../sensors/davis346.yaml, quality.yaml]
name: bm_fly_around_close_colocated
seed: 105
trajectory:
  generator: fly_around
  fly_around: {range_m: 0.45, from_deg: 20.0, to_deg: -30.0, tilt_deg: 10.0, duration_s: 8.0, steps: 16}
run: {start_s: 1.0, end_s: 2.0}
