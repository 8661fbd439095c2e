# REMUS 100 vertical-plane model, as published.
# Source: Prestero, T. (2001) "Verification of a six-degree of freedom simulation
# model for the REMUS autonomous underwater vehicle", MIT/WHOI MS thesis,
# adjusted appendix coefficient values (docs/references.md#remus-100-prestero-2001).
# FLAG decisions (docs/references.md#remus-100-prestero-2001):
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
  m: 30.48        # kg, Prestero (2001)
  W: 299.0        # N, Prestero (2001)
  B: 306.0        # N (FLAG: 308 in another table), Prestero (2001)
  Iyy: 3.45       # kg m^2, Prestero (2001)
  xg: 0.0         # m, Prestero (2001)
  zg: 0.0196      # m, Prestero (2001)
  xb: 0.0         # m (origin at the CB), Prestero (2001)
  zb: 0.0         # m, Prestero (2001)
  Zwd: -35.5      # kg, Prestero (2001)
  Zqd: -1.93      # kg m, Prestero (2001)
  Mwd: -1.93      # kg m, Prestero (2001)
  Mqd: -4.88      # kg m^2, Prestero (2001)
  Zww: -131.0     # kg/m, Prestero (2001)
  Zqq: -0.632     # kg m/rad^2, Prestero (2001)
  Mww: 3.18       # kg, Prestero (2001)
  Mqq: -188.0     # kg m^2/rad^2 (adjusted; FLAG), Prestero (2001)
  Zuw: -28.6      # kg/m, Prestero (2001)
  Zuq: -5.22      # kg/rad, Prestero (2001)
  Muw: 24.0       # kg (Munk moment: open-loop unstable in pitch-heave), Prestero (2001)
  Muq: -2.0       # kg m/rad, Prestero (2001)
  Zuuds: -9.64    # kg/(m rad), Prestero (2001)
  Muuds: -6.15    # kg/rad, Prestero (2001)
  u: 1.54         # m/s, Prestero (2001)
  delta_max_deg: 13.6  # deg, Prestero (2001)
  length: 1.33    # m, Prestero (2001)
  diameter: 0.191 # m, Prestero (2001)
