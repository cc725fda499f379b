# INTERACTION on the INTERPRET protocol (1 s of history, 3 s of future at 10 Hz), for configs/trtp_interpret.yaml:
#   riskplan data build --source interaction --input "$INTERACTION" --config configs/data_interpret.yaml \
#     --out runs/data/interpret --seed 0
# Same splits as configs/data_interaction.yaml (the dataset's validation recordings = test, DR_DEU_Roundabout_OF
# held out). Terms: non-commercial research use; keep the data and its caches out of the repository.
protocol: interpret
holdout_location: DR_DEU_Roundabout_OF
samples:
  stride: 3.0             # a window per target every 3 s (the 4 s windows overlap by 1 s)
