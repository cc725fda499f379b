"""The closed loop's ego as a policy of a ``ScenarioEnv``: the predictor and planner of a ``SimulationConfig``.

Its action at each step is what ``ClosedLoop.run`` applies at the same instant (the same ``EgoDriver`` deciding
on the same simulation, in the same order: look, predict, plan, then the step), so an episode driven through the
environment is the closed loop's episode of the same seed, step for step.
"""

from __future__ import annotations

import numpy as np

from riskplan.errors import UserError
from riskplan.experiments.closed_loop import ClosedLoop, EgoDriver
from riskplan.experiments.config import SimulationConfig


class PlannerPolicy:
    """``reset(env)`` after each ``env.reset``, then ``act()`` gives the action ``[delta_dot, a]`` of every step.
    The planner (whose NLP takes seconds to build) is kept across episodes of the same route."""

    def __init__(self, config: SimulationConfig):
        if config.ego_controller != "planner":
            raise UserError(f"planner {config.planner.name!r} does not drive through controls: no policy of an "
                            "environment")
        self.loop = ClosedLoop(config)
        if hasattr(self.loop.predictor, "begin_episode"):
            raise UserError(f"predictor {config.predictor.name!r} runs SUMO before each episode (libsumo runs one "
                            "simulation at a time): not usable inside an environment")
        self._driver: EgoDriver | None = None

    def reset(self, env) -> None:
        """Start deciding in the episode ``env`` (a ``ScenarioEnv``, wrapped or not) has just begun."""
        self._driver = EgoDriver(self.loop, env.unwrapped.sim)

    def act(self) -> np.ndarray:
        """The control for the current step (rad/s, m/s^2)."""
        if self._driver is None:
            raise RuntimeError("call reset(env) after env.reset() first")
        return self._driver.decide().control
