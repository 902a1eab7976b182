"""Linear stability of steady running (runtime/linear_stability.py, studies/stability.py, ``tmdyn stability``;
docs/model/stability.md).

References, each independent of the code under test: the closed form of the coned wheelset's critical speed
(Hurwitz's condition on the characteristic quartic of the lateral-yaw wheelset, verified below at the roots of the
quartic), the closed form of the wheelset's bounce on its Hertz contacts and springs, and the eigenvalues of the
full first-order system (cyclic positions kept).
"""
from __future__ import annotations

import contextlib
import math

import numpy as np
import pytest
from scipy.optimize import brentq

from tmdyn import Model, Parameters
from tmdyn.runtime import contact_lookup, linear_stability
from tmdyn.runtime.errors import NoSteadyState, OptionError
from tmdyn.runtime.linearisation import jacobians
from tmdyn.studies import cli
from tmdyn.studies.stability import StabilityResult

LAMBDAS = (0.03, 0.05)
# the test's primary suspension, held here whatever the shipped set says: soft in the lateral plane, so that the
# coned wheelset's critical speed lies inside the speed range (k_y = 2 x 5e5 N/m, k_psi = 2 x 3e5 N/m x (1 m)^2),
# no lateral or longitudinal dampers (the closed form has none), and vertical springs and dampers of 1 MN/m and
# 30 kN s/m per axle box (they hold the roll, and enter the full closed form through it)
SOFT = {"primary_lateral_stiffness": 5e5, "primary_longitudinal_stiffness": 3e5,
        "primary_longitudinal_damping": 0.0, "primary_lateral_damping": 0.0,
        "primary_vertical_stiffness": 1e6, "primary_vertical_damping": 3e4}
SEARCH_TOLERANCE = 1e-5  # m/s: bisection bracket, far below the tolerances asserted


@pytest.fixture(scope="module")
def rig():
    return Model.load("wheelset_rig")


@pytest.fixture(scope="module")
def params():
    return Parameters.load("hx_locomotive")


