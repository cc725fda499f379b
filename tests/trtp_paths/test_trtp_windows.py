"""The TRTP sample builder: windows from recordings, frame transforms, neighbours, ground-truth path, scenes."""

import numpy as np
import pytest

from riskplan.data.recording import Recording, Track
from riskplan.geometry import frame_to_world, world_to_frame
from riskplan.data.windows import SampleConfig, build_sample, frame_neighbours, samples_from_recording
from riskplan.errors import UserError
from riskplan.maps.lane_graph import Lane, LaneGraph
from riskplan.prediction.base import AgentTrack, Scene
from riskplan.prediction.trtp.scene_samples import sample_from_scene, samples_from_scene


def two_lane_road() -> LaneGraph:
    return LaneGraph([Lane("r", [[-50, 0], [450, 0]]), Lane("l", [[-50, 3.5], [450, 3.5]])])


def constant_velocity_recording(dt: float, duration: float = 20.0) -> Recording:
    """Car A at 10 m/s on y = 0 from x = 0, car B alongside on y = 3.5, car C parked at x = 200."""
    t = dt * np.arange(int(round(duration / dt)))
    n = len(t)

    def states(x, y, v):
        s = np.zeros((n, 6))
        s[:, 0], s[:, 1], s[:, 3] = x, y, v
        return s

    tracks = {
        "A": Track("A", states(10.0 * t, 0.0, 10.0), np.ones(n, dtype=bool)),
        "B": Track("B", states(10.0 * t, 3.5, 10.0), np.ones(n, dtype=bool)),
        "C": Track("C", states(np.full(n, 200.0), 0.0, 0.0), np.ones(n, dtype=bool)),
    }
    return Recording("cv", "test", dt, two_lane_road(), tracks)


def test_frame_round_trip_and_hand_case():
    rng = np.random.default_rng(0)
    origin = np.array([3.0, -2.0, 2.5])
    pts = np.column_stack([rng.normal(size=(50, 2)) * 30, rng.uniform(-np.pi, np.pi, 50)])
    np.testing.assert_allclose(frame_to_world(world_to_frame(pts, origin), origin), pts, atol=1e-9)
    # Origin at (1, 2) facing +y: the world pose (1, 3) facing -x is 1 m straight ahead, turned 90 deg left.
    np.testing.assert_allclose(world_to_frame(np.array([[1.0, 3.0, np.pi]]), np.array([1.0, 2.0, np.pi / 2])),
                               [[1.0, 0.0, np.pi / 2]], atol=1e-12)


def test_frame_with_one_origin_per_row_equals_one_call_per_row():
    rng = np.random.default_rng(1)
    poses = np.concatenate([rng.normal(size=(4, 6, 2)) * 40, rng.uniform(-np.pi, np.pi, (4, 6, 1))], axis=-1)
    origins = np.column_stack([rng.normal(size=(4, 2)) * 40, rng.uniform(-np.pi, np.pi, 4)])
    rows = np.stack([world_to_frame(poses[k], origins[k]) for k in range(4)])
    np.testing.assert_allclose(world_to_frame(poses, origins[:, None, :]), rows, atol=1e-12)


@pytest.mark.parametrize("dt", [0.05, 0.1, 0.5])
def test_constant_velocity_recording_windows(dt):
    cfg = SampleConfig()
    samples = list(samples_from_recording(constant_velocity_recording(dt), cfg))
    # Windows every 1 s from t = 2 s (full 2 s history) to the last step with a valid future step (t <= 19.0 s
    # leaves one at 19.5 s): t0 = 2, 3, ..., 19 -> 18 per moving car; the parked car moves < 1 m: none.
    by_agent = {}
    for s in samples:
        by_agent.setdefault(s.agent_id, []).append(s)
    assert set(by_agent) == {"A", "B"}
    assert [s.t0 for s in by_agent["A"]] == pytest.approx(list(np.arange(2.0, 20.0, 1.0)))
    for s in by_agent["A"]:
        # History oldest first, 0.5 s apart at 10 m/s; the last row is the origin.
        np.testing.assert_allclose(s.history[:, 0], [-20, -15, -10, -5, 0], atol=1e-9)
        np.testing.assert_allclose(s.history[:, 1:3], 0.0, atol=1e-9)
        np.testing.assert_allclose(s.history[:, 3], 10.0)
        np.testing.assert_allclose(s.origin, [10.0 * s.t0, 0.0, 0.0], atol=1e-9)
        # Future: 12 poses, valid while inside the 20 s recording (last step at 20 - dt).
        n_valid = sum(1 for j in range(1, 13) if s.t0 + 0.5 * j <= 20.0 - dt + 1e-9)
        assert s.future.shape == (12, 3) and int(s.future_valid.sum()) == n_valid
        np.testing.assert_allclose(s.future[: n_valid, 0], 5.0 * np.arange(1, n_valid + 1), atol=1e-9)
        # Neighbour B alongside, 3.5 m to the left; C (parked at x = 200) only when within 30 m.
        b = s.meta["neighbour_ids"].index("B")
        np.testing.assert_allclose(s.neighbours[b, :, :2], [[-20, 3.5], [-15, 3.5], [-10, 3.5], [-5, 3.5], [0, 3.5]],
                                   atol=1e-9)
        assert s.neighbour_valid[b].all()
        assert ("C" in s.meta["neighbour_ids"]) == (abs(200.0 - 10.0 * s.t0) <= 30.0)
        # Ground truth: full future ends 60 m ahead on lane "r": the path ending there.
        if s.future_valid[-1]:
            assert s.gt_path >= 0
            end = s.paths[s.gt_path, -1]
            assert 60.0 <= end[0] <= 63.0 + 1e-9 and abs(end[1]) < 1e-9
        else:
            assert s.gt_path == -1


