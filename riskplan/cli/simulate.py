"""CLI commands of the closed loop: ``simulate`` (seeded episodes into a run folder), ``render`` (pictures of one
episode), ``demo`` (a few episodes of every scenario, table and pictures) and ``campaign`` (methods x scenarios x
seeds and a report). Heavy imports stay in the bodies."""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Any, Optional

import typer

from riskplan.cli.app import app
from riskplan.cli.options import RAY_ADDRESS, REPAIR, WORKERS


def _simulation_config(config: Optional[Path], **flags: Any):
    """Defaults, then the YAML file, then the flags that were given."""
    from riskplan.config import load_config
    from riskplan.experiments.config import SimulationConfig

    overrides: dict[str, Any] = {}
    for key, value in flags.items():
        if value is None:
            continue
        if key in ("predictor", "checkpoint"):
            overrides.setdefault("predictor", {})["name" if key == "predictor" else key] = str(value)
        else:
            overrides[key] = value
    return load_config(SimulationConfig, config, overrides)


def _print_table(rows) -> None:
    from rich.console import Console
    from rich.table import Table

    from riskplan.experiments.results import SHORT_HEADER, short_cells

    table = Table(*SHORT_HEADER, title="closed-loop results (every column: summary.md)")
    for row in rows:
        table.add_row(*short_cells(row))
    console = Console(width=None if sys.stdout.isatty() else 100)
    console.print(table)
    console.print("time: mean over the successful episodes ± the half width of its 95 % t-interval; / free flow: "
                  "that mean over the time without traffic", style="dim")


@app.command("simulate")
def simulate(
    scenario: Optional[str] = typer.Option(
        None, "--scenario", "-s", help="Scenario name (left_turn, merge) or a scenario YAML file. (default: left_turn)"
    ),
    predictor: Optional[str] = typer.Option(
        None, "--predictor", "-p", help="Predictor of the ego: csp or trtp; oracle / oracle_route (diagnostics: the "
        "true future / true route from a first run of the seed without the ego). (default: csp)"
    ),
    checkpoint: Optional[Path] = typer.Option(
        None, "--checkpoint", help="TRTP checkpoint. (default: riskplan/checkpoints/trtp_sumo.pt)"
    ),
    episodes: Optional[int] = typer.Option(
        None, "--episodes", "-n", min=1, help="Number of episodes; episode i uses seed SEED+i. (default: 20)"
    ),
    seed: Optional[int] = typer.Option(None, "--seed", min=0, help="Seed of the first episode. (default: 0)"),
    time_limit: Optional[float] = typer.Option(
        None, "--time-limit", help="Seconds per episode, replacing the scenario's limit."
    ),
    out: Optional[Path] = typer.Option(
        None, "--out", "-o", help="Run folder. (default: runs/<scenario>_<predictor>)"
    ),
    config: Optional[Path] = typer.Option(
        None, "--config", "-c", help="SimulationConfig YAML (planner weights, prediction rate, ...); flags override it."
    ),
    quiet: bool = typer.Option(False, "--quiet", "-q", help="No progress bar and no table."),
    workers: int = WORKERS,
    ray_address: Optional[str] = RAY_ADDRESS,
    repair: bool = REPAIR,
) -> None:
    """Run closed-loop episodes (SUMO traffic + predictor + MPCC) and write the results table.

    Episodes are appended to OUT/episodes.jsonl as they finish; a rerun skips the seeds already there (resume).

    Also writes OUT/summary.md, OUT/summary.csv (the paper's table) and OUT/run.json (config, version, machine).
    """
    from riskplan.experiments.experiment import run_experiment
    from riskplan.parallel import ParallelConfig

    cfg = _simulation_config(config, scenario=scenario, predictor=predictor, checkpoint=checkpoint,
                             episodes=episodes, seed=seed, time_limit_s=time_limit)  # fmt: skip
    out = out or Path("runs") / f"{Path(cfg.scenario).stem}_{cfg.predictor.name}"
    parallel = ParallelConfig(workers=workers, ray_address=ray_address)
    summary = run_experiment(cfg, out, show_progress=not quiet, parallel=parallel, repair=repair)
    if not quiet:
        _print_table([summary])
    typer.echo(f"results in {out}/ (summary.md, summary.csv, episodes.jsonl, run.json)")


