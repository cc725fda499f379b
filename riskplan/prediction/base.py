"""The prediction interface every predictor implements: ``predict(scene) -> {agent_id: AgentPrediction}``.

A ``Scene`` is what a predictor may look at: each agent's recent history in the world frame, its box size, and
the lane graph. Predictions are K trajectories of poses with probabilities; K may differ per agent.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Protocol, runtime_checkable

import numpy as np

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
    """Everything a predictor may use at time ``t``: the agents' tracks, the lane graph and who the ego is."""

    t: float
    agents: dict[str, AgentTrack]
    lane_graph: LaneGraph | None = None
    ego_id: str | None = None

    def others(self) -> dict[str, AgentTrack]:
        """Tracks of every agent but the ego."""
        return {k: v for k, v in self.agents.items() if k != self.ego_id}


@dataclass
class AgentPrediction:
    """K future trajectories ``[K, T, 3]`` (x, y, yaw; world frame) at ``dt`` spacing, starting ``dt`` after now,
    with probabilities ``[K]`` that sum to 1."""

    agent_id: str
    trajectories: np.ndarray
    probabilities: np.ndarray
    dt: float
    meta: dict = field(default_factory=dict)

    def __post_init__(self) -> None:
        self.trajectories = np.asarray(self.trajectories, dtype=float)
        self.probabilities = np.asarray(self.probabilities, dtype=float)
        if self.trajectories.ndim != 3 or self.trajectories.shape[-1] != 3:
            raise ValueError(f"trajectories must be [K, T, 3], got {self.trajectories.shape}")
        if self.probabilities.shape != (self.trajectories.shape[0],):
            raise ValueError("one probability per trajectory is required")

    @property
    def num_modes(self) -> int:
        return self.trajectories.shape[0]

    def ranked(self) -> "AgentPrediction":
        """The same prediction with modes sorted by decreasing probability."""
        order = np.argsort(-self.probabilities, kind="stable")
        return AgentPrediction(self.agent_id, self.trajectories[order], self.probabilities[order], self.dt, self.meta)

    def pruned(self, coverage: float = 0.95, max_modes: int | None = None) -> "AgentPrediction":
        """The likeliest modes covering ``coverage`` of the probability (at most ``max_modes``), renormalised."""
        r = self.ranked()
        k = int(np.searchsorted(np.cumsum(r.probabilities), coverage - 1e-12) + 1)
        k = min(k, r.num_modes if max_modes is None else max_modes, r.num_modes)
        p = r.probabilities[:k]
        return AgentPrediction(self.agent_id, r.trajectories[:k], p / p.sum(), self.dt, self.meta)

    def at_times(self, times: np.ndarray) -> np.ndarray:
        """Poses ``[K, len(times), 3]`` at future ``times`` (seconds from now), linearly interpolated (yaw
        unwrapped); time 0 is extrapolated back from the first two steps and times past the horizon hold the last
        pose. All modes and columns in one pass (the planner calls this for every agent at every step)."""
        K, T, _ = self.trajectories.shape
        values = self.trajectories.copy()
        values[..., 2] = np.unwrap(values[..., 2], axis=1)
        first = values[:, 0] - (values[:, 1] - values[:, 0]) if T >= 2 else values[:, 0]
        knots = np.concatenate([first[:, None], values], axis=1)  # [K, T + 1, 3] at 0, dt, ..., T dt
        t = np.clip(np.asarray(times, dtype=float) / self.dt, 0.0, float(T))  # in steps, held outside [0, T]
        i = np.minimum(t.astype(int), T - 1)
        w = (t - i)[None, :, None]
        return knots[:, i] + w * (knots[:, np.minimum(i + 1, T)] - knots[:, i])


@runtime_checkable
class Predictor(Protocol):
    """Anything with ``predict(scene)``; ``name`` labels result tables."""

    name: str

    def predict(self, scene: Scene) -> dict[str, AgentPrediction]: ...
