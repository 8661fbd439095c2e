# @package _global_
# The four rows of Qu et al. (2025) Table 2, on our shared plant and scenario, 10 seeds:
#   depthbench -m +experiment=table2            (add plant=qu_prototype for the other plant)
# Rows (conf/table2/): proposed+proposed and proposed+PD with the ballast disturbance,
# ALOS+TSMC without it, ALOS+ADRC with it -- the disturbance settings the paper reports.
seeds: 10
plot: true
hydra:
  sweeper:
    params:
      +table2: row1_proposed_proposed,row2_proposed_pd,row3_alos_tsmc,row4_alos_adrc
