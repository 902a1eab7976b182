"""The contact-geometry table a spatial model reads (manifest ``lookup_tables``, symbolic/wheel_rail_spatial.py),
made from a :class:`~tmdyn.runtime.contact_geometry.ContactTable` or from a conical wheel on knife-edge rails
(docs/model/wheel-rail.md#spatial-contact).

Per wheel s and per zone of its profile (the tread, and the flange, whose channels are prefixed ``flange_``) the
channels are the zone's gap g over the treads' in the base configuration (0 for the tread, negative where the flange
overlaps the rail), Delta r_s = r_s - r0 (r0 the profile's nominal rolling radius; the model adds its own wheel
radius R_w), gamma_s, the contact point's lateral position y_c,s (track frame), Hertz's G_s and the creep factors
c11 = f11 / N^(2/3), c22 = f22 / N^(2/3), c23 = f23 / N from Kalker's coefficients on Hertz's ellipse at the table's
reference load N_ref (a, b grow as N^(1/3), so f11, f22 ~ N^(2/3), f23 ~ N); per wheelset the base configuration's
phi_0 and z_0 (both wheels on their treads; docs/model/contact-geometry.md#two-point-contact). Kalker's coefficients
are those of Poisson's ratio 0.25 (runtime.creep), the shear modulus G = E / (2 (1 + nu)) that of the table's
material.
"""
from __future__ import annotations

import math
from functools import lru_cache
from typing import NamedTuple

import numpy as np

from .contact_geometry import ZONE_GAP_OFF_RAIL, ZONES, ContactTable, contact_table
from .creep import creep_coefficients
from .errors import OptionError
from .profiles import named_profile

KALKER_POISSON_RATIO = 0.25  # the ratio runtime.creep holds Kalker's coefficients for
DEFAULT_PROFILES = ("S1002", "60E1")
SIDE_NAMES = ("left", "right")
ZONE_PREFIX = {"tread": "", "flange": "flange_"}  # the channels of the flange zone are named flange_<channel>


class ContactLookup(NamedTuple):
    """The values of one lookup table (manifest entry ``name``), flat in the model's layout (point by point,
    channels interleaved), and where they come from."""

    name: str
    values: np.ndarray
    source: str


def grid(entry: dict) -> np.ndarray:
    """The lateral displacements [m] of the table's points."""
    return entry["start"] + entry["spacing"] * np.arange(entry["samples"])


def _check_entry(entry: dict) -> None:
    if entry.get("name") != "contact_geometry":
        raise OptionError(f"lookup table {entry.get('name')!r}: only 'contact_geometry' tables are made here")


def _pack(entry: dict, columns: dict) -> np.ndarray:
    missing = [c for c in entry["channels"] if c not in columns]
    if missing:
        raise OptionError(f"contact lookup: no values for channels {missing}")
    values = np.column_stack([np.asarray(columns[c], float) for c in entry["channels"]])
    if not np.all(np.isfinite(values)):
        bad = [c for c in entry["channels"] if not np.all(np.isfinite(columns[c]))]
        raise OptionError(f"contact lookup: channels {bad} have non-finite values")
    return values.ravel()


def _fill_gaps(y: np.ndarray, v: np.ndarray, what: str) -> np.ndarray:
    """NaN entries (conformal contact, no Hertz ellipse) interpolated from their finite neighbours."""
    ok = np.isfinite(v)
    if not ok.any():
        raise OptionError(f"contact table: {what} is nowhere finite")
    return v if ok.all() else np.interp(y, y[ok], v[ok])


def from_contact_table(entry: dict, table: ContactTable) -> ContactLookup:
    """The model's table from a profile-derived contact table, linearly resampled onto the model's grid, which
    the contact table must cover."""
    _check_entry(entry)
    ds = table.dataset
    ys = ds["lateral_displacement"].values
    yk = grid(entry)
    if ys[0] > yk[0] + 1e-12 or ys[-1] < yk[-1] - 1e-12:
        raise OptionError(f"contact table covers y = {ys[0] * 1e3:g} ... {ys[-1] * 1e3:g} mm; the model reads "
                          f"{yk[0] * 1e3:g} ... {yk[-1] * 1e3:g} mm (make it with y_max >= {yk[-1]:g} m)")
    r0 = float(ds.attrs["rolling_radius_m"])
    youngs, nu = float(ds.attrs["youngs_modulus_Pa"]), float(ds.attrs["poisson_ratio"])
    shear = youngs / (2 * (1 + nu))
    load = float(ds.attrs["reference_load_N"])
    columns = {}
    for k, side in enumerate(SIDE_NAMES):
        for z, zone in enumerate(ZONES):
            def column(name, k=k, z=z, zone=zone):
                return _fill_gaps(ys, ds[f"zone_{name}"].values[:, k, z], f"{name} ({SIDE_NAMES[k]} {zone})")
            a, b = column("contact_semi_axis_longitudinal"), column("contact_semi_axis_lateral")
            f = creep_coefficients(a, b, shear, KALKER_POISSON_RATIO, require_c33=False)
            per_point = {"contact_gap": ds["zone_gap"].values[:, k, z],
                         "rolling_radius_increase": column("rolling_radius") - r0,
                         "contact_angle": column("contact_angle"),
                         "contact_lateral": column("track_contact_lateral"),
                         "hertz_constant": column("hertz_constant"),
                         "longitudinal_creep_factor": f.f11 / load ** (2 / 3),
                         "lateral_creep_factor": f.f22 / load ** (2 / 3), "spin_creep_factor": f.f23 / load}
            columns.update({f"{ZONE_PREFIX[zone]}{name}_{side}": np.interp(yk, ys, v)
                            for name, v in per_point.items()})
    columns["wheelset_roll"] = np.interp(yk, ys, ds["zone_base_roll"].values)
    columns["wheelset_height"] = np.interp(yk, ys, ds["zone_base_height"].values)
    source = (f"{ds.attrs['wheel_profile']} on {ds.attrs['rail_profile']}, gauge {ds.attrs['gauge_m']:g} m, "
              f"inclination {ds.attrs['rail_inclination']:g}, r0 {r0:g} m (runtime.contact_geometry)")
    return ContactLookup(entry["name"], _pack(entry, columns), source)


