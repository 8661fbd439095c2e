# Correlated groups: one factor 1 + U(-0.2, 0.2) per group and member, shared by the group's
# coefficients (added mass, damping, fin and body lift), and +-20 % on B - W; actuator on.
name: groups20
size: 200
seed: 2020
description: correlated groups (added mass, damping, lift) +-20 % and B - W +-20 %, actuator on
vehicle:
  groups: {added_mass: 0.20, damping: 0.20, lift: 0.20}
  net_buoyancy: {spread: 0.20}
actuator: {rate_limit_deg: 30.0, servo_tau: 0.1}
chunks: 1   # split the members into this many jobs (docs/populations.md)
chunk: 0    # this job's part, 0 .. chunks - 1
