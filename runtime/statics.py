"""Static equilibrium: the q that makes q_ddot(q, 0, t) vanish; for a vehicle, its steady running.

Rigs (no steady-state groups). Contacts with clearance (roller gaps, gear backlash)
make the Jacobian singular at an unloaded start, where Newton cannot tell how far
to go. So the solve is pseudo-transient continuation (Kelley & Keyes, SIAM J. Numer.
Anal. 35, 1998): steps dq = (sigma I - J)^-1 a, a gradient-like step for large sigma
that becomes Newton's as sigma falls with the residual (switched evolution
relaxation), with the exact Jacobian of the compiled model; then MINPACK's hybrid
method polishes the root.

Vehicles (steady-state groups: a wheelset's rotation and its rotor's spin, which run
on creep). The unknowns are q and one slip rate per group (q_dot = V s, the generated
``steady_velocity``). Three directions need care (see :func:`_steady_running`):

* each group's common rotation is free at e0 = 0 and sets the unbalance phase
  otherwise: it is fixed by a gauge, the rotor's spin deviation = 0, so that the
  unbalance sits at ``rotor_unbalance_phase`` at the solve's time, as that
  parameter says;
* the unit's longitudinal translation (every body's x together) changes no force:
  it is fixed by a gauge, the mean x of the unit = 0;
* its partner, the unit's total longitudinal force, is not balanced by anything:
  the drawbar takes the tractive effort at the nominal radius R_w (the wheels roll on the
  profiles' contact radius: some 30 N more at the rails), and the centrifugal force of Eq. 15
  acts on the rotors alone, and with the rotor off-centre in its stator (X_rm, a few
  um from the bearing clearance under the mesh force) it leaves a net force of
  M Omega^2 sum X_rm (~ 190 N at e0 = 0; at e0 > 0 plus the x part of the unbalance
  frozen at its phase) that no position can cancel. So there is no q with
  q_ddot = 0; the steady state is the one where the whole unit accelerates
  uniformly: q_ddot = a psi (psi = +1 on every x of the unit in the vehicle frame,
  -1 in the motors' turned frames), a = net force / unit mass ~ 1e-3 to 1e-2 m/s^2
  for the default locomotive, every other equation balanced to the tolerance.
  (Newton on q_ddot = 0 stalled there, spreading the imbalance over the rotor tilts;
  where the unbalance could cancel it, it turned the rotors to arbitrary phases
  instead, which jumped from one e0 to the next.)

The start is the settling run (dynamic relaxation) at e0 = 0, where nothing rotates
with the rotor, then Newton on this square system (Armijo backtracking; Dennis &
Schnabel 1983, Sec. 6.3), then natural-parameter continuation in e0 (Allgower &
Georg, *Introduction to Numerical Continuation Methods*, 2003, Ch. 2: secant
predictor, Newton corrector, step halving) up to the requested eccentricity. The
branch from e0 = 0 is followed, so the state is continuous in e0; where it ends in a
fold (the air-gap forces' negative stiffness overtaking the rotor's support: static
pull-in), there is no steady state and the error says where.

Light traction, coasting and braking (docs/model/statics.md). The settling run leaves a lightly loaded pinion
inside its backlash (singular spin row): every pinion is seated on the flank of the net torque's sign, at the
force (T - T_d) / R_p, before Newton (:meth:`_SteadyProblem.seat_pinions`; T = T_d exactly: no unique state).
Below about 1 kN m the bearings' loads turn with the torque and a branch ends where a roller of a pair unloads
(one roller gives no stiffness across its line; the air-gap forces' negative stiffness wins): a fold of the
bearings, passed by a snap (:meth:`_SteadyProblem.snap`: relaxation beyond it, then Newton, accepted with every
air-gap margin positive). Where the direct solve fails at a net torque |T - T_d| below :data:`TORQUE_REFERENCE`,
the state is continued in the torque from a start of the same sign (the flank in contact): +-TORQUE_LIGHT
(the weight on the bearings), then +-TORQUE_STARTS of TORQUE_REFERENCE (the mesh force on them).
"""
from __future__ import annotations

import contextlib
import ctypes
import hashlib
import warnings

import numpy as np
from scipy import linalg, optimize

from .core import BoundedCache, BufferedChunk, difference_jacobian, is_pull_in_limit, point_values
from .errors import NoSteadyState, PullIn
from .linearisation import AD_JACOBIAN_STATES, spectral_radius

RESIDUAL_TOLERANCE = 1e-7  # m/s^2 or rad/s^2
INITIAL_SHIFT = 1e6  # 1/s^2: the first steps move q by a/sigma, ~10 um per g
MAX_ITERATIONS = 400

