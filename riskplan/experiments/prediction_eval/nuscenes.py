"""nuScenes in ``riskplan eval-prediction``: samples of a challenge split straight from the dataroot, and after
scoring the challenge submission of one method plus the devkit's own metrics on it, side by side with ours.

``--source nuscenes --data DATAROOT --version V --split S [--submission out.json]``: every token of the split is
scored (tokens without a candidate path included; TRTP falls back to constant velocity there).
"""

from __future__ import annotations

import functools
import json
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from riskplan.data.nuscenes_source import NuScenesReader, check_request, iter_split_samples, scene_tokens
from riskplan.data.nuscenes_submission import compare_metrics, devkit_metrics, submission, write_submission
from riskplan.data.sample import Sample
from riskplan.errors import UserError
from riskplan.experiments.prediction_eval.eval_data import EvalData

OFFROAD_ATOL = 0.02  # ours checks polygons, the devkit a 10 px/m raster of the same polygons: edges may differ


@functools.lru_cache(maxsize=2)
def shared_reader(dataroot: str, version: str) -> NuScenesReader:
    """One reader (tables + lane graphs) per dataroot and version, shared by the source and the submission."""
    return NuScenesReader(Path(dataroot), version)


def load_eval_source(request) -> EvalData:
    """``SourceRequest`` -> ``EvalData``: samples of every challenge token of ``request.split`` (options:
    ``version``, ``samples`` = SampleConfig keys)."""
    from riskplan.config import build_config
    from riskplan.data.windows import SampleConfig

    version = request.options.get("version") or "v1.0-trainval"
    root = check_request(request.data, version, request.split)
    cfg = build_config(SampleConfig, request.options.get("samples") or {}, source="nuscenes sample config")
    reader = shared_reader(str(root), version)
    pairs = [p for scene in scene_tokens(root, request.split).values() for p in scene]
    if not pairs:
        raise UserError(f"nuScenes {version} split {request.split!r} has no prediction tokens in {root}")
    samples = list(iter_split_samples(reader, pairs, cfg, keep_pathless=True, progress=True))
    graphs = {m: reader.lane_graphs[m] for m in sorted({s.map_id for s in samples})}
    description = {"source": "nuscenes", "data": str(root), "version": version, "split": request.split,
                   "tokens": len(pairs)}
    return EvalData(samples, graphs, description=description)


def write_challenge_outputs(
    request, scores: Sequence[Any], samples: Sequence[Sample], method: str, path: Path, out_dir: Path | None = None
) -> list[dict[str, Any]]:
    """Write ``method``'s predictions of ``samples`` as a challenge submission at ``path``, run the devkit's
    ``compute_metrics`` on it and compare with our means; the comparison goes to ``<out_dir>/devkit_metrics.json``.
    Returns the comparison rows."""
    chosen = next((s for s in scores if s.name.lower() == method.lower()), None)
    if chosen is None:
        raise UserError(f"no scored method {method!r} to submit: choose one of {', '.join(s.name for s in scores)}")
    predictions = submission(samples, chosen.predictions)
    write_submission(path, predictions)
    version = request.options.get("version") or "v1.0-trainval"
    helper = shared_reader(str(Path(request.data)), version).helper
    theirs = devkit_metrics(helper, predictions)
    ours = {k: float(np.mean(v)) for k, v in chosen.values.items()}
    rows = compare_metrics(ours, theirs)
    for row in rows:
        if row["metric"] == "OffRoadRate":
            row["agree"] = bool(row["difference"] <= OFFROAD_ATOL)
    if out_dir is not None:
        Path(out_dir).mkdir(parents=True, exist_ok=True)
        record = {"method": chosen.name, "submission": str(path), "samples": len(samples), "rows": rows}
        (Path(out_dir) / "devkit_metrics.json").write_text(json.dumps(record, indent=1))
    return rows


def comparison_table(rows: list[dict[str, Any]]) -> str:
    """Markdown table: our metric, the devkit's, their difference."""
    lines = ["| metric | ours | devkit | difference | agree |", "| --- | --- | --- | --- | --- |"]
    lines += [f"| {r['metric']} | {r['ours']:.4f} | {r['devkit']:.4f} | {r['difference']:.2e} | "
              f"{'yes' if r['agree'] else 'NO'} |" for r in rows]
    return "\n".join(lines)
