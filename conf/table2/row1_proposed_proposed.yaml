# @package _global_
# Qu et al. (2025) Table 2 row: proposed guidance + proposed controller, with disturbance.
defaults:
  - override /guidance: proposed
  - override /controller: proposed
  - override /disturbance: ballast
