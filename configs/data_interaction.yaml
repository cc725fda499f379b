# INTERACTION drone recordings (Zhan et al. 2019, arXiv:1910.03088) on their Lanelet2 maps:
#   riskplan data build --source interaction --input "$INTERACTION" \
#     --config configs/data_interaction.yaml --out runs/data/interaction --seed 0
# with $INTERACTION the dataset folder in its release layout (maps/, recorded_trackfiles/).
# Terms: non-commercial research use, NOT redistributable. Keep the data and every cache built from it out of
# the repository; cite the paper wherever results on it are reported.
protocol: riskplan        # riskplan: 2 Hz, 2 s history, 6 s future | interpret: 10 Hz, 1 s history, 3 s future
locations: []             # empty: every location found under recorded_trackfiles/
val_fraction: 0.15        # of each location's training recordings, drawn by the seed (the validation list is test)
holdout_location: DR_DEU_Roundabout_OF  # all its recordings in split 'holdout': a map no model saw (null: none)
samples:                  # overrides of the protocol's window settings (riskplan.data.windows.SampleConfig)
  stride: 2.0             # a window per target every 2 s (the protocol's 1 s doubles the cache for little new)
