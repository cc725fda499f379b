"""Safety layer: the separating-axis box test against shapely, the plan check, the stop-before-conflict
fallback on a hand-made reference and prediction, and the closed MPCC + safety loop against a crossing vehicle with
right of way (a bicycle plant; every step checked with shapely polygons, independently of the layer's own test)."""

import numpy as np
import pytest
import shapely

from riskplan.maps.reference_path import ReferencePath
from riskplan.planning.base import AgentState, EgoGeometry, Plan, PlanningContext
from riskplan.planning.bicycle import rk4_step
from riskplan.planning.mpcc.config import MPCCConfig
from riskplan.planning.mpcc.planner import MPCCPlanner
from riskplan.planning.safety import (
    BoxSet,
    SafetyConfig,
    SafetyFilter,
    boxes_overlap,
    conflicts,
    PredictedPoses,
    first_conflict_step,
    kept_modes,
    predicted_boxes,
)
from riskplan.planning.tracking import follow_reference
from riskplan.prediction.base import AgentPrediction
from riskplan.sim.collision import VehicleBox
from riskplan.risk.field import RiskFieldConfig

EGO = EgoGeometry()
TS = 0.05


def road() -> ReferencePath:
    return ReferencePath.from_polyline(np.array([[0.0, 0.0], [300.0, 0.0]]))


def context(junctions=()) -> PlanningContext:
    return PlanningContext(reference=road(), Ts=TS, wheelbase=2.7, ego=EGO, junctions=list(junctions))


def crossing(x: float, y0: float, speed: float, dt: float = 0.1, steps: int = 60) -> AgentPrediction:
    """One mode driving north (+y) along x = ``x`` from y0."""
    t = dt * np.arange(1, steps + 1)
    poses = np.stack([np.full_like(t, x), y0 + speed * t, np.full_like(t, np.pi / 2)], axis=1)
    return AgentPrediction("car", poses[None], np.ones(1), dt)


def test_separating_axis_test_agrees_with_shapely_on_random_boxes():
    rng = np.random.default_rng(3)
    n = 400
    a = BoxSet(rng.uniform(-4, 4, (n, 1, 2)), rng.uniform(-np.pi, np.pi, (n, 1)), rng.uniform(0.5, 3, (n, 1)),
               rng.uniform(0.3, 1.5, (n, 1)), ["a"] * n)
    b = BoxSet(rng.uniform(-4, 4, (1, 1, 2)), rng.uniform(-np.pi, np.pi, (1, 1)), np.array([[2.0]]),
               np.array([[1.0]]), ["b"])
    ours = boxes_overlap(a, b)[:, 0, 0]

    def polygon(c, yaw, hl, hw):
        return VehicleBox("x", c[0], c[1], yaw, 0.0, 2 * hl, 2 * hw).polygon()

    other = polygon(b.centres[0, 0], b.yaw[0, 0], 2.0, 1.0)
    truth = np.array([polygon(a.centres[i, 0], a.yaw[i, 0], a.half_length[i, 0], a.half_width[i, 0]).intersects(other)
                      for i in range(n)])
    assert 0.2 < truth.mean() < 0.8  # both outcomes well represented
    assert np.array_equal(ours, truth)


def test_predicted_boxes_stretch_forward_by_speed_times_gap():
    pred = crossing(10.0, -20.0, 10.0)
    times = np.array([0.0, 0.5, 1.0])
    boxes = predicted_boxes({"car": pred}, {"car": AgentState(4.0, 2.0, 10.0)}, times, 0.05, time_gap_s=0.5)
    # 10 m/s x 0.5 s = 5 m longer, centred 2.5 m ahead of the car's centre (heading +y).
    assert boxes.half_length[0] == pytest.approx([4.5, 4.5, 4.5])
    assert boxes.centres[0, :, 1] == pytest.approx(-20.0 + 10.0 * times + 2.5)


