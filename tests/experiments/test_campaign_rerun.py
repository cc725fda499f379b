"""A campaign's ``rerun`` block: one left-turn cell, two 1 s episodes, the Rerun recording of one seed written to
the cell's ``rerun/seed_<n>.rrd`` and read back (every step of the episode on the timeline, every vehicle of the
episode with a box and a track, predictions of CSP, the plan), skipped when it is there, one-line errors for a
seed outside the campaign, an unknown method and a missing rerun-sdk."""

from __future__ import annotations

import sys
from datetime import timedelta

import pytest

from riskplan.errors import UserError
from riskplan.experiments.campaign import load_campaign, run_campaign
from riskplan.viz import campaign_figures
from tests.viz.test_rerun_log import _read, _times

CAMPAIGN = """name: rerun
scenarios: [left_turn]
seed: 1000
episodes: 2
methods:
  - label: CSP + PDM-Closed
    overrides: {predictor: {name: csp}, planner: {name: pdm_closed}, time_limit_s: 1.0}
rerun: {seeds: [1001]}
"""
DT = 0.05  # the scenarios' step (ScenarioSpec's default, not set by left_turn)


@pytest.mark.slow
def test_a_campaign_writes_the_rerun_recording_of_a_chosen_seed_and_skips_it_when_there(tmp_path):
    pytest.importorskip("rerun")
    from riskplan.experiments.closed_loop import ClosedLoop

    path = tmp_path / "campaign.yaml"
    path.write_text(CAMPAIGN)
    out = tmp_path / "out"
    run_campaign(path, out, campaign_figures, show_progress=False)
    cell = out / "runs" / "left_turn" / "csp_pdm_closed"
    assert sorted(p.name for p in (cell / "rerun").iterdir()) == ["seed_1001.rrd"]  # only the chosen seed
    chunks = _read(cell / "rerun" / "seed_1001.rrd")
    # 1 s at 0.05 s: steps at 0, 0.05, ..., 0.95 (the episode ends at its time limit, 1 s).
    steps = [timedelta(seconds=round(DT * k, 2)) for k in range(20)]
    assert [timedelta(seconds=round(t.total_seconds(), 2)) for t in _times(chunks["/ego/box"], "sim_time")] == steps
    assert {"/map/lanes", "/map/road", "/map/reference", "/ego/track", "/ego/plan", "/state/status"} <= set(chunks)
    _, cells = load_campaign(path)
    record = ClosedLoop(cells[("left_turn", "CSP + PDM-Closed")]).run(1001, keep_details=True)  # the same episode
    seen = {box.id for step in record.steps for box in step.vehicles}
    predicted = {aid for step in record.steps for aid in step.predictions}
    assert seen and predicted  # traffic in view within the first second
    vehicles = {e.split("/")[2] for e in chunks if e.startswith("/vehicles/")}
    assert vehicles == seen
    assert {e.split("/")[2] for e in chunks if e.startswith("/predictions/")} == predicted
    # Resumed: the recording is not made again.
    stamp = (cell / "rerun" / "seed_1001.rrd").stat().st_mtime_ns
    run_campaign(path, out, campaign_figures, show_progress=False)
    assert (cell / "rerun" / "seed_1001.rrd").stat().st_mtime_ns == stamp


@pytest.mark.parametrize(("block", "words"), [
    ("rerun: {seeds: [1001, 1002]}", ["rerun seeds [1002] are not seeds of the campaign (1000-1001)"]),
    ("rerun: {seeds: [1000], methods: [MPCC]}", ["rerun methods ['MPCC'] are not method labels"]),
])
def test_bad_rerun_blocks_are_one_line(tmp_path, block, words):
    path = tmp_path / "campaign.yaml"
    path.write_text(CAMPAIGN.replace("rerun: {seeds: [1001]}", block))
    with pytest.raises(UserError) as error:
        load_campaign(path)
    assert "\n" not in str(error.value) and all(w in str(error.value) for w in words)


def test_episodes_given_on_the_command_line_set_the_range_the_seeds_must_lie_in(tmp_path):
    path = tmp_path / "campaign.yaml"
    path.write_text(CAMPAIGN)
    with pytest.raises(UserError, match=r"rerun seeds \[1001\] are not seeds of the campaign \(1000-1000\)"):
        load_campaign(path, episodes=1)


def test_a_rerun_block_without_rerun_sdk_is_one_line_before_anything_runs(tmp_path, monkeypatch):
    monkeypatch.setitem(sys.modules, "rerun", None)  # importing it now fails
    path = tmp_path / "campaign.yaml"
    path.write_text(CAMPAIGN)
    with pytest.raises(UserError, match="rerun-sdk"):
        run_campaign(path, tmp_path / "out", campaign_figures, show_progress=False)
    assert not (tmp_path / "out").exists()
