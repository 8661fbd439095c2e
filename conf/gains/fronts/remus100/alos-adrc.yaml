# Tracking-effort front, written by depthbench-tune --fronts (docs/tuning.md); do not edit by hand.
# points: the rounded front (tuning objectives f1, f2; evaluation means over seeds 0-9);
# gains=tuned selects from it (tuned_effort=<deg/s>).
plant: remus100
guidance: alos
controller: adrc
points:
- guidance:
    lookahead: 9.604
    gamma: 0.4228
  controller:
    wc: 0.1002
    wo_ratio: 2.0
  tuning:
    f1_depth_aae_cm: 1002.5
    f2_slew_deg_s: 0.11332
    violation: 0.0
  evaluation:
    depth_aae_cm: 664.63
    depth_aae_cm_std: 1.8159
    depth_sde_cm: 388.59
    depth_sde_cm_std: 0.32903
    depth_mae_cm: 1457.8
    depth_mae_cm_std: 2.6521
    pitch_aae_deg: 59.233
    pitch_aae_deg_std: 0.0844
    elevator_iaci_deg_s: 473.87
    elevator_iaci_deg_s_std: 0.036385
    elevator_sdci_deg: 0.44884
    elevator_sdci_deg_std: 0.00035174
    slew_deg_s: 0.11583
    slew_deg_s_std: 0.00024524
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 664.13
    - 662.65
    - 661.17
    - 664.9
    - 666.31
    - 664.6
    - 663.06
    - 665.66
    - 666.66
    - 667.14
    seeds_slew_deg_s:
    - 0.11626
    - 0.11572
    - 0.11594
    - 0.11602
    - 0.11555
    - 0.11545
    - 0.11562
    - 0.11583
    - 0.11613
    - 0.11582
- guidance:
    lookahead: 8.475
    gamma: 0.1881
  controller:
    wc: 0.1001
    wo_ratio: 2.015
  tuning:
    f1_depth_aae_cm: 983.98
    f2_slew_deg_s: 0.11417
    violation: 0.0
  evaluation:
    depth_aae_cm: 644.54
    depth_aae_cm_std: 1.7405
    depth_sde_cm: 380.89
    depth_sde_cm_std: 0.29439
    depth_mae_cm: 1422.5
    depth_mae_cm_std: 2.4499
    pitch_aae_deg: 61.09
    pitch_aae_deg_std: 0.084778
    elevator_iaci_deg_s: 471.89
    elevator_iaci_deg_s_std: 0.035047
    elevator_sdci_deg: 0.45669
    elevator_sdci_deg_std: 0.00035415
    slew_deg_s: 0.11684
    slew_deg_s_std: 0.0002472
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 644.08
    - 642.66
    - 641.21
    - 644.8
    - 646.17
    - 644.5
    - 643.04
    - 645.52
    - 646.49
    - 646.94
    seeds_slew_deg_s:
    - 0.11728
    - 0.11672
    - 0.11696
    - 0.11704
    - 0.11655
    - 0.11647
    - 0.11664
    - 0.11683
    - 0.11714
    - 0.1168
- guidance:
    lookahead: 2.282
    gamma: 0.0001064
  controller:
    wc: 0.1001
    wo_ratio: 2.001
  tuning:
    f1_depth_aae_cm: 908.8
    f2_slew_deg_s: 0.11441
    violation: 0.0
  evaluation:
    depth_aae_cm: 568.94
    depth_aae_cm_std: 1.1659
    depth_sde_cm: 354.22
    depth_sde_cm_std: 0.14507
    depth_mae_cm: 1300.6
    depth_mae_cm_std: 1.4915
    pitch_aae_deg: 67.257
    pitch_aae_deg_std: 0.086124
    elevator_iaci_deg_s: 464.53
    elevator_iaci_deg_s_std: 0.028735
    elevator_sdci_deg: 0.46996
    elevator_sdci_deg_std: 0.00034096
    slew_deg_s: 0.11928
    slew_deg_s_std: 0.00025787
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 568.72
    - 567.75
    - 566.68
    - 569.17
    - 570.01
    - 568.9
    - 567.85
    - 569.55
    - 570.27
    - 570.52
    seeds_slew_deg_s:
    - 0.11973
    - 0.11912
    - 0.11953
    - 0.11932
    - 0.11901
    - 0.11891
    - 0.11903
    - 0.1192
    - 0.11958
    - 0.11937
- guidance:
    lookahead: 4.891
    gamma: 0.201
  controller:
    wc: 0.1001
    wo_ratio: 2.004
  tuning:
    f1_depth_aae_cm: 907.73
    f2_slew_deg_s: 0.11459
    violation: 0.0
  evaluation:
    depth_aae_cm: 557.53
    depth_aae_cm_std: 1.4706
    depth_sde_cm: 351.19
    depth_sde_cm_std: 0.18082
    depth_mae_cm: 1279.6
    depth_mae_cm_std: 1.8564
    pitch_aae_deg: 69.057
    pitch_aae_deg_std: 0.093613
    elevator_iaci_deg_s: 463.68
    elevator_iaci_deg_s_std: 0.01703
    elevator_sdci_deg: 0.47605
    elevator_sdci_deg_std: 0.00032874
    slew_deg_s: 0.11836
    slew_deg_s_std: 0.00025172
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 557.19
    - 555.97
    - 554.71
    - 557.78
    - 558.89
    - 557.5
    - 556.21
    - 558.33
    - 559.18
    - 559.55
    seeds_slew_deg_s:
    - 0.11879
    - 0.11826
    - 0.11854
    - 0.1185
    - 0.11807
    - 0.11801
    - 0.11806
    - 0.11832
    - 0.11865
    - 0.11843
- guidance:
    lookahead: 4.836
    gamma: 0.03892
  controller:
    wc: 0.1001
    wo_ratio: 2.004
  tuning:
    f1_depth_aae_cm: 905.25
    f2_slew_deg_s: 0.11491
    violation: 0.0
  evaluation:
    depth_aae_cm: 559.24
    depth_aae_cm_std: 1.3771
    depth_sde_cm: 350.41
    depth_sde_cm_std: 0.19192
    depth_mae_cm: 1278.0
    depth_mae_cm_std: 1.8129
    pitch_aae_deg: 69.379
    pitch_aae_deg_std: 0.086902
    elevator_iaci_deg_s: 463.86
    elevator_iaci_deg_s_std: 0.021166
    elevator_sdci_deg: 0.47748
    elevator_sdci_deg_std: 0.00034056
    slew_deg_s: 0.11819
    slew_deg_s_std: 0.00024102
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 558.91
    - 557.79
    - 556.57
    - 559.47
    - 560.56
    - 559.17
    - 558.06
    - 559.99
    - 560.8
    - 561.09
    seeds_slew_deg_s:
    - 0.11863
    - 0.11805
    - 0.11836
    - 0.11839
    - 0.1179
    - 0.11787
    - 0.11794
    - 0.11818
    - 0.11842
    - 0.11814
- guidance:
    lookahead: 0.6155
    gamma: 0.002062
  controller:
    wc: 0.1
    wo_ratio: 2.007
  tuning:
    f1_depth_aae_cm: 728.42
    f2_slew_deg_s: 0.11519
    violation: 0.0
  evaluation:
    depth_aae_cm: 360.3
    depth_aae_cm_std: 0.14468
    depth_sde_cm: 311.3
    depth_sde_cm_std: 0.30082
    depth_mae_cm: 994.23
    depth_mae_cm_std: 0.50103
    pitch_aae_deg: 73.477
    pitch_aae_deg_std: 0.028224
    elevator_iaci_deg_s: 452.46
    elevator_iaci_deg_s_std: 0.11941
    elevator_sdci_deg: 0.51681
    elevator_sdci_deg_std: 0.00046996
    slew_deg_s: 0.14088
    slew_deg_s_std: 0.00022487
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 360.47
    - 360.31
    - 360.02
    - 360.36
    - 360.42
    - 360.25
    - 360.06
    - 360.33
    - 360.43
    - 360.38
    seeds_slew_deg_s:
    - 0.14115
    - 0.14095
    - 0.14133
    - 0.14095
    - 0.14066
    - 0.1406
    - 0.14081
    - 0.14075
    - 0.14092
    - 0.14062
- guidance:
    lookahead: 0.5935
    gamma: 0.004658
  controller:
    wc: 0.1002
    wo_ratio: 2.0
  tuning:
    f1_depth_aae_cm: 708.09
    f2_slew_deg_s: 0.11555
    violation: 0.0
  evaluation:
    depth_aae_cm: 346.96
    depth_aae_cm_std: 0.099738
    depth_sde_cm: 305.16
    depth_sde_cm_std: 0.33697
    depth_mae_cm: 959.94
    depth_mae_cm_std: 0.69528
    pitch_aae_deg: 77.357
    pitch_aae_deg_std: 0.038157
    elevator_iaci_deg_s: 450.55
    elevator_iaci_deg_s_std: 0.13019
    elevator_sdci_deg: 0.53205
    elevator_sdci_deg_std: 0.0004265
    slew_deg_s: 0.14416
    slew_deg_s_std: 0.00021775
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 347.16
    - 347.09
    - 346.87
    - 347.0
    - 346.97
    - 346.9
    - 346.81
    - 346.92
    - 346.96
    - 346.88
    seeds_slew_deg_s:
    - 0.14439
    - 0.14422
    - 0.14452
    - 0.14428
    - 0.14398
    - 0.14379
    - 0.14407
    - 0.14405
    - 0.14434
    - 0.14394
