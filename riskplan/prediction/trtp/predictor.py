"""TRTP as a ``Predictor``: one mode per candidate path, for the closed loop and the prediction evaluation.

Per call: a sample per agent (the scene's prepared Samples, else ``scene_samples.samples_from_scene``: history on the
model's grid, neighbours, paths), one batched forward pass of the traced network (``inference.TracedTRTP``), the
optional inference-time decoding of ``TRTPDecodeConfig`` (snapping to the mode's path, merging near-duplicates),
and the trajectories mapped back to the world (a prepared Sample's agent stays in its Sample's frame). An agent
TRTP cannot serve (beyond the radius, a track shorter than the model's history, no candidate path) gets one
constant-velocity mode.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from riskplan.data.sample import Sample
from riskplan.geometry import frame_to_world
from riskplan.prediction.base import AgentPrediction, Scene
from riskplan.prediction.constant_velocity import StepTimes, constant_velocity_poses
from riskplan.prediction.trtp.calibration import tempered_probabilities
from riskplan.prediction.trtp.checkpoint import load_checkpoint
from riskplan.prediction.trtp.inference import TracedTRTP, predict_samples
from riskplan.prediction.trtp.mode_merging import merge_near_duplicates
from riskplan.prediction.trtp.model import TRTP
from riskplan.prediction.trtp.path_projection import TRTPDecodeConfig, snap_modes


class TRTPPredictor:
    """Target-region based prediction from a trained checkpoint for the agents within ``radius`` (m) of the ego
    whose tracks span the model's history (2 s); every other agent gets one constant-velocity mode, so no vehicle
    is left out of the risk field (a vehicle just entering the scene, or one beyond the radius, still counts).
    The agents of a scene's prepared Samples are all predicted (radius and history do not apply).

    ``decode``: inference-time decoding of the modes (None: the network's output, as the closed loop uses it).
    ``dt``: the output step (s) the caller's data uses (None: the model's); it spaces the constant-velocity
    fallback on ``fallback_grid`` and the lateral bounds of ``decode``.
    ``temperature``: the network's mode probabilities become ``softmax(log p / temperature)``, before ``decode``
    merges near-duplicates (``calibration``; 1.0: the network's, left untouched)."""

    name = "trtp"

    def __init__(self, model: TRTP, sample_config, radius: float | None = None, full_history: bool = True,
                 decode: TRTPDecodeConfig | None = None, dt: float | None = None,
                 fallback_grid: StepTimes = "multiples", temperature: float = 1.0):
        if temperature <= 0.0:
            raise ValueError(f"the temperature must be positive, got {temperature}")
        if (sample_config.future_steps, sample_config.dt) != (model.cfg.future_steps, model.cfg.dt):
            raise ValueError("the model and the sample config disagree on the future steps or their spacing")
        self.model = model.eval()
        self.network = TracedTRTP(self.model)
        self.sample_config = sample_config
        self.radius = radius
        self.decode = decode
        self.dt = float(sample_config.dt) if dt is None else dt
        self.fallback_grid = fallback_grid
        self.temperature = temperature
        # Shorter tracks would be padded by holding their oldest state: a stationary past the model reads as
        # "accelerating from rest" and under-predicts the speed of a car that entered the scene at speed.
        self.min_history_s = float(sample_config.history_steps * sample_config.dt) if full_history else 0.0

    @classmethod
    def from_checkpoint(cls, path: str | Path, radius: float | None = None, full_history: bool = True,
                        decode: TRTPDecodeConfig | None = None, dt: float | None = None,
                        fallback_grid: StepTimes = "multiples", temperature: float = 1.0) -> "TRTPPredictor":
        """Load a ``riskplan train`` checkpoint; a missing or broken file is a one-line ``UserError``."""
        from riskplan.config import build_config
        from riskplan.data.windows import SampleConfig

        ckpt = load_checkpoint(path)
        sample_config = build_config(SampleConfig, ckpt.sample_config, source=f"{path} sample config")
        return cls(ckpt.model, sample_config, radius, full_history, decode, dt, fallback_grid, temperature)

    def _targets(self, scene: Scene) -> list[str]:
        """The agents TRTP predicts: non-ego, with enough history, within ``radius`` of the ego when both are known."""
        tolerance = 1e-6
        others = [a for a in scene.others() if np.ptp(scene.agents[a].times) >= self.min_history_s - tolerance]
        if self.radius is None or scene.ego_id not in scene.agents:
            return others
        ego = scene.agents[scene.ego_id].current[:2]
        return [a for a in others if np.hypot(*(scene.agents[a].current[:2] - ego)) <= self.radius]

    def _samples(self, scene: Scene) -> dict[str, Sample]:
        """Model inputs by agent id: the scene's prepared Samples, else built for ``_targets`` from the lane graph."""
        from riskplan.prediction.trtp.scene_samples import samples_from_scene

        if scene.samples:
            return scene.samples
        targets = self._targets(scene)
        if scene.lane_graph is None or not targets:
            return {}
        return samples_from_scene(scene, self.sample_config, targets, map_id=scene.lane_graph.name)

    def _decoded(self, traj: np.ndarray, probs: np.ndarray, sample: Sample) -> tuple[np.ndarray, np.ndarray]:
        """Modes ``[K, T, 3]`` and probabilities ``[K]`` (normalised) after ``decode`` (sample frame)."""
        if self.decode is not None:
            paths = np.repeat(sample.paths, len(traj) // sample.num_paths, axis=0)  # the path of each mode
            traj = snap_modes(traj, paths, self.decode, self.dt)
        if self.temperature != 1.0:
            probs = tempered_probabilities(probs, self.temperature)
        probs = probs / probs.sum()
        if self.decode is not None and self.decode.merge_radius_m is not None:
            traj, probs = merge_near_duplicates(traj, probs, self.decode.merge_radius_m)
        return traj, probs

    @staticmethod
    def _to_world(trajectories: dict[str, np.ndarray], samples: dict[str, Sample]) -> dict[str, np.ndarray]:
        """Each agent's modes ``[K, T, 3]`` from its Sample's frame to the world: all agents in one transform (the
        same numbers as one ``Sample.to_world`` each, at a fraction of the numpy calls)."""
        if not trajectories:
            return {}
        ids = list(trajectories)
        counts = [len(trajectories[agent_id]) for agent_id in ids]
        origins = np.repeat(np.stack([samples[agent_id].origin for agent_id in ids]), counts, axis=0)[:, None, :]
        world = frame_to_world(np.concatenate([trajectories[agent_id] for agent_id in ids]), origins)
        return dict(zip(ids, np.split(world, np.cumsum(counts)[:-1])))

    def predict(self, scene: Scene) -> dict[str, AgentPrediction]:
        samples = self._samples(scene)
        ids = [agent_id for agent_id, s in samples.items() if s.num_paths > 0]
        results = dict(zip(ids, predict_samples(self.network, [samples[agent_id] for agent_id in ids])))
        decoded = {agent_id: self._decoded(*results[agent_id], samples[agent_id])
                   for agent_id in scene.others() if agent_id in results}
        world = self._to_world({agent_id: traj for agent_id, (traj, _) in decoded.items()
                                if agent_id not in scene.samples}, samples)
        out = {}
        for agent_id in scene.others():
            if agent_id in decoded:
                traj, probs = decoded[agent_id]
                out[agent_id] = AgentPrediction(agent_id, world.get(agent_id, traj), probs, self.dt,
                                                {"source": "trtp"})
            else:
                steps = scene.future_steps(agent_id, self.sample_config.future_steps)
                cv = constant_velocity_poses(np.nan_to_num(scene.agents[agent_id].current), self.dt, steps,
                                             self.fallback_grid)[None]
                out[agent_id] = AgentPrediction(agent_id, cv, np.ones(1), self.dt, {"source": "constant_velocity"})
        return out
