"""The ``tmdyn`` command line: generate, simulate, plot, studies and analyses.

Errors a user can fix are reported in one line (``tmdyn: error: ...``) with
exit status 2, before any run where the input decides them; tracebacks are kept
for bugs. A simulation that diverges keeps its samples up to then (saved to
``--out``, marked ``diverged = 1``), says so in one line, and exits with status 1.
"""
from __future__ import annotations

import argparse
import math
import os
import re
import sys
import types
import warnings
from pathlib import Path

from tmdyn.runtime.errors import OptionError, SimulationDiverged, StepSizeWarning, TmdynError

from .destinations import check_output_file, check_output_folder

DIVERGED_EXIT_STATUS = 1  # a run that diverged: its samples up to then are saved, marked diverged
ERROR_EXIT_STATUS = 2  # bad input, or a result that could not be written where asked


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # one clear line, no usage dump
        self.exit(ERROR_EXIT_STATUS, f"tmdyn: error: {_one_line(message)} (see `{self.prog} --help`)\n")


def _one_line(text) -> str:
    """``text`` with its line breaks folded into spaces: an error is reported in one line."""
    return " ".join(str(text).split())


def _shown(text: str, limit: int = 60) -> str:
    """``repr(text)`` shortened to about ``limit`` characters."""
    shown = repr(text)
    return shown if len(shown) <= limit else f"{shown[:limit - 5]}...{shown[-2:]}"


# --- argument types: each refuses a bad value with argparse's one-line error ------------------------
def _assignment(text: str):
    """``name=value`` of --set: the value as a float (SI) if it is a number, else as given (with a unit)."""
    if "=" not in text:
        raise argparse.ArgumentTypeError(f"--set expects name=value (value in SI, or with a unit: "
                                         f"'rotor_initial_eccentricity=0.4 mm'), got {_shown(text)}")
    name, value = (part.strip() for part in text.split("=", 1))
    if not name:
        raise argparse.ArgumentTypeError(f"--set expects name=value, got no name in {_shown(text)}")
    try:
        return name, float(value)
    except ValueError:
        return name, value


def _finite_number(text: str, what: str) -> float:
    """``text`` as a finite float, else ArgumentTypeError naming ``what`` was expected."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected {what}, got {_shown(text)}") from None
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"expected a finite number ({what}), got {_shown(text)}")
    return value


def _number_in(what: str, unit: str, *, above: float | None = None, at_least: float | None = None,
               at_most: float | None = None):
    """An argument type: a finite number of ``unit`` ``what`` is, > ``above``, or within [``at_least``,
    ``at_most``]; else argparse's one-line error saying what is allowed."""
    if above is not None:
        allowed = f"> {above:g} {unit}"
    elif at_most is not None:
        allowed = f"in [{at_least:g}, {at_most:g}] {unit}"
    else:
        allowed = f">= {at_least:g} {unit}"

    def parse(text: str) -> float:
        value = _finite_number(text, what)
        if (above is not None and not value > above) or (at_least is not None and value < at_least) \
                or (at_most is not None and value > at_most):
            raise argparse.ArgumentTypeError(f"must be {allowed}, got {text}")
        return value

    parse.__doc__ = f"{what[0].upper()}{what[1:]}, {allowed}."
    return parse


_seconds = _number_in("a time in seconds", "s", above=0)
_seconds_or_zero = _number_in("a time in seconds", "s", at_least=0)
_speed_kmh = _number_in("a speed in km/h", "km/h", above=0)
_degrees = _number_in("an angle in degrees", "deg", at_least=0, at_most=360)


def _whole_number(minimum: int):
    """The type of an option that takes a whole number >= ``minimum``."""
    def whole_number(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected a whole number >= {minimum}, got {_shown(text)}") from None
        if value < minimum:
            raise argparse.ArgumentTypeError(f"must be >= {minimum}, got {value}")
        return value
    whole_number.__name__ = f"whole number >= {minimum}"
    return whole_number


_count = _whole_number(1)  # workers, iterations, runs, motors
_seed = _whole_number(0)


def _relative_tolerance(text: str) -> float:
    from tmdyn.runtime.adaptive import RTOL_RANGE
    value = _finite_number(text, "a relative tolerance such as 1e-6")
    low, high = RTOL_RANGE
    if not low <= value <= high:
        raise argparse.ArgumentTypeError(f"must be in [{low:g}, {high:g}], got {text}")
    return value


_LENGTH_UNITS_MM = {"mm": 1.0, "um": 1e-3, "µm": 1e-3, "m": 1e3}
_LENGTH = re.compile(r"\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*(mm|um|µm|m)?\s*")


def _length_mm(text: str) -> float:
    """A length in mm from '0.005mm', '0.005 mm', '5 um', '5e-6 m' or a bare number (read as mm)."""
    match = _LENGTH.fullmatch(text)
    if match is None:
        raise argparse.ArgumentTypeError(f"expected a length such as '0.005mm', '0.005 mm' or 0.005 (mm), "
                                         f"got {_shown(text)}")
    value = float(match.group(1)) * _LENGTH_UNITS_MM[match.group(2) or "mm"]
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"expected a finite length, got {_shown(text)}")
    if value < 0:
        raise argparse.ArgumentTypeError(f"must be >= 0, got {_shown(text)}")
    return value


