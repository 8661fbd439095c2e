# Tracking-effort front, written by depthbench-tune --fronts (docs/tuning.md); do not edit by hand.
# points: the rounded front (tuning objectives f1, f2; evaluation means over seeds 0-9);
# gains=tuned selects from it (tuned_effort=<deg/s>).
plant: qu_prototype
guidance: proposed
controller: adrc
points:
- guidance:
    tf: 6.851
    lookahead: 13.57
  controller:
    wc: 0.1026
    wo_ratio: 2.323
  tuning:
    f1_depth_aae_cm: 254.9
    f2_slew_deg_s: 0.078776
    violation: 0.0
  evaluation:
    depth_aae_cm: 508.25
    depth_aae_cm_std: 1.0211
    depth_sde_cm: 530.02
    depth_sde_cm_std: 1.7407
    depth_mae_cm: 1018.5
    depth_mae_cm_std: 6.546
    pitch_aae_deg: 397.13
    pitch_aae_deg_std: 1.3223
    elevator_iaci_deg_s: 88.758
    elevator_iaci_deg_s_std: 0.12357
    elevator_sdci_deg: 0.93889
    elevator_sdci_deg_std: 0.00071822
    slew_deg_s: 0.10958
    slew_deg_s_std: 0.00057606
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 507.46
    - 507.34
    - 506.87
    - 508.0
    - 508.41
    - 508.46
    - 507.14
    - 509.38
    - 509.49
    - 509.95
    seeds_slew_deg_s:
    - 0.10948
    - 0.10881
    - 0.10836
    - 0.10963
    - 0.11019
    - 0.10992
    - 0.10931
    - 0.10999
    - 0.10985
    - 0.11022
- guidance:
    tf: 8.075
    lookahead: 13.57
  controller:
    wc: 0.1172
    wo_ratio: 2.007
  tuning:
    f1_depth_aae_cm: 185.84
    f2_slew_deg_s: 0.081425
    violation: 0.0
  evaluation:
    depth_aae_cm: 435.29
    depth_aae_cm_std: 1.5175
    depth_sde_cm: 466.75
    depth_sde_cm_std: 1.8179
    depth_mae_cm: 924.69
    depth_mae_cm_std: 3.3072
    pitch_aae_deg: 230.27
    pitch_aae_deg_std: 0.98408
    elevator_iaci_deg_s: 77.025
    elevator_iaci_deg_s_std: 0.29456
    elevator_sdci_deg: 0.62039
    elevator_sdci_deg_std: 0.0025035
    slew_deg_s: 0.091044
    slew_deg_s_std: 0.00023183
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 434.72
    - 433.61
    - 432.81
    - 435.22
    - 436.14
    - 435.6
    - 433.67
    - 436.4
    - 436.95
    - 437.8
    seeds_slew_deg_s:
    - 0.090882
    - 0.090875
    - 0.090661
    - 0.091166
    - 0.091225
    - 0.091074
    - 0.090715
    - 0.091217
    - 0.091264
    - 0.091361
- guidance:
    tf: 8.118
    lookahead: 13.57
  controller:
    wc: 0.1172
    wo_ratio: 2.011
  tuning:
    f1_depth_aae_cm: 182.75
    f2_slew_deg_s: 0.081458
    violation: 0.0
  evaluation:
    depth_aae_cm: 432.43
    depth_aae_cm_std: 1.5238
    depth_sde_cm: 464.73
    depth_sde_cm_std: 1.8121
    depth_mae_cm: 923.08
    depth_mae_cm_std: 3.3989
    pitch_aae_deg: 225.7
    pitch_aae_deg_std: 0.97399
    elevator_iaci_deg_s: 76.576
    elevator_iaci_deg_s_std: 0.29655
    elevator_sdci_deg: 0.60658
    elevator_sdci_deg_std: 0.0025277
    slew_deg_s: 0.090487
    slew_deg_s_std: 0.00022653
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 431.86
    - 430.74
    - 429.93
    - 432.36
    - 433.29
    - 432.73
    - 430.79
    - 433.52
    - 434.09
    - 434.94
    seeds_slew_deg_s:
    - 0.090323
    - 0.090336
    - 0.09011
    - 0.0906
    - 0.090665
    - 0.090512
    - 0.090164
    - 0.090665
    - 0.090706
    - 0.090792
- guidance:
    tf: 9.126
    lookahead: 14.47
  controller:
    wc: 0.1254
    wo_ratio: 2.015
  tuning:
    f1_depth_aae_cm: 165.38
    f2_slew_deg_s: 0.088975
    violation: 0.0
  evaluation:
    depth_aae_cm: 412.68
    depth_aae_cm_std: 1.7596
    depth_sde_cm: 451.26
    depth_sde_cm_std: 1.844
    depth_mae_cm: 897.89
    depth_mae_cm_std: 3.5174
    pitch_aae_deg: 171.53
    pitch_aae_deg_std: 0.82904
    elevator_iaci_deg_s: 74.813
    elevator_iaci_deg_s_std: 0.13416
    elevator_sdci_deg: 0.51302
    elevator_sdci_deg_std: 0.0028828
    slew_deg_s: 0.092384
    slew_deg_s_std: 0.00022148
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 412.25
    - 410.78
    - 409.74
    - 412.71
    - 413.84
    - 412.98
    - 410.66
    - 413.71
    - 414.42
    - 415.67
    seeds_slew_deg_s:
    - 0.09225
    - 0.092198
    - 0.092473
    - 0.092302
    - 0.092392
    - 0.092845
    - 0.092108
    - 0.092708
    - 0.092215
    - 0.092347
- guidance:
    tf: 11.55
    lookahead: 16.19
  controller:
    wc: 0.1257
    wo_ratio: 2.799
  tuning:
    f1_depth_aae_cm: 158.01
    f2_slew_deg_s: 0.11293
    violation: 0.0
  evaluation:
    depth_aae_cm: 415.49
    depth_aae_cm_std: 1.5672
    depth_sde_cm: 470.38
    depth_sde_cm_std: 1.367
    depth_mae_cm: 921.93
    depth_mae_cm_std: 2.6793
    pitch_aae_deg: 118.41
    pitch_aae_deg_std: 0.47641
    elevator_iaci_deg_s: 82.114
    elevator_iaci_deg_s_std: 0.24915
    elevator_sdci_deg: 0.46784
    elevator_sdci_deg_std: 0.00099943
    slew_deg_s: 0.11856
    slew_deg_s_std: 0.0003202
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 415.37
    - 414.23
    - 412.77
    - 415.84
    - 415.59
    - 416.37
    - 413.14
    - 416.8
    - 417.14
    - 417.67
    seeds_slew_deg_s:
    - 0.11858
    - 0.11883
    - 0.11837
    - 0.1191
    - 0.11793
    - 0.11873
    - 0.11875
    - 0.11865
    - 0.1185
    - 0.11817
- guidance:
    tf: 13.5
    lookahead: 6.107
  controller:
    wc: 0.1227
    wo_ratio: 3.122
  tuning:
    f1_depth_aae_cm: 148.87
    f2_slew_deg_s: 0.11791
    violation: 0.0
  evaluation:
    depth_aae_cm: 341.16
    depth_aae_cm_std: 2.3112
    depth_sde_cm: 376.82
    depth_sde_cm_std: 2.7426
    depth_mae_cm: 725.8
    depth_mae_cm_std: 4.5678
    pitch_aae_deg: 101.21
    pitch_aae_deg_std: 0.69859
    elevator_iaci_deg_s: 69.168
    elevator_iaci_deg_s_std: 0.30217
    elevator_sdci_deg: 0.48269
    elevator_sdci_deg_std: 0.0011184
    slew_deg_s: 0.12505
    slew_deg_s_std: 0.00025793
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 340.64
    - 338.99
    - 337.5
    - 341.26
    - 342.04
    - 341.52
    - 338.22
    - 342.63
    - 343.24
    - 345.52
    seeds_slew_deg_s:
    - 0.12495
    - 0.12499
    - 0.12521
    - 0.12532
    - 0.1252
    - 0.12508
    - 0.12463
    - 0.1253
    - 0.12456
    - 0.12527
