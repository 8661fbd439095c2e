# Tracking-effort front, written by depthbench-tune --fronts (docs/tuning.md); do not edit by hand.
# points: the rounded front (tuning objectives f1, f2; evaluation means over seeds 0-9);
# gains=tuned selects from it (tuned_effort=<deg/s>).
plant: qu_prototype
guidance: proposed
controller: tsmc
points:
- guidance:
    tf: 1.778
    lookahead: 13.31
  controller:
    beta: 0.00101
    k: 0.01126
    phi: 0.1056
  tuning:
    f1_depth_aae_cm: 731.62
    f2_slew_deg_s: 0.00066302
    violation: 0.0
  evaluation:
    depth_aae_cm: 432.95
    depth_aae_cm_std: 0.77294
    depth_sde_cm: 334.55
    depth_sde_cm_std: 0.06959
    depth_mae_cm: 1041.2
    depth_mae_cm_std: 0.89477
    pitch_aae_deg: 10817.0
    pitch_aae_deg_std: 26.947
    elevator_iaci_deg_s: 73.566
    elevator_iaci_deg_s_std: 0.037192
    elevator_sdci_deg: 0.10664
    elevator_sdci_deg_std: 0.0012134
    slew_deg_s: 0.020696
    slew_deg_s_std: 0.0090826
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 432.48
    - 432.82
    - 433.34
    - 432.73
    - 434.18
    - 432.49
    - 431.91
    - 431.91
    - 434.09
    - 433.56
    seeds_slew_deg_s:
    - 0.015299
    - 0.01523
    - 0.015233
    - 0.0152
    - 0.0152
    - 0.015267
    - 0.028994
    - 0.028494
    - 0.042768
    - 0.015277
- guidance:
    tf: 1.778
    lookahead: 12.47
  controller:
    beta: 0.001129
    k: 0.01183
    phi: 0.5423
  tuning:
    f1_depth_aae_cm: 714.16
    f2_slew_deg_s: 0.00077158
    violation: 0.0
  evaluation:
    depth_aae_cm: 424.87
    depth_aae_cm_std: 0.94792
    depth_sde_cm: 331.02
    depth_sde_cm_std: 0.050755
    depth_mae_cm: 1023.3
    depth_mae_cm_std: 1.1308
    pitch_aae_deg: 10471.0
    pitch_aae_deg_std: 35.699
    elevator_iaci_deg_s: 73.068
    elevator_iaci_deg_s_std: 0.024232
    elevator_sdci_deg: 0.11765
    elevator_sdci_deg_std: 0.00074394
    slew_deg_s: 0.019032
    slew_deg_s_std: 0.0057884
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 423.09
    - 425.49
    - 425.46
    - 424.86
    - 424.87
    - 424.97
    - 424.25
    - 423.75
    - 426.66
    - 425.35
    seeds_slew_deg_s:
    - 0.016189
    - 0.016105
    - 0.016127
    - 0.016093
    - 0.016103
    - 0.030622
    - 0.016139
    - 0.016164
    - 0.030595
    - 0.01618
- guidance:
    tf: 2.225
    lookahead: 12.1
  controller:
    beta: 0.001102
    k: 0.01442
    phi: 0.9839
  tuning:
    f1_depth_aae_cm: 649.09
    f2_slew_deg_s: 0.0010204
    violation: 0.0
  evaluation:
    depth_aae_cm: 408.11
    depth_aae_cm_std: 0.8358
    depth_sde_cm: 320.96
    depth_sde_cm_std: 0.22238
    depth_mae_cm: 970.33
    depth_mae_cm_std: 0.99204
    pitch_aae_deg: 5997.1
    pitch_aae_deg_std: 26.032
    elevator_iaci_deg_s: 71.316
    elevator_iaci_deg_s_std: 0.05926
    elevator_sdci_deg: 0.15412
    elevator_sdci_deg_std: 0.0016313
    slew_deg_s: 0.023385
    slew_deg_s_std: 0.0069806
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 409.04
    - 408.75
    - 407.71
    - 408.61
    - 408.48
    - 406.52
    - 409.09
    - 407.27
    - 408.44
    - 407.19
    seeds_slew_deg_s:
    - 0.025279
    - 0.01919
    - 0.036839
    - 0.01919
    - 0.019143
    - 0.036928
    - 0.019235
    - 0.01928
    - 0.01949
    - 0.019279
- guidance:
    tf: 2.461
    lookahead: 4.145
  controller:
    beta: 0.00111
    k: 0.01506
    phi: 31.64
  tuning:
    f1_depth_aae_cm: 632.97
    f2_slew_deg_s: 0.0019381
    violation: 0.0
  evaluation:
    depth_aae_cm: 414.28
    depth_aae_cm_std: 0.93769
    depth_sde_cm: 318.55
    depth_sde_cm_std: 0.20039
    depth_mae_cm: 963.78
    depth_mae_cm_std: 1.0084
    pitch_aae_deg: 6555.0
    pitch_aae_deg_std: 26.689
    elevator_iaci_deg_s: 70.492
    elevator_iaci_deg_s_std: 0.039965
    elevator_sdci_deg: 0.15453
    elevator_sdci_deg_std: 0.0014003
    slew_deg_s: 0.027086
    slew_deg_s_std: 0.0036354
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 412.92
    - 414.26
    - 414.15
    - 413.97
    - 413.71
    - 413.56
    - 414.33
    - 413.92
    - 416.19
    - 415.77
    seeds_slew_deg_s:
    - 0.025707
    - 0.026271
    - 0.029677
    - 0.022331
    - 0.022611
    - 0.025908
    - 0.033759
    - 0.029016
    - 0.023944
    - 0.031639
- guidance:
    tf: 2.335
    lookahead: 0.6948
  controller:
    beta: 0.001213
    k: 0.01483
    phi: 0.004228
  tuning:
    f1_depth_aae_cm: 621.59
    f2_slew_deg_s: 0.0023664
    violation: 0.0
  evaluation:
    depth_aae_cm: 413.88
    depth_aae_cm_std: 1.1085
    depth_sde_cm: 315.28
    depth_sde_cm_std: 0.16866
    depth_mae_cm: 952.6
    depth_mae_cm_std: 1.116
    pitch_aae_deg: 27096.0
    pitch_aae_deg_std: 140.97
    elevator_iaci_deg_s: 69.769
    elevator_iaci_deg_s_std: 0.057466
    elevator_sdci_deg: 0.15903
    elevator_sdci_deg_std: 0.001505
    slew_deg_s: 0.022378
    slew_deg_s_std: 0.0054234
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 415.33
    - 412.03
    - 413.37
    - 412.77
    - 414.15
    - 414.28
    - 412.81
    - 413.82
    - 414.49
    - 415.76
    seeds_slew_deg_s:
    - 0.020584
    - 0.020489
    - 0.020538
    - 0.0205
    - 0.020485
    - 0.038645
    - 0.020819
    - 0.020619
    - 0.020548
    - 0.020549
- guidance:
    tf: 1.803
    lookahead: 13.97
  controller:
    beta: 0.002969
    k: 0.0138
    phi: 0.9936
  tuning:
    f1_depth_aae_cm: 619.77
    f2_slew_deg_s: 0.0031803
    violation: 0.0
  evaluation:
    depth_aae_cm: 387.62
    depth_aae_cm_std: 0.71855
    depth_sde_cm: 311.75
    depth_sde_cm_std: 0.19424
    depth_mae_cm: 934.19
    depth_mae_cm_std: 0.85916
    pitch_aae_deg: 8220.3
    pitch_aae_deg_std: 31.202
    elevator_iaci_deg_s: 70.055
    elevator_iaci_deg_s_std: 0.06119
    elevator_sdci_deg: 0.16484
    elevator_sdci_deg_std: 0.0016256
    slew_deg_s: 0.02191
    slew_deg_s_std: 0.00018605
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 387.57
    - 387.05
    - 387.17
    - 387.54
    - 387.19
    - 387.72
    - 388.13
    - 388.2
    - 386.45
    - 389.2
    seeds_slew_deg_s:
    - 0.022343
    - 0.021782
    - 0.022161
    - 0.021727
    - 0.021744
    - 0.021926
    - 0.021827
    - 0.021861
    - 0.021817
    - 0.021909
