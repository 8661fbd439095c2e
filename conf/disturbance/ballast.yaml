# Ballast water (REFERENCES.md section 5). No source gives a magnitude: ASSUMED values,
# chosen before any method was run: onset after the step has settled, 5 s fill, 1.5 % of
# the vehicle mass, tank a quarter length forward of the CB (pitches the nose down).
_target_: plants.disturbances.Ballast
onset: 70.0
fill_time: 5.0
mass_fraction: 0.015
x_fraction: 0.25
z_tank: 0.0
