# The seed paper's Fig. 1 bench (docs/physics.md). World frame: on the optical table under the
# camera, z up, x from the camera towards the robot. Units are SI unless the key says otherwise.
name: leo_bench

camera:
  lens: 4.5mm                  # DAVIS 346 + 4.5 mm lens: f = 243.2 px, 70.8° × 56.2°
  pixel_pitch_um: 18.5         # iniVation DAVIS346 user guide (the APS's pixels too)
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
  look:
    bus_size_m: [0.5, 0.5, 0.3]    # front face 0.5 × 0.5 m
    mylar_roughness_u: 0.06        # crinkled MLI as anisotropic GGX along the face (the generated asset has real folds)
    mylar_roughness_v: 0.12
    port_body_albedo: 0.08
  augmentation:                # "physical augmentation" panels; images made by `leosim assets`
    panel: none                # none, or one of the panels below
    placement: around_port     # around_port: three square patches between the markers; replace_mylar: instead of the foil
    patch_size_m: 0.08
    patch_radius_m: 0.19
    panels:
      printed_checker: {kind: lambertian, albedo_texture: ../assets/textures/printed_checker.png}
      white_paint: {kind: lambertian, albedo_texture: ../assets/textures/white_paint.png}
      kapton_tape: {kind: lambertian, albedo_texture: ../assets/textures/kapton_tape.png, uv_scale: 2}
      fabric: {kind: lambertian, albedo_texture: ../assets/textures/fabric.png, normal_texture: ../assets/textures/fabric_normal.png}
      gold_foil: {kind: conductor, metal: Au, roughness: 0.08, normal_texture: ../assets/textures/gold_foil_normal.png}
      noise: {kind: lambertian, albedo_texture: ../assets/textures/noise.png}

room:
  wall_albedo: 0.04                # black lab paint

lights:
  work_area_world_m: [0.6, 0.0, 0.35]   # where the ring sits at 0.6 m from the camera
  sun:                             # Aputure LS1200D + parabolic reflector: 130 klx at the work area
    enabled: true
    illuminance_lux: 130000
    angular_diameter_deg: 0.533    # the real sun's; the lamp's residual divergence is similar
    direction_to_sun_world: [-0.5, 0.85, 0.25]
    distance_m: 1.8
    aperture_radius_m: 0.30
    cct_k: 5600
  earthshine:                      # three P60C panels with diffusers: 8178 lx in all, blue-tinted
    panels:
      below: {position_world_m: [0.35, 0.0, -0.05], width_m: 0.3, height_m: 0.3, illuminance_lux: 2726, tint_rgb: [0.55, 0.72, 1.0]}
      left:  {position_world_m: [0.15, 0.75, 0.2], width_m: 0.3, height_m: 0.3, illuminance_lux: 2726, tint_rgb: [0.55, 0.72, 1.0]}
      right: {position_world_m: [0.15, -0.75, 0.2], width_m: 0.3, height_m: 0.3, illuminance_lux: 2726, tint_rgb: [0.55, 0.72, 1.0]}
  colocated:                       # Aputure MC beside the camera (the spacecraft's own light)
    enabled: true
    offset_from_cam_m: [0.08, 0.0, 0.0]
    width_m: 0.07
    height_m: 0.04
    intensity_cd: 300              # assumption: ~830 lx at 0.6 m
    beam_angle_deg: 60
    cct_k: 5600
detect:
  # The measured DAVIS346's background activity is most of the stream in this dark room: a window
  # passes only events a neighbour fired within 5 ms before (the classic background-activity filter,
  # as the DAVIS's own software runs it). Chosen on runs of training motions (the default run and
  # full_reflect.yaml: 12 → 16 rings found, 20 % → 52 % of windows), not on the held-out benchmark
  # (docs/detection-benchmark.md). The near-noiseless sensor files turn it off.
  noise_filter: {enabled: true, correlation_s: 0.005, min_neighbours: 1}
  ransac:
    min_axis_ratio: 0.45           # γ_A: the port faces the camera within about ±63° on this bench
  refine:
    # Calibrated for the committed model on randomised sequences it never trained on (shard 59,
    # configs/README.md): from 0.35, false rings without the ring 1.2 % → 0, rings found 98.2 % → 97.1 %.
    min_support: 0.45