- guidance:
    tf: 1.807
    lookahead: 16.46
  controller:
    beta: 0.003488
    k: 0.01395
    phi: 25.16
  tuning:
    f1_depth_aae_cm: 606.28
    f2_slew_deg_s: 0.0054241
    violation: 0.0
  evaluation:
    depth_aae_cm: 381.97
    depth_aae_cm_std: 0.2705
    depth_sde_cm: 308.25
    depth_sde_cm_std: 0.11191
    depth_mae_cm: 920.79
    depth_mae_cm_std: 0.35377
    pitch_aae_deg: 7929.6
    pitch_aae_deg_std: 7.7659
    elevator_iaci_deg_s: 69.512
    elevator_iaci_deg_s_std: 0.035537
    elevator_sdci_deg: 0.16984
    elevator_sdci_deg_std: 0.00098849
    slew_deg_s: 0.024172
    slew_deg_s_std: 0.0018774
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 381.84
    - 381.72
    - 381.82
    - 381.63
    - 381.64
    - 382.27
    - 382.2
    - 382.28
    - 381.93
    - 382.37
    seeds_slew_deg_s:
    - 0.028106
    - 0.022825
    - 0.023355
    - 0.022761
    - 0.022805
    - 0.023009
    - 0.022895
    - 0.02467
    - 0.027357
    - 0.023937
- guidance:
    tf: 1.553
    lookahead: 0.8845
  controller:
    beta: 0.003108
    k: 0.01452
    phi: 60.92
  tuning:
    f1_depth_aae_cm: 562.2
    f2_slew_deg_s: 0.0067039
    violation: 0.0
  evaluation:
    depth_aae_cm: 372.98
    depth_aae_cm_std: 0.38891
    depth_sde_cm: 294.15
    depth_sde_cm_std: 0.062888
    depth_mae_cm: 877.7
    depth_mae_cm_std: 0.36417
    pitch_aae_deg: 38969.0
    pitch_aae_deg_std: 84.36
    elevator_iaci_deg_s: 66.93
    elevator_iaci_deg_s_std: 0.014822
    elevator_sdci_deg: 0.1975
    elevator_sdci_deg_std: 0.00044208
    slew_deg_s: 0.025243
    slew_deg_s_std: 0.00012961
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 373.11
    - 372.93
    - 373.17
    - 372.38
    - 373.32
    - 372.93
    - 373.59
    - 373.24
    - 372.25
    - 372.91
    seeds_slew_deg_s:
    - 0.025444
    - 0.025149
    - 0.025533
    - 0.025168
    - 0.025158
    - 0.025202
    - 0.0252
    - 0.025253
    - 0.025213
    - 0.025112
- guidance:
    tf: 1.814
    lookahead: 8.027
  controller:
    beta: 0.007446
    k: 0.01402
    phi: 26.88
  tuning:
    f1_depth_aae_cm: 530.34
    f2_slew_deg_s: 0.017123
    violation: 0.0
  evaluation:
    depth_aae_cm: 354.27
    depth_aae_cm_std: 0.32136
    depth_sde_cm: 286.65
    depth_sde_cm_std: 0.059623
    depth_mae_cm: 842.53
    depth_mae_cm_std: 0.33988
    pitch_aae_deg: 7335.2
    pitch_aae_deg_std: 11.657
    elevator_iaci_deg_s: 65.89
    elevator_iaci_deg_s_std: 0.01842
    elevator_sdci_deg: 0.20896
    elevator_sdci_deg_std: 0.00093092
    slew_deg_s: 0.031909
    slew_deg_s_std: 0.0022801
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 354.26
    - 354.17
    - 354.37
    - 354.17
    - 354.07
    - 353.69
    - 355.05
    - 354.32
    - 354.33
    - 354.26
    seeds_slew_deg_s:
    - 0.036677
    - 0.029831
    - 0.0345
    - 0.029712
    - 0.02968
    - 0.031054
    - 0.03132
    - 0.031269
    - 0.03428
    - 0.030762
- guidance:
    tf: 2.216
    lookahead: 17.56
  controller:
    beta: 0.01472
    k: 0.01286
    phi: 5.669
  tuning:
    f1_depth_aae_cm: 478.68
    f2_slew_deg_s: 0.021488
    violation: 0.0
  evaluation:
    depth_aae_cm: 331.82
    depth_aae_cm_std: 0.40399
    depth_sde_cm: 266.49
    depth_sde_cm_std: 0.080002
    depth_mae_cm: 772.48
    depth_mae_cm_std: 0.39788
    pitch_aae_deg: 3992.1
    pitch_aae_deg_std: 12.05
    elevator_iaci_deg_s: 62.462
    elevator_iaci_deg_s_std: 0.027477
    elevator_sdci_deg: 0.2357
    elevator_sdci_deg_std: 0.0010234
    slew_deg_s: 0.043691
    slew_deg_s_std: 0.0023072
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 331.39
    - 331.54
    - 331.71
    - 331.82
    - 331.5
    - 332.21
    - 331.76
    - 331.35
    - 332.65
    - 332.26
    seeds_slew_deg_s:
    - 0.040197
    - 0.046378
    - 0.045657
    - 0.042502
    - 0.044454
    - 0.041366
    - 0.04438
    - 0.046933
    - 0.044624
    - 0.040423
- guidance:
    tf: 2.794
    lookahead: 0.7196
  controller:
    beta: 0.01383
    k: 0.01088
    phi: 16.2
  tuning:
    f1_depth_aae_cm: 464.14
    f2_slew_deg_s: 0.02721
    violation: 0.0
  evaluation:
    depth_aae_cm: 331.52
    depth_aae_cm_std: 0.27045
    depth_sde_cm: 247.8
    depth_sde_cm_std: 0.058178
    depth_mae_cm: 733.01
    depth_mae_cm_std: 0.34414
    pitch_aae_deg: 12409.0
    pitch_aae_deg_std: 20.139
    elevator_iaci_deg_s: 58.224
    elevator_iaci_deg_s_std: 0.026169
    elevator_sdci_deg: 0.23006
    elevator_sdci_deg_std: 0.00058658
    slew_deg_s: 0.051089
    slew_deg_s_std: 0.004243
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 331.22
    - 331.26
    - 331.41
    - 331.26
    - 331.52
    - 331.92
    - 331.7
    - 331.54
    - 332.04
    - 331.34
    seeds_slew_deg_s:
    - 0.053561
    - 0.046481
    - 0.05046
    - 0.047992
    - 0.044568
    - 0.053019
    - 0.052602
    - 0.06042
    - 0.052764
    - 0.04902
- guidance:
    tf: 2.122
    lookahead: 1.359
  controller:
    beta: 0.01497
    k: 0.01167
    phi: 1.832
  tuning:
    f1_depth_aae_cm: 438.76
    f2_slew_deg_s: 0.028426
    violation: 0.0
  evaluation:
    depth_aae_cm: 316.66
    depth_aae_cm_std: 0.37627
    depth_sde_cm: 239.95
    depth_sde_cm_std: 0.13682
    depth_mae_cm: 705.73
    depth_mae_cm_std: 0.44227
    pitch_aae_deg: 10800.0
    pitch_aae_deg_std: 26.179
    elevator_iaci_deg_s: 57.717
    elevator_iaci_deg_s_std: 0.038649
    elevator_sdci_deg: 0.27484
    elevator_sdci_deg_std: 0.0016548
    slew_deg_s: 0.046695
    slew_deg_s_std: 0.0063007
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 316.56
    - 316.96
    - 316.36
    - 317.24
    - 316.98
    - 316.39
    - 316.48
    - 317.17
    - 316.4
    - 316.06
    seeds_slew_deg_s:
    - 0.041738
    - 0.053841
    - 0.040665
    - 0.040246
    - 0.043402
    - 0.042154
    - 0.041437
    - 0.05521
    - 0.054931
    - 0.053325
- guidance:
    tf: 1.904
    lookahead: 0.7196
  controller:
    beta: 0.01383
    k: 0.01088
    phi: 15.84
  tuning:
    f1_depth_aae_cm: 421.09
    f2_slew_deg_s: 0.030587
    violation: 0.0
  evaluation:
    depth_aae_cm: 306.05
    depth_aae_cm_std: 0.27015
    depth_sde_cm: 227.77
    depth_sde_cm_std: 0.093614
    depth_mae_cm: 677.3
    depth_mae_cm_std: 0.22293
    pitch_aae_deg: 22314.0
    pitch_aae_deg_std: 45.187
    elevator_iaci_deg_s: 55.643
    elevator_iaci_deg_s_std: 0.0076061
    elevator_sdci_deg: 0.30312
    elevator_sdci_deg_std: 0.00061748
    slew_deg_s: 0.04469
    slew_deg_s_std: 0.0013602
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 306.36
    - 305.89
    - 306.54
    - 306.29
    - 306.04
    - 305.65
    - 305.76
    - 305.79
    - 306.05
    - 306.11
    seeds_slew_deg_s:
    - 0.045404
    - 0.043685
    - 0.043348
    - 0.043515
    - 0.043283
    - 0.044513
    - 0.045328
    - 0.047103
    - 0.043834
    - 0.046887
