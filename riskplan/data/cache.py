"""On-disk dataset cache: samples in compressed ``.npz`` shards per split, lane graphs per map, a manifest.

Layout of a cache directory::

    manifest.json              source, config, seed, riskplan version, per split: counts, scene ids; map ids
    jobs/<job>.json            one per finished build job (what makes a rerun skip it: resumable builds)
    samples/<split>/<job>.npz  the job's samples, every Sample field concatenated over samples
    maps/<map>.npz             lane graphs (for OffRoadRate and plots)

Everything is read with ``np.load(allow_pickle=False)``: loading a cache never runs code from the files.
"""

from __future__ import annotations

import dataclasses
import json
import re
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import numpy as np
import shapely

from riskplan.data.sample import Sample
from riskplan.errors import UserError
from riskplan.maps.lane_graph import Lane, LaneGraph

MANIFEST = "manifest.json"
_FIELDS = [f for f in dataclasses.fields(Sample)]
# Array fields kept in float64 (world coordinates); the others are stored and loaded as float32 (half the size;
# frame-relative metres, so ~1e-6 relative error).
_FULL_PRECISION = {"origin"}


def safe_name(key: str) -> str:
    """A file-name-safe, still readable and injective-enough form of an id (``/`` becomes ``__``)."""
    return re.sub(r"[^A-Za-z0-9_.-]", "_", key.replace("/", "__"))


# ----------------------------------------------------------------------------------------------- samples


def _encode_meta(value: Any) -> Any:
    """JSON form of numpy values inside ``Sample.meta`` (arrays keep their dtype, see ``_decode_meta``)."""
    if isinstance(value, np.ndarray):
        return {"__ndarray__": value.tolist(), "dtype": value.dtype.str}
    if isinstance(value, np.generic):
        return value.item()
    raise TypeError(f"Sample.meta value of type {type(value).__name__} cannot be stored in a dataset cache")


def _decode_meta(obj: dict[str, Any]) -> Any:
    if "__ndarray__" in obj:
        return np.asarray(obj["__ndarray__"], dtype=np.dtype(obj["dtype"]))
    return obj


def _ragged(arrays: list[np.ndarray], name: str) -> tuple[np.ndarray, np.ndarray]:
    """Concatenate arrays along axis 0 (their trailing shapes must agree) and the offsets to split them again."""
    tails = {a.shape[1:] for a in arrays}
    if len(tails) > 1:
        raise ValueError(f"Sample field {name!r} has inconsistent trailing shapes {sorted(tails)} within a shard")
    offsets = np.cumsum([0] + [len(a) for a in arrays]).astype(np.int64)
    return np.concatenate(arrays, axis=0), offsets


def samples_to_arrays(samples: list[Sample]) -> dict[str, np.ndarray]:
    """Column arrays for ``np.savez_compressed``: array fields ragged (``f`` + ``f__offsets``; float64 stored as
    float32 except ``origin``), scalars and strings as 1-D columns, ``meta`` as JSON strings."""
    out: dict[str, np.ndarray] = {"__count__": np.array([len(samples)])}
    for f in _FIELDS:
        values = [getattr(s, f.name) for s in samples]
        if f.name == "meta":
            out[f.name] = np.array([json.dumps(v, sort_keys=True, default=_encode_meta) for v in values], dtype=np.str_)
        elif isinstance(values[0], np.ndarray):
            arrays = [np.atleast_1d(np.asarray(v)) for v in values]
            if f.name not in _FULL_PRECISION and arrays[0].dtype == np.float64:
                arrays = [a.astype(np.float32) for a in arrays]
            out[f.name], out[f.name + "__offsets"] = _ragged(arrays, f.name)
        elif isinstance(values[0], str):
            out[f.name] = np.array(values, dtype=np.str_)
        else:
            out[f.name] = np.array(values)
    return out


def arrays_to_samples(data: Any) -> list[Sample]:
    """Inverse of ``samples_to_arrays`` (``data``: an opened npz or a dict of arrays)."""
    n = int(data["__count__"][0])
    cols: dict[str, list[Any]] = {}
    for f in _FIELDS:
        if f.name not in data:
            if f.default is dataclasses.MISSING and f.default_factory is dataclasses.MISSING:
                raise UserError(f"dataset shard lacks Sample field {f.name!r}: rebuild the cache with this version")
            continue
        col = data[f.name]
        if f.name == "meta":
            cols[f.name] = [json.loads(str(v), object_hook=_decode_meta) for v in col]
        elif f.name + "__offsets" in data:
            off = data[f.name + "__offsets"]
            cols[f.name] = [col[off[i] : off[i + 1]] for i in range(n)]
        elif col.dtype.kind == "U":
            cols[f.name] = [str(v) for v in col]
        else:
            cols[f.name] = [v.item() for v in col]
    return [Sample(**{k: v[i] for k, v in cols.items()}) for i in range(n)]


