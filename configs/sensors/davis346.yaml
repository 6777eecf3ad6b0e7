# DAVIS 346 DVS defaults and where they come from (shared/REFERENCE.md). Extend this file from a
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
    cutoff_hz: 300                 # v2e CLI default at full intensity
    min_cutoff_hz: 1.0
    reference_illuminance_lux: 1000   # assumption: sensor-plane lux at which the photoreceptor is fastest
    dark_illuminance_lux: 0.05        # assumption: dark-current equivalent of the photodiode
    leak_rate_hz: 0.01             # v2e default, log-normal per pixel
    leak_rate_sigma: 0.5
    shot_noise_rate_hz: 0.001      # v2e default order of magnitude, in the dark
    hot_pixel_fraction: 0.0
    hot_pixel_rate_hz: 200
    dead_pixel_fraction: 0.0
    latency_s: 0.0                 # the DAVIS's ≈20 µs is available; 0 keeps ground truth aligned
    jitter_s: 0.0
    max_step_fraction: 0.2
