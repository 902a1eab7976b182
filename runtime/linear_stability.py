"""Linear stability of steady running: the eigenvalues of a model linearised about its steady state, as modes
with frequency, damping and the states they live in, over the running speed, and the linear critical (hunting)
speed (docs/model/stability.md).

State matrix. With the Jacobians K = d q_ddot / d q and C = d q_ddot / d q_dot at the steady state (q0, q_dot0)
(runtime.linearisation), the first-order system of x = [q_c; q_dot] is

    x_dot = A x,   A = [[0, E], [K_c, C]],

q_c the positions of the non-cyclic coordinates, E the rows of the identity that pick their rates, K_c the columns
of K that belong to them. A cyclic coordinate (a wheelset's spin angle: manifest ``states[i]["cyclic"]``) enters no
force, so its column of K is zero; its position is left out, and with it a zero eigenvalue that is no mode.

Modes. An eigenvalue lambda = sigma + i omega of A (omega > 0: one of a complex pair; omega = 0: an aperiodic
mode) has the frequency f = omega / (2 pi) and the damping ratio zeta = -sigma / |lambda| (zeta < 0: it grows).
Its eigenvector's rate part v (all n rates: for the non-cyclic coordinates v = lambda times the position part)
says where it lives: state i has the share |v_i / s_i|^2 / sum_j |v_j / s_j|^2, with s = 1e-3 for metres and
radians (1 mm and 1 mrad weigh alike), 1 for other units; the sums run over the non-cyclic coordinates (the
spins follow every motion through the creep and the gears), unless they hold next to nothing of it (1e-9: a
pure spin mode).

Critical speed. V_c is the lowest running speed at which the least-damped oscillating mode has zeta = 0, among
the modes of at least DRIFT_FREQUENCY_HZ (slower ones, a period of over 10 s, are drifts of the whole unit, such as
the slow longitudinal one that the rotors' frozen centrifugal forces give the locomotive at high speed, not a
vehicle's hunting): a scan of the speed range brackets the first sign change of min zeta, bisection narrows the
bracket to the tolerance, and V_c is the zero of zeta interpolated linearly between the bracket's ends (within the
bracket, so within the tolerance of the crossing).
"""
from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from scipy.optimize import linear_sum_assignment

from .errors import NoSteadyState, OptionError, TmdynError
from .linearisation import jacobians
from .parameters import Parameters, catalogue
from .statics import steady_state

SPEED_PARAMETER = "running_speed"
SHARE_SCALES = {"m": 1e-3, "rad": 1e-3}  # what a unit of an eigenvector means when states of both kinds mix
SHARE_LISTED = 0.05  # a mode lists the states with at least this share of it
SPIN_MODE_SHARE = 1e-9  # below this share of the non-spinning states a mode is attributed to the spins
RIGID_BODY_RATE = 1e-6  # 1/s: an eigenvalue smaller than this is a neutral (rigid-body) motion, not a mode
DRIFT_FREQUENCY_HZ = 0.1  # Hz: slower oscillating modes are drifts, left out of the critical speed (docstring)
SCAN_STEP = 2.0  # m/s: the critical speed's scan spacing (at most; the scan has at least 3 points)
MATCH_COST_LIMIT = 1.0  # a mode at the next speed continues a track only below this cost (1 - MAC + distance)
MAX_SWEEP_POINTS = 10_000


class Mode(NamedTuple):
    """One eigenvalue of the linearisation (of a complex pair, the one with omega > 0).

    ``eigenvalue`` [1/s]; ``frequency_hz`` omega / 2 pi (0: aperiodic); ``damping_ratio`` -sigma / |lambda|
    (< 0: unstable); ``states``: (state name, share of the mode) for the states with at least
    :data:`SHARE_LISTED` of it, largest first (module docstring); ``shape``: the scaled rate part of the
    eigenvector, for following the mode from one speed to the next."""

    eigenvalue: complex
    frequency_hz: float
    damping_ratio: float
    states: tuple
    shape: np.ndarray

    @property
    def oscillating(self) -> bool:
        return self.frequency_hz > 0

    @property
    def dominant_state(self) -> str:
        """The state with the largest share."""
        return self.states[0][0]


class CriticalSpeed(NamedTuple):
    """The outcome of :func:`critical_speed`.

    ``speed`` [m/s]: V_c, NaN unless ``status`` is "crossing"; ``bracket`` (stable, unstable) speeds [m/s] of the
    last bisection step (for "stable": the range searched; "unstable_at_low": (low, low)); ``mode``: the least-damped
    oscillating mode at the unstable end (None if stable); ``status``: "crossing", "stable" (min zeta > 0 over the
    range) or "unstable_at_low" (already unstable at the lowest speed: V_c <= low); ``evaluations``: linearisations
    made by the search."""

    speed: float
    bracket: tuple
    mode: Mode | None
    status: str
    evaluations: int


