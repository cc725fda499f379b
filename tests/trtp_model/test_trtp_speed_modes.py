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
    with torch.no_grad():
        out = model(batch)
        path_p = model.probability_decoder(*_path_decoder_inputs(model, batch)).exp()
    assert out.trajectories.shape == (2, 9, 12, 3) and out.log_probs.shape == (2, 9)
    p = out.probabilities
    assert torch.allclose(p.sum(-1), torch.ones(2), atol=1e-6)
    assert (p[1, 3:] == 0).all() and (p[1, :3] > 0).all()  # sample 1 has one real path: slots 0-2
    assert torch.allclose(p.view(2, 3, 3).sum(-1), path_p, atol=1e-6)  # a path's modes add up to the path
    assert not torch.allclose(out.trajectories[0, 0], out.trajectories[0, 1])  # each mode has its own outputs


def _path_decoder_inputs(model: TRTP, batch):
    """The probability decoder's inputs, recomputed the way ``forward_tensors`` builds them."""
    from riskplan.prediction.trtp.batching import pose_features, state_features
    from riskplan.prediction.trtp.model.path_frame import PathFrame
    from riskplan.prediction.trtp.model.trtp import PATH_SCALARS

    sc = model.cfg.scaling
    valid = torch.ones(batch.history.shape[:-1], dtype=torch.bool)
    e_t = model.interaction(model.target_encoder(state_features(batch.history, valid, sc)),
                            model.neighbour_encoder(state_features(batch.neighbours, batch.neighbour_valid, sc)),
                            batch.neighbour_mask)  # fmt: skip
    owner = batch.path_mask.nonzero()[:, 0]
    real, lengths = batch.paths[batch.path_mask], batch.path_lengths[batch.path_mask]
    s0, d0 = PathFrame.from_poses(real).project_origin()
    reach = batch.history[owner, -1, 3] * model.cfg.dt * model.cfg.future_steps
    scalars = torch.stack([lengths, lengths - s0, s0, d0, lengths - s0 - reach], dim=-1) / sc.path_length
    assert scalars.shape[-1] == PATH_SCALARS
    e_path = model.path_encoder(pose_features(real[:, model.read_poses(batch.paths.shape[2])], sc), scalars)
    return e_t, owner, e_path, batch.path_mask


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
