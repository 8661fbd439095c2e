# Tracking-effort front, written by depthbench-tune --fronts (docs/tuning.md); do not edit by hand.
# points: the rounded front (tuning objectives f1, f2; evaluation means over seeds 0-9);
# gains=tuned selects from it (tuned_effort=<deg/s>).
plant: qu_prototype
guidance: alos
controller: tsmc
points:
- guidance:
    lookahead: 4.499
    gamma: 0.00453
  controller:
    beta: 0.005747
    k: 0.01033
    phi: 94.76
  tuning:
    f1_depth_aae_cm: 1090.8
    f2_slew_deg_s: 0.1031
    violation: 0.0
  evaluation:
    depth_aae_cm: 812.37
    depth_aae_cm_std: 1.4956
    depth_sde_cm: 405.7
    depth_sde_cm_std: 1.5708
    depth_mae_cm: 1614.7
    depth_mae_cm_std: 18.849
    pitch_aae_deg: 86.062
    pitch_aae_deg_std: 0.090169
    elevator_iaci_deg_s: 85.0
    elevator_iaci_deg_s_std: 0.038708
    elevator_sdci_deg: 0.035012
    elevator_sdci_deg_std: 0.00025503
    slew_deg_s: 0.096826
    slew_deg_s_std: 0.0044996
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 811.47
    - 812.71
    - 813.11
    - 810.87
    - 811.16
    - 811.47
    - 810.68
    - 812.57
    - 815.64
    - 814.03
    seeds_slew_deg_s:
    - 0.097364
    - 0.10536
    - 0.091772
    - 0.091542
    - 0.096047
    - 0.095864
    - 0.10242
    - 0.10047
    - 0.091434
    - 0.095987
- guidance:
    lookahead: 1.031
    gamma: 0.1271
  controller:
    beta: 0.006987
    k: 0.01003
    phi: 97.62
  tuning:
    f1_depth_aae_cm: 1074.4
    f2_slew_deg_s: 0.11406
    violation: 0.0
  evaluation:
    depth_aae_cm: 829.56
    depth_aae_cm_std: 2.257
    depth_sde_cm: 409.83
    depth_sde_cm_std: 0.68755
    depth_mae_cm: 1577.7
    depth_mae_cm_std: 0.97644
    pitch_aae_deg: 110.4
    pitch_aae_deg_std: 0.018475
    elevator_iaci_deg_s: 85.209
    elevator_iaci_deg_s_std: 0.024464
    elevator_sdci_deg: 0.038132
    elevator_sdci_deg_std: 0.00018444
    slew_deg_s: 0.10542
    slew_deg_s_std: 0.006319
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 828.32
    - 832.88
    - 832.3
    - 830.07
    - 826.18
    - 830.05
    - 830.72
    - 830.72
    - 828.74
    - 825.61
    seeds_slew_deg_s:
    - 0.10326
    - 0.11757
    - 0.098875
    - 0.10004
    - 0.11087
    - 0.11299
    - 0.10613
    - 0.10662
    - 0.097886
    - 0.099996
- guidance:
    lookahead: 1.499
    gamma: 0.1271
  controller:
    beta: 0.006756
    k: 0.02588
    phi: 97.62
  tuning:
    f1_depth_aae_cm: 1049.4
    f2_slew_deg_s: 0.14967
    violation: 0.0
  evaluation:
    depth_aae_cm: 835.42
    depth_aae_cm_std: 1.3468
    depth_sde_cm: 412.32
    depth_sde_cm_std: 0.42555
    depth_mae_cm: 1564.4
    depth_mae_cm_std: 0.65669
    pitch_aae_deg: 106.33
    pitch_aae_deg_std: 0.01727
    elevator_iaci_deg_s: 84.812
    elevator_iaci_deg_s_std: 0.015312
    elevator_sdci_deg: 0.04692
    elevator_sdci_deg_std: 0.00036913
    slew_deg_s: 0.14673
    slew_deg_s_std: 0.0066151
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 835.06
    - 837.75
    - 837.0
    - 835.81
    - 833.95
    - 834.72
    - 836.17
    - 835.89
    - 834.96
    - 832.92
    seeds_slew_deg_s:
    - 0.14672
    - 0.16012
    - 0.13908
    - 0.14123
    - 0.15185
    - 0.15266
    - 0.14522
    - 0.1504
    - 0.14094
    - 0.13907
- guidance:
    lookahead: 1.487
    gamma: 0.1352
  controller:
    beta: 0.01186
    k: 0.01005
    phi: 26.5
  tuning:
    f1_depth_aae_cm: 1033.7
    f2_slew_deg_s: 0.19722
    violation: 0.0
  evaluation:
    depth_aae_cm: 842.25
    depth_aae_cm_std: 1.2445
    depth_sde_cm: 414.56
    depth_sde_cm_std: 0.45306
    depth_mae_cm: 1553.5
    depth_mae_cm_std: 1.3348
    pitch_aae_deg: 106.4
    pitch_aae_deg_std: 0.02019
    elevator_iaci_deg_s: 84.542
    elevator_iaci_deg_s_std: 0.027576
    elevator_sdci_deg: 0.066884
    elevator_sdci_deg_std: 0.00046047
    slew_deg_s: 0.1935
    slew_deg_s_std: 0.0083057
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 841.76
    - 844.73
    - 842.07
    - 843.99
    - 840.41
    - 841.6
    - 842.73
    - 841.46
    - 842.59
    - 841.14
    seeds_slew_deg_s:
    - 0.19249
    - 0.21106
    - 0.18611
    - 0.18267
    - 0.19922
    - 0.19352
    - 0.19231
    - 0.20202
    - 0.19214
    - 0.1835
- guidance:
    lookahead: 0.5797
    gamma: 0.5612
  controller:
    beta: 0.01057
    k: 0.01932
    phi: 25.16
  tuning:
    f1_depth_aae_cm: 1003.4
    f2_slew_deg_s: 0.25101
    violation: 0.0
  evaluation:
    depth_aae_cm: 817.05
    depth_aae_cm_std: 0.97914
    depth_sde_cm: 411.75
    depth_sde_cm_std: 0.29174
    depth_mae_cm: 1513.4
    depth_mae_cm_std: 0.78731
    pitch_aae_deg: 113.72
    pitch_aae_deg_std: 0.0086443
    elevator_iaci_deg_s: 83.739
    elevator_iaci_deg_s_std: 0.017444
    elevator_sdci_deg: 0.075863
    elevator_sdci_deg_std: 0.0007486
    slew_deg_s: 0.24957
    slew_deg_s_std: 0.0086047
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 815.19
    - 817.88
    - 818.39
    - 818.17
    - 816.94
    - 816.76
    - 817.85
    - 815.88
    - 816.58
    - 816.84
    seeds_slew_deg_s:
    - 0.24874
    - 0.26778
    - 0.24205
    - 0.23769
    - 0.25249
    - 0.25024
    - 0.252
    - 0.2595
    - 0.24207
    - 0.24319
- guidance:
    lookahead: 1.891
    gamma: 0.1578
  controller:
    beta: 0.01343
    k: 0.08609
    phi: 97.06
  tuning:
    f1_depth_aae_cm: 992.97
    f2_slew_deg_s: 0.27316
    violation: 0.0
  evaluation:
    depth_aae_cm: 826.33
    depth_aae_cm_std: 0.94275
    depth_sde_cm: 411.26
    depth_sde_cm_std: 0.27683
    depth_mae_cm: 1504.6
    depth_mae_cm_std: 1.6607
    pitch_aae_deg: 102.44
    pitch_aae_deg_std: 0.026071
    elevator_iaci_deg_s: 83.392
    elevator_iaci_deg_s_std: 0.03196
    elevator_sdci_deg: 0.087039
    elevator_sdci_deg_std: 0.00060723
    slew_deg_s: 0.27103
    slew_deg_s_std: 0.011162
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 824.04
    - 827.34
    - 826.58
    - 827.11
    - 826.39
    - 826.6
    - 827.04
    - 825.52
    - 825.74
    - 826.94
    seeds_slew_deg_s:
    - 0.26906
    - 0.29483
    - 0.26297
    - 0.258
    - 0.27537
    - 0.27041
    - 0.2731
    - 0.28465
    - 0.26463
    - 0.25722
