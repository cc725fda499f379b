"""GPIR-style planner (Cheng et al., ICRA 2022, code jchengai/gpir): the path is the reference, moving vehicles enter
through its s-t planner, a search over constant-acceleration stages and a speed QP.

Per step (``gp_planner/gp_planner.cc``, ``st_plan/``):
1. s-t obstacles: the ego box (length, 1.2 x width) slid along the path in 1 m steps against every kept predicted
   box (length, 1.2 x width) at each 0.1 s of 8 s gives the blocked ``[s_l, s_u]`` per time (``HasOverlapWith``).
2. Search (``SearchWithLocalTruncation``): 8 stages of 1 s, 13 constant accelerations (0, six up to +2, six down to
   -4 m/s^2), negative speeds dropped; stage cost ``3 |v_mid - v_ref|`` plus, at 5 sub-samples, infeasible within
   1 m of a blocked interval and ``10 * 10 / d`` under 2.5 m (``st_node.cc``); after each stage the nodes are sorted by
   s and grouped (window 0.1 m, x1.3 per stage), the cheapest of each group kept.
3. Speed QP (OSQP): piecewise quintic s(t), 1 s knots, cost ``1e-5 |c|^2 + 5 acc^2 + 20 jerk^2 + 20 (s - s_search)^2``,
   start s and v fixed, s(t) kept in the free corridor at the knots and non-decreasing.
Reference speed ``min(v_max, sqrt(2.0 / |kappa|))`` (``navigation_map.cc``).

Where we differ from the source: the GP path only reacts to static obstacles, which our scenarios lack, so the
path is the reference itself and its incremental lateral refinement never triggers (the reference speed already
bounds lateral acceleration); predicted boxes come from our predictor (CSP: constant velocity along the heading,
GPIR's own mock predictor follows the lane); obstacles entirely behind the ego at t = 0 (followers) are left out of
the s-t graph; the speed profile is tracked by our pure-pursuit bicycle rollout.
"""

from __future__ import annotations

import time
from typing import Literal

import numpy as np
import osqp
from pydantic import Field
from scipy import sparse

from riskplan.config import StrictModel
from riskplan.planning.base import AgentState, Plan, PlanningContext, StatelessPlanner
from riskplan.planning.safety import boxes_overlap, ego_boxes, predicted_boxes
from riskplan.planning.tracking import follow_reference, on_reference
from riskplan.prediction.base import AgentPrediction

ACCELERATIONS = tuple([0.0] + [2.0 * k / 6 for k in range(1, 7)] + [-4.0 * k / 6 for k in range(1, 7)])


class GPIRConfig(StrictModel):
    """GPIR's s-t graph, search and speed QP (the source's values)."""

    name: Literal["gpir_st"] = "gpir_st"
    horizon_s: float = Field(8.0, gt=0.0)
    stages: int = Field(8, ge=1, description="search stages over the horizon")
    accelerations: tuple[float, ...] = Field(ACCELERATIONS, min_length=1)
    grid_dt_s: float = Field(0.1, gt=0.0, description="s-t grid time step")
    sweep_step_m: float = Field(1.0, gt=0.0, description="ego box slid along the path in these steps")
    path_length_m: float = Field(150.0, gt=0.0)
    width_inflation: float = Field(1.2, gt=0.0, description="boxes widened by this factor")
    prune_window_m: float = Field(0.1, gt=0.0)
    prune_growth: float = Field(1.3, ge=1.0)
    speed_weight: float = 3.0
    infeasible_distance_m: float = 1.0
    cost_distance_m: float = 2.5
    obstacle_weight: float = 10.0
    sub_samples: int = Field(5, ge=1)
    lateral_acc_coefficient: float = Field(2.0, gt=0.0, description="v_ref = sqrt(this / |kappa|)")
    qp_weight_acc: float = 5.0
    qp_weight_jerk: float = 20.0
    qp_weight_reference: float = 20.0
    qp_regularisation: float = 1e-5
    probability_floor: float = Field(0.05, ge=0.0, le=1.0)


