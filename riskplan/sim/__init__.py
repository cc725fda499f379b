"""Simulation: scenario specs, SUMO closed loop around an externally driven ego, recorded traffic replayed around
it (``log_replay``), our own collision check.

``riskplan.sim.sumo_sim`` (which imports libsumo) is not imported here, so loading scenarios stays light.
"""

from riskplan.sim.collision import Collision, VehicleBox, find_collision
from riskplan.sim.scenario import ScenarioSpec, list_scenarios, load_scenario

__all__ = ["Collision", "ScenarioSpec", "VehicleBox", "find_collision", "list_scenarios", "load_scenario"]
