# Proposed depth-tracking-acceleration guidance, Qu et al. (2025) Eqs. 7 and 10
# (equations and choices: docs/references.md#proposed-guidance-qu-7-10--guidanceproposedpy).
# Gain provenance:
#   tf        = 10 s : Qu et al. (2025), the paper's value (its Fig. 3 also runs 6 s and 13 s).
#   lookahead = 3 m  : not given in the paper; rule:lookahead, shared by every LOS-type law in
#                      this benchmark (los, ilos, alos, proposed).
_target_: guidance.proposed.ProposedGuidance
tf: 10.0
lookahead: 3.0
alpha_max_deg: null   # optional clip of |alpha_hat| (deg); rule:off, Qu et al. (2025) have none
theta_max_deg: null   # optional pitch-reference limit (deg); rule:off, Qu et al. (2025) have none
