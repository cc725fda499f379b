"""Constant-speed prediction (CSP): one mode per agent, straight along its current heading at its current speed."""

from __future__ import annotations

import numpy as np

from riskplan.prediction.base import AgentPrediction, Scene


class ConstantSpeedPredictor:
    """The paper's ablation baseline: each vehicle keeps its speed and heading for ``horizon`` seconds."""

    name = "csp"

    def __init__(self, horizon: float = 6.0, dt: float = 0.5):
        self.horizon = horizon
        self.dt = dt

    def predict(self, scene: Scene) -> dict[str, AgentPrediction]:
        steps = int(round(self.horizon / self.dt))
        t = self.dt * np.arange(1, steps + 1)
        out = {}
        for agent_id, track in scene.others().items():
            x, y, yaw, v = track.current[:4]
            traj = np.stack([x + v * np.cos(yaw) * t, y + v * np.sin(yaw) * t, np.full_like(t, yaw)], axis=1)
            out[agent_id] = AgentPrediction(agent_id, traj[None], np.ones(1), self.dt)
        return out
