# Tuned gain set selected from the tracking-effort front (docs/tuning.md); do not edit by hand.
# Rule: least tuning depth AAE among the front points with mean elevator slew rate <= effort_level.
# Regenerate with: depthbench-tune --fronts --write.  Another level: tuned_effort=<deg/s>.
guidance:
  tf: 3.575
  lookahead: 1.069
controller:
  beta: 0.02232
  k: 0.04314
  phi: 3.423
provenance:
  kind: front selection
  front: conf/gains/fronts/remus100/proposed-tsmc.yaml
  effort_level_deg_s: 3.0
  level_met: true
  front_index: 17
  tuning:
    f1_depth_aae_cm: 356.63
    f2_slew_deg_s: 0.25157
    violation: 0.0
  front_date: '2026-12-17T17:28:40Z'
  front_command: depthbench-tune --fronts --out conf/gains/tuned (second
    process, pairs in reverse order, --resume)
  code_version:
    depthbench: 0.1.0
    git_commit: 7f7ade04959b319a2e81f4e3e7adce04c5d3a8e6
    git_dirty: true
