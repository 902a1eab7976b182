"""Steady running at light torque: coasting on the back flanks and the pinion seated on its flank (runtime.statics).

At coasting the net rotor torque is the motors' drag alone (T - T_d = -50 N m), the mesh force 563 N on the
back flank. The settling run leaves each pinion a fraction of a micrometre inside its backlash, where no flank
touches and the spin's row of the Jacobian is zero; the solve seats every pinion on the flank of the net
torque's sign before Newton (``_SteadyProblem.seat_pinions``). Checked against balances the solver does not
use: the mesh force times the base radius is T - T_d, the wheel loads carry the weight, the flank deflection
is beyond the half backlash, every equation but the unit's uniform x acceleration is balanced.
"""
from __future__ import annotations

import numpy as np
import pytest
from locomotive_balance import longitudinal, unit_mass

from tmdyn.runtime import Model, Parameters
from tmdyn.runtime.errors import NoSteadyState
from tmdyn.runtime.statics import RESIDUAL_TOLERANCE

WHEELS = ("left", "right")
MOTORS = (1, 2, 3, 4)


@pytest.fixture(scope="module")
def rigid():
    return Model.load("locomotive_rigid")


@pytest.fixture(scope="module")
def base():
    return Parameters.load("hx_locomotive")


def check_balanced(model, p, q, v):
    """Every acceleration but the unit's x below the tolerance; the x ones one uniform value (+-1 by frame)."""
    r = model.acceleration(q, v, 0.0, p)
    idx, sign = longitudinal(model)
    assert np.max(np.abs(np.delete(r, idx))) < RESIDUAL_TOLERANCE
    assert np.ptp(sign * r[idx]) < RESIDUAL_TOLERANCE
    assert abs(np.mean(sign * r[idx])) < 0.02  # m/s^2


@pytest.mark.parametrize("e0_mm", [0.0, 0.1])
def test_coasting_runs_on_the_back_flanks_against_the_drag(rigid, base, e0_mm):
    """motor_torque = 0: failed before at both e0 (Newton in the backlash at e0 = 0; at 0.1 mm, the default,
    the branch from e0 = 0 ends at e0 = 0.0958 mm where a roller of a drive-end bearing unloads, and the
    rotors of motors 1 and 3 snap to the top of their clearance: the frozen unbalance's pull, (k_ump +
    M Omega^2) e, exceeds the weight there). Each mesh force is (T - T_d) / R_p = -563 N (back flank), the
    back flank deflects beyond the half backlash, the wheel loads carry the weight less the rotors' frozen
    centrifugal lift, and no rotor touches its stator."""
    p = base.replace(motor_torque="0 N*m", rotor_initial_eccentricity=f"{e0_mm!r} mm")
    q, v = rigid.steady_state(p)
    check_balanced(rigid, p, q, v)
    out = rigid.outputs(q, v, 0.0, p)
    net = p["motor_torque"] - p["motor_drag_torque"]
    assert net == pytest.approx(-50.0)
    for i in MOTORS:
        assert out[f"mesh_force_motor{i}"] == pytest.approx(net / p["pinion_base_radius"], rel=1e-9)
        # the forward approach is below -b0: the back flank closes (its x term differs by 2 sin(a) x_rel)
        assert out[f"transmission_error_motor{i}"] < -p["gear_half_backlash"] + 5e-6
        assert out[f"air_gap_margin_motor{i}"] > 0.5 * p["air_gap"]
        assert out[f"rub_normal_force_motor{i}"] == 0.0
    loads = np.concatenate([out[f"wheel_load_{s}"] for s in WHEELS])
    lift = sum(out[f"centrifugal_force_z_motor{i}"] for i in MOTORS)
    assert loads.sum() == pytest.approx(unit_mass(p) * p["gravitational_acceleration"] - lift, rel=1e-9)
    creep = sum(out[f"creep_force_{s}"].sum() for s in WHEELS)
    drawbar = 4 * net * p["gear_teeth"] / (p["pinion_teeth"] * p["wheel_radius"])
    assert creep == pytest.approx(drawbar, rel=3e-3)  # the train pushes the unit: F_d < 0