- guidance:
    lookahead: 1.228
    gamma: 0.1875
  controller:
    wc: 0.1
    wo_ratio: 2.007
  tuning:
    f1_depth_aae_cm: 692.03
    f2_slew_deg_s: 0.11763
    violation: 0.0
  evaluation:
    depth_aae_cm: 353.96
    depth_aae_cm_std: 0.13158
    depth_sde_cm: 307.97
    depth_sde_cm_std: 0.29211
    depth_mae_cm: 971.22
    depth_mae_cm_std: 0.40423
    pitch_aae_deg: 73.294
    pitch_aae_deg_std: 0.10601
    elevator_iaci_deg_s: 450.58
    elevator_iaci_deg_s_std: 0.11218
    elevator_sdci_deg: 0.51353
    elevator_sdci_deg_std: 0.00035108
    slew_deg_s: 0.13065
    slew_deg_s_std: 0.00026887
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 354.13
    - 353.95
    - 353.69
    - 354.01
    - 354.05
    - 353.96
    - 353.74
    - 354.01
    - 354.06
    - 354.02
    seeds_slew_deg_s:
    - 0.13091
    - 0.13052
    - 0.13095
    - 0.13079
    - 0.1304
    - 0.13027
    - 0.1303
    - 0.13058
    - 0.13109
    - 0.13069
- guidance:
    lookahead: 0.7342
    gamma: 0.03892
  controller:
    wc: 0.1001
    wo_ratio: 2.004
  tuning:
    f1_depth_aae_cm: 646.94
    f2_slew_deg_s: 0.11787
    violation: 0.0
  evaluation:
    depth_aae_cm: 327.59
    depth_aae_cm_std: 0.16132
    depth_sde_cm: 302.31
    depth_sde_cm_std: 0.34135
    depth_mae_cm: 915.49
    depth_mae_cm_std: 0.79878
    pitch_aae_deg: 78.147
    pitch_aae_deg_std: 0.027253
    elevator_iaci_deg_s: 449.1
    elevator_iaci_deg_s_std: 0.13151
    elevator_sdci_deg: 0.5367
    elevator_sdci_deg_std: 0.00037601
    slew_deg_s: 0.14161
    slew_deg_s_std: 0.00022101
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 327.82
    - 327.86
    - 327.74
    - 327.59
    - 327.51
    - 327.52
    - 327.56
    - 327.49
    - 327.44
    - 327.33
    seeds_slew_deg_s:
    - 0.14182
    - 0.14159
    - 0.142
    - 0.14163
    - 0.14138
    - 0.14133
    - 0.14139
    - 0.14149
    - 0.14192
    - 0.14155
- guidance:
    lookahead: 0.9343
    gamma: 0.2885
  controller:
    wc: 0.101
    wo_ratio: 2.069
  tuning:
    f1_depth_aae_cm: 624.97
    f2_slew_deg_s: 0.12419
    violation: 0.0
  evaluation:
    depth_aae_cm: 347.73
    depth_aae_cm_std: 0.23741
    depth_sde_cm: 318.44
    depth_sde_cm_std: 0.36836
    depth_mae_cm: 959.26
    depth_mae_cm_std: 0.97342
    pitch_aae_deg: 77.16
    pitch_aae_deg_std: 0.035324
    elevator_iaci_deg_s: 452.8
    elevator_iaci_deg_s_std: 0.13636
    elevator_sdci_deg: 0.54517
    elevator_sdci_deg_std: 0.00045435
    slew_deg_s: 0.1387
    slew_deg_s_std: 0.00027132
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 347.99
    - 348.11
    - 348.05
    - 347.72
    - 347.59
    - 347.65
    - 347.78
    - 347.61
    - 347.49
    - 347.35
    seeds_slew_deg_s:
    - 0.13893
    - 0.13872
    - 0.13913
    - 0.13886
    - 0.13844
    - 0.13829
    - 0.13849
    - 0.13845
    - 0.13906
    - 0.13865
- guidance:
    lookahead: 0.7468
    gamma: 0.28
  controller:
    wc: 0.1001
    wo_ratio: 2.148
  tuning:
    f1_depth_aae_cm: 590.39
    f2_slew_deg_s: 0.12792
    violation: 0.0
  evaluation:
    depth_aae_cm: 350.0
    depth_aae_cm_std: 0.30996
    depth_sde_cm: 325.78
    depth_sde_cm_std: 0.35341
    depth_mae_cm: 961.92
    depth_mae_cm_std: 1.1644
    pitch_aae_deg: 81.718
    pitch_aae_deg_std: 0.019855
    elevator_iaci_deg_s: 454.43
    elevator_iaci_deg_s_std: 0.13775
    elevator_sdci_deg: 0.56296
    elevator_sdci_deg_std: 0.00046484
    slew_deg_s: 0.14532
    slew_deg_s_std: 0.00028221
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 350.3
    - 350.47
    - 350.47
    - 349.98
    - 349.79
    - 349.91
    - 350.1
    - 349.83
    - 349.68
    - 349.51
    seeds_slew_deg_s:
    - 0.14567
    - 0.14526
    - 0.1457
    - 0.14541
    - 0.14516
    - 0.1449
    - 0.14508
    - 0.14504
    - 0.14574
    - 0.14529
- guidance:
    lookahead: 0.9806
    gamma: 0.2379
  controller:
    wc: 0.101
    wo_ratio: 2.217
  tuning:
    f1_depth_aae_cm: 586.73
    f2_slew_deg_s: 0.13312
    violation: 0.0
  evaluation:
    depth_aae_cm: 349.47
    depth_aae_cm_std: 0.30236
    depth_sde_cm: 325.18
    depth_sde_cm_std: 0.38359
    depth_mae_cm: 949.51
    depth_mae_cm_std: 1.2499
    pitch_aae_deg: 78.013
    pitch_aae_deg_std: 0.038642
    elevator_iaci_deg_s: 453.45
    elevator_iaci_deg_s_std: 0.14153
    elevator_sdci_deg: 0.56852
    elevator_sdci_deg_std: 0.00049934
    slew_deg_s: 0.14466
    slew_deg_s_std: 0.00028255
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 349.77
    - 349.92
    - 349.91
    - 349.45
    - 349.25
    - 349.37
    - 349.52
    - 349.31
    - 349.17
    - 348.98
    seeds_slew_deg_s:
    - 0.14483
    - 0.14472
    - 0.14506
    - 0.14465
    - 0.14451
    - 0.1444
    - 0.14424
    - 0.14446
    - 0.14519
    - 0.14452
- guidance:
    lookahead: 3.635
    gamma: 0.01896
  controller:
    wc: 0.1104
    wo_ratio: 5.22
  tuning:
    f1_depth_aae_cm: 287.81
    f2_slew_deg_s: 0.28553
    violation: 0.0
  evaluation:
    depth_aae_cm: 431.93
    depth_aae_cm_std: 0.62637
    depth_sde_cm: 416.24
    depth_sde_cm_std: 1.3251
    depth_mae_cm: 909.35
    depth_mae_cm_std: 3.6975
    pitch_aae_deg: 61.944
    pitch_aae_deg_std: 0.10848
    elevator_iaci_deg_s: 470.89
    elevator_iaci_deg_s_std: 0.99517
    elevator_sdci_deg: 1.0622
    elevator_sdci_deg_std: 0.0018171
    slew_deg_s: 0.28054
    slew_deg_s_std: 0.0021639
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 431.92
    - 432.72
    - 432.54
    - 431.75
    - 432.58
    - 431.31
    - 432.63
    - 431.24
    - 430.88
    - 431.76
    seeds_slew_deg_s:
    - 0.2822
    - 0.28269
    - 0.28379
    - 0.27983
    - 0.27878
    - 0.28099
    - 0.28046
    - 0.28196
    - 0.27853
    - 0.27618
- guidance:
    lookahead: 3.635
    gamma: 0.016
  controller:
    wc: 0.1104
    wo_ratio: 5.536
  tuning:
    f1_depth_aae_cm: 281.81
    f2_slew_deg_s: 0.30335
    violation: 0.0
  evaluation:
    depth_aae_cm: 440.67
    depth_aae_cm_std: 0.81337
    depth_sde_cm: 427.01
    depth_sde_cm_std: 1.1514
    depth_mae_cm: 918.73
    depth_mae_cm_std: 3.0103
    pitch_aae_deg: 61.469
    pitch_aae_deg_std: 0.11454
    elevator_iaci_deg_s: 474.41
    elevator_iaci_deg_s_std: 0.72433
    elevator_sdci_deg: 1.096
    elevator_sdci_deg_std: 0.0021439
    slew_deg_s: 0.29683
    slew_deg_s_std: 0.0014064
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 440.83
    - 441.82
    - 441.9
    - 440.78
    - 440.78
    - 440.07
    - 441.36
    - 440.14
    - 439.34
    - 439.74
    seeds_slew_deg_s:
    - 0.2977
    - 0.29908
    - 0.29752
    - 0.29675
    - 0.29723
    - 0.29632
    - 0.29698
    - 0.29785
    - 0.29489
    - 0.29396
