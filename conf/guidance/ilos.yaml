# Integral LOS depth guidance, Borhaug, Pavlov & Pettersen (2008), in the vertical form of
# docs/references.md#baselines: theta_G = atan((z_e + kappa z_int) / Delta),
# z_int_dot = Delta z_e / (Delta^2 + (z_e + kappa z_int)^2).  Used with the signs as written:
# a persistent z_e > 0 (too deep) grows z_int and raises theta_G (nose up).
# Gain provenance:
#   lookahead = 3 m  : rule:lookahead, shared by every LOS-type law.
#   kappa     = null : no cited ILOS value for this vehicle and step.  ASSUMED: kappa = gamma Delta^2
#                      with gamma = 0.01, the ALOS gain under rule:lookahead (= 0.09 at Delta = 3 m,
#                      computed in reset from the look-ahead).  Linearised at small errors, ILOS and
#                      ALOS then share the error dynamics s^2 + (U/Delta) s + U gamma: equal integral
#                      strength, not tuned on results.
_target_: guidance.ilos.ILOS
lookahead: 3.0
kappa: null
theta_max_deg: null   # optional pitch-reference limit (deg); rule:off, as for the proposed law
