# Tracking-effort front, written by depthbench-tune --fronts (docs/tuning.md); do not edit by hand.
# points: the rounded front (tuning objectives f1, f2; evaluation means over seeds 0-9);
# gains=tuned selects from it (tuned_effort=<deg/s>).
plant: remus100
guidance: proposed
controller: pid
points:
- guidance:
    tf: 49.37
    lookahead: 12.14
  controller:
    kp: 0.001264
    ki: 2.034e-05
    kd: 0.001236
  tuning:
    f1_depth_aae_cm: 1280.4
    f2_slew_deg_s: 0.025522
    violation: 0.0
  evaluation:
    depth_aae_cm: 1132.6
    depth_aae_cm_std: 0.52142
    depth_sde_cm: 571.84
    depth_sde_cm_std: 0.095776
    depth_mae_cm: 2275.3
    depth_mae_cm_std: 1.3605
    pitch_aae_deg: 132.39
    pitch_aae_deg_std: 0.057453
    elevator_iaci_deg_s: 508.38
    elevator_iaci_deg_s_std: 0.0095544
    elevator_sdci_deg: 0.13951
    elevator_sdci_deg_std: 5.4301e-05
    slew_deg_s: 0.024557
    slew_deg_s_std: 0.00078197
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 1132.6
    - 1133.3
    - 1133.6
    - 1132.6
    - 1131.9
    - 1132.5
    - 1133.0
    - 1132.5
    - 1132.4
    - 1131.9
    seeds_slew_deg_s:
    - 0.024653
    - 0.026286
    - 0.023751
    - 0.023454
    - 0.024451
    - 0.024886
    - 0.024812
    - 0.025244
    - 0.023969
    - 0.024062
- guidance:
    tf: 39.56
    lookahead: 15.67
  controller:
    kp: 0.001626
    ki: 1.102e-05
    kd: 0.001186
  tuning:
    f1_depth_aae_cm: 1264.0
    f2_slew_deg_s: 0.025768
    violation: 0.0
  evaluation:
    depth_aae_cm: 1114.7
    depth_aae_cm_std: 0.49131
    depth_sde_cm: 561.49
    depth_sde_cm_std: 0.11307
    depth_mae_cm: 2235.3
    depth_mae_cm_std: 1.2004
    pitch_aae_deg: 149.72
    pitch_aae_deg_std: 0.068732
    elevator_iaci_deg_s: 505.71
    elevator_iaci_deg_s_std: 0.0097206
    elevator_sdci_deg: 0.16458
    elevator_sdci_deg_std: 5.6825e-05
    slew_deg_s: 0.024456
    slew_deg_s_std: 0.00074291
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 1114.6
    - 1115.4
    - 1115.7
    - 1114.7
    - 1114.0
    - 1114.6
    - 1115.0
    - 1114.6
    - 1114.6
    - 1114.1
    seeds_slew_deg_s:
    - 0.024539
    - 0.026091
    - 0.023644
    - 0.023402
    - 0.024269
    - 0.024736
    - 0.024717
    - 0.025149
    - 0.02397
    - 0.024042
- guidance:
    tf: 32.54
    lookahead: 15.92
  controller:
    kp: 0.001636
    ki: 1.258e-05
    kd: 0.001342
  tuning:
    f1_depth_aae_cm: 1239.6
    f2_slew_deg_s: 0.029675
    violation: 0.0
  evaluation:
    depth_aae_cm: 1085.4
    depth_aae_cm_std: 0.45689
    depth_sde_cm: 544.12
    depth_sde_cm_std: 0.15395
    depth_mae_cm: 2164.8
    depth_mae_cm_std: 1.0317
    pitch_aae_deg: 183.23
    pitch_aae_deg_std: 0.08664
    elevator_iaci_deg_s: 501.06
    elevator_iaci_deg_s_std: 0.012489
    elevator_sdci_deg: 0.20799
    elevator_sdci_deg_std: 6.2063e-05
    slew_deg_s: 0.027866
    slew_deg_s_std: 0.0008344
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 1085.3
    - 1086.0
    - 1086.3
    - 1085.4
    - 1084.7
    - 1085.2
    - 1085.7
    - 1085.3
    - 1085.2
    - 1084.8
    seeds_slew_deg_s:
    - 0.028006
    - 0.029689
    - 0.026969
    - 0.026631
    - 0.02766
    - 0.028144
    - 0.028173
    - 0.028638
    - 0.027338
    - 0.027418
- guidance:
    tf: 24.18
    lookahead: 18.54
  controller:
    kp: 0.001825
    ki: 1.228e-05
    kd: 0.001069
  tuning:
    f1_depth_aae_cm: 1180.8
    f2_slew_deg_s: 0.029685
    violation: 0.0
  evaluation:
    depth_aae_cm: 1014.6
    depth_aae_cm_std: 0.30046
    depth_sde_cm: 504.7
    depth_sde_cm_std: 0.1482
    depth_mae_cm: 2000.3
    depth_mae_cm_std: 0.4279
    pitch_aae_deg: 247.59
    pitch_aae_deg_std: 0.092939
    elevator_iaci_deg_s: 490.52
    elevator_iaci_deg_s_std: 0.014337
    elevator_sdci_deg: 0.29819
    elevator_sdci_deg_std: 5.2164e-05
    slew_deg_s: 0.026091
    slew_deg_s_std: 0.00058632
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 1014.5
    - 1015.0
    - 1015.1
    - 1014.6
    - 1014.1
    - 1014.4
    - 1014.7
    - 1014.5
    - 1014.5
    - 1014.2
    seeds_slew_deg_s:
    - 0.026214
    - 0.027307
    - 0.025434
    - 0.025212
    - 0.025829
    - 0.026181
    - 0.026323
    - 0.026765
    - 0.025758
    - 0.025882
- guidance:
    tf: 21.77
    lookahead: 18.15
  controller:
    kp: 0.001905
    ki: 1.23e-05
    kd: 0.00126
  tuning:
    f1_depth_aae_cm: 1146.2
    f2_slew_deg_s: 0.034686
    violation: 0.0
  evaluation:
    depth_aae_cm: 975.04
    depth_aae_cm_std: 0.15273
    depth_sde_cm: 482.61
    depth_sde_cm_std: 0.21329
    depth_mae_cm: 1908.1
    depth_mae_cm_std: 0.085616
    pitch_aae_deg: 280.25
    pitch_aae_deg_std: 0.069665
    elevator_iaci_deg_s: 484.64
    elevator_iaci_deg_s_std: 0.011819
    elevator_sdci_deg: 0.34728
    elevator_sdci_deg_std: 2.9194e-05
    slew_deg_s: 0.030303
    slew_deg_s_std: 0.00069181
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 975.04
    - 975.26
    - 975.28
    - 975.05
    - 974.79
    - 974.96
    - 975.18
    - 975.0
    - 975.05
    - 974.84
    seeds_slew_deg_s:
    - 0.030483
    - 0.031715
    - 0.029513
    - 0.029244
    - 0.030064
    - 0.030444
    - 0.030578
    - 0.03108
    - 0.029864
    - 0.030049
- guidance:
    tf: 16.69
    lookahead: 18.15
  controller:
    kp: 0.001854
    ki: 1.23e-05
    kd: 0.001076
  tuning:
    f1_depth_aae_cm: 1061.7
    f2_slew_deg_s: 0.038931
    violation: 0.0
  evaluation:
    depth_aae_cm: 875.99
    depth_aae_cm_std: 0.050354
    depth_sde_cm: 431.65
    depth_sde_cm_std: 0.20971
    depth_mae_cm: 1684.5
    depth_mae_cm_std: 0.45236
    pitch_aae_deg: 387.11
    pitch_aae_deg_std: 0.038637
    elevator_iaci_deg_s: 470.83
    elevator_iaci_deg_s_std: 0.0076952
    elevator_sdci_deg: 0.45502
    elevator_sdci_deg_std: 9.3253e-05
    slew_deg_s: 0.031692
    slew_deg_s_std: 0.00051207
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 876.04
    - 875.99
    - 875.89
    - 875.99
    - 875.96
    - 875.96
    - 876.07
    - 875.96
    - 876.06
    - 875.99
    seeds_slew_deg_s:
    - 0.031994
    - 0.032452
    - 0.031068
    - 0.03095
    - 0.031318
    - 0.031762
    - 0.031856
    - 0.032539
    - 0.031344
    - 0.031633
