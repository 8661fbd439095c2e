# Independent uniform +-10 % on every hydrodynamic coefficient and on the net buoyancy B - W
# (one quantity), actuator on (docs/populations.md#actuator).
name: uniform10
size: 200
seed: 1910
description: independent uniform +-10 % per hydrodynamic coefficient and on B - W, actuator on
vehicle:
  uniform:
    spread: 0.10
    coefficients: [Zwd, Zqd, Mwd, Mqd, Zww, Zqq, Mww, Mqq, Zuw, Zuq, Muw, Muq, Zuuds, Muuds]
  net_buoyancy: {spread: 0.10}
actuator: {rate_limit_deg: 30.0, servo_tau: 0.1}
chunks: 1   # split the members into this many jobs (docs/populations.md)
chunk: 0    # this job's part, 0 .. chunks - 1
