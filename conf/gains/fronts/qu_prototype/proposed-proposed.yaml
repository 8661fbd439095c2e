# Tracking-effort front, written by depthbench-tune --fronts (docs/tuning.md); do not edit by hand.
# points: the rounded front (tuning objectives f1, f2; evaluation means over seeds 0-9);
# gains=tuned selects from it (tuned_effort=<deg/s>).
plant: qu_prototype
guidance: proposed
controller: proposed
points:
- guidance:
    tf: 42.71
    lookahead: 3.171
  controller:
    tc: 30.0
    sigma: 0.001077
  tuning:
    f1_depth_aae_cm: 672.04
    f2_slew_deg_s: 0.77799
    violation: 0.0
  evaluation:
    depth_aae_cm: 538.33
    depth_aae_cm_std: 3.5349
    depth_sde_cm: 280.25
    depth_sde_cm_std: 1.1142
    depth_mae_cm: 1030.0
    depth_mae_cm_std: 5.6703
    pitch_aae_deg: 128.33
    pitch_aae_deg_std: 0.81298
    elevator_iaci_deg_s: 61.404
    elevator_iaci_deg_s_std: 0.15527
    elevator_sdci_deg: 0.30465
    elevator_sdci_deg_std: 0.00151
    slew_deg_s: 0.77644
    slew_deg_s_std: 0.0267
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 538.35
    - 534.19
    - 532.58
    - 537.85
    - 541.95
    - 538.24
    - 534.58
    - 540.23
    - 540.94
    - 544.41
    seeds_slew_deg_s:
    - 0.78147
    - 0.83512
    - 0.74608
    - 0.74489
    - 0.77123
    - 0.79466
    - 0.78957
    - 0.79157
    - 0.74966
    - 0.76014
- guidance:
    tf: 42.71
    lookahead: 2.21
  controller:
    tc: 29.98
    sigma: 0.001077
  tuning:
    f1_depth_aae_cm: 621.79
    f2_slew_deg_s: 0.78028
    violation: 0.0
  evaluation:
    depth_aae_cm: 482.91
    depth_aae_cm_std: 1.7255
    depth_sde_cm: 261.55
    depth_sde_cm_std: 0.45083
    depth_mae_cm: 933.69
    depth_mae_cm_std: 2.5507
    pitch_aae_deg: 137.35
    pitch_aae_deg_std: 0.45053
    elevator_iaci_deg_s: 59.467
    elevator_iaci_deg_s_std: 0.054751
    elevator_sdci_deg: 0.33068
    elevator_sdci_deg_std: 0.0014496
    slew_deg_s: 0.77847
    slew_deg_s_std: 0.026881
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 482.87
    - 481.3
    - 479.98
    - 482.33
    - 484.36
    - 482.78
    - 481.33
    - 483.92
    - 483.88
    - 486.32
    seeds_slew_deg_s:
    - 0.78407
    - 0.83727
    - 0.74577
    - 0.74822
    - 0.77175
    - 0.79745
    - 0.79186
    - 0.79331
    - 0.75165
    - 0.76332
- guidance:
    tf: 9.529
    lookahead: 12.13
  controller:
    tc: 29.9
    sigma: 0.3637
  tuning:
    f1_depth_aae_cm: 123.1
    f2_slew_deg_s: 0.78538
    violation: 0.0
  evaluation:
    depth_aae_cm: 76.729
    depth_aae_cm_std: 0.30955
    depth_sde_cm: 91.505
    depth_sde_cm_std: 0.30291
    depth_mae_cm: 201.35
    depth_mae_cm_std: 0.79707
    pitch_aae_deg: 31.306
    pitch_aae_deg_std: 0.061596
    elevator_iaci_deg_s: 38.543
    elevator_iaci_deg_s_std: 0.073588
    elevator_sdci_deg: 0.74736
    elevator_sdci_deg_std: 0.0012992
    slew_deg_s: 0.78217
    slew_deg_s_std: 0.027186
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 76.896
    - 76.291
    - 76.254
    - 76.774
    - 76.98
    - 76.675
    - 76.369
    - 76.848
    - 76.982
    - 77.217
    seeds_slew_deg_s:
    - 0.78678
    - 0.84012
    - 0.7492
    - 0.75303
    - 0.77275
    - 0.80765
    - 0.7954
    - 0.79533
    - 0.75483
    - 0.76665
- guidance:
    tf: 9.529
    lookahead: 10.25
  controller:
    tc: 29.9
    sigma: 0.3637
  tuning:
    f1_depth_aae_cm: 119.58
    f2_slew_deg_s: 0.78645
    violation: 0.0
  evaluation:
    depth_aae_cm: 74.848
    depth_aae_cm_std: 0.19819
    depth_sde_cm: 89.488
    depth_sde_cm_std: 0.22754
    depth_mae_cm: 198.4
    depth_mae_cm_std: 0.66064
    pitch_aae_deg: 31.056
    pitch_aae_deg_std: 0.057461
    elevator_iaci_deg_s: 38.788
    elevator_iaci_deg_s_std: 0.072487
    elevator_sdci_deg: 0.74686
    elevator_sdci_deg_std: 0.001072
    slew_deg_s: 0.78337
    slew_deg_s_std: 0.026965
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 75.012
    - 74.632
    - 74.561
    - 74.884
    - 74.989
    - 74.729
    - 74.568
    - 74.947
    - 75.028
    - 75.133
    seeds_slew_deg_s:
    - 0.78843
    - 0.84043
    - 0.75071
    - 0.75487
    - 0.77295
    - 0.80896
    - 0.79691
    - 0.79672
    - 0.75635
    - 0.76739
- guidance:
    tf: 9.529
    lookahead: 8.657
  controller:
    tc: 29.69
    sigma: 0.3904
  tuning:
    f1_depth_aae_cm: 111.89
    f2_slew_deg_s: 0.79325
    violation: 0.0
  evaluation:
    depth_aae_cm: 68.991
    depth_aae_cm_std: 0.086367
    depth_sde_cm: 83.64
    depth_sde_cm_std: 0.1164
    depth_mae_cm: 184.25
    depth_mae_cm_std: 0.44598
    pitch_aae_deg: 27.973
    pitch_aae_deg_std: 0.03702
    elevator_iaci_deg_s: 38.968
    elevator_iaci_deg_s_std: 0.082797
    elevator_sdci_deg: 0.73164
    elevator_sdci_deg_std: 0.0009663
    slew_deg_s: 0.7907
    slew_deg_s_std: 0.026842
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 69.077
    - 69.03
    - 68.864
    - 68.953
    - 68.994
    - 68.886
    - 68.879
    - 69.034
    - 69.067
    - 69.121
    seeds_slew_deg_s:
    - 0.79709
    - 0.84715
    - 0.7591
    - 0.76272
    - 0.77905
    - 0.81671
    - 0.80431
    - 0.80366
    - 0.76336
    - 0.77386
- guidance:
    tf: 5.727
    lookahead: 6.403
  controller:
    tc: 18.22
    sigma: 0.01283
  tuning:
    f1_depth_aae_cm: 70.991
    f2_slew_deg_s: 1.3091
    violation: 0.0
  evaluation:
    depth_aae_cm: 62.17
    depth_aae_cm_std: 0.13583
    depth_sde_cm: 62.872
    depth_sde_cm_std: 0.19524
    depth_mae_cm: 159.07
    depth_mae_cm_std: 0.28114
    pitch_aae_deg: 96.972
    pitch_aae_deg_std: 0.084995
    elevator_iaci_deg_s: 41.292
    elevator_iaci_deg_s_std: 0.15806
    elevator_sdci_deg: 0.7794
    elevator_sdci_deg_std: 0.0017078
    slew_deg_s: 1.3114
    slew_deg_s_std: 0.046339
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 62.214
    - 62.046
    - 61.891
    - 62.375
    - 62.289
    - 62.134
    - 62.125
    - 62.079
    - 62.257
    - 62.289
    seeds_slew_deg_s:
    - 1.33
    - 1.3968
    - 1.2607
    - 1.2577
    - 1.2888
    - 1.369
    - 1.3193
    - 1.3412
    - 1.2529
    - 1.2972
- guidance:
    tf: 5.72
    lookahead: 6.403
  controller:
    tc: 17.99
    sigma: 0.01283
  tuning:
    f1_depth_aae_cm: 69.61
    f2_slew_deg_s: 1.3258
    violation: 0.0
  evaluation:
    depth_aae_cm: 60.844
    depth_aae_cm_std: 0.13369
    depth_sde_cm: 61.699
    depth_sde_cm_std: 0.20131
    depth_mae_cm: 157.28
    depth_mae_cm_std: 0.3082
    pitch_aae_deg: 95.285
    pitch_aae_deg_std: 0.090536
    elevator_iaci_deg_s: 41.513
    elevator_iaci_deg_s_std: 0.18429
    elevator_sdci_deg: 0.7808
    elevator_sdci_deg_std: 0.0016476
    slew_deg_s: 1.3281
    slew_deg_s_std: 0.046621
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 60.907
    - 60.753
    - 60.588
    - 61.015
    - 60.926
    - 60.756
    - 60.795
    - 60.728
    - 60.955
    - 61.015
    seeds_slew_deg_s:
    - 1.3483
    - 1.414
    - 1.2746
    - 1.2742
    - 1.3057
    - 1.3875
    - 1.3339
    - 1.3557
    - 1.2717
    - 1.3157
