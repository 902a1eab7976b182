#!/usr/bin/env python
"""Running safety of the spatial locomotive on the four track cases, against the acceptance limits.

For each track case (none, measured stand-in, AAR class 6, AAR class 5; seed 1) the model runs at 80 km/h
from steady running; the irregularity fades in over the first 10 m ahead of the leading wheel
(runtime.core.LEAD_IN), so the evaluation window starts when the last wheelset has passed that lead-in and
lasts ``--window`` seconds (2 s by default). Per wheel, over the window:

* the derailment quotient Q/P (``derailment_quotient_*``): its maximum, and the maximum of its 2 m sliding
  mean (the evaluation of EN 14363 / UIC 518 for (Y/Q)_2m); limit 0.8;
* the wheel unloading ratio Delta P / P_mean (``wheel_unloading_ratio_*``, against the mean of the axle's two
  wheels): its maximum; limit 0.6 (GB 5599's safe value, EN 14363's twist-test limit);
* the wheel load P: minimum, maximum, mean and standard deviation.

    PYTHONPATH=. .venv/bin/python benchmarks/acceptance.py [--model locomotive_rigid] [--window 2.0] [--dt 1e-5]

Markdown to stdout, progress to stderr.
"""
from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from tmdyn.runtime import Model, Parameters  # noqa: E402
from tmdyn.runtime.core import LEAD_IN  # noqa: E402

CASES = ("none", "measured", "aar6", "aar5")
QUOTIENT_LIMIT = 0.8
UNLOADING_LIMIT = 0.6
SLIDING_LENGTH_M = 2.0
SPEED_KMH = 80.0


def sliding_mean(values: np.ndarray, samples: int) -> np.ndarray:
    """Mean over ``samples`` consecutive samples along axis 0 (the 2 m window at the run's sample spacing)."""
    kernel = np.ones(samples) / samples
    return np.apply_along_axis(lambda column: np.convolve(column, kernel, mode="valid"), 0, values)


def evaluate(model, params, case: str, window: float, seed: int = 1, dt: float | None = None) -> dict:
    speed = SPEED_KMH / 3.6
    behind = 2 * (params["bogie_centre_half_distance"] + params["wheelbase_half_distance"])
    start = (LEAD_IN + behind) / speed
    t_end = round((start + window) / 0.01) * 0.01
    began = time.perf_counter()
    ds = model.simulate(params, t_end, track=case, seed=seed, speed_kmh=SPEED_KMH, output_interval=1e-3,
                        dt=dt).dataset
    wall = time.perf_counter() - began
    kept = ds["time"].values >= start
    spacing = float(np.median(np.diff(ds["time"].values))) * speed
    samples = max(1, int(round(SLIDING_LENGTH_M / spacing)))
    out = {"case": case, "wall_s": wall, "t_end": t_end, "diverged": int(ds.attrs.get("diverged", 0))}
    quotient = np.hstack([ds[f"derailment_quotient_{s}"].values[kept] for s in ("left", "right")])
    unloading = np.hstack([ds[f"wheel_unloading_ratio_{s}"].values[kept] for s in ("left", "right")])
    loads = np.hstack([ds[f"wheel_load_{s}"].values[kept] for s in ("left", "right")])
    out.update(quotient_max=float(np.max(quotient)),
               quotient_2m_max=float(np.max(sliding_mean(quotient, samples))),
               unloading_max=float(np.max(unloading)),
               load_min=float(np.min(loads)), load_max=float(np.max(loads)),
               load_mean=float(np.mean(loads)), load_std=float(np.mean(np.std(loads, axis=0))))
    return out


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--model", default="locomotive_rigid")
    parser.add_argument("--window", type=float, default=2.0, help="evaluated seconds after the lead-in")
    parser.add_argument("--cases", nargs="+", default=list(CASES), choices=CASES)
    parser.add_argument("--dt", type=float, default=None, help="time step [s] (default: the model's)")
    args = parser.parse_args(argv)
    model = Model.load(args.model)
    params = Parameters.load("hx_locomotive")
    rows = []
    for case in args.cases:
        print(f"running {case} ...", file=sys.stderr)
        rows.append(evaluate(model, params, case, args.window, dt=args.dt))
        print(f"  {rows[-1]['wall_s']:.0f} s", file=sys.stderr)
    print(f"`{args.model}` at {SPEED_KMH:g} km/h, {args.window:g} s after the lead-in, every wheel "
          f"(Q/P limit {QUOTIENT_LIMIT}, Delta P / P limit {UNLOADING_LIMIT}):\n")
    print("| track | max Q/P | max (Q/P)_2m | max ΔP/P̄ | P min [kN] | P max [kN] | P mean [kN] | P std [kN] | "
          "verdict | wall [s] |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        ok = r["quotient_2m_max"] <= QUOTIENT_LIMIT and r["unloading_max"] <= UNLOADING_LIMIT and not r["diverged"]
        print(f"| {r['case']} | {r['quotient_max']:.3f} | {r['quotient_2m_max']:.3f} | {r['unloading_max']:.3f} | "
              f"{r['load_min'] / 1e3:.1f} | {r['load_max'] / 1e3:.1f} | {r['load_mean'] / 1e3:.1f} | "
              f"{r['load_std'] / 1e3:.2f} | {'within' if ok else 'EXCEEDED'} | {r['wall_s']:.0f} |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
