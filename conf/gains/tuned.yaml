# @package _global_
# Gain set "tuned": the guidance and controller parameters come from
# conf/gains/tuned/<plant>/<guidance>-<controller>.yaml, found by depthbench-tune with one cost, one
# budget and one optimiser for every pair (docs/tuning.md).  Explicit overrides such as
# controller.kp=1 still win.  bench.gains.apply_gain_set merges the file when the job is built.
gains: tuned