- guidance:
    tf: 1.999
    lookahead: 1.04
  controller:
    beta: 0.01497
    k: 0.01223
    phi: 1.909
  tuning:
    f1_depth_aae_cm: 414.26
    f2_slew_deg_s: 0.03478
    violation: 0.0
  evaluation:
    depth_aae_cm: 302.34
    depth_aae_cm_std: 0.34229
    depth_sde_cm: 226.99
    depth_sde_cm_std: 0.14766
    depth_mae_cm: 669.38
    depth_mae_cm_std: 0.51438
    pitch_aae_deg: 13992.0
    pitch_aae_deg_std: 39.784
    elevator_iaci_deg_s: 55.872
    elevator_iaci_deg_s_std: 0.030153
    elevator_sdci_deg: 0.30227
    elevator_sdci_deg_std: 0.00098815
    slew_deg_s: 0.045336
    slew_deg_s_std: 0.0044488
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 301.86
    - 302.63
    - 302.23
    - 302.01
    - 302.28
    - 302.93
    - 302.55
    - 301.83
    - 302.48
    - 302.57
    seeds_slew_deg_s:
    - 0.044573
    - 0.043783
    - 0.043455
    - 0.043397
    - 0.043102
    - 0.043918
    - 0.04424
    - 0.044378
    - 0.058618
    - 0.043891
- guidance:
    tf: 1.999
    lookahead: 1.276
  controller:
    beta: 0.01843
    k: 0.01223
    phi: 2.26
  tuning:
    f1_depth_aae_cm: 388.65
    f2_slew_deg_s: 0.067579
    violation: 0.0
  evaluation:
    depth_aae_cm: 283.83
    depth_aae_cm_std: 0.38006
    depth_sde_cm: 212.34
    depth_sde_cm_std: 0.10965
    depth_mae_cm: 625.35
    depth_mae_cm_std: 0.69251
    pitch_aae_deg: 10520.0
    pitch_aae_deg_std: 28.148
    elevator_iaci_deg_s: 53.867
    elevator_iaci_deg_s_std: 0.040792
    elevator_sdci_deg: 0.32685
    elevator_sdci_deg_std: 0.0015231
    slew_deg_s: 0.051341
    slew_deg_s_std: 0.0034819
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 283.44
    - 284.08
    - 283.45
    - 284.33
    - 283.18
    - 284.44
    - 283.93
    - 283.78
    - 283.95
    - 283.72
    seeds_slew_deg_s:
    - 0.050086
    - 0.04918
    - 0.048574
    - 0.048457
    - 0.058726
    - 0.04939
    - 0.049266
    - 0.05573
    - 0.054849
    - 0.04915
- guidance:
    tf: 4.751
    lookahead: 1.016
  controller:
    beta: 0.005937
    k: 0.0327
    phi: 0.01513
  tuning:
    f1_depth_aae_cm: 368.45
    f2_slew_deg_s: 0.068655
    violation: 0.0
  evaluation:
    depth_aae_cm: 236.9
    depth_aae_cm_std: 1.8658
    depth_sde_cm: 207.86
    depth_sde_cm_std: 0.65377
    depth_mae_cm: 618.75
    depth_mae_cm_std: 2.4987
    pitch_aae_deg: 1887.7
    pitch_aae_deg_std: 36.055
    elevator_iaci_deg_s: 54.71
    elevator_iaci_deg_s_std: 0.24816
    elevator_sdci_deg: 0.42907
    elevator_sdci_deg_std: 0.0052912
    slew_deg_s: 0.11482
    slew_deg_s_std: 0.031179
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 236.04
    - 240.1
    - 237.48
    - 233.38
    - 235.01
    - 236.2
    - 236.26
    - 239.02
    - 238.32
    - 237.23
    seeds_slew_deg_s:
    - 0.1553
    - 0.15502
    - 0.074193
    - 0.074918
    - 0.11324
    - 0.074658
    - 0.15489
    - 0.11554
    - 0.11405
    - 0.11642
- guidance:
    tf: 3.562
    lookahead: 13.39
  controller:
    beta: 0.001284
    k: 0.05488
    phi: 0.02064
  tuning:
    f1_depth_aae_cm: 281.08
    f2_slew_deg_s: 0.22011
    violation: 0.0
  evaluation:
    depth_aae_cm: 135.36
    depth_aae_cm_std: 2.4104
    depth_sde_cm: 110.21
    depth_sde_cm_std: 2.3727
    depth_mae_cm: 347.19
    depth_mae_cm_std: 25.334
    pitch_aae_deg: 721.69
    pitch_aae_deg_std: 17.423
    elevator_iaci_deg_s: 37.628
    elevator_iaci_deg_s_std: 0.30861
    elevator_sdci_deg: 0.62899
    elevator_sdci_deg_std: 0.0065364
    slew_deg_s: 0.36711
    slew_deg_s_std: 0.074697
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 137.32
    - 131.55
    - 138.51
    - 135.95
    - 136.57
    - 138.56
    - 134.1
    - 133.13
    - 132.06
    - 135.91
    seeds_slew_deg_s:
    - 0.34053
    - 0.34048
    - 0.47383
    - 0.20591
    - 0.33974
    - 0.40765
    - 0.34085
    - 0.40789
    - 0.47441
    - 0.33979
- guidance:
    tf: 4.442
    lookahead: 11.6
  controller:
    beta: 0.006047
    k: 0.05231
    phi: 0.03974
  tuning:
    f1_depth_aae_cm: 265.04
    f2_slew_deg_s: 0.24637
    violation: 0.0
  evaluation:
    depth_aae_cm: 145.78
    depth_aae_cm_std: 2.3319
    depth_sde_cm: 126.41
    depth_sde_cm_std: 0.91753
    depth_mae_cm: 390.56
    depth_mae_cm_std: 4.3416
    pitch_aae_deg: 403.31
    pitch_aae_deg_std: 11.731
    elevator_iaci_deg_s: 39.939
    elevator_iaci_deg_s_std: 0.54565
    elevator_sdci_deg: 0.65104
    elevator_sdci_deg_std: 0.010322
    slew_deg_s: 0.44704
    slew_deg_s_std: 0.094627
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 145.24
    - 144.74
    - 141.21
    - 149.6
    - 146.47
    - 148.57
    - 144.91
    - 148.05
    - 144.27
    - 144.76
    seeds_slew_deg_s:
    - 0.41136
    - 0.51821
    - 0.37318
    - 0.4279
    - 0.41212
    - 0.35179
    - 0.29035
    - 0.60654
    - 0.53896
    - 0.54003
- guidance:
    tf: 6.448
    lookahead: 2.14
  controller:
    beta: 0.08874
    k: 0.01869
    phi: 0.001734
  tuning:
    f1_depth_aae_cm: 243.79
    f2_slew_deg_s: 0.36131
    violation: 0.0
  evaluation:
    depth_aae_cm: 164.67
    depth_aae_cm_std: 0.92097
    depth_sde_cm: 140.85
    depth_sde_cm_std: 0.86009
    depth_mae_cm: 407.4
    depth_mae_cm_std: 1.0512
    pitch_aae_deg: 329.25
    pitch_aae_deg_std: 3.4975
    elevator_iaci_deg_s: 38.174
    elevator_iaci_deg_s_std: 0.16853
    elevator_sdci_deg: 0.55153
    elevator_sdci_deg_std: 0.0054762
    slew_deg_s: 0.56127
    slew_deg_s_std: 0.054499
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 163.14
    - 165.06
    - 165.98
    - 164.75
    - 165.6
    - 165.23
    - 165.55
    - 164.05
    - 163.83
    - 163.56
    seeds_slew_deg_s:
    - 0.55849
    - 0.58467
    - 0.5541
    - 0.50139
    - 0.50353
    - 0.62727
    - 0.57796
    - 0.67595
    - 0.50984
    - 0.5195
- guidance:
    tf: 2.807
    lookahead: 0.575
  controller:
    beta: 0.01321
    k: 0.2206
    phi: 38.6
  tuning:
    f1_depth_aae_cm: 17.9
    f2_slew_deg_s: 2.5488
    violation: 0.0
  evaluation:
    depth_aae_cm: 20.059
    depth_aae_cm_std: 0.13984
    depth_sde_cm: 22.137
    depth_sde_cm_std: 0.16739
    depth_mae_cm: 43.434
    depth_mae_cm_std: 0.72328
    pitch_aae_deg: 341.74
    pitch_aae_deg_std: 2.8893
    elevator_iaci_deg_s: 124.26
    elevator_iaci_deg_s_std: 0.62406
    elevator_sdci_deg: 2.4361
    elevator_sdci_deg_std: 0.01271
    slew_deg_s: 2.709
    slew_deg_s_std: 0.084598
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 20.027
    - 20.224
    - 20.227
    - 20.125
    - 19.922
    - 19.94
    - 19.853
    - 20.284
    - 19.996
    - 19.99
    seeds_slew_deg_s:
    - 2.817
    - 2.7
    - 2.6954
    - 2.6258
    - 2.5912
    - 2.8477
    - 2.8044
    - 2.6614
    - 2.6202
    - 2.7271
