"""Build a ``LaneGraph`` from a Lanelet2 map (OSM XML, nodes in lat/lon), e.g. the INTERACTION dataset's maps.

The map is read with the ``lanelet2`` package and projected with UTM from the origin lat = lon = 0 (zone 31), the
frame INTERACTION's tracks are given in. Lanes are the lanelets a vehicle may drive (Lanelet2's vehicle traffic
rules), each with Lanelet2's centreline (midway between its bounds, in the bounds' driving direction); successors
and lane changes (``Lane.neighbours``) come from Lanelet2's routing graph. ``LaneGraph`` has no place for priority
rules, so the right-of-way regulatory elements are returned beside it as ``Lanelet2Map.yields``.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import shapely
from shapely.geometry import Polygon

from riskplan.errors import UserError
from riskplan.maps.lane_graph import Lane, LaneGraph

KMH = 1.0 / 3.6  # lanelet2's Python binding gives speed limits in km/h


@dataclass
class Lanelet2Map:
    """A Lanelet2 map as the project's ``LaneGraph`` plus its priority rules: ``yields[a]`` are the lanes that
    lane ``a`` must give way to (right-of-way regulatory elements; lane ids are lanelet ids as strings)."""

    lane_graph: LaneGraph
    yields: dict[str, list[str]] = field(default_factory=dict)


def _load(path: Path):
    """The lanelet2 map at ``path``, projected with ``UtmProjector(Origin(0, 0))``; unreadable files are a UserError."""
    import lanelet2

    if not path.is_file():
        raise UserError(f"Lanelet2 map not found: {path}")
    projector = lanelet2.projection.UtmProjector(lanelet2.io.Origin(0.0, 0.0))
    try:
        return lanelet2.io.load(str(path), projector)
    except RuntimeError as exc:
        reason = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        raise UserError(f"{path} is not a readable Lanelet2 map (OSM XML): {reason}") from None


def _centerline(lanelet) -> np.ndarray:
    """Lanelet2's centreline ``[P, 2]`` (m) with repeated points dropped."""
    pts = np.array([(p.x, p.y) for p in lanelet.centerline], dtype=float)
    keep = np.concatenate([[True], np.linalg.norm(np.diff(pts, axis=0), axis=1) > 1e-6])
    return pts[keep]


def _polygon(lanelet) -> Polygon:
    """The lanelet's area: left bound, then the right bound reversed (repaired if self-intersecting)."""
    return shapely.make_valid(Polygon([(p.x, p.y) for p in lanelet.polygon2d()]))


def load_lanelet2_map(path: str | Path, name: str | None = None) -> Lanelet2Map:
    """The lane graph (named ``name``, default the file's stem) and right-of-way rules of the Lanelet2 map at ``path``.

    Width is the lanelet's area over its centreline length; the speed limit is the traffic rules' one. A file that
    is not OSM XML, or holds no lanelet a vehicle may drive, is a UserError."""
    import lanelet2

    path = Path(path)
    name = name or path.stem
    lanelet_map = _load(path)
    rules = lanelet2.traffic_rules.create(
        lanelet2.traffic_rules.Locations.Germany, lanelet2.traffic_rules.Participants.Vehicle
    )
    drivable = [ll for ll in lanelet_map.laneletLayer if rules.canPass(ll)]
    if not drivable:
        raise UserError(f"{path} is not a Lanelet2 map: it has no lanelet relations a vehicle may drive")
    routing = lanelet2.routing.RoutingGraph(lanelet_map, rules)
    lanes, area = [], []
    for ll in sorted(drivable, key=lambda ll: ll.id):
        centerline = _centerline(ll)
        if len(centerline) < 2:
            continue
        poly = _polygon(ll)
        length = float(np.linalg.norm(np.diff(centerline, axis=0), axis=1).sum())
        changes = [side for side in (routing.left(ll), routing.right(ll)) if side is not None]
        lanes.append(
            Lane(
                id=str(ll.id),
                centerline=centerline,
                width=poly.area / length if length > 1.0 else 3.5,
                speed_limit=float(rules.speedLimit(ll).speedLimit) * KMH,
                successors=[str(s.id) for s in routing.following(ll)],
                neighbours=[str(s.id) for s in changes],
            )
        )
        area.append(poly)
    if not lanes:
        raise UserError(f"{path}: no lanelet has a centreline of two distinct points")
    graph = LaneGraph(lanes, drivable_area=shapely.union_all([p.buffer(0.05) for p in area]), name=name)
    return Lanelet2Map(graph, _yields(lanelet_map, graph))


def _yields(lanelet_map, graph: LaneGraph) -> dict[str, list[str]]:
    """Lane id -> ids of the lanes it must give way to, from every right-of-way regulatory element."""
    import lanelet2

    out: dict[str, list[str]] = {}
    for reg in lanelet_map.regulatoryElementLayer:
        if not isinstance(reg, lanelet2.core.RightOfWay):
            continue
        priority = [str(ll.id) for ll in reg.rightOfWayLanelets() if str(ll.id) in graph.lanes]
        for ll in reg.yieldLanelets():
            if str(ll.id) in graph.lanes:
                lanes = out.setdefault(str(ll.id), [])
                lanes.extend(p for p in priority if p not in lanes)
    return {lid: sorted(ids) for lid, ids in sorted(out.items())}
