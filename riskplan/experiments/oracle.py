"""Replay oracle: every vehicle's true future, from a first run of the same traffic seed with the ego taken out.

A diagnostic, not a predictor one could deploy: how fast and how safe the planner is when forecasts are right.
Traffic that reacts to the ego (a car that gives way to it, one that follows it) does something else in the real
run than in the replay, so "right" means "right as long as the ego changes nothing for that car"; in scenarios
whose traffic ignores right of way (``behaviour.p_ignore_right_of_way``) that is most of them.
"""

from __future__ import annotations

import numpy as np

from riskplan.prediction.base import AgentPrediction, Scene
from riskplan.prediction.constant_velocity import constant_velocity_poses
from riskplan.sim.scenario import ScenarioSpec


def record_traffic(spec: ScenarioSpec, seed: int) -> dict[str, np.ndarray]:
    """Run ``spec`` with traffic seed ``seed`` and no ego to its time limit: per vehicle the rows ``[N, 5]`` (t in
    s from the episode start, box centre x, y in m, yaw in rad, speed in m/s) of every step it was in the network."""
    from riskplan.sim.sumo_sim import SumoSimulation

    rows: dict[str, list[list[float]]] = {}
    with SumoSimulation(spec, seed) as sim:
        sim.remove_ego()
        stand = np.zeros(2)
        while sim.t < spec.time_limit - 1e-9:
            for box in sim.vehicles():
                rows.setdefault(box.id, []).append([sim.t, box.x, box.y, box.yaw, box.v])
            sim.step(stand)
    return {vid: np.array(r) for vid, r in rows.items()}


def replayed_poses(track: np.ndarray, times: np.ndarray) -> np.ndarray:
    """Poses ``[S, 3]`` of a recorded ``track [N, 5]`` at episode times ``times [S]``: linear in x, y and the
    unwrapped yaw, the last recorded pose held after the track ends (the car left the network there)."""
    t = track[:, 0]
    yaw = np.unwrap(track[:, 3])
    return np.stack([np.interp(times, t, track[:, 1]), np.interp(times, t, track[:, 2]), np.interp(times, t, yaw)],
                    axis=-1)  # fmt: skip


def along_track_at_constant_speed(track: np.ndarray, t: float, speed: float, offsets: np.ndarray) -> np.ndarray:
    """Poses ``[S, 3]`` at ``offsets [S]`` s after episode time ``t``, driving the recorded ``track [N, 5]``'s
    own path from where it is at ``t`` at constant ``speed`` (m/s): the true route with constant-speed timing
    (held at the track's end)."""
    later = track[track[:, 0] > t + 1e-9, 0]
    knots = np.concatenate([[t], later])  # episode times from now on
    xy = replayed_poses(track, knots)[:, :2]
    arc = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(xy, axis=0).T))])
    return replayed_poses(track, np.interp(speed * offsets, arc, knots))


class ReplayOracle:
    """One mode per vehicle, probability 1: where the ego-less run of the same seed put it ``dt .. horizon`` s
    ahead (``timing="true"``), or along that same path at the car's current speed (``"constant_speed"``: the true
    route, not its timing); a vehicle that run never had (none in a deterministic simulation) gets constant speed.
    ``begin_episode(spec, seed)`` records the run; the closed loop calls it before every episode."""

    def __init__(self, horizon: float = 6.0, dt: float = 0.1, timing: str = "true"):
        self.name = "oracle" if timing == "true" else "oracle_route"
        self.dt = dt
        self.timing = timing
        self.offsets = dt * np.arange(1, int(round(horizon / dt)) + 1)
        self._tracks: dict[str, np.ndarray] = {}

    def begin_episode(self, spec: ScenarioSpec, seed: int) -> None:
        self._tracks = record_traffic(spec, seed)

    def predict(self, scene: Scene) -> dict[str, AgentPrediction]:
        out = {}
        for agent_id, track in scene.others().items():
            recorded = self._tracks.get(agent_id)
            if recorded is None:
                poses = constant_velocity_poses(track.current, self.dt, len(self.offsets))
            elif self.timing == "constant_speed":
                poses = along_track_at_constant_speed(recorded, scene.t, float(track.current[3]), self.offsets)
            else:
                poses = replayed_poses(recorded, scene.t + self.offsets)
            out[agent_id] = AgentPrediction(agent_id, poses[None], np.ones(1), self.dt, {"source": "replay"})
        return out
