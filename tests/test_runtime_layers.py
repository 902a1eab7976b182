"""runtime/ in layers: no import cycles, typed errors for a missing steady state and a pull-in, whole output intervals.

The layers (issue 16): ``core`` (the compiled model) below ``statics``, ``stability``,
``run_checks``, the loops and the sensitivities, with the façade ``model`` on top. The
errors the studies decide by are typed, their attributes in SI: the fold of the
locomotive's steady state in e0 (README: 1.36 mm RM, 0.90 mm FM with ``hx_locomotive``)
is :class:`PullIn`'s ``branch_end``, and the critical-eccentricity search reads it (and a
run's :class:`DynamicPullIn`) from attributes, not from the messages.
"""
from __future__ import annotations

import ast
import math
import re
from pathlib import Path

import pytest
import xarray as xr

from tmdyn.runtime import DynamicPullIn, Model, NoSteadyState, PullIn, Result, SimulationDiverged, TmdynError
from tmdyn.runtime.core import BoundedCache, is_pull_in_limit
from tmdyn.runtime.errors import OptionError
from tmdyn.studies import critical as C

ROOT = Path(__file__).resolve().parents[1]
PACKAGES = ("runtime", "studies")
LOWER_LAYERS = ("core", "statics", "stability", "run_checks", "integrate", "adaptive", "forward_sensitivity",
                "native_calls")
FOLD_MM = {"locomotive_rigid": 1.36, "locomotive_flexible": 0.90}  # golden values: README, hx_locomotive


# --- layers ---------------------------------------------------------------------------------------
def _imports() -> dict[str, set[tuple[str, str]]]:
    """Per module of runtime/ and studies/ (as 'runtime.core'), the (module, name) pairs it imports from them."""
    modules = {".".join(f.relative_to(ROOT).with_suffix("").parts).removesuffix(".__init__"): f
               for package in PACKAGES for f in (ROOT / package).glob("*.py")}
    found = {}
    for name, path in modules.items():
        package = name if path.name == "__init__.py" else name.rsplit(".", 1)[0]
        pairs = set()
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.ImportFrom):
                base = node.module or ""
                if node.level:
                    parts = package.split(".")[: len(package.split(".")) - (node.level - 1)]
                    base = ".".join(parts + ([base] if base else []))
                base = base.removeprefix("tmdyn.")
                for alias in node.names:
                    target = f"{base}.{alias.name}" if f"{base}.{alias.name}" in modules else base
                    if target in modules and target != name:
                        pairs.add((target, alias.name if target == base else ""))
        found[name] = pairs
    return found


def test_no_import_cycles_in_runtime_and_studies():
    graph = {m: {t for t, _ in pairs} for m, pairs in _imports().items()}
    state = {}

    def visit(m, path):
        state[m] = "open"
        for t in graph[m]:
            assert state.get(t) != "open", f"import cycle: {' -> '.join(path + [m, t])}"
            if t not in state:
                visit(t, path + [m])
        state[m] = "done"

    for m in graph:
        if m not in state:
            visit(m, [])


def test_the_lower_layers_never_import_the_facade_nor_private_names():
    imports = _imports()
    for layer in LOWER_LAYERS:
        assert "runtime.model" not in {t for t, _ in imports[f"runtime.{layer}"]}, layer
    for module, pairs in imports.items():
        private = [f"{name} from {t}" for t, name in pairs if name.startswith("_")]
        assert not private, f"{module} imports {private}"


def test_a_bounded_cache_drops_its_oldest_entry():
    cache = BoundedCache(2)
    made = []
    for key in ("a", "b", "a", "c"):
        cache.get_or_make(key, lambda key=key: made.append(key) or key.upper())
    assert made == ["a", "b", "c"] and len(cache) == 2  # 'a' came from the cache the second time
    assert "a" not in cache and cache["b"] == "B" and cache["c"] == "C"
    with pytest.raises(ValueError):
        BoundedCache(0)


# --- the fold of the steady state: PullIn -------------------------------------------------------------
def _at(params, e0_mm: float):
    return params.replace(rotor_initial_eccentricity=f"{e0_mm!r} mm")


