# depthbench on a Slurm cluster: Hydra's submitit launcher (pip install "depthbench[slurm]"),
# one depthbench job per Slurm task (docs/scaling.md):
#   depthbench -m +experiment=matrix hydra/launcher=slurm hydra.launcher.partition=<yours>
# Every option of hydra/launcher=submitit_slurm can be overridden the same way.
defaults:
  - submitit_slurm

timeout_min: 60          # per job; raise it for large seed counts or long scenarios
cpus_per_task: 1         # a job's closed loop runs on one core (threads only for very large batches)
mem_gb: 4                # logs grow with seeds x signals x steps: see bench.simulate.simulate, Notes
tasks_per_node: 1
nodes: 1
array_parallelism: 64    # at most this many jobs of a sweep run at once
