# How the sun's direction changes what the frames and the events see during the default approach:
# 12 sun directions, each a 0.6 s run at 2 samples per pixel (about 20 s each on 2 cores).
study:
  scenario: ../scenarios/default.yaml
  run: {start_s: 0.0, end_s: 0.6, samples_per_pixel: 2}
  sun_azimuth_deg: [60, 90, 120, 150, 180, 210]
  sun_elevation_deg: [15, 40]
  earthshine_scale: [1.0]
  colocated: [true]
