"""Training-time augmentation: targets that start beside their lane and return to it; noisy histories.

In SUMO every vehicle drives on its lane's centreline, so a network trained on it never sees a target offset from
the lane its candidate paths start on, and on real maps (where cars stand 1-3 m beside the mapped centreline) it
keeps that offset for the whole horizon until the road narrows or bends (eval-prediction's off-road breakdown).
This shifts the target sideways by ``delta`` at the current instant and lets its true future return to the original
(centreline) trajectory like a lane change of random duration, so the network learns to close the offset.

In the target's frame (x ahead, y left) the target stays at the origin with its history unchanged; the scene (paths,
neighbours) moves by ``-delta`` in y, and the future's lateral offset from the original truth is
``delta * (w(t) - 1)`` with ``w`` falling from 1 to 0 as a smoothstep over ``closing_s``: at the end of the
closing time the future is the original truth again, in the world.

Histories (``HistoryNoiseConfig``): SUMO reports exact states, real tracks do not. Measured on the one real Waymo
scene in ScenarioNet format (not an evaluation set here), the reported acceleration differs from the one the reported
speeds imply by 0.59 / 1.83 m/s^2 (p50 / p90 over moving cars) against SUMO's 0.24 / 0.96, and yaw jitters where
SUMO's is exactly constant. Gaussian noise on the history's states (target and neighbours; the target's current pose
is the frame's origin and stays) lets the network learn not to trust features that are clean only in SUMO.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence

import numpy as np
from pydantic import Field, model_validator

from riskplan.config import StrictModel
from riskplan.data.sample import Sample


class StartOffsetConfig(StrictModel):
    """Which share of training samples start beside their lane, how far, and how fast they return to it."""

    probability: float = Field(0.0, ge=0, le=1)  # 0: off (the shipped configs say what they use)
    max_offset_m: float = Field(2.5, gt=0)  # |delta| uniform in [0, max], side uniform
    closing_s: tuple[float, float] = (3.0, 8.0)  # return duration uniform in this range (lane-change durations)

    @model_validator(mode="after")
    def _closing_range(self) -> "StartOffsetConfig":
        low, high = self.closing_s
        if not 0 < low <= high:
            raise ValueError(f"closing_s must be [low, high] seconds with 0 < low <= high, got {list(self.closing_s)}")
        return self


def remaining_offset(t: np.ndarray, closing_s: float) -> np.ndarray:
    """``w(t)``: the share of the start offset still left at times ``t`` (s): 1 at 0, smoothstep down to 0 at
    ``closing_s`` and after."""
    u = np.clip(np.asarray(t, dtype=float) / closing_s, 0.0, 1.0)
    return 1.0 - u * u * (3.0 - 2.0 * u)


def offset_start(sample: Sample, delta: float, closing_s: float, dt: float) -> Sample:
    """``sample`` with its target ``delta`` m to the left (negative: right) of where it was, returning to the
    original future over ``closing_s`` s; the future's steps are ``dt`` s apart, the first one ``dt`` after now."""
    paths = sample.paths.copy()
    paths[..., 1] -= delta
    neighbours = sample.neighbours.copy()
    neighbours[..., 1] -= delta
    t = dt * np.arange(1, sample.future.shape[0] + 1)
    future = sample.future.copy()
    future[:, 1] += delta * (remaining_offset(t, closing_s) - 1.0)
    future[:, 2] += _heading_change(sample.future[:, :2], future[:, :2])
    return dataclasses.replace(sample, paths=paths, neighbours=neighbours, future=future)


def _heading_change(before: np.ndarray, after: np.ndarray, min_step_m: float = 0.1) -> np.ndarray:
    """Per future step, how much the direction of motion turns when the points ``[F, 2]`` move from ``before`` to
    ``after`` (0 where a step is shorter than ``min_step_m``, e.g. standing)."""

    def steps(points: np.ndarray) -> np.ndarray:
        return np.diff(np.vstack([np.zeros((1, 2)), points]), axis=0)

    b, a = steps(before), steps(after)
    turn = np.arctan2(a[:, 1], a[:, 0]) - np.arctan2(b[:, 1], b[:, 0])
    moving = (np.linalg.norm(b, axis=1) > min_step_m) & (np.linalg.norm(a, axis=1) > min_step_m)
    return np.where(moving, (turn + np.pi) % (2 * np.pi) - np.pi, 0.0)


class HistoryNoiseConfig(StrictModel):
    """Which share of training samples get noisy histories, and the noise's standard deviation per state column."""

    probability: float = Field(0.0, ge=0, le=1)  # 0: off (the shipped configs say what they use)
    position_m: float = Field(0.05, ge=0)
    yaw_rad: float = Field(0.005, ge=0)
    speed_mps: float = Field(0.2, ge=0)
    acceleration_mps2: float = Field(0.7, ge=0)
    yaw_rate_radps: float = Field(0.015, ge=0)

    def std(self) -> np.ndarray:
        """Standard deviations ``[6]`` in the state column order (x, y, yaw, v, a, yaw_rate)."""
        p = self.position_m
        return np.array([p, p, self.yaw_rad, self.speed_mps, self.acceleration_mps2, self.yaw_rate_radps])


def noisy_history(sample: Sample, std: np.ndarray, rng: np.random.Generator) -> Sample:
    """``sample`` with Gaussian noise of ``std [6]`` on every observed history state of the target and its
    neighbours (speeds kept >= 0); the target's current pose stays the frame's origin (0, 0, 0)."""
    history = sample.history + rng.normal(size=sample.history.shape) * std
    history[-1, :3] = 0.0
    neighbours = sample.neighbours + rng.normal(size=sample.neighbours.shape) * std
    for states in (history, neighbours):
        states[..., 3] = np.maximum(states[..., 3], 0.0)
    neighbours = np.where(sample.neighbour_valid[..., None], neighbours, sample.neighbours)
    return dataclasses.replace(sample, history=history, neighbours=neighbours)


class AugmentedEpoch(Sequence[Sample]):
    """One epoch's training samples, each with probability ``cfg.probability`` offset at random and, with
    probability ``noise.probability``, a noisy history. The draws come from ``rng`` up front, in sample order (so an
    epoch is reproducible from its generator; the noise draws follow the offset draws, so switching noise on leaves
    them as they were); a sample is changed only when it is read, so an epoch holds no more than one batch of
    changed copies at a time."""

    def __init__(
        self, samples: list[Sample], cfg: StartOffsetConfig, dt: float, rng: np.random.Generator,
        noise: HistoryNoiseConfig | None = None,
    ):
        n = len(samples)
        self.samples, self.dt = samples, dt
        self.chosen = rng.random(n) < cfg.probability  # probability 0: none (the generator is the epoch's own)
        self.delta = rng.uniform(-cfg.max_offset_m, cfg.max_offset_m, n)
        self.closing = rng.uniform(*cfg.closing_s, n)
        self.noise_std = None if noise is None or noise.probability == 0 else noise.std()
        if self.noise_std is not None:
            self.noisy = rng.random(n) < noise.probability
            self.noise_seed = rng.integers(0, 2**63 - 1, n)

    def __len__(self) -> int:
        return len(self.samples)

    def __getitem__(self, i: int) -> Sample:
        sample = self.samples[i]
        if self.chosen[i]:
            sample = offset_start(sample, self.delta[i], self.closing[i], self.dt)
        if self.noise_std is not None and self.noisy[i]:
            sample = noisy_history(sample, self.noise_std, np.random.default_rng(self.noise_seed[i]))
        return sample
