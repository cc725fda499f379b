"""Per-sample costs of the nuScenes pipeline, the numbers behind the README's full-dataset estimates.

Run: ``.venv/bin/python benchmarks/nuscenes_sample_cost.py [--dataroot D --version V --split S]
[--scenarionet ../shared/data/scenarionet/nuscenes-mini-train]``. Without ``--dataroot`` it writes the test
fixture (tests/nuscenes/fixture.py: a 5-lane map, 4 vehicles per scene). Prints median / p95 of: the devkit
part of one token (history, neighbours, future through PredictHelper), one whole sample (with TRTP paths), one
TRTP training step (batch of 64, forward + backward) and inference per sample; with ``--scenarionet`` also
``build_sample`` per sample on real nuScenes lanes (mini scenes via the ScenarioNet source); and the machine.
"""

from __future__ import annotations

import argparse
import platform
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import torch

from riskplan.data.nuscenes_source import (
    NuScenesReader,
    future_poses,
    neighbour_histories,
    past_states,
    scene_tokens,
)
from riskplan.data.windows import SampleConfig, samples_from_recording


def _stats(name: str, seconds: list[float], unit: float = 1e3, label: str = "ms") -> None:
    a = np.asarray(seconds) * unit
    print(f"{name:<48} median {np.median(a):8.2f} {label}   p95 {np.percentile(a, 95):8.2f} {label}   n={len(a)}")


def _timed(fn) -> float:
    t = time.perf_counter()
    fn()
    return time.perf_counter() - t


def token_costs(reader: NuScenesReader, pairs: list[tuple[str, str]], cfg: SampleConfig) -> list:
    """Devkit-only and whole-sample times per token; returns the samples."""
    helper = reader.helper
    steps, f_steps = cfg.history_steps, cfg.future_steps
    devkit, whole, samples = [], [], []
    for instance, sample in pairs:
        devkit.append(_timed(lambda: (
            past_states(helper, instance, sample, steps, steps * cfg.dt),
            neighbour_histories(helper, instance, sample, steps, steps * cfg.dt, cfg.neighbour_radius),
            future_poses(helper, instance, sample, f_steps, f_steps * cfg.dt),
        )))
        t = time.perf_counter()
        built = reader.sample(instance, sample, cfg, keep_pathless=True)
        whole.append(time.perf_counter() - t)
        samples.append(built)
    _stats("devkit part of one token (hist+neighbours+future)", devkit)
    _stats("whole sample (devkit + TRTP paths)", whole)
    return [s for s in samples if s is not None]


def model_costs(samples: list, batch_size: int = 64, reps: int = 10) -> None:
    """TRTP training step and inference on batches of ``batch_size`` samples (repeated fixture samples)."""
    from riskplan.prediction.trtp.batching import collate
    from riskplan.prediction.trtp.loss import LossConfig, trtp_loss
    from riskplan.prediction.trtp.model import TRTP, TRTPConfig

    torch.manual_seed(0)
    model = TRTP(TRTPConfig())
    opt = torch.optim.Adam(model.parameters(), lr=1e-3)
    batch_samples = [samples[i % len(samples)] for i in range(batch_size)]
    steps, infer = [], []
    for _ in range(reps):
        def step():
            batch = collate(batch_samples)
            loss = trtp_loss(model(batch), batch, LossConfig()).total
            opt.zero_grad()
            loss.backward()
            opt.step()
        steps.append(_timed(step))
        with torch.no_grad():
            infer.append(_timed(lambda: model(collate(batch_samples))) / batch_size)
    _stats(f"TRTP train step (batch {batch_size}, collate+fwd+bwd)", steps)
    _stats("TRTP inference per sample", infer)
    print(f"  mean candidate paths per sample: {np.mean([s.num_paths for s in samples]):.1f}")


def scenarionet_costs(folder: Path, cfg: SampleConfig) -> None:
    """``build_sample`` per sample on the real nuScenes lanes of ScenarioNet mini scenes."""
    from riskplan.data.scenarionet import load_recording, scenario_files

    per_sample, paths = [], []
    for path in scenario_files(folder):
        rec = load_recording(path)
        t = time.perf_counter()
        built = list(samples_from_recording(rec, cfg))
        if built:
            per_sample.append((time.perf_counter() - t) / len(built))
            paths += [s.num_paths for s in built]
    if per_sample:
        _stats("real lanes: build_sample per sample (per scene)", per_sample)
        print(f"  mean candidate paths per sample on real lanes: {np.mean(paths):.1f}")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--dataroot", type=Path)
    ap.add_argument("--version", default="v1.0-trainval")
    ap.add_argument("--split", default="val")
    ap.add_argument("--scenarionet", type=Path)
    args = ap.parse_args()
    torch.set_num_threads(1)
    cfg = SampleConfig()
    with tempfile.TemporaryDirectory() as tmp:
        root = args.dataroot
        if root is None:
            sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests" / "nuscenes"))
            from fixture import build_dataroot

            root = build_dataroot(Path(tmp), args.version).path
        reader = NuScenesReader(root, args.version)
        print(f"table loading (NuScenes + PredictHelper): {_timed(lambda: reader.helper):.2f} s")
        pairs = [p for scene in scene_tokens(root, args.split).values() for p in scene]
        map_name = reader.helper.get_map_name_from_sample_token(pairs[0][1])
        print(f"lane graph of {map_name}: {_timed(lambda: reader.lane_graph(map_name)):.2f} s "
              f"({len(reader.lane_graph(map_name))} lanes)")
        samples = token_costs(reader, pairs, cfg)
    model_costs(samples)
    if args.scenarionet is not None:
        scenarionet_costs(args.scenarionet, cfg)
    print(f"machine: {platform.platform()}, {platform.processor() or platform.machine()}, "
          f"python {platform.python_version()}, torch {torch.__version__}, threads {torch.get_num_threads()}")


if __name__ == "__main__":
    main()
