"""The ``riskplan`` command line (``riskplan.cli:main``): the typer app and one module per family of commands."""

from riskplan.cli.app import app, main

# Importing a command module registers its commands on ``app``; ``riskplan --help`` lists them in this order.
from riskplan.cli import simulate  # simulate, render, demo, campaign
from riskplan.cli import train
from riskplan.cli import eval_prediction
from riskplan.cli import calibrate
from riskplan.cli import data  # data build, data info
from riskplan.cli import scenario  # scenario new, list, show, from-log
from riskplan.cli import log_replay  # simulate-log

__all__ = ["app", "main"]
