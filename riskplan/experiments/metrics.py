"""Closed-loop metrics: per episode (outcome, time, average speed, closest approach, at-fault verdict, fallbacks,
safety-layer interventions, planner and prediction time) and per run (rates with 95 % Wilson intervals, means with
95 % t-distribution intervals over the successful episodes, time over the scenario's free-flow time)."""

from __future__ import annotations

import math
import os
from collections import Counter

import numpy as np
from pydantic import ConfigDict
from scipy import stats
from scipy.signal import savgol_filter

from riskplan.config import StrictModel
from riskplan.experiments.records import EpisodeRecord
from riskplan.planning.base import SOLVER_FALLBACKS
from riskplan.planning.pdm_closed import COMFORT
from riskplan.sim.collision import Collision


class ResultModel(StrictModel):
    """Base of stored results: NaN (undefined interval, no steps) survives the JSON round trip."""

    model_config = ConfigDict(extra="forbid", validate_assignment=True, ser_json_inf_nan="constants")


class CollisionSummary(ResultModel):
    """A collision as stored in results: the other vehicle, place, time, speeds and who was moving."""

    other_id: str
    t: float
    x: float
    y: float
    ego_speed: float
    other_speed: float
    who_moved: str  # "both", "ego" (drove into a standing vehicle), "other" (hit while standing), "neither"
    kind: str = ""  # riskplan.sim.fault.COLLISION_KINDS
    at_fault: bool | None = None  # nuPlan's rules; None for records made before attribution existed


def who_moved(collision: Collision) -> str:
    """Which of the two vehicles was moving when they touched."""
    return {(True, True): "both", (True, False): "ego", (False, True): "other"}.get(
        (collision.ego_moving, collision.other_moving), "neither"
    )


class EpisodeMetrics(ResultModel):
    """One episode's line in ``episodes.jsonl``."""

    scenario: str
    method: str
    predictor: str
    seed: int
    outcome: str
    success: bool
    collision: CollisionSummary | None
    time_s: float  # episode length: time to goal when successful
    time_to_goal_s: float | None
    distance_m: float
    avg_speed_mps: float  # distance_m / time_s
    min_distance_m: float | None  # closest box-to-box approach; None when no other vehicle was ever present
    status_counts: dict[str, int]
    fallbacks: int  # steps whose solver failed (shifted previous plan or braking)
    acados_failures: int = 0  # steps where acados failed and IPOPT solved the step again
    steps: int
    planner_time_median_s: float
    planner_time_p95_s: float
    solve_times_s: list[float]  # per step, for percentiles pooled over a run
    planner_times_s: list[float]
    predict_times_s: list[float] = []  # per prediction made (steps reusing the last one have none)
    progress: float | None = None  # share of the route to the goal driven (1 at the goal)
    min_ttc_s: float | None = None  # smallest constant-velocity time to collision over the episode (None: never)
    ttc_violation: bool = False  # some step had a TTC below 0.95 s (nuPlan's threshold)
    comfortable: bool | None = None  # every nuPlan comfort bound held over the episode
    comfort_violations: list[str] = []  # which bounds were exceeded
    speeds_mps: list[float] = []  # the ego's speed at every step (speed-over-time figures)
    traffic_not_as_specified: list[str] = []  # vehicles SUMO inserted late or never (Insertion.describe)
    worker_pid: int | None = None  # the process that ran the episode and its memory afterwards
    worker_rss_mb: float | None = None
    worker_episodes: int | None = None  # episodes this process had run when it finished this one


def _round_times(values: list[float]) -> list[float]:
    return [round(float(v), 5) for v in values]


def median_p95(values: list[float]) -> tuple[float, float]:
    """Median and 95th percentile (nan for no values)."""
    if len(values) == 0:
        return math.nan, math.nan
    return float(np.median(values)), float(np.percentile(values, 95))


TTC_THRESHOLD_S = 0.95