- guidance:
    tf: 19.15
    lookahead: 19.24
  controller:
    kp: 0.002377
    ki: 2.695e-05
    kd: 0.001223
  tuning:
    f1_depth_aae_cm: 1035.0
    f2_slew_deg_s: 0.042503
    violation: 0.0
  evaluation:
    depth_aae_cm: 841.33
    depth_aae_cm_std: 0.3015
    depth_sde_cm: 410.62
    depth_sde_cm_std: 0.32455
    depth_mae_cm: 1598.0
    depth_mae_cm_std: 1.0642
    pitch_aae_deg: 295.79
    pitch_aae_deg_std: 0.063088
    elevator_iaci_deg_s: 465.65
    elevator_iaci_deg_s_std: 0.0064455
    elevator_sdci_deg: 0.49349
    elevator_sdci_deg_std: 0.00026024
    slew_deg_s: 0.035016
    slew_deg_s_std: 0.00062746
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 841.52
    - 841.0
    - 840.61
    - 841.32
    - 841.67
    - 841.36
    - 841.4
    - 841.3
    - 841.53
    - 841.63
    seeds_slew_deg_s:
    - 0.035392
    - 0.036009
    - 0.034147
    - 0.034123
    - 0.034619
    - 0.035095
    - 0.035224
    - 0.035977
    - 0.034687
    - 0.034885
- guidance:
    tf: 23.98
    lookahead: 15.58
  controller:
    kp: 0.003808
    ki: 1.145e-05
    kd: 0.001342
  tuning:
    f1_depth_aae_cm: 1030.8
    f2_slew_deg_s: 0.044687
    violation: 0.0
  evaluation:
    depth_aae_cm: 844.8
    depth_aae_cm_std: 1.0426
    depth_sde_cm: 411.3
    depth_sde_cm_std: 0.40883
    depth_mae_cm: 1603.4
    depth_mae_cm_std: 1.8203
    pitch_aae_deg: 218.34
    pitch_aae_deg_std: 0.24526
    elevator_iaci_deg_s: 468.45
    elevator_iaci_deg_s_std: 0.057889
    elevator_sdci_deg: 0.47195
    elevator_sdci_deg_std: 0.00071136
    slew_deg_s: 0.037063
    slew_deg_s_std: 0.00078454
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 845.5
    - 843.63
    - 842.54
    - 844.66
    - 846.41
    - 844.83
    - 845.04
    - 844.49
    - 845.1
    - 845.84
    seeds_slew_deg_s:
    - 0.037493
    - 0.038444
    - 0.035747
    - 0.035959
    - 0.036637
    - 0.037152
    - 0.03751
    - 0.037881
    - 0.036949
    - 0.036855
- guidance:
    tf: 24.18
    lookahead: 15.58
  controller:
    kp: 0.004555
    ki: 1.145e-05
    kd: 0.001343
  tuning:
    f1_depth_aae_cm: 987.97
    f2_slew_deg_s: 0.047886
    violation: 0.0
  evaluation:
    depth_aae_cm: 785.91
    depth_aae_cm_std: 1.7591
    depth_sde_cm: 385.16
    depth_sde_cm_std: 0.33051
    depth_mae_cm: 1481.2
    depth_mae_cm_std: 3.1499
    pitch_aae_deg: 201.0
    pitch_aae_deg_std: 0.43996
    elevator_iaci_deg_s: 463.74
    elevator_iaci_deg_s_std: 0.12573
    elevator_sdci_deg: 0.50277
    elevator_sdci_deg_std: 0.0013394
    slew_deg_s: 0.038814
    slew_deg_s_std: 0.00074656
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 787.27
    - 783.99
    - 782.24
    - 785.66
    - 788.8
    - 785.93
    - 786.56
    - 785.13
    - 786.09
    - 787.47
    seeds_slew_deg_s:
    - 0.039268
    - 0.039949
    - 0.037404
    - 0.037728
    - 0.038601
    - 0.03896
    - 0.03915
    - 0.039619
    - 0.038925
    - 0.038541
- guidance:
    tf: 12.87
    lookahead: 19.73
  controller:
    kp: 0.0018
    ki: 1.351e-05
    kd: 0.0013
  tuning:
    f1_depth_aae_cm: 941.06
    f2_slew_deg_s: 0.048503
    violation: 0.0
  evaluation:
    depth_aae_cm: 737.11
    depth_aae_cm_std: 0.29319
    depth_sde_cm: 366.94
    depth_sde_cm_std: 0.30464
    depth_mae_cm: 1389.2
    depth_mae_cm_std: 0.86553
    pitch_aae_deg: 511.5
    pitch_aae_deg_std: 0.097081
    elevator_iaci_deg_s: 453.5
    elevator_iaci_deg_s_std: 0.0088343
    elevator_sdci_deg: 0.57019
    elevator_sdci_deg_std: 0.00033935
    slew_deg_s: 0.038488
    slew_deg_s_std: 0.00059554
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 737.27
    - 736.77
    - 736.4
    - 737.11
    - 737.4
    - 737.17
    - 737.13
    - 737.11
    - 737.31
    - 737.41
    seeds_slew_deg_s:
    - 0.038905
    - 0.03924
    - 0.037701
    - 0.037637
    - 0.038077
    - 0.03861
    - 0.038695
    - 0.039505
    - 0.038037
    - 0.038473
- guidance:
    tf: 16.69
    lookahead: 18.15
  controller:
    kp: 0.003813
    ki: 1.23e-05
    kd: 0.001002
  tuning:
    f1_depth_aae_cm: 867.45
    f2_slew_deg_s: 0.051314
    violation: 0.0
  evaluation:
    depth_aae_cm: 662.19
    depth_aae_cm_std: 0.93319
    depth_sde_cm: 330.91
    depth_sde_cm_std: 0.32785
    depth_mae_cm: 1239.0
    depth_mae_cm_std: 1.1237
    pitch_aae_deg: 300.23
    pitch_aae_deg_std: 0.32971
    elevator_iaci_deg_s: 446.92
    elevator_iaci_deg_s_std: 0.078064
    elevator_sdci_deg: 0.61097
    elevator_sdci_deg_std: 0.00099378
    slew_deg_s: 0.03843
    slew_deg_s_std: 0.00057643
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 663.07
    - 661.19
    - 660.21
    - 662.07
    - 663.61
    - 662.36
    - 662.71
    - 661.67
    - 662.15
    - 662.83
    seeds_slew_deg_s:
    - 0.039115
    - 0.03904
    - 0.037456
    - 0.037767
    - 0.038078
    - 0.038378
    - 0.038559
    - 0.039377
    - 0.038278
    - 0.038255
- guidance:
    tf: 10.38
    lookahead: 15.67
  controller:
    kp: 0.001626
    ki: 1.102e-05
    kd: 0.00118
  tuning:
    f1_depth_aae_cm: 837.51
    f2_slew_deg_s: 0.054802
    violation: 0.0
  evaluation:
    depth_aae_cm: 629.22
    depth_aae_cm_std: 0.44696
    depth_sde_cm: 321.76
    depth_sde_cm_std: 0.27687
    depth_mae_cm: 1178.3
    depth_mae_cm_std: 0.61946
    pitch_aae_deg: 671.82
    pitch_aae_deg_std: 0.3014
    elevator_iaci_deg_s: 441.41
    elevator_iaci_deg_s_std: 0.030756
    elevator_sdci_deg: 0.64831
    elevator_sdci_deg_std: 0.00059787
    slew_deg_s: 0.040646
    slew_deg_s_std: 0.00049875
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 629.45
    - 628.68
    - 628.18
    - 629.2
    - 629.71
    - 629.32
    - 629.21
    - 629.23
    - 629.49
    - 629.73
    seeds_slew_deg_s:
    - 0.041118
    - 0.040926
    - 0.040021
    - 0.040012
    - 0.040224
    - 0.040802
    - 0.040707
    - 0.041668
    - 0.040271
    - 0.040707
