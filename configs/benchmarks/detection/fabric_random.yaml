# Fabric instead of the Mylar, random motion (seed 45), the light beside the camera only.
extends: [../../../scenes/leo_bench.yaml, ../../presets/lighting/colocated_only.yaml, ../../sensors/davis346.yaml, ../../presets/augmentation/fabric.yaml, quality.yaml]
name: bm_fabric_random
seed: 117
trajectory:
  generator: random
  random: {seed: 45, box_min_cam_m: [-0.1, -0.06, 0.5], box_max_cam_m: [0.1, 0.06, 0.75], max_yaw_deg: 30.0, max_tilt_deg: 20.0, speed_m_s: 0.07, angular_speed_deg_s: 18.0, waypoints: 8}
run: {start_s: 1.0, end_s: 2.0}
