"""``riskplan calibrate`` and ``riskplan eval-prediction --calibration`` end to end on a tiny cache (an untrained
TRTP network): the JSON's temperature is the fit of an independent NLL, and the calibrated row differs from the
raw one in its probabilities only."""

from __future__ import annotations

import csv
import json
import sys

import numpy as np
import pytest
import torch
from pred_eval_fixtures import (
    DT,
    STEPS,
    make_sample,
    poses,
    straight_history,
    straight_road,
    write_cache,
)
from scipy.special import log_softmax

T = DT * np.arange(1, STEPS + 1)


def _run(monkeypatch, capsys, *args):
    from riskplan import cli

    monkeypatch.setattr(sys, "argv", ["riskplan", *map(str, args)])
    monkeypatch.setenv("COLUMNS", "1000")
    with pytest.raises(SystemExit) as exc:
        cli.main()
    return exc.value.code, capsys.readouterr()


@pytest.fixture
def tiny(tmp_path):
    from riskplan.prediction.trtp.checkpoint import save_checkpoint
    from riskplan.prediction.trtp.inference import predict_samples
    from riskplan.prediction.trtp.model import TRTP, TRTPConfig
    from riskplan.prediction.trtp.predictor import TRTPPredictor

    torch.manual_seed(0)
    ckpt = tmp_path / "tiny.pt"
    model = TRTP(TRTPConfig(embed=8, hidden=8, heads=2, decoder_hidden=16))
    with torch.no_grad():  # spread the untrained path scores (1e-4 nats apart) to about a nat
        model.probability_decoder.query.weight.mul_(3000.0)
        model.probability_decoder.query.bias.mul_(3000.0)
    save_checkpoint(ckpt, model, {}, {}, 0, {})
    samples = []
    for i, speed in enumerate([1.0, 4.0, 6.0, 8.0, 10.0, 3.0]):
        gt = np.column_stack([speed * T, np.zeros(STEPS) + 0.9 * (i % 2)])
        lanes = [poses(np.column_stack([np.linspace(0, 80, 20), np.full(20, dy)])) for dy in (0.0, 1.0, 2.0)]
        samples.append(make_sample(gt, history=straight_history(speed), paths=np.stack(lanes), name=f"a{i}"))
    # the truth on the network's likeliest path in 4 samples, on its least likely one in 2: an NLL minimum inside
    for i, (_, probs) in enumerate(predict_samples(TRTPPredictor.from_checkpoint(ckpt).network, samples)):
        samples[i].gt_path = int(np.argmax(probs) if i < 4 else np.argmin(probs))
    return ckpt, write_cache(tmp_path / "cache", samples, {"road": straight_road(width=8.0)}), samples


@pytest.mark.slow
def test_calibrate_then_score_the_calibrated_trtp(tmp_path, monkeypatch, capsys, tiny):
    from riskplan.prediction.trtp.inference import predict_samples
    from riskplan.prediction.trtp.predictor import TRTPPredictor

    ckpt, cache, samples = tiny
    record = tmp_path / "cal.json"
    code, io = _run(monkeypatch, capsys, "calibrate", "--data", cache, "--split", "test", "--checkpoint", ckpt,
                    "--out", record)
    assert code in (0, None), io.err
    doc = json.loads(record.read_text())
    assert doc["samples_used"] == 6 and len(doc["checkpoint"]["sha256"]) == 64

    # independent NLL over a fine grid of T: one mode per path, so the target mode is the truth's path
    raw = predict_samples(TRTPPredictor.from_checkpoint(ckpt).network, samples)
    logits = np.log(np.stack([p for _, p in raw]))
    targets = np.array([s.gt_path for s in samples])
    grid = np.exp(np.linspace(np.log(0.05), np.log(20.0), 4001))
    nll = [-log_softmax(logits / t, axis=1)[np.arange(6), targets].mean() for t in grid]
    assert doc["temperature"] == pytest.approx(grid[int(np.argmin(nll))], rel=2e-3)
    assert doc["nll_before"] == pytest.approx(nll[np.argmin(np.abs(grid - 1.0))], rel=1e-6)

    out = tmp_path / "run"
    code, io = _run(monkeypatch, capsys, "eval-prediction", "--data", cache, "--split", "test", "--checkpoint", ckpt,
                    "--out", out, "--plots", 0, "--methods", "trtp,csp", "--calibration", record)
    assert code in (0, None), io.err
    with open(out / "metrics.csv") as f:
        rows = [r for r in csv.DictReader(f) if r["subset"] == "all"]
    assert [r["method"] for r in rows] == ["TRTP", f"TRTP (T={doc['temperature']:.3f})", "CSP"]
    same = [k for k in rows[0] if k not in ("method", "ECE")]
    assert [rows[0][k] for k in same] == [rows[1][k] for k in same] and rows[2]["ECE"] == "nan"
    assert float(rows[1]["ECE"]) != float(rows[0]["ECE"])
    assert json.loads((out / "metrics.json").read_text())["calibration"]["temperature"] == doc["temperature"]
    assert (out / "reliability.png").stat().st_size > 5_000

    other = tmp_path / "other.pt"
    other.write_bytes(ckpt.read_bytes() + b"\0")
    code, io = _run(monkeypatch, capsys, "eval-prediction", "--data", cache, "--checkpoint", other, "--out", out,
                    "--methods", "trtp", "--calibration", record)
    assert code == 2 and "was fitted for" in io.err
