# `riskplan eval-prediction --data runs/data/interpret --checkpoint riskplan/checkpoints/trtp_interpret.pt
#  --config configs/eval_interpret.yaml`: the INTERPRET challenge's K = 6 (minADE_6, minFDE_6, MR_2_6) beside K = 1.
ks: [1, 6]
