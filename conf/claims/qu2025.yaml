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
    # gains=paper: Disagrees on both plants. Over the six-scenario suite ALOS + ADRC ranks first on depth and
    # is the only row that converges; the paper's cascade oscillates (docs/claims.md, README "What the paper's
    # gains do"). On remus100 the cascade also ranks below proposed guidance + PD. Only "proposed-guidance rows
    # beat ALOS + TSMC" agrees. The tiers (proposed < PD < ALOS rows) are read from Table 2's 1.3 cm and
    # 2.8 cm and the sentence; our copy of the paper lacks the other Table 2 values.
    # gains=tuned (equal-budget sets, docs/tuning.md; full tier measured on branch tuning): remus100
    # fail (refuted by proposed+proposed+proposed > proposed+pd+proposed: -1.76 [-2.15, -1.26]);
    # qu_prototype fail (refuted by proposed+proposed+proposed > proposed+pd+proposed: 0.126
    # [0.0889, 0.167]).
    expected:
      remus100/paper: fail
      qu_prototype/paper: fail
      remus100/tuned: fail
      qu_prototype/tuned: fail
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
    # gains=paper: Disagrees on both plants: ALOS + ADRC tracks its pitch reference best by a wide margin;
    # the proposed controller at tc = 9 s leaves the pitch loop unstable (python -m bench.linear) and its pitch
    # error is not smaller than TSMC's, and smaller than PD's by less than the 0.5 deg that matters.
    # gains=tuned (equal-budget sets, docs/tuning.md; full tier measured on branch tuning): remus100
    # fail (refuted by proposed+proposed+proposed > proposed+pd+proposed: -1.52 [-2.6, -1.39]);
    # qu_prototype fail (refuted by proposed+proposed+proposed > proposed+pd+proposed: 0.349 [0.278,
    # 0.366]).
    expected:
      remus100/paper: fail
      qu_prototype/paper: fail
      remus100/tuned: fail
      qu_prototype/tuned: fail
  - id: depth-ranking-pooled
    sentence: >-
      Compared to the ALOS guidance, the data listed in Table 2 demonstrate that the proposed guidance
      system with PD controller and proposed controller exhibited superior performance in the
      depth-tracking task. [...] the proposed method outperformed them in the depth-tracking control
      task with the AAE of 1.3 cm
    source: Qu et al. (2025), Results, "Performance comparison of selected methods", Table 2
    plants: [remus100, qu_prototype]
    pool: plants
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
    # gains=paper: the same ranking as depth-ranking, over seeds × scenarios × both plants at once (one
    # Friedman test, twice the blocks). Disagrees, as on each plant alone: ALOS + ADRC ranks first.
    # gains=tuned (equal-budget sets, docs/tuning.md; full tier measured on branch tuning):
    # remus100+qu_prototype fail (refuted by proposed+proposed+proposed > proposed+pd+proposed:
    # -0.00126 [-0.686, 0.0335]).
    expected:
      remus100+qu_prototype/paper: fail
      remus100+qu_prototype/tuned: fail
  - id: pitch-ranking-pooled
    sentence: >-
      In comparison to the PD, TSMC, and ADRC methods, the proposed control method exhibited a faster
      convergence rate, higher tracking accuracy, and reduced overshoot.
    source: Qu et al. (2025), Results, "Performance comparison of selected methods", Fig. 4, Table 2
    plants: [remus100, qu_prototype]
    pool: plants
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
    # gains=paper: pitch-ranking over seeds × scenarios × both plants at once. Disagrees, as on each
    # plant alone: ALOS + ADRC tracks the pitch reference best.
    # gains=tuned (equal-budget sets, docs/tuning.md; full tier measured on branch tuning):
    # remus100+qu_prototype fail (refuted by proposed+proposed+proposed > proposed+pd+proposed:
    # -0.283 [-0.743, 0.064]).
    expected:
      remus100+qu_prototype/paper: fail
      remus100+qu_prototype/tuned: fail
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
    # gains=paper: Half agrees: both proposed-guidance rows beat ALOS + TSMC with ballast, by far (TSMC's
    # error grows after the ballast), but ALOS + ADRC beats both on both plants and both disturbance
    # settings; without ballast the cascade is not better than ALOS + TSMC by the 0.5 cm that matters
    # (worse on remus100). The paper ran ALOS + TSMC without disturbance; we score every row on both.
    # gains=tuned (equal-budget sets, docs/tuning.md; full tier measured on branch tuning): remus100
    # fail (refuted by proposed+proposed+proposed > alos+tsmc+proposed on qu2025_step/ballast: -1.34
    # [-1.77, -1.05]); qu_prototype fail (refuted by proposed+proposed+proposed > alos+tsmc+proposed
    # on qu2025_step/ballast: -0.366 [-0.483, -0.308]).
    expected:
      remus100/paper: fail
      qu_prototype/paper: fail
      remus100/tuned: fail
      qu_prototype/tuned: fail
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
    # gains=paper: Half agrees: the cascade's maximum depth error is far below ALOS + TSMC's with ballast, and
    # far above ALOS + ADRC's (which converges while the cascade oscillates). Robust at 8 seeds: in
    # the fast tier.
    # gains=tuned (equal-budget sets, docs/tuning.md; full tier measured on branch tuning): remus100
    # fail (refuted by proposed+proposed+proposed > alos+tsmc+proposed on qu2025_step/ballast: -3
    # [-4.02, -2.4]); qu_prototype inconclusive (effect below the one that matters in
    # proposed+proposed+proposed > alos+tsmc+proposed on qu2025_step/ballast: 0.552).
    fast: true
    expected:
      remus100/paper: fail
      qu_prototype/paper: fail
      remus100/tuned: fail
      qu_prototype/tuned: inconclusive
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
    # gains=paper: Disagrees: with the paper's gains neither the proposed controller nor PD or TSMC brings the
    # pitch error within 2 deg for good before the ballast (70 s), so they tie at the censoring time, and
    # only ADRC converges. The paper reports convergence within 2 deg after 16 s.
    # gains=tuned (equal-budget sets, docs/tuning.md; full tier measured on branch tuning): remus100
    # fail (refuted by proposed+proposed+proposed > proposed+pd+proposed on qu2025_step/ballast:
    # -56.8 [-57, -56.6]); qu_prototype fail (refuted by proposed+proposed+proposed >
    # proposed+pd+proposed on qu2025_step/ballast: 0 [0, 0]).
    expected:
      remus100/paper: fail
      qu_prototype/paper: fail
      remus100/tuned: fail
      qu_prototype/tuned: fail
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
    # gains=paper: Disagrees on the comparison with PD (the cascade overshoots the 2 m step by more) and
    # with TSMC on remus100 (on the prototype it is better by less than the 1 cm that matters); agrees
    # against ADRC, which overshoots most. Measured on depth overshoot: the
    # metrics have no pitch overshoot. Robust at 8 seeds: in the fast tier.
    # gains=tuned (equal-budget sets, docs/tuning.md; full tier measured on branch tuning): remus100
    # fail (refuted by proposed+proposed+proposed > proposed+pd+proposed on qu2025_step/ballast:
    # -1.57 [-2.07, -0.853]); qu_prototype fail (refuted by proposed+proposed+proposed >
    # proposed+pd+proposed on qu2025_step/ballast: 0.0775 [0.0428, 0.106]).
    fast: true
    expected:
      remus100/paper: fail
      qu_prototype/paper: fail
      remus100/tuned: fail
      qu_prototype/tuned: fail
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
    # gains=paper: Disagrees: at tc = 9 s the depth never settles for any tf (the cascade oscillates), so the
    # settling times tie at the censoring time and no ordering can be seen.
    # gains=tuned (equal-budget sets, docs/tuning.md; full tier measured on branch tuning): remus100
    # inconclusive (adjusted p = 0.1 >= 0.05); qu_prototype pass (adjusted p = 0.0021 < 0.05).
    expected:
      remus100/paper: fail
      qu_prototype/paper: fail
      remus100/tuned: inconclusive
      qu_prototype/tuned: pass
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
    # gains=paper: Disagrees for the same reason without noise or ballast: no tf settles within 5 % of the
    # step, so the inequalities fail with zero margin. The claim is the analysis' prediction for a stable
    # cascade, which the paper's tc = 9 s does not give on our plants.
    # gains=tuned (equal-budget sets, docs/tuning.md; full tier measured on branch tuning): remus100
    # pass (every inequality holds); qu_prototype pass (every inequality holds).
    expected:
      remus100/paper: fail
      qu_prototype/paper: fail
      remus100/tuned: pass
      qu_prototype/tuned: pass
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
    # gains=paper: Agrees, but not for the paper's reason: tf = 6 s oscillates on both plants, as do tf = 10 and
    # 13 s (next claim): the oscillation comes from the unstable pitch loop at tc = 9 s, not from tf < tc.
    # Robust at 8 seeds: in the fast tier.
    # gains=tuned (equal-budget sets, docs/tuning.md; full tier measured on branch tuning): remus100
    # fail (refuted by guidance.tf=6 on qu2025_step/ballast: 0 [0, 0.168]); qu_prototype fail
    # (refuted by guidance.tf=6 on qu2025_step/ballast: 0 [0, 0.168]).
    fast: true
    expected:
      remus100/paper: pass
      qu_prototype/paper: pass
      remus100/tuned: fail
      qu_prototype/tuned: fail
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
    # gains=paper: Disagrees: every run at tf = 10 and 13 s oscillates on both plants (limit cycle of the
    # unstable pitch loop, README "What the paper's gains do").
    # gains=tuned (equal-budget sets, docs/tuning.md; full tier measured on branch tuning): remus100
    # pass (adjusted p = 0.0095 < 0.05); qu_prototype pass (adjusted p = 5e-05 < 0.05).
    # Not in the fast tier any more: with tuned gains its 8 seeds give inconclusive (adjusted p = 0.32)
    # where the full tier's 20 give pass, and a fast claim must give the full tier's verdict.
    expected:
      remus100/paper: fail
      qu_prototype/paper: fail
      remus100/tuned: pass
      qu_prototype/tuned: pass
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
    # gains=paper: Disagrees: the pitch error never stays within 2 deg before the ballast for any tf, so the
    # convergence time is censored at 70 s, far outside 20 +- 5 s. Robust at 8 seeds: in the fast tier.
    # gains=tuned (equal-budget sets, docs/tuning.md; full tier measured on branch tuning): remus100
    # fail (refuted by guidance.tf=6 on qu2025_step/ballast: 50 [50, 50]); qu_prototype fail
    # (refuted by guidance.tf=6 on qu2025_step/ballast: 50 [50, 50]).
    fast: true
    expected:
      remus100/paper: fail
      qu_prototype/paper: fail
      remus100/tuned: fail
      qu_prototype/tuned: fail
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
    # gains=paper: Disagrees: the differentiator's estimates do not stay within 1 cm / 1 deg of the true errors
    # before the ballast while the vehicle oscillates (bench.metrics tolerances, five and two times the
    # sensor noise); the paper judges against the measured values, in a run that converges.
    # gains=tuned (equal-budget sets, docs/tuning.md; full tier measured on branch tuning): remus100
    # fail (refuted by proposed+proposed+proposed on qu2025_step/ballast: 0 [0, 0.168]);
    # qu_prototype fail (refuted by proposed+proposed+proposed on qu2025_step/ballast: 0 [0,
    # 0.168]).
    expected:
      remus100/paper: fail
      qu_prototype/paper: fail
      remus100/tuned: fail
      qu_prototype/tuned: fail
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
    # gains=paper: Disagrees: the ordering estimator < controller < guidance needs all three layers to
    # converge, and with the paper's gains none does (the flag is unset in every run).
    # gains=tuned (equal-budget sets, docs/tuning.md; full tier measured on branch tuning): remus100
    # fail (refuted by proposed+proposed+proposed on qu2025_step/ballast: 0 [0, 0.168]);
    # qu_prototype fail (refuted by proposed+proposed+proposed on qu2025_step/ballast: 0 [0,
    # 0.168]).
    expected:
      remus100/paper: fail
      qu_prototype/paper: fail
      remus100/tuned: fail
      qu_prototype/tuned: fail
