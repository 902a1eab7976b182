"""Elastic cylindrical roller bearing: the pieces of the paper's flexible model (FM).

Small pure sympy functions for the elastic terms that the rigid-ring model in
:mod:`tmdyn.symbolic.bearing` leaves out:

* Hertz line contact (effective modulus, equivalent radii, half-width,
  maximum pressure; compression by the paper's Eq. 4, inner form) and the
  tangent stiffness of Palmgren's load-deflection law;
* EHL central film thickness (paper Eq. 12 = 4/3 x Dowson-Higginson minimum),
  entrainment speed and the film stiffness;
* centrifugal growth of the inner ring (rotating annular disc; paper Eqs. 9-10)
  and of a roller (paper Eq. 5, centrifugal term);
* ring distortion W (K0 + K1 cos psi + K2 cos 2 psi) (paper Eq. 11) with the
  thin-ring K2;
* roller body stiffness from the roller distortion (paper Eq. 6);
* the series equivalent stiffness K_er (paper Eq. 13) and the per-roller
  approach delta_ioj (paper Eq. 24, docs/model/bearings.md#elastic-bearing);
* the roller centrifugal force on the outer contact (paper Eq. 22).

Sources: Liu, Chen, Ning, Wang & Zhai, CJME 35:90 (2022), Eqs. 4-13, 22-24
("paper"); ``docs/model/bearings.md``, ``docs/parameters.md#bearing-geometry`` (Harris & Kotzalas, *Rolling
Bearing Analysis*; Hamrock, *Fundamentals of Fluid Film Lubrication*;
Dowson & Higginson; Timoshenko & Goodier). All quantities SI. Load-dependent
formulas assume a loaded contact, Q > 0.

Two laws: :func:`roller_stiffness_law` ("roller_stiffness") and
:func:`film_thickness_law` ("film_thickness").
"""
from __future__ import annotations

import sympy as sp

from .bearing import PALMGREN, bearing_parameters, cage_angular_speed, roller_centrifugal_force
from .law import Law, ports
from .quantities import Parameter, Port, Relation, bounded, positive

# --- parameters ---------------------------------------------------------------------------

YOUNGS_MODULUS = positive("bearing_youngs_modulus", "Pa",
                          "Young's modulus E of the bearing steel (rings and rollers)")
POISSON_RATIO = bounded("bearing_poisson_ratio", "1",
                        "Poisson's ratio nu of the bearing steel (rings and rollers)",
                        lower=0.0, upper=0.5, upper_open=True)
STEEL_DENSITY = positive("bearing_steel_density", "kg/m^3",
                         "Density rho of the bearing steel (rings and rollers)")
LUBRICANT_VISCOSITY = positive("lubricant_viscosity", "Pa*s",
                               "Dynamic viscosity eta0 of the lubricant at ambient pressure, "
                               "operating temperature")
LUBRICANT_PRESSURE_VISCOSITY = positive("lubricant_pressure_viscosity", "1/Pa",
                                        "Pressure-viscosity coefficient alpha of the lubricant "
                                        "(Barus, eta = eta0 exp(alpha p))")
ROLLER_SHEAR_FORM_FACTOR = positive("roller_shear_form_factor", "1",
                                    "Shear form factor zeta of the roller cross-section in the "
                                    "roller distortion (paper Eq. 6); 10/9 for a solid circle")

MATERIAL_PARAMETERS = (YOUNGS_MODULUS, POISSON_RATIO, STEEL_DENSITY, ROLLER_SHEAR_FORM_FACTOR)
LUBRICANT_PARAMETERS = (LUBRICANT_VISCOSITY, LUBRICANT_PRESSURE_VISCOSITY)


