"""Vehicle states of the running libsumo simulation in our conventions (box centres, yaw in rad CCW from +x)."""

from __future__ import annotations

from riskplan.sumo.conventions import pose_from_sumo


def vehicle_size(vehicle_id: str) -> tuple[float, float]:
    """Length and width (m) of a vehicle in the running simulation."""
    import libsumo

    return float(libsumo.vehicle.getLength(vehicle_id)), float(libsumo.vehicle.getWidth(vehicle_id))


def vehicle_pose(vehicle_id: str, length: float) -> tuple[float, float, float]:
    """Box centre (x, y) in m and yaw (rad) of a vehicle ``length`` m long in the running simulation."""
    import libsumo

    front_x, front_y = libsumo.vehicle.getPosition(vehicle_id)
    return pose_from_sumo(front_x, front_y, libsumo.vehicle.getAngle(vehicle_id), length)