- guidance:
    lookahead: 0.5883
    gamma: 0.5612
  controller:
    beta: 0.01057
    k: 0.02119
    phi: 20.23
  tuning:
    f1_depth_aae_cm: 984.2
    f2_slew_deg_s: 0.29585
    violation: 0.0
  evaluation:
    depth_aae_cm: 799.44
    depth_aae_cm_std: 0.73847
    depth_sde_cm: 409.17
    depth_sde_cm_std: 0.28864
    depth_mae_cm: 1482.3
    depth_mae_cm_std: 0.72689
    pitch_aae_deg: 113.31
    pitch_aae_deg_std: 0.0072526
    elevator_iaci_deg_s: 83.1
    elevator_iaci_deg_s_std: 0.01744
    elevator_sdci_deg: 0.085916
    elevator_sdci_deg_std: 0.0009683
    slew_deg_s: 0.29591
    slew_deg_s_std: 0.010805
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 797.82
    - 799.91
    - 800.59
    - 799.97
    - 799.14
    - 799.52
    - 800.15
    - 799.09
    - 798.97
    - 799.2
    seeds_slew_deg_s:
    - 0.29582
    - 0.31623
    - 0.28254
    - 0.28403
    - 0.3037
    - 0.29641
    - 0.29972
    - 0.30852
    - 0.28425
    - 0.2879
- guidance:
    lookahead: 3.897
    gamma: 0.03799
  controller:
    beta: 0.01606
    k: 0.0135
    phi: 9.069
  tuning:
    f1_depth_aae_cm: 973.41
    f2_slew_deg_s: 0.35242
    violation: 0.0
  evaluation:
    depth_aae_cm: 793.05
    depth_aae_cm_std: 2.2892
    depth_sde_cm: 402.97
    depth_sde_cm_std: 0.53047
    depth_mae_cm: 1460.8
    depth_mae_cm_std: 2.3203
    pitch_aae_deg: 87.729
    pitch_aae_deg_std: 0.072815
    elevator_iaci_deg_s: 82.211
    elevator_iaci_deg_s_std: 0.028288
    elevator_sdci_deg: 0.11077
    elevator_sdci_deg_std: 0.00082728
    slew_deg_s: 0.34776
    slew_deg_s_std: 0.014128
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 792.84
    - 795.97
    - 795.6
    - 794.93
    - 789.16
    - 794.37
    - 793.7
    - 792.96
    - 791.76
    - 789.2
    seeds_slew_deg_s:
    - 0.35628
    - 0.37635
    - 0.33332
    - 0.3313
    - 0.35487
    - 0.34861
    - 0.3468
    - 0.36107
    - 0.33918
    - 0.32977
- guidance:
    lookahead: 1.876
    gamma: 0.1887
  controller:
    beta: 0.01343
    k: 0.08609
    phi: 53.42
  tuning:
    f1_depth_aae_cm: 940.92
    f2_slew_deg_s: 0.36601
    violation: 0.0
  evaluation:
    depth_aae_cm: 784.58
    depth_aae_cm_std: 0.52704
    depth_sde_cm: 402.44
    depth_sde_cm_std: 0.22329
    depth_mae_cm: 1479.0
    depth_mae_cm_std: 1.5658
    pitch_aae_deg: 101.2
    pitch_aae_deg_std: 0.015612
    elevator_iaci_deg_s: 81.779
    elevator_iaci_deg_s_std: 0.032172
    elevator_sdci_deg: 0.10743
    elevator_sdci_deg_std: 0.0012089
    slew_deg_s: 0.36501
    slew_deg_s_std: 0.015007
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 784.16
    - 783.66
    - 784.48
    - 784.72
    - 784.64
    - 785.18
    - 785.31
    - 784.43
    - 783.98
    - 785.24
    seeds_slew_deg_s:
    - 0.37096
    - 0.39697
    - 0.3499
    - 0.34885
    - 0.37719
    - 0.36868
    - 0.36637
    - 0.37241
    - 0.34998
    - 0.34883
- guidance:
    lookahead: 0.6148
    gamma: 0.5233
  controller:
    beta: 0.02481
    k: 0.01023
    phi: 0.03379
  tuning:
    f1_depth_aae_cm: 770.03
    f2_slew_deg_s: 0.36843
    violation: 0.0
  evaluation:
    depth_aae_cm: 571.54
    depth_aae_cm_std: 3.0428
    depth_sde_cm: 358.46
    depth_sde_cm_std: 1.0882
    depth_mae_cm: 1209.8
    depth_mae_cm_std: 4.986
    pitch_aae_deg: 106.98
    pitch_aae_deg_std: 0.18276
    elevator_iaci_deg_s: 74.636
    elevator_iaci_deg_s_std: 0.12898
    elevator_sdci_deg: 0.13771
    elevator_sdci_deg_std: 0.0067664
    slew_deg_s: 0.41861
    slew_deg_s_std: 0.033116
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 572.09
    - 569.32
    - 570.24
    - 569.53
    - 578.23
    - 570.91
    - 574.75
    - 572.88
    - 566.66
    - 570.8
    seeds_slew_deg_s:
    - 0.42001
    - 0.49127
    - 0.44997
    - 0.39857
    - 0.42491
    - 0.40441
    - 0.39811
    - 0.43774
    - 0.36681
    - 0.39434
- guidance:
    lookahead: 0.594
    gamma: 0.2994
  controller:
    beta: 0.02336
    k: 0.01097
    phi: 0.002121
  tuning:
    f1_depth_aae_cm: 753.62
    f2_slew_deg_s: 0.37364
    violation: 0.0
  evaluation:
    depth_aae_cm: 557.93
    depth_aae_cm_std: 2.6715
    depth_sde_cm: 353.41
    depth_sde_cm_std: 1.2607
    depth_mae_cm: 1208.9
    depth_mae_cm_std: 6.603
    pitch_aae_deg: 106.85
    pitch_aae_deg_std: 0.193
    elevator_iaci_deg_s: 74.0
    elevator_iaci_deg_s_std: 0.12209
    elevator_sdci_deg: 0.14145
    elevator_sdci_deg_std: 0.0074466
    slew_deg_s: 0.4422
    slew_deg_s_std: 0.044534
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 555.17
    - 559.32
    - 556.33
    - 555.64
    - 564.36
    - 557.48
    - 559.31
    - 559.23
    - 554.98
    - 557.48
    seeds_slew_deg_s:
    - 0.41037
    - 0.53847
    - 0.48987
    - 0.40704
    - 0.43175
    - 0.46915
    - 0.40827
    - 0.45695
    - 0.38182
    - 0.4283
- guidance:
    lookahead: 0.594
    gamma: 0.2971
  controller:
    beta: 0.02657
    k: 0.01121
    phi: 0.004041
  tuning:
    f1_depth_aae_cm: 736.1
    f2_slew_deg_s: 0.38723
    violation: 0.0
  evaluation:
    depth_aae_cm: 540.15
    depth_aae_cm_std: 2.3653
    depth_sde_cm: 352.45
    depth_sde_cm_std: 0.8996
    depth_mae_cm: 1247.7
    depth_mae_cm_std: 6.4019
    pitch_aae_deg: 106.22
    pitch_aae_deg_std: 0.20722
    elevator_iaci_deg_s: 73.792
    elevator_iaci_deg_s_std: 0.10907
    elevator_sdci_deg: 0.15528
    elevator_sdci_deg_std: 0.0056278
    slew_deg_s: 0.45758
    slew_deg_s_std: 0.03912
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 537.54
    - 538.39
    - 538.85
    - 539.51
    - 545.62
    - 541.93
    - 540.76
    - 542.0
    - 537.68
    - 539.2
    seeds_slew_deg_s:
    - 0.40113
    - 0.55282
    - 0.48139
    - 0.43964
    - 0.43641
    - 0.45732
    - 0.46746
    - 0.475
    - 0.42833
    - 0.43628
- guidance:
    lookahead: 0.5469
    gamma: 0.03203
  controller:
    beta: 0.02613
    k: 0.01201
    phi: 0.06377
  tuning:
    f1_depth_aae_cm: 714.9
    f2_slew_deg_s: 0.40318
    violation: 0.0
  evaluation:
    depth_aae_cm: 524.57
    depth_aae_cm_std: 1.838
    depth_sde_cm: 347.23
    depth_sde_cm_std: 1.0801
    depth_mae_cm: 1216.5
    depth_mae_cm_std: 10.086
    pitch_aae_deg: 106.18
    pitch_aae_deg_std: 0.18528
    elevator_iaci_deg_s: 73.39
    elevator_iaci_deg_s_std: 0.20029
    elevator_sdci_deg: 0.17089
    elevator_sdci_deg_std: 0.0073551
    slew_deg_s: 0.48431
    slew_deg_s_std: 0.029277
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 523.14
    - 522.25
    - 523.98
    - 524.13
    - 528.01
    - 526.69
    - 526.1
    - 525.67
    - 522.87
    - 522.83
    seeds_slew_deg_s:
    - 0.47002
    - 0.55985
    - 0.48109
    - 0.48046
    - 0.46994
    - 0.5116
    - 0.48614
    - 0.46738
    - 0.4628
    - 0.45379