- guidance:
    lookahead: 1.231
    gamma: 0.0002785
  controller:
    wc: 0.1966
    wo_ratio: 2.743
  tuning:
    f1_depth_aae_cm: 246.95
    f2_slew_deg_s: 0.354
    violation: 0.0
  evaluation:
    depth_aae_cm: 104.68
    depth_aae_cm_std: 0.25332
    depth_sde_cm: 104.43
    depth_sde_cm_std: 0.28105
    depth_mae_cm: 287.22
    depth_mae_cm_std: 0.67095
    pitch_aae_deg: 33.351
    pitch_aae_deg_std: 0.050022
    elevator_iaci_deg_s: 389.16
    elevator_iaci_deg_s_std: 0.075398
    elevator_sdci_deg: 1.5971
    elevator_sdci_deg_std: 0.0026093
    slew_deg_s: 0.36084
    slew_deg_s_std: 0.0014495
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 104.91
    - 104.86
    - 104.4
    - 104.94
    - 105.0
    - 104.54
    - 104.34
    - 104.39
    - 104.91
    - 104.49
    seeds_slew_deg_s:
    - 0.36156
    - 0.36073
    - 0.36032
    - 0.36104
    - 0.36453
    - 0.36092
    - 0.35867
    - 0.3607
    - 0.35963
    - 0.36024
- guidance:
    lookahead: 1.093
    gamma: 0.0001415
  controller:
    wc: 0.1995
    wo_ratio: 2.707
  tuning:
    f1_depth_aae_cm: 227.71
    f2_slew_deg_s: 0.35804
    violation: 0.0
  evaluation:
    depth_aae_cm: 97.682
    depth_aae_cm_std: 0.20861
    depth_sde_cm: 104.31
    depth_sde_cm_std: 0.26471
    depth_mae_cm: 278.75
    depth_mae_cm_std: 0.61322
    pitch_aae_deg: 33.9
    pitch_aae_deg_std: 0.031511
    elevator_iaci_deg_s: 389.28
    elevator_iaci_deg_s_std: 0.076037
    elevator_sdci_deg: 1.5703
    elevator_sdci_deg_std: 0.0024643
    slew_deg_s: 0.36352
    slew_deg_s_std: 0.0014997
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 97.864
    - 97.875
    - 97.484
    - 97.952
    - 97.82
    - 97.597
    - 97.476
    - 97.418
    - 97.905
    - 97.428
    seeds_slew_deg_s:
    - 0.36494
    - 0.36316
    - 0.36288
    - 0.36351
    - 0.36685
    - 0.36407
    - 0.36078
    - 0.36341
    - 0.36264
    - 0.36301
- guidance:
    lookahead: 8.416
    gamma: 0.007123
  controller:
    wc: 0.1814
    wo_ratio: 3.346
  tuning:
    f1_depth_aae_cm: 201.53
    f2_slew_deg_s: 0.36971
    violation: 0.0
  evaluation:
    depth_aae_cm: 428.18
    depth_aae_cm_std: 0.98518
    depth_sde_cm: 427.41
    depth_sde_cm_std: 0.45638
    depth_mae_cm: 817.9
    depth_mae_cm_std: 1.1753
    pitch_aae_deg: 34.592
    pitch_aae_deg_std: 0.10141
    elevator_iaci_deg_s: 471.44
    elevator_iaci_deg_s_std: 0.36842
    elevator_sdci_deg: 1.2695
    elevator_sdci_deg_std: 0.0061582
    slew_deg_s: 0.36404
    slew_deg_s_std: 0.001935
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 428.31
    - 429.39
    - 429.74
    - 428.73
    - 427.12
    - 428.56
    - 428.71
    - 427.41
    - 426.68
    - 427.12
    seeds_slew_deg_s:
    - 0.36498
    - 0.36303
    - 0.36053
    - 0.36627
    - 0.36694
    - 0.36374
    - 0.36464
    - 0.36544
    - 0.3614
    - 0.3634
- guidance:
    lookahead: 9.895
    gamma: 0.007123
  controller:
    wc: 0.1814
    wo_ratio: 3.346
  tuning:
    f1_depth_aae_cm: 180.51
    f2_slew_deg_s: 0.37104
    violation: 0.0
  evaluation:
    depth_aae_cm: 417.95
    depth_aae_cm_std: 1.1728
    depth_sde_cm: 434.39
    depth_sde_cm_std: 0.46218
    depth_mae_cm: 824.49
    depth_mae_cm_std: 1.25
    pitch_aae_deg: 30.824
    pitch_aae_deg_std: 0.088525
    elevator_iaci_deg_s: 474.47
    elevator_iaci_deg_s_std: 0.38587
    elevator_sdci_deg: 1.128
    elevator_sdci_deg_std: 0.0056625
    slew_deg_s: 0.36334
    slew_deg_s_std: 0.0017534
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 418.07
    - 419.41
    - 419.85
    - 418.51
    - 416.79
    - 418.25
    - 418.73
    - 417.13
    - 416.19
    - 416.58
    seeds_slew_deg_s:
    - 0.36382
    - 0.36277
    - 0.3601
    - 0.36522
    - 0.36604
    - 0.3626
    - 0.36368
    - 0.36497
    - 0.361
    - 0.3632
- guidance:
    lookahead: 10.89
    gamma: 0.007123
  controller:
    wc: 0.1814
    wo_ratio: 3.346
  tuning:
    f1_depth_aae_cm: 169.17
    f2_slew_deg_s: 0.37204
    violation: 0.0
  evaluation:
    depth_aae_cm: 410.06
    depth_aae_cm_std: 1.2549
    depth_sde_cm: 435.94
    depth_sde_cm_std: 0.62889
    depth_mae_cm: 823.81
    depth_mae_cm_std: 1.2295
    pitch_aae_deg: 28.985
    pitch_aae_deg_std: 0.088334
    elevator_iaci_deg_s: 475.68
    elevator_iaci_deg_s_std: 0.39708
    elevator_sdci_deg: 1.0554
    elevator_sdci_deg_std: 0.0051977
    slew_deg_s: 0.36257
    slew_deg_s_std: 0.0017206
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 410.17
    - 411.63
    - 412.11
    - 410.62
    - 408.91
    - 410.31
    - 410.96
    - 409.21
    - 408.18
    - 408.55
    seeds_slew_deg_s:
    - 0.36308
    - 0.3622
    - 0.35943
    - 0.36417
    - 0.3653
    - 0.36148
    - 0.36258
    - 0.3641
    - 0.36022
    - 0.3631
- guidance:
    lookahead: 0.8693
    gamma: 0.0001391
  controller:
    wc: 0.2155
    wo_ratio: 2.707
  tuning:
    f1_depth_aae_cm: 133.63
    f2_slew_deg_s: 0.39276
    violation: 0.0
  evaluation:
    depth_aae_cm: 91.421
    depth_aae_cm_std: 0.21508
    depth_sde_cm: 109.38
    depth_sde_cm_std: 0.27524
    depth_mae_cm: 272.27
    depth_mae_cm_std: 0.53855
    pitch_aae_deg: 38.726
    pitch_aae_deg_std: 0.041899
    elevator_iaci_deg_s: 394.18
    elevator_iaci_deg_s_std: 0.081829
    elevator_sdci_deg: 1.6278
    elevator_sdci_deg_std: 0.0025192
    slew_deg_s: 0.40025
    slew_deg_s_std: 0.0021407
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 91.457
    - 91.582
    - 91.464
    - 91.788
    - 91.41
    - 91.388
    - 91.15
    - 91.088
    - 91.677
    - 91.203
    seeds_slew_deg_s:
    - 0.40235
    - 0.40101
    - 0.3997
    - 0.39888
    - 0.40526
    - 0.40062
    - 0.39766
    - 0.3999
    - 0.39929
    - 0.39787
- guidance:
    lookahead: 0.8693
    gamma: 0.0001391
  controller:
    wc: 0.2238
    wo_ratio: 2.721
  tuning:
    f1_depth_aae_cm: 111.12
    f2_slew_deg_s: 0.41287
    violation: 0.0
  evaluation:
    depth_aae_cm: 88.463
    depth_aae_cm_std: 0.26137
    depth_sde_cm: 107.64
    depth_sde_cm_std: 0.31156
    depth_mae_cm: 264.84
    depth_mae_cm_std: 0.60658
    pitch_aae_deg: 38.687
    pitch_aae_deg_std: 0.061767
    elevator_iaci_deg_s: 396.73
    elevator_iaci_deg_s_std: 0.098853
    elevator_sdci_deg: 1.663
    elevator_sdci_deg_std: 0.0027775
    slew_deg_s: 0.42358
    slew_deg_s_std: 0.002548
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 88.59
    - 88.728
    - 88.593
    - 88.817
    - 88.371
    - 88.379
    - 88.073
    - 88.094
    - 88.767
    - 88.22
    seeds_slew_deg_s:
    - 0.42645
    - 0.42382
    - 0.42327
    - 0.41864
    - 0.4287
    - 0.42437
    - 0.42228
    - 0.42375
    - 0.42245
    - 0.42205
