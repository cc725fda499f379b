"""The Gymnasium environments of the library scenarios: registered for every scenario, accepted by Gymnasium's
own checker, seeded like the closed loop (same seed, same traffic), observations in the ego frame worked by hand,
and an MPCC episode driven through the environment that is the closed loop's episode of the same seed."""

from __future__ import annotations

import math
import os
import subprocess
import sys
import warnings
from pathlib import Path

import gymnasium
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import riskplan.envs
from riskplan.envs.observation import lane_ahead, nearby_vehicles, to_ego_frame
from riskplan.envs.planner_policy import PlannerPolicy
from riskplan.envs.scenario_env import (
    COLLISION_PENALTY,
    GOAL_REWARD,
    ScenarioEnv,
    episode_outcome,
    step_reward,
)
from riskplan.experiments.closed_loop import ClosedLoop
from riskplan.experiments.config import SimulationConfig
from riskplan.maps.reference_path import ReferencePath
from riskplan.sim.collision import VehicleBox
from riskplan.sim.scenario import list_scenarios

ROOT = Path(__file__).resolve().parents[2]
# check_env's advice on an action space in physical units and on unbounded observations, no faults of the environment
ADVICE = ("Box action spaces, we recommend using a symmetric and normalized space",
          "Box observation space minimum value is -infinity", "Box observation space maximum value is infinity")


@pytest.fixture
def env():
    made = []

    def make(name: str, **kwargs) -> ScenarioEnv:
        made.append(gymnasium.make(riskplan.envs.env_id(name), **kwargs))
        return made[-1]

    yield make
    for e in made:
        e.close()


def test_every_library_scenario_is_registered():
    names = list_scenarios()
    assert len(names) >= 12 and "left_turn" in names
    for name in names:
        spec = gymnasium.spec(f"riskplan/{name}-v0")
        assert spec.kwargs == {"scenario": name}
    made = gymnasium.make("riskplan/town01_merge-v0")
    assert made.unwrapped.scenario.name == "town01_merge"
    low, high = made.action_space.low, made.action_space.high
    ego = made.unwrapped.scenario.ego
    assert low.tolist() == [-ego.max_steer_rate, -ego.max_decel] and high.tolist() == [ego.max_steer_rate,
                                                                                       ego.max_accel]


def test_made_by_module_and_id_without_importing_the_package_first():
    code = ("import sys, gymnasium; assert 'riskplan.envs' not in sys.modules; "
            "print(gymnasium.make('riskplan.envs:riskplan/merge-v0').unwrapped.scenario.name)")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120, check=False,
                          env={**os.environ, "PYTHONPATH": str(ROOT)})
    assert done.returncode == 0, done.stderr
    assert done.stdout.split() == ["merge"]


def test_gymnasium_env_checker_passes(env):
    checked = env("merge").unwrapped
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        check_env(checked)
    other = [str(w.message) for w in caught if not any(a in str(w.message) for a in ADVICE)]
    assert not other


def first_observations(made, seed: int, steps: int = 40) -> list[dict[str, np.ndarray]]:
    obs, _ = made.reset(seed=seed)
    out = [obs]
    for _ in range(steps):
        out.append(made.step(np.array([0.0, 1.0]))[0])
    return out


def test_same_seed_same_first_observations(env):
    made = env("left_turn")
    first, again, other = (first_observations(made, s) for s in (11, 11, 12))
    for a, b in zip(first, again):
        for key in a:
            assert np.array_equal(a[key], b[key]), key
    assert first[-1]["vehicles"][:, 0].sum() >= 1  # traffic is in view after 2 s
    assert not np.array_equal(first[-1]["vehicles"], other[-1]["vehicles"])  # another seed: other traffic


