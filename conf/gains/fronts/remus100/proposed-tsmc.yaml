# Tracking-effort front, written by depthbench-tune --fronts (docs/tuning.md); do not edit by hand.
# points: the rounded front (tuning objectives f1, f2; evaluation means over seeds 0-9);
# gains=tuned selects from it (tuned_effort=<deg/s>).
plant: remus100
guidance: proposed
controller: tsmc
points:
- guidance:
    tf: 2.072
    lookahead: 15.31
  controller:
    beta: 0.001054
    k: 0.01554
    phi: 2.582
  tuning:
    f1_depth_aae_cm: 887.87
    f2_slew_deg_s: 0.00165
    violation: 0.0
  evaluation:
    depth_aae_cm: 590.27
    depth_aae_cm_std: 2.5208
    depth_sde_cm: 480.1
    depth_sde_cm_std: 0.95847
    depth_mae_cm: 1427.2
    depth_mae_cm_std: 8.2578
    pitch_aae_deg: 8975.6
    pitch_aae_deg_std: 41.003
    elevator_iaci_deg_s: 490.3
    elevator_iaci_deg_s_std: 0.40984
    elevator_sdci_deg: 0.10159
    elevator_sdci_deg_std: 0.040978
    slew_deg_s: 0.076348
    slew_deg_s_std: 0.040414
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 587.11
    - 592.68
    - 592.08
    - 590.8
    - 587.47
    - 594.11
    - 587.6
    - 588.99
    - 593.39
    - 588.5
    seeds_slew_deg_s:
    - 0.14438
    - 0.072293
    - 0.0025387
    - 0.066847
    - 0.073162
    - 0.038551
    - 0.10914
    - 0.10949
    - 0.038033
    - 0.10905
- guidance:
    tf: 1.861
    lookahead: 15.37
  controller:
    beta: 0.001217
    k: 0.01656
    phi: 2.488
  tuning:
    f1_depth_aae_cm: 851.96
    f2_slew_deg_s: 0.002028
    violation: 0.0
  evaluation:
    depth_aae_cm: 572.74
    depth_aae_cm_std: 1.1217
    depth_sde_cm: 469.14
    depth_sde_cm_std: 0.29241
    depth_mae_cm: 1390.9
    depth_mae_cm_std: 3.2461
    pitch_aae_deg: 10609.0
    pitch_aae_deg_std: 36.449
    elevator_iaci_deg_s: 489.87
    elevator_iaci_deg_s_std: 0.3365
    elevator_sdci_deg: 0.23269
    elevator_sdci_deg_std: 0.014022
    slew_deg_s: 0.073796
    slew_deg_s_std: 0.020921
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 573.09
    - 572.59
    - 570.4
    - 573.5
    - 573.8
    - 573.49
    - 571.98
    - 571.21
    - 573.78
    - 573.56
    seeds_slew_deg_s:
    - 0.041154
    - 0.078293
    - 0.054391
    - 0.083592
    - 0.096486
    - 0.078886
    - 0.078526
    - 0.10758
    - 0.040728
    - 0.078323
- guidance:
    tf: 1.802
    lookahead: 2.272
  controller:
    beta: 0.001002
    k: 0.01671
    phi: 1.507
  tuning:
    f1_depth_aae_cm: 846.31
    f2_slew_deg_s: 0.0026733
    violation: 0.0
  evaluation:
    depth_aae_cm: 571.46
    depth_aae_cm_std: 1.3903
    depth_sde_cm: 464.21
    depth_sde_cm_std: 0.60079
    depth_mae_cm: 1369.1
    depth_mae_cm_std: 5.479
    pitch_aae_deg: 26312.0
    pitch_aae_deg_std: 89.53
    elevator_iaci_deg_s: 489.0
    elevator_iaci_deg_s_std: 0.37578
    elevator_sdci_deg: 0.23359
    elevator_sdci_deg_std: 0.01581
    slew_deg_s: 0.060301
    slew_deg_s_std: 0.025559
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 572.83
    - 570.7
    - 570.33
    - 570.69
    - 573.86
    - 568.95
    - 570.91
    - 571.19
    - 572.36
    - 572.79
    seeds_slew_deg_s:
    - 0.041409
    - 0.041206
    - 0.041062
    - 0.041151
    - 0.041036
    - 0.041274
    - 0.079647
    - 0.079929
    - 0.11708
    - 0.079223
- guidance:
    tf: 1.8
    lookahead: 1.068
  controller:
    beta: 0.001106
    k: 0.01669
    phi: 1.659
  tuning:
    f1_depth_aae_cm: 836.64
    f2_slew_deg_s: 0.0038098
    violation: 0.0
  evaluation:
    depth_aae_cm: 566.29
    depth_aae_cm_std: 1.8176
    depth_sde_cm: 457.05
    depth_sde_cm_std: 0.28621
    depth_mae_cm: 1340.6
    depth_mae_cm_std: 3.2531
    pitch_aae_deg: 49843.0
    pitch_aae_deg_std: 241.98
    elevator_iaci_deg_s: 486.97
    elevator_iaci_deg_s_std: 0.50743
    elevator_sdci_deg: 0.19348
    elevator_sdci_deg_std: 0.027362
    slew_deg_s: 0.076392
    slew_deg_s_std: 0.026598
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 566.89
    - 565.51
    - 566.4
    - 567.81
    - 567.8
    - 564.58
    - 569.31
    - 565.3
    - 562.53
    - 566.82
    seeds_slew_deg_s:
    - 0.042137
    - 0.080039
    - 0.079858
    - 0.11829
    - 0.079871
    - 0.042658
    - 0.080149
    - 0.08037
    - 0.042127
    - 0.11842
- guidance:
    tf: 1.841
    lookahead: 15.37
  controller:
    beta: 0.002449
    k: 0.01668
    phi: 2.461
  tuning:
    f1_depth_aae_cm: 817.39
    f2_slew_deg_s: 0.0044447
    violation: 0.0
  evaluation:
    depth_aae_cm: 552.33
    depth_aae_cm_std: 0.79215
    depth_sde_cm: 456.82
    depth_sde_cm_std: 0.35904
    depth_mae_cm: 1346.4
    depth_mae_cm_std: 2.8151
    pitch_aae_deg: 10223.0
    pitch_aae_deg_std: 29.196
    elevator_iaci_deg_s: 487.25
    elevator_iaci_deg_s_std: 0.28655
    elevator_sdci_deg: 0.25204
    elevator_sdci_deg_std: 0.012029
    slew_deg_s: 0.067091
    slew_deg_s_std: 0.020244
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 551.93
    - 552.15
    - 552.56
    - 553.69
    - 553.36
    - 552.02
    - 551.49
    - 550.87
    - 552.77
    - 552.41
    seeds_slew_deg_s:
    - 0.060856
    - 0.08198
    - 0.043841
    - 0.069104
    - 0.043747
    - 0.082316
    - 0.055439
    - 0.10743
    - 0.044107
    - 0.082085
