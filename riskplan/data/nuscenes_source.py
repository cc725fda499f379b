"""nuScenes prediction-challenge samples from the dataset's metadata tables and the map expansion (no sensor data).

The challenge's (instance, sample) tokens of a split are those of the devkit's ``get_prediction_challenge_split``
(read per scene, so build jobs can be cut by scene); histories and futures come from its ``PredictHelper`` (2 Hz
keyframes, world frame); lane graphs from the map expansion
(``riskplan.maps.nuscenes_adapter``). Every token becomes one ``Sample`` through the shared window builder, with
the tokens kept in ``Sample.meta`` so predictions can be written back in the challenge's submission format.
"""

from __future__ import annotations

import json
from collections.abc import Iterator
from pathlib import Path

import numpy as np
from pydantic import Field

from riskplan.data.build import BuildJob, DatasetConfig, JobOutput
from riskplan.data.sample import Sample
from riskplan.errors import UserError
from riskplan.maps.lane_graph import LaneGraph

SOURCE_NAME = "nuscenes"
# Versions with annotated futures and the prediction-challenge splits each one holds.
VERSION_SPLITS = {"v1.0-trainval": ("train", "train_val", "val"), "v1.0-mini": ("mini_train", "mini_val")}
TABLES = ("category", "attribute", "visibility", "instance", "sensor", "calibrated_sensor", "ego_pose", "log",
          "scene", "sample", "sample_data", "sample_annotation", "map")
NEIGHBOUR_CATEGORIES = ("vehicle.", "human.")
MICROSECONDS = 1e-6
KEYFRAME_DT = 0.5  # s: annotated keyframes come at 2 Hz
# Challenge split -> cache split: `riskplan train` validates on "val", `riskplan eval-prediction` scores "test".
CACHE_SPLITS = {"train": "train", "train_val": "val", "val": "test", "mini_train": "train", "mini_val": "test"}


def check_request(dataroot: str | Path, version: str, split: str) -> Path:
    """Validate a (dataroot, version, split) request before the (slow) table loading; one UserError per problem."""
    root = Path(dataroot)
    if version not in VERSION_SPLITS:
        raise UserError(f"unknown nuScenes version {version!r}: use one of {', '.join(VERSION_SPLITS)}")
    if split not in VERSION_SPLITS[version]:
        raise UserError(
            f"unknown prediction split {split!r} for nuScenes {version}: use one of {', '.join(VERSION_SPLITS[version])}"
        )
    if not root.is_dir():
        raise UserError(f"nuScenes dataroot not found: {root} (pass the folder that holds {version}/ and maps/)")
    missing = [t for t in TABLES if not (root / version / f"{t}.json").is_file()]
    if missing:
        raise UserError(
            f"{root} is not a nuScenes dataroot for {version}: {root / version} lacks {missing[0]}.json "
            f"(unpack the {version} metadata archive into {root})"
        )
    if not any((root / "maps" / "expansion").glob("*.json")):
        raise UserError(
            f"nuScenes map expansion missing: no {root / 'maps' / 'expansion' / '*.json'} (download 'Map expansion "
            f"pack v1.3' and unpack it into {root / 'maps'})"
        )
    if not (root / "maps" / "prediction" / "prediction_scenes.json").is_file():
        raise UserError(
            f"nuScenes prediction split missing: {root / 'maps' / 'prediction' / 'prediction_scenes.json'} (it comes "
            f"with the map expansion pack v1.3)"
        )
    return root


def open_helper(dataroot: str | Path, version: str):
    """Load the tables with the devkit and wrap them in its ``PredictHelper``."""
    from nuscenes import NuScenes
    from nuscenes.prediction import PredictHelper

    try:
        nusc = NuScenes(version=version, dataroot=str(dataroot), verbose=False)
    except (AssertionError, KeyError, ValueError) as exc:
        raise UserError(f"could not load nuScenes {version} from {dataroot}: {exc!r} (re-unpack the metadata)") from exc
    return PredictHelper(nusc)


def annotation_yaw(annotation: dict) -> float:
    """Heading (rad, counter-clockwise from +x) of an annotation's box, from its rotation quaternion."""
    from nuscenes.eval.common.utils import quaternion_yaw
    from pyquaternion import Quaternion

    return float(quaternion_yaw(Quaternion(annotation["rotation"])))


def _finite(value: float, fallback: float = 0.0) -> float:
    return fallback if value is None or not np.isfinite(value) else float(value)


