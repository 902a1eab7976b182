"""The simulation driver: Python hands the compiled time loop blocks of samples.

A compiled model runs in tmdyn's C loop (``runtime/native/fixed_step.c``), which calls
the generated ``sample_<method>`` once per output sample and ``step_<method>`` for the
steps between, for a block of samples per call. Without a compiler, each call of a
generated ``chunk_<method>_<d>`` advances ``samples_per_chunk`` samples of ``d`` steps
on CasADi's virtual machine. Here: option checks, the initial state
(:mod:`tmdyn.runtime.statics`), the step and its bound (:mod:`tmdyn.runtime.stability`), the
output interval, and the loops; each block of samples is checked (divergence, limits,
progress) by :mod:`tmdyn.runtime.run_checks`. The adaptive method ("dopri5") has its own
compiled loop, driven the same way: :mod:`tmdyn.runtime.adaptive`.
"""
from __future__ import annotations

import ctypes
import dataclasses
import math
import warnings

import numpy as np

from . import native_calls
from .adaptive import simulate_adaptive
from .core import BufferedChunk
from .errors import OptionError, StepSizeWarning, TmdynError, UnstableStepError
from .irregularity import TrackIrregularity
from .parameters import Parameters
from .result import Result
from .run_checks import BlockSizes, SampleRows, describe, divergence_criteria, raise_diverged
from .stability import spectral_radii, stability_bound
from .statics import ECCENTRICITY as BALANCED_PARAMETER
from .statics import steady_state

FIXED_STEP_METHODS = ("zhai", "rk4")  # generated chunks (symbolic/codegen/integrators.py)
ADAPTIVE_METHODS = ("dopri5",)  # the compiled driver of runtime/adaptive.py
METHODS = FIXED_STEP_METHODS + ADAPTIVE_METHODS
STEPS_PER_PERIOD = 20  # default dt resolves the fastest linear mode with this many steps
ACCURACY_FRACTION = 0.5  # warn above this fraction of the stability bound
DEFAULT_BOUND_FRACTION = 0.25  # the default step stays below this fraction of the stability bound
WHOLE_MULTIPLE = 1e-9  # relative tolerance of "t_end a whole number of output intervals, the interval of steps"


def nice_step(dt_max: float) -> float:
    """The largest 1-2-5 value not above ``dt_max``."""
    exponent = math.floor(math.log10(dt_max))
    for mantissa in (5.0, 2.0, 1.0):
        value = mantissa * 10.0 ** exponent
        if value <= dt_max * (1 + 1e-12):
            return value
    return 10.0 ** exponent


def _positive_number(name: str, value, unit: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float, np.floating, np.integer)):
        raise OptionError(f"{name} must be a number in {unit}, got {value!r}")
    value = float(value)
    if not math.isfinite(value) or value <= 0:
        raise OptionError(f"{name} = {value:g} {unit}: must be a finite number > 0")
    return value


def whole_intervals(t_end: float, output_interval: float, default: str = "") -> int:
    """n with n output_interval = t_end [s] within a relative WHOLE_MULTIPLE: the samples after t = 0.

    A run ends on its last sample, so a t_end between two samples would end past it: refused.
    ``default``: how the interval was chosen if the caller did not give it (named in the message).
    """
    ratio = t_end / output_interval
    n = round(ratio)
    if n >= 1 and abs(n * output_interval - t_end) <= WHOLE_MULTIPLE * t_end:
        return n
    fitting = " or ".join(f"{k * output_interval:g}" for k in sorted({math.floor(ratio), math.ceil(ratio)}) if k >= 1)
    raise OptionError(f"t_end = {t_end:g} s is {ratio:.6g} output intervals of {output_interval:g} s"
                      f"{f' ({default})' if default else ''}; allowed: t_end a whole multiple of output_interval "
                      f"(within a relative {WHOLE_MULTIPLE:g}), e.g. t_end = {fitting} s, or an output_interval "
                      f"that divides t_end")


