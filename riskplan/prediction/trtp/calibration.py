"""Temperature scaling of TRTP's mode probabilities: ``p_T = softmax(log p / T)`` over a sample's modes.

The network's mode log-probabilities are logits (their softmax gives the probabilities back), so dividing them by
one temperature ``T > 0`` sharpens (T < 1) or flattens (T > 1) every sample's distribution while keeping the modes'
order. ``T`` is fitted on held-out samples by minimising the mean negative log-likelihood of the target mode, the
one the training loss names (``loss.trtp_loss``): among the ground-truth path's modes, the one with the smallest mean
x/y L2 error over the valid future steps. Samples without a ground-truth path or a valid future step are skipped,
as in the loss.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from scipy.optimize import minimize_scalar
from scipy.special import log_softmax

from riskplan.data.sample import Sample
from riskplan.prediction.trtp.inference import Network, predict_samples

# The smallest positive float32: a probability the network's float32 exp rounded to 0 is read as this.
_FLOAT32_TINY = float(np.finfo(np.float32).smallest_subnormal)
# Search range of log T: T from 1/50 to 50.
_LOG_T_BOUNDS = (-np.log(50.0), np.log(50.0))


def mode_logits(probabilities: np.ndarray) -> np.ndarray:
    """The log of the network's mode probabilities ``[..., K]``, a 0 (float32 underflow) read as the smallest
    float32."""
    return np.log(np.maximum(probabilities, _FLOAT32_TINY))


def tempered_probabilities(probabilities: np.ndarray, temperature: float) -> np.ndarray:
    """``softmax(mode_logits(probabilities) / temperature)`` over the last axis ``[..., K]``."""
    return np.exp(log_softmax(mode_logits(probabilities) / temperature, axis=-1))


def target_mode(sample: Sample, trajectories: np.ndarray) -> int | None:
    """Index (path-major) of the training loss's target mode among ``trajectories [K, T, >=2]`` (the sample's
    frame, ``K = num_paths * S``): the ground-truth path's mode with the smallest mean L2 error over the valid
    future steps. None when the sample has no ground-truth path or no valid future step."""
    valid = np.asarray(sample.future_valid, dtype=bool)
    if sample.gt_path < 0 or not valid.any():
        return None
    per_path = len(trajectories) // sample.num_paths
    first = sample.gt_path * per_path
    modes = trajectories[first : first + per_path, :, :2]
    err = np.linalg.norm(modes - sample.future[None, :, :2], axis=-1)  # [S, T]
    return first + int(np.argmin(err[:, valid].mean(axis=1)))


@dataclass
class CalibrationSet:
    """Per used sample: the mode log-probabilities ``log_probs [N, K]`` (-inf past a sample's own modes) and the
    target mode's index ``targets [N]``."""

    log_probs: np.ndarray
    targets: np.ndarray

    @classmethod
    def from_predictions(cls, samples: Sequence[Sample], predictions: Sequence[tuple[np.ndarray, np.ndarray]]
                         ) -> CalibrationSet:
        """From ``inference.predict_samples``'s (trajectories, probabilities) of each sample; samples without a
        target mode are left out."""
        rows, targets = [], []
        for sample, (traj, probs) in zip(samples, predictions):
            target = target_mode(sample, traj)
            if target is not None:
                rows.append(mode_logits(probs))
                targets.append(target)
        log_probs = np.full((len(rows), max((len(r) for r in rows), default=0)), -np.inf)
        for i, row in enumerate(rows):
            log_probs[i, : len(row)] = row
        return cls(log_probs, np.asarray(targets, dtype=int))

    def nll(self, temperature: float) -> float:
        """Mean negative log-likelihood of the target modes under ``softmax(log p / temperature)``."""
        log_p = log_softmax(self.log_probs / temperature, axis=1)
        return float(-log_p[np.arange(len(self.targets)), self.targets].mean())


def fit_temperature(data: CalibrationSet) -> float:
    """The temperature minimising ``data.nll`` (bounded search over log T); ValueError without samples."""
    if len(data.targets) == 0:
        raise ValueError("no sample with a target mode to fit the temperature on")
    result = minimize_scalar(lambda log_t: data.nll(float(np.exp(log_t))), bounds=_LOG_T_BOUNDS, method="bounded",
                             options={"xatol": 1e-6})
    return float(np.exp(result.x))


def calibration_set(network: Network, samples: Sequence[Sample], batch_size: int = 256) -> CalibrationSet:
    """The network's mode log-probabilities and target modes on ``samples`` (those with candidate paths)."""
    with_paths = [s for s in samples if s.num_paths > 0]
    return CalibrationSet.from_predictions(with_paths, predict_samples(network, with_paths, batch_size))
