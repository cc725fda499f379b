"""The decision layer over any planner: a state machine that decides each step, from the forecast distribution,
whether the planner's plan is driven or replaced by a stop before a conflict or a manoeuvre that clears it.

The planner (the MPCC) already weighs every forecast mode by its probability in its risk cost; that is where the
unlikely modes act (expected risk traded against time). The layer acts on the *checked* modes: each agent's modes at
least ``p_min`` likely (calibrated probabilities, e.g. TRTP with its fitted temperature) and its likeliest. For each
checked mode ``m`` it finds the conflict point ``c_m``: the first reference pose ahead whose ego box (grown 1 m ahead,
0.3 m aside) the mode's box (stretched forward by its speed times ``time_gap_s``) covers at any checked time; the
mode's stop line ``s_m`` lies ``stop_margin_m`` before it, or at the junction entry (front bumper
``junction_standoff_m`` before it) when the conflict lies inside a junction the ego can still stop before.

States (``DecisionState``) and transitions, each step, for the planner's plan P:

- CRUISE: no checked mode has a conflict point ahead. P is driven (it must still meet no box).
- APPROACH: a conflict point ahead, the ego still before it. P is driven when it meets no checked mode, or when,
  for every checked mode it meets, the ego, having followed P for ``branch_s`` (the shared first segment), can still
  stop before that mode's stop line with ``comfortable_decel`` (the contingency: a branch into a stop remains for
  every mode). Otherwise -> YIELD, or -> COMMIT when the ego can no longer stop before the stop line.
- YIELD: the stop plan along the reference, rolling up to the stop line (1 m/s^2 up, 2 m/s^2 down, as a driver
  approaches a stop line) and waiting there. Never inside a junction when it can stop before it: a plan that would
  stand inside a junction it enters is replaced by the stop before the junction. YIELD is left by the same test as
  APPROACH's: -> APPROACH when P leaves the contingency stop again (a slowed ego short of its line rolls on), which a
  standing ego at its line never does (its every creep forward passes the line), so it waits for a P that meets no
  mode (gap acceptance: -> CRUISE or COMMIT), or for a constant-acceleration candidate that does (-> COMMIT).
- COMMIT: P (or a candidate) enters a conflict zone; allowed only when it meets no checked mode over the horizon
  (clearing is safe against all of them). Once the ego cannot stop before the stop line it does not stop: the
  candidate clear of every mode with the most progress is driven, a stop inside the zone only when every faster
  candidate meets a mode (a collision otherwise certain); when nothing is clear, the latest first contact, or, for an
  ego slower than 4 m/s, braking to a stand ("unsafe": hit rather than hitting).

Mutual waiting: when the ego and a vehicle have both stood (slower than 0.3 m/s) for 2 s, that vehicle is checked and
planned against as standing until it moves again (SUMO drivers wait for an ego on the junction).

What this takes from the planners that do it best:

- Contingency / branch MPC (Alsterda, Brown, Gerdes, ACC 2019; Chen et al., "Interactive multi-modal motion planning
  with branch model predictive control", RA-L 2022): one shared first segment that can still branch into a safe
  manoeuvre for each mode. Here the branch is a comfortable stop before each mode's conflict, checked at the end of
  the shared segment, instead of a second optimisation per mode.
- PDM-Closed (``riskplan.planning.pdm_closed``): score a few rolled-out candidates (progress, at-fault collision
  as a multiplier that zeroes a candidate) and take the best; the fallback here is such a set (the stop plan and
  constant accelerations along the reference), ranked by progress among those clear of every checked mode.
- GPIR's s-t search (``riskplan.planning.gpir_st``): a mode enters as an occupied interval of arc length along the
  path, and the ego either passes before it or stays behind it; the conflict points and stop lines are that interval's
  near edge, and COMMIT is "pass before" only when clear of all modes.

Frames: world metres, yaw rad CCW from +x; ego states ``[x, y, yaw, delta, v, theta]`` of the rear axle.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from enum import Enum

import numpy as np
from pydantic import Field

from riskplan.config import StrictModel
from riskplan.planning.base import AgentState, Plan, PlanningContext
from riskplan.planning.safety import BoxSet, PredictedPoses, conflicts
from riskplan.planning.tracking import constant_accelerations, follow_reference, stopping_accelerations
from riskplan.prediction.base import AgentPrediction

EGO_MARGIN_FRONT_M = 1.0  # the checked ego box is grown this far ahead of its front bumper ...
EGO_MARGIN_SIDE_M = 0.3  # ... and this far on each side
ACCELERATIONS = (2.0, 1.0, 0.0, -1.0, -2.0, -3.0, -4.5, -6.0)  # constant-acceleration candidates [m/s^2]
APPROACH_ACCEL, APPROACH_DECEL = 1.0, 2.0  # the stop plan rolls up to its line [m/s^2]
CONFLICT_STEP_M = 1.0  # reference spacing of the conflict-point search
CRAWL_SPEED = 4.0  # an ego slower than this that nothing keeps clear brakes to a stand [m/s]
JUNCTION_SPEED = 2.0  # a plan entering a junction and slower than this at the horizon's end would stand in it [m/s]
STANDING_SPEED, STANDING_AFTER_S = 0.3, 2.0  # mutual waiting: both slower than this for this long


class DecisionState(str, Enum):
    """The layer's state after a step (see the module docstring)."""

    CRUISE = "cruise"
    APPROACH = "approach"
    YIELD = "yield"
    COMMIT = "commit"


