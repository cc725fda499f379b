"""``riskplan eval-prediction``: nuScenes-style metrics of TRTP and the baselines on a dataset split, as Markdown,
CSV and JSON tables plus a grid of example pictures and the top mode's reliability diagram."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Optional

import typer

from riskplan.cli.app import app
from riskplan.cli.options import CHECKPOINT, DATA
from riskplan.io import sha256_file

PATH_BASED_METHODS = ("TRTP", "CS-paths")  # one mode per candidate path: their off-road modes can be classified


def _read_temperature(path: Path, checkpoint: Path) -> float:
    """The temperature in a ``riskplan calibrate`` JSON; a missing file, or one fitted for another checkpoint
    (by SHA-256), is a UserError."""
    from riskplan.errors import UserError

    if not path.is_file():
        raise UserError(f"calibration file not found: {path} (write one with `riskplan calibrate`)")
    record = json.loads(path.read_text())
    if record["checkpoint"]["sha256"] != sha256_file(checkpoint):
        raise UserError(f"{path} was fitted for {record['checkpoint']['path']}, not for {checkpoint}")
    return float(record["temperature"])


def _plot_examples(samples, scores, data, config, out_dir: Path) -> Path | None:
    """Pick ``config.plots`` scored samples (moving ones first, seeded) and draw the chosen method's modes."""
    import numpy as np

    from riskplan.experiments.prediction_eval.evaluate import final_displacement
    from riskplan.viz.prediction_plots import plot_prediction_grid

    chosen = next((s for s in scores if s.name.lower() == config.plot_method.lower()), None)
    if chosen is None and config.plot_method in config.methods:
        chosen = scores[config.methods.index(config.plot_method)]
    chosen = chosen or next((s for s in scores if not s.oracle), scores[0])
    rng = np.random.default_rng(config.seed)
    moving = np.flatnonzero(final_displacement(samples) > config.moving_threshold_m)
    still = np.setdiff1d(np.arange(len(samples)), moving)
    picks = np.concatenate([rng.permutation(moving), rng.permutation(still)])[: config.plots]
    tol = f"{config.miss_tolerance_m:g}"
    k = max(config.ks)
    captions = [
        f"minADE_{k} {chosen.values[f'MinADE_{k}'][i]:.2f} m, minFDE_{k} {chosen.values[f'MinFDE_{k}'][i]:.2f} m, "
        f"{'miss' if chosen.values[f'MissRateTopK_{tol}_{k}'][i] else 'hit'} @{k}, {chosen.num_modes[i]} modes"
        for i in picks
    ]
    return plot_prediction_grid(
        [samples[i] for i in picks],
        [chosen.predictions[i] for i in picks],
        data.lane_graphs,
        out_dir / "examples.png",
        method=chosen.name,
        captions=captions,
    )


def _plot_reliability(scores, config, out_dir: Path) -> Path | None:
    """``reliability.png``: the top mode's reliability diagram of every method with probabilities (None: no such
    method)."""
    from riskplan.experiments.prediction_eval.metrics import ReliabilityBins
    from riskplan.viz.reliability_plot import plot_reliability

    bins = {s.name: ReliabilityBins.from_samples(s.confidence, s.top_hit) for s in scores if s.confidence is not None}
    if not bins:
        return None
    curves = {name: (b.counts, b.confidence, b.accuracy) for name, b in bins.items()}
    edges = next(iter(bins.values())).edges
    title = f"top mode: hit = within {config.miss_tolerance_m:g} m at every step"
    return plot_reliability(curves, edges, out_dir / "reliability.png", title)


def _write_offroad_breakdown(samples, scores, eval_data, out: Path) -> None:
    """``offroad_breakdown.md``: where each path-based method's off-road modes leave the road."""
    from riskplan.experiments.prediction_eval.offroad_breakdown import breakdown, markdown

    results = {s.name: breakdown(samples, s.predictions, eval_data.lane_graphs) for s in scores
               if s.name in PATH_BASED_METHODS}
    if results:
        (out / "offroad_breakdown.md").write_text(markdown(results))