def whole_steps(output_interval: float, dt: float) -> int:
    """k with k dt = output_interval [s] within a relative WHOLE_MULTIPLE: the steps per sample."""
    k = round(output_interval / dt)
    if k < 1 or abs(k * dt - output_interval) > WHOLE_MULTIPLE * output_interval:
        raise OptionError(f"output_interval = {output_interval:g} s must be a whole multiple of dt = {dt:g} s "
                          f"(within a relative {WHOLE_MULTIPLE:g})")
    return k


LOADED_STARTS = ("static", "balanced")  # initial states at a loaded equilibrium (the step bound is taken there)


def initial_conditions(model, p: np.ndarray, key: bytes, initial_state, initial_velocity):
    """(q0, v0) of a run with the parameter vector ``p`` (its ``model.evaluation_key`` at t = 0: ``key``).

    ``initial_state``: "static" the static (steady running) state with the rotor's unbalance frozen at t = 0;
    "balanced" that of the rotor without its unbalance (``rotor_initial_eccentricity`` = 0), the mean over a
    revolution of the unbalance's rotating forces, for a light load where the frozen unbalance's pull exceeds
    what the bearings carry and no frozen state exists (docs/model/statics.md#balanced-start); "zero"; an array
    of n values or a dict of state names."""
    n = model.n
    steady_v = None
    if isinstance(initial_state, str):
        if initial_state == "static":
            q0, steady_v = steady_state(model, p, 0.0, key=key)
        elif initial_state == "balanced":
            balanced = np.array(p, dtype=float)
            if BALANCED_PARAMETER in model.parameter_names:
                balanced[model.parameter_names.index(BALANCED_PARAMETER)] = 0.0
            q0, steady_v = steady_state(model, balanced, 0.0)
        elif initial_state == "zero":
            q0 = np.zeros(n)
        else:
            raise OptionError(f"initial_state = {initial_state!r}: allowed 'static', 'balanced', 'zero', an array "
                              f"of {n} values or a dict of state names")
    elif isinstance(initial_state, dict):
        unknown = [k for k in initial_state if k not in model.state_names]
        if unknown:
            raise OptionError(f"initial_state has unknown states {unknown}; states are {model.state_names}")
        q0 = np.array([float(initial_state.get(k, 0.0)) for k in model.state_names])
    else:
        q0 = np.asarray(initial_state, dtype=float).ravel()
    if initial_velocity is not None:
        v0 = np.asarray(initial_velocity, dtype=float).ravel()
    else:
        v0 = steady_v if steady_v is not None else np.zeros(n)
    for name, x in (("initial_state", q0), ("initial_velocity", v0)):
        if x.shape != (n,) or not np.all(np.isfinite(x)):
            raise OptionError(f"{name} must be {n} finite values (states {model.state_names}), got shape {x.shape}")
    return q0, v0


def step_bound(model, p, key, method, q0, initial_state, v0=None):
    """(dt_bound, omega_max, omega_undamped): the stability bound at the initial state and at the loaded static
    state, whichever is tighter, its omega_max, and the fastest undamped mode of the two states.

    Contacts open at an unloaded start have no stiffness yet, so the bound there
    alone would be far too generous.
    """
    bound, omega = stability_bound(model, p, method, q0, v0, key=key)
    undamped = spectral_radii(model, p, q0, v0, key=key)[0]
    if not (isinstance(initial_state, str) and initial_state in LOADED_STARTS):
        try:
            loaded = stability_bound(model, p, method, key=key)
            undamped = max(undamped, spectral_radii(model, p, key=key)[0])
        except TmdynError as exc:
            warnings.warn(f"stability bound from the initial state only ({exc})", StepSizeWarning, stacklevel=3)
        else:
            if loaded[0] < bound:
                bound, omega = loaded
    return bound, omega, undamped


