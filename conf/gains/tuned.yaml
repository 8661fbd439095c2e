# @package _global_
# Gain set "tuned": the guidance and controller parameters come from
# conf/gains/tuned/<plant>/<guidance>-<controller>.yaml, found by depthbench-tune with one cost, one
# budget and one optimiser for every pair (docs/tuning.md).  Explicit overrides such as
# controller.kp=1 still win.  bench.gains.apply_gain_set merges the file when the job is built.
gains: tuned
# tuned_effort: null = the committed set (conf/gains/tuned/, selected from the pair's tracking-effort
# front at the default level, or a single-cost set where no front exists); a number L (deg/s) selects
# the front point with the least tuning depth AAE among those with mean elevator slew rate <= L
# (conf/gains/fronts/, docs/tuning.md).
tuned_effort: null