def annotation_states(helper, annotations: list[dict]) -> np.ndarray:
    """States ``[N, 6]`` (x, y, yaw, v, a, yaw_rate) of consecutive annotations of one instance, oldest first.

    v, a and yaw rate are the devkit's backward differences over the previous annotation (0.5 s before: the
    project's causal estimator, ``riskplan.data.kinematics``, at 2 Hz). Where it has none (the instance's first
    annotation) v falls back to the distance to the next annotation of ``annotations`` over the time to it (0 when
    it is the last one: the future is never read), a and yaw rate to 0."""
    out = np.zeros((len(annotations), 6))
    for i, ann in enumerate(annotations):
        inst, st = ann["instance_token"], ann["sample_token"]
        out[i, :2] = ann["translation"][:2]
        out[i, 2] = annotation_yaw(ann)
        out[i, 3] = _finite(helper.get_velocity_for_agent(inst, st), np.nan)
        out[i, 4] = _finite(helper.get_acceleration_for_agent(inst, st))
        out[i, 5] = _finite(helper.get_heading_change_rate_for_agent(inst, st))
    for i in np.flatnonzero(np.isnan(out[:, 3])):
        nxt = annotations[i + 1] if i + 1 < len(annotations) else None
        if nxt is None:
            out[i, 3] = 0.0
            continue
        dt = (_sample_time(helper, nxt["sample_token"]) - _sample_time(helper, annotations[i]["sample_token"]))
        out[i, 3] = float(np.linalg.norm(np.subtract(nxt["translation"][:2], annotations[i]["translation"][:2]))) / dt
    return out


def _sample_time(helper, sample_token: str) -> float:
    return helper.data.get("sample", sample_token)["timestamp"] * MICROSECONDS


def past_states(helper, instance: str, sample: str, steps: int, seconds: float) -> tuple[np.ndarray, np.ndarray]:
    """``[steps + 1, 6]`` states up to now, oldest first, and which rows were observed; missing early rows hold
    the oldest observed state (the devkit returns at most ``seconds`` of past, most recent first)."""
    now = helper.get_sample_annotation(instance, sample)
    past = helper.get_past_for_agent(instance, sample, seconds, in_agent_frame=False, just_xy=False)[:steps]
    annotations = list(reversed(past)) + [now]
    states = annotation_states(helper, annotations)
    pad = steps + 1 - len(annotations)
    valid = np.concatenate([np.zeros(pad, bool), np.ones(len(annotations), bool)])
    return np.concatenate([np.repeat(states[:1], pad, axis=0), states]), valid


def future_poses(helper, instance: str, sample: str, steps: int, seconds: float) -> tuple[np.ndarray, np.ndarray]:
    """``[steps, 3]`` ground-truth world poses (x, y, yaw) after now and their validity (False past the end)."""
    future = helper.get_future_for_agent(instance, sample, seconds, in_agent_frame=False, just_xy=False)[:steps]
    poses = np.zeros((steps, 3))
    valid = np.zeros(steps, bool)
    for i, ann in enumerate(future):
        poses[i] = (*ann["translation"][:2], annotation_yaw(ann))
        valid[i] = True
    if 0 < len(future) < steps:
        poses[len(future):] = poses[len(future) - 1]
    return poses, valid


def neighbour_histories(
    helper, instance: str, sample: str, steps: int, seconds: float, radius: float
) -> tuple[np.ndarray, np.ndarray, list[str]]:
    """Histories ``[Nn, steps + 1, 6]``, validity ``[Nn, steps + 1]`` and instance tokens of the road users
    (vehicles, people) annotated in the same sample within ``radius`` metres of the target, nearest first."""
    target = helper.get_sample_annotation(instance, sample)
    centre = np.asarray(target["translation"][:2])
    found = []
    for ann in helper.get_annotations_for_sample(sample):
        if ann["instance_token"] == instance or not ann["category_name"].startswith(NEIGHBOUR_CATEGORIES):
            continue
        dist = float(np.linalg.norm(np.asarray(ann["translation"][:2]) - centre))
        if dist <= radius:
            found.append((dist, ann["instance_token"]))
    found.sort()
    histories = np.zeros((len(found), steps + 1, 6))
    valid = np.zeros((len(found), steps + 1), bool)
    for j, (_, other) in enumerate(found):
        histories[j], valid[j] = past_states(helper, other, sample, steps, seconds)
    return histories, valid, [other for _, other in found]


