"""Closed-loop episodes in real SUMO with the real MPCC planner (short time limits): outcomes are recorded, the
same seed gives the same episode, an interrupted run resumes without re-simulating, and pictures are written."""

from __future__ import annotations

import json

import imageio.v3 as iio
import numpy as np
import pytest
import shapely
import torch

from riskplan.data.windows import SampleConfig
from riskplan.experiments.closed_loop import ClosedLoop
from riskplan.experiments.config import SimulationConfig
from riskplan.experiments.experiment import run_experiment
from riskplan.experiments.replay import replay_episode
from riskplan.experiments.results import RunFolder
from riskplan.prediction.trtp.checkpoint import save_checkpoint
from riskplan.prediction.trtp.model import TRTP, TRTPConfig
from riskplan.viz.animation import write_episode_pictures

from .records_fixture import episode_line

pytestmark = pytest.mark.slow


def ego_trace(record) -> np.ndarray:
    return np.array([np.concatenate([s.ego_state, s.control]) for s in record.steps])


@pytest.mark.parametrize("scenario", ["left_turn", "merge"])
def test_short_episode_records_outcome_and_gaps(scenario):
    loop = ClosedLoop(SimulationConfig(scenario=scenario, time_limit_s=1.5))
    record = loop.run(seed=3, keep_details=True)
    assert record.outcome == "timeout" and record.t_end == pytest.approx(1.5)
    assert len(record.steps) == 30
    assert all(s.status in ("solved", "shifted", "brake", "yield", "commit", "unsafe") for s in record.steps)
    assert record.steps[-1].plan_states.shape == (81, 6)
    # The road ahead is free at first: the ego makes progress along its reference.
    start, end = record.steps[0].ego_state, record.final_ego_state
    assert np.hypot(*(end[:2] - start[:2])) > 0.5
    # Recorded gaps agree with shapely on the recorded boxes.
    for s in record.steps[::10]:
        if s.vehicles:
            ego = shapely.Polygon(s.ego_box.corners())
            expect = min(ego.distance(shapely.Polygon(v.corners())) for v in s.vehicles)
            assert s.min_distance == pytest.approx(expect, abs=1e-9)


def test_same_seed_same_episode_even_with_a_reused_planner():
    loop = ClosedLoop(SimulationConfig(scenario="left_turn", time_limit_s=1.0))
    first = loop.run(seed=5)
    loop.run(seed=6)  # another episode in between leaves nothing behind
    again = loop.run(seed=5)
    assert np.array_equal(ego_trace(first), ego_trace(again))
    assert [s.status for s in first.steps] == [s.status for s in again.steps]
    assert first.outcome == again.outcome and first.t_end == again.t_end


@pytest.fixture(scope="module")
def resumed_run(tmp_path_factory):
    """A two-episode run whose first episode (seed 0) was already on disk, followed by a half-written line."""
    out = tmp_path_factory.mktemp("run") / "merge"
    config = SimulationConfig(scenario="merge", episodes=2, time_limit_s=1.0)
    folder = RunFolder(out)
    folder.start(config)
    marker = episode_line(0, "success", 123.0, 4.0)  # a line the simulator could never produce here
    folder.append(marker)
    with folder.episodes_path.open("a") as fh:
        fh.write('{"scenario": "merge", "seed": 1, "outc')  # killed while writing seed 1
    summary = run_experiment(config, out, show_progress=False)
    return out, summary


def test_rerun_skips_finished_seeds(resumed_run):
    out, summary = resumed_run
    lines = (out / "episodes.jsonl").read_text().splitlines()
    assert len(lines) == 2
    first, second = (json.loads(line) for line in lines)
    assert first["seed"] == 0 and first["time_s"] == 123.0  # kept, not re-simulated
    assert second["seed"] == 1 and second["outcome"] == "timeout" and second["steps"] == 20
    assert summary.episodes == 2 and summary.successes == 1
    assert (out / "summary.md").read_text().count("| merge |") == 1
    assert (out / "summary.csv").is_file()


def test_render_writes_key_frames_and_gif(resumed_run, tmp_path):
    out, _ = resumed_run
    replay = replay_episode(out, 1)
    assert replay.reproduced is True  # re-simulation equals the stored episode of seed 1
    key_frames, animation = write_episode_pictures(replay.record, tmp_path / "pictures", replay.config.render,
                                                   replay.method)
    strip = iio.imread(key_frames)
    assert strip.ndim == 3 and strip.shape[1] > 2 * strip.shape[0]  # a row of panels
    frames = iio.imread(animation, index=None)
    # 20 steps drawn every 2nd step: steps 0, 2, ..., 18 and the last step 19.
    assert animation.suffix == ".gif" and frames.shape[0] == 11
    assert frames[0].std() > 0 and not np.array_equal(frames[0], frames[-1])


def test_trtp_checkpoint_drives_the_loop(tmp_path):
    """The registry loads a real (untrained) TRTP checkpoint and the loop uses it at the configured rate."""
    torch.manual_seed(0)
    checkpoint = tmp_path / "trtp.pt"
    save_checkpoint(checkpoint, TRTP(TRTPConfig()), SampleConfig().model_dump(mode="json"), {}, 0, {})
    config = SimulationConfig(scenario="merge", time_limit_s=0.5,
                              predictor={"name": "trtp", "checkpoint": str(checkpoint), "period_s": 0.1,
                                         "full_history": False})  # 0.5 s episode: tracks shorter than 2 s  # fmt: skip
    loop = ClosedLoop(config)
    record = loop.run(seed=0, keep_details=True)
    assert loop.predictor.name == "trtp" and record.predictor == "trtp"
    predicted = [s.predict_time_s is not None for s in record.steps]
    assert predicted == [True, False] * 5  # every 0.1 s, aged in between
    modes = [p.num_modes for s in record.steps for p in s.predictions.values()]
    assert modes and max(modes) > 1  # several target regions, not a single constant-speed mode
