# Closed-loop experiment (riskplan simulate --config configs/simulate_csp.yaml). Every key is optional: defaults
# live in code, riskplan/experiments/config.py (SimulationConfig), riskplan/planning/mpcc/config.py (MPCCConfig:
# the closed-loop planner weights and risk field) and riskplan/planning/decision.py (DecisionConfig: the decision
# layer, the same for every predictor); this file keeps only what this run chooses. Command line flags (--scenario,
# --predictor, --episodes, --seed, --time-limit) override it.
scenario: left_turn          # or merge, or a path to a scenario yaml
episodes: 20                 # episode i uses seed seed + i
seed: 0
predictor:
  name: csp                  # constant-speed prediction (the paper's ablation), every simulation step
planner:                     # MPCC; N = 80 steps of the scenario's 0.05 s = 4 s ahead
  solver:
    backend: acados          # SQP-RTI + HPIPM, ~5 ms per step (ipopt: the reference, ~50 ms; also the fallback)
