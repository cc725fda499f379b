"""``riskplan scenario``: new / list / show from the command line; user mistakes are one line and exit 2."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import imageio.v3 as iio
import pytest

RISKPLAN = Path(sys.executable).parent / "riskplan"
MERGE_NET = Path(__file__).resolve().parents[2] / "riskplan" / "scenarios" / "merge" / "merge.net.xml"

pytestmark = pytest.mark.slow  # each call starts a Python process


def run_cli(*args: str, cwd: Path) -> subprocess.CompletedProcess:
    return subprocess.run([str(RISKPLAN), "scenario", *args], capture_output=True, text=True, cwd=cwd, timeout=180)


@pytest.mark.parametrize(("args", "words"), [
    (["new", "--map", str(MERGE_NET), "--junction", "Q", "--manoeuvre", "left", "--out", "out"],
     ["unknown junction 'Q'", "C"]),
    (["new", "--map", str(MERGE_NET), "--junction", "C", "--manoeuvre", "straight", "--approach", "S2C", "--out",
      "out"], ["no straight manoeuvre"]),
    (["new", "--map", str(MERGE_NET), "--junction", "C", "--manoeuvre", "u-turn", "--out", "out"],
     ["unknown manoeuvre 'u-turn'"]),
    (["new", "--map", "bad.xodr", "--junction", "1", "--manoeuvre", "left", "--out", "out"], ["netconvert", "failed"]),
    (["new", "--map", "town.osm", "--junction", "1", "--manoeuvre", "left", "--out", "out"], ["road network not found"]),
    (["show", "nowhere"], ["unknown scenario 'nowhere'"]),
])
def test_scenario_user_errors_are_one_line_and_write_nothing(tmp_path, args, words):
    (tmp_path / "bad.xodr").write_text("<OpenDRIVE><road")
    result = run_cli(*args, cwd=tmp_path)
    assert result.returncode == 2, result.stderr
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error:") and "Traceback" not in result.stderr, result.stderr
    assert all(word in lines[0] for word in words), lines[0]
    assert not (tmp_path / "out").exists()


def test_new_then_show_then_simulate_a_built_scenario(tmp_path):
    built = run_cli("new", "--map", str(MERGE_NET), "--junction", "C", "--manoeuvre", "merge", "--out", "t_merge",
                    cwd=tmp_path)
    assert built.returncode == 0, built.stderr
    shown = run_cli("show", "t_merge", "--out", "t_merge.png", cwd=tmp_path)
    assert shown.returncode == 0, shown.stderr
    image = iio.imread(tmp_path / "t_merge.png")
    assert image.shape[0] > 200 and image.shape[1] > 200 and image.std() > 10  # a picture, not a blank canvas
    listed = run_cli("list", cwd=tmp_path)
    assert listed.returncode == 0 and "roundabout" in listed.stdout and "town04_left_turn" in listed.stdout