@app.command("eval-prediction")
def eval_prediction(
    data: Path = DATA,
    split: str = typer.Option("test", "--split", help="split of the dataset to score"),
    checkpoint: Optional[Path] = CHECKPOINT,
    out: Path = typer.Option(Path("runs/pred_eval"), "--out", help="folder for metrics.md/.csv/.json, "
                                    "offroad_breakdown.md, examples.png and reliability.png"),
    source: str = typer.Option("cache", "--source", help="where the samples come from: cache (a dataset cache) or nuscenes (a dataroot)"),
    config_path: Optional[Path] = typer.Option(None, "--config", help="YAML overriding PredictionEvalConfig keys"),
    methods: Optional[str] = typer.Option(
        None, "--methods", help="comma-separated methods to score (trtp, csp, cs_paths, physics_oracle)"
    ),
    plots: Optional[int] = typer.Option(None, "--plots", help="number of example pictures (0: none; default 12)"),
    plot_method: Optional[str] = typer.Option(None, "--plot-method", help="method the pictures show (default trtp)"),
    limit: Optional[int] = typer.Option(None, "--limit", min=1, help="score only the first N samples (quick runs)"),
    seed: Optional[int] = typer.Option(None, "--seed", help="seed picking the pictured examples"),
    version: Optional[str] = typer.Option(None, "--version", help="nuScenes version (source nuscenes): v1.0-trainval"),
    submission: Optional[Path] = typer.Option(
        None, "--submission", help="nuScenes: write the challenge submission JSON here and check it with the devkit"
    ),
    submission_method: str = typer.Option("trtp", "--submission-method", help="method whose modes are submitted"),
    calibration: Optional[Path] = typer.Option(
        None, "--calibration", help="JSON of `riskplan calibrate`: also score TRTP with its fitted temperature"
    ),
) -> None:
    """Score TRTP and the baselines (CV, CS-paths, the devkit's physics ORACLE) with the nuScenes metrics
    (MinADE/MinFDE/MissRate_2 at k = 1, 5, 10 and OffRoadRate), on all windows and on the moving ones."""
    from riskplan.config import load_config
    from riskplan.errors import UserError
    from riskplan.experiments.prediction_eval.evaluate import PredictionEvalConfig, evaluate
    from riskplan.experiments.prediction_eval.methods import check_methods, make_predictors
    from riskplan.experiments.prediction_eval.eval_data import SourceRequest
    from riskplan.experiments.prediction_eval.sources import load_source
    from riskplan.experiments.predictors import DEFAULT_TRTP_CHECKPOINT
    from riskplan.io import check_output_folder

    check_output_folder(out)
    overrides: dict = {}
    if methods is not None:
        overrides["methods"] = [m.strip() for m in methods.split(",") if m.strip()]
    if plots is not None:
        overrides["plots"] = plots
    if seed is not None:
        overrides["seed"] = seed
    if plot_method is not None:
        overrides["plot_method"] = plot_method
    config = load_config(PredictionEvalConfig, config_path, overrides)
    ckpt = checkpoint if checkpoint is not None else DEFAULT_TRTP_CHECKPOINT
    check_methods(config.methods, ckpt)
    if submission is not None and source != "nuscenes":
        raise UserError("--submission writes a nuScenes challenge file: use it with --source nuscenes")
    request = SourceRequest(data=data, split=split, options={"version": version})
    eval_data = load_source(source, request)
    temperature = None
    if calibration is not None:
        if "trtp" not in config.methods:
            raise UserError("--calibration sets TRTP's temperature: score trtp too (--methods)")
        temperature = _read_temperature(calibration, ckpt)
    predictors = make_predictors(config.methods, eval_data.dt, ckpt, config.trtp_decode, temperature)
    if limit is not None:
        eval_data.samples = eval_data.samples[:limit]
        eval_data.predictions = {k: v[:limit] for k, v in eval_data.predictions.items()}
    meta = {"source": eval_data.description, "dt": eval_data.dt, "limit": limit}
    if "trtp" in config.methods:
        meta["checkpoint"] = {"path": str(ckpt), "sha256": sha256_file(ckpt)}
    if temperature is not None:
        meta["calibration"] = {"path": str(calibration), "temperature": temperature}
    _rows, scores, samples = evaluate(eval_data, predictors, config, out, meta)
    _write_offroad_breakdown(samples, scores, eval_data, out)
    figure = _plot_examples(samples, scores, eval_data, config, out) if config.plots else None
    reliability = _plot_reliability(scores, config, out)
    typer.echo((out / "metrics.md").read_text())
    if submission is not None:
        from riskplan.experiments.prediction_eval.nuscenes import comparison_table, write_challenge_outputs

        rows = write_challenge_outputs(request, scores, samples, submission_method, submission, out)
        typer.echo(f"submission {submission}; devkit compute_metrics vs ours:\n{comparison_table(rows)}")
    figures = "".join(f", {f.name}" for f in (figure, reliability) if f is not None)
    typer.echo(f"wrote {out / 'metrics.md'}, metrics.csv, metrics.json" + figures)
