# depthbench's sweeper (hydra_plugins/depthbench_sweeper): Hydra's basic sweeper, composing each
# job's configuration once instead of twice. Same options as hydra/sweeper/basic; selected in
# config.yaml. `hydra/sweeper=basic` on the command line gives Hydra's own sweeper back.
_target_: hydra_plugins.depthbench_sweeper.depthbench_sweeper.DepthbenchSweeper
max_batch_size: null
params: null
