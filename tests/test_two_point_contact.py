"""Two-point contact: the tread and flange zones of the contact table against a brute-force search, and the
contact's stiffness in the model (docs/model/contact-geometry.md#two-point-contact).

The brute force takes the shipped profile points as they are (0.05 mm apart, joined by straight lines; no
spline, no refinement), places them with the table's own placement numbers (taping-line and rail-centre
distances, rail inclination), turns the wheelset by the table's base roll and takes the smallest vertical gap
over each zone's points. Its discretisation error is that of a chord 0.05 mm long on the 13 mm gauge-corner
radius, h^2 / (8 R) = 0.02 um, and of the minimum over points 0.05 mm apart, under 0.1 um: the 1 um tolerance
is ten times that.
"""
import math

import numpy as np
import pytest

from tmdyn.runtime import Model, Parameters, linearisation
from tmdyn.runtime.contact_geometry import ZONE_GAP_OFF_RAIL, contact_table
from tmdyn.runtime.profiles import named_profile

DISPLACEMENTS_MM = (-9.0, -6.3, -3.0, 0.0, 2.0, 5.0, 5.9, 6.1, 6.2, 6.5, 8.0, 11.0)


@pytest.fixture(scope="module")
def table():
    return contact_table(named_profile("S1002", "wheel"), named_profile("60E1", "rail"), y_max=12e-3,
                         y_step=0.1e-3).dataset


def _side_gaps(ds, y: float, roll: float):
    """(s, vertical gap) of the left wheel's profile points over the left rail, in the left side's outward frame
    for the wheelset at (y, roll) (the right side is the left one at (-y, -roll)); inf off the rail."""
    wheel, rail = named_profile("S1002", "wheel"), named_profile("60E1", "rail")
    a = math.atan(ds.attrs["rail_inclination"])
    ry = rail.lateral * math.cos(a) - rail.height * math.sin(a) + ds.attrs["rail_centre_half_distance_m"]
    rz = rail.lateral * math.sin(a) + rail.height * math.cos(a)
    wy = ds.attrs["taping_line_half_distance_m"] + wheel.lateral
    wz = -(ds.attrs["rolling_radius_m"] + wheel.height)
    c, s = math.cos(roll), math.sin(roll)
    yt, zt = y + wy * c - wz * s, wy * s + wz * c
    order = np.argsort(ry)
    under = np.interp(yt, ry[order], rz[order], left=-np.inf, right=-np.inf)
    return wheel.lateral, zt - under


@pytest.mark.parametrize("y_mm", DISPLACEMENTS_MM)
def test_zone_gaps_and_the_base_configuration_equal_a_brute_force_search(table, y_mm):
    """Where both treads' minima are true ones (inside the zone, not on the split, where the gap still falls into
    the other zone and hangs on where the split lies between points), both touch equally at the table's base roll
    (their minimum gaps agree to 1 um); where a flange zone's minimum is a true one, it lies the table's zone gap
    above (negative: into) the rail relative to its tread: to 1 um, plus 0.3 % of an overlap (deep in the rail the
    vertical gap is read on the steep gauge face, where 0.05 mm across is tan(87 deg) times that in height). A
    flange zone with no point over the rail has the table's off-rail gap."""
    row = table.sel(lateral_displacement=y_mm * 1e-3, method="nearest")
    y, roll = float(row["lateral_displacement"]), float(row["zone_base_roll"])
    split = table.attrs["zone_split_wheel_lateral_m"]
    tread_minima, compared = [], 0
    for side, (sy, sroll) in (("left", (y, roll)), ("right", (-y, -roll))):
        s, gap = _side_gaps(table, sy, sroll)
        tread, flange = gap[s > split + 1e-9].min(), gap[s <= split + 1e-9].min()
        tread_minima.append(tread)
        expected = row["zone_gap"].sel(side=side)
        assert float(expected.sel(zone="tread")) == 0.0
        if not np.isfinite(flange):
            assert float(expected.sel(zone="flange")) == ZONE_GAP_OFF_RAIL
        elif float(row["zone_at_edge"].sel(side=side, zone="flange")) == 0.0:
            gap_flange = float(expected.sel(zone="flange"))
            assert gap_flange == pytest.approx(flange - tread, abs=1e-6 + 3e-3 * abs(gap_flange)), side
            compared += 1
    if not row["zone_at_edge"].sel(zone="tread").values.any():  # true tread minima on both sides
        assert tread_minima[0] == pytest.approx(tread_minima[1], abs=1e-6)
    assert compared == (1 if abs(y_mm) >= 6.2 else 0)  # the flange is on its flank beyond the two-point contact


