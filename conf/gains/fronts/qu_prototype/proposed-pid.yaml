# Tracking-effort front, written by depthbench-tune --fronts (docs/tuning.md); do not edit by hand.
# points: the rounded front (tuning objectives f1, f2; evaluation means over seeds 0-9);
# gains=tuned selects from it (tuned_effort=<deg/s>).
plant: qu_prototype
guidance: proposed
controller: pid
points:
- guidance:
    tf: 49.6
    lookahead: 6.584
  controller:
    kp: 0.004107
    ki: 5.598e-05
    kd: 0.001359
  tuning:
    f1_depth_aae_cm: 690.44
    f2_slew_deg_s: 0.033877
    violation: 0.0
  evaluation:
    depth_aae_cm: 481.33
    depth_aae_cm_std: 0.11483
    depth_sde_cm: 249.35
    depth_sde_cm_std: 0.039527
    depth_mae_cm: 907.32
    depth_mae_cm_std: 0.13023
    pitch_aae_deg: 73.896
    pitch_aae_deg_std: 0.012192
    elevator_iaci_deg_s: 57.195
    elevator_iaci_deg_s_std: 0.0075773
    elevator_sdci_deg: 0.21264
    elevator_sdci_deg_std: 7.4826e-05
    slew_deg_s: 0.032985
    slew_deg_s_std: 0.00082627
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 481.23
    - 481.39
    - 481.44
    - 481.29
    - 481.24
    - 481.33
    - 481.47
    - 481.39
    - 481.42
    - 481.08
    seeds_slew_deg_s:
    - 0.033322
    - 0.03428
    - 0.031993
    - 0.032089
    - 0.033653
    - 0.03413
    - 0.033274
    - 0.032792
    - 0.032104
    - 0.032212
- guidance:
    tf: 30.72
    lookahead: 17.33
  controller:
    kp: 0.003782
    ki: 7.796e-05
    kd: 0.002829
  tuning:
    f1_depth_aae_cm: 680.38
    f2_slew_deg_s: 0.05776
    violation: 0.0
  evaluation:
    depth_aae_cm: 414.68
    depth_aae_cm_std: 0.73892
    depth_sde_cm: 213.62
    depth_sde_cm_std: 0.053357
    depth_mae_cm: 785.09
    depth_mae_cm_std: 0.35764
    pitch_aae_deg: 83.469
    pitch_aae_deg_std: 0.099622
    elevator_iaci_deg_s: 51.041
    elevator_iaci_deg_s_std: 0.040588
    elevator_sdci_deg: 0.24426
    elevator_sdci_deg_std: 0.00024946
    slew_deg_s: 0.056098
    slew_deg_s_std: 0.0017315
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 414.48
    - 415.57
    - 416.13
    - 414.66
    - 413.75
    - 414.48
    - 415.17
    - 414.6
    - 414.39
    - 413.55
    seeds_slew_deg_s:
    - 0.056901
    - 0.059624
    - 0.054269
    - 0.053869
    - 0.056222
    - 0.057439
    - 0.056771
    - 0.056933
    - 0.054043
    - 0.054912
- guidance:
    tf: 28.07
    lookahead: 19.56
  controller:
    kp: 0.004182
    ki: 7.796e-05
    kd: 0.002796
  tuning:
    f1_depth_aae_cm: 633.44
    f2_slew_deg_s: 0.058088
    violation: 0.0
  evaluation:
    depth_aae_cm: 370.7
    depth_aae_cm_std: 0.72255
    depth_sde_cm: 197.48
    depth_sde_cm_std: 0.072284
    depth_mae_cm: 711.72
    depth_mae_cm_std: 0.36696
    pitch_aae_deg: 85.104
    pitch_aae_deg_std: 0.10693
    elevator_iaci_deg_s: 48.011
    elevator_iaci_deg_s_std: 0.045685
    elevator_sdci_deg: 0.25891
    elevator_sdci_deg_std: 0.00028553
    slew_deg_s: 0.056179
    slew_deg_s_std: 0.0017087
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 370.46
    - 371.6
    - 372.12
    - 370.68
    - 369.78
    - 370.47
    - 371.17
    - 370.67
    - 370.48
    - 369.61
    seeds_slew_deg_s:
    - 0.056986
    - 0.059582
    - 0.054341
    - 0.053988
    - 0.056373
    - 0.057567
    - 0.056901
    - 0.056948
    - 0.054102
    - 0.054998
- guidance:
    tf: 25.58
    lookahead: 17.33
  controller:
    kp: 0.003782
    ki: 7.33e-05
    kd: 0.002829
  tuning:
    f1_depth_aae_cm: 612.15
    f2_slew_deg_s: 0.058492
    violation: 0.0
  evaluation:
    depth_aae_cm: 346.52
    depth_aae_cm_std: 0.67215
    depth_sde_cm: 191.29
    depth_sde_cm_std: 0.071246
    depth_mae_cm: 677.39
    depth_mae_cm_std: 0.33348
    pitch_aae_deg: 94.582
    pitch_aae_deg_std: 0.11668
    elevator_iaci_deg_s: 46.809
    elevator_iaci_deg_s_std: 0.04519
    elevator_sdci_deg: 0.26237
    elevator_sdci_deg_std: 0.00028972
    slew_deg_s: 0.056316
    slew_deg_s_std: 0.0017279
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 346.33
    - 347.36
    - 347.84
    - 346.49
    - 345.7
    - 346.31
    - 346.98
    - 346.46
    - 346.28
    - 345.5
    seeds_slew_deg_s:
    - 0.057166
    - 0.059785
    - 0.054478
    - 0.05406
    - 0.056415
    - 0.057677
    - 0.057016
    - 0.057149
    - 0.054265
    - 0.055145
- guidance:
    tf: 46.25
    lookahead: 0.9846
  controller:
    kp: 0.001121
    ki: 7.308e-05
    kd: 0.00285
  tuning:
    f1_depth_aae_cm: 539.08
    f2_slew_deg_s: 0.058537
    violation: 0.0
  evaluation:
    depth_aae_cm: 295.7
    depth_aae_cm_std: 0.24022
    depth_sde_cm: 213.03
    depth_sde_cm_std: 0.034482
    depth_mae_cm: 658.25
    depth_mae_cm_std: 0.13326
    pitch_aae_deg: 120.46
    pitch_aae_deg_std: 0.086386
    elevator_iaci_deg_s: 50.089
    elevator_iaci_deg_s_std: 0.019681
    elevator_sdci_deg: 0.22249
    elevator_sdci_deg_std: 0.0001522
    slew_deg_s: 0.05606
    slew_deg_s_std: 0.0018385
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 295.73
    - 295.99
    - 296.12
    - 295.67
    - 295.48
    - 295.62
    - 295.94
    - 295.61
    - 295.58
    - 295.28
    seeds_slew_deg_s:
    - 0.05747
    - 0.059664
    - 0.053768
    - 0.053242
    - 0.055252
    - 0.057292
    - 0.05685
    - 0.056949
    - 0.054911
    - 0.055203
- guidance:
    tf: 27.36
    lookahead: 6.398
  controller:
    kp: 0.004157
    ki: 5.537e-05
    kd: 0.002823
  tuning:
    f1_depth_aae_cm: 537.06
    f2_slew_deg_s: 0.059685
    violation: 0.0
  evaluation:
    depth_aae_cm: 340.66
    depth_aae_cm_std: 0.20321
    depth_sde_cm: 193.51
    depth_sde_cm_std: 0.047869
    depth_mae_cm: 666.67
    depth_mae_cm_std: 0.13537
    pitch_aae_deg: 100.18
    pitch_aae_deg_std: 0.04178
    elevator_iaci_deg_s: 46.533
    elevator_iaci_deg_s_std: 0.016055
    elevator_sdci_deg: 0.28666
    elevator_sdci_deg_std: 0.0001142
    slew_deg_s: 0.057638
    slew_deg_s_std: 0.0017129
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 340.59
    - 340.88
    - 340.98
    - 340.62
    - 340.48
    - 340.59
    - 340.9
    - 340.65
    - 340.66
    - 340.26
    seeds_slew_deg_s:
    - 0.058528
    - 0.060909
    - 0.05575
    - 0.055366
    - 0.057667
    - 0.059285
    - 0.058464
    - 0.058286
    - 0.055647
    - 0.056481
