"""An episode as a Rerun recording (``.rrd``; open it with ``rerun FILE``): the map, every vehicle's box and track,
the predicted modes with their probabilities, the risk field, the ego's plan and the planner / safety-layer state,
on the ``sim_time`` timeline (seconds of simulated time since the episode start).

The writer takes plain arrays and dicts (``EpisodeLog``), not simulator records, so that any episode source can be
logged. ``rerun-sdk`` is optional (the ``viz`` extra). Frames: world metres, x east, y north; everything lies on
the ground plane of a z-up 3D space (``HEIGHTS`` apart per layer), since Rerun's 2D views draw y downwards and would
mirror the map.

Entities: ``map/lanes``, ``map/road``, ``map/reference``, ``ego/track``, ``vehicles/<id>/track`` (static, the
whole episode); per step ``ego/box``, ``ego/plan``, ``vehicles/<id>/box``, ``predictions/<id>`` (one strip per mode,
labelled with its probability), ``risk/field`` (a coloured point per grid cell above ``RISK_FLOOR``),
``state/status`` (text) and ``state/<name>`` (scalars). A vehicle that left, an agent no longer predicted or a
step without a plan is cleared at that step.
"""

from __future__ import annotations

from pathlib import Path
from types import ModuleType
from typing import Any, TypedDict

import numpy as np

from riskplan.errors import UserError
from riskplan.viz.style import RISK_MAX

TIMELINE = "sim_time"
RISK_FLOOR = 0.01  # cells with a lower field value are not logged (near-transparent in the pictures)
EGO = (31, 95, 191, 255)
OTHER = (240, 160, 48, 255)
PREDICTION = (192, 57, 43)
LANE = (150, 150, 150, 255)
ROAD = (90, 90, 90, 255)
REFERENCE = (31, 95, 191, 150)
# RGBA at field values 0, RISK_MAX / 3, 2 RISK_MAX / 3 and RISK_MAX (linear in between): yellow to dark red.
RISK_COLOURS = np.array([[255, 242, 102, 60], [255, 191, 51, 115], [230, 77, 26, 180], [140, 0, 13, 220]], float)
# Metres above the ground plane per layer, so that later layers are drawn over earlier ones in the 3D view.
HEIGHTS = {"road": 0.0, "lanes": 0.01, "risk": 0.02, "reference": 0.03, "track": 0.04, "predictions": 0.05,
           "box": 0.1, "plan": 0.15}


class StepLog(TypedDict):
    """One control step."""

    t: float  # simulated time [s]
    ego: np.ndarray  # [4, 2] box corners
    vehicles: dict[str, np.ndarray]  # vehicle id -> [4, 2] box corners
    modes: dict[str, tuple[np.ndarray, np.ndarray]]  # agent id -> (positions [K, T, 2], probabilities [K])
    plan: np.ndarray | None  # [N + 1, 2] planned ego positions
    risk: np.ndarray | None  # [H, W] field values on EpisodeLog's risk grid (row i at ys[i], column j at xs[j])
    status: str  # planner or safety-layer status of the step
    scalars: dict[str, float]  # named numbers of the step (speed, gaps, ...); non-finite ones are not logged


class EpisodeLog(TypedDict):
    """A whole episode: the map, the risk grid's axes and the steps in time order."""

    name: str  # recording id, e.g. "merge csp seed 7"
    lanes: dict[str, np.ndarray]  # lane id -> centreline [P, 2]
    road: list[np.ndarray]  # road outline rings [Q, 2]
    reference: np.ndarray | None  # [R, 2] the ego's reference path
    risk_xs: np.ndarray  # [W] grid x coordinates [m]
    risk_ys: np.ndarray  # [H] grid y coordinates [m]
    steps: list[StepLog]


def _lift(points: np.ndarray, layer: str) -> np.ndarray:
    """Ground-plane points ``[P, 2]`` as ``[P, 3]`` at the layer's height."""
    return np.column_stack([points, np.full(len(points), HEIGHTS[layer])])


def _outline(corners: np.ndarray) -> np.ndarray:
    """A box outline ``[5, 3]`` (the first corner repeated) at the boxes' height."""
    return _lift(np.vstack([corners, corners[:1]]), "box")


def risk_colours(values: np.ndarray) -> np.ndarray:
    """RGBA ``[P, 4]`` (uint8) of field values ``[P]``: RISK_COLOURS interpolated over 0..RISK_MAX."""
    stops = np.linspace(0.0, RISK_MAX, len(RISK_COLOURS))
    channels = [np.interp(values, stops, RISK_COLOURS[:, c]) for c in range(4)]
    return np.round(np.stack(channels, axis=-1)).astype(np.uint8)


def _tracks(steps: list[StepLog]) -> dict[str, np.ndarray]:
    """Box centres ``[n, 2]`` of every vehicle over the steps it was seen in."""
    tracks: dict[str, list[np.ndarray]] = {}
    for step in steps:
        for vid, corners in step["vehicles"].items():
            tracks.setdefault(vid, []).append(corners.mean(axis=0))
    return {vid: np.array(points) for vid, points in tracks.items()}


