# Values Qu et al. (2025) report in the text of Section 4 (its comparative experiments on the
# 1.03 m prototype, final 60 s).  They are the paper's experimental numbers, not ours: the report
# shows them in rows labelled "paper (experiment)" beside "this simulation (<plant>)".
# The numeric cells of the paper's Table 2 itself are not in our copy of the paper; only the
# values quoted below are.  Keys of `values` are "<signal> <metric>" in the table's units
# (depth cm, pitch deg, elevator IACI deg s, SDCI deg).
# `match`: a simulated row gets a paper row when its guidance and controller are these, its
# disturbance choice is this, and its resolved configuration has these parameter values.
source: "Qu et al. (2025), Section 4 (comparative experiments, discussion of Table 2)"
rows:
  - label: proposed guidance + proposed controller (with disturbance)
    match:
      guidance: proposed
      controller: proposed
      disturbance: ballast
      params: {guidance.tf: 10.0, controller.tc: 9.0}
    values: {depth AAE: 1.3, depth SDE: 1.6, depth MAE: 6.1}
    quote: >-
      Compared to ALOS guidance with TSMC and ADRC control methods, the proposed method
      outperformed them in the depth-tracking control task with the AAE of 1.3 cm, the SDE of
      1.6 cm, and the MAE of 6.1 cm.
  - label: proposed guidance + PD (with disturbance)
    match:
      guidance: proposed
      controller: pd
      disturbance: ballast
      params: {guidance.tf: 10.0}
    values: {depth AAE: 2.8, pitch AAE: 11.42}
    quote: >-
      It should be noted that although the PD control had an average absolute pitch-tracking
      error of about 11.42 degrees, the average absolute depth-tracking error was about 2.8 cm.
