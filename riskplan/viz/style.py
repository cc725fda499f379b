"""One look for every riskplan figure, whatever other libraries did to matplotlib's global settings.

Some libraries restyle matplotlib for the whole process when imported (nuscenes-devkit's map API switches to
seaborn's white grid), so a figure drawn after them would differ from the same figure drawn in a fresh process
(a worker process). Every drawing entry point runs under matplotlib's default style instead.
"""

from __future__ import annotations

import functools
from collections.abc import Callable
from typing import ParamSpec, TypeVar

RISK_MAX = 1.0  # top of the risk colour scale in every view: one certain agent's peak (undiscounted)

P = ParamSpec("P")
R = TypeVar("R")


def in_default_style(draw: Callable[P, R]) -> Callable[P, R]:
    """``draw`` run under matplotlib's default style (rcParams as a fresh process has them, backend aside)."""

    @functools.wraps(draw)
    def drawn(*args: P.args, **kwargs: P.kwargs) -> R:
        import matplotlib.style

        with matplotlib.style.context("default"):
            return draw(*args, **kwargs)

    return drawn
