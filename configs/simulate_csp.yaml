# Closed-loop experiment (riskplan simulate --config configs/simulate_csp.yaml). Every key is optional: defaults
# live in riskplan/experiments/config.py (SimulationConfig, ClosedLoopPlanner: the closed-loop planner weights) and
# riskplan/planning/mpcc.py (MPCCConfig); command line flags (--scenario, --predictor, --episodes, --seed,
# --time-limit) override this file.
scenario: left_turn          # or merge, or a path to a scenario yaml
episodes: 20                 # episode i uses seed seed + i
seed: 0
predictor:
  name: csp                  # constant-speed prediction (the paper's ablation)
  period_s: 0.05             # predict every simulation step
history_s: 2.0               # seconds of history handed to the predictor
planner:                     # MPCC (method.md §3); N = 80 steps of 0.05 s = 4 s ahead
  q_c: 10.0                  # contouring weight: 2 let the ego swerve metres out of its lane around vehicles
  q_r: 100.0                 # risk weight: higher = more cautious; the safety layer below does the yielding
  q_v: 1.0                   # progress reward: q_v / (2 R[2]) = the speed it alone asks for (0.2: 3.3 m/s)
  risk:
    a: 3.0                   # field length along a vehicle's heading [m] at standstill ...
    time_gap_s: 0.4          # ... plus 0.4 s of its predicted speed (about 8 m at 12 m/s)
  max_agents: 3              # nearest agents in the risk field
  max_modes: 6
  solver:
    backend: acados          # SQP-RTI + HPIPM, ~5 ms per step (ipopt: the reference, ~50 ms; also the fallback)
safety:                      # plan check against every kept mode + stop-before-conflict fallback (issue 9)
  enabled: true
  time_gap_s: 0.5            # predicted boxes stretched forward by speed x this
  entry_time_gap_s: 0.5      # after a yield the plan needs this gap to go
render:                      # riskplan render / demo pictures
  key_frames: 4
  frame_stride: 2            # every 2nd step at 10 fps: real time
  risk_view: max             # field maximum over the horizon ("step": stage render.risk_step)
