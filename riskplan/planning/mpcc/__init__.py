"""The MPCC planner (riskplan.planning.mpcc.planner) and its acados backend (riskplan.planning.mpcc.acados)."""

from riskplan.planning.mpcc.planner import MPCCConfig, MPCCPlanner, SolverOptions

__all__ = ["MPCCConfig", "MPCCPlanner", "SolverOptions"]
