# @package _global_
# Gain set "paper" (the default): every method keeps the documented defaults of its own config
# file (conf/guidance/, conf/controller/; the shared rule of controllers/tuning.py).
gains: paper
