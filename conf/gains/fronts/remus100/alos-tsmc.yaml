# Tracking-effort front, written by depthbench-tune --fronts (docs/tuning.md); do not edit by hand.
# points: the rounded front (tuning objectives f1, f2; evaluation means over seeds 0-9);
# gains=tuned selects from it (tuned_effort=<deg/s>).
plant: remus100
guidance: alos
controller: tsmc
points:
- guidance:
    lookahead: 0.8804
    gamma: 0.009128
  controller:
    beta: 0.004771
    k: 0.01015
    phi: 99.91
  tuning:
    f1_depth_aae_cm: 1345.1
    f2_slew_deg_s: 0.17057
    violation: 0.0
  evaluation:
    depth_aae_cm: 1192.9
    depth_aae_cm_std: 5.6775
    depth_sde_cm: 624.32
    depth_sde_cm_std: 2.9607
    depth_mae_cm: 2447.8
    depth_mae_cm_std: 20.515
    pitch_aae_deg: 117.5
    pitch_aae_deg_std: 0.11122
    elevator_iaci_deg_s: 522.8
    elevator_iaci_deg_s_std: 0.035878
    elevator_sdci_deg: 0.055705
    elevator_sdci_deg_std: 0.00066116
    slew_deg_s: 0.17056
    slew_deg_s_std: 0.0054399
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 1197.0
    - 1197.1
    - 1185.4
    - 1199.3
    - 1191.7
    - 1197.3
    - 1199.1
    - 1192.5
    - 1184.8
    - 1184.8
    seeds_slew_deg_s:
    - 0.16866
    - 0.18299
    - 0.17041
    - 0.16198
    - 0.17157
    - 0.171
    - 0.17194
    - 0.17499
    - 0.16571
    - 0.16632
- guidance:
    lookahead: 1.995
    gamma: 0.00914
  controller:
    beta: 0.01053
    k: 0.01439
    phi: 58.48
  tuning:
    f1_depth_aae_cm: 1329.1
    f2_slew_deg_s: 0.29851
    violation: 0.0
  evaluation:
    depth_aae_cm: 1138.7
    depth_aae_cm_std: 28.264
    depth_sde_cm: 612.75
    depth_sde_cm_std: 5.7877
    depth_mae_cm: 2270.4
    depth_mae_cm_std: 155.38
    pitch_aae_deg: 108.15
    pitch_aae_deg_std: 1.6035
    elevator_iaci_deg_s: 522.02
    elevator_iaci_deg_s_std: 0.1699
    elevator_sdci_deg: 0.1048
    elevator_sdci_deg_std: 0.0020628
    slew_deg_s: 0.31008
    slew_deg_s_std: 0.018141
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 1131.5
    - 1112.0
    - 1098.8
    - 1123.6
    - 1176.7
    - 1117.9
    - 1116.2
    - 1163.7
    - 1172.4
    - 1174.2
    seeds_slew_deg_s:
    - 0.33308
    - 0.332
    - 0.28804
    - 0.29985
    - 0.29487
    - 0.31721
    - 0.32825
    - 0.3266
    - 0.28629
    - 0.29458
- guidance:
    lookahead: 0.6178
    gamma: 0.01096
  controller:
    beta: 0.02183
    k: 0.0126
    phi: 97.6
  tuning:
    f1_depth_aae_cm: 1312.5
    f2_slew_deg_s: 0.50958
    violation: 0.0
  evaluation:
    depth_aae_cm: 1099.6
    depth_aae_cm_std: 41.022
    depth_sde_cm: 609.64
    depth_sde_cm_std: 11.497
    depth_mae_cm: 2195.2
    depth_mae_cm_std: 166.81
    pitch_aae_deg: 116.89
    pitch_aae_deg_std: 1.5056
    elevator_iaci_deg_s: 522.1
    elevator_iaci_deg_s_std: 0.24908
    elevator_sdci_deg: 0.18757
    elevator_sdci_deg_std: 0.0023382
    slew_deg_s: 0.51192
    slew_deg_s_std: 0.033468
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 1116.4
    - 1064.0
    - 1046.8
    - 1078.1
    - 1151.9
    - 1052.9
    - 1060.1
    - 1132.8
    - 1145.2
    - 1148.2
    seeds_slew_deg_s:
    - 0.55584
    - 0.54322
    - 0.45699
    - 0.4999
    - 0.51424
    - 0.49049
    - 0.50102
    - 0.57197
    - 0.48257
    - 0.50299
- guidance:
    lookahead: 0.5621
    gamma: 0.1219
  controller:
    beta: 0.01592
    k: 0.01104
    phi: 10.58
  tuning:
    f1_depth_aae_cm: 1282.2
    f2_slew_deg_s: 0.5725
    violation: 0.0
  evaluation:
    depth_aae_cm: 1025.9
    depth_aae_cm_std: 2.6292
    depth_sde_cm: 583.67
    depth_sde_cm_std: 1.1841
    depth_mae_cm: 1982.6
    depth_mae_cm_std: 2.7809
    pitch_aae_deg: 115.45
    pitch_aae_deg_std: 0.029236
    elevator_iaci_deg_s: 518.41
    elevator_iaci_deg_s_std: 0.086624
    elevator_sdci_deg: 0.18219
    elevator_sdci_deg_std: 0.0011712
    slew_deg_s: 0.55924
    slew_deg_s_std: 0.025593
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 1027.7
    - 1024.4
    - 1021.7
    - 1024.1
    - 1029.3
    - 1024.4
    - 1022.7
    - 1028.7
    - 1026.6
    - 1029.1
    seeds_slew_deg_s:
    - 0.57299
    - 0.60652
    - 0.52336
    - 0.5252
    - 0.57695
    - 0.56393
    - 0.56984
    - 0.57129
    - 0.52646
    - 0.55585
- guidance:
    lookahead: 0.6172
    gamma: 0.01723
  controller:
    beta: 0.001047
    k: 0.01015
    phi: 0.0185
  tuning:
    f1_depth_aae_cm: 1249.3
    f2_slew_deg_s: 0.62501
    violation: 0.0
  evaluation:
    depth_aae_cm: 954.36
    depth_aae_cm_std: 5.5681
    depth_sde_cm: 572.75
    depth_sde_cm_std: 2.3335
    depth_mae_cm: 1952.7
    depth_mae_cm_std: 8.1186
    pitch_aae_deg: 114.58
    pitch_aae_deg_std: 0.095314
    elevator_iaci_deg_s: 518.25
    elevator_iaci_deg_s_std: 0.45791
    elevator_sdci_deg: 0.34261
    elevator_sdci_deg_std: 0.0020426
    slew_deg_s: 0.67084
    slew_deg_s_std: 0.061876
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 955.83
    - 951.01
    - 957.12
    - 951.56
    - 963.81
    - 942.18
    - 957.42
    - 958.26
    - 956.02
    - 950.33
    seeds_slew_deg_s:
    - 0.62288
    - 0.70603
    - 0.70167
    - 0.63085
    - 0.66297
    - 0.74992
    - 0.61006
    - 0.77296
    - 0.56368
    - 0.68743
