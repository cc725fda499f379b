"""nuScenes prediction-challenge metrics, vectorised over a batch with a variable number of modes per sample.

Definitions follow ``nuscenes.eval.prediction.metrics`` (devkit 1.2.0): modes are ranked by probability;
``MinADE_k`` / ``MinFDE_k`` are the smallest mean / final L2 error among the top-k modes; ``MissRateTopK_2_k`` is 1
when no top-k mode keeps its maximum pointwise L2 error below 2 m; a sample with fewer than k modes uses all of them
(the devkit's ``desired_number_of_modes``); the dataset value is the mean over samples (``RowMean``).

Our choices where the devkit is silent:
- Ties in probability keep the submitted order (stable sort); the devkit's ``argsort`` flip puts tied modes in an
  implementation-defined order (reversed for small K), so with equal probabilities top-1 may differ.
- Partially valid futures: with ``future_valid`` given, errors use the valid steps only (ADE = mean over valid steps,
  FDE = error at the last valid step, the miss test = max over valid steps). The evaluation skips incomplete futures
  by default (the devkit protocol has complete 6 s futures only); see ``evaluate.PredictionEvalConfig``.
- ``OffRoadRate``: the share of a sample's modes (the top ``max_modes`` = 25 by probability, the devkit's cap on
  submitted modes) with any point off the drivable area, checked at the predicted poses and ``substeps`` linearly
  interpolated points per segment (the devkit checks 200 points of a cubic spline through the mode on a raster).

Calibration (not a devkit metric): ``ECE`` is the expected calibration error of the top mode's probability over 10
equal-width bins, a hit being the top mode within the miss tolerance at every valid step (``1 - MissRateTopK_2_1``).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from riskplan.data.sample import Sample
from riskplan.maps.lane_graph import LaneGraph
from riskplan.prediction.base import AgentPrediction


@dataclass
class RankedBatch:
    """Modes of N samples ranked by decreasing probability and padded to the largest K: ``xy [N, K, T, 2]``,
    ``probabilities [N, K]`` (0 where padded), ``mode_valid [N, K]``."""

    xy: np.ndarray
    probabilities: np.ndarray
    mode_valid: np.ndarray

    @classmethod
    def from_mode_sets(cls, mode_sets: Sequence[AgentPrediction], max_modes: int | None = None) -> "RankedBatch":
        """Rank each sample's modes (stable on ties), keep at most ``max_modes``, and pad with masks."""
        horizons = {m.trajectories.shape[1] for m in mode_sets}
        if len(horizons) != 1:
            raise ValueError(f"every prediction needs the same horizon, got {sorted(horizons)}")
        (horizon,) = horizons
        k_max = max(m.num_modes for m in mode_sets)
        if max_modes is not None:
            k_max = min(k_max, max_modes)
        n = len(mode_sets)
        xy = np.zeros((n, k_max, horizon, 2))
        prob = np.zeros((n, k_max))
        valid = np.zeros((n, k_max), dtype=bool)
        for i, m in enumerate(mode_sets):
            order = np.argsort(-m.probabilities, kind="stable")[:k_max]
            k = len(order)
            xy[i, :k] = m.trajectories[order, :, :2]
            prob[i, :k] = m.probabilities[order]
            valid[i, :k] = True
        return cls(xy, prob, valid)

    @property
    def num_modes(self) -> np.ndarray:
        """Number of (kept) modes of every sample ``[N]``."""
        return self.mode_valid.sum(axis=1)


def displacement_errors(
    batch: RankedBatch, future_xy: np.ndarray, future_valid: np.ndarray | None = None
) -> dict[str, np.ndarray]:
    """Per-mode errors ``[N, K]`` against ``future_xy [N, T, 2]``: ``ade`` (mean L2 over valid steps), ``fde`` (L2 at
    the last valid step) and ``max`` (largest pointwise L2). Padded modes get +inf."""
    n, _, horizon, _ = batch.xy.shape
    if future_xy.shape != (n, horizon, 2):
        raise ValueError(f"ground truth must be [{n}, {horizon}, 2], got {future_xy.shape}")
    valid = np.ones((n, horizon), dtype=bool) if future_valid is None else np.asarray(future_valid, dtype=bool)
    if not valid.any(axis=1).all():
        raise ValueError("every sample needs at least one valid future step")
    dist = np.linalg.norm(batch.xy - future_xy[:, None], axis=-1)  # [N, K, T]
    w = valid[:, None, :]
    ade = np.where(w, dist, 0.0).sum(-1) / valid.sum(-1)[:, None]
    last = horizon - 1 - np.argmax(valid[:, ::-1], axis=1)  # index of the last valid step
    fde = np.take_along_axis(dist, np.broadcast_to(last[:, None, None], dist.shape[:2] + (1,)), axis=-1)[..., 0]
    mx = np.where(w, dist, -np.inf).max(-1)
    pad = ~batch.mode_valid
    return {name: np.where(pad, np.inf, v) for name, v in (("ade", ade), ("fde", fde), ("max", mx))}


def min_over_top_k(values: np.ndarray, k: int) -> np.ndarray:
    """Smallest of the first ``k`` ranked modes' ``values [N, K]`` (padded modes are +inf, so K < k uses all)."""
    return values[:, :k].min(axis=1)


