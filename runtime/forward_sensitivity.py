"""Forward sensitivities of a run: d(states, outputs)/d(parameters) along the whole time history.

The generated ``tangent_chunk_zhai_<d>`` functions carry the tangent-linear Zhai
integration (``symbolic/codegen/tangent_linear.py``) beside the nominal one, for
``m`` parameter directions per call, in compiled code. Here: the tangent of the
initial state, batching of the requested parameters into calls of ``m``
directions, and the labelled result.

Initial state. A run from the static state starts at q0(p) with R(q0, p) = 0,
R = q_ddot(q, v, 0, p), so by the implicit-function theorem
``(dR/dq) dq0 = -(dR/dp) dp``. For a model that runs on creep
(:mod:`tmdyn.runtime.statics`) the unknowns are q, the slip rates s (v = V(p) s) and
the unit's uniform acceleration a (R = q_ddot - a psi), and the statics' gauges
(each rotor's spin deviation, an anchor x coordinate) have zero tangent. The
Jacobian blocks come from the generated tangent function, a column batch at a time.

>>> from tmdyn import Model, Parameters
>>> model = Model.load("motor_rig_rigid")
>>> sens = model.sensitivity(Parameters.load("hx_locomotive"), 0.002, ["bearing_radial_clearance_db"])
>>> sens.derivative("mesh_force").dims
('wrt', 'time')
"""
from __future__ import annotations

from pathlib import Path

import casadi as ca
import numpy as np
import xarray as xr

from .core import BufferedChunk, point_values
from .errors import OptionError, TmdynError
from .files import atomic_path
from .integrate import prepare_run, sample_slice
from .parameters import Parameters
from .result import DIMENSION_BASE, NETCDF_ENGINE, Result, compressed
from .run_checks import check_divergence, divergence_criteria, progress_bar
from .statics import steady_state_gauges

GROUP = "sensitivity"  # netCDF group of the tangents in a saved SensitivityResult


def _directions(model, wrt) -> list[int]:
    if isinstance(wrt, str):
        wrt = [w.strip() for w in wrt.split(",") if w.strip()]
    wrt = list(wrt)
    if not wrt:
        raise OptionError("wrt: name at least one parameter")
    names = model.parameter_names
    unknown = [w for w in wrt if w not in names]
    if unknown:
        raise OptionError(f"wrt: {unknown} are not parameters of {model.name!r}; allowed: {names}")
    if len(set(wrt)) != len(wrt):
        raise OptionError(f"wrt: {wrt} names a parameter twice")
    return [names.index(w) for w in wrt]


def _memory(model, q, v, p) -> list:
    """The solver memory at (q, v, t = 0) as the extra argument of the warm tangent functions ([] if none).

    The warm solves start at the cold solves' roots there, so they return the same values and tangents.
    """
    return [model.solver_memory(q, v, p)] if model.memory_size else []


def _tangent(model, q, v, p, dq, dv, dp):
    """(q_ddot, d q_ddot) at time 0 for the columns of dq, dv, dp (batched by the model's m).

    One buffered call (:meth:`tmdyn.runtime.core.CompiledModel.prepared_call`) per batch: the parameter vector (with
    the locomotive's excitation table, 32 876 numbers) is bound once, not converted per call.
    """
    f = model.function("acceleration_tangent")
    n, m = model.n, f.size2_in(4)
    cols = dq.shape[1]
    seeds = [np.zeros((x.shape[0], m)) for x in (dq, dv, dp)]
    call = model.prepared_call("acceleration_tangent", q, v, 0.0, p, *seeds, *_memory(model, q, v, p))
    out = np.zeros((n, cols))
    for start in range(0, max(cols, 1), m):  # one call at least: q_ddot itself
        width = min(m, cols - start)
        for slot, x in zip((4, 5, 6), (dq, dv, dp)):
            block = np.zeros((x.shape[0], m))
            block[:, :width] = x[:, start:start + width]
            call.inputs[slot][:] = block.ravel(order="F")  # CasADi's matrices are column-major
        a, da = call()[:2]
        out[:, start:start + width] = da.reshape(n, m, order="F")[:, :width]
    return a.copy(), out


