"""Where evaluation samples come from: a source turns (data path, split, options) into Samples, their lane graphs
and, optionally, ready-made predictions (e.g. a submission file) to score next to the registered methods.

Sources are registered by name in ``EVAL_SOURCES``; each factory imports its module only when chosen, so a data
source with heavy dependencies (the nuScenes devkit tables) costs nothing unless used.
"""

from __future__ import annotations

from riskplan.experiments.prediction_eval.eval_data import EvalData, SourceRequest
from riskplan.errors import UserError
from riskplan.registry import Registry


# name -> loader: ``loader(request: SourceRequest) -> EvalData``.
EVAL_SOURCES = Registry[EvalData]("prediction source")


@EVAL_SOURCES.register("cache", label="dataset cache")
def load_cache_source(request: SourceRequest) -> EvalData:
    """Samples of ``split`` from a dataset cache (``riskplan data build``) and every lane graph they refer to."""
    from riskplan.config import build_config
    from riskplan.data.cache import load_lane_graph, load_samples, read_manifest
    from riskplan.data.windows import SampleConfig

    if not request.data.is_dir():
        raise UserError(f"dataset cache not found: {request.data} (build one with `riskplan data build`, or --data)")
    manifest = read_manifest(request.data)
    build = manifest.get("config", {})
    sample_config = build_config(SampleConfig, build.get("samples", {}), source=f"{request.data} sample config")
    samples = list(load_samples(request.data, request.split))
    if not samples:
        raise UserError(f"dataset cache {request.data} has no samples in split {request.split!r}")
    graphs = {map_id: load_lane_graph(request.data, map_id) for map_id in sorted({s.map_id for s in samples})}
    description = {
        "source": "cache",
        "data": str(request.data),
        "split": request.split,
        "dataset_source": manifest.get("source"),
        "dataset_seed": manifest.get("seed"),
        "dataset_status": manifest.get("status"),
        "dt": sample_config.dt,
    }
    return EvalData(samples, graphs, description=description, dt=sample_config.dt)


@EVAL_SOURCES.register("nuscenes", label="nuScenes")
def _load_nuscenes(request: SourceRequest) -> EvalData:
    from riskplan.experiments.prediction_eval.nuscenes import load_eval_source

    return load_eval_source(request)


def load_source(name: str, request: SourceRequest) -> EvalData:
    """Load the registered source ``name``; an unknown name is a UserError listing the known ones."""
    return EVAL_SOURCES.build(name, request)
