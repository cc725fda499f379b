# The paper's closed-loop experiment as a comparison (riskplan campaign --config configs/campaign_paper.yaml):
# the paper's two scenarios, every method on the same reporting seeds 0-99 (tuning used seeds 1000+).
# Each method is a SimulationConfig: a YAML file (relative to this folder) and/or keys merged over it.
name: paper
scenarios: [left_turn, merge]
seed: 0
episodes: 100
reference: TRTP + MPCC          # every other method is tested against this one
key_frame_seed: 0
# Rerun recordings of chosen episodes, runs/<scenario>/<method>/rerun/seed_<n>.rrd (needs rerun-sdk, the viz
# extra; seeds of the campaign; methods: labels, every method when left out):
# rerun: {seeds: [0, 3], methods: [TRTP + MPCC, CSP + MPCC]}
methods:
  - label: TRTP + MPCC           # the paper's method (with riskplan's safety layer)
    config: simulate_trtp.yaml
  - label: CSP + MPCC            # the paper's ablation: constant-speed prediction, same planner
    config: simulate_csp.yaml
  - label: TRTP + MPCC (IPOPT)   # the same two with the reference solver (acados must match it)
    config: simulate_trtp.yaml
    overrides: {planner: {solver: {backend: ipopt}}}
  - label: CSP + MPCC (IPOPT)
    config: simulate_csp.yaml
    overrides: {planner: {solver: {backend: ipopt}}}
  - label: CSP + PDM-Closed      # PDM-Closed with constant-velocity forecasts, as in its source
    overrides: {predictor: {name: csp}, planner: {name: pdm_closed}}
  - label: TRTP + PDM-Closed     # the same planner on TRTP's modes (simulate_trtp.yaml's predictor; naming another
    config: simulate_trtp.yaml   # planner replaces that file's MPCC planner block)
    overrides: {planner: {name: pdm_closed}}
  - label: CSP + GPIR s-t        # GPIR's s-t search + speed QP on the reference path, constant-velocity forecasts
    overrides: {predictor: {name: csp}, planner: {name: gpir_st}}
  - label: Replay oracle + MPCC  # a bound, not a method: the same MPCC with every car's true future (from a first
    config: simulate_csp.yaml    # run of the seed without the ego); what the forecasts cost in time and safety
    overrides: {predictor: {name: oracle}}
  - label: SUMO driver           # SUMO's own driver model on the ego's route (obeys right of way)
    overrides: {planner: {name: sumo_driver}}
