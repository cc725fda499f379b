"""Our own collision check: oriented-box overlap of the ego with every other vehicle (shapely polygons).

SUMO's own detection is lane-based and misses overlaps of vehicles on non-conflicting lanes, so the collision
metric uses this instead. Boxes that merely touch count as a collision (contact is a crash).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from shapely.geometry import Polygon

MOVING_SPEED = 0.1  # m/s: slower than this counts as standing still


@dataclass(frozen=True)
class VehicleBox:
    """A vehicle's footprint now: box centre (x, y), yaw (rad, CCW from +x), speed, size."""

    id: str
    x: float
    y: float
    yaw: float
    v: float
    length: float
    width: float

    def corners(self) -> np.ndarray:
        """The four corners ``[4, 2]`` (front-left, rear-left, rear-right, front-right)."""
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        fx, fy, lx, ly = c * self.length / 2, s * self.length / 2, -s * self.width / 2, c * self.width / 2
        x, y = self.x, self.y
        return np.array([[x + fx + lx, y + fy + ly], [x - fx + lx, y - fy + ly], [x - fx - lx, y - fy - ly],
                         [x + fx - lx, y + fy - ly]])

    def polygon(self) -> Polygon:
        return Polygon(self.corners())


@dataclass(frozen=True)
class Collision:
    """The ego touched ``other_id``: where (centre of the overlap), at what speeds, who was moving and, once the
    simulator has judged it (``riskplan.sim.fault``), the kind of contact and whether the ego was at fault."""

    other_id: str
    x: float
    y: float
    ego_speed: float
    other_speed: float
    kind: str = ""
    at_fault: bool | None = None

    @property
    def ego_moving(self) -> bool:
        return self.ego_speed >= MOVING_SPEED

    @property
    def other_moving(self) -> bool:
        return self.other_speed >= MOVING_SPEED


def boxes_collide(a: VehicleBox, b: VehicleBox) -> bool:
    """Whether two oriented boxes overlap or touch."""
    if np.hypot(a.x - b.x, a.y - b.y) > 0.5 * (np.hypot(a.length, a.width) + np.hypot(b.length, b.width)):
        return False  # bounding circles apart: skip the polygon test
    return a.polygon().intersects(b.polygon())


def find_collision(ego: VehicleBox, others: list[VehicleBox]) -> Collision | None:
    """The vehicle the ego collides with (the one with the largest overlap if several), else None."""
    ego_poly = ego.polygon()
    best: tuple[float, VehicleBox, Polygon] | None = None
    for other in others:
        if not boxes_collide(ego, other):
            continue
        overlap = ego_poly.intersection(other.polygon())
        if best is None or overlap.area > best[0]:
            best = (overlap.area, other, overlap)
    if best is None:
        return None
    _, other, overlap = best
    point = overlap.centroid if not overlap.is_empty and overlap.area > 0 else overlap.representative_point()
    return Collision(other.id, float(point.x), float(point.y), float(ego.v), float(other.v))