- guidance:
    tf: 6.838
    lookahead: 6.584
  controller:
    kp: 0.006513
    ki: 6.941e-05
    kd: 0.001359
  tuning:
    f1_depth_aae_cm: 164.12
    f2_slew_deg_s: 0.084975
    violation: 0.0
  evaluation:
    depth_aae_cm: 123.71
    depth_aae_cm_std: 0.016296
    depth_sde_cm: 129.3
    depth_sde_cm_std: 0.020805
    depth_mae_cm: 299.47
    depth_mae_cm_std: 0.064771
    pitch_aae_deg: 135.39
    pitch_aae_deg_std: 0.029649
    elevator_iaci_deg_s: 48.926
    elevator_iaci_deg_s_std: 0.012072
    elevator_sdci_deg: 0.86681
    elevator_sdci_deg_std: 0.00016786
    slew_deg_s: 0.075314
    slew_deg_s_std: 0.00064321
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 123.72
    - 123.71
    - 123.72
    - 123.7
    - 123.69
    - 123.72
    - 123.7
    - 123.7
    - 123.69
    - 123.74
    seeds_slew_deg_s:
    - 0.074963
    - 0.075658
    - 0.07494
    - 0.074604
    - 0.07598
    - 0.075035
    - 0.07448
    - 0.075377
    - 0.07537
    - 0.076738
- guidance:
    tf: 6.349
    lookahead: 19.89
  controller:
    kp: 0.01082
    ki: 1.045e-05
    kd: 0.005783
  tuning:
    f1_depth_aae_cm: 118.7
    f2_slew_deg_s: 0.1438
    violation: 0.0
  evaluation:
    depth_aae_cm: 95.914
    depth_aae_cm_std: 0.042929
    depth_sde_cm: 107.33
    depth_sde_cm_std: 0.052424
    depth_mae_cm: 231.83
    depth_mae_cm_std: 0.13558
    pitch_aae_deg: 92.265
    pitch_aae_deg_std: 0.027706
    elevator_iaci_deg_s: 35.111
    elevator_iaci_deg_s_std: 0.028296
    elevator_sdci_deg: 0.65206
    elevator_sdci_deg_std: 0.00055504
    slew_deg_s: 0.14208
    slew_deg_s_std: 0.002268
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 95.931
    - 95.886
    - 95.859
    - 95.964
    - 95.933
    - 95.98
    - 95.863
    - 95.858
    - 95.917
    - 95.952
    seeds_slew_deg_s:
    - 0.14322
    - 0.14662
    - 0.13947
    - 0.13927
    - 0.14387
    - 0.14345
    - 0.14084
    - 0.14286
    - 0.13934
    - 0.14183
- guidance:
    tf: 3.128
    lookahead: 13.79
  controller:
    kp: 0.002442
    ki: 2.743e-05
    kd: 0.01917
  tuning:
    f1_depth_aae_cm: 85.98
    f2_slew_deg_s: 0.3957
    violation: 0.0
  evaluation:
    depth_aae_cm: 82.679
    depth_aae_cm_std: 0.05132
    depth_sde_cm: 91.911
    depth_sde_cm_std: 0.050841
    depth_mae_cm: 187.46
    depth_mae_cm_std: 0.23487
    pitch_aae_deg: 265.85
    pitch_aae_deg_std: 0.058693
    elevator_iaci_deg_s: 37.506
    elevator_iaci_deg_s_std: 0.032484
    elevator_sdci_deg: 0.65091
    elevator_sdci_deg_std: 0.00037799
    slew_deg_s: 0.39411
    slew_deg_s_std: 0.01444
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 82.742
    - 82.628
    - 82.595
    - 82.658
    - 82.723
    - 82.682
    - 82.615
    - 82.751
    - 82.684
    - 82.711
    seeds_slew_deg_s:
    - 0.40489
    - 0.419
    - 0.3806
    - 0.38009
    - 0.38064
    - 0.41396
    - 0.39515
    - 0.39915
    - 0.37496
    - 0.39269
- guidance:
    tf: 16.31
    lookahead: 19.95
  controller:
    kp: 0.3726
    ki: 0.001721
    kd: 0.06846
  tuning:
    f1_depth_aae_cm: 12.726
    f2_slew_deg_s: 2.0953
    violation: 0.0
  evaluation:
    depth_aae_cm: 13.545
    depth_aae_cm_std: 0.081645
    depth_sde_cm: 15.18
    depth_sde_cm_std: 0.095241
    depth_mae_cm: 26.852
    depth_mae_cm_std: 0.49576
    pitch_aae_deg: 4.8024
    pitch_aae_deg_std: 0.027475
    elevator_iaci_deg_s: 118.22
    elevator_iaci_deg_s_std: 0.57881
    elevator_sdci_deg: 2.204
    elevator_sdci_deg_std: 0.0097118
    slew_deg_s: 2.1759
    slew_deg_s_std: 0.034648
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 13.394
    - 13.546
    - 13.553
    - 13.497
    - 13.436
    - 13.552
    - 13.581
    - 13.597
    - 13.696
    - 13.596
    seeds_slew_deg_s:
    - 2.1807
    - 2.2306
    - 2.1435
    - 2.1012
    - 2.1971
    - 2.2162
    - 2.1749
    - 2.1818
    - 2.1726
    - 2.1604
- guidance:
    tf: 15.79
    lookahead: 19.96
  controller:
    kp: 0.373
    ki: 0.0006868
    kd: 0.07967
  tuning:
    f1_depth_aae_cm: 12.197
    f2_slew_deg_s: 2.2062
    violation: 0.0
  evaluation:
    depth_aae_cm: 13.175
    depth_aae_cm_std: 0.082221
    depth_sde_cm: 14.801
    depth_sde_cm_std: 0.09734
    depth_mae_cm: 26.488
    depth_mae_cm_std: 0.36136
    pitch_aae_deg: 4.7625
    pitch_aae_deg_std: 0.014909
    elevator_iaci_deg_s: 115.42
    elevator_iaci_deg_s_std: 0.6083
    elevator_sdci_deg: 2.1682
    elevator_sdci_deg_std: 0.008224
    slew_deg_s: 2.2711
    slew_deg_s_std: 0.044176
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 13.041
    - 13.159
    - 13.241
    - 13.108
    - 13.039
    - 13.177
    - 13.227
    - 13.272
    - 13.257
    - 13.234
    seeds_slew_deg_s:
    - 2.2681
    - 2.3489
    - 2.247
    - 2.1875
    - 2.3193
    - 2.3056
    - 2.2556
    - 2.29
    - 2.2582
    - 2.231
- guidance:
    tf: 16.32
    lookahead: 19.96
  controller:
    kp: 0.3727
    ki: 0.001721
    kd: 0.08768
  tuning:
    f1_depth_aae_cm: 11.46
    f2_slew_deg_s: 2.2863
    violation: 0.0
  evaluation:
    depth_aae_cm: 12.605
    depth_aae_cm_std: 0.10184
    depth_sde_cm: 14.249
    depth_sde_cm_std: 0.10436
    depth_mae_cm: 25.917
    depth_mae_cm_std: 0.62565
    pitch_aae_deg: 4.6355
    pitch_aae_deg_std: 0.014397
    elevator_iaci_deg_s: 112.42
    elevator_iaci_deg_s_std: 0.63902
    elevator_sdci_deg: 2.1266
    elevator_sdci_deg_std: 0.011198
    slew_deg_s: 2.3571
    slew_deg_s_std: 0.049684
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 12.522
    - 12.555
    - 12.74
    - 12.491
    - 12.559
    - 12.519
    - 12.717
    - 12.796
    - 12.539
    - 12.616
    seeds_slew_deg_s:
    - 2.3338
    - 2.4544
    - 2.3653
    - 2.2684
    - 2.4072
    - 2.3591
    - 2.3471
    - 2.3949
    - 2.325
    - 2.3163
- guidance:
    tf: 16.19
    lookahead: 18.48
  controller:
    kp: 0.4521
    ki: 1.289e-05
    kd: 0.06951
  tuning:
    f1_depth_aae_cm: 10.045
    f2_slew_deg_s: 2.4331
    violation: 0.0
  evaluation:
    depth_aae_cm: 11.013
    depth_aae_cm_std: 0.065064
    depth_sde_cm: 12.238
    depth_sde_cm_std: 0.07612
    depth_mae_cm: 20.633
    depth_mae_cm_std: 0.26363
    pitch_aae_deg: 4.3999
    pitch_aae_deg_std: 0.039917
    elevator_iaci_deg_s: 126.28
    elevator_iaci_deg_s_std: 0.45958
    elevator_sdci_deg: 2.3923
    elevator_sdci_deg_std: 0.011894
    slew_deg_s: 2.5145
    slew_deg_s_std: 0.030731
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 11.066
    - 11.062
    - 11.097
    - 10.914
    - 10.956
    - 11.014
    - 10.948
    - 10.993
    - 10.964
    - 11.114
    seeds_slew_deg_s:
    - 2.5139
    - 2.5585
    - 2.5049
    - 2.4816
    - 2.5351
    - 2.5475
    - 2.5169
    - 2.5253
    - 2.446
    - 2.515