- guidance:
    tf: 20.36
    lookahead: 5.18
  controller:
    tc: 14.03
    sigma: 0.1985
  tuning:
    f1_depth_aae_cm: 63.354
    f2_slew_deg_s: 1.6621
    violation: 0.0
  evaluation:
    depth_aae_cm: 63.046
    depth_aae_cm_std: 0.16622
    depth_sde_cm: 67.046
    depth_sde_cm_std: 0.27974
    depth_mae_cm: 169.18
    depth_mae_cm_std: 0.53258
    pitch_aae_deg: 16.358
    pitch_aae_deg_std: 0.026797
    elevator_iaci_deg_s: 41.769
    elevator_iaci_deg_s_std: 0.096488
    elevator_sdci_deg: 0.80188
    elevator_sdci_deg_std: 0.0031527
    slew_deg_s: 1.667
    slew_deg_s_std: 0.057137
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 63.129
    - 63.293
    - 63.358
    - 62.999
    - 62.801
    - 62.954
    - 63.088
    - 62.871
    - 62.989
    - 62.976
    seeds_slew_deg_s:
    - 1.6714
    - 1.7949
    - 1.5986
    - 1.6084
    - 1.6607
    - 1.7136
    - 1.683
    - 1.6977
    - 1.6054
    - 1.6363
- guidance:
    tf: 14.93
    lookahead: 18.8
  controller:
    tc: 16.71
    sigma: 5.67
  tuning:
    f1_depth_aae_cm: 13.975
    f2_slew_deg_s: 2.5351
    violation: 0.0
  evaluation:
    depth_aae_cm: 15.723
    depth_aae_cm_std: 0.12437
    depth_sde_cm: 17.247
    depth_sde_cm_std: 0.13409
    depth_mae_cm: 31.933
    depth_mae_cm_std: 1.2069
    pitch_aae_deg: 5.3405
    pitch_aae_deg_std: 0.028747
    elevator_iaci_deg_s: 153.74
    elevator_iaci_deg_s_std: 0.75874
    elevator_sdci_deg: 2.8844
    elevator_sdci_deg_std: 0.016556
    slew_deg_s: 2.6571
    slew_deg_s_std: 0.043006
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 15.658
    - 15.732
    - 15.874
    - 15.674
    - 15.619
    - 15.592
    - 15.891
    - 15.941
    - 15.595
    - 15.654
    seeds_slew_deg_s:
    - 2.6438
    - 2.7356
    - 2.693
    - 2.6036
    - 2.7077
    - 2.6253
    - 2.6248
    - 2.6829
    - 2.6484
    - 2.6056
- guidance:
    tf: 16.92
    lookahead: 13.31
  controller:
    tc: 9.113
    sigma: 4.004
  tuning:
    f1_depth_aae_cm: 9.42
    f2_slew_deg_s: 3.572
    violation: 0.0
  evaluation:
    depth_aae_cm: 10.233
    depth_aae_cm_std: 0.10902
    depth_sde_cm: 11.242
    depth_sde_cm_std: 0.12849
    depth_mae_cm: 22.484
    depth_mae_cm_std: 0.38965
    pitch_aae_deg: 4.0347
    pitch_aae_deg_std: 0.028848
    elevator_iaci_deg_s: 160.4
    elevator_iaci_deg_s_std: 1.4122
    elevator_sdci_deg: 3.0353
    elevator_sdci_deg_std: 0.020568
    slew_deg_s: 3.6763
    slew_deg_s_std: 0.077103
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 10.284
    - 10.367
    - 10.177
    - 10.147
    - 10.077
    - 10.104
    - 10.2
    - 10.21
    - 10.349
    - 10.411
    seeds_slew_deg_s:
    - 3.7115
    - 3.846
    - 3.6024
    - 3.607
    - 3.697
    - 3.6909
    - 3.7216
    - 3.6861
    - 3.5513
    - 3.6491
- guidance:
    tf: 17.72
    lookahead: 13.31
  controller:
    tc: 9.113
    sigma: 4.484
  tuning:
    f1_depth_aae_cm: 8.7155
    f2_slew_deg_s: 3.8356
    violation: 0.0
  evaluation:
    depth_aae_cm: 9.0264
    depth_aae_cm_std: 0.068518
    depth_sde_cm: 9.7711
    depth_sde_cm_std: 0.071262
    depth_mae_cm: 20.822
    depth_mae_cm_std: 0.22685
    pitch_aae_deg: 3.6417
    pitch_aae_deg_std: 0.037285
    elevator_iaci_deg_s: 165.24
    elevator_iaci_deg_s_std: 2.0088
    elevator_sdci_deg: 3.1379
    elevator_sdci_deg_std: 0.037101
    slew_deg_s: 3.9417
    slew_deg_s_std: 0.06286
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 8.9523
    - 8.9787
    - 8.9002
    - 9.0506
    - 9.1171
    - 9.0386
    - 9.0852
    - 9.118
    - 9.0436
    - 8.98
    seeds_slew_deg_s:
    - 3.925
    - 4.0525
    - 3.8427
    - 3.9586
    - 4.0272
    - 3.8916
    - 3.8919
    - 3.9725
    - 3.8874
    - 3.9677
- guidance:
    tf: 17.72
    lookahead: 12.63
  controller:
    tc: 10.18
    sigma: 6.215
  tuning:
    f1_depth_aae_cm: 7.5805
    f2_slew_deg_s: 4.4099
    violation: 0.0
  evaluation:
    depth_aae_cm: 7.6969
    depth_aae_cm_std: 0.070167
    depth_sde_cm: 8.2861
    depth_sde_cm_std: 0.097826
    depth_mae_cm: 18.616
    depth_mae_cm_std: 0.24528
    pitch_aae_deg: 3.3334
    pitch_aae_deg_std: 0.028171
    elevator_iaci_deg_s: 191.47
    elevator_iaci_deg_s_std: 1.6087
    elevator_sdci_deg: 3.6062
    elevator_sdci_deg_std: 0.027241
    slew_deg_s: 4.626
    slew_deg_s_std: 0.051025
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 7.7604
    - 7.5973
    - 7.7543
    - 7.614
    - 7.7827
    - 7.7096
    - 7.7376
    - 7.6163
    - 7.7672
    - 7.63
    seeds_slew_deg_s:
    - 4.5966
    - 4.699
    - 4.6054
    - 4.6289
    - 4.7158
    - 4.6305
    - 4.5535
    - 4.5916
    - 4.6681
    - 4.5702
- guidance:
    tf: 14.94
    lookahead: 10.27
  controller:
    tc: 8.401
    sigma: 5.491
  tuning:
    f1_depth_aae_cm: 7.472
    f2_slew_deg_s: 5.2979
    violation: 0.0
  evaluation:
    depth_aae_cm: 7.977
    depth_aae_cm_std: 0.09284
    depth_sde_cm: 8.7529
    depth_sde_cm_std: 0.11774
    depth_mae_cm: 18.419
    depth_mae_cm_std: 0.57734
    pitch_aae_deg: 3.5819
    pitch_aae_deg_std: 0.04811
    elevator_iaci_deg_s: 221.17
    elevator_iaci_deg_s_std: 2.305
    elevator_sdci_deg: 4.19
    elevator_sdci_deg_std: 0.039142
    slew_deg_s: 5.4633
    slew_deg_s_std: 0.066175
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 7.9968
    - 7.9372
    - 8.0731
    - 7.9903
    - 7.9892
    - 7.8617
    - 7.7917
    - 7.9701
    - 8.1338
    - 8.0258
    seeds_slew_deg_s:
    - 5.4329
    - 5.5699
    - 5.3972
    - 5.4706
    - 5.5295
    - 5.522
    - 5.3548
    - 5.4909
    - 5.3835
    - 5.4815
- guidance:
    tf: 14.93
    lookahead: 13.31
  controller:
    tc: 7.6
    sigma: 5.441
  tuning:
    f1_depth_aae_cm: 6.4344
    f2_slew_deg_s: 5.4562
    violation: 0.0
  evaluation:
    depth_aae_cm: 6.4893
    depth_aae_cm_std: 0.087001
    depth_sde_cm: 7.044
    depth_sde_cm_std: 0.11294
    depth_mae_cm: 16.349
    depth_mae_cm_std: 0.35217
    pitch_aae_deg: 3.0122
    pitch_aae_deg_std: 0.042383
    elevator_iaci_deg_s: 212.64
    elevator_iaci_deg_s_std: 2.1903
    elevator_sdci_deg: 4.0104
    elevator_sdci_deg_std: 0.04357
    slew_deg_s: 5.6956
    slew_deg_s_std: 0.08806
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 6.5125
    - 6.4301
    - 6.5689
    - 6.3571
    - 6.6068
    - 6.399
    - 6.4777
    - 6.6399
    - 6.4571
    - 6.4442
    seeds_slew_deg_s:
    - 5.726
    - 5.729
    - 5.6269
    - 5.6802
    - 5.8155
    - 5.6582
    - 5.6953
    - 5.6572
    - 5.5212
    - 5.8468
