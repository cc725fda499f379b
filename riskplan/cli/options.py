"""Command-line options shared by several commands: where parallel jobs run (``data build``, ``simulate``,
``campaign``: ``riskplan.parallel.ParallelConfig``) and which data and TRTP checkpoint a prediction command reads
(``eval-prediction``, ``calibrate``)."""

from __future__ import annotations

import typer

WORKERS = typer.Option(1, "--workers", min=1, help="Jobs (episodes, SUMO runs, scene files) in parallel in local "
                       "worker processes (1: this process).")
RAY_ADDRESS = typer.Option(None, "--ray-address", help="Run the jobs on this Ray cluster ('auto' or host:port; "
                           "'local': a Ray instance here with --workers CPUs); needs riskplan[cluster].")
REPAIR = typer.Option(False, "--repair", help="Move unreadable lines of a run folder's episodes.jsonl to "
                      "episodes.jsonl.bad and run their seeds again.")
DATA = typer.Option(..., "--data", help="dataset cache folder (from `riskplan data build`) or dataset root")
CHECKPOINT = typer.Option(None, "--checkpoint", help="TRTP checkpoint; default: the shipped "
                          "riskplan/checkpoints/trtp_sumo.pt")
