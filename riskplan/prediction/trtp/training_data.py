"""Training data for TRTP from a dataset cache (``riskplan data build``): the train and validation splits, the
sample config the cache was built with, and a description of the data for the checkpoint.

When the cache has no ``val`` split, a fixed share of the training scenes (by ``scene_id``, never by window, chosen
by a hash of the id, so independent of the seed and of loading order) is held out for validation.
"""

from __future__ import annotations

import zlib
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from riskplan.config import build_config
from riskplan.data.sample import Sample
from riskplan.errors import UserError


@dataclass
class TrainingData:
    """Train/validation samples, the full ``SampleConfig`` as a dict, and what the data was."""

    train: list[Sample]
    val: list[Sample]
    sample_config: dict[str, Any]
    description: dict[str, Any]


def held_out(scene_id: str, fraction: float) -> bool:
    """Whether ``scene_id`` falls in the held-out ``fraction`` of scenes (a stable hash of the id)."""
    return (zlib.crc32(scene_id.encode()) % 10_000) < fraction * 10_000


def load_training_data(cache_dir: str | Path, val_fraction: float = 0.15) -> TrainingData:
    """Read ``cache_dir``'s train and val splits (or split train by scene when there is no val split)."""
    from riskplan.data.cache import load_samples, read_manifest
    from riskplan.data.windows import SampleConfig

    manifest = read_manifest(cache_dir)
    if manifest.get("status") not in (None, "complete"):
        raise UserError(f"dataset cache {cache_dir} is still {manifest.get('status')!r}: finish `riskplan data build`")
    splits = manifest.get("splits", {})
    if "train" not in splits:
        raise UserError(f"dataset cache {cache_dir} has no train split (splits: {', '.join(sorted(splits)) or 'none'})")
    train = load_samples(cache_dir, "train")
    if "val" in splits and splits["val"].get("samples", 0) > 0:
        val, val_from = load_samples(cache_dir, "val"), "val split"
    else:
        val = [s for s in train if held_out(s.scene_id, val_fraction)]
        train = [s for s in train if not held_out(s.scene_id, val_fraction)]
        val_from = f"{val_fraction:.0%} of the train scenes (scene-id hash)"
    sample_config = build_config(
        SampleConfig, manifest.get("config", {}).get("samples", {}), source=f"{cache_dir} sample config"
    ).model_dump(mode="json")
    description = {
        "cache": str(cache_dir),
        "source": manifest.get("source"),
        "dataset_config": manifest.get("config"),
        "dataset_seed": manifest.get("seed"),
        "built_with": manifest.get("riskplan_version"),
        "train_samples": len(train),
        "val_samples": len(val),
        "train_scenes": len({s.scene_id for s in train}),
        "val_scenes": len({s.scene_id for s in val}),
        "validation_from": val_from,
    }
    return TrainingData(train, val, sample_config, description)
