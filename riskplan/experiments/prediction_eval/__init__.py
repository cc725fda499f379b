"""Prediction evaluation: nuScenes-devkit metrics over Samples, baselines, result tables and the
``riskplan eval-prediction`` command."""
