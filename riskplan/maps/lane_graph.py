"""The project's one map type: lanes with centerlines, widths, speed limits and connectivity, plus drivable area.

Every map source (SUMO networks, ScenarioNet scenes, the nuScenes map expansion) is converted into a
``LaneGraph`` by an adapter in this package; prediction, planning, simulation and evaluation only see this type.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property

import networkx as nx
import numpy as np
import shapely
from shapely.geometry import LineString, Point
from shapely.strtree import STRtree

from riskplan.errors import UserError
from riskplan.geometry import wrap_angle


def polyline_headings(points: np.ndarray) -> np.ndarray:
    """Heading (rad, counter-clockwise from +x) at every vertex of a polyline, from its neighbouring segments."""
    d = np.diff(points, axis=0)
    seg = np.arctan2(d[:, 1], d[:, 0])
    if len(seg) == 0:
        return np.zeros(len(points))
    return np.concatenate([seg, seg[-1:]])


def arc_lengths(points: np.ndarray) -> np.ndarray:
    """Cumulative arc length at every vertex of a polyline, starting at 0."""
    return np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(points, axis=0), axis=1))])


LANE_CHANGE_COST_M = 50.0  # route cost of one lane change, as metres driven
LANE_CHANGE_LENGTH_M = 30.0  # distance along the road over which the ego's reference moves to the next lane


@dataclass
class Lane:
    """One lane: a directed centerline polyline with width, speed limit and lane-graph neighbours."""

    id: str
    centerline: np.ndarray  # [P, 2] metres, in driving direction
    width: float = 3.5
    speed_limit: float = 13.9  # m/s
    successors: list[str] = field(default_factory=list)
    predecessors: list[str] = field(default_factory=list)
    is_junction: bool = False
    neighbours: list[str] = field(default_factory=list)  # same-direction lanes beside it (a lane change reaches)

    def __post_init__(self) -> None:
        self.centerline = np.asarray(self.centerline, dtype=float)[:, :2]
        if self.centerline.ndim != 2 or len(self.centerline) < 2:
            raise UserError(f"lane {self.id!r} needs a centerline of at least 2 points")

    @cached_property
    def s(self) -> np.ndarray:
        """Arc length at each centerline vertex."""
        return arc_lengths(self.centerline)

    @property
    def length(self) -> float:
        return float(self.s[-1])

    @cached_property
    def headings(self) -> np.ndarray:
        return polyline_headings(self.centerline)

    @cached_property
    def line(self) -> LineString:
        return LineString(self.centerline)

    def pose_at(self, s: float | np.ndarray) -> np.ndarray:
        """Poses ``[..., 3]`` (x, y, yaw) at arc length ``s`` along the lane (clamped to the lane)."""
        s = np.clip(np.asarray(s, dtype=float), 0.0, self.length)
        x = np.interp(s, self.s, self.centerline[:, 0])
        y = np.interp(s, self.s, self.centerline[:, 1])
        idx = np.clip(np.searchsorted(self.s, s, side="right") - 1, 0, len(self.s) - 2)
        d = self.centerline[idx + 1] - self.centerline[idx]
        yaw = np.arctan2(d[..., 1], d[..., 0])
        return np.stack([x, y, yaw], axis=-1)

    def project(self, x: float, y: float) -> tuple[float, float]:
        """Arc length of the closest centerline point to (x, y) and the distance to it."""
        p = Point(x, y)
        return float(self.line.project(p)), float(self.line.distance(p))


@dataclass
class LaneMatch:
    """A lane near a query pose: where along it, how far from it, and the heading difference."""

    lane_id: str
    s: float
    distance: float
    heading_error: float


class LaneGraph:
    """Lanes keyed by id, their successor graph, and the drivable area.

    ``drivable_area`` defaults to the union of every lane's centerline buffered by half its width; sources that
    know better (map polygons) pass their own.
    """

    def __init__(self, lanes: list[Lane], drivable_area: shapely.Geometry | None = None, name: str = "map"):
        if not lanes:
            raise UserError(f"map {name!r} has no lanes")
        self.name = name
        self.lanes: dict[str, Lane] = {lane.id: lane for lane in lanes}
        self._link_predecessors()
        self._drivable_area = drivable_area

    def _link_predecessors(self) -> None:
        for lane in self.lanes.values():
            lane.successors = [s for s in dict.fromkeys(lane.successors) if s in self.lanes]
        preds: dict[str, list[str]] = {lid: [] for lid in self.lanes}
        for lane in self.lanes.values():
            for succ in lane.successors:
                preds[succ].append(lane.id)
        for lid, lane in self.lanes.items():
            lane.predecessors = list(dict.fromkeys(lane.predecessors + preds[lid]))
            lane.predecessors = [p for p in lane.predecessors if p in self.lanes]

    def __len__(self) -> int:
        return len(self.lanes)

    def __getitem__(self, lane_id: str) -> Lane:
        try:
            return self.lanes[lane_id]
        except KeyError:
            raise UserError(f"map {self.name!r} has no lane {lane_id!r}") from None

    @cached_property
    def graph(self) -> nx.DiGraph:
        """Successor graph; an edge a->b weighs the length of b, so a path's weight is what is driven after a. A lane
        change a->b onto a neighbour weighs ``LANE_CHANGE_COST_M``: routes change lanes only where they must."""
        g = nx.DiGraph()
        for lane in self.lanes.values():
            g.add_node(lane.id)
            for succ in lane.successors:
                g.add_edge(lane.id, succ, weight=self.lanes[succ].length)
            for side in lane.neighbours:
                if side in self.lanes and not g.has_edge(lane.id, side):
                    g.add_edge(lane.id, side, weight=LANE_CHANGE_COST_M)
        return g

    def is_lane_change(self, a: str, b: str) -> bool:
        """Whether the route step ``a -> b`` is a lane change (onto a neighbour) rather than a successor."""
        return b in self[a].neighbours and b not in self[a].successors

    @cached_property
    def drivable_area(self) -> shapely.Geometry:
        if self._drivable_area is not None:
            return self._drivable_area
        return shapely.union_all([lane.line.buffer(lane.width / 2.0, cap_style="flat") for lane in self.lanes.values()])

    @cached_property
    def _prepared_area(self) -> shapely.Geometry:
        area = self.drivable_area
        shapely.prepare(area)
        return area

    @cached_property
    def _tree(self) -> tuple[STRtree, list[str]]:
        ids = list(self.lanes)
        return STRtree([self.lanes[i].line for i in ids]), ids

    @cached_property
    def bounds(self) -> tuple[float, float, float, float]:
        pts = np.concatenate([lane.centerline for lane in self.lanes.values()])
        return float(pts[:, 0].min()), float(pts[:, 1].min()), float(pts[:, 0].max()), float(pts[:, 1].max())

    def on_road(self, points: np.ndarray) -> np.ndarray:
        """Boolean mask: which of ``points [..., 2]`` lie on the drivable area."""
        pts = np.asarray(points, dtype=float)
        flat = pts.reshape(-1, 2)
        mask = shapely.contains_xy(self._prepared_area, flat[:, 0], flat[:, 1])
        return mask.reshape(pts.shape[:-1])

    def lanes_near(
        self, x: float, y: float, yaw: float | None = None, max_distance: float = 3.0, max_heading_error: float = np.pi / 4
    ) -> list[LaneMatch]:
        """Lanes whose centerline passes within ``max_distance`` of (x, y) and, if ``yaw`` is given, whose
        direction there differs from ``yaw`` by at most ``max_heading_error``; closest first."""
        tree, ids = self._tree
        idx = tree.query(Point(x, y), predicate="dwithin", distance=max_distance)
        out: list[LaneMatch] = []
        for i in np.atleast_1d(idx):
            lane = self.lanes[ids[int(i)]]
            s, dist = lane.project(x, y)
            herr = 0.0
            if yaw is not None:
                herr = abs(float(wrap_angle(lane.pose_at(s)[2] - yaw)))
                if herr > max_heading_error:
                    continue
            out.append(LaneMatch(lane.id, s, dist, herr))
        out.sort(key=lambda m: (m.distance + 2.0 * m.heading_error))
        return out

    def nearest_lane(self, x: float, y: float, yaw: float | None = None, max_distance: float = 5.0) -> LaneMatch:
        matches = self.lanes_near(x, y, yaw, max_distance=max_distance)
        if not matches:
            raise UserError(f"no lane of map {self.name!r} within {max_distance} m of ({x:.1f}, {y:.1f})")
        return matches[0]

    def route(self, start_lane: str, goal_lane: str) -> list[str]:
        """A* over the successor graph from ``start_lane`` to ``goal_lane`` (Euclidean heuristic on lane ends)."""
        for lid in (start_lane, goal_lane):
            self[lid]
        goal_end = self.lanes[goal_lane].centerline[-1]

        def heuristic(a: str, _b: str) -> float:
            # Distance from a's end to the goal's end never exceeds the driven length after a (admissible).
            return float(np.linalg.norm(self.lanes[a].centerline[-1] - goal_end))

        try:
            return nx.astar_path(self.graph, start_lane, goal_lane, heuristic=heuristic, weight="weight")
        except nx.NetworkXNoPath:
            raise UserError(f"map {self.name!r}: no route from lane {start_lane!r} to lane {goal_lane!r}") from None

    def route_centerline(self, lane_ids: list[str]) -> np.ndarray:
        """Concatenated centerline ``[P, 2]`` of consecutive lanes, without duplicated joints. A lane change
        ``a -> b`` replaces the centerline of ``a`` by one that moves over to ``b`` (``lane_change_centerline``)."""
        parts = [self[lane_ids[0]].centerline]
        for prev, lid in zip(lane_ids, lane_ids[1:]):
            changing = self.is_lane_change(prev, lid)
            pts = lane_change_centerline(self[prev], self[lid]) if changing else self[lid].centerline
            if changing:
                parts.pop()
            if parts and np.linalg.norm(pts[0] - parts[-1][-1]) < 1e-3:
                pts = pts[1:]
            parts.append(pts)
        return np.concatenate(parts)


def lane_change_centerline(start: Lane, target: Lane, spacing: float = 1.0) -> np.ndarray:
    """A centerline ``[P, 2]`` that begins on ``start`` and ends on ``target`` (two side-by-side lanes of one road,
    sampled at the same fraction of their lengths), moving across over ``LANE_CHANGE_LENGTH_M`` centred on the
    lanes' middle (all of them when shorter) with a quintic smoothstep, whose lateral speed and acceleration are
    zero at both ends of the change."""
    length = min(start.length, target.length)
    u = np.linspace(0.0, 1.0, max(int(np.ceil(length / spacing)) + 1, 2))
    change = min(LANE_CHANGE_LENGTH_M, length)
    begin = (length - change) / 2.0
    w = np.clip((u * length - begin) / change, 0.0, 1.0)
    w = w**3 * (10.0 - 15.0 * w + 6.0 * w**2)
    a = start.pose_at(u * start.length)[:, :2]
    b = target.pose_at(u * target.length)[:, :2]
    return (1.0 - w)[:, None] * a + w[:, None] * b
