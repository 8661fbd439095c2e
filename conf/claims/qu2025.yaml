# Claims of Qu et al. (2025), "Cascaded guidance, state estimation, and control for depth tracking of
# underactuated autonomous underwater vehicles", Communications Engineering, checked on our plants.
# Format: docs/claims.md.  Check: depthbench-claims (full tier), depthbench-claims --fast (CI).
seeds: 20
fast:
  seeds: 8
  plants: [remus100]
claims:
  - id: depth-ranking
    sentence: >-
      Compared to the ALOS guidance, the data listed in Table 2 demonstrate that the proposed guidance
      system with PD controller and proposed controller exhibited superior performance in the
      depth-tracking task. [...] the proposed method outperformed them in the depth-tracking control
      task with the AAE of 1.3 cm
    source: Qu et al. (2025), Results, "Performance comparison of selected methods", Table 2
    plants: [remus100, qu_prototype]
    gains: [paper, tuned]
    scenarios: [suite:ranking]
    metric: {signal: depth, index: AAE}
    direction: lower
    methods:
      - proposed+proposed+proposed
      - proposed+pd+proposed
      - [alos+tsmc+proposed, alos+adrc+proposed]
    test: friedman
    alpha: 0.05
    min_effect: 0.5
    expected: pending
  - id: pitch-ranking
    sentence: >-
      In comparison to the PD, TSMC, and ADRC methods, the proposed control method exhibited a faster
      convergence rate, higher tracking accuracy, and reduced overshoot.
    source: Qu et al. (2025), Results, "Performance comparison of selected methods", Fig. 4, Table 2
    plants: [remus100, qu_prototype]
    gains: [paper, tuned]
    scenarios: [suite:ranking]
    metric: {signal: pitch, index: AAE}
    direction: lower
    methods:
      - proposed+proposed+proposed
      - [proposed+pd+proposed, alos+tsmc+proposed, alos+adrc+proposed]
    test: friedman
    alpha: 0.05
    min_effect: 0.5
    expected: pending
  - id: proposed-guidance-beats-alos
    sentence: >-
      Compared to the ALOS guidance, the data listed in Table 2 demonstrate that the proposed guidance
      system with PD controller and proposed controller exhibited superior performance in the
      depth-tracking task.
    source: Qu et al. (2025), Results, "Performance comparison of selected methods", Table 2
    plants: [remus100, qu_prototype]
    gains: [paper, tuned]
    scenarios: [qu2025_step/ballast, qu2025_step/none]
    metric: {signal: depth, index: AAE}
    direction: lower
    methods:
      - [proposed+proposed+proposed, proposed+pd+proposed]
      - [alos+tsmc+proposed, alos+adrc+proposed]
    test: wilcoxon
    alpha: 0.05
    min_effect: 0.5
    expected: pending
  - id: proposed-beats-alos-depth-mae
    sentence: >-
      Compared to ALOS guidance with TSMC and ADRC control methods, the proposed method outperformed
      them in the depth-tracking control task with the AAE of 1.3 cm, the SDE of 1.6 cm, and the MAE
      of 6.1 cm.
    source: Qu et al. (2025), Results, "Performance comparison of selected methods", Table 2
    plants: [remus100, qu_prototype]
    gains: [paper, tuned]
    scenarios: [qu2025_step/ballast]
    metric: {signal: depth, index: MAE}
    direction: lower
    methods:
      - proposed+proposed+proposed
      - [alos+tsmc+proposed, alos+adrc+proposed]
    test: wilcoxon
    alpha: 0.05
    min_effect: 1.0
    expected: pending
  - id: faster-pitch-convergence
    sentence: >-
      In comparison to the PD, TSMC, and ADRC methods, the proposed control method exhibited a faster
      convergence rate
    source: Qu et al. (2025), Results, "Performance comparison of selected methods", Fig. 4
    plants: [remus100, qu_prototype]
    gains: [paper, tuned]
    scenarios: [qu2025_step/ballast]
    metric: {signal: convergence, index: controller}
    direction: lower
    methods:
      - proposed+proposed+proposed
      - [proposed+pd+proposed, alos+tsmc+proposed, alos+adrc+proposed]
    test: wilcoxon
    alpha: 0.05
    min_effect: 1.0
    expected: pending
  - id: less-overshoot
    sentence: >-
      In comparison to the PD, TSMC, and ADRC methods, the proposed control method exhibited [...]
      reduced overshoot.
    source: Qu et al. (2025), Results, "Performance comparison of selected methods", Fig. 4
    plants: [remus100, qu_prototype]
    gains: [paper, tuned]
    scenarios: [qu2025_step/ballast]
    metric: {signal: depth, index: overshoot}
    direction: lower
    methods:
      - proposed+proposed+proposed
      - [proposed+pd+proposed, alos+tsmc+proposed, alos+adrc+proposed]
    test: wilcoxon
    alpha: 0.05
    min_effect: 1.0
    expected: pending
  - id: tf-ordering
    sentence: >-
      The depth-tracking guidance results in the first subplot verified that the longer the planning
      time duration tf was set, the slower the depth-tracking guided convergence rate became.
    source: Qu et al. (2025), Results, "Proposed guidance based on a second-order depth-tracking kinematic system", Fig. 3
    plants: [remus100, qu_prototype]
    gains: [paper, tuned]
    scenarios: [qu2025_step/ballast]
    metric: {signal: depth, index: settling_time}
    direction: lower
    methods: [proposed+proposed+proposed]
    parameter: {name: guidance.tf, values: [6, 10, 13]}
    test: wilcoxon
    alpha: 0.05
    min_effect: 1.0
    expected: pending
  - id: tf-ordering-noiseless
    sentence: >-
      Moreover, the system's convergence rate is governed by the planning time duration tf. The longer
      the planning time duration tf is set, the slower the convergence rate of the depth-tracking system
      becomes.
    source: Qu et al. (2025), Methods, stability analysis of the depth-tracking guidance system
    plants: [remus100, qu_prototype]
    gains: [paper, tuned]
    scenarios: [qu2025_step/none]
    sensors: ideal
    metric: {signal: depth, index: settling_time}
    direction: lower
    methods: [proposed+proposed+proposed]
    parameter: {name: guidance.tf, values: [6, 10, 13]}
    test: inequality
    alpha: 0.05
    min_effect: 1.0
    expected: pending
  - id: tf6-oscillates
    sentence: >-
      Under reversed sequencing (tf = 6 s < tc = 9 s), the guidance system was forced to converge prior
      to pitch-tracking stabilization. This disordered convergence introduced dynamic coupling from the
      pitch-tracking control into the depth-tracking guidance, generating oscillations in depth tracking
      results.
    source: Qu et al. (2025), Results, "Proposed guidance based on a second-order depth-tracking kinematic system", Fig. 3
    plants: [remus100, qu_prototype]
    gains: [paper, tuned]
    scenarios: [qu2025_step/ballast]
    metric: {signal: verdict, index: oscillates}
    direction: higher
    methods: [proposed+proposed+proposed]
    parameter: {name: guidance.tf, values: [6]}
    test: share
    threshold: 0.5
    alpha: 0.05
    min_effect: 0.0
    expected: pending
  - id: tf10-13-no-oscillation
    sentence: >-
      The guidance system's planning time durations with tf = 10 s and tf = 13 s were specifically
      configured to exceed the controller's tc = 9 s [...] The depth-tracking results in the left
      subplots of Fig. 3 demonstrate stable convergence after 20 s
    source: Qu et al. (2025), Results, "Proposed guidance based on a second-order depth-tracking kinematic system", Fig. 3
    plants: [remus100, qu_prototype]
    gains: [paper, tuned]
    scenarios: [qu2025_step/ballast]
    metric: {signal: verdict, index: oscillates}
    direction: lower
    methods: [proposed+proposed+proposed]
    parameter: {name: guidance.tf, values: [[10, 13]]}
    test: share
    threshold: 0.5
    alpha: 0.05
    min_effect: 0.0
    expected: pending
  - id: pitch-converges-near-20s
    sentence: >-
      Analysis of the second subplot indicates that the pitch-tracking errors consistently achieved
      synchronous convergence at approximately 20 s, even when the depth-tracking guidance system
      employed different planning time durations.
    source: Qu et al. (2025), Results, "Proposed controller based on a second-order pitch-tracking dynamic system", Fig. 3
    plants: [remus100, qu_prototype]
    gains: [paper, tuned]
    scenarios: [qu2025_step/ballast]
    metric: {signal: convergence, index: controller}
    direction: lower
    methods: [proposed+proposed+proposed]
    parameter: {name: guidance.tf, values: [[6, 10, 13]]}
    test: within
    target: 20.0
    alpha: 0.05
    min_effect: 5.0
    expected: pending
  - id: estimator-converges-first
    sentence: >-
      As illustrated in Fig. 1, state estimation should converge first to offer the depth-tracking
      guidance and the pitch-tracking control with precise feedback states.
    source: Qu et al. (2025), Introduction, Fig. 1; Results, "Noise-filtering differentiator", Fig. 4
    plants: [remus100, qu_prototype]
    gains: [paper, tuned]
    scenarios: [qu2025_step/ballast]
    metric: {signal: convergence, index: estimator_first}
    direction: higher
    methods: [proposed+proposed+proposed]
    test: share
    threshold: 0.5
    alpha: 0.05
    min_effect: 0.0
    expected: pending
  - id: temporal-sequencing
    sentence: >-
      It thereby enables a decoupling control strategy characterized by a temporal convergence
      sequence: state estimation converges first, pitch-tracking control follows, and depth-tracking
      guidance finally converges.
    source: Qu et al. (2025), Introduction, Fig. 1
    plants: [remus100, qu_prototype]
    gains: [paper, tuned]
    scenarios: [qu2025_step/ballast]
    metric: {signal: convergence, index: ordered}
    direction: higher
    methods: [proposed+proposed+proposed]
    test: share
    threshold: 0.5
    alpha: 0.05
    min_effect: 0.0
    expected: pending
