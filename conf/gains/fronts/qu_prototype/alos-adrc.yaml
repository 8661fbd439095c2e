# Tracking-effort front, written by depthbench-tune --fronts (docs/tuning.md); do not edit by hand.
# points: the rounded front (tuning objectives f1, f2; evaluation means over seeds 0-9);
# gains=tuned selects from it (tuned_effort=<deg/s>).
plant: qu_prototype
guidance: alos
controller: adrc
points:
- guidance:
    lookahead: 12.91
    gamma: 0.1149
  controller:
    wc: 0.1001
    wo_ratio: 2.025
  tuning:
    f1_depth_aae_cm: 749.43
    f2_slew_deg_s: 0.061703
    violation: 0.0
  evaluation:
    depth_aae_cm: 528.45
    depth_aae_cm_std: 2.3949
    depth_sde_cm: 279.6
    depth_sde_cm_std: 0.070407
    depth_mae_cm: 1071.7
    depth_mae_cm_std: 1.5881
    pitch_aae_deg: 48.296
    pitch_aae_deg_std: 0.089365
    elevator_iaci_deg_s: 62.13
    elevator_iaci_deg_s_std: 0.019615
    elevator_sdci_deg: 0.19714
    elevator_sdci_deg_std: 0.00021557
    slew_deg_s: 0.059664
    slew_deg_s_std: 0.00011917
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 528.03
    - 525.82
    - 524.04
    - 528.55
    - 530.48
    - 528.61
    - 526.09
    - 530.0
    - 530.81
    - 532.07
    seeds_slew_deg_s:
    - 0.059614
    - 0.059776
    - 0.059519
    - 0.059468
    - 0.0596
    - 0.059677
    - 0.059907
    - 0.059669
    - 0.059683
    - 0.059726
- guidance:
    lookahead: 9.944
    gamma: 0.1786
  controller:
    wc: 0.1003
    wo_ratio: 2.056
  tuning:
    f1_depth_aae_cm: 714.41
    f2_slew_deg_s: 0.063039
    violation: 0.0
  evaluation:
    depth_aae_cm: 492.97
    depth_aae_cm_std: 2.2263
    depth_sde_cm: 268.97
    depth_sde_cm_std: 0.069516
    depth_mae_cm: 1034.1
    depth_mae_cm_std: 1.9529
    pitch_aae_deg: 51.651
    pitch_aae_deg_std: 0.1028
    elevator_iaci_deg_s: 59.934
    elevator_iaci_deg_s_std: 0.010545
    elevator_sdci_deg: 0.20813
    elevator_sdci_deg_std: 0.00022775
    slew_deg_s: 0.061477
    slew_deg_s_std: 0.00010935
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 492.55
    - 490.51
    - 488.85
    - 493.0
    - 494.84
    - 493.08
    - 490.84
    - 494.49
    - 495.21
    - 496.29
    seeds_slew_deg_s:
    - 0.061435
    - 0.061519
    - 0.061436
    - 0.061394
    - 0.061258
    - 0.061425
    - 0.061603
    - 0.061662
    - 0.061559
    - 0.06148
- guidance:
    lookahead: 5.207
    gamma: 0.1569
  controller:
    wc: 0.1007
    wo_ratio: 2.035
  tuning:
    f1_depth_aae_cm: 632.1
    f2_slew_deg_s: 0.063525
    violation: 0.0
  evaluation:
    depth_aae_cm: 409.32
    depth_aae_cm_std: 1.614
    depth_sde_cm: 244.1
    depth_sde_cm_std: 0.12695
    depth_mae_cm: 904.4
    depth_mae_cm_std: 1.3885
    pitch_aae_deg: 60.541
    pitch_aae_deg_std: 0.11441
    elevator_iaci_deg_s: 55.364
    elevator_iaci_deg_s_std: 0.022661
    elevator_sdci_deg: 0.22278
    elevator_sdci_deg_std: 0.00021415
    slew_deg_s: 0.062806
    slew_deg_s_std: 0.0001258
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 408.98
    - 407.55
    - 406.32
    - 409.29
    - 410.67
    - 409.38
    - 407.84
    - 410.5
    - 411.01
    - 411.66
    seeds_slew_deg_s:
    - 0.062643
    - 0.062821
    - 0.062664
    - 0.062808
    - 0.062686
    - 0.062723
    - 0.062956
    - 0.063054
    - 0.06288
    - 0.062826
- guidance:
    lookahead: 4.794
    gamma: 0.1569
  controller:
    wc: 0.1007
    wo_ratio: 2.136
  tuning:
    f1_depth_aae_cm: 598.27
    f2_slew_deg_s: 0.066707
    violation: 0.0
  evaluation:
    depth_aae_cm: 374.53
    depth_aae_cm_std: 1.5247
    depth_sde_cm: 235.73
    depth_sde_cm_std: 0.19009
    depth_mae_cm: 846.51
    depth_mae_cm_std: 1.1734
    pitch_aae_deg: 59.69
    pitch_aae_deg_std: 0.11962
    elevator_iaci_deg_s: 53.515
    elevator_iaci_deg_s_std: 0.031746
    elevator_sdci_deg: 0.2336
    elevator_sdci_deg_std: 0.00021796
    slew_deg_s: 0.066762
    slew_deg_s_std: 0.00014679
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 374.22
    - 372.85
    - 371.7
    - 374.48
    - 375.83
    - 374.55
    - 373.16
    - 375.69
    - 376.15
    - 376.72
    seeds_slew_deg_s:
    - 0.06675
    - 0.066772
    - 0.066682
    - 0.066591
    - 0.066585
    - 0.066802
    - 0.06702
    - 0.067022
    - 0.066651
    - 0.066748
- guidance:
    lookahead: 1.971
    gamma: 0.0001645
  controller:
    wc: 0.1029
    wo_ratio: 2.055
  tuning:
    f1_depth_aae_cm: 568.48
    f2_slew_deg_s: 0.066907
    violation: 0.0
  evaluation:
    depth_aae_cm: 369.67
    depth_aae_cm_std: 0.68262
    depth_sde_cm: 236.2
    depth_sde_cm_std: 0.34627
    depth_mae_cm: 831.5
    depth_mae_cm_std: 0.31922
    pitch_aae_deg: 59.563
    pitch_aae_deg_std: 0.085108
    elevator_iaci_deg_s: 53.743
    elevator_iaci_deg_s_std: 0.056373
    elevator_sdci_deg: 0.23703
    elevator_sdci_deg_std: 0.00015433
    slew_deg_s: 0.068563
    slew_deg_s_std: 0.00013468
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 369.56
    - 368.95
    - 368.37
    - 369.62
    - 370.32
    - 369.55
    - 369.1
    - 370.2
    - 370.43
    - 370.57
    seeds_slew_deg_s:
    - 0.068649
    - 0.068545
    - 0.068548
    - 0.068315
    - 0.068351
    - 0.068628
    - 0.068673
    - 0.068769
    - 0.068512
    - 0.068638
- guidance:
    lookahead: 1.297
    gamma: 0.0001189
  controller:
    wc: 0.1
    wo_ratio: 2.205
  tuning:
    f1_depth_aae_cm: 502.02
    f2_slew_deg_s: 0.068708
    violation: 0.0
  evaluation:
    depth_aae_cm: 304.28
    depth_aae_cm_std: 0.11825
    depth_sde_cm: 224.95
    depth_sde_cm_std: 0.48542
    depth_mae_cm: 730.23
    depth_mae_cm_std: 0.8285
    pitch_aae_deg: 60.91
    pitch_aae_deg_std: 0.023278
    elevator_iaci_deg_s: 51.891
    elevator_iaci_deg_s_std: 0.076051
    elevator_sdci_deg: 0.24501
    elevator_sdci_deg_std: 0.0001437
    slew_deg_s: 0.071941
    slew_deg_s_std: 0.0001191
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 304.33
    - 304.26
    - 304.08
    - 304.25
    - 304.47
    - 304.09
    - 304.25
    - 304.32
    - 304.38
    - 304.36
    seeds_slew_deg_s:
    - 0.072023
    - 0.071838
    - 0.071962
    - 0.071765
    - 0.071837
    - 0.072143
    - 0.071862
    - 0.072081
    - 0.071862
    - 0.072039
- guidance:
    lookahead: 1.443
    gamma: 0.0005259
  controller:
    wc: 0.1007
    wo_ratio: 2.217
  tuning:
    f1_depth_aae_cm: 501.52
    f2_slew_deg_s: 0.069907
    violation: 0.0
  evaluation:
    depth_aae_cm: 304.29
    depth_aae_cm_std: 0.13028
    depth_sde_cm: 222.64
    depth_sde_cm_std: 0.50691
    depth_mae_cm: 722.77
    depth_mae_cm_std: 0.84311
    pitch_aae_deg: 60.638
    pitch_aae_deg_std: 0.036089
    elevator_iaci_deg_s: 51.471
    elevator_iaci_deg_s_std: 0.078769
    elevator_sdci_deg: 0.24953
    elevator_sdci_deg_std: 0.00014662
    slew_deg_s: 0.072798
    slew_deg_s_std: 0.00012962
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 304.36
    - 304.27
    - 304.07
    - 304.26
    - 304.51
    - 304.08
    - 304.26
    - 304.33
    - 304.38
    - 304.39
    seeds_slew_deg_s:
    - 0.072868
    - 0.072608
    - 0.072807
    - 0.072642
    - 0.072672
    - 0.073034
    - 0.072759
    - 0.072932
    - 0.072761
    - 0.072898
