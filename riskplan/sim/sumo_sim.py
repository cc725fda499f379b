"""Closed-loop simulation: SUMO traffic in-process (libsumo, synchronous, ``spec.dt`` per step) around an ego that
we integrate ourselves with the kinematic bicycle and place in SUMO each step so that traffic sees and reacts to it.

Conventions: our states use the ego's rear axle (planner state) or box centres (other vehicles), yaw in radians
counter-clockwise from +x. SUMO positions are FRONT bumper centres and angles degrees clockwise from north; the
conversions are ``riskplan.sumo``'s. libsumo is a process-wide singleton: one ``SumoSimulation`` at a time.
"""

from __future__ import annotations

import tempfile
from dataclasses import replace
from pathlib import Path

import libsumo
import numpy as np
from shapely.geometry import LineString, Point

from riskplan.data.kinematics import RATE_WINDOW_S
from riskplan.errors import UserError
from riskplan.geometry import offset_along, wrap_angle
from riskplan.maps.lane_graph import LaneGraph, arc_lengths
from riskplan.maps.reference_path import ReferencePath, project_on_polyline
from riskplan.maps.sumo_adapter import load_sumo_net, route_edges
from riskplan.planning.bicycle import rk4_step
from riskplan.prediction.base import Scene
from riskplan.sim.collision import Collision, VehicleBox, find_collision
from riskplan.sim.ego_controller import EGO_CONTROLLERS, EgoController
from riskplan.sim.fault import RightOfWay, classify_collision
from riskplan.sim.scenario import ScenarioSpec
from riskplan.sim.traffic import (
    EGO_ID,
    INSERTION_TOLERANCE_S,
    Insertion,
    TrafficVehicle,
    draw_traffic,
    route_file_xml,
)
from riskplan.sim.world import StepResult, feasible_control, observed_track
from riskplan.sumo import (
    start_sumo,
    sumo_angle,
    vehicle_size,
    vehicle_state,
    yaw_from_sumo,
)

SPEED_MODE_DEFAULT = 31  # every check on: safe speed, max accel/decel, right of way, red lights
SAFE_SPEED_BIT = 1  # keep a safe speed w.r.t. leaders and junction foes
RIGHT_OF_WAY_BIT = 8  # yield to foes approaching the junction (vehicles already on it are respected anyway)
REFERENCE_BACKOFF = 5.0  # the reference path starts this many metres behind the ego's rear axle
MAX_HISTORY_S = 10.0
LEADER_LOOKAHEAD = 100.0  # m: how far ahead a vehicle looks for the ego as its leader
ARRIVAL_MARGIN = 1.0  # m: the SUMO driver's route runs on at least this far past its front bumper at the goal
# SUMO options of an episode beyond net, routes, step and seed: SUMO's own collision handling and teleporting off
# (our collision check judges contacts), no logs.
EPISODE_FLAGS = ("--collision.action", "none", "--time-to-teleport", "-1", "--no-step-log", "true", "--no-warnings",
                 "true", "--duration-log.disable", "true")


def lanes_beyond(lane_graph: LaneGraph, lane_id: str, length: float) -> list[str]:
    """The lanes after ``lane_id``, straightest on at every fork, until they add ``length`` m or more (fewer where
    the road ends; none for ``length <= 0``)."""
    lanes, lane, added = [], lane_graph[lane_id], 0.0
    while added < length and lane.successors:
        yaw = lane.pose_at(lane.length)[2]
        lane = min((lane_graph[lid] for lid in lane.successors),
                   key=lambda nxt: abs(float(wrap_angle(nxt.pose_at(nxt.length)[2] - yaw))))
        lanes.append(lane.id)
        added += lane.length
    return lanes