class StabilitySweep(NamedTuple):
    """The modes of :func:`stability_sweep`, followed over the speeds: arrays over (speed, mode), NaN (and "")
    where a mode does not exist at a speed (it is aperiodic there).

    ``speeds`` [m/s]; ``eigenvalues`` [1/s] complex; ``frequency_hz``, ``damping_ratio``; ``dominant_state``,
    ``dominant_share``: the state with the largest share and its share; ``least_damping_ratio``,
    ``least_frequency_hz``, ``least_dominant_state`` (speed): of the least-damped oscillating mode among all (what
    V_c is defined on); ``critical``: a :class:`CriticalSpeed`, ``critical_method`` ("grid" or "bisection") and
    ``critical_tolerance`` [m/s] (NaN for "grid"); ``stopped``: why the sweep ended before its last speed ("" if
    it did not); provenance: ``variant``, ``parameter_set``, ``parameters`` (name, SI value, unit) of the model,
    ``lookups`` (table name, its source), ``model_digest``, ``casadi_version``, ``backend``."""

    speeds: np.ndarray
    eigenvalues: np.ndarray
    frequency_hz: np.ndarray
    damping_ratio: np.ndarray
    dominant_state: np.ndarray
    dominant_share: np.ndarray
    least_damping_ratio: np.ndarray
    least_frequency_hz: np.ndarray
    least_dominant_state: np.ndarray
    critical: CriticalSpeed
    critical_method: str
    critical_tolerance: float
    variant: str
    parameter_set: str
    parameters: tuple
    lookups: tuple
    model_digest: str
    casadi_version: str
    backend: str
    stopped: str = ""


# --- the state matrix and its modes ----------------------------------------------------------------------------
def _check_params(params) -> None:
    if not isinstance(params, Parameters):
        raise OptionError(f"params must be a runtime.Parameters, got {type(params).__name__}")


def state_matrix(model, params: Parameters) -> tuple[np.ndarray, list[str]]:
    """(A, names): the state matrix of the model linearised about its steady running at ``params`` (module
    docstring) and the names of x = [q_c; q_dot] (rates as ``<state>_dot``)."""
    _check_params(params)
    p = model.parameter_vector(params)
    q, q_dot = steady_state(model, p)
    d_q, d_q_dot = jacobians(model, q, q_dot, 0.0, p)
    states = model.manifest["states"]
    kept = np.array([i for i, s in enumerate(states) if not s.get("cyclic")], dtype=int)
    n, k = model.n, kept.size
    a = np.zeros((k + n, k + n))
    a[np.arange(k), k + kept] = 1.0
    a[k:, :k] = np.asarray(d_q)[:, kept]
    a[k:, k:] = d_q_dot
    if not np.all(np.isfinite(a)):
        bad = sorted({model.state_names[i] for i in np.nonzero(~np.isfinite(np.hstack([d_q, d_q_dot])))[0]})
        raise TmdynError(f"the linearisation of {model.name} about its steady state is not finite in the "
                         f"accelerations of {', '.join(bad)}")
    names = [states[i]["name"] for i in kept] + [s["name"] + "_dot" for s in states]
    return a, names


def linear_modes(model, params: Parameters) -> list[Mode]:
    """The modes of ``model`` linearised about its steady running at ``params``: one per complex pair and one per
    real eigenvalue (neutral ones, |lambda| < RIGID_BODY_RATE, left out), least damped first (ties: lower
    frequency first)."""
    a, _ = state_matrix(model, params)
    values, vectors = np.linalg.eig(a)
    n = model.n
    scales = np.array([SHARE_SCALES.get(s["unit"], 1.0) for s in model.manifest["states"]])
    spinning = np.array([bool(s.get("cyclic")) for s in model.manifest["states"]])
    names = model.state_names
    modes = []
    for k in range(values.size):
        lam = complex(values[k])
        if lam.imag < 0 or abs(lam) < RIGID_BODY_RATE:
            continue
        shape = vectors[-n:, k] / scales
        weight = np.abs(shape) ** 2
        # the spins (cyclic coordinates) ride along with every motion through the creep and the gears (a rotor
        # at 4.8 times its wheelset's rate): the mode is attributed to the other states, unless it is a spin mode
        moving = np.where(spinning, 0.0, weight)
        if moving.sum() >= SPIN_MODE_SHARE * weight.sum():
            weight = moving
        share = weight / max(float(weight.sum()), 1e-300)
        order = np.argsort(-share, kind="stable")
        listed = tuple((names[i], float(share[i])) for i in order if share[i] >= SHARE_LISTED) or \
            ((names[order[0]], float(share[order[0]])),)
        modes.append(Mode(lam, lam.imag / (2 * math.pi), -lam.real / abs(lam), listed, shape))
    modes.sort(key=lambda m: (m.damping_ratio, m.frequency_hz))
    return modes


