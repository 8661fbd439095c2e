# The committed robustness reference (results/reference/robustness/, docs/populations.md):
# uniform +-20 % per hydrodynamic coefficient and on B - W, Mqq adjusted or unadjusted with
# equal weights (each gets its own rows), ballast size and tank position per member, actuator on.
name: robustness
size: 1000
seed: 1919
description: +-20 % per coefficient and on B - W, Mqq adjusted/unadjusted, ballast 0.5-2.5 % at 10-40 % L
vehicle:
  variants:
    Mqq:
      choices: {adjusted: nominal, unadjusted: {remus100: -9.4, qu_prototype: -2.2}}
  uniform:
    spread: 0.20
    coefficients: [Zwd, Zqd, Mwd, Mqd, Zww, Zqq, Mww, Mqq, Zuw, Zuq, Muw, Muq, Zuuds, Muuds]
  net_buoyancy: {spread: 0.20}
ballast:
  mass_fraction: {uniform: [0.005, 0.025]}
  x_fraction: {uniform: [0.10, 0.40]}
actuator: {rate_limit_deg: 30.0, servo_tau: 0.1}
chunks: 1   # split the members into this many jobs (docs/populations.md)
chunk: 0    # this job's part, 0 .. chunks - 1