class TrackHistory:
    """The last ``capacity`` rows ``[t, ...]`` of one vehicle, in time order, in one array (appended every step and
    sliced by time for every prediction: no per-row Python)."""

    def __init__(self, capacity: int, columns: int):
        self.capacity, self._rows, self._n = capacity, np.empty((2 * capacity, columns)), 0

    def append(self, row: list[float]) -> None:
        if self._n == len(self._rows):  # full: keep the newest rows at the front
            self._rows[: self.capacity - 1] = self._rows[self._n - self.capacity + 1 : self._n]
            self._n = self.capacity - 1
        self._rows[self._n] = row
        self._n += 1

    def since(self, t0: float) -> np.ndarray:
        """A copy of the kept rows with ``t >= t0``."""
        kept = self._rows[max(0, self._n - self.capacity) : self._n]
        return kept[np.searchsorted(kept[:, 0], t0, side="left") :].copy()


class SumoSimulation:
    """One episode of ``spec`` with traffic drawn from ``seed``; use as a context manager or call ``close()``.

    Attributes for the planner: ``lane_graph``, ``ego_route`` (lane ids, A*), ``reference`` (starts
    ``REFERENCE_BACKOFF`` m behind the ego), ``goal_theta``, ``speed_limit(theta)``, ``wheelbase``, ``ego_length``,
    ``ego_width``, ``dt``, ``t``; ``traffic`` lists the drawn vehicles (for records). Additions beyond the agreed
    API: ``progress()`` (the ego's arc length along the reference), ``control_bounds`` / ``state_bounds``.
    """

    _open: "SumoSimulation | None" = None

    def __init__(self, spec: ScenarioSpec, seed: int, ego_controller: EgoController = "planner"):
        """``ego_controller`` (``riskplan.sim.ego_controller``): ``sumo``: SUMO's own car-following and junction
        model drives the ego on its route (the human-driver reference) and ``step`` ignores the control;
        ``planner``: our bicycle applies it."""
        if ego_controller not in EGO_CONTROLLERS:
            raise ValueError(f"ego_controller {ego_controller!r}: choose one of {', '.join(EGO_CONTROLLERS)}")
        if SumoSimulation._open is not None:
            raise RuntimeError("another SumoSimulation is still open (libsumo runs one at a time): close it first")
        self.spec, self.seed, self.dt = spec, int(seed), float(spec.dt)
        self.ego_controller = ego_controller
        self.sumo_drives_ego = ego_controller == "sumo"
        ego = spec.ego
        self.wheelbase, self.ego_length, self.ego_width = ego.wheelbase, ego.length, ego.width
        self.lane_graph = load_sumo_net(spec.net_path)
        self.ego_route = self.lane_graph.route(ego.lane, spec.goal.lane)
        start_lane = self.lane_graph[ego.lane]
        front_s = ego.pos if ego.pos >= 0 else start_lane.length + ego.pos
        fx, fy, yaw = start_lane.pose_at(front_s)
        back = ego.length - ego.rear_overhang
        self._state = np.array([*offset_along(fx, fy, yaw, -back), yaw, 0.0, ego.speed])
        self._build_reference()
        self._ego_edges = tuple(route_edges(self.ego_route))
        self.traffic = draw_traffic(spec, self.seed)
        self._plans = {v.id: v for v in self.traffic}
        self._inserted: dict[str, float] = {}  # vehicle id -> episode time SUMO inserted it
        self._overridden: set[str] = set()  # vehicles currently driven by a commanded speed
        self._configured: set[str] = set()  # vehicles whose base speed mode is set
        self._history: dict[str, TrackHistory] = {}
        self._sizes: dict[str, tuple[float, float]] = {EGO_ID: (ego.length, ego.width)}
        self._boxes: list[VehicleBox] = []
        self._theta: float | None = None
        self._theta = self.progress()
        self._tmp = tempfile.TemporaryDirectory(prefix="riskplan_sumo_")
        self._start_sumo(front_s)

    # ----- set-up -------------------------------------------------------------------------------------------------
    def _build_reference(self) -> None:
        """Reference from the route centerline, cut to start a little behind the ego; lane breaks for speed limits."""
        centerline = self.lane_graph.route_centerline(self.ego_route)
        s_rear = LineString(centerline).project(Point(self._state[:2]))
        start = max(s_rear - REFERENCE_BACKOFF, 0.0)
        s = arc_lengths(centerline)
        first = np.array([np.interp(start, s, centerline[:, i]) for i in range(2)])
        self.reference = ReferencePath.from_polyline(np.vstack([first, centerline[s > start + 1e-6]]))
        # The smoothed reference is a little shorter than the polyline in turns: place lane starts and the goal on
        # it by projection rather than by polyline arc length.
        # (A lane change's target lane starts beside the lane it leaves: kept in route order.)
        breaks = [self._project(*self.lane_graph[lid].centerline[0]) for lid in self.ego_route[1:]]
        self._lane_breaks = np.maximum.accumulate(np.array(breaks)) if breaks else np.array([])
        self._lane_limits = np.array(
            [min(self.lane_graph[lid].speed_limit, self.spec.ego.max_speed) for lid in self.ego_route]
        )
        goal_x, goal_y, _ = self.lane_graph[self.spec.goal.lane].pose_at(self.spec.goal.distance)
        self.goal_theta = self._project(goal_x, goal_y)

    def _project(self, x: float, y: float, theta_guess: float | None = None) -> float:
        """Arc length of the reference point closest to (x, y): the table's nearest point, refined on the
        segments around it."""
        ref = self.reference
        i = int(np.searchsorted(ref.theta, ref.project(x, y, theta_guess=theta_guess)))
        lo, hi = max(i - 2, 0), min(i + 3, len(ref.theta))
        _, xs, ys, _ = ref.columns
        return float(ref.theta[lo] + project_on_polyline(xs[lo:hi], ys[lo:hi], float(x), float(y)))

    def _sumo_driver_edges(self) -> list[str]:
        """The SUMO driver's route: the ego's edges, continued past the goal lane where that lane ends before the
        ego's front bumper does at the goal (SUMO removes a vehicle once its front passes its route's end, and the
        goal is judged at the rear axle; the road's end at the map's edge is the limit)."""
        goal, front = self.lane_graph[self.spec.goal.lane], self.ego_length - self.spec.ego.rear_overhang
        short_by = self.spec.goal.distance + front + ARRIVAL_MARGIN - goal.length
        return route_edges([*self.ego_route, *lanes_beyond(self.lane_graph, goal.id, short_by)])

    def _start_sumo(self, ego_front_s: float) -> None:
        edges = self._sumo_driver_edges() if self.sumo_drives_ego else self._ego_edges
        first_lane_speed = {v.edges[0]: self.lane_graph[f"{v.edges[0]}_0"].speed_limit for v in self.traffic}
        routes = Path(self._tmp.name) / "episode.rou.xml"
        routes.write_text(route_file_xml(self.spec, edges, ego_front_s, self.traffic, first_lane_speed))
        try:
            start_sumo(self.spec.net_path, self.dt, routes, self.seed % 2**31, EPISODE_FLAGS)
        except Exception as exc:  # libsumo raises its own exception types for load errors
            self._tmp.cleanup()
            raise UserError(f"SUMO could not load scenario {self.spec.name!r}: {exc}") from exc
        SumoSimulation._open = self
        try:
            libsumo.simulationStep()  # inserts the ego and every vehicle departing at 0
            if EGO_ID not in libsumo.vehicle.getIDList():
                raise RuntimeError(f"SUMO did not insert the ego on {self.spec.ego.lane} at {ego_front_s:.1f} m")
            if not self.sumo_drives_ego:
                libsumo.vehicle.setSpeedMode(EGO_ID, 0)
                libsumo.vehicle.setLaneChangeMode(EGO_ID, 0)
        except Exception:
            self.close()
            raise
        self._t0 = libsumo.simulation.getTime()
        self.t = 0.0
        self._note_insertions()
        self._record()
        self._apply_behaviour()

    # ----- queries ------------------------------------------------------------------------------------------------
    @property
    def ego_state(self) -> np.ndarray:
        """``[x, y, yaw, delta, v]`` of the rear axle (a copy)."""
        return self._state.copy()

    @property
    def control_bounds(self) -> tuple[np.ndarray, np.ndarray]:
        """Lower and upper bounds of ``[delta_dot, a]``; ``step`` clips controls to them."""
        e = self.spec.ego
        return np.array([-e.max_steer_rate, -e.max_decel]), np.array([e.max_steer_rate, e.max_accel])

    @property
    def state_bounds(self) -> dict[str, tuple[float, float]]:
        """Bounds the simulator enforces on steering angle and speed."""
        e = self.spec.ego
        return {"delta": (-e.max_steer, e.max_steer), "v": (0.0, e.max_speed)}

    def effective_control(self, control: np.ndarray) -> np.ndarray:
        """``[delta_dot, a]`` clipped to the control bounds and so that steering and speed stay within the state
        bounds over the step (no reversing: RK4 would otherwise move a standing car backwards under braking)."""
        return feasible_control(control, self._state, self.dt, self.control_bounds, self.state_bounds["delta"],
                                self.state_bounds["v"])

    def speed_limit(self, theta: float | np.ndarray) -> float | np.ndarray:
        """Speed limit (m/s) of the route lane at arc length ``theta`` of the reference, capped by the ego's."""
        idx = np.searchsorted(self._lane_breaks, np.asarray(theta, dtype=float), side="right")
        out = self._lane_limits[idx]
        return float(out) if np.ndim(out) == 0 else out

    def junction_intervals(self) -> list[tuple[float, float]]:
        """``(entry, exit)`` arc lengths along the reference of every junction lane on the ego's route."""
        ends = list(self._lane_breaks) + [self.reference.length]
        return [(float(ends[i - 1]), float(ends[i])) for i, lid in enumerate(self.ego_route)
                if i > 0 and self.lane_graph[lid].is_junction]

    def progress(self) -> float:
        """Arc length along the reference of the ego's rear axle (searched near the last value)."""
        return self._project(self._state[0], self._state[1], theta_guess=self._theta)

    def ego_box(self) -> VehicleBox:
        x, y, yaw, _, v = self._state
        half = self.ego_length / 2 - self.spec.ego.rear_overhang
        cx, cy = offset_along(x, y, yaw, half)
        return VehicleBox(EGO_ID, cx, cy, yaw, v, self.ego_length, self.ego_width)

    def vehicles(self) -> list[VehicleBox]:
        """Every other vehicle in the network now (box centres)."""
        return list(self._boxes)

    def scene(self, history_s: float = 3.0) -> Scene:
        """Tracks (last ``history_s`` seconds, box centres) of the ego and every vehicle now in the network."""
        agents, since = {}, self.t - history_s - 1e-9
        for vid in [EGO_ID, *(b.id for b in self._boxes)]:
            rows = self._history[vid].since(since - RATE_WINDOW_S)
            agents[vid] = observed_track(vid, rows, since, *self._sizes[vid])
        return Scene(t=self.t, agents=agents, lane_graph=self.lane_graph, ego_id=EGO_ID)

    # ----- stepping -----------------------------------------------------------------------------------------------
    def step(self, control: np.ndarray) -> StepResult:
        """Apply ``[delta_dot, a]`` for one step (clipped to the bounds), advance SUMO, check collision and goal."""
        if self.sumo_drives_ego:
            libsumo.simulationStep()
            self._read_sumo_ego()
        else:
            u = self.effective_control(control)
            new = rk4_step(self._state, u, self.dt, self.wheelbase)
            bounds = self.state_bounds
            new[3] = np.clip(new[3], *bounds["delta"])  # already within up to rounding
            new[4] = np.clip(new[4], *bounds["v"])
            new[2] = wrap_angle(new[2])
            self._state = new
            self._place_ego()
            libsumo.simulationStep()
            self._set_ego_speed()
        self.t = round(libsumo.simulation.getTime() - self._t0, 9)
        self._note_insertions()
        self._record()
        self._apply_behaviour()
        self._theta = self.progress()
        return StepResult(
            t=self.t,
            collision=self._judged(find_collision(self.ego_box(), self._boxes)),
            reached_goal=self._theta >= self.goal_theta,
            timed_out=self.t >= self.spec.time_limit - 1e-9,
        )

    def remove_ego(self) -> None:
        """Take the ego out of SUMO: the traffic then runs as if it were not there (``step`` still moves our
        bicycle, which nothing sees; for the replay oracle, ``experiments/oracle.py``)."""
        if EGO_ID in libsumo.vehicle.getIDList():
            libsumo.vehicle.remove(EGO_ID)

    def _note_insertions(self) -> None:
        """Remember when SUMO inserted each scheduled vehicle (it delays or refuses a depart without room)."""
        for vid in libsumo.simulation.getDepartedIDList():
            if vid in self._plans:
                self._inserted.setdefault(vid, self.t)

    def insertions(self) -> list[Insertion]:
        """Every drawn vehicle SUMO inserted, or that was due more than the tolerance ago: when it was due and when
        SUMO inserted it (None: not yet, SUMO found no room for it)."""
        return [Insertion(v.id, v.depart_time, self._inserted.get(v.id)) for v in self.traffic
                if v.id in self._inserted or v.depart_time < self.t - INSERTION_TOLERANCE_S]

    def in_junction(self) -> bool:
        """Whether any part of the ego lies on a junction lane of its route (by arc length along the reference)."""
        rear = self._theta - self.spec.ego.rear_overhang
        front = self._theta + self.ego_length - self.spec.ego.rear_overhang
        return any(rear <= exit_ and front >= entry for entry, exit_ in self.junction_intervals())

    def _judged(self, collision: Collision | None) -> Collision | None:
        """``collision`` with its kind and at-fault verdict (nuPlan's rules, right of way from the net)."""
        if collision is None:
            return None
        other = next(b for b in self._boxes if b.id == collision.other_id)
        plan = self._plans.get(other.id)
        priority = plan is not None and RightOfWay(self.spec.net_path).has_priority(plan.edges, self._ego_edges)
        fault = classify_collision(self.ego_box(), other, self.in_junction(), priority)
        return replace(collision, kind=fault.kind, at_fault=fault.at_fault)

    def _read_sumo_ego(self) -> None:
        """Take the SUMO-driven ego's new pose and speed as our state (rear axle; steering from the yaw rate). Once
        it has left the network at its route's end (a road that ends at the map's edge), it drives on straight at its
        speed, as the road would lead it on."""
        if EGO_ID not in libsumo.vehicle.getIDList():
            x, y, yaw, delta, v = self._state
            self._state = np.array([*offset_along(x, y, yaw, v * self.dt), yaw, delta, v])
            return
        old = self._state
        fx, fy = libsumo.vehicle.getPosition(EGO_ID)
        yaw = yaw_from_sumo(libsumo.vehicle.getAngle(EGO_ID))
        v = libsumo.vehicle.getSpeed(EGO_ID)
        front = self.ego_length - self.spec.ego.rear_overhang
        yaw_rate = float(wrap_angle(yaw - old[2])) / self.dt
        delta = float(np.arctan(yaw_rate * self.wheelbase / v)) if v > 0.1 else old[3]
        self._state = np.array([*offset_along(fx, fy, yaw, -front), yaw, delta, v])

    def _place_ego(self) -> None:
        """Put the SUMO ego where our bicycle is (front bumper centre, SUMO angle); applied in the next SUMO step."""
        x, y, yaw = self._state[:3]
        front = self.ego_length - self.spec.ego.rear_overhang
        fx, fy = offset_along(x, y, yaw, front)
        if EGO_ID in libsumo.vehicle.getIDList():
            # keepRoute bits: 1 = map onto the ego's own route (the right junction lane), 2 = keep x, y exactly.
            libsumo.vehicle.moveToXY(EGO_ID, "", -1, fx, fy, sumo_angle(yaw), keepRoute=3)

    def _set_ego_speed(self) -> None:
        """After a step: SUMO derived the ego's speed from its displacement; give it our exact speed instead."""
        if EGO_ID in libsumo.vehicle.getIDList():
            libsumo.vehicle.setPreviousSpeed(EGO_ID, float(self._state[4]))

    def _record(self) -> None:
        """Append this instant to every history (t, box centre, yaw, speed): the ego from our state, traffic from
        SUMO (front bumper -> centre)."""
        box = self.ego_box()
        self._push(EGO_ID, [self.t, box.x, box.y, box.yaw, box.v])
        boxes = []
        for vid in libsumo.vehicle.getIDList():
            if vid == EGO_ID:
                continue
            if vid not in self._sizes:
                self._sizes[vid] = vehicle_size(vid)
            length, width = self._sizes[vid]
            cx, cy, yaw, speed = vehicle_state(vid, length)
            self._push(vid, [self.t, cx, cy, yaw, speed])
            boxes.append(VehicleBox(vid, cx, cy, yaw, speed, length, width))
        self._boxes = boxes

    def _push(self, vid: str, row: list[float]) -> None:
        if vid not in self._history:
            self._history[vid] = TrackHistory(int(round(MAX_HISTORY_S / self.dt)) + 1, len(row))
        self._history[vid].append(row)

    def _speed_mode(self, plan: TrafficVehicle, ignoring_others: bool) -> int:
        mode = SPEED_MODE_DEFAULT & ~RIGHT_OF_WAY_BIT if plan.ignores_right_of_way else SPEED_MODE_DEFAULT
        return mode & ~SAFE_SPEED_BIT if ignoring_others else mode

    def _apply_behaviour(self) -> None:
        """Rule breaking for the next step. Ignoring right of way: speed-mode bit 3 off for good. Ignoring others
        (like CARLA's ignore-vehicles): bit 0 off plus the desired speed commanded, so the vehicle drives through
        all traffic, junction foes included, except that it follows the ego when the ego is its leader on its own
        lane (no blind rear-ending); aggressive vehicles ignore the ego too. SUMO's model, which sees the ego,
        drives everyone else."""
        for box in self._boxes:
            plan = self._plans.get(box.id)
            if plan is None:
                continue
            if box.id not in self._configured:
                libsumo.vehicle.setSpeedMode(box.id, self._speed_mode(plan, False))
                self._configured.add(box.id)
            if not (plan.aggressive or plan.ignores_leader):
                continue
            if plan.aggressive or not self._ego_is_leader(box.id):
                libsumo.vehicle.setSpeedMode(box.id, self._speed_mode(plan, True))
                libsumo.vehicle.setSpeed(box.id, libsumo.vehicle.getAllowedSpeed(box.id))
                self._overridden.add(box.id)
            elif box.id in self._overridden:
                libsumo.vehicle.setSpeedMode(box.id, self._speed_mode(plan, False))
                libsumo.vehicle.setSpeed(box.id, -1.0)
                self._overridden.discard(box.id)

    @staticmethod
    def _ego_is_leader(vid: str) -> bool:
        leader = libsumo.vehicle.getLeader(vid, LEADER_LOOKAHEAD)
        return bool(leader) and leader[0] == EGO_ID

    # ----- lifetime -----------------------------------------------------------------------------------------------
    def close(self) -> None:
        """End the SUMO run (idempotent) so that the next episode in this process can start."""
        if SumoSimulation._open is self:
            try:
                libsumo.close()
            finally:
                SumoSimulation._open = None
                self._tmp.cleanup()

    def __enter__(self) -> "SumoSimulation":
        return self

    def __exit__(self, *exc) -> None:
        self.close()
