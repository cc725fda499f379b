"""Campaigns: a crash in the middle (a cell with a half-written episode line and missing episodes) is resumed
without repeating or losing episodes and gives the same tables; the comparison tests against hand values."""

from __future__ import annotations

import csv
import json
from pathlib import Path

import numpy as np
import pytest
from scipy import stats

from riskplan.experiments.campaign import run_campaign
from riskplan.experiments.metrics import CollisionSummary
from riskplan.experiments.report import comparisons
from riskplan.viz import campaign_figures
from tests.experiments.records_fixture import episode_line

CONFIGS = Path(__file__).resolve().parents[2] / "configs"

CAMPAIGN = """name: resume
scenarios: [left_turn]
seed: 7
episodes: 3
methods:
  - label: SUMO driver
    overrides: {planner: {name: sumo_driver}, time_limit_s: 9.0}
  - label: CSP + PDM-Closed
    overrides: {predictor: {name: csp}, planner: {name: pdm_closed}, time_limit_s: 9.0}
"""


def outcome_columns(path) -> list[list[str]]:
    """The table without its wall-time columns (solver, planner and predictor milliseconds differ per run)."""
    rows = list(csv.reader(path.open()))
    keep = [i for i, name in enumerate(rows[0]) if " ms" not in name]
    return [[row[i] for i in keep] for row in rows]