- guidance:
    lookahead: 0.603
    gamma: 0.02651
  controller:
    beta: 0.02604
    k: 0.01323
    phi: 0.4185
  tuning:
    f1_depth_aae_cm: 688.3
    f2_slew_deg_s: 0.42735
    violation: 0.0
  evaluation:
    depth_aae_cm: 512.98
    depth_aae_cm_std: 1.9146
    depth_sde_cm: 343.52
    depth_sde_cm_std: 0.85923
    depth_mae_cm: 1234.5
    depth_mae_cm_std: 3.2457
    pitch_aae_deg: 104.91
    pitch_aae_deg_std: 0.14957
    elevator_iaci_deg_s: 72.553
    elevator_iaci_deg_s_std: 0.12513
    elevator_sdci_deg: 0.17953
    elevator_sdci_deg_std: 0.0049476
    slew_deg_s: 0.505
    slew_deg_s_std: 0.025704
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 511.98
    - 511.9
    - 513.55
    - 510.39
    - 517.66
    - 513.54
    - 513.84
    - 513.73
    - 511.37
    - 511.81
    seeds_slew_deg_s:
    - 0.49847
    - 0.56598
    - 0.51003
    - 0.49279
    - 0.48827
    - 0.47898
    - 0.50406
    - 0.52683
    - 0.47093
    - 0.51366
- guidance:
    lookahead: 0.594
    gamma: 0.2637
  controller:
    beta: 0.02654
    k: 0.01439
    phi: 0.004831
  tuning:
    f1_depth_aae_cm: 657.09
    f2_slew_deg_s: 0.42755
    violation: 0.0
  evaluation:
    depth_aae_cm: 486.12
    depth_aae_cm_std: 1.8564
    depth_sde_cm: 335.09
    depth_sde_cm_std: 0.94136
    depth_mae_cm: 1191.1
    depth_mae_cm_std: 2.9292
    pitch_aae_deg: 103.63
    pitch_aae_deg_std: 0.18968
    elevator_iaci_deg_s: 71.936
    elevator_iaci_deg_s_std: 0.065659
    elevator_sdci_deg: 0.20921
    elevator_sdci_deg_std: 0.0028156
    slew_deg_s: 0.52908
    slew_deg_s_std: 0.044854
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 486.29
    - 487.52
    - 489.42
    - 484.65
    - 489.07
    - 485.8
    - 484.89
    - 483.56
    - 485.22
    - 484.82
    seeds_slew_deg_s:
    - 0.58825
    - 0.5681
    - 0.54286
    - 0.5628
    - 0.48188
    - 0.57549
    - 0.48259
    - 0.53587
    - 0.4478
    - 0.50518
- guidance:
    lookahead: 0.594
    gamma: 0.1845
  controller:
    beta: 0.02654
    k: 0.01439
    phi: 0.004831
  tuning:
    f1_depth_aae_cm: 655.46
    f2_slew_deg_s: 0.4417
    violation: 0.0
  evaluation:
    depth_aae_cm: 485.32
    depth_aae_cm_std: 2.0115
    depth_sde_cm: 334.92
    depth_sde_cm_std: 0.94708
    depth_mae_cm: 1189.8
    depth_mae_cm_std: 3.1828
    pitch_aae_deg: 103.59
    pitch_aae_deg_std: 0.1968
    elevator_iaci_deg_s: 71.932
    elevator_iaci_deg_s_std: 0.099562
    elevator_sdci_deg: 0.20898
    elevator_sdci_deg_std: 0.0037256
    slew_deg_s: 0.5236
    slew_deg_s_std: 0.040619
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 486.1
    - 486.67
    - 488.68
    - 483.75
    - 488.47
    - 484.42
    - 482.99
    - 482.57
    - 484.73
    - 484.82
    seeds_slew_deg_s:
    - 0.57025
    - 0.56788
    - 0.54428
    - 0.54737
    - 0.48059
    - 0.56116
    - 0.48026
    - 0.53173
    - 0.44728
    - 0.50518
- guidance:
    lookahead: 0.6152
    gamma: 0.05385
  controller:
    beta: 0.03318
    k: 0.01365
    phi: 0.02768
  tuning:
    f1_depth_aae_cm: 651.71
    f2_slew_deg_s: 0.47724
    violation: 0.0
  evaluation:
    depth_aae_cm: 474.38
    depth_aae_cm_std: 2.8118
    depth_sde_cm: 337.03
    depth_sde_cm_std: 1.0356
    depth_mae_cm: 1177.3
    depth_mae_cm_std: 5.125
    pitch_aae_deg: 102.15
    pitch_aae_deg_std: 0.29618
    elevator_iaci_deg_s: 72.549
    elevator_iaci_deg_s_std: 0.080523
    elevator_sdci_deg: 0.22665
    elevator_sdci_deg_std: 0.0032625
    slew_deg_s: 0.49333
    slew_deg_s_std: 0.031648
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 476.77
    - 474.03
    - 475.94
    - 472.55
    - 481.32
    - 472.43
    - 472.03
    - 471.42
    - 473.85
    - 473.42
    seeds_slew_deg_s:
    - 0.51106
    - 0.51241
    - 0.54363
    - 0.48583
    - 0.45425
    - 0.49053
    - 0.50109
    - 0.51703
    - 0.42557
    - 0.49192
- guidance:
    lookahead: 0.594
    gamma: 0.4425
  controller:
    beta: 0.02657
    k: 0.0339
    phi: 0.006501
  tuning:
    f1_depth_aae_cm: 443.48
    f2_slew_deg_s: 0.51919
    violation: 0.0
  evaluation:
    depth_aae_cm: 317.41
    depth_aae_cm_std: 6.5044
    depth_sde_cm: 228.74
    depth_sde_cm_std: 2.6464
    depth_mae_cm: 700.1
    depth_mae_cm_std: 8.0913
    pitch_aae_deg: 91.803
    pitch_aae_deg_std: 1.1655
    elevator_iaci_deg_s: 54.315
    elevator_iaci_deg_s_std: 0.31004
    elevator_sdci_deg: 0.43958
    elevator_sdci_deg_std: 0.0083381
    slew_deg_s: 0.61518
    slew_deg_s_std: 0.057157
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 327.86
    - 325.87
    - 319.99
    - 319.57
    - 312.89
    - 311.54
    - 324.06
    - 310.27
    - 311.31
    - 310.79
    seeds_slew_deg_s:
    - 0.60687
    - 0.66338
    - 0.59584
    - 0.58256
    - 0.59573
    - 0.55619
    - 0.73533
    - 0.67615
    - 0.60674
    - 0.53299
- guidance:
    lookahead: 0.594
    gamma: 0.4451
  controller:
    beta: 0.03074
    k: 0.03388
    phi: 0.06403
  tuning:
    f1_depth_aae_cm: 437.51
    f2_slew_deg_s: 0.54437
    violation: 0.0
  evaluation:
    depth_aae_cm: 306.97
    depth_aae_cm_std: 4.3086
    depth_sde_cm: 223.72
    depth_sde_cm_std: 2.42
    depth_mae_cm: 684.47
    depth_mae_cm_std: 10.386
    pitch_aae_deg: 90.79
    pitch_aae_deg_std: 0.94195
    elevator_iaci_deg_s: 53.641
    elevator_iaci_deg_s_std: 0.41113
    elevator_sdci_deg: 0.44257
    elevator_sdci_deg_std: 0.011332
    slew_deg_s: 0.5595
    slew_deg_s_std: 0.079606
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 312.47
    - 311.54
    - 304.01
    - 308.76
    - 303.99
    - 305.05
    - 311.18
    - 305.76
    - 297.71
    - 309.2
    seeds_slew_deg_s:
    - 0.54397
    - 0.74342
    - 0.49082
    - 0.54489
    - 0.64579
    - 0.55108
    - 0.5851
    - 0.54497
    - 0.49303
    - 0.45194
- guidance:
    lookahead: 1.08
    gamma: 0.8621
  controller:
    beta: 0.02797
    k: 0.04501
    phi: 0.1226
  tuning:
    f1_depth_aae_cm: 373.42
    f2_slew_deg_s: 0.5616
    violation: 0.0
  evaluation:
    depth_aae_cm: 233.41
    depth_aae_cm_std: 4.7601
    depth_sde_cm: 175.52
    depth_sde_cm_std: 2.7985
    depth_mae_cm: 556.04
    depth_mae_cm_std: 8.4378
    pitch_aae_deg: 75.141
    pitch_aae_deg_std: 1.3103
    elevator_iaci_deg_s: 51.401
    elevator_iaci_deg_s_std: 1.1985
    elevator_sdci_deg: 0.6709
    elevator_sdci_deg_std: 0.017742
    slew_deg_s: 0.95376
    slew_deg_s_std: 0.12123
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 237.3
    - 235.34
    - 224.2
    - 235.7
    - 241.38
    - 226.88
    - 230.55
    - 234.54
    - 234.81
    - 233.41
    seeds_slew_deg_s:
    - 1.0899
    - 0.75493
    - 0.89819
    - 1.1074
    - 1.1142
    - 0.94363
    - 0.83164
    - 0.8264
    - 0.94565
    - 1.0257
