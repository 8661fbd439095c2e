# Tuned gain set selected from the tracking-effort front (docs/tuning.md); do not edit by hand.
# Rule: least tuning depth AAE among the front points with mean elevator slew rate <= effort_level.
# Regenerate with: depthbench-tune --fronts --write.  Another level: tuned_effort=<deg/s>.
guidance:
  lookahead: 11.65
  gamma: 0.0001755
controller:
  wc: 0.4461
  wo_ratio: 2.892
provenance:
  kind: front selection
  front: conf/gains/fronts/remus100/alos-adrc.yaml
  effort_level_deg_s: 3.0
  level_met: true
  front_index: 23
  tuning:
    f1_depth_aae_cm: 55.383
    f2_slew_deg_s: 1.8405
    violation: 0.0
  front_date: '2026-12-17T17:04:36Z'
  front_command: timing test
  code_version:
    depthbench: 0.1.0
    git_commit: d6d2524df515d32cf4820749efe67f94377c2223
    git_dirty: false