- guidance:
    lookahead: 1.315
    gamma: 0.0001049
  controller:
    wc: 0.1021
    wo_ratio: 2.248
  tuning:
    f1_depth_aae_cm: 470.92
    f2_slew_deg_s: 0.072618
    violation: 0.0
  evaluation:
    depth_aae_cm: 284.93
    depth_aae_cm_std: 0.16296
    depth_sde_cm: 221.11
    depth_sde_cm_std: 0.55787
    depth_mae_cm: 690.21
    depth_mae_cm_std: 1.0443
    pitch_aae_deg: 58.311
    pitch_aae_deg_std: 0.01946
    elevator_iaci_deg_s: 51.437
    elevator_iaci_deg_s_std: 0.084889
    elevator_sdci_deg: 0.25612
    elevator_sdci_deg_std: 0.00014196
    slew_deg_s: 0.076213
    slew_deg_s_std: 0.00014658
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 285.07
    - 285.15
    - 285.05
    - 284.91
    - 285.02
    - 284.66
    - 285.1
    - 284.79
    - 284.76
    - 284.78
    seeds_slew_deg_s:
    - 0.076301
    - 0.07607
    - 0.076136
    - 0.07608
    - 0.075985
    - 0.076417
    - 0.076156
    - 0.07642
    - 0.076364
    - 0.0762
- guidance:
    lookahead: 4.116
    gamma: 0.07056
  controller:
    wc: 0.1136
    wo_ratio: 2.054
  tuning:
    f1_depth_aae_cm: 468.11
    f2_slew_deg_s: 0.07842
    violation: 0.0
  evaluation:
    depth_aae_cm: 259.64
    depth_aae_cm_std: 0.43868
    depth_sde_cm: 207.11
    depth_sde_cm_std: 0.58824
    depth_mae_cm: 630.94
    depth_mae_cm_std: 0.45257
    pitch_aae_deg: 50.004
    pitch_aae_deg_std: 0.1538
    elevator_iaci_deg_s: 48.73
    elevator_iaci_deg_s_std: 0.093243
    elevator_sdci_deg: 0.26628
    elevator_sdci_deg_std: 0.00026179
    slew_deg_s: 0.078407
    slew_deg_s_std: 0.0001684
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 259.78
    - 259.24
    - 258.79
    - 259.63
    - 260.26
    - 259.37
    - 259.38
    - 259.8
    - 259.92
    - 260.26
    seeds_slew_deg_s:
    - 0.07842
    - 0.078317
    - 0.078173
    - 0.07833
    - 0.078226
    - 0.078664
    - 0.078256
    - 0.078587
    - 0.07865
    - 0.078449
- guidance:
    lookahead: 1.501
    gamma: 0.0001115
  controller:
    wc: 0.1023
    wo_ratio: 2.462
  tuning:
    f1_depth_aae_cm: 442.27
    f2_slew_deg_s: 0.079431
    violation: 0.0
  evaluation:
    depth_aae_cm: 267.02
    depth_aae_cm_std: 0.26996
    depth_sde_cm: 216.33
    depth_sde_cm_std: 0.63103
    depth_mae_cm: 650.18
    depth_mae_cm_std: 1.1591
    pitch_aae_deg: 53.471
    pitch_aae_deg_std: 0.026215
    elevator_iaci_deg_s: 51.127
    elevator_iaci_deg_s_std: 0.10191
    elevator_sdci_deg: 0.27139
    elevator_sdci_deg_std: 0.00015517
    slew_deg_s: 0.0819
    slew_deg_s_std: 0.0001615
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 267.23
    - 267.39
    - 267.24
    - 266.99
    - 267.15
    - 266.69
    - 267.34
    - 266.74
    - 266.66
    - 266.77
    seeds_slew_deg_s:
    - 0.08183
    - 0.081798
    - 0.08179
    - 0.081943
    - 0.081773
    - 0.08226
    - 0.081659
    - 0.082046
    - 0.081979
    - 0.081918
- guidance:
    lookahead: 4.786
    gamma: 0.1563
  controller:
    wc: 0.1196
    wo_ratio: 2.036
  tuning:
    f1_depth_aae_cm: 440.03
    f2_slew_deg_s: 0.084137
    violation: 0.0
  evaluation:
    depth_aae_cm: 251.06
    depth_aae_cm_std: 0.89341
    depth_sde_cm: 213.04
    depth_sde_cm_std: 1.4186
    depth_mae_cm: 619.72
    depth_mae_cm_std: 2.803
    pitch_aae_deg: 42.163
    pitch_aae_deg_std: 0.13398
    elevator_iaci_deg_s: 50.276
    elevator_iaci_deg_s_std: 0.20796
    elevator_sdci_deg: 0.27326
    elevator_sdci_deg_std: 0.00033839
    slew_deg_s: 0.083357
    slew_deg_s_std: 0.00017644
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 251.48
    - 252.22
    - 252.6
    - 251.09
    - 250.51
    - 250.8
    - 251.77
    - 250.1
    - 249.96
    - 250.02
    seeds_slew_deg_s:
    - 0.083336
    - 0.083323
    - 0.083444
    - 0.08352
    - 0.083082
    - 0.083715
    - 0.083205
    - 0.083449
    - 0.083338
    - 0.083159
- guidance:
    lookahead: 3.641
    gamma: 0.06965
  controller:
    wc: 0.1035
    wo_ratio: 2.607
  tuning:
    f1_depth_aae_cm: 425.93
    f2_slew_deg_s: 0.084667
    violation: 0.0
  evaluation:
    depth_aae_cm: 236.1
    depth_aae_cm_std: 0.23552
    depth_sde_cm: 207.3
    depth_sde_cm_std: 0.94839
    depth_mae_cm: 590.04
    depth_mae_cm_std: 1.2775
    pitch_aae_deg: 45.578
    pitch_aae_deg_std: 0.16958
    elevator_iaci_deg_s: 48.959
    elevator_iaci_deg_s_std: 0.17688
    elevator_sdci_deg: 0.2737
    elevator_sdci_deg_std: 0.00041897
    slew_deg_s: 0.083872
    slew_deg_s_std: 0.0001709
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 236.37
    - 236.36
    - 236.23
    - 236.14
    - 236.27
    - 235.88
    - 236.29
    - 235.73
    - 235.74
    - 235.97
    seeds_slew_deg_s:
    - 0.083814
    - 0.083722
    - 0.083811
    - 0.083991
    - 0.08372
    - 0.084222
    - 0.083652
    - 0.084095
    - 0.083888
    - 0.083806
- guidance:
    lookahead: 4.346
    gamma: 0.1151
  controller:
    wc: 0.1188
    wo_ratio: 2.093
  tuning:
    f1_depth_aae_cm: 415.74
    f2_slew_deg_s: 0.085523
    violation: 0.0
  evaluation:
    depth_aae_cm: 243.2
    depth_aae_cm_std: 0.78917
    depth_sde_cm: 214.74
    depth_sde_cm_std: 1.2673
    depth_mae_cm: 606.85
    depth_mae_cm_std: 2.4541
    pitch_aae_deg: 42.52
    pitch_aae_deg_std: 0.15654
    elevator_iaci_deg_s: 50.434
    elevator_iaci_deg_s_std: 0.1943
    elevator_sdci_deg: 0.27563
    elevator_sdci_deg_std: 0.0003932
    slew_deg_s: 0.084307
    slew_deg_s_std: 0.00017008
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 243.57
    - 244.24
    - 244.54
    - 243.24
    - 242.73
    - 243.0
    - 243.82
    - 242.36
    - 242.21
    - 242.26
    seeds_slew_deg_s:
    - 0.084243
    - 0.08412
    - 0.084213
    - 0.08447
    - 0.084137
    - 0.08463
    - 0.084138
    - 0.084533
    - 0.084321
    - 0.084266
- guidance:
    lookahead: 1.499
    gamma: 0.0001115
  controller:
    wc: 0.1003
    wo_ratio: 2.772
  tuning:
    f1_depth_aae_cm: 404.28
    f2_slew_deg_s: 0.086099
    violation: 0.0
  evaluation:
    depth_aae_cm: 246.02
    depth_aae_cm_std: 0.39867
    depth_sde_cm: 213.68
    depth_sde_cm_std: 0.68355
    depth_mae_cm: 610.66
    depth_mae_cm_std: 1.318
    pitch_aae_deg: 50.884
    pitch_aae_deg_std: 0.02774
    elevator_iaci_deg_s: 51.182
    elevator_iaci_deg_s_std: 0.12172
    elevator_sdci_deg: 0.28501
    elevator_sdci_deg_std: 0.00018518
    slew_deg_s: 0.08767
    slew_deg_s_std: 0.00019779
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 246.24
    - 246.6
    - 246.51
    - 246.01
    - 246.0
    - 245.79
    - 246.44
    - 245.6
    - 245.47
    - 245.5
    seeds_slew_deg_s:
    - 0.087538
    - 0.087612
    - 0.087866
    - 0.087882
    - 0.08749
    - 0.088018
    - 0.087419
    - 0.087817
    - 0.087591
    - 0.087464
- guidance:
    lookahead: 1.499
    gamma: 0.0001161
  controller:
    wc: 0.1027
    wo_ratio: 2.772
  tuning:
    f1_depth_aae_cm: 378.65
    f2_slew_deg_s: 0.089282
    violation: 0.0
  evaluation:
    depth_aae_cm: 237.17
    depth_aae_cm_std: 0.49074
    depth_sde_cm: 212.92
    depth_sde_cm_std: 0.68537
    depth_mae_cm: 591.39
    depth_mae_cm_std: 1.4155
    pitch_aae_deg: 50.111
    pitch_aae_deg_std: 0.038731
    elevator_iaci_deg_s: 51.319
    elevator_iaci_deg_s_std: 0.12321
    elevator_sdci_deg: 0.29406
    elevator_sdci_deg_std: 0.00021472
    slew_deg_s: 0.090877
    slew_deg_s_std: 0.00023339
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 237.39
    - 237.88
    - 237.86
    - 237.19
    - 237.05
    - 236.99
    - 237.64
    - 236.69
    - 236.52
    - 236.5
    seeds_slew_deg_s:
    - 0.090767
    - 0.090753
    - 0.091238
    - 0.091146
    - 0.090638
    - 0.091195
    - 0.090626
    - 0.090981
    - 0.090831
    - 0.090593
