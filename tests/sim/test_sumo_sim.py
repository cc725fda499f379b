"""SumoSimulation in real SUMO: conventions, ego placement, traffic behaviour, determinism, goal and collisions."""

from __future__ import annotations

import libsumo
import numpy as np
import pytest

from riskplan.geometry import wrap_angle
from riskplan.sim.scenario import load_scenario
from riskplan.sim.sumo_sim import SumoSimulation
from riskplan.sim.traffic import draw_traffic

BRAKE = np.array([0.0, -3.0])


def single_vehicle(**group):
    """Overrides for a scenario with one traffic group of one vehicle."""
    base = {"name": "car", "routes": [{"edges": ["W2C", "C2E"]}], "speed": [12.0, 12.0]}
    return {"traffic": [base | group]}


def test_ego_starts_where_the_spec_says_and_sumo_reports_our_placement():
    spec = load_scenario("left_turn", overrides={"traffic": [], "ego": {"pos": -15.0, "speed": 0.0}})
    with SumoSimulation(spec, seed=0) as sim:
        x, y, yaw, delta, v = sim.ego_state
        # S2C_0 runs north along x = 1.75 and ends at y = -7.5; front bumper 15 m before, rear axle 3.6 m behind it.
        assert (x, y, yaw, delta, v) == pytest.approx((1.75, -7.5 - 15.0 - 3.6, np.pi / 2, 0.0, 0.0))
        assert sim.progress() == pytest.approx(5.0, abs=0.5)  # reference starts 5 m behind the rear axle
        rng = np.random.default_rng(0)
        for _ in range(60):  # wiggle: accelerate and steer both ways
            sim.step(np.array([rng.uniform(-0.5, 0.5), 2.0]))
            x, y, yaw, _, _ = sim.ego_state
            front = np.array([x, y]) + 3.6 * np.array([np.cos(yaw), np.sin(yaw)])
            assert libsumo.vehicle.getPosition("ego") == pytest.approx(tuple(front), abs=1e-6)
            angle_error = (libsumo.vehicle.getAngle("ego") - (90.0 - np.degrees(yaw)) + 180.0) % 360.0 - 180.0
            assert angle_error == pytest.approx(0.0, abs=1e-6)
        box = sim.ego_box()
        assert (box.x, box.y) == pytest.approx((x + 1.35 * np.cos(yaw), y + 1.35 * np.sin(yaw)))
        assert libsumo.vehicle.getSpeed("ego") == pytest.approx(sim.ego_state[4], abs=1e-6)


def test_controls_are_clipped_and_braking_never_reverses():
    spec = load_scenario("merge", overrides={"traffic": []})
    with SumoSimulation(spec, seed=0) as sim:
        start = sim.ego_state
        for _ in range(40):
            sim.step(np.array([5.0, -50.0]))
        state = sim.ego_state
        assert state[:2] == pytest.approx(start[:2], abs=1e-9)  # standing car stays put under braking
        assert state[3] == pytest.approx(spec.ego.max_steer)  # steering saturates at its bound
        sim.step(np.array([0.0, 50.0]))
        assert sim.ego_state[4] == pytest.approx(spec.ego.max_accel * sim.dt)


@pytest.mark.parametrize("name", ["left_turn", "merge"])
def test_standing_ego_sees_traffic_appear_and_move(name):
    spec = load_scenario(name)
    with SumoSimulation(spec, seed=3) as sim:
        first_seen: dict[str, np.ndarray] = {}
        for _ in range(80):  # 4 s
            result = sim.step(BRAKE)
            assert result.collision is None and not result.reached_goal
            for b in sim.vehicles():
                first_seen.setdefault(b.id, np.array([b.x, b.y]))
        now = {b.id: np.array([b.x, b.y]) for b in sim.vehicles()}
        assert sim.t == pytest.approx(4.0)
        assert len(first_seen) == len(sim.traffic)
        moved = [np.linalg.norm(now[k] - first_seen[k]) for k in now]
        assert min(moved) > 5.0
        # Box centres sit on straight lanes' centerlines (inside the curve on turns), headings follow the lane.
        for b in sim.vehicles():
            match = sim.lane_graph.nearest_lane(b.x, b.y, b.yaw, max_distance=1.5)
            on_turn = sim.lane_graph[match.lane_id].is_junction or match.s < b.length / 2  # body still in a turn
            assert match.distance < (1.0 if on_turn else 0.01) and match.heading_error < 0.2