- guidance:
    lookahead: 0.6151
    gamma: 0.01807
  controller:
    beta: 0.001786
    k: 0.01015
    phi: 0.01785
  tuning:
    f1_depth_aae_cm: 1235.7
    f2_slew_deg_s: 0.65208
    violation: 0.0
  evaluation:
    depth_aae_cm: 937.14
    depth_aae_cm_std: 3.7712
    depth_sde_cm: 567.84
    depth_sde_cm_std: 1.9495
    depth_mae_cm: 1925.8
    depth_mae_cm_std: 8.1661
    pitch_aae_deg: 114.3
    pitch_aae_deg_std: 0.085143
    elevator_iaci_deg_s: 517.17
    elevator_iaci_deg_s_std: 0.38811
    elevator_sdci_deg: 0.34284
    elevator_sdci_deg_std: 0.0021782
    slew_deg_s: 0.75121
    slew_deg_s_std: 0.059911
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 936.93
    - 931.82
    - 936.43
    - 935.67
    - 945.54
    - 932.76
    - 935.96
    - 941.62
    - 937.17
    - 937.44
    seeds_slew_deg_s:
    - 0.68604
    - 0.69958
    - 0.717
    - 0.76032
    - 0.74116
    - 0.85779
    - 0.7401
    - 0.80302
    - 0.67156
    - 0.83556
- guidance:
    lookahead: 0.6155
    gamma: 0.426
  controller:
    beta: 0.02173
    k: 0.01005
    phi: 0.003123
  tuning:
    f1_depth_aae_cm: 1063.6
    f2_slew_deg_s: 0.65234
    violation: 0.0
  evaluation:
    depth_aae_cm: 721.43
    depth_aae_cm_std: 2.8007
    depth_sde_cm: 509.34
    depth_sde_cm_std: 1.4709
    depth_mae_cm: 1619.3
    depth_mae_cm_std: 7.1824
    pitch_aae_deg: 109.11
    pitch_aae_deg_std: 0.13038
    elevator_iaci_deg_s: 502.95
    elevator_iaci_deg_s_std: 0.30308
    elevator_sdci_deg: 0.24925
    elevator_sdci_deg_std: 0.011294
    slew_deg_s: 0.73823
    slew_deg_s_std: 0.069627
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 716.94
    - 725.02
    - 720.14
    - 721.78
    - 725.99
    - 722.09
    - 719.88
    - 720.7
    - 717.8
    - 723.93
    seeds_slew_deg_s:
    - 0.64901
    - 0.91712
    - 0.73611
    - 0.72121
    - 0.72372
    - 0.77248
    - 0.76693
    - 0.67879
    - 0.68963
    - 0.72728
- guidance:
    lookahead: 0.8264
    gamma: 0.6119
  controller:
    beta: 0.02361
    k: 0.01002
    phi: 0.2981
  tuning:
    f1_depth_aae_cm: 1061.9
    f2_slew_deg_s: 0.659
    violation: 0.0
  evaluation:
    depth_aae_cm: 722.29
    depth_aae_cm_std: 2.4914
    depth_sde_cm: 507.44
    depth_sde_cm_std: 1.2755
    depth_mae_cm: 1637.2
    depth_mae_cm_std: 6.6255
    pitch_aae_deg: 106.33
    pitch_aae_deg_std: 0.13287
    elevator_iaci_deg_s: 502.65
    elevator_iaci_deg_s_std: 0.17053
    elevator_sdci_deg: 0.25445
    elevator_sdci_deg_std: 0.007478
    slew_deg_s: 0.73496
    slew_deg_s_std: 0.046505
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 718.92
    - 725.32
    - 721.09
    - 721.87
    - 727.75
    - 722.51
    - 721.41
    - 720.91
    - 719.77
    - 723.33
    seeds_slew_deg_s:
    - 0.70683
    - 0.85301
    - 0.73917
    - 0.72267
    - 0.73419
    - 0.77604
    - 0.72445
    - 0.69875
    - 0.67753
    - 0.71696
- guidance:
    lookahead: 0.7199
    gamma: 0.5603
  controller:
    beta: 0.02361
    k: 0.01075
    phi: 0.2761
  tuning:
    f1_depth_aae_cm: 1041.4
    f2_slew_deg_s: 0.66953
    violation: 0.0
  evaluation:
    depth_aae_cm: 698.04
    depth_aae_cm_std: 2.6503
    depth_sde_cm: 501.69
    depth_sde_cm_std: 1.3948
    depth_mae_cm: 1608.6
    depth_mae_cm_std: 6.8973
    pitch_aae_deg: 106.72
    pitch_aae_deg_std: 0.15035
    elevator_iaci_deg_s: 501.35
    elevator_iaci_deg_s_std: 0.19422
    elevator_sdci_deg: 0.26062
    elevator_sdci_deg_std: 0.0083445
    slew_deg_s: 0.7572
    slew_deg_s_std: 0.051219
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 694.52
    - 701.58
    - 696.64
    - 697.54
    - 703.39
    - 698.58
    - 697.43
    - 696.52
    - 694.9
    - 699.34
    seeds_slew_deg_s:
    - 0.72642
    - 0.88628
    - 0.76718
    - 0.75712
    - 0.74486
    - 0.79543
    - 0.75107
    - 0.7225
    - 0.68489
    - 0.73621
- guidance:
    lookahead: 0.8804
    gamma: 0.00923
  controller:
    beta: 0.03018
    k: 0.01015
    phi: 0.001079
  tuning:
    f1_depth_aae_cm: 1037.4
    f2_slew_deg_s: 0.73128
    violation: 0.0
  evaluation:
    depth_aae_cm: 689.58
    depth_aae_cm_std: 2.4084
    depth_sde_cm: 501.18
    depth_sde_cm_std: 1.3576
    depth_mae_cm: 1628.5
    depth_mae_cm_std: 6.7226
    pitch_aae_deg: 103.96
    pitch_aae_deg_std: 0.15756
    elevator_iaci_deg_s: 501.41
    elevator_iaci_deg_s_std: 0.15776
    elevator_sdci_deg: 0.29439
    elevator_sdci_deg_std: 0.0048499
    slew_deg_s: 0.76485
    slew_deg_s_std: 0.039044
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 686.74
    - 691.83
    - 688.48
    - 686.04
    - 692.69
    - 692.02
    - 691.23
    - 690.31
    - 686.16
    - 690.3
    seeds_slew_deg_s:
    - 0.75788
    - 0.8109
    - 0.73027
    - 0.73384
    - 0.7429
    - 0.84501
    - 0.77169
    - 0.77186
    - 0.70414
    - 0.77999
- guidance:
    lookahead: 0.6975
    gamma: 0.009098
  controller:
    beta: 0.02857
    k: 0.01286
    phi: 0.03148
  tuning:
    f1_depth_aae_cm: 970.54
    f2_slew_deg_s: 0.74033
    violation: 0.0
  evaluation:
    depth_aae_cm: 637.05
    depth_aae_cm_std: 2.5492
    depth_sde_cm: 485.11
    depth_sde_cm_std: 0.97951
    depth_mae_cm: 1576.9
    depth_mae_cm_std: 7.4965
    pitch_aae_deg: 103.16
    pitch_aae_deg_std: 0.25582
    elevator_iaci_deg_s: 497.71
    elevator_iaci_deg_s_std: 0.22272
    elevator_sdci_deg: 0.34251
    elevator_sdci_deg_std: 0.0081911
    slew_deg_s: 0.87
    slew_deg_s_std: 0.047406
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 636.12
    - 639.65
    - 633.74
    - 636.87
    - 639.24
    - 637.57
    - 641.94
    - 633.31
    - 635.19
    - 636.89
    seeds_slew_deg_s:
    - 0.95714
    - 0.91214
    - 0.80345
    - 0.88733
    - 0.85386
    - 0.88907
    - 0.85017
    - 0.84579
    - 0.79572
    - 0.90538
