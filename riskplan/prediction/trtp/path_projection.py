"""Decoded TRTP modes measured against, and snapped to, the candidate path each was decoded for (numpy).

All arrays are in one planar frame (the target's frame in practice), metres. A path is a polyline ``[L, 2]``; a
point's projection onto it is its closest point on the polyline (ties: the first segment), giving an arc length
``s`` in ``[0, length]`` and a signed lateral offset ``d`` (left of the direction of travel positive). Points whose
closest point is an end vertex and that lie ahead of the last (or behind the first) segment are "beyond the end":
their ``s`` is measured along that end segment's extension (``s > length`` or ``s < 0``) and ``d`` across it, which
is how ``PathFrame.to_xy`` extends a path while decoding.

``snap_to_path`` is the inference-time repair of ``TRTPDecodeConfig``: the lateral offset is clipped to a bound (the
target's own offset now allowed at first, shrinking to the bound over ``lateral_converge_s``) and, optionally,
progress beyond the path's end is held at the end; the points moved are rebuilt on the polyline.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from pydantic import Field

from riskplan.config import StrictModel

_MIN_SEGMENT = 1e-9


class TRTPDecodeConfig(StrictModel):
    """Inference-time post-processing of TRTP's modes (no retraining; all off by default = the network's output)."""

    lateral_bound_m: float | None = Field(
        None, gt=0.0, description="clip each decoded point's lateral offset from its own path to this (m); "
        "the target's own offset now |d0| is allowed at first (see lateral_converge_s); None: off"
    )
    lateral_converge_s: float | None = Field(
        None, ge=0.0, description="the allowed offset shrinks linearly from |d0| to lateral_bound_m over this many "
        "seconds (0: lateral_bound_m from the first step); None: |d0| stays allowed over the whole horizon"
    )
    stop_at_path_end: bool = Field(
        False, description="hold progress beyond the end of a mode's path at the path's end (no straight extension)"
    )
    merge_radius_m: float | None = Field(
        None, gt=0.0, description="merge modes whose largest pointwise distance to a more probable mode is below "
        "this (m), adding up their probabilities (mode_merging.py; after the repair above); None: off"
    )

    @property
    def active(self) -> bool:
        return self.lateral_bound_m is not None or self.stop_at_path_end


@dataclass
class PathCoordinates:
    """Projection of points ``[..., T]`` onto a path: arc length ``s`` (m, may leave ``[0, length]`` beyond the
    ends), signed lateral offset ``d`` (m, left positive) and the path's ``length`` (m)."""

    s: np.ndarray
    d: np.ndarray
    length: float

    @property
    def beyond_end(self) -> np.ndarray:
        """Points ahead of the path's last pose (bool ``[..., T]``)."""
        return self.s > self.length

    @property
    def before_start(self) -> np.ndarray:
        """Points behind the path's first pose (bool ``[..., T]``)."""
        return self.s < 0.0