def elasticity_parameters(end: str) -> dict[str, Parameter]:
    """Per-bearing parameters of the elastic model at ``end`` ('db' or 'ndb').

    Ring distortion coefficients of paper Eq. 11, delta_d = W (K0 + K1 cos psi
    + K2 cos 2 psi), for the inner and the outer ring; the inner-ring bore sets
    the inner ring's centrifugal growth (its outer radius is the raceway,
    (d_m - D_w)/2, NU/NJ type).
    """
    label = {"db": "drive-end bearing", "ndb": "non-drive-end bearing"}[end]
    out = {"inner_ring_bore_diameter": positive(
        f"inner_ring_bore_diameter_{end}", "m", f"Bore diameter d of the inner ring, {label}", upper=5.0)}
    for ring in ("inner", "outer"):
        for k, what in ((0, "uniform"), (1, "first-harmonic"), (2, "second-harmonic (ovalisation)")):
            name = f"{ring}_ring_distortion_k{k}_{end}"
            desc = (f"Ring distortion coefficient K{k} ({what} term of paper Eq. 11), "
                    f"{ring} ring, {label}: radial distortion per unit roller load")
            out[f"{ring}_ring_distortion_k{k}"] = (
                bounded(name, "m/N", desc, lower=0.0, upper=1e-6) if k == 2
                else bounded(name, "m/N", desc, lower=-1e-6, upper=1e-6))
    return out


def elasticity_relations(end: str) -> list[Relation]:
    p = elasticity_parameters(end)
    b = bearing_parameters(end)
    return [Relation(p["inner_ring_bore_diameter"].name, "<", b["pitch_diameter"].name,
                     "the inner-ring bore lies inside the pitch circle")]


# --- Hertz line contact (docs/model/bearings.md#hertz-line-contact; paper Eq. 4) --------------------------------------

def effective_modulus(youngs_modulus, poisson_ratio, youngs_modulus_2=None, poisson_ratio_2=None):
    """E' = 2 / [(1 - nu1^2)/E1 + (1 - nu2^2)/E2]; = E/(1 - nu^2) steel on steel
    (docs/model/bearings.md#hertz-line-contact)."""
    e2 = youngs_modulus if youngs_modulus_2 is None else youngs_modulus_2
    n2 = poisson_ratio if poisson_ratio_2 is None else poisson_ratio_2
    return 2 / ((1 - poisson_ratio ** 2) / youngs_modulus + (1 - n2 ** 2) / e2)


def diameter_ratio(roller_diameter, pitch_diameter):
    """gamma = D_w / d_m (docs/model/bearings.md#cage-kinematics)."""
    return roller_diameter / pitch_diameter


def equivalent_radius_inner(roller_diameter, pitch_diameter):
    """R_x,i from 1/R_x = 2/D_w + 2/(d_m - D_w): R_x,i = D_w (d_m - D_w) / (2 d_m)
    (docs/model/bearings.md#hertz-line-contact)."""
    return roller_diameter * (pitch_diameter - roller_diameter) / (2 * pitch_diameter)


def equivalent_radius_outer(roller_diameter, pitch_diameter):
    """R_x,o from 1/R_x = 2/D_w - 2/(d_m + D_w): R_x,o = D_w (d_m + D_w) / (2 d_m)
    (docs/model/bearings.md#hertz-line-contact)."""
    return roller_diameter * (pitch_diameter + roller_diameter) / (2 * pitch_diameter)


def hertz_half_width(load, equivalent_radius, roller_length, effective_modulus):
    """b = sqrt(8 Q R_x / (pi l E')), Hertz line contact (docs/model/bearings.md#hertz-line-contact; Harris,
    Hamrock)."""
    return sp.sqrt(8 * load * equivalent_radius / (sp.pi * roller_length * effective_modulus))


def hertz_max_pressure(load, roller_length, half_width):
    """p_max = 2 Q / (pi l b), Hertz line contact (docs/model/bearings.md#hertz-line-contact)."""
    return 2 * load / (sp.pi * roller_length * half_width)


def hertz_compression_inner(load, roller_length, youngs_modulus, poisson_ratio, race_radius, roller_radius,
                            half_width):
    """delta_ci = (2 Q (1 - nu^2) / (pi l E)) [ln(4 R_i R_r / b^2) + 0.814] (paper Eq. 4, inner form).

    The paper's E_e is read as the steel's Young's modulus E, the factor
    (1 - nu^2) being written out: so read, it is 2 % above Palmgren at the DB
    load of docs/model/bearings.md#worked-numbers (with E' it would be 9 % smaller, 7 % below
    Palmgren). R_i = (d_m - D_w)/2
    is the inner raceway radius, R_r = D_w/2. The outer-race form of Eq. 4 is
    garbled in the paper (docs/model/bearings.md#hertz-line-contact); use Palmgren there.
    """
    return (2 * load * (1 - poisson_ratio ** 2) / (sp.pi * roller_length * youngs_modulus)
            * (sp.log(4 * race_radius * roller_radius / half_width ** 2) + sp.Float(0.814)))