- guidance:
    lookahead: 13.02
    gamma: 0.0001499
  controller:
    wc: 0.3547
    wo_ratio: 2.567
  tuning:
    f1_depth_aae_cm: 103.47
    f2_slew_deg_s: 0.8582
    violation: 0.0
  evaluation:
    depth_aae_cm: 108.6
    depth_aae_cm_std: 0.6646
    depth_sde_cm: 81.646
    depth_sde_cm_std: 0.32743
    depth_mae_cm: 252.39
    depth_mae_cm_std: 1.1141
    pitch_aae_deg: 7.3033
    pitch_aae_deg_std: 0.03401
    elevator_iaci_deg_s: 401.34
    elevator_iaci_deg_s_std: 0.41149
    elevator_sdci_deg: 1.7813
    elevator_sdci_deg_std: 0.010136
    slew_deg_s: 0.86088
    slew_deg_s_std: 0.010035
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 108.6
    - 110.05
    - 109.05
    - 108.13
    - 108.78
    - 107.92
    - 109.15
    - 108.32
    - 108.41
    - 107.61
    seeds_slew_deg_s:
    - 0.85164
    - 0.8703
    - 0.85182
    - 0.85708
    - 0.86882
    - 0.86309
    - 0.85965
    - 0.87947
    - 0.84318
    - 0.86377
- guidance:
    lookahead: 12.77
    gamma: 0.0001396
  controller:
    wc: 0.3795
    wo_ratio: 2.868
  tuning:
    f1_depth_aae_cm: 77.65
    f2_slew_deg_s: 1.209
    violation: 0.0
  evaluation:
    depth_aae_cm: 80.438
    depth_aae_cm_std: 0.39494
    depth_sde_cm: 64.727
    depth_sde_cm_std: 0.39295
    depth_mae_cm: 192.8
    depth_mae_cm_std: 0.54218
    pitch_aae_deg: 5.5272
    pitch_aae_deg_std: 0.032714
    elevator_iaci_deg_s: 396.93
    elevator_iaci_deg_s_std: 0.61326
    elevator_sdci_deg: 1.7016
    elevator_sdci_deg_std: 0.023964
    slew_deg_s: 1.2171
    slew_deg_s_std: 0.023057
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 80.449
    - 81.128
    - 80.474
    - 80.264
    - 80.903
    - 80.008
    - 80.597
    - 80.184
    - 80.649
    - 79.72
    seeds_slew_deg_s:
    - 1.2272
    - 1.2384
    - 1.1724
    - 1.1981
    - 1.2374
    - 1.2317
    - 1.2243
    - 1.2467
    - 1.1915
    - 1.2034
- guidance:
    lookahead: 11.65
    gamma: 0.0001755
  controller:
    wc: 0.4461
    wo_ratio: 2.892
  tuning:
    f1_depth_aae_cm: 55.383
    f2_slew_deg_s: 1.8405
    violation: 0.0
  evaluation:
    depth_aae_cm: 52.464
    depth_aae_cm_std: 0.37366
    depth_sde_cm: 47.302
    depth_sde_cm_std: 0.46125
    depth_mae_cm: 119.75
    depth_mae_cm_std: 1.2966
    pitch_aae_deg: 3.8691
    pitch_aae_deg_std: 0.023129
    elevator_iaci_deg_s: 394.56
    elevator_iaci_deg_s_std: 0.84346
    elevator_sdci_deg: 1.6608
    elevator_sdci_deg_std: 0.022698
    slew_deg_s: 1.8384
    slew_deg_s_std: 0.031721
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 52.372
    - 51.845
    - 52.605
    - 52.887
    - 52.913
    - 52.149
    - 52.87
    - 52.496
    - 52.606
    - 51.899
    seeds_slew_deg_s:
    - 1.8472
    - 1.8604
    - 1.8043
    - 1.7881
    - 1.8893
    - 1.8437
    - 1.8316
    - 1.8778
    - 1.7988
    - 1.8427
- guidance:
    lookahead: 12.51
    gamma: 0.0001144
  controller:
    wc: 0.3773
    wo_ratio: 5.098
  tuning:
    f1_depth_aae_cm: 45.251
    f2_slew_deg_s: 3.7719
    violation: 0.0
  evaluation:
    depth_aae_cm: 46.928
    depth_aae_cm_std: 0.39307
    depth_sde_cm: 40.893
    depth_sde_cm_std: 0.42211
    depth_mae_cm: 104.4
    depth_mae_cm_std: 1.3969
    pitch_aae_deg: 2.4974
    pitch_aae_deg_std: 0.038571
    elevator_iaci_deg_s: 397.67
    elevator_iaci_deg_s_std: 0.25998
    elevator_sdci_deg: 1.5605
    elevator_sdci_deg_std: 0.02405
    slew_deg_s: 3.8158
    slew_deg_s_std: 0.072429
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 46.946
    - 46.586
    - 46.848
    - 47.241
    - 47.205
    - 46.484
    - 47.279
    - 47.203
    - 47.366
    - 46.117
    seeds_slew_deg_s:
    - 3.8496
    - 3.883
    - 3.6966
    - 3.749
    - 3.9229
    - 3.8149
    - 3.7983
    - 3.8978
    - 3.7183
    - 3.8276
- guidance:
    lookahead: 4.062
    gamma: 0.0002176
  controller:
    wc: 0.7096
    wo_ratio: 2.231
  tuning:
    f1_depth_aae_cm: 13.376
    f2_slew_deg_s: 4.0837
    violation: 0.0
  evaluation:
    depth_aae_cm: 12.482
    depth_aae_cm_std: 0.15385
    depth_sde_cm: 14.709
    depth_sde_cm_std: 0.23241
    depth_mae_cm: 47.798
    depth_mae_cm_std: 0.61001
    pitch_aae_deg: 2.6767
    pitch_aae_deg_std: 0.082338
    elevator_iaci_deg_s: 397.33
    elevator_iaci_deg_s_std: 0.45881
    elevator_sdci_deg: 1.8346
    elevator_sdci_deg_std: 0.024056
    slew_deg_s: 4.137
    slew_deg_s_std: 0.090012
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 12.535
    - 12.366
    - 12.401
    - 12.364
    - 12.476
    - 12.49
    - 12.829
    - 12.498
    - 12.623
    - 12.238
    seeds_slew_deg_s:
    - 4.2167
    - 4.2227
    - 3.9966
    - 4.0597
    - 4.268
    - 4.1155
    - 4.1297
    - 4.2338
    - 4.0199
    - 4.1076
- guidance:
    lookahead: 2.808
    gamma: 0.0004825
  controller:
    wc: 0.7937
    wo_ratio: 2.001
  tuning:
    f1_depth_aae_cm: 10.718
    f2_slew_deg_s: 4.5822
    violation: 0.0
  evaluation:
    depth_aae_cm: 10.427
    depth_aae_cm_std: 0.69129
    depth_sde_cm: 11.658
    depth_sde_cm_std: 0.88842
    depth_mae_cm: 29.561
    depth_mae_cm_std: 4.5953
    pitch_aae_deg: 2.881
    pitch_aae_deg_std: 0.21094
    elevator_iaci_deg_s: 399.64
    elevator_iaci_deg_s_std: 0.31479
    elevator_sdci_deg: 1.887
    elevator_sdci_deg_std: 0.085572
    slew_deg_s: 4.6187
    slew_deg_s_std: 0.096388
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 10.656
    - 9.9946
    - 10.664
    - 10.373
    - 10.934
    - 10.557
    - 11.123
    - 11.178
    - 8.6787
    - 10.108
    seeds_slew_deg_s:
    - 4.6658
    - 4.7145
    - 4.482
    - 4.5349
    - 4.7761
    - 4.6066
    - 4.5994
    - 4.7329
    - 4.4915
    - 4.5828
- guidance:
    lookahead: 3.356
    gamma: 0.02344
  controller:
    wc: 0.8817
    wo_ratio: 2.184
  tuning:
    f1_depth_aae_cm: 6.4268
    f2_slew_deg_s: 7.3675
    violation: 0.0
  evaluation:
    depth_aae_cm: 5.2209
    depth_aae_cm_std: 0.32179
    depth_sde_cm: 6.1173
    depth_sde_cm_std: 0.47522
    depth_mae_cm: 18.65
    depth_mae_cm_std: 1.4
    pitch_aae_deg: 1.414
    pitch_aae_deg_std: 0.11779
    elevator_iaci_deg_s: 402.59
    elevator_iaci_deg_s_std: 1.2806
    elevator_sdci_deg: 1.6885
    elevator_sdci_deg_std: 0.089807
    slew_deg_s: 7.4355
    slew_deg_s_std: 0.15223
    ok: 10
    converges: 9
    seeds_depth_aae_cm:
    - 5.4913
    - 5.3485
    - 5.7186
    - 5.161
    - 4.6748
    - 5.5154
    - 5.361
    - 4.8591
    - 4.8233
    - 5.256
    seeds_slew_deg_s:
    - 7.5516
    - 7.5819
    - 7.1922
    - 7.2901
    - 7.6327
    - 7.4422
    - 7.3772
    - 7.5808
    - 7.2126
    - 7.494
