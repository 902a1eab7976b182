"""The linear stability of steady running over the running speed as a result: the modes of
:func:`tmdyn.runtime.linear_stability.stability_sweep` in an xarray Dataset, saved as netCDF, with the figure a
railway engineer reads (damping ratio and frequency of the least-damped modes against speed, the critical speed
marked) and a short table (docs/model/stability.md).

Dataset: dims (speed, mode); ``speed`` [m/s] (SI; the figure's axis is in km/h), ``mode`` numbered from 1, least
damped first. Variables: ``eigenvalue_real``, ``eigenvalue_imag`` [1/s], ``frequency_hz``, ``damping_ratio``,
``dominant_state`` (the state with the largest share of the mode) and ``dominant_share`` over (speed, mode), NaN
and "" where the mode is aperiodic or absent; ``mode_state`` (mode): the dominant state where the mode is least
damped; ``least_damping_ratio``, ``least_frequency_hz``, ``least_dominant_state`` (speed): the least-damped
oscillating mode of all; ``parameter_value``, ``parameter_unit`` (parameter). Attributes: the critical speed
``critical_speed`` [m/s] (NaN if the range holds none), its ``critical_status``, ``critical_method``,
``critical_tolerance`` [m/s], ``critical_bracket_low``/``_high`` [m/s], ``critical_mode_state``,
``critical_frequency_hz``; provenance: ``variant``, ``backend``, ``parameter_set``, ``symbolic_source_digest``,
``casadi_version``, ``lookup_<table>`` (the contact table's source) and ``software`` = "tmdyn".
"""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import xarray as xr

from tmdyn.runtime import linear_stability
from tmdyn.runtime.files import atomic_path
from tmdyn.runtime.result import NETCDF_ENGINE, Result, ResultFileError, compressed

from .report import pyplot

KIND = "linear_stability"
KMH_PER_MS = 3.6
TABLE_ROWS = 12  # at most this many speeds in the summary's table (evenly chosen, the last one always)