- guidance:
    tf: 2.822
    lookahead: 0.5748
  controller:
    beta: 0.009084
    k: 0.2552
    phi: 53.23
  tuning:
    f1_depth_aae_cm: 15.704
    f2_slew_deg_s: 3.2454
    violation: 0.0
  evaluation:
    depth_aae_cm: 15.847
    depth_aae_cm_std: 0.13535
    depth_sde_cm: 17.701
    depth_sde_cm_std: 0.17694
    depth_mae_cm: 36.804
    depth_mae_cm_std: 0.45838
    pitch_aae_deg: 365.17
    pitch_aae_deg_std: 2.6551
    elevator_iaci_deg_s: 136.52
    elevator_iaci_deg_s_std: 0.71321
    elevator_sdci_deg: 2.6608
    elevator_sdci_deg_std: 0.016847
    slew_deg_s: 3.336
    slew_deg_s_std: 0.097395
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 15.893
    - 15.857
    - 15.821
    - 15.803
    - 16.006
    - 15.719
    - 15.581
    - 15.761
    - 16.0
    - 16.034
    seeds_slew_deg_s:
    - 3.4147
    - 3.3951
    - 3.2926
    - 3.2524
    - 3.3178
    - 3.5554
    - 3.3418
    - 3.3458
    - 3.1921
    - 3.2524
- guidance:
    tf: 2.517
    lookahead: 1.054
  controller:
    beta: 0.4244
    k: 0.07879
    phi: 0.5332
  tuning:
    f1_depth_aae_cm: 13.437
    f2_slew_deg_s: 3.572
    violation: 0.0
  evaluation:
    depth_aae_cm: 14.168
    depth_aae_cm_std: 0.24029
    depth_sde_cm: 16.16
    depth_sde_cm_std: 0.21444
    depth_mae_cm: 34.46
    depth_mae_cm_std: 1.9214
    pitch_aae_deg: 34.306
    pitch_aae_deg_std: 0.89495
    elevator_iaci_deg_s: 211.86
    elevator_iaci_deg_s_std: 1.6542
    elevator_sdci_deg: 3.7587
    elevator_sdci_deg_std: 0.026759
    slew_deg_s: 4.0235
    slew_deg_s_std: 0.16377
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 14.025
    - 14.111
    - 14.335
    - 13.927
    - 14.438
    - 14.177
    - 14.358
    - 13.684
    - 14.516
    - 14.108
    seeds_slew_deg_s:
    - 4.0601
    - 4.0263
    - 4.0032
    - 4.016
    - 3.7519
    - 4.3115
    - 3.8569
    - 3.8778
    - 4.0656
    - 4.2663
- guidance:
    tf: 2.517
    lookahead: 1.054
  controller:
    beta: 0.4279
    k: 0.08559
    phi: 0.1038
  tuning:
    f1_depth_aae_cm: 12.732
    f2_slew_deg_s: 3.8264
    violation: 0.0
  evaluation:
    depth_aae_cm: 14.24
    depth_aae_cm_std: 0.45153
    depth_sde_cm: 16.403
    depth_sde_cm_std: 0.50892
    depth_mae_cm: 37.464
    depth_mae_cm_std: 1.9294
    pitch_aae_deg: 29.125
    pitch_aae_deg_std: 0.45365
    elevator_iaci_deg_s: 227.94
    elevator_iaci_deg_s_std: 3.8894
    elevator_sdci_deg: 4.0763
    elevator_sdci_deg_std: 0.062711
    slew_deg_s: 4.5982
    slew_deg_s_std: 0.27383
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 13.539
    - 14.17
    - 14.411
    - 14.415
    - 14.825
    - 14.576
    - 13.657
    - 13.729
    - 14.19
    - 14.89
    seeds_slew_deg_s:
    - 4.7401
    - 4.8681
    - 4.4894
    - 4.7494
    - 4.1159
    - 4.8829
    - 4.9467
    - 4.4991
    - 4.1886
    - 4.5013
- guidance:
    tf: 2.962
    lookahead: 2.72
  controller:
    beta: 0.02656
    k: 0.2039
    phi: 2.667
  tuning:
    f1_depth_aae_cm: 10.172
    f2_slew_deg_s: 4.923
    violation: 0.0
  evaluation:
    depth_aae_cm: 11.476
    depth_aae_cm_std: 0.29784
    depth_sde_cm: 12.831
    depth_sde_cm_std: 0.39089
    depth_mae_cm: 28.035
    depth_mae_cm_std: 1.2259
    pitch_aae_deg: 43.524
    pitch_aae_deg_std: 0.81115
    elevator_iaci_deg_s: 134.21
    elevator_iaci_deg_s_std: 1.5439
    elevator_sdci_deg: 2.6314
    elevator_sdci_deg_std: 0.0266
    slew_deg_s: 4.98
    slew_deg_s_std: 0.18083
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 11.387
    - 11.731
    - 11.519
    - 11.126
    - 11.262
    - 11.167
    - 12.146
    - 11.731
    - 11.357
    - 11.334
    seeds_slew_deg_s:
    - 5.1283
    - 5.2431
    - 4.8212
    - 4.8218
    - 4.8854
    - 5.3471
    - 4.8866
    - 4.9427
    - 4.9063
    - 4.8179
- guidance:
    tf: 4.818
    lookahead: 2.904
  controller:
    beta: 0.3054
    k: 8.407
    phi: 54.19
  tuning:
    f1_depth_aae_cm: 8.2774
    f2_slew_deg_s: 5.7604
    violation: 0.0
  evaluation:
    depth_aae_cm: 8.7275
    depth_aae_cm_std: 0.67406
    depth_sde_cm: 9.9788
    depth_sde_cm_std: 0.65509
    depth_mae_cm: 27.085
    depth_mae_cm_std: 1.8797
    pitch_aae_deg: 21.112
    pitch_aae_deg_std: 0.4459
    elevator_iaci_deg_s: 90.372
    elevator_iaci_deg_s_std: 3.4009
    elevator_sdci_deg: 1.6934
    elevator_sdci_deg_std: 0.052438
    slew_deg_s: 5.4265
    slew_deg_s_std: 0.28836
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 8.9937
    - 8.2569
    - 9.2261
    - 8.5498
    - 9.7549
    - 9.2662
    - 7.3358
    - 8.0247
    - 9.1675
    - 8.6996
    seeds_slew_deg_s:
    - 5.5457
    - 5.7001
    - 4.9543
    - 5.3519
    - 5.0809
    - 5.4523
    - 6.0294
    - 5.4372
    - 5.4573
    - 5.2557
- guidance:
    tf: 5.672
    lookahead: 2.114
  controller:
    beta: 0.2402
    k: 0.5327
    phi: 1.558
  tuning:
    f1_depth_aae_cm: 6.2596
    f2_slew_deg_s: 5.929
    violation: 0.0
  evaluation:
    depth_aae_cm: 7.1729
    depth_aae_cm_std: 0.13664
    depth_sde_cm: 8.3968
    depth_sde_cm_std: 0.12705
    depth_mae_cm: 21.881
    depth_mae_cm_std: 0.6532
    pitch_aae_deg: 10.49
    pitch_aae_deg_std: 0.076749
    elevator_iaci_deg_s: 108.37
    elevator_iaci_deg_s_std: 1.8706
    elevator_sdci_deg: 2.0955
    elevator_sdci_deg_std: 0.030523
    slew_deg_s: 5.9782
    slew_deg_s_std: 0.23615
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 7.088
    - 7.2442
    - 6.9894
    - 7.219
    - 7.4225
    - 6.9331
    - 7.1563
    - 7.1432
    - 7.2736
    - 7.2598
    seeds_slew_deg_s:
    - 6.0652
    - 6.5464
    - 5.5962
    - 5.9561
    - 5.8721
    - 6.0921
    - 5.9708
    - 6.0202
    - 5.7549
    - 5.9079
- guidance:
    tf: 4.686
    lookahead: 6.24
  controller:
    beta: 0.3223
    k: 15.43
    phi: 52.1
  tuning:
    f1_depth_aae_cm: 5.7373
    f2_slew_deg_s: 6.9789
    violation: 0.0
  evaluation:
    depth_aae_cm: 6.0647
    depth_aae_cm_std: 0.36937
    depth_sde_cm: 7.8377
    depth_sde_cm_std: 0.4961
    depth_mae_cm: 26.016
    depth_mae_cm_std: 2.0423
    pitch_aae_deg: 11.795
    pitch_aae_deg_std: 0.12575
    elevator_iaci_deg_s: 94.866
    elevator_iaci_deg_s_std: 2.249
    elevator_sdci_deg: 1.7877
    elevator_sdci_deg_std: 0.042507
    slew_deg_s: 6.7731
    slew_deg_s_std: 0.20827
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 6.0695
    - 6.5972
    - 6.2111
    - 5.5159
    - 5.8374
    - 6.5968
    - 6.0429
    - 6.1791
    - 5.4323
    - 6.1646
    seeds_slew_deg_s:
    - 6.9236
    - 7.0488
    - 6.5261
    - 6.5753
    - 6.6656
    - 6.9374
    - 7.0696
    - 6.865
    - 6.4931
    - 6.6261
