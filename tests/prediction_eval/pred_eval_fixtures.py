"""Synthetic Samples and hand-made lane graphs for the prediction-evaluation tests (no dataset needed)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import shapely

from riskplan.data.build import BuildJob, DatasetConfig, JobOutput
from riskplan.data.build import write_cache as build_cache
from riskplan.data.sample import Sample
from riskplan.maps.lane_graph import Lane, LaneGraph

DT = 0.5
STEPS = 12


def straight_history(speed: float, steps: int = 5, dt: float = DT) -> np.ndarray:
    """History ``[steps, 6]`` of a vehicle driving along +x at constant ``speed``, ending at the origin."""
    t = dt * np.arange(-(steps - 1), 1)
    h = np.zeros((steps, 6))
    h[:, 0] = speed * t
    h[:, 3] = speed
    return h


def make_sample(
    future_xy: np.ndarray,
    history: np.ndarray | None = None,
    paths: np.ndarray | None = None,
    origin: tuple[float, float, float] = (0.0, 0.0, 0.0),
    map_id: str = "road",
    future_valid: np.ndarray | None = None,
    name: str = "s",
) -> Sample:
    """A Sample with the given ground truth (target frame), zero neighbours and optional candidate paths."""
    future_xy = np.asarray(future_xy, dtype=float)
    future = np.zeros((len(future_xy), 3))
    future[:, :2] = future_xy
    d = np.diff(np.vstack([[0.0, 0.0], future_xy]), axis=0)
    future[:, 2] = np.arctan2(d[:, 1], d[:, 0])
    paths = np.zeros((0, 2, 3)) if paths is None else np.asarray(paths, dtype=float)
    lengths = np.array([np.linalg.norm(np.diff(p[:, :2], axis=0), axis=1).sum() for p in paths])
    return Sample(
        scene_id=f"scene_{name}",
        agent_id=name,
        t0=0.0,
        source="synthetic",
        map_id=map_id,
        origin=np.asarray(origin, dtype=float),
        history=straight_history(0.0) if history is None else history,
        neighbours=np.zeros((0, 5, 6)),
        neighbour_valid=np.zeros((0, 5), dtype=bool),
        paths=paths,
        path_lengths=lengths,
        future=future,
        future_valid=np.ones(len(future_xy), dtype=bool) if future_valid is None else future_valid,
        gt_path=-1,
    )


def poses(xy: np.ndarray) -> np.ndarray:
    """Poses ``[P, 3]`` along a polyline ``[P, 2]`` with segment headings."""
    xy = np.asarray(xy, dtype=float)
    d = np.diff(xy, axis=0)
    yaw = np.arctan2(d[:, 1], d[:, 0])
    return np.column_stack([xy, np.concatenate([yaw, yaw[-1:]])])


def straight_road(length: float = 200.0, width: float = 4.0) -> LaneGraph:
    """One lane along +x from -50 m: drivable area = the rectangle x in [-50, length-50], |y| <= width/2."""
    lane = Lane("l0", np.array([[-50.0, 0.0], [length - 50.0, 0.0]]), width=width)
    return LaneGraph([lane], name="road")


def l_road(width: float = 4.0) -> LaneGraph:
    """An L-shaped road: along +x from (-20, 0) to (20, 0), then up along +y to (20, 40); non-convex area."""
    a = Lane("east", np.array([[-20.0, 0.0], [20.0, 0.0]]), width=width, successors=["north"])
    b = Lane("north", np.array([[20.0, 0.0], [20.0, 40.0]]), width=width)
    half = width / 2
    area = shapely.union_all([shapely.box(-20, -half, 20 + half, half), shapely.box(20 - half, -half, 20 + half, 40)])
    return LaneGraph([a, b], drivable_area=area, name="l_road")


def write_cache(root: Path, samples: list[Sample], graphs: dict[str, LaneGraph], split: str = "test") -> Path:
    """A dataset cache holding ``samples`` in ``split``, written by the real builder (one job)."""
    job = BuildJob("job0", split, lambda _cfg: JobOutput(samples, graphs, sorted({s.scene_id for s in samples})))
    build_cache(root, "synthetic", DatasetConfig(), seed=0, jobs=[job], progress=False)
    return root
