"""Episodes in the log-replay world on the recording the test writes (``tests/sim/log_fixture.py``): the expert
drives its log to the goal; a planner's episode gives the same records as a SUMO episode."""

from __future__ import annotations

import pytest

from riskplan.config import load_config
from riskplan.experiments.config import SimulationConfig
from riskplan.experiments.log_closed_loop import (
    EXPERT_METHOD,
    LogClosedLoop,
    expert_config,
    log_episode,
)
from riskplan.sim.log_scenario import LogScenario
from tests.sim.log_fixture import LOC, make_root

SCENARIO = LogScenario(location=LOC, recording="000", ego_id="1", start_s=2.0, duration_s=8.0)


@pytest.fixture(scope="module")
def root(tmp_path_factory):
    return make_root(tmp_path_factory.mktemp("log"))


@pytest.mark.parametrize("mode", ["non_reactive", "reactive"])
def test_expert_drives_its_log_to_the_goal(root, mode):
    loop = LogClosedLoop(expert_config(SimulationConfig()), root, mode)
    episode, _ = log_episode(loop, SCENARIO)
    m = episode.metrics
    assert m.method == EXPERT_METHOD and m.outcome == "success" and m.time_s == pytest.approx(8.0)
    assert m.distance_m == pytest.approx(80.0, abs=1e-6)  # 10 m/s for 8 s
    assert m.steps == 160 and m.collision is None and m.comfortable
    # on its lane's centre, at 10 m/s under the 50 km/h default limit, nothing within 0.95 s: a perfect score
    assert episode.nuplan.score == 1.0 and episode.expert_progress_m == pytest.approx(80.0, abs=0.5)


def test_a_planner_episode_is_recorded_like_a_sumo_one(root):
    config = load_config(SimulationConfig, None, {"planner": {"name": "pdm_closed"}})
    episode, record = log_episode(LogClosedLoop(config, root, "reactive"), SCENARIO, expert_progress_m=80.0)
    m = episode.metrics
    assert m.method == "CSP + PDM-Closed" and m.scenario == SCENARIO.name
    assert m.outcome in ("success", "timeout") and m.collision is None
    assert m.distance_m > 40.0 and len(record.steps) == m.steps
    assert 0.0 < episode.nuplan.progress <= 1.0 and episode.nuplan.no_at_fault_collision == 1.0


def test_simulate_log_command_runs_the_expert_and_the_planner(root, tmp_path):
    from typer.testing import CliRunner

    from riskplan.cli import app
    from riskplan.errors import UserError
    from riskplan.sim.log_scenario import write_scenarios

    scenarios = write_scenarios([SCENARIO.model_copy(update={"split": "test"})], tmp_path / "scenarios.yaml")
    (tmp_path / "pdm.yaml").write_text("planner:\n  name: pdm_closed\n")
    result = CliRunner().invoke(app, ["simulate-log", "--scenarios", str(scenarios), "--data", str(root), "--out",
                                      str(tmp_path / "run"), "--world", "non_reactive", "--config",
                                      str(tmp_path / "pdm.yaml")])
    assert result.exit_code == 0, result.output
    lines = (tmp_path / "run" / "episodes.jsonl").read_text().splitlines()
    assert len(lines) == 2 and EXPERT_METHOD in lines[0] and "CSP + PDM-Closed" in lines[1]
    assert "nuPlan scores" in result.output
    bad = CliRunner().invoke(app, ["simulate-log", "--scenarios", str(scenarios), "--data", str(root), "--out",
                                   str(tmp_path / "run"), "--world", "sideways"])
    assert isinstance(bad.exception, UserError) and "unknown world" in str(bad.exception)