- guidance:
    lookahead: 0.6147
    gamma: 0.02281
  controller:
    beta: 0.03423
    k: 0.0613
    phi: 0.01633
  tuning:
    f1_depth_aae_cm: 235.1
    f2_slew_deg_s: 0.70975
    violation: 0.0
  evaluation:
    depth_aae_cm: 130.49
    depth_aae_cm_std: 4.5336
    depth_sde_cm: 98.672
    depth_sde_cm_std: 2.362
    depth_mae_cm: 317.93
    depth_mae_cm_std: 8.998
    pitch_aae_deg: 72.96
    pitch_aae_deg_std: 1.2309
    elevator_iaci_deg_s: 34.442
    elevator_iaci_deg_s_std: 0.90342
    elevator_sdci_deg: 0.84812
    elevator_sdci_deg_std: 0.017064
    slew_deg_s: 0.92548
    slew_deg_s_std: 0.089953
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 137.51
    - 135.03
    - 125.45
    - 130.96
    - 127.74
    - 130.4
    - 121.39
    - 133.23
    - 129.39
    - 133.82
    seeds_slew_deg_s:
    - 1.0284
    - 0.90203
    - 0.81256
    - 0.85157
    - 1.0223
    - 0.8681
    - 0.77901
    - 1.0291
    - 0.96407
    - 0.99762
- guidance:
    lookahead: 0.894
    gamma: 0.02315
  controller:
    beta: 0.04722
    k: 0.06452
    phi: 0.02385
  tuning:
    f1_depth_aae_cm: 198.38
    f2_slew_deg_s: 0.74618
    violation: 0.0
  evaluation:
    depth_aae_cm: 103.08
    depth_aae_cm_std: 4.0301
    depth_sde_cm: 85.718
    depth_sde_cm_std: 3.7981
    depth_mae_cm: 273.4
    depth_mae_cm_std: 11.558
    pitch_aae_deg: 58.183
    pitch_aae_deg_std: 0.65598
    elevator_iaci_deg_s: 37.876
    elevator_iaci_deg_s_std: 1.0725
    elevator_sdci_deg: 0.9947
    elevator_sdci_deg_std: 0.021033
    slew_deg_s: 1.1666
    slew_deg_s_std: 0.12501
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 102.15
    - 111.99
    - 105.42
    - 96.878
    - 101.67
    - 106.52
    - 103.06
    - 102.93
    - 98.296
    - 101.88
    seeds_slew_deg_s:
    - 1.0116
    - 1.4164
    - 1.042
    - 1.1246
    - 1.1738
    - 1.2279
    - 1.1783
    - 1.2117
    - 0.98958
    - 1.2902
- guidance:
    lookahead: 0.8947
    gamma: 0.01091
  controller:
    beta: 0.04768
    k: 0.07074
    phi: 0.0325
  tuning:
    f1_depth_aae_cm: 163.69
    f2_slew_deg_s: 1.0865
    violation: 0.0
  evaluation:
    depth_aae_cm: 84.994
    depth_aae_cm_std: 2.4873
    depth_sde_cm: 67.343
    depth_sde_cm_std: 1.6038
    depth_mae_cm: 206.06
    depth_mae_cm_std: 4.5828
    pitch_aae_deg: 51.447
    pitch_aae_deg_std: 1.0924
    elevator_iaci_deg_s: 36.629
    elevator_iaci_deg_s_std: 1.0815
    elevator_sdci_deg: 1.0389
    elevator_sdci_deg_std: 0.018464
    slew_deg_s: 1.4245
    slew_deg_s_std: 0.12979
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 87.464
    - 84.793
    - 85.37
    - 82.552
    - 87.983
    - 83.443
    - 87.938
    - 80.504
    - 87.118
    - 82.77
    seeds_slew_deg_s:
    - 1.4254
    - 1.428
    - 1.4725
    - 1.2593
    - 1.3173
    - 1.5338
    - 1.233
    - 1.7045
    - 1.4405
    - 1.431
- guidance:
    lookahead: 0.894
    gamma: 0.02315
  controller:
    beta: 0.04722
    k: 0.07079
    phi: 0.02385
  tuning:
    f1_depth_aae_cm: 163.29
    f2_slew_deg_s: 1.1926
    violation: 0.0
  evaluation:
    depth_aae_cm: 82.866
    depth_aae_cm_std: 2.3696
    depth_sde_cm: 70.283
    depth_sde_cm_std: 1.3209
    depth_mae_cm: 208.11
    depth_mae_cm_std: 4.91
    pitch_aae_deg: 51.994
    pitch_aae_deg_std: 1.1048
    elevator_iaci_deg_s: 37.006
    elevator_iaci_deg_s_std: 0.78397
    elevator_sdci_deg: 1.047
    elevator_sdci_deg_std: 0.017138
    slew_deg_s: 1.4257
    slew_deg_s_std: 0.12105
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 85.805
    - 83.795
    - 83.44
    - 80.713
    - 84.051
    - 81.271
    - 84.745
    - 79.122
    - 86.034
    - 79.68
    seeds_slew_deg_s:
    - 1.4055
    - 1.5945
    - 1.5355
    - 1.3821
    - 1.2237
    - 1.2979
    - 1.3469
    - 1.4478
    - 1.6235
    - 1.3994
- guidance:
    lookahead: 0.5967
    gamma: 0.156
  controller:
    beta: 0.08515
    k: 0.07101
    phi: 0.004462
  tuning:
    f1_depth_aae_cm: 158.85
    f2_slew_deg_s: 1.3517
    violation: 0.0
  evaluation:
    depth_aae_cm: 62.38
    depth_aae_cm_std: 1.6481
    depth_sde_cm: 52.67
    depth_sde_cm_std: 1.4525
    depth_mae_cm: 155.05
    depth_mae_cm_std: 5.2277
    pitch_aae_deg: 55.674
    pitch_aae_deg_std: 0.63327
    elevator_iaci_deg_s: 52.357
    elevator_iaci_deg_s_std: 1.4771
    elevator_sdci_deg: 1.2252
    elevator_sdci_deg_std: 0.023728
    slew_deg_s: 1.3954
    slew_deg_s_std: 0.085871
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 65.895
    - 59.352
    - 63.506
    - 62.613
    - 60.853
    - 63.459
    - 61.697
    - 62.124
    - 62.459
    - 61.846
    seeds_slew_deg_s:
    - 1.2899
    - 1.3864
    - 1.4711
    - 1.2715
    - 1.3639
    - 1.4745
    - 1.5246
    - 1.4083
    - 1.2899
    - 1.474
- guidance:
    lookahead: 1.433
    gamma: 0.02641
  controller:
    beta: 0.04757
    k: 0.07407
    phi: 0.3577
  tuning:
    f1_depth_aae_cm: 150.99
    f2_slew_deg_s: 1.5508
    violation: 0.0
  evaluation:
    depth_aae_cm: 89.096
    depth_aae_cm_std: 2.4528
    depth_sde_cm: 74.881
    depth_sde_cm_std: 2.351
    depth_mae_cm: 226.89
    depth_mae_cm_std: 6.287
    pitch_aae_deg: 42.829
    pitch_aae_deg_std: 0.59187
    elevator_iaci_deg_s: 39.592
    elevator_iaci_deg_s_std: 0.97045
    elevator_sdci_deg: 1.02
    elevator_sdci_deg_std: 0.015545
    slew_deg_s: 1.98
    slew_deg_s_std: 0.12902
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 86.208
    - 91.519
    - 91.62
    - 91.613
    - 88.328
    - 91.085
    - 87.389
    - 84.552
    - 90.91
    - 87.737
    seeds_slew_deg_s:
    - 2.0518
    - 2.2064
    - 1.9852
    - 1.9999
    - 1.7947
    - 1.992
    - 2.1501
    - 1.9056
    - 1.9296
    - 1.7847
- guidance:
    lookahead: 0.647
    gamma: 0.02628
  controller:
    beta: 0.1097
    k: 0.07052
    phi: 0.4332
  tuning:
    f1_depth_aae_cm: 138.92
    f2_slew_deg_s: 1.6801
    violation: 0.0
  evaluation:
    depth_aae_cm: 57.494
    depth_aae_cm_std: 1.3227
    depth_sde_cm: 46.772
    depth_sde_cm_std: 1.0234
    depth_mae_cm: 138.72
    depth_mae_cm_std: 3.07
    pitch_aae_deg: 50.578
    pitch_aae_deg_std: 0.5994
    elevator_iaci_deg_s: 58.268
    elevator_iaci_deg_s_std: 0.3263
    elevator_sdci_deg: 1.2491
    elevator_sdci_deg_std: 0.0076249
    slew_deg_s: 1.597
    slew_deg_s_std: 0.094546
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 59.104
    - 58.492
    - 59.582
    - 57.126
    - 56.95
    - 56.314
    - 56.029
    - 56.641
    - 58.902
    - 55.801
    seeds_slew_deg_s:
    - 1.5946
    - 1.7351
    - 1.5388
    - 1.6134
    - 1.5067
    - 1.6637
    - 1.6995
    - 1.6616
    - 1.5528
    - 1.4036
