"""Forward sensitivities through the compiled loop against central differences of the same runs.

The tangents are the exact derivative of the discrete Zhai scheme (and of the
static start, by the implicit-function theorem), so on a smooth case they agree
with central differences up to the differences' own error: truncation
O(h^2 f''') plus rounding eps |f| / h. With h = 1e-6 of each parameter both are
far below 1e-5 of the derivative's range, the tolerance used here.
"""
from __future__ import annotations

import numpy as np
import pytest

from tmdyn.runtime import Model, Parameters
from tmdyn.runtime.errors import OptionError
from tmdyn.runtime.forward_sensitivity import SensitivityResult

T_END, DT = 0.01, 1e-5
WRT = ["bearing_radial_clearance_db", "rotor_initial_eccentricity", "air_gap", "mount_stiffness_z"]
CHECKED = ("rotor_x", "rotor_z", "housing_z", "mesh_force", "air_gap_margin", "roller_contact_force_db")


@pytest.fixture(scope="module")
def rig():
    return Model.load("motor_rig_rigid")


@pytest.fixture(scope="module")
def smooth():
    """Constant mesh stiffness and no gear errors: a right-hand side without jumps in time."""
    p = Parameters.load("hx_locomotive")
    return p.replace(mesh_stiffness_double_pair=p["mesh_stiffness_single_pair"], gear_profile_error_amplitude=0.0,
                     gear_back_profile_error_amplitude=0.0)


@pytest.fixture(scope="module")
def sens(rig, smooth):
    return rig.sensitivity(smooth, T_END, WRT, dt=DT)


@pytest.mark.parametrize("name", WRT)
def test_tangents_match_central_differences(rig, smooth, sens, name):
    value = smooth[name]
    h = 1e-6 * abs(value)
    plus = rig.simulate(smooth.replace(**{name: value + h}), T_END, dt=DT).dataset
    minus = rig.simulate(smooth.replace(**{name: value - h}), T_END, dt=DT).dataset
    for var in CHECKED:
        fd = (plus[var].values - minus[var].values) / (2 * h)
        ad = sens.derivative(var).sel(wrt=name).values
        scale = np.max(np.abs(fd))
        assert scale > 0, f"{var} does not depend on {name}: the check would be empty"
        assert np.max(np.abs(ad - fd)) <= 1e-5 * scale, (name, var, np.max(np.abs(ad - fd)) / scale)


def test_nominal_run_is_the_plain_run(rig, smooth, sens):
    plain = rig.simulate(smooth, T_END, dt=DT).dataset
    for var in ("rotor_x", "mesh_force", "roller_contact_force_ndb"):
        np.testing.assert_array_equal(sens.result.dataset[var].values, plain[var].values)


def test_static_start_tangent_is_the_statics_derivative(rig, smooth):
    """At t = 0 the tangent is dq0/dp by the implicit-function theorem; compare with re-solved statics."""
    name = "rotor_mass"
    s = rig.sensitivity(smooth, 1e-4, [name], dt=DT)
    h = 1e-6 * smooth[name]
    q_plus = rig.static_equilibrium(smooth.replace(**{name: smooth[name] + h}))
    q_minus = rig.static_equilibrium(smooth.replace(**{name: smooth[name] - h}))
    fd = (q_plus - q_minus) / (2 * h)
    ad = np.array([s.derivative(state).sel(wrt=name).values[0] for state in rig.state_names])
    assert np.max(np.abs(fd)) > 0
    np.testing.assert_allclose(ad, fd, rtol=0, atol=1e-6 * np.max(np.abs(fd)))


def test_more_parameters_than_directions_give_the_same_columns(rig, smooth, sens):
    """Five parameters run in two passes of four; each column is computed independently of its batch."""
    five = ["rotor_mass", *WRT]
    s = rig.sensitivity(smooth, T_END, five, dt=DT)
    assert s.wrt == five
    for name in WRT:
        np.testing.assert_array_equal(s.derivative("rotor_z").sel(wrt=name).values,
                                      sens.derivative("rotor_z").sel(wrt=name).values)


def test_save_and_load_round_trip(sens, tmp_path):
    path = sens.save(tmp_path / "sens.nc")
    back = SensitivityResult.load(path)
    assert back.wrt == WRT
    np.testing.assert_array_equal(back.derivative("mesh_force").values, sens.derivative("mesh_force").values)
    np.testing.assert_array_equal(back.result.dataset["rotor_x"].values, sens.result.dataset["rotor_x"].values)
    assert back.derivative("mesh_force").attrs["units"].startswith("(N)/")
    assert back.tangents.attrs["wrt_units"] == ["m", "m", "m", "N/m"]


