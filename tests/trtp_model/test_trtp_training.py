"""TRTP training and checkpoints: the loss falls, runs are deterministic and resumable, checkpoints round-trip."""

from __future__ import annotations

import csv
import subprocess
import sys

import pytest
import torch
from trtp_synthetic import synthetic_samples

from riskplan.data.windows import SampleConfig
from riskplan.errors import UserError
from riskplan.prediction.trtp.augment import StartOffsetConfig
from riskplan.prediction.trtp.batching import collate
from riskplan.prediction.trtp.checkpoint import load_checkpoint, save_checkpoint
from riskplan.prediction.trtp.loss import trtp_loss
from riskplan.prediction.trtp.model import TRTP, TRTPConfig
from riskplan.prediction.trtp import train as train_module
from riskplan.prediction.trtp.train import TrainConfig, TRTPTrainFile, train_trtp

SAMPLE_CONFIG = SampleConfig().model_dump(mode="json")
SMALL = TRTPConfig(embed=16, hidden=32, heads=2, decoder_hidden=64, path_embed=8, path_hidden=16)


def _cfg(epochs: int) -> TRTPTrainFile:
    """Small and fast; with start offsets on, so determinism and resume cover the augmented epochs too."""
    offsets = StartOffsetConfig(probability=0.5)
    return TRTPTrainFile(model=SMALL, train=TrainConfig(epochs=epochs, batch_size=32, lr=3e-3, start_offset=offsets))


def _loss(model: TRTP, samples, cfg: TRTPTrainFile) -> float:
    with torch.no_grad():
        batch = collate(samples)
        return float(trtp_loss(model(batch), batch, cfg.train.loss).total)


@pytest.fixture(scope="module")
def data():
    return synthetic_samples(192, seed=0), synthetic_samples(64, seed=1)


def test_training_lowers_the_loss_and_writes_a_log(tmp_path, data):
    train, val = data
    cfg = _cfg(6)
    torch.manual_seed(0)
    before = _loss(TRTP(SMALL).eval(), val, cfg)
    result = train_trtp(train, val, cfg, tmp_path, 0, SAMPLE_CONFIG, {"name": "synthetic"})
    after = _loss(load_checkpoint(result.best_path).model, val, cfg)
    assert after < 0.6 * before
    with (tmp_path / "log.csv").open() as f:
        rows = list(csv.DictReader(f))
    assert [int(r["epoch"]) for r in rows] == list(range(6))
    assert float(rows[-1]["train_loss"]) < float(rows[0]["train_loss"])
    assert min(float(r["val_MR_2_10"]) for r in rows) == pytest.approx(result.best_metrics["MR_2_10"])


def test_same_seed_same_weights_and_resume_matches_an_uninterrupted_run(tmp_path, data, monkeypatch):
    train, val = data
    full = train_trtp(train, val, _cfg(2), tmp_path / "full", 7, SAMPLE_CONFIG, {})
    again = train_trtp(train, val, _cfg(2), tmp_path / "again", 7, SAMPLE_CONFIG, {})

    calls = []
    real_evaluate = train_module.evaluate

    def interrupted_in_epoch_two(*args, **kwargs):  # stands in for Ctrl-C during the second validation
        calls.append(1)
        if len(calls) == 2:
            raise KeyboardInterrupt
        return real_evaluate(*args, **kwargs)

    monkeypatch.setattr(train_module, "evaluate", interrupted_in_epoch_two)
    with pytest.raises(KeyboardInterrupt):
        train_trtp(train, val, _cfg(2), tmp_path / "split", 7, SAMPLE_CONFIG, {})
    monkeypatch.setattr(train_module, "evaluate", real_evaluate)
    resumed = train_trtp(train, val, _cfg(2), tmp_path / "split", 7, SAMPLE_CONFIG, {}, resume=True)
    ref = load_checkpoint(full.last_path).model.state_dict()
    for other in (again, resumed):
        state = load_checkpoint(other.last_path).model.state_dict()
        assert all(torch.equal(ref[k], state[k]) for k in ref)
    with (tmp_path / "split" / "log.csv").open() as f:
        assert [int(r["epoch"]) for r in csv.DictReader(f)] == [0, 1]


