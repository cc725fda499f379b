"""Fixtures of the nuScenes tests: small nuScenes-format dataroots written by ``fixture.build_dataroot``."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).parent))

from fixture import Dataroot, build_dataroot  # noqa: E402


@pytest.fixture(scope="session")
def trainval_root(tmp_path_factory) -> Dataroot:
    """A v1.0-trainval dataroot: two scenes in the challenge's train split, one in train_val, one in val."""
    return build_dataroot(tmp_path_factory.mktemp("nuscenes_trainval"), "v1.0-trainval")


@pytest.fixture(scope="session")
def helper(trainval_root):
    """The devkit's PredictHelper on the trainval fixture."""
    from riskplan.data.nuscenes_source import open_helper

    return open_helper(trainval_root.path, trainval_root.version)
