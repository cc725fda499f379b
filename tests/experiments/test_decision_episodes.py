"""Whole episodes of the shipped TRTP checkpoint (configs/simulate_trtp.yaml: calibrated TRTP + MPCC + decision layer)
against moving traffic, a left turn and a merge, on tuning seeds where cars cross or share the ego's path: the ego
reaches the goal without touching anyone (recorded gaps checked against shapely on the recorded boxes), and it had to
decide: a moving vehicle came within 10 m and at least one plan was replaced."""

from __future__ import annotations

from pathlib import Path

import pytest
import shapely

from riskplan.config import load_config
from riskplan.experiments.closed_loop import ClosedLoop
from riskplan.experiments.config import SimulationConfig
from riskplan.planning.base import SAFETY_STATUSES

CONFIG = Path(__file__).resolve().parents[2] / "configs" / "simulate_trtp.yaml"

pytestmark = pytest.mark.slow


@pytest.mark.parametrize(("scenario", "seed"), [("left_turn", 1001), ("merge", 1001)])
def test_the_shipped_checkpoint_reaches_the_goal_through_moving_traffic(scenario, seed):
    config = load_config(SimulationConfig, CONFIG, {"scenario": scenario})
    assert config.predictor.name == "trtp" and config.predictor.temperature != 1.0
    record = ClosedLoop(config).run(seed, keep_details=True)
    assert record.outcome == "success", (record.outcome, record.collision)
    assert min(s.min_distance for s in record.steps) > 0.0
    moving_near = [v for s in record.steps for v in s.vehicles or []
                   if v.v > 3.0 and shapely.Polygon(s.ego_box.corners()).distance(v.polygon()) < 10.0]
    assert moving_near  # the traffic moved and came close: not won on an empty road
    assert any(s.status in SAFETY_STATUSES for s in record.steps)  # the decision layer acted
    for step in record.steps[::20]:
        if step.vehicles:
            ego = shapely.Polygon(step.ego_box.corners())
            assert step.min_distance == pytest.approx(min(ego.distance(v.polygon()) for v in step.vehicles), abs=1e-9)
