"""The locomotive's steady running state at any rotor eccentricity (runtime.statics).

What the solve promises, checked on the rigid-motor locomotive against balances the
solver does not use: every equation balanced to RESIDUAL_TOLERANCE except the unit's
uniform longitudinal acceleration a, which must be exactly the net longitudinal
centrifugal force on the rotors divided by the unit's mass (nothing else is out of
balance); the vertical balance with the wheel loads; the drawbar; the unbalance at the
phase its parameter gives; continuity and smoothness in e0; and a clean error, at the
right place, where the branch from e0 = 0 ends in a fold (static pull-in).
"""
from __future__ import annotations

import re
import warnings

import numpy as np
import pytest
from locomotive_balance import longitudinal, unit_mass

from tmdyn.runtime import Model, Parameters
from tmdyn.runtime.errors import TmdynError
from tmdyn.runtime.statics import RESIDUAL_TOLERANCE, SteadyStateWarning

WHEELS = ("left", "right")
MOTORS = (1, 2, 3, 4)


@pytest.fixture(scope="module")
def rigid():
    return Model.load("locomotive_rigid")


@pytest.fixture(scope="module")
def base():
    return Parameters.load("hx_locomotive")


def at(params, e0_mm):
    return params.replace(rotor_initial_eccentricity=f"{e0_mm!r} mm")


@pytest.mark.parametrize("e0_mm", [0.0, 0.01, 0.4])
def test_only_the_unit_accelerates_and_by_the_rotors_net_centrifugal_force(rigid, base, e0_mm):
    """e0 = 0 and 0.01 mm failed before (Newton stalled at ~0.2 rad/s^2 in a rotor tilt). Now: q_ddot is
    below the tolerance on every coordinate but the unit's x, where it is one uniform acceleration a
    (vehicle frame) with a * M = -sum F_c,x + (sum T_x - F_d): the rotors' centrifugal forces in their motor
    frames (x_m = -x), and what the creep forces push beyond the drawbar (the drawbar balances the tractive
    effort at the nominal radius R_w, the wheels roll on the profiles' contact radius), the only forces on
    the unit that nothing reacts."""
    p = at(base, e0_mm)
    q, v = rigid.steady_state(p)
    r = rigid.acceleration(q, v, 0.0, p)
    idx, sign = longitudinal(rigid)
    assert np.max(np.abs(np.delete(r, idx))) < RESIDUAL_TOLERANCE
    a = sign * r[idx]
    assert np.ptp(a) < RESIDUAL_TOLERANCE
    out = rigid.outputs(q, v, 0.0, p)
    centrifugal = -sum(out[f"centrifugal_force_x_motor{i}"] for i in MOTORS)
    assert abs(centrifugal) > 10.0  # a real imbalance (about 190 N at e0 = 0), not a vanishing one
    creep = sum(out[f"creep_force_{s}"].sum() for s in WHEELS)
    drawbar = 4 * (p["motor_torque"] - p["motor_drag_torque"]) * p["gear_teeth"] / (p["pinion_teeth"]
                                                                          * p["wheel_radius"])
    net = centrifugal + creep - drawbar
    assert a.mean() * unit_mass(p) == pytest.approx(net, rel=1e-6)
    assert abs(a.mean()) < 0.02  # m/s^2: a slow drift of the running speed, 0.1 % of V per second at most


def test_zero_eccentricity_keeps_the_vertical_balance_and_the_drawbar(rigid, base):
    """e0 = 0: sum P = W - sum F_c,z (paper Eq. 15 acts on the statically displaced rotor), the creep forces
    carry the drawbar 4 (T - T_d) z_g / (z_p R_w) up to the ratio of R_w to the wheels' contact radius (within 3e-4,
    tests/test_locomotive.py), and each pinion carries (T - T_d) / R_p (the motors' drag T_d)."""
    p = at(base, 0.0)
    q, v = rigid.steady_state(p)
    out = rigid.outputs(q, v, 0.0, p)
    loads = np.concatenate([out[f"wheel_load_{s}"] for s in WHEELS])
    centrifugal = sum(out[f"centrifugal_force_z_motor{i}"] for i in MOTORS)
    weight = unit_mass(p) * p["gravitational_acceleration"]
    assert loads.sum() == pytest.approx(weight - centrifugal, rel=1e-9)
    assert np.all(loads > 0.2 * loads.mean())  # every wheel on the rail
    creep = sum(out[f"creep_force_{s}"].sum() for s in WHEELS)
    drawbar = 4 * (p["motor_torque"] - p["motor_drag_torque"]) * p["gear_teeth"] / (p["pinion_teeth"]
                                                                          * p["wheel_radius"])
    assert creep == pytest.approx(drawbar, rel=3e-4)
    mesh = [out[f"mesh_force_motor{i}"] for i in MOTORS]
    np.testing.assert_allclose(mesh, (p["motor_torque"] - p["motor_drag_torque"]) / p["pinion_base_radius"],
                               rtol=1e-9)


