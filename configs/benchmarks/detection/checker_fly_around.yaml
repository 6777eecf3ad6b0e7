# A printed checker around the port, fly-around under the sun alone.
extends: [../../../scenes/leo_bench.yaml, ../../presets/lighting/sun_only.yaml, ../../sensors/davis346.yaml, ../../presets/augmentation/printed_checker.yaml, quality.yaml]
name: bm_checker_fly_around
seed: 116
trajectory:
  generator: fly_around
  fly_around: {range_m: 0.65, from_deg: -30.0, to_deg: 35.0, tilt_deg: 3.0, duration_s: 9.0, steps: 16}
run: {start_s: 2.0, end_s: 3.0}
