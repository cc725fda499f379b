"""Score predictors on Samples: per-sample nuScenes metrics, then one table row per method on all windows and on
the moving ones (ground-truth final displacement above a threshold), written as Markdown, CSV and JSON.

Results are written after every method, so a long run leaves its finished rows behind.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal

import numpy as np
from pydantic import Field
from tqdm import tqdm

from riskplan.config import StrictModel
from riskplan.data.sample import Sample
from riskplan.errors import UserError
from riskplan.experiments.prediction_eval.methods import EvalMethod
from riskplan.experiments.prediction_eval.metrics import (
    RankedBatch,
    expected_calibration_error,
    off_road_rate,
    prediction_metrics,
    top_mode_hit,
)
from riskplan.experiments.prediction_eval.eval_data import EvalData
from riskplan.maps.lane_graph import LaneGraph
from riskplan.prediction.base import AgentPrediction, Scene
from riskplan.prediction.trtp.path_projection import TRTPDecodeConfig


class PredictionEvalConfig(StrictModel):
    """Metric, subset and output settings of ``riskplan eval-prediction`` (defaults: the nuScenes protocol)."""

    methods: list[str] = Field(
        ["trtp", "csp", "cs_paths", "physics_oracle"], description="registered predictors to score (see predictors.PREDICTORS)"
    )
    ks: list[int] = Field([1, 5, 10], description="top-k values of MinADE, MinFDE and the miss rate")
    miss_tolerance_m: float = Field(2.0, gt=0.0, description="a mode misses when its max pointwise error >= this")
    moving_threshold_m: float = Field(3.0, ge=0.0, description="'moving' windows: true final displacement above this")
    offroad_max_modes: int = Field(25, ge=1, description="OffRoadRate over the top modes, at most this many (devkit)")
    offroad_substeps: int = Field(4, ge=0, description="extra points checked inside every predicted segment")
    partial_futures: Literal["skip", "valid_steps"] = Field(
        "skip", description="skip windows whose future is incomplete, or score their valid steps only"
    )
    batch_size: int = Field(256, ge=1, description="samples per prediction call")
    plots: int = Field(12, ge=0, description="example pictures in the grid (0: none)")
    plot_method: str = Field("trtp", description="the method whose modes the pictures show")
    seed: int = Field(0, ge=0, description="picks the pictured examples")
    trtp_decode: TRTPDecodeConfig = Field(
        TRTPDecodeConfig(), description="inference-time repair of TRTP's modes against their own paths (off)"
    )


@dataclass
class MethodScores:
    """Per-sample metric values ``{name: [N]}`` of one method, its number of modes per sample and its predictions;
    ``confidence [N]`` (the top mode's probability) and ``top_hit [N]`` (1.0: the top mode within the miss
    tolerance) for the calibration error, ``confidence`` None for a method with one mode per sample (no
    probabilities to calibrate)."""

    name: str
    oracle: bool
    values: dict[str, np.ndarray]
    num_modes: np.ndarray
    predictions: list[AgentPrediction]
    confidence: np.ndarray | None = None
    top_hit: np.ndarray | None = None


def select_samples(samples: Sequence[Sample], partial_futures: str) -> list[Sample]:
    """The samples to score: complete futures only (``skip``) or any with at least one valid step."""
    keep = []
    for s in samples:
        valid = np.asarray(s.future_valid, dtype=bool)
        if valid.all() or (partial_futures == "valid_steps" and valid.any()):
            keep.append(s)
    return keep


def final_displacement(samples: Sequence[Sample]) -> np.ndarray:
    """Distance ``[N]`` from the current position to the last valid ground-truth position."""
    out = np.empty(len(samples))
    for i, s in enumerate(samples):
        last = np.flatnonzero(np.asarray(s.future_valid, dtype=bool))[-1]
        out[i] = float(np.linalg.norm(s.future[last, :2] - s.history[-1, :2]))
    return out


def score_predictions(
    name: str,
    oracle: bool,
    predictions: Sequence[AgentPrediction],
    samples: Sequence[Sample],
    lane_graphs: dict[str, LaneGraph],
    config: PredictionEvalConfig,
) -> MethodScores:
    """Per-sample metrics of ``predictions`` (one AgentPrediction per sample), in chunks of ``config.batch_size``."""
    if len(predictions) != len(samples):
        raise ValueError(f"{name}: {len(predictions)} predictions for {len(samples)} samples")
    keep_modes = max(max(config.ks), config.offroad_max_modes)
    chunks: list[dict[str, np.ndarray]] = []
    confidence, top_hit = [], []
    for lo in range(0, len(samples), config.batch_size):
        preds, batch_samples = predictions[lo : lo + config.batch_size], samples[lo : lo + config.batch_size]
        for p, s in zip(preds, batch_samples):
            if p.trajectories.shape[1] != s.future.shape[0]:
                raise UserError(
                    f"{name} predicts {p.trajectories.shape[1]} steps but sample {s.scene_id}/{s.agent_id} has "
                    f"{s.future.shape[0]} future steps: use a model trained for this horizon"
                )
        batch = RankedBatch.from_mode_sets(preds, max_modes=keep_modes)
        future = np.stack([s.future[:, :2] for s in batch_samples])
        valid = np.stack([np.asarray(s.future_valid, dtype=bool) for s in batch_samples])
        values = prediction_metrics(batch, future, valid, config.ks, config.miss_tolerance_m)
        confidence.append(batch.probabilities[:, 0])
        top_hit.append(top_mode_hit(batch, future, valid, config.miss_tolerance_m))
        top = min(config.offroad_max_modes, batch.xy.shape[1])
        offroad_batch = RankedBatch(batch.xy[:, :top], batch.probabilities[:, :top], batch.mode_valid[:, :top])
        values["OffRoadRate"] = off_road_rate(offroad_batch, batch_samples, lane_graphs, config.offroad_substeps)
        chunks.append(values)
    values = {k: np.concatenate([c[k] for c in chunks]) for k in chunks[0]}
    num_modes = np.array([p.num_modes for p in predictions])
    has_probabilities = bool((num_modes > 1).any())
    return MethodScores(name, oracle, values, num_modes, list(predictions),
                        np.concatenate(confidence) if has_probabilities else None, np.concatenate(top_hit))


class ReadyPredictions:
    """Predictions that came with the data (e.g. a submission file) as a predictor of the evaluation's scenes,
    looked up per sample."""

    def __init__(self, name: str, samples: Sequence[Sample], predictions: Sequence[AgentPrediction]):
        if len(samples) != len(predictions):
            raise ValueError(f"{name}: {len(predictions)} predictions for {len(samples)} samples")
        self.name = name
        self._by_sample = {id(s): p for s, p in zip(samples, predictions)}

    def predict(self, scene: Scene) -> dict[str, AgentPrediction]:
        return {agent_id: self._by_sample[id(s)] for agent_id, s in scene.samples.items()}


def predict_all(method: EvalMethod, samples: Sequence[Sample], batch_size: int, dt: float) -> list[AgentPrediction]:
    """Run ``method``'s predictor over ``samples`` (steps ``dt`` s apart) in scenes of ``batch_size`` Samples
    (``Scene.from_samples``), with a progress bar; one prediction per sample, in its target frame."""
    out: list[AgentPrediction] = []
    with tqdm(total=len(samples), desc=method.name, unit="sample", leave=False) as bar:
        for lo in range(0, len(samples), batch_size):
            scene = Scene.from_samples(list(samples[lo : lo + batch_size]), dt)
            predictions = method.predictor.predict(scene)
            out.extend(predictions[key] for key in scene.samples)
            bar.update(len(scene.samples))
    return out


def table_rows(scores: MethodScores, moving: np.ndarray) -> list[dict[str, Any]]:
    """One row per subset (``all``, ``moving``): means over the subset's samples, its size, the mean #modes and
    the ``ECE`` of the top mode's probability (NaN without probabilities)."""
    rows = []
    for subset, mask in (("all", np.ones_like(moving)), ("moving", moving)):
        row: dict[str, Any] = {"subset": subset, "method": scores.name, "oracle": scores.oracle}
        row["samples"] = int(mask.sum())
        for key, v in scores.values.items():
            row[key] = float(v[mask].mean()) if mask.any() else float("nan")
        row["modes"] = float(scores.num_modes[mask].mean()) if mask.any() else float("nan")
        row["ECE"] = (expected_calibration_error(scores.confidence[mask], scores.top_hit[mask])
                      if scores.confidence is not None and mask.any() else float("nan"))
        rows.append(row)
    return rows


