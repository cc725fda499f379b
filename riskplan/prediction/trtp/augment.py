"""Training-time augmentation: targets that start beside their lane and return to it.

In SUMO every vehicle drives on its lane's centreline, so a network trained on it never sees a target offset from
the lane its candidate paths start on, and on real maps (where cars stand 1-3 m beside the mapped centreline) it
keeps that offset for the whole horizon until the road narrows or bends (issue 13's off-road breakdown). This
shifts the target sideways by ``delta`` at the current instant and lets its true future return to the original
(centreline) trajectory like a lane change of random duration, so the network learns to close the offset.

In the target's frame (x ahead, y left) the target stays at the origin with its history unchanged; the scene (paths,
neighbours) moves by ``-delta`` in y, and the future's lateral offset from the original truth is
``delta * (w(t) - 1)`` with ``w`` falling from 1 to 0 as a smoothstep over ``closing_s``: at the end of the
closing time the future is the original truth again, in the world.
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


class AugmentedEpoch(Sequence[Sample]):
    """One epoch's training samples, each with probability ``cfg.probability`` offset at random. The draws come
    from ``rng`` up front, in sample order (so an epoch is reproducible from its generator); a sample is offset only
    when it is read, so an epoch holds no more than one batch of offset copies at a time."""

    def __init__(self, samples: list[Sample], cfg: StartOffsetConfig, dt: float, rng: np.random.Generator):
        n = len(samples)
        self.samples, self.dt = samples, dt
        self.chosen = rng.random(n) < cfg.probability  # probability 0: none (the generator is the epoch's own)
        self.delta = rng.uniform(-cfg.max_offset_m, cfg.max_offset_m, n)
        self.closing = rng.uniform(*cfg.closing_s, n)

    def __len__(self) -> int:
        return len(self.samples)

    def __getitem__(self, i: int) -> Sample:
        sample = self.samples[i]
        return offset_start(sample, self.delta[i], self.closing[i], self.dt) if self.chosen[i] else sample
