# A hard case of the real bench (Le Gentil et al., ICRA 2025): the target barely moves under the
# light beside the camera alone. On the bench the events found the ellipse in 1.16 % of windows,
# the RGB frames in 100 %: a still scene gives the DVS only its noise. Here a 3 mm/s drift at 0.6 m
# (about 1.2 px/s on the sensor), the first 3 s of it, at the measured DAVIS346.
extends: [../../scenes/leo_bench.yaml, ../presets/lighting/colocated_only.yaml, ../sensors/davis346.yaml, ../presets/quality/converged_events.yaml]
name: slow_motion
seed: 3
trajectory:
  generator: slow_drift
  slow_drift: {range_m: 0.6, speed_mm_s: 3.0, duration_s: 10.0, yaw_deg: 10.0, tilt_deg: 5.0, direction_cam: [1.0, 0.0, 0.0], steps: 6}
run:
  start_s: 0.0
  end_s: 3.0
  max_depth: 4
detect:
  model: ../../assets/models/ring_filter.pt
  events_per_window: 20000