class DecisionConfig(StrictModel):
    """The decision layer's settings, the same for every predictor (see the module docstring)."""

    enabled: bool = Field(True, description="decide over every plan; off: the planner's plan is always driven")
    p_min: float = Field(0.1, ge=0.0, le=1.0, description="modes at least this likely (calibrated) are checked, "
                         "each agent's likeliest always; less likely ones act only through the planner's risk cost")
    horizon_s: float = Field(4.0, gt=0.0, description="how far ahead plans are checked [s]")
    time_gap_s: float = Field(0.5, ge=0.0, description="predicted boxes stretched forward by speed * this [s]")
    branch_s: float = Field(0.5, ge=0.0, description="shared first segment: after following the plan this long the "
                            "ego must still be able to stop before every checked mode the plan meets [s]")
    comfortable_decel: float = Field(4.0, gt=0.0, description="the contingency stop's deceleration [m/s^2]")
    stop_margin_m: float = Field(2.0, ge=0.0, description="the stop line lies this far before the conflict [m]")
    junction_standoff_m: float = Field(2.0, ge=0.0, description="a stop before a junction holds the front bumper "
                                       "this far before the junction's entry [m]")


@dataclass
class Scene:
    """What one step decides against: the checked modes' boxes ``soft`` (stretched by the time gap) and ``hard``
    (bare), ``[M, S]``; per mode its conflict point ``conflict [M]`` and stop line ``stop [M]`` (rear-axle arc
    lengths, m; nan when it has none ahead)."""

    soft: BoxSet
    hard: BoxSet
    conflict: np.ndarray
    stop: np.ndarray


