# Ballast water of the tuning scenario (docs/tuning.md), NOT the evaluation disturbance
# (conf/disturbance/ballast.yaml: 1.5 % of the mass from t = 70 s).  Chosen before any tuning was
# run: a larger take-on (2 % of the mass) at another onset (t = 45 s, after a 3 m step has had time
# to settle, so that the 100 s run scores step and rejection), same 5 s fill and tank position.
_target_: plants.disturbances.Ballast
onset: 45.0
fill_time: 5.0
mass_fraction: 0.02
x_fraction: 0.25
z_tank: 0.0