- guidance:
    lookahead: 3.635
    gamma: 0.01987
  controller:
    wc: 0.8769
    wo_ratio: 2.564
  tuning:
    f1_depth_aae_cm: 5.2642
    f2_slew_deg_s: 10.038
    violation: 0.0
  evaluation:
    depth_aae_cm: 4.0854
    depth_aae_cm_std: 0.14229
    depth_sde_cm: 4.5707
    depth_sde_cm_std: 0.14555
    depth_mae_cm: 15.845
    depth_mae_cm_std: 0.87124
    pitch_aae_deg: 0.7897
    pitch_aae_deg_std: 0.091042
    elevator_iaci_deg_s: 402.55
    elevator_iaci_deg_s_std: 0.67483
    elevator_sdci_deg: 1.5588
    elevator_sdci_deg_std: 0.039386
    slew_deg_s: 10.134
    slew_deg_s_std: 0.22371
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 3.7914
    - 4.0276
    - 4.1092
    - 4.0838
    - 4.039
    - 4.0456
    - 4.1924
    - 3.9821
    - 4.2666
    - 4.3166
    seeds_slew_deg_s:
    - 10.261
    - 10.351
    - 9.7806
    - 9.8852
    - 10.459
    - 10.145
    - 10.074
    - 10.369
    - 9.8428
    - 10.169
- guidance:
    lookahead: 3.06
    gamma: 0.0217
  controller:
    wc: 0.9873
    wo_ratio: 2.536
  tuning:
    f1_depth_aae_cm: 4.5184
    f2_slew_deg_s: 13.952
    violation: 0.0
  evaluation:
    depth_aae_cm: 3.2981
    depth_aae_cm_std: 0.086744
    depth_sde_cm: 3.3048
    depth_sde_cm_std: 0.11282
    depth_mae_cm: 11.288
    depth_mae_cm_std: 0.63352
    pitch_aae_deg: 0.50761
    pitch_aae_deg_std: 0.074488
    elevator_iaci_deg_s: 403.23
    elevator_iaci_deg_s_std: 0.62533
    elevator_sdci_deg: 1.6458
    elevator_sdci_deg_std: 0.036254
    slew_deg_s: 14.083
    slew_deg_s_std: 0.30927
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 3.3008
    - 3.1581
    - 3.2277
    - 3.4245
    - 3.1922
    - 3.338
    - 3.3632
    - 3.3761
    - 3.3763
    - 3.2241
    seeds_slew_deg_s:
    - 14.257
    - 14.373
    - 13.57
    - 13.757
    - 14.511
    - 14.119
    - 14.001
    - 14.423
    - 13.681
    - 14.144
- guidance:
    lookahead: 3.06
    gamma: 0.02219
  controller:
    wc: 0.9873
    wo_ratio: 2.537
  tuning:
    f1_depth_aae_cm: 4.4668
    f2_slew_deg_s: 13.962
    violation: 0.0
  evaluation:
    depth_aae_cm: 3.2455
    depth_aae_cm_std: 0.087692
    depth_sde_cm: 3.2919
    depth_sde_cm_std: 0.1129
    depth_mae_cm: 11.208
    depth_mae_cm_std: 0.63165
    pitch_aae_deg: 0.5069
    pitch_aae_deg_std: 0.074256
    elevator_iaci_deg_s: 403.23
    elevator_iaci_deg_s_std: 0.6249
    elevator_sdci_deg: 1.6461
    elevator_sdci_deg_std: 0.036168
    slew_deg_s: 14.095
    slew_deg_s_std: 0.30954
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 3.2531
    - 3.1045
    - 3.1759
    - 3.3718
    - 3.1367
    - 3.2847
    - 3.315
    - 3.3206
    - 3.3249
    - 3.1679
    seeds_slew_deg_s:
    - 14.269
    - 14.384
    - 13.581
    - 13.768
    - 14.523
    - 14.13
    - 14.013
    - 14.435
    - 13.692
    - 14.155
- guidance:
    lookahead: 3.321
    gamma: 0.02344
  controller:
    wc: 1.082
    wo_ratio: 2.226
  tuning:
    f1_depth_aae_cm: 4.1913
    f2_slew_deg_s: 14.034
    violation: 0.0
  evaluation:
    depth_aae_cm: 3.1759
    depth_aae_cm_std: 0.097023
    depth_sde_cm: 3.3923
    depth_sde_cm_std: 0.11502
    depth_mae_cm: 11.237
    depth_mae_cm_std: 0.55618
    pitch_aae_deg: 0.48968
    pitch_aae_deg_std: 0.079877
    elevator_iaci_deg_s: 403.26
    elevator_iaci_deg_s_std: 0.71994
    elevator_sdci_deg: 1.6622
    elevator_sdci_deg_std: 0.039327
    slew_deg_s: 14.166
    slew_deg_s_std: 0.3139
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 3.2013
    - 3.0328
    - 3.1065
    - 3.3451
    - 3.0547
    - 3.1614
    - 3.2129
    - 3.2097
    - 3.314
    - 3.1203
    seeds_slew_deg_s:
    - 14.348
    - 14.457
    - 13.645
    - 13.836
    - 14.603
    - 14.2
    - 14.087
    - 14.506
    - 13.755
    - 14.227
- guidance:
    lookahead: 3.01
    gamma: 0.0239
  controller:
    wc: 1.041
    wo_ratio: 2.518
  tuning:
    f1_depth_aae_cm: 3.9143
    f2_slew_deg_s: 16.08
    violation: 0.0
  evaluation:
    depth_aae_cm: 3.0331
    depth_aae_cm_std: 0.090415
    depth_sde_cm: 3.0912
    depth_sde_cm_std: 0.096342
    depth_mae_cm: 10.265
    depth_mae_cm_std: 0.61864
    pitch_aae_deg: 0.44171
    pitch_aae_deg_std: 0.064983
    elevator_iaci_deg_s: 403.31
    elevator_iaci_deg_s_std: 0.65272
    elevator_sdci_deg: 1.7339
    elevator_sdci_deg_std: 0.031801
    slew_deg_s: 16.245
    slew_deg_s_std: 0.35934
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 2.9919
    - 2.8915
    - 2.9567
    - 3.1895
    - 2.9716
    - 3.0146
    - 3.0824
    - 3.0955
    - 3.1599
    - 2.9769
    seeds_slew_deg_s:
    - 16.446
    - 16.564
    - 15.642
    - 15.871
    - 16.739
    - 16.293
    - 16.149
    - 16.655
    - 15.778
    - 16.314
- guidance:
    lookahead: 3.019
    gamma: 0.02424
  controller:
    wc: 1.107
    wo_ratio: 2.518
  tuning:
    f1_depth_aae_cm: 3.6332
    f2_slew_deg_s: 19.295
    violation: 0.0
  evaluation:
    depth_aae_cm: 2.9774
    depth_aae_cm_std: 0.08838
    depth_sde_cm: 3.0217
    depth_sde_cm_std: 0.073613
    depth_mae_cm: 10.064
    depth_mae_cm_std: 0.64423
    pitch_aae_deg: 0.37304
    pitch_aae_deg_std: 0.046446
    elevator_iaci_deg_s: 403.37
    elevator_iaci_deg_s_std: 0.62623
    elevator_sdci_deg: 1.8814
    elevator_sdci_deg_std: 0.029771
    slew_deg_s: 19.504
    slew_deg_s_std: 0.42865
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 2.911
    - 2.8422
    - 2.9049
    - 3.1225
    - 2.9437
    - 2.9359
    - 3.061
    - 3.0523
    - 3.0797
    - 2.9209
    seeds_slew_deg_s:
    - 19.733
    - 19.87
    - 18.775
    - 19.059
    - 20.082
    - 19.569
    - 19.382
    - 20.016
    - 18.958
    - 19.592
- guidance:
    lookahead: 3.885
    gamma: 0.02843
  controller:
    wc: 1.322
    wo_ratio: 2.006
  tuning:
    f1_depth_aae_cm: 3.4191
    f2_slew_deg_s: 20.664
    violation: 0.0
  evaluation:
    depth_aae_cm: 2.767
    depth_aae_cm_std: 0.075951
    depth_sde_cm: 3.5016
    depth_sde_cm_std: 0.079933
    depth_mae_cm: 10.94
    depth_mae_cm_std: 0.56727
    pitch_aae_deg: 0.32875
    pitch_aae_deg_std: 0.030047
    elevator_iaci_deg_s: 403.36
    elevator_iaci_deg_s_std: 0.61155
    elevator_sdci_deg: 1.9703
    elevator_sdci_deg_std: 0.03105
    slew_deg_s: 20.904
    slew_deg_s_std: 0.45859
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 2.7331
    - 2.661
    - 2.6919
    - 2.8451
    - 2.7091
    - 2.6875
    - 2.835
    - 2.793
    - 2.8915
    - 2.8226
    seeds_slew_deg_s:
    - 21.144
    - 21.296
    - 20.125
    - 20.424
    - 21.523
    - 20.972
    - 20.769
    - 21.454
    - 20.326
    - 21.006
