"""acados backend of the MPCC (``planner.solver.backend: acados``): the shared OCP
(riskplan.planning.mpcc.problem) solved by SQP_RTI (or SQP) with HPIPM on a partially condensed QP.

Same model and cost, built from the problem's own CasADi functions: discrete dynamics ``MPCCProblem.step_function``
(the bicycle RK4 of ``riskplan.planning.bicycle`` plus theta), stage cost ``MPCCProblem.stage_cost`` (contouring,
lag, risk; the per-stage risk vector is acados's stage parameter ``p``) plus ``R u^2 - q_v v_theta``. acados
multiplies stage costs by the step ``Ts`` and not the terminal one, so the stage cost is divided by ``Ts`` here: the
objective equals the IPOPT one. The generated C is compiled once per problem into
``<cache>/acados/<hash>/`` (``solver.cache_dir`` or ``~/.cache/riskplan``) and reused by later processes, with the
package's Cython wrapper extended by whole-horizon setters and getters (``acados_ocp_solver_batch.pyx``): a step
sets its parameters, initial guess and bounds and reads its solution with a handful of calls instead of ~400
per-stage ones. The package itself is loaded by ``riskplan.planning.mpcc.acados_package``.
"""

from __future__ import annotations

import contextlib
import importlib.metadata
import importlib.util
import io
import os
import shutil
import subprocess
import sys
import sysconfig
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import casadi as ca
import numpy as np

from riskplan.errors import UserError
from riskplan.planning import bicycle
from riskplan.planning.mpcc import problem as problem_module
from riskplan.planning.mpcc.acados_package import PACKAGE, acados_template
from riskplan.planning.mpcc.config import AcadosOptions
from riskplan.planning.mpcc.problem import NU, NX, MPCCProblem
from riskplan.risk import field as field_module

BATCH_SOURCE = Path(__file__).with_name("acados_ocp_solver_batch.pyx")  # the package's wrapper + batch methods
BATCH_MODULE = BATCH_SOURCE.stem
COLD_STEP_TOL = 1e-3  # cold real-time iterations stop when no state or input moves more (m, rad, m/s, ...)


@dataclass
class AcadosResult:
    """One acados solve: ``states [N+1, 6]``, ``controls [N, 3]``, acados's status (0 = success), SQP iterations,
    the objective at the solution (the IPOPT NLP's ``f``), the time acados itself reports [s] (its ``time_tot``,
    without the Python around it), and whether the result is usable (status 0 and finite)."""

    states: np.ndarray
    controls: np.ndarray
    status: int
    iterations: int
    cost: float
    solver_time_s: float

    @property
    def ok(self) -> bool:
        finite = np.isfinite(self.states).all() and np.isfinite(self.controls).all() and np.isfinite(self.cost)
        return self.status == 0 and bool(finite)


def solver_digest(problem: MPCCProblem) -> str:
    """Hash of everything a generated solver depends on (``MPCCProblem.digest``: model, step, reference
    tables, the code that builds the functions) plus the acados options compiled in and the acados / CasADi
    versions."""
    generated = problem.config.solver.acados.model_dump(mode="json", exclude={"cold_iterations"})  # compiled in
    return problem.digest([generated, ca.__version__, importlib.metadata.version(PACKAGE)],
                                  [__file__, problem_module.__file__, field_module.__file__, bicycle.__file__,
                                   str(BATCH_SOURCE)])


