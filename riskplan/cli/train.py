"""``riskplan train``: fit TRTP on a dataset cache and write the best checkpoint."""

from __future__ import annotations

from pathlib import Path

import typer

from riskplan.cli.app import app


TRAINED_ON = {
    "sumo": "SUMO traffic only (riskplan data build --source sumo)",
    "interaction": "INTERACTION drone recordings (Zhan et al. 2019, arXiv:1910.03088); for non-commercial research "
                   "use under the dataset's terms",
}


def trained_on(data: dict, init: Path | None) -> str:
    """The card's one-line statement of the training data (and the checkpoint fine-tuned from)."""
    source = str(data.get("source", "unknown"))
    text = TRAINED_ON.get(source, f"riskplan data build --source {source}")
    return text + (f", fine-tuned from {init}" if init is not None else "")


@app.command("train")
def train(
    config: Path = typer.Option(
        Path("configs/trtp_sumo.yaml"), "--config", help="YAML with 'model' (TRTPConfig) and 'train' (TrainConfig)."
    ),
    data: Path = typer.Option(..., "--data", help="dataset cache directory written by `riskplan data build`."),
    out: Path = typer.Option(..., "--out", help="run directory: best.pt, last.pt, log.csv, summary.json."),
    seed: int = typer.Option(0, "--seed", help="seed of the weights and the shuffles (same seed, same result)."),
    resume: bool = typer.Option(False, "--resume", help="continue the run in --out from its last.pt."),
    epochs: int | None = typer.Option(None, "--epochs", help="override train.epochs of the config."),
    val_fraction: float = typer.Option(
        0.15, "--val-fraction", help="share of train scenes held out when the cache has no val split."
    ),
    device: str | None = typer.Option(
        None, "--device", help="override train.device: cpu, cuda, cuda:N or auto (cuda when available)."
    ),
    tensorboard: bool = typer.Option(
        False, "--tensorboard", help="also log losses and validation metrics per epoch to --out/tensorboard "
        "(train.tensorboard; needs the tensorboard package)."
    ),
    init: Path | None = typer.Option(
        None, "--init", help="start from this TRTP checkpoint's weights (fine-tuning, e.g. a SUMO-trained model on "
        "real data); the config's model section must be the one it was trained with."
    ),
    export: Path | None = typer.Option(
        None, "--export", help="also write the best checkpoint here (no resume state) with a JSON card beside it."
    ),
) -> None:
    """Train TRTP on the train split of --data, select the best epoch on validation, save to --out/best.pt."""
    from riskplan.config import load_config
    from riskplan.prediction.trtp.train import TRTPTrainFile, train_trtp
    from riskplan.io import atomic_write_json, check_output_folder
    from riskplan.prediction.trtp.training_data import load_training_data

    check_output_folder(out)
    train_overrides = {k: v for k, v in {"epochs": epochs, "device": device}.items() if v is not None}
    overrides = {"train": train_overrides} if train_overrides else None
    cfg = load_config(TRTPTrainFile, config, overrides)
    if tensorboard:  # without the flag: the config's train.tensorboard
        cfg.train.tensorboard = True
    dataset = load_training_data(data, val_fraction)
    typer.echo(f"train {len(dataset.train)} samples, val {len(dataset.val)} samples ({dataset.description['validation_from']})")
    result = train_trtp(
        dataset.train, dataset.val, cfg, out, seed, dataset.sample_config, dataset.description, resume=resume,
        init=init,
    )
    summary = {
        "best_checkpoint": str(result.best_path),
        "best_epoch": result.best_epoch,
        "epochs_run": result.epochs_run,
        "val_metrics": result.best_metrics,
        "train_seconds": round(result.seconds, 1),
        "train_cpu_seconds": round(result.cpu_seconds, 1),
        "config": cfg.model_dump(mode="json"),
        "seed": seed,
        "data": dataset.description,
        "init": None if init is None else str(init),
    }
    atomic_write_json(Path(out) / "summary.json", summary, indent=1)
    if export is not None:
        from riskplan.prediction.trtp.checkpoint import export_checkpoint

        command = f"riskplan train --config {config} --data {data} --out {out} --seed {seed}"
        command += (f" --epochs {epochs}" if epochs is not None else "") + (f" --init {init}" if init else "")
        command += f" --export {export}"
        from riskplan import __version__
        from riskplan.experiments.results import git_commit, machine_info

        card = {"model": "TRTP", "trained_on": trained_on(dataset.description, init)} | summary
        provenance = {"command": command, "commit": git_commit(), "riskplan_version": __version__,
                      "machine": machine_info()}  # fmt: skip
        card_path = export_checkpoint(result.best_path, export, card | provenance)
        typer.echo(f"exported: {export} (card {card_path})")
    metric = cfg.train.validation_metric
    typer.echo(f"best epoch {result.best_epoch + 1}: val {metric} {result.best_metrics.get(metric, float('nan')):.4f}")
    typer.echo(f"checkpoint: {result.best_path}")

