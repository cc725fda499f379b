"""The TRTP loss and validation metrics on hand-computed cases."""

from __future__ import annotations

import math

import numpy as np
import pytest
import torch
from trtp_synthetic import make_sample

from riskplan.prediction.trtp.batching import collate
from riskplan.prediction.trtp.loss import LossConfig, trtp_loss
from riskplan.prediction.trtp.metrics import metric_sums
from riskplan.prediction.trtp.model import TRTPOutput


def _batch(n_paths: list[int], gt: list[int]):
    rng = np.random.default_rng(0)
    samples = []
    for i, (k, g) in enumerate(zip(n_paths, gt)):
        s = make_sample(rng, i, n_paths=k, n_neighbours=1)
        s.future = np.zeros((12, 3))
        s.future_valid = np.ones(12, bool)
        s.gt_path = g
        samples.append(s)
    return collate(samples)


def test_loss_hand_computed():
    # Sample 0: gt path 1 with p = 0.25; its trajectory is off by (3, 4) at the 8 valid steps and by 100 m at the 4
    # invalid ones (must be ignored): ADE = 5. Sample 1: gt_path = -1, skipped even though its errors are huge.
    batch = _batch([3, 2], [1, -1])
    batch.future_valid[0, 8:] = False
    traj = torch.zeros(2, 3, 12, 3)
    traj[0, 1, :8, 0], traj[0, 1, :8, 1] = 3.0, 4.0
    traj[0, 1, 8:, 0] = 100.0
    traj[0, 0] = 50.0  # other modes do not enter the trajectory term
    traj[1] = 1000.0
    log_p = torch.log(torch.tensor([[0.5, 0.25, 0.25], [0.5, 0.5, 0.0]]))
    terms = trtp_loss(TRTPOutput(traj, log_p), batch, LossConfig(alpha=0.5, beta=1.0))
    assert terms.count == 1
    assert math.isclose(float(terms.ade), 5.0, rel_tol=1e-6)
    assert math.isclose(float(terms.nll), math.log(4.0), rel_tol=1e-6)
    assert math.isclose(float(terms.total), 0.5 * 5.0 + math.log(4.0), rel_tol=1e-6)


def test_loss_mean_over_samples_and_weights():
    # Two usable samples: ADE 1 with p* = 1/2 and ADE 3 with p* = 1 (single path); alpha = 2, beta = 0.5.
    batch = _batch([2, 1], [0, 0])
    traj = torch.zeros(2, 2, 12, 3)
    traj[0, 0, :, 1] = 1.0
    traj[1, 0, :, 0] = -3.0
    log_p = torch.log(torch.tensor([[0.5, 0.5], [1.0, 0.0]]))
    terms = trtp_loss(TRTPOutput(traj, log_p), batch, LossConfig(alpha=2.0, beta=0.5))
    expected = ((2.0 * 1.0 + 0.5 * math.log(2.0)) + (2.0 * 3.0 + 0.0)) / 2
    assert math.isclose(float(terms.total), expected, rel_tol=1e-6)


def test_loss_without_ground_truth_paths_is_zero_and_differentiable():
    batch = _batch([2], [-1])
    traj = torch.ones(1, 2, 12, 3, requires_grad=True)
    terms = trtp_loss(TRTPOutput(traj, torch.log(torch.tensor([[0.5, 0.5]]))), batch, LossConfig())
    terms.total.backward()
    assert terms.count == 0 and terms.total.item() == 0.0 and torch.equal(traj.grad, torch.zeros_like(traj))


