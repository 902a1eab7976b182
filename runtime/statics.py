"""Static equilibrium: the q that makes q_ddot(q, 0, t) vanish.

Contacts with clearance (roller gaps, gear backlash) make the Jacobian
singular at an unloaded start, where Newton cannot tell how far to go. So the
solve is pseudo-transient continuation (Kelley & Keyes, SIAM J. Numer. Anal.
35, 1998): steps dq = (sigma I - J)^-1 a, a gradient-like step for large
sigma that becomes Newton's as sigma falls with the residual (switched
evolution relaxation), with the exact Jacobian of the compiled model; then
MINPACK's hybrid method polishes the root.
"""
from __future__ import annotations

import numpy as np
from scipy import optimize

from .errors import TmdynError

RESIDUAL_TOLERANCE = 1e-7  # m/s^2 or rad/s^2
AD_JACOBIAN_STATES = 60  # larger models: Jacobian by differences of the compiled acceleration (AD runs in the VM)
INITIAL_SHIFT = 1e6  # 1/s^2: the first steps move q by a/sigma, ~10 um per g
MAX_ITERATIONS = 400


def solve_static(model, p: np.ndarray, time: float = 0.0, guess=None):
    """(q, q_dot) of the static (or steady-running) state.

    Without steady-state groups q_dot = 0. With them (a vehicle that runs on creep), the
    unknowns are q and one slip rate s_g per group, q_dot = V s (the generated
    ``steady_velocity``), and the n equations q_ddot = 0 leave the cyclic angles free;
    the steps are then least-squares (minimum-norm) steps of the same continuation.
    """
    acc = model.function("acceleration")
    n, groups = model.n, len(model.manifest.get("steady_state_groups") or [])
    evaluate = _buffered(acc, n, time, p)
    jac = model.function("acceleration_jacobian") if n <= AD_JACOBIAN_STATES else None
    if groups:
        velocity = model.function("steady_velocity")
        rate_map = np.column_stack([np.asarray(velocity(e, p)).ravel() for e in np.eye(groups)])
    else:
        rate_map = np.zeros((n, 0))

    def split(z):
        return z[:n], rate_map @ z[n:]

    def residual(z):
        return evaluate(*split(z))

    def jacobian(z):
        q, v = split(z)
        if jac is not None:
            d_q, d_v = jac(q, v, time, p)
            return np.hstack([np.asarray(d_q), np.asarray(d_v) @ rate_map])
        return _difference_jacobian(residual, z)

    z = np.zeros(n + groups)
    if guess is not None:
        z[:n] = np.asarray(guess, float)
    elif groups:
        z = _settled_guess(model, p, rate_map)
        # The cyclic angles drifted with the slip while settling; turn each group back together
        # (a wheelset and its rotor by the gear ratio), which leaves the mesh as it is and keeps
        # the rotor's angle, and so its unbalance phase, at the wind-up of its gear alone.
        leads = [int(np.flatnonzero(rate_map[:, g])[0]) for g in range(groups)]
        shift = np.array([z[i] / rate_map[i, g] for g, i in enumerate(leads)])
        z[:n] -= rate_map @ shift
        try:
            return _newton_polish(model, residual, jacobian, z, split)
        except TmdynError:
            pass  # continue from the settled state (contacts at an edge, a pinion inside its backlash)
    r = residual(z)
    sigma = INITIAL_SHIFT
    shift = np.hstack([np.eye(n), np.zeros((n, groups))])
    for _ in range(MAX_ITERATIONS):
        norm = np.linalg.norm(r)
        if not np.isfinite(norm) or norm < RESIDUAL_TOLERANCE:
            break
        dz = _minimum_norm_solve(sigma * shift - jacobian(z), r)
        r_new = residual(z + dz)
        norm_new = np.linalg.norm(r_new)
        if not np.isfinite(norm_new):
            sigma *= 10.0
            continue
        z, r = z + dz, r_new
        sigma = min(max(sigma * norm_new / norm, 0.0), 1e12)  # switched evolution relaxation
    if groups:
        for _ in range(20):  # Gauss-Newton polish, minimum-norm steps
            if np.linalg.norm(r) < RESIDUAL_TOLERANCE * 1e-3:
                break
            z_new = z - _minimum_norm_solve(jacobian(z), r)
            r_new = residual(z_new)
            if not np.linalg.norm(r_new) < np.linalg.norm(r):
                break
            z, r = z_new, r_new
    else:
        sol = optimize.root(residual, z, jac=jacobian, method="hybr", options={"xtol": 1e-14})
        if np.all(np.isfinite(sol.x)) and np.linalg.norm(residual(sol.x)) <= np.linalg.norm(r):
            z = sol.x
    r = residual(z)
    worst = int(np.argmax(np.abs(r)))
    if not np.all(np.isfinite(r)) or abs(r[worst]) > RESIDUAL_TOLERANCE:
        raise TmdynError(f"no static equilibrium found for {model.name}: residual acceleration of "
                         f"{model.state_names[worst]} is {r[worst]:.3g} (tolerance {RESIDUAL_TOLERANCE:g})")
    return split(z)