- guidance:
    tf: 10.2
    lookahead: 15.24
  controller:
    kp: 0.001854
    ki: 1.23e-05
    kd: 0.00109
  tuning:
    f1_depth_aae_cm: 776.6
    f2_slew_deg_s: 0.057376
    violation: 0.0
  evaluation:
    depth_aae_cm: 566.27
    depth_aae_cm_std: 0.52826
    depth_sde_cm: 297.49
    depth_sde_cm_std: 0.25854
    depth_mae_cm: 1065.8
    depth_mae_cm_std: 0.5336
    pitch_aae_deg: 634.33
    pitch_aae_deg_std: 0.39311
    elevator_iaci_deg_s: 435.3
    elevator_iaci_deg_s_std: 0.046758
    elevator_sdci_deg: 0.67999
    elevator_sdci_deg_std: 0.00076821
    slew_deg_s: 0.041315
    slew_deg_s_std: 0.00047127
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 566.58
    - 565.64
    - 565.05
    - 566.24
    - 566.89
    - 566.39
    - 566.31
    - 566.24
    - 566.54
    - 566.84
    seeds_slew_deg_s:
    - 0.041797
    - 0.041411
    - 0.040698
    - 0.040779
    - 0.04098
    - 0.04148
    - 0.041328
    - 0.042346
    - 0.040986
    - 0.041348
- guidance:
    tf: 15.24
    lookahead: 12.14
  controller:
    kp: 0.004617
    ki: 1.296e-05
    kd: 0.001218
  tuning:
    f1_depth_aae_cm: 717.85
    f2_slew_deg_s: 0.062424
    violation: 0.0
  evaluation:
    depth_aae_cm: 494.09
    depth_aae_cm_std: 0.25207
    depth_sde_cm: 276.17
    depth_sde_cm_std: 0.02294
    depth_mae_cm: 958.56
    depth_mae_cm_std: 0.51134
    pitch_aae_deg: 284.66
    pitch_aae_deg_std: 0.049742
    elevator_iaci_deg_s: 436.16
    elevator_iaci_deg_s_std: 0.011638
    elevator_sdci_deg: 0.67728
    elevator_sdci_deg_std: 0.00013315
    slew_deg_s: 0.043705
    slew_deg_s_std: 0.00056827
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 494.35
    - 493.87
    - 493.55
    - 494.07
    - 494.5
    - 494.08
    - 494.25
    - 493.94
    - 494.1
    - 494.22
    seeds_slew_deg_s:
    - 0.043123
    - 0.044751
    - 0.043773
    - 0.042967
    - 0.04325
    - 0.044206
    - 0.043932
    - 0.044345
    - 0.043554
    - 0.043152
- guidance:
    tf: 15.24
    lookahead: 12.14
  controller:
    kp: 0.004617
    ki: 1.319e-05
    kd: 0.001218
  tuning:
    f1_depth_aae_cm: 717.41
    f2_slew_deg_s: 0.06245
    violation: 0.0
  evaluation:
    depth_aae_cm: 493.52
    depth_aae_cm_std: 0.25198
    depth_sde_cm: 275.92
    depth_sde_cm_std: 0.023001
    depth_mae_cm: 957.61
    depth_mae_cm_std: 0.50855
    pitch_aae_deg: 284.39
    pitch_aae_deg_std: 0.049683
    elevator_iaci_deg_s: 436.09
    elevator_iaci_deg_s_std: 0.011615
    elevator_sdci_deg: 0.67755
    elevator_sdci_deg_std: 0.00013304
    slew_deg_s: 0.043719
    slew_deg_s_std: 0.00056817
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 493.78
    - 493.29
    - 492.98
    - 493.5
    - 493.93
    - 493.51
    - 493.68
    - 493.37
    - 493.53
    - 493.65
    seeds_slew_deg_s:
    - 0.043136
    - 0.044763
    - 0.043788
    - 0.042981
    - 0.043262
    - 0.044219
    - 0.043947
    - 0.044359
    - 0.043565
    - 0.043166
- guidance:
    tf: 10.96
    lookahead: 15.67
  controller:
    kp: 0.003329
    ki: 1.091e-05
    kd: 0.00118
  tuning:
    f1_depth_aae_cm: 627.54
    f2_slew_deg_s: 0.06273
    violation: 0.0
  evaluation:
    depth_aae_cm: 419.09
    depth_aae_cm_std: 1.2161
    depth_sde_cm: 254.8
    depth_sde_cm_std: 0.077661
    depth_mae_cm: 849.86
    depth_mae_cm_std: 0.37494
    pitch_aae_deg: 422.4
    pitch_aae_deg_std: 0.96673
    elevator_iaci_deg_s: 427.91
    elevator_iaci_deg_s_std: 0.20637
    elevator_sdci_deg: 0.70699
    elevator_sdci_deg_std: 0.0020871
    slew_deg_s: 0.043523
    slew_deg_s_std: 0.00072159
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 420.09
    - 417.65
    - 416.41
    - 418.97
    - 420.81
    - 419.38
    - 419.47
    - 418.68
    - 419.25
    - 420.16
    seeds_slew_deg_s:
    - 0.04423
    - 0.044087
    - 0.042292
    - 0.042583
    - 0.043198
    - 0.043458
    - 0.04354
    - 0.04489
    - 0.043408
    - 0.043541
- guidance:
    tf: 7.701
    lookahead: 12.54
  controller:
    kp: 0.001484
    ki: 1.34e-05
    kd: 0.002077
  tuning:
    f1_depth_aae_cm: 614.11
    f2_slew_deg_s: 0.071403
    violation: 0.0
  evaluation:
    depth_aae_cm: 386.2
    depth_aae_cm_std: 2.0098
    depth_sde_cm: 246.03
    depth_sde_cm_std: 0.40584
    depth_mae_cm: 806.9
    depth_mae_cm_std: 0.40329
    pitch_aae_deg: 787.33
    pitch_aae_deg_std: 3.07
    elevator_iaci_deg_s: 425.96
    elevator_iaci_deg_s_std: 0.33472
    elevator_sdci_deg: 0.68978
    elevator_sdci_deg_std: 0.0035215
    slew_deg_s: 0.052398
    slew_deg_s_std: 0.0011003
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 386.69
    - 383.66
    - 381.99
    - 386.04
    - 388.45
    - 386.48
    - 385.4
    - 386.66
    - 387.69
    - 388.98
    seeds_slew_deg_s:
    - 0.053229
    - 0.053695
    - 0.050612
    - 0.050555
    - 0.052035
    - 0.05293
    - 0.052621
    - 0.053978
    - 0.051968
    - 0.052357
