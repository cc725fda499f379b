# The safety layer's approach to its stop point (safety.approach_accel) against the creeping stop it
# replaced (approach_accel: 0), on the paper's scenarios and their dense variants
# (riskplan campaign --config configs/campaign_approach.yaml). Found and chosen on tuning seeds 1000+ only.
name: approach
scenarios: [left_turn, merge, left_turn_dense, merge_dense]
seed: 0
episodes: 100
reference: TRTP + MPCC
key_frame_seed: 0
methods:
  - label: TRTP + MPCC
    config: simulate_trtp.yaml
  - label: TRTP + MPCC, creeping stop
    config: simulate_trtp.yaml
    overrides: {safety: {approach_accel: 0.0}}
  - label: CSP + MPCC
    config: simulate_csp.yaml
  - label: CSP + MPCC, creeping stop
    config: simulate_csp.yaml
    overrides: {safety: {approach_accel: 0.0}}
