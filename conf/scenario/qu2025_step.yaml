# Qu et al. (2025) Fig. 3/4 experiment: 2 m depth step, trimmed and level at 0 m,
# 120 s, indices over the final 60 s.
_target_: bench.scenario.Scenario
name: qu2025_step
kind: step
duration: 120.0
final_window: 60.0
z0: 0.0
amplitude: 2.0
t_step: 0.0
