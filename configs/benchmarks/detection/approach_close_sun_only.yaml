# A close approach, 0.7 m to 0.4 m, under the sun alone (deep shadows).
extends: [../../../scenes/leo_bench.yaml, ../../presets/lighting/sun_only.yaml, ../../sensors/davis346.yaml, quality.yaml]
name: bm_approach_close_sun_only
seed: 102
trajectory:
  generator: approach
  approach: {from_range_m: 0.7, to_range_m: 0.4, duration_s: 7.0, yaw_deg: 8.0, tilt_deg: -8.0, steps: 12}
run: {start_s: 3.0, end_s: 4.0}
