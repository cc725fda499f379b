"""Plane geometry every floor shares: angle wrap, frame transforms and oriented vehicle boxes.

Frames: world metres, yaw in radians counter-clockwise from +x. A pose ``(x, y, yaw)`` defines a local frame with
its origin at ``(x, y)`` and its x axis along ``yaw``. An oriented box is a centre, a yaw and a length (along the
heading) by a width (across it), in metres.
"""

from __future__ import annotations

import math

import numpy as np
from shapely.geometry import Polygon


def wrap_angle(angle: np.ndarray | float) -> np.ndarray | float:
    """Wrap angles (rad) to [-pi, pi)."""
    return (np.asarray(angle) + np.pi) % (2.0 * np.pi) - np.pi


def offset_along(x: float, y: float, yaw: float, distance: float) -> tuple[float, float]:
    """The point ``distance`` metres ahead of ``(x, y)`` along heading ``yaw`` (behind it when negative)."""
    return x + distance * np.cos(yaw), y + distance * np.sin(yaw)


def world_to_frame(points: np.ndarray, origin: np.ndarray) -> np.ndarray:
    """Express world poses/points ``[..., 2|3]`` in the frame at ``origin`` (x, y, yaw): one ``[3]`` origin, or one
    per leading index broadcast against the points (e.g. ``[K, 1, 3]`` for ``[K, L, 3]`` poses)."""
    origin = np.asarray(origin, dtype=float)
    c, s = np.cos(origin[..., 2]), np.sin(origin[..., 2])
    dx, dy = points[..., 0] - origin[..., 0], points[..., 1] - origin[..., 1]
    out = np.array(points, dtype=float, copy=True)
    out[..., 0] = c * dx + s * dy
    out[..., 1] = c * dy - s * dx
    if points.shape[-1] > 2:
        out[..., 2] = wrap_angle(points[..., 2] - origin[..., 2])
    return out


def frame_to_world(points: np.ndarray, origin: np.ndarray) -> np.ndarray:
    """Inverse of ``world_to_frame``: one ``[3]`` origin, or one per leading index broadcast against the points
    (e.g. ``[K, 1, 3]`` for ``[K, T, 3]`` poses: each row the same numbers as its own ``[3]`` origin gives)."""
    points = np.asarray(points, dtype=float)  # float32 input would otherwise be rotated in float32 (1e-4 m at 1 km)
    origin = np.asarray(origin)
    c, s = np.cos(origin[..., 2]), np.sin(origin[..., 2])
    out = points.copy()
    out[..., 0] = origin[..., 0] + c * points[..., 0] - s * points[..., 1]
    out[..., 1] = origin[..., 1] + s * points[..., 0] + c * points[..., 1]
    if points.shape[-1] > 2:
        out[..., 2] = wrap_angle(points[..., 2] + origin[..., 2])
    return out


def box_corners(x: float, y: float, yaw: float, length: float, width: float) -> np.ndarray:
    """The four corners ``[4, 2]`` of an oriented box (front-left, rear-left, rear-right, front-right)."""
    c, s = math.cos(yaw), math.sin(yaw)
    fx, fy, lx, ly = c * length / 2, s * length / 2, -s * width / 2, c * width / 2
    return np.array([[x + fx + lx, y + fy + ly], [x - fx + lx, y - fy + ly], [x - fx - lx, y - fy - ly],
                     [x + fx - lx, y + fy - ly]])


def box_polygon(x: float, y: float, yaw: float, length: float, width: float) -> Polygon:
    """The oriented box as a shapely polygon (corners as ``box_corners``)."""
    return Polygon(box_corners(x, y, yaw, length, width))


def box_reach(length: float, width: float) -> float:
    """Half a box's diagonal (m): no point of the box is farther from its centre."""
    return 0.5 * math.hypot(length, width)
