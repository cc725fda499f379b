"""Safety layer over any planner: the chosen plan is checked against every kept predicted mode with the oriented-box
test at each horizon step; a plan that meets a predicted vehicle is replaced by a reference-following fallback.

The soft risk cost of the MPCC cannot tell "yield now, go later" from "never go"; this layer adds the hard
part. Per step:

1. ``BoxSet`` of the predictions: each agent's modes with probability >= ``probability_floor`` (and its likeliest;
   with ``manoeuvre_radius_m`` one mode of each manoeuvre that is that likely), at the planner's stage
   times, each box stretched forward by ``speed * time_gap_s`` (a time gap, not a fixed length).
2. The planner's plan is swept as ego boxes (grown by ``ego_margin_*``); no overlap at any stage -> it is kept.
3. Otherwise candidates along the reference (pure pursuit, ``riskplan.planning.tracking``): a plan that stops
   ``stop_margin_m`` before the first conflict point (the first reference position a kept box covers), at the
   junction entry instead when the conflict lies inside a junction and the ego can still stop before it, and
   constant accelerations. Of those clear of every box and still able to stop before
   the stop point at the horizon's end (or past the conflict), the one with the most progress is taken ("yield":
   slow down or stop before the conflict); else the clear one with the most progress ("commit": clear it); the
   same against the bare boxes; else the candidate whose first contact comes latest, or for an ego slower than
   ``crawl_speed`` the one that brakes to a stand ("unsafe": hit rather than hitting, and least hard). The stop plan
   rolls up to its point (``approach_accel`` up, ``approach_decel`` down, as a driver approaches a stop line)
   rather than braking once, gently, from wherever the ego is: that had it creep towards the line for seconds.
A yielding ego slower than ``crawl_speed`` does not commit: when standing touches no bare box it stops instead (the
creeping failure: an ego that had waited crept into the junction at 0.3-2.6 m/s and was hit front-first by the car
it waited for; Town04 tuning seed 1040). After a yield the planner's own plan must pass with ``entry_time_gap_s``
(gap acceptance) before it drives again; while yielding the planner is consulted every
``replan_while_yielding_steps`` steps (its solves dominate a waiting ego's cost), the fallback is rebuilt every step.
Plans that enter a junction and would stand in it are replaced like conflicting ones (waiting inside a junction makes
crossing traffic wait for the ego and the ego for it), and an ego and a vehicle that have both stood for
``standing_after_s`` check that vehicle as standing until it moves (mutual waiting).

With ``constant_velocity_mode`` each observed vehicle gets one more checked mode, straight on at its speed: a learned
predictor that forecasts a rule-breaker to yield no longer clears a plan across its path (off by default; tuning-seed
ablation in the README). With ``standing_conflicts_pass`` a mode that meets the ego standing still no later than it
meets the plan does not reject the plan (off by default; README). With ``far_probability_floor`` an unlikely mode
that meets the planner's plan only after ``far_after_s`` does not reject it while the ego, having followed the plan
that long, could still stop before that mode's conflict point (a contingency: later steps yield when the mode
becomes likely; off by default; README).

Frames: world metres, yaw rad CCW from +x; ego states ``[x, y, yaw, delta, v, theta]`` of the rear axle.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
from numba import njit
from pydantic import Field

from riskplan.config import StrictModel
from riskplan.geometry import offset_along
from riskplan.maps.reference_path import ReferencePath
from riskplan.planning.base import AgentState, EgoGeometry, Plan, PlanningContext
from riskplan.planning.tracking import constant_accelerations, follow_reference, refine_theta, stopping_accelerations
from riskplan.prediction.base import AgentPrediction, path_speeds
from riskplan.prediction.constant_velocity import constant_velocity_poses_at

ALIGNED_YAW = np.pi / 4  # a vehicle behind the ego heading within this of the ego's heading is a follower


class SafetyConfig(StrictModel):
    """The plan check and its fallback (see the module docstring)."""

    enabled: bool = Field(True, description="check every plan against the predictions and replace unsafe ones")
    probability_floor: float = Field(0.05, ge=0.0, le=1.0, description="modes at least this likely are checked "
                                     "(each agent's likeliest mode always)")
    manoeuvre_radius_m: float = Field(0.0, ge=0.0, description="the floor also applies to manoeuvres: the agent's "
                                      "modes that stay within this of each other at every checked time, by their "
                                      "summed probability; one mode checked per manoeuvre (0: each mode alone) [m]")
    horizon_s: float = Field(4.0, gt=0.0, description="how far ahead plans are checked [s]")
    far_probability_floor: float = Field(0.0, ge=0.0, le=1.0, description="a mode less likely than this (not its "
                                         "agent's likeliest) that meets the planner's plan only after far_after_s "
                                         "does not reject it while the ego, where the plan has it at far_after_s, "
                                         "can still stop before that mode's conflict point with comfortable_decel "
                                         "(0: off)")
    far_after_s: float = Field(1.5, ge=0.0, description="how long the plan is followed before the ego must still be "
                               "able to stop for an unlikely mode (see far_probability_floor) [s]")
    time_gap_s: float = Field(0.5, ge=0.0, description="predicted boxes stretched forward by speed * this [s]")
    entry_time_gap_s: float = Field(0.5, ge=0.0, description="time gap a plan needs to drive on after a yield [s]")
    ego_margin_front_m: float = Field(1.0, ge=0.0, description="ego box grown ahead of its front bumper [m]")
    ego_margin_side_m: float = Field(0.3, ge=0.0, description="ego box grown on each side [m]")
    stop_margin_m: float = Field(2.0, ge=0.0, description="the yield plan stops this far before the conflict [m]")
    junction_standoff_m: float = Field(0.5, ge=0.0, description="a yield plan that waits before a junction stops "
                                       "its front bumper this far before the junction's entry [m]")
    comfortable_decel: float = Field(4.0, gt=0.0, description="a fallback must still be able to stop before the stop "
                                     "point with this at the horizon's end [m/s^2]")
    accelerations: tuple[float, ...] = Field((2.0, 1.0, 0.0, -1.0, -2.0, -3.0, -4.5, -6.0), min_length=1,
                                             description="constant-acceleration fallbacks [m/s^2]")
    conflict_step_m: float = Field(1.0, gt=0.0, description="reference spacing of the conflict-point search [m]")
    standing_after_s: float = Field(2.0, gt=0.0, description="ego and a vehicle both standing this long: the "
                                    "vehicle is checked as standing until it moves (breaks mutual waiting) [s]")
    standing_speed: float = Field(0.3, ge=0.0, description="slower than this counts as standing [m/s]")
    replan_while_yielding_steps: int = Field(4, ge=1, description="while yielding, the planner is consulted every "
                                             "this many steps (the fallback is rebuilt every step) [steps]")
    junction_speed: float = Field(2.0, ge=0.0, description="a plan entering a junction and slower than this at the "
                                  "horizon's end would stand in it: replaced by one that waits before it [m/s]")
    constant_velocity_mode: bool = Field(False, description="check plans against one more mode per vehicle, "
                                         "straight on at its observed speed, beside its kept modes (the forecast "
                                         "that it does not yield)")
    standing_conflicts_pass: bool = Field(False, description="a mode that meets the ego standing still where it is "
                                          "no later than it meets the planner's plan does not reject that plan "
                                          "(braking would not avoid it; like a follower)")
    approach_accel: float = Field(1.0, ge=0.0, description="the yield plan rolls up to its stop point: accelerates "
                                  "at this, then brakes with approach_decel (0: one constant deceleration from "
                                  "where the ego is, the old creeping approach) [m/s^2]")
    approach_decel: float = Field(2.0, gt=0.0, description="braking of the yield plan's approach [m/s^2]")
    crawl_speed: float = Field(4.0, ge=0.0, description="a yielding ego slower than this does not commit: where the "
                               "fallback would commit or finds nothing clear and standing touches no bare predicted "
                               "box, it stops; an ego slower than this that nothing keeps clear brakes to a "
                               "stand (0: off) [m/s]")


@dataclass
class BoxSet:
    """Oriented boxes over time: ``centres [M, S, 2]``, ``yaw [M, S]``, half sizes ``[M, S]``; ``agents [M]``."""

    centres: np.ndarray
    yaw: np.ndarray
    half_length: np.ndarray
    half_width: np.ndarray
    agents: list[str]

    def row(self, m: int) -> "BoxSet":
        """Box ``m`` alone, over all stages."""
        return BoxSet(self.centres[m : m + 1], self.yaw[m : m + 1], self.half_length[m : m + 1],
                      self.half_width[m : m + 1], [self.agents[m]])

    @property
    def size(self) -> int:
        return len(self.agents)


@dataclass
class PredictedPoses:
    """The kept modes of every agent at the checked times, before they become boxes: ``poses [M, S, 3]`` (m, m,
    rad), ``speeds [M, S]`` (m/s), box ``lengths`` and ``widths [M]`` (m), ``agents [M]``; ``unlikely [M]``: below the
    far floor and not the agent's likeliest (all False without one)."""

    poses: np.ndarray
    speeds: np.ndarray
    lengths: np.ndarray
    widths: np.ndarray
    agents: list[str]
    unlikely: np.ndarray

    @classmethod
    def of(cls, predictions: dict[str, AgentPrediction], agents: dict[str, AgentState], times: np.ndarray,
           probability_floor: float, straight_on: bool = False, manoeuvre_radius_m: float = 0.0,
           far_floor: float = 0.0) -> "PredictedPoses":
        """Each agent's modes with probability >= ``probability_floor`` (and its likeliest) at ``times [S]``
        (seconds from now), with ``straight_on`` one more for each agent whose pose ``agents`` holds (straight on at
        its observed speed); sizes from ``agents`` (4.5 x 1.8 m when unknown). With ``manoeuvre_radius_m`` also one
        mode of each manoeuvre that is that likely (``kept_modes``). ``unlikely`` marks the kept modes less likely
        than ``far_floor``, not an agent's likeliest nor the straight-on one."""
        poses, lengths, widths, ids, unlikely = [], [], [], [], []
        for agent_id, pred in predictions.items():
            modes = pred.at_times(times)  # [K, S, 3]
            keep = kept_modes(modes, pred.probabilities, probability_floor, manoeuvre_radius_m)
            modes = modes[keep]
            likeliest = np.arange(len(keep)) == np.argmax(pred.probabilities)
            unlikely.append(((pred.probabilities < far_floor) & ~likeliest)[keep])
            observed = agents.get(agent_id, AgentState())
            if straight_on and np.isfinite(observed.x):
                state = np.array([observed.x, observed.y, observed.yaw, observed.speed])
                modes = np.concatenate([modes, constant_velocity_poses_at(state, times)[None]])
                unlikely.append(np.zeros(1, dtype=bool))
            poses.append(modes)
            kept = len(modes)
            lengths += [observed.length] * kept
            widths += [observed.width] * kept
            ids += [agent_id] * kept
        stacked = np.concatenate(poses) if poses else np.zeros((0, len(times), 3))
        flags = np.concatenate(unlikely) if unlikely else np.zeros(0, dtype=bool)
        return cls(stacked, path_speeds(stacked[..., :2], times), np.array(lengths), np.array(widths), ids, flags)

    def boxes(self, time_gap_s: float) -> BoxSet:
        """The boxes, stretched forward by speed * ``time_gap_s`` (s)."""
        stretch = self.speeds * time_gap_s
        yaw = np.ascontiguousarray(self.poses[..., 2])
        heading = np.stack([np.cos(yaw), np.sin(yaw)], axis=-1)
        half_width = np.repeat(self.widths[:, None] / 2, yaw.shape[1], axis=1)
        return BoxSet(self.poses[..., :2] + heading * stretch[..., None] / 2, yaw,
                      self.lengths[:, None] / 2 + stretch / 2, half_width, list(self.agents))


