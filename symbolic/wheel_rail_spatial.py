"""Spatial wheel-rail contact: normal force along the contact normal, creep forces in the contact plane, from
contact-geometry tables read at the wheelset's lateral displacement (docs/model/wheel-rail.md#spatial-contact).

Geometry. The runtime computes, from the wheel and rail profiles, the rigid contact of the wheelset on the track
as functions of its lateral displacement y relative to the track (runtime.contact_geometry): the wheelset's roll
phi_0(y) and centre height z_0(y) on its treads, and per wheel s (left s = +1 at y > 0, right s = -1) and zone
the rolling radius r_s = R_w + Delta r_s(y), the contact angle gamma_s(y) (in the side's outward frame, +
towards the flange), the contact point's lateral position y_c,s(y) (track frame) and Hertz's constant G_s(y).
They reach the equations as a :class:`~tmdyn.symbolic.system.LookupTable` (CONTACT_CHANNELS) read by linear
interpolation, so a new profile pair needs no regeneration.

Two-point contact: each wheel's profile has a tread zone and a flange zone, each with its own point, the
minimum of the gap in that zone (searched apart, as multibody codes do for tread and flange contact, e.g.
Pombo, Ambrosio and Silva, VSD 45, 2007); the table gives both, and each is an elastic contact of its own, so
that tread and flange share the load where both touch and nothing jumps when the flange comes in
(docs/model/contact-geometry.md#two-point-contact).

Normal contact (elastic, Zhai 2020, Ch. 2), in the track plane under the wheelset (the plane through the two
rails' irregular tops, rolled by theta = (z_L - z_R) / (2 b); level on smooth track): the table's
base configuration at y has both wheels on their treads; the zone's point lies g_s (the table's gap: 0 for the
tread, negative where the flange overlaps the rail) plus

    d_s = (h - z_0) + (l_s - s r_s tan(gamma_s)) (phi_r - phi_0)

above the rail, h and phi_r the wheelset's centre height and roll over the plane (l_s = y_c,s - y the
point's lever from the wheelset centre; a roll lifts the point by l_s and moves it by r_s across the rail's
slope tan(gamma_s)), the rail top w_s (its elastic deflection) above its own, so the vertical interference
and the normal approach are

    delta_z,s = w_s - d_s - g_s,   delta_n,s = delta_z,s cos(gamma_s),   N_s = (max(delta_n,s, 0) / G_s)^(3/2);

the roll lever l_s - s r_s tan(gamma_s) is the one the force's moment has (F_z l_s + F_y r_s), so the contact
is conservative. The table is read at y = the wheelset's lateral displacement relative to the rail plus
R_w theta (its centre stands R_w above the rolled plane), and the forces are turned by theta into the track
frame (docs/model/wheel-rail.md#track-plane).

Creep (Kalker's linear theory, Kalker 1990, with the Shen-Hedrick-Elkins saturation, VSD 12, 1983; the law of
runtime.creep): in the contact frame (x rolling, t = (0, cos gamma, s sin gamma) lateral in the contact plane,
n = (0, -s sin gamma, cos gamma) the normal into the wheel), with v the slip velocity of the wheel's contact point
over the rail (track frame) and Omega the wheel's spin,

    xi_x = v_x / V,   xi_y = (v_y cos gamma + s v_z sin gamma) / V,   phi = (psi_dot cos gamma - s Omega sin gamma) / V

    F_x' = -f11 xi_x,   F_y' = -f22 xi_y - f23 phi,   f11 = c11 N^(2/3),  f22 = c22 N^(2/3),  f23 = c23 N

(the factors c_ij from the table: Kalker's coefficients on Hertz's ellipse, whose semi-axes grow as N^(1/3);
N^(2/3) = max(delta_n, 0) / G, so no fractional power of N enters the derivatives), times kappa, the creep
reduction factor, and both scaled by eps(beta)/beta, beta = |F'| / (mu N). The spin moment M_z is left out
(small against the forces' moments about the wheelset centre). The force on the wheel, track frame:

    F_x = T_x,   F_y = -s N sin(gamma) + T_y cos(gamma),   F_z = N cos(gamma) + s T_y sin(gamma).
"""
from __future__ import annotations

from typing import NamedTuple

import sympy as sp

from .law import Law, ports
from .quantities import Port, bounded
from .system import Interaction, Load, LookupTable, Output
from .wheel_rail import FRICTION, TINY_LOAD, saturation_ratio

CREEP_REDUCTION = bounded("creep_reduction_factor", "1",
                          "Factor kappa on Kalker's creep coefficients (1: Kalker's theory on clean, dry rail)",
                          0.0, 1.0, lower_open=True)
PARAMETERS = (CREEP_REDUCTION,)

