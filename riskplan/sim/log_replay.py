"""Closed loop in recorded traffic: a world behind the same seam as ``SumoSimulation`` (``riskplan.sim.world``)
whose other agents come from a recording (INTERACTION, 10 Hz), stepped every 0.05 s.

Two kinds of world, as nuPlan's simulation has:

- non-reactive: every other agent replays its log, interpolated to the step (linear in x, y, v, a, yaw rate;
  yaw along the shorter way round); the ego cannot change what they do.
- reactive: pedestrians and bicycles replay their logs; cars follow their recorded paths, on their logs as long
  as nothing the log did not have is ahead of them. The obstacles the log did not have are the planner-driven ego
  and cars that have left their logs. With one of them on its path ahead (a corner of its box within half the
  car's width + ``PATH_MARGIN_M`` of the recorded path, within ``LOOKAHEAD_M``), a car on its log keeps to the log
  while the log's acceleration is no more than IDM allows towards it, and otherwise leaves the log: then IDM (the
  PDM-Closed parameters, desired speed the car's top recorded speed) drives it along its path until it is back at
  its log's position, where it rejoins the log.

The ego is driven by the planner (our kinematic bicycle, as in ``SumoSimulation``) or by its own log (``log``:
the expert). The ego's route is the chain of lanes its log was matched to; its goal is where its log is at the
scenario's end. The predictor sees only the past: the tracks up to now, from the log before the scenario's start
and from the simulation since.
"""

from __future__ import annotations

import bisect
from dataclasses import dataclass
from typing import Literal

import numpy as np

from riskplan.data.kinematics import RATE_WINDOW_S
from riskplan.data.recording import Recording, Track
from riskplan.errors import UserError
from riskplan.geometry import offset_along, wrap_angle
from riskplan.maps.lane_graph import arc_lengths
from riskplan.maps.reference_path import ReferencePath, project_on_polyline
from riskplan.planning.bicycle import rk4_step
from riskplan.planning.pdm_closed import IDMParameters, idm_acceleration
from riskplan.prediction.base import Scene
from riskplan.sim.collision import Collision, VehicleBox, find_collision
from riskplan.sim.fault import classify_collision
from riskplan.sim.log_scenario import LogScenario, ego_route, route_explains_log
from riskplan.sim.scenario import EgoSpec
from riskplan.sim.traffic import EGO_ID, Insertion
from riskplan.sim.world import StepResult, feasible_control, observed_track

ReplayMode = Literal["non_reactive", "reactive"]
REPLAY_MODES: tuple[ReplayMode, ...] = ("non_reactive", "reactive")
LogEgoController = Literal["planner", "log"]
STEP_S = 0.05
REFERENCE_BACKOFF = 5.0  # m: the reference starts this far behind the ego's rear axle (as in SumoSimulation)
EXTRA_TIME_S = 3.0  # the episode may run this long past the scenario's duration before it times out
MAX_HISTORY_S = 10.0
LOOKAHEAD_M = 50.0
PATH_MARGIN_M = 0.3
MAX_SPEED_M_S = 20.0  # the ego's own cap above the lanes' limits
STRADDLE_M = 1.0  # the ego's rear axle this far from its route's centreline straddles the lane's edge
IDM = IDMParameters()


@dataclass(frozen=True)
class LogEpisodeSpec:
    """What the planner's context and the records read of a log scenario: its name, the ego's body and limits
    (sized from the ego's log: rear overhang 0.2 and wheelbase 0.6 of its length, the shipped ego's shares),
    the time limit and step."""

    name: str
    ego: EgoSpec
    time_limit: float
    dt: float = STEP_S