def test_a_manoeuvre_spread_over_modes_is_kept_by_its_summed_probability():
    """Hand-worked: a car going straight (0.90) or turning left into three exits whose paths coincide for the first
    second (0.04 + 0.03 + 0.03; after 1 s b is 0.8 m from a, c 1.9 m from a and 1.1 m from b); with a floor of 0.08
    no turn mode is kept on its own. With modes within 2 m as one manoeuvre the turn (0.10) is, by its likeliest mode
    alone; within 1 m only a and b are one manoeuvre (0.07): below 0.08, above 0.05."""
    t = np.arange(1, 11)[:, None] * 0.1
    straight = np.hstack([10 * t, 0 * t, 0 * t])
    turn_a = np.hstack([8 * t, 6 * t, 0.6 + 0 * t])
    turn_b = turn_a + np.hstack([0 * t, 0.8 * t, 0 * t])  # 0.8 m from turn_a after 1 s
    turn_c = turn_a + np.hstack([0 * t, 1.9 * t, 0 * t])  # 1.9 m
    probabilities = np.array([0.90, 0.04, 0.03, 0.03])
    pred = AgentPrediction("car", np.stack([straight, turn_a, turn_b, turn_c]), probabilities, 0.1)
    times = np.array([0.5, 1.0])
    modes = pred.at_times(times)
    assert kept_modes(modes, pred.probabilities, 0.08).tolist() == [True, False, False, False]
    assert kept_modes(modes, pred.probabilities, 0.08, 2.0).tolist() == [True, True, False, False]
    assert kept_modes(modes, pred.probabilities, 0.08, 1.0).tolist() == [True, False, False, False]
    assert kept_modes(modes, pred.probabilities, 0.05, 1.0).tolist() == [True, True, False, False]
    grouped = PredictedPoses.of({"car": pred}, {}, times, 0.08, manoeuvre_radius_m=2.0)
    np.testing.assert_allclose(grouped.poses[:, -1, :2], [[10.0, 0.0], [8.0, 6.0]])


def test_plan_check_rejects_a_plan_through_a_predicted_box_and_keeps_one_that_waits():
    ctx = context()
    x0 = np.array([0.0, 0.0, 0.0, 0.0, 8.0, 0.0])
    go, _ = follow_reference(x0, np.zeros((1, 80)), ctx.reference, TS, 2.7, 10.0, 0.6, 1.0, -6.0)
    stop, _ = follow_reference(x0, np.full((1, 80), -6.0), ctx.reference, TS, 2.7, 10.0, 0.6, 1.0, -6.0)
    # The car crosses x = 20 m while the go-plan's ego is there (front at 3.6 + 8 t): t in about [1.8, 2.8] s.
    others = predicted_boxes({"car": crossing(20.0, -22.0, 10.0)}, {}, TS * np.arange(81), 0.05, 0.0)
    hits = conflicts(np.vstack([go, stop]), others, EGO)
    first = first_conflict_step(hits)
    assert first[0] < 81 and first[1] == 81
    # Independent check of the go-plan's first conflict with shapely.
    for k in (first[0] - 1, first[0]):
        ego = VehicleBox("e", go[0, k, 0] + 1.35, go[0, k, 1], go[0, k, 2], 0.0, 4.5, 1.8).polygon()
        car = VehicleBox("c", *others.centres[0, k], others.yaw[0, k], 0.0, 4.5, 1.8).polygon()
        assert ego.intersects(car) == (k == first[0])


class Straight:
    """A planner that always drives on with ``acceleration`` (0: at its current speed; the kind of plan the safety
    layer must catch)."""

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


def test_an_unlikely_late_conflict_passes_only_while_the_ego_can_still_stop_for_it():
    """Hand-worked: the ego drives on at 6 m/s (rear axle from x = 0); a mode of probability 0.1 crosses at x = 19
    (north at 10 m/s from y = -25), beside a likelier one far away. The ego's front (+1 m margin) reaches the
    car's near side (18.1 m) with the rear axle at 13.5 m, at 2.25 s, while the car (its box stretched 5 m ahead by
    the 0.5 s time gap) covers the road from 1.65 to 2.65 s: the conflict is at 13.5 m (no reference pose on the
    1 m search grid before it meets the car). Followed for 1 s the plan has the ego at 6 m, 7.5 m short of it, and
    stopping from 6 m/s at 4 m/s^2 takes 4.5 m: the plan passes. Followed for 2 s (12 m: 1.5 m short) it does not;
    nor when the conflict comes before far_after_s (2.5 s), nor when that mode is the car's likeliest, nor without
    a far floor."""

    def status(probabilities, far_after_s, far_floor=0.25):
        pred = AgentPrediction("car", np.stack([crossing(19.0, -25.0, 10.0).trajectories[0],
                                                crossing(200.0, -25.0, 10.0).trajectories[0]]),
                               np.array(probabilities), 0.1)
        config = SafetyConfig(far_probability_floor=far_floor, far_after_s=far_after_s)
        layer = SafetyFilter(Straight(), config, context())
        return layer.plan(np.array([0.0, 0.0, 0.0, 0.0, 6.0]), {"car": pred}, 10.0).meta["safety"]

    assert status([0.1, 0.9], 1.0) == "pass"
    assert status([0.1, 0.9], 2.0) != "pass"
    assert status([0.1, 0.9], 2.5) != "pass"
    assert status([0.2, 0.1], 1.0) != "pass"
    assert status([0.1, 0.9], 1.0, far_floor=0.0) != "pass"


