# A 1.5 mm/s drift at 0.9 m, Earthshine and the light beside the camera.
extends: [../../../scenes/leo_bench.yaml, ../../presets/lighting/colocated_earthshine.yaml, ../../sensors/davis346.yaml, quality.yaml]
name: bm_slow_drift_far
seed: 111
trajectory:
  generator: slow_drift
  slow_drift: {range_m: 0.9, speed_mm_s: 1.5, duration_s: 10.0, yaw_deg: 5.0, tilt_deg: -4.0, direction_cam: [-1.0, 0.3, 0.0], steps: 6}
run: {start_s: 1.0, end_s: 3.0}
detect: {events_per_window: 10000}   # a 1.5 mm/s drift fires ~8,000 events a second: about two windows a second (2 s: four)
