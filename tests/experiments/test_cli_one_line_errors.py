"""Inputs that used to end in a traceback: each is one ``error:`` line on stderr and exit code 2 through
``riskplan.cli.main`` (run in this process), and nothing is left in the output folder."""

from __future__ import annotations

import os
import sys

import pytest

from riskplan.cli import main
from riskplan.experiments.config import SimulationConfig
from riskplan.experiments.predictors import DEFAULT_TRTP_CHECKPOINT
from riskplan.experiments.results import RunFolder

from .records_fixture import episode_line

CAMPAIGN = """name: t
scenarios: [merge]
episodes: 1
methods:
  - label: A
    overrides: {predictor: {name: csp}}
"""


def run_main(monkeypatch, capsys, *args: str) -> tuple[int, list[str]]:
    """Exit code and stderr lines of ``riskplan ARGS``."""
    monkeypatch.setattr(sys, "argv", ["riskplan", *args])
    with pytest.raises(SystemExit) as exit_:
        main()
    return exit_.value.code, capsys.readouterr().err.strip().splitlines()


def assert_one_line_error(code: int, lines: list[str], *words: str) -> None:
    assert code == 2, lines
    assert len(lines) == 1 and lines[0].startswith("error:"), lines
    for word in words:
        assert word in lines[0], lines[0]


@pytest.fixture
def workdir(tmp_path, monkeypatch):
    """A working folder with a file ``afile``, a campaign ``c.yaml`` and a run folder ``run`` (one episode)."""
    monkeypatch.chdir(tmp_path)
    (tmp_path / "afile").write_text("not a folder\n")
    (tmp_path / "c.yaml").write_text(CAMPAIGN)
    folder = RunFolder(tmp_path / "run")
    folder.start(SimulationConfig(scenario="merge", episodes=1, seed=0))
    folder.append(episode_line(0, "success", 7.0, 4.0))
    return tmp_path


WRITING_COMMANDS = {
    "simulate": ["simulate", "-s", "merge", "-n", "1", "--out"],
    "render": ["render", "--run", "run", "--out"],
    "demo": ["demo", "-s", "merge", "-p", "csp", "--out"],
    "campaign": ["campaign", "-c", "c.yaml", "--out"],
    "train": ["train", "--data", "no_data", "--out"],
    "eval-prediction": ["eval-prediction", "--data", "no_data", "--out"],
    "data build": ["data", "build", "--source", "sumo", "--out"],
    "scenario new": ["scenario", "new", "--map", "m.net.xml", "--junction", "J", "--manoeuvre", "left", "--out"],
}


@pytest.mark.parametrize("command", sorted(WRITING_COMMANDS))
@pytest.mark.parametrize(("out", "words"), [("afile", ["afile is a file"]),
                                            ("afile/sub", ["afile/sub", "afile is a file, so no folder"])])
def test_an_output_folder_that_cannot_be_made_is_one_line(workdir, monkeypatch, capsys, command, out, words):
    code, lines = run_main(monkeypatch, capsys, *WRITING_COMMANDS[command], out)
    assert_one_line_error(code, lines, *words)
    assert (workdir / "afile").read_text() == "not a folder\n"


def test_an_unwritable_output_folder_is_one_line(workdir, monkeypatch, capsys):
    """A folder without write permission; as root (who passes permission checks) a read-only file system."""
    locked = workdir / "locked"
    locked.mkdir(mode=0o500)
    out = "/sys/riskplan-run" if os.geteuid() == 0 else "locked/run"
    code, lines = run_main(monkeypatch, capsys, "simulate", "-s", "merge", "--out", out)
    assert_one_line_error(code, lines, "is not writable")


def test_a_config_that_is_not_utf8_is_one_line(workdir, monkeypatch, capsys):
    (workdir / "latin1.yaml").write_bytes("seed: 3  # caf\u00e9\n".encode("latin-1"))
    code, lines = run_main(monkeypatch, capsys, "simulate", "--config", "latin1.yaml", "--out", "out")
    assert_one_line_error(code, lines, "latin1.yaml is not UTF-8", f"byte {len(b'seed: 3  # caf')} is 0xe9")
    assert not (workdir / "out").exists()


def test_a_checkpoint_without_sample_config_is_one_line(workdir, monkeypatch, capsys):
    import torch

    record = torch.load(DEFAULT_TRTP_CHECKPOINT, map_location="cpu", weights_only=True)
    del record["sample_config"]
    torch.save(record, workdir / "no_grid.pt")
    code, lines = run_main(monkeypatch, capsys, "simulate", "-p", "trtp", "--checkpoint", "no_grid.pt", "--out", "out")
    assert_one_line_error(code, lines, "no_grid.pt has no sample_config")
    assert not (workdir / "out").exists()


@pytest.mark.parametrize("command", [["campaign", "-c", "c.yaml"], ["eval-prediction", "--data", "no_data"]])
def test_methods_naming_no_method_is_one_line(workdir, monkeypatch, capsys, command):
    code, lines = run_main(monkeypatch, capsys, *command, "--methods", ",,", "--out", "out")
    assert_one_line_error(code, lines, "method")
    assert not (workdir / "out").exists()


def test_scenario_new_with_a_negative_approach_is_one_line(workdir, monkeypatch, capsys):
    args = [*WRITING_COMMANDS["scenario new"], "new_scenario", "--approach-m", "-10"]
    code, lines = run_main(monkeypatch, capsys, *args)
    assert_one_line_error(code, lines, "approach_m", "greater than 5")
    assert not (workdir / "new_scenario").exists()


def test_a_corrupt_middle_episode_line_names_file_line_and_repair(workdir, monkeypatch, capsys):
    episodes = workdir / "run" / "episodes.jsonl"
    good = episodes.read_text()
    episodes.write_text('{"seed": 1, "garbled\n' + good)
    for args in (["simulate", "-s", "merge", "-n", "1", "--seed", "0", "--out", "run"], ["render", "--run", "run"]):
        code, lines = run_main(monkeypatch, capsys, *args)
        assert_one_line_error(code, lines, "episodes.jsonl:1 ", "--repair", "episodes.jsonl.bad")
    assert episodes.read_text() == '{"seed": 1, "garbled\n' + good  # nothing changed without --repair


def test_a_compile_flag_gcc_rejects_is_one_line_naming_it(workdir, monkeypatch, capsys):
    from riskplan.planning.mpcc.acados_package import acados_available

    if not acados_available():
        pytest.skip("comma-deps-acados is not installed")
    import yaml

    solver = {"backend": "acados", "cache_dir": str(workdir / "cache"), "acados": {"compile_flags": "-fno-such-flag"}}
    (workdir / "acados.yaml").write_text(yaml.safe_dump({"planner": {"solver": solver}}))
    code, lines = run_main(monkeypatch, capsys, "simulate", "-s", "merge", "-n", "1", "--config", "acados.yaml",
                           "--out", "out")
    assert_one_line_error(code, lines, "compile_flags '-fno-such-flag'", "unrecognized command-line option")
    assert not (workdir / "out").exists()
