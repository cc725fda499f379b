"""One decision cycle of the risk-aware planner: TRTP predicts 10 vehicles, the risk parameters are built from the
predictions and the MPCC plans (N = 80), per backend (``--backend ipopt acados``).

SUMO traffic on a 4x4 two-lane grid (as in benchmarks/trtp_inference.py); the ego is a vehicle of the recording at
the busiest instant, and the cycle is replayed on ``--steps`` consecutive instants (0.1 s apart): each instant's
scene holds the ego and its 10 closest vehicles with 2 s of history, the ego state is the recorded one, and the
reference is the ego's recorded path from there on (extended straight ahead). Each backend's planner replays the
same scenes in the same process; the first cycle (map pieces, search trees, cold solve) is excluded. Prints the
machine and the median / p95 / p99 of the cycle and of its parts (predict, plan, which includes the risk
parameters), as wall and process CPU time.

    OMP_NUM_THREADS=1 .venv/bin/python benchmarks/decision_cycle.py [--steps 100] [--backend ipopt acados]
"""

from __future__ import annotations

import argparse
import tempfile
import time
from collections import Counter
from pathlib import Path

import numpy as np
import torch
from mpcc_solve_time import TIMED_CONFIG, context, machine
from trtp_inference import HISTORY_S, NUM_AGENTS, SHIPPED, traffic_recording

from riskplan.data.recording import Recording
from riskplan.maps.reference_path import ReferencePath
from riskplan.planning.mpcc.config import SolverOptions
from riskplan.planning.mpcc.planner import MPCCPlanner
from riskplan.prediction.base import AgentTrack, Scene
from riskplan.prediction.trtp.predictor import TRTPPredictor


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


def quantiles(values: list[float]) -> str:
    return "/".join(f"{np.percentile(values, q):.1f}" for q in (50, 95, 99))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=100, help="consecutive instants (first one excluded)")
    parser.add_argument("--backend", nargs="+", choices=("ipopt", "acados"), default=["ipopt", "acados"])
    parser.add_argument("--speed-limit", type=float, default=13.9, help="m/s")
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
        times: dict[str, list[float]] = {k: [] for k in ("cycle wall", "cycle cpu", "predict cpu", "plan cpu")}
        statuses, answered = Counter(), Counter()
        for i, scene in enumerate(scenes):
            w, c = time.perf_counter(), time.process_time()
            predictions = predictor.predict(scene)
            predicted = ms(w, c)[1]
            x, y, yaw, v = scene.agents[ego].current[:4]
            p_w, p_c = time.perf_counter(), time.process_time()
            plan = planner.plan(np.array([x, y, yaw, 0.0, v]), predictions, args.speed_limit)
            planned = ms(p_w, p_c)[1]
            wall, cpu = ms(w, c)
            statuses[plan.status] += 1
            answered[plan.meta.get("backend", "?")] += 1
            if i > 0:
                for key, value in zip(times, (wall, cpu, predicted, planned)):
                    times[key].append(value)
        parts = " | ".join(f"{k} {quantiles(v)}" for k, v in times.items())
        print(f"{backend:7s} p50/p95/p99 ms: {parts} | {dict(statuses)} {dict(answered)}")


if __name__ == "__main__":
    main()
