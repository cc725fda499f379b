"""TRTP for prediction only: the network traced with TorchScript, and batched prediction over samples.

Tracing records the forward pass once as a graph of tensor operations, so later calls skip the Python overhead of
the modules (the same arithmetic: outputs equal the eager model's to float rounding). Batch size, neighbour and
path counts stay dynamic in the trace; the path length does not (it fixes which poses the path encoder reads), so
there is one trace per path length.
"""

from __future__ import annotations

import warnings
from collections.abc import Callable

import numpy as np
import torch
from torch import nn

from riskplan.data.sample import Sample
from riskplan.prediction.trtp.batching import Batch, collate
from riskplan.prediction.trtp.model import TRTP, TRTPOutput


class _TensorForward(nn.Module):
    """``TRTP.forward_tensors`` as a module's forward: what ``torch.jit.trace`` records."""

    def __init__(self, model: TRTP):
        super().__init__()
        self.model = model

    def forward(self, *inputs: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        return self.model.forward_tensors(*inputs)


class TracedTRTP:
    """Calls an eval-mode TRTP through TorchScript traces (one per path length), built on first use. The traces
    hold the model's current weights: build a new ``TracedTRTP`` after changing them."""

    def __init__(self, model: TRTP):
        self.model = model.eval()
        self._traces: dict[int, torch.jit.ScriptModule] = {}

    def _trace(self, batch: Batch) -> torch.jit.ScriptModule:
        length = int(batch.paths.shape[2])
        if length not in self._traces:
            with warnings.catch_warnings(), torch.no_grad():
                # The tracer warns of the constants it fixes: the read pose indices, i.e. the path length. torch
                # 2.13 also marks jit tracing deprecated; torch.export cannot yet export a GRU over the data-dependent
                # number of real paths, and torch.compile was measured no faster here (the GRU loops dominate).
                warnings.simplefilter("ignore", torch.jit.TracerWarning)
                warnings.simplefilter("ignore", DeprecationWarning)
                self._traces[length] = torch.jit.trace(
                    _TensorForward(self.model), batch.model_inputs(), check_trace=False
                )
        return self._traces[length]

    def __call__(self, batch: Batch) -> TRTPOutput:
        return TRTPOutput(*self._trace(batch)(*batch.model_inputs()))


Network = Callable[[Batch], TRTPOutput]


@torch.inference_mode()
def predict_samples(network: Network, samples: list[Sample], batch_size: int = 256) -> list[tuple[np.ndarray, np.ndarray]]:
    """Per sample with at least one path: trajectories ``[K, T, 3]`` in the sample's (target) frame and
    probabilities ``[K]`` (K = its number of paths times the model's modes per path, path-major), in batches of
    ``batch_size``. ``network``: a ``TRTP`` or a ``TracedTRTP``. Samples without paths must be handled by the
    caller."""
    results = []
    for start in range(0, len(samples), batch_size):
        chunk = samples[start : start + batch_size]
        batch = collate(chunk)
        out = network(batch)
        per_path = out.modes_per_path(batch.path_mask.shape[1])
        traj, probs = out.trajectories.numpy(), out.probabilities.numpy()
        results += [(traj[i, : s.num_paths * per_path].astype(float), probs[i, : s.num_paths * per_path].astype(float))
                    for i, s in enumerate(chunk)]  # fmt: skip
    return results
