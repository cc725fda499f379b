# TRTP on the default SUMO traffic dataset (riskplan data build --source sumo). Defaults live in
# riskplan/prediction/trtp/model/trtp.py (TRTPConfig) and riskplan/prediction/trtp/train.py (TrainConfig).
model:
  embed: 32
  hidden: 64
  heads: 4
  decoder_hidden: 128
  trajectory_frame: path   # progress along + offset from each candidate path ("target": raw x/y steps)
  start_offset: retained   # a learned share of the target's start offset from each path is kept (may fall to 0)
  path_leader: false       # true: per path the nearest neighbour ahead on it; no better on validation (README)
train:
  epochs: 24     # about 70 s each on one thread of the 2-core dev machine; cosine decay over all of them
  patience: 5    # stop after 5 epochs without a better validation MR_2_10
  batch_size: 64
  lr: 0.001
  weight_decay: 0.0001
  threads: 1
  validation_metric: MR_2_10
  loss:
    alpha: 0.5
    beta: 1.0
  start_offset:  # half the training targets start up to 2.5 m beside their lane and return to it in 3-8 s
    probability: 0.5
    max_offset_m: 2.5
    closing_s: [3.0, 8.0]
