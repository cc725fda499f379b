"""The ``riskplan`` command line: one typer app over every stage of the pipeline; each module of ``riskplan.cli``
registers its commands on it (their heavy imports stay in the command bodies, so ``riskplan --help`` is quick).

User errors (``UserError``) print one line and exit with code 2; anything else is a bug and shows a traceback.
"""

from __future__ import annotations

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


def main() -> None:
    """Console-script entry point: usage errors are typer's; user errors become one red line and exit 2."""
    try:
        app()
    except UserError as exc:
        Console(stderr=True, soft_wrap=True).print(f"[bold red]error:[/] {exc}", highlight=False)
        sys.exit(2)