def kept_modes(modes: np.ndarray, probabilities: np.ndarray, floor: float, radius_m: float = 0.0) -> np.ndarray:
    """``[K]`` bool: which of one agent's modes ``[K, S, 3]`` the layer checks: those at least ``floor`` likely and
    the likeliest; with ``radius_m`` also, for each manoeuvre (modes within ``radius_m`` of each other throughout)
    that none of those represents and whose summed probability reaches the floor, its likeliest mode. One mode per
    manoeuvre, not all its members: on a ring every car's many low modes run together and would all be kept."""
    keep = (probabilities >= floor) | (np.arange(len(probabilities)) == np.argmax(probabilities))
    if radius_m <= 0.0 or len(modes) < 2:
        return keep
    close = _stay_within(np.ascontiguousarray(modes[..., :2]), radius_m)
    mass = close @ probabilities
    covered = close[keep].any(axis=0)
    for i in np.argsort(-probabilities, kind="stable"):
        if not covered[i] and mass[i] >= floor:
            keep[i] = True
            covered |= close[i]
    return keep


@njit(cache=True)
def _stay_within(xy: np.ndarray, radius: float) -> np.ndarray:
    """``[K, K]`` bool: modes ``xy [K, S, 2]`` i and j are within ``radius`` of each other at all S times."""
    count, steps = xy.shape[0], xy.shape[1]
    close = np.eye(count, dtype=np.bool_)
    r2 = radius * radius
    for i in range(count):
        for j in range(i + 1, count):
            within = True
            for s in range(steps):
                dx, dy = xy[i, s, 0] - xy[j, s, 0], xy[i, s, 1] - xy[j, s, 1]
                if dx * dx + dy * dy > r2:
                    within = False
                    break
            close[i, j] = close[j, i] = within
    return close


