"""Plane geometry shared by every floor: poses (x, y, yaw) between the world frame and a local frame."""

from __future__ import annotations

import numpy as np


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
        out[..., 2] = (points[..., 2] - origin[..., 2] + np.pi) % (2 * np.pi) - np.pi
    return out


def frame_to_world(points: np.ndarray, origin: np.ndarray) -> np.ndarray:
    """Inverse of ``world_to_frame``."""
    points = np.asarray(points, dtype=float)  # float32 input would otherwise be rotated in float32 (1e-4 m at 1 km)
    c, s = np.cos(origin[2]), np.sin(origin[2])
    out = points.copy()
    out[..., 0] = origin[0] + c * points[..., 0] - s * points[..., 1]
    out[..., 1] = origin[1] + s * points[..., 0] + c * points[..., 1]
    if points.shape[-1] > 2:
        out[..., 2] = (points[..., 2] + origin[2] + np.pi) % (2 * np.pi) - np.pi
    return out
