# Tracking-effort front, written by depthbench-tune --fronts (docs/tuning.md); do not edit by hand.
# points: the rounded front (tuning objectives f1, f2; evaluation means over seeds 0-9);
# gains=tuned selects from it (tuned_effort=<deg/s>).
plant: remus100
guidance: proposed
controller: proposed
points:
- guidance:
    tf: 25.55
    lookahead: 9.434
  controller:
    tc: 29.98
    sigma: 0.02422
  tuning:
    f1_depth_aae_cm: 713.42
    f2_slew_deg_s: 1.4211
    violation: 0.0
  evaluation:
    depth_aae_cm: 469.59
    depth_aae_cm_std: 1.3571
    depth_sde_cm: 280.99
    depth_sde_cm_std: 1.1305
    depth_mae_cm: 956.99
    depth_mae_cm_std: 0.76162
    pitch_aae_deg: 124.86
    pitch_aae_deg_std: 0.36306
    elevator_iaci_deg_s: 441.99
    elevator_iaci_deg_s_std: 0.26355
    elevator_sdci_deg: 0.77464
    elevator_sdci_deg_std: 0.0052959
    slew_deg_s: 1.4221
    slew_deg_s_std: 0.047524
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 469.71
    - 471.19
    - 472.26
    - 469.81
    - 468.39
    - 469.24
    - 470.47
    - 468.8
    - 468.65
    - 467.39
    seeds_slew_deg_s:
    - 1.4316
    - 1.523
    - 1.3699
    - 1.3636
    - 1.4218
    - 1.4536
    - 1.4428
    - 1.4549
    - 1.3717
    - 1.3885
- guidance:
    tf: 8.783
    lookahead: 13.89
  controller:
    tc: 30.0
    sigma: 0.1529
  tuning:
    f1_depth_aae_cm: 162.79
    f2_slew_deg_s: 1.4287
    violation: 0.0
  evaluation:
    depth_aae_cm: 136.76
    depth_aae_cm_std: 0.14861
    depth_sde_cm: 154.87
    depth_sde_cm_std: 0.16677
    depth_mae_cm: 375.03
    depth_mae_cm_std: 0.55879
    pitch_aae_deg: 93.249
    pitch_aae_deg_std: 0.099853
    elevator_iaci_deg_s: 373.32
    elevator_iaci_deg_s_std: 0.22071
    elevator_sdci_deg: 1.8324
    elevator_sdci_deg_std: 0.0034281
    slew_deg_s: 1.4283
    slew_deg_s_std: 0.048111
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 136.73
    - 136.61
    - 136.89
    - 136.64
    - 136.77
    - 136.62
    - 136.56
    - 137.05
    - 136.85
    - 136.88
    seeds_slew_deg_s:
    - 1.4427
    - 1.5292
    - 1.3762
    - 1.3726
    - 1.4101
    - 1.4714
    - 1.4477
    - 1.455
    - 1.372
    - 1.4058
- guidance:
    tf: 8.592
    lookahead: 12.1
  controller:
    tc: 29.99
    sigma: 0.1528
  tuning:
    f1_depth_aae_cm: 160.48
    f2_slew_deg_s: 1.4309
    violation: 0.0
  evaluation:
    depth_aae_cm: 133.79
    depth_aae_cm_std: 0.1397
    depth_sde_cm: 152.01
    depth_sde_cm_std: 0.16809
    depth_mae_cm: 367.0
    depth_mae_cm_std: 0.5621
    pitch_aae_deg: 92.548
    pitch_aae_deg_std: 0.10313
    elevator_iaci_deg_s: 372.56
    elevator_iaci_deg_s_std: 0.21149
    elevator_sdci_deg: 1.8052
    elevator_sdci_deg_std: 0.0036155
    slew_deg_s: 1.4304
    slew_deg_s_std: 0.04814
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 133.7
    - 133.69
    - 133.92
    - 133.71
    - 133.81
    - 133.65
    - 133.6
    - 134.08
    - 133.86
    - 133.9
    seeds_slew_deg_s:
    - 1.4457
    - 1.53
    - 1.3763
    - 1.3762
    - 1.4099
    - 1.4741
    - 1.4513
    - 1.4576
    - 1.3736
    - 1.4098
- guidance:
    tf: 8.659
    lookahead: 8.306
  controller:
    tc: 29.99
    sigma: 0.1528
  tuning:
    f1_depth_aae_cm: 151.41
    f2_slew_deg_s: 1.4354
    violation: 0.0
  evaluation:
    depth_aae_cm: 127.45
    depth_aae_cm_std: 0.15349
    depth_sde_cm: 147.22
    depth_sde_cm_std: 0.10775
    depth_mae_cm: 349.67
    depth_mae_cm_std: 0.86354
    pitch_aae_deg: 90.215
    pitch_aae_deg_std: 0.12982
    elevator_iaci_deg_s: 373.41
    elevator_iaci_deg_s_std: 0.17868
    elevator_sdci_deg: 1.7508
    elevator_sdci_deg_std: 0.004549
    slew_deg_s: 1.4337
    slew_deg_s_std: 0.048914
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 127.26
    - 127.34
    - 127.25
    - 127.49
    - 127.52
    - 127.35
    - 127.43
    - 127.54
    - 127.61
    - 127.76
    seeds_slew_deg_s:
    - 1.4496
    - 1.5303
    - 1.3772
    - 1.3808
    - 1.4074
    - 1.4822
    - 1.4586
    - 1.4626
    - 1.3748
    - 1.4139
- guidance:
    tf: 6.106
    lookahead: 10.13
  controller:
    tc: 29.95
    sigma: 0.1508
  tuning:
    f1_depth_aae_cm: 144.83
    f2_slew_deg_s: 1.4545
    violation: 0.0
  evaluation:
    depth_aae_cm: 94.331
    depth_aae_cm_std: 0.10724
    depth_sde_cm: 118.46
    depth_sde_cm_std: 0.092283
    depth_mae_cm: 278.18
    depth_mae_cm_std: 0.24669
    pitch_aae_deg: 77.734
    pitch_aae_deg_std: 0.056954
    elevator_iaci_deg_s: 373.99
    elevator_iaci_deg_s_std: 0.10366
    elevator_sdci_deg: 1.5358
    elevator_sdci_deg_std: 0.0022143
    slew_deg_s: 1.4492
    slew_deg_s_std: 0.049611
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 94.25
    - 94.348
    - 94.584
    - 94.342
    - 94.268
    - 94.323
    - 94.275
    - 94.426
    - 94.33
    - 94.163
    seeds_slew_deg_s:
    - 1.4696
    - 1.5467
    - 1.3952
    - 1.3961
    - 1.414
    - 1.5034
    - 1.4715
    - 1.4741
    - 1.3922
    - 1.4291
- guidance:
    tf: 6.819
    lookahead: 8.338
  controller:
    tc: 28.23
    sigma: 0.1825
  tuning:
    f1_depth_aae_cm: 140.31
    f2_slew_deg_s: 1.5402
    violation: 0.0
  evaluation:
    depth_aae_cm: 93.621
    depth_aae_cm_std: 0.05221
    depth_sde_cm: 117.61
    depth_sde_cm_std: 0.081654
    depth_mae_cm: 267.08
    depth_mae_cm_std: 0.59839
    pitch_aae_deg: 60.423
    pitch_aae_deg_std: 0.049835
    elevator_iaci_deg_s: 374.84
    elevator_iaci_deg_s_std: 0.097772
    elevator_sdci_deg: 1.5126
    elevator_sdci_deg_std: 0.0036941
    slew_deg_s: 1.5333
    slew_deg_s_std: 0.05315
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 93.498
    - 93.661
    - 93.589
    - 93.609
    - 93.615
    - 93.674
    - 93.683
    - 93.588
    - 93.64
    - 93.656
    seeds_slew_deg_s:
    - 1.5535
    - 1.6364
    - 1.4727
    - 1.4783
    - 1.4959
    - 1.5879
    - 1.5615
    - 1.5627
    - 1.4688
    - 1.5154
- guidance:
    tf: 6.635
    lookahead: 8.395
  controller:
    tc: 27.31
    sigma: 0.181
  tuning:
    f1_depth_aae_cm: 130.81
    f2_slew_deg_s: 1.5934
    violation: 0.0
  evaluation:
    depth_aae_cm: 88.887
    depth_aae_cm_std: 0.066806
    depth_sde_cm: 112.83
    depth_sde_cm_std: 0.11266
    depth_mae_cm: 255.3
    depth_mae_cm_std: 0.6927
    pitch_aae_deg: 56.638
    pitch_aae_deg_std: 0.048097
    elevator_iaci_deg_s: 376.17
    elevator_iaci_deg_s_std: 0.084087
    elevator_sdci_deg: 1.4935
    elevator_sdci_deg_std: 0.0039914
    slew_deg_s: 1.5867
    slew_deg_s_std: 0.055526
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 88.808
    - 88.882
    - 88.782
    - 88.833
    - 88.994
    - 88.978
    - 88.928
    - 88.878
    - 88.857
    - 88.933
    seeds_slew_deg_s:
    - 1.6081
    - 1.6948
    - 1.5244
    - 1.5315
    - 1.5466
    - 1.6449
    - 1.6149
    - 1.6173
    - 1.5193
    - 1.5648
- guidance:
    tf: 6.635
    lookahead: 8.338
  controller:
    tc: 27.31
    sigma: 0.1825
  tuning:
    f1_depth_aae_cm: 130.06
    f2_slew_deg_s: 1.5936
    violation: 0.0
  evaluation:
    depth_aae_cm: 88.548
    depth_aae_cm_std: 0.06761
    depth_sde_cm: 112.5
    depth_sde_cm_std: 0.11445
    depth_mae_cm: 254.66
    depth_mae_cm_std: 0.69448
    pitch_aae_deg: 56.158
    pitch_aae_deg_std: 0.047216
    elevator_iaci_deg_s: 376.27
    elevator_iaci_deg_s_std: 0.083841
    elevator_sdci_deg: 1.493
    elevator_sdci_deg_std: 0.0039953
    slew_deg_s: 1.5868
    slew_deg_s_std: 0.055534
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 88.47
    - 88.541
    - 88.44
    - 88.494
    - 88.655
    - 88.641
    - 88.589
    - 88.539
    - 88.518
    - 88.595
    seeds_slew_deg_s:
    - 1.6083
    - 1.695
    - 1.5245
    - 1.5317
    - 1.5467
    - 1.6452
    - 1.6151
    - 1.6175
    - 1.5195
    - 1.5649