def test_scene_tracks_are_box_centres_with_consistent_motion():
    spec = load_scenario("merge")
    with SumoSimulation(spec, seed=1) as sim:
        for _ in range(70):
            sim.step(BRAKE)
        scene = sim.scene(history_s=3.0)
        boxes = {b.id: b for b in sim.vehicles()}
        assert scene.ego_id == "ego" and set(scene.agents) == set(boxes) | {"ego"}
        assert scene.t == pytest.approx(3.5) and scene.lane_graph is sim.lane_graph
        for vid, track in scene.others().items():
            assert track.times[0] >= scene.t - 3.0 - 1e-9 and track.times[-1] == pytest.approx(scene.t)
            assert np.all(np.diff(track.times) > 0)
            x, y, yaw, v = track.current[:4]
            b = boxes[vid]
            assert (x, y, yaw, v) == pytest.approx((b.x, b.y, b.yaw, b.v))
            # Independent check of the SUMO conversions: displacement per step matches speed along heading.
            if len(track.times) > 5 and v > 1.0:
                step = (track.states[-1, :2] - track.states[-2, :2]) / sim.dt
                heading = np.array([np.cos(yaw), np.sin(yaw)])
                assert step == pytest.approx(v * heading, abs=0.3)
        ego = scene.agents["ego"]
        assert ego.current[:2] == pytest.approx((sim.ego_box().x, sim.ego_box().y))
        assert len(ego.times) == 61  # 3 s at 0.05 s, both ends included


def states_after(spec, seed, steps=60):
    with SumoSimulation(spec, seed) as sim:
        for _ in range(steps):
            sim.step(BRAKE)
        return {b.id: (b.x, b.y, b.yaw, b.v) for b in sim.vehicles()}


def test_same_seed_same_traffic_and_different_seeds_differ():
    spec = load_scenario("left_turn")
    first, again = states_after(spec, 7), states_after(spec, 7)
    assert first == again and first
    other = states_after(spec, 8)
    assert other != first
    assert draw_traffic(spec, 7) == draw_traffic(spec, 7) != draw_traffic(spec, 8)


def test_drawn_behaviour_follows_the_probabilities():
    spec = load_scenario("left_turn")
    drawn = [v for seed in range(300) for v in draw_traffic(spec, seed)]
    assert np.mean([v.ignores_leader for v in drawn]) == pytest.approx(0.5, abs=0.05)
    assert all(v.ignores_right_of_way for v in drawn)
    oncoming = [v for v in drawn if v.group == "oncoming"]
    assert np.mean([v.edges == ("N2C", "C2S") for v in oncoming]) == pytest.approx(0.6, abs=0.08)
    assert all(10.5 <= v.speed <= 13.5 and 37.0 <= v.depart_pos <= 50.0 for v in oncoming)


def test_one_simulation_at_a_time_and_reopening_works():
    spec = load_scenario("merge", overrides={"traffic": []})
    sim = SumoSimulation(spec, seed=0)
    with pytest.raises(RuntimeError, match="still open"):
        SumoSimulation(spec, seed=1)
    sim.close()
    sim.close()  # idempotent
    with SumoSimulation(spec, seed=1) as again:
        assert again.step(BRAKE).t == pytest.approx(0.05)


