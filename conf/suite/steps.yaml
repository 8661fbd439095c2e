# Step responses around the paper's experiment (Qu et al. 2025, Fig. 3/4: a 2 m step, ballast water
# later), for the claims about one step: overshoot, settling, convergence times and their order,
# oscillation, the tf ordering. Fixed on 2026-12-17 at 16:55 UTC (issue 17), before any claim was
# run on it. Each entry is one population member (docs/claims.md, "Unit of replication"); every
# member has a ballast, and the transient indices are judged before its onset (70 s or 90 s).
# Eight members: a one-sided signed-rank test can reach 0.5**8 = 0.004, below alpha / 4 (Holm over
# a claim's four cases).
entries:
  - qu2025_step/ballast              # the paper's experiment
  - qu2025_step/ballast_small_late   # the same step, 1 % ballast from 90 s
  - step_1m/ballast                  # a smaller step
  - step_1m/ballast_small_late
  - step_4m/ballast                  # a larger step: the elevator saturates
  - step_4m/ballast_small_late
  - name: rise_2m_from_10m/ballast   # a 2 m rise (negative step) from 10 m
    scenario: qu2025_step
    disturbance: ballast
    overrides: [scenario.z0=10.0, scenario.amplitude=-2.0]
  - name: step_2m_from_10m/ballast   # the paper's step from a start depth of 10 m
    scenario: qu2025_step
    disturbance: ballast
    overrides: [scenario.z0=10.0]
