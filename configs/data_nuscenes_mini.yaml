# The 8 nuScenes v1.0-mini `mini_train` scenes in ScenarioNet format, as an evaluation set of real driving:
#   riskplan data build --source scenarionet --input "$SCENES" \
#     --config configs/data_nuscenes_mini.yaml --out runs/data/nuscenes_mini --seed 0
# (nuScenes licence CC BY-NC-SA 4.0: keep the cache out of the repository.) Recordings are subsampled to the
# 2 Hz keyframes, so every window (every keyframe: stride 0.5 s) sits on real annotations.
samples:
  stride: 0.5
  min_future_steps: 12   # the prediction challenge's full 6 s futures
default_split: test