TINY_FORCE = sp.Float(1e-3)  # N: |F'| = sqrt(F_x'^2 + F_y'^2 + TINY_FORCE^2), smooth at zero creepage

SIDES = {"left": 1, "right": -1}
ZONES = {"tread": "", "flange": "flange_"}  # zone -> the prefix of its channels (runtime.contact_lookup)
SIDE_CHANNELS = (("contact_gap", "m", "the zone's gap over the treads' in the base configuration"),
                 ("rolling_radius_increase", "m", "r_s - r0: rolling radius over the profile's nominal"),
                 ("contact_angle", "rad", "contact angle gamma_s, + towards the flange"),
                 ("contact_lateral", "m", "lateral position of the contact point from the track centre line"),
                 ("hertz_constant", "m/N^(2/3)", "Hertz's G_s in N = (delta_n / G_s)^(3/2)"),
                 ("longitudinal_creep_factor", "N^(1/3)", "c11 = f11 / N^(2/3)"),
                 ("lateral_creep_factor", "N^(1/3)", "c22 = f22 / N^(2/3)"),
                 ("spin_creep_factor", "m", "c23 = f23 / N"))
WHEELSET_CHANNELS = (("wheelset_roll", "rad", "roll phi_0 of the wheelset on its treads, + left wheel up"),
                     ("wheelset_height", "m", "centre height z_0 of the wheelset on its treads over the "
                                              "centred one"))
CONTACT_CHANNELS = tuple(f"{prefix}{name}_{side}" for side in SIDES for prefix in ZONES.values()
                         for name, _, _ in SIDE_CHANNELS) + tuple(name for name, _, _ in WHEELSET_CHANNELS)
CONTACT_CHANNEL_UNITS = tuple(unit for _ in SIDES for _ in ZONES for _, unit, _ in SIDE_CHANNELS) + tuple(
    unit for _, unit, _ in WHEELSET_CHANNELS)

# the grid of the contact table (structural): the lateral displacement y relative to the track
CONTACT_TABLE_HALF_RANGE = 12e-3  # m: beyond the flange contact of S1002 on 60E1 (6 mm)
CONTACT_TABLE_SPACING = 0.1e-3  # m


def contact_lookup_table() -> LookupTable:
    """The contact-geometry table of the wheelsets (readings are registered by :func:`wheel_contact`)."""
    samples = int(round(2 * CONTACT_TABLE_HALF_RANGE / CONTACT_TABLE_SPACING)) + 1
    return LookupTable("contact_geometry",
                       "Rigid contact geometry of a wheelset on the track over its lateral displacement relative "
                       "to the track, from the wheel and rail profiles (runtime.contact_lookup)",
                       "m", CONTACT_CHANNELS, CONTACT_CHANNEL_UNITS, samples, -CONTACT_TABLE_HALF_RANGE,
                       CONTACT_TABLE_SPACING, {})


def table_range_output(name: str, lateral_displacement, description: str) -> Output:
    """The table's argument as an output whose limit is the table's range: a run stops, and a steady state is
    refused, when a wheelset leaves it (climbs its flange, or derails)."""
    return Output(name, "m", description, lateral_displacement, limit=CONTACT_TABLE_HALF_RANGE,
                  limit_reason="the wheelset left the contact table: climbing its flange or derailed")


HERTZ_EXPONENT = sp.Float(1.5)  # a Float, not 3/2: the translation is then one pow, whose derivative 1.5 x^0.5 is
# 0 where the contact opens (x = max(delta, 0) = 0); a half-integer power goes through a square root, whose chain
# rule gives 0 * inf = NaN there (AD Jacobians of a wheel off its rail)


def hertz_force(approach, hertz_constant):
    """N = (max(delta_n, 0) / G)^(3/2)."""
    return (sp.Max(approach, 0) / hertz_constant) ** HERTZ_EXPONENT


def hertz_energy_smooth(approach, hertz_constant):
    """V = (2/5) max(delta_n, 0)^(5/2) / G^(3/2), dV/d delta_n = N (the same pow form)."""
    return sp.Rational(2, 5) * sp.Max(approach, 0) ** (HERTZ_EXPONENT + 1) / hertz_constant ** HERTZ_EXPONENT


def normal_approach(vertical_interference, contact_angle):
    """delta_n = delta_z cos(gamma)."""
    return vertical_interference * sp.cos(contact_angle)


def contact_force_on_wheel(side_sign, normal_force, contact_angle, lateral_creep_force):
    """(F_y, F_z) on the wheel, track frame: the normal force and the lateral creep force turned by gamma."""
    s, c = sp.sin(contact_angle), sp.cos(contact_angle)
    return (-side_sign * normal_force * s + lateral_creep_force * c,
            normal_force * c + side_sign * lateral_creep_force * s)


