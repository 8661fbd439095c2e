# A second ballast-water case for the ranking suite (conf/suite/ranking.yaml), ASSUMED like
# ballast.yaml and fixed before any method was scored: a smaller mass (1 % of the vehicle mass,
# against 1.5 %) taken on later (from t = 90 s, against 70 s), in the same forward tank, filling
# over 5 s. Both cases lie inside the final 60 s scoring window of a 120 s run.
_target_: plants.disturbances.Ballast
onset: 90.0          # s, ASSUMED: later than ballast.yaml, still inside the final 60 s window
fill_time: 5.0       # s, ASSUMED: the same short linear fill as ballast.yaml
mass_fraction: 0.010 # of the vehicle mass, ASSUMED: smaller than ballast.yaml's 1.5 %, a second size
x_fraction: 0.25     # of the length forward of the CB, ASSUMED: the same forward tank as ballast.yaml
z_tank: 0.0          # m below the CB, ASSUMED: tank on the centre line as in ballast.yaml
