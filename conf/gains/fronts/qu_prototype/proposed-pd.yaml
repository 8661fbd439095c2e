# Tracking-effort front, written by depthbench-tune --fronts (docs/tuning.md); do not edit by hand.
# points: the rounded front (tuning objectives f1, f2; evaluation means over seeds 0-9);
# gains=tuned selects from it (tuned_effort=<deg/s>).
plant: qu_prototype
guidance: proposed
controller: pd
points:
- guidance:
    tf: 34.74
    lookahead: 8.097
  controller:
    kp: 0.001
    kd: 0.001001
  tuning:
    f1_depth_aae_cm: 990.21
    f2_slew_deg_s: 0.019895
    violation: 0.0
  evaluation:
    depth_aae_cm: 711.04
    depth_aae_cm_std: 0.17639
    depth_sde_cm: 354.21
    depth_sde_cm_std: 0.017098
    depth_mae_cm: 1377.9
    depth_mae_cm_std: 0.28787
    pitch_aae_deg: 144.84
    pitch_aae_deg_std: 0.03218
    elevator_iaci_deg_s: 76.525
    elevator_iaci_deg_s_std: 0.0022069
    elevator_sdci_deg: 0.07233
    elevator_sdci_deg_std: 1.4454e-05
    slew_deg_s: 0.01943
    slew_deg_s_std: 0.00061395
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 711.01
    - 711.27
    - 711.38
    - 711.04
    - 710.82
    - 711.03
    - 711.16
    - 711.01
    - 710.92
    - 710.77
    seeds_slew_deg_s:
    - 0.019638
    - 0.020747
    - 0.018735
    - 0.018658
    - 0.019452
    - 0.019818
    - 0.019697
    - 0.019755
    - 0.018793
    - 0.019009
- guidance:
    tf: 32.35
    lookahead: 8.137
  controller:
    kp: 0.001
    kd: 0.001001
  tuning:
    f1_depth_aae_cm: 982.91
    f2_slew_deg_s: 0.020061
    violation: 0.0
  evaluation:
    depth_aae_cm: 703.48
    depth_aae_cm_std: 0.17533
    depth_sde_cm: 350.51
    depth_sde_cm_std: 0.016609
    depth_mae_cm: 1362.4
    depth_mae_cm_std: 0.27962
    pitch_aae_deg: 155.63
    pitch_aae_deg_std: 0.035309
    elevator_iaci_deg_s: 75.858
    elevator_iaci_deg_s_std: 0.0023658
    elevator_sdci_deg: 0.077908
    elevator_sdci_deg_std: 1.3846e-05
    slew_deg_s: 0.019488
    slew_deg_s_std: 0.00061266
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 703.45
    - 703.71
    - 703.81
    - 703.48
    - 703.27
    - 703.47
    - 703.6
    - 703.45
    - 703.37
    - 703.22
    seeds_slew_deg_s:
    - 0.0197
    - 0.020803
    - 0.018791
    - 0.018719
    - 0.019499
    - 0.019866
    - 0.019755
    - 0.019822
    - 0.018855
    - 0.01907
- guidance:
    tf: 24.78
    lookahead: 8.1
  controller:
    kp: 0.001
    kd: 0.001001
  tuning:
    f1_depth_aae_cm: 944.85
    f2_slew_deg_s: 0.021073
    violation: 0.0
  evaluation:
    depth_aae_cm: 664.82
    depth_aae_cm_std: 0.17038
    depth_sde_cm: 332.37
    depth_sde_cm_std: 0.015188
    depth_mae_cm: 1284.8
    depth_mae_cm_std: 0.22839
    pitch_aae_deg: 208.76
    pitch_aae_deg_std: 0.050835
    elevator_iaci_deg_s: 72.579
    elevator_iaci_deg_s_std: 0.003207
    elevator_sdci_deg: 0.1044
    elevator_sdci_deg_std: 1.1839e-05
    slew_deg_s: 0.019829
    slew_deg_s_std: 0.00060144
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 664.79
    - 665.04
    - 665.14
    - 664.81
    - 664.61
    - 664.8
    - 664.94
    - 664.79
    - 664.71
    - 664.56
    seeds_slew_deg_s:
    - 0.020068
    - 0.021111
    - 0.019128
    - 0.019073
    - 0.019793
    - 0.020174
    - 0.020096
    - 0.020192
    - 0.019212
    - 0.019442
- guidance:
    tf: 20.24
    lookahead: 9.823
  controller:
    kp: 0.001001
    kd: 0.001005
  tuning:
    f1_depth_aae_cm: 916.19
    f2_slew_deg_s: 0.021837
    violation: 0.0
  evaluation:
    depth_aae_cm: 629.86
    depth_aae_cm_std: 0.15423
    depth_sde_cm: 316.88
    depth_sde_cm_std: 0.011842
    depth_mae_cm: 1220.5
    depth_mae_cm_std: 0.26323
    pitch_aae_deg: 252.94
    pitch_aae_deg_std: 0.06317
    elevator_iaci_deg_s: 69.851
    elevator_iaci_deg_s_std: 0.0038809
    elevator_sdci_deg: 0.12191
    elevator_sdci_deg_std: 1.2722e-05
    slew_deg_s: 0.020148
    slew_deg_s_std: 0.00059817
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 629.85
    - 630.07
    - 630.15
    - 629.85
    - 629.67
    - 629.84
    - 629.98
    - 629.83
    - 629.77
    - 629.63
    seeds_slew_deg_s:
    - 0.020405
    - 0.021408
    - 0.019427
    - 0.019389
    - 0.020107
    - 0.020461
    - 0.020426
    - 0.020539
    - 0.019558
    - 0.019762
- guidance:
    tf: 26.84
    lookahead: 7.893
  controller:
    kp: 0.001661
    kd: 0.001026
  tuning:
    f1_depth_aae_cm: 870.88
    f2_slew_deg_s: 0.023189
    violation: 0.0
  evaluation:
    depth_aae_cm: 608.54
    depth_aae_cm_std: 0.19343
    depth_sde_cm: 307.55
    depth_sde_cm_std: 0.027949
    depth_mae_cm: 1167.1
    depth_mae_cm_std: 0.057601
    pitch_aae_deg: 171.66
    pitch_aae_deg_std: 0.042665
    elevator_iaci_deg_s: 68.067
    elevator_iaci_deg_s_std: 0.0047209
    elevator_sdci_deg: 0.13864
    elevator_sdci_deg_std: 2.9145e-05
    slew_deg_s: 0.02156
    slew_deg_s_std: 0.00056849
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 608.47
    - 608.78
    - 608.92
    - 608.55
    - 608.3
    - 608.5
    - 608.66
    - 608.54
    - 608.48
    - 608.24
    seeds_slew_deg_s:
    - 0.021876
    - 0.022751
    - 0.020861
    - 0.020893
    - 0.021571
    - 0.021894
    - 0.021837
    - 0.021798
    - 0.020932
    - 0.021184
- guidance:
    tf: 12.48
    lookahead: 8.981
  controller:
    kp: 0.001
    kd: 0.001005
  tuning:
    f1_depth_aae_cm: 747.95
    f2_slew_deg_s: 0.026418
    violation: 0.0
  evaluation:
    depth_aae_cm: 466.13
    depth_aae_cm_std: 0.12659
    depth_sde_cm: 254.95
    depth_sde_cm_std: 0.012357
    depth_mae_cm: 931.52
    depth_mae_cm_std: 0.1057
    pitch_aae_deg: 437.28
    pitch_aae_deg_std: 0.11277
    elevator_iaci_deg_s: 58.569
    elevator_iaci_deg_s_std: 0.0068138
    elevator_sdci_deg: 0.19209
    elevator_sdci_deg_std: 2.2805e-05
    slew_deg_s: 0.021698
    slew_deg_s_std: 0.00055535
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 466.11
    - 466.31
    - 466.36
    - 466.12
    - 465.99
    - 466.1
    - 466.24
    - 466.1
    - 466.06
    - 465.94
    seeds_slew_deg_s:
    - 0.022061
    - 0.022803
    - 0.020889
    - 0.020967
    - 0.021616
    - 0.021883
    - 0.02195
    - 0.022113
    - 0.021243
    - 0.021454
- guidance:
    tf: 11.24
    lookahead: 8.097
  controller:
    kp: 0.001
    kd: 0.001
  tuning:
    f1_depth_aae_cm: 690.12
    f2_slew_deg_s: 0.027912
    violation: 0.0
  evaluation:
    depth_aae_cm: 416.47
    depth_aae_cm_std: 0.11869
    depth_sde_cm: 239.51
    depth_sde_cm_std: 0.012664
    depth_mae_cm: 850.73
    depth_mae_cm_std: 0.071727
    pitch_aae_deg: 485.43
    pitch_aae_deg_std: 0.12346
    elevator_iaci_deg_s: 55.628
    elevator_iaci_deg_s_std: 0.0074721
    elevator_sdci_deg: 0.20897
    elevator_sdci_deg_std: 3.1722e-05
    slew_deg_s: 0.022162
    slew_deg_s_std: 0.00054619
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 416.45
    - 416.64
    - 416.69
    - 416.46
    - 416.34
    - 416.43
    - 416.57
    - 416.44
    - 416.41
    - 416.29
    seeds_slew_deg_s:
    - 0.022549
    - 0.023224
    - 0.021334
    - 0.021439
    - 0.022045
    - 0.022316
    - 0.022408
    - 0.022591
    - 0.021736
    - 0.021975