- guidance:
    tf: 14.47
    lookahead: 10.57
  controller:
    wc: 0.1615
    wo_ratio: 2.106
  tuning:
    f1_depth_aae_cm: 138.8
    f2_slew_deg_s: 0.12383
    violation: 0.0
  evaluation:
    depth_aae_cm: 329.28
    depth_aae_cm_std: 2.1732
    depth_sde_cm: 362.48
    depth_sde_cm_std: 2.5846
    depth_mae_cm: 689.66
    depth_mae_cm_std: 4.1758
    pitch_aae_deg: 74.864
    pitch_aae_deg_std: 0.47144
    elevator_iaci_deg_s: 68.028
    elevator_iaci_deg_s_std: 0.30041
    elevator_sdci_deg: 0.49704
    elevator_sdci_deg_std: 0.0012176
    slew_deg_s: 0.1321
    slew_deg_s_std: 0.00030437
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 328.61
    - 327.19
    - 325.88
    - 329.35
    - 330.06
    - 329.56
    - 326.65
    - 330.9
    - 331.23
    - 333.38
    seeds_slew_deg_s:
    - 0.13205
    - 0.13198
    - 0.13228
    - 0.13234
    - 0.13246
    - 0.13208
    - 0.1316
    - 0.13218
    - 0.13156
    - 0.13246
- guidance:
    tf: 13.91
    lookahead: 15.86
  controller:
    wc: 0.1257
    wo_ratio: 3.398
  tuning:
    f1_depth_aae_cm: 120.67
    f2_slew_deg_s: 0.12929
    violation: 0.0
  evaluation:
    depth_aae_cm: 361.83
    depth_aae_cm_std: 1.1279
    depth_sde_cm: 414.4
    depth_sde_cm_std: 1.2186
    depth_mae_cm: 777.78
    depth_mae_cm_std: 2.6574
    pitch_aae_deg: 76.333
    pitch_aae_deg_std: 0.24939
    elevator_iaci_deg_s: 76.316
    elevator_iaci_deg_s_std: 0.24526
    elevator_sdci_deg: 0.43275
    elevator_sdci_deg_std: 0.0053745
    slew_deg_s: 0.13746
    slew_deg_s_std: 0.00040976
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 362.18
    - 362.5
    - 361.57
    - 362.48
    - 359.51
    - 363.06
    - 360.66
    - 363.21
    - 362.4
    - 360.74
    seeds_slew_deg_s:
    - 0.13748
    - 0.13772
    - 0.13793
    - 0.1379
    - 0.13754
    - 0.13709
    - 0.13664
    - 0.13774
    - 0.13694
    - 0.13765
- guidance:
    tf: 14.29
    lookahead: 16.13
  controller:
    wc: 0.1237
    wo_ratio: 3.564
  tuning:
    f1_depth_aae_cm: 109.52
    f2_slew_deg_s: 0.13154
    violation: 0.0
  evaluation:
    depth_aae_cm: 348.66
    depth_aae_cm_std: 1.5493
    depth_sde_cm: 398.71
    depth_sde_cm_std: 1.3815
    depth_mae_cm: 738.51
    depth_mae_cm_std: 2.3289
    pitch_aae_deg: 69.246
    pitch_aae_deg_std: 0.25153
    elevator_iaci_deg_s: 74.526
    elevator_iaci_deg_s_std: 0.3164
    elevator_sdci_deg: 0.42184
    elevator_sdci_deg_std: 0.0069839
    slew_deg_s: 0.13945
    slew_deg_s_std: 0.00044052
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 349.27
    - 350.05
    - 349.26
    - 349.53
    - 345.64
    - 350.1
    - 348.09
    - 349.96
    - 348.77
    - 345.94
    seeds_slew_deg_s:
    - 0.13953
    - 0.13983
    - 0.14002
    - 0.13982
    - 0.13947
    - 0.139
    - 0.13854
    - 0.1397
    - 0.13899
    - 0.1396
- guidance:
    tf: 21.63
    lookahead: 1.038
  controller:
    wc: 0.2544
    wo_ratio: 2.029
  tuning:
    f1_depth_aae_cm: 105.92
    f2_slew_deg_s: 0.20136
    violation: 0.0
  evaluation:
    depth_aae_cm: 79.469
    depth_aae_cm_std: 0.26399
    depth_sde_cm: 90.716
    depth_sde_cm_std: 0.26899
    depth_mae_cm: 175.0
    depth_mae_cm_std: 0.49773
    pitch_aae_deg: 39.656
    pitch_aae_deg_std: 0.095676
    elevator_iaci_deg_s: 42.146
    elevator_iaci_deg_s_std: 0.075678
    elevator_sdci_deg: 0.78366
    elevator_sdci_deg_std: 0.0014075
    slew_deg_s: 0.21041
    slew_deg_s_std: 0.00134
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 79.246
    - 79.004
    - 79.5
    - 79.359
    - 79.746
    - 79.953
    - 79.61
    - 79.408
    - 79.633
    - 79.233
    seeds_slew_deg_s:
    - 0.20992
    - 0.21206
    - 0.20819
    - 0.21002
    - 0.21218
    - 0.20949
    - 0.2123
    - 0.21107
    - 0.2096
    - 0.20927
- guidance:
    tf: 21.62
    lookahead: 1.038
  controller:
    wc: 0.2544
    wo_ratio: 2.029
  tuning:
    f1_depth_aae_cm: 105.92
    f2_slew_deg_s: 0.20137
    violation: 0.0
  evaluation:
    depth_aae_cm: 79.475
    depth_aae_cm_std: 0.26409
    depth_sde_cm: 90.719
    depth_sde_cm_std: 0.2691
    depth_mae_cm: 175.0
    depth_mae_cm_std: 0.49785
    pitch_aae_deg: 39.661
    pitch_aae_deg_std: 0.095766
    elevator_iaci_deg_s: 42.148
    elevator_iaci_deg_s_std: 0.075717
    elevator_sdci_deg: 0.78368
    elevator_sdci_deg_std: 0.0014079
    slew_deg_s: 0.21041
    slew_deg_s_std: 0.0013402
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 79.251
    - 79.01
    - 79.506
    - 79.364
    - 79.752
    - 79.959
    - 79.616
    - 79.413
    - 79.639
    - 79.238
    seeds_slew_deg_s:
    - 0.20992
    - 0.21206
    - 0.20819
    - 0.21003
    - 0.21218
    - 0.20949
    - 0.2123
    - 0.21108
    - 0.20961
    - 0.20927
- guidance:
    tf: 21.62
    lookahead: 0.9264
  controller:
    wc: 0.2544
    wo_ratio: 2.029
  tuning:
    f1_depth_aae_cm: 97.451
    f2_slew_deg_s: 0.20373
    violation: 0.0
  evaluation:
    depth_aae_cm: 78.929
    depth_aae_cm_std: 0.29961
    depth_sde_cm: 89.575
    depth_sde_cm_std: 0.30698
    depth_mae_cm: 178.02
    depth_mae_cm_std: 0.55189
    pitch_aae_deg: 42.491
    pitch_aae_deg_std: 0.1306
    elevator_iaci_deg_s: 42.946
    elevator_iaci_deg_s_std: 0.090541
    elevator_sdci_deg: 0.79057
    elevator_sdci_deg_std: 0.0015489
    slew_deg_s: 0.21445
    slew_deg_s_std: 0.0013423
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 78.663
    - 78.417
    - 78.943
    - 78.785
    - 79.216
    - 79.482
    - 79.107
    - 78.891
    - 79.141
    - 78.65
    seeds_slew_deg_s:
    - 0.21266
    - 0.21562
    - 0.21232
    - 0.21393
    - 0.21604
    - 0.21423
    - 0.2165
    - 0.21545
    - 0.21426
    - 0.21353
