"""Dataset building: the data-source protocol, build jobs, and the resumable write into a cache directory.

A source turns its config into a list of ``BuildJob``s (one SUMO run, one ScenarioNet file, ...). Each job lands
whole in one split (splits are by scene or network, never by window) and is written as one shard; a rerun skips
the jobs already written.

Adding a source (e.g. nuScenes): write a module with an object ``SOURCE`` that has ``config_model`` (a
``DatasetConfig`` subclass) and ``jobs(config, seed, input_dir, work_dir) -> list[BuildJob]``, then register a
factory that imports and returns it in ``riskplan.data.sources.DATA_SOURCES``. A job either wraps recordings
(``recordings_job``) or returns samples itself (``BuildJob(job_id, split, run)`` with ``run(sample_config) ->
JobOutput``).
"""

from __future__ import annotations

import json
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Protocol

from riskplan import __version__
from riskplan.config import StrictModel, build_config
from riskplan.data.cache import MANIFEST, safe_name, write_lane_graph, write_shard
from riskplan.data.recording import Recording
from riskplan.data.sample import Sample
from riskplan.errors import UserError
from riskplan.io import make_output_folder
from riskplan.maps.lane_graph import LaneGraph
from riskplan.parallel import ParallelConfig, run_jobs


class DatasetConfig(StrictModel):
    """Keys every source's dataset config has: the sample-builder settings (``windows.SampleConfig`` fields)."""

    samples: dict[str, Any] = {}


@dataclass
class JobOutput:
    """What one job produced: its samples, the lane graph of every map id they use, the scenes it covered."""

    samples: list[Sample]
    lane_graphs: dict[str, LaneGraph]
    scene_ids: list[str]
    info: dict[str, Any] = field(default_factory=dict)


@dataclass
class BuildJob:
    """One unit of building that lands whole in ``split``: ``run(sample_config) -> JobOutput``."""

    job_id: str
    split: str
    run: Callable[[Any], JobOutput]


class DataSource(Protocol):
    config_model: type[DatasetConfig]

    def jobs(self, config: Any, seed: int, input_dir: Path | None, work_dir: Path) -> list[BuildJob]: ...


def map_id_of(recording: Recording) -> str:
    """The key a recording's lane graph is stored under (``meta['map_id']``, else the lane graph's name)."""
    return str(recording.meta.get("map_id", recording.lane_graph.name))


def recordings_job(job_id: str, split: str, make_recordings: Callable[[], list[Recording]]) -> BuildJob:
    """A job whose recordings go through the shared sample builder (``riskplan.data.windows``)."""

    def run(sample_config: Any) -> JobOutput:
        from riskplan.data.windows import samples_from_recording

        samples: list[Sample] = []
        graphs: dict[str, LaneGraph] = {}
        recordings = make_recordings()
        for rec in recordings:
            rec_samples = list(samples_from_recording(rec, sample_config, map_id=map_id_of(rec)))
            for s in rec_samples:
                graphs.setdefault(s.map_id, rec.lane_graph)
            graphs.setdefault(map_id_of(rec), rec.lane_graph)
            samples.extend(rec_samples)
        info = {"recordings": len(recordings), "tracks": sum(len(r.tracks) for r in recordings)}
        return JobOutput(samples, graphs, [r.scene_id for r in recordings], info)

    return BuildJob(job_id, split, run)


def _sample_config(config: DatasetConfig) -> Any:
    from riskplan.data.windows import SampleConfig

    return build_config(SampleConfig, config.samples, source="dataset config 'samples'")


