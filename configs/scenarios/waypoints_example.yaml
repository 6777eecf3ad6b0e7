# A hand-written trajectory: joint angles, then ring poses in the camera frame (converted by IK),
# with a pause. Times may be left out: they are then derived from the joint limits at speed_fraction.
extends: ../../scenes/leo_bench.yaml
name: waypoints_example
trajectory:
  speed_fraction: 0.3
  waypoints:
    - ring_in_camera: {translation_m: [0.0, 0.0, 0.8]}
      time_s: 0.0
    - ring_in_camera: {translation_m: [0.05, 0.02, 0.6], rotation: {rpy_deg: [165.0, 15.0, 0.0]}}
      time_s: 4.0
      pause_s: 1.0
    - ring_in_camera: {translation_m: [-0.05, 0.0, 0.55], rotation: {rpy_deg: [190.0, -10.0, 5.0]}}
