"""Near-duplicate modes merged (greedy non-maximum suppression with probability aggregation).

Candidate paths that share their first stretch of lanes and part only beyond the target's reach decode to nearly
the same trajectory, and such copies take top-k slots from distinct futures. Greedily by probability, a mode
whose largest pointwise distance to an already kept mode is below the radius is dropped and its probability added
to that (nearest) kept mode; the kept modes are then ranked by their summed probability.
"""

from __future__ import annotations

import numpy as np


def merge_near_duplicates(
    trajectories: np.ndarray, probabilities: np.ndarray, radius: float
) -> tuple[np.ndarray, np.ndarray]:
    """``trajectories [K, T, >=2]`` (m, one frame) and ``probabilities [K]`` -> the kept modes ``[K', T, >=2]``
    and their summed probabilities ``[K']``, most probable first (ties in the input's order)."""
    trajectories, probabilities = np.asarray(trajectories, dtype=float), np.asarray(probabilities, dtype=float)
    order = np.argsort(-probabilities, kind="stable")
    xy = trajectories[order, :, :2]
    kept: list[int] = []
    mass: list[float] = []
    for i, p in enumerate(probabilities[order]):
        if kept:
            gaps = np.linalg.norm(xy[kept] - xy[i], axis=-1).max(axis=-1)
            nearest = int(np.argmin(gaps))
            if gaps[nearest] < radius:
                mass[nearest] += float(p)
                continue
        kept.append(i)
        mass.append(float(p))
    summed = np.array(mass)
    rank = np.argsort(-summed, kind="stable")
    return trajectories[order[np.array(kept)[rank]]], summed[rank]
