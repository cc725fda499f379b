"""Speed of TRTP path generation per agent on a SUMO grid network (netgenerate), after the per-map piece cache.

Run: ``.venv/bin/python benchmarks/trtp_paths_speed.py [--grid 5] [--lanes 2] [--agents 300] [--lane-changes 1]``;
prints the one-off piece-building time, then median / p95 per agent of ``generate_paths`` and of the full
``sample_from_scene`` (paths + history + neighbours), and the machine.
"""

from __future__ import annotations

import argparse
import platform
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from riskplan.data.windows import SampleConfig
from riskplan.prediction.trtp.scene_samples import sample_from_scene, samples_from_scene
from riskplan.maps.sumo_adapter import load_sumo_net
from riskplan.prediction.base import AgentTrack, Scene
from riskplan.maps.lane_paths import PathConfig, generate_paths
from riskplan.maps.lane_pieces import lane_pieces


def build_grid(folder: Path, number: int, lanes: int) -> Path:
    """A ``number`` x ``number`` grid of 100 m blocks with ``lanes`` lanes per direction."""
    net = folder / "grid.net.xml"
    exe = Path(sys.executable).parent / "netgenerate"
    subprocess.run([str(exe), "--grid", "--grid.number", str(number), "--grid.length", "100",
                    "--default.lanenumber", str(lanes), "-o", str(net)], check=True, capture_output=True)
    return net


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--grid", type=int, default=5)
    ap.add_argument("--lanes", type=int, default=2)
    ap.add_argument("--agents", type=int, default=300)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--lane-changes", type=int, default=0, help="PathConfig.lane_changes")
    args = ap.parse_args()
    rng = np.random.default_rng(args.seed)
    with tempfile.TemporaryDirectory() as tmp:
        g = load_sumo_net(build_grid(Path(tmp), args.grid, args.lanes))
    cfg = PathConfig(lane_changes=args.lane_changes)
    t = time.perf_counter()
    pieces = lane_pieces(g, cfg.piece_length, cfg.piece_points)
    build_s = time.perf_counter() - t
    lanes = [lane for lane in g.lanes.values() if lane.length > 5.0]
    agents = []
    for _ in range(args.agents):
        lane = lanes[rng.integers(len(lanes))]
        pose = lane.pose_at(rng.uniform(0, lane.length))
        pose[:2] += rng.normal(scale=0.3, size=2)
        agents.append((pose, float(rng.uniform(0.0, 14.0))))
    times, counts = [], []
    for pose, v in agents:  # per agent the median of 5 calls: the shared machine's hiccups are not the code's
        reps = []
        for _ in range(5):
            t = time.perf_counter()
            paths = generate_paths(g, pose, v, cfg)
            reps.append(time.perf_counter() - t)
        times.append(float(np.median(reps)))
        counts.append(len(paths))
    # Full online sample for one agent among 10 vehicles (paths + resampled histories + neighbours).
    hist_t = np.arange(0.0, 2.01, 0.05)
    tracks = {}
    for i, (pose, v) in enumerate(agents[:10]):
        st = np.zeros((len(hist_t), 6))
        back = v * (hist_t - hist_t[-1])
        st[:, 0] = pose[0] + back * np.cos(pose[2])
        st[:, 1] = pose[1] + back * np.sin(pose[2])
        st[:, 2], st[:, 3] = pose[2], v
        tracks[str(i)] = AgentTrack(str(i), hist_t, st)
    scene = Scene(t=2.0, agents=tracks, lane_graph=g)
    scfg = SampleConfig(paths=cfg)
    scene_times = []
    for _ in range(20):
        for aid in tracks:
            t = time.perf_counter()
            sample_from_scene(scene, aid, scfg, map_id="grid")
            scene_times.append(time.perf_counter() - t)
    all_times = []
    for _ in range(20):
        t = time.perf_counter()
        samples_from_scene(scene, scfg, list(tracks), map_id="grid")
        all_times.append(time.perf_counter() - t)
    ms = 1e3 * np.asarray(times)
    sms = 1e3 * np.asarray(scene_times)
    cpu = platform.processor() or platform.machine()
    print(f"machine: {platform.platform()} / {cpu} / python {platform.python_version()}")
    print(f"map: {args.grid}x{args.grid} grid, {args.lanes} lanes/dir: {len(g)} lanes -> {len(pieces)} pieces "
          f"({cfg.piece_length} m), built in {1e3 * build_s:.1f} ms (once per map); lane_changes {cfg.lane_changes}")
    print(f"generate_paths, {len(ms)} agents x median of 5 calls (v ~ U[0, 14] m/s): median {np.median(ms):.3f} ms, "
          f"p95 {np.percentile(ms, 95):.3f} ms, max {ms.max():.3f} ms; paths per agent median {np.median(counts):.0f}, "
          f"max {max(counts)}, none for {sum(c == 0 for c in counts)}")
    print(f"sample_from_scene, one of 10 vehicles: median {np.median(sms):.3f} ms, p95 {np.percentile(sms, 95):.3f} ms")
    ams = 1e3 * np.asarray(all_times)
    print(f"samples_from_scene, all 10 vehicles: median {np.median(ams):.3f} ms, p95 {np.percentile(ams, 95):.3f} ms")


if __name__ == "__main__":
    main()
