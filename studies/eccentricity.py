"""Study of Section 3.3 of the paper: initial rotor eccentricity e0 for the rigid (RM) and flexible (FM) motor.

``rotor_initial_eccentricity`` takes each value of ``e0_mm`` (default 0, 0.2,
..., 1.0 mm) with both locomotive models on the study file's track (default
case 2). ``zero_e0_mm`` (default 0: the nominal value) can replace e0 = 0 by a
small value, which the report states; :mod:`tmdyn.runtime.statics` finds the steady
state at every e0 up to the static pull-in (1.36 mm RM, 0.90 mm FM with the
default parameters), e0 = 0 included. Metrics: those of :mod:`tmdyn.studies.track` plus the loaded zone of each
bearing (:func:`loaded_zone_width`). A run that diverges (e.g. the FM shaft
balance failing at a large eccentricity) keeps its partial samples and is
listed as diverged in the table, the figures (hollow marker) and the report. A
run that fails before its first step (e.g. no static equilibrium: the FM at
1 mm, beyond its static pull-in) has no samples: NaN metrics, status 'failed' in the table, listed in the
report (and, not being cached, retried on the next call); the study goes on.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from tmdyn.runtime import Parameters
from tmdyn.runtime.errors import TmdynError
from tmdyn.runtime.files import write_text_atomic

from . import elasticity as E
from . import track as T
from .report import pyplot
from .runner import RunSpec, run_all

STUDY_FILE = Path(__file__).parent / "study_files" / "eccentricity.toml"
MODELS = E.MODELS
LOADED_FRACTION = 0.01  # a roller is loaded where its contact force exceeds 1 % of the bearing's peak
FIGURES = ("rms_vs_e0", "loaded_zone", "shaft_deformation", "rotor_orbits", "roller_contact_polar")


# --- loaded zone ------------------------------------------------------------------------
def loaded_zone_width(force, azimuth, fraction: float = LOADED_FRACTION, bins: int = 360) -> float:
    """Angular width [rad] of the loaded zone of a bearing, pooled over all samples.

    force (time, roller) [N], azimuth (time, roller) [rad] (any winding). The
    circle is cut into ``bins`` equal sectors; a sector is loaded if any sample of
    any roller in it has a contact force above ``fraction`` × the largest force of
    all samples. The width is the number of loaded sectors × 2π/bins (so several
    separate loaded arcs add up; resolution 2π/bins). 0 if no force is positive.
    """
    f = np.asarray(force, dtype=float).ravel()
    a = np.mod(np.asarray(azimuth, dtype=float).ravel(), 2 * np.pi)
    ok = np.isfinite(f) & np.isfinite(a)
    f, a = f[ok], a[ok]
    if f.size == 0 or not np.max(f) > 0:
        return 0.0
    loaded = a[f > fraction * np.max(f)]
    sectors = np.unique(np.minimum((loaded / (2 * np.pi) * bins).astype(int), bins - 1))
    return float(sectors.size * 2 * np.pi / bins)


def loaded_zone_instant(force, fraction: float = LOADED_FRACTION) -> float:
    """Mean over samples of (number of rollers above ``fraction`` × the overall peak) × 2π/Z [rad]."""
    f = np.asarray(force, dtype=float)
    if f.size == 0 or not np.nanmax(f) > 0:
        return 0.0
    return float(np.mean(np.sum(f > fraction * np.nanmax(f), axis=1)) * 2 * np.pi / f.shape[1])


def _zone(bearing, pooled=True):
    def compute(ds):
        force = E.motor_values(ds, f"roller_contact_force_{bearing}")
        if pooled:
            return loaded_zone_width(force, E.motor_values(ds, f"roller_azimuth_{bearing}"))
        return loaded_zone_instant(force)
    return compute


ZONE_METRICS = (
    E.Metric("db_loaded_zone_rad", "DB loaded zone (pooled over time)", "rad", _zone("db")),
    E.Metric("ndb_loaded_zone_rad", "NDB loaded zone (pooled over time)", "rad", _zone("ndb")),
    E.Metric("db_loaded_zone_instant_rad", "DB loaded zone (instantaneous, mean)", "rad", _zone("db", False)),
    E.Metric("ndb_loaded_zone_instant_rad", "NDB loaded zone (instantaneous, mean)", "rad", _zone("ndb", False)),
)
METRICS = T.METRICS + ZONE_METRICS
PLOTTED = ("db_contact_force_rms_N", "ndb_contact_force_rms_N", "mesh_force_rms_N", "wheel_rail_force_rms_N",
           "centrifugal_force_rms_N", "ump_rms_N", "eccentricity_rms_m", "rotor_acceleration_rms_m_s2")
FORCE_KEYS = ("db_contact_force_rms_N", "ndb_contact_force_rms_N", "centrifugal_force_rms_N", "ump_rms_N",
              "mesh_force_rms_N")


# --- configuration ----------------------------------------------------------------------
@dataclass
class EccentricityConfig:
    t_end_s: float = 1.0
    dt_s: float | None = None
    discard_s: float = 0.2
    seed: int = 1
    track: str = "measured"
    e0_mm: list = field(default_factory=lambda: [0.0, 0.2, 0.4, 0.6, 0.8, 1.0])
    zero_e0_mm: float = 0.0
    models: list = field(default_factory=lambda: ["RM", "FM"])
    output_interval_s: float | None = 2e-4
    parameter_set: str = "hx_locomotive"
    overrides: dict = field(default_factory=dict)


def load_config(study_file=None, quick: bool = False) -> EccentricityConfig:
    return T.load_toml_config(EccentricityConfig, study_file if study_file is not None else STUDY_FILE, quick)


def run_e0_mm(config, e0_mm: float) -> float:
    """The e0 [mm] actually simulated for a nominal ``e0_mm`` (0 -> ``zero_e0_mm``)."""
    return config.zero_e0_mm if e0_mm == 0 else float(e0_mm)


def plan_runs(config: EccentricityConfig) -> list[T.Run]:
    """One run per (e0, model), named ``<model>_e<e0 in µm>um``; value = the nominal e0 [mm]."""
    runs = []
    for e0 in config.e0_mm:
        for label in config.models:
            overrides = {**config.overrides, "rotor_initial_eccentricity": f"{run_e0_mm(config, e0)!r} mm"}
            spec = RunSpec(name=f"{label}_e{round(e0 * 1000):04d}um", model=MODELS[label], t_end_s=config.t_end_s,
                           dt_s=config.dt_s, track=config.track, seed=config.seed, overrides=overrides,
                           output_interval_s=config.output_interval_s, parameter_set=config.parameter_set)
            runs.append(T.Run(value=float(e0), model=label, spec=spec))
    return runs


# --- findings ---------------------------------------------------------------------------
def eccentricity_findings(runs) -> list[dict]:
    labels = {m.key: m.label for m in METRICS}
    deg = 180 / math.pi
    out = []
    for model in MODELS:
        for key in ("db_loaded_zone_rad", "ndb_loaded_zone_rad"):
            e0, v = T.series(runs, model, key)
            if len(e0) < 2:
                continue
            widen = bool(v[-1] > v[0]) if np.isfinite(v[[0, -1]]).all() else None
            out.append({"finding": f"{model}: {labels[key]} widens from e0 = {e0[0]:g} to {e0[-1]:g} mm",
                        "paper": "the loaded zone widens with the eccentricity",
                        "ours": ", ".join(f"{e:g} mm: {x * deg:.0f}°" for e, x in zip(e0, v)),
                        "agrees": widen, "monotonic": T.increasing(v)})
    e_rm, _ = T.series(runs, "RM", "db_contact_force_rms_N")
    e_fm, _ = T.series(runs, "FM", "db_contact_force_rms_N")
    common = [e for e in e_fm if e in e_rm and e > 0.4 + 1e-9]
    for key in FORCE_KEYS:
        if not common:
            break
        ratios = []
        for e in common:
            rm = next(r for r in runs if r.model == "RM" and r.value == e).metrics[key]
            fm = next(r for r in runs if r.model == "FM" and r.value == e).metrics[key]
            ratios.append(fm / rm if rm else math.nan)
        ratios = np.array(ratios)
        ok = np.isfinite(ratios)
        out.append({"finding": f"FM/RM of {labels[key]} for e0 > 0.4 mm",
                    "paper": "FM has the larger RMS of the forces beyond 0.4 mm",
                    "ours": ", ".join(f"{e:g} mm: {x:.3f}" for e, x in zip(common, ratios)),
                    "agrees": bool(np.all(ratios[ok] > 1)) if ok.any() else None, "monotonic": None})
    e0, rot = T.series(runs, "FM", "rotor_shaft_deflection_rms_m")
    _, pin = T.series(runs, "FM", "pinion_shaft_deflection_rms_m")
    if e0:
        ratio = pin / rot
        expect = np.array([e < 0.4 - 1e-9 for e in e0])  # pinion > rotor below 0.4 mm, the reverse above
        judged = np.array([abs(e - 0.4) > 1e-9 for e in e0]) & np.isfinite(ratio)
        agrees = bool(np.all((ratio[judged] > 1) == expect[judged])) if judged.any() else None
        out.append({"finding": "FM shaft deformation, pinion/rotor (RMS): > 1 below 0.4 mm, < 1 above",
                    "paper": "larger at the pinion for small e0, larger at the rotor above about 0.4 mm",
                    "ours": ", ".join(f"{e:g} mm: {x:.3f}" for e, x in zip(e0, ratio)),
                    "agrees": agrees, "monotonic": None})
    return out


# --- figures ----------------------------------------------------------------------------
def fig_loaded_zone(runs):
    plt = pyplot()
    fig, axes = plt.subplots(1, 2, figsize=(9, 3.6), squeeze=False)
    for ax, bearing in zip(axes[0], ("db", "ndb")):
        for model in MODELS:
            for key, style in ((f"{bearing}_loaded_zone_rad", "-o"), (f"{bearing}_loaded_zone_instant_rad", "--s")):
                e0, v = T.series(runs, model, key)
                if e0:
                    ax.plot(e0, v * 180 / math.pi, style, color=E.COLOURS[model], ms=4, lw=1,
                            label=f"{model}, {'pooled' if 'instant' not in key else 'instantaneous'}")
        ax.set_xlabel("initial eccentricity e0 [mm]")
        ax.set_ylabel("loaded zone [°]")
        ax.set_title(f"{bearing.upper()}: contact force > {LOADED_FRACTION:.0%} of peak", fontsize=9)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    fig.tight_layout()
    return fig


def fig_shaft_deformation(runs):
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(6, 4))
    for key, style, what in (("rotor_shaft_deflection_rms_m", "-o", "at the rotor core"),
                             ("pinion_shaft_deflection_rms_m", "--s", "at the pinion")):
        e0, v = T.series(runs, "FM", key)
        if e0:
            ax.plot(e0, v * 1e6, style, color=E.COLOURS["FM"], ms=4, label=f"FM, {what}")
    if not ax.lines:
        ax.text(0.5, 0.5, "no FM run in this study", ha="center", va="center", transform=ax.transAxes)
    ax.set_xlabel("initial eccentricity e0 [mm]")
    ax.set_ylabel("shaft deformation, RMS [µm]")
    ax.set_title(f"Shaft deformation of motor {E.MOTOR} (FM)", fontsize=10)
    ax.grid(alpha=0.3)
    if ax.lines:
        ax.legend(fontsize=8)
    fig.tight_layout()
    return fig


def fig_roller_contact_polar(runs):
    """DB roller contact force [kN] against roller position for the smallest and largest e0."""
    plt = pyplot()
    values = sorted({r.value for r in runs})
    picks = [values[0], values[-1]] if len(values) > 1 else values
    fig, axes = plt.subplots(1, len(picks), figsize=(5 * len(picks), 5), subplot_kw={"projection": "polar"},
                             squeeze=False)
    for ax, e0 in zip(axes[0], picks):
        for r in runs:
            if r.value != e0 or r.dataset is None or "time" not in r.dataset.coords:
                continue
            az = np.mod(E.motor_values(r.dataset, "roller_azimuth_db"), 2 * np.pi).ravel()
            ax.scatter(az, E.motor_values(r.dataset, "roller_contact_force_db").ravel() / 1e3, s=2, alpha=0.5,
                       color=E.COLOURS[r.model], label=r.model)
        ax.set_theta_zero_location("E")
        ax.set_title(f"DB, e0 = {e0:g} mm\nradius: contact force [kN]; angle: roller position", fontsize=9)
        ax.legend(fontsize=7, markerscale=4, loc="lower right")
    fig.tight_layout()
    return fig


CAPTIONS = {
    "rms_vs_e0": "RMS values of motor 1 against the initial eccentricity, RM blue, FM red (paper Fig. 13).",
    "loaded_zone": f"Loaded zone of DB and NDB (contact force above {LOADED_FRACTION:.0%} of the peak) against e0 "
                   "(paper Fig. 14).",
    "shaft_deformation": "FM shaft deformation at the rotor core and at the pinion against e0 (paper Fig. 15).",
    "rotor_orbits": "Rotor orbit of motor 1 per e0, RM blue, FM red.",
    "roller_contact_polar": "DB roller contact force against the roller's angular position, smallest and largest e0.",
}


def run_study(config: EccentricityConfig, out_dir, workers=None, progress: bool = True, scheduler=None) -> dict:
    """Run (or reuse) every (e0, model), write table, figures and report; scheduler: see :func:`run_all`."""
    Parameters.load(config.parameter_set).replace(**config.overrides)  # fail fast on a bad --set
    out_dir = Path(out_dir)
    runs = plan_runs(config)
    results = run_all([r.spec for r in runs], out_dir, workers=workers, progress=progress, scheduler=scheduler)
    T.collect(runs, results, config.discard_s, METRICS)
    failed = [r for r in runs if r.status == "failed"]
    if len(failed) == len(runs):
        raise TmdynError("eccentricity study: every run failed: " +
                         "; ".join(f"{r.spec.name}: {r.error}" for r in failed))
    csv_path, md_path = T.write_sweep_table(runs, "e0", "mm", METRICS, out_dir / "eccentricity_table.csv",
                                            out_dir / "eccentricity_table.md", value_text=lambda v: f"{v:g} mm")
    figs = out_dir / "figures"
    figures = {
        "rms_vs_e0": T.save_figure(T.fig_rms_against(runs, PLOTTED, METRICS, "initial eccentricity e0 [mm]",
                                                     title=f"Motor {E.MOTOR}: RMS against e0"),
                                   figs, "eccentricity_rms_vs_e0"),
        "loaded_zone": T.save_figure(fig_loaded_zone(runs), figs, "eccentricity_loaded_zone"),
        "shaft_deformation": T.save_figure(fig_shaft_deformation(runs), figs, "eccentricity_shaft_deformation"),
        "rotor_orbits": T.save_figure(T.fig_orbits(runs, lambda v: f"e0 = {v:g} mm"), figs,
                                      "eccentricity_rotor_orbits"),
        "roller_contact_polar": T.save_figure(fig_roller_contact_polar(runs), figs,
                                              "eccentricity_roller_contact_polar"),
    }
    findings = eccentricity_findings(runs)
    report_path = out_dir / "eccentricity_report.md"
    diverged = [r for r in runs if r.status == "diverged"]
    lines = ["# Eccentricity study: initial rotor eccentricity e0, rigid (RM) and flexible (FM) motor", "",
             "Paper: Liu et al., CJME 35 (2022) 90, Section 3.3 (Figs. 13-15).", ""]
    lines += T.settings_lines(config, [r.dataset.attrs for r in results],
                              f"- track `{config.track}`; e0 = {', '.join(f'{e:g}' for e in config.e0_mm)} mm"
                              + (f" (**e0 = 0 simulated as {config.zero_e0_mm:g} mm**, the study file's "
                                 f"zero_e0_mm)" if 0 in config.e0_mm and config.zero_e0_mm != 0 else "")
                              + f"; loaded zone: contact force > {LOADED_FRACTION:.0%} of the bearing's peak, "
                                f"1° sectors, pooled over the samples (and the instantaneous mean)")
    lines.append(f"- **diverged runs: {len(diverged)}**" + ("" if diverged else " (none)"))
    for r in diverged:
        lines.append(f"  - `{r.spec.name}` (e0 = {r.value:g} mm, {r.model}): {r.error}; statistics over the samples "
                     f"before that")
    lines.append(f"- **failed runs (no samples, e.g. no static equilibrium; retried on the next call): "
                 f"{len(failed)}**" + ("" if failed else " (none)"))
    for r in failed:
        lines.append(f"  - `{r.spec.name}` (e0 = {r.value:g} mm, {r.model}): {r.error}")
    agree = sum(f["agrees"] is True for f in findings)
    judged = sum(f["agrees"] is not None for f in findings)
    lines += ["", "## Our results beside the paper's findings", "",
              f"The trend agrees with the paper in {agree} of {judged} findings.", "", T.findings_markdown(findings),
              "", "## Metrics", "", md_path.read_text(), "Full precision in `eccentricity_table.csv`.", "",
              "## Figures", ""]
    lines += T.figure_markdown(figures, CAPTIONS, report_path)
    write_text_atomic(report_path, "\n".join(lines) + "\n")
    return {"runs": runs, "findings": findings, "table_csv": csv_path, "table_md": md_path, "figures": figures,
            "report": report_path}