- guidance:
    lookahead: 0.894
    gamma: 0.02315
  controller:
    beta: 0.14
    k: 0.06767
    phi: 0.02385
  tuning:
    f1_depth_aae_cm: 126.82
    f2_slew_deg_s: 2.2012
    violation: 0.0
  evaluation:
    depth_aae_cm: 52.706
    depth_aae_cm_std: 2.1443
    depth_sde_cm: 44.433
    depth_sde_cm_std: 1.3787
    depth_mae_cm: 131.18
    depth_mae_cm_std: 7.0774
    pitch_aae_deg: 40.233
    pitch_aae_deg_std: 1.0893
    elevator_iaci_deg_s: 62.033
    elevator_iaci_deg_s_std: 1.2049
    elevator_sdci_deg: 1.3122
    elevator_sdci_deg_std: 0.019924
    slew_deg_s: 1.9721
    slew_deg_s_std: 0.1383
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 51.929
    - 50.742
    - 55.623
    - 52.078
    - 50.796
    - 53.396
    - 52.08
    - 55.327
    - 55.799
    - 49.29
    seeds_slew_deg_s:
    - 1.9704
    - 1.9867
    - 1.8307
    - 2.0226
    - 1.7966
    - 1.8555
    - 1.8497
    - 2.2718
    - 2.0483
    - 2.0882
- guidance:
    lookahead: 0.5656
    gamma: 0.03627
  controller:
    beta: 0.1478
    k: 0.07201
    phi: 0.4016
  tuning:
    f1_depth_aae_cm: 108.79
    f2_slew_deg_s: 2.3217
    violation: 0.0
  evaluation:
    depth_aae_cm: 44.747
    depth_aae_cm_std: 1.2852
    depth_sde_cm: 36.893
    depth_sde_cm_std: 0.96651
    depth_mae_cm: 113.15
    depth_mae_cm_std: 4.3475
    pitch_aae_deg: 47.943
    pitch_aae_deg_std: 0.69032
    elevator_iaci_deg_s: 71.229
    elevator_iaci_deg_s_std: 0.97702
    elevator_sdci_deg: 1.4664
    elevator_sdci_deg_std: 0.017243
    slew_deg_s: 1.8946
    slew_deg_s_std: 0.07541
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 44.73
    - 46.422
    - 45.417
    - 42.831
    - 43.603
    - 43.419
    - 45.459
    - 45.607
    - 46.597
    - 43.389
    seeds_slew_deg_s:
    - 1.962
    - 2.0709
    - 1.7958
    - 1.8756
    - 1.8162
    - 1.8351
    - 1.915
    - 1.914
    - 1.8924
    - 1.8693
- guidance:
    lookahead: 1.432
    gamma: 0.02628
  controller:
    beta: 0.1546
    k: 0.07201
    phi: 0.2737
  tuning:
    f1_depth_aae_cm: 99.666
    f2_slew_deg_s: 2.8614
    violation: 0.0
  evaluation:
    depth_aae_cm: 40.081
    depth_aae_cm_std: 1.7649
    depth_sde_cm: 32.817
    depth_sde_cm_std: 1.185
    depth_mae_cm: 95.867
    depth_mae_cm_std: 6.5649
    pitch_aae_deg: 26.885
    pitch_aae_deg_std: 0.69096
    elevator_iaci_deg_s: 58.2
    elevator_iaci_deg_s_std: 0.31193
    elevator_sdci_deg: 1.1672
    elevator_sdci_deg_std: 0.0088829
    slew_deg_s: 2.7245
    slew_deg_s_std: 0.1137
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 41.93
    - 39.168
    - 42.958
    - 39.296
    - 39.237
    - 38.845
    - 39.664
    - 41.17
    - 41.833
    - 36.714
    seeds_slew_deg_s:
    - 2.8697
    - 2.7969
    - 2.5986
    - 2.5884
    - 2.6496
    - 2.8221
    - 2.7512
    - 2.9102
    - 2.6247
    - 2.6335
- guidance:
    lookahead: 1.429
    gamma: 0.02628
  controller:
    beta: 0.1546
    k: 0.07268
    phi: 0.2605
  tuning:
    f1_depth_aae_cm: 94.804
    f2_slew_deg_s: 2.9266
    violation: 0.0
  evaluation:
    depth_aae_cm: 39.736
    depth_aae_cm_std: 1.5461
    depth_sde_cm: 32.511
    depth_sde_cm_std: 0.94703
    depth_mae_cm: 96.122
    depth_mae_cm_std: 4.6952
    pitch_aae_deg: 26.689
    pitch_aae_deg_std: 0.65938
    elevator_iaci_deg_s: 58.207
    elevator_iaci_deg_s_std: 0.30071
    elevator_sdci_deg: 1.1778
    elevator_sdci_deg_std: 0.0097598
    slew_deg_s: 2.7553
    slew_deg_s_std: 0.12419
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 40.315
    - 39.454
    - 42.221
    - 38.515
    - 38.342
    - 37.284
    - 39.5
    - 42.239
    - 40.624
    - 38.863
    seeds_slew_deg_s:
    - 2.7258
    - 3.0668
    - 2.6821
    - 2.6421
    - 2.7464
    - 2.7706
    - 2.6927
    - 2.8911
    - 2.658
    - 2.6777
- guidance:
    lookahead: 1.433
    gamma: 0.02641
  controller:
    beta: 0.2128
    k: 0.07407
    phi: 0.3704
  tuning:
    f1_depth_aae_cm: 67.66
    f2_slew_deg_s: 4.1044
    violation: 0.0
  evaluation:
    depth_aae_cm: 32.619
    depth_aae_cm_std: 0.97494
    depth_sde_cm: 24.743
    depth_sde_cm_std: 0.9571
    depth_mae_cm: 63.84
    depth_mae_cm_std: 4.0554
    pitch_aae_deg: 23.445
    pitch_aae_deg_std: 0.41807
    elevator_iaci_deg_s: 63.679
    elevator_iaci_deg_s_std: 0.77715
    elevator_sdci_deg: 1.2408
    elevator_sdci_deg_std: 0.014686
    slew_deg_s: 3.7397
    slew_deg_s_std: 0.19336
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 32.21
    - 32.269
    - 33.644
    - 32.035
    - 34.08
    - 34.045
    - 30.821
    - 32.526
    - 32.576
    - 31.978
    seeds_slew_deg_s:
    - 3.7383
    - 3.949
    - 3.6846
    - 3.4312
    - 3.5667
    - 3.9911
    - 3.6734
    - 4.0758
    - 3.6059
    - 3.6811
- guidance:
    lookahead: 0.6037
    gamma: 0.02628
  controller:
    beta: 0.2967
    k: 0.1133
    phi: 0.3962
  tuning:
    f1_depth_aae_cm: 10.721
    f2_slew_deg_s: 4.7885
    violation: 0.0
  evaluation:
    depth_aae_cm: 9.7732
    depth_aae_cm_std: 0.13673
    depth_sde_cm: 8.9662
    depth_sde_cm_std: 0.13888
    depth_mae_cm: 21.765
    depth_mae_cm_std: 0.76397
    pitch_aae_deg: 15.468
    pitch_aae_deg_std: 0.16994
    elevator_iaci_deg_s: 139.07
    elevator_iaci_deg_s_std: 1.8459
    elevator_sdci_deg: 2.6044
    elevator_sdci_deg_std: 0.031779
    slew_deg_s: 4.8117
    slew_deg_s_std: 0.1401
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 9.8602
    - 10.02
    - 9.6487
    - 9.7656
    - 9.9762
    - 9.6581
    - 9.6572
    - 9.6049
    - 9.8291
    - 9.7127
    seeds_slew_deg_s:
    - 4.7497
    - 4.9534
    - 4.8812
    - 4.6765
    - 4.6882
    - 5.0866
    - 4.925
    - 4.8326
    - 4.6509
    - 4.6728
- guidance:
    lookahead: 1.423
    gamma: 0.1456
  controller:
    beta: 0.07251
    k: 0.1247
    phi: 0.2688
  tuning:
    f1_depth_aae_cm: 8.9126
    f2_slew_deg_s: 4.933
    violation: 0.0
  evaluation:
    depth_aae_cm: 7.7334
    depth_aae_cm_std: 0.81898
    depth_sde_cm: 9.0024
    depth_sde_cm_std: 1.0771
    depth_mae_cm: 23.779
    depth_mae_cm_std: 4.0256
    pitch_aae_deg: 11.862
    pitch_aae_deg_std: 0.79352
    elevator_iaci_deg_s: 81.54
    elevator_iaci_deg_s_std: 2.3495
    elevator_sdci_deg: 1.6759
    elevator_sdci_deg_std: 0.041511
    slew_deg_s: 5.7538
    slew_deg_s_std: 0.33294
    ok: 10
    converges: 2
    seeds_depth_aae_cm:
    - 6.5643
    - 9.1297
    - 7.7149
    - 7.4288
    - 7.5506
    - 8.5362
    - 7.1937
    - 6.5217
    - 8.1161
    - 8.5784
    seeds_slew_deg_s:
    - 5.8009
    - 6.0089
    - 5.3228
    - 5.8339
    - 5.6613
    - 5.6206
    - 6.0886
    - 6.4148
    - 5.475
    - 5.3112
