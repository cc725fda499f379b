"""The one prediction seam: the evaluation builds the closed loop's predictors from the one registry and calls
them on ``Scene.from_samples``; each caller gets the numbers it got before (constant velocity against the old
formulas worked by hand and the devkit's rollout, TRTP against the model's forward with the evaluation's decoding
applied as the old evaluation path did)."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
import torch
from nuscenes.prediction.models import physics
from pred_eval_fixtures import make_sample, straight_history

from riskplan.data.sources import DATA_SOURCES
from riskplan.data.windows import SampleConfig
from riskplan.prediction.trtp.scene_samples import samples_from_scene
from riskplan.errors import UserError
from riskplan.experiments.config import PredictorConfig
from riskplan.experiments.prediction_eval.evaluate import predict_all
from riskplan.experiments.prediction_eval.methods import make_predictors
from riskplan.experiments.prediction_eval.sources import EVAL_SOURCES
from riskplan.experiments.predictors import PREDICTORS, build_predictor, make_predictor
from riskplan.maps.lane_graph import Lane, LaneGraph
from riskplan.prediction.base import AgentTrack, Scene
from riskplan.prediction.constant_velocity import ConstantVelocityPredictor, step_times
from riskplan.prediction.trtp.checkpoint import save_checkpoint
from riskplan.prediction.trtp.inference import TracedTRTP, predict_samples
from riskplan.prediction.trtp.mode_merging import merge_near_duplicates
from riskplan.prediction.trtp.model import TRTP, TRTPConfig
from riskplan.prediction.trtp.path_projection import TRTPDecodeConfig, snap_modes
from riskplan.prediction.trtp.predictor import TRTPPredictor


def test_registry_names_labels_and_options():
    assert PREDICTORS.names() == ["csp", "trtp", "oracle", "oracle_route", "cs_paths", "physics_oracle"]
    labels = {e.name: e.label for e in PREDICTORS}
    assert labels == {"csp": "CSP", "trtp": "TRTP", "oracle": "Replay oracle",
                      "oracle_route": "Route oracle", "cs_paths": "CS-paths", "physics_oracle": "PhysicsOracle (ORACLE)"}
    assert DATA_SOURCES.names() == ["sumo", "scenarionet", "nuscenes", "interaction"]
    assert EVAL_SOURCES.names() == ["cache", "nuscenes"]
    with pytest.raises(UserError, match="unknown predictor 'moon'"):
        make_predictor(PredictorConfig(name="moon"))
    with pytest.raises(UserError, match="unknown data source 'moon'"):
        DATA_SOURCES.build("moon")
    csp = make_predictor(PredictorConfig(name="csp"))
    assert isinstance(csp, ConstantVelocityPredictor) and csp.name == "csp"
    assert (csp.horizon, csp.dt, csp.grid) == (6.0, 0.5, "multiples")  # the closed loop's CSP as before
    with pytest.raises(UserError, match="trtp checkpoint not found"):
        make_predictor(PredictorConfig(name="trtp", checkpoint="gone.pt"))


def test_sample_only_predictors_refuse_live_scenes():
    track = AgentTrack("a", np.zeros(1), np.array([[0.0, 0.0, 0.0, 5.0, 0.0, 0.0]]))
    for name in ("cs_paths", "physics_oracle"):
        with pytest.raises(UserError, match="prepared Samples only"):
            build_predictor(name).predict(Scene(t=0.0, agents={"a": track}))


def test_closed_loop_constant_velocity_is_the_old_formula():
    # x + v cos(yaw) t at t = dt k (k = 1..12), yaw held: the closed loop's CSP rollout, worked by hand.
    x, y, yaw, v = 3.0, -2.0, 0.7, 8.0
    track = AgentTrack("b", np.zeros(1), np.array([[x, y, yaw, v, 0.4, 0.1]]))
    pred = make_predictor(PredictorConfig(name="csp")).predict(Scene(t=0.0, agents={"b": track}))["b"]
    t = 0.5 * np.arange(1, 13)
    np.testing.assert_array_equal(pred.trajectories[0, :, 0], x + v * np.cos(yaw) * t)
    np.testing.assert_array_equal(pred.trajectories[0, :, 1], y + v * np.sin(yaw) * t)
    np.testing.assert_array_equal(pred.trajectories[0, :, 2], np.full(12, yaw))
    assert pred.dt == 0.5 and pred.probabilities.tolist() == [1.0]
    np.testing.assert_allclose(pred.trajectories[0, -1, :2], [x + 48.0 * np.cos(0.7), y + 48.0 * np.sin(0.7)])


@pytest.mark.parametrize("dt", [0.5, 0.1])
def test_evaluation_cv_is_the_devkit_rollout(dt):
    # The evaluation's CV was the devkit's constant velocity/heading model on the sample's last history row (NaNs
    # read as 0): x + t * v cos(yaw) at t = h, 2h, ... (h = 1 / rate). Compared bit for bit with the devkit.
    steps = 12
    history = straight_history(6.5)
    history[-1, 2] = 0.25
    history[-1, 4] = np.nan
    sample = make_sample(np.zeros((steps, 2)), history=history)
    (cv,) = make_predictors(["csp"], dt, None)
    (pred,) = predict_all(cv, [sample], batch_size=4, dt=dt)
    kinematics = (0.0, 0.0, 6.5 * np.cos(0.25), 6.5 * np.sin(0.25), 0.0, 0.0, 6.5, 0.0, 0.0, 0.25)
    devkit = physics._constant_velocity_heading_from_kinematics(kinematics, steps * dt, int(round(1 / dt)))[:steps]
    np.testing.assert_array_equal(pred.trajectories[0, :, :2], devkit)
    np.testing.assert_allclose(pred.trajectories[0, -1, :2], 6.5 * steps * dt * np.array([np.cos(0.25), np.sin(0.25)]))
    assert cv.name == "CSP" and pred.dt == dt


def test_the_two_step_grids_differ_only_off_half_seconds():
    np.testing.assert_array_equal(step_times(0.5, 12), step_times(0.5, 12, "devkit"))
    assert not np.array_equal(step_times(0.1, 12), step_times(0.1, 12, "devkit"))  # why the grid is a parameter
    np.testing.assert_allclose(step_times(0.1, 12, "devkit"), 0.1 * np.arange(1, 13), atol=1e-12)


def _road_scene() -> Scene:
    """A straight two-lane road along +x with four cars (2 s of history at 10 Hz)."""
    xs = np.linspace(0.0, 300.0, 61)
    lanes = [Lane(f"lane{i}", np.stack([xs, np.full_like(xs, y)], axis=1), width=3.5) for i, y in enumerate((0.0, 3.5))]
    t = np.linspace(8.0, 10.0, 21)
    agents = {}
    for name, x_now, y, v in [("ego", 60.0, 0.0, 10.0), ("a", 80.0, 0.0, 9.0), ("b", 70.0, 3.5, 12.0),
                              ("c", 100.0, 3.5, 7.0)]:
        states = np.zeros((len(t), 6))
        states[:, 0], states[:, 1], states[:, 3] = x_now + v * (t - 10.0), y, v
        agents[name] = AgentTrack(name, t, states)
    return Scene(t=10.0, agents=agents, lane_graph=LaneGraph(lanes, name="straight"), ego_id="ego")


@pytest.fixture(scope="module")
def checkpoint(tmp_path_factory):
    torch.manual_seed(0)
    model = TRTP(TRTPConfig(embed=16, hidden=32, heads=2, decoder_hidden=64, path_embed=8, path_hidden=16))
    path = tmp_path_factory.mktemp("seam") / "trtp.pt"
    save_checkpoint(path, model, SampleConfig().model_dump(mode="json"), {}, seed=0, data={})
    return path, model.eval()


def _old_evaluation_trtp(model, samples, decode, dt):
    """The evaluation's TRTP before the seam, from the model's forward: snap every mode to its path, normalise,
    merge; a sample without paths gets the devkit's constant-velocity mode."""
    results = iter(predict_samples(TracedTRTP(model), [s for s in samples if s.num_paths > 0]))
    out = []
    for s in samples:
        if s.num_paths == 0:
            x, y, yaw, v = s.history[-1, :4]
            kinematics = (x, y, v * np.cos(yaw), v * np.sin(yaw), 0.0, 0.0, v, 0.0, 0.0, yaw)
            xy = physics._constant_velocity_heading_from_kinematics(kinematics, len(s.future) * dt, 2)
            out.append((xy[None, : len(s.future)], np.ones(1)))
            continue
        traj, probs = next(results)
        traj = snap_modes(traj, np.repeat(s.paths, len(traj) // s.num_paths, axis=0), decode, dt)
        out.append(merge_near_duplicates(traj, probs / probs.sum(), decode.merge_radius_m))
    return out


def test_evaluation_trtp_keeps_its_decoding(checkpoint):
    path, model = checkpoint
    built = samples_from_scene(_road_scene(), SampleConfig(), map_id="straight")
    samples = [*built.values()]
    pathless = dataclasses.replace(samples[0], paths=samples[0].paths[:0], path_lengths=samples[0].path_lengths[:0])
    samples.append(pathless)
    assert all(s.num_paths > 0 for s in samples[:-1])
    decode = TRTPDecodeConfig(lateral_bound_m=0.2, lateral_converge_s=2.0, merge_radius_m=0.3)

    (trtp,) = make_predictors(["trtp"], 0.5, path, decode)
    predictions = predict_all(trtp, samples, batch_size=256, dt=0.5)
    expected = _old_evaluation_trtp(model, samples, decode, 0.5)
    assert trtp.name == "TRTP" and not trtp.oracle
    for pred, (traj, probs) in zip(predictions, expected):
        np.testing.assert_array_equal(pred.trajectories[..., :2], traj[..., :2])
        np.testing.assert_array_equal(pred.probabilities, probs)
    # the decoding did something: the raw network's modes differ from the decoded ones
    raw = predict_samples(model, samples[:1])[0][0]
    assert raw.shape != predictions[0].trajectories.shape or not np.allclose(raw, predictions[0].trajectories)
    # and the eager forward agrees with the traced one the predictor runs
    (undecoded,) = predict_all(make_predictors(["trtp"], 0.5, path)[0], samples[:1], batch_size=4, dt=0.5)
    np.testing.assert_allclose(undecoded.trajectories, raw, atol=1e-4)


def test_closed_loop_trtp_keeps_the_raw_network_in_the_world(checkpoint):
    path, model = checkpoint
    scene = _road_scene()
    predictor = make_predictor(PredictorConfig(name="trtp", checkpoint=str(path), radius_m=None))
    assert isinstance(predictor, TRTPPredictor) and predictor.decode is None and predictor.name == "trtp"
    preds = predictor.predict(scene)
    built = samples_from_scene(scene, SampleConfig(), map_id="straight")
    results = predict_samples(TracedTRTP(model), list(built.values()))
    for (agent_id, sample), (traj, probs) in zip(built.items(), results):
        np.testing.assert_array_equal(preds[agent_id].trajectories, sample.to_world(traj))
        np.testing.assert_array_equal(preds[agent_id].probabilities, probs / probs.sum())
