"""One closed-loop episode: SUMO traffic, the ego's predictor and the MPCC planner, stepped every 0.05 s.

Each step: look at the scene, predict (every ``predictor.period_s``; in between the last prediction is aged to
the current time), plan from the ego's state, apply the plan's first control, record. The episode ends at the
goal, at a collision, or at the scenario's time limit. ``EpisodeDriver`` drives one in any world
(``riskplan.sim.world.World``), ``ClosedLoop`` runs SUMO episodes; the rest are their parts.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from riskplan.experiments.config import SimulationConfig
from riskplan.experiments.predictors import make_predictor
from riskplan.experiments.records import EpisodeRecord, StepRecord
from riskplan.planning.base import AgentState, Plan, Planner, PlanningContext
from riskplan.planning.registry import make_planner
from riskplan.planning.decision import DecisionLayer
from riskplan.planning.safety import BoxSet, boxes_overlap
from riskplan.prediction.base import AgentPrediction, Predictor
from riskplan.sim.collision import VehicleBox, box_gap, centre_distance
from riskplan.sim.scenario import ScenarioSpec, load_scenario
from riskplan.sim.world import World


def aged(prediction: AgentPrediction, age: float) -> AgentPrediction:
    """``prediction`` made ``age`` seconds ago, re-timed so that it starts ``dt`` after now again."""
    if age <= 0.0:
        return prediction
    steps = prediction.trajectories.shape[1]
    times = age + prediction.dt * np.arange(1, steps + 1)
    return AgentPrediction(prediction.agent_id, prediction.at_times(times), prediction.probabilities, prediction.dt,
                           prediction.meta)


def time_to_collision(ego: VehicleBox, others: list[VehicleBox], horizon_s: float = 3.0, step_s: float = 0.1) -> float:
    """nuPlan's TTC: the ego and every vehicle projected at constant velocity along their headings, every ``step_s``
    up to ``horizon_s``; the first time their boxes overlap (inf when none does, or the ego stands)."""
    if ego.v < 0.05:
        return math.inf
    others = [b for b in others if centre_distance(ego, b) <= (ego.v + abs(b.v)) * horizon_s + ego.reach + b.reach]
    if not others:  # none can reach the ego's box within the horizon (centres move at most v * horizon_s)
        return math.inf
    taus = step_s * np.arange(1, int(round(horizon_s / step_s)) + 1)

    def swept(boxes: list[VehicleBox]) -> BoxSet:
        b = np.array([[x.x, x.y, x.yaw, x.v, x.length / 2, x.width / 2] for x in boxes])
        heading = np.stack([np.cos(b[:, 2]), np.sin(b[:, 2])], axis=1)
        centres = b[:, None, :2] + (b[:, 3, None] * taus)[..., None] * heading[:, None]
        shape = (len(b), len(taus))
        return BoxSet(centres, np.broadcast_to(b[:, 2:3], shape), np.broadcast_to(b[:, 4:5], shape),
                      np.broadcast_to(b[:, 5:6], shape), [x.id for x in boxes])

    hits = boxes_overlap(swept([ego]), swept(others))[0].any(axis=0)
    return float(taus[np.argmax(hits)]) if hits.any() else math.inf


class PredictionSchedule:
    """Calls the predictor when ``period_s`` has passed since the last call; between calls ages the last answer."""

    def __init__(self, predictor: Predictor, period_s: float, dt: float):
        self.predictor = predictor
        self.period_steps = max(1, int(round(period_s / dt)))
        self._made_at: float | None = None
        self._last: dict[str, AgentPrediction] = {}
        self._step = 0

    def predictions(self, t: float, scene_fn: Callable) -> tuple[dict[str, AgentPrediction], float | None]:
        """Predictions valid at time ``t`` and the wall time spent predicting (None when reused)."""
        due = self._step % self.period_steps == 0
        self._step += 1
        if due:
            start = time.perf_counter()
            self._last = self.predictor.predict(scene_fn())
            self._made_at = t
            return self._last, time.perf_counter() - start
        age = t - self._made_at
        return {aid: aged(p, age) for aid, p in self._last.items()}, None


def nearest_gap(ego: VehicleBox, others: list[VehicleBox]) -> float:
    """Smallest box-to-box distance from the ego to any other vehicle (0 when overlapping, inf when alone)."""
    if not others:
        return math.inf
    centre = np.array([centre_distance(ego, b) for b in others])
    lower = centre - ego.reach - np.array([b.reach for b in others])  # no box gap is smaller
    corners, upper = ego.corners(), centre.min()  # nor any larger than its centres' distance
    return float(min(box_gap(corners, b.corners()) for b, low in zip(others, lower) if low <= upper))


def scenario_spec(config: SimulationConfig) -> ScenarioSpec:
    """The scenario of ``config`` with its overrides and time limit applied (UserError when unknown/broken)."""
    overrides = dict(config.scenario_overrides)
    if config.time_limit_s is not None:
        overrides["time_limit"] = config.time_limit_s
    return load_scenario(config.scenario, overrides)


class EpisodeDriver:
    """Drives episodes of one config in a world (``riskplan.sim.world.World``). The predictor and the planner
    (whose NLP takes seconds to build) are kept across episodes; the planner is rebuilt only when the reference path
    changes and is reset every episode."""

    def __init__(self, config: SimulationConfig, predictor: Predictor | None = None):
        self.config = config
        self.predictor = predictor if predictor is not None else make_predictor(config.predictor)
        self._planner: Planner | None = None
        self._planner_key: bytes | None = None

    def planner_for(self, sim) -> Planner:
        """The planner for this episode's route (built when the route changes), behind the decision layer."""
        context = PlanningContext.from_sim(sim)
        key = context.key()
        if self._planner is None or key != self._planner_key:
            planner = make_planner(self.config.planner, context)
            self._planner = DecisionLayer(planner, self.config.safety, context)
            self._planner_key = key
        self._planner.reset()
        return self._planner

    def drive(self, sim: World, scenario: str, seed: int, keep_details: bool = False) -> EpisodeRecord:
        """One episode in ``sim`` until it is done (recorded as ``scenario``, ``seed``). The record always holds
        what the metrics need; ``keep_details`` adds per-step plans, risk fields, boxes and predictions."""
        driver = EgoDriver(self, sim)
        steps: list[StepRecord] = []
        while True:
            d = driver.decide()
            plan, control = d.plan, d.control
            steps.append(StepRecord(
                t=d.t, ego_state=d.ego, ego_box=d.ego_box, control=control, status=plan.status,
                solve_time_s=plan.solve_time_s, planner_time_s=d.planner_time_s, predict_time_s=d.predict_time_s,
                min_distance=nearest_gap(d.ego_box, d.boxes), ttc_s=time_to_collision(d.ego_box, d.boxes),
                theta=float(d.progress), backend=plan.meta.get("backend"),
                plan_states=plan.states if keep_details else None,
                risk_params=plan.risk_params if keep_details else None, vehicles=d.boxes if keep_details else None,
                predictions=d.predictions if keep_details else None,
            ))  # fmt: skip
            result = sim.step(control)
            if result.done:
                break
        outcome = "collision" if result.collision else "success" if result.reached_goal else "timeout"
        return EpisodeRecord(
            scenario=scenario, predictor=self.predictor.name, seed=seed, outcome=outcome,
            t_end=float(result.t), final_ego_state=np.array(sim.ego_state, dtype=float),
            final_min_distance=nearest_gap(sim.ego_box(), list(sim.vehicles())), steps=steps,
            collision=result.collision, lane_graph=sim.lane_graph, reference=sim.reference,
            goal_theta=float(sim.goal_theta), risk_config=getattr(self.config.planner, "risk", None),
            insertions=sim.insertions(),
        )  # fmt: skip


