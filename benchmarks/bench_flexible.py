#!/usr/bin/env python
"""Issue 17: where the time of ``locomotive_flexible`` goes, side by side with ``locomotive_rigid`` and the rigs.

Four parts, each measured in one process with the cases timed in turn (the machine is shared):

1. **The step.** The default dt of both locomotives (``runtime.integrate.prepare_run``), its two
   limits (the fastest undamped mode at 20 steps per period, a quarter of the stability bound)
   and the states that make up the modes behind them (eigenvectors of the difference Jacobians).
2. **Per-call costs** of the functions the time loop calls (``step_zhai``, ``sample_zhai``,
   ``acceleration[_warm]``) and of the cold ``acceleration``, for both locomotives and both rigs,
   through ``Function.buffer`` at a state 200 steps after the steady state; thread CPU time
   (a shared core inflates wall time), best of interleaved rounds.
3. **Inside the flexible locomotive's acceleration**: every kernel it calls compiled alone
   (the same compiler, flags and prelude as the model) and called at the inputs it gets at that
   state; per call less the cost of calling a trivial compiled function the same way; the rest of
   the acceleration (the MX graph's own scalar code: force assembly, the shaft's load Jacobians,
   the calls) is the whole minus the kernels. And the share of the fractional powers in the bearing
   kernel: the same kernel compiled with the prelude's ``tmdyn_pow`` replaced by a product.
4. **1 s of running** (80 km/h, track 'measured', seed 1, output every 1e-3 s, default dt) of both
   locomotives, alternately, after a warm-up run (statics, step bound and table cached): wall and CPU.

``--convergence`` adds the outputs' convergence in dt of ``locomotive_flexible`` on track
'measured' (seed 1) in the window after the lead-in (the last wheelset past it), against a
run at 2.5e-6 s (about 6 min here).

    PYTHONPATH=. .venv/bin/python benchmarks/bench_flexible.py [--rounds 7] [--convergence]

Markdown to stdout, progress to stderr.
"""
from __future__ import annotations

import argparse
import math
import os
import subprocess
import sys
import tempfile
import time
import warnings
from collections import Counter
from pathlib import Path

import casadi as ca
import numpy as np

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from tmdyn.runtime import Model, Parameters, compiler  # noqa: E402 (after the path set-up above)
from tmdyn.runtime.core import LEAD_IN, point_values  # noqa: E402
from tmdyn.runtime.integrate import STEPS_PER_PERIOD, prepare_run  # noqa: E402
from tmdyn.runtime.linearisation import jacobians  # noqa: E402

PARAMETER_SET = "hx_locomotive"
RIGID, FLEXIBLE = "locomotive_rigid", "locomotive_flexible"
MODELS = (RIGID, FLEXIBLE, "motor_rig_rigid", "motor_rig_flexible")
DT = 2e-5  # s: the default step of all four (part 1)
CONVERGENCE_DTS = (2.5e-6, 5e-6, 1e-5, 2e-5, 2.5e-5, 4e-5, 5e-5)
CONVERGENCE_WINDOW = 0.3  # s after the lead-in
GROUPS = {"wheel load": ("wheel_load_left", "wheel_load_right"),
          "wheel lateral force": ("wheel_lateral_force_left", "wheel_lateral_force_right"),
          "rotor orbit": tuple(f"rotor_eccentricity_{d}_motor{i}" for i in range(1, 5) for d in "xz"),
          "bearing force": tuple(f"bearing_force_{d}_{b}_motor{i}" for i in range(1, 5) for d in "xz"
                                 for b in ("ndb", "db")),
          "mesh force": tuple(f"mesh_force_motor{i}" for i in range(1, 5))}


def log(*args):
    print(*args, file=sys.stderr, flush=True)