def require_rerun() -> ModuleType:
    """The ``rerun`` module; a one-line user error when it is not installed."""
    try:
        import rerun
    except ImportError:
        raise UserError("--rerun needs the rerun-sdk package (the viz extra: pip install -e '.[viz]')") from None
    return rerun


def _log_map(rec: Any, rr: ModuleType, episode: EpisodeLog) -> None:
    """What holds for the whole episode: the axes, map, reference, and every track."""
    rec.log("/", rr.ViewCoordinates.RIGHT_HAND_Z_UP, static=True)
    lanes = [_lift(line, "lanes") for line in episode["lanes"].values()]
    rec.log("map/lanes", rr.LineStrips3D(lanes, colors=LANE, radii=0.05), static=True)
    rings = [_lift(ring, "road") for ring in episode["road"]]
    rec.log("map/road", rr.LineStrips3D(rings, colors=ROAD, radii=0.1), static=True)
    if episode["reference"] is not None:
        reference = _lift(episode["reference"], "reference")
        rec.log("map/reference", rr.LineStrips3D([reference], colors=REFERENCE, radii=0.1), static=True)
    ego_track = np.array([s["ego"].mean(axis=0) for s in episode["steps"]]).reshape(-1, 2)
    rec.log("ego/track", rr.LineStrips3D([_lift(ego_track, "track")], colors=EGO, radii=0.08), static=True)
    for vid, track in _tracks(episode["steps"]).items():
        rec.log(["vehicles", vid, "track"], rr.LineStrips3D([_lift(track, "track")], colors=OTHER, radii=0.08),
                static=True)  # fmt: skip


def _log_step(rec: Any, rr: ModuleType, step: StepLog, before: StepLog | None, risk_cells: np.ndarray,
              cell: float) -> None:  # fmt: skip
    """One step at its time; what ``before`` showed and this step lacks is cleared. ``risk_cells [H, W, 2]``."""
    rec.set_time(TIMELINE, duration=float(step["t"]))
    rec.log("ego/box", rr.LineStrips3D([_outline(step["ego"])], colors=EGO, radii=0.12))
    if step["plan"] is not None:
        rec.log("ego/plan", rr.LineStrips3D([_lift(step["plan"], "plan")], colors=EGO, radii=0.1))
    else:
        rec.log("ego/plan", rr.Clear(recursive=False))
    for vid, corners in step["vehicles"].items():
        rec.log(["vehicles", vid, "box"], rr.LineStrips3D([_outline(corners)], colors=OTHER, radii=0.12, labels=[vid]))
    for aid, (positions, probabilities) in step["modes"].items():
        top = float(np.max(probabilities)) if len(probabilities) else 0.0
        alpha = [int(255 * (0.15 + 0.85 * p / top)) if top > 0 else 128 for p in probabilities]
        rec.log(["predictions", aid], rr.LineStrips3D([_lift(mode, "predictions") for mode in positions], radii=0.06,
                                                      colors=[(*PREDICTION, a) for a in alpha],
                                                      labels=[f"p={p:.2f}" for p in probabilities]))  # fmt: skip
    if before is not None:
        for vid in before["vehicles"].keys() - step["vehicles"].keys():
            rec.log(["vehicles", vid, "box"], rr.Clear(recursive=False))
        for aid in before["modes"].keys() - step["modes"].keys():
            rec.log(["predictions", aid], rr.Clear(recursive=False))
    if step["risk"] is not None:
        above = step["risk"] >= RISK_FLOOR
        points = _lift(risk_cells[above], "risk")
        rec.log("risk/field", rr.Points3D(points, colors=risk_colours(step["risk"][above]), radii=cell / 2))
    else:
        rec.log("risk/field", rr.Clear(recursive=False))
    rec.log("state/status", rr.TextLog(step["status"]))
    for name, value in step["scalars"].items():
        if np.isfinite(value):  # e.g. no time to collision: a gap in the plot
            rec.log(["state", name], rr.Scalars(float(value)))


def write_rrd(episode: EpisodeLog, path: str | Path) -> Path:
    """Write ``episode`` to ``path`` (``.rrd``) and return it."""
    rr = require_rerun()
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    rec = rr.RecordingStream("riskplan", recording_id=episode["name"])
    rec.set_log_time_enabled(False)  # the file depends on the episode only
    rec.set_log_tick_enabled(False)
    rec.save(path)
    _log_map(rec, rr, episode)
    xs, ys = episode["risk_xs"], episode["risk_ys"]
    risk_cells = np.stack(np.meshgrid(xs, ys), axis=-1)
    cell = float(xs[1] - xs[0]) if len(xs) > 1 else 1.0
    before = None
    for step in episode["steps"]:
        _log_step(rec, rr, step, before, risk_cells, cell)
        before = step
    rec.flush()
    rec.disconnect()
    return path
