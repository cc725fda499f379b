"""Arc-length parameterised smooth reference path ``(X(theta), Y(theta), Phi(theta))`` for the MPCC planner.

The route centerline is resampled, smoothed with a cubic smoothing spline and re-parameterised by arc length; the
same tables serve numpy evaluation and CasADi B-spline interpolants the planner uses symbolically.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import casadi as ca
import numpy as np
from numba import njit
from scipy.interpolate import splev, splprep

from riskplan.maps.lane_graph import arc_lengths


@dataclass
class ReferencePath:
    """Tables of the reference at arc lengths ``theta`` (uniform spacing), with smooth interpolants."""

    theta: np.ndarray  # [M] arc length, uniform
    xy: np.ndarray  # [M, 2]
    phi: np.ndarray  # [M] unwrapped heading
    length: float  # arc length of the route itself (the tables extend past it)

    @classmethod
    def from_polyline(
        cls, points: np.ndarray, spacing: float = 0.5, smoothing: float = 0.1, extension: float = 60.0
    ) -> "ReferencePath":
        """Smooth ``points [P, 2]`` and tabulate every ``spacing`` metres; extend straight by ``extension`` metres
        past the end so the horizon never runs off the table."""
        pts = np.asarray(points, dtype=float)[:, :2]
        keep = np.concatenate([[True], np.linalg.norm(np.diff(pts, axis=0), axis=1) > 1e-6])
        pts = pts[keep]
        s_raw = arc_lengths(pts)
        # Densify before smoothing so the spline follows the polyline evenly.
        dense_s = np.linspace(0.0, s_raw[-1], max(int(s_raw[-1] / 0.25), 4))
        dense = np.stack([np.interp(dense_s, s_raw, pts[:, i]) for i in range(2)], axis=1)
        tck, _ = splprep([dense[:, 0], dense[:, 1]], u=dense_s / dense_s[-1], s=smoothing * len(dense) * 0.01, k=3)
        u = np.linspace(0.0, 1.0, len(dense) * 4)
        sm = np.stack(splev(u, tck), axis=1)
        s_sm = arc_lengths(sm)
        length = float(s_sm[-1])
        theta = np.arange(0.0, length + extension + spacing, spacing)
        xy_in = np.stack([np.interp(np.minimum(theta, length), s_sm, sm[:, i]) for i in range(2)], axis=1)
        end_dir = pts[-1] - pts[-2]  # the route's own final direction (spline ends are less reliable)
        end_dir = end_dir / np.linalg.norm(end_dir)
        beyond = theta > length
        xy_in[beyond] = sm[-1] + np.outer(theta[beyond] - length, end_dir)
        d = np.gradient(xy_in, theta, axis=0)
        phi = np.unwrap(np.arctan2(d[:, 1], d[:, 0]))
        return cls(theta=theta, xy=xy_in, phi=phi, length=length)

    def evaluate(self, theta: np.ndarray | float) -> np.ndarray:
        """Reference poses ``[..., 3]`` (X, Y, Phi) at ``theta`` (numpy, linear in the fine table)."""
        t = np.clip(np.asarray(theta, dtype=float), self.theta[0], self.theta[-1])
        return np.stack(
            [np.interp(t, self.theta, self.xy[:, 0]), np.interp(t, self.theta, self.xy[:, 1]), np.interp(t, self.theta, self.phi)],
            axis=-1,
        )

    def project(self, x: float, y: float, theta_guess: float | None = None, window: float = 20.0) -> float:
        """Arc length of the table point closest to (x, y) (m), searched within ``window`` of ``theta_guess`` when
        given (the whole table when none lies there)."""
        guess = np.nan if theta_guess is None else float(theta_guess)
        return float(self.theta[_nearest_point(*self.columns[:3], float(x), float(y), guess, float(window))])

    def errors(self, x: float, y: float, theta: float) -> tuple[float, float]:
        """Contouring and lag error of point (x, y) against the reference at ``theta`` (docs/method.md §MPCC)."""
        X, Y, phi = self.evaluate(theta)
        dx, dy = X - x, Y - y
        return float(np.sin(phi) * dx - np.cos(phi) * dy), float(np.cos(phi) * dx + np.sin(phi) * dy)

    @cached_property
    def columns(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """The tables as contiguous float arrays ``theta, X, Y, Phi`` (each ``[M]``; m, m, m, rad) for compiled
        lookups (``riskplan.planning.tracking``)."""
        return tuple(np.ascontiguousarray(c, dtype=float) for c in (self.theta, self.xy[:, 0], self.xy[:, 1], self.phi))

    @cached_property
    def casadi_interpolants(self) -> tuple[ca.Function, ca.Function, ca.Function]:
        """B-spline interpolants X(theta), Y(theta), Phi(theta) usable inside SX expressions."""
        grid = [self.theta.tolist()]
        return (
            ca.interpolant("X_ref", "bspline", grid, self.xy[:, 0].tolist()),
            ca.interpolant("Y_ref", "bspline", grid, self.xy[:, 1].tolist()),
            ca.interpolant("Phi_ref", "bspline", grid, self.phi.tolist()),
        )


@njit(cache=True, error_model="numpy")
def _nearest_point(theta: np.ndarray, xs: np.ndarray, ys: np.ndarray, x: float, y: float, guess: float,
                   window: float) -> int:
    """Index of the table point ``(xs, ys) [M]`` nearest ``(x, y)`` (the first of equals) among those with
    ``|theta - guess| <= window`` (every point when ``guess`` is nan or none is that close)."""
    near = np.abs(theta - guess) <= window  # none for a nan guess
    searched = near if near.any() else np.ones(len(theta), dtype=np.bool_)
    best, nearest = np.inf, -1
    for i in range(len(theta)):
        dx, dy = xs[i] - x, ys[i] - y
        if searched[i] and (nearest < 0 or dx * dx + dy * dy < best):
            best, nearest = dx * dx + dy * dy, i
    return nearest


@njit(cache=True, error_model="numpy")
def project_on_polyline(xs: np.ndarray, ys: np.ndarray, x: float, y: float) -> float:
    """Arc length (m) along the polyline ``(xs, ys) [P]`` of its point nearest ``(x, y)``: shapely's
    ``LineString.project`` in GEOS's arithmetic (``LengthIndexOfPoint``: the first segment of least distance, its
    projection factor clamped to [0, 1]), bit for bit, without building geometries (the simulator asks every step)."""
    best, measure, start = np.inf, 0.0, 0.0
    for i in range(len(xs) - 1):
        ax, ay, bx, by = xs[i], ys[i], xs[i + 1], ys[i + 1]
        dx, dy = bx - ax, by - ay
        len2 = dx * dx + dy * dy
        length = np.sqrt((ax - bx) * (ax - bx) + (ay - by) * (ay - by))
        if ax == bx and ay == by:  # Distance::pointToSegment of a degenerate segment
            distance = np.sqrt((x - ax) * (x - ax) + (y - ay) * (y - ay))
        else:
            r = ((x - ax) * dx + (y - ay) * dy) / len2
            if r <= 0.0:
                distance = np.sqrt((x - ax) * (x - ax) + (y - ay) * (y - ay))
            elif r >= 1.0:
                distance = np.sqrt((x - bx) * (x - bx) + (y - by) * (y - by))
            else:
                distance = abs(((ay - y) * dx - (ax - x) * dy) / len2) * np.sqrt(len2)
        if x == ax and y == ay:  # LineSegment::projectionFactor
            factor = 0.0
        elif x == bx and y == by:
            factor = 1.0
        else:
            factor = ((x - ax) * dx + (y - ay) * dy) / len2
        at = start if factor <= 0.0 else (start + factor * length if factor <= 1.0 else start + length)
        if distance < best:
            best, measure = distance, at
        start += length
    return measure