ECCENTRICITY = "rotor_initial_eccentricity"  # continued from 0 in the steady-running solve
CONTINUATION_STEP = 0.25e-3  # m: first step in e0
CONTINUATION_MIN_STEP = 1e-6  # m: a step this short that still fails marks the end of the branch (a fold)
SNAP_STEP = 2e-6  # m of e0 beyond a fold of the bearings, where the snapped state is sought
SNAP_ITERATIONS = 400  # of the relaxation that follows a snap
DIFFERENCE_STEP = 1e-9  # m, rad, rad/s: forward differences of the steady-running Jacobian
NEWTON_TOLERANCE = 1e-2 * RESIDUAL_TOLERANCE  # the solve aims below the tolerance, it need not reach it
JACOBIANS_PER_STEP = 4  # fresh Jacobians a continuation step may use before its step is halved
CHORD_CONTRACTION = 0.25  # a step that reduces the residual by less than this factor refreshes the Jacobian
DRIFT_WARNING = 0.05  # m/s^2: warn above this uniform acceleration of the unit (net force ~ 5 kN)
BASE_CACHE_SIZE = 8  # steady states at e0 = 0 kept (all models together), where the continuations start
STEADY_STATE_CACHE_SIZE = 64  # steady states kept per model
TORQUE = "motor_torque"  # continued from TORQUE_REFERENCE where the direct steady-running solve fails
DRAG_TORQUE = "motor_drag_torque"  # the motor's losses (friction, windage): the net rotor torque is T - T_d
TORQUE_REFERENCE = 5.0e3  # N*m: a net torque at which the mesh force preloads the motor bearings
TORQUE_STARTS = (1.0, 0.7, 0.5)  # of TORQUE_REFERENCE: the net torques tried in turn as the continuation's start
TORQUE_STEPS = 6  # first steps of the torque continuation
TORQUE_LIGHT = 50.0  # N*m: the net torque of the light start (coasting: the drag alone), the weight on the bearings
TORQUE_MIN_STEP = 5.0  # N*m: a step this short that still fails ends the branch (a fold of the bearings: snap)
TORQUE_SNAP_STEP = 5.0  # N*m beyond such a fold, where the snapped state is sought
PINION_BASE_RADIUS = "pinion_base_radius"  # the lever of the mesh force on the rotor's spin
HALF_BACKLASH = "gear_half_backlash"
MESH_STIFFNESS = "mesh_stiffness_single_pair"  # the softer tooth-pair level: the widest bracket the force needs


class SteadyStateWarning(UserWarning):
    """The steady running state carries a notable uniform acceleration of the unit."""


def steady_state(model, p: np.ndarray, time: float = 0.0, guess=None, key: bytes | None = None):
    """(q, q_dot) of :func:`solve_static` for the parameter vector ``p`` (its time-step slot is not read:
    statics are of the equations), cached per model by ``model.evaluation_key(p, time)`` (pass ``key``
    if already known) and the guess; copies, so the cache cannot be changed through them."""
    key = (model.evaluation_key(p, time) if key is None else key) + \
        (b"" if guess is None else np.asarray(guess, float).tobytes())
    q, v = model.cache("steady_state", STEADY_STATE_CACHE_SIZE).get_or_make(
        key, lambda: solve_static(model, point_values(p), time, guess))
    return q.copy(), v.copy()


def solve_static(model, p: np.ndarray, time: float = 0.0, guess=None):
    """(q, q_dot) of the static (or steady-running) state.

    Without steady-state groups q_dot = 0 and q_ddot(q, 0, time) = 0. With them (a
    vehicle that runs on creep), q_dot = V s with one slip rate s_g per group, and
    q_ddot(q, q_dot, time) = a psi: every equation balanced except a uniform
    longitudinal acceleration a of the whole unit (module docstring), with the group
    rotations and the unit's position fixed by gauges.
    """
    groups = len(model.manifest.get("steady_state_groups") or [])
    if groups:
        with _single_threaded_blas():
            return _steady_running(model, p, time, guess)
    n = model.n
    evaluate = model.frozen_acceleration(time, p)
    jac = model.function("acceleration_jacobian") if n <= AD_JACOBIAN_STATES else None
    zero = np.zeros(n)

    def residual(q):
        return evaluate(q, zero)

    def jacobian(q):
        if jac is not None:
            return np.asarray(jac(q, zero, time, p)[0])
        return difference_jacobian(residual, q)

    q = np.zeros(n) if guess is None else np.array(guess, float)
    r = residual(q)
    sigma = INITIAL_SHIFT
    for _ in range(MAX_ITERATIONS):
        norm = np.linalg.norm(r)
        if not np.isfinite(norm) or norm < RESIDUAL_TOLERANCE:
            break
        dq = _minimum_norm_solve(sigma * np.eye(n) - jacobian(q), r)
        r_new = residual(q + dq)
        norm_new = np.linalg.norm(r_new)
        if not np.isfinite(norm_new):
            sigma *= 10.0
            continue
        q, r = q + dq, r_new
        sigma = min(max(sigma * norm_new / norm, 0.0), 1e12)  # switched evolution relaxation
    sol = optimize.root(residual, q, jac=jacobian, method="hybr", options={"xtol": 1e-14})
    if np.all(np.isfinite(sol.x)) and np.linalg.norm(residual(sol.x)) <= np.linalg.norm(r):
        q = sol.x
    r = residual(q)
    worst = int(np.argmax(np.abs(r)))
    if not np.all(np.isfinite(r)) or abs(r[worst]) > RESIDUAL_TOLERANCE:
        raise NoSteadyState(f"no static equilibrium found for {model.name}: residual acceleration of "
                            f"{model.state_names[worst]} is {r[worst]:.3g} (tolerance {RESIDUAL_TOLERANCE:g})",
                            model=model.name, quantity=model.state_names[worst], residual=float(r[worst]),
                            tolerance=RESIDUAL_TOLERANCE)
    return q, np.zeros(n)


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
SETTLING_ATTEMPTS = 5  # settling runs tried: after a divergence with a step SETTLING_STEP_REDUCTION times shorter
SETTLING_STEP_REDUCTION = 4.0
SETTLING_STEP_SCALES = (1.0, 1 / 256)  # the steps of the settling runs tried before the steady solve gives up
MAX_SETTLING_STEPS = 200_000  # a retry with a shorter step is skipped beyond this (a large model: minutes)


