"""The planner registry and where a planner's step, wheelbase and limits come from: each entry owns its config model
and table label; the MPCC takes step, wheelbase and vehicle limits from the planning context alone (its config has
no such keys), with its steering rate a named fraction of the vehicle's; the world, not the planner, says who
drives the ego."""

import numpy as np
import pytest

from riskplan.config import build_config
from riskplan.errors import UserError
from riskplan.experiments.config import SimulationConfig
from riskplan.maps.reference_path import ReferencePath
from riskplan.planning.base import PlanningContext, VehicleLimits
from riskplan.planning.mpcc.config import MPCCConfig
from riskplan.planning.mpcc.problem import MPCCProblem
from riskplan.planning.registry import PLANNERS, make_planner
from riskplan.sim.scenario import load_scenario


def straight_context(Ts: float = 0.1, wheelbase: float = 3.0, limits: VehicleLimits = VehicleLimits()):
    return PlanningContext(ReferencePath.from_polyline(np.array([[0.0, 0.0], [100.0, 0.0]])), Ts=Ts,
                           wheelbase=wheelbase, limits=limits)


def test_every_planner_owns_its_config_and_label():
    assert PLANNERS.names() == ["mpcc", "pdm_closed", "gpir_st", "sumo_driver"]
    labels = {entry.name: entry.label for entry in PLANNERS}
    assert labels == {"mpcc": "MPCC", "pdm_closed": "PDM-Closed", "gpir_st": "GPIR s-t", "sumo_driver": "SUMO driver"}
    for entry in PLANNERS:
        assert entry.config().name == entry.name  # the discriminator of SimulationConfig.planner
    with pytest.raises(UserError, match="unknown planner 'teleport'"):
        make_planner(type("Options", (), {"name": "teleport"})(), straight_context())


def test_step_wheelbase_and_limits_come_only_from_the_context():
    for key in ("Ts", "wheelbase", "bounds"):
        with pytest.raises(UserError, match=key):
            build_config(MPCCConfig, {key: 0.1}, "planner")
    limits = VehicleLimits(delta_max=0.5, delta_dot_max=1.25, a_min=-5.0, a_max=2.0)
    problem = MPCCProblem(MPCCConfig(N=4), straight_context(Ts=0.1, wheelbase=3.0, limits=limits))
    assert problem.times == pytest.approx([0.0, 0.1, 0.2, 0.3, 0.4])
    # One step of the model at 2 m/s straight ahead with a = 1: x moves v dt + a dt^2 / 2 = 0.205 m, v to 2.1 m/s,
    # theta by v_theta dt; the wheelbase enters the yaw rate v tan(delta) / L (delta = 0 here).
    nxt = problem.step(np.array([0.0, 0.0, 0.0, 0.0, 2.0, 1.0]), np.array([0.0, 1.0, 3.0]))
    assert nxt == pytest.approx([0.205, 0.0, 0.0, 0.0, 2.1, 1.3])
    # Starting at 4 m/s, a speed limit of 10 m/s: bounds are the context's limits, the steering rate 0.8 of 1.25.
    lower, upper = problem.bounds(np.array([0.0, 0.0, 0.0, 0.0, 4.0, 1.0]), 10.0)
    (lx, lu), (ux, uu) = problem.unpack(lower), problem.unpack(upper)
    assert lu[0] == pytest.approx([-1.0, -5.0, 0.0]) and uu[0] == pytest.approx([1.0, 2.0, 10.0])
    assert lx[1, 3] == pytest.approx(-0.5) and ux[1, 3] == pytest.approx(0.5)
    # Braking (a_min = -5) from 4 m/s stands after 0.8 s: 3.5, 3.0, 2.5, 2.0 m/s over the 4 steps of 0.1 s.
    states, controls = problem.braking(np.array([0.0, 0.0, 0.0, 0.0, 4.0, 1.0]))
    assert states[:, 4] == pytest.approx([4.0, 3.5, 3.0, 2.5, 2.0]) and np.all(controls[:, 1] == -5.0)


def test_the_closed_loop_planner_steers_at_0_8_rad_s_of_the_scenario_egos_1_0():
    ego = load_scenario("left_turn").ego
    assert ego.max_steer_rate == 1.0
    assert MPCCConfig().steer_rate_margin * ego.max_steer_rate == 0.8


def test_the_world_says_who_drives_the_ego():
    assert SimulationConfig().ego_controller == "planner"
    assert SimulationConfig(planner={"name": "pdm_closed"}).ego_controller == "planner"
    assert SimulationConfig(planner={"name": "sumo_driver"}).ego_controller == "sumo"
    from riskplan.sim.sumo_sim import SumoSimulation

    with pytest.raises(ValueError, match="ego_controller 'human'"):
        SumoSimulation(load_scenario("left_turn"), 0, ego_controller="human")