- guidance:
    tf: 5.267
    lookahead: 16.45
  controller:
    beta: 0.3224
    k: 0.2087
    phi: 0.5831
  tuning:
    f1_depth_aae_cm: 4.9347
    f2_slew_deg_s: 7.8846
    violation: 0.0
  evaluation:
    depth_aae_cm: 5.116
    depth_aae_cm_std: 0.49154
    depth_sde_cm: 6.7209
    depth_sde_cm_std: 0.61139
    depth_mae_cm: 22.196
    depth_mae_cm_std: 2.7213
    pitch_aae_deg: 9.6873
    pitch_aae_deg_std: 0.13341
    elevator_iaci_deg_s: 86.312
    elevator_iaci_deg_s_std: 2.5287
    elevator_sdci_deg: 1.6386
    elevator_sdci_deg_std: 0.045958
    slew_deg_s: 7.7817
    slew_deg_s_std: 0.18888
    ok: 10
    converges: 2
    seeds_depth_aae_cm:
    - 4.5996
    - 5.4127
    - 3.9567
    - 5.2941
    - 5.1415
    - 5.7253
    - 5.402
    - 5.5282
    - 4.8864
    - 5.213
    seeds_slew_deg_s:
    - 7.8667
    - 8.1854
    - 7.8221
    - 7.7963
    - 7.5031
    - 7.8611
    - 7.7867
    - 7.8523
    - 7.5107
    - 7.6324
- guidance:
    tf: 5.672
    lookahead: 11.58
  controller:
    beta: 0.21
    k: 0.969
    phi: 1.605
  tuning:
    f1_depth_aae_cm: 3.689
    f2_slew_deg_s: 7.9024
    violation: 0.0
  evaluation:
    depth_aae_cm: 4.3938
    depth_aae_cm_std: 0.18837
    depth_sde_cm: 5.5055
    depth_sde_cm_std: 0.20176
    depth_mae_cm: 17.21
    depth_mae_cm_std: 0.83144
    pitch_aae_deg: 6.0575
    pitch_aae_deg_std: 0.049691
    elevator_iaci_deg_s: 84.858
    elevator_iaci_deg_s_std: 2.9448
    elevator_sdci_deg: 1.7102
    elevator_sdci_deg_std: 0.053896
    slew_deg_s: 7.9371
    slew_deg_s_std: 0.29966
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 4.0791
    - 4.788
    - 4.3641
    - 4.2224
    - 4.4584
    - 4.4698
    - 4.5238
    - 4.272
    - 4.2618
    - 4.499
    seeds_slew_deg_s:
    - 7.9045
    - 8.6664
    - 7.724
    - 7.8814
    - 7.7742
    - 8.2271
    - 7.9768
    - 7.9606
    - 7.5485
    - 7.7075
- guidance:
    tf: 4.796
    lookahead: 4.631
  controller:
    beta: 0.2541
    k: 12.01
    phi: 16.38
  tuning:
    f1_depth_aae_cm: 3.3137
    f2_slew_deg_s: 9.0061
    violation: 0.0
  evaluation:
    depth_aae_cm: 3.6933
    depth_aae_cm_std: 0.13308
    depth_sde_cm: 4.348
    depth_sde_cm_std: 0.12607
    depth_mae_cm: 11.431
    depth_mae_cm_std: 0.80334
    pitch_aae_deg: 5.1085
    pitch_aae_deg_std: 0.074541
    elevator_iaci_deg_s: 108.59
    elevator_iaci_deg_s_std: 2.1405
    elevator_sdci_deg: 2.1699
    elevator_sdci_deg_std: 0.043835
    slew_deg_s: 8.9901
    slew_deg_s_std: 0.41273
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 3.5644
    - 3.5738
    - 3.8266
    - 3.8151
    - 3.7987
    - 3.5487
    - 3.5517
    - 3.6111
    - 3.9262
    - 3.7169
    seeds_slew_deg_s:
    - 9.0568
    - 9.9272
    - 8.5336
    - 8.8825
    - 8.8557
    - 9.3106
    - 9.1726
    - 8.9453
    - 8.3316
    - 8.8849
- guidance:
    tf: 5.672
    lookahead: 16.71
  controller:
    beta: 0.2405
    k: 0.5186
    phi: 0.6057
  tuning:
    f1_depth_aae_cm: 1.8247
    f2_slew_deg_s: 9.4874
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.8985
    depth_aae_cm_std: 0.23542
    depth_sde_cm: 2.5059
    depth_sde_cm_std: 0.23197
    depth_mae_cm: 8.1205
    depth_mae_cm_std: 0.82068
    pitch_aae_deg: 4.1853
    pitch_aae_deg_std: 0.05343
    elevator_iaci_deg_s: 85.8
    elevator_iaci_deg_s_std: 1.8695
    elevator_sdci_deg: 1.7028
    elevator_sdci_deg_std: 0.044026
    slew_deg_s: 9.5768
    slew_deg_s_std: 0.3683
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.9069
    - 1.5968
    - 2.1255
    - 1.8416
    - 1.4427
    - 2.0502
    - 2.0774
    - 1.9592
    - 2.2417
    - 1.7433
    seeds_slew_deg_s:
    - 9.5603
    - 10.428
    - 9.3789
    - 9.4836
    - 9.5673
    - 9.7776
    - 9.774
    - 9.5867
    - 8.9327
    - 9.2782
- guidance:
    tf: 4.843
    lookahead: 6.662
  controller:
    beta: 0.3766
    k: 33.7
    phi: 38.48
  tuning:
    f1_depth_aae_cm: 1.7108
    f2_slew_deg_s: 11.037
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.6498
    depth_aae_cm_std: 0.20234
    depth_sde_cm: 2.1022
    depth_sde_cm_std: 0.22339
    depth_mae_cm: 6.5227
    depth_mae_cm_std: 0.72817
    pitch_aae_deg: 4.0946
    pitch_aae_deg_std: 0.081378
    elevator_iaci_deg_s: 108.25
    elevator_iaci_deg_s_std: 3.7939
    elevator_sdci_deg: 2.055
    elevator_sdci_deg_std: 0.073756
    slew_deg_s: 11.056
    slew_deg_s_std: 0.35432
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.7968
    - 1.8757
    - 1.3708
    - 1.5323
    - 1.5703
    - 2.0727
    - 1.5096
    - 1.6699
    - 1.4501
    - 1.6498
    seeds_slew_deg_s:
    - 11.146
    - 11.883
    - 10.899
    - 11.119
    - 10.768
    - 11.147
    - 11.2
    - 11.116
    - 10.446
    - 10.84
- guidance:
    tf: 5.019
    lookahead: 8.869
  controller:
    beta: 0.2085
    k: 0.1616
    phi: 0.1007
  tuning:
    f1_depth_aae_cm: 1.4171
    f2_slew_deg_s: 11.217
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.341
    depth_aae_cm_std: 0.25292
    depth_sde_cm: 1.7399
    depth_sde_cm_std: 0.31645
    depth_mae_cm: 5.8409
    depth_mae_cm_std: 1.7487
    pitch_aae_deg: 2.6462
    pitch_aae_deg_std: 0.13781
    elevator_iaci_deg_s: 108.44
    elevator_iaci_deg_s_std: 3.6818
    elevator_sdci_deg: 2.1848
    elevator_sdci_deg_std: 0.057674
    slew_deg_s: 11.673
    slew_deg_s_std: 0.40663
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.3828
    - 1.8414
    - 1.1958
    - 1.3938
    - 1.3097
    - 1.7474
    - 1.1386
    - 1.0275
    - 1.259
    - 1.1139
    seeds_slew_deg_s:
    - 11.467
    - 12.324
    - 11.378
    - 11.419
    - 11.229
    - 11.916
    - 12.176
    - 12.069
    - 11.065
    - 11.69
- guidance:
    tf: 5.03
    lookahead: 7.286
  controller:
    beta: 0.3118
    k: 10.33
    phi: 8.545
  tuning:
    f1_depth_aae_cm: 1.2007
    f2_slew_deg_s: 11.838
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.1537
    depth_aae_cm_std: 0.131
    depth_sde_cm: 1.4579
    depth_sde_cm_std: 0.15786
    depth_mae_cm: 4.453
    depth_mae_cm_std: 0.61226
    pitch_aae_deg: 2.9741
    pitch_aae_deg_std: 0.049576
    elevator_iaci_deg_s: 107.37
    elevator_iaci_deg_s_std: 3.5092
    elevator_sdci_deg: 2.1213
    elevator_sdci_deg_std: 0.070425
    slew_deg_s: 11.86
    slew_deg_s_std: 0.49978
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.1609
    - 1.0789
    - 1.103
    - 1.234
    - 1.1023
    - 1.1807
    - 0.96187
    - 1.4846
    - 1.0685
    - 1.1618
    seeds_slew_deg_s:
    - 11.83
    - 13.023
    - 11.597
    - 11.97
    - 11.652
    - 12.061
    - 12.026
    - 11.972
    - 10.953
    - 11.517
