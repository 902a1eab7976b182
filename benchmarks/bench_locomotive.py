#!/usr/bin/env python
"""Issue 4: the compiled locomotive models against numpy + scipy, and their cost figures.

Compared in one run, from the steady running state ``model.steady_state(p)`` of the
parameter set ``hx_locomotive`` (80 km/h), zero track irregularity, mesh stiffness
varying (square wave), all motor forces on (UMP, gear errors, rub: the numpy
reference ``benchmarks/numpy_locomotive.py`` has them all):

* tmdyn ``model.simulate(p, t_end, dt=..., method=...)`` of ``locomotive_rigid`` (Zhai, RK4)
  and ``locomotive_flexible`` (Zhai), and the generated chunk functions alone
  (``runtime.integrate.BufferedChunk``, as ``simulate`` calls them, without its setup);
* ``scipy.integrate.solve_ivp`` (RK45, DOP853, LSODA) on the numpy right-hand side of
  ``locomotive_rigid`` (the spatial vehicle; it reads the model's contact-geometry table).

Accuracy: error = max over the output samples (every 1e-4 s, t = 0 included) and over
rotor_i_x, rotor_i_z (i = 1..4) of |state - ref| / range(ref state). Reference: DOP853
at rtol 1e-10 on the numpy equations, cross-checked against compiled RK4 at dt = 1e-6 s.
Each method gets the cheapest setting on a fixed grid whose error is <= the target.

Also: per-step cost of both compiled variants (long run), generated C sizes, cold compile
of each variant into an empty TMDYN_CACHE_DIR, generation time (``write_variant`` into a
temporary directory, in a subprocess), wall time of 1 s of running of
``locomotive_flexible`` on the 'measured' track (seed 1, output every 1e-3 s), and its peak
memory (VmHWM of a child process), for 10 s with ``--long``.

    PYTHONPATH=. .venv/bin/python benchmarks/bench_locomotive.py [--quick] [--long]

Markdown to stdout, progress to stderr.
"""
from __future__ import annotations

import argparse
import json
import math
import os
import resource
import subprocess
import sys
import time
import warnings
from pathlib import Path

import numpy as np
from scipy.integrate import solve_ivp

ROOT = Path(__file__).resolve().parents[1]
for _path in (ROOT, ROOT / "benchmarks"):
    if str(_path) not in sys.path:
        sys.path.insert(0, str(_path))

from bench_rig import cold_compile_seconds, machine  # noqa: E402 (after the path set-up above)
from bench_rig import fmt_ms as ms  # noqa: E402
from numpy_locomotive import LocomotiveRigid, parameters_from  # noqa: E402

from tmdyn import generated  # noqa: E402
from tmdyn.runtime import Model, Parameters, TmdynError  # noqa: E402
from tmdyn.runtime.core import BufferedChunk  # noqa: E402
from tmdyn.runtime.errors import StepSizeWarning  # noqa: E402

RIGID, FLEXIBLE = "locomotive_rigid", "locomotive_flexible"
PARAMETER_SET = "hx_locomotive"
SAMPLE_INTERVAL = 1e-4
STEPS_PER_SAMPLE = (1, 2, 3, 4, 5, 8, 10, 20, 25, 40, 50, 100)    # dt = SAMPLE_INTERVAL / k
RTOLS = tuple(10.0 ** (-e / 2) for e in range(4, 19))               # 1e-2 ... 1e-9, half decades
IVP_METHODS = ("RK45", "DOP853", "LSODA")
REFERENCE = {"method": "DOP853", "rtol": 1e-10, "atol": 1e-14}
CROSS_CHECK_DT = 1e-6
ERROR_STATES = tuple(f"rotor_{i}_{d}" for i in range(1, 5) for d in ("x", "z"))
SPEEDUP_TARGET = 100.0
SLOW_IVP = 20.0  # s: a solve_ivp run slower than this is timed once (in its sweep), not repeated
IVP_TIME_CAP = 120.0  # s: a solve_ivp method slower than this per run is dropped from the sweep


def peak_rss_mb() -> float:
    """Peak resident set of this process (VmHWM; ru_maxrss would include the parent's RSS at fork on Linux)."""
    try:
        for line in Path("/proc/self/status").read_text().splitlines():
            if line.startswith("VmHWM:"):
                return int(line.split()[1]) / 1024
    except OSError:
        pass
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024