- guidance:
    tf: 14.97
    lookahead: 7.218
  controller:
    tc: 17.26
    sigma: 0.1852
  tuning:
    f1_depth_aae_cm: 104.83
    f2_slew_deg_s: 2.4805
    violation: 0.0
  evaluation:
    depth_aae_cm: 86.466
    depth_aae_cm_std: 0.11161
    depth_sde_cm: 103.06
    depth_sde_cm_std: 0.41848
    depth_mae_cm: 270.91
    depth_mae_cm_std: 0.56667
    pitch_aae_deg: 27.511
    pitch_aae_deg_std: 0.064109
    elevator_iaci_deg_s: 389.14
    elevator_iaci_deg_s_std: 0.14339
    elevator_sdci_deg: 1.7189
    elevator_sdci_deg_std: 0.0056365
    slew_deg_s: 2.4807
    slew_deg_s_std: 0.087721
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 86.605
    - 86.437
    - 86.375
    - 86.47
    - 86.45
    - 86.308
    - 86.708
    - 86.513
    - 86.383
    - 86.409
    seeds_slew_deg_s:
    - 2.488
    - 2.6791
    - 2.3828
    - 2.3906
    - 2.4566
    - 2.5493
    - 2.5211
    - 2.5223
    - 2.3894
    - 2.4275
- guidance:
    tf: 14.96
    lookahead: 7.074
  controller:
    tc: 17.26
    sigma: 0.1852
  tuning:
    f1_depth_aae_cm: 104.39
    f2_slew_deg_s: 2.4812
    violation: 0.0
  evaluation:
    depth_aae_cm: 85.952
    depth_aae_cm_std: 0.10795
    depth_sde_cm: 102.64
    depth_sde_cm_std: 0.4027
    depth_mae_cm: 269.66
    depth_mae_cm_std: 0.54389
    pitch_aae_deg: 27.481
    pitch_aae_deg_std: 0.062341
    elevator_iaci_deg_s: 389.24
    elevator_iaci_deg_s_std: 0.13582
    elevator_sdci_deg: 1.7179
    elevator_sdci_deg_std: 0.0054596
    slew_deg_s: 2.4813
    slew_deg_s_std: 0.087647
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 86.087
    - 85.934
    - 85.912
    - 85.945
    - 85.928
    - 85.775
    - 86.18
    - 85.994
    - 85.866
    - 85.894
    seeds_slew_deg_s:
    - 2.4886
    - 2.6793
    - 2.3829
    - 2.3916
    - 2.4566
    - 2.5503
    - 2.5218
    - 2.5229
    - 2.3904
    - 2.4281
- guidance:
    tf: 14.96
    lookahead: 4.855
  controller:
    tc: 17.26
    sigma: 0.1852
  tuning:
    f1_depth_aae_cm: 94.24
    f2_slew_deg_s: 2.489
    violation: 0.0
  evaluation:
    depth_aae_cm: 78.419
    depth_aae_cm_std: 0.25663
    depth_sde_cm: 95.086
    depth_sde_cm_std: 0.23953
    depth_mae_cm: 244.61
    depth_mae_cm_std: 0.32136
    pitch_aae_deg: 26.974
    pitch_aae_deg_std: 0.035424
    elevator_iaci_deg_s: 391.29
    elevator_iaci_deg_s_std: 0.11977
    elevator_sdci_deg: 1.7068
    elevator_sdci_deg_std: 0.0037337
    slew_deg_s: 2.4931
    slew_deg_s_std: 0.088587
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 78.327
    - 78.79
    - 78.867
    - 78.531
    - 78.193
    - 78.452
    - 78.478
    - 78.352
    - 78.242
    - 77.962
    seeds_slew_deg_s:
    - 2.5079
    - 2.6939
    - 2.3931
    - 2.4061
    - 2.4645
    - 2.5628
    - 2.5324
    - 2.5318
    - 2.3999
    - 2.4385
- guidance:
    tf: 9.519
    lookahead: 4.855
  controller:
    tc: 17.26
    sigma: 0.1852
  tuning:
    f1_depth_aae_cm: 89.865
    f2_slew_deg_s: 2.5117
    violation: 0.0
  evaluation:
    depth_aae_cm: 66.421
    depth_aae_cm_std: 0.12815
    depth_sde_cm: 85.899
    depth_sde_cm_std: 0.14443
    depth_mae_cm: 202.79
    depth_mae_cm_std: 0.27232
    pitch_aae_deg: 26.618
    pitch_aae_deg_std: 0.037194
    elevator_iaci_deg_s: 389.91
    elevator_iaci_deg_s_std: 0.14702
    elevator_sdci_deg: 1.7025
    elevator_sdci_deg_std: 0.0039005
    slew_deg_s: 2.5132
    slew_deg_s_std: 0.090538
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 66.233
    - 66.54
    - 66.627
    - 66.558
    - 66.437
    - 66.469
    - 66.375
    - 66.424
    - 66.33
    - 66.219
    seeds_slew_deg_s:
    - 2.5314
    - 2.7122
    - 2.4093
    - 2.4292
    - 2.4674
    - 2.6
    - 2.5532
    - 2.5485
    - 2.4172
    - 2.4633
- guidance:
    tf: 7.497
    lookahead: 11.75
  controller:
    tc: 13.67
    sigma: 0.06072
  tuning:
    f1_depth_aae_cm: 86.181
    f2_slew_deg_s: 3.1604
    violation: 0.0
  evaluation:
    depth_aae_cm: 66.783
    depth_aae_cm_std: 0.21556
    depth_sde_cm: 84.825
    depth_sde_cm_std: 0.23298
    depth_mae_cm: 202.19
    depth_mae_cm_std: 0.52633
    pitch_aae_deg: 38.296
    pitch_aae_deg_std: 0.052648
    elevator_iaci_deg_s: 390.14
    elevator_iaci_deg_s_std: 0.20946
    elevator_sdci_deg: 1.7257
    elevator_sdci_deg_std: 0.005124
    slew_deg_s: 3.1633
    slew_deg_s_std: 0.11282
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 66.817
    - 66.911
    - 67.041
    - 67.126
    - 66.593
    - 66.519
    - 66.785
    - 66.59
    - 66.961
    - 66.485
    seeds_slew_deg_s:
    - 3.1863
    - 3.4152
    - 3.0515
    - 3.0605
    - 3.1148
    - 3.254
    - 3.2108
    - 3.2209
    - 3.024
    - 3.095
- guidance:
    tf: 7.498
    lookahead: 11.75
  controller:
    tc: 13.53
    sigma: 0.04573
  tuning:
    f1_depth_aae_cm: 83.927
    f2_slew_deg_s: 3.195
    violation: 0.0
  evaluation:
    depth_aae_cm: 68.019
    depth_aae_cm_std: 0.20166
    depth_sde_cm: 84.757
    depth_sde_cm_std: 0.24927
    depth_mae_cm: 207.6
    depth_mae_cm_std: 0.53643
    pitch_aae_deg: 45.082
    pitch_aae_deg_std: 0.073029
    elevator_iaci_deg_s: 390.12
    elevator_iaci_deg_s_std: 0.18995
    elevator_sdci_deg: 1.7384
    elevator_sdci_deg_std: 0.0054038
    slew_deg_s: 3.1972
    slew_deg_s_std: 0.11251
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 68.134
    - 68.101
    - 68.253
    - 68.391
    - 67.886
    - 67.787
    - 67.98
    - 67.82
    - 68.095
    - 67.744
    seeds_slew_deg_s:
    - 3.2236
    - 3.4457
    - 3.0843
    - 3.0917
    - 3.1507
    - 3.286
    - 3.2488
    - 3.2547
    - 3.0569
    - 3.1299
- guidance:
    tf: 21.76
    lookahead: 13.89
  controller:
    tc: 12.19
    sigma: 0.2885
  tuning:
    f1_depth_aae_cm: 77.887
    f2_slew_deg_s: 3.5053
    violation: 0.0
  evaluation:
    depth_aae_cm: 71.885
    depth_aae_cm_std: 0.19227
    depth_sde_cm: 88.906
    depth_sde_cm_std: 0.25643
    depth_mae_cm: 201.62
    depth_mae_cm_std: 1.3106
    pitch_aae_deg: 11.714
    pitch_aae_deg_std: 0.016785
    elevator_iaci_deg_s: 384.93
    elevator_iaci_deg_s_std: 0.80475
    elevator_sdci_deg: 1.7521
    elevator_sdci_deg_std: 0.013724
    slew_deg_s: 3.499
    slew_deg_s_std: 0.11897
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 71.736
    - 71.846
    - 72.071
    - 71.834
    - 71.929
    - 72.257
    - 72.111
    - 71.669
    - 71.709
    - 71.686
    seeds_slew_deg_s:
    - 3.5289
    - 3.7618
    - 3.3818
    - 3.3841
    - 3.5088
    - 3.5573
    - 3.5511
    - 3.5696
    - 3.3426
    - 3.4042
- guidance:
    tf: 8.93
    lookahead: 10.27
  controller:
    tc: 10.94
    sigma: 0.06086
  tuning:
    f1_depth_aae_cm: 76.985
    f2_slew_deg_s: 3.9487
    violation: 0.0
  evaluation:
    depth_aae_cm: 57.356
    depth_aae_cm_std: 0.27386
    depth_sde_cm: 72.033
    depth_sde_cm_std: 0.39107
    depth_mae_cm: 168.07
    depth_mae_cm_std: 1.5183
    pitch_aae_deg: 26.69
    pitch_aae_deg_std: 0.029433
    elevator_iaci_deg_s: 382.7
    elevator_iaci_deg_s_std: 0.25149
    elevator_sdci_deg: 1.7251
    elevator_sdci_deg_std: 0.01049
    slew_deg_s: 3.9451
    slew_deg_s_std: 0.13179
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 57.219
    - 57.102
    - 56.913
    - 57.152
    - 57.588
    - 57.616
    - 57.164
    - 57.801
    - 57.382
    - 57.624
    seeds_slew_deg_s:
    - 3.984
    - 4.2157
    - 3.8092
    - 3.8089
    - 3.9258
    - 4.0583
    - 3.9807
    - 4.0378
    - 3.7646
    - 3.8657