def test_yield_plan_stays_before_the_conflict_point_and_can_stop_there():
    # Ego at 8 m/s with its rear axle at x = 0; a car stands across the road at x = 30 m, so the straight plan
    # drives into it. The first reference pose whose (front-grown) ego box meets the car: front at 30 - 0.9 (car
    # half width) - 1.0 (front margin), rear axle 3.6 m behind; the stop point is stop_margin_m before that.
    ctx = context()
    layer = SafetyFilter(Straight(), SafetyConfig(), ctx)
    pred = {"car": crossing(30.0, 0.0, 0.0)}
    plan = layer.plan(np.array([0.0, 0.0, 0.0, 0.0, 8.0]), pred, 10.0)
    assert plan.status == "yield" and layer.planner.adopted == [plan]
    stop_at = 30.0 - 0.9 - 1.0 - EGO.front_offset - SafetyConfig().stop_margin_m
    assert plan.meta["stop_at"] == pytest.approx(stop_at, abs=1.0)  # 1 m: the conflict search's spacing
    end_theta, end_speed = plan.states[-1, 5], plan.states[-1, 4]
    assert end_theta <= plan.meta["stop_at"] + 1e-6
    assert end_speed**2 <= 2 * SafetyConfig().comfortable_decel * (plan.meta["stop_at"] - end_theta) + 1e-6
    # Independent: the ego's front never reaches the car's box (x = 29.1 m) along the plan.
    assert (plan.states[:, 0] + EGO.front_offset).max() < 29.1


@pytest.mark.parametrize("approach_accel", [0.0, 1.0])
def test_a_slow_yielding_ego_rolls_up_to_the_stop_point_instead_of_creeping(approach_accel):
    """A car stands across the road at x = 30 m; the ego rolls at 1.6 m/s 8.5 m before the stop point. Without the
    approach the best fallback holds its speed (6.4 m in the 4 s horizon; the constant deceleration that stops at the
    point, 0.15 m/s^2, would take 2 d / v0 = 10.6 s; any acceleration could not stop in time): it creeps. The approach (1 m/s^2 up, 2 m/s^2 down) reaches the point and stands after
    (3.49 - 1.6) / 1 + 3.49 / 2 = 3.6 s (peak speed sqrt((2 a b d + b v0^2) / (a + b)) = 3.49 m/s)."""
    config = SafetyConfig(approach_accel=approach_accel, approach_decel=2.0)
    layer = SafetyFilter(Straight(acceleration=1.0), config, context())  # its plan reaches the car
    stop_at = 30.0 - 0.9 - 1.0 - EGO.front_offset - config.stop_margin_m  # as in the test above
    start = round(stop_at) - 8.5
    plan = layer.plan(np.array([start, 0.0, 0.0, 0.0, 1.6]), {"car": crossing(30.0, 0.0, 0.0)}, 10.0)
    assert plan.status == "yield"
    room = plan.meta["stop_at"] - start
    travelled, end_speed = plan.states[-1, 5] - start, plan.states[-1, 4]
    assert plan.states[:, 5].max() <= plan.meta["stop_at"] + 0.05
    if approach_accel:
        assert travelled == pytest.approx(room, abs=0.05) and end_speed == pytest.approx(0.0, abs=1e-6)
        assert plan.states[:, 4].max() == pytest.approx(np.sqrt((4 * room + 2 * 1.6**2) / 3), abs=0.06)
    else:
        assert travelled <= 1.6 * 4.0 + 1e-6 and end_speed <= 1.6 + 1e-6