- guidance:
    tf: 15.79
    lookahead: 18.01
  controller:
    kp: 0.4704
    ki: 1.253e-05
    kd: 0.08768
  tuning:
    f1_depth_aae_cm: 9.1292
    f2_slew_deg_s: 2.6349
    violation: 0.0
  evaluation:
    depth_aae_cm: 10.12
    depth_aae_cm_std: 0.092806
    depth_sde_cm: 11.409
    depth_sde_cm_std: 0.11202
    depth_mae_cm: 23.963
    depth_mae_cm_std: 0.72201
    pitch_aae_deg: 4.0915
    pitch_aae_deg_std: 0.021488
    elevator_iaci_deg_s: 128.57
    elevator_iaci_deg_s_std: 0.99005
    elevator_sdci_deg: 2.4158
    elevator_sdci_deg_std: 0.016096
    slew_deg_s: 2.7163
    slew_deg_s_std: 0.057706
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 10.011
    - 10.158
    - 9.9312
    - 10.139
    - 10.074
    - 10.223
    - 10.184
    - 10.187
    - 10.065
    - 10.231
    seeds_slew_deg_s:
    - 2.6793
    - 2.8277
    - 2.6175
    - 2.6727
    - 2.7348
    - 2.7667
    - 2.7294
    - 2.7499
    - 2.6568
    - 2.7282
- guidance:
    tf: 15.79
    lookahead: 18.07
  controller:
    kp: 0.4834
    ki: 0.0001016
    kd: 0.08749
  tuning:
    f1_depth_aae_cm: 8.773
    f2_slew_deg_s: 2.6458
    violation: 0.0
  evaluation:
    depth_aae_cm: 9.7535
    depth_aae_cm_std: 0.10439
    depth_sde_cm: 11.07
    depth_sde_cm_std: 0.12754
    depth_mae_cm: 24.338
    depth_mae_cm_std: 0.62517
    pitch_aae_deg: 4.1216
    pitch_aae_deg_std: 0.020366
    elevator_iaci_deg_s: 129.95
    elevator_iaci_deg_s_std: 1.0538
    elevator_sdci_deg: 2.4684
    elevator_sdci_deg_std: 0.016182
    slew_deg_s: 2.754
    slew_deg_s_std: 0.04189
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 9.524
    - 9.7432
    - 9.6819
    - 9.8162
    - 9.7442
    - 9.7921
    - 9.9491
    - 9.8265
    - 9.7095
    - 9.7483
    seeds_slew_deg_s:
    - 2.7725
    - 2.8534
    - 2.7702
    - 2.7092
    - 2.7819
    - 2.7177
    - 2.7589
    - 2.7247
    - 2.7418
    - 2.71
- guidance:
    tf: 16.16
    lookahead: 18.75
  controller:
    kp: 0.4485
    ki: 1.107e-05
    kd: 0.1101
  tuning:
    f1_depth_aae_cm: 8.5718
    f2_slew_deg_s: 2.7491
    violation: 0.0
  evaluation:
    depth_aae_cm: 9.4058
    depth_aae_cm_std: 0.090587
    depth_sde_cm: 10.636
    depth_sde_cm_std: 0.11037
    depth_mae_cm: 21.877
    depth_mae_cm_std: 0.81791
    pitch_aae_deg: 3.8674
    pitch_aae_deg_std: 0.023316
    elevator_iaci_deg_s: 115.37
    elevator_iaci_deg_s_std: 0.87901
    elevator_sdci_deg: 2.1769
    elevator_sdci_deg_std: 0.01684
    slew_deg_s: 2.8189
    slew_deg_s_std: 0.084576
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 9.3452
    - 9.5099
    - 9.2559
    - 9.4382
    - 9.3041
    - 9.5279
    - 9.4317
    - 9.4611
    - 9.3062
    - 9.4774
    seeds_slew_deg_s:
    - 2.8045
    - 3.0051
    - 2.6797
    - 2.7821
    - 2.8196
    - 2.8928
    - 2.8398
    - 2.8464
    - 2.7263
    - 2.7926
- guidance:
    tf: 18.74
    lookahead: 18.01
  controller:
    kp: 0.4704
    ki: 1.253e-05
    kd: 0.1376
  tuning:
    f1_depth_aae_cm: 7.0566
    f2_slew_deg_s: 3.0871
    violation: 0.0
  evaluation:
    depth_aae_cm: 7.031
    depth_aae_cm_std: 0.060618
    depth_sde_cm: 7.9624
    depth_sde_cm_std: 0.072516
    depth_mae_cm: 16.12
    depth_mae_cm_std: 0.59261
    pitch_aae_deg: 3.2804
    pitch_aae_deg_std: 0.010624
    elevator_iaci_deg_s: 96.517
    elevator_iaci_deg_s_std: 0.69903
    elevator_sdci_deg: 1.8618
    elevator_sdci_deg_std: 0.010401
    slew_deg_s: 3.1239
    slew_deg_s_std: 0.087273
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 7.1021
    - 7.0261
    - 6.9405
    - 7.0064
    - 7.0484
    - 6.985
    - 6.9373
    - 7.075
    - 7.0662
    - 7.1233
    seeds_slew_deg_s:
    - 3.1785
    - 3.3039
    - 3.0546
    - 3.0272
    - 3.1475
    - 3.1725
    - 3.108
    - 3.1766
    - 2.9855
    - 3.0847
- guidance:
    tf: 15.79
    lookahead: 19.82
  controller:
    kp: 0.6153
    ki: 0.0006868
    kd: 0.08768
  tuning:
    f1_depth_aae_cm: 6.6267
    f2_slew_deg_s: 3.1377
    violation: 0.0
  evaluation:
    depth_aae_cm: 7.0348
    depth_aae_cm_std: 0.068288
    depth_sde_cm: 7.8967
    depth_sde_cm_std: 0.077368
    depth_mae_cm: 15.018
    depth_mae_cm_std: 0.7253
    pitch_aae_deg: 3.2614
    pitch_aae_deg_std: 0.030938
    elevator_iaci_deg_s: 137.77
    elevator_iaci_deg_s_std: 0.71267
    elevator_sdci_deg: 2.5972
    elevator_sdci_deg_std: 0.018143
    slew_deg_s: 3.2333
    slew_deg_s_std: 0.039711
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 6.9973
    - 7.016
    - 6.9361
    - 7.1767
    - 7.0536
    - 6.9811
    - 7.1285
    - 7.0184
    - 7.0535
    - 6.9864
    seeds_slew_deg_s:
    - 3.2643
    - 3.3228
    - 3.2446
    - 3.2162
    - 3.2147
    - 3.2117
    - 3.2155
    - 3.2616
    - 3.1701
    - 3.2119
- guidance:
    tf: 16.19
    lookahead: 18.48
  controller:
    kp: 0.6132
    ki: 1.24e-05
    kd: 0.1046
  tuning:
    f1_depth_aae_cm: 6.0799
    f2_slew_deg_s: 3.1631
    violation: 0.0
  evaluation:
    depth_aae_cm: 6.4872
    depth_aae_cm_std: 0.062213
    depth_sde_cm: 7.3271
    depth_sde_cm_std: 0.072448
    depth_mae_cm: 15.866
    depth_mae_cm_std: 0.89056
    pitch_aae_deg: 3.1448
    pitch_aae_deg_std: 0.016787
    elevator_iaci_deg_s: 130.38
    elevator_iaci_deg_s_std: 1.3278
    elevator_sdci_deg: 2.4775
    elevator_sdci_deg_std: 0.018711
    slew_deg_s: 3.3113
    slew_deg_s_std: 0.058733
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 6.5483
    - 6.4678
    - 6.4517
    - 6.5795
    - 6.3634
    - 6.4226
    - 6.519
    - 6.4617
    - 6.5373
    - 6.5209
    seeds_slew_deg_s:
    - 3.3132
    - 3.3939
    - 3.2873
    - 3.239
    - 3.3191
    - 3.4153
    - 3.3027
    - 3.3543
    - 3.2502
    - 3.2383