def comfort_violations(states: np.ndarray, dt: float, window: int = 15) -> list[str]:
    """nuPlan's comfort bounds (``ego_is_comfortable``) exceeded by an ego trajectory ``states [S, >=5]``
    (rear axle x, y, yaw, delta, v): longitudinal and lateral acceleration, jerk, longitudinal jerk, yaw rate and
    yaw acceleration. Derivatives by Savitzky-Golay filters (``window`` samples, quadratic), as nuPlan takes them,
    so that one-step differences of a 0.05 s trajectory do not count as jerks."""
    if len(states) < 5:
        return []
    n = min(window, len(states) - (1 - len(states) % 2))  # odd and no longer than the trajectory
    v, yaw = states[:, 4], np.unwrap(states[:, 2])

    def derivative(x: np.ndarray, order: int) -> np.ndarray:
        return savgol_filter(x, n, polyorder=2, deriv=order, delta=dt, mode="interp")

    lon_acc, yaw_rate = derivative(v, 1), derivative(yaw, 1)
    lat_acc = v * yaw_rate
    checks = {
        "lon_acc": ((lon_acc < COMFORT["lon_acc"][0]) | (lon_acc > COMFORT["lon_acc"][1])).any(),
        "lat_acc": (np.abs(lat_acc) > COMFORT["lat_acc"]).any(),
        "jerk": (np.abs(derivative(np.hypot(lon_acc, lat_acc), 1)) > COMFORT["jerk"]).any(),
        "lon_jerk": (np.abs(derivative(v, 2) if n < 3 else derivative(lon_acc, 1)) > COMFORT["lon_jerk"]).any(),
        "yaw_rate": (np.abs(yaw_rate) > COMFORT["yaw_rate"]).any(),
        "yaw_acc": (np.abs(derivative(yaw, 2)) > COMFORT["yaw_acc"]).any(),
    }
    return [name for name, bad in checks.items() if bad]


def _worker_memory() -> tuple[int, float]:
    """This process's id and resident memory [MB] (Linux /proc; 0 elsewhere)."""
    try:
        pages = int(open("/proc/self/statm").read().split()[1])
        return os.getpid(), pages * os.sysconf("SC_PAGE_SIZE") / 2**20
    except (OSError, ValueError):
        return os.getpid(), 0.0


def episode_metrics(record: EpisodeRecord, method: str) -> EpisodeMetrics:
    """Metrics of one finished episode (``method`` labels the table row, e.g. 'CSP + MPCC')."""
    path = record.ego_path()
    distance = float(np.sum(np.linalg.norm(np.diff(path, axis=0), axis=1)))
    gaps = [s.min_distance for s in record.steps] + [record.final_min_distance]
    closest = float(min(gaps))
    statuses = Counter(s.status for s in record.steps)
    planner_median, planner_p95 = median_p95([s.planner_time_s for s in record.steps])
    collision = None
    if record.collision is not None:
        c = record.collision
        collision = CollisionSummary(other_id=c.other_id, t=record.t_end, x=c.x, y=c.y, ego_speed=c.ego_speed,
                                     other_speed=c.other_speed, who_moved=who_moved(c), kind=c.kind,
                                     at_fault=c.at_fault)
    success = record.outcome == "success"
    ttcs = [s.ttc_s for s in record.steps if math.isfinite(s.ttc_s)]
    states = np.array([s.ego_state for s in record.steps] + [record.final_ego_state])
    dt = record.steps[1].t - record.steps[0].t if len(record.steps) > 1 else 0.05
    violations = comfort_violations(states, dt)
    thetas = [s.theta for s in record.steps if math.isfinite(s.theta)]
    progress = None
    if record.goal_theta and thetas:
        progress = 1.0 if success else float(np.clip(max(thetas) / record.goal_theta, 0.0, 1.0))
    pid, rss = _worker_memory()
    return EpisodeMetrics(
        scenario=record.scenario,
        method=method,
        predictor=record.predictor,
        seed=record.seed,
        outcome=record.outcome,
        success=success,
        collision=collision,
        time_s=record.t_end,
        time_to_goal_s=record.t_end if success else None,
        distance_m=distance,
        avg_speed_mps=distance / record.t_end if record.t_end > 0 else 0.0,
        min_distance_m=closest if math.isfinite(closest) else None,
        status_counts=dict(sorted(statuses.items())),
        fallbacks=sum(n for status, n in statuses.items() if status in SOLVER_FALLBACKS),
        acados_failures=sum(s.backend == "ipopt_fallback" for s in record.steps),
        steps=len(record.steps),
        planner_time_median_s=planner_median,
        planner_time_p95_s=planner_p95,
        solve_times_s=_round_times([s.solve_time_s for s in record.steps if math.isfinite(s.solve_time_s)]),
        planner_times_s=_round_times([s.planner_time_s for s in record.steps]),
        predict_times_s=_round_times([s.predict_time_s for s in record.steps if s.predict_time_s is not None]),
        progress=progress,
        min_ttc_s=min(ttcs) if ttcs else None,
        ttc_violation=bool(ttcs) and min(ttcs) < TTC_THRESHOLD_S,
        comfortable=not violations,
        comfort_violations=violations,
        speeds_mps=[round(float(s.ego_state[4]), 3) for s in record.steps],
        traffic_not_as_specified=[i.describe() for i in record.insertions if not i.as_specified],
        worker_pid=pid,
        worker_rss_mb=round(rss, 1),
    )


