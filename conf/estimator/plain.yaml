# Plain estimator: value = measured sample; rate = gyro when the channel has one (pitch),
# otherwise a first-order low-pass (time constant tau, ZOH-discretised) of the one-step
# backward difference (depth).
# Gain provenance:
#   tau = 0.5 s : ASSUMED: about the span of the proposed differentiator's quadratic fit
#                 (k = 10 samples = 0.45 s at h = 0.05 s), so both average the depth noise over a
#                 similar window.
_target_: estimators.plain.Plain
tau: 0.5
