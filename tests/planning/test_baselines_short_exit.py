"""PDM-Closed and GPIR's s-t planner on a goal near the end of a short exit lane that ends at the map's edge (the
net of the SUMO driver's short-exit test): both drive through the goal instead of standing short of it. PDM-Closed
scored every proposal that would leave the cut-off road within its 4 s horizon as off the drivable area, so it
crawled on its slowest proposal and timed out."""

from __future__ import annotations

import pytest
import yaml

from riskplan.experiments.closed_loop import ClosedLoop
from riskplan.experiments.config import SimulationConfig
from tests.sim.test_sumo_driver_route import EXIT_LENGTH, short_exit_scenario


@pytest.mark.parametrize("planner", ["pdm_closed", "gpir_st"])
@pytest.mark.parametrize("goal_m", [6.0, EXIT_LENGTH - 1.0])  # the SUMO driver test's goal; the builder's shortest
def test_a_baseline_drives_through_a_goal_near_the_end_of_a_dead_end_exit(tmp_path, planner, goal_m):
    spec = short_exit_scenario(tmp_path, road_goes_on=False)
    path = spec.net_path.parent / "scenario.yaml"
    scenario = yaml.safe_load(path.read_text())
    scenario["goal"]["distance"] = goal_m
    path.write_text(yaml.safe_dump(scenario))
    config = SimulationConfig(scenario=str(path), predictor={"name": "csp"}, planner={"name": planner})
    loop = ClosedLoop(config)
    record = loop.run(1000)
    assert record.outcome == "success"
    # The rear axle goal_m along the straight westward exit (it starts at x = -7.2), within one step's travel.
    start_x = -7.2
    x, y, _, _, v = record.final_ego_state
    assert start_x - x == pytest.approx(goal_m, abs=v * loop.spec.dt + 0.3)
    assert abs(y - 1.6) < 1.2  # on the exit lane (centre y = 1.6, 3.2 m wide)
    # A lone ego 40 m before the stop line at 5 m/s: about 61 m to drive at up to 10 m/s, not a crawl (the
    # SUMO driver takes 7.7 s).
    assert record.t_end < 10.0