- guidance:
    tf: 39.48
    lookahead: 15.65
  controller:
    kp: 0.00672
    ki: 0.004488
    kd: 0.001669
  tuning:
    f1_depth_aae_cm: 167.18
    f2_slew_deg_s: 0.10061
    violation: 0.0
  evaluation:
    depth_aae_cm: 183.16
    depth_aae_cm_std: 0.36541
    depth_sde_cm: 173.76
    depth_sde_cm_std: 0.86943
    depth_mae_cm: 483.45
    depth_mae_cm_std: 1.1682
    pitch_aae_deg: 20.204
    pitch_aae_deg_std: 0.026292
    elevator_iaci_deg_s: 383.71
    elevator_iaci_deg_s_std: 0.11259
    elevator_sdci_deg: 1.6627
    elevator_sdci_deg_std: 0.0033459
    slew_deg_s: 0.097652
    slew_deg_s_std: 0.00045663
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 182.9
    - 183.69
    - 183.9
    - 183.15
    - 182.73
    - 182.99
    - 182.94
    - 183.3
    - 183.25
    - 182.77
    seeds_slew_deg_s:
    - 0.097788
    - 0.097525
    - 0.097594
    - 0.096818
    - 0.097587
    - 0.097722
    - 0.097866
    - 0.098632
    - 0.09787
    - 0.097114
- guidance:
    tf: 17.72
    lookahead: 11.51
  controller:
    kp: 0.02756
    ki: 0.0022
    kd: 0.004286
  tuning:
    f1_depth_aae_cm: 156.75
    f2_slew_deg_s: 0.19116
    violation: 0.0
  evaluation:
    depth_aae_cm: 160.85
    depth_aae_cm_std: 0.079155
    depth_sde_cm: 182.69
    depth_sde_cm_std: 0.084394
    depth_mae_cm: 443.89
    depth_mae_cm_std: 0.20528
    pitch_aae_deg: 34.768
    pitch_aae_deg_std: 0.014721
    elevator_iaci_deg_s: 371.29
    elevator_iaci_deg_s_std: 0.030104
    elevator_sdci_deg: 1.9828
    elevator_sdci_deg_std: 0.00067222
    slew_deg_s: 0.18581
    slew_deg_s_std: 0.0020735
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 160.87
    - 160.81
    - 160.99
    - 160.71
    - 160.86
    - 160.74
    - 160.87
    - 160.85
    - 160.87
    - 160.95
    seeds_slew_deg_s:
    - 0.18684
    - 0.18846
    - 0.18515
    - 0.187
    - 0.1869
    - 0.1868
    - 0.18691
    - 0.18562
    - 0.18081
    - 0.18365
- guidance:
    tf: 19.29
    lookahead: 13.23
  controller:
    kp: 0.02661
    ki: 0.00217
    kd: 0.01205
  tuning:
    f1_depth_aae_cm: 142.56
    f2_slew_deg_s: 0.27128
    violation: 0.0
  evaluation:
    depth_aae_cm: 162.81
    depth_aae_cm_std: 0.10231
    depth_sde_cm: 183.14
    depth_sde_cm_std: 0.098435
    depth_mae_cm: 424.73
    depth_mae_cm_std: 0.20833
    pitch_aae_deg: 35.155
    pitch_aae_deg_std: 0.022161
    elevator_iaci_deg_s: 380.14
    elevator_iaci_deg_s_std: 0.040746
    elevator_sdci_deg: 1.8944
    elevator_sdci_deg_std: 0.00077047
    slew_deg_s: 0.27192
    slew_deg_s_std: 0.0069675
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 162.79
    - 162.83
    - 163.03
    - 162.64
    - 162.72
    - 162.72
    - 162.88
    - 162.78
    - 162.79
    - 162.88
    seeds_slew_deg_s:
    - 0.27338
    - 0.2867
    - 0.26317
    - 0.26659
    - 0.27384
    - 0.27427
    - 0.27432
    - 0.27592
    - 0.26067
    - 0.27031
- guidance:
    tf: 10.15
    lookahead: 15.38
  controller:
    kp: 0.03779
    ki: 0.0005234
    kd: 0.009087
  tuning:
    f1_depth_aae_cm: 138.6
    f2_slew_deg_s: 0.30752
    violation: 0.0
  evaluation:
    depth_aae_cm: 100.4
    depth_aae_cm_std: 0.052716
    depth_sde_cm: 129.34
    depth_sde_cm_std: 0.075236
    depth_mae_cm: 319.61
    depth_mae_cm_std: 0.17418
    pitch_aae_deg: 43.736
    pitch_aae_deg_std: 0.016718
    elevator_iaci_deg_s: 375.06
    elevator_iaci_deg_s_std: 0.032129
    elevator_sdci_deg: 1.5403
    elevator_sdci_deg_std: 0.00049842
    slew_deg_s: 0.28688
    slew_deg_s_std: 0.0044544
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 100.41
    - 100.43
    - 100.38
    - 100.31
    - 100.5
    - 100.4
    - 100.44
    - 100.34
    - 100.37
    - 100.44
    seeds_slew_deg_s:
    - 0.28636
    - 0.29255
    - 0.28161
    - 0.28255
    - 0.28919
    - 0.29321
    - 0.28954
    - 0.28849
    - 0.27886
    - 0.28648
- guidance:
    tf: 17.72
    lookahead: 13.19
  controller:
    kp: 0.04904
    ki: 0.002199
    kd: 0.01725
  tuning:
    f1_depth_aae_cm: 122.05
    f2_slew_deg_s: 0.41937
    violation: 0.0
  evaluation:
    depth_aae_cm: 108.66
    depth_aae_cm_std: 0.064394
    depth_sde_cm: 126.81
    depth_sde_cm_std: 0.077105
    depth_mae_cm: 317.36
    depth_mae_cm_std: 0.21736
    pitch_aae_deg: 24.374
    pitch_aae_deg_std: 0.01558
    elevator_iaci_deg_s: 376.01
    elevator_iaci_deg_s_std: 0.071222
    elevator_sdci_deg: 1.6654
    elevator_sdci_deg_std: 0.0010094
    slew_deg_s: 0.4171
    slew_deg_s_std: 0.0074324
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 108.73
    - 108.58
    - 108.78
    - 108.6
    - 108.67
    - 108.65
    - 108.62
    - 108.75
    - 108.64
    - 108.61
    seeds_slew_deg_s:
    - 0.42079
    - 0.43294
    - 0.41248
    - 0.40631
    - 0.41725
    - 0.42013
    - 0.41534
    - 0.42424
    - 0.40896
    - 0.41258
- guidance:
    tf: 17.72
    lookahead: 13.19
  controller:
    kp: 0.04904
    ki: 0.002199
    kd: 0.01778
  tuning:
    f1_depth_aae_cm: 121.92
    f2_slew_deg_s: 0.42661
    violation: 0.0
  evaluation:
    depth_aae_cm: 108.62
    depth_aae_cm_std: 0.064685
    depth_sde_cm: 126.72
    depth_sde_cm_std: 0.077502
    depth_mae_cm: 317.01
    depth_mae_cm_std: 0.22059
    pitch_aae_deg: 24.371
    pitch_aae_deg_std: 0.015596
    elevator_iaci_deg_s: 376.05
    elevator_iaci_deg_s_std: 0.071982
    elevator_sdci_deg: 1.6639
    elevator_sdci_deg_std: 0.0010263
    slew_deg_s: 0.42455
    slew_deg_s_std: 0.0078953
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 108.68
    - 108.54
    - 108.74
    - 108.56
    - 108.62
    - 108.61
    - 108.57
    - 108.71
    - 108.6
    - 108.56
    seeds_slew_deg_s:
    - 0.42841
    - 0.44149
    - 0.41951
    - 0.41313
    - 0.42443
    - 0.42779
    - 0.42323
    - 0.43191
    - 0.41583
    - 0.41972