@pytest.mark.slow
def test_driving_the_route_reaches_the_goal_at_the_goal_distance(pursuit):
    spec = load_scenario("left_turn", overrides={"traffic": [], "time_limit": 15.0, "ego": {"pos": -15.0}})
    with SumoSimulation(spec, seed=0) as sim:
        stop_line = 5.0 + 3.6 + 15.0  # rear axle's theta + front overhang + distance to the stop line
        assert sim.speed_limit(stop_line - 0.3) == 10.0  # 13.89 m/s lane capped by the ego's 10 m/s
        assert sim.speed_limit(stop_line + 0.3) == pytest.approx(sim.lane_graph[":C_8_0"].speed_limit)
        assert list(sim.speed_limit(np.array([0.0, stop_line + 1.0]))) == [10.0, sim.lane_graph[":C_8_0"].speed_limit]
        while not (result := sim.step(pursuit(sim, 8.0))).done:
            pass
        assert result.reached_goal and result.collision is None and not result.timed_out
        x, y = sim.ego_state[:2]
        s, lateral = sim.lane_graph["C2W_0"].project(x, y)
        assert s == pytest.approx(spec.goal.distance, abs=0.4) and lateral < 1.0  # pure pursuit cuts the corner
        assert float(wrap_angle(sim.ego_state[2] - np.pi)) == pytest.approx(0.0, abs=0.1)  # heading west


def test_time_limit_ends_the_episode():
    spec = load_scenario("merge", overrides={"traffic": [], "time_limit": 1.0})
    with SumoSimulation(spec, seed=0) as sim:
        results = [sim.step(BRAKE) for _ in range(20)]
        assert not any(r.timed_out for r in results[:-1]) and results[-1].timed_out and results[-1].done


def ego_on_main_road(**group):
    """Ego standing on the main road 5 m before the junction, one vehicle coming from behind at 12 m/s."""
    overrides = single_vehicle(depart_pos=[100.0, 100.0], **group)
    overrides["ego"] = {"lane": "W2C_0", "pos": -5.0}
    return load_scenario("merge", overrides=overrides)


def test_traffic_stops_behind_the_ego():
    spec = ego_on_main_road(p_ignore_leader=1.0)  # ignoring leaders means other traffic, not the ego
    with SumoSimulation(spec, seed=0) as sim:
        for _ in range(240):
            assert sim.step(BRAKE).collision is None
        (car,) = sim.vehicles()
        assert car.v < 0.1
        gap = (sim.ego_box().x - sim.ego_length / 2) - (car.x + car.length / 2)
        assert 0.5 < gap < 2 * spec.vehicle_type.min_gap + 1.0


def test_aggressive_vehicle_runs_into_the_standing_ego():
    spec = ego_on_main_road(aggressive=True)
    with SumoSimulation(spec, seed=0) as sim:
        while not (result := sim.step(BRAKE)).done:
            pass
    hit = result.collision
    assert hit is not None and hit.other_id == "car.0" and hit.other_moving and not hit.ego_moving
    # Car front at 100 m (departs at t = 0, 12 m/s) meets the ego's rear at 192.5 - 5 - 4.5 = 183 m: t = 83 / 12.
    assert result.t == pytest.approx(83.0 / 12.0, abs=0.1)
    assert hit.x == pytest.approx(-200.0 + 183.0, abs=1.0) and hit.y == pytest.approx(-1.75, abs=0.3)


@pytest.mark.parametrize("p_ignore, passes", [(0.0, False), (1.0, True)])
def test_leader_ignoring_vehicle_drives_through_a_slow_leader(p_ignore, passes):
    slow = {"name": "slow", "routes": [{"edges": ["W2C", "C2E"]}], "speed": [4.0, 4.0], "depart_pos": [60.0, 60.0],
            "p_ignore_leader": 0.0}
    fast = {"name": "fast", "routes": [{"edges": ["W2C", "C2E"]}], "speed": [12.0, 12.0], "depart_pos": [20.0, 20.0],
            "p_ignore_leader": p_ignore}
    spec = load_scenario("merge", overrides={"traffic": [slow, fast]})
    with SumoSimulation(spec, seed=0) as sim:  # the ego stands on the minor road, far from both
        for _ in range(160):
            sim.step(BRAKE)
        x = {b.id: b.x for b in sim.vehicles()}
    assert bool(x["fast.0"] > x["slow.0"]) is passes


