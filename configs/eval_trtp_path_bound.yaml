# `riskplan eval-prediction ... --config configs/eval_trtp_path_bound.yaml`: TRTP's modes repaired against their
# own paths after the network (no retraining): each point's lateral offset from its path is clipped to 1.5 m, the
# target's own offset now allowed at first and shrinking to 1.5 m over 3 s (TRTPDecodeConfig). Off by default:
# chosen on the 8 nuScenes mini_train scenes it was measured on (OffRoadRate 0.039 -> 0.016, MR_2_10 43.2 -> 42.0 %);
# no effect on the SUMO test networks.
trtp_decode:
  lateral_bound_m: 1.5
  lateral_converge_s: 3.0
