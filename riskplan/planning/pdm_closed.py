"""PDM-Closed (Dauner et al., CoRL 2023, autonomousvision/tuplan_garage ``pdm_closed_planner``): IDM proposals along
the route, rolled out and scored on the forecasts with nuPlan's closed-loop metrics.

Per step: 15 proposals = lateral offsets (centerline, +-1 m) x IDM target speeds (0.2-1.0 of the limit), each rolled
out 4 s at 0.1 s by IDM (min gap 1 m, headway 1.5 s, accel 1.5, decel 3.0 m/s^2) against the leader on its own
corridor, the leader being any predicted box (every kept mode of the predictor, at that time) that covers the
corridor ahead; score = no at-fault collision x drivable area x (5 progress + 5 TTC + 2 comfort) / 12, progress
relative to the best proposal; emergency brake when the best proposal has an at-fault collision within 2 s and the
ego is at most 5 m/s fast. Where we differ from the source: proposals are tracked by our pure-pursuit bicycle
rollout (``tracking.follow_reference``) instead of its LQR, agents come from our predictor (CSP: constant velocity,
as the source) instead of nuPlan's tracks, the driving-direction multiplier is dropped (proposals follow the route),
and at-fault collisions follow ``riskplan.planning.safety.conflicts`` (rear hits by followers excluded).
"""

from __future__ import annotations

import time
from typing import Literal

import numpy as np
from pydantic import Field

from riskplan.config import StrictModel
from riskplan.planning.base import AgentState, Plan, PlanningContext, StatelessPlanner
from riskplan.planning.safety import BoxSet, boxes_overlap, conflicts, ego_boxes, predicted_boxes
from riskplan.planning.tracking import follow_reference, on_reference
from riskplan.prediction.base import AgentPrediction, path_speeds

# nuPlan's comfort bounds (ego_is_comfortable): lon acc [-4.05, 2.40], |lat acc| 4.89, |jerk| 8.37, |lon jerk| 4.13,
# |yaw rate| 0.95, |yaw acc| 1.93 (SI units).
COMFORT = {"lon_acc": (-4.05, 2.40), "lat_acc": 4.89, "jerk": 8.37, "lon_jerk": 4.13, "yaw_rate": 0.95, "yaw_acc": 1.93}


class IDMParameters(StrictModel):
    """Intelligent Driver Model of the proposals (PDM-Closed's values)."""

    min_gap_m: float = Field(1.0, ge=0.0)
    headway_s: float = Field(1.5, ge=0.0)
    accel: float = Field(1.5, gt=0.0)
    decel: float = Field(3.0, gt=0.0)
    exponent: float = Field(4.0, gt=0.0)


class PDMClosedConfig(StrictModel):
    """PDM-Closed's proposals, scorer weights and emergency brake."""

    name: Literal["pdm_closed"] = "pdm_closed"
    offsets_m: tuple[float, ...] = Field((-1.0, 0.0, 1.0), min_length=1, description="lateral path offsets, left +")
    speed_fractions: tuple[float, ...] = Field((0.2, 0.4, 0.6, 0.8, 1.0), min_length=1,
                                               description="IDM target speeds as fractions of the limit")
    horizon_s: float = Field(4.0, gt=0.0)
    dt_s: float = Field(0.1, gt=0.0, description="proposal sampling step [s]")
    idm: IDMParameters = IDMParameters()
    weight_progress: float = 5.0
    weight_ttc: float = 5.0
    weight_comfort: float = 2.0
    ttc_threshold_s: float = Field(0.95, gt=0.0, description="a TTC below this is an infraction")
    drivable_tolerance_m: float = Field(0.3, ge=0.0, description="the ego may leave the drivable area by this much")
    emergency_time_s: float = Field(2.0, ge=0.0, description="brake when an at-fault collision is this close")
    emergency_max_speed: float = Field(5.0, ge=0.0, description="... and the ego is at most this fast [m/s]")
    probability_floor: float = Field(0.05, ge=0.0, le=1.0, description="forecast modes at least this likely count")