- guidance:
    lookahead: 1.467
    gamma: 0.01222
  controller:
    beta: 0.02438
    k: 0.01584
    phi: 0.02081
  tuning:
    f1_depth_aae_cm: 959.01
    f2_slew_deg_s: 0.84212
    violation: 0.0
  evaluation:
    depth_aae_cm: 669.6
    depth_aae_cm_std: 4.3724
    depth_sde_cm: 486.74
    depth_sde_cm_std: 2.0932
    depth_mae_cm: 1680.9
    depth_mae_cm_std: 8.807
    pitch_aae_deg: 95.918
    pitch_aae_deg_std: 0.30435
    elevator_iaci_deg_s: 492.83
    elevator_iaci_deg_s_std: 0.42349
    elevator_sdci_deg: 0.38145
    elevator_sdci_deg_std: 0.013007
    slew_deg_s: 0.96326
    slew_deg_s_std: 0.094856
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 672.9
    - 677.42
    - 669.44
    - 669.8
    - 668.04
    - 667.58
    - 670.01
    - 659.19
    - 670.1
    - 671.54
    seeds_slew_deg_s:
    - 1.038
    - 1.0938
    - 0.75395
    - 0.99936
    - 0.97834
    - 0.87921
    - 1.0431
    - 1.0205
    - 0.92479
    - 0.90154
- guidance:
    lookahead: 0.6881
    gamma: 0.02756
  controller:
    beta: 0.02927
    k: 0.02979
    phi: 0.001177
  tuning:
    f1_depth_aae_cm: 764.64
    f2_slew_deg_s: 0.8475
    violation: 0.0
  evaluation:
    depth_aae_cm: 471.32
    depth_aae_cm_std: 3.3087
    depth_sde_cm: 373.76
    depth_sde_cm_std: 2.6684
    depth_mae_cm: 1257.4
    depth_mae_cm_std: 12.273
    pitch_aae_deg: 93.873
    pitch_aae_deg_std: 0.30569
    elevator_iaci_deg_s: 477.93
    elevator_iaci_deg_s_std: 0.45049
    elevator_sdci_deg: 0.85642
    elevator_sdci_deg_std: 0.0092535
    slew_deg_s: 1.1458
    slew_deg_s_std: 0.12008
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 470.83
    - 473.76
    - 472.53
    - 478.45
    - 473.77
    - 469.86
    - 465.97
    - 470.17
    - 469.77
    - 468.08
    seeds_slew_deg_s:
    - 1.2838
    - 1.0643
    - 1.0724
    - 0.96416
    - 1.3007
    - 1.1339
    - 1.284
    - 1.0125
    - 1.0765
    - 1.2654
- guidance:
    lookahead: 0.6881
    gamma: 0.9875
  controller:
    beta: 0.02927
    k: 0.03097
    phi: 0.001177
  tuning:
    f1_depth_aae_cm: 699.09
    f2_slew_deg_s: 0.86349
    violation: 0.0
  evaluation:
    depth_aae_cm: 467.72
    depth_aae_cm_std: 6.2116
    depth_sde_cm: 370.99
    depth_sde_cm_std: 5.3043
    depth_mae_cm: 1261.7
    depth_mae_cm_std: 17.049
    pitch_aae_deg: 93.235
    pitch_aae_deg_std: 0.6041
    elevator_iaci_deg_s: 476.74
    elevator_iaci_deg_s_std: 0.43911
    elevator_sdci_deg: 0.89263
    elevator_sdci_deg_std: 0.0071069
    slew_deg_s: 1.1104
    slew_deg_s_std: 0.092416
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 479.46
    - 474.49
    - 464.55
    - 473.19
    - 471.05
    - 461.89
    - 465.5
    - 462.76
    - 458.57
    - 465.75
    seeds_slew_deg_s:
    - 1.2958
    - 1.2046
    - 1.0423
    - 1.0569
    - 1.0203
    - 1.0689
    - 1.1553
    - 1.0198
    - 1.0353
    - 1.2052
- guidance:
    lookahead: 0.6881
    gamma: 0.9875
  controller:
    beta: 0.02927
    k: 0.03317
    phi: 0.08847
  tuning:
    f1_depth_aae_cm: 671.95
    f2_slew_deg_s: 1.1259
    violation: 0.0
  evaluation:
    depth_aae_cm: 460.65
    depth_aae_cm_std: 3.0225
    depth_sde_cm: 366.04
    depth_sde_cm_std: 2.9351
    depth_mae_cm: 1244.3
    depth_mae_cm_std: 6.1151
    pitch_aae_deg: 92.158
    pitch_aae_deg_std: 0.61598
    elevator_iaci_deg_s: 472.05
    elevator_iaci_deg_s_std: 1.4894
    elevator_sdci_deg: 0.91008
    elevator_sdci_deg_std: 0.026742
    slew_deg_s: 1.1353
    slew_deg_s_std: 0.090737
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 464.71
    - 459.64
    - 453.83
    - 462.51
    - 463.24
    - 457.09
    - 462.42
    - 460.39
    - 461.74
    - 460.92
    seeds_slew_deg_s:
    - 1.1974
    - 1.27
    - 1.0163
    - 1.0996
    - 1.0707
    - 1.1073
    - 1.0445
    - 1.3098
    - 1.1376
    - 1.1
- guidance:
    lookahead: 0.876
    gamma: 0.007166
  controller:
    beta: 0.03144
    k: 0.03723
    phi: 0.03649
  tuning:
    f1_depth_aae_cm: 647.72
    f2_slew_deg_s: 1.1661
    violation: 0.0
  evaluation:
    depth_aae_cm: 389.74
    depth_aae_cm_std: 2.5216
    depth_sde_cm: 325.13
    depth_sde_cm_std: 1.4292
    depth_mae_cm: 1100.6
    depth_mae_cm_std: 4.5394
    pitch_aae_deg: 79.533
    pitch_aae_deg_std: 0.58667
    elevator_iaci_deg_s: 465.71
    elevator_iaci_deg_s_std: 0.69818
    elevator_sdci_deg: 1.0319
    elevator_sdci_deg_std: 0.0092471
    slew_deg_s: 1.2213
    slew_deg_s_std: 0.13762
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 386.24
    - 390.84
    - 390.62
    - 395.31
    - 387.04
    - 389.3
    - 390.3
    - 391.43
    - 389.29
    - 387.0
    seeds_slew_deg_s:
    - 1.4891
    - 1.27
    - 1.024
    - 1.2441
    - 1.2009
    - 1.0995
    - 1.3794
    - 1.1336
    - 1.0734
    - 1.2989
