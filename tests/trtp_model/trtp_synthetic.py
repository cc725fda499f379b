"""Synthetic TRTP samples: a target on a straight road with candidate paths (keep lane, change left, turn right)
that it follows at constant speed, so the right answer is known."""

from __future__ import annotations

import numpy as np

from riskplan.data.sample import Sample

DT = 0.5
PATH_POINTS = 20


def path_poses(kind: str, length: float) -> np.ndarray:
    """``[PATH_POINTS, 3]`` poses of a path starting 5 m behind the target: straight, shifted left, or a right arc."""
    s = np.linspace(-5.0, length - 5.0, PATH_POINTS)
    if kind == "keep":
        return np.stack([s, np.zeros_like(s), np.zeros_like(s)], axis=1)
    if kind == "left":
        y = 3.5 / (1.0 + np.exp(-(s - 15.0) / 4.0))
        return np.stack([s, y, np.arctan(np.gradient(y, s))], axis=1)
    radius = 20.0
    phi = np.clip(s, 0, None) / radius
    x = np.where(s < 0, s, radius * np.sin(phi))
    y = np.where(s < 0, 0.0, -radius * (1 - np.cos(phi)))
    return np.stack([x, y, -phi], axis=1)


def follow(path: np.ndarray, distances: np.ndarray) -> np.ndarray:
    """Poses reached after driving ``distances`` along ``path`` from x = 0 (linear interpolation)."""
    seg = np.linalg.norm(np.diff(path[:, :2], axis=0), axis=1)
    s = np.concatenate([[0.0], np.cumsum(seg)])
    s_origin = 5.0  # every path starts 5 m behind the target along its own arc
    q = s_origin + distances
    return np.stack([np.interp(q, s, path[:, j]) for j in range(3)], axis=1)


def make_sample(rng: np.random.Generator, index: int = 0, n_paths: int | None = None, n_neighbours: int | None = None) -> Sample:
    """One synthetic sample: speed 3-15 m/s, 1-3 paths, 0-3 neighbours, the target follows a random path."""
    kinds = ["keep", "left", "right"]
    n_paths = int(rng.integers(1, 4)) if n_paths is None else n_paths
    n_neighbours = int(rng.integers(0, 4)) if n_neighbours is None else n_neighbours
    v = float(rng.uniform(3.0, 15.0))
    t_hist = DT * np.arange(-4, 1)
    history = np.zeros((5, 6))
    history[:, 0] = v * t_hist
    history[:, 3] = v
    paths = np.stack([path_poses(kinds[k], 6.0 * 15.0 + 10.0) for k in range(n_paths)]) if n_paths else np.zeros((0, PATH_POINTS, 3))
    lengths = np.array([np.linalg.norm(np.diff(p[:, :2], axis=0), axis=1).sum() for p in paths])
    gt = int(rng.integers(0, n_paths)) if n_paths else -1
    t_fut = DT * np.arange(1, 13)
    future = follow(paths[gt], v * t_fut) if n_paths else np.stack([v * t_fut, 0 * t_fut, 0 * t_fut], axis=1)
    neighbours = np.zeros((n_neighbours, 5, 6))
    valid = np.ones((n_neighbours, 5), bool)
    for j in range(n_neighbours):
        vn = rng.uniform(3.0, 15.0)
        neighbours[j, :, 0] = rng.uniform(-30, 30) + vn * t_hist
        neighbours[j, :, 1] = rng.choice([-3.5, 0.0, 3.5])
        neighbours[j, :, 3] = vn
        valid[j, : int(rng.integers(0, 3))] = False
    return Sample(
        scene_id=f"synthetic_{index}", agent_id="target", t0=0.0, source="synthetic", map_id="straight",
        origin=np.array([100.0, 50.0, 0.3]), history=history, neighbours=neighbours, neighbour_valid=valid,
        paths=paths, path_lengths=lengths, future=future, future_valid=np.ones(12, bool), gt_path=gt,
    )  # fmt: skip


def synthetic_samples(n: int, seed: int = 0) -> list[Sample]:
    """``n`` random synthetic samples from ``seed``."""
    rng = np.random.default_rng(seed)
    return [make_sample(rng, i) for i in range(n)]
