# Single-cost tuned set, written by depthbench-tune (docs/tuning.md); do not edit by hand.
# Regenerate every set with: depthbench-tune --all --write
# gains=tuned reads conf/gains/tuned/ (selected from the fronts); a copy of this set stands in
# there, labelled, only where a pair has no front.
guidance:
  lookahead: 1.123
controller:
  beta: 0.3076
  k: 3.098
  phi: 3.065
provenance:
  command: depthbench-tune --all
  cost:
    formula: 'mean|z - z_ref| + w_rate * mean|d(delta)/dt| + w_sat * (time at the
      elevator limit) / T; diverged: fixed; mean over the tuning seeds'
    unit: m
    w_rate_m_s_per_rad: 0.5729577951308232
    w_sat_m: 0.2
    diverged_cost_m: 100.0
  budget_simulations: 5120
  simulations: 5120
  population: 64
  generations: 40
  optimiser: scipy.optimize.differential_evolution (scipy 1.17.1)
  optimiser_settings:
    strategy: best1bin
    mutation:
    - 0.5
    - 1.0
    recombination: 0.7
    tol: 0.0
    atol: 0.0
    polish: false
    updating: deferred
    vectorized: true
  optimiser_seed: 0
  initial_population: Latin hypercube (scipy.stats.qmc, same seed), member 0 = the
    paper defaults
  tuning_scenario:
  - scenario=tuning_step
  - disturbance=ballast_tuning
  tuning_seeds:
  - 1000
  - 1001
  search_boxes:
    guidance.lookahead:
    - 0.5
    - 20.0
    - log
    controller.beta:
    - 0.001
    - 10.0
    - log
    controller.k:
    - 0.01
    - 100.0
    - log
    controller.phi:
    - 0.001
    - 100.0
    - log
  paper_cost: 2.059245
  best_cost: 0.268239
  final_cost: 0.268234
  final_cost_note: cost of the rounded values below on the tuning scenario and seeds
  code_version:
    depthbench: 0.1.0
    git_commit: 425820b7a8e7daf4f2403071faf70f7d6f41bae2
    git_dirty: false
  date: '2026-12-15T09:57:59Z'
  wall_seconds: 16.34
  simulation_seconds: 15.98
