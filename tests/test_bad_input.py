"""Bad input never shows a traceback (issue 16): one clear line, a non-zero exit, nothing half-written.

Most cases run the command line in this process (``cli.main``); those that need a process of their own
(an import blocker, the end-to-end exit of a diverged run) run ``python -m tmdyn.studies.cli``.
"""
import os
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

from tmdyn.runtime import Result
from tmdyn.runtime.errors import OptionError, TmdynError
from tmdyn.runtime.result import ResultFileError
from tmdyn.studies import cli

ROOT = Path(__file__).resolve().parents[1]
RIG = "motor_rig_rigid"
SHORT = ["--t-end", "0.002", "--no-progress"]  # a run of a few ms on the rigid rig
#: a rotor of 0.1 kg on the rig's bearings: its rates run away within about 3 ms (at the default dt)
# a 0.1 kg rotor on the mesh damping: stable only below dt ~ 5e-7 s (the step bound's damping criterion), run at
# 2e-5 s on purpose
DIVERGING = ["--set", "rotor_mass=0.1", "--t-end", "0.005", "--dt", "2e-5", "--allow-unstable-dt", "--no-progress"]
BLOCK_SYMPY = textwrap.dedent("""
    import sys
    class _Block:
        def find_spec(self, name, path=None, target=None):
            if name.split(".")[0] == "sympy":
                raise ImportError(f"{name} is blocked in this test")
            return None
    sys.meta_path.insert(0, _Block())
    try:
        import sympy  # noqa: F401
    except ImportError:
        pass
    else:
        sys.exit("the sympy blocker did not block: refusing to run `tmdyn generate`")
    from tmdyn.studies.cli import main
    sys.exit(main(sys.argv[1:]))
    """)


def run_main(argv, capsys) -> tuple[int, list[str]]:
    """``cli.main(argv)`` in this process: (exit status, stderr lines)."""
    try:
        status = cli.main([str(a) for a in argv])
    except SystemExit as exc:  # argparse's error
        status = exc.code
    return status, capsys.readouterr().err.splitlines()


def run_process(*args, code: str | None = None) -> subprocess.CompletedProcess:
    """The command line in a process of its own (``code``: a script to run instead of the module)."""
    command = [sys.executable, "-c", code, *args] if code else [sys.executable, "-m", "tmdyn.studies.cli", *args]
    return subprocess.run(command, cwd=ROOT, capture_output=True, text=True, timeout=600)


def assert_one_line(status, lines, *words, expected_status=2) -> str:
    assert status == expected_status, lines
    assert len(lines) == 1, lines
    line = lines[0]
    assert line.startswith("tmdyn: error: ") and "Traceback" not in line, line
    for word in words:
        assert str(word) in line, (word, line)
    return line


# --- --out ---------------------------------------------------------------------------------------
def test_out_an_existing_folder_is_refused_before_the_run(tmp_path, capsys):
    status, lines = run_main(["simulate", *SHORT, "--out", tmp_path], capsys)
    assert_one_line(status, lines, "--out", str(tmp_path), "is a folder")
    assert list(tmp_path.iterdir()) == []


def test_out_under_a_regular_file_is_refused_before_the_run(tmp_path, capsys):
    (tmp_path / "plain").write_text("not a folder")
    out = tmp_path / "plain" / "sub" / "run.nc"
    status, lines = run_main(["simulate", *SHORT, "--out", out], capsys)
    assert_one_line(status, lines, "--out", str(out), "is a file, not a folder")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["plain"]


@pytest.mark.skipif(os.geteuid() == 0, reason="root writes into read-only folders")
def test_out_in_a_read_only_folder_is_refused_before_the_run(tmp_path, capsys):
    folder = tmp_path / "locked"
    folder.mkdir()
    folder.chmod(0o555)
    try:
        status, lines = run_main(["simulate", *SHORT, "--out", folder / "run.nc"], capsys)
    finally:
        folder.chmod(0o755)
    assert_one_line(status, lines, "--out", "is not writable")
    assert list(folder.iterdir()) == []


def test_out_in_a_folder_the_system_says_is_not_writable_is_refused(tmp_path, capsys, monkeypatch):
    """As above, for any user: the check asks os.access, which says no here."""
    monkeypatch.setattr(cli.os, "access", lambda *args, **kwargs: False)
    status, lines = run_main(["simulate", *SHORT, "--out", tmp_path / "run.nc"], capsys)
    assert_one_line(status, lines, "--out", str(tmp_path / "run.nc"), "is not writable")
    assert list(tmp_path.iterdir()) == []