- guidance:
    tf: 1.719
    lookahead: 1.068
  controller:
    beta: 0.001635
    k: 0.01764
    phi: 3.628
  tuning:
    f1_depth_aae_cm: 789.41
    f2_slew_deg_s: 0.0069599
    violation: 0.0
  evaluation:
    depth_aae_cm: 543.16
    depth_aae_cm_std: 1.7531
    depth_sde_cm: 440.59
    depth_sde_cm_std: 0.62464
    depth_mae_cm: 1289.1
    depth_mae_cm_std: 5.4268
    pitch_aae_deg: 50492.0
    pitch_aae_deg_std: 207.29
    elevator_iaci_deg_s: 483.6
    elevator_iaci_deg_s_std: 0.16234
    elevator_sdci_deg: 0.23851
    elevator_sdci_deg_std: 0.008545
    slew_deg_s: 0.089753
    slew_deg_s_std: 0.027387
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 544.95
    - 542.49
    - 540.7
    - 544.48
    - 544.97
    - 542.64
    - 543.0
    - 545.41
    - 539.9
    - 543.09
    seeds_slew_deg_s:
    - 0.086495
    - 0.086527
    - 0.046258
    - 0.090419
    - 0.12333
    - 0.046545
    - 0.13652
    - 0.086885
    - 0.085345
    - 0.10921
- guidance:
    tf: 1.297
    lookahead: 0.8656
  controller:
    beta: 0.002146
    k: 0.01706
    phi: 3.236
  tuning:
    f1_depth_aae_cm: 766.85
    f2_slew_deg_s: 0.010272
    violation: 0.0
  evaluation:
    depth_aae_cm: 535.93
    depth_aae_cm_std: 2.1698
    depth_sde_cm: 433.89
    depth_sde_cm_std: 0.23959
    depth_mae_cm: 1294.8
    depth_mae_cm_std: 7.4756
    pitch_aae_deg: 102380.0
    pitch_aae_deg_std: 504.97
    elevator_iaci_deg_s: 481.36
    elevator_iaci_deg_s_std: 0.75038
    elevator_sdci_deg: 0.29212
    elevator_sdci_deg_std: 0.032886
    slew_deg_s: 0.063562
    slew_deg_s_std: 0.029341
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 535.22
    - 536.37
    - 539.52
    - 535.7
    - 535.15
    - 538.82
    - 532.55
    - 536.77
    - 532.49
    - 536.68
    seeds_slew_deg_s:
    - 0.048907
    - 0.048975
    - 0.048756
    - 0.048923
    - 0.048876
    - 0.11751
    - 0.04902
    - 0.12669
    - 0.048965
    - 0.048998
- guidance:
    tf: 1.801
    lookahead: 1.065
  controller:
    beta: 0.003491
    k: 0.01753
    phi: 12.06
  tuning:
    f1_depth_aae_cm: 734.88
    f2_slew_deg_s: 0.019144
    violation: 0.0
  evaluation:
    depth_aae_cm: 506.45
    depth_aae_cm_std: 0.89384
    depth_sde_cm: 414.93
    depth_sde_cm_std: 0.41287
    depth_mae_cm: 1198.7
    depth_mae_cm_std: 3.3175
    pitch_aae_deg: 40904.0
    pitch_aae_deg_std: 76.36
    elevator_iaci_deg_s: 477.93
    elevator_iaci_deg_s_std: 0.27214
    elevator_sdci_deg: 0.27806
    elevator_sdci_deg_std: 0.013959
    slew_deg_s: 0.10232
    slew_deg_s_std: 0.015398
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 505.8
    - 506.74
    - 505.12
    - 507.08
    - 508.29
    - 505.81
    - 506.93
    - 506.73
    - 505.37
    - 506.62
    seeds_slew_deg_s:
    - 0.097334
    - 0.093648
    - 0.078709
    - 0.11429
    - 0.088738
    - 0.10591
    - 0.10644
    - 0.13349
    - 0.088464
    - 0.11618
- guidance:
    tf: 1.327
    lookahead: 1.065
  controller:
    beta: 0.003491
    k: 0.01753
    phi: 8.85
  tuning:
    f1_depth_aae_cm: 712.73
    f2_slew_deg_s: 0.02177
    violation: 0.0
  evaluation:
    depth_aae_cm: 513.36
    depth_aae_cm_std: 1.1852
    depth_sde_cm: 411.08
    depth_sde_cm_std: 0.15634
    depth_mae_cm: 1264.1
    depth_mae_cm_std: 9.2456
    pitch_aae_deg: 73551.0
    pitch_aae_deg_std: 192.13
    elevator_iaci_deg_s: 473.43
    elevator_iaci_deg_s_std: 0.46593
    elevator_sdci_deg: 0.20678
    elevator_sdci_deg_std: 0.030588
    slew_deg_s: 0.085763
    slew_deg_s_std: 0.034904
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 513.64
    - 514.89
    - 513.49
    - 515.01
    - 512.06
    - 513.97
    - 512.3
    - 511.09
    - 513.13
    - 514.06
    seeds_slew_deg_s:
    - 0.055136
    - 0.052186
    - 0.060479
    - 0.11186
    - 0.054949
    - 0.072591
    - 0.13253
    - 0.14552
    - 0.055236
    - 0.11713
- guidance:
    tf: 1.327
    lookahead: 2.395
  controller:
    beta: 0.005867
    k: 0.01753
    phi: 6.805
  tuning:
    f1_depth_aae_cm: 674.97
    f2_slew_deg_s: 0.030791
    violation: 0.0
  evaluation:
    depth_aae_cm: 501.48
    depth_aae_cm_std: 3.4647
    depth_sde_cm: 393.29
    depth_sde_cm_std: 0.56669
    depth_mae_cm: 1250.3
    depth_mae_cm_std: 16.617
    pitch_aae_deg: 35681.0
    pitch_aae_deg_std: 356.92
    elevator_iaci_deg_s: 468.7
    elevator_iaci_deg_s_std: 0.6121
    elevator_sdci_deg: 0.23204
    elevator_sdci_deg_std: 0.033908
    slew_deg_s: 0.0731
    slew_deg_s_std: 0.029549
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 500.56
    - 498.65
    - 498.48
    - 496.21
    - 505.56
    - 505.08
    - 504.71
    - 504.68
    - 497.12
    - 503.76
    seeds_slew_deg_s:
    - 0.061163
    - 0.11036
    - 0.071872
    - 0.11157
    - 0.021123
    - 0.061928
    - 0.045441
    - 0.049688
    - 0.11001
    - 0.087841
