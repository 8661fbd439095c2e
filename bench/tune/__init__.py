"""Equal-budget tuning: one cost, one budget and one optimiser for every guidance x controller pair.

``depthbench-tune`` (:mod:`bench.tune.cli`) tunes the free parameters of a
pair on a tuning scenario distinct from the evaluation one and freezes the
result in ``conf/gains/single_cost/<plant>/<guidance>-<controller>.yaml``; ``--fronts``
finds each pair's tracking-effort front (NSGA-II, two objectives) and freezes it in
``conf/gains/fronts/``, from which ``gains=tuned`` (``conf/gains/tuned/``) is selected; see
``docs/tuning.md``.
"""
