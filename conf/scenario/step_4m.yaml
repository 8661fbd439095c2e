# Large depth step (4 m), otherwise as qu2025_step: the guidance asks for large pitch angles and the
# elevator saturates. Part of the ranking suite (conf/suite/ranking.yaml).
_target_: bench.scenario.Scenario
name: step_4m
kind: step
duration: 120.0
final_window: 60.0
z0: 0.0
amplitude: 4.0
t_step: 0.0
