# Eight 2 m depth changes, the size of the paper's step (Qu et al. 2025, Fig. 3/4), for the claims
# that give a time of the 2 m step ("converged at approximately 20 s", "within 2 degrees after
# 16 s"): other start depths, both directions and the two ballast cases. Fixed on 2026-12-17 at
# 16:55 UTC (issue 17), before any claim was run on it. Each entry is one population member.
entries:
  - qu2025_step/ballast
  - qu2025_step/ballast_small_late
  - qu2025_step/none
  - name: step_2m_from_5m/ballast
    scenario: qu2025_step
    disturbance: ballast
    overrides: [scenario.z0=5.0]
  - name: step_2m_from_10m/ballast
    scenario: qu2025_step
    disturbance: ballast
    overrides: [scenario.z0=10.0]
  - name: rise_2m_from_10m/ballast
    scenario: qu2025_step
    disturbance: ballast
    overrides: [scenario.z0=10.0, scenario.amplitude=-2.0]
  - name: rise_2m_from_10m/ballast_small_late
    scenario: qu2025_step
    disturbance: ballast_small_late
    overrides: [scenario.z0=10.0, scenario.amplitude=-2.0]
  - name: rise_2m_from_5m/ballast
    scenario: qu2025_step
    disturbance: ballast
    overrides: [scenario.z0=5.0, scenario.amplitude=-2.0]