- guidance:
    tf: 5.082
    lookahead: 16.69
  controller:
    beta: 0.2007
    k: 0.2087
    phi: 0.1557
  tuning:
    f1_depth_aae_cm: 1.147
    f2_slew_deg_s: 11.84
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.0331
    depth_aae_cm_std: 0.12694
    depth_sde_cm: 1.397
    depth_sde_cm_std: 0.15607
    depth_mae_cm: 4.6816
    depth_mae_cm_std: 1.0101
    pitch_aae_deg: 2.7756
    pitch_aae_deg_std: 0.070675
    elevator_iaci_deg_s: 102.52
    elevator_iaci_deg_s_std: 3.7241
    elevator_sdci_deg: 2.0904
    elevator_sdci_deg_std: 0.067099
    slew_deg_s: 11.988
    slew_deg_s_std: 0.47412
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.92924
    - 1.1857
    - 0.9183
    - 1.1522
    - 0.92912
    - 1.1763
    - 1.0315
    - 1.1951
    - 0.97857
    - 0.83523
    seeds_slew_deg_s:
    - 12.139
    - 13.063
    - 11.656
    - 11.668
    - 11.64
    - 12.217
    - 12.292
    - 12.055
    - 11.225
    - 11.923
- guidance:
    tf: 6.582
    lookahead: 8.911
  controller:
    beta: 0.2337
    k: 4.388
    phi: 3.182
  tuning:
    f1_depth_aae_cm: 1.0505
    f2_slew_deg_s: 12.731
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.95333
    depth_aae_cm_std: 0.048183
    depth_sde_cm: 1.3351
    depth_sde_cm_std: 0.05714
    depth_mae_cm: 4.2992
    depth_mae_cm_std: 0.38089
    pitch_aae_deg: 2.5698
    pitch_aae_deg_std: 0.026596
    elevator_iaci_deg_s: 107.9
    elevator_iaci_deg_s_std: 5.6053
    elevator_sdci_deg: 2.2449
    elevator_sdci_deg_std: 0.14036
    slew_deg_s: 12.897
    slew_deg_s_std: 0.68074
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.94611
    - 0.90721
    - 0.91705
    - 1.0424
    - 0.92958
    - 0.94673
    - 1.0139
    - 1.0122
    - 0.91776
    - 0.90047
    seeds_slew_deg_s:
    - 12.73
    - 14.593
    - 12.773
    - 12.912
    - 13.185
    - 12.84
    - 13.169
    - 12.598
    - 11.814
    - 12.358
- guidance:
    tf: 5.408
    lookahead: 5.343
  controller:
    beta: 0.2174
    k: 11.03
    phi: 8.468
  tuning:
    f1_depth_aae_cm: 1.0379
    f2_slew_deg_s: 12.737
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.99718
    depth_aae_cm_std: 0.12176
    depth_sde_cm: 1.2873
    depth_sde_cm_std: 0.10703
    depth_mae_cm: 4.1617
    depth_mae_cm_std: 0.55475
    pitch_aae_deg: 2.7483
    pitch_aae_deg_std: 0.046037
    elevator_iaci_deg_s: 108.91
    elevator_iaci_deg_s_std: 5.7919
    elevator_sdci_deg: 2.2887
    elevator_sdci_deg_std: 0.1393
    slew_deg_s: 12.89
    slew_deg_s_std: 0.73536
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.1296
    - 0.84371
    - 1.0101
    - 1.2518
    - 1.02
    - 0.85539
    - 0.93236
    - 1.0758
    - 0.95062
    - 0.90243
    seeds_slew_deg_s:
    - 12.943
    - 14.735
    - 12.707
    - 13.018
    - 12.882
    - 12.883
    - 13.137
    - 12.532
    - 11.654
    - 12.407
- guidance:
    tf: 4.761
    lookahead: 6.869
  controller:
    beta: 0.2174
    k: 11.03
    phi: 8.468
  tuning:
    f1_depth_aae_cm: 1.0279
    f2_slew_deg_s: 12.841
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.0578
    depth_aae_cm_std: 0.15847
    depth_sde_cm: 1.3602
    depth_sde_cm_std: 0.15477
    depth_mae_cm: 4.207
    depth_mae_cm_std: 0.80857
    pitch_aae_deg: 2.7726
    pitch_aae_deg_std: 0.053408
    elevator_iaci_deg_s: 111.64
    elevator_iaci_deg_s_std: 5.8364
    elevator_sdci_deg: 2.3524
    elevator_sdci_deg_std: 0.13416
    slew_deg_s: 13.022
    slew_deg_s_std: 0.75028
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.1869
    - 0.83166
    - 1.0247
    - 1.4232
    - 1.1138
    - 0.92376
    - 0.94893
    - 1.1227
    - 1.0522
    - 0.95038
    seeds_slew_deg_s:
    - 13.175
    - 14.832
    - 12.813
    - 13.135
    - 13.01
    - 12.967
    - 13.357
    - 12.826
    - 11.703
    - 12.405
- guidance:
    tf: 5.082
    lookahead: 16.45
  controller:
    beta: 0.2079
    k: 0.2087
    phi: 0.1299
  tuning:
    f1_depth_aae_cm: 1.0109
    f2_slew_deg_s: 12.897
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.93405
    depth_aae_cm_std: 0.079444
    depth_sde_cm: 1.2706
    depth_sde_cm_std: 0.14674
    depth_mae_cm: 4.339
    depth_mae_cm_std: 1.1853
    pitch_aae_deg: 2.396
    pitch_aae_deg_std: 0.077518
    elevator_iaci_deg_s: 113.93
    elevator_iaci_deg_s_std: 3.9205
    elevator_sdci_deg: 2.318
    elevator_sdci_deg_std: 0.069231
    slew_deg_s: 13.168
    slew_deg_s_std: 0.52762
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.89572
    - 1.0902
    - 0.90542
    - 1.0054
    - 0.9496
    - 0.99924
    - 0.92079
    - 0.88869
    - 0.90597
    - 0.7796
    seeds_slew_deg_s:
    - 13.209
    - 14.376
    - 12.819
    - 12.811
    - 12.74
    - 13.436
    - 13.571
    - 13.276
    - 12.37
    - 13.071
- guidance:
    tf: 5.346
    lookahead: 6.613
  controller:
    beta: 0.2337
    k: 4.388
    phi: 3.182
  tuning:
    f1_depth_aae_cm: 0.95247
    f2_slew_deg_s: 12.94
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.91147
    depth_aae_cm_std: 0.099478
    depth_sde_cm: 1.1934
    depth_sde_cm_std: 0.087282
    depth_mae_cm: 3.8726
    depth_mae_cm_std: 0.58461
    pitch_aae_deg: 2.5919
    pitch_aae_deg_std: 0.037701
    elevator_iaci_deg_s: 110.85
    elevator_iaci_deg_s_std: 5.7781
    elevator_sdci_deg: 2.3128
    elevator_sdci_deg_std: 0.14012
    slew_deg_s: 13.116
    slew_deg_s_std: 0.71865
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.0103
    - 0.80506
    - 0.91132
    - 1.1282
    - 0.9443
    - 0.77128
    - 0.88613
    - 0.94751
    - 0.88651
    - 0.82418
    seeds_slew_deg_s:
    - 13.103
    - 14.959
    - 13.003
    - 13.196
    - 13.151
    - 13.054
    - 13.327
    - 12.725
    - 11.947
    - 12.693
- guidance:
    tf: 4.921
    lookahead: 6.883
  controller:
    beta: 0.3267
    k: 25.73
    phi: 16.2
  tuning:
    f1_depth_aae_cm: 0.85819
    f2_slew_deg_s: 13.752
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.88865
    depth_aae_cm_std: 0.099232
    depth_sde_cm: 1.1519
    depth_sde_cm_std: 0.095286
    depth_mae_cm: 3.5934
    depth_mae_cm_std: 0.4509
    pitch_aae_deg: 2.2843
    pitch_aae_deg_std: 0.040207
    elevator_iaci_deg_s: 124.7
    elevator_iaci_deg_s_std: 4.9901
    elevator_sdci_deg: 2.4984
    elevator_sdci_deg_std: 0.10126
    slew_deg_s: 13.922
    slew_deg_s_std: 0.64447
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.9664
    - 0.72196
    - 0.93202
    - 0.95056
    - 0.90217
    - 0.73149
    - 0.92528
    - 1.0363
    - 0.92832
    - 0.79205
    seeds_slew_deg_s:
    - 13.88
    - 15.565
    - 13.665
    - 13.933
    - 13.87
    - 14.02
    - 14.208
    - 13.654
    - 12.885
    - 13.54
