# Tilt from -35° to +35° and back about the camera's horizontal axis at 0.6 m.
extends: ../../scenes/leo_bench.yaml
name: tilt_sweep
trajectory:
  generator: tilt_sweep
  tilt_sweep: {range_m: 0.6, amplitude_deg: 35.0, cycles: 1.0, yaw_deg: 0.0, duration_s: 8.0, steps: 24}