- guidance:
    tf: 9.23
    lookahead: 10.84
  controller:
    tc: 3.327
    sigma: 0.1915
  tuning:
    f1_depth_aae_cm: 5.2528
    f2_slew_deg_s: 7.1492
    violation: 0.0
  evaluation:
    depth_aae_cm: 5.3749
    depth_aae_cm_std: 0.20241
    depth_sde_cm: 6.3462
    depth_sde_cm_std: 0.3018
    depth_mae_cm: 14.909
    depth_mae_cm_std: 1.0021
    pitch_aae_deg: 2.0063
    pitch_aae_deg_std: 0.065318
    elevator_iaci_deg_s: 72.752
    elevator_iaci_deg_s_std: 2.1701
    elevator_sdci_deg: 1.5047
    elevator_sdci_deg_std: 0.042291
    slew_deg_s: 7.1912
    slew_deg_s_std: 0.26768
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 5.1939
    - 5.2156
    - 5.3417
    - 5.1816
    - 5.6984
    - 5.3323
    - 5.4321
    - 5.779
    - 5.3985
    - 5.1761
    seeds_slew_deg_s:
    - 7.1436
    - 7.8469
    - 6.9936
    - 7.0593
    - 7.2002
    - 7.3579
    - 7.2589
    - 7.2523
    - 6.7955
    - 7.0039
- guidance:
    tf: 9.41
    lookahead: 11.84
  controller:
    tc: 3.275
    sigma: 0.3322
  tuning:
    f1_depth_aae_cm: 4.5899
    f2_slew_deg_s: 7.2541
    violation: 0.0
  evaluation:
    depth_aae_cm: 4.9869
    depth_aae_cm_std: 0.19394
    depth_sde_cm: 5.8131
    depth_sde_cm_std: 0.22669
    depth_mae_cm: 12.713
    depth_mae_cm_std: 0.62967
    pitch_aae_deg: 1.9176
    pitch_aae_deg_std: 0.066335
    elevator_iaci_deg_s: 80.77
    elevator_iaci_deg_s_std: 1.7643
    elevator_sdci_deg: 1.6508
    elevator_sdci_deg_std: 0.045023
    slew_deg_s: 7.3173
    slew_deg_s_std: 0.28187
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 5.3317
    - 5.1617
    - 4.9344
    - 4.9157
    - 4.6804
    - 4.9124
    - 4.9205
    - 4.8761
    - 4.8565
    - 5.2797
    seeds_slew_deg_s:
    - 7.307
    - 8.0171
    - 7.0901
    - 7.1866
    - 7.3027
    - 7.49
    - 7.4182
    - 7.3118
    - 6.9139
    - 7.1354
- guidance:
    tf: 9.744
    lookahead: 10.1
  controller:
    tc: 3.22
    sigma: 0.1947
  tuning:
    f1_depth_aae_cm: 4.3613
    f2_slew_deg_s: 7.381
    violation: 0.0
  evaluation:
    depth_aae_cm: 4.3474
    depth_aae_cm_std: 0.16747
    depth_sde_cm: 5.1701
    depth_sde_cm_std: 0.19956
    depth_mae_cm: 13.1
    depth_mae_cm_std: 1.012
    pitch_aae_deg: 1.6351
    pitch_aae_deg_std: 0.065201
    elevator_iaci_deg_s: 73.528
    elevator_iaci_deg_s_std: 1.8119
    elevator_sdci_deg: 1.5083
    elevator_sdci_deg_std: 0.04577
    slew_deg_s: 7.4385
    slew_deg_s_std: 0.28353
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 4.6729
    - 4.445
    - 4.3199
    - 4.3027
    - 4.0799
    - 4.2238
    - 4.267
    - 4.2278
    - 4.3542
    - 4.5811
    seeds_slew_deg_s:
    - 7.42
    - 8.1468
    - 7.2144
    - 7.3067
    - 7.4299
    - 7.6079
    - 7.5317
    - 7.4408
    - 7.0372
    - 7.2495
- guidance:
    tf: 8.132
    lookahead: 10.31
  controller:
    tc: 3.089
    sigma: 0.00178
  tuning:
    f1_depth_aae_cm: 4.1277
    f2_slew_deg_s: 7.7606
    violation: 0.0
  evaluation:
    depth_aae_cm: 4.1369
    depth_aae_cm_std: 0.15941
    depth_sde_cm: 5.3757
    depth_sde_cm_std: 0.14589
    depth_mae_cm: 17.182
    depth_mae_cm_std: 0.62639
    pitch_aae_deg: 5.5283
    pitch_aae_deg_std: 0.022459
    elevator_iaci_deg_s: 71.149
    elevator_iaci_deg_s_std: 2.2627
    elevator_sdci_deg: 1.4606
    elevator_sdci_deg_std: 0.049959
    slew_deg_s: 7.7977
    slew_deg_s_std: 0.29995
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 3.8603
    - 4.2347
    - 3.9856
    - 4.2678
    - 4.0155
    - 4.0195
    - 4.3337
    - 4.0608
    - 4.2479
    - 4.3435
    seeds_slew_deg_s:
    - 7.7518
    - 8.5371
    - 7.574
    - 7.6504
    - 7.7951
    - 7.9866
    - 7.8949
    - 7.8309
    - 7.3584
    - 7.5979
- guidance:
    tf: 8.988
    lookahead: 14.42
  controller:
    tc: 3.046
    sigma: 0.144
  tuning:
    f1_depth_aae_cm: 3.905
    f2_slew_deg_s: 7.8241
    violation: 0.0
  evaluation:
    depth_aae_cm: 3.9371
    depth_aae_cm_std: 0.12016
    depth_sde_cm: 4.7245
    depth_sde_cm_std: 0.14914
    depth_mae_cm: 13.412
    depth_mae_cm_std: 0.85444
    pitch_aae_deg: 1.4623
    pitch_aae_deg_std: 0.075592
    elevator_iaci_deg_s: 72.956
    elevator_iaci_deg_s_std: 2.6117
    elevator_sdci_deg: 1.5013
    elevator_sdci_deg_std: 0.055181
    slew_deg_s: 7.866
    slew_deg_s_std: 0.30293
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 3.7136
    - 3.9052
    - 3.8692
    - 4.0657
    - 3.9139
    - 3.8414
    - 4.1701
    - 3.9847
    - 4.0058
    - 3.9016
    seeds_slew_deg_s:
    - 7.7803
    - 8.6167
    - 7.6526
    - 7.7153
    - 7.8964
    - 8.0418
    - 7.9592
    - 7.9199
    - 7.4359
    - 7.6422
- guidance:
    tf: 6.061
    lookahead: 10.89
  controller:
    tc: 2.925
    sigma: 0.003692
  tuning:
    f1_depth_aae_cm: 3.2296
    f2_slew_deg_s: 8.3163
    violation: 0.0
  evaluation:
    depth_aae_cm: 3.0501
    depth_aae_cm_std: 0.14473
    depth_sde_cm: 3.8834
    depth_sde_cm_std: 0.10375
    depth_mae_cm: 13.044
    depth_mae_cm_std: 0.71898
    pitch_aae_deg: 4.7879
    pitch_aae_deg_std: 0.039499
    elevator_iaci_deg_s: 77.006
    elevator_iaci_deg_s_std: 3.1947
    elevator_sdci_deg: 1.5901
    elevator_sdci_deg_std: 0.049379
    slew_deg_s: 8.3529
    slew_deg_s_std: 0.33921
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 2.9405
    - 3.1374
    - 2.8275
    - 3.1146
    - 3.2957
    - 3.1132
    - 3.104
    - 2.9268
    - 3.1819
    - 2.8595
    seeds_slew_deg_s:
    - 8.3279
    - 9.1627
    - 8.1171
    - 8.2389
    - 8.3014
    - 8.5644
    - 8.5045
    - 8.3891
    - 7.8072
    - 8.1159
- guidance:
    tf: 6.488
    lookahead: 14.42
  controller:
    tc: 2.875
    sigma: 0.144
  tuning:
    f1_depth_aae_cm: 3.2256
    f2_slew_deg_s: 8.4215
    violation: 0.0
  evaluation:
    depth_aae_cm: 3.2244
    depth_aae_cm_std: 0.12063
    depth_sde_cm: 3.9115
    depth_sde_cm_std: 0.11453
    depth_mae_cm: 9.8604
    depth_mae_cm_std: 0.82745
    pitch_aae_deg: 1.567
    pitch_aae_deg_std: 0.056791
    elevator_iaci_deg_s: 81.055
    elevator_iaci_deg_s_std: 3.748
    elevator_sdci_deg: 1.679
    elevator_sdci_deg_std: 0.051171
    slew_deg_s: 8.4684
    slew_deg_s_std: 0.34204
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 3.1697
    - 3.2283
    - 2.9739
    - 3.3381
    - 3.4149
    - 3.2475
    - 3.2723
    - 3.2042
    - 3.3114
    - 3.0839
    seeds_slew_deg_s:
    - 8.4289
    - 9.2772
    - 8.2285
    - 8.3628
    - 8.4346
    - 8.67
    - 8.6234
    - 8.5319
    - 7.909
    - 8.218