def prediction_metrics(
    batch: RankedBatch,
    future_xy: np.ndarray,
    future_valid: np.ndarray | None = None,
    ks: Sequence[int] = (1, 5, 10),
    miss_tolerance: float = 2.0,
) -> dict[str, np.ndarray]:
    """Per-sample ``MinADE_k``, ``MinFDE_k`` and ``MissRateTopK_<tol>_k`` (0/1) for every k, each ``[N]``; their
    means over samples are the devkit's RowMean aggregates."""
    err = displacement_errors(batch, future_xy, future_valid)
    miss = err["max"] >= miss_tolerance  # the devkit's miss_max_distances; padded modes (+inf) always miss
    tol = f"{miss_tolerance:g}"
    out: dict[str, np.ndarray] = {}
    for k in ks:
        out[f"MinADE_{k}"] = min_over_top_k(err["ade"], k)
        out[f"MinFDE_{k}"] = min_over_top_k(err["fde"], k)
        out[f"MissRateTopK_{tol}_{k}"] = miss[:, :k].all(axis=1).astype(float)
    return out


def densify(xy: np.ndarray, substeps: int) -> np.ndarray:
    """Points ``[..., T + (T-1)*substeps, 2]``: the poses of ``xy [..., T, 2]`` plus ``substeps`` evenly spaced
    points inside every segment."""
    if substeps <= 0 or xy.shape[-2] < 2:
        return xy
    f = np.arange(substeps + 1) / (substeps + 1)  # [S+1], starts at 0
    a, b = xy[..., :-1, None, :], xy[..., 1:, None, :]
    inner = a + (b - a) * f[:, None]  # [..., T-1, S+1, 2]
    inner = inner.reshape(xy.shape[:-2] + (-1, 2))
    return np.concatenate([inner, xy[..., -1:, :]], axis=-2)


def off_road_fraction(
    world_xy: np.ndarray, mode_valid: np.ndarray, on_road: Callable[[np.ndarray], np.ndarray], substeps: int = 4
) -> np.ndarray:
    """Per-sample share ``[N]`` of valid modes in ``world_xy [N, K, T, 2]`` with any (densified) point where
    ``on_road(points [..., 2]) -> bool [...]`` is False."""
    pts = densify(world_xy, substeps)
    off_mode = ~on_road(pts).all(axis=-1) & mode_valid  # [N, K]
    return off_mode.sum(axis=1) / mode_valid.sum(axis=1)


def off_road_rate(
    batch: RankedBatch, samples: Sequence[Sample], lane_graphs: dict[str, LaneGraph], substeps: int = 4
) -> np.ndarray:
    """Per-sample OffRoadRate ``[N]``: the modes are mapped to the world with each sample's origin and checked
    against the drivable area of the sample's lane graph (``LaneGraph.on_road``), one call per map."""
    out = np.empty(len(samples))
    by_map: dict[str, list[int]] = {}
    for i, s in enumerate(samples):
        by_map.setdefault(s.map_id, []).append(i)
    for map_id, idx in by_map.items():
        if map_id not in lane_graphs:
            raise KeyError(f"no lane graph for map {map_id!r}")
        world = np.stack([samples[i].to_world(batch.xy[i]) for i in idx])
        out[idx] = off_road_fraction(world, batch.mode_valid[idx], lane_graphs[map_id].on_road, substeps)
    return out


def top_mode_hit(batch: RankedBatch, future_xy: np.ndarray, future_valid: np.ndarray | None = None,
                 miss_tolerance: float = 2.0) -> np.ndarray:
    """1.0 where the top-ranked mode keeps its largest pointwise L2 error (valid steps) below ``miss_tolerance``,
    else 0.0 ``[N]``: ``1 - MissRateTopK_<tol>_1``."""
    return (displacement_errors(batch, future_xy, future_valid)["max"][:, 0] < miss_tolerance).astype(float)


@dataclass
class ReliabilityBins:
    """Equal-width bins of the confidence over [0, 1]: per bin the sample count, mean confidence and hit rate
    ``[B]`` (NaN where a bin is empty)."""

    edges: np.ndarray
    counts: np.ndarray
    confidence: np.ndarray
    accuracy: np.ndarray

    @classmethod
    def from_samples(cls, confidence: np.ndarray, hit: np.ndarray, bins: int = 10) -> "ReliabilityBins":
        """Bin ``confidence [N]`` (in [0, 1]; bin b holds [b/B, (b+1)/B), the last also 1) with the 0/1 ``hit [N]``."""
        confidence, hit = np.asarray(confidence, dtype=float), np.asarray(hit, dtype=float)
        index = np.clip(np.floor(confidence * bins).astype(int), 0, bins - 1)
        counts = np.bincount(index, minlength=bins)
        with np.errstate(invalid="ignore", divide="ignore"):
            mean_conf = np.bincount(index, confidence, minlength=bins) / counts
            accuracy = np.bincount(index, hit, minlength=bins) / counts
        return cls(np.linspace(0.0, 1.0, bins + 1), counts, mean_conf, accuracy)

    def expected_calibration_error(self) -> float:
        """``sum_b n_b / N * |accuracy_b - confidence_b|`` over the non-empty bins (NaN without samples)."""
        used = self.counts > 0
        if not used.any():
            return float("nan")
        weights = self.counts[used] / self.counts.sum()
        return float(np.sum(weights * np.abs(self.accuracy[used] - self.confidence[used])))


def expected_calibration_error(confidence: np.ndarray, hit: np.ndarray, bins: int = 10) -> float:
    """ECE of ``confidence [N]`` against the 0/1 outcomes ``hit [N]`` over ``bins`` equal-width bins."""
    return ReliabilityBins.from_samples(confidence, hit, bins).expected_calibration_error()
