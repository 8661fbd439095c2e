# Tracking-effort front, written by depthbench-tune --fronts (docs/tuning.md); do not edit by hand.
# points: the rounded front (tuning objectives f1, f2; evaluation means over seeds 0-9);
# gains=tuned selects from it (tuned_effort=<deg/s>).
plant: remus100
guidance: proposed
controller: pd
points:
- guidance:
    tf: 23.05
    lookahead: 6.821
  controller:
    kp: 0.001473
    kd: 0.001057
  tuning:
    f1_depth_aae_cm: 1172.8
    f2_slew_deg_s: 0.034945
    violation: 0.0
  evaluation:
    depth_aae_cm: 1026.3
    depth_aae_cm_std: 0.086897
    depth_sde_cm: 501.56
    depth_sde_cm_std: 0.12752
    depth_mae_cm: 1992.2
    depth_mae_cm_std: 0.12039
    pitch_aae_deg: 381.46
    pitch_aae_deg_std: 0.036484
    elevator_iaci_deg_s: 488.95
    elevator_iaci_deg_s_std: 0.0035667
    elevator_sdci_deg: 0.35362
    elevator_sdci_deg_std: 9.2175e-05
    slew_deg_s: 0.028286
    slew_deg_s_std: 0.00054006
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 1026.3
    - 1026.2
    - 1026.1
    - 1026.2
    - 1026.3
    - 1026.2
    - 1026.3
    - 1026.2
    - 1026.3
    - 1026.4
    seeds_slew_deg_s:
    - 0.028503
    - 0.02927
    - 0.027773
    - 0.027374
    - 0.027876
    - 0.028403
    - 0.028459
    - 0.028995
    - 0.027991
    - 0.02822
- guidance:
    tf: 22.29
    lookahead: 6.821
  controller:
    kp: 0.001507
    kd: 0.001015
  tuning:
    f1_depth_aae_cm: 1161.3
    f2_slew_deg_s: 0.035776
    violation: 0.0
  evaluation:
    depth_aae_cm: 1013.7
    depth_aae_cm_std: 0.098598
    depth_sde_cm: 494.3
    depth_sde_cm_std: 0.12483
    depth_mae_cm: 1961.1
    depth_mae_cm_std: 0.15251
    pitch_aae_deg: 394.72
    pitch_aae_deg_std: 0.043508
    elevator_iaci_deg_s: 486.98
    elevator_iaci_deg_s_std: 0.0042386
    elevator_sdci_deg: 0.373
    elevator_sdci_deg_std: 0.00010282
    slew_deg_s: 0.028533
    slew_deg_s_std: 0.0005055
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 1013.8
    - 1013.6
    - 1013.5
    - 1013.7
    - 1013.8
    - 1013.7
    - 1013.7
    - 1013.7
    - 1013.8
    - 1013.9
    seeds_slew_deg_s:
    - 0.028773
    - 0.0294
    - 0.028059
    - 0.027682
    - 0.028113
    - 0.028608
    - 0.02869
    - 0.02925
    - 0.028257
    - 0.028499
- guidance:
    tf: 20.09
    lookahead: 7.908
  controller:
    kp: 0.001572
    kd: 0.001015
  tuning:
    f1_depth_aae_cm: 1138.4
    f2_slew_deg_s: 0.037265
    violation: 0.0
  evaluation:
    depth_aae_cm: 985.97
    depth_aae_cm_std: 0.10936
    depth_sde_cm: 480.57
    depth_sde_cm_std: 0.13754
    depth_mae_cm: 1900.9
    depth_mae_cm_std: 0.20825
    pitch_aae_deg: 416.48
    pitch_aae_deg_std: 0.045896
    elevator_iaci_deg_s: 483.37
    elevator_iaci_deg_s_std: 0.004634
    elevator_sdci_deg: 0.39895
    elevator_sdci_deg_std: 0.00012227
    slew_deg_s: 0.029457
    slew_deg_s_std: 0.00049376
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 986.02
    - 985.86
    - 985.72
    - 985.94
    - 986.08
    - 985.94
    - 985.98
    - 985.94
    - 986.07
    - 986.11
    seeds_slew_deg_s:
    - 0.029731
    - 0.030256
    - 0.02898
    - 0.028648
    - 0.029029
    - 0.029504
    - 0.029598
    - 0.030203
    - 0.029173
    - 0.029444
- guidance:
    tf: 50.54
    lookahead: 5.255
  controller:
    kp: 0.004361
    kd: 0.001514
  tuning:
    f1_depth_aae_cm: 1095.0
    f2_slew_deg_s: 0.043464
    violation: 0.0
  evaluation:
    depth_aae_cm: 905.9
    depth_aae_cm_std: 0.1962
    depth_sde_cm: 464.93
    depth_sde_cm_std: 0.037424
    depth_mae_cm: 1717.5
    depth_mae_cm_std: 2.2115
    pitch_aae_deg: 145.58
    pitch_aae_deg_std: 0.058119
    elevator_iaci_deg_s: 485.1
    elevator_iaci_deg_s_std: 0.014905
    elevator_sdci_deg: 0.33679
    elevator_sdci_deg_std: 0.00027671
    slew_deg_s: 0.036483
    slew_deg_s_std: 0.00082099
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 905.99
    - 905.72
    - 905.49
    - 905.87
    - 906.24
    - 905.79
    - 905.95
    - 905.85
    - 905.99
    - 906.09
    seeds_slew_deg_s:
    - 0.036789
    - 0.037822
    - 0.035978
    - 0.035137
    - 0.036512
    - 0.037366
    - 0.036536
    - 0.037301
    - 0.035917
    - 0.035475
- guidance:
    tf: 21.75
    lookahead: 8.46
  controller:
    kp: 0.002761
    kd: 0.001047
  tuning:
    f1_depth_aae_cm: 1046.4
    f2_slew_deg_s: 0.044515
    violation: 0.0
  evaluation:
    depth_aae_cm: 878.63
    depth_aae_cm_std: 0.45367
    depth_sde_cm: 424.93
    depth_sde_cm_std: 0.18094
    depth_mae_cm: 1661.3
    depth_mae_cm_std: 0.73374
    pitch_aae_deg: 314.91
    pitch_aae_deg_std: 0.17707
    elevator_iaci_deg_s: 470.74
    elevator_iaci_deg_s_std: 0.029457
    elevator_sdci_deg: 0.4897
    elevator_sdci_deg_std: 0.00039101
    slew_deg_s: 0.034015
    slew_deg_s_std: 0.00056466
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 878.91
    - 878.13
    - 877.66
    - 878.56
    - 879.32
    - 878.59
    - 878.72
    - 878.5
    - 878.8
    - 879.13
    seeds_slew_deg_s:
    - 0.0345
    - 0.034799
    - 0.03321
    - 0.033224
    - 0.033464
    - 0.034014
    - 0.034212
    - 0.034853
    - 0.033881
    - 0.033999
