# Sensor noise from the paper's stated accuracies, taken as one-sigma white noise
# (docs/references.md#disturbance-and-sensors).
_target_: plants.sensors.Sensors
depth_std: 0.002       # m, Qu et al. (2025): depth gauge better than 2 mm, read as one sigma (ASSUMED reading)
pitch_std_deg: 0.5     # deg, Qu et al. (2025): IMU angle better than 0.5 deg, read as one sigma
gyro_std_deg_s: 0.1    # deg/s, ASSUMED: not stated in the paper, a typical MEMS gyro figure
ideal: false
seed_base: 2025
