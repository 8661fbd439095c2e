# Tuned gain set selected from the tracking-effort front (docs/tuning.md); do not edit by hand.
# Rule: least tuning depth AAE among the front points with mean elevator slew rate <= effort_level.
# Regenerate with: depthbench-tune --fronts --write.  Another level: tuned_effort=<deg/s>.
guidance:
  tf: 11.28
  lookahead: 15.2
controller:
  kp: 0.2977
  kd: 0.09276
provenance:
  kind: front selection
  front: conf/gains/fronts/qu_prototype/proposed-pd.yaml
  effort_level_deg_s: 3.0
  level_met: true
  front_index: 18
  tuning:
    f1_depth_aae_cm: 17.071
    f2_slew_deg_s: 2.274
    violation: 0.0
  front_date: '2026-12-17T17:25:47Z'
  front_command: depthbench-tune --fronts --out conf/gains/tuned
  code_version:
    depthbench: 0.1.0
    git_commit: 91f746389826f9976e10261be84805fc2c84b9f1
    git_dirty: false