- guidance:
    tf: 21.23
    lookahead: 0.928
  controller:
    wc: 0.2592
    wo_ratio: 2.027
  tuning:
    f1_depth_aae_cm: 89.643
    f2_slew_deg_s: 0.20896
    violation: 0.0
  evaluation:
    depth_aae_cm: 77.783
    depth_aae_cm_std: 0.29509
    depth_sde_cm: 88.231
    depth_sde_cm_std: 0.3062
    depth_mae_cm: 179.07
    depth_mae_cm_std: 0.57058
    pitch_aae_deg: 42.445
    pitch_aae_deg_std: 0.12921
    elevator_iaci_deg_s: 43.335
    elevator_iaci_deg_s_std: 0.10367
    elevator_sdci_deg: 0.79551
    elevator_sdci_deg_std: 0.0016013
    slew_deg_s: 0.21992
    slew_deg_s_std: 0.0013891
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 77.524
    - 77.275
    - 77.77
    - 77.663
    - 78.056
    - 78.344
    - 77.936
    - 77.718
    - 78.008
    - 77.532
    seeds_slew_deg_s:
    - 0.21845
    - 0.22161
    - 0.21763
    - 0.2194
    - 0.22115
    - 0.21975
    - 0.22203
    - 0.22081
    - 0.21989
    - 0.21852
- guidance:
    tf: 27.34
    lookahead: 12.71
  controller:
    wc: 0.3474
    wo_ratio: 3.488
  tuning:
    f1_depth_aae_cm: 85.657
    f2_slew_deg_s: 0.73516
    violation: 0.0
  evaluation:
    depth_aae_cm: 48.715
    depth_aae_cm_std: 0.63672
    depth_sde_cm: 56.58
    depth_sde_cm_std: 0.57471
    depth_mae_cm: 106.1
    depth_mae_cm_std: 0.92007
    pitch_aae_deg: 6.1695
    pitch_aae_deg_std: 0.064723
    elevator_iaci_deg_s: 40.65
    elevator_iaci_deg_s_std: 0.19809
    elevator_sdci_deg: 0.81494
    elevator_sdci_deg_std: 0.0076623
    slew_deg_s: 0.7339
    slew_deg_s_std: 0.011132
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 48.876
    - 49.313
    - 50.231
    - 48.396
    - 48.558
    - 47.801
    - 48.444
    - 48.254
    - 48.875
    - 48.4
    seeds_slew_deg_s:
    - 0.74031
    - 0.7466
    - 0.71101
    - 0.72743
    - 0.75023
    - 0.726
    - 0.72922
    - 0.73868
    - 0.72786
    - 0.7417
- guidance:
    tf: 45.02
    lookahead: 16.08
  controller:
    wc: 0.3272
    wo_ratio: 4.546
  tuning:
    f1_depth_aae_cm: 75.206
    f2_slew_deg_s: 1.0544
    violation: 0.0
  evaluation:
    depth_aae_cm: 57.458
    depth_aae_cm_std: 0.5042
    depth_sde_cm: 58.228
    depth_sde_cm_std: 0.87563
    depth_mae_cm: 115.12
    depth_mae_cm_std: 2.7055
    pitch_aae_deg: 4.8755
    pitch_aae_deg_std: 0.024736
    elevator_iaci_deg_s: 48.503
    elevator_iaci_deg_s_std: 0.96978
    elevator_sdci_deg: 0.98363
    elevator_sdci_deg_std: 0.018927
    slew_deg_s: 1.0835
    slew_deg_s_std: 0.022769
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 57.187
    - 56.648
    - 56.945
    - 57.759
    - 58.466
    - 56.946
    - 57.542
    - 57.716
    - 57.73
    - 57.639
    seeds_slew_deg_s:
    - 1.0979
    - 1.0929
    - 1.0568
    - 1.0613
    - 1.1285
    - 1.0848
    - 1.0724
    - 1.1095
    - 1.0555
    - 1.0754
- guidance:
    tf: 45.02
    lookahead: 17.91
  controller:
    wc: 0.3028
    wo_ratio: 5.866
  tuning:
    f1_depth_aae_cm: 71.298
    f2_slew_deg_s: 1.4776
    violation: 0.0
  evaluation:
    depth_aae_cm: 55.153
    depth_aae_cm_std: 0.42036
    depth_sde_cm: 56.465
    depth_sde_cm_std: 0.57172
    depth_mae_cm: 104.28
    depth_mae_cm_std: 1.4216
    pitch_aae_deg: 4.5599
    pitch_aae_deg_std: 0.068325
    elevator_iaci_deg_s: 48.135
    elevator_iaci_deg_s_std: 0.84422
    elevator_sdci_deg: 0.99188
    elevator_sdci_deg_std: 0.012753
    slew_deg_s: 1.5115
    slew_deg_s_std: 0.02861
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 55.221
    - 54.718
    - 55.652
    - 54.688
    - 55.489
    - 54.425
    - 55.395
    - 55.17
    - 55.772
    - 54.997
    seeds_slew_deg_s:
    - 1.517
    - 1.5355
    - 1.4763
    - 1.4817
    - 1.5582
    - 1.5096
    - 1.501
    - 1.541
    - 1.4666
    - 1.5279
- guidance:
    tf: 45.82
    lookahead: 9.498
  controller:
    wc: 0.2977
    wo_ratio: 6.388
  tuning:
    f1_depth_aae_cm: 68.272
    f2_slew_deg_s: 1.7172
    violation: 0.0
  evaluation:
    depth_aae_cm: 42.717
    depth_aae_cm_std: 0.27204
    depth_sde_cm: 44.354
    depth_sde_cm_std: 0.36877
    depth_mae_cm: 88.888
    depth_mae_cm_std: 1.0607
    pitch_aae_deg: 4.4407
    pitch_aae_deg_std: 0.029254
    elevator_iaci_deg_s: 45.017
    elevator_iaci_deg_s_std: 0.87018
    elevator_sdci_deg: 0.92417
    elevator_sdci_deg_std: 0.014474
    slew_deg_s: 1.7471
    slew_deg_s_std: 0.031103
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 43.017
    - 42.346
    - 42.843
    - 42.731
    - 42.866
    - 42.611
    - 42.941
    - 42.748
    - 42.95
    - 42.119
    seeds_slew_deg_s:
    - 1.7569
    - 1.7815
    - 1.7012
    - 1.7128
    - 1.7907
    - 1.7505
    - 1.7375
    - 1.7813
    - 1.7038
    - 1.755
- guidance:
    tf: 16.6
    lookahead: 4.318
  controller:
    wc: 0.6352
    wo_ratio: 2.388
  tuning:
    f1_depth_aae_cm: 14.433
    f2_slew_deg_s: 1.8247
    violation: 0.0
  evaluation:
    depth_aae_cm: 15.776
    depth_aae_cm_std: 0.47421
    depth_sde_cm: 19.582
    depth_sde_cm_std: 0.53595
    depth_mae_cm: 52.59
    depth_mae_cm_std: 1.881
    pitch_aae_deg: 4.5747
    pitch_aae_deg_std: 0.073864
    elevator_iaci_deg_s: 52.916
    elevator_iaci_deg_s_std: 0.65397
    elevator_sdci_deg: 1.0537
    elevator_sdci_deg_std: 0.0086516
    slew_deg_s: 1.8525
    slew_deg_s_std: 0.031326
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 15.795
    - 16.518
    - 15.733
    - 15.558
    - 15.921
    - 16.196
    - 15.126
    - 15.165
    - 15.309
    - 16.437
    seeds_slew_deg_s:
    - 1.8649
    - 1.8917
    - 1.8021
    - 1.8279
    - 1.8964
    - 1.8555
    - 1.8405
    - 1.884
    - 1.8089
    - 1.8532