class AcadosMPCC:
    """The problem as an acados OCP solver; ``solve`` takes the same inputs as the IPOPT NLP."""

    def __init__(self, problem: MPCCProblem):
        self.problem = problem
        self.config = problem.config
        self.options: AcadosOptions = problem.config.solver.acados
        template = acados_template()
        self.digest = solver_digest(problem)
        self.name = f"mpcc_{self.digest[:12]}"
        cache = problem.config.solver.cache_dir
        root = Path(cache).expanduser() if cache else Path.home() / ".cache" / "riskplan" / "acados"
        self.directory = root / self.digest[:16]
        self.solver = self._load(template)
        self._bounds: dict[str, np.ndarray] = {}  # the bounds last set, by acados field
        self._warm = False  # the solver holds the previous step's good solution (multipliers included)

    def reset(self) -> None:
        """Forget the iterate (primal and dual) and the QP solver's memory."""
        self.solver.reset()
        self._warm = False

    # ------------------------------------------------------------------------------------------------ build
    def _ocp(self, template: Any) -> Any:
        """The OCP: states ``[x, y, yaw, delta, v, theta]``, inputs ``[delta_dot, a, v_theta]``, parameters the risk
        stage vector; bounds are placeholders (``solve`` sets them per stage)."""
        cfg, opts, problem = self.config, self.options, self.problem
        x, u, p = ca.SX.sym("x", NX), ca.SX.sym("u", NU), ca.SX.sym("p", problem.stage_dim)
        model = template.AcadosModel()
        model.name, model.x, model.u, model.p = self.name, x, u, p
        model.disc_dyn_expr = problem.step_function()(x, u)
        state_cost = ca.sum1(problem.stage_cost()(x, p)[0])
        input_cost = ca.sum1(ca.DM(cfg.R) * u**2) - cfg.q_v * u[2]
        model.cost_expr_ext_cost = (state_cost + input_cost) / problem.Ts  # acados scales stage costs by Ts
        model.cost_expr_ext_cost_e = state_cost

        ocp = template.AcadosOcp()
        ocp.model = model
        ocp.dims.N = cfg.N
        ocp.cost.cost_type = ocp.cost.cost_type_e = "EXTERNAL"
        ocp.parameter_values = np.zeros(problem.stage_dim)
        c = ocp.constraints
        c.x0 = np.zeros(NX)
        c.idxbu, c.lbu, c.ubu = np.arange(NU), -np.ones(NU), np.ones(NU)
        c.idxbx, c.lbx, c.ubx = np.arange(3, NX), -np.ones(NX - 3), np.ones(NX - 3)
        c.idxbx_e, c.lbx_e, c.ubx_e = np.arange(3, NX), -np.ones(NX - 3), np.ones(NX - 3)

        so = ocp.solver_options
        so.tf = cfg.N * problem.Ts
        so.integrator_type = "DISCRETE"
        so.nlp_solver_type = opts.nlp_solver
        so.nlp_solver_max_iter = opts.max_iter
        so.nlp_solver_tol_stat = so.nlp_solver_tol_eq = so.nlp_solver_tol_ineq = so.nlp_solver_tol_comp = opts.tol
        so.hessian_approx = "EXACT"
        so.regularize_method = opts.regularize
        so.qp_solver = "PARTIAL_CONDENSING_HPIPM"
        so.qp_solver_cond_N = opts.qp_cond_N or max(cfg.N // 4, 1)
        so.qp_solver_iter_max = opts.qp_iter_max
        so.qp_solver_warm_start = 1
        so.hpipm_mode = opts.qp_mode
        so.print_level = 0
        so.ext_fun_compile_flags = opts.compile_flags
        ocp.code_export_directory = str(self.directory)
        return ocp

    def _load(self, template: Any) -> Any:
        """The Cython solver (``BatchedOcpSolver``) from the cache, generated and compiled first when it is not
        there."""
        module = self.directory / f"{BATCH_MODULE}{sysconfig.get_config_var('EXT_SUFFIX') or '.so'}"
        if not module.is_file():
            self._build(template, module)
        spec = importlib.util.spec_from_file_location(BATCH_MODULE, module)
        loaded = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(loaded)
        return loaded.BatchedOcpSolver(self.name, self.options.nlp_solver, self.config.N)

    def _build(self, template: Any, module: Path) -> None:
        """Generate the C code (acados templates + CasADi), build the solver library and its Cython wrapper in a
        scratch folder, then move the folder into place (so a half-built one is never picked up)."""
        for tool, found in (("gcc", shutil.which("gcc")), ("make", shutil.which("make")), ("cython", _cython())):
            if not found:
                raise UserError(f"the acados backend compiles its solver once and needs '{tool}' (install it)")
        final, self.directory = self.directory, self.directory.with_name(self.directory.name + f".tmp{os.getpid()}")
        shutil.rmtree(self.directory, ignore_errors=True)
        self.directory.mkdir(parents=True)
        log = io.StringIO()
        try:
            with contextlib.redirect_stdout(log):
                ocp = self._ocp(template)
                template.AcadosOcpSolver.generate(ocp, json_file=str(self.directory / "acados_ocp.json"))
            self._run(["make", "ocp_shared_lib"], log)
            self._cythonize(template, log)
        except Exception:
            (final.parent / f"{final.name}.log").write_text(log.getvalue())  # the scratch folder goes, its log stays
            shutil.rmtree(self.directory, ignore_errors=True)
            raise
        finally:
            built, self.directory = self.directory, final
        if module.is_file():  # another process finished first
            shutil.rmtree(built, ignore_errors=True)
        else:
            shutil.rmtree(final, ignore_errors=True)  # a stale, incomplete folder
            os.replace(built, final)
        if not module.is_file():
            raise UserError(f"acados solver build left no {module.name} in {final}")

    def _cythonize(self, template: Any, log: io.StringIO) -> None:
        """``acados_ocp_solver_batch`` (the package's ``acados_ocp_solver_pyx`` wrapper, included, plus the batch
        methods) compiled against this solver's library (what ``make ocp_cython`` does for the package's wrapper,
        with the package's own template folder). The source is copied into the solver folder first, so Cython
        names the module after the file alone."""
        pyx_dir = Path(template.__file__).parent
        include = Path(os.environ["ACADOS_SOURCE_DIR"]) / "include"
        lib = Path(os.environ["ACADOS_SOURCE_DIR"]) / "lib"
        suffix = sysconfig.get_config_var("EXT_SUFFIX") or ".so"
        shutil.copyfile(BATCH_SOURCE, self.directory / BATCH_SOURCE.name)
        self._run([*_cython(), "-3", "-o", f"{BATCH_MODULE}.c", "-I", str(pyx_dir), "-I", str(self.directory),
                   BATCH_SOURCE.name], log)
        includes = [f"-I{path}" for path in (include / "blasfeo" / "include", include / "hpipm" / "include", include,
                                             np.get_include(), sysconfig.get_paths()["include"])]
        self._run(["gcc", "-O1", "-fPIC", "-shared", *includes, f"{BATCH_MODULE}.c", "-o",
                   f"{BATCH_MODULE}{suffix}", "-Wl,-rpath,$ORIGIN", "-L.", f"-lacados_ocp_solver_{self.name}",
                   f"-L{lib}", "-lacados", "-lhpipm", "-lblasfeo", "-lm"], log)

    def _run(self, command: list[str], log: io.StringIO) -> None:
        """Run a build step in the solver folder; its output goes to the build log, a failure is a ``UserError``."""
        done = subprocess.run(command, cwd=self.directory, capture_output=True, text=True)
        log.write(f"$ {' '.join(command)}\n{done.stdout}{done.stderr}")
        if done.returncode != 0:  # make compiles the model functions with compile_flags: name them and gcc's error
            lines = (done.stderr or done.stdout).strip().splitlines() or [""]
            error = next((line for line in lines if "error" in line.lower() and not line.startswith("make")), lines[-1])
            flags = (f" (compile_flags {self.options.compile_flags!r} of planner.solver.acados: fix them, or leave "
                     "the default '-O2')") if command[0] == "make" else ""
            raise UserError(f"acados solver build failed at '{command[0]}'{flags}: {error.strip()}")

    # ---------------------------------------------------------------------------------------------- solving
    def solve(self, x0: np.ndarray, stages: np.ndarray, bounds: tuple[np.ndarray, np.ndarray],
              guess: tuple[np.ndarray, np.ndarray]) -> AcadosResult:
        """Solve from ``x0 [6]`` with risk ``stages [N+1, stage_dim]``, the IPOPT layout's box ``bounds`` (lower,
        upper over ``w``) and the initial ``guess`` (states ``[N+1, 6]``, controls ``[N, 3]``); the multipliers are
        the previous solve's (reset after a failure). SQP_RTI takes one iteration after a good solve and up to
        ``cold_iterations`` otherwise."""
        problem, solver, N = self.problem, self.solver, self.config.N
        if stages.shape != (N + 1, problem.stage_dim):  # acados's generated C exits the process on a wrong size
            raise ValueError(f"risk stages {stages.shape}, expected {(N + 1, problem.stage_dim)}")
        (lx, lu), (ux, uu) = (problem.unpack(b) for b in bounds)
        self._set_bounds({"lbx": lx[1:, 3:], "ubx": ux[1:, 3:], "lbu": lu, "ubu": uu})
        x0 = np.ascontiguousarray(x0, dtype=float)[None]
        solver.set_stages("lbx", 0, x0)
        solver.set_stages("ubx", 0, x0)
        states, controls = (np.ascontiguousarray(a, dtype=float) for a in guess)
        solver.set_params(np.ascontiguousarray(stages, dtype=float))
        solver.set_stages("x", 0, states)
        solver.set_stages("u", 0, controls)
        rti = self.options.nlp_solver == "SQP_RTI"
        rounds = 1 if self._warm or not rti else self.options.cold_iterations
        iterations, internal = 0, 0.0
        for _ in range(rounds):
            status = solver.solve()
            internal += float(np.sum(solver.get_stats("time_tot")))
            iterations += int(solver.get_stats("sqp_iter")) if not rti else 1
            previous_states, previous_controls = states, controls
            states, controls = solver.get_stages("x", 0, N + 1), solver.get_stages("u", 0, N)
            moved = max(np.abs(states - previous_states).max(), np.abs(controls - previous_controls).max())
            if status != 0 or moved < COLD_STEP_TOL:
                break
        result = AcadosResult(states, controls, int(status), iterations, float(solver.get_cost()), internal)
        self._warm = result.ok
        if not result.ok:
            self.reset()
        return result

    def _set_bounds(self, bounds: dict[str, np.ndarray]) -> None:
        """Box bounds over the horizon (``lbx``/``ubx`` of stages 1..N over ``[delta, v, theta]``, ``lbu``/``ubu``
        of stages 0..N-1, each ``[stages, dim]``), set only for the fields that changed since the last solve (they
        rarely do)."""
        first = {"lbx": 1, "ubx": 1, "lbu": 0, "ubu": 0}
        for field, values in bounds.items():
            previous = self._bounds.get(field)
            if previous is None or not np.array_equal(values, previous):
                values = np.array(values, dtype=float, order="C")
                self.solver.set_stages(field, first[field], values)
                self._bounds[field] = values


def _cython() -> list[str] | None:
    """The Cython compiler of this Python (``cython`` next to the interpreter, or the module)."""
    beside = Path(sys.executable).with_name("cython")
    if beside.is_file():
        return [str(beside)]
    if importlib.util.find_spec("Cython") is not None:
        return [sys.executable, "-m", "cython"]
    found = shutil.which("cython")
    return [found] if found else None
