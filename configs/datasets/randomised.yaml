# Randomised ring-filter training data (issue 18): every sequence drawn from ranges, none listed.
# 1,500 sequences of 1.5 s, drawn when a build reaches them, sharded (--shard i/n) and resumable
# like any dataset. Rendered at the default's converged-events quality
# (configs/presets/quality/converged_events.yaml; a dataset renders no APS frames). The drawn
# scenes are busier than the default run: 0.06-3.1 million events a sequence (the default run:
# 0.16). Built in shards into one folder, resumed across runs: shards 0-8 and 16 sequences of shard 9
# (241 sequences, 41 of them without the ring) hold 10,667 windows, 678-1,324 a shard, about 44 a
# sequence. A shard takes 25-30 minutes of 2 cores (about 95 in d8d61b8, before the path
# tracer's later speed-ups). The committed ring filter is trained on those; shard 59 is kept out of
# training to calibrate the support gate (assets/models/README.md).
# Training data may not come from the held-out benchmark (configs/benchmarks/detection/suite.yaml,
# checked for every sequence).
dataset:
  events_per_window: 20000        # for listed sequences; drawn ones draw their own
  label_thickness_px: 3
  random_sequences:
    count: 1500
    seed: 2027
    scenario: bases/random.yaml     # bench, every light, sensor; its trajectory is replaced
    duration_s: 1.5
    time_sampling: fixed           # the converged-events preset's run keys
    render_rate_hz: 40
    sampler: sobol
    light_sampling: estimated
    diffuse_filter_radius_px: 8
    diffuse_filter_path_share: 0.25
    adaptive_sampling: {enabled: true, min_samples_per_pixel: 4, max_samples_per_pixel: 32, target_log_error: 0.05}
    max_depth: 4
    trajectory:                    # seeded smooth motion inside this box of the camera frame
      box_min_cam_m: [-0.14, -0.09, 0.42]
      box_max_cam_m: [0.14, 0.09, 0.95]
      max_yaw_deg: 40.0
      max_tilt_deg: 30.0
      waypoints: 6
      speed_m_s: [0.02, 0.10]
      angular_speed_deg_s: [5.0, 25.0]
    sun: {probability: 0.7, azimuth_deg: [60.0, 150.0], elevation_deg: [-5.0, 40.0], illuminance_lux: [80000, 140000]}
    earthshine_scale: [0.0, 1.5]
    colocated_probability: 0.6
    augmentation: {probability: 0.4, placements: [around_port, replace_mylar]}   # panels: every one the scene describes
    crinkled_mylar: {probability: 0.3, seeds: 16}
    dvs: {threshold: [0.15, 0.30], leak_rate_hz: [0.003, 0.05], shot_noise_rate_hz: [0.0003, 0.005]}
    events_per_window: [10000, 40000]
    port_absent_fraction: 0.15