- guidance:
    tf: 7.817
    lookahead: 10.84
  controller:
    tc: 2.787
    sigma: 0.226
  tuning:
    f1_depth_aae_cm: 2.4353
    f2_slew_deg_s: 8.6255
    violation: 0.0
  evaluation:
    depth_aae_cm: 2.6318
    depth_aae_cm_std: 0.22245
    depth_sde_cm: 3.1065
    depth_sde_cm_std: 0.26347
    depth_mae_cm: 8.9301
    depth_mae_cm_std: 1.3966
    pitch_aae_deg: 1.135
    pitch_aae_deg_std: 0.089104
    elevator_iaci_deg_s: 79.402
    elevator_iaci_deg_s_std: 4.3283
    elevator_sdci_deg: 1.6484
    elevator_sdci_deg_std: 0.073346
    slew_deg_s: 8.6573
    slew_deg_s_std: 0.33573
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 2.2675
    - 2.7552
    - 2.4587
    - 2.9032
    - 2.6184
    - 2.9583
    - 2.6989
    - 2.6704
    - 2.2788
    - 2.7083
    seeds_slew_deg_s:
    - 8.5959
    - 9.4577
    - 8.4228
    - 8.5116
    - 8.6334
    - 8.8751
    - 8.7851
    - 8.7351
    - 8.1225
    - 8.4334
- guidance:
    tf: 7.817
    lookahead: 10.5
  controller:
    tc: 2.713
    sigma: 0.226
  tuning:
    f1_depth_aae_cm: 2.1987
    f2_slew_deg_s: 8.8793
    violation: 0.0
  evaluation:
    depth_aae_cm: 2.2522
    depth_aae_cm_std: 0.17628
    depth_sde_cm: 2.6556
    depth_sde_cm_std: 0.19214
    depth_mae_cm: 6.8074
    depth_mae_cm_std: 0.68386
    pitch_aae_deg: 1.0002
    pitch_aae_deg_std: 0.098837
    elevator_iaci_deg_s: 79.698
    elevator_iaci_deg_s_std: 2.8749
    elevator_sdci_deg: 1.6427
    elevator_sdci_deg_std: 0.052423
    slew_deg_s: 8.9234
    slew_deg_s_std: 0.35368
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 2.3441
    - 1.8608
    - 2.3605
    - 2.2352
    - 2.1377
    - 2.3333
    - 2.5421
    - 2.0887
    - 2.3115
    - 2.3082
    seeds_slew_deg_s:
    - 8.8238
    - 9.7728
    - 8.6833
    - 8.7675
    - 8.9568
    - 9.1289
    - 9.0651
    - 8.9981
    - 8.375
    - 8.6631
- guidance:
    tf: 6.189
    lookahead: 16.45
  controller:
    tc: 2.596
    sigma: 0.002659
  tuning:
    f1_depth_aae_cm: 1.8729
    f2_slew_deg_s: 9.4043
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.8069
    depth_aae_cm_std: 0.16164
    depth_sde_cm: 2.5081
    depth_sde_cm_std: 0.14202
    depth_mae_cm: 8.1707
    depth_mae_cm_std: 0.67483
    pitch_aae_deg: 3.8024
    pitch_aae_deg_std: 0.032163
    elevator_iaci_deg_s: 79.578
    elevator_iaci_deg_s_std: 2.7067
    elevator_sdci_deg: 1.6375
    elevator_sdci_deg_std: 0.062065
    slew_deg_s: 9.4239
    slew_deg_s_std: 0.38076
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.8058
    - 1.6506
    - 1.9356
    - 1.8873
    - 1.4919
    - 1.7581
    - 2.0442
    - 1.7632
    - 2.0193
    - 1.7129
    seeds_slew_deg_s:
    - 9.361
    - 10.354
    - 9.1826
    - 9.2841
    - 9.3911
    - 9.6408
    - 9.5852
    - 9.4632
    - 8.8336
    - 9.1435
- guidance:
    tf: 6.4
    lookahead: 13.72
  controller:
    tc: 2.347
    sigma: 0.1904
  tuning:
    f1_depth_aae_cm: 1.4082
    f2_slew_deg_s: 10.476
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.3208
    depth_aae_cm_std: 0.10152
    depth_sde_cm: 1.5768
    depth_sde_cm_std: 0.13354
    depth_mae_cm: 4.7978
    depth_mae_cm_std: 0.60764
    pitch_aae_deg: 0.70131
    pitch_aae_deg_std: 0.036213
    elevator_iaci_deg_s: 89.912
    elevator_iaci_deg_s_std: 3.5323
    elevator_sdci_deg: 1.8528
    elevator_sdci_deg_std: 0.070474
    slew_deg_s: 10.475
    slew_deg_s_std: 0.42416
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.3097
    - 1.2952
    - 1.174
    - 1.2786
    - 1.2193
    - 1.2541
    - 1.3771
    - 1.3633
    - 1.557
    - 1.3795
    seeds_slew_deg_s:
    - 10.4
    - 11.538
    - 10.239
    - 10.314
    - 10.475
    - 10.673
    - 10.633
    - 10.499
    - 9.8322
    - 10.152
- guidance:
    tf: 6.422
    lookahead: 18.31
  controller:
    tc: 2.325
    sigma: 0.001524
  tuning:
    f1_depth_aae_cm: 1.3679
    f2_slew_deg_s: 10.621
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.2653
    depth_aae_cm_std: 0.076629
    depth_sde_cm: 1.8778
    depth_sde_cm_std: 0.085425
    depth_mae_cm: 6.1489
    depth_mae_cm_std: 0.69409
    pitch_aae_deg: 3.1198
    pitch_aae_deg_std: 0.02291
    elevator_iaci_deg_s: 88.3
    elevator_iaci_deg_s_std: 3.4915
    elevator_sdci_deg: 1.8173
    elevator_sdci_deg_std: 0.075511
    slew_deg_s: 10.635
    slew_deg_s_std: 0.43401
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.2338
    - 1.1927
    - 1.1492
    - 1.3221
    - 1.1816
    - 1.2369
    - 1.276
    - 1.3499
    - 1.4026
    - 1.308
    seeds_slew_deg_s:
    - 10.557
    - 11.719
    - 10.404
    - 10.464
    - 10.66
    - 10.835
    - 10.781
    - 10.655
    - 9.9587
    - 10.319
- guidance:
    tf: 5.741
    lookahead: 18.31
  controller:
    tc: 2.325
    sigma: 0.001524
  tuning:
    f1_depth_aae_cm: 1.3212
    f2_slew_deg_s: 10.667
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.2106
    depth_aae_cm_std: 0.1058
    depth_sde_cm: 1.7323
    depth_sde_cm_std: 0.10869
    depth_mae_cm: 5.7032
    depth_mae_cm_std: 0.7894
    pitch_aae_deg: 3.1369
    pitch_aae_deg_std: 0.037042
    elevator_iaci_deg_s: 89.167
    elevator_iaci_deg_s_std: 3.3582
    elevator_sdci_deg: 1.8366
    elevator_sdci_deg_std: 0.071479
    slew_deg_s: 10.675
    slew_deg_s_std: 0.43894
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.2118
    - 1.093
    - 1.0112
    - 1.2552
    - 1.1387
    - 1.2116
    - 1.1688
    - 1.3454
    - 1.3455
    - 1.3247
    seeds_slew_deg_s:
    - 10.612
    - 11.765
    - 10.424
    - 10.516
    - 10.663
    - 10.89
    - 10.834
    - 10.694
    - 9.9807
    - 10.37
- guidance:
    tf: 6.19
    lookahead: 7.023
  controller:
    tc: 2.203
    sigma: 0.001404
  tuning:
    f1_depth_aae_cm: 1.2014
    f2_slew_deg_s: 11.403
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.0437
    depth_aae_cm_std: 0.082405
    depth_sde_cm: 1.4713
    depth_sde_cm_std: 0.079797
    depth_mae_cm: 4.9963
    depth_mae_cm_std: 0.58947
    pitch_aae_deg: 2.8211
    pitch_aae_deg_std: 0.03904
    elevator_iaci_deg_s: 95.168
    elevator_iaci_deg_s_std: 3.9695
    elevator_sdci_deg: 1.9633
    elevator_sdci_deg_std: 0.082495
    slew_deg_s: 11.393
    slew_deg_s_std: 0.48632
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.0248
    - 0.96195
    - 0.90724
    - 1.0819
    - 1.0773
    - 1.0511
    - 1.0648
    - 1.2368
    - 1.0271
    - 1.0038
    seeds_slew_deg_s:
    - 11.365
    - 12.596
    - 11.126
    - 11.24
    - 11.351
    - 11.592
    - 11.591
    - 11.409
    - 10.593
    - 11.072
