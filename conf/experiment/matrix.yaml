# @package _global_
# Every guidance law x every closed-loop controller on the default scenario, 10 seeds each:
#   depthbench -m +experiment=matrix                      (default plant)
#   depthbench -m +experiment=matrix plant=remus100,qu_prototype
# Gains are each method's documented defaults (see conf/guidance, conf/controller).
# The combined table lands in the sweep folder as sweep_table.{txt,csv,parquet}.
seeds: 10
plot: false
hydra:
  sweeper:
    params:
      guidance: proposed,los,ilos,alos
      controller: proposed,pd,pid,tsmc,adrc
