"""Samples of a prediction ``Scene`` now, for online prediction in the closed loop: every agent's history resampled
on the sample grid once, candidate paths for all targets in one batch, then ``data.windows.build_sample``."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from riskplan.data.sample import Sample
from riskplan.data.windows import FramedNeighbours, SampleConfig, build_sample, frame_neighbours
from riskplan.errors import UserError
from riskplan.maps.lane_graph import wrap_angle
from riskplan.maps.lane_paths import generate_paths_many
from riskplan.prediction.base import AgentTrack, Scene


def _grid_states(tracks: Sequence[AgentTrack], query: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Each agent's states at grid ``query`` times ``[N, H, 6]`` (linear, yaw along the shorter turn, held outside
    its track, like ``AgentTrack.resample``) and which grid times its track covers ``[N, H]``: all agents in one pass
    over their tracks padded to the longest."""
    n = np.array([len(tr.times) for tr in tracks])
    times = np.full((len(tracks), n.max()), np.inf)
    states = np.zeros((len(tracks), n.max(), 6))
    for i, tr in enumerate(tracks):
        times[i, : n[i]] = tr.times
        states[i, : n[i]] = tr.states
    rows = np.arange(len(tracks))[:, None]
    # The row holding each query: the last one at or before it (padding at +inf never is), clipped so that a and
    # b are two real rows (one-row tracks: a = b).
    i = np.clip((times[:, :, None] <= query[None, None, :]).sum(axis=1) - 1, 0, np.maximum(n - 2, 0)[:, None])
    j = np.minimum(i + 1, (n - 1)[:, None])
    t_a, t_b = times[rows, i], times[rows, j]
    w = np.clip((query[None, :] - t_a) / np.maximum(t_b - t_a, 1e-12), 0.0, 1.0)[..., None]
    a, b = states[rows, i], states[rows, j]
    out = a + w * (b - a)
    # Interpolating the unwrapped yaw = interpolating along the wrapped step between the two rows.
    out[..., 2] = wrap_angle(a[..., 2] + w[..., 0] * wrap_angle(b[..., 2] - a[..., 2]))
    first, last = times[:, 0], times[rows[:, 0], n - 1]
    return out, (query[None, :] >= first[:, None] - 1e-6) & (query[None, :] <= last[:, None] + 1e-6)


def samples_from_scene(
    scene: Scene, cfg: SampleConfig, agent_ids: Sequence[str] | None = None, map_id: str = "scene"
) -> dict[str, Sample]:
    """Samples of ``agent_ids`` (default: every agent but the ego) now, for online prediction: histories on the
    grid ending at each target's latest time, every other agent (ego included) a neighbour, no future, no filters.
    A sample may hold zero paths (the caller falls back, e.g. to constant speed). Each agent is resampled once per
    grid, so predicting all N agents costs O(N) interpolations."""
    if scene.lane_graph is None:
        raise UserError("the scene has no lane graph; TRTP needs one to build candidate paths")
    ids = list(scene.others()) if agent_ids is None else list(agent_ids)
    missing = [a for a in ids if a not in scene.agents]
    if missing:
        raise UserError(f"agent(s) {missing} are not in the scene")
    cfg_keep = cfg.model_copy(update={"drop_without_paths": False})
    names = list(scene.agents)
    row = {o: k for k, o in enumerate(names)}
    grids: dict[float, tuple[np.ndarray, np.ndarray]] = {}  # per grid end time: [N, H, 6] states, [N, H] valid
    for aid in ids:
        t_now = float(scene.agents[aid].times[-1])
        if t_now not in grids:
            query = t_now - cfg.dt * np.arange(cfg.history_steps, -1, -1)
            grids[t_now] = _grid_states([scene.agents[o] for o in names], query)
    now = np.array([grids[float(scene.agents[a].times[-1])][0][row[a], -1] for a in ids]).reshape(-1, 6)
    path_sets = generate_paths_many(scene.lane_graph, now[:, :3], now[:, 3].tolist(), cfg.paths)
    framed: dict[str, FramedNeighbours] = {}
    for t_now, (states, valid) in grids.items():  # every agent but the target is a candidate neighbour
        targets = [a for a in ids if float(scene.agents[a].times[-1]) == t_now]
        rows = np.array([row[a] for a in targets])
        framed.update(zip(targets, frame_neighbours(states[rows, -1, :3], states, valid, cfg, exclude=rows)))
    out = {}
    for aid, path_set in zip(ids, path_sets):
        states, valid = grids[float(scene.agents[aid].times[-1])]
        sample = build_sample(
            scene.lane_graph, map_id, map_id, aid, scene.t, "scene", states[row[aid]], states, valid, None, None,
            cfg_keep, neighbour_ids=names, apply_filters=False, path_set=path_set, neighbours=framed[aid],
        )
        assert sample is not None  # no filters and paths not required
        out[aid] = sample
    return out


def sample_from_scene(scene: Scene, agent_id: str, cfg: SampleConfig, map_id: str = "scene") -> Sample:
    """The sample of one agent now (see ``samples_from_scene``, which is cheaper for many agents)."""
    return samples_from_scene(scene, cfg, [agent_id], map_id)[agent_id]
