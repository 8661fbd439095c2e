# @package _global_
# Qu et al. (2025) Table 2 row: proposed guidance + PD, with disturbance.
defaults:
  - override /guidance: proposed
  - override /controller: pd
  - override /disturbance: ballast
