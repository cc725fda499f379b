"""Temperature scaling of TRTP's mode probabilities: the tempered softmax by hand, the loss's target mode, the fit
recovering a known over-sharpening, and T = 1 leaving the predictor's output untouched."""

from __future__ import annotations

import numpy as np
import pytest
import torch
from scipy.special import log_softmax
from test_trtp_predictor import _scene

from riskplan.data.sample import Sample
from riskplan.data.windows import SampleConfig
from riskplan.prediction.trtp.calibration import (
    CalibrationSet,
    fit_temperature,
    target_mode,
    tempered_probabilities,
)
from riskplan.prediction.trtp.model import TRTP, TRTPConfig
from riskplan.prediction.trtp.predictor import TRTPPredictor


def test_tempered_probabilities_by_hand():
    # T = 2 takes square roots: [0.8, 0.6] normalised
    assert tempered_probabilities(np.array([0.64, 0.36]), 2.0) == pytest.approx([0.8 / 1.4, 0.6 / 1.4])
    # T = 0.5 squares; a zero (float32 underflow) stays negligible
    assert tempered_probabilities(np.array([0.5, 0.25, 0.0]), 0.5) == pytest.approx([0.8, 0.2, 0.0])


def _sample(gt_path: int, future_xy: np.ndarray, paths: int = 2) -> Sample:
    steps = len(future_xy)
    future = np.zeros((steps, 3))
    future[:, :2] = future_xy
    return Sample("s", "a", 0.0, "synthetic", "m", np.zeros(3), np.zeros((5, 6)), np.zeros((0, 5, 6)),
                  np.zeros((0, 5), dtype=bool), np.zeros((paths, 4, 3)), np.ones(paths), future,
                  np.ones(steps, dtype=bool), gt_path)


def test_target_mode_is_the_ground_truth_paths_mode_nearest_the_truth():
    gt = np.column_stack([np.arange(1.0, 5.0), np.zeros(4)])
    # 2 paths x 2 modes, path-major; mode 0 (path 0) is exact, but the truth's path is 1: its modes are 1 m and
    # 0.5 m off on average (mode 2 is 0 m off at the end but 2 m at the start: mean 1.25 m)
    traj = np.stack([gt, gt + [0, 3.0], gt + np.column_stack([np.zeros(4), [2.0, 1.5, 1.0, 0.5]]), gt + [0, 0.5]])
    assert target_mode(_sample(1, gt), traj) == 3
    assert target_mode(_sample(0, gt), traj) == 0
    assert target_mode(_sample(-1, gt), traj) is None


def test_calibration_set_pads_samples_and_skips_those_without_a_target():
    gt = np.column_stack([np.arange(1.0, 5.0), np.zeros(4)])
    two = (np.stack([gt + [0, 1.0], gt]), np.array([0.75, 0.25]))  # 2 paths, one mode each; truth on path 1
    four = (np.stack([gt, gt, gt + [0, 1.0], gt]), np.array([0.1, 0.2, 0.3, 0.4]))
    data = CalibrationSet.from_predictions([_sample(1, gt), _sample(-1, gt), _sample(1, gt)], [two, two, four])
    assert data.targets.tolist() == [1, 3]
    assert data.log_probs.shape == (2, 2 * 2) and np.isneginf(data.log_probs[0, 2:]).all()
    assert data.nll(1.0) == pytest.approx(-(np.log(0.25) + np.log(0.4)) / 2)


def test_fit_recovers_a_known_over_sharpening():
    # true mode logits z, targets drawn from softmax(z); the "network" reports softmax(2.5 z): too sharp by 2.5
    rng = np.random.default_rng(0)
    z = rng.normal(0.0, 1.0, size=(20000, 6))
    p = np.exp(log_softmax(z, axis=1))
    targets = (p.cumsum(axis=1) > rng.random((len(p), 1))).argmax(axis=1)
    data = CalibrationSet(log_softmax(2.5 * z, axis=1), targets)
    fitted = fit_temperature(data)
    assert fitted == pytest.approx(2.5, rel=0.05)
    assert data.nll(fitted) < data.nll(1.0)
    # padding past a sample's modes (-inf) changes nothing
    padded = CalibrationSet(np.concatenate([data.log_probs, np.full((len(z), 2), -np.inf)], axis=1), targets)
    assert padded.nll(1.7) == pytest.approx(data.nll(1.7), rel=1e-12)
    # already calibrated logits give T near 1
    assert fit_temperature(CalibrationSet(log_softmax(z, axis=1), targets)) == pytest.approx(1.0, rel=0.05)


def test_fit_without_targets_is_an_error():
    with pytest.raises(ValueError):
        fit_temperature(CalibrationSet(np.zeros((0, 0)), np.zeros(0, dtype=int)))


@pytest.fixture(scope="module")
def model() -> TRTP:
    torch.manual_seed(0)
    return TRTP(TRTPConfig(embed=16, hidden=32, heads=2, decoder_hidden=64, path_embed=8, path_hidden=16))


def test_temperature_one_leaves_the_predictions_bit_identical(model):
    scene = _scene()
    today = TRTPPredictor(model, SampleConfig()).predict(scene)
    unit = TRTPPredictor(model, SampleConfig(), temperature=1.0).predict(scene)
    hot = TRTPPredictor(model, SampleConfig(), temperature=2.0).predict(scene)
    assert set(today) == set(unit) == set(hot) and today["car"].num_modes > 1
    for agent_id, pred in today.items():
        assert np.array_equal(unit[agent_id].probabilities, pred.probabilities)
        assert np.array_equal(unit[agent_id].trajectories, pred.trajectories)
        assert np.array_equal(hot[agent_id].trajectories, pred.trajectories)
    # T = 2 flattens: the square roots of the raw probabilities, normalised; the order of the modes is kept
    raw, flat = today["car"].probabilities, hot["car"].probabilities
    assert flat == pytest.approx(np.sqrt(raw) / np.sqrt(raw).sum(), rel=1e-9)
    assert flat.max() < raw.max() and np.argmax(flat) == np.argmax(raw)


def test_non_positive_temperature_is_refused(model):
    with pytest.raises(ValueError):
        TRTPPredictor(model, SampleConfig(), temperature=0.0)
