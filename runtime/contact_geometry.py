"""Rigid wheel-rail contact geometry of a wheelset on a track, from the profiles, as tables over the wheelset's
lateral displacement, with Hertz's contact ellipse at each point (runtime.hertz); equivalent conicity
(docs/model/contact-geometry.md).

Frames. Track: y lateral, positive to the left, z up; the wheelset is displaced by ``y`` (positive: towards
the left wheel) and rolls by ``roll`` (positive: the left wheel rises). Each side is computed in its own
"outward" frame (lateral positive away from the track centre), so the right side at (y, roll) is the left
side at (-y, -roll) and the tables are mirror-symmetric by construction.

Method: 2-D, rigid, minimum vertical distance, yaw left out (this increment): for each y the roll is the root
of ``min gap left = min gap right`` (a 1-D Brent search; the height follows), the contact point on each side is
the minimum of the vertical gap between the rolled wheel profile and the inclined rail profile, refined by a
parabola through the three nearest points.

Two-point contact: each wheel profile is split into a tread zone and a flange zone where its slope first
reaches FLANGE_ANGLE on the flange side, and the minimum gap is also found in each zone on its own, in the
rigid configuration of the wheelset; the zone's gap over the touching point (0 in the zone that touches) is
what an elastic model compares its approach with, so tread and flange can carry load together
(docs/model/contact-geometry.md#two-point-contact).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import NamedTuple

import numpy as np
import xarray as xr
from scipy.interpolate import CubicSpline
from scipy.optimize import brentq

from .errors import OptionError, ParameterError
from .files import atomic_path
from .hertz import MAX_CURVATURE_RATIO, STEEL_POISSON_RATIO, STEEL_YOUNGS_MODULUS, effective_modulus, hertz_contact
from .profiles import Profile

NETCDF_ENGINE = "netcdf4"
SURFACE_STEP = 0.05e-3  # spacing along the arc length of the resampled profiles [m]
GAUGE_DEPTH = 14e-3  # the gauge is measured this far below the top of the (inclined) rail [m]
SECOND_CONTACT_GAP = 0.1e-3  # a second local gap minimum this close is reported [m]: about the Hertz approach
SECOND_CONTACT_SEPARATION = 1e-3  # ... if at least this far along the wheel from the first [m]
SECOND_CONTACT_HUMP = 1e-7  # ... and separated from it by a gap maximum this much higher [m]
ROLL_BRACKET = 0.03  # |roll| searched [rad]
ROLL_SCAN = 121  # roll values scanned for the roots of the two-point balance
SCAN_STRIDE = 4  # ... at every 4th wheel point (0.2 mm apart); each root is then refined at all points
REFERENCE_WHEEL_LOAD = 122.6e3  # N: the static wheel load of a 25 t axle, 25e3 kg * 9.81 m/s^2 / 2
FLANGE_ANGLE = math.radians(45.0)  # a contact angle above this counts as flange contact (the S1002/60E1
# table jumps from about 21 to 56 deg: the lowest flange configuration already lies past the 70 deg flank);
# the wheel's flange zone begins where its profile slope first reaches it
ZONES = ("tread", "flange")
ZONE_GAP_OFF_RAIL = 20e-3  # m: the gap given to a zone none of whose points is over the rail


@dataclass(frozen=True)
class Track:
    """Wheelset-on-track geometry, SI: ``gauge`` (measured GAUGE_DEPTH below the rail top), rail
    ``inclination`` (tan of the cant towards the track centre), nominal ``rolling_radius`` r0 (of the wheel
    profile's height 0), ``flange_back`` distance between the flange backs (inner faces) of the two wheels."""

    gauge: float = 1.435
    inclination: float = 1 / 40
    rolling_radius: float = 0.625
    flange_back: float = 1.360

    def check(self) -> None:
        """OptionError naming the first value out of its range."""
        for name, value, low, high, unit in (("gauge", self.gauge, 0.5, 2.0, "m"),
                                             ("inclination", self.inclination, -0.1, 0.1, "(tan)"),
                                             ("rolling_radius", self.rolling_radius, 0.1, 1.5, "m"),
                                             ("flange_back", self.flange_back, 0.4, 2.0, "m")):
            if not (math.isfinite(value) and low <= value <= high):
                raise OptionError(f"{name} {value:g} {unit}: allowed [{low:g}, {high:g}] {unit}")
        if self.flange_back >= self.gauge:
            raise OptionError(f"flange_back {self.flange_back * 1e3:g} mm must be smaller than the gauge "
                              f"{self.gauge * 1e3:g} mm")


class _Curve:
    """A profile resampled at SURFACE_STEP along its arc length by a parametric cubic spline: lateral ``x``,
    height ``h``, slope dh/dx and the curvature of the curve (d(angle)/d(arc length), + turning left)."""

    def __init__(self, profile: Profile):
        x, h = profile.lateral, profile.height
        t = np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(x), np.diff(h)))])
        sx, sh = CubicSpline(t, x), CubicSpline(t, h)
        n = max(2, int(math.ceil(t[-1] / SURFACE_STEP)))
        tt = np.linspace(0.0, t[-1], n + 1)
        self.x, self.h = sx(tt), sh(tt)
        dx, dh, ddx, ddh = sx(tt, 1), sh(tt, 1), sx(tt, 2), sh(tt, 2)
        self.slope = dh / dx
        self.turning = (dx * ddh - dh * ddx) / np.hypot(dx, dh) ** 3
        if not np.all(np.diff(self.x) > 0):
            raise ParameterError(f"{profile.kind} profile {profile.name!r}: its spline turns back laterally; "
                                 f"give more points where it is steep")