@dataclasses.dataclass
class RunSetup:
    """Everything a run starts from: checked options, the parameter vector, the initial state and the step."""

    params: Parameters
    p: np.ndarray  # [parameters; excitation table; time step (dt for Zhai, 0 for RK4)]
    profile: object  # the TrackIrregularity used, or None
    q0: np.ndarray
    v0: np.ndarray
    dt: float  # s (nan: adaptive)
    dt_bound: float  # s (nan: adaptive)
    omega_max: float  # rad/s (nan: adaptive)
    t_end: float  # s
    steps_per_sample: int  # (0: adaptive)
    n_samples: int
    output_interval: float  # s


def prepare_run(model, params: Parameters, t_end, dt, method, output_interval, initial_state, initial_velocity,
                allow_unstable_dt, track, seed, speed_kmh) -> RunSetup:
    """Check the options of :func:`simulate` and compute what the run starts from (nothing is integrated)."""
    if method not in METHODS:
        raise OptionError(f"method = {method!r}: allowed {list(METHODS)}")
    t_end = _positive_number("t_end", t_end, "s")
    if output_interval is not None:  # checked before the statics: a refused interval costs nothing
        output_interval = _positive_number("output_interval", output_interval, "s")
        if dt is not None and method in FIXED_STEP_METHODS:
            whole_steps(output_interval, _positive_number("dt", dt, "s"))
        whole_intervals(t_end, output_interval)
    if speed_kmh is not None:
        if "running_speed" not in model.parameter_names:
            raise OptionError(f"model {model.name!r} does not run on a track; speed_kmh applies to the locomotive "
                              f"models")
        params = params.replace(running_speed=f"{_positive_number('speed_kmh', speed_kmh, 'km/h')} km/h")
    table, profile = None, None
    if model.excitation is not None:
        if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
            raise OptionError(f"seed must be an integer >= 0, got {seed!r}")
        chosen = track if isinstance(track, TrackIrregularity) else ("none" if track is None else track, int(seed))
        table, profile = model.excitation_table(params, chosen, t_end)
    elif track is not None:
        raise OptionError(f"model {model.name!r} has no track; track = {track!r} applies to the locomotive models")
    # the equations (time step 0): statics and bounds are of them, looked up by one evaluation key
    p = model.parameter_vector(params, table)
    key = model.evaluation_key(p, 0.0)
    q0, v0 = initial_conditions(model, p, key, initial_state, initial_velocity)
    if method in ADAPTIVE_METHODS:
        if dt is not None:
            raise OptionError(f"dt = {dt!r}: {method} chooses its own steps; set rtol, atol or max_step instead "
                              f"(dt applies to {list(FIXED_STEP_METHODS)})")
        default = "dopri5's default" if output_interval is None else ""
        output_interval = 1e-4 if output_interval is None else output_interval
        n_samples = whole_intervals(t_end, output_interval, default)
        p[-1] = 0.0  # point values of the mesh stiffness, as for RK4
        return RunSetup(params, p, profile, q0, v0, math.nan, math.nan, math.nan, t_end, 0, n_samples,
                        output_interval)
    dt_bound, omega_max, omega_undamped = step_bound(model, p, key, method, q0, initial_state, v0)
    if dt is None:  # resolve the fastest oscillation; a heavily damped mode only needs to stay stable
        dt = nice_step(min(2 * math.pi / omega_undamped / STEPS_PER_PERIOD, DEFAULT_BOUND_FRACTION * dt_bound))
    dt = _positive_number("dt", dt, "s")
    if dt > dt_bound and not allow_unstable_dt:
        raise UnstableStepError(
            f"dt = {dt:g} s exceeds the stability bound {dt_bound:.3g} s of {method} for this model "
            f"(omega_max = {omega_max:.4g} rad/s at the initial state); use dt <= {nice_step(dt_bound):g} s")
    if dt > ACCURACY_FRACTION * dt_bound:
        warnings.warn(f"dt = {dt:g} s is {dt / dt_bound:.0%} of the stability bound {dt_bound:.3g} s; nonlinear "
                      f"contact stiffening may still destabilise the run", StepSizeWarning, stacklevel=4)
    default = f"the default: the multiple of dt = {dt:g} s nearest 1e-4 s" if output_interval is None else ""
    if output_interval is None:
        output_interval = dt * max(1, round(1e-4 / dt))
    steps_per_sample = whole_steps(output_interval, dt)
    n_samples = whole_intervals(t_end, output_interval, default)
    # the equations as the method steps them: Zhai's steps average the mesh stiffness over their
    # weight (symbolic.gear_mesh.averaged_square_wave_mesh_stiffness); RK4 takes point values.
    # The last entry is the time step (Model.parameter_vector's time_step, dt checked above).
    p[-1] = dt if method == "zhai" else 0.0
    return RunSetup(params, p, profile, q0, v0, dt, dt_bound, omega_max, t_end, steps_per_sample, n_samples,
                    output_interval)