_SCHEDULER = re.compile(r"(?:[a-z][a-z0-9+.-]*://)?[^\s/]+(?:/\S*)?", re.IGNORECASE)


def _scheduler_address(text: str) -> str:
    """A Dask scheduler address such as 'tcp://host:8786' (whether one answers is checked when connecting)."""
    if _SCHEDULER.fullmatch(text.strip()) is None:
        raise argparse.ArgumentTypeError(f"expected a Dask scheduler address such as 'tcp://host:8786', "
                                         f"got {_shown(text)}")
    return text.strip()


#: the argument types, for the subcommands defined in other modules (studies.optimise, studies.metric_derivatives)
ARGUMENT_TYPES = types.SimpleNamespace(assignment=_assignment, seconds=_seconds, seconds_or_zero=_seconds_or_zero,
                                       length_mm=_length_mm, count=_count, seed=_seed, degrees=_degrees,
                                       scheduler=_scheduler_address)


WRITE_ERRORS = (OSError, RuntimeError)  # netCDF4 reports a failed write (a full disk, say) as RuntimeError


def _save_result(result, path: Path, option: str = "--out") -> tuple[Path, str | None]:
    """Save ``result`` at ``path``; if that fails, in the temporary folder instead.

    Returns (where it is, None) or (where it is, why ``path`` failed); raises OptionError if it could be
    saved nowhere.
    """
    import tempfile
    try:
        return result.save(path), None
    except WRITE_ERRORS as exc:
        failure = f"{option} {str(path)!r} could not be written ({_reason(exc)})"
    rescue = None
    try:
        fd, rescue = tempfile.mkstemp(prefix=f"tmdyn_{path.stem}_", suffix=path.suffix or ".nc")
        os.close(fd)
        return result.save(rescue), failure
    except WRITE_ERRORS as exc:
        if rescue is not None:
            Path(rescue).unlink(missing_ok=True)
        raise OptionError(f"{failure}, nor in the temporary folder ({_reason(exc)}): the result is lost") from None


def _reason(exc: Exception) -> str:
    """The operating system's words for ``exc`` ('Permission denied'), else its message."""
    return getattr(exc, "strerror", None) or str(exc) or type(exc).__name__


def _add_critical_parser(sub) -> None:
    """The ``critical-eccentricity`` subcommand (studies.critical)."""
    c = sub.add_parser("critical-eccentricity",
                       help="the smallest initial rotor eccentricity e0 at which rub-impact occurs (min air-gap "
                            "margin <= 0) within the window: parallel bracketing and refinement; resumes")
    c.add_argument("--model", required=True,
                   help="rigid (locomotive_rigid, RM), flexible (locomotive_flexible, FM) or a variant name "
                        "(e.g. motor_rig_rigid)")
    c.add_argument("--track", default=None,
                   help="track case for the locomotive models: 1 none, 2 measured, 3 aar6, 4 aar5 "
                        "(default: 2, measured, the paper's Sec. 3.3 condition); not for the rigs")
    c.add_argument("--seed", type=_seed, default=0, help="seed of a generated track profile (default: 0)")
    c.add_argument("--tol", type=_length_mm, default=0.005,
                   help="width of the final bracket, e.g. 0.005mm, '5 um'; a bare number is in mm (default: 0.005mm)")
    c.add_argument("--lower", type=_length_mm, default=0.0, help="lowest e0 searched; bare number in mm (default: 0mm)")
    c.add_argument("--upper", type=_length_mm, default=2.0,
                   help="highest e0 searched; bare number in mm (default: 2mm)")
    c.add_argument("--t-end", type=_seconds, default=None,
                   help="simulated time per run [s] (default: 1 s on the locomotive, i.e. 22 m at 80 km/h, past the "
                        "10 m fade-in of the track irregularity into steady running; 0.5 s on a rig). Cost per run "
                        "here: locomotive_rigid about 3.5 s per simulated s + 10 s statics, locomotive_flexible "
                        "about 20 s per simulated s + 15 s statics")
    c.add_argument("--dt", type=_seconds, default=None, help="time step [s] (default: the model's)")
    c.add_argument("--output-interval", type=_seconds, default=None,
                   help="spacing of the samples the margin is taken from [s] (default: about 1e-4 s)")
    c.add_argument("--params", default="hx_locomotive", help="parameter set (default: hx_locomotive)")
    c.add_argument("--set", dest="overrides", action="append", type=_assignment, default=[], metavar="NAME=VALUE",
                   help="override a parameter in every run, e.g. --set 'air_gap=1.6 mm' (not "
                        "rotor_initial_eccentricity: that is searched)")
    c.add_argument("--out", type=Path, default=None,
                   help="output folder: runs/, critical_eccentricity.json and .png (default: "
                        "results/critical_<variant>[_<track>])")
    c.add_argument("--workers", type=_count, default=None,
                   help="parallel runs, and evaluations per round (default: run_all's, min(2, CPUs); 2 per round)")
    c.add_argument("--points-per-round", type=_count, default=None,
                   help="evaluations per refinement round (default: --workers, else 2); decides the points, keep "
                        "it for a resume")
    c.add_argument("--scan-points", type=_whole_number(2), default=None,
                   help="points of the coarse scan over [lower, upper] (default: max(3, per round) rounded up to "
                        "whole rounds)")
    c.add_argument("--max-simulations", type=_count, default=60, help="at most this many e0 values (default: 60)")
    c.add_argument("--diverged", choices=["evidence", "samples", "rub", "exclude"], default="evidence",
                   help="how a diverged run counts: evidence (rub if its samples reach margin <= 0 or it stopped "
                        "on a limit the model declares as the rotor pulled onto the stator, else no verdict; "
                        "default), samples (rub only if its samples reach margin <= 0), rub (always rub), "
                        "exclude (never a verdict)")
    c.add_argument("--failed", choices=["unknown", "pull-in"], default="unknown",
                   help="how a failed run counts: unknown (no verdict; default), pull-in (rub if the statics "
                        "reports a static pull-in: its steady state ends in a fold short of this e0)")
    c.add_argument("--scheduler", type=_scheduler_address, default=None, metavar="ADDRESS",
                   help="run on the Dask cluster of this scheduler, e.g. tcp://host:8786 (default: local processes)")
    c.add_argument("--sensitivity", default=None, metavar="P1,P2,...",
                   help="also the derivatives of the critical e0 by these parameters: the implicit-function "
                        "theorem on the margin, from one tangent run at the no-rub end of the final bracket")
    c.add_argument("--json", action="store_true",
                   help="print the result as JSON on stdout (nothing else on stdout); files are still written")
    c.add_argument("--no-progress", action="store_true", help="hide the progress bars and round log (stderr)")


