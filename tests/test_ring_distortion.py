"""The flexible bearing with ring distortion (symbolic/ring_distortion.py) against plain numpy.

The coupled equations are checked from the kernel's outputs alone: the load
amplitudes a = sum N_k (1, cos, sin, cos 2, sin 2) psi_k give the distortion
u_j at every roller, and each roller's load must solve its series equation
(restated here in numpy, solved with scipy's brentq) at the free approach
reduced by u_j. Bearing data: DB of docs/parameters.md#bearing-geometry.
"""
import math

import numpy as np
import pytest
import sympy as sp
from scipy.optimize import brentq

from tmdyn.symbolic.bearing_flexible import flexible_bearing_law
from tmdyn.symbolic.ring_distortion import DISTORTION_KEYS, NEWTON_STEPS, distorted_bearing_law

Z = 14
DB = dict(radial_clearance=0.12e-3, roller_diameter=0.038, pitch_diameter=0.205, roller_length=0.078,
          roller_mass=0.69, damping=0.0, palmgren_line_contact_coefficient=8.06e10, youngs_modulus=2.08e11,
          poisson_ratio=0.3, steel_density=7850.0, shear_form_factor=10 / 9, lubricant_viscosity=0.02,
          lubricant_pressure_viscosity=2e-8, inner_ring_bore_diameter=0.130, film_load_offset=100.0)
NO_DISTORTION = {key: 0.0 for key in DISTORTION_KEYS}
# m/N, thin-ring K2 of the DB outer ring (7.75e-9) / 10: the former default, kept as a strong-coupling test case
K2_OUTER = 7.7e-10
SPEED = 171.0  # rad/s


@pytest.fixture(scope="module")
def law():
    return distorted_bearing_law(Z)


@pytest.fixture(scope="module")
def kernel(law):
    return law.to_casadi()


@pytest.fixture(scope="module")
def kernel4():
    return distorted_bearing_law(Z, newton_steps=4).to_casadi()


@pytest.fixture(scope="module")
def flexible_kernel():
    return flexible_bearing_law(Z).to_casadi()


def call(function, p, x=0.0, z=0.0, speed=SPEED, time=0.0, vx=0.0, vz=0.0):
    values = dict(p, ring_displacement_x=x, ring_displacement_z=z, ring_velocity_x=vx, ring_velocity_z=vz,
                  inner_ring_speed=speed, time=time)
    out = function(**{k: values[k] for k in function.name_in()})
    return {k: np.asarray(v.full()).ravel() for k, v in out.items()}


class Roller:
    """One roller's series equation, plain numpy (as in test_bearing_flexible)."""

    def __init__(self, p, speed):
        dw, dm, l = p["roller_diameter"], p["pitch_diameter"], p["roller_length"]
        e, nu = p["youngs_modulus"], p["poisson_ratio"]
        g = dw / dm
        cage = speed * (1 - g) / 2
        self.f_c = p["roller_mass"] * cage ** 2 * dm / 2
        self.k_c = p["palmgren_line_contact_coefficient"] * l ** (8 / 9)
        self.c_dr = math.pi * p["shear_form_factor"] / (8 * (e / (2 * (1 + nu))) * l)
        e_prime = e / (1 - nu ** 2)
        u = dm / 4 * (1 - g ** 2) * abs(speed)

        def film_at_1n(r):
            return (3.533 * l ** 0.13 * r ** 0.43 * p["lubricant_pressure_viscosity"] ** 0.54
                    * (p["lubricant_viscosity"] * u) ** 0.70 / e_prime ** 0.03)
        self.a_i = film_at_1n(dw * (dm - dw) / (2 * dm))
        self.a_o = film_at_1n(dw * (dm + dw) / (2 * dm))
        a, b = p["inner_ring_bore_diameter"] / 2, (dm - dw) / 2
        growth = p["steel_density"] * speed ** 2 / (8 * e) * (
            (1 - nu) * (3 + nu) * (a * a + b * b) * b + (1 + nu) * (3 + nu) * a * a * b - (1 - nu ** 2) * b ** 3)
        self.expansion = 2 * growth
        self.q_f = p["film_load_offset"]
        self.half_clearance = p["radial_clearance"] / 2

    def approach(self, n):
        return ((n / self.k_c) ** 0.9 + ((n + self.f_c) / self.k_c) ** 0.9 + n * self.c_dr
                - self.a_i * (n + self.q_f) ** -0.13 - self.a_o * (n + self.f_c + self.q_f) ** -0.13)

    def load(self, free):
        """N solving approach(N) = free, 0 without contact."""
        if free <= self.approach(0.0):
            return 0.0
        return brentq(lambda n: self.approach(n) - free, 0.0, 1e8, xtol=1e-14, rtol=1e-15, maxiter=500)

    def displacement_for(self, n):
        """Ring displacement along psi = 0 that loads a roller there with N on rigid rings."""
        return self.approach(n) + self.half_clearance - self.expansion / 2