@pytest.mark.slow
@pytest.mark.parametrize("variant,beyond_mm", [("locomotive_rigid", 1.5), ("locomotive_flexible", 1.0)])
def test_beyond_the_fold_the_steady_state_raises_pull_in_with_the_branch_end(variant, beyond_mm, params):
    """The branch from e0 = 0 ends in a fold at the README's e0 (within 0.01 mm); the error carries it in m,
    with the smallest air-gap margin there, and says the same numbers in its one line."""
    with pytest.raises(PullIn) as info:
        Model.load(variant).steady_state(_at(params, beyond_mm))
    error = info.value
    assert isinstance(error, NoSteadyState) and isinstance(error, TmdynError)
    assert error.model == variant and error.parameter == "rotor_initial_eccentricity"
    assert error.requested == pytest.approx(beyond_mm * 1e-3, rel=1e-12)
    assert error.branch_end == pytest.approx(FOLD_MM[variant] * 1e-3, abs=0.01e-3)
    assert error.output.startswith("air_gap_margin_motor") and error.unit == "m" and error.limit is None
    assert 0 < error.value < params["air_gap"]
    message = str(error)
    assert "\n" not in message
    assert f"fold at e0 = {error.branch_end * 1e3:.4f} mm" in message
    assert f"{error.output} is {error.value * 1e3:.3g} mm" in message


def test_no_static_equilibrium_is_a_typed_error_with_the_worst_residual(model, params):
    """The rig's statics between the two contact regimes (about 1.07 mm, test_critical) find no equilibrium:
    NoSteadyState names the equation furthest from balance and its residual, not a pull-in."""
    with pytest.raises(NoSteadyState) as info:
        model.steady_state(_at(params, 1.07))
    error = info.value
    assert not isinstance(error, PullIn)
    assert error.quantity in model.state_names and abs(error.residual) > error.tolerance > 0
    assert f"{error.quantity} is {error.residual:.3g}" in str(error)


@pytest.mark.slow
def test_the_search_reads_the_fold_from_the_typed_error(params, tmp_path):
    """Above the rigid locomotive's fold every run fails before its first step; the search gets the fold's e0
    from the PullIn of the run's own statics (no message is parsed): the same number a simulate of that
    run raises, in mm."""
    found = C.critical_eccentricity("rigid", t_end_s=0.05, lower_mm=1.4, upper_mm=1.6, tol_mm=0.1, scan_points=2,
                                    points_per_round=1, max_simulations=2, workers=1, out_dir=tmp_path,
                                    failed_as="pull-in", progress=False)
    assert [e.e0_mm for e in found.curve] == [1.4, 1.6]
    assert all(e.status == "failed" and e.pull_in and e.verdict == C.RUB for e in found.curve)
    with pytest.raises(PullIn) as info:
        Model.load("locomotive_rigid").simulate(_at(params, 1.4), 0.05, track="measured")
    assert info.value.branch_end == pytest.approx(FOLD_MM["locomotive_rigid"] * 1e-3, abs=0.01e-3)
    assert found.curve[0].fold_mm == info.value.branch_end * 1e3
    assert found.curve[1].fold_mm == found.curve[0].fold_mm  # 1.6 mm is beyond the fold found at 1.4 mm
    assert any(f"{found.curve[0].fold_mm:g} mm" in note for note in found.notes)


# --- a run stopped on a pull-in limit: DynamicPullIn ------------------------------------------------
def test_a_run_pulled_onto_the_stator_raises_dynamic_pull_in(params):
    """The FM rig at 1 mm loses its shaft balance (test_flexible_motor): the divergence is typed with the output
    over its pull-in limit, and the partial result records it for the studies (it survives saving)."""
    flexible = Model.load("motor_rig_flexible")
    with pytest.raises(DynamicPullIn) as info:
        flexible.simulate(params.replace(rotor_initial_eccentricity=1.0e-3), t_end=0.01, initial_state="zero")
    error = info.value
    assert isinstance(error, SimulationDiverged)
    (limited,) = [o for o in flexible.manifest["outputs"] if is_pull_in_limit(o)]
    assert error.output == limited["name"] == "shaft_balance_residual"
    assert error.limit == limited["limit"] and error.value > error.limit and error.unit == "m"
    assert error.states == {error.output: error.value} and 0 < error.time < 0.01
    attrs = error.partial.dataset.attrs
    assert attrs["pull_in_output"] == error.output and attrs["pull_in_value"] == error.value
    assert C.diverged_on_pull_in(error.partial)
    message = str(error)
    assert "\n" not in message and f"{error.output} = {error.value:.3g} m > {error.limit:g}" in message
    attrs.update(run_status="diverged", run_error=message)  # as studies.runner saves it
    assert C.record_of(error.partial)["pull_in"]


