"""``train.device``: 'auto' trains on CUDA when present and otherwise gives exactly the CPU run; a CUDA request on
a machine without CUDA, or a name torch does not know, is a one-line user error."""

from __future__ import annotations

import pytest
import torch
from trtp_synthetic import synthetic_samples

from riskplan.data.windows import SampleConfig
from riskplan.errors import UserError
from riskplan.prediction.trtp.checkpoint import load_checkpoint
from riskplan.prediction.trtp.model import TRTPConfig
from riskplan.prediction.trtp.train import TrainConfig, TRTPTrainFile, resolve_device, train_trtp

SMALL = TRTPConfig(embed=8, hidden=16, heads=2, decoder_hidden=32, path_embed=8, path_hidden=8)


def _train(tmp_path, device: str):
    cfg = TRTPTrainFile(model=SMALL, train=TrainConfig(epochs=1, batch_size=32, device=device))
    samples = synthetic_samples(64, seed=3)
    result = train_trtp(samples[:48], samples[48:], cfg, tmp_path / device, 1, SampleConfig().model_dump(), {})
    return load_checkpoint(result.best_path).model.state_dict()


def test_auto_device_matches_the_cpu_run_without_cuda(tmp_path):
    if torch.cuda.is_available():
        pytest.skip("CUDA present: 'auto' trains on the GPU, whose floating point differs from the CPU's")
    cpu, auto = _train(tmp_path, "cpu"), _train(tmp_path, "auto")
    assert cpu.keys() == auto.keys()
    for name in cpu:
        assert torch.equal(cpu[name], auto[name]), name


@pytest.mark.parametrize("name", ["cuda", "tpu:7"])
def test_unusable_device_is_a_user_error(name):
    if name == "cuda" and torch.cuda.is_available():
        pytest.skip("CUDA present")
    with pytest.raises(UserError, match="train.device"):
        resolve_device(name)
