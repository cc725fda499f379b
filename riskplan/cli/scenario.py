"""``riskplan scenario``: build a scenario from a road network (and list the junctions it can build on), list the
library, draw one."""

from __future__ import annotations

from pathlib import Path
from typing import Optional

import typer

from riskplan.cli.app import app

scenario_app = typer.Typer(help="Build, list and draw closed-loop scenarios.", no_args_is_help=True,
                           add_completion=False)  # fmt: skip
app.add_typer(scenario_app, name="scenario")


@scenario_app.command("new")
def new(
    map_path: Path = typer.Option(..., "--map", help="Road network: an OpenDRIVE .xodr (imported with netconvert, "
                                  "traffic lights off) or a SUMO .net.xml."),
    junction: str = typer.Option(..., "--junction", help="Junction (SUMO node id) where the ego meets traffic."),
    manoeuvre: str = typer.Option(..., "--manoeuvre", help="left | right | straight | merge (from a minor road "
                                  "into the main road, whichever way it turns)."),
    out: Path = typer.Option(..., "--out", help="Scenario folder to create (its name names the scenario)."),
    approach: Optional[str] = typer.Option(None, "--approach", help="Edge the ego arrives on (default: the "
                                           "longest one allowing the manoeuvre)."),
    vehicles: int = typer.Option(1, "--vehicles", min=1, help="Vehicles per conflicting approach (2+: dense)."),
    approach_m: float = typer.Option(30.0, "--approach-m", help="Ego starts this many metres before the junction."),
) -> None:
    """Build a scenario folder (net + scenario.yaml): the ego's route through the junction, and traffic on every
    approach whose path meets it, timed to arrive with the ego and breaking the rules as in the paper."""
    from riskplan.config import build_config
    from riskplan.errors import UserError
    from riskplan.io import check_output_folder
    from riskplan.sim.builder import DIRECTIONS, BuilderOptions, write_scenario

    if manoeuvre not in DIRECTIONS:
        raise UserError(f"unknown manoeuvre {manoeuvre!r}: use {', '.join(DIRECTIONS)}")
    check_output_folder(out)
    options = build_config(BuilderOptions, {"vehicles_per_approach": vehicles, "approach_m": approach_m},
                           "scenario new")
    path = write_scenario(map_path, out, junction, manoeuvre, approach, options)  # type: ignore[arg-type]
    typer.echo(f"wrote {path} (run it: riskplan simulate --scenario {path.parent})")


@scenario_app.command("junctions")
def junctions(
    map_path: Path = typer.Option(..., "--map", help="Road network: an OpenDRIVE .xodr (imported as `scenario new` "
                                  "imports it) or a SUMO .net.xml."),
    figure: Optional[Path] = typer.Option(None, "--figure", help="Also draw the map with every listed junction "
                                          "marked with its id (PNG)."),
) -> None:
    """The junctions `scenario new` can build on: id (its --junction), position, the edges arriving there (its
    --approach) and the manoeuvres it builds (its --manoeuvre); junctions with traffic lights are left out."""
    import tempfile

    from rich.console import Console
    from rich.table import Table

    from riskplan.errors import UserError
    from riskplan.sim.builder import ScenarioBuilder
    from riskplan.sumo.netconvert import convert_network

    with tempfile.TemporaryDirectory(prefix="riskplan_junctions_") as tmp:
        builder = ScenarioBuilder(convert_network(map_path, Path(tmp) / "map.net.xml"))
        found = builder.junctions()
    if not found:
        raise UserError(f"{map_path.name} has no junction of three or more roads, without traffic lights, where a "
                        "manoeuvre meets other traffic")
    table = Table("junction", "x (m)", "y (m)", "approaches", "manoeuvres", title=f"junctions of {map_path.name}")
    for j in found:
        table.add_row(j.id, f"{j.x:.1f}", f"{j.y:.1f}", " ".join(j.approaches), " ".join(j.manoeuvres))
    Console(width=160).print(table)
    if figure is not None:
        from riskplan.viz.junction_plot import plot_junctions

        path = plot_junctions(builder.lane_graph, found, figure, f"junctions of {map_path.name}")
        typer.echo(f"wrote {path}")


@scenario_app.command("list")
def list_(
    free_flow: bool = typer.Option(False, "--free-flow", help="Also measure each scenario's free-flow time (the "
                                   "shipped CSP + MPCC config, no traffic; a few seconds per scenario)."),
) -> None:
    """The scenario library: name, vehicles, time limit, description."""
    from rich.console import Console
    from rich.table import Table

    from riskplan.sim.scenario import list_scenarios, load_scenario

    table = Table("scenario", "vehicles", "time limit (s)", *(["free flow (s)"] if free_flow else []), "description")
    for name in list_scenarios():
        spec = load_scenario(name)
        cells = [name, str(sum(g.count for g in spec.traffic)), f"{spec.time_limit:.0f}"]
        if free_flow:
            cells.append(_free_flow_cell(name))
        table.add_row(*cells, spec.description)
    Console(width=160).print(table)


def _free_flow_cell(name: str) -> str:
    from riskplan.config import load_config
    from riskplan.experiments.config import SimulationConfig
    from riskplan.experiments.experiment import free_flow_episode

    root = Path(__file__).resolve().parents[2] / "configs" / "simulate_csp.yaml"
    config = load_config(SimulationConfig, root if root.is_file() else None, {"scenario": name})
    record = free_flow_episode(config)
    return f"{record.t_end:.2f}" if record.outcome == "success" else record.outcome


@scenario_app.command("show")
def show(
    scenario: str = typer.Argument(..., help="A library scenario name, or a scenario folder / yaml."),
    out: Optional[Path] = typer.Option(None, "--out", help="PNG to write (default: <scenario>.png here)."),
) -> None:
    """Draw a scenario: map, ego route and goal, traffic routes with their depart stretches, conflict points."""
    from riskplan.sim.scenario import load_scenario
    from riskplan.viz.scenario_plot import plot_scenario

    spec = load_scenario(scenario)
    typer.echo(f"wrote {plot_scenario(spec, out or Path(f'{spec.name}.png'))}")


@scenario_app.command("from-log")
def from_log(
    data: Path = typer.Option(..., "--data", help="The INTERACTION dataset folder (maps/, recorded_trackfiles/)."),
    locations: list[str] = typer.Option(..., "--location", "-l", help="Location to search (repeatable), e.g. "
                                        "DR_USA_Intersection_EP0."),
    out: Path = typer.Option(..., "--out", "-o", help="YAML file to write the scenarios to."),
    duration: float = typer.Option(8.0, "--duration", min=1.0, help="Seconds per scenario."),
    lead: float = typer.Option(3.0, "--lead", min=0.0, help="Seconds from a scenario's start to the ego's meeting."),
) -> None:
    """Closed-loop scenarios from recordings: every recorded car whose path another car crosses or joins within a
    few seconds is an ego (riskplan.sim.log_scenario.meetings); writes recording, ego track, start and duration of
    each (split test: the dataset's validation recordings; tune: the rest)."""
    from collections import Counter

    from riskplan.sim.log_scenario import scenarios_from_dataset, write_scenarios

    scenarios = scenarios_from_dataset(data, locations, duration, lead)
    counts = Counter((s.location, s.split) for s in scenarios)
    for (location, split), n in sorted(counts.items()):
        typer.echo(f"{location} {split}: {n}")
    typer.echo(f"wrote {write_scenarios(scenarios, out)} ({len(scenarios)} scenarios)")
