# Random smooth motion (seed 21) in a mid-range box, full lighting.
extends: [../../../scenes/leo_bench.yaml, ../../presets/lighting/colocated_sun.yaml, ../../sensors/davis346.yaml, quality.yaml]
name: bm_random_mid
seed: 108
trajectory:
  generator: random
  random: {seed: 21, box_min_cam_m: [-0.1, -0.07, 0.55], box_max_cam_m: [0.1, 0.07, 0.8], max_yaw_deg: 30.0, max_tilt_deg: 25.0, speed_m_s: 0.07, angular_speed_deg_s: 18.0, waypoints: 8}
run: {start_s: 0.5, end_s: 1.5}
