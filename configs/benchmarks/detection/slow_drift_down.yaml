# The paper's hard case with new parameters: a 1.5 mm/s drift downwards at 0.65 m.
extends: [../../../scenes/leo_bench.yaml, ../../presets/lighting/colocated_sun.yaml, ../../sensors/davis346.yaml, quality.yaml]
name: bm_slow_drift_down
seed: 110
trajectory:
  generator: slow_drift
  slow_drift: {range_m: 0.65, speed_mm_s: 1.5, duration_s: 10.0, yaw_deg: -8.0, tilt_deg: 6.0, direction_cam: [0.0, 1.0, 0.0], steps: 6}
run: {start_s: 2.0, end_s: 4.0}
detect: {events_per_window: 10000}   # a 1.5 mm/s drift fires ~10,000 events a second: about two windows a second (2 s: four)
