"""Decoders: one trajectory per candidate path (MLP over the target and path encodings) and a probability per
path (scaled dot-product attention score of the target encoding against each path encoding, softmax over paths)."""

from __future__ import annotations

import math

import torch
import torch.nn.functional as F
from torch import nn

from riskplan.prediction.trtp.model.path_frame import PathFrame


class TrajectoryDecoder(nn.Module):
    """``MLP(concat(E_t, E_path_k))`` -> ``steps`` poses per path, in the target's frame.

    ``frame="path"``: the MLP outputs progress increments (softplus, so never backwards) along the path and lateral
    offsets from it, starting where the target projects onto the path; ``frame="target"``: it outputs x/y
    displacements per step directly. Yaw is the path heading plus the heading of the motion relative to the path
    (``path``) or the heading of the motion (``target``)."""

    def __init__(self, hidden: int, mlp_hidden: int, steps: int, frame: str, step_scale: float):
        super().__init__()
        self.steps = steps
        self.frame = frame
        self.step_scale = step_scale
        self.mlp = nn.Sequential(
            nn.Linear(2 * hidden, mlp_hidden), nn.ReLU(), nn.Linear(mlp_hidden, mlp_hidden), nn.ReLU(),
            nn.Linear(mlp_hidden, 2 * steps),
        )  # fmt: skip

    def forward(
        self, target: torch.Tensor, paths: torch.Tensor, frame: PathFrame, s0: torch.Tensor, d0: torch.Tensor
    ) -> torch.Tensor:
        """Per path (any leading shape ``...``): the target's encoding ``[..., D]``, the path's ``[..., D]``, the
        paths' frame and the target's (s0, d0) on each path ``[...]`` -> trajectories ``[..., steps, 3]``."""
        # [..., 2 * steps] interleaved per step -> two contiguous [..., steps] components (fast elementwise ops).
        raw = self.mlp(torch.cat([target, paths], dim=-1)).unflatten(-1, (self.steps, 2))
        first, second = raw.movedim(-1, 0).contiguous()
        if self.frame == "path":
            ds = F.softplus(first) * self.step_scale
            s = s0.unsqueeze(-1) + ds.cumsum(-1)
            d = d0.unsqueeze(-1) + second
            xy, heading = frame.to_xy(s, d)
            dd = torch.diff(d, dim=-1, prepend=d0.unsqueeze(-1))
            yaw = heading + torch.atan2(dd, ds)
        else:
            dx, dy = first * self.step_scale, second * self.step_scale
            xy = torch.stack([dx.cumsum(-1), dy.cumsum(-1)], dim=-1)
            yaw = torch.atan2(dy, dx)
        yaw = torch.remainder(yaw + math.pi, 2 * math.pi) - math.pi
        return torch.cat([xy, yaw.unsqueeze(-1)], dim=-1)


class ProbabilityDecoder(nn.Module):
    """Scaled dot-product attention scores ``q(E_t) . k(E_path_k) / sqrt(D)``, softmax over the real paths;
    padded paths get log-probability -inf (probability exactly 0)."""

    def __init__(self, hidden: int):
        super().__init__()
        self.query = nn.Linear(hidden, hidden)
        self.key = nn.Sequential(nn.Linear(hidden, hidden), nn.ReLU(), nn.Linear(hidden, hidden))
        self.scale = 1.0 / math.sqrt(hidden)

    def forward(self, target: torch.Tensor, paths: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
        """``target [B, D]``, ``paths [B, Np, D]``, ``mask [B, Np]`` -> log-probabilities ``[B, Np]``."""
        scores = (self.key(paths) @ self.query(target).unsqueeze(-1)).squeeze(-1) * self.scale
        scores = torch.where(mask, scores, torch.full_like(scores, -math.inf))
        has_path = mask.any(-1, keepdim=True)
        log_p = torch.log_softmax(torch.where(has_path, scores, torch.zeros_like(scores)), dim=-1)
        return torch.where(mask, log_p, torch.full_like(log_p, -math.inf))
