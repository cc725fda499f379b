# Closed loop with the learned TRTP predictor (riskplan simulate --config configs/simulate_trtp.yaml).
# TRTP is costlier than CSP, so it predicts every 0.1 s; in between the last prediction is aged to the current time.
scenario: merge
episodes: 20
predictor:
  name: trtp
  checkpoint: riskplan/checkpoints/trtp_sumo.pt   # the shipped checkpoint (riskplan train writes best.pt)
  temperature: 1.257         # its calibrated temperature (riskplan calibrate on SUMO val): the decision layer's
                             # p_min acts on calibrated probabilities; a new checkpoint needs its own fit
  period_s: 0.1
  radius_m: 60.0             # predict only vehicles within 60 m of the ego
planner:
  solver:
    backend: acados          # SQP-RTI + HPIPM (ipopt: the reference backend, about 10x slower)
