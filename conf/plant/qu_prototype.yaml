# Qu et al. (2025) prototype: 1.03 m x 0.14 m Myring hull, four NACA 0021 stern planes.
# The paper's Table 1 is not available, so every hydrodynamic value below is an
# ASSUMED ESTIMATE from Prestero's (2001) semi-empirical method (slender-body added
# mass, cross-flow drag with c_dc = 1.1, Hoerner body lift, fin lift with
# C_L_alpha = 3.12), REMUS proportions scaled by 0.733, u = 1.5 m/s
# (docs/references.md#qu-et-al-2025-prototype-estimated).  Only length and diameter are
# paper facts (Qu et al. 2025).
_target_: plants.make_plant
dt: 0.01
rate_limit_deg: null
backend: auto
params:
  name: qu_prototype
  m: 13.5         # kg, ASSUMED: just below the displaced mass, estimated at about 13.7 kg
  W: 132.435      # N, ASSUMED: = m g with g = 9.81
  B: 133.097      # N, ASSUMED: 0.5 % above W, slightly positively buoyant
  Iyy: 0.86       # kg m^2, ASSUMED estimate (rule:prototype-estimate)
  xg: 0.0         # m, ASSUMED: centre of gravity directly below the CB
  zg: 0.01        # m, ASSUMED estimate (rule:prototype-estimate)
  xb: 0.0         # m, origin at the CB (docs/references.md#the-model)
  zb: 0.0         # m, origin at the CB (docs/references.md#the-model)
  Zwd: -14.6      # kg, ASSUMED estimate (rule:prototype-estimate)
  Zqd: -0.45      # kg m, ASSUMED estimate (rule:prototype-estimate)
  Mwd: -0.45      # kg m, ASSUMED estimate (rule:prototype-estimate)
  Mqd: -1.13      # kg m^2, ASSUMED estimate (rule:prototype-estimate)
  Zww: -75.0      # kg/m, ASSUMED estimate (rule:prototype-estimate)
  Zqq: -1.1       # ASSUMED estimate (rule:prototype-estimate)
  Mww: -2.1       # kg, ASSUMED estimate (rule:prototype-estimate)
  Mqq: -45.0      # ASSUMED: Prestero (2001)-style x20 adjustment of the -2.2 estimate, as for REMUS
  Zuw: -18.5      # kg/m, ASSUMED estimate (rule:prototype-estimate)
  Zuq: -2.47      # kg, ASSUMED estimate (rule:prototype-estimate)
  Muw: 8.8        # kg, ASSUMED estimate (rule:prototype-estimate; Munk moment)
  Muq: -0.95      # kg m, ASSUMED estimate (rule:prototype-estimate)
  Zuuds: -5.2     # kg/m, ASSUMED estimate (rule:prototype-estimate)
  Muuds: -2.84    # kg, ASSUMED estimate (rule:prototype-estimate)
  u: 1.5          # m/s, ASSUMED: cruise speed of the estimate (rule:prototype-estimate)
  delta_max_deg: 25.0  # deg, ASSUMED: a typical stern-plane limit (rule:prototype-estimate)
  length: 1.03    # m, Qu et al. (2025)
  diameter: 0.14  # m, Qu et al. (2025)