def test_with_one_tread_contact_the_base_is_the_rigid_contact_and_the_flange_comes_in_continuously(table):
    """Where each wheel touches on its tread only (|y| <= 5.7 mm, the flange zones clear of the rail), the base
    configuration is the rigid contact's (roll and height to 1e-9). The flange zone's gap falls continuously through
    0 within 2 mm of the rail (no step over 0.33 mm per 0.1 mm step, the 70 deg flank's tan(70 deg) * 0.1 mm = 0.27
    mm plus the rise of the base) at the two-point contact, where the rigid contact's point jumps to the flange."""
    ys = table["lateral_displacement"].values
    single = np.abs(ys) <= 5.7e-3
    np.testing.assert_allclose(table["zone_base_roll"].values[single], table["wheelset_roll"].values[single],
                               rtol=0, atol=1e-9)
    np.testing.assert_allclose(table["zone_base_height"].values[single],
                               table["vertical_displacement"].values[single], rtol=0, atol=1e-9)
    flange = table["zone_gap"].sel(side="left", zone="flange").values
    near = (ys > 2e-3) & (np.abs(flange) < 2e-3)  # within 2 mm of the rail: where a force can arise
    assert near.sum() > 10 and np.max(np.abs(np.diff(flange[near]))) < 0.33e-3
    crossing = ys[near][np.argmax(flange[near] < 0)]  # the first y with the flange into the rail
    s = table["wheel_contact_lateral"].sel(side="left").values
    jump = ys[1:][(np.abs(np.diff(s)) > 2e-3) & (ys[1:] > 5e-3)][0]
    assert abs(crossing - jump) <= 0.1e-3 + 1e-12
    # beyond it the flange zone's point is on the flank (contact angle above 60 deg)
    angle = table["zone_contact_angle"].sel(side="left", zone="flange").values
    assert np.all(angle[(ys > crossing) & (ys < crossing + 0.5e-3)] > math.radians(60))


@pytest.fixture(scope="module")
def rig():
    return Model.load("wheelset_rig")


@pytest.mark.parametrize("y_mm", (2.0, 4.0, 6.15))
def test_the_normal_contact_is_conservative_in_height_and_roll(rig, y_mm):
    """The wheelset pressed 0.1 mm into the rails at y (on the treads at 2 and 4 mm, contact angles 4.6 and 6 deg;
    tread and flange together at 6.15 mm; centred, the two wheels' terms cancel): with the creep switched off (kappa
    = 1e-9) the stiffness of the contact forces in (z, roll) is symmetric, d Q_roll / d z = d Q_z / d roll, to 1e-6:
    the interference's roll lever l - s r tan(gamma) is the force's moment arm (a lever l alone leaves them 1 - l /
    (l - s r tan(gamma)) apart, 9 % at 4 mm and a factor at the flange)."""
    params = Parameters.load("hx_locomotive").replace(creep_reduction_factor=1e-9)
    p = rig.parameter_vector(params)
    entry = rig.lookup_tables[0]
    values = np.asarray(rig.lookup("contact_geometry").values).reshape(entry["samples"], -1)
    grid = entry["start"] + entry["spacing"] * np.arange(entry["samples"])
    base = {c: float(np.interp(y_mm * 1e-3, grid, values[:, entry["channels"].index(c)]))
            for c in ("wheelset_roll", "wheelset_height", "flange_contact_gap_left")}
    names = rig.state_names
    q = np.zeros(rig.n)
    q[names.index("wheelset_y")] = y_mm * 1e-3
    q[names.index("wheelset_roll")] = base["wheelset_roll"]
    q[names.index("wheelset_z")] = base["wheelset_height"] - 1e-4
    v = np.zeros(rig.n)
    out = rig.outputs(q, v, 0.0, params)
    assert out["normal_force_left"] > 1e4 and out["normal_force_right"] > 1e4
    if y_mm > 6:
        assert base["flange_contact_gap_left"] < 0 and out["flange_normal_force_left"] > 1e4
    d_q, _ = linearisation.jacobians(rig, q, v, 0.0, p)
    z, roll = names.index("wheelset_z"), names.index("wheelset_roll")
    k_roll_z = np.asarray(d_q)[roll, z] * params["wheelset_roll_inertia"]
    k_z_roll = np.asarray(d_q)[z, roll] * params["wheelset_mass"]
    assert abs(k_roll_z) > 1e6
    assert k_roll_z == pytest.approx(k_z_roll, rel=1e-6)
