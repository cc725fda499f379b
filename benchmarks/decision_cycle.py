"""One decision cycle of the risk-aware planner: TRTP predicts 10 vehicles, the risk parameters are built from the
predictions and the MPCC plans (N = 80), per backend (``--backend ipopt acados``).

SUMO traffic on a 4x4 two-lane grid (as in benchmarks/trtp_inference.py); the ego is a vehicle of the recording at
the busiest instant, and the cycle is replayed on ``--steps`` consecutive instants (0.1 s apart): each instant's
scene holds the ego and its 10 closest vehicles with 2 s of history, the ego state is the recorded one, and the
reference is the ego's recorded path from there on (extended straight ahead). Each backend's planner replays the
same scenes in the same process; the first cycle (map pieces, search trees, cold solve) is excluded. Prints the
machine and the median / p95 / p99 of the cycle and of its parts (predict, plan, which includes the risk
parameters), as wall and process CPU time. Then the same scenes again with the parts timed (``breakdown.PartTimers``,
process CPU time): TRTP's sample building (history resampling, neighbours, candidate paths: lane pieces, start
pieces, reach trees and regions, resampling, frames; sample assembly), its batching and traced forward and the
mapping back; the plan's risk parameters, the acados solver call, acados's own ``time_tot`` (wall, as acados
reports it, on the steps acados answers), IPOPT's solve (the backend, or acados's fallback) and the Python around
them. ``--cprofile N`` also prints the N functions with the most own time in a profiled pass; ``--json PATH``
appends the results for ``benchmarks/summary.py``.

    OMP_NUM_THREADS=1 .venv/bin/python benchmarks/decision_cycle.py [--steps 100] [--backend ipopt acados]
        [--cprofile 25] [--json build/bench.jsonl]
"""

from __future__ import annotations

import argparse
import cProfile
import pstats
import tempfile
import time
from collections import Counter
from pathlib import Path

import numpy as np
import torch
from breakdown import PartTimers, print_table, quantiles, write_result
from mpcc_solve_time import TIMED_CONFIG, context, machine
from trtp_inference import HISTORY_S, NUM_AGENTS, SHIPPED, traffic_recording

import riskplan.maps.lane_paths as lane_paths
import riskplan.planning.mpcc.planner as planner_module
import riskplan.prediction.trtp.inference as inference
import riskplan.prediction.trtp.predictor as predictor_module
import riskplan.prediction.trtp.scene_samples as scene_samples
from riskplan.data.recording import Recording
from riskplan.maps.reference_path import ReferencePath
from riskplan.planning.mpcc.acados import AcadosMPCC
from riskplan.planning.mpcc.config import SolverOptions
from riskplan.planning.mpcc.ipopt import IpoptMPCC
from riskplan.planning.mpcc.planner import MPCCPlanner
from riskplan.prediction.base import AgentTrack, Scene
from riskplan.prediction.trtp.inference import TracedTRTP
from riskplan.prediction.trtp.predictor import TRTPPredictor

# The timed parts: name -> (module or class, attribute), as the callers look them up.
PARTS = {
    "samples": (scene_samples, "samples_from_scene"),
    "history resampling": (scene_samples, "_grid_states"),
    "candidate paths": (scene_samples, "generate_paths_many"),
    "lane pieces (cached per map)": (lane_paths, "lane_pieces"),
    "start pieces": (lane_paths, "start_pieces_many"),
    "reach trees and regions": (lane_paths, "_regions"),
    "path resampling": (lane_paths, "_resample"),
    "paths to the agent frame": (lane_paths, "world_to_frame"),
    "neighbours": (scene_samples, "frame_neighbours"),
    "sample assembly": (scene_samples, "build_sample"),
    "network": (predictor_module, "predict_samples"),
    "batching": (inference, "collate"),
    "traced forward": (TracedTRTP, "__call__"),
    "risk parameters": (planner_module, "risk_parameters"),
    "acados solver call": (AcadosMPCC, "solve"),
    "IPOPT solve (backend or fallback)": (IpoptMPCC, "solve"),
}


def observed(rec: Recording, now: int, steps: int) -> list[str]:
    """Vehicles observed over the history window of instant ``now`` (``steps`` steps back)."""
    return [aid for aid, tr in rec.tracks.items() if len(tr.valid) > now and tr.valid[now - steps:now + 1].all()]


