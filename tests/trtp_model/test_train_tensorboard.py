"""``train.tensorboard``: TensorBoard scalars only when asked, the same weights with and without them, one scalar
per log.csv column and epoch, and a one-line user error when the package is missing."""

from __future__ import annotations

import csv
import sys

import pytest
import torch
from trtp_synthetic import synthetic_samples

from riskplan.data.windows import SampleConfig
from riskplan.errors import UserError
from riskplan.prediction.trtp.checkpoint import load_checkpoint
from riskplan.prediction.trtp.model import TRTPConfig
from riskplan.prediction.trtp.train import TrainConfig, TRTPTrainFile, train_trtp

SMALL = TRTPConfig(embed=8, hidden=16, heads=2, decoder_hidden=32, path_embed=8, path_hidden=8)
EPOCHS = 2


def _train(out, tensorboard: bool):
    cfg = TRTPTrainFile(model=SMALL, train=TrainConfig(epochs=EPOCHS, batch_size=32, tensorboard=tensorboard))
    samples = synthetic_samples(64, seed=3)
    return train_trtp(samples[:48], samples[48:], cfg, out, 1, SampleConfig().model_dump(), {})


def test_tensorboard_logs_every_column_per_epoch_and_leaves_the_weights_unchanged(tmp_path):
    pytest.importorskip("tensorboard")
    from tensorboard.backend.event_processing.event_accumulator import EventAccumulator

    plain, logged = _train(tmp_path / "plain", False), _train(tmp_path / "logged", True)
    for path in ("best_path", "last_path"):
        a = load_checkpoint(getattr(plain, path)).model.state_dict()
        b = load_checkpoint(getattr(logged, path)).model.state_dict()
        assert a.keys() == b.keys()
        for name in a:
            assert torch.equal(a[name], b[name]), (path, name)
    assert not (tmp_path / "plain" / "tensorboard").exists()

    with (tmp_path / "logged" / "log.csv").open() as f:
        rows = list(csv.DictReader(f))
    events = EventAccumulator(str(tmp_path / "logged" / "tensorboard"))
    events.Reload()
    columns = set(rows[0]) - {"epoch"}
    assert {"train_loss", "val_loss", "val_minADE_5", "val_MR_2_10", "lr"} <= columns
    assert set(events.Tags()["scalars"]) == columns
    for tag in columns:
        scalars = events.Scalars(tag)
        assert [s.step for s in scalars] == list(range(EPOCHS)), tag
        assert [s.value for s in scalars] == pytest.approx([float(r[tag]) for r in rows], rel=1e-6), tag


def test_missing_tensorboard_is_a_user_error(tmp_path, monkeypatch):
    monkeypatch.setitem(sys.modules, "torch.utils.tensorboard", None)  # importing it now raises ImportError
    with pytest.raises(UserError, match="tensorboard package"):
        _train(tmp_path, True)


@pytest.mark.parametrize("flag, in_file, expected", [(False, False, False), (True, False, True), (False, True, True)])
def test_the_flag_turns_the_config_key_on(tmp_path, monkeypatch, flag, in_file, expected):
    """``riskplan train --tensorboard`` or ``train.tensorboard: true`` in the YAML; the training itself is stubbed."""
    from types import SimpleNamespace

    from typer.testing import CliRunner

    from riskplan.cli import app
    from riskplan.prediction.trtp import train as train_module
    from riskplan.prediction.trtp import training_data
    from riskplan.prediction.trtp.train import TrainResult

    seen = []

    def fake_train(train, val, cfg, out, *args, **kwargs):
        seen.append(cfg.train.tensorboard)
        out.mkdir(parents=True)
        return TrainResult(tmp_path / "best.pt", tmp_path / "last.pt", 0, {}, 1, 0.0, 0.0)

    data = SimpleNamespace(train=[], val=[], sample_config={}, description={"validation_from": "stub"})
    monkeypatch.setattr(training_data, "load_training_data", lambda *a: data)
    monkeypatch.setattr(train_module, "train_trtp", fake_train)
    config = tmp_path / "trtp.yaml"
    config.write_text(f"train:\n  tensorboard: {str(in_file).lower()}\n")
    args = ["train", "--config", str(config), "--data", str(tmp_path), "--out", str(tmp_path / "run")]
    result = CliRunner().invoke(app, args + (["--tensorboard"] if flag else []), catch_exceptions=False)
    assert result.exit_code == 0, result.output
    assert seen == [expected]
