"""Curvilinear (Frenet) coordinates along candidate paths, batched and differentiable.

The trajectory decoder predicts progress ``s`` along a path and a lateral offset ``d`` from it; this module maps
(s, d) back to x, y, yaw in the target's frame and projects the target (the origin) onto each path. Beyond either
end a path is extended along its first/last segment, so gradients never vanish at the ends.
"""

from __future__ import annotations

from dataclasses import dataclass

import torch

_MIN_SEGMENT = 1e-6


@dataclass
class PathFrame:
    """Polylines ``points [..., L, 2]`` with cumulative arc length ``s [..., L]`` and unit segment tangents."""

    points: torch.Tensor
    s: torch.Tensor
    tangents: torch.Tensor  # [..., L-1, 2]

    @classmethod
    def from_poses(cls, poses: torch.Tensor) -> "PathFrame":
        """Frame of paths given as poses ``[..., L, 3]``; a zero-length segment takes its direction from the yaw."""
        points = poses[..., :2]
        delta = points[..., 1:, :] - points[..., :-1, :]
        length = delta.norm(dim=-1)
        yaw = poses[..., :-1, 2]
        from_yaw = torch.stack([torch.cos(yaw), torch.sin(yaw)], dim=-1)
        ok = (length > _MIN_SEGMENT).unsqueeze(-1)
        tangents = torch.where(ok, delta / length.clamp_min(_MIN_SEGMENT).unsqueeze(-1), from_yaw)
        s = torch.cat([torch.zeros_like(length[..., :1]), length.cumsum(-1)], dim=-1)
        return cls(points, s, tangents)

    def project_origin(self) -> tuple[torch.Tensor, torch.Tensor]:
        """Arc length and signed lateral offset (left positive) of the point (0, 0) on each path: ``[...]`` each."""
        a = self.points[..., :-1, :]
        seg = self.s[..., 1:] - self.s[..., :-1]
        along = (-a * self.tangents).sum(-1).clamp(min=torch.zeros_like(seg), max=seg)
        foot = a + along.unsqueeze(-1) * self.tangents
        dist = foot.norm(dim=-1)
        best = dist.argmin(dim=-1, keepdim=True)
        s0 = (self.s[..., :-1] + along).gather(-1, best).squeeze(-1)
        t = self.tangents.gather(-2, best.unsqueeze(-1).expand(*best.shape, 2)).squeeze(-2)
        f = foot.gather(-2, best.unsqueeze(-1).expand(*best.shape, 2)).squeeze(-2)
        d0 = t[..., 0] * (-f[..., 1]) - t[..., 1] * (-f[..., 0])
        return s0, d0

    def to_xy(self, s: torch.Tensor, d: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """Points ``[..., T, 2]`` at arc lengths ``s [..., T]`` and lateral offsets ``d [..., T]``, and the path
        heading there ``[..., T]``."""
        L = self.s.shape[-1]
        idx = (torch.searchsorted(self.s.contiguous(), s.contiguous(), right=True) - 1).clamp(0, L - 2)
        base_s = self.s.gather(-1, idx)
        idx2 = idx.unsqueeze(-1).expand(*idx.shape, 2)
        base = self.points.gather(-2, idx2)
        tangent = self.tangents.gather(-2, idx2)
        normal = torch.stack([-tangent[..., 1], tangent[..., 0]], dim=-1)
        xy = base + (s - base_s).unsqueeze(-1) * tangent + d.unsqueeze(-1) * normal
        return xy, torch.atan2(tangent[..., 1], tangent[..., 0])