- guidance:
    tf: 12.44
    lookahead: 7.303
  controller:
    wc: 0.7504
    wo_ratio: 2.202
  tuning:
    f1_depth_aae_cm: 10.913
    f2_slew_deg_s: 2.5254
    violation: 0.0
  evaluation:
    depth_aae_cm: 12.298
    depth_aae_cm_std: 0.14381
    depth_sde_cm: 14.738
    depth_sde_cm_std: 0.19299
    depth_mae_cm: 36.89
    depth_mae_cm_std: 1.0702
    pitch_aae_deg: 3.4934
    pitch_aae_deg_std: 0.042759
    elevator_iaci_deg_s: 55.263
    elevator_iaci_deg_s_std: 0.43129
    elevator_sdci_deg: 1.1086
    elevator_sdci_deg_std: 0.0060181
    slew_deg_s: 2.5579
    slew_deg_s_std: 0.054199
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 12.343
    - 12.558
    - 12.097
    - 12.3
    - 12.077
    - 12.376
    - 12.468
    - 12.19
    - 12.263
    - 12.309
    seeds_slew_deg_s:
    - 2.5919
    - 2.6096
    - 2.4769
    - 2.5153
    - 2.6433
    - 2.542
    - 2.538
    - 2.6161
    - 2.4817
    - 2.5644
- guidance:
    tf: 9.587
    lookahead: 8.579
  controller:
    wc: 0.798
    wo_ratio: 2.295
  tuning:
    f1_depth_aae_cm: 7.9898
    f2_slew_deg_s: 3.2747
    violation: 0.0
  evaluation:
    depth_aae_cm: 11.023
    depth_aae_cm_std: 0.26377
    depth_sde_cm: 13.323
    depth_sde_cm_std: 0.35027
    depth_mae_cm: 33.472
    depth_mae_cm_std: 1.0248
    pitch_aae_deg: 3.1948
    pitch_aae_deg_std: 0.072128
    elevator_iaci_deg_s: 55.937
    elevator_iaci_deg_s_std: 0.62667
    elevator_sdci_deg: 1.1184
    elevator_sdci_deg_std: 0.011339
    slew_deg_s: 3.3078
    slew_deg_s_std: 0.069517
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 10.784
    - 11.073
    - 11.242
    - 11.265
    - 10.65
    - 10.837
    - 10.813
    - 10.799
    - 11.343
    - 11.421
    seeds_slew_deg_s:
    - 3.3607
    - 3.3801
    - 3.1939
    - 3.2259
    - 3.4047
    - 3.3094
    - 3.2815
    - 3.3674
    - 3.2267
    - 3.3278
- guidance:
    tf: 15.37
    lookahead: 12.83
  controller:
    wc: 0.6189
    wo_ratio: 3.943
  tuning:
    f1_depth_aae_cm: 7.7414
    f2_slew_deg_s: 4.8576
    violation: 0.0
  evaluation:
    depth_aae_cm: 6.2317
    depth_aae_cm_std: 0.13366
    depth_sde_cm: 7.889
    depth_sde_cm_std: 0.22776
    depth_mae_cm: 22.961
    depth_mae_cm_std: 0.76389
    pitch_aae_deg: 1.2892
    pitch_aae_deg_std: 0.057248
    elevator_iaci_deg_s: 43.371
    elevator_iaci_deg_s_std: 1.2455
    elevator_sdci_deg: 0.89806
    elevator_sdci_deg_std: 0.020041
    slew_deg_s: 4.9076
    slew_deg_s_std: 0.11091
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 6.4109
    - 6.2798
    - 6.4492
    - 5.9841
    - 6.0998
    - 6.2519
    - 6.2401
    - 6.1262
    - 6.2946
    - 6.18
    seeds_slew_deg_s:
    - 4.9845
    - 4.9838
    - 4.7328
    - 4.7839
    - 5.0686
    - 4.9227
    - 4.874
    - 5.0336
    - 4.7604
    - 4.9322
- guidance:
    tf: 14.16
    lookahead: 16.12
  controller:
    wc: 0.6982
    wo_ratio: 3.601
  tuning:
    f1_depth_aae_cm: 5.6404
    f2_slew_deg_s: 5.6697
    violation: 0.0
  evaluation:
    depth_aae_cm: 5.1331
    depth_aae_cm_std: 0.23455
    depth_sde_cm: 6.2864
    depth_sde_cm_std: 0.22755
    depth_mae_cm: 17.171
    depth_mae_cm_std: 1.2402
    pitch_aae_deg: 1.0907
    pitch_aae_deg_std: 0.082605
    elevator_iaci_deg_s: 41.278
    elevator_iaci_deg_s_std: 1.8978
    elevator_sdci_deg: 0.89006
    elevator_sdci_deg_std: 0.030912
    slew_deg_s: 5.7253
    slew_deg_s_std: 0.12415
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 5.0952
    - 4.8709
    - 4.8586
    - 5.1846
    - 5.5421
    - 4.7408
    - 5.3538
    - 5.2787
    - 5.18
    - 5.2264
    seeds_slew_deg_s:
    - 5.7827
    - 5.8486
    - 5.5148
    - 5.5959
    - 5.9041
    - 5.7295
    - 5.6953
    - 5.8591
    - 5.5731
    - 5.75
- guidance:
    tf: 11.2
    lookahead: 8.579
  controller:
    wc: 0.8004
    wo_ratio: 3.035
  tuning:
    f1_depth_aae_cm: 4.3588
    f2_slew_deg_s: 5.8685
    violation: 0.0
  evaluation:
    depth_aae_cm: 4.6387
    depth_aae_cm_std: 0.22412
    depth_sde_cm: 5.6098
    depth_sde_cm_std: 0.2443
    depth_mae_cm: 14.32
    depth_mae_cm_std: 0.72379
    pitch_aae_deg: 1.3752
    pitch_aae_deg_std: 0.083623
    elevator_iaci_deg_s: 48.39
    elevator_iaci_deg_s_std: 1.2322
    elevator_sdci_deg: 1.0065
    elevator_sdci_deg_std: 0.019912
    slew_deg_s: 5.9387
    slew_deg_s_std: 0.13341
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 4.7981
    - 4.6143
    - 4.3224
    - 4.3447
    - 4.4135
    - 5.0375
    - 4.7521
    - 4.7401
    - 4.8453
    - 4.5195
    seeds_slew_deg_s:
    - 6.0275
    - 6.0435
    - 5.7272
    - 5.7931
    - 6.1266
    - 5.948
    - 5.8972
    - 6.093
    - 5.7617
    - 5.9696
- guidance:
    tf: 9.477
    lookahead: 13.29
  controller:
    wc: 1.122
    wo_ratio: 2.157
  tuning:
    f1_depth_aae_cm: 2.8083
    f2_slew_deg_s: 7.9002
    violation: 0.0
  evaluation:
    depth_aae_cm: 2.8
    depth_aae_cm_std: 0.28088
    depth_sde_cm: 3.3819
    depth_sde_cm_std: 0.32797
    depth_mae_cm: 10.517
    depth_mae_cm_std: 1.1433
    pitch_aae_deg: 0.91874
    pitch_aae_deg_std: 0.10438
    elevator_iaci_deg_s: 49.598
    elevator_iaci_deg_s_std: 2.3546
    elevator_sdci_deg: 1.0383
    elevator_sdci_deg_std: 0.043103
    slew_deg_s: 7.968
    slew_deg_s_std: 0.17327
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 2.3238
    - 2.8191
    - 2.3493
    - 2.7657
    - 2.9566
    - 3.354
    - 2.7719
    - 2.9131
    - 2.9029
    - 2.8435
    seeds_slew_deg_s:
    - 8.0616
    - 8.1405
    - 7.6752
    - 7.7991
    - 8.204
    - 7.9811
    - 7.9264
    - 8.1562
    - 7.7367
    - 7.999
