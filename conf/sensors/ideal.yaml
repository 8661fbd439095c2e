# Noise-free sensors.
_target_: plants.sensors.Sensors
ideal: true
seed_base: 2025