- guidance:
    tf: 18.49
    lookahead: 18.25
  controller:
    kp: 0.5188
    ki: 2.871e-05
    kd: 0.1607
  tuning:
    f1_depth_aae_cm: 5.7537
    f2_slew_deg_s: 3.5004
    violation: 0.0
  evaluation:
    depth_aae_cm: 5.5826
    depth_aae_cm_std: 0.088658
    depth_sde_cm: 6.475
    depth_sde_cm_std: 0.12753
    depth_mae_cm: 16.336
    depth_mae_cm_std: 0.75326
    pitch_aae_deg: 2.9509
    pitch_aae_deg_std: 0.025315
    elevator_iaci_deg_s: 96.433
    elevator_iaci_deg_s_std: 0.92747
    elevator_sdci_deg: 1.8795
    elevator_sdci_deg_std: 0.017243
    slew_deg_s: 3.5421
    slew_deg_s_std: 0.098034
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 5.4515
    - 5.5844
    - 5.5399
    - 5.4823
    - 5.5947
    - 5.7892
    - 5.6092
    - 5.6507
    - 5.546
    - 5.5778
    seeds_slew_deg_s:
    - 3.5647
    - 3.7752
    - 3.4593
    - 3.4283
    - 3.5668
    - 3.6239
    - 3.53
    - 3.5333
    - 3.428
    - 3.512
- guidance:
    tf: 17.82
    lookahead: 14.17
  controller:
    kp: 0.6175
    ki: 1.953e-05
    kd: 0.1454
  tuning:
    f1_depth_aae_cm: 5.4403
    f2_slew_deg_s: 3.62
    violation: 0.0
  evaluation:
    depth_aae_cm: 5.3126
    depth_aae_cm_std: 0.053503
    depth_sde_cm: 6.0804
    depth_sde_cm_std: 0.06934
    depth_mae_cm: 15.092
    depth_mae_cm_std: 0.60328
    pitch_aae_deg: 2.7242
    pitch_aae_deg_std: 0.01975
    elevator_iaci_deg_s: 117.09
    elevator_iaci_deg_s_std: 0.64516
    elevator_sdci_deg: 2.2275
    elevator_sdci_deg_std: 0.0093229
    slew_deg_s: 3.6381
    slew_deg_s_std: 0.089775
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 5.3002
    - 5.3396
    - 5.3946
    - 5.2596
    - 5.2615
    - 5.3653
    - 5.2529
    - 5.2435
    - 5.3766
    - 5.3325
    seeds_slew_deg_s:
    - 3.6188
    - 3.8555
    - 3.5361
    - 3.5815
    - 3.6221
    - 3.7078
    - 3.6374
    - 3.6905
    - 3.5433
    - 3.5879
- guidance:
    tf: 18.49
    lookahead: 18.25
  controller:
    kp: 0.6177
    ki: 2.871e-05
    kd: 0.1607
  tuning:
    f1_depth_aae_cm: 4.6219
    f2_slew_deg_s: 3.6626
    violation: 0.0
  evaluation:
    depth_aae_cm: 4.3505
    depth_aae_cm_std: 0.14189
    depth_sde_cm: 5.0027
    depth_sde_cm_std: 0.1964
    depth_mae_cm: 11.756
    depth_mae_cm_std: 1.24
    pitch_aae_deg: 2.5284
    pitch_aae_deg_std: 0.044269
    elevator_iaci_deg_s: 103.07
    elevator_iaci_deg_s_std: 2.1096
    elevator_sdci_deg: 1.9878
    elevator_sdci_deg_std: 0.037767
    slew_deg_s: 3.7351
    slew_deg_s_std: 0.094976
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 4.2673
    - 4.2808
    - 4.2229
    - 4.5007
    - 4.2789
    - 4.5618
    - 4.5865
    - 4.318
    - 4.1403
    - 4.3481
    seeds_slew_deg_s:
    - 3.787
    - 3.9082
    - 3.679
    - 3.6203
    - 3.6883
    - 3.837
    - 3.7938
    - 3.7753
    - 3.6009
    - 3.6607
- guidance:
    tf: 16.46
    lookahead: 15.31
  controller:
    kp: 0.6175
    ki: 3.265e-05
    kd: 0.1755
  tuning:
    f1_depth_aae_cm: 4.3042
    f2_slew_deg_s: 3.9287
    violation: 0.0
  evaluation:
    depth_aae_cm: 4.4707
    depth_aae_cm_std: 0.14589
    depth_sde_cm: 5.1467
    depth_sde_cm_std: 0.19474
    depth_mae_cm: 12.632
    depth_mae_cm_std: 1.0979
    pitch_aae_deg: 2.566
    pitch_aae_deg_std: 0.041541
    elevator_iaci_deg_s: 106.63
    elevator_iaci_deg_s_std: 2.1675
    elevator_sdci_deg: 2.06
    elevator_sdci_deg_std: 0.043295
    slew_deg_s: 3.9959
    slew_deg_s_std: 0.10611
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 4.3506
    - 4.3845
    - 4.3534
    - 4.6665
    - 4.4708
    - 4.6712
    - 4.6889
    - 4.4584
    - 4.2537
    - 4.4084
    seeds_slew_deg_s:
    - 4.0654
    - 4.1711
    - 3.9388
    - 3.8686
    - 3.9726
    - 4.1129
    - 4.056
    - 4.0435
    - 3.8251
    - 3.9046
- guidance:
    tf: 15.5
    lookahead: 18.25
  controller:
    kp: 0.8051
    ki: 3.015e-05
    kd: 0.1587
  tuning:
    f1_depth_aae_cm: 3.3766
    f2_slew_deg_s: 4.2009
    violation: 0.0
  evaluation:
    depth_aae_cm: 3.8088
    depth_aae_cm_std: 0.084936
    depth_sde_cm: 4.3694
    depth_sde_cm_std: 0.10232
    depth_mae_cm: 11.419
    depth_mae_cm_std: 0.57616
    pitch_aae_deg: 2.246
    pitch_aae_deg_std: 0.027614
    elevator_iaci_deg_s: 129.21
    elevator_iaci_deg_s_std: 2.1273
    elevator_sdci_deg: 2.464
    elevator_sdci_deg_std: 0.031767
    slew_deg_s: 4.333
    slew_deg_s_std: 0.096393
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 3.7154
    - 3.7108
    - 3.7186
    - 3.8937
    - 3.6914
    - 3.8994
    - 3.9172
    - 3.8371
    - 3.8434
    - 3.8611
    seeds_slew_deg_s:
    - 4.2624
    - 4.5048
    - 4.2539
    - 4.2596
    - 4.3389
    - 4.4757
    - 4.3681
    - 4.4005
    - 4.2515
    - 4.2149
- guidance:
    tf: 16.5
    lookahead: 18.74
  controller:
    kp: 0.7067
    ki: 1.779e-05
    kd: 0.2109
  tuning:
    f1_depth_aae_cm: 3.0837
    f2_slew_deg_s: 4.4965
    violation: 0.0
  evaluation:
    depth_aae_cm: 2.8719
    depth_aae_cm_std: 0.085085
    depth_sde_cm: 3.3718
    depth_sde_cm_std: 0.094238
    depth_mae_cm: 9.6067
    depth_mae_cm_std: 0.67466
    pitch_aae_deg: 1.9679
    pitch_aae_deg_std: 0.021094
    elevator_iaci_deg_s: 92.148
    elevator_iaci_deg_s_std: 2.4848
    elevator_sdci_deg: 1.8037
    elevator_sdci_deg_std: 0.041811
    slew_deg_s: 4.5477
    slew_deg_s_std: 0.14246
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 2.9616
    - 2.8392
    - 2.9503
    - 2.7355
    - 2.9065
    - 2.8414
    - 2.7522
    - 2.8069
    - 2.9373
    - 2.9884
    seeds_slew_deg_s:
    - 4.5678
    - 4.866
    - 4.4315
    - 4.4001
    - 4.5797
    - 4.6578
    - 4.5782
    - 4.5361
    - 4.3203
    - 4.5395