- guidance:
    tf: 14.17
    lookahead: 6.717
  controller:
    kp: 0.03524
    ki: 0.001524
    kd: 0.1211
  tuning:
    f1_depth_aae_cm: 100.72
    f2_slew_deg_s: 2.2791
    violation: 0.0
  evaluation:
    depth_aae_cm: 83.352
    depth_aae_cm_std: 0.096863
    depth_sde_cm: 93.832
    depth_sde_cm_std: 0.40738
    depth_mae_cm: 263.79
    depth_mae_cm_std: 0.61913
    pitch_aae_deg: 31.241
    pitch_aae_deg_std: 0.026978
    elevator_iaci_deg_s: 388.92
    elevator_iaci_deg_s_std: 0.1576
    elevator_sdci_deg: 1.6309
    elevator_sdci_deg_std: 0.0049108
    slew_deg_s: 2.2829
    slew_deg_s_std: 0.077623
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 83.387
    - 83.321
    - 83.32
    - 83.337
    - 83.347
    - 83.415
    - 83.587
    - 83.318
    - 83.186
    - 83.305
    seeds_slew_deg_s:
    - 2.2915
    - 2.4541
    - 2.1924
    - 2.1948
    - 2.2698
    - 2.348
    - 2.3124
    - 2.323
    - 2.2058
    - 2.2371
- guidance:
    tf: 15.58
    lookahead: 18.92
  controller:
    kp: 0.6842
    ki: 0.008977
    kd: 0.139
  tuning:
    f1_depth_aae_cm: 14.701
    f2_slew_deg_s: 4.0981
    violation: 0.0
  evaluation:
    depth_aae_cm: 14.346
    depth_aae_cm_std: 0.17224
    depth_sde_cm: 16.232
    depth_sde_cm_std: 0.17651
    depth_mae_cm: 29.192
    depth_mae_cm_std: 0.51488
    pitch_aae_deg: 4.9317
    pitch_aae_deg_std: 0.027751
    elevator_iaci_deg_s: 391.17
    elevator_iaci_deg_s_std: 0.9915
    elevator_sdci_deg: 4.1135
    elevator_sdci_deg_std: 0.025515
    slew_deg_s: 4.0493
    slew_deg_s_std: 0.068121
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 14.626
    - 14.485
    - 14.413
    - 14.261
    - 14.466
    - 14.373
    - 14.133
    - 14.003
    - 14.42
    - 14.285
    seeds_slew_deg_s:
    - 4.1065
    - 4.1953
    - 4.0241
    - 3.9518
    - 4.0284
    - 4.0969
    - 4.0448
    - 4.0752
    - 3.9829
    - 3.9871
- guidance:
    tf: 16.24
    lookahead: 18.46
  controller:
    kp: 0.8536
    ki: 0.001353
    kd: 0.1302
  tuning:
    f1_depth_aae_cm: 10.732
    f2_slew_deg_s: 4.484
    violation: 0.0
  evaluation:
    depth_aae_cm: 10.742
    depth_aae_cm_std: 0.093912
    depth_sde_cm: 12.148
    depth_sde_cm_std: 0.11003
    depth_mae_cm: 21.869
    depth_mae_cm_std: 0.61156
    pitch_aae_deg: 4.2579
    pitch_aae_deg_std: 0.033543
    elevator_iaci_deg_s: 395.66
    elevator_iaci_deg_s_std: 0.95552
    elevator_sdci_deg: 4.4099
    elevator_sdci_deg_std: 0.027524
    slew_deg_s: 4.5378
    slew_deg_s_std: 0.078587
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 10.768
    - 10.828
    - 10.832
    - 10.526
    - 10.667
    - 10.794
    - 10.718
    - 10.693
    - 10.861
    - 10.735
    seeds_slew_deg_s:
    - 4.5613
    - 4.64
    - 4.5079
    - 4.361
    - 4.5521
    - 4.6238
    - 4.5466
    - 4.6122
    - 4.4789
    - 4.4939
- guidance:
    tf: 17.67
    lookahead: 18.66
  controller:
    kp: 1.072
    ki: 0.0104
    kd: 0.09611
  tuning:
    f1_depth_aae_cm: 8.786
    f2_slew_deg_s: 5.0487
    violation: 0.0
  evaluation:
    depth_aae_cm: 8.8073
    depth_aae_cm_std: 0.091262
    depth_sde_cm: 9.8617
    depth_sde_cm_std: 0.09399
    depth_mae_cm: 22.214
    depth_mae_cm_std: 1.1426
    pitch_aae_deg: 3.5115
    pitch_aae_deg_std: 0.036347
    elevator_iaci_deg_s: 406.02
    elevator_iaci_deg_s_std: 1.5799
    elevator_sdci_deg: 4.9559
    elevator_sdci_deg_std: 0.023292
    slew_deg_s: 5.1279
    slew_deg_s_std: 0.03255
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 8.7147
    - 8.995
    - 8.8922
    - 8.7037
    - 8.7679
    - 8.7512
    - 8.7807
    - 8.7245
    - 8.8482
    - 8.8945
    seeds_slew_deg_s:
    - 5.115
    - 5.1549
    - 5.164
    - 5.1327
    - 5.0887
    - 5.1736
    - 5.113
    - 5.0653
    - 5.1513
    - 5.1199
- guidance:
    tf: 17.6
    lookahead: 18.69
  controller:
    kp: 1.062
    ki: 1.339e-05
    kd: 0.1361
  tuning:
    f1_depth_aae_cm: 7.7942
    f2_slew_deg_s: 5.1346
    violation: 0.0
  evaluation:
    depth_aae_cm: 7.6657
    depth_aae_cm_std: 0.11771
    depth_sde_cm: 8.6475
    depth_sde_cm_std: 0.14181
    depth_mae_cm: 18.184
    depth_mae_cm_std: 1.0022
    pitch_aae_deg: 3.3963
    pitch_aae_deg_std: 0.039153
    elevator_iaci_deg_s: 414.51
    elevator_iaci_deg_s_std: 1.0448
    elevator_sdci_deg: 4.5672
    elevator_sdci_deg_std: 0.037578
    slew_deg_s: 5.1519
    slew_deg_s_std: 0.056364
    ok: 10
    converges: 9
    seeds_depth_aae_cm:
    - 7.6619
    - 7.5085
    - 7.7617
    - 7.8534
    - 7.6558
    - 7.8532
    - 7.646
    - 7.634
    - 7.5692
    - 7.5128
    seeds_slew_deg_s:
    - 5.1473
    - 5.2564
    - 5.1307
    - 5.0979
    - 5.2516
    - 5.1449
    - 5.1281
    - 5.1423
    - 5.0694
    - 5.1505
- guidance:
    tf: 15.58
    lookahead: 18.68
  controller:
    kp: 1.162
    ki: 0.01013
    kd: 0.139
  tuning:
    f1_depth_aae_cm: 7.5881
    f2_slew_deg_s: 5.757
    violation: 0.0
  evaluation:
    depth_aae_cm: 7.769
    depth_aae_cm_std: 0.18155
    depth_sde_cm: 8.6193
    depth_sde_cm_std: 0.22953
    depth_mae_cm: 18.9
    depth_mae_cm_std: 2.3606
    pitch_aae_deg: 3.2355
    pitch_aae_deg_std: 0.054247
    elevator_iaci_deg_s: 412.3
    elevator_iaci_deg_s_std: 3.7731
    elevator_sdci_deg: 4.992
    elevator_sdci_deg_std: 0.040808
    slew_deg_s: 5.5681
    slew_deg_s_std: 0.074462
    ok: 10
    converges: 7
    seeds_depth_aae_cm:
    - 7.5461
    - 7.7215
    - 7.5423
    - 7.8265
    - 7.6893
    - 8.229
    - 7.7789
    - 7.8349
    - 7.7466
    - 7.7753
    seeds_slew_deg_s:
    - 5.52
    - 5.6889
    - 5.4428
    - 5.4878
    - 5.6619
    - 5.6084
    - 5.527
    - 5.5537
    - 5.6314
    - 5.5593