- guidance:
    tf: 6.057
    lookahead: 8.789
  controller:
    tc: 2.181
    sigma: 0.003692
  tuning:
    f1_depth_aae_cm: 1.144
    f2_slew_deg_s: 11.519
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.0018
    depth_aae_cm_std: 0.073975
    depth_sde_cm: 1.4391
    depth_sde_cm_std: 0.075162
    depth_mae_cm: 4.8698
    depth_mae_cm_std: 0.61883
    pitch_aae_deg: 2.594
    pitch_aae_deg_std: 0.035935
    elevator_iaci_deg_s: 96.045
    elevator_iaci_deg_s_std: 4.0282
    elevator_sdci_deg: 1.9814
    elevator_sdci_deg_std: 0.084081
    slew_deg_s: 11.512
    slew_deg_s_std: 0.49018
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.98353
    - 0.90668
    - 0.87572
    - 1.0354
    - 1.0372
    - 1.0096
    - 1.0353
    - 1.1591
    - 1.0071
    - 0.96859
    seeds_slew_deg_s:
    - 11.474
    - 12.728
    - 11.256
    - 11.35
    - 11.492
    - 11.703
    - 11.708
    - 11.522
    - 10.708
    - 11.183
- guidance:
    tf: 5.807
    lookahead: 16.18
  controller:
    tc: 2.154
    sigma: 0.001037
  tuning:
    f1_depth_aae_cm: 1.0708
    f2_slew_deg_s: 11.658
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.97552
    depth_aae_cm_std: 0.066594
    depth_sde_cm: 1.412
    depth_sde_cm_std: 0.07586
    depth_mae_cm: 4.8484
    depth_mae_cm_std: 0.66674
    pitch_aae_deg: 2.7256
    pitch_aae_deg_std: 0.03105
    elevator_iaci_deg_s: 97.122
    elevator_iaci_deg_s_std: 4.0878
    elevator_sdci_deg: 2.0038
    elevator_sdci_deg_std: 0.086053
    slew_deg_s: 11.662
    slew_deg_s_std: 0.49389
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.95506
    - 0.86634
    - 0.86045
    - 1.0109
    - 0.99323
    - 0.97659
    - 1.0111
    - 1.0944
    - 1.0176
    - 0.96954
    seeds_slew_deg_s:
    - 11.601
    - 12.894
    - 11.428
    - 11.483
    - 11.68
    - 11.84
    - 11.85
    - 11.663
    - 10.858
    - 11.321
- guidance:
    tf: 6.12
    lookahead: 7.023
  controller:
    tc: 2.121
    sigma: 0.001208
  tuning:
    f1_depth_aae_cm: 1.0348
    f2_slew_deg_s: 11.92
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.94618
    depth_aae_cm_std: 0.07481
    depth_sde_cm: 1.3261
    depth_sde_cm_std: 0.075055
    depth_mae_cm: 4.4306
    depth_mae_cm_std: 0.53516
    pitch_aae_deg: 2.6339
    pitch_aae_deg_std: 0.035362
    elevator_iaci_deg_s: 99.677
    elevator_iaci_deg_s_std: 4.1689
    elevator_sdci_deg: 2.0568
    elevator_sdci_deg_std: 0.087502
    slew_deg_s: 11.919
    slew_deg_s_std: 0.51556
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.94419
    - 0.85493
    - 0.84354
    - 1.0322
    - 0.97749
    - 0.90618
    - 0.96633
    - 1.1034
    - 0.92779
    - 0.90568
    seeds_slew_deg_s:
    - 11.899
    - 13.197
    - 11.659
    - 11.755
    - 11.888
    - 12.094
    - 12.133
    - 11.924
    - 11.059
    - 11.584
- guidance:
    tf: 6.729
    lookahead: 6.223
  controller:
    tc: 2.07
    sigma: 0.007082
  tuning:
    f1_depth_aae_cm: 1.0076
    f2_slew_deg_s: 12.241
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.91227
    depth_aae_cm_std: 0.058301
    depth_sde_cm: 1.2904
    depth_sde_cm_std: 0.060834
    depth_mae_cm: 4.0746
    depth_mae_cm_std: 0.46803
    pitch_aae_deg: 2.1503
    pitch_aae_deg_std: 0.030902
    elevator_iaci_deg_s: 102.34
    elevator_iaci_deg_s_std: 4.4003
    elevator_sdci_deg: 2.1113
    elevator_sdci_deg_std: 0.092489
    slew_deg_s: 12.242
    slew_deg_s_std: 0.52862
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.91846
    - 0.83158
    - 0.82335
    - 1.0002
    - 0.93415
    - 0.86446
    - 0.96215
    - 0.98897
    - 0.91274
    - 0.88658
    seeds_slew_deg_s:
    - 12.208
    - 13.564
    - 11.992
    - 12.063
    - 12.247
    - 12.394
    - 12.45
    - 12.234
    - 11.364
    - 11.902
- guidance:
    tf: 5.615
    lookahead: 9.983
  controller:
    tc: 2.028
    sigma: 0.0036
  tuning:
    f1_depth_aae_cm: 0.88164
    f2_slew_deg_s: 12.578
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.82983
    depth_aae_cm_std: 0.068634
    depth_sde_cm: 1.1657
    depth_sde_cm_std: 0.071087
    depth_mae_cm: 3.964
    depth_mae_cm_std: 0.53868
    pitch_aae_deg: 2.2564
    pitch_aae_deg_std: 0.032494
    elevator_iaci_deg_s: 105.59
    elevator_iaci_deg_s_std: 4.517
    elevator_sdci_deg: 2.1799
    elevator_sdci_deg_std: 0.095331
    slew_deg_s: 12.583
    slew_deg_s_std: 0.54967
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.84328
    - 0.7229
    - 0.75443
    - 0.92709
    - 0.86417
    - 0.77308
    - 0.85312
    - 0.946
    - 0.82802
    - 0.78617
    seeds_slew_deg_s:
    - 12.562
    - 13.951
    - 12.346
    - 12.397
    - 12.58
    - 12.718
    - 12.818
    - 12.565
    - 11.654
    - 12.237
- guidance:
    tf: 5.375
    lookahead: 8.381
  controller:
    tc: 1.989
    sigma: 0.01023
  tuning:
    f1_depth_aae_cm: 0.82447
    f2_slew_deg_s: 12.918
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.8288
    depth_aae_cm_std: 0.071919
    depth_sde_cm: 1.1079
    depth_sde_cm_std: 0.071111
    depth_mae_cm: 3.6208
    depth_mae_cm_std: 0.56357
    pitch_aae_deg: 1.8683
    pitch_aae_deg_std: 0.032445
    elevator_iaci_deg_s: 109.56
    elevator_iaci_deg_s_std: 4.6172
    elevator_sdci_deg: 2.2615
    elevator_sdci_deg_std: 0.098401
    slew_deg_s: 12.934
    slew_deg_s_std: 0.57367
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.88847
    - 0.70699
    - 0.80692
    - 0.95638
    - 0.86111
    - 0.7214
    - 0.82998
    - 0.8734
    - 0.85253
    - 0.79087
    seeds_slew_deg_s:
    - 12.95
    - 14.358
    - 12.689
    - 12.755
    - 12.908
    - 13.048
    - 13.201
    - 12.885
    - 11.951
    - 12.591
- guidance:
    tf: 5.573
    lookahead: 8.639
  controller:
    tc: 1.937
    sigma: 0.003601
  tuning:
    f1_depth_aae_cm: 0.80302
    f2_slew_deg_s: 13.333
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.76918
    depth_aae_cm_std: 0.057931
    depth_sde_cm: 1.0525
    depth_sde_cm_std: 0.05799
    depth_mae_cm: 3.4595
    depth_mae_cm_std: 0.51669
    pitch_aae_deg: 2.0639
    pitch_aae_deg_std: 0.031765
    elevator_iaci_deg_s: 112.66
    elevator_iaci_deg_s_std: 4.9725
    elevator_sdci_deg: 2.3256
    elevator_sdci_deg_std: 0.10527
    slew_deg_s: 13.336
    slew_deg_s_std: 0.59279
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.81878
    - 0.6597
    - 0.7511
    - 0.86261
    - 0.79173
    - 0.68592
    - 0.79363
    - 0.80739
    - 0.77475
    - 0.7462
    seeds_slew_deg_s:
    - 13.326
    - 14.814
    - 13.114
    - 13.131
    - 13.356
    - 13.426
    - 13.607
    - 13.276
    - 12.319
    - 12.99
