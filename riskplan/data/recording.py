"""A recording: the tracks of every agent in one scene over time, with the scene's lane graph.

Every data source (SUMO traffic, ScenarioNet scenes, nuScenes) produces recordings; the TRTP sample builder turns
a recording into training/evaluation windows. Splits are made by ``scene_id``, never by window.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from riskplan.maps.lane_graph import LaneGraph


@dataclass
class Track:
    """One agent over the recording: ``states [T, 6]`` (x, y, yaw, v, a, yaw_rate) on the recording's time grid,
    ``valid [T]`` where it was observed."""

    agent_id: str
    states: np.ndarray
    valid: np.ndarray
    length: float = 4.5
    width: float = 1.8
    kind: str = "vehicle"


@dataclass
class Recording:
    """Tracks sampled every ``dt`` seconds from time 0, the lane graph they drive on, and where they came from."""

    scene_id: str
    source: str  # "sumo", "scenarionet:nuscenes", "scenarionet:waymo", "nuscenes", ...
    dt: float
    lane_graph: LaneGraph
    tracks: dict[str, Track]
    ego_id: str | None = None
    meta: dict = field(default_factory=dict)

    @property
    def num_steps(self) -> int:
        return max((len(t.valid) for t in self.tracks.values()), default=0)