- guidance:
    tf: 1.391
    lookahead: 1.082
  controller:
    beta: 0.00679
    k: 0.01753
    phi: 10.63
  tuning:
    f1_depth_aae_cm: 633.16
    f2_slew_deg_s: 0.039096
    violation: 0.0
  evaluation:
    depth_aae_cm: 457.9
    depth_aae_cm_std: 0.75165
    depth_sde_cm: 365.2
    depth_sde_cm_std: 0.2348
    depth_mae_cm: 1109.9
    depth_mae_cm_std: 3.7393
    pitch_aae_deg: 54069.0
    pitch_aae_deg_std: 118.52
    elevator_iaci_deg_s: 462.47
    elevator_iaci_deg_s_std: 0.34029
    elevator_sdci_deg: 0.31083
    elevator_sdci_deg_std: 0.019183
    slew_deg_s: 0.091276
    slew_deg_s_std: 0.032183
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 456.97
    - 458.11
    - 457.72
    - 458.25
    - 458.07
    - 457.23
    - 458.48
    - 456.72
    - 459.43
    - 458.07
    seeds_slew_deg_s:
    - 0.075229
    - 0.081875
    - 0.031103
    - 0.054077
    - 0.074668
    - 0.12268
    - 0.12794
    - 0.11304
    - 0.097401
    - 0.13474
- guidance:
    tf: 2.081
    lookahead: 0.8517
  controller:
    beta: 0.01169
    k: 0.01445
    phi: 3.318
  tuning:
    f1_depth_aae_cm: 619.77
    f2_slew_deg_s: 0.058504
    violation: 0.0
  evaluation:
    depth_aae_cm: 416.07
    depth_aae_cm_std: 0.59042
    depth_sde_cm: 344.23
    depth_sde_cm_std: 0.16641
    depth_mae_cm: 968.01
    depth_mae_cm_std: 0.73309
    pitch_aae_deg: 27460.0
    pitch_aae_deg_std: 63.222
    elevator_iaci_deg_s: 460.71
    elevator_iaci_deg_s_std: 0.082777
    elevator_sdci_deg: 0.42225
    elevator_sdci_deg_std: 0.0053478
    slew_deg_s: 0.11033
    slew_deg_s_std: 0.010734
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 415.66
    - 415.72
    - 415.02
    - 416.52
    - 415.72
    - 415.78
    - 416.69
    - 417.01
    - 415.88
    - 416.68
    seeds_slew_deg_s:
    - 0.11795
    - 0.10829
    - 0.079468
    - 0.11384
    - 0.11379
    - 0.11105
    - 0.11703
    - 0.11662
    - 0.10965
    - 0.11559
- guidance:
    tf: 2.079
    lookahead: 1.264
  controller:
    beta: 0.01477
    k: 0.01663
    phi: 3.318
  tuning:
    f1_depth_aae_cm: 573.53
    f2_slew_deg_s: 0.066325
    violation: 0.0
  evaluation:
    depth_aae_cm: 384.25
    depth_aae_cm_std: 0.55851
    depth_sde_cm: 319.78
    depth_sde_cm_std: 0.27454
    depth_mae_cm: 895.88
    depth_mae_cm_std: 0.88472
    pitch_aae_deg: 16709.0
    pitch_aae_deg_std: 33.538
    elevator_iaci_deg_s: 455.61
    elevator_iaci_deg_s_std: 0.25573
    elevator_sdci_deg: 0.49918
    elevator_sdci_deg_std: 0.014128
    slew_deg_s: 0.18183
    slew_deg_s_std: 0.018314
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 383.49
    - 384.64
    - 385.06
    - 384.25
    - 383.34
    - 384.42
    - 384.74
    - 384.06
    - 383.7
    - 384.8
    seeds_slew_deg_s:
    - 0.17845
    - 0.16237
    - 0.15529
    - 0.20814
    - 0.1577
    - 0.17898
    - 0.20951
    - 0.19398
    - 0.18927
    - 0.1846
- guidance:
    tf: 2.382
    lookahead: 1.377
  controller:
    beta: 0.02023
    k: 0.01765
    phi: 1.781
  tuning:
    f1_depth_aae_cm: 528.74
    f2_slew_deg_s: 0.081732
    violation: 0.0
  evaluation:
    depth_aae_cm: 352.07
    depth_aae_cm_std: 0.55195
    depth_sde_cm: 293.02
    depth_sde_cm_std: 0.19987
    depth_mae_cm: 806.78
    depth_mae_cm_std: 0.72446
    pitch_aae_deg: 10257.0
    pitch_aae_deg_std: 29.105
    elevator_iaci_deg_s: 449.71
    elevator_iaci_deg_s_std: 0.12758
    elevator_sdci_deg: 0.6107
    elevator_sdci_deg_std: 0.0089215
    slew_deg_s: 0.23236
    slew_deg_s_std: 0.021138
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 352.46
    - 351.63
    - 351.81
    - 351.66
    - 351.53
    - 351.33
    - 352.97
    - 352.96
    - 352.16
    - 352.17
    seeds_slew_deg_s:
    - 0.26333
    - 0.21354
    - 0.21728
    - 0.24064
    - 0.21382
    - 0.25679
    - 0.21673
    - 0.25611
    - 0.20121
    - 0.24415
- guidance:
    tf: 1.532
    lookahead: 0.8762
  controller:
    beta: 0.01631
    k: 0.01706
    phi: 3.397
  tuning:
    f1_depth_aae_cm: 491.75
    f2_slew_deg_s: 0.085286
    violation: 0.0
  evaluation:
    depth_aae_cm: 340.04
    depth_aae_cm_std: 0.50948
    depth_sde_cm: 266.85
    depth_sde_cm_std: 0.27325
    depth_mae_cm: 797.81
    depth_mae_cm_std: 0.95325
    pitch_aae_deg: 33655.0
    pitch_aae_deg_std: 57.526
    elevator_iaci_deg_s: 438.7
    elevator_iaci_deg_s_std: 0.16623
    elevator_sdci_deg: 0.57868
    elevator_sdci_deg_std: 0.0078866
    slew_deg_s: 0.09675
    slew_deg_s_std: 0.016266
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 340.46
    - 340.87
    - 339.75
    - 339.62
    - 339.64
    - 339.43
    - 339.95
    - 339.82
    - 339.88
    - 340.97
    seeds_slew_deg_s:
    - 0.11162
    - 0.084657
    - 0.071833
    - 0.096884
    - 0.085639
    - 0.082471
    - 0.085099
    - 0.12025
    - 0.11222
    - 0.11682
- guidance:
    tf: 1.8
    lookahead: 1.068
  controller:
    beta: 0.0226
    k: 0.02095
    phi: 8.684
  tuning:
    f1_depth_aae_cm: 438.82
    f2_slew_deg_s: 0.18138
    violation: 0.0
  evaluation:
    depth_aae_cm: 286.44
    depth_aae_cm_std: 0.41517
    depth_sde_cm: 230.38
    depth_sde_cm_std: 0.12782
    depth_mae_cm: 672.18
    depth_mae_cm_std: 0.6364
    pitch_aae_deg: 16099.0
    pitch_aae_deg_std: 25.696
    elevator_iaci_deg_s: 432.93
    elevator_iaci_deg_s_std: 0.12307
    elevator_sdci_deg: 0.77628
    elevator_sdci_deg_std: 0.0086668
    slew_deg_s: 0.22194
    slew_deg_s_std: 0.020494
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 286.3
    - 286.95
    - 285.84
    - 286.5
    - 286.46
    - 286.82
    - 285.91
    - 287.18
    - 286.35
    - 286.12
    seeds_slew_deg_s:
    - 0.21299
    - 0.21895
    - 0.18488
    - 0.22753
    - 0.21064
    - 0.21543
    - 0.24691
    - 0.26384
    - 0.21077
    - 0.22751