ROLLER = Roller(DB, SPEED)
# loaded DB state: ~10 kN on the most loaded roller with K2_outer, off-axis, cage not at 0
LOADED = dict(x=ROLLER.displacement_for(10e3) + 13e-6, z=-6e-6, time=0.0021)


def basis(psi):
    return np.array([np.ones_like(psi), np.cos(psi), np.sin(psi), np.cos(2 * psi), np.sin(2 * psi)])


def weights(p):
    k = [p[f"inner_ring_distortion_k{i}"] + p[f"outer_ring_distortion_k{i}"] for i in range(3)]
    return np.array([k[0], k[1], k[1], k[2], k[2]])


def coupled_residuals(out, p, x, z):
    """(max |u - u(a(N))| / max |u|, max |N - N_brentq(free - u)| / max N) from the kernel's outputs."""
    loads, psi = out["roller_load"], out["roller_azimuth"]
    b = basis(psi)
    a = b @ loads
    u = (weights(p)[:, None] * b).T @ a + ROLLER.f_c * Z * p["outer_ring_distortion_k0"]
    u_error = np.max(np.abs(u - out["ring_distortion"])) / np.max(np.abs(u))
    free = x * np.cos(psi) + z * np.sin(psi) - ROLLER.half_clearance + ROLLER.expansion / 2 - u
    reference = np.array([ROLLER.load(f) for f in free])
    n_error = np.max(np.abs(loads - reference)) / np.max(reference)
    return u_error, n_error


# --- interface ------------------------------------------------------------------------------

def test_ports_are_the_flexible_laws_plus_distortion(law):
    flexible = flexible_bearing_law(Z)
    n = len(flexible.inputs)
    assert [(p.name, p.unit) for p in law.inputs[:n]] == [(p.name, p.unit) for p in flexible.inputs]
    assert [(p.name, p.unit) for p in law.inputs[n:]] == [(k, "m/N") for k in (
        "outer_ring_distortion_k0", "outer_ring_distortion_k1", "outer_ring_distortion_k2",
        "inner_ring_distortion_k0", "inner_ring_distortion_k1", "inner_ring_distortion_k2")]
    assert [(p.name, p.size) for p in law.outputs] == [(p.name, p.size) for p in flexible.outputs] + [
        ("ring_distortion", Z)]
    assert law.name == flexible.name == "bearing_forces_flexible"
    assert NEWTON_STEPS == 3


# --- (1) without distortion it is the flexible law -------------------------------------------

@pytest.mark.parametrize("x,z,time", [(LOADED["x"], LOADED["z"], LOADED["time"]), (20e-6, 75e-6, 0.0),
                                      (0.0, 0.0, 0.0)])
def test_reduces_to_flexible_law_without_distortion(kernel, flexible_kernel, x, z, time):
    a = call(kernel, dict(DB, **NO_DISTORTION), x, z, SPEED, time, vx=0.01, vz=-0.02)
    b = call(flexible_kernel, DB, x, z, SPEED, time, vx=0.01, vz=-0.02)
    for key, value in b.items():
        scale = max(np.max(np.abs(value)), 1e-300)
        assert np.allclose(a[key], value, rtol=1e-12, atol=1e-12 * scale), key
    assert np.all(a["ring_distortion"] == 0.0)


# --- (2) the coupled equations are solved ------------------------------------------------------

def test_loaded_state_solves_the_coupled_equations(kernel, kernel4):
    p = dict(DB, **dict(NO_DISTORTION, outer_ring_distortion_k2=K2_OUTER))
    x, z, time = LOADED["x"], LOADED["z"], LOADED["time"]
    out = call(kernel, p, x, z, SPEED, time)
    assert 9e3 < np.max(out["roller_load"]) < 11e3
    assert np.max(out["ring_distortion"]) > 5e-6  # strong coupling: comparable to the contact deflection
    u_error, n_error = coupled_residuals(out, p, x, z)
    assert u_error < 1e-8 and n_error < 1e-8, (u_error, n_error)
    u_error, n_error = coupled_residuals(call(kernel4, p, x, z, SPEED, time), p, x, z)
    assert u_error < 1e-12 and n_error < 1e-12, (u_error, n_error)


def test_all_distortion_terms_and_inner_ring(kernel4):
    p = dict(DB, outer_ring_distortion_k0=2e-11, outer_ring_distortion_k1=-3e-11, outer_ring_distortion_k2=4e-10,
             inner_ring_distortion_k0=1e-11, inner_ring_distortion_k1=2e-11, inner_ring_distortion_k2=2e-10)
    x, z, time = LOADED["x"], LOADED["z"], LOADED["time"]
    u_error, n_error = coupled_residuals(call(kernel4, p, x, z, SPEED, time), p, x, z)
    assert u_error < 1e-10 and n_error < 1e-10, (u_error, n_error)