- guidance:
    tf: 5.249
    lookahead: 10.55
  controller:
    tc: 1.888
    sigma: 0.003763
  tuning:
    f1_depth_aae_cm: 0.76588
    f2_slew_deg_s: 13.789
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.74065
    depth_aae_cm_std: 0.058298
    depth_sde_cm: 0.99927
    depth_sde_cm_std: 0.057705
    depth_mae_cm: 3.2793
    depth_mae_cm_std: 0.53451
    pitch_aae_deg: 1.9576
    pitch_aae_deg_std: 0.032723
    elevator_iaci_deg_s: 117.02
    elevator_iaci_deg_s_std: 5.2815
    elevator_sdci_deg: 2.4161
    elevator_sdci_deg_std: 0.11137
    slew_deg_s: 13.792
    slew_deg_s_std: 0.62036
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.79684
    - 0.62748
    - 0.74519
    - 0.82869
    - 0.75926
    - 0.64757
    - 0.76162
    - 0.76319
    - 0.75022
    - 0.72641
    seeds_slew_deg_s:
    - 13.786
    - 15.334
    - 13.595
    - 13.564
    - 13.828
    - 13.853
    - 14.088
    - 13.709
    - 12.717
    - 13.442
- guidance:
    tf: 6.197
    lookahead: 6.857
  controller:
    tc: 1.77
    sigma: 0.002748
  tuning:
    f1_depth_aae_cm: 0.71812
    f2_slew_deg_s: 14.944
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.65654
    depth_aae_cm_std: 0.034161
    depth_sde_cm: 0.88645
    depth_sde_cm_std: 0.044373
    depth_mae_cm: 2.7607
    depth_mae_cm_std: 0.36922
    pitch_aae_deg: 1.7656
    pitch_aae_deg_std: 0.030094
    elevator_iaci_deg_s: 127.09
    elevator_iaci_deg_s_std: 6.0295
    elevator_sdci_deg: 2.6279
    elevator_sdci_deg_std: 0.12719
    slew_deg_s: 14.942
    slew_deg_s_std: 0.6756
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.68429
    - 0.58192
    - 0.66103
    - 0.69275
    - 0.66745
    - 0.6104
    - 0.69588
    - 0.6579
    - 0.64687
    - 0.66696
    seeds_slew_deg_s:
    - 14.881
    - 16.642
    - 14.817
    - 14.635
    - 15.075
    - 14.904
    - 15.258
    - 14.818
    - 13.798
    - 14.597
- guidance:
    tf: 5.132
    lookahead: 12.0
  controller:
    tc: 1.711
    sigma: 0.005572
  tuning:
    f1_depth_aae_cm: 0.68189
    f2_slew_deg_s: 15.715
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.62729
    depth_aae_cm_std: 0.038415
    depth_sde_cm: 0.82836
    depth_sde_cm_std: 0.0381
    depth_mae_cm: 2.6461
    depth_mae_cm_std: 0.41907
    pitch_aae_deg: 1.5461
    pitch_aae_deg_std: 0.035943
    elevator_iaci_deg_s: 134.67
    elevator_iaci_deg_s_std: 6.6478
    elevator_sdci_deg: 2.7855
    elevator_sdci_deg_std: 0.13895
    slew_deg_s: 15.711
    slew_deg_s_std: 0.73156
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.66581
    - 0.55391
    - 0.66223
    - 0.63964
    - 0.64589
    - 0.56542
    - 0.65876
    - 0.61278
    - 0.61138
    - 0.65708
    seeds_slew_deg_s:
    - 15.674
    - 17.534
    - 15.646
    - 15.325
    - 15.873
    - 15.603
    - 16.091
    - 15.53
    - 14.471
    - 15.363
- guidance:
    tf: 5.602
    lookahead: 11.48
  controller:
    tc: 1.654
    sigma: 0.001479
  tuning:
    f1_depth_aae_cm: 0.66123
    f2_slew_deg_s: 16.422
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.59274
    depth_aae_cm_std: 0.027821
    depth_sde_cm: 0.80205
    depth_sde_cm_std: 0.045434
    depth_mae_cm: 2.5719
    depth_mae_cm_std: 0.37516
    pitch_aae_deg: 1.6065
    pitch_aae_deg_std: 0.028831
    elevator_iaci_deg_s: 141.26
    elevator_iaci_deg_s_std: 6.9626
    elevator_sdci_deg: 2.9253
    elevator_sdci_deg_std: 0.14719
    slew_deg_s: 16.432
    slew_deg_s_std: 0.75928
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.604
    - 0.52971
    - 0.60597
    - 0.61911
    - 0.59841
    - 0.56236
    - 0.63228
    - 0.5863
    - 0.58455
    - 0.60469
    seeds_slew_deg_s:
    - 16.322
    - 18.336
    - 16.406
    - 15.972
    - 16.705
    - 16.224
    - 16.811
    - 16.241
    - 15.205
    - 16.098
- guidance:
    tf: 5.615
    lookahead: 9.946
  controller:
    tc: 1.641
    sigma: 0.003599
  tuning:
    f1_depth_aae_cm: 0.65275
    f2_slew_deg_s: 16.621
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.58268
    depth_aae_cm_std: 0.027225
    depth_sde_cm: 0.78384
    depth_sde_cm_std: 0.042992
    depth_mae_cm: 2.5284
    depth_mae_cm_std: 0.37136
    pitch_aae_deg: 1.4892
    pitch_aae_deg_std: 0.029127
    elevator_iaci_deg_s: 143.16
    elevator_iaci_deg_s_std: 7.113
    elevator_sdci_deg: 2.9648
    elevator_sdci_deg_std: 0.15014
    slew_deg_s: 16.628
    slew_deg_s_std: 0.77476
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.5948
    - 0.52358
    - 0.59965
    - 0.60203
    - 0.59107
    - 0.54989
    - 0.62299
    - 0.57191
    - 0.57526
    - 0.59565
    seeds_slew_deg_s:
    - 16.529
    - 18.57
    - 16.606
    - 16.156
    - 16.9
    - 16.404
    - 17.022
    - 16.422
    - 15.376
    - 16.295
- guidance:
    tf: 5.726
    lookahead: 6.981
  controller:
    tc: 1.591
    sigma: 0.001037
  tuning:
    f1_depth_aae_cm: 0.63296
    f2_slew_deg_s: 17.438
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.56132
    depth_aae_cm_std: 0.026845
    depth_sde_cm: 0.75929
    depth_sde_cm_std: 0.039082
    depth_mae_cm: 2.4978
    depth_mae_cm_std: 0.319
    pitch_aae_deg: 1.5167
    pitch_aae_deg_std: 0.029101
    elevator_iaci_deg_s: 150.91
    elevator_iaci_deg_s_std: 7.7095
    elevator_sdci_deg: 3.1267
    elevator_sdci_deg_std: 0.16228
    slew_deg_s: 17.437
    slew_deg_s_std: 0.83643
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.57907
    - 0.50969
    - 0.5896
    - 0.57748
    - 0.57091
    - 0.52651
    - 0.58948
    - 0.54082
    - 0.54714
    - 0.58248
    seeds_slew_deg_s:
    - 17.369
    - 19.527
    - 17.43
    - 16.915
    - 17.729
    - 17.134
    - 17.892
    - 17.169
    - 16.101
    - 17.106
- guidance:
    tf: 6.19
    lookahead: 7.023
  controller:
    tc: 1.58
    sigma: 0.002748
  tuning:
    f1_depth_aae_cm: 0.63019
    f2_slew_deg_s: 17.558
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.55123
    depth_aae_cm_std: 0.022815
    depth_sde_cm: 0.75897
    depth_sde_cm_std: 0.045861
    depth_mae_cm: 2.5733
    depth_mae_cm_std: 0.35474
    pitch_aae_deg: 1.417
    pitch_aae_deg_std: 0.026078
    elevator_iaci_deg_s: 152.29
    elevator_iaci_deg_s_std: 7.6939
    elevator_sdci_deg: 3.1562
    elevator_sdci_deg_std: 0.16262
    slew_deg_s: 17.572
    slew_deg_s_std: 0.83068
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.55201
    - 0.50179
    - 0.56197
    - 0.572
    - 0.55844
    - 0.52645
    - 0.58812
    - 0.54027
    - 0.55188
    - 0.55941
    seeds_slew_deg_s:
    - 17.437
    - 19.652
    - 17.588
    - 17.014
    - 17.933
    - 17.221
    - 18.0
    - 17.317
    - 16.286
    - 17.274
- guidance:
    tf: 5.615
    lookahead: 9.983
  controller:
    tc: 1.571
    sigma: 0.0036
  tuning:
    f1_depth_aae_cm: 0.62874
    f2_slew_deg_s: 17.743
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.55221
    depth_aae_cm_std: 0.024103
    depth_sde_cm: 0.74896
    depth_sde_cm_std: 0.043105
    depth_mae_cm: 2.5049
    depth_mae_cm_std: 0.35651
    pitch_aae_deg: 1.3709
    pitch_aae_deg_std: 0.02857
    elevator_iaci_deg_s: 154.15
    elevator_iaci_deg_s_std: 7.8877
    elevator_sdci_deg: 3.1948
    elevator_sdci_deg_std: 0.1663
    slew_deg_s: 17.758
    slew_deg_s_std: 0.84716
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.55237
    - 0.50047
    - 0.56715
    - 0.57263
    - 0.55858
    - 0.52672
    - 0.59254
    - 0.54256
    - 0.54858
    - 0.56052
    seeds_slew_deg_s:
    - 17.624
    - 19.867
    - 17.799
    - 17.152
    - 18.142
    - 17.375
    - 18.21
    - 17.49
    - 16.46
    - 17.465
