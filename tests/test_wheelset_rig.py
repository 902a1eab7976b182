"""The spatial wheel-rail contact on its test bed, the wheelset rig (symbolic/wheelset_rig.py,
symbolic/wheel_rail_spatial.py; docs/model/wheel-rail.md#spatial-contact).

References, each independent of the generated code: the contact table of runtime.contact_geometry (the
profiles' own computation), the numpy creep law of runtime.creep (Kalker's coefficients and Shen-Hedrick-Elkins,
tested against Kalker's table in test_creep.py), Hertz's law and the weight, and Klingel's kinematic wavelength.
"""
from __future__ import annotations

import math

import numpy as np
import pytest

from tmdyn import Model, Parameters
from tmdyn.runtime import contact_lookup, creep, linearisation

LAMBDA_CHECKS = (0.02, 0.04)


@pytest.fixture(scope="module")
def rig():
    return Model.load("wheelset_rig")


@pytest.fixture(scope="module")
def params():
    return Parameters.load("hx_locomotive")


def _outputs(model, q, v, p) -> dict:
    y = model.evaluate("outputs", q, v, 0.0, p)[0]
    return {o["name"]: y[o["offset"]] for o in model.manifest["outputs"] if o["size"] == 1}


def _state(model, **values):
    q = np.zeros(model.n)
    for name, value in values.items():
        q[model.state_names.index(f"wheelset_{name}")] = value
    return q


def test_the_model_reads_the_profiles_contact_table_at_its_nodes_and_linearly_between(rig, params):
    """Rolling radius, contact angle and contact position of both wheels' tread contacts at lateral displacements
    on the model's grid equal the profile computation's values there (the contact table is computed on the same
    0.1 mm grid), and half-way between two nodes their mean: the parametric indexing of the table (floor, channel
    interleaving, the end clamp) against the contact table itself."""
    entry = rig.lookup_tables[0]
    ds = contact_lookup.profile_contact_table("S1002", "60E1", 12e-3, entry["spacing"]).dataset
    ys = ds["lateral_displacement"].values
    p = rig.parameter_vector(params)
    r_w = params["wheel_radius"]
    r0 = ds.attrs["rolling_radius_m"]
    for k in (0, 37, 120, 180, 201, 239):  # the first node, either side of the flange jump, the centre
        for y, weight in ((ys[k], 0.0), (0.5 * (ys[k] + ys[k + 1]), 0.5)):
            out = _outputs(rig, _state(rig, y=y), np.zeros(rig.n), p)
            for column, side in enumerate(("left", "right")):
                def expected(name):
                    v = ds[f"zone_{name}"].sel(zone="tread").values[:, column]
                    return (1 - weight) * v[k] + weight * v[k + 1]
                assert out[f"rolling_radius_{side}"] - r_w == pytest.approx(expected("rolling_radius") - r0,
                                                                           abs=1e-12)
                assert out[f"contact_angle_{side}"] == pytest.approx(expected("contact_angle"), abs=1e-12)
                assert out[f"contact_lateral_position_{side}"] == pytest.approx(
                    expected("track_contact_lateral"), abs=1e-12)


