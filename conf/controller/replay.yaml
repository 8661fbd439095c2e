# Open-loop replay of an elevator signal from a CSV (columns t [s], delta_s [rad]).
# No gains. file: null plays the bundled doublet controllers/data/elevator_doublet.csv.
_target_: controllers.replay.Replay
file: null
relative_to_trim: true   # add the trim elevator (the bundled file is a deviation from trim)
