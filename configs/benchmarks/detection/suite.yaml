# The held-out detection benchmark (leosim benchmark detection --out DIR): scenarios no training
# data may touch. `leosim dataset` refuses a sequence that moves along one of these trajectories.
# Every motion family with parameters found nowhere else in the project, each lighting preset that
# lights the port, the augmentation panels and gold foil, a 1.5 mm/s drift, the sun's mirror angle,
# ranges 0.4-1.0 m, and four port-less negatives. Each runs a 1 s window (the two slow drifts 2 s, in 10,000-event windows) at the default run's quality
# (quality.yaml). The dark preset (no_light) is left out: with every light off only sensor noise
# fires, far too few events for one 20,000-event window. The real bench's two hard cases (Le Gentil
# et al., ICRA 2025) close the list, reported apart and not pooled (hard_case: true), each with its
# APS frames' saturation over the ring: the shipped slow_motion.yaml, and the full reflection along
# a motion of its own (hard_full_reflect.yaml: the shipped full_reflect.yaml's is in training).
benchmark:
  name: detection_heldout_v1
  model: ../../../assets/models/ring_filter.pt
  scenarios:
    - {name: approach_left_high, scenario: approach_left_high.yaml}
    - {name: approach_close_sun_only, scenario: approach_close_sun_only.yaml}
    - {name: approach_far_earthshine, scenario: approach_far_earthshine.yaml}
    - {name: fly_around_wide, scenario: fly_around_wide.yaml}
    - {name: fly_around_close_colocated, scenario: fly_around_close_colocated.yaml}
    - {name: tilt_sweep_yawed, scenario: tilt_sweep_yawed.yaml}
    - {name: tilt_sweep_close_sun, scenario: tilt_sweep_close_sun.yaml}
    - {name: random_mid, scenario: random_mid.yaml}
    - {name: random_close_colocated, scenario: random_close_colocated.yaml}
    - {name: slow_drift_down, scenario: slow_drift_down.yaml}
    - {name: slow_drift_far, scenario: slow_drift_far.yaml}
    - {name: full_reflect_sweep, scenario: full_reflect_sweep.yaml}
    - {name: waypoints_hand, scenario: waypoints_hand.yaml}
    - {name: gold_foil_tilt_sun_moved, scenario: gold_foil_tilt_sun_moved.yaml}
    - {name: kapton_approach, scenario: kapton_approach.yaml}
    - {name: checker_fly_around, scenario: checker_fly_around.yaml}
    - {name: fabric_random, scenario: fabric_random.yaml}
    - {name: crinkled_mylar_random, scenario: crinkled_mylar_random.yaml}
    - {name: no_port_approach, scenario: no_port_approach.yaml}
    - {name: no_port_mirror_angle, scenario: no_port_mirror_angle.yaml}
    - {name: no_port_gold_foil, scenario: no_port_gold_foil.yaml}
    - {name: no_port_random_close, scenario: no_port_random_close.yaml}
    - {name: hard_slow_motion, hard_case: true, scenario: ../../scenarios/slow_motion.yaml}
    - {name: hard_full_reflect, hard_case: true, scenario: hard_full_reflect.yaml}