- guidance:
    lookahead: 1.423
    gamma: 0.1456
  controller:
    beta: 0.06763
    k: 0.1247
    phi: 0.2223
  tuning:
    f1_depth_aae_cm: 6.9676
    f2_slew_deg_s: 5.7071
    violation: 0.0
  evaluation:
    depth_aae_cm: 5.5227
    depth_aae_cm_std: 0.659
    depth_sde_cm: 6.5214
    depth_sde_cm_std: 1.0407
    depth_mae_cm: 17.871
    depth_mae_cm_std: 4.0923
    pitch_aae_deg: 9.7068
    pitch_aae_deg_std: 0.62
    elevator_iaci_deg_s: 79.918
    elevator_iaci_deg_s_std: 2.6111
    elevator_sdci_deg: 1.651
    elevator_sdci_deg_std: 0.052299
    slew_deg_s: 6.5527
    slew_deg_s_std: 0.30921
    ok: 10
    converges: 7
    seeds_depth_aae_cm:
    - 5.0542
    - 6.2668
    - 5.8799
    - 5.0269
    - 4.9699
    - 5.2305
    - 4.7975
    - 5.94
    - 5.1395
    - 6.9221
    seeds_slew_deg_s:
    - 7.0299
    - 6.5216
    - 6.1391
    - 6.671
    - 6.5977
    - 6.9035
    - 6.8372
    - 6.3659
    - 6.4475
    - 6.0138
- guidance:
    lookahead: 1.423
    gamma: 0.1456
  controller:
    beta: 0.06763
    k: 0.1247
    phi: 0.109
  tuning:
    f1_depth_aae_cm: 4.2898
    f2_slew_deg_s: 6.7588
    violation: 0.0
  evaluation:
    depth_aae_cm: 4.0083
    depth_aae_cm_std: 1.0172
    depth_sde_cm: 5.2247
    depth_sde_cm_std: 1.5589
    depth_mae_cm: 16.16
    depth_mae_cm_std: 4.8854
    pitch_aae_deg: 7.209
    pitch_aae_deg_std: 1.2856
    elevator_iaci_deg_s: 88.605
    elevator_iaci_deg_s_std: 2.5626
    elevator_sdci_deg: 1.8308
    elevator_sdci_deg_std: 0.045673
    slew_deg_s: 7.856
    slew_deg_s_std: 0.32517
    ok: 10
    converges: 7
    seeds_depth_aae_cm:
    - 4.3063
    - 5.6806
    - 3.7683
    - 6.1107
    - 3.5244
    - 2.7217
    - 3.4527
    - 3.4242
    - 3.4485
    - 3.6456
    seeds_slew_deg_s:
    - 7.7832
    - 7.8782
    - 7.6941
    - 7.2892
    - 7.6971
    - 8.3738
    - 8.0096
    - 8.4367
    - 7.7148
    - 7.6832
- guidance:
    lookahead: 1.635
    gamma: 0.08501
  controller:
    beta: 0.08453
    k: 4.03
    phi: 8.229
  tuning:
    f1_depth_aae_cm: 3.6614
    f2_slew_deg_s: 8.8168
    violation: 0.0
  evaluation:
    depth_aae_cm: 3.4226
    depth_aae_cm_std: 0.18071
    depth_sde_cm: 4.235
    depth_sde_cm_std: 0.14746
    depth_mae_cm: 12.747
    depth_mae_cm_std: 0.89749
    pitch_aae_deg: 7.0027
    pitch_aae_deg_std: 0.057835
    elevator_iaci_deg_s: 73.166
    elevator_iaci_deg_s_std: 4.161
    elevator_sdci_deg: 1.6045
    elevator_sdci_deg_std: 0.11772
    slew_deg_s: 8.937
    slew_deg_s_std: 0.52124
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 3.3697
    - 3.3028
    - 3.6105
    - 3.8213
    - 3.1733
    - 3.3277
    - 3.5542
    - 3.2651
    - 3.422
    - 3.3792
    seeds_slew_deg_s:
    - 8.7849
    - 10.265
    - 8.7474
    - 9.1413
    - 8.9419
    - 8.9134
    - 9.1478
    - 8.7431
    - 8.1651
    - 8.5199
- guidance:
    lookahead: 1.467
    gamma: 0.1783
  controller:
    beta: 0.332
    k: 0.1599
    phi: 0.2243
  tuning:
    f1_depth_aae_cm: 2.2395
    f2_slew_deg_s: 9.3849
    violation: 0.0
  evaluation:
    depth_aae_cm: 2.1701
    depth_aae_cm_std: 0.25526
    depth_sde_cm: 2.7804
    depth_sde_cm_std: 0.25329
    depth_mae_cm: 8.6326
    depth_mae_cm_std: 1.3238
    pitch_aae_deg: 5.0102
    pitch_aae_deg_std: 0.10837
    elevator_iaci_deg_s: 95.594
    elevator_iaci_deg_s_std: 3.5809
    elevator_sdci_deg: 1.8371
    elevator_sdci_deg_std: 0.067571
    slew_deg_s: 9.6083
    slew_deg_s_std: 0.32843
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 2.0366
    - 2.0126
    - 1.8112
    - 2.5031
    - 2.336
    - 2.5363
    - 2.3645
    - 2.1946
    - 1.7594
    - 2.1466
    seeds_slew_deg_s:
    - 9.6772
    - 10.37
    - 9.4223
    - 9.4414
    - 9.2451
    - 9.8768
    - 9.6195
    - 9.7974
    - 9.2156
    - 9.4175
- guidance:
    lookahead: 1.508
    gamma: 0.1537
  controller:
    beta: 0.08465
    k: 4.64
    phi: 8.229
  tuning:
    f1_depth_aae_cm: 2.2057
    f2_slew_deg_s: 10.197
    violation: 0.0
  evaluation:
    depth_aae_cm: 2.0982
    depth_aae_cm_std: 0.18758
    depth_sde_cm: 2.8081
    depth_sde_cm_std: 0.16219
    depth_mae_cm: 9.2762
    depth_mae_cm_std: 1.3761
    pitch_aae_deg: 6.1079
    pitch_aae_deg_std: 0.078262
    elevator_iaci_deg_s: 83.145
    elevator_iaci_deg_s_std: 5.3554
    elevator_sdci_deg: 1.8618
    elevator_sdci_deg_std: 0.15851
    slew_deg_s: 10.359
    slew_deg_s_std: 0.71408
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 2.4266
    - 2.1044
    - 2.1022
    - 2.2026
    - 2.0688
    - 2.0001
    - 1.8946
    - 2.0844
    - 2.3456
    - 1.7522
    seeds_slew_deg_s:
    - 10.306
    - 12.112
    - 9.9677
    - 10.668
    - 10.615
    - 10.292
    - 10.611
    - 10.043
    - 9.3804
    - 9.595
- guidance:
    lookahead: 1.48
    gamma: 0.1161
  controller:
    beta: 0.2759
    k: 0.1531
    phi: 0.1194
  tuning:
    f1_depth_aae_cm: 1.3099
    f2_slew_deg_s: 10.638
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.2724
    depth_aae_cm_std: 0.11863
    depth_sde_cm: 1.6311
    depth_sde_cm_std: 0.15774
    depth_mae_cm: 5.3458
    depth_mae_cm_std: 1.1607
    pitch_aae_deg: 2.9778
    pitch_aae_deg_std: 0.079406
    elevator_iaci_deg_s: 101.38
    elevator_iaci_deg_s_std: 3.1463
    elevator_sdci_deg: 1.9961
    elevator_sdci_deg_std: 0.054979
    slew_deg_s: 10.931
    slew_deg_s_std: 0.36491
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.1594
    - 1.4379
    - 1.1777
    - 1.4555
    - 1.214
    - 1.4143
    - 1.2097
    - 1.2476
    - 1.3053
    - 1.1025
    seeds_slew_deg_s:
    - 11.155
    - 11.519
    - 10.601
    - 10.776
    - 10.473
    - 11.116
    - 11.146
    - 11.283
    - 10.308
    - 10.927
