"""Map clean-up shared by the data sources: imported maps hold degenerate lanes (zero-length junction lanes in
OpenDRIVE imports, repeated centerline points) that break arc-length arithmetic downstream."""

from __future__ import annotations

import numpy as np

from riskplan.maps.lane_graph import Lane, LaneGraph


def _dedup(points: np.ndarray, eps: float) -> np.ndarray:
    """``points`` without consecutive repeats (closer than ``eps``)."""
    keep = np.concatenate([[True], np.linalg.norm(np.diff(points, axis=0), axis=1) > eps])
    return points[keep]


def clean_lane_graph(graph: LaneGraph, min_length: float = 0.05, eps: float = 1e-4) -> LaneGraph:
    """A copy of ``graph`` without repeated centerline points and without lanes shorter than ``min_length``:
    such a lane is bypassed (each predecessor links straight to each successor). The drivable area is kept."""
    pts = {lid: _dedup(lane.centerline, eps) for lid, lane in graph.lanes.items()}
    short = {lid for lid, p in pts.items() if len(p) < 2 or float(np.linalg.norm(np.diff(p, axis=0), axis=1).sum()) < min_length}
    if not short and all(len(p) == len(graph.lanes[lid].centerline) for lid, p in pts.items()):
        return graph

    def through(lid: str, seen: frozenset[str]) -> list[str]:
        """Successors of ``lid`` with short lanes replaced by their own successors (recursively)."""
        out: list[str] = []
        for s in graph.lanes[lid].successors:
            if s in short:
                if s not in seen:
                    out += through(s, seen | {s})
            else:
                out.append(s)
        return out

    lanes = [
        Lane(
            id=lid,
            centerline=pts[lid],
            width=lane.width,
            speed_limit=lane.speed_limit,
            successors=through(lid, frozenset({lid})),
            is_junction=lane.is_junction,
        )
        for lid, lane in graph.lanes.items()
        if lid not in short
    ]
    return LaneGraph(lanes, drivable_area=graph.drivable_area, name=graph.name)
