"""SUMO's conventions as ours: SUMO angles are degrees clockwise from north and positions the FRONT bumper centre;
ours are yaw in radians counter-clockwise from +x and box centres (or the rear axle)."""

from __future__ import annotations

import numpy as np

from riskplan.geometry import offset_along, wrap_angle


def sumo_angle(yaw: float) -> float:
    """Our yaw (rad, CCW from +x) as a SUMO angle (deg, clockwise from north), in [0, 360)."""
    return float((90.0 - np.degrees(yaw)) % 360.0)


def yaw_from_sumo(angle_deg: float) -> float:
    """A SUMO angle (deg, clockwise from north) as our yaw (rad, CCW from +x), wrapped to [-pi, pi)."""
    return float(wrap_angle(np.radians(90.0 - angle_deg)))


def pose_from_sumo(front_x: float, front_y: float, angle_deg: float, length: float) -> tuple[float, float, float]:
    """Box-centre (x, y) in m and yaw (rad, CCW from +x) of a vehicle ``length`` m long from SUMO's front-bumper
    position and compass angle."""
    yaw = yaw_from_sumo(angle_deg)
    x, y = offset_along(front_x, front_y, yaw, -length / 2)
    return x, y, yaw