- guidance:
    tf: 16.24
    lookahead: 18.46
  controller:
    kp: 1.252
    ki: 0.001353
    kd: 0.1302
  tuning:
    f1_depth_aae_cm: 6.7254
    f2_slew_deg_s: 5.9039
    violation: 0.0
  evaluation:
    depth_aae_cm: 6.7989
    depth_aae_cm_std: 0.12424
    depth_sde_cm: 7.5964
    depth_sde_cm_std: 0.13615
    depth_mae_cm: 18.051
    depth_mae_cm_std: 0.82322
    pitch_aae_deg: 2.9857
    pitch_aae_deg_std: 0.06023
    elevator_iaci_deg_s: 409.32
    elevator_iaci_deg_s_std: 2.9823
    elevator_sdci_deg: 5.0448
    elevator_sdci_deg_std: 0.067756
    slew_deg_s: 5.8663
    slew_deg_s_std: 0.073735
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 6.8382
    - 6.7239
    - 6.9906
    - 6.5904
    - 6.8859
    - 6.7838
    - 6.6471
    - 6.9051
    - 6.7012
    - 6.9225
    seeds_slew_deg_s:
    - 5.9154
    - 5.9592
    - 5.8123
    - 5.8145
    - 5.9273
    - 5.8818
    - 5.7608
    - 5.9864
    - 5.808
    - 5.7971
- guidance:
    tf: 16.86
    lookahead: 18.46
  controller:
    kp: 1.252
    ki: 0.001353
    kd: 0.1302
  tuning:
    f1_depth_aae_cm: 6.7134
    f2_slew_deg_s: 5.927
    violation: 0.0
  evaluation:
    depth_aae_cm: 6.6425
    depth_aae_cm_std: 0.092502
    depth_sde_cm: 7.4834
    depth_sde_cm_std: 0.11373
    depth_mae_cm: 18.627
    depth_mae_cm_std: 1.1043
    pitch_aae_deg: 2.9603
    pitch_aae_deg_std: 0.039063
    elevator_iaci_deg_s: 406.65
    elevator_iaci_deg_s_std: 2.0778
    elevator_sdci_deg: 4.9784
    elevator_sdci_deg_std: 0.040485
    slew_deg_s: 5.8308
    slew_deg_s_std: 0.091065
    ok: 10
    converges: 9
    seeds_depth_aae_cm:
    - 6.608
    - 6.6024
    - 6.6532
    - 6.6037
    - 6.5504
    - 6.6071
    - 6.5782
    - 6.6137
    - 6.7196
    - 6.8885
    seeds_slew_deg_s:
    - 5.8516
    - 6.0598
    - 5.7554
    - 5.8008
    - 5.7778
    - 5.8611
    - 5.7234
    - 5.7532
    - 5.8716
    - 5.853
- guidance:
    tf: 15.63
    lookahead: 18.71
  controller:
    kp: 1.219
    ki: 0.002589
    kd: 0.2292
  tuning:
    f1_depth_aae_cm: 5.4902
    f2_slew_deg_s: 6.2507
    violation: 0.0
  evaluation:
    depth_aae_cm: 5.2192
    depth_aae_cm_std: 0.10116
    depth_sde_cm: 5.8612
    depth_sde_cm_std: 0.10411
    depth_mae_cm: 13.292
    depth_mae_cm_std: 0.77804
    pitch_aae_deg: 2.5921
    pitch_aae_deg_std: 0.026485
    elevator_iaci_deg_s: 402.16
    elevator_iaci_deg_s_std: 1.5842
    elevator_sdci_deg: 4.2662
    elevator_sdci_deg_std: 0.052942
    slew_deg_s: 6.3336
    slew_deg_s_std: 0.1301
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 5.1577
    - 5.0172
    - 5.251
    - 5.3486
    - 5.1139
    - 5.3223
    - 5.2237
    - 5.3484
    - 5.1809
    - 5.2279
    seeds_slew_deg_s:
    - 6.39
    - 6.6489
    - 6.2354
    - 6.1184
    - 6.2492
    - 6.3824
    - 6.349
    - 6.3294
    - 6.33
    - 6.3035
- guidance:
    tf: 15.63
    lookahead: 18.46
  controller:
    kp: 1.251
    ki: 0.001304
    kd: 0.2644
  tuning:
    f1_depth_aae_cm: 4.5691
    f2_slew_deg_s: 6.6471
    violation: 0.0
  evaluation:
    depth_aae_cm: 4.4971
    depth_aae_cm_std: 0.13064
    depth_sde_cm: 5.0863
    depth_sde_cm_std: 0.15698
    depth_mae_cm: 12.16
    depth_mae_cm_std: 0.84406
    pitch_aae_deg: 2.3942
    pitch_aae_deg_std: 0.037374
    elevator_iaci_deg_s: 398.77
    elevator_iaci_deg_s_std: 1.707
    elevator_sdci_deg: 3.982
    elevator_sdci_deg_std: 0.057812
    slew_deg_s: 6.6514
    slew_deg_s_std: 0.13461
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 4.3816
    - 4.5385
    - 4.338
    - 4.5834
    - 4.358
    - 4.5017
    - 4.6861
    - 4.4943
    - 4.7223
    - 4.3665
    seeds_slew_deg_s:
    - 6.5666
    - 6.84
    - 6.6051
    - 6.4893
    - 6.7522
    - 6.8018
    - 6.7793
    - 6.7128
    - 6.465
    - 6.5018
- guidance:
    tf: 15.63
    lookahead: 19.05
  controller:
    kp: 1.274
    ki: 0.00124
    kd: 0.2633
  tuning:
    f1_depth_aae_cm: 4.4429
    f2_slew_deg_s: 6.7347
    violation: 0.0
  evaluation:
    depth_aae_cm: 4.397
    depth_aae_cm_std: 0.1216
    depth_sde_cm: 4.9804
    depth_sde_cm_std: 0.14761
    depth_mae_cm: 11.396
    depth_mae_cm_std: 1.1376
    pitch_aae_deg: 2.3447
    pitch_aae_deg_std: 0.040427
    elevator_iaci_deg_s: 401.88
    elevator_iaci_deg_s_std: 3.7691
    elevator_sdci_deg: 3.9904
    elevator_sdci_deg_std: 0.054979
    slew_deg_s: 6.7663
    slew_deg_s_std: 0.14454
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 4.3385
    - 4.3619
    - 4.2953
    - 4.3748
    - 4.2654
    - 4.628
    - 4.6069
    - 4.3717
    - 4.2779
    - 4.4495
    seeds_slew_deg_s:
    - 6.7954
    - 7.0587
    - 6.6377
    - 6.5814
    - 6.814
    - 6.9216
    - 6.8242
    - 6.7677
    - 6.5785
    - 6.6839
- guidance:
    tf: 17.61
    lookahead: 18.57
  controller:
    kp: 1.254
    ki: 0.01028
    kd: 0.3106
  tuning:
    f1_depth_aae_cm: 4.3059
    f2_slew_deg_s: 7.0928
    violation: 0.0
  evaluation:
    depth_aae_cm: 3.5535
    depth_aae_cm_std: 0.11368
    depth_sde_cm: 3.8773
    depth_sde_cm_std: 0.11702
    depth_mae_cm: 10.263
    depth_mae_cm_std: 0.49316
    pitch_aae_deg: 1.9202
    pitch_aae_deg_std: 0.03735
    elevator_iaci_deg_s: 400.71
    elevator_iaci_deg_s_std: 1.534
    elevator_sdci_deg: 3.4107
    elevator_sdci_deg_std: 0.084387
    slew_deg_s: 7.1236
    slew_deg_s_std: 0.183
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 3.491
    - 3.4288
    - 3.6199
    - 3.4758
    - 3.6397
    - 3.5272
    - 3.7402
    - 3.7294
    - 3.4536
    - 3.4292
    seeds_slew_deg_s:
    - 7.1542
    - 7.4912
    - 7.0088
    - 6.8488
    - 7.2209
    - 7.1831
    - 7.1909
    - 7.2422
    - 6.8564
    - 7.0394
