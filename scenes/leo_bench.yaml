# The seed paper's Fig. 1 bench (shared/REFERENCE.md). World frame: on the optical table under the
# camera, z up, x from the camera towards the robot. Units are SI unless the key says otherwise.
name: leo_bench

camera:
  lens: 4.5mm                  # DAVIS 346 + 4.5 mm lens: f = 243.2 px, 70.8° × 56.2°
  f_number: 1.4
  distortion: {k1: 0.0, k2: 0.0, k3: 0.0, p1: 0.0, p2: 0.0}
  world_from_cam:              # hand-eye result; camera 35 cm above the table, looking along +x
    translation_m: [0.0, 0.0, 0.35]
    rotation: {rpy_deg: [-90.0, 0.0, -90.0]}

robot:
  world_from_base:             # UR5e on a pedestal behind the mock-up, reaching towards the camera
    translation_m: [1.55, 0.0, 0.20]
    rotation: {rpy_deg: [0.0, 0.0, 0.0]}
  home_joints_deg: [-5.0, -120.0, 150.0, -20.0, 100.0, 0.0]   # elbow up, wrist clear of its singularity
  limits: {position_deg: 360.0, speed_deg_s: 180.0, acceleration_deg_s2: 400.0}

mockup:
  flange_from_mockup:          # bracket 8 cm + bus 30 cm deep: front face 0.38 m out along the flange axis
    translation_m: [0.0, 0.0, 0.38]
  mockup_from_ring:            # the ring plane sits 5 mm proud of the Mylar
    translation_m: [0.0, 0.0, 0.005]
  port:                        # scaled MAP: the one place these numbers live
    ring_radius_m: 0.10
    ring_width_m: 0.012
    marker_length_m: 0.030
    marker_width_m: 0.015
    marker_radius_m: 0.14
    marker_angles_deg: [90.0, 210.0, 330.0]
