# A second public REMUS 100: the Fossen form (Python Vehicle Simulator, MSS family,
# github cybergalactic/PythonVehicleSimulator, vehicles/remus100.py), written in this
# project's model form (plants/vertical.py) from its published facts
# (derivatives of its full vertical-plane force at 1.54 m/s, SI).  Its code is not used.
# Not a plant of the benchmark: a discrete variant of populations (variant "form").
# Differences from Prestero (2001): no Munk moment (Muw = 0), linear pitch damping from an
# assumed damping ratio 0.8 (Mqq = 0, all in Muq), neutrally buoyant (W = B), smaller fin lift.
params:
  name: remus100_fossen
  m: 31.03          # kg, Fossen MSS (Fossen, Python Vehicle Simulator, vehicles/remus100.py)
  W: 304.4043       # N, = m g with g = 9.81 (neutral buoyancy: W = B), Fossen MSS
  B: 304.4043       # N, = W (neutrally buoyant), Fossen MSS
  Iyy: 4.04         # kg m^2, Fossen MSS
  xg: 0.0           # m, Fossen MSS (CG below the CB)
  zg: 0.020006      # m, from BG W = 6.09 N m: 6.09 / 304.4043, Fossen MSS
  xb: 0.0           # m, origin at the CB
  zb: 0.0           # m, origin at the CB
  Zwd: -29.4        # kg, Fossen MSS
  Zqd: 0.0          # kg m, Fossen MSS (Zqd = Mwd = 0)
  Mwd: 0.0          # kg m, Fossen MSS
  Mqd: -3.43        # kg m^2, Fossen MSS
  Zww: 0.0          # kg/m, ASSUMED: linearised at w = 0 (its cross-flow drag has no derivative there)
  Zqq: 0.0          # Fossen MSS: no quadratic pitch-rate term in heave
  Mww: 0.0          # kg, Fossen MSS: Munk moment removed
  Mqq: 0.0          # Fossen MSS: no quadratic pitch damping (linear, in Muq)
  Zuw: -37.078      # kg/m, Z_w = -57.1 N s/m at u = 1.54: -57.1 / 1.54, Fossen MSS
  Zuq: 0.009        # kg, Z_q = 47.8 incl. m u: 47.8 / 1.54 - 31.03, Fossen MSS
  Muw: 0.0          # kg, Fossen MSS: Munk moment removed (M_w = 0)
  Muq: -7.0065      # kg m, linear pitch damping M_q = -10.79 at u = 1.54: -10.79 / 1.54, Fossen MSS
  Zuuds: -4.7647    # kg/m, Z_delta = -11.3 N/rad at u = 1.54: -11.3 / 1.54^2, Fossen MSS
  Muuds: -3.8202    # kg, M_delta = -9.06 N m/rad at u = 1.54: -9.06 / 1.54^2, Fossen MSS
  u: 1.54           # m/s, the speed the facts were measured at (Fossen, Python Vehicle Simulator, vehicles/remus100.py)
  delta_max_deg: 13.6  # deg, ASSUMED: Prestero's limit kept (the MSS fins reach 15 deg) so a batch shares one limit
  length: 1.6       # m, Fossen MSS remus100.py (L = 1.6)
  diameter: 0.19    # m, Fossen MSS remus100.py