- guidance:
    tf: 9.386
    lookahead: 10.53
  controller:
    wc: 1.388
    wo_ratio: 2.178
  tuning:
    f1_depth_aae_cm: 1.9442
    f2_slew_deg_s: 15.144
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.7099
    depth_aae_cm_std: 0.10447
    depth_sde_cm: 2.0773
    depth_sde_cm_std: 0.069794
    depth_mae_cm: 6.8163
    depth_mae_cm_std: 0.5885
    pitch_aae_deg: 0.35772
    pitch_aae_deg_std: 0.053169
    elevator_iaci_deg_s: 63.245
    elevator_iaci_deg_s_std: 1.0994
    elevator_sdci_deg: 1.2889
    elevator_sdci_deg_std: 0.019812
    slew_deg_s: 15.309
    slew_deg_s_std: 0.33375
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.6603
    - 1.573
    - 1.5896
    - 1.8499
    - 1.6483
    - 1.6211
    - 1.7334
    - 1.8274
    - 1.8764
    - 1.7198
    seeds_slew_deg_s:
    - 15.473
    - 15.587
    - 14.732
    - 14.958
    - 15.746
    - 15.369
    - 15.219
    - 15.73
    - 14.898
    - 15.376
- guidance:
    tf: 7.735
    lookahead: 17.07
  controller:
    wc: 1.442
    wo_ratio: 2.071
  tuning:
    f1_depth_aae_cm: 1.6967
    f2_slew_deg_s: 15.353
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.3896
    depth_aae_cm_std: 0.11076
    depth_sde_cm: 1.7694
    depth_sde_cm_std: 0.0906
    depth_mae_cm: 5.7644
    depth_mae_cm_std: 0.56649
    pitch_aae_deg: 0.37135
    pitch_aae_deg_std: 0.059842
    elevator_iaci_deg_s: 64.206
    elevator_iaci_deg_s_std: 1.1197
    elevator_sdci_deg: 1.3095
    elevator_sdci_deg_std: 0.021188
    slew_deg_s: 15.515
    slew_deg_s_std: 0.3381
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.3145
    - 1.2761
    - 1.3231
    - 1.5597
    - 1.2812
    - 1.2378
    - 1.4203
    - 1.5051
    - 1.5207
    - 1.4571
    seeds_slew_deg_s:
    - 15.681
    - 15.797
    - 14.93
    - 15.159
    - 15.958
    - 15.577
    - 15.423
    - 15.942
    - 15.1
    - 15.581
- guidance:
    tf: 8.133
    lookahead: 17.03
  controller:
    wc: 1.451
    wo_ratio: 2.372
  tuning:
    f1_depth_aae_cm: 1.5662
    f2_slew_deg_s: 20.475
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.3664
    depth_aae_cm_std: 0.057088
    depth_sde_cm: 1.8257
    depth_sde_cm_std: 0.045265
    depth_mae_cm: 5.8775
    depth_mae_cm_std: 0.44324
    pitch_aae_deg: 0.28552
    pitch_aae_deg_std: 0.025194
    elevator_iaci_deg_s: 75.769
    elevator_iaci_deg_s_std: 1.4394
    elevator_sdci_deg: 1.5523
    elevator_sdci_deg_std: 0.027476
    slew_deg_s: 20.737
    slew_deg_s_std: 0.44365
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.3631
    - 1.2983
    - 1.2922
    - 1.4247
    - 1.347
    - 1.2792
    - 1.4236
    - 1.4301
    - 1.4258
    - 1.3797
    seeds_slew_deg_s:
    - 20.955
    - 21.101
    - 19.976
    - 20.279
    - 21.307
    - 20.821
    - 20.597
    - 21.32
    - 20.19
    - 20.827
- guidance:
    tf: 7.107
    lookahead: 18.31
  controller:
    wc: 1.898
    wo_ratio: 2.0
  tuning:
    f1_depth_aae_cm: 1.2833
    f2_slew_deg_s: 32.371
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.1153
    depth_aae_cm_std: 0.047248
    depth_sde_cm: 1.5835
    depth_sde_cm_std: 0.054622
    depth_mae_cm: 5.5367
    depth_mae_cm_std: 0.45789
    pitch_aae_deg: 0.25499
    pitch_aae_deg_std: 0.019046
    elevator_iaci_deg_s: 106.36
    elevator_iaci_deg_s_std: 2.4864
    elevator_sdci_deg: 2.1985
    elevator_sdci_deg_std: 0.043658
    slew_deg_s: 32.872
    slew_deg_s_std: 0.67246
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.1325
    - 1.0678
    - 1.0719
    - 1.1718
    - 1.1189
    - 1.0189
    - 1.1754
    - 1.1562
    - 1.1148
    - 1.1248
    seeds_slew_deg_s:
    - 33.203
    - 33.379
    - 31.682
    - 32.173
    - 33.678
    - 33.011
    - 32.652
    - 33.817
    - 32.087
    - 33.036
- guidance:
    tf: 7.107
    lookahead: 18.72
  controller:
    wc: 1.932
    wo_ratio: 2.008
  tuning:
    f1_depth_aae_cm: 1.2538
    f2_slew_deg_s: 34.387
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.11
    depth_aae_cm_std: 0.045684
    depth_sde_cm: 1.5905
    depth_sde_cm_std: 0.054307
    depth_mae_cm: 5.6226
    depth_mae_cm_std: 0.44629
    pitch_aae_deg: 0.2506
    pitch_aae_deg_std: 0.018223
    elevator_iaci_deg_s: 111.39
    elevator_iaci_deg_s_std: 2.643
    elevator_sdci_deg: 2.3038
    elevator_sdci_deg_std: 0.045771
    slew_deg_s: 34.929
    slew_deg_s_std: 0.71097
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.1271
    - 1.064
    - 1.0715
    - 1.1658
    - 1.1133
    - 1.015
    - 1.1703
    - 1.1423
    - 1.1084
    - 1.1223
    seeds_slew_deg_s:
    - 35.28
    - 35.461
    - 33.663
    - 34.189
    - 35.771
    - 35.078
    - 34.696
    - 35.935
    - 34.109
    - 35.104
- guidance:
    tf: 7.107
    lookahead: 15.47
  controller:
    wc: 2.212
    wo_ratio: 2.001
  tuning:
    f1_depth_aae_cm: 1.2208
    f2_slew_deg_s: 50.975
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.0741
    depth_aae_cm_std: 0.039125
    depth_sde_cm: 1.5923
    depth_sde_cm_std: 0.049339
    depth_mae_cm: 5.9031
    depth_mae_cm_std: 0.3921
    pitch_aae_deg: 0.23651
    pitch_aae_deg_std: 0.015078
    elevator_iaci_deg_s: 152.35
    elevator_iaci_deg_s_std: 3.8001
    elevator_sdci_deg: 3.1636
    elevator_sdci_deg_std: 0.061965
    slew_deg_s: 51.918
    slew_deg_s_std: 1.0369
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.0873
    - 1.037
    - 1.0447
    - 1.1289
    - 1.0767
    - 0.99244
    - 1.1233
    - 1.0764
    - 1.0721
    - 1.1019
    seeds_slew_deg_s:
    - 52.434
    - 52.648
    - 49.963
    - 50.917
    - 53.124
    - 52.125
    - 51.535
    - 53.424
    - 50.843
    - 52.162
- guidance:
    tf: 6.853
    lookahead: 19.05
  controller:
    wc: 1.8
    wo_ratio: 2.947
  tuning:
    f1_depth_aae_cm: 1.1563
    f2_slew_deg_s: 59.654
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.0321
    depth_aae_cm_std: 0.04504
    depth_sde_cm: 1.5734
    depth_sde_cm_std: 0.061577
    depth_mae_cm: 5.8934
    depth_mae_cm_std: 0.43073
    pitch_aae_deg: 0.22558
    pitch_aae_deg_std: 0.014567
    elevator_iaci_deg_s: 169.79
    elevator_iaci_deg_s_std: 4.3205
    elevator_sdci_deg: 3.5291
    elevator_sdci_deg_std: 0.067225
    slew_deg_s: 60.822
    slew_deg_s_std: 1.2154
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.0251
    - 0.99792
    - 1.01
    - 1.0806
    - 1.0156
    - 0.94789
    - 1.1218
    - 1.0292
    - 1.0324
    - 1.0604
    seeds_slew_deg_s:
    - 61.385
    - 61.705
    - 58.447
    - 59.709
    - 62.195
    - 61.084
    - 60.333
    - 62.613
    - 59.67
    - 61.075
