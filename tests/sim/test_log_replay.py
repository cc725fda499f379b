"""The log-replay world on a recording the test writes (``log_fixture``): the expert ego reproduces the log exactly
in both worlds; a reactive car brakes for an ego standing in its path where the non-reactive one runs into it."""

from __future__ import annotations

import numpy as np
import pytest
from log_fixture import LENGTH, LOC, logged_xy, make_root

from riskplan.data.interaction import lane_of_point, load_recording
from riskplan.data.recording import Recording, Track
from riskplan.errors import UserError
from riskplan.maps.lane_graph import Lane, LaneGraph
from riskplan.sim.log_replay import LogReplayWorld
from riskplan.sim.log_scenario import LogScenario, ego_route
from riskplan.sim.traffic import EGO_ID


@pytest.fixture(scope="module")
def recording(tmp_path_factory):
    return load_recording(make_root(tmp_path_factory.mktemp("log")), LOC, "000")


def scenario(start_s: float = 2.0, duration_s: float = 8.0) -> LogScenario:
    return LogScenario(location=LOC, recording="000", ego_id="1", start_s=start_s, duration_s=duration_s)


@pytest.mark.parametrize("mode", ["non_reactive", "reactive"])
def test_expert_ego_reproduces_the_log(recording, mode):
    world = LogReplayWorld(recording, scenario(), mode=mode, ego_controller="log")
    assert world.ego_route == ["101", "102"]
    result = None
    while result is None or not result.done:
        t = 2.0 + world.t
        boxes = {b.id: b for b in world.vehicles()}
        assert sorted(boxes) == ["2", "3"]
        for tid, box in boxes.items():
            assert (box.x, box.y) == pytest.approx(logged_xy(int(tid), t), abs=1e-6)
        ego = world.ego_box()
        assert (ego.x, ego.y, ego.v) == pytest.approx((*logged_xy(1, t), 10.0), abs=1e-6)
        result = world.step(np.array([0.0, -5.0]))  # ignored: the log drives the ego
    assert result.collision is None and result.reached_goal
    assert result.t == pytest.approx(8.0)


def test_predictor_sees_only_the_past(recording):
    world = LogReplayWorld(recording, scenario(), ego_controller="log")
    for _ in range(10):
        world.step(np.zeros(2))
    scene = world.scene(history_s=2.0)
    assert scene.ego_id == EGO_ID and set(scene.agents) == {EGO_ID, "2", "3"}
    track = scene.agents["3"]
    assert track.times[0] == pytest.approx(0.5 - 2.0) and track.times[-1] == pytest.approx(0.5)
    assert len(track.times) == 41  # every 0.05 s from 2 s ago up to now, the log before the start included
    assert track.states[0, 0] == pytest.approx(logged_xy(3, 2.0 + 0.5 - 2.0)[0], abs=1e-6)


def _stop_and_wait(world: LogReplayWorld, steps: int = 160):
    """The planner-driven ego brakes as hard as it may and stands; returns the step results."""
    results = []
    for _ in range(steps):
        results.append(world.step(np.array([0.0, -10.0])))
        if results[-1].collision is not None:
            break
    return results


def test_reactive_car_brakes_for_a_standing_ego(recording):
    world = LogReplayWorld(recording, scenario(start_s=0.0), mode="reactive")
    results = _stop_and_wait(world)
    assert all(r.collision is None for r in results)
    ego, boxes = world.ego_box(), {b.id: b for b in world.vehicles()}
    follower = boxes["3"]
    assert ego.v == 0.0 and follower.v < 0.2  # creeping up to IDM's minimum gap behind the ego
    gap = ego.x - follower.x - LENGTH
    assert 1.0 <= gap < 2.0  # IDM's 1 m minimum gap (reached from above)
    assert (boxes["2"].x, boxes["2"].y) == pytest.approx(logged_xy(2, world.t), abs=1e-6)  # never blocked


def test_non_reactive_car_runs_into_a_standing_ego(recording):
    world = LogReplayWorld(recording, scenario(start_s=0.0), mode="non_reactive")
    hit = _stop_and_wait(world)[-1].collision
    assert hit is not None and hit.other_id == "3"
    assert hit.kind == "ego_stopped" and hit.at_fault is False
    # car 3's front (25 m behind at 10 m/s) reaches the standing ego's rear: the ego stopped after 10/6 s
    ego_rear = 50.0 + 10.0 ** 2 / (2 * 6.0) - LENGTH / 2  # relative; 6 m/s^2 is the ego's hardest braking
    t_hit = (ego_rear - LENGTH / 2 - 25.0) / 10.0
    assert world.t == pytest.approx(t_hit, abs=0.1)