- guidance:
    tf: 5.365
    lookahead: 10.83
  controller:
    tc: 1.541
    sigma: 0.003774
  tuning:
    f1_depth_aae_cm: 0.61882
    f2_slew_deg_s: 18.32
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.54316
    depth_aae_cm_std: 0.0244
    depth_sde_cm: 0.73287
    depth_sde_cm_std: 0.039641
    depth_mae_cm: 2.4557
    depth_mae_cm_std: 0.34479
    pitch_aae_deg: 1.3209
    pitch_aae_deg_std: 0.029156
    elevator_iaci_deg_s: 159.75
    elevator_iaci_deg_s_std: 8.3629
    elevator_sdci_deg: 3.3116
    elevator_sdci_deg_std: 0.17584
    slew_deg_s: 18.333
    slew_deg_s_std: 0.8924
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.54586
    - 0.49215
    - 0.56404
    - 0.56121
    - 0.55386
    - 0.51526
    - 0.58033
    - 0.53227
    - 0.53357
    - 0.55305
    seeds_slew_deg_s:
    - 18.212
    - 20.537
    - 18.404
    - 17.653
    - 18.751
    - 17.871
    - 18.834
    - 18.019
    - 16.987
    - 18.059
- guidance:
    tf: 7.34
    lookahead: 5.141
  controller:
    tc: 1.525
    sigma: 0.001146
  tuning:
    f1_depth_aae_cm: 0.60753
    f2_slew_deg_s: 18.503
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.5294
    depth_aae_cm_std: 0.018723
    depth_sde_cm: 0.76751
    depth_sde_cm_std: 0.051214
    depth_mae_cm: 2.7387
    depth_mae_cm_std: 0.36158
    pitch_aae_deg: 1.3886
    pitch_aae_deg_std: 0.025001
    elevator_iaci_deg_s: 161.77
    elevator_iaci_deg_s_std: 8.2595
    elevator_sdci_deg: 3.3552
    elevator_sdci_deg_std: 0.17493
    slew_deg_s: 18.528
    slew_deg_s_std: 0.8837
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.52524
    - 0.48215
    - 0.53469
    - 0.54426
    - 0.54339
    - 0.52795
    - 0.55409
    - 0.51637
    - 0.53127
    - 0.53455
    seeds_slew_deg_s:
    - 18.334
    - 20.722
    - 18.584
    - 17.864
    - 19.007
    - 18.023
    - 18.983
    - 18.223
    - 17.231
    - 18.312
- guidance:
    tf: 5.601
    lookahead: 7.887
  controller:
    tc: 1.507
    sigma: 0.002387
  tuning:
    f1_depth_aae_cm: 0.60496
    f2_slew_deg_s: 18.991
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.53013
    depth_aae_cm_std: 0.023017
    depth_sde_cm: 0.72463
    depth_sde_cm_std: 0.038775
    depth_mae_cm: 2.4815
    depth_mae_cm_std: 0.32578
    pitch_aae_deg: 1.3153
    pitch_aae_deg_std: 0.02751
    elevator_iaci_deg_s: 166.23
    elevator_iaci_deg_s_std: 8.8568
    elevator_sdci_deg: 3.4472
    elevator_sdci_deg_std: 0.18607
    slew_deg_s: 19.002
    slew_deg_s_std: 0.94232
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.53355
    - 0.48146
    - 0.55251
    - 0.5483
    - 0.54486
    - 0.50449
    - 0.55864
    - 0.51817
    - 0.51836
    - 0.54098
    seeds_slew_deg_s:
    - 18.895
    - 21.315
    - 19.088
    - 18.264
    - 19.458
    - 18.445
    - 19.547
    - 18.638
    - 17.601
    - 18.768
- guidance:
    tf: 6.159
    lookahead: 4.901
  controller:
    tc: 1.488
    sigma: 0.001866
  tuning:
    f1_depth_aae_cm: 0.5896
    f2_slew_deg_s: 19.399
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.52253
    depth_aae_cm_std: 0.024625
    depth_sde_cm: 0.72137
    depth_sde_cm_std: 0.036356
    depth_mae_cm: 2.5353
    depth_mae_cm_std: 0.32437
    pitch_aae_deg: 1.3071
    pitch_aae_deg_std: 0.026419
    elevator_iaci_deg_s: 169.92
    elevator_iaci_deg_s_std: 9.1445
    elevator_sdci_deg: 3.5235
    elevator_sdci_deg_std: 0.19168
    slew_deg_s: 19.395
    slew_deg_s_std: 0.97788
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.53086
    - 0.47586
    - 0.55232
    - 0.54501
    - 0.54627
    - 0.50337
    - 0.54062
    - 0.50095
    - 0.49789
    - 0.53215
    seeds_slew_deg_s:
    - 19.355
    - 21.804
    - 19.453
    - 18.689
    - 19.8
    - 18.82
    - 19.969
    - 18.986
    - 17.908
    - 19.162
- guidance:
    tf: 5.838
    lookahead: 4.86
  controller:
    tc: 1.425
    sigma: 0.001863
  tuning:
    f1_depth_aae_cm: 0.58231
    f2_slew_deg_s: 20.975
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.51768
    depth_aae_cm_std: 0.027446
    depth_sde_cm: 0.70946
    depth_sde_cm_std: 0.033695
    depth_mae_cm: 2.5254
    depth_mae_cm_std: 0.33942
    pitch_aae_deg: 1.2123
    pitch_aae_deg_std: 0.023137
    elevator_iaci_deg_s: 185.27
    elevator_iaci_deg_s_std: 10.638
    elevator_sdci_deg: 3.842
    elevator_sdci_deg_std: 0.21969
    slew_deg_s: 20.96
    slew_deg_s_std: 1.1209
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.52825
    - 0.47336
    - 0.5539
    - 0.55048
    - 0.54406
    - 0.50459
    - 0.52995
    - 0.50021
    - 0.47591
    - 0.51609
    seeds_slew_deg_s:
    - 20.967
    - 23.646
    - 21.097
    - 20.042
    - 21.481
    - 20.143
    - 21.668
    - 20.39
    - 19.315
    - 20.851
- guidance:
    tf: 5.595
    lookahead: 5.291
  controller:
    tc: 1.389
    sigma: 0.001164
  tuning:
    f1_depth_aae_cm: 0.57896
    f2_slew_deg_s: 22.042
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.51454
    depth_aae_cm_std: 0.027157
    depth_sde_cm: 0.70562
    depth_sde_cm_std: 0.033471
    depth_mae_cm: 2.5194
    depth_mae_cm_std: 0.33506
    pitch_aae_deg: 1.1789
    pitch_aae_deg_std: 0.02344
    elevator_iaci_deg_s: 195.65
    elevator_iaci_deg_s_std: 11.777
    elevator_sdci_deg: 4.0577
    elevator_sdci_deg_std: 0.24053
    slew_deg_s: 22.014
    slew_deg_s_std: 1.2256
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.52385
    - 0.47296
    - 0.55038
    - 0.54791
    - 0.54115
    - 0.50348
    - 0.52448
    - 0.50216
    - 0.46919
    - 0.50979
    seeds_slew_deg_s:
    - 22.027
    - 24.871
    - 22.226
    - 20.892
    - 22.68
    - 20.993
    - 22.81
    - 21.325
    - 20.294
    - 22.025
- guidance:
    tf: 5.353
    lookahead: 7.618
  controller:
    tc: 1.351
    sigma: 0.003708
  tuning:
    f1_depth_aae_cm: 0.57547
    f2_slew_deg_s: 23.283
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.50864
    depth_aae_cm_std: 0.021627
    depth_sde_cm: 0.69571
    depth_sde_cm_std: 0.037152
    depth_mae_cm: 2.5231
    depth_mae_cm_std: 0.34132
    pitch_aae_deg: 1.0442
    pitch_aae_deg_std: 0.02454
    elevator_iaci_deg_s: 208.63
    elevator_iaci_deg_s_std: 13.335
    elevator_sdci_deg: 4.3297
    elevator_sdci_deg_std: 0.26859
    slew_deg_s: 23.296
    slew_deg_s_std: 1.3624
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.50363
    - 0.47229
    - 0.5258
    - 0.53253
    - 0.53775
    - 0.50205
    - 0.52831
    - 0.50716
    - 0.47485
    - 0.50202
    seeds_slew_deg_s:
    - 23.185
    - 26.257
    - 23.656
    - 21.782
    - 24.34
    - 21.916
    - 24.185
    - 22.508
    - 21.594
    - 23.534