def _inclination(text: str) -> float:
    """A rail inclination as a ratio '1/40', a number 0.025 or 0 (upright rails), within [0, 0.1]."""
    match = re.fullmatch(r"\s*(\d+(?:\.\d*)?)\s*/\s*(\d+(?:\.\d*)?)\s*", text)
    try:
        value = float(match.group(1)) / float(match.group(2)) if match else float(text)
    except (ValueError, ZeroDivisionError):
        raise argparse.ArgumentTypeError(f"expected a ratio such as 1/40 or a number such as 0.025, "
                                         f"got {_shown(text)}") from None
    if not (math.isfinite(value) and 0 <= value <= 0.1):
        raise argparse.ArgumentTypeError(f"must be in [0, 0.1] (e.g. 1/40, 1/20, 0), got {_shown(text)}")
    return value


def _add_contact_geometry_parser(sub) -> None:
    """The ``contact-geometry`` subcommand (runtime.contact_geometry)."""
    c = sub.add_parser("contact-geometry",
                       help="rigid wheel-rail contact geometry of a wheelset over its lateral displacement (table "
                            "as netCDF, figure as PNG) and the equivalent conicity")
    c.add_argument("--wheel", default="S1002", help="wheel profile: S1002 or a CSV file of lateral_mm,height_mm "
                                                    "(default: S1002)")
    c.add_argument("--rail", default="60E1", help="rail profile: 60E1 (UIC60) or a CSV file of lateral_mm,height_mm "
                                                  "(default: 60E1)")
    c.add_argument("--gauge", type=_length_mm, default=1435.0,
                   help="track gauge, 14 mm below the rail top; bare number in mm (default: 1435mm)")
    c.add_argument("--inclination", type=_inclination, default=1 / 40, help="rail inclination (default: 1/40)")
    c.add_argument("--rolling-radius", type=_length_mm, default=625.0,
                   help="nominal rolling radius r0 at the taping line; bare number in mm (default: 625mm)")
    c.add_argument("--flange-back", type=_length_mm, default=1360.0,
                   help="distance between the flange backs; bare number in mm (default: 1360mm)")
    c.add_argument("--out", type=Path, default=Path("results/contact_geometry"),
                   help="output folder: contact_geometry.nc and contact_geometry.png "
                        "(default: results/contact_geometry)")


def _profile_argument(text: str, kind: str, option: str):
    from tmdyn.runtime.profiles import load_profile_csv, named_profile
    if text.lower().endswith(".csv"):
        if not Path(text).is_file():
            raise OptionError(f"{option} {text!r}: no such file; allowed: "
                              f"{'S1002' if kind == 'wheel' else '60E1'} or a CSV file of lateral_mm,height_mm")
        return load_profile_csv(text, kind)
    try:
        return named_profile(text, kind)
    except TmdynError as exc:
        raise OptionError(f"{option} {text!r}: {exc}") from None


