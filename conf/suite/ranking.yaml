# The scenario suite for ranking claims (docs/claims.md#the-ranking-suite): a ranking must not rest
# on one 2 m step. Fixed before any method was scored. Each entry is scenario/disturbance
# (conf/scenario/, conf/disturbance/); a claim uses it as `scenarios: [suite:ranking]`.
entries:
  - qu2025_step/ballast          # the paper's experiment: 2 m step, 1.5 % ballast from 70 s
  - qu2025_step/ballast_small_late  # the same step, a smaller ballast (1 %) later (90 s)
  - step_1m/none                 # small step: near-linear, no saturation
  - step_4m/ballast              # large step: saturated elevator, then the paper's ballast
  - staircase/none               # +1, +2, +3, back to +2 m every 40 s: repeated steps both ways
  - sine/none                    # 2 ± 1 m sine of 60 s period: tracking a moving reference
