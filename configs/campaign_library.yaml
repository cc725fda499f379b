# The scenario library beyond the paper (riskplan campaign --config configs/campaign_library.yaml): a roundabout,
# a multi-lane on-ramp merge with a lane change, and two scenarios built with `riskplan scenario new` on CARLA
# towns (Town04 unprotected left turn, Town01 T-junction merge): the paper's method, its ablation and the
# baselines on the same reporting seeds 0-99. Nothing was tuned on these scenarios.
name: library
scenarios: [roundabout, on_ramp, town04_left_turn, town01_merge]
seed: 0
episodes: 100
reference: TRTP + MPCC
key_frame_seed: 0
methods:
  - label: TRTP + MPCC
    config: simulate_trtp.yaml
  - label: CSP + MPCC
    config: simulate_csp.yaml
  - label: CSP + PDM-Closed
    overrides: {predictor: {name: csp}, planner: {name: pdm_closed}}
  - label: CSP + GPIR s-t
    overrides: {predictor: {name: csp}, planner: {name: gpir_st}}
  - label: SUMO driver
    overrides: {planner: {name: sumo_driver}}
