"""MkDocs hook: the configuration reference page (``reference/configuration.md``), generated at build time from the
pydantic config models, so it cannot drift from the code: one table per model with every key, its type, default and
description.

MODELS below is the only list of models; a model that moves to another module is fixed here ("module:Class").
"""

from __future__ import annotations

import importlib
import sys
import types
import typing
from pathlib import Path

from pydantic import BaseModel
from pydantic_core import PydanticUndefined

MODELS: dict[str, list[str]] = {
    "Closed loop (`riskplan simulate`, `configs/simulate_*.yaml`)": [
        "riskplan.experiments.config:SimulationConfig",
        "riskplan.experiments.config:PredictorConfig",
        "riskplan.experiments.config:RenderConfig",
    ],
    "Planners (`planner:`) and the decision layer (`safety:`)": [
        "riskplan.planning.mpcc.config:MPCCConfig",
        "riskplan.planning.mpcc.config:SolverOptions",
        "riskplan.planning.mpcc.config:AcadosOptions",
        "riskplan.risk.field:RiskFieldConfig",
        "riskplan.planning.decision:DecisionConfig",
        "riskplan.planning.pdm_closed:PDMClosedConfig",
        "riskplan.planning.pdm_closed:IDMParameters",
        "riskplan.planning.gpir_st:GPIRConfig",
        "riskplan.planning.sumo_driver:SumoDriverConfig",
    ],
    "Campaigns (`riskplan campaign`, `configs/campaign_*.yaml`)": [
        "riskplan.experiments.campaign:CampaignConfig",
        "riskplan.experiments.campaign:MethodSpec",
    ],
    "Prediction evaluation (`riskplan eval-prediction`)": [
        "riskplan.experiments.prediction_eval.evaluate:PredictionEvalConfig",
        "riskplan.prediction.trtp.path_projection:TRTPDecodeConfig",
    ],
    "TRTP training (`riskplan train`, `configs/trtp_*.yaml`)": [
        "riskplan.prediction.trtp.train:TRTPTrainFile",
        "riskplan.prediction.trtp.model.trtp:TRTPConfig",
        "riskplan.prediction.trtp.batching:InputScaling",
        "riskplan.prediction.trtp.train:TrainConfig",
        "riskplan.prediction.trtp.loss:LossConfig",
        "riskplan.prediction.trtp.augment:StartOffsetConfig",
        "riskplan.prediction.trtp.augment:HistoryNoiseConfig",
    ],
    "Datasets (`riskplan data build`, `configs/data_*.yaml`)": [
        "riskplan.data.build:DatasetConfig",
        "riskplan.data.windows:SampleConfig",
        "riskplan.maps.lane_paths:PathConfig",
        "riskplan.data.sumo_traffic:SumoDatasetConfig",
        "riskplan.data.sumo_traffic:SumoTrafficConfig",
        "riskplan.data.sumo_traffic:NetworkSpec",
        "riskplan.data.sumo_traffic:VehicleTypeRanges",
        "riskplan.data.sumo_traffic:Range",
        "riskplan.data.scenarionet:ScenarioNetDatasetConfig",
        "riskplan.data.nuscenes_source:NuScenesDatasetConfig",
    ],
    "Scenarios (`scenario.yaml`, `riskplan scenario new`)": [
        "riskplan.sim.scenario:ScenarioSpec",
        "riskplan.sim.scenario:EgoSpec",
        "riskplan.sim.scenario:GoalSpec",
        "riskplan.sim.scenario:TrafficGroup",
        "riskplan.sim.scenario:RouteChoice",
        "riskplan.sim.scenario:BehaviourSpec",
        "riskplan.sim.scenario:VehicleTypeSpec",
        "riskplan.sim.builder:BuilderOptions",
    ],
    "Parallel runs (`--workers`, `--ray-address`)": [
        "riskplan.parallel:ParallelConfig",
    ],
}

PAGE = "reference/configuration.md"


def load(path: str) -> type[BaseModel]:
    module, _, name = path.partition(":")
    return getattr(importlib.import_module(module), name)


def type_name(annotation: object) -> str:
    """A field's type as a reader would write it (``float``, ``list[int]``, ``'ipopt' | 'acados'``, ``MPCCBounds``)."""
    if annotation is type(None):
        return "None"
    origin, args = typing.get_origin(annotation), typing.get_args(annotation)
    if origin is typing.Literal:
        return " | ".join(repr(a) for a in args)
    if origin in (typing.Union, types.UnionType):
        return " | ".join(type_name(a) for a in args)
    if origin is typing.Annotated:
        return type_name(args[0])
    if origin is not None:
        inner = ", ".join("..." if a is Ellipsis else type_name(a) for a in args)
        return f"{getattr(origin, '__name__', str(origin))}[{inner}]"
    return getattr(annotation, "__name__", str(annotation).replace("typing.", ""))


def default_text(field) -> str:
    if field.is_required():
        return "required"
    value = field.default_factory() if field.default is PydanticUndefined else field.default
    if isinstance(value, BaseModel):
        return f"see {type(value).__name__}"
    return f"`{value!r}`"


def cell(text: str) -> str:
    return text.replace("|", "\\|").replace("\n", " ")


def model_table(model: type[BaseModel]) -> list[str]:
    doc = " ".join((model.__doc__ or "").split())
    lines = [f"### {model.__name__}", "", f"`{model.__module__}.{model.__name__}`: {doc}", "",
             "| key | type | default | description |", "| --- | --- | --- | --- |"]
    for key, field in model.model_fields.items():
        lines.append(f"| `{key}` | {cell(type_name(field.annotation))} | {cell(default_text(field))} | "
                     f"{cell(field.description or '')} |")
    return lines + [""]


def page() -> str:
    lines = ["# Configuration reference", "",
             "Generated when the site is built, from the pydantic models the config files are read into (an "
             "unknown key is an error). YAML keys nest as the tables do: a key whose type is another model takes a "
             "mapping of that model's keys; flags of a command override its file.", ""]
    for section, paths in MODELS.items():
        lines += [f"## {section}", ""]
        for path in paths:
            lines += model_table(load(path))
    return "\n".join(lines)


def on_files(files, config):
    """Add the generated page to the site (nothing is written into docs/)."""
    from mkdocs.structure.files import File

    root = str(Path(config.config_file_path).resolve().parent)
    if root not in sys.path:
        sys.path.insert(0, root)  # the working tree's riskplan, not an installed copy elsewhere
    files.append(File.generated(config, PAGE, content=page()))
    return files