def _segments(path_xy: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Start points ``[S, 2]``, unit tangents ``[S, 2]``, lengths ``[S]`` and start arc lengths ``[S]`` of the
    polyline's non-degenerate segments (S >= 1; a polyline of one repeated point gets the +x direction)."""
    a, b = path_xy[:-1], path_xy[1:]
    seg = np.linalg.norm(b - a, axis=-1)
    keep = seg > _MIN_SEGMENT
    if not keep.any():
        return path_xy[:1], np.array([[1.0, 0.0]]), np.zeros(1), np.zeros(1)
    a, b, seg = a[keep], b[keep], seg[keep]
    s_start = np.concatenate([[0.0], np.cumsum(seg)[:-1]])
    return a, (b - a) / seg[:, None], seg, s_start


def project_onto_path(points: np.ndarray, path_xy: np.ndarray) -> PathCoordinates:
    """``points [..., 2]`` onto the polyline ``path_xy [L, 2]`` (see the module docstring)."""
    path_xy = np.asarray(path_xy, dtype=float)[:, :2]
    pts = np.asarray(points, dtype=float)[..., :2]
    a, t, seg, s_start = _segments(path_xy)
    rel = pts[..., None, :] - a  # [..., S, 2]
    along = np.einsum("...sk,sk->...s", rel, t)
    clipped = np.clip(along, 0.0, seg)
    foot = a + clipped[..., None] * t
    dist = np.linalg.norm(pts[..., None, :] - foot, axis=-1)
    best = np.argmin(dist, axis=-1)  # [...]
    last = len(seg) - 1
    # Beyond either end: measure along the end segment's extension, as the decoder extends the path.
    ahead = (best == last) & (np.take_along_axis(along, best[..., None], -1)[..., 0] > seg[last])
    behind = (best == 0) & (along[..., 0] < 0.0)
    u = np.take_along_axis(clipped, best[..., None], -1)[..., 0]
    u = np.where(ahead | behind, np.take_along_axis(along, best[..., None], -1)[..., 0], u)
    tb, ab = t[best], a[best]
    r = pts - ab
    d = tb[..., 0] * r[..., 1] - tb[..., 1] * r[..., 0]  # cross(t, p - a)
    return PathCoordinates(s_start[best] + u, d, float(seg.sum()))


def point_on_path(path_xy: np.ndarray, s: np.ndarray, d: np.ndarray) -> np.ndarray:
    """Points ``[..., 2]`` at arc lengths ``s [...]`` and lateral offsets ``d [...]`` of the polyline
    ``path_xy [L, 2]`` (the inverse of ``project_onto_path`` away from corners; beyond the ends the end segments
    are extended straight)."""
    a, t, seg, s_start = _segments(np.asarray(path_xy, dtype=float)[:, :2])
    s, d = np.asarray(s, dtype=float), np.asarray(d, dtype=float)
    idx = np.clip(np.searchsorted(s_start, s, side="right") - 1, 0, len(seg) - 1)
    along = s - s_start[idx]
    tx, ty = t[idx, 0], t[idx, 1]
    return np.stack([a[idx, 0] + along * tx - d * ty, a[idx, 1] + along * ty + d * tx], axis=-1)


def lateral_bounds(d0: float, steps: int, dt: float, cfg: TRTPDecodeConfig) -> np.ndarray:
    """Allowed absolute lateral offset (m) at each of ``steps`` future steps ``dt`` s apart (step i at
    ``(i + 1) dt``): ``max(b, |d0| r(t))`` with b = ``cfg.lateral_bound_m``, r = 1 without convergence, else
    ``clip(1 - t / lateral_converge_s, 0, 1)``. Infinite when no bound is set."""
    if cfg.lateral_bound_m is None:
        return np.full(steps, np.inf)
    t = dt * np.arange(1, steps + 1)
    if cfg.lateral_converge_s is None:
        keep = np.ones(steps)
    elif cfg.lateral_converge_s == 0.0:
        keep = np.zeros(steps)
    else:
        keep = np.clip(1.0 - t / cfg.lateral_converge_s, 0.0, 1.0)
    return np.maximum(cfg.lateral_bound_m, abs(d0) * keep)


def snap_to_path(
    trajectory: np.ndarray, path_xy: np.ndarray, cfg: TRTPDecodeConfig, dt: float = 0.5
) -> np.ndarray:
    """One mode ``trajectory [T, >=3]`` (x, y, yaw, ...; steps ``dt`` s apart, the first one step after now)
    decoded for ``path_xy [L, 2]``, repaired per ``cfg``: lateral offsets clipped to ``lateral_bounds`` (d0: the
    offset of the frame's origin, the target now), progress past the end held at the end (``stop_at_path_end``).
    Yaw is re-derived from the repaired motion where a point moved (held at the previous yaw where the mode stands
    still); other columns are kept. Returns a new ``[T, >=3]`` array."""
    out = np.array(trajectory, dtype=float, copy=True)
    if not cfg.active:
        return out
    coords = project_onto_path(out[:, :2], path_xy)
    s, d = coords.s, coords.d
    if cfg.stop_at_path_end:
        s = np.minimum(s, coords.length)
    if cfg.lateral_bound_m is not None:
        bound = lateral_bounds(float(project_onto_path(np.zeros(2), path_xy).d), len(out), dt, cfg)
        d = np.clip(d, -bound, bound)
    moved = (s != coords.s) | (d != coords.d)
    if not moved.any():
        return out
    out[moved, :2] = point_on_path(path_xy, s[moved], d[moved])
    if out.shape[1] >= 3:
        prev = np.vstack([np.zeros((1, 2)), out[:-1, :2]])
        step = out[:, :2] - prev
        fresh = np.linalg.norm(step, axis=-1) > 1e-3
        yaw = out[:, 2].copy()
        for i in np.flatnonzero(moved):
            yaw[i] = np.arctan2(step[i, 1], step[i, 0]) if fresh[i] else (yaw[i - 1] if i > 0 else yaw[i])
        out[:, 2] = yaw
    return out


def snap_modes(trajectories: np.ndarray, paths: np.ndarray, cfg: TRTPDecodeConfig, dt: float = 0.5) -> np.ndarray:
    """``snap_to_path`` for every mode: ``trajectories [K, T, >=3]`` (steps ``dt`` s apart) decoded for
    ``paths [K, L, >=2]`` (mode k for path k, one frame). A loop over modes (about 50 us each): meant for
    evaluation, not the closed loop."""
    if not cfg.active:
        return np.asarray(trajectories, dtype=float)
    return np.stack([snap_to_path(t, p[:, :2], cfg, dt) for t, p in zip(trajectories, paths)])