- guidance:
    tf: 6.819
    lookahead: 18.65
  controller:
    wc: 1.899
    wo_ratio: 2.945
  tuning:
    f1_depth_aae_cm: 1.1405
    f2_slew_deg_s: 69.583
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.0158
    depth_aae_cm_std: 0.042634
    depth_sde_cm: 1.5688
    depth_sde_cm_std: 0.059713
    depth_mae_cm: 5.9558
    depth_mae_cm_std: 0.42157
    pitch_aae_deg: 0.22562
    pitch_aae_deg_std: 0.013338
    elevator_iaci_deg_s: 193.03
    elevator_iaci_deg_s_std: 5.0038
    elevator_sdci_deg: 4.0163
    elevator_sdci_deg_std: 0.075798
    slew_deg_s: 70.987
    slew_deg_s_std: 1.4196
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.0093
    - 0.98525
    - 0.99343
    - 1.064
    - 0.99893
    - 0.93578
    - 1.0979
    - 1.0115
    - 1.0159
    - 1.0464
    seeds_slew_deg_s:
    - 71.64
    - 72.047
    - 68.136
    - 69.735
    - 72.527
    - 71.332
    - 70.408
    - 73.083
    - 69.714
    - 71.252
- guidance:
    tf: 6.482
    lookahead: 15.89
  controller:
    wc: 2.751
    wo_ratio: 2.03
  tuning:
    f1_depth_aae_cm: 1.0457
    f2_slew_deg_s: 99.71
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.91716
    depth_aae_cm_std: 0.033649
    depth_sde_cm: 1.4313
    depth_sde_cm_std: 0.046978
    depth_mae_cm: 5.5836
    depth_mae_cm_std: 0.3645
    pitch_aae_deg: 0.23533
    pitch_aae_deg_std: 0.010767
    elevator_iaci_deg_s: 266.62
    elevator_iaci_deg_s_std: 6.9949
    elevator_sdci_deg: 5.5591
    elevator_sdci_deg_std: 0.10429
    slew_deg_s: 101.79
    slew_deg_s_std: 2.0506
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.92234
    - 0.88967
    - 0.89425
    - 0.96799
    - 0.91014
    - 0.85051
    - 0.9611
    - 0.91516
    - 0.91202
    - 0.94845
    seeds_slew_deg_s:
    - 102.72
    - 103.4
    - 97.511
    - 100.11
    - 103.82
    - 102.35
    - 100.97
    - 104.84
    - 100.09
    - 102.11
- guidance:
    tf: 6.474
    lookahead: 12.67
  controller:
    wc: 2.778
    wo_ratio: 2.033
  tuning:
    f1_depth_aae_cm: 1.0399
    f2_slew_deg_s: 102.89
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.91081
    depth_aae_cm_std: 0.032876
    depth_sde_cm: 1.4016
    depth_sde_cm_std: 0.044445
    depth_mae_cm: 5.4718
    depth_mae_cm_std: 0.35234
    pitch_aae_deg: 0.23748
    pitch_aae_deg_std: 0.010813
    elevator_iaci_deg_s: 273.82
    elevator_iaci_deg_s_std: 7.1671
    elevator_sdci_deg: 5.7105
    elevator_sdci_deg_std: 0.10685
    slew_deg_s: 105.05
    slew_deg_s_std: 2.1189
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.9189
    - 0.88316
    - 0.88464
    - 0.96318
    - 0.90697
    - 0.84621
    - 0.94843
    - 0.90873
    - 0.90667
    - 0.94124
    seeds_slew_deg_s:
    - 106.01
    - 106.72
    - 100.61
    - 103.34
    - 107.13
    - 105.64
    - 104.2
    - 108.21
    - 103.31
    - 105.37
- guidance:
    tf: 6.398
    lookahead: 12.72
  controller:
    wc: 2.617
    wo_ratio: 2.355
  tuning:
    f1_depth_aae_cm: 1.0237
    f2_slew_deg_s: 114.0
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.89776
    depth_aae_cm_std: 0.032798
    depth_sde_cm: 1.39
    depth_sde_cm_std: 0.046192
    depth_mae_cm: 5.4485
    depth_mae_cm_std: 0.35943
    pitch_aae_deg: 0.23741
    pitch_aae_deg_std: 0.010342
    elevator_iaci_deg_s: 296.89
    elevator_iaci_deg_s_std: 7.667
    elevator_sdci_deg: 6.196
    elevator_sdci_deg_std: 0.11525
    slew_deg_s: 116.46
    slew_deg_s_std: 2.369
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.90177
    - 0.87091
    - 0.87344
    - 0.94795
    - 0.88935
    - 0.83368
    - 0.94104
    - 0.89686
    - 0.89559
    - 0.92697
    seeds_slew_deg_s:
    - 117.49
    - 118.32
    - 111.39
    - 114.71
    - 118.74
    - 117.14
    - 115.5
    - 120.0
    - 114.55
    - 116.75
- guidance:
    tf: 6.187
    lookahead: 12.71
  controller:
    wc: 2.749
    wo_ratio: 2.355
  tuning:
    f1_depth_aae_cm: 0.98448
    f2_slew_deg_s: 131.49
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.85504
    depth_aae_cm_std: 0.031685
    depth_sde_cm: 1.3301
    depth_sde_cm_std: 0.045476
    depth_mae_cm: 5.2595
    depth_mae_cm_std: 0.34757
    pitch_aae_deg: 0.24114
    pitch_aae_deg_std: 0.0098985
    elevator_iaci_deg_s: 335.53
    elevator_iaci_deg_s_std: 8.5957
    elevator_sdci_deg: 7.0053
    elevator_sdci_deg_std: 0.13327
    slew_deg_s: 134.35
    slew_deg_s_std: 2.79
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.85953
    - 0.82862
    - 0.83621
    - 0.90477
    - 0.84669
    - 0.79282
    - 0.89652
    - 0.85626
    - 0.84642
    - 0.88252
    seeds_slew_deg_s:
    - 135.51
    - 136.45
    - 128.34
    - 132.44
    - 137.01
    - 135.18
    - 133.25
    - 138.59
    - 132.05
    - 134.66
- guidance:
    tf: 5.91
    lookahead: 19.14
  controller:
    wc: 3.021
    wo_ratio: 2.071
  tuning:
    f1_depth_aae_cm: 0.91819
    f2_slew_deg_s: 136.1
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.80901
    depth_aae_cm_std: 0.031985
    depth_sde_cm: 1.2827
    depth_sde_cm_std: 0.046924
    depth_mae_cm: 5.1184
    depth_mae_cm_std: 0.3464
    pitch_aae_deg: 0.2424
    pitch_aae_deg_std: 0.0096562
    elevator_iaci_deg_s: 347.61
    elevator_iaci_deg_s_std: 8.9456
    elevator_sdci_deg: 7.2572
    elevator_sdci_deg_std: 0.13973
    slew_deg_s: 139.04
    slew_deg_s_std: 2.9059
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.81372
    - 0.78027
    - 0.79757
    - 0.85689
    - 0.8059
    - 0.74518
    - 0.8537
    - 0.81037
    - 0.79275
    - 0.83376
    seeds_slew_deg_s:
    - 140.29
    - 141.21
    - 132.79
    - 137.02
    - 141.8
    - 139.9
    - 137.92
    - 143.47
    - 136.65
    - 139.38
