"""Drive one episode of a library scenario through its Gymnasium environment with the closed loop's MPCC.

    python examples/gym_mpcc.py --scenario left_turn --seed 0

The policy is the closed loop's ego (CSP prediction and MPCC, ``riskplan.envs.planner_policy.PlannerPolicy``), so
the episode is ``riskplan simulate --scenario left_turn --seed 0 --episodes 1``'s, step for step: same outcome, same
time. Any other agent takes its place by acting on the observations instead.
"""

from __future__ import annotations

import argparse

import gymnasium

import riskplan.envs
from riskplan.envs.planner_policy import PlannerPolicy
from riskplan.experiments.config import SimulationConfig


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenario", default="left_turn")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    env = gymnasium.make(riskplan.envs.env_id(args.scenario))
    policy = PlannerPolicy(SimulationConfig(scenario=args.scenario))
    try:
        _, info = env.reset(seed=args.seed)
        policy.reset(env)
        total, done = 0.0, False
        while not done:
            _, reward, terminated, truncated, info = env.step(policy.act())
            total += reward
            done = terminated or truncated
        print(f"{args.scenario} seed {args.seed}: {info['outcome']} at t = {info['t']:.2f} s, return {total:.1f}")
    finally:
        env.close()


if __name__ == "__main__":
    main()
