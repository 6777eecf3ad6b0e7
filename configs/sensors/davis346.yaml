# DAVIS 346 DVS defaults and where they come from (docs/physics.md). Extend this file from a
# scenario to change them.
sensor:
  optics:
    transmission: 0.9              # assumption: a multi-coated C-mount lens
    cos4_falloff: true
  dvs:
    threshold_on: 0.2              # v2e defaults (natural-log contrast); survey: 15–25 %
    threshold_off: 0.2
    threshold_sigma: 0.03          # v2e: per-pixel mismatch, fixed per pixel
    reset_noise_sigma: 0.0
    refractory_s: 0.0005           # v2e default 0.5 ms
    lowpass: true
    lowpass_order: 1               # 2: two equal stages in cascade (a slower, smoother photoreceptor)
    cutoff_hz: 300                 # v2e CLI default at full intensity
    min_cutoff_hz: 1.0
    photodiode_area_um2: 75.295    # assumption: the APS's fill factor, 0.22 of the 18.5 µm pixel (the DVS shares the photodiode)
    quantum_efficiency: 0.3        # assumption, at 555 nm (the photometric conversion, eventcam/photodiode.h): 14.8 fA per lux
    reference_photocurrent_fa: 14804   # assumption: 1000 sensor-plane lux, where the photoreceptor is fastest
    dark_current_fa: 0.74          # assumption: 0.05 lux's photocurrent; the response is linear below, log above
    leak_rate_hz: 0.01             # v2e default, log-normal per pixel
    leak_rate_sigma: 0.5
    shot_noise_rate_hz: 0.001      # v2e default order of magnitude, in the dark
    hot_pixel_fraction: 0.0
    hot_pixel_rate_hz: 200
    dead_pixel_fraction: 0.0
    latency_s: 0.0                 # the DAVIS's ≈20 µs is available; 0 keeps ground truth aligned
    jitter_s: 0.0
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