def _settled_guess(model, p: np.ndarray, rate_map: np.ndarray, step_scale: float = 1.0) -> np.ndarray:
    """A start for Newton: the mean state of a short run from the springs' free lengths (dynamic relaxation).

    The soft suspensions deflect by decimetres while the contacts are stiff; continuation
    in q alone crawls there, the model's own dynamics (compiled) gets there in a few
    thousand steps and engages every contact on the way. The run is on level track (the
    excitation table zeroed), and its states are averaged over the last third, which
    removes what still rings (a pinion rattling in its backlash, the car body's bounce).
    """
    n = model.n
    level = model.on_level_track(p)
    omega = _omega_max(model, np.zeros(n), level)
    dt = step_scale * 0.5 * 2.0 / omega  # half Zhai's bound at the free state (contacts usually add a little)
    if step_scale < 1 and SETTLING_TIME / dt > MAX_SETTLING_STEPS:
        raise NoSteadyState(f"no static equilibrium found for {model.name}: a settling run at dt = {dt:.3g} s "
                            f"would take more than {MAX_SETTLING_STEPS} steps", model=model.name)
    for _ in range(SETTLING_ATTEMPTS):
        states = _settling_run(model, level, dt)
        q, v = states[:n].mean(axis=1), states[n:].mean(axis=1)
        if not np.all(np.isfinite(states)) or not _within_limits(model, q, v, level):
            dt /= SETTLING_STEP_REDUCTION  # diverged, or ran out of the model's range: a shorter step
            continue
        # the step must also be stable where the run settled: stiff contacts in series with nothing softer, or
        # the creep forces' damping of a wheelset on rigid rails (runtime.stability), are not seen at rest
        settled = _settled_step(model, level, q, v)
        if dt <= 1.5 * settled:  # within 3/4 of the bound there
            break
        dt = settled
    else:
        raise NoSteadyState(f"no static equilibrium found for {model.name}: the settling run from rest diverged "
                            f"or was unstable where it settled ({SETTLING_ATTEMPTS} attempts, last dt = "
                            f"{dt:.3g} s)", model=model.name)
    q, v = states[:n].mean(axis=1), states[n:].mean(axis=1)
    rates = np.linalg.lstsq(rate_map, v, rcond=None)[0] if rate_map.shape[1] else np.zeros(0)
    return np.concatenate([q, rates])


def _settling_run(model, level: np.ndarray, dt: float) -> np.ndarray:
    """States and rates over the last third of a SETTLING_TIME run from rest at step ``dt``."""
    n = model.n
    decimations = model.manifest["integrators"]["decimations"]
    samples = model.manifest["integrators"]["samples_per_chunk"]
    decimation = min(decimations, key=lambda d: abs(d * samples * dt - SETTLING_TIME / 12))
    chunks = max(3, int(np.ceil(SETTLING_TIME / (dt * decimation * samples))))
    runner = BufferedChunk(model.function(f"chunk_zhai_{decimation}"),
                           model.initial_carry(np.zeros(n), np.zeros(n), level), dt, level)
    kept = []
    for k in range(chunks):
        rows = runner.advance()
        if k >= (2 * chunks) // 3:
            kept.append(rows[1:1 + 2 * n].copy())
    return np.hstack(kept)


def _within_limits(model, q: np.ndarray, q_dot: np.ndarray, p: np.ndarray) -> bool:
    """Whether every output with a declared limit holds at (q, q_dot) (a wheelset still on its contact table)."""
    try:
        _check_output_limits(model, q, q_dot, 0.0, p, {})
    except NoSteadyState:
        return False
    return True


def _settled_step(model, p: np.ndarray, q: np.ndarray, q_dot: np.ndarray) -> float:
    """Half of Zhai's step bound at (q, q_dot): min(2 / omega_max, 1 / rho(d q_ddot / d q_dot)) / 2
    (runtime.stability), from difference Jacobians (the AD one is not finite at a power-law contact's onset)."""
    evaluate = model.frozen_acceleration(0.0, p)
    d_q = difference_jacobian(lambda x: evaluate(x, q_dot), q)
    d_q_dot = difference_jacobian(lambda v: evaluate(q, v), q_dot)
    omega, rate = np.sqrt(spectral_radius(d_q)), spectral_radius(d_q_dot)
    return 0.5 * min(2.0 / omega, 1.0 / rate if rate > 0 else np.inf)


def _omega_max(model, q, p) -> float:
    """Fastest linear mode at q, from a difference Jacobian of the compiled acceleration (the AD one is
    not finite at a power-law contact's onset, as in the elastic bearings at zero load)."""
    evaluate = model.frozen_acceleration(0.0, p)
    zero = np.zeros(model.n)
    jac_q = difference_jacobian(lambda x: evaluate(x, zero), np.asarray(q, float))
    return float(np.sqrt(np.max(np.abs(np.linalg.eigvals(jac_q)))))


# --- steady running (models with steady-state groups) --------------------------------------

def steady_state_gauges(model, p: np.ndarray, q, q_dot, time: float = 0.0) -> dict:
    """The gauges of :func:`solve_static`'s steady state, for its tangent (runtime.forward_sensitivity).

    ``spin``: indices of the coordinates held fixed, one per steady-state group (its
    rotor's spin deviation); ``fixed``: those and the translation's anchor; ``rate_map`` V and
    ``rates`` s with q_dot = V s; ``psi``: the unit's translation (+-1 on its x coordinates,
    0 if the model has none), whose mean is held at 0 and along which the residual is
    the uniform acceleration a: R = q_ddot - a psi. A tangent of the steady state
    solves [dR/dq, dR/ds, -psi; gauge rows] d(q, s, a) = -[dR/dp; 0].
    """
    with _single_threaded_blas():
        problem = _SteadyProblem(model, p, time)
        rates = np.linalg.lstsq(problem.rate_map, np.asarray(q_dot, float), rcond=None)[0]
        problem.find_translation(np.concatenate([np.asarray(q, float), rates]))
    return {"spin": list(problem.spin), "fixed": list(problem.fixed), "psi": problem.psi.copy(),
            "rate_map": problem.rate_map.copy(), "rates": rates}


_BASE_SOLUTIONS = BoundedCache(BASE_CACHE_SIZE)  # (model, base parameters, time) -> (z, psi) at e0 = 0