def _contact_geometry(args) -> int:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from tmdyn.runtime.contact_geometry import Track, contact_table, equivalent_conicity
    from tmdyn.runtime.files import atomic_path
    check_output_folder(args.out)
    wheel = _profile_argument(args.wheel, "wheel", "--wheel")
    rail = _profile_argument(args.rail, "rail", "--rail")
    track = Track(gauge=args.gauge * 1e-3, inclination=args.inclination, rolling_radius=args.rolling_radius * 1e-3,
                  flange_back=args.flange_back * 1e-3)
    table = contact_table(wheel, rail, track)  # everything is computed before anything is written
    conicities = [equivalent_conicity(table, a * 1e-3) for a in (2.0, 3.0, 4.0)]
    fig = table.plot()
    nc, png = args.out / "contact_geometry.nc", args.out / "contact_geometry.png"
    try:
        table.save(nc)
        with atomic_path(png) as tmp:
            fig.savefig(tmp, dpi=130, format="png")
    except WRITE_ERRORS as exc:
        raise OptionError(f"--out {str(args.out)!r}: the results could not be written ({_reason(exc)})") from None
    finally:
        plt.close(fig)
    ds = table.dataset
    centre = ds.sel(lateral_displacement=0.0, method="nearest")
    dr = [float(ds["rolling_radius_difference"].interp(lateral_displacement=y * 1e-3)) * 1e3 for y in (1, 3, 5)]
    onset = table.flange_contact_onset()
    branch = table.flange_branch_onset()
    print(f"{wheel.name} on {rail.name}: gauge {args.gauge:g} mm, inclination {args.inclination:.4g}, "
          f"r0 {args.rolling_radius:g} mm, flange back {args.flange_back:g} mm (rigid, no yaw)")
    print(f"  centred contact: {float(centre['wheel_contact_lateral'].sel(side='left')) * 1e3:+.2f} mm from the "
          f"taping line on the wheel, {float(centre['rail_contact_lateral'].sel(side='left')) * 1e3:+.2f} mm from the "
          f"rail centre line; b = {table.half_contact_distance * 1e3:.2f} mm")
    print("  delta r at y = 1, 3, 5 mm: " + ", ".join(f"{v:.3f}" for v in dr) + " mm")
    print("  flange contact (angle > 45 deg): " + ("none in the table" if onset is None else
          f"between y = {onset[0] * 1e3:.2f} and {onset[1] * 1e3:.2f} mm") +
          ("" if branch is None else f"; a flange configuration exists from y = {branch[1] * 1e3:.2f} mm"))
    print("  tan gamma_e (EN 15302 / harmonic) at A = 2, 3, 4 mm: " +
          ", ".join(f"{c.klingel:.3f} / {c.harmonic:.3f}" for c in conicities))
    print(f"wrote {nc}, {png}")
    return 0


def _add_stability_parser(sub) -> None:
    """The ``stability`` subcommand (runtime.linear_stability, studies.stability)."""
    c = sub.add_parser("stability",
                       help="linear stability of steady running over the running speed: frequency and damping ratio "
                            "of the least-damped modes, the critical (hunting) speed; netCDF and figure")
    c.add_argument("--model", default="wheelset_rig",
                   help="model variant with a running speed (default: wheelset_rig)")
    c.add_argument("--params", default="hx_locomotive",
                   help="parameter set name or TOML file (default: hx_locomotive)")
    c.add_argument("--set", dest="overrides", action="append", type=_assignment, default=[], metavar="NAME=VALUE",
                   help="override a parameter; value in SI units or with a unit, e.g. --set "
                        "'primary_lateral_stiffness=5e5' (not running_speed: that is swept)")
    c.add_argument("--speeds", nargs=2, type=_stability_speed, default=(10.0, 100.0), metavar=("LOW", "HIGH"),
                   help="the speed range [m/s], 0 < LOW < HIGH <= the model's highest running speed "
                        "(default: 10 100)")
    c.add_argument("--points", type=_whole_number(2), default=46,
                   help="speeds in the range, evenly spaced, both ends included (default: 46, 2 m/s apart)")
    c.add_argument("--critical", action="store_true",
                   help="find the critical speed by bisection to --tolerance in the interval of the sweep where the "
                        "least damping ratio changes sign (default: interpolated between the sweep's points)")
    c.add_argument("--tolerance", type=_stability_tolerance, default=None,
                   help="with --critical: width of the final bracket [m/s] (default: 0.01)")
    c.add_argument("--modes", type=_count, default=6,
                   help="modes kept: those least damped over the sweep (default: 6)")
    c.add_argument("--conicity", type=_conicity, default=None, metavar="LAMBDA",
                   help="coned wheels of tan(cone angle) LAMBDA on knife-edge rails instead of the model's profile "
                        "contact table (Hertz constant and creep factors of the centred profiles)")
    c.add_argument("--no-spin-creep", action="store_true",
                   help="with --conicity: spin creep factor c23 = 0 (the textbook wheelset)")
    c.add_argument("--out", type=Path, default=Path("results/stability.nc"),
                   help="netCDF result file (default: results/stability.nc)")
    c.add_argument("--figure", type=Path, default=None,
                   help="figure file (.png or .pdf; default: beside --out, with .png)")


_stability_speed = _number_in("a running speed in m/s", "m/s", above=0)
_stability_tolerance = _number_in("a speed tolerance in m/s", "m/s", above=0)


