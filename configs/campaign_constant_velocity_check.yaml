# The safety layer's constant-velocity check (safety.constant_velocity_mode) on three of the scenarios where TRTP + MPCC
# collided at fault on reporting seeds (riskplan campaign --config configs/campaign_constant_velocity_check.yaml):
# every observed vehicle also checked driving straight on at its speed, beside the shipped default. Tuned on nothing
# of these seeds (the option was found and measured on tuning seeds 1000+).
name: constant_velocity_check
scenarios: [left_turn, roundabout_dense, town04_left_turn_dense]
seed: 0
episodes: 100
reference: TRTP + MPCC
key_frame_seed: 0
methods:
  - label: TRTP + MPCC
    config: simulate_trtp.yaml
  - label: TRTP + MPCC, constant-velocity check
    config: simulate_trtp.yaml
    overrides: {safety: {constant_velocity_mode: true}}
