# Dense variants of the scenario library (riskplan campaign --config configs/campaign_library_dense.yaml): twice the
# vehicles of each library scenario (a test of unseen, denser traffic), the paper's method and its ablation
# on the reporting seeds 0-99. Nothing was tuned on these scenarios.
name: library_dense
scenarios: [roundabout_dense, on_ramp_dense, town04_left_turn_dense, town01_merge_dense]
seed: 0
episodes: 100
reference: TRTP + MPCC
key_frame_seed: 0
methods:
  - label: TRTP + MPCC
    config: simulate_trtp.yaml
  - label: CSP + MPCC
    config: simulate_csp.yaml
  - label: SUMO driver
    overrides: {planner: {name: sumo_driver}}
