"""The decision layer's state machine, one transition at a time on hand-built situations (a straight road along +x,
the ego's rear axle at x = 0, cars crossing it northwards), and the closed MPCC + layer loop against a crossing car
with right of way (a bicycle plant; every step checked with shapely polygons, independently of the layer's own test).

Geometry used throughout (EgoGeometry(): 4.5 x 1.8 m, rear overhang 0.9 m): the checked ego box at rear-axle arc
length theta spans x in [theta - 0.9, theta + 4.6] (1 m margin ahead) and y in [-1.2, 1.2]; a car crossing at x = X
covers x in [X - 0.9, X + 0.9], so the first reference pose of the 1 m search grid it covers is the smallest integer
theta >= X - 5.5, and the stop line lies 2 m (stop_margin_m) before it.
"""

import numpy as np
import pytest
import shapely

from riskplan.planning.base import AgentState, Plan
from riskplan.planning.bicycle import rk4_step
from riskplan.planning.decision import DecisionConfig, DecisionLayer
from riskplan.planning.mpcc.config import MPCCConfig
from riskplan.planning.mpcc.planner import MPCCPlanner
from riskplan.planning.tracking import follow_reference
from riskplan.prediction.base import AgentPrediction
from riskplan.risk.field import RiskFieldConfig
from riskplan.sim.collision import VehicleBox

from crossing_road import EGO, TS, context, crossing, north, road


class Straight:
    """A planner that always drives on with ``acceleration`` (0: at its current speed)."""

    def __init__(self, acceleration: float = 0.0):
        self.adopted = []
        self.acceleration = acceleration

    def reset(self):
        self.adopted.clear()

    def adopt(self, plan):
        self.adopted.append(plan)

    def plan(self, ego, predictions, speed_limit, agents=None):
        x0 = np.concatenate([ego[:5], [ego[0]]])
        profile = np.full((1, 80), self.acceleration)
        states, controls = follow_reference(x0, profile, road(), TS, 2.7, speed_limit, 0.6, 1.0, -6.0)
        return Plan(states[0], controls[0], "solved", 0.0, 0, 0.0)


def ego_at(x: float, speed: float) -> np.ndarray:
    return np.array([x, 0.0, 0.0, 0.0, speed])


def decide(layer: DecisionLayer, ego: np.ndarray, car: AgentPrediction) -> Plan:
    return layer.plan(ego, {"car": car}, 10.0)


def touches_car(plan: Plan, x: float, y0: float, speed: float) -> bool:
    """Whether the plan's bare ego box meets the car (north at ``speed`` along x from y0) at any checked stage."""
    times = TS * np.arange(81)
    for s, t in zip(plan.states_at(times, TS), times):
        ego = VehicleBox("e", s[0] + 1.35 * np.cos(s[2]), s[1] + 1.35 * np.sin(s[2]), s[2], 0.0, 4.5, 1.8).polygon()
        if ego.intersects(VehicleBox("c", x, y0 + speed * t, np.pi / 2, 0.0, 4.5, 1.8).polygon()):
            return True
    return False


def test_cruise_when_no_checked_mode_comes_near_the_path():
    """A car on a parallel road 20 m to the left: no conflict point, the planner's plan is driven."""
    t = 0.1 * np.arange(1, 61)
    beside = AgentPrediction("car", np.stack([8.0 * t, np.full_like(t, 20.0), np.zeros_like(t)], axis=1)[None],
                             np.ones(1), 0.1)
    layer = DecisionLayer(Straight(), DecisionConfig(), context())
    plan = decide(layer, ego_at(0.0, 8.0), beside)
    assert plan.status == "solved" and plan.meta["decision"] == "cruise"


def test_approach_drives_on_while_a_stop_before_every_met_mode_remains():
    """Ego at 8 m/s; a car crosses at x = 30 from y = -36 at 10 m/s. Its stretched box (5 m ahead) covers the road
    (y within [-8.45, 3.45]) from 2.76 s to 3.95 s, while the ego's grown box spans the car's column (x in
    [8 t - 0.9, 8 t + 4.6] meets [29.1, 30.9]) from 3.06 s: the plan meets it late. Conflict at theta 25 (>= 24.5),
    stop line 23; after the 0.5 s shared segment the ego is at 4 m at 8 m/s and stops within 64 / 8 = 8 m < 19 m: the
    plan is driven (APPROACH). With a 3 s shared segment (the ego at 24 m, past the line) it is not: the layer
    yields (accelerating at 2 m/s^2 its box spans the column from 2.44 s to 2.94 s: it meets the car too)."""
    layer = DecisionLayer(Straight(), DecisionConfig(), context())
    scene = layer.scene(np.array([0.0, 0.0, 0.0, 0.0, 8.0, 0.0]), {"car": crossing(30.0, -36.0, 10.0)}, {}, 10.0)
    assert scene.conflict[0] == pytest.approx(25.0) and scene.stop[0] == pytest.approx(23.0)
    plan = decide(layer, ego_at(0.0, 8.0), crossing(30.0, -36.0, 10.0))
    assert plan.status == "solved" and plan.meta["decision"] == "approach"
    assert touches_car(plan, 30.0, -36.0, 10.0)  # the plan does meet the car: only the contingency lets it pass
    late = DecisionLayer(Straight(), DecisionConfig(branch_s=3.0), context())
    assert decide(late, ego_at(0.0, 8.0), crossing(30.0, -36.0, 10.0)).meta["decision"] == "yield"