- guidance:
    lookahead: 3.569
    gamma: 0.02843
  controller:
    wc: 1.307
    wo_ratio: 2.287
  tuning:
    f1_depth_aae_cm: 3.3476
    f2_slew_deg_s: 25.906
    violation: 0.0
  evaluation:
    depth_aae_cm: 2.6814
    depth_aae_cm_std: 0.074508
    depth_sde_cm: 3.3188
    depth_sde_cm_std: 0.066154
    depth_mae_cm: 10.505
    depth_mae_cm_std: 0.48202
    pitch_aae_deg: 0.28787
    pitch_aae_deg_std: 0.023549
    elevator_iaci_deg_s: 403.48
    elevator_iaci_deg_s_std: 0.64122
    elevator_sdci_deg: 2.2275
    elevator_sdci_deg_std: 0.039132
    slew_deg_s: 26.246
    slew_deg_s_std: 0.57129
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 2.6346
    - 2.5429
    - 2.6298
    - 2.7992
    - 2.6752
    - 2.6196
    - 2.7282
    - 2.7247
    - 2.7798
    - 2.6803
    seeds_slew_deg_s:
    - 26.521
    - 26.704
    - 25.246
    - 25.674
    - 27.011
    - 26.335
    - 26.095
    - 26.953
    - 25.53
    - 26.394
- guidance:
    lookahead: 4.207
    gamma: 0.03925
  controller:
    wc: 1.424
    wo_ratio: 2.286
  tuning:
    f1_depth_aae_cm: 3.15
    f2_slew_deg_s: 33.214
    violation: 0.0
  evaluation:
    depth_aae_cm: 2.2794
    depth_aae_cm_std: 0.10644
    depth_sde_cm: 3.4014
    depth_sde_cm_std: 0.098308
    depth_mae_cm: 10.315
    depth_mae_cm_std: 0.54675
    pitch_aae_deg: 0.24822
    pitch_aae_deg_std: 0.020036
    elevator_iaci_deg_s: 404.03
    elevator_iaci_deg_s_std: 0.72253
    elevator_sdci_deg: 2.6188
    elevator_sdci_deg_std: 0.049844
    slew_deg_s: 33.746
    slew_deg_s_std: 0.72667
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 2.2334
    - 2.2525
    - 2.3237
    - 2.4722
    - 2.1461
    - 2.1239
    - 2.2625
    - 2.3367
    - 2.2156
    - 2.4267
    seeds_slew_deg_s:
    - 34.102
    - 34.252
    - 32.488
    - 33.028
    - 34.752
    - 33.851
    - 33.504
    - 34.646
    - 32.829
    - 34.009
- guidance:
    lookahead: 3.264
    gamma: 0.04039
  controller:
    wc: 1.424
    wo_ratio: 2.291
  tuning:
    f1_depth_aae_cm: 2.5151
    f2_slew_deg_s: 33.377
    violation: 0.0
  evaluation:
    depth_aae_cm: 2.0229
    depth_aae_cm_std: 0.051476
    depth_sde_cm: 2.7936
    depth_sde_cm_std: 0.064745
    depth_mae_cm: 8.6904
    depth_mae_cm_std: 0.5444
    pitch_aae_deg: 0.25441
    pitch_aae_deg_std: 0.021619
    elevator_iaci_deg_s: 404.07
    elevator_iaci_deg_s_std: 0.75109
    elevator_sdci_deg: 2.6278
    elevator_sdci_deg_std: 0.049254
    slew_deg_s: 33.89
    slew_deg_s_std: 0.72942
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.9963
    - 1.931
    - 1.9881
    - 2.0869
    - 2.0248
    - 1.9529
    - 2.0733
    - 2.0505
    - 2.0809
    - 2.0444
    seeds_slew_deg_s:
    - 34.248
    - 34.395
    - 32.629
    - 33.163
    - 34.896
    - 33.995
    - 33.646
    - 34.796
    - 32.972
    - 34.158
- guidance:
    lookahead: 3.595
    gamma: 0.04365
  controller:
    wc: 1.57
    wo_ratio: 2.24
  tuning:
    f1_depth_aae_cm: 2.5109
    f2_slew_deg_s: 42.231
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.941
    depth_aae_cm_std: 0.06293
    depth_sde_cm: 2.9435
    depth_sde_cm_std: 0.081246
    depth_mae_cm: 9.2853
    depth_mae_cm_std: 0.49104
    pitch_aae_deg: 0.23346
    pitch_aae_deg_std: 0.019245
    elevator_iaci_deg_s: 405.74
    elevator_iaci_deg_s_std: 0.96449
    elevator_sdci_deg: 3.1103
    elevator_sdci_deg_std: 0.060888
    slew_deg_s: 42.968
    slew_deg_s_std: 0.9036
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.9059
    - 1.8856
    - 1.9367
    - 2.073
    - 1.9
    - 1.8373
    - 1.9388
    - 1.9909
    - 1.9474
    - 1.9947
    seeds_slew_deg_s:
    - 43.525
    - 43.562
    - 41.396
    - 42.055
    - 44.111
    - 43.075
    - 42.637
    - 44.135
    - 41.842
    - 43.345
- guidance:
    lookahead: 3.354
    gamma: 0.04365
  controller:
    wc: 1.57
    wo_ratio: 2.263
  tuning:
    f1_depth_aae_cm: 2.3849
    f2_slew_deg_s: 43.069
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.9014
    depth_aae_cm_std: 0.051979
    depth_sde_cm: 2.804
    depth_sde_cm_std: 0.073147
    depth_mae_cm: 8.9089
    depth_mae_cm_std: 0.48364
    pitch_aae_deg: 0.23429
    pitch_aae_deg_std: 0.019723
    elevator_iaci_deg_s: 405.99
    elevator_iaci_deg_s_std: 0.9942
    elevator_sdci_deg: 3.1531
    elevator_sdci_deg_std: 0.061521
    slew_deg_s: 43.807
    slew_deg_s_std: 0.91553
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.8719
    - 1.8299
    - 1.8695
    - 2.006
    - 1.8906
    - 1.8266
    - 1.924
    - 1.9369
    - 1.9326
    - 1.9263
    seeds_slew_deg_s:
    - 44.393
    - 44.394
    - 42.202
    - 42.889
    - 44.953
    - 43.912
    - 43.463
    - 44.992
    - 42.676
    - 44.194
- guidance:
    lookahead: 3.386
    gamma: 0.04366
  controller:
    wc: 1.536
    wo_ratio: 2.514
  tuning:
    f1_depth_aae_cm: 2.3621
    f2_slew_deg_s: 49.531
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.8896
    depth_aae_cm_std: 0.055052
    depth_sde_cm: 2.8369
    depth_sde_cm_std: 0.075941
    depth_mae_cm: 9.0915
    depth_mae_cm_std: 0.48678
    pitch_aae_deg: 0.2286
    pitch_aae_deg_std: 0.019668
    elevator_iaci_deg_s: 408.46
    elevator_iaci_deg_s_std: 1.1645
    elevator_sdci_deg: 3.4702
    elevator_sdci_deg_std: 0.066773
    slew_deg_s: 50.253
    slew_deg_s_std: 1.0174
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.857
    - 1.8143
    - 1.8715
    - 2.024
    - 1.8787
    - 1.8296
    - 1.8923
    - 1.9129
    - 1.9193
    - 1.8966
    seeds_slew_deg_s:
    - 51.022
    - 50.789
    - 48.289
    - 49.298
    - 51.488
    - 50.415
    - 49.828
    - 51.489
    - 49.16
    - 50.752
- guidance:
    lookahead: 3.015
    gamma: 0.04366
  controller:
    wc: 1.408
    wo_ratio: 2.944
  tuning:
    f1_depth_aae_cm: 2.3257
    f2_slew_deg_s: 52.775
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.8407
    depth_aae_cm_std: 0.062833
    depth_sde_cm: 2.6054
    depth_sde_cm_std: 0.066711
    depth_mae_cm: 8.3777
    depth_mae_cm_std: 0.51374
    pitch_aae_deg: 0.23153
    pitch_aae_deg_std: 0.021186
    elevator_iaci_deg_s: 409.81
    elevator_iaci_deg_s_std: 1.2176
    elevator_sdci_deg: 3.6
    elevator_sdci_deg_std: 0.067614
    slew_deg_s: 53.469
    slew_deg_s_std: 1.0552
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.8065
    - 1.7404
    - 1.8092
    - 1.9903
    - 1.8529
    - 1.8094
    - 1.8557
    - 1.8418
    - 1.8911
    - 1.8095
    seeds_slew_deg_s:
    - 54.308
    - 53.957
    - 51.364
    - 52.472
    - 54.726
    - 53.676
    - 53.014
    - 54.708
    - 52.429
    - 54.035
- guidance:
    lookahead: 3.015
    gamma: 0.04366
  controller:
    wc: 1.435
    wo_ratio: 2.942
  tuning:
    f1_depth_aae_cm: 2.1984
    f2_slew_deg_s: 55.528
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.8368
    depth_aae_cm_std: 0.065896
    depth_sde_cm: 2.6093
    depth_sde_cm_std: 0.065649
    depth_mae_cm: 8.4335
    depth_mae_cm_std: 0.52667
    pitch_aae_deg: 0.23386
    pitch_aae_deg_std: 0.021097
    elevator_iaci_deg_s: 411.42
    elevator_iaci_deg_s_std: 1.2834
    elevator_sdci_deg: 3.7382
    elevator_sdci_deg_std: 0.069708
    slew_deg_s: 56.154
    slew_deg_s_std: 1.0964
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.8061
    - 1.7391
    - 1.8024
    - 2.0
    - 1.8486
    - 1.8068
    - 1.8448
    - 1.8291
    - 1.8891
    - 1.8016
    seeds_slew_deg_s:
    - 57.065
    - 56.635
    - 53.911
    - 55.106
    - 57.407
    - 56.385
    - 55.671
    - 57.401
    - 55.153
    - 56.799
