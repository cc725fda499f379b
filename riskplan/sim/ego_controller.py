"""Who drives the ego in a simulated episode, a setting of the world (as nuPlan's simulation chooses its ego
controller): ``planner``: the planner's controls ``[delta_dot, a]`` through our bicycle model; ``sumo``: SUMO's own
car-following and junction model on the ego's route (the human-driver reference), the controls ignored."""

from typing import Literal

EgoController = Literal["planner", "sumo"]
EGO_CONTROLLERS: tuple[EgoController, ...] = ("planner", "sumo")