- guidance:
    tf: 15.64
    lookahead: 19.21
  controller:
    kp: 0.7227
    ki: 9.935e-05
    kd: 0.2273
  tuning:
    f1_depth_aae_cm: 2.3476
    f2_slew_deg_s: 4.7349
    violation: 0.0
  evaluation:
    depth_aae_cm: 2.765
    depth_aae_cm_std: 0.10029
    depth_sde_cm: 3.2597
    depth_sde_cm_std: 0.11659
    depth_mae_cm: 9.8463
    depth_mae_cm_std: 0.5513
    pitch_aae_deg: 1.9532
    pitch_aae_deg_std: 0.025174
    elevator_iaci_deg_s: 92.566
    elevator_iaci_deg_s_std: 1.7333
    elevator_sdci_deg: 1.8218
    elevator_sdci_deg_std: 0.023993
    slew_deg_s: 4.8511
    slew_deg_s_std: 0.14918
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 2.7655
    - 2.6317
    - 2.6234
    - 2.8224
    - 2.6025
    - 2.8804
    - 2.8689
    - 2.806
    - 2.8155
    - 2.8337
    seeds_slew_deg_s:
    - 4.8102
    - 5.2019
    - 4.7119
    - 4.7684
    - 4.8374
    - 4.9983
    - 4.8717
    - 4.9103
    - 4.712
    - 4.6886
- guidance:
    tf: 13.05
    lookahead: 14.13
  controller:
    kp: 0.8287
    ki: 0.0006405
    kd: 0.3176
  tuning:
    f1_depth_aae_cm: 1.7056
    f2_slew_deg_s: 6.3635
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.5875
    depth_aae_cm_std: 0.091895
    depth_sde_cm: 1.9299
    depth_sde_cm_std: 0.11459
    depth_mae_cm: 6.4655
    depth_mae_cm_std: 0.64786
    pitch_aae_deg: 1.5481
    pitch_aae_deg_std: 0.025472
    elevator_iaci_deg_s: 81.923
    elevator_iaci_deg_s_std: 3.0597
    elevator_sdci_deg: 1.6763
    elevator_sdci_deg_std: 0.050545
    slew_deg_s: 6.3972
    slew_deg_s_std: 0.22321
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.538
    - 1.4595
    - 1.5627
    - 1.7625
    - 1.6168
    - 1.6575
    - 1.5111
    - 1.6021
    - 1.6884
    - 1.4762
    seeds_slew_deg_s:
    - 6.3417
    - 6.8988
    - 6.2776
    - 6.2194
    - 6.5275
    - 6.5973
    - 6.3754
    - 6.4586
    - 6.1075
    - 6.1682
- guidance:
    tf: 13.59
    lookahead: 14.13
  controller:
    kp: 0.8287
    ki: 0.0006405
    kd: 0.4229
  tuning:
    f1_depth_aae_cm: 1.2739
    f2_slew_deg_s: 8.2967
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.91883
    depth_aae_cm_std: 0.046139
    depth_sde_cm: 1.2477
    depth_sde_cm_std: 0.0926
    depth_mae_cm: 4.4432
    depth_mae_cm_std: 0.60242
    pitch_aae_deg: 1.412
    pitch_aae_deg_std: 0.034855
    elevator_iaci_deg_s: 76.451
    elevator_iaci_deg_s_std: 2.8015
    elevator_sdci_deg: 1.5643
    elevator_sdci_deg_std: 0.05166
    slew_deg_s: 8.2797
    slew_deg_s_std: 0.2932
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.92813
    - 0.81186
    - 0.92827
    - 0.98984
    - 0.91288
    - 0.86535
    - 0.94385
    - 0.94791
    - 0.93179
    - 0.92841
    seeds_slew_deg_s:
    - 8.2399
    - 8.9937
    - 8.1118
    - 8.0778
    - 8.3578
    - 8.4193
    - 8.3594
    - 8.3637
    - 7.8849
    - 7.9892
- guidance:
    tf: 9.592
    lookahead: 14.13
  controller:
    kp: 0.8287
    ki: 0.001079
    kd: 0.4229
  tuning:
    f1_depth_aae_cm: 1.0001
    f2_slew_deg_s: 8.3412
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.0456
    depth_aae_cm_std: 0.11517
    depth_sde_cm: 1.3342
    depth_sde_cm_std: 0.091553
    depth_mae_cm: 4.4586
    depth_mae_cm_std: 0.69824
    pitch_aae_deg: 1.4433
    pitch_aae_deg_std: 0.030804
    elevator_iaci_deg_s: 82.813
    elevator_iaci_deg_s_std: 2.1432
    elevator_sdci_deg: 1.703
    elevator_sdci_deg_std: 0.045695
    slew_deg_s: 8.3775
    slew_deg_s_std: 0.29046
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.1763
    - 0.86108
    - 1.1352
    - 1.1429
    - 0.95037
    - 0.87309
    - 1.0921
    - 1.1473
    - 1.1185
    - 0.95966
    seeds_slew_deg_s:
    - 8.4025
    - 9.0674
    - 8.1649
    - 8.1932
    - 8.3825
    - 8.5124
    - 8.5003
    - 8.4844
    - 7.976
    - 8.0912
- guidance:
    tf: 7.126
    lookahead: 16.16
  controller:
    kp: 0.6364
    ki: 7.936e-05
    kd: 0.4896
  tuning:
    f1_depth_aae_cm: 0.90751
    f2_slew_deg_s: 9.6449
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.91361
    depth_aae_cm_std: 0.11538
    depth_sde_cm: 1.2206
    depth_sde_cm_std: 0.14614
    depth_mae_cm: 3.963
    depth_mae_cm_std: 0.85107
    pitch_aae_deg: 1.8609
    pitch_aae_deg_std: 0.051065
    elevator_iaci_deg_s: 85.244
    elevator_iaci_deg_s_std: 2.8484
    elevator_sdci_deg: 1.7575
    elevator_sdci_deg_std: 0.064246
    slew_deg_s: 9.6536
    slew_deg_s_std: 0.36769
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.94283
    - 0.78385
    - 0.78147
    - 1.0774
    - 0.96244
    - 0.94258
    - 0.90646
    - 1.1145
    - 0.87114
    - 0.75333
    seeds_slew_deg_s:
    - 9.5972
    - 10.539
    - 9.4374
    - 9.4594
    - 9.697
    - 9.8619
    - 9.7716
    - 9.7463
    - 9.1024
    - 9.324
- guidance:
    tf: 7.101
    lookahead: 19.96
  controller:
    kp: 0.8724
    ki: 0.0001125
    kd: 0.4977
  tuning:
    f1_depth_aae_cm: 0.88818
    f2_slew_deg_s: 9.97
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.94526
    depth_aae_cm_std: 0.064103
    depth_sde_cm: 1.1964
    depth_sde_cm_std: 0.063725
    depth_mae_cm: 3.8846
    depth_mae_cm_std: 0.29888
    pitch_aae_deg: 1.3989
    pitch_aae_deg_std: 0.036122
    elevator_iaci_deg_s: 94.695
    elevator_iaci_deg_s_std: 4.7685
    elevator_sdci_deg: 1.947
    elevator_sdci_deg_std: 0.079701
    slew_deg_s: 9.9798
    slew_deg_s_std: 0.37994
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.91488
    - 0.86035
    - 1.0473
    - 1.0123
    - 0.95607
    - 0.86907
    - 1.0383
    - 0.90935
    - 0.94669
    - 0.89838
    seeds_slew_deg_s:
    - 9.9033
    - 10.91
    - 9.839
    - 9.7644
    - 10.016
    - 10.145
    - 10.152
    - 10.008
    - 9.3833
    - 9.6769
- guidance:
    tf: 7.557
    lookahead: 17.99
  controller:
    kp: 0.6302
    ki: 0.0001087
    kd: 0.5168
  tuning:
    f1_depth_aae_cm: 0.88764
    f2_slew_deg_s: 10.218
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.82227
    depth_aae_cm_std: 0.071416
    depth_sde_cm: 1.1031
    depth_sde_cm_std: 0.098112
    depth_mae_cm: 3.5212
    depth_mae_cm_std: 0.64195
    pitch_aae_deg: 1.8418
    pitch_aae_deg_std: 0.033987
    elevator_iaci_deg_s: 87.737
    elevator_iaci_deg_s_std: 3.2944
    elevator_sdci_deg: 1.8061
    elevator_sdci_deg_std: 0.068971
    slew_deg_s: 10.214
    slew_deg_s_std: 0.39547
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.82519
    - 0.70702
    - 0.73734
    - 0.91697
    - 0.84277
    - 0.82284
    - 0.888
    - 0.93273
    - 0.76766
    - 0.78219
    seeds_slew_deg_s:
    - 10.135
    - 11.194
    - 10.017
    - 9.9999
    - 10.274
    - 10.407
    - 10.334
    - 10.275
    - 9.6321
    - 9.874