def palmgren_contact_constant(palmgren_coefficient, roller_length):
    """K_c = C l^(8/9) of ONE roller-race contact, Q = K_c delta^(10/9) (docs/model/bearings.md#palmgren-line-contact).

    ``bearing.roller_contact_constant`` is the same law for the two contacts in
    series, K_c / 2^(10/9).
    """
    return palmgren_coefficient * roller_length ** sp.Rational(8, 9)


def palmgren_deflection(load, contact_constant):
    """delta = (Q / K)^(9/10), the inverse of Q = K delta^(10/9) (docs/model/bearings.md#palmgren-line-contact)."""
    return (load / contact_constant) ** sp.Rational(9, 10)


def palmgren_tangent_stiffness(contact_constant, deflection):
    """K_cr = dQ/d delta = (10/9) K delta^(1/9) (docs/model/bearings.md#palmgren-line-contact)."""
    return sp.Rational(10, 9) * contact_constant * deflection ** sp.Rational(1, 9)


def palmgren_tangent_stiffness_at_load(load, contact_constant):
    """K_cr at load Q: (10/9) K^(9/10) Q^(1/10) = (10/9) Q / delta."""
    return palmgren_tangent_stiffness(contact_constant, palmgren_deflection(load, contact_constant))


def series_stiffness(*stiffnesses):
    """(sum 1/K_k)^-1, springs in series (paper Eq. 13)."""
    return 1 / sum(1 / k for k in stiffnesses)


def roller_contact_stiffness(inner_load, outer_load, contact_constant):
    """K_cr of one roller between the races: the tangent Palmgren stiffnesses of the
    inner contact (load N_i) and of the outer contact (load N_o) in series.

    For N_i = N_o this is (10/9) K delta^(1/9) with K = K_c/2^(10/9) and delta the
    total approach (docs/model/bearings.md#palmgren-line-contact).
    """
    return series_stiffness(palmgren_tangent_stiffness_at_load(inner_load, contact_constant),
                            palmgren_tangent_stiffness_at_load(outer_load, contact_constant))


# --- kinematics and loads (docs/model/bearings.md#cage-kinematics; paper Eq. 22) ------------------------------------

def roller_spin_speed(inner_ring_speed, roller_diameter, pitch_diameter, outer_ring_speed=0):
    """omega_R = (d_m / (2 D_w)) (1 - gamma^2) |omega_i - omega_o| (docs/model/bearings.md#cage-kinematics, Harris)."""
    gamma = diameter_ratio(roller_diameter, pitch_diameter)
    return pitch_diameter / (2 * roller_diameter) * (1 - gamma ** 2) * sp.Abs(inner_ring_speed - outer_ring_speed)


def entrainment_speed(inner_ring_speed, roller_diameter, pitch_diameter, outer_ring_speed=0):
    """u = (d_m / 4) (1 - gamma^2) |omega_i - omega_o|, mean rolling speed of roller and race
    (docs/model/bearings.md#ehl-film; the paper's mu in Eq. 12). Same at the inner and the outer contact."""
    gamma = diameter_ratio(roller_diameter, pitch_diameter)
    return pitch_diameter / 4 * (1 - gamma ** 2) * sp.Abs(inner_ring_speed - outer_ring_speed)


def roller_outer_load(inner_load, roller_mass, inner_ring_speed, roller_diameter, pitch_diameter):
    """N_o = N_i + m_r omega_c^2 d_m/2, the roller centrifugal force on the outer contact (paper Eq. 22)."""
    cage = cage_angular_speed(inner_ring_speed, roller_diameter, pitch_diameter)
    return inner_load + roller_centrifugal_force(roller_mass, cage, pitch_diameter)


# --- EHL film (docs/model/bearings.md#ehl-film; paper Eq. 12) ------------------------------------------------

DOWSON_HIGGINSON_MINIMUM = sp.Float(2.65)
PAPER_CENTRAL_COEFFICIENT = sp.Float(3.533)


