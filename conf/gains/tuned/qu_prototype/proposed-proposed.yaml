# Tuned gain set selected from the tracking-effort front (docs/tuning.md); do not edit by hand.
# Rule: least tuning depth AAE among the front points with mean elevator slew rate <= effort_level.
# Regenerate with: depthbench-tune --fronts --write.  Another level: tuned_effort=<deg/s>.
guidance:
  tf: 14.93
  lookahead: 18.8
controller:
  tc: 16.71
  sigma: 5.67
provenance:
  kind: front selection
  front: conf/gains/fronts/qu_prototype/proposed-proposed.yaml
  effort_level_deg_s: 3.0
  level_met: true
  front_index: 8
  tuning:
    f1_depth_aae_cm: 13.975
    f2_slew_deg_s: 2.5351
    violation: 0.0
  front_date: '2026-12-17T17:17:07Z'
  front_command: depthbench-tune --fronts --out conf/gains/tuned
  code_version:
    depthbench: 0.1.0
    git_commit: 91f746389826f9976e10261be84805fc2c84b9f1
    git_dirty: false
