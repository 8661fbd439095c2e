# The scenario suite for ranking claims (docs/claims.md#the-suites-population-members): a ranking must not rest
# on one 2 m step. The first six entries were fixed before any method was scored; the last two were
# added on 2026-12-17 at 16:55 UTC (issue 17, before any claim was rerun with them) so that a case
# has eight members: with six, a one-sided signed-rank test cannot go below 0.5**6 = 0.016, which
# Holm over a claim's four cases lifts above alpha = 0.05 whatever the data.
# Each entry is scenario/disturbance (conf/scenario/, conf/disturbance/) or a named mapping with
# overrides; a claim uses it as `scenarios: [suite:ranking]`. Each entry is one population member.
entries:
  - qu2025_step/ballast          # the paper's experiment: 2 m step, 1.5 % ballast from 70 s
  - qu2025_step/ballast_small_late  # the same step, a smaller ballast (1 %) later (90 s)
  - step_1m/none                 # small step: near-linear, no saturation
  - step_4m/ballast              # large step: saturated elevator, then the paper's ballast
  - staircase/none               # +1, +2, +3, back to +2 m every 40 s: repeated steps both ways
  - sine/none                    # 2 ± 1 m sine of 60 s period: tracking a moving reference
  - name: rise_2m_from_10m/ballast  # a 2 m rise (negative step) from 10 m, then the paper's ballast
    scenario: qu2025_step
    disturbance: ballast
    overrides: [scenario.z0=10.0, scenario.amplitude=-2.0]
  - name: step_2m_from_10m/ballast  # the paper's 2 m step from a start depth of 10 m
    scenario: qu2025_step
    disturbance: ballast
    overrides: [scenario.z0=10.0]
