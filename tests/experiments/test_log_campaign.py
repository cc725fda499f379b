"""A replay campaign on the recording the test writes (``tests/sim/log_fixture.py``): 2 methods x 2 worlds x 2
scenarios (car 1 eastbound, car 2 northbound, each the ego in turn) plus the expert; a rerun runs only what is
missing; the report's numbers are recomputed here from the episode lines (Wilson and t intervals by their
formulas)."""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest
import yaml
from scipy import stats

from riskplan.errors import UserError
from riskplan.experiments import log_campaign
from riskplan.experiments.log_campaign import EXPERT_METHOD, chosen_scenarios, load_log_campaign, run_log_campaign
from riskplan.sim.log_scenario import LogScenario, write_scenarios
from tests.sim.log_fixture import LOC, make_root

WORLDS = ("non_reactive", "reactive")
METHODS = [{"label": "CSP + PDM-Closed", "overrides": {"predictor": {"name": "csp"}, "planner": {"name": "pdm_closed"}}},
           {"label": "IDM", "overrides": {"predictor": {"name": "csp"},
                                          "planner": {"name": "pdm_closed", "offsets_m": [0.0],
                                                      "speed_fractions": [1.0]}}}]
LABELS = ["CSP + PDM-Closed", "IDM", EXPERT_METHOD]
CELLS = {"CSP + PDM-Closed": "csp_pdm_closed", "IDM": "idm", EXPERT_METHOD: "expert_log"}


