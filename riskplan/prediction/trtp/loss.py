"""The TRTP training loss: ``alpha * ADE(tau*, gt) + beta * (-log p*)`` on the ground-truth path's mode (with
several modes per path, the one of them nearest the truth), optionally ``+ fde * FDE(tau*, gt)`` (the error at the
last valid step: misses are decided by the largest error, which is mostly the last).

``L_traj`` is the mean over the valid future steps of the x/y L2 error (the paper calls it the average
displacement error; the paper writes a sum, we take the mean so the two terms keep their relative weight for any
horizon). Samples without a ground-truth path (``gt_path = -1``) or without a valid future step are skipped.
"""

from __future__ import annotations

from dataclasses import dataclass

import torch

from riskplan.config import StrictModel
from riskplan.prediction.trtp.batching import Batch
from riskplan.prediction.trtp.model import TRTPOutput


class LossConfig(StrictModel):
    """Weights of the trajectory and path-probability terms (paper: alpha = 0.5, beta = 1.0)."""

    alpha: float = 0.5
    beta: float = 1.0
    fde: float = 0.0  # weight of the trained mode's final displacement error, added to alpha * ADE (0: the paper's)


@dataclass
class LossTerms:
    """The total loss (mean over used samples) and its parts, plus how many samples it used."""

    total: torch.Tensor
    ade: torch.Tensor
    nll: torch.Tensor
    count: int


def trtp_loss(output: TRTPOutput, batch: Batch, cfg: LossConfig) -> LossTerms:
    """Loss of ``output`` on ``batch``; zero (still differentiable) when no sample has a ground-truth path."""
    steps_valid = batch.future_valid.float()
    used = (batch.gt_path >= 0) & (steps_valid.sum(-1) > 0)
    rows = torch.nonzero(used).squeeze(-1)
    if rows.numel() == 0:
        zero = output.trajectories.sum() * 0.0
        return LossTerms(zero, zero.detach(), zero.detach(), 0)
    gt = batch.gt_path[rows]
    B, Np = batch.path_mask.shape
    S = output.modes_per_path(Np)
    # The ground-truth path's S modes: the one nearest the truth is trained (winner takes all) and named by the
    # probability term, so the others stay free to cover other speed profiles on the same path.
    traj = output.trajectories.view(B, Np, S, *output.trajectories.shape[2:])[rows, gt, :, :, :2]  # [R, S, T, 2]
    err = (traj - batch.future[rows, None, :, :2]).norm(dim=-1)
    w = steps_valid[rows, None]
    ade_all = (err * w).sum(-1) / w.sum(-1)
    ade, best = ade_all.min(dim=-1)
    nll = -output.log_probs.view(B, Np, S)[rows, gt, best]
    total = cfg.alpha * ade + cfg.beta * nll
    if cfg.fde:
        last = (w.cumsum(-1) == w.sum(-1, keepdim=True)) & (w > 0)  # the last valid step [R, 1, T]
        fde = (err * last).sum(-1).gather(1, best[:, None]).squeeze(1)
        total = total + cfg.fde * fde
    total = total.mean()
    return LossTerms(total, ade.mean().detach(), nll.mean().detach(), int(rows.numel()))