@pytest.mark.parametrize("p_ignore", [0.0, 1.0])
def test_ignoring_right_of_way_crosses_before_the_priority_vehicle(p_ignore):
    """East (minor road) and north (priority road) cars, both 9 m/s, reach the junction 0.3 s apart, the minor
    one first. Respecting right of way it stops for the other; ignoring it, it crosses at full speed first."""
    minor = {"name": "minor", "routes": [{"edges": ["E2C", "C2W"]}], "speed": [9.0, 9.0], "depart_pos": [50.0, 50.0],
             "p_ignore_leader": 0.0, "p_ignore_right_of_way": p_ignore}
    major = {"name": "major", "routes": [{"edges": ["N2C", "C2S"]}], "speed": [9.0, 9.0], "depart_pos": [47.5, 47.5],
             "p_ignore_leader": 0.0, "p_ignore_right_of_way": 0.0}
    spec = load_scenario("left_turn", overrides={"traffic": [minor, major], "ego": {"pos": -40.0, "speed": 0.0}})
    with SumoSimulation(spec, seed=0) as sim:
        slowest, first_in = np.inf, None
        for _ in range(100):
            sim.step(BRAKE)
            boxes = {b.id: b for b in sim.vehicles()}
            slowest = min(slowest, boxes["minor.0"].v) if "minor.0" in boxes else slowest
            inside = [k for k, b in boxes.items() if abs(b.x) < 4.0 and abs(b.y) < 4.0]
            first_in = first_in or (inside[0] if inside else None)
    if p_ignore:
        assert first_in == "minor.0" and slowest == pytest.approx(9.0, abs=0.1)
    else:
        assert first_in == "major.0" and slowest < 0.5


def test_every_scheduled_vehicle_insertion_is_recorded_and_a_late_one_is_flagged():
    """Two cars due at the same spot at the same time: SUMO can insert only the first then; the second waits until
    the first has moved at least its own length away (the insertion checks for overlap: 4.5 m at 8 m/s, 0.56 s)."""
    traffic = [{"name": "pair", "count": 2, "routes": [{"edges": ["E2C", "C2W"], "probability": 1.0}],
                "depart_time": [0.0, 0.0], "depart_pos": [20.0, 20.0], "spacing": [0.0, 0.0], "speed": [8.0, 8.0]}]
    spec = load_scenario("left_turn", {"traffic": traffic})
    with SumoSimulation(spec, 3) as sim:
        sim.step(np.zeros(2))
        assert [i.vehicle_id for i in sim.insertions()] == ["pair.0"]  # pair.1 is not yet overdue
        for _ in range(59):
            sim.step(np.zeros(2))
        first, second = sim.insertions()
    assert (first.vehicle_id, first.inserted_s, first.as_specified) == ("pair.0", 0.0, True)
    assert second.vehicle_id == "pair.1" and second.inserted_s >= 4.5 / 8.0 and not second.as_specified
    assert "never" not in second.describe() and "due 0.00 s" in second.describe()


def test_a_platoon_departing_together_is_inserted_as_specified():
    """merge_dense seed 3 starts five main-road cars 15-25 m apart at 8-11 m/s: SUMO's default insertion checks
    (safe gap at the depart speed) held most of them back 0.75-1 s; the scenario's traffic checks only for
    overlap, so every car is on the road at its depart time, where the scenario puts it."""
    with SumoSimulation(load_scenario("merge_dense"), 3) as sim:
        for _ in range(30):
            sim.step(np.zeros(2))
        due = sim.insertions()
        assert len(due) >= 10 and all(i.inserted_s == i.due_s == 0.0 for i in due if i.due_s == 0.0)
        assert all(i.as_specified for i in due)
