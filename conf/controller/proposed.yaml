# Proposed planned-acceleration pitch controller, Qu et al. (2025) Eqs. 11-13.
# Gain provenance:
#   tc      = 9 s   : the paper's value.
#   sigma   = null  : not given in the paper; null means sigma = 1/tc (1/s), our documented
#                     choice: the disturbance estimate adapts on the planning time scale.
#   M_theta         : computed in reset() from the plant, (Iyy - Mqd) / (Muuds u^2), never typed.
#   d0      = trim  : shared rule for every integrating controller: start bumpless at trim.
#   anti_windup     : conditional integration while saturated (an addition; the paper is silent).
_target_: controllers.proposed.ProposedController
tc: 9.0
sigma: null
anti_windup: true
d0: trim
