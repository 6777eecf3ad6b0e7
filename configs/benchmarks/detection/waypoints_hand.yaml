# A hand-written path of ring poses in the camera frame, with a pause.
extends: [../../../scenes/leo_bench.yaml, ../../presets/lighting/colocated_sun.yaml, ../../sensors/davis346.yaml, quality.yaml]
name: bm_waypoints_hand
seed: 113
trajectory:
  speed_fraction: 0.3
  waypoints:
    - ring_in_camera: {translation_m: [0.04, -0.02, 0.75]}
      time_s: 0.0
    - ring_in_camera: {translation_m: [-0.03, 0.03, 0.6], rotation: {rpy_deg: [170.0, -12.0, 4.0]}}
      time_s: 3.0
      pause_s: 0.5
    - ring_in_camera: {translation_m: [0.02, 0.0, 0.5], rotation: {rpy_deg: [188.0, 10.0, -3.0]}}
      time_s: 6.0
run: {start_s: 1.0, end_s: 2.0}
