# One decision layer for every trained model (riskplan campaign --config configs/campaign_checkpoints.yaml): the
# shipped TRTP checkpoint and two more trained with the same data and config but training seeds 1 and 2
# (riskplan train --config configs/trtp_sumo.yaml --seed N), each with the temperature riskplan calibrate fitted on
# SUMO val, beside CSP and the replay oracle; the decision layer's settings are the same for all of them.
name: checkpoints
scenarios: [left_turn, merge, left_turn_dense, merge_dense]
seed: 0
episodes: 100
reference: TRTP seed 0 + MPCC
key_frame_seed: 0
methods:
  - label: TRTP seed 0 + MPCC    # the shipped checkpoint (riskplan/checkpoints/trtp_sumo.pt, T = 1.257)
    config: simulate_trtp.yaml
  - label: TRTP seed 1 + MPCC
    config: simulate_trtp.yaml
    overrides: {predictor: {checkpoint: riskplan/checkpoints/trtp_sumo_seed1.pt, temperature: 1.133}}
  - label: TRTP seed 2 + MPCC
    config: simulate_trtp.yaml
    overrides: {predictor: {checkpoint: riskplan/checkpoints/trtp_sumo_seed2.pt, temperature: 1.124}}
  - label: CSP + MPCC
    config: simulate_csp.yaml
  - label: Replay oracle + MPCC  # a bound: every car's true future from a first run of the seed without the ego
    config: simulate_csp.yaml
    overrides: {predictor: {name: oracle}}
