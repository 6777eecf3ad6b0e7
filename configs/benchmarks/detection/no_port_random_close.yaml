# Negative: a port-less mock-up in close random motion (seed 69).
extends: [../../../scenes/leo_bench.yaml, ../../presets/lighting/colocated_earthshine.yaml, ../../sensors/davis346.yaml, quality.yaml]
name: bm_no_port_random_close
seed: 122
trajectory:
  generator: random
  random: {seed: 69, box_min_cam_m: [-0.07, -0.05, 0.42], box_max_cam_m: [0.07, 0.05, 0.65], max_yaw_deg: 30.0, max_tilt_deg: 20.0, speed_m_s: 0.06, angular_speed_deg_s: 15.0, waypoints: 8}
mockup: {port: {present: false}}
run: {start_s: 1.0, end_s: 2.0}