def test_approach_turns_to_yield_when_the_contingency_stop_is_gone_and_stops_before_the_car():
    """Ego at 10 m/s; a car crosses at x = 20 from y = -25 at 10 m/s (covering the road from 1.66 s, the ego's grown
    box reaching its column at 1.45 s). Conflict at theta 15, stop line 13; after 0.5 s the ego is at 5 m and needs
    100 / 8 = 12.5 m > 8 m: the plan is replaced by the stop plan, which brakes at 100 / 26 = 3.85 m/s^2 and stands
    at 13 m, its front (16.6 m) short of the car's side (19.1 m)."""
    layer = DecisionLayer(Straight(), DecisionConfig(), context())
    plan = decide(layer, ego_at(0.0, 10.0), crossing(20.0, -25.0, 10.0))
    assert plan.status == "yield" and plan.meta["decision"] == "yield" and layer.planner.adopted == [plan]
    assert plan.meta["stop_at"] == pytest.approx(13.0)
    assert plan.states[-1, 4] == pytest.approx(0.0, abs=1e-6)
    assert plan.states[:, 0].max() == pytest.approx(13.0, abs=0.1)
    assert not touches_car(plan, 20.0, -25.0, 10.0)


def test_yield_turns_to_approach_when_the_contingency_stop_is_back():
    """After the yield above, the late crossing of the approach test (a stop before it still possible after the
    shared segment) lets the plan be driven again: YIELD -> APPROACH."""
    layer = DecisionLayer(Straight(), DecisionConfig(), context())
    assert decide(layer, ego_at(0.0, 10.0), crossing(20.0, -25.0, 10.0)).meta["decision"] == "yield"
    plan = decide(layer, ego_at(0.0, 8.0), crossing(30.0, -36.0, 10.0))
    assert plan.status == "solved" and plan.meta["decision"] == "approach"


def test_an_ego_waiting_at_its_stop_line_goes_only_when_the_plan_meets_no_mode():
    """The ego stands at the stop line (rear axle at 13 m) of a car crossing at x = 20 from y = -15 at 6 m/s (on the
    road from 0.8 s to 2.9 s); the planner accelerates at 2 m/s^2 and would meet it (front + margin at 17.6 + t^2
    reaches 19.1 at 1.2 s): any creep passes the line, no contingency remains, the ego keeps waiting (YIELD). With
    the car gone (crossing far away) the plan meets no mode: YIELD -> CRUISE."""
    layer = DecisionLayer(Straight(acceleration=2.0), DecisionConfig(), context())
    plan = decide(layer, ego_at(13.0, 0.0), crossing(20.0, -15.0, 6.0))
    assert plan.status == "yield" and plan.meta["decision"] == "yield"
    assert plan.states[:, 0].max() <= 13.0 + 1e-6  # not a centimetre forward
    plan = decide(layer, ego_at(13.0, 0.0), crossing(200.0, -60.0, 10.0))
    assert plan.status == "solved" and plan.meta["decision"] == "cruise"


def test_commit_when_the_plan_clears_the_conflict_zone_against_every_mode():
    """A car crossing at x = 30 from y = -5 at 10 m/s has left the road (y - 2.25 > 1.2) by 0.85 s; the ego's grown
    box reaches its column only at 3.06 s. The plan meets no mode and runs past the conflict point (25 m): COMMIT."""
    layer = DecisionLayer(Straight(), DecisionConfig(), context())
    plan = decide(layer, ego_at(0.0, 8.0), crossing(30.0, -5.0, 10.0))
    assert plan.status == "solved" and plan.meta["decision"] == "commit"
    assert not touches_car(plan, 30.0, -5.0, 10.0)


