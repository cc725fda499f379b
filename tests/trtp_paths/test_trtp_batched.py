"""The batched (all agents at once) TRTP sample building equals agent-by-agent building and plain references.

Online prediction builds every agent's sample in one pass (``near_many``, ``generate_paths_many``,
``samples_from_scene``); these tests check each batched step against the same step run per agent, the grid
interpolation against ``np.unwrap`` + ``np.interp``, and ``TRTPPredictor.predict`` against one forward per agent.
"""

from __future__ import annotations

import numpy as np
import torch

from riskplan.data.windows import SampleConfig
from riskplan.prediction.trtp.scene_samples import _grid_states, sample_from_scene, samples_from_scene
from riskplan.prediction.base import AgentTrack, Scene
from riskplan.maps.lane_paths import generate_paths, generate_paths_many
from riskplan.maps.lane_pieces import lane_pieces
from riskplan.prediction.trtp.inference import predict_samples
from riskplan.prediction.trtp.predictor import TRTPPredictor
from riskplan.prediction.trtp.model import TRTP, TRTPConfig
from riskplan.prediction.trtp.checkpoint import save_checkpoint

from test_trtp_paths import CFG, cross


def _agents_on_lanes(g, n: int, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """``n`` poses on random lanes of ``g`` (some pushed off the lane, some turned around) and speeds."""
    rng = np.random.default_rng(seed)
    lanes = list(g.lanes.values())
    poses = []
    for _ in range(n):
        lane = lanes[rng.integers(len(lanes))]
        x, y, yaw = lane.pose_at(rng.uniform(0.0, lane.length))
        poses.append([x + rng.normal(0, 1.5), y + rng.normal(0, 1.5), yaw + rng.choice([0.0, 0.3, np.pi])])
    poses.append([500.0, 500.0, 0.0])  # far from every lane: no start piece
    return np.array(poses), rng.uniform(0.0, 15.0, n + 1)


def test_near_many_groups_the_per_point_matches():
    g = cross()
    pieces = lane_pieces(g, CFG.piece_length, CFG.piece_points)
    poses, _ = _agents_on_lanes(g, 40, seed=1)
    for yaws in (poses[:, 2], None):
        many, agent = pieces.near_many(poses[:, :2], 5.0, yaws)
        assert np.all(np.diff(agent) >= 0)
        for i, (x, y, yaw) in enumerate(poses):
            one = pieces.near(x, y, 5.0, None if yaws is None else yaw)
            sub = many.select(agent == i)
            for f in ("piece", "s_local", "distance", "heading_error", "inside"):
                np.testing.assert_array_equal(getattr(sub, f), getattr(one, f), err_msg=f"point {i} {f}")


def test_generate_paths_many_equals_one_by_one():
    g = cross()
    poses, speeds = _agents_on_lanes(g, 30, seed=2)
    many = generate_paths_many(g, poses, speeds.tolist(), CFG)
    assert len(many) == len(poses) and len(many[-1]) == 0 and sum(len(p) for p in many) > 30
    for pose, v, got in zip(poses, speeds, many):
        want = generate_paths(g, pose, float(v), CFG)
        np.testing.assert_allclose(got.poses, want.poses, atol=1e-9)
        np.testing.assert_allclose(got.lengths, want.lengths, atol=1e-12)
        np.testing.assert_array_equal(got.start_piece, want.start_piece)
        np.testing.assert_array_equal(got.end_piece, want.end_piece)
        assert got.chains == want.chains and (got.d_min, got.d_max) == (want.d_min, want.d_max)
        for chain, end in zip(got.chains, got.end_piece):  # a chain runs along successors to its end piece
            assert chain[-1] == end
            assert all(b in lane_pieces(g).successors[a] for a, b in zip(chain, chain[1:]))


def test_grid_states_match_unwrapped_linear_interpolation():
    t = np.array([0.0, 0.1, 0.25, 0.4, 0.5, 0.7, 0.8, 1.0, 1.3])
    states = np.random.default_rng(3).normal(size=(len(t), 6))
    states[:, 2] = np.pi - 0.05 + 0.04 * np.arange(len(t)) * (-1) ** np.arange(len(t))  # wobbles across +-pi
    states[:, 2] = (states[:, 2] + np.pi) % (2 * np.pi) - np.pi
    query = np.array([-0.2, 0.0, 0.17, 0.45, 0.66, 1.0, 1.29, 1.6])
    # The track, a shorter one (its first 4 rows) and a single row, interpolated together.
    tracks = [AgentTrack("a", t, states), AgentTrack("b", t[:4], states[:4]), AgentTrack("c", t[5:6], states[5:6])]
    got, covered = _grid_states(tracks, query)
    for k, (tt, st) in enumerate([(t, states), (t[:4], states[:4])]):
        unwrapped = st.copy()
        unwrapped[:, 2] = np.unwrap(st[:, 2])
        want = np.stack([np.interp(query, tt, unwrapped[:, j]) for j in range(6)], axis=1)  # held outside
        np.testing.assert_allclose(got[k][:, [0, 1, 3, 4, 5]], want[:, [0, 1, 3, 4, 5]], atol=1e-12)
        np.testing.assert_allclose(np.angle(np.exp(1j * (got[k][:, 2] - want[:, 2]))), 0.0, atol=1e-12)
    np.testing.assert_allclose(got[2], np.repeat(states[5:6], len(query), axis=0), atol=1e-12)
    assert np.all((-np.pi <= got[..., 2]) & (got[..., 2] < np.pi))
    np.testing.assert_array_equal(covered[0], [False, True, True, True, True, True, True, False])
    np.testing.assert_array_equal(covered[1], [False, True, True, False, False, False, False, False])
    assert not covered[2].any()  # its one instant, 0.7 s, is no query time


def _junction_scene(n: int = 12) -> Scene:
    """``n`` cars driving along random lanes of the cross junction; two started late, one stopped earlier."""
    g = cross()
    rng = np.random.default_rng(4)
    lanes = list(g.lanes.values())
    agents = {}
    for k in range(n):
        lane = lanes[rng.integers(len(lanes))]
        v = rng.uniform(0.0, 12.0)
        s_now = rng.uniform(min(25.0, lane.length), lane.length)
        times = np.arange(0.0, 3.01, 0.1)
        poses = lane.pose_at(np.maximum(s_now - v * (3.0 - times), 0.0))
        states = np.column_stack([poses, np.full(len(times), v), np.zeros(len(times)), np.zeros(len(times))])
        lo = 20 if k in (3, 7) else 0  # appeared 1 s ago
        hi = len(times) - 5 if k == 5 else len(times)  # last seen 0.5 s ago: its own grid
        agents[f"car{k}"] = AgentTrack(f"car{k}", times[lo:hi], states[lo:hi])
    return Scene(t=3.0, agents=agents, lane_graph=g, ego_id="car0")


def test_samples_from_scene_batch_equals_single_on_a_junction():
    scene = _junction_scene()
    cfg = SampleConfig()
    batch = samples_from_scene(scene, cfg, map_id="cross")
    assert set(batch) == set(scene.others()) and sum(s.num_paths for s in batch.values()) > 30
    for aid, s in batch.items():
        one = sample_from_scene(scene, aid, cfg, map_id="cross")
        for f in ("origin", "history", "neighbours", "neighbour_valid", "paths", "path_lengths", "future_valid"):
            np.testing.assert_allclose(getattr(s, f), getattr(one, f), atol=1e-9, err_msg=f"{aid} {f}")
        assert s.meta["neighbour_ids"] == one.meta["neighbour_ids"] and s.gt_path == one.gt_path == -1
        # Neighbours by hand: everyone else seen within the radius, nearest first, in the target's frame.
        c, sn = np.cos(s.origin[2]), np.sin(s.origin[2])
        for j, nid in enumerate(s.meta["neighbour_ids"]):
            tr = scene.agents[nid]
            grid = scene.agents[aid].times[-1] - cfg.dt * np.arange(cfg.history_steps, -1, -1)
            seen = (grid >= tr.times[0] - 1e-6) & (grid <= tr.times[-1] + 1e-6)
            np.testing.assert_array_equal(s.neighbour_valid[j], seen)
            last = s.neighbours[j, np.flatnonzero(seen)[-1]]
            x = np.interp(grid[seen][-1], tr.times, tr.states[:, 0]) - s.origin[0]
            y = np.interp(grid[seen][-1], tr.times, tr.states[:, 1]) - s.origin[1]
            np.testing.assert_allclose(last[:2], [c * x + sn * y, -sn * x + c * y], atol=1e-9)
        np.testing.assert_allclose(s.meta["neighbour_distances"], np.sort(s.meta["neighbour_distances"]))


def test_predict_equals_one_forward_per_agent(tmp_path):
    torch.manual_seed(0)
    model = TRTP(TRTPConfig(embed=16, hidden=32, heads=2, decoder_hidden=64, path_embed=8, path_hidden=16))
    path = tmp_path / "trtp.pt"
    save_checkpoint(path, model, SampleConfig().model_dump(mode="json"), {}, seed=0, data={})
    predictor = TRTPPredictor.from_checkpoint(path, full_history=False)  # the fixture tracks are short
    scene = _junction_scene()
    preds = predictor.predict(scene)
    assert set(preds) == set(scene.others())
    for aid, pred in preds.items():
        sample = sample_from_scene(scene, aid, predictor.sample_config, map_id=scene.lane_graph.name)
        if sample.num_paths == 0:
            assert pred.meta["source"] == "constant_velocity"
            continue
        ((traj, probs),) = predict_samples(predictor.model, [sample])  # eager, one agent at a time
        np.testing.assert_allclose(pred.trajectories, sample.to_world(traj), atol=1e-4)
        np.testing.assert_allclose(pred.probabilities, probs / probs.sum(), atol=1e-5)
