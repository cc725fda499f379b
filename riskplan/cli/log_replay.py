"""``riskplan simulate-log``: the closed loop in recorded traffic (log scenarios written by ``riskplan scenario
from-log``), with the expert (the log) as the reference row and nuPlan's scores."""

from __future__ import annotations

from pathlib import Path
from typing import Optional

import typer

from riskplan.cli.app import app


@app.command("simulate-log")
def simulate_log(
    scenarios: Path = typer.Option(..., "--scenarios", help="Log scenario list (riskplan scenario from-log)."),
    data: Path = typer.Option(..., "--data", help="The INTERACTION dataset folder the scenarios come from."),
    out: Path = typer.Option(..., "--out", "-o", help="Run folder (episodes.jsonl is appended to)."),
    worlds: Optional[list[str]] = typer.Option(None, "--world", "-w", help="non_reactive or reactive (repeatable). "
                                               "(default: both)"),
    split: Optional[str] = typer.Option("test", "--split", help="Only scenarios of this split (test: the dataset's "
                                        "validation recordings; tune: the rest; 'all': every one)."),
    limit: Optional[int] = typer.Option(None, "--limit", "-n", min=1, help="At most this many scenarios."),
    config: Optional[Path] = typer.Option(None, "--config", "-c", help="SimulationConfig YAML (planner, predictor, "
                                          "...)."),
    predictor: Optional[str] = typer.Option(None, "--predictor", "-p", help="Predictor of the ego. (default: csp)"),
) -> None:
    """Run the config's planner and the expert through log scenarios in replayed traffic; print nuPlan's scores
    per method and world (means over the scenarios)."""
    from rich.console import Console
    from rich.table import Table

    from riskplan.cli.simulate import _simulation_config
    from riskplan.errors import UserError
    from riskplan.experiments.log_closed_loop import SCORE_COLUMNS, run_log_scenarios, score_rows
    from riskplan.sim.log_replay import REPLAY_MODES
    from riskplan.sim.log_scenario import read_scenarios

    modes = worlds or list(REPLAY_MODES)
    for mode in modes:
        if mode not in REPLAY_MODES:
            raise UserError(f"unknown world {mode!r}: use {', '.join(REPLAY_MODES)}")
    chosen = [s for s in read_scenarios(scenarios) if split in ("all", s.split)][:limit]
    if not chosen:
        raise UserError(f"{scenarios} holds no scenario of split {split!r}")
    cfg = _simulation_config(config, predictor=predictor)

    def progress(item) -> None:
        typer.echo(item if isinstance(item, str) else f"{item.world} {item.metrics.method} {item.scenario.name}: "
                   f"{item.metrics.outcome}, score {item.nuplan.score:.2f}")

    rows = score_rows(run_log_scenarios(cfg, data, chosen, modes, out, progress))  # type: ignore[arg-type]
    table = Table("method", "world", "episodes", "success", "collisions", *SCORE_COLUMNS, title="nuPlan scores")
    for row in rows:
        table.add_row(row["method"], row["world"], str(row["episodes"]), str(row["success"]), str(row["collisions"]),
                      *(f"{row[c]:.3f}" for c in SCORE_COLUMNS))
    Console(width=220).print(table)
    typer.echo(f"episodes in {out / 'episodes.jsonl'}")
