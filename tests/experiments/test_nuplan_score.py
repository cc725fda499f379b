"""nuPlan's closed-loop score, part by part, on hand-worked cases."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest
from shapely.geometry import box

from riskplan.experiments.nuplan_score import (
    at_fault_multiplier,
    combined_score,
    drivable_area_multiplier,
    driven_progress,
    driving_direction_multiplier,
    lane_progress,
    progress_score,
    speed_limit_score,
    ttc_score,
)
from riskplan.experiments.records import EpisodeRecord
from riskplan.maps.lane_graph import Lane, LaneGraph
from riskplan.sim.collision import Collision
from tests.experiments.records_fixture import straight_record


def test_combined_score_is_multipliers_times_weighted_average():
    scores = {"progress": 0.5, "ttc": 1.0, "speed_limit": 1.0, "comfort": 0.0}
    assert combined_score([1.0, 1.0, 1.0, 1.0], scores) == pytest.approx((5 * 0.5 + 5 + 4 + 0) / 16)  # 0.71875
    assert combined_score([1.0, 0.5, 1.0, 1.0], scores) == pytest.approx(0.5 * 11.5 / 16)
    assert combined_score([0.0, 1.0, 1.0, 1.0], scores) == 0.0


def test_at_fault_collision_zeroes_the_score():
    assert at_fault_multiplier(None) == 1.0
    assert at_fault_multiplier(Collision("3", 0, 0, 0.0, 5.0, kind="ego_stopped", at_fault=False)) == 1.0
    assert at_fault_multiplier(Collision("3", 0, 0, 5.0, 0.0, kind="other_stopped", at_fault=True)) == 0.0


def test_speed_limit_compliance():
    # 2 m/s over the limit for two of four 0.5 s steps: 2 m of overspeed over 2 s -> 1 - 2 / (2.23 * 2)
    assert speed_limit_score(np.array([12, 12, 10, 10]), np.full(4, 10.0), 0.5) == pytest.approx(1 - 2 / 4.46)
    assert speed_limit_score(np.array([9.0, 10.0]), np.full(2, 10.0), 0.5) == 1.0
    assert speed_limit_score(np.array([20.0, 20.0]), np.full(2, 10.0), 0.5) == 0.0  # clipped at 0


def test_progress_relative_to_the_expert():
    assert progress_score(10.0, 20.0) == 0.5
    assert progress_score(30.0, 20.0) == 1.0
    assert progress_score(1.0, 10.0) == pytest.approx(0.2)  # the ego's progress floored at 2 m
    assert progress_score(0.5, 1.0) == 1.0  # both below the floor


def test_ttc_within_bound():
    assert ttc_score(np.array([math.inf, 2.0, 0.96])) == 1.0
    assert ttc_score(np.array([math.inf, 0.9, 3.0])) == 0.0


def test_drivable_area_tolerance():
    area = box(0, -2, 10, 2)
    inside = np.array([[[1, 1], [1, -1], [5, -1], [5, 2.2]]])  # 0.2 m out: within the 0.3 m tolerance
    outside = np.array([[[1, 1], [1, -1], [5, -1], [5, 2.4]]])
    assert drivable_area_multiplier(inside, area) == 1.0
    assert drivable_area_multiplier(outside, area) == 0.0


def test_driving_direction_windows():
    dt = 0.05  # a window is the step and the 20 before it (fewer at the start)
    assert driving_direction_multiplier(np.full(40, -0.09), dt) == 1.0  # 21 x 0.09 = 1.89 m the wrong way
    assert driving_direction_multiplier(np.full(40, -0.1), dt) == 0.5  # 2.1 m
    assert driving_direction_multiplier(np.full(40, -0.28), dt) == 0.5  # 5.88 m
    assert driving_direction_multiplier(np.full(40, -0.3), dt) == 0.0  # 6.3 m
    # 10 steps of 0.35 m the wrong way, then forward: the first 10 steps' window holds 3.5 m; later ones net less
    assert driving_direction_multiplier(np.r_[np.full(10, -0.35), np.full(30, 0.5)], dt) == 0.5


def test_lane_progress_counts_only_driving_against_every_lane_near():
    east = Lane(id="e", centerline=np.array([[0.0, 0.0], [100.0, 0.0]]), width=3.5)
    west = Lane(id="w", centerline=np.array([[100.0, 3.5], [0.0, 3.5]]), width=3.5)
    graph = LaneGraph([east, west])
    westward = np.array([[50.0, 0.0], [49.0, 0.0], [48.0, 0.0]])  # on the eastbound lane only (3.5 m from w)
    assert lane_progress(graph, westward) == pytest.approx([-1.0, -1.0])
    between = westward + [0.0, 1.75]  # both lanes within 3 m: the westbound one is driven along
    assert lane_progress(graph, between) == pytest.approx([1.0, 1.0])


def test_driven_progress_ends_at_the_goal_when_reached():
    steps = [replace(s, theta=1.0 + i) for i, s in enumerate(straight_record().steps)]  # theta 1, 2, 3
    reached = EpisodeRecord(**{**straight_record().__dict__, "steps": steps, "goal_theta": 3.6})
    assert driven_progress(reached) == pytest.approx(2.6)  # 1 -> the goal at 3.6
    stopped = EpisodeRecord(**{**reached.__dict__, "outcome": "timeout"})
    assert driven_progress(stopped) == pytest.approx(2.0)  # 1 -> the farthest recorded, 3
