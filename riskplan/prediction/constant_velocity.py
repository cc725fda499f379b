"""Constant-velocity prediction: one mode per agent, straight along its current heading at its current speed.

The one rollout every caller uses (the ``csp`` predictor, TRTP's fallback, the route oracle's timing,
the safety layer). Callers differ only in the instants they ask for, an explicit choice (``StepTimes``):

- ``multiples``: ``dt * [1, 2, ..., steps]`` (the closed loop).
- ``devkit``: ``np.arange(h, steps * dt + h, h)[:steps]`` with ``h = 1 / round(1 / dt)``, the nuScenes devkit's
  grid in ``physics._constant_velocity_heading_from_kinematics`` (the prediction evaluation; it needs an integer
  rate in Hz). At dt = 0.5 s both grids are the same numbers.
"""

from __future__ import annotations

from typing import Literal

import numpy as np

from riskplan.prediction.base import AgentPrediction, Scene

StepTimes = Literal["multiples", "devkit"]


def step_times(dt: float, steps: int, grid: StepTimes = "multiples") -> np.ndarray:
    """The ``steps`` future instants ``[steps]`` (s from now) ``dt`` apart on ``grid`` (see the module docstring)."""
    if grid == "multiples":
        return dt * np.arange(1, steps + 1)
    rate = 1.0 / dt
    if abs(rate - round(rate)) > 1e-9:
        raise ValueError(f"the devkit's kinematic models need an integer rate in Hz, got dt={dt}")
    h = 1.0 / int(round(rate))
    times = np.arange(h, steps * dt + h, h)
    if len(times) < steps:
        raise ValueError(f"the devkit's grid has {len(times)} steps, {steps} needed")
    return times[:steps]


def constant_velocity_poses_at(state: np.ndarray, t: np.ndarray) -> np.ndarray:
    """World poses ``[..., S, 3]`` (m, m, rad) at times ``t [S]`` (s from now) driving straight on from
    ``state [..., >=4]`` (x, y, yaw, v, ...; one state or a stack of them)."""
    x, y, yaw, v = (np.asarray(state, dtype=float)[..., i, None] for i in range(4))
    along_x, along_y = x + v * np.cos(yaw) * t, y + v * np.sin(yaw) * t
    return np.stack([along_x, along_y, np.broadcast_to(yaw, along_x.shape)], axis=-1)


def constant_velocity_poses(state: np.ndarray, dt: float, steps: int, grid: StepTimes = "multiples") -> np.ndarray:
    """``constant_velocity_poses_at`` on the ``steps`` instants of ``step_times(dt, steps, grid)``:
    ``[..., steps, 3]``."""
    return constant_velocity_poses_at(state, step_times(dt, steps, grid))


class ConstantVelocityPredictor:
    """Each agent keeps its speed and heading: ``horizon`` seconds at ``dt`` steps on the ``grid`` instants; an
    agent with a prepared Sample is rolled out over that Sample's future steps. Missing (NaN) state entries read as
    0, as the devkit reads them (recorded histories have gaps; simulated ones have none)."""

    def __init__(self, horizon: float = 6.0, dt: float = 0.5, grid: StepTimes = "multiples", name: str = "csp"):
        self.name = name
        self.horizon = horizon
        self.dt = dt
        self.grid = grid

    def predict(self, scene: Scene) -> dict[str, AgentPrediction]:
        tracks = scene.others()
        if not tracks:
            return {}
        states = np.stack([track.current for track in tracks.values()])
        states = np.where(np.isnan(states), 0.0, states)
        steps = int(round(self.horizon / self.dt))
        if not scene.samples:  # every agent at once: [A, steps, 3]
            poses = constant_velocity_poses(states, self.dt, steps, self.grid)
        else:
            poses = [constant_velocity_poses(state, self.dt, scene.future_steps(agent_id, steps), self.grid)
                     for agent_id, state in zip(tracks, states)]
        return {agent_id: AgentPrediction(agent_id, poses[i][None], np.ones(1), self.dt)
                for i, agent_id in enumerate(tracks)}
