# depthbench's --help page (Hydra's help template; bench.app.main selects it when --help is asked).
# ${depthbench.options:<group>} lists a group's options (depthbench's conf/ and installed plug-ins'),
# registered by bench.helptext; the defaults shown (${seeds}, ...) are read from the composed config.
# tests/test_help.py checks that every user-facing group and top-level key has its line here.
app_name: depthbench
header: ""
footer: ""
template: |
  depthbench: benchmark of depth-tracking guidance laws and pitch controllers for torpedo AUVs

  Usage
    depthbench [key=value ...]             one job: the paper's cascade on REMUS 100 unless told otherwise
    depthbench -m key=a,b [key=c,d ...]    a sweep over every combination (a report at the end)
    depthbench -m +experiment=table2       the paper's Table 2 rows; +experiment=matrix: every pair

  Config groups: group=option (now: the current choice)
    plant          vehicle model (now: ${hydra:runtime.choices.plant}): ${depthbench.options:plant}
    guidance       guidance law, pitch reference from the depth error (now: ${hydra:runtime.choices.guidance}): ${depthbench.options:guidance}
    controller     pitch controller, elevator command (now: ${hydra:runtime.choices.controller}): ${depthbench.options:controller}
    estimator      state estimator of the errors and their rates (now: ${hydra:runtime.choices.estimator}): ${depthbench.options:estimator}
    scenario       depth reference (now: ${hydra:runtime.choices.scenario}): ${depthbench.options:scenario}
    disturbance    ballast-water disturbance (now: ${hydra:runtime.choices.disturbance}): ${depthbench.options:disturbance}
    sensors        sensor noise (now: ${hydra:runtime.choices.sensors}): ${depthbench.options:sensors}
    gains          gain set (now: ${hydra:runtime.choices.gains}): paper (documented defaults) | tuned (docs/tuning.md)
    population     members (vehicle x scenario) to run, docs/populations.md (now: ${hydra:runtime.choices.population}): ${depthbench.options:population}
    +experiment    a predefined sweep, with -m: ${depthbench.options:experiment}

  Keys: key=value (now: the current value)
    seeds          runs per job, seed indices 0..seeds-1, the same noise for every method (now: ${seeds})
    h              control period in s (now: ${h})
    log            signals kept: all | metrics (what the indices need, less memory) | none (now: ${log})
    log_every      keep every n-th control instant (now: ${log_every})
    log_dtype      storage type of the logs: float64 | float32, half the memory (now: ${log_dtype})
    verbose        console: 0 headline table, verdicts, files | 1 adds each job's indices | 2 adds logs (now: ${verbose})
    plot           a run's figure.png and a sweep's sweep_figure.png (now: ${plot})
    report_figures the sweep report's figures (now: ${report_figures})
    save_trajectory  also write every signal of every run, trajectory.parquet (now: ${save_trajectory})
    results_dir    where runs and sweeps are written (now: ${results_dir})
    force          recompute the jobs a resumed sweep would reuse (now: ${force})
    envelope       divergence bounds: envelope.max_pitch_deg (now: ${envelope.max_pitch_deg}), envelope.max_depth_error in m (now: ${envelope.max_depth_error})
    any parameter by its path, e.g. guidance.tf=6 controller.tc=5 plant.params.Mqq=-9.4
    (depthbench --cfg job prints every value; depthbench --info searchpath where configs come from)

  Other commands (each with --help)
    depthbench-report   tables, figures, report page and HTML from stored results; --compare two sweeps
    depthbench-claims   the paper's claims checked with statistics
    depthbench-tune     equal-budget tuning of the gain sets
    depthbench-perf     engine speed and memory

  Docs: docs/*.md (the site: mkdocs serve). Hydra's own flags: depthbench --hydra-help
