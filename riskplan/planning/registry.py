"""Planner registry: the closed loop asks for a planner by its config's ``name``; each name maps to a factory
``(config, context) -> Planner``. Every planner can be wrapped by the safety layer (``riskplan.planning.safety``)."""

from __future__ import annotations

from collections.abc import Callable

from riskplan.errors import UserError
from riskplan.planning.base import Planner, PlanningContext


def _make_mpcc(config, context: PlanningContext) -> Planner:
    from riskplan.planning.mpcc import MPCCPlanner

    return MPCCPlanner(config.model_copy(update={"wheelbase": context.wheelbase, "Ts": context.Ts}), context.reference)


def _make_pdm_closed(config, context: PlanningContext) -> Planner:
    from riskplan.planning.pdm_closed import PDMClosedPlanner

    return PDMClosedPlanner(config, context)


def _make_sumo_driver(config, context: PlanningContext) -> Planner:
    from riskplan.planning.sumo_driver import SumoDriverPlanner

    return SumoDriverPlanner(config, context)


def _make_gpir_st(config, context: PlanningContext) -> Planner:
    from riskplan.planning.gpir_st import GPIRPlanner

    return GPIRPlanner(config, context)


PLANNERS: dict[str, Callable[..., Planner]] = {
    "mpcc": _make_mpcc, "pdm_closed": _make_pdm_closed, "gpir_st": _make_gpir_st, "sumo_driver": _make_sumo_driver,
}


def make_planner(config, context: PlanningContext) -> Planner:
    """The planner ``config.name`` names, built for ``context``."""
    try:
        factory = PLANNERS[config.name]
    except KeyError:
        raise UserError(f"unknown planner {config.name!r}: choose one of {', '.join(sorted(PLANNERS))}") from None
    return factory(config, context)
