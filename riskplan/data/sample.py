"""One prediction sample (a target agent at one instant), in the target's frame: what TRTP trains and evaluates on.

Layout (nuScenes protocol by default: 2 s history + current at 2 Hz, 6 s future at 2 Hz):
- ``history [H, 6]``: target's (x, y, yaw, v, a, yaw_rate), oldest first, the last row is now (x = y = yaw = 0).
- ``neighbours [Nn, H, 6]`` with ``neighbour_valid [Nn, H]``: surrounding agents' histories, same frame.
- ``paths [Np, L, 3]``: poses (x, y, yaw) along each candidate path (one per target region), resampled to L points.
  ``path_lengths [Np]``: arc length of each path in metres.
- ``future [F, 3]`` with ``future_valid [F]``: ground-truth poses after now.
- ``gt_path``: index of the path whose end piece holds the true end position, -1 if none does.
- ``origin [3]``: the target's world pose now (x, y, yaw); ``to_world`` maps frame points back.
- ``map_id``: key of the lane graph the sample was built on (the dataset cache stores lane graphs by this key).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from riskplan.geometry import frame_to_world


@dataclass
class Sample:
    """A target agent at one instant: history, neighbours, candidate paths, ground truth (all in its frame)."""

    scene_id: str
    agent_id: str
    t0: float
    source: str
    map_id: str
    origin: np.ndarray
    history: np.ndarray
    neighbours: np.ndarray
    neighbour_valid: np.ndarray
    paths: np.ndarray
    path_lengths: np.ndarray
    future: np.ndarray
    future_valid: np.ndarray
    gt_path: int = -1
    meta: dict = field(default_factory=dict)

    @property
    def num_paths(self) -> int:
        return int(self.paths.shape[0])

    def to_world(self, points: np.ndarray) -> np.ndarray:
        return frame_to_world(points, self.origin)
