"""TRTP modes against their own paths: the projection onto a path and its inverse worked by hand, the
inference-time repair (``TRTPDecodeConfig``) that bounds the lateral offset, and the off-road breakdown's classes on
hand-made roads whose drivable area is known exactly."""

from __future__ import annotations

import numpy as np
import pytest
from pred_eval_fixtures import make_sample, poses, straight_road

from riskplan.prediction.base import AgentPrediction
from riskplan.experiments.prediction_eval.offroad_breakdown import breakdown
from riskplan.prediction.trtp.path_projection import (
    TRTPDecodeConfig,
    lateral_bounds,
    point_on_path,
    project_onto_path,
    snap_modes,
    snap_to_path,
)

# An L-shaped path: 10 m along +x, then 10 m along +y (20 m long).
L_PATH = np.array([[0.0, 0.0], [10.0, 0.0], [10.0, 10.0]])


def test_projection_onto_an_l_path_by_hand():
    pts = np.array([[5.0, 3.0], [12.0, 5.0], [10.0, 14.0], [-2.0, 1.0], [11.0, -1.0]])
    c = project_onto_path(pts, L_PATH)
    # (5, 3): 5 m along the first leg, 3 m to its left; (12, 5): 10 + 5 m along, 2 m right of the +y leg;
    # (10, 14): 4 m beyond the end on its extension; (-2, 1): 2 m behind the start, 1 m left; (11, -1): the corner
    # vertex is nearest (tie, first leg kept), 1 m right of the first leg.
    np.testing.assert_allclose(c.s, [5.0, 15.0, 24.0, -2.0, 10.0], atol=1e-12)
    np.testing.assert_allclose(c.d, [3.0, -2.0, 0.0, 1.0, -1.0], atol=1e-12)
    assert c.length == 20.0
    assert c.beyond_end.tolist() == [False, False, True, False, False]
    assert c.before_start.tolist() == [False, False, False, True, False]
    np.testing.assert_allclose(point_on_path(L_PATH, c.s[:4], c.d[:4]), pts[:4], atol=1e-12)


def test_snap_clips_the_lateral_offset_and_stops_at_the_end_by_hand():
    traj = np.array([[5.0, 3.0, 0.0], [9.0, 1.0, 0.0], [12.0, 5.0, 0.0], [10.0, 14.0, 0.0]])
    cfg = TRTPDecodeConfig(lateral_bound_m=1.0, lateral_converge_s=0.0, stop_at_path_end=True)
    out = snap_to_path(traj, L_PATH, cfg, dt=0.5)
    # d 3 -> 1 at s = 5; (9, 1) is within the bound: unchanged; d -2 -> -1 at s = 15; s 24 -> 20 (the end).
    np.testing.assert_allclose(out[:, :2], [[5.0, 1.0], [9.0, 1.0], [11.0, 5.0], [10.0, 10.0]], atol=1e-12)
    # Yaw of the moved points from the repaired motion (the first from the origin), the kept one unchanged.
    np.testing.assert_allclose(out[:, 2], [np.arctan2(1.0, 5.0), 0.0, np.arctan2(4.0, 2.0), np.arctan2(5.0, -1.0)])
    # Off (the default): the network's output exactly.
    np.testing.assert_array_equal(snap_to_path(traj, L_PATH, TRTPDecodeConfig()), traj)


def test_lateral_bound_starts_at_the_target_offset_and_shrinks():
    cfg = TRTPDecodeConfig(lateral_bound_m=1.0, lateral_converge_s=2.0)
    # |d0| = 3 m; steps at 0.5, 1.0, ..., 2.5 s: max(1, 3 (1 - t / 2)).
    np.testing.assert_allclose(lateral_bounds(-3.0, 5, 0.5, cfg), [2.25, 1.5, 1.0, 1.0, 1.0])
    keep = TRTPDecodeConfig(lateral_bound_m=1.0)  # no convergence: |d0| allowed throughout
    np.testing.assert_allclose(lateral_bounds(3.0, 3, 0.5, keep), [3.0, 3.0, 3.0])
    assert np.isinf(lateral_bounds(3.0, 2, 0.5, TRTPDecodeConfig())).all()


def test_a_parallel_offset_mode_is_pulled_onto_a_road_it_left():
    """A target 1.5 m left of a straight path on a 4 m road whose mode keeps running 1.5 m left and then drifts to
    3 m left (off the road: |y| > 2): the breakdown calls it off-road, the repair brings it back."""
    path = poses(np.column_stack([np.linspace(0.0, 30.0, 11), np.full(11, -1.5)]))  # the frame's origin 1.5 m left
    x = 2.0 * np.arange(1, 13)
    y = np.concatenate([np.zeros(6), np.full(6, 1.5)])  # target frame: 1.5 m, then 3 m left of the path
    traj = np.column_stack([x, y, np.zeros(12)])
    # The road is |y| <= 2 m in the world; the target stands at y = 1.5 m there.
    sample = make_sample(np.column_stack([x, np.zeros(12)]), paths=path[None], origin=(0.0, 1.5, 0.0))
    graphs = {"road": straight_road(width=4.0)}
    before = breakdown([sample], [AgentPrediction("target", traj[None], np.ones(1), 0.5)], graphs)
    assert before.offroad_rate == 1.0 and before.classes["start offset kept"] == 1
    cfg = TRTPDecodeConfig(lateral_bound_m=1.0, lateral_converge_s=3.0)
    fixed = snap_modes(traj[None], path[None], cfg, dt=0.5)[0]
    # Bound at t = 3.5 s onward: 1 m, i.e. y <= -1.5 + 1 = -0.5 in the target frame; before that max(1, 1.5 (1 - t/3)).
    assert fixed[6:, 1] == pytest.approx(np.full(6, -0.5))
    after = breakdown([sample], [AgentPrediction("target", fixed[None], np.ones(1), 0.5)], graphs)
    assert after.offroad_rate == 0.0


def test_breakdown_names_a_mode_past_its_path_end():
    path = poses(np.column_stack([np.linspace(0.0, 10.0, 6), np.zeros(6)]))
    # On the straight road the end is not off-road; turn the mode left after the 10 m path ends.
    traj = np.column_stack([2.0 * np.arange(1, 13), np.r_[np.zeros(5), 1.0 * np.arange(1, 8)], np.zeros(12)])
    sample = make_sample(traj[:, :2], paths=path[None])
    out = breakdown([sample], [AgentPrediction("target", traj[None], np.ones(1), 0.5)], {"road": straight_road(width=4.0)})
    assert out.offroad_rate == 1.0 and out.classes["past path end"] == 1