def test_truncated_at_the_time_limit_with_progress_as_reward(env):
    made = env("merge", time_limit_s=0.5)  # the merge ego starts standing
    obs, info = made.reset(seed=0)
    assert info["outcome"] is None and obs["route"][3] == pytest.approx(0.5)
    rewards, done, steps = [], False, 0
    while not done:
        obs, reward, terminated, truncated, info = made.step(np.array([0.0, 2.0]))
        rewards.append(reward)
        done, steps = terminated or truncated, steps + 1
    assert steps == 10 and truncated and not terminated and info["outcome"] == "timeout"
    # 2 m/s^2 from standing for 0.5 s: 0.25 m along a straight start, all of it reward
    assert sum(rewards) == pytest.approx(0.25, abs=0.01)
    assert info["ego_state"][4] == pytest.approx(1.0)


def test_step_reward_and_outcome():
    assert step_reward(0.4, False, False) == 0.4
    assert step_reward(0.4, True, False) == 0.4 - COLLISION_PENALTY
    assert step_reward(0.4, False, True) == 0.4 + GOAL_REWARD
    assert step_reward(0.4, True, True) == 0.4 - COLLISION_PENALTY  # a contact at the goal is no success
    assert [episode_outcome(*f) for f in [(True, True, True), (False, True, True), (False, False, True),
                                          (False, False, False)]] == ["collision", "success", "timeout", None]


def test_observation_in_the_ego_frame_by_hand():
    ego = np.array([10.0, 5.0, math.pi / 2, 0.0, 3.0])  # heading north: forward is +y, left is -x
    assert to_ego_frame(np.array([[10.0, 15.0], [7.0, 5.0]]), ego) == pytest.approx(np.array([[10.0, 0.0],
                                                                                               [0.0, 3.0]]))
    boxes = [VehicleBox("far", 10.0, 15.0, math.pi, 5.0, 4.5, 1.8), VehicleBox("near", 7.0, 5.0, math.pi / 2, 2.0,
                                                                                4.0, 1.7)]
    rows = nearby_vehicles(ego, boxes, 3)
    assert rows[0] == pytest.approx([1, 0, 3, 0, 2.0, 4.0, 1.7])
    assert rows[1] == pytest.approx([1, 10, 0, math.pi / 2, 5.0, 4.5, 1.8])  # heading west: pi - pi/2
    assert rows[2].tolist() == [0.0] * 7
    assert nearby_vehicles(ego, boxes, 1)[0, 0:3] == pytest.approx([1, 0, 3])
    # a straight reference along +x; the ego 1 m left of it at x = 10, heading along it
    reference = ReferencePath.from_polyline(np.array([[0.0, 0.0], [100.0, 0.0]]))
    lane = lane_ahead(reference, 10.0, np.array([10.0, 1.0, 0.0, 0.0, 0.0]), 4, 2.0)
    assert lane == pytest.approx(np.array([[0, -1], [2, -1], [4, -1], [6, -1]]), abs=1e-6)


@pytest.mark.slow
def test_mpcc_through_the_env_is_the_closed_loops_episode(env):
    seed = 0
    config = SimulationConfig(scenario="left_turn")
    record = ClosedLoop(config).run(seed=seed)
    assert record.outcome == "success"
    made = env("left_turn")
    policy = PlannerPolicy(config)
    _, info = made.reset(seed=seed)
    policy.reset(made)
    states, actions, total, done = [], [], 0.0, False
    while not done:
        states.append(info["ego_state"])
        actions.append(policy.act())
        _, reward, terminated, truncated, info = made.step(actions[-1])
        total += reward
        done = terminated or truncated
    assert terminated and not truncated and info["outcome"] == record.outcome
    assert info["t"] == record.t_end and len(states) == len(record.steps)
    assert np.array_equal(np.array(states), np.array([s.ego_state for s in record.steps]))
    assert np.array_equal(np.array(actions), np.array([s.control for s in record.steps]))
    assert np.array_equal(info["ego_state"], record.final_ego_state)
    # the progress rewards add up to the ego's whole progress, the goal reward on top
    assert total == pytest.approx(info["theta"] - record.steps[0].theta + GOAL_REWARD)
    assert info["theta"] >= info["goal_theta"]
