"""Scenario builder: a scenario folder (net + ``scenario.yaml``) from any road network, a junction and a manoeuvre.

The ego approaches ``junction`` and makes the manoeuvre (``left``, ``right``, ``straight``, or ``merge``: from a
minor road into the main road, whichever way it turns); the builder finds its approach and exit lanes in the net
(SUMO connections and their right of way), every approach whose paths cross or merge with the ego's inside the
junction (the conflict points: where the route centerlines meet), and places one traffic group on each, timed to
reach its conflict point when the ego does, with the paper's rule-breaking behaviour (right of way ignored, leaders
ignored half the time).
The timing comes from lone SUMO runs of the ego and of a vehicle on each route (SUMO's driver slows for curves and
junctions, which distance over speed leaves out); traffic drives at 75-100 % of its lane's limit and departs within
a 2.5 s window, so the seed decides who comes first.
"""

from __future__ import annotations

import math
import tempfile
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path
from typing import Literal

import numpy as np
import sumolib
import yaml
from pydantic import Field
from shapely.geometry import LineString, Point

from riskplan.config import StrictModel
from riskplan.errors import UserError
from riskplan.maps.lane_graph import LaneGraph
from riskplan.maps.sumo_adapter import edge_of, load_sumo_net, route_edges
from riskplan.sim.scenario import SCENARIO_FILE, load_scenario
from riskplan.sumo import start_sumo
from riskplan.sumo.netconvert import convert_network

Manoeuvre = Literal["left", "right", "straight", "merge"]
# SUMO connection directions per manoeuvre (l/r: turn, L/R: partial turn, s: straight).
# A merge is a minor road joining a major one whichever way it turns into it (a slip road joins straight).
DIRECTIONS: dict[str, tuple[str, ...]] = {"left": ("l", "L"), "right": ("r", "R"), "straight": ("s",),
                                          "merge": ("r", "R", "l", "L", "s")}  # fmt: skip
MINOR_LINKS = ("m", "=")  # SUMO link states of a connection that must yield (minor, equal)


class BuilderOptions(StrictModel):
    """How the builder places the ego and its traffic (all distances in metres, speeds in m/s)."""

    approach_m: float = Field(30.0, gt=5.0, description="ego front bumper this far before the junction")
    ego_speed: float = Field(6.0, ge=0.0, description="ego start speed")
    ego_max_speed: float = Field(10.0, gt=0.0)
    goal_m: float = Field(15.0, gt=0.0, description="goal this far into the exit lane (less on a short exit)")
    meet_window_s: tuple[float, float] = Field((-1.5, 1.0), description="traffic reaches its conflict point this "
                                               "much before (-) / after (+) the ego's free-flow arrival")
    speed_fraction: tuple[float, float] = (0.75, 1.0)
    max_traffic_speed: float = 14.0
    vehicles_per_approach: int = Field(1, ge=1, description="2 or more: a platoon per approach (dense variants)")
    time_limit: float = Field(25.0, gt=0.0)


@dataclass(frozen=True)
class Conflict:
    """Where one route of another approach meets the ego's route: ``point`` (x, y), the ego's distance to it along
    its route from its start (m), the other route's distance to it from its approach edge's start (m), and whether
    that approach has right of way over the ego there."""

    approach: str
    exit: str
    point: tuple[float, float]
    ego_distance: float
    other_distance: float
    priority: bool


def meeting_point(ego_line: LineString, other_line: LineString) -> tuple[float, float] | None:
    """The first point along ``ego_line`` where ``other_line`` crosses or joins it (None if they never meet)."""
    meet = ego_line.intersection(other_line)
    if meet.is_empty:
        return None
    coords = [c for g in getattr(meet, "geoms", [meet]) for c in g.coords]
    first = min(coords, key=lambda c: ego_line.project(Point(c)))
    return float(first[0]), float(first[1])


def platoon_spacing(longest_m: float, count: int) -> tuple[float, float] | None:
    """The spacing range (m, front to front) of a platoon of ``count`` vehicles whose longest edge to start on is
    ``longest_m`` long: ``PLATOON_SPACING_M``, or where no edge holds that, a lower top (to the centimetre, 10 cm
    to spare) down to ``PLATOON_SPACING_M[0]``; None when even that does not fit."""
    if count == 1 or PLATOON_SPACING_M[1] * (count - 1) <= longest_m - 1.0:
        return PLATOON_SPACING_M
    top = math.floor((longest_m - 1.1) / (count - 1) * 100.0) / 100.0
    return (PLATOON_SPACING_M[0], top) if top >= PLATOON_SPACING_M[0] else None


