"""One library scenario as a Gymnasium environment: SUMO traffic in-process around an ego driven by the agent.

The simulation is the closed loop's own (``riskplan.sim.sumo_sim.SumoSimulation``, ``spec.dt`` = 0.05 s a step):
the action goes through the kinematic bicycle the planner plans with (``riskplan.planning.bicycle``), clipped to
the vehicle's limits, and SUMO's traffic sees and reacts to the ego. ``reset(seed=s)`` draws the traffic of the
project's seed ``s`` (``riskplan simulate --seed s`` episodes), so the same seed gives the same traffic.

Action ``Box(2)`` float64: ``[delta_dot, a]``, steering rate (rad/s) and acceleration (m/s^2), the planner's
control order, within ``[-max_steer_rate, max_steer_rate] x [-max_decel, max_accel]`` of the scenario's ego; the
simulator also keeps steering and speed in their bounds (no reversing).

Observation ``Dict``, float32:
  ``ego``       [5]      x, y (m, world frame, rear axle), yaw (rad), steering angle delta (rad), speed v (m/s)
  ``route``     [4]      progress theta along the reference path (m), distance left to the goal (m), the speed
                         limit here (m/s), time left before truncation (s)
  ``vehicles``  [N, 7]   the N nearest other vehicles in the ego frame
                         (``riskplan.envs.observation.nearby_vehicles``: present, x, y, yaw, v, length, width)
  ``lane``      [M, 2]   M points of the reference path ahead, every ``lane_spacing_m`` from the ego's progress,
                         in the ego frame (x forward, y left, m)

Reward per step: the progress along the route in the step (m of reference arc length), minus
``COLLISION_PENALTY`` at a collision, plus ``GOAL_REWARD`` on reaching the goal without one. Terminated at the
goal or at a collision (the closed loop's ``success`` / ``collision``); truncated at the scenario's time limit
(``timeout``). ``info``: ``t`` (s), ``ego_state`` (float64, as the simulator holds it), ``theta`` and
``goal_theta`` (m), ``outcome`` (None until the episode ends) and ``collision`` (the judged contact or None).
"""

from __future__ import annotations

from typing import Any, ClassVar

import gymnasium
import numpy as np
from gymnasium import spaces

from riskplan.envs.observation import VEHICLE_COLUMNS, lane_ahead, nearby_vehicles
from riskplan.sim.scenario import ScenarioSpec, load_scenario

COLLISION_PENALTY = 100.0
GOAL_REWARD = 50.0


def step_reward(progress_m: float, collided: bool, reached_goal: bool) -> float:
    """The reward of one step: ``progress_m`` along the route, the collision penalty, the goal reward."""
    return progress_m - COLLISION_PENALTY * collided + GOAL_REWARD * (reached_goal and not collided)


def episode_outcome(collided: bool, reached_goal: bool, timed_out: bool) -> str | None:
    """The closed loop's outcome of a step: collision before success before timeout (None: the episode goes on)."""
    return "collision" if collided else "success" if reached_goal else "timeout" if timed_out else None


class ScenarioEnv(gymnasium.Env):
    """A riskplan scenario (a library name or a scenario yaml) with ``vehicles`` nearby vehicles and ``lane_points``
    reference points every ``lane_spacing_m`` in the observation; ``time_limit_s`` replaces the scenario's limit.
    One environment at a time per process (libsumo runs one simulation): ``close()`` one before using another."""

    metadata: ClassVar[dict[str, Any]] = {"render_modes": []}

    def __init__(self, scenario: str = "left_turn", time_limit_s: float | None = None, vehicles: int = 8,
                 lane_points: int = 20, lane_spacing_m: float = 2.0):
        self.scenario: ScenarioSpec = load_scenario(scenario, None if time_limit_s is None
                                                    else {"time_limit": time_limit_s})
        self.vehicles, self.lane_points, self.lane_spacing_m = int(vehicles), int(lane_points), float(lane_spacing_m)
        e = self.scenario.ego
        self.action_space = spaces.Box(np.array([-e.max_steer_rate, -e.max_decel]),
                                       np.array([e.max_steer_rate, e.max_accel]), dtype=np.float64)

        def box(*shape: int) -> spaces.Box:
            return spaces.Box(-np.inf, np.inf, shape, dtype=np.float32)

        self.observation_space = spaces.Dict({"ego": box(5), "route": box(4),
                                              "vehicles": box(self.vehicles, len(VEHICLE_COLUMNS)),
                                              "lane": box(self.lane_points, 2)})
        self.sim = None
        self._theta = 0.0

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        """A new episode with the traffic of ``seed`` (None: a seed drawn from the environment's generator)."""
        from riskplan.sim.sumo_sim import SumoSimulation

        super().reset(seed=seed)
        traffic_seed = seed if seed is not None else int(self.np_random.integers(2**31))
        self.close()
        self.sim = SumoSimulation(self.scenario, traffic_seed)
        self._theta = self.sim.progress()
        return self._observation(), self._info(None, None)

    def step(self, action: np.ndarray):
        if self.sim is None:
            raise RuntimeError("call reset() before step()")
        result = self.sim.step(np.asarray(action, dtype=float))
        before, self._theta = self._theta, self.sim.progress()
        collided = result.collision is not None
        outcome = episode_outcome(collided, result.reached_goal, result.timed_out)
        terminated = outcome in ("collision", "success")
        reward = step_reward(self._theta - before, collided, result.reached_goal)
        return (self._observation(), float(reward), terminated, outcome == "timeout", self._info(outcome,
                                                                                                result.collision))

    def close(self) -> None:
        if self.sim is not None:
            self.sim.close()
            self.sim = None

    def _observation(self) -> dict[str, np.ndarray]:
        sim, theta = self.sim, self._theta
        ego = sim.ego_state
        route = [theta, sim.goal_theta - theta, sim.speed_limit(theta), self.scenario.time_limit - sim.t]
        return {
            "ego": ego.astype(np.float32),
            "route": np.array(route, dtype=np.float32),
            "vehicles": nearby_vehicles(ego, sim.vehicles(), self.vehicles).astype(np.float32),
            "lane": lane_ahead(sim.reference, theta, ego, self.lane_points, self.lane_spacing_m).astype(np.float32),
        }

    def _info(self, outcome: str | None, collision) -> dict[str, Any]:
        sim = self.sim
        return {"t": sim.t, "ego_state": sim.ego_state, "theta": self._theta, "goal_theta": float(sim.goal_theta),
                "outcome": outcome, "collision": collision}