def _steady_running(model, p: np.ndarray, time: float, guess, continue_in_torque: bool = True):
    """(q, q_dot) of steady running: a guess polished, or the settled state at e0 = 0 continued in e0; where
    that fails at light net torque, the state at TORQUE_REFERENCE continued in the torque."""
    problem = _SteadyProblem(model, p, time)
    problem.check_net_torque()
    if guess is not None:
        try:
            return problem.finish(_polished(problem, np.asarray(guess, float)))
        except NoSteadyState:
            pass  # start over from the settled state
    try:
        z = _base_solution(model, problem)
        if problem.eccentricity is not None and problem.target_eccentricity != 0.0:
            z = problem.continue_in_eccentricity(z)
        return problem.finish(z)
    except NoSteadyState:
        names = model.parameter_names
        if not continue_in_torque or TORQUE not in names:
            raise
        net = p[names.index(TORQUE)] - (p[names.index(DRAG_TORQUE)] if DRAG_TORQUE in names else 0.0)
        if abs(net) >= TORQUE_REFERENCE:
            raise
        return _continued_in_torque(model, p, time, net)


def _polished(problem, q: np.ndarray, rates=None) -> np.ndarray:
    """Newton on ``problem`` from the state q (and slip rates, zero if not given): z, or NoSteadyState."""
    rates = np.zeros(problem.groups) if rates is None else np.asarray(rates, float)
    z = problem.gauged(np.concatenate([q, rates]))
    problem.find_translation(z)
    z, _ = problem.newton(np.append(z, 0.0), NEWTON_TOLERANCE, iterations=40, jacobians=2 * JACOBIANS_PER_STEP)
    return z


def _continued_in_torque(model, p: np.ndarray, time: float, net: float):
    """Steady running at a light net rotor torque ``net`` where the direct solve fails: solved directly at a
    start of the same sign (the same flank in contact; coasting against the motor's drag is on the back flank)
    and continued in the torque to the requested one (natural-parameter continuation, step halving, snaps past
    the folds of the bearings). The starts, in turn: the net torque +-TORQUE_LIGHT, where the rotor's weight
    loads its bearings, then +-TORQUE_STARTS of TORQUE_REFERENCE, where the mesh force does."""
    index = model.parameter_names.index(TORQUE)
    target = float(p[index])
    sign = 1.0 if net > 0 else -1.0
    starts = [target + sign * fraction * TORQUE_REFERENCE - net for fraction in TORQUE_STARTS]
    if abs(net) > TORQUE_LIGHT:
        starts.insert(0, target + sign * TORQUE_LIGHT - net)
    failure = None
    for start in starts:
        if abs(start - target) <= TORQUE_MIN_STEP:
            continue
        try:
            return _continued_from(model, p, time, index, start)
        except NoSteadyState as exc:
            failure = failure or exc
    if failure is None:
        failure = NoSteadyState(f"no steady running state found for {model.name} at {TORQUE} = {target:g} N*m",
                                model=model.name, parameter=TORQUE, requested=target)
    raise failure


def _continued_from(model, p: np.ndarray, time: float, index: int, start: float):
    """(q, q_dot) at p's torque, solved directly at the torque ``start`` and continued from there."""
    target = float(p[index])
    at = p.copy()
    at[index] = start
    q, q_dot = _steady_running(model, at, time, None, continue_in_torque=False)
    torque, step = start, (target - start) / TORQUE_STEPS
    while torque != target:
        trial = target if abs(target - torque) <= abs(step) * (1 + 1e-12) else torque + step
        at[index] = trial
        problem = _SteadyProblem(model, at, time)
        try:
            rates = np.linalg.lstsq(problem.rate_map, q_dot, rcond=None)[0]
            q, q_dot = problem.finish(_polished(problem, q, rates))
            torque = trial
        except NoSteadyState as failure:
            step /= 2
            if abs(step) < TORQUE_MIN_STEP:
                beyond = torque + np.sign(target - torque) * min(TORQUE_SNAP_STEP, abs(target - torque))
                snapped = _snapped_in_torque(model, at, index, beyond, time, q, q_dot)
                if snapped is not None:
                    (q, q_dot), torque, step = snapped, beyond, (target - beyond) / TORQUE_STEPS
                    continue
                raise NoSteadyState(f"no steady running state found for {model.name} at {TORQUE} = {target:g} "
                                    f"N*m: continued from {start:g} N*m, the branch ends at {torque:g} N*m "
                                    f"({failure})", model=model.name, parameter=TORQUE, requested=target) \
                    from None
    return q, q_dot


def _mesh_force_offsets(model, spins: list[str]):
    """Offsets in the outputs of the mesh force of each group's rotor (``rotor_<i>_pitch`` ->
    ``mesh_force_motor<i>``), or None if the model lacks one of them or the torque parameters."""
    names = set(model.parameter_names)
    if not {TORQUE, PINION_BASE_RADIUS, HALF_BACKLASH, MESH_STIFFNESS} <= names:
        return None
    offsets = {o["name"]: o["offset"] for o in model.manifest["outputs"] if o["size"] == 1}
    wanted = []
    for spin in spins:
        if not (spin.startswith("rotor_") and spin.endswith("_pitch")):
            return None
        wanted.append(offsets.get(f"mesh_force_motor{spin[len('rotor_'):-len('_pitch')]}"))
    return None if None in wanted else np.array(wanted)


def _snapped_in_torque(model, at: np.ndarray, index: int, torque: float, time: float, q, q_dot):
    """(q, q_dot) at ``torque`` after the snap past a fold of the bearings (:meth:`_SteadyProblem.snap`) from
    the last state (q, q_dot) before it, or None."""
    at[index] = torque
    problem = _SteadyProblem(model, at, time)
    z = problem.gauged(np.concatenate([q, np.linalg.lstsq(problem.rate_map, q_dot, rcond=None)[0]]))
    problem.find_translation(z)
    z = problem.snap(np.append(z, 0.0))
    if z is None:
        return None
    try:
        return problem.finish(z)
    except NoSteadyState:
        return None


