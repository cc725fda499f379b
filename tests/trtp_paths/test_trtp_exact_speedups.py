"""The faster code paths of sample building and of mapping predictions back give the same bits as the plain ones:
path resampling by ``np.take`` against 2-D fancy indexing and a walk up each search tree, the predictor's one
transform for all agents against one ``Sample.to_world`` per agent."""

from __future__ import annotations

import numpy as np
import torch

from riskplan.data.windows import SampleConfig
from riskplan.maps import lane_paths
from riskplan.maps.lane_pieces import lane_pieces
from riskplan.prediction.trtp.checkpoint import save_checkpoint
from riskplan.prediction.trtp.inference import predict_samples
from riskplan.prediction.trtp.model import TRTP, TRTPConfig
from riskplan.prediction.trtp.predictor import TRTPPredictor

from test_trtp_batched import _agents_on_lanes, _junction_scene
from test_trtp_paths import CFG, cross


def _regions_of(g, n: int, seed: int):
    """The pieces and the concatenated search trees / regions of ``n`` agents, as ``generate_paths_many`` has them."""
    pieces = lane_pieces(g, CFG.piece_length, CFG.piece_points)
    poses, speeds = _agents_on_lanes(g, n, seed)
    starts, agent = lane_paths.start_pieces_many(pieces, poses, CFG)
    travel = np.array([lane_paths.travel_range(v, CFG) for v in speeds])
    return pieces, lane_paths._regions(pieces, starts, agent, speeds, travel, CFG)


def test_holders_equal_a_walk_up_each_chain():
    pieces, regions = _regions_of(cross(), 40, seed=3)
    assert len(regions.end_node) > 40 and regions.max_depth > 2
    s = regions.end_dist[:, None] * np.random.default_rng(0).uniform(0.0, 1.0, (len(regions.end_node), 7))
    got = lane_paths._holders(regions.node_parent, regions.node_dist, regions.end_node, s, regions.max_depth)
    for k, end in enumerate(regions.end_node.tolist()):
        chain = [end]
        while regions.node_parent[chain[-1]] >= 0:
            chain.append(int(regions.node_parent[chain[-1]]))
        for j, distance in enumerate(s[k]):  # the deepest node starting at or before the distance (else the root)
            want = next((node for node in chain if regions.node_dist[node] <= distance), chain[-1])
            assert got[k, j] == want


def test_resample_equals_fancy_indexing_bit_for_bit():
    pieces, regions = _regions_of(cross(), 40, seed=4)
    points = CFG.path_points
    got = lane_paths._resample(pieces, regions, points)
    # The same interpolation with 2-D fancy indexing (piece, pose within the piece).
    s = regions.end_dist[:, None] * np.linspace(0.0, 1.0, points)[None, :]
    node = lane_paths._holders(regions.node_parent, regions.node_dist, regions.end_node, s + 1e-9, regions.max_depth)
    piece = regions.node_piece[node]
    m = pieces.piece_points - 1
    u = np.clip((s - regions.node_dist[node]) / np.maximum(pieces.length[piece], 1e-9) * m, 0.0, m)
    i0 = np.minimum(u.astype(int), m - 1)
    want = pieces.poses[piece, i0] + (u - i0)[..., None] * pieces.pose_steps[piece, i0]
    assert got.shape == (len(regions.end_node), points, 3)
    assert np.array_equal(got, want)


def test_predict_maps_every_agent_back_with_its_own_sample_bits(tmp_path):
    torch.manual_seed(0)
    model = TRTP(TRTPConfig(embed=16, hidden=32, heads=2, decoder_hidden=64, path_embed=8, path_hidden=16))
    path = tmp_path / "trtp.pt"
    save_checkpoint(path, model, SampleConfig().model_dump(mode="json"), {}, seed=0, data={})
    predictor = TRTPPredictor.from_checkpoint(path, full_history=False)
    scene = _junction_scene()
    preds = predictor.predict(scene)
    samples = predictor._samples(scene)
    ids = [a for a, s in samples.items() if s.num_paths]
    assert len(ids) >= 3
    for agent_id, (traj, probs) in zip(ids, predict_samples(predictor.network, [samples[a] for a in ids])):
        assert np.array_equal(preds[agent_id].trajectories, samples[agent_id].to_world(traj))
        assert np.array_equal(preds[agent_id].probabilities, probs / probs.sum())