class StabilityResult:
    """The modes over the running speed and the critical speed: ``.dataset``, ``.save()``, ``.load()``,
    ``.plot()``, ``.summary()`` (module docstring)."""

    def __init__(self, dataset: xr.Dataset):
        self.dataset = dataset

    def __repr__(self):
        a = self.dataset.attrs
        return (f"StabilityResult({a.get('variant')}, {self.dataset.sizes.get('speed', 0)} speeds, "
                f"{self.dataset.sizes.get('mode', 0)} modes, critical speed {a.get('critical_speed')} m/s)")

    def __getitem__(self, name: str) -> xr.DataArray:
        return self.dataset[name]

    @property
    def critical_speed(self) -> float:
        """V_c [m/s]; NaN if none in the range (``critical_status`` says why)."""
        return float(self.dataset.attrs["critical_speed"])

    # --- construction ------------------------------------------------------------------------
    @classmethod
    def from_sweep(cls, sweep: linear_stability.StabilitySweep) -> "StabilityResult":
        return cls(_dataset(sweep))

    @classmethod
    def compute(cls, model, params, speeds, modes_kept: int = 6, critical_tolerance: float | None = None
                ) -> "StabilityResult":
        """:func:`tmdyn.runtime.linear_stability.stability_sweep` as a result."""
        return cls.from_sweep(linear_stability.stability_sweep(model, params, speeds, modes_kept,
                                                               critical_tolerance))

    # --- persistence ---------------------------------------------------------------------------
    def save(self, path) -> Path:
        """Write netCDF atomically (a complete file or none)."""
        with atomic_path(path) as tmp:
            compressed(self.dataset).to_netcdf(tmp, engine=NETCDF_ENGINE)
        return Path(path)

    @classmethod
    def load(cls, path) -> "StabilityResult":
        """The result saved at ``path``; ResultFileError if it is not a tmdyn stability result."""
        dataset = Result.load(path).dataset
        if dataset.attrs.get("kind") != KIND:
            raise ResultFileError(f"result file {str(path)!r} is not a stability result (kind "
                                  f"{dataset.attrs.get('kind', 'simulation')!r}, expected {KIND!r})")
        for name in ("damping_ratio", "frequency_hz", "dominant_state"):
            if name not in dataset:
                raise ResultFileError(f"result file {str(path)!r} lacks {name!r}; it is damaged or not a tmdyn "
                                      f"stability result")
        return cls(dataset)

    # --- views ---------------------------------------------------------------------------------
    def critical_text(self) -> str:
        """One line: the critical speed, or why there is none in the range."""
        a = self.dataset.attrs
        speeds = self.dataset["speed"].values
        span = f"{speeds[0]:g} ... {speeds[-1]:g} m/s ({speeds[0] * KMH_PER_MS:.4g} ... " \
               f"{speeds[-1] * KMH_PER_MS:.4g} km/h)"
        status = a["critical_status"]
        if status == "crossing":
            how = (f"bisection to {a['critical_tolerance']:g} m/s" if a["critical_method"] == "bisection" else
                   f"interpolated between the sweep's points {a['critical_bracket_low']:g} and "
                   f"{a['critical_bracket_high']:g} m/s; --critical refines it")
            return (f"critical speed {a['critical_speed']:.4f} m/s ({a['critical_speed'] * KMH_PER_MS:.2f} km/h): "
                    f"{a['critical_mode_state']} at {a['critical_frequency_hz']:.3g} Hz loses its damping ({how})")
        if status == "stable":
            k = int(np.nanargmin(self.dataset["least_damping_ratio"].values))
            return (f"no critical speed in {span}: every oscillating mode is damped (least damping ratio "
                    f"{self.dataset['least_damping_ratio'].values[k]:.4g} at {speeds[k]:g} m/s)")
        return (f"no critical speed in {span}: already unstable at {speeds[0]:g} m/s "
                f"({a['critical_mode_state']}, damping ratio {self.dataset['least_damping_ratio'].values[0]:.4g}); "
                f"the critical speed is below the range")

    def summary(self) -> str:
        """A short table of the least-damped oscillating mode at each speed (at most TABLE_ROWS), the modes kept
        and the critical speed."""
        ds = self.dataset
        a = ds.attrs
        speeds = ds["speed"].values
        lookups = "; ".join(str(a[k]) for k in sorted(a) if k.startswith("lookup_"))
        lines = [f"{a['variant']} ({a['parameter_set']}{'; ' + lookups if lookups else ''}): {speeds.size} speeds, "
                 f"{ds.sizes['mode']} modes kept",
                 "  speed [m/s]   [km/h]   f [Hz]   damping ratio   least-damped mode"]
        rows = sorted(set(np.linspace(0, speeds.size - 1, min(TABLE_ROWS, speeds.size)).round().astype(int)))
        for k in rows:
            lines.append(f"  {speeds[k]:10.3f} {speeds[k] * KMH_PER_MS:9.2f} {ds['least_frequency_hz'].values[k]:8.3f}"
                         f"   {ds['least_damping_ratio'].values[k]:+13.5f}   {ds['least_dominant_state'].values[k]}")
        for j, mode in enumerate(ds["mode"].values):
            zeta = ds["damping_ratio"].values[:, j]
            if np.all(np.isnan(zeta)):
                continue
            k = int(np.nanargmin(zeta))
            lines.append(f"  mode {mode}: {ds['mode_state'].values[j]}, least damping ratio {zeta[k]:+.5f} at "
                         f"{speeds[k]:g} m/s, {ds['frequency_hz'].values[k, j]:.3f} Hz there")
        lines.append("  " + self.critical_text())
        if ds.attrs.get("stopped"):
            lines.append("  " + ds.attrs["stopped"])
        return "\n".join(lines)

    def plot(self):
        """Figure: the damping ratio of the modes kept against the running speed [km/h] (zero line, the unstable
        side shaded, the critical speed marked) above their frequencies [Hz, log scale: the hunting mode's few Hz
        beside the contacts' hundreds]."""
        plt = pyplot()
        ds = self.dataset
        a = ds.attrs
        kmh = ds["speed"].values * KMH_PER_MS
        zeta = ds["damping_ratio"].values
        fig, (top, bottom) = plt.subplots(2, 1, figsize=(9, 7.5), sharex=True)
        colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
        for j, mode in enumerate(ds["mode"].values):
            colour = colours[j % len(colours)]
            label = f"mode {mode}: {ds['mode_state'].values[j]}"
            top.plot(kmh, zeta[:, j], ".-", color=colour, lw=1.2, ms=4, label=label)
            bottom.plot(kmh, ds["frequency_hz"].values[:, j], ".-", color=colour, lw=1.2, ms=4, label=label)
        v_c = float(a["critical_speed"])
        if math.isfinite(v_c):
            for ax in (top, bottom):
                ax.axvline(v_c * KMH_PER_MS, color="#d62728", ls="--", lw=1.1)
            top.plot([v_c * KMH_PER_MS], [0.0], "o", color="#d62728", ms=7, zorder=5,
                     label=f"critical speed {v_c * KMH_PER_MS:.1f} km/h ({v_c:.2f} m/s)")
            bottom.plot([v_c * KMH_PER_MS], [a["critical_frequency_hz"]], "o", color="#d62728", ms=7, zorder=5)
        low, high = _damping_limits(zeta)
        top.set_ylim(low, high)
        top.axhspan(low, 0.0, color="#d62728", alpha=0.07, lw=0)
        top.axhline(0.0, color="k", lw=0.9)
        top.set_ylabel("damping ratio ζ [1]  (< 0: unstable)")
        headline = (f"critical speed {v_c * KMH_PER_MS:.1f} km/h ({v_c:.2f} m/s)" if math.isfinite(v_c) else
                    self.critical_text().split(":")[0])
        top.set_title(f"{a['variant']}: linear stability of steady running; {headline}", fontsize=9)
        top.grid(alpha=0.3)
        top.legend(fontsize=7, loc="best")
        speed_axis = top.secondary_xaxis("top", functions=(lambda x: x / KMH_PER_MS, lambda v: v * KMH_PER_MS))
        speed_axis.set_xlabel("running speed V [m/s]")
        if np.any(ds["frequency_hz"].values > 0):
            bottom.set_yscale("log")
        bottom.set_ylabel("frequency [Hz]")
        bottom.set_xlabel("running speed V [km/h]")
        bottom.grid(alpha=0.3, which="both")
        fig.tight_layout()
        return fig


