"""The predictors, registered once: ``riskplan simulate`` (``PredictorConfig.name``) and ``riskplan
eval-prediction --methods`` build them by name from ``PREDICTORS``; learned ones are imported only when chosen.

Every factory takes ``(options, context)``: ``options`` an instance of the entry's config model (None for entries
without one; ``predictor_options`` fills it from the caller's settings) and the caller's ``PredictorContext``.
``trtp`` loads ``TRTPPredictor.from_checkpoint``; a missing checkpoint is a one-line ``UserError``.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

from pydantic import BaseModel, Field

import riskplan
from riskplan.config import StrictModel
from riskplan.errors import UserError
from riskplan.experiments.config import PredictorConfig
from riskplan.prediction.base import Predictor
from riskplan.prediction.constant_velocity import StepTimes
from riskplan.planning.registry import PLANNERS
from riskplan.prediction.trtp.path_projection import TRTPDecodeConfig
from riskplan.registry import Registry

# The TRTP checkpoint shipped with the package (trained on SUMO traffic), used when none is given.
DEFAULT_TRTP_CHECKPOINT = Path(riskplan.__file__).parent / "checkpoints" / "trtp_sumo.pt"

PREDICTORS = Registry[Predictor]("predictor")

# Result tables name a method after its predictor and planner, as the paper does ("TRTP + MPCC").


@dataclass(frozen=True)
class PredictorContext:
    """What the caller fixes for every predictor: ``dt``, the step (s) of the predictions it scores (None: each
    predictor's own), and the instants of constant-velocity rollouts (``constant_velocity.StepTimes``: the closed
    loop's multiples of dt, the evaluation's devkit grid)."""

    dt: float | None = None
    grid: StepTimes = "multiples"


class TRTPPredictorConfig(StrictModel):
    """Options of the ``trtp`` predictor (the closed loop sets all but ``decode`` from ``PredictorConfig``, the
    evaluation the checkpoint, ``decode`` and ``temperature``)."""

    checkpoint: str | None = Field(None, description="checkpoint file; None: the shipped one")
    radius_m: float | None = Field(None, gt=0.0, description="predict agents this close to the ego (None: all)")
    full_history: bool = Field(True, description="TRTP only for tracks spanning the model's history")
    decode: TRTPDecodeConfig | None = Field(None, description="inference-time decoding (None: the network's output)")
    temperature: float = Field(1.0, gt=0.0, description="mode probabilities softmax(log p / T) (1: the network's)")


def predictor_options(name: str, **given: Any) -> BaseModel | None:
    """The options of predictor ``name``: its config model filled with the ``given`` keys it has (None: it has no
    config model). Unknown names are a UserError."""
    model = PREDICTORS.get(name).config
    if model is None:
        return None
    return model(**{key: value for key, value in given.items() if key in model.model_fields})


def build_predictor(name: str, context: PredictorContext = PredictorContext(), **given: Any) -> Predictor:
    """``PREDICTORS.build(name, predictor_options(name, **given), context)``."""
    return PREDICTORS.build(name, predictor_options(name, **given), context)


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


@PREDICTORS.register("csp", label="CSP")
def _make_csp(options: None, context: PredictorContext) -> Predictor:
    """Constant speed straight along the current heading: the paper's ablation (CSP) in the closed loop, the devkit's
    constant velocity and heading baseline (on its time grid) in the evaluation."""
    from riskplan.prediction.constant_velocity import ConstantVelocityPredictor

    if context.dt is None:
        return ConstantVelocityPredictor(grid=context.grid, name="csp")
    return ConstantVelocityPredictor(dt=context.dt, grid=context.grid, name="csp")


@PREDICTORS.register("trtp", label="TRTP", config=TRTPPredictorConfig)
def _make_trtp(options: TRTPPredictorConfig, context: PredictorContext) -> Predictor:
    checkpoint = resolve_checkpoint(options.checkpoint)
    if not checkpoint.is_file():
        raise UserError(
            f"trtp checkpoint not found: {checkpoint} (train one with `riskplan train` and pass --checkpoint, "
            "or use --predictor csp)"
        )
    from riskplan.prediction.trtp.predictor import TRTPPredictor

    return TRTPPredictor.from_checkpoint(checkpoint, radius=options.radius_m, full_history=options.full_history,
                                         decode=options.decode, dt=context.dt, fallback_grid=context.grid,
                                         temperature=options.temperature)


@PREDICTORS.register("oracle", label="Replay oracle")
def _make_oracle(options: None, context: PredictorContext) -> Predictor:
    from riskplan.experiments.oracle import ReplayOracle

    return ReplayOracle(timing="true")


@PREDICTORS.register("oracle_route", label="Route oracle")
def _make_route_oracle(options: None, context: PredictorContext) -> Predictor:
    from riskplan.experiments.oracle import ReplayOracle

    return ReplayOracle(timing="constant_speed")


@PREDICTORS.register("cs_paths", label="CS-paths")
def _make_cs_paths(options: None, context: PredictorContext) -> Predictor:
    from riskplan.experiments.prediction_eval.baselines import ConstantSpeedPathsPredictor

    return ConstantSpeedPathsPredictor(0.5 if context.dt is None else context.dt, context.grid)


@PREDICTORS.register("physics_oracle", label="PhysicsOracle (ORACLE)")
def _make_physics_oracle(options: None, context: PredictorContext) -> Predictor:
    from riskplan.experiments.prediction_eval.baselines import PhysicsOraclePredictor

    return PhysicsOraclePredictor(0.5 if context.dt is None else context.dt)


def make_predictor(config: PredictorConfig) -> Predictor:
    """The closed loop's predictor ``config.name`` (its options from ``config``); unknown names are a UserError
    listing the known ones."""
    return build_predictor(config.name, checkpoint=config.checkpoint, radius_m=config.radius_m,
                           full_history=config.full_history, temperature=config.temperature)


def default_predictor_name() -> str:
    """``trtp`` when its shipped checkpoint exists, else ``csp``."""
    return "trtp" if DEFAULT_TRTP_CHECKPOINT.is_file() else "csp"


def method_label(config) -> str:
    """The method column of result tables: ``config.method`` when set, else "<predictor> + <planner>" (the MPCC
    without its safety layer is marked "(no safety layer)")."""
    if config.method:
        return config.method
    planner = config.planner.name
    label = f"{PREDICTORS.label(config.predictor.name)} + {PLANNERS.label(planner)}"
    return label if config.safety.enabled or planner != "mpcc" else f"{label} (no safety layer)"