- guidance:
    tf: 11.24
    lookahead: 8.065
  controller:
    kp: 0.001
    kd: 0.001
  tuning:
    f1_depth_aae_cm: 689.79
    f2_slew_deg_s: 0.027932
    violation: 0.0
  evaluation:
    depth_aae_cm: 416.34
    depth_aae_cm_std: 0.11881
    depth_sde_cm: 239.45
    depth_sde_cm_std: 0.012662
    depth_mae_cm: 850.45
    depth_mae_cm_std: 0.071247
    pitch_aae_deg: 485.63
    pitch_aae_deg_std: 0.12354
    elevator_iaci_deg_s: 55.616
    elevator_iaci_deg_s_std: 0.0074779
    elevator_sdci_deg: 0.20915
    elevator_sdci_deg_std: 3.1954e-05
    slew_deg_s: 0.022169
    slew_deg_s_std: 0.00054611
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 416.32
    - 416.51
    - 416.56
    - 416.33
    - 416.21
    - 416.3
    - 416.43
    - 416.31
    - 416.28
    - 416.16
    seeds_slew_deg_s:
    - 0.022557
    - 0.02323
    - 0.021341
    - 0.021446
    - 0.022052
    - 0.022323
    - 0.022415
    - 0.022598
    - 0.021743
    - 0.021983
- guidance:
    tf: 12.13
    lookahead: 9.608
  controller:
    kp: 0.001497
    kd: 0.001005
  tuning:
    f1_depth_aae_cm: 623.05
    f2_slew_deg_s: 0.028511
    violation: 0.0
  evaluation:
    depth_aae_cm: 359.0
    depth_aae_cm_std: 0.1326
    depth_sde_cm: 222.9
    depth_sde_cm_std: 0.0162
    depth_mae_cm: 758.93
    depth_mae_cm_std: 0.048452
    pitch_aae_deg: 360.97
    pitch_aae_deg_std: 0.090332
    elevator_iaci_deg_s: 52.537
    elevator_iaci_deg_s_std: 0.0082763
    elevator_sdci_deg: 0.22261
    elevator_sdci_deg_std: 4.7735e-05
    slew_deg_s: 0.023112
    slew_deg_s_std: 0.00052889
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 358.95
    - 359.18
    - 359.25
    - 358.99
    - 358.85
    - 358.93
    - 359.08
    - 358.98
    - 358.96
    - 358.8
    seeds_slew_deg_s:
    - 0.023502
    - 0.024098
    - 0.022233
    - 0.022425
    - 0.023078
    - 0.023185
    - 0.023416
    - 0.023503
    - 0.02272
    - 0.022959
- guidance:
    tf: 12.13
    lookahead: 9.514
  controller:
    kp: 0.001674
    kd: 0.001005
  tuning:
    f1_depth_aae_cm: 587.13
    f2_slew_deg_s: 0.029096
    violation: 0.0
  evaluation:
    depth_aae_cm: 333.9
    depth_aae_cm_std: 0.13391
    depth_sde_cm: 216.0
    depth_sde_cm_std: 0.016801
    depth_mae_cm: 717.09
    depth_mae_cm_std: 0.048096
    pitch_aae_deg: 336.97
    pitch_aae_deg_std: 0.084709
    elevator_iaci_deg_s: 51.154
    elevator_iaci_deg_s_std: 0.008689
    elevator_sdci_deg: 0.23091
    elevator_sdci_deg_std: 5.7472e-05
    slew_deg_s: 0.023651
    slew_deg_s_std: 0.00051859
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 333.84
    - 334.09
    - 334.16
    - 333.89
    - 333.76
    - 333.83
    - 333.98
    - 333.9
    - 333.88
    - 333.71
    seeds_slew_deg_s:
    - 0.024049
    - 0.024592
    - 0.022755
    - 0.022967
    - 0.023641
    - 0.023698
    - 0.023955
    - 0.024024
    - 0.023298
    - 0.023527
- guidance:
    tf: 10.92
    lookahead: 10.22
  controller:
    kp: 0.001646
    kd: 0.001003
  tuning:
    f1_depth_aae_cm: 537.5
    f2_slew_deg_s: 0.02952
    violation: 0.0
  evaluation:
    depth_aae_cm: 295.79
    depth_aae_cm_std: 0.1225
    depth_sde_cm: 208.38
    depth_sde_cm_std: 0.017192
    depth_mae_cm: 659.34
    depth_mae_cm_std: 0.046492
    pitch_aae_deg: 358.38
    pitch_aae_deg_std: 0.089056
    elevator_iaci_deg_s: 49.592
    elevator_iaci_deg_s_std: 0.0089231
    elevator_sdci_deg: 0.23497
    elevator_sdci_deg_std: 5.6929e-05
    slew_deg_s: 0.023824
    slew_deg_s_std: 0.00052425
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 295.73
    - 295.97
    - 296.04
    - 295.78
    - 295.67
    - 295.72
    - 295.85
    - 295.79
    - 295.77
    - 295.62
    seeds_slew_deg_s:
    - 0.024242
    - 0.024763
    - 0.022922
    - 0.023124
    - 0.023771
    - 0.023829
    - 0.02413
    - 0.024229
    - 0.02347
    - 0.023764
- guidance:
    tf: 10.77
    lookahead: 7.961
  controller:
    kp: 0.001661
    kd: 0.001026
  tuning:
    f1_depth_aae_cm: 509.04
    f2_slew_deg_s: 0.030721
    violation: 0.0
  evaluation:
    depth_aae_cm: 285.89
    depth_aae_cm_std: 0.11961
    depth_sde_cm: 205.88
    depth_sde_cm_std: 0.017074
    depth_mae_cm: 639.37
    depth_mae_cm_std: 0.044136
    pitch_aae_deg: 361.94
    pitch_aae_deg_std: 0.093406
    elevator_iaci_deg_s: 48.889
    elevator_iaci_deg_s_std: 0.0094234
    elevator_sdci_deg: 0.24635
    elevator_sdci_deg_std: 7.0841e-05
    slew_deg_s: 0.02475
    slew_deg_s_std: 0.00053366
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 285.82
    - 286.06
    - 286.13
    - 285.87
    - 285.77
    - 285.82
    - 285.94
    - 285.89
    - 285.87
    - 285.72
    seeds_slew_deg_s:
    - 0.025199
    - 0.025689
    - 0.023818
    - 0.024028
    - 0.024672
    - 0.02476
    - 0.025048
    - 0.025152
    - 0.024407
    - 0.024731
- guidance:
    tf: 2.897
    lookahead: 8.288
  controller:
    kp: 0.001095
    kd: 0.001067
  tuning:
    f1_depth_aae_cm: 215.47
    f2_slew_deg_s: 0.077591
    violation: 0.0
  evaluation:
    depth_aae_cm: 149.53
    depth_aae_cm_std: 0.009756
    depth_sde_cm: 145.98
    depth_sde_cm_std: 0.010935
    depth_mae_cm: 352.12
    depth_mae_cm_std: 0.066265
    pitch_aae_deg: 949.78
    pitch_aae_deg_std: 0.052992
    elevator_iaci_deg_s: 55.651
    elevator_iaci_deg_s_std: 0.0060184
    elevator_sdci_deg: 0.95884
    elevator_sdci_deg_std: 9.5678e-05
    slew_deg_s: 0.054175
    slew_deg_s_std: 0.00024873
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 149.54
    - 149.53
    - 149.55
    - 149.53
    - 149.52
    - 149.53
    - 149.55
    - 149.52
    - 149.52
    - 149.53
    seeds_slew_deg_s:
    - 0.054251
    - 0.054151
    - 0.05413
    - 0.054373
    - 0.054088
    - 0.05403
    - 0.054292
    - 0.054341
    - 0.053562
    - 0.054528
- guidance:
    tf: 2.281
    lookahead: 10.34
  controller:
    kp: 0.001005
    kd: 0.001918
  tuning:
    f1_depth_aae_cm: 192.48
    f2_slew_deg_s: 0.10308
    violation: 0.0
  evaluation:
    depth_aae_cm: 111.25
    depth_aae_cm_std: 0.014158
    depth_sde_cm: 116.91
    depth_sde_cm_std: 0.012867
    depth_mae_cm: 259.0
    depth_mae_cm_std: 0.02936
    pitch_aae_deg: 1000.0
    pitch_aae_deg_std: 0.049061
    elevator_iaci_deg_s: 39.887
    elevator_iaci_deg_s_std: 0.0064551
    elevator_sdci_deg: 0.70812
    elevator_sdci_deg_std: 8.8711e-05
    slew_deg_s: 0.067961
    slew_deg_s_std: 0.00080755
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 111.23
    - 111.24
    - 111.27
    - 111.25
    - 111.24
    - 111.25
    - 111.27
    - 111.25
    - 111.23
    - 111.23
    seeds_slew_deg_s:
    - 0.068751
    - 0.068805
    - 0.067381
    - 0.068107
    - 0.067473
    - 0.069195
    - 0.068042
    - 0.067396
    - 0.066315
    - 0.068145
- guidance:
    tf: 2.224
    lookahead: 10.33
  controller:
    kp: 0.001054
    kd: 0.001918
  tuning:
    f1_depth_aae_cm: 175.46
    f2_slew_deg_s: 0.10481
    violation: 0.0
  evaluation:
    depth_aae_cm: 107.76
    depth_aae_cm_std: 0.01657
    depth_sde_cm: 116.21
    depth_sde_cm_std: 0.014833
    depth_mae_cm: 246.06
    depth_mae_cm_std: 0.032838
    pitch_aae_deg: 950.19
    pitch_aae_deg_std: 0.02445
    elevator_iaci_deg_s: 38.131
    elevator_iaci_deg_s_std: 0.0081708
    elevator_sdci_deg: 0.67649
    elevator_sdci_deg_std: 9.8091e-05
    slew_deg_s: 0.070575
    slew_deg_s_std: 0.0009532
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 107.74
    - 107.76
    - 107.79
    - 107.76
    - 107.75
    - 107.76
    - 107.79
    - 107.77
    - 107.74
    - 107.74
    seeds_slew_deg_s:
    - 0.071148
    - 0.071845
    - 0.06971
    - 0.070933
    - 0.069725
    - 0.072254
    - 0.070825
    - 0.070142
    - 0.069076
    - 0.070097