- guidance:
    tf: 3.575
    lookahead: 1.069
  controller:
    beta: 0.02032
    k: 0.04314
    phi: 3.616
  tuning:
    f1_depth_aae_cm: 370.67
    f2_slew_deg_s: 0.23724
    violation: 0.0
  evaluation:
    depth_aae_cm: 239.09
    depth_aae_cm_std: 0.94997
    depth_sde_cm: 201.27
    depth_sde_cm_std: 0.80709
    depth_mae_cm: 630.7
    depth_mae_cm_std: 3.9633
    pitch_aae_deg: 2747.6
    pitch_aae_deg_std: 14.62
    elevator_iaci_deg_s: 431.23
    elevator_iaci_deg_s_std: 0.34592
    elevator_sdci_deg: 1.2156
    elevator_sdci_deg_std: 0.0096836
    slew_deg_s: 0.41307
    slew_deg_s_std: 0.052699
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 238.51
    - 240.5
    - 240.26
    - 238.09
    - 238.51
    - 239.02
    - 237.6
    - 240.25
    - 239.55
    - 238.65
    seeds_slew_deg_s:
    - 0.38664
    - 0.39538
    - 0.37004
    - 0.38957
    - 0.36061
    - 0.41896
    - 0.47801
    - 0.50729
    - 0.34701
    - 0.47719
- guidance:
    tf: 3.575
    lookahead: 1.069
  controller:
    beta: 0.02232
    k: 0.04314
    phi: 3.423
  tuning:
    f1_depth_aae_cm: 356.63
    f2_slew_deg_s: 0.25157
    violation: 0.0
  evaluation:
    depth_aae_cm: 232.28
    depth_aae_cm_std: 0.70927
    depth_sde_cm: 195.02
    depth_sde_cm_std: 0.60878
    depth_mae_cm: 612.76
    depth_mae_cm_std: 3.1131
    pitch_aae_deg: 2605.9
    pitch_aae_deg_std: 9.0414
    elevator_iaci_deg_s: 429.45
    elevator_iaci_deg_s_std: 0.28208
    elevator_sdci_deg: 1.2465
    elevator_sdci_deg_std: 0.0088711
    slew_deg_s: 0.41753
    slew_deg_s_std: 0.043712
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 231.64
    - 233.67
    - 232.86
    - 231.51
    - 231.51
    - 231.84
    - 232.47
    - 233.12
    - 232.34
    - 231.82
    seeds_slew_deg_s:
    - 0.42507
    - 0.40829
    - 0.38453
    - 0.43746
    - 0.38539
    - 0.39421
    - 0.40298
    - 0.51404
    - 0.35552
    - 0.46784
- guidance:
    tf: 15.25
    lookahead: 2.634
  controller:
    beta: 0.1543
    k: 0.05077
    phi: 0.673
  tuning:
    f1_depth_aae_cm: 242.26
    f2_slew_deg_s: 3.5302
    violation: 0.0
  evaluation:
    depth_aae_cm: 124.41
    depth_aae_cm_std: 7.2249
    depth_sde_cm: 103.5
    depth_sde_cm_std: 5.1904
    depth_mae_cm: 313.57
    depth_mae_cm_std: 14.274
    pitch_aae_deg: 64.441
    pitch_aae_deg_std: 3.8075
    elevator_iaci_deg_s: 419.89
    elevator_iaci_deg_s_std: 0.97579
    elevator_sdci_deg: 1.6193
    elevator_sdci_deg_std: 0.034852
    slew_deg_s: 4.3845
    slew_deg_s_std: 0.23088
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 123.67
    - 115.33
    - 122.48
    - 126.41
    - 129.94
    - 128.88
    - 107.66
    - 129.73
    - 132.17
    - 127.82
    seeds_slew_deg_s:
    - 4.251
    - 4.709
    - 4.2412
    - 4.2762
    - 4.0182
    - 4.614
    - 4.7132
    - 4.5492
    - 4.1598
    - 4.3128
- guidance:
    tf: 2.395
    lookahead: 0.5978
  controller:
    beta: 0.8662
    k: 0.02083
    phi: 0.01663
  tuning:
    f1_depth_aae_cm: 19.926
    f2_slew_deg_s: 6.9559
    violation: 0.0
  evaluation:
    depth_aae_cm: 21.58
    depth_aae_cm_std: 0.77645
    depth_sde_cm: 22.85
    depth_sde_cm_std: 0.72971
    depth_mae_cm: 62.302
    depth_mae_cm_std: 3.4825
    pitch_aae_deg: 941.95
    pitch_aae_deg_std: 28.091
    elevator_iaci_deg_s: 578.07
    elevator_iaci_deg_s_std: 5.4036
    elevator_sdci_deg: 8.8244
    elevator_sdci_deg_std: 0.056201
    slew_deg_s: 6.6653
    slew_deg_s_std: 0.28081
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 21.259
    - 21.709
    - 22.203
    - 21.622
    - 22.718
    - 21.7
    - 20.761
    - 22.535
    - 19.983
    - 21.306
    seeds_slew_deg_s:
    - 7.1042
    - 6.8031
    - 6.3013
    - 7.0477
    - 6.1999
    - 6.7784
    - 6.5403
    - 6.7718
    - 6.6441
    - 6.462
- guidance:
    tf: 2.618
    lookahead: 0.9699
  controller:
    beta: 0.7724
    k: 0.01441
    phi: 3.244
  tuning:
    f1_depth_aae_cm: 14.798
    f2_slew_deg_s: 7.8274
    violation: 0.0
  evaluation:
    depth_aae_cm: 13.734
    depth_aae_cm_std: 0.86548
    depth_sde_cm: 16.585
    depth_sde_cm_std: 1.142
    depth_mae_cm: 37.772
    depth_mae_cm_std: 4.7353
    pitch_aae_deg: 249.33
    pitch_aae_deg_std: 21.322
    elevator_iaci_deg_s: 474.79
    elevator_iaci_deg_s_std: 7.4666
    elevator_sdci_deg: 7.3077
    elevator_sdci_deg_std: 0.07997
    slew_deg_s: 7.5083
    slew_deg_s_std: 0.61331
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 14.307
    - 14.929
    - 12.791
    - 14.599
    - 14.526
    - 12.404
    - 13.819
    - 12.434
    - 13.783
    - 13.742
    seeds_slew_deg_s:
    - 7.2428
    - 6.5207
    - 8.1214
    - 7.0166
    - 7.5726
    - 8.409
    - 8.2124
    - 8.0032
    - 7.0615
    - 6.9231
