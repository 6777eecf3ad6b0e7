# Negative: an approach of a mock-up without the port.
extends: [../../../scenes/leo_bench.yaml, ../../presets/lighting/colocated_sun.yaml, ../../sensors/davis346.yaml, quality.yaml]
name: bm_no_port_approach
seed: 119
trajectory:
  generator: approach
  approach: {from_range_m: 0.9, to_range_m: 0.5, duration_s: 8.0, yaw_deg: -12.0, tilt_deg: 8.0, steps: 12}
mockup: {port: {present: false}}
run: {start_s: 1.0, end_s: 2.0}
