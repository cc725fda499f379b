"""Registry of the methods ``riskplan eval-prediction`` can score, by name: TRTP from a checkpoint and the
baselines. Factories take the samples' step ``dt`` (s), the checkpoint path and TRTP's inference-time
``TRTPDecodeConfig`` (both used by TRTP only)."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

from riskplan.errors import UserError
from riskplan.prediction.trtp.path_projection import TRTPDecodeConfig
from riskplan.experiments.prediction_eval.baselines import (
    ConstantSpeedPathsBaseline,
    ConstantVelocityBaseline,
    PhysicsOracleBaseline,
    SamplePredictor,
)


def _make_trtp(dt: float, checkpoint: Path | None, decode: TRTPDecodeConfig | None) -> SamplePredictor:
    from riskplan.experiments.prediction_eval.trtp_adapter import TRTPSamplePredictor

    return TRTPSamplePredictor.from_checkpoint(checkpoint, dt=dt, decode=decode)


METHODS: dict[str, Callable[[float, Path | None, TRTPDecodeConfig | None], SamplePredictor]] = {
    "trtp": _make_trtp,
    "cv": lambda dt, _ckpt, _decode: ConstantVelocityBaseline(dt),
    "cs_paths": lambda dt, _ckpt, _decode: ConstantSpeedPathsBaseline(dt),
    "physics_oracle": lambda dt, _ckpt, _decode: PhysicsOracleBaseline(dt),
}


def check_methods(methods: list[str], checkpoint: Path | None) -> None:
    """Fail early (before loading data): unknown method names, or TRTP without its checkpoint file."""
    if not methods:
        raise UserError(f"no prediction method to score: name some of {', '.join(METHODS)} (comma-separated)")
    unknown = [m for m in methods if m not in METHODS]
    if unknown:
        raise UserError(f"unknown prediction method(s) {', '.join(unknown)}: choose from {', '.join(METHODS)}")
    if "trtp" in methods and (checkpoint is None or not checkpoint.is_file()):
        raise UserError(f"TRTP checkpoint not found: {checkpoint} (train one with `riskplan train`, or --checkpoint)")


def make_predictors(
    methods: list[str], dt: float, checkpoint: Path | None, trtp_decode: TRTPDecodeConfig | None = None
) -> list[SamplePredictor]:
    """The predictors named in ``methods``, in order, rolling out on steps of ``dt`` seconds; TRTP post-processes
    its modes per ``trtp_decode`` (None: the network's output)."""
    check_methods(methods, checkpoint)
    return [METHODS[m](dt, checkpoint, trtp_decode) for m in methods]