def _centre(rig) -> dict:
    """The centred S1002/60E1 contact: the model's default table's middle row by channel name."""
    entry = rig.lookup_tables[0]
    row = contact_lookup.default_lookup(entry).values.reshape(entry["samples"], -1)[entry["samples"] // 2]
    return dict(zip(entry["channels"], row))


@contextlib.contextmanager
def _coned(rig, params, conicity: float, hertz_scale: float = 1.0, spin: bool = False):
    """The rig on coned wheels on knife-edge rails at +-b = rail_lateral_half_distance, with the centred profiles'
    Hertz constant (times ``hertz_scale``) and c11, c22 (c23 = 0 unless ``spin``); the default table after."""
    entry = rig.lookup_tables[0]
    c = _centre(rig)
    factors = (c["longitudinal_creep_factor_left"], c["lateral_creep_factor_left"],
               c["spin_creep_factor_left"] if spin else 0.0)
    rig.use_lookup(contact_lookup.conical(entry, conicity, params["rail_lateral_half_distance"],
                                          c["hertz_constant_left"] * hertz_scale, factors,
                                          rolling_radius=params["wheel_radius"]))
    try:
        yield c
    finally:
        rig.use_lookup(contact_lookup.default_lookup(entry))


def _steady_normal_force(rig, p) -> float:
    q, v = rig.steady_state(p)
    return float(rig.outputs(q, v, 0.0, p)["normal_force_left"])


# --- the closed forms ------------------------------------------------------------------------------------------
def _hurwitz(speed, m, i, c0, c_y, c_psi, k_y, k_psi, coupling):
    """Hurwitz's Delta_3 = a3 a2 a1 - a4 a1^2 - a0 a3^2 of the quartic
    (m s^2 + (c0 + c_y / V) s + k_y)(I s^2 + c_psi s / V + k_psi) + coupling = 0 at V = ``speed`` (> 0: stable)."""
    cy, cp = c0 + c_y / speed, c_psi / speed
    a4, a3, a2 = m * i, m * cp + i * cy, m * k_psi + i * k_y + cy * cp
    a1, a0 = cy * k_psi + cp * k_y, k_y * k_psi + coupling
    return a3 * a2 * a1 - a4 * a1 ** 2 - a0 * a3 ** 2


def _textbook_speed(m, i, c_y, c_psi, k_y, k_psi, coupling) -> float:
    """V_c^2 = a3 a1 g / (a1^2 m I + a3^2 a0 - a1 a3 beta) of the quartic above with c0 = 0, the coefficients
    without their powers of V (a3 = m c_psi + I c_y, a1 = c_y k_psi + c_psi k_y, g = c_y c_psi, beta = m k_psi
    + I k_y, a0 = k_y k_psi + coupling); inf if the denominator is <= 0 (stable at every speed)."""
    a3, a1 = m * c_psi + i * c_y, c_y * k_psi + c_psi * k_y
    denominator = a1 ** 2 * m * i + a3 ** 2 * (k_y * k_psi + coupling) - a1 * a3 * (m * k_psi + i * k_y)
    return math.sqrt(a3 * a1 * c_y * c_psi / denominator) if denominator > 0 else math.inf


def _wheelset_terms(p, conicity: float, normal_force: float, creep: dict, full: bool) -> dict:
    """The coefficients of the quartic for the coned wheelset (docs/model/stability.md#closed-form).

    f1 = kappa c11 N^(2/3), f2 = kappa c22 N^(2/3) per wheel; k_y = 2 k_lat, k_psi = 2 k_x d_p^2. Textbook with the
    roll's creepage (``full`` False): lateral damping 2 f2 (1 + eps) / V, eps = lambda r0 / b, coupling
    4 f1 f2 b lambda / r0. Full (the model's first-order terms, the roll phi = rho y held by rigid contacts, rho =
    lambda / (b (1 - eps)): a roll moves the wheels' bottoms by r0 phi along the cones): the lateral creep force
    turned into the lateral equation by the roll balance, 1 / (cos(gamma) (1 - eps)) on the creep force,
    cos(gamma) (1 + lambda^2) / (1 - eps) on its creepage; the roll inertia t I_x rho on the mass; the load
    transfer of the lever shift t 2 N (cos gamma + lambda sin gamma) and the axle-box springs' roll stiffness
    t 2 k_z d_p^2 rho on k_y; their roll damping t 2 c_z d_p^2 rho as c0; with
    t = sin(gamma) / (b cos(gamma) - r0 sin(gamma)), gamma = atan(lambda)."""
    kappa = p["creep_reduction_factor"]
    f1 = kappa * creep["longitudinal_creep_factor_left"] * normal_force ** (2 / 3)
    f2 = kappa * creep["lateral_creep_factor_left"] * normal_force ** (2 / 3)
    b, r0, d_p = p["rail_lateral_half_distance"], p["wheel_radius"], p["primary_lateral_half_distance"]
    m, yaw_inertia = p["wheelset_mass"], p["wheelset_yaw_inertia"]
    k_y, k_psi = 2 * p["primary_lateral_stiffness"], 2 * p["primary_longitudinal_stiffness"] * d_p ** 2
    eps = conicity * r0 / b
    terms = {"m": m, "i": yaw_inertia, "c0": 0.0, "c_y": 2 * f2 * (1 + eps), "c_psi": 2 * f1 * b ** 2, "k_y": k_y,
             "k_psi": k_psi, "coupling": 4 * f1 * f2 * b * conicity / r0}
    if full:
        gamma = math.atan(conicity)
        t = math.sin(gamma) / (b * math.cos(gamma) - r0 * math.sin(gamma))
        k_z, c_z = p["primary_vertical_stiffness"], p["primary_vertical_damping"]
        force = 1 / (1 - eps)  # = (1 / (cos(gamma) (1 - eps))) cos(gamma)
        rho = conicity / (b * (1 - eps))  # phi / y of the rigid contacts
        terms.update(m=m + t * p["wheelset_roll_inertia"] * rho, c0=t * 2 * c_z * d_p ** 2 * rho,
                     c_y=2 * f2 * force * (1 + conicity ** 2) / (1 - eps),
                     k_y=k_y + t * 2 * normal_force * (math.cos(gamma) + conicity * math.sin(gamma))
                     + t * 2 * k_z * d_p ** 2 * rho,
                     coupling=4 * f1 * f2 * b * conicity / r0 * force)
    return terms


def _hurwitz_speed(terms: dict) -> float:
    return brentq(lambda v: _hurwitz(v, **terms), 1.0, 1000.0, xtol=1e-12, rtol=1e-15)


def test_the_hurwitz_speed_is_where_the_quartic_has_an_imaginary_root(params):
    """The closed form's algebra against the quartic itself: at V_c (the explicit formula, and the root of
    Delta_3 with c0 = 0), numpy's roots of the quartic include a pair +-i omega, omega^2 = a1 / a3; below V_c
    all roots lie left of the axis, above it one pair lies right of it."""
    p = params.replace(**SOFT)
    terms = _wheelset_terms(p, 0.05, 1.2e5, {"longitudinal_creep_factor_left": 9.7e3,
                                             "lateral_creep_factor_left": 8.2e3}, full=False)
    v_c = _textbook_speed(**{k: v for k, v in terms.items() if k != "c0"})
    assert _hurwitz_speed(terms) == pytest.approx(v_c, rel=1e-12)

    def roots(v):
        m, i, cy, cp, ky, kp = (terms[k] for k in ("m", "i", "c_y", "c_psi", "k_y", "k_psi"))
        quartic = np.polymul([m, cy / v, ky], [i, cp / v, kp])
        quartic[-1] += terms["coupling"]
        return np.roots(quartic)

    at = roots(v_c)
    k = int(np.argmin(np.abs(at.real)))
    a3 = terms["m"] * terms["c_psi"] / v_c + terms["i"] * terms["c_y"] / v_c
    a1 = (terms["c_y"] * terms["k_psi"] + terms["c_psi"] * terms["k_y"]) / v_c
    assert abs(at[k].real) < 1e-9 * abs(at[k])
    assert abs(at[k].imag) == pytest.approx(math.sqrt(a1 / a3), rel=1e-9)
    assert np.all(roots(0.99 * v_c).real < 0) and np.sum(roots(1.01 * v_c).real > 0) == 2


@pytest.mark.parametrize("conicity", LAMBDAS)
def test_the_coned_wheelsets_critical_speed_is_the_closed_forms(rig, params, conicity):
    """The coned wheelset on its primary springs, no spin creep (c23 = 0), against Hurwitz's V_c.

    * The textbook form with only the roll's creepage correction, f2 -> f2 (1 + eps) in the lateral damping
      (eps = lambda r0 / b), is short by 0.48 % (lambda = 0.03) and 0.94 % (0.05).
    * What is left is first order in eps and lambda, and the full closed form (:func:`_wheelset_terms`) accounts
      for it to 2 % of itself (measured 0.6 %, 0.05 %). On V_c, at lambda = 0.03 and 0.05: the roll balance turns
      the lateral creep force into the lateral equation with 1 / (1 - eps) (-1.3 %, -2.1 %), its creepage carries
      (1 + eps + lambda^2) beyond the textbook's (1 + eps) (+1.4 %, +2.5 %), the load transfer of the lever shift,
      about W lambda / b, stiffens the lateral motion (+0.26 %, +0.44 %), so do the axle-box springs in roll
      (+0.09 %, +0.24 %); the roll inertia (-0.02 %, -0.06 %) and the dampers in roll (+0.01 %, +0.02 %).
    * The model meets the full form to 1e-4. What remains is the Hertz contacts' compliance (the closed form
      holds the roll on phi = rho y rigidly): -2.8e-5 and +4.7e-6, first order in 1 / k_n, so
    * with the contacts 10 x stiffer (Hertz's G / 10) to 1e-5 (measured -2.8e-6, +4.9e-7).
    The hunting frequency at V_c meets the full form's sqrt(a1 / a3) / 2 pi to 2e-4 (measured 3e-5, 7e-5)."""
    p = params.replace(**SOFT)
    with _coned(rig, p, conicity) as creep:
        normal_force = _steady_normal_force(rig, p)
        found = linear_stability.critical_speed(rig, p, 5.0, 120.0, SEARCH_TOLERANCE)
    textbook = _textbook_speed(**{k: v for k, v in _wheelset_terms(p, conicity, normal_force, creep, False).items()
                                  if k != "c0"})
    full_terms = _wheelset_terms(p, conicity, normal_force, creep, True)
    full = _hurwitz_speed(full_terms)
    assert found.status == "crossing" and found.bracket[1] - found.bracket[0] <= SEARCH_TOLERANCE
    assert found.mode.dominant_state == "wheelset_y"
    assert found.speed == pytest.approx(full, rel=1e-4)
    assert found.speed - textbook == pytest.approx(full - textbook, rel=0.02)
    assert found.speed > textbook
    cy, cp = full_terms["c0"] + full_terms["c_y"] / full, full_terms["c_psi"] / full
    omega = math.sqrt((cy * full_terms["k_psi"] + cp * full_terms["k_y"]) / (full_terms["m"] * cp
                                                                              + full_terms["i"] * cy))
    assert found.mode.frequency_hz == pytest.approx(omega / (2 * math.pi), rel=2e-4)
    with _coned(rig, p, conicity, hertz_scale=0.1) as creep:
        stiff_force = _steady_normal_force(rig, p)
        stiff = linear_stability.critical_speed(rig, p, 5.0, 120.0, SEARCH_TOLERANCE)
    assert stiff.speed == pytest.approx(_hurwitz_speed(_wheelset_terms(p, conicity, stiff_force, creep, True)),
                                        rel=1e-5)


def test_the_linearisation_is_the_coned_wheelsets_equations(rig, params):
    """d q_ddot / d q and d q_ddot / d q_dot of the model at the centred steady state on coned wheels (c23 = 0)
    against the linear equations the full closed form starts from, written out here with the contacts' finite
    stiffness (docs/model/stability.md#closed-form): per wheel s = +-1, N_s = N + n_s with
    n_s = -k_n cos(gamma) (z + s (b - r0 lambda) phi - s lambda y), k_n = 1.5 N^(1/3) / G (a roll lifts the
    contact point by b and moves the wheel's bottom by r0 phi along the cone); T_y,s = -f2 xi_y,s with
    xi_y,s = [cos(gamma) (y_dot + r0 phi_dot - V psi) + s sin(gamma) (z_dot + s b phi_dot)] / V; T_x,s = -f1 xi_x,s
    with xi_x,s = -s lambda y / r0 - r0 beta_dot / V - s b psi_dot / V; the generalized forces
    Q_y = -sin(gamma) (n_L - n_R) + cos(gamma) sum T_y - k_y y,
    Q_z = cos(gamma) sum n_s + sin(gamma) sum s T_y,s - 2 k_z z - 2 c_z z_dot,
    Q_phi = (b cos(gamma) - r0 sin(gamma)) (n_L - n_R) - 2 N y (cos(gamma) + lambda sin(gamma))
            + (b sin(gamma) + r0 cos(gamma)) sum T_y - 2 k_z d_p^2 phi - 2 c_z d_p^2 phi_dot,
    Q_beta = -r0 sum T_x,  Q_psi = -b (T_x,L - T_x,R) - k_psi psi
    (the contact forces on the material point under the contact: no -phi F_z on Q_y). To 1e-7: the creep
    coefficients are Shen-Hedrick-Elkins's at beta = TINY_FORCE / (mu N) ~ 3e-8, 1 - beta / 3 of Kalker's."""
    speed = 40.0
    p = params.replace(**SOFT, running_speed=speed)
    lam = 0.05
    with _coned(rig, p, lam) as creep:
        q, v = rig.steady_state(p)
        normal = float(rig.outputs(q, v, 0.0, p)["normal_force_left"])
        d_q, d_v = jacobians(rig, q, v, 0.0, rig.parameter_vector(p))
    kappa = p["creep_reduction_factor"]
    f1 = kappa * creep["longitudinal_creep_factor_left"] * normal ** (2 / 3)
    f2 = kappa * creep["lateral_creep_factor_left"] * normal ** (2 / 3)
    k_n = 1.5 * normal ** (1 / 3) / creep["hertz_constant_left"]
    b, r0, d_p = p["rail_lateral_half_distance"], p["wheel_radius"], p["primary_lateral_half_distance"]
    k_y, k_psi = 2 * p["primary_lateral_stiffness"], 2 * p["primary_longitudinal_stiffness"] * d_p ** 2
    k_z, c_z = p["primary_vertical_stiffness"], p["primary_vertical_damping"]
    cg, sg = math.cos(math.atan(lam)), math.sin(math.atan(lam))
    order = ["wheelset_y", "wheelset_z", "wheelset_roll", "wheelset_pitch", "wheelset_yaw"]
    y, z, phi, beta, psi = range(5)
    dd = np.zeros(5)  # d(n_L - n_R) / dq
    dd[y], dd[phi] = 2 * k_n * cg * lam, -2 * k_n * cg * (b - r0 * lam)
    t_q, t_v = np.zeros(5), np.zeros(5)  # d(sum T_y) / dq, / dq_dot
    t_q[psi] = 2 * f2 * cg
    t_v[y], t_v[phi] = -2 * f2 * cg / speed, -2 * f2 * (cg * r0 + b * sg) / speed
    q_q, q_v = np.zeros((5, 5)), np.zeros((5, 5))
    q_q[y] = -sg * dd + cg * t_q
    q_q[y, y] -= k_y
    q_v[y] = cg * t_v
    q_q[z, z] = -2 * k_n * cg ** 2 - 2 * k_z
    q_v[z, z] = -2 * f2 * sg ** 2 / speed - 2 * c_z
    q_q[phi] = (b * cg - r0 * sg) * dd + (b * sg + r0 * cg) * t_q
    q_q[phi, y] -= 2 * normal * (cg + lam * sg)
    q_q[phi, phi] -= 2 * k_z * d_p ** 2
    q_v[phi] = (b * sg + r0 * cg) * t_v
    q_v[phi, phi] -= 2 * c_z * d_p ** 2
    q_v[beta, beta] = -2 * f1 * r0 ** 2 / speed
    q_q[psi, y], q_q[psi, psi], q_v[psi, psi] = -2 * f1 * b * lam / r0, -k_psi, -2 * f1 * b ** 2 / speed
    mass = np.array([p["wheelset_mass"], p["wheelset_mass"], p["wheelset_roll_inertia"], p["wheelset_polar_inertia"],
                     p["wheelset_yaw_inertia"]])
    index = [rig.state_names.index(name) for name in order]
    for model, ours in ((d_q, q_q), (d_v, q_v)):
        np.testing.assert_allclose(np.asarray(model)[np.ix_(index, index)], ours / mass[:, None], rtol=1e-7,
                                   atol=1e-9 * np.abs(ours / mass[:, None]).max())


@pytest.mark.parametrize("speed", (20.0, 70.0))
def test_the_bounce_mode_is_the_closed_forms(rig, params, speed):
    """The wheelset's bounce on the coned wheels: omega_0^2 = (2 k_z + 2 k_n cos^2 gamma) / m with Hertz's
    linearised stiffness k_n = dN/d delta_n = 1.5 N^(1/3) / G per wheel, and 2 zeta omega_0 = (2 c_z + 2 f2
    sin^2 gamma / V) / m (the dampers and the vertical parts of the lateral creep forces, which z_dot sin gamma
    gives on each wheel); decoupled from y, roll and yaw on the symmetric cones, so to rounding (1e-9). It lives in
    z alone."""
    p = params.replace(**SOFT, running_speed=speed)
    with _coned(rig, p, 0.05) as creep:
        normal_force = _steady_normal_force(rig, p)
        modes = linear_stability.linear_modes(rig, p)
    gamma = math.atan(0.05)
    k_n = 1.5 * normal_force ** (1 / 3) / creep["hertz_constant_left"]
    m = p["wheelset_mass"]
    omega_0 = math.sqrt((2 * p["primary_vertical_stiffness"] + 2 * k_n * math.cos(gamma) ** 2) / m)
    f2 = p["creep_reduction_factor"] * creep["lateral_creep_factor_left"] * normal_force ** (2 / 3)
    zeta = (2 * p["primary_vertical_damping"] + 2 * f2 * math.sin(gamma) ** 2 / speed) / (2 * m * omega_0)
    bounce = [mode for mode in modes if mode.dominant_state == "wheelset_z"]
    assert len(bounce) == 1
    assert bounce[0].damping_ratio == pytest.approx(zeta, rel=1e-9)
    assert bounce[0].frequency_hz == pytest.approx(omega_0 * math.sqrt(1 - zeta ** 2) / (2 * math.pi), rel=1e-9)
    assert bounce[0].states[0][1] == pytest.approx(1.0, abs=1e-12) and len(bounce[0].states) == 1


def test_the_state_matrix_drops_the_cyclic_positions_and_nothing_else(rig, params):
    """The eigenvalues of the first-order system with every position, [[0, I], [K, C]], are those of the state
    matrix and one zero per cyclic coordinate (the spin angle, whose column of K is zero); the modes count every
    eigenvalue once (a pair as one, its conjugate left out), least damped first, with shares of at most 1."""
    p = params.replace(**SOFT, running_speed=40.0)
    a, names = linear_stability.state_matrix(rig, p)
    states = rig.manifest["states"]
    cyclic = [s["name"] for s in states if s.get("cyclic")]
    assert cyclic == ["wheelset_pitch"]
    assert names == [s["name"] for s in states if not s.get("cyclic")] + [f"{s['name']}_dot" for s in states]
    q, v = rig.steady_state(p)
    d_q, d_v = jacobians(rig, q, v, 0.0, rig.parameter_vector(p))
    n = rig.n
    assert np.all(d_q[:, rig.state_names.index("wheelset_pitch")] == 0.0)
    full = np.sort_complex(np.linalg.eigvals(np.block([[np.zeros((n, n)), np.eye(n)], [d_q, d_v]])))
    reduced = np.sort_complex(np.concatenate([np.linalg.eigvals(a), np.zeros(len(cyclic))]))
    np.testing.assert_allclose(full, reduced, rtol=1e-9, atol=1e-9 * np.abs(full).max())
    modes = linear_stability.linear_modes(rig, p)
    pairs = sum(1 for m in modes if m.oscillating)
    assert 2 * pairs + (len(modes) - pairs) == a.shape[0]
    assert [m.damping_ratio for m in modes] == sorted(m.damping_ratio for m in modes)
    for mode in modes:
        assert 0 < sum(share for _, share in mode.states) <= 1 + 1e-12
        assert mode.damping_ratio == pytest.approx(-mode.eigenvalue.real / abs(mode.eigenvalue), rel=1e-15)
    hunting = linear_stability.least_damped([m for m in modes if m.dominant_state == "wheelset_y"])
    assert {name for name, _ in hunting.states} <= {"wheelset_y", "wheelset_yaw", "wheelset_roll"}


def test_the_critical_speed_search_reports_a_stable_range_and_one_unstable_from_the_start(rig, params):
    """Below V_c the range is stable (no speed, NaN), above it unstable from its lowest speed; the sweep's grid
    estimate lies in the bracket it names, and bisection from the sweep agrees with the stand-alone search."""
    p = params.replace(**SOFT)
    with _coned(rig, p, 0.05):
        stable = linear_stability.critical_speed(rig, p, 10.0, 60.0, 0.01)
        unstable = linear_stability.critical_speed(rig, p, 70.0, 100.0, 0.01)
        alone = linear_stability.critical_speed(rig, p, 10.0, 100.0, 1e-3)
        grid = linear_stability.stability_sweep(rig, p, np.linspace(10.0, 100.0, 10))
        bisected = linear_stability.stability_sweep(rig, p, np.linspace(10.0, 100.0, 10), critical_tolerance=1e-3)
    assert stable.status == "stable" and math.isnan(stable.speed) and stable.mode is None
    assert unstable.status == "unstable_at_low" and math.isnan(unstable.speed)
    assert unstable.mode.dominant_state == "wheelset_y" and unstable.mode.damping_ratio < 0
    assert grid.critical.status == "crossing" and grid.critical_method == "grid"
    assert grid.critical.bracket == (60.0, 70.0) and 60.0 < grid.critical.speed < 70.0
    assert bisected.critical.speed == pytest.approx(alone.speed, abs=2e-3)
    assert abs(grid.critical.speed - alone.speed) < 0.5  # zeta is nearly linear in V across the 10 m/s step


@pytest.mark.parametrize("call,words", [
    (lambda m, p: linear_stability.critical_speed(m, p, 30.0, 10.0), ["low = 30", "high = 10", "low < high"]),
    (lambda m, p: linear_stability.critical_speed(m, p, 10.0, 130.0), ["high = 130", "(0, 120]"]),
    (lambda m, p: linear_stability.critical_speed(m, p, 10.0, 30.0, 0.0), ["tolerance = 0 m/s", "0 < tolerance"]),
    (lambda m, p: linear_stability.critical_speed(m, p, 10.0, 30.0, step=-1), ["step = -1", "> 0"]),
    (lambda m, p: linear_stability.stability_sweep(m, p, [10.0]), ["1 values", "2 ..."]),
    (lambda m, p: linear_stability.stability_sweep(m, p, [10.0, 30.0, 20.0]), ["speeds[2] = 20", "increasing"]),
    (lambda m, p: linear_stability.stability_sweep(m, p, [10.0, 20.0], modes_kept=0), ["modes_kept = 0", ">= 1"]),
    (lambda m, p: linear_stability.linear_modes(m, {"running_speed": 10.0}), ["runtime.Parameters", "dict"]),
])
def test_bad_arguments_name_the_argument_its_value_and_what_is_allowed(rig, params, call, words):
    with pytest.raises(OptionError) as error:
        call(rig, params)
    for word in words:
        assert word in str(error.value)


def test_a_model_without_a_running_speed_is_refused(model, params):
    with pytest.raises(OptionError, match="'motor_rig_rigid' has no parameter 'running_speed'"):
        linear_stability.critical_speed(model, params, 10.0, 30.0)


def test_a_speed_without_steady_running_ends_the_sweep_and_keeps_the_speeds_before_it(rig, params, monkeypatch):
    """Speeds 20, 40, 60 m/s with no steady running from 50 m/s on (made so: the model's own states are
    refused there): the sweep keeps 20 and 40 m/s with the numbers a sweep over just those gives, and says at
    which speed and why it stopped; if the first speed fails, the error is raised."""
    p = params.replace(**SOFT)
    real = linear_stability.linear_modes

    def refusing(model, at):
        if at[linear_stability.SPEED_PARAMETER] > 50.0:
            raise NoSteadyState("no state here (test)", model=model.name)
        return real(model, at)

    with _coned(rig, p, 0.05):
        short = StabilityResult.compute(rig, p, [20.0, 40.0], modes_kept=2).dataset
        monkeypatch.setattr(linear_stability, "linear_modes", refusing)
        kept = StabilityResult.compute(rig, p, [20.0, 40.0, 60.0], modes_kept=2).dataset
        with pytest.raises(NoSteadyState, match="60 m/s"):
            StabilityResult.compute(rig, p, [60.0, 80.0], modes_kept=2)
    assert list(kept["speed"].values) == [20.0, 40.0]
    np.testing.assert_array_equal(kept["damping_ratio"].values, short["damping_ratio"].values)
    assert kept.attrs["stopped"].startswith("the sweep stopped at 60 m/s") and "no state here" in kept.attrs["stopped"]
    assert short.attrs["stopped"] == ""


def test_a_slow_drift_is_not_the_critical_speed(rig, params, monkeypatch):
    """Two modes per speed: a vehicle mode at 4 Hz whose damping ratio falls from +0.1 at 20 m/s to -0.1 at 40 m/s,
    and a 0.005 Hz drift of the whole unit, unstable (-0.3) at both: V_c is the 4 Hz mode's crossing, 30 m/s
    (grid), not "unstable from the start"; the drift is still in the sweep's modes."""
    zeta = {20.0: 0.1, 40.0: -0.1}

    def mode(f, z, state, shape):
        w = 2 * math.pi * f
        sigma = -z * w / math.sqrt(1 - z * z)
        return linear_stability.Mode(complex(sigma, w), f, z, ((state, 1.0),), np.array(shape, complex))

    def synthetic(model, at):
        speed = at[linear_stability.SPEED_PARAMETER]
        return [mode(0.005, -0.3, "carbody_x", [1, 0]), mode(4.0, zeta[speed], "wheelset_y", [0, 1])]

    monkeypatch.setattr(linear_stability, "linear_modes", synthetic)
    sweep = linear_stability.stability_sweep(rig, params, [20.0, 40.0], modes_kept=2)
    assert sweep.critical.status == "crossing" and sweep.critical.speed == pytest.approx(30.0, rel=1e-12)
    assert sweep.critical.mode.dominant_state == "wheelset_y"
    assert "carbody_x" in set(sweep.dominant_state.ravel())


def test_the_sweep_follows_the_modes_is_deterministic_and_round_trips_through_netcdf(rig, params, tmp_path):
    """Mode 1 is the hunting mode: wheelset_y at every speed, its frequency rising with V, its damping ratio
    through zero at the critical speed; a fresh model gives the same numbers bit for bit, and netCDF keeps them."""
    p = params.replace(**SOFT)
    speeds = np.linspace(20.0, 100.0, 9)
    with _coned(rig, p, 0.05):
        result = StabilityResult.compute(rig, p, speeds, modes_kept=3, critical_tolerance=0.01)
    ds = result.dataset
    assert ds.sizes == {"speed": 9, "mode": 3, "parameter": len(rig.parameter_names)}
    hunting = ds.sel(mode=1)
    assert list(hunting["dominant_state"].values) == ["wheelset_y"] * 9
    assert np.all(np.diff(hunting["frequency_hz"].values) > 0)
    zeta = hunting["damping_ratio"].values
    k = int(np.argmax(zeta < 0))
    assert zeta[k - 1] > 0 > zeta[k] and speeds[k - 1] < result.critical_speed < speeds[k]
    assert ds.attrs["critical_method"] == "bisection" and ds.attrs["critical_mode_state"] == "wheelset_y"
    assert ds.attrs["lookup_contact_geometry"].startswith("conical wheels, lambda = 0.05")
    np.testing.assert_array_equal(ds["least_damping_ratio"].values,
                                  np.nanmin(np.where(ds["frequency_hz"].values > 0, ds["damping_ratio"].values,
                                                     np.nan), axis=1))
    fresh = Model.load("wheelset_rig")
    with _coned(fresh, p, 0.05):
        again = StabilityResult.compute(fresh, p, speeds, modes_kept=3, critical_tolerance=0.01).dataset
    back = StabilityResult.load(result.save(tmp_path / "stability.nc")).dataset
    for other in (again, back):
        for name in ("eigenvalue_real", "eigenvalue_imag", "damping_ratio", "frequency_hz", "least_damping_ratio"):
            np.testing.assert_array_equal(other[name].values, ds[name].values)
        assert list(other["dominant_state"].values.ravel()) == list(ds["dominant_state"].values.ravel())
        assert other.attrs["critical_speed"] == ds.attrs["critical_speed"]
    assert back["damping_ratio"].attrs["units"] == "1" and back["speed"].attrs["units"] == "m/s"


# --- the command line ------------------------------------------------------------------------------------------
def run_main(argv, capsys) -> tuple[int, list[str], list[str]]:
    """``cli.main(argv)`` in this process: (exit status, stdout lines, stderr lines)."""
    try:
        status = cli.main([str(a) for a in argv])
    except SystemExit as exc:  # argparse's error
        status = exc.code
    captured = capsys.readouterr()
    return status, captured.out.splitlines(), captured.err.splitlines()


@pytest.mark.parametrize("args,words", [
    (["--speeds", "30", "10"], ["--speeds 30 10", "0 < LOW < HIGH <= 120 m/s"]),
    (["--speeds", "10", "200"], ["--speeds 10 200", "<= 120 m/s"]),
    (["--speeds", "-5", "10"], ["--speeds", "-5", "must be > 0 m/s"]),
    (["--points", "0"], ["--points", "got 0", ">= 2"]),
    (["--points", "many"], ["--points", "'many'", "whole number >= 2"]),
    (["--model", "nope"], ["--model 'nope'", "no such model", "wheelset_rig"]),
    (["--model", "motor_rig_rigid"], ["--model 'motor_rig_rigid'", "'running_speed'", "allowed", "wheelset_rig"]),
    (["--conicity", "1.5"], ["--conicity", "1.5", "(0, 1)"]),
    (["--no-spin-creep"], ["--no-spin-creep", "--conicity"]),
    (["--tolerance", "0.01"], ["--tolerance 0.01", "--critical"]),
    (["--critical", "--tolerance", "0"], ["--tolerance", "got 0", "> 0 m/s"]),
    (["--critical", "--tolerance", "50", "--speeds", "10", "40"], ["--tolerance 50", "< HIGH - LOW = 30"]),
    (["--modes", "0"], ["--modes", "got 0", ">= 1"]),
    (["--set", "running_speed=30"], ["--set running_speed=30", "swept", "--speeds"]),
    (["--set", "primary_lateral_stiffness=-1"], ["'primary_lateral_stiffness' = -1", "allowed"]),
    (["--figure", "FIGURE.txt"], ["--figure", "FIGURE.txt", ".png or .pdf"]),
])
def test_bad_input_gives_one_line_naming_the_option_and_writes_nothing(tmp_path, capsys, monkeypatch, args, words):
    """Refused before the model is loaded (a load here fails the test)."""
    monkeypatch.setattr(Model, "load", _no_load)
    args = [str(tmp_path / a) if a == "FIGURE.txt" else a for a in args]
    status, out, err = run_main(["stability", *args, "--out", tmp_path / "s.nc"], capsys)
    assert status == 2, err
    assert len(err) == 1 and err[0].startswith("tmdyn: error: ") and "Traceback" not in err[0], err
    for word in words:
        assert word in err[0], (word, err[0])
    assert out == [] and list(tmp_path.iterdir()) == []


def test_conicity_is_refused_for_a_model_without_a_contact_table(tmp_path, capsys, monkeypatch):
    """--conicity swaps the contact-geometry table: a model that reads none (here the wheelset rig's manifest
    without its table) is refused before it is loaded."""
    from tmdyn import generated
    read = generated.read_manifest

    def without_tables(variant):
        manifest = read(variant)
        return {**manifest, "lookup_tables": []} if variant == "wheelset_rig" else manifest

    monkeypatch.setattr(generated, "read_manifest", without_tables)
    monkeypatch.setattr(Model, "load", _no_load)
    status, out, err = run_main(["stability", "--conicity", "0.05", "--out", tmp_path / "s.nc"], capsys)
    assert status == 2 and len(err) == 1, err
    for word in ("--conicity 0.05", "'wheelset_rig'", "reads no contact-geometry table"):
        assert word in err[0]
    assert list(tmp_path.iterdir()) == []


def _no_load(*args, **kwargs):
    raise AssertionError("bad input must be refused before the model is loaded")


def test_a_small_run_saves_the_numbers_of_the_sweep_and_a_figure(rig, params, tmp_path, capsys):
    """``tmdyn stability`` on coned wheels (the centred profiles' contact points, Hertz constant and creep factors;
    c23 = 0) writes the netCDF of the same sweep run here, the figure, and prints the table and the critical
    speed."""
    out, figure = tmp_path / "s.nc", tmp_path / "s.png"
    soft = [item for name, value in SOFT.items() for item in ("--set", f"{name}={value}")]
    status, lines, err = run_main(["stability", "--model", "wheelset_rig", "--speeds", "40", "80", "--points", "5",
                                   "--critical", "--tolerance", "0.01", "--conicity", "0.05", "--no-spin-creep",
                                   "--modes", "3", *soft, "--out", out, "--figure", figure], capsys)
    assert status == 0, err
    saved = StabilityResult.load(out).dataset
    entry = rig.lookup_tables[0]
    c = _centre(rig)
    rig.use_lookup(contact_lookup.conical(entry, 0.05, c["contact_lateral_left"], c["hertz_constant_left"],
                                          (c["longitudinal_creep_factor_left"], c["lateral_creep_factor_left"], 0.0),
                                          rolling_radius=params["wheel_radius"]))
    try:
        here = StabilityResult.compute(rig, params.replace(**SOFT), np.linspace(40.0, 80.0, 5), modes_kept=3,
                                       critical_tolerance=0.01).dataset
    finally:
        rig.use_lookup(contact_lookup.default_lookup(entry))
    for name in ("speed", "eigenvalue_real", "eigenvalue_imag", "damping_ratio", "frequency_hz"):
        np.testing.assert_array_equal(saved[name].values, here[name].values)
    assert saved.attrs["critical_speed"] == here.attrs["critical_speed"]
    assert saved.attrs["parameter_set"] == "hx_locomotive"
    assert float(saved["parameter_value"].sel(parameter="primary_lateral_stiffness")) == 5e5
    assert figure.stat().st_size > 10_000 and sorted(p.name for p in tmp_path.iterdir()) == ["s.nc", "s.png"]
    v_c = saved.attrs["critical_speed"]
    assert any(line.strip().startswith(f"critical speed {v_c:.4f} m/s ({v_c * 3.6:.2f} km/h)") for line in lines)
    assert lines[-1] == f"wrote {out}, {figure}"


@pytest.mark.slow
def test_the_command_runs_in_a_process_of_its_own(tmp_path):
    """``python -m tmdyn.studies.cli stability`` end to end (its own process: model load, contact table, sweep)."""
    import subprocess
    import sys
    from pathlib import Path
    root = Path(__file__).resolve().parents[1]
    out = tmp_path / "run" / "stability.nc"
    proc = subprocess.run([sys.executable, "-m", "tmdyn.studies.cli", "stability", "--speeds", "20", "60", "--points",
                           "3", "--conicity", "0.05", "--out", str(out)], cwd=root, capture_output=True, text=True,
                          timeout=600)
    assert proc.returncode == 0, proc.stderr
    assert StabilityResult.load(out).dataset.sizes["speed"] == 3
    assert out.with_suffix(".png").stat().st_size > 10_000
    assert proc.stdout.splitlines()[-1] == f"wrote {out}, {out.with_suffix('.png')}"
