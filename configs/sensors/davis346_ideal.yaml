# The DAVIS 346 without its noise and mismatch, for studies that want the signal alone: no leak, shot
# noise, hot or dead pixels, reset noise, jitter or latency, and every pixel's thresholds equal. The
# photoreceptor (its low-pass) and the refractory period stay: they shape the signal, not noise. A
# still scene gives no events.
extends: davis346.yaml
sensor:
  dvs:
    threshold_sigma: 0.0
    reset_noise_sigma: 0.0
    leak_rate_hz: 0.0
    shot_noise_rate_hz: 0.0
    hot_pixel_fraction: 0.0
    dead_pixel_fraction: 0.0
    latency_s: 0.0
    jitter_s: 0.0
detect:
  # The committed model's results at this sensor were measured without the background-activity
  # filter, which the measured camera's noise calls for (scenes/leo_bench.yaml).
  noise_filter: {enabled: false}
