"""nuScenes prediction-challenge submissions: our predictions in the devkit's format, and the devkit's own metrics.

A submission is a JSON list of ``Prediction(instance, sample, prediction [K, 12, 2] global frame, probabilities
[K]).serialize()`` with at most 25 modes. ``devkit_metrics`` runs ``compute_metrics`` with the challenge config
(``predict_2020_icra.json``) so our metric code can be checked against the official one on the same predictions.
"""

from __future__ import annotations

import json
import math
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from riskplan.data.sample import Sample
from riskplan.errors import UserError

MAX_MODES = 25  # the devkit's MAX_NUMBER_OF_MODES
CHALLENGE_CONFIG = "predict_2020_icra.json"


def challenge_prediction(sample: Sample, trajectories: np.ndarray, probabilities: np.ndarray,
                         max_modes: int = MAX_MODES) -> dict[str, Any]:
    """One serialised ``Prediction``: the ``max_modes`` most probable modes (ties keep their order), target-frame
    trajectories ``[K, T, >=2]`` moved to the global frame."""
    from nuscenes.eval.prediction.data_classes import Prediction

    try:
        instance, sample_token = sample.meta["instance_token"], sample.meta["sample_token"]
    except KeyError:
        raise UserError(
            f"sample {sample.scene_id}/{sample.agent_id} has no nuScenes tokens: submissions need samples built "
            "with `--source nuscenes`"
        ) from None
    probabilities = np.asarray(probabilities, dtype=float).reshape(-1)
    order = np.argsort(-probabilities, kind="stable")[:max_modes]
    xy = sample.to_world(np.asarray(trajectories, dtype=float)[order, :, :2])
    return Prediction(instance, sample_token, xy, probabilities[order]).serialize()


def submission(samples: Sequence[Sample], mode_sets: Sequence[Any], max_modes: int = MAX_MODES) -> list[dict]:
    """Serialised predictions of every sample; ``mode_sets`` are objects with ``trajectories``/``probabilities``
    (``AgentPrediction``), one per sample, in the sample's frame."""
    if len(samples) != len(mode_sets):
        raise ValueError(f"{len(mode_sets)} predictions for {len(samples)} samples")
    return [challenge_prediction(s, m.trajectories, m.probabilities, max_modes) for s, m in zip(samples, mode_sets)]


def write_submission(path: str | Path, predictions: list[dict]) -> Path:
    """Write the submission JSON (the file the challenge server takes)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(predictions))
    return path


def devkit_config(helper, config_name: str = CHALLENGE_CONFIG):
    """The challenge's ``PredictionConfig``; building its OffRoadRate rasterises every map's drivable area at
    10 px/m (about 3 GB and 10 s even for tiny maps), so callers scoring several submissions keep it."""
    from nuscenes.eval.prediction.config import load_prediction_config

    return load_prediction_config(helper, config_name)


def devkit_metrics(helper, predictions: list[dict], config=None) -> dict[str, float]:
    """The devkit's ``compute_metrics`` on ``predictions``, flattened to our names ``{MinADE_5: ..., MinFDE_1: ...,
    MissRateTopK_2_10: ..., OffRoadRate: ...}`` (``config``: from ``devkit_config``, loaded if not given)."""
    from nuscenes.eval.prediction.compute_metrics import compute_metrics
    from nuscenes.eval.prediction.metrics import flatten_metrics

    config = config if config is not None else devkit_config(helper)
    results = compute_metrics(predictions, helper, config)
    flat = flatten_metrics(results, config.metrics)
    renamed = {k.replace("MinADEK_", "MinADE_").replace("MinFDEK_", "MinFDE_"): v for k, v in flat.items()}
    return {k: float(v[0] if isinstance(v, list) else v) for k, v in renamed.items()}


def compare_metrics(ours: dict[str, float], devkit: dict[str, float], atol: float = 1e-6) -> list[dict[str, Any]]:
    """Rows (metric, ours, devkit, difference, agree) for every metric both sides computed."""
    rows = []
    for key in sorted(set(ours) & set(devkit)):
        a, b = float(ours[key]), float(devkit[key])
        diff = abs(a - b) if not (math.isnan(a) or math.isnan(b)) else math.nan
        rows.append({"metric": key, "ours": a, "devkit": b, "difference": diff, "agree": bool(diff <= atol)})
    return rows