def least_damped(modes: list[Mode], oscillating: bool = True) -> Mode:
    """The mode with the smallest damping ratio (among the oscillating ones by default)."""
    pool = [m for m in modes if m.oscillating] if oscillating else list(modes)
    if not pool:
        raise OptionError(f"no {'oscillating ' if oscillating else ''}mode in the linearisation "
                          f"({len(modes)} modes, all aperiodic)")
    return min(pool, key=lambda m: (m.damping_ratio, m.frequency_hz))


# --- speeds -------------------------------------------------------------------------------------------------
def speed_range() -> tuple[float, float]:
    """(lowest excluded, highest allowed) running speed [m/s] of the parameter catalogue."""
    entry = catalogue()[0][SPEED_PARAMETER]
    return float(entry["lower"]), float(entry["upper"])


def check_speed_model(model) -> None:
    """OptionError unless ``model`` has the running speed among its parameters."""
    if SPEED_PARAMETER not in model.parameter_names:
        raise OptionError(f"model {model.name!r} has no parameter {SPEED_PARAMETER!r}: its modes do not depend on "
                          f"a running speed; allowed: a model that runs on the track (e.g. wheelset_rig)")


def _is_number(value) -> bool:
    return not isinstance(value, bool) and isinstance(value, (int, float, np.integer, np.floating)) \
        and math.isfinite(value)


def _shown(value) -> str:
    return f"{float(value):g}" if _is_number(value) else repr(value)


def _check_speed(name: str, value) -> float:
    low, high = speed_range()
    if not _is_number(value) or not low < value <= high:
        raise OptionError(f"{name} = {_shown(value)} m/s: allowed a running speed in ({low:g}, {high:g}] m/s")
    return float(value)


def _check_range(low, high, tolerance) -> tuple[float, float, float]:
    low, high = _check_speed("low", low), _check_speed("high", high)
    if not low < high:
        raise OptionError(f"speed range low = {low:g} ... high = {high:g} m/s: allowed low < high")
    if not _is_number(tolerance) or not 0 < tolerance < high - low:
        raise OptionError(f"tolerance = {_shown(tolerance)} m/s: allowed 0 < tolerance < high - low = "
                          f"{high - low:g} m/s")
    return low, high, float(tolerance)


def _modes_at(model, params: Parameters, speed: float) -> list[Mode]:
    try:
        return linear_modes(model, params.replace(**{SPEED_PARAMETER: float(speed)}))
    except NoSteadyState as exc:  # say at which speed of a sweep or search
        if type(exc) is not NoSteadyState:  # a subclass (pull-in) keeps its own attributes
            raise
        raise NoSteadyState(f"at {SPEED_PARAMETER} = {speed:g} m/s: {exc}", model=exc.model, parameter=exc.parameter,
                            requested=exc.requested, branch_end=exc.branch_end, quantity=exc.quantity,
                            residual=exc.residual, tolerance=exc.tolerance) from exc


def _margin(modes: list[Mode]) -> tuple[float, Mode | None]:
    """(least damping ratio of the oscillating modes of at least DRIFT_FREQUENCY_HZ, that mode); (inf, None)
    without such modes."""
    pool = [m for m in modes if m.oscillating and m.frequency_hz >= DRIFT_FREQUENCY_HZ]
    if not pool:
        return math.inf, None
    mode = least_damped(pool)
    return mode.damping_ratio, mode


def _refine(model, params, a: float, za: float, b: float, zb: float, mode_b: Mode, tolerance: float,
            count: int) -> CriticalSpeed:
    """Bisection of [a, b] (zeta(a) > 0 >= zeta(b)) to b - a <= tolerance; V_c interpolated in the bracket."""
    while b - a > tolerance:
        mid = 0.5 * (a + b)
        z_mid, mode_mid = _margin(_modes_at(model, params, mid))
        count += 1
        if z_mid <= 0:
            b, zb, mode_b = mid, z_mid, mode_mid
        else:
            a, za = mid, z_mid
    speed = b if za == zb or not math.isfinite(za) else a + (b - a) * za / (za - zb)
    return CriticalSpeed(float(min(max(speed, a), b)), (float(a), float(b)), mode_b, "crossing", count)