- guidance:
    lookahead: 0.6799
    gamma: 0.6324
  controller:
    beta: 0.02861
    k: 0.05512
    phi: 0.001028
  tuning:
    f1_depth_aae_cm: 487.78
    f2_slew_deg_s: 1.3324
    violation: 0.0
  evaluation:
    depth_aae_cm: 285.53
    depth_aae_cm_std: 7.5139
    depth_sde_cm: 229.82
    depth_sde_cm_std: 6.9667
    depth_mae_cm: 762.21
    depth_mae_cm_std: 19.467
    pitch_aae_deg: 81.923
    pitch_aae_deg_std: 1.0814
    elevator_iaci_deg_s: 442.72
    elevator_iaci_deg_s_std: 2.7109
    elevator_sdci_deg: 1.4635
    elevator_sdci_deg_std: 0.04156
    slew_deg_s: 1.912
    slew_deg_s_std: 0.29377
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 303.07
    - 285.87
    - 273.72
    - 286.42
    - 278.65
    - 283.14
    - 279.6
    - 290.23
    - 287.38
    - 287.21
    seeds_slew_deg_s:
    - 2.3129
    - 2.3517
    - 1.2562
    - 1.6828
    - 1.9692
    - 1.909
    - 1.8349
    - 1.883
    - 1.8839
    - 2.0365
- guidance:
    lookahead: 0.84
    gamma: 0.3916
  controller:
    beta: 0.08701
    k: 0.0736
    phi: 0.206
  tuning:
    f1_depth_aae_cm: 257.85
    f2_slew_deg_s: 2.7566
    violation: 0.0
  evaluation:
    depth_aae_cm: 94.691
    depth_aae_cm_std: 8.4029
    depth_sde_cm: 79.4
    depth_sde_cm_std: 5.5686
    depth_mae_cm: 247.74
    depth_mae_cm_std: 12.157
    pitch_aae_deg: 55.778
    pitch_aae_deg_std: 1.5915
    elevator_iaci_deg_s: 417.16
    elevator_iaci_deg_s_std: 3.4656
    elevator_sdci_deg: 2.1527
    elevator_sdci_deg_std: 0.04018
    slew_deg_s: 2.9266
    slew_deg_s_std: 0.33582
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 96.945
    - 92.685
    - 101.52
    - 96.23
    - 81.281
    - 98.515
    - 98.591
    - 104.45
    - 99.804
    - 76.89
    seeds_slew_deg_s:
    - 2.9972
    - 3.1232
    - 2.2291
    - 2.9008
    - 3.3218
    - 3.1832
    - 2.6469
    - 2.9489
    - 2.5738
    - 3.341
- guidance:
    lookahead: 0.7868
    gamma: 0.01075
  controller:
    beta: 0.08417
    k: 0.1213
    phi: 2.712
  tuning:
    f1_depth_aae_cm: 226.53
    f2_slew_deg_s: 3.8703
    violation: 0.0
  evaluation:
    depth_aae_cm: 112.56
    depth_aae_cm_std: 0.68734
    depth_sde_cm: 90.746
    depth_sde_cm_std: 0.65117
    depth_mae_cm: 286.11
    depth_mae_cm_std: 2.4706
    pitch_aae_deg: 57.703
    pitch_aae_deg_std: 0.16696
    elevator_iaci_deg_s: 417.12
    elevator_iaci_deg_s_std: 0.42366
    elevator_sdci_deg: 1.8716
    elevator_sdci_deg_std: 0.008592
    slew_deg_s: 3.9114
    slew_deg_s_std: 0.14705
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 112.31
    - 111.24
    - 112.37
    - 112.54
    - 113.64
    - 112.05
    - 113.47
    - 112.8
    - 112.07
    - 113.12
    seeds_slew_deg_s:
    - 4.0337
    - 4.1707
    - 3.7515
    - 3.6882
    - 3.8263
    - 3.9765
    - 4.029
    - 4.0078
    - 3.7628
    - 3.8675
- guidance:
    lookahead: 0.7859
    gamma: 0.01075
  controller:
    beta: 0.08698
    k: 0.1378
    phi: 2.712
  tuning:
    f1_depth_aae_cm: 182.36
    f2_slew_deg_s: 4.1487
    violation: 0.0
  evaluation:
    depth_aae_cm: 89.294
    depth_aae_cm_std: 0.64861
    depth_sde_cm: 68.406
    depth_sde_cm_std: 0.623
    depth_mae_cm: 207.81
    depth_mae_cm_std: 1.3828
    pitch_aae_deg: 52.672
    pitch_aae_deg_std: 0.11152
    elevator_iaci_deg_s: 417.87
    elevator_iaci_deg_s_std: 0.19935
    elevator_sdci_deg: 1.9379
    elevator_sdci_deg_std: 0.011892
    slew_deg_s: 4.2316
    slew_deg_s_std: 0.17457
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 90.492
    - 88.359
    - 89.563
    - 88.869
    - 89.718
    - 89.091
    - 88.983
    - 88.971
    - 90.214
    - 88.681
    seeds_slew_deg_s:
    - 4.3922
    - 4.5467
    - 4.0105
    - 4.1464
    - 4.013
    - 4.3434
    - 4.2751
    - 4.36
    - 4.0211
    - 4.2076
- guidance:
    lookahead: 0.5866
    gamma: 0.1175
  controller:
    beta: 0.04044
    k: 0.7545
    phi: 17.48
  tuning:
    f1_depth_aae_cm: 170.28
    f2_slew_deg_s: 5.2801
    violation: 0.0
  evaluation:
    depth_aae_cm: 64.802
    depth_aae_cm_std: 1.1319
    depth_sde_cm: 58.565
    depth_sde_cm_std: 1.0796
    depth_mae_cm: 188.63
    depth_mae_cm_std: 3.221
    pitch_aae_deg: 52.959
    pitch_aae_deg_std: 0.41094
    elevator_iaci_deg_s: 414.96
    elevator_iaci_deg_s_std: 0.76061
    elevator_sdci_deg: 2.4393
    elevator_sdci_deg_std: 0.043521
    slew_deg_s: 5.7121
    slew_deg_s_std: 0.22889
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 64.923
    - 62.811
    - 66.072
    - 64.722
    - 66.451
    - 65.091
    - 65.632
    - 65.33
    - 63.577
    - 63.408
    seeds_slew_deg_s:
    - 5.8509
    - 6.1663
    - 5.4077
    - 5.6598
    - 5.3195
    - 5.8858
    - 5.7549
    - 5.7929
    - 5.6296
    - 5.6537
- guidance:
    lookahead: 1.028
    gamma: 0.6145
  controller:
    beta: 0.0396
    k: 0.6964
    phi: 12.09
  tuning:
    f1_depth_aae_cm: 138.77
    f2_slew_deg_s: 6.4558
    violation: 0.0
  evaluation:
    depth_aae_cm: 64.692
    depth_aae_cm_std: 1.0637
    depth_sde_cm: 50.525
    depth_sde_cm_std: 0.80067
    depth_mae_cm: 163.23
    depth_mae_cm_std: 2.3456
    pitch_aae_deg: 45.044
    pitch_aae_deg_std: 0.3654
    elevator_iaci_deg_s: 409.29
    elevator_iaci_deg_s_std: 1.205
    elevator_sdci_deg: 3.234
    elevator_sdci_deg_std: 0.11251
    slew_deg_s: 7.3184
    slew_deg_s_std: 0.29213
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 63.567
    - 63.419
    - 66.496
    - 65.121
    - 65.675
    - 66.154
    - 63.907
    - 64.359
    - 63.62
    - 64.6
    seeds_slew_deg_s:
    - 7.5684
    - 7.8463
    - 6.9896
    - 7.0683
    - 7.1008
    - 7.4358
    - 7.5545
    - 7.4857
    - 7.2547
    - 6.8796
