"""Result tables of the prediction evaluation: Markdown (one table per subset), CSV (one row per subset and method)
and JSON (rows plus config, seed, version and the run's provenance)."""

from __future__ import annotations

import csv
import io
import math
from pathlib import Path
from typing import Any

import riskplan
from riskplan.io import atomic_write_json, atomic_write_text


def metric_columns(ks: list[int], tolerance: float) -> list[tuple[str, str]]:
    """(row key, Markdown header) of every metric column, in the table's order."""
    tol = f"{tolerance:g}"
    cols = [(f"MinADE_{k}", f"MinADE_{k}") for k in ks]
    cols += [(f"MinFDE_{k}", f"MinFDE_{k}") for k in ks]
    cols += [(f"MissRateTopK_{tol}_{k}", f"MR_{tol}_{k}") for k in ks]
    return cols + [("OffRoadRate", "OffRoadRate"), ("ECE", "ECE"), ("modes", "mean #modes")]


def _fmt(value: float, key: str) -> str:
    if math.isnan(value):
        return "-"
    if key.startswith("MissRate"):
        return f"{100.0 * value:.2f} %"
    return f"{value:.3f}"


def markdown_table(rows: list[dict[str, Any]], ks: list[int], tolerance: float) -> str:
    """One Markdown table per subset; miss rates in percent, distances in metres."""
    cols = metric_columns(ks, tolerance)
    parts = []
    for subset in dict.fromkeys(r["subset"] for r in rows):
        sub = [r for r in rows if r["subset"] == subset]
        parts.append(f"### {subset} windows (n = {sub[0]['samples']})\n")
        parts.append("| method | " + " | ".join(h for _, h in cols) + " |")
        parts.append("| --- " * (len(cols) + 1) + "|")
        for r in sub:
            parts.append(f"| {r['method']} | " + " | ".join(_fmt(r[k], k) for k, _ in cols) + " |")
        parts.append("")
    return "\n".join(parts)


def write_tables(
    rows: list[dict[str, Any]], out_dir: Path, config: Any, meta: dict[str, Any], n_loaded: int, n_scored: int
) -> None:
    """Write ``metrics.md``, ``metrics.csv`` and ``metrics.json`` into ``out_dir``."""
    out_dir.mkdir(parents=True, exist_ok=True)
    ks, tol = list(config.ks), config.miss_tolerance_m
    header = (
        "# Prediction evaluation\n\n"
        f"source: {meta.get('source', {})}; samples loaded {n_loaded}, scored {n_scored} "
        f"(partial futures: {config.partial_futures}); "
        f"moving = true final displacement > {config.moving_threshold_m:g} m. "
        "Distances in m; methods marked ORACLE see the ground truth. ECE: expected calibration error of the top "
        f"mode's probability (10 equal-width bins; hit = top mode within {tol:g} m at every step; - for methods "
        "with one mode per sample).\n\n"
    )
    atomic_write_text(out_dir / "metrics.md", header + markdown_table(rows, ks, tol))
    keys = ["subset", "method", "oracle", "samples"] + [k for k, _ in metric_columns(ks, tol)]
    buf = io.StringIO()
    writer = csv.DictWriter(buf, fieldnames=keys, extrasaction="ignore")
    writer.writeheader()
    writer.writerows(rows)
    atomic_write_text(out_dir / "metrics.csv", buf.getvalue())
    doc = {
        "version": riskplan.__version__,
        "seed": config.seed,
        "config": config.model_dump(),
        "samples_loaded": n_loaded,
        "samples_scored": n_scored,
        **meta,
        "rows": [{k: (None if isinstance(v, float) and math.isnan(v) else v) for k, v in r.items()} for r in rows],
    }
    atomic_write_json(out_dir / "metrics.json", doc)