- guidance:
    tf: 2.26
    lookahead: 9.401
  controller:
    kp: 0.001005
    kd: 0.003111
  tuning:
    f1_depth_aae_cm: 161.2
    f2_slew_deg_s: 0.10764
    violation: 0.0
  evaluation:
    depth_aae_cm: 109.21
    depth_aae_cm_std: 0.010553
    depth_sde_cm: 115.47
    depth_sde_cm_std: 0.013635
    depth_mae_cm: 256.09
    depth_mae_cm_std: 0.027773
    pitch_aae_deg: 941.83
    pitch_aae_deg_std: 0.10095
    elevator_iaci_deg_s: 39.778
    elevator_iaci_deg_s_std: 0.0061957
    elevator_sdci_deg: 0.70622
    elevator_sdci_deg_std: 9.946e-05
    slew_deg_s: 0.091019
    slew_deg_s_std: 0.0014627
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 109.2
    - 109.2
    - 109.22
    - 109.21
    - 109.21
    - 109.22
    - 109.22
    - 109.21
    - 109.19
    - 109.2
    seeds_slew_deg_s:
    - 0.091675
    - 0.09326
    - 0.089459
    - 0.089469
    - 0.091509
    - 0.092584
    - 0.090605
    - 0.090764
    - 0.088498
    - 0.092369
- guidance:
    tf: 2.72
    lookahead: 8.276
  controller:
    kp: 0.001647
    kd: 0.004261
  tuning:
    f1_depth_aae_cm: 144.74
    f2_slew_deg_s: 0.1228
    violation: 0.0
  evaluation:
    depth_aae_cm: 105.52
    depth_aae_cm_std: 0.012782
    depth_sde_cm: 114.75
    depth_sde_cm_std: 0.015812
    depth_mae_cm: 245.84
    depth_mae_cm_std: 0.034816
    pitch_aae_deg: 583.0
    pitch_aae_deg_std: 0.086487
    elevator_iaci_deg_s: 38.08
    elevator_iaci_deg_s_std: 0.0087629
    elevator_sdci_deg: 0.68614
    elevator_sdci_deg_std: 0.00012365
    slew_deg_s: 0.10921
    slew_deg_s_std: 0.0021648
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 105.51
    - 105.51
    - 105.53
    - 105.53
    - 105.52
    - 105.53
    - 105.52
    - 105.52
    - 105.49
    - 105.51
    seeds_slew_deg_s:
    - 0.11043
    - 0.11235
    - 0.10653
    - 0.1068
    - 0.10943
    - 0.11208
    - 0.10919
    - 0.10912
    - 0.10567
    - 0.11054
- guidance:
    tf: 2.813
    lookahead: 8.281
  controller:
    kp: 0.001222
    kd: 0.01058
  tuning:
    f1_depth_aae_cm: 108.33
    f2_slew_deg_s: 0.22734
    violation: 0.0
  evaluation:
    depth_aae_cm: 100.17
    depth_aae_cm_std: 0.015865
    depth_sde_cm: 100.18
    depth_sde_cm_std: 0.025504
    depth_mae_cm: 236.33
    depth_mae_cm_std: 0.11468
    pitch_aae_deg: 668.49
    pitch_aae_deg_std: 0.17439
    elevator_iaci_deg_s: 35.655
    elevator_iaci_deg_s_std: 0.016337
    elevator_sdci_deg: 0.62976
    elevator_sdci_deg_std: 0.00022081
    slew_deg_s: 0.2285
    slew_deg_s_std: 0.0083984
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 100.17
    - 100.18
    - 100.2
    - 100.17
    - 100.16
    - 100.14
    - 100.16
    - 100.17
    - 100.18
    - 100.19
    seeds_slew_deg_s:
    - 0.23544
    - 0.23942
    - 0.2195
    - 0.21972
    - 0.2187
    - 0.24265
    - 0.23156
    - 0.23006
    - 0.22008
    - 0.22792
- guidance:
    tf: 11.28
    lookahead: 15.2
  controller:
    kp: 0.2977
    kd: 0.09276
  tuning:
    f1_depth_aae_cm: 17.071
    f2_slew_deg_s: 2.274
    violation: 0.0
  evaluation:
    depth_aae_cm: 19.277
    depth_aae_cm_std: 0.10351
    depth_sde_cm: 21.518
    depth_sde_cm_std: 0.11537
    depth_mae_cm: 36.858
    depth_mae_cm_std: 0.38185
    pitch_aae_deg: 6.2914
    pitch_aae_deg_std: 0.015573
    elevator_iaci_deg_s: 120.29
    elevator_iaci_deg_s_std: 0.38385
    elevator_sdci_deg: 2.2497
    elevator_sdci_deg_std: 0.0044247
    slew_deg_s: 2.3313
    slew_deg_s_std: 0.05152
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 19.335
    - 19.43
    - 19.393
    - 19.331
    - 19.219
    - 19.198
    - 19.047
    - 19.241
    - 19.282
    - 19.293
    seeds_slew_deg_s:
    - 2.3342
    - 2.4398
    - 2.2857
    - 2.2708
    - 2.3655
    - 2.3618
    - 2.3294
    - 2.3547
    - 2.2524
    - 2.3187
- guidance:
    tf: 25.4
    lookahead: 9.9
  controller:
    kp: 0.7085
    kd: 0.08923
  tuning:
    f1_depth_aae_cm: 16.865
    f2_slew_deg_s: 3.4661
    violation: 0.0
  evaluation:
    depth_aae_cm: 6.6099
    depth_aae_cm_std: 0.077006
    depth_sde_cm: 6.816
    depth_sde_cm_std: 0.11147
    depth_mae_cm: 21.888
    depth_mae_cm_std: 0.6087
    pitch_aae_deg: 2.8467
    pitch_aae_deg_std: 0.028657
    elevator_iaci_deg_s: 142.21
    elevator_iaci_deg_s_std: 1.6692
    elevator_sdci_deg: 2.6812
    elevator_sdci_deg_std: 0.029903
    slew_deg_s: 3.6014
    slew_deg_s_std: 0.056808
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 6.6368
    - 6.6125
    - 6.7486
    - 6.5677
    - 6.625
    - 6.4857
    - 6.5606
    - 6.55
    - 6.7322
    - 6.5798
    seeds_slew_deg_s:
    - 3.6154
    - 3.7182
    - 3.5555
    - 3.6037
    - 3.6396
    - 3.5489
    - 3.5121
    - 3.6317
    - 3.555
    - 3.6339
- guidance:
    tf: 9.747
    lookahead: 19.74
  controller:
    kp: 0.5916
    kd: 0.06771
  tuning:
    f1_depth_aae_cm: 11.591
    f2_slew_deg_s: 3.5997
    violation: 0.0
  evaluation:
    depth_aae_cm: 12.858
    depth_aae_cm_std: 0.11185
    depth_sde_cm: 14.333
    depth_sde_cm_std: 0.13166
    depth_mae_cm: 28.378
    depth_mae_cm_std: 0.73432
    pitch_aae_deg: 5.0196
    pitch_aae_deg_std: 0.031686
    elevator_iaci_deg_s: 198.98
    elevator_iaci_deg_s_std: 1.7819
    elevator_sdci_deg: 3.7482
    elevator_sdci_deg_std: 0.02649
    slew_deg_s: 3.795
    slew_deg_s_std: 0.047236
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 12.716
    - 12.818
    - 12.805
    - 12.948
    - 13.036
    - 12.895
    - 12.93
    - 12.962
    - 12.817
    - 12.654
    seeds_slew_deg_s:
    - 3.8234
    - 3.8627
    - 3.7487
    - 3.7634
    - 3.8585
    - 3.8312
    - 3.739
    - 3.7854
    - 3.8127
    - 3.7249
- guidance:
    tf: 11.11
    lookahead: 14.36
  controller:
    kp: 0.4598
    kd: 0.1782
  tuning:
    f1_depth_aae_cm: 7.819
    f2_slew_deg_s: 3.8297
    violation: 0.0
  evaluation:
    depth_aae_cm: 8.8046
    depth_aae_cm_std: 0.11153
    depth_sde_cm: 9.9975
    depth_sde_cm_std: 0.13755
    depth_mae_cm: 22.032
    depth_mae_cm_std: 0.57796
    pitch_aae_deg: 3.9077
    pitch_aae_deg_std: 0.032624
    elevator_iaci_deg_s: 119.11
    elevator_iaci_deg_s_std: 1.2591
    elevator_sdci_deg: 2.3045
    elevator_sdci_deg_std: 0.024987
    slew_deg_s: 3.9218
    slew_deg_s_std: 0.1138
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 8.6087
    - 8.8277
    - 8.8104
    - 8.86
    - 8.8767
    - 8.8482
    - 9.0138
    - 8.8375
    - 8.6905
    - 8.6727
    seeds_slew_deg_s:
    - 3.9558
    - 4.2123
    - 3.8345
    - 3.8198
    - 3.943
    - 3.9921
    - 3.931
    - 3.8784
    - 3.8327
    - 3.8186
- guidance:
    tf: 15.75
    lookahead: 11.13
  controller:
    kp: 0.5852
    kd: 0.1698
  tuning:
    f1_depth_aae_cm: 5.6583
    f2_slew_deg_s: 3.8656
    violation: 0.0
  evaluation:
    depth_aae_cm: 5.5349
    depth_aae_cm_std: 0.073583
    depth_sde_cm: 6.2801
    depth_sde_cm_std: 0.084183
    depth_mae_cm: 13.522
    depth_mae_cm_std: 0.84025
    pitch_aae_deg: 2.9171
    pitch_aae_deg_std: 0.029242
    elevator_iaci_deg_s: 115.09
    elevator_iaci_deg_s_std: 1.4192
    elevator_sdci_deg: 2.2102
    elevator_sdci_deg_std: 0.029258
    slew_deg_s: 3.9485
    slew_deg_s_std: 0.11438
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 5.63
    - 5.48
    - 5.626
    - 5.5043
    - 5.512
    - 5.4679
    - 5.584
    - 5.5328
    - 5.397
    - 5.615
    seeds_slew_deg_s:
    - 3.9654
    - 4.1933
    - 3.8856
    - 3.8331
    - 4.0031
    - 4.0043
    - 3.9989
    - 3.9769
    - 3.7545
    - 3.8695