- guidance:
    tf: 14.95
    lookahead: 17.27
  controller:
    kp: 0.00252
    kd: 0.001756
  tuning:
    f1_depth_aae_cm: 958.86
    f2_slew_deg_s: 0.051882
    violation: 0.0
  evaluation:
    depth_aae_cm: 773.27
    depth_aae_cm_std: 0.71263
    depth_sde_cm: 384.51
    depth_sde_cm_std: 0.41685
    depth_mae_cm: 1466.8
    depth_mae_cm_std: 1.3561
    pitch_aae_deg: 417.17
    pitch_aae_deg_std: 0.27809
    elevator_iaci_deg_s: 459.24
    elevator_iaci_deg_s_std: 0.044138
    elevator_sdci_deg: 0.53431
    elevator_sdci_deg_std: 0.00070371
    slew_deg_s: 0.043216
    slew_deg_s_std: 0.00096508
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 773.57
    - 772.43
    - 771.64
    - 773.25
    - 774.1
    - 773.39
    - 773.18
    - 773.32
    - 773.71
    - 774.11
    seeds_slew_deg_s:
    - 0.043715
    - 0.044935
    - 0.041913
    - 0.041644
    - 0.042838
    - 0.043399
    - 0.043688
    - 0.04432
    - 0.042677
    - 0.043035
- guidance:
    tf: 16.24
    lookahead: 8.46
  controller:
    kp: 0.002761
    kd: 0.001132
  tuning:
    f1_depth_aae_cm: 921.81
    f2_slew_deg_s: 0.054829
    violation: 0.0
  evaluation:
    depth_aae_cm: 740.27
    depth_aae_cm_std: 0.70464
    depth_sde_cm: 361.23
    depth_sde_cm_std: 0.18487
    depth_mae_cm: 1372.8
    depth_mae_cm_std: 0.77305
    pitch_aae_deg: 411.93
    pitch_aae_deg_std: 0.40935
    elevator_iaci_deg_s: 454.46
    elevator_iaci_deg_s_std: 0.068729
    elevator_sdci_deg: 0.61289
    elevator_sdci_deg_std: 0.00083956
    slew_deg_s: 0.039718
    slew_deg_s_std: 0.00059335
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 740.7
    - 739.45
    - 738.73
    - 740.2
    - 741.3
    - 740.29
    - 740.35
    - 740.12
    - 740.51
    - 741.03
    seeds_slew_deg_s:
    - 0.040385
    - 0.040283
    - 0.038855
    - 0.038892
    - 0.039255
    - 0.039677
    - 0.039817
    - 0.040754
    - 0.039545
    - 0.039717
- guidance:
    tf: 11.98
    lookahead: 19.61
  controller:
    kp: 0.002772
    kd: 0.001395
  tuning:
    f1_depth_aae_cm: 802.57
    f2_slew_deg_s: 0.055199
    violation: 0.0
  evaluation:
    depth_aae_cm: 607.12
    depth_aae_cm_std: 0.73854
    depth_sde_cm: 318.23
    depth_sde_cm_std: 0.32143
    depth_mae_cm: 1153.1
    depth_mae_cm_std: 0.81723
    pitch_aae_deg: 485.58
    pitch_aae_deg_std: 0.40772
    elevator_iaci_deg_s: 441.73
    elevator_iaci_deg_s_std: 0.069464
    elevator_sdci_deg: 0.63837
    elevator_sdci_deg_std: 0.00096711
    slew_deg_s: 0.042511
    slew_deg_s_std: 0.00072231
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 607.56
    - 606.24
    - 605.42
    - 607.08
    - 608.04
    - 607.29
    - 607.17
    - 607.04
    - 607.43
    - 607.89
    seeds_slew_deg_s:
    - 0.043131
    - 0.043351
    - 0.041337
    - 0.041566
    - 0.042048
    - 0.042535
    - 0.042792
    - 0.043694
    - 0.042109
    - 0.042547
- guidance:
    tf: 10.7
    lookahead: 18.61
  controller:
    kp: 0.00252
    kd: 0.001756
  tuning:
    f1_depth_aae_cm: 756.35
    f2_slew_deg_s: 0.06023
    violation: 0.0
  evaluation:
    depth_aae_cm: 559.75
    depth_aae_cm_std: 1.0853
    depth_sde_cm: 302.57
    depth_sde_cm_std: 0.37311
    depth_mae_cm: 1074.5
    depth_mae_cm_std: 0.95288
    pitch_aae_deg: 555.85
    pitch_aae_deg_std: 0.76218
    elevator_iaci_deg_s: 438.01
    elevator_iaci_deg_s_std: 0.11905
    elevator_sdci_deg: 0.65893
    elevator_sdci_deg_std: 0.0015314
    slew_deg_s: 0.04726
    slew_deg_s_std: 0.00093528
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 560.25
    - 558.43
    - 557.27
    - 559.72
    - 561.02
    - 559.99
    - 559.63
    - 559.83
    - 560.35
    - 561.01
    seeds_slew_deg_s:
    - 0.047938
    - 0.0486
    - 0.045825
    - 0.045852
    - 0.04677
    - 0.047317
    - 0.047689
    - 0.048591
    - 0.046759
    - 0.047258
- guidance:
    tf: 12.08
    lookahead: 17.23
  controller:
    kp: 0.003505
    kd: 0.001469
  tuning:
    f1_depth_aae_cm: 713.14
    f2_slew_deg_s: 0.060401
    violation: 0.0
  evaluation:
    depth_aae_cm: 511.16
    depth_aae_cm_std: 1.441
    depth_sde_cm: 283.75
    depth_sde_cm_std: 0.19037
    depth_mae_cm: 994.11
    depth_mae_cm_std: 0.9944
    pitch_aae_deg: 415.96
    pitch_aae_deg_std: 0.91856
    elevator_iaci_deg_s: 435.16
    elevator_iaci_deg_s_std: 0.19649
    elevator_sdci_deg: 0.67501
    elevator_sdci_deg_std: 0.002109
    slew_deg_s: 0.045113
    slew_deg_s_std: 0.00087832
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 512.14
    - 509.43
    - 507.91
    - 511.07
    - 513.11
    - 511.49
    - 511.38
    - 510.89
    - 511.56
    - 512.59
    seeds_slew_deg_s:
    - 0.045936
    - 0.046065
    - 0.043521
    - 0.043901
    - 0.044711
    - 0.04516
    - 0.045302
    - 0.046491
    - 0.044946
    - 0.0451
