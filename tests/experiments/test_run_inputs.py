"""Run folders that cannot mix: ``run.json`` holds the sha256 of the checkpoint, the scenario files and the config,
a resumption with other bytes is refused; writes are atomic; a failed start leaves nothing; unreadable episode
lines are repaired on request; campaign run folders stay under ``OUT``."""

from __future__ import annotations

import hashlib
import json
import os
import shutil
from pathlib import Path

import pytest

from riskplan.errors import UserError
from riskplan.experiments.campaign import CampaignConfig, cell_folders
from riskplan.experiments.config import SimulationConfig
from riskplan.experiments.results import RunFolder, scenario_names
from riskplan.io import atomic_write_text, check_output_folder
from riskplan.sim.scenario import SCENARIO_ROOT

from .records_fixture import episode_line


def sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def trtp(checkpoint: str, **keys) -> SimulationConfig:
    predictor = {"name": "trtp", "checkpoint": checkpoint}
    return SimulationConfig(**{"scenario": "merge", "episodes": 2, **keys}, predictor=predictor)


def test_run_json_records_the_sha256_of_checkpoint_and_scenario_files(tmp_path):
    (tmp_path / "model.pt").write_bytes(b"weights v1")
    RunFolder(tmp_path / "run").start(trtp(str(tmp_path / "model.pt")))
    inputs = json.loads((tmp_path / "run" / "run.json").read_text())["inputs"]
    assert inputs["checkpoint"] == {"path": str(tmp_path / "model.pt"),
                                    "sha256": hashlib.sha256(b"weights v1").hexdigest()}
    files = inputs["scenario"]["files"]
    assert files == {"yaml": str(SCENARIO_ROOT / "merge" / "scenario.yaml"), "net": str(SCENARIO_ROOT / "merge" /
                                                                                        "merge.net.xml")}
    digests = {"yaml": sha256(Path(files["yaml"])), "net": sha256(Path(files["net"]))}
    expected = hashlib.sha256(json.dumps(digests, sort_keys=True, separators=(",", ":")).encode()).hexdigest()
    assert inputs["scenario"]["sha256"] == expected and len(inputs["config"]["sha256"]) == 64


def test_csp_runs_record_no_checkpoint(tmp_path):
    RunFolder(tmp_path / "run").start(SimulationConfig(scenario="merge"))
    assert "checkpoint" not in json.loads((tmp_path / "run" / "run.json").read_text())["inputs"]


def test_resuming_from_another_folder_with_another_model_is_refused(tmp_path, monkeypatch):
    for name, weights in (("a", b"model A"), ("b", b"model B")):
        (tmp_path / name).mkdir()
        (tmp_path / name / "model.pt").write_bytes(weights)
    run = tmp_path / "run"
    monkeypatch.chdir(tmp_path / "a")
    RunFolder(run).start(trtp("model.pt"))
    RunFolder(run).start(trtp("model.pt", episodes=5))  # same bytes: a resumption
    monkeypatch.chdir(tmp_path / "b")  # the same relative path names another file
    refused = r"another checkpoint \(.*a/model.pt, sha256 .* -> .*b/model.pt, sha256 .*use a new --out or delete"
    with pytest.raises(UserError, match=refused):
        RunFolder(run).start(trtp("model.pt"))


def test_a_scenario_edited_in_place_is_refused(tmp_path):
    scenario = tmp_path / "my_merge"
    shutil.copytree(SCENARIO_ROOT / "merge", scenario)
    config = SimulationConfig(scenario=str(scenario), episodes=2)
    folder = RunFolder(tmp_path / "run")
    folder.start(config)
    folder.append(episode_line(0, "success", 7.0, 4.0))
    original = (scenario / "scenario.yaml").read_text()
    (scenario / "scenario.yaml").write_text(original + "# edited\n")
    with pytest.raises(UserError, match="another scenario .*use a new --out or delete the folder"):
        folder.start(config)
    (scenario / "scenario.yaml").write_text(original)
    folder.start(config)  # the same bytes again: a resumption
    with (scenario / "merge.net.xml").open("a") as fh:
        fh.write("<!-- edited -->\n")
    with pytest.raises(UserError, match="another scenario"):
        folder.start(config)
    assert folder.done_seeds() == {0}


