# Sinusoidal depth profile: 2 m mean, 1 m amplitude, 60 s period; indices over the final 60 s.
_target_: bench.scenario.Scenario
name: sine
kind: sine
duration: 180.0
final_window: 60.0
z0: 0.0
offset: 2.0
amplitude: 1.0
period: 60.0
