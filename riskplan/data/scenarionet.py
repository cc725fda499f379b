"""ScenarioNet scenarios (pickles of dicts and numpy arrays) as ``Recording``s: real driving data for TRTP.

Pickles can run code, so they are read with an Unpickler that only builds numpy arrays and plain containers.
Tracks keep vehicles (the targets), pedestrians and cyclists (neighbours); static objects are dropped. nuScenes
conversions are stored at 10 Hz, but only every 5th step is a real keyframe (the rest is interpolated): their
recordings are subsampled to the 2 Hz keyframes (``meta['keyframes_only']``), so every sample sits on keyframes.
"""

from __future__ import annotations

import pickle
from pathlib import Path
from typing import Any

import numpy as np

from riskplan.data.build import DatasetConfig, recordings_job
from riskplan.data.kinematics import causal_rates_by_run
from riskplan.data.lane_cleanup import clean_lane_graph
from riskplan.data.recording import Recording, Track
from riskplan.errors import UserError
from riskplan.geometry import wrap_angle
from riskplan.maps.scenarionet_adapter import lane_graph_from_map_features

# What a scenario pickle may reference: numpy array reconstruction and plain containers, nothing else.
_ALLOWED_GLOBALS = {
    ("numpy", "ndarray"),
    ("numpy", "dtype"),
    ("numpy.core.multiarray", "_reconstruct"),
    ("numpy.core.multiarray", "scalar"),
    ("numpy._core.multiarray", "_reconstruct"),
    ("numpy._core.multiarray", "scalar"),
    ("numpy.core.numeric", "_frombuffer"),
    ("numpy._core.numeric", "_frombuffer"),
    ("collections", "OrderedDict"),
    ("collections", "defaultdict"),
    ("collections", "deque"),
    *(("builtins", n) for n in ("dict", "list", "tuple", "set", "frozenset", "int", "float", "complex", "str",
                                "bytes", "bytearray", "bool", "slice", "range")),
}
TRACK_KINDS = {"VEHICLE": "vehicle", "PEDESTRIAN": "pedestrian", "CYCLIST": "cyclist"}
NUSCENES_KEYFRAME_STEP = 5


class ForbiddenGlobal(pickle.UnpicklingError):
    """A pickle asked for a global (function/class) outside the allow-list."""


class RestrictedUnpickler(pickle.Unpickler):
    """Unpickler that refuses every global outside ``_ALLOWED_GLOBALS`` (no ``os.system``, no ``eval``)."""

    def find_class(self, module: str, name: str) -> Any:
        if (module, name) in _ALLOWED_GLOBALS:
            return super().find_class(module, name)
        raise ForbiddenGlobal(f"global '{module}.{name}' is not allowed in a scenario file")


def load_scenario(path: str | Path) -> dict:
    """The scenario dict in ``path``; unreadable, unsafe or malformed files are a one-line UserError."""
    path = Path(path)
    try:
        with path.open("rb") as fh:
            data = RestrictedUnpickler(fh).load()
    except FileNotFoundError:
        raise UserError(f"scenario file not found: {path}") from None
    except ForbiddenGlobal as exc:
        raise UserError(f"refusing scenario file {path}: {exc}") from None
    except Exception as exc:  # truncated/garbage bytes raise EOFError, ValueError, struct errors, ...
        raise UserError(f"scenario file {path} is not a readable pickle ({type(exc).__name__}): re-export it") from None
    if not isinstance(data, dict) or not {"tracks", "map_features", "metadata"} <= set(data):
        raise UserError(f"scenario file {path} is not a ScenarioNet scenario (needs tracks, map_features, metadata)")
    return data


def _track(agent_id: str, raw: dict, step: int, dt: float) -> Track | None:
    """One ScenarioNet track on the (sub)sampled grid, or None for static/unknown object types."""
    kind = TRACK_KINDS.get(str(raw.get("type")))
    if kind is None:
        return None
    try:
        state = raw["state"]
        pos = np.asarray(state["position"], dtype=float)[::step, :2]
        heading = np.asarray(state["heading"], dtype=float).reshape(-1)[::step]
        vel = np.asarray(state["velocity"], dtype=float)[::step, :2]
        valid = np.asarray(state["valid"]).reshape(-1)[::step].astype(bool)
        length = np.asarray(state["length"], dtype=float).reshape(-1)[::step]
        width = np.asarray(state["width"], dtype=float).reshape(-1)[::step]
    except (KeyError, TypeError, ValueError, IndexError) as exc:
        raise UserError(f"track {agent_id!r} has a malformed state ({exc})") from None
    if not (len(pos) == len(heading) == len(vel) == len(valid)):
        raise UserError(f"track {agent_id!r}: state arrays differ in length")
    if not valid.any():
        return None
    speed = np.linalg.norm(vel, axis=1)
    yaw = wrap_angle(heading)
    states = np.stack([pos[:, 0], pos[:, 1], yaw, speed, *causal_rates_by_run(np.arange(len(yaw)) * dt, yaw, speed,
                                                                               valid)], 1)
    states[~valid] = 0.0
    first = int(np.flatnonzero(valid)[0])
    # Some converters swap the ego's length and width: a vehicle box is longer than wide.
    size = sorted((float(length[first]), float(width[first])), reverse=True)
    return Track(str(agent_id), states, valid, length=size[0], width=size[1], kind=kind)