- guidance:
    lookahead: 5.543
    gamma: 0.01924
  controller:
    wc: 0.1256
    wo_ratio: 2.217
  tuning:
    f1_depth_aae_cm: 376.78
    f2_slew_deg_s: 0.097078
    violation: 0.0
  evaluation:
    depth_aae_cm: 188.32
    depth_aae_cm_std: 0.25935
    depth_sde_cm: 183.11
    depth_sde_cm_std: 0.8178
    depth_mae_cm: 475.51
    depth_mae_cm_std: 0.72871
    pitch_aae_deg: 33.562
    pitch_aae_deg_std: 0.1359
    elevator_iaci_deg_s: 46.329
    elevator_iaci_deg_s_std: 0.16436
    elevator_sdci_deg: 0.29658
    elevator_sdci_deg_std: 0.00036795
    slew_deg_s: 0.096196
    slew_deg_s_std: 0.00028343
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 188.58
    - 188.68
    - 188.46
    - 188.36
    - 188.53
    - 188.18
    - 188.5
    - 187.91
    - 187.93
    - 188.12
    seeds_slew_deg_s:
    - 0.09613
    - 0.096111
    - 0.096698
    - 0.096507
    - 0.095865
    - 0.096408
    - 0.096178
    - 0.096293
    - 0.096091
    - 0.095679
- guidance:
    lookahead: 2.18
    gamma: 0.0001123
  controller:
    wc: 0.1239
    wo_ratio: 2.273
  tuning:
    f1_depth_aae_cm: 350.91
    f2_slew_deg_s: 0.098237
    violation: 0.0
  evaluation:
    depth_aae_cm: 225.24
    depth_aae_cm_std: 0.51832
    depth_sde_cm: 202.98
    depth_sde_cm_std: 0.6466
    depth_mae_cm: 554.0
    depth_mae_cm_std: 1.3445
    pitch_aae_deg: 42.226
    pitch_aae_deg_std: 0.04956
    elevator_iaci_deg_s: 50.483
    elevator_iaci_deg_s_std: 0.11386
    elevator_sdci_deg: 0.32485
    elevator_sdci_deg_std: 0.00031986
    slew_deg_s: 0.10007
    slew_deg_s_std: 0.00025539
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 225.41
    - 226.01
    - 225.99
    - 225.25
    - 225.12
    - 225.1
    - 225.69
    - 224.79
    - 224.59
    - 224.43
    seeds_slew_deg_s:
    - 0.10002
    - 0.099918
    - 0.10031
    - 0.10043
    - 0.10021
    - 0.10028
    - 0.10005
    - 0.099989
    - 0.10004
    - 0.099462
- guidance:
    lookahead: 4.984
    gamma: 0.06419
  controller:
    wc: 0.115
    wo_ratio: 2.675
  tuning:
    f1_depth_aae_cm: 348.11
    f2_slew_deg_s: 0.10041
    violation: 0.0
  evaluation:
    depth_aae_cm: 218.81
    depth_aae_cm_std: 0.5242
    depth_sde_cm: 216.38
    depth_sde_cm_std: 1.0031
    depth_mae_cm: 544.73
    depth_mae_cm_std: 1.2512
    pitch_aae_deg: 37.176
    pitch_aae_deg_std: 0.10412
    elevator_iaci_deg_s: 51.244
    elevator_iaci_deg_s_std: 0.19805
    elevator_sdci_deg: 0.29139
    elevator_sdci_deg_std: 0.000302
    slew_deg_s: 0.097877
    slew_deg_s_std: 0.00029875
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 219.1
    - 219.55
    - 219.57
    - 218.88
    - 218.68
    - 218.68
    - 219.19
    - 218.17
    - 218.07
    - 218.19
    seeds_slew_deg_s:
    - 0.097801
    - 0.097804
    - 0.0982
    - 0.098252
    - 0.097836
    - 0.09814
    - 0.09789
    - 0.097907
    - 0.097811
    - 0.097129
- guidance:
    lookahead: 4.284
    gamma: 0.4096
  controller:
    wc: 0.1173
    wo_ratio: 2.642
  tuning:
    f1_depth_aae_cm: 317.36
    f2_slew_deg_s: 0.10116
    violation: 0.0
  evaluation:
    depth_aae_cm: 232.86
    depth_aae_cm_std: 0.68175
    depth_sde_cm: 227.79
    depth_sde_cm_std: 0.9507
    depth_mae_cm: 569.26
    depth_mae_cm_std: 1.5403
    pitch_aae_deg: 46.277
    pitch_aae_deg_std: 0.064121
    elevator_iaci_deg_s: 53.554
    elevator_iaci_deg_s_std: 0.17455
    elevator_sdci_deg: 0.31901
    elevator_sdci_deg_std: 0.00034725
    slew_deg_s: 0.10037
    slew_deg_s_std: 0.00027921
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 233.11
    - 233.83
    - 233.95
    - 232.93
    - 232.57
    - 232.73
    - 233.4
    - 232.24
    - 232.0
    - 231.88
    seeds_slew_deg_s:
    - 0.10028
    - 0.10003
    - 0.10048
    - 0.10069
    - 0.10071
    - 0.10069
    - 0.10019
    - 0.10031
    - 0.10049
    - 0.099854
- guidance:
    lookahead: 1.423
    gamma: 0.0003798
  controller:
    wc: 0.1002
    wo_ratio: 3.402
  tuning:
    f1_depth_aae_cm: 305.39
    f2_slew_deg_s: 0.1015
    violation: 0.0
  evaluation:
    depth_aae_cm: 224.21
    depth_aae_cm_std: 0.67287
    depth_sde_cm: 218.96
    depth_sde_cm_std: 0.68744
    depth_mae_cm: 550.81
    depth_mae_cm_std: 1.6557
    pitch_aae_deg: 51.074
    pitch_aae_deg_std: 0.054861
    elevator_iaci_deg_s: 52.589
    elevator_iaci_deg_s_std: 0.13518
    elevator_sdci_deg: 0.32572
    elevator_sdci_deg_std: 0.00043428
    slew_deg_s: 0.10325
    slew_deg_s_std: 0.00023906
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 224.49
    - 225.19
    - 225.29
    - 224.32
    - 223.85
    - 224.16
    - 224.64
    - 223.52
    - 223.33
    - 223.35
    seeds_slew_deg_s:
    - 0.10311
    - 0.10314
    - 0.10333
    - 0.10359
    - 0.10348
    - 0.10361
    - 0.10308
    - 0.10311
    - 0.10321
    - 0.10282
- guidance:
    lookahead: 3.512
    gamma: 0.2774
  controller:
    wc: 0.1001
    wo_ratio: 3.707
  tuning:
    f1_depth_aae_cm: 295.88
    f2_slew_deg_s: 0.1063
    violation: 0.0
  evaluation:
    depth_aae_cm: 238.95
    depth_aae_cm_std: 0.85357
    depth_sde_cm: 238.23
    depth_sde_cm_std: 0.97631
    depth_mae_cm: 576.53
    depth_mae_cm_std: 1.9435
    pitch_aae_deg: 51.271
    pitch_aae_deg_std: 0.1759
    elevator_iaci_deg_s: 55.173
    elevator_iaci_deg_s_std: 0.19679
    elevator_sdci_deg: 0.33192
    elevator_sdci_deg_std: 0.0006676
    slew_deg_s: 0.10783
    slew_deg_s_std: 0.00024995
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 239.23
    - 240.1
    - 240.32
    - 239.14
    - 238.5
    - 238.89
    - 239.58
    - 238.12
    - 237.84
    - 237.74
    seeds_slew_deg_s:
    - 0.10768
    - 0.1079
    - 0.10807
    - 0.10801
    - 0.1081
    - 0.10819
    - 0.10768
    - 0.1077
    - 0.10756
    - 0.10739
- guidance:
    lookahead: 3.512
    gamma: 0.3717
  controller:
    wc: 0.1019
    wo_ratio: 3.707
  tuning:
    f1_depth_aae_cm: 281.77
    f2_slew_deg_s: 0.10853
    violation: 0.0
  evaluation:
    depth_aae_cm: 240.58
    depth_aae_cm_std: 0.89586
    depth_sde_cm: 240.94
    depth_sde_cm_std: 0.86526
    depth_mae_cm: 574.65
    depth_mae_cm_std: 2.0262
    pitch_aae_deg: 52.106
    pitch_aae_deg_std: 0.14363
    elevator_iaci_deg_s: 55.618
    elevator_iaci_deg_s_std: 0.17175
    elevator_sdci_deg: 0.34379
    elevator_sdci_deg_std: 0.0007365
    slew_deg_s: 0.11095
    slew_deg_s_std: 0.00021605
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 240.84
    - 241.82
    - 242.05
    - 240.78
    - 240.07
    - 240.53
    - 241.21
    - 239.75
    - 239.44
    - 239.33
    seeds_slew_deg_s:
    - 0.11093
    - 0.11113
    - 0.11114
    - 0.11108
    - 0.11118
    - 0.11118
    - 0.11076
    - 0.11086
    - 0.11073
    - 0.11053
- guidance:
    lookahead: 3.474
    gamma: 0.2867
  controller:
    wc: 0.1039
    wo_ratio: 3.813
  tuning:
    f1_depth_aae_cm: 256.34
    f2_slew_deg_s: 0.11285
    violation: 0.0
  evaluation:
    depth_aae_cm: 246.87
    depth_aae_cm_std: 0.91657
    depth_sde_cm: 248.4
    depth_sde_cm_std: 0.78499
    depth_mae_cm: 577.6
    depth_mae_cm_std: 2.0001
    pitch_aae_deg: 53.734
    pitch_aae_deg_std: 0.092863
    elevator_iaci_deg_s: 56.685
    elevator_iaci_deg_s_std: 0.15414
    elevator_sdci_deg: 0.36621
    elevator_sdci_deg_std: 0.0008178
    slew_deg_s: 0.11697
    slew_deg_s_std: 0.00014065
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 247.05
    - 248.18
    - 248.38
    - 247.09
    - 246.34
    - 246.81
    - 247.5
    - 246.08
    - 245.7
    - 245.58
    seeds_slew_deg_s:
    - 0.11708
    - 0.11683
    - 0.1171
    - 0.11698
    - 0.11721
    - 0.11699
    - 0.11673
    - 0.117
    - 0.11678
    - 0.11696
