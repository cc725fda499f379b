"""The interaction filter on the recording ``log_fixture`` writes (a crossing pair and a follower), and
``riskplan scenario from-log``."""

from __future__ import annotations

import pytest
import yaml
from log_fixture import LOC, make_root
from typer.testing import CliRunner

from riskplan.cli import app
from riskplan.data.interaction import load_recording
from riskplan.errors import UserError
from riskplan.sim.log_scenario import Meeting, meetings, read_scenarios, scenarios_of


@pytest.fixture(scope="module")
def root(tmp_path_factory):
    return make_root(tmp_path_factory.mktemp("log"), numbers=("000", "001"), validation=("001",))


def test_crossing_cars_meet_and_the_follower_does_not(root):
    found = meetings(load_recording(root, LOC, "000"))
    # Car 1 (x = 50 + 10 t, y = 0) first comes within 1.5 m of car 2's path (x = 150) at x = 149 (t = 9.9 s);
    # car 2 (y = -68 + 8 t) is first within 1.5 m of that point at (150, -0.8), at t = 8.4 s. Car 2 first comes
    # within 1.5 m of car 1's path there too (y = -1.6 at 8.3 s is 1.6 m off), and car 1 first passes within 1.5 m
    # of (150, -0.8) at x = 149 (t = 9.9 s). Car 3 follows car 1 in its lane
    # (each one's earlier positions lie on the other's path) and reaches the crossing 4 s after car 2 (x = 149 at 12.4 s).
    assert found == [Meeting("1", "2", pytest.approx(9.9), pytest.approx(8.4)),
                     Meeting("2", "1", pytest.approx(8.4), pytest.approx(9.9))]


def test_scenarios_start_before_the_meeting(root):
    scenarios = scenarios_of(load_recording(root, LOC, "000"), LOC, "000", "tune", duration_s=8.0, lead_s=3.0)
    assert [(s.ego_id, s.start_s, s.duration_s) for s in scenarios] == [("2", 5.4, 8.0), ("1", 6.9, 8.0)]
    # a window past the end of the tracks (15 s) is left out
    late = scenarios_of(load_recording(root, LOC, "000"), LOC, "000", "tune", duration_s=8.2, lead_s=3.0)
    assert [s.ego_id for s in late] == ["2"]


def test_from_log_command_writes_the_scenarios_with_their_splits(root, tmp_path):
    out = tmp_path / "scenarios.yaml"
    result = CliRunner().invoke(app, ["scenario", "from-log", "--data", str(root), "--location", LOC, "--out",
                                      str(out)])
    assert result.exit_code == 0, result.output
    assert f"{LOC} test: 2" in result.output and f"{LOC} tune: 2" in result.output
    scenarios = read_scenarios(out)
    assert [(s.recording, s.split, s.ego_id) for s in scenarios] == [
        ("000", "tune", "2"), ("000", "tune", "1"), ("001", "test", "2"), ("001", "test", "1")]
    assert set(yaml.safe_load(out.read_text())["scenarios"][0]) == {"location", "recording", "ego_id", "start_s",
                                                                   "duration_s", "split"}


def test_a_broken_scenario_file_is_a_user_error(tmp_path):
    (tmp_path / "bad.yaml").write_text("scenarios: [{location: x}]\n")
    with pytest.raises(UserError, match="not a log scenario list"):
        read_scenarios(tmp_path / "bad.yaml")