@pytest.mark.filterwarnings("ignore::tmdyn.runtime.errors.StepSizeWarning")
def test_other_divergences_are_not_a_pull_in(model, params):
    dt = 4 * model.stability_bound(params)[0]  # unstable: the run blows up (test_fixed_step_loop)
    with pytest.raises(SimulationDiverged) as info:
        model.simulate(params, t_end=round(0.05 / dt) * dt, dt=dt, output_interval=dt, allow_unstable_dt=True)
    assert not isinstance(info.value, DynamicPullIn)
    assert not C.diverged_on_pull_in(info.value.partial)
    assert not C.diverged_on_pull_in(Result(xr.Dataset(attrs={"run_status": "diverged"})))


# --- t_end a whole number of output intervals -----------------------------------------------------
@pytest.mark.parametrize("options,words", [
    ({"t_end": 0.05, "output_interval": 0.2}, ["t_end = 0.05 s", "0.25 output intervals of 0.2 s",
                                               "whole multiple of output_interval", "e.g. t_end = 0.2 s"]),
    ({"t_end": 0.00125, "output_interval": 1e-4, "dt": 1e-5}, ["12.5 output intervals", "0.0012 or 0.0013 s"]),
    ({"t_end": 0.00125, "dt": 1e-5}, ["12.5 output intervals of 0.0001 s (the default: the multiple of dt"]),
    ({"t_end": 0.001, "output_interval": 3e-4, "method": "dopri5"}, ["3.33333 output intervals of 0.0003 s"]),
    ({"t_end": 0.00125, "method": "dopri5"}, ["(dopri5's default)"]),
    ({"t_end": 0.003, "output_interval": 2.5e-5, "dt": 1e-5}, ["output_interval = 2.5e-05 s must be a whole "
                                                               "multiple of dt = 1e-05 s"]),
])
def test_a_t_end_between_two_samples_is_refused_in_one_line(model, params, options, words):
    """A run ends on its last sample: t_end must be a whole number of output intervals (and the interval of
    steps), within a relative 1e-9; the CLI's --output-interval 0.2 --t-end 0.05 ran to 0.2 s before."""
    options = dict(options)
    with pytest.raises(OptionError) as info:
        model.simulate(params, options.pop("t_end"), **options)
    message = str(info.value)
    assert "\n" not in message
    for word in words:
        assert word in message


@pytest.mark.parametrize("method,options", [("zhai", {"dt": 1e-5}), ("rk4", {"dt": 1e-5}), ("dopri5", {})])
def test_a_whole_number_of_intervals_ends_on_t_end(model, params, method, options):
    t_end = 0.003 * (1 + 5e-10)  # within the relative 1e-9
    ds = model.simulate(params, t_end, method=method, output_interval=3e-4, **options).dataset
    assert ds.sizes["time"] == 11
    assert ds["time"].values[-1] == pytest.approx(0.003, rel=1e-12)


def test_the_callers_runs_are_whole_numbers_of_intervals():
    """The study files, the studies' defaults and the demo keep the rule (t_end / output interval)."""
    import tomllib

    from tmdyn.studies import eccentricity, elasticity, track

    runs = [(c.t_end_s, c.output_interval_s) for c in (elasticity.StudyConfig(), track.TrackConfig(),
                                                       eccentricity.EccentricityConfig())]
    for path in sorted((ROOT / "studies" / "study_files").glob("*.toml")):
        data = tomllib.loads(path.read_text())
        for part in ({**data.get("study", {})}, {**data.get("study", {}), **data.get("quick", {})},
                     data.get("problem", {})):
            if "t_end_s" in part:
                runs.append((part["t_end_s"], part.get("output_interval_s")))
    assert len(runs) > 3
    for t_end, interval in runs:
        interval = interval or 1e-4  # the runtime's default for these models' steps
        assert math.isclose(round(t_end / interval) * interval, t_end, rel_tol=1e-9), (t_end, interval)
    demo = (ROOT / "run-demo").read_text().replace("\\\n", " ")
    commands = [line for line in demo.splitlines() if line.strip().startswith("tmdyn simulate")]
    assert len(commands) == 2
    for line in commands:
        t_end = float(re.search(r"--t-end (\S+)", line).group(1))
        interval = re.search(r"--output-interval (\S+)", line)
        interval = float(interval.group(1)) if interval else 1e-4
        assert math.isclose(round(t_end / interval) * interval, t_end, rel_tol=1e-9), line
