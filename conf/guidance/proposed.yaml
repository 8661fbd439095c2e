# Proposed depth-tracking-acceleration guidance, Qu et al. (2025) Eqs. 7 and 10.
# Gain provenance:
#   tf        = 10 s : the paper's value (Fig. 3 also runs 6 s and 13 s).
#   lookahead = 3 m  : not given in the paper. Shared rule for every LOS-type law in this
#                      benchmark (los, ilos, alos, proposed): the look-ahead of the public
#                      REMUS ALOS + ADRC depth example (REFERENCES.md section 4).
_target_: guidance.proposed.ProposedGuidance
tf: 10.0
lookahead: 3.0
alpha_max_deg: null   # optional clip of |alpha_hat| (deg); the paper has none
theta_max_deg: null   # optional pitch-reference limit (deg); the paper has none