def _base_solution(model, problem):
    """The steady state at e0 = 0 (settling run, gauges, Newton), cached per model, parameters and time."""
    base = problem.parameters.copy()
    if problem.eccentricity is not None:
        base[problem.eccentricity] = 0.0
    digest = hashlib.sha1(base.tobytes() + np.float64(problem.time).tobytes()).hexdigest()
    key = (model.name, model.manifest.get("symbolic_source_digest"), digest)
    if key in _BASE_SOLUTIONS:
        z, psi = _BASE_SOLUTIONS[key]
        problem.psi = psi.copy()
        return z.copy()
    problem.set_eccentricity(0.0)
    first_failure = None
    for step_scale in SETTLING_STEP_SCALES:
        try:
            z = problem.seat_pinions(problem.gauged(_settled_guess(model, base, problem.rate_map, step_scale)))
            problem.find_translation(z)
            z = np.append(z, 0.0)
            try:
                z, _ = problem.newton(z, NEWTON_TOLERANCE, iterations=40)
            except NoSteadyState:  # contacts at an edge, a pinion inside its backlash: relax, then Newton again
                z, _ = problem.newton(problem.relax(z), NEWTON_TOLERANCE, iterations=40)
            break
        except NoSteadyState as failure:
            # the settling run may have run at a step stable only where the contacts slip (the creep forces
            # saturated, a period-2 oscillation of a wheelset's spin): settle again with a shorter step
            first_failure = first_failure or failure
            if step_scale == SETTLING_STEP_SCALES[-1]:
                raise first_failure from None
    _BASE_SOLUTIONS[key] = (z.copy(), problem.psi.copy())
    return z