- guidance:
    tf: 3.619
    lookahead: 1.003
  controller:
    beta: 0.891
    k: 0.3227
    phi: 0.98
  tuning:
    f1_depth_aae_cm: 13.631
    f2_slew_deg_s: 9.9013
    violation: 0.0
  evaluation:
    depth_aae_cm: 13.605
    depth_aae_cm_std: 1.2778
    depth_sde_cm: 15.73
    depth_sde_cm_std: 1.546
    depth_mae_cm: 36.237
    depth_mae_cm_std: 5.1487
    pitch_aae_deg: 17.503
    pitch_aae_deg_std: 1.2917
    elevator_iaci_deg_s: 548.65
    elevator_iaci_deg_s_std: 8.9241
    elevator_sdci_deg: 8.3412
    elevator_sdci_deg_std: 0.16062
    slew_deg_s: 9.7453
    slew_deg_s_std: 0.55459
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 13.185
    - 14.77
    - 11.62
    - 12.563
    - 13.112
    - 14.587
    - 13.805
    - 14.338
    - 15.987
    - 12.085
    seeds_slew_deg_s:
    - 10.142
    - 10.749
    - 9.3905
    - 9.9035
    - 9.8586
    - 9.1362
    - 8.7547
    - 10.227
    - 9.3788
    - 9.9129
- guidance:
    tf: 5.105
    lookahead: 2.145
  controller:
    beta: 0.1513
    k: 0.3362
    phi: 1.218
  tuning:
    f1_depth_aae_cm: 10.567
    f2_slew_deg_s: 10.92
    violation: 0.0
  evaluation:
    depth_aae_cm: 11.103
    depth_aae_cm_std: 0.29363
    depth_sde_cm: 12.718
    depth_sde_cm_std: 0.34682
    depth_mae_cm: 30.053
    depth_mae_cm_std: 1.0309
    pitch_aae_deg: 12.678
    pitch_aae_deg_std: 0.13796
    elevator_iaci_deg_s: 410.99
    elevator_iaci_deg_s_std: 2.7153
    elevator_sdci_deg: 4.3081
    elevator_sdci_deg_std: 0.044037
    slew_deg_s: 10.789
    slew_deg_s_std: 0.3485
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 11.216
    - 11.245
    - 11.193
    - 10.703
    - 10.434
    - 11.237
    - 11.278
    - 11.311
    - 10.985
    - 11.431
    seeds_slew_deg_s:
    - 11.06
    - 11.42
    - 10.305
    - 10.753
    - 10.703
    - 11.147
    - 10.963
    - 10.706
    - 10.249
    - 10.583
- guidance:
    tf: 3.619
    lookahead: 1.003
  controller:
    beta: 0.891
    k: 0.3227
    phi: 1.494
  tuning:
    f1_depth_aae_cm: 9.0326
    f2_slew_deg_s: 11.607
    violation: 0.0
  evaluation:
    depth_aae_cm: 8.4053
    depth_aae_cm_std: 0.7205
    depth_sde_cm: 9.6513
    depth_sde_cm_std: 0.91697
    depth_mae_cm: 26.541
    depth_mae_cm_std: 2.4447
    pitch_aae_deg: 16.518
    pitch_aae_deg_std: 0.86886
    elevator_iaci_deg_s: 493.08
    elevator_iaci_deg_s_std: 6.9331
    elevator_sdci_deg: 7.403
    elevator_sdci_deg_std: 0.083512
    slew_deg_s: 10.562
    slew_deg_s_std: 0.56353
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 8.4141
    - 8.5943
    - 8.3367
    - 8.2448
    - 7.6328
    - 8.1134
    - 10.425
    - 8.0869
    - 7.9064
    - 8.2981
    seeds_slew_deg_s:
    - 10.4
    - 10.442
    - 10.478
    - 10.797
    - 10.127
    - 11.059
    - 9.6653
    - 11.831
    - 10.114
    - 10.71
- guidance:
    tf: 5.294
    lookahead: 11.72
  controller:
    beta: 0.1513
    k: 0.5377
    phi: 1.173
  tuning:
    f1_depth_aae_cm: 7.0233
    f2_slew_deg_s: 13.02
    violation: 0.0
  evaluation:
    depth_aae_cm: 6.9068
    depth_aae_cm_std: 0.43072
    depth_sde_cm: 7.9665
    depth_sde_cm_std: 0.5192
    depth_mae_cm: 16.99
    depth_mae_cm_std: 2.4327
    pitch_aae_deg: 7.3648
    pitch_aae_deg_std: 0.12677
    elevator_iaci_deg_s: 404.88
    elevator_iaci_deg_s_std: 4.5196
    elevator_sdci_deg: 3.0576
    elevator_sdci_deg_std: 0.11349
    slew_deg_s: 13.059
    slew_deg_s_std: 0.58621
    ok: 10
    converges: 9
    seeds_depth_aae_cm:
    - 6.5606
    - 6.5476
    - 6.5944
    - 7.3237
    - 6.5202
    - 7.7049
    - 7.4915
    - 6.5293
    - 7.0768
    - 6.719
    seeds_slew_deg_s:
    - 12.853
    - 14.458
    - 12.553
    - 13.138
    - 12.825
    - 13.601
    - 13.155
    - 13.128
    - 12.293
    - 12.583
- guidance:
    tf: 5.531
    lookahead: 9.002
  controller:
    beta: 0.1531
    k: 0.1877
    phi: 0.2932
  tuning:
    f1_depth_aae_cm: 4.395
    f2_slew_deg_s: 14.116
    violation: 0.0
  evaluation:
    depth_aae_cm: 3.1577
    depth_aae_cm_std: 0.43284
    depth_sde_cm: 3.7305
    depth_sde_cm_std: 0.46982
    depth_mae_cm: 9.7248
    depth_mae_cm_std: 1.1715
    pitch_aae_deg: 5.2627
    pitch_aae_deg_std: 0.092905
    elevator_iaci_deg_s: 403.86
    elevator_iaci_deg_s_std: 2.0719
    elevator_sdci_deg: 2.8759
    elevator_sdci_deg_std: 0.093754
    slew_deg_s: 14.927
    slew_deg_s_std: 0.56491
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 2.7189
    - 2.753
    - 2.6996
    - 3.6043
    - 2.5091
    - 3.8199
    - 3.1994
    - 3.4698
    - 3.2772
    - 3.5256
    seeds_slew_deg_s:
    - 15.056
    - 16.231
    - 14.522
    - 14.406
    - 14.754
    - 15.279
    - 15.096
    - 15.206
    - 14.096
    - 14.628
- guidance:
    tf: 7.006
    lookahead: 5.967
  controller:
    beta: 0.2042
    k: 0.6065
    phi: 0.9763
  tuning:
    f1_depth_aae_cm: 3.4798
    f2_slew_deg_s: 14.81
    violation: 0.0
  evaluation:
    depth_aae_cm: 2.8236
    depth_aae_cm_std: 0.20169
    depth_sde_cm: 3.5658
    depth_sde_cm_std: 0.13496
    depth_mae_cm: 10.723
    depth_mae_cm_std: 0.59016
    pitch_aae_deg: 5.2635
    pitch_aae_deg_std: 0.037621
    elevator_iaci_deg_s: 404.46
    elevator_iaci_deg_s_std: 1.6429
    elevator_sdci_deg: 2.6702
    elevator_sdci_deg_std: 0.09878
    slew_deg_s: 14.911
    slew_deg_s_std: 0.5285
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 2.5609
    - 2.9717
    - 2.8717
    - 3.1162
    - 2.7641
    - 2.4758
    - 2.8959
    - 2.6366
    - 3.0703
    - 2.8729
    seeds_slew_deg_s:
    - 15.112
    - 16.089
    - 14.507
    - 14.776
    - 14.99
    - 15.221
    - 15.037
    - 14.815
    - 13.918
    - 14.645
