# TRTP on the nuScenes prediction challenge, the paper's settings (seed/paper.tex, "Train"): 2 s of history and
# 6 s of future at 2 Hz (12 future poses; the data build's defaults, riskplan/data/windows.py SampleConfig),
# loss weights alpha = 0.5, beta = 1.0, validated on MR_2_5 (the leaderboard's ranking metric).
# Sizes and optimisation are ours: the paper gives none. Defaults live in riskplan/prediction/trtp/model/trtp.py
# (TRTPConfig) and riskplan/prediction/trtp/train.py (TrainConfig).
#   riskplan data build --source nuscenes --input /data/sets/nuscenes --out runs/nuscenes_cache
#   riskplan train --config configs/trtp_nuscenes_paper.yaml --data runs/nuscenes_cache --out runs/trtp_nuscenes
model:
  embed: 32
  hidden: 64
  heads: 4
  decoder_hidden: 128
  future_steps: 12         # 6 s at 2 Hz
  trajectory_frame: path   # progress along + offset from each candidate path
train:
  epochs: 30
  batch_size: 64
  lr: 0.001
  weight_decay: 0.0001
  threads: 1               # raise to your CPU cores outside the shared development machine
  validation_metric: MR_2_5
  loss:
    alpha: 0.5
    beta: 1.0
