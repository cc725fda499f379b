# Closed-loop experiment (riskplan simulate --config configs/simulate_csp.yaml). Every key is optional: defaults
# live in riskplan/experiments/config.py (SimulationConfig) and riskplan/planning/mpcc.py (MPCCConfig); command
# line flags (--scenario, --predictor, --episodes, --seed, --time-limit) override this file.
scenario: left_turn          # or merge, or a path to a scenario yaml
episodes: 20                 # episode i uses seed seed + i
seed: 0
predictor:
  name: csp                  # constant-speed prediction (the paper's ablation)
  period_s: 0.05             # predict every simulation step
history_s: 2.0               # seconds of history handed to the predictor
planner:                     # MPCC (method.md §3); N = 80 steps of 0.05 s = 4 s ahead
  q_r: 60.0                  # risk weight: higher = more cautious
  q_v: 0.2                   # progress reward: higher = more assertive
  max_agents: 3              # nearest agents in the risk field
  max_modes: 6
render:                      # riskplan render / demo pictures
  key_frames: 4
  frame_stride: 2            # every 2nd step at 10 fps: real time
  risk_view: max             # field maximum over the horizon ("step": stage render.risk_step)