def test_at_zero_eccentricity_the_weight_loads_the_bearings_at_light_torque(rigid, base):
    """e0 = 0, coasting and 100 N m (forward flank, +563 N): each rotor rests on the bottom of its clearances
    (eccentricity 60 um, about the mean radial clearance of the two bearings, 50 and 60 um, the rotor's weight
    on two rollers of each bearing), both states from the direct solve."""
    for torque, sign in ((0.0, -1.0), (100.0, 1.0)):
        p = base.replace(motor_torque=f"{torque!r} N*m", rotor_initial_eccentricity="0 mm")
        q, v = rigid.steady_state(p)
        check_balanced(rigid, p, q, v)
        out = rigid.outputs(q, v, 0.0, p)
        for i in MOTORS:
            assert out[f"mesh_force_motor{i}"] == pytest.approx(sign * 50.0 / p["pinion_base_radius"], rel=1e-9)
            assert 50e-6 < out[f"rotor_eccentricity_motor{i}"] < 70e-6
            assert out[f"rotor_eccentricity_z_motor{i}"] < 0  # below the stator's centre
            for end in ("ndb", "db"):
                rollers = out[f"roller_contact_force_{end}_motor{i}"]
                assert np.count_nonzero(rollers) == 2
                assert out[f"bearing_force_z_{end}_motor{i}"] > 0  # the bearing holds the rotor up


def test_zero_net_torque_has_no_unique_state(rigid, base):
    """T = T_d: no flank carries load, the pinion may rest anywhere in its backlash: one clear error."""
    p = base.replace(motor_torque=f"{base['motor_drag_torque']!r} N*m", rotor_initial_eccentricity="0 mm")
    with pytest.raises(NoSteadyState, match="backlash"):
        rigid.steady_state(p)


@pytest.mark.slow
def test_the_light_state_is_continuous_in_the_torque(rigid, base):
    """e0 = 0, 90, 100 and 110 N m: the direct solves give neighbouring states on one branch (the weight on
    the bearings): over 10 N m no rotor length moves by more than 10 um (measured 6 um: the 100 N change of
    the mesh force on lightly loaded rollers; a jump to another roller pair moves it by tens), and every length
    changes linearly
    (second difference below 2 % of the first; the car body's longitudinal shift on its traction links, some
    16 um for the drawbar's 300 N, is the largest)."""
    units = np.array([s["unit"] for s in rigid.manifest["states"]])
    rotor = np.array([s["name"].startswith("rotor_") for s in rigid.manifest["states"]])
    states = {t: rigid.steady_state(base.replace(motor_torque=f"{t!r} N*m", rotor_initial_eccentricity="0 mm"))[0]
              for t in (90.0, 100.0, 110.0)}
    first = states[110.0] - states[100.0]
    second = states[110.0] - 2 * states[100.0] + states[90.0]
    mask = units == "m"
    assert 0 < np.max(np.abs(first[mask & rotor])) < 10e-6
    assert np.max(np.abs(second[mask])) < 0.02 * np.max(np.abs(first[mask]))


@pytest.mark.slow
def test_the_balanced_start_is_steady_running_without_the_unbalance(rigid, base):
    """initial_state = "balanced" starts a run at the steady running of the rotors without their unbalance
    (e0 = 0; the mean of its rotating forces over a revolution): the first sample is that state to 1e-12, which
    balances the equations at e0 = 0 and not at the run's e0 = 0.1 mm, where the frozen unbalance's pull and
    centrifugal force, (k_ump + M Omega^2) e0 = 7.5 kN, act on each rotor (of about 700 kg); the
    run then goes on from there (10 ms)."""
    p = base.replace(motor_torque="0 N*m")
    mean = p.replace(rotor_initial_eccentricity="0 mm")
    q_mean, v_mean = rigid.steady_state(mean)
    ds = rigid.simulate(p, 0.01, initial_state="balanced", output_interval=1e-3).dataset
    names = rigid.state_names
    first = np.array([ds[name].values[0] for name in names])
    np.testing.assert_allclose(first, q_mean, rtol=0, atol=1e-12)
    check_balanced(rigid, mean, q_mean, v_mean)
    r = rigid.acceleration(q_mean, v_mean, 0.0, p)
    lift = [abs(r[names.index(f"rotor_{i}_z")]) for i in MOTORS]
    assert min(lift) > 1.0  # m/s^2: the unbalance's force, absent from the start state
    assert np.all(np.isfinite(ds["rotor_1_z"].values)) and ds["time"].values[-1] == pytest.approx(0.01)