- guidance:
    lookahead: 2.967
    gamma: 0.04911
  controller:
    wc: 1.622
    wo_ratio: 2.486
  tuning:
    f1_depth_aae_cm: 2.1696
    f2_slew_deg_s: 56.309
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.689
    depth_aae_cm_std: 0.057571
    depth_sde_cm: 2.4815
    depth_sde_cm_std: 0.066939
    depth_mae_cm: 8.1907
    depth_mae_cm_std: 0.50026
    pitch_aae_deg: 0.23518
    pitch_aae_deg_std: 0.021006
    elevator_iaci_deg_s: 412.45
    elevator_iaci_deg_s_std: 1.3617
    elevator_sdci_deg: 3.8203
    elevator_sdci_deg_std: 0.072273
    slew_deg_s: 56.919
    slew_deg_s_std: 1.1153
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.6733
    - 1.6094
    - 1.6466
    - 1.8371
    - 1.7018
    - 1.6451
    - 1.6996
    - 1.6896
    - 1.7108
    - 1.6763
    seeds_slew_deg_s:
    - 57.877
    - 57.44
    - 54.629
    - 55.841
    - 58.162
    - 57.159
    - 56.415
    - 58.148
    - 55.915
    - 57.605
- guidance:
    lookahead: 3.126
    gamma: 0.04998
  controller:
    wc: 1.495
    wo_ratio: 2.97
  tuning:
    f1_depth_aae_cm: 2.063
    f2_slew_deg_s: 63.039
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.6869
    depth_aae_cm_std: 0.079976
    depth_sde_cm: 2.5602
    depth_sde_cm_std: 0.086219
    depth_mae_cm: 8.4703
    depth_mae_cm_std: 0.58066
    pitch_aae_deg: 0.24384
    pitch_aae_deg_std: 0.019659
    elevator_iaci_deg_s: 416.8
    elevator_iaci_deg_s_std: 1.5652
    elevator_sdci_deg: 4.1105
    elevator_sdci_deg_std: 0.076453
    slew_deg_s: 63.454
    slew_deg_s_std: 1.2155
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.6559
    - 1.6099
    - 1.6934
    - 1.9149
    - 1.6658
    - 1.6362
    - 1.6651
    - 1.6779
    - 1.6998
    - 1.6504
    seeds_slew_deg_s:
    - 64.57
    - 63.938
    - 60.826
    - 62.364
    - 64.686
    - 63.711
    - 62.85
    - 64.766
    - 62.539
    - 64.286
- guidance:
    lookahead: 3.126
    gamma: 0.05295
  controller:
    wc: 1.548
    wo_ratio: 2.939
  tuning:
    f1_depth_aae_cm: 2.0469
    f2_slew_deg_s: 67.719
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.6298
    depth_aae_cm_std: 0.090897
    depth_sde_cm: 2.5078
    depth_sde_cm_std: 0.094654
    depth_mae_cm: 8.4028
    depth_mae_cm_std: 0.59589
    pitch_aae_deg: 0.25333
    pitch_aae_deg_std: 0.018601
    elevator_iaci_deg_s: 420.97
    elevator_iaci_deg_s_std: 1.7006
    elevator_sdci_deg: 4.3396
    elevator_sdci_deg_std: 0.08042
    slew_deg_s: 67.846
    slew_deg_s_std: 1.3153
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.6021
    - 1.5547
    - 1.6713
    - 1.8861
    - 1.5948
    - 1.5648
    - 1.622
    - 1.5959
    - 1.6222
    - 1.5842
    seeds_slew_deg_s:
    - 69.117
    - 68.376
    - 64.917
    - 66.752
    - 69.046
    - 68.121
    - 67.133
    - 69.255
    - 66.973
    - 68.771
- guidance:
    lookahead: 3.127
    gamma: 0.05278
  controller:
    wc: 1.548
    wo_ratio: 2.939
  tuning:
    f1_depth_aae_cm: 2.0361
    f2_slew_deg_s: 67.72
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.6327
    depth_aae_cm_std: 0.090658
    depth_sde_cm: 2.5112
    depth_sde_cm_std: 0.094381
    depth_mae_cm: 8.4109
    depth_mae_cm_std: 0.59557
    pitch_aae_deg: 0.25332
    pitch_aae_deg_std: 0.018597
    elevator_iaci_deg_s: 420.97
    elevator_iaci_deg_s_std: 1.7005
    elevator_sdci_deg: 4.3396
    elevator_sdci_deg_std: 0.08042
    slew_deg_s: 67.846
    slew_deg_s_std: 1.3153
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.6053
    - 1.5574
    - 1.673
    - 1.8886
    - 1.598
    - 1.5685
    - 1.6239
    - 1.5992
    - 1.6262
    - 1.5873
    seeds_slew_deg_s:
    - 69.118
    - 68.376
    - 64.917
    - 66.752
    - 69.046
    - 68.121
    - 67.133
    - 69.255
    - 66.973
    - 68.771
- guidance:
    lookahead: 3.331
    gamma: 0.05331
  controller:
    wc: 1.617
    wo_ratio: 2.945
  tuning:
    f1_depth_aae_cm: 2.0181
    f2_slew_deg_s: 75.773
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.6737
    depth_aae_cm_std: 0.11758
    depth_sde_cm: 2.6173
    depth_sde_cm_std: 0.11092
    depth_mae_cm: 8.766
    depth_mae_cm_std: 0.63335
    pitch_aae_deg: 0.27621
    pitch_aae_deg_std: 0.018056
    elevator_iaci_deg_s: 429.5
    elevator_iaci_deg_s_std: 1.848
    elevator_sdci_deg: 4.7252
    elevator_sdci_deg_std: 0.08618
    slew_deg_s: 75.356
    slew_deg_s_std: 1.4784
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.6498
    - 1.6314
    - 1.7582
    - 1.9924
    - 1.6026
    - 1.586
    - 1.6763
    - 1.5728
    - 1.6566
    - 1.611
    seeds_slew_deg_s:
    - 76.848
    - 75.938
    - 71.982
    - 74.223
    - 76.606
    - 75.544
    - 74.423
    - 76.984
    - 74.654
    - 76.36
- guidance:
    lookahead: 3.331
    gamma: 0.05459
  controller:
    wc: 1.617
    wo_ratio: 2.945
  tuning:
    f1_depth_aae_cm: 2.0049
    f2_slew_deg_s: 75.779
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.6576
    depth_aae_cm_std: 0.11966
    depth_sde_cm: 2.5962
    depth_sde_cm_std: 0.11346
    depth_mae_cm: 8.7174
    depth_mae_cm_std: 0.63675
    pitch_aae_deg: 0.27628
    pitch_aae_deg_std: 0.018097
    elevator_iaci_deg_s: 429.5
    elevator_iaci_deg_s_std: 1.8481
    elevator_sdci_deg: 4.7252
    elevator_sdci_deg_std: 0.086186
    slew_deg_s: 75.356
    slew_deg_s_std: 1.4786
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.6297
    - 1.6189
    - 1.7486
    - 1.9784
    - 1.585
    - 1.5647
    - 1.67
    - 1.5536
    - 1.635
    - 1.5918
    seeds_slew_deg_s:
    - 76.848
    - 75.938
    - 71.981
    - 74.222
    - 76.607
    - 75.544
    - 74.424
    - 76.984
    - 74.654
    - 76.361
- guidance:
    lookahead: 3.036
    gamma: 0.05329
  controller:
    wc: 1.682
    wo_ratio: 2.855
  tuning:
    f1_depth_aae_cm: 1.779
    f2_slew_deg_s: 79.029
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.6085
    depth_aae_cm_std: 0.10136
    depth_sde_cm: 2.4449
    depth_sde_cm_std: 0.094591
    depth_mae_cm: 8.2741
    depth_mae_cm_std: 0.60529
    pitch_aae_deg: 0.28755
    pitch_aae_deg_std: 0.018508
    elevator_iaci_deg_s: 433.73
    elevator_iaci_deg_s_std: 1.9153
    elevator_sdci_deg: 4.8905
    elevator_sdci_deg_std: 0.087448
    slew_deg_s: 78.359
    slew_deg_s_std: 1.5286
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.6097
    - 1.5566
    - 1.6318
    - 1.8962
    - 1.5501
    - 1.5486
    - 1.5939
    - 1.527
    - 1.6156
    - 1.5552
    seeds_slew_deg_s:
    - 79.929
    - 78.861
    - 74.871
    - 77.199
    - 79.592
    - 78.484
    - 77.348
    - 80.128
    - 77.768
    - 79.41