class LoggedPath:
    """One agent's log: its valid frames ``[n]`` (contiguous), states ``[n, 6]`` (x, y, yaw, v, a, yaw rate) and
    the arc length ``s [n]`` (m) of its recorded path."""

    def __init__(self, track: Track):
        frames = np.flatnonzero(track.valid)
        if len(frames) and frames[-1] - frames[0] + 1 != len(frames):
            raise UserError(f"track {track.agent_id} has gaps: the replay needs contiguous tracks")
        self.track, self.frames, self.states = track, frames, track.states[frames]
        self.s = arc_lengths(self.states[:, :2]) if len(frames) > 1 else np.zeros(len(frames))
        self.yaw = np.unwrap(self.states[:, 2]) if len(frames) else np.zeros(0)
        self.top_speed = max(float(self.states[:, 3].max()) if len(frames) else 0.0, 1.0)
        self._span = (float(frames[0]), float(frames[-1])) if len(frames) else (np.inf, -np.inf)

    def covers(self, frame: float) -> bool:
        return self._span[0] <= frame <= self._span[1]

    def state(self, frame: float) -> np.ndarray:
        """The logged state ``[6]`` at a (fractional) frame inside the log."""
        i = min(int(np.floor(frame)) - int(self.frames[0]), len(self.frames) - 1)
        w = frame - self.frames[0] - i
        if w <= 0.0:
            return self.states[i].copy()
        a, b = self.states[i], self.states[i + 1]
        out = a + w * (b - a)
        out[2] = wrap_angle(a[2] + w * wrap_angle(b[2] - a[2]))
        return out

    def s_at(self, frame: float) -> float:
        """Arc length of the logged position at a frame (the last one past the log's end)."""
        return float(np.interp(frame, self.frames, self.s))

    def pose_at_s(self, s: float) -> tuple[float, float, float]:
        """Position and heading at arc length ``s`` of the recorded path."""
        x, y = (float(np.interp(s, self.s, self.states[:, k])) for k in (0, 1))
        return x, y, float(wrap_angle(np.interp(s, self.s, self.yaw)))


@dataclass
class ReactiveCar:
    """A car of the reactive world: on its log, or off it at arc length ``s`` with speed ``v``."""

    path: LoggedPath
    on_log: bool = True
    s: float = 0.0
    v: float = 0.0