def test_a_failed_start_writes_nothing(tmp_path):
    with pytest.raises(UserError, match="checkpoint not found"):
        RunFolder(tmp_path / "run").start(trtp(str(tmp_path / "missing.pt")))
    with pytest.raises(UserError, match="unknown scenario"):
        RunFolder(tmp_path / "run").start(SimulationConfig(scenario="nowhere"))
    assert list(tmp_path.iterdir()) == []


def test_unreadable_lines_are_moved_aside_by_repair_and_their_seeds_run_again(tmp_path):
    config = SimulationConfig(scenario="merge", episodes=4)
    folder = RunFolder(tmp_path / "run")
    folder.start(config)
    lines = [episode_line(s, "success", 7.0 + s, 4.0).model_dump_json() + "\n" for s in range(4)]
    half = lines[3][: len(lines[3]) // 2]
    folder.episodes_path.write_text(lines[0] + "garbage\n" + lines[2] + half)  # seed 1 garbled, seed 3 cut off
    with pytest.raises(UserError, match=r"episodes.jsonl:2 .*--repair"):
        folder.start(config)
    folder.start(config, repair=True)
    assert (tmp_path / "run" / "episodes.jsonl.bad").read_text() == "garbage\n"
    assert folder.episodes_path.read_text() == lines[0] + lines[2]  # the cut-off last line dropped, as on resume
    assert folder.done_seeds() == {0, 2}


def test_atomic_write_keeps_the_old_file_when_the_write_fails(tmp_path, monkeypatch):
    target = tmp_path / "summary.md"
    atomic_write_text(target, "old\n")

    def fail(*_):
        raise OSError("disk full")

    monkeypatch.setattr(os, "replace", fail)
    with pytest.raises(OSError):
        atomic_write_text(target, "new\n")
    assert target.read_text() == "old\n" and [p.name for p in tmp_path.iterdir()] == ["summary.md"]


def test_output_folder_check(tmp_path):
    (tmp_path / "f").write_text("")
    assert check_output_folder(tmp_path / "new" / "deeper") == tmp_path / "new" / "deeper"
    assert not (tmp_path / "new").exists()
    with pytest.raises(UserError, match="is a file"):
        check_output_folder(tmp_path / "f")
    with pytest.raises(UserError, match="so no folder can be made below it"):
        check_output_folder(tmp_path / "f" / "x")


def test_scenario_names_are_distinct_and_inside_the_output_folder(tmp_path):
    (tmp_path / "a" / "turn").mkdir(parents=True)
    (tmp_path / "b" / "turn").mkdir(parents=True)
    (tmp_path / "b" / "turn" / "scenario.yaml").write_text("")
    scenarios = ["merge", str(tmp_path / "a" / "turn"), str(tmp_path / "b" / "turn" / "scenario.yaml"),
                 str(tmp_path / "merge.yaml"), "/abs/Left Turn.yml"]
    assert scenario_names(scenarios) == {"merge": "merge", scenarios[1]: "turn", scenarios[2]: "turn_2",
                                         scenarios[3]: "merge_2", scenarios[4]: "left_turn"}
    campaign = CampaignConfig(scenarios=scenarios, methods=[{"label": "CSP + MPCC"}])
    cells = {(s, "CSP + MPCC"): SimulationConfig(scenario=s) for s in scenarios}
    out = tmp_path / "out"
    folders = cell_folders(out, campaign, cells)
    assert {f.path.relative_to(out / "runs").as_posix() for f in folders.values()} == {
        "merge/csp_mpcc", "turn/csp_mpcc", "turn_2/csp_mpcc", "merge_2/csp_mpcc", "left_turn/csp_mpcc"}
