"""Vehicle states of the running libsumo simulation in our conventions (box centres, yaw in rad CCW from +x)."""

from __future__ import annotations

from riskplan.sumo.conventions import pose_from_sumo


def vehicle_size(vehicle_id: str) -> tuple[float, float]:
    """Length and width (m) of a vehicle in the running simulation."""
    import libsumo

    return float(libsumo.vehicle.getLength(vehicle_id)), float(libsumo.vehicle.getWidth(vehicle_id))


def vehicle_state(vehicle_id: str, length: float) -> tuple[float, float, float, float]:
    """``(x, y, yaw, speed)`` of a vehicle ``length`` m long in the running simulation: box centre (m), yaw (rad)
    and speed (m/s); acceleration and yaw rate come from the causal estimator (``riskplan.data.kinematics``)."""
    import libsumo

    front_x, front_y = libsumo.vehicle.getPosition(vehicle_id)
    x, y, yaw = pose_from_sumo(front_x, front_y, libsumo.vehicle.getAngle(vehicle_id), length)
    return x, y, yaw, libsumo.vehicle.getSpeed(vehicle_id)