- guidance:
    tf: 9.019
    lookahead: 11.74
  controller:
    tc: 10.29
    sigma: 0.06023
  tuning:
    f1_depth_aae_cm: 73.894
    f2_slew_deg_s: 4.1942
    violation: 0.0
  evaluation:
    depth_aae_cm: 51.369
    depth_aae_cm_std: 0.35109
    depth_sde_cm: 64.299
    depth_sde_cm_std: 0.57256
    depth_mae_cm: 145.02
    depth_mae_cm_std: 2.4543
    pitch_aae_deg: 23.55
    pitch_aae_deg_std: 0.066175
    elevator_iaci_deg_s: 385.15
    elevator_iaci_deg_s_std: 0.34525
    elevator_sdci_deg: 1.6848
    elevator_sdci_deg_std: 0.010651
    slew_deg_s: 4.1914
    slew_deg_s_std: 0.14359
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 51.286
    - 51.486
    - 50.631
    - 50.946
    - 51.613
    - 51.426
    - 51.285
    - 51.9
    - 51.376
    - 51.737
    seeds_slew_deg_s:
    - 4.21
    - 4.4855
    - 4.044
    - 4.0413
    - 4.1698
    - 4.3288
    - 4.2374
    - 4.2883
    - 3.9967
    - 4.1118
- guidance:
    tf: 8.46
    lookahead: 11.13
  controller:
    tc: 10.29
    sigma: 0.06023
  tuning:
    f1_depth_aae_cm: 68.204
    f2_slew_deg_s: 4.2006
    violation: 0.0
  evaluation:
    depth_aae_cm: 47.744
    depth_aae_cm_std: 0.32158
    depth_sde_cm: 59.54
    depth_sde_cm_std: 0.57003
    depth_mae_cm: 131.6
    depth_mae_cm_std: 2.8756
    pitch_aae_deg: 23.059
    pitch_aae_deg_std: 0.062419
    elevator_iaci_deg_s: 386.87
    elevator_iaci_deg_s_std: 0.46772
    elevator_sdci_deg: 1.6937
    elevator_sdci_deg_std: 0.010055
    slew_deg_s: 4.1984
    slew_deg_s_std: 0.14385
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 47.552
    - 47.744
    - 47.074
    - 47.611
    - 48.086
    - 47.791
    - 47.603
    - 48.289
    - 47.653
    - 48.038
    seeds_slew_deg_s:
    - 4.2263
    - 4.4969
    - 4.0451
    - 4.0481
    - 4.172
    - 4.3345
    - 4.2335
    - 4.295
    - 4.01
    - 4.1231
- guidance:
    tf: 26.7
    lookahead: 12.6
  controller:
    tc: 17.74
    sigma: 5.881
  tuning:
    f1_depth_aae_cm: 15.427
    f2_slew_deg_s: 4.2753
    violation: 0.0
  evaluation:
    depth_aae_cm: 13.449
    depth_aae_cm_std: 0.10212
    depth_sde_cm: 15.044
    depth_sde_cm_std: 0.19308
    depth_mae_cm: 27.834
    depth_mae_cm_std: 1.4192
    pitch_aae_deg: 4.6555
    pitch_aae_deg_std: 0.033615
    elevator_iaci_deg_s: 401.53
    elevator_iaci_deg_s_std: 3.912
    elevator_sdci_deg: 4.5596
    elevator_sdci_deg_std: 0.027656
    slew_deg_s: 4.228
    slew_deg_s_std: 0.04166
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 13.352
    - 13.458
    - 13.369
    - 13.55
    - 13.335
    - 13.368
    - 13.373
    - 13.57
    - 13.644
    - 13.467
    seeds_slew_deg_s:
    - 4.2767
    - 4.2443
    - 4.1632
    - 4.1967
    - 4.2796
    - 4.2937
    - 4.2093
    - 4.2201
    - 4.1843
    - 4.2125
- guidance:
    tf: 20.48
    lookahead: 19.16
  controller:
    tc: 17.96
    sigma: 6.104
  tuning:
    f1_depth_aae_cm: 14.158
    f2_slew_deg_s: 4.3051
    violation: 0.0
  evaluation:
    depth_aae_cm: 13.365
    depth_aae_cm_std: 0.17081
    depth_sde_cm: 14.83
    depth_sde_cm_std: 0.21525
    depth_mae_cm: 27.196
    depth_mae_cm_std: 1.8943
    pitch_aae_deg: 4.5627
    pitch_aae_deg_std: 0.063504
    elevator_iaci_deg_s: 399.17
    elevator_iaci_deg_s_std: 3.2299
    elevator_sdci_deg: 4.5675
    elevator_sdci_deg_std: 0.059035
    slew_deg_s: 4.2618
    slew_deg_s_std: 0.047231
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 13.538
    - 13.088
    - 13.333
    - 13.43
    - 13.423
    - 13.358
    - 13.54
    - 13.61
    - 13.212
    - 13.116
    seeds_slew_deg_s:
    - 4.2867
    - 4.3336
    - 4.207
    - 4.2272
    - 4.315
    - 4.2959
    - 4.2621
    - 4.2686
    - 4.1714
    - 4.2508
- guidance:
    tf: 26.7
    lookahead: 12.6
  controller:
    tc: 15.98
    sigma: 5.881
  tuning:
    f1_depth_aae_cm: 12.989
    f2_slew_deg_s: 4.6021
    violation: 0.0
  evaluation:
    depth_aae_cm: 11.291
    depth_aae_cm_std: 0.089973
    depth_sde_cm: 12.865
    depth_sde_cm_std: 0.18123
    depth_mae_cm: 24.847
    depth_mae_cm_std: 2.4552
    pitch_aae_deg: 4.1165
    pitch_aae_deg_std: 0.040448
    elevator_iaci_deg_s: 401.68
    elevator_iaci_deg_s_std: 2.9267
    elevator_sdci_deg: 4.5712
    elevator_sdci_deg_std: 0.034386
    slew_deg_s: 4.6062
    slew_deg_s_std: 0.056382
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 11.268
    - 11.336
    - 11.328
    - 11.24
    - 11.261
    - 11.474
    - 11.177
    - 11.276
    - 11.39
    - 11.161
    seeds_slew_deg_s:
    - 4.6189
    - 4.6924
    - 4.558
    - 4.6084
    - 4.5712
    - 4.6919
    - 4.642
    - 4.6201
    - 4.5314
    - 4.5273
- guidance:
    tf: 26.68
    lookahead: 10.2
  controller:
    tc: 18.83
    sigma: 7.891
  tuning:
    f1_depth_aae_cm: 11.731
    f2_slew_deg_s: 5.1128
    violation: 0.0
  evaluation:
    depth_aae_cm: 10.478
    depth_aae_cm_std: 0.16162
    depth_sde_cm: 11.509
    depth_sde_cm_std: 0.091631
    depth_mae_cm: 22.827
    depth_mae_cm_std: 0.90839
    pitch_aae_deg: 4.0962
    pitch_aae_deg_std: 0.077413
    elevator_iaci_deg_s: 406.67
    elevator_iaci_deg_s_std: 2.154
    elevator_sdci_deg: 4.8737
    elevator_sdci_deg_std: 0.051598
    slew_deg_s: 4.8886
    slew_deg_s_std: 0.02942
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 10.595
    - 10.492
    - 10.291
    - 10.303
    - 10.603
    - 10.254
    - 10.75
    - 10.515
    - 10.63
    - 10.348
    seeds_slew_deg_s:
    - 4.889
    - 4.9461
    - 4.8867
    - 4.9224
    - 4.8707
    - 4.8849
    - 4.907
    - 4.8851
    - 4.853
    - 4.8412
- guidance:
    tf: 28.19
    lookahead: 10.93
  controller:
    tc: 13.71
    sigma: 6.111
  tuning:
    f1_depth_aae_cm: 11.365
    f2_slew_deg_s: 5.3595
    violation: 0.0
  evaluation:
    depth_aae_cm: 8.6292
    depth_aae_cm_std: 0.2459
    depth_sde_cm: 9.8852
    depth_sde_cm_std: 0.37814
    depth_mae_cm: 18.767
    depth_mae_cm_std: 1.799
    pitch_aae_deg: 3.5425
    pitch_aae_deg_std: 0.050638
    elevator_iaci_deg_s: 413.03
    elevator_iaci_deg_s_std: 5.8991
    elevator_sdci_deg: 4.7594
    elevator_sdci_deg_std: 0.035215
    slew_deg_s: 5.3024
    slew_deg_s_std: 0.053407
    ok: 10
    converges: 8
    seeds_depth_aae_cm:
    - 8.5573
    - 8.5162
    - 9.0584
    - 8.4172
    - 8.8335
    - 8.5971
    - 8.6827
    - 8.2782
    - 8.9792
    - 8.3718
    seeds_slew_deg_s:
    - 5.3766
    - 5.3947
    - 5.2724
    - 5.1982
    - 5.3038
    - 5.3009
    - 5.2536
    - 5.2986
    - 5.3204
    - 5.3052
- guidance:
    tf: 23.76
    lookahead: 11.16
  controller:
    tc: 14.78
    sigma: 6.969
  tuning:
    f1_depth_aae_cm: 9.1122
    f2_slew_deg_s: 5.6337
    violation: 0.0
  evaluation:
    depth_aae_cm: 8.44
    depth_aae_cm_std: 0.17418
    depth_sde_cm: 9.4019
    depth_sde_cm_std: 0.21486
    depth_mae_cm: 19.356
    depth_mae_cm_std: 0.86365
    pitch_aae_deg: 3.7432
    pitch_aae_deg_std: 0.058138
    elevator_iaci_deg_s: 422.31
    elevator_iaci_deg_s_std: 3.1004
    elevator_sdci_deg: 4.9173
    elevator_sdci_deg_std: 0.04397
    slew_deg_s: 5.4096
    slew_deg_s_std: 0.076265
    ok: 10
    converges: 7
    seeds_depth_aae_cm:
    - 8.5047
    - 8.1544
    - 8.3532
    - 8.409
    - 8.2346
    - 8.6788
    - 8.4818
    - 8.5253
    - 8.7352
    - 8.3227
    seeds_slew_deg_s:
    - 5.4219
    - 5.507
    - 5.3784
    - 5.2162
    - 5.4845
    - 5.4098
    - 5.426
    - 5.4229
    - 5.3695
    - 5.4596