class _Side:
    """One side (left, in its outward frame) of the wheelset on the track."""

    def __init__(self, wheel: Profile, rail: Profile, track: Track):
        self.wheel, self.rail, self.track = _Curve(wheel), _Curve(rail), track
        a = math.atan(track.inclination)
        ca, sa = math.cos(a), math.sin(a)
        # rail in the track's outward frame: the head's up axis leans towards the track centre
        ry = self.rail.x * ca - self.rail.h * sa
        rz = self.rail.x * sa + self.rail.h * ca
        top = rz.max()
        level = top - GAUGE_DEPTH
        below = np.nonzero(rz >= level)[0]
        i = below[0]
        if i == 0:
            raise ParameterError(f"rail profile {rail.name!r} does not reach {GAUGE_DEPTH * 1e3:g} mm below its top "
                                 f"on the gauge side: the gauge cannot be placed")
        gauge_y = ry[i - 1] + (level - rz[i - 1]) * (ry[i] - ry[i - 1]) / (rz[i] - rz[i - 1])
        self.rail_offset = track.gauge / 2 - gauge_y  # head centre line from the track centre
        self.rail_y, self.rail_z = ry + self.rail_offset, rz
        if not np.all(np.diff(self.rail_y) > 0):
            raise ParameterError(f"rail profile {rail.name!r} at inclination {track.inclination:g} turns back "
                                 f"laterally: the vertical gap is not defined")
        self.taping = track.flange_back / 2 - wheel.lateral[0]  # the first wheel point is the flange back
        self.wy = self.taping + self.wheel.x
        self.wz = -(track.rolling_radius + self.wheel.h)
        reach = 0.06 + track.rolling_radius * ROLL_BRACKET  # |y| + the lateral swing of a rolled wheel's bottom
        near = np.nonzero((self.wy > self.rail_y[0] - reach) & (self.wy < self.rail_y[-1] + reach))[0]
        self.near = near[::SCAN_STRIDE]  # the roll scan looks at every SCAN_STRIDE-th point only
        self.zone_masks = _zone_masks(self.wheel, wheel.name)

    def gaps(self, y: float, roll: float):
        """Vertical gaps wheel - rail at the wheel points (inf off the rail) and their track-frame lateral
        position, for the wheelset at lateral ``y`` and ``roll`` (in this side's outward frame)."""
        c, s = math.cos(roll), math.sin(roll)
        yt = y + self.wy * c - self.wz * s
        zt = self.wy * s + self.wz * c
        rail = np.interp(yt, self.rail_y, self.rail_z, left=-np.inf, right=-np.inf)
        return zt - rail, yt

    def min_gaps(self, y: float, rolls: np.ndarray, zone: str | None = None) -> np.ndarray:
        """The smallest gap (unrefined) for each of ``rolls``, at the wheel points that can be over the rail (of
        ``zone`` only, if given)."""
        c, s = np.cos(rolls)[:, None], np.sin(rolls)[:, None]
        near = self.near if zone is None else self.near[self.zone_masks[zone][self.near]]
        wy, wz = self.wy[near], self.wz[near]
        yt = y + wy * c - wz * s
        zt = wy * s + wz * c
        rail = np.interp(yt, self.rail_y, self.rail_z, left=-np.inf, right=-np.inf)
        return np.min(zt - rail, axis=1)

    def min_gap(self, y: float, roll: float, zone: str | None = None) -> float:
        g, _ = self.gaps(y, roll)
        if zone is not None:
            g = np.where(self.zone_masks[zone], g, np.inf)
        i = int(np.argmin(g))
        return _refine(g, i)[1]

    def contact(self, y: float, roll: float, tolerance: float) -> dict:
        """The contact quantities at the minimum gap, and the second contact if any (NaN if none)."""
        g, yt = self.gaps(y, roll)
        i = int(np.argmin(g))
        primary = self._point(g, yt, i, roll)
        second = {k: math.nan for k in primary}
        j = self._second_minimum(g, i)
        if j is not None:
            candidate = self._point(g, yt, j, roll)
            if candidate["gap"] - primary["gap"] <= tolerance:
                second = candidate
        return {"primary": primary, "second": second}

    def zone_points(self, y: float, roll: float) -> dict:
        """{zone: the contact quantities at the zone's own minimum gap (None where no point of the zone is over
        the rail)}, each with ``at_zone_edge`` (the minimum on the split: the zone's gap still falls into the
        other zone)."""
        g, yt = self.gaps(y, roll)
        zones = {}
        for zone, mask in self.zone_masks.items():
            gz = np.where(mask, g, np.inf)  # the zone alone: its minimum is refined within it
            k = int(np.argmin(gz))
            zones[zone] = None
            if np.isfinite(gz[k]):
                zones[zone] = self._point(gz, yt, k, roll)
                zones[zone]["at_zone_edge"] = k in self.zone_edges
        return zones

    @property
    def zone_edges(self) -> tuple[int, ...]:
        """The wheel points on either side of the split between the flange and the tread zone (none if the
        profile has no flange)."""
        flange = np.nonzero(self.zone_masks["flange"])[0]
        return (int(flange.max()), int(flange.max()) + 1) if flange.size else ()

    def _point(self, g, yt, i, roll) -> dict:
        t, gap = _refine(g, i)
        w = self.wheel

        def at(values):
            k = min(max(i + (1 if t > 0 else -1), 0), values.size - 1)
            return values[i] + abs(t) * (values[k] - values[i])

        s, f, slope, turning = at(w.x), at(w.h), at(w.slope), at(w.turning)
        y_track = at(yt)
        u = float(np.interp(y_track, self.rail_y, self.rail.x))
        rail_turning = float(np.interp(y_track, self.rail_y, self.rail.turning))
        return {"gap": gap, "wheel_lateral": s, "rail_lateral": u, "track_lateral": y_track,
                "rolling_radius": self.track.rolling_radius + f, "contact_angle": math.atan(-slope) + roll,
                # the wheel's surface Z = -(r0 + F) is convex towards the rail where F'' < 0: the profile curve
                # (s, F) turning right; the rail's (u, h) is convex (material below) where it turns right
                "wheel_curvature": -turning, "rail_curvature": -rail_turning}

    def _second_minimum(self, g, i) -> int | None:
        finite = np.isfinite(g)
        interior = np.arange(1, g.size - 1)
        minima = interior[(g[interior] <= g[interior - 1]) & (g[interior] < g[interior + 1]) & finite[interior]]
        best = None
        for j in minima:
            if abs(self.wheel.x[j] - self.wheel.x[i]) < SECOND_CONTACT_SEPARATION:
                continue
            lo, hi = sorted((i, j))
            if np.max(g[lo:hi + 1]) < g[j] + SECOND_CONTACT_HUMP:
                continue
            if best is None or g[j] < g[best]:
                best = j
        return best


