# @package _global_
# Qu et al. (2025) Table 2 row: ALOS + ADRC, with disturbance.
defaults:
  - override /guidance: alos
  - override /controller: adrc
  - override /disturbance: ballast
