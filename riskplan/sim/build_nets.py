"""Regenerate every scenario's SUMO network from its plain XML (``<name>.nod.xml``, ``.edg.xml``, ``.con.xml``).

Run ``python -m riskplan.sim.build_nets [scenario ...]`` after editing a scenario's node/edge files; the generated
``<name>.net.xml`` is committed next to them so that running a scenario never needs netconvert.
"""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

from riskplan.errors import UserError

SCENARIO_ROOT = Path(__file__).resolve().parent.parent / "scenarios"
NETCONVERT_FLAGS = ["--no-turnarounds", "true", "--offset.disable-normalization", "true", "--no-warnings", "true"]


def netconvert_binary() -> str:
    """Path of netconvert: the eclipse-sumo wheel's copy, else the one on PATH."""
    try:
        import sumo  # eclipse-sumo wheel

        candidate = Path(sumo.SUMO_HOME) / "bin" / "netconvert"
        if candidate.is_file():
            return str(candidate)
    except ImportError:
        pass
    found = shutil.which("netconvert")
    if found is None:
        raise UserError("netconvert not found: pip install eclipse-sumo (or put SUMO's bin/ on PATH)")
    return found


def build_net(folder: Path) -> Path:
    """Run netconvert on ``folder/<name>.nod.xml`` + ``.edg.xml`` (+ ``.con.xml``) into ``<name>.net.xml``."""
    name = folder.name
    nodes, edges, conns = (folder / f"{name}.{kind}.xml" for kind in ("nod", "edg", "con"))
    for needed in (nodes, edges):
        if not needed.is_file():
            raise UserError(f"scenario {name!r}: missing {needed} (a network needs node and edge files)")
    out = folder / f"{name}.net.xml"
    # Relative names (run inside the folder) keep machine paths out of the committed net's header.
    cmd = [netconvert_binary(), "--node-files", nodes.name, "--edge-files", edges.name, *NETCONVERT_FLAGS]
    cmd += ["-o", out.name]
    if conns.is_file():
        cmd += ["--connection-files", conns.name]
    result = subprocess.run(cmd, capture_output=True, text=True, cwd=folder)
    if result.returncode != 0:
        raise UserError(f"netconvert failed for scenario {name!r}: {result.stderr.strip().splitlines()[-1:]}")
    return out


def scenario_folders(names: list[str] | None = None) -> list[Path]:
    """Scenario folders that hold a node file, all of them or just ``names``."""
    folders = sorted(p.parent for p in SCENARIO_ROOT.glob("*/*.nod.xml") if p.stem == f"{p.parent.name}.nod")
    if names:
        by_name = {f.name: f for f in folders}
        missing = [n for n in names if n not in by_name]
        if missing:
            raise UserError(f"no node files for scenario(s) {missing}; available: {', '.join(by_name)}")
        folders = [by_name[n] for n in names]
    return folders


def main(argv: list[str] | None = None) -> None:
    """Build the nets of the scenarios named in ``argv`` (default: all)."""
    for folder in scenario_folders(list(argv if argv is not None else sys.argv[1:])):
        print(build_net(folder))


if __name__ == "__main__":
    main()