class Bound:
    """A compiled function bound to numpy arrays (Function.buffer); ``seconds(n)``: thread CPU time per call."""

    def __init__(self, f: ca.Function, args):
        self.inputs = [np.array(np.ravel(x), dtype=float) for x in args]
        self._buffer, self._trigger = f.buffer()
        for i, x in enumerate(self.inputs):
            self._buffer.set_arg(i, memoryview(x))
        self.outputs = [np.zeros(f.numel_out(i)) for i in range(f.n_out())]
        for i, x in enumerate(self.outputs):
            self._buffer.set_res(i, memoryview(x))

    def __call__(self):
        self._trigger()
        return self.outputs

    def seconds(self, n: int) -> float:
        trigger = self._trigger
        t0 = time.thread_time()
        for _ in range(n):
            trigger()
        return (time.thread_time() - t0) / n


def best_of(cases: dict, rounds: int, calls: dict) -> dict:
    """Best thread CPU seconds per call of each case, the cases in turn in every round."""
    best = {k: math.inf for k in cases}
    for _ in range(rounds):
        for k, b in cases.items():
            best[k] = min(best[k], b.seconds(calls[k]))
    return best


def running_state(model, params):
    """(carry, parameter vector at dt): 200 Zhai steps of the compiled step from the steady state."""
    q0, v0 = model.steady_state(params)
    p = model.parameter_vector(params, time_step=DT)
    carry = model.initial_carry(q0, v0, p)
    step = Bound(model.function("step_zhai"), [carry, DT, p])
    for _ in range(200):
        step()
        step.inputs[0][:] = step.outputs[0]
    return step.inputs[0].copy(), p


def acceleration_args(model, carry, p):
    n = model.n
    return [carry[:n], carry[n:2 * n], 0.0, p] + ([carry[3 * n + 1:]] if model.memory_size else [])


# --- 1. the step ---------------------------------------------------------------------------------------------
def dominant(vector, names, count=3) -> str:
    weight = np.abs(vector)
    top = np.argsort(-weight)[:count]
    return ", ".join(f"{names[j]} {weight[j] / weight.max():.2f}" for j in top)


def step_part(models: dict, params) -> list[str]:
    lines = ["### 1. The default step", "",
             "| model | default dt | 2 pi / omega_undamped / 20 | 0.25 dt_bound | omega_undamped [rad/s] | its mode "
             "(largest entries) | fastest damping [1/s] | its motion |", "|---|---|---|---|---|---|---|---|"]
    for name in (RIGID, FLEXIBLE):
        m = models[name]
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            run = prepare_run(m, params, 0.01, None, "zhai", None, "static", None, False, "none", 0, None)
        d_q, d_q_dot = jacobians(m, run.q0, run.v0, 0.0, point_values(m.parameter_vector(params)))
        w, v = np.linalg.eig(d_q)
        i = int(np.argmax(np.abs(w)))
        omega = math.sqrt(abs(w[i]))
        wc, vc = np.linalg.eig(d_q_dot)
        j = int(np.argmax(np.abs(wc)))
        lines.append(f"| `{name}` | {run.dt:g} s | {2 * math.pi / omega / STEPS_PER_PERIOD:.3g} s | "
                     f"{0.25 * run.dt_bound:.3g} s | {omega:.0f} ({omega / 2 / math.pi:.0f} Hz) | "
                     f"{dominant(v[:, i], m.state_names)} | {abs(wc[j]):.0f} | {dominant(vc[:, j], m.state_names)} |")
    return lines


