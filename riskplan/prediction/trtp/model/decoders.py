"""Decoders: one trajectory per candidate path (MLP over the target and path encodings) and a probability per
path (scaled dot-product attention score of the target encoding against each path encoding, softmax over paths)."""

from __future__ import annotations

import math

import torch
import torch.nn.functional as F
from torch import nn

from riskplan.prediction.trtp.model.path_frame import PathFrame

PRIOR_MIN_STEP = 1e-3  # smallest constant-speed step of the progress prior, in output units (softplus^-1 is finite)


class TrajectoryDecoder(nn.Module):
    """``MLP(concat(E_t, E_path_k))`` -> ``steps`` poses per path, in the target's frame.

    ``frame="path"``: the MLP outputs progress increments (softplus, so never backwards) along the path and lateral
    offsets from it, starting where the target projects onto the path; ``frame="target"``: it outputs x/y
    displacements per step directly. Yaw is the path heading plus the heading of the motion relative to the path
    (``path``) or the heading of the motion (``target``).

    The lateral offset at step t is ``d0 + e_t`` (``start_offset="added"``) or ``d0 * r_t + e_t`` with a learned
    share ``r_t = sigmoid(.)`` of the start offset kept (``"retained"``): returning to the lane from any start
    offset is then one behaviour to learn (how fast ``r`` falls), not a product of ``d0`` with time that the MLP
    would have to build from a small input feature.

    ``progress_prior="constant_speed"`` (path frame) shifts each progress output by the softplus inverse of the
    target's constant-speed step ``v0 * dt``, so a zero output is constant speed along the path and the MLP learns
    the deviation from it (speeding up, slowing down) instead of the speed itself.

    ``modes > 1``: that many trajectories per path (e.g. one that stops at a junction and one that goes), each
    with its own outputs, and a log-probability of each given the path (``mode_head``, softmax over them)."""

    def __init__(
        self, hidden: int, mlp_hidden: int, steps: int, frame: str, step_scale: float, start_offset: str,
        progress_prior: str = "none", dt: float = 0.5, modes: int = 1,
    ):  # fmt: skip
        super().__init__()
        self.steps = steps
        self.frame = frame
        self.step_scale = step_scale
        self.constant_speed_prior = frame == "path" and progress_prior == "constant_speed"
        self.dt = dt
        self.retained = frame == "path" and start_offset == "retained"
        self.channels = 3 if self.retained else 2
        self.modes = modes
        self.mlp = nn.Sequential(
            nn.Linear(2 * hidden, mlp_hidden), nn.ReLU(), nn.Linear(mlp_hidden, mlp_hidden), nn.ReLU(),
            nn.Linear(mlp_hidden, modes * self.channels * steps),
        )  # fmt: skip
        # Which of a path's trajectories (speed profiles) the target drives, from the same hidden features.
        self.mode_head = nn.Linear(mlp_hidden, modes) if modes > 1 else None

    def forward(
        self, target: torch.Tensor, owner: torch.Tensor, paths: torch.Tensor, frame: PathFrame, s0: torch.Tensor,
        d0: torch.Tensor, v0: torch.Tensor,
    ) -> tuple[torch.Tensor, torch.Tensor | None]:
        """The targets' encodings ``[B, D]``, the sample each path belongs to ``[M]``, the paths' encodings
        ``[M, D]``, their frame, the target's (s0, d0) on each and its current speed in m/s ``[M]`` -> trajectories
        ``[M, modes, steps, 3]`` and each trajectory's log-probability given its path ``[M, modes]`` (None for one
        mode per path: it is the path's)."""
        # The first layer on concat(target[owner], path) = its target half on the B targets, gathered, plus its path
        # half: the same sum without building the [M, 2D] input.
        first, D = self.mlp[0], target.shape[-1]
        hidden = F.linear(target, first.weight[:, :D], first.bias)[owner] + F.linear(paths, first.weight[:, D:])
        features = self.mlp[1:-1](hidden)
        # [M, modes * steps * channels] interleaved per step -> contiguous [M, modes, steps] components (fast
        # elementwise ops).
        raw = self.mlp[-1](features).unflatten(-1, (self.modes, self.steps, self.channels))
        first_c, second_c = raw[..., 0].contiguous(), raw[..., 1].contiguous()
        mode_log_p = None if self.mode_head is None else torch.log_softmax(self.mode_head(features), dim=-1)
        M = first_c.shape[0]
        if self.frame == "path":
            if self.constant_speed_prior:
                step = (v0.clamp(min=0.0) * (self.dt / self.step_scale)).clamp(min=PRIOR_MIN_STEP)
                first_c = first_c + (step + torch.log(-torch.expm1(-step)))[:, None, None]  # softplus^-1(step)
            ds = F.softplus(first_c) * self.step_scale
            s = s0[:, None, None] + ds.cumsum(-1)
            offset = d0[:, None, None]
            if self.retained:
                offset = offset * torch.sigmoid(raw[..., 2])
            d = offset + second_c
            # The frame maps [M, n] points per path: a path's modes go through it side by side.
            xy, tx, ty = frame.to_xy(s.reshape(M, self.modes * self.steps), d.reshape(M, self.modes * self.steps))
            xy, tx, ty = xy.view(*s.shape, 2), tx.view(s.shape), ty.view(s.shape)
            dd = torch.diff(d, dim=-1, prepend=d0[:, None, None].expand(M, self.modes, 1))
            # Yaw = path heading + heading of (ds, dd) relative to it: the angle of (ds, dd) turned by the path
            # tangent, so one atan2 and already within (-pi, pi].
            yaw = torch.atan2(ty * ds + tx * dd, tx * ds - ty * dd)
        else:
            dx, dy = first_c * self.step_scale, second_c * self.step_scale
            xy = torch.stack([dx.cumsum(-1), dy.cumsum(-1)], dim=-1)
            yaw = torch.atan2(dy, dx)
        return torch.cat([xy, yaw.unsqueeze(-1)], dim=-1), mode_log_p


class ProbabilityDecoder(nn.Module):
    """Scaled dot-product attention scores ``q(E_t) . k(E_path_k) / sqrt(D)``, softmax over the real paths;
    padded paths get log-probability -inf (probability exactly 0)."""

    def __init__(self, hidden: int):
        super().__init__()
        self.query = nn.Linear(hidden, hidden)
        self.key = nn.Sequential(nn.Linear(hidden, hidden), nn.ReLU(), nn.Linear(hidden, hidden))
        self.scale = 1.0 / math.sqrt(hidden)

    def forward(self, target: torch.Tensor, owner: torch.Tensor, paths: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
        """``target [B, D]``, the sample of each real path ``owner [M]``, the real paths' encodings ``[M, D]`` (in
        the order of ``mask``'s True slots) and ``mask [B, Np]`` -> log-probabilities ``[B, Np]``."""
        # Scores of the real paths only, then scattered into the padded [B, Np] layout for the softmax.
        real = (self.key(paths) * self.query(target)[owner]).sum(-1) * self.scale
        scores = torch.full(mask.shape, -math.inf, dtype=real.dtype, device=real.device)
        scores[mask] = real
        has_path = mask.any(-1, keepdim=True)
        log_p = torch.log_softmax(torch.where(has_path, scores, torch.zeros_like(scores)), dim=-1)
        return torch.where(mask, log_p, torch.full_like(log_p, -math.inf))