- guidance:
    tf: 5.584
    lookahead: 9.156
  controller:
    beta: 0.2344
    k: 0.2049
    phi: 0.2866
  tuning:
    f1_depth_aae_cm: 2.7315
    f2_slew_deg_s: 15.852
    violation: 0.0
  evaluation:
    depth_aae_cm: 2.2712
    depth_aae_cm_std: 0.31829
    depth_sde_cm: 2.8555
    depth_sde_cm_std: 0.31032
    depth_mae_cm: 8.5959
    depth_mae_cm_std: 0.82377
    pitch_aae_deg: 4.5969
    pitch_aae_deg_std: 0.053269
    elevator_iaci_deg_s: 403.95
    elevator_iaci_deg_s_std: 1.0138
    elevator_sdci_deg: 2.9335
    elevator_sdci_deg_std: 0.14127
    slew_deg_s: 16.221
    slew_deg_s_std: 0.60014
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 2.2071
    - 2.554
    - 2.4672
    - 2.6077
    - 1.5864
    - 2.3304
    - 2.5857
    - 2.329
    - 1.8239
    - 2.2206
    seeds_slew_deg_s:
    - 16.313
    - 17.719
    - 15.847
    - 15.968
    - 16.0
    - 16.538
    - 16.362
    - 16.282
    - 15.292
    - 15.889
- guidance:
    tf: 5.111
    lookahead: 14.18
  controller:
    beta: 0.3016
    k: 0.3668
    phi: 0.5826
  tuning:
    f1_depth_aae_cm: 2.6517
    f2_slew_deg_s: 16.621
    violation: 0.0
  evaluation:
    depth_aae_cm: 2.294
    depth_aae_cm_std: 0.39223
    depth_sde_cm: 2.9468
    depth_sde_cm_std: 0.38605
    depth_mae_cm: 8.9793
    depth_mae_cm_std: 1.3327
    pitch_aae_deg: 5.1696
    pitch_aae_deg_std: 0.061476
    elevator_iaci_deg_s: 404.34
    elevator_iaci_deg_s_std: 1.0626
    elevator_sdci_deg: 3.0395
    elevator_sdci_deg_std: 0.12621
    slew_deg_s: 16.847
    slew_deg_s_std: 0.48595
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 2.0382
    - 3.0817
    - 2.5431
    - 2.7448
    - 1.8298
    - 2.2626
    - 1.8819
    - 2.0759
    - 1.969
    - 2.5127
    seeds_slew_deg_s:
    - 16.949
    - 17.978
    - 16.298
    - 16.821
    - 16.736
    - 17.143
    - 16.891
    - 17.022
    - 16.12
    - 16.517
- guidance:
    tf: 7.163
    lookahead: 6.495
  controller:
    beta: 0.1847
    k: 0.5811
    phi: 0.6676
  tuning:
    f1_depth_aae_cm: 2.3439
    f2_slew_deg_s: 17.668
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.7352
    depth_aae_cm_std: 0.10428
    depth_sde_cm: 2.3348
    depth_sde_cm_std: 0.11833
    depth_mae_cm: 7.4578
    depth_mae_cm_std: 0.64594
    pitch_aae_deg: 3.7833
    pitch_aae_deg_std: 0.044288
    elevator_iaci_deg_s: 407.06
    elevator_iaci_deg_s_std: 2.2959
    elevator_sdci_deg: 3.0583
    elevator_sdci_deg_std: 0.14125
    slew_deg_s: 17.77
    slew_deg_s_std: 0.7303
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.7568
    - 1.5972
    - 1.5862
    - 1.906
    - 1.6285
    - 1.7384
    - 1.7207
    - 1.8638
    - 1.7217
    - 1.8329
    seeds_slew_deg_s:
    - 17.628
    - 19.649
    - 17.642
    - 17.437
    - 18.159
    - 17.897
    - 17.834
    - 17.532
    - 16.711
    - 17.216
- guidance:
    tf: 7.006
    lookahead: 6.495
  controller:
    beta: 0.2289
    k: 0.6065
    phi: 0.6676
  tuning:
    f1_depth_aae_cm: 2.1923
    f2_slew_deg_s: 17.882
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.6137
    depth_aae_cm_std: 0.10389
    depth_sde_cm: 2.1745
    depth_sde_cm_std: 0.12405
    depth_mae_cm: 6.9815
    depth_mae_cm_std: 0.4423
    pitch_aae_deg: 3.635
    pitch_aae_deg_std: 0.04521
    elevator_iaci_deg_s: 406.28
    elevator_iaci_deg_s_std: 1.9771
    elevator_sdci_deg: 3.1072
    elevator_sdci_deg_std: 0.12142
    slew_deg_s: 18.008
    slew_deg_s_std: 0.64481
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.6345
    - 1.4309
    - 1.5229
    - 1.7413
    - 1.5133
    - 1.6221
    - 1.5858
    - 1.7967
    - 1.6045
    - 1.685
    seeds_slew_deg_s:
    - 17.991
    - 19.635
    - 17.841
    - 17.723
    - 18.316
    - 18.195
    - 18.047
    - 17.759
    - 17.0
    - 17.571
- guidance:
    tf: 5.759
    lookahead: 10.43
  controller:
    beta: 0.3407
    k: 0.1876
    phi: 0.2354
  tuning:
    f1_depth_aae_cm: 2.1296
    f2_slew_deg_s: 18.809
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.6663
    depth_aae_cm_std: 0.086019
    depth_sde_cm: 2.2961
    depth_sde_cm_std: 0.18019
    depth_mae_cm: 7.6854
    depth_mae_cm_std: 1.1253
    pitch_aae_deg: 4.1186
    pitch_aae_deg_std: 0.049061
    elevator_iaci_deg_s: 404.93
    elevator_iaci_deg_s_std: 1.1376
    elevator_sdci_deg: 3.3416
    elevator_sdci_deg_std: 0.088519
    slew_deg_s: 19.038
    slew_deg_s_std: 0.48816
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.6361
    - 1.5437
    - 1.6244
    - 1.7486
    - 1.5983
    - 1.7027
    - 1.5538
    - 1.8197
    - 1.7502
    - 1.6855
    seeds_slew_deg_s:
    - 19.218
    - 20.115
    - 18.601
    - 18.835
    - 18.905
    - 19.419
    - 19.312
    - 19.014
    - 18.26
    - 18.7
