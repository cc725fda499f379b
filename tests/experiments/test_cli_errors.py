"""The closed-loop commands turn user mistakes into one line on stderr and exit code 2 (no traceback)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

RISKPLAN = Path(sys.executable).parent / "riskplan"

pytestmark = pytest.mark.slow  # each call starts a Python process


def run_cli(*args: str, cwd: Path) -> subprocess.CompletedProcess:
    return subprocess.run([str(RISKPLAN), *args], capture_output=True, text=True, cwd=cwd, timeout=120)


def assert_one_line_error(result: subprocess.CompletedProcess, *words: str) -> None:
    assert result.returncode == 2, result.stderr
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error:"), result.stderr
    assert "Traceback" not in result.stderr
    for word in words:
        assert word in lines[0]


@pytest.mark.parametrize(
    ("args", "words"),
    [
        (["simulate", "--scenario", "nope", "--out", "out"], ["unknown scenario 'nope'", "left_turn"]),
        (["simulate", "-p", "trtp", "--checkpoint", "gone.pt", "--out", "out"], ["checkpoint not found", "gone.pt"]),
        (["simulate", "--predictor", "magic", "--out", "out"], ["unknown predictor 'magic'", "csp"]),
        (["simulate", "--config", "bad.yaml", "--out", "out"], ["planner.q_rr"]),
        (["render", "--run", "no_such_run"], ["not a run folder"]),
        (["demo", "--scenario", "merge", "--scenario", "nope", "--out", "out"], ["unknown scenario 'nope'"]),
    ],
)
def test_user_errors_are_one_line(tmp_path, args, words):
    (tmp_path / "bad.yaml").write_text("planner:\n  q_rr: 3.0\n")
    assert_one_line_error(run_cli(*args, cwd=tmp_path), *words)
    assert not (tmp_path / "out").exists()  # nothing written for a run that could not start


CAMPAIGN = """name: t
scenarios: [{scenario}]
episodes: 1
methods:
  - label: A
    overrides: {{planner: {planner}}}
"""


@pytest.mark.parametrize(
    ("scenario", "planner", "extra", "words"),
    [
        ("left_turn", "{name: teleport}", [], ["method 'A'", "planner", "teleport"]),
        ("left_turn", "{name: pdm_closed, q_r: 3}", [], ["method 'A'", "planner.q_r"]),
        ("nowhere", "{name: mpcc}", [], ["unknown scenario 'nowhere'"]),
        ("left_turn", "{name: mpcc}", ["--ray-address", "127.0.0.1:1"], ["not reachable", "127.0.0.1:1"]),
        ("left_turn", "{name: mpcc}", ["--methods", "A,B"], ["--methods", "'B' not in the campaign"]),
    ],
)
def test_campaign_user_errors_are_one_line_and_write_nothing(tmp_path, scenario, planner, extra, words):
    (tmp_path / "c.yaml").write_text(CAMPAIGN.format(scenario=scenario, planner=planner))
    assert_one_line_error(run_cli("campaign", "-c", "c.yaml", "-o", "out", *extra, cwd=tmp_path), *words)
    assert not (tmp_path / "out").exists()
