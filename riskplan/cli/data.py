"""``riskplan data``: build a dataset cache from a source (SUMO traffic, ScenarioNet scenes, ...) and inspect one."""

from __future__ import annotations

from pathlib import Path
from typing import Optional

import typer

from riskplan.cli.app import app
from riskplan.cli.options import RAY_ADDRESS, WORKERS

data_app = typer.Typer(help="Build and inspect TRTP dataset caches.", no_args_is_help=True, add_completion=False)
app.add_typer(data_app, name="data")


@data_app.command("build")
def build(
    source: str = typer.Option(..., "--source", help="Data source: sumo | scenarionet | nuscenes | interaction (INTERACTION drone recordings with Lanelet2 maps)."),
    out: Path = typer.Option(..., "--out", help="Cache directory to write (a rerun resumes it)."),
    config: Optional[Path] = typer.Option(None, "--config", help="Dataset YAML, e.g. configs/data_sumo.yaml."),
    input_dir: Optional[Path] = typer.Option(
        None, "--input", "--dataroot", help="Input folder (scenarionet: dir of .pkl files; nuscenes: the dataroot)."
    ),
    seed: int = typer.Option(0, "--seed", help="Dataset seed (same seed and config give the same dataset)."),
    quiet: bool = typer.Option(False, "--quiet", help="No progress bar."),
    workers: int = WORKERS,
    ray_address: Optional[str] = RAY_ADDRESS,
    version: Optional[str] = typer.Option(None, "--version", help="nuscenes: v1.0-trainval (default) or v1.0-mini."),
    splits: Optional[list[str]] = typer.Option(
        None, "--split", help="nuscenes: challenge split to build (repeatable; default: all of the version)."
    ),
) -> None:
    """Build (or resume) a dataset cache: samples per split as compressed shards, lane graphs, manifest.json."""
    from riskplan.config import load_config
    from riskplan.data.build import write_cache
    from riskplan.data.sources import get_source
    from riskplan.io import check_output_folder
    from riskplan.parallel import ParallelConfig

    check_output_folder(out)
    src = get_source(source)
    overrides = {k: v for k, v in {"version": version, "splits": splits}.items() if v}
    cfg = load_config(src.config_model, config, overrides)
    jobs = src.jobs(cfg, seed, input_dir, out)
    parallel = ParallelConfig(workers=workers, ray_address=ray_address)
    manifest = write_cache(out, source, cfg, seed, jobs, progress=not quiet, parallel=parallel)
    typer.echo(_summary(manifest, out))


@data_app.command("info")
def info(cache_dir: Path = typer.Argument(..., help="A dataset cache directory.")) -> None:
    """Print a cache's source, seed, version, status, and per split the samples, scenes and maps."""
    from riskplan.data.cache import read_manifest

    typer.echo(_summary(read_manifest(cache_dir), cache_dir))


def _summary(manifest: dict, cache_dir: Path) -> str:
    size = sum(p.stat().st_size for p in Path(cache_dir).rglob("*") if p.is_file())
    lines = [
        f"{cache_dir}: source={manifest['source']} seed={manifest['seed']} riskplan={manifest['riskplan_version']} "
        f"status={manifest['status']} jobs={manifest['jobs_done']}/{manifest['jobs_total']} size={size / 1e6:.1f} MB",
    ]
    for name, entry in sorted(manifest["splits"].items()):
        maps = entry["map_ids"]
        shown = ", ".join(maps[:6]) + (f", ... ({len(maps)} maps)" if len(maps) > 6 else "")
        lines.append(f"  {name:<6} samples={entry['samples']:<7} scenes={entry['scenes']:<5} maps: {shown}")
    if manifest.get("maps_in_several_splits"):
        lines.append(f"  maps shared by several splits: {', '.join(manifest['maps_in_several_splits'])}")
    return "\n".join(lines)
