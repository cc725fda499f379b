"""Collate TRTP samples into padded tensors with masks, and turn raw poses/states into scaled network features.

Samples differ in their number of neighbours and candidate paths; a batch pads both to the largest in the batch
(at least one slot) and records which slots are real. Everything stays in the target's frame, in metres/radians;
``InputScaling`` divides by fixed constants (no statistics fitted to data, so a checkpoint needs nothing else).
"""

from __future__ import annotations

from dataclasses import dataclass, fields

import numpy as np
import torch

from riskplan.config import StrictModel
from riskplan.data.sample import Sample


@dataclass
class Batch:
    """Padded tensors of B samples: ``Nn`` neighbour and ``Np`` path slots, masks True where a slot is real."""

    history: torch.Tensor  # [B, H, 6]
    neighbours: torch.Tensor  # [B, Nn, H, 6]
    neighbour_valid: torch.Tensor  # [B, Nn, H] bool, per history step
    neighbour_mask: torch.Tensor  # [B, Nn] bool, neighbour observed at least once
    paths: torch.Tensor  # [B, Np, L, 3]
    path_lengths: torch.Tensor  # [B, Np]
    path_mask: torch.Tensor  # [B, Np] bool
    future: torch.Tensor  # [B, F, 3]
    future_valid: torch.Tensor  # [B, F] bool
    gt_path: torch.Tensor  # [B] long, -1 where no path holds the true end

    @property
    def size(self) -> int:
        return int(self.history.shape[0])

    def model_inputs(self) -> tuple[torch.Tensor, ...]:
        """What the network reads, in ``TRTP.forward_tensors`` order (the future and ground truth are for the loss)."""
        return (self.history, self.neighbours, self.neighbour_valid, self.neighbour_mask, self.paths,
                self.path_lengths, self.path_mask)  # fmt: skip

    def to(self, device: torch.device | str) -> "Batch":
        """The same batch on ``device``."""
        return Batch(**{f.name: getattr(self, f.name).to(device) for f in fields(self)})


def collate(samples: list[Sample]) -> Batch:
    """Stack ``samples`` (same history, path-point and future lengths) into one padded ``Batch``."""
    if not samples:
        raise ValueError("cannot collate an empty list of samples")
    first = samples[0]
    B = len(samples)
    H = first.history.shape[0]
    F = first.future.shape[0]
    L = next((s.paths.shape[1] for s in samples if s.num_paths > 0), 2)
    Nn = max(1, max(s.neighbours.shape[0] for s in samples))
    Np = max(1, max(s.num_paths for s in samples))

    history = np.zeros((B, H, 6), np.float32)
    neighbours = np.zeros((B, Nn, H, 6), np.float32)
    neighbour_valid = np.zeros((B, Nn, H), bool)
    paths = np.zeros((B, Np, L, 3), np.float32)
    path_lengths = np.zeros((B, Np), np.float32)
    path_mask = np.zeros((B, Np), bool)
    future = np.zeros((B, F, 3), np.float32)
    future_valid = np.zeros((B, F), bool)
    gt_path = np.full(B, -1, np.int64)
    for i, s in enumerate(samples):
        if s.history.shape[0] != H or s.future.shape[0] != F or (s.num_paths and s.paths.shape[1] != L):
            raise ValueError(f"sample {s.scene_id}/{s.agent_id} has other history/future/path lengths than the batch")
        history[i] = s.history
        n = s.neighbours.shape[0]
        if n:
            neighbours[i, :n] = s.neighbours
            neighbour_valid[i, :n] = s.neighbour_valid
        k = s.num_paths
        if k:
            paths[i, :k] = s.paths
            path_lengths[i, :k] = s.path_lengths
            path_mask[i, :k] = True
        future[i] = s.future
        future_valid[i] = s.future_valid
        gt_path[i] = s.gt_path if 0 <= s.gt_path < k else -1
    neighbours[~neighbour_valid] = 0.0  # unobserved steps carry no information, whatever the source filled in
    return Batch(
        history=torch.from_numpy(history),
        neighbours=torch.from_numpy(neighbours),
        neighbour_valid=torch.from_numpy(neighbour_valid),
        neighbour_mask=torch.from_numpy(neighbour_valid.any(axis=2)),
        paths=torch.from_numpy(paths),
        path_lengths=torch.from_numpy(path_lengths),
        path_mask=torch.from_numpy(path_mask),
        future=torch.from_numpy(future),
        future_valid=torch.from_numpy(future_valid),
        gt_path=torch.from_numpy(gt_path),
    )


class InputScaling(StrictModel):
    """Fixed divisors that bring positions, speeds, accelerations and yaw rates to order one."""

    position: float = 10.0  # m
    speed: float = 10.0  # m/s
    acceleration: float = 3.0  # m/s^2
    yaw_rate: float = 0.5  # rad/s
    path_length: float = 50.0  # m


STATE_FEATURES = 8  # x, y, cos yaw, sin yaw, v, a, yaw_rate, observed
POSE_FEATURES = 4  # x, y, cos yaw, sin yaw


def state_features(states: torch.Tensor, valid: torch.Tensor, scaling: InputScaling) -> torch.Tensor:
    """``[..., 6]`` agent states -> ``[..., 8]`` scaled features; unobserved steps become all zeros."""
    x, y, yaw, v, a, w = states.movedim(-1, 0).contiguous()  # contiguous components: faster elementwise ops
    feats = torch.stack(
        [
            x / scaling.position,
            y / scaling.position,
            torch.cos(yaw),
            torch.sin(yaw),
            v / scaling.speed,
            a / scaling.acceleration,
            w / scaling.yaw_rate,
            torch.ones_like(x),
        ],
        dim=-1,
    )
    return torch.where(valid.unsqueeze(-1), feats, torch.zeros_like(feats))


def pose_features(poses: torch.Tensor, scaling: InputScaling) -> torch.Tensor:
    """``[..., 3]`` poses (x, y, yaw) -> ``[..., 4]`` scaled features."""
    x, y, yaw = poses.movedim(-1, 0).contiguous()
    return torch.stack([x / scaling.position, y / scaling.position, torch.cos(yaw), torch.sin(yaw)], dim=-1)
