"""The sources of ``riskplan data build --source``, by name; each factory imports its module only when chosen (the
modules import ``riskplan.data.build`` for the job types, so the registry sits above them)."""

from __future__ import annotations

from riskplan.data.build import DataSource
from riskplan.registry import Registry

DATA_SOURCES = Registry[DataSource]("data source")


@DATA_SOURCES.register("sumo", label="SUMO traffic")
def _sumo() -> DataSource:
    from riskplan.data.sumo_traffic import SOURCE

    return SOURCE


@DATA_SOURCES.register("scenarionet", label="ScenarioNet")
def _scenarionet() -> DataSource:
    from riskplan.data.scenarionet import SOURCE

    return SOURCE


@DATA_SOURCES.register("nuscenes", label="nuScenes")
def _nuscenes() -> DataSource:
    from riskplan.data.nuscenes_source import SOURCE

    return SOURCE


@DATA_SOURCES.register("interaction", label="INTERACTION")
def _interaction() -> DataSource:
    from riskplan.data.interaction import SOURCE

    return SOURCE


def get_source(name: str) -> DataSource:
    """The registered source ``name``; an unknown name is a UserError listing the known ones."""
    return DATA_SOURCES.build(name)