# --- 2. per-call costs ---------------------------------------------------------------------------------------
def cost_part(models: dict, params, rounds: int) -> tuple[list[str], dict]:
    cases, calls = {}, {}
    for name, m in models.items():
        carry, p = running_state(m, params)
        warm = "acceleration_warm" if m.memory_size else "acceleration"
        args = acceleration_args(m, carry, p)
        cases[(name, "step_zhai")] = Bound(m.function("step_zhai"), [carry, DT, p])
        cases[(name, "sample_zhai")] = Bound(m.function("sample_zhai"), [carry, DT, p])
        cases[(name, "acceleration (loop)")] = Bound(m.function(warm), args)
        if m.memory_size:
            cases[(name, "acceleration (cold solves)")] = Bound(m.function("acceleration"), args[:4])
    for k in cases:
        calls[k] = 2000 if k[0].startswith("motor_rig") else 200
    best = best_of(cases, rounds, calls)
    functions = ("step_zhai", "sample_zhai", "acceleration (loop)", "acceleration (cold solves)")
    lines = ["### 2. Per-call costs [µs] (thread CPU time, best of the rounds)", "",
             "| function | " + " | ".join(f"`{n}`" for n in models) + " |", "|---|" + "---|" * len(models)]
    for f in functions:
        lines.append(f"| `{f}` | " + " | ".join(f"{best[(n, f)] * 1e6:.2f}" if (n, f) in best else "-"
                                             for n in models) + " |")
    acc = {n: best[(n, "acceleration (loop)")] for n in models}
    composed = acc[RIGID] - 4 * acc["motor_rig_rigid"] + 4 * acc["motor_rig_flexible"]
    ratio = best[(FLEXIBLE, "step_zhai")] / best[(RIGID, "step_zhai")]
    lines += ["", f"- flexible / rigid locomotive, per step: **{ratio:.2f}**",
              f"- `locomotive_rigid` - 4 `motor_rig_rigid` + 4 `motor_rig_flexible` (acceleration in the loop): "
              f"{composed * 1e6:.1f} µs against {acc[FLEXIBLE] * 1e6:.1f} µs measured",
              f"- so 1 s at dt = {DT:g} s ({round(1 / DT)} steps) costs about "
              f"{best[(FLEXIBLE, 'step_zhai')] / DT:.2f} s (flexible) and {best[(RIGID, 'step_zhai')] / DT:.2f} s "
              f"(rigid) of steps"]
    return lines, best


# --- 3. inside the flexible acceleration ---------------------------------------------------------------------
def compile_functions(functions: list, tmp: Path, tag: str, prelude: bytes) -> Path:
    cg = ca.CodeGenerator(f"{tag}.c", {"with_header": False})
    for f in functions:
        cg.add(f)
    cg.generate(str(tmp) + os.sep)
    source = tmp / f"{tag}_prelude.c"
    source.write_bytes(prelude + (tmp / f"{tag}.c").read_bytes())
    cc = compiler.find_compiler()
    library = tmp / f"{tag}.so"
    subprocess.run([cc, *compiler.compiler_flags(cc), str(source), "-o", str(library), "-lm"], check=True)
    return library