def test_out_in_a_missing_folder_creates_it(tmp_path, capsys):
    out = tmp_path / "new" / "deeper" / "run.nc"
    status, lines = run_main(["simulate", *SHORT, "--out", out], capsys)
    assert status == 0, lines
    assert Result.load(out).dataset.sizes["time"] > 1


def test_a_failure_to_save_keeps_the_result_and_says_where(tmp_path, capsys, monkeypatch):
    out = tmp_path / "run.nc"
    save = Result.save

    def refusing_save(self, path):
        if Path(path) == out:
            raise PermissionError(13, "Permission denied", str(path))
        return save(self, path)

    monkeypatch.setattr(Result, "save", refusing_save)
    status, lines = run_main(["simulate", *SHORT, "--out", out], capsys)
    line = assert_one_line(status, lines, "--out", str(out), "could not be written", "Permission denied",
                           "saved to")
    rescued = Path(line.split("saved to '")[1].split("'")[0])
    try:
        assert Result.load(rescued).dataset.sizes["time"] > 1
    finally:
        rescued.unlink()
    assert not out.exists()


# --- a diverged run --------------------------------------------------------------------------
def test_a_diverged_run_is_saved_marked_and_exits_1(tmp_path):
    out = tmp_path / "diverged.nc"
    proc = run_process("simulate", *DIVERGING, "--out", str(out))
    line = assert_one_line(proc.returncode, proc.stderr.splitlines(), "diverged", "at t = ", str(out),
                           "diverged = 1", expected_status=1)
    ds = Result.load(out).dataset
    assert Result(ds).diverged and ds.attrs["diverged"] == 1
    stop = ds.attrs["diverged_at_s"]
    assert 0 < stop < 0.005 and ds["time"].values[-1] < stop
    states = ds.attrs["diverged_states"].split(", ")
    assert states and all(name in ds for name in states) and all(name in line for name in states)
    assert len(np.atleast_1d(ds.attrs["diverged_state_values"])) == len(states)


# --- results that are not results ------------------------------------------------------------------
@pytest.fixture(scope="module")
def saved_result(tmp_path_factory) -> Path:
    dataset = xr.Dataset({"rotor_x": ("time", np.zeros(200), {"units": "m"})}, coords={"time": np.arange(200.0)},
                         attrs={"variant": RIG})
    return Result(dataset).save(tmp_path_factory.mktemp("results") / "small.nc")