def dowson_higginson_minimum_film(load, speed, equivalent_radius, roller_length, effective_modulus,
                                  viscosity, pressure_viscosity):
    """h_min = 2.65 R U^0.70 G^0.54 W^-0.13, U = eta0 u/(E' R), G = alpha E', W = Q/(E' R l)
    (Dowson-Higginson line contact; docs/model/bearings.md#ehl-film)."""
    u_dimless = viscosity * speed / (effective_modulus * equivalent_radius)
    g_dimless = pressure_viscosity * effective_modulus
    w_dimless = load / (effective_modulus * equivalent_radius * roller_length)
    return (DOWSON_HIGGINSON_MINIMUM * equivalent_radius * u_dimless ** sp.Float(0.70)
            * g_dimless ** sp.Float(0.54) * w_dimless ** sp.Float(-0.13))


def central_film_thickness(load, speed, equivalent_radius, roller_length, effective_modulus,
                           viscosity, pressure_viscosity):
    """h_c = 3.533 l^0.13 R^0.43 alpha^0.54 (eta0 u)^0.70 / (E'^0.03 Q^0.13) (paper Eq. 12).

    3.533 = (4/3) 2.65: the paper's central film is 4/3 of the Dowson-Higginson
    minimum film, with the same exponents (docs/model/bearings.md#ehl-film [D]).
    """
    return (PAPER_CENTRAL_COEFFICIENT * roller_length ** sp.Float(0.13) * equivalent_radius ** sp.Float(0.43)
            * pressure_viscosity ** sp.Float(0.54) * (viscosity * speed) ** sp.Float(0.70)
            / (effective_modulus ** sp.Float(0.03) * load ** sp.Float(0.13)))


def film_compliance(load, film_thickness):
    """-dh/dQ = 0.13 h / Q, from h proportional to Q^-0.13 (docs/model/bearings.md#ehl-film [D]); zero without film."""
    return sp.Float(0.13) * film_thickness / load


def film_stiffness(load, film_thickness):
    """K_cf = Q / (0.13 h) (docs/model/bearings.md#ehl-film [D])."""
    return 1 / film_compliance(load, film_thickness)


# --- centrifugal expansion (docs/model/bearings.md#ring-growth; paper Eqs. 5, 9, 10) ----------------------------

def annular_disc_radial_displacement(radius, bore_radius, outer_radius, speed, youngs_modulus, poisson_ratio,
                                     density):
    """u(r) = (rho w^2 / (8 E)) [(1-nu)(3+nu)(a^2+b^2) r + (1+nu)(3+nu) a^2 b^2 / r - (1-nu^2) r^3],
    rotating annular disc, plane stress, bore a, outer radius b (docs/model/bearings.md#ring-growth; Timoshenko &
    Goodier)."""
    a, b, r, nu = bore_radius, outer_radius, radius, poisson_ratio
    return (density * speed ** 2 / (8 * youngs_modulus)
            * ((1 - nu) * (3 + nu) * (a ** 2 + b ** 2) * r + (1 + nu) * (3 + nu) * a ** 2 * b ** 2 / r
               - (1 - nu ** 2) * r ** 3))


def inner_ring_radial_growth(inner_ring_speed, bore_diameter, raceway_diameter, youngs_modulus, poisson_ratio,
                             density):
    """Radial growth u(b) of the inner raceway (outer face of the inner ring), rotating disc
    (docs/model/bearings.md#ring-growth)."""
    return annular_disc_radial_displacement(raceway_diameter / 2, bore_diameter / 2, raceway_diameter / 2,
                                            inner_ring_speed, youngs_modulus, poisson_ratio, density)


def inner_ring_expansion(inner_ring_speed, bore_diameter, raceway_diameter, youngs_modulus, poisson_ratio,
                         density):
    """delta_ei = 2 u(b), the diametral expansion of paper Eq. 9 (docs/model/bearings.md#ring-growth), halved in
    Eqs. 7 and 24.

    The printed Eq. 9 is garbled (it carries R_i1^2 - R_o1^2); this is the
    rotating-disc solution it stands for.
    """
    return 2 * inner_ring_radial_growth(inner_ring_speed, bore_diameter, raceway_diameter, youngs_modulus,
                                        poisson_ratio, density)


