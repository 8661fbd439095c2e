# Tuned gain set selected from the tracking-effort front (docs/tuning.md); do not edit by hand.
# Rule: least tuning depth AAE among the front points with mean elevator slew rate <= effort_level.
# Regenerate with: depthbench-tune --fronts --write.  Another level: tuned_effort=<deg/s>.
guidance:
  tf: 14.17
  lookahead: 6.717
controller:
  kp: 0.03524
  ki: 0.001524
  kd: 0.1211
provenance:
  kind: front selection
  front: conf/gains/fronts/remus100/proposed-pid.yaml
  effort_level_deg_s: 3.0
  level_met: true
  front_index: 23
  tuning:
    f1_depth_aae_cm: 100.72
    f2_slew_deg_s: 2.2791
    violation: 0.0
  front_date: '2026-12-17T17:44:22Z'
  front_command: depthbench-tune --fronts --out conf/gains/tuned (second
    process, pairs in reverse order, --resume)
  code_version:
    depthbench: 0.1.0
    git_commit: 7f7ade04959b319a2e81f4e3e7adce04c5d3a8e6
    git_dirty: true
