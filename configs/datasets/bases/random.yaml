# The base of configs/datasets/randomised.yaml: the bench with every light on (each draw may switch
# the sun and the light beside the camera off and scale the Earthshine) and the DAVIS 346. Its
# trajectory only makes it a loadable scenario; every drawn sequence replaces it.
extends: [../../../scenes/leo_bench.yaml, ../../presets/lighting/colocated_sun.yaml, ../../sensors/davis346.yaml]
name: random_base
trajectory:
  generator: random
  random: {seed: 1}
detect:
  # The committed model's windows were cut from every event: the bench's background-activity filter
  # came after (random_measured_noise.yaml turns it back on).
  noise_filter: {enabled: false}