@pytest.mark.slow
def test_campaign_resumes_after_a_crash_with_identical_tables(tmp_path):
    path = tmp_path / "campaign.yaml"
    path.write_text(CAMPAIGN)
    out = tmp_path / "out"
    run_campaign(path, out, campaign_figures, show_progress=False)
    table = outcome_columns(out / "report" / "left_turn.csv")
    episodes = out / "runs" / "left_turn" / "csp_pdm_closed" / "episodes.jsonl"
    lines = episodes.read_text().splitlines(keepends=True)
    assert [json.loads(line)["seed"] for line in lines] == [7, 8, 9]
    # Crash: the second episode half written, the third never started; the report gone.
    episodes.write_text(lines[0] + lines[1][: len(lines[1]) // 2])
    for file in (out / "report").iterdir():
        file.unlink()
    run_campaign(path, out, campaign_figures, show_progress=False)
    again = episodes.read_text().splitlines()
    assert sorted(json.loads(line)["seed"] for line in again) == [7, 8, 9]  # nothing lost, nothing twice
    assert outcome_columns(out / "report" / "left_turn.csv") == table  # wall-time columns aside, the same table
    report = (out / "report" / "report.md").read_text()
    assert "p-values against SUMO driver" in report and "left_turn_speed.png" in report
    assert (out / "report" / "left_turn_sumo_driver_seed7.png").is_file()


@pytest.mark.slow
def test_a_campaign_on_two_workers_gives_the_serial_tables_free_flow_and_key_frames(tmp_path):
    """Episodes, free-flow runs and key-frame episodes are all jobs: on 2 worker processes they come back as the
    serial run writes them (the same table and free-flow time exactly, a key-frame strip each)."""
    import imageio.v3 as iio

    from riskplan.parallel import ParallelConfig

    path = tmp_path / "campaign.yaml"
    path.write_text(CAMPAIGN.replace("episodes: 3", "episodes: 2").split("  - label: CSP + PDM-Closed")[0])
    runs = {}
    for workers in (1, 2):
        out = tmp_path / f"workers{workers}"
        run_campaign(path, out, campaign_figures, ParallelConfig(workers=workers), show_progress=False)
        cell = out / "runs" / "left_turn" / "sumo_driver"
        runs[workers] = (outcome_columns(out / "report" / "left_turn.csv"), (cell / "free_flow.json").read_text(),
                         iio.imread(out / "report" / "left_turn_sumo_driver_seed7.png"))
    (table1, free1, frames1), (table2, free2, frames2) = runs[1], runs[2]
    assert table1 == table2 and free1 == free2
    assert json.loads(free1)["outcome"] == "success"
    # The same drawing to the pixel, also inside the full suite, where nuscenes-devkit (imported by other tests)
    # restyles matplotlib for the serial process but not for the fresh workers (riskplan/viz/style.py).
    assert np.array_equal(frames1, frames2)
    assert (frames1[..., :3] != 255).any(axis=-1).mean() > 0.2  # a drawing, not a blank strip


def test_comparisons_match_scipy_on_hand_counts():
    crash = CollisionSummary(other_id="x", t=1.0, x=0, y=0, ego_speed=1, other_speed=1, who_moved="both",
                             at_fault=True)
    ref = [episode_line(i, "success", 6.0 + 0.1 * i, 5.0) for i in range(10)]
    other = [episode_line(i, "collision", 2.0, 5.0).model_copy(update={"collision": crash}) for i in range(4)]
    other += [episode_line(i, "success", 7.0 + 0.2 * i, 5.0) for i in range(4, 10)]
    p = comparisons(ref, other)
    assert p["collisions"] == pytest.approx(stats.fisher_exact([[0, 10], [4, 6]]).pvalue)
    assert p["at_fault"] == p["collisions"] and p["success"] == p["collisions"]
    welch = stats.ttest_ind([7.0 + 0.2 * i for i in range(4, 10)], [6.0 + 0.1 * i for i in range(10)], equal_var=False)
    assert p["time"] == pytest.approx(welch.pvalue)
    assert 0.0 < p["collisions"] < 0.1  # 4 of 10 against none is a real difference at 10 %


def test_methods_subset_keeps_only_those_cells_and_a_kept_reference():
    from riskplan.experiments.campaign import load_campaign

    paper = CONFIGS / "campaign_paper.yaml"
    campaign, cells = load_campaign(paper, episodes=1, methods=["CSP + MPCC (IPOPT)", "CSP + MPCC"])
    assert [m.label for m in campaign.methods] == ["CSP + MPCC", "CSP + MPCC (IPOPT)"]  # the file's order
    assert campaign.reference_label == "CSP + MPCC"  # TRTP + MPCC, the file's reference, is not run
    assert sorted(cells) == sorted((s, m) for s in ("left_turn", "merge") for m in ("CSP + MPCC", "CSP + MPCC (IPOPT)"))
    assert cells[("merge", "CSP + MPCC (IPOPT)")].planner.solver.backend == "ipopt"
    assert cells[("merge", "CSP + MPCC")].planner.solver.backend == "acados"


def test_method_labels_with_commas_are_split_against_the_campaign_s_labels():
    from riskplan.experiments.campaign import split_labels

    known = ["TRTP + MPCC", "TRTP + MPCC, no crawl rule", "CSP + MPCC"]
    assert split_labels("TRTP + MPCC, no crawl rule", known) == ["TRTP + MPCC, no crawl rule"]
    assert split_labels("CSP + MPCC,TRTP + MPCC, no crawl rule", known) == ["CSP + MPCC", "TRTP + MPCC, no crawl rule"]
    assert split_labels("TRTP + MPCC,CSP + MPCC", known) == ["TRTP + MPCC", "CSP + MPCC"]
    assert split_labels("TRTP + MPCC, nope", known) == ["TRTP + MPCC", "nope"]  # the unknown one is left to report


def test_a_method_that_names_another_planner_replaces_the_planner_block_and_merges_the_rest():
    from riskplan.experiments.config import merge_overrides

    base = {"predictor": {"name": "trtp", "period_s": 0.1}, "planner": {"solver": {"backend": "acados"}}}
    other = merge_overrides(base, {"predictor": {"radius_m": 50.0}, "planner": {"name": "pdm_closed"}})
    assert other == {"predictor": {"name": "trtp", "period_s": 0.1, "radius_m": 50.0}, "planner": {"name": "pdm_closed"}}
    same = merge_overrides(base, {"planner": {"name": "mpcc", "max_modes": 4}})  # mpcc is the default name: merges
    assert same["planner"] == {"solver": {"backend": "acados"}, "name": "mpcc", "max_modes": 4}
    unnamed = merge_overrides({"planner": {"name": "gpir_st", "horizon_s": 6.0}}, {"planner": {"horizon_s": 8.0}})
    assert unnamed["planner"] == {"name": "gpir_st", "horizon_s": 8.0}
    assert base == {"predictor": {"name": "trtp", "period_s": 0.1}, "planner": {"solver": {"backend": "acados"}}}


@pytest.mark.parametrize("name", sorted(p.name for p in CONFIGS.glob("campaign_*.yaml")
                                         if "log_scenarios" not in p.read_text()))  # replay: test_log_campaign.py
def test_every_shipped_campaign_file_loads_with_valid_methods(name):
    from riskplan.experiments.campaign import load_campaign

    campaign, cells = load_campaign(CONFIGS / name, episodes=1)
    assert len(cells) == len(campaign.scenarios) * len(campaign.methods)
    if name == "campaign_paper.yaml":  # TRTP + PDM-Closed: simulate_trtp.yaml with its planner block replaced
        pdm, mpcc = cells[("merge", "TRTP + PDM-Closed")], cells[("merge", "TRTP + MPCC")]
        assert pdm.predictor == mpcc.predictor and pdm.planner.name == "pdm_closed"
    if name == "campaign_dense.yaml":  # one decision layer for every predictor: no method changes its settings
        layers = [cells[("merge_dense", m.label)].safety for m in campaign.methods[:3]]
        assert all(layer == layers[0] for layer in layers) and layers[0].enabled


def test_worker_memory_growth_is_measured_from_the_first_episode_of_the_last_cell_a_worker_met():
    from riskplan.experiments.report import worker_memory_table

    def line(i, scenario, method, rss):
        return episode_line(i, "success", 6.0, 5.0, scenario).model_copy(
            update={"method": method, "worker_pid": 7, "worker_rss_mb": rss, "worker_episodes": i + 1})

    # The worker meets its third cell only at its fifth episode (each new cell builds a planner: memory jumps).
    runs = [line(0, "merge", "A", 750.0), line(1, "merge", "A", 760.0), line(2, "merge", "A", 770.0),
            line(3, "merge", "B", 900.0), line(4, "left_turn", "A", 1000.0)]
    runs += [line(i, "left_turn", "A", 1000.0 + 2 * (i - 4)) for i in range(5, 10)]  # then +10 MB in 5 episodes
    cells: dict = {}
    for e in runs:
        cells.setdefault((e.scenario, e.method), []).append(e)
    row = worker_memory_table(cells).splitlines()[-1]
    assert row == "| 7 | 10 | 750 | 1000 | 1010 | +1.0 % over 5 episodes |"