def kernel_part(model, params, rounds: int) -> list[str]:
    carry, p = running_state(model, params)
    args = acceleration_args(model, carry, p)
    acc = model._bundle["acceleration_warm"]  # the MX graph the compiled acceleration_warm is generated from
    symbols = acc.mx_in()
    calls, kernels, probes = [], {}, []
    for k in range(acc.n_instructions()):
        if acc.instruction_id(k) == ca.OP_CALL:
            node = acc.instruction_MX(k)
            f = node.which_function()
            kernels[f.name()] = f
            calls.append((f.name(), len(probes), node.n_dep()))
            probes += [node.dep(i) for i in range(node.n_dep())]
    values = ca.Function("probe", symbols, probes).call([ca.DM(a) for a in args])
    glue = Counter()
    for k in range(acc.n_instructions()):
        op = acc.instruction_id(k)
        if op not in (ca.OP_CALL, ca.OP_INPUT, ca.OP_OUTPUT, ca.OP_CONST):
            glue["ops"] += 1
    with tempfile.TemporaryDirectory(prefix="tmdyn-bench-") as d:
        tmp = Path(d)
        x = ca.SX.sym("x", 2)
        trivial = ca.Function("trivial", [x], [x[0] + x[1]])
        real = compile_functions([trivial, *kernels.values()], tmp, "kernels", compiler.PRELUDE)
        cheap = compiler.PRELUDE.replace(b"static inline double tmdyn_pow(double x, double y) {",
                                         b"static inline double tmdyn_pow(double x, double y) { return x * y;")
        assert cheap != compiler.PRELUDE
        bearing = "bearing_forces_flexible_motion"
        no_pow = compile_functions([kernels[bearing]], tmp, "no_pow", cheap)
        cases = {("trivial", -1): Bound(ca.external("trivial", str(real)), [np.ones(2)]),
                 ("whole", -1): Bound(model.function("acceleration_warm"), args)}
        for j, (name, offset, n_dep) in enumerate(calls):
            inputs = [np.array(values[offset + i]).ravel(order="F") for i in range(n_dep)]
            cases[(name, j)] = Bound(ca.external(name, str(real)), inputs)
            if name == bearing and ("no pow", -1) not in cases:
                cases[("no pow", -1)] = Bound(ca.external(name, str(no_pow)), inputs)
                cases[("with pow", -1)] = cases[(name, j)]
        best = best_of(cases, rounds, {k: 200 for k in cases})
    overhead = best[("trivial", -1)]
    per, count = Counter(), Counter()
    for (name, j), t in best.items():
        if j >= 0:
            per[name] += t - overhead
            count[name] += 1
    whole = best[("whole", -1)]
    total = sum(per.values())
    pows = sum(1 for k in range(kernels[bearing].n_instructions())
               if kernels[bearing].instruction_id(k) in (ca.OP_POW, ca.OP_CONSTPOW))
    lines = ["### 3. Inside `locomotive_flexible`'s `acceleration_warm`", "",
             f"Whole: {whole * 1e6:.1f} µs; a trivial compiled call costs {overhead * 1e6:.3f} µs this way "
             f"(subtracted from each kernel call).", "",
             "| kernel | calls | SX instructions each | µs per call | µs in all | share |", "|---|---|---|---|---|---|"]
    for name, t in per.most_common():
        lines.append(f"| `{name}` | {count[name]} | {kernels[name].n_instructions()} | {t / count[name] * 1e6:.3f} | "
                     f"{t * 1e6:.2f} | {t / whole:.0%} |")
    lines.append(f"| the MX graph's own code ({glue['ops']} operations, {len(calls)} calls) | | | | "
                 f"{(whole - total) * 1e6:.2f} | {(whole - total) / whole:.0%} |")
    with_pow, without = best[("with pow", -1)] - overhead, best[("no pow", -1)] - overhead
    lines += ["", f"Fractional powers in `{bearing}`: {pows} per call; the kernel costs {with_pow * 1e6:.2f} µs, "
                  f"{without * 1e6:.2f} µs with `tmdyn_pow` replaced by a product: the powers are "
                  f"{(with_pow - without) / with_pow:.0%} of it, {count[bearing] * (with_pow - without) * 1e6:.1f} µs "
                  f"per evaluation ({count[bearing] * (with_pow - without) / whole:.0%})."]
    return lines


# --- 4. one second of running --------------------------------------------------------------------------------
def running_part(models: dict, params, rounds: int, t_end: float = 1.0) -> list[str]:
    chosen = {n: models[n] for n in (RIGID, FLEXIBLE)}
    options = dict(track="measured", seed=1, output_interval=1e-3)
    for name, m in chosen.items():
        log(f"warm-up run of {name}")
        m.simulate(params, t_end, **options)
    rows = {n: [] for n in chosen}
    for _ in range(rounds):
        for name, m in chosen.items():
            load = os.getloadavg()[0]
            t0, c0 = time.perf_counter(), time.process_time()
            ds = m.simulate(params, t_end, **options).dataset
            rows[name].append((time.perf_counter() - t0, time.process_time() - c0, load, float(ds.attrs["dt"])))
    lines = [f"### 4. {t_end:g} s of running (80 km/h, track 'measured', seed 1, output every 1e-3 s, default dt)", "",
             "| model | dt | wall [s] (min-max) | CPU [s] (min-max) | load average at the runs |",
             "|---|---|---|---|---|"]
    for name, r in rows.items():
        wall, cpu = np.array([x[0] for x in r]), np.array([x[1] for x in r])
        lines.append(f"| `{name}` | {r[0][3]:g} s | {wall.min():.2f}-{wall.max():.2f} | "
                     f"{cpu.min():.2f}-{cpu.max():.2f} | {', '.join(f'{x[2]:.1f}' for x in r)} |")
    ratio = [a[0] / b[0] for a, b in zip(rows[FLEXIBLE], rows[RIGID])]
    lines += ["", f"flexible / rigid wall time, per round: {', '.join(f'{x:.2f}' for x in ratio)}"]
    return lines


