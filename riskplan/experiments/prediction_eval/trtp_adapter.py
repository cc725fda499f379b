"""TRTP as a Sample predictor for the evaluation: a checkpoint's model on batches of cached Samples
(``riskplan.prediction.trtp.inference.predict_samples``), one mode per candidate path; a target without candidate
paths gets the constant-velocity mode, as ``TRTPPredictor`` does in the closed loop, so every sample is scored."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np

from riskplan.data.sample import Sample
from riskplan.experiments.prediction_eval.baselines import ConstantVelocityBaseline
from riskplan.experiments.prediction_eval.metrics import ModeSet
from riskplan.prediction.trtp.checkpoint import load_checkpoint
from riskplan.prediction.trtp.inference import TracedTRTP, predict_samples
from riskplan.prediction.trtp.mode_merging import merge_near_duplicates
from riskplan.prediction.trtp.model import TRTP
from riskplan.prediction.trtp.path_projection import TRTPDecodeConfig, snap_modes


class TRTPSamplePredictor:
    """Runs a ``TRTP`` network on Samples (target frame in, target frame out)."""

    name = "TRTP"
    oracle = False

    def __init__(self, model: TRTP, dt: float = 0.5, decode: TRTPDecodeConfig | None = None):
        self.model = model.eval()
        self.decode = decode or TRTPDecodeConfig()
        self.dt = dt
        self.network = TracedTRTP(self.model)
        self._cv = ConstantVelocityBaseline(dt)

    @classmethod
    def from_checkpoint(
        cls, path: Path, dt: float = 0.5, decode: TRTPDecodeConfig | None = None
    ) -> "TRTPSamplePredictor":
        """Load the model of a TRTP checkpoint (a missing or incompatible file is a UserError)."""
        return cls(load_checkpoint(path).model, dt, decode)

    def predict(self, samples: Sequence[Sample]) -> list[ModeSet]:
        with_paths = [s for s in samples if s.num_paths > 0]
        results = iter(predict_samples(self.network, with_paths))
        out = []
        for s in samples:
            if s.num_paths > 0:
                traj, probs = next(results)
                paths = np.repeat(s.paths, len(traj) // s.num_paths, axis=0)  # the path of each mode
                traj = snap_modes(traj, paths, self.decode, self.dt)
                probs = probs / probs.sum()
                if self.decode.merge_radius_m is not None:
                    traj, probs = merge_near_duplicates(traj, probs, self.decode.merge_radius_m)
                out.append(ModeSet(traj, probs))
            else:
                out.extend(self._cv.predict([s]))
        return out