- guidance:
    tf: 5.156
    lookahead: 11.1
  controller:
    tc: 1.274
    sigma: 0.004984
  tuning:
    f1_depth_aae_cm: 0.5731
    f2_slew_deg_s: 26.622
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.50821
    depth_aae_cm_std: 0.020194
    depth_sde_cm: 0.69866
    depth_sde_cm_std: 0.043598
    depth_mae_cm: 2.6073
    depth_mae_cm_std: 0.35848
    pitch_aae_deg: 0.91006
    pitch_aae_deg_std: 0.024648
    elevator_iaci_deg_s: 243.46
    elevator_iaci_deg_s_std: 18.135
    elevator_sdci_deg: 5.0442
    elevator_sdci_deg_std: 0.35681
    slew_deg_s: 26.715
    slew_deg_s_std: 1.8082
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.4901
    - 0.47949
    - 0.50625
    - 0.52946
    - 0.53658
    - 0.51028
    - 0.5308
    - 0.5195
    - 0.47667
    - 0.50293
    seeds_slew_deg_s:
    - 26.472
    - 30.03
    - 27.39
    - 24.299
    - 28.526
    - 24.44
    - 27.974
    - 25.63
    - 24.855
    - 27.537
- guidance:
    tf: 4.785
    lookahead: 11.47
  controller:
    tc: 1.274
    sigma: 0.00439
  tuning:
    f1_depth_aae_cm: 0.56803
    f2_slew_deg_s: 26.785
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.50469
    depth_aae_cm_std: 0.022797
    depth_sde_cm: 0.6812
    depth_sde_cm_std: 0.038937
    depth_mae_cm: 2.4624
    depth_mae_cm_std: 0.34875
    pitch_aae_deg: 0.93166
    pitch_aae_deg_std: 0.025111
    elevator_iaci_deg_s: 243.41
    elevator_iaci_deg_s_std: 18.111
    elevator_sdci_deg: 5.0401
    elevator_sdci_deg_std: 0.35899
    slew_deg_s: 26.782
    slew_deg_s_std: 1.8209
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.49146
    - 0.47518
    - 0.51861
    - 0.53075
    - 0.53574
    - 0.50035
    - 0.52345
    - 0.5126
    - 0.46207
    - 0.49665
    seeds_slew_deg_s:
    - 26.73
    - 30.274
    - 27.482
    - 24.42
    - 28.41
    - 24.626
    - 28.031
    - 25.539
    - 24.791
    - 27.513
- guidance:
    tf: 4.825
    lookahead: 11.51
  controller:
    tc: 1.242
    sigma: 0.005006
  tuning:
    f1_depth_aae_cm: 0.56577
    f2_slew_deg_s: 28.594
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.50458
    depth_aae_cm_std: 0.022132
    depth_sde_cm: 0.68359
    depth_sde_cm_std: 0.042337
    depth_mae_cm: 2.521
    depth_mae_cm_std: 0.35992
    pitch_aae_deg: 0.8783
    pitch_aae_deg_std: 0.025421
    elevator_iaci_deg_s: 261.82
    elevator_iaci_deg_s_std: 20.851
    elevator_sdci_deg: 5.4143
    elevator_sdci_deg_std: 0.41101
    slew_deg_s: 28.611
    slew_deg_s_std: 2.0964
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.48366
    - 0.47653
    - 0.51036
    - 0.52855
    - 0.53465
    - 0.50604
    - 0.52409
    - 0.51746
    - 0.4647
    - 0.49981
    seeds_slew_deg_s:
    - 28.515
    - 32.379
    - 29.51
    - 25.738
    - 30.606
    - 25.948
    - 30.067
    - 27.188
    - 26.515
    - 29.646
paper:
  tuning:
    f1_depth_aae_cm: 35.698
    f2_slew_deg_s: 2.6684
    violation: 9.6354
  evaluation:
    depth_aae_cm: 28.427
    depth_aae_cm_std: 0.046757
    depth_sde_cm: 34.574
    depth_sde_cm_std: 0.056034
    depth_mae_cm: 80.078
    depth_mae_cm_std: 0.28805
    pitch_aae_deg: 12.39
    pitch_aae_deg_std: 0.023318
    elevator_iaci_deg_s: 57.34
    elevator_iaci_deg_s_std: 0.39775
    elevator_sdci_deg: 1.1231
    elevator_sdci_deg_std: 0.0062135
    slew_deg_s: 2.671
    slew_deg_s_std: 0.096536
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 28.439
    - 28.343
    - 28.477
    - 28.334
    - 28.456
    - 28.431
    - 28.474
    - 28.443
    - 28.438
    - 28.432
    seeds_slew_deg_s:
    - 2.6964
    - 2.869
    - 2.5526
    - 2.604
    - 2.6023
    - 2.7843
    - 2.6963
    - 2.7086
    - 2.5501
    - 2.646
restarts:
- seed: 0
  sims: 1600
  hypervolume: 24.606
  front:
  - - 12.15
    - 3.9788
  - - 11.475
    - 4.2617
  - - 11.244
    - 4.4712
  - - 10.588
    - 4.6466
  - - 9.9182
    - 4.791
  - - 9.1876
    - 4.8074
  - - 8.9535
    - 4.8593
  - - 8.4472
    - 5.288
  - - 8.0499
    - 5.5817
  - - 7.3397
    - 5.9201
  - - 7.119
    - 5.9968
  - - 6.826
    - 6.7489
  - - 5.2567
    - 7.1485
  - - 4.3612
    - 7.3811
  - - 3.9052
    - 7.8243
  - - 3.2286
    - 8.3173
  - - 3.2249
    - 8.4219
  - - 2.436
    - 8.6251
  - - 2.1979
    - 8.881
  - - 1.4073
    - 10.477
  - - 1.1447
    - 11.517
  - - 0.99701
    - 12.71
  - - 0.76602
    - 13.785
  - - 0.68207
    - 15.71
  - - 0.66359
    - 16.588
  - - 0.61894
    - 18.312
  - - 0.61384
    - 18.894
  - - 0.58517
    - 21.327
  - - 0.57594
    - 24.182
  - - 0.57309
    - 26.637
  - - 0.56804
    - 26.781
  - - 0.5658
    - 28.572
- seed: 1
  sims: 1600
  hypervolume: 28.428
  front:
  - - 123.09
    - 0.78546
  - - 119.57
    - 0.78653
  - - 111.89
    - 0.79325
  - - 63.345
    - 1.6623
  - - 13.966
    - 2.5351
  - - 9.4189
    - 3.5714
  - - 8.7165
    - 3.8353
  - - 7.579
    - 4.4111
  - - 7.4728
    - 5.2978
  - - 6.4339
    - 5.4568
  - - 5.942
    - 7.1872
  - - 4.5893
    - 7.2549
  - - 4.1259
    - 7.7616
  - - 2.5541
    - 8.6514
  - - 2.2412
    - 9.001
  - - 1.8728
    - 9.4052
  - - 1.3677
    - 10.622
  - - 1.3209
    - 10.668
  - - 1.2014
    - 11.403
  - - 1.0343
    - 11.922
  - - 0.88117
    - 12.581
  - - 0.80317
    - 13.33
  - - 0.7685
    - 14.633
  - - 0.71783
    - 14.949
  - - 0.70459
    - 15.946
  - - 0.65275
    - 16.621
  - - 0.63008
    - 17.563
  - - 0.62878
    - 17.741
  - - 0.60497
    - 18.99
  - - 0.58964
    - 19.396
  - - 0.58839
    - 20.98
  - - 0.58774
    - 21.069
- seed: 2
  sims: 1600
  hypervolume: 20.292
  front:
  - - 672.01
    - 0.77803
  - - 621.74
    - 0.78033
  - - 541.78
    - 0.8413
  - - 505.13
    - 0.9891
  - - 454.14
    - 0.99438
  - - 432.4
    - 0.99725
  - - 402.65
    - 0.99791
  - - 362.31
    - 1.0734
  - - 335.74
    - 1.2324
  - - 70.991
    - 1.309
  - - 69.621
    - 1.3257
  - - 16.3
    - 4.2092
  - - 10.915
    - 4.6008
  - - 8.3125
    - 6.1607
  - - 6.5124
    - 6.6029
  - - 4.4261
    - 7.4234
  - - 2.635
    - 8.8563
  - - 2.38
    - 8.9814
  - - 2.0753
    - 9.9516
  - - 1.3795
    - 10.621
  - - 1.0706
    - 11.66
  - - 1.0079
    - 12.239
  - - 0.82418
    - 12.921
  - - 0.76582
    - 15.096
  - - 0.69113
    - 15.726
  - - 0.66103
    - 16.429
  - - 0.63294
    - 17.439
  - - 0.60765
    - 18.495
  - - 0.59096
    - 19.89
  - - 0.58228
    - 20.984
  - - 0.57893
    - 22.056
  - - 0.5755
    - 23.271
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
  date: '2026-12-17T17:17:07Z'
  wall_seconds: 409.4
  simulation_seconds: 400.5
