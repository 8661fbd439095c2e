# Claims of Qu et al. (2025), "Cascaded guidance, state estimation, and control for depth tracking of
# underactuated autonomous underwater vehicles", Communications Engineering, checked on our plants.
# Format: docs/claims.md.  Check: depthbench-claims (full tier), depthbench-claims --fast (CI).
seeds: 10
fast:
  seeds: 4
  plants: [remus100]
  gains: [tuned]
claims:
  - id: depth-ranking
    sentence: Compared to the ALOS guidance, the data listed in Table 2 demonstrate that the proposed guidance system
      with PD controller and proposed controller exhibited superior performance in the depth-tracking task. [...]
      the proposed method outperformed them in the depth-tracking control task with the AAE of 1.3 cm
    source: Qu et al. (2025), Results, "Performance comparison of selected methods", Table 2
    plants:
    - remus100
    - qu_prototype
    gains:
    - paper
    - tuned
    scenarios:
    - suite:ranking
    metric:
      signal: depth
      index: AAE
    direction: lower
    methods:
    - proposed+proposed+proposed
    - proposed+pd+proposed
    - - alos+tsmc+proposed
      - alos+adrc+proposed
    test: friedman
    alpha: 0.05
    min_effect: 0.5
    # COMMENT
    expected:
      remus100/paper: pending
      qu_prototype/paper: pending
      remus100/tuned: pending
      qu_prototype/tuned: pending
  - id: pitch-ranking
    sentence: In comparison to the PD, TSMC, and ADRC methods, the proposed control method exhibited a faster convergence
      rate, higher tracking accuracy, and reduced overshoot.
    source: Qu et al. (2025), Results, "Performance comparison of selected methods", Fig. 4, Table 2
    plants:
    - remus100
    - qu_prototype
    gains:
    - paper
    - tuned
    scenarios:
    - suite:ranking
    metric:
      signal: pitch
      index: AAE
    direction: lower
    methods:
    - proposed+proposed+proposed
    - - proposed+pd+proposed
      - alos+tsmc+proposed
      - alos+adrc+proposed
    test: friedman
    alpha: 0.05
    min_effect: 0.5
    fast: true
    # COMMENT
    expected:
      remus100/paper: pending
      qu_prototype/paper: pending
      remus100/tuned: pending
      qu_prototype/tuned: pending
  - id: depth-ranking-pooled
    sentence: Compared to the ALOS guidance, the data listed in Table 2 demonstrate that the proposed guidance system
      with PD controller and proposed controller exhibited superior performance in the depth-tracking task. [...]
      the proposed method outperformed them in the depth-tracking control task with the AAE of 1.3 cm
    source: Qu et al. (2025), Results, "Performance comparison of selected methods", Table 2
    plants:
    - remus100
    - qu_prototype
    pool: plants
    gains:
    - paper
    - tuned
    scenarios:
    - suite:ranking
    metric:
      signal: depth
      index: AAE
    direction: lower
    methods:
    - proposed+proposed+proposed
    - proposed+pd+proposed
    - - alos+tsmc+proposed
      - alos+adrc+proposed
    test: friedman
    alpha: 0.05
    min_effect: 0.5
    # COMMENT
    expected:
      remus100+qu_prototype/paper: pending
      remus100+qu_prototype/tuned: pending
  - id: pitch-ranking-pooled
    sentence: In comparison to the PD, TSMC, and ADRC methods, the proposed control method exhibited a faster convergence
      rate, higher tracking accuracy, and reduced overshoot.
    source: Qu et al. (2025), Results, "Performance comparison of selected methods", Fig. 4, Table 2
    plants:
    - remus100
    - qu_prototype
    pool: plants
    gains:
    - paper
    - tuned
    scenarios:
    - suite:ranking
    metric:
      signal: pitch
      index: AAE
    direction: lower
    methods:
    - proposed+proposed+proposed
    - - proposed+pd+proposed
      - alos+tsmc+proposed
      - alos+adrc+proposed
    test: friedman
    alpha: 0.05
    min_effect: 0.5
    # COMMENT
    expected:
      remus100+qu_prototype/paper: pending
      remus100+qu_prototype/tuned: pending
  - id: proposed-guidance-beats-alos
    sentence: Compared to the ALOS guidance, the data listed in Table 2 demonstrate that the proposed guidance system
      with PD controller and proposed controller exhibited superior performance in the depth-tracking task.
    source: Qu et al. (2025), Results, "Performance comparison of selected methods", Table 2
    plants:
    - remus100
    - qu_prototype
    gains:
    - paper
    - tuned
    scenarios:
    - suite:ranking
    metric:
      signal: depth
      index: AAE
    direction: lower
    methods:
    - - proposed+proposed+proposed
      - proposed+pd+proposed
    - - alos+tsmc+proposed
      - alos+adrc+proposed
    test: wilcoxon
    alpha: 0.05
    min_effect: 0.5
    # COMMENT
    expected:
      remus100/paper: pending
      qu_prototype/paper: pending
      remus100/tuned: pending
      qu_prototype/tuned: pending
  - id: proposed-beats-alos-depth-mae
    sentence: Compared to ALOS guidance with TSMC and ADRC control methods, the proposed method outperformed them
      in the depth-tracking control task with the AAE of 1.3 cm, the SDE of 1.6 cm, and the MAE of 6.1 cm.
    source: Qu et al. (2025), Results, "Performance comparison of selected methods", Table 2
    plants:
    - remus100
    - qu_prototype
    gains:
    - paper
    - tuned
    scenarios:
    - suite:ranking
    metric:
      signal: depth
      index: MAE
    direction: lower
    methods:
    - proposed+proposed+proposed
    - - alos+tsmc+proposed
      - alos+adrc+proposed
    test: wilcoxon
    alpha: 0.05
    min_effect: 1.0
    fast: true
    # COMMENT
    expected:
      remus100/paper: pending
      qu_prototype/paper: pending
      remus100/tuned: pending
      qu_prototype/tuned: pending
  - id: faster-pitch-convergence
    sentence: In comparison to the PD, TSMC, and ADRC methods, the proposed control method exhibited a faster convergence
      rate
    source: Qu et al. (2025), Results, "Performance comparison of selected methods", Fig. 4
    plants:
    - remus100
    - qu_prototype
    gains:
    - paper
    - tuned
    scenarios:
    - suite:steps
    metric:
      signal: convergence
      index: controller
    direction: lower
    methods:
    - proposed+proposed+proposed
    - - proposed+pd+proposed
      - alos+tsmc+proposed
      - alos+adrc+proposed
    test: wilcoxon
    alpha: 0.05
    min_effect: 1.0
    # COMMENT
    expected:
      remus100/paper: pending
      qu_prototype/paper: pending
      remus100/tuned: pending
      qu_prototype/tuned: pending
  - id: less-overshoot
    sentence: In comparison to the PD, TSMC, and ADRC methods, the proposed control method exhibited [...] reduced
      overshoot.
    source: Qu et al. (2025), Results, "Performance comparison of selected methods", Fig. 4
    plants:
    - remus100
    - qu_prototype
    gains:
    - paper
    - tuned
    scenarios:
    - suite:steps
    metric:
      signal: depth
      index: overshoot
    direction: lower
    methods:
    - proposed+proposed+proposed
    - - proposed+pd+proposed
      - alos+tsmc+proposed
      - alos+adrc+proposed
    test: wilcoxon
    alpha: 0.05
    min_effect: 1.0
    # COMMENT
    expected:
      remus100/paper: pending
      qu_prototype/paper: pending
      remus100/tuned: pending
      qu_prototype/tuned: pending
  - id: tf-ordering
    sentence: The depth-tracking guidance results in the first subplot verified that the longer the planning time
      duration tf was set, the slower the depth-tracking guided convergence rate became.
    source: Qu et al. (2025), Results, "Proposed guidance based on a second-order depth-tracking kinematic system",
      Fig. 3
    plants:
    - remus100
    - qu_prototype
    gains:
    - paper
    - tuned
    scenarios:
    - suite:steps
    metric:
      signal: depth
      index: settling_time
    direction: lower
    methods:
    - proposed+proposed+proposed
    parameter:
      name: guidance.tf
      values:
      - 6
      - 10
      - 13
    test: wilcoxon
    alpha: 0.05
    min_effect: 1.0
    # COMMENT
    expected:
      remus100/paper: pending
      qu_prototype/paper: pending
      remus100/tuned: pending
      qu_prototype/tuned: pending
  - id: tf-ordering-noiseless
    sentence: Moreover, the system's convergence rate is governed by the planning time duration tf. The longer the
      planning time duration tf is set, the slower the convergence rate of the depth-tracking system becomes.
    source: Qu et al. (2025), Methods, stability analysis of the depth-tracking guidance system
    plants:
    - remus100
    - qu_prototype
    gains:
    - paper
    - tuned
    scenarios:
    - qu2025_step/none
    sensors: ideal
    metric:
      signal: depth
      index: settling_time
    direction: lower
    methods:
    - proposed+proposed+proposed
    parameter:
      name: guidance.tf
      values:
      - 6
      - 10
      - 13
    test: inequality
    alpha: 0.05
    min_effect: 1.0
    fast: true
    # COMMENT
    expected:
      remus100/paper: pending
      qu_prototype/paper: pending
      remus100/tuned: pending
      qu_prototype/tuned: pending
  - id: tc-ordering-noiseless
    sentence: Similarly, longer planning durations tc lead to slower convergence rates in the pitch-tracking system.
    source: Qu et al. (2025), Methods, "Stability analysis of pitch-tracking control"
    plants:
    - remus100
    - qu_prototype
    gains:
    - paper
    - tuned
    scenarios:
    - qu2025_step/none
    sensors: ideal
    metric:
      signal: convergence
      index: controller
    direction: lower
    methods:
    - proposed+proposed+proposed
    parameter:
      name: controller.tc
      values:
      - 6
      - 9
      - 12
    test: inequality
    alpha: 0.05
    min_effect: 1.0
    # COMMENT
    expected:
      remus100/paper: pending
      qu_prototype/paper: pending
      remus100/tuned: pending
      qu_prototype/tuned: pending
  - id: tf6-oscillates
    sentence: Under reversed sequencing (tf = 6 s < tc = 9 s), the guidance system was forced to converge prior to
      pitch-tracking stabilization. This disordered convergence introduced dynamic coupling from the pitch-tracking
      control into the depth-tracking guidance, generating oscillations in depth tracking results.
    source: Qu et al. (2025), Results, "Proposed guidance based on a second-order depth-tracking kinematic system",
      Fig. 3
    plants:
    - remus100
    - qu_prototype
    gains:
    - paper
    - tuned
    scenarios:
    - suite:steps
    metric:
      signal: verdict
      index: oscillates
    direction: higher
    methods:
    - proposed+proposed+proposed
    parameter:
      name: guidance.tf
      values:
      - 6
    test: share
    threshold: 0.5
    alpha: 0.05
    min_effect: 0.0
    # COMMENT
    expected:
      remus100/paper: pending
      qu_prototype/paper: pending
      remus100/tuned: pending
      qu_prototype/tuned: pending
  - id: tf10-13-no-oscillation
    sentence: The guidance system's planning time durations with tf = 10 s and tf = 13 s were specifically configured
      to exceed the controller's tc = 9 s [...] The depth-tracking results in the left subplots of Fig. 3 demonstrate
      stable convergence after 20 s
    source: Qu et al. (2025), Results, "Proposed guidance based on a second-order depth-tracking kinematic system",
      Fig. 3
    plants:
    - remus100
    - qu_prototype
    gains:
    - paper
    - tuned
    scenarios:
    - suite:steps
    metric:
      signal: verdict
      index: oscillates
    direction: lower
    methods:
    - proposed+proposed+proposed
    parameter:
      name: guidance.tf
      values:
      - - 10
        - 13
    test: share
    threshold: 0.5
    alpha: 0.05
    min_effect: 0.0
    # COMMENT
    expected:
      remus100/paper: pending
      qu_prototype/paper: pending
      remus100/tuned: pending
      qu_prototype/tuned: pending
  - id: sequencing-mitigates-coupling
    sentence: Hereby, the predefined planning time windows for desired accelerations are set to td = 2 s for the proposed
      differentiators, tc = 9 s for the proposed pitch-tracking controller, and tf = 10 s for the proposed depth-tracking
      guidance, which satisfies td < tc < tf to mitigate the coupling effects
    source: Qu et al. (2025), Methods, "Proposed controller"; Results, Fig. 3 (tf = 6 s against 10 and 13 s)
    plants:
    - remus100
    - qu_prototype
    gains:
    - paper
    - tuned
    scenarios:
    - suite:steps
    metric:
      signal: depth
      index: SDE
    direction: lower
    methods:
    - proposed+proposed+proposed
    parameter:
      name: guidance.tf
      values:
      - - 10
        - 13
      - 6
    test: wilcoxon
    alpha: 0.05
    min_effect: 0.5
    # COMMENT
    expected:
      remus100/paper: pending
      qu_prototype/paper: pending
      remus100/tuned: pending
      qu_prototype/tuned: pending
  - id: pitch-converges-near-20s
    sentence: Analysis of the second subplot indicates that the pitch-tracking errors consistently achieved synchronous
      convergence at approximately 20 s, even when the depth-tracking guidance system employed different planning
      time durations.
    source: Qu et al. (2025), Results, "Proposed controller based on a second-order pitch-tracking dynamic system",
      Fig. 3
    plants:
    - remus100
    - qu_prototype
    gains:
    - paper
    - tuned
    scenarios:
    - suite:step_2m
    metric:
      signal: convergence
      index: controller
    direction: lower
    methods:
    - proposed+proposed+proposed
    parameter:
      name: guidance.tf
      values:
      - - 6
        - 10
        - 13
    test: within
    target: 20.0
    alpha: 0.05
    min_effect: 5.0
    # COMMENT
    expected:
      remus100/paper: pending
      qu_prototype/paper: pending
      remus100/tuned: pending
      qu_prototype/tuned: pending
  - id: pitch-converges-within-16s
    sentence: Due to the elevator's saturation, the proposed control method achieved pitch-tracking convergence within
      2 degrees after 16 s.
    source: Qu et al. (2025), Results, "Performance comparison of selected methods", Fig. 4
    plants:
    - remus100
    - qu_prototype
    gains:
    - paper
    - tuned
    scenarios:
    - suite:step_2m
    metric:
      signal: convergence
      index: controller
    direction: lower
    methods:
    - proposed+proposed+proposed
    test: within
    target: 16.0
    alpha: 0.05
    min_effect: 5.0
    # COMMENT
    expected:
      remus100/paper: pending
      qu_prototype/paper: pending
      remus100/tuned: pending
      qu_prototype/tuned: pending
  - id: depth-converges-near-20s
    sentence: The depth-tracking results in the left subplots of Fig. 3 demonstrate stable convergence after 20 s
      (first subplot)
    source: Qu et al. (2025), Results, "Proposed guidance based on a second-order depth-tracking kinematic system",
      Fig. 3
    plants:
    - remus100
    - qu_prototype
    gains:
    - paper
    - tuned
    scenarios:
    - suite:step_2m
    metric:
      signal: depth
      index: settling_time
    direction: lower
    methods:
    - proposed+proposed+proposed
    parameter:
      name: guidance.tf
      values:
      - - 10
        - 13
    test: within
    target: 20.0
    alpha: 0.05
    min_effect: 5.0
    # COMMENT
    expected:
      remus100/paper: pending
      qu_prototype/paper: pending
      remus100/tuned: pending
      qu_prototype/tuned: pending
  - id: minimal-overshoot
    sentence: Upon reaching the desired depth, the AUV exhibited minimal depth-tracking overshoot, owing to the overshoot-free
      polynomial planning trajectory design.
    source: Qu et al. (2025), Results, "Proposed guidance based on a second-order depth-tracking kinematic system",
      Fig. 3
    plants:
    - remus100
    - qu_prototype
    gains:
    - paper
    - tuned
    scenarios:
    - suite:steps
    metric:
      signal: depth
      index: overshoot_pct
    direction: lower
    methods:
    - proposed+proposed+proposed
    test: within
    target: 0.0
    alpha: 0.05
    min_effect: 5.0
    fast: true
    # COMMENT
    expected:
      remus100/paper: pending
      qu_prototype/paper: pending
      remus100/tuned: pending
      qu_prototype/tuned: pending
  - id: estimator-converges-fast
    sentence: the filtered results of both the depth-tracking error and the pitch-tracking error converged to the
      measured values within a short time duration, thereby verifying its finite-time convergence property.
    source: Qu et al. (2025), Results, "Noise-filtering differentiator based on a second-order integration", Fig.
      4
    plants:
    - remus100
    - qu_prototype
    gains:
    - paper
    - tuned
    scenarios:
    - suite:steps
    metric:
      signal: convergence
      index: estimator
    direction: lower
    methods:
    - proposed+proposed+proposed
    test: within
    target: 2.0
    alpha: 0.05
    min_effect: 3.0
    # COMMENT
    expected:
      remus100/paper: pending
      qu_prototype/paper: pending
      remus100/tuned: pending
      qu_prototype/tuned: pending
  - id: estimator-converges-first
    sentence: As illustrated in Fig. 1, state estimation should converge first to offer the depth-tracking guidance
      and the pitch-tracking control with precise feedback states.
    source: Qu et al. (2025), Introduction, Fig. 1; Results, "Noise-filtering differentiator", Fig. 4
    plants:
    - remus100
    - qu_prototype
    gains:
    - paper
    - tuned
    scenarios:
    - suite:steps
    metric:
      signal: convergence
      index: estimator_first
    direction: higher
    methods:
    - proposed+proposed+proposed
    test: share
    threshold: 0.5
    alpha: 0.05
    min_effect: 0.0
    # COMMENT
    expected:
      remus100/paper: pending
      qu_prototype/paper: pending
      remus100/tuned: pending
      qu_prototype/tuned: pending
  - id: temporal-sequencing
    sentence: 'It thereby enables a decoupling control strategy characterized by a temporal convergence sequence:
      state estimation converges first, pitch-tracking control follows, and depth-tracking guidance finally converges.'
    source: Qu et al. (2025), Introduction, Fig. 1
    plants:
    - remus100
    - qu_prototype
    gains:
    - paper
    - tuned
    scenarios:
    - suite:steps
    metric:
      signal: convergence
      index: ordered
    direction: higher
    methods:
    - proposed+proposed+proposed
    test: share
    threshold: 0.5
    alpha: 0.05
    min_effect: 0.0
    # COMMENT
    expected:
      remus100/paper: pending
      qu_prototype/paper: pending
      remus100/tuned: pending
      qu_prototype/tuned: pending
  - id: cascade-converges
    sentence: the above depth-tracking system achieves asymptotic stability when its coefficients satisfy [...]
    source: Qu et al. (2025), Methods, "Stability analysis of depth-tracking guidance"
    plants:
    - remus100
    - qu_prototype
    gains:
    - paper
    - tuned
    scenarios:
    - suite:steps
    metric:
      signal: verdict
      index: converges
    direction: higher
    methods:
    - proposed+proposed+proposed
    test: share
    threshold: 0.5
    alpha: 0.05
    min_effect: 0.0
    fast: true
    # COMMENT
    expected:
      remus100/paper: pending
      qu_prototype/paper: pending
      remus100/tuned: pending
      qu_prototype/tuned: pending
  - id: rapid-ballast-rejection
    sentence: experimental results of proposed method verified that the execution of desired acceleration facilitated
      an immediate adjustment of attack angle, thereby enabling the AUV to rapidly counteract the external disturbance
      on its depth-tracking motion.
    source: Qu et al. (2025), Results, "Performance comparison of selected methods", Fig. 4 (against ALOS + ADRC)
    plants:
    - remus100
    - qu_prototype
    gains:
    - paper
    - tuned
    scenarios:
    - suite:steps
    metric:
      signal: depth
      index: MAE
    direction: lower
    methods:
    - proposed+proposed+proposed
    - alos+adrc+proposed
    test: sign
    alpha: 0.05
    min_effect: 1.0
    fast: true
    # COMMENT
    expected:
      remus100/paper: pending
      qu_prototype/paper: pending
      remus100/tuned: pending
      qu_prototype/tuned: pending
  - id: pd-precise-depth
    sentence: Notably, even with prominent pitch-tracking errors using a PD controller, the proposed guidance law
      can rapidly and accurately compensate for the attack angle with precise depth-tracking performance.
    source: 'Qu et al. (2025), Introduction, contribution (3); Table 2 (PD row: depth AAE 2.8 cm)'
    plants:
    - remus100
    - qu_prototype
    gains:
    - paper
    - tuned
    scenarios:
    - qu2025_step/ballast
    metric:
      signal: depth
      index: AAE
    direction: lower
    methods:
    - proposed+pd+proposed
    test: within
    target: 2.8
    alpha: 0.05
    min_effect: 1.0
    # COMMENT
    expected:
      remus100/paper: pending
      qu_prototype/paper: pending
      remus100/tuned: pending
      qu_prototype/tuned: pending
  - id: pd-large-pitch-error
    sentence: It should be noted that although the PD [controller showed a large pitch-tracking error, 11.42 deg in
      Table 2, the depth-tracking error stayed small]
    source: 'Qu et al. (2025), Results, "Performance comparison of selected methods", Table 2 (PD row: pitch AAE 11.42
      deg)'
    plants:
    - remus100
    - qu_prototype
    gains:
    - paper
    - tuned
    scenarios:
    - qu2025_step/ballast
    metric:
      signal: pitch
      index: AAE
    direction: lower
    methods:
    - proposed+pd+proposed
    test: within
    target: 11.42
    alpha: 0.05
    min_effect: 3.0
    # COMMENT
    expected:
      remus100/paper: pending
      qu_prototype/paper: pending
      remus100/tuned: pending
      qu_prototype/tuned: pending
  - id: cascade-depth-aae-table2
    sentence: the proposed method outperformed them in the depth-tracking control task with the AAE of 1.3 cm
    source: Qu et al. (2025), Results, "Performance comparison of selected methods", Table 2 (proposed row)
    plants:
    - remus100
    - qu_prototype
    gains:
    - paper
    - tuned
    scenarios:
    - qu2025_step/ballast
    metric:
      signal: depth
      index: AAE
    direction: lower
    methods:
    - proposed+proposed+proposed
    test: within
    target: 1.3
    alpha: 0.05
    min_effect: 0.5
    # COMMENT
    expected:
      remus100/paper: pending
      qu_prototype/paper: pending
      remus100/tuned: pending
      qu_prototype/tuned: pending