def test_metrics_hand_computed():
    # Sample 0 (3 paths): mode A p=0.6 lateral error 3 m everywhere; mode B p=0.3 error 1 m; mode C p=0.1 exact.
    # Top-1 = A: ADE 3, miss. Top-5 holds C: minADE 0, hit. Sample 1 has no path: constant velocity in the target
    # frame (x = v t), ground truth = the same line shifted 0.5 m sideways -> ADE 0.5, hit at every k.
    batch = _batch([3, 0], [2, -1])
    v = float(batch.history[1, -1, 3])
    t = 0.5 * torch.arange(1, 13)
    batch.future[1, :, 0], batch.future[1, :, 1] = v * t, 0.5
    traj = torch.zeros(2, 3, 12, 3)
    traj[0, 0, :, 1], traj[0, 1, :, 1] = 3.0, 1.0
    log_p = torch.log(torch.tensor([[0.6, 0.3, 0.1], [0.0, 0.0, 0.0]]))
    m = metric_sums(TRTPOutput(traj, log_p), batch, (1, 5), dt=0.5)
    assert m["count"] == 2
    assert math.isclose(m["minADE_1"], 3.0 + 0.5, rel_tol=1e-5) and m["MR_2_1"] == 1.0
    assert math.isclose(m["minADE_5"], 0.0 + 0.5, rel_tol=1e-5) and m["MR_2_5"] == 0.0
    assert math.isclose(m["minFDE_5"], 0.5, rel_tol=1e-5)


def test_with_several_modes_per_path_the_loss_trains_the_gt_path_s_mode_nearest_the_truth():
    # Two paths x two modes (slots path-major: 0, 1 = path 0; 2, 3 = path 1), gt path 1. Its mode 2 is off by 5 m
    # everywhere, mode 3 by 1 m: the trajectory term is 1 and the probability term -log p(slot 3) = log 8; slot 0,
    # although exact, belongs to another path and does not count.
    batch = _batch([2], [1])
    traj = torch.zeros(1, 4, 12, 3)
    traj[0, 2, :, 0] = 5.0
    traj[0, 3, :, 1] = 1.0
    log_p = torch.log(torch.tensor([[0.5, 0.125, 0.25, 0.125]]))
    terms = trtp_loss(TRTPOutput(traj, log_p), batch, LossConfig(alpha=0.5, beta=1.0))
    assert math.isclose(float(terms.ade), 1.0, rel_tol=1e-6)
    assert math.isclose(float(terms.nll), math.log(8.0), rel_tol=1e-6)


def test_metrics_rank_every_mode_of_every_path_and_skip_padded_paths_modes():
    # Sample with 1 real path of 2 padded slots, two modes each: the real path's second mode (p 0.75) is exact, so
    # minADE_1 = 0 and no miss; the padded path's modes (exact too, but -inf) never count.
    batch = _batch([1, 2], [0, 0])
    traj = torch.full((2, 4, 12, 3), 10.0)
    traj[0, 1] = 0.0
    traj[0, 2:] = 0.0  # padded slots of sample 0
    log_p = torch.log(torch.tensor([[0.25, 0.75, 0.0, 0.0], [0.25, 0.25, 0.25, 0.25]]))
    sums = metric_sums(TRTPOutput(traj, log_p), batch, ks=(1, 5), dt=0.5)
    assert sums["count"] == 2.0
    assert sums["minADE_1"] == pytest.approx(0.0 + 10.0 * math.sqrt(2))
    assert sums["MR_2_5"] == 1.0  # sample 1 misses with every mode; sample 0 hits


def test_the_final_displacement_term_adds_the_error_at_the_last_valid_step():
    # The gt mode is off by 1 m for the first 7 valid steps and by 5 m at the 8th, the last valid one (steps 9-12
    # invalid, off by 100 m): ADE = (7 + 5) / 8 = 1.5, FDE = 5; total = 0.5 * 1.5 + 2 * 5 (log p* = 0).
    batch = _batch([1], [0])
    batch.future_valid[0, 8:] = False
    traj = torch.zeros(1, 1, 12, 3)
    traj[0, 0, :7, 1] = 1.0
    traj[0, 0, 7, 1] = 5.0
    traj[0, 0, 8:, 1] = 100.0
    terms = trtp_loss(TRTPOutput(traj, torch.zeros(1, 1)), batch, LossConfig(alpha=0.5, beta=1.0, fde=2.0))
    assert math.isclose(float(terms.ade), 1.5, rel_tol=1e-6)
    assert math.isclose(float(terms.total), 0.5 * 1.5 + 2.0 * 5.0, rel_tol=1e-6)
