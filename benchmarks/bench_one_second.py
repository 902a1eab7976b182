#!/usr/bin/env python
"""Wall and CPU time of 1 s of simulated running, after a warm-up run that compiles the model and solves
and caches its steady running.

    PYTHONPATH=. .venv/bin/python benchmarks/bench_one_second.py locomotive_flexible [--runs 2]

Imports tmdyn from whatever environment runs it, so the same script times an older commit's models when
run with that commit's environment (a ``git worktree`` with its own ``.venv``), for figures side by side
in one sitting (benchmarks/README.md).
"""
from __future__ import annotations

import argparse
import time
import warnings

from tmdyn.runtime import Model, Parameters


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("model")
    parser.add_argument("--runs", type=int, default=2)
    args = parser.parse_args(argv)
    warnings.simplefilter("ignore")
    model, params = Model.load(args.model), Parameters.load("hx_locomotive")
    model.simulate(params, 0.01, track="measured", seed=1, output_interval=1e-3)  # compile, steady running
    for _ in range(args.runs):
        wall, cpu = time.perf_counter(), time.process_time()
        ds = model.simulate(params, 1.0, track="measured", seed=1, output_interval=1e-3).dataset
        print(f"{args.model}: wall {time.perf_counter() - wall:.2f} s, cpu {time.process_time() - cpu:.2f} s, "
              f"dt {ds.attrs.get('dt')}, {model.n} states", flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