- guidance:
    tf: 16.82
    lookahead: 16.17
  controller:
    kp: 0.6055
    kd: 0.1781
  tuning:
    f1_depth_aae_cm: 4.2456
    f2_slew_deg_s: 3.921
    violation: 0.0
  evaluation:
    depth_aae_cm: 4.3895
    depth_aae_cm_std: 0.13496
    depth_sde_cm: 5.0971
    depth_sde_cm_std: 0.17729
    depth_mae_cm: 13.151
    depth_mae_cm_std: 0.97929
    pitch_aae_deg: 2.538
    pitch_aae_deg_std: 0.036521
    elevator_iaci_deg_s: 102.12
    elevator_iaci_deg_s_std: 2.3013
    elevator_sdci_deg: 1.9878
    elevator_sdci_deg_std: 0.039592
    slew_deg_s: 3.9696
    slew_deg_s_std: 0.10759
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 4.2403
    - 4.3209
    - 4.2852
    - 4.6085
    - 4.3687
    - 4.5693
    - 4.5738
    - 4.3933
    - 4.2678
    - 4.2676
    seeds_slew_deg_s:
    - 3.9938
    - 4.1622
    - 3.9128
    - 3.8572
    - 3.9688
    - 4.0832
    - 4.0373
    - 4.0177
    - 3.7858
    - 3.8767
- guidance:
    tf: 12.18
    lookahead: 16.16
  controller:
    kp: 0.816
    kd: 0.1781
  tuning:
    f1_depth_aae_cm: 3.8739
    f2_slew_deg_s: 4.6207
    violation: 0.0
  evaluation:
    depth_aae_cm: 4.1538
    depth_aae_cm_std: 0.095188
    depth_sde_cm: 4.717
    depth_sde_cm_std: 0.098169
    depth_mae_cm: 12.272
    depth_mae_cm_std: 0.52259
    pitch_aae_deg: 2.3326
    pitch_aae_deg_std: 0.026852
    elevator_iaci_deg_s: 140.76
    elevator_iaci_deg_s_std: 2.465
    elevator_sdci_deg: 2.6867
    elevator_sdci_deg_std: 0.037307
    slew_deg_s: 4.7563
    slew_deg_s_std: 0.090986
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 4.3003
    - 4.0422
    - 4.0745
    - 4.1122
    - 4.1222
    - 4.1984
    - 4.0421
    - 4.0955
    - 4.2643
    - 4.2865
    seeds_slew_deg_s:
    - 4.784
    - 4.9123
    - 4.6132
    - 4.6974
    - 4.759
    - 4.8808
    - 4.8015
    - 4.7125
    - 4.6372
    - 4.7647
- guidance:
    tf: 12.03
    lookahead: 13.87
  controller:
    kp: 0.7949
    kd: 0.2023
  tuning:
    f1_depth_aae_cm: 3.7049
    f2_slew_deg_s: 4.8342
    violation: 0.0
  evaluation:
    depth_aae_cm: 3.9066
    depth_aae_cm_std: 0.09682
    depth_sde_cm: 4.4447
    depth_sde_cm_std: 0.10252
    depth_mae_cm: 11.558
    depth_mae_cm_std: 0.53914
    pitch_aae_deg: 2.2443
    pitch_aae_deg_std: 0.024865
    elevator_iaci_deg_s: 132.47
    elevator_iaci_deg_s_std: 2.2689
    elevator_sdci_deg: 2.5366
    elevator_sdci_deg_std: 0.036515
    slew_deg_s: 4.9507
    slew_deg_s_std: 0.1193
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 4.0776
    - 3.7632
    - 3.8689
    - 3.8563
    - 3.893
    - 3.9199
    - 3.809
    - 3.8411
    - 3.9998
    - 4.0374
    seeds_slew_deg_s:
    - 4.9869
    - 5.1727
    - 4.7813
    - 4.8808
    - 4.9704
    - 5.0851
    - 4.9871
    - 4.9191
    - 4.7579
    - 4.9653
- guidance:
    tf: 12.18
    lookahead: 13.87
  controller:
    kp: 0.7949
    kd: 0.2055
  tuning:
    f1_depth_aae_cm: 3.555
    f2_slew_deg_s: 4.8753
    violation: 0.0
  evaluation:
    depth_aae_cm: 3.8099
    depth_aae_cm_std: 0.098548
    depth_sde_cm: 4.3508
    depth_sde_cm_std: 0.10263
    depth_mae_cm: 11.594
    depth_mae_cm_std: 0.53364
    pitch_aae_deg: 2.2281
    pitch_aae_deg_std: 0.026063
    elevator_iaci_deg_s: 130.39
    elevator_iaci_deg_s_std: 2.2718
    elevator_sdci_deg: 2.5083
    elevator_sdci_deg_std: 0.039504
    slew_deg_s: 5.006
    slew_deg_s_std: 0.12202
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 3.9197
    - 3.721
    - 3.6555
    - 3.8344
    - 3.7234
    - 3.8735
    - 3.7316
    - 3.7638
    - 3.9438
    - 3.9325
    seeds_slew_deg_s:
    - 4.9546
    - 5.2605
    - 4.8346
    - 4.9432
    - 5.0266
    - 5.1489
    - 5.0505
    - 5.0178
    - 4.8509
    - 4.9721
- guidance:
    tf: 13.47
    lookahead: 14.43
  controller:
    kp: 0.9239
    kd: 0.1768
  tuning:
    f1_depth_aae_cm: 3.3955
    f2_slew_deg_s: 5.0323
    violation: 0.0
  evaluation:
    depth_aae_cm: 3.5573
    depth_aae_cm_std: 0.078566
    depth_sde_cm: 4.0416
    depth_sde_cm_std: 0.088353
    depth_mae_cm: 10.478
    depth_mae_cm_std: 0.61207
    pitch_aae_deg: 2.1079
    pitch_aae_deg_std: 0.030101
    elevator_iaci_deg_s: 146.22
    elevator_iaci_deg_s_std: 2.2618
    elevator_sdci_deg: 2.7896
    elevator_sdci_deg_std: 0.040828
    slew_deg_s: 5.0132
    slew_deg_s_std: 0.12563
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 3.5691
    - 3.6039
    - 3.4202
    - 3.5291
    - 3.4779
    - 3.6648
    - 3.4991
    - 3.6923
    - 3.5716
    - 3.545
    seeds_slew_deg_s:
    - 4.9285
    - 5.2589
    - 4.839
    - 5.003
    - 5.1459
    - 5.1068
    - 4.9469
    - 5.049
    - 4.8466
    - 5.007
- guidance:
    tf: 12.18
    lookahead: 13.87
  controller:
    kp: 0.8404
    kd: 0.2275
  tuning:
    f1_depth_aae_cm: 3.1771
    f2_slew_deg_s: 5.2341
    violation: 0.0
  evaluation:
    depth_aae_cm: 3.1201
    depth_aae_cm_std: 0.03499
    depth_sde_cm: 3.5684
    depth_sde_cm_std: 0.048713
    depth_mae_cm: 9.3987
    depth_mae_cm_std: 0.44261
    pitch_aae_deg: 1.9626
    pitch_aae_deg_std: 0.014266
    elevator_iaci_deg_s: 124.3
    elevator_iaci_deg_s_std: 1.6873
    elevator_sdci_deg: 2.3918
    elevator_sdci_deg_std: 0.026832
    slew_deg_s: 5.3233
    slew_deg_s_std: 0.14986
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 3.0741
    - 3.1033
    - 3.1552
    - 3.1204
    - 3.0577
    - 3.1689
    - 3.1238
    - 3.1269
    - 3.1049
    - 3.1654
    seeds_slew_deg_s:
    - 5.2834
    - 5.7019
    - 5.2812
    - 5.1909
    - 5.3346
    - 5.4052
    - 5.3395
    - 5.355
    - 5.1173
    - 5.2243
- guidance:
    tf: 12.42
    lookahead: 17.14
  controller:
    kp: 0.9459
    kd: 0.2275
  tuning:
    f1_depth_aae_cm: 2.6501
    f2_slew_deg_s: 5.391
    violation: 0.0
  evaluation:
    depth_aae_cm: 2.6709
    depth_aae_cm_std: 0.095784
    depth_sde_cm: 3.0746
    depth_sde_cm_std: 0.093708
    depth_mae_cm: 8.831
    depth_mae_cm_std: 0.48671
    pitch_aae_deg: 1.7285
    pitch_aae_deg_std: 0.032369
    elevator_iaci_deg_s: 124.21
    elevator_iaci_deg_s_std: 2.8407
    elevator_sdci_deg: 2.4079
    elevator_sdci_deg_std: 0.044283
    slew_deg_s: 5.4684
    slew_deg_s_std: 0.16769
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 2.6316
    - 2.6933
    - 2.5311
    - 2.7984
    - 2.5552
    - 2.738
    - 2.6217
    - 2.8279
    - 2.5907
    - 2.7209
    seeds_slew_deg_s:
    - 5.4269
    - 5.9337
    - 5.3813
    - 5.3353
    - 5.4326
    - 5.5658
    - 5.4042
    - 5.4795
    - 5.3544
    - 5.37
