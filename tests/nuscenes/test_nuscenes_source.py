"""nuScenes samples against the fixture's closed-form motion: challenge tokens, history order and length,
futures, kinematics, neighbours, and one-line errors for bad dataroots, versions and splits."""

from __future__ import annotations

import shutil

import numpy as np
import pytest
from fixture import DT_US, KEYFRAMES, TOKEN_KEYFRAMES, token

from riskplan.data.nuscenes_source import (
    NuScenesReader,
    check_request,
    iter_split_samples,
    past_states,
    scene_tokens,
)
from riskplan.data.windows import SampleConfig
from riskplan.errors import UserError

DT = DT_US * 1e-6


def _lookup(root):
    """instance token -> (scene, vehicle), sample token -> keyframe index, from the fixture's token recipe."""
    vehicles, keyframes = {}, {}
    for scene, vs in root.vehicles.items():
        for v in vs:
            vehicles[token(scene, v.name)] = (scene, v)
        for k in range(KEYFRAMES):
            keyframes[token(scene, "sample", k)] = k
    return vehicles, keyframes


@pytest.fixture(scope="module")
def val_samples(trainval_root, helper):
    reader = NuScenesReader(trainval_root.path, trainval_root.version)
    reader._helper = helper  # share the session's loaded tables
    pairs = [p for scene in scene_tokens(trainval_root.path, "val").values() for p in scene]
    return list(iter_split_samples(reader, pairs, SampleConfig(), keep_pathless=True))


@pytest.mark.parametrize("split", ["train", "train_val", "val"])
def test_scene_tokens_match_the_devkit_split(trainval_root, split):
    from nuscenes.eval.prediction.splits import get_prediction_challenge_split

    ours = ["_".join(p) for scene in scene_tokens(trainval_root.path, split).values() for p in scene]
    assert ours == get_prediction_challenge_split(split, dataroot=str(trainval_root.path))
    assert ours == trainval_root.tokens[split]


def test_one_sample_per_token_with_protocol_lengths(val_samples, trainval_root):
    assert len(val_samples) == len(trainval_root.tokens["val"]) == 16
    for s in val_samples:
        assert s.history.shape == (5, 6) and s.future.shape == (12, 3)
        assert s.future_valid.all()
        assert "_".join((s.meta["instance_token"], s.meta["sample_token"])) in trainval_root.tokens["val"]
        assert s.source == "nuscenes" and s.map_id == "boston-seaport"


def test_history_and_future_are_the_closed_form_poses(val_samples, trainval_root):
    vehicles, keyframes = _lookup(trainval_root)
    for s in val_samples:
        scene, vehicle = vehicles[s.meta["instance_token"]]
        k = keyframes[s.meta["sample_token"]]
        assert s.scene_id == scene and s.t0 == pytest.approx(k * DT)
        past = np.array([vehicle.pose(j) for j in range(k - 4, k + 1)])  # oldest first
        future = np.array([vehicle.pose(j) for j in range(k + 1, k + 13)])
        np.testing.assert_allclose(s.to_world(s.history[:, :3])[:, :2], past[:, :2], atol=1e-6)
        np.testing.assert_allclose(s.origin, past[-1], atol=1e-9)
        np.testing.assert_allclose(s.to_world(s.future)[:, :2], future[:, :2], atol=1e-6)
        # Speed: the devkit's backward difference of the closed-form positions (chords on the arc).
        prev = np.array([vehicle.pose(j) for j in range(k - 5, k)])
        expected_v = np.linalg.norm(past[:, :2] - prev[:, :2], axis=1) / DT
        np.testing.assert_allclose(s.history[:, 3], expected_v, atol=1e-6)
        expected_rate = (past[:, 2] - prev[:, 2]) / DT
        np.testing.assert_allclose(s.history[:, 5], expected_rate, atol=1e-6)
    turning = [s for s in val_samples if vehicles[s.meta["instance_token"]][1].name == "car_turning"]
    assert any(np.abs(s.history[:, 5]).max() > 0.3 for s in turning)  # the yaw-rate check saw a turn


