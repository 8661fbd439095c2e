# Ballast water of the tuning scenario of depthbench-tune (docs/tuning.md), NOT an evaluation
# disturbance (conf/disturbance/ballast.yaml: 1.5 % of the mass from t = 70 s).  Every value is
# ASSUMED, chosen before any tuning was run: another size and onset than the evaluation's, so that
# a tuned set is not fitted to the scored disturbance.
_target_: plants.disturbances.Ballast
onset: 45.0          # s, ASSUMED: after a 3 m step has had time to settle within the 100 s tuning run
fill_time: 5.0       # s, ASSUMED: the evaluation's short linear fill (docs/tuning.md)
mass_fraction: 0.02  # of the vehicle mass, ASSUMED: larger than the evaluation's 1.5 %, inside 1-3 %
x_fraction: 0.25     # of the length forward of the CB, ASSUMED: the evaluation's forward tank (docs/tuning.md)
z_tank: 0.0          # m below the CB, ASSUMED: tank on the centre line, as the evaluation's