- guidance:
    lookahead: 1.48
    gamma: 0.1161
  controller:
    beta: 0.3557
    k: 0.1531
    phi: 0.1194
  tuning:
    f1_depth_aae_cm: 1.1456
    f2_slew_deg_s: 11.724
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.1145
    depth_aae_cm_std: 0.092171
    depth_sde_cm: 1.4413
    depth_sde_cm_std: 0.10234
    depth_mae_cm: 4.6604
    depth_mae_cm_std: 0.80935
    pitch_aae_deg: 2.8833
    pitch_aae_deg_std: 0.045732
    elevator_iaci_deg_s: 110.86
    elevator_iaci_deg_s_std: 2.7367
    elevator_sdci_deg: 2.1321
    elevator_sdci_deg_std: 0.048479
    slew_deg_s: 11.902
    slew_deg_s_std: 0.42454
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.0777
    - 1.046
    - 1.1547
    - 1.2753
    - 0.96554
    - 1.052
    - 1.0317
    - 1.2157
    - 1.205
    - 1.1212
    seeds_slew_deg_s:
    - 12.121
    - 12.734
    - 11.355
    - 11.95
    - 11.547
    - 12.274
    - 11.961
    - 12.057
    - 11.227
    - 11.791
- guidance:
    lookahead: 1.48
    gamma: 0.1161
  controller:
    beta: 0.3557
    k: 0.1848
    phi: 0.1194
  tuning:
    f1_depth_aae_cm: 0.88441
    f2_slew_deg_s: 13.032
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.87407
    depth_aae_cm_std: 0.071894
    depth_sde_cm: 1.1475
    depth_sde_cm_std: 0.088211
    depth_mae_cm: 3.6456
    depth_mae_cm_std: 0.82579
    pitch_aae_deg: 2.3877
    pitch_aae_deg_std: 0.047101
    elevator_iaci_deg_s: 119.79
    elevator_iaci_deg_s_std: 3.4706
    elevator_sdci_deg: 2.3255
    elevator_sdci_deg_std: 0.06187
    slew_deg_s: 13.112
    slew_deg_s_std: 0.49371
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.81053
    - 0.73912
    - 0.91959
    - 0.9624
    - 0.81927
    - 0.82622
    - 0.88476
    - 0.94334
    - 0.97038
    - 0.86507
    seeds_slew_deg_s:
    - 13.318
    - 14.14
    - 12.51
    - 12.966
    - 12.754
    - 13.385
    - 13.428
    - 13.298
    - 12.338
    - 12.98
- guidance:
    lookahead: 1.36
    gamma: 0.1718
  controller:
    beta: 0.4895
    k: 0.8989
    phi: 0.5472
  tuning:
    f1_depth_aae_cm: 0.78474
    f2_slew_deg_s: 15.516
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.76355
    depth_aae_cm_std: 0.054166
    depth_sde_cm: 1.0114
    depth_sde_cm_std: 0.073298
    depth_mae_cm: 3.2271
    depth_mae_cm_std: 0.47788
    pitch_aae_deg: 2.1948
    pitch_aae_deg_std: 0.050243
    elevator_iaci_deg_s: 147.35
    elevator_iaci_deg_s_std: 4.7625
    elevator_sdci_deg: 2.8079
    elevator_sdci_deg_std: 0.09479
    slew_deg_s: 15.51
    slew_deg_s_std: 0.60587
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.66827
    - 0.67662
    - 0.81447
    - 0.8143
    - 0.76422
    - 0.74026
    - 0.82208
    - 0.74971
    - 0.7639
    - 0.82166
    seeds_slew_deg_s:
    - 15.637
    - 16.924
    - 15.0
    - 15.706
    - 15.026
    - 15.744
    - 15.835
    - 15.36
    - 14.562
    - 15.311
- guidance:
    lookahead: 1.435
    gamma: 0.1584
  controller:
    beta: 0.4886
    k: 1.132
    phi: 0.5787
  tuning:
    f1_depth_aae_cm: 0.71148
    f2_slew_deg_s: 16.618
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.65118
    depth_aae_cm_std: 0.053211
    depth_sde_cm: 0.8615
    depth_sde_cm_std: 0.071101
    depth_mae_cm: 2.7139
    depth_mae_cm_std: 0.45817
    pitch_aae_deg: 1.8556
    pitch_aae_deg_std: 0.0375
    elevator_iaci_deg_s: 156.23
    elevator_iaci_deg_s_std: 5.2979
    elevator_sdci_deg: 3.0055
    elevator_sdci_deg_std: 0.11137
    slew_deg_s: 16.661
    slew_deg_s_std: 0.66351
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.56415
    - 0.55494
    - 0.73628
    - 0.6892
    - 0.64979
    - 0.63864
    - 0.69134
    - 0.65623
    - 0.6486
    - 0.6826
    seeds_slew_deg_s:
    - 16.693
    - 18.26
    - 16.193
    - 16.771
    - 16.436
    - 16.895
    - 16.978
    - 16.458
    - 15.518
    - 16.413
- guidance:
    lookahead: 1.686
    gamma: 0.1042
  controller:
    beta: 0.4886
    k: 1.375
    phi: 0.5795
  tuning:
    f1_depth_aae_cm: 0.62936
    f2_slew_deg_s: 18.298
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.57009
    depth_aae_cm_std: 0.050733
    depth_sde_cm: 0.77006
    depth_sde_cm_std: 0.081106
    depth_mae_cm: 2.5398
    depth_mae_cm_std: 0.49088
    pitch_aae_deg: 1.5286
    pitch_aae_deg_std: 0.029827
    elevator_iaci_deg_s: 170.13
    elevator_iaci_deg_s_std: 6.423
    elevator_sdci_deg: 3.3287
    elevator_sdci_deg_std: 0.13692
    slew_deg_s: 18.339
    slew_deg_s_std: 0.76624
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.50709
    - 0.46713
    - 0.61766
    - 0.5614
    - 0.53854
    - 0.63775
    - 0.59464
    - 0.59503
    - 0.61502
    - 0.56665
    seeds_slew_deg_s:
    - 18.308
    - 20.323
    - 18.198
    - 18.093
    - 18.473
    - 18.09
    - 18.679
    - 18.12
    - 17.122
    - 17.978
- guidance:
    lookahead: 1.686
    gamma: 0.1042
  controller:
    beta: 0.4886
    k: 1.39
    phi: 0.5787
  tuning:
    f1_depth_aae_cm: 0.62426
    f2_slew_deg_s: 18.432
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.56616
    depth_aae_cm_std: 0.047504
    depth_sde_cm: 0.7672
    depth_sde_cm_std: 0.076708
    depth_mae_cm: 2.5546
    depth_mae_cm_std: 0.48511
    pitch_aae_deg: 1.5109
    pitch_aae_deg_std: 0.029688
    elevator_iaci_deg_s: 171.35
    elevator_iaci_deg_s_std: 6.5454
    elevator_sdci_deg: 3.357
    elevator_sdci_deg_std: 0.14057
    slew_deg_s: 18.492
    slew_deg_s_std: 0.78468
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.50769
    - 0.4669
    - 0.60477
    - 0.56116
    - 0.54843
    - 0.63922
    - 0.58465
    - 0.58446
    - 0.60381
    - 0.56051
    seeds_slew_deg_s:
    - 18.456
    - 20.494
    - 18.321
    - 18.215
    - 18.769
    - 18.203
    - 18.842
    - 18.264
    - 17.241
    - 18.114
- guidance:
    lookahead: 1.48
    gamma: 0.1643
  controller:
    beta: 0.3777
    k: 1.106
    phi: 0.4014
  tuning:
    f1_depth_aae_cm: 0.60529
    f2_slew_deg_s: 21.069
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.53911
    depth_aae_cm_std: 0.030139
    depth_sde_cm: 0.71672
    depth_sde_cm_std: 0.028949
    depth_mae_cm: 2.3964
    depth_mae_cm_std: 0.3112
    pitch_aae_deg: 1.3362
    pitch_aae_deg_std: 0.032372
    elevator_iaci_deg_s: 189.52
    elevator_iaci_deg_s_std: 14.493
    elevator_sdci_deg: 3.9896
    elevator_sdci_deg_std: 0.37035
    slew_deg_s: 21.533
    slew_deg_s_std: 1.8306
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.56515
    - 0.51915
    - 0.61043
    - 0.5391
    - 0.54822
    - 0.53576
    - 0.52558
    - 0.51383
    - 0.49435
    - 0.53957
    seeds_slew_deg_s:
    - 21.545
    - 26.252
    - 21.085
    - 21.196
    - 22.196
    - 20.276
    - 22.471
    - 20.484
    - 18.998
    - 20.823
