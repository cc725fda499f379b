"""Starting the process-wide libsumo simulation (one at a time) with a caller's exact options."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path


def start_sumo(net: Path, step_length: float, routes: Path | None = None, seed: int | None = None,
               flags: Sequence[str] = ()) -> None:
    """``sumo -n net [-r routes] --step-length step_length [--seed seed] *flags`` in libsumo: the net and route
    files, the step (s), SUMO's random seed (its default when None) and every further option as the caller passes
    them (they change the simulation: each caller keeps its own)."""
    import libsumo

    args = ["sumo", "-n", str(net)]
    if routes is not None:
        args += ["-r", str(routes)]
    args += ["--step-length", str(step_length)]
    if seed is not None:
        args += ["--seed", str(seed)]
    libsumo.start([*args, *flags])


def close_running() -> None:
    """Close the libsumo simulation if one is running (libsumo raises when none is)."""
    import libsumo

    try:
        libsumo.close()
    except Exception:  # no simulation was running
        pass