- guidance:
    tf: 12.46
    lookahead: 11.97
  controller:
    kp: 0.9463
    kd: 0.2627
  tuning:
    f1_depth_aae_cm: 2.313
    f2_slew_deg_s: 5.7732
    violation: 0.0
  evaluation:
    depth_aae_cm: 2.4389
    depth_aae_cm_std: 0.081358
    depth_sde_cm: 2.8184
    depth_sde_cm_std: 0.090256
    depth_mae_cm: 8.201
    depth_mae_cm_std: 0.43187
    pitch_aae_deg: 1.6468
    pitch_aae_deg_std: 0.028395
    elevator_iaci_deg_s: 118.79
    elevator_iaci_deg_s_std: 2.8097
    elevator_sdci_deg: 2.3293
    elevator_sdci_deg_std: 0.054553
    slew_deg_s: 5.9746
    slew_deg_s_std: 0.2
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 2.3404
    - 2.4377
    - 2.3909
    - 2.2816
    - 2.5469
    - 2.5129
    - 2.4581
    - 2.5159
    - 2.5053
    - 2.3992
    seeds_slew_deg_s:
    - 5.9198
    - 6.4042
    - 5.9099
    - 5.8562
    - 6.1886
    - 6.1072
    - 5.9406
    - 5.9683
    - 5.672
    - 5.7793
- guidance:
    tf: 13.49
    lookahead: 14.44
  controller:
    kp: 0.6118
    kd: 0.3184
  tuning:
    f1_depth_aae_cm: 2.0477
    f2_slew_deg_s: 6.2062
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.854
    depth_aae_cm_std: 0.147
    depth_sde_cm: 2.2449
    depth_sde_cm_std: 0.15234
    depth_mae_cm: 6.0363
    depth_mae_cm_std: 1.0278
    pitch_aae_deg: 2.0665
    pitch_aae_deg_std: 0.023523
    elevator_iaci_deg_s: 69.454
    elevator_iaci_deg_s_std: 3.2018
    elevator_sdci_deg: 1.4327
    elevator_sdci_deg_std: 0.054993
    slew_deg_s: 6.216
    slew_deg_s_std: 0.20515
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.8194
    - 1.7008
    - 1.7549
    - 1.8473
    - 1.8908
    - 1.791
    - 2.1827
    - 1.6472
    - 2.007
    - 1.8989
    seeds_slew_deg_s:
    - 6.156
    - 6.6855
    - 6.0415
    - 6.0386
    - 6.2527
    - 6.3762
    - 6.3148
    - 6.2857
    - 5.9605
    - 6.0487
- guidance:
    tf: 13.49
    lookahead: 14.43
  controller:
    kp: 0.8173
    kd: 0.3184
  tuning:
    f1_depth_aae_cm: 1.6716
    f2_slew_deg_s: 6.3437
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.501
    depth_aae_cm_std: 0.09114
    depth_sde_cm: 1.8628
    depth_sde_cm_std: 0.11968
    depth_mae_cm: 6.3184
    depth_mae_cm_std: 0.65709
    pitch_aae_deg: 1.5847
    pitch_aae_deg_std: 0.025109
    elevator_iaci_deg_s: 78.673
    elevator_iaci_deg_s_std: 2.7599
    elevator_sdci_deg: 1.6119
    elevator_sdci_deg_std: 0.046896
    slew_deg_s: 6.3729
    slew_deg_s_std: 0.22169
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.4636
    - 1.3475
    - 1.4907
    - 1.6705
    - 1.5108
    - 1.5732
    - 1.4432
    - 1.4991
    - 1.6074
    - 1.4045
    seeds_slew_deg_s:
    - 6.3247
    - 6.8731
    - 6.2542
    - 6.1934
    - 6.4893
    - 6.5666
    - 6.3605
    - 6.4419
    - 6.0853
    - 6.1407
- guidance:
    tf: 12.18
    lookahead: 16.17
  controller:
    kp: 0.6108
    kd: 0.393
  tuning:
    f1_depth_aae_cm: 1.2997
    f2_slew_deg_s: 7.5838
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.2098
    depth_aae_cm_std: 0.078609
    depth_sde_cm: 1.5457
    depth_sde_cm_std: 0.12877
    depth_mae_cm: 4.8764
    depth_mae_cm_std: 0.83334
    pitch_aae_deg: 1.9427
    pitch_aae_deg_std: 0.036869
    elevator_iaci_deg_s: 68.959
    elevator_iaci_deg_s_std: 2.3464
    elevator_sdci_deg: 1.4126
    elevator_sdci_deg_std: 0.047547
    slew_deg_s: 7.5769
    slew_deg_s_std: 0.27129
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.1463
    - 1.208
    - 1.0446
    - 1.2109
    - 1.1787
    - 1.3034
    - 1.2836
    - 1.2418
    - 1.1618
    - 1.3191
    seeds_slew_deg_s:
    - 7.4928
    - 8.2413
    - 7.4062
    - 7.4221
    - 7.6389
    - 7.7478
    - 7.6411
    - 7.6398
    - 7.2227
    - 7.3166
- guidance:
    tf: 11.53
    lookahead: 17.45
  controller:
    kp: 0.9485
    kd: 0.3806
  tuning:
    f1_depth_aae_cm: 1.2963
    f2_slew_deg_s: 7.6112
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.1861
    depth_aae_cm_std: 0.086008
    depth_sde_cm: 1.4932
    depth_sde_cm_std: 0.10499
    depth_mae_cm: 5.099
    depth_mae_cm_std: 0.44626
    pitch_aae_deg: 1.3136
    pitch_aae_deg_std: 0.040251
    elevator_iaci_deg_s: 82.256
    elevator_iaci_deg_s_std: 4.3255
    elevator_sdci_deg: 1.6789
    elevator_sdci_deg_std: 0.068529
    slew_deg_s: 7.6273
    slew_deg_s_std: 0.26202
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.0577
    - 1.0376
    - 1.2846
    - 1.2142
    - 1.2224
    - 1.1395
    - 1.2788
    - 1.2124
    - 1.1313
    - 1.2819
    seeds_slew_deg_s:
    - 7.5956
    - 8.2444
    - 7.4701
    - 7.4227
    - 7.6689
    - 7.7441
    - 7.7458
    - 7.7254
    - 7.2285
    - 7.4271
- guidance:
    tf: 11.12
    lookahead: 16.17
  controller:
    kp: 0.6217
    kd: 0.4047
  tuning:
    f1_depth_aae_cm: 1.2232
    f2_slew_deg_s: 7.8288
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.106
    depth_aae_cm_std: 0.081459
    depth_sde_cm: 1.424
    depth_sde_cm_std: 0.13997
    depth_mae_cm: 4.3836
    depth_mae_cm_std: 1.0081
    pitch_aae_deg: 1.9033
    pitch_aae_deg_std: 0.027727
    elevator_iaci_deg_s: 70.688
    elevator_iaci_deg_s_std: 2.4793
    elevator_sdci_deg: 1.4493
    elevator_sdci_deg_std: 0.050454
    slew_deg_s: 7.8219
    slew_deg_s_std: 0.28115
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.0525
    - 1.0576
    - 0.95553
    - 1.1607
    - 1.0827
    - 1.2098
    - 1.191
    - 1.2148
    - 1.0345
    - 1.1008
    seeds_slew_deg_s:
    - 7.7435
    - 8.5098
    - 7.6412
    - 7.673
    - 7.877
    - 7.9966
    - 7.8902
    - 7.8891
    - 7.4463
    - 7.5526
- guidance:
    tf: 11.57
    lookahead: 13.82
  controller:
    kp: 0.8835
    kd: 0.3978
  tuning:
    f1_depth_aae_cm: 1.2035
    f2_slew_deg_s: 7.867
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.0989
    depth_aae_cm_std: 0.055465
    depth_sde_cm: 1.4041
    depth_sde_cm_std: 0.071786
    depth_mae_cm: 4.7853
    depth_mae_cm_std: 0.49358
    pitch_aae_deg: 1.4053
    pitch_aae_deg_std: 0.035492
    elevator_iaci_deg_s: 80.23
    elevator_iaci_deg_s_std: 2.7523
    elevator_sdci_deg: 1.6437
    elevator_sdci_deg_std: 0.049006
    slew_deg_s: 7.8965
    slew_deg_s_std: 0.26709
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.0753
    - 0.99201
    - 1.1765
    - 1.1463
    - 1.0853
    - 1.06
    - 1.114
    - 1.1648
    - 1.1317
    - 1.0426
    seeds_slew_deg_s:
    - 7.8724
    - 8.5462
    - 7.7313
    - 7.7383
    - 7.92
    - 8.0264
    - 8.0013
    - 7.9618
    - 7.5135
    - 7.6535
- guidance:
    tf: 11.83
    lookahead: 9.765
  controller:
    kp: 0.7578
    kd: 0.456
  tuning:
    f1_depth_aae_cm: 1.0018
    f2_slew_deg_s: 8.941
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.81751
    depth_aae_cm_std: 0.060772
    depth_sde_cm: 1.1408
    depth_sde_cm_std: 0.087715
    depth_mae_cm: 3.9512
    depth_mae_cm_std: 0.58523
    pitch_aae_deg: 1.571
    pitch_aae_deg_std: 0.034802
    elevator_iaci_deg_s: 80.259
    elevator_iaci_deg_s_std: 2.8457
    elevator_sdci_deg: 1.646
    elevator_sdci_deg_std: 0.056438
    slew_deg_s: 8.9366
    slew_deg_s_std: 0.32512
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.86255
    - 0.68676
    - 0.81749
    - 0.91746
    - 0.82886
    - 0.75956
    - 0.84124
    - 0.86047
    - 0.82618
    - 0.77452
    seeds_slew_deg_s:
    - 8.8926
    - 9.7336
    - 8.7421
    - 8.7326
    - 9.0067
    - 9.0962
    - 9.0318
    - 9.0143
    - 8.493
    - 8.6233
