# Gold foil instead of the Mylar, tilt sweep, the sun moved higher and further round.
extends: [../../../scenes/leo_bench.yaml, ../../presets/lighting/sun_only.yaml, ../../sensors/davis346.yaml, ../../presets/augmentation/gold_foil.yaml, quality.yaml]
name: bm_gold_foil_tilt_sun_moved
seed: 114
trajectory:
  generator: tilt_sweep
  tilt_sweep: {range_m: 0.6, amplitude_deg: 28.0, cycles: 1.0, yaw_deg: 18.0, duration_s: 8.0, steps: 24}
lights: {sun: {direction_to_sun_world: [-0.3, 0.85, 0.45]}}
run: {start_s: 2.0, end_s: 3.0}
