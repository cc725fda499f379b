"""The evaluation table (all vs moving windows, partial futures, written files) and the ``riskplan eval-prediction``
command end to end on a tiny cache written in tmp_path (real devkit baselines, a real untrained TRTP network)."""

from __future__ import annotations

import csv
import json
import sys

import numpy as np
import pytest
from pred_eval_fixtures import DT, STEPS, make_sample, poses, straight_history, straight_road, write_cache

import riskplan
from riskplan.experiments.prediction_eval.evaluate import PredictionEvalConfig, evaluate
from riskplan.prediction.base import AgentPrediction
from riskplan.experiments.prediction_eval.eval_data import EvalData

T = DT * np.arange(1, STEPS + 1)


def _split_case():
    """3 moving windows (12 m) predicted 1 m to the side (on the road), 2 slow ones (1.2 m) predicted 3 m to the
    side (off the 4 m wide road), and one with an incomplete future."""
    samples, preds = [], []
    for i, (speed, offset) in enumerate([(2.0, 1.0), (2.0, 1.0), (2.0, 1.0), (0.2, 3.0), (0.2, 3.0)]):
        gt = np.column_stack([speed * T, np.zeros(STEPS)])
        samples.append(make_sample(gt, name=f"s{i}"))
        preds.append(AgentPrediction("target", (gt + [0.0, offset])[None], np.ones(1), 0.5))
    valid = np.arange(STEPS) < 6
    gt = np.column_stack([2.0 * T, np.zeros(STEPS)])
    samples.append(make_sample(gt, future_valid=valid, name="partial"))
    preds.append(AgentPrediction("target", (gt + [0.0, 0.5])[None], np.ones(1), 0.5))
    return EvalData(samples, {"road": straight_road(width=4.0)}, predictions={"fixed": preds})


def test_table_splits_all_and_moving_windows(tmp_path):
    config = PredictionEvalConfig(methods=[], plots=0)
    rows, _, scored = evaluate(_split_case(), [], config, out_dir=tmp_path, meta={"source": {"name": "synthetic"}})
    assert len(scored) == 5  # the incomplete future is skipped by default
    by = {r["subset"]: r for r in rows}
    assert by["all"]["samples"] == 5 and by["moving"]["samples"] == 3
    assert by["all"]["MinADE_1"] == pytest.approx((3 * 1.0 + 2 * 3.0) / 5)
    assert by["all"]["MinFDE_10"] == pytest.approx((3 * 1.0 + 2 * 3.0) / 5)
    assert by["all"]["MissRateTopK_2_5"] == pytest.approx(2 / 5)
    assert by["all"]["OffRoadRate"] == pytest.approx(2 / 5)
    assert by["moving"]["MinADE_1"] == pytest.approx(1.0)
    assert by["moving"]["MissRateTopK_2_10"] == 0.0 and by["moving"]["OffRoadRate"] == 0.0
    assert by["all"]["modes"] == 1.0

    with open(tmp_path / "metrics.csv") as f:
        table = list(csv.DictReader(f))
    assert [(r["subset"], r["method"]) for r in table] == [("all", "fixed"), ("moving", "fixed")]
    assert float(table[1]["MinADE_5"]) == pytest.approx(1.0)
    doc = json.loads((tmp_path / "metrics.json").read_text())
    assert doc["version"] == riskplan.__version__ and doc["seed"] == 0
    assert doc["config"]["moving_threshold_m"] == 3.0 and doc["samples_scored"] == 5
    md = (tmp_path / "metrics.md").read_text()
    assert "moving windows (n = 3)" in md and "| fixed | 1.800 |" in md


def test_partial_futures_scored_on_valid_steps_when_asked():
    config = PredictionEvalConfig(methods=[], plots=0, partial_futures="valid_steps")
    rows, _, scored = evaluate(_split_case(), [], config)
    assert len(scored) == 6
    by = {r["subset"]: r for r in rows}
    # the partial window moved 6 m in its 6 valid steps (moving) and is predicted 0.5 m to the side
    assert by["moving"]["samples"] == 4
    assert by["moving"]["MinADE_1"] == pytest.approx((3 * 1.0 + 0.5) / 4)


def _cli(monkeypatch, capsys, *args):
    from riskplan import cli

    monkeypatch.setattr(sys, "argv", ["riskplan", "eval-prediction", *map(str, args)])
    monkeypatch.setenv("COLUMNS", "1000")  # rich would wrap the one-line message at the captured width
    with pytest.raises(SystemExit) as exc:
        cli.main()
    return exc.value.code, capsys.readouterr()


def test_cli_missing_cache_or_checkpoint_is_one_line_user_error(tmp_path, monkeypatch, capsys):
    code, out = _cli(monkeypatch, capsys, "--data", tmp_path / "nope", "--methods", "csp", "--out", tmp_path / "o")
    assert code == 2 and "dataset cache not found" in out.err and len(out.err.strip().splitlines()) == 1
    code, out = _cli(monkeypatch, capsys, "--data", tmp_path, "--checkpoint", tmp_path / "none.pt", "--out", tmp_path)
    assert code == 2 and "checkpoint not found" in out.err and len(out.err.strip().splitlines()) == 1


@pytest.mark.slow
def test_cli_end_to_end_on_a_tiny_cache(tmp_path, monkeypatch, capsys):
    from riskplan.prediction.trtp.checkpoint import save_checkpoint
    from riskplan.prediction.trtp.model import TRTP, TRTPConfig

    import torch

    torch.manual_seed(0)
    ckpt = tmp_path / "tiny.pt"
    save_checkpoint(ckpt, TRTP(TRTPConfig(embed=8, hidden=8, heads=2, decoder_hidden=16)), {}, {}, 0, {})
    samples = []
    for i, speed in enumerate([0.0, 1.0, 4.0, 8.0, 10.0]):
        gt = np.column_stack([speed * T, 0.05 * (speed * T) ** 1.5 / 10])
        lanes = [poses(np.column_stack([np.linspace(0, 80, 20), np.full(20, dy)])) for dy in (0.0, 1.0)][: 1 + i % 2]
        hist = straight_history(speed)
        samples.append(make_sample(gt, history=hist, paths=np.stack(lanes), origin=(10.0 * i, 0, 0), name=f"a{i}"))
    samples.append(make_sample(np.zeros((STEPS, 2)), paths=np.zeros((0, 20, 3)), name="nopath"))
    cache = write_cache(tmp_path / "cache", samples, {"road": straight_road()})
    out = tmp_path / "run"
    args = ["--data", cache, "--split", "test", "--checkpoint", ckpt, "--out", out, "--plots", 4]
    code, io = _cli(monkeypatch, capsys, *args)
    assert code in (0, None), io.err
    table = list(csv.DictReader(open(out / "metrics.csv")))
    assert [r["method"] for r in table if r["subset"] == "all"] == ["TRTP", "CSP", "CS-paths", "PhysicsOracle (ORACLE)"]
    trtp = next(r for r in table if r["method"] == "TRTP" and r["subset"] == "all")
    assert float(trtp["modes"]) == pytest.approx((1 + 2 + 1 + 2 + 1 + 1) / 6)  # one mode per path, CV without paths
    assert int(trtp["samples"]) == 6
    assert (out / "examples.png").stat().st_size > 10_000
    header = (out / "offroad_breakdown.md").read_text().splitlines()[0]
    assert "TRTP: off / modes" in header and "CS-paths: off / modes" in header and "CSP" not in header
    doc = json.loads((out / "metrics.json").read_text())
    assert doc["checkpoint"]["path"] == str(ckpt) and len(doc["checkpoint"]["sha256"]) == 64