# --- 5. convergence in dt ------------------------------------------------------------------------------------
def convergence_part(model, params) -> list[str]:
    speed = params["running_speed"]
    behind = 2 * (params["bogie_centre_half_distance"] + params["wheelbase_half_distance"])
    start = (LEAD_IN + behind) / speed
    t_end = round((start + CONVERGENCE_WINDOW) / 0.01) * 0.01
    names = [n for group in GROUPS.values() for n in group]
    runs = {}
    for dt in CONVERGENCE_DTS:
        log(f"convergence: dt = {dt:g} s")
        t0 = time.perf_counter()
        ds = model.simulate(params, t_end, dt=dt, track="measured", seed=1, output_interval=2e-4).dataset
        kept = ds["time"].values >= start - 1e-9
        runs[dt] = {n: np.asarray(ds[n].values)[kept] for n in names}
        log(f"  {time.perf_counter() - t0:.1f} s")
    ref = runs[CONVERGENCE_DTS[0]]
    lines = [f"### 5. Convergence in dt of `locomotive_flexible` ('measured', seed 1, {start:.2f} ... {t_end:g} s, "
             f"samples every 2e-4 s; reference dt = {CONVERGENCE_DTS[0]:g} s)", "",
             "RMS of the difference to the reference over the RMS of the reference's fluctuation (its standard "
             "deviation), worst state of each group; in brackets the worst max |difference| over the reference's "
             "range.", "", "| dt [s] | " + " | ".join(GROUPS) + " |", "|---|" + "---|" * len(GROUPS)]
    for dt in CONVERGENCE_DTS[1:]:
        cells = []
        for group in GROUPS.values():
            rms = peak = 0.0
            for n in group:
                x, y = runs[dt][n], ref[n]
                if x.ndim == 1:
                    x, y = x[:, None], y[:, None]
                rms = max(rms, float(np.max(np.sqrt(np.mean((x - y) ** 2, axis=0)) / y.std(axis=0))))
                peak = max(peak, float(np.max(np.max(np.abs(x - y), axis=0) / np.ptp(y, axis=0))))
            cells.append(f"{rms:.2e} ({peak:.1e})")
        lines.append(f"| {dt:g} | " + " | ".join(cells) + " |")
    return lines


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=7, help="timing rounds (parts 2 and 3)")
    parser.add_argument("--running-rounds", type=int, default=3, help="1-s runs of each model (part 4)")
    parser.add_argument("--convergence", action="store_true", help="also the dt convergence (part 5, ~6 min)")
    args = parser.parse_args(argv)
    params = Parameters.load(PARAMETER_SET)
    log("loading the models")
    models = {name: Model.load(name) for name in MODELS}
    if any(m.backend != "compiled" for m in models.values()):
        raise SystemExit("no C compiler: the benchmark needs the compiled models")
    cc = compiler.find_compiler()
    lines = [f"- load average at start: {', '.join(f'{x:.2f}' for x in os.getloadavg())}; nproc {os.cpu_count()}",
             f"- C compiler flags: {' '.join(compiler.compiler_flags(cc))} (and the prelude of runtime/compiler.py)",
             ""]
    log("1. the step")
    lines += step_part(models, params) + [""]
    log("2. per-call costs")
    part, _ = cost_part(models, params, args.rounds)
    lines += part + [""]
    log("3. kernels")
    lines += kernel_part(models[FLEXIBLE], params, args.rounds) + [""]
    log("4. 1 s of running")
    lines += running_part(models, params, args.running_rounds) + [""]
    if args.convergence:
        lines += convergence_part(models[FLEXIBLE], params) + [""]
    print("\n".join(lines))


if __name__ == "__main__":
    main()
