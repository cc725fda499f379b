"""Constant-speed prediction (CSP): one mode per agent, straight along its current heading at its current speed."""

from __future__ import annotations

import numpy as np

from riskplan.prediction.base import AgentPrediction, Scene


def constant_speed_poses(state: np.ndarray, dt: float, steps: int) -> np.ndarray:
    """World poses ``[..., steps, 3]`` (m, m, rad) at ``dt, 2 dt, ...`` (s) driving straight on from ``state [..., >=4]``
    (x, y, yaw, v, ...; one state or a stack of them)."""
    return constant_speed_poses_at(state, dt * np.arange(1, steps + 1))


def constant_speed_poses_at(state: np.ndarray, t: np.ndarray) -> np.ndarray:
    """``constant_speed_poses`` at times ``t [S]`` (s from now): ``[..., S, 3]``."""
    x, y, yaw, v = (np.asarray(state, dtype=float)[..., i, None] for i in range(4))
    along_x, along_y = x + v * np.cos(yaw) * t, y + v * np.sin(yaw) * t
    return np.stack([along_x, along_y, np.broadcast_to(yaw, along_x.shape)], axis=-1)


class ConstantSpeedPredictor:
    """The paper's ablation baseline: each vehicle keeps its speed and heading for ``horizon`` seconds."""

    name = "csp"

    def __init__(self, horizon: float = 6.0, dt: float = 0.5):
        self.horizon = horizon
        self.dt = dt

    def predict(self, scene: Scene) -> dict[str, AgentPrediction]:
        tracks = scene.others()
        if not tracks:
            return {}
        poses = constant_speed_poses(np.stack([track.current for track in tracks.values()]), self.dt,
                                     int(round(self.horizon / self.dt)))  # every agent at once: [A, steps, 3]
        return {agent_id: AgentPrediction(agent_id, poses[i][None], np.ones(1), self.dt)
                for i, agent_id in enumerate(tracks)}
