"""Box geometry of plans and forecasts: the separating-axis box test against shapely, the stretched predicted boxes,
the modes kept for the check and the plan check on a hand-made reference and prediction (the decision layer built on
them: test_decision.py)."""

import numpy as np
import pytest

from riskplan.planning.base import AgentState
from riskplan.planning.safety import BoxSet, boxes_overlap, conflicts, first_conflict_step, kept_modes, predicted_boxes
from riskplan.planning.tracking import follow_reference
from riskplan.sim.collision import VehicleBox

from crossing_road import EGO, TS, context, crossing


def test_separating_axis_test_agrees_with_shapely_on_random_boxes():
    rng = np.random.default_rng(3)
    n = 400
    a = BoxSet(rng.uniform(-4, 4, (n, 1, 2)), rng.uniform(-np.pi, np.pi, (n, 1)), rng.uniform(0.5, 3, (n, 1)),
               rng.uniform(0.3, 1.5, (n, 1)), ["a"] * n)
    b = BoxSet(rng.uniform(-4, 4, (1, 1, 2)), rng.uniform(-np.pi, np.pi, (1, 1)), np.array([[2.0]]),
               np.array([[1.0]]), ["b"])
    ours = boxes_overlap(a, b)[:, 0, 0]

    def polygon(c, yaw, hl, hw):
        return VehicleBox("x", c[0], c[1], yaw, 0.0, 2 * hl, 2 * hw).polygon()

    other = polygon(b.centres[0, 0], b.yaw[0, 0], 2.0, 1.0)
    truth = np.array([polygon(a.centres[i, 0], a.yaw[i, 0], a.half_length[i, 0], a.half_width[i, 0]).intersects(other)
                      for i in range(n)])
    assert 0.2 < truth.mean() < 0.8  # both outcomes well represented
    assert np.array_equal(ours, truth)


def test_predicted_boxes_stretch_forward_by_speed_times_gap():
    pred = crossing(10.0, -20.0, 10.0)
    times = np.array([0.0, 0.5, 1.0])
    boxes = predicted_boxes({"car": pred}, {"car": AgentState(4.0, 2.0, 10.0)}, times, 0.05, time_gap_s=0.5)
    # 10 m/s x 0.5 s = 5 m longer, centred 2.5 m ahead of the car's centre (heading +y).
    assert boxes.half_length[0] == pytest.approx([4.5, 4.5, 4.5])
    assert boxes.centres[0, :, 1] == pytest.approx(-20.0 + 10.0 * times + 2.5)


def test_kept_modes_are_those_at_least_the_floor_likely_and_the_likeliest():
    assert kept_modes(np.array([0.90, 0.04, 0.06]), 0.05).tolist() == [True, False, True]
    assert kept_modes(np.array([0.30, 0.35, 0.35]), 0.5).tolist() == [False, True, False]  # the first likeliest


def test_plan_check_rejects_a_plan_through_a_predicted_box_and_keeps_one_that_waits():
    ctx = context()
    x0 = np.array([0.0, 0.0, 0.0, 0.0, 8.0, 0.0])
    go, _ = follow_reference(x0, np.zeros((1, 80)), ctx.reference, TS, 2.7, 10.0, 0.6, 1.0, -6.0)
    stop, _ = follow_reference(x0, np.full((1, 80), -6.0), ctx.reference, TS, 2.7, 10.0, 0.6, 1.0, -6.0)
    # The car crosses x = 20 m while the go-plan's ego is there (front at 3.6 + 8 t): t in about [1.8, 2.8] s.
    others = predicted_boxes({"car": crossing(20.0, -22.0, 10.0)}, {}, TS * np.arange(81), 0.05, 0.0)
    hits = conflicts(np.vstack([go, stop]), others, EGO)
    first = first_conflict_step(hits)
    assert first[0] < 81 and first[1] == 81
    # Independent check of the go-plan's first conflict with shapely.
    for k in (first[0] - 1, first[0]):
        ego = VehicleBox("e", go[0, k, 0] + 1.35, go[0, k, 1], go[0, k, 2], 0.0, 4.5, 1.8).polygon()
        car = VehicleBox("c", *others.centres[0, k], others.yaw[0, k], 0.0, 4.5, 1.8).polygon()
        assert ego.intersects(car) == (k == first[0])
