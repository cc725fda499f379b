"""Our own collision check: oriented-box overlap of the ego with every other vehicle (shapely polygons).

SUMO's own detection is lane-based and misses overlaps of vehicles on non-conflicting lanes, so the collision
metric uses this instead. Boxes that merely touch count as a collision (contact is a crash).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit
from shapely.geometry import Polygon

from riskplan.geometry import box_corners, box_polygon, box_reach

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
        return box_corners(self.x, self.y, self.yaw, self.length, self.width)

    def polygon(self) -> Polygon:
        return box_polygon(self.x, self.y, self.yaw, self.length, self.width)

    @property
    def reach(self) -> float:
        """Half the box's diagonal (m): no point of the box is farther from its centre."""
        return box_reach(self.length, self.width)


def centre_distance(a: VehicleBox, b: VehicleBox) -> float:
    """Distance between the box centres (m)."""
    return math.hypot(a.x - b.x, a.y - b.y)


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
    if centre_distance(a, b) > a.reach + b.reach:
        return False  # bounding circles apart: skip the polygon test
    return a.polygon().intersects(b.polygon())


def find_collision(ego: VehicleBox, others: list[VehicleBox]) -> Collision | None:
    """The vehicle the ego collides with (the one with the largest overlap if several), else None."""
    touching = [other for other in others if boxes_collide(ego, other)]
    if not touching:
        return None
    ego_poly = ego.polygon()
    best: tuple[float, VehicleBox, Polygon] | None = None
    for other in touching:
        overlap = ego_poly.intersection(other.polygon())
        if best is None or overlap.area > best[0]:
            best = (overlap.area, other, overlap)
    if best is None:
        return None
    _, other, overlap = best
    point = overlap.centroid if not overlap.is_empty and overlap.area > 0 else overlap.representative_point()
    return Collision(other.id, float(point.x), float(point.y), float(ego.v), float(other.v))


@njit(cache=True, error_model="numpy")
def box_gap(a: np.ndarray, b: np.ndarray) -> float:
    """Distance (m) between two convex quadrilaterals ``a, b [4, 2]`` (corners in order), 0 when they overlap or
    touch: separated convex polygons are closest at a corner of one and an edge of the other."""
    for p, q in ((a, b), (b, a)):  # separating axis: the normals of p's edges
        for i in range(4):
            nx, ny = p[(i + 1) % 4, 1] - p[i, 1], p[i, 0] - p[(i + 1) % 4, 0]
            p_lo, p_hi, q_lo, q_hi = np.inf, -np.inf, np.inf, -np.inf
            for j in range(4):
                dp, dq = p[j, 0] * nx + p[j, 1] * ny, q[j, 0] * nx + q[j, 1] * ny
                p_lo, p_hi, q_lo, q_hi = min(p_lo, dp), max(p_hi, dp), min(q_lo, dq), max(q_hi, dq)
            if p_hi < q_lo or q_hi < p_lo:
                return _corner_edge_distance(a, b)
    return 0.0


@njit(cache=True, error_model="numpy")
def _corner_edge_distance(a: np.ndarray, b: np.ndarray) -> float:
    best = np.inf
    for p, q in ((a, b), (b, a)):
        for j in range(4):
            x, y = p[j, 0], p[j, 1]
            for i in range(4):
                ax, ay, bx, by = q[i, 0], q[i, 1], q[(i + 1) % 4, 0], q[(i + 1) % 4, 1]
                dx, dy = bx - ax, by - ay
                r = min(max(((x - ax) * dx + (y - ay) * dy) / (dx * dx + dy * dy), 0.0), 1.0)
                best = min(best, np.hypot(x - ax - r * dx, y - ay - r * dy))
    return best