def test_a_committed_ego_clears_the_zone_instead_of_stopping_in_it():
    """Ego at 10 m/s, the planner braking at 4 m/s^2 (it would stand at 12.5 m, across the path of a car crossing
    at x = 12 from y = -26 at 10 m/s, which reaches the road at 1.76 s). Conflict at theta 7: stopping before it
    needs 100 / 14 = 7.1 m/s^2 > 6: the ego is committed. Driving on at +2 m/s^2 its rear passes the car's column
    (12.9 m) at 1.2 s: the layer commits to that and never meets the car."""
    layer = DecisionLayer(Straight(acceleration=-4.0), DecisionConfig(), context())
    braking = layer.planner.plan(ego_at(0.0, 10.0), {}, 10.0)
    assert touches_car(braking, 12.0, -26.0, 10.0)
    plan = decide(layer, ego_at(0.0, 10.0), crossing(12.0, -26.0, 10.0))
    assert plan.status == "commit" and plan.meta["decision"] == "commit"
    assert plan.states[:, 4].min() >= 10.0 - 1e-6  # no braking inside the zone
    assert not touches_car(plan, 12.0, -26.0, 10.0)


@pytest.mark.parametrize("p, expected", [(0.08, "solved"), (0.12, "yield")])
def test_a_mode_below_p_min_is_no_wall(p, expected):
    """The yield situation above with the crossing mode only ``p`` likely (the rest of the car's mass far away):
    below p_min = 0.1 it acts only through the planner's risk cost and the plan is driven (no conflict: CRUISE);
    above, it is checked and the layer yields."""
    layer = DecisionLayer(Straight(), DecisionConfig(), context())
    plan = decide(layer, ego_at(0.0, 10.0), crossing(20.0, -25.0, 10.0, p))
    assert plan.status == expected
    if expected == "solved":
        assert plan.meta["decision"] == "cruise"


def test_the_layer_never_commits_into_a_mode_it_was_shown():
    """Random crossings (position, start, speed, probability at least p_min = 0.1) against random ego speeds and planner
    accelerations: whenever the layer ends in COMMIT, the driven plan's bare box never meets the crossing mode
    (independent shapely polygons at every checked stage)."""
    rng = np.random.default_rng(5)
    commits = 0
    for _ in range(60):
        x, y0, speed = rng.uniform(8.0, 40.0), rng.uniform(-40.0, -3.0), rng.uniform(4.0, 12.0)
        layer = DecisionLayer(Straight(rng.choice([-3.0, 0.0, 2.0])), DecisionConfig(), context())
        plan = decide(layer, ego_at(0.0, rng.uniform(2.0, 10.0)), crossing(x, y0, speed, rng.uniform(0.1, 1.0)))
        if plan.meta["decision"] == "commit" and plan.status != "unsafe":  # unsafe: nothing avoids contact
            commits += 1
            assert not touches_car(plan, x, y0, speed), (x, y0, speed)
    assert commits >= 10  # the check was exercised


@pytest.mark.parametrize("standoff", [0.5, 2.0])
def test_the_stop_for_a_conflict_inside_a_junction_waits_before_its_entry(standoff):
    """A car stands inside a junction (28-40 m) at x = 34; the ego drives at 8 m/s from x = 13 (at 0 m the
    contingency stop still leaves room). The stop line moves from 2 m before the conflict (theta 29) to the front
    bumper ``standoff`` before the entry (rear axle at 28 - standoff - 3.6, 6.9 m or less after the shared segment's
    4 m: under the 8 m a stop from 8 m/s needs), and the ego stops there, not a metre further."""
    layer = DecisionLayer(Straight(), DecisionConfig(junction_standoff_m=standoff), context(junctions=[(28.0, 40.0)]))
    plan = decide(layer, ego_at(13.0, 8.0), crossing(34.0, 0.0, 0.0))
    assert plan.status == "yield"
    assert plan.meta["stop_at"] == pytest.approx(28.0 - standoff - EGO.front_offset)
    assert (plan.states[:, 0] + EGO.front_offset).max() <= 28.0 - standoff + 0.05


def test_a_plan_that_would_stand_inside_a_junction_is_replaced():
    """No traffic; the planner brakes at 1.6 m/s^2 from 8 m/s: after 4 s it is at 19.2 m (front 22.8 m, inside the
    junction from 20 m) at 1.6 m/s, below 2 m/s: it would stand inside. It is replaced (stop line: front 2 m before
    the entry, rear axle at 20 - 2 - 3.6 = 14.4 m) by a plan that does not end inside the junction below 2 m/s."""
    layer = DecisionLayer(Straight(acceleration=-1.6), DecisionConfig(), context(junctions=[(20.0, 40.0)]))
    plan = layer.plan(ego_at(0.0, 8.0), {}, 10.0)
    assert plan.status != "solved" and plan.meta["stop_at"] == pytest.approx(14.4)
    end = plan.states[80]
    assert end[4] >= 2.0 or end[0] + EGO.front_offset <= 20.0


