"""The replay oracle: recorded tracks are interpolated as stated, and in a real SUMO episode whose traffic does not
react to the ego its forecasts are where SUMO later puts each car."""

from __future__ import annotations

import math

import numpy as np
import pytest

from riskplan.experiments.closed_loop import ClosedLoop
from riskplan.experiments.config import SimulationConfig
from riskplan.experiments.oracle import along_track_at_constant_speed, replayed_poses


def test_replayed_poses_interpolate_turn_the_short_way_and_hold_the_last_pose():
    # A car at 10 m/s along x for 1 s, its yaw crossing +-pi (from 3.1 to -3.1 rad = 0.083 rad left of pi).
    track = np.array([[0.0, 0.0, 0.0, 3.1, 10.0], [1.0, 10.0, 0.0, -3.1, 10.0]])
    poses = replayed_poses(track, np.array([0.25, 1.0, 3.0]))
    assert poses[0, :2] == pytest.approx([2.5, 0.0])
    assert poses[0, 2] == pytest.approx(3.1 + 0.25 * (2 * math.pi - 6.2))  # through pi, not back through 0
    assert poses[2] == pytest.approx([10.0, 0.0, 2 * math.pi - 3.1])  # held after the track ends


@pytest.mark.slow
def test_the_oracle_foresees_where_sumo_puts_every_car_when_none_reacts_to_the_ego():
    """Left turn, tuning seed 1000: the ego waits for all three cars, none of which reacts to it, so each forecast
    (made every 0.5 s, 6 s ahead at 0.1 s) equals the car's later SUMO position; with them the ego gets through."""
    config = SimulationConfig(scenario="left_turn", predictor={"name": "oracle"})
    record = ClosedLoop(config).run(seed=1000, keep_details=True)
    assert record.outcome == "success"
    positions = [{b.id: (b.x, b.y) for b in step.vehicles} for step in record.steps]
    compared, worst = 0, 0.0
    for i in range(0, len(record.steps), 10):
        for agent_id, prediction in record.steps[i].predictions.items():
            for k, pose in enumerate(prediction.trajectories[0]):
                j = i + round((k + 1) * prediction.dt / 0.05)
                if j < len(positions) and agent_id in positions[j]:
                    worst = max(worst, math.dist(positions[j][agent_id], pose[:2]))
                    compared += 1
    assert compared > 1000 and worst < 1e-6


def test_the_route_oracle_drives_the_recorded_path_at_the_current_speed():
    # Recorded: 10 m along x in 1 s, then 10 m along y in the next (an L). At 5 m/s from t = 0 the car is 5 m along
    # x after 1 s, at the corner after 2 s, 5 m up y after 3 s, and stays at the track's end after 4 s.
    track = np.array([[0.0, 0.0, 0.0, 0.0, 10.0], [1.0, 10.0, 0.0, 0.0, 10.0], [2.0, 10.0, 10.0, math.pi / 2, 10.0]])
    poses = along_track_at_constant_speed(track, 0.0, 5.0, np.array([1.0, 2.0, 3.0, 5.0]))
    assert poses[:, :2] == pytest.approx(np.array([[5.0, 0.0], [10.0, 0.0], [10.0, 5.0], [10.0, 10.0]]))
