"""INTERACTION drone recordings (Lanelet2 maps, 10 Hz tracks) as ``Recording``s: ``riskplan data build --source
interaction --input ROOT`` with ROOT in the dataset's release layout (``maps/<LOCATION>.osm``,
``recorded_trackfiles/<LOCATION>/vehicle_tracks_NNN.csv[.gz]`` with ``pedestrian_tracks_NNN.csv[.gz]`` beside,
``recorded_trackfiles/validation-set-list.txt``).

The data is for non-commercial research and may not be redistributed: it is read from the path the user gives,
and nothing built from it belongs in the repository.

Cars are the targets; pedestrians and bicycles (one agent type in the dataset) are neighbours. Each track is
matched to lanes by distance and heading (``lane_of_point``): a recording whose moving cars mostly lie on no lane
is on the wrong map, a UserError. Windows: ``protocol: riskplan`` (2 Hz, 2 s history, 6 s future) or
``interpret`` (the INTERPRET challenge's 10 Hz, 1 s history, 3 s future). Splits by recording, never by window:
the dataset's validation list is ``test``, the rest ``train``/``val`` by a seeded draw per location; one location
may be held out whole (split ``holdout``: a map no other split has seen).
"""

from __future__ import annotations

import csv
import gzip
import io
import random
from functools import lru_cache, partial
from pathlib import Path
from typing import Any, Literal

import numpy as np
from pydantic import Field, model_validator

from riskplan.config import deep_merge
from riskplan.data.build import BuildJob, DatasetConfig, recordings_job
from riskplan.data.kinematics import causal_rates
from riskplan.data.recording import Recording, Track
from riskplan.errors import UserError
from riskplan.geometry import wrap_angle
from riskplan.maps.lane_graph import LaneGraph

SOURCE_NAME = "interaction"
FRAME_DT = 0.1  # s: the recordings' 10 Hz
VEHICLE_COLUMNS = ("track_id", "frame_id", "timestamp_ms", "agent_type", "x", "y", "vx", "vy", "psi_rad", "length",
                   "width")
PEDESTRIAN_COLUMNS = ("track_id", "frame_id", "timestamp_ms", "agent_type", "x", "y", "vx", "vy")
PEDESTRIAN_SIZE_M = 0.8  # pedestrian/bicycle tracks carry no size
HEADING_SPEED_M_S = 0.2  # below this a pedestrian keeps its last heading (velocity direction is noise)
VALIDATION_LIST = "validation-set-list.txt"
# Lane matching: a point is on a lane whose centreline is this close and whose direction is within 45 degrees.
MATCH_DISTANCE_M = 3.0
MATCH_HEADING_RAD = np.pi / 4
MATCH_EVERY = 5  # frames between matched points (0.5 s)
MOVING_M_S = 1.0  # only moving cars count for the on-map check (parked ones may stand off the lanes)
MIN_ON_MAP_SHARE = 0.5
# Sample-builder settings of each protocol (under the config's own ``samples``, which override them).
PROTOCOL_SAMPLES: dict[str, dict[str, Any]] = {
    "riskplan": {"dt": 0.5, "history_steps": 4, "future_steps": 12, "min_future_steps": 12, "stride": 1.0,
                 "paths": {"horizon": 6.0}},
    "interpret": {"dt": 0.1, "history_steps": 9, "future_steps": 30, "min_future_steps": 30, "stride": 1.0,
                  "paths": {"horizon": 3.0}},
}


class InteractionDatasetConfig(DatasetConfig):
    """Which locations, which window protocol, and how recordings are split (see the module docstring)."""

    protocol: Literal["riskplan", "interpret"] = "riskplan"
    locations: list[str] = Field(default_factory=list, description="locations to build (empty: every one)")
    val_fraction: float = Field(0.15, ge=0, lt=1, description="share of each location's training recordings in val")
    holdout_location: str | None = Field(None, description="location whose recordings all go to split 'holdout'")

    @model_validator(mode="before")
    @classmethod
    def _protocol_samples(cls, data: Any) -> Any:
        """The protocol's window settings beneath the config's own ``samples`` keys."""
        if isinstance(data, dict) and data.get("protocol", "riskplan") in PROTOCOL_SAMPLES:
            base = PROTOCOL_SAMPLES[data.get("protocol", "riskplan")]
            data = {**data, "samples": deep_merge(base, data.get("samples") or {})}
        return data