def _zone_masks(wheel: "_Curve", name: str) -> dict:
    """{zone: mask over the wheel points}: the flange zone from the flange back to the point nearest the taping
    line (s < 0) where the profile's slope angle atan(-dF/ds) reaches FLANGE_ANGLE, the tread zone beyond (all of
    the profile if its slope nowhere does)."""
    steep = np.nonzero((wheel.x < 0) & (np.arctan(-wheel.slope) >= FLANGE_ANGLE))[0]
    flange = np.arange(wheel.x.size) <= (steep.max() if steep.size else -1)  # no flange (a cone): empty
    return {"tread": ~flange, "flange": flange}


def _roll(side: _Side, y: float, wheel: Profile, rail: Profile, zone: str | None = None) -> tuple[float, int]:
    """The roll at which both wheels touch, for the wheelset at ``y``.

    The balance f(roll) = min gap left - min gap right can have several roots once a flange comes near (a
    lightly rolled tread contact and a strongly rolled flange contact, an unstable one between): the roots
    where f rises through 0 are stable (the height of the wheelset, the larger of the two sides' lift, has a
    minimum there); of those, the one with the lowest wheelset centre (least potential energy) is taken.
    Returns it and the number of stable roots found (2: a second, flange-contact configuration exists too).
    ``zone``: both wheels on that zone of their profile only (the base of the two-point contact).
    """
    if y == 0:
        return 0.0, 1
    scan = np.linspace(-ROLL_BRACKET, ROLL_BRACKET, ROLL_SCAN)
    left, right = side.min_gaps(y, scan, zone), side.min_gaps(-y, -scan, zone)
    f = left - right
    rising = np.nonzero((f[:-1] < 0) & (f[1:] >= 0) & np.isfinite(f[:-1]) & np.isfinite(f[1:]))[0]
    if rising.size == 0:
        raise ParameterError(f"no rigid contact on both rails at y = {y * 1e3:g} mm (wheel {wheel.name!r}, "
                             f"rail {rail.name!r}): the wheels are off the rails or the roll exceeds "
                             f"{ROLL_BRACKET:g} rad; check the gauge, flange-back distance and profiles")

    def balance(roll):
        return side.min_gap(y, roll, zone) - side.min_gap(-y, -roll, zone)

    best, best_height = 0.0, math.inf
    for i in rising:
        roll = brentq(balance, scan[i], scan[i + 1], xtol=1e-13, rtol=1e-12)
        height = -side.min_gap(y, roll, zone)
        if height < best_height - 1e-12:
            best, best_height = roll, height
    return best, int(rising.size)


