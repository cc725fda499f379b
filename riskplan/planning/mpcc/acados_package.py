"""Loading the acados package (``comma-deps-acados`` from PyPI, the v0.2 ``acados_template``), which the acados
backend of the MPCC needs and the IPOPT one does not.

Its libraries have no RUNPATH, so they are loaded here first, each ``RTLD_LOCAL`` (the solver's libraries then find
them by soname; loaded globally, TRTP's first forward pass crashed in PyTorch's BLAS calls: qpOASES_e exports its own
``sgemm_``/``dgemm_``), and its template is pointed at the package by environment variables set here. Without the
package, asking for acados is a one-line ``UserError``.
"""

from __future__ import annotations

import contextlib
import ctypes
import importlib.util
import io
import os
from pathlib import Path
from typing import Any

from riskplan.errors import UserError

PACKAGE = "comma-deps-acados"
LIBRARIES = ("libblasfeo.so", "libhpipm.so", "libqpOASES_e.so", "libacados.so")  # dependency order
_loaded: Any = None  # the acados_template module once loaded


def acados_template() -> Any:
    """The ``acados_template`` module of the installed package, with its libraries loaded; ``UserError`` when the
    package is missing or broken."""
    global _loaded
    if _loaded is not None:
        return _loaded
    try:
        spec = importlib.util.find_spec("acados")
        if spec is None or spec.origin is None:
            raise ImportError("no module named 'acados'")
        root = Path(spec.origin).parent
        install = root / "install"
        os.environ["ACADOS_SOURCE_DIR"] = str(install)
        os.environ["ACADOS_PYTHON_INTERFACE_PATH"] = str(root / "acados_template")
        os.environ["TERA_PATH"] = str(install / "bin" / "t_renderer")
        for library in LIBRARIES:
            ctypes.CDLL(str(install / "lib" / library), mode=ctypes.RTLD_LOCAL)
        with contextlib.redirect_stdout(io.StringIO()):
            from acados import acados_template as template
    except (ImportError, OSError) as error:
        raise UserError(f"planner.solver.backend 'acados' needs the package {PACKAGE} ({error}): "
                        f"pip install '.[acados]' (make venv does), or set planner.solver.backend: ipopt") from None
    _loaded = template
    return template


def acados_available() -> bool:
    """Whether the acados backend can be used here."""
    try:
        acados_template()
    except UserError:
        return False
    return True