- guidance:
    lookahead: 2.442
    gamma: 0.18
  controller:
    wc: 0.109
    wo_ratio: 3.666
  tuning:
    f1_depth_aae_cm: 224.28
    f2_slew_deg_s: 0.11445
    violation: 0.0
  evaluation:
    depth_aae_cm: 274.04
    depth_aae_cm_std: 1.073
    depth_sde_cm: 265.66
    depth_sde_cm_std: 0.43794
    depth_mae_cm: 617.96
    depth_mae_cm_std: 2.7818
    pitch_aae_deg: 63.188
    pitch_aae_deg_std: 0.036788
    elevator_iaci_deg_s: 59.12
    elevator_iaci_deg_s_std: 0.10377
    elevator_sdci_deg: 0.42756
    elevator_sdci_deg_std: 0.0015362
    slew_deg_s: 0.12049
    slew_deg_s_std: 0.0001788
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 274.23
    - 275.58
    - 275.84
    - 274.35
    - 273.31
    - 274.04
    - 274.7
    - 273.12
    - 272.62
    - 272.64
    seeds_slew_deg_s:
    - 0.12075
    - 0.12038
    - 0.1207
    - 0.12052
    - 0.12061
    - 0.12038
    - 0.12017
    - 0.12034
    - 0.12037
    - 0.12066
- guidance:
    lookahead: 3.028
    gamma: 0.08841
  controller:
    wc: 0.1192
    wo_ratio: 3.412
  tuning:
    f1_depth_aae_cm: 223.88
    f2_slew_deg_s: 0.12175
    violation: 0.0
  evaluation:
    depth_aae_cm: 278.08
    depth_aae_cm_std: 0.95812
    depth_sde_cm: 273.61
    depth_sde_cm_std: 0.55109
    depth_mae_cm: 610.65
    depth_mae_cm_std: 2.2731
    pitch_aae_deg: 58.449
    pitch_aae_deg_std: 0.066543
    elevator_iaci_deg_s: 59.924
    elevator_iaci_deg_s_std: 0.12047
    elevator_sdci_deg: 0.45219
    elevator_sdci_deg_std: 0.0013739
    slew_deg_s: 0.12711
    slew_deg_s_std: 0.00031412
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 278.17
    - 279.5
    - 279.69
    - 278.33
    - 277.39
    - 278.01
    - 278.68
    - 277.31
    - 276.83
    - 276.85
    seeds_slew_deg_s:
    - 0.12749
    - 0.12704
    - 0.12733
    - 0.12714
    - 0.12732
    - 0.12674
    - 0.12656
    - 0.12672
    - 0.12736
    - 0.12739
- guidance:
    lookahead: 3.348
    gamma: 0.001994
  controller:
    wc: 0.1203
    wo_ratio: 4.328
  tuning:
    f1_depth_aae_cm: 194.15
    f2_slew_deg_s: 0.14419
    violation: 0.0
  evaluation:
    depth_aae_cm: 208.24
    depth_aae_cm_std: 1.1374
    depth_sde_cm: 221.82
    depth_sde_cm_std: 0.93506
    depth_mae_cm: 449.88
    depth_mae_cm_std: 2.3076
    pitch_aae_deg: 34.755
    pitch_aae_deg_std: 0.1144
    elevator_iaci_deg_s: 51.181
    elevator_iaci_deg_s_std: 0.12401
    elevator_sdci_deg: 0.47247
    elevator_sdci_deg_std: 0.0013221
    slew_deg_s: 0.15427
    slew_deg_s_std: 0.00058645
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 208.14
    - 209.77
    - 210.33
    - 208.15
    - 207.49
    - 207.98
    - 209.26
    - 207.66
    - 206.82
    - 206.76
    seeds_slew_deg_s:
    - 0.15447
    - 0.15448
    - 0.15384
    - 0.15417
    - 0.15522
    - 0.15503
    - 0.15338
    - 0.15466
    - 0.15396
    - 0.15347
- guidance:
    lookahead: 10.13
    gamma: 0.03541
  controller:
    wc: 0.1451
    wo_ratio: 3.346
  tuning:
    f1_depth_aae_cm: 189.57
    f2_slew_deg_s: 0.14891
    violation: 0.0
  evaluation:
    depth_aae_cm: 284.8
    depth_aae_cm_std: 1.5636
    depth_sde_cm: 307.48
    depth_sde_cm_std: 1.5399
    depth_mae_cm: 589.58
    depth_mae_cm_std: 2.5412
    pitch_aae_deg: 33.96
    pitch_aae_deg_std: 0.087003
    elevator_iaci_deg_s: 63.32
    elevator_iaci_deg_s_std: 0.15439
    elevator_sdci_deg: 0.47064
    elevator_sdci_deg_std: 0.0022013
    slew_deg_s: 0.15794
    slew_deg_s_std: 0.00060746
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 284.71
    - 286.81
    - 287.68
    - 284.96
    - 283.74
    - 284.52
    - 286.2
    - 283.76
    - 282.98
    - 282.67
    seeds_slew_deg_s:
    - 0.15811
    - 0.15806
    - 0.15764
    - 0.15786
    - 0.15897
    - 0.15872
    - 0.15715
    - 0.15836
    - 0.15762
    - 0.15695
- guidance:
    lookahead: 1.434
    gamma: 0.1123
  controller:
    wc: 0.2463
    wo_ratio: 2.032
  tuning:
    f1_depth_aae_cm: 135.22
    f2_slew_deg_s: 0.19587
    violation: 0.0
  evaluation:
    depth_aae_cm: 102.55
    depth_aae_cm_std: 0.31588
    depth_sde_cm: 121.28
    depth_sde_cm_std: 0.35947
    depth_mae_cm: 228.0
    depth_mae_cm_std: 0.73486
    pitch_aae_deg: 41.863
    pitch_aae_deg_std: 0.090687
    elevator_iaci_deg_s: 46.852
    elevator_iaci_deg_s_std: 0.1092
    elevator_sdci_deg: 0.88716
    elevator_sdci_deg_std: 0.0019213
    slew_deg_s: 0.19566
    slew_deg_s_std: 0.0012526
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 102.2
    - 102.12
    - 102.55
    - 102.54
    - 103.0
    - 102.89
    - 102.85
    - 102.62
    - 102.65
    - 102.03
    seeds_slew_deg_s:
    - 0.19597
    - 0.19664
    - 0.19424
    - 0.19629
    - 0.19792
    - 0.1945
    - 0.19526
    - 0.19699
    - 0.19387
    - 0.19488
- guidance:
    lookahead: 1.365
    gamma: 0.1123
  controller:
    wc: 0.2491
    wo_ratio: 2.003
  tuning:
    f1_depth_aae_cm: 124.38
    f2_slew_deg_s: 0.19653
    violation: 0.0
  evaluation:
    depth_aae_cm: 104.21
    depth_aae_cm_std: 0.32241
    depth_sde_cm: 124.33
    depth_sde_cm_std: 0.36418
    depth_mae_cm: 229.7
    depth_mae_cm_std: 0.74425
    pitch_aae_deg: 43.43
    pitch_aae_deg_std: 0.10337
    elevator_iaci_deg_s: 47.92
    elevator_iaci_deg_s_std: 0.11938
    elevator_sdci_deg: 0.90788
    elevator_sdci_deg_std: 0.0018946
    slew_deg_s: 0.19842
    slew_deg_s_std: 0.0012757
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 103.87
    - 103.79
    - 104.21
    - 104.18
    - 104.66
    - 104.58
    - 104.54
    - 104.29
    - 104.34
    - 103.68
    seeds_slew_deg_s:
    - 0.19867
    - 0.19935
    - 0.19708
    - 0.19897
    - 0.20085
    - 0.19702
    - 0.19812
    - 0.19974
    - 0.19668
    - 0.19773
- guidance:
    lookahead: 1.423
    gamma: 0.1655
  controller:
    wc: 0.2485
    wo_ratio: 2.217
  tuning:
    f1_depth_aae_cm: 86.597
    f2_slew_deg_s: 0.20532
    violation: 0.0
  evaluation:
    depth_aae_cm: 111.43
    depth_aae_cm_std: 0.3393
    depth_sde_cm: 132.77
    depth_sde_cm_std: 0.41168
    depth_mae_cm: 236.0
    depth_mae_cm_std: 0.59986
    pitch_aae_deg: 46.208
    pitch_aae_deg_std: 0.10999
    elevator_iaci_deg_s: 51.661
    elevator_iaci_deg_s_std: 0.090227
    elevator_sdci_deg: 0.97766
    elevator_sdci_deg_std: 0.0018647
    slew_deg_s: 0.21382
    slew_deg_s_std: 0.0015979
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 111.06
    - 111.02
    - 111.4
    - 111.42
    - 111.85
    - 111.85
    - 111.87
    - 111.37
    - 111.55
    - 110.89
    seeds_slew_deg_s:
    - 0.21396
    - 0.21584
    - 0.21134
    - 0.21462
    - 0.21583
    - 0.21242
    - 0.21329
    - 0.21573
    - 0.21167
    - 0.21352
- guidance:
    lookahead: 4.202
    gamma: 0.0009422
  controller:
    wc: 0.3844
    wo_ratio: 2.114
  tuning:
    f1_depth_aae_cm: 75.651
    f2_slew_deg_s: 0.43015
    violation: 0.0
  evaluation:
    depth_aae_cm: 46.659
    depth_aae_cm_std: 0.25893
    depth_sde_cm: 54.182
    depth_sde_cm_std: 0.36056
    depth_mae_cm: 108.43
    depth_mae_cm_std: 0.92955
    pitch_aae_deg: 8.4314
    pitch_aae_deg_std: 0.036859
    elevator_iaci_deg_s: 46.821
    elevator_iaci_deg_s_std: 0.12595
    elevator_sdci_deg: 0.90219
    elevator_sdci_deg_std: 0.0024071
    slew_deg_s: 0.43117
    slew_deg_s_std: 0.0039891
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 47.153
    - 46.758
    - 46.881
    - 46.498
    - 46.723
    - 46.501
    - 46.33
    - 46.418
    - 46.933
    - 46.393
    seeds_slew_deg_s:
    - 0.43186
    - 0.43779
    - 0.42457
    - 0.42807
    - 0.43383
    - 0.43292
    - 0.43137
    - 0.43559
    - 0.42561
    - 0.43012