- guidance:
    tf: 7.488
    lookahead: 17.67
  controller:
    kp: 0.7409
    ki: 3.196e-05
    kd: 0.5365
  tuning:
    f1_depth_aae_cm: 0.78851
    f2_slew_deg_s: 10.704
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.75284
    depth_aae_cm_std: 0.059781
    depth_sde_cm: 1.0038
    depth_sde_cm_std: 0.074859
    depth_mae_cm: 3.3721
    depth_mae_cm_std: 0.43506
    pitch_aae_deg: 1.5897
    pitch_aae_deg_std: 0.033032
    elevator_iaci_deg_s: 93.371
    elevator_iaci_deg_s_std: 3.6535
    elevator_sdci_deg: 1.9209
    elevator_sdci_deg_std: 0.073662
    slew_deg_s: 10.697
    slew_deg_s_std: 0.41502
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.79655
    - 0.6258
    - 0.74105
    - 0.84834
    - 0.75953
    - 0.68446
    - 0.79018
    - 0.79653
    - 0.75328
    - 0.73269
    seeds_slew_deg_s:
    - 10.621
    - 11.724
    - 10.517
    - 10.458
    - 10.776
    - 10.875
    - 10.828
    - 10.749
    - 10.074
    - 10.343
- guidance:
    tf: 5.661
    lookahead: 14.4
  controller:
    kp: 0.7946
    ki: 0.000107
    kd: 0.6378
  tuning:
    f1_depth_aae_cm: 0.71759
    f2_slew_deg_s: 13.239
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.70363
    depth_aae_cm_std: 0.062407
    depth_sde_cm: 0.91585
    depth_sde_cm_std: 0.064678
    depth_mae_cm: 2.9047
    depth_mae_cm_std: 0.46925
    pitch_aae_deg: 1.4789
    pitch_aae_deg_std: 0.038137
    elevator_iaci_deg_s: 116.1
    elevator_iaci_deg_s_std: 5.5288
    elevator_sdci_deg: 2.395
    elevator_sdci_deg_std: 0.10744
    slew_deg_s: 13.218
    slew_deg_s_std: 0.55683
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.72841
    - 0.62313
    - 0.78595
    - 0.67517
    - 0.73216
    - 0.62134
    - 0.74796
    - 0.63981
    - 0.67862
    - 0.80371
    seeds_slew_deg_s:
    - 13.146
    - 14.595
    - 13.132
    - 12.87
    - 13.318
    - 13.331
    - 13.463
    - 13.156
    - 12.28
    - 12.893
- guidance:
    tf: 6.02
    lookahead: 17.46
  controller:
    kp: 1.045
    ki: 0.0003797
    kd: 0.6542
  tuning:
    f1_depth_aae_cm: 0.69595
    f2_slew_deg_s: 13.735
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.64375
    depth_aae_cm_std: 0.050814
    depth_sde_cm: 0.86949
    depth_sde_cm_std: 0.048373
    depth_mae_cm: 2.995
    depth_mae_cm_std: 0.37651
    pitch_aae_deg: 1.1349
    pitch_aae_deg_std: 0.03184
    elevator_iaci_deg_s: 122.4
    elevator_iaci_deg_s_std: 4.8579
    elevator_sdci_deg: 2.5348
    elevator_sdci_deg_std: 0.10713
    slew_deg_s: 13.689
    slew_deg_s_std: 0.54555
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.67488
    - 0.58917
    - 0.69699
    - 0.64552
    - 0.6759
    - 0.60615
    - 0.69214
    - 0.59249
    - 0.55681
    - 0.70746
    seeds_slew_deg_s:
    - 13.577
    - 15.033
    - 13.708
    - 13.281
    - 13.83
    - 13.818
    - 13.872
    - 13.686
    - 12.834
    - 13.253
- guidance:
    tf: 6.087
    lookahead: 19.17
  controller:
    kp: 0.9354
    ki: 7.422e-05
    kd: 0.6777
  tuning:
    f1_depth_aae_cm: 0.65799
    f2_slew_deg_s: 14.259
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.5993
    depth_aae_cm_std: 0.038897
    depth_sde_cm: 0.82318
    depth_sde_cm_std: 0.048614
    depth_mae_cm: 2.8191
    depth_mae_cm_std: 0.39607
    pitch_aae_deg: 1.2587
    pitch_aae_deg_std: 0.02961
    elevator_iaci_deg_s: 124.91
    elevator_iaci_deg_s_std: 5.2417
    elevator_sdci_deg: 2.5865
    elevator_sdci_deg_std: 0.11323
    slew_deg_s: 14.253
    slew_deg_s_std: 0.58329
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.61294
    - 0.53502
    - 0.6391
    - 0.60537
    - 0.62017
    - 0.56471
    - 0.64468
    - 0.55813
    - 0.56339
    - 0.64945
    seeds_slew_deg_s:
    - 14.099
    - 15.705
    - 14.262
    - 13.825
    - 14.451
    - 14.314
    - 14.459
    - 14.231
    - 13.337
    - 13.85
- guidance:
    tf: 6.087
    lookahead: 18.18
  controller:
    kp: 0.9354
    ki: 0.0002697
    kd: 0.7055
  tuning:
    f1_depth_aae_cm: 0.64006
    f2_slew_deg_s: 15.013
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.57874
    depth_aae_cm_std: 0.032702
    depth_sde_cm: 0.80357
    depth_sde_cm_std: 0.048422
    depth_mae_cm: 2.7815
    depth_mae_cm_std: 0.38219
    pitch_aae_deg: 1.2459
    pitch_aae_deg_std: 0.027141
    elevator_iaci_deg_s: 131.57
    elevator_iaci_deg_s_std: 5.6316
    elevator_sdci_deg: 2.7256
    elevator_sdci_deg_std: 0.12253
    slew_deg_s: 15.026
    slew_deg_s_std: 0.62415
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.58446
    - 0.51379
    - 0.60834
    - 0.59327
    - 0.60141
    - 0.55333
    - 0.62066
    - 0.54722
    - 0.55583
    - 0.60909
    seeds_slew_deg_s:
    - 14.838
    - 16.582
    - 15.066
    - 14.544
    - 15.281
    - 15.013
    - 15.256
    - 14.989
    - 14.063
    - 14.629
- guidance:
    tf: 6.002
    lookahead: 17.46
  controller:
    kp: 1.045
    ki: 3.198e-05
    kd: 0.7392
  tuning:
    f1_depth_aae_cm: 0.62806
    f2_slew_deg_s: 16.053
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.57043
    depth_aae_cm_std: 0.030155
    depth_sde_cm: 0.79998
    depth_sde_cm_std: 0.045197
    depth_mae_cm: 2.8506
    depth_mae_cm_std: 0.36897
    pitch_aae_deg: 1.1332
    pitch_aae_deg_std: 0.023997
    elevator_iaci_deg_s: 142.44
    elevator_iaci_deg_s_std: 6.0615
    elevator_sdci_deg: 2.9534
    elevator_sdci_deg_std: 0.13349
    slew_deg_s: 16.079
    slew_deg_s_std: 0.67016
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.57326
    - 0.51092
    - 0.59404
    - 0.58726
    - 0.60417
    - 0.56001
    - 0.60452
    - 0.54591
    - 0.53422
    - 0.58997
    seeds_slew_deg_s:
    - 15.841
    - 17.733
    - 16.217
    - 15.473
    - 16.408
    - 15.971
    - 16.332
    - 16.026
    - 15.092
    - 15.692
- guidance:
    tf: 5.389
    lookahead: 12.59
  controller:
    kp: 0.8164
    ki: 7.901e-05
    kd: 0.7941
  tuning:
    f1_depth_aae_cm: 0.62205
    f2_slew_deg_s: 17.807
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.54908
    depth_aae_cm_std: 0.025338
    depth_sde_cm: 0.74652
    depth_sde_cm_std: 0.040494
    depth_mae_cm: 2.4894
    depth_mae_cm_std: 0.34982
    pitch_aae_deg: 1.4203
    pitch_aae_deg_std: 0.027973
    elevator_iaci_deg_s: 155.52
    elevator_iaci_deg_s_std: 7.8785
    elevator_sdci_deg: 3.2233
    elevator_sdci_deg_std: 0.16678
    slew_deg_s: 17.831
    slew_deg_s_std: 0.8464
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.55527
    - 0.49715
    - 0.57222
    - 0.5698
    - 0.55837
    - 0.51866
    - 0.58247
    - 0.53639
    - 0.53558
    - 0.5649
    seeds_slew_deg_s:
    - 17.679
    - 19.925
    - 17.911
    - 17.177
    - 18.239
    - 17.436
    - 18.288
    - 17.564
    - 16.553
    - 17.542
