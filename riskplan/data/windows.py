"""The TRTP sample builder: turns an agent's history (+ future) on a lane graph into a ``Sample`` in its frame.

``build_sample`` is the core every data source calls (SUMO/ScenarioNet recordings via ``samples_from_recording``,
the nuScenes devkit adapter with histories from its PredictHelper, the closed loop's predictor via
``prediction.trtp.scene_samples``).
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from typing import NamedTuple

import numpy as np
from pydantic import Field, model_validator

from riskplan.config import StrictModel
from riskplan.data.recording import Recording
from riskplan.data.sample import Sample
from riskplan.geometry import world_to_frame
from riskplan.errors import UserError
from riskplan.maps.lane_graph import LaneGraph
from riskplan.maps.lane_paths import PathConfig, PathSet, generate_paths, path_containing


class SampleConfig(StrictModel):
    """Window layout (nuScenes protocol by default), neighbour selection, target filters and path generation."""

    dt: float = Field(0.5, gt=0, description="sample grid step (s): 2 Hz")
    history_steps: int = Field(4, ge=0, description="past states before the current one (history rows = this + 1)")
    future_steps: int = Field(12, ge=1, description="future poses after now")
    neighbour_radius: float = Field(30.0, gt=0, description="neighbours within this distance (m) of the target now")
    max_neighbours: int = Field(16, ge=0, description="closest neighbours kept")
    target_kinds: list[str] = Field(default_factory=lambda: ["vehicle"], description="track kinds used as targets")
    min_speed: float = Field(0.0, ge=0, description="skip targets slower than this now (m/s)")
    min_moved: float = Field(1.0, ge=0, description="skip targets whose valid positions span less than this (m)")
    min_future_steps: int = Field(1, ge=0, description="skip windows with fewer valid future poses")
    stride: float = Field(1.0, gt=0, description="window spacing (s) in recordings; a multiple of dt")
    drop_without_paths: bool = Field(True, description="skip targets with no candidate path (off the lane graph)")
    paths: PathConfig = Field(default_factory=PathConfig)

    @model_validator(mode="after")
    def _consistent(self) -> "SampleConfig":
        ratio = self.stride / self.dt
        if abs(ratio - round(ratio)) > 1e-6:
            raise ValueError(f"stride {self.stride} must be a multiple of dt {self.dt}")
        if abs(self.paths.horizon - self.horizon) > 1e-6:
            raise ValueError(f"paths.horizon {self.paths.horizon} must equal dt * future_steps = {self.horizon}")
        return self

    @property
    def horizon(self) -> float:
        return self.dt * self.future_steps


def _to_frame(states: np.ndarray, origin: np.ndarray) -> np.ndarray:
    """State rows (x, y, yaw, v, a, yaw_rate) in the frame at ``origin``: pose columns transformed, rest kept."""
    out = np.array(states, dtype=float, copy=True)
    out[..., :3] = world_to_frame(out[..., :3], origin)
    return out


def _neighbour_arrays(
    histories: Sequence[np.ndarray] | np.ndarray, valid: Sequence[np.ndarray] | np.ndarray, H: int
) -> tuple[np.ndarray, np.ndarray]:
    """Neighbour histories and masks as ``[N, H, 6]`` float and ``[N, H]`` bool arrays (N may be 0)."""
    if len(histories) == 0:
        return np.zeros((0, H, 6)), np.zeros((0, H), dtype=bool)
    return np.asarray(histories, dtype=float).reshape(-1, H, 6), np.asarray(valid, dtype=bool).reshape(-1, H)


class FramedNeighbours(NamedTuple):
    """One target's chosen neighbours, closest first: histories ``[K, H, 6]`` in the target's frame (zeros where
    unobserved), masks ``[K, H]``, distances ``[K]`` (m, from their latest observed position) and row indices ``[K]``
    into the candidate arrays."""

    states: np.ndarray
    valid: np.ndarray
    distances: np.ndarray
    rows: np.ndarray


def frame_neighbours(
    origins: np.ndarray, histories: np.ndarray, valid: np.ndarray, cfg: SampleConfig, exclude: np.ndarray | None = None
) -> list[FramedNeighbours]:
    """For each target at world pose ``origins [A, 3]``: the closest ``cfg.max_neighbours`` candidates (histories
    ``[N, H, 6]`` with masks ``[N, H]``) within ``cfg.neighbour_radius`` of it, ties by row, in its frame. All
    targets in one pass; ``exclude [A]``: a candidate row each target must skip (itself), or -1."""
    A, (N, H) = len(origins), valid.shape
    if N == 0:
        return [FramedNeighbours(np.zeros((0, H, 6)), np.zeros((0, H), bool), np.zeros(0), np.zeros(0, int))] * A
    seen = valid.any(axis=1)
    last = H - 1 - np.argmax(valid[:, ::-1], axis=1)
    xy = histories[np.arange(N), last, :2]
    d = np.hypot(xy[None, :, 0] - origins[:, None, 0], xy[None, :, 1] - origins[:, None, 1])  # [A, N]
    ok = seen[None, :] & (d <= cfg.neighbour_radius)
    if exclude is not None:
        ok[np.arange(A)[exclude >= 0], exclude[exclude >= 0]] = False
    K = min(cfg.max_neighbours, N)
    picks = np.argsort(np.where(ok, d, np.inf), axis=1, kind="stable")[:, :K]  # stable: ties keep row order
    counts = np.minimum(ok.sum(axis=1), K)
    observed = valid[picks][..., None]  # [A, K, H, 1]; unobserved rows may hold anything (NaN): zero them
    states = np.where(observed, histories[picks], 0.0)
    states[..., :3] = world_to_frame(states[..., :3], origins[:, None, None, :])
    states = np.where(observed, states, 0.0)
    dists = np.take_along_axis(d, picks, axis=1)
    return [FramedNeighbours(states[a, :k], valid[picks[a, :k]], dists[a, :k], picks[a, :k])
            for a, k in enumerate(counts.tolist())]


def build_sample(
    lane_graph: LaneGraph,
    map_id: str,
    scene_id: str,
    agent_id: str,
    t0: float,
    source: str,
    target_history_world: np.ndarray,
    neighbour_histories_world: Sequence[np.ndarray] | np.ndarray,
    neighbour_valid: Sequence[np.ndarray] | np.ndarray,
    future_world: np.ndarray | None,
    future_valid: np.ndarray | None,
    cfg: SampleConfig,
    neighbour_ids: Sequence[str] | None = None,
    apply_filters: bool = True,
    path_set: PathSet | None = None,
    neighbours: FramedNeighbours | None = None,
) -> Sample | None:
    """One sample of ``agent_id`` at ``t0`` from world-frame arrays on the sample grid.

    ``target_history_world [H, 6]`` oldest first (last row = now), neighbours ``[H, 6]`` each with a valid mask
    ``[H]``, ``future_world [F, 3]`` (or None: unknown, exempt from ``min_future_steps``) with ``future_valid
    [F]``. Returns None when the target fails the filters (``apply_filters``), or has no candidate path and
    ``cfg.drop_without_paths`` is set. ``gt_path`` is -1 when the final future pose is invalid or lies in no path's
    end piece. ``path_set``: the target's candidate paths when already generated (``generate_paths_many``);
    ``neighbours``: its neighbours already chosen and framed (``frame_neighbours``, rows into the given arrays)."""
    H, F = cfg.history_steps + 1, cfg.future_steps
    hist = np.asarray(target_history_world, dtype=float)
    if hist.shape != (H, 6):
        raise ValueError(f"target history must be [{H}, 6], got {hist.shape}")
    if future_world is None:
        fut_w, fut_valid = np.zeros((F, 3)), np.zeros(F, dtype=bool)
    else:
        fut_w = np.asarray(future_world, dtype=float)[:, :3]
        fut_valid = np.ones(F, dtype=bool) if future_valid is None else np.asarray(future_valid, dtype=bool)
        if fut_w.shape != (F, 3) or fut_valid.shape != (F,):
            raise ValueError(f"future must be [{F}, 3] with a [{F}] mask, got {fut_w.shape} / {fut_valid.shape}")
    origin = hist[-1, :3].copy()
    speed = float(hist[-1, 3])
    if apply_filters:
        if speed < cfg.min_speed or (future_world is not None and int(fut_valid.sum()) < cfg.min_future_steps):
            return None
        xy = np.concatenate([hist[:, :2], fut_w[fut_valid, :2]])
        if np.ptp(xy, axis=0).max(initial=0.0) < cfg.min_moved:
            return None
    if path_set is None:
        path_set = generate_paths(lane_graph, origin, speed, cfg.paths)
    if len(path_set) == 0 and cfg.drop_without_paths:
        return None
    gt = path_containing(lane_graph, path_set, fut_w[-1], cfg.paths) if fut_valid[-1] else -1
    if neighbours is None:
        nb_world, nb_valid_all = _neighbour_arrays(neighbour_histories_world, neighbour_valid, H)
        (neighbours,) = frame_neighbours(origin[None], nb_world, nb_valid_all, cfg)
    future = np.zeros((F, 3))
    if fut_valid.any():
        future[fut_valid] = world_to_frame(fut_w[fut_valid], origin)
    meta = {"neighbour_distances": neighbours.distances}
    if neighbour_ids is not None:
        meta["neighbour_ids"] = [str(neighbour_ids[i]) for i in neighbours.rows.tolist()]
    return Sample(
        scene_id=scene_id,
        agent_id=str(agent_id),
        t0=float(t0),
        source=source,
        map_id=map_id,
        origin=origin,
        history=_to_frame(hist, origin),
        neighbours=neighbours.states,
        neighbour_valid=neighbours.valid,
        paths=path_set.poses,
        path_lengths=path_set.lengths,
        future=future,
        future_valid=fut_valid,
        gt_path=int(gt),
        meta=meta,
    )


def _grid_ratio(recording: Recording, cfg: SampleConfig) -> int:
    """Recording steps per sample-grid step; the grid must be a whole multiple of the recording's dt."""
    ratio = cfg.dt / recording.dt
    if recording.dt <= 0 or abs(ratio - round(ratio)) > 1e-6 or round(ratio) < 1:
        raise UserError(
            f"recording {recording.scene_id!r}: dt {recording.dt} s does not divide the sample step {cfg.dt} s; "
            "resample the recording or change the sample dt"
        )
    return int(round(ratio))