- guidance:
    tf: 11.83
    lookahead: 9.765
  controller:
    kp: 0.7578
    kd: 0.4647
  tuning:
    f1_depth_aae_cm: 0.99221
    f2_slew_deg_s: 9.1209
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.79633
    depth_aae_cm_std: 0.05383
    depth_sde_cm: 1.1228
    depth_sde_cm_std: 0.086797
    depth_mae_cm: 3.9236
    depth_mae_cm_std: 0.54097
    pitch_aae_deg: 1.5653
    pitch_aae_deg_std: 0.033975
    elevator_iaci_deg_s: 81.236
    elevator_iaci_deg_s_std: 2.9759
    elevator_sdci_deg: 1.666
    elevator_sdci_deg_std: 0.058557
    slew_deg_s: 9.1129
    slew_deg_s_std: 0.33435
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.82479
    - 0.67751
    - 0.79196
    - 0.89002
    - 0.80993
    - 0.75382
    - 0.82098
    - 0.83413
    - 0.79875
    - 0.76143
    seeds_slew_deg_s:
    - 9.0581
    - 9.9349
    - 8.9244
    - 8.9033
    - 9.1884
    - 9.2768
    - 9.2066
    - 9.1886
    - 8.654
    - 8.7934
- guidance:
    tf: 12.71
    lookahead: 16.49
  controller:
    kp: 0.7696
    kd: 0.4814
  tuning:
    f1_depth_aae_cm: 0.94781
    f2_slew_deg_s: 9.4495
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.7729
    depth_aae_cm_std: 0.04084
    depth_sde_cm: 1.1722
    depth_sde_cm_std: 0.1109
    depth_mae_cm: 4.1186
    depth_mae_cm_std: 0.60119
    pitch_aae_deg: 1.5233
    pitch_aae_deg_std: 0.027975
    elevator_iaci_deg_s: 82.431
    elevator_iaci_deg_s_std: 3.1969
    elevator_sdci_deg: 1.6907
    elevator_sdci_deg_std: 0.064111
    slew_deg_s: 9.4356
    slew_deg_s_std: 0.35218
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.75072
    - 0.68862
    - 0.75881
    - 0.85085
    - 0.7644
    - 0.79796
    - 0.80573
    - 0.78593
    - 0.74476
    - 0.78124
    seeds_slew_deg_s:
    - 9.329
    - 10.308
    - 9.2754
    - 9.2037
    - 9.5538
    - 9.6013
    - 9.5089
    - 9.5144
    - 8.9664
    - 9.0955
- guidance:
    tf: 10.22
    lookahead: 14.41
  controller:
    kp: 0.9279
    kd: 0.506
  tuning:
    f1_depth_aae_cm: 0.9457
    f2_slew_deg_s: 10.105
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.78594
    depth_aae_cm_std: 0.040978
    depth_sde_cm: 1.1041
    depth_sde_cm_std: 0.078364
    depth_mae_cm: 4.0533
    depth_mae_cm_std: 0.58543
    pitch_aae_deg: 1.283
    pitch_aae_deg_std: 0.033765
    elevator_iaci_deg_s: 90.177
    elevator_iaci_deg_s_std: 3.5752
    elevator_sdci_deg: 1.8549
    elevator_sdci_deg_std: 0.069258
    slew_deg_s: 10.057
    slew_deg_s_std: 0.3736
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.80847
    - 0.70839
    - 0.8152
    - 0.80982
    - 0.78526
    - 0.76334
    - 0.83264
    - 0.75973
    - 0.73608
    - 0.84051
    seeds_slew_deg_s:
    - 9.9738
    - 10.983
    - 9.9461
    - 9.8032
    - 10.152
    - 10.231
    - 10.129
    - 10.118
    - 9.5135
    - 9.723
- guidance:
    tf: 10.22
    lookahead: 17.27
  controller:
    kp: 0.9279
    kd: 0.5153
  tuning:
    f1_depth_aae_cm: 0.9444
    f2_slew_deg_s: 10.291
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.77306
    depth_aae_cm_std: 0.0382
    depth_sde_cm: 1.1077
    depth_sde_cm_std: 0.083353
    depth_mae_cm: 4.0688
    depth_mae_cm_std: 0.59956
    pitch_aae_deg: 1.2788
    pitch_aae_deg_std: 0.031457
    elevator_iaci_deg_s: 91.215
    elevator_iaci_deg_s_std: 3.5671
    elevator_sdci_deg: 1.8768
    elevator_sdci_deg_std: 0.070989
    slew_deg_s: 10.251
    slew_deg_s_std: 0.38174
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.78751
    - 0.69902
    - 0.79322
    - 0.81001
    - 0.76719
    - 0.75312
    - 0.82069
    - 0.75089
    - 0.73014
    - 0.81884
    seeds_slew_deg_s:
    - 10.151
    - 11.2
    - 10.141
    - 9.9946
    - 10.36
    - 10.423
    - 10.317
    - 10.319
    - 9.709
    - 9.8984
- guidance:
    tf: 10.17
    lookahead: 17.26
  controller:
    kp: 0.9279
    kd: 0.5153
  tuning:
    f1_depth_aae_cm: 0.93989
    f2_slew_deg_s: 10.292
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.77131
    depth_aae_cm_std: 0.038353
    depth_sde_cm: 1.1049
    depth_sde_cm_std: 0.082855
    depth_mae_cm: 4.0571
    depth_mae_cm_std: 0.59694
    pitch_aae_deg: 1.279
    pitch_aae_deg_std: 0.031588
    elevator_iaci_deg_s: 91.244
    elevator_iaci_deg_s_std: 3.5708
    elevator_sdci_deg: 1.8774
    elevator_sdci_deg_std: 0.07098
    slew_deg_s: 10.252
    slew_deg_s_std: 0.38182
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.78601
    - 0.69659
    - 0.79252
    - 0.8073
    - 0.76573
    - 0.75169
    - 0.81865
    - 0.74901
    - 0.72803
    - 0.81754
    seeds_slew_deg_s:
    - 10.152
    - 11.201
    - 10.141
    - 9.9951
    - 10.36
    - 10.424
    - 10.318
    - 10.319
    - 9.7085
    - 9.8996
- guidance:
    tf: 10.21
    lookahead: 12.09
  controller:
    kp: 0.9284
    kd: 0.5153
  tuning:
    f1_depth_aae_cm: 0.93361
    f2_slew_deg_s: 10.31
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.77696
    depth_aae_cm_std: 0.042028
    depth_sde_cm: 1.084
    depth_sde_cm_std: 0.075711
    depth_mae_cm: 3.9848
    depth_mae_cm_std: 0.5759
    pitch_aae_deg: 1.2821
    pitch_aae_deg_std: 0.033857
    elevator_iaci_deg_s: 91.829
    elevator_iaci_deg_s_std: 3.6444
    elevator_sdci_deg: 1.89
    elevator_sdci_deg_std: 0.071116
    slew_deg_s: 10.263
    slew_deg_s_std: 0.38323
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.80371
    - 0.70036
    - 0.80723
    - 0.79833
    - 0.77925
    - 0.75317
    - 0.82279
    - 0.7474
    - 0.72323
    - 0.83418
    seeds_slew_deg_s:
    - 10.176
    - 11.214
    - 10.152
    - 10.005
    - 10.356
    - 10.439
    - 10.338
    - 10.32
    - 9.7018
    - 9.9246
- guidance:
    tf: 10.37
    lookahead: 9.675
  controller:
    kp: 0.7717
    kd: 0.5358
  tuning:
    f1_depth_aae_cm: 0.79506
    f2_slew_deg_s: 10.663
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.693
    depth_aae_cm_std: 0.034204
    depth_sde_cm: 1.011
    depth_sde_cm_std: 0.080722
    depth_mae_cm: 3.5801
    depth_mae_cm_std: 0.46688
    pitch_aae_deg: 1.5191
    pitch_aae_deg_std: 0.029813
    elevator_iaci_deg_s: 92.371
    elevator_iaci_deg_s_std: 3.7138
    elevator_sdci_deg: 1.9001
    elevator_sdci_deg_std: 0.074954
    slew_deg_s: 10.649
    slew_deg_s_std: 0.40957
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.69057
    - 0.61145
    - 0.68761
    - 0.75012
    - 0.70199
    - 0.68698
    - 0.73069
    - 0.69875
    - 0.67958
    - 0.69228
    seeds_slew_deg_s:
    - 10.539
    - 11.67
    - 10.487
    - 10.399
    - 10.762
    - 10.825
    - 10.746
    - 10.712
    - 10.06
    - 10.289
- guidance:
    tf: 7.918
    lookahead: 5.344
  controller:
    kp: 0.7384
    kd: 0.5731
  tuning:
    f1_depth_aae_cm: 0.78787
    f2_slew_deg_s: 11.641
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.79134
    depth_aae_cm_std: 0.058361
    depth_sde_cm: 1.0257
    depth_sde_cm_std: 0.070529
    depth_mae_cm: 3.2938
    depth_mae_cm_std: 0.50517
    pitch_aae_deg: 1.6103
    pitch_aae_deg_std: 0.037995
    elevator_iaci_deg_s: 103.37
    elevator_iaci_deg_s_std: 5.1721
    elevator_sdci_deg: 2.1271
    elevator_sdci_deg_std: 0.092682
    slew_deg_s: 11.62
    slew_deg_s_std: 0.47961
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.77662
    - 0.70723
    - 0.86536
    - 0.80948
    - 0.81749
    - 0.69206
    - 0.86694
    - 0.75067
    - 0.78182
    - 0.84575
    seeds_slew_deg_s:
    - 11.558
    - 12.804
    - 11.457
    - 11.378
    - 11.664
    - 11.794
    - 11.811
    - 11.603
    - 10.815
    - 11.316