def _conicity(text: str) -> float:
    """tan of the cone angle, in (0, 1)."""
    value = _finite_number(text, "a conicity such as 0.05")
    if not 0 < value < 1:
        raise argparse.ArgumentTypeError(f"must be in (0, 1) (tan of the cone angle, e.g. 0.05), got {text}")
    return value


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="tmdyn", description="Locomotive traction-motor dynamics, compiled from symbolic laws.")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)

    g = sub.add_parser("generate", help="write generated/<variant>/ from symbolic/ (skips up-to-date variants)")
    g.add_argument("variants", nargs="*", help="variants to generate (default: all)")
    g.add_argument("--check", action="store_true",
                   help="do not write; exit 1 naming each stale or missing variant")
    g.add_argument("--force", action="store_true", help="regenerate even if up to date")

    s = sub.add_parser("simulate", help="simulate a model variant and write the result as netCDF")
    s.add_argument("--model", default="motor_rig_rigid", help="model variant (default: motor_rig_rigid)")
    s.add_argument("--params", default="hx_locomotive",
                   help="parameter set name or TOML file (default: hx_locomotive)")
    s.add_argument("--set", dest="overrides", action="append", type=_assignment, default=[], metavar="NAME=VALUE",
                   help="override a parameter; value in SI units or with a unit, e.g. --set 'air_gap=2 mm'")
    s.add_argument("--t-end", type=_seconds, default=1.0, help="simulated time [s] (default: 1.0)")
    s.add_argument("--dt", type=_seconds, default=None,
                   help="time step [s] (default: from the model's fastest mode, checked against stability)")
    s.add_argument("--allow-unstable-dt", action="store_true",
                   help="run with a --dt above the linear stability bound (the run may diverge; it is then "
                        "saved up to there and marked)")
    s.add_argument("--output-interval", type=_seconds, default=None,
                   help="spacing of stored samples [s], a multiple of dt (default: about 1e-4 s)")
    s.add_argument("--method", default="zhai", choices=["zhai", "rk4", "dopri5"],
                   help="integrator: zhai or rk4 at the fixed step --dt, or dopri5 (adaptive Dormand-Prince "
                        "5(4), steps chosen for --rtol) (default: zhai)")
    s.add_argument("--rtol", type=_relative_tolerance, default=None,
                   help="dopri5 only: relative error allowed per step [1] (default: 1e-6); the absolute "
                        "tolerance is rtol x 10 um for displacements, 1e-4 rad for tilts, 1 cm/s and "
                        "0.1 rad/s for their rates")
    s.add_argument("--max-step", type=_seconds, default=None, help="dopri5 only: longest step [s] (default: none)")
    s.add_argument("--initial-state", default="static", choices=["static", "balanced", "zero"],
                   help="start at the static equilibrium (default; the rotor's unbalance frozen at t = 0), at "
                        "that of the rotor without its unbalance (balanced: coasting, where no frozen state "
                        "exists), or at zero displacement")
    s.add_argument("--track", default=None,
                   help="track irregularity for the locomotive models: 1 none, 2 measured (shipped stand-in "
                        "sample), 3 aar6, 4 aar5, or a CSV file of distance_m,vertical_left_m,vertical_right_m "
                        "(default: none)")
    s.add_argument("--seed", type=_seed, default=0, help="seed of a generated irregularity profile (default: 0)")
    s.add_argument("--speed-kmh", type=_speed_kmh, default=None,
                   help="running speed of a locomotive model [km/h] (default: the parameter set's, 80 km/h)")
    s.add_argument("--out", type=Path, default=Path("results/run.nc"), help="netCDF result file")
    s.add_argument("--no-progress", action="store_true", help="hide the progress bar")

    p = sub.add_parser("plot", help="plot a saved result")
    p.add_argument("file", type=Path, help="netCDF result written by `tmdyn simulate`")
    p.add_argument("--kind", default="all",
                   help="rotor_orbit, time_series, roller_loads, shaft_deflection, motor_forces, or all (default: "
                        "every kind the result's model computes)")
    p.add_argument("--out", type=Path, default=None,
                   help="output file (.png/.pdf) or directory (default: next to the result)")

    st = sub.add_parser("study", help="run one of the paper's studies: runs (netCDF), figures, table and report")
    st.add_argument("study", choices=["elasticity", "track", "eccentricity", "paper"],
                    help="study: elasticity (RM vs FM, paper Section 3.1), track (track cases 1-4, Section 3.2), "
                         "eccentricity (initial eccentricity e0, Section 3.3), paper (all three in turn)")
    st.add_argument("--quick", action="store_true", help="a short smoke version (the study file's [quick] table)")
    st.add_argument("--out", type=Path, default=None, help="output folder (default: results/study_<name>[_quick])")
    st.add_argument("--t-end", type=_seconds, default=None, help="simulated time per run [s] (default: study file)")
    st.add_argument("--dt", type=_seconds, default=None, help="time step [s] (default: study file, else the model's)")
    st.add_argument("--discard", type=_seconds_or_zero, default=None,
                    help="initial settling time left out of statistics [s]")
    st.add_argument("--seed", type=_seed, default=None, help="seed of the track irregularity (default: study file)")
    st.add_argument("--set", dest="overrides", action="append", type=_assignment, default=[], metavar="NAME=VALUE",
                    help="override a parameter in every run, e.g. --set 'rotor_initial_eccentricity=0.4 mm'")
    st.add_argument("--study-file", type=Path, default=None,
                    help="TOML study file (default: studies/study_files/<study>.toml; not with `paper`)")
    st.add_argument("--workers", type=_count, default=None, help="parallel runs (default: min(2, CPUs))")
    st.add_argument("--scheduler", type=_scheduler_address, default=None, metavar="ADDRESS",
                    help="run on the Dask cluster of this scheduler, e.g. tcp://host:8786 (default: local processes)")
    st.add_argument("--no-progress", action="store_true", help="hide the progress bar")
    _add_critical_parser(sub)
    _add_contact_geometry_parser(sub)
    _add_stability_parser(sub)
    from . import metric_derivatives, optimise
    metric_derivatives.add_parser(sub, ARGUMENT_TYPES)
    optimise.add_parser(sub, ARGUMENT_TYPES)
    return parser


