# Small depth step (1 m), otherwise as qu2025_step: the near-linear regime, where the elevator
# stays far from its limit. Part of the ranking suite (conf/suite/ranking.yaml).
_target_: bench.scenario.Scenario
name: step_1m
kind: step
duration: 120.0
final_window: 60.0
z0: 0.0
amplitude: 1.0
t_step: 0.0