def platoon_start(lengths: list[float], pos: float, platoon: float) -> tuple[int | None, float]:
    """Where a platoon starts on a chain of edges (``lengths`` in m, in driving order): the index of its first edge
    and its first vehicle's position on it (m), ideally ``pos`` m from the chain's start with the others up to
    ``platoon`` m behind it. Every vehicle of a traffic group starts on the group's first edge, so when the edge at
    ``pos`` cannot also hold the vehicles behind, the platoon starts at the end (1 m before it) of the nearest
    earlier edge that holds it whole; failing that, as far back as it fits on the nearest later edge (early: the
    timing then delays its departure); (None, 0.0) when no edge holds it."""
    start = 0.0
    starts = []
    for length in lengths:
        starts.append(start)
        start += length
    for i in reversed(range(len(lengths))):
        if i > 0 and starts[i] >= pos:  # the edge begins at or past the ideal position
            continue
        at = min(pos - starts[i], lengths[i] - 1.0)
        if at >= platoon:
            return i, float(at)
    for i, length in enumerate(lengths):
        if length - 1.0 >= platoon and starts[i] + platoon >= pos:
            return i, float(platoon)
    return None, 0.0


def lane_route_for_edges(lane_graph: LaneGraph, edges: list[str]) -> list[str]:
    """The shortest lane route whose normal lanes run along ``edges`` (SUMO edge ids), any start and end lane."""
    starts = [lid for lid in lane_graph.lanes if edge_of(lid) == edges[0]]
    ends = [lid for lid in lane_graph.lanes if edge_of(lid) == edges[-1]]
    best: list[str] | None = None
    for start in starts:
        for end in ends:
            try:
                lanes = lane_graph.route(start, end)
            except UserError:
                continue
            if route_edges(lanes) == list(edges) and (best is None or len(lanes) < len(best)):
                best = lanes
    if best is None:
        raise UserError(f"map {lane_graph.name!r}: no lane route along edges {edges}")
    return best


PLATOON_SPACING_M = (18.0, 28.0)  # front-to-front distance between the vehicles of a platoon
PLATOON_LOOKBACK_M = 150.0  # how much farther upstream a platoon may start when the edges there are too short
ARRIVAL_RADIUS_M = 2.5  # a vehicle "reaches" a conflict point when its front bumper comes this close
PROBE_STEP_S = 0.05  # SUMO step of the lone arrival-time runs
PROBE_FLAGS = ("--no-step-log", "true", "--no-warnings", "true", "--duration-log.disable", "true")


def lone_arrival_time(net_path: Path, edges: list[str], depart_pos: float, start_speed: float, point: tuple[float, float],
                      speed_factor: float = 1.0, max_speed: float = 55.0, accel: float = 2.6,
                      horizon_s: float = 60.0) -> float | None:
    """Seconds until one vehicle alone on the net, driven by SUMO (route ``edges``, departing at ``depart_pos`` m
    on the first edge at ``start_speed``; desired speed ``speed_factor`` x each lane's limit, at most ``max_speed``
    m/s, as the scenario's traffic drives), brings its front bumper within ``ARRIVAL_RADIUS_M`` of ``point``; None
    if it never does. SUMO's driver slows for curves and junctions, which distance over speed leaves out."""
    import libsumo

    root = ET.Element("routes")
    ET.SubElement(root, "vType", id="probe", accel=f"{accel}", decel="4.5", sigma="0", maxSpeed=f"{max_speed:.3f}",
                  speedDev="0", speedFactor=f"{speed_factor:.4f}")  # fmt: skip
    vehicle = ET.SubElement(root, "vehicle", id="probe", type="probe", depart="0", departPos=f"{depart_pos:.2f}",
                            departSpeed=f"{start_speed:.2f}", departLane="best", insertionChecks="collision")  # fmt: skip
    ET.SubElement(vehicle, "route", edges=" ".join(edges))
    with tempfile.TemporaryDirectory(prefix="riskplan_builder_") as tmp:
        routes = Path(tmp) / "probe.rou.xml"
        routes.write_text(ET.tostring(root, encoding="unicode"))
        start_sumo(net_path, PROBE_STEP_S, routes, flags=PROBE_FLAGS)
        try:
            libsumo.simulationStep()
            while libsumo.simulation.getTime() < horizon_s and "probe" in libsumo.vehicle.getIDList():
                x, y = libsumo.vehicle.getPosition("probe")
                if np.hypot(x - point[0], y - point[1]) <= ARRIVAL_RADIUS_M:
                    return float(libsumo.simulation.getTime())
                libsumo.simulationStep()
        finally:
            libsumo.close()
    return None


