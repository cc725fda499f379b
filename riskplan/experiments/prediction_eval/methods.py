"""The methods ``riskplan eval-prediction`` scores: predictors of the one registry (``experiments.predictors``) by
name, built for the samples' step ``dt`` (s) with the devkit's constant-velocity grid, TRTP from a checkpoint
with its inference-time ``TRTPDecodeConfig``; each labelled as result tables name it."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from riskplan.errors import UserError
from riskplan.experiments.predictors import PREDICTORS, PredictorContext, build_predictor
from riskplan.prediction.base import Predictor
from riskplan.prediction.trtp.path_projection import TRTPDecodeConfig


@dataclass(frozen=True)
class EvalMethod:
    """One scored method: its table ``name``, whether it looks at the ground truth (``oracle``) and its
    predictor (called on ``Scene.from_samples`` scenes)."""

    name: str
    oracle: bool
    predictor: Predictor


def check_methods(methods: list[str], checkpoint: Path | None) -> None:
    """Fail early (before loading data): unknown method names, or TRTP without its checkpoint file."""
    if not methods:
        raise UserError(f"no prediction method to score: name some of {', '.join(PREDICTORS.names())} (comma-separated)")
    unknown = [m for m in methods if m not in PREDICTORS]
    if unknown:
        raise UserError(f"unknown prediction method(s) {', '.join(unknown)}: choose from {', '.join(PREDICTORS.names())}")
    if "trtp" in methods and (checkpoint is None or not checkpoint.is_file()):
        raise UserError(f"TRTP checkpoint not found: {checkpoint} (train one with `riskplan train`, or --checkpoint)")


def make_predictors(
    methods: list[str], dt: float, checkpoint: Path | None, trtp_decode: TRTPDecodeConfig | None = None,
    trtp_temperature: float | None = None,
) -> list[EvalMethod]:
    """The methods named in ``methods``, in order, rolling out on steps of ``dt`` seconds; TRTP post-processes
    its modes per ``trtp_decode`` (None: the network's output). With ``trtp_temperature``, TRTP is followed by
    its calibrated variant (probabilities ``softmax(log p / T)``), named "TRTP (T=...)"."""
    check_methods(methods, checkpoint)
    context = PredictorContext(dt=dt, grid="devkit")
    out = []
    for m in methods:
        predictor = build_predictor(m, context, checkpoint=None if checkpoint is None else str(checkpoint),
                                    decode=trtp_decode)
        out.append(EvalMethod(PREDICTORS.label(m), bool(getattr(predictor, "oracle", False)), predictor))
        if m == "trtp" and trtp_temperature is not None:
            calibrated = build_predictor(m, context, checkpoint=str(checkpoint), decode=trtp_decode,
                                         temperature=trtp_temperature)
            out.append(EvalMethod(f"{PREDICTORS.label(m)} (T={trtp_temperature:.3f})", False, calibrated))
    return out
