# Full reflection: a slow turn through the yaw at which the face mirrors the sun lamp into the camera (about 30 degrees).
extends: [../../../scenes/leo_bench.yaml, ../../presets/lighting/colocated_sun.yaml, ../../sensors/davis346.yaml, quality.yaml]
name: bm_full_reflect_sweep
seed: 112
trajectory:
  generator: fly_around
  fly_around: {range_m: 0.55, from_deg: 20.0, to_deg: 40.0, tilt_deg: 8.0, duration_s: 6.0, steps: 16}
run: {start_s: 2.5, end_s: 3.5}
