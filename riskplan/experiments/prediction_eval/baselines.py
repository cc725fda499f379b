"""Baseline predictors that need a prepared Sample per agent (the evaluation's scenes, ``Scene.from_samples``):
constant speed along every candidate path (CS-paths) and the nuScenes devkit's physics oracle (which sees the
ground truth and is marked ORACLE in every table). Constant velocity (CV) is ``prediction.constant_velocity``.

Both work in the target's frame (the Sample's frame). The oracle's kinematic rollouts are the devkit's own functions
in ``nuscenes.prediction.models.physics``, fed from the sample's current state instead of nuScenes annotation tokens.
"""

from __future__ import annotations

import numpy as np
from nuscenes.prediction.models import physics

from riskplan.data.sample import Sample
from riskplan.errors import UserError
from riskplan.prediction.base import AgentPrediction, Scene
from riskplan.prediction.constant_velocity import StepTimes, constant_velocity_poses


def prepared_samples(scene: Scene, method: str) -> dict[str, Sample]:
    """The Sample of every agent to predict; a scene without them (the closed loop's) is a UserError."""
    missing = [agent_id for agent_id in scene.others() if agent_id not in scene.samples]
    if missing:
        raise UserError(f"{method} predicts prepared Samples only (riskplan eval-prediction), not live scenes")
    return {agent_id: scene.samples[agent_id] for agent_id in scene.others()}


def kinematics_from_sample(sample: Sample) -> tuple[float, ...]:
    """The devkit's ``KinematicsData`` tuple (x, y, vx, vy, ax, ay, speed, yaw_rate, accel, yaw) from the sample's
    current state (the last history row), with NaNs read as 0 as the devkit does."""
    x, y, yaw, v, a, yaw_rate = (0.0 if np.isnan(c) else float(c) for c in sample.history[-1, :6])
    hx, hy = np.cos(yaw), np.sin(yaw)
    return x, y, v * hx, v * hy, a * hx, a * hy, v, yaw_rate, a, yaw


def _rollout(function, sample: Sample, dt: float) -> np.ndarray:
    """Run one devkit kinematics function for the sample's future horizon; returns ``[T, 2]``."""
    steps = sample.future.shape[0]
    rate = 1.0 / dt
    if abs(rate - round(rate)) > 1e-9:
        raise ValueError(f"the devkit's kinematic models need an integer rate in Hz, got dt={dt}")
    xy = function(kinematics_from_sample(sample), steps * dt, int(round(rate)))
    if len(xy) < steps:
        raise ValueError(f"{function.__name__} produced {len(xy)} steps, {steps} needed")
    return np.asarray(xy[:steps], dtype=float)


class PhysicsOraclePredictor:
    """ORACLE: the devkit's four kinematic models (constant velocity/heading, constant acceleration/heading,
    constant speed/yaw rate, constant acceleration magnitude/yaw rate) and the one closest to the ground truth
    (Frobenius norm over the valid future steps), as the devkit's ``PhysicsOracle`` picks."""

    name = "physics_oracle"
    oracle = True
    MODELS = (
        physics._constant_acceleration_and_heading,
        physics._constant_magnitude_accel_and_yaw_rate,
        physics._constant_speed_and_yaw_rate,
        physics._constant_velocity_heading_from_kinematics,
    )

    def __init__(self, dt: float = 0.5):
        self.dt = dt

    def predict(self, scene: Scene) -> dict[str, AgentPrediction]:
        out = {}
        for agent_id, s in prepared_samples(scene, self.name).items():
            candidates = np.stack([_rollout(f, s, self.dt) for f in self.MODELS])  # [4, T, 2]
            valid = np.asarray(s.future_valid, dtype=bool)
            err = np.linalg.norm((candidates - s.future[None, :, :2])[:, valid].reshape(len(candidates), -1), axis=1)
            out[agent_id] = AgentPrediction(agent_id, candidates[int(np.argmin(err))][None], np.ones(1), self.dt)
        return out


def constant_speed_along(paths_xy: np.ndarray, start: np.ndarray, distances: np.ndarray) -> np.ndarray:
    """Poses ``[Np, T, 3]`` reached by driving ``distances [T]`` (metres, from the projection of ``start`` onto each
    path) along the polylines ``paths_xy [Np, L, 2]``; past either end a path is extended straight."""
    a, b = paths_xy[:, :-1], paths_xy[:, 1:]  # segments [Np, L-1, 2]
    d = b - a
    seg_len = np.linalg.norm(d, axis=-1)
    safe = np.maximum(seg_len, 1e-12)
    s_vertex = np.concatenate([np.zeros((len(paths_xy), 1)), np.cumsum(seg_len, axis=1)], axis=1)  # [Np, L]
    # projection of the start point: the closest point over all segments
    u = np.clip(np.einsum("psk,psk->ps", start - a, d) / safe**2, 0.0, 1.0)
    gap = np.linalg.norm(a + u[..., None] * d - start, axis=-1)
    best = np.argmin(gap, axis=1)
    rows = np.arange(len(paths_xy))
    s = (s_vertex[rows, best] + u[rows, best] * seg_len[rows, best])[:, None] + distances[None, :]  # [Np, T]
    seg = np.clip((s_vertex[:, None, 1:-1] <= s[:, :, None]).sum(axis=-1), 0, d.shape[1] - 1)  # [Np, T]
    a_t, d_t = np.take_along_axis(a, seg[..., None], 1), np.take_along_axis(d, seg[..., None], 1)
    frac = (s - np.take_along_axis(s_vertex, seg, 1)) / np.take_along_axis(safe, seg, 1)
    xy = a_t + d_t * frac[..., None]
    return np.concatenate([xy, np.arctan2(d_t[..., 1], d_t[..., 0])[..., None]], axis=-1)


class ConstantSpeedPathsPredictor:
    """One mode per candidate path: the current speed held along the path, uniform probabilities ("CS-paths").
    A sample without paths gets the constant-velocity mode (on ``grid``), so every sample has a prediction."""

    name = "cs_paths"

    def __init__(self, dt: float = 0.5, grid: StepTimes = "devkit"):
        self.dt = dt
        self.grid = grid

    def predict(self, scene: Scene) -> dict[str, AgentPrediction]:
        out = {}
        for agent_id, s in prepared_samples(scene, self.name).items():
            steps = s.future.shape[0]
            if s.num_paths == 0:
                state = np.where(np.isnan(s.history[-1, :4]), 0.0, s.history[-1, :4])
                cv = constant_velocity_poses(state, self.dt, steps, self.grid)[None]
                out[agent_id] = AgentPrediction(agent_id, cv, np.ones(1), self.dt)
                continue
            speed = max(float(np.nan_to_num(s.history[-1, 3])), 0.0)
            distances = speed * self.dt * np.arange(1, steps + 1)
            start = s.history[-1, :2]
            modes = constant_speed_along(s.paths[:, :, :2].astype(float), start, distances)
            out[agent_id] = AgentPrediction(agent_id, modes, np.full(len(modes), 1.0 / len(modes)), self.dt)
        return out