class GPIRPlanner(StatelessPlanner):
    """``plan`` builds the s-t graph, searches it, smooths the result with the QP and tracks it along the path."""

    def __init__(self, config: GPIRConfig, context: PlanningContext):
        self.config, self.context = config, context
        self.times = config.grid_dt_s * np.arange(int(round(config.horizon_s / config.grid_dt_s)) + 1)
        self._kappa = np.abs(np.gradient(context.reference.phi, context.reference.theta))
        self._qp = self._qp_matrices()

    def plan(self, ego_state: np.ndarray, predictions: dict[str, AgentPrediction], speed_limit: float,
             agents: dict[str, AgentState] | None = None) -> Plan:
        start = time.perf_counter()
        ctx = self.context
        x0 = on_reference(ctx.reference, ego_state)
        s0, v0 = float(x0[5]), float(ego_state[4])
        blocked = self.blocked_intervals(predictions, agents or {}, s0, speed_limit)
        search = self.search(s0, v0, blocked, speed_limit)
        status = "solved"
        if search is None:
            accel, status = np.full(self._steps(), ctx.limits.a_min), "brake"
        else:
            accel = self.speed_qp(s0, v0, search, blocked)
        states, controls = follow_reference(x0, accel[None], ctx.reference, ctx.Ts, ctx.wheelbase, speed_limit,
                                            ctx.limits.delta_max, ctx.limits.delta_dot_max, ctx.limits.a_min)
        return Plan(states[0], controls[0], status, time.perf_counter() - start, 0, 0.0, meta={"search": search})

    def _steps(self) -> int:
        return int(round(min(4.0, self.config.horizon_s) / self.context.Ts))

    # ----------------------------------------------------------------------------------------------- s-t graph
    def blocked_intervals(self, predictions: dict[str, AgentPrediction], agents: dict[str, AgentState], s0: float,
                          speed_limit: float) -> list[list[tuple[float, float]]]:
        """Per grid time, the blocked ``[s_l, s_u]`` (rear-axle arc lengths) of every obstacle ahead."""
        cfg, ctx = self.config, self.context
        reach = min(cfg.path_length_m, max(speed_limit, 1.0) * cfg.horizon_s + 20.0)
        s = s0 + np.arange(0.0, reach + 1e-9, cfg.sweep_step_m)
        poses = ctx.reference.evaluate(s)  # rear-axle poses on the path
        widen = ctx.ego.width * (cfg.width_inflation - 1.0) / 2  # 1.2 x width = 0.1 x width more on each side
        ego = ego_boxes(np.broadcast_to(poses[:, None], (len(s), len(self.times), 3)), ctx.ego, 0.0, widen)
        others = predicted_boxes(predictions, agents, self.times, cfg.probability_floor, 0.0)
        intervals: list[list[tuple[float, float]]] = [[] for _ in range(len(self.times))]
        if others.size == 0:
            return intervals
        others.half_width = others.half_width * cfg.width_inflation
        hits = boxes_overlap(ego, others)  # [P, M, T]
        for m in range(others.size):
            times = np.flatnonzero(hits[:, m].any(axis=0))
            if len(times) == 0 or hits[0, m, times[0]]:  # it reaches the ego's own spot first: a follower
                continue
            for k in times:
                rows = np.flatnonzero(hits[:, m, k])
                intervals[k].append((float(s[rows.min()]), float(s[rows.max()])))
        return intervals

    def _distance(self, s: np.ndarray, k: np.ndarray, blocked) -> np.ndarray:
        """Distance in s from positions ``s`` at grid indices ``k`` to the nearest blocked interval (inf: none)."""
        out = np.full(s.shape, np.inf)
        for idx in np.unique(k):
            mask = k == idx
            for lo, hi in blocked[int(idx)]:
                d = np.maximum(np.maximum(lo - s[mask], s[mask] - hi), 0.0)
                out[mask] = np.minimum(out[mask], d)
        return out

    # ------------------------------------------------------------------------------------------------- search
    def search(self, s0: float, v0: float, blocked, speed_limit: float) -> np.ndarray | None:
        """The cheapest stage sequence as s at every grid time ``[T]``; None when every node became infeasible."""
        cfg = self.config
        stage_s = cfg.horizon_s / cfg.stages
        acc = np.asarray(cfg.accelerations)
        taus = stage_s * np.arange(1, cfg.sub_samples + 1) / cfg.sub_samples
        s, v, cost = np.array([s0]), np.array([v0]), np.array([0.0])
        history = []  # per stage: (parent index, acceleration) of every kept node
        ref = self.context.reference
        for stage in range(cfg.stages):
            S = s[:, None, None] + v[:, None, None] * taus + 0.5 * acc[None, :, None] * taus**2  # [n, A, J]
            v_end = v[:, None] + acc[None] * stage_s
            ok = v_end >= 0.0
            k = np.clip(np.round((stage * stage_s + taus) / cfg.grid_dt_s).astype(int), 0, len(self.times) - 1)
            d = self._distance(S.reshape(-1), np.broadcast_to(k, S.shape).reshape(-1), blocked).reshape(S.shape)
            ok &= (d > cfg.infeasible_distance_m).all(axis=2)
            obstacle = np.where(d < cfg.cost_distance_m, cfg.obstacle_weight * 10.0 / np.maximum(d, 1e-3), 0.0).sum(2)
            s_mid = s[:, None] + v[:, None] * stage_s / 2 + 0.5 * acc[None] * (stage_s / 2) ** 2
            v_mid = v[:, None] + acc[None] * stage_s / 2
            kappa = np.interp(s_mid, ref.theta, self._kappa)
            v_ref = np.minimum(speed_limit, np.sqrt(cfg.lateral_acc_coefficient / np.maximum(kappa, 1e-6)))
            total = cost[:, None] + cfg.speed_weight * np.abs(v_mid - v_ref) * stage_s + obstacle
            parent, a_index = np.nonzero(ok)
            if len(parent) == 0:
                return None
            s_new, v_new = S[parent, a_index, -1], v_end[parent, a_index]
            c_new = total[parent, a_index]
            window = cfg.prune_window_m * cfg.prune_growth**stage
            groups = np.floor(s_new / window).astype(np.int64)
            order = np.lexsort((c_new, groups))
            keep = order[np.concatenate([[True], groups[order][1:] != groups[order][:-1]])]
            history.append((parent[keep], acc[a_index[keep]]))
            s, v, cost = s_new[keep], v_new[keep], c_new[keep]
        return self._trace(s0, v0, history, int(np.argmin(cost)), stage_s)

    def _trace(self, s0: float, v0: float, history, best: int, stage_s: float) -> np.ndarray:
        """s at every grid time along the stage accelerations that lead to node ``best``."""
        accs = []
        for parents, accels in reversed(history):
            accs.append(accels[best])
            best = parents[best]
        accs = accs[::-1]
        t = self.times
        stage = np.minimum((t // stage_s).astype(int), len(accs) - 1)
        out, s, v = np.empty_like(t), s0, v0
        for j, a in enumerate(accs):  # closed form per stage
            in_stage = stage == j
            tau = t[in_stage] - j * stage_s
            out[in_stage] = s + v * tau + 0.5 * a * tau**2
            s, v = s + v * stage_s + 0.5 * a * stage_s**2, v + a * stage_s
        return out

    # --------------------------------------------------------------------------------------------------- QP
    def _qp_matrices(self) -> dict[str, np.ndarray]:
        """The parts of the QP that do not change between steps: Hessian, constraint rows (samples, start,
        continuity, knots) and the rows that evaluate the acceleration at the planner's steps."""
        cfg, segments = self.config, self.config.stages
        seg_s = cfg.horizon_s / segments
        n = 6 * segments
        falling = np.array([[np.prod(np.arange(i - r + 1, i + 1)) if i >= r else 0.0 for i in range(6)]
                            for r in range(4)])  # i! / (i - r)!

        def rows(t: np.ndarray, order: int) -> np.ndarray:
            """Rows evaluating the order-th time derivative of s at times ``t`` (the segment holding each)."""
            k = np.minimum((t // seg_s).astype(int), segments - 1)
            tau = (t - k * seg_s) / seg_s
            powers = np.maximum(np.arange(6) - order, 0)
            values = falling[order] * np.where(np.arange(6) >= order, tau[:, None] ** powers, 0.0) / seg_s**order
            out = np.zeros((len(t), n))
            for j in range(6):
                out[np.arange(len(t)), 6 * k + j] = values[:, j]
            return out

        gram = np.zeros((6, 6))
        for r, weight in ((2, cfg.qp_weight_acc), (3, cfg.qp_weight_jerk)):
            i, j = np.meshgrid(np.arange(6), np.arange(6), indexing="ij")
            with np.errstate(divide="ignore", invalid="ignore"):
                g = falling[r][:, None] * falling[r][None] / (i + j - 2 * r + 1) / seg_s ** (2 * r - 1)
            gram += weight * np.where((i >= r) & (j >= r), g, 0.0)
        samples = rows(self.times[1:], 0)
        hessian = cfg.qp_regularisation * np.eye(n) + np.kron(np.eye(segments), gram)
        hessian += cfg.qp_weight_reference * samples.T @ samples
        knots = seg_s * np.arange(1, segments)
        continuity = [rows(knots - 1e-9, r) - rows(knots + 1e-9, r) for r in range(4)]
        end = rows(np.array([cfg.horizon_s - 1e-9]), 0)
        steps = self.context.Ts * np.arange(self._steps())
        return {"P": np.triu(hessian), "samples": samples, "A": np.vstack(
            [rows(self.times[1:], 1), rows(np.zeros(1), 0), rows(np.zeros(1), 1), *continuity,
             rows(knots - 1e-9, 0), end]), "acc": rows(steps, 2), "knots": np.append(knots, cfg.horizon_s)}

    def speed_qp(self, s0: float, v0: float, s_search: np.ndarray, blocked) -> np.ndarray:
        """Accelerations at the planner's steps from the piecewise quintic fitted by OSQP (the search's own when
        OSQP does not solve)."""
        cfg = self.config
        qp = self._qp
        q = -cfg.qp_weight_reference * qp["samples"].T @ s_search[1:]
        lower = [np.zeros(len(self.times) - 1), [s0, v0], np.zeros(4 * (cfg.stages - 1))]
        upper = [np.full(len(self.times) - 1, np.inf), [s0, v0], np.zeros(4 * (cfg.stages - 1))]
        for t in qp["knots"]:  # the free corridor around the search result at every knot
            i = min(int(round(t / cfg.grid_dt_s)), len(blocked) - 1)
            lo, hi = -np.inf, np.inf
            for a, b in blocked[i]:
                if b < s_search[i]:
                    lo = max(lo, b + cfg.infeasible_distance_m)
                elif a > s_search[i]:
                    hi = min(hi, a - cfg.infeasible_distance_m)
            lower.append([min(lo, s_search[i])])
            upper.append([max(hi, s_search[i])])
        solver = osqp.OSQP()
        solver.setup(sparse.csc_matrix(qp["P"]), q, sparse.csc_matrix(qp["A"]), np.concatenate(lower),
                     np.concatenate(upper), verbose=False, eps_abs=1e-6, eps_rel=1e-6, max_iter=20000, polishing=True)
        result = solver.solve(raise_error=False)
        if result.info.status not in ("solved", "solved inaccurate"):
            steps = self.context.Ts * np.arange(self._steps())
            return np.interp(steps, self.times, np.gradient(np.gradient(s_search, self.times), self.times))
        return qp["acc"] @ result.x
