# Time windows instead of event counts: one detection per 10 ms, skipped when it holds fewer than
# 5,000 events (a slow or dark scene).
detect:
  window: time
  window_s: 0.01
  min_events: 5000