class ClosedLoop(EpisodeDriver):
    """Runs SUMO episodes of one config (its scenario, traffic drawn from each episode's seed)."""

    def __init__(self, config: SimulationConfig, predictor: Predictor | None = None):
        self.spec = scenario_spec(config)
        super().__init__(config, predictor)

    def run(self, seed: int, keep_details: bool = False) -> EpisodeRecord:
        """Simulate one episode with traffic seed ``seed`` (``drive``)."""
        from riskplan.sim.sumo_sim import SumoSimulation

        if hasattr(self.predictor, "begin_episode"):  # e.g. the replay oracle records the ego-less run first
            self.predictor.begin_episode(self.spec, seed)
        with SumoSimulation(self.spec, seed, ego_controller=self.config.ego_controller) as sim:
            return self.drive(sim, self.spec.name, seed, keep_details)


@dataclass(frozen=True)
class Decision:
    """The ego's decision at time ``t`` of an episode: what it saw, what it predicted, the plan it made and the
    wall times spent (s; ``predict_time_s`` None when the last prediction was reused)."""

    t: float
    ego: np.ndarray  # [5] x, y, yaw, delta, v of the rear axle (m, m, rad, rad, m/s)
    progress: float  # the ego's arc length along the reference, m
    ego_box: VehicleBox
    boxes: list[VehicleBox]  # every other vehicle now
    predictions: dict[str, AgentPrediction]
    predict_time_s: float | None
    plan: Plan
    planner_time_s: float

    @property
    def control(self) -> np.ndarray:
        """``[delta_dot, a]`` (rad/s, m/s^2): the plan's first control, the one applied."""
        return np.array(self.plan.controls[0, :2], dtype=float)


class EgoDriver:
    """The ego of one episode of ``loop`` in ``sim``: each ``decide`` looks at the scene now, predicts on the
    loop's schedule and plans. ``EpisodeDriver.drive`` applies its controls; so can any other stepper of ``sim``
    (the Gymnasium environments)."""

    def __init__(self, loop: EpisodeDriver, sim: World):
        self.sim = sim
        self.history_s = loop.config.history_s
        self.planner = loop.planner_for(sim)
        self.schedule = PredictionSchedule(loop.predictor, loop.config.predictor.period_s, sim.dt)

    def decide(self) -> Decision:
        sim = self.sim
        t, ego, progress = sim.t, np.array(sim.ego_state, dtype=float), sim.progress()
        ego_box, boxes = sim.ego_box(), list(sim.vehicles())
        predictions, predict_time = self.schedule.predictions(t, lambda: sim.scene(self.history_s))
        start = time.perf_counter()
        observed = {b.id: AgentState(b.length, b.width, b.v, b.x, b.y, b.yaw) for b in boxes}
        plan = self.planner.plan(ego, predictions, sim.speed_limit(progress), observed)
        planner_time = time.perf_counter() - start
        return Decision(t, ego, progress, ego_box, boxes, predictions, predict_time, plan, planner_time)
