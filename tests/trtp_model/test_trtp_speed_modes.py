"""Several trajectories per path (``speed_modes``): slots, probabilities, and that they learn two speed profiles
on one path that a single trajectory per path can only average."""

from __future__ import annotations

import numpy as np
import pytest
import torch
from trtp_synthetic import DT, follow, make_sample

from riskplan.data.windows import SampleConfig
from riskplan.prediction.trtp.batching import collate
from riskplan.prediction.trtp.checkpoint import load_checkpoint
from riskplan.prediction.trtp.metrics import metric_sums
from riskplan.prediction.trtp.model import TRTP, TRTPConfig
from riskplan.prediction.trtp.train import TrainConfig, TRTPTrainFile, train_trtp

SMALL = TRTPConfig(embed=16, hidden=32, heads=2, decoder_hidden=64, path_embed=8, path_hidden=16)


def test_a_path_s_modes_share_its_probability_and_padded_paths_get_none():
    rng = np.random.default_rng(3)
    batch = collate([make_sample(rng, 0, n_paths=3, n_neighbours=2), make_sample(rng, 1, n_paths=1, n_neighbours=0)])
    torch.manual_seed(0)
    model = TRTP(SMALL.model_copy(update={"speed_modes": 3})).eval()
    seen = []  # the path probability decoder's own output within the same forward pass
    model.probability_decoder.register_forward_hook(lambda module, args, output: seen.append(output))
    with torch.no_grad():
        out = model(batch)
    path_p = seen[0].exp()
    assert out.trajectories.shape == (2, 9, 12, 3) and out.log_probs.shape == (2, 9)
    p = out.probabilities
    assert torch.allclose(p.sum(-1), torch.ones(2), atol=1e-6)
    assert (p[1, 3:] == 0).all() and (p[1, :3] > 0).all()  # sample 1 has one real path: slots 0-2
    assert torch.allclose(p.view(2, 3, 3).sum(-1), path_p, atol=1e-6)  # a path's modes add up to the path
    assert not torch.allclose(out.trajectories[0, 0], out.trajectories[0, 1])  # each mode has its own outputs


def _stop_or_go(n: int, seed: int) -> list:
    """One straight path; the same kind of history, then half the targets keep their speed and half brake to a
    stand at 3 m/s^2: nothing observed tells which, so one trajectory per path can only average the two."""
    rng = np.random.default_rng(seed)
    samples = []
    t = DT * np.arange(1, 13)
    for i in range(n):
        s = make_sample(rng, i, n_paths=1, n_neighbours=0)
        v = float(s.history[-1, 3])
        if rng.random() < 0.5:
            stop_t = v / 3.0
            tt = np.minimum(t, stop_t)
            s.future = follow(s.paths[0], v * tt - 1.5 * tt**2)
        samples.append(s)
    return samples


@pytest.mark.slow
def test_two_modes_per_path_learn_stop_and_go_where_one_averages_them(tmp_path):
    train, val = _stop_or_go(384, 0), _stop_or_go(96, 1)
    sample_config = SampleConfig().model_dump(mode="json")
    ade = {}
    for modes in (1, 2):
        cfg = TRTPTrainFile(model=SMALL.model_copy(update={"speed_modes": modes}),
                            train=TrainConfig(epochs=10, batch_size=32, lr=3e-3))  # fmt: skip
        result = train_trtp(train, val, cfg, tmp_path / f"modes{modes}", 0, sample_config, {})
        model = load_checkpoint(result.last_path).model.eval()
        with torch.no_grad():
            sums = metric_sums(model(collate(val)), collate(val), ks=(2,), dt=DT)
        ade[modes] = sums["minADE_2"] / sums["count"]
    # Stop and go part by up to 40 m at 6 s: the average misses both by metres, two modes each by far less.
    assert ade[1] > 3.0 and ade[2] < 0.3 * ade[1], ade