- guidance:
    tf: 9.936
    lookahead: 18.42
  controller:
    kp: 0.002825
    kd: 0.001469
  tuning:
    f1_depth_aae_cm: 658.81
    f2_slew_deg_s: 0.061464
    violation: 0.0
  evaluation:
    depth_aae_cm: 466.56
    depth_aae_cm_std: 1.0696
    depth_sde_cm: 274.05
    depth_sde_cm_std: 0.21584
    depth_mae_cm: 925.3
    depth_mae_cm_std: 0.54804
    pitch_aae_deg: 539.7
    pitch_aae_deg_std: 0.89957
    elevator_iaci_deg_s: 430.89
    elevator_iaci_deg_s_std: 0.15566
    elevator_sdci_deg: 0.70002
    elevator_sdci_deg_std: 0.0017963
    slew_deg_s: 0.045867
    slew_deg_s_std: 0.00079284
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 467.21
    - 465.27
    - 464.11
    - 466.5
    - 467.88
    - 466.82
    - 466.63
    - 466.48
    - 466.99
    - 467.7
    seeds_slew_deg_s:
    - 0.046657
    - 0.046672
    - 0.044535
    - 0.044852
    - 0.045392
    - 0.045853
    - 0.046032
    - 0.047214
    - 0.045501
    - 0.045961
- guidance:
    tf: 10.71
    lookahead: 18.43
  controller:
    kp: 0.003394
    kd: 0.002648
  tuning:
    f1_depth_aae_cm: 636.88
    f2_slew_deg_s: 0.073782
    violation: 0.0
  evaluation:
    depth_aae_cm: 428.86
    depth_aae_cm_std: 1.4481
    depth_sde_cm: 268.23
    depth_sde_cm_std: 0.61156
    depth_mae_cm: 884.59
    depth_mae_cm_std: 0.9318
    pitch_aae_deg: 437.41
    pitch_aae_deg_std: 1.174
    elevator_iaci_deg_s: 432.86
    elevator_iaci_deg_s_std: 0.24678
    elevator_sdci_deg: 0.68026
    elevator_sdci_deg_std: 0.0017394
    slew_deg_s: 0.060512
    slew_deg_s_std: 0.0014023
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 429.3
    - 427.03
    - 426.06
    - 428.6
    - 430.92
    - 428.96
    - 428.3
    - 428.87
    - 429.63
    - 430.95
    seeds_slew_deg_s:
    - 0.061379
    - 0.062702
    - 0.058926
    - 0.058048
    - 0.060115
    - 0.061716
    - 0.060694
    - 0.062124
    - 0.05976
    - 0.059658
- guidance:
    tf: 10.71
    lookahead: 17.23
  controller:
    kp: 0.003394
    kd: 0.002648
  tuning:
    f1_depth_aae_cm: 634.31
    f2_slew_deg_s: 0.074135
    violation: 0.0
  evaluation:
    depth_aae_cm: 426.38
    depth_aae_cm_std: 1.0775
    depth_sde_cm: 268.21
    depth_sde_cm_std: 0.50221
    depth_mae_cm: 881.19
    depth_mae_cm_std: 0.83491
    pitch_aae_deg: 437.34
    pitch_aae_deg_std: 0.80364
    elevator_iaci_deg_s: 432.87
    elevator_iaci_deg_s_std: 0.16805
    elevator_sdci_deg: 0.68264
    elevator_sdci_deg_std: 0.0010003
    slew_deg_s: 0.06061
    slew_deg_s_std: 0.0013995
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 426.7
    - 425.04
    - 424.29
    - 426.19
    - 427.93
    - 426.44
    - 425.97
    - 426.38
    - 426.95
    - 427.93
    seeds_slew_deg_s:
    - 0.061447
    - 0.062886
    - 0.059183
    - 0.058179
    - 0.060306
    - 0.061848
    - 0.060653
    - 0.062187
    - 0.059774
    - 0.059637
- guidance:
    tf: 10.63
    lookahead: 15.38
  controller:
    kp: 0.003484
    kd: 0.002603
  tuning:
    f1_depth_aae_cm: 613.95
    f2_slew_deg_s: 0.074654
    violation: 0.0
  evaluation:
    depth_aae_cm: 409.78
    depth_aae_cm_std: 0.55674
    depth_sde_cm: 264.97
    depth_sde_cm_std: 0.21336
    depth_mae_cm: 856.86
    depth_mae_cm_std: 0.60271
    pitch_aae_deg: 431.46
    pitch_aae_deg_std: 0.24951
    elevator_iaci_deg_s: 431.79
    elevator_iaci_deg_s_std: 0.051786
    elevator_sdci_deg: 0.69668
    elevator_sdci_deg_std: 9.3428e-05
    slew_deg_s: 0.060531
    slew_deg_s_std: 0.0013762
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 409.99
    - 409.11
    - 408.6
    - 409.73
    - 410.54
    - 409.84
    - 409.63
    - 409.8
    - 410.08
    - 410.5
    seeds_slew_deg_s:
    - 0.061335
    - 0.062855
    - 0.059415
    - 0.058213
    - 0.060461
    - 0.061944
    - 0.060431
    - 0.061847
    - 0.059436
    - 0.059376
- guidance:
    tf: 7.44
    lookahead: 5.255
  controller:
    kp: 0.01234
    kd: 0.002697
  tuning:
    f1_depth_aae_cm: 177.88
    f2_slew_deg_s: 0.15866
    violation: 0.0
  evaluation:
    depth_aae_cm: 138.66
    depth_aae_cm_std: 0.073635
    depth_sde_cm: 134.38
    depth_sde_cm_std: 0.15789
    depth_mae_cm: 403.09
    depth_mae_cm_std: 0.42322
    pitch_aae_deg: 195.74
    pitch_aae_deg_std: 0.031638
    elevator_iaci_deg_s: 378.04
    elevator_iaci_deg_s_std: 0.018059
    elevator_sdci_deg: 1.569
    elevator_sdci_deg_std: 0.00075046
    slew_deg_s: 0.13787
    slew_deg_s_std: 0.0011197
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 138.63
    - 138.74
    - 138.76
    - 138.58
    - 138.58
    - 138.71
    - 138.62
    - 138.74
    - 138.69
    - 138.55
    seeds_slew_deg_s:
    - 0.13868
    - 0.13921
    - 0.13698
    - 0.13614
    - 0.1379
    - 0.13663
    - 0.14003
    - 0.13769
    - 0.13764
    - 0.13776