- guidance:
    tf: 5.738
    lookahead: 18.9
  controller:
    beta: 0.1733
    k: 0.1684
    phi: 0.07075
  tuning:
    f1_depth_aae_cm: 1.8065
    f2_slew_deg_s: 21.193
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.3775
    depth_aae_cm_std: 0.16233
    depth_sde_cm: 1.7964
    depth_sde_cm_std: 0.27616
    depth_mae_cm: 5.4256
    depth_mae_cm_std: 1.7623
    pitch_aae_deg: 1.921
    pitch_aae_deg_std: 0.12805
    elevator_iaci_deg_s: 403.68
    elevator_iaci_deg_s_std: 1.6032
    elevator_sdci_deg: 4.312
    elevator_sdci_deg_std: 0.07454
    slew_deg_s: 23.02
    slew_deg_s_std: 0.75573
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.3962
    - 1.5653
    - 1.6119
    - 1.2475
    - 1.522
    - 1.4891
    - 1.0666
    - 1.2408
    - 1.3299
    - 1.3062
    seeds_slew_deg_s:
    - 22.865
    - 24.229
    - 22.098
    - 22.324
    - 21.902
    - 23.815
    - 23.909
    - 22.917
    - 22.755
    - 23.39
- guidance:
    tf: 5.738
    lookahead: 18.9
  controller:
    beta: 0.1733
    k: 0.1684
    phi: 0.06563
  tuning:
    f1_depth_aae_cm: 1.8014
    f2_slew_deg_s: 21.491
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.3957
    depth_aae_cm_std: 0.15382
    depth_sde_cm: 1.8181
    depth_sde_cm_std: 0.27116
    depth_mae_cm: 5.4234
    depth_mae_cm_std: 1.7573
    pitch_aae_deg: 1.8472
    pitch_aae_deg_std: 0.12944
    elevator_iaci_deg_s: 403.68
    elevator_iaci_deg_s_std: 1.5586
    elevator_sdci_deg: 4.3998
    elevator_sdci_deg_std: 0.076227
    slew_deg_s: 23.265
    slew_deg_s_std: 0.7972
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.4229
    - 1.5522
    - 1.6474
    - 1.2345
    - 1.5053
    - 1.4939
    - 1.1052
    - 1.2821
    - 1.3536
    - 1.3595
    seeds_slew_deg_s:
    - 23.097
    - 24.622
    - 22.207
    - 22.601
    - 22.108
    - 24.036
    - 24.162
    - 23.166
    - 23.03
    - 23.616
- guidance:
    tf: 5.3
    lookahead: 14.18
  controller:
    beta: 0.3016
    k: 0.5376
    phi: 0.4014
  tuning:
    f1_depth_aae_cm: 1.3653
    f2_slew_deg_s: 22.079
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.94328
    depth_aae_cm_std: 0.067546
    depth_sde_cm: 1.2843
    depth_sde_cm_std: 0.092074
    depth_mae_cm: 4.2157
    depth_mae_cm_std: 0.5451
    pitch_aae_deg: 2.4932
    pitch_aae_deg_std: 0.042373
    elevator_iaci_deg_s: 412.03
    elevator_iaci_deg_s_std: 3.101
    elevator_sdci_deg: 3.8897
    elevator_sdci_deg_std: 0.14356
    slew_deg_s: 22.176
    slew_deg_s_std: 0.72432
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.87211
    - 0.82362
    - 0.87626
    - 1.0667
    - 0.97218
    - 0.98733
    - 0.95945
    - 1.0008
    - 0.93009
    - 0.9442
    seeds_slew_deg_s:
    - 22.165
    - 24.043
    - 22.028
    - 21.864
    - 22.375
    - 22.479
    - 22.241
    - 21.763
    - 21.143
    - 21.655
- guidance:
    tf: 5.784
    lookahead: 9.166
  controller:
    beta: 0.2679
    k: 0.3843
    phi: 0.2339
  tuning:
    f1_depth_aae_cm: 1.1373
    f2_slew_deg_s: 24.437
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.92556
    depth_aae_cm_std: 0.063934
    depth_sde_cm: 1.2073
    depth_sde_cm_std: 0.09631
    depth_mae_cm: 3.6089
    depth_mae_cm_std: 0.74997
    pitch_aae_deg: 2.0002
    pitch_aae_deg_std: 0.049703
    elevator_iaci_deg_s: 420.67
    elevator_iaci_deg_s_std: 4.5719
    elevator_sdci_deg: 4.2964
    elevator_sdci_deg_std: 0.182
    slew_deg_s: 24.147
    slew_deg_s_std: 0.80113
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.869
    - 0.92956
    - 0.84047
    - 0.98578
    - 1.0255
    - 0.8885
    - 1.0242
    - 0.85143
    - 0.91169
    - 0.92946
    seeds_slew_deg_s:
    - 23.97
    - 26.205
    - 24.18
    - 24.047
    - 24.243
    - 24.289
    - 24.238
    - 23.894
    - 22.85
    - 23.55
- guidance:
    tf: 5.982
    lookahead: 12.45
  controller:
    beta: 0.4115
    k: 0.3886
    phi: 0.2091
  tuning:
    f1_depth_aae_cm: 1.1299
    f2_slew_deg_s: 26.628
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.91851
    depth_aae_cm_std: 0.046637
    depth_sde_cm: 1.2094
    depth_sde_cm_std: 0.077791
    depth_mae_cm: 3.655
    depth_mae_cm_std: 0.63971
    pitch_aae_deg: 1.7717
    pitch_aae_deg_std: 0.040523
    elevator_iaci_deg_s: 422.74
    elevator_iaci_deg_s_std: 4.3559
    elevator_sdci_deg: 4.7489
    elevator_sdci_deg_std: 0.14037
    slew_deg_s: 26.234
    slew_deg_s_std: 0.67192
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.83626
    - 0.90031
    - 0.89427
    - 0.95449
    - 0.90075
    - 0.95544
    - 0.99094
    - 0.86593
    - 0.97374
    - 0.91301
    seeds_slew_deg_s:
    - 26.191
    - 27.954
    - 26.163
    - 26.118
    - 26.582
    - 26.399
    - 25.839
    - 26.059
    - 25.22
    - 25.817
- guidance:
    tf: 5.537
    lookahead: 12.45
  controller:
    beta: 0.4115
    k: 0.4678
    phi: 0.2091
  tuning:
    f1_depth_aae_cm: 0.99036
    f2_slew_deg_s: 28.664
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.94924
    depth_aae_cm_std: 0.078698
    depth_sde_cm: 1.2524
    depth_sde_cm_std: 0.13457
    depth_mae_cm: 4.0713
    depth_mae_cm_std: 1.0943
    pitch_aae_deg: 1.4395
    pitch_aae_deg_std: 0.050689
    elevator_iaci_deg_s: 433.64
    elevator_iaci_deg_s_std: 4.9042
    elevator_sdci_deg: 5.1327
    elevator_sdci_deg_std: 0.15174
    slew_deg_s: 27.745
    slew_deg_s_std: 0.62108
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.84694
    - 1.0018
    - 0.98993
    - 0.93955
    - 1.0535
    - 0.89576
    - 1.0857
    - 0.83516
    - 0.92825
    - 0.91565
    seeds_slew_deg_s:
    - 27.485
    - 29.39
    - 27.724
    - 27.926
    - 27.534
    - 27.952
    - 27.312
    - 27.711
    - 26.894
    - 27.522
