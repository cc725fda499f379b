# Ablation (riskplan campaign --config configs/campaign_partial_history.yaml): TRTP predicting vehicles from their
# first observation on (the default, predictor.full_history: false; the model's history padded) against TRTP only
# for vehicles seen for its whole 2 s history, every younger one getting one constant-velocity mode. On the
# roundabout the circulating cars appear 0-1 s into the episode and reach the ego's entry 2-4 s in, while their
# constant-velocity mode points off the ring (found on tuning seed 1063; tuning seeds 1030-1099: 5 -> 2 at-fault
# collisions of 70). Reporting seeds 0-99, the scenarios where TRTP + MPCC collided.
name: partial_history
scenarios: [roundabout, town04_left_turn]
seed: 0
episodes: 100
reference: TRTP + MPCC
key_frame_seed: 0
methods:
  - label: TRTP + MPCC
    config: simulate_trtp.yaml
  - label: TRTP (full history) + MPCC
    config: simulate_trtp.yaml
    overrides: {predictor: {full_history: true}}
