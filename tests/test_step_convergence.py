"""The default step of the flexible locomotive against a four times finer one (benchmarks/README.md, issue 17).

The default dt (2e-5 s: 20 steps per period of the highest retained rail mode, 2146 Hz) is what
makes 1 s of locomotive_flexible cost 50 000 steps. The outputs the motor study reads converge at
it: against dt/4 the wheel loads differ by ~0.1 %, the rotor orbit by ~0.4 %, the motor bearing
forces by ~0.8 % of their fluctuation (RMS). A 2.5 times coarser step (5e-5 s, still stable) keeps
the wheel loads and the orbit within 1 % but not the bearing forces (~5 %): the step is set by what
the motors' bearings need, not by over-resolving the rail mode.
"""
import warnings

import numpy as np
import pytest

from tmdyn.runtime import Model, Parameters

WINDOW = 0.3  # s from steady running on track 'measured' (seed 1), fading in over the first 10 m
SKIP = 0.05  # s: the first samples are left out (the run starts at steady running on level track)
INTERVAL = 2e-4  # s between samples
TOLERANCE = {"wheel_load": 5e-3, "rotor_orbit": 1e-2, "bearing_force": 2e-2}  # RMS difference / RMS fluctuation
GROUPS = {"wheel_load": [f"wheel_load_{s}" for s in ("left", "right")],
          "rotor_orbit": [f"rotor_eccentricity_{d}_motor{i}" for i in range(1, 5) for d in "xz"],
          "bearing_force": [f"bearing_force_{d}_{b}_motor{i}" for i in range(1, 5) for d in "xz"
                            for b in ("ndb", "db")]}


def _differences(run, ref) -> dict:
    """Per group, the worst RMS difference over the RMS of the reference's fluctuation (its std)."""
    kept = ref["time"].values >= SKIP - 1e-12
    worst = {}
    for group, names in GROUPS.items():
        values = []
        for name in names:
            x, y = run[name].values[kept], ref[name].values[kept]
            if x.ndim == 1:
                x, y = x[:, None], y[:, None]
            values.append(np.max(np.sqrt(np.mean((x - y) ** 2, axis=0)) / np.std(y, axis=0)))
        worst[group] = float(max(values))
    return worst


@pytest.mark.slow
def test_default_step_of_the_flexible_locomotive_agrees_with_a_four_times_finer_one():
    model = Model.load("locomotive_flexible")
    params = Parameters.load("hx_locomotive")
    runs = {}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        for dt in (None, 5e-6, 5e-5):
            runs[dt] = model.simulate(params, WINDOW, dt=dt, track="measured", seed=1,
                                      output_interval=INTERVAL).dataset
    assert runs[None].attrs["dt"] == 2e-5
    ref = runs[5e-6]
    assert np.std(ref["wheel_load_left"].values[int(SKIP / INTERVAL):], axis=0).min() > 500.0  # N: excited
    at_default = _differences(runs[None], ref)
    for group, tolerance in TOLERANCE.items():
        assert at_default[group] < tolerance, (group, at_default)
    coarse = _differences(runs[5e-5], ref)
    assert coarse["wheel_load"] < 1e-2 and coarse["rotor_orbit"] < 2e-2, coarse
    assert coarse["bearing_force"] > TOLERANCE["bearing_force"], coarse  # what keeps the default at 2e-5 s