@app.command("render")
def render(
    run: Path = typer.Option(..., "--run", "-r", help="Run folder written by `riskplan simulate`."),
    episode: int = typer.Option(
        0, "--episode", "-e", min=0, help="Episode index within the run (seed = run seed + index)."
    ),
    out: Optional[Path] = typer.Option(
        None, "--out", "-o", help="Picture folder. (default: RUN/render/episode_<index>)"
    ),
    rerun: bool = typer.Option(
        False, "--rerun", help="Also write OUT/episode.rrd, a Rerun recording (map, vehicles, predicted modes, risk "
        "field, plan, safety state on a sim_time timeline; open with `rerun FILE`; needs the viz extra)."
    ),
) -> None:
    """Draw one episode of a run: key-frame strip (PNG) and animation (GIF, or MP4 via the run's render config).

    The episode is re-simulated from its seed with the run's config and checked against the stored one.
    """
    from riskplan.experiments.replay import pictures_folder, replay_episode
    from riskplan.io import check_output_folder
    from riskplan.viz.animation import write_episode_pictures

    if rerun:
        from riskplan.viz.rerun_log import require_rerun

        require_rerun()  # before the re-simulation
    out = out if out is not None else pictures_folder(run, episode)
    check_output_folder(out)
    replay = replay_episode(run, episode)
    key_frames, animation = write_episode_pictures(replay.record, out, replay.config.render, replay.method)
    if replay.reproduced is False:
        typer.secho("warning: the re-simulated episode differs from the stored one (solver time limit hit?)",
                    fg="yellow", err=True)  # fmt: skip
    typer.echo(f"{replay.record.outcome} at {replay.record.t_end:.2f} s: {key_frames}, {animation}")
    if rerun:
        from riskplan.experiments.episode_log import episode_log
        from riskplan.viz.rerun_log import write_rrd

        log = episode_log(replay.record, replay.config.render)
        typer.echo(f"rerun recording: {write_rrd(log, out / 'episode.rrd')}")


# The demo's default scenarios: the paper's two and two of the library's others; `--scenario all` runs every one.
DEMO_SCENARIOS = ["left_turn", "merge", "roundabout", "town04_left_turn"]


@app.command("demo")
def demo(
    out: Path = typer.Option(Path("runs/demo"), "--out", "-o", help="Folder for every scenario's run and pictures."),
    episodes: int = typer.Option(2, "--episodes", "-n", min=1, help="Episodes per scenario."),
    seed: int = typer.Option(0, "--seed", min=0, help="Seed of the first episode."),
    predictor: Optional[str] = typer.Option(
        None, "--predictor", "-p", help="csp or trtp. (default: trtp if its shipped checkpoint exists, else csp)"
    ),
    config: Optional[Path] = typer.Option(
        None, "--config", "-c", help="SimulationConfig YAML applied to every scenario."
    ),
    scenarios: Optional[list[str]] = typer.Option(
        None, "--scenario", "-s", help="Scenario to run (repeatable; 'all' for the whole library). (default: "
        + ", ".join(DEMO_SCENARIOS) + ")"
    ),
    workers: int = typer.Option(2, "--workers", min=1, help="Scenarios run and drawn in parallel processes."),
) -> None:
    """A few closed-loop episodes of each scenario: results table, key frames and animations.

    Writes OUT/<scenario>/ (a run folder each, pictures of its first episode in render/episode_000/) and
    OUT/summary.md. Scenarios run side by side in ``--workers`` processes, each drawing its own pictures.
    """
    from riskplan.experiments.predictors import default_predictor_name
    from riskplan.experiments.results import markdown_table, scenario_names
    from riskplan.io import atomic_write_text, check_output_folder, make_output_folder
    from riskplan.parallel import ParallelConfig, run_jobs
    from riskplan.sim.scenario import list_scenarios, load_scenario

    name = predictor or default_predictor_name()
    why = "chosen" if predictor else ("shipped checkpoint found" if name == "trtp" else "no TRTP checkpoint shipped")
    typer.echo(f"predictor: {name} ({why})")
    if not scenarios:
        scenarios = DEMO_SCENARIOS
    elif scenarios == ["all"]:
        scenarios = list_scenarios()
    check_output_folder(out)
    for scenario in scenarios:  # every name checked before anything runs
        load_scenario(scenario)
    names = scenario_names(scenarios)
    jobs = [(scenario, _simulation_config(config, scenario=scenario, predictor=name, episodes=episodes, seed=seed),
             out / names[scenario]) for scenario in scenarios]  # inside OUT for a scenario given as a path too
    rows = {}
    for (scenario, _, _), (row, files) in run_jobs(_demo_scenario, jobs, ParallelConfig(workers=workers)):
        rows[scenario] = row
        typer.echo(f"{scenario}: pictures {files[0]}, {files[1]}")
    ordered = [rows[scenario] for scenario in scenarios]
    atomic_write_text(make_output_folder(out) / "summary.md", markdown_table(ordered))
    _print_table(ordered)
    typer.echo(f"table in {out / 'summary.md'}")