def test_finite_at_zero_load(kernel):
    p = dict(DB, **dict(NO_DISTORTION, outer_ring_distortion_k2=K2_OUTER))
    for speed in (0.0, SPEED):
        out = call(kernel, p, 0.0, 0.0, speed)
        assert all(np.all(np.isfinite(v)) for v in out.values())
        assert np.all(out["roller_load"] == 0.0) and out["force_x"][0] == 0.0
        assert np.all(out["ring_distortion"] == 0.0)
    jac = kernel.factory("j", kernel.name_in(), ["jac:force_x:ring_displacement_x", "jac:force_z:time"])
    values = dict(p, ring_displacement_x=0.0, ring_displacement_z=0.0, ring_velocity_x=0.0, ring_velocity_z=0.0,
                  inner_ring_speed=0.0, time=0.0)
    assert all(np.all(np.isfinite(np.asarray(v.full()))) for v in jac(**{k: values[k] for k in jac.name_in()}).values())


# --- (3) the distortion softens the bearing and spreads the load -------------------------------

def test_distortion_softens_and_spreads_the_load(kernel4):
    x, z, time = LOADED["x"], 0.0, 0.0  # load along +x, roller 0 at psi = 0
    rigid = call(kernel4, dict(DB, **NO_DISTORTION), x, z, SPEED, time)
    ovalised = call(kernel4, dict(DB, **dict(NO_DISTORTION, outer_ring_distortion_k2=K2_OUTER)), x, z, SPEED, time)
    # softer: smaller resultant at the same displacement (here by more than a factor 1.5)
    assert abs(ovalised["force_x"][0]) < abs(rigid["force_x"][0]) / 1.5
    # the most loaded roller carries less, and a smaller share of the resultant
    assert ovalised["roller_load"][0] < rigid["roller_load"][0]
    def share(out):
        return out["roller_load"][0] / abs(out["force_x"][0])

    assert share(ovalised) < share(rigid)

    # load spread: the neighbours (psi = +-2 pi/Z) carry a larger fraction of the peak
    def ratio(out):
        return out["roller_load"][1] / out["roller_load"][0]

    assert ratio(ovalised) > ratio(rigid)
    assert np.isclose(ovalised["roller_load"][1], ovalised["roller_load"][Z - 1], rtol=1e-9)
    # ovalisation: outward at the loaded zone, inward (negative, more approach) at +-90 degrees
    assert ovalised["ring_distortion"][0] > 0 and ovalised["ring_distortion"][Z // 4] < 0


# --- (4) CasADi matches sympy ------------------------------------------------------------------

def _sympy_value(expr, values, memo):
    """Evaluate a sympy expression DAG with 30-digit Floats, each shared node once."""
    hit = memo.get(expr)
    if hit is not None:
        return hit
    if isinstance(expr, sp.Symbol):
        result = sp.Float(values[expr.name], 30)
    elif isinstance(expr, (sp.Number, sp.NumberSymbol)):
        result = sp.Float(expr, 30)
    elif not expr.args:
        result = expr
    else:
        result = expr.func(*[_sympy_value(a, values, memo) for a in expr.args])
    memo[expr] = result
    return result


def test_casadi_matches_sympy(law, kernel):
    p = dict(DB, damping=2e4, outer_ring_distortion_k0=2e-11, outer_ring_distortion_k1=-3e-11,
             outer_ring_distortion_k2=K2_OUTER, inner_ring_distortion_k0=1e-11, inner_ring_distortion_k1=2e-11,
             inner_ring_distortion_k2=1e-10)
    kinematic = dict(ring_displacement_x=LOADED["x"], ring_displacement_z=LOADED["z"], ring_velocity_x=0.02,
                     ring_velocity_z=-0.01, inner_ring_speed=SPEED, time=LOADED["time"])
    values = dict(p, **kinematic)
    numeric = call(kernel, p, LOADED["x"], LOADED["z"], SPEED, LOADED["time"], 0.02, -0.01)
    memo = {}
    for name, expr in law.expressions().items():
        exprs = expr if isinstance(expr, list) else [expr]
        reference = np.array([float(_sympy_value(e, values, memo)) for e in exprs])
        scale = np.max(np.abs(reference))
        assert np.allclose(numeric[name], reference, rtol=1e-10, atol=1e-12 * scale), name


# --- (5) derivatives ---------------------------------------------------------------------------

def test_stiffness_is_finite_and_matches_finite_differences(kernel):
    p = dict(DB, **dict(NO_DISTORTION, outer_ring_distortion_k2=K2_OUTER))
    jac = kernel.factory("j", kernel.name_in(), ["jac:force_x:ring_displacement_x"])
    x, z, time = LOADED["x"], LOADED["z"], LOADED["time"]
    values = dict(p, ring_displacement_x=x, ring_displacement_z=z, ring_velocity_x=0.0, ring_velocity_z=0.0,
                  inner_ring_speed=SPEED, time=time)
    k = float(jac(**{n: values[n] for n in jac.name_in()})["jac_force_x_ring_displacement_x"])
    h = 1e-9
    fd = (call(kernel, p, x + h, z, SPEED, time)["force_x"][0]
          - call(kernel, p, x - h, z, SPEED, time)["force_x"][0]) / (2 * h)
    assert np.isfinite(k) and k < 0
    assert k == pytest.approx(fd, rel=1e-5)
    # softer than the rigid-ring flexible bearing at the same point
    rigid = call(kernel, dict(DB, **NO_DISTORTION), x + h, z, SPEED, time)["force_x"][0] - call(
        kernel, dict(DB, **NO_DISTORTION), x - h, z, SPEED, time)["force_x"][0]
    assert abs(k) < abs(rigid / (2 * h))


def test_potential_is_the_force_potential(kernel4):
    """-d(potential)/dX = force_x (at the converged coupling, damping off)."""
    p = dict(DB, **dict(NO_DISTORTION, outer_ring_distortion_k2=K2_OUTER, inner_ring_distortion_k0=1e-11))
    x, z, time, h = LOADED["x"], LOADED["z"], LOADED["time"], 1e-9
    d = (call(kernel4, p, x + h, z, SPEED, time)["potential_energy"][0]
         - call(kernel4, p, x - h, z, SPEED, time)["potential_energy"][0]) / (2 * h)
    assert -d == pytest.approx(call(kernel4, p, x, z, SPEED, time)["force_x"][0], rel=1e-6)


# --- (5) warm-started roller solves: fewer Newton steps, the same coupled residuals ----------

def test_warm_started_roller_steps_keep_the_coupled_residuals():
    """ROLLER_STEPS_PER_PASS against 5 roller Newton steps in every pass, on 60 random DB states
    (K2 1e-11 ... 3e-9 m/N, some with K0, K1 and an inner K2; most loaded roller 100 N ... 50 kN;
    0 ... 400 rad/s; off-axis displacement, cage position) and a 48-state grid, 4 coupling steps as
    in the model: the worst coupled residual must not grow (measured: 1.3e-8 for both)."""
    from tmdyn.symbolic.bearing_flexible import NEWTON_STEPS as COLD
    from tmdyn.symbolic.ring_distortion import ROLLER_STEPS_PER_PASS
    assert sum(ROLLER_STEPS_PER_PASS[:3]) + 2 * ROLLER_STEPS_PER_PASS[-1] < 5 * COLD  # actually fewer steps
    warm = distorted_bearing_law(Z, newton_steps=4).to_casadi()
    full = distorted_bearing_law(Z, newton_steps=4, roller_steps=(COLD,)).to_casadi()
    rng = np.random.default_rng(11)
    states = []
    for _ in range(60):
        p = dict(DB, **dict(NO_DISTORTION, outer_ring_distortion_k2=10 ** rng.uniform(-11, np.log10(4 * K2_OUTER))))
        if rng.random() < 0.3:
            p.update(outer_ring_distortion_k0=rng.uniform(0, 3e-11),
                     outer_ring_distortion_k1=rng.uniform(-3e-11, 3e-11),
                     inner_ring_distortion_k2=rng.uniform(0, 3e-10))
        states.append((p, 10 ** rng.uniform(2, np.log10(5e4)), rng.uniform(0, 400), rng.uniform(-2e-5, 2e-5),
                       rng.uniform(0, 0.01)))
    for k2 in (K2_OUTER, 4 * K2_OUTER):  # the grid whose light loads at 400 rad/s need the third pass's 4 steps
        for n_max in (300.0, 3e3, 10e3, 40e3):
            for speed in (0.0, 171.0, 400.0):
                for dz, time in ((-6e-6, 0.0021), (4e-6, 0.0)):
                    ring = dict(DB, **dict(NO_DISTORTION, outer_ring_distortion_k2=k2))
                    states.append((ring, n_max, speed, dz, time))
    global ROLLER
    saved = ROLLER
    worst = {"warm": 0.0, "full": 0.0}
    try:
        for p, n_max, speed, dz, time in states:
            ROLLER = Roller(DB, speed)
            x = ROLLER.displacement_for(n_max) + 13e-6
            for name, kern in (("warm", warm), ("full", full)):
                worst[name] = max(worst[name], *coupled_residuals(call(kern, p, x, dz, speed, time), p, x, dz))
    finally:
        ROLLER = saved
    assert worst["full"] < 1e-7
    assert worst["warm"] <= worst["full"] * (1 + 1e-6) + 1e-13, worst
