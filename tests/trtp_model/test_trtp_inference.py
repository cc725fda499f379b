"""The traced network (``TracedTRTP``) gives the eager model's outputs on batches of other shapes than the one it
was traced on: batch size, neighbour and path counts are dynamic in the trace."""

from __future__ import annotations

import dataclasses

import numpy as np
import torch
from trtp_synthetic import make_sample

from riskplan.prediction.trtp.batching import collate
from riskplan.prediction.trtp.inference import TracedTRTP
from riskplan.prediction.trtp.model import TRTP, TRTPConfig


def _batches():
    rng = np.random.default_rng(7)
    shapes = [  # (paths, neighbours) per sample
        [(2, 2), (1, 0), (1, 1)],
        [(1, 0)],  # a single sample, one path, no neighbour
        [(3, 6), (2, 1), (0, 3), (1, 0), (3, 2)],  # more paths and neighbours than the first batch, a pathless sample
    ]
    return [collate([make_sample(rng, i, n_paths=p, n_neighbours=n) for i, (p, n) in enumerate(b)]) for b in shapes]


def test_traced_equals_eager_on_other_shapes():
    torch.manual_seed(0)
    model = TRTP(TRTPConfig(embed=16, hidden=32, heads=2, decoder_hidden=64, path_embed=8, path_hidden=16)).eval()
    traced = TracedTRTP(model)
    with torch.inference_mode():
        for batch in _batches():  # traced on the first, reused for the others
            ref, out = model(batch), traced(batch)
            assert out.trajectories.shape == ref.trajectories.shape
            torch.testing.assert_close(out.trajectories, ref.trajectories, atol=1e-5, rtol=1e-5)
            real = batch.path_mask
            torch.testing.assert_close(out.log_probs[real], ref.log_probs[real], atol=1e-5, rtol=1e-5)
            assert torch.isneginf(out.log_probs[~real]).all()
    assert len(traced._traces) == 1


def test_trace_per_path_length():
    torch.manual_seed(0)
    model = TRTP(TRTPConfig(embed=16, hidden=16, heads=2, decoder_hidden=32, path_embed=8, path_hidden=8)).eval()
    traced = TracedTRTP(model)
    batch = _batches()[0]
    with torch.inference_mode():
        traced(batch)
        halved = dataclasses.replace(batch, paths=batch.paths[:, :, ::2].contiguous())
        torch.testing.assert_close(traced(halved).trajectories, model(halved).trajectories, atol=1e-5, rtol=1e-5)
    assert sorted(traced._traces) == [10, 20]