def conical(entry: dict, conicity: float, half_contact_distance: float, hertz_constant: float,
            creep_factors: tuple[float, float, float], rolling_radius: float) -> ContactLookup:
    """Coned wheels (tan of the cone angle ``conicity``) on knife-edge rails at +-``half_contact_distance``:
    Delta r = +-lambda y, gamma = atan(lambda) on both wheels, the contact points fixed at +-b, with the given
    Hertz constant and creep factors (c11, c22, c23) everywhere. Both wheels touch at z_0 = 0 and
    phi_0 = lambda y / (b - r0 lambda) (``rolling_radius`` r0: a roll moves each wheel's bottom by r0 phi across
    its knife edge, along the cone)."""
    _check_entry(entry)
    for name, value, ok in (("conicity", conicity, 0 < conicity < 1),
                            ("half_contact_distance", half_contact_distance, 0.1 < half_contact_distance < 2),
                            ("hertz_constant", hertz_constant, hertz_constant > 0),
                            ("rolling_radius", rolling_radius, 0.1 < rolling_radius < 1.5)):
        if not (math.isfinite(value) and ok):
            raise OptionError(f"{name} {value!r}: allowed conicity in (0, 1), half_contact_distance in "
                              f"(0.1, 2) m, hertz_constant > 0, rolling_radius in (0.1, 1.5) m")
    if rolling_radius * conicity >= 0.5 * half_contact_distance:
        raise OptionError(f"rolling_radius * conicity {rolling_radius * conicity:g} m: allowed below half the "
                          f"half_contact_distance ({0.5 * half_contact_distance:g} m)")
    yk = grid(entry)
    ones = np.ones_like(yk)
    roll = conicity * yk / (half_contact_distance - rolling_radius * conicity)
    columns = {"wheelset_roll": roll, "wheelset_height": 0 * yk}
    for side, sign in zip(SIDE_NAMES, (1, -1)):
        for zone, gap in (("tread", 0.0), ("flange", ZONE_GAP_OFF_RAIL)):  # cones have no flange
            prefix = ZONE_PREFIX[zone]
            columns.update({f"{prefix}contact_gap_{side}": gap * ones,
                            f"{prefix}rolling_radius_increase_{side}": sign * conicity * yk,
                            f"{prefix}contact_angle_{side}": math.atan(conicity) * ones,
                            f"{prefix}contact_lateral_{side}": sign * half_contact_distance * ones,
                            f"{prefix}hertz_constant_{side}": hertz_constant * ones,
                            f"{prefix}longitudinal_creep_factor_{side}": creep_factors[0] * ones,
                            f"{prefix}lateral_creep_factor_{side}": creep_factors[1] * ones,
                            f"{prefix}spin_creep_factor_{side}": creep_factors[2] * ones})
    return ContactLookup(entry["name"], _pack(entry, columns),
                         f"conical wheels, lambda = {conicity:g}, on knife-edge rails at +-{half_contact_distance:g} m")


@lru_cache(maxsize=4)
def profile_contact_table(wheel: str, rail: str, y_max: float, y_step: float) -> ContactTable:
    """The contact table of the named wheel and rail profiles on the standard track (cached per process)."""
    return contact_table(named_profile(wheel, "wheel"), named_profile(rail, "rail"), y_max=y_max, y_step=y_step)


def default_lookup(entry: dict) -> ContactLookup:
    """The table of the shipped profile pair (S1002 on 60E1, the standard track of runtime.contact_geometry),
    computed on the model's own grid (about 2 s, once per process)."""
    _check_entry(entry)
    half_range = max(abs(entry["start"]), abs(entry["start"] + entry["spacing"] * (entry["samples"] - 1)))
    table = profile_contact_table(*DEFAULT_PROFILES, round(half_range, 9), float(entry["spacing"]))
    return from_contact_table(entry, table)
