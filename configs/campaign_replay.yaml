# Closed loop in recorded traffic (INTERACTION), every method against the log in both replay worlds:
#   riskplan scenario from-log --data DATA -l DR_USA_Roundabout_FT ... --out runs/log_scenarios/FT.yaml (one file per
#   location, or one file), then
#   riskplan campaign --config configs/campaign_replay.yaml --data DATA [--episodes N: the first N scenarios]
# The expert (the log) is every world's reference row; scores are nuPlan's (riskplan.experiments.nuplan_score).
# Tune on split tune (e.g. per_location: 3); report split test (the dataset's validation recordings).
name: replay
log_scenarios: runs/log_scenarios   # a from-log scenario file, or a folder of them
split: test
seed: 0                             # the random order the split's scenarios run in
worlds: [non_reactive, reactive]
reference: TRTP + MPCC
methods:
  - label: TRTP + MPCC              # the shipped checkpoint and settings (configs/simulate_trtp.yaml)
    config: simulate_trtp.yaml
  - label: CSP + MPCC               # constant-speed prediction, same planner
    config: simulate_csp.yaml
  - label: CSP + PDM-Closed         # PDM-Closed with constant-velocity forecasts, as in its source
    overrides: {predictor: {name: csp}, planner: {name: pdm_closed}}
  - label: CSP + GPIR s-t           # GPIR's s-t search + speed QP on the reference path
    overrides: {predictor: {name: csp}, planner: {name: gpir_st}}
  - label: IDM                      # reference row: IDM along the route's centreline at the speed limit
    overrides: {predictor: {name: csp}, planner: {name: pdm_closed, offsets_m: [0.0], speed_fractions: [1.0]}}