def busiest(rec: Recording, h: int, span: int) -> tuple[str, int]:
    """An (ego, instant) with the most observed vehicles, the ego observed for ``span`` more steps after it."""
    best = (0, "", 0)
    for now in range(h, rec.num_steps - span):
        ids = observed(rec, now, h)
        egos = [a for a in ids if len(rec.tracks[a].valid) > now + span and rec.tracks[a].valid[now:now + span].all()]
        if egos and len(ids) > best[0]:
            best = (len(ids), egos[0], now)
    if best[0] < NUM_AGENTS + 1:
        raise SystemExit(f"only {best[0]} vehicles observed at the busiest instant")
    return best[1], best[2]


def scene_at(rec: Recording, ego: str, now: int, h: int) -> Scene:
    """The ego and its ``NUM_AGENTS`` closest observed vehicles with ``h`` steps of history at instant ``now``."""
    ids = [a for a in observed(rec, now, h) if a != ego]
    here = rec.tracks[ego].states[now, :2]
    ids = sorted(ids, key=lambda a: float(np.hypot(*(rec.tracks[a].states[now, :2] - here))))[:NUM_AGENTS]
    times = rec.dt * np.arange(now - h, now + 1)
    agents = {a: AgentTrack(a, times, rec.tracks[a].states[now - h:now + 1]) for a in [ego, *ids]}
    return Scene(t=float(times[-1]), agents=agents, lane_graph=rec.lane_graph, ego_id=ego)


def ego_reference(rec: Recording, ego: str, now: int) -> ReferencePath:
    """The ego's recorded path from 5 m behind ``now`` on (points 0.5 m apart at least), then 150 m straight."""
    track = rec.tracks[ego]
    xy = track.states[now:len(track.valid)][track.valid[now:], :2]
    yaw = track.states[now, 2]
    heading = np.array([np.cos(yaw), np.sin(yaw)])
    points = [xy[0] - 5.0 * heading]
    for p in xy:
        if np.hypot(*(p - points[-1])) >= 0.5:
            points.append(p)
    end = points[-1] - points[-2]
    points.append(points[-1] + 150.0 * end / np.hypot(*end))
    return ReferencePath.from_polyline(np.array(points))


def ms(wall: float, cpu: float) -> tuple[float, float]:
    return 1e3 * (time.perf_counter() - wall), 1e3 * (time.process_time() - cpu)


def ego_state(scene: Scene) -> np.ndarray:
    x, y, yaw, v = scene.agents[scene.ego_id].current[:4]
    return np.array([x, y, yaw, 0.0, v])


def timed_cycles(predictor: TRTPPredictor, planner: MPCCPlanner, scenes: list[Scene], speed_limit: float):
    """Every scene's cycle timed (wall and CPU); the first one left out of the times."""
    times: dict[str, list[float]] = {k: [] for k in ("cycle wall", "cycle cpu", "predict cpu", "plan cpu")}
    statuses, answered = Counter(), Counter()
    for i, scene in enumerate(scenes):
        w, c = time.perf_counter(), time.process_time()
        predictions = predictor.predict(scene)
        predicted = ms(w, c)[1]
        p_w, p_c = time.perf_counter(), time.process_time()
        plan = planner.plan(ego_state(scene), predictions, speed_limit)
        planned = ms(p_w, p_c)[1]
        wall, cpu = ms(w, c)
        statuses[plan.status] += 1
        answered[plan.meta.get("backend", "?")] += 1
        if i > 0:
            for key, value in zip(times, (wall, cpu, predicted, planned)):
                times[key].append(value)
    return times, statuses, answered


def breakdown(predictor: TRTPPredictor, planner: MPCCPlanner, scenes: list[Scene], speed_limit: float) -> dict:
    """The cycles again (planner reset) with the parts timed; per part its per-cycle CPU ms (first cycle left out)."""
    planner.reset()
    timers = PartTimers()
    with timers.patched(PARTS):
        for scene in scenes:
            start = time.process_time()
            predictions = predictor.predict(scene)
            timers.add("predict", 1e3 * (time.process_time() - start))
            start = time.process_time()
            plan = planner.plan(ego_state(scene), predictions, speed_limit)
            timers.add("plan", 1e3 * (time.process_time() - start))
            timers.add("acados time_tot", 1e3 * plan.meta.get("acados_time_s", 0.0))
            timers.cycle()
    parts = {name: np.array(values[1:]) for name, values in timers.parts.items()}
    zero = np.zeros(len(scenes) - 1)
    get = lambda name: parts.get(name, zero)  # noqa: E731
    parts["mapping back"] = get("predict") - get("samples") - get("network")
    parts["forward: the rest (tensors to numpy)"] = get("network") - get("batching") - get("traced forward")
    parts["python around the solve"] = (get("plan") - get("risk parameters") - get("acados time_tot")
                                        - get("IPOPT solve (backend or fallback)"))
    parts["cycle"] = get("predict") + get("plan")
    return parts