- guidance:
    tf: 15.08
    lookahead: 18.77
  controller:
    kp: 1.254
    ki: 0.01028
    kd: 0.3177
  tuning:
    f1_depth_aae_cm: 3.7568
    f2_slew_deg_s: 7.1801
    violation: 0.0
  evaluation:
    depth_aae_cm: 3.9175
    depth_aae_cm_std: 0.085755
    depth_sde_cm: 4.3393
    depth_sde_cm_std: 0.10923
    depth_mae_cm: 10.971
    depth_mae_cm_std: 0.77132
    pitch_aae_deg: 2.0159
    pitch_aae_deg_std: 0.035921
    elevator_iaci_deg_s: 408.64
    elevator_iaci_deg_s_std: 1.619
    elevator_sdci_deg: 3.6727
    elevator_sdci_deg_std: 0.051576
    slew_deg_s: 7.3164
    slew_deg_s_std: 0.17717
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 3.7845
    - 3.8461
    - 4.0104
    - 4.006
    - 3.8705
    - 3.9555
    - 4.0385
    - 3.8046
    - 3.8911
    - 3.9681
    seeds_slew_deg_s:
    - 7.2979
    - 7.7742
    - 7.1534
    - 7.1707
    - 7.4441
    - 7.3061
    - 7.3003
    - 7.3311
    - 7.1263
    - 7.2601
- guidance:
    tf: 15.63
    lookahead: 18.66
  controller:
    kp: 1.218
    ki: 0.003928
    kd: 0.3581
  tuning:
    f1_depth_aae_cm: 3.3445
    f2_slew_deg_s: 7.704
    violation: 0.0
  evaluation:
    depth_aae_cm: 3.2
    depth_aae_cm_std: 0.10414
    depth_sde_cm: 3.6211
    depth_sde_cm_std: 0.11165
    depth_mae_cm: 9.5694
    depth_mae_cm_std: 0.42977
    pitch_aae_deg: 1.9293
    pitch_aae_deg_std: 0.033575
    elevator_iaci_deg_s: 401.23
    elevator_iaci_deg_s_std: 1.2508
    elevator_sdci_deg: 3.2036
    elevator_sdci_deg_std: 0.087346
    slew_deg_s: 7.7309
    slew_deg_s_std: 0.22725
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 3.1361
    - 3.1062
    - 3.2893
    - 3.0664
    - 3.2725
    - 3.1943
    - 3.3509
    - 3.3598
    - 3.1315
    - 3.093
    seeds_slew_deg_s:
    - 7.734
    - 8.2228
    - 7.5706
    - 7.4516
    - 7.8258
    - 7.8449
    - 7.8012
    - 7.859
    - 7.3991
    - 7.5994
- guidance:
    tf: 15.63
    lookahead: 18.66
  controller:
    kp: 1.218
    ki: 0.003928
    kd: 0.3804
  tuning:
    f1_depth_aae_cm: 3.3073
    f2_slew_deg_s: 7.9867
    violation: 0.0
  evaluation:
    depth_aae_cm: 2.9916
    depth_aae_cm_std: 0.10046
    depth_sde_cm: 3.3868
    depth_sde_cm_std: 0.1187
    depth_mae_cm: 9.2907
    depth_mae_cm_std: 0.6775
    pitch_aae_deg: 1.843
    pitch_aae_deg_std: 0.043257
    elevator_iaci_deg_s: 403.0
    elevator_iaci_deg_s_std: 1.1684
    elevator_sdci_deg: 3.0642
    elevator_sdci_deg_std: 0.061146
    slew_deg_s: 8.0049
    slew_deg_s_std: 0.27065
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 3.0278
    - 2.9647
    - 2.9026
    - 2.7939
    - 2.9357
    - 3.0878
    - 3.1212
    - 3.1244
    - 2.9303
    - 3.0274
    seeds_slew_deg_s:
    - 7.9672
    - 8.6278
    - 7.7682
    - 7.8363
    - 8.0415
    - 8.1847
    - 8.0769
    - 8.1264
    - 7.5853
    - 7.8347
- guidance:
    tf: 15.98
    lookahead: 18.66
  controller:
    kp: 1.351
    ki: 0.009873
    kd: 0.3804
  tuning:
    f1_depth_aae_cm: 3.2285
    f2_slew_deg_s: 8.1913
    violation: 0.0
  evaluation:
    depth_aae_cm: 2.8642
    depth_aae_cm_std: 0.10217
    depth_sde_cm: 3.0627
    depth_sde_cm_std: 0.13543
    depth_mae_cm: 8.9679
    depth_mae_cm_std: 0.66122
    pitch_aae_deg: 1.6138
    pitch_aae_deg_std: 0.037249
    elevator_iaci_deg_s: 403.47
    elevator_iaci_deg_s_std: 2.5839
    elevator_sdci_deg: 3.2226
    elevator_sdci_deg_std: 0.055461
    slew_deg_s: 8.2288
    slew_deg_s_std: 0.26975
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 2.8263
    - 2.8112
    - 2.8555
    - 2.8064
    - 2.6466
    - 3.0528
    - 2.8895
    - 2.889
    - 2.8924
    - 2.9726
    seeds_slew_deg_s:
    - 8.1995
    - 8.811
    - 8.0284
    - 7.8711
    - 8.2777
    - 8.4805
    - 8.3128
    - 8.3026
    - 7.8629
    - 8.1417
- guidance:
    tf: 15.63
    lookahead: 18.66
  controller:
    kp: 1.351
    ki: 0.009873
    kd: 0.3804
  tuning:
    f1_depth_aae_cm: 3.1651
    f2_slew_deg_s: 8.2158
    violation: 0.0
  evaluation:
    depth_aae_cm: 2.8755
    depth_aae_cm_std: 0.10519
    depth_sde_cm: 3.0973
    depth_sde_cm_std: 0.14079
    depth_mae_cm: 9.0484
    depth_mae_cm_std: 0.69694
    pitch_aae_deg: 1.6255
    pitch_aae_deg_std: 0.026779
    elevator_iaci_deg_s: 403.67
    elevator_iaci_deg_s_std: 2.5774
    elevator_sdci_deg: 3.2506
    elevator_sdci_deg_std: 0.039804
    slew_deg_s: 8.2598
    slew_deg_s_std: 0.26014
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 2.8288
    - 2.8078
    - 2.914
    - 2.97
    - 2.6309
    - 3.0342
    - 2.8483
    - 2.8776
    - 2.8801
    - 2.9632
    seeds_slew_deg_s:
    - 8.227
    - 8.8358
    - 8.1009
    - 8.0185
    - 8.288
    - 8.5149
    - 8.2844
    - 8.3334
    - 7.8379
    - 8.1574
- guidance:
    tf: 12.93
    lookahead: 19.92
  controller:
    kp: 1.352
    ki: 1.081e-05
    kd: 0.4015
  tuning:
    f1_depth_aae_cm: 3.1051
    f2_slew_deg_s: 8.5243
    violation: 0.0
  evaluation:
    depth_aae_cm: 2.8271
    depth_aae_cm_std: 0.14954
    depth_sde_cm: 3.2412
    depth_sde_cm_std: 0.1582
    depth_mae_cm: 8.6884
    depth_mae_cm_std: 0.69259
    pitch_aae_deg: 1.8138
    pitch_aae_deg_std: 0.058489
    elevator_iaci_deg_s: 405.21
    elevator_iaci_deg_s_std: 3.9073
    elevator_sdci_deg: 3.3534
    elevator_sdci_deg_std: 0.10544
    slew_deg_s: 8.6154
    slew_deg_s_std: 0.25164
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 2.7346
    - 2.7999
    - 3.0002
    - 3.1836
    - 2.6438
    - 2.8396
    - 2.7873
    - 2.6886
    - 2.7752
    - 2.8184
    seeds_slew_deg_s:
    - 8.6989
    - 9.2527
    - 8.45
    - 8.4727
    - 8.5892
    - 8.6226
    - 8.6437
    - 8.6887
    - 8.2216
    - 8.5136
