"""Gymnasium environments of the library scenarios: ``gymnasium.make("riskplan/left_turn-v0")`` after
``import riskplan.envs`` (or ``gymnasium.make("riskplan.envs:riskplan/left_turn-v0")`` without it).

One environment per folder of ``riskplan/scenarios`` (``riskplan.envs.scenario_env.ScenarioEnv``). Importing this
package only registers them: SUMO is loaded when an environment is made.
"""

from gymnasium.envs.registration import register, registry

from riskplan.sim.scenario import list_scenarios

ENTRY_POINT = "riskplan.envs.scenario_env:ScenarioEnv"


def env_id(scenario: str) -> str:
    """The Gymnasium id of a library scenario: ``riskplan/<scenario>-v0``."""
    return f"riskplan/{scenario}-v0"


for _name in list_scenarios():
    if env_id(_name) not in registry:
        register(id=env_id(_name), entry_point=ENTRY_POINT, kwargs={"scenario": _name})

__all__ = ["env_id"]