- guidance:
    tf: 8.634
    lookahead: 17.45
  controller:
    kp: 0.878
    kd: 0.6462
  tuning:
    f1_depth_aae_cm: 0.73267
    f2_slew_deg_s: 13.306
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.62674
    depth_aae_cm_std: 0.033288
    depth_sde_cm: 0.95755
    depth_sde_cm_std: 0.084262
    depth_mae_cm: 3.4514
    depth_mae_cm_std: 0.49437
    pitch_aae_deg: 1.3304
    pitch_aae_deg_std: 0.023892
    elevator_iaci_deg_s: 115.6
    elevator_iaci_deg_s_std: 4.7243
    elevator_sdci_deg: 2.3933
    elevator_sdci_deg_std: 0.10294
    slew_deg_s: 13.333
    slew_deg_s_std: 0.53253
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.60106
    - 0.54993
    - 0.61732
    - 0.67326
    - 0.63382
    - 0.64291
    - 0.66912
    - 0.61662
    - 0.62939
    - 0.63393
    seeds_slew_deg_s:
    - 13.099
    - 14.677
    - 13.264
    - 12.965
    - 13.577
    - 13.429
    - 13.448
    - 13.386
    - 12.573
    - 12.917
- guidance:
    tf: 7.914
    lookahead: 5.344
  controller:
    kp: 0.8396
    kd: 0.6483
  tuning:
    f1_depth_aae_cm: 0.68694
    f2_slew_deg_s: 13.476
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.6202
    depth_aae_cm_std: 0.048927
    depth_sde_cm: 0.85574
    depth_sde_cm_std: 0.05442
    depth_mae_cm: 2.9416
    depth_mae_cm_std: 0.43382
    pitch_aae_deg: 1.4023
    pitch_aae_deg_std: 0.033585
    elevator_iaci_deg_s: 117.23
    elevator_iaci_deg_s_std: 4.9839
    elevator_sdci_deg: 2.4238
    elevator_sdci_deg_std: 0.10517
    slew_deg_s: 13.444
    slew_deg_s_std: 0.55108
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.63991
    - 0.56538
    - 0.67348
    - 0.61118
    - 0.63377
    - 0.5909
    - 0.66478
    - 0.56335
    - 0.55485
    - 0.70442
    seeds_slew_deg_s:
    - 13.352
    - 14.825
    - 13.349
    - 13.124
    - 13.548
    - 13.556
    - 13.65
    - 13.415
    - 12.545
    - 13.075
- guidance:
    tf: 6.884
    lookahead: 6.25
  controller:
    kp: 0.8112
    kd: 0.7607
  tuning:
    f1_depth_aae_cm: 0.62008
    f2_slew_deg_s: 16.627
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.54972
    depth_aae_cm_std: 0.023036
    depth_sde_cm: 0.77909
    depth_sde_cm_std: 0.048754
    depth_mae_cm: 2.703
    depth_mae_cm_std: 0.36484
    pitch_aae_deg: 1.433
    pitch_aae_deg_std: 0.026081
    elevator_iaci_deg_s: 144.52
    elevator_iaci_deg_s_std: 6.8332
    elevator_sdci_deg: 2.9949
    elevator_sdci_deg_std: 0.14637
    slew_deg_s: 16.644
    slew_deg_s_std: 0.74649
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.55499
    - 0.4978
    - 0.56722
    - 0.56829
    - 0.56149
    - 0.53225
    - 0.57834
    - 0.5284
    - 0.54487
    - 0.56353
    seeds_slew_deg_s:
    - 16.474
    - 18.524
    - 16.656
    - 16.139
    - 16.965
    - 16.426
    - 16.983
    - 16.475
    - 15.481
    - 16.316
- guidance:
    tf: 6.759
    lookahead: 5.186
  controller:
    kp: 0.8112
    kd: 0.807
  tuning:
    f1_depth_aae_cm: 0.60346
    f2_slew_deg_s: 18.203
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.53224
    depth_aae_cm_std: 0.020496
    depth_sde_cm: 0.7546
    depth_sde_cm_std: 0.044115
    depth_mae_cm: 2.6283
    depth_mae_cm_std: 0.33983
    pitch_aae_deg: 1.4314
    pitch_aae_deg_std: 0.025616
    elevator_iaci_deg_s: 158.8
    elevator_iaci_deg_s_std: 8.0802
    elevator_sdci_deg: 3.2925
    elevator_sdci_deg_std: 0.17081
    slew_deg_s: 18.216
    slew_deg_s_std: 0.87156
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.53806
    - 0.48631
    - 0.55008
    - 0.54848
    - 0.5473
    - 0.51777
    - 0.55323
    - 0.51299
    - 0.52358
    - 0.54462
    seeds_slew_deg_s:
    - 18.079
    - 20.393
    - 18.255
    - 17.601
    - 18.611
    - 17.787
    - 18.676
    - 17.917
    - 16.895
    - 17.947
- guidance:
    tf: 6.375
    lookahead: 4.138
  controller:
    kp: 1.007
    kd: 0.878
  tuning:
    f1_depth_aae_cm: 0.60099
    f2_slew_deg_s: 21.105
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.53041
    depth_aae_cm_std: 0.029622
    depth_sde_cm: 0.73442
    depth_sde_cm_std: 0.035031
    depth_mae_cm: 2.7458
    depth_mae_cm_std: 0.33984
    pitch_aae_deg: 1.1749
    pitch_aae_deg_std: 0.02215
    elevator_iaci_deg_s: 187.73
    elevator_iaci_deg_s_std: 10.574
    elevator_sdci_deg: 3.895
    elevator_sdci_deg_std: 0.21811
    slew_deg_s: 21.114
    slew_deg_s_std: 1.1212
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.55061
    - 0.48358
    - 0.56915
    - 0.56967
    - 0.54861
    - 0.52655
    - 0.52948
    - 0.51884
    - 0.47896
    - 0.52864
    seeds_slew_deg_s:
    - 21.086
    - 23.782
    - 21.295
    - 20.131
    - 21.666
    - 20.242
    - 21.828
    - 20.531
    - 19.523
    - 21.052
- guidance:
    tf: 6.375
    lookahead: 5.275
  controller:
    kp: 1.007
    kd: 0.8822
  tuning:
    f1_depth_aae_cm: 0.59591
    f2_slew_deg_s: 21.23
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.52238
    depth_aae_cm_std: 0.022205
    depth_sde_cm: 0.74021
    depth_sde_cm_std: 0.039216
    depth_mae_cm: 2.7578
    depth_mae_cm_std: 0.34409
    pitch_aae_deg: 1.1692
    pitch_aae_deg_std: 0.024066
    elevator_iaci_deg_s: 189.48
    elevator_iaci_deg_s_std: 10.67
    elevator_sdci_deg: 3.9335
    elevator_sdci_deg_std: 0.22075
    slew_deg_s: 21.27
    slew_deg_s_std: 1.1194
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.52566
    - 0.47805
    - 0.5424
    - 0.54681
    - 0.54487
    - 0.52309
    - 0.53396
    - 0.51724
    - 0.48657
    - 0.52519
    seeds_slew_deg_s:
    - 21.115
    - 23.863
    - 21.507
    - 20.151
    - 22.02
    - 20.279
    - 21.956
    - 20.728
    - 19.798
    - 21.286
- guidance:
    tf: 5.877
    lookahead: 5.339
  controller:
    kp: 0.9328
    kd: 0.904
  tuning:
    f1_depth_aae_cm: 0.57522
    f2_slew_deg_s: 22.319
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.50688
    depth_aae_cm_std: 0.021151
    depth_sde_cm: 0.71083
    depth_sde_cm_std: 0.03716
    depth_mae_cm: 2.5404
    depth_mae_cm_std: 0.3403
    pitch_aae_deg: 1.2555
    pitch_aae_deg_std: 0.025
    elevator_iaci_deg_s: 197.81
    elevator_iaci_deg_s_std: 12.107
    elevator_sdci_deg: 4.1038
    elevator_sdci_deg_std: 0.24631
    slew_deg_s: 22.285
    slew_deg_s_std: 1.2466
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.50616
    - 0.4659
    - 0.52877
    - 0.53001
    - 0.53224
    - 0.50079
    - 0.51999
    - 0.49989
    - 0.47726
    - 0.50777
    seeds_slew_deg_s:
    - 22.245
    - 25.164
    - 22.499
    - 21.108
    - 23.054
    - 21.18
    - 23.066
    - 21.584
    - 20.582
    - 22.365
- guidance:
    tf: 5.877
    lookahead: 5.216
  controller:
    kp: 0.9328
    kd: 0.904
  tuning:
    f1_depth_aae_cm: 0.57493
    f2_slew_deg_s: 22.324
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.50698
    depth_aae_cm_std: 0.021599
    depth_sde_cm: 0.71003
    depth_sde_cm_std: 0.036639
    depth_mae_cm: 2.5383
    depth_mae_cm_std: 0.33927
    pitch_aae_deg: 1.2558
    pitch_aae_deg_std: 0.024885
    elevator_iaci_deg_s: 197.79
    elevator_iaci_deg_s_std: 12.108
    elevator_sdci_deg: 4.1031
    elevator_sdci_deg_std: 0.24634
    slew_deg_s: 22.286
    slew_deg_s_std: 1.2473
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.50722
    - 0.46594
    - 0.53018
    - 0.53098
    - 0.53237
    - 0.50075
    - 0.51937
    - 0.49946
    - 0.4758
    - 0.50777
    seeds_slew_deg_s:
    - 22.26
    - 25.173
    - 22.494
    - 21.12
    - 23.039
    - 21.192
    - 23.07
    - 21.58
    - 20.572
    - 22.359
- guidance:
    tf: 5.855
    lookahead: 5.717
  controller:
    kp: 1.007
    kd: 0.976
  tuning:
    f1_depth_aae_cm: 0.56966
    f2_slew_deg_s: 26.373
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.49853
    depth_aae_cm_std: 0.018615
    depth_sde_cm: 0.71259
    depth_sde_cm_std: 0.044177
    depth_mae_cm: 2.6409
    depth_mae_cm_std: 0.35153
    pitch_aae_deg: 1.167
    pitch_aae_deg_std: 0.026806
    elevator_iaci_deg_s: 236.49
    elevator_iaci_deg_s_std: 17.219
    elevator_sdci_deg: 4.8984
    elevator_sdci_deg_std: 0.34029
    slew_deg_s: 26.246
    slew_deg_s_std: 1.7011
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.48307
    - 0.4625
    - 0.50102
    - 0.519
    - 0.52241
    - 0.50206
    - 0.51369
    - 0.50902
    - 0.47445
    - 0.49808
    seeds_slew_deg_s:
    - 26.254
    - 29.714
    - 26.758
    - 24.27
    - 27.657
    - 24.314
    - 27.321
    - 25.034
    - 24.25
    - 26.889
