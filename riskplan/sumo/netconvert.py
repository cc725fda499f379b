"""SUMO networks from their sources, with one set of netconvert flags for every user (scenarios, the builder,
the datasets): plain node/edge XML, OpenDRIVE maps, or a ready ``.net.xml``.

OpenDRIVE import keeps the maps' geometry: junction turns take their OpenDRIVE shapes
(``--opendrive.internal-shapes``; without it each turn is a 5-point polyline whose corners give the reference
curvature spikes of 0.2-0.3 1/m on CARLA towns where the arc has 0.07), and coordinates stay those of the map
(``--offset.disable-normalization``). Traffic lights are switched off by a second pass that drops them
(``--tls.discard-loaded`` on the converted net): the lights' junctions become ``priority`` junctions, the
unprotected junctions of the paper. (In the OpenDRIVE pass itself that flag keeps them.)
"""

from __future__ import annotations

import shutil
import subprocess
import tempfile
from pathlib import Path

from riskplan.errors import UserError

COMMON_FLAGS = ["--no-turnarounds", "true", "--offset.disable-normalization", "true", "--no-warnings", "true"]
OPENDRIVE_FLAGS = ["--opendrive.internal-shapes", "true", "--opendrive.curve-resolution", "1.0"]


def sumo_binary(name: str) -> str:
    """Path of a SUMO command-line tool (``netconvert``, ``netgenerate``): the eclipse-sumo wheel's copy, else the
    one on PATH."""
    try:
        import sumo  # the eclipse-sumo wheel

        candidate = Path(sumo.SUMO_HOME) / "bin" / name
        if candidate.is_file():
            return str(candidate)
    except ImportError:
        pass
    found = shutil.which(name)
    if found is None:
        raise UserError(f"SUMO tool {name!r} not found: pip install eclipse-sumo (or put SUMO's bin/ on PATH)")
    return found


def run_sumo_tool(args: list[str], what: str, cwd: Path | None = None) -> None:
    """Run a SUMO tool (``args[0]`` a tool name); a failure is a one-line ``UserError`` with its last message."""
    result = subprocess.run([sumo_binary(args[0]), *args[1:]], capture_output=True, text=True, cwd=cwd)
    if result.returncode != 0:
        last = (result.stderr or result.stdout).strip().splitlines()[-1:] or ["no output"]
        raise UserError(f"{what} failed: {last[0]}")


def build_plain(folder: Path, out: Path | None = None) -> Path:
    """``folder/<name>.nod.xml`` + ``.edg.xml`` (+ ``.con.xml``) into ``<name>.net.xml`` (or ``out``), run inside
    the folder so that no machine path ends up in the net's header."""
    name = folder.name
    nodes, edges, conns = (folder / f"{name}.{kind}.xml" for kind in ("nod", "edg", "con"))
    for needed in (nodes, edges):
        if not needed.is_file():
            raise UserError(f"network {name!r}: missing {needed} (a network needs node and edge files)")
    out = out or folder / f"{name}.net.xml"
    args = ["netconvert", "--node-files", nodes.name, "--edge-files", edges.name, *COMMON_FLAGS]
    if conns.is_file():
        args += ["--connection-files", conns.name]
    run_sumo_tool([*args, "-o", str(out.resolve())], f"netconvert of {folder}", cwd=folder)
    return out


def import_opendrive(xodr: Path, out: Path, traffic_lights: bool = False) -> Path:
    """OpenDRIVE ``xodr`` into the SUMO net ``out`` with its junction shapes; traffic lights dropped unless
    ``traffic_lights`` (their junctions become priority junctions)."""
    xodr = Path(xodr)
    if not xodr.is_file():
        raise UserError(f"OpenDRIVE map not found: {xodr}")
    first_pass = ["netconvert", "--opendrive-files", str(xodr.resolve()), *COMMON_FLAGS, *OPENDRIVE_FLAGS]
    if traffic_lights:
        run_sumo_tool([*first_pass, "-o", str(out)], f"netconvert of {xodr}")
        return out
    with tempfile.TemporaryDirectory(prefix="riskplan_netconvert_") as tmp:
        converted = Path(tmp) / "with_lights.net.xml"
        run_sumo_tool([*first_pass, "-o", str(converted)], f"netconvert of {xodr}")
        run_sumo_tool(["netconvert", "--sumo-net-file", str(converted), "--tls.discard-loaded", "true", *COMMON_FLAGS,
                       "-o", str(out)], f"netconvert (traffic lights off) of {xodr}")
    return out


def convert_network(source: Path, out: Path) -> Path:
    """Any supported road network into the SUMO net ``out``: ``.xodr`` imported, ``.net.xml`` copied."""
    source = Path(source)
    if not source.is_file():
        raise UserError(f"road network not found: {source}")
    if source.suffix == ".xodr":
        return import_opendrive(source, out)
    if source.name.endswith(".net.xml"):
        if source.resolve() != Path(out).resolve():
            shutil.copyfile(source, out)
        return out
    raise UserError(f"unsupported road network {source.name}: give an OpenDRIVE .xodr or a SUMO .net.xml")
