# Ballast water taken on at a tank forward of the CB, with Prestero's (2001) hydrostatics
# (docs/references.md#disturbance-and-sensors).  No source gives a magnitude: every value is
# ASSUMED, chosen before any method was run.
_target_: plants.disturbances.Ballast
onset: 70.0          # s, ASSUMED: after the 2 m step of the default scenario has settled
fill_time: 5.0       # s, ASSUMED: a short linear fill, close to a step but smooth
mass_fraction: 0.015 # of the vehicle mass, ASSUMED: inside 1-3 %, steady elevator need within half the limit
x_fraction: 0.25     # of the length forward of the CB, ASSUMED: a forward tank pitches the nose down
z_tank: 0.0          # m below the CB, ASSUMED: tank on the centre line
