"""The SUMO layer: starting libsumo, SUMO's conventions as ours, reading vehicle states, and SUMO's command-line
tools (netconvert, netgenerate).

Floors: it imports only ``riskplan.geometry`` and ``riskplan.errors``; ``riskplan.maps`` (which reads SUMO nets
into lane graphs) never imports it, and the data sources, the closed loop and the scenario builder sit above both.
"""

from riskplan.sumo.conventions import pose_from_sumo, sumo_angle, yaw_from_sumo
from riskplan.sumo.start import close_running, start_sumo
from riskplan.sumo.vehicles import vehicle_size, vehicle_state

__all__ = ["close_running", "pose_from_sumo", "start_sumo", "sumo_angle", "vehicle_size", "vehicle_state",
           "yaw_from_sumo"]
