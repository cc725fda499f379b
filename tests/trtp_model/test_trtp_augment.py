"""Start-offset augmentation: the shifted sample is the same scene seen from a target beside its lane, and a
network trained with it learns to return to the lane (checked against one trained without it)."""

from __future__ import annotations

import numpy as np
import pytest
import torch
from shapely.geometry import LineString, Point
from trtp_synthetic import DT, synthetic_samples

from riskplan.data.windows import SampleConfig
from riskplan.prediction.trtp.augment import AugmentedEpoch, StartOffsetConfig, offset_start, remaining_offset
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
