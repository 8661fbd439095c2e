# Scenario population on the nominal vehicle: step sizes and directions, start depths, sensor
# noise levels (choices: members sharing them run in one batch), ballast size, tank position
# (per run) and onset (choices). Actuator on.
name: scenarios
size: 200
seed: 2323
description: steps of 1, 2, 4 m down and 2 m up, start 0 or 20 m, noise x0.5/1/2, ballast 0-3 %
scenario:
  amplitude: {choices: [1.0, 2.0, 4.0, -2.0]}
  z0: {choices: [0.0, 20.0]}
  noise_scale: {choices: [0.5, 1.0, 2.0]}
ballast:
  mass_fraction: {uniform: [0.0, 0.03]}
  x_fraction: {uniform: [-0.4, 0.4]}
  onset: {choices: [50.0, 70.0, 90.0]}
actuator: {rate_limit_deg: 30.0, servo_tau: 0.1}
chunks: 1   # split the members into this many jobs (docs/populations.md)
chunk: 0    # this job's part, 0 .. chunks - 1