def turned_by(angle, force_y, force_z):
    """(F_y, F_z) of the track plane rolled by ``angle`` in the track frame (small angle: the plane's normal
    leans by -angle in y)."""
    return force_y - angle * force_z, force_z + angle * force_y


def creepages(side_sign, slip_velocity, yaw_rate, spin_rate, contact_angle, running_speed):
    """(xi_x, xi_y, phi): the slip velocity (v_x, v_y, v_z, track frame) on the contact frame, over V."""
    v_x, v_y, v_z = slip_velocity
    s, c = sp.sin(contact_angle), sp.cos(contact_angle)
    return (v_x / running_speed, (v_y * c + side_sign * v_z * s) / running_speed,
            (yaw_rate * c - side_sign * spin_rate * s) / running_speed)


def saturated_creep_forces(xi, factors, approach, hertz_constant, normal_force, friction, reduction):
    """(T_x, T_y): Kalker's linear forces with f11, f22 = kappa c N^(2/3), f23 = kappa c23 N, scaled by SHE."""
    xi_x, xi_y, spin = xi
    c11, c22, c23 = factors
    load_23 = sp.Max(approach, 0) / hertz_constant  # N^(2/3)
    f_x = -reduction * c11 * load_23 * xi_x
    f_y = -reduction * (c22 * load_23 * xi_y + c23 * normal_force * spin)
    beta = sp.sqrt(f_x ** 2 + f_y ** 2 + TINY_FORCE ** 2) / (friction * normal_force + TINY_LOAD)
    ratio = saturation_ratio(beta)
    return f_x * ratio, f_y * ratio


def spatial_contact_law() -> Law:
    inputs = (Port("side_sign", "1", "+1 for the left wheel, -1 for the right"),
              Port("vertical_interference", "m", "delta_z: the rail's rise over the wheel's at the contact"),
              Port("contact_angle", "rad", "gamma, + towards the flange"),
              Port("hertz_constant", "m/N^(2/3)", "G in N = (delta_n / G)^(3/2)"),
              Port("slip_velocity_x", "m/s", "Slip velocity of the wheel's contact point over the rail, x"),
              Port("slip_velocity_y", "m/s", "... y (track frame)"),
              Port("slip_velocity_z", "m/s", "... z (track frame)"),
              Port("yaw_rate", "rad/s", "Yaw rate of the wheelset"),
              Port("spin_rate", "rad/s", "Spin of the wheel about its axle"),
              Port("running_speed", "m/s", "Running speed V"),
              Port("longitudinal_creep_factor", "N^(1/3)", "c11 = f11 / N^(2/3)"),
              Port("lateral_creep_factor", "N^(1/3)", "c22 = f22 / N^(2/3)"),
              Port("spin_creep_factor", "m", "c23 = f23 / N"),
              Port("track_roll", "rad", "theta: roll of the track plane the geometry is in, + left rail up"),
              *ports([FRICTION, CREEP_REDUCTION]))
    outputs = (Port("normal_force", "N", "Normal force N along the contact normal"),
               Port("force_x", "N", "Force on the wheel, x"),
               Port("force_y", "N", "Force on the wheel, y (track frame)"),
               Port("force_z", "N", "Force on the wheel, z (track frame): the vertical wheel load"),
               Port("creepage_longitudinal", "1", "xi_x"),
               Port("creepage_lateral", "1", "xi_y, in the contact plane"),
               Port("creepage_spin", "1/m", "phi"),
               Port("creep_force_longitudinal", "N", "T_x"),
               Port("creep_force_lateral", "N", "T_y, in the contact plane"),
               Port("compression", "m", "Normal approach delta_n (negative: loss of contact)"),
               Port("potential_energy", "J", "Hertzian strain energy"))

    def build(v):
        sign, gamma, g = v["side_sign"], v["contact_angle"], v["hertz_constant"]
        approach = normal_approach(v["vertical_interference"], gamma)
        normal = hertz_force(approach, g)
        xi = creepages(sign, (v["slip_velocity_x"], v["slip_velocity_y"], v["slip_velocity_z"]), v["yaw_rate"],
                       v["spin_rate"], gamma, v["running_speed"])
        t_x, t_y = saturated_creep_forces(
            xi, (v["longitudinal_creep_factor"], v["lateral_creep_factor"], v["spin_creep_factor"]), approach, g,
            normal, v[FRICTION.name], v[CREEP_REDUCTION.name])
        f_y, f_z = turned_by(v["track_roll"], *contact_force_on_wheel(sign, normal, gamma, t_y))
        return {"normal_force": normal, "force_x": t_x, "force_y": f_y, "force_z": f_z,
                "creepage_longitudinal": xi[0], "creepage_lateral": xi[1], "creepage_spin": xi[2],
                "creep_force_longitudinal": t_x, "creep_force_lateral": t_y, "compression": approach,
                "potential_energy": hertz_energy_smooth(approach, g)}

    return Law("wheel_rail_spatial_contact",
               "N = (max(delta_z cos gamma, 0)/G)^(3/2) on the contact normal; Kalker's linear creep (f11, f22, f23) "
               "with Shen-Hedrick-Elkins saturation in the contact plane (docs/model/wheel-rail.md#spatial-contact)",
               inputs, outputs, build)


