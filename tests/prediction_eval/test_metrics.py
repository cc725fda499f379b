"""Our vectorised nuScenes metrics against the devkit's own functions, hand-worked cases, and OffRoadRate against an
independent shapely computation."""

from __future__ import annotations

import numpy as np
import pytest
import shapely
from nuscenes.eval.prediction import metrics as devkit
from nuscenes.eval.prediction.data_classes import Prediction
from pred_eval_fixtures import l_road, make_sample, straight_road

from riskplan.geometry import frame_to_world
from riskplan.experiments.prediction_eval.metrics import (
    ModeSet,
    RankedBatch,
    densify,
    off_road_rate,
    prediction_metrics,
)

KS = [1, 5, 10]


def _random_case(rng: np.random.Generator, n: int, mode_counts: list[int], horizon: int = 12):
    """Ground truths ``[n, T, 2]`` and one ModeSet per sample with K drawn from ``mode_counts`` (distinct probs)."""
    gt = np.cumsum(rng.normal(1.0, 0.8, size=(n, horizon, 2)), axis=1)
    sets = []
    for i in range(n):
        k = mode_counts[i % len(mode_counts)]
        traj = gt[i][None] + rng.normal(0.0, 1.2, size=(k, horizon, 2)) * rng.uniform(0.2, 3.0, size=(k, 1, 1))
        p = rng.dirichlet(np.ones(k))
        sets.append(ModeSet(traj, p))
    return gt, sets


def test_metrics_equal_devkit_on_random_predictions():
    rng = np.random.default_rng(7)
    gt, sets = _random_case(rng, 60, [1, 2, 3, 5, 7, 10, 13, 25])
    ours = prediction_metrics(RankedBatch.from_mode_sets(sets), gt, ks=KS, miss_tolerance=2.0)
    rowmean = devkit.RowMean()
    dev_metrics = [devkit.MinADEK(KS, [rowmean]), devkit.MinFDEK(KS, [rowmean]), devkit.MissRateTopK(KS, [rowmean], 2)]
    for metric in dev_metrics:
        per_sample = np.concatenate(
            [metric(gt[i], Prediction(f"a{i}", f"s{i}", s.trajectories, s.probabilities)) for i, s in enumerate(sets)]
        )  # [N, len(KS)]
        for j, k in enumerate(KS):
            ours_name = {"MinADEK": "MinADE", "MinFDEK": "MinFDE", "MissRateTopK_2": "MissRateTopK_2"}[metric.name]
            key = f"{ours_name}_{k}"
            np.testing.assert_allclose(ours[key], per_sample[:, j], atol=1e-6, rtol=0)
            np.testing.assert_allclose(ours[key].mean(), rowmean(per_sample)[j], atol=1e-6, rtol=0)
    # the misses are not all equal, so the comparison above had something to compare
    assert 0.0 < ours["MissRateTopK_2_5"].mean() < 1.0


def test_metrics_equal_devkit_functions_on_a_batch():
    rng = np.random.default_rng(3)
    n, k, horizon = 40, 6, 12
    gt, sets = _random_case(rng, n, [k], horizon)
    stacked = np.stack([s.trajectories for s in sets])  # [N, K, T, 2]
    probs = np.stack([s.probabilities for s in sets])
    stacked_gt = np.stack([devkit.stack_ground_truth(g, k) for g in gt])
    ours = prediction_metrics(RankedBatch.from_mode_sets(sets), gt, ks=list(range(1, k + 1)))
    ade = devkit.min_ade_k(stacked, stacked_gt, probs)
    fde = devkit.min_fde_k(stacked, stacked_gt, probs)
    miss = devkit.miss_rate_top_k(stacked, stacked_gt, probs, 2.0)
    assert np.allclose(devkit.mean_distances(stacked, stacked_gt).min(axis=1), ade[:, -1])
    for j in range(k):
        np.testing.assert_allclose(ours[f"MinADE_{j + 1}"], ade[:, j], atol=1e-6, rtol=0)
        np.testing.assert_allclose(ours[f"MinFDE_{j + 1}"], fde[:, j], atol=1e-6, rtol=0)
        np.testing.assert_allclose(ours[f"MissRateTopK_2_{j + 1}"], miss[:, j], atol=1e-6, rtol=0)


def _one(traj: np.ndarray, probs: list[float], gt: np.ndarray, valid=None, ks=KS):
    batch = RankedBatch.from_mode_sets([ModeSet(traj, np.array(probs))])
    return {k: float(v[0]) for k, v in prediction_metrics(batch, gt[None], valid, ks=ks).items()}


def test_hand_worked_exact_mode_and_last_step_offset():
    t = np.arange(1, 13, dtype=float)
    gt = np.column_stack([2.0 * t, np.zeros(12)])
    exact = _one(gt[None], [1.0], gt)
    assert exact["MinADE_1"] == 0.0 and exact["MinFDE_1"] == 0.0 and exact["MissRateTopK_2_1"] == 0.0

    late = gt.copy()
    late[-1, 1] += 2.5  # only the last step is 2.5 m off
    m = _one(late[None], [1.0], gt)
    assert m["MinADE_1"] == pytest.approx(2.5 / 12)
    assert m["MinFDE_1"] == pytest.approx(2.5)
    assert m["MissRateTopK_2_1"] == 1.0

    close = gt + np.array([0.0, 1.9])  # 1.9 m everywhere: a hit; exactly 2 m: a miss (devkit uses >=)
    assert _one(close[None], [1.0], gt)["MissRateTopK_2_1"] == 0.0
    assert _one((gt + np.array([0.0, 2.0]))[None], [1.0], gt)["MissRateTopK_2_1"] == 1.0


