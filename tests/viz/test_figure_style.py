"""Figures look the same in every process: another library's global matplotlib style does not reach them."""

import imageio.v3 as iio
import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from riskplan.maps.lane_graph import Lane, LaneGraph  # noqa: E402
from riskplan.viz.paths_plot import plot_paths  # noqa: E402

NUSCENES_MAP_API_STYLE = "seaborn-v0_8-whitegrid"  # what nuscenes-devkit's map_api sets on import


def _paths_png(path):
    g = LaneGraph([Lane("a", [[0, 0], [60, 0]], successors=["b"]), Lane("b", [[60, 0], [60, 60]])])
    plot_paths(g, np.array([20.0, 0.2, 0.0]), 5.0, path)
    return iio.imread(path)


def _plain_png(path):
    fig, ax = plt.subplots(figsize=(3, 2))
    ax.plot([0, 1], [0, 1])
    fig.savefig(path, dpi=60)
    plt.close(fig)
    return iio.imread(path)


def test_a_figure_is_drawn_the_same_under_another_librarys_global_style(tmp_path):
    """Both styles set explicitly (undone after), so the test does not depend on what the suite imported before."""
    with plt.style.context("default"):  # a fresh process
        clean, plain = _paths_png(tmp_path / "clean.png"), _plain_png(tmp_path / "plain.png")
    with plt.style.context(NUSCENES_MAP_API_STYLE):  # as if nuscenes' map API had been imported
        restyled, plain_restyled = _paths_png(tmp_path / "restyled.png"), _plain_png(tmp_path / "plain2.png")
    assert not np.array_equal(plain, plain_restyled)  # the style does change a figure that does not guard itself
    assert np.array_equal(clean, restyled)
