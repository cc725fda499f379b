# TRTP on the default SUMO traffic dataset (riskplan data build --source sumo). Defaults live in
# riskplan/prediction/trtp/model/trtp.py (TRTPConfig) and riskplan/prediction/trtp/train.py (TrainConfig).
model:
  embed: 32
  hidden: 64
  heads: 4
  decoder_hidden: 128
  trajectory_frame: path   # progress along + offset from each candidate path ("target": raw x/y steps)
train:
  epochs: 10   # about 2 min each on one thread of the 2-core dev machine (22 min in all); val still improving
  batch_size: 64
  lr: 0.001
  weight_decay: 0.0001
  threads: 1
  validation_metric: MR_2_10
  loss:
    alpha: 0.5
    beta: 1.0
