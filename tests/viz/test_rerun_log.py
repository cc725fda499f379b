"""The Rerun writer: a hand-built three-step episode written to an .rrd and read back chunk by chunk (entity paths,
the sim_time values, the risk cells above the floor, mode labels, clears of vehicles that left)."""

from __future__ import annotations

import sys
from datetime import timedelta

import numpy as np
import pytest

from riskplan.errors import UserError
from riskplan.viz.rerun_log import HEIGHTS, RISK_COLOURS, risk_colours, write_rrd

BOX = np.array([[2.0, 1.0], [-2.0, 1.0], [-2.0, -1.0], [2.0, -1.0]])  # corners of a 4 m x 2 m box at the origin
TIMES = (0.0, 0.1, 0.25)
RISK = np.array([[0.0, 0.5, 1.0], [0.005, 0.02, 0.0]])  # rows at y = 0, 1; columns at x = 10, 11, 12


def _episode() -> dict:
    steps = []
    for k, t in enumerate(TIMES):
        here = k < 2  # the vehicle "car.1" and its prediction are gone at the last step
        steps.append({
            "t": t,
            "ego": BOX + [k, 0.0],
            "vehicles": {"car.1": BOX + [20.0, 3.0]} if here else {},
            "modes": {"car.1": (np.zeros((2, 4, 2)), np.array([0.7, 0.3]))} if here else {},
            "plan": np.column_stack([np.arange(5.0), np.zeros(5)]) if k != 1 else None,
            "risk": RISK,
            "status": ("solved", "yield", "yield")[k],
            "scalars": {"speed_mps": 2.0 * k, "ttc_s": float("inf") if k == 1 else 3.0},
        })  # fmt: skip
    return {"name": "hand-built", "lanes": {"a": np.array([[0.0, 0.0], [30.0, 0.0]])},
            "road": [np.array([[0.0, -2.0], [30.0, -2.0], [30.0, 2.0], [0.0, 2.0], [0.0, -2.0]])],
            "reference": np.array([[0.0, 0.0], [30.0, 0.0]]), "risk_xs": np.array([10.0, 11.0, 12.0]),
            "risk_ys": np.array([0.0, 1.0]), "steps": steps}  # fmt: skip


def _read(path) -> dict[str, list]:
    """Entity path -> the record batches of its chunks."""
    from rerun.chunk import RrdReader

    chunks: dict[str, list] = {}
    for chunk in RrdReader(path).stream().to_chunks():
        chunks.setdefault(chunk.entity_path, []).append(chunk.to_record_batch())
    return chunks


def _times(batches, column: str) -> list[timedelta]:
    """sim_time of the rows of ``batches`` that hold ``column``."""
    return sorted(t for b in batches if column in b.schema.names for t in b.column("sim_time").to_pylist())


def _column(batches, column: str) -> list:
    return [v for b in batches if column in b.schema.names for v in b.column(column).to_pylist()]


