"""Validation metrics of TRTP on a batch, nuscenes-devkit definitions on the valid future steps.

Modes are ranked by probability; ``minADE_k`` / ``minFDE_k`` are the smallest mean / final x/y error among the top
k; a sample is a miss at k (``MR_2_k``) when no top-k mode keeps its largest pointwise error below 2 m. A target
without candidate paths is predicted at constant velocity (one mode), as the predictor does.
"""

from __future__ import annotations

import torch

from riskplan.prediction.trtp.batching import Batch
from riskplan.prediction.trtp.model import TRTPOutput

MISS_THRESHOLD = 2.0  # metres


def constant_velocity(batch: Batch, dt: float) -> torch.Tensor:
    """One straight-ahead trajectory ``[B, T, 2]`` per target at its current speed (target frame)."""
    T = batch.future.shape[1]
    t = dt * torch.arange(1, T + 1, dtype=batch.future.dtype)
    x = batch.history[:, -1, 3:4] * t
    return torch.stack([x, torch.zeros_like(x)], dim=-1)


@torch.no_grad()
def metric_sums(output: TRTPOutput, batch: Batch, ks: tuple[int, ...], dt: float) -> dict[str, float]:
    """Sums over the batch of minADE_k, minFDE_k and misses for each k, and ``count`` (samples with a valid future
    step); divide by ``count`` after adding batches up."""
    w = batch.future_valid.float()
    has_future = w.sum(-1) > 0
    has_path = batch.path_mask.any(-1)
    kmax = min(max(ks), output.log_probs.shape[1])
    order = output.log_probs.topk(kmax, dim=-1).indices  # -inf (padded) paths come last
    ranked_ok = output.mode_mask(batch.path_mask).gather(1, order)
    traj = output.trajectories[..., :2].gather(1, order[..., None, None].expand(-1, -1, *output.trajectories.shape[2:3], 2))
    cv = constant_velocity(batch, dt).unsqueeze(1)
    traj = torch.where(has_path[:, None, None, None], traj, cv.expand_as(traj))
    ranked_ok = torch.where(has_path[:, None], ranked_ok, torch.arange(kmax)[None] == 0)

    err = (traj - batch.future[:, None, :, :2]).norm(dim=-1)  # [B, k, T]
    denom = w.sum(-1).clamp_min(1.0)[:, None]
    ade = (err * w[:, None]).sum(-1) / denom
    last = (w.cumsum(-1) == w.sum(-1, keepdim=True)) & (w > 0)
    fde = (err * last[:, None].float()).sum(-1)
    worst = torch.where(w[:, None] > 0, err, torch.zeros_like(err)).amax(-1)
    inf = torch.full_like(ade, float("inf"))
    ade, fde, worst = (torch.where(ranked_ok, x, inf) for x in (ade, fde, worst))

    out = {"count": float(has_future.sum())}
    for k in ks:
        kk = min(k, kmax)
        out[f"minADE_{k}"] = float(ade[:, :kk].amin(-1)[has_future].sum())
        out[f"minFDE_{k}"] = float(fde[:, :kk].amin(-1)[has_future].sum())
        out[f"MR_2_{k}"] = float((worst[:, :kk].amin(-1) >= MISS_THRESHOLD)[has_future].sum())
    return out
