# Closed loop with the learned TRTP predictor (riskplan simulate --config configs/simulate_trtp.yaml).
# TRTP is costlier than CSP, so it predicts every 0.1 s; in between the last prediction is aged to the current time.
scenario: merge
episodes: 20
predictor:
  name: trtp
  checkpoint: riskplan/checkpoints/trtp_sumo.pt   # the shipped checkpoint (riskplan train writes best.pt)
  period_s: 0.1
  radius_m: 60.0             # predict only vehicles within 60 m of the ego
safety:
  probability_floor: 0.08    # TRTP spreads a manoeuvre over several path modes (CSP: 0.05; tuning seeds, README)
  far_probability_floor: 0.25  # a mode below this meeting the plan after 1.5 s passes while the ego can still stop
  far_after_s: 1.5             # for it (merges 0.2-0.4 s faster on tuning seeds, roundabout unchanged; README)
  junction_standoff_m: 2.0     # wait 2 m before a junction, out of the path of cars cutting its corner (README)
planner:
  solver:
    backend: acados          # SQP-RTI + HPIPM (ipopt: the reference backend, about 10x slower)
