# TRTP on INTERACTION for the INTERPRET protocol (1 s of history, 3 s of future at 10 Hz, K = 6): riskplan data
# build --source interaction with protocol: interpret (configs/data_interaction.yaml otherwise: 7 locations,
# DR_DEU_Roundabout_OF held out). The network of trtp_interaction.yaml on the 0.1 s grid; steps are 5x shorter, so
# is the progress unit. Trained on INTERACTION: non-commercial research use under the dataset's terms
# (Zhan et al. 2019, arXiv:1910.03088).
model:
  embed: 32
  hidden: 64
  heads: 4
  decoder_hidden: 128
  future_steps: 30
  dt: 0.1
  step_scale: 0.6
  trajectory_frame: path
  start_offset: retained
train:
  epochs: 10
  patience: 3
  batch_size: 64
  lr: 0.001
  weight_decay: 0.0001
  threads: 1
  validation_metric: MR_2_10
  loss:
    alpha: 0.5
    beta: 1.0