- guidance:
    lookahead: 13.59
    gamma: 0.0003106
  controller:
    wc: 0.4477
    wo_ratio: 3.287
  tuning:
    f1_depth_aae_cm: 47.613
    f2_slew_deg_s: 1.2833
    violation: 0.0
  evaluation:
    depth_aae_cm: 35.142
    depth_aae_cm_std: 0.56122
    depth_sde_cm: 41.284
    depth_sde_cm_std: 0.58292
    depth_mae_cm: 78.671
    depth_mae_cm_std: 1.695
    pitch_aae_deg: 3.563
    pitch_aae_deg_std: 0.06262
    elevator_iaci_deg_s: 44.108
    elevator_iaci_deg_s_std: 1.1677
    elevator_sdci_deg: 0.91231
    elevator_sdci_deg_std: 0.022459
    slew_deg_s: 1.3044
    slew_deg_s_std: 0.024471
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 35.418
    - 33.947
    - 34.748
    - 35.414
    - 35.993
    - 35.015
    - 35.104
    - 35.481
    - 35.678
    - 34.619
    seeds_slew_deg_s:
    - 1.3364
    - 1.3244
    - 1.2692
    - 1.2789
    - 1.3413
    - 1.2985
    - 1.293
    - 1.3261
    - 1.2796
    - 1.2964
- guidance:
    lookahead: 13.59
    gamma: 0.0002478
  controller:
    wc: 0.4889
    wo_ratio: 3.22
  tuning:
    f1_depth_aae_cm: 41.79
    f2_slew_deg_s: 1.5886
    violation: 0.0
  evaluation:
    depth_aae_cm: 28.749
    depth_aae_cm_std: 0.34469
    depth_sde_cm: 34.997
    depth_sde_cm_std: 0.46901
    depth_mae_cm: 70.61
    depth_mae_cm_std: 0.88688
    pitch_aae_deg: 3.0504
    pitch_aae_deg_std: 0.042104
    elevator_iaci_deg_s: 48.36
    elevator_iaci_deg_s_std: 0.54416
    elevator_sdci_deg: 0.9736
    elevator_sdci_deg_std: 0.012872
    slew_deg_s: 1.6139
    slew_deg_s_std: 0.03046
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 28.795
    - 28.287
    - 28.477
    - 28.934
    - 29.077
    - 28.753
    - 28.797
    - 28.761
    - 29.415
    - 28.191
    seeds_slew_deg_s:
    - 1.629
    - 1.6394
    - 1.5709
    - 1.584
    - 1.6603
    - 1.6163
    - 1.6089
    - 1.653
    - 1.5704
    - 1.6067
- guidance:
    lookahead: 2.129
    gamma: 0.0001394
  controller:
    wc: 0.6118
    wo_ratio: 2.552
  tuning:
    f1_depth_aae_cm: 14.047
    f2_slew_deg_s: 1.8652
    violation: 0.0
  evaluation:
    depth_aae_cm: 14.916
    depth_aae_cm_std: 0.18406
    depth_sde_cm: 17.805
    depth_sde_cm_std: 0.22531
    depth_mae_cm: 41.835
    depth_mae_cm_std: 0.87682
    pitch_aae_deg: 5.2566
    pitch_aae_deg_std: 0.066891
    elevator_iaci_deg_s: 53.155
    elevator_iaci_deg_s_std: 0.37422
    elevator_sdci_deg: 1.0342
    elevator_sdci_deg_std: 0.0071495
    slew_deg_s: 1.9021
    slew_deg_s_std: 0.04083
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 14.807
    - 14.729
    - 15.163
    - 15.173
    - 14.698
    - 15.067
    - 14.782
    - 14.695
    - 14.968
    - 15.076
    seeds_slew_deg_s:
    - 1.9351
    - 1.9189
    - 1.8533
    - 1.8417
    - 1.9691
    - 1.9086
    - 1.8925
    - 1.9418
    - 1.8477
    - 1.9126
- guidance:
    lookahead: 4.423
    gamma: 0.01533
  controller:
    wc: 0.8445
    wo_ratio: 2.604
  tuning:
    f1_depth_aae_cm: 6.9138
    f2_slew_deg_s: 4.9831
    violation: 0.0
  evaluation:
    depth_aae_cm: 6.0363
    depth_aae_cm_std: 0.14312
    depth_sde_cm: 6.5618
    depth_sde_cm_std: 0.11742
    depth_mae_cm: 19.672
    depth_mae_cm_std: 0.6631
    pitch_aae_deg: 1.3319
    pitch_aae_deg_std: 0.07369
    elevator_iaci_deg_s: 47.666
    elevator_iaci_deg_s_std: 1.5095
    elevator_sdci_deg: 0.99148
    elevator_sdci_deg_std: 0.022372
    slew_deg_s: 5.0473
    slew_deg_s_std: 0.11419
    ok: 10
    converges: 6
    seeds_depth_aae_cm:
    - 5.8149
    - 5.9663
    - 5.9513
    - 5.8222
    - 6.065
    - 6.2189
    - 6.2424
    - 6.1433
    - 6.131
    - 6.0079
    seeds_slew_deg_s:
    - 5.1192
    - 5.1422
    - 4.8691
    - 4.9226
    - 5.2081
    - 5.0546
    - 5.0166
    - 5.178
    - 4.8911
    - 5.0711
- guidance:
    lookahead: 3.636
    gamma: 0.02822
  controller:
    wc: 0.8224
    wo_ratio: 2.96
  tuning:
    f1_depth_aae_cm: 5.394
    f2_slew_deg_s: 6.0302
    violation: 0.0
  evaluation:
    depth_aae_cm: 4.1866
    depth_aae_cm_std: 0.25744
    depth_sde_cm: 5.0847
    depth_sde_cm_std: 0.26319
    depth_mae_cm: 15.251
    depth_mae_cm_std: 0.95985
    pitch_aae_deg: 1.0486
    pitch_aae_deg_std: 0.11025
    elevator_iaci_deg_s: 46.832
    elevator_iaci_deg_s_std: 1.5914
    elevator_sdci_deg: 0.97359
    elevator_sdci_deg_std: 0.024921
    slew_deg_s: 6.0983
    slew_deg_s_std: 0.13776
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 4.154
    - 4.2757
    - 3.765
    - 4.3554
    - 3.9454
    - 3.9277
    - 4.2051
    - 4.5086
    - 4.0864
    - 4.6428
    seeds_slew_deg_s:
    - 6.1729
    - 6.2099
    - 5.8763
    - 5.952
    - 6.2919
    - 6.1194
    - 6.0551
    - 6.2645
    - 5.9166
    - 6.124
- guidance:
    lookahead: 3.246
    gamma: 0.03248
  controller:
    wc: 1.039
    wo_ratio: 3.091
  tuning:
    f1_depth_aae_cm: 3.3378
    f2_slew_deg_s: 13.195
    violation: 0.0
  evaluation:
    depth_aae_cm: 2.2
    depth_aae_cm_std: 0.10017
    depth_sde_cm: 2.6713
    depth_sde_cm_std: 0.071223
    depth_mae_cm: 8.661
    depth_mae_cm_std: 0.43131
    pitch_aae_deg: 0.36457
    pitch_aae_deg_std: 0.047781
    elevator_iaci_deg_s: 56.803
    elevator_iaci_deg_s_std: 1.1463
    elevator_sdci_deg: 1.156
    elevator_sdci_deg_std: 0.02092
    slew_deg_s: 13.337
    slew_deg_s_std: 0.29107
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 2.1283
    - 2.0683
    - 2.1339
    - 2.3179
    - 2.0728
    - 2.2063
    - 2.3217
    - 2.2431
    - 2.356
    - 2.1518
    seeds_slew_deg_s:
    - 13.486
    - 13.579
    - 12.835
    - 13.033
    - 13.72
    - 13.39
    - 13.262
    - 13.695
    - 12.969
    - 13.398
- guidance:
    lookahead: 3.711
    gamma: 0.02633
  controller:
    wc: 1.184
    wo_ratio: 2.654
  tuning:
    f1_depth_aae_cm: 3.1554
    f2_slew_deg_s: 14.117
    violation: 0.0
  evaluation:
    depth_aae_cm: 2.5792
    depth_aae_cm_std: 0.10009
    depth_sde_cm: 3.1069
    depth_sde_cm_std: 0.073679
    depth_mae_cm: 9.9839
    depth_mae_cm_std: 0.45713
    pitch_aae_deg: 0.33067
    pitch_aae_deg_std: 0.03696
    elevator_iaci_deg_s: 59.559
    elevator_iaci_deg_s_std: 1.1226
    elevator_sdci_deg: 1.2116
    elevator_sdci_deg_std: 0.019673
    slew_deg_s: 14.27
    slew_deg_s_std: 0.31128
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 2.5116
    - 2.4311
    - 2.479
    - 2.7243
    - 2.5118
    - 2.531
    - 2.625
    - 2.6409
    - 2.7517
    - 2.5852
    seeds_slew_deg_s:
    - 14.425
    - 14.529
    - 13.733
    - 13.945
    - 14.68
    - 14.326
    - 14.189
    - 14.66
    - 13.883
    - 14.333
- guidance:
    lookahead: 3.247
    gamma: 0.03269
  controller:
    wc: 1.119
    wo_ratio: 3.205
  tuning:
    f1_depth_aae_cm: 2.8787
    f2_slew_deg_s: 17.709
    violation: 0.0
  evaluation:
    depth_aae_cm: 2.1239
    depth_aae_cm_std: 0.075671
    depth_sde_cm: 2.6318
    depth_sde_cm_std: 0.058107
    depth_mae_cm: 8.4482
    depth_mae_cm_std: 0.44649
    pitch_aae_deg: 0.2924
    pitch_aae_deg_std: 0.027445
    elevator_iaci_deg_s: 67.54
    elevator_iaci_deg_s_std: 1.2387
    elevator_sdci_deg: 1.3784
    elevator_sdci_deg_std: 0.02378
    slew_deg_s: 17.925
    slew_deg_s_std: 0.38511
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 2.0795
    - 1.9971
    - 2.0589
    - 2.2281
    - 2.0895
    - 2.0737
    - 2.1881
    - 2.1701
    - 2.2423
    - 2.1114
    seeds_slew_deg_s:
    - 18.117
    - 18.241
    - 17.264
    - 17.525
    - 18.423
    - 17.999
    - 17.809
    - 18.424
    - 17.447
    - 18.004