# ------------------------------------------------------------------------------------------------------ track files


def _rows(path: Path, columns: tuple[str, ...]) -> list[dict[str, str]]:
    """The rows of a track file (``.csv`` or ``.csv.gz``); a missing column is a UserError."""
    try:
        raw = gzip.decompress(path.read_bytes()) if path.name.endswith(".gz") else path.read_bytes()
        reader = csv.DictReader(io.StringIO(raw.decode("utf-8")))
        rows = list(reader)
    except (OSError, EOFError, UnicodeDecodeError, csv.Error) as exc:
        raise UserError(f"track file {path} is unreadable ({type(exc).__name__}): re-copy it") from None
    missing = [c for c in columns if c not in (reader.fieldnames or [])]
    if missing:
        raise UserError(f"{path} is not an INTERACTION track file: it lacks the column(s) {', '.join(missing)}")
    return rows


def _columns(rows: list[dict[str, str]], names: tuple[str, ...], path: Path) -> dict[str, np.ndarray]:
    try:
        return {n: np.array([float(r[n]) for r in rows]) for n in names}
    except (TypeError, ValueError) as exc:
        raise UserError(f"track file {path}: a value is not a number ({exc})") from None


def _by_track(rows: list[dict[str, str]]) -> dict[str, np.ndarray]:
    """Track id -> row indices in frame order."""
    out: dict[str, list[int]] = {}
    for i, r in enumerate(rows):
        out.setdefault(r["track_id"], []).append(i)
    return {tid: np.array(idx) for tid, idx in out.items()}


def _pedestrian_yaw(vx: np.ndarray, vy: np.ndarray) -> np.ndarray:
    """Heading of the velocity, held from the last frame faster than ``HEADING_SPEED_M_S`` (0 before any)."""
    yaw = np.arctan2(vy, vx)
    fast = np.hypot(vx, vy) >= HEADING_SPEED_M_S
    last = np.maximum.accumulate(np.where(fast, np.arange(len(yaw)), -1))
    return np.where(last >= 0, yaw[np.maximum(last, 0)], 0.0)


def read_tracks(path: Path, pedestrians: bool = False) -> dict[str, tuple[np.ndarray, Track]]:
    """Every track of one file: id -> (frame ids ``[n]``, its ``Track`` over those frames: states ``[n, 6]`` (x, y,
    yaw, v, a, yaw_rate), size, kind); ``to_recording`` places them on the recording's grid.

    Vehicle files give yaw as ``psi_rad``; pedestrian/bicycle files have none, so it is the velocity's heading."""
    columns = PEDESTRIAN_COLUMNS if pedestrians else VEHICLE_COLUMNS
    rows = _rows(path, columns)
    values = _columns(rows, columns[1:3] + columns[4:], path)
    out = {}
    for tid, idx in _by_track(rows).items():
        idx = idx[np.argsort(values["frame_id"][idx], kind="stable")]
        frames = values["frame_id"][idx].astype(int)
        times = values["timestamp_ms"][idx] / 1000.0
        vx, vy = values["vx"][idx], values["vy"][idx]
        yaw = _pedestrian_yaw(vx, vy) if pedestrians else wrap_angle(values["psi_rad"][idx])
        speed = np.hypot(vx, vy)
        states = np.stack([values["x"][idx], values["y"][idx], yaw, speed, *causal_rates(times, yaw, speed)], axis=1)
        if pedestrians:
            track = Track(tid, states, np.ones(len(idx), bool), PEDESTRIAN_SIZE_M, PEDESTRIAN_SIZE_M, "pedestrian")
        else:
            size = float(values["length"][idx[0]]), float(values["width"][idx[0]])
            track = Track(tid, states, np.ones(len(idx), bool), size[0], size[1], "vehicle")
        out[tid] = (frames, track)
    return out


