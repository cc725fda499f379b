"""Interaction: the target's encoding attends over its neighbours' encodings (scaled dot-product attention)."""

from __future__ import annotations

import torch
import torch.nn.functional as F
from torch import nn


class InteractionAttention(nn.Module):
    """Multi-head scaled dot-product attention of the target over itself and its real neighbours, added to the
    target encoding (residual + layer norm). Including the target as a key keeps agents without neighbours valid."""

    def __init__(self, hidden: int, heads: int):
        super().__init__()
        if hidden % heads:
            raise ValueError(f"hidden size {hidden} must be divisible by the number of heads {heads}")
        self.heads = heads
        self.query = nn.Linear(hidden, hidden)
        self.key = nn.Linear(hidden, hidden)
        self.value = nn.Linear(hidden, hidden)
        self.out = nn.Linear(hidden, hidden)
        self.norm = nn.LayerNorm(hidden)

    def _split(self, x: torch.Tensor) -> torch.Tensor:
        """``[B, N, D]`` -> ``[B, heads, N, D / heads]``."""
        B, N, D = x.shape
        return x.reshape(B, N, self.heads, D // self.heads).transpose(1, 2)

    def forward(self, target: torch.Tensor, neighbours: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
        """``target [B, D]``, ``neighbours [B, Nn, D]``, ``mask [B, Nn]`` (True = real) -> ``E_t [B, D]``."""
        keys = torch.cat([target.unsqueeze(1), neighbours], dim=1)
        allowed = torch.cat([torch.ones_like(mask[:, :1]), mask], dim=1)
        q = self._split(self.query(target).unsqueeze(1))
        k, v = self._split(self.key(keys)), self._split(self.value(keys))
        attended = F.scaled_dot_product_attention(q, k, v, attn_mask=allowed[:, None, None, :])
        attended = attended.transpose(1, 2).reshape(target.shape)
        return self.norm(target + self.out(attended))