def _generate(args) -> int:
    try:
        from tmdyn.symbolic.codegen.generate import run  # sympy is imported only if a variant must be rebuilt
    except ImportError:
        missing = _missing_generator_module()
        if missing is None:
            raise
        raise OptionError(_generator_needs(missing, check_works=False)) from None
    try:
        return run(args.variants, check=args.check, force=args.force)
    except ImportError:
        missing = _missing_generator_module()
        if missing is None:
            raise
        raise OptionError(_generator_needs(missing, check_works=True)) from None


def _generator_needs(missing: str, check_works: bool) -> str:
    """The message for a code generation that cannot import ``missing``."""
    works_without = " (`tmdyn generate --check` works without it)" if check_works else ""
    return (f"generating the code needs {missing}, which cannot be imported here; install it with "
            f"pip install -e '.[symbolic]'{works_without}")


def _missing_generator_module() -> str | None:
    """The first module code generation needs that cannot be imported, or None."""
    import importlib
    for name in ("sympy", "tmdyn.symbolic"):
        try:
            importlib.import_module(name)
        except ImportError:
            return name
    return None


def _simulate(args) -> int:
    from tmdyn.runtime import Model, Parameters
    check_output_file(args.out)
    params = Parameters.load(args.params)
    if args.overrides:
        params = params.replace(**dict(args.overrides))
    model = Model.load(args.model)
    track = args.track
    if track is not None and track.lower().endswith(".csv"):
        from tmdyn.runtime.irregularity import TrackIrregularity
        track = TrackIrregularity.load_csv(track)
    adaptive = {k: v for k, v in (("rtol", args.rtol), ("max_step", args.max_step)) if v is not None}
    try:
        with warnings.catch_warnings():
            if args.allow_unstable_dt:  # asked for: no warning that dt is above the bound
                warnings.simplefilter("ignore", StepSizeWarning)
            result = model.simulate(params, t_end=args.t_end, dt=args.dt, method=args.method,
                                    output_interval=args.output_interval, initial_state=args.initial_state,
                                    progress=not args.no_progress, track=track, seed=args.seed,
                                    speed_kmh=args.speed_kmh, allow_unstable_dt=args.allow_unstable_dt,
                                    **adaptive)
    except SimulationDiverged as diverged:
        return _save_diverged(diverged, args.out)
    path, failure = _save_result(result, args.out)
    if failure:
        raise OptionError(f"{failure}; the result was saved to {str(path)!r} instead")
    ds = result.dataset
    steps = (f"dt = {ds.attrs['dt']:g} s" if "dt" in ds.attrs else
             f"rtol = {ds.attrs['rtol']:g}, {ds.attrs['steps_accepted']} steps of {ds.attrs['dt_min']:.3g} to "
             f"{ds.attrs['dt_max']:.3g} s")
    print(f"{args.model}: {ds.sizes['time']} samples to t = {args.t_end:g} s, {steps} "
          f"({ds.attrs['method']}, {model.backend}); wrote {path}")
    return 0


def _save_diverged(diverged: SimulationDiverged, out: Path) -> int:
    """Save the samples of a diverged run, marked diverged, and say so and where in one line."""
    partial = diverged.partial
    if partial is None:
        _report(f"{diverged}; no samples to save")
        return DIVERGED_EXIT_STATUS
    partial.mark_diverged(diverged.time, diverged.states, str(diverged))
    path, failure = _save_result(partial, out)
    where = f"{failure}; they were saved to {str(path)!r} instead" if failure else f"saved to {str(path)!r}"
    samples = partial.dataset.sizes.get("time", 0)
    _report(f"{diverged}; the samples before it ({samples}) were {where}, marked diverged = 1")
    return DIVERGED_EXIT_STATUS


def _report(message: str) -> None:
    print(f"tmdyn: error: {_one_line(message)}", file=sys.stderr)


def _plot(args) -> int:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from tmdyn.runtime import Result
    from tmdyn.runtime.plots import KINDS, check_plottable
    kinds = list(KINDS) if args.kind == "all" else [args.kind]
    for kind in kinds:
        if kind not in KINDS:
            raise OptionError(f"--kind {kind!r}: allowed {list(KINDS)} or all")
    one_file = args.out is not None and args.out.suffix in (".png", ".pdf")
    if one_file and len(kinds) > 1:
        raise OptionError(f"--out {str(args.out)!r} names one figure file, but --kind {args.kind} makes several; "
                          f"give a folder, or one --kind")
    result = Result.load(args.file)
    check_plottable(result)
    folder = args.out if args.out is not None and not one_file else args.file.parent
    if one_file:
        check_output_file(args.out)
    else:
        check_output_folder(folder, "--out" if args.out is not None else "--out (default: the result's folder)")
    written = []
    for kind in kinds:
        try:
            fig = result.plot(kind)
        except OptionError:
            if args.kind != "all":
                raise
            continue  # a kind this model does not compute (e.g. shaft deflection of the rigid motor)
        target = args.out if one_file else Path(folder) / f"{args.file.stem}_{kind}.png"
        _save_figure(fig, target)
        plt.close(fig)
        written.append(str(target))
    if not written:
        raise OptionError(f"--kind all: none of {list(KINDS)} applies to this result of "
                          f"{result.dataset.attrs.get('variant')}")
    print("wrote " + ", ".join(written))
    return 0


def _save_figure(fig, target: Path) -> None:
    """``fig`` as an image at ``target``; OptionError naming it if it cannot be written."""
    try:
        target.parent.mkdir(parents=True, exist_ok=True)
        fig.savefig(target, dpi=130)
    except OSError as exc:
        raise OptionError(f"--out: the figure {str(target)!r} could not be written ({_reason(exc)})") from None


