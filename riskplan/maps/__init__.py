"""Maps: the project's one lane-graph type, its sources, and route references for the planner."""

from riskplan.maps.lane_graph import Lane, LaneGraph, LaneMatch
from riskplan.maps.reference_path import ReferencePath

__all__ = ["Lane", "LaneGraph", "LaneMatch", "ReferencePath"]
