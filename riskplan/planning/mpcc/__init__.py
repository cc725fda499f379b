"""Risk-aware MPCC: its options (config), the optimal control problem both backends share (problem), the IPOPT and
acados backends (ipopt, acados; acados_package loads the optional acados package) and the planner that picks one
(planner). Imports run one way: config -> problem -> backends -> planner."""