BREAKDOWN_ROWS = (  # (indent, part) in print order; parts the backend does not have are left out
    (0, "cycle"), (1, "predict"), (2, "samples"), (3, "history resampling"), (3, "neighbours"),
    (3, "candidate paths"), (4, "lane pieces (cached per map)"), (4, "start pieces"), (4, "reach trees and regions"),
    (4, "path resampling"), (4, "paths to the agent frame"), (3, "sample assembly"), (2, "network"), (3, "batching"),
    (3, "traced forward"), (3, "forward: the rest (tensors to numpy)"), (2, "mapping back"), (1, "plan"),
    (2, "risk parameters"), (2, "acados solver call"), (2, "acados time_tot"), (2, "IPOPT solve (backend or fallback)"),
    (2, "python around the solve"),
)


def profile(predictor: TRTPPredictor, planner: MPCCPlanner, scenes: list[Scene], speed_limit: float, top: int) -> None:
    """The cycles once more under cProfile; the ``top`` functions by own time (ms per cycle)."""
    planner.reset()
    profiler = cProfile.Profile()
    for scene in scenes:
        profiler.enable()
        planner.plan(ego_state(scene), predictor.predict(scene), speed_limit)
        profiler.disable()
    stats = pstats.Stats(profiler).stats
    rows = sorted(stats.items(), key=lambda kv: -kv[1][2])[:top]
    print(f"cProfile, {top} functions by own time (ms per cycle, profiler overhead included): own / cumulative, calls")
    for (file, line, name), (_, calls, own, cumulative, _) in rows:
        where = f"{Path(file).parent.name}/{Path(file).name}:{line}" if line else file
        print(f"  {1e3 * own / len(scenes):7.3f} / {1e3 * cumulative / len(scenes):7.3f}  {calls / len(scenes):6.1f}"
              f"  {name} ({where})")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=100, help="consecutive instants (first one excluded)")
    parser.add_argument("--backend", nargs="+", choices=("ipopt", "acados"), default=["ipopt", "acados"])
    parser.add_argument("--speed-limit", type=float, default=13.9, help="m/s")
    parser.add_argument("--cprofile", type=int, default=0, metavar="N", help="print the N top functions (0: none)")
    parser.add_argument("--json", type=Path, help="append the results as JSON lines to this file")
    args = parser.parse_args()
    torch.set_num_threads(1)
    predictor = TRTPPredictor.from_checkpoint(SHIPPED)
    with tempfile.TemporaryDirectory() as tmp:
        rec = traffic_recording(Path(tmp))
    h = int(round(HISTORY_S / rec.dt))
    ego, start = busiest(rec, h, args.steps + 1)
    scenes = [scene_at(rec, ego, now, h) for now in range(start, start + args.steps + 1)]
    reference = ego_reference(rec, ego, start)
    print(machine() + f" | torch threads {torch.get_num_threads()}")
    speeds = [s.agents[ego].current[3] for s in scenes]
    print(f"scenes: {len(scenes)} instants {rec.dt:g} s apart, ego {ego} at {speeds[0]:.1f}..{max(speeds):.1f} m/s, "
          f"{len(scenes[0].agents) - 1} vehicles predicted, reference {reference.theta[-1]:.0f} m")
    for backend in args.backend:
        config = TIMED_CONFIG.model_copy(update={"solver": SolverOptions(backend=backend)})
        planner = MPCCPlanner(config, context(reference))
        times, statuses, answered = timed_cycles(predictor, planner, scenes, args.speed_limit)
        parts = " | ".join(f"{k} {'/'.join(f'{q:.1f}' for q in quantiles(v))}" for k, v in times.items())
        print(f"{backend:7s} p50/p95/p99 ms: {parts} | {dict(statuses)} {dict(answered)}")
        split = breakdown(predictor, planner, scenes, args.speed_limit)
        rows = [("  " * indent + name, split[name]) for indent, name in BREAKDOWN_ROWS
                if name in split and split[name].any()]
        print_table(rows, f"{backend}: where the cycle goes (CPU ms)")
        if args.cprofile:
            profile(predictor, planner, scenes, args.speed_limit, args.cprofile)
        write_result(args.json, "decision_cycle", backend=backend, machine=machine(), vehicles=NUM_AGENTS,
                     **{key.replace(" ", "_") + "_ms": quantiles(v) for key, v in times.items()},
                     parts_ms={name: quantiles(v) for name, v in split.items()})


if __name__ == "__main__":
    main()