def _refine(g, i) -> tuple[float, float]:
    """The fractional offset in [-0.5, 0.5] of a parabola's vertex through g[i-1..i+1], and its value."""
    if i == 0 or i == g.size - 1 or not (np.isfinite(g[i - 1]) and np.isfinite(g[i + 1])):
        return 0.0, float(g[i])
    a, b, c = g[i - 1], g[i], g[i + 1]
    curvature = a - 2 * b + c
    if curvature <= 0:
        return 0.0, float(b)
    t = min(max(0.5 * (a - c) / curvature, -0.5), 0.5)
    return t, float(b - 0.25 * (a - c) * t)


#: per-side variables: name -> (unit, description)
SIDE_VARIABLES = {
    "rolling_radius": ("m", "rolling radius at the contact point"),
    "contact_angle": ("rad", "contact angle, wheel profile slope plus roll; positive: the normal force pushes "
                             "the wheel towards the track centre"),
    "wheel_contact_lateral": ("m", "contact point on the wheel: s from the taping line, + towards the field side"),
    "rail_contact_lateral": ("m", "contact point on the rail: u from the head centre line, + towards the field side"),
    "track_contact_lateral": ("m", "contact point in the track frame: y from the track centre, + to the left"),
    "wheel_lateral_curvature": ("1/m", "wheel profile curvature at the contact, + convex"),
    "rail_lateral_curvature": ("1/m", "rail profile curvature at the contact, + convex"),
    "wheel_longitudinal_curvature": ("1/m", "wheel curvature in the rolling direction, 1/rolling radius"),
    "second_contact_gap": ("m", "vertical gap at the second contact point (NaN: none within the tolerance)"),
    "second_wheel_contact_lateral": ("m", "second contact point on the wheel, s"),
    "second_rail_contact_lateral": ("m", "second contact point on the rail, u"),
    "second_contact_angle": ("rad", "contact angle at the second contact point"),
    "second_rolling_radius": ("m", "rolling radius at the second contact point"),
}

#: per-side, per-zone variables (dims lateral_displacement, side, zone): each zone's own minimum of the gap in
#: the rigid configuration (docs/model/contact-geometry.md#two-point-contact)
ZONE_VARIABLES = {
    "zone_gap": ("m", "the zone's minimum vertical gap over the treads' in the base configuration (0: the tread; "
                      "negative: the flange overlaps the rail), ZONE_GAP_OFF_RAIL where no point is over the rail"),
    "zone_rolling_radius": ("m", "rolling radius at the zone's point"),
    "zone_contact_angle": ("rad", "contact angle at the zone's point"),
    "zone_wheel_contact_lateral": ("m", "the zone's point on the wheel, s"),
    "zone_rail_contact_lateral": ("m", "the zone's point on the rail, u"),
    "zone_track_contact_lateral": ("m", "the zone's point in the track frame, + to the left"),
    "zone_wheel_lateral_curvature": ("1/m", "wheel profile curvature at the zone's point, + convex"),
    "zone_rail_lateral_curvature": ("1/m", "rail profile curvature at the zone's point, + convex"),
    "zone_at_edge": ("1", "1 where the zone's minimum lies on the split between the zones (its true minimum is "
                          "in the other zone)"),
}
ZONE_KEYS = {"zone_rolling_radius": "rolling_radius", "zone_contact_angle": "contact_angle",
             "zone_wheel_contact_lateral": "wheel_lateral", "zone_rail_contact_lateral": "rail_lateral",
             "zone_track_contact_lateral": "track_lateral", "zone_wheel_lateral_curvature": "wheel_curvature",
             "zone_rail_lateral_curvature": "rail_curvature"}

#: per-side Hertz variables at the (primary) contact point (docs/model/contact-geometry.md#hertz)
HERTZ_VARIABLES = {
    "longitudinal_relative_curvature": ("1/m", "Hertz A = (1/2) cos(contact angle) / rolling radius: the wheel's "
                                               "normal curvature in the rolling direction, the rail straight"),
    "lateral_relative_curvature": ("1/m", "Hertz B = (1/2) (wheel + rail lateral curvature)"),
    "contact_semi_axis_ratio": ("1", "b/a of Hertz's contact ellipse, lateral over longitudinal semi-axis "
                                     "(load-independent)"),
    "hertz_constant": ("m/N^(2/3)", "Hertz constant G of delta = G N^(2/3), from the curvatures, E and nu"),
    "contact_semi_axis_longitudinal": ("m", "Hertz semi-axis a (rolling direction) at the reference load"),
    "contact_semi_axis_lateral": ("m", "Hertz semi-axis b (lateral) at the reference load"),
    "maximum_contact_pressure": ("Pa", "Hertz maximum pressure p0 at the reference load"),
}


