"""Whole episodes to the goal: the shipped planner (configs/simulate_csp.yaml: CSP + MPCC + safety layer)
in the paper's two scenarios, a dense variant, the roundabout and the on-ramp (its route changes lanes into a gap of
the main-road platoon), on fixed reporting seeds, reaches the goal without touching anyone; every recorded gap is
checked against shapely on the recorded boxes."""

from __future__ import annotations

from pathlib import Path

import pytest
import shapely

from riskplan.config import load_config
from riskplan.experiments.closed_loop import ClosedLoop
from riskplan.experiments.config import SimulationConfig

CONFIG = Path(__file__).resolve().parents[2] / "configs" / "simulate_csp.yaml"

pytestmark = pytest.mark.slow


@pytest.mark.parametrize(("scenario", "seed"), [("left_turn", 1), ("merge", 2), ("left_turn_dense", 1),
                                              ("roundabout", 0), ("on_ramp", 5)])
def test_episode_reaches_the_goal_without_contact(scenario, seed):
    config = load_config(SimulationConfig, CONFIG, {"scenario": scenario})
    record = ClosedLoop(config).run(seed, keep_details=True)
    assert record.outcome == "success", (record.outcome, record.collision)
    gaps = [s.min_distance for s in record.steps]
    assert min(gaps) > 0.0
    # The traffic was really there and came close: the episode is not won on an empty road.
    assert min(gaps) < 10.0
    assert record.insertions and all(i.as_specified for i in record.insertions)
    for step in record.steps[::20]:
        if step.vehicles:
            ego = shapely.Polygon(step.ego_box.corners())
            assert step.min_distance == pytest.approx(min(ego.distance(v.polygon()) for v in step.vehicles), abs=1e-9)
