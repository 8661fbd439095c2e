# Adaptive LOS depth guidance, Fossen (2023) IEEE TCST 31(6); vertical law of Fossen & Aguiar
# (2024) Automatica 163: theta_G = alpha_hat + atan(z_e / Delta),
# alpha_hat_dot = Proj(gamma Delta z_e / sqrt(Delta^2 + z_e^2)), simple projection onto
# |alpha_hat| <= M_alpha (update zeroed at the bound when pushing outward; Ioannou & Sun 1996).
# Gain provenance:
#   lookahead     = 3 m    : rule:lookahead, shared by every LOS-type law.
#   gamma         = 0.01   : the public REMUS ALOS + ADRC depth example of rule:lookahead (with
#                            Delta = 3 m).  (The MSS toolbox's long-path REMUS example, Fossen &
#                            Perez 2004, uses 0.001 with Delta = 20 m.)
#   alpha_max_deg = 20 deg : M_alpha of the REMUS ALOS example of the MSS toolbox (Fossen & Perez 2004).
_target_: guidance.alos.ALOS
lookahead: 3.0
gamma: 0.01
alpha_max_deg: 20.0
theta_max_deg: null   # optional pitch-reference limit (deg); rule:off, as for the proposed law
                      # (the public REMUS ALOS example limits to 25 deg)
