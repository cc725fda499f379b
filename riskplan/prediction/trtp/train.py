"""Train TRTP: AdamW with cosine learning-rate decay, validation every epoch, best checkpoint by a validation
metric, resumable from the last epoch, logged to CSV (and to TensorBoard with ``train.tensorboard``).

Deterministic for a seed: initial weights from ``torch.manual_seed(seed)``, the shuffle of epoch e from
``numpy.random.default_rng([seed, e])``, and one CPU thread by default.
"""

from __future__ import annotations

import csv
import math
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal

import numpy as np
import torch
from pydantic import Field
from tqdm import tqdm

from riskplan.config import StrictModel
from riskplan.data.sample import Sample
from riskplan.errors import UserError
from riskplan.prediction.trtp.augment import AugmentedEpoch, HistoryNoiseConfig, StartOffsetConfig
from riskplan.prediction.trtp.batching import collate
from riskplan.prediction.trtp.checkpoint import load_checkpoint, save_checkpoint
from riskplan.prediction.trtp.loss import LossConfig, trtp_loss
from riskplan.prediction.trtp.metrics import metric_sums
from riskplan.prediction.trtp.model import TRTP, TRTPConfig

METRIC_KS = (1, 5, 10)
ValidationMetric = Literal["MR_2_5", "MR_2_10", "minADE_5", "minADE_10", "minFDE_5", "minFDE_10", "loss"]


class TrainConfig(StrictModel):
    """Optimisation settings; every validation metric is lower-is-better."""

    epochs: int = Field(20, ge=1)
    batch_size: int = Field(64, ge=1)
    lr: float = Field(1e-3, gt=0)
    min_lr_fraction: float = Field(0.05, ge=0, le=1)  # cosine decay from lr to lr * this over the epochs
    weight_decay: float = Field(1e-4, ge=0)
    grad_clip: float = Field(5.0, gt=0)
    threads: int = Field(1, ge=1)  # torch.set_num_threads
    device: str = Field("cpu", description="torch device: cpu, cuda, cuda:N, or auto (cuda when available)")
    validation_metric: ValidationMetric = "MR_2_10"
    patience: int | None = Field(None, ge=1)  # stop after this many epochs without a better validation metric
    loss: LossConfig = LossConfig()
    start_offset: StartOffsetConfig = StartOffsetConfig()  # targets that start beside their lane (augment.py)
    history_noise: HistoryNoiseConfig = HistoryNoiseConfig()  # noisy history states, as real tracks (augment.py)
    tensorboard: bool = Field(False, description="also write every epoch's log row as TensorBoard scalars under "
                              "OUT/tensorboard (needs the tensorboard package: the viz extra)")


class TRTPTrainFile(StrictModel):
    """What ``configs/trtp_*.yaml`` holds: the network and the optimisation."""

    model: TRTPConfig = TRTPConfig()
    train: TrainConfig = TrainConfig()


@dataclass
class TrainResult:
    """Where the run wrote its checkpoints and what the best epoch scored."""

    best_path: Path
    last_path: Path
    best_epoch: int
    best_metrics: dict[str, float]
    epochs_run: int  # fewer than train.epochs when early stopping ended the run
    seconds: float  # wall clock over all epochs (resumed runs included)
    cpu_seconds: float  # process CPU time over all epochs: the fair measure on a shared machine


def trainable(samples: list[Sample]) -> list[Sample]:
    """Samples the loss can use: at least one path, a ground-truth path and a valid future step."""
    return [s for s in samples if s.num_paths > 0 and 0 <= s.gt_path < s.num_paths and s.future_valid.any()]


def resolve_device(name: str) -> torch.device:
    """The torch device named in the config; asking for CUDA on a machine without it is a user error."""
    if name == "auto":
        return torch.device("cuda" if torch.cuda.is_available() else "cpu")
    try:
        device = torch.device(name)
    except RuntimeError:
        raise UserError(f"train.device {name!r} is not a torch device: use cpu, cuda, cuda:N or auto") from None
    if device.type == "cuda" and not torch.cuda.is_available():
        raise UserError(f"train.device {name!r}: this torch build or machine has no CUDA (use cpu or auto)")
    return device