def _first_crossing(model, params, speeds, margins, modes, tolerance, count) -> CriticalSpeed:
    if margins[0] <= 0:
        return CriticalSpeed(math.nan, (float(speeds[0]), float(speeds[0])), modes[0], "unstable_at_low", count)
    for k in range(1, len(speeds)):
        if margins[k] <= 0:
            return _refine(model, params, speeds[k - 1], margins[k - 1], speeds[k], margins[k], modes[k], tolerance,
                           count)
    return CriticalSpeed(math.nan, (float(speeds[0]), float(speeds[-1])), None, "stable", count)


def critical_speed(model, params: Parameters, low: float, high: float, tolerance: float = 0.01,
                   step: float = SCAN_STEP) -> CriticalSpeed:
    """The linear critical (hunting) speed in [``low``, ``high``] m/s: a scan at about ``step`` m/s (at least 3
    points) for the first sign change of the least-damped oscillating mode's damping ratio, bisection to
    ``tolerance`` m/s (module docstring). A mode that loses its damping and regains it between two scan points is
    not seen; a finer ``step`` sees it."""
    _check_params(params)
    check_speed_model(model)
    low, high, tolerance = _check_range(low, high, tolerance)
    if not _is_number(step) or not step > 0:
        raise OptionError(f"step = {_shown(step)} m/s: allowed a scan spacing > 0 m/s")
    speeds = np.linspace(low, high, max(3, int(math.ceil((high - low) / step)) + 1))
    margins, modes = [], []
    for k, speed in enumerate(speeds):
        z, mode = _margin(_modes_at(model, params, speed))
        margins.append(z)
        modes.append(mode)
        if z <= 0:  # the scan stops at the first unstable speed
            return _first_crossing(model, params, speeds[:k + 1], margins, modes, tolerance, k + 1)
    return _first_crossing(model, params, speeds, margins, modes, tolerance, len(speeds))


# --- the sweep ------------------------------------------------------------------------------------------------
def _match_cost(previous: Mode, mode: Mode) -> float:
    """1 - MAC of the scaled shapes + the eigenvalues' relative distance: 0 for the same mode."""
    a, b = previous.shape, mode.shape
    mac = abs(np.vdot(a, b)) ** 2 / max(float(np.vdot(a, a).real * np.vdot(b, b).real), 1e-300)
    distance = abs(mode.eigenvalue - previous.eigenvalue) / max(abs(mode.eigenvalue) + abs(previous.eigenvalue),
                                                                 RIGID_BODY_RATE)
    return (1.0 - mac) + distance


def _tracks(per_speed: list[list[Mode]]) -> list[dict]:
    """The oscillating modes followed from speed to speed (an optimal assignment on :func:`_match_cost`): a
    list of {speed index: Mode}. A mode matched above MATCH_COST_LIMIT, or none, starts a track of its own."""
    tracks: list[dict] = []
    open_tracks: list[int] = []  # the tracks that had a mode at the previous speed
    for k, modes in enumerate(per_speed):
        modes = [m for m in modes if m.oscillating]
        continued = []
        taken = set()
        if open_tracks and modes:
            cost = np.array([[_match_cost(tracks[t][k - 1], m) for m in modes] for t in open_tracks])
            rows, cols = linear_sum_assignment(cost)
            for r, c in zip(rows, cols):
                if cost[r, c] < MATCH_COST_LIMIT:
                    tracks[open_tracks[r]][k] = modes[c]
                    continued.append(open_tracks[r])
                    taken.add(c)
        for c, mode in enumerate(modes):
            if c not in taken:
                tracks.append({k: mode})
                continued.append(len(tracks) - 1)
        open_tracks = continued
    return tracks


def _speeds(speeds) -> np.ndarray:
    values = np.asarray(speeds, dtype=float).ravel() if not isinstance(speeds, (str, bytes)) else np.array([])
    if values.size < 2 or values.size > MAX_SWEEP_POINTS:
        raise OptionError(f"speeds: {values.size} values given; allowed 2 ... {MAX_SWEEP_POINTS} increasing running "
                          f"speeds [m/s]")
    for k, v in enumerate(values):
        _check_speed(f"speeds[{k}]", float(v))
    if not np.all(np.diff(values) > 0):
        k = int(np.argmax(~(np.diff(values) > 0)))
        raise OptionError(f"speeds[{k + 1}] = {values[k + 1]:g} m/s after {values[k]:g} m/s: allowed strictly "
                          f"increasing speeds")
    return values