- guidance:
    tf: 23.76
    lookahead: 12.65
  controller:
    tc: 16.4
    sigma: 8.836
  tuning:
    f1_depth_aae_cm: 7.9385
    f2_slew_deg_s: 6.0255
    violation: 0.0
  evaluation:
    depth_aae_cm: 7.2603
    depth_aae_cm_std: 0.47896
    depth_sde_cm: 8.0499
    depth_sde_cm_std: 0.65389
    depth_mae_cm: 17.894
    depth_mae_cm_std: 2.9069
    pitch_aae_deg: 3.5695
    pitch_aae_deg_std: 0.095033
    elevator_iaci_deg_s: 421.44
    elevator_iaci_deg_s_std: 4.3072
    elevator_sdci_deg: 5.0177
    elevator_sdci_deg_std: 0.061304
    slew_deg_s: 5.7952
    slew_deg_s_std: 0.05863
    ok: 10
    converges: 8
    seeds_depth_aae_cm:
    - 6.5995
    - 7.2419
    - 6.6388
    - 7.3457
    - 7.0453
    - 8.3837
    - 7.4217
    - 7.2912
    - 7.5643
    - 7.0712
    seeds_slew_deg_s:
    - 5.6659
    - 5.8389
    - 5.7753
    - 5.8351
    - 5.875
    - 5.8261
    - 5.821
    - 5.7576
    - 5.735
    - 5.822
- guidance:
    tf: 20.73
    lookahead: 13.96
  controller:
    tc: 12.26
    sigma: 6.163
  tuning:
    f1_depth_aae_cm: 7.8402
    f2_slew_deg_s: 6.0871
    violation: 0.0
  evaluation:
    depth_aae_cm: 7.3472
    depth_aae_cm_std: 0.19082
    depth_sde_cm: 8.0636
    depth_sde_cm_std: 0.2758
    depth_mae_cm: 17.676
    depth_mae_cm_std: 1.7972
    pitch_aae_deg: 3.2211
    pitch_aae_deg_std: 0.052686
    elevator_iaci_deg_s: 413.18
    elevator_iaci_deg_s_std: 2.7734
    elevator_sdci_deg: 4.8105
    elevator_sdci_deg_std: 0.047787
    slew_deg_s: 5.8069
    slew_deg_s_std: 0.10167
    ok: 10
    converges: 9
    seeds_depth_aae_cm:
    - 7.534
    - 7.0281
    - 7.5512
    - 7.5724
    - 7.3587
    - 7.1167
    - 7.1746
    - 7.5575
    - 7.266
    - 7.3127
    seeds_slew_deg_s:
    - 5.8651
    - 5.9871
    - 5.6664
    - 5.6604
    - 5.8994
    - 5.8771
    - 5.7374
    - 5.8621
    - 5.7605
    - 5.7537
- guidance:
    tf: 17.31
    lookahead: 19.04
  controller:
    tc: 9.806
    sigma: 5.163
  tuning:
    f1_depth_aae_cm: 7.2538
    f2_slew_deg_s: 6.5517
    violation: 0.0
  evaluation:
    depth_aae_cm: 6.7057
    depth_aae_cm_std: 0.22899
    depth_sde_cm: 7.5205
    depth_sde_cm_std: 0.28826
    depth_mae_cm: 16.744
    depth_mae_cm_std: 1.0096
    pitch_aae_deg: 2.9979
    pitch_aae_deg_std: 0.041672
    elevator_iaci_deg_s: 420.86
    elevator_iaci_deg_s_std: 2.9272
    elevator_sdci_deg: 4.8459
    elevator_sdci_deg_std: 0.067131
    slew_deg_s: 6.3306
    slew_deg_s_std: 0.10936
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 6.6404
    - 6.6129
    - 6.3862
    - 6.7808
    - 6.8703
    - 7.2021
    - 6.8355
    - 6.5285
    - 6.773
    - 6.4273
    seeds_slew_deg_s:
    - 6.3155
    - 6.5675
    - 6.2861
    - 6.2282
    - 6.4466
    - 6.3332
    - 6.3534
    - 6.377
    - 6.2091
    - 6.1897
- guidance:
    tf: 17.9
    lookahead: 12.02
  controller:
    tc: 12.95
    sigma: 7.987
  tuning:
    f1_depth_aae_cm: 6.6366
    f2_slew_deg_s: 6.8482
    violation: 0.0
  evaluation:
    depth_aae_cm: 6.2062
    depth_aae_cm_std: 0.14414
    depth_sde_cm: 6.9545
    depth_sde_cm_std: 0.1867
    depth_mae_cm: 15.042
    depth_mae_cm_std: 1.1092
    pitch_aae_deg: 3.6946
    pitch_aae_deg_std: 0.1068
    elevator_iaci_deg_s: 426.02
    elevator_iaci_deg_s_std: 3.1911
    elevator_sdci_deg: 5.2772
    elevator_sdci_deg_std: 0.039589
    slew_deg_s: 6.4865
    slew_deg_s_std: 0.077827
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 6.1029
    - 6.1483
    - 5.9482
    - 6.2202
    - 6.3218
    - 6.082
    - 6.3729
    - 6.1116
    - 6.4169
    - 6.3367
    seeds_slew_deg_s:
    - 6.4826
    - 6.616
    - 6.3333
    - 6.4817
    - 6.419
    - 6.5659
    - 6.5055
    - 6.5491
    - 6.4155
    - 6.4961
- guidance:
    tf: 19.04
    lookahead: 12.46
  controller:
    tc: 12.26
    sigma: 8.121
  tuning:
    f1_depth_aae_cm: 5.9641
    f2_slew_deg_s: 7.1999
    violation: 0.0
  evaluation:
    depth_aae_cm: 5.2903
    depth_aae_cm_std: 0.24598
    depth_sde_cm: 5.856
    depth_sde_cm_std: 0.24599
    depth_mae_cm: 12.931
    depth_mae_cm_std: 1.0823
    pitch_aae_deg: 3.2981
    pitch_aae_deg_std: 0.1124
    elevator_iaci_deg_s: 422.68
    elevator_iaci_deg_s_std: 2.8517
    elevator_sdci_deg: 5.2612
    elevator_sdci_deg_std: 0.083571
    slew_deg_s: 6.8357
    slew_deg_s_std: 0.09146
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 5.409
    - 5.2054
    - 5.3144
    - 5.0662
    - 5.643
    - 5.1407
    - 5.5843
    - 5.578
    - 4.8678
    - 5.0941
    seeds_slew_deg_s:
    - 6.9341
    - 6.9299
    - 6.8101
    - 6.7493
    - 6.9549
    - 6.9135
    - 6.7962
    - 6.8332
    - 6.7785
    - 6.6572
- guidance:
    tf: 20.76
    lookahead: 14.03
  controller:
    tc: 12.22
    sigma: 8.9
  tuning:
    f1_depth_aae_cm: 4.8535
    f2_slew_deg_s: 7.6783
    violation: 0.0
  evaluation:
    depth_aae_cm: 4.7875
    depth_aae_cm_std: 0.53948
    depth_sde_cm: 5.2726
    depth_sde_cm_std: 0.44742
    depth_mae_cm: 12.623
    depth_mae_cm_std: 2.2872
    pitch_aae_deg: 3.0327
    pitch_aae_deg_std: 0.067555
    elevator_iaci_deg_s: 421.59
    elevator_iaci_deg_s_std: 5.5583
    elevator_sdci_deg: 5.2298
    elevator_sdci_deg_std: 0.09761
    slew_deg_s: 7.2761
    slew_deg_s_std: 0.11876
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 4.1333
    - 4.7859
    - 4.4035
    - 6.1415
    - 4.549
    - 5.236
    - 4.6238
    - 4.9694
    - 4.6515
    - 4.3808
    seeds_slew_deg_s:
    - 7.1395
    - 7.2672
    - 7.3003
    - 7.0265
    - 7.4034
    - 7.4389
    - 7.2362
    - 7.2556
    - 7.2976
    - 7.3953
- guidance:
    tf: 12.41
    lookahead: 14.0
  controller:
    tc: 8.273
    sigma: 6.826
  tuning:
    f1_depth_aae_cm: 4.4936
    f2_slew_deg_s: 8.6705
    violation: 0.0
  evaluation:
    depth_aae_cm: 4.3541
    depth_aae_cm_std: 0.17919
    depth_sde_cm: 4.9701
    depth_sde_cm_std: 0.24215
    depth_mae_cm: 11.055
    depth_mae_cm_std: 1.0586
    pitch_aae_deg: 3.3147
    pitch_aae_deg_std: 0.084479
    elevator_iaci_deg_s: 438.29
    elevator_iaci_deg_s_std: 3.2508
    elevator_sdci_deg: 5.5966
    elevator_sdci_deg_std: 0.11286
    slew_deg_s: 8.22
    slew_deg_s_std: 0.14718
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 4.3713
    - 4.4057
    - 4.2262
    - 4.4057
    - 3.9975
    - 4.7103
    - 4.2947
    - 4.2899
    - 4.2997
    - 4.5396
    seeds_slew_deg_s:
    - 8.1534
    - 8.2427
    - 8.3325
    - 7.9068
    - 8.2114
    - 8.4315
    - 8.1195
    - 8.3604
    - 8.1064
    - 8.3358
