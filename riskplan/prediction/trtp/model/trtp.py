"""TRTP assembled from its parts: history/neighbour/path GRU encoders, interaction attention, trajectory and
probability decoders. One trajectory and one probability per candidate path (target region)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

from pydantic import Field

import torch
from torch import nn

from riskplan.config import StrictModel
from riskplan.prediction.trtp.batching import Batch, InputScaling, pose_features, state_features
from riskplan.prediction.trtp.model.aggregators import InteractionAttention
from riskplan.prediction.trtp.model.decoders import ProbabilityDecoder, TrajectoryDecoder
from riskplan.prediction.trtp.model.encoders import HistoryEncoder, PathEncoder
from riskplan.prediction.trtp.model.path_frame import PathFrame

# Per path: length, length left after the target's foot point, the target's progress and lateral offset on it, and
# the length left beyond where constant speed would take the target within the horizon (the region it heads for).
PATH_SCALARS = 5
# With ``path_leader``, per path also: whether a neighbour drives ahead on it, the gap to the nearest one and its
# speed along the path (what sets the target's timing in car-following and queues).
LEADER_SCALARS = 3
LEADER_LATERAL_M = 2.0  # a neighbour within this distance of the path's centreline is on it


class TRTPConfig(StrictModel):
    """Sizes of the network and how trajectories are parametrised."""

    embed: int = 32
    hidden: int = 64
    path_embed: int = 16
    path_hidden: int = 32  # GRU size of the path encoder (its output is projected to ``hidden``)
    path_stride: int = Field(2, ge=1)  # the path GRU reads every n-th pose (and the last); decoding uses all
    heads: int = 4
    decoder_hidden: int = 128
    future_steps: int = 12
    dt: float = 0.5  # s between future poses (must match the samples' grid)
    trajectory_frame: Literal["path", "target"] = "path"
    # "path" frame: the start offset from each path is added to every lateral output, or kept by a learned share
    # that may fall to 0 (decoders.TrajectoryDecoder); "added" is how checkpoints before it were trained
    start_offset: Literal["added", "retained"] = "added"
    path_leader: bool = False  # leader features per path (LEADER_SCALARS); off in checkpoints before it
    # "path" frame: progress outputs are deviations from constant speed ("constant_speed") or the steps themselves
    progress_prior: Literal["none", "constant_speed"] = "none"
    # trajectories per candidate path (speed profiles), each with its probability given the path; 1 = the paper's
    speed_modes: int = Field(1, ge=1, le=8)
    step_scale: float = 3.0  # metres per output unit of a progress/displacement step
    scaling: InputScaling = InputScaling()


@dataclass
class TRTPOutput:
    """Per mode: trajectories ``[B, Np * S, T, 3]`` (target frame; zeros for padded paths) and log-probabilities
    ``[B, Np * S]`` (-inf for padded paths), S = ``speed_modes`` modes per path, path-major (path k's are slots
    k * S .. k * S + S - 1)."""

    trajectories: torch.Tensor
    log_probs: torch.Tensor

    def modes_per_path(self, num_path_slots: int) -> int:
        """S, from the number of path slots ``Np`` of the batch."""
        return self.log_probs.shape[1] // max(num_path_slots, 1)

    def mode_mask(self, path_mask: torch.Tensor) -> torch.Tensor:
        """``[B, Np * S]``: True where a mode belongs to a real path."""
        return path_mask.repeat_interleave(self.modes_per_path(path_mask.shape[1]), dim=1)

    @property
    def probabilities(self) -> torch.Tensor:
        return self.log_probs.exp()


class TRTP(nn.Module):
    """Target-region based trajectory prediction on a padded ``Batch``."""

    def __init__(self, cfg: TRTPConfig):
        super().__init__()
        self.cfg = cfg
        self.target_encoder = HistoryEncoder(cfg.embed, cfg.hidden)
        self.neighbour_encoder = HistoryEncoder(cfg.embed, cfg.hidden)
        self.interaction = InteractionAttention(cfg.hidden, cfg.heads)
        scalars = PATH_SCALARS + (LEADER_SCALARS if cfg.path_leader else 0)
        self.path_encoder = PathEncoder(cfg.path_embed, cfg.path_hidden, cfg.hidden, scalars)
        self.trajectory_decoder = TrajectoryDecoder(
            cfg.hidden, cfg.decoder_hidden, cfg.future_steps, cfg.trajectory_frame, cfg.step_scale, cfg.start_offset,
            cfg.progress_prior, cfg.dt, cfg.speed_modes,
        )
        self.probability_decoder = ProbabilityDecoder(cfg.hidden)

    def forward(self, batch: Batch) -> TRTPOutput:
        return TRTPOutput(*self.forward_tensors(*batch.model_inputs()))

    def forward_tensors(
        self,
        history: torch.Tensor,
        neighbours: torch.Tensor,
        neighbour_valid: torch.Tensor,
        neighbour_mask: torch.Tensor,
        paths: torch.Tensor,
        path_lengths: torch.Tensor,
        path_mask: torch.Tensor,
    ) -> tuple[torch.Tensor, torch.Tensor]:
        """``forward`` on the batch's input tensors (``Batch.model_inputs``), returning (trajectories, log_probs):
        plain tensors in and out, so the network can be traced (``inference.TracedTRTP``)."""
        sc = self.cfg.scaling
        history_valid = torch.ones(history.shape[:-1], dtype=torch.bool, device=history.device)
        e_target = self.target_encoder(state_features(history, history_valid, sc))
        e_neigh = self.neighbour_encoder(state_features(neighbours, neighbour_valid, sc))
        e_t = self.interaction(e_target, e_neigh, neighbour_mask)

        # Only the real paths are encoded and decoded (flattened to [M, ...]); padded slots are never read.
        owner = path_mask.nonzero()[:, 0]
        real_paths, lengths = paths[path_mask], path_lengths[path_mask]
        frame = PathFrame.from_poses(real_paths)
        s0, d0 = frame.project_origin()
        v0 = history[owner, -1, 3]
        reach = v0 * self.cfg.dt * self.cfg.future_steps
        scalars = torch.stack([lengths, lengths - s0, s0, d0, lengths - s0 - reach], dim=-1) / sc.path_length
        if self.cfg.path_leader:
            leader = path_leaders(frame, s0, lengths, neighbours[:, :, -1][owner], neighbour_valid[:, :, -1][owner])
            scalars = torch.cat([scalars, leader / leader.new_tensor([1.0, sc.path_length, sc.speed])], dim=-1)
        e_path = self.path_encoder(pose_features(real_paths[:, self.read_poses(paths.shape[2])], sc), scalars)
        traj, mode_log_p = self.trajectory_decoder(e_t, owner, e_path, frame, s0, d0, v0)

        # Slots path-major: path k's modes are slots k * speed_modes ... (k + 1) * speed_modes - 1.
        B, Np = path_mask.shape
        traj_dense = traj.new_zeros(B, Np, *traj.shape[1:])
        traj_dense[path_mask] = traj
        path_log_p = self.probability_decoder(e_t, owner, e_path, path_mask)
        if mode_log_p is None:  # one mode per path: its probability is the path's
            return traj_dense.flatten(1, 2), path_log_p
        mode_dense = mode_log_p.new_zeros(B, Np, mode_log_p.shape[-1])
        mode_dense[path_mask] = mode_log_p
        log_probs = path_log_p.unsqueeze(-1) + mode_dense  # -inf stays -inf on padded paths
        return traj_dense.flatten(1, 2), log_probs.flatten(1, 2)

    def read_poses(self, num_points: int) -> list[int]:
        """Which of a path's ``num_points`` poses the path encoder reads: every ``path_stride``-th and the last."""
        return sorted(set(range(0, num_points, self.cfg.path_stride)) | {num_points - 1})