- guidance:
    lookahead: 3.246
    gamma: 0.0366
  controller:
    wc: 1.265
    wo_ratio: 2.982
  tuning:
    f1_depth_aae_cm: 2.5774
    f2_slew_deg_s: 21.817
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.942
    depth_aae_cm_std: 0.057903
    depth_sde_cm: 2.5624
    depth_sde_cm_std: 0.053789
    depth_mae_cm: 8.085
    depth_mae_cm_std: 0.49554
    pitch_aae_deg: 0.25881
    pitch_aae_deg_std: 0.020737
    elevator_iaci_deg_s: 77.923
    elevator_iaci_deg_s_std: 1.5573
    elevator_sdci_deg: 1.5978
    elevator_sdci_deg_std: 0.029584
    slew_deg_s: 22.113
    slew_deg_s_std: 0.46538
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.912
    - 1.8507
    - 1.8861
    - 2.0176
    - 1.93
    - 1.8796
    - 2.0032
    - 1.9679
    - 2.0255
    - 1.9471
    seeds_slew_deg_s:
    - 22.342
    - 22.487
    - 21.312
    - 21.631
    - 22.701
    - 22.201
    - 21.963
    - 22.736
    - 21.543
    - 22.219
- guidance:
    lookahead: 3.215
    gamma: 0.03863
  controller:
    wc: 1.703
    wo_ratio: 2.122
  tuning:
    f1_depth_aae_cm: 2.1815
    f2_slew_deg_s: 26.354
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.8576
    depth_aae_cm_std: 0.047395
    depth_sde_cm: 2.5347
    depth_sde_cm_std: 0.05062
    depth_mae_cm: 8.1728
    depth_mae_cm_std: 0.39834
    pitch_aae_deg: 0.25009
    pitch_aae_deg_std: 0.01829
    elevator_iaci_deg_s: 90.904
    elevator_iaci_deg_s_std: 2.0079
    elevator_sdci_deg: 1.8724
    elevator_sdci_deg_std: 0.037093
    slew_deg_s: 26.73
    slew_deg_s_std: 0.55563
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.8387
    - 1.7904
    - 1.8006
    - 1.928
    - 1.8691
    - 1.7918
    - 1.9012
    - 1.8785
    - 1.9067
    - 1.8711
    seeds_slew_deg_s:
    - 27.004
    - 27.17
    - 25.772
    - 26.154
    - 27.422
    - 26.838
    - 26.544
    - 27.484
    - 26.053
    - 26.862
- guidance:
    lookahead: 3.245
    gamma: 0.04608
  controller:
    wc: 1.459
    wo_ratio: 3.016
  tuning:
    f1_depth_aae_cm: 2.0423
    f2_slew_deg_s: 33.914
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.6335
    depth_aae_cm_std: 0.043466
    depth_sde_cm: 2.4409
    depth_sde_cm_std: 0.061884
    depth_mae_cm: 7.9856
    depth_mae_cm_std: 0.4394
    pitch_aae_deg: 0.22431
    pitch_aae_deg_std: 0.017222
    elevator_iaci_deg_s: 107.69
    elevator_iaci_deg_s_std: 2.524
    elevator_sdci_deg: 2.2255
    elevator_sdci_deg_std: 0.043268
    slew_deg_s: 34.47
    slew_deg_s_std: 0.69659
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.6106
    - 1.589
    - 1.6082
    - 1.7051
    - 1.6285
    - 1.5505
    - 1.6772
    - 1.6403
    - 1.6579
    - 1.6674
    seeds_slew_deg_s:
    - 34.818
    - 34.982
    - 33.212
    - 33.751
    - 35.288
    - 34.613
    - 34.242
    - 35.463
    - 33.688
    - 34.64
- guidance:
    lookahead: 3.258
    gamma: 0.05017
  controller:
    wc: 1.703
    wo_ratio: 2.596
  tuning:
    f1_depth_aae_cm: 1.8018
    f2_slew_deg_s: 39.316
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.5357
    depth_aae_cm_std: 0.043288
    depth_sde_cm: 2.3902
    depth_sde_cm_std: 0.06319
    depth_mae_cm: 8.0592
    depth_mae_cm_std: 0.41109
    pitch_aae_deg: 0.22304
    pitch_aae_deg_std: 0.015772
    elevator_iaci_deg_s: 122.0
    elevator_iaci_deg_s_std: 2.9307
    elevator_sdci_deg: 2.5262
    elevator_sdci_deg_std: 0.049609
    slew_deg_s: 39.99
    slew_deg_s_std: 0.80299
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.5207
    - 1.5001
    - 1.5224
    - 1.6109
    - 1.5311
    - 1.4439
    - 1.5707
    - 1.5399
    - 1.5411
    - 1.5768
    seeds_slew_deg_s:
    - 40.393
    - 40.57
    - 38.518
    - 39.182
    - 40.93
    - 40.156
    - 39.714
    - 41.144
    - 39.11
    - 40.185
- guidance:
    lookahead: 3.258
    gamma: 0.05307
  controller:
    wc: 1.703
    wo_ratio: 2.753
  tuning:
    f1_depth_aae_cm: 1.7457
    f2_slew_deg_s: 44.236
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.4803
    depth_aae_cm_std: 0.04774
    depth_sde_cm: 2.3606
    depth_sde_cm_std: 0.067754
    depth_mae_cm: 8.0699
    depth_mae_cm_std: 0.42814
    pitch_aae_deg: 0.21924
    pitch_aae_deg_std: 0.014815
    elevator_iaci_deg_s: 133.59
    elevator_iaci_deg_s_std: 3.228
    elevator_sdci_deg: 2.7696
    elevator_sdci_deg_std: 0.05393
    slew_deg_s: 45.039
    slew_deg_s_std: 0.89992
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.4574
    - 1.4391
    - 1.4959
    - 1.553
    - 1.4749
    - 1.3755
    - 1.5315
    - 1.4848
    - 1.4742
    - 1.5172
    seeds_slew_deg_s:
    - 45.488
    - 45.675
    - 43.354
    - 44.161
    - 46.092
    - 45.224
    - 44.713
    - 46.342
    - 44.095
    - 45.251
- guidance:
    lookahead: 3.258
    gamma: 0.05307
  controller:
    wc: 1.703
    wo_ratio: 2.928
  tuning:
    f1_depth_aae_cm: 1.7295
    f2_slew_deg_s: 50.106
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.4758
    depth_aae_cm_std: 0.047935
    depth_sde_cm: 2.3821
    depth_sde_cm_std: 0.069185
    depth_mae_cm: 8.2263
    depth_mae_cm_std: 0.41121
    pitch_aae_deg: 0.21658
    pitch_aae_deg_std: 0.013931
    elevator_iaci_deg_s: 147.24
    elevator_iaci_deg_s_std: 3.6396
    elevator_sdci_deg: 3.0559
    elevator_sdci_deg_std: 0.058883
    slew_deg_s: 51.058
    slew_deg_s_std: 1.0175
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.4473
    - 1.4338
    - 1.4938
    - 1.5443
    - 1.4689
    - 1.3732
    - 1.535
    - 1.4806
    - 1.4703
    - 1.5112
    seeds_slew_deg_s:
    - 51.553
    - 51.779
    - 49.118
    - 50.087
    - 52.238
    - 51.257
    - 50.675
    - 52.547
    - 50.04
    - 51.285
- guidance:
    lookahead: 3.033
    gamma: 0.06965
  controller:
    wc: 1.886
    wo_ratio: 2.607
  tuning:
    f1_depth_aae_cm: 1.5243
    f2_slew_deg_s: 53.456
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.2402
    depth_aae_cm_std: 0.061868
    depth_sde_cm: 2.0395
    depth_sde_cm_std: 0.077006
    depth_mae_cm: 7.3659
    depth_mae_cm_std: 0.41116
    pitch_aae_deg: 0.21978
    pitch_aae_deg_std: 0.013614
    elevator_iaci_deg_s: 156.28
    elevator_iaci_deg_s_std: 3.9181
    elevator_sdci_deg: 3.2458
    elevator_sdci_deg_std: 0.062797
    slew_deg_s: 54.478
    slew_deg_s_std: 1.0856
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.2017
    - 1.1692
    - 1.2709
    - 1.2729
    - 1.2724
    - 1.1282
    - 1.3625
    - 1.2619
    - 1.2141
    - 1.2478
    seeds_slew_deg_s:
    - 55.004
    - 55.252
    - 52.402
    - 53.449
    - 55.733
    - 54.692
    - 54.065
    - 56.068
    - 53.4
    - 54.721
- guidance:
    lookahead: 3.301
    gamma: 0.09253
  controller:
    wc: 2.268
    wo_ratio: 2.062
  tuning:
    f1_depth_aae_cm: 1.3878
    f2_slew_deg_s: 58.144
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.1668
    depth_aae_cm_std: 0.087202
    depth_sde_cm: 1.914
    depth_sde_cm_std: 0.10744
    depth_mae_cm: 7.051
    depth_mae_cm_std: 0.47583
    pitch_aae_deg: 0.22251
    pitch_aae_deg_std: 0.012831
    elevator_iaci_deg_s: 169.47
    elevator_iaci_deg_s_std: 4.315
    elevator_sdci_deg: 3.5222
    elevator_sdci_deg_std: 0.068813
    slew_deg_s: 59.256
    slew_deg_s_std: 1.1805
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.0962
    - 1.0935
    - 1.1416
    - 1.1615
    - 1.2788
    - 1.07
    - 1.3497
    - 1.2358
    - 1.1033
    - 1.1374
    seeds_slew_deg_s:
    - 59.824
    - 60.102
    - 56.992
    - 58.142
    - 60.613
    - 59.493
    - 58.802
    - 60.986
    - 58.087
    - 59.519