def evaluate(
    data: EvalData,
    methods: Sequence[EvalMethod],
    config: PredictionEvalConfig,
    out_dir: Path | None = None,
    meta: dict[str, Any] | None = None,
) -> tuple[list[dict[str, Any]], list[MethodScores], list[Sample]]:
    """Score every method and every ready-made prediction set of ``data``; write the tables to ``out_dir``
    after each method. Returns the table rows, the per-method scores and the scored samples."""
    from riskplan.experiments.prediction_eval.tables import write_tables

    samples = select_samples(data.samples, config.partial_futures)
    if not samples:
        raise UserError(
            f"none of {len(data.samples)} samples has a complete future: pass partial_futures=valid_steps in the config"
        )
    moving = final_displacement(samples) > config.moving_threshold_m
    rows: list[dict[str, Any]] = []
    all_scores: list[MethodScores] = []
    ready_made = [EvalMethod(name, False, ReadyPredictions(name, data.samples, preds))
                  for name, preds in data.predictions.items()]
    for method in [*methods, *ready_made]:
        preds = predict_all(method, samples, config.batch_size, data.dt)
        scores = score_predictions(method.name, method.oracle, preds, samples, data.lane_graphs, config)
        all_scores.append(scores)
        rows.extend(table_rows(scores, moving))
        if out_dir is not None:
            write_tables(rows, out_dir, config, meta or {}, len(data.samples), len(samples))
    return rows, all_scores, samples