def test_ranking_by_probability_and_fewer_modes_than_k():
    t = np.arange(1, 13, dtype=float)
    gt = np.column_stack([t, np.zeros(12)])
    far = gt + np.array([0.0, 5.0])
    modes = np.stack([far, far + 1.0, gt])  # the exact mode is the least likely: counts at k >= 3 only
    m = _one(modes, [0.5, 0.3, 0.2], gt, ks=[1, 2, 3, 5, 10])
    assert m["MinADE_1"] == pytest.approx(5.0)
    assert m["MissRateTopK_2_2"] == 1.0
    assert m["MinADE_3"] == 0.0 and m["MinADE_5"] == 0.0 and m["MinADE_10"] == 0.0  # K = 3 < k: all modes
    assert m["MissRateTopK_2_10"] == 0.0


def test_partial_future_uses_valid_steps_only():
    t = np.arange(1, 13, dtype=float)
    gt = np.column_stack([t, np.zeros(12)])
    valid = np.zeros(12, dtype=bool)
    valid[:8] = True
    pred = gt.copy()
    pred[8:] += 100.0  # wild where the truth is unknown
    pred[7, 1] += 1.0  # 1 m off at the last valid step
    m = _one(pred[None], [1.0], gt, valid=valid[None])
    assert m["MinFDE_1"] == pytest.approx(1.0)
    assert m["MinADE_1"] == pytest.approx(1.0 / 8)
    assert m["MissRateTopK_2_1"] == 0.0


def test_off_road_rate_matches_independent_shapely_on_a_convex_road():
    graph = straight_road(width=4.0)  # drivable area: a rectangle, so vertex checks equal the continuous check
    area = graph.drivable_area
    rng = np.random.default_rng(11)
    samples, sets, expected = [], [], []
    for i in range(30):
        origin = (rng.uniform(-20, 100), rng.uniform(-1, 1), rng.uniform(-0.2, 0.2))
        k = int(rng.integers(1, 9))
        t = np.arange(1, 13)[None, :, None]
        heading = rng.uniform(-0.15, 0.15, size=(k, 1, 1))
        speed = rng.uniform(1.0, 8.0, size=(k, 1, 1))
        traj = np.concatenate([speed * t * np.cos(heading), speed * t * np.sin(heading)], axis=-1)
        sets.append(ModeSet(traj, rng.dirichlet(np.ones(k))))
        samples.append(make_sample(traj[0], origin=origin, name=str(i)))
        world = frame_to_world(traj, np.asarray(origin))
        off = [not area.contains(shapely.LineString(w)) for w in world]  # independent: the whole polyline
        expected.append(np.mean(off))
    ours = off_road_rate(RankedBatch.from_mode_sets(sets), samples, {"road": graph}, substeps=4)
    np.testing.assert_allclose(ours, expected, atol=1e-12)
    assert 0.0 < np.mean(expected) < 1.0


def test_off_road_rate_densifies_segments_that_cut_a_corner():
    graph = l_road(width=4.0)
    area = graph.drivable_area
    # Both vertices on the road, the chord between them crosses the off-road inside of the bend.
    corner_cut = np.array([[0.0, 0.0], [5.0, 0.0], [10.0, 0.0]] + [[19.0, 12.0 + 2.0 * j] for j in range(9)])
    on_road = np.column_stack([np.linspace(-18, 18, 12), np.zeros(12)])
    sample = make_sample(on_road, map_id="l_road")
    batch = RankedBatch.from_mode_sets([ModeSet(np.stack([corner_cut, on_road]), np.array([0.5, 0.5]))])
    assert area.contains(shapely.MultiPoint(corner_cut))  # every predicted pose is on the road ...
    assert not area.contains(shapely.LineString(corner_cut))  # ... but the drive between two of them is not
    assert off_road_rate(batch, [sample], {"l_road": graph}, substeps=0)[0] == 0.0
    assert off_road_rate(batch, [sample], {"l_road": graph}, substeps=4)[0] == pytest.approx(0.5)


def test_densify_keeps_poses_and_interpolates_evenly():
    xy = np.array([[0.0, 0.0], [4.0, 0.0], [4.0, 8.0]])
    d = densify(xy, 3)
    assert d.shape == (9, 2)
    np.testing.assert_allclose(d[[0, 4, 8]], xy)
    np.testing.assert_allclose(d[:5, 0], [0, 1, 2, 3, 4])
    np.testing.assert_allclose(d[4:, 1], [0, 2, 4, 6, 8])


def test_world_transform_of_float32_modes_keeps_float64_precision():
    # OffRoadRate and submissions map float32 network outputs to world coordinates around 1 km from the origin
    origin = np.array([1834.25, 912.5, 2.3])
    frame = np.random.default_rng(0).normal(0, 30, size=(5, 12, 2)).astype(np.float32)
    exact = frame_to_world(frame.astype(np.float64), origin)
    np.testing.assert_allclose(frame_to_world(frame, origin), exact, atol=1e-9, rtol=0)