class _SteadyProblem:
    """The steady-running equations as a square system, and the solvers on it.

    z = (q, s, a): states, slip rates, uniform acceleration of the unit. Unknowns are
    z without the gauge coordinates (each group's rotor spin deviation, and the unit's
    first x coordinate as the anchor of its translation); equations are
    R(z) = q_ddot(q, V s) - a psi, one per state.
    """

    def __init__(self, model, p: np.ndarray, time: float):
        self.model, self.time = model, float(time)
        self.parameters = np.array(p, dtype=float)
        self.n = n = model.n
        velocity = model.function("steady_velocity")
        self.groups = g = len(model.manifest["steady_state_groups"])
        self.rate_map = np.column_stack([np.asarray(velocity(e, p)).ravel() for e in np.eye(g)])
        # gauge of each group: its fastest member (the rotor), whose angle carries the unbalance phase
        self.spin = [int(np.argmax(np.abs(self.rate_map[:, k]))) for k in range(g)]
        # each group's other member (the wheelset, whose angle turns the gear), and its rotor's mesh force
        self.partners = [int(np.argsort(np.abs(self.rate_map[:, k]))[-2]) for k in range(g)]
        self.mesh_outputs = _mesh_force_offsets(model, [model.state_names[i] for i in self.spin])
        self.acceleration = model.frozen_acceleration(time, p)
        names = model.parameter_names
        self.eccentricity = names.index(ECCENTRICITY) if ECCENTRICITY in names else None
        self.target_eccentricity = float(p[self.eccentricity]) if self.eccentricity is not None else 0.0
        self.longitudinal = [i for i, s in enumerate(model.manifest["states"])
                             if s["name"].endswith("_x") and s["unit"] == "m"]
        self.psi = np.zeros(n)
        self._factors = None  # LU factors of the last Jacobian (chord steps)
        self._jacobians_used = 0  # by the last Newton solve
        self.snaps = 0  # folds of the bearings passed by a snap (:meth:`snap`)
        self.names = model.state_names + [f"slip rate of group {k + 1}" for k in range(g)] + ["unit acceleration"]

    # --- the start ---------------------------------------------------------------------
    def mesh_forces(self, z: np.ndarray) -> np.ndarray:
        """Each group's mesh force [N] (forward minus back flank) at z, from the model's outputs."""
        q, v = z[:self.n], self.rate_map @ z[self.n:self.n + self.groups]
        y = np.asarray(self.model.function("outputs")(q, v, self.time, self.parameters)).ravel()
        return y[self.mesh_outputs]

    def target_mesh_force(self) -> float:
        """The mesh force that balances each rotor's spin: (T - T_d) / R_p."""
        names = self.model.parameter_names
        p = self.parameters
        drag = p[names.index(DRAG_TORQUE)] if DRAG_TORQUE in names else 0.0
        return float((p[names.index(TORQUE)] - drag) / p[names.index(PINION_BASE_RADIUS)])

    def check_net_torque(self) -> None:
        """NoSteadyState if the net rotor torque is exactly 0 (T = T_d): no flank carries load, and each pinion
        may rest anywhere in its backlash (no unique steady state)."""
        if self.mesh_outputs is not None and self.target_mesh_force() == 0.0:
            raise NoSteadyState(f"no unique steady running state for {self.model.name}: at {TORQUE} = "
                                f"{DRAG_TORQUE} the net rotor torque is 0, so no gear flank carries load and each "
                                f"pinion may rest anywhere in its backlash", model=self.model.name, parameter=TORQUE,
                                requested=float(self.parameters[self.model.parameter_names.index(TORQUE)]))

    def seat_pinions(self, z: np.ndarray) -> np.ndarray:
        """z with each group's pinion on the flank that carries the net rotor torque, at the force that balances it.

        The settling run averages a pinion that rattles in its backlash; at light net torque (coasting: the
        drag alone, -50 N m, 563 N on the back flank) its mean lies inside the backlash, where no flank
        touches, the spin's row of the Jacobian is zero and Newton's step is meaningless. Turning the
        group's other member (the wheelset, with the gear) relative to the gauged rotor changes only the
        mesh's approach (its angle is cyclic), and the mesh force is monotone in it: a bracketed root
        (Brent) for F_m = (T - T_d) / R_p, per group. A net torque of exactly 0 leaves the pinion anywhere
        in its backlash: no unique steady state (NoSteadyState).
        """
        if self.mesh_outputs is None:
            return z
        target = self.target_mesh_force()
        self.check_net_torque()
        z = np.array(z, dtype=float)
        p = self.parameters
        names = self.model.parameter_names
        reach = (4 * p[names.index(HALF_BACKLASH)] + 4 * abs(target) / p[names.index(MESH_STIFFNESS)] + 1e-4)
        for k, member in enumerate(self.partners):
            per_angle = abs(self.rate_map[member, k] / self.rate_map[self.spin[k], k])  # gear turns slower
            span = reach * per_angle / p[names.index(PINION_BASE_RADIUS)]

            def excess(shift, member=member, k=k):
                trial = z.copy()
                trial[member] += shift
                return self.mesh_forces(trial)[k] - target

            low, high = excess(-span), excess(span)
            if not (np.isfinite(low) and np.isfinite(high)) or low * high > 0:
                continue  # no bracket (a pinion far off): leave it to Newton and the relaxation
            z[member] += optimize.brentq(excess, -span, span, xtol=1e-14 * max(1.0, span), rtol=1e-12)
        return z

    # --- gauges --------------------------------------------------------------------------
    def gauged(self, z: np.ndarray) -> np.ndarray:
        """(q, s) turned along each group so that its rotor's spin deviation is 0 (the mesh is unchanged)."""
        z = np.array(z, dtype=float)
        shift = np.array([z[i] / self.rate_map[i, k] for k, i in enumerate(self.spin)])
        z[:self.n] -= self.rate_map @ shift
        return z

    def find_translation(self, z: np.ndarray) -> None:
        """psi: the translation of the whole unit, +-1 on its x coordinates (each body's frame).

        The null vector of d q_ddot / d q_x by central differences (the x coordinates
        of the vehicle bodies and of the motors, whose frames are turned by 180 degrees),
        rounded to its signs and accepted if it changes no force.
        """
        self.psi = np.zeros(self.n)
        x = self.longitudinal
        if len(x) < 2:
            return
        h = 1e-8
        columns = []
        for i in x:
            plus, minus = z.copy(), z.copy()
            plus[i] += h
            minus[i] -= h
            columns.append((self.residual_qs(plus) - self.residual_qs(minus)) / (2 * h))
        jx = np.column_stack(columns)
        _, sv, vt = np.linalg.svd(jx, full_matrices=False)
        w = np.sign(vt[-1] / vt[-1][0])
        if sv[-1] < 1e-6 * sv[0] and np.linalg.norm(jx @ w) < 1e-6 * sv[0] * np.sqrt(len(x)):
            self.psi[x] = w

    @property
    def fixed(self) -> list[int]:
        """Indices into z of the gauge coordinates (rotor spins; the anchor of the translation)."""
        return self.spin + ([self.longitudinal[0]] if np.any(self.psi) else [])

    def free(self) -> np.ndarray:
        fixed = set(self.fixed)
        unknowns = [i for i in range(self.n + self.groups) if i not in fixed]
        if np.any(self.psi):
            unknowns.append(self.n + self.groups)  # a
        return np.array(unknowns)

    # --- equations -----------------------------------------------------------------------
    def set_eccentricity(self, e0: float) -> None:
        if self.eccentricity is not None:
            self.acceleration.parameters[self.eccentricity] = e0

    def residual_qs(self, z: np.ndarray) -> np.ndarray:
        return self.acceleration(z[:self.n], self.rate_map @ z[self.n:self.n + self.groups])

    def residual(self, z: np.ndarray) -> np.ndarray:
        """R(z) = q_ddot(q, V s) - a psi."""
        return self.residual_qs(z) - z[-1] * self.psi

    def jacobian(self, z: np.ndarray, r0: np.ndarray, columns: np.ndarray) -> np.ndarray:
        """dR/dz on the given columns of z, forward differences (the a column exactly, -psi)."""
        out = np.empty((self.n, columns.size))
        a_index = self.n + self.groups
        for k, i in enumerate(columns):
            if i == a_index:
                out[:, k] = -self.psi
                continue
            h = DIFFERENCE_STEP * max(1.0, abs(z[i]))
            z_h = z.copy()
            z_h[i] += h
            out[:, k] = (self.residual(z_h) - r0) / h
        return out

    # --- solvers -------------------------------------------------------------------------
    def newton(self, z: np.ndarray, tolerance: float, iterations: int = 12, jacobians: int | None = None):
        """Newton's method on the free unknowns with Armijo backtracking; (z, iterations) or NoSteadyState.

        Chord steps (Kelley, *Solving Nonlinear Equations with Newton's Method*, 2003, Sec. 2.4):
        the LU factors of the last Jacobian, kept across calls (continuation steps), are
        reused while each step cuts the residual by CHORD_CONTRACTION; a poorer step, or one
        the line search rejects, brings a fresh Jacobian. At most ``jacobians`` fresh ones.
        Stops below ``tolerance`` (max norm) or, once below RESIDUAL_TOLERANCE, where the
        rounding floor stops further progress.
        """
        free = self.free()
        if self._factors is not None and self._factors[0].shape[0] != free.size:
            self._factors = None
        r = self.residual(z)
        fresh, used = False, 0
        self._jacobians_used = 0
        for k in range(iterations + 1):
            worst = float(np.max(np.abs(r)))
            if not np.isfinite(worst):
                break
            if worst <= tolerance:
                return z, k
            if k == iterations:
                break
            if self._factors is None:
                if jacobians is not None and used >= jacobians:
                    break
                with warnings.catch_warnings():
                    warnings.simplefilter("ignore", linalg.LinAlgWarning)
                    self._factors = linalg.lu_factor(self.jacobian(z, r, free), check_finite=False)
                fresh, used = True, used + 1
                self._jacobians_used = used
            step = linalg.lu_solve(self._factors, r, check_finite=False)
            if not np.all(np.isfinite(step)):  # a singular Jacobian
                if fresh:
                    break
                self._factors = None
                continue
            norm, lam = np.linalg.norm(r), 1.0
            while lam >= (1e-4 if fresh else 0.5):
                trial = z.copy()
                trial[free] -= lam * step
                r_trial = self.residual(trial)
                if np.all(np.isfinite(r_trial)) and np.linalg.norm(r_trial) <= (1 - 1e-4 * lam) * norm:
                    break
                lam /= 2
            else:
                if not fresh:
                    self._factors = None  # retry from here with a fresh Jacobian
                    continue
                if worst <= RESIDUAL_TOLERANCE:
                    return z, k  # at the rounding floor
                break
            if not fresh and np.linalg.norm(r_trial) > CHORD_CONTRACTION * norm:
                self._factors = None
            z, r, fresh = trial, r_trial, False
        i = int(np.nanargmax(np.abs(r))) if np.any(np.isfinite(r)) else 0
        raise NoSteadyState(f"no steady running state found for {self.model.name}: Newton stops with a residual "
                            f"acceleration of {self.names[i]} of {r[i]:.3g} (tolerance {RESIDUAL_TOLERANCE:g})",
                            **self.where(), quantity=self.names[i], residual=float(r[i]),
                            tolerance=RESIDUAL_TOLERANCE)

    def relax(self, z: np.ndarray, iterations: int = 200) -> np.ndarray:
        """Pseudo-transient continuation (Kelley & Keyes 1998) in the free states alone.

        Slip rates, a and the gauges stay put, so every unknown is paired with its own
        equation and the steps follow the model's (overdamped) dynamics across contacts
        opening and closing; sigma halves at least on each accepted step, and grows
        four-fold on a rejected one (residual doubled or not finite).
        """
        fixed = set(self.fixed)
        states = np.array([i for i in range(self.n) if i not in fixed])
        r = self.residual(z)[states]
        sigma = 1e4
        for _ in range(iterations):
            norm = np.linalg.norm(r)
            if np.max(np.abs(r)) < 1e-5:
                break
            jac = self.jacobian(z, self.residual(z), states)[states]
            try:
                dq = np.linalg.solve(sigma * np.eye(states.size) - jac, r)
            except np.linalg.LinAlgError:
                sigma *= 4.0
                continue
            trial = z.copy()
            trial[states] += dq
            r_trial = self.residual(trial)[states]
            norm_trial = np.linalg.norm(r_trial)
            if not np.isfinite(norm_trial) or norm_trial > 2.0 * norm:
                sigma *= 4.0
                continue
            z, r = trial, r_trial
            sigma = max(sigma * min(norm_trial / norm, 0.5), 1e-6)
        return z

    def continue_in_eccentricity(self, z: np.ndarray) -> np.ndarray:
        """Natural-parameter continuation from e0 = 0 to the requested e0 (secant predictor, step halving)."""
        target = self.target_eccentricity
        e, step = 0.0, min(CONTINUATION_STEP, target)
        previous = None  # (e0, z) of the point before, for the secant predictor
        while e < target:
            e_next = target if target - e <= 1.25 * step else e + step
            final = e_next == target
            self.set_eccentricity(e_next)
            start = z if previous is None else z + (z - previous[1]) * (e_next - e) / (e - previous[0])
            try:
                z_next, _ = self.newton(start, NEWTON_TOLERANCE if final else 1e3 * NEWTON_TOLERANCE,
                                        iterations=60 if final else 30,
                                        jacobians=2 * JACOBIANS_PER_STEP if final else JACOBIANS_PER_STEP)
            except NoSteadyState:
                step /= 2
                if step < CONTINUATION_MIN_STEP:
                    e_next = min(e + SNAP_STEP, target)
                    self.set_eccentricity(e_next)
                    snapped = self.snap(z)
                    if snapped is None:
                        raise self._fold(z, e) from None
                    previous, z, e, step = None, snapped, e_next, CONTINUATION_STEP / 4
                continue
            previous, z, e = (e, z), z_next, e_next
            if self._jacobians_used <= 2:
                step *= 1.6
        return z

    def snap(self, z: np.ndarray):
        """The stable state the rotors snap to past a fold of the bearings (z beyond it), or None.

        A branch of the frozen statics ends where a roller of a bearing unloads and the ring rests on one
        roller alone: that gives no stiffness across the roller's line, the air-gap forces' negative stiffness
        (unbalanced magnetic pull and the centrifugal force of the rotor's offset, ~7.5e7 N/m) makes the
        state unstable, and the ring moves on to the next pair of rollers or across its clearance: a snap
        with hysteresis, not pull-in. The model's overdamped dynamics (:meth:`relax`) from the last state
        beyond the fold, then Newton, finds where it goes; it is accepted if no rotor touches its stator
        (every air-gap margin positive), else None (the fold is pull-in).
        """
        try:
            z_new, _ = self.newton(self.relax(z.copy(), iterations=SNAP_ITERATIONS), NEWTON_TOLERANCE, iterations=40)
        except NoSteadyState:
            return None
        q, v = z_new[:self.n], self.rate_map @ z_new[self.n:self.n + self.groups]
        y = np.asarray(self.model.function("outputs")(q, v, self.time, self.acceleration.parameters)).ravel()
        margins = [y[o["offset"]] for o in self.model.manifest["outputs"]
                   if o["name"].startswith("air_gap_margin") and o["size"] == 1]
        if not margins or min(margins) <= 0.0 or not np.all(np.isfinite(y)):
            return None
        self.snaps += 1
        return z_new

    def where(self) -> dict:
        """The model and the continued parameter with its requested value, for the errors of this solve."""
        if self.eccentricity is None:
            return {"model": self.model.name}
        return {"model": self.model.name, "parameter": ECCENTRICITY, "requested": self.target_eccentricity}

    def _fold(self, z: np.ndarray, e: float) -> PullIn:
        """The error where the branch ends at e0 = ``e`` [m] (the last converged point ``z``), with the rotors'
        smallest air-gap margin there if the model reports margins."""
        q, v = z[:self.n], self.rate_map @ z[self.n:self.n + self.groups]
        p = self.parameters.copy()
        if self.eccentricity is not None:
            p[self.eccentricity] = e
        y = np.asarray(self.model.function("outputs")(q, v, self.time, p)).ravel()
        margins = {o["name"]: float(y[o["offset"]]) for o in self.model.manifest["outputs"]
                   if o["name"].startswith("air_gap_margin") and o["size"] == 1}
        closest = min(margins, key=margins.get) if margins else None
        there = f"; there the smallest {closest} is {margins[closest] * 1e3:.3g} mm" if margins else ""
        return PullIn(f"no steady running state for {self.model.name} at {ECCENTRICITY} = "
                      f"{self.target_eccentricity * 1e3:.4g} mm: the steady state followed from e0 = 0 ends in a fold "
                      f"at e0 = {e * 1e3:.4f} mm{there}: the air-gap forces' negative stiffness overtakes the rotor's "
                      f"support (static pull-in towards the stator)", **self.where(), branch_end=e,
                      output=closest, value=margins[closest] if margins else np.nan, unit="m")

    # --- result --------------------------------------------------------------------------
    def finish(self, z: np.ndarray):
        """(q, q_dot) with the unit centred (mean x = 0), after the final checks."""
        self.set_eccentricity(self.target_eccentricity)
        if np.any(self.psi):
            centred = z.copy()
            x = self.longitudinal
            centred[:self.n] -= self.psi * (self.psi[x] @ z[x]) / len(x)
            if np.max(np.abs(self.residual(centred))) <= np.max(np.abs(self.residual(z))) + NEWTON_TOLERANCE:
                z = centred
        r = self.residual(z)
        worst = int(np.argmax(np.abs(r)))
        if not np.all(np.isfinite(r)) or abs(r[worst]) > RESIDUAL_TOLERANCE:
            raise NoSteadyState(f"no steady running state found for {self.model.name}: residual acceleration of "
                                f"{self.names[worst]} is {r[worst]:.3g} (tolerance {RESIDUAL_TOLERANCE:g})",
                                **self.where(), quantity=self.names[worst], residual=float(r[worst]),
                                tolerance=RESIDUAL_TOLERANCE)
        q, v = z[:self.n].copy(), self.rate_map @ z[self.n:self.n + self.groups]
        _check_output_limits(self.model, q, v, self.time, self.parameters, self.where())
        drift = float(z[-1])
        if abs(drift) > DRIFT_WARNING:
            warnings.warn(f"the steady running state of {self.model.name} accelerates the whole unit uniformly at "
                          f"{drift:.3g} m/s^2: the centrifugal forces on the rotors, frozen at t = {self.time:g} s, "
                          f"have a net longitudinal part that nothing reacts", SteadyStateWarning, stacklevel=5)
        return q, v