- guidance:
    lookahead: 2.976
    gamma: 0.09253
  controller:
    wc: 2.215
    wo_ratio: 2.383
  tuning:
    f1_depth_aae_cm: 1.2497
    f2_slew_deg_s: 71.73
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.0811
    depth_aae_cm_std: 0.073481
    depth_sde_cm: 1.8145
    depth_sde_cm_std: 0.092581
    depth_mae_cm: 6.8523
    depth_mae_cm_std: 0.45875
    pitch_aae_deg: 0.22225
    pitch_aae_deg_std: 0.011854
    elevator_iaci_deg_s: 200.39
    elevator_iaci_deg_s_std: 5.2588
    elevator_sdci_deg: 4.1702
    elevator_sdci_deg_std: 0.079628
    slew_deg_s: 73.16
    slew_deg_s_std: 1.4611
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.0226
    - 1.0143
    - 1.0669
    - 1.0884
    - 1.1601
    - 0.99041
    - 1.2415
    - 1.1323
    - 1.0281
    - 1.066
    seeds_slew_deg_s:
    - 73.833
    - 74.244
    - 70.244
    - 71.854
    - 74.757
    - 73.513
    - 72.564
    - 75.313
    - 71.829
    - 73.443
- guidance:
    lookahead: 3.079
    gamma: 0.09767
  controller:
    wc: 2.386
    wo_ratio: 2.204
  tuning:
    f1_depth_aae_cm: 1.2037
    f2_slew_deg_s: 76.72
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.0792
    depth_aae_cm_std: 0.076705
    depth_sde_cm: 1.8114
    depth_sde_cm_std: 0.099189
    depth_mae_cm: 6.8505
    depth_mae_cm_std: 0.4713
    pitch_aae_deg: 0.2236
    pitch_aae_deg_std: 0.011275
    elevator_iaci_deg_s: 212.86
    elevator_iaci_deg_s_std: 5.6271
    elevator_sdci_deg: 4.4314
    elevator_sdci_deg_std: 0.084608
    slew_deg_s: 78.261
    slew_deg_s_std: 1.565
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.0137
    - 1.0159
    - 1.0555
    - 1.0797
    - 1.1677
    - 0.99109
    - 1.2453
    - 1.1395
    - 1.0284
    - 1.0554
    seeds_slew_deg_s:
    - 78.98
    - 79.434
    - 75.112
    - 76.879
    - 79.942
    - 78.654
    - 77.624
    - 80.573
    - 76.862
    - 78.553
- guidance:
    lookahead: 3.163
    gamma: 0.1043
  controller:
    wc: 2.511
    wo_ratio: 2.202
  tuning:
    f1_depth_aae_cm: 1.1925
    f2_slew_deg_s: 88.955
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.0776
    depth_aae_cm_std: 0.079031
    depth_sde_cm: 1.8066
    depth_sde_cm_std: 0.10887
    depth_mae_cm: 6.8434
    depth_mae_cm_std: 0.50332
    pitch_aae_deg: 0.22559
    pitch_aae_deg_std: 0.010707
    elevator_iaci_deg_s: 241.21
    elevator_iaci_deg_s_std: 6.3719
    elevator_sdci_deg: 5.0258
    elevator_sdci_deg_std: 0.094963
    slew_deg_s: 90.789
    slew_deg_s_std: 1.8246
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.99903
    - 1.0224
    - 1.0482
    - 1.0594
    - 1.1701
    - 1.0052
    - 1.2509
    - 1.1468
    - 1.0303
    - 1.0432
    seeds_slew_deg_s:
    - 91.616
    - 92.211
    - 87.032
    - 89.241
    - 92.648
    - 91.267
    - 90.053
    - 93.499
    - 89.234
    - 91.09
- guidance:
    lookahead: 2.559
    gamma: 0.08767
  controller:
    wc: 2.035
    wo_ratio: 3.099
  tuning:
    f1_depth_aae_cm: 1.1865
    f2_slew_deg_s: 94.035
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.02
    depth_aae_cm_std: 0.046771
    depth_sde_cm: 1.7106
    depth_sde_cm_std: 0.072936
    depth_mae_cm: 6.5807
    depth_mae_cm_std: 0.43919
    pitch_aae_deg: 0.22391
    pitch_aae_deg_std: 0.011137
    elevator_iaci_deg_s: 248.08
    elevator_iaci_deg_s_std: 6.401
    elevator_sdci_deg: 5.1734
    elevator_sdci_deg_std: 0.095337
    slew_deg_s: 96.041
    slew_deg_s_std: 1.9345
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.98902
    - 0.98025
    - 1.0193
    - 1.0448
    - 1.0408
    - 0.94209
    - 1.1267
    - 1.0272
    - 0.99566
    - 1.034
    seeds_slew_deg_s:
    - 96.892
    - 97.578
    - 91.968
    - 94.531
    - 97.955
    - 96.563
    - 95.247
    - 98.916
    - 94.441
    - 96.314
- guidance:
    lookahead: 2.557
    gamma: 0.08767
  controller:
    wc: 2.037
    wo_ratio: 3.096
  tuning:
    f1_depth_aae_cm: 1.1854
    f2_slew_deg_s: 94.119
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.0196
    depth_aae_cm_std: 0.046625
    depth_sde_cm: 1.7096
    depth_sde_cm_std: 0.072783
    depth_mae_cm: 6.5774
    depth_mae_cm_std: 0.43872
    pitch_aae_deg: 0.22394
    pitch_aae_deg_std: 0.011132
    elevator_iaci_deg_s: 248.28
    elevator_iaci_deg_s_std: 6.4061
    elevator_sdci_deg: 5.1776
    elevator_sdci_deg_std: 0.095415
    slew_deg_s: 96.127
    slew_deg_s_std: 1.9362
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.98882
    - 0.97998
    - 1.0188
    - 1.0445
    - 1.04
    - 0.94171
    - 1.1258
    - 1.0266
    - 0.99548
    - 1.0338
    seeds_slew_deg_s:
    - 96.979
    - 97.665
    - 92.051
    - 94.616
    - 98.043
    - 96.65
    - 95.332
    - 99.005
    - 94.526
    - 96.4
- guidance:
    lookahead: 2.988
    gamma: 0.1059
  controller:
    wc: 2.729
    wo_ratio: 2.033
  tuning:
    f1_depth_aae_cm: 1.111
    f2_slew_deg_s: 97.659
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.0071
    depth_aae_cm_std: 0.066487
    depth_sde_cm: 1.7122
    depth_sde_cm_std: 0.094017
    depth_mae_cm: 6.5846
    depth_mae_cm_std: 0.47537
    pitch_aae_deg: 0.22799
    pitch_aae_deg_std: 0.010138
    elevator_iaci_deg_s: 261.99
    elevator_iaci_deg_s_std: 6.9003
    elevator_sdci_deg: 5.462
    elevator_sdci_deg_std: 0.10281
    slew_deg_s: 99.693
    slew_deg_s_std: 2.005
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.94726
    - 0.95662
    - 0.98396
    - 1.0097
    - 1.0825
    - 0.93084
    - 1.1503
    - 1.0622
    - 0.96239
    - 0.98496
    seeds_slew_deg_s:
    - 100.6
    - 101.27
    - 95.519
    - 98.033
    - 101.69
    - 100.23
    - 98.886
    - 102.67
    - 98.018
    - 100.01
- guidance:
    lookahead: 2.988
    gamma: 0.1059
  controller:
    wc: 2.731
    wo_ratio: 2.033
  tuning:
    f1_depth_aae_cm: 1.1109
    f2_slew_deg_s: 97.87
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.0069
    depth_aae_cm_std: 0.066452
    depth_sde_cm: 1.7122
    depth_sde_cm_std: 0.093989
    depth_mae_cm: 6.5852
    depth_mae_cm_std: 0.47516
    pitch_aae_deg: 0.22803
    pitch_aae_deg_std: 0.010131
    elevator_iaci_deg_s: 262.47
    elevator_iaci_deg_s_std: 6.9116
    elevator_sdci_deg: 5.472
    elevator_sdci_deg_std: 0.10298
    slew_deg_s: 99.908
    slew_deg_s_std: 2.0094
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.94712
    - 0.95654
    - 0.98386
    - 1.0095
    - 1.0823
    - 0.93079
    - 1.1501
    - 1.0621
    - 0.96227
    - 0.98482
    seeds_slew_deg_s:
    - 100.81
    - 101.49
    - 95.724
    - 98.246
    - 101.91
    - 100.45
    - 99.1
    - 102.89
    - 98.23
    - 100.23
- guidance:
    lookahead: 2.642
    gamma: 0.09512
  controller:
    wc: 2.782
    wo_ratio: 2.133
  tuning:
    f1_depth_aae_cm: 1.0883
    f2_slew_deg_s: 113.04
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.96394
    depth_aae_cm_std: 0.046103
    depth_sde_cm: 1.6522
    depth_sde_cm_std: 0.06868
    depth_mae_cm: 6.4245
    depth_mae_cm_std: 0.39442
    pitch_aae_deg: 0.23108
    pitch_aae_deg_std: 0.0096897
    elevator_iaci_deg_s: 296.13
    elevator_iaci_deg_s_std: 7.6978
    elevator_sdci_deg: 6.1796
    elevator_sdci_deg_std: 0.11532
    slew_deg_s: 115.45
    slew_deg_s_std: 2.3444
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.93626
    - 0.91749
    - 0.96598
    - 0.99018
    - 0.99697
    - 0.89055
    - 1.0617
    - 0.98065
    - 0.92839
    - 0.97116
    seeds_slew_deg_s:
    - 116.48
    - 117.3
    - 110.45
    - 113.68
    - 117.71
    - 116.12
    - 114.51
    - 118.95
    - 113.57
    - 115.77
