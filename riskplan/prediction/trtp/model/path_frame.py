"""Curvilinear (Frenet) coordinates along candidate paths, batched and differentiable.

The trajectory decoder predicts progress ``s`` along a path and a lateral offset ``d`` from it; this module maps
(s, d) back to x, y, yaw in the target's frame and projects the target (the origin) onto each path. Beyond either
end a path is extended along its first/last segment, so gradients never vanish at the ends.

Coordinates are kept as separate contiguous tensors (x, y, tangent x, tangent y) rather than ``[..., 2]`` pairs:
elementwise kernels on strided component views run several times slower on CPU.
"""

from __future__ import annotations

from dataclasses import dataclass

import torch

_MIN_SEGMENT = 1e-6


@dataclass
class PathFrame:
    """Polylines with points ``(x, y) [..., L]`` each, cumulative arc length ``s [..., L]`` and unit segment
    tangents ``(tx, ty) [..., L-1]`` each."""

    x: torch.Tensor
    y: torch.Tensor
    s: torch.Tensor
    tx: torch.Tensor
    ty: torch.Tensor

    @classmethod
    def from_poses(cls, poses: torch.Tensor) -> "PathFrame":
        """Frame of paths given as poses ``[..., L, 3]``; a zero-length segment takes its direction from the yaw."""
        x, y, yaw = poses.movedim(-1, 0).contiguous()
        dx, dy = x[..., 1:] - x[..., :-1], y[..., 1:] - y[..., :-1]
        length = torch.hypot(dx, dy)
        ok = length > _MIN_SEGMENT
        inv = 1.0 / length.clamp_min(_MIN_SEGMENT)
        tx = torch.where(ok, dx * inv, torch.cos(yaw[..., :-1]))
        ty = torch.where(ok, dy * inv, torch.sin(yaw[..., :-1]))
        s = torch.cat([torch.zeros_like(length[..., :1]), length.cumsum(-1)], dim=-1)
        return cls(x, y, s, tx, ty)

    @property
    def points(self) -> torch.Tensor:
        """``[..., L, 2]``."""
        return torch.stack([self.x, self.y], dim=-1)

    @property
    def tangents(self) -> torch.Tensor:
        """``[..., L-1, 2]``."""
        return torch.stack([self.tx, self.ty], dim=-1)

    def project_origin(self) -> tuple[torch.Tensor, torch.Tensor]:
        """Arc length and signed lateral offset (left positive) of the point (0, 0) on each path: ``[...]`` each."""
        zero = torch.zeros_like(self.x[..., :1])
        s0, d0, _, _, _ = self.project(zero, zero)
        return s0.squeeze(-1), d0.squeeze(-1)

    def project(
        self, px: torch.Tensor, py: torch.Tensor
    ) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor, torch.Tensor, torch.Tensor]:
        """Points ``(px, py) [..., K]`` on each path (the path's leading dims ``[...]``): arc length of the nearest
        foot point, signed lateral offset (left positive), distance to that foot (beyond an end it includes the
        distance along), and the unit tangent there (x, y); ``[..., K]`` each."""
        ax, ay = self.x[..., None, :-1], self.y[..., None, :-1]
        tx, ty = self.tx[..., None, :], self.ty[..., None, :]
        seg = (self.s[..., 1:] - self.s[..., :-1])[..., None, :]
        rx, ry = px[..., None] - ax, py[..., None] - ay
        along = (rx * tx + ry * ty).clamp(min=torch.zeros_like(seg), max=seg)
        fx, fy = ax + along * tx, ay + along * ty
        gap = torch.hypot(fx - px[..., None], fy - py[..., None])
        distance, best = gap.min(dim=-1, keepdim=True)

        def at_best(v: torch.Tensor) -> torch.Tensor:
            return v.expand_as(gap).gather(-1, best).squeeze(-1)

        s = at_best(self.s[..., None, :-1] + along)
        tbx, tby = at_best(tx), at_best(ty)
        d = tbx * (py - at_best(fy)) - tby * (px - at_best(fx))  # cross(t, point - foot)
        return s, d, distance.squeeze(-1), tbx, tby

    def to_xy(self, s: torch.Tensor, d: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        """Points ``[..., T, 2]`` at arc lengths ``s [..., T]`` and lateral offsets ``d [..., T]``, and the path's
        unit tangent there (x and y components, ``[..., T]`` each)."""
        L = self.s.shape[-1]
        idx = (torch.searchsorted(self.s, s.contiguous(), right=True) - 1).clamp(0, L - 2)
        along = s - self.s.gather(-1, idx)
        tx, ty = self.tx.gather(-1, idx), self.ty.gather(-1, idx)
        x = self.x.gather(-1, idx) + along * tx - d * ty
        y = self.y.gather(-1, idx) + along * ty + d * tx
        return torch.stack([x, y], dim=-1), tx, ty
