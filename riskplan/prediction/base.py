"""The prediction interface every predictor implements: ``predict(scene) -> {agent_id: AgentPrediction}``.

A ``Scene`` is what a predictor may look at: each agent's recent history in the world frame, its box size, and
the lane graph. Predictions are K trajectories of poses with probabilities; K may differ per agent.

The closed loop builds scenes from the simulation; the prediction evaluation builds them from prepared Samples
(``Scene.from_samples``: each target in its own Sample's frame, its neighbours and candidate paths in the Sample),
so both call the same predictors.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Protocol, runtime_checkable

import numpy as np
from numba import njit

from riskplan.data.sample import Sample
from riskplan.maps.lane_graph import LaneGraph

# Columns of an agent history row.
STATE_FIELDS = ("x", "y", "yaw", "v", "a", "yaw_rate")


@dataclass
class AgentTrack:
    """An agent's history: ``states [H, 6]`` rows (x, y, yaw, v, a, yaw_rate) at ``times [H]``, oldest first."""

    agent_id: str
    times: np.ndarray
    states: np.ndarray
    length: float = 4.5
    width: float = 1.8

    @property
    def current(self) -> np.ndarray:
        """The most recent state row."""
        return self.states[-1]

    def resample(self, dt: float, steps: int) -> np.ndarray:
        """History at ``steps + 1`` instants ``t_now - steps*dt, ..., t_now`` (linear; yaw unwrapped; the first
        known state is held before the track began). Returns ``[steps + 1, 6]``, oldest first."""
        t_now = self.times[-1]
        query = t_now - dt * np.arange(steps, -1, -1)
        out = np.empty((steps + 1, self.states.shape[1]))
        for j in range(self.states.shape[1]):
            col = np.unwrap(self.states[:, j]) if j == 2 else self.states[:, j]
            out[:, j] = np.interp(query, self.times, col)
        return out


@dataclass
class Scene:
    """Everything a predictor may use at time ``t``: the agents' tracks, the lane graph and who the ego is, and
    for some agents a prepared ``Sample`` (model inputs in that agent's own frame; its prediction comes back in
    that frame, over the Sample's future steps)."""

    t: float
    agents: dict[str, AgentTrack]
    lane_graph: LaneGraph | None = None
    ego_id: str | None = None
    samples: dict[str, Sample] = field(default_factory=dict)

    @classmethod
    def from_samples(cls, samples: list[Sample], dt: float) -> "Scene":
        """The evaluation's scene: one agent per Sample, keyed by its position in ``samples`` ("0", "1", ...),
        whose track is the Sample's history (target frame, rows ``dt`` s apart, the last one now). No lane graph
        and no ego: the candidate paths and neighbours are in the Samples."""
        agents, by_key = {}, {}
        for i, sample in enumerate(samples):
            key = str(i)
            steps = len(sample.history)
            times = sample.t0 - dt * np.arange(steps - 1, -1, -1)
            agents[key] = AgentTrack(key, times, np.asarray(sample.history[:, :6], dtype=float))
            by_key[key] = sample
        return cls(t=samples[0].t0 if samples else 0.0, agents=agents, samples=by_key)

    def others(self) -> dict[str, AgentTrack]:
        """Tracks of every agent but the ego."""
        return {k: v for k, v in self.agents.items() if k != self.ego_id}

    def future_steps(self, agent_id: str, default: int) -> int:
        """Steps to predict for ``agent_id``: its Sample's future steps, else ``default``."""
        sample = self.samples.get(agent_id)
        return default if sample is None else int(sample.future.shape[0])


@dataclass
class AgentPrediction:
    """K future trajectories ``[K, T, 3]`` (x, y, yaw; the scene's frame: world, or the agent's Sample frame) at
    ``dt`` spacing, starting ``dt`` after now, with probabilities ``[K]`` that sum to 1. Predictions that know no
    headings (the devkit's kinematic models, a submission file) are ``[K, T, 2]``; the closed loop needs the yaw."""

    agent_id: str
    trajectories: np.ndarray
    probabilities: np.ndarray
    dt: float
    meta: dict = field(default_factory=dict)

    def __post_init__(self) -> None:
        self.trajectories = np.asarray(self.trajectories, dtype=float)
        self.probabilities = np.asarray(self.probabilities, dtype=float)
        if self.trajectories.ndim != 3 or self.trajectories.shape[-1] not in (2, 3):
            raise ValueError(f"trajectories must be [K, T, 3] or [K, T, 2], got {self.trajectories.shape}")
        if self.probabilities.shape != (self.trajectories.shape[0],):
            raise ValueError("one probability per trajectory is required")

    @property
    def num_modes(self) -> int:
        return self.trajectories.shape[0]

    def ranked(self) -> "AgentPrediction":
        """The same prediction with modes sorted by decreasing probability."""
        order = self._rank_order()
        return AgentPrediction(self.agent_id, self.trajectories[order], self.probabilities[order], self.dt, self.meta)

    def _rank_order(self) -> np.ndarray:
        """Mode indices by decreasing probability (ties in mode order)."""
        return np.argsort(-self.probabilities, kind="stable")

    def pruned(self, coverage: float = 0.95, max_modes: int | None = None) -> "AgentPrediction":
        """The likeliest modes covering ``coverage`` of the probability (at most ``max_modes``), renormalised."""
        order = self._rank_order()
        ranked = self.probabilities[order]
        k = int(np.searchsorted(np.cumsum(ranked), coverage - 1e-12) + 1)
        k = min(k, len(order) if max_modes is None else max_modes, len(order))
        p = ranked[:k]
        return AgentPrediction(self.agent_id, self.trajectories[order[:k]], p / p.sum(), self.dt, self.meta)

    def at_times(self, times: np.ndarray) -> np.ndarray:
        """Poses ``[K, len(times), 3]`` (m, m, rad) at future ``times [S]`` (seconds from now), linearly
        interpolated (yaw unwrapped); time 0 is extrapolated back from the first two steps and times past the horizon
        hold the last pose. Compiled, all modes and columns in one pass (the planner calls this for every agent at
        every step)."""
        if self.trajectories.shape[-1] != 3:
            raise ValueError("poses at given times need the yaw column: trajectories [K, T, 3]")
        return _poses_at(np.ascontiguousarray(self.trajectories), float(self.dt), np.asarray(times, dtype=float))


