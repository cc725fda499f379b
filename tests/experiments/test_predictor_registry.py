"""The predictor registry finds the checkpoint a config names from any working directory, and the closed loop runs
the shipped checkpoint with its calibrated temperature."""

from __future__ import annotations

from pathlib import Path

import riskplan
from riskplan.config import load_config
from riskplan.experiments.config import SimulationConfig
from riskplan.experiments.predictors import DEFAULT_TRTP_CHECKPOINT, make_predictor, resolve_checkpoint

ROOT = Path(__file__).resolve().parents[2]


def test_the_shipped_trtp_config_finds_its_checkpoint_from_another_folder(tmp_path, monkeypatch):
    config = load_config(SimulationConfig, ROOT / "configs" / "simulate_trtp.yaml")
    monkeypatch.chdir(tmp_path)
    assert not Path(config.predictor.checkpoint).is_file()  # relative to the checkout, not to tmp_path
    assert resolve_checkpoint(config.predictor.checkpoint).samefile(DEFAULT_TRTP_CHECKPOINT)


def test_a_checkpoint_in_the_working_directory_wins_and_none_means_the_shipped_one(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "riskplan" / "checkpoints").mkdir(parents=True)
    own = tmp_path / "riskplan" / "checkpoints" / "trtp_sumo.pt"
    own.write_bytes(b"x")
    assert resolve_checkpoint("riskplan/checkpoints/trtp_sumo.pt") == Path("riskplan/checkpoints/trtp_sumo.pt")
    assert resolve_checkpoint(None) == Path(riskplan.__file__).parent / "checkpoints" / "trtp_sumo.pt"
    assert resolve_checkpoint("missing.pt") == Path("missing.pt")  # not found anywhere: reported by the caller


def test_the_closed_loop_runs_the_shipped_checkpoint_with_its_calibrated_temperature():
    """``riskplan calibrate`` fitted T = 1.257 for the shipped checkpoint on SUMO val; the shipped config hands it to
    the predictor the closed loop builds (the decision layer's p_min acts on those probabilities)."""
    config = load_config(SimulationConfig, ROOT / "configs" / "simulate_trtp.yaml")
    assert make_predictor(config.predictor).temperature == 1.257
