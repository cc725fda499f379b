"""End to end on the fixture dataroot: data build -> train -> eval with a challenge submission, and our metrics
against the devkit's ``compute_metrics`` on hand-made predictions (hits, misses, off-road modes)."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import shapely
from typer.testing import CliRunner

from riskplan.cli import app
from riskplan.geometry import frame_to_world

REPO = Path(__file__).resolve().parents[2]
RISKPLAN = str(Path(sys.executable).parent / "riskplan")
pytestmark = pytest.mark.slow


def _invoke(args: list[str]) -> str:
    result = CliRunner().invoke(app, args, catch_exceptions=False)
    assert result.exit_code == 0, result.output
    return result.output


@pytest.fixture(scope="module")
def cache(trainval_root, tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("nuscenes_cache")
    _invoke(["data", "build", "--source", "nuscenes", "--dataroot", str(trainval_root.path), "--version",
             "v1.0-trainval", "--out", str(out), "--quiet"])
    return out


def test_data_build_writes_every_challenge_split(cache, trainval_root):
    from riskplan.data.cache import load_lane_graph, load_samples, read_manifest

    manifest = read_manifest(cache)
    counts = {name: entry["samples"] for name, entry in manifest["splits"].items()}
    # train -> train, train_val -> val (model selection), val -> test (scored); every fixture token is on a lane.
    assert counts == {"train": len(trainval_root.tokens["train"]), "val": len(trainval_root.tokens["train_val"]),
                      "test": len(trainval_root.tokens["val"])}
    samples = load_samples(cache, "test")
    assert {s.meta["sample_token"] for s in samples} == {t.split("_")[1] for t in trainval_root.tokens["val"]}
    graph = load_lane_graph(cache, "boston-seaport")
    assert set(graph["lane_A"].successors) == {"conn_C1", "conn_C2"}


def test_train_eval_and_submission(cache, trainval_root, tmp_path):
    from nuscenes.eval.prediction.data_classes import Prediction

    run = tmp_path / "run"
    _invoke(["train", "--config", str(REPO / "configs" / "trtp_nuscenes_paper.yaml"), "--data", str(cache),
             "--out", str(run), "--epochs", "1"])
    assert (run / "best.pt").is_file()
    sub = tmp_path / "submission.json"
    out = tmp_path / "eval"
    _invoke(["eval-prediction", "--source", "nuscenes", "--data", str(trainval_root.path), "--version",
             "v1.0-trainval", "--split", "val", "--checkpoint", str(run / "best.pt"), "--out", str(out),
             "--methods", "trtp,csp", "--plots", "0", "--submission", str(sub)])
    predictions = json.loads(sub.read_text())
    assert sorted(f"{p['instance']}_{p['sample']}" for p in predictions) == sorted(trainval_root.tokens["val"])
    for p in predictions:
        pred = Prediction.deserialize(p)  # the devkit's own validity checks
        assert pred.prediction.shape[1:] == (12, 2) and 1 <= pred.number_of_modes <= 25
        assert np.all(np.diff(pred.probabilities) <= 0)  # ranked by probability
    compared = json.loads((out / "devkit_metrics.json").read_text())
    assert compared["samples"] == len(trainval_root.tokens["val"])
    assert {r["metric"] for r in compared["rows"]} >= {"MinADE_5", "MissRateTopK_2_5", "MissRateTopK_2_10",
                                                       "OffRoadRate"}
    assert all(r["agree"] for r in compared["rows"]), compared["rows"]
    # Our side of the comparison is the evaluation's own TRTP row.
    table = json.loads((out / "metrics.json").read_text())
    rows = table["rows"] if isinstance(table, dict) else table
    trtp = next(r for r in rows if r["method"] == "TRTP" and r["subset"] == "all")
    ours = {r["metric"]: r["ours"] for r in compared["rows"]}
    for key in ("MinADE_5", "MissRateTopK_2_5", "OffRoadRate"):
        assert ours[key] == pytest.approx(trtp[key])


def _unambiguous(sample, mode_set, area, margin: float = 0.3) -> bool:
    """Whether every mode is clearly on the road (all of it > ``margin`` inside) or clearly off (some point >
    ``margin`` outside), judged every few centimetres along its segments, so a raster and a polygon agree."""
    world = frame_to_world(mode_set.trajectories, sample.origin)
    u = np.linspace(0.0, 1.0, 21)[:, None]
    for mode in world:
        dense = (mode[:-1, None] * (1 - u) + mode[1:, None] * u).reshape(-1, 2)
        pts = shapely.points(dense)
        inside = shapely.contains(area, pts)
        if inside.all() and shapely.distance(area.boundary, pts).min() > margin:
            continue
        if (~inside).any() and shapely.distance(area, pts[~inside]).max() > margin:
            continue
        return False
    return True


def test_our_metrics_equal_the_devkit_on_hand_made_modes(trainval_root, helper):
    """Per sample: the truth shifted 1 m sideways (a hit), 3 m ahead (a miss), 9 m sideways (mostly off the
    road), and a standing car; probabilities in a different order than the errors."""
    from riskplan.experiments.prediction_eval.nuscenes import load_eval_source, shared_reader
    from riskplan.data.nuscenes_submission import devkit_config, devkit_metrics, submission
    from riskplan.experiments.prediction_eval.evaluate import PredictionEvalConfig, score_predictions
    from riskplan.prediction.base import AgentPrediction
    from riskplan.experiments.prediction_eval.eval_data import SourceRequest

    request = SourceRequest(trainval_root.path, "val", {"version": "v1.0-trainval"})
    shared_reader(str(trainval_root.path), "v1.0-trainval")._helper = helper
    data = load_eval_source(request)
    mode_sets = []
    for s in data.samples:
        gt = s.future[:, :2]
        modes = np.stack([gt + [0.0, 1.0], gt + [3.0, 0.0], gt + [0.0, 9.0], np.zeros_like(gt)])
        mode_sets.append(AgentPrediction("target", modes, np.array([0.2, 0.4, 0.3, 0.1]), 0.5))
    # Keep the samples whose modes are clearly on or off the road (a raster and a polygon may disagree at edges).
    area = data.lane_graphs["boston-seaport"].drivable_area
    keep = [i for i, (s, m) in enumerate(zip(data.samples, mode_sets)) if _unambiguous(s, m, area)]
    assert len(keep) >= len(data.samples) // 2
    samples, mode_sets = [data.samples[i] for i in keep], [mode_sets[i] for i in keep]
    cfg = PredictionEvalConfig(ks=[1, 5, 10], offroad_substeps=8)
    ours = score_predictions("hand", False, mode_sets, samples, data.lane_graphs, cfg)
    theirs = devkit_metrics(helper, submission(samples, mode_sets), devkit_config(helper))
    for key, value in theirs.items():
        assert float(np.mean(ours.values[key])) == pytest.approx(value, abs=1e-9), key
    # The hand-made case, worked out: top-1 is the 3 m miss, top-5 holds the 1 m hit.
    assert theirs["MissRateTopK_2_1"] == 1.0 and theirs["MissRateTopK_2_5"] == 0.0
    assert theirs["MinADE_1"] == pytest.approx(3.0) and theirs["MinFDE_5"] == pytest.approx(1.0)
    assert 0.0 < theirs["OffRoadRate"] < 1.0


def test_devkit_off_road_rate_is_one_for_modes_beside_the_road(trainval_root, helper):
    """Every mode 25 m to either side of the truth, off the fixture's roads: the devkit's own OffRoadRate (its
    raster of the drivable area) is exactly 1, and so is ours on the same modes."""
    from riskplan.experiments.prediction_eval.nuscenes import load_eval_source, shared_reader
    from riskplan.data.nuscenes_submission import devkit_config, devkit_metrics, submission
    from riskplan.experiments.prediction_eval.evaluate import PredictionEvalConfig, score_predictions
    from riskplan.prediction.base import AgentPrediction
    from riskplan.experiments.prediction_eval.eval_data import SourceRequest

    request = SourceRequest(trainval_root.path, "val", {"version": "v1.0-trainval"})
    shared_reader(str(trainval_root.path), "v1.0-trainval")._helper = helper
    data = load_eval_source(request)
    mode_sets = [AgentPrediction("target", np.stack([s.future[:, :2] + [0.0, 25.0], s.future[:, :2] - [0.0, 25.0]]), np.array([0.6, 0.4]), 0.5)
                 for s in data.samples]
    area = data.lane_graphs["boston-seaport"].drivable_area
    keep = [i for i, (s, m) in enumerate(zip(data.samples, mode_sets)) if _unambiguous(s, m, area)]
    assert keep
    samples, mode_sets = [data.samples[i] for i in keep], [mode_sets[i] for i in keep]
    ours = score_predictions("beside", False, mode_sets, samples, data.lane_graphs, PredictionEvalConfig())
    theirs = devkit_metrics(helper, submission(samples, mode_sets), devkit_config(helper))
    assert theirs["OffRoadRate"] == 1.0
    assert np.all(ours.values["OffRoadRate"] == 1.0)


def test_cli_bad_dataroot_is_one_line_exit_2(tmp_path):
    result = subprocess.run(
        [RISKPLAN, "data", "build", "--source", "nuscenes", "--dataroot", str(tmp_path / "missing"), "--out",
         str(tmp_path / "cache")],
        capture_output=True, text=True, cwd=tmp_path,
    )
    assert result.returncode == 2
    assert "dataroot not found" in result.stderr and "Traceback" not in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1
