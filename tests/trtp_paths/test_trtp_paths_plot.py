"""The path plot writes a PNG of the same paths ``generate_paths`` returns."""

import numpy as np

from riskplan.maps.lane_graph import Lane, LaneGraph
from riskplan.maps.lane_paths import PathConfig, generate_paths
from riskplan.viz.paths_plot import plot_paths


def test_plot_paths_writes_png(tmp_path):
    g = LaneGraph([Lane("a", [[0, 0], [60, 0]], successors=["b"]), Lane("b", [[60, 0], [60, 60]])])
    pose = np.array([20.0, 0.2, 0.0])
    out = tmp_path / "paths.png"
    paths = plot_paths(g, pose, 5.0, out, future_world=np.array([[30.0, 0.0], [45.0, 0.0]]))
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    np.testing.assert_allclose(paths.poses, generate_paths(g, pose, 5.0, PathConfig()).poses)