def initial_tangent(model, params: Parameters, p: np.ndarray, q0, v0, dp: np.ndarray, static: bool):
    """(dq0, dv0) [per unit of each direction] of the start, by the implicit-function theorem (module docstring)."""
    n, k = model.n, dp.shape[1]
    if not static:
        return np.zeros((n, k)), np.zeros((n, k))
    zeros = np.zeros((n, k))
    n_b = dp.shape[0]
    _, r_p = _tangent(model, q0, v0, p, zeros, zeros, dp)
    _, j_q = _tangent(model, q0, v0, p, np.eye(n), np.zeros((n, n)), np.zeros((n_b, n)))
    groups = len(model.manifest.get("steady_state_groups") or [])
    if not groups:
        try:
            dq0 = np.linalg.solve(j_q, -r_p)
        except np.linalg.LinAlgError:
            raise TmdynError(f"the static state of {model.name} is singular (a free direction); its tangent "
                             f"is undefined, start from initial_state='zero' or an array instead") from None
        return dq0, np.zeros((n, k))
    # the statics' gauges: each rotor's spin deviation, and (if the unit can translate) an anchor x
    # coordinate, held fixed; the residual there is q_ddot - a psi with a uniform acceleration a
    gauges = steady_state_gauges(model, p, q0, v0)
    rate_map, rates = gauges["rate_map"], gauges["rates"]
    velocity = model.function("steady_velocity")
    # d(V s)/dp along each direction, by forward AD of the serialized steady_velocity
    s_sym, p_sym = ca.MX.sym("s", groups), ca.MX.sym("p", p.size)
    dp_full = ca.DM(np.vstack([dp, np.zeros((p.size - n_b, k))]))
    dv_rate = ca.Function("dv", [s_sym, p_sym], [ca.jtimes(velocity(s_sym, p_sym), p_sym, dp_full)])
    dv_fixed = np.asarray(dv_rate(rates, p)).reshape(n, k)
    _, j_v_map = _tangent(model, q0, v0, p, np.zeros((n, groups)), rate_map, np.zeros((n_b, groups)))
    _, r_v = _tangent(model, q0, v0, p, zeros, dv_fixed, np.zeros((n_b, k)))
    psi = np.asarray(gauges["psi"], dtype=float)
    fixed = gauges["fixed"]
    columns = [j_q, j_v_map] + ([-psi[:, None]] if np.any(psi) else [])
    width = n + groups + (1 if np.any(psi) else 0)
    gauge = np.zeros((len(fixed), width))
    gauge[np.arange(len(fixed)), fixed] = 1.0
    system = np.vstack([np.hstack(columns), gauge])
    rhs = np.vstack([-(r_p + r_v), np.zeros((len(fixed), k))])
    try:
        solution = np.linalg.solve(system, rhs)
    except np.linalg.LinAlgError:
        raise TmdynError(f"the steady state of {model.name} is singular under its gauges; its tangent is "
                         f"undefined") from None
    dq0, ds = solution[:n], solution[n:n + groups]
    return dq0, rate_map @ ds + dv_fixed