def test_a_vehicle_found_waiting_for_the_ego_stays_standing_until_it_moves():
    """Mutual waiting: a car stands at its stop line beside the ego's road (x = 6 m, 6 m to the right) but is
    predicted to cross it at 5 m/s; the standing ego yields. Once both have stood 2 s the car counts as standing,
    also while the ego drives off; when the car moves, its prediction is checked again."""
    layer = DecisionLayer(Straight(acceleration=2.0), DecisionConfig(), context())
    layer.reset()
    ego = ego_at(0.0, 0.0)
    pred = {"car": AgentPrediction("car", north(6.0, -6.0, 5.0)[None], np.ones(1), 0.1)}
    statuses, speeds = [], []
    for _ in range(60):
        plan = layer.plan(ego, pred, 10.0, {"car": AgentState(4.5, 1.8, 0.0)})
        statuses.append(plan.meta["safety"])
        ego = rk4_step(ego, np.clip(plan.controls[0, :2], [-1.0, -6.0], [1.0, 3.0]), TS, 2.7)
        ego[4] = max(ego[4], 0.0)
        speeds.append(ego[4])
    limit = int(round(2.0 / TS))
    first_pass = statuses.index("pass")
    assert statuses[0] == "yield" and limit - 1 <= first_pass <= limit + 1  # waited the 2 s, no longer
    assert set(statuses[first_pass:]) == {"pass"}  # then drove on without stopping again ...
    assert min(speeds[first_pass + 5:]) > 0.3 and ego[0] > 0.5  # ... and really moved
    plan = layer.plan(ego, pred, 10.0, {"car": AgentState(4.5, 1.8, 1.0)})  # the car moves: checked again
    assert plan.meta["safety"] != "pass"


def test_mpcc_with_the_decision_layer_yields_to_a_crossing_car_then_reaches_the_goal():
    """The closed loop: MPCC + decision layer with a bicycle plant; a car with right of way crosses the ego's road
    at x = 40 m at 10 m/s, timed to arrive with the ego. Predictions: the car's true constant-velocity future."""
    ctx = context()
    mpcc = MPCCPlanner(MPCCConfig(q_c=10.0, q_r=300.0, risk=RiskFieldConfig(a=4.0, time_gap_s=0.0)), ctx)
    planner = DecisionLayer(mpcc, DecisionConfig(), ctx)
    planner.reset()
    ego = ego_at(0.0, 8.0)
    car_y0, car_v = -40.0, 10.0  # reaches the ego's lane (y = 0) at t = 4 s; the ego at 8 m/s would be at x = 32+
    gaps, decisions, front_at_crossing = [], [], None
    for k in range(200):
        t = k * TS
        car = VehicleBox("car", 40.0, car_y0 + car_v * t, np.pi / 2, car_v, 4.5, 1.8)
        pred = {"car": AgentPrediction("car", north(40.0, car.y, car_v)[None], np.ones(1), 0.1)}
        plan = planner.plan(ego, pred, 10.0, {"car": AgentState(4.5, 1.8, car_v)})
        decisions.append(plan.meta["decision"])
        ego = rk4_step(ego, np.clip(plan.controls[0, :2], [-1.0, -6.0], [1.0, 3.0]), TS, 2.7)
        ego[4] = max(ego[4], 0.0)
        box = VehicleBox("ego", ego[0] + 1.35 * np.cos(ego[2]), ego[1] + 1.35 * np.sin(ego[2]), ego[2], 0.0, 4.5, 1.8)
        gaps.append(shapely.distance(box.polygon(), car.polygon()))
        if front_at_crossing is None and ego[0] + EGO.front_offset >= 40.0 - 0.9:
            front_at_crossing = t + TS
        if ego[0] > 60.0:
            break
    assert min(gaps) > 0.3  # never touched (independent polygon distance)
    assert "approach" in decisions and decisions[-1] in ("commit", "cruise")
    # The ego let the car go first: its front reached the car's path only after the car's rear had left the ego's
    # lane (y = car_y0 + v t - 2.25 > 0.9).
    assert front_at_crossing > (0.9 + 2.25 - car_y0) / car_v
    assert ego[0] > 60.0