class MeanCI(ResultModel):
    """A sample mean with its two-sided confidence interval (nan where fewer than two values exist)."""

    n: int
    mean: float
    low: float
    high: float

    def format(self, digits: int = 2) -> str:
        if self.n == 0:
            return "n/a"
        if not math.isfinite(self.low):
            return f"{self.mean:.{digits}f}"
        return f"{self.mean:.{digits}f} [{self.low:.{digits}f}, {self.high:.{digits}f}]"


def mean_ci(values: list[float], confidence: float = 0.95) -> MeanCI:
    """Mean and t-distribution confidence interval: mean -/+ t_{(1+c)/2, n-1} * s / sqrt(n)."""
    x = np.asarray(values, dtype=float)
    n = len(x)
    if n == 0:
        return MeanCI(n=0, mean=math.nan, low=math.nan, high=math.nan)
    mean = float(x.mean())
    if n < 2:
        return MeanCI(n=n, mean=mean, low=math.nan, high=math.nan)
    sem = float(x.std(ddof=1)) / math.sqrt(n)
    if sem == 0.0:
        return MeanCI(n=n, mean=mean, low=mean, high=mean)
    low, high = stats.t.interval(confidence, n - 1, loc=mean, scale=sem)
    return MeanCI(n=n, mean=mean, low=float(low), high=float(high))


class RateCI(ResultModel):
    """``k`` of ``n`` with the 95 % Wilson score interval of the rate."""

    k: int
    n: int
    low: float
    high: float

    @property
    def rate(self) -> float:
        return self.k / self.n if self.n else math.nan

    def format(self) -> str:
        return f"{100 * self.rate:.0f} % ({self.k}) [{100 * self.low:.1f}, {100 * self.high:.1f}]"


def wilson(k: int, n: int, confidence: float = 0.95) -> RateCI:
    """The Wilson score interval of ``k`` successes in ``n`` trials (scipy's ``binomtest``)."""
    if n == 0:
        return RateCI(k=0, n=0, low=math.nan, high=math.nan)
    ci = stats.binomtest(k, n).proportion_ci(confidence_level=confidence, method="wilson")
    return RateCI(k=k, n=n, low=float(ci.low), high=float(ci.high))


class RunSummary(ResultModel):
    """One table row: a scenario and method over its episodes."""

    scenario: str
    method: str
    episodes: int
    successes: int
    collisions: int
    timeouts: int
    success_rate: float
    collision_rate: float
    at_fault_collisions: int = 0
    success: RateCI | None = None
    collision: RateCI | None = None
    at_fault: RateCI | None = None
    free_flow_time_s: float | None = None  # the same scenario and method without traffic
    time_s: MeanCI  # over successful episodes
    avg_speed_mps: MeanCI  # over successful episodes
    min_distance_m: float | None  # closest approach over all episodes
    median_min_distance_m: float | None  # the median episode's closest approach
    fallbacks: dict[str, int]  # non-"solved" statuses summed over all steps (solver fallbacks and safety layer)
    solve_time_median_s: float
    solve_time_p95_s: float
    planner_time_median_s: float
    planner_time_p95_s: float
    predict_time_median_s: float = math.nan  # per prediction made; nan for runs recorded without it
    predict_time_p95_s: float = math.nan
    planner_time_p99_s: float = math.nan
    progress: MeanCI | None = None  # over all episodes
    ttc_violations: RateCI | None = None  # episodes with a TTC below 0.95 s
    min_ttc_s: float | None = None
    comfortable: RateCI | None = None  # episodes within every nuPlan comfort bound
    invalid_traffic: int = 0  # episodes left out: traffic not inserted as specified
    acados_failures: int = 0  # steps re-solved by IPOPT after acados failed