@pytest.fixture(scope="module")
def setup(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("replay")
    root = make_root(tmp, validation=("000",))
    scenarios = [LogScenario(location=LOC, recording="000", ego_id=ego, start_s=2.0, duration_s=6.0, split="test")
                 for ego in ("1", "2")]
    write_scenarios(scenarios + [scenarios[0].model_copy(update={"start_s": 0.0, "split": "tune"})],
                    tmp / "scenarios" / "cross.yaml")
    campaign = tmp / "campaign.yaml"
    campaign.write_text(yaml.safe_dump({"name": "test", "log_scenarios": str(tmp / "scenarios"), "split": "test",
                                        "worlds": list(WORLDS), "methods": METHODS}))
    return root, campaign, tmp


def _lines(out: Path) -> dict[tuple[str, str], list[str]]:
    return {(w, label): (out / "runs" / w / CELLS[label] / "episodes.jsonl").read_text().splitlines()
            for w in WORLDS for label in LABELS}


def _count_episodes(monkeypatch) -> list[str]:
    """The method labels of every episode run from now on."""
    calls: list[str] = []
    real = log_campaign.log_episode

    def counted(loop, scenario, expert_progress_m=None):
        calls.append(loop.config.method)
        return real(loop, scenario, expert_progress_m)

    monkeypatch.setattr(log_campaign, "log_episode", counted)
    return calls


def test_campaign_runs_resumes_and_reports_its_episodes(setup, monkeypatch, tmp_path):
    root, campaign, _ = setup
    out = tmp_path / "out"
    calls = _count_episodes(monkeypatch)
    run_log_campaign(campaign, out, str(root), scenarios=1, show_progress=False)  # the first scenario only
    assert len(calls) == 2 * 3
    first = _lines(out)
    assert all(len(lines) == 1 for lines in first.values())

    from typer.testing import CliRunner

    from riskplan.cli import app

    result = CliRunner().invoke(app, ["campaign", "--config", str(campaign), "--data", str(root), "--out", str(out),
                                      "--workers", "2", "-q"])  # in two worker processes (not counted here)
    assert result.exit_code == 0, result.output
    second = _lines(out)  # the second scenario's episodes added, the first's not run again
    assert all(len(second[k]) == 2 and second[k][0] == first[k][0] for k in second)

    run_log_campaign(campaign, out, str(root), show_progress=False)
    assert len(calls) == 6 and _lines(out) == second  # nothing left to run

    cell = out / "runs" / "reactive" / "idm" / "episodes.jsonl"  # one method episode lost: only it runs again,
    cell.write_text(second[("reactive", "IDM")][0] + "\n")  # against the stored expert's progress
    summary = run_log_campaign(campaign, out, str(root), show_progress=False)
    assert calls[6:] == ["IDM"]
    assert json.loads(cell.read_text().splitlines()[1])["expert_progress_m"] == pytest.approx(
        json.loads(second[("reactive", EXPERT_METHOD)][1])["expert_progress_m"])
    assert summary == json.loads((out / "report" / "summary.json").read_text())
    _check_report(summary, out)


Z = stats.norm.ppf(0.975)


def _wilson(k: int, n: int) -> tuple[float, float]:
    p = k / n
    centre = (p + Z * Z / (2 * n)) / (1 + Z * Z / n)
    half = Z * math.sqrt(p * (1 - p) / n + Z * Z / (4 * n * n)) / (1 + Z * Z / n)
    return centre - half, centre + half


def _t_interval(values: list[float]) -> tuple[float, float, float]:
    n, mean = len(values), sum(values) / len(values)
    s = math.sqrt(sum((v - mean) ** 2 for v in values) / (n - 1))
    half = stats.t.ppf(0.975, n - 1) * s / math.sqrt(n)
    return mean, mean - half, mean + half


def _check_report(summary: dict, out: Path) -> None:
    """Every row of summary.json against the episode lines of its cell, computed here."""
    for world in WORLDS:
        rows = {r["method"]: r for r in summary[world]}
        assert list(rows) == LABELS
        for label in LABELS:
            lines = [json.loads(x) for x in _lines(out)[(world, label)]]
            row, n = rows[label], len(lines)
            assert row["scenarios"] == n == 2
            scores = [e["nuplan"]["score"] for e in lines]
            mean, low, high = _t_interval(scores)
            assert row["score"]["mean"] == pytest.approx(mean)
            if low != high:
                assert (row["score"]["low"], row["score"]["high"]) == pytest.approx((low, high))
            assert row["progress"]["mean"] == pytest.approx(sum(e["nuplan"]["progress"] for e in lines) / n)
            flags = {"at_fault_collision": [bool(e["metrics"]["collision"] and e["metrics"]["collision"]["at_fault"])
                                            for e in lines],
                     "drivable_area": [e["nuplan"]["drivable_area"] == 1.0 for e in lines],
                     "ttc": [e["nuplan"]["ttc"] == 1.0 for e in lines],
                     "comfort": [e["nuplan"]["comfort"] == 1.0 for e in lines]}
            for column, values in flags.items():
                k = sum(values)
                assert row[column]["k"] == k and row[column]["n"] == n
                assert (row[column]["low"], row[column]["high"]) == pytest.approx(_wilson(k, n))
        # the expert drives its log: at the goal without a collision, the yardstick of progress (1 by definition)
        assert rows[EXPERT_METHOD]["progress"]["mean"] == 1.0
        assert rows[EXPERT_METHOD]["at_fault_collision"]["k"] == 0
    report = (out / "report" / "report.md").read_text()
    assert "## non_reactive" in report and "## reactive" in report


def test_scenarios_are_the_split_in_a_seeded_order(setup):
    _, campaign, _ = setup
    config, configs = load_log_campaign(campaign, data=str(setup[0]))
    assert [s.ego_id for s in chosen_scenarios(config)] in (["1", "2"], ["2", "1"])  # the tune one left out
    assert set(configs) == set(LABELS)
    tune = chosen_scenarios(config.model_copy(update={"split": "tune"}))
    assert [(s.ego_id, s.start_s) for s in tune] == [("1", 0.0)]
    assert len(chosen_scenarios(config.model_copy(update={"per_location": 1}))) == 1


def test_a_campaign_without_its_data_is_a_user_error(setup, tmp_path):
    _, campaign, _ = setup
    with pytest.raises(UserError, match="--data"):
        load_log_campaign(campaign)
    with pytest.raises(UserError, match="recorded_trackfiles"):
        load_log_campaign(campaign, data=str(tmp_path))


def test_the_shipped_replay_campaign_loads_with_valid_methods(setup):
    config, configs = load_log_campaign(Path(__file__).parents[2] / "configs" / "campaign_replay.yaml",
                                        data=str(setup[0]))
    assert config.split == "test" and config.worlds == list(WORLDS) and config.reference_label == "TRTP + MPCC"
    trtp = configs["TRTP + MPCC"]
    assert trtp.predictor.name == "trtp" and trtp.predictor.checkpoint == "riskplan/checkpoints/trtp_sumo.pt"
    assert configs["CSP + PDM-Closed"].planner.name == "pdm_closed" and configs["CSP + GPIR s-t"].planner.name == \
        "gpir_st"
    assert configs["IDM"].planner.offsets_m == (0.0,) and configs["IDM"].planner.speed_fractions == (1.0,)
    assert configs[EXPERT_METHOD].planner.name == "sumo_driver"
