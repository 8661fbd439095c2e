"""Equal-budget tuning: one cost, one budget and one optimiser for every guidance x controller pair.

``depthbench-tune`` (:mod:`bench.tune.cli`) tunes the free parameters of a
pair on a tuning scenario distinct from the evaluation one and freezes the
result in ``conf/gains/tuned/<plant>/<guidance>-<controller>.yaml``; see
``docs/tuning.md``.
"""
