# Tuning scenario of depthbench-tune (docs/tuning.md), NOT an evaluation scenario: every method is
# tuned here and scored on qu2025_step, so a tuned gain set cannot be fitted to the scored run.
# Differences from qu2025_step, chosen before any tuning was run:
#   3 m step instead of 2 m (another operating point: more saturation, larger attack angles);
#   100 s instead of 120 s (budget: the cost covers the whole run, step and disturbance);
#   used with disturbance=ballast_tuning (another size and onset) and seed indices 1000-1001
#   (the evaluation uses seeds 0-9).
_target_: bench.scenario.Scenario
name: tuning_step
kind: step
duration: 100.0
final_window: 40.0   # only for depthbench runs of this scenario; the tuning cost uses the whole run
z0: 0.0
amplitude: 3.0
t_step: 0.0