def simulate_sensitivity(model, params: Parameters, t_end: float, wrt, dt: float | None = None,
                         output_interval: float | None = None, initial_state="static", progress: bool = False,
                         allow_unstable_dt: bool = False, runaway_limits: dict | None = None, track=None,
                         seed: int = 0, speed_kmh: float | None = None) -> "SensitivityResult":
    """The run of :func:`tmdyn.runtime.integrate.simulate` (Zhai) and the derivatives of every sample by ``wrt``.

    wrt: parameter names (a list or 'a,b,c'); the derivative is per SI unit of each
    parameter. The nominal samples are bit-identical to ``simulate``'s with the
    same options. Parameters beyond the generated number of directions run in
    further passes. An output that is not differentiable at a sample (a norm at
    zero, such as ``shaft_balance_residual`` at convergence) has a NaN tangent there.
    """
    index = _directions(model, wrt)
    names = [model.parameter_names[i] for i in index]
    if isinstance(initial_state, str) and initial_state == "balanced":
        raise OptionError("initial_state = 'balanced': not for sensitivities (that start is the state of other "
                          "parameters, without the unbalance); allowed 'static', 'zero', an array or a dict")
    run = prepare_run(model, params, t_end, dt, "zhai", output_interval, initial_state, None,
                      allow_unstable_dt, track, seed, speed_kmh)
    n, n_b = model.n, len(model.parameter_names)
    static = isinstance(initial_state, str) and initial_state == "static"
    dp_all = np.zeros((n_b, len(index)))
    dp_all[index, np.arange(len(index))] = 1.0
    equations = point_values(run.p)  # the static state is of the equations themselves
    dq0, dv0 = initial_tangent(model, run.params, equations, run.q0, run.v0, dp_all, static)
    integ = model.manifest["sensitivity"]
    m = integ["directions"]
    decimation = max(d for d in integ["decimations"] if run.steps_per_sample % d == 0)
    keep_every = run.steps_per_sample // decimation
    per_chunk = model.manifest["integrators"]["samples_per_chunk"]
    chunk = model.function(f"tangent_chunk_zhai_{decimation}")
    criteria = divergence_criteria(model, runaway_limits)
    a0, da0 = _tangent(model, run.q0, run.v0, run.p, dq0, dv0, dp_all)
    y0 = model.evaluate("outputs", run.q0, run.v0, 0.0, run.p)[0]
    n_y = y0.size
    rows = np.empty((1 + 2 * n + y0.size, run.n_samples + 1))  # the run's sample rows, filled as it goes
    rows[:, 0] = np.concatenate([[0.0], run.q0, run.v0, y0])
    # (time, wrt, row): the order the chunks write their sample tangents in, so each block is one copy
    tangents = np.zeros((run.n_samples + 1, len(index), 2 * n + n_y))
    for start in range(0, len(index), m):
        cols = list(range(start, min(start + m, len(index))))
        pad = m - len(cols)
        dp = np.pad(dp_all[:, cols], ((0, 0), (0, pad)))
        tangent0 = np.pad(np.vstack([dq0[:, cols], dv0[:, cols], da0[:, cols]]), ((0, 0), (0, pad)))
        dy_first = model.evaluate("outputs_tangent", run.q0, run.v0, 0.0, run.p, tangent0[:n].ravel(order="F"),
                                  tangent0[n:2 * n].ravel(order="F"), dp.ravel(order="F"),
                                  *_memory(model, run.q0, run.v0, run.p))[1].reshape(-1, m, order="F")
        tangents[0, cols, :] = np.vstack([tangent0[:2 * n], np.asarray(dy_first)])[:, : len(cols)].T
        runner = BufferedChunk(chunk, model.initial_carry(run.q0, run.v0, run.p, a0), run.dt, run.p, tangent0, dp,
                               pool=model.buffer_pool(chunk))
        stored, raw_index = 0, 0
        directions = slice(cols[0], cols[-1] + 1)
        bar = progress_bar(progress, run.t_end, f"{model.name} d/d{','.join(names[c] for c in cols)}")
        try:
            while stored < run.n_samples:
                samples, sample_tangents = runner.advance(), runner.sample_tangents
                # row j of a tangent chunk is the state after its steps: raw step index raw_index + j + 1
                picks, count = sample_slice((keep_every - 1 - raw_index) % keep_every, keep_every, per_chunk,
                                            run.n_samples - stored)
                raw_index += per_chunk
                if not count:
                    continue
                kept = samples[:, picks]
                if start == 0:
                    check_divergence(model, kept, criteria, n, rows[:, : 1 + stored], run.params,
                                     {"method": "zhai", "dt": run.dt}, run.profile)
                    rows[:, 1 + stored: 1 + stored + count] = kept
                # columns are sample-major: sample j, direction i at column j m + i; as (sample, direction, row)
                block = sample_tangents.reshape(sample_tangents.shape[0], m, per_chunk, order="F").transpose(2, 1, 0)
                block = block[picks, : len(cols)]
                # one sum screens the block (inf or nan make it non-finite; a finite overflow is checked in full)
                if not np.isfinite(block[..., : 2 * n].sum()) and not np.isfinite(block[..., : 2 * n]).all():
                    bad = int(np.argmax(~np.isfinite(block[..., : 2 * n]).all(axis=(0, 1))))
                    state = model.state_and_rate_names[bad]
                    raise TmdynError(f"the tangent of {state} by {[names[c] for c in cols]} is not finite near "
                                     f"t = {kept[0, -1]:.6g} s (a non-differentiable point: a contact exactly at "
                                     f"its onset, a clamp); perturb the parameters or shorten the run")
                tangents[1 + stored: 1 + stored + count, directions] = block
                stored += count
                if bar is not None:
                    bar.update(min(kept[0, -1], run.t_end) - bar.n)
        finally:
            runner.release()
            if bar is not None:
                bar.close()
    nominal = Result.from_samples(model, run.params, rows, method="zhai", dt=run.dt, t_end=run.t_end,
                                  dt_bound=run.dt_bound, omega_max=run.omega_max, track=run.profile)
    return SensitivityResult.from_tangents(model, run.params, nominal, rows[0], names, tangents.transpose(1, 2, 0))