- guidance:
    lookahead: 2.95
    gamma: 0.05329
  controller:
    wc: 1.691
    wo_ratio: 3.019
  tuning:
    f1_depth_aae_cm: 1.7697
    f2_slew_deg_s: 87.413
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.6116
    depth_aae_cm_std: 0.12385
    depth_sde_cm: 2.3874
    depth_sde_cm_std: 0.11941
    depth_mae_cm: 8.1114
    depth_mae_cm_std: 0.67852
    pitch_aae_deg: 0.33962
    pitch_aae_deg_std: 0.021965
    elevator_iaci_deg_s: 444.98
    elevator_iaci_deg_s_std: 2.0345
    elevator_sdci_deg: 5.2771
    elevator_sdci_deg_std: 0.090096
    slew_deg_s: 86.271
    slew_deg_s_std: 1.6412
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.6178
    - 1.5641
    - 1.626
    - 1.9569
    - 1.5616
    - 1.5365
    - 1.6112
    - 1.4785
    - 1.6264
    - 1.5369
    seeds_slew_deg_s:
    - 87.956
    - 86.672
    - 82.548
    - 85.077
    - 87.498
    - 86.292
    - 85.108
    - 88.337
    - 85.808
    - 87.413
- guidance:
    lookahead: 3.126
    gamma: 0.05846
  controller:
    wc: 1.718
    wo_ratio: 2.97
  tuning:
    f1_depth_aae_cm: 1.7152
    f2_slew_deg_s: 88.252
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.5831
    depth_aae_cm_std: 0.14108
    depth_sde_cm: 2.4141
    depth_sde_cm_std: 0.13945
    depth_mae_cm: 8.2433
    depth_mae_cm_std: 0.76413
    pitch_aae_deg: 0.34086
    pitch_aae_deg_std: 0.022028
    elevator_iaci_deg_s: 446.38
    elevator_iaci_deg_s_std: 2.0737
    elevator_sdci_deg: 5.3224
    elevator_sdci_deg_std: 0.090418
    slew_deg_s: 87.014
    slew_deg_s_std: 1.6536
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.5614
    - 1.5766
    - 1.639
    - 1.9613
    - 1.5053
    - 1.4901
    - 1.6237
    - 1.4238
    - 1.5684
    - 1.4811
    seeds_slew_deg_s:
    - 88.718
    - 87.387
    - 83.256
    - 85.817
    - 88.22
    - 87.046
    - 85.842
    - 89.108
    - 86.574
    - 88.169
- guidance:
    lookahead: 3.151
    gamma: 0.08633
  controller:
    wc: 2.533
    wo_ratio: 2.288
  tuning:
    f1_depth_aae_cm: 1.434
    f2_slew_deg_s: 128.25
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.5231
    depth_aae_cm_std: 0.15778
    depth_sde_cm: 2.1946
    depth_sde_cm_std: 0.2602
    depth_mae_cm: 7.6208
    depth_mae_cm_std: 1.3412
    pitch_aae_deg: 0.61064
    pitch_aae_deg_std: 0.040074
    elevator_iaci_deg_s: 533.76
    elevator_iaci_deg_s_std: 3.4677
    elevator_sdci_deg: 7.4403
    elevator_sdci_deg_std: 0.073432
    slew_deg_s: 123.88
    slew_deg_s_std: 2.0469
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.3058
    - 1.5796
    - 1.6211
    - 1.792
    - 1.5434
    - 1.4445
    - 1.7338
    - 1.3624
    - 1.3236
    - 1.5249
    seeds_slew_deg_s:
    - 123.53
    - 124.16
    - 118.56
    - 124.8
    - 124.45
    - 124.1
    - 122.43
    - 126.48
    - 125.12
    - 125.21
paper:
  tuning:
    f1_depth_aae_cm: 6.2283
    f2_slew_deg_s: 69.35
    violation: 0.0
  evaluation:
    depth_aae_cm: 4.7547
    depth_aae_cm_std: 0.18465
    depth_sde_cm: 3.2348
    depth_sde_cm_std: 0.10301
    depth_mae_cm: 10.256
    depth_mae_cm_std: 0.69256
    pitch_aae_deg: 0.30984
    pitch_aae_deg_std: 0.027446
    elevator_iaci_deg_s: 419.59
    elevator_iaci_deg_s_std: 1.504
    elevator_sdci_deg: 4.2691
    elevator_sdci_deg_std: 0.076093
    slew_deg_s: 69.764
    slew_deg_s_std: 1.3614
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 4.542
    - 4.4842
    - 4.6952
    - 5.1172
    - 4.6786
    - 4.8214
    - 4.7815
    - 4.7018
    - 5.0216
    - 4.704
    seeds_slew_deg_s:
    - 70.983
    - 70.294
    - 66.672
    - 68.695
    - 71.163
    - 69.96
    - 69.034
    - 71.223
    - 68.973
    - 70.645
restarts:
- seed: 0
  sims: 1600
  hypervolume: 3.489
  front:
  - - 909.0
    - 0.11438
  - - 883.53
    - 0.11567
  - - 833.16
    - 0.11572
  - - 802.04
    - 0.11614
  - - 775.2
    - 0.1187
  - - 767.0
    - 0.11998
  - - 665.07
    - 0.12054
  - - 630.5
    - 0.14784
  - - 246.8
    - 0.35406
  - - 227.46
    - 0.35829
  - - 199.63
    - 0.38071
  - - 133.45
    - 0.39283
  - - 111.02
    - 0.41302
  - - 13.378
    - 4.0833
  - - 7.9443
    - 8.3028
  - - 6.5894
    - 14.864
  - - 6.5048
    - 16.047
  - - 6.32
    - 19.597
  - - 3.419
    - 20.682
  - - 3.3482
    - 25.884
  - - 3.1501
    - 33.198
  - - 2.5151
    - 33.368
  - - 2.5099
    - 42.27
  - - 2.3848
    - 43.094
  - - 2.3742
    - 55.624
  - - 2.3417
    - 57.766
  - - 2.0612
    - 63.099
  - - 2.0457
    - 67.745
  - - 2.0357
    - 67.746
  - - 2.0201
    - 83.991
  - - 1.7159
    - 88.216
  - - 1.4341
    - 128.23
- seed: 1
  sims: 1600
  hypervolume: 3.2149
  front:
  - - 790.17
    - 0.17568
  - - 780.33
    - 0.17806
  - - 287.85
    - 0.28568
  - - 281.96
    - 0.30348
  - - 249.25
    - 0.39236
  - - 197.5
    - 0.57667
  - - 170.79
    - 0.65255
  - - 145.86
    - 0.65883
  - - 127.55
    - 0.84065
  - - 103.49
    - 0.85794
  - - 77.663
    - 1.2087
  - - 55.385
    - 1.8406
  - - 45.256
    - 3.7712
  - - 40.437
    - 5.0096
  - - 12.95
    - 5.972
  - - 8.6834
    - 7.5581
  - - 5.264
    - 10.037
  - - 4.5187
    - 13.954
  - - 4.4674
    - 13.961
  - - 2.6955
    - 35.442
  - - 2.681
    - 40.284
  - - 2.5899
    - 40.343
  - - 2.5268
    - 46.972
  - - 2.3613
    - 49.573
  - - 2.3244
    - 52.805
  - - 2.1985
    - 55.53
  - - 2.1682
    - 56.34
  - - 2.1413
    - 65.837
  - - 2.0172
    - 75.828
  - - 2.0041
    - 75.834
  - - 1.7792
    - 79.017
  - - 1.7696
    - 87.391
- seed: 2
  sims: 1600
  hypervolume: 9.4061
  front:
  - - 1002.6
    - 0.11329
  - - 983.74
    - 0.11421
  - - 968.42
    - 0.1145
  - - 944.05
    - 0.11452
  - - 907.48
    - 0.11463
  - - 904.96
    - 0.11496
  - - 728.25
    - 0.11521
  - - 708.32
    - 0.11552
  - - 691.56
    - 0.1177
  - - 646.54
    - 0.11793
  - - 625.71
    - 0.12406
  - - 590.04
    - 0.128
  - - 587.28
    - 0.13301
  - - 358.46
    - 0.29284
  - - 345.3
    - 0.30662
  - - 336.2
    - 0.31366
  - - 319.03
    - 0.31633
  - - 313.14
    - 0.36179
  - - 231.73
    - 0.36873
  - - 201.67
    - 0.36983
  - - 180.66
    - 0.37117
  - - 169.32
    - 0.37217
  - - 10.718
    - 4.5832
  - - 6.4239
    - 7.3698
  - - 4.1919
    - 14.023
  - - 3.9133
    - 16.094
  - - 3.6337
    - 19.289
  - - 3.163
    - 158.86
  - - 2.9367
    - 178.14
  - - 2.8655
    - 178.84
  - - 2.863
    - 184.25
  - - 2.7677
    - 193.53
provenance:
  command: timing test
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
    controller.wc:
    - 0.1
    - 10.0
    - log
    controller.wo_ratio:
    - 2.0
    - 20.0
    - log
  hypervolume_reference:
  - 10.0
  - 10.0
  code_version:
    depthbench: 0.1.0
    git_commit: d6d2524df515d32cf4820749efe67f94377c2223
    git_dirty: false
  date: '2026-12-17T17:04:36Z'
  wall_seconds: 146.49
  simulation_seconds: 151.08