- guidance:
    tf: 19.23
    lookahead: 19.51
  controller:
    kp: 0.7851
    kd: 0.1436
  tuning:
    f1_depth_aae_cm: 11.058
    f2_slew_deg_s: 4.1923
    violation: 0.0
  evaluation:
    depth_aae_cm: 10.17
    depth_aae_cm_std: 0.0683
    depth_sde_cm: 11.528
    depth_sde_cm_std: 0.053602
    depth_mae_cm: 23.378
    depth_mae_cm_std: 0.53286
    pitch_aae_deg: 4.131
    pitch_aae_deg_std: 0.02816
    elevator_iaci_deg_s: 395.5
    elevator_iaci_deg_s_std: 0.86486
    elevator_sdci_deg: 3.8104
    elevator_sdci_deg_std: 0.031133
    slew_deg_s: 4.2254
    slew_deg_s_std: 0.092037
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 10.131
    - 10.181
    - 10.279
    - 10.166
    - 10.111
    - 10.062
    - 10.097
    - 10.175
    - 10.244
    - 10.254
    seeds_slew_deg_s:
    - 4.2153
    - 4.3795
    - 4.2302
    - 4.056
    - 4.2926
    - 4.3253
    - 4.1589
    - 4.2841
    - 4.1644
    - 4.1475
- guidance:
    tf: 19.12
    lookahead: 19.37
  controller:
    kp: 0.7893
    kd: 0.1562
  tuning:
    f1_depth_aae_cm: 10.564
    f2_slew_deg_s: 4.333
    violation: 0.0
  evaluation:
    depth_aae_cm: 9.8872
    depth_aae_cm_std: 0.11826
    depth_sde_cm: 11.212
    depth_sde_cm_std: 0.13283
    depth_mae_cm: 23.103
    depth_mae_cm_std: 0.72897
    pitch_aae_deg: 4.105
    pitch_aae_deg_std: 0.028016
    elevator_iaci_deg_s: 394.1
    elevator_iaci_deg_s_std: 0.90608
    elevator_sdci_deg: 3.8007
    elevator_sdci_deg_std: 0.027199
    slew_deg_s: 4.4012
    slew_deg_s_std: 0.091116
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 9.9003
    - 10.03
    - 9.9877
    - 9.6048
    - 9.778
    - 10.009
    - 9.9308
    - 9.8794
    - 9.8612
    - 9.8913
    seeds_slew_deg_s:
    - 4.4
    - 4.552
    - 4.3623
    - 4.2318
    - 4.4445
    - 4.44
    - 4.4917
    - 4.4542
    - 4.2877
    - 4.3482
- guidance:
    tf: 19.02
    lookahead: 19.17
  controller:
    kp: 0.9817
    kd: 0.1412
  tuning:
    f1_depth_aae_cm: 8.7149
    f2_slew_deg_s: 4.767
    violation: 0.0
  evaluation:
    depth_aae_cm: 7.8668
    depth_aae_cm_std: 0.10068
    depth_sde_cm: 8.8819
    depth_sde_cm_std: 0.10734
    depth_mae_cm: 17.094
    depth_mae_cm_std: 0.8322
    pitch_aae_deg: 3.5691
    pitch_aae_deg_std: 0.026311
    elevator_iaci_deg_s: 396.99
    elevator_iaci_deg_s_std: 1.3622
    elevator_sdci_deg: 4.2675
    elevator_sdci_deg_std: 0.025153
    slew_deg_s: 4.8809
    slew_deg_s_std: 0.074742
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 7.7477
    - 8.0156
    - 7.8423
    - 7.7857
    - 7.6722
    - 7.9186
    - 7.9176
    - 7.8635
    - 7.9453
    - 7.9593
    seeds_slew_deg_s:
    - 4.8803
    - 5.0504
    - 4.8222
    - 4.8658
    - 4.8908
    - 4.9471
    - 4.8373
    - 4.7785
    - 4.9242
    - 4.8121
- guidance:
    tf: 19.13
    lookahead: 19.17
  controller:
    kp: 0.9998
    kd: 0.1482
  tuning:
    f1_depth_aae_cm: 8.262
    f2_slew_deg_s: 4.9171
    violation: 0.0
  evaluation:
    depth_aae_cm: 7.6002
    depth_aae_cm_std: 0.073154
    depth_sde_cm: 8.5327
    depth_sde_cm_std: 0.082968
    depth_mae_cm: 17.177
    depth_mae_cm_std: 0.77745
    pitch_aae_deg: 3.4093
    pitch_aae_deg_std: 0.027905
    elevator_iaci_deg_s: 404.36
    elevator_iaci_deg_s_std: 2.516
    elevator_sdci_deg: 4.2201
    elevator_sdci_deg_std: 0.027427
    slew_deg_s: 4.9714
    slew_deg_s_std: 0.073981
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 7.5695
    - 7.5484
    - 7.7115
    - 7.5932
    - 7.6868
    - 7.6558
    - 7.6536
    - 7.4618
    - 7.5313
    - 7.5898
    seeds_slew_deg_s:
    - 4.9602
    - 5.1135
    - 4.9471
    - 4.9482
    - 5.0868
    - 4.9795
    - 4.9905
    - 4.9138
    - 4.8554
    - 4.9189
- guidance:
    tf: 14.94
    lookahead: 19.25
  controller:
    kp: 1.046
    kd: 0.2063
  tuning:
    f1_depth_aae_cm: 6.7955
    f2_slew_deg_s: 5.6725
    violation: 0.0
  evaluation:
    depth_aae_cm: 7.0066
    depth_aae_cm_std: 0.14521
    depth_sde_cm: 7.908
    depth_sde_cm_std: 0.17808
    depth_mae_cm: 14.964
    depth_mae_cm_std: 1.5934
    pitch_aae_deg: 3.2044
    pitch_aae_deg_std: 0.030772
    elevator_iaci_deg_s: 408.21
    elevator_iaci_deg_s_std: 2.3161
    elevator_sdci_deg: 4.2703
    elevator_sdci_deg_std: 0.035621
    slew_deg_s: 5.637
    slew_deg_s_std: 0.12242
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 6.9873
    - 6.9225
    - 6.9391
    - 6.9735
    - 7.0153
    - 7.4006
    - 6.8742
    - 7.0849
    - 6.8696
    - 6.9992
    seeds_slew_deg_s:
    - 5.6802
    - 5.842
    - 5.609
    - 5.4223
    - 5.6633
    - 5.7489
    - 5.6227
    - 5.6462
    - 5.4335
    - 5.7014
