# TRTP on INTERACTION drone recordings (riskplan data build --source interaction --config
# configs/data_interaction.yaml: 7 locations, DR_DEU_Roundabout_OF held out). The model section is trtp_sumo.yaml's,
# so a SUMO-trained checkpoint fine-tunes on it (riskplan train --init riskplan/checkpoints/trtp_sumo.pt).
# Trained on INTERACTION: non-commercial research use under the dataset's terms (Zhan et al. 2019, arXiv:1910.03088).
model:
  embed: 32
  hidden: 64
  heads: 4
  decoder_hidden: 128
  trajectory_frame: path
  start_offset: retained
  path_leader: false
train:
  epochs: 16     # 60k training windows (7 locations): about 2 min an epoch on one thread
  patience: 4
  batch_size: 64
  lr: 0.001
  weight_decay: 0.0001
  threads: 1
  validation_metric: MR_2_10
  loss:
    alpha: 0.5
    beta: 1.0
  start_offset:
    probability: 0.5
    max_offset_m: 2.5
    closing_s: [3.0, 8.0]
