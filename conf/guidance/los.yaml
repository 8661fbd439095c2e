# Plain LOS depth guidance, theta_G = atan(z_e / Delta), no attack-angle compensation
# (REFERENCES.md section 4; Fossen 2021 Handbook Sec. 12.4).
# Gain provenance:
#   lookahead = 3 m : shared rule for every LOS-type law in this benchmark (los, ilos, alos,
#                     proposed): the look-ahead of the public REMUS ALOS + ADRC depth example.
_target_: guidance.los.LOS
lookahead: 3.0
theta_max_deg: null   # optional pitch-reference limit (deg); null as for the proposed law
                      # (the public REMUS ALOS example limits to 25 deg)