- guidance:
    lookahead: 1.034
    gamma: 0.12
  controller:
    beta: 0.02474
    k: 0.6964
    phi: 12.09
  tuning:
    f1_depth_aae_cm: 119.83
    f2_slew_deg_s: 7.5771
    violation: 0.0
  evaluation:
    depth_aae_cm: 55.124
    depth_aae_cm_std: 1.1547
    depth_sde_cm: 45.323
    depth_sde_cm_std: 0.88756
    depth_mae_cm: 135.27
    depth_mae_cm_std: 4.1167
    pitch_aae_deg: 39.192
    pitch_aae_deg_std: 0.40731
    elevator_iaci_deg_s: 410.0
    elevator_iaci_deg_s_std: 1.2957
    elevator_sdci_deg: 2.4461
    elevator_sdci_deg_std: 0.04871
    slew_deg_s: 8.3978
    slew_deg_s_std: 0.31011
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 57.022
    - 57.318
    - 53.753
    - 53.961
    - 55.215
    - 55.364
    - 54.785
    - 53.924
    - 54.993
    - 54.909
    seeds_slew_deg_s:
    - 8.5422
    - 9.1
    - 7.9934
    - 8.4171
    - 8.2522
    - 8.4613
    - 8.4673
    - 8.5009
    - 7.9087
    - 8.3353
- guidance:
    lookahead: 0.9207
    gamma: 0.0004714
  controller:
    beta: 0.2445
    k: 0.0784
    phi: 0.07114
  tuning:
    f1_depth_aae_cm: 101.78
    f2_slew_deg_s: 8.4917
    violation: 0.0
  evaluation:
    depth_aae_cm: 22.021
    depth_aae_cm_std: 2.9982
    depth_sde_cm: 13.59
    depth_sde_cm_std: 2.1555
    depth_mae_cm: 41.982
    depth_mae_cm_std: 5.8283
    pitch_aae_deg: 13.701
    pitch_aae_deg_std: 1.6673
    elevator_iaci_deg_s: 404.74
    elevator_iaci_deg_s_std: 3.4357
    elevator_sdci_deg: 3.0593
    elevator_sdci_deg_std: 0.064691
    slew_deg_s: 7.913
    slew_deg_s_std: 0.44277
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 22.827
    - 18.258
    - 22.269
    - 23.826
    - 18.177
    - 28.679
    - 19.912
    - 21.338
    - 20.544
    - 24.381
    seeds_slew_deg_s:
    - 7.4326
    - 8.7614
    - 7.5324
    - 7.6187
    - 8.0224
    - 7.911
    - 7.6983
    - 8.6317
    - 8.0415
    - 7.4801
- guidance:
    lookahead: 0.6973
    gamma: 0.0004791
  controller:
    beta: 0.2496
    k: 0.2849
    phi: 0.03167
  tuning:
    f1_depth_aae_cm: 15.592
    f2_slew_deg_s: 8.7361
    violation: 0.0
  evaluation:
    depth_aae_cm: 15.295
    depth_aae_cm_std: 1.1436
    depth_sde_cm: 15.878
    depth_sde_cm_std: 1.3822
    depth_mae_cm: 46.26
    depth_mae_cm_std: 3.5425
    pitch_aae_deg: 12.865
    pitch_aae_deg_std: 0.81318
    elevator_iaci_deg_s: 568.0
    elevator_iaci_deg_s_std: 4.9671
    elevator_sdci_deg: 8.3459
    elevator_sdci_deg_std: 0.03967
    slew_deg_s: 8.9276
    slew_deg_s_std: 0.67969
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 15.381
    - 12.85
    - 16.142
    - 16.796
    - 15.023
    - 15.608
    - 16.494
    - 15.874
    - 13.872
    - 14.906
    seeds_slew_deg_s:
    - 8.6843
    - 8.6396
    - 8.7078
    - 8.6156
    - 7.5937
    - 9.801
    - 9.2071
    - 8.872
    - 10.235
    - 8.9203
- guidance:
    lookahead: 0.8271
    gamma: 0.003513
  controller:
    beta: 0.2481
    k: 0.2326
    phi: 0.009384
  tuning:
    f1_depth_aae_cm: 10.212
    f2_slew_deg_s: 9.0285
    violation: 0.0
  evaluation:
    depth_aae_cm: 10.12
    depth_aae_cm_std: 1.1069
    depth_sde_cm: 12.25
    depth_sde_cm_std: 1.3464
    depth_mae_cm: 29.849
    depth_mae_cm_std: 4.4928
    pitch_aae_deg: 7.6963
    pitch_aae_deg_std: 0.75542
    elevator_iaci_deg_s: 489.93
    elevator_iaci_deg_s_std: 5.8833
    elevator_sdci_deg: 7.3928
    elevator_sdci_deg_std: 0.02049
    slew_deg_s: 9.7598
    slew_deg_s_std: 1.0102
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 9.8866
    - 11.625
    - 8.4732
    - 10.461
    - 8.748
    - 9.3601
    - 12.175
    - 10.424
    - 10.421
    - 9.6291
    seeds_slew_deg_s:
    - 8.7866
    - 10.516
    - 9.7926
    - 8.5272
    - 10.375
    - 11.847
    - 8.21
    - 9.7826
    - 9.9027
    - 9.8581
- guidance:
    lookahead: 0.8271
    gamma: 0.002262
  controller:
    beta: 0.2213
    k: 0.2326
    phi: 0.009459
  tuning:
    f1_depth_aae_cm: 9.1909
    f2_slew_deg_s: 9.3051
    violation: 0.0
  evaluation:
    depth_aae_cm: 9.6894
    depth_aae_cm_std: 0.64045
    depth_sde_cm: 11.852
    depth_sde_cm_std: 0.74631
    depth_mae_cm: 29.759
    depth_mae_cm_std: 4.7769
    pitch_aae_deg: 7.3627
    pitch_aae_deg_std: 0.51321
    elevator_iaci_deg_s: 475.92
    elevator_iaci_deg_s_std: 4.6424
    elevator_sdci_deg: 7.2873
    elevator_sdci_deg_std: 0.026026
    slew_deg_s: 10.468
    slew_deg_s_std: 0.99477
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 9.469
    - 11.026
    - 9.5248
    - 10.213
    - 10.259
    - 9.4547
    - 9.542
    - 8.722
    - 8.9014
    - 9.7828
    seeds_slew_deg_s:
    - 8.6546
    - 12.302
    - 11.612
    - 10.553
    - 9.6765
    - 10.895
    - 9.5702
    - 10.925
    - 10.209
    - 10.278