def test_the_unbalance_sits_at_its_parameter_phase(rigid, base):
    """The gauge of each group is the rotor's spin deviation = 0, so at t = 0 the rotor angle psi_rot is
    rotor_unbalance_phase (the old solve turned the rotors by up to 0.46 rad to cancel the net force). Read
    through paper Eq. 16, T_g = M g delta_rot sin(psi_rot): 0 at phase 0, M g delta_rot at 90 deg. At 90 deg
    the four frozen unbalances (6 kN each) push the unit along x, which the solve reports in a warning."""
    names = rigid.state_names
    spins = [names.index(f"rotor_{i}_pitch") for i in MOTORS]
    weight = base["rotor_mass"] * base["gravitational_acceleration"]
    for phase, sine in ((0.0, 0.0), (np.pi / 2, 1.0)):
        p = at(base, 0.3).replace(rotor_unbalance_phase=phase)
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            q, v = rigid.steady_state(p)
        drift = [w for w in caught if issubclass(w.category, SteadyStateWarning)]
        assert bool(drift) == bool(phase)
        assert np.all(q[spins] == 0.0)
        out = rigid.outputs(q, v, 0.0, p)
        for i in MOTORS:
            expected = weight * out[f"rotor_eccentricity_motor{i}"] * sine
            assert out[f"gravity_torque_motor{i}"] == pytest.approx(expected, rel=1e-12, abs=1e-12)


def test_the_steady_state_is_continuous_and_smooth_in_e0(rigid, base):
    """The branch from e0 = 0 is followed, so neighbouring e0 give neighbouring states: over 1 um of e0 no
    length state moves by more than 20 um and no angle by more than 50 urad (the static lift of the unit by
    the frozen unbalance, M Omega^2 = 2e7 N/m per motor on suspensions of ~1e6 N/m, is the largest), and
    the changes are linear: the second difference is below 1 % of the first."""
    units = np.array([s["unit"] for s in rigid.manifest["states"]])
    states = {e: rigid.steady_state(at(base, e))[0] for e in (0.299, 0.300, 0.301)}
    first = states[0.301] - states[0.300]
    second = states[0.301] - 2 * states[0.300] + states[0.299]
    for unit, limit in (("m", 20e-6), ("rad", 50e-6)):
        mask = units == unit
        assert 0 < np.max(np.abs(first[mask])) < limit
        assert np.max(np.abs(second[mask])) < 0.01 * np.max(np.abs(first[mask]))


def test_a_guess_is_polished_to_the_same_state(rigid, base):
    p = at(base, 0.2)
    q, v = rigid.steady_state(p)
    rng = np.random.default_rng(1)
    q_guess, v_guess = rigid.steady_state(p, guess=q + rng.normal(0.0, 1e-7, q.size))
    np.testing.assert_allclose(q_guess, q, rtol=0, atol=1e-9)
    np.testing.assert_allclose(v_guess, v, rtol=0, atol=1e-9)


def test_beyond_the_fold_the_error_says_where_the_branch_ends(rigid, base):
    """With the default motor the rotor is pulled towards the stator between 1.2 and 1.5 mm: the branch from
    e0 = 0 exists at 1.2 mm and ends in a fold below 1.5 mm, where the air-gap margin has shrunk from 1.8 mm
    to a fraction of it. The error names the fold's e0; just below it the state still exists."""
    rigid.steady_state(at(base, 1.2))
    with pytest.raises(TmdynError, match="fold") as info:
        rigid.steady_state(at(base, 1.5))
    message = str(info.value)
    fold = float(re.search(r"fold at e0 = ([0-9.]+) mm", message).group(1))
    margin = float(re.search(r"air_gap_margin_motor\d is ([0-9.]+) mm", message).group(1))
    assert 1.2 < fold < 1.5
    assert 0 < margin < 0.5 * base["air_gap"] * 1e3
    q, v = rigid.steady_state(at(base, round(fold - 0.005, 4)))
    assert np.all(np.isfinite(q))


def test_a_run_starts_at_zero_eccentricity(rigid, base):
    """simulate() starts from the steady state; at e0 = 0 it failed before its first step."""
    ds = rigid.simulate(at(base, 0.0), t_end=0.002, dt=2e-5, output_interval=2e-4).dataset
    assert np.all(np.isfinite(ds["mesh_force_motor1"].values))
