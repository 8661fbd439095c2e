# PID pitch controller with back-calculation anti-windup (Astrom & Hagglund 2006).
# Gain provenance (default = the shared bandwidth rule, chosen before any result was seen):
#   kp, ki, kd = null : computed in reset() from the plant, see controllers/tuning.py.  Closed loop
#                   on theta_ddot = b delta_s placed at (s + omega)^3 (Gao 2003): kp = -3 omega^2/b,
#                   ki = -omega^3/b, kd = -3 omega/b, b = plant.params.pitch_input_gain(),
#                   omega = 0.174 rad/s so that the -3 dB bandwidth equals the proposed
#                   controller's (0.680 rad/s at tc = 9 s, sigma = 1/tc).
#   tt = null     : tracking time constant sqrt(Ti Td) (Astrom & Hagglund's rule), 9.94 s here.
#   d0 = trim     : shared rule for every integrating controller: start bumpless at trim.
_target_: controllers.pid.PID
kp: null
ki: null
kd: null
tt: null
d0: trim
bandwidth_tc: 9.0       # the proposed controller's tc (paper value) whose bandwidth the rule matches
bandwidth_sigma: null   # null = 1/tc, the proposed controller's sigma rule
