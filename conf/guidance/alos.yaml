# Adaptive LOS depth guidance, Fossen (2023) IEEE TCST 31(6); vertical law of Fossen & Aguiar
# (2024) Automatica 163: theta_G = alpha_hat + atan(z_e / Delta),
# alpha_hat_dot = Proj(gamma Delta z_e / sqrt(Delta^2 + z_e^2)), simple projection onto
# |alpha_hat| <= M_alpha (update zeroed at the bound when pushing outward).
# Gain provenance:
#   lookahead     = 3 m    : shared rule for every LOS-type law; also the public REMUS ALOS + ADRC
#                            depth example's value.
#   gamma         = 0.01   : the public REMUS ALOS + ADRC depth example (with Delta = 3 m).
#                            (MSS's long-path REMUS example uses 0.001 with Delta = 20 m.)
#   alpha_max_deg = 20 deg : M_alpha of MSS's REMUS ALOS example.
_target_: guidance.alos.ALOS
lookahead: 3.0
gamma: 0.01
alpha_max_deg: 20.0
theta_max_deg: null   # optional pitch-reference limit (deg); null as for the proposed law
                      # (the public REMUS ALOS example limits to 25 deg)