- guidance:
    tf: 5.197
    lookahead: 14.33
  controller:
    beta: 0.3846
    k: 0.5376
    phi: 0.2208
  tuning:
    f1_depth_aae_cm: 0.98356
    f2_slew_deg_s: 29.394
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.0085
    depth_aae_cm_std: 0.12564
    depth_sde_cm: 1.3453
    depth_sde_cm_std: 0.18622
    depth_mae_cm: 4.5046
    depth_mae_cm_std: 1.2891
    pitch_aae_deg: 1.3037
    pitch_aae_deg_std: 0.063733
    elevator_iaci_deg_s: 441.16
    elevator_iaci_deg_s_std: 5.8932
    elevator_sdci_deg: 5.3175
    elevator_sdci_deg_std: 0.16602
    slew_deg_s: 28.378
    slew_deg_s_std: 0.68929
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.88373
    - 1.1175
    - 1.0692
    - 0.97179
    - 1.2167
    - 0.87645
    - 1.149
    - 0.82265
    - 0.91986
    - 1.0577
    seeds_slew_deg_s:
    - 28.244
    - 30.136
    - 28.71
    - 28.505
    - 27.951
    - 28.622
    - 28.039
    - 28.224
    - 27.405
    - 27.946
paper:
  tuning:
    f1_depth_aae_cm: 53.13
    f2_slew_deg_s: 4.9158
    violation: 10.256
  evaluation:
    depth_aae_cm: 43.952
    depth_aae_cm_std: 0.23225
    depth_sde_cm: 42.292
    depth_sde_cm_std: 0.3624
    depth_mae_cm: 119.57
    depth_mae_cm_std: 0.74807
    pitch_aae_deg: 40.902
    pitch_aae_deg_std: 0.11519
    elevator_iaci_deg_s: 401.32
    elevator_iaci_deg_s_std: 0.27215
    elevator_sdci_deg: 2.0188
    elevator_sdci_deg_std: 0.019765
    slew_deg_s: 4.9397
    slew_deg_s_std: 0.18229
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 43.576
    - 43.94
    - 44.117
    - 43.976
    - 44.324
    - 43.859
    - 43.788
    - 44.34
    - 43.818
    - 43.785
    seeds_slew_deg_s:
    - 4.9553
    - 5.4284
    - 4.7722
    - 4.8103
    - 4.841
    - 5.0753
    - 4.8815
    - 4.9295
    - 4.8779
    - 4.8256
restarts:
- seed: 0
  sims: 1600
  hypervolume: 0.0
  front:
  - - 1036.4
    - 0.0017173
  - - 999.78
    - 0.0020747
  - - 935.07
    - 0.002511
  - - 932.48
    - 0.0026143
  - - 849.07
    - 0.0026957
  - - 714.18
    - 0.081527
  - - 686.59
    - 0.084392
  - - 603.76
    - 0.13213
  - - 600.57
    - 0.176
  - - 539.57
    - 0.1912
  - - 456.79
    - 0.48125
  - - 396.27
    - 0.70918
  - - 369.25
    - 3.7396
  - - 296.87
    - 3.799
  - - 296.12
    - 5.7204
  - - 272.67
    - 5.8777
  - - 236.69
    - 7.4025
  - - 136.46
    - 7.5073
  - - 123.24
    - 8.7901
  - - 117.14
    - 9.1242
  - - 14.55
    - 10.229
  - - 10.572
    - 10.919
  - - 9.3708
    - 11.755
  - - 7.0203
    - 13.018
  - - 4.6578
    - 14.382
  - - 4.0359
    - 15.728
  - - 2.6666
    - 16.615
  - - 2.2708
    - 18.279
  - - 2.1293
    - 18.809
  - - 1.3577
    - 22.075
  - - 1.1375
    - 24.435
  - - 0.98365
    - 29.391
- seed: 1
  sims: 1600
  hypervolume: 0.0
  front:
  - - 887.96
    - 0.001649
  - - 851.94
    - 0.0020285
  - - 817.47
    - 0.004444
  - - 769.6
    - 0.036278
  - - 766.76
    - 0.036414
  - - 729.7
    - 0.037354
  - - 706.05
    - 0.047401
  - - 692.85
    - 0.050876
  - - 619.64
    - 0.058517
  - - 573.56
    - 0.066297
  - - 552.97
    - 0.086961
  - - 528.75
    - 0.087487
  - - 486.01
    - 0.18768
  - - 442.88
    - 0.19129
  - - 389.7
    - 0.26344
  - - 386.49
    - 0.26556
  - - 321.66
    - 5.6123
  - - 19.925
    - 6.953
  - - 14.764
    - 7.8179
  - - 13.865
    - 10.849
  - - 12.817
    - 12.667
  - - 4.3935
    - 14.122
  - - 3.48
    - 14.81
  - - 2.731
    - 15.853
  - - 2.3435
    - 17.669
  - - 2.1923
    - 17.881
  - - 1.8064
    - 21.194
  - - 1.8012
    - 21.493
  - - 1.5676
    - 23.017
  - - 1.3605
    - 24.127
  - - 1.1299
    - 26.627
  - - 0.99043
    - 28.663
- seed: 2
  sims: 1600
  hypervolume: 0.0
  front:
  - - 1031.5
    - 0.0020554
  - - 992.24
    - 0.0020921
  - - 967.36
    - 0.0022197
  - - 899.29
    - 0.0024274
  - - 846.44
    - 0.0026725
  - - 836.74
    - 0.0038091
  - - 789.49
    - 0.0069542
  - - 766.84
    - 0.010272
  - - 734.96
    - 0.019132
  - - 712.68
    - 0.021803
  - - 674.93
    - 0.03079
  - - 633.12
    - 0.039094
  - - 602.91
    - 0.078539
  - - 528.75
    - 0.081697
  - - 491.64
    - 0.085329
  - - 438.78
    - 0.18127
  - - 370.63
    - 0.23769
  - - 356.57
    - 0.25198
  - - 242.3
    - 3.5308
  - - 19.772
    - 8.8193
  - - 13.376
    - 9.8672
  - - 8.9283
    - 11.461
  - - 8.5537
    - 13.252
  - - 8.285
    - 14.193
  - - 7.4901
    - 14.886
  - - 6.8382
    - 16.149
  - - 6.2421
    - 16.994
  - - 5.0923
    - 18.688
  - - 4.7162
    - 19.198
  - - 3.441
    - 22.65
  - - 1.6438
    - 30.747
  - - 1.2915
    - 30.783
provenance:
  command: depthbench-tune --fronts --out conf/gains/tuned (second process, pairs in reverse order,
    --resume)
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
    git_commit: 7f7ade04959b319a2e81f4e3e7adce04c5d3a8e6
    git_dirty: true
  date: '2026-12-17T17:28:40Z'
  wall_seconds: 318.36
  simulation_seconds: 339.08
