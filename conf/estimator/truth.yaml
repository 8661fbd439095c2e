# Exact states (noise-free signal and rate) for ablations; no gains.
_target_: estimators.truth.Truth
