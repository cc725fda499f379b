"""ECE of the top mode's probability and its hit (hand-worked cases), and its column in the evaluation table."""

from __future__ import annotations

import numpy as np
import pytest
from pred_eval_fixtures import DT, STEPS, make_sample, straight_road

from riskplan.experiments.prediction_eval.eval_data import EvalData
from riskplan.experiments.prediction_eval.evaluate import PredictionEvalConfig, evaluate
from riskplan.experiments.prediction_eval.metrics import (
    RankedBatch,
    ReliabilityBins,
    expected_calibration_error,
    top_mode_hit,
)
from riskplan.prediction.base import AgentPrediction

T = DT * np.arange(1, STEPS + 1)


def test_probability_09_hit_90_percent_is_calibrated():
    hit = np.zeros(1000)
    hit[:900] = 1.0
    assert expected_calibration_error(np.full(1000, 0.9), hit) == pytest.approx(0.0, abs=1e-12)
    # the same hits claimed at 0.6 are 0.3 under-confident
    assert expected_calibration_error(np.full(1000, 0.6), hit) == pytest.approx(0.3, abs=1e-12)


def test_four_samples_in_two_bins_by_hand():
    # bin [0.1, 0.2): confidence 0.15, hit rate 1/2 -> |0.5 - 0.15| = 0.35; bin [0.8, 0.9): 0.85 vs 1 -> 0.15
    confidence, hit = np.array([0.12, 0.18, 0.82, 0.88]), np.array([0.0, 1.0, 1.0, 1.0])
    assert expected_calibration_error(confidence, hit) == pytest.approx(0.5 * 0.35 + 0.5 * 0.15)
    bins = ReliabilityBins.from_samples(confidence, hit)
    assert bins.counts.tolist() == [0, 2, 0, 0, 0, 0, 0, 0, 2, 0]
    assert bins.confidence[[1, 8]] == pytest.approx([0.15, 0.85]) and bins.accuracy[[1, 8]] == pytest.approx([0.5, 1])
    assert np.isnan(bins.accuracy[0]) and bins.edges[[0, -1]].tolist() == [0.0, 1.0]


def test_probability_one_falls_in_the_last_bin_and_zero_in_the_first():
    bins = ReliabilityBins.from_samples(np.array([1.0, 0.0]), np.array([1.0, 0.0]))
    assert bins.counts[-1] == 1 and bins.counts[0] == 1
    assert bins.expected_calibration_error() == 0.0


def test_top_mode_hit_is_the_top1_miss_test():
    gt = np.zeros((1, 3, 2))
    xy = np.zeros((2, 2, 3, 2))
    xy[0, 0, 1] = [0.0, 1.99]  # top mode (probability 0.7) within 2 m at every step: a hit
    xy[1, 0, 2] = [2.0, 0.0]  # 2 m off at the last step: a miss, though the second mode is exact
    batch = RankedBatch(xy, np.array([[0.7, 0.3], [0.6, 0.4]]), np.ones((2, 2), dtype=bool))
    assert top_mode_hit(batch, np.repeat(gt, 2, axis=0)).tolist() == [1.0, 0.0]


def test_table_has_ece_for_methods_with_probabilities_only(tmp_path):
    # 4 samples, 2 modes each: the top mode (probability 0.8) is exact on 2 of them, 5 m off on the others
    samples, two_modes, one_mode = [], [], []
    for i in range(4):
        gt = np.column_stack([2.0 * T, np.zeros(STEPS)])
        samples.append(make_sample(gt, name=f"s{i}"))
        top = gt if i < 2 else gt + [0.0, 5.0]
        two_modes.append(AgentPrediction("target", np.stack([top, gt + [0.0, 1.0]]), np.array([0.8, 0.2]), DT))
        one_mode.append(AgentPrediction("target", gt[None], np.ones(1), DT))
    data = EvalData(samples, {"road": straight_road(width=20.0)}, predictions={"two": two_modes, "one": one_mode})
    rows, scores, _ = evaluate(data, [], PredictionEvalConfig(methods=[], plots=0), out_dir=tmp_path)
    by = {(r["method"], r["subset"]): r for r in rows}
    assert by[("two", "all")]["ECE"] == pytest.approx(abs(0.5 - 0.8))
    assert np.isnan(by[("one", "all")]["ECE"]) and scores[1].confidence is None
    assert "| ECE |" in (tmp_path / "metrics.md").read_text()
    assert "ECE" in (tmp_path / "metrics.csv").read_text().splitlines()[0]