def samples_from_recording(recording: Recording, cfg: SampleConfig, map_id: str | None = None) -> Iterator[Sample]:
    """Every window of every target track (kind in ``cfg.target_kinds``) with a full valid history, windows every
    ``cfg.stride`` seconds on the sample grid (times that are multiples of ``cfg.dt`` from the recording's start);
    every other track seen during the history (any kind) is a candidate neighbour."""
    r = _grid_ratio(recording, cfg)
    stride = int(round(cfg.stride / recording.dt))
    H, F = cfg.history_steps + 1, cfg.future_steps
    T = recording.num_steps
    kinds = {k.lower() for k in cfg.target_kinds}
    ids = list(recording.tracks)
    states, valid = {}, {}
    for aid, tr in recording.tracks.items():  # pad every track to the recording's length
        n = len(tr.valid)
        states[aid] = np.zeros((T, 6))
        states[aid][:n] = tr.states[:n]
        valid[aid] = np.zeros(T, dtype=bool)
        valid[aid][:n] = np.asarray(tr.valid, dtype=bool)
    map_key = map_id or recording.lane_graph.name
    for i in range((H - 1) * r, T, stride):
        hist_idx = i - r * np.arange(H - 1, -1, -1)
        fut_idx = i + r * np.arange(1, F + 1)
        fut_in = fut_idx < T
        fut_clip = np.minimum(fut_idx, T - 1)
        present = [o for o in ids if valid[o][hist_idx].any()]
        window = {o: (states[o][hist_idx], valid[o][hist_idx]) for o in present}
        for aid in present:
            if recording.tracks[aid].kind.lower() not in kinds or not window[aid][1].all():
                continue
            others = [o for o in present if o != aid]
            sample = build_sample(
                recording.lane_graph, map_key, recording.scene_id, aid, i * recording.dt, recording.source,
                window[aid][0],
                [window[o][0] for o in others],
                [window[o][1] for o in others],
                states[aid][fut_clip, :3],
                valid[aid][fut_clip] & fut_in,
                cfg,
                neighbour_ids=others,
            )
            if sample is not None:
                yield sample