def contact_table(wheel: Profile, rail: Profile, track: Track | None = None, *, y_max: float = 10e-3,
                  y_step: float = 0.05e-3, second_contact_gap: float = SECOND_CONTACT_GAP,
                  youngs_modulus: float = STEEL_YOUNGS_MODULUS, poisson_ratio: float = STEEL_POISSON_RATIO,
                  reference_load: float = REFERENCE_WHEEL_LOAD) -> "ContactTable":
    """The contact geometry of ``wheel`` on ``rail`` (the same pair on both sides, mirrored) for lateral
    displacements -y_max ... y_max at y_step [m], with Hertz's contact at each primary point for wheel and rail
    of ``youngs_modulus`` [Pa] and ``poisson_ratio``, its ellipse and pressure at the normal force
    ``reference_load`` [N]."""
    track = track or Track()
    track.check()
    effective_modulus(youngs_modulus, poisson_ratio)  # checks them
    if not (math.isfinite(reference_load) and reference_load > 0):
        raise OptionError(f"reference_load {reference_load:g} N: allowed > 0")
    if wheel.kind != "wheel" or rail.kind != "rail":
        raise OptionError(f"contact_table needs a wheel and a rail profile, got {wheel.kind} {wheel.name!r} and "
                          f"{rail.kind} {rail.name!r}")
    if not (0 < y_step <= y_max <= 0.05):
        raise OptionError(f"y_step {y_step:g} m, y_max {y_max:g} m: allowed 0 < y_step <= y_max <= 0.05 m")
    side = _Side(wheel, rail, track)
    n = int(round(y_max / y_step))
    ys = y_step * np.arange(-n, n + 1)
    rolls = np.empty(ys.size)
    heights = np.empty(ys.size)
    configurations = np.empty(ys.size, dtype=np.int32)
    per_side = {name: np.empty((ys.size, 2)) for name in SIDE_VARIABLES}
    keys = {"rolling_radius": "rolling_radius", "contact_angle": "contact_angle",
            "wheel_contact_lateral": "wheel_lateral", "rail_contact_lateral": "rail_lateral",
            "track_contact_lateral": "track_lateral", "wheel_lateral_curvature": "wheel_curvature",
            "rail_lateral_curvature": "rail_curvature"}
    second_keys = {"second_contact_gap": "gap", "second_wheel_contact_lateral": "wheel_lateral",
                   "second_rail_contact_lateral": "rail_lateral", "second_contact_angle": "contact_angle",
                   "second_rolling_radius": "rolling_radius"}
    per_zone = _zones(side, ys, wheel, rail)
    for k, y in enumerate(ys):
        roll, configurations[k] = _roll(side, y, wheel, rail)
        rolls[k] = roll
        heights[k] = -side.min_gap(y, roll)
        for column, (sy, sroll, sign) in enumerate(((y, roll, 1.0), (-y, -roll, -1.0))):
            found = side.contact(sy, sroll, second_contact_gap)
            for name, key in keys.items():
                value = found["primary"][key]
                per_side[name][k, column] = sign * value if name == "track_contact_lateral" else value
            per_side["wheel_longitudinal_curvature"][k, column] = 1.0 / found["primary"]["rolling_radius"]
            for name, key in second_keys.items():
                value = found["second"][key]
                per_side[name][k, column] = value - found["primary"]["gap"] if name == "second_contact_gap" \
                    else value
    hertz = _hertz(per_side, youngs_modulus, poisson_ratio, reference_load)
    ds = _dataset(ys, rolls, heights, configurations, per_side, side, wheel, rail, track, second_contact_gap)
    for name, values in hertz.items():
        unit, text = HERTZ_VARIABLES[name]
        ds[name] = (("lateral_displacement", "side"), values, {"units": unit, "long_name": text})
    zone_dims = ("lateral_displacement", "side", "zone")
    for name, values in per_zone.items():
        if name in ZONE_VARIABLES:
            unit, text = ZONE_VARIABLES[name]
            ds[name] = (zone_dims, values, {"units": unit, "long_name": text})
    ds["zone_base_roll"] = ("lateral_displacement", per_zone["zone_base_roll"],
                            {"units": "rad", "long_name": "wheelset roll with both wheels on their treads (the "
                                                          "flange zones ignored), + left wheel up"})
    ds["zone_base_height"] = ("lateral_displacement", per_zone["zone_base_height"] - heights[np.argmin(np.abs(ys))],
                              {"units": "m", "long_name": "wheelset centre height on the treads over the "
                                                          "centred one"})
    zone_hertz = _hertz({key: per_zone[f"zone_{key}"] for key in ("contact_angle", "rolling_radius",
                                                                   "wheel_lateral_curvature",
                                                                   "rail_lateral_curvature")},
                        youngs_modulus, poisson_ratio, reference_load)
    for name, values in zone_hertz.items():
        unit, text = HERTZ_VARIABLES[name]
        ds[f"zone_{name}"] = (zone_dims, values, {"units": unit, "long_name": f"{text}, at the zone's point"})
    ds = ds.assign_coords(zone=("zone", list(ZONES)))
    edges = side.zone_edges
    ds.attrs.update({"zone_split_wheel_lateral_m": float(side.wheel.x[edges[0]]) if edges else math.nan,
                     "zone_gap_off_rail_m": ZONE_GAP_OFF_RAIL})
    ds.attrs.update({"youngs_modulus_Pa": youngs_modulus, "poisson_ratio": poisson_ratio,
                     "reference_load_N": reference_load,
                     "hertz": "Hertz's ellipse at the primary contact, the reference load as the normal force; "
                              "NaN where a relative curvature is <= 0 (conformal, not Hertzian)"})
    return ContactTable(ds)