def _study_config(name, args):
    from tmdyn.runtime import Parameters
    from tmdyn.studies import eccentricity, elasticity, track
    module = {"elasticity": elasticity, "track": track, "eccentricity": eccentricity}[name]
    if args.study_file is not None:
        _check_utf8_file(args.study_file, "--study-file")
    config = module.load_config(args.study_file, quick=args.quick)
    for field, value in (("t_end_s", args.t_end), ("dt_s", args.dt), ("discard_s", args.discard), ("seed", args.seed)):
        if value is not None:
            setattr(config, field, value)
    if config.discard_s < 0 or config.discard_s >= config.t_end_s:
        raise OptionError(f"--discard {config.discard_s:g} s must be >= 0 and < t_end = {config.t_end_s:g} s")
    config.overrides.update(dict(args.overrides))
    Parameters.load(config.parameter_set).replace(**config.overrides)  # a bad --set fails here, before any run
    return module, config


def _check_utf8_file(path: Path, option: str) -> None:
    """OptionError naming ``option`` if the file at ``path`` exists but is not UTF-8 text (TOML's encoding)."""
    try:
        path.read_bytes().decode("utf-8")
    except UnicodeDecodeError as exc:
        raise OptionError(f"{option} {str(path)!r} is not UTF-8 text: byte 0x{exc.object[exc.start]:02x} at "
                          f"offset {exc.start} cannot be decoded") from None
    except OSError:
        pass  # missing or unreadable: the study file's reader says so


def _study(args) -> int:
    if args.study == "paper" and args.study_file is not None:
        raise OptionError("--study-file applies to one study, not to `paper`")
    out = args.out or Path("results") / f"study_{args.study}{'_quick' if args.quick else ''}"
    check_output_folder(out)
    if args.study == "paper":
        from tmdyn.studies import paper
        configs = {name: _study_config(name, args)[1] for name in paper.STUDIES}  # all checked before any run
        done = paper.run_paper(configs, out, workers=args.workers, progress=not args.no_progress,
                               scheduler=args.scheduler)
        print(f"paper studies: {', '.join(str(out / n) for n in configs)}; index {done['report']}")
        return 0
    module, config = _study_config(args.study, args)
    done = module.run_study(config, out, workers=args.workers, progress=not args.no_progress,
                            scheduler=args.scheduler)
    print(f"{args.study} study: runs in {out / 'runs'}; table {done['table_md']}; report {done['report']}")
    return 0


def _critical(args) -> int:
    import contextlib
    import json

    from tmdyn.studies import critical
    from tmdyn.studies import metric_derivatives as derivatives
    variant = critical.resolve_model(args.model)
    check_output_folder(args.out if args.out is not None else critical.default_out_dir(variant))
    wrt = None if args.sensitivity is None else derivatives.sensitivity_parameters(
        variant, args.sensitivity, "--sensitivity", searched=derivatives.ECCENTRICITY)
    # with --json, anything the search prints (progress, round log, a failed run) goes to stderr
    quiet = contextlib.redirect_stdout(sys.stderr) if args.json else contextlib.nullcontext()
    with quiet:
        result = critical.critical_eccentricity(
            variant, track=args.track, seed=args.seed, t_end_s=args.t_end, dt_s=args.dt, lower_mm=args.lower,
            upper_mm=args.upper, tol_mm=args.tol, overrides=dict(args.overrides), out_dir=args.out,
            workers=args.workers, scheduler=args.scheduler, parameter_set=args.params,
            output_interval_s=args.output_interval, points_per_round=args.points_per_round,
            scan_points=args.scan_points, max_simulations=args.max_simulations, diverged_as=args.diverged,
            failed_as=args.failed, progress=not args.no_progress)
        out = Path(result.execution["out_dir"])
        json_path = result.save(out / "critical_eccentricity.json")
        figure_path = out / "critical_eccentricity.png"
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig = result.plot()
        _save_figure(fig, figure_path)
        plt.close(fig)
    data = result.to_dict()
    if wrt is not None:
        with quiet:
            data["critical_eccentricity_sensitivity"] = derivatives.critical_sensitivity_of_search(result, wrt)
        json_path = derivatives.write_json(out / "critical_eccentricity.json", data)
    if args.json:
        print(json.dumps(data, indent=1))
    else:
        print(result.summary())
        for row in data.get("critical_eccentricity_sensitivity", {}).get("derivatives", []):
            print(f"  de_c/d{row['parameter']} = {row['dcritical_eccentricity_dp']:.6g} {row['unit']} "
                  f"(elasticity {row['elasticity']:.4g})")
        for note in data.get("critical_eccentricity_sensitivity", {}).get("notes", []):
            print(f"  note: {note}")
        print(f"wrote {json_path}, {figure_path}; runs in {out / 'runs'}")
    return 0


def _sensitivity(args) -> int:
    from .metric_derivatives import command
    return command(args)


def _optimise(args) -> int:
    from .optimise import command
    return command(args)


def _speed_models() -> list[str]:
    """The generated variants with a running speed among their parameters."""
    from tmdyn import generated
    from tmdyn.runtime.linear_stability import SPEED_PARAMETER
    return [v for v in generated.variants()
            if any(e["name"] == SPEED_PARAMETER for e in generated.read_manifest(v)["parameters"])]


