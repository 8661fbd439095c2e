# Plain LOS depth guidance, theta_G = atan(z_e / Delta), no attack-angle compensation
# (Fossen 2021, Handbook Sec. 12.4; docs/references.md#baselines).
# Gain provenance:
#   lookahead = 3 m : rule:lookahead, shared by every LOS-type law in this benchmark (los, ilos,
#                     alos, proposed).
_target_: guidance.los.LOS
lookahead: 3.0
theta_max_deg: null   # optional pitch-reference limit (deg); rule:off, as for the proposed law
                      # (the public REMUS ALOS example limits to 25 deg)
