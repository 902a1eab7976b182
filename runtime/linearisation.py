"""The linearisation of a model's equations about a state: d q_ddot / d q and d q_ddot / d q_dot, and spectral
radii, for the step bounds (runtime.stability) and the statics' settling run (runtime.statics)."""
from __future__ import annotations

import numpy as np
from scipy.sparse.linalg import ArpackError, ArpackNoConvergence, eigs

from .core import difference_jacobian

AD_JACOBIAN_STATES = 60  # larger models: Jacobian by differences of the compiled acceleration (AD runs in the VM)
DENSE_EIGENVALUE_STATES = 60  # above this, the largest eigenvalue by ARPACK (ms) instead of all of them


def jacobians(model, q, q_dot, time: float, p: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(d q_ddot / d q, d q_ddot / d q_dot): by AD for small models; for large ones (the locomotive, 447 states)
    by forward differences of the compiled acceleration (2 (n + 1) calls, ~0.2 s, where the AD Jacobian runs
    in CasADi's virtual machine for seconds), the warm solves from the memory at q; an estimate either way."""
    if model.n <= AD_JACOBIAN_STATES:
        d_q, d_q_dot = model.function("acceleration_jacobian")(q, q_dot, time, p)
        return np.asarray(d_q), np.asarray(d_q_dot)
    memory = model.solver_memory(q, q_dot, p, time) if model.memory_size else None
    evaluate = model.frozen_acceleration(time, p, memory)
    return (difference_jacobian(lambda x: evaluate(x, q_dot), q),
            difference_jacobian(lambda v: evaluate(q, v), np.asarray(q_dot, float)))


def spectral_radius(matrix: np.ndarray) -> float:
    """max |eigenvalue|: all eigenvalues for small matrices; for large ones ARPACK's largest in magnitude
    (Lehoucq, Sorensen & Yang 1998), from a fixed start vector (deterministic), dense on failure."""
    n = matrix.shape[0]
    if n > DENSE_EIGENVALUE_STATES:
        try:
            top = eigs(matrix, k=1, which="LM", v0=np.ones(n), tol=1e-8, return_eigenvectors=False)
            return float(np.abs(top[0]))
        except (ArpackError, ArpackNoConvergence):
            pass
    return float(np.max(np.abs(np.linalg.eigvals(matrix))))
