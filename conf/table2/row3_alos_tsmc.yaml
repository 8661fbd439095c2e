# @package _global_
# Qu et al. (2025) Table 2 row: ALOS + TSMC, without disturbance.
defaults:
  - override /guidance: alos
  - override /controller: tsmc
  - override /disturbance: none
