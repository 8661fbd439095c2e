# Tuned gain set selected from the tracking-effort front (docs/tuning.md); do not edit by hand.
# Rule: least tuning depth AAE among the front points with mean elevator slew rate <= effort_level.
# Regenerate with: depthbench-tune --fronts --write.  Another level: tuned_effort=<deg/s>.
guidance:
  lookahead: 2.129
  gamma: 0.0001394
controller:
  wc: 0.6118
  wo_ratio: 2.552
provenance:
  kind: front selection
  front: conf/gains/fronts/qu_prototype/alos-adrc.yaml
  effort_level_deg_s: 3.0
  level_met: true
  front_index: 33
  tuning:
    f1_depth_aae_cm: 14.047
    f2_slew_deg_s: 1.8652
    violation: 0.0
  front_date: '2026-12-17T18:25:40Z'
  front_command: depthbench-tune --fronts --plant qu_prototype --guidance alos --controller
    adrc --out conf/gains/tuned (dedicated process)
  code_version:
    depthbench: 0.1.0
    git_commit: 7566f90f79fe197720e2246a26bdb3e9f04c43d3
    git_dirty: true