def _zones(side: _Side, ys: np.ndarray, wheel: Profile, rail: Profile) -> dict:
    """ZONE_VARIABLES over ys: the base configuration (both wheels on their treads), each zone's point in it
    and its gap over the treads' (0 for the tread, negative where the flange overlaps the rail)."""
    out = {name: np.full((ys.size, 2, len(ZONES)), np.nan) for name in ZONE_VARIABLES}
    out["zone_base_roll"], out["zone_base_height"] = np.empty(ys.size), np.empty(ys.size)
    for k, y in enumerate(ys):
        roll, _ = _roll(side, y, wheel, rail, zone="tread")
        out["zone_base_roll"][k] = roll
        for column, (sy, sroll, sign) in enumerate(((y, roll, 1.0), (-y, -roll, -1.0))):
            points = side.zone_points(sy, sroll)
            reference = points["tread"]["gap"]
            out["zone_base_height"][k] = -reference
            for z, zone in enumerate(ZONES):
                point = points[zone]
                if point is None:  # no point of the zone over the rail: far from touching
                    out["zone_gap"][k, column, z] = ZONE_GAP_OFF_RAIL
                    continue
                out["zone_gap"][k, column, z] = min(point["gap"] - reference, ZONE_GAP_OFF_RAIL)
                out["zone_at_edge"][k, column, z] = float(point["at_zone_edge"])
                for name, key in ZONE_KEYS.items():
                    value = point[key]
                    out[name][k, column, z] = sign * value if name == "zone_track_contact_lateral" else value
    return out


def _hertz(per_side, youngs_modulus, poisson_ratio, load) -> dict:
    """HERTZ_VARIABLES from the table's curvatures; NaN where A or B <= 0 (or their ratio is a line contact's)."""
    A = 0.5 * np.cos(per_side["contact_angle"]) / per_side["rolling_radius"]
    B = 0.5 * (per_side["wheel_lateral_curvature"] + per_side["rail_lateral_curvature"])
    out = {name: np.full(A.shape, np.nan) for name in HERTZ_VARIABLES}
    out["longitudinal_relative_curvature"], out["lateral_relative_curvature"] = A, B
    ok = np.isfinite(A) & np.isfinite(B) & (A > 0) & (B > 0)
    ok[ok] = np.maximum(A[ok], B[ok]) <= MAX_CURVATURE_RATIO * np.minimum(A[ok], B[ok])  # else a line contact
    if ok.any():
        h = hertz_contact(A[ok], B[ok], load, youngs_modulus, poisson_ratio)
        for name, values in (("contact_semi_axis_ratio", h.b / h.a), ("hertz_constant", h.hertz_constant),
                             ("contact_semi_axis_longitudinal", h.a), ("contact_semi_axis_lateral", h.b),
                             ("maximum_contact_pressure", h.p0)):
            out[name][ok] = values
    return out


def _dataset(ys, rolls, heights, configurations, per_side, side, wheel, rail, track, tolerance) -> xr.Dataset:
    dims = ("lateral_displacement", "side")
    centre = int(np.argmin(np.abs(ys)))
    data = {name: (dims, values, {"units": unit, "long_name": text})
            for name, values in per_side.items() for unit, text in [SIDE_VARIABLES[name]]}
    data["wheelset_roll"] = ("lateral_displacement", rolls,
                             {"units": "rad", "long_name": "wheelset roll, + left wheel up"})
    data["stable_configurations"] = ("lateral_displacement", configurations,
                                     {"units": "1", "long_name": "stable two-point contact configurations found "
                                      "(2: a flange-contact one besides the tread one; the table gives the lowest)"})
    data["vertical_displacement"] = ("lateral_displacement", heights - heights[centre],
                                     {"units": "m", "long_name": "wheelset centre height over the centred one"})
    data["rolling_radius_difference"] = ("lateral_displacement",
                                         per_side["rolling_radius"][:, 0] - per_side["rolling_radius"][:, 1],
                                         {"units": "m", "long_name": "delta r = r_left - r_right"})
    data["wheel_lateral"] = ("wheel_point", wheel.lateral, {"units": "m", "long_name": f"{wheel.name} profile s"})
    data["wheel_height"] = ("wheel_point", wheel.height, {"units": "m", "long_name": f"{wheel.name} profile F"})
    data["rail_lateral"] = ("rail_point", rail.lateral, {"units": "m", "long_name": f"{rail.name} profile u"})
    data["rail_height"] = ("rail_point", rail.height, {"units": "m", "long_name": f"{rail.name} profile h"})
    coords = {"lateral_displacement": ("lateral_displacement", ys,
                                       {"units": "m", "long_name": "wheelset lateral displacement, + to the left"}),
              "side": ("side", ["left", "right"])}
    b = 0.5 * (per_side["track_contact_lateral"][centre, 0] - per_side["track_contact_lateral"][centre, 1])
    attrs = {"wheel_profile": wheel.name, "wheel_source": wheel.source, "rail_profile": rail.name,
             "rail_source": rail.source, "gauge_m": track.gauge, "gauge_depth_m": GAUGE_DEPTH,
             "rail_inclination": track.inclination, "rolling_radius_m": track.rolling_radius,
             "flange_back_m": track.flange_back, "taping_line_half_distance_m": side.taping,
             "rail_centre_half_distance_m": side.rail_offset, "half_contact_distance_m": b,
             "second_contact_gap_tolerance_m": tolerance,
             "method": "rigid, 2-D minimum vertical distance with wheelset roll; yaw not modelled",
             "curvature_sign": "+ convex (the surface bulges towards the other body)"}
    return xr.Dataset(data, coords=coords, attrs=attrs)


