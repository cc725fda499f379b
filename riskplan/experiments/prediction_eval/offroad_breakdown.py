"""Why modes leave the road: every off-road mode of a path-based method (one mode per candidate path, in the
sample's path order, e.g. TRTP or CS-paths) classified by where its first off-road point lies.

The off-road test is the metric's own (``metrics.densify`` + ``LaneGraph.on_road``, the top ``max_modes`` modes by
probability, ``substeps`` points per segment). The first off-road point of a mode is projected onto the path the
mode was decoded for (``path_projection.project_onto_path``, target frame, m) and put in the first matching class:

- ``start off-road``: the target's own position now is off the drivable area (map gap under a real car);
- ``past path end``: the point lies ahead of the path's last pose (the decoder extends paths straight);
- ``path off-road``: the path's own point at that arc length is off the drivable area (a lane outside the area
  or a gap in the converted map);
- ``between poses``: every predicted pose is on the road, only points interpolated between two of them are not
  (the straight chord cuts a tight corner);
- ``start offset kept``: the point is more than ``drift_m`` to the side of its path and so is the target now (the
  path starts at the target's foot point: the mode runs parallel to the lane at the target's own offset);
- ``lateral drift``: the point is more than ``drift_m`` to the side of its path, the target now is not;
- ``near edge``: within ``drift_m`` of an on-road path point (the area is narrower than the lane there).
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from riskplan.data.sample import Sample
from riskplan.experiments.prediction_eval.metrics import densify
from riskplan.maps.lane_graph import LaneGraph
from riskplan.prediction.base import AgentPrediction
from riskplan.prediction.trtp.path_projection import point_on_path, project_onto_path

CLASSES = (
    "start off-road", "past path end", "path off-road", "between poses", "start offset kept", "lateral drift",
    "near edge",
)
RANK_BINS = ((1, 1), (2, 5), (6, 10), (11, 25))  # in this order in the tables
PROB_BINS = (0.0, 0.01, 0.05, 0.2, 1.0 + 1e-9)


@dataclass
class OffRoadBreakdown:
    """Counts over the scored modes: ``modes`` / ``off`` per rank bin and per probability bin, off-road modes per
    class, and the lateral offsets (m) of every decoded point from its own path (``lateral``, points within the
    path's arc length) and of the first off-road points (``off_lateral``)."""

    samples: int = 0
    modes: Counter = field(default_factory=Counter)
    off: Counter = field(default_factory=Counter)
    classes: Counter = field(default_factory=Counter)
    lateral: list[np.ndarray] = field(default_factory=list)
    off_lateral: list[float] = field(default_factory=list)
    offroad_rate_sum: float = 0.0

    @property
    def offroad_rate(self) -> float:
        """The metric: mean over samples of the share of off-road modes."""
        return self.offroad_rate_sum / max(self.samples, 1)


def _rank_bin(rank: int) -> str:
    return next(f"{lo}-{hi}" if lo != hi else f"{lo}" for lo, hi in RANK_BINS if lo <= rank <= hi)


def _prob_bin(p: float) -> str:
    i = int(np.searchsorted(PROB_BINS, p, side="right")) - 1
    return f"[{PROB_BINS[i]:g}, {min(PROB_BINS[i + 1], 1.0):g})"


def classify_mode(
    points: np.ndarray, path_xy: np.ndarray, on_road: np.ndarray, path_on_road, start_on_road: bool, drift_m: float,
    substeps: int,
) -> tuple[str, float]:
    """The class (``CLASSES``) of one off-road mode and the lateral offset (m) of its first off-road point:
    ``points [P, 2]`` its densified points (a pose every ``substeps + 1``), ``on_road [P]`` their test,
    ``path_on_road(points [..., 2]) -> bool`` the drivable-area test in the same frame."""
    if not start_on_road:
        return CLASSES[0], 0.0
    first = int(np.argmin(on_road))
    coords = project_onto_path(points[first], path_xy)
    d = float(coords.d)
    if bool(coords.beyond_end):
        return CLASSES[1], d
    foot = point_on_path(path_xy, np.clip(coords.s, 0.0, coords.length), np.zeros(()))
    if not bool(path_on_road(foot[None])[0]):
        return CLASSES[2], d
    if on_road[:: substeps + 1].all():
        return CLASSES[3], d
    if abs(d) <= drift_m:
        return CLASSES[6], d
    d0 = float(project_onto_path(np.zeros(2), path_xy).d)
    return (CLASSES[4] if abs(d0) > drift_m else CLASSES[5]), d


def breakdown(
    samples: Sequence[Sample],
    predictions: Sequence[AgentPrediction],
    lane_graphs: dict[str, LaneGraph],
    max_modes: int = 25,
    substeps: int = 4,
    drift_m: float = 1.0,
) -> OffRoadBreakdown:
    """Classify the off-road modes of ``predictions`` (one ``AgentPrediction`` per sample, one mode per path in the
    sample's path order, or several per path one after the other; samples without paths count for the rate but
    are not classified)."""
    out = OffRoadBreakdown()
    for sample, pred in zip(samples, predictions):
        graph = lane_graphs[sample.map_id]

        def on_road(xy: np.ndarray, s: Sample = sample, g: LaneGraph = graph) -> np.ndarray:
            return g.on_road(s.to_world(xy))

        order = np.argsort(-pred.probabilities, kind="stable")[:max_modes]
        pts = densify(pred.trajectories[order, :, :2], substeps)  # [K, P, 2], target frame
        ok = on_road(pts)  # [K, P]
        off = ~ok.all(axis=-1)
        out.samples += 1
        out.offroad_rate_sum += float(off.mean())
        # modes decoded per path, path-major (TRTP with speed_modes > 1 has several); 0: not path modes
        per_path = pred.num_modes // sample.num_paths if sample.num_paths else 0
        has_paths = per_path > 0 and per_path * sample.num_paths == pred.num_modes
        start_ok = bool(on_road(np.zeros((1, 2)))[0])
        for rank, k in enumerate(order, start=1):
            rb, pb = _rank_bin(rank), _prob_bin(float(pred.probabilities[k]))
            is_off = bool(off[rank - 1])
            out.modes[("rank", rb)] += 1
            out.modes[("prob", pb)] += 1
            out.off[("rank", rb)] += is_off
            out.off[("prob", pb)] += is_off
            if not has_paths:
                if is_off:
                    out.classes["no paths (CV)"] += 1
                continue
            path = sample.paths[k // per_path, :, :2].astype(float)
            coords = project_onto_path(pred.trajectories[k, :, :2], path)
            inside = (coords.s >= 0.0) & (coords.s <= coords.length)
            out.lateral.append(np.abs(coords.d[inside]))
            if is_off:
                cls, d = classify_mode(pts[rank - 1], path, ok[rank - 1], on_road, start_ok, drift_m, substeps)
                out.classes[cls] += 1
                out.off_lateral.append(abs(d))
    return out


def markdown(results: dict[str, OffRoadBreakdown]) -> str:
    """One table per view (rank, probability, class, lateral offsets), a column per method."""
    names = list(results)
    lines = ["| view | bin | " + " | ".join(f"{n}: off / modes (share)" for n in names) + " |",
             "| --- | --- | " + " | ".join("---" for _ in names) + " |"]
    lines.append("| all | OffRoadRate | " + " | ".join(f"{r.offroad_rate:.3f}" for r in results.values()) + " |")
    ranks = [("rank", f"{lo}-{hi}" if lo != hi else f"{lo}") for lo, hi in RANK_BINS]
    probs = [("prob", _prob_bin(p)) for p in PROB_BINS[:-1]]
    keys = [k for k in ranks + probs if any(k in r.modes for r in results.values())]
    for key in keys:
        cells = [f"{r.off[key]} / {r.modes[key]} ({r.off[key] / max(r.modes[key], 1):.3f})" for r in results.values()]
        lines.append(f"| {key[0]} | {key[1]} | " + " | ".join(cells) + " |")
    total = {n: max(sum(r.classes.values()), 1) for n, r in results.items()}
    for cls in [*CLASSES, "no paths (CV)"]:
        cells = [f"{r.classes[cls]} ({r.classes[cls] / total[n]:.0%})" for n, r in results.items()]
        lines.append(f"| first off-road point | {cls} | " + " | ".join(cells) + " |")
    for q in (50, 90, 99):
        cells = []
        for r in results.values():
            lat = np.concatenate(r.lateral) if r.lateral else np.zeros(1)
            cells.append(f"{np.percentile(lat, q):.2f} m")
        lines.append(f"| lateral offset from own path, all points | p{q} | " + " | ".join(cells) + " |")
    for q in (50, 90):
        cells = [f"{np.percentile(r.off_lateral, q):.2f} m" if r.off_lateral else "-" for r in results.values()]
        lines.append(f"| lateral offset at first off-road point | p{q} | " + " | ".join(cells) + " |")
    return "\n".join(lines)