- guidance:
    tf: 5.899
    lookahead: 19.03
  controller:
    wc: 3.021
    wo_ratio: 2.071
  tuning:
    f1_depth_aae_cm: 0.91606
    f2_slew_deg_s: 136.1
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.80725
    depth_aae_cm_std: 0.03201
    depth_sde_cm: 1.2791
    depth_sde_cm_std: 0.046843
    depth_mae_cm: 5.1053
    depth_mae_cm_std: 0.34596
    pitch_aae_deg: 0.2425
    pitch_aae_deg_std: 0.0096629
    elevator_iaci_deg_s: 347.61
    elevator_iaci_deg_s_std: 8.9453
    elevator_sdci_deg: 7.2571
    elevator_sdci_deg_std: 0.13973
    slew_deg_s: 139.04
    slew_deg_s_std: 2.9059
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.81219
    - 0.77831
    - 0.79578
    - 0.85529
    - 0.80428
    - 0.74343
    - 0.85183
    - 0.8086
    - 0.79089
    - 0.83189
    seeds_slew_deg_s:
    - 140.29
    - 141.21
    - 132.79
    - 137.02
    - 141.8
    - 139.9
    - 137.92
    - 143.47
    - 136.65
    - 139.38
- guidance:
    tf: 5.92
    lookahead: 17.0
  controller:
    wc: 3.073
    wo_ratio: 2.225
  tuning:
    f1_depth_aae_cm: 0.91398
    f2_slew_deg_s: 162.95
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.80366
    depth_aae_cm_std: 0.02849
    depth_sde_cm: 1.2761
    depth_sde_cm_std: 0.04589
    depth_mae_cm: 5.0999
    depth_mae_cm_std: 0.34948
    pitch_aae_deg: 0.24662
    pitch_aae_deg_std: 0.0098615
    elevator_iaci_deg_s: 405.12
    elevator_iaci_deg_s_std: 10.264
    elevator_sdci_deg: 8.4534
    elevator_sdci_deg_std: 0.16707
    slew_deg_s: 166.66
    slew_deg_s_std: 3.5631
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.80774
    - 0.77988
    - 0.79325
    - 0.85078
    - 0.79843
    - 0.7474
    - 0.84304
    - 0.80337
    - 0.79139
    - 0.82128
    seeds_slew_deg_s:
    - 168.13
    - 169.24
    - 159.08
    - 164.35
    - 170.25
    - 167.29
    - 165.39
    - 172.29
    - 163.71
    - 166.86
- guidance:
    tf: 5.91
    lookahead: 17.0
  controller:
    wc: 2.978
    wo_ratio: 2.384
  tuning:
    f1_depth_aae_cm: 0.91175
    f2_slew_deg_s: 168.99
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.80386
    depth_aae_cm_std: 0.02792
    depth_sde_cm: 1.2764
    depth_sde_cm_std: 0.046187
    depth_mae_cm: 5.1009
    depth_mae_cm_std: 0.35764
    pitch_aae_deg: 0.2471
    pitch_aae_deg_std: 0.0099597
    elevator_iaci_deg_s: 416.84
    elevator_iaci_deg_s_std: 10.513
    elevator_sdci_deg: 8.6955
    elevator_sdci_deg_std: 0.17178
    slew_deg_s: 172.89
    slew_deg_s_std: 3.7021
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.80822
    - 0.78086
    - 0.79402
    - 0.85054
    - 0.79656
    - 0.75017
    - 0.84514
    - 0.80088
    - 0.79362
    - 0.81861
    seeds_slew_deg_s:
    - 174.38
    - 175.56
    - 165.06
    - 170.52
    - 176.66
    - 173.47
    - 171.54
    - 178.83
    - 169.86
    - 173.04
- guidance:
    tf: 5.91
    lookahead: 17.0
  controller:
    wc: 3.021
    wo_ratio: 2.384
  tuning:
    f1_depth_aae_cm: 0.90886
    f2_slew_deg_s: 175.88
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.80243
    depth_aae_cm_std: 0.027081
    depth_sde_cm: 1.275
    depth_sde_cm_std: 0.045563
    depth_mae_cm: 5.0972
    depth_mae_cm_std: 0.35768
    pitch_aae_deg: 0.24837
    pitch_aae_deg_std: 0.010185
    elevator_iaci_deg_s: 431.69
    elevator_iaci_deg_s_std: 10.906
    elevator_sdci_deg: 9.0005
    elevator_sdci_deg_std: 0.17817
    slew_deg_s: 180.0
    slew_deg_s_std: 3.8712
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.80741
    - 0.78075
    - 0.79343
    - 0.84873
    - 0.79311
    - 0.75186
    - 0.84358
    - 0.79697
    - 0.79329
    - 0.8152
    seeds_slew_deg_s:
    - 181.52
    - 182.76
    - 171.78
    - 177.56
    - 183.92
    - 180.48
    - 178.6
    - 186.27
    - 176.9
    - 180.17
- guidance:
    tf: 5.91
    lookahead: 14.39
  controller:
    wc: 2.978
    wo_ratio: 2.46
  tuning:
    f1_depth_aae_cm: 0.90805
    f2_slew_deg_s: 178.82
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.80144
    depth_aae_cm_std: 0.026571
    depth_sde_cm: 1.2614
    depth_sde_cm_std: 0.043709
    depth_mae_cm: 5.0383
    depth_mae_cm_std: 0.35137
    pitch_aae_deg: 0.24959
    pitch_aae_deg_std: 0.010217
    elevator_iaci_deg_s: 437.27
    elevator_iaci_deg_s_std: 11.045
    elevator_sdci_deg: 9.1153
    elevator_sdci_deg_std: 0.18002
    slew_deg_s: 183.02
    slew_deg_s_std: 3.9344
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.8085
    - 0.78032
    - 0.79068
    - 0.8493
    - 0.78929
    - 0.7536
    - 0.83983
    - 0.79459
    - 0.79452
    - 0.81378
    seeds_slew_deg_s:
    - 184.55
    - 185.81
    - 174.66
    - 180.6
    - 187.0
    - 183.47
    - 181.6
    - 189.43
    - 179.91
    - 183.19
- guidance:
    tf: 5.654
    lookahead: 19.16
  controller:
    wc: 3.651
    wo_ratio: 2.029
  tuning:
    f1_depth_aae_cm: 0.84932
    f2_slew_deg_s: 223.1
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.75462
    depth_aae_cm_std: 0.028378
    depth_sde_cm: 1.1984
    depth_sde_cm_std: 0.040513
    depth_mae_cm: 4.8075
    depth_mae_cm_std: 0.3224
    pitch_aae_deg: 0.26102
    pitch_aae_deg_std: 0.011293
    elevator_iaci_deg_s: 536.18
    elevator_iaci_deg_s_std: 13.894
    elevator_sdci_deg: 11.082
    elevator_sdci_deg_std: 0.21685
    slew_deg_s: 227.96
    slew_deg_s_std: 4.8333
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.77468
    - 0.73368
    - 0.75208
    - 0.79288
    - 0.72737
    - 0.72396
    - 0.80626
    - 0.71837
    - 0.75349
    - 0.76343
    seeds_slew_deg_s:
    - 230.03
    - 231.85
    - 216.75
    - 225.62
    - 232.91
    - 227.92
    - 226.43
    - 234.78
    - 224.88
    - 228.39
- guidance:
    tf: 5.462
    lookahead: 12.6
  controller:
    wc: 3.722
    wo_ratio: 2.008
  tuning:
    f1_depth_aae_cm: 0.84657
    f2_slew_deg_s: 230.57
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.72333
    depth_aae_cm_std: 0.029459
    depth_sde_cm: 1.1152
    depth_sde_cm_std: 0.035095
    depth_mae_cm: 4.4721
    depth_mae_cm_std: 0.30538
    pitch_aae_deg: 0.26678
    pitch_aae_deg_std: 0.011762
    elevator_iaci_deg_s: 552.54
    elevator_iaci_deg_s_std: 14.302
    elevator_sdci_deg: 11.396
    elevator_sdci_deg_std: 0.22198
    slew_deg_s: 235.54
    slew_deg_s_std: 4.9747
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.75285
    - 0.69551
    - 0.72361
    - 0.76732
    - 0.6937
    - 0.69683
    - 0.76676
    - 0.68377
    - 0.72166
    - 0.73127
    seeds_slew_deg_s:
    - 237.62
    - 239.72
    - 223.9
    - 233.36
    - 240.55
    - 235.41
    - 233.91
    - 242.45
    - 232.42
    - 236.02
