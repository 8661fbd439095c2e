# The prototype's coefficients are estimates (docs/references.md, the prototype's ASSUMED estimate): ASSUMED estimate ranges of
# +-30 % on each, B - W +-50 % (its 0.5 % excess buoyancy is itself assumed), and Mqq adjusted
# (-45, the Prestero-style x20) or unadjusted (-2.2) with equal weights. Actuator on.
name: prototype_estimates
size: 200
seed: 2222
description: prototype estimate ranges (+-30 %, B - W +-50 %), Mqq adjusted or unadjusted
vehicle:
  variants:
    Mqq:
      choices: {adjusted: nominal, unadjusted: {remus100: -9.4, qu_prototype: -2.2}}
  uniform:
    spread: 0.30
    coefficients: [Iyy, zg, Zwd, Zqd, Mwd, Mqd, Zww, Zqq, Mww, Mqq, Zuw, Zuq, Muw, Muq, Zuuds, Muuds]
  net_buoyancy: {spread: 0.50}
actuator: {rate_limit_deg: 30.0, servo_tau: 0.1}
chunks: 1   # split the members into this many jobs (docs/populations.md)
chunk: 0    # this job's part, 0 .. chunks - 1