@pytest.mark.parametrize("damage,words", [
    (lambda data: data[: len(data) // 2], ["damaged or truncated"]),
    (lambda data: bytes(len(data)), ["is not a netCDF file"]),
    (lambda data: b"", ["is not a netCDF file"]),
    (lambda data: b"time,rotor_x\n0,0\n", ["is not a netCDF file"]),
])
def test_plot_of_a_damaged_file_names_it_and_what_is_wrong(tmp_path, saved_result, capsys, damage, words):
    path = tmp_path / "bad.nc"
    path.write_bytes(damage(saved_result.read_bytes()))
    status, lines = run_main(["plot", path, "--out", tmp_path], capsys)
    assert_one_line(status, lines, str(path), *words)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bad.nc"]


def test_plot_of_a_foreign_netcdf_file_names_the_missing_attribute(tmp_path, capsys):
    path = tmp_path / "foreign.nc"
    xr.Dataset({"x": ("t", np.arange(3.0))}).to_netcdf(path)
    status, lines = run_main(["plot", path], capsys)
    assert_one_line(status, lines, str(path), "not a tmdyn result", "missing attribute 'variant'")


def test_plot_of_a_truncated_file_shows_no_traceback_in_a_process(tmp_path, saved_result):
    path = tmp_path / "cut.nc"
    path.write_bytes(saved_result.read_bytes()[:3000])
    proc = run_process("plot", str(path))
    assert_one_line(proc.returncode, proc.stderr.splitlines(), str(path))


def test_result_load_raises_a_tmdyn_error_for_each_kind_of_bad_file(tmp_path, saved_result):
    cases = {"cut.nc": saved_result.read_bytes()[:100], "zero.nc": bytes(5000)}
    for name, content in cases.items():
        (tmp_path / name).write_bytes(content)
        with pytest.raises(ResultFileError, match=name):
            Result.load(tmp_path / name)
    with pytest.raises(ResultFileError, match="is a folder"):
        Result.load(tmp_path)
    assert issubclass(ResultFileError, TmdynError)


def test_plot_of_a_result_without_samples_says_so(tmp_path, capsys):
    path = Result(xr.Dataset(attrs={"variant": RIG, "run_status": "failed", "run_error": "no statics"})).save(
        tmp_path / "failed.nc")
    status, lines = run_main(["plot", path, "--out", tmp_path], capsys)
    assert_one_line(status, lines, "no samples", "no statics")


# --- parameter files ----------------------------------------------------------------------------
def test_a_parameter_file_that_is_not_utf8_names_the_file_and_offset(tmp_path, capsys):
    path = tmp_path / "latin1.toml"
    path.write_bytes(b'air_gap = { value = 1.8, unit = "mm", source = "caf\xe9" }\n')
    out = tmp_path / "run.nc"
    status, lines = run_main(["simulate", "--params", path, *SHORT, "--out", out], capsys)
    assert_one_line(status, lines, str(path), "not UTF-8", "offset 51")
    assert not out.exists()


# --- names checked before any run ------------------------------------------------------------------
@pytest.fixture
def no_runs(monkeypatch):
    """Make any simulation or search fail the test: the refusals below must come first."""
    from tmdyn.studies import critical, metric_derivatives

    def forbidden(*args, **kwargs):
        raise AssertionError("a run started before the input was checked")

    monkeypatch.setattr(critical, "critical_eccentricity", forbidden)
    monkeypatch.setattr(metric_derivatives, "run_sensitivity", forbidden)
    monkeypatch.setattr(metric_derivatives, "critical_eccentricity_sensitivity", forbidden)


@pytest.mark.parametrize("argv,words", [
    (["critical-eccentricity", "--model", RIG, "--sensitivity", "nosuch"], ["--sensitivity", "'nosuch'", RIG]),
    (["critical-eccentricity", "--model", RIG, "--sensitivity", "air_gap,motor_torqe"],
     ["--sensitivity", "'motor_torqe'", "did you mean motor_torque"]),
    (["critical-eccentricity", "--model", RIG, "--sensitivity", ""], ["--sensitivity", "''"]),
    (["critical-eccentricity", "--model", RIG, "--sensitivity", "rotor_initial_eccentricity"],
     ["--sensitivity", "rotor_initial_eccentricity", "the search varies"]),
    (["sensitivity", "--model", RIG, "--metric", "air_gap_margin_min", "--params", "nosuch"],
     ["--params", "'nosuch'", RIG]),
    (["sensitivity", "--model", RIG, "--metric", "nosuch", "--params", "air_gap"],
     ["--metric", "'nosuch'", "air_gap_margin_min"]),
    (["sensitivity", "--model", RIG, "--metric", "air_gap_margin_min", "--params", "air_gap,air_gap"],
     ["--params", "air_gap", "more than once"]),
    (["sensitivity", "--model", RIG, "--metric", "air_gap_margin_min", "--params", "air_gap", "--motor", "3"],
     ["--motor", "3"]),
    (["sensitivity", "--model", RIG, "--metric", "air_gap_margin_min", "--params", "air_gap", "--t-start", "1"],
     ["--t-start", "1 s"]),
    (["sensitivity", "--model", RIG, "--metric", "air_gap_margin_min", "--params", "air_gap", "--set", "nosuch=1"],
     ["'nosuch'"]),
])
def test_names_are_checked_before_any_run(argv, words, tmp_path, capsys, no_runs):
    status, lines = run_main([*argv, "--out", tmp_path / "out"], capsys)
    assert_one_line(status, lines, *words)
    assert not (tmp_path / "out").exists()


def test_optimise_refuses_fewer_than_one_iteration_at_parse_time(tmp_path, capsys):
    for value in ("0", "-2"):
        status, lines = run_main(["optimise", "admissible-eccentricity", "--model", RIG, "--max-iterations", value,
                                  "--out", tmp_path / "out"], capsys)
        assert_one_line(status, lines, "--max-iterations", f"got {value}", ">= 1")
    assert not (tmp_path / "out").exists()


def test_optimise_api_refuses_fewer_than_one_iteration(tmp_path):
    from tmdyn.studies import optimise
    problem = optimise.admissible_eccentricity_problem(RIG, 2e-4, track_cases=(None,))
    for value in (0, -1, 2.5, True):
        with pytest.raises(OptionError, match="max_iterations"):
            optimise.optimise(problem, tmp_path, max_iterations=value)
    assert list(tmp_path.iterdir()) == []


def test_optimise_checks_the_model_and_overrides_before_any_evaluation(tmp_path, capsys):
    status, lines = run_main(["optimise", "best-clearance", "--model", "nosuch", "--out", tmp_path / "o"], capsys)
    assert_one_line(status, lines, "'nosuch'")
    status, lines = run_main(["optimise", "best-clearance", "--model", RIG, "--set", "air_gapp=1",
                              "--out", tmp_path / "o"], capsys)
    assert_one_line(status, lines, "'air_gapp'", "did you mean air_gap")
    assert not (tmp_path / "o").exists()


# --- generate without sympy --------------------------------------------------------------------
def test_generate_force_without_sympy_says_how_to_install_it():
    proc = run_process("generate", "--force", RIG, code=BLOCK_SYMPY)
    assert_one_line(proc.returncode, proc.stderr.splitlines(), "sympy", "pip install -e '.[symbolic]'")


def test_generate_check_works_without_sympy():
    proc = run_process("generate", "--check", RIG, code=BLOCK_SYMPY)
    assert proc.returncode in (0, 1), proc.stderr  # 1: stale, named on stdout
    assert proc.stderr == "" and RIG in proc.stdout


# --- every other option: one line naming it and its value ------------------------------------------
@pytest.mark.parametrize("argv,words", [
    (["simulate", "--t-end", "inf"], ["--t-end", "'inf'", "finite"]),
    (["simulate", "--t-end", "nan"], ["--t-end", "'nan'"]),
    (["simulate", "--dt", "abc"], ["--dt", "'abc'"]),
    (["simulate", "--dt=-1e-5"], ["--dt", "-1e-5", "> 0"]),
    (["simulate", "--output-interval", "0"], ["--output-interval", "0"]),
    (["simulate", "--max-step", "1e999"], ["--max-step", "1e999"]),
    (["simulate", "--seed", "-1"], ["--seed", "-1", ">= 0"]),
    (["simulate", "--seed", "1.5"], ["--seed", "'1.5'"]),
    (["simulate", "--speed-kmh", "fast"], ["--speed-kmh", "'fast'"]),
    (["simulate", "--speed-kmh", "-80"], ["--speed-kmh", "-80"]),
    (["simulate", "--method", "euler"], ["--method", "'euler'", "zhai"]),
    (["simulate", "--rtol", "1"], ["--rtol", "1", "1e-13"]),
    (["simulate", "--rtol", "tight"], ["--rtol", "'tight'"]),
    (["simulate", "--initial-state", "moving"], ["--initial-state", "'moving'"]),
    (["simulate", "--set", "air_gap"], ["--set", "'air_gap'", "name=value"]),
    (["simulate", "--set", "=1"], ["--set", "'=1'"]),
    (["simulate", "--set", "air_gap=wide"], ["air_gap", "'wide'"]),
    (["simulate", "--set", "air_gap=2 kg"], ["air_gap", "'kg'", "cannot be converted"]),
    (["simulate", "--set", "air_gap=10**10**10"], ["air_gap"]),
    (["simulate", "--set", "air_gap=nan"], ["air_gap", "nan"]),
    (["simulate", "--track", "nosuch.csv"], ["nosuch.csv"]),
    (["simulate", "--track", "2"], ["track", "'2'", RIG]),
    (["simulate", "--params", "nosuch"], ["'nosuch'", "hx_locomotive"]),
    (["plot", "missing.nc"], ["'missing.nc'", "does not exist"]),
    (["study", "elasticity", "--workers", "0"], ["--workers", "0", ">= 1"]),
    (["study", "elasticity", "--workers", "two"], ["--workers", "'two'"]),
    (["study", "elasticity", "--discard", "nan"], ["--discard", "'nan'"]),
    (["study", "elasticity", "--seed", "x"], ["--seed", "'x'"]),
    (["study", "elasticity", "--t-end", "inf"], ["--t-end", "'inf'"]),
    (["study", "elasticity", "--scheduler", "tcp://a b"], ["--scheduler", "'tcp://a b'"]),
    (["study", "elasticity", "--set", "nosuch=1"], ["'nosuch'"]),
    (["critical-eccentricity", "--model", RIG, "--tol", "0.2xx"], ["--tol", "'0.2xx'", "0.005mm"]),
    (["critical-eccentricity", "--model", RIG, "--upper", "1e999"], ["--upper", "'1e999'", "finite"]),
    (["critical-eccentricity", "--model", RIG, "--lower=-1mm"], ["--lower", "'-1mm'", ">= 0"]),
    (["critical-eccentricity", "--model", RIG, "--scan-points", "1"], ["--scan-points", "1", ">= 2"]),
    (["critical-eccentricity", "--model", RIG, "--max-simulations", "0"], ["--max-simulations", "0"]),
    (["critical-eccentricity", "--model", RIG, "--points-per-round", "x"], ["--points-per-round", "'x'"]),
    (["critical-eccentricity", "--model", RIG, "--scheduler", ""], ["--scheduler", "''"]),
    (["critical-eccentricity", "--model", RIG, "--diverged", "maybe"], ["--diverged", "'maybe'"]),
    (["optimise", "best-clearance", "--model", RIG, "--min-loaded-zone-deg", "400"],
     ["--min-loaded-zone-deg", "400", "360"]),
    (["optimise", "best-clearance", "--model", RIG, "--margin", "0.2 inch"], ["--margin", "'0.2 inch'"]),
    (["optimise", "best-clearance", "--model", RIG, "--workers", "0"], ["--workers", "0"]),
    (["optimise", "best-clearance", "--model", RIG, "--bearing", "middle"], ["--bearing", "'middle'"]),
    (["sensitivity", "--model", RIG, "--metric", "air_gap_margin_min", "--params", "air_gap", "--motor", "0"],
     ["--motor", "0"]),
    (["sensitivity", "--model", RIG, "--metric", "air_gap_margin_min", "--params", "air_gap",
      "--at-eccentricity", "1mm"], ["--at-eccentricity", "critical_eccentricity"]),
])
def test_each_bad_option_value_gives_one_line_naming_it(argv, words, tmp_path, capsys, no_runs, monkeypatch):
    monkeypatch.chdir(tmp_path)  # any default output folder would be made here
    status, lines = run_main(argv, capsys)
    assert_one_line(status, lines, *words)
    assert list(tmp_path.iterdir()) == []


def test_plot_kind_all_into_one_file_is_refused(tmp_path, saved_result, capsys):
    status, lines = run_main(["plot", saved_result, "--out", tmp_path / "one.png"], capsys)
    assert_one_line(status, lines, "--out", "one.png", "--kind all")
    status, lines = run_main(["plot", saved_result, "--kind", "orbit"], capsys)
    assert_one_line(status, lines, "--kind", "'orbit'", "rotor_orbit")
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("content,words", [
    (b'[problem]\nmodel = "motor_rig_rigid"\n# caf\xe9\n', ["not UTF-8", "byte 0xe9 at offset 41"]),
    (b'[problem]\nmodel = "motor_rig_rigid"\n[[variables]]\nlower = 0\nupper = 1\n', ["[[variables]]", "name"]),
    (b'[problem]\nmodel = "motor_rig_rigid"\ntrack_cases = 2\n[objective]\nmaximize = "air_gap"\n',
     ["track_cases = 2"]),
    (b'problem = 3\n', ["[problem] table"]),
    (b'[problem]\nmodel = "motor_rig_rigid"\n[[variables]]\nname = "air_gapp"\nlower = 0\nupper = 1e-3\n'
     b'[objective]\nmaximize = "air_gapp"\n', ["'air_gapp'", "did you mean air_gap"]),
])
def test_a_bad_optimise_study_file_is_refused_in_one_line(content, words, tmp_path, capsys):
    path = tmp_path / "problem.toml"
    path.write_bytes(content)
    status, lines = run_main(["optimise", "study-file", "--study-file", path, "--out", tmp_path / "out"], capsys)
    assert_one_line(status, lines, *words)
    assert not (tmp_path / "out").exists()
