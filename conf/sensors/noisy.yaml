# Sensor noise from the paper's stated accuracies, taken as one-sigma (ASSUMED reading):
# depth gauge better than 2 mm, IMU angle better than 0.5 deg. Gyro: ASSUMED 0.1 deg/s.
_target_: plants.sensors.Sensors
depth_std: 0.002
pitch_std_deg: 0.5
gyro_std_deg_s: 0.1
ideal: false
seed_base: 2025
