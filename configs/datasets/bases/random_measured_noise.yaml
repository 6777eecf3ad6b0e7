# The base of configs/datasets/measured_noise.yaml: random.yaml with the bench's background-activity
# filter on, so that the training windows are cut from the events the detector's are.
extends: random.yaml
name: random_measured_noise_base
detect:
  noise_filter: {enabled: true}