class WheelContact(NamedTuple):
    """One wheel's contacts: ``interactions`` and ``readings`` (its table readings by channel name) by zone."""

    interactions: dict
    readings: dict


def wheel_contact(name: str, law: Law, axle, side: str, table: LookupTable, *, lateral_displacement, roll,
                  height=None, track_roll=0, rail_rise=0, rail_velocity=(0, 0, 0), nominal_radius,
                  running_speed, rail_loads=()) -> WheelContact:
    """The contacts of one wheel of ``axle`` (a spatial RigidBody with y, z, roll, pitch, yaw), its tread and
    its flange zone, as Interactions named ``<name>`` and ``<name>_flange``.

    In the track plane under the wheelset (rolled by ``track_roll`` theta; level, rigid track by default):
    ``lateral_displacement`` the wheelset's relative to the rail (the table's argument), ``roll`` and ``height``
    its roll and centre height over the plane (the height defaults to the wheelset's z); ``rail_rise`` the rail
    top's elastic rise in it under the wheel; the contact forces are turned by theta into the track frame.
    ``rail_velocity``: the rail's material velocity at the contact (track frame); ``nominal_radius``: R_w, the
    radius the nominal spin V / R_w refers to; ``rail_loads``: the reactions on the track (Loads with sign -1),
    added to each zone's interaction.
    """
    sign = SIDES[side]
    height = axle.q("z") if height is None else height
    base = {ch: table.reading(ch, lateral_displacement, name) for ch, _, _ in WHEELSET_CHANNELS}
    interactions, readings = {}, {}
    for zone, prefix in ZONES.items():
        tag = name if zone == "tread" else f"{name}_{zone}"
        read = {ch: table.reading(f"{prefix}{ch}_{side}", lateral_displacement, tag) for ch, _, _ in SIDE_CHANNELS}
        read.update(base)
        inputs, point = _zone_inputs(sign, axle, read, lateral_displacement, roll, height, rail_rise,
                                     rail_velocity, nominal_radius, running_speed)
        inputs["track_roll"] = sp.sympify(track_roll)
        interactions[zone] = Interaction(tag, law, inputs, (Load(axle, point, +1, force_y="force_y"),
                                                            *rail_loads), {})
        readings[zone] = read
    return WheelContact(interactions, readings)


def _zone_inputs(sign, axle, read, lateral_displacement, roll, height, rail_rise, rail_velocity, nominal_radius,
                 running_speed):
    """The contact law's inputs for one zone's point, and the point (wheelset frame)."""
    radius = nominal_radius + read["rolling_radius_increase"]
    lever = read["contact_lateral"] - lateral_displacement
    point = (0, lever, -radius)
    gamma = read["contact_angle"]
    roll_lever = lever - sign * radius * sp.tan(gamma)
    wheel_rise = (height - read["wheelset_height"]) + roll_lever * (roll - read["wheelset_roll"])
    spin = running_speed / nominal_radius + axle.q_dot("pitch")
    rate_x, rate_z = axle.point_displacement(point, rates=True)
    slip = (running_speed * (1 - radius / nominal_radius) + rate_x - rail_velocity[0],
            axle.lateral_displacement(point, rates=True) - running_speed * radius / nominal_radius * axle.q("yaw")
            - rail_velocity[1],
            rate_z - rail_velocity[2])
    inputs = {"side_sign": sp.Integer(sign),
              "vertical_interference": rail_rise - wheel_rise - read["contact_gap"],
              "contact_angle": gamma, "hertz_constant": read["hertz_constant"],
              "slip_velocity_x": slip[0], "slip_velocity_y": slip[1], "slip_velocity_z": slip[2],
              "yaw_rate": axle.q_dot("yaw"), "spin_rate": spin, "running_speed": running_speed,
              "longitudinal_creep_factor": read["longitudinal_creep_factor"],
              "lateral_creep_factor": read["lateral_creep_factor"],
              "spin_creep_factor": read["spin_creep_factor"],
              FRICTION.name: FRICTION.symbol, CREEP_REDUCTION.name: CREEP_REDUCTION.symbol}
    return inputs, point
