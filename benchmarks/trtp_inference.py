"""TRTP inference time per scene: ``TRTPPredictor.predict`` for 10 vehicles in SUMO traffic on a netgenerate grid.

A libsumo run on a 4x4 two-lane grid gives real traffic; the scene is the instant with the most vehicles that have
2 s of history, keeping the ego and the 10 vehicles closest to it. Each timed call builds the 10 samples (candidate
paths, neighbours), runs the traced network once and maps the modes to the world (one torch thread). The first call
(the map's lane pieces and search trees built and cached) is reported separately; sample building and the forward
are also timed on their own, and the eager (untraced) forward beside them as the baseline. Candidate paths come from
search trees cached per start piece (``reach.ReachTrees``); in closed loop a vehicle reaches a new piece every few
calls, so sample building is also timed with that cache emptied before each call (every tree built anew: the worst
case). Prints the machine, median and p95.

    OMP_NUM_THREADS=1 .venv/bin/python benchmarks/trtp_inference.py [--checkpoint PATH] [--calls 200]
"""

from __future__ import annotations

import argparse
import os
import platform
import tempfile
import time
from pathlib import Path

import numpy as np
import torch

from riskplan.data.recording import Recording
from riskplan.data.sumo_traffic import NetworkSpec, SumoTrafficConfig, build_network, simulate_network
from riskplan.data.windows import SampleConfig
from riskplan.prediction.trtp.scene_samples import samples_from_scene
from riskplan.prediction.base import AgentTrack, Scene
from riskplan.maps import reach
from riskplan.prediction.trtp.inference import predict_samples
from riskplan.prediction.trtp.predictor import TRTPPredictor

SHIPPED = Path(__file__).resolve().parent.parent / "riskplan" / "checkpoints" / "trtp_sumo.pt"
NUM_AGENTS = 10
HISTORY_S = 2.0


def traffic_recording(work: Path) -> Recording:
    """One 40 s recording of seeded SUMO traffic on a 4x4 grid with two lanes per direction."""
    spec = NetworkSpec(name="bench-grid4", kind="grid", size=4, length=120.0, lanes=2, junction_type="priority")
    cfg = SumoTrafficConfig(warmup_s=60.0, slice_s=40.0, slices=1, depart_rate_per_km=0.2)
    return simulate_network(build_network(spec, work), cfg, seed=0, scene_prefix="bench", map_id=spec.name)[0]


def busiest_scene(rec: Recording, num_agents: int) -> Scene:
    """The instant with the most fully observed tracks over the last ``HISTORY_S``; ego + its ``num_agents``
    closest vehicles."""
    h = int(round(HISTORY_S / rec.dt))
    T = rec.num_steps
    valid = np.zeros((len(rec.tracks), T), bool)
    for i, tr in enumerate(rec.tracks.values()):
        valid[i, : len(tr.valid)] = tr.valid
    windows = np.stack([valid[:, t - h : t + 1].all(1) for t in range(h, T)], axis=1)
    now = h + int(np.argmax(windows.sum(0)))
    ids = [aid for aid, ok in zip(rec.tracks, windows[:, now - h]) if ok]
    if len(ids) < num_agents + 1:
        raise SystemExit(f"only {len(ids)} vehicles observed at the busiest instant; raise depart_rate_per_km")
    ego = ids[0]
    pos = {aid: rec.tracks[aid].states[now, :2] for aid in ids}
    others = sorted(ids[1:], key=lambda a: float(np.hypot(*(pos[a] - pos[ego]))))[:num_agents]
    times = rec.dt * np.arange(now - h, now + 1)
    agents = {a: AgentTrack(a, times, rec.tracks[a].states[now - h : now + 1]) for a in [ego, *others]}
    return Scene(t=float(times[-1]), agents=agents, lane_graph=rec.lane_graph, ego_id=ego)


def _stats(ms: list[float]) -> str:
    return f"median {np.median(ms):.2f} ms, p95 {np.percentile(ms, 95):.2f} ms"


def _timed(fn) -> tuple[float, float]:
    """Wall-clock and process CPU milliseconds of ``fn()`` (CPU time is the fairer number on a shared machine)."""
    w, c = time.perf_counter(), time.process_time()
    fn()
    return 1e3 * (time.perf_counter() - w), 1e3 * (time.process_time() - c)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--checkpoint", type=Path, default=SHIPPED, help="TRTP checkpoint (default: the shipped one)")
    parser.add_argument("--calls", type=int, default=200, help="timed predict() calls")
    args = parser.parse_args()
    torch.set_num_threads(1)
    predictor = TRTPPredictor.from_checkpoint(args.checkpoint)
    with tempfile.TemporaryDirectory() as tmp:
        scene = busiest_scene(traffic_recording(Path(tmp)), NUM_AGENTS)

    started = time.perf_counter()
    preds = predictor.predict(scene)
    first = 1e3 * (time.perf_counter() - started)
    cfg: SampleConfig = predictor.sample_config
    samples: list = []

    def build() -> None:  # what predict() does: all agents' samples in one pass
        samples[:] = samples_from_scene(scene, cfg, list(scene.others()), map_id=scene.lane_graph.name).values()

    def build_cold() -> None:
        reach.clear_cache()
        build()

    timings = {"predict": [], "build": [], "build_cold": [], "net": [], "eager": []}
    for _ in range(args.calls):  # interleaved, so machine load affects all alike
        timings["predict"].append(_timed(lambda: predictor.predict(scene)))
        timings["build"].append(_timed(build))
        timings["build_cold"].append(_timed(build_cold))
        with_paths = [s for s in samples if s.num_paths]
        timings["net"].append(_timed(lambda: predict_samples(predictor.network, with_paths)))
        timings["eager"].append(_timed(lambda: predict_samples(predictor.model, with_paths)))
    wall = {k: [w for w, _ in v] for k, v in timings.items()}
    cpu = {k: [c for _, c in v] for k, v in timings.items()}
    modes = [p.num_modes for p in preds.values()]
    print(f"machine: {platform.platform()}, {platform.processor() or platform.machine()}, {os.cpu_count()} CPUs, "
          f"torch {torch.__version__} with {torch.get_num_threads()} thread")
    print(f"checkpoint: {args.checkpoint}")
    print(f"scene: {len(preds)} predicted vehicles on {scene.lane_graph.name} ({len(scene.lane_graph)} lanes), "
          f"modes per vehicle {min(modes)}-{max(modes)} (mean {np.mean(modes):.1f}, {sum(modes)} in all; lane pieces "
          f"{cfg.paths.piece_length:g} m)")
    print(f"first call (builds the map's lane pieces and the agents' search trees): {first:.1f} ms")
    for name, ms in (("wall-clock", wall), ("CPU time", cpu)):
        print(f"{name}: predict() over {args.calls} calls: {_stats(ms['predict'])}")
        print(f"  of which sample building: {_stats(ms['build'])}; network forward (traced): {_stats(ms['net'])}")
        print(f"  sample building with no cached search tree (every start piece new): {_stats(ms['build_cold'])}")
        print(f"  baseline, the same forward untraced (eager PyTorch): {_stats(ms['eager'])}; "
              f"traced / eager medians {np.median(ms['net']) / np.median(ms['eager']):.2f}")


if __name__ == "__main__":
    main()