def lane_of_point(graph: LaneGraph, x: float, y: float, yaw: float) -> str | None:
    """The lane a pose drives on: the closest centreline within ``MATCH_DISTANCE_M`` whose direction there is
    within ``MATCH_HEADING_RAD`` of ``yaw`` (crossing and opposite lanelets overlap inside junctions), or None."""
    matches = graph.lanes_near(x, y, yaw, max_distance=MATCH_DISTANCE_M, max_heading_error=MATCH_HEADING_RAD)
    return matches[0].lane_id if matches else None


def track_lanes(graph: LaneGraph, track: Track) -> list[str | None]:
    """The lane of every ``MATCH_EVERY``-th valid state of a track (``lane_of_point``)."""
    rows = np.flatnonzero(track.valid)[::MATCH_EVERY]
    return [lane_of_point(graph, *track.states[i, :3]) for i in rows]


def to_recording(
    scene_id: str, map_id: str, graph: LaneGraph, tracks: dict[str, tuple[np.ndarray, Track]]
) -> Recording:
    """One recording on the 10 Hz grid from its first frame (time 0); tracks keep their ids (vehicles ``1``, ...,
    pedestrians ``P1``, ...). ``meta['track_lanes']``: each car's most frequent lane (None: off the lanes);
    ``meta['on_map_share']``: share of moving car positions on a lane. Too low a share is a UserError."""
    if not tracks:
        raise UserError(f"recording {scene_id} has no tracks")
    first = min(int(frames[0]) for frames, _ in tracks.values())
    T = max(int(frames[-1]) for frames, _ in tracks.values()) - first + 1
    out: dict[str, Track] = {}
    for tid, (frames, track) in tracks.items():
        rows = frames - first
        grid, valid = np.zeros((T, 6)), np.zeros(T, dtype=bool)
        grid[rows], valid[rows] = track.states, True
        out[tid] = Track(tid, grid, valid, track.length, track.width, track.kind)
    lanes, on, moving = {}, 0, 0
    for tid, track in out.items():
        if track.kind != "vehicle":
            continue
        matched = track_lanes(graph, track)
        speeds = track.states[np.flatnonzero(track.valid)[::MATCH_EVERY], 3]
        on += sum(m is not None for m, v in zip(matched, speeds) if v >= MOVING_M_S)
        moving += int((speeds >= MOVING_M_S).sum())
        found = [m for m in matched if m is not None]
        lanes[tid] = max(set(found), key=found.count) if found else None
    share = on / moving if moving else 1.0
    if share < MIN_ON_MAP_SHARE:
        raise UserError(f"recording {scene_id}: only {share:.0%} of its moving cars' positions lie on a lane of map "
                        f"{map_id!r}: its tracks are outside the map (wrong map file?)")
    meta = {"map_id": map_id, "track_lanes": lanes, "on_map_share": share}
    return Recording(scene_id, SOURCE_NAME, FRAME_DT, graph, out, meta=meta)


# ------------------------------------------------------------------------------------------------ layout and splits


def track_file(folder: Path, stem: str) -> Path | None:
    """``folder/stem.csv`` or, failing that, ``folder/stem.csv.gz``; None when neither exists."""
    return next((p for p in (folder / f"{stem}.csv", folder / f"{stem}.csv.gz") if p.is_file()), None)


def recordings_of(folder: Path) -> list[str]:
    """The recording numbers (``NNN`` of ``vehicle_tracks_NNN``) in one location's folder, sorted."""
    names = {p.name.split(".")[0] for p in folder.glob("vehicle_tracks_*.csv*")}
    return sorted(n.removeprefix("vehicle_tracks_") for n in names)


def read_validation_list(path: Path) -> set[tuple[str, str]]:
    """(location, recording number) pairs of the dataset's validation list: a location line, then its
    ``vehicle_tracks_NNN`` lines."""
    if not path.is_file():
        raise UserError(f"INTERACTION validation list not found: {path} (it comes with the dataset's track files)")
    out, location = set(), None
    for line in path.read_text().splitlines():
        name = line.strip()
        if name.startswith("vehicle_tracks_"):
            if location is None:
                raise UserError(f"{path}: {name} comes before any location line")
            out.add((location, name.removeprefix("vehicle_tracks_")))
        elif name:
            location = name
    return out


