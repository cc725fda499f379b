"""The ``riskplan`` command line (``riskplan.cli:main``): the typer app and one module per command family."""

from riskplan.cli.app import app, main

__all__ = ["app", "main"]