- guidance:
    tf: 5.551
    lookahead: 18.41
  controller:
    wc: 3.72
    wo_ratio: 2.027
  tuning:
    f1_depth_aae_cm: 0.83321
    f2_slew_deg_s: 233.66
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.74085
    depth_aae_cm_std: 0.030459
    depth_sde_cm: 1.1664
    depth_sde_cm_std: 0.039593
    depth_mae_cm: 4.6735
    depth_mae_cm_std: 0.31995
    pitch_aae_deg: 0.26474
    pitch_aae_deg_std: 0.011773
    elevator_iaci_deg_s: 559.06
    elevator_iaci_deg_s_std: 14.443
    elevator_sdci_deg: 11.52
    elevator_sdci_deg_std: 0.2238
    slew_deg_s: 238.68
    slew_deg_s_std: 5.0291
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.76524
    - 0.71565
    - 0.74232
    - 0.78079
    - 0.70673
    - 0.71679
    - 0.79437
    - 0.69824
    - 0.7425
    - 0.7459
    seeds_slew_deg_s:
    - 240.72
    - 242.96
    - 226.9
    - 236.55
    - 243.73
    - 238.54
    - 236.98
    - 245.65
    - 235.56
    - 239.23
- guidance:
    tf: 5.462
    lookahead: 14.32
  controller:
    wc: 3.615
    wo_ratio: 2.156
  tuning:
    f1_depth_aae_cm: 0.82274
    f2_slew_deg_s: 239.42
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.73191
    depth_aae_cm_std: 0.033375
    depth_sde_cm: 1.1293
    depth_sde_cm_std: 0.036043
    depth_mae_cm: 4.51
    depth_mae_cm_std: 0.31681
    pitch_aae_deg: 0.2685
    pitch_aae_deg_std: 0.012349
    elevator_iaci_deg_s: 569.86
    elevator_iaci_deg_s_std: 14.672
    elevator_sdci_deg: 11.724
    elevator_sdci_deg_std: 0.2267
    slew_deg_s: 244.53
    slew_deg_s_std: 5.1375
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.76387
    - 0.70045
    - 0.73555
    - 0.77754
    - 0.68931
    - 0.71573
    - 0.78243
    - 0.6832
    - 0.73712
    - 0.73394
    seeds_slew_deg_s:
    - 246.43
    - 249.0
    - 232.45
    - 242.55
    - 249.63
    - 244.31
    - 242.67
    - 251.64
    - 241.39
    - 245.22
paper:
  tuning:
    f1_depth_aae_cm: null
    f2_slew_deg_s: null
    violation: 200.0
  evaluation:
    depth_aae_cm: null
    depth_aae_cm_std: null
    depth_sde_cm: null
    depth_sde_cm_std: null
    depth_mae_cm: null
    depth_mae_cm_std: null
    pitch_aae_deg: null
    pitch_aae_deg_std: null
    elevator_iaci_deg_s: null
    elevator_iaci_deg_s_std: null
    elevator_sdci_deg: null
    elevator_sdci_deg_std: null
    slew_deg_s: null
    slew_deg_s_std: null
    ok: 0
    converges: 0
    seeds_depth_aae_cm:
    - null
    - null
    - null
    - null
    - null
    - null
    - null
    - null
    - null
    - null
    seeds_slew_deg_s:
    - null
    - null
    - null
    - null
    - null
    - null
    - null
    - null
    - null
    - null
restarts:
- seed: 0
  sims: 1600
  hypervolume: 18.879
  front:
  - - 732.14
    - 0.081825
  - - 269.22
    - 0.082946
  - - 236.11
    - 0.106
  - - 235.57
    - 0.106
  - - 158.07
    - 0.11298
  - - 120.87
    - 0.12933
  - - 109.47
    - 0.13151
  - - 108.81
    - 0.38753
  - - 94.902
    - 0.48764
  - - 86.98
    - 0.81787
  - - 75.211
    - 1.0543
  - - 71.291
    - 1.4777
  - - 14.425
    - 1.8254
  - - 11.627
    - 4.6068
  - - 5.6389
    - 5.6712
  - - 1.6975
    - 15.352
  - - 1.5663
    - 20.475
  - - 1.3999
    - 36.233
  - - 1.368
    - 37.709
  - - 1.3276
    - 65.646
  - - 1.3127
    - 68.637
  - - 1.2476
    - 71.612
  - - 1.2117
    - 85.959
  - - 1.1746
    - 119.37
  - - 1.1742
    - 119.61
  - - 1.1666
    - 133.42
  - - 0.91812
    - 136.1
  - - 0.91603
    - 136.1
  - - 0.91399
    - 162.84
  - - 0.91174
    - 168.86
  - - 0.90882
    - 175.81
  - - 0.90803
    - 178.72
- seed: 1
  sims: 1600
  hypervolume: 11.623
  front:
  - - 151.23
    - 0.12365
  - - 138.53
    - 0.12381
  - - 136.15
    - 0.23619
  - - 115.39
    - 0.24362
  - - 111.38
    - 0.26824
  - - 103.31
    - 0.37429
  - - 94.653
    - 0.61357
  - - 85.666
    - 0.73521
  - - 81.185
    - 1.5327
  - - 68.29
    - 1.7166
  - - 64.599
    - 2.0116
  - - 15.023
    - 2.0492
  - - 10.913
    - 2.5256
  - - 7.7395
    - 4.8581
  - - 5.3394
    - 16.081
  - - 4.4795
    - 20.386
  - - 1.2834
    - 32.383
  - - 1.2538
    - 34.405
  - - 1.2209
    - 50.965
  - - 1.1563
    - 59.648
  - - 1.1406
    - 69.628
  - - 1.0456
    - 99.646
  - - 1.04
    - 102.87
  - - 1.0236
    - 114.09
  - - 0.98453
    - 131.4
  - - 0.9726
    - 140.81
  - - 0.97083
    - 152.58
  - - 0.97078
    - 153.0
  - - 0.96508
    - 165.83
  - - 0.96142
    - 180.56
  - - 0.95966
    - 194.66
  - - 0.92887
    - 200.95
- seed: 2
  sims: 1600
  hypervolume: 31.776
  front:
  - - 255.53
    - 0.078853
  - - 185.9
    - 0.081436
  - - 182.91
    - 0.081474
  - - 165.38
    - 0.088977
  - - 149.09
    - 0.11793
  - - 142.52
    - 0.1805
  - - 113.06
    - 0.19048
  - - 105.9
    - 0.20138
  - - 105.9
    - 0.20139
  - - 97.418
    - 0.20375
  - - 89.606
    - 0.20899
  - - 89.563
    - 0.20901
  - - 19.949
    - 2.0451
  - - 13.633
    - 2.8581
  - - 7.9865
    - 3.2759
  - - 4.3607
    - 5.8683
  - - 2.8146
    - 7.894
  - - 1.9442
    - 15.129
  - - 1.8156
    - 18.117
  - - 1.7895
    - 21.183
  - - 1.6417
    - 32.263
  - - 1.6123
    - 32.768
  - - 1.6103
    - 33.54
  - - 1.1242
    - 116.41
  - - 1.1201
    - 138.52
  - - 1.0918
    - 217.35
  - - 0.84928
    - 223.08
  - - 0.84474
    - 230.7
  - - 0.83326
    - 233.69
  - - 0.82273
    - 239.37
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
    git_commit: 7f7ade04959b319a2e81f4e3e7adce04c5d3a8e6
    git_dirty: true
  date: '2026-12-17T18:15:37Z'
  wall_seconds: 1843.54
  simulation_seconds: 1787.91
