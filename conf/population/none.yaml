# The default: no population, a single nominal member (existing results are unchanged).
name: none
size: 1
seed: 0
description: one nominal member (the configured plant, scenario and disturbance)