- guidance:
    tf: 14.94
    lookahead: 19.3
  controller:
    kp: 1.306
    kd: 0.1562
  tuning:
    f1_depth_aae_cm: 6.393
    f2_slew_deg_s: 6.196
    violation: 0.0
  evaluation:
    depth_aae_cm: 6.3808
    depth_aae_cm_std: 0.12583
    depth_sde_cm: 7.2338
    depth_sde_cm_std: 0.16068
    depth_mae_cm: 16.972
    depth_mae_cm_std: 1.3347
    pitch_aae_deg: 3.0388
    pitch_aae_deg_std: 0.048011
    elevator_iaci_deg_s: 417.87
    elevator_iaci_deg_s_std: 3.8224
    elevator_sdci_deg: 5.0755
    elevator_sdci_deg_std: 0.041205
    slew_deg_s: 6.0751
    slew_deg_s_std: 0.066002
    ok: 10
    converges: 9
    seeds_depth_aae_cm:
    - 6.399
    - 6.4562
    - 6.5058
    - 6.2591
    - 6.3754
    - 6.6155
    - 6.2846
    - 6.2218
    - 6.4673
    - 6.2234
    seeds_slew_deg_s:
    - 6.0376
    - 6.1819
    - 6.1401
    - 6.0283
    - 6.1382
    - 6.0631
    - 6.0807
    - 5.9444
    - 6.0297
    - 6.107
- guidance:
    tf: 14.94
    lookahead: 19.34
  controller:
    kp: 0.9106
    kd: 0.3081
  tuning:
    f1_depth_aae_cm: 5.6383
    f2_slew_deg_s: 6.5011
    violation: 0.0
  evaluation:
    depth_aae_cm: 5.7757
    depth_aae_cm_std: 0.13168
    depth_sde_cm: 6.6187
    depth_sde_cm_std: 0.15053
    depth_mae_cm: 13.103
    depth_mae_cm_std: 0.83838
    pitch_aae_deg: 2.8655
    pitch_aae_deg_std: 0.035616
    elevator_iaci_deg_s: 406.73
    elevator_iaci_deg_s_std: 2.1267
    elevator_sdci_deg: 3.3172
    elevator_sdci_deg_std: 0.038172
    slew_deg_s: 6.5803
    slew_deg_s_std: 0.20086
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 5.8085
    - 5.6874
    - 5.7043
    - 5.7822
    - 5.7993
    - 6.1268
    - 5.6325
    - 5.8219
    - 5.682
    - 5.7118
    seeds_slew_deg_s:
    - 6.6925
    - 6.9841
    - 6.4085
    - 6.4192
    - 6.588
    - 6.7103
    - 6.6161
    - 6.6962
    - 6.2235
    - 6.4647
- guidance:
    tf: 14.94
    lookahead: 19.2
  controller:
    kp: 1.088
    kd: 0.3096
  tuning:
    f1_depth_aae_cm: 4.6244
    f2_slew_deg_s: 6.7798
    violation: 0.0
  evaluation:
    depth_aae_cm: 4.5906
    depth_aae_cm_std: 0.17325
    depth_sde_cm: 5.2092
    depth_sde_cm_std: 0.18896
    depth_mae_cm: 9.86
    depth_mae_cm_std: 0.56244
    pitch_aae_deg: 2.4644
    pitch_aae_deg_std: 0.031418
    elevator_iaci_deg_s: 406.0
    elevator_iaci_deg_s_std: 2.9789
    elevator_sdci_deg: 3.5149
    elevator_sdci_deg_std: 0.067185
    slew_deg_s: 6.9038
    slew_deg_s_std: 0.15049
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 4.4946
    - 4.6077
    - 4.4956
    - 4.9042
    - 4.5532
    - 4.7126
    - 4.7903
    - 4.5839
    - 4.2405
    - 4.5237
    seeds_slew_deg_s:
    - 6.9455
    - 7.2135
    - 6.7687
    - 6.7828
    - 6.953
    - 6.9613
    - 6.9374
    - 7.0422
    - 6.7116
    - 6.7221
- guidance:
    tf: 14.66
    lookahead: 16.87
  controller:
    kp: 1.072
    kd: 0.3506
  tuning:
    f1_depth_aae_cm: 4.2586
    f2_slew_deg_s: 7.3855
    violation: 0.0
  evaluation:
    depth_aae_cm: 4.233
    depth_aae_cm_std: 0.15369
    depth_sde_cm: 4.8323
    depth_sde_cm_std: 0.17088
    depth_mae_cm: 9.9399
    depth_mae_cm_std: 0.67923
    pitch_aae_deg: 2.4025
    pitch_aae_deg_std: 0.024347
    elevator_iaci_deg_s: 401.45
    elevator_iaci_deg_s_std: 1.9992
    elevator_sdci_deg: 3.3597
    elevator_sdci_deg_std: 0.043579
    slew_deg_s: 7.5104
    slew_deg_s_std: 0.20122
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 4.1301
    - 4.0894
    - 4.2529
    - 4.4818
    - 3.9879
    - 4.3069
    - 4.4723
    - 4.3007
    - 4.1923
    - 4.1162
    seeds_slew_deg_s:
    - 7.5495
    - 7.9051
    - 7.327
    - 7.249
    - 7.3834
    - 7.6842
    - 7.6365
    - 7.678
    - 7.3238
    - 7.3673
- guidance:
    tf: 14.68
    lookahead: 19.2
  controller:
    kp: 1.072
    kd: 0.4008
  tuning:
    f1_depth_aae_cm: 3.2977
    f2_slew_deg_s: 8.0619
    violation: 0.0
  evaluation:
    depth_aae_cm: 3.2494
    depth_aae_cm_std: 0.13188
    depth_sde_cm: 3.7836
    depth_sde_cm_std: 0.1612
    depth_mae_cm: 9.407
    depth_mae_cm_std: 0.69404
    pitch_aae_deg: 2.178
    pitch_aae_deg_std: 0.026902
    elevator_iaci_deg_s: 400.74
    elevator_iaci_deg_s_std: 1.6769
    elevator_sdci_deg: 2.8862
    elevator_sdci_deg_std: 0.05916
    slew_deg_s: 8.1539
    slew_deg_s_std: 0.26028
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 3.1162
    - 3.286
    - 3.0635
    - 3.3629
    - 3.2587
    - 3.28
    - 3.4025
    - 3.1917
    - 3.4653
    - 3.0677
    seeds_slew_deg_s:
    - 8.0447
    - 8.6886
    - 7.9721
    - 7.9321
    - 8.2757
    - 8.3563
    - 8.3068
    - 8.2806
    - 7.7843
    - 7.8979
