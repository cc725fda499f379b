"""The ``riskplan`` command line: one entry point over every stage of the pipeline.

User errors (``UserError``) print one line and exit with code 2; anything else is a bug and shows a traceback.
"""

from __future__ import annotations

import importlib
import sys

import typer
from rich.console import Console

from riskplan.errors import UserError

app = typer.Typer(
    help="riskplan: TRTP prediction, risk potential field and MPCC planning in SUMO traffic.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)

# (module, attribute, command name): commands are plain functions registered here; sub-apps are typer.Typer objects.
_COMMANDS = [
    ("riskplan.cli.simulate", "simulate", "simulate"),
    ("riskplan.cli.simulate", "render", "render"),
    ("riskplan.cli.simulate", "demo", "demo"),
    ("riskplan.cli.simulate", "campaign", "campaign"),
    ("riskplan.cli.train", "train", "train"),
    ("riskplan.cli.eval_prediction", "eval_prediction", "eval-prediction"),
]
_SUB_APPS = [("riskplan.cli.data", "data_app", "data"), ("riskplan.cli.scenario", "scenario_app", "scenario")]


def _register() -> None:
    for module, attr, name in _COMMANDS:
        app.command(name)(getattr(importlib.import_module(module), attr))
    for module, attr, name in _SUB_APPS:
        app.add_typer(getattr(importlib.import_module(module), attr), name=name)


_register()


def main() -> None:
    """Console-script entry point: usage errors are typer's; user errors become one red line and exit 2."""
    try:
        app()
    except UserError as exc:
        Console(stderr=True, soft_wrap=True).print(f"[bold red]error:[/] {exc}", highlight=False)
        sys.exit(2)


if __name__ == "__main__":
    main()