def outer_ring_expansion(outer_ring_speed, raceway_diameter, outside_diameter, youngs_modulus, poisson_ratio,
                         density):
    """delta_eo = 2 u(a), diametral growth of the outer raceway (bore of the outer ring), paper Eq. 10.

    Zero for a fixed outer ring (omega_o = 0), the traction-motor case.
    """
    return 2 * annular_disc_radial_displacement(raceway_diameter / 2, raceway_diameter / 2, outside_diameter / 2,
                                                outer_ring_speed, youngs_modulus, poisson_ratio, density)


def roller_radial_growth(roller_spin_speed, roller_diameter, youngs_modulus, poisson_ratio, density):
    """u(R) = (1+nu)(1-2nu) rho w^2 R^3 / (4 E), spinning long solid cylinder (plane strain).

    Paper Eq. 5, centrifugal term: ((1+nu)(3-2nu)/(8E(1-nu))) rho w^2 R [(1-2nu)
    - (1-2nu)/(3-2nu)] R^2 simplifies to this; the paper's second (load) term
    is dimensionally garbled and left out. The plane-stress (thin disc) value
    is (1-nu) rho w^2 R^3/(4E) (docs/model/bearings.md#ring-growth), (1-nu)/((1+nu)(1-2nu)) = 1.35
    times larger. Both are nanometres for traction-motor rollers.
    """
    r = roller_diameter / 2
    return (1 + poisson_ratio) * (1 - 2 * poisson_ratio) * density * roller_spin_speed ** 2 * r ** 3 / (
        4 * youngs_modulus)


# --- ring distortion (docs/model/bearings.md#ring-distortion; paper Eq. 11) -----------------------------------------

def ring_distortion(load, relative_azimuth, k0, k1, k2):
    """delta_d = W (K0 + K1 cos psi + K2 cos 2 psi) (paper Eq. 11): radial distortion at angle psi
    from a single radial load W on the ring."""
    return load * (k0 + k1 * sp.cos(relative_azimuth) + k2 * sp.cos(2 * relative_azimuth))


def ring_distortion_superposed(loads, azimuths, index: int, k0, k1, k2):
    """delta_d(psi_j) = sum_k N_k (K0 + K1 cos(psi_j - psi_k) + K2 cos 2(psi_j - psi_k)).

    Paper Eq. 11 superposed over all roller loads (linear ring); one load gives Eq. 11.
    """
    return sum(ring_distortion(n, azimuths[index] - psi, k0, k1, k2) for n, psi in zip(loads, azimuths))


def ring_section_second_moment(width, thickness):
    """I = B h^3 / 12, rectangular ring section of width B and radial thickness h."""
    return width * thickness ** 3 / 12


def thin_ring_k2(mean_radius, second_moment, youngs_modulus):
    """K2 = R_m^3 / (9 pi E I): the cos 2 psi term of a free thin ring under a point load W
    balanced by a sinusoidal reaction, u = (W R_m^3/(pi E I)) sum_{k>=2} cos k psi/(k^2-1)^2
    (docs/model/bearings.md#thin-ring-k2 [D]). An upper bound for a ring in a housing; the parameter
    set's values are the finite-element fit of symbolic/ring_fe.py (docs/model/bearings.md#ring-fe)."""
    return mean_radius ** 3 / (9 * sp.pi * youngs_modulus * second_moment)


# --- roller body and the series stiffness (paper Eqs. 6, 13) --------------------------------

def shear_modulus(youngs_modulus, poisson_ratio):
    """G = E / (2 (1 + nu))."""
    return youngs_modulus / (2 * (1 + poisson_ratio))


def roller_distortion(load, roller_length, roller_radius, youngs_modulus, shear_modulus, shear_form_factor):
    """delta_dr = (Q/(l R E)) [R/2 (pi/4 - 2/pi) + R/2 (4/pi - pi/4 + pi zeta E/(4 G)) - R/pi] (paper Eq. 6).

    As printed, the bending terms cancel: delta_dr = pi zeta Q / (8 G l), the
    shear term alone, independent of the (deformed) roller radius R_r1.
    """
    r = roller_radius
    bracket = (r / 2 * (sp.pi / 4 - 2 / sp.pi)
               + r / 2 * (4 / sp.pi - sp.pi / 4 + sp.pi * shear_form_factor * youngs_modulus / (4 * shear_modulus))
               - r / sp.pi)
    return load / (roller_length * r * youngs_modulus) * bracket