def simulate(model, params: Parameters, t_end: float, dt: float | None = None, method: str = "zhai",
             output_interval: float | None = None, initial_state="static", initial_velocity=None,
             progress: bool = False, allow_unstable_dt: bool = False, runaway_limits: dict | None = None,
             track=None, seed: int = 0, speed_kmh: float | None = None, rtol: float | None = None,
             atol=None, max_step: float | None = None, max_steps: int | None = None):
    """Integrate ``model`` from t = 0 to ``t_end`` [s] and return a :class:`tmdyn.runtime.result.Result`.

    method: 'zhai' (default; Zhai's explicit two-step method) or 'rk4' at the fixed step dt, or
    'dopri5' (Dormand-Prince 5(4), adaptive: :mod:`tmdyn.runtime.adaptive`), which chooses its steps to keep
    each step's error estimate within atol + rtol |y| per state: rtol (default 1e-6), atol [unit of each
    state] (default rtol x :data:`tmdyn.runtime.adaptive.ABSOLUTE_SCALES`; a number, a dict unit -> value or
    2n values), max_step [s] (default: none), max_steps (default 1e7 steps in all).

    dt [s]: time step; default 1/20 of the period of the fastest undamped linear mode at
    the initial state, and at most 1/4 of the stability bound (which a heavily damped mode may set), on a
    1-2-5 grid. output_interval [s]: spacing of the
    stored samples, a multiple of dt (default: the multiple closest to 1e-4 s; 1e-4 s for
    dopri5), and t_end a whole number of them (else OptionError: a run ends on a sample).
    initial_state: 'static' (equilibrium with the forcing frozen at t = 0),
    'zero', an array, or a dict of state values. A dt beyond the estimated
    stability bound raises UnstableStepError unless ``allow_unstable_dt``.
    track: for models that read a track irregularity (the locomotive), a
    :class:`tmdyn.runtime.irregularity.TrackIrregularity` or a case (1 'none',
    2 'measured', 3 'aar6', 4 'aar5'; default none), generated with ``seed``; the
    profile is stored with the result. speed_kmh [km/h]: the running speed (sets
    the parameter ``running_speed``), for the locomotive models.
    """
    adaptive_options = {"rtol": rtol, "atol": atol, "max_step": max_step, "max_steps": max_steps}
    if method in FIXED_STEP_METHODS:
        given = [k for k, v in adaptive_options.items() if v is not None]
        if given:
            verb = "applies" if len(given) == 1 else "apply"
            raise OptionError(f"{', '.join(given)} {verb} to method {ADAPTIVE_METHODS[0]!r}, not to {method!r}, "
                              f"whose step is dt")
    run = prepare_run(model, params, t_end, dt, method, output_interval, initial_state, initial_velocity,
                      allow_unstable_dt, track, seed, speed_kmh)
    if method in ADAPTIVE_METHODS:
        return simulate_adaptive(model, run, runaway_limits, progress, **adaptive_options)
    setting = {"method": method, "dt": run.dt}
    rows = SampleRows(model, run, divergence_criteria(model, runaway_limits), setting, progress)
    try:
        if model.library is not None and f"sample_{method}" in model.manifest["functions"]:
            _run_compiled_loop(model, run, rows, method, setting)
        else:
            _run_chunks(model, run, rows, method)
    finally:
        rows.close()
    return Result.from_samples(model, run.params, rows.data, **setting, t_end=run.t_end,
                               dt_bound=run.dt_bound, omega_max=run.omega_max, track=run.profile)