def log(*args):
    print(*args, file=sys.stderr, flush=True)


def quiet():
    warnings.simplefilter("ignore", StepSizeWarning)


class Compiled:
    """A compiled variant from its steady state: chunk runs straight into numpy buffers."""

    def __init__(self, variant: str, params: Parameters):
        t0 = time.perf_counter()
        self.model = Model.load(variant)
        self.load_s = time.perf_counter() - t0
        if self.model.backend != "compiled":
            raise SystemExit("no C compiler: the benchmark needs the compiled models")
        self.params, m = params, self.model
        self.n = m.n
        t0 = time.perf_counter()
        self.q0, self.v0 = m.steady_state(params)
        self.steady_s = time.perf_counter() - t0
        self.y0 = np.concatenate([self.q0, self.v0])
        integ = m.manifest["integrators"]
        self.decimations, self.per_chunk = integ["decimations"], integ["samples_per_chunk"]

    def chunks(self, method: str, dt: float, t_end: float):
        """A function running ``t_end`` of chunks; returns the states at every SAMPLE_INTERVAL."""
        k = round(SAMPLE_INTERVAL / dt)
        assert abs(k * dt - SAMPLE_INTERVAL) < 1e-9 * SAMPLE_INTERVAL
        d = max(x for x in self.decimations if k % x == 0)
        keep = k // d
        n_samples = math.ceil(t_end / SAMPLE_INTERVAL - 1e-9)
        # a chunk's row j is the state at step (raw index) * d: sample m is raw row m * keep
        calls = math.ceil((n_samples * keep + 1) / self.per_chunk)
        chunk = self.model.function(f"chunk_{method}_{d}")
        # the parameter vector as simulate passes it: the time step of Zhai's method (mesh stiffness
        # averaged over each step), 0 for RK4
        pv = self.model.parameter_vector(self.params, time_step=dt if method == "zhai" else 0.0)
        carry0 = self.model.initial_carry(self.q0, self.v0, pv)
        rows = 1 + 2 * self.n

        def run():
            runner = BufferedChunk(chunk, carry0, dt, pv)
            out = [runner.advance()[:rows].copy() for _ in range(calls)]
            data = np.concatenate(out, axis=1)[:, keep::keep][:, :n_samples]
            return np.concatenate([self.y0[:, None], data[1:]], axis=1)
        return run, calls * self.per_chunk * d

    def simulate(self, method: str, dt: float, t_end: float):
        def run():
            with warnings.catch_warnings():
                quiet()
                result = self.model.simulate(self.params, t_end, dt=dt, method=method)
            return result
        return run

    def simulate_states(self, result) -> np.ndarray:
        ds = result.dataset
        names = self.model.state_names + [r["name"] for r in self.model.manifest["rates"]]
        return np.array([ds[name].values for name in names])


class Accuracy:
    def __init__(self, rigid: Compiled, t_end: float):
        self.t_end = t_end
        self.times = SAMPLE_INTERVAL * np.arange(math.ceil(t_end / SAMPLE_INTERVAL - 1e-9) + 1)
        self.rows = [rigid.model.state_names.index(s) for s in ERROR_STATES]
        model = rigid.model  # the contact table is data the numpy equations read, as the model does
        self.numpy = LocomotiveRigid(parameters_from(rigid.params, model.parameter_names),
                                     contact=np.asarray(model.lookup("contact_geometry").values),
                                     contact_grid=model.lookup_tables[0])
        self.y0 = rigid.y0
        t0 = time.perf_counter()
        sol = solve_ivp(self.numpy.rhs, (0.0, t_end), self.y0, t_eval=self.times, **REFERENCE)
        self.ref_s = time.perf_counter() - t0
        if not sol.success:
            raise SystemExit(f"reference solve failed: {sol.message}")
        self.ref, self.ref_nfev = sol.y, sol.nfev
        self.span = np.ptp(self.ref[self.rows], axis=1)
        self.scale = np.maximum(np.abs(self.ref).max(axis=1), 1e-12)

    def error(self, states) -> float:
        if states.shape != self.ref.shape or not np.all(np.isfinite(states[self.rows])):
            return math.inf
        return float(np.max(np.abs(states[self.rows] - self.ref[self.rows]).max(axis=1) / self.span))

    def ivp(self, method: str, rtol: float):
        kwargs = {"method": method, "rtol": rtol, "atol": rtol * self.scale, "t_eval": self.times}
        return lambda: solve_ivp(self.numpy.rhs, (0.0, self.t_end), self.y0, **kwargs)