def test_episode_round_trips_through_an_rrd(tmp_path):
    pytest.importorskip("rerun")
    path = write_rrd(_episode(), tmp_path / "out" / "episode.rrd")
    chunks = _read(path)
    static = {"/", "/map/lanes", "/map/road", "/map/reference", "/ego/track", "/vehicles/car.1/track"}  # "/": axes
    timed = {"/ego/box", "/ego/plan", "/vehicles/car.1/box", "/predictions/car.1", "/risk/field", "/state/status",
             "/state/speed_mps", "/state/ttc_s"}  # fmt: skip
    assert set(chunks) - {"/__properties"} == static | timed
    for entity in static:
        assert all("sim_time" not in b.schema.names for b in chunks[entity]), entity
    assert _column(chunks["/"], "ViewCoordinates:xyz") == [[[3, 5, 1]]]  # x right, y forward, z up (Rerun's codes)
    seconds = [timedelta(seconds=t) for t in TIMES]
    for entity in ("/ego/box", "/risk/field", "/state/status", "/state/speed_mps"):
        assert _times(chunks[entity], "sim_time") == seconds, entity
    assert _times(chunks["/ego/plan"], "LineStrips3D:strips") == [seconds[0], seconds[2]]
    assert _times(chunks["/ego/plan"], "Clear:is_recursive") == [seconds[1]]  # no plan at the middle step
    assert _times(chunks["/vehicles/car.1/box"], "LineStrips3D:strips") == seconds[:2]
    assert _times(chunks["/vehicles/car.1/box"], "Clear:is_recursive") == [seconds[2]]
    assert _times(chunks["/predictions/car.1"], "Clear:is_recursive") == [seconds[2]]
    assert _times(chunks["/state/ttc_s"], "Scalars:scalars") == [seconds[0], seconds[2]]  # inf is left out
    assert _column(chunks["/state/speed_mps"], "Scalars:scalars") == [[0.0], [2.0], [4.0]]
    assert _column(chunks["/state/status"], "TextLog:text") == [["solved"], ["yield"], ["yield"]]
    assert _column(chunks["/predictions/car.1"], "LineStrips3D:labels") == [["p=0.70", "p=0.30"]] * 2
    # Cells at or above 0.01: (11, 0) 0.5, (12, 0) 1.0, (11, 1) 0.02; on the ground plane at the risk layer.
    positions = np.array(_column(chunks["/risk/field"], "Points3D:positions"))
    np.testing.assert_allclose(positions[..., :2], [[[11.0, 0.0], [12.0, 0.0], [11.0, 1.0]]] * 3)
    np.testing.assert_allclose(positions[..., 2], HEIGHTS["risk"], rtol=1e-6)
    track = np.array(_column(chunks["/ego/track"], "LineStrips3D:strips"))
    np.testing.assert_allclose(track[..., :2], [[[[0.0, 0.0], [1.0, 0.0], [2.0, 0.0]]]])  # box centres
    box = np.array(_column(chunks["/vehicles/car.1/box"], "LineStrips3D:strips")[0][0])  # closed outline
    np.testing.assert_allclose(box[:, :2], np.vstack([BOX, BOX[:1]]) + [20.0, 3.0])
    assert _column(chunks["/vehicles/car.1/box"], "LineStrips3D:labels") == [["car.1"]] * 2


def test_risk_colours_span_the_scale():
    rgba = risk_colours(np.array([0.0, 1.0, 5.0]))
    assert rgba.dtype == np.uint8
    np.testing.assert_array_equal(rgba, RISK_COLOURS[[0, -1, -1]])  # clipped above RISK_MAX = 1


def test_missing_rerun_is_a_user_error(tmp_path, monkeypatch):
    monkeypatch.setitem(sys.modules, "rerun", None)  # importing it now raises ImportError
    with pytest.raises(UserError, match="rerun-sdk"):
        write_rrd(_episode(), tmp_path / "episode.rrd")


def test_render_checks_for_rerun_before_it_re_simulates(tmp_path, monkeypatch):
    from typer.testing import CliRunner

    from riskplan.cli import app

    monkeypatch.setitem(sys.modules, "rerun", None)
    result = CliRunner().invoke(app, ["render", "--run", str(tmp_path / "no_such_run"), "--rerun"])
    assert isinstance(result.exception, UserError)  # riskplan.cli.main prints it as one line
    assert "rerun-sdk" in str(result.exception)  # not the missing run folder: nothing was read or simulated


@pytest.mark.slow
def test_a_simulated_episode_round_trips(tmp_path):
    """A real 0.5 s merge episode: every step on the timeline, every vehicle seen with a box and a track."""
    pytest.importorskip("rerun")
    from riskplan.experiments.closed_loop import ClosedLoop
    from riskplan.experiments.config import RenderConfig, SimulationConfig
    from riskplan.experiments.episode_log import episode_log

    record = ClosedLoop(SimulationConfig(scenario="merge", time_limit_s=0.5)).run(seed=3, keep_details=True)
    chunks = _read(write_rrd(episode_log(record, RenderConfig()), tmp_path / "episode.rrd"))
    step_times = [timedelta(seconds=s.t) for s in record.steps]
    assert len(step_times) == 10
    assert _times(chunks["/ego/box"], "sim_time") == step_times
    assert _times(chunks["/risk/field"], "Points3D:positions") == step_times
    seen = {b.id for s in record.steps for b in s.vehicles}
    assert seen and {f"/vehicles/{v}/box" for v in seen} | {f"/vehicles/{v}/track" for v in seen} <= set(chunks)