- guidance:
    tf: 14.97
    lookahead: 18.66
  controller:
    kp: 1.174
    ki: 0.004052
    kd: 0.5391
  tuning:
    f1_depth_aae_cm: 1.6353
    f2_slew_deg_s: 10.446
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.5299
    depth_aae_cm_std: 0.18108
    depth_sde_cm: 1.8421
    depth_sde_cm_std: 0.19851
    depth_mae_cm: 6.0477
    depth_mae_cm_std: 0.70098
    pitch_aae_deg: 1.654
    pitch_aae_deg_std: 0.037056
    elevator_iaci_deg_s: 403.29
    elevator_iaci_deg_s_std: 1.3255
    elevator_sdci_deg: 2.3385
    elevator_sdci_deg_std: 0.10616
    slew_deg_s: 10.447
    slew_deg_s_std: 0.34753
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.1997
    - 1.4908
    - 1.4213
    - 1.4793
    - 1.554
    - 1.5424
    - 1.7701
    - 1.8194
    - 1.684
    - 1.3375
    seeds_slew_deg_s:
    - 10.38
    - 11.262
    - 10.149
    - 10.159
    - 10.552
    - 10.572
    - 10.614
    - 10.636
    - 10.079
    - 10.069
- guidance:
    tf: 14.69
    lookahead: 18.46
  controller:
    kp: 1.252
    ki: 0.0003219
    kd: 0.6082
  tuning:
    f1_depth_aae_cm: 1.5285
    f2_slew_deg_s: 11.733
    violation: 0.0
  evaluation:
    depth_aae_cm: 1.1642
    depth_aae_cm_std: 0.078476
    depth_sde_cm: 1.5989
    depth_sde_cm_std: 0.11414
    depth_mae_cm: 5.6011
    depth_mae_cm_std: 0.77071
    pitch_aae_deg: 1.6644
    pitch_aae_deg_std: 0.031679
    elevator_iaci_deg_s: 403.71
    elevator_iaci_deg_s_std: 1.1374
    elevator_sdci_deg: 2.3348
    elevator_sdci_deg_std: 0.087821
    slew_deg_s: 11.742
    slew_deg_s_std: 0.39407
    ok: 10
    converges: 10
    seeds_depth_aae_cm:
    - 1.1463
    - 1.1058
    - 1.0858
    - 1.3202
    - 1.1607
    - 1.1452
    - 1.1673
    - 1.2682
    - 1.0422
    - 1.2001
    seeds_slew_deg_s:
    - 11.657
    - 12.685
    - 11.463
    - 11.449
    - 11.851
    - 11.968
    - 11.842
    - 11.903
    - 11.259
    - 11.342
paper:
  tuning:
    f1_depth_aae_cm: 43.021
    f2_slew_deg_s: 5.9946
    violation: 12.596
  evaluation:
    depth_aae_cm: 33.415
    depth_aae_cm_std: 0.062236
    depth_sde_cm: 41.493
    depth_sde_cm_std: 0.081256
    depth_mae_cm: 102.37
    depth_mae_cm_std: 0.60469
    pitch_aae_deg: 16.759
    pitch_aae_deg_std: 0.041253
    elevator_iaci_deg_s: 391.24
    elevator_iaci_deg_s_std: 0.21925
    elevator_sdci_deg: 2.3106
    elevator_sdci_deg_std: 0.014933
    slew_deg_s: 5.9916
    slew_deg_s_std: 0.21653
    ok: 10
    converges: 0
    seeds_depth_aae_cm:
    - 33.353
    - 33.505
    - 33.355
    - 33.354
    - 33.508
    - 33.344
    - 33.456
    - 33.472
    - 33.387
    - 33.414
    seeds_slew_deg_s:
    - 5.9956
    - 6.4826
    - 5.7552
    - 5.8451
    - 5.8915
    - 6.1926
    - 6.0668
    - 6.094
    - 5.735
    - 5.8574
restarts:
- seed: 0
  sims: 1600
  hypervolume: 26.696
  front:
  - - 1280.4
    - 0.025524
  - - 1234.0
    - 0.039922
  - - 1216.6
    - 0.040406
  - - 1034.9
    - 0.042513
  - - 971.15
    - 0.051215
  - - 717.69
    - 0.062434
  - - 717.24
    - 0.06246
  - - 614.15
    - 0.071407
  - - 179.27
    - 0.17467
  - - 14.699
    - 4.0984
  - - 10.732
    - 4.4846
  - - 8.7794
    - 5.0488
  - - 7.791
    - 5.1347
  - - 7.5841
    - 5.7572
  - - 6.7247
    - 5.9049
  - - 6.7124
    - 5.9285
  - - 5.4884
    - 6.2543
  - - 4.5692
    - 6.6462
  - - 4.4429
    - 6.7345
  - - 4.3049
    - 7.0929
  - - 3.7529
    - 7.1815
  - - 3.3439
    - 7.7029
  - - 3.3058
    - 7.9865
  - - 3.2278
    - 8.1916
  - - 3.1652
    - 8.2159
  - - 3.104
    - 8.5263
  - - 1.6352
    - 10.446
  - - 1.5292
    - 11.732
- seed: 1
  sims: 1600
  hypervolume: 0.0
  front:
  - - 1264.0
    - 0.02576
  - - 1239.6
    - 0.029682
  - - 1180.8
    - 0.029686
  - - 1146.2
    - 0.034689
  - - 1061.6
    - 0.038939
  - - 1030.8
    - 0.044683
  - - 987.96
    - 0.047882
  - - 940.95
    - 0.048511
  - - 867.41
    - 0.051313
  - - 837.23
    - 0.054821
  - - 776.31
    - 0.057388
  - - 734.67
    - 0.062649
  - - 627.74
    - 0.062728
  - - 167.18
    - 0.10062
  - - 138.57
    - 0.30757
  - - 15.682
    - 8.5785
  - - 13.07
    - 9.4154
  - - 9.9107
    - 10.671
  - - 8.9372
    - 11.298
  - - 7.9956
    - 11.717
  - - 7.1276
    - 12.135
  - - 6.3371
    - 12.763
  - - 5.4689
    - 13.591
  - - 4.6623
    - 14.228
  - - 4.3364
    - 15.065
  - - 4.303
    - 15.483
  - - 3.5449
    - 15.902
  - - 3.5369
    - 17.156
  - - 3.1804
    - 17.68
  - - 2.878
    - 18.452
  - - 2.7634
    - 20.31
  - - 2.6425
    - 21.173
- seed: 2
  sims: 1600
  hypervolume: 11.36
  front:
  - - 173.45
    - 0.15104
  - - 171.38
    - 0.18283
  - - 156.71
    - 0.19115
  - - 142.52
    - 0.27136
  - - 122.03
    - 0.41937
  - - 121.91
    - 0.42657
  - - 100.72
    - 2.2788
  - - 87.648
    - 5.1997
  - - 85.541
    - 5.2063
  - - 82.766
    - 5.2137
  - - 72.501
    - 5.2142
  - - 70.916
    - 6.6157
  - - 70.915
    - 6.6163
  - - 60.747
    - 6.6379
  - - 60.391
    - 6.6408
  - - 60.182
    - 6.7292
  - - 14.258
    - 6.858
  - - 12.838
    - 7.0632
  - - 9.7121
    - 7.2219
  - - 9.5947
    - 7.2463
  - - 8.6172
    - 7.2954
  - - 7.5589
    - 7.7296
  - - 3.9574
    - 8.5587
  - - 3.2316
    - 10.679
  - - 2.8934
    - 10.953
  - - 2.4433
    - 11.546
  - - 2.3564
    - 12.062
  - - 2.0143
    - 12.088
  - - 1.9795
    - 34.725
  - - 1.966
    - 38.605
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
  date: '2026-12-17T17:44:22Z'
  wall_seconds: 323.76
  simulation_seconds: 402.39