- guidance:
    tf: 16.78
    lookahead: 19.25
  controller:
    kp: 1.239
    kd: 0.4389
  tuning:
    f1_depth_aae_cm: 2.632
    f2_slew_deg_s: 8.7984
    violation: 0.0
  evaluation:
    depth_aae_cm: 2.2201
    depth_aae_cm_std: 0.13708
    depth_sde_cm: 2.6145
    depth_sde_cm_std: 0.17461
    depth_mae_cm: 7.7246
    depth_mae_cm_std: 0.6273
    pitch_aae_deg: 1.8188
    pitch_aae_deg_std: 0.03602
    elevator_iaci_deg_s: 402.49
    elevator_iaci_deg_s_std: 1.7014
    elevator_sdci_deg: 2.6664
    elevator_sdci_deg_std: 0.053015
    slew_deg_s: 8.8694
    slew_deg_s_std: 0.28038
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 2.162
    - 2.2443
    - 2.0572
    - 2.3837
    - 1.9303
    - 2.4117
    - 2.2831
    - 2.2352
    - 2.2009
    - 2.2931
    seeds_slew_deg_s:
    - 8.8123
    - 9.5036
    - 8.6121
    - 8.6702
    - 8.9211
    - 9.1109
    - 8.9458
    - 8.9762
    - 8.4745
    - 8.6676
- guidance:
    tf: 14.68
    lookahead: 19.2
  controller:
    kp: 1.274
    kd: 0.5511
  tuning:
    f1_depth_aae_cm: 1.7475
    f2_slew_deg_s: 10.714
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.3809
    depth_aae_cm_std: 0.11823
    depth_sde_cm: 1.7673
    depth_sde_cm_std: 0.14295
    depth_mae_cm: 5.9077
    depth_mae_cm_std: 1.0053
    pitch_aae_deg: 1.6853
    pitch_aae_deg_std: 0.029208
    elevator_iaci_deg_s: 403.36
    elevator_iaci_deg_s_std: 1.1988
    elevator_sdci_deg: 2.3327
    elevator_sdci_deg_std: 0.067673
    slew_deg_s: 10.726
    slew_deg_s_std: 0.35321
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.2216
    - 1.2927
    - 1.3963
    - 1.4854
    - 1.301
    - 1.5133
    - 1.3739
    - 1.5947
    - 1.2226
    - 1.4071
    seeds_slew_deg_s:
    - 10.633
    - 11.534
    - 10.482
    - 10.447
    - 10.852
    - 10.946
    - 10.844
    - 10.892
    - 10.251
    - 10.384
- guidance:
    tf: 14.63
    lookahead: 18.92
  controller:
    kp: 1.082
    kd: 0.677
  tuning:
    f1_depth_aae_cm: 1.6386
    f2_slew_deg_s: 12.925
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.1207
    depth_aae_cm_std: 0.076843
    depth_sde_cm: 1.5877
    depth_sde_cm_std: 0.14103
    depth_mae_cm: 5.1044
    depth_mae_cm_std: 0.66777
    pitch_aae_deg: 1.8931
    pitch_aae_deg_std: 0.026441
    elevator_iaci_deg_s: 403.68
    elevator_iaci_deg_s_std: 1.0898
    elevator_sdci_deg: 2.3721
    elevator_sdci_deg_std: 0.076372
    slew_deg_s: 12.949
    slew_deg_s_std: 0.45576
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.04
    - 1.0538
    - 0.98372
    - 1.1729
    - 1.1107
    - 1.2024
    - 1.2224
    - 1.1884
    - 1.067
    - 1.1654
    seeds_slew_deg_s:
    - 12.829
    - 14.057
    - 12.652
    - 12.581
    - 13.095
    - 13.217
    - 13.063
    - 13.08
    - 12.403
    - 12.514
- guidance:
    tf: 10.75
    lookahead: 18.48
  controller:
    kp: 1.082
    kd: 0.677
  tuning:
    f1_depth_aae_cm: 1.5349
    f2_slew_deg_s: 12.966
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.1828
    depth_aae_cm_std: 0.16063
    depth_sde_cm: 1.5397
    depth_sde_cm_std: 0.18397
    depth_mae_cm: 4.6005
    depth_mae_cm_std: 0.71431
    pitch_aae_deg: 1.9153
    pitch_aae_deg_std: 0.030106
    elevator_iaci_deg_s: 403.8
    elevator_iaci_deg_s_std: 1.4339
    elevator_sdci_deg: 2.4678
    elevator_sdci_deg_std: 0.084416
    slew_deg_s: 12.993
    slew_deg_s_std: 0.45097
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.99628
    - 1.0329
    - 1.0183
    - 1.217
    - 1.1353
    - 1.3498
    - 1.4072
    - 1.4554
    - 1.1651
    - 1.0507
    seeds_slew_deg_s:
    - 12.858
    - 14.095
    - 12.669
    - 12.673
    - 13.105
    - 13.273
    - 13.118
    - 13.121
    - 12.459
    - 12.562
- guidance:
    tf: 14.68
    lookahead: 19.2
  controller:
    kp: 1.274
    kd: 0.7514
  tuning:
    f1_depth_aae_cm: 1.3521
    f2_slew_deg_s: 14.421
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.0071
    depth_aae_cm_std: 0.039809
    depth_sde_cm: 1.5236
    depth_sde_cm_std: 0.12076
    depth_mae_cm: 5.6203
    depth_mae_cm_std: 0.72304
    pitch_aae_deg: 1.614
    pitch_aae_deg_std: 0.027439
    elevator_iaci_deg_s: 404.21
    elevator_iaci_deg_s_std: 1.1949
    elevator_sdci_deg: 2.6258
    elevator_sdci_deg_std: 0.090832
    slew_deg_s: 14.469
    slew_deg_s_std: 0.52843
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.9783
    - 0.9453
    - 0.9838
    - 1.0681
    - 0.95765
    - 1.0149
    - 1.0502
    - 1.0107
    - 1.0048
    - 1.0576
    seeds_slew_deg_s:
    - 14.345
    - 15.757
    - 14.214
    - 13.993
    - 14.649
    - 14.732
    - 14.586
    - 14.634
    - 13.798
    - 13.986
