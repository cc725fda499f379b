"""Predictor registry: the closed loop asks for a predictor by name; learned ones are imported only when chosen.

``trtp`` loads ``TRTPPredictor.from_checkpoint``; a missing checkpoint is a one-line ``UserError``.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import riskplan
from riskplan.errors import UserError
from riskplan.experiments.config import PredictorConfig
from riskplan.prediction.base import Predictor

# The TRTP checkpoint shipped with the package (trained on SUMO traffic), used when none is given.
DEFAULT_TRTP_CHECKPOINT = Path(riskplan.__file__).parent / "checkpoints" / "trtp_sumo.pt"

# Result tables name a method after its predictor and planner, as the paper does ("TRTP + MPCC").
PREDICTOR_LABELS = {"csp": "CSP", "trtp": "TRTP", "oracle": "Replay oracle",
                    "oracle_route": "Route oracle"}
PLANNER_LABELS = {"mpcc": "MPCC", "pdm_closed": "PDM-Closed", "gpir_st": "GPIR s-t", "sumo_driver": "SUMO driver"}


def _make_csp(config: PredictorConfig) -> Predictor:
    from riskplan.prediction.constant_velocity import ConstantSpeedPredictor

    return ConstantSpeedPredictor()


def resolve_checkpoint(path: str | None) -> Path:
    """The checkpoint file: the shipped one when none is given; a relative path from the working directory, else
    from the folder that holds the ``riskplan`` package, so that ``riskplan/checkpoints/...`` in a config works
    from any folder."""
    if not path:
        return DEFAULT_TRTP_CHECKPOINT
    checkpoint = Path(path)
    beside_package = Path(riskplan.__file__).parent.parent / checkpoint
    if not checkpoint.is_absolute() and not checkpoint.is_file() and beside_package.is_file():
        return beside_package
    return checkpoint


def _make_trtp(config: PredictorConfig) -> Predictor:
    checkpoint = resolve_checkpoint(config.checkpoint)
    if not checkpoint.is_file():
        raise UserError(
            f"trtp checkpoint not found: {checkpoint} (train one with `riskplan train` and pass --checkpoint, "
            "or use --predictor csp)"
        )
    from riskplan.prediction.trtp.predictor import TRTPPredictor

    return TRTPPredictor.from_checkpoint(checkpoint, radius=config.radius_m, full_history=config.full_history)


def _make_oracle(config: PredictorConfig) -> Predictor:
    from riskplan.experiments.oracle import ReplayOracle

    return ReplayOracle(timing="constant_speed" if config.name == "oracle_route" else "true")


PREDICTORS: dict[str, Callable[[PredictorConfig], Predictor]] = {
    "csp": _make_csp, "trtp": _make_trtp, "oracle": _make_oracle, "oracle_route": _make_oracle,
}


def make_predictor(config: PredictorConfig) -> Predictor:
    """Build the predictor ``config.name`` names; unknown names are a UserError listing the known ones."""
    try:
        factory = PREDICTORS[config.name]
    except KeyError:
        raise UserError(f"unknown predictor {config.name!r}: choose one of {', '.join(sorted(PREDICTORS))}") from None
    return factory(config)


def default_predictor_name() -> str:
    """``trtp`` when its shipped checkpoint exists, else ``csp``."""
    return "trtp" if DEFAULT_TRTP_CHECKPOINT.is_file() else "csp"


def method_label(config) -> str:
    """The method column of result tables: ``config.method`` when set, else "<predictor> + <planner>" (the MPCC
    without its safety layer is marked "(no safety layer)")."""
    if config.method:
        return config.method
    planner = config.planner.name
    label = f"{PREDICTOR_LABELS.get(config.predictor.name, config.predictor.name)} + {PLANNER_LABELS.get(planner, planner)}"
    return label if config.safety.enabled or planner != "mpcc" else f"{label} (no safety layer)"
