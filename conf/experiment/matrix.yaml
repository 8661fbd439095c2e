# @package _global_
# Every guidance law x every closed-loop controller on the default scenario, 10 seeds each:
#   depthbench -m +experiment=matrix                      (default plant)
#   depthbench -m +experiment=matrix plant=remus100,qu_prototype
# Gains are each method's documented defaults (see conf/guidance, conf/controller).
# The combined table lands in the sweep folder as sweep_table.{txt,csv,parquet}.
#
# The lists come from the registries, not from this file: ${depthbench.matrix:guidance} is the
# comma-separated GUIDANCE.matrix_names() (bench.registry), that is every built-in and every
# installed plug-in (entry points, see README "Add your own method") except those whose class sets
# in_matrix = False (the open-loop replay controller). The resolver is registered by bench.api, so
# any sweeper sees the lists (hydra/sweeper=basic too). To sweep a subset, give the list on the
# command line, which wins over these params (as bench.report.reference does for the built-ins):
#   depthbench -m +experiment=matrix controller=pd,adrc
seeds: 10
plot: false
hydra:
  sweeper:
    params:
      guidance: ${depthbench.matrix:guidance}
      controller: ${depthbench.matrix:controller}
