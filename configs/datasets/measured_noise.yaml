# Ring-filter training data at the measured DAVIS346's noise (the detection issue): the randomised
# set's draws (randomised.yaml, whose comments say what each range is) with the DVS's background
# activity drawn log-uniformly a decade either side of the measured camera's (leak 0.2 Hz, shot
# noise 10 Hz per pixel; docs/sensor-model.md), every other bias-set pixel parameter drawn about
# it (below), and other seeds, so that no sequence repeats that set's. Its base turns the bench's
# background-activity filter on (scenes/leo_bench.yaml), so the windows are cut from the events it
# passes, as the detector's are. Built in shards into one folder, resumable:
#   leosim dataset configs/datasets/measured_noise.yaml --out runs/datasets/measured_noise --shard i/60
# Training data may not come from the held-out benchmark (checked for every sequence).
dataset:
  events_per_window: 20000        # for listed sequences; drawn ones draw their own
  label_thickness_px: 3
  random_sequences:
    count: 1500
    seed: 2029
    scenario: bases/random_measured_noise.yaml   # bench, every light, sensor, the noise filter; its trajectory is replaced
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
    # A decade either side of the measured DAVIS346 (configs/sensors/davis346.yaml): leak 0.2 Hz,
    # shot noise 10 Hz, refractory 50 µs, the photoreceptor's reference photocurrent 10.1 pA (its
    # bandwidth), jitter 50 µs; all log-uniform. The other bias-set pixel parameters about it
    # too, narrower where a decade would leave what a DAVIS346 is biased to: the photoreceptor's
    # cutoff (300 Hz) 3× either side, the threshold mismatch (0.03) 2×, the readout latency (20 µs)
    # from a quarter to five times.
    dvs: {threshold: [0.15, 0.30], leak_rate_hz: [0.02, 2.0], shot_noise_rate_hz: [1.0, 100.0], refractory_s: [0.000005, 0.0005],
          reference_photocurrent_fa: [1010, 101000], jitter_s: [0.000005, 0.0005],
          cutoff_hz: [100, 900], threshold_sigma: [0.015, 0.06], latency_s: [0.000005, 0.0001]}
    events_per_window: [10000, 40000]
    port_absent_fraction: 0.15
    # The DVS drawn four times over each rendered sequence: the render is over 99.9 % of a
    # sequence's cost (about 1,100 s against 0.7 s of sensor on 2 cores), and at these noise rates
    # the sensor decides much of what a window holds, so four draws give about four times the
    # windows for the same render.
    sensor_draws: 4
    # And one draw at the near-noiseless sensor's background activity (randomised.yaml's ranges,
    # the model's old training noise; the other parameters as above), so that the model that learns
    # the measured noise keeps what it could do without it: the detection issue allows it one point
    # of detection at the near-noiseless sensor.
    more_sensors:
      - {draws: 1, dvs: {leak_rate_hz: [0.003, 0.05], shot_noise_rate_hz: [0.0003, 0.005]}}