MIN_APPROACH_M = 5.0  # an ego approach shorter than this cannot hold the car (4.5 m) before the junction


@dataclass(frozen=True)
class EgoStart:
    """The ego's start: the edges from its start edge to the junction, its start lane and its front bumper's
    position on that lane (m)."""

    edges: list[str]
    lane: str
    pos: float


@dataclass(frozen=True)
class JunctionSummary:
    """A junction the builder can build on: SUMO node id, position (m, net frame), the edges arriving at it and
    the manoeuvres it builds there (``ScenarioBuilder.manoeuvres``)."""

    id: str
    x: float
    y: float
    approaches: tuple[str, ...]
    manoeuvres: tuple[str, ...]


class ScenarioBuilder:
    """Builds scenarios on one SUMO net (``net_path``, already converted)."""

    def __init__(self, net_path: Path, options: BuilderOptions | None = None):
        self.net_path = Path(net_path)
        self.options = options or BuilderOptions()
        try:
            self.net = sumolib.net.readNet(str(self.net_path), withInternal=True)
        except Exception as exc:  # sumolib raises bare parse errors
            raise UserError(f"could not read SUMO network {self.net_path}: {exc}") from exc
        self.lane_graph = load_sumo_net(self.net_path)

    # ----- the junction and the ego ---------------------------------------------------------------------------
    def junctions(self) -> list[JunctionSummary]:
        """Every junction of the net where three or more roads meet, without traffic lights, that allows some
        manoeuvre; sorted by id."""
        out = []
        for node in sorted(self.net.getNodes(), key=lambda n: n.getID()):
            if len(self._roads(node)) < 3 or node.getType().startswith("traffic_light"):
                continue
            manoeuvres = self.manoeuvres(node)
            if manoeuvres:
                x, y = node.getCoord()[:2]
                approaches = tuple(sorted(e.getID() for e in self._incoming(node)))
                out.append(JunctionSummary(node.getID(), float(x), float(y), approaches, tuple(manoeuvres)))
        return out

    def manoeuvres(self, node) -> tuple[str, ...]:
        """The manoeuvres ``scenario new`` builds at ``node`` without ``--approach``: the ego's connection for it
        exists (``ego_connection``), its approach holds the ego (``ego_start``) and another approach's path meets
        it inside the junction (``conflicts``)."""
        out = []
        for manoeuvre in DIRECTIONS:
            try:
                conn = self.ego_connection(node, manoeuvre)  # type: ignore[arg-type]
                self.ego_start(conn)
                lanes = self.lane_graph.route(conn.getFromLane().getID(), conn.getToLane().getID())
            except UserError:
                continue
            if self.conflicts(node, conn, LineString(self.lane_graph.route_centerline(lanes)), 0.0):
                out.append(manoeuvre)
        return tuple(out)

    def junction(self, junction_id: str):
        """The SUMO node ``junction_id`` (a junction with at least three roads, without traffic lights)."""
        if not self.net.hasNode(junction_id):
            known = sorted(n.getID() for n in self.net.getNodes() if len(self._roads(n)) >= 3)
            raise UserError(f"unknown junction {junction_id!r} in {self.net_path.name}; junctions with 3+ roads: "
                            f"{', '.join(known[:20])}{' ...' if len(known) > 20 else ''}")
        node = self.net.getNode(junction_id)
        if node.getType().startswith("traffic_light"):
            raise UserError(f"junction {junction_id!r} has traffic lights: import the map from OpenDRIVE with "
                            "`riskplan scenario new --map <town>.xodr` (lights switched off)")
        return node

    @staticmethod
    def _connections(node) -> list:
        """Connections through ``node`` between normal edges (SUMO also lists those of its internal lanes)."""
        return [c for c in node.getConnections()
                if c.getFrom().getFunction() != "internal" and c.getTo().getFunction() != "internal"]

    @staticmethod
    def _roads(node) -> set[str]:
        """The nodes ``node`` has roads to or from: one per road meeting there, whichever ways it runs."""
        edges = [e for e in (*node.getIncoming(), *node.getOutgoing()) if e.getFunction() != "internal"]
        return {(e.getFromNode() if e.getToNode() is node else e.getToNode()).getID() for e in edges}

    @staticmethod
    def _incoming(node) -> list:
        return [e for e in node.getIncoming() if e.getFunction() != "internal" and e.allows("passenger")]

    def ego_connection(self, node, manoeuvre: Manoeuvre, approach: str | None = None):
        """The connection through ``node`` the ego takes: the manoeuvre's direction, for ``merge`` one that yields
        onto the road with the highest priority; from ``approach`` if given, else from the longest approach."""
        candidates = []
        for conn in self._connections(node):
            from_edge, to_edge = conn.getFrom(), conn.getTo()
            if conn.getDirection() not in DIRECTIONS[manoeuvre] or not conn.getFromLane().allows("passenger"):
                continue
            if approach is not None and from_edge.getID() != approach:
                continue
            if manoeuvre == "merge" and (conn.getState() not in MINOR_LINKS
                                         or to_edge.getPriority() < from_edge.getPriority()):
                continue
            candidates.append(conn)
        if not candidates:
            where = f" from edge {approach!r}" if approach else ""
            raise UserError(f"junction {node.getID()!r} allows no {manoeuvre} manoeuvre{where} "
                            f"(directions there: {sorted({c.getDirection() for c in self._connections(node)})})")
        rank = {d: i for i, d in enumerate(DIRECTIONS[manoeuvre])}
        return min(candidates, key=lambda c: (rank[c.getDirection()], -c.getFrom().getLength(),
                                              c.getFromLane().getIndex()))

    def _upstream(self, edge, need_m: float, lane_index: int) -> tuple[list, list[int]]:
        """Edges leading straight into ``edge`` (oldest first, ``edge`` last) until they hold ``need_m`` metres
        (or the road ends), and the lane index on each of them that leads to ``lane_index`` on ``edge``."""
        chain, lanes, total = [edge], [lane_index], edge.getLength()
        while total < need_m:
            feeders = []
            for from_edge, conns in chain[0].getIncoming().items():
                if from_edge.getFunction() == "internal" or from_edge in chain:
                    continue
                for conn in conns:
                    if conn.getToLane().getIndex() == lanes[0] and conn.getDirection() in ("s", "R", "L"):
                        feeders.append((from_edge, conn.getFromLane().getIndex()))
            if not feeders:
                break
            from_edge, lane_index = feeders[0]
            chain.insert(0, from_edge)
            lanes.insert(0, lane_index)
            total += from_edge.getLength()
        return chain, lanes

    def ego_start(self, conn) -> EgoStart:
        """Where the ego starts before taking ``conn``: its front bumper ``approach_m`` before the junction, on
        whichever edge of its approach that point lies, or 1 m into the approach where the road begins closer.
        A UserError when the approach cannot hold the ego."""
        chain, lanes = self._upstream(conn.getFrom(), self.options.approach_m + 5.0, conn.getFromLane().getIndex())
        starts = np.concatenate([[0.0], np.cumsum([e.getLength() for e in chain])])
        if starts[-1] < MIN_APPROACH_M:
            raise UserError(f"junction {conn.getFrom().getToNode().getID()!r}: the ego's approach "
                            f"{' -> '.join(e.getID() for e in chain)} is {starts[-1]:.1f} m long (no edge leads "
                            f"straight into it), too short to hold the ego ({MIN_APPROACH_M:.0f} m); pick another "
                            "--approach or junction")  # fmt: skip
        front = max(starts[-1] - self.options.approach_m, 1.0)  # m from the approach's start
        first = int(np.searchsorted(starts, front, side="right")) - 1
        return EgoStart([e.getID() for e in chain[first:]], f"{chain[first].getID()}_{lanes[first]}",
                        float(front - starts[first]))

    # ----- conflicts ------------------------------------------------------------------------------------------
    def conflicts(self, node, ego_conn, ego_line: LineString, ego_start_s: float) -> list[Conflict]:
        """Every connection of another approach through ``node`` whose route meets the ego's route ``ego_line``
        (its centerline; the ego starts ``ego_start_s`` m along it)."""
        ego_minor = ego_conn.getState() in MINOR_LINKS
        out = []
        for conn in self._connections(node):
            from_edge, to_edge = conn.getFrom(), conn.getTo()
            if from_edge.getID() == ego_conn.getFrom().getID() or conn.getDirection() == "t":
                continue
            if not conn.getFromLane().allows("passenger"):
                continue
            lanes = self.lane_graph.route(conn.getFromLane().getID(), conn.getToLane().getID())
            line = LineString(self.lane_graph.route_centerline(lanes))
            point = meeting_point(ego_line, line)
            if point is None:
                continue
            out.append(Conflict(
                approach=from_edge.getID(), exit=to_edge.getID(), point=point,
                ego_distance=float(ego_line.project(Point(point)) - ego_start_s),
                other_distance=float(line.project(Point(point))),
                priority=ego_minor and conn.getState() not in MINOR_LINKS,
            ))  # fmt: skip
        return out

    # ----- the scenario ---------------------------------------------------------------------------------------
    def build(self, junction_id: str, manoeuvre: Manoeuvre, approach: str | None = None) -> tuple[dict, list[Conflict]]:
        """The scenario (a ``scenario.yaml`` mapping, net named ``self.net_path.name``) and its conflicts."""
        opt = self.options
        node = self.junction(junction_id)
        conn = self.ego_connection(node, manoeuvre, approach)
        start = self.ego_start(conn)
        exit_lane = conn.getToLane()
        goal_distance = float(min(opt.goal_m, exit_lane.getLength() - 1.0))
        try:
            ego_lanes = self.lane_graph.route(start.lane, exit_lane.getID())
        except UserError:
            raise UserError(f"junction {junction_id!r}: the {manoeuvre} manoeuvre from {start.lane!r} has no lane "
                            f"route to {exit_lane.getID()!r}") from None
        ego_line = LineString(self.lane_graph.route_centerline(ego_lanes))
        start_s = ego_line.project(Point(self.lane_graph[start.lane].pose_at(start.pos)[:2]))
        conflicts = self.conflicts(node, conn, ego_line, start_s)
        if not conflicts:
            raise UserError(f"junction {junction_id!r}: no other approach meets the ego's {manoeuvre} path, so there "
                            "is no interaction to build a scenario from")
        traffic = [self._group(approach_id, [c for c in conflicts if c.approach == approach_id], start,
                               conn.getTo().getID())
                   for approach_id in dict.fromkeys(c.approach for c in conflicts)]  # fmt: skip
        direction = conn.getDirection()
        scenario = {
            "description": f"ego from {conn.getFrom().getID()} makes a {manoeuvre} ({direction}) at junction "
                           f"{junction_id} into {conn.getTo().getID()}; traffic from {len(traffic)} approaches meets it",
            "net": self.net_path.name,
            "ego": {"lane": start.lane, "pos": round(start.pos, 2), "speed": opt.ego_speed,
                    "max_speed": opt.ego_max_speed},
            "goal": {"lane": exit_lane.getID(), "distance": round(goal_distance, 2)},
            "time_limit": opt.time_limit,
            "behaviour": {"p_ignore_leader": 0.5, "p_ignore_right_of_way": 1.0},
            "traffic": traffic,
        }  # fmt: skip
        return scenario, conflicts

    def _group(self, approach_id: str, conflicts: list[Conflict], ego: EgoStart, ego_exit: str) -> dict:
        """One traffic group on an approach: its conflicting routes, a fixed depart position and a depart-time
        range such that a vehicle at the middle of the speed range reaches the group's first conflict point
        within ``meet_window_s`` of the ego (both arrival times from lone SUMO runs, ``lone_arrival_time``;
        the ego from its start ``ego`` into the edge ``ego_exit``). Platoons (``vehicles_per_approach`` > 1) start
        behind the first vehicle on the same edge, an earlier one where that is too short (``platoon_start``),
        closer together where no edge holds them at the usual spacing (``platoon_spacing``)."""
        opt = self.options
        approach = self.net.getEdge(approach_id)
        v_lo, v_hi = (min(f * approach.getSpeed(), opt.max_traffic_speed) for f in opt.speed_fraction)
        v_mid = 0.5 * (v_lo + v_hi)
        first = min(conflicts, key=lambda c: c.ego_distance)
        ego_t = lone_arrival_time(self.net_path, [*ego.edges, ego_exit], ego.pos, opt.ego_speed, first.point,
                                  max_speed=opt.ego_max_speed, accel=3.0)
        if ego_t is None:  # the ego's conflict point is on its route: only a broken net gets here
            raise UserError(f"the ego never reaches its conflict point with {approach_id!r} in a lone SUMO run")
        earliest = max(ego_t + opt.meet_window_s[0], 0.0)
        count = opt.vehicles_per_approach
        platoon = PLATOON_SPACING_M[1] * (count - 1)
        need = v_mid * earliest + platoon - first.other_distance + approach.getLength()
        chain, _ = self._upstream(approach, need + (PLATOON_LOOKBACK_M if platoon else 0.0), 0)
        lengths = [e.getLength() for e in chain]
        spacing = platoon_spacing(max(lengths), count)
        if spacing is None:
            raise UserError(
                f"approach {approach_id!r}: no edge on it or up to {PLATOON_LOOKBACK_M:.0f} m before it holds a "
                f"platoon of {count} vehicles (every vehicle on its first edge, {PLATOON_SPACING_M[0]:.0f} m apart "
                f"or more; the longest edge there is {max(lengths):.1f} m): use fewer --vehicles")
        # the span the platoon needs; 1 cm more with a tightened spacing, which is no round number
        platoon = spacing[1] * (count - 1) + (0.0 if spacing == PLATOON_SPACING_M else 0.01)
        starts = np.concatenate([[0.0], np.cumsum(lengths)])
        pos = float(starts[-2]) + first.other_distance - v_mid * earliest  # ideal, m from the chain's start
        for attempt in range(3):  # SUMO's driver slows where distance over speed does not: move up if late
            first_edge, at = platoon_start(lengths, max(pos, platoon), platoon)  # the longest edge holds it
            edges = [e.getID() for e in chain[first_edge:-1]] + [approach_id]
            factor = v_mid / self.net.getEdge(edges[0]).getSpeed()  # as the route file sets it (traffic.py)
            arrival = lone_arrival_time(self.net_path, [*edges, first.exit], at, v_mid, first.point, factor)
            if arrival is None or arrival <= earliest + 0.1 or attempt == 2:
                break
            pos = float(starts[first_edge]) + at + (arrival - earliest) * v_mid
        delay = max(earliest - (arrival if arrival is not None else earliest), 0.0)
        window = opt.meet_window_s[1] - opt.meet_window_s[0]
        routes = [{"edges": [*edges, exit_id], "probability": 1.0} for exit_id in dict.fromkeys(c.exit for c in conflicts)]
        group = {
            "name": f"from_{approach_id}".replace("-", "m"),
            "routes": routes,
            "depart_time": [round(delay, 2), round(delay + window, 2)],
            "depart_pos": [round(at, 2), round(at, 2)],
            "speed": [round(v_lo, 2), round(v_hi, 2)],
            "depart_lane": "best",
        }
        if count > 1:
            group.update({"count": count, "spacing": list(spacing)})
        return group