@pytest.mark.parametrize("standoff", [0.5, 2.0])
def test_stop_goes_to_the_junction_entry_when_the_conflict_is_inside_it(standoff):
    ctx = context(junctions=[(28.0, 40.0)])
    layer = SafetyFilter(Straight(), SafetyConfig(junction_standoff_m=standoff), ctx)
    plan = layer.plan(np.array([0.0, 0.0, 0.0, 0.0, 8.0]), {"car": crossing(34.0, 0.0, 0.0)}, 10.0)
    assert plan.status == "yield"
    # The car stands inside the junction (28-40 m): the stop point moves to the front bumper `standoff` before entry.
    assert plan.meta["stop_at"] == pytest.approx(28.0 - standoff - EGO.front_offset)
    assert (plan.states[:, 0] + EGO.front_offset).max() <= 28.0 - standoff + 0.05


def test_mpcc_with_safety_yields_to_a_crossing_car_then_reaches_the_goal():
    """The closed loop: MPCC + safety layer with a bicycle plant; a car with right of way crosses the ego's road
    at x = 40 m at 10 m/s, timed to arrive with the ego. Predictions: the car's true constant-velocity future."""
    ctx = context()
    planner = SafetyFilter(MPCCPlanner(MPCCConfig(q_c=10.0, q_r=300.0, risk=RiskFieldConfig(a=4.0, time_gap_s=0.0)), ctx), SafetyConfig(), ctx)
    planner.reset()
    ego = np.array([0.0, 0.0, 0.0, 0.0, 8.0])
    car_y0, car_v = -40.0, 10.0  # reaches the ego's lane (y = 0) at t = 4 s; the ego at 8 m/s would be at x = 32+
    gaps, statuses, front_at_crossing = [], [], None
    for k in range(200):
        t = k * TS
        car = VehicleBox("car", 40.0, car_y0 + car_v * t, np.pi / 2, car_v, 4.5, 1.8)
        pred = {"car": crossing(40.0, car.y, car_v)}
        plan = planner.plan(ego, pred, 10.0, {"car": AgentState(4.5, 1.8, car_v)})
        statuses.append(plan.status)
        ego = rk4_step(ego, np.clip(plan.controls[0, :2], [-1.0, -6.0], [1.0, 3.0]), TS, 2.7)
        ego[4] = max(ego[4], 0.0)
        box = VehicleBox("ego", ego[0] + 1.35 * np.cos(ego[2]), ego[1] + 1.35 * np.sin(ego[2]), ego[2], 0.0, 4.5, 1.8)
        gaps.append(shapely.distance(box.polygon(), car.polygon()))
        if front_at_crossing is None and ego[0] + EGO.front_offset >= 40.0 - 0.9:
            front_at_crossing = t + TS
        if ego[0] > 60.0:
            break
    assert min(gaps) > 0.3  # never touched (independent polygon distance)
    assert "yield" in statuses  # the layer had to act ...
    # ... and the ego let the car go first: its front reached the car's path only after the car's rear had left
    # the ego's lane (y = car_y0 + v t - 2.25 > 0.9).
    assert front_at_crossing > (0.9 + 2.25 - car_y0) / car_v
    assert ego[0] > 60.0  # then drove on past the crossing


