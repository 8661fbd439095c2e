# Staircase: +1 m, +2 m, +3 m, back to +2 m every 40 s; indices over the final 40 s.
_target_: bench.scenario.Scenario
name: staircase
kind: staircase
duration: 160.0
final_window: 40.0
z0: 0.0
levels: [1.0, 2.0, 3.0, 2.0]
times: [0.0, 40.0, 80.0, 120.0]