def write_cache(
    out_dir: str | Path,
    source: str,
    config: DatasetConfig,
    seed: int,
    jobs: list[BuildJob],
    progress: bool = True,
    parallel: ParallelConfig = ParallelConfig(),
) -> dict[str, Any]:
    """Run every job not yet in ``out_dir`` (here, in worker processes or on Ray, see ``riskplan.parallel``) and
    write its shard, lane graphs and job record as it finishes; then the manifest.

    A cache built with another source, config or seed is refused (pass a fresh ``out_dir``)."""
    from tqdm import tqdm

    out = make_output_folder(out_dir)
    header = {
        "source": source,
        "config": config.model_dump(mode="json"),
        "seed": seed,
        "riskplan_version": __version__,
    }
    _check_same_build(out, header)
    ids = [j.job_id for j in jobs]
    if len(set(ids)) != len(ids):
        raise UserError(f"data source {source!r} produced duplicate job ids: fix its network/scene names")
    _write_manifest(out, header, jobs, status="building")
    sample_config = _sample_config(config)
    (out / "jobs").mkdir(exist_ok=True)
    todo = [job for job in jobs if not _record_path(out, job).is_file()]
    bar = tqdm(total=len(jobs), initial=len(jobs) - len(todo), desc=f"data build ({source})", unit="job",
               disable=not progress)  # fmt: skip
    for job, (result, seconds) in run_jobs(lambda job: _timed_run(job, sample_config), todo, parallel):
        bar.set_postfix_str(job.job_id)
        for map_id, graph in result.lane_graphs.items():
            write_lane_graph(out, map_id, graph)
        shard = out / "samples" / job.split / f"{safe_name(job.job_id)}.npz"
        if result.samples:
            write_shard(shard, result.samples)
        record = {
            "job_id": job.job_id,
            "split": job.split,
            "samples": len(result.samples),
            "scene_ids": result.scene_ids,
            "map_ids": sorted(result.lane_graphs),
            "shard": str(shard.relative_to(out)) if result.samples else None,
            "seconds": round(seconds, 2),
            **result.info,
        }
        record_path = _record_path(out, job)
        tmp = record_path.with_suffix(".tmp")
        tmp.write_text(json.dumps(record, indent=1))
        tmp.replace(record_path)
        bar.update()
    bar.close()
    return _write_manifest(out, header, jobs, status="complete")


def _record_path(out: Path, job: BuildJob) -> Path:
    return out / "jobs" / f"{safe_name(job.job_id)}.json"


def _timed_run(job: BuildJob, sample_config: Any) -> tuple[JobOutput, float]:
    started = time.perf_counter()
    return job.run(sample_config), time.perf_counter() - started


def _check_same_build(out: Path, header: dict[str, Any]) -> None:
    path = out / MANIFEST
    if not path.is_file():
        return
    try:
        old = json.loads(path.read_text())
    except json.JSONDecodeError:
        raise UserError(f"{path} is not valid JSON: delete {out} and build again") from None
    for key in ("source", "config", "seed"):
        if old.get(key) != header[key]:
            raise UserError(f"{out} holds a dataset built with another {key}: pass a new --out or delete {out}")


def _write_manifest(out: Path, header: dict[str, Any], jobs: list[BuildJob], status: str) -> dict[str, Any]:
    """Manifest from the finished job records: per split sample counts, scene ids, map ids."""
    splits: dict[str, dict[str, Any]] = {}
    for job in jobs:
        splits.setdefault(job.split, {"samples": 0, "scenes": 0, "scene_ids": [], "map_ids": [], "jobs": 0})
    done = 0
    for job in jobs:
        path = _record_path(out, job)
        if not path.is_file():
            continue
        rec = json.loads(path.read_text())
        entry = splits[job.split]
        entry["samples"] += rec["samples"]
        entry["scene_ids"] += rec["scene_ids"]
        entry["map_ids"] = sorted(set(entry["map_ids"]) | set(rec["map_ids"]))
        entry["jobs"] += 1
        done += 1
    owner: dict[str, str] = {}
    for name, entry in splits.items():
        entry["scenes"] = len(entry["scene_ids"])
        for scene in entry["scene_ids"]:
            if owner.setdefault(scene, name) != name:
                raise RuntimeError(f"scene {scene!r} landed in splits {owner[scene]!r} and {name!r}")
    map_splits: dict[str, set[str]] = {}
    for name, entry in splits.items():
        for m in entry["map_ids"]:
            map_splits.setdefault(m, set()).add(name)
    manifest = {
        **header,
        "status": status if done == len(jobs) else "partial",
        "jobs_done": done,
        "jobs_total": len(jobs),
        "splits": splits,
        "map_ids": sorted(map_splits),
        "maps_in_several_splits": sorted(m for m, names in map_splits.items() if len(names) > 1),
    }
    tmp = out / (MANIFEST + ".tmp")
    tmp.write_text(json.dumps(manifest, indent=1))
    tmp.replace(out / MANIFEST)
    return manifest
