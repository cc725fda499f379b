"""TRTP checkpoints: the model weights with everything needed to rebuild and trust them.

A checkpoint holds the model state, its ``TRTPConfig``, the ``SampleConfig`` the samples were built with (so the
predictor builds the same inputs), the training config, seed, riskplan version, a description of the data, and
validation metrics. ``last.pt`` of a run also holds the optimiser state, epoch and RNG state for ``--resume``.
Loaded with ``weights_only=True``: a checkpoint is plain tensors and primitives, never pickled code.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import torch

import riskplan
from riskplan.errors import UserError
from riskplan.prediction.trtp.model import TRTP, TRTPConfig

FORMAT = "riskplan.trtp/1"


@dataclass
class TRTPCheckpoint:
    """A rebuilt model (eval mode) and the record it was saved with."""

    model: TRTP
    model_config: TRTPConfig
    sample_config: dict[str, Any]
    train_config: dict[str, Any]
    seed: int
    version: str
    data: dict[str, Any]
    metrics: dict[str, Any] = field(default_factory=dict)
    extra: dict[str, Any] = field(default_factory=dict)  # resume state (optimiser, epoch, RNG), only in last.pt


def save_checkpoint(
    path: str | Path,
    model: TRTP,
    sample_config: dict[str, Any],
    train_config: dict[str, Any],
    seed: int,
    data: dict[str, Any],
    metrics: dict[str, Any] | None = None,
    extra: dict[str, Any] | None = None,
) -> None:
    """Write a checkpoint atomically (temporary file, then rename) so an interrupted save never corrupts it."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    record = {
        "format": FORMAT,
        "model_state": model.state_dict(),
        "model_config": model.cfg.model_dump(),
        "sample_config": sample_config,
        "train_config": train_config,
        "seed": int(seed),
        "version": riskplan.__version__,
        "data": data,
        "metrics": metrics or {},
        "extra": extra or {},
    }
    tmp = path.with_suffix(path.suffix + ".tmp")
    torch.save(record, tmp)
    tmp.replace(path)


def load_checkpoint(path: str | Path) -> TRTPCheckpoint:
    """Read a checkpoint; a missing, unreadable or incompatible file is a one-line ``UserError``."""
    path = Path(path)
    if not path.is_file():
        raise UserError(f"TRTP checkpoint not found: {path} (train one with `riskplan train` or pass another path)")
    try:
        record = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as exc:  # torch raises pickle/zip errors of many kinds for damaged files
        raise UserError(f"TRTP checkpoint {path} is not readable ({type(exc).__name__}): retrain or re-download it") from exc
    if not isinstance(record, dict) or record.get("format") != FORMAT:
        raise UserError(f"{path} is not a TRTP checkpoint of format {FORMAT} (train a new one with `riskplan train`)")
    if not isinstance(record.get("sample_config"), dict):
        raise UserError(f"TRTP checkpoint {path} has no sample_config (the sample grid it was trained on): retrain it "
                        "with `riskplan train` or re-download it")
    try:
        cfg = TRTPConfig.model_validate(record["model_config"])
        model = TRTP(cfg)
        model.load_state_dict(record["model_state"])
    except Exception as exc:  # missing keys, config validation errors, shape mismatches
        raise UserError(f"TRTP checkpoint {path} does not match this riskplan version's model: {exc}".splitlines()[0]) from exc
    model.eval()
    return TRTPCheckpoint(
        model=model,
        model_config=cfg,
        sample_config=record["sample_config"],
        train_config=record["train_config"],
        seed=record["seed"],
        version=record["version"],
        data=record["data"],
        metrics=record["metrics"],
        extra=record["extra"],
    )


def export_checkpoint(source: str | Path, dest: str | Path, card: dict[str, Any]) -> Path:
    """Copy checkpoint ``source`` to ``dest`` without resume state, and write ``card`` (what it was trained on,
    how, and how well it did) beside it as ``<dest stem>.json``. Returns the card's path."""
    import json

    ckpt = load_checkpoint(source)  # validates before anything is written
    save_checkpoint(dest, ckpt.model, ckpt.sample_config, ckpt.train_config, ckpt.seed, ckpt.data, ckpt.metrics)
    card_path = Path(dest).with_suffix(".json")
    card_path.write_text(json.dumps(card | {"checkpoint_bytes": Path(dest).stat().st_size}, indent=1) + "\n")
    return card_path