- guidance:
    lookahead: 1.038
    gamma: 0.07837
  controller:
    beta: 0.1912
    k: 0.1567
    phi: 0.2135
  tuning:
    f1_depth_aae_cm: 6.8114
    f2_slew_deg_s: 11.696
    violation: 0.0
  evaluation:
    depth_aae_cm: 5.3795
    depth_aae_cm_std: 0.29833
    depth_sde_cm: 6.1504
    depth_sde_cm_std: 0.35268
    depth_mae_cm: 15.396
    depth_mae_cm_std: 0.35712
    pitch_aae_deg: 6.2859
    pitch_aae_deg_std: 0.20191
    elevator_iaci_deg_s: 401.58
    elevator_iaci_deg_s_std: 3.9135
    elevator_sdci_deg: 4.2577
    elevator_sdci_deg_std: 0.037842
    slew_deg_s: 12.215
    slew_deg_s_std: 0.46434
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 5.1957
    - 5.7081
    - 4.8508
    - 5.1185
    - 5.2502
    - 5.7258
    - 5.4281
    - 5.5865
    - 5.1464
    - 5.785
    seeds_slew_deg_s:
    - 12.428
    - 13.06
    - 12.484
    - 12.337
    - 11.432
    - 12.197
    - 12.31
    - 12.548
    - 11.644
    - 11.716
- guidance:
    lookahead: 1.09
    gamma: 0.0908
  controller:
    beta: 0.1858
    k: 0.1972
    phi: 0.3303
  tuning:
    f1_depth_aae_cm: 5.372
    f2_slew_deg_s: 13.456
    violation: 0.0
  evaluation:
    depth_aae_cm: 4.625
    depth_aae_cm_std: 0.1842
    depth_sde_cm: 5.3219
    depth_sde_cm_std: 0.29135
    depth_mae_cm: 13.781
    depth_mae_cm_std: 1.4563
    pitch_aae_deg: 6.0863
    pitch_aae_deg_std: 0.07631
    elevator_iaci_deg_s: 403.12
    elevator_iaci_deg_s_std: 2.4029
    elevator_sdci_deg: 4.0185
    elevator_sdci_deg_std: 0.071432
    slew_deg_s: 13.9
    slew_deg_s_std: 0.49049
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 4.4717
    - 4.69
    - 4.6566
    - 4.8816
    - 4.4846
    - 4.7854
    - 4.8809
    - 4.6118
    - 4.2785
    - 4.5084
    seeds_slew_deg_s:
    - 14.016
    - 14.873
    - 13.166
    - 13.342
    - 13.405
    - 14.088
    - 14.122
    - 14.395
    - 13.804
    - 13.787
- guidance:
    lookahead: 1.09
    gamma: 0.0908
  controller:
    beta: 0.1858
    k: 0.2051
    phi: 0.3303
  tuning:
    f1_depth_aae_cm: 4.7996
    f2_slew_deg_s: 14.163
    violation: 0.0
  evaluation:
    depth_aae_cm: 4.4113
    depth_aae_cm_std: 0.16657
    depth_sde_cm: 5.0321
    depth_sde_cm_std: 0.2336
    depth_mae_cm: 12.798
    depth_mae_cm_std: 1.3399
    pitch_aae_deg: 5.8151
    pitch_aae_deg_std: 0.088258
    elevator_iaci_deg_s: 406.09
    elevator_iaci_deg_s_std: 3.0688
    elevator_sdci_deg: 4.0058
    elevator_sdci_deg_std: 0.11167
    slew_deg_s: 14.241
    slew_deg_s_std: 0.60156
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 4.431
    - 4.4541
    - 4.2461
    - 4.1682
    - 4.3903
    - 4.1652
    - 4.7183
    - 4.5532
    - 4.4931
    - 4.4935
    seeds_slew_deg_s:
    - 14.482
    - 15.239
    - 13.75
    - 14.506
    - 13.664
    - 14.848
    - 14.421
    - 14.553
    - 13.127
    - 13.815
- guidance:
    lookahead: 1.351
    gamma: 0.1485
  controller:
    beta: 0.1821
    k: 0.2325
    phi: 0.3303
  tuning:
    f1_depth_aae_cm: 3.5532
    f2_slew_deg_s: 15.842
    violation: 0.0
  evaluation:
    depth_aae_cm: 3.3378
    depth_aae_cm_std: 0.16317
    depth_sde_cm: 3.8758
    depth_sde_cm_std: 0.22423
    depth_mae_cm: 10.087
    depth_mae_cm_std: 0.70525
    pitch_aae_deg: 4.9082
    pitch_aae_deg_std: 0.06787
    elevator_iaci_deg_s: 406.37
    elevator_iaci_deg_s_std: 2.626
    elevator_sdci_deg: 3.5219
    elevator_sdci_deg_std: 0.078638
    slew_deg_s: 15.948
    slew_deg_s_std: 0.59613
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 3.1315
    - 3.152
    - 3.1592
    - 3.6072
    - 3.3156
    - 3.5956
    - 3.3716
    - 3.4111
    - 3.3889
    - 3.2449
    seeds_slew_deg_s:
    - 16.053
    - 17.203
    - 15.283
    - 15.391
    - 15.634
    - 16.492
    - 16.299
    - 16.097
    - 15.127
    - 15.9
- guidance:
    lookahead: 1.939
    gamma: 0.1407
  controller:
    beta: 0.2689
    k: 0.3624
    phi: 0.4418
  tuning:
    f1_depth_aae_cm: 1.9105
    f2_slew_deg_s: 17.529
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.5709
    depth_aae_cm_std: 0.16171
    depth_sde_cm: 2.2052
    depth_sde_cm_std: 0.15955
    depth_mae_cm: 7.6321
    depth_mae_cm_std: 0.7048
    pitch_aae_deg: 4.0181
    pitch_aae_deg_std: 0.047845
    elevator_iaci_deg_s: 405.24
    elevator_iaci_deg_s_std: 1.4265
    elevator_sdci_deg: 3.0731
    elevator_sdci_deg_std: 0.1037
    slew_deg_s: 17.672
    slew_deg_s_std: 0.55045
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.5191
    - 1.5632
    - 1.5562
    - 1.9906
    - 1.3893
    - 1.494
    - 1.4487
    - 1.6961
    - 1.4592
    - 1.5922
    seeds_slew_deg_s:
    - 17.686
    - 19.067
    - 17.312
    - 17.422
    - 17.814
    - 17.881
    - 17.791
    - 17.6
    - 16.858
    - 17.29
- guidance:
    lookahead: 2.108
    gamma: 0.1322
  controller:
    beta: 0.1748
    k: 0.2361
    phi: 0.2156
  tuning:
    f1_depth_aae_cm: 1.627
    f2_slew_deg_s: 19.462
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.1442
    depth_aae_cm_std: 0.11293
    depth_sde_cm: 1.6723
    depth_sde_cm_std: 0.1607
    depth_mae_cm: 5.9705
    depth_mae_cm_std: 0.81689
    pitch_aae_deg: 3.0565
    pitch_aae_deg_std: 0.044379
    elevator_iaci_deg_s: 407.42
    elevator_iaci_deg_s_std: 1.6995
    elevator_sdci_deg: 3.409
    elevator_sdci_deg_std: 0.12851
    slew_deg_s: 19.865
    slew_deg_s_std: 0.6765
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.031
    - 0.96663
    - 1.0221
    - 1.2812
    - 1.1663
    - 1.2347
    - 1.3294
    - 1.0883
    - 1.1986
    - 1.1238
    seeds_slew_deg_s:
    - 19.703
    - 21.592
    - 19.439
    - 19.28
    - 19.858
    - 20.266
    - 19.94
    - 20.042
    - 19.013
    - 19.521