def split_recordings(recordings: dict[str, list[str]], validation: set[tuple[str, str]],
                     config: InteractionDatasetConfig, seed: int) -> dict[tuple[str, str], str]:
    """(location, recording) -> split. Validation-list recordings are ``test``; of the others of each location,
    ``round(val_fraction * n)`` drawn by ``random.Random(f"{seed}/{location}")`` are ``val`` and the rest
    ``train``; every recording of ``holdout_location`` is ``holdout``."""
    out = {}
    for location, numbers in sorted(recordings.items()):
        if location == config.holdout_location:
            out.update({(location, n): "holdout" for n in numbers})
            continue
        training = [n for n in numbers if (location, n) not in validation]
        val = set(random.Random(f"{seed}/{location}").sample(training, round(config.val_fraction * len(training))))
        for n in numbers:
            out[(location, n)] = "test" if (location, n) in validation else "val" if n in val else "train"
    return out


def _locations(root: Path, config: InteractionDatasetConfig) -> dict[str, list[str]]:
    """Location -> recording numbers, for the configured locations; a location without its map is a UserError."""
    tracks = root / "recorded_trackfiles"
    found = {p.name: recordings_of(p) for p in sorted(tracks.iterdir()) if p.is_dir()} if tracks.is_dir() else {}
    found = {loc: numbers for loc, numbers in found.items() if numbers}
    if not found:
        raise UserError(f"no INTERACTION recordings under {tracks} (expected <LOCATION>/vehicle_tracks_NNN.csv[.gz])")
    chosen = config.locations or sorted(found)
    if config.holdout_location and config.holdout_location not in chosen:
        chosen = [*chosen, config.holdout_location]
    for name in chosen:
        if name not in found:
            raise UserError(f"no INTERACTION recordings for location {name!r} in {tracks}: use one of "
                            f"{', '.join(sorted(found))}")
    for loc in chosen:
        if not (root / "maps" / f"{loc}.osm").is_file():
            raise UserError(f"recordings of {loc} have no map: {root / 'maps' / f'{loc}.osm'} is missing")
    return {loc: found[loc] for loc in chosen}


@lru_cache(maxsize=4)
def _lane_graph(map_path: str, map_id: str) -> LaneGraph:
    from riskplan.maps.lanelet2_adapter import load_lanelet2_map

    return load_lanelet2_map(map_path, name=map_id).lane_graph


def load_recording(root: Path, location: str, number: str) -> Recording:
    """The recording ``vehicle_tracks_<number>`` of ``location`` (with its pedestrian file, if any) on its map."""
    folder = root / "recorded_trackfiles" / location
    map_id = f"{SOURCE_NAME}/{location}"
    graph = _lane_graph(str(root / "maps" / f"{location}.osm"), map_id)
    vehicles = track_file(folder, f"vehicle_tracks_{number}")
    if vehicles is None:
        raise UserError(f"track file {folder / f'vehicle_tracks_{number}.csv'} (or .csv.gz) not found")
    tracks = read_tracks(vehicles)
    pedestrians = track_file(folder, f"pedestrian_tracks_{number}")
    if pedestrians is not None:
        tracks.update(read_tracks(pedestrians, pedestrians=True))
    return to_recording(f"{SOURCE_NAME}:{location}/vehicle_tracks_{number}", map_id, graph, tracks)


class InteractionSource:
    """``riskplan data build --source interaction --input ROOT``: one job per recording."""

    config_model = InteractionDatasetConfig

    def jobs(
        self, config: InteractionDatasetConfig, seed: int, input_dir: Path | None, work_dir: Path
    ) -> list[BuildJob]:
        if input_dir is None:
            raise UserError("--source interaction needs --input: the dataset folder holding maps/ and "
                            "recorded_trackfiles/")
        root = Path(input_dir)
        recordings = _locations(root, config)
        validation = read_validation_list(root / "recorded_trackfiles" / VALIDATION_LIST)
        splits = split_recordings(recordings, validation, config, seed)
        return [recordings_job(f"{loc}/{n}", split, partial(_load_one, root, loc, n))
                for (loc, n), split in sorted(splits.items())]


def _load_one(root: Path, location: str, number: str) -> list[Recording]:
    return [load_recording(root, location, number)]


SOURCE = InteractionSource()
