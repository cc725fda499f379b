"""Command-line options shared by the commands that run jobs in parallel (``data build``, ``simulate``,
``campaign``): where the jobs run (``riskplan.parallel.ParallelConfig``)."""

from __future__ import annotations

import typer

WORKERS = typer.Option(1, "--workers", min=1, help="Jobs (episodes, SUMO runs, scene files) in parallel in local "
                       "worker processes (1: this process).")
RAY_ADDRESS = typer.Option(None, "--ray-address", help="Run the jobs on this Ray cluster ('auto' or host:port; "
                           "'local': a Ray instance here with --workers CPUs); needs riskplan[cluster].")
REPAIR = typer.Option(False, "--repair", help="Move unreadable lines of a run folder's episodes.jsonl to "
                      "episodes.jsonl.bad and run their seeds again.")