class DecisionLayer:
    """Wraps a ``Planner``: drives its plan or replaces it (plan status ``"yield"``, ``"commit"`` or ``"unsafe"``,
    the planner's own status kept in ``meta``); ``meta["decision"]`` holds the state after the step."""

    def __init__(self, planner, config: DecisionConfig, context: PlanningContext):
        self.planner, self.config, self.context = planner, config, context
        self.N = int(round(config.horizon_s / context.Ts))  # candidate rollouts: the checked horizon
        self.steps = self.N + 1
        self.times = context.Ts * np.arange(self.steps)
        self.branch_step = min(int(round(config.branch_s / context.Ts)), self.N)
        self.reset()

    def reset(self) -> None:
        """Start of an episode: the planner's and the layer's memory forgotten."""
        self.planner.reset()
        self.state = DecisionState.CRUISE
        self._standing: dict[str, int] = {}  # steps each agent (and "" the ego) has been standing
        self._waiting: set[str] = set()  # agents found waiting for the ego: checked as standing until they move

    def adopt(self, plan: Plan) -> None:
        """Passed on to the wrapped planner."""
        self.planner.adopt(plan)

    def plan(self, ego_state: np.ndarray, predictions: dict[str, AgentPrediction], speed_limit: float,
             agents: dict[str, AgentState] | None = None) -> Plan:
        """The planner's plan when the state machine accepts it, else its replacement; ``agents``: the observed
        vehicles by id (sizes, and speeds for mutual waiting)."""
        if not self.config.enabled:
            return self.planner.plan(ego_state, predictions, speed_limit, agents)
        agents = agents or {}
        predictions = self._deadlock_aware(predictions, agents, float(ego_state[4]))
        plan = self.planner.plan(ego_state, predictions, speed_limit, agents)
        scene = self.scene(plan.states[0], predictions, agents, float(speed_limit))
        states = plan.states_at(self.times, self.context.Ts)
        firsts = self._first_hits(states[None], scene.soft)[0]  # [M]
        entry = self._junction_stands(states[None])[0]
        if np.isnan(entry) and self._accepts(states, scene, firsts):
            self.state = self._state_of(float(states[-1, 5]), scene, firsts)
            plan.meta.update(safety="pass", decision=self.state.value)
            return plan
        stop_at = self._stop_line(states, scene, firsts, entry)
        chosen = self._fallback(plan, scene, stop_at, float(speed_limit))
        self.planner.adopt(chosen)
        return chosen

    def _accepts(self, states: np.ndarray, scene: Scene, firsts: np.ndarray) -> bool:
        """Whether the plan ``states [S, 6]`` (first meeting stage per checked mode ``firsts [M]``) may be driven:
        it meets no mode, or every mode it meets leaves the contingency stop: after the shared segment the ego can
        still stop before that mode's stop line with ``comfortable_decel``."""
        met = firsts < self.steps
        if not met.any():
            return True
        k = self.branch_step
        stops = np.where(np.isnan(scene.stop[met]), states[firsts[met], 5] - self.config.stop_margin_m, scene.stop[met])
        room = stops - float(states[k, 5])
        return bool((firsts[met] > k).all() and (room >= states[k, 4] ** 2 / (2 * self.config.comfortable_decel)).all())

    def _state_of(self, theta_end: float, scene: Scene, firsts: np.ndarray) -> DecisionState:
        """The state of a driven plan ending at arc length ``theta_end``: COMMIT when it meets no mode and reaches
        a conflict point, APPROACH when a conflict lies ahead, else CRUISE."""
        ahead = scene.conflict[~np.isnan(scene.conflict)]
        if len(ahead) == 0:
            return DecisionState.CRUISE
        if (firsts >= self.steps).all() and theta_end >= ahead.min():
            return DecisionState.COMMIT
        return DecisionState.APPROACH

    def scene(self, x0: np.ndarray, predictions: dict[str, AgentPrediction], agents: dict[str, AgentState],
              speed_limit: float) -> Scene:
        """The checked modes' boxes, conflict points and stop lines seen from the ego state ``x0 [6]``."""
        cfg, ctx = self.config, self.context
        predicted = PredictedPoses.of(predictions, agents, self.times, cfg.p_min)
        soft = predicted.boxes(cfg.time_gap_s)
        theta0, v0 = float(x0[5]), float(x0[4])
        reach = theta0 + max(v0, speed_limit) * cfg.horizon_s + ctx.ego.length
        conflict = conflict_points(ctx.reference, theta0, reach, soft, ctx.ego)
        stop = np.array([self._stop_point(theta0, v0, c) for c in conflict])
        return Scene(soft, predicted.boxes(0.0), conflict, stop)

    def _stop_point(self, theta0: float, v0: float, conflict: float) -> float:
        """The stop line (rear-axle arc length) for a conflict at ``conflict``: ``stop_margin_m`` before it, or
        before the junction that holds it when the ego has not entered that junction and can still stop before it
        (front bumper ``junction_standoff_m`` before the entry); nan for nan."""
        if np.isnan(conflict):
            return float("nan")
        cfg, ego = self.config, self.context.ego
        stop_at = conflict - cfg.stop_margin_m
        for entry, exit_ in self.context.junctions:
            inside = entry <= conflict + ego.front_offset <= exit_ + ego.length
            before = entry - ego.front_offset - cfg.junction_standoff_m
            if inside and theta0 <= before and v0**2 <= 2 * -self.context.limits.a_min * (before - theta0):
                stop_at = min(stop_at, before)
        return stop_at

    def _stop_line(self, states: np.ndarray, scene: Scene, firsts: np.ndarray, entry: float) -> float:
        """Where a replacement of the plan ``states [S, 6]`` stops: the nearest stop line of the modes it meets
        (first meeting stage ``firsts [M]``; one without a conflict point on the reference: ``stop_margin_m`` before
        where the plan meets it), and before the junction it would stand in (``entry``: the rear-axle arc length at
        which it enters, nan when none)."""
        cfg = self.config
        met = firsts < self.steps
        lines = [np.inf]
        if met.any():
            lines += list(np.where(np.isnan(scene.stop[met]), states[firsts[met], 5] - cfg.stop_margin_m,
                                   scene.stop[met]))
        if not np.isnan(entry):
            lines.append(entry - cfg.junction_standoff_m)
        return float(min(lines))

    def _fallback(self, plan: Plan, scene: Scene, stop_at: float, speed_limit: float) -> Plan:
        """The replacement: the stop plan at ``stop_at`` and constant accelerations along the reference (see the
        module docstring for the order in which they are taken)."""
        ctx, lim, cfg = self.context, self.context.limits, self.config
        x0 = plan.states[0]
        theta0, v0 = float(x0[5]), float(x0[4])
        stop_profile, can_stop = stopping_accelerations(v0, stop_at - theta0, self.N, ctx.Ts, lim.a_min,
                                                        APPROACH_ACCEL, APPROACH_DECEL, speed_limit)
        if not can_stop:  # past the stop line: braking at once, hard, still stops before the conflict it guards
            stop_profile = np.full(self.N, lim.a_min)  # (stopping just at a conflict found 1 m ahead of the ego each
            can_stop = v0**2 <= 2 * -lim.a_min * (stop_at + cfg.stop_margin_m - theta0)  # step crept on for ever)
        can_stop = can_stop or v0 < STANDING_SPEED  # a standing ego is not committed
        profiles = np.vstack([stop_profile[None], constant_accelerations(ACCELERATIONS, self.N)])
        states, controls = follow_reference(x0, profiles, ctx.reference, ctx.Ts, ctx.wheelbase, speed_limit,
                                            lim.delta_max, lim.delta_dot_max, lim.a_min)
        progress = states[:, -1, 5]
        room = stop_at - progress
        passed = room < -ctx.ego.length  # past the stop line by a car length at the horizon's end
        soft_clear = self._first_hits(states, scene.soft).min(axis=1, initial=self.steps) >= self.steps
        hard_firsts = self._first_hits(states, scene.hard, margins=False).min(axis=1, initial=self.steps)
        hard_clear = hard_firsts >= self.steps
        is_stop = np.arange(len(states)) == 0
        choice = None
        if can_stop:  # YIELD unless a candidate clears every checked mode (COMMIT)
            stoppable = is_stop | passed | ((room >= 0) & (states[:, -1, 4] ** 2 <= 2 * cfg.comfortable_decel * room))
            admissible = stoppable & np.isnan(self._junction_stands(states))
            # clear of every stretched box: the most progress (commit when it passes the line); else the stop plan
            # when only the time gap or the margins touch it; else whatever meets no bare box
            for pool, status in ((soft_clear & admissible, None), (hard_clear & is_stop, "yield"),
                                 (hard_clear, "commit")):
                if pool.any():
                    index = _most_progress(pool, progress)
                    choice = (index, status or ("commit" if passed[index] else "yield"))
                    break
        else:  # committed: clear the zone, stop in it only when every faster candidate meets a mode
            for pool in (soft_clear, hard_clear):
                if pool.any():
                    choice = (_most_progress(pool, progress), "commit")
                    break
        if choice is None and v0 < CRAWL_SPEED:
            choice = (int(np.argmin(progress)), "unsafe")  # brake to a stand: hit rather than hitting
        elif choice is None:
            choice = (_most_progress(hard_firsts == hard_firsts.max(), progress), "unsafe")
        index, status = choice
        stays = status == "yield" or (status == "unsafe" and can_stop)
        self.state = DecisionState.YIELD if stays else DecisionState.COMMIT
        return replace(plan, states=states[index], controls=controls[index], status=status, cost=float("nan"), dt=None,
                       meta={**plan.meta, "safety": status, "decision": self.state.value,
                             "planner_status": plan.status, "stop_at": stop_at})

    def _first_hits(self, states: np.ndarray, boxes: BoxSet, margins: bool = True) -> np.ndarray:
        """``[C, M]``: the first stage at which each plan of ``states [C, >=S, 6]`` meets each mode (``S``: never
        within the checked horizon), the ego grown by its margins unless ``margins`` is False."""
        front, side = (EGO_MARGIN_FRONT_M, EGO_MARGIN_SIDE_M) if margins else (0.0, 0.0)
        hits = conflicts(states[:, : self.steps], boxes, self.context.ego, front, side)  # [C, M, S]
        return np.where(hits.any(axis=2), np.argmax(hits, axis=2), self.steps)

    def _junction_stands(self, states: np.ndarray) -> np.ndarray:
        """Per plan of ``states [C, S, 6]``: the rear-axle arc length at which it would enter a junction that it
        enters from outside and ends in slower than 2 m/s (standing in it: crossing traffic waits for the ego and
        the ego for it), nan when it does not."""
        ego = self.context.ego
        front0, front_end = states[:, 0, 5] + ego.front_offset, states[:, -1, 5] + ego.front_offset
        rear_end = states[:, -1, 5] - ego.rear_overhang
        out = np.full(len(states), np.nan)
        for entry, exit_ in self.context.junctions:
            hit = (front0 < entry) & (entry < front_end) & (rear_end < exit_) & (states[:, -1, 4] < JUNCTION_SPEED)
            out = np.where(np.isnan(out) & hit, entry - ego.front_offset, out)
        return out

    def _deadlock_aware(self, predictions: dict[str, AgentPrediction], agents: dict[str, AgentState],
                        ego_speed: float) -> dict[str, AgentPrediction]:
        """Mutual waiting: when the ego and a vehicle have both stood for 2 s, that vehicle is checked and planned
        against as standing where it is until it moves again, also once the ego drives off (without that latch the
        ego's first metre brought the vehicle's modes back and it stopped again)."""
        for agent_id in [*agents, ""]:
            speed = ego_speed if agent_id == "" else agents[agent_id].speed
            self._standing[agent_id] = self._standing.get(agent_id, 0) + 1 if speed < STANDING_SPEED else 0
        limit = int(round(STANDING_AFTER_S / self.context.Ts))
        self._waiting = {a for a in self._waiting if self._standing.get(a, 0) > 0}  # moving again: predicted again
        if self._standing[""] >= limit:
            self._waiting |= {a for a in agents if self._standing[a] >= limit}
        if not self._waiting:
            return predictions
        out = dict(predictions)
        for agent_id, pred in predictions.items():
            if agent_id in self._waiting:
                now = pred.at_times(np.zeros(1))[np.argmax(pred.probabilities), 0]
                out[agent_id] = AgentPrediction(agent_id, np.tile(now, (1, pred.trajectories.shape[1], 1)),
                                                np.ones(1), pred.dt, pred.meta)
        return out