- guidance:
    tf: 14.68
    lookahead: 19.2
  controller:
    kp: 1.274
    kd: 0.8263
  tuning:
    f1_depth_aae_cm: 1.3519
    f2_slew_deg_s: 15.836
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.97599
    depth_aae_cm_std: 0.048798
    depth_sde_cm: 1.5225
    depth_sde_cm_std: 0.13037
    depth_mae_cm: 5.6702
    depth_mae_cm_std: 0.71518
    pitch_aae_deg: 1.6054
    pitch_aae_deg_std: 0.026023
    elevator_iaci_deg_s: 404.76
    elevator_iaci_deg_s_std: 1.4239
    elevator_sdci_deg: 2.8371
    elevator_sdci_deg_std: 0.10464
    slew_deg_s: 15.917
    slew_deg_s_std: 0.59404
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.9331
    - 0.92912
    - 0.95925
    - 1.0483
    - 0.89515
    - 0.98519
    - 1.0377
    - 0.95294
    - 0.98659
    - 1.0325
    seeds_slew_deg_s:
    - 15.715
    - 17.394
    - 15.671
    - 15.35
    - 16.153
    - 16.202
    - 16.037
    - 16.019
    - 15.19
    - 15.435
- guidance:
    tf: 6.228
    lookahead: 19.59
  controller:
    kp: 0.8461
    kd: 1.052
  tuning:
    f1_depth_aae_cm: 1.3381
    f2_slew_deg_s: 20.447
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.94562
    depth_aae_cm_std: 0.091892
    depth_sde_cm: 1.3115
    depth_sde_cm_std: 0.13016
    depth_mae_cm: 4.2246
    depth_mae_cm_std: 0.60885
    pitch_aae_deg: 2.3534
    pitch_aae_deg_std: 0.03533
    elevator_iaci_deg_s: 409.54
    elevator_iaci_deg_s_std: 3.0042
    elevator_sdci_deg: 3.553
    elevator_sdci_deg_std: 0.14501
    slew_deg_s: 20.52
    slew_deg_s_std: 0.73629
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.857
    - 0.78671
    - 0.81809
    - 1.0918
    - 0.96479
    - 0.99832
    - 1.0365
    - 0.98981
    - 0.96426
    - 0.94892
    seeds_slew_deg_s:
    - 20.235
    - 22.397
    - 20.275
    - 19.986
    - 20.794
    - 20.821
    - 20.676
    - 20.445
    - 19.471
    - 20.099
- guidance:
    tf: 6.228
    lookahead: 19.45
  controller:
    kp: 0.847
    kd: 1.052
  tuning:
    f1_depth_aae_cm: 1.3368
    f2_slew_deg_s: 20.448
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.94464
    depth_aae_cm_std: 0.091881
    depth_sde_cm: 1.3097
    depth_sde_cm_std: 0.13001
    depth_mae_cm: 4.2172
    depth_mae_cm_std: 0.60864
    pitch_aae_deg: 2.3511
    pitch_aae_deg_std: 0.035323
    elevator_iaci_deg_s: 409.54
    elevator_iaci_deg_s_std: 3.0037
    elevator_sdci_deg: 3.5533
    elevator_sdci_deg_std: 0.145
    slew_deg_s: 20.52
    slew_deg_s_std: 0.73641
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.8563
    - 0.78551
    - 0.81696
    - 1.0904
    - 0.96436
    - 0.99732
    - 1.0357
    - 0.98871
    - 0.96307
    - 0.94803
    seeds_slew_deg_s:
    - 20.236
    - 22.397
    - 20.276
    - 19.986
    - 20.794
    - 20.821
    - 20.677
    - 20.445
    - 19.471
    - 20.099
- guidance:
    tf: 6.228
    lookahead: 17.48
  controller:
    kp: 2.271
    kd: 1.102
  tuning:
    f1_depth_aae_cm: 1.0097
    f2_slew_deg_s: 21.566
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.99826
    depth_aae_cm_std: 0.10201
    depth_sde_cm: 1.3548
    depth_sde_cm_std: 0.16194
    depth_mae_cm: 5.0344
    depth_mae_cm_std: 1.0151
    pitch_aae_deg: 1.0002
    pitch_aae_deg_std: 0.055257
    elevator_iaci_deg_s: 419.16
    elevator_iaci_deg_s_std: 4.441
    elevator_sdci_deg: 4.3292
    elevator_sdci_deg_std: 0.15071
    slew_deg_s: 21.079
    slew_deg_s_std: 0.70971
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.8964
    - 1.0031
    - 1.0709
    - 1.0625
    - 0.9894
    - 1.0034
    - 1.1393
    - 0.84637
    - 0.84267
    - 1.1286
    seeds_slew_deg_s:
    - 21.298
    - 22.829
    - 20.835
    - 20.511
    - 21.088
    - 21.419
    - 20.469
    - 21.465
    - 20.236
    - 20.637
- guidance:
    tf: 7.014
    lookahead: 17.47
  controller:
    kp: 2.271
    kd: 1.102
  tuning:
    f1_depth_aae_cm: 0.93718
    f2_slew_deg_s: 21.64
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.92461
    depth_aae_cm_std: 0.072141
    depth_sde_cm: 1.2626
    depth_sde_cm_std: 0.053224
    depth_mae_cm: 4.6757
    depth_mae_cm_std: 0.57464
    pitch_aae_deg: 0.95488
    pitch_aae_deg_std: 0.03101
    elevator_iaci_deg_s: 416.66
    elevator_iaci_deg_s_std: 3.9591
    elevator_sdci_deg: 4.1601
    elevator_sdci_deg_std: 0.12759
    slew_deg_s: 21.3
    slew_deg_s_std: 0.7061
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.92217
    - 0.90028
    - 0.97445
    - 1.0352
    - 1.0118
    - 0.83653
    - 0.91651
    - 0.84303
    - 0.82022
    - 0.98584
    seeds_slew_deg_s:
    - 21.335
    - 22.931
    - 21.048
    - 20.372
    - 21.199
    - 22.118
    - 21.02
    - 21.429
    - 20.583
    - 20.968
- guidance:
    tf: 6.229
    lookahead: 17.75
  controller:
    kp: 1.754
    kd: 1.316
  tuning:
    f1_depth_aae_cm: 0.86787
    f2_slew_deg_s: 25.792
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.84039
    depth_aae_cm_std: 0.064982
    depth_sde_cm: 1.163
    depth_sde_cm_std: 0.092539
    depth_mae_cm: 4.1327
    depth_mae_cm_std: 0.99196
    pitch_aae_deg: 1.145
    pitch_aae_deg_std: 0.042115
    elevator_iaci_deg_s: 426.21
    elevator_iaci_deg_s_std: 5.0069
    elevator_sdci_deg: 4.6479
    elevator_sdci_deg_std: 0.14725
    slew_deg_s: 25.039
    slew_deg_s_std: 0.71064
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.8207
    - 0.79625
    - 0.89046
    - 0.89425
    - 0.95524
    - 0.81361
    - 0.88176
    - 0.71353
    - 0.78856
    - 0.84958
    seeds_slew_deg_s:
    - 24.92
    - 26.977
    - 24.909
    - 24.577
    - 24.936
    - 25.387
    - 24.952
    - 24.881
    - 24.166
    - 24.686