def test_a_vehicle_found_waiting_for_the_ego_stays_standing_until_it_moves():
    """Mutual waiting: a car stands at its stop line beside the ego's road (x = 6 m, 6 m to the right) but is
    predicted to cross it at 5 m/s; the standing ego yields. Once both have stood 2 s the car counts as standing,
    and it must keep counting so while the ego drives off (otherwise the ego's first metre brings the car's crossing
    mode back and it stops again: the creeping deadlock). When the car moves, its prediction is checked again."""
    ctx = context()
    layer = SafetyFilter(Straight(acceleration=2.0), SafetyConfig(), ctx)
    layer.reset()
    ego = np.array([0.0, 0.0, 0.0, 0.0, 0.0])
    pred = {"car": crossing(6.0, -6.0, 5.0)}
    statuses, speeds = [], []
    for _ in range(60):
        plan = layer.plan(ego, pred, 10.0, {"car": AgentState(4.5, 1.8, 0.0)})
        statuses.append(plan.meta.get("safety"))
        ego = rk4_step(ego, np.clip(plan.controls[0, :2], [-1.0, -6.0], [1.0, 3.0]), TS, 2.7)
        ego[4] = max(ego[4], 0.0)
        speeds.append(ego[4])
    limit = int(round(SafetyConfig().standing_after_s / TS))
    first_pass = statuses.index("pass")
    assert statuses[0] == "yield" and limit - 1 <= first_pass <= limit + 1  # waited the 2 s, no longer
    assert set(statuses[first_pass:]) == {"pass"}  # then drove on without stopping again ...
    assert min(speeds[first_pass + 5:]) > 0.3 and ego[0] > 0.5  # ... and really moved
    # The car moves again: its crossing mode is checked again and the accelerating plan is replaced.
    plan = layer.plan(ego, pred, 10.0, {"car": AgentState(4.5, 1.8, 1.0)})
    assert plan.meta["safety"] != "pass"


@pytest.mark.parametrize("crawl_speed, expected", [(0.0, "commit"), (2.5, "yield")])
def test_a_crawling_yielding_ego_stops_instead_of_committing(crawl_speed, expected):
    """The creeping failure: a yielding ego at 1.5 m/s, a car crossing 1.6 m ahead of its front bumper (x = 5.2 m)
    from y = -20 m at 8 m/s. The grown ego box touches the car's path where the ego stands, so standing is not clear
    of the stretched boxes while accelerating through is: without the crawl rule the layer commits. With it, the ego
    stops (standing touches no bare box) and its front never enters the car's path."""
    layer = SafetyFilter(Straight(acceleration=2.0), SafetyConfig(crawl_speed=crawl_speed), context())
    layer._yielding, layer._held = True, SafetyConfig().replan_while_yielding_steps  # yielding, planner consulted
    plan = layer.plan(np.array([0.0, 0.0, 0.0, 0.0, 1.5]), {"car": crossing(5.2, -20.0, 8.0)}, 10.0,
                      {"car": AgentState(4.5, 1.8, 8.0)})
    assert plan.status == expected
    if expected == "yield":
        assert plan.states[-1, 4] == pytest.approx(0.0, abs=1e-6)
        # Independent: the front bumper stays clear of the car's box (x >= 5.2 - 0.9 m); braking at -6 m/s^2
        # from 1.5 m/s takes 1.5^2 / 12 = 0.19 m.
        assert (plan.states[:, 0] + EGO.front_offset).max() == pytest.approx(EGO.front_offset + 1.5**2 / 12, abs=0.02)
        assert (plan.states[:, 0] + EGO.front_offset).max() < 5.2 - 0.9


@pytest.mark.parametrize("constant_velocity_mode", [False, True])
def test_the_constant_velocity_mode_catches_a_car_forecast_to_yield_that_does_not(constant_velocity_mode):
    """The rule-breaker: a car 22 m south of the ego's road, driving north at 10 m/s, forecast to brake to a stop
    8 m short of it (the one mode a learned predictor may give it). Against the forecast alone the ego's plan (8 m/s
    straight on) passes; with the constant-velocity mode the car is also checked driving on, crossing x = 20 m at
    y = 0 at t = 2.2 s where the plan's ego is (front at 3.6 + 8 t = 21.2 m), so the plan is replaced by one whose
    boxes stay clear of the car driving on (checked with shapely at every step)."""
    t = 0.1 * np.arange(1, 61)
    y = np.minimum(-22.0 + 10.0 * t - 0.5 * (100 / 28) * t**2, -8.0)  # 10 m/s to 0 over 14 m
    y[t > 2.8] = -8.0
    yields = AgentPrediction("car", np.stack([np.full_like(t, 20.0), y, np.full_like(t, np.pi / 2)], axis=1)[None],
                             np.ones(1), 0.1)
    observed = {"car": AgentState(4.5, 1.8, 10.0, 20.0, -22.0, np.pi / 2)}
    layer = SafetyFilter(Straight(), SafetyConfig(constant_velocity_mode=constant_velocity_mode), context())
    plan = layer.plan(np.array([0.0, 0.0, 0.0, 0.0, 8.0]), {"car": yields}, 10.0, observed)
    assert (plan.meta["safety"] == "pass") == (not constant_velocity_mode)
    if constant_velocity_mode:
        times = TS * np.arange(61)  # the checked horizon's first 3 s
        states = plan.states_at(times, TS)
        for k, tk in enumerate(times):
            ego = VehicleBox("e", states[k, 0] + 1.35, states[k, 1], states[k, 2], 0.0, 4.5, 1.8).polygon()
            car = VehicleBox("c", 20.0, -22.0 + 10.0 * tk, np.pi / 2, 0.0, 4.5, 1.8).polygon()
            assert not ego.intersects(car), tk


