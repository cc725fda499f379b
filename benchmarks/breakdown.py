"""Where a decision cycle's time goes: named parts timed by wrapping the functions that do them, and the machine's
results as one JSON line for ``benchmarks/summary.py``.

``PartTimers`` replaces module attributes (``module.name``, as the callers look them up) with wrappers that add the
process CPU time of every call to its part for the current cycle; ``cycle()`` closes a cycle. The wrappers call the
originals unchanged, so the results are the uninstrumented ones; each costs about a microsecond per call.
"""

from __future__ import annotations

import functools
import json
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path
from types import ModuleType

import numpy as np

QUANTILES = (50, 95, 99)


class PartTimers:
    """Per-cycle CPU milliseconds of named parts (``parts[name]``: one value per closed cycle)."""

    def __init__(self) -> None:
        self.parts: dict[str, list[float]] = {}
        self.cycles = 0
        self._open: dict[str, float] = {}

    def add(self, name: str, ms: float) -> None:
        """Add ``ms`` to part ``name`` in the open cycle."""
        self._open[name] = self._open.get(name, 0.0) + ms

    def cycle(self) -> None:
        """Close the cycle: every part seen so far gets its sum (0 when not called this cycle)."""
        for name in self._open:
            self.parts.setdefault(name, [0.0] * self.cycles)
        for name, values in self.parts.items():
            values.append(self._open.get(name, 0.0))
        self.cycles += 1
        self._open = {}

    def wrapped(self, name: str, fn: Callable) -> Callable:
        @functools.wraps(fn)
        def timed(*args, **kwargs):
            start = time.process_time()
            try:
                return fn(*args, **kwargs)
            finally:
                self.add(name, 1e3 * (time.process_time() - start))

        return timed

    @contextmanager
    def patched(self, targets: dict[str, tuple[ModuleType | type, str]]) -> Iterator["PartTimers"]:
        """Time part ``name`` at every ``(owner, attribute)`` of ``targets`` while inside the block."""
        saved = [(owner, attr, getattr(owner, attr)) for owner, attr in targets.values()]
        try:
            for (name, (owner, attr)), (_, _, fn) in zip(targets.items(), saved):
                setattr(owner, attr, self.wrapped(name, fn))
            yield self
        finally:
            for owner, attr, fn in saved:
                setattr(owner, attr, fn)


def quantiles(values: list[float] | np.ndarray) -> list[float]:
    """Median, p95 and p99 of ``values``."""
    return [float(np.percentile(values, q)) for q in QUANTILES]


def print_table(rows: list[tuple[str, list[float]]], title: str) -> None:
    """Rows of (part, per-cycle ms) as median / p95 / p99 and the share of the median cycle (first row = whole)."""
    total = float(np.median(rows[0][1]))
    print(f"{title:46s}  median     p95     p99   share of median")
    for name, values in rows:
        p50, p95, p99 = quantiles(values)
        print(f"{name:46s}{p50:8.2f}{p95:8.2f}{p99:8.2f}   {p50 / total:6.1%}")


def write_result(path: Path | None, benchmark: str, **values) -> None:
    """Append one JSON line ``{"benchmark": ..., **values}`` to ``path`` (nothing when None)."""
    if path is None:
        return
    path.parent.mkdir(parents=True, exist_ok=True)
    with path.open("a") as out:
        out.write(json.dumps({"benchmark": benchmark, **values}) + "\n")