def _buffered(acc, n: int, time: float, p: np.ndarray):
    """q_ddot(q, q_dot) evaluated into numpy memory (no DM conversion of the long parameter vector)."""
    q, v, t, pv, out = np.zeros(n), np.zeros(n), np.array([float(time)]), np.array(p, dtype=float), np.zeros(n)
    buffer, trigger = acc.buffer()
    for i, arr in enumerate((q, v, t, pv)):
        buffer.set_arg(i, memoryview(arr))
    buffer.set_res(0, memoryview(out))

    def evaluate(q_new, v_new, _keep=(buffer, pv, t)):  # the buffer must outlive its trigger
        q[:], v[:] = q_new, v_new
        trigger()
        return out.copy()

    return evaluate


def _difference_jacobian(residual, z: np.ndarray) -> np.ndarray:
    """Forward differences, step sqrt(eps) max(|z_i|, 1e-6) (Dennis & Schnabel 1983, Sec. 5.4)."""
    r0 = residual(z)
    columns = []
    for i in range(z.size):
        h = 1.5e-8 * max(abs(z[i]), 1e-6)
        z_h = z.copy()
        z_h[i] += h
        columns.append((residual(z_h) - r0) / h)
    return np.column_stack(columns)


def _minimum_norm_solve(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """x solving a x = b: LU for a square a, else the minimum-norm solution a' (a a')^-1 b."""
    if a.shape[0] == a.shape[1]:
        try:
            return np.linalg.solve(a, b)
        except np.linalg.LinAlgError:
            return np.linalg.lstsq(a, b, rcond=None)[0]
    gram = a @ a.T
    try:
        return a.T @ np.linalg.solve(gram, b)
    except np.linalg.LinAlgError:
        return np.linalg.lstsq(a, b, rcond=None)[0]


SETTLING_TIME = 1.5  # s of simulated running from rest on the springs' free lengths


def _settled_guess(model, p: np.ndarray, rate_map: np.ndarray) -> np.ndarray:
    """A start for Newton: the mean state of a short run from the springs' free lengths (dynamic relaxation).

    The soft suspensions deflect by decimetres while the contacts are stiff; continuation
    in q alone crawls there, the model's own dynamics (compiled) gets there in a few
    thousand steps and engages every contact on the way. The run is on level track (the
    excitation table zeroed), and its states are averaged over the last third, which
    removes what still rings (a pinion rattling in its backlash, the car body's bounce).
    """
    from .integrate import BufferedChunk
    n = model.n
    level = np.array(p, dtype=float)
    level[len(model.parameter_names):] = 0.0
    omega = _omega_max(model, np.zeros(n), level)
    dt = 0.5 * 2.0 / omega  # half Zhai's bound at the free state (contacts only add a little stiffness)
    decimations = model.manifest["integrators"]["decimations"]
    samples = model.manifest["integrators"]["samples_per_chunk"]
    decimation = min(decimations, key=lambda d: abs(d * samples * dt - SETTLING_TIME / 12))
    chunks = max(3, int(np.ceil(SETTLING_TIME / (dt * decimation * samples))))
    a0 = np.asarray(model.function("acceleration")(np.zeros(n), np.zeros(n), 0.0, level)).ravel()
    runner = BufferedChunk(model.function(f"chunk_zhai_{decimation}"), np.concatenate([np.zeros(2 * n), a0, [0.0]]),
                           dt, level)
    kept = []
    for k in range(chunks):
        rows = runner.advance()
        if k >= (2 * chunks) // 3:
            kept.append(rows[1:1 + 2 * n].copy())
    states = np.hstack(kept)
    if not np.all(np.isfinite(states)):
        raise TmdynError(f"no static equilibrium found for {model.name}: the settling run from rest diverged "
                         f"(dt = {dt:.3g} s)")
    q, v = states[:n].mean(axis=1), states[n:].mean(axis=1)
    rates = np.linalg.lstsq(rate_map, v, rcond=None)[0] if rate_map.shape[1] else np.zeros(0)
    return np.concatenate([q, rates])


def _omega_max(model, q, p) -> float:
    """Fastest linear mode at q, from a difference Jacobian of the compiled acceleration (the AD one is
    not finite at a power-law contact's onset, as in the elastic bearings at zero load)."""
    evaluate = _buffered(model.function("acceleration"), model.n, 0.0, p)
    zero = np.zeros(model.n)
    jac_q = _difference_jacobian(lambda x: evaluate(x, zero), np.asarray(q, float))
    return float(np.sqrt(np.max(np.abs(np.linalg.eigvals(jac_q)))))


def _newton_polish(model, residual, jacobian, z, split, iterations: int = 30):
    """Newton with minimum-norm steps (cyclic angles stay where the guess left them), halving on failure."""
    r = residual(z)
    for _ in range(iterations):
        if np.max(np.abs(r)) <= RESIDUAL_TOLERANCE:
            break
        step = _minimum_norm_solve(jacobian(z), r)
        for _ in range(20):
            z_new = z - step
            r_new = residual(z_new)
            if np.all(np.isfinite(r_new)) and np.linalg.norm(r_new) < np.linalg.norm(r):
                break
            step = step / 2
        else:
            break
        z, r = z_new, r_new
    worst = int(np.argmax(np.abs(r)))
    if not np.all(np.isfinite(r)) or abs(r[worst]) > RESIDUAL_TOLERANCE:
        raise TmdynError(f"no static equilibrium found for {model.name}: residual acceleration of "
                         f"{model.state_names[worst]} is {r[worst]:.3g} (tolerance {RESIDUAL_TOLERANCE:g})")
    return split(z)