- guidance:
    tf: 10.97
    lookahead: 19.82
  controller:
    tc: 7.154
    sigma: 6.248
  tuning:
    f1_depth_aae_cm: 4.3336
    f2_slew_deg_s: 9.2518
    violation: 0.0
  evaluation:
    depth_aae_cm: 4.0397
    depth_aae_cm_std: 0.18093
    depth_sde_cm: 4.6857
    depth_sde_cm_std: 0.24788
    depth_mae_cm: 11.258
    depth_mae_cm_std: 1.1294
    pitch_aae_deg: 2.892
    pitch_aae_deg_std: 0.097046
    elevator_iaci_deg_s: 434.36
    elevator_iaci_deg_s_std: 5.5408
    elevator_sdci_deg: 5.5628
    elevator_sdci_deg_std: 0.05291
    slew_deg_s: 8.8275
    slew_deg_s_std: 0.10001
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 4.1623
    - 4.0708
    - 3.799
    - 4.3088
    - 4.1527
    - 3.9915
    - 4.1749
    - 4.0812
    - 3.9959
    - 3.6602
    seeds_slew_deg_s:
    - 8.7804
    - 8.9901
    - 8.8359
    - 8.7793
    - 8.6858
    - 8.9055
    - 8.8038
    - 8.9882
    - 8.8044
    - 8.7015
- guidance:
    tf: 14.82
    lookahead: 19.94
  controller:
    tc: 6.86
    sigma: 5.864
  tuning:
    f1_depth_aae_cm: 4.0339
    f2_slew_deg_s: 9.3331
    violation: 0.0
  evaluation:
    depth_aae_cm: 3.8226
    depth_aae_cm_std: 0.2915
    depth_sde_cm: 4.1115
    depth_sde_cm_std: 0.25057
    depth_mae_cm: 11.009
    depth_mae_cm_std: 1.4407
    pitch_aae_deg: 2.1103
    pitch_aae_deg_std: 0.069474
    elevator_iaci_deg_s: 421.01
    elevator_iaci_deg_s_std: 4.9877
    elevator_sdci_deg: 5.1753
    elevator_sdci_deg_std: 0.13275
    slew_deg_s: 8.9755
    slew_deg_s_std: 0.11685
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 4.0283
    - 3.7377
    - 3.3723
    - 4.112
    - 3.9893
    - 3.8021
    - 3.9951
    - 4.1341
    - 3.2238
    - 3.8314
    seeds_slew_deg_s:
    - 9.0074
    - 9.1671
    - 8.8256
    - 8.9744
    - 9.1731
    - 9.0235
    - 8.8603
    - 8.9351
    - 8.8357
    - 8.9525
- guidance:
    tf: 12.56
    lookahead: 19.86
  controller:
    tc: 6.117
    sigma: 5.667
  tuning:
    f1_depth_aae_cm: 3.895
    f2_slew_deg_s: 10.097
    violation: 0.0
  evaluation:
    depth_aae_cm: 3.527
    depth_aae_cm_std: 0.2662
    depth_sde_cm: 3.9902
    depth_sde_cm_std: 0.30614
    depth_mae_cm: 9.862
    depth_mae_cm_std: 1.1872
    pitch_aae_deg: 2.1785
    pitch_aae_deg_std: 0.06347
    elevator_iaci_deg_s: 430.41
    elevator_iaci_deg_s_std: 5.6955
    elevator_sdci_deg: 5.359
    elevator_sdci_deg_std: 0.14865
    slew_deg_s: 9.7317
    slew_deg_s_std: 0.21083
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 3.774
    - 3.5613
    - 3.0577
    - 3.8032
    - 3.5754
    - 3.5324
    - 3.0816
    - 3.3492
    - 3.7978
    - 3.7375
    seeds_slew_deg_s:
    - 9.6907
    - 9.9818
    - 9.4084
    - 9.5106
    - 9.9856
    - 10.053
    - 9.5705
    - 9.8499
    - 9.6294
    - 9.6373
- guidance:
    tf: 12.41
    lookahead: 12.0
  controller:
    tc: 8.273
    sigma: 9.002
  tuning:
    f1_depth_aae_cm: 3.8503
    f2_slew_deg_s: 10.242
    violation: 0.0
  evaluation:
    depth_aae_cm: 3.2997
    depth_aae_cm_std: 0.30986
    depth_sde_cm: 3.866
    depth_sde_cm_std: 0.44094
    depth_mae_cm: 9.3618
    depth_mae_cm_std: 1.9476
    pitch_aae_deg: 4.0726
    pitch_aae_deg_std: 0.15807
    elevator_iaci_deg_s: 448.16
    elevator_iaci_deg_s_std: 8.6804
    elevator_sdci_deg: 5.9512
    elevator_sdci_deg_std: 0.1814
    slew_deg_s: 9.6882
    slew_deg_s_std: 0.14042
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 3.5175
    - 3.4222
    - 3.1284
    - 4.0623
    - 3.1221
    - 3.0888
    - 3.0349
    - 3.1494
    - 3.47
    - 3.0014
    seeds_slew_deg_s:
    - 9.849
    - 9.5473
    - 9.485
    - 9.7852
    - 9.4413
    - 9.8512
    - 9.7065
    - 9.7837
    - 9.7496
    - 9.6835
- guidance:
    tf: 8.55
    lookahead: 19.95
  controller:
    tc: 4.703
    sigma: 5.047
  tuning:
    f1_depth_aae_cm: 3.3466
    f2_slew_deg_s: 11.662
    violation: 0.0
  evaluation:
    depth_aae_cm: 3.3495
    depth_aae_cm_std: 0.29065
    depth_sde_cm: 3.9562
    depth_sde_cm_std: 0.4233
    depth_mae_cm: 10.25
    depth_mae_cm_std: 1.6228
    pitch_aae_deg: 2.5901
    pitch_aae_deg_std: 0.149
    elevator_iaci_deg_s: 450.03
    elevator_iaci_deg_s_std: 8.2316
    elevator_sdci_deg: 5.9018
    elevator_sdci_deg_std: 0.18716
    slew_deg_s: 11.186
    slew_deg_s_std: 0.26857
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 3.6252
    - 3.4614
    - 2.9751
    - 3.8054
    - 3.1099
    - 3.3677
    - 2.9359
    - 3.2541
    - 3.7412
    - 3.2196
    seeds_slew_deg_s:
    - 11.014
    - 11.702
    - 10.823
    - 10.851
    - 11.265
    - 11.414
    - 11.421
    - 11.315
    - 10.998
    - 11.06
- guidance:
    tf: 8.303
    lookahead: 19.82
  controller:
    tc: 6.152
    sigma: 8.494
  tuning:
    f1_depth_aae_cm: 3.1909
    f2_slew_deg_s: 12.59
    violation: 0.0
  evaluation:
    depth_aae_cm: 3.1601
    depth_aae_cm_std: 0.28859
    depth_sde_cm: 3.7932
    depth_sde_cm_std: 0.44618
    depth_mae_cm: 9.732
    depth_mae_cm_std: 1.8704
    pitch_aae_deg: 4.3919
    pitch_aae_deg_std: 0.14114
    elevator_iaci_deg_s: 475.55
    elevator_iaci_deg_s_std: 8.586
    elevator_sdci_deg: 6.5612
    elevator_sdci_deg_std: 0.15468
    slew_deg_s: 11.456
    slew_deg_s_std: 0.17874
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 3.4549
    - 2.7158
    - 3.0538
    - 3.4645
    - 3.1786
    - 2.9061
    - 3.528
    - 2.8423
    - 2.9701
    - 3.4875
    seeds_slew_deg_s:
    - 11.515
    - 11.757
    - 11.491
    - 11.278
    - 11.264
    - 11.366
    - 11.506
    - 11.153
    - 11.656
    - 11.572
- guidance:
    tf: 8.106
    lookahead: 19.82
  controller:
    tc: 6.057
    sigma: 9.676
  tuning:
    f1_depth_aae_cm: 3.1342
    f2_slew_deg_s: 13.141
    violation: 0.0
  evaluation:
    depth_aae_cm: 3.2335
    depth_aae_cm_std: 0.28917
    depth_sde_cm: 4.0243
    depth_sde_cm_std: 0.37287
    depth_mae_cm: 11.55
    depth_mae_cm_std: 1.7269
    pitch_aae_deg: 4.7921
    pitch_aae_deg_std: 0.24054
    elevator_iaci_deg_s: 492.59
    elevator_iaci_deg_s_std: 8.6915
    elevator_sdci_deg: 6.801
    elevator_sdci_deg_std: 0.17161
    slew_deg_s: 12.394
    slew_deg_s_std: 0.26125
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 3.7166
    - 2.8042
    - 3.5841
    - 3.3963
    - 3.1783
    - 3.0948
    - 3.2259
    - 2.7625
    - 3.1874
    - 3.3846
    seeds_slew_deg_s:
    - 12.32
    - 12.684
    - 12.074
    - 12.323
    - 12.396
    - 12.839
    - 12.425
    - 12.056
    - 12.703
    - 12.117
- guidance:
    tf: 8.516
    lookahead: 15.41
  controller:
    tc: 3.049
    sigma: 2.555
  tuning:
    f1_depth_aae_cm: 3.0101
    f2_slew_deg_s: 14.65
    violation: 0.0
  evaluation:
    depth_aae_cm: 3.0716
    depth_aae_cm_std: 0.21861
    depth_sde_cm: 3.599
    depth_sde_cm_std: 0.3429
    depth_mae_cm: 9.5337
    depth_mae_cm_std: 1.3209
    pitch_aae_deg: 1.5732
    pitch_aae_deg_std: 0.12154
    elevator_iaci_deg_s: 430.59
    elevator_iaci_deg_s_std: 5.3956
    elevator_sdci_deg: 5.0841
    elevator_sdci_deg_std: 0.1764
    slew_deg_s: 14.401
    slew_deg_s_std: 0.4817
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 3.2487
    - 2.9068
    - 2.9578
    - 3.5455
    - 3.045
    - 2.7963
    - 3.1025
    - 3.2459
    - 2.7997
    - 3.0676
    seeds_slew_deg_s:
    - 13.996
    - 15.343
    - 14.28
    - 14.064
    - 14.584
    - 14.721
    - 14.549
    - 14.55
    - 13.425
    - 14.496