- guidance:
    lookahead: 1.438
    gamma: 0.1471
  controller:
    beta: 0.1821
    k: 0.3681
    phi: 0.3303
  tuning:
    f1_depth_aae_cm: 1.3977
    f2_slew_deg_s: 21.076
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.1938
    depth_aae_cm_std: 0.12578
    depth_sde_cm: 1.5636
    depth_sde_cm_std: 0.16636
    depth_mae_cm: 5.0766
    depth_mae_cm_std: 1.1097
    pitch_aae_deg: 2.9816
    pitch_aae_deg_std: 0.058994
    elevator_iaci_deg_s: 415.77
    elevator_iaci_deg_s_std: 4.2723
    elevator_sdci_deg: 3.7682
    elevator_sdci_deg_std: 0.2048
    slew_deg_s: 21.031
    slew_deg_s_std: 0.94219
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.2265
    - 1.0932
    - 1.039
    - 1.4158
    - 1.4001
    - 1.0848
    - 1.2402
    - 1.0762
    - 1.1424
    - 1.22
    seeds_slew_deg_s:
    - 20.925
    - 23.353
    - 20.844
    - 21.142
    - 21.136
    - 21.177
    - 21.214
    - 20.821
    - 19.338
    - 20.36
- guidance:
    lookahead: 1.515
    gamma: 0.1347
  controller:
    beta: 0.1906
    k: 0.4333
    phi: 0.3303
  tuning:
    f1_depth_aae_cm: 1.2709
    f2_slew_deg_s: 22.999
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.059
    depth_aae_cm_std: 0.10895
    depth_sde_cm: 1.375
    depth_sde_cm_std: 0.15527
    depth_mae_cm: 4.3077
    depth_mae_cm_std: 1.206
    pitch_aae_deg: 2.4909
    pitch_aae_deg_std: 0.069302
    elevator_iaci_deg_s: 420.05
    elevator_iaci_deg_s_std: 4.9744
    elevator_sdci_deg: 4.0689
    elevator_sdci_deg_std: 0.21728
    slew_deg_s: 22.92
    slew_deg_s_std: 0.97689
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.008
    - 1.0622
    - 0.93412
    - 1.1724
    - 1.233
    - 0.95609
    - 1.199
    - 0.98338
    - 0.92441
    - 1.117
    seeds_slew_deg_s:
    - 22.726
    - 25.384
    - 22.719
    - 23.116
    - 22.88
    - 23.052
    - 23.198
    - 22.606
    - 21.274
    - 22.249
- guidance:
    lookahead: 1.441
    gamma: 0.1471
  controller:
    beta: 0.1913
    k: 0.4428
    phi: 0.3232
  tuning:
    f1_depth_aae_cm: 1.2495
    f2_slew_deg_s: 23.767
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.0944
    depth_aae_cm_std: 0.11819
    depth_sde_cm: 1.4013
    depth_sde_cm_std: 0.17964
    depth_mae_cm: 4.2084
    depth_mae_cm_std: 1.3152
    pitch_aae_deg: 2.3764
    pitch_aae_deg_std: 0.074186
    elevator_iaci_deg_s: 423.4
    elevator_iaci_deg_s_std: 6.0323
    elevator_sdci_deg: 4.2497
    elevator_sdci_deg_std: 0.22579
    slew_deg_s: 23.607
    slew_deg_s_std: 1.0175
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.0585
    - 1.1564
    - 0.99059
    - 1.1204
    - 1.3312
    - 0.98963
    - 1.2163
    - 1.0488
    - 0.90029
    - 1.1321
    seeds_slew_deg_s:
    - 23.454
    - 26.135
    - 23.26
    - 23.964
    - 23.31
    - 23.829
    - 23.977
    - 23.274
    - 21.91
    - 22.954
- guidance:
    lookahead: 1.504
    gamma: 0.003715
  controller:
    beta: 0.2545
    k: 0.2079
    phi: 0.08055
  tuning:
    f1_depth_aae_cm: 1.1301
    f2_slew_deg_s: 25.008
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.1555
    depth_aae_cm_std: 0.084709
    depth_sde_cm: 1.1462
    depth_sde_cm_std: 0.12992
    depth_mae_cm: 4.0888
    depth_mae_cm_std: 0.75373
    pitch_aae_deg: 1.4646
    pitch_aae_deg_std: 0.058054
    elevator_iaci_deg_s: 416.22
    elevator_iaci_deg_s_std: 2.5753
    elevator_sdci_deg: 4.8436
    elevator_sdci_deg_std: 0.085459
    slew_deg_s: 25.732
    slew_deg_s_std: 0.85189
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.0297
    - 1.2289
    - 1.1679
    - 1.1983
    - 1.2185
    - 1.0195
    - 1.2676
    - 1.0563
    - 1.2161
    - 1.1525
    seeds_slew_deg_s:
    - 26.412
    - 27.474
    - 24.616
    - 25.088
    - 24.832
    - 26.483
    - 25.34
    - 25.927
    - 25.082
    - 26.065
- guidance:
    lookahead: 1.504
    gamma: 0.003715
  controller:
    beta: 0.2489
    k: 0.2163
    phi: 0.08055
  tuning:
    f1_depth_aae_cm: 1.1084
    f2_slew_deg_s: 25.718
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.0915
    depth_aae_cm_std: 0.083397
    depth_sde_cm: 1.1577
    depth_sde_cm_std: 0.12726
    depth_mae_cm: 4.0394
    depth_mae_cm_std: 0.76096
    pitch_aae_deg: 1.4009
    pitch_aae_deg_std: 0.056287
    elevator_iaci_deg_s: 420.28
    elevator_iaci_deg_s_std: 2.8302
    elevator_sdci_deg: 4.9591
    elevator_sdci_deg_std: 0.084043
    slew_deg_s: 26.232
    slew_deg_s_std: 0.81933
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.95104
    - 1.1847
    - 1.1247
    - 1.1741
    - 1.1169
    - 0.97051
    - 1.1901
    - 1.0267
    - 1.1326
    - 1.0435
    seeds_slew_deg_s:
    - 27.013
    - 27.931
    - 25.288
    - 25.591
    - 25.392
    - 26.875
    - 25.773
    - 26.261
    - 25.575
    - 26.621
- guidance:
    lookahead: 1.939
    gamma: 0.1407
  controller:
    beta: 0.4162
    k: 0.4277
    phi: 0.2164
  tuning:
    f1_depth_aae_cm: 1.0218
    f2_slew_deg_s: 27.23
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.90387
    depth_aae_cm_std: 0.046741
    depth_sde_cm: 1.2015
    depth_sde_cm_std: 0.086089
    depth_mae_cm: 3.7564
    depth_mae_cm_std: 0.79969
    pitch_aae_deg: 1.6584
    pitch_aae_deg_std: 0.042604
    elevator_iaci_deg_s: 425.11
    elevator_iaci_deg_s_std: 4.3625
    elevator_sdci_deg: 4.8484
    elevator_sdci_deg_std: 0.13884
    slew_deg_s: 26.713
    slew_deg_s_std: 0.70061
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.83595
    - 0.92515
    - 0.88219
    - 0.9446
    - 0.8978
    - 0.94991
    - 0.99021
    - 0.83642
    - 0.88917
    - 0.88727
    seeds_slew_deg_s:
    - 26.68
    - 28.521
    - 26.291
    - 26.78
    - 27.047
    - 26.928
    - 26.282
    - 26.573
    - 25.772
    - 26.259
