# The frames `leosim events` is timed on (tools/bench-events.sh): the default run's first 0.3 s at a
# fixed 1000 Hz, written to frames/ (307 EXR frames with the APS exposure ends).
extends: ../scenarios/default.yaml
run: {end_s: 0.3, write_frames: true, time_sampling: fixed, render_rate_hz: 1000}