@pytest.mark.parametrize("standing_conflicts_pass", [False, True])
def test_a_forecast_that_meets_the_ego_standing_still_does_not_veto_moving_when_asked(standing_conflicts_pass):
    """A car beside the ego's lane forecast 0.2 m into it (a corner-cutting mode: centre at y = 1.9 m, the ego box
    reaches 0.9 + 0.3 m, the car's 0.9 m) driving on at the ego's speed: it meets the ego whether the ego stands or
    drives, from the first stage. By default it rejects the plan; with ``standing_conflicts_pass`` the plan passes.
    A car crossing 30 m ahead, which the standing ego never meets, still rejects the plan either way."""
    t = 0.1 * np.arange(1, 61)
    beside = AgentPrediction("beside", np.stack([2.0 + 8.0 * t, np.full_like(t, 1.9), np.zeros_like(t)], axis=1)[None],
                             np.ones(1), 0.1)
    config = SafetyConfig(standing_conflicts_pass=standing_conflicts_pass)
    ego = np.array([0.0, 0.0, 0.0, 0.0, 8.0])
    plan = SafetyFilter(Straight(), config, context()).plan(ego, {"beside": beside}, 10.0)
    assert (plan.meta["safety"] == "pass") == standing_conflicts_pass
    crossing_car = {"beside": beside, "car": crossing(30.0, 0.0, 0.0)}
    plan = SafetyFilter(Straight(), config, context()).plan(ego, crossing_car, 10.0)
    assert plan.meta["safety"] != "pass" and plan.states[:, 0].max() + EGO.front_offset < 29.1


def test_a_slow_ego_that_cannot_avoid_contact_brakes_to_a_stand():
    """Nothing avoids contact within the horizon: a car converges on the ego's side from its rear left (heading
    -60 deg, 5 m/s, through the ego's box centre at 1.5 s) and a car stands 8 m ahead of its front bumper. Creeping
    forward meets the standing car later than standing meets the converging one, so "latest first contact" drove
    the slow ego into the standing car (at fault: the left-turn creep of tuning seed 1881). A slow ego brakes to a
    stand instead: it is hit, not hitting, and its front never nears the standing car."""
    t = 0.1 * np.arange(1, 61)
    heading = -np.pi / 3
    x0, y0 = 1.35 - 5.0 * 1.5 * np.cos(heading), -5.0 * 1.5 * np.sin(heading)
    converging = np.stack([x0 + 5.0 * t * np.cos(heading), y0 + 5.0 * t * np.sin(heading),
                           np.full_like(t, heading)], axis=1)
    standing = np.stack([np.full_like(t, 3.6 + 8.0 + 2.25), np.zeros_like(t), np.zeros_like(t)], axis=1)
    pred = {"converging": AgentPrediction("converging", converging[None], np.ones(1), 0.1),
            "standing": AgentPrediction("standing", standing[None], np.ones(1), 0.1)}
    layer = SafetyFilter(Straight(acceleration=2.0), SafetyConfig(), context())
    layer._yielding, layer._held = True, SafetyConfig().replan_while_yielding_steps
    plan = layer.plan(np.array([0.0, 0.0, 0.0, 0.0, 0.5]), pred, 10.0)
    assert plan.status == "unsafe"
    assert plan.states[-1, 4] == pytest.approx(0.0, abs=1e-6)
    assert plan.states[:, 0].max() == pytest.approx(0.5**2 / 12, abs=0.02)  # braking at 6 m/s^2 from 0.5 m/s