- guidance:
    lookahead: 1.84
    gamma: 0.1423
  controller:
    beta: 0.4199
    k: 0.4479
    phi: 0.192
  tuning:
    f1_depth_aae_cm: 0.93973
    f2_slew_deg_s: 29.081
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.93348
    depth_aae_cm_std: 0.081807
    depth_sde_cm: 1.2392
    depth_sde_cm_std: 0.13508
    depth_mae_cm: 4.0472
    depth_mae_cm_std: 1.1443
    pitch_aae_deg: 1.378
    pitch_aae_deg_std: 0.052638
    elevator_iaci_deg_s: 435.13
    elevator_iaci_deg_s_std: 5.2356
    elevator_sdci_deg: 5.1969
    elevator_sdci_deg_std: 0.15261
    slew_deg_s: 28.092
    slew_deg_s_std: 0.6528
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.82108
    - 1.0124
    - 0.97848
    - 0.95024
    - 1.0054
    - 0.92699
    - 1.0585
    - 0.78995
    - 0.86859
    - 0.92317
    seeds_slew_deg_s:
    - 27.937
    - 29.838
    - 27.794
    - 28.288
    - 28.027
    - 28.246
    - 27.791
    - 28.123
    - 27.228
    - 27.65
paper:
  tuning:
    f1_depth_aae_cm: 199.28
    f2_slew_deg_s: 5.1382
    violation: 0.0
  evaluation:
    depth_aae_cm: 130.05
    depth_aae_cm_std: 0.82386
    depth_sde_cm: 103.92
    depth_sde_cm_std: 0.67938
    depth_mae_cm: 268.57
    depth_mae_cm_std: 2.2143
    pitch_aae_deg: 35.213
    pitch_aae_deg_std: 0.12193
    elevator_iaci_deg_s: 419.63
    elevator_iaci_deg_s_std: 0.30866
    elevator_sdci_deg: 1.7145
    elevator_sdci_deg_std: 0.011534
    slew_deg_s: 4.9716
    slew_deg_s_std: 0.16136
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 131.05
    - 129.67
    - 130.26
    - 129.95
    - 128.4
    - 130.98
    - 130.15
    - 130.05
    - 129.01
    - 130.99
    seeds_slew_deg_s:
    - 5.0827
    - 5.2691
    - 4.8053
    - 4.7966
    - 4.8561
    - 5.1486
    - 5.0276
    - 5.0772
    - 4.8197
    - 4.833
restarts:
- seed: 0
  sims: 1600
  hypervolume: 0.084236
  front:
  - - 1345.1
    - 0.17055
  - - 1312.5
    - 0.50968
  - - 1249.3
    - 0.62637
  - - 1235.6
    - 0.65224
  - - 1063.5
    - 0.65247
  - - 1037.5
    - 0.73117
  - - 1001.3
    - 0.75095
  - - 764.73
    - 0.84761
  - - 699.07
    - 0.86354
  - - 671.96
    - 1.1257
  - - 647.73
    - 1.1653
  - - 487.79
    - 1.3324
  - - 342.77
    - 3.4062
  - - 226.58
    - 3.8709
  - - 182.27
    - 4.1497
  - - 179.58
    - 7.8935
  - - 161.07
    - 8.4317
  - - 151.78
    - 8.5959
  - - 138.32
    - 9.2486
  - - 10.66
    - 9.87
  - - 8.9089
    - 9.9228
  - - 8.3187
    - 11.472
  - - 7.0912
    - 11.925
  - - 4.9025
    - 13.539
  - - 4.2829
    - 15.872
  - - 4.1097
    - 17.344
  - - 2.3735
    - 19.824
  - - 2.2144
    - 20.339
  - - 1.5409
    - 22.721
  - - 1.4653
    - 22.911
  - - 1.13
    - 25.007
  - - 1.1087
    - 25.717
- seed: 1
  sims: 1600
  hypervolume: 0.0
  front:
  - - 1366.5
    - 0.18561
  - - 1351.6
    - 0.32172
  - - 1282.3
    - 0.57242
  - - 1260.1
    - 0.64909
  - - 1061.9
    - 0.659
  - - 1041.6
    - 0.66944
  - - 867.16
    - 0.91465
  - - 742.56
    - 0.9658
  - - 712.94
    - 1.0747
  - - 646.64
    - 1.8817
  - - 547.7
    - 2.6146
  - - 547.56
    - 2.618
  - - 258.46
    - 2.7633
  - - 253.79
    - 4.2991
  - - 191.83
    - 4.5046
  - - 170.3
    - 5.2807
  - - 138.74
    - 6.4573
  - - 119.81
    - 7.5784
  - - 73.219
    - 9.6185
  - - 9.7231
    - 10.003
  - - 6.263
    - 11.572
  - - 5.3704
    - 13.458
  - - 4.7915
    - 14.181
  - - 3.5547
    - 15.841
  - - 1.9099
    - 17.529
  - - 1.6269
    - 19.463
  - - 1.3984
    - 21.077
  - - 1.2712
    - 23.001
  - - 1.2492
    - 23.765
  - - 1.1754
    - 25.615
  - - 1.022
    - 27.229
  - - 0.9397
    - 29.079
- seed: 2
  sims: 1600
  hypervolume: 0.0
  front:
  - - 1329.1
    - 0.29854
  - - 1278.1
    - 0.65132
  - - 1248.0
    - 0.68471
  - - 1060.3
    - 0.69724
  - - 1052.2
    - 0.70684
  - - 970.63
    - 0.74019
  - - 959.02
    - 0.84212
  - - 712.41
    - 0.86839
  - - 679.76
    - 1.4849
  - - 645.49
    - 2.4995
  - - 568.93
    - 2.6578
  - - 479.48
    - 2.875
  - - 398.9
    - 3.4579
  - - 330.76
    - 3.544
  - - 226.92
    - 4.1393
  - - 196.88
    - 4.7578
  - - 156.3
    - 6.5026
  - - 147.47
    - 7.6141
  - - 101.73
    - 8.4959
  - - 15.533
    - 8.5821
  - - 9.0421
    - 10.511
  - - 8.0829
    - 12.462
  - - 5.9619
    - 14.379
  - - 4.7999
    - 16.844
  - - 3.9361
    - 20.606
  - - 3.6354
    - 22.67
  - - 2.8195
    - 24.21
  - - 1.9019
    - 25.789
  - - 1.8543
    - 30.561
  - - 1.5805
    - 31.411
  - - 1.4744
    - 34.153
  - - 1.4483
    - 34.706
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
  date: '2026-12-17T17:35:50Z'
  wall_seconds: 561.56
  simulation_seconds: 559.71