- guidance:
    tf: 8.516
    lookahead: 15.45
  controller:
    tc: 3.049
    sigma: 2.963
  tuning:
    f1_depth_aae_cm: 2.9141
    f2_slew_deg_s: 14.789
    violation: 0.0
  evaluation:
    depth_aae_cm: 2.9748
    depth_aae_cm_std: 0.2102
    depth_sde_cm: 3.5832
    depth_sde_cm_std: 0.35708
    depth_mae_cm: 10.305
    depth_mae_cm_std: 1.6315
    pitch_aae_deg: 1.5816
    pitch_aae_deg_std: 0.077191
    elevator_iaci_deg_s: 437.87
    elevator_iaci_deg_s_std: 6.094
    elevator_sdci_deg: 5.3249
    elevator_sdci_deg_std: 0.21283
    slew_deg_s: 14.517
    slew_deg_s_std: 0.48802
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 2.7994
    - 2.6401
    - 3.1732
    - 3.1996
    - 3.0716
    - 3.0331
    - 3.0933
    - 2.8336
    - 3.2362
    - 2.6681
    seeds_slew_deg_s:
    - 14.454
    - 15.622
    - 14.321
    - 14.085
    - 14.554
    - 14.406
    - 14.765
    - 14.769
    - 13.628
    - 14.571
- guidance:
    tf: 8.125
    lookahead: 13.91
  controller:
    tc: 2.928
    sigma: 0.2791
  tuning:
    f1_depth_aae_cm: 2.8601
    f2_slew_deg_s: 14.837
    violation: 0.0
  evaluation:
    depth_aae_cm: 2.2361
    depth_aae_cm_std: 0.30284
    depth_sde_cm: 2.6073
    depth_sde_cm_std: 0.42795
    depth_mae_cm: 7.0023
    depth_mae_cm_std: 1.6099
    pitch_aae_deg: 0.89968
    pitch_aae_deg_std: 0.15985
    elevator_iaci_deg_s: 403.9
    elevator_iaci_deg_s_std: 1.8087
    elevator_sdci_deg: 2.6911
    elevator_sdci_deg_std: 0.099065
    slew_deg_s: 14.923
    slew_deg_s_std: 0.54514
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 2.416
    - 1.932
    - 2.3448
    - 2.8297
    - 1.8821
    - 1.7501
    - 2.3448
    - 2.1106
    - 2.3658
    - 2.3848
    seeds_slew_deg_s:
    - 14.87
    - 16.237
    - 14.588
    - 14.655
    - 14.972
    - 15.239
    - 15.133
    - 14.965
    - 14.058
    - 14.519
- guidance:
    tf: 5.744
    lookahead: 13.34
  controller:
    tc: 2.825
    sigma: 0.00145
  tuning:
    f1_depth_aae_cm: 2.6978
    f2_slew_deg_s: 15.679
    violation: 0.0
  evaluation:
    depth_aae_cm: 2.2526
    depth_aae_cm_std: 0.32083
    depth_sde_cm: 2.88
    depth_sde_cm_std: 0.30733
    depth_mae_cm: 8.6771
    depth_mae_cm_std: 1.0448
    pitch_aae_deg: 4.352
    pitch_aae_deg_std: 0.028848
    elevator_iaci_deg_s: 404.76
    elevator_iaci_deg_s_std: 1.9426
    elevator_sdci_deg: 2.807
    elevator_sdci_deg_std: 0.10731
    slew_deg_s: 15.748
    slew_deg_s_std: 0.60691
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.916
    - 2.1707
    - 2.2995
    - 2.7812
    - 1.7426
    - 1.9294
    - 2.5864
    - 2.1185
    - 2.5917
    - 2.3898
    seeds_slew_deg_s:
    - 15.689
    - 17.256
    - 15.41
    - 15.436
    - 15.631
    - 16.129
    - 15.962
    - 15.75
    - 14.817
    - 15.397
- guidance:
    tf: 6.297
    lookahead: 5.017
  controller:
    tc: 2.724
    sigma: 0.02516
  tuning:
    f1_depth_aae_cm: 2.4753
    f2_slew_deg_s: 16.21
    violation: 0.0
  evaluation:
    depth_aae_cm: 2.0516
    depth_aae_cm_std: 0.18759
    depth_sde_cm: 2.6615
    depth_sde_cm_std: 0.17957
    depth_mae_cm: 8.1478
    depth_mae_cm_std: 0.91838
    pitch_aae_deg: 2.4057
    pitch_aae_deg_std: 0.02755
    elevator_iaci_deg_s: 405.96
    elevator_iaci_deg_s_std: 1.8283
    elevator_sdci_deg: 3.0119
    elevator_sdci_deg_std: 0.098483
    slew_deg_s: 16.435
    slew_deg_s_std: 0.65839
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 2.1005
    - 1.8522
    - 2.233
    - 2.043
    - 1.6794
    - 2.2462
    - 1.8444
    - 2.2066
    - 2.078
    - 2.2325
    seeds_slew_deg_s:
    - 16.396
    - 18.128
    - 16.045
    - 16.149
    - 16.282
    - 16.765
    - 16.602
    - 16.418
    - 15.451
    - 16.116
- guidance:
    tf: 5.849
    lookahead: 13.98
  controller:
    tc: 2.705
    sigma: 0.002055
  tuning:
    f1_depth_aae_cm: 2.3475
    f2_slew_deg_s: 16.356
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.7988
    depth_aae_cm_std: 0.2289
    depth_sde_cm: 2.4643
    depth_sde_cm_std: 0.22429
    depth_mae_cm: 7.8459
    depth_mae_cm_std: 0.97385
    pitch_aae_deg: 3.9119
    pitch_aae_deg_std: 0.034983
    elevator_iaci_deg_s: 404.86
    elevator_iaci_deg_s_std: 1.6307
    elevator_sdci_deg: 2.856
    elevator_sdci_deg_std: 0.10731
    slew_deg_s: 16.44
    slew_deg_s_std: 0.63626
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.6562
    - 1.4986
    - 1.8302
    - 2.2104
    - 1.4882
    - 1.681
    - 2.149
    - 1.8158
    - 1.8922
    - 1.766
    seeds_slew_deg_s:
    - 16.34
    - 17.996
    - 16.083
    - 16.022
    - 16.42
    - 16.807
    - 16.752
    - 16.441
    - 15.466
    - 16.075
- guidance:
    tf: 6.822
    lookahead: 9.29
  controller:
    tc: 2.599
    sigma: 0.1825
  tuning:
    f1_depth_aae_cm: 1.8587
    f2_slew_deg_s: 16.88
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.6419
    depth_aae_cm_std: 0.15637
    depth_sde_cm: 1.9533
    depth_sde_cm_std: 0.17724
    depth_mae_cm: 5.2011
    depth_mae_cm_std: 0.82591
    pitch_aae_deg: 0.84996
    pitch_aae_deg_std: 0.065511
    elevator_iaci_deg_s: 405.84
    elevator_iaci_deg_s_std: 1.8233
    elevator_sdci_deg: 3.0151
    elevator_sdci_deg_std: 0.095405
    slew_deg_s: 17.001
    slew_deg_s_std: 0.65189
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.7377
    - 1.4555
    - 1.5626
    - 1.6305
    - 1.334
    - 1.7119
    - 1.574
    - 1.7229
    - 1.866
    - 1.8236
    seeds_slew_deg_s:
    - 16.876
    - 18.695
    - 16.653
    - 16.573
    - 17.039
    - 17.333
    - 17.097
    - 17.001
    - 16.097
    - 16.65
- guidance:
    tf: 6.685
    lookahead: 14.69
  controller:
    tc: 2.447
    sigma: 0.2394
  tuning:
    f1_depth_aae_cm: 1.5212
    f2_slew_deg_s: 17.939
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.3959
    depth_aae_cm_std: 0.1539
    depth_sde_cm: 1.6461
    depth_sde_cm_std: 0.1588
    depth_mae_cm: 4.7504
    depth_mae_cm_std: 0.7346
    pitch_aae_deg: 0.67179
    pitch_aae_deg_std: 0.038537
    elevator_iaci_deg_s: 406.12
    elevator_iaci_deg_s_std: 2.3355
    elevator_sdci_deg: 3.163
    elevator_sdci_deg_std: 0.11759
    slew_deg_s: 18.032
    slew_deg_s_std: 0.68706
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.3378
    - 1.4107
    - 1.2087
    - 1.5081
    - 1.224
    - 1.3225
    - 1.273
    - 1.4109
    - 1.7418
    - 1.5213
    seeds_slew_deg_s:
    - 17.85
    - 19.821
    - 17.71
    - 17.507
    - 18.173
    - 18.372
    - 18.129
    - 17.991
    - 17.135
    - 17.635
- guidance:
    tf: 6.369
    lookahead: 19.98
  controller:
    tc: 2.218
    sigma: 0.1249
  tuning:
    f1_depth_aae_cm: 1.4716
    f2_slew_deg_s: 19.919
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.1358
    depth_aae_cm_std: 0.11051
    depth_sde_cm: 1.3605
    depth_sde_cm_std: 0.13757
    depth_mae_cm: 4.0764
    depth_mae_cm_std: 0.55452
    pitch_aae_deg: 0.66771
    pitch_aae_deg_std: 0.051723
    elevator_iaci_deg_s: 408.71
    elevator_iaci_deg_s_std: 2.9763
    elevator_sdci_deg: 3.4574
    elevator_sdci_deg_std: 0.14018
    slew_deg_s: 20.009
    slew_deg_s_std: 0.72277
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.0784
    - 1.0644
    - 0.92219
    - 1.346
    - 1.1497
    - 1.113
    - 1.1422
    - 1.1189
    - 1.2871
    - 1.136
    seeds_slew_deg_s:
    - 19.762
    - 21.857
    - 19.735
    - 19.48
    - 20.269
    - 20.326
    - 20.135
    - 19.941
    - 18.992
    - 19.599
- guidance:
    tf: 6.725
    lookahead: 10.05
  controller:
    tc: 2.167
    sigma: 0.1465
  tuning:
    f1_depth_aae_cm: 1.394
    f2_slew_deg_s: 20.427
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.1064
    depth_aae_cm_std: 0.11604
    depth_sde_cm: 1.2872
    depth_sde_cm_std: 0.13638
    depth_mae_cm: 3.9214
    depth_mae_cm_std: 0.47752
    pitch_aae_deg: 0.62462
    pitch_aae_deg_std: 0.060662
    elevator_iaci_deg_s: 409.79
    elevator_iaci_deg_s_std: 3.0652
    elevator_sdci_deg: 3.5587
    elevator_sdci_deg_std: 0.1446
    slew_deg_s: 20.495
    slew_deg_s_std: 0.73968
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.0462
    - 1.0871
    - 0.8889
    - 1.3331
    - 1.1422
    - 1.0529
    - 1.0891
    - 1.0482
    - 1.2615
    - 1.1145
    seeds_slew_deg_s:
    - 20.25
    - 22.374
    - 20.211
    - 19.991
    - 20.723
    - 20.818
    - 20.686
    - 20.411
    - 19.417
    - 20.066
