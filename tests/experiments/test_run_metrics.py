"""Episode and run metrics on hand-made records, checked against numbers worked out by hand."""

from __future__ import annotations

import math

import numpy as np
import pytest

from riskplan.experiments.metrics import EpisodeMetrics, episode_metrics, mean_ci, summarize
from riskplan.sim.collision import Collision

from .records_fixture import episode_line, straight_record


def test_mean_ci_matches_hand_computation():
    # [6, 7, 8, 9]: mean 7.5, s = sqrt(5/3), sem = s / 2; t_{0.975, 3} = 3.182446 (t table).
    ci = mean_ci([6.0, 7.0, 8.0, 9.0])
    half = 3.182446 * math.sqrt(5.0 / 3.0) / 2.0
    assert ci.n == 4 and ci.mean == pytest.approx(7.5)
    assert ci.low == pytest.approx(7.5 - half, abs=1e-5)
    assert ci.high == pytest.approx(7.5 + half, abs=1e-5)


def test_mean_ci_two_values_uses_t_with_one_degree_of_freedom():
    # [7, 9]: mean 8, s = sqrt(2), sem = 1; t_{0.975, 1} = 12.7062.
    ci = mean_ci([7.0, 9.0])
    assert (ci.low, ci.high) == pytest.approx((8 - 12.7062, 8 + 12.7062), abs=1e-3)


def test_mean_ci_degenerate_cases():
    assert math.isnan(mean_ci([]).mean)
    one = mean_ci([3.0])
    assert one.mean == 3.0 and math.isnan(one.low) and one.format() == "3.00"
    same = mean_ci([2.0, 2.0, 2.0])
    assert (same.low, same.high) == (2.0, 2.0)


def test_episode_metrics_of_a_hand_made_record():
    m = episode_metrics(straight_record(), "CSP + MPCC")
    assert m.success and m.outcome == "success" and m.collision is None
    assert m.distance_m == pytest.approx(3.0)
    assert m.time_s == 1.5 and m.time_to_goal_s == 1.5
    assert m.avg_speed_mps == pytest.approx(2.0)
    assert m.min_distance_m == pytest.approx(2.5)  # the final gap is the closest
    assert m.status_counts == {"brake": 1, "shifted": 1, "solved": 1}
    assert m.fallbacks == 2
    # planner times 0.01, 0.03, 0.02: median 0.02; p95 by linear interpolation at rank 1.9 of the sorted values.
    assert m.planner_time_median_s == pytest.approx(0.02)
    assert m.planner_time_p95_s == pytest.approx(0.02 + 0.9 * 0.01)


def test_collision_says_who_was_moving():
    record = straight_record("collision")
    record.collision = Collision("veh_3", 3.5, 0.2, ego_speed=0.0, other_speed=8.0)
    m = episode_metrics(record, "CSP + MPCC")
    assert not m.success and m.time_to_goal_s is None
    assert m.collision.other_id == "veh_3" and m.collision.who_moved == "other"
    assert (m.collision.x, m.collision.y, m.collision.t) == (3.5, 0.2, 1.5)
    record.collision = Collision("veh_3", 3.5, 0.2, ego_speed=2.0, other_speed=8.0)
    assert episode_metrics(record, "x").collision.who_moved == "both"


def test_summary_rates_and_intervals_over_successful_episodes():
    episodes = [
        episode_line(0, "success", 7.0, 4.0),
        episode_line(1, "success", 9.0, 3.0),
        episode_line(2, "collision", 2.0, 5.0),
        episode_line(3, "timeout", 25.0, 0.5),
    ]
    s = summarize(episodes)
    assert (s.episodes, s.successes, s.collisions, s.timeouts) == (4, 2, 1, 1)
    assert s.success_rate == 0.5 and s.collision_rate == 0.25
    # time and speed only over the two successes: [7, 9] and [4, 3].
    assert s.time_s.n == 2 and s.time_s.mean == pytest.approx(8.0)
    assert s.time_s.high - s.time_s.mean == pytest.approx(12.7062 * 1.0, abs=1e-3)
    assert s.avg_speed_mps.mean == pytest.approx(3.5)
    assert s.avg_speed_mps.high - 3.5 == pytest.approx(12.7062 * 0.5, abs=1e-3)
    assert s.fallbacks == {"brake": 4}
    assert s.solve_time_median_s == pytest.approx(0.01)


def test_summary_refuses_mixed_scenarios():
    with pytest.raises(ValueError):
        summarize([episode_line(0, "success", 7.0, 4.0), episode_line(1, "success", 7.0, 4.0, scenario="left_turn")])


def test_episode_line_round_trips_through_json_with_nan():
    line = episode_line(0, "success", 7.0, 4.0).model_copy(update={"planner_time_p95_s": float("nan")})
    back = EpisodeMetrics.model_validate_json(line.model_dump_json())
    assert np.isnan(back.planner_time_p95_s) and back.time_s == 7.0


def test_prediction_times_count_only_the_steps_that_predicted():
    record = straight_record()
    for s, t in zip(record.steps, [0.004, None, 0.008]):  # the second step reused the first prediction
        s.predict_time_s = t
    m = episode_metrics(record, "CSP + MPCC")
    assert m.predict_times_s == [0.004, 0.008]
    other = episode_line(1, "success", 5.0, 2.0).model_copy(update={"predict_times_s": [0.012]})
    summary = summarize([m.model_copy(update={"time_s": 1.5}), other])
    # pooled [0.004, 0.008, 0.012]: median 0.008; p95 by linear interpolation 0.008 + 0.9 * 0.004
    assert summary.predict_time_median_s == pytest.approx(0.008)
    assert summary.predict_time_p95_s == pytest.approx(0.0116)
    old = EpisodeMetrics.model_validate({k: v for k, v in other.model_dump().items() if k != "predict_times_s"})
    assert math.isnan(summarize([old]).predict_time_median_s)  # results recorded before predict times existed
