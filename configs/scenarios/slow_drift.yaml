# The seed paper's hard case: the target drifts sideways at 1.5 mm/s (events detect 1.16 % of frames).
extends: ../../scenes/leo_bench.yaml
name: slow_drift
trajectory:
  generator: slow_drift
  slow_drift: {range_m: 0.6, speed_mm_s: 1.5, duration_s: 10.0, yaw_deg: 10.0, tilt_deg: 5.0, direction_cam: [1.0, 0.0, 0.0], steps: 6}