#: samples per call of the compiled loops: enough for about BLOCK_STEPS steps (Python's checks and
#: progress then cost nothing per step), in at most run_checks.BLOCK_BYTES of sample rows, and fewer where
#: a call would take longer than run_checks.BLOCK_SECONDS (progress and divergence checks at least that often)
BLOCK_STEPS = 20_000
FIRST_BLOCK_STEPS = 2_000  # a run's first call: its wall time sizes the calls after it


LOOP_DONE, LOOP_NOT_FINITE, LOOP_MODEL_FAILED = range(3)  # return codes of runtime/native/fixed_step.c
_LOOP_ARGUMENTS = ((ctypes.c_void_p,) * 6 + (ctypes.c_int,) * 3 + (ctypes.c_double, ctypes.c_void_p)
                   + (ctypes.c_int,) * 2 + (ctypes.c_void_p,) * 3 + (ctypes.POINTER(ctypes.c_int),))


class CompiledFixedStepLoop:
    """The compiled fixed-step loop of one run (``runtime/native/fixed_step.c``): per sample the model's
    ``sample_<method>`` (its first step and its row), then ``steps_per_sample - 1`` calls of ``step_<method>``.

    ``advance(count)`` runs ``count`` samples from the carry (which moves on) and returns their rows
    [t; q; q_dot; y], one column per sample (a view), and the loop's status.
    """

    def __init__(self, model, method: str, carry: np.ndarray, dt: float, p: np.ndarray, steps_per_sample: int,
                 samples_per_call: int):
        native_calls.check_integer_size(model)
        p, suffix = native_calls.loop_parameters(model, p)
        functions = [model.function(f"sample_{method}{suffix}"), model.function(f"step_{method}{suffix}")]
        self._library, entries = native_calls.entry_points(str(model.library.path),
                                                           tuple(f.name() for f in functions))
        self._work = native_calls.WorkArrays(functions)
        self._advance = native_calls.loop_entry("fixed_step.c", "tmdyn_fixed_step", "tmdyn_fixed_step_advance",
                                                _LOOP_ARGUMENTS)
        self.carry = np.array(carry, dtype=float)
        self._spare = np.zeros_like(self.carry)
        self.p = np.ascontiguousarray(p, dtype=float)
        row_size = functions[0].numel_out(1)
        self.rows = np.zeros((samples_per_call, row_size))  # C order: one sample per row
        self._written = ctypes.c_int(0)
        self._head = (*entries, *self._work.pointers, self.carry.size, row_size, 2 * model.n, float(dt),
                      self.p.ctypes.data, int(steps_per_sample))
        self._tail = (self.carry.ctypes.data, self._spare.ctypes.data, self.rows.ctypes.data,
                      ctypes.byref(self._written))

    def advance(self, count: int) -> tuple[np.ndarray, int]:
        if not 1 <= count <= self.rows.shape[0]:
            raise ValueError(f"count = {count}: must be in [1, {self.rows.shape[0]}]")
        status = self._advance(*self._head, count, *self._tail)
        return self.rows[:self._written.value].T, status


