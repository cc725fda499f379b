"""Start-offset augmentation: the shifted sample is the same scene seen from a target beside its lane, and a
network trained with it learns to return to the lane (checked against one trained without it). History noise: the
noise has the configured spread and touches nothing but the observed history states."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
import torch
from shapely.geometry import LineString, Point
from trtp_synthetic import DT, synthetic_samples

from riskplan.data.windows import SampleConfig
from riskplan.prediction.trtp.augment import (
    AugmentedEpoch,
    HistoryNoiseConfig,
    StartOffsetConfig,
    noisy_history,
    offset_start,
    remaining_offset,
)
from riskplan.prediction.trtp.batching import collate
from riskplan.prediction.trtp.checkpoint import load_checkpoint
from riskplan.prediction.trtp.model import TRTPConfig
from riskplan.prediction.trtp.train import TrainConfig, TRTPTrainFile, train_trtp


def test_the_remaining_offset_is_a_smoothstep_from_one_to_zero():
    t = np.array([0.0, 1.0, 2.0, 4.0, 6.0])
    # 1 - (3u^2 - 2u^3) with u = t / 4, by hand: u = 0, 1/4, 1/2, 1, 1 (clipped)
    assert remaining_offset(t, 4.0) == pytest.approx([1.0, 1 - (3 / 16 - 2 / 64), 0.5, 0.0, 0.0])


def test_an_offset_target_keeps_its_history_and_returns_to_its_original_future():
    sample = synthetic_samples(1, seed=3)[0]
    shifted = offset_start(sample, delta=2.0, closing_s=3.0, dt=DT)
    np.testing.assert_array_equal(shifted.history, sample.history)  # the target itself is where it was: the origin
    np.testing.assert_allclose(shifted.paths[..., 1], sample.paths[..., 1] - 2.0)  # the road moved 2 m to its right
    np.testing.assert_allclose(shifted.paths[..., [0, 2]], sample.paths[..., [0, 2]])
    np.testing.assert_allclose(shifted.neighbours[..., 1], sample.neighbours[..., 1] - 2.0)
    # From 3 s on the future is the original one in the world, i.e. 2 m to the right in the shifted frame; at 1.5 s
    # (half the closing time) half the offset is closed.
    t = DT * np.arange(1, 13)
    np.testing.assert_allclose(shifted.future[t >= 3.0, :2], sample.future[t >= 3.0, :2] - [0.0, 2.0])
    np.testing.assert_allclose(shifted.future[t == 1.5, 1], sample.future[t == 1.5, 1] - 1.0)
    # The future's yaw is the heading of its own steps wherever the original one was (the synthetic truth follows
    # its path's heading exactly, so compare the change of step direction).
    def step_heading(future):
        steps = np.diff(np.vstack([[0.0, 0.0], future[:, :2]]), axis=0)
        return np.arctan2(steps[:, 1], steps[:, 0])

    np.testing.assert_allclose(
        shifted.future[:, 2] - sample.future[:, 2], step_heading(shifted.future) - step_heading(sample.future), atol=1e-9
    )
    assert shifted.gt_path == sample.gt_path


def test_an_epoch_is_augmented_as_configured_reproducibly_and_only_when_read():
    samples = synthetic_samples(40, seed=4)
    off = AugmentedEpoch(samples, StartOffsetConfig(), DT, np.random.default_rng(0))
    assert len(off) == 40 and all(off[i] is s for i, s in enumerate(samples))
    cfg = StartOffsetConfig(probability=0.5)
    a = AugmentedEpoch(samples, cfg, DT, np.random.default_rng([1, 2]))
    b = AugmentedEpoch(samples, cfg, DT, np.random.default_rng([1, 2]))
    changed = [not np.array_equal(a[i].paths, s.paths) for i, s in enumerate(samples)]
    assert 10 <= sum(changed) <= 30
    assert all(np.array_equal(a[i].future, b[i].future) for i in range(40))
    # The draws, in sample order: chosen, then offsets, then closing times, as the epoch applies them.
    rng = np.random.default_rng([1, 2])
    chosen, delta, closing = rng.random(40) < 0.5, rng.uniform(-2.5, 2.5, 40), rng.uniform(3.0, 8.0, 40)
    assert changed == list(chosen)
    i = int(np.argmax(chosen))
    assert np.array_equal(a[i].future, offset_start(samples[i], delta[i], closing[i], DT).future)
    with pytest.raises(ValueError, match="closing_s"):
        StartOffsetConfig(closing_s=(5.0, 2.0))


def test_history_noise_has_the_configured_spread_and_leaves_the_origin_future_and_unobserved_steps():
    sample = next(s for s in synthetic_samples(20, seed=5) if s.neighbours.shape[0] and not s.neighbour_valid.all())
    noise = HistoryNoiseConfig(probability=1.0, position_m=0.1, yaw_rad=0.02, speed_mps=0.3, acceleration_mps2=0.7,
                               yaw_rate_radps=0.05)  # fmt: skip
    rng = np.random.default_rng(0)
    draws = [noisy_history(sample, noise.std(), rng) for _ in range(4000)]
    hist = np.stack([d.history for d in draws]) - sample.history  # [D, H, 6]
    assert np.all(hist[:, -1, :3] == -sample.history[-1, :3])  # the current pose stays the origin (0, 0, 0)
    expected = [0.1, 0.1, 0.02, 0.3, 0.7, 0.05]  # the synthetic speeds are >= 3 m/s: clipping at 0 never acts
    np.testing.assert_allclose(hist[:, :-1].std(axis=(0, 1)), expected, rtol=0.05)
    np.testing.assert_allclose(hist[:, -1, 3:].std(axis=0), expected[3:], rtol=0.05)
    assert np.abs(hist[:, :-1].mean(axis=(0, 1))).max() < 0.01
    nb = np.stack([d.neighbours for d in draws]) - sample.neighbours
    assert np.all(nb[:, ~sample.neighbour_valid] == 0.0)
    np.testing.assert_allclose(nb[:, sample.neighbour_valid].std(axis=(0, 1)), expected, rtol=0.05)
    for d in draws[:5]:
        np.testing.assert_array_equal(d.future, sample.future)
        np.testing.assert_array_equal(d.paths, sample.paths)
    standing = noisy_history(dataclasses.replace(sample, history=sample.history * [1, 1, 1, 0, 1, 1]), noise.std(), rng)
    assert np.all(standing.history[:, 3] >= 0.0)  # a standing target's noisy speed is never negative


def test_noise_draws_follow_the_offset_draws_so_switching_noise_on_leaves_them():
    samples = synthetic_samples(40, seed=6)
    offsets = StartOffsetConfig(probability=0.5)
    noise = HistoryNoiseConfig(probability=0.5)
    plain = AugmentedEpoch(samples, offsets, DT, np.random.default_rng([3, 4]))
    noisy = AugmentedEpoch(samples, offsets, DT, np.random.default_rng([3, 4]), noise)
    assert all(np.array_equal(plain[i].paths, noisy[i].paths) for i in range(40))  # the same offsets
    rng = np.random.default_rng([3, 4])
    rng.random(40), rng.uniform(size=40), rng.uniform(size=40)  # chosen, offsets, closing times
    chosen, seeds = rng.random(40) < 0.5, rng.integers(0, 2**63 - 1, 40)
    changed = [not np.array_equal(noisy[i].history, plain[i].history) for i in range(40)]
    assert changed == list(chosen) and 10 <= sum(changed) <= 30
    i = int(np.argmax(chosen))
    expected = noisy_history(plain[i], noise.std(), np.random.default_rng(seeds[i]))
    np.testing.assert_array_equal(noisy[i].history, expected.history)


SMALL = TRTPConfig(embed=16, hidden=32, heads=2, decoder_hidden=64, path_embed=8, path_hidden=16)


def _final_distance_from_the_lane(checkpoint, samples) -> float:
    """Mean distance (m) of the true path's mode at 6 s from that path's centreline."""
    batch = collate(samples)
    with torch.no_grad():
        out = checkpoint.model(batch)
    ends = out.trajectories[torch.arange(len(samples)), batch.gt_path, -1, :2].numpy()
    return float(np.mean([LineString(s.paths[s.gt_path, :, :2]).distance(Point(e)) for s, e in zip(samples, ends)]))


def test_training_with_start_offsets_teaches_the_network_to_return_to_its_lane(tmp_path):
    train, val = synthetic_samples(256, seed=0), synthetic_samples(64, seed=1)
    offset_val = [offset_start(s, 2.0, 4.0, DT) for s in val]  # 2 m left of the lane, back on it after 4 s
    sample_config = SampleConfig().model_dump(mode="json")
    distances = {}
    for start_offset, probability in (("added", 0.0), ("added", 0.5), ("retained", 0.0), ("retained", 0.5)):
        model = SMALL.model_copy(update={"start_offset": start_offset})
        train_cfg = TrainConfig(epochs=8, batch_size=32, lr=3e-3, start_offset=StartOffsetConfig(probability=probability))
        run = tmp_path / f"{start_offset}{probability}"
        result = train_trtp(train, val, TRTPTrainFile(model=model, train=train_cfg), run, 0, sample_config, {})
        distances[start_offset, probability] = _final_distance_from_the_lane(load_checkpoint(result.last_path), offset_val)
    # The truth ends on the centreline. Adding the start offset to every lateral output keeps the 2 m to the end,
    # even trained on offset targets; a learned retained share closes part of it untrained and more once the
    # training targets start beside the lane.
    assert distances["added", 0.0] > 1.5 and distances["added", 0.5] > 1.5
    assert distances["retained", 0.5] < distances["retained", 0.0] < 0.5 * distances["added", 0.0]
    assert distances["retained", 0.5] < 0.25 * distances["added", 0.0]
