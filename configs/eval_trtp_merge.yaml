# `riskplan eval-prediction ... --config configs/eval_trtp_merge.yaml`: TRTP's near-duplicate modes (paths that part
# only beyond the target's reach decode to the same trajectory) merged after the network: a mode whose largest
# pointwise distance to a more probable one is below 2 m joins it, probabilities added (TRTPDecodeConfig,
# mode_merging.py). The radius was chosen on the SUMO validation networks (1, 2, 3, 4 m; MR_2_10 41.9 -> 40.8 %).
trtp_decode:
  merge_radius_m: 2.0
