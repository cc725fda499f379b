# Which parts of the safety work matter, on TUNING seeds 1000-1029 only, CSP + MPCC: the full planner,
# then each part switched off in turn.
name: ablation
scenarios: [left_turn]
seed: 1000
episodes: 30
reference: full
key_frame_seed: 1001
methods:
  - label: full
    config: simulate_csp.yaml
  - label: no safety layer
    config: simulate_csp.yaml
    overrides: {safety: {enabled: false}}
  - label: no safety layer, q_r 300, fixed a 6 m (session-4 planner)
    config: simulate_csp.yaml
    overrides: {safety: {enabled: false}, planner: {q_r: 300.0, risk: {a: 6.0, time_gap_s: 0.0}}}
  - label: fixed risk length a 6 m
    config: simulate_csp.yaml
    overrides: {planner: {risk: {a: 6.0, time_gap_s: 0.0}}}
