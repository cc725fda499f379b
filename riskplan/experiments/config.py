"""The closed-loop experiment config: which scenario, predictor and planner settings, how many seeded episodes.

Defaults live here; a YAML file (``riskplan simulate --config``) overrides any key, command-line flags override
the file.
"""

from __future__ import annotations

from typing import Annotated, Any, Literal, Union

from pydantic import Field, field_validator, model_validator

from riskplan.config import StrictModel, deep_merge
from riskplan.planning.mpcc.config import MPCCConfig
from riskplan.planning.registry import PLANNERS
from riskplan.planning.decision import DecisionConfig
from riskplan.sim.ego_controller import EgoController

# The options of any registered planner, told apart by their ``name``.
PlannerConfig = Annotated[Union[tuple(entry.config for entry in PLANNERS)], Field(discriminator="name")]


class PredictorConfig(StrictModel):
    """Which predictor the ego uses and how often it re-predicts (between updates the last prediction is aged)."""

    name: str = Field("csp", description="registered predictor name: csp, trtp, oracle (the true future from a first "
                      "ego-less run of the same seed; a diagnostic) or oracle_route (that run's path at constant "
                      "speed: the true route, not its timing)")
    checkpoint: str | None = Field(None, description="model checkpoint for learned predictors (trtp)")
    temperature: float = Field(1.0, gt=0.0, description="trtp's mode probabilities become softmax(log p / T): the "
                               "temperature `riskplan calibrate` fitted for the checkpoint (1: the network's own)")
    period_s: float = Field(0.05, gt=0.0, description="seconds between predictions; 0.05 = every simulation step")
    radius_m: float | None = Field(
        60.0, gt=0.0, description="trtp predicts agents this close to the ego; farther ones get constant velocity"
    )
    full_history: bool = Field(
        False, description="true: trtp only for tracks spanning its 2 s history, younger ones get constant velocity; "
        "false: trtp from a vehicle's first observation on (history padded; a constant-velocity mode for a car "
        "just seen on a roundabout points off the ring)"
    )


class RenderConfig(StrictModel):
    """Pictures of one episode (``riskplan render``): key frames, animation, and how the risk field is shown."""

    key_frames: int = Field(4, ge=1, le=12, description="instants in the key-frame strip")
    frame_stride: int = Field(2, ge=1, description="simulation steps per animation frame")
    fps: float = Field(10.0, gt=0.0, description="animation frames per second (stride 2 at 10 fps = real time)")
    animation: Literal["gif", "mp4"] = Field("gif", description="mp4 needs imageio-ffmpeg")
    risk_view: Literal["max", "step"] = Field("max", description="field maximum over the horizon, or one stage")
    risk_step: int = Field(20, ge=0, description="planner stage shown when risk_view is 'step' (20 = 1 s ahead)")
    grid_resolution_m: float = Field(0.5, gt=0.0, description="heat-map cell size of the key frames")
    animation_grid_m: float = Field(1.0, gt=0.0, description="heat-map cell size of the animation frames")
    margin_m: float = Field(20.0, ge=0.0, description="view around the ego's path")
    context_m: float = Field(40.0, ge=0.0, description="view also holds vehicles that came this close to the ego")


class SimulationConfig(StrictModel):
    """One closed-loop experiment: ``episodes`` runs of ``scenario``; episode i uses seed ``seed + i``."""

    scenario: str = "left_turn"
    episodes: int = Field(20, ge=1)
    seed: int = Field(0, ge=0)
    predictor: PredictorConfig = PredictorConfig()
    planner: PlannerConfig = MPCCConfig()
    safety: DecisionConfig = Field(DecisionConfig(), description="the decision layer: on by default for mpcc, off "
                                   "for the baselines (they stay as their sources define them) unless "
                                   "safety.enabled is given")
    method: str | None = Field(None, description="label of the results' method column (default: from predictor, "
                               "planner and safety layer)")
    history_s: float = Field(2.0, gt=0.0, description="seconds of agent history handed to the predictor")
    time_limit_s: float | None = Field(None, gt=0.0, description="replaces the scenario's own time limit")
    scenario_overrides: dict[str, Any] = Field({}, description="keys merged over the scenario yaml (ScenarioSpec)")
    render: RenderConfig = RenderConfig()

    @model_validator(mode="before")
    @classmethod
    def _planner_defaults(cls, data: Any) -> Any:
        """``planner.name`` defaults to mpcc; the safety layer defaults to off for the other planners."""
        if not isinstance(data, dict):
            return data
        planner = data.get("planner")
        planner = {"name": "mpcc"} if planner is None else planner
        if isinstance(planner, dict):
            planner = {"name": "mpcc", **planner}
            safety = data.get("safety") or {}
            if planner["name"] != "mpcc" and isinstance(safety, dict) and "enabled" not in safety:
                data = {**data, "safety": {**safety, "enabled": False}}
            data = {**data, "planner": planner}
        return data

    @property
    def ego_controller(self) -> EgoController:
        """Who drives the ego in the simulation: SUMO's own driver model for the ``sumo_driver`` reference (its
        planner only reports what SUMO did), otherwise the planner's controls through our bicycle."""
        return "sumo" if self.planner.name == "sumo_driver" else "planner"

    @field_validator("scenario")
    @classmethod
    def _scenario_not_empty(cls, value: str) -> str:
        if not value.strip():
            raise ValueError("scenario must name a scenario or a scenario YAML file")
        return value


def merge_overrides(base: dict[str, Any], overrides: dict[str, Any]) -> dict[str, Any]:
    """``overrides`` merged into the simulation config data ``base``; a ``planner`` block that names another planner
    than the base's replaces the base's block instead of merging into it (its options belong to the planner it
    names: MPCC's solver settings are no options of PDM-Closed)."""
    planner = overrides.get("planner")
    base_planner = base.get("planner") if isinstance(base.get("planner"), dict) else {}
    if isinstance(planner, dict) and "name" in planner and planner["name"] != base_planner.get("name", "mpcc"):
        base = {key: value for key, value in base.items() if key != "planner"}
    return deep_merge(base, overrides)