def test_training_stops_after_patience_epochs_without_a_better_validation_metric(tmp_path, data):
    train, val = data
    # A learning rate this small leaves every validation metric where epoch 0 put it: no later epoch is better.
    cfg = TRTPTrainFile(model=SMALL, train=TrainConfig(epochs=6, batch_size=32, lr=1e-12, patience=2))
    result = train_trtp(train, val, cfg, tmp_path, 0, SAMPLE_CONFIG, {})
    assert (result.best_epoch, result.epochs_run) == (0, 3)  # epochs 1 and 2 were not better: stop before epoch 3
    with (tmp_path / "log.csv").open() as f:
        assert [int(r["epoch"]) for r in csv.DictReader(f)] == [0, 1, 2]
    resumed = train_trtp(train, val, cfg, tmp_path, 0, SAMPLE_CONFIG, {}, resume=True)
    assert resumed.epochs_run == 3  # a resumed run that had stopped early stays stopped


def test_mismatched_future_grid_is_a_user_error(tmp_path, data):
    bad = dict(SAMPLE_CONFIG, future_steps=6)
    with pytest.raises(UserError, match="future steps"):
        train_trtp(data[0], data[1], _cfg(1), tmp_path, 0, bad, {})


def test_checkpoint_round_trip_gives_identical_outputs(tmp_path, data):
    torch.manual_seed(3)
    model = TRTP(SMALL).eval()
    path = tmp_path / "m.pt"
    save_checkpoint(path, model, SAMPLE_CONFIG, {"epochs": 1}, seed=3, data={"name": "synthetic"}, metrics={"x": 1.0})
    ckpt = load_checkpoint(path)
    batch = collate(data[1][:16])
    with torch.no_grad():
        a, b = model(batch), ckpt.model(batch)
    assert torch.equal(a.trajectories, b.trajectories) and torch.equal(a.log_probs, b.log_probs)
    assert ckpt.model_config == SMALL and ckpt.sample_config == SAMPLE_CONFIG and ckpt.seed == 3
    assert ckpt.data == {"name": "synthetic"} and ckpt.metrics == {"x": 1.0} and ckpt.version


def test_missing_and_corrupt_checkpoints_are_user_errors(tmp_path):
    with pytest.raises(UserError, match="not found"):
        load_checkpoint(tmp_path / "nope.pt")
    bad = tmp_path / "bad.pt"
    bad.write_bytes(b"this is not a torch file")
    with pytest.raises(UserError, match="not readable"):
        load_checkpoint(bad)
    other = tmp_path / "other.pt"
    torch.save({"weights": torch.zeros(3)}, other)
    with pytest.raises(UserError, match="not a TRTP checkpoint"):
        load_checkpoint(other)


def test_cli_train_on_a_missing_cache_prints_one_line(tmp_path):
    res = subprocess.run(
        [sys.executable, "-m", "riskplan.cli", "train", "--data", str(tmp_path / "none"), "--out", str(tmp_path / "o")],
        capture_output=True, text=True, timeout=120,
    )  # fmt: skip
    assert res.returncode == 2
    assert "not a dataset cache" in res.stderr and "Traceback" not in res.stderr


def test_fine_tuning_starts_from_the_given_weights(tmp_path, data):
    """``init``: zero epochs of change would give the initial checkpoint back, so after training from it the loss
    starts where the checkpoint ended (far below a fresh model's), and a mismatched model config is refused."""
    train, val = data
    cfg = _cfg(3)
    first = train_trtp(train, val, cfg, tmp_path / "a", 0, SAMPLE_CONFIG, {})
    start = load_checkpoint(first.best_path).model
    tuned = train_trtp(train, val, _cfg(1), tmp_path / "b", 5, SAMPLE_CONFIG, {}, init=first.best_path)
    with (tmp_path / "b" / "log.csv").open() as f:
        first_epoch_loss = float(next(csv.DictReader(f))["train_loss"])
    torch.manual_seed(5)
    fresh = _loss(TRTP(SMALL).eval(), train, cfg)
    assert first_epoch_loss < 0.8 * fresh
    assert _loss(load_checkpoint(tuned.best_path).model, val, cfg) <= 1.2 * _loss(start, val, cfg)
    other = TRTPTrainFile(model=SMALL.model_copy(update={"hidden": 16}), train=cfg.train)
    with pytest.raises(UserError, match="--init"):
        train_trtp(train, val, other, tmp_path / "c", 0, SAMPLE_CONFIG, {}, init=first.best_path)
