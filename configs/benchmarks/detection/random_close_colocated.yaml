# Random smooth motion (seed 33) close to the camera, 0.4 to 0.6 m, the light beside the camera only.
extends: [../../../scenes/leo_bench.yaml, ../../presets/lighting/colocated_only.yaml, ../../sensors/davis346.yaml, quality.yaml]
name: bm_random_close_colocated
seed: 109
trajectory:
  generator: random
  random: {seed: 33, box_min_cam_m: [-0.06, -0.05, 0.4], box_max_cam_m: [0.06, 0.05, 0.6], max_yaw_deg: 25.0, max_tilt_deg: 20.0, speed_m_s: 0.06, angular_speed_deg_s: 15.0, waypoints: 8}
run: {start_s: 2.0, end_s: 3.0}