@torch.no_grad()
def evaluate(model: TRTP, samples: list[Sample], batch_size: int, loss_cfg: LossConfig, dt: float) -> dict[str, float]:
    """Mean loss (over samples with a ground-truth path) and minADE/minFDE/MR at k in ``METRIC_KS`` over ``samples``."""
    model.eval()
    device = next(model.parameters()).device
    sums: dict[str, float] = {}
    loss_sum, loss_count = 0.0, 0
    for start in range(0, len(samples), batch_size):
        batch = collate(samples[start : start + batch_size]).to(device)
        out = model(batch)
        terms = trtp_loss(out, batch, loss_cfg)
        loss_sum += float(terms.total) * terms.count
        loss_count += terms.count
        for key, value in metric_sums(out, batch, METRIC_KS, dt).items():
            sums[key] = sums.get(key, 0.0) + value
    count = max(sums.pop("count", 0.0), 1.0)
    metrics = {key: value / count for key, value in sums.items()}
    metrics["loss"] = loss_sum / max(loss_count, 1)
    return metrics


class _Log:
    """Epoch rows in ``log.csv`` (kept up to the resumed epoch) and, with ``tensorboard``, the same values as
    TensorBoard scalars (tag = column name, step = epoch) in ``out_dir/tensorboard``."""

    def __init__(self, out_dir: Path, start_epoch: int, tensorboard: bool):
        self.path = out_dir / "log.csv"
        self.rows: list[dict[str, Any]] = []
        if start_epoch > 0 and self.path.is_file():
            with self.path.open() as f:
                self.rows = [r for r in csv.DictReader(f) if int(r["epoch"]) < start_epoch]
        self.tb = None
        if tensorboard:
            try:
                from torch.utils.tensorboard import SummaryWriter
            except ImportError:
                raise UserError("train.tensorboard needs the tensorboard package (the viz extra: pip install -e "
                                "'.[viz]'), or leave --tensorboard off") from None
            self.tb = SummaryWriter(str(out_dir / "tensorboard"))

    def write(self, row: dict[str, Any]) -> None:
        self.rows.append(row)
        with self.path.open("w", newline="") as f:
            writer = csv.DictWriter(f, fieldnames=list(row))
            writer.writeheader()
            writer.writerows(self.rows)
        if self.tb is not None:
            for key, value in row.items():
                if key != "epoch":
                    self.tb.add_scalar(key, float(value), int(row["epoch"]))
            self.tb.flush()

    def close(self) -> None:
        if self.tb is not None:
            self.tb.close()