def _most_progress(pool: np.ndarray, progress: np.ndarray) -> int:
    """Index of the candidate in ``pool [C]`` (bool) with the most ``progress [C]``."""
    options = np.flatnonzero(pool)
    return int(options[np.argmax(progress[options])])


def conflict_points(reference, theta0: float, theta_max: float, boxes: BoxSet, ego) -> np.ndarray:
    """``[M]``: per mode of ``boxes [M, S]``, the rear-axle arc length of the first reference pose after ``theta0``
    (every ``CONFLICT_STEP_M`` up to ``theta_max``) whose grown ego box the mode's box covers at any checked time
    (every ~0.2 s of the horizon; followers excluded); nan where none does."""
    out = np.full(boxes.size, np.nan)
    thetas = np.arange(theta0 + CONFLICT_STEP_M, theta_max + 1e-9, CONFLICT_STEP_M)
    if len(thetas) == 0 or boxes.size == 0:
        return out
    stride = max(1, boxes.yaw.shape[1] // 20)
    sampled = BoxSet(boxes.centres[:, ::stride], boxes.yaw[:, ::stride], boxes.half_length[:, ::stride],
                     boxes.half_width[:, ::stride], boxes.agents)
    poses = reference.evaluate(thetas)  # [P, 3]
    states = np.repeat(poses[:, None, :], sampled.yaw.shape[1], axis=1)  # [P, S', 3]: each pose held
    covered = conflicts(states, sampled, ego, EGO_MARGIN_FRONT_M, EGO_MARGIN_SIDE_M).any(axis=2)  # [P, M]
    found = covered.any(axis=0)
    out[found] = thetas[np.argmax(covered, axis=0)[found]]
    return out