def scene_of(helper, sample: str) -> tuple[str, float]:
    """Scene name of a sample and the sample's time (s) since the scene's first keyframe."""
    record = helper.data.get("sample", sample)
    scene = helper.data.get("scene", record["scene_token"])
    t0 = (record["timestamp"] - helper.data.get("sample", scene["first_sample_token"])["timestamp"]) * MICROSECONDS
    return scene["name"], float(t0)


def scene_tokens(dataroot: str | Path, split: str) -> dict[str, list[tuple[str, str]]]:
    """The split's challenge tokens grouped by scene name (scene order of the devkit's split), read from
    ``prediction_scenes.json`` without loading the tables; same tokens as ``get_prediction_challenge_split``."""
    from nuscenes.eval.prediction.splits import NUM_IN_TRAIN_VAL
    from nuscenes.utils.splits import create_splits_scenes

    path = Path(dataroot) / "maps" / "prediction" / "prediction_scenes.json"
    try:
        by_scene = json.loads(path.read_text())
    except json.JSONDecodeError as exc:
        raise UserError(f"{path} is not valid JSON ({exc.msg}): unpack the map expansion pack v1.3 again") from exc
    scenes = create_splits_scenes()["train" if split == "train_val" else split]
    if split == "train":
        scenes = scenes[NUM_IN_TRAIN_VAL:]
    elif split == "train_val":
        scenes = scenes[:NUM_IN_TRAIN_VAL]
    out: dict[str, list[tuple[str, str]]] = {}
    for name in scenes:
        pairs = [tuple(t.split("_")) for t in by_scene.get(name, [])]
        if any(len(p) != 2 for p in pairs):
            raise UserError(f"malformed token in {path} for {name}: expected <instance>_<sample>")
        if pairs:
            out[name] = pairs  # type: ignore[assignment]
    return out


class NuScenesReader:
    """The tables (one ``PredictHelper``) and lane graphs of one dataroot, loaded once and shared by every job."""

    def __init__(self, dataroot: Path, version: str, lane_resolution: float = 0.5):
        self.dataroot, self.version, self.lane_resolution = Path(dataroot), version, lane_resolution
        self._helper = None
        self.lane_graphs: dict[str, LaneGraph] = {}

    @property
    def helper(self):
        if self._helper is None:
            self._helper = open_helper(self.dataroot, self.version)
        return self._helper

    def lane_graph(self, map_name: str) -> LaneGraph:
        from riskplan.maps.nuscenes_adapter import load_nuscenes_lane_graph

        if map_name not in self.lane_graphs:
            self.lane_graphs[map_name] = load_nuscenes_lane_graph(
                self.dataroot, map_name, resolution=self.lane_resolution
            )
        return self.lane_graphs[map_name]

    def sample(self, instance: str, sample: str, cfg, keep_pathless: bool) -> Sample | None:
        """The ``Sample`` of one challenge token (world-frame arrays from the helper, then ``build_sample``); the
        challenge picks the agents, so no target filters apply. None if it has no path and ``keep_pathless`` is off.
        """
        from riskplan.data.windows import build_sample

        helper = self.helper
        map_name = helper.get_map_name_from_sample_token(sample)
        graph = self.lane_graph(map_name)
        scene_name, t0 = scene_of(helper, sample)
        steps, f_steps = cfg.history_steps, cfg.future_steps
        history, _ = past_states(helper, instance, sample, steps, steps * cfg.dt)
        neighbours, neighbour_valid, ids = neighbour_histories(helper, instance, sample, steps, steps * cfg.dt,
                                                               cfg.neighbour_radius)
        future, future_valid = future_poses(helper, instance, sample, f_steps, f_steps * cfg.dt)
        if keep_pathless and cfg.drop_without_paths:
            cfg = cfg.model_copy(update={"drop_without_paths": False})
        built = build_sample(graph, map_name, scene_name, instance, t0, SOURCE_NAME, history, list(neighbours),
                             list(neighbour_valid), future, future_valid, cfg, neighbour_ids=ids,
                             apply_filters=False)
        if built is not None:
            built.meta.update({"instance_token": instance, "sample_token": sample, "map_name": map_name})
        return built


def check_sample_grid(cfg) -> None:
    """nuScenes keyframes come at 2 Hz: the sample grid must be 0.5 s."""
    if abs(cfg.dt - KEYFRAME_DT) > 1e-9:
        raise UserError(f"nuScenes keyframes are {KEYFRAME_DT} s apart: set samples.dt to {KEYFRAME_DT} (got {cfg.dt})")


