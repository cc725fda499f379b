"""Prediction: the interface (scene in, multimodal trajectories out), constant velocity, and the learned TRTP model."""

from riskplan.prediction.base import AgentPrediction, AgentTrack, Predictor, Scene
from riskplan.prediction.constant_velocity import ConstantVelocityPredictor

__all__ = ["AgentPrediction", "AgentTrack", "ConstantVelocityPredictor", "Predictor", "Scene"]
