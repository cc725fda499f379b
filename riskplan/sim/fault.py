"""Who caused a collision, by nuPlan's at-fault rules (``no_ego_at_fault_collisions``), with right of way read from
the SUMO network's junction logic.

Rules, first match wins: the ego was standing -> not at fault; the other vehicle was standing -> at fault; the ego's
front bumper touches the other box -> at fault (front); the other's front bumper touches the ego from behind ->
not at fault (rear); otherwise a side hit (lateral), at fault when the ego was inside a junction where the other
vehicle's link has right of way over the ego's.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import numpy as np
import sumolib
from shapely.geometry import LineString

from riskplan.geometry import world_to_frame
from riskplan.sim.collision import MOVING_SPEED, VehicleBox

COLLISION_KINDS = ("ego_stopped", "other_stopped", "front", "rear", "lateral")


@dataclass(frozen=True)
class Fault:
    """How the ego met the other vehicle (one of ``COLLISION_KINDS``) and whether the ego is to blame."""

    kind: str
    at_fault: bool


def front_bumper(box: VehicleBox) -> LineString:
    """The front edge of a box (front-left to front-right corner)."""
    corners = box.corners()
    return LineString([corners[0], corners[3]])


def classify_collision(ego: VehicleBox, other: VehicleBox, ego_in_junction: bool, other_has_priority: bool) -> Fault:
    """The at-fault verdict for the ego touching ``other`` (boxes at the moment of contact)."""
    if ego.v < MOVING_SPEED:
        return Fault("ego_stopped", False)
    if other.v < MOVING_SPEED:
        return Fault("other_stopped", True)
    if front_bumper(ego).intersects(other.polygon()):
        return Fault("front", True)
    ahead = world_to_frame(np.array([other.x, other.y]), np.array([ego.x, ego.y, ego.yaw]))[0]
    if ahead < 0 and front_bumper(other).intersects(ego.polygon()):
        return Fault("rear", False)
    return Fault("lateral", ego_in_junction and other_has_priority)


@lru_cache(maxsize=16)
def _network(path: str) -> sumolib.net.Net:
    return sumolib.net.readNet(path, withInternal=True)


class RightOfWay:
    """Right of way between routes (SUMO edge ids) at the junctions they share, from the net's request/response
    tables: ``has_priority(a, b)`` is True when at some shared junction route ``a``'s link forbids ``b``'s."""

    def __init__(self, net_path: str | Path):
        self.net = _network(str(net_path))

    def _links(self, edges: tuple[str, ...]) -> dict[str, object]:
        """Junction id -> the connection the route takes through it."""
        out = {}
        for a, b in zip(edges, edges[1:]):
            if not (self.net.hasEdge(a) and self.net.hasEdge(b)):
                continue
            connections = self.net.getEdge(a).getConnections(self.net.getEdge(b))
            if connections:
                out[self.net.getEdge(a).getToNode().getID()] = connections[0]
        return out

    def has_priority(self, route: tuple[str, ...], over: tuple[str, ...]) -> bool:
        theirs, ours = self._links(tuple(route)), self._links(tuple(over))
        return any(self.net.getNode(node).forbids(theirs[node], link) for node, link in ours.items() if node in theirs)
