"""GRU encoders: agent histories (target and neighbours) and candidate paths, each into one vector."""

from __future__ import annotations

import torch
from torch import nn

from riskplan.prediction.trtp.batching import POSE_FEATURES, STATE_FEATURES


class HistoryEncoder(nn.Module):
    """GRU over a history of state features ``[N, H, 8]`` (oldest first); its last hidden state is the encoding."""

    def __init__(self, embed: int, hidden: int):
        super().__init__()
        self.embed = nn.Sequential(nn.Linear(STATE_FEATURES, embed), nn.ReLU())
        self.gru = nn.GRU(embed, hidden, batch_first=True)

    def forward(self, features: torch.Tensor) -> torch.Tensor:
        """``[..., H, 8]`` -> ``[..., hidden]``."""
        lead = features.shape[:-2]
        _, h = self.gru(self.embed(features.reshape(-1, *features.shape[-2:])))
        return h[-1].reshape(*lead, self.gru.hidden_size)


class PathEncoder(nn.Module):
    """GRU over a path's pose features ``[..., L, 4]``; its last hidden state (``gru_hidden``, smaller than the
    output: paths are many, so this GRU dominates the cost) joined with per-path scalars (length, where the target
    projects onto the path) through a linear layer to ``hidden``."""

    def __init__(self, embed: int, gru_hidden: int, hidden: int, scalars: int):
        super().__init__()
        self.embed = nn.Sequential(nn.Linear(POSE_FEATURES, embed), nn.ReLU())
        self.gru = nn.GRU(embed, gru_hidden, batch_first=True)
        self.out = nn.Sequential(nn.Linear(gru_hidden + scalars, hidden), nn.ReLU())

    def forward(self, features: torch.Tensor, scalars: torch.Tensor) -> torch.Tensor:
        """``[..., L, 4]`` poses and ``[..., scalars]`` -> ``[..., hidden]``."""
        lead = features.shape[:-2]
        _, h = self.gru(self.embed(features.reshape(-1, *features.shape[-2:])))
        return self.out(torch.cat([h[-1].reshape(*lead, self.gru.hidden_size), scalars], dim=-1))
