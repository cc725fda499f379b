"""What a ``ScenarioEnv`` agent sees, in the ego frame: origin at the ego's rear axle, x forward along its heading,
y to its left (m); angles relative to the ego's heading (rad, counter-clockwise, wrapped to [-pi, pi))."""

from __future__ import annotations

import numpy as np

from riskplan.geometry import wrap_angle
from riskplan.maps.reference_path import ReferencePath
from riskplan.sim.collision import VehicleBox

VEHICLE_COLUMNS = ("present", "x", "y", "yaw", "v", "length", "width")


def to_ego_frame(points: np.ndarray, ego: np.ndarray) -> np.ndarray:
    """World points ``[..., 2]`` in the frame of the ego state ``[x, y, yaw, ...]`` (same shape)."""
    c, s = np.cos(ego[2]), np.sin(ego[2])
    d = np.asarray(points, dtype=float) - np.asarray(ego[:2], dtype=float)
    return np.stack([c * d[..., 0] + s * d[..., 1], -s * d[..., 0] + c * d[..., 1]], axis=-1)


def nearby_vehicles(ego: np.ndarray, boxes: list[VehicleBox], count: int) -> np.ndarray:
    """``[count, 7]`` rows ``VEHICLE_COLUMNS`` of the ``count`` vehicles whose box centres are nearest the ego's
    rear axle, nearest first (ties by id): present 1, centre x, y in the ego frame (m), heading relative to the
    ego's (rad), speed (m/s), length and width (m). Rows past the last vehicle are all zero (present 0)."""
    out = np.zeros((count, len(VEHICLE_COLUMNS)))
    if not boxes or count == 0:
        return out
    centres = to_ego_frame(np.array([[b.x, b.y] for b in boxes]), ego)
    distance = np.hypot(centres[:, 0], centres[:, 1])
    order = sorted(range(len(boxes)), key=lambda i: (distance[i], boxes[i].id))[:count]
    for row, i in enumerate(order):
        b = boxes[i]
        out[row] = [1.0, centres[i, 0], centres[i, 1], wrap_angle(b.yaw - ego[2]), b.v, b.length, b.width]
    return out


def lane_ahead(reference: ReferencePath, theta: float, ego: np.ndarray, points: int, spacing_m: float) -> np.ndarray:
    """``[points, 2]``: the reference path at arc lengths ``theta, theta + spacing_m, ...`` (``theta``: the ego's
    own), in the ego frame (m). Past the table's end (60 m past the route) the last point repeats."""
    poses = reference.evaluate(theta + spacing_m * np.arange(points))
    return to_ego_frame(poses[:, :2], ego)