def test_bad_parameter_names_are_refused(rig, smooth):
    with pytest.raises(OptionError, match="not_a_parameter"):
        rig.sensitivity(smooth, T_END, ["not_a_parameter"], dt=DT)
    with pytest.raises(OptionError, match="twice"):
        rig.sensitivity(smooth, T_END, ["air_gap", "air_gap"], dt=DT)
    with pytest.raises(OptionError, match="'balanced'"):  # that start's state is of other parameters
        rig.sensitivity(smooth, T_END, ["air_gap"], dt=DT, initial_state="balanced")


def test_flexible_motor_tangents_by_shaft_diameter_match_central_differences():
    """The FM's elastic shaft (paper Eqs. 1-3) and elastic bearings, solved inside each step, differentiate too.

    The tangent functions run in CasADi's virtual machine here (their C takes minutes to compile); the
    differences use the compiled plain runs, so the check also covers the VM fallback of the tangents.
    The tangent is that of the converged bearing solves (the solver memory gets none); the warm solves
    take one coupling step, converged to ~1e-10 of the loads in smooth motion but less in the steps
    where a roller comes into contact, so the tolerance is 3e-4 of the derivative's scale (measured:
    5e-7 to 8.3e-5, the largest for the mesh force by the NDB clearance).
    """
    model = Model.load("motor_rig_flexible")
    model.__dict__["_sensitivity_library"] = None  # the serialized tangent functions, not compiled
    p = Parameters.load("hx_locomotive")
    t_end, wrt = 0.002, ["shaft_diameter", "bearing_radial_clearance_ndb"]
    sens = model.sensitivity(p, t_end, wrt)
    for name in wrt:
        h = 1e-6 * p[name]
        plus = model.simulate(p.replace(**{name: p[name] + h}), t_end).dataset
        minus = model.simulate(p.replace(**{name: p[name] - h}), t_end).dataset
        for var in ("rotor_z", "rotor_shaft_deflection_z", "mesh_force", "roller_contact_force_ndb"):
            fd = (plus[var].values - minus[var].values) / (2 * h)
            ad = sens.derivative(var).sel(wrt=name).values
            scale = np.max(np.abs(fd))
            assert scale > 0
            assert np.max(np.abs(ad - fd)) <= 3e-4 * scale, (name, var)


def test_locomotive_tangents_from_the_steady_running_state_match_central_differences():
    """The locomotive's start is steady running (slip rates, the unit's uniform acceleration, gauges of
    runtime.statics); its tangent by the implicit-function theorem must match re-solved steady states.

    The compiled lane tangents (symbolic/codegen/lane_tangent.py); the x coordinates are left out, the
    anchor of the unit's free translation being arbitrary. h = 1e-4 of each parameter: the steady
    states are solved to ~1e-9 m/s^2, whose noise a smaller h would amplify past the tolerance.
    """
    model = Model.load("locomotive_rigid")
    assert model.manifest["sensitivity"]["code"] == "lanes"
    p = Parameters.load("hx_locomotive")
    t_end, wrt = 0.002, ["rotor_initial_eccentricity", "bearing_radial_clearance_db"]
    sens = model.sensitivity(p, t_end, wrt)
    for name in wrt:
        h = 1e-4 * p[name]
        plus = model.simulate(p.replace(**{name: p[name] + h}), t_end).dataset
        minus = model.simulate(p.replace(**{name: p[name] - h}), t_end).dataset
        for var in ("rotor_1_z", "housing_2_pitch", "mesh_force_motor1", "air_gap_margin_motor3",
                    "wheel_load_left", "roller_contact_force_db_motor4"):
            fd = (plus[var].values - minus[var].values) / (2 * h)
            ad = sens.derivative(var).sel(wrt=name).values
            scale = np.max(np.abs(fd))
            assert scale > 0, (name, var)
            assert np.max(np.abs(ad - fd)) <= 1e-4 * scale, (name, var, np.max(np.abs(ad - fd)) / scale)


def test_samples_sparser_than_a_chunk_are_the_dense_runs_samples(rig, smooth):
    """53 steps per sample (prime: one step per chunk row) is more than a chunk's 50 rows; the samples
    and their tangents must be those of the run sampled every step, at the same steps, bit for bit."""
    dt, every = 1e-5, 53
    t_end = 56 * every * dt
    wrt = WRT[:2]
    sparse = rig.sensitivity(smooth, t_end, wrt, dt=dt, output_interval=every * dt)
    dense = rig.sensitivity(smooth, t_end, wrt, dt=dt, output_interval=dt)
    assert sparse.result.dataset.sizes["time"] == 57
    np.testing.assert_allclose(sparse.result.dataset["time"].values, np.arange(57) * every * dt, rtol=1e-12)
    for var in ("rotor_z", "mesh_force"):
        np.testing.assert_array_equal(sparse.result.dataset[var].values, dense.result.dataset[var].values[::every])
        np.testing.assert_array_equal(sparse.derivative(var).values, dense.derivative(var).values[:, ::every])