def test_route_takes_the_branch_the_log_drove():
    """Lanes ``s`` (straight on) and ``l`` (45 degrees left) both leave the end of ``a`` at (10, 0). The car's first
    pose there, (10.2, 0.1) heading 0.6 rad, lies 0.07 m from ``l`` (0.19 rad off) and 0.1 m from ``s`` (0.6 rad
    off): it matches ``l``; then it drives straight on along y = 0, on ``s`` only."""
    a = Lane(id="a", centerline=np.array([[0.0, 0.0], [10.0, 0.0]]), successors=["s", "l"])
    s = Lane(id="s", centerline=np.array([[10.0, 0.0], [40.0, 0.0]]))
    left = Lane(id="l", centerline=np.array([[10.0, 0.0], [20.0, 10.0]]))
    graph = LaneGraph([a, s, left])
    states = np.zeros((21, 6))
    states[:, 0], states[:, 3] = 10.2 + np.arange(21), 10.0
    states[0, 1:3] = 0.1, 0.6
    assert lane_of_point(graph, *states[0, :3]) == "l"
    assert ego_route(graph, Track("9", states, np.ones(21, bool)), 0, 20) == ["s"]


def test_a_route_that_misses_the_log_is_a_user_error():
    """Lane ``a`` runs east from (0, 0) to (10, 0) and nothing follows it; the car drives east to (10, 0) and then
    20 m north: it gets 10 m along a's centreline (the last point projects on a's end), but it drove 30 m."""
    graph = LaneGraph([Lane(id="a", centerline=np.array([[0.0, 0.0], [10.0, 0.0]]))])
    xy = np.r_[np.c_[np.arange(0.0, 10.0), np.zeros(10)], np.c_[np.full(21, 10.0), np.arange(0.0, 21.0)]]
    states = np.zeros((len(xy), 6))
    states[:, :2], states[:, 3] = xy, 10.0
    states[10:, 2] = np.pi / 2
    recording = Recording("r", "test", 0.1, graph, {"9": Track("9", states, np.ones(len(xy), bool))})
    with pytest.raises(UserError, match="misses part of the path"):
        LogReplayWorld(recording, LogScenario(location="x", recording="r", ego_id="9", start_s=0.0, duration_s=3.0))


def test_reactive_car_rejoins_its_log_where_it_catches_up_with_it():
    """One lane east along y = 0. The ego's log: 10 m/s from x = 50. Car 3's log: 10 m/s from x = 25 until t = 8 s
    (x = 105), then 2.5 m/s^2 braking to a stop at x = 125 (t = 12 s), standing there after. The ego brakes to a stop
    in car 3's way, waits until t = 4 s and drives off at 2 m/s^2 up to 12 m/s: car 3 leaves its log for IDM behind
    the ego, falls behind its log, follows it under IDM up to where the log stands, and is back on its log from the
    step it gets there (its box exactly the logged one), never having passed it."""
    times = np.arange(401) * 0.1
    tau = np.clip(times - 8.0, 0.0, 4.0)
    car_x = np.where(times <= 8.0, 25.0 + 10.0 * times, 105.0 + 10.0 * tau - 1.25 * tau**2)
    car_v = np.where(times <= 8.0, 10.0, 10.0 - 2.5 * tau)

    def track(tid: str, x: np.ndarray, v: np.ndarray) -> Track:
        states = np.zeros((len(times), 6))
        states[:, 0], states[:, 3] = x, v
        states[1:, 4] = np.diff(v) / 0.1
        return Track(tid, states, np.ones(len(times), bool))

    graph = LaneGraph([Lane(id="a", centerline=np.array([[0.0, 0.0], [600.0, 0.0]]))])
    tracks = {"1": track("1", 50.0 + 10.0 * times, np.full(len(times), 10.0)), "3": track("3", car_x, car_v)}
    world = LogReplayWorld(Recording("r", "test", 0.1, graph, tracks),
                           LogScenario(location="x", recording="r", ego_id="1", start_s=0.0, duration_s=30.0),
                           mode="reactive")
    xs, logged, speeds = [], [], []
    while world.t < 25.0:
        v = world.ego_state[4]
        accel = -6.0 if world.t < 4.0 else (2.0 if v < 12.0 else 0.0)
        assert world.step(np.array([0.0, accel])).collision is None
        car = {b.id: b for b in world.vehicles()}["3"]
        xs.append(car.x)
        speeds.append(car.v)
        logged.append(float(np.interp(world.t, times, car_x)))
    off = np.abs(np.array(xs) - np.array(logged)) > 1e-6
    left = int(np.argmax(off))
    back = left + int(np.argmin(off[left:]))
    assert off[left] and left < back and not off[back:].any()  # off the log once, back on it to the end
    assert logged[back] == pytest.approx(125.0) and speeds[back] == 0.0  # where the log stands
    assert all(x < log for x, log in zip(xs[left:back], logged[left:back]))  # behind its log while off it
    assert 125.0 - xs[back - 1] <= speeds[back - 1] * world.dt + 0.01  # caught up within that one step
    assert logged[back - 1] == pytest.approx(125.0) and xs[back - 1] < 125.0 - 0.1  # the log had stood a while