class ContactTable:
    """The contact-geometry table: ``dataset`` (xarray, dims (lateral_displacement, side), units in attrs);
    items and attributes of the dataset are reachable directly (``table["wheelset_roll"]``)."""

    def __init__(self, dataset: xr.Dataset):
        self.dataset = dataset

    def __getitem__(self, name):
        return self.dataset[name]

    def __getattr__(self, name):
        if name == "dataset":
            raise AttributeError(name)
        return getattr(self.dataset, name)

    @property
    def half_contact_distance(self) -> float:
        """b [m]: half the lateral distance between the two contact points of the centred wheelset."""
        return float(self.dataset.attrs["half_contact_distance_m"])

    def save(self, path) -> Path:
        """Write netCDF atomically (a complete file or none)."""
        with atomic_path(path) as tmp:
            self.dataset.to_netcdf(tmp, engine=NETCDF_ENGINE)
        return Path(path)

    @classmethod
    def load(cls, path) -> "ContactTable":
        with xr.open_dataset(path, engine=NETCDF_ENGINE) as ds:
            return cls(ds.load())

    def flange_contact_onset(self, angle: float = FLANGE_ANGLE) -> tuple[float, float] | None:
        """(last y without, first y with) the left contact angle above ``angle`` for y >= 0 [m], or None."""
        ds = self.dataset.sel(side="left")
        ys = ds["lateral_displacement"].values
        above = (ys >= 0) & (ds["contact_angle"].values > angle)
        if not above.any():
            return None
        k = int(np.argmax(above))
        return float(ys[k - 1]), float(ys[k])

    def flange_branch_onset(self) -> tuple[float, float] | None:
        """(last y without, first y with) a second stable configuration for y > 0 [m] (the flange-contact one,
        not yet the lowest), or None."""
        ds = self.dataset
        ys = ds["lateral_displacement"].values
        two = (ys > 0) & (ds["stable_configurations"].values >= 2)
        if not two.any():
            return None
        k = int(np.argmax(two))
        return float(ys[k - 1]), float(ys[k])

    def contact_jump(self, y_limit: float = 3e-3, jump: float = 2e-3) -> tuple[float, float] | None:
        """(y before, y after) the first step of the left wheel's contact point by more than ``jump`` [m]
        between neighbouring y in 0 <= y <= ``y_limit``, or None."""
        ds = self.dataset.sel(side="left")
        ys = ds["lateral_displacement"].values
        s = ds["wheel_contact_lateral"].values
        for k in range(1, ys.size):
            if 0 <= ys[k - 1] and ys[k] <= y_limit and abs(s[k] - s[k - 1]) > jump:
                return float(ys[k - 1]), float(ys[k])
        return None

    def plot(self, displacements_mm=(0.0, 3.0, 5.0, 7.0)):
        """A figure: delta r, contact angles and contact positions against y; the left wheel over the left rail
        with the contact points at ``displacements_mm`` (those inside the table)."""
        import matplotlib.pyplot as plt
        ds = self.dataset
        y_mm = ds["lateral_displacement"].values * 1e3
        fig, axes = plt.subplots(2, 2, figsize=(11, 8))
        ax = axes[0, 0]
        ax.plot(y_mm, ds["rolling_radius_difference"].values * 1e3)
        ax.set(xlabel="lateral displacement y [mm]", ylabel="delta r = r_L - r_R [mm]",
               title="rolling radius difference")
        ax = axes[0, 1]
        for side in ("left", "right"):
            ax.plot(y_mm, np.degrees(ds["contact_angle"].sel(side=side).values), label=side)
            ax.plot(y_mm, np.degrees(ds["second_contact_angle"].sel(side=side).values), ".", ms=2,
                    label=f"{side}, second point")
        ax.set(xlabel="lateral displacement y [mm]", ylabel="contact angle [deg]", title="contact angles")
        ax.legend(fontsize=8)
        ax = axes[1, 0]
        for side in ("left", "right"):
            ax.plot(y_mm, ds["wheel_contact_lateral"].sel(side=side).values * 1e3, label=f"{side}, on the wheel")
            ax.plot(y_mm, ds["rail_contact_lateral"].sel(side=side).values * 1e3, "--", label=f"{side}, on the rail")
        ax.set(xlabel="lateral displacement y [mm]", ylabel="contact position [mm] (+ field side)",
               title="contact positions")
        ax.legend(fontsize=8)
        self._plot_profiles(axes[1, 1], displacements_mm)
        fig.suptitle(f"{ds.attrs['wheel_profile']} on {ds.attrs['rail_profile']}, gauge "
                     f"{ds.attrs['gauge_m'] * 1e3:g} mm, inclination {ds.attrs['rail_inclination']:.4g}, "
                     f"r0 {ds.attrs['rolling_radius_m'] * 1e3:g} mm (rigid, no yaw)")
        fig.tight_layout()
        return fig

    def _plot_profiles(self, ax, displacements_mm):
        ds = self.dataset
        a = math.atan(ds.attrs["rail_inclination"])
        u, h = ds["rail_lateral"].values, ds["rail_height"].values
        ry = u * math.cos(a) - h * math.sin(a) + ds.attrs["rail_centre_half_distance_m"]
        rz = u * math.sin(a) + h * math.cos(a)
        ax.plot(ry * 1e3, rz * 1e3, "k", label="left rail")
        r0, taping = ds.attrs["rolling_radius_m"], ds.attrs["taping_line_half_distance_m"]
        wy = taping + ds["wheel_lateral"].values
        wz = -(r0 + ds["wheel_height"].values)
        ys = ds["lateral_displacement"].values
        for y_mm in displacements_mm:
            if not ys[0] <= y_mm * 1e-3 <= ys[-1]:
                continue
            k = int(np.argmin(np.abs(ys - y_mm * 1e-3)))
            row = ds.isel(lateral_displacement=k)
            roll = float(row["wheelset_roll"])
            centre_z = r0 + float(row["vertical_displacement"])  # the centred wheel touches at about z = 0
            c, s = math.cos(roll), math.sin(roll)
            yt = ys[k] + wy * c - wz * s
            zt = centre_z + wy * s + wz * c
            line, = ax.plot(yt * 1e3, zt * 1e3, lw=0.8, label=f"wheel at y = {ys[k] * 1e3:g} mm")
            left = row.sel(side="left")
            cy = float(left["track_contact_lateral"])
            ax.plot(cy * 1e3, np.interp(cy, ry, rz) * 1e3, "o", color=line.get_color())
        ax.set(xlabel="track lateral y [mm]", ylabel="height [mm]", title="left wheel on the left rail",
               xlim=(ry.min() * 1e3 - 5, ry.max() * 1e3 + 30), ylim=(rz.min() * 1e3 - 2, rz.max() * 1e3 + 30))
        ax.legend(fontsize=8)