- guidance:
    tf: 6.905
    lookahead: 11.75
  controller:
    tc: 2.079
    sigma: 0.1637
  tuning:
    f1_depth_aae_cm: 1.2882
    f2_slew_deg_s: 21.269
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.1066
    depth_aae_cm_std: 0.13246
    depth_sde_cm: 1.285
    depth_sde_cm_std: 0.17148
    depth_mae_cm: 4.0564
    depth_mae_cm_std: 0.57998
    pitch_aae_deg: 0.5885
    pitch_aae_deg_std: 0.059815
    elevator_iaci_deg_s: 411.45
    elevator_iaci_deg_s_std: 3.368
    elevator_sdci_deg: 3.7155
    elevator_sdci_deg_std: 0.1516
    slew_deg_s: 21.318
    slew_deg_s_std: 0.74316
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.0523
    - 1.1361
    - 0.92591
    - 1.3466
    - 1.134
    - 1.0436
    - 1.0235
    - 0.96026
    - 1.3263
    - 1.1171
    seeds_slew_deg_s:
    - 21.009
    - 23.198
    - 21.037
    - 20.773
    - 21.598
    - 21.627
    - 21.54
    - 21.226
    - 20.261
    - 20.907
- guidance:
    tf: 6.806
    lookahead: 8.714
  controller:
    tc: 2.069
    sigma: 0.1387
  tuning:
    f1_depth_aae_cm: 1.2834
    f2_slew_deg_s: 21.44
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.0681
    depth_aae_cm_std: 0.12042
    depth_sde_cm: 1.2235
    depth_sde_cm_std: 0.15057
    depth_mae_cm: 3.8229
    depth_mae_cm_std: 0.59604
    pitch_aae_deg: 0.61977
    pitch_aae_deg_std: 0.059523
    elevator_iaci_deg_s: 411.85
    elevator_iaci_deg_s_std: 3.3099
    elevator_sdci_deg: 3.7487
    elevator_sdci_deg_std: 0.15206
    slew_deg_s: 21.477
    slew_deg_s_std: 0.75195
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.0184
    - 1.0914
    - 0.87839
    - 1.2912
    - 1.1217
    - 0.99924
    - 0.99401
    - 0.94968
    - 1.2354
    - 1.1012
    seeds_slew_deg_s:
    - 21.207
    - 23.37
    - 21.203
    - 20.984
    - 21.702
    - 21.79
    - 21.745
    - 21.371
    - 20.354
    - 21.044
- guidance:
    tf: 5.788
    lookahead: 4.831
  controller:
    tc: 2.044
    sigma: 0.0221
  tuning:
    f1_depth_aae_cm: 1.2538
    f2_slew_deg_s: 22.076
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.0261
    depth_aae_cm_std: 0.14025
    depth_sde_cm: 1.3211
    depth_sde_cm_std: 0.15633
    depth_mae_cm: 3.9975
    depth_mae_cm_std: 0.87212
    pitch_aae_deg: 1.2374
    pitch_aae_deg_std: 0.025298
    elevator_iaci_deg_s: 414.48
    elevator_iaci_deg_s_std: 3.594
    elevator_sdci_deg: 3.955
    elevator_sdci_deg_std: 0.1556
    slew_deg_s: 22.039
    slew_deg_s_std: 0.82953
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.0395
    - 0.81353
    - 0.92466
    - 1.346
    - 1.1762
    - 1.0231
    - 0.96912
    - 0.91495
    - 1.01
    - 1.0443
    seeds_slew_deg_s:
    - 21.934
    - 24.088
    - 21.727
    - 21.848
    - 21.903
    - 22.349
    - 22.474
    - 21.96
    - 20.676
    - 21.429
- guidance:
    tf: 6.725
    lookahead: 10.05
  controller:
    tc: 1.999
    sigma: 0.1465
  tuning:
    f1_depth_aae_cm: 1.1985
    f2_slew_deg_s: 22.191
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.0524
    depth_aae_cm_std: 0.12002
    depth_sde_cm: 1.2204
    depth_sde_cm_std: 0.1522
    depth_mae_cm: 3.9782
    depth_mae_cm_std: 0.62532
    pitch_aae_deg: 0.60933
    pitch_aae_deg_std: 0.067791
    elevator_iaci_deg_s: 413.64
    elevator_iaci_deg_s_std: 3.5977
    elevator_sdci_deg: 3.8904
    elevator_sdci_deg_std: 0.15635
    slew_deg_s: 22.186
    slew_deg_s_std: 0.74681
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.0033
    - 1.0911
    - 0.89872
    - 1.2588
    - 1.1319
    - 1.0071
    - 0.9429
    - 0.90566
    - 1.2314
    - 1.0534
    seeds_slew_deg_s:
    - 21.88
    - 24.075
    - 21.93
    - 21.69
    - 22.423
    - 22.483
    - 22.442
    - 22.082
    - 21.087
    - 21.766
- guidance:
    tf: 5.788
    lookahead: 10.2
  controller:
    tc: 1.948
    sigma: 0.0221
  tuning:
    f1_depth_aae_cm: 1.1749
    f2_slew_deg_s: 22.997
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.88919
    depth_aae_cm_std: 0.092404
    depth_sde_cm: 1.1538
    depth_sde_cm_std: 0.11898
    depth_mae_cm: 3.5551
    depth_mae_cm_std: 0.68607
    pitch_aae_deg: 1.1288
    pitch_aae_deg_std: 0.028464
    elevator_iaci_deg_s: 415.27
    elevator_iaci_deg_s_std: 3.5619
    elevator_sdci_deg: 4.0211
    elevator_sdci_deg_std: 0.15748
    slew_deg_s: 22.903
    slew_deg_s_std: 0.75011
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.80759
    - 0.74549
    - 0.75462
    - 1.0256
    - 0.98098
    - 0.92914
    - 0.98067
    - 0.84478
    - 0.91141
    - 0.91162
    seeds_slew_deg_s:
    - 22.666
    - 24.789
    - 22.685
    - 22.518
    - 23.019
    - 23.19
    - 23.194
    - 22.784
    - 21.698
    - 22.486
- guidance:
    tf: 5.199
    lookahead: 9.453
  controller:
    tc: 1.952
    sigma: 0.01474
  tuning:
    f1_depth_aae_cm: 1.1002
    f2_slew_deg_s: 23.024
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.92361
    depth_aae_cm_std: 0.11051
    depth_sde_cm: 1.2042
    depth_sde_cm_std: 0.12654
    depth_mae_cm: 3.7538
    depth_mae_cm_std: 0.79287
    pitch_aae_deg: 1.2716
    pitch_aae_deg_std: 0.028344
    elevator_iaci_deg_s: 416.16
    elevator_iaci_deg_s_std: 3.4832
    elevator_sdci_deg: 4.076
    elevator_sdci_deg_std: 0.15515
    slew_deg_s: 22.961
    slew_deg_s_std: 0.7709
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.91828
    - 0.78827
    - 0.7752
    - 1.1443
    - 1.0744
    - 0.93023
    - 0.94011
    - 0.83888
    - 0.87726
    - 0.94917
    seeds_slew_deg_s:
    - 22.791
    - 24.844
    - 22.748
    - 22.671
    - 22.943
    - 23.262
    - 23.38
    - 22.843
    - 21.648
    - 22.478
- guidance:
    tf: 5.199
    lookahead: 9.453
  controller:
    tc: 1.938
    sigma: 0.01413
  tuning:
    f1_depth_aae_cm: 1.0919
    f2_slew_deg_s: 23.191
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.92015
    depth_aae_cm_std: 0.10887
    depth_sde_cm: 1.198
    depth_sde_cm_std: 0.12462
    depth_mae_cm: 3.7202
    depth_mae_cm_std: 0.7869
    pitch_aae_deg: 1.2652
    pitch_aae_deg_std: 0.027925
    elevator_iaci_deg_s: 416.57
    elevator_iaci_deg_s_std: 3.5275
    elevator_sdci_deg: 4.1069
    elevator_sdci_deg_std: 0.15499
    slew_deg_s: 23.113
    slew_deg_s_std: 0.76691
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.91665
    - 0.79115
    - 0.77017
    - 1.1287
    - 1.0786
    - 0.92312
    - 0.93772
    - 0.8339
    - 0.87307
    - 0.9484
    seeds_slew_deg_s:
    - 22.951
    - 24.993
    - 22.893
    - 22.842
    - 23.071
    - 23.408
    - 23.53
    - 22.993
    - 21.809
    - 22.644
- guidance:
    tf: 6.739
    lookahead: 8.338
  controller:
    tc: 1.882
    sigma: 0.1825
  tuning:
    f1_depth_aae_cm: 1.0622
    f2_slew_deg_s: 23.634
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.0815
    depth_aae_cm_std: 0.12895
    depth_sde_cm: 1.2785
    depth_sde_cm_std: 0.14053
    depth_mae_cm: 4.3805
    depth_mae_cm_std: 0.80127
    pitch_aae_deg: 0.63721
    pitch_aae_deg_std: 0.087745
    elevator_iaci_deg_s: 417.81
    elevator_iaci_deg_s_std: 3.965
    elevator_sdci_deg: 4.1726
    elevator_sdci_deg_std: 0.15919
    slew_deg_s: 23.461
    slew_deg_s_std: 0.73647
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.0664
    - 1.1547
    - 1.0104
    - 1.2592
    - 1.1972
    - 0.91631
    - 0.9569
    - 0.92169
    - 1.2845
    - 1.0479
    seeds_slew_deg_s:
    - 23.204
    - 25.362
    - 23.147
    - 23.026
    - 23.584
    - 23.72
    - 23.743
    - 23.337
    - 22.391
    - 23.096
