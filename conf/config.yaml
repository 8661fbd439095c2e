# depthbench: the default job runs the paper's cascade (Qu et al. 2025) on the published
# REMUS 100 model, 2 m depth step with ballast-water disturbance and sensor noise, 10 seeds.
# depthbench --help shows conf/hydra/help/depthbench.yaml: bench.app.main selects it (hydra/help=depthbench)
# only for the help, since composing its template costs about a tenth of every composition.
defaults:
  - plant: remus100
  - guidance: proposed
  - controller: proposed
  - estimator: proposed
  - scenario: qu2025_step
  - disturbance: ballast
  - sensors: noisy
  - gains: paper        # gain set: paper (documented defaults) | tuned (conf/gains/tuned/, docs/tuning.md)
  - population: none    # members (vehicle x scenario) to run: none = the configured one (docs/populations.md)
  - override hydra/sweeper: depthbench  # the basic sweeper, composing each job once
  - _self_

seeds: 10               # number of seed indices 0..seeds-1 (common random numbers)
h: 0.05                 # control period (s); plant.dt is the RK4 sub-step
log_every: 1            # log every n-th control instant
log: all                # signals to keep: all | metrics (only what the indices need) | none
log_dtype: float64      # storage type of the logs: float64 | float32 (half the memory)
save_trajectory: false  # also write trajectory.parquet (SI units, radians)
plot: true              # write figure.png (Fig. 3 style)
report_figures: true    # a sweep's report (bench.report, <sweep>/report/) draws its figures
results_dir: results    # where runs and sweeps are written (relative to the working directory)
verbose: 0              # console: 0 headline table, verdicts, files | 1 adds each job's indices | 2 adds logs
force: false            # recompute jobs whose folder already holds a finished result (docs/scaling.md)
envelope:
  _target_: bench.envelope.Envelope
  max_pitch_deg: 80.0
  max_depth_error: 50.0

hydra:
  run:
    dir: ${results_dir}/runs/${now:%Y-%m-%d_%H-%M-%S}
  sweep:
    dir: ${results_dir}/multirun/${now:%Y-%m-%d_%H-%M-%S}
    subdir: ${hydra.job.num}
  job:
    chdir: false
    config:
      override_dirname:
        exclude_keys: [experiment, seeds, plot, report_figures, save_trajectory, results_dir, force, verbose]
  callbacks:
    aggregate_sweep:
      _target_: bench.callbacks.AggregateSweep