class Conicity(NamedTuple):
    """Equivalent conicity at ``amplitude`` [m]: by harmonic linearisation and by the EN 15302 / Klingel
    integration (with its kinematic ``wavelength`` [m]); ``half_contact_distance`` b [m] used."""

    amplitude: float
    harmonic: float
    klingel: float
    wavelength: float
    half_contact_distance: float


def equivalent_conicity(table, amplitude: float, half_contact_distance: float | None = None) -> Conicity:
    """Equivalent conicity of the delta r(y) of ``table`` (ContactTable or its Dataset) at ``amplitude`` [m].

    Harmonic: lambda_e = (1/(2 pi A)) * integral_0^2pi delta_r(A sin t) sin t dt. EN 15302 / Klingel: integrate
    y'' + delta_r(y) / (2 b r0) = 0 from y = A, y' = 0 over one period L, then tan(gamma_e) = (2 pi)^2 b r0 / L^2,
    b the half distance between the contact points of the centred wheelset (default: the table's).
    """
    from scipy.integrate import solve_ivp
    ds = table.dataset if isinstance(table, ContactTable) else table
    ys = ds["lateral_displacement"].values
    dr = ds["rolling_radius_difference"].values
    if not (0 < amplitude <= min(-ys[0], ys[-1])):
        raise OptionError(f"amplitude {amplitude * 1e3:g} mm: allowed (0, {min(-ys[0], ys[-1]) * 1e3:g}] mm, the "
                          f"table's range")
    r0 = float(ds.attrs["rolling_radius_m"])
    b = float(ds.attrs["half_contact_distance_m"]) if half_contact_distance is None else half_contact_distance
    theta = (np.arange(4096) + 0.5) * (2 * math.pi / 4096)
    harmonic = float(np.mean(np.interp(amplitude * np.sin(theta), ys, dr) * np.sin(theta)) / amplitude)

    def rhs(_x, state):
        return [state[1], -np.interp(state[0], ys, dr) / (2 * b * r0)]

    def crossing(_x, state):
        return state[0]

    guess = 2 * math.pi * math.sqrt(b * r0 / max(harmonic, 1e-4))
    solution = solve_ivp(rhs, (0.0, 5 * guess), [amplitude, 0.0], method="DOP853", events=crossing, rtol=1e-10,
                         atol=1e-12 * amplitude + 1e-15, max_step=guess / 400)
    events = solution.t_events[0]
    if events.size < 3:
        raise OptionError(f"the kinematic oscillation at amplitude {amplitude * 1e3:g} mm does not close within "
                          f"{5 * guess:.3g} m: delta r is not restoring there")
    wavelength = float(events[2] - events[0])
    klingel = (2 * math.pi) ** 2 * b * r0 / wavelength ** 2
    return Conicity(amplitude, harmonic, klingel, wavelength, b)