- guidance:
    tf: 5.688
    lookahead: 15.15
  controller:
    tc: 1.808
    sigma: 0.151
  tuning:
    f1_depth_aae_cm: 1.0054
    f2_slew_deg_s: 24.746
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.98329
    depth_aae_cm_std: 0.088917
    depth_sde_cm: 1.2134
    depth_sde_cm_std: 0.087097
    depth_mae_cm: 4.1356
    depth_mae_cm_std: 0.74827
    pitch_aae_deg: 0.67006
    pitch_aae_deg_std: 0.090444
    elevator_iaci_deg_s: 421.23
    elevator_iaci_deg_s_std: 4.2036
    elevator_sdci_deg: 4.37
    elevator_sdci_deg_std: 0.15656
    slew_deg_s: 24.378
    slew_deg_s_std: 0.72564
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.96449
    - 1.0146
    - 0.90998
    - 1.0957
    - 1.1211
    - 0.90151
    - 0.93531
    - 0.84514
    - 1.0918
    - 0.95338
    seeds_slew_deg_s:
    - 24.201
    - 26.252
    - 24.044
    - 23.988
    - 24.368
    - 24.642
    - 24.719
    - 24.215
    - 23.315
    - 24.038
- guidance:
    tf: 5.499
    lookahead: 8.682
  controller:
    tc: 1.703
    sigma: 0.002251
  tuning:
    f1_depth_aae_cm: 0.97542
    f2_slew_deg_s: 26.416
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.88628
    depth_aae_cm_std: 0.075724
    depth_sde_cm: 1.1617
    depth_sde_cm_std: 0.11703
    depth_mae_cm: 3.5594
    depth_mae_cm_std: 0.73078
    pitch_aae_deg: 1.4468
    pitch_aae_deg_std: 0.046924
    elevator_iaci_deg_s: 427.02
    elevator_iaci_deg_s_std: 4.6463
    elevator_sdci_deg: 4.6701
    elevator_sdci_deg_std: 0.1547
    slew_deg_s: 25.814
    slew_deg_s_std: 0.72844
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.86273
    - 0.87017
    - 0.83096
    - 0.91075
    - 1.0386
    - 0.87803
    - 0.97761
    - 0.75906
    - 0.82071
    - 0.91421
    seeds_slew_deg_s:
    - 25.902
    - 27.745
    - 25.471
    - 25.656
    - 25.418
    - 26.043
    - 25.999
    - 25.62
    - 24.794
    - 25.491
- guidance:
    tf: 5.598
    lookahead: 9.297
  controller:
    tc: 1.612
    sigma: 0.002304
  tuning:
    f1_depth_aae_cm: 0.96622
    f2_slew_deg_s: 27.846
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.91439
    depth_aae_cm_std: 0.08469
    depth_sde_cm: 1.2056
    depth_sde_cm_std: 0.1353
    depth_mae_cm: 3.8809
    depth_mae_cm_std: 0.98901
    pitch_aae_deg: 1.2642
    pitch_aae_deg_std: 0.055137
    elevator_iaci_deg_s: 433.1
    elevator_iaci_deg_s_std: 4.9845
    elevator_sdci_deg: 4.9223
    elevator_sdci_deg_std: 0.15104
    slew_deg_s: 26.896
    slew_deg_s_std: 0.68421
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.85462
    - 0.95756
    - 0.91694
    - 0.9314
    - 1.0387
    - 0.89482
    - 1.0382
    - 0.7432
    - 0.84129
    - 0.92708
    seeds_slew_deg_s:
    - 27.014
    - 28.741
    - 26.714
    - 26.783
    - 26.417
    - 27.086
    - 26.923
    - 26.717
    - 25.995
    - 26.568
- guidance:
    tf: 5.577
    lookahead: 8.64
  controller:
    tc: 1.571
    sigma: 0.002304
  tuning:
    f1_depth_aae_cm: 0.96273
    f2_slew_deg_s: 28.504
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.93735
    depth_aae_cm_std: 0.098409
    depth_sde_cm: 1.2409
    depth_sde_cm_std: 0.15477
    depth_mae_cm: 4.055
    depth_mae_cm_std: 1.1222
    pitch_aae_deg: 1.1869
    pitch_aae_deg_std: 0.06043
    elevator_iaci_deg_s: 436.79
    elevator_iaci_deg_s_std: 5.3512
    elevator_sdci_deg: 5.0611
    elevator_sdci_deg_std: 0.15242
    slew_deg_s: 27.409
    slew_deg_s_std: 0.68542
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.8728
    - 1.0024
    - 0.95502
    - 0.94016
    - 1.0674
    - 0.89237
    - 1.0862
    - 0.73672
    - 0.85866
    - 0.96174
    seeds_slew_deg_s:
    - 27.592
    - 29.227
    - 27.347
    - 27.355
    - 26.846
    - 27.603
    - 27.362
    - 27.229
    - 26.507
    - 27.022
paper:
  tuning:
    f1_depth_aae_cm: 37.892
    f2_slew_deg_s: 4.8822
    violation: 10.862
  evaluation:
    depth_aae_cm: 34.658
    depth_aae_cm_std: 0.11887
    depth_sde_cm: 42.58
    depth_sde_cm_std: 0.18186
    depth_mae_cm: 95.921
    depth_mae_cm_std: 1.1074
    pitch_aae_deg: 14.241
    pitch_aae_deg_std: 0.045645
    elevator_iaci_deg_s: 395.65
    elevator_iaci_deg_s_std: 0.32463
    elevator_sdci_deg: 2.3145
    elevator_sdci_deg_std: 0.011151
    slew_deg_s: 4.8906
    slew_deg_s_std: 0.17194
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 34.629
    - 34.877
    - 34.499
    - 34.666
    - 34.539
    - 34.704
    - 34.599
    - 34.589
    - 34.617
    - 34.86
    seeds_slew_deg_s:
    - 4.9367
    - 5.2584
    - 4.6889
    - 4.7575
    - 4.8215
    - 5.0641
    - 4.9208
    - 4.9787
    - 4.6662
    - 4.8133
restarts:
- seed: 0
  sims: 1600
  hypervolume: 14.803
  front:
  - - 713.54
    - 1.4209
  - - 701.31
    - 1.5062
  - - 665.16
    - 1.5255
  - - 661.04
    - 1.5373
  - - 14.007
    - 5.4965
  - - 10.976
    - 6.0508
  - - 7.2934
    - 6.5529
  - - 6.9813
    - 7.597
  - - 4.8736
    - 7.8805
  - - 4.702
    - 8.894
  - - 4.4819
    - 9.6987
  - - 3.774
    - 10.038
  - - 3.3275
    - 11.434
  - - 3.1508
    - 12.577
  - - 3.0965
    - 13.069
  - - 2.8797
    - 14.529
  - - 2.8005
    - 15.045
  - - 2.7625
    - 15.715
  - - 2.4756
    - 16.21
  - - 2.2016
    - 16.919
  - - 2.2008
    - 16.92
  - - 1.9319
    - 17.894
  - - 1.7746
    - 18.781
  - - 1.7124
    - 18.844
  - - 1.6407
    - 19.78
  - - 1.3957
    - 20.768
  - - 1.2985
    - 21.301
  - - 1.2535
    - 22.078
  - - 1.1749
    - 22.997
  - - 1.1351
    - 23.176
  - - 1.0546
    - 26.94
  - - 1.0257
    - 27.132
- seed: 1
  sims: 1600
  hypervolume: 16.947
  front:
  - - 162.79
    - 1.4287
  - - 160.48
    - 1.4311
  - - 151.41
    - 1.4356
  - - 144.8
    - 1.4545
  - - 140.29
    - 1.5404
  - - 130.85
    - 1.5933
  - - 130.08
    - 1.5935
  - - 106.52
    - 2.9427
  - - 95.031
    - 3.4993
  - - 77.901
    - 3.5047
  - - 14.138
    - 4.306
  - - 11.365
    - 5.3645
  - - 7.8369
    - 6.0857
  - - 5.9651
    - 7.197
  - - 4.8392
    - 7.6806
  - - 4.4892
    - 8.6817
  - - 4.2132
    - 9.4186
  - - 3.7667
    - 10.18
  - - 3.143
    - 14.228
  - - 2.8614
    - 14.835
  - - 2.6981
    - 15.678
  - - 2.3482
    - 16.354
  - - 1.8593
    - 16.877
  - - 1.5214
    - 17.938
  - - 1.3942
    - 20.426
  - - 1.2831
    - 21.445
  - - 1.1984
    - 22.193
  - - 1.0621
    - 23.636
  - - 1.0121
    - 24.817
  - - 0.97533
    - 26.411
  - - 0.96619
    - 27.854
  - - 0.96271
    - 28.503
- seed: 2
  sims: 1600
  hypervolume: 15.927
  front:
  - - 104.83
    - 2.4812
  - - 104.39
    - 2.4818
  - - 94.224
    - 2.4896
  - - 89.83
    - 2.5124
  - - 86.19
    - 3.1601
  - - 83.959
    - 3.194
  - - 81.49
    - 3.9425
  - - 77.016
    - 3.9473
  - - 73.92
    - 4.1928
  - - 68.229
    - 4.1993
  - - 15.423
    - 4.2738
  - - 12.976
    - 4.5998
  - - 11.704
    - 5.113
  - - 9.1135
    - 5.6326
  - - 7.9526
    - 6.0281
  - - 6.639
    - 6.8325
  - - 5.5023
    - 8.0303
  - - 4.3442
    - 9.2581
  - - 4.0749
    - 9.3113
  - - 3.8614
    - 10.982
  - - 3.5971
    - 12.234
  - - 3.1055
    - 14.077
  - - 2.9052
    - 15.458
  - - 2.8536
    - 16.395
  - - 2.6247
    - 17.166
  - - 1.9258
    - 19.065
  - - 1.4715
    - 19.92
  - - 1.2882
    - 21.268
  - - 1.0998
    - 23.022
  - - 1.0911
    - 23.191
  - - 1.0686
    - 24.627
  - - 1.0065
    - 24.746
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
    controller.tc:
    - 0.3
    - 30.0
    - log
    controller.sigma:
    - 0.001
    - 10.0
    - log
  hypervolume_reference:
  - 10.0
  - 10.0
  code_version:
    depthbench: 0.1.0
    git_commit: 91f746389826f9976e10261be84805fc2c84b9f1
    git_dirty: false
  date: '2026-12-17T17:09:51Z'
  wall_seconds: 213.78
  simulation_seconds: 226.33
