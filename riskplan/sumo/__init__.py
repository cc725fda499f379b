"""The SUMO layer: starting libsumo, SUMO's conventions as ours, and reading vehicle states.

It sits above ``riskplan.maps`` (which reads SUMO nets and runs netconvert without importing this package) and
below the data sources, the closed loop and the scenario builder that drive libsumo.
"""

from riskplan.sumo.conventions import pose_from_sumo, sumo_angle, yaw_from_sumo
from riskplan.sumo.start import close_running, start_sumo
from riskplan.sumo.vehicles import vehicle_size, vehicle_state

__all__ = ["close_running", "pose_from_sumo", "start_sumo", "sumo_angle", "vehicle_size", "vehicle_state",
           "yaw_from_sumo"]