- guidance:
    tf: 4.921
    lookahead: 6.883
  controller:
    beta: 0.3267
    k: 25.73
    phi: 15.85
  tuning:
    f1_depth_aae_cm: 0.82342
    f2_slew_deg_s: 13.921
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.86088
    depth_aae_cm_std: 0.088052
    depth_sde_cm: 1.111
    depth_sde_cm_std: 0.08427
    depth_mae_cm: 3.4185
    depth_mae_cm_std: 0.47331
    pitch_aae_deg: 2.2323
    pitch_aae_deg_std: 0.038903
    elevator_iaci_deg_s: 126.03
    elevator_iaci_deg_s_std: 5.3091
    elevator_sdci_deg: 2.5279
    elevator_sdci_deg_std: 0.11223
    slew_deg_s: 14.138
    slew_deg_s_std: 0.66801
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.90375
    - 0.73426
    - 0.90866
    - 0.91351
    - 0.87957
    - 0.68284
    - 0.90523
    - 0.99113
    - 0.88442
    - 0.80541
    seeds_slew_deg_s:
    - 14.108
    - 15.836
    - 13.85
    - 14.113
    - 14.1
    - 14.241
    - 14.464
    - 13.863
    - 13.071
    - 13.734
- guidance:
    tf: 5.674
    lookahead: 14.22
  controller:
    beta: 0.4515
    k: 4.326
    phi: 2.6
  tuning:
    f1_depth_aae_cm: 0.81523
    f2_slew_deg_s: 14.98
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.77251
    depth_aae_cm_std: 0.067582
    depth_sde_cm: 1.0516
    depth_sde_cm_std: 0.090171
    depth_mae_cm: 3.4687
    depth_mae_cm_std: 0.38024
    pitch_aae_deg: 2.1481
    pitch_aae_deg_std: 0.02539
    elevator_iaci_deg_s: 139.49
    elevator_iaci_deg_s_std: 4.3939
    elevator_sdci_deg: 2.6751
    elevator_sdci_deg_std: 0.086331
    slew_deg_s: 15.038
    slew_deg_s_std: 0.51777
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.76363
    - 0.59889
    - 0.81867
    - 0.77262
    - 0.72076
    - 0.80019
    - 0.78712
    - 0.85222
    - 0.82929
    - 0.78175
    seeds_slew_deg_s:
    - 15.035
    - 16.284
    - 14.892
    - 14.914
    - 15.056
    - 15.268
    - 15.239
    - 14.882
    - 14.108
    - 14.707
- guidance:
    tf: 4.86
    lookahead: 14.22
  controller:
    beta: 0.4515
    k: 4.326
    phi: 2.6
  tuning:
    f1_depth_aae_cm: 0.76167
    f2_slew_deg_s: 15.071
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.75172
    depth_aae_cm_std: 0.059691
    depth_sde_cm: 1.0044
    depth_sde_cm_std: 0.071291
    depth_mae_cm: 3.2469
    depth_mae_cm_std: 0.49131
    pitch_aae_deg: 2.164
    pitch_aae_deg_std: 0.024965
    elevator_iaci_deg_s: 140.44
    elevator_iaci_deg_s_std: 4.2388
    elevator_sdci_deg: 2.6959
    elevator_sdci_deg_std: 0.085264
    slew_deg_s: 15.121
    slew_deg_s_std: 0.54086
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.75888
    - 0.64159
    - 0.78481
    - 0.8008
    - 0.65088
    - 0.79879
    - 0.73916
    - 0.82702
    - 0.78649
    - 0.72878
    seeds_slew_deg_s:
    - 15.169
    - 16.424
    - 14.917
    - 15.123
    - 14.933
    - 15.299
    - 15.415
    - 14.905
    - 14.162
    - 14.866
- guidance:
    tf: 4.921
    lookahead: 6.883
  controller:
    beta: 0.3225
    k: 30.39
    phi: 14.53
  tuning:
    f1_depth_aae_cm: 0.6927
    f2_slew_deg_s: 16.934
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.66902
    depth_aae_cm_std: 0.064494
    depth_sde_cm: 0.86861
    depth_sde_cm_std: 0.077252
    depth_mae_cm: 2.7209
    depth_mae_cm_std: 0.46542
    pitch_aae_deg: 1.7373
    pitch_aae_deg_std: 0.037205
    elevator_iaci_deg_s: 149.78
    elevator_iaci_deg_s_std: 9.7787
    elevator_sdci_deg: 3.1159
    elevator_sdci_deg_std: 0.23453
    slew_deg_s: 17.213
    slew_deg_s_std: 1.1412
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.73481
    - 0.67535
    - 0.78292
    - 0.62371
    - 0.68349
    - 0.60417
    - 0.6743
    - 0.58386
    - 0.59151
    - 0.73608
    seeds_slew_deg_s:
    - 17.152
    - 20.115
    - 16.986
    - 17.181
    - 17.387
    - 16.823
    - 17.894
    - 16.548
    - 15.465
    - 16.58
- guidance:
    tf: 4.688
    lookahead: 14.21
  controller:
    beta: 0.5568
    k: 3.504
    phi: 1.375
  tuning:
    f1_depth_aae_cm: 0.62337
    f2_slew_deg_s: 20.216
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.59671
    depth_aae_cm_std: 0.045685
    depth_sde_cm: 0.78075
    depth_sde_cm_std: 0.060309
    depth_mae_cm: 2.4564
    depth_mae_cm_std: 0.37235
    pitch_aae_deg: 1.437
    pitch_aae_deg_std: 0.028445
    elevator_iaci_deg_s: 191.85
    elevator_iaci_deg_s_std: 7.7083
    elevator_sdci_deg: 3.7144
    elevator_sdci_deg_std: 0.15571
    slew_deg_s: 20.179
    slew_deg_s_std: 0.85111
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.52054
    - 0.51103
    - 0.64292
    - 0.61225
    - 0.65299
    - 0.59444
    - 0.62293
    - 0.62225
    - 0.5736
    - 0.61416
    seeds_slew_deg_s:
    - 20.206
    - 22.224
    - 20.202
    - 19.695
    - 20.256
    - 19.865
    - 20.851
    - 19.827
    - 18.735
    - 19.931
- guidance:
    tf: 4.688
    lookahead: 14.21
  controller:
    beta: 0.5568
    k: 3.504
    phi: 1.204
  tuning:
    f1_depth_aae_cm: 0.6176
    f2_slew_deg_s: 22.158
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.55924
    depth_aae_cm_std: 0.036361
    depth_sde_cm: 0.73717
    depth_sde_cm_std: 0.045709
    depth_mae_cm: 2.3693
    depth_mae_cm_std: 0.38999
    pitch_aae_deg: 1.2631
    pitch_aae_deg_std: 0.031924
    elevator_iaci_deg_s: 209.55
    elevator_iaci_deg_s_std: 9.9803
    elevator_sdci_deg: 4.113
    elevator_sdci_deg_std: 0.21396
    slew_deg_s: 22.19
    slew_deg_s_std: 1.1244
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.51594
    - 0.5085
    - 0.6112
    - 0.576
    - 0.62206
    - 0.54949
    - 0.57269
    - 0.55421
    - 0.52007
    - 0.56223
    seeds_slew_deg_s:
    - 22.256
    - 24.79
    - 22.411
    - 21.315
    - 22.614
    - 21.461
    - 22.99
    - 21.642
    - 20.346
    - 22.076
- guidance:
    tf: 4.421
    lookahead: 13.33
  controller:
    beta: 0.6186
    k: 3.426
    phi: 1.239
  tuning:
    f1_depth_aae_cm: 0.61463
    f2_slew_deg_s: 22.262
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.59255
    depth_aae_cm_std: 0.05193
    depth_sde_cm: 0.77639
    depth_sde_cm_std: 0.060318
    depth_mae_cm: 2.4559
    depth_mae_cm_std: 0.38708
    pitch_aae_deg: 1.3302
    pitch_aae_deg_std: 0.028985
    elevator_iaci_deg_s: 213.5
    elevator_iaci_deg_s_std: 8.4636
    elevator_sdci_deg: 4.1046
    elevator_sdci_deg_std: 0.17002
    slew_deg_s: 22.116
    slew_deg_s_std: 0.93502
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.52019
    - 0.53168
    - 0.65259
    - 0.63465
    - 0.65574
    - 0.59038
    - 0.62695
    - 0.60448
    - 0.50742
    - 0.60138
    seeds_slew_deg_s:
    - 22.313
    - 24.248
    - 22.248
    - 21.478
    - 22.275
    - 21.713
    - 22.928
    - 21.419
    - 20.575
    - 21.959