def train_trtp(
    train_samples: list[Sample],
    val_samples: list[Sample],
    cfg: TRTPTrainFile,
    out_dir: str | Path,
    seed: int,
    sample_config: dict[str, Any],
    data: dict[str, Any],
    resume: bool = False,
    init: str | Path | None = None,
) -> TrainResult:
    """Train on ``train_samples``, select the best epoch on ``val_samples``; writes ``best.pt``, ``last.pt`` and
    ``log.csv`` under ``out_dir``. ``resume`` continues from ``last.pt`` there. ``init``: start from this
    checkpoint's weights (fine-tuning; its model config must equal ``cfg.model``) instead of the seed's."""
    tc = cfg.train
    torch.set_num_threads(tc.threads)
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    best_path, last_path = out_dir / "best.pt", out_dir / "last.pt"
    train_samples = trainable(train_samples)
    if not train_samples:
        raise UserError("no training sample has a ground-truth path: check the dataset (paths and gt_path)")
    if not val_samples:
        raise UserError("the validation split is empty: build the dataset with a validation split")
    grid = (sample_config.get("future_steps"), sample_config.get("dt"))
    if grid != (cfg.model.future_steps, cfg.model.dt):
        raise UserError(
            f"the samples have {grid[0]} future steps every {grid[1]} s but the model config says "
            f"{cfg.model.future_steps} every {cfg.model.dt} s: set model.future_steps/model.dt to match"
        )

    device = resolve_device(tc.device)
    torch.manual_seed(seed)
    model = TRTP(cfg.model).to(device)
    if init is not None:
        start = load_checkpoint(init)
        if start.model_config != cfg.model:
            raise UserError(f"--init: {init} has another model config than {cfg.model.__class__.__name__} of the "
                            "config: fine-tune with the model section it was trained with")
        model.load_state_dict(start.model.state_dict())
    optimiser = torch.optim.AdamW(model.parameters(), lr=tc.lr, weight_decay=tc.weight_decay)
    schedule = torch.optim.lr_scheduler.CosineAnnealingLR(optimiser, T_max=tc.epochs, eta_min=tc.lr * tc.min_lr_fraction)
    start_epoch, best_epoch, best_value, best_metrics, seconds, cpu_seconds = 0, -1, math.inf, {}, 0.0, 0.0
    if resume:
        if not last_path.is_file():
            raise UserError(f"--resume: no {last_path} to resume from (start without --resume)")
        last = load_checkpoint(last_path)
        if last.model_config != cfg.model or last.seed != seed:
            raise UserError(f"--resume: {last_path} was trained with another model config or seed; use a new --out")
        model.load_state_dict(last.model.state_dict())
        state = last.extra
        optimiser.load_state_dict(state["optimiser"])
        schedule.load_state_dict(state["schedule"])
        torch.set_rng_state(state["torch_rng"])
        start_epoch, best_epoch, best_value = state["epoch"] + 1, state["best_epoch"], state["best_value"]
        best_metrics, seconds, cpu_seconds = state["best_metrics"], state["seconds"], state["cpu_seconds"]

    log = _Log(out_dir, start_epoch, tc.tensorboard)
    record = {"sample_config": sample_config, "train_config": cfg.model_dump(), "seed": seed, "data": data}
    epochs_run = start_epoch
    for epoch in range(start_epoch, tc.epochs):
        if tc.patience is not None and best_epoch >= 0 and epoch - best_epoch > tc.patience:
            break  # early stop (checked first, so a resumed run stops where the uninterrupted one did)
        started, cpu_started = time.perf_counter(), time.process_time()
        model.train()
        order = np.random.default_rng([seed, epoch]).permutation(len(train_samples))
        epoch_samples = AugmentedEpoch(
            train_samples, tc.start_offset, cfg.model.dt, np.random.default_rng([seed, epoch, 1]), tc.history_noise
        )
        totals = np.zeros(3)
        used = 0
        batches = range(0, len(order), tc.batch_size)
        for start in tqdm(batches, desc=f"epoch {epoch + 1}/{tc.epochs}", leave=False, unit="batch"):
            batch = collate([epoch_samples[i] for i in order[start : start + tc.batch_size]]).to(device)
            terms = trtp_loss(model(batch), batch, tc.loss)
            optimiser.zero_grad(set_to_none=True)
            terms.total.backward()
            torch.nn.utils.clip_grad_norm_(model.parameters(), tc.grad_clip)
            optimiser.step()
            totals += terms.count * np.array([terms.total.item(), terms.ade.item(), terms.nll.item()])
            used += terms.count
        lr = optimiser.param_groups[0]["lr"]
        schedule.step()
        metrics = evaluate(model, val_samples, tc.batch_size, tc.loss, cfg.model.dt)
        seconds += time.perf_counter() - started
        cpu_seconds += time.process_time() - cpu_started
        value = metrics[tc.validation_metric]
        if value < best_value:
            best_epoch, best_value, best_metrics = epoch, value, metrics
            save_checkpoint(best_path, model, metrics=metrics | {"epoch": epoch}, **record)
        extra = {
            "optimiser": optimiser.state_dict(),
            "schedule": schedule.state_dict(),
            "torch_rng": torch.get_rng_state(),
            "epoch": epoch,
            "best_epoch": best_epoch,
            "best_value": best_value,
            "best_metrics": best_metrics,
            "seconds": seconds,
            "cpu_seconds": cpu_seconds,
        }
        save_checkpoint(last_path, model, metrics=metrics | {"epoch": epoch}, extra=extra, **record)
        train_means = totals / max(used, 1)
        row = {"epoch": epoch, "lr": lr, "train_loss": train_means[0], "train_ade": train_means[1]}
        row |= {"train_nll": train_means[2]} | {f"val_{k}": v for k, v in metrics.items()}
        log.write(row | {"seconds": round(seconds, 1), "cpu_seconds": round(cpu_seconds, 1)})
        tqdm.write(f"epoch {epoch + 1}: train loss {train_means[0]:.3f}, val {tc.validation_metric} {value:.4f}")
        epochs_run = epoch + 1
    log.close()
    return TrainResult(best_path, last_path, best_epoch, best_metrics, epochs_run, seconds, cpu_seconds)