def _damping_limits(zeta: np.ndarray) -> tuple[float, float]:
    """The damping-ratio axis: from below the least value to above the modes that come within 0.3 of losing
    their damping (the well-damped ones run off the top), 0 always inside."""
    finite = zeta[np.isfinite(zeta)]
    if finite.size == 0:
        return -0.05, 0.05
    near = [z[np.isfinite(z)] for z in zeta.T if np.any(np.isfinite(z)) and np.nanmin(z) <= 0.3]
    top = max((float(z.max()) for z in near), default=float(finite.max()))
    low = min(-0.02, float(finite.min()))
    high = min(1.05, max(0.05, top))
    pad = 0.08 * (high - low)
    return low - pad, high + pad


def _dataset(sweep: linear_stability.StabilitySweep) -> xr.Dataset:
    speeds = sweep.speeds
    modes = np.arange(sweep.eigenvalues.shape[1]) + 1
    dims = ("speed", "mode")
    zeta = sweep.damping_ratio
    mode_state = np.array(["" if np.all(np.isnan(zeta[:, j])) else
                           sweep.dominant_state[int(np.nanargmin(zeta[:, j])), j] for j in range(modes.size)],
                          dtype=object)
    variables = {
        "eigenvalue_real": (dims, sweep.eigenvalues.real, {"units": "1/s", "long_name": "Real part sigma of the "
                                                           "eigenvalue (> 0: the mode grows)"}),
        "eigenvalue_imag": (dims, sweep.eigenvalues.imag, {"units": "1/s", "long_name": "Imaginary part omega of "
                                                           "the eigenvalue"}),
        "frequency_hz": (dims, sweep.frequency_hz, {"units": "Hz", "long_name": "Frequency omega / 2 pi"}),
        "damping_ratio": (dims, zeta, {"units": "1", "long_name": "Damping ratio -sigma / |lambda| (< 0: "
                                                                  "unstable)"}),
        "dominant_state": (dims, sweep.dominant_state.astype(object), {"long_name": "State with the largest share "
                                                                                    "of the mode"}),
        "dominant_share": (dims, sweep.dominant_share, {"units": "1", "long_name": "Share of the dominant state"}),
        "mode_state": ("mode", mode_state, {"long_name": "Dominant state where the mode is least damped"}),
        "least_damping_ratio": ("speed", sweep.least_damping_ratio,
                                {"units": "1", "long_name": "Damping ratio of the least-damped oscillating mode"}),
        "least_frequency_hz": ("speed", sweep.least_frequency_hz,
                               {"units": "Hz", "long_name": "Frequency of the least-damped oscillating mode"}),
        "least_dominant_state": ("speed", sweep.least_dominant_state.astype(object),
                                 {"long_name": "Dominant state of the least-damped oscillating mode"}),
        "parameter_value": ("parameter", np.array([v for _, v, _ in sweep.parameters], dtype=float),
                            {"long_name": "Parameter values in SI units (running_speed: the set's; the sweep's "
                                          "speeds are the coordinate speed)"}),
        "parameter_unit": ("parameter", np.array([u for _, _, u in sweep.parameters], dtype=object),
                           {"long_name": "SI unit of each parameter"}),
    }
    coords = {"speed": ("speed", speeds, {"units": "m/s", "long_name": "Running speed V"}),
              "mode": ("mode", modes, {"long_name": "Mode, least damped over the sweep first"}),
              "parameter": [n for n, _, _ in sweep.parameters]}
    critical = sweep.critical
    mode = critical.mode
    attrs = {"kind": KIND, "variant": sweep.variant, "backend": sweep.backend, "parameter_set": sweep.parameter_set,
             "symbolic_source_digest": sweep.model_digest, "casadi_version": sweep.casadi_version,
             "software": "tmdyn", "speed_parameter": linear_stability.SPEED_PARAMETER,
             "critical_speed": float(critical.speed), "critical_status": critical.status,
             "critical_method": sweep.critical_method,
             "critical_tolerance": float(sweep.critical_tolerance),
             "critical_bracket_low": float(critical.bracket[0]), "critical_bracket_high": float(critical.bracket[1]),
             "critical_mode_state": "" if mode is None else mode.dominant_state,
             "critical_frequency_hz": math.nan if mode is None else float(mode.frequency_hz),
             "critical_evaluations": int(critical.evaluations), "stopped": sweep.stopped}
    attrs.update({f"lookup_{name}": source for name, source in sweep.lookups})
    return xr.Dataset(variables, coords=coords, attrs=attrs)