def path_leaders(
    frame: PathFrame, s0: torch.Tensor, lengths: torch.Tensor, states: torch.Tensor, valid: torch.Tensor
) -> torch.Tensor:
    """The nearest neighbour ahead on each of ``M`` paths: ``[M, 3]`` = (1 if there is one, gap along the path from
    the target's foot point in m, its speed along the path in m/s), zeros without one.

    ``states [M, Nn, 6]`` are the neighbours' current (x, y, yaw, v, a, yaw rate) in the target's frame (each path's
    sample's neighbours), ``valid [M, Nn]`` whether each is observed now. On the path = within ``LEADER_LATERAL_M``
    of it (beyond its ends the distance counts along, so nothing past the end is on it), ahead of the target's foot
    point and heading the path's way."""
    x, y, yaw, v = states[..., 0], states[..., 1], states[..., 2], states[..., 3]
    s, _, distance, tx, ty = frame.project(x, y)
    along_speed = v * (torch.cos(yaw) * tx + torch.sin(yaw) * ty)
    gap = s - s0.unsqueeze(-1)
    on_path = valid & (distance < LEADER_LATERAL_M) & (gap > 0) & (s < lengths.unsqueeze(-1)) & (along_speed > -0.5)
    gap = torch.where(on_path, gap, torch.full_like(gap, float("inf")))
    nearest_gap, nearest = gap.min(dim=-1, keepdim=True)
    found = torch.isfinite(nearest_gap).squeeze(-1)
    zero = torch.zeros_like(found, dtype=states.dtype)
    return torch.stack([
        found.to(states.dtype),
        torch.where(found, nearest_gap.squeeze(-1), zero),
        torch.where(found, along_speed.gather(-1, nearest).squeeze(-1), zero),
    ], dim=-1)  # fmt: skip