@contextlib.contextmanager
def _single_threaded_blas():
    """OpenBLAS on one thread while the steady state is solved (what threadpoolctl does, by ctypes).

    The dense LU of a ~450-state Jacobian takes a few ms on one thread; on a machine
    whose cores are busy, OpenBLAS's threads wait for each other and it takes 50 times
    longer. Only the OpenBLAS builds numpy and scipy ship are touched, and restored after.
    """
    restore = []
    try:
        with open("/proc/self/maps") as maps:
            paths = sorted({line.split()[-1] for line in maps if "openblas" in line.lower() and ".so" in line})
        for path in paths:
            lib = ctypes.CDLL(path)
            for prefix, suffix in (("scipy_openblas", "64_"), ("scipy_openblas", ""), ("openblas", "64_"),
                                   ("openblas", "")):
                setter = getattr(lib, f"{prefix}_set_num_threads{suffix}", None)
                getter = getattr(lib, f"{prefix}_get_num_threads{suffix}", None)
                if setter is not None and getter is not None:
                    restore.append((setter, int(getter())))
                    setter(1)
                    break
    except (OSError, AttributeError, ValueError):
        pass
    try:
        yield
    finally:
        for setter, threads in restore:
            setter(threads)


def _check_output_limits(model, q, v, time, p, where: dict) -> None:
    """Outputs with a declared limit (e.g. the FM's in-step shaft balance) must hold in the steady state:
    NoSteadyState if one does not, PullIn if its limit is declared as the rotor pulled onto the stator."""
    limited = [o for o in model.manifest["outputs"] if o.get("limit") is not None]
    if not limited:
        return
    y = model.evaluate("outputs", q, v, time, p)[0]
    for o in limited:
        value = np.abs(y[o["offset"]:o["offset"] + o["size"]])
        if not np.all(value <= o["limit"]):
            message = (f"no steady running state for {model.name}: {o['name']} = {np.max(value):.3g} "
                       f"{o['unit']} exceeds its limit {o['limit']:g} ({o.get('limit_reason', '')})")
            if is_pull_in_limit(o):
                raise PullIn(message, **where, output=o["name"], value=float(np.max(value)), limit=o["limit"],
                             unit=o["unit"])
            raise NoSteadyState(message, **where)