def test_neighbours_are_the_other_vehicles_in_range(val_samples, trainval_root):
    vehicles, keyframes = _lookup(trainval_root)
    cfg = SampleConfig()
    for s in val_samples:
        scene, vehicle = vehicles[s.meta["instance_token"]]
        k = keyframes[s.meta["sample_token"]]
        here = np.array(vehicle.pose(k)[:2])
        others = [v for v in trainval_root.vehicles[scene] if v.name != vehicle.name]
        dists = sorted(float(np.linalg.norm(np.array(v.pose(k)[:2]) - here)) for v in others)
        in_range = [d for d in dists if d <= cfg.neighbour_radius]
        assert s.neighbours.shape[0] == len(in_range)
        np.testing.assert_allclose(s.meta["neighbour_distances"], in_range, atol=1e-6)
        assert s.neighbour_valid.all()  # every fixture vehicle is annotated in every keyframe


def test_short_history_holds_the_oldest_state(trainval_root, helper):
    scene = trainval_root.scenes["val"][0]
    vehicle = trainval_root.vehicles[scene][0]
    states, valid = past_states(helper, token(scene, vehicle.name), token(scene, "sample", 1), 4, 2.0)
    assert valid.tolist() == [False, False, False, True, True]
    expected = np.array([vehicle.pose(0)] * 4 + [vehicle.pose(1)])
    np.testing.assert_allclose(states[:, :2], expected[:, :2], atol=1e-9)
    # The first annotation has no backward difference: its speed is the forward one.
    assert states[3, 3] == pytest.approx(vehicle.speed)


def test_tokens_are_at_the_fixture_keyframes(trainval_root):
    _, keyframes = _lookup(trainval_root)
    ks = sorted({keyframes[t.split("_")[1]] for t in trainval_root.tokens["train"]})
    assert ks == list(TOKEN_KEYFRAMES)


def test_bad_requests_are_one_line_user_errors(trainval_root, tmp_path):
    root = trainval_root.path
    with pytest.raises(UserError, match="dataroot not found"):
        check_request(tmp_path / "nowhere", "v1.0-trainval", "train")
    with pytest.raises(UserError, match="unknown nuScenes version 'v2.0'.*v1.0-trainval, v1.0-mini"):
        check_request(root, "v2.0", "train")
    with pytest.raises(UserError, match="unknown prediction split 'test'.*train, train_val, val"):
        check_request(root, "v1.0-trainval", "test")
    with pytest.raises(UserError, match="lacks category.json"):
        check_request(root, "v1.0-mini", "mini_train")  # the fixture wrote no mini tables
    no_maps = tmp_path / "no_maps"
    shutil.copytree(root / "v1.0-trainval", no_maps / "v1.0-trainval")
    with pytest.raises(UserError, match="map expansion missing") as err:
        check_request(no_maps, "v1.0-trainval", "val")
    assert "\n" not in str(err.value)


def test_mini_version_reads_the_mini_splits(tmp_path):
    from fixture import build_dataroot
    from nuscenes.eval.prediction.splits import get_prediction_challenge_split

    from riskplan.data.nuscenes_source import SOURCE, NuScenesDatasetConfig

    root = build_dataroot(tmp_path, "v1.0-mini")
    for split in ("mini_train", "mini_val"):
        ours = ["_".join(p) for scene in scene_tokens(root.path, split).values() for p in scene]
        assert ours == get_prediction_challenge_split(split, dataroot=str(root.path)) == root.tokens[split]
    jobs = SOURCE.jobs(NuScenesDatasetConfig(version="v1.0-mini"), 0, root.path, tmp_path)  # default: all splits
    assert {j.split for j in jobs} == {"train", "test"}  # mini_val is the scored split
    with pytest.raises(UserError, match="unknown prediction split 'train' for nuScenes v1.0-mini"):
        SOURCE.jobs(NuScenesDatasetConfig(version="v1.0-mini", splits=["train"]), 0, root.path, tmp_path)
    with pytest.raises(UserError, match="unknown nuScenes version 'v1.0-test'"):
        SOURCE.jobs(NuScenesDatasetConfig(version="v1.0-test"), 0, root.path, tmp_path)
