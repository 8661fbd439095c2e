# No external disturbance.
_target_: plants.disturbances.no_disturbance