def predicted_boxes(predictions: dict[str, AgentPrediction], agents: dict[str, AgentState],
                    times: np.ndarray, probability_floor: float, time_gap_s: float) -> BoxSet:
    """Boxes of every kept mode at ``times [S]`` (seconds from now), stretched forward by speed * ``time_gap_s``;
    sizes from ``agents`` (4.5 x 1.8 m when unknown)."""
    return PredictedPoses.of(predictions, agents, times, probability_floor).boxes(time_gap_s)


def ego_boxes(states: np.ndarray, ego: EgoGeometry, margin_front: float, margin_side: float) -> BoxSet:
    """The ego's boxes ``[C, S]`` along plans ``states [C, S, >=3]`` (rear axle poses), grown by the margins."""
    yaw = states[..., 2]
    shift = ego.length / 2 - ego.rear_overhang + margin_front / 2
    centres = np.stack(offset_along(states[..., 0], states[..., 1], yaw, shift), axis=-1)
    return BoxSet(centres, yaw, np.full(yaw.shape, ego.length / 2 + margin_front / 2),
                  np.full(yaw.shape, ego.width / 2 + margin_side), ["ego"] * len(states))


def boxes_overlap(a: BoxSet, b: BoxSet) -> np.ndarray:
    """Separating-axis test of every box of ``a`` ``[C, S]`` against every box of ``b`` ``[M, S]`` at the same
    stage: ``[C, M, S]`` True where they overlap or touch (compiled)."""
    return _overlaps(*_box_arrays(a, b), False)