def iter_split_samples(reader: NuScenesReader, pairs: list[tuple[str, str]], cfg, keep_pathless: bool,
                       progress: bool = False) -> Iterator[Sample]:
    """Samples of the given challenge tokens, in order (tokens without a sample are skipped)."""
    from tqdm import tqdm

    check_sample_grid(cfg)
    for instance, sample in tqdm(pairs, desc="nuscenes tokens", unit="token", disable=not progress, leave=False):
        built = reader.sample(instance, sample, cfg, keep_pathless)
        if built is not None:
            yield built


# ----------------------------------------------------------------------------------------------- data build source


class NuScenesDatasetConfig(DatasetConfig):
    """``riskplan data build --source nuscenes``: which version and challenge splits to read from the dataroot
    (``--dataroot``), how finely lanes are discretised, how many scenes go into one (resumable) job."""

    dataroot: str | None = Field(None, description="dataset root holding <version>/ and maps/ (or pass --dataroot)")
    version: str = Field("v1.0-trainval", description="v1.0-trainval (train, train_val, val) or v1.0-mini")
    splits: list[str] | None = Field(None, min_length=1, description="challenge splits to build (default: all)")
    split_names: dict[str, str] = Field(
        dict(CACHE_SPLITS),
        description="cache split of each challenge split: train_val validates training (val), val is scored (test)",
    )
    keep_pathless_in: list[str] = Field(
        ["val", "mini_val"], description="splits keeping every token, also those without a candidate path (scored)"
    )
    lane_resolution: float = Field(0.5, gt=0.0, le=5.0, description="metres between discretised lane poses")
    scenes_per_job: int = Field(10, ge=1, description="scenes per build job (one shard; a rerun skips done jobs)")


class NuScenesSource:
    """The ``nuscenes`` data source: one build job per ``scenes_per_job`` scenes of each requested split; the
    tables are loaded once, by the first job that runs (a resumed build with nothing left never loads them)."""

    config_model = NuScenesDatasetConfig

    def jobs(self, config: NuScenesDatasetConfig, seed: int, input_dir: Path | None, work_dir: Path) -> list[BuildJob]:
        del seed, work_dir  # the challenge split is fixed; nothing is drawn or staged
        root = dataroot_of(config, input_dir)
        splits = config.splits or list(VERSION_SPLITS.get(config.version, ("train",)))
        for split in splits:
            check_request(root, config.version, split)
        reader = NuScenesReader(root, config.version, config.lane_resolution)
        jobs = []
        for split in splits:
            by_scene = scene_tokens(root, split)
            if not by_scene:
                raise UserError(f"nuScenes {config.version} split {split!r} has no prediction tokens in {root}")
            names = list(by_scene)
            for lo in range(0, len(names), config.scenes_per_job):
                chunk = names[lo : lo + config.scenes_per_job]
                pairs = [p for name in chunk for p in by_scene[name]]
                job_id = f"{split}-{lo // config.scenes_per_job:04d}"
                runner = _job_runner(reader, chunk, pairs, split in config.keep_pathless_in)
                jobs.append(BuildJob(job_id, config.split_names.get(split, split), runner))
        return jobs


def dataroot_of(config: NuScenesDatasetConfig, input_dir: Path | None) -> Path:
    """The dataroot from ``--dataroot`` (alias ``--input``) or the config's ``dataroot`` (one is needed)."""
    if input_dir is None and not config.dataroot:
        raise UserError("nuScenes needs its dataset root: pass --dataroot /path/to/nuscenes (or set dataroot)")
    return Path(input_dir) if input_dir is not None else Path(config.dataroot)  # type: ignore[arg-type]


def _job_runner(reader: NuScenesReader, scenes: list[str], pairs: list[tuple[str, str]], keep_pathless: bool):
    """The ``run(sample_config)`` of one job: its tokens' samples and the lane graphs they use."""

    def run(sample_config) -> JobOutput:
        samples = list(iter_split_samples(reader, pairs, sample_config, keep_pathless))
        graphs = {m: reader.lane_graphs[m] for m in sorted({s.map_id for s in samples})}
        return JobOutput(samples, graphs, scenes, {"tokens": len(pairs)})

    return run


SOURCE = NuScenesSource()
