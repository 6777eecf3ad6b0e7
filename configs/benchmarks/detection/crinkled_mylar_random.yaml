# The generated crinkled-Mylar mock-up, random motion (seed 57), full lighting.
extends: [../../../scenes/leo_bench.yaml, ../../presets/lighting/colocated_sun.yaml, ../../sensors/davis346.yaml, quality.yaml]
name: bm_crinkled_mylar_random
seed: 118
trajectory:
  generator: random
  random: {seed: 57, box_min_cam_m: [-0.08, -0.06, 0.5], box_max_cam_m: [0.08, 0.06, 0.8], max_yaw_deg: 30.0, max_tilt_deg: 20.0, speed_m_s: 0.06, angular_speed_deg_s: 15.0, waypoints: 8}
mockup:
  look:
    model: ../../../assets/mockup/mylar_bus.glb
    materials: {mylar: mylar, aluminium: aluminium, port_body: port_body, retroreflective_tape: retroreflective_tape}
run: {start_s: 1.0, end_s: 2.0}
