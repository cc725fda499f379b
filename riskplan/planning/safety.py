"""Oriented-box geometry of plans and forecasts: the ego's boxes along a plan, each predicted mode's boxes at the
same instants (stretched forward by a time gap), and their separating-axis overlap test, compiled. The decision layer
(``riskplan.planning.decision``) and the sampling baselines (PDM-Closed, GPIR s-t) check plans with it; the closed
loop's time to collision uses the same test.

Frames: world metres, yaw rad CCW from +x; ego states ``[x, y, yaw, delta, v, theta]`` of the rear axle.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numba import njit

from riskplan.geometry import offset_along
from riskplan.planning.base import AgentState, EgoGeometry
from riskplan.prediction.base import AgentPrediction, path_speeds

ALIGNED_YAW = np.pi / 4  # a vehicle behind the ego heading within this of the ego's heading is a follower


@dataclass
class BoxSet:
    """Oriented boxes over time: ``centres [M, S, 2]``, ``yaw [M, S]``, half sizes ``[M, S]``; ``agents [M]``."""

    centres: np.ndarray
    yaw: np.ndarray
    half_length: np.ndarray
    half_width: np.ndarray
    agents: list[str]

    @property
    def size(self) -> int:
        return len(self.agents)


@dataclass
class PredictedPoses:
    """The checked modes of every agent at the checked times, before they become boxes: ``poses [M, S, 3]`` (m, m,
    rad), ``speeds [M, S]`` (m/s), box ``lengths`` and ``widths [M]`` (m), ``agents [M]``, ``probabilities [M]``."""

    poses: np.ndarray
    speeds: np.ndarray
    lengths: np.ndarray
    widths: np.ndarray
    agents: list[str]
    probabilities: np.ndarray

    @classmethod
    def of(cls, predictions: dict[str, AgentPrediction], agents: dict[str, AgentState], times: np.ndarray,
           probability_floor: float) -> "PredictedPoses":
        """Each agent's modes with probability >= ``probability_floor`` (and its likeliest) at ``times [S]``
        (seconds from now); sizes from ``agents`` (4.5 x 1.8 m when unknown)."""
        poses, lengths, widths, ids, probabilities = [], [], [], [], []
        for agent_id, pred in predictions.items():
            keep = kept_modes(pred.probabilities, probability_floor)
            poses.append(pred.at_times(times)[keep])  # [K, S, 3]
            probabilities.append(pred.probabilities[keep])
            observed = agents.get(agent_id, AgentState())
            kept = int(keep.sum())
            lengths += [observed.length] * kept
            widths += [observed.width] * kept
            ids += [agent_id] * kept
        stacked = np.concatenate(poses) if poses else np.zeros((0, len(times), 3))
        p = np.concatenate(probabilities) if probabilities else np.zeros(0)
        return cls(stacked, path_speeds(stacked[..., :2], times), np.array(lengths), np.array(widths), ids, p)

    def boxes(self, time_gap_s: float) -> BoxSet:
        """The boxes, stretched forward by speed * ``time_gap_s`` (s)."""
        stretch = self.speeds * time_gap_s
        yaw = np.ascontiguousarray(self.poses[..., 2])
        heading = np.stack([np.cos(yaw), np.sin(yaw)], axis=-1)
        half_width = np.repeat(self.widths[:, None] / 2, yaw.shape[1], axis=1)
        return BoxSet(self.poses[..., :2] + heading * stretch[..., None] / 2, yaw,
                      self.lengths[:, None] / 2 + stretch / 2, half_width, list(self.agents))


def kept_modes(probabilities: np.ndarray, floor: float) -> np.ndarray:
    """``[K]`` bool: the modes of one agent at least ``floor`` likely, and its likeliest."""
    return (probabilities >= floor) | (np.arange(len(probabilities)) == np.argmax(probabilities))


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