def stability_sweep(model, params: Parameters, speeds, modes_kept: int = 6, critical_tolerance: float | None = None
                    ) -> StabilitySweep:
    """The oscillating modes at each of ``speeds`` [m/s] (increasing), followed from speed to speed; the
    ``modes_kept`` whose least damping ratio over the sweep is smallest are kept, least damped first.

    The critical speed: with ``critical_tolerance`` [m/s], bisection in the first interval of the sweep where the
    least damping ratio changes sign (:func:`critical_speed` with the sweep as its scan); without, the zero of
    zeta interpolated linearly in that interval ("grid"). A speed without steady running ends the sweep there:
    the speeds before it are kept and ``stopped`` says why (NoSteadyState if it is the first). Deterministic: the
    same inputs give the same numbers."""
    _check_params(params)
    check_speed_model(model)
    values = _speeds(speeds)
    if isinstance(modes_kept, bool) or not isinstance(modes_kept, (int, np.integer)) or modes_kept < 1:
        raise OptionError(f"modes_kept = {modes_kept!r}: allowed a whole number >= 1")
    if critical_tolerance is not None:
        _check_range(values[0], values[-1], critical_tolerance)
    per_speed, stopped = [], ""
    for speed in values:
        try:
            per_speed.append(_modes_at(model, params, speed))
        except NoSteadyState as exc:
            if not per_speed or type(exc) is not NoSteadyState:
                raise
            stopped = f"the sweep stopped at {speed:g} m/s: {exc}"
            break
    values = values[:len(per_speed)]
    margins, least = zip(*(_margin(modes) for modes in per_speed))
    tracks = _tracks(per_speed)
    ranked = sorted(range(len(tracks)), key=lambda t: (min(m.damping_ratio for m in tracks[t].values()),
                                                       min(tracks[t]), t))[:int(modes_kept)]
    shape = (values.size, len(ranked))
    eig = np.full(shape, complex(math.nan, math.nan))
    zeta, frequency, share = np.full(shape, math.nan), np.full(shape, math.nan), np.full(shape, math.nan)
    dominant = np.full(shape, "", dtype=object)
    for j, t in enumerate(ranked):
        for k, mode in tracks[t].items():
            eig[k, j], zeta[k, j], frequency[k, j] = mode.eigenvalue, mode.damping_ratio, mode.frequency_hz
            dominant[k, j], share[k, j] = mode.states[0]
    if critical_tolerance is None:
        critical = _grid_crossing(values, np.array(margins), list(least))
        method = "grid"
    else:
        critical = _first_crossing(model, params, values, list(margins), list(least), critical_tolerance, len(values))
        method = "bisection"
    names = model.parameter_names
    units = {e["name"]: e["unit"] for e in model.manifest["parameters"]}
    vector = params.vector(names)
    return StabilitySweep(
        speeds=values, eigenvalues=eig, frequency_hz=frequency, damping_ratio=zeta,
        dominant_state=dominant, dominant_share=share, least_damping_ratio=np.array(margins, dtype=float),
        least_frequency_hz=np.array([math.nan if m is None else m.frequency_hz for m in least]),
        least_dominant_state=np.array(["" if m is None else m.dominant_state for m in least], dtype=object),
        critical=critical, critical_method=method,
        critical_tolerance=math.nan if critical_tolerance is None else float(critical_tolerance),
        variant=model.name, parameter_set=params.name,
        parameters=tuple((n, float(v), units[n]) for n, v in zip(names, vector)),
        lookups=tuple((e["name"], model.lookup(e["name"]).source) for e in model.lookup_tables),
        model_digest=str(model.manifest.get("symbolic_source_digest", "")),
        casadi_version=str(model.manifest.get("casadi_version", "")), backend=model.backend, stopped=stopped)


def _grid_crossing(speeds: np.ndarray, margins: np.ndarray, least: list) -> CriticalSpeed:
    """The first sign change of the least damping ratio on the sweep's grid, its zero interpolated linearly."""
    n = len(speeds)
    if margins[0] <= 0:
        return CriticalSpeed(math.nan, (float(speeds[0]), float(speeds[0])), least[0], "unstable_at_low", n)
    for k in range(1, n):
        if margins[k] <= 0:
            a, b, za, zb = speeds[k - 1], speeds[k], margins[k - 1], margins[k]
            speed = b if za == zb or not math.isfinite(za) else a + (b - a) * za / (za - zb)
            return CriticalSpeed(float(speed), (float(a), float(b)), least[k], "crossing", n)
    return CriticalSpeed(math.nan, (float(speeds[0]), float(speeds[-1])), None, "stable", n)
