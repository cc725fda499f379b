"""``riskplan calibrate``: fit the temperature of TRTP's mode probabilities on one split of a dataset and write it
as a small JSON with the checkpoint's SHA-256 (``riskplan eval-prediction --calibration`` reads it and scores the
calibrated TRTP beside the raw one)."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Optional

import typer

from riskplan.cli.app import app
from riskplan.cli.options import CHECKPOINT, DATA


@app.command("calibrate")
def calibrate(
    data: Path = DATA,
    split: str = typer.Option("val", "--split", help="split to fit the temperature on (never the one scored)"),
    checkpoint: Optional[Path] = CHECKPOINT,
    out: Optional[Path] = typer.Option(
        None, "--out", help="JSON to write; default: <checkpoint name>.calibration.json beside the checkpoint"
    ),
    source: str = typer.Option("cache", "--source", help="where the samples come from: cache or nuscenes"),
) -> None:
    """Fit the temperature T of TRTP's mode probabilities softmax(log p / T) on --split of --data: the T minimising
    the negative log-likelihood of the mode the training loss targets (the ground-truth path's mode nearest the
    truth)."""
    from riskplan.errors import UserError
    from riskplan.experiments.prediction_eval.eval_data import SourceRequest
    from riskplan.experiments.prediction_eval.sources import load_source
    from riskplan.experiments.predictors import DEFAULT_TRTP_CHECKPOINT
    from riskplan.io import sha256_file
    from riskplan.prediction.trtp.calibration import calibration_set, fit_temperature
    from riskplan.prediction.trtp.predictor import TRTPPredictor

    ckpt = checkpoint if checkpoint is not None else DEFAULT_TRTP_CHECKPOINT
    predictor = TRTPPredictor.from_checkpoint(ckpt)
    eval_data = load_source(source, SourceRequest(data=data, split=split))
    fit_data = calibration_set(predictor.network, eval_data.samples)
    if len(fit_data.targets) == 0:
        raise UserError(f"no sample of split {split!r} has a ground-truth path to fit the temperature on")
    temperature = fit_temperature(fit_data)
    record = {
        "temperature": temperature,
        "nll_before": fit_data.nll(1.0),
        "nll_after": fit_data.nll(temperature),
        "samples_loaded": len(eval_data.samples),
        "samples_used": len(fit_data.targets),
        "target": "the ground-truth path's mode with the smallest mean L2 error over the valid future steps",
        "data": eval_data.description or {"data": str(data), "split": split},
        "checkpoint": {"path": str(ckpt), "sha256": sha256_file(ckpt)},
    }
    path = out if out is not None else ckpt.with_name(f"{ckpt.stem}.calibration.json")
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(record, indent=2))
    typer.echo(f"T = {temperature:.4f} on {len(fit_data.targets)} samples of {split} (target-mode NLL "
               f"{record['nll_before']:.4f} -> {record['nll_after']:.4f}); wrote {path}")
