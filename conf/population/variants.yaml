# Discrete variants of the published models (Prestero 2001; Fossen's Python Vehicle Simulator; the prototype estimate of docs/references.md), equal weights:
# Mqq adjusted or unadjusted (REMUS -188 / -9.4; prototype -45 / -2.2), B 306 or 308 N (REMUS),
# and the Fossen form of REMUS 100 (conf/vehicles/remus100_fossen.yaml). Actuator off.
name: variants
size: 40
seed: 2121
description: Mqq adjusted/unadjusted, B 306/308 N, Prestero or Fossen form (equal weights)
vehicle:
  variants:
    form:
      choices: {prestero: nominal, fossen: {remus100: remus100_fossen}}
    Mqq:
      choices: {adjusted: nominal, unadjusted: {remus100: -9.4, qu_prototype: -2.2}}
    B:
      choices: {"306": nominal, "308": {remus100: 308.0}}
chunks: 1   # split the members into this many jobs (docs/populations.md)
chunk: 0    # this job's part, 0 .. chunks - 1