def write_shard(path: Path, samples: list[Sample]) -> None:
    """Write ``samples`` to ``path`` atomically (a crash never leaves a half-written shard behind)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(path.stem + ".tmp.npz")
    np.savez_compressed(tmp, **samples_to_arrays(samples))
    tmp.replace(path)


def read_shard(path: Path) -> list[Sample]:
    try:
        with np.load(path, allow_pickle=False) as data:
            return arrays_to_samples(data)
    except (OSError, ValueError, KeyError) as exc:
        raise UserError(f"dataset shard {path} is unreadable ({exc}): rebuild the cache") from exc


# ----------------------------------------------------------------------------------------------- lane graphs


def lane_graph_to_arrays(graph: LaneGraph) -> dict[str, np.ndarray]:
    """Column arrays of a lane graph: lanes (ragged centerlines and successors) and the drivable area as WKB."""
    lanes = list(graph.lanes.values())
    centers, c_off = _ragged([lane.centerline for lane in lanes], "centerline")
    succ = [np.array(lane.successors, dtype=np.str_) for lane in lanes]
    succ_flat = np.concatenate(succ) if any(len(s) for s in succ) else np.array([], dtype=np.str_)
    return {
        "name": np.array([graph.name], dtype=np.str_),
        "ids": np.array([lane.id for lane in lanes], dtype=np.str_),
        "centerlines": centers,
        "centerline_offsets": c_off,
        "width": np.array([lane.width for lane in lanes]),
        "speed_limit": np.array([lane.speed_limit for lane in lanes]),
        "is_junction": np.array([lane.is_junction for lane in lanes]),
        "successors": succ_flat,
        "successor_offsets": np.cumsum([0] + [len(s) for s in succ]).astype(np.int64),
        "drivable_area_wkb": np.frombuffer(shapely.to_wkb(graph.drivable_area), dtype=np.uint8),
    }


def arrays_to_lane_graph(data: Any) -> LaneGraph:
    c_off, s_off = data["centerline_offsets"], data["successor_offsets"]
    ids, centers, succ = data["ids"], data["centerlines"], data["successors"]
    lanes = [
        Lane(
            id=str(ids[i]),
            centerline=centers[c_off[i] : c_off[i + 1]],
            width=float(data["width"][i]),
            speed_limit=float(data["speed_limit"][i]),
            successors=[str(s) for s in succ[s_off[i] : s_off[i + 1]]],
            is_junction=bool(data["is_junction"][i]),
        )
        for i in range(len(ids))
    ]
    area = shapely.from_wkb(data["drivable_area_wkb"].tobytes())
    return LaneGraph(lanes, drivable_area=area, name=str(data["name"][0]))


def write_lane_graph(cache_dir: Path, map_id: str, graph: LaneGraph) -> None:
    path = Path(cache_dir) / "maps" / f"{safe_name(map_id)}.npz"
    if path.is_file():
        return
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(path.stem + ".tmp.npz")
    np.savez_compressed(tmp, **lane_graph_to_arrays(graph))
    tmp.replace(path)


def load_lane_graph(cache_dir: str | Path, map_id: str) -> LaneGraph:
    """The lane graph the cache stores for ``map_id`` (a Sample's ``map_id``)."""
    path = Path(cache_dir) / "maps" / f"{safe_name(map_id)}.npz"
    if not path.is_file():
        raise UserError(f"dataset cache {cache_dir} has no map {map_id!r} (known: see `riskplan data info {cache_dir}`)")
    try:
        with np.load(path, allow_pickle=False) as data:
            return arrays_to_lane_graph(data)
    except (OSError, ValueError, KeyError) as exc:
        raise UserError(f"map file {path} is unreadable ({exc}): rebuild the cache") from exc


# ----------------------------------------------------------------------------------------------- manifest / loading


def read_manifest(cache_dir: str | Path) -> dict[str, Any]:
    """The cache's manifest; a missing or broken one is a one-line UserError."""
    path = Path(cache_dir) / MANIFEST
    if not path.is_file():
        raise UserError(f"{cache_dir} is not a dataset cache (no {MANIFEST}): build one with `riskplan data build`")
    try:
        return json.loads(path.read_text())
    except json.JSONDecodeError as exc:
        raise UserError(f"{path} is not valid JSON ({exc.msg}): rebuild the cache") from exc


def shard_paths(cache_dir: str | Path, split: str) -> list[Path]:
    """The sample shards of ``split`` (sorted, so loading order is reproducible)."""
    manifest = read_manifest(cache_dir)
    if split not in manifest.get("splits", {}):
        known = ", ".join(sorted(manifest.get("splits", {}))) or "none"
        raise UserError(f"dataset cache {cache_dir} has no split {split!r} (splits: {known})")
    paths = (Path(cache_dir) / "samples" / split).glob("*.npz")
    return sorted(p for p in paths if not p.name.endswith(".tmp.npz"))


def iter_samples(cache_dir: str | Path, split: str) -> Iterator[Sample]:
    """Samples of ``split`` shard by shard (memory stays at one shard; feed a torch ``IterableDataset``)."""
    for path in shard_paths(cache_dir, split):
        yield from read_shard(path)


def load_samples(cache_dir: str | Path, split: str) -> list[Sample]:
    """Every sample of ``split`` (``train``, ``val``, ``test``, ...)."""
    return list(iter_samples(cache_dir, split))
