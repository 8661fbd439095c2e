# Qu et al. (2025) prototype: 1.03 m x 0.14 m Myring hull, four NACA 0021 stern planes.
# The paper's Table 1 is not available, so every hydrodynamic value below is an
# ASSUMED ESTIMATE from Prestero's (2001) semi-empirical method (slender-body added
# mass, cross-flow drag with c_dc = 1.1, Hoerner body lift, fin lift with
# C_L_alpha = 3.12), REMUS proportions scaled by 0.733, u = 1.5 m/s
# (REFERENCES.md section 2.2).  Only length and diameter are paper facts.
_target_: plants.make_plant
dt: 0.01
rate_limit_deg: null
backend: auto
params:
  name: qu_prototype
  m: 13.5         # kg, ASSUMED (displaced mass estimated at about 13.7 kg)
  W: 132.435      # N, ASSUMED (= m g with g = 9.81)
  B: 133.097      # N, ASSUMED (0.5 % above W: slightly positively buoyant)
  Iyy: 0.86       # kg m^2, ASSUMED
  xg: 0.0         # m, ASSUMED
  zg: 0.01        # m, ASSUMED
  xb: 0.0         # m (origin at the CB)
  zb: 0.0         # m
  Zwd: -14.6      # kg, ASSUMED estimate
  Zqd: -0.45      # kg m, ASSUMED estimate
  Mwd: -0.45      # kg m, ASSUMED estimate
  Mqd: -1.13      # kg m^2, ASSUMED estimate
  Zww: -75.0      # kg/m, ASSUMED estimate
  Zqq: -1.1       # ASSUMED estimate
  Mww: -2.1       # kg, ASSUMED estimate
  Mqq: -45.0      # ASSUMED: Prestero-style x20 adjustment of the -2.2 estimate, as for REMUS
  Zuw: -18.5      # kg/m, ASSUMED estimate
  Zuq: -2.47      # kg, ASSUMED estimate
  Muw: 8.8        # kg, ASSUMED estimate (Munk moment)
  Muq: -0.95      # kg m, ASSUMED estimate
  Zuuds: -5.2     # kg/m, ASSUMED estimate
  Muuds: -2.84    # kg, ASSUMED estimate
  u: 1.5          # m/s, ASSUMED cruise speed
  delta_max_deg: 25.0  # deg, ASSUMED
  length: 1.03    # m, paper
  diameter: 0.14  # m, paper