def valid_episodes(episodes: list[EpisodeMetrics]) -> list[EpisodeMetrics]:
    """The episodes whose traffic SUMO inserted as the scenario specifies (the others are easier than described
    and are reported apart)."""
    return [e for e in episodes if not e.traffic_not_as_specified]


def summarize(episodes: list[EpisodeMetrics], free_flow_time_s: float | None = None) -> RunSummary:
    """Aggregate episodes of one scenario and method (rates over all valid ones; time and speed over the
    successful). Episodes whose traffic was not inserted as specified are counted apart, in nothing else."""
    if not episodes:
        raise ValueError("summarize needs at least one episode")
    keys = {(e.scenario, e.method) for e in episodes}
    if len(keys) != 1:
        raise ValueError(f"summarize one scenario and method at a time, got {sorted(keys)}")
    (scenario, method), = keys
    valid = valid_episodes(episodes)
    invalid, episodes = len(episodes) - len(valid), valid
    n = len(episodes)
    won = [e for e in episodes if e.success]
    crashed = sum(e.collision is not None for e in episodes)
    blamed = sum(e.collision is not None and bool(e.collision.at_fault) for e in episodes)
    fallbacks: Counter[str] = Counter()
    for e in episodes:
        fallbacks.update({k: v for k, v in e.status_counts.items() if k != "solved"})
    solve_median, solve_p95 = median_p95([t for e in episodes for t in e.solve_times_s])
    planner_times = [t for e in episodes for t in e.planner_times_s]
    planner_median, planner_p95 = median_p95(planner_times)
    predict_median, predict_p95 = median_p95([t for e in episodes for t in e.predict_times_s])
    gaps = [e.min_distance_m for e in episodes if e.min_distance_m is not None]
    return RunSummary(
        scenario=scenario,
        method=method,
        episodes=n,
        successes=len(won),
        collisions=crashed,
        timeouts=sum(e.outcome == "timeout" for e in episodes),
        success_rate=len(won) / n if n else math.nan,
        collision_rate=crashed / n if n else math.nan,
        at_fault_collisions=blamed,
        success=wilson(len(won), n),
        collision=wilson(crashed, n),
        at_fault=wilson(blamed, n),
        free_flow_time_s=free_flow_time_s,
        time_s=mean_ci([e.time_s for e in won]),
        avg_speed_mps=mean_ci([e.avg_speed_mps for e in won]),
        min_distance_m=min(gaps) if gaps else None,
        median_min_distance_m=float(np.median(gaps)) if gaps else None,
        fallbacks=dict(sorted(fallbacks.items())),
        solve_time_median_s=solve_median,
        solve_time_p95_s=solve_p95,
        planner_time_median_s=planner_median,
        planner_time_p95_s=planner_p95,
        predict_time_median_s=predict_median,
        predict_time_p95_s=predict_p95,
        planner_time_p99_s=float(np.percentile(planner_times, 99)) if planner_times else math.nan,
        progress=mean_ci([e.progress for e in episodes if e.progress is not None]),
        ttc_violations=wilson(sum(e.ttc_violation for e in episodes), n),
        min_ttc_s=min((e.min_ttc_s for e in episodes if e.min_ttc_s is not None), default=None),
        comfortable=wilson(sum(bool(e.comfortable) for e in episodes), n),
        invalid_traffic=invalid,
        acados_failures=sum(e.acados_failures for e in episodes),
    )