def _box_arrays(a: BoxSet, b: BoxSet) -> tuple[np.ndarray, ...]:
    """The fields of both box sets as contiguous float arrays (what the compiled tests take)."""
    arrays = (a.centres, a.yaw, a.half_length, a.half_width, b.centres, b.yaw, b.half_length, b.half_width)
    return tuple(np.ascontiguousarray(x, dtype=float) for x in arrays)


@njit(cache=True, error_model="numpy")
def _apart_along(ux: float, uy: float, dx: float, dy: float, ca: float, sa: float, hla: float, hwa: float, cb: float,
                 sb: float, hlb: float, hwb: float) -> bool:
    """Whether the projections of two boxes (centre offset ``dx, dy`` in m, headings as cos/sin, half sizes in m)
    on the unit axis ``(ux, uy)`` are apart."""
    reach_a = hla * abs(ca * ux + sa * uy) + hwa * abs(-sa * ux + ca * uy)
    reach_b = hlb * abs(cb * ux + sb * uy) + hwb * abs(-sb * ux + cb * uy)
    return abs(dx * ux + dy * uy) > reach_a + reach_b


@njit(cache=True, error_model="numpy")
def _overlaps(centres_a: np.ndarray, yaw_a: np.ndarray, half_length_a: np.ndarray, half_width_a: np.ndarray,
              centres_b: np.ndarray, yaw_b: np.ndarray, half_length_b: np.ndarray, half_width_b: np.ndarray,
              skip_followers: bool) -> np.ndarray:
    """``boxes_overlap`` on the box arrays (``BoxSet`` fields of ``a [C, S]`` and ``b [M, S]``): ``[C, M, S]``;
    ``skip_followers``: a box of ``b`` behind the centre of the box of ``a`` and heading its way (within
    ``ALIGNED_YAW``) never counts (a follower: braking does not avoid it, and hitting it from behind is not the
    ego's doing)."""
    C, S = yaw_a.shape
    M = yaw_b.shape[0]
    cos_a, sin_a, cos_b, sin_b = np.cos(yaw_a), np.sin(yaw_a), np.cos(yaw_b), np.sin(yaw_b)
    out = np.empty((C, M, S), dtype=np.bool_)
    for c in range(C):
        for m in range(M):
            for s in range(S):
                dx, dy = centres_b[m, s, 0] - centres_a[c, s, 0], centres_b[m, s, 1] - centres_a[c, s, 1]
                ca, sa, cb, sb = cos_a[c, s], sin_a[c, s], cos_b[m, s], sin_b[m, s]
                if skip_followers and dx * ca + dy * sa < 0 and abs(
                        (yaw_b[m, s] - yaw_a[c, s] + np.pi) % (2 * np.pi) - np.pi) < ALIGNED_YAW:
                    out[c, m, s] = False
                    continue
                box = (dx, dy, ca, sa, half_length_a[c, s], half_width_a[c, s], cb, sb, half_length_b[m, s],
                       half_width_b[m, s])
                out[c, m, s] = not (_apart_along(ca, sa, *box) or _apart_along(-sa, ca, *box)
                                    or _apart_along(cb, sb, *box) or _apart_along(-sb, cb, *box))  # the four box axes
    return out