- guidance:
    tf: 5.851
    lookahead: 5.314
  controller:
    kp: 0.9653
    kd: 0.9869
  tuning:
    f1_depth_aae_cm: 0.56651
    f2_slew_deg_s: 27.138
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.49296
    depth_aae_cm_std: 0.018364
    depth_sde_cm: 0.70518
    depth_sde_cm_std: 0.044888
    depth_mae_cm: 2.5904
    depth_mae_cm_std: 0.3515
    pitch_aae_deg: 1.213
    pitch_aae_deg_std: 0.027043
    elevator_iaci_deg_s: 242.0
    elevator_iaci_deg_s_std: 17.987
    elevator_sdci_deg: 5.0069
    elevator_sdci_deg_std: 0.35581
    slew_deg_s: 26.9
    slew_deg_s_std: 1.773
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.47465
    - 0.45695
    - 0.49289
    - 0.51272
    - 0.51648
    - 0.49556
    - 0.50887
    - 0.5047
    - 0.473
    - 0.49374
    seeds_slew_deg_s:
    - 27.043
    - 30.565
    - 27.418
    - 24.903
    - 28.264
    - 24.934
    - 27.994
    - 25.548
    - 24.768
    - 27.56
- guidance:
    tf: 5.851
    lookahead: 4.083
  controller:
    kp: 0.9365
    kd: 0.9915
  tuning:
    f1_depth_aae_cm: 0.55952
    f2_slew_deg_s: 27.561
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.48729
    depth_aae_cm_std: 0.019621
    depth_sde_cm: 0.68708
    depth_sde_cm_std: 0.039177
    depth_mae_cm: 2.5132
    depth_mae_cm_std: 0.33824
    pitch_aae_deg: 1.249
    pitch_aae_deg_std: 0.026554
    elevator_iaci_deg_s: 243.01
    elevator_iaci_deg_s_std: 17.864
    elevator_sdci_deg: 5.0252
    elevator_sdci_deg_std: 0.35588
    slew_deg_s: 27.169
    slew_deg_s_std: 1.7897
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.47717
    - 0.44864
    - 0.50022
    - 0.51275
    - 0.50942
    - 0.4876
    - 0.49601
    - 0.49662
    - 0.45934
    - 0.48513
    seeds_slew_deg_s:
    - 27.586
    - 31.083
    - 27.536
    - 25.376
    - 28.224
    - 25.509
    - 28.288
    - 25.643
    - 24.819
    - 27.629
paper:
  tuning:
    f1_depth_aae_cm: 45.216
    f2_slew_deg_s: 3.3553
    violation: 6.9539
  evaluation:
    depth_aae_cm: 42.599
    depth_aae_cm_std: 0.12771
    depth_sde_cm: 35.425
    depth_sde_cm_std: 0.093484
    depth_mae_cm: 92.348
    depth_mae_cm_std: 0.34488
    pitch_aae_deg: 37.844
    pitch_aae_deg_std: 0.069136
    elevator_iaci_deg_s: 60.084
    elevator_iaci_deg_s_std: 0.62213
    elevator_sdci_deg: 1.1893
    elevator_sdci_deg_std: 0.010593
    slew_deg_s: 3.3677
    slew_deg_s_std: 0.11832
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 42.487
    - 42.793
    - 42.478
    - 42.605
    - 42.352
    - 42.735
    - 42.561
    - 42.625
    - 42.629
    - 42.723
    seeds_slew_deg_s:
    - 3.4174
    - 3.6179
    - 3.2418
    - 3.2617
    - 3.3177
    - 3.4726
    - 3.3941
    - 3.4292
    - 3.2007
    - 3.3236
restarts:
- seed: 0
  sims: 1600
  hypervolume: 40.418
  front:
  - - 990.19
    - 0.019888
  - - 982.89
    - 0.020054
  - - 944.82
    - 0.021067
  - - 916.25
    - 0.021832
  - - 870.96
    - 0.02318
  - - 747.98
    - 0.026413
  - - 690.13
    - 0.027918
  - - 689.81
    - 0.027935
  - - 623.07
    - 0.028508
  - - 587.27
    - 0.029092
  - - 537.27
    - 0.029522
  - - 509.1
    - 0.030716
  - - 215.49
    - 0.077603
  - - 192.45
    - 0.10308
  - - 175.54
    - 0.1048
  - - 161.2
    - 0.10764
  - - 144.8
    - 0.1228
  - - 108.35
    - 0.22732
  - - 17.066
    - 2.274
  - - 5.658
    - 3.8651
  - - 4.5091
    - 6.0165
  - - 2.3321
    - 6.1219
  - - 0.9476
    - 9.4503
  - - 0.79481
    - 10.663
  - - 0.731
    - 62.065
  - - 0.72715
    - 62.172
  - - 0.6871
    - 64.388
  - - 0.655
    - 66.297
  - - 0.63799
    - 68.127
  - - 0.63496
    - 69.871
  - - 0.63034
    - 76.917
  - - 0.60815
    - 77.605
- seed: 1
  sims: 1600
  hypervolume: 19.561
  front:
  - - 510.79
    - 0.86476
  - - 505.53
    - 0.86487
  - - 459.84
    - 0.86538
  - - 458.17
    - 0.8654
  - - 423.34
    - 0.86597
  - - 386.41
    - 0.91614
  - - 374.05
    - 0.96401
  - - 354.59
    - 1.1468
  - - 345.87
    - 1.147
  - - 320.92
    - 1.5417
  - - 312.74
    - 1.6994
  - - 311.39
    - 2.0846
  - - 16.862
    - 3.4662
  - - 11.722
    - 3.7568
  - - 10.357
    - 7.0103
  - - 10.049
    - 7.0712
  - - 4.1012
    - 7.5136
  - - 1.9516
    - 8.1948
  - - 1.0026
    - 8.9406
  - - 0.99296
    - 9.1202
  - - 0.91119
    - 11.28
  - - 0.78779
    - 11.642
  - - 0.68696
    - 13.476
  - - 0.62008
    - 16.627
  - - 0.60347
    - 18.202
  - - 0.60106
    - 21.103
  - - 0.59597
    - 21.231
  - - 0.57521
    - 22.321
  - - 0.57492
    - 22.327
  - - 0.56968
    - 26.37
  - - 0.56652
    - 27.135
  - - 0.55952
    - 27.563
- seed: 2
  sims: 1600
  hypervolume: 47.993
  front:
  - - 11.591
    - 3.5998
  - - 7.8186
    - 3.8305
  - - 4.2465
    - 3.921
  - - 3.8741
    - 4.6209
  - - 3.7072
    - 4.8351
  - - 3.5553
    - 4.8755
  - - 3.3956
    - 5.031
  - - 3.1769
    - 5.2346
  - - 2.6502
    - 5.392
  - - 2.3135
    - 5.7746
  - - 2.0479
    - 6.206
  - - 1.6718
    - 6.3436
  - - 1.2997
    - 7.583
  - - 1.2965
    - 7.6105
  - - 1.2233
    - 7.8285
  - - 1.2037
    - 7.8662
  - - 0.94552
    - 10.105
  - - 0.94412
    - 10.292
  - - 0.94028
    - 10.293
  - - 0.93383
    - 10.311
  - - 0.8914
    - 11.585
  - - 0.73269
    - 13.305
  - - 0.66488
    - 18.043
  - - 0.65805
    - 18.251
  - - 0.65394
    - 18.497
  - - 0.6384
    - 18.809
  - - 0.61482
    - 21.641
  - - 0.58434
    - 24.064
  - - 0.58242
    - 24.145
  - - 0.57396
    - 27.029
  - - 0.56977
    - 27.175
  - - 0.56792
    - 27.217
provenance:
  command: depthbench-tune --fronts --out conf/gains/tuned
  objectives:
    f1_depth_aae_cm: depth AAE over [35 s, T) of the tuning run, cm, mean over the tuning seeds
    f2_slew_deg_s: elevator mean slew rate over [35 s, T), deg/s, mean over the tuning seeds
    constraints: no diverged run; no run the verdict rule calls oscillates
  optimiser: pymoo NSGA-II (pymoo 0.6.2)
  optimiser_settings:
    crossover: 'SBX (pymoo default: prob 0.9, eta 15)'
    mutation: 'PM (pymoo default: eta 20)'
    eliminate_duplicates: true
    initial_population: Latin hypercube (scipy.stats.qmc) drawn with the restart's seed; no paper set
  population: 32
  generations: 25
  restart_seeds:
  - 0
  - 1
  - 2
  budget_simulations: 4800
  tuning_scenario:
  - scenario=tuning_step
  - disturbance=ballast_tuning
  tuning_seeds:
  - 1000
  - 1001
  evaluation: qu2025_step + ballast, seeds 0-9, Table 2 indices over the final 60 s
  search_boxes:
    guidance.tf:
    - 1.0
    - 60.0
    - log
    guidance.lookahead:
    - 0.5
    - 20.0
    - log
    controller.kp:
    - 0.001
    - 100.0
    - log
    controller.kd:
    - 0.001
    - 30.0
    - log
  hypervolume_reference:
  - 10.0
  - 10.0
  code_version:
    depthbench: 0.1.0
    git_commit: 91f746389826f9976e10261be84805fc2c84b9f1
    git_dirty: false
  date: '2026-12-17T17:25:47Z'
  wall_seconds: 234.89
  simulation_seconds: 243.46