- guidance:
    lookahead: 2.742
    gamma: 0.1366
  controller:
    wc: 2.926
    wo_ratio: 2.093
  tuning:
    f1_depth_aae_cm: 0.99651
    f2_slew_deg_s: 126.44
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.88105
    depth_aae_cm_std: 0.054872
    depth_sde_cm: 1.4641
    depth_sde_cm_std: 0.094015
    depth_mae_cm: 5.7521
    depth_mae_cm_std: 0.50495
    pitch_aae_deg: 0.23412
    pitch_aae_deg_std: 0.009654
    elevator_iaci_deg_s: 326.24
    elevator_iaci_deg_s_std: 8.4399
    elevator_sdci_deg: 6.8102
    elevator_sdci_deg_std: 0.12936
    slew_deg_s: 129.17
    slew_deg_s_std: 2.6681
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.82799
    - 0.85004
    - 0.84412
    - 0.87723
    - 0.94673
    - 0.85415
    - 0.99687
    - 0.92427
    - 0.81318
    - 0.87588
    seeds_slew_deg_s:
    - 130.3
    - 131.23
    - 123.43
    - 127.28
    - 131.7
    - 129.95
    - 128.11
    - 133.19
    - 126.98
    - 129.49
- guidance:
    lookahead: 2.134
    gamma: 0.1378
  controller:
    wc: 3.134
    wo_ratio: 2.342
  tuning:
    f1_depth_aae_cm: 0.9088
    f2_slew_deg_s: 188.61
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.74842
    depth_aae_cm_std: 0.028412
    depth_sde_cm: 1.2379
    depth_sde_cm_std: 0.056262
    depth_mae_cm: 4.9843
    depth_mae_cm_std: 0.39401
    pitch_aae_deg: 0.24839
    pitch_aae_deg_std: 0.010345
    elevator_iaci_deg_s: 459.33
    elevator_iaci_deg_s_std: 11.665
    elevator_sdci_deg: 9.5634
    elevator_sdci_deg_std: 0.18722
    slew_deg_s: 193.07
    slew_deg_s_std: 4.1385
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.73483
    - 0.72865
    - 0.74396
    - 0.78546
    - 0.77151
    - 0.71903
    - 0.80701
    - 0.73999
    - 0.71511
    - 0.73867
    seeds_slew_deg_s:
    - 194.73
    - 195.97
    - 184.1
    - 190.62
    - 197.28
    - 193.41
    - 191.59
    - 199.71
    - 189.99
    - 193.25
- guidance:
    lookahead: 2.055
    gamma: 0.1143
  controller:
    wc: 3.455
    wo_ratio: 2.041
  tuning:
    f1_depth_aae_cm: 0.90105
    f2_slew_deg_s: 194.22
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.79732
    depth_aae_cm_std: 0.026535
    depth_sde_cm: 1.2983
    depth_sde_cm_std: 0.044907
    depth_mae_cm: 5.1906
    depth_mae_cm_std: 0.34043
    pitch_aae_deg: 0.25168
    pitch_aae_deg_std: 0.010363
    elevator_iaci_deg_s: 474.16
    elevator_iaci_deg_s_std: 12.096
    elevator_sdci_deg: 9.8609
    elevator_sdci_deg_std: 0.19302
    slew_deg_s: 198.72
    slew_deg_s_std: 4.2516
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.79875
    - 0.77975
    - 0.79382
    - 0.83628
    - 0.78906
    - 0.74998
    - 0.84659
    - 0.78396
    - 0.78555
    - 0.80944
    seeds_slew_deg_s:
    - 200.49
    - 201.7
    - 189.36
    - 196.16
    - 203.11
    - 199.01
    - 197.3
    - 205.35
    - 195.71
    - 198.98
- guidance:
    lookahead: 2.055
    gamma: 0.1356
  controller:
    wc: 3.496
    wo_ratio: 2.044
  tuning:
    f1_depth_aae_cm: 0.81659
    f2_slew_deg_s: 201.12
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.73649
    depth_aae_cm_std: 0.026292
    depth_sde_cm: 1.2082
    depth_sde_cm_std: 0.048885
    depth_mae_cm: 4.8734
    depth_mae_cm_std: 0.34849
    pitch_aae_deg: 0.25318
    pitch_aae_deg_std: 0.010596
    elevator_iaci_deg_s: 488.91
    elevator_iaci_deg_s_std: 12.495
    elevator_sdci_deg: 10.156
    elevator_sdci_deg_std: 0.19755
    slew_deg_s: 205.73
    slew_deg_s_std: 4.3758
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.73606
    - 0.71889
    - 0.73171
    - 0.77186
    - 0.74107
    - 0.70222
    - 0.79415
    - 0.71938
    - 0.7138
    - 0.73579
    seeds_slew_deg_s:
    - 207.52
    - 208.87
    - 195.95
    - 203.17
    - 210.33
    - 205.95
    - 204.31
    - 212.38
    - 202.76
    - 206.07
paper:
  tuning:
    f1_depth_aae_cm: 8.3277
    f2_slew_deg_s: 39.024
    violation: 0.0
  evaluation:
    depth_aae_cm: 5.3851
    depth_aae_cm_std: 0.068579
    depth_sde_cm: 3.0004
    depth_sde_cm_std: 0.045242
    depth_mae_cm: 11.264
    depth_mae_cm_std: 0.36616
    pitch_aae_deg: 0.21642
    pitch_aae_deg_std: 0.017118
    elevator_iaci_deg_s: 116.4
    elevator_iaci_deg_s_std: 2.6891
    elevator_sdci_deg: 2.4086
    elevator_sdci_deg_std: 0.044659
    slew_deg_s: 39.755
    slew_deg_s_std: 0.79345
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 5.3411
    - 5.2364
    - 5.3089
    - 5.431
    - 5.4012
    - 5.4323
    - 5.3707
    - 5.4802
    - 5.4135
    - 5.4353
    seeds_slew_deg_s:
    - 40.146
    - 40.308
    - 38.248
    - 38.985
    - 40.679
    - 39.909
    - 39.464
    - 40.914
    - 38.958
    - 39.934
restarts:
- seed: 0
  sims: 1600
  hypervolume: 15.49
  front:
  - - 749.38
    - 0.061708
  - - 740.03
    - 0.063331
  - - 632.05
    - 0.063527
  - - 598.12
    - 0.066722
  - - 555.2
    - 0.069151
  - - 505.02
    - 0.069624
  - - 501.03
    - 0.069964
  - - 467.52
    - 0.07849
  - - 439.96
    - 0.084145
  - - 415.14
    - 0.085595
  - - 377.12
    - 0.097036
  - - 347.8
    - 0.10045
  - - 305.49
    - 0.10149
  - - 233.47
    - 0.11537
  - - 223.94
    - 0.12178
  - - 135.36
    - 0.19583
  - - 124.28
    - 0.19655
  - - 86.679
    - 0.2053
  - - 42.377
    - 4.0972
  - - 6.9125
    - 4.983
  - - 3.1559
    - 14.11
  - - 2.8386
    - 26.695
  - - 2.4663
    - 54.193
  - - 1.4456
    - 63.115
  - - 1.4076
    - 63.509
  - - 1.2039
    - 76.695
  - - 1.1924
    - 88.903
  - - 1.1109
    - 97.665
  - - 1.1108
    - 97.866
  - - 0.99656
    - 126.44
  - - 0.90111
    - 194.31
  - - 0.81696
    - 201.21
- seed: 1
  sims: 1600
  hypervolume: 0.0
  front:
  - - 714.69
    - 0.063005
  - - 654.84
    - 0.063562
  - - 568.51
    - 0.066908
  - - 514.25
    - 0.068896
  - - 488.3
    - 0.076642
  - - 454.13
    - 0.080389
  - - 380.03
    - 0.091189
  - - 317.42
    - 0.10116
  - - 295.57
    - 0.10635
  - - 282.16
    - 0.10847
  - - 256.64
    - 0.1128
  - - 224.28
    - 0.11445
  - - 194.03
    - 0.14426
  - - 175.59
    - 0.22895
  - - 138.56
    - 0.23139
  - - 104.45
    - 0.23165
  - - 75.684
    - 0.43002
  - - 47.607
    - 1.2835
  - - 41.796
    - 1.5877
  - - 13.293
    - 5.3136
  - - 12.478
    - 5.6864
  - - 9.4213
    - 32.161
  - - 9.2979
    - 35.98
  - - 5.6106
    - 47.271
  - - 1.3882
    - 58.121
  - - 1.2492
    - 71.775
  - - 1.0883
    - 113.08
  - - 1.0793
    - 131.73
  - - 1.0235
    - 215.69
  - - 0.93805
    - 222.12
  - - 0.88552
    - 289.09
  - - 0.87482
    - 289.3
- seed: 2
  sims: 1600
  hypervolume: 18.274
  front:
  - - 805.52
    - 0.063227
  - - 765.59
    - 0.063865
  - - 751.96
    - 0.065543
  - - 501.7
    - 0.068737
  - - 470.74
    - 0.072642
  - - 442.26
    - 0.079433
  - - 425.7
    - 0.084694
  - - 404.67
    - 0.086057
  - - 378.64
    - 0.089289
  - - 350.66
    - 0.098276
  - - 329.41
    - 0.10471
  - - 287.37
    - 0.10954
  - - 242.59
    - 0.12174
  - - 236.51
    - 0.1237
  - - 189.42
    - 0.14885
  - - 166.97
    - 0.36235
  - - 134.29
    - 0.99691
  - - 14.051
    - 1.8649
  - - 5.3955
    - 6.0314
  - - 3.3374
    - 13.198
  - - 2.88
    - 17.703
  - - 2.5774
    - 21.809
  - - 2.1817
    - 26.342
  - - 2.0415
    - 33.931
  - - 1.8017
    - 39.298
  - - 1.7456
    - 44.232
  - - 1.7294
    - 50.089
  - - 1.524
    - 53.469
  - - 1.3062
    - 72.436
  - - 1.1869
    - 94.008
  - - 1.1859
    - 94.07
  - - 0.90873
    - 188.6
provenance:
  command: depthbench-tune --fronts --plant qu_prototype --guidance alos --controller adrc --out conf/gains/tuned
    (dedicated process)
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
    git_commit: 7566f90f79fe197720e2246a26bdb3e9f04c43d3
    git_dirty: true
  date: '2026-12-17T18:25:40Z'
  wall_seconds: 1109.72
  simulation_seconds: 1212.04
