"""Prediction: the interface (scene in, multimodal trajectories out), CSP, and the learned TRTP model."""

from riskplan.prediction.base import AgentPrediction, AgentTrack, Predictor, Scene
from riskplan.prediction.constant_velocity import ConstantSpeedPredictor

__all__ = ["AgentPrediction", "AgentTrack", "ConstantSpeedPredictor", "Predictor", "Scene"]
