# Kapton patches around the port, an approach without the sun.
extends: [../../../scenes/leo_bench.yaml, ../../presets/lighting/colocated_earthshine.yaml, ../../sensors/davis346.yaml, ../../presets/augmentation/kapton_tape.yaml, quality.yaml]
name: bm_kapton_approach
seed: 115
trajectory:
  generator: approach
  approach: {from_range_m: 0.85, to_range_m: 0.45, duration_s: 8.0, yaw_deg: 12.0, tilt_deg: -6.0, steps: 12}
run: {start_s: 1.0, end_s: 2.0}
