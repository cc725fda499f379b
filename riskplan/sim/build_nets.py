"""Regenerate every scenario's SUMO network from its plain XML (``<name>.nod.xml``, ``.edg.xml``, ``.con.xml``).

Run ``python -m riskplan.sim.build_nets [scenario ...]`` after editing a scenario's node/edge files; the generated
``<name>.net.xml`` is committed next to them so that running a scenario never needs netconvert.
"""

from __future__ import annotations

import sys
from pathlib import Path

from riskplan.errors import UserError
from riskplan.sumo.netconvert import build_plain

SCENARIO_ROOT = Path(__file__).resolve().parent.parent / "scenarios"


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
        print(build_plain(folder))


if __name__ == "__main__":
    main()