def sweep_fixed(c: Compiled, acc: Accuracy, method: str, target: float, bound: float, tried: list):
    """The largest dt on the grid whose error is <= target; every (dt, error) tried goes to ``tried``."""
    for k in STEPS_PER_SAMPLE:
        dt = SAMPLE_INTERVAL / k
        if dt > bound:
            log(f"  {method} dt = {dt:.3g} s: beyond the stability bound {bound:.3g} s, skipped")
            continue
        try:
            err = acc.error(c.chunks(method, dt, acc.t_end)[0]())
        except TmdynError:
            err = math.inf
        log(f"  {method} dt = {dt:.3g} s: error {err:.3g}")
        tried.append((dt, err))
        if err <= target:
            return dt, err
    return None, None


def sweep_ivp(acc: Accuracy, method: str, target: float):
    for rtol in RTOLS:
        t0 = time.perf_counter()
        sol = acc.ivp(method, rtol)()
        seconds = time.perf_counter() - t0
        err = acc.error(sol.y) if sol.success else math.inf
        log(f"  {method} rtol = {rtol:.3g}: error {err:.3g}, nfev {sol.nfev}, {seconds:.2f} s")
        if err <= target:
            return rtol, err, sol.nfev, seconds
        if seconds > IVP_TIME_CAP:
            log(f"  {method}: dropped (one run takes more than {IVP_TIME_CAP:g} s)")
            break
    return None, None, None, None


def best_times(cases: dict, repeats: int) -> dict:
    for run in cases.values():
        run()
    best = dict.fromkeys(cases, math.inf)
    for r in range(repeats):
        for name, run in cases.items():
            t0 = time.perf_counter()
            run()
            best[name] = min(best[name], time.perf_counter() - t0)
        log(f"  timing round {r + 1}/{repeats} done")
    return best


cold_compile = cold_compile_seconds  # the rig benchmark's: compile into an empty temporary cache


def generation(variant: str) -> dict:
    """write_variant into a temporary directory, in a child process: wall time, peak memory."""
    code = ("import json, sys, time, tempfile, pathlib\n"
            "sys.path.insert(0, 'benchmarks')\n"
            "from bench_locomotive import peak_rss_mb\n"
            "from tmdyn.symbolic.codegen.generate import write_variant\n"
            "with tempfile.TemporaryDirectory() as d:\n"
            "    t0 = time.perf_counter()\n"
            f"    path = write_variant({variant!r}, pathlib.Path(d))\n"
            "    s = time.perf_counter() - t0\n"
            f"    size = (pathlib.Path(path) / '{variant}.c').stat().st_size\n"
            "print(json.dumps({'seconds': s, 'c_bytes': size,\n"
            "                  'peak_mb': peak_rss_mb()}))\n")
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    t0 = time.perf_counter()
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, cwd=ROOT)
    total = time.perf_counter() - t0
    if out.returncode != 0:
        return {"error": out.stderr.strip().splitlines()[-1] if out.stderr.strip() else "failed"}
    info = json.loads(out.stdout.strip().splitlines()[-1])
    info["process_seconds"] = total
    return info


def child_run(t_end: float) -> None:
    """(In a child process) locomotive_flexible, 'measured' track, seed 1, output every 1e-3 s."""
    t0 = time.perf_counter()
    model = Model.load(FLEXIBLE)
    params = Parameters.load(PARAMETER_SET)
    load_s = time.perf_counter() - t0
    t0 = time.perf_counter()
    table, _ = model.excitation_table(params, ("measured", 1), t_end)
    model.steady_state(params, excitation=table)  # cached inside the model: simulate reuses it
    steady_s = time.perf_counter() - t0
    with warnings.catch_warnings():
        quiet()
        t0 = time.perf_counter()
        result = model.simulate(params, t_end, track="measured", seed=1, output_interval=1e-3)
        run_s = time.perf_counter() - t0
    ds = result.dataset
    print(json.dumps({"t_end": t_end, "load_s": load_s, "steady_s": steady_s, "run_s": run_s,
                      "dt": float(ds.attrs.get("dt", math.nan)), "samples": int(ds.sizes["time"]),
                      "peak_mb": peak_rss_mb()}))