- guidance:
    tf: 6.229
    lookahead: 17.71
  controller:
    kp: 2.288
    kd: 1.326
  tuning:
    f1_depth_aae_cm: 0.85397
    f2_slew_deg_s: 26.104
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.89467
    depth_aae_cm_std: 0.085499
    depth_sde_cm: 1.2351
    depth_sde_cm_std: 0.087514
    depth_mae_cm: 4.5319
    depth_mae_cm_std: 0.97096
    pitch_aae_deg: 0.91496
    pitch_aae_deg_std: 0.045747
    elevator_iaci_deg_s: 430.6
    elevator_iaci_deg_s_std: 5.3839
    elevator_sdci_deg: 4.8385
    elevator_sdci_deg_std: 0.13348
    slew_deg_s: 25.028
    slew_deg_s_std: 0.71666
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.91626
    - 0.89571
    - 0.92547
    - 0.96108
    - 1.0462
    - 0.81448
    - 0.92366
    - 0.77766
    - 0.74813
    - 0.93806
    seeds_slew_deg_s:
    - 25.106
    - 26.904
    - 25.15
    - 24.413
    - 24.933
    - 25.463
    - 24.424
    - 24.852
    - 24.293
    - 24.737
paper:
  tuning:
    f1_depth_aae_cm: 52.176
    f2_slew_deg_s: 6.2674
    violation: 8.7901
  evaluation:
    depth_aae_cm: 42.944
    depth_aae_cm_std: 0.1099
    depth_sde_cm: 37.187
    depth_sde_cm_std: 0.17599
    depth_mae_cm: 108.19
    depth_mae_cm_std: 0.34645
    pitch_aae_deg: 39.494
    pitch_aae_deg_std: 0.061842
    elevator_iaci_deg_s: 400.81
    elevator_iaci_deg_s_std: 0.33773
    elevator_sdci_deg: 2.2564
    elevator_sdci_deg_std: 0.011633
    slew_deg_s: 6.2703
    slew_deg_s_std: 0.21854
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 42.838
    - 42.945
    - 42.981
    - 42.839
    - 43.052
    - 43.113
    - 43.094
    - 42.943
    - 42.783
    - 42.853
    seeds_slew_deg_s:
    - 6.3135
    - 6.7504
    - 6.0423
    - 6.0924
    - 6.1957
    - 6.4557
    - 6.3471
    - 6.3842
    - 5.9738
    - 6.1481
restarts:
- seed: 0
  sims: 1600
  hypervolume: 26.427
  front:
  - - 958.92
    - 0.051876
  - - 802.37
    - 0.05521
  - - 756.15
    - 0.060234
  - - 713.1
    - 0.0604
  - - 658.79
    - 0.061462
  - - 637.18
    - 0.073776
  - - 634.62
    - 0.074127
  - - 613.65
    - 0.074662
  - - 597.97
    - 0.16276
  - - 592.95
    - 0.18929
  - - 11.058
    - 4.1921
  - - 10.561
    - 4.3335
  - - 8.7139
    - 4.767
  - - 8.2604
    - 4.9169
  - - 6.796
    - 5.6742
  - - 6.3945
    - 6.1955
  - - 5.6396
    - 6.501
  - - 4.6232
    - 6.781
  - - 4.2586
    - 7.3873
  - - 3.2959
    - 8.0629
  - - 2.6328
    - 8.796
  - - 1.7468
    - 10.714
  - - 1.6394
    - 12.924
  - - 1.5349
    - 12.966
  - - 1.3526
    - 14.421
  - - 1.3524
    - 15.836
  - - 1.3381
    - 20.445
  - - 1.3368
    - 20.445
  - - 1.0105
    - 21.557
  - - 0.93739
    - 21.631
  - - 0.86782
    - 25.792
  - - 0.85401
    - 26.112
- seed: 1
  sims: 1600
  hypervolume: 8.3214
  front:
  - - 1172.7
    - 0.034948
  - - 1161.2
    - 0.035788
  - - 1138.4
    - 0.037269
  - - 1046.5
    - 0.044509
  - - 921.87
    - 0.054828
  - - 903.01
    - 0.058487
  - - 777.11
    - 0.060764
  - - 724.71
    - 0.067745
  - - 719.08
    - 0.080028
  - - 685.83
    - 0.12639
  - - 532.43
    - 4.8142
  - - 482.64
    - 4.8277
  - - 474.92
    - 4.828
  - - 415.33
    - 5.1183
  - - 396.98
    - 5.28
  - - 364.31
    - 5.2881
  - - 12.217
    - 5.991
  - - 11.218
    - 6.6561
  - - 10.562
    - 7.5216
  - - 6.5866
    - 7.7323
  - - 4.7292
    - 9.6872
  - - 3.5589
    - 10.34
  - - 2.6684
    - 10.906
  - - 2.6679
    - 11.395
  - - 2.5259
    - 11.531
  - - 2.5122
    - 22.259
  - - 2.3396
    - 22.767
  - - 2.2979
    - 27.588
  - - 2.0464
    - 28.304
  - - 1.8546
    - 34.67
  - - 1.739
    - 38.289
  - - 1.707
    - 39.882
- seed: 2
  sims: 1600
  hypervolume: 0.0
  front:
  - - 1095.0
    - 0.043463
  - - 875.43
    - 0.064217
  - - 850.64
    - 0.067262
  - - 773.23
    - 0.08661
  - - 761.79
    - 0.13284
  - - 761.42
    - 0.13524
  - - 698.29
    - 0.144
  - - 177.87
    - 0.15868
  - - 163.17
    - 8.6434
  - - 15.035
    - 10.179
  - - 14.672
    - 10.679
  - - 14.373
    - 10.965
  - - 12.14
    - 12.6
  - - 11.589
    - 12.976
  - - 7.3908
    - 14.018
  - - 2.8582
    - 20.923
  - - 2.5248
    - 25.839
  - - 2.3986
    - 26.43
  - - 2.2071
    - 27.903
  - - 1.9702
    - 32.922
  - - 1.8869
    - 34.838
  - - 1.7935
    - 35.159
  - - 1.6673
    - 37.385
  - - 1.5965
    - 38.661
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
  date: '2026-12-17T17:21:19Z'
  wall_seconds: 228.27
  simulation_seconds: 228.41
