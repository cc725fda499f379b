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
    step_scale: float = 3.0  # metres per output unit of a progress/displacement step
    scaling: InputScaling = InputScaling()


@dataclass
class TRTPOutput:
    """Per path: trajectories ``[B, Np, T, 3]`` (target frame; zeros for padded paths) and log-probabilities
    ``[B, Np]`` (-inf for padded paths)."""

    trajectories: torch.Tensor
    log_probs: torch.Tensor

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
        self.path_encoder = PathEncoder(cfg.path_embed, cfg.path_hidden, cfg.hidden, PATH_SCALARS)
        self.trajectory_decoder = TrajectoryDecoder(
            cfg.hidden, cfg.decoder_hidden, cfg.future_steps, cfg.trajectory_frame, cfg.step_scale, cfg.start_offset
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
        reach = history[owner, -1, 3] * self.cfg.dt * self.cfg.future_steps
        scalars = torch.stack([lengths, lengths - s0, s0, d0, lengths - s0 - reach], dim=-1) / sc.path_length
        e_path = self.path_encoder(pose_features(real_paths[:, self.read_poses(paths.shape[2])], sc), scalars)
        traj = self.trajectory_decoder(e_t, owner, e_path, frame, s0, d0)

        traj_dense = traj.new_zeros(*path_mask.shape, *traj.shape[1:])
        traj_dense[path_mask] = traj
        return traj_dense, self.probability_decoder(e_t, owner, e_path, path_mask)

    def read_poses(self, num_points: int) -> list[int]:
        """Which of a path's ``num_points`` poses the path encoder reads: every ``path_stride``-th and the last."""
        return sorted(set(range(0, num_points, self.cfg.path_stride)) | {num_points - 1})
