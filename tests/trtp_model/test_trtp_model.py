"""TRTP network: output shapes, masks of padded neighbours/paths, and the curvilinear path frame."""

from __future__ import annotations

import math

import numpy as np
import torch
from trtp_synthetic import make_sample

from riskplan.prediction.trtp.batching import collate
from riskplan.prediction.trtp.model import TRTP, TRTPConfig
from riskplan.prediction.trtp.model.path_frame import PathFrame
from riskplan.prediction.trtp.model.trtp import path_leaders


def _model(**kw) -> TRTP:
    torch.manual_seed(0)
    return TRTP(TRTPConfig(**kw)).eval()


def _mixed_samples():
    rng = np.random.default_rng(3)
    return [
        make_sample(rng, 0, n_paths=3, n_neighbours=3),
        make_sample(rng, 1, n_paths=1, n_neighbours=0),
        make_sample(rng, 2, n_paths=2, n_neighbours=1),
        make_sample(rng, 3, n_paths=0, n_neighbours=2),
    ]


def test_shapes_and_padded_paths_get_exactly_zero_probability():
    samples = _mixed_samples()
    batch = collate(samples)
    assert batch.paths.shape == (4, 3, 20, 3) and batch.neighbours.shape == (4, 3, 5, 6)
    with torch.no_grad():
        out = _model()(batch)
    assert out.trajectories.shape == (4, 3, 12, 3)
    p = out.probabilities
    assert torch.equal(p[1, 1:], torch.zeros(2)) and p[2, 2] == 0.0
    assert torch.equal(p[3], torch.zeros(3))  # no path at all: no probability mass, and no NaN
    assert torch.allclose(p[:3].sum(-1), torch.ones(3), atol=1e-6)
    assert torch.isfinite(out.trajectories).all()
    assert torch.equal(out.trajectories[1, 1:], torch.zeros(2, 12, 3))


def test_padded_content_does_not_change_outputs():
    batch = collate(_mixed_samples())
    model = _model()
    with torch.no_grad():
        ref = model(batch)
        noisy = collate(_mixed_samples())
        gen = torch.Generator().manual_seed(1)
        pad_paths = ~noisy.path_mask
        noisy.paths[pad_paths] = torch.randn(noisy.paths[pad_paths].shape, generator=gen) * 50
        noisy.path_lengths[pad_paths] = 123.0
        pad_steps = ~noisy.neighbour_valid
        noisy.neighbours[pad_steps] = torch.randn(noisy.neighbours[pad_steps].shape, generator=gen) * 50
        noisy.neighbours[1, 0] = float("nan")  # sample 1 has no neighbours: its slot is pure padding
        out = model(noisy)
    assert torch.equal(out.trajectories, ref.trajectories)
    assert torch.equal(out.log_probs, ref.log_probs)


def test_neighbours_change_the_prediction():
    """The interaction attention is not a no-op: moving a real neighbour changes the target's modes."""
    batch = collate(_mixed_samples()[:1])
    model = _model()
    with torch.no_grad():
        ref = model(batch)
        batch.neighbours[0, 0, :, 1] += 5.0
        out = model(batch)
    assert not torch.allclose(out.trajectories, ref.trajectories)


def test_path_frame_on_an_l_shaped_path():
    # Along +x for 10 m, then up +y for 10 m; the origin sits 1 m right of the first leg at x = 3.
    pts = [(x - 3.0, 1.0, 0.0) for x in range(0, 11)] + [(7.0, 1.0 + y, math.pi / 2) for y in range(1, 11)]
    frame = PathFrame.from_poses(torch.tensor(pts, dtype=torch.float64))
    s0, d0 = frame.project_origin()
    assert math.isclose(float(s0), 3.0, abs_tol=1e-9) and math.isclose(float(d0), -1.0, abs_tol=1e-9)
    s = torch.tensor([3.0, 12.0, 25.0, -2.0], dtype=torch.float64)
    d = torch.tensor([0.5, 0.5, 0.0, 0.0], dtype=torch.float64)
    xy, tx, ty = frame.to_xy(s, d)
    # s=3: (0, 1) + 0.5 left (+y); s=12: 2 m up the second leg, 0.5 left (-x); s=25: 5 m past the end (extended);
    # s=-2: 2 m before the start, along the first segment.
    expected = torch.tensor([[0.0, 1.5], [6.5, 3.0], [7.0, 16.0], [-5.0, 1.0]], dtype=torch.float64)
    assert torch.allclose(xy, expected, atol=1e-9)
    heading = torch.tensor([0.0, math.pi / 2, math.pi / 2, 0.0], dtype=torch.float64)
    assert torch.allclose(tx, torch.cos(heading)) and torch.allclose(ty, torch.sin(heading))


