"""Risk potential field (docs/method.md §Risk potential field): oriented Gaussians at the predicted poses of agents.

``Theta^k(x, y) = gamma^k * sum_i sum_j p_ij exp(-(dx^2 / a_ij^2 + dy^2 / b^2))`` with ``(dx, dy)`` the offset to
mode ``j``'s pose rotated into that pose's heading frame and ``a_ij = a + time_gap_s * v_ij`` (the mode's predicted
speed at that stage), so the field reaches a time gap ahead of fast vehicles and stays short around standing ones
(``time_gap_s = 0``: the paper's fixed ``a``). The discount ``gamma^k`` is applied here, once; the planner adds
``q_r * Theta^k`` without discounting again. One numpy implementation (grids, plots, evaluation) and one CasADi
implementation (planner stage cost) read the same per-stage parameter vector, so they give the same numbers.
"""

from __future__ import annotations

from dataclasses import dataclass

import casadi as ca
import numpy as np
from pydantic import Field

from riskplan.config import StrictModel
from riskplan.prediction.base import AgentPrediction, path_speeds

# Columns of one mode slot in a stage parameter vector: predicted pose, the mode's probability, its field length.
SLOT_FIELDS = ("x", "y", "yaw", "p", "a")


class RiskFieldConfig(StrictModel):
    """Shape and discount of the field: ``a`` along the predicted heading, ``b`` across it (metres). The length
    along the heading grows with the predicted speed (a time gap: 0.4 s at 3 m, about 8 m at 12 m/s, where a fixed
    6 m was too short), and around a standing vehicle it is short, so the ego can pass in front of a car that waits
    for it (a fixed 6 m froze both: timeouts)."""

    a: float = Field(3.0, gt=0.0, description="Gaussian length scale along the agent's predicted heading [m]")
    b: float = Field(1.6, gt=0.0, description="Gaussian length scale across the agent's heading [m]")
    gamma: float = Field(0.98, gt=0.0, le=1.0, description="discount per planner step: stage k is scaled by gamma^k")
    time_gap_s: float = Field(0.4, ge=0.0, description="the field length grows by this times the predicted speed [s]")


@dataclass
class RiskParameters:
    """Per-stage field inputs: ``poses [S, M, 3]``, ``probabilities [S, M]`` and field lengths ``lengths [S, M]``
    (m, along the heading) of M mode slots (unused slots have probability 0), ``discount [S]`` = gamma^k, and the
    agent id of every slot ('' when unused)."""

    poses: np.ndarray
    probabilities: np.ndarray
    discount: np.ndarray
    slot_agents: list[str]
    lengths: np.ndarray

    @property
    def num_stages(self) -> int:
        return self.poses.shape[0]

    @property
    def num_slots(self) -> int:
        return self.poses.shape[1]

    def stage_vectors(self) -> np.ndarray:
        """``[S, 1 + 5 M]`` rows ``[gamma^k, x_1, y_1, yaw_1, p_1, a_1, ..., x_M, y_M, yaw_M, p_M, a_M]`` (the
        CasADi layout)."""
        slots = np.concatenate([self.poses, self.probabilities[..., None], self.lengths[..., None]], axis=-1)
        return np.concatenate([self.discount[:, None], slots.reshape(self.num_stages, -1)], axis=1)

    @classmethod
    def empty(cls, num_stages: int, num_slots: int, config: RiskFieldConfig) -> "RiskParameters":
        """No agents: every slot has probability 0, so the field is zero everywhere."""
        return cls(
            poses=np.zeros((num_stages, num_slots, 3)),
            probabilities=np.zeros((num_stages, num_slots)),
            discount=config.gamma ** np.arange(num_stages, dtype=float),
            slot_agents=[""] * num_slots,
            lengths=np.full((num_stages, num_slots), config.a),
        )

    def subset(self, stages: list[int], slots: np.ndarray) -> "RiskParameters":
        """The parameters of some stages and slots (a boolean or index array over slots)."""
        index = np.flatnonzero(slots) if np.asarray(slots).dtype == bool else np.asarray(slots)
        return RiskParameters(self.poses[stages][:, index], self.probabilities[stages][:, index],
                              self.discount[stages], [self.slot_agents[i] for i in index],
                              self.lengths[stages][:, index])


def evaluate_field(params: RiskParameters, points: np.ndarray, config: RiskFieldConfig) -> np.ndarray:
    """Field values ``[S, P]`` at points ``[P, 2]`` (the same for every stage) or ``[S, P, 2]`` (per stage)."""
    pts = np.asarray(points, dtype=float)
    if pts.ndim == 2:
        pts = np.broadcast_to(pts, (params.num_stages, *pts.shape))
    d = pts[:, :, None, :] - params.poses[:, None, :, :2]  # [S, P, M, 2]
    c = np.cos(params.poses[:, None, :, 2])
    s = np.sin(params.poses[:, None, :, 2])
    dx = c * d[..., 0] + s * d[..., 1]
    dy = -s * d[..., 0] + c * d[..., 1]
    lengths = params.lengths[:, None, :]
    gauss = np.exp(-(dx**2 / lengths**2 + dy**2 / config.b**2))
    return params.discount[:, None] * np.einsum("spm,sm->sp", gauss, params.probabilities)


