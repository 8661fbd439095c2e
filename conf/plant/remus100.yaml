# REMUS 100 vertical-plane model, as published.
# Source: Prestero, T. (2001) "Verification of a six-degree of freedom simulation
# model for the REMUS autonomous underwater vehicle", MIT/WHOI MS thesis,
# adjusted appendix coefficient values (REFERENCES.md section 2.1).
# FLAG decisions (documented in plants/vertical.py and README):
#   B = 306 N (the thesis also lists 308 N in another table);
#   Mqq = -188 (the adjusted value; -9.40 before adjustment);
#   fin derivatives from the table (the linear chapter's are ~2.4x larger);
#   u = 1.54 m/s (cruise speed of the coefficient table).
_target_: plants.make_plant
dt: 0.01              # RK4 sub-step (s); the control period h must be a multiple
rate_limit_deg: null  # optional elevator slew limit (deg/s); null = none
backend: auto         # integration kernel: auto (numba if importable) | numba | numpy
params:
  name: remus100
  m: 30.48        # kg
  W: 299.0        # N
  B: 306.0        # N (FLAG: 308 in another table)
  Iyy: 3.45       # kg m^2
  xg: 0.0         # m
  zg: 0.0196      # m
  xb: 0.0         # m (origin at the CB)
  zb: 0.0         # m
  Zwd: -35.5      # kg
  Zqd: -1.93      # kg m
  Mwd: -1.93      # kg m
  Mqd: -4.88      # kg m^2
  Zww: -131.0     # kg/m
  Zqq: -0.632     # kg m/rad^2
  Mww: 3.18       # kg
  Mqq: -188.0     # kg m^2/rad^2 (adjusted; FLAG)
  Zuw: -28.6      # kg/m
  Zuq: -5.22      # kg/rad
  Muw: 24.0       # kg (Munk moment: open-loop unstable in pitch-heave)
  Muq: -2.0       # kg m/rad
  Zuuds: -9.64    # kg/(m rad)
  Muuds: -6.15    # kg/rad
  u: 1.54         # m/s
  delta_max_deg: 13.6  # deg
  length: 1.33    # m
  diameter: 0.191 # m