@njit(cache=True, error_model="numpy")
def _poses_at(trajectories: np.ndarray, dt: float, times: np.ndarray) -> np.ndarray:
    """``AgentPrediction.at_times`` of ``trajectories [K, T, 3]`` at ``dt`` spacing: ``[K, S, 3]``. The arithmetic of
    ``np.unwrap`` (period 2 pi) and of linear interpolation between knots at 0, dt, ..., T dt."""
    K, T, _ = trajectories.shape
    out = np.empty((K, len(times), 3))
    knots = np.empty((T + 1, 3))
    for k in range(K):
        knots[1:] = trajectories[k]
        correction = 0.0
        for j in range(1, T):  # unwrap the yaw: jumps beyond pi are taken the short way round
            jump = trajectories[k, j, 2] - trajectories[k, j - 1, 2]
            short = (jump + np.pi) % (2 * np.pi) - np.pi  # float %: np.mod's remainder
            if short == -np.pi and jump > 0:
                short = np.pi
            fix = 0.0 if abs(jump) < np.pi else short - jump
            correction = fix if j == 1 else correction + fix
            knots[j + 1, 2] = trajectories[k, j, 2] + correction
        for c in range(3):
            knots[0, c] = knots[1, c] - (knots[2, c] - knots[1, c]) if T >= 2 else knots[1, c]
        for s in range(len(times)):
            t = min(max(times[s] / dt, 0.0), float(T))  # in steps, held outside [0, T]
            i = min(int(t), T - 1)
            w = t - i
            for c in range(3):
                out[k, s, c] = knots[i, c] + w * (knots[min(i + 1, T), c] - knots[i, c])
    return out


@njit(cache=True, error_model="numpy")
def _derivative(positions: np.ndarray, k: int, c: int, times: np.ndarray, s: int, uniform: bool) -> float:
    """``np.gradient(positions[k, :, c], times)[s]`` (``uniform``: the spacing of ``times`` is exactly the same
    everywhere: the central difference inside)."""
    last = len(times) - 1
    if s == 0:
        return (positions[k, 1, c] - positions[k, 0, c]) / (times[1] - times[0])
    if s == last:
        return (positions[k, last, c] - positions[k, last - 1, c]) / (times[last] - times[last - 1])
    if uniform:
        return (positions[k, s + 1, c] - positions[k, s - 1, c]) / (2.0 * (times[1] - times[0]))
    dx1, dx2 = times[s] - times[s - 1], times[s + 1] - times[s]
    return (-dx2 / (dx1 * (dx1 + dx2)) * positions[k, s - 1, c] + (dx2 - dx1) / (dx1 * dx2) * positions[k, s, c]
            + dx1 / (dx2 * (dx1 + dx2)) * positions[k, s + 1, c])


@njit(cache=True, error_model="numpy")
def path_speeds(positions: np.ndarray, times: np.ndarray) -> np.ndarray:
    """Speeds ``[K, S]`` (m/s) along ``positions [K, S, >=2]`` (x, y in m) at ``times [S]`` (s): the norm of
    ``np.gradient`` over ``times`` (second-order central differences inside, one-sided at the ends), zero for
    ``S < 2``."""
    K, S = positions.shape[0], len(times)
    out = np.zeros((K, S))
    if S < 2:
        return out
    uniform = True
    for s in range(1, S - 1):
        uniform = uniform and times[s + 1] - times[s] == times[1] - times[0]
    for k in range(K):
        for s in range(S):
            gx, gy = _derivative(positions, k, 0, times, s, uniform), _derivative(positions, k, 1, times, s, uniform)
            out[k, s] = math.sqrt(gx * gx + gy * gy)
    return out


@runtime_checkable
class Predictor(Protocol):
    """Anything with ``predict(scene)``; ``name`` is its registry name (``experiments.predictors.PREDICTORS``, which
    also holds its table label), recorded with closed-loop results."""

    name: str

    def predict(self, scene: Scene) -> dict[str, AgentPrediction]: ...