def _demo_scenario(job) -> tuple:
    """One demo scenario: its episodes into ``run_dir``, then the first episode's pictures (re-simulated when the
    episodes were there already)."""
    from riskplan.experiments.experiment import run_experiment
    from riskplan.experiments.predictors import method_label
    from riskplan.experiments.replay import pictures_folder, replay_episode
    from riskplan.viz.animation import write_episode_pictures

    _, cfg, run_dir = job
    kept = []
    row = run_experiment(cfg, run_dir, show_progress=False, detail_seeds=frozenset({cfg.seed}), on_record=kept.append)
    if kept:
        record, render, method = kept[0], cfg.render, method_label(cfg)
    else:  # resumed: the first episode was simulated earlier
        replay = replay_episode(run_dir, 0)
        record, render, method = replay.record, replay.config.render, replay.method
    return row, write_episode_pictures(record, pictures_folder(run_dir, 0), render, method)


@app.command("campaign")
def campaign(
    config: Path = typer.Option(..., "--config", "-c", help="Campaign YAML: scenarios, methods, seeds "
                                "(example: configs/campaign_paper.yaml)."),
    out: Optional[Path] = typer.Option(None, "--out", "-o", help="Campaign folder. (default: runs/campaign_<name>)"),
    episodes: Optional[int] = typer.Option(None, "--episodes", "-n", min=1, help="Episodes per cell, replacing the "
                                           "file's (a larger number extends a finished campaign); of a replay "
                                           "campaign: the number of scenarios, replacing its `limit`."),
    data: Optional[Path] = typer.Option(None, "--data", help="Replay campaigns: the recorded dataset's folder "
                                        "(INTERACTION release layout), replacing the campaign's `data`."),
    workers: int = WORKERS,
    ray_address: Optional[str] = RAY_ADDRESS,
    methods: Optional[str] = typer.Option(None, "--methods", help="Only these methods: labels, comma-separated "
                                          "(e.g. 'TRTP + MPCC,CSP + MPCC'); the report covers them."),
    quiet: bool = typer.Option(False, "--quiet", "-q", help="No progress bar."),
    repair: bool = REPAIR,
) -> None:
    """Run a comparison campaign (methods x scenarios x seeds) and write its report. A campaign naming
    `log_scenarios` is a replay campaign instead: methods x recorded scenarios x replay worlds, nuPlan's scores
    (riskplan.experiments.log_campaign; example: configs/campaign_replay.yaml, with --data).

    Every (scenario, method) cell is a run folder under OUT/runs/; episodes are appended as they finish, so a rerun
    after a crash only runs what is missing. OUT/report/ holds one table per scenario in the paper's format with the
    planning metrics (markdown + CSV), tests against the reference method, speed-over-time curves, box plots,
    key frames of one seed per method and the workers' memory. A `rerun` block in the file (seeds, methods) adds
    Rerun recordings of those episodes: OUT/runs/<scenario>/<method>/rerun/seed_<n>.rrd (needs the viz extra).
    """
    from riskplan.errors import UserError
    from riskplan.experiments.campaign import load_campaign, run_campaign
    from riskplan.experiments.log_campaign import is_log_campaign, load_log_campaign, run_log_campaign
    from riskplan.parallel import ParallelConfig
    from riskplan.viz import campaign_figures

    labels = [methods] if methods else None  # split against the campaign's own labels (they may hold commas)
    parallel = ParallelConfig(workers=workers, ray_address=ray_address)
    if is_log_campaign(config):
        if repair:
            raise UserError("--repair is for SUMO campaigns: delete an unreadable line of a replay campaign's "
                            "episodes.jsonl instead (its episode then runs again)")
        data_root = None if data is None else str(data)
        name = load_log_campaign(config, data_root, episodes, labels)[0].name
        out = out or Path("runs") / f"campaign_{name}"
        run_log_campaign(config, out, data_root, episodes, parallel, show_progress=not quiet, methods=labels)
        typer.echo(f"report in {out / 'report' / 'report.md'}")
        return
    if data is not None:
        raise UserError(f"--data is for replay campaigns (a campaign with `log_scenarios`); {config} is none")
    name = load_campaign(config, episodes, labels)[0].name  # every cell validated: bad input fails before anything runs
    out = out or Path("runs") / f"campaign_{name}"
    run_campaign(config, out, campaign_figures, parallel, show_progress=not quiet, episodes=episodes, methods=labels, repair=repair)
    typer.echo(f"report in {out / 'report' / 'report.md'}")