def test_the_leader_on_an_l_shaped_path_is_the_nearest_car_ahead_on_it_going_its_way():
    # The L-shaped path of the test above (origin's foot at s = 3); neighbours as (x, y, yaw, v):
    pts = [(x - 3.0, 1.0, 0.0) for x in range(0, 11)] + [(7.0, 1.0 + y, math.pi / 2) for y in range(1, 11)]
    frame = PathFrame.from_poses(torch.tensor([pts], dtype=torch.float64))
    s0, _ = frame.project_origin()
    cars = {
        "up the second leg, 0.5 m beside it, at 4 m/s": (7.5, 5.0, math.pi / 2, 4.0),  # s = 10 + 4 = 14: gap 11
        "nearer but 3 m beside the first leg": (2.0, 4.0, 0.0, 8.0),
        "behind the target": (-2.0, 1.0, 0.0, 8.0),
        "nearer, on the first leg, coming the other way": (4.0, 1.2, math.pi, 6.0),
        "past the path's end": (7.0, 14.0, math.pi / 2, 3.0),
    }
    states = torch.zeros(1, len(cars), 6, dtype=torch.float64)
    states[0, :, :4] = torch.tensor(list(cars.values()), dtype=torch.float64)
    lengths = torch.tensor([20.0], dtype=torch.float64)
    every = path_leaders(frame, s0, lengths, states, torch.ones(1, len(cars), dtype=torch.bool))
    assert torch.allclose(every, torch.tensor([[1.0, 11.0, 4.0]], dtype=torch.float64), atol=1e-9)
    # Unobserved now: not a leader; a car standing across the first leg at s = 6 is one (gap 3, speed 0).
    assert path_leaders(frame, s0, lengths, states, torch.zeros(1, len(cars), dtype=torch.bool)).abs().sum() == 0
    states[0, 1, :4] = torch.tensor([3.0, 1.0, math.pi / 2, 0.0])
    assert torch.allclose(path_leaders(frame, s0, lengths, states, torch.ones(1, len(cars), dtype=torch.bool)),
                          torch.tensor([[1.0, 3.0, 0.0]], dtype=torch.float64), atol=1e-9)  # fmt: skip


def test_path_decoder_moves_forward_along_the_path():
    """With the path parametrisation every mode starts at the target's projection and never goes backwards."""
    batch = collate(_mixed_samples()[:3])
    with torch.no_grad():
        out = _model()(batch)
    for b in range(3):
        for k in range(int(batch.path_mask[b].sum())):
            frame = PathFrame.from_poses(batch.paths[b, k].double())
            pts = out.trajectories[b, k, :, :2].double()
            # progress = arc length of the foot point of each predicted position (monotone, beyond the origin's)
            seg_a, seg_t = frame.points[:-1], frame.tangents
            along = ((pts[:, None] - seg_a[None]) * seg_t[None]).sum(-1)
            seg_len = frame.s[1:] - frame.s[:-1]
            foot = seg_a[None] + along.clamp(min=torch.zeros_like(seg_len), max=seg_len)[..., None] * seg_t[None]
            best = (pts[:, None] - foot).norm(dim=-1).argmin(-1)
            prog = frame.s[:-1][best] + along.gather(1, best[:, None]).squeeze(1).clamp(min=0)
            assert (torch.diff(prog) >= -1e-3).all()


def test_constant_speed_prior_makes_a_zero_output_constant_speed_along_the_path():
    """With ``progress_prior="constant_speed"`` and the decoder's last layer zeroed, every mode's progress along
    its path grows by exactly v0 * dt per step (v0 the target's current speed); without the prior it is the
    speed-independent softplus(0) * step_scale."""
    batch = collate(_mixed_samples()[:3])
    for prior in ("constant_speed", "none"):
        model = _model(progress_prior=prior, start_offset="retained")
        last = model.trajectory_decoder.mlp[-1]
        with torch.no_grad():
            last.weight.zero_()
            last.bias.zero_()
            out = model(batch)
        for b in range(3):
            v0 = float(batch.history[b, -1, 3])
            step = v0 * 0.5 if prior == "constant_speed" else math.log(2.0) * 3.0
            for k in range(int(batch.path_mask[b].sum())):
                frame = PathFrame.from_poses(batch.paths[b, k].double())
                s, *_ = frame.project(*out.trajectories[b, k, :, :2].double().unbind(-1))
                s0, _ = frame.project_origin()
                inside = (s0 + step * torch.arange(1, 13, dtype=s.dtype)) < frame.s[-1] - 1e-6
                expected = s0 + step * torch.arange(1, 13, dtype=s.dtype)
                assert torch.allclose(s[inside], expected[inside], atol=1e-3), (prior, b, k)


def test_target_frame_variant_runs():
    batch = collate(_mixed_samples())
    with torch.no_grad():
        out = _model(trajectory_frame="target")(batch)
    assert out.trajectories.shape == (4, 3, 12, 3) and torch.isfinite(out.trajectories).all()


def test_batch_without_any_path_or_neighbour():
    batch = collate([make_sample(np.random.default_rng(0), 0, n_paths=0, n_neighbours=0)])
    with torch.no_grad():
        out = _model()(batch)
    assert torch.equal(out.probabilities, torch.zeros(1, 1)) and torch.equal(out.trajectories, torch.zeros(1, 1, 12, 3))
