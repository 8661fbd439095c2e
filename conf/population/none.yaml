# The default: no population, a single nominal member (existing results are unchanged).
name: none
size: 1
seed: 0
description: one nominal member (the configured plant, scenario and disturbance)
chunks: 1   # split the members into this many jobs (docs/populations.md)
chunk: 0    # this job's part, 0 .. chunks - 1