def idm_acceleration(v: np.ndarray, v0: np.ndarray, gap: np.ndarray, v_leader: np.ndarray,
                     p: IDMParameters) -> np.ndarray:
    """IDM: ``a [1 - (v/v0)^delta - (s*/s)^2]``, ``s* = s0 + max(0, v T + v (v - v_l) / (2 sqrt(a b)))``; an infinite
    gap means no leader."""
    free = 1.0 - (v / np.maximum(v0, 1e-3)) ** p.exponent
    desired = p.min_gap_m + np.maximum(0.0, v * p.headway_s + v * (v - v_leader) / (2.0 * np.sqrt(p.accel * p.decel)))
    interaction = np.where(np.isfinite(gap), (desired / np.maximum(gap, 0.1)) ** 2, 0.0)
    return p.accel * (free - interaction)


class PDMClosedPlanner(StatelessPlanner):
    """``plan`` scores the proposals and returns the best (or the emergency brake); stateless between steps."""

    def __init__(self, config: PDMClosedConfig, context: PlanningContext):
        self.config, self.context = config, context
        self.steps = int(round(config.horizon_s / config.dt_s))
        self.times = config.dt_s * np.arange(self.steps + 1)
        offsets, fractions = np.meshgrid(config.offsets_m, config.speed_fractions, indexing="ij")
        self.offsets, self.fractions = offsets.ravel(), fractions.ravel()

    def plan(self, ego_state: np.ndarray, predictions: dict[str, AgentPrediction], speed_limit: float,
             agents: dict[str, AgentState] | None = None) -> Plan:
        """The best-scored proposal from ``ego_state [x, y, yaw, delta, v]``; ``agents``: observed sizes by id."""
        start = time.perf_counter()
        cfg, ctx = self.config, self.context
        x0 = on_reference(ctx.reference, ego_state)
        others = predicted_boxes(predictions, agents or {}, self.times, cfg.probability_floor, 0.0)
        speeds = _box_speeds(others, self.times)
        along, across, phi = _on_reference(ctx, others, x0[5])
        lim = ctx.limits

        def policy(k: int, x: np.ndarray) -> np.ndarray:
            gap, v_leader = self._leaders(k, x, others, speeds, along, across, phi)
            return idm_acceleration(x[:, 4], self.fractions * speed_limit, gap, v_leader, cfg.idm)

        states, controls = follow_reference(x0, policy, ctx.reference, cfg.dt_s, ctx.wheelbase, speed_limit,
                                            lim.delta_max, lim.delta_dot_max, lim.a_min, offsets=self.offsets,
                                            steps=self.steps)
        scores, first_hit = self._scores(states, controls, others, speeds)
        best = int(np.argmax(scores))
        status = "solved"
        if first_hit[best] * cfg.dt_s <= cfg.emergency_time_s and x0[4] <= cfg.emergency_max_speed:
            states, controls = self._brake(x0, speed_limit)
            best, status = 0, "brake"
        return Plan(states[best], controls[best], status, time.perf_counter() - start, 0, float(-scores.max()),
                    meta={"scores": scores.round(4).tolist(), "proposal": best}, dt=cfg.dt_s)

    def _leaders(self, k: int, x: np.ndarray, others: BoxSet, speeds: np.ndarray, along: np.ndarray,
                 across: np.ndarray, phi: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Gap [m] (inf: none) and speed along the path of each proposal's leader at step ``k``."""
        C = len(x)
        if others.size == 0:
            return np.full(C, np.inf), np.zeros(C)
        ego = self.context.ego
        rel = others.yaw[:, k] - phi[:, k]  # [M] box heading relative to the path
        hl, hw = others.half_length[:, k], others.half_width[:, k]
        extent_along = np.abs(hl * np.cos(rel)) + np.abs(hw * np.sin(rel))
        extent_across = np.abs(hl * np.sin(rel)) + np.abs(hw * np.cos(rel))
        in_corridor = np.abs(across[None, :, k] - self.offsets[:, None]) < ego.width / 2 + extent_across[None]
        gap = along[None, :, k] - extent_along[None] - (x[:, 5:6] + ego.front_offset)  # [C, M]
        ahead = in_corridor & (along[None, :, k] + extent_along[None] > x[:, 5:6] + ego.front_offset)
        gap = np.where(ahead, np.maximum(gap, 0.0), np.inf)
        nearest = np.argmin(gap, axis=1)
        v_along = speeds[:, k] * np.cos(rel)
        return gap[np.arange(C), nearest], np.maximum(v_along[nearest], 0.0)

    def _scores(self, states: np.ndarray, controls: np.ndarray, others: BoxSet,
                speeds: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """nuPlan-style score per proposal and the step of its first at-fault collision (``steps + 1``: none)."""
        cfg, ctx = self.config, self.context
        S = self.steps + 1
        moving = states[:, :, 4] > 0.05  # a standing ego is not at fault
        hits = conflicts(states, others, ctx.ego).any(axis=1) & moving if others.size else np.zeros(states.shape[:2], bool)
        first_hit = np.where(hits.any(axis=1), np.argmax(hits, axis=1), S)
        no_collision = first_hit >= S
        drivable = self._drivable(states)
        progress = states[:, -1, 5] - states[:, 0, 5]
        best_progress = progress.max()
        progress_score = np.clip(progress / best_progress, 0.0, 1.0) if best_progress > 0.1 else np.ones(len(states))
        ttc = ~self._ttc_violation(states, others, speeds) if others.size else np.ones(len(states), bool)
        comfort = comfortable(states, controls, cfg.dt_s, ctx.wheelbase)
        weighted = (cfg.weight_progress * progress_score + cfg.weight_ttc * ttc + cfg.weight_comfort * comfort) / (
            cfg.weight_progress + cfg.weight_ttc + cfg.weight_comfort)
        return no_collision * drivable * weighted, first_hit

    def _drivable(self, states: np.ndarray) -> np.ndarray:
        """Every corner of the ego box, shrunk by the tolerance, on the drivable area at every step ``[C]``. Where
        the route ends at the map's edge (its last lane leads nowhere), a corner past that end (beyond the line
        across the reference at its ``length``, the rear axle within a car length of it) counts as on the road:
        the map is cut there, and on a short exit lane every proposal that drives through the goal would
        otherwise leave "the road" within the horizon and score 0."""
        ctx = self.context
        graph = ctx.lane_graph
        if graph is None:
            return np.ones(len(states), bool)
        tol = self.config.drivable_tolerance_m
        boxes = ego_boxes(states, ctx.ego, 0.0, 0.0)
        c, s = np.cos(boxes.yaw), np.sin(boxes.yaw)
        hl, hw = np.maximum(boxes.half_length - tol, 0.0), np.maximum(boxes.half_width - tol, 0.0)
        corners = np.stack([boxes.centres + np.stack([sl * hl * c - sw * hw * s, sl * hl * s + sw * hw * c], axis=-1)
                            for sl in (1, -1) for sw in (1, -1)], axis=2)  # [C, S, 4, 2]
        on_road = graph.on_road(corners)
        if ctx.route and not graph[ctx.route[-1]].successors:
            ref = ctx.reference
            end_x, end_y, end_phi = ref.evaluate(ref.length)
            near_end = states[:, :, 5] >= ref.length - ctx.ego.length  # [C, S]
            on_road |= near_end[..., None] & ((corners - [end_x, end_y]) @ [np.cos(end_phi), np.sin(end_phi)] > 0.0)
        return on_road.all(axis=(1, 2))

    def _ttc_violation(self, states: np.ndarray, others: BoxSet, speeds: np.ndarray) -> np.ndarray:
        """Whether, at some step with the ego moving, the ego and a vehicle projected at constant velocity meet
        within ``ttc_threshold_s`` (0.3 s steps) ``[C]``."""
        ego = ego_boxes(states, self.context.ego, 0.0, 0.0)
        v = states[:, :, 4]
        moving = v > 0.05
        out = np.zeros(len(states), bool)
        for tau in np.arange(0.3, self.config.ttc_threshold_s, 0.3):
            ego_ahead = BoxSet(ego.centres + (v * tau)[..., None] * np.stack([np.cos(ego.yaw), np.sin(ego.yaw)], -1),
                               ego.yaw, ego.half_length, ego.half_width, ego.agents)
            heading = np.stack([np.cos(others.yaw), np.sin(others.yaw)], -1)
            them = BoxSet(others.centres + (speeds * tau)[..., None] * heading, others.yaw, others.half_length,
                          others.half_width, others.agents)
            out |= (boxes_overlap(ego_ahead, them).any(axis=1) & moving).any(axis=1)
        return out

    def _brake(self, x0: np.ndarray, speed_limit: float) -> tuple[np.ndarray, np.ndarray]:
        """PDM's emergency brake: decelerate along the centerline within nuPlan's comfort bounds."""
        lo, _ = COMFORT["lon_acc"]
        ctx, lim = self.context, self.context.limits
        return follow_reference(x0, np.full((1, self.steps), max(lo, -10.0 * x0[4])), ctx.reference, self.config.dt_s,
                                ctx.wheelbase, speed_limit, lim.delta_max, lim.delta_dot_max, lo)


def comfortable(states: np.ndarray, controls: np.ndarray, dt: float, wheelbase: float) -> np.ndarray:
    """nuPlan's comfort check of plans ``states [C, S, 6]`` / ``controls [C, S-1, 3]``: every bound holds ``[C]``."""
    v = states[:, :-1, 4]
    acc = controls[:, :, 1]
    yaw_rate = v * np.tan(states[:, :-1, 3]) / wheelbase
    jerk = np.diff(acc, axis=1) / dt
    yaw_acc = np.diff(yaw_rate, axis=1) / dt
    lo, hi = COMFORT["lon_acc"]
    return ((acc >= lo - 1e-9) & (acc <= hi + 1e-9)).all(1) & (np.abs(v * yaw_rate) <= COMFORT["lat_acc"]).all(1) & (
        np.abs(jerk) <= COMFORT["lon_jerk"]).all(1) & (np.abs(yaw_rate) <= COMFORT["yaw_rate"]).all(1) & (
        np.abs(yaw_acc) <= COMFORT["yaw_acc"]).all(1)


def _box_speeds(boxes: BoxSet, times: np.ndarray) -> np.ndarray:
    """Speeds ``[M, S]`` of the boxes from their centres over ``times``."""
    return path_speeds(boxes.centres, times)


def _on_reference(ctx: PlanningContext, boxes: BoxSet, theta0: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Arc length, signed lateral offset (left +) and path heading of every box centre ``[M, S]`` on the reference
    near the ego (nearest table point within 10 m behind to 100 m ahead)."""
    ref = ctx.reference
    window = (ref.theta >= theta0 - 10.0) & (ref.theta <= theta0 + 100.0)
    theta, xy, phi = ref.theta[window], ref.xy[window], ref.phi[window]
    if boxes.size == 0:
        empty = np.zeros(boxes.yaw.shape)
        return empty, empty, empty
    d = boxes.centres[:, :, None, :] - xy[None, None]  # [M, S, R, 2]
    nearest = np.argmin(np.einsum("msrk,msrk->msr", d, d), axis=2)
    offset = boxes.centres - xy[nearest]
    path_phi = phi[nearest]
    along = theta[nearest] + offset[..., 0] * np.cos(path_phi) + offset[..., 1] * np.sin(path_phi)
    across = -offset[..., 0] * np.sin(path_phi) + offset[..., 1] * np.cos(path_phi)
    return along, across, path_phi