def roller_body_stiffness(roller_length, youngs_modulus, poisson_ratio, shear_form_factor):
    """K_dr = Q / delta_dr = 8 G l / (pi zeta) (paper Eq. 6, linear in Q)."""
    g = shear_modulus(youngs_modulus, poisson_ratio)
    return 8 * g * roller_length / (sp.pi * shear_form_factor)


def equivalent_roller_stiffness(body_stiffness, contact_stiffness, film_stiffness_):
    """K_er = (1/K_dr + 1/K_cr + 1/K_cf)^-1 (paper Eq. 13)."""
    return series_stiffness(body_stiffness, contact_stiffness, film_stiffness_)


def scaled_contact_constant(contact_constant, equivalent_stiffness, contact_stiffness):
    """K_er-consistent constant of the power law N = K' delta^(10/9): K' = K K_er / K_cr.

    A [D] way (docs/model/bearings.md#equivalent-stiffness) of using the linear Eq. 13 inside Eq. 22: the
    tangent stiffness of K' delta^(10/9) at the current load is K_er.
    """
    return contact_constant * equivalent_stiffness / contact_stiffness


def roller_deflection_elastic(ring_displacement_x, ring_displacement_z, azimuth, radial_clearance,
                              inner_expansion=0, inner_distortion=0, outer_expansion=0, outer_distortion=0,
                              inner_film=0, outer_film=0, roller_expansion=0):
    """delta_ioj = X cos psi + Z sin psi + delta_ei/2 + delta_di(psi) + delta_eo/2 + delta_do(psi)
    + h_cf,i + h_cf,o - e/2 (paper Eq. 24, docs/model/bearings.md#elastic-bearing).

    e and the expansions delta_ei, delta_eo are diametral; a fixed outer ring
    has delta_eo = 0. ``roller_expansion`` (diametral, 2 u(R)) is an optional
    extension: the paper leaves the roller out of Eq. 24 (it sits in K_er).
    """
    return (ring_displacement_x * sp.cos(azimuth) + ring_displacement_z * sp.sin(azimuth)
            + inner_expansion / 2 + inner_distortion + outer_expansion / 2 + outer_distortion
            + inner_film + outer_film + roller_expansion - radial_clearance / 2)


# --- the laws ---------------------------------------------------------------------------------

_GEOMETRY_KEYS = ("roller_diameter", "pitch_diameter", "roller_length", "roller_mass")


def _geometry_ports():
    b = bearing_parameters("db")
    return ports([b[k] for k in _GEOMETRY_KEYS], {b[k].name: k for k in _GEOMETRY_KEYS})


_LOAD_PORTS = (
    Port("roller_load", "N", "Roller-inner-race contact load N_i (> 0)"),
    Port("inner_ring_speed", "rad/s", "Spin speed of the inner ring (rotor); outer ring fixed"),
)


def _contacts(v):
    """Shared intermediate quantities of both laws, from the port values ``v``."""
    e_eff = effective_modulus(v[YOUNGS_MODULUS.name], v[POISSON_RATIO.name])
    d_w, d_m, l = v["roller_diameter"], v["pitch_diameter"], v["roller_length"]
    q_i = v["roller_load"]
    q_o = roller_outer_load(q_i, v["roller_mass"], v["inner_ring_speed"], d_w, d_m)
    u = entrainment_speed(v["inner_ring_speed"], d_w, d_m)
    radii = (equivalent_radius_inner(d_w, d_m), equivalent_radius_outer(d_w, d_m))
    films = tuple(central_film_thickness(q, u, r, l, e_eff, v[LUBRICANT_VISCOSITY.name],
                                         v[LUBRICANT_PRESSURE_VISCOSITY.name])
                  for q, r in zip((q_i, q_o), radii))
    return e_eff, (q_i, q_o), radii, u, films


