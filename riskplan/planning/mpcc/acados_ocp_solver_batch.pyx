# cython: language_level=3
"""Whole-horizon setters and getters for an acados OCP solver (riskplan.planning.mpcc.acados compiles this
file next to each generated solver).

The installed acados (``comma-deps-acados``, the v0.2 ``acados_template``) sets and reads the iterate, the bounds
and the parameters one stage per Python call (``AcadosOcpSolverCython.set`` / ``get``: a field-name check, a
dimension query and an array conversion each). ``BatchedOcpSolver`` is that wrapper, included here verbatim from
the package, plus three methods that take or return all stages at once as one C-contiguous ``[stages, dim]`` array
and loop over the stages in C with the same acados calls (``ocp_nlp_out_set`` / ``ocp_nlp_out_get``,
``ocp_nlp_constraints_model_set``, the generated ``acados_update_params``), so the solver holds exactly what the
per-stage calls would store.
"""

include "acados_ocp_solver_pyx.pyx"

OUT_FIELDS = ("x", "u", "pi", "lam", "t", "sl", "su")
BOUND_FIELDS = ("lbx", "ubx", "lbu", "ubu")


cdef class BatchedOcpSolver(AcadosOcpSolverCython):
    """``AcadosOcpSolverCython`` with ``set_stages``, ``get_stages`` and ``set_params``."""

    cdef int _stage_dim(self, bytes field, int stage):
        return acados_solver_common.ocp_nlp_dims_get_from_attr(self.nlp_config, self.nlp_dims, self.nlp_out,
                                                               stage, field)

    def _check(self, str field_, int first, int count, int dim, tuple allowed):
        """Raise unless ``field_`` is one of ``allowed`` and stages ``first .. first + count - 1`` exist and all
        have dimension ``dim``."""
        if field_ not in allowed:
            raise ValueError(f"BatchedOcpSolver: field {field_!r} is not one of {allowed}")
        if first < 0 or first + count > self.N + 1:
            raise ValueError(f"BatchedOcpSolver: stages {first}..{first + count - 1} outside 0..{self.N}")
        cdef bytes field = field_.encode("utf-8")
        cdef int k
        for k in range(first, first + count):
            if self._stage_dim(field, k) != dim:
                raise ValueError(f"BatchedOcpSolver: field {field_!r} has dimension {self._stage_dim(field, k)} "
                                 f"at stage {k}, got {dim}")

    def set_stages(self, str field_, int first, double[:, ::1] values):
        """Row ``i`` of ``values [count, dim]`` into stage ``first + i`` of ``field_``: an iterate field (``x``,
        ``u``, ``pi``, ``lam``, ``t``, ``sl``, ``su``) or a box bound (``lbx``, ``ubx``, ``lbu``, ``ubu``)."""
        cdef int count = values.shape[0], dim = values.shape[1], k
        self._check(field_, first, count, dim, OUT_FIELDS + BOUND_FIELDS)
        if dim == 0:
            return
        cdef bytes field = field_.encode("utf-8")
        if field_ in OUT_FIELDS:
            for k in range(count):
                acados_solver_common.ocp_nlp_out_set(self.nlp_config, self.nlp_dims, self.nlp_out, first + k,
                                                     field, <void *> &values[k, 0])
        else:
            for k in range(count):
                acados_solver_common.ocp_nlp_constraints_model_set(self.nlp_config, self.nlp_dims, self.nlp_in,
                                                                   first + k, field, <void *> &values[k, 0])

    def get_stages(self, str field_, int first, int count):
        """Stages ``first .. first + count - 1`` of the iterate field ``field_`` as one array ``[count, dim]``."""
        if count < 1:
            raise ValueError("BatchedOcpSolver.get_stages: count must be at least 1")
        cdef bytes field = field_.encode("utf-8")
        cdef int dim = self._stage_dim(field, first) if 0 <= first <= self.N else -1
        self._check(field_, first, count, dim, OUT_FIELDS)
        cdef cnp.ndarray[cnp.float64_t, ndim=2] out = np.empty((count, dim))
        cdef int k
        if dim > 0:
            for k in range(count):
                acados_solver_common.ocp_nlp_out_get(self.nlp_config, self.nlp_dims, self.nlp_out, first + k,
                                                     field, <void *> &out[k, 0])
        return out

    def set_params(self, double[:, ::1] values):
        """Row ``k`` of ``values [N+1, np]`` as the parameters of stage ``k`` (``np`` must be the model's number of
        parameters: the generated C exits the process otherwise, so the caller checks it)."""
        if values.shape[0] != self.N + 1:
            raise ValueError(f"BatchedOcpSolver.set_params: {values.shape[0]} rows for {self.N + 1} stages")
        cdef int k, dim = values.shape[1]
        for k in range(self.N + 1):
            assert acados_solver.acados_update_params(self.capsule, k, &values[k, 0], dim) == 0