- guidance:
    tf: 5.389
    lookahead: 14.15
  controller:
    kp: 0.823
    ki: 0.0001055
    kd: 0.797
  tuning:
    f1_depth_aae_cm: 0.62156
    f2_slew_deg_s: 17.9
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.54736
    depth_aae_cm_std: 0.024576
    depth_sde_cm: 0.7463
    depth_sde_cm_std: 0.0418
    depth_mae_cm: 2.5019
    depth_mae_cm_std: 0.3505
    pitch_aae_deg: 1.4073
    pitch_aae_deg_std: 0.027687
    elevator_iaci_deg_s: 156.53
    elevator_iaci_deg_s_std: 7.9272
    elevator_sdci_deg: 3.2445
    elevator_sdci_deg_std: 0.16803
    slew_deg_s: 17.93
    slew_deg_s_std: 0.84957
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.54992
    - 0.49562
    - 0.56693
    - 0.57016
    - 0.55538
    - 0.51932
    - 0.58261
    - 0.53783
    - 0.53633
    - 0.55952
    seeds_slew_deg_s:
    - 17.759
    - 20.025
    - 18.023
    - 17.252
    - 18.364
    - 17.51
    - 18.388
    - 17.662
    - 16.662
    - 17.654
- guidance:
    tf: 5.389
    lookahead: 12.79
  controller:
    kp: 0.8164
    ki: 7.901e-05
    kd: 0.7975
  tuning:
    f1_depth_aae_cm: 0.62136
    f2_slew_deg_s: 17.924
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.54779
    depth_aae_cm_std: 0.02484
    depth_sde_cm: 0.74556
    depth_sde_cm_std: 0.040848
    depth_mae_cm: 2.4904
    depth_mae_cm_std: 0.34891
    pitch_aae_deg: 1.4199
    pitch_aae_deg_std: 0.027839
    elevator_iaci_deg_s: 156.6
    elevator_iaci_deg_s_std: 7.9696
    elevator_sdci_deg: 3.2459
    elevator_sdci_deg_std: 0.16863
    slew_deg_s: 17.949
    slew_deg_s_std: 0.85462
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.55245
    - 0.49618
    - 0.56938
    - 0.56927
    - 0.5567
    - 0.51859
    - 0.58165
    - 0.53653
    - 0.53534
    - 0.56182
    seeds_slew_deg_s:
    - 17.793
    - 20.06
    - 18.034
    - 17.28
    - 18.37
    - 17.533
    - 18.413
    - 17.675
    - 16.666
    - 17.668
- guidance:
    tf: 6.114
    lookahead: 5.321
  controller:
    kp: 0.8314
    ki: 6.907e-05
    kd: 0.8496
  tuning:
    f1_depth_aae_cm: 0.59286
    f2_slew_deg_s: 19.874
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.52034
    depth_aae_cm_std: 0.020593
    depth_sde_cm: 0.72731
    depth_sde_cm_std: 0.038675
    depth_mae_cm: 2.5267
    depth_mae_cm_std: 0.32714
    pitch_aae_deg: 1.3956
    pitch_aae_deg_std: 0.026303
    elevator_iaci_deg_s: 174.16
    elevator_iaci_deg_s_std: 9.6132
    elevator_sdci_deg: 3.6123
    elevator_sdci_deg_std: 0.20038
    slew_deg_s: 19.868
    slew_deg_s_std: 1.0165
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.52548
    - 0.47621
    - 0.54233
    - 0.53899
    - 0.53843
    - 0.50294
    - 0.53729
    - 0.50642
    - 0.50522
    - 0.53011
    seeds_slew_deg_s:
    - 19.807
    - 22.352
    - 19.947
    - 19.085
    - 20.348
    - 19.197
    - 20.467
    - 19.426
    - 18.361
    - 19.691
- guidance:
    tf: 5.389
    lookahead: 11.38
  controller:
    kp: 1.094
    ki: 0.0001105
    kd: 0.8633
  tuning:
    f1_depth_aae_cm: 0.59147
    f2_slew_deg_s: 20.512
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.52927
    depth_aae_cm_std: 0.024961
    depth_sde_cm: 0.73367
    depth_sde_cm_std: 0.037015
    depth_mae_cm: 2.6425
    depth_mae_cm_std: 0.34054
    pitch_aae_deg: 1.0863
    pitch_aae_deg_std: 0.024809
    elevator_iaci_deg_s: 184.82
    elevator_iaci_deg_s_std: 9.8577
    elevator_sdci_deg: 3.8344
    elevator_sdci_deg_std: 0.20735
    slew_deg_s: 20.603
    slew_deg_s_std: 1.0425
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.53102
    - 0.48847
    - 0.55364
    - 0.55187
    - 0.56182
    - 0.52056
    - 0.54928
    - 0.51883
    - 0.48671
    - 0.53045
    seeds_slew_deg_s:
    - 20.368
    - 22.96
    - 20.925
    - 19.43
    - 21.392
    - 19.699
    - 21.249
    - 20.173
    - 19.287
    - 20.551
- guidance:
    tf: 6.086
    lookahead: 5.382
  controller:
    kp: 0.9354
    ki: 3.185e-05
    kd: 0.8722
  tuning:
    f1_depth_aae_cm: 0.58134
    f2_slew_deg_s: 20.819
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.51521
    depth_aae_cm_std: 0.022767
    depth_sde_cm: 0.72379
    depth_sde_cm_std: 0.037376
    depth_mae_cm: 2.5955
    depth_mae_cm_std: 0.34219
    pitch_aae_deg: 1.2538
    pitch_aae_deg_std: 0.025111
    elevator_iaci_deg_s: 184.41
    elevator_iaci_deg_s_std: 10.398
    elevator_sdci_deg: 3.8264
    elevator_sdci_deg_std: 0.21558
    slew_deg_s: 20.834
    slew_deg_s_std: 1.0937
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.51724
    - 0.47153
    - 0.54029
    - 0.53825
    - 0.54104
    - 0.50918
    - 0.5295
    - 0.50258
    - 0.48316
    - 0.51929
    seeds_slew_deg_s:
    - 20.741
    - 23.432
    - 21.006
    - 19.85
    - 21.456
    - 19.963
    - 21.506
    - 20.311
    - 19.307
    - 20.771
- guidance:
    tf: 5.113
    lookahead: 7.6
  controller:
    kp: 1.052
    ki: 6.992e-05
    kd: 0.9262
  tuning:
    f1_depth_aae_cm: 0.57561
    f2_slew_deg_s: 23.587
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.51136
    depth_aae_cm_std: 0.025377
    depth_sde_cm: 0.69956
    depth_sde_cm_std: 0.034264
    depth_mae_cm: 2.4792
    depth_mae_cm_std: 0.33703
    pitch_aae_deg: 1.1396
    pitch_aae_deg_std: 0.025458
    elevator_iaci_deg_s: 211.46
    elevator_iaci_deg_s_std: 13.683
    elevator_sdci_deg: 4.3864
    elevator_sdci_deg_std: 0.27552
    slew_deg_s: 23.581
    slew_deg_s_std: 1.4013
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.51264
    - 0.47523
    - 0.54158
    - 0.54147
    - 0.54166
    - 0.5006
    - 0.52298
    - 0.50621
    - 0.46571
    - 0.50553
    seeds_slew_deg_s:
    - 23.541
    - 26.634
    - 23.958
    - 22.034
    - 24.588
    - 22.192
    - 24.52
    - 22.719
    - 21.806
    - 23.819
- guidance:
    tf: 5.112
    lookahead: 6.304
  controller:
    kp: 1.041
    ki: 9.793e-05
    kd: 0.9355
  tuning:
    f1_depth_aae_cm: 0.57504
    f2_slew_deg_s: 24.139
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.51128
    depth_aae_cm_std: 0.027751
    depth_sde_cm: 0.69656
    depth_sde_cm_std: 0.033821
    depth_mae_cm: 2.4684
    depth_mae_cm_std: 0.33526
    pitch_aae_deg: 1.16
    pitch_aae_deg_std: 0.025113
    elevator_iaci_deg_s: 215.73
    elevator_iaci_deg_s_std: 14.296
    elevator_sdci_deg: 4.4716
    elevator_sdci_deg_std: 0.28688
    slew_deg_s: 24.07
    slew_deg_s_std: 1.4554
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.51792
    - 0.47346
    - 0.54855
    - 0.54703
    - 0.53866
    - 0.50106
    - 0.5186
    - 0.50547
    - 0.46119
    - 0.50082
    seeds_slew_deg_s:
    - 24.149
    - 27.283
    - 24.433
    - 22.528
    - 25.004
    - 22.693
    - 25.036
    - 23.089
    - 22.168
    - 24.315