def _stability_inputs(args):
    """(model variant, parameters, speeds) of ``tmdyn stability``, every option checked before anything is
    computed or written."""
    import numpy as np

    from tmdyn import generated
    from tmdyn.runtime import Parameters
    from tmdyn.runtime.linear_stability import SPEED_PARAMETER, speed_range
    check_output_file(args.out)
    figure = args.figure if args.figure is not None else args.out.with_suffix(".png")
    if figure.suffix.lower() not in (".png", ".pdf"):
        raise OptionError(f"--figure {str(figure)!r}: allowed a .png or .pdf file name")
    check_output_file(figure, "--figure")
    if figure.resolve() == args.out.resolve():
        raise OptionError(f"--figure {str(figure)!r} is the --out file; give another name")
    allowed = _speed_models()
    if args.model not in generated.variants():
        raise OptionError(f"--model {args.model!r}: no such model; allowed: {', '.join(allowed)}")
    if args.model not in allowed:
        raise OptionError(f"--model {args.model!r} has no parameter {SPEED_PARAMETER!r} (its modes do not depend on "
                          f"a running speed); allowed: {', '.join(allowed)}")
    low, high = args.speeds
    top = speed_range()[1]
    if not (low < high <= top):
        raise OptionError(f"--speeds {low:g} {high:g}: allowed 0 < LOW < HIGH <= {top:g} m/s")
    speeds = np.linspace(low, high, args.points)
    if args.tolerance is not None and not args.critical:
        raise OptionError(f"--tolerance {args.tolerance:g}: applies with --critical only")
    tolerance = (0.01 if args.tolerance is None else args.tolerance) if args.critical else None
    if tolerance is not None and not tolerance < high - low:
        raise OptionError(f"--tolerance {tolerance:g} m/s: allowed 0 < tolerance < HIGH - LOW = {high - low:g} m/s")
    tables = [e["name"] for e in generated.read_manifest(args.model).get("lookup_tables", [])]
    if args.conicity is not None and "contact_geometry" not in tables:
        raise OptionError(f"--conicity {args.conicity:g}: model {args.model!r} reads no contact-geometry table; "
                          f"allowed with a model on profile contact tables (e.g. wheelset_rig)")
    if args.no_spin_creep and args.conicity is None:
        raise OptionError("--no-spin-creep: applies with --conicity only")
    overrides = dict(args.overrides)
    if SPEED_PARAMETER in overrides:
        raise OptionError(f"--set {SPEED_PARAMETER}={overrides[SPEED_PARAMETER]}: the running speed is swept; "
                          f"give --speeds LOW HIGH instead")
    params = Parameters.load(args.params)
    if overrides:
        params = params.replace(**overrides)
    return params, speeds, tolerance, figure


def _conical_lookup(model, conicity: float, spin_creep: bool, wheel_radius: float):
    """Coned wheels on knife-edge rails at the centred profiles' contact points, with their Hertz constant and
    creep factors (runtime.contact_lookup.conical)."""
    from tmdyn.runtime import contact_lookup
    entry = next(e for e in model.lookup_tables if e["name"] == "contact_geometry")
    centre = contact_lookup.default_lookup(entry).values.reshape(entry["samples"], -1)[entry["samples"] // 2]
    channel = entry["channels"].index
    factors = tuple(float(centre[channel(f"{kind}_creep_factor_left")]) for kind in ("longitudinal", "lateral", "spin"))
    if not spin_creep:
        factors = factors[:2] + (0.0,)
    return contact_lookup.conical(entry, conicity, float(centre[channel("contact_lateral_left")]),
                                  float(centre[channel("hertz_constant_left")]), factors,
                                  rolling_radius=wheel_radius)


def _stability(args) -> int:
    from tmdyn.runtime import Model

    from .report import pyplot
    from .stability import StabilityResult
    params, speeds, tolerance, figure = _stability_inputs(args)
    model = Model.load(args.model)
    if args.conicity is not None:
        model.use_lookup(_conical_lookup(model, args.conicity, not args.no_spin_creep, params["wheel_radius"]))
    result = StabilityResult.compute(model, params, speeds, modes_kept=args.modes, critical_tolerance=tolerance)
    path, failure = _save_result(result, args.out)
    if failure:
        raise OptionError(f"{failure}; the result was saved to {str(path)!r} instead")
    fig = result.plot()
    try:
        _save_figure(fig, figure)
    finally:
        pyplot().close(fig)
    print(result.summary())
    print(f"wrote {path}, {figure}")
    return 0


HANDLERS = {"generate": _generate, "simulate": _simulate, "plot": _plot, "study": _study,
            "critical-eccentricity": _critical, "sensitivity": _sensitivity, "optimise": _optimise,
            "contact-geometry": _contact_geometry, "stability": _stability}


def main(argv=None) -> int:
    args = build_parser().parse_args(argv)
    warnings.simplefilter("default")
    try:
        return HANDLERS[args.command](args)
    except TmdynError as exc:
        _report(str(exc))
        return ERROR_EXIT_STATUS
    except OSError as exc:
        if exc.filename is None:
            raise  # not about a file: a bug, keep its traceback
        _report(f"{exc.filename}: {exc.strerror or exc}")
        return ERROR_EXIT_STATUS


if __name__ == "__main__":
    sys.exit(main())
