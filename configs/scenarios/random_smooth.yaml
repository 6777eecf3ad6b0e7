# A seeded random smooth trajectory inside a workspace box (the camera frame), as used for datasets.
extends: ../../scenes/leo_bench.yaml
name: random_smooth
trajectory:
  generator: random
  random:
    seed: 7
    box_min_cam_m: [-0.12, -0.08, 0.5]
    box_max_cam_m: [0.12, 0.08, 0.85]
    max_yaw_deg: 35.0
    max_tilt_deg: 25.0
    speed_m_s: 0.08
    angular_speed_deg_s: 20.0
    waypoints: 8