def roller_stiffness_law() -> Law:
    """Law "roller_stiffness": per-roller stiffnesses and Hertz half-widths at load N_i and speed."""
    inputs = (_LOAD_PORTS + _geometry_ports()
              + ports([YOUNGS_MODULUS, POISSON_RATIO, ROLLER_SHEAR_FORM_FACTOR, PALMGREN])
              + ports(list(LUBRICANT_PARAMETERS)))
    outputs = (
        Port("contact_stiffness", "N/m", "K_cr: tangent Palmgren stiffness of the inner and outer contacts in series"),
        Port("film_stiffness", "N/m", "K_cf: inner and outer EHL films in series, Q/(0.13 h) each"),
        Port("roller_body_stiffness", "N/m", "K_dr: roller distortion stiffness, paper Eq. 6"),
        Port("equivalent_stiffness", "N/m", "K_er = (1/K_dr + 1/K_cr + 1/K_cf)^-1, paper Eq. 13"),
        Port("hertz_half_width_inner", "m", "Hertz half-width b of the roller-inner-race contact (load N_i)"),
        Port("hertz_half_width_outer", "m", "Hertz half-width b of the roller-outer-race contact (load N_o)"),
    )

    def build(v):
        e_eff, loads, radii, _, films = _contacts(v)
        l = v["roller_length"]
        k_c = palmgren_contact_constant(v[PALMGREN.name], l)
        k_cr = roller_contact_stiffness(loads[0], loads[1], k_c)
        # film compliances add (the films are in series); zero speed -> no film, infinite K_cf
        film_c = film_compliance(loads[0], films[0]) + film_compliance(loads[1], films[1])
        k_dr = roller_body_stiffness(l, v[YOUNGS_MODULUS.name], v[POISSON_RATIO.name],
                                     v[ROLLER_SHEAR_FORM_FACTOR.name])
        k_er = 1 / (1 / k_dr + 1 / k_cr + film_c)
        return {"contact_stiffness": k_cr, "film_stiffness": 1 / film_c, "roller_body_stiffness": k_dr,
                "equivalent_stiffness": k_er,
                "hertz_half_width_inner": hertz_half_width(loads[0], radii[0], l, e_eff),
                "hertz_half_width_outer": hertz_half_width(loads[1], radii[1], l, e_eff)}

    return Law("roller_stiffness",
               "Per-roller stiffness of the elastic bearing: K_er = (1/K_dr + 1/K_cr + 1/K_cf)^-1 (paper Eq. 13), "
               "K_cr tangent Palmgren (10/9) K delta^(1/9) per contact, K_cf = Q/(0.13 h_c) per film (paper Eq. 12), "
               "K_dr = 8 G l/(pi zeta) (paper Eq. 6); outer contact carries N_i + m_r omega_c^2 d_m/2 (Eq. 22); "
               "Hertz b = sqrt(8 Q R_x/(pi l E'))",
               inputs, outputs, build)


def film_thickness_law() -> Law:
    """Law "film_thickness": EHL central film thickness at both contacts and the entrainment speed."""
    inputs = (_LOAD_PORTS + _geometry_ports() + ports([YOUNGS_MODULUS, POISSON_RATIO])
              + ports(list(LUBRICANT_PARAMETERS)))
    outputs = (
        Port("film_thickness_inner", "m", "EHL central film thickness h_c, roller-inner-race contact"),
        Port("film_thickness_outer", "m", "EHL central film thickness h_c, roller-outer-race contact"),
        Port("entrainment_speed", "m/s", "Mean entrainment speed u = (d_m/4)(1 - gamma^2)|omega_i|"),
    )

    def build(v):
        _, _, _, u, films = _contacts(v)
        return {"film_thickness_inner": films[0], "film_thickness_outer": films[1], "entrainment_speed": u}

    return Law("film_thickness",
               "EHL central film thickness h_c = 3.533 l^0.13 R^0.43 alpha^0.54 (eta0 u)^0.7 / (E'^0.03 Q^0.13) "
               "(paper Eq. 12 = 4/3 Dowson-Higginson minimum), u = (d_m/4)(1 - gamma^2)|omega_i|; "
               "outer contact load N_i + m_r omega_c^2 d_m/2 (paper Eq. 22)",
               inputs, outputs, build)