def _run_compiled_loop(model, run: "RunSetup", rows: "SampleRows", method: str, setting: dict) -> None:
    """Fill ``rows`` from the compiled fixed-step loop: blocks of samples, each checked by ``rows``."""
    k, n_samples = run.steps_per_sample, run.n_samples
    capacity = max(1, min(math.ceil(BLOCK_STEPS / k), rows.block_limit, n_samples))
    sizes = BlockSizes(math.ceil(FIRST_BLOCK_STEPS / k), capacity)
    loop = CompiledFixedStepLoop(model, method, model.initial_carry(run.q0, run.v0, run.p), run.dt, run.p, k,
                                 capacity)
    index = 0  # the sample the carry is at; the loop writes its row and those after it
    while index < n_samples:
        count = min(sizes.next(), n_samples - index)
        kept, status = loop.advance(count)
        rows.add(kept[:, 1:] if index == 0 else kept)  # sample 0 is the rows' first column already
        if status != LOOP_DONE:  # rows.add has raised for a row that is not finite; a failed call is left
            t_stop = float(loop.carry[3 * model.n] * run.dt)
            raise_diverged(model, run.params, rows.data[:, :rows.filled], t_stop, setting, run.profile, {},
                           f"the compiled model reported an error in one of its function calls "
                           f"({describe(setting)}, loop status {status})")
        index += count
    rows.add(_row_at_carry(model, loop.carry, run.dt, run.p)[:, None])  # the last sample: the carry's state


def _run_chunks(model, run: "RunSetup", rows: "SampleRows", method: str) -> None:
    """Fill ``rows`` from the generated chunk functions (the path without a compiler: CasADi's virtual
    machine runs each chunk), taking every sample of the chunk with the largest decimation that divides
    the steps per sample and dropping the rows in between."""
    dt, p, n_samples = run.dt, run.p, run.n_samples
    integ = model.manifest["integrators"]
    decimation = max(d for d in integ["decimations"] if run.steps_per_sample % d == 0)
    keep_every = run.steps_per_sample // decimation
    per_chunk = integ["samples_per_chunk"]
    chunk = model.function(f"chunk_{method}_{decimation}")
    runner = BufferedChunk(chunk, model.initial_carry(run.q0, run.v0, p), dt, p, pool=model.buffer_pool(chunk))
    raw_index = 0
    try:
        while rows.filled <= n_samples:
            # row j of a chunk is the state at step (raw_index + j) * decimation (a sample starts its
            # steps); raw index 0, t = 0, is the rows' first column
            first_j = (-raw_index) % keep_every or (keep_every if raw_index == 0 else 0)
            picks, count = sample_slice(first_j, keep_every, per_chunk, n_samples + 1 - rows.filled)
            raw_index += per_chunk
            if count == 1 and first_j == 0 and rows.filled == n_samples:
                # the last sample is the state the carry holds: no chunk for it
                rows.add(_row_at_carry(model, runner.carry, dt, p)[:, None])
            else:
                rows.add(runner.advance()[:, picks])
    finally:
        runner.release()


def sample_slice(first: int, every: int, rows: int, wanted: int) -> tuple[slice, int]:
    """(rows to keep, how many) of a chunk of ``rows`` rows: every ``every``-th from row ``first``, at most
    ``wanted`` of them."""
    count = min(len(range(first, rows, every)), wanted)
    return slice(first, first + every * (count - 1) + 1, every), count


def _row_at_carry(model, carry: np.ndarray, dt: float, p: np.ndarray) -> np.ndarray:
    """The sample row [t; q; q_dot; y] of the state a carry holds, as a chunk's first row would give it
    (t = k dt, the outputs from the same graph, warm from the carried solver memory)."""
    n = model.n
    q, v, t = carry[:n], carry[n:2 * n], carry[3 * n] * dt
    memory = carry[3 * n + 1:]
    y = (model.evaluate("outputs_warm", q, v, t, p, memory) if memory.size else
         model.evaluate("outputs", q, v, t, p))[0]
    return np.concatenate([[t], q, v, y])
