"""Planner registry: the closed loop asks for a planner by its config's ``name``; each entry owns its factory
``(config, context) -> Planner``, its config model and its label in result tables. Every planner can be wrapped by
the safety layer (``riskplan.planning.safety``). Step, wheelbase and vehicle limits reach a planner only through
the ``PlanningContext``."""

from __future__ import annotations

from riskplan.planning.base import Planner, PlanningContext
from riskplan.planning.gpir_st import GPIRConfig, GPIRPlanner
from riskplan.planning.mpcc.config import MPCCConfig
from riskplan.planning.pdm_closed import PDMClosedConfig, PDMClosedPlanner
from riskplan.planning.sumo_driver import SumoDriverConfig, SumoDriverPlanner
from riskplan.registry import Registry

PLANNERS = Registry[Planner]("planner")


@PLANNERS.register("mpcc", label="MPCC", config=MPCCConfig)
def _make_mpcc(config: MPCCConfig, context: PlanningContext) -> Planner:
    from riskplan.planning.mpcc.planner import MPCCPlanner  # the solver modules load only when one is built

    return MPCCPlanner(config, context)


@PLANNERS.register("pdm_closed", label="PDM-Closed", config=PDMClosedConfig)
def _make_pdm_closed(config: PDMClosedConfig, context: PlanningContext) -> Planner:
    return PDMClosedPlanner(config, context)


@PLANNERS.register("gpir_st", label="GPIR s-t", config=GPIRConfig)
def _make_gpir_st(config: GPIRConfig, context: PlanningContext) -> Planner:
    return GPIRPlanner(config, context)


@PLANNERS.register("sumo_driver", label="SUMO driver", config=SumoDriverConfig)
def _make_sumo_driver(config: SumoDriverConfig, context: PlanningContext) -> Planner:
    return SumoDriverPlanner(config, context)


def make_planner(config, context: PlanningContext) -> Planner:
    """The planner ``config.name`` names, built for ``context`` (an unknown name is a UserError)."""
    return PLANNERS.build(config.name, config, context)
