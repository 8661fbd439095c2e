# Proposed noise-filtering differentiator, Qu et al. (2025) Eqs. 14-19
# (docs/references.md#proposed-differentiator-qu-14-19--estimatorsdifferentiatorpy).
# Gain provenance:
#   td       = 2 s : Qu et al. (2025), the paper's value.
#   k        = 10  : samples in the quadratic fit; not given in the paper.  ASSUMED: 0.45 s at
#                    h = 0.05 s, short against td while averaging the sensor noise.
#   n_filter = 10  : samples N in the acceleration regression.  ASSUMED: the same reasoning as k.
_target_: estimators.differentiator.Differentiator
td: 2.0
k: 10
n_filter: 10