- guidance:
    tf: 4.66
    lookahead: 14.21
  controller:
    beta: 0.5717
    k: 4.386
    phi: 1.375
  tuning:
    f1_depth_aae_cm: 0.61178
    f2_slew_deg_s: 24.147
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.54128
    depth_aae_cm_std: 0.037899
    depth_sde_cm: 0.71792
    depth_sde_cm_std: 0.047356
    depth_mae_cm: 2.3577
    depth_mae_cm_std: 0.37165
    pitch_aae_deg: 1.1598
    pitch_aae_deg_std: 0.032199
    elevator_iaci_deg_s: 227.97
    elevator_iaci_deg_s_std: 12.286
    elevator_sdci_deg: 4.5096
    elevator_sdci_deg_std: 0.26804
    slew_deg_s: 24.141
    slew_deg_s_std: 1.3871
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.50561
    - 0.49144
    - 0.55773
    - 0.57271
    - 0.62852
    - 0.53485
    - 0.53705
    - 0.54112
    - 0.50037
    - 0.54338
    seeds_slew_deg_s:
    - 24.207
    - 27.223
    - 24.558
    - 23.044
    - 25.009
    - 22.919
    - 24.991
    - 23.29
    - 21.981
    - 24.184
- guidance:
    tf: 4.688
    lookahead: 13.35
  controller:
    beta: 0.6204
    k: 4.245
    phi: 1.243
  tuning:
    f1_depth_aae_cm: 0.61098
    f2_slew_deg_s: 26.194
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.54642
    depth_aae_cm_std: 0.044014
    depth_sde_cm: 0.72798
    depth_sde_cm_std: 0.058386
    depth_mae_cm: 2.3957
    depth_mae_cm_std: 0.39517
    pitch_aae_deg: 1.0883
    pitch_aae_deg_std: 0.032731
    elevator_iaci_deg_s: 249.4
    elevator_iaci_deg_s_std: 13.709
    elevator_sdci_deg: 4.9104
    elevator_sdci_deg_std: 0.2951
    slew_deg_s: 26.09
    slew_deg_s_std: 1.5147
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.49563
    - 0.50878
    - 0.54347
    - 0.58989
    - 0.64792
    - 0.54741
    - 0.54568
    - 0.54054
    - 0.49091
    - 0.55394
    seeds_slew_deg_s:
    - 26.286
    - 29.241
    - 26.577
    - 24.49
    - 27.299
    - 24.695
    - 26.932
    - 25.189
    - 23.815
    - 26.372
- guidance:
    tf: 4.421
    lookahead: 13.33
  controller:
    beta: 0.6185
    k: 3.466
    phi: 0.9788
  tuning:
    f1_depth_aae_cm: 0.59987
    f2_slew_deg_s: 27.248
    violation: 0.0
  evaluation:
    depth_aae_cm: 0.54668
    depth_aae_cm_std: 0.035217
    depth_sde_cm: 0.72217
    depth_sde_cm_std: 0.043405
    depth_mae_cm: 2.4184
    depth_mae_cm_std: 0.34707
    pitch_aae_deg: 1.0583
    pitch_aae_deg_std: 0.032378
    elevator_iaci_deg_s: 259.06
    elevator_iaci_deg_s_std: 15.272
    elevator_sdci_deg: 5.1342
    elevator_sdci_deg_std: 0.33958
    slew_deg_s: 27.254
    slew_deg_s_std: 1.7407
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 0.52789
    - 0.5167
    - 0.56214
    - 0.57443
    - 0.62252
    - 0.54136
    - 0.54278
    - 0.54111
    - 0.48168
    - 0.55614
    seeds_slew_deg_s:
    - 27.609
    - 31.046
    - 27.601
    - 25.529
    - 28.541
    - 25.56
    - 28.12
    - 26.22
    - 24.752
    - 27.559
paper:
  tuning:
    f1_depth_aae_cm: 50.712
    f2_slew_deg_s: 2.6549
    violation: 8.3146
  evaluation:
    depth_aae_cm: 40.888
    depth_aae_cm_std: 0.17684
    depth_sde_cm: 36.451
    depth_sde_cm_std: 0.27284
    depth_mae_cm: 101.61
    depth_mae_cm_std: 0.56831
    pitch_aae_deg: 38.924
    pitch_aae_deg_std: 0.13167
    elevator_iaci_deg_s: 56.657
    elevator_iaci_deg_s_std: 0.61151
    elevator_sdci_deg: 1.0977
    elevator_sdci_deg_std: 0.0069008
    slew_deg_s: 2.6197
    slew_deg_s_std: 0.097564
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 40.502
    - 41.013
    - 41.061
    - 40.797
    - 40.778
    - 40.816
    - 41.022
    - 40.771
    - 41.044
    - 41.08
    seeds_slew_deg_s:
    - 2.681
    - 2.805
    - 2.4931
    - 2.5544
    - 2.527
    - 2.7545
    - 2.6433
    - 2.6333
    - 2.5654
    - 2.5401
restarts:
- seed: 0
  sims: 1600
  hypervolume: 21.589
  front:
  - - 731.53
    - 0.00066326
  - - 714.17
    - 0.00077176
  - - 648.97
    - 0.0010213
  - - 590.91
    - 0.012469
  - - 537.78
    - 0.023496
  - - 490.12
    - 0.027755
  - - 471.44
    - 0.029565
  - - 427.44
    - 0.038322
  - - 368.46
    - 0.068655
  - - 281.06
    - 0.22011
  - - 265.01
    - 0.24638
  - - 264.24
    - 2.5088
  - - 251.5
    - 2.5715
  - - 212.57
    - 2.7049
  - - 196.26
    - 2.7302
  - - 13.439
    - 3.5734
  - - 12.733
    - 3.826
  - - 6.2595
    - 5.9276
  - - 3.6884
    - 7.8997
  - - 1.8254
    - 9.4868
  - - 1.0505
    - 12.73
  - - 0.95244
    - 12.939
  - - 0.81543
    - 14.979
  - - 0.7618
    - 15.07
  - - 0.71161
    - 17.104
  - - 0.7115
    - 17.108
  - - 0.62342
    - 20.213
  - - 0.61759
    - 22.149
  - - 0.61464
    - 22.261
  - - 0.61175
    - 24.143
  - - 0.61108
    - 26.196
  - - 0.59985
    - 27.25
- seed: 1
  sims: 1600
  hypervolume: 16.912
  front:
  - - 708.05
    - 0.0015979
  - - 694.06
    - 0.0021092
  - - 658.61
    - 0.0025188
  - - 619.78
    - 0.0031802
  - - 606.21
    - 0.0054273
  - - 572.25
    - 0.0069744
  - - 530.27
    - 0.017231
  - - 478.7
    - 0.021481
  - - 438.7
    - 0.028441
  - - 414.21
    - 0.034787
  - - 388.65
    - 0.06764
  - - 347.96
    - 0.69769
  - - 326.67
    - 1.1835
  - - 317.49
    - 2.4252
  - - 305.85
    - 2.4689
  - - 263.87
    - 2.9745
  - - 244.68
    - 3.2116
  - - 20.029
    - 3.5411
  - - 14.686
    - 3.8041
  - - 14.194
    - 5.2558
  - - 7.1725
    - 6.1475
  - - 4.9346
    - 7.8845
  - - 4.2929
    - 7.9983
  - - 1.4173
    - 11.216
  - - 1.1464
    - 11.842
  - - 1.0109
    - 12.897
  - - 0.80554
    - 15.419
  - - 0.80363
    - 17.914
  - - 0.76568
    - 19.085
  - - 0.70012
    - 21.076
  - - 0.67995
    - 22.445
  - - 0.65292
    - 23.165
- seed: 2
  sims: 1600
  hypervolume: 19.701
  front:
  - - 732.24
    - 0.00095117
  - - 730.57
    - 0.00097335
  - - 677.35
    - 0.0012835
  - - 676.01
    - 0.0013283
  - - 632.86
    - 0.0019403
  - - 621.68
    - 0.0023663
  - - 562.13
    - 0.0067034
  - - 539.6
    - 0.01911
  - - 519.4
    - 0.023428
  - - 464.11
    - 0.027216
  - - 421.03
    - 0.030595
  - - 386.55
    - 0.07019
  - - 243.8
    - 0.36127
  - - 17.899
    - 2.5484
  - - 15.703
    - 3.2457
  - - 13.8
    - 4.3566
  - - 10.169
    - 4.9225
  - - 8.279
    - 5.7615
  - - 7.3488
    - 6.3274
  - - 5.7454
    - 6.9773
  - - 3.7274
    - 8.254
  - - 3.3113
    - 9.0113
  - - 2.988
    - 9.5145
  - - 2.1267
    - 9.9398
  - - 1.7056
    - 11.047
  - - 1.2022
    - 11.838
  - - 1.0377
    - 12.734
  - - 1.0308
    - 12.84
  - - 0.85668
    - 13.753
  - - 0.82897
    - 13.925
  - - 0.78073
    - 16.885
  - - 0.69276
    - 16.93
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
  date: '2026-12-17T17:22:25Z'
  wall_seconds: 260.57
  simulation_seconds: 266.23
