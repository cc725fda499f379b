# Dense variants of the paper's scenarios (twice the traffic, oncoming cars up to 14 m/s), reporting seeds.
name: dense
scenarios: [left_turn_dense, merge_dense]
seed: 0
episodes: 100
reference: TRTP + MPCC
key_frame_seed: 0
methods:
  - label: TRTP + MPCC
    config: simulate_trtp.yaml
  - label: CSP + MPCC
    config: simulate_csp.yaml
  - label: Replay oracle + MPCC  # a bound, not a method: the same MPCC with every car's true future (from a first
    config: simulate_csp.yaml    # run of the seed without the ego); what the forecasts cost in time and safety
    overrides: {predictor: {name: oracle}}
  - label: SUMO driver
    overrides: {planner: {name: sumo_driver}}
