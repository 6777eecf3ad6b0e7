# The DAVIS 346 as it is measured, each value with its source (docs/sensor-model.md,
# docs/sensor-characterisation.md). The values are those of the camera at its default biases, as the
# bench runs it (the seed papers state no other). Extend this file from a scenario to change them;
# davis346_ideal.yaml is this camera without noise or mismatch, davis346_v2e_defaults.yaml the
# near-noiseless values shipped before (v2e's command-line defaults).
sensor:
  optics:
    transmission: 0.9              # assumption: a multi-coated C-mount lens
    cos4_falloff: true
  dvs:
    threshold_on: 0.2              # v2e defaults (natural-log contrast); survey: 15–25 %
    threshold_off: 0.2
    threshold_sigma: 0.03          # v2e: per-pixel mismatch, fixed per pixel
    reset_noise_sigma: 0.0
    refractory_s: 0.00005          # 50 µs: DAVIS346 at 161 lux (Joubert et al. 2021, the ICNS simulator's characterised camera)
    lowpass: true
    lowpass_order: 1               # 2: two equal stages in cascade (a slower, smoother photoreceptor)
    cutoff_hz: 300                 # v2e CLI default at full intensity
    min_cutoff_hz: 1.0
    photodiode_area_um2: 75.295    # assumption: the APS's fill factor, 0.22 of the 18.5 µm pixel (the DVS shares the photodiode)
    quantum_efficiency: 0.3        # assumption, at 555 nm (photometric conversion, eventcam/photodiode.h)
    reference_photocurrent_fa: 10100   # the cutoff saturates here (682 lux): set so that the characterised step latency at 161 lux is the measured 200 µs
    dark_current_fa: 0.74          # assumption: 0.05 lux's photocurrent; the response is linear below, log above
    leak_rate_hz: 0.2              # 0.2 Hz per pixel (Guo & Delbruck, IEEE TPAMI 2022, DND21), log-normal per pixel
    leak_rate_sigma: 0.5           # assumption
    shot_noise_rate_hz: 10         # 10 Hz per pixel in low light, where it dominates (Guo & Delbruck 2022)
    hot_pixel_fraction: 0.0
    hot_pixel_rate_hz: 200
    dead_pixel_fraction: 0.0
    latency_s: 0.00002                 # the readout's part of the latency; the photoreceptor adds its own (Gallego et al. survey: ≈ 20 µs)
    jitter_s: 0.00005              # 50 µs at 161 lux (Joubert et al. 2021), a normal clipped at 5 σ
    max_step_fraction: 0.2         # sub-step size for lowpass_order 2 (first order is solved exactly)
  aps:
    enabled: true
    colour: true                   # the DAVIS 346 colour's RGB frames; false: mono (luminance)
    exposure_s: 0.0005             # set for the Earthshine-lit mock-up; the sun and its glints clip
    frame_rate_hz: 20
    sub_frames_per_exposure: 0     # renders per exposure beyond its start (motion blur); 0: its start, held: 0.5 ms is short against the bench's motion
    fill_factor: 0.22              # assumption: DAVIS pixels share their area with the DVS circuit
    quantum_efficiency: 0.3        # assumption, photometric approximation (555 nm)
    filter_r: 0.8                  # assumption: colour filter transmissions
    filter_g: 0.9
    filter_b: 0.7
    full_well_e: 20000             # assumption
    conversion_gain_dn_per_e: 0.05 # full well at 1016 DN with the black level: the well clips first
    black_level_dn: 16
    read_noise_e: 32               # full well / read noise = 56 dB (libcaer davis_common.h)
    dark_current_e_per_s: 50       # assumption
    prnu_sigma: 0.01
    dsnu_e_per_s: 10
    adc_bits: 10                   # libcaer davis_common.h