- guidance:
    tf: 4.95
    lookahead: 7.75
  controller:
    kp: 1.081
    ki: 0.0001282
    kd: 0.9635
  tuning:
    f1_depth_aae_cm: 0.56876
    f2_slew_deg_s: 25.834
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.50365
    depth_aae_cm_std: 0.024181
    depth_sde_cm: 0.68795
    depth_sde_cm_std: 0.036007
    depth_mae_cm: 2.4491
    depth_mae_cm_std: 0.34063
    pitch_aae_deg: 1.1232
    pitch_aae_deg_std: 0.026429
    elevator_iaci_deg_s: 232.12
    elevator_iaci_deg_s_std: 16.526
    elevator_sdci_deg: 4.8081
    elevator_sdci_deg_std: 0.329
    slew_deg_s: 25.741
    slew_deg_s_std: 1.6632
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.4983
    - 0.46925
    - 0.52834
    - 0.53383
    - 0.53342
    - 0.49667
    - 0.51469
    - 0.50665
    - 0.45897
    - 0.49641
    seeds_slew_deg_s:
    - 25.822
    - 29.195
    - 26.269
    - 23.787
    - 26.998
    - 23.977
    - 26.847
    - 24.531
    - 23.741
    - 26.242
- guidance:
    tf: 5.112
    lookahead: 6.329
  controller:
    kp: 1.041
    ki: 0.0001658
    kd: 0.9785
  tuning:
    f1_depth_aae_cm: 0.5638
    f2_slew_deg_s: 26.801
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.49665
    depth_aae_cm_std: 0.022457
    depth_sde_cm: 0.68338
    depth_sde_cm_std: 0.037236
    depth_mae_cm: 2.4517
    depth_mae_cm_std: 0.3406
    pitch_aae_deg: 1.1621
    pitch_aae_deg_std: 0.027314
    elevator_iaci_deg_s: 239.47
    elevator_iaci_deg_s_std: 17.569
    elevator_sdci_deg: 4.9549
    elevator_sdci_deg_std: 0.34872
    slew_deg_s: 26.591
    slew_deg_s_std: 1.7543
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.48749
    - 0.4614
    - 0.51595
    - 0.5255
    - 0.52455
    - 0.49226
    - 0.50737
    - 0.50335
    - 0.45765
    - 0.49093
    seeds_slew_deg_s:
    - 26.807
    - 30.271
    - 27.118
    - 24.591
    - 27.827
    - 24.771
    - 27.718
    - 25.215
    - 24.446
    - 27.142
paper:
  tuning:
    f1_depth_aae_cm: 41.299
    f2_slew_deg_s: 3.1996
    violation: 5.7982
  evaluation:
    depth_aae_cm: 30.756
    depth_aae_cm_std: 0.069759
    depth_sde_cm: 34.577
    depth_sde_cm_std: 0.086457
    depth_mae_cm: 76.658
    depth_mae_cm_std: 0.39963
    pitch_aae_deg: 16.597
    pitch_aae_deg_std: 0.040071
    elevator_iaci_deg_s: 63.376
    elevator_iaci_deg_s_std: 0.42258
    elevator_sdci_deg: 1.2428
    elevator_sdci_deg_std: 0.0069294
    slew_deg_s: 3.2236
    slew_deg_s_std: 0.11439
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 30.703
    - 30.672
    - 30.694
    - 30.653
    - 30.775
    - 30.771
    - 30.76
    - 30.845
    - 30.863
    - 30.822
    seeds_slew_deg_s:
    - 3.2609
    - 3.4697
    - 3.1007
    - 3.1276
    - 3.1691
    - 3.3256
    - 3.2617
    - 3.2875
    - 3.0792
    - 3.1542
restarts:
- seed: 0
  sims: 1600
  hypervolume: 53.279
  front:
  - - 12.727
    - 2.0952
  - - 12.2
    - 2.2062
  - - 11.459
    - 2.2864
  - - 10.045
    - 2.4329
  - - 9.1279
    - 2.6349
  - - 8.7735
    - 2.6456
  - - 8.5748
    - 2.7484
  - - 7.0536
    - 3.0875
  - - 6.6272
    - 3.1376
  - - 6.0779
    - 3.1631
  - - 5.7544
    - 3.5002
  - - 5.4385
    - 3.6196
  - - 4.6227
    - 3.6624
  - - 4.3047
    - 3.9285
  - - 3.3766
    - 4.2005
  - - 3.0827
    - 4.4966
  - - 2.3486
    - 4.7347
  - - 1.7062
    - 6.3628
  - - 1.2745
    - 8.2968
  - - 0.99997
    - 8.3413
  - - 0.90001
    - 10.006
  - - 0.78856
    - 10.703
  - - 0.69595
    - 13.736
  - - 0.65801
    - 14.258
  - - 0.64008
    - 15.011
  - - 0.62809
    - 16.054
  - - 0.59286
    - 19.872
  - - 0.58135
    - 20.816
  - - 0.5756
    - 23.586
  - - 0.57502
    - 24.137
  - - 0.56875
    - 25.833
  - - 0.56378
    - 26.802
- seed: 1
  sims: 1600
  hypervolume: 34.249
  front:
  - - 690.45
    - 0.033874
  - - 680.34
    - 0.057755
  - - 633.48
    - 0.058092
  - - 612.18
    - 0.058487
  - - 539.11
    - 0.058539
  - - 537.05
    - 0.059682
  - - 164.11
    - 0.084966
  - - 118.75
    - 0.14379
  - - 101.85
    - 2.6037
  - - 86.782
    - 2.6549
  - - 55.406
    - 2.7338
  - - 51.893
    - 2.851
  - - 19.646
    - 3.3296
  - - 14.295
    - 3.3961
  - - 12.973
    - 4.0227
  - - 12.786
    - 4.5644
  - - 11.551
    - 4.7638
  - - 9.8878
    - 5.1599
  - - 5.9424
    - 5.1711
  - - 2.1464
    - 6.4147
  - - 2.1453
    - 6.4153
  - - 1.8241
    - 8.8193
  - - 1.0524
    - 9.2105
  - - 0.90743
    - 9.6459
  - - 0.88801
    - 9.9707
  - - 0.88756
    - 10.219
  - - 0.87434
    - 10.717
  - - 0.79527
    - 10.812
  - - 0.77435
    - 15.031
  - - 0.75765
    - 15.884
  - - 0.67868
    - 16.231
  - - 0.67439
    - 18.424
- seed: 2
  sims: 1600
  hypervolume: 43.716
  front:
  - - 195.69
    - 0.092992
  - - 195.43
    - 0.09664
  - - 173.68
    - 0.12388
  - - 154.06
    - 0.14381
  - - 140.46
    - 0.16084
  - - 125.29
    - 0.25058
  - - 85.959
    - 0.39575
  - - 12.006
    - 3.4243
  - - 11.42
    - 3.4497
  - - 11.149
    - 3.7088
  - - 10.446
    - 4.1135
  - - 10.429
    - 4.1547
  - - 10.406
    - 4.1984
  - - 3.5972
    - 4.2326
  - - 3.3608
    - 4.5575
  - - 2.8501
    - 4.9888
  - - 2.2336
    - 6.9762
  - - 1.551
    - 8.4207
  - - 0.71761
    - 13.239
  - - 0.65263
    - 16.312
  - - 0.64112
    - 16.453
  - - 0.62206
    - 17.806
  - - 0.62157
    - 17.899
  - - 0.62137
    - 17.922
  - - 0.61603
    - 20.458
  - - 0.60174
    - 20.46
  - - 0.59149
    - 20.512
  - - 0.58952
    - 21.053
  - - 0.58768
    - 21.105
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
    controller.kp:
    - 0.001
    - 100.0
    - log
    controller.ki:
    - 1.0e-05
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
    git_commit: 7f7ade04959b319a2e81f4e3e7adce04c5d3a8e6
    git_dirty: true
  date: '2026-12-17T17:36:52Z'
  wall_seconds: 446.15
  simulation_seconds: 436.07
