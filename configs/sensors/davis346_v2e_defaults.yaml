# The DAVIS 346 as shipped until 2026-12-25: v2e's command-line noise defaults (leak 0.01 Hz, shot
# noise 0.001 Hz per pixel, refractory 0.5 ms), about 20× and 10³× quieter than a measured DAVIS346,
# no latency or jitter. For comparisons with earlier results (the detection benchmark reports it
# beside the measured camera); davis346_ideal.yaml is the noiseless sensor.
extends: davis346.yaml
sensor:
  dvs:
    refractory_s: 0.0005
    reference_photocurrent_fa: 14804
    leak_rate_hz: 0.01
    shot_noise_rate_hz: 0.001
    latency_s: 0.0
    jitter_s: 0.0
detect:
  # The committed model's results at this sensor were measured without the background-activity
  # filter, which the measured camera's noise calls for (scenes/leo_bench.yaml).
  noise_filter: {enabled: false}