class LogReplayWorld:
    """One episode of a log scenario; see the module docstring. Same attributes and methods as
    ``SumoSimulation`` for the closed loop and the planner's context (``riskplan.sim.world.World``)."""

    def __init__(self, recording: Recording, scenario: LogScenario, mode: ReplayMode = "non_reactive",
                 ego_controller: LogEgoController = "planner"):
        if mode not in REPLAY_MODES:
            raise UserError(f"replay mode {mode!r}: choose one of {', '.join(REPLAY_MODES)}")
        if scenario.ego_id not in recording.tracks:
            raise UserError(f"recording {recording.scene_id} has no track {scenario.ego_id!r}")
        self.recording, self.scenario, self.mode, self.ego_controller = recording, scenario, mode, ego_controller
        self.dt = STEP_S
        self._substeps = int(round(recording.dt / self.dt))  # steps per recorded frame
        self._frame0 = int(round(scenario.start_s / recording.dt))
        end_frame = self._frame0 + int(round(scenario.duration_s / recording.dt))
        self._ego_log = LoggedPath(recording.tracks[scenario.ego_id])
        if not (self._ego_log.covers(self._frame0) and self._ego_log.covers(end_frame)):
            raise UserError(f"track {scenario.ego_id} is not recorded over {scenario.start_s:.1f} s + "
                            f"{scenario.duration_s:.1f} s of {recording.scene_id}")
        self.lane_graph = recording.lane_graph
        self.ego_route = ego_route(self.lane_graph, self._ego_log.track, self._frame0, end_frame)
        if not route_explains_log(self.lane_graph, self.ego_route, self._ego_log.track, self._frame0, end_frame):
            raise UserError(f"track {scenario.ego_id} of {recording.scene_id}: its route {'-'.join(self.ego_route)} "
                            "misses part of the path it drove")
        track = self._ego_log.track
        ego = EgoSpec(lane=self.ego_route[0], length=track.length, width=track.width, wheelbase=0.6 * track.length,
                      rear_overhang=0.2 * track.length, max_speed=MAX_SPEED_M_S)
        self.spec = LogEpisodeSpec(scenario.name, ego, scenario.duration_s + EXTRA_TIME_S)
        self.wheelbase, self.ego_length, self.ego_width = ego.wheelbase, ego.length, ego.width
        self._state = self._ego_log_state(self._frame0, delta=0.0)
        self._theta: float | None = None  # the ego's progress along the reference, once there is one
        self._build_reference(self._ego_log_state(end_frame, delta=0.0))
        others = {tid: t for tid, t in recording.tracks.items() if tid != scenario.ego_id}
        self._logs = {tid: LoggedPath(t) for tid, t in others.items() if t.valid.any()}
        self._cars = {tid: ReactiveCar(p) for tid, p in self._logs.items()
                      if mode == "reactive" and p.track.kind == "vehicle"}
        self._step = 0
        self.t = 0.0
        self._history: dict[str, list[list[float]]] = {}
        self._boxes: list[VehicleBox] = []
        self._prefill_history()
        self._theta = self._project(*self._state[:2])
        self._update_agents()
        self._record_ego()

    # ----- set-up -------------------------------------------------------------------------------------------------
    def _ego_log_state(self, frame: float, delta: float) -> np.ndarray:
        """The ego's logged pose as a planner state ``[x, y, yaw, delta, v]`` (rear axle); steering from the logged
        yaw rate (``delta`` kept when standing)."""
        cx, cy, yaw, v, _, yaw_rate = self._ego_log.state(frame)
        x, y = offset_along(cx, cy, yaw, -(self.ego_length / 2 - self.spec.ego.rear_overhang))
        if v > 0.1:
            delta = float(np.arctan(yaw_rate * self.wheelbase / v))
        return np.array([x, y, yaw, delta, v])

    def _build_reference(self, goal_state: np.ndarray) -> None:
        """Reference from the route's centreline from a little behind the ego; lane starts for speed limits; the
        goal where the ego's log ends."""
        centerline = self.lane_graph.route_centerline(self.ego_route)
        s = arc_lengths(centerline)
        start = max(project_on_polyline(centerline[:, 0], centerline[:, 1], *self._state[:2]) - REFERENCE_BACKOFF,
                    0.0)
        first = np.array([np.interp(start, s, centerline[:, i]) for i in range(2)])
        self.reference = ReferencePath.from_polyline(np.vstack([first, centerline[s > start + 1e-6]]))
        breaks = [self._project(*self.lane_graph[lid].centerline[0]) for lid in self.ego_route[1:]]
        self._lane_breaks = np.maximum.accumulate(np.array(breaks)) if breaks else np.array([])
        self._lane_limits = np.array([min(self.lane_graph[lid].speed_limit, self.spec.ego.max_speed)
                                      for lid in self.ego_route])
        self.goal_theta = self._project(*goal_state[:2])

    def _project(self, x: float, y: float) -> float:
        """Arc length of the reference point closest to (x, y) (near the last progress once there is one)."""
        ref = self.reference
        i = int(np.searchsorted(ref.theta, ref.project(float(x), float(y), theta_guess=self._theta)))
        lo, hi = max(i - 2, 0), min(i + 3, len(ref.theta))
        _, xs, ys, _ = ref.columns
        return float(ref.theta[lo] + project_on_polyline(xs[lo:hi], ys[lo:hi], float(x), float(y)))

    def _prefill_history(self) -> None:
        """Every track's log before the start (up to ``MAX_HISTORY_S``), on the step grid, at negative times."""
        back = int(round(MAX_HISTORY_S / self.dt))
        for k in range(-back, 0):
            frame = self._frame(k)
            for tid, path in [(EGO_ID, self._ego_log), *self._logs.items()]:
                if path.covers(frame):
                    self._history.setdefault(tid, []).append([k * self.dt, *path.state(frame)[:4]])

    def _frame(self, step: int) -> float:
        return self._frame0 + step / self._substeps

    # ----- queries ------------------------------------------------------------------------------------------------
    @property
    def ego_state(self) -> np.ndarray:
        """``[x, y, yaw, delta, v]`` of the rear axle (a copy)."""
        return self._state.copy()

    @property
    def control_bounds(self) -> tuple[np.ndarray, np.ndarray]:
        e = self.spec.ego
        return np.array([-e.max_steer_rate, -e.max_decel]), np.array([e.max_steer_rate, e.max_accel])

    def effective_control(self, control: np.ndarray) -> np.ndarray:
        """``[delta_dot, a]`` clipped to the bounds and so that steering and speed stay within theirs over the step
        (as ``SumoSimulation.effective_control``)."""
        e = self.spec.ego
        return feasible_control(control, self._state, self.dt, self.control_bounds, (-e.max_steer, e.max_steer),
                                (0.0, e.max_speed))

    def speed_limit(self, theta: float | np.ndarray) -> float | np.ndarray:
        idx = np.searchsorted(self._lane_breaks, np.asarray(theta, dtype=float), side="right")
        out = self._lane_limits[idx]
        return float(out) if np.ndim(out) == 0 else out

    def junction_intervals(self) -> list[tuple[float, float]]:
        """Lanelet2 maps mark no junction lanes: none."""
        return []

    def progress(self) -> float:
        return self._theta

    def ego_box(self) -> VehicleBox:
        x, y, yaw, _, v = self._state
        cx, cy = offset_along(x, y, yaw, self.ego_length / 2 - self.spec.ego.rear_overhang)
        return VehicleBox(EGO_ID, cx, cy, yaw, v, self.ego_length, self.ego_width)

    def vehicles(self) -> list[VehicleBox]:
        """Every other agent present now (box centres)."""
        return list(self._boxes)

    def insertions(self) -> list[Insertion]:
        """Logged agents appear as recorded: none is late."""
        return []

    def scene(self, history_s: float = 3.0) -> Scene:
        """Tracks (last ``history_s`` seconds, box centres) of the ego and every agent present now."""
        since, agents = self.t - history_s - 1e-9, {}
        sizes = {EGO_ID: (self.ego_length, self.ego_width)}
        sizes.update({b.id: (b.length, b.width) for b in self._boxes})
        for vid, (length, width) in sizes.items():
            history = self._history[vid]  # rows in time order: only the window is made an array
            rows = np.array(history[bisect.bisect_left(history, since - RATE_WINDOW_S, key=lambda row: row[0]):])
            agents[vid] = observed_track(vid, rows, since, length, width)
        return Scene(t=self.t, agents=agents, lane_graph=self.lane_graph, ego_id=EGO_ID)

    # ----- stepping -----------------------------------------------------------------------------------------------
    def step(self, control: np.ndarray) -> StepResult:
        """Apply ``[delta_dot, a]`` for one step (ignored when the log drives the ego), move every agent, check
        collision and goal."""
        self._step += 1
        self.t = round(self._step * self.dt, 9)
        if self.ego_controller == "log":
            old = self._state
            self._state = self._ego_log_state(self._frame(self._step), delta=float(old[3]))
        else:
            u = self.effective_control(control)
            new = rk4_step(self._state, u, self.dt, self.wheelbase)
            new[3] = np.clip(new[3], -self.spec.ego.max_steer, self.spec.ego.max_steer)
            new[4] = np.clip(new[4], 0.0, self.spec.ego.max_speed)
            new[2] = wrap_angle(new[2])
            self._state = new
        self._update_agents()
        self._record_ego()
        self._theta = self._project(*self._state[:2])
        return StepResult(t=self.t, collision=self._judged(find_collision(self.ego_box(), self._boxes)),
                             reached_goal=self._theta >= self.goal_theta,
                             timed_out=self.t >= self.spec.time_limit - 1e-9)

    def _update_agents(self) -> None:
        """Every agent's state at the current step, its box and its history row."""
        frame = self._frame(self._step)
        obstacles = self._unlogged_obstacles()
        boxes = []
        for tid, path in self._logs.items():
            car = self._cars.get(tid)
            state = self._reactive_state(car, frame, obstacles) if car is not None else (
                path.state(frame) if path.covers(frame) else None)
            if state is None:
                continue
            x, y, yaw, v = state[:4]
            boxes.append(VehicleBox(tid, float(x), float(y), float(yaw), float(v), path.track.length,
                                    path.track.width))
            self._history.setdefault(tid, []).append([self.t, *state[:4]])
        self._boxes = boxes

    def _unlogged_obstacles(self) -> list[VehicleBox]:
        """What the log did not have: the planner-driven ego and the cars off their logs (their boxes now)."""
        out = [b for b in self._boxes if b.id in self._cars and not self._cars[b.id].on_log]
        return ([self.ego_box()] if self.ego_controller == "planner" else []) + out

    def _reactive_state(self, car: ReactiveCar, frame: float, obstacles: list[VehicleBox]) -> np.ndarray | None:
        """The car's state at ``frame`` (None: not present): on its log, or moved by IDM (module docstring)."""
        path = car.path
        if car.on_log and not path.covers(frame):
            return None
        previous = frame - 1 / self._substeps
        if car.on_log and path.covers(previous):  # a step ago on its log: stay on it, or leave it for IDM
            log_now = path.state(previous)
            gap, v_lead = self._gap_ahead(car, path.s_at(previous), log_now, obstacles)
            log_accel = (path.state(frame)[3] - log_now[3]) / self.dt
            a = float(idm_acceleration(log_now[3], path.top_speed, gap, v_lead, IDM)) if np.isfinite(gap) else np.inf
            if a < log_accel:
                car.on_log, car.s, car.v = False, path.s_at(previous), float(log_now[3])
                return self._moved(car, a)
        if car.on_log:
            return path.state(frame)
        x, y, yaw = path.pose_at_s(car.s)
        gap, v_lead = self._gap_ahead(car, car.s, np.array([x, y, yaw, car.v]), obstacles)
        return self._moved(car, float(idm_acceleration(car.v, path.top_speed, gap, v_lead, IDM)), frame)

    def _moved(self, car: ReactiveCar, accel: float, frame: float | None = None) -> np.ndarray | None:
        """Advance an off-log car by one step with ``accel`` along its path; back on its log once it has caught up
        with it (None once it has run off its path's end)."""
        old_yaw = car.path.pose_at_s(car.s)[2]
        v_new = max(car.v + accel * self.dt, 0.0)
        car.s += 0.5 * (car.v + v_new) * self.dt
        accel, car.v = (v_new - car.v) / self.dt, v_new
        if frame is not None and car.path.covers(frame) and car.s >= car.path.s_at(frame):
            car.on_log = True
            return car.path.state(frame)
        if car.s >= car.path.s[-1] and not (frame is not None and car.path.covers(frame)):
            return None
        x, y, yaw = car.path.pose_at_s(car.s)
        return np.array([x, y, yaw, car.v, accel, float(wrap_angle(yaw - old_yaw)) / self.dt])

    def _gap_ahead(self, car: ReactiveCar, s: float, state: np.ndarray,
                   obstacles: list[VehicleBox]) -> tuple[float, float]:
        """Bumper gap (m) to the nearest obstacle on the car's path within ``LOOKAHEAD_M`` and that obstacle's speed
        along the path; (inf, 0) when there is none."""
        path = car.path
        lo, hi = np.searchsorted(path.s, s), np.searchsorted(path.s, s + LOOKAHEAD_M, side="right")
        points = path.states[lo:hi, :2]
        best, v_lead = np.inf, 0.0
        if len(points) == 0:
            return best, v_lead
        for box in obstacles:
            if box.id == path.track.agent_id or np.hypot(box.x - state[0], box.y - state[1]) > LOOKAHEAD_M + box.reach:
                continue
            probe = np.vstack([box.corners(), [box.x, box.y]])
            near = np.linalg.norm(probe[:, None] - points[None], axis=2).min(axis=0) <= path.track.width / 2 + \
                PATH_MARGIN_M
            if near.any():
                j = lo + int(np.argmax(near))
                gap = max(path.s[j] - s - path.track.length / 2, 0.0)
                if gap < best:
                    best, v_lead = gap, max(box.v * float(np.cos(box.yaw - path.yaw[j])), 0.0)
        return best, v_lead

    def _record_ego(self) -> None:
        box = self.ego_box()
        self._history.setdefault(EGO_ID, []).append([self.t, box.x, box.y, box.yaw, box.v])

    def _judged(self, collision: Collision | None) -> Collision | None:
        """``collision`` with nuPlan's at-fault verdict; a side hit is the ego's fault when it straddles its lane
        (rear axle more than ``STRADDLE_M`` off its route's centreline) or is partly off the drivable area."""
        if collision is None:
            return None
        ego = self.ego_box()
        other = next(b for b in self._boxes if b.id == collision.other_id)
        rx, ry = self.reference.evaluate(self._theta)[:2]
        straddling = np.hypot(self._state[0] - rx, self._state[1] - ry) > STRADDLE_M or not bool(
            self.lane_graph.on_road(ego.corners()).all())
        fault = classify_collision(ego, other, straddling, True)
        return Collision(collision.other_id, collision.x, collision.y, collision.ego_speed, collision.other_speed,
                         kind=fault.kind, at_fault=fault.at_fault)