def _tangent_dataset(m: dict, time, names, rows) -> xr.Dataset:
    units = {p["name"]: p["unit"] for p in m["parameters"]}
    n = len(m["states"])
    variables = {}

    def per(entry, long_name):
        return {"units": f"({entry['unit']})/(parameter unit, see wrt_units)", "long_name": f"d({long_name})/d(wrt)"}

    for i, s in enumerate(m["states"]):
        variables[s["name"]] = (("wrt", "time"), rows[:, i], per(s, s["description"]))
    for i, r in enumerate(m["rates"]):
        variables[r["name"]] = (("wrt", "time"), rows[:, n + i], per(r, r["description"]))
    base, dims = 2 * n, {}
    for o in m["outputs"]:
        block = rows[:, base + o["offset"]: base + o["offset"] + o["size"]]
        if o["size"] == 1:
            variables[o["name"]] = (("wrt", "time"), block[:, 0], per(o, o["description"]))
        else:
            dims[o["dims"][0]] = o["size"]
            variables[o["name"]] = (("wrt", "time", o["dims"][0]), np.transpose(block, (0, 2, 1)),
                                    per(o, o["description"]))
    coords = {"time": ("time", time, {"units": "s"}), "wrt": ("wrt", names)}
    coords.update({d: (d, np.arange(k) + DIMENSION_BASE.get(d, 0)) for d, k in dims.items()})
    return xr.Dataset(variables, coords=coords, attrs={
        "variant": m["variant"], "wrt_units": [units[w] for w in names],
        "method": "forward-mode AD through the compiled Zhai loop (discrete tangent)"})


class SensitivityResult:
    """A run and the derivatives of its samples: ``.result`` (the run), ``.tangents`` (xarray, dim ``wrt``).

    ``derivative(name)`` is d(name)/d(parameter) per SI unit of the parameter.
    ``.save(path)`` writes one netCDF file (the run at the root, the tangents in
    group 'sensitivity'), atomically; ``.load(path)`` reads it back.
    """

    def __init__(self, result: Result, tangents: xr.Dataset):
        self.result = result
        self.tangents = tangents

    @classmethod
    def from_tangents(cls, model, params, nominal: Result, time, names, tangent_rows) -> "SensitivityResult":
        """Label tangent rows (wrt, [dq; dq_dot; dy], time) like the run's samples, with a ``wrt`` dimension."""
        return cls(nominal, _tangent_dataset(model.manifest, time, list(names), tangent_rows))

    @property
    def wrt(self) -> list[str]:
        return [str(w) for w in self.tangents["wrt"].values]

    def derivative(self, name: str) -> xr.DataArray:
        if name not in self.tangents:
            raise OptionError(f"no derivative of {name!r}; available: {sorted(self.tangents.data_vars)}")
        return self.tangents[name]

    def save(self, path) -> Path:
        tangents = compressed(self.tangents)
        tangents.attrs["wrt_units"] = ",".join(tangents.attrs["wrt_units"])
        with atomic_path(path) as tmp:
            compressed(self.result.dataset).to_netcdf(tmp, engine=NETCDF_ENGINE)
            tangents.to_netcdf(tmp, mode="a", group=GROUP, engine=NETCDF_ENGINE)
        return Path(path)

    @classmethod
    def load(cls, path) -> "SensitivityResult":
        path = Path(path)
        if not path.is_file():
            raise OptionError(f"sensitivity file {str(path)!r} does not exist")
        result = Result.load(path)
        with xr.open_dataset(path, group=GROUP, engine=NETCDF_ENGINE) as ds:
            tangents = ds.load()
        tangents.attrs["wrt_units"] = str(tangents.attrs["wrt_units"]).split(",")
        return cls(result, tangents)