def evaluate_field_grid(params: RiskParameters, xs: np.ndarray, ys: np.ndarray, config: RiskFieldConfig) -> np.ndarray:
    """Field on the grid ``xs [W] x ys [H]`` for every stage: ``[S, H, W]`` (for plots and evaluation)."""
    gx, gy = np.meshgrid(np.asarray(xs, dtype=float), np.asarray(ys, dtype=float))
    values = evaluate_field(params, np.stack([gx.ravel(), gy.ravel()], axis=1), config)
    return values.reshape(params.num_stages, *gx.shape)


def field_over_grid(params: RiskParameters, xs: np.ndarray, ys: np.ndarray, config: RiskFieldConfig,
                    stage: int | None) -> np.ndarray:  # fmt: skip
    """Field values ``[len(ys), len(xs)]`` at planner ``stage`` (clipped to the horizon), or the maximum over every
    fourth stage (None): what the pictures and episode logs show; zero where no slot is used."""
    used = params.probabilities.max(axis=0) > 0
    if not used.any():
        return np.zeros((len(ys), len(xs)))
    stages = [min(stage, params.num_stages - 1)] if stage is not None else list(range(0, params.num_stages, 4))
    return evaluate_field_grid(params.subset(stages, used), xs, ys, config).max(axis=0)


def casadi_field_function(num_slots: int, config: RiskFieldConfig, num_points: int = 1) -> ca.Function:
    """SX function ``risk(xy[2, C], stage[1 + 5 M]) -> Theta[1, C]`` of one stage at C points (the layout of
    ``stage_vectors``)."""
    xy = ca.SX.sym("xy", 2, num_points)
    stage = ca.SX.sym("stage", 1 + len(SLOT_FIELDS) * num_slots)
    weights, exponents = casadi_gaussian_terms(xy, stage, num_slots, config)
    return ca.Function("risk", [xy, stage], [ca.sum1(weights * ca.exp(-exponents))], ["xy", "stage"], ["theta"])


def casadi_gaussian_terms(xy: ca.SX, stage: ca.SX, num_slots: int, config: RiskFieldConfig) -> tuple[ca.SX, ca.SX]:
    """The field's Gaussians at points ``xy [2, C]`` as ``(w, q)``, both ``[M, C]``: ``Theta = sum_M w exp(-q)``
    with ``w = gamma^k p_j`` and the quadratic form ``q``; the planner needs ``q`` for its PSD risk Hessian."""
    dx, dy = casadi_rotated_offsets(xy, stage, num_slots)
    width = len(SLOT_FIELDS)
    probabilities = ca.vertcat(*(stage[width * m + 4] for m in range(num_slots)))
    lengths = ca.repmat(ca.vertcat(*(stage[width * m + 5] for m in range(num_slots))), 1, xy.shape[1])
    weights = ca.repmat(stage[0] * probabilities, 1, xy.shape[1])
    return weights, dx**2 / lengths**2 + dy**2 / config.b**2


def casadi_rotated_offsets(xy: ca.SX, stage: ca.SX, num_slots: int) -> tuple[ca.SX, ca.SX]:
    """Offsets ``(dx, dy)``, each ``[M, C]``, of points ``xy [2, C]`` to every slot's pose in that pose's heading
    frame; each slot's rotation is built once and shared by the points."""
    dxs, dys = [], []
    for m in range(num_slots):
        x_j, y_j, yaw_j = (stage[1 + len(SLOT_FIELDS) * m + i] for i in range(3))
        c, s = ca.cos(yaw_j), ca.sin(yaw_j)
        ddx, ddy = xy[0, :] - x_j, xy[1, :] - y_j
        dxs.append(c * ddx + s * ddy)
        dys.append(-s * ddx + c * ddy)
    return ca.vertcat(*dxs), ca.vertcat(*dys)


def risk_parameters(
    predictions: dict[str, AgentPrediction],
    times: np.ndarray,
    ego_xy: np.ndarray,
    config: RiskFieldConfig,
    max_agents: int,
    max_modes: int,
    mode_coverage: float = 0.95,
) -> RiskParameters:
    """Slot parameters at planner ``times`` (seconds from now, stage k = times[k]): the ``max_agents`` agents nearest
    to ``ego_xy`` now (over their kept modes), each pruned to its likeliest modes covering ``mode_coverage`` (at most
    ``max_modes``)."""
    times = np.asarray(times, dtype=float)
    params = RiskParameters.empty(len(times), max_agents * max_modes, config)
    pruned = {aid: pred.pruned(mode_coverage, max_modes) for aid, pred in predictions.items()}
    now_and_times = np.concatenate([[0.0], times])
    poses = {aid: pred.at_times(now_and_times) for aid, pred in pruned.items()}  # one call: now too
    ego = np.asarray(ego_xy)[:2]
    distance = {aid: float(np.sqrt(np.min(np.add.reduce((p[:, 0, :2] - ego) ** 2, axis=1))))  # linalg.norm's sums
                for aid, p in poses.items()}
    nearest = sorted(predictions, key=lambda aid: (distance[aid], aid))[:max_agents]
    for i, agent_id in enumerate(nearest):
        pred = pruned[agent_id]
        sl = slice(i * max_modes, i * max_modes + pred.num_modes)
        params.poses[:, sl] = poses[agent_id][:, 1:].transpose(1, 0, 2)
        params.probabilities[:, sl] = pred.probabilities[None, :]
        if config.time_gap_s > 0:
            params.lengths[:, sl] = config.a + config.time_gap_s * path_speeds(poses[agent_id][:, 1:, :2], times).T
        params.slot_agents[sl] = [agent_id] * pred.num_modes
    return params