def scenario_to_recording(scenario: dict, match_tol: float = 0.05) -> Recording:
    """A ``Recording`` of a ScenarioNet scenario: lane graph from its map, tracks at its dt (nuScenes: keyframes)."""
    meta = scenario.get("metadata") or {}
    dataset = str(meta.get("dataset", "unknown"))
    scene = str(scenario.get("id", meta.get("scenario_id", "unknown")))
    dt = float(meta.get("sample_rate", 0.1))
    step = NUSCENES_KEYFRAME_STEP if dataset == "nuscenes" else 1
    map_id = f"{dataset}/{scene}"
    graph = clean_lane_graph(lane_graph_from_map_features(scenario["map_features"], name=map_id, match_tol=match_tol))
    if not isinstance(scenario["tracks"], dict):
        raise UserError(f"scenario {scene!r}: tracks must be a dict")
    tracks = {}
    for aid, raw in scenario["tracks"].items():
        track = _track(str(aid), raw, step, dt * step)
        if track is not None:
            tracks[track.agent_id] = track
    rec_meta = {"map_id": map_id, "dataset": dataset, "original_dt": dt, "map": meta.get("map")}
    if step > 1:
        rec_meta.update(keyframes_only=True, keyframe_step=step)
    sdc = meta.get("sdc_id")
    return Recording(
        scene_id=f"scenarionet:{map_id}",
        source=f"scenarionet:{dataset}",
        dt=dt * step,
        lane_graph=graph,
        tracks=tracks,
        ego_id=str(sdc) if sdc is not None and str(sdc) in tracks else None,
        meta=rec_meta,
    )


def load_recording(path: str | Path, match_tol: float = 0.05) -> Recording:
    """``scenario_to_recording(load_scenario(path))`` with the file named in any error."""
    scenario = load_scenario(path)
    try:
        return scenario_to_recording(scenario, match_tol)
    except UserError as exc:
        raise UserError(f"scenario file {path}: {exc}") from None


def scenario_files(input_dir: Path | None) -> list[Path]:
    """The ``*.pkl`` scenario files under ``input_dir`` (sorted; dataset summaries/mappings are skipped)."""
    if input_dir is None:
        raise UserError("--source scenarionet needs --input: a folder of ScenarioNet scenario .pkl files")
    root = Path(input_dir)
    if not root.is_dir():
        raise UserError(f"input folder not found: {root} (pass a folder of ScenarioNet .pkl files with --input)")
    files = sorted(p for p in root.rglob("*.pkl") if p.name not in ("dataset_summary.pkl", "dataset_mapping.pkl"))
    if not files:
        raise UserError(f"no scenario .pkl files found under {root}")
    return files


class ScenarioNetDatasetConfig(DatasetConfig):
    """Splits by scene: ``splits`` maps split names to scenario ids (e.g. ``scene-0061``); the rest go to
    ``default_split``. ``match_tol`` (m) is the endpoint distance that rebuilds missing lane successors."""

    splits: dict[str, list[str]] = {}
    default_split: str = "test"
    match_tol: float = 0.05


class ScenarioNetSource:
    """``riskplan data build --source scenarionet --input DIR``: one job per scenario file."""

    config_model = ScenarioNetDatasetConfig

    def jobs(self, config: ScenarioNetDatasetConfig, seed: int, input_dir: Path | None, work_dir: Path) -> list:
        from functools import partial

        split_of = {}
        for split, scenes in config.splits.items():
            for scene in scenes:
                if split_of.setdefault(scene, split) != split:
                    raise UserError(f"scenario {scene!r} is listed in splits {split_of[scene]!r} and {split!r}")
        jobs = []
        for path in scenario_files(input_dir):
            stem = path.stem
            split = next((s for scene, s in split_of.items() if stem == scene or stem.endswith(f"_{scene}")),
                         config.default_split)
            jobs.append(recordings_job(stem, split, partial(_load_one, path, config.match_tol)))
        return jobs


def _load_one(path: Path, match_tol: float) -> list[Recording]:
    return [load_recording(path, match_tol)]


SOURCE = ScenarioNetSource()