def write_scenario(source_map: Path, out_dir: Path, junction: str, manoeuvre: Manoeuvre, approach: str | None = None,
                   options: BuilderOptions | None = None) -> Path:
    """Convert ``source_map`` (.xodr or .net.xml) into ``out_dir/<name>.net.xml``, build the scenario and write
    ``out_dir/scenario.yaml`` (validated by loading it); returns the yaml's path. Nothing is left behind on error."""
    out_dir = Path(out_dir)
    if (out_dir / SCENARIO_FILE).exists():
        raise UserError(f"{out_dir / SCENARIO_FILE} exists: pick another --out or delete it")
    created = not out_dir.exists()
    out_dir.mkdir(parents=True, exist_ok=True)
    net = out_dir / f"{out_dir.name}.net.xml"
    try:
        convert_network(source_map, net)
        builder = ScenarioBuilder(net, options)
        scenario, conflicts = builder.build(junction, manoeuvre, approach)
        header = (f"# Built by `riskplan scenario new` from {Path(source_map).name}, junction {junction}, manoeuvre "
                  f"{manoeuvre}.\n# Conflict points (x, y; ego metres to it; approach with right of way over the "
                  "ego):\n" + "".join(f"#   {c.approach} -> {c.exit}: ({c.point[0]:.1f}, {c.point[1]:.1f}), "
                                      f"{c.ego_distance:.1f} m{', priority' if c.priority else ''}\n"
                                      for c in conflicts))  # fmt: skip
        path = out_dir / SCENARIO_FILE
        path.write_text(header + yaml.safe_dump(scenario, sort_keys=False, default_flow_style=None, width=118))
        load_scenario(path)
    except BaseException:
        for leftover in (out_dir / SCENARIO_FILE, net):
            leftover.unlink(missing_ok=True)
        if created:
            out_dir.rmdir()
        raise
    return path
