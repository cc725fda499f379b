"""TRTP as a ``Predictor``: one mode per candidate path for the agents near the ego, in the world frame.

Per call: a sample per agent (``scene_samples.samples_from_scene``: history on the model's grid, neighbours, paths), one
batched forward pass of the traced network (``inference.TracedTRTP``), and the trajectories mapped back to the
world. An agent TRTP cannot serve (beyond the radius, a track shorter than the model's history, no candidate path)
gets one constant-velocity mode.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from riskplan.data.sample import Sample
from riskplan.prediction.base import AgentPrediction, Scene
from riskplan.prediction.csp import constant_speed_poses
from riskplan.prediction.trtp.checkpoint import load_checkpoint
from riskplan.prediction.trtp.inference import TracedTRTP, predict_samples
from riskplan.prediction.trtp.model import TRTP


class TRTPPredictor:
    """Target-region based prediction from a trained checkpoint for the agents within ``radius`` (m) of the ego
    whose tracks span the model's history (2 s); every other agent gets one constant-velocity mode, so no vehicle
    is left out of the risk field (a vehicle just entering the scene, or one beyond the radius, still counts)."""

    name = "trtp"

    def __init__(self, model: TRTP, sample_config, radius: float | None = None, full_history: bool = True):
        if (sample_config.future_steps, sample_config.dt) != (model.cfg.future_steps, model.cfg.dt):
            raise ValueError("the model and the sample config disagree on the future steps or their spacing")
        self.model = model.eval()
        self.network = TracedTRTP(self.model)
        self.sample_config = sample_config
        self.radius = radius
        self.dt = float(sample_config.dt)
        # Shorter tracks would be padded by holding their oldest state: a stationary past the model reads as
        # "accelerating from rest" and under-predicts the speed of a car that entered the scene at speed.
        self.min_history_s = float(sample_config.history_steps * sample_config.dt) if full_history else 0.0

    @classmethod
    def from_checkpoint(cls, path: str | Path, radius: float | None = None, full_history: bool = True) -> "TRTPPredictor":
        """Load a ``riskplan train`` checkpoint; a missing or broken file is a one-line ``UserError``."""
        from riskplan.config import build_config
        from riskplan.data.windows import SampleConfig

        ckpt = load_checkpoint(path)
        sample_config = build_config(SampleConfig, ckpt.sample_config, source=f"{path} sample config")
        return cls(ckpt.model, sample_config, radius, full_history)

    def _targets(self, scene: Scene) -> list[str]:
        """The agents TRTP predicts: non-ego, with enough history, within ``radius`` of the ego when both are known."""
        tolerance = 1e-6
        others = [a for a in scene.others() if np.ptp(scene.agents[a].times) >= self.min_history_s - tolerance]
        if self.radius is None or scene.ego_id not in scene.agents:
            return others
        ego = scene.agents[scene.ego_id].current[:2]
        return [a for a in others if np.hypot(*(scene.agents[a].current[:2] - ego)) <= self.radius]

    def predict(self, scene: Scene) -> dict[str, AgentPrediction]:
        from riskplan.prediction.trtp.scene_samples import samples_from_scene

        steps = self.sample_config.future_steps
        targets = self._targets(scene)
        samples: dict[str, Sample] = {}
        if scene.lane_graph is not None and targets:
            samples = samples_from_scene(scene, self.sample_config, targets, map_id=scene.lane_graph.name)
        with_paths = [s for s in samples.values() if s.num_paths > 0]
        results = dict(zip((s.agent_id for s in with_paths), predict_samples(self.network, with_paths)))
        out = {}
        for agent_id in scene.others():
            if agent_id in results:
                traj, probs = results[agent_id]
                world = samples[agent_id].to_world(traj)
                out[agent_id] = AgentPrediction(agent_id, world, probs / probs.sum(), self.dt, {"source": "trtp"})
            else:
                cv = constant_speed_poses(scene.agents[agent_id].current, self.dt, steps)[None]
                out[agent_id] = AgentPrediction(agent_id, cv, np.ones(1), self.dt, {"source": "constant_velocity"})
        return out