def test_recording_dt_must_divide_the_grid():
    rec = constant_velocity_recording(0.1)
    rec.dt = 0.3
    with pytest.raises(UserError):
        list(samples_from_recording(rec, SampleConfig()))


def test_config_rejects_inconsistent_horizon_and_stride():
    with pytest.raises(ValueError):
        SampleConfig(future_steps=10)  # 5 s of future but paths.horizon stays 6 s
    with pytest.raises(ValueError):
        SampleConfig(stride=0.75)


def test_build_sample_filters_and_unknown_future():
    g = two_lane_road()
    hist = np.zeros((5, 6))
    hist[:, 0] = np.linspace(0, 20, 5)
    hist[:, 3] = 10.0
    cfg = SampleConfig()
    s = build_sample(g, "road", "sc", "A", 0.0, "test", hist, [], [], None, None, cfg)
    assert s is not None and s.future_valid.sum() == 0 and s.gt_path == -1 and s.neighbours.shape == (0, 5, 6)
    assert s.num_paths > 0
    assert build_sample(g, "road", "sc", "A", 0.0, "test", hist, [], [], None, None,
                        cfg.model_copy(update={"min_speed": 12.0})) is None
    off_road = hist.copy()
    off_road[:, 1] = 40.0
    assert build_sample(g, "road", "sc", "A", 0.0, "test", off_road, [], [], None, None, cfg) is None


def test_sample_from_scene_matches_resampled_history():
    g = two_lane_road()
    times = np.arange(0.0, 3.01, 0.1)
    st = np.zeros((len(times), 6))
    st[:, 0], st[:, 3] = 8.0 * times, 8.0
    nb = st.copy()
    nb[:, 1] = 3.5
    late = nb[-10:].copy()  # appeared 0.9 s ago: only its last two grid rows are observed
    late[:, 0] += 10.0
    scene = Scene(t=3.0, agents={"A": AgentTrack("A", times, st), "B": AgentTrack("B", times, nb),
                                 "C": AgentTrack("C", times[-10:], late)}, lane_graph=g, ego_id="B")
    s = sample_from_scene(scene, "A", SampleConfig(), map_id="road")
    np.testing.assert_allclose(s.history[:, 0], [-16, -12, -8, -4, 0], atol=1e-9)
    assert not s.future_valid.any() and s.gt_path == -1 and s.num_paths > 0
    ids = s.meta["neighbour_ids"]
    assert set(ids) == {"B", "C"}  # the ego is a neighbour of the others
    c = ids.index("C")
    np.testing.assert_array_equal(s.neighbour_valid[c], [False, False, False, True, True])
    np.testing.assert_allclose(s.neighbours[c, 3:, :2], [[6.0, 3.5], [10.0, 3.5]], atol=1e-9)


def test_samples_from_scene_batch_equals_single():
    g = two_lane_road()
    times = np.arange(0.0, 3.01, 0.1)
    agents = {}
    for i, (y, v) in enumerate([(0.0, 8.0), (3.5, 5.0), (0.0, 0.0)]):
        st = np.zeros((len(times), 6))
        st[:, 0], st[:, 1], st[:, 3] = 30.0 * i + v * times, y, v
        agents[str(i)] = AgentTrack(str(i), times, st)
    scene = Scene(t=3.0, agents=agents, lane_graph=g, ego_id="0")
    batch = samples_from_scene(scene, SampleConfig())
    assert set(batch) == {"1", "2"}  # every agent but the ego by default
    for aid, s in batch.items():
        one = sample_from_scene(scene, aid, SampleConfig())
        np.testing.assert_allclose(s.paths, one.paths)
        np.testing.assert_allclose(s.neighbours, one.neighbours)
        np.testing.assert_allclose(s.history, one.history)


def test_frame_neighbours_by_hand():
    """Candidates on the x axis at 5, 40, 12, 5 (tie with row 0) and 8 m, unobserved rows NaN; radius 30 m, at most
    3 neighbours, the target at the origin facing +y skips row 4 (itself)."""
    H = 2
    hist = np.zeros((5, H, 6))
    hist[:, :, 0] = np.array([5.0, 40.0, 12.0, 5.0, 8.0])[:, None]
    valid = np.ones((5, H), bool)
    valid[2, 1] = False  # row 2 last seen at its first step
    hist[2, 1] = np.nan
    cfg = SampleConfig(neighbour_radius=30.0, max_neighbours=3)
    origins = np.array([[0.0, 0.0, np.pi / 2], [100.0, 0.0, 0.0]])
    near, far = frame_neighbours(origins, hist, valid, cfg, exclude=np.array([4, -1]))
    np.testing.assert_array_equal(near.rows, [0, 3, 2])  # 5 m (row 0 before row 3), then 12 m; 40 m is too far
    np.testing.assert_allclose(near.distances, [5.0, 5.0, 12.0])
    np.testing.assert_allclose(near.states[0, :, :2], [[0.0, -5.0], [0.0, -5.0]], atol=1e-12)  # to the right
    assert np.isfinite(near.states).all() and not near.valid[2, 1] and np.all(near.states[2, 1] == 0.0)
    assert len(far.rows) == 0 and far.states.shape == (0, H, 6)