- guidance:
    lookahead: 1.439
    gamma: 0.1403
  controller:
    beta: 0.5752
    k: 0.6471
    phi: 0.2089
  tuning:
    f1_depth_aae_cm: 0.58754
    f2_slew_deg_s: 22.946
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.53419
    depth_aae_cm_std: 0.042824
    depth_sde_cm: 0.71819
    depth_sde_cm_std: 0.046572
    depth_mae_cm: 2.5195
    depth_mae_cm_std: 0.50259
    pitch_aae_deg: 1.1906
    pitch_aae_deg_std: 0.032462
    elevator_iaci_deg_s: 217.15
    elevator_iaci_deg_s_std: 9.7739
    elevator_sdci_deg: 4.2634
    elevator_sdci_deg_std: 0.2089
    slew_deg_s: 22.945
    slew_deg_s_std: 1.0974
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.52018
    - 0.46146
    - 0.5982
    - 0.58347
    - 0.57655
    - 0.55816
    - 0.53332
    - 0.52502
    - 0.47793
    - 0.50759
    seeds_slew_deg_s:
    - 22.904
    - 25.563
    - 22.984
    - 22.373
    - 23.079
    - 22.292
    - 23.853
    - 22.424
    - 21.126
    - 22.851
- guidance:
    lookahead: 1.698
    gamma: 0.2063
  controller:
    beta: 0.6863
    k: 0.9869
    phi: 0.2379
  tuning:
    f1_depth_aae_cm: 0.58029
    f2_slew_deg_s: 31.723
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.53318
    depth_aae_cm_std: 0.03508
    depth_sde_cm: 0.72341
    depth_sde_cm_std: 0.052856
    depth_mae_cm: 2.5084
    depth_mae_cm_std: 0.37961
    pitch_aae_deg: 0.9137
    pitch_aae_deg_std: 0.027973
    elevator_iaci_deg_s: 311.14
    elevator_iaci_deg_s_std: 22.514
    elevator_sdci_deg: 6.2043
    elevator_sdci_deg_std: 0.51223
    slew_deg_s: 32.237
    slew_deg_s_std: 2.5484
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.47277
    - 0.53791
    - 0.50884
    - 0.57025
    - 0.5961
    - 0.5238
    - 0.52553
    - 0.56898
    - 0.49752
    - 0.53014
    seeds_slew_deg_s:
    - 32.938
    - 37.417
    - 33.068
    - 29.95
    - 34.684
    - 28.834
    - 32.842
    - 30.2
    - 29.275
    - 33.158
- guidance:
    lookahead: 1.467
    gamma: 0.2568
  controller:
    beta: 0.6869
    k: 0.9869
    phi: 0.239
  tuning:
    f1_depth_aae_cm: 0.57163
    f2_slew_deg_s: 31.731
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.52283
    depth_aae_cm_std: 0.035308
    depth_sde_cm: 0.68596
    depth_sde_cm_std: 0.037558
    depth_mae_cm: 2.2661
    depth_mae_cm_std: 0.31185
    pitch_aae_deg: 0.91909
    pitch_aae_deg_std: 0.029408
    elevator_iaci_deg_s: 304.31
    elevator_iaci_deg_s_std: 20.563
    elevator_sdci_deg: 6.0591
    elevator_sdci_deg_std: 0.46779
    slew_deg_s: 31.835
    slew_deg_s_std: 2.3677
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.48238
    - 0.52343
    - 0.54292
    - 0.55364
    - 0.59179
    - 0.53143
    - 0.51127
    - 0.49528
    - 0.46252
    - 0.53366
    seeds_slew_deg_s:
    - 32.655
    - 37.121
    - 32.045
    - 29.718
    - 33.508
    - 28.885
    - 32.612
    - 30.456
    - 28.911
    - 32.437
paper:
  tuning:
    f1_depth_aae_cm: 145.14
    f2_slew_deg_s: 2.7808
    violation: 0.0
  evaluation:
    depth_aae_cm: 110.63
    depth_aae_cm_std: 0.77773
    depth_sde_cm: 92.611
    depth_sde_cm_std: 0.66606
    depth_mae_cm: 221.58
    depth_mae_cm_std: 1.6496
    pitch_aae_deg: 32.548
    pitch_aae_deg_std: 0.11803
    elevator_iaci_deg_s: 50.382
    elevator_iaci_deg_s_std: 0.53342
    elevator_sdci_deg: 0.90196
    elevator_sdci_deg_std: 0.0052922
    slew_deg_s: 2.6592
    slew_deg_s_std: 0.09783
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 110.23
    - 110.43
    - 110.8
    - 111.13
    - 111.33
    - 110.93
    - 110.99
    - 109.33
    - 109.32
    - 111.83
    seeds_slew_deg_s:
    - 2.6627
    - 2.8422
    - 2.4895
    - 2.6317
    - 2.607
    - 2.7861
    - 2.685
    - 2.7077
    - 2.6151
    - 2.5651
restarts:
- seed: 0
  sims: 1600
  hypervolume: 14.317
  front:
  - - 1090.8
    - 0.10308
  - - 1052.7
    - 0.18399
  - - 992.97
    - 0.27316
  - - 940.92
    - 0.36602
  - - 753.56
    - 0.37371
  - - 736.13
    - 0.38715
  - - 657.21
    - 0.42746
  - - 655.27
    - 0.44067
  - - 443.48
    - 0.51911
  - - 437.51
    - 0.54427
  - - 377.37
    - 0.59402
  - - 340.86
    - 0.83542
  - - 298.3
    - 0.94081
  - - 232.73
    - 1.2604
  - - 231.56
    - 1.3228
  - - 158.83
    - 1.3518
  - - 118.51
    - 3.3456
  - - 87.61
    - 4.1752
  - - 57.18
    - 5.086
  - - 13.43
    - 6.02
  - - 6.3641
    - 6.9417
  - - 3.6608
    - 8.8175
  - - 2.2056
    - 10.197
  - - 1.7934
    - 12.762
  - - 1.7674
    - 12.787
  - - 1.3894
    - 14.813
  - - 0.96091
    - 15.823
  - - 0.79355
    - 17.794
  - - 0.76182
    - 18.535
  - - 0.65979
    - 19.441
  - - 0.61405
    - 21.161
  - - 0.60529
    - 25.249
- seed: 1
  sims: 1600
  hypervolume: 24.044
  front:
  - - 1074.4
    - 0.11406
  - - 1049.4
    - 0.14967
  - - 1003.4
    - 0.25103
  - - 984.21
    - 0.29581
  - - 939.61
    - 0.3928
  - - 807.51
    - 0.40416
  - - 779.21
    - 0.41101
  - - 742.22
    - 0.44904
  - - 694.35
    - 0.51174
  - - 665.93
    - 0.5435
  - - 492.37
    - 0.54631
  - - 373.37
    - 0.56154
  - - 307.87
    - 0.74864
  - - 304.02
    - 0.75309
  - - 249.63
    - 0.95757
  - - 205.31
    - 1.3941
  - - 190.46
    - 1.6588
  - - 8.9165
    - 4.9316
  - - 6.9268
    - 5.6499
  - - 4.2459
    - 6.7606
  - - 2.244
    - 9.3945
  - - 1.3105
    - 10.636
  - - 1.1457
    - 11.724
  - - 0.88436
    - 13.032
  - - 0.78471
    - 15.516
  - - 0.71066
    - 16.622
  - - 0.6293
    - 18.299
  - - 0.62409
    - 18.435
  - - 0.60546
    - 21.06
  - - 0.58762
    - 22.942
  - - 0.58032
    - 31.728
  - - 0.57167
    - 31.733
- seed: 2
  sims: 1600
  hypervolume: 18.187
  front:
  - - 1033.7
    - 0.19719
  - - 997.49
    - 0.32449
  - - 973.43
    - 0.35239
  - - 770.08
    - 0.36839
  - - 739.43
    - 0.40094
  - - 714.9
    - 0.40318
  - - 688.41
    - 0.42725
  - - 664.18
    - 0.4435
  - - 651.77
    - 0.47721
  - - 448.16
    - 0.53365
  - - 424.97
    - 0.67452
  - - 417.86
    - 0.68043
  - - 235.09
    - 0.70892
  - - 198.37
    - 0.74623
  - - 164.17
    - 1.1156
  - - 162.72
    - 1.1891
  - - 150.97
    - 1.5509
  - - 138.92
    - 1.6802
  - - 126.81
    - 2.2012
  - - 109.0
    - 2.3224
  - - 99.658
    - 2.8609
  - - 94.803
    - 2.9274
  - - 67.723
    - 4.112
  - - 12.585
    - 4.7851
  - - 10.732
    - 4.7855
  - - 10.377
    - 5.2943
  - - 7.6054
    - 5.7311
  - - 7.4051
    - 6.2848
  - - 5.6186
    - 6.8858
  - - 4.6358
    - 8.3137
  - - 2.4599
    - 11.686
  - - 1.1746
    - 11.752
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
    guidance.lookahead:
    - 0.5
    - 20.0
    - log
    guidance.gamma:
    - 0.0001
    - 1.0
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
  hypervolume_reference:
  - 10.0
  - 10.0
  code_version:
    depthbench: 0.1.0
    git_commit: 91f746389826f9976e10261be84805fc2c84b9f1
    git_dirty: false
  date: '2026-12-17T17:43:04Z'
  wall_seconds: 292.77
  simulation_seconds: 399.52