def run_child(t_end: float) -> dict:
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    out = subprocess.run([sys.executable, __file__, "--child-run", str(t_end)], capture_output=True, text=True,
                         env=env, cwd=ROOT)
    if out.returncode != 0:
        return {"error": (out.stderr.strip().splitlines() or ["failed"])[-1]}
    return json.loads(out.stdout.strip().splitlines()[-1])


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--quick", action="store_true", help="smoke run: short window, 1 timing round, "
                    "no LSODA, no cold compile, no generation")
    ap.add_argument("--long", action="store_true", help="also 10 s of locomotive_flexible (peak memory)")
    ap.add_argument("--t-end", type=float, default=None, help="accuracy window [s] (default 0.01, quick 0.005)")
    ap.add_argument("--target", type=float, default=1e-2, help="error target (fraction of the rotor range)")
    ap.add_argument("--repeats", type=int, default=None)
    ap.add_argument("--no-compile", action="store_true")
    ap.add_argument("--no-generate", action="store_true")
    ap.add_argument("--child-run", type=float, default=None, help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if args.child_run is not None:
        child_run(args.child_run)
        return
    t_end = args.t_end or (0.005 if args.quick else 0.01)
    repeats = args.repeats or (1 if args.quick else 3)
    long_t = 0.01 if args.quick else 0.05
    lines = ["### Results", ""] + machine()
    log("loading models and steady states")
    params = Parameters.load(PARAMETER_SET)
    rigid, flexible = Compiled(RIGID, params), Compiled(FLEXIBLE, params)
    t0 = time.perf_counter()
    bound_r, omega_r = rigid.model.stability_bound(params, "zhai", q=rigid.q0, q_dot=rigid.v0)
    bound_s = time.perf_counter() - t0
    bound_rk4 = rigid.model.stability_bound(params, "rk4", q=rigid.q0, q_dot=rigid.v0)[0]
    bound_f = flexible.model.stability_bound(params, "zhai", q=flexible.q0, q_dot=flexible.v0)[0]

    log("reference")
    acc = Accuracy(rigid, t_end)
    check = acc.error(rigid.chunks("rk4", CROSS_CHECK_DT, t_end)[0]())
    log(f"  reference {acc.ref_s:.1f} s, {acc.ref_nfev} calls; compiled RK4 dt {CROSS_CHECK_DT:g}: {check:.2g}")

    log("sweeps")
    found, tried = {}, {"zhai": [], "rk4": []}
    for method, bound in (("zhai", bound_r), ("rk4", bound_rk4)):
        found[method] = sweep_fixed(rigid, acc, method, args.target, bound, tried[method])
    if found["zhai"][0] is None:
        raise SystemExit(f"compiled Zhai did not reach the target {args.target:g} down to dt = "
                         f"{SAMPLE_INTERVAL / STEPS_PER_SAMPLE[-1]:g} s; raise --target")
    methods = IVP_METHODS if not args.quick else tuple(m for m in IVP_METHODS if m != "LSODA")  # LSODA: minutes
    ivp = {m: sweep_ivp(acc, m, args.target) for m in methods}

    # same dt for simulate() and the chunks: simulate's result must equal the chunk loop's
    dt_z = found["zhai"][0]
    sim_states = rigid.simulate_states(rigid.simulate("zhai", dt_z, t_end)())
    chunk_states = rigid.chunks("zhai", dt_z, t_end)[0]()
    same = float(np.max(np.abs(sim_states - chunk_states)))

    log("timing")
    cases = {
        "sim_zhai": rigid.simulate("zhai", dt_z, t_end),
        "chunks_zhai": rigid.chunks("zhai", dt_z, t_end)[0],
        "sim_flex": flexible.simulate("zhai", dt_z, t_end),
        "chunks_flex": flexible.chunks("zhai", dt_z, t_end)[0],
    }
    if found["rk4"][0]:
        cases["sim_rk4"] = rigid.simulate("rk4", found["rk4"][0], t_end)
        cases["chunks_rk4"] = rigid.chunks("rk4", found["rk4"][0], t_end)[0]
    slow = {}
    for m, (rtol, _, _, seconds) in ivp.items():
        if rtol is not None and seconds > SLOW_IVP:
            slow[f"ivp_{m}"] = seconds  # timed once, in the sweep (warm-up and repeats would take minutes)
        elif rtol is not None:
            cases[f"ivp_{m}"] = acc.ivp(m, rtol)
    best = best_times(cases, repeats)
    best.update(slow)

    t0 = time.perf_counter()
    for _ in range(200):
        acc.numpy.rhs(0.001, acc.y0)
    rhs_us = (time.perf_counter() - t0) / 200 * 1e6

    log("per-step cost, long runs")
    per_step = {}
    for label, c in (("rigid", rigid), ("flexible", flexible)):
        run, steps = c.chunks("zhai", 1e-5, long_t)
        run()
        t0 = time.perf_counter()
        run()
        per_step[label] = ((time.perf_counter() - t0) / steps, steps)

    # --- report: accuracy comparison
    n_steps_z = round(t_end / dt_z)
    lines += [f"- window 0 ... {t_end:g} s from `steady_state(hx_locomotive)` (80 km/h), zero irregularity, "
              f"mesh stiffness varying, UMP, gear errors and rub on; {len(acc.times)} samples every "
              f"{SAMPLE_INTERVAL:g} s; target error {args.target:g}; best of {repeats} rounds",
              f"- error = max over samples of |x - ref| / range(ref x) over {', '.join(ERROR_STATES)} "
              f"(ranges {', '.join(f'{s * 1e6:.3g}' for s in acc.span)} µm)",
              f"- reference: solve_ivp DOP853 rtol {REFERENCE['rtol']:g}, atol {REFERENCE['atol']:g} on the numpy "
              f"equations ({acc.ref_nfev} rhs calls, {acc.ref_s:.1f} s); compiled RK4 at dt = {CROSS_CHECK_DT:g} s "
              f"differs from it by {check:.2g}",
              f"- stability bound at the steady state: Zhai {bound_r:.3g} s (omega_max {omega_r:.4g} rad/s), "
              f"RK4 {bound_rk4:.3g} s; flexible Zhai {bound_f:.3g} s",
              f"- `simulate` and the chunk loop give the same states (max difference {same:.2g})",
              "", "| method | setting | error | wall time [ms] | per step / rhs call | time / simulate(zhai) |"
              " time / chunks(zhai) |", "|---|---|---|---|---|---|---|"]
    base_sim, base_chunk = best["sim_zhai"], best["chunks_zhai"]

    def row(label, key, setting, err, per):
        t = best[key]
        lines.append(f"| {label} | {setting} | {err} | {ms(t)} | {per} | {t / base_sim:.3g} | {t / base_chunk:.3g} |")

    err_z = found["zhai"][1]
    row(f"`{RIGID}` `simulate(method=\"zhai\")`", "sim_zhai", f"dt = {dt_z:g} s", f"{err_z:.2g}",
        f"{best['sim_zhai'] / n_steps_z * 1e6:.3g} µs/step")
    row(f"`{RIGID}` chunks only (zhai)", "chunks_zhai", f"dt = {dt_z:g} s", f"{err_z:.2g}",
        f"{best['chunks_zhai'] / n_steps_z * 1e6:.3g} µs/step")
    if "sim_rk4" in best:
        dt_r = found["rk4"][0]
        n_r = round(t_end / dt_r)
        row(f"`{RIGID}` `simulate(method=\"rk4\")`", "sim_rk4", f"dt = {dt_r:g} s", f"{found['rk4'][1]:.2g}",
            f"{best['sim_rk4'] / n_r * 1e6:.3g} µs/step")
        row(f"`{RIGID}` chunks only (rk4)", "chunks_rk4", f"dt = {dt_r:g} s", f"{found['rk4'][1]:.2g}",
            f"{best['chunks_rk4'] / n_r * 1e6:.3g} µs/step")
    row(f"`{FLEXIBLE}` `simulate(method=\"zhai\")` (no reference: not an accuracy row)", "sim_flex",
        f"dt = {dt_z:g} s", "-", f"{best['sim_flex'] / n_steps_z * 1e6:.3g} µs/step")
    row(f"`{FLEXIBLE}` chunks only (zhai)", "chunks_flex", f"dt = {dt_z:g} s", "-",
        f"{best['chunks_flex'] / n_steps_z * 1e6:.3g} µs/step")
    for m, (rtol, err, nfev, _) in ivp.items():
        if rtol is None:
            lines.append(f"| solve_ivp {m} on numpy rhs | no rtol down to {RTOLS[-1]:.1g} reached the target "
                         f"(or dropped) | | | | | |")
            continue
        once = " (timed once)" if f"ivp_{m}" in slow else ""
        row(f"solve_ivp {m} on numpy `LocomotiveRigid.rhs`{once}", f"ivp_{m}", f"rtol = {rtol:.2g}", f"{err:.2g}",
            f"{best[f'ivp_{m}'] / nfev * 1e6:.3g} µs/call ({nfev} calls)")
    fastest = min((best[f"ivp_{m}"], m) for m, (r, *_) in ivp.items() if r is not None) \
        if any(r is not None for r, *_ in ivp.values()) else None
    lines += ["", "Fixed-step sweeps (compiled, error against the reference):", "",
              "| dt [s] | " + " | ".join(f"{dt:g}" for dt, _ in tried["zhai"]) + " |",
              "|---|" + "---|" * len(tried["zhai"]),
              "| zhai error | " + " | ".join(f"{e:.2g}" for _, e in tried["zhai"]) + " |"]
    if tried["rk4"]:
        lines.append("| rk4 error | " + " | ".join(
            f"{dict(tried['rk4']).get(dt, float('nan')):.2g}" for dt, _ in tried["zhai"]) + " |")
    lines += ["", "Other measurements:", ""]
    lines.append(f"- numpy rhs alone: {rhs_us:.0f} µs per call (best of one batch of 200)")
    lines.append(f"- load (cached library): rigid {rigid.load_s:.2f} s, flexible {flexible.load_s:.2f} s; "
                 f"`steady_state`: rigid {rigid.steady_s:.1f} s, flexible {flexible.steady_s:.1f} s (once per "
                 f"parameter set and table, cached in the Model); `stability_bound` (part of every `simulate` "
                 f"call): {bound_s:.2f} s (rigid)")
    for label, (sec, steps) in per_step.items():
        lines.append(f"- per-step cost, chunks only, Zhai dt = 1e-05 s, {long_t:g} s simulated ({steps} steps): "
                     f"{label} {sec * 1e6:.3g} µs/step")
    for d in sorted(generated.GENERATED_DIR.iterdir()):
        if d.is_dir() and not d.name.startswith((".", "_")):
            size = sum(f.stat().st_size for f in d.rglob("*.c"))
            lines.append(f"- generated C `generated/{d.name}/*.c`: {size} bytes")
    if not (args.quick or args.no_compile):
        for variant in (RIGID, FLEXIBLE):
            log(f"cold compile {variant}")
            sec, size = cold_compile(variant)
            lines.append(f"- cold compile `{variant}` (empty TMDYN_CACHE_DIR): {sec:.1f} s, library {size} bytes")
    if not (args.quick or args.no_generate):
        for variant in (RIGID, FLEXIBLE):
            log(f"generation {variant}")
            info = generation(variant)
            if "error" in info:
                lines.append(f"- generation `{variant}`: failed ({info['error']})")
            else:
                lines.append(f"- generation `{variant}` (`write_variant` into a temporary directory): "
                             f"{info['seconds']:.1f} s ({info['process_seconds']:.1f} s with the Python start-up "
                             f"and imports), peak memory {info['peak_mb']:.0f} MB, C {info['c_bytes']} bytes")
    runs = [1.0] + ([10.0] if args.long else [])
    for t in runs:
        log(f"{FLEXIBLE}: {t:g} s on the measured track (child process)")
        info = run_child(t)
        if "error" in info:
            lines.append(f"- `{FLEXIBLE}` {t:g} s, measured track: failed ({info['error']})")
            continue
        lines.append(f"- `{FLEXIBLE}` at 80 km/h, track 'measured' (seed 1), output every 1e-3 s, default dt "
                     f"{info['dt']}: **{t:g} s of running in {info['run_s']:.1f} s** wall "
                     f"({info['run_s'] / t:.1f}× real time; steady state before it {info['steady_s']:.1f} s, "
                     f"load {info['load_s']:.1f} s), peak memory (VmHWM of the process) {info['peak_mb']:.0f} MB")
    lines += ["", "Targets:", ""]
    if fastest:
        t_ivp, m = fastest
        for key, label in (("sim_zhai", "simulate"), ("chunks_zhai", "chunks")):
            ratio = t_ivp / best[key]
            lines.append(f"- fastest solve_ivp ({m}) / compiled Zhai {label}: {ratio:.3g}× "
                         f"(target ≥ {SPEEDUP_TARGET:g}×: {'met' if ratio >= SPEEDUP_TARGET else '**missed**'})")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