def conflicts(states: np.ndarray, others: BoxSet, ego: EgoGeometry, margin_front: float = 0.0,
              margin_side: float = 0.0) -> np.ndarray:
    """``[C, M, S]`` overlaps of plans ``states [C, S, >=3]`` with ``others``, followers (see ``_overlaps``)
    excluded."""
    return _overlaps(*_box_arrays(ego_boxes(states, ego, margin_front, margin_side), others), True)


def first_conflict_step(hits: np.ndarray) -> np.ndarray:
    """Per plan ``[C]``: the first stage with a conflict, ``S`` when there is none (from ``[C, M, S]``)."""
    any_hit = hits.any(axis=1)
    return np.where(any_hit.any(axis=1), np.argmax(any_hit, axis=1), hits.shape[2])


def conflict_point(reference: ReferencePath, theta0: float, theta_max: float, others: BoxSet, ego: EgoGeometry,
                   config: SafetyConfig) -> float | None:
    """Rear-axle arc length of the first reference pose (after ``theta0``, up to ``theta_max``) whose ego box any
    kept predicted box covers at any checked time (followers excluded); None when none does."""
    thetas = np.arange(theta0 + config.conflict_step_m, theta_max + 1e-9, config.conflict_step_m)
    if len(thetas) == 0 or others.size == 0:
        return None
    poses = reference.evaluate(thetas)  # [P, 3]
    S = others.yaw.shape[1]
    stride = max(1, S // 20)  # every ~0.2 s of the horizon is enough to find where boxes pass
    flat = BoxSet(others.centres[:, ::stride].reshape(1, -1, 2), others.yaw[:, ::stride].reshape(1, -1),
                  others.half_length[:, ::stride].reshape(1, -1), others.half_width[:, ::stride].reshape(1, -1), ["all"])
    states = np.repeat(poses[:, None, :], flat.yaw.shape[1], axis=1)  # [P, S', 3]: one pose against every box
    hits = conflicts(states, flat, ego, config.ego_margin_front_m, config.ego_margin_side_m)[:, 0]  # [P, S']
    rows = np.flatnonzero(hits.any(axis=1))
    return float(thetas[rows[0]]) if len(rows) else None


class SafetyFilter:
    """Wraps a ``Planner``: its plans pass when conflict-free, else a fallback along the reference replaces them
    (status ``"yield"``, ``"commit"`` or ``"unsafe"``; the planner's own status is kept in ``meta``)."""

    def __init__(self, planner, config: SafetyConfig, context: PlanningContext):
        self.planner, self.config, self.context = planner, config, context
        self.N = int(round(config.horizon_s / context.Ts))  # fallback rollouts: the checked horizon
        self.steps = self.N + 1
        self.times = context.Ts * np.arange(self.steps)
        self.reset()

    def reset(self) -> None:
        """Start of an episode: the planner's and the layer's memory forgotten."""
        self.planner.reset()
        self._yielding = False
        self._held = 0  # yielding steps since the planner was last consulted
        self._last: Plan | None = None  # the last fallback
        self._conflict = 0.0  # its conflict arc length
        self._standing: dict[str, int] = {}  # steps each agent (and "" the ego) has been standing
        self._waiting: set[str] = set()  # agents found waiting for the ego: checked as standing until they move

    def _deadlock_aware(self, predictions: dict[str, AgentPrediction], agents: dict[str, AgentState],
                        ego_speed: float) -> dict[str, AgentPrediction]:
        """Mutual waiting: when the ego and a vehicle have both stood for ``standing_after_s``, that vehicle is
        checked and planned against as standing where it is (SUMO's drivers wait for an ego on the junction; a
        predictor that keeps predicting them to go would freeze both) until it moves again, also once the ego
        drives off (without that latch the ego's first metre brought the vehicle's modes back: it crept forward
        and stopped again for ever, tuning seeds 1021 and 1039 of left_turn_dense)."""
        cfg = self.config
        for agent_id in [*agents, ""]:
            speed = ego_speed if agent_id == "" else agents[agent_id].speed
            self._standing[agent_id] = self._standing.get(agent_id, 0) + 1 if speed < cfg.standing_speed else 0
        limit = int(round(cfg.standing_after_s / self.context.Ts))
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

    def adopt(self, plan: Plan) -> None:
        """Passed on to the wrapped planner."""
        self.planner.adopt(plan)

    def plan(self, ego_state: np.ndarray, predictions: dict[str, AgentPrediction], speed_limit: float,
             agents: dict[str, AgentState] | None = None) -> Plan:
        """The planner's plan if it stays clear of every kept mode, else the fallback; ``agents``: the observed
        vehicles by id (sizes, and speeds for the deadlock rule)."""
        if not self.config.enabled:
            return self.planner.plan(ego_state, predictions, speed_limit, agents)
        cfg = self.config
        agents = agents or {}
        predictions = self._deadlock_aware(predictions, agents, float(ego_state[4]))
        if self._yielding and self._held < cfg.replan_while_yielding_steps - 1:
            self._held += 1
            return self._hold(ego_state, predictions, agents, float(speed_limit))
        self._held = 0
        plan = self.planner.plan(ego_state, predictions, speed_limit, agents)
        gap = cfg.entry_time_gap_s if self._yielding else cfg.time_gap_s
        predicted = self._predicted(predictions, agents)
        soft = predicted.boxes(gap)
        states = plan.states_at(self.times, self.context.Ts)
        first = self._plan_conflict(states, soft, predicted.unlikely)
        entry = self._stands_in_junction(states)
        if first >= self.steps and entry is None:
            self._yielding = False
            plan.meta["safety"] = "pass"
            return plan
        hard = predicted.boxes(0.0)
        self._conflict = float(states[min(first, self.steps - 1), 5]) if first < self.steps else entry
        return self._replace(plan, soft, hard, float(speed_limit))

    def _replace(self, plan: Plan, soft: BoxSet, hard: BoxSet, speed_limit: float) -> Plan:
        """The fallback for ``plan``, remembered and handed to the planner as the executed plan."""
        chosen = self._fallback(plan, soft, hard, self._conflict, speed_limit)
        self._yielding = True
        self._last = chosen
        self.planner.adopt(chosen)
        return chosen

    def _hold(self, ego_state: np.ndarray, predictions: dict[str, AgentPrediction], agents: dict[str, AgentState],
              speed_limit: float) -> Plan:
        """A yielding step without consulting the planner: the fallback from the current state against the last
        conflict (the planner is asked again every ``replan_while_yielding_steps`` steps)."""
        cfg, last = self.config, self._last
        theta = refine_theta(self.context.reference, np.array([last.states[1, 5]]), ego_state[:1], ego_state[1:2])
        x0 = np.concatenate([ego_state[:5], theta])
        plan = Plan(x0[None], np.zeros((0, 3)), last.meta.get("planner_status", "solved"), float("nan"), 0,
                    float("nan"), last.risk_params, meta={"held": True})
        predicted = self._predicted(predictions, agents)
        return self._replace(plan, predicted.boxes(cfg.entry_time_gap_s), predicted.boxes(0.0), speed_limit)

    def _predicted(self, predictions: dict[str, AgentPrediction], agents: dict[str, AgentState]) -> PredictedPoses:
        """The modes the layer checks, at its stage times (``PredictedPoses.of`` with this config)."""
        cfg = self.config
        return PredictedPoses.of(predictions, agents, self.times, cfg.probability_floor, cfg.constant_velocity_mode,
                                 cfg.manoeuvre_radius_m, cfg.far_probability_floor)

    def _stands_in_junction(self, states: np.ndarray) -> float | None:
        """The rear-axle arc length at which the ego would enter a junction that the plan ``states [S, 6]`` enters
        from outside and ends in below ``junction_speed`` (stopping inside a junction where it could stop before
        it: crossing traffic waits for it and it waits for them); None when the plan does not."""
        entries = self._junction_stands(states[None])
        return None if np.isnan(entries[0]) else float(entries[0])

    def _junction_stands(self, states: np.ndarray) -> np.ndarray:
        """Per plan of ``states [C, S, 6]``: the rear-axle arc length of the junction entry it would stand behind
        (see ``_stands_in_junction``), nan when it does not."""
        ego, cfg = self.context.ego, self.config
        front0, front_end = states[:, 0, 5] + ego.front_offset, states[:, -1, 5] + ego.front_offset
        rear_end = states[:, -1, 5] - ego.rear_overhang
        out = np.full(len(states), np.nan)
        for entry, exit_ in self.context.junctions:
            hit = (front0 < entry) & (entry < front_end) & (rear_end < exit_) & (states[:, -1, 4] < cfg.junction_speed)
            out = np.where(np.isnan(out) & hit, entry - ego.front_offset, out)
        return out

    def _plan_conflict(self, states: np.ndarray, others: BoxSet, unlikely: np.ndarray) -> int:
        """First conflicting stage of the planner's plan ``states [S, 6]`` (``S``: none). With
        ``standing_conflicts_pass`` the modes that meet the ego standing still at ``states[0]`` no later than they
        meet the plan are left out: standing would not avoid them (a car cutting the corner across a waiting ego).
        Unlikely modes (``unlikely [M]``) the ego can still stop for later are left out too (``_stoppable_later``)."""
        hits = self._hits(states[None], others)  # [1, M, S]
        if unlikely.any() and hits.any():
            hits[0, self._stoppable_later(states, others, hits[0], unlikely)] = False
        if self.config.standing_conflicts_pass and hits.any():
            standing = np.concatenate([states[:1, :4], [[0.0]], states[:1, 5:]], axis=1)  # [1, 6]: v = 0
            still = self._hits(np.repeat(standing[None], self.steps, axis=1), others)
            first_plan, first_still = first_conflict_step(hits[0][:, None]), first_conflict_step(still[0][:, None])
            hits[0, (first_still < self.steps) & (first_still <= first_plan)] = False
        return int(first_conflict_step(hits)[0])

    def _stoppable_later(self, states: np.ndarray, others: BoxSet, hits: np.ndarray, unlikely: np.ndarray
                         ) -> np.ndarray:
        """``[M]``: unlikely modes that meet the plan ``states [S, 6]`` (``hits [M, S]``) only after ``far_after_s``
        and before whose conflict point (``conflict_point`` of that mode alone, else where the plan meets it, as the
        fallback takes it) the ego, where the plan has it at ``far_after_s``, can still stop with
        ``comfortable_decel``: later steps, which see the mode again as it becomes likelier, can still yield to it."""
        cfg, ctx = self.config, self.context
        k = min(int(round(cfg.far_after_s / ctx.Ts)), self.steps - 1)
        firsts = first_conflict_step(hits[:, None, :])  # [M]: each mode's first conflicting stage
        out = np.zeros(len(hits), dtype=bool)
        theta_k, v_k = float(states[k, 5]), float(states[k, 4])
        for m in np.flatnonzero(unlikely & (firsts > k) & (firsts < self.steps)):
            meets = float(states[firsts[m], 5])  # where the plan meets it, when no earlier reference pose does
            point = conflict_point(ctx.reference, float(states[0, 5]), meets, others.row(m), ctx.ego, cfg)
            out[m] = (meets if point is None else point) - theta_k >= v_k**2 / (2 * cfg.comfortable_decel)
        return out

    def _hits(self, states: np.ndarray, others: BoxSet, margins: bool = True) -> np.ndarray:
        """``[C, M, S]`` overlaps of plans ``states [C, >=S, 6]`` with ``others`` within the checked horizon, the ego
        grown by its margins unless ``margins`` is False."""
        cfg = self.config
        front, side = (cfg.ego_margin_front_m, cfg.ego_margin_side_m) if margins else (0.0, 0.0)
        return conflicts(states[:, : self.steps], others, self.context.ego, front, side)

    def _first_conflicts(self, states: np.ndarray, others: BoxSet, margins: bool = True) -> np.ndarray:
        """First conflicting stage ``[C]`` of plans ``states [C, >=S, 6]`` within the checked horizon."""
        return first_conflict_step(self._hits(states, others, margins))

    def _stop_point(self, theta0: float, v0: float, conflict: float) -> float:
        """Where the yield plan stops the rear axle: ``stop_margin_m`` before the conflict, or before the junction
        that holds the conflict when the ego has not entered it and can still stop before it."""
        cfg, ego = self.config, self.context.ego
        stop_at = conflict - cfg.stop_margin_m
        for entry, exit_ in self.context.junctions:
            inside = entry <= conflict + ego.front_offset <= exit_ + ego.length
            before = entry - ego.front_offset - cfg.junction_standoff_m  # front bumper before the junction
            if inside and theta0 <= before and v0**2 <= 2 * -self.context.limits.a_min * (before - theta0):
                stop_at = min(stop_at, before)
        return stop_at

    def _fallback(self, plan: Plan, soft: BoxSet, hard: BoxSet, theta_conflict: float, speed_limit: float) -> Plan:
        """Candidates along the reference: the stop plan and constant accelerations. Against the stretched boxes,
        then the bare ones (no time gap, no margins): the clear and admissible candidate (stopped or still able to
        stop before the stop point at the horizon's end, or past the conflict) with the most progress ("yield" when
        it stays before the conflict, "commit" when past); else the clear one with the most progress ("commit");
        else the latest first contact with a bare box, then most progress, or below ``crawl_speed`` the least
        progress ("unsafe")."""
        cfg, ctx = self.config, self.context
        x0 = plan.states[0]
        theta0, v0 = float(x0[5]), float(x0[4])
        point = conflict_point(ctx.reference, theta0, theta_conflict, soft, ctx.ego, cfg)
        stop_at = self._stop_point(theta0, v0, point if point is not None else theta_conflict)
        lim = ctx.limits
        stop_profile, feasible = stopping_accelerations(v0, stop_at - theta0, self.N, ctx.Ts, lim.a_min,
                                                        cfg.approach_accel, cfg.approach_decel, speed_limit)
        profiles = np.vstack([stop_profile[None], constant_accelerations(cfg.accelerations, self.N)])
        states, controls = follow_reference(x0, profiles, ctx.reference, ctx.Ts, ctx.wheelbase, speed_limit,
                                            lim.delta_max, lim.delta_dot_max, lim.a_min)
        progress = states[:, -1, 5]
        # A profile that has not reached the stop point by the horizon's end must still be able to stop before it.
        v_end, room = states[:, -1, 4], stop_at - progress
        admissible = (room < -ctx.ego.length) | (v_end**2 <= 2 * cfg.comfortable_decel * np.maximum(room, 0.0))
        admissible[0] = feasible
        admissible &= np.isnan(self._junction_stands(states[:, : self.steps]))  # never stand in a junction ...
        if not admissible.any() and feasible:  # ... unless standing before it is impossible
            admissible[0] = True
        choice = None
        for boxes, margins, status in ((soft, True, "yield"), (hard, False, "commit")):
            firsts = self._first_conflicts(states, boxes, margins)
            clear = (firsts >= self.steps) & admissible
            if clear.any():
                options = np.flatnonzero(clear)
                index = int(options[np.argmax(progress[options])])
                choice = (index, status if index == 0 or room[index] > -ctx.ego.length else "commit")
                break
            if (firsts[1:] >= self.steps).any():  # nothing admissible: clear the conflict with the most progress
                options = np.flatnonzero(firsts[1:] >= self.steps) + 1
                choice = (int(options[np.argmax(progress[options])]), "commit")
                break
        if choice is None and v0 < cfg.crawl_speed:  # nothing avoids contact: a slow ego brakes to a stand instead
            choice = (int(np.argmin(progress)), "unsafe")  # of creeping to the latest contact (hit, not hitting)
        elif choice is None:  # firsts: against the bare boxes, from the last pass
            latest = np.flatnonzero(firsts == firsts.max())
            choice = (int(latest[np.argmax(progress[latest])]), "unsafe")
        index, status = choice
        if (status != "yield" and self._yielding and v0 < cfg.crawl_speed
                and self._first_conflicts(states[:1], hard, False)[0] >= self.steps):
            index, status = 0, "yield"  # a yielding ego creeping into the conflict it waited for is how it gets hit
        return replace(plan, states=states[index], controls=controls[index], status=status, cost=float("nan"), dt=None,
                       meta={**plan.meta, "safety": status, "planner_status": plan.status, "stop_at": stop_at})
