# Proposed planned-acceleration pitch controller, Qu et al. (2025) Eqs. 11-13
# (docs/references.md#proposed-controller-qu-11-13--controllersproposedpy).
# Gain provenance:
#   tc      = 9 s   : Qu et al. (2025), the paper's value.
#   sigma   = null  : not given in the paper; null means sigma = 1/tc (1/s).  ASSUMED: the
#                     disturbance estimate adapts on the planning time scale (documented choice).
#   M_theta         : rule:model-gain, (Iyy - Mqd) / (Muuds u^2) computed in reset(), never typed.
#   d0      = trim  : rule:trim-start, shared by every integrating controller (bumpless start).
#   anti_windup     : ASSUMED: conditional integration while saturated, an addition (the paper is
#                     silent on saturation).
_target_: controllers.proposed.ProposedController
tc: 9.0
sigma: null
anti_windup: true
d0: trim
