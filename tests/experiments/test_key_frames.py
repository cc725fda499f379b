"""Key-frame choice: instants spread over the episode, with the closest approach to another vehicle among them."""

from __future__ import annotations

import numpy as np

from riskplan.experiments.records import EpisodeRecord
from riskplan.viz.frames import key_frame_indices

from .records_fixture import step


def record_with_gaps(gaps: list[float]) -> EpisodeRecord:
    steps = [step(0.5 * k, float(k), gap=g) for k, g in enumerate(gaps)]
    return EpisodeRecord(scenario="merge", predictor="csp", seed=0, outcome="timeout", t_end=0.5 * len(gaps),
                         final_ego_state=np.array([len(gaps), 0, 0, 0, 2.0]), final_min_distance=9.0, steps=steps)


def test_closest_approach_replaces_the_nearest_inner_instant():
    gaps = [9, 8, 0.4, 7, 7, 7, 7, 7, 7, 7]
    # Evenly spread: 0, 3, 6, 9; the closest approach (step 2) replaces step 3.
    assert key_frame_indices(record_with_gaps(gaps), 4) == [0, 2, 6, 9]


def test_closest_approach_at_the_end_keeps_the_even_spread():
    gaps = [9.0] * 9 + [0.0]  # a collision at the last step, already a key frame
    assert key_frame_indices(record_with_gaps(gaps), 4) == [0, 3, 6, 9]


def test_no_vehicles_keeps_the_even_spread():
    assert key_frame_indices(record_with_gaps([float("inf")] * 10), 4) == [0, 3, 6, 9]


def test_short_episode_gives_fewer_frames():
    assert key_frame_indices(record_with_gaps([5.0, 4.0]), 4) == [0, 1]


def test_view_holds_vehicles_that_came_near_the_ego_and_no_others():
    from dataclasses import replace

    from riskplan.sim.collision import VehicleBox
    from riskplan.viz.frames import CAR_PAD, episode_view

    record = record_with_gaps([9.0] * 3)  # ego at x = 0, 1, 2 (y = 0), final x = 3
    near = VehicleBox("near", -30.0, 12.0, 0.0, 5.0, 4.5, 1.8)  # 32.3 m from the ego at x = 0: inside 40 m
    far = VehicleBox("far", 90.0, -70.0, 0.0, 5.0, 4.5, 1.8)  # over 100 m from the ego: ignored
    record.steps[0] = replace(record.steps[0], vehicles=[near, far])
    plain = episode_view(record, margin=10.0)
    assert (plain.x0, plain.x1, plain.y0, plain.y1) == (-10.0, 13.0, -10.0, 10.0)
    view = episode_view(record, margin=10.0, context=40.0)
    assert (view.x0, view.x1, view.y0, view.y1) == (-30.0 - CAR_PAD, 13.0, -10.0, 12.0 + CAR_PAD)