def test_static_wheel_loads_sum_to_the_axle_load_and_follow_hertz(rig, params):
    """Steady running of the centred wheelset: P_left + P_right = 2 (F_b + k_z z) + m_w g (the two axle-box
    springs, preloaded with F_b and relaxed by the wheelset's settling z < 0, and the weight; P includes the
    vertical parts of the spin creep forces), both wheels alike, and the compression is Hertz's for the table's
    constant, N = (delta_n / G)^(3/2), delta_n = -z cos(gamma)."""
    p = rig.parameter_vector(params)
    q, v = rig.steady_state(params)
    out = _outputs(rig, q, v, p)
    z = q[rig.state_names.index("wheelset_z")]
    axle_load = (2 * (params["axle_box_load"] + params["primary_vertical_stiffness"] * z)
                 + params["wheelset_mass"] * params["gravitational_acceleration"])
    assert out["wheel_load_left"] + out["wheel_load_right"] == pytest.approx(axle_load, rel=1e-9)
    assert out["wheel_load_left"] == pytest.approx(out["wheel_load_right"], rel=1e-9)
    entry = rig.lookup_tables[0]
    table = rig.lookup("contact_geometry").values.reshape(entry["samples"], -1)
    centre = table[entry["samples"] // 2]
    g = centre[entry["channels"].index("hertz_constant_left")]
    gamma = centre[entry["channels"].index("contact_angle_left")]
    delta_n = -z * math.cos(gamma)
    assert out["normal_force_left"] == pytest.approx((delta_n / g) ** 1.5, rel=1e-9)
    # and the steady spin: no longitudinal creep, the wheels roll on their own radius r, not R_w
    spin = v[rig.state_names.index("wheelset_pitch")]
    speed = params["running_speed"]
    assert spin == pytest.approx(speed * (1 / out["rolling_radius_left"] - 1 / params["wheel_radius"]), rel=1e-6)


def _free_wheelset_wavelength(rig, params, conicity: float, speed: float) -> tuple[float, float]:
    """(wavelength [m], growth rate [1/s]) of the free coned wheelset's kinematic mode, from the eigenvalues of
    the model linearised about steady running (the mode nearest Klingel's frequency)."""
    entry = rig.lookup_tables[0]
    centre = rig.lookup("contact_geometry").values.reshape(entry["samples"], -1)[entry["samples"] // 2]
    ch = entry["channels"]
    factors = tuple(centre[ch.index(f"{k}_creep_factor_left")] for k in ("longitudinal", "lateral", "spin"))
    b = params["rail_lateral_half_distance"]
    rig.use_lookup(contact_lookup.conical(entry, conicity, b, centre[ch.index("hertz_constant_left")], factors,
                                          rolling_radius=params["wheel_radius"]))
    try:
        free = params.replace(primary_lateral_stiffness=0.0, primary_longitudinal_stiffness=0.0,
                              primary_longitudinal_damping=0.0, running_speed=speed)
        p = rig.parameter_vector(free)
        q, v = rig.steady_state(free)
        d_q, d_q_dot = linearisation.jacobians(rig, q, v, 0.0, p)
    finally:
        rig.use_lookup(contact_lookup.default_lookup(entry))
    n = rig.n
    eigenvalues = np.linalg.eigvals(np.block([[np.zeros((n, n)), np.eye(n)], [d_q, d_q_dot]]))
    klingel = speed * math.sqrt(conicity / (b * free["wheel_radius"]))
    mode = eigenvalues[np.argmin(np.abs(np.abs(eigenvalues.imag) - klingel) + 1e9 * (eigenvalues.imag <= 0))]
    return 2 * math.pi * speed / mode.imag, mode.real


@pytest.mark.parametrize("conicity", LAMBDA_CHECKS)
def test_a_free_coned_wheelset_runs_with_klingels_wavelength(rig, params, conicity):
    """Klingel: L = 2 pi sqrt(b r0 / lambda), within 2 %. The model's kinematics are exact to first order, so
    the lateral slip of the contact point includes r0 phi_dot from the roll phi = lambda y / b that the cones
    impose on knife-edge rails; that lengthens the wavelength by sqrt(1 + lambda r0 / b) (0.8 % at lambda =
    0.02), which the model meets within 0.3 % at 5 m/s (what is left: the wheelset's inertia against the creep
    forces, which vanishes as V -> 0). The mode neither grows nor decays faster than 2 % per cycle (a free
    wheelset is neutrally stable to first order)."""
    speed = 5.0
    wavelength, growth = _free_wheelset_wavelength(rig, params, conicity, speed)
    b, r0 = params["rail_lateral_half_distance"], params["wheel_radius"]
    klingel = 2 * math.pi * math.sqrt(b * r0 / conicity)
    assert wavelength == pytest.approx(klingel, rel=0.02)
    assert wavelength == pytest.approx(klingel * math.sqrt(1 + conicity * r0 / b), rel=0.003)
    assert abs(growth) * wavelength / speed < 0.02


def test_the_creep_forces_are_kalkers_on_hertzs_ellipse_and_saturate_at_mu_n(rig, params):
    """The generated contact law against runtime.creep.creep_forces (numpy) on the ellipse of the contact table
    scaled to the load, a, b ~ N^(1/3): the same forces to 1e-9 in the linear range and in saturation, and
    |T| -> mu N at large creepage."""
    law = rig.function("wheel_rail_spatial_contact")
    ds = contact_lookup.profile_contact_table("S1002", "60E1", 12e-3, 0.1e-3).dataset
    entry = rig.lookup_tables[0]
    table = rig.lookup("contact_geometry").values.reshape(entry["samples"], -1)
    ch = entry["channels"]
    centre = entry["samples"] // 2
    k = int(np.argmin(np.abs(ds["lateral_displacement"].values)))
    mu, speed, r_w = params["wheel_rail_friction_coefficient"], params["running_speed"], params["wheel_radius"]
    youngs, nu = ds.attrs["youngs_modulus_Pa"], ds.attrs["poisson_ratio"]
    reference = ds.attrs["reference_load_N"]
    gamma = table[centre, ch.index("contact_angle_left")]
    g = table[centre, ch.index("hertz_constant_left")]
    for delta_z, slip, yaw_rate in ((1.0e-4, (1e-3, -2e-3, 0.0), 0.0), (0.9e-4, (0.02, 0.05, 0.0), 0.1),
                                    (1.1e-4, (-0.3, 0.2, 0.01), 0.0)):
        spin_rate = speed / r_w
        args = [1.0, delta_z, gamma, g, slip[0] * speed, slip[1] * speed, slip[2] * speed, yaw_rate, spin_rate,
                speed, table[centre, ch.index("longitudinal_creep_factor_left")],
                table[centre, ch.index("lateral_creep_factor_left")], table[centre, ch.index("spin_creep_factor_left")],
                0.0, mu, 1.0]
        out = dict(zip(law.name_out(), (float(x) for x in law(*args))))
        # on a track plane rolled by theta the same forces, turned by theta into the track frame
        turned = dict(zip(law.name_out(), (float(x) for x in law(*args[:13], 0.01, *args[14:]))))
        assert turned["force_y"] == pytest.approx(out["force_y"] - 0.01 * out["force_z"], rel=1e-12)
        assert turned["force_z"] == pytest.approx(out["force_z"] + 0.01 * out["force_y"], rel=1e-12)
        n = (delta_z * math.cos(gamma) / g) ** 1.5
        scale = (n / reference) ** (1 / 3)
        a = ds["contact_semi_axis_longitudinal"].values[k, 0] * scale
        b = ds["contact_semi_axis_lateral"].values[k, 0] * scale
        xi_y = (slip[1] * math.cos(gamma) + slip[2] * math.sin(gamma))
        phi = (yaw_rate * math.cos(gamma) - spin_rate * math.sin(gamma)) / speed
        ref = creep.creep_forces(slip[0], xi_y, phi, a, b, n, mu, youngs / (2 * (1 + nu)), nu=0.25)
        assert out["normal_force"] == pytest.approx(n, rel=1e-12)
        assert out["creep_force_longitudinal"] == pytest.approx(ref.force_x, rel=1e-9, abs=1e-6)
        assert out["creep_force_lateral"] == pytest.approx(ref.force_y, rel=1e-9, abs=1e-6)
    assert math.hypot(out["creep_force_longitudinal"], out["creep_force_lateral"]) == pytest.approx(mu * n,
                                                                                                    rel=1e-6)


def test_the_jacobian_is_finite_where_a_wheel_has_lost_contact(rig, params):
    """d q_ddot / d (q, q_dot) by AD with the left wheel 1 mm off its rail and at the onset of contact (the
    Hertz power max(delta, 0)^(3/2) at 0 once gave 0 * inf = NaN there)."""
    p = rig.parameter_vector(params)
    jacobian = rig.function("acceleration_jacobian")
    for q in (_state(rig, z=0.0), _state(rig, z=-1e-4, roll=2e-3 / 0.75)):
        d_q, d_q_dot = (np.asarray(x) for x in jacobian(q, np.zeros(rig.n), 0.0, p))
        assert np.all(np.isfinite(d_q)) and np.all(np.isfinite(d_q_dot))
