"""TRTPPredictor on a hand-made scene: a straight two-lane road along +x, cars driving along it."""

from __future__ import annotations

import json
import re
from pathlib import Path

import numpy as np
import pytest
import torch

import riskplan
from riskplan.data.windows import SampleConfig
from riskplan.maps.lane_graph import Lane, LaneGraph
from riskplan.prediction.base import AgentTrack, Predictor, Scene
from riskplan.prediction.trtp.checkpoint import load_checkpoint, save_checkpoint
from riskplan.prediction.trtp.model import TRTP, TRTPConfig
from riskplan.maps.lane_paths import generate_paths
from riskplan.prediction.trtp.predictor import TRTPPredictor

LANE_Y = (0.0, 3.5)


def _road() -> LaneGraph:
    xs = np.linspace(0.0, 300.0, 61)
    lanes = [Lane(f"lane{i}", np.stack([xs, np.full_like(xs, y)], axis=1), width=3.5) for i, y in enumerate(LANE_Y)]
    return LaneGraph(lanes, name="straight")


def _track(agent_id: str, x_now: float, y: float, v: float) -> AgentTrack:
    """2 s of history at 10 Hz, constant speed ``v`` along +x, ending at ``x_now``."""
    t = np.linspace(-2.0, 0.0, 21) + 10.0
    states = np.zeros((21, 6))
    states[:, 0] = x_now + v * (t - 10.0)
    states[:, 1] = y
    states[:, 3] = v
    return AgentTrack(agent_id, t, states)


def _scene() -> Scene:
    agents = {"ego": _track("ego", 20.0, 0.0, 8.0), "car": _track("car", 50.0, 3.5, 10.0)}
    agents["far"] = _track("far", 250.0, 0.0, 10.0)
    agents["offroad"] = _track("offroad", 60.0, 40.0, 5.0)
    return Scene(t=10.0, agents=agents, lane_graph=_road(), ego_id="ego")


@pytest.fixture(scope="module")
def predictor(tmp_path_factory) -> TRTPPredictor:
    torch.manual_seed(0)
    model = TRTP(TRTPConfig(embed=16, hidden=32, heads=2, decoder_hidden=64, path_embed=8, path_hidden=16))
    path = tmp_path_factory.mktemp("ckpt") / "trtp.pt"
    save_checkpoint(path, model, SampleConfig().model_dump(mode="json"), {}, seed=0, data={})
    return TRTPPredictor.from_checkpoint(path)


def test_one_mode_per_path_in_the_world_frame_near_the_road(predictor):
    assert isinstance(predictor, Predictor) and predictor.name == "trtp"
    scene = _scene()
    preds = predictor.predict(scene)
    assert set(preds) == {"car", "far", "offroad"}  # never the ego
    car = preds["car"]
    expected_k = len(generate_paths(scene.lane_graph, np.array([50.0, 3.5, 0.0]), 10.0, SampleConfig().paths))
    assert expected_k > 1 and car.num_modes == expected_k
    assert car.trajectories.shape == (expected_k, 12, 3) and car.dt == 0.5
    assert car.probabilities.min() >= 0 and car.probabilities.sum() == pytest.approx(1.0, abs=1e-9)
    # World frame: modes start ahead of the car (x = 50) and stay on its lane (y = 3.5), heading along +x.
    xy = car.trajectories[..., :2]
    assert (xy[:, 0, 0] > 50.0).all() and (xy[..., 0] < 50.0 + 6 * 25.0).all()
    assert np.abs(xy[..., 1] - 3.5).max() < 1.75
    assert np.abs(car.trajectories[..., 2]).max() < 0.5


def test_agent_without_paths_gets_constant_velocity(predictor):
    off = predictor.predict(_scene())["offroad"]
    t = 0.5 * np.arange(1, 13)
    assert off.num_modes == 1 and off.probabilities.tolist() == [1.0]
    assert np.allclose(off.trajectories[0], np.stack([60.0 + 5.0 * t, np.full(12, 40.0), np.zeros(12)], axis=1))


def _cv_poses(x: float, y: float, v: float) -> np.ndarray:
    t = 0.5 * np.arange(1, 13)
    return np.stack([x + v * t, np.full(12, y), np.zeros(12)], axis=1)


def test_radius_limits_trtp_and_far_agents_get_constant_velocity(predictor):
    near = TRTPPredictor(predictor.model, predictor.sample_config, radius=60.0)
    preds = near.predict(_scene())
    assert set(preds) == {"car", "far", "offroad"}  # every vehicle stays in the risk field
    assert preds["car"].meta["source"] == "trtp" and preds["car"].num_modes > 1
    far = preds["far"]  # 230 m from the ego: one constant-velocity mode
    assert far.meta["source"] == "constant_velocity" and far.num_modes == 1
    assert np.allclose(far.trajectories[0], _cv_poses(250.0, 0.0, 10.0))


def test_a_track_shorter_than_the_history_gets_constant_velocity(predictor):
    scene = _scene()
    young = scene.agents["car"]
    keep = young.times >= young.times[-1] - 0.5  # entered the scene 0.5 s ago
    scene.agents["car"] = AgentTrack("car", young.times[keep], young.states[keep])
    preds = predictor.predict(scene)
    assert preds["car"].meta["source"] == "constant_velocity"
    assert np.allclose(preds["car"].trajectories[0], _cv_poses(50.0, 3.5, 10.0))
    padded = TRTPPredictor(predictor.model, predictor.sample_config, full_history=False).predict(scene)
    assert padded["car"].meta["source"] == "trtp"  # the old behaviour: the short track is padded and fed to TRTP


SHIPPED = Path(riskplan.__file__).parent / "checkpoints" / "trtp_sumo.pt"


def test_shipped_checkpoint_is_small_sumo_only_and_documented():
    card = json.loads(SHIPPED.with_suffix(".json").read_text())
    assert SHIPPED.stat().st_size < 5 * 2**20
    ckpt = load_checkpoint(SHIPPED)
    assert ckpt.data["source"] == "sumo" and card["data"]["source"] == "sumo"
    assert card["command"].startswith("riskplan train ") and "--seed" in card["command"]
    assert {"minADE_5", "minADE_10", "MR_2_5", "MR_2_10"} <= set(card["val_metrics"])
    # The card names the clean commit it was trained at, so its command can be rerun on that code.
    assert re.fullmatch(r"[0-9a-f]{40}", card["commit"]) and card["riskplan_version"]
    assert card["epochs_run"] >= card["best_epoch"] + 1


def test_shipped_checkpoint_follows_a_car_cruising_on_a_straight_road():
    """A car that kept 10 m/s for 2 s on a straight lane: some top-5 mode stays within 2 m of driving on at 10 m/s
    (the miss-rate criterion), and the likeliest mode ends within 10 m of that (of 60 m travelled)."""
    pred = TRTPPredictor.from_checkpoint(SHIPPED).predict(_scene())["car"].ranked()
    t = 0.5 * np.arange(1, 13)
    cruise = np.stack([50.0 + 10.0 * t, np.full(12, 3.5)], axis=1)
    err = np.linalg.norm(pred.trajectories[:5, :, :2] - cruise, axis=-1).max(axis=1)
    assert err.min() < 2.0
    assert np.linalg.norm(pred.trajectories[0, -1, :2] - cruise[-1]) < 10.0
