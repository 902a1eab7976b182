"""The flexible motor (FM) against the rigid one (RM) and against beam statics.

Reference formulas (docs/model/rotor-and-shaft.md#elastic-shaft, beam tables; derived independently in
symbolic/shaft.py and checked there against a finite-element beam):
alpha_rr = a^2 (L1-a)^2 / (3 E I L1), alpha_rm = -a c (L1^2 - a^2) / (6 E I L1).
"""
import math

import numpy as np
import pytest

from tmdyn.runtime import Model


@pytest.fixture(scope="module")
def flexible():
    return Model.load("motor_rig_flexible")


def beam_coefficients(p):
    a, span, c = p["rotor_core_position"], p["bearing_span"], p["pinion_overhang"]
    ei = p["shaft_youngs_modulus"] * math.pi * p["shaft_diameter"] ** 4 / 64
    return {"rr": a ** 2 * (span - a) ** 2 / (3 * ei * span),
            "rm": -a * c * (span ** 2 - a ** 2) / (6 * ei * span),
            "mm": c ** 2 * (span + c) / (3 * ei)}


def core_loads(out, p):
    """Loads on the shaft at the core (weight and air-gap forces) and at the pinion (mesh)."""
    f_r = np.array([out["centrifugal_force_x"] + out["ump_force_x"] + out["rub_force_x"],
                    out["centrifugal_force_z"] + out["ump_force_z"] + out["rub_force_z"]
                    - p["rotor_mass"] * p["gravitational_acceleration"]])
    alpha = p["pressure_angle"]
    f_m = -out["mesh_force"] * np.array([math.sin(alpha), -math.cos(alpha)])  # force on the pinion, -F n
    return f_r, f_m


def test_shaft_deflection_is_the_beam_statics_of_the_resolved_loads(flexible, params):
    """The in-step resolution of loads and deflections is consistent with the beam tables.

    Four Newton steps from the undeflected shaft leave a residual far below the required
    1e-4 of the deflection (quadratic convergence; see the iteration test below).
    """
    q = flexible.static_equilibrium(params)
    out = flexible.outputs(q, np.zeros(flexible.n), 0.0, params)
    f_r, f_m = core_loads(out, params)
    k = beam_coefficients(params)
    w_r = k["rr"] * f_r + k["rm"] * f_m
    w_p = k["rm"] * f_r + k["mm"] * f_m
    got_r = np.array([out["rotor_shaft_deflection_x"], out["rotor_shaft_deflection_z"]])
    got_p = np.array([out["pinion_shaft_deflection_x"], out["pinion_shaft_deflection_z"]])
    np.testing.assert_allclose(got_r, w_r, rtol=1e-4, atol=1e-4 * np.abs(w_r).max())
    np.testing.assert_allclose(got_p, w_p, rtol=1e-4, atol=1e-4 * np.abs(w_p).max())
    # the deflection enters the dynamic eccentricity (paper Eq. 14): eccentricity = journal chord + w_r + e
    s = params["rotor_core_position"] / params["bearing_span"]
    chord = np.array([(1 - s) * out[f"bearing_ring_displacement_{a}_ndb"] + s * out[f"bearing_ring_displacement_{a}_db"]
                      for a in "xz"])
    e, psi = params["rotor_initial_eccentricity"], params["rotor_unbalance_phase"]
    expected = chord + got_r + e * np.array([math.sin(psi), math.cos(psi)])
    got = np.array([out["rotor_eccentricity_x"], out["rotor_eccentricity_z"]])
    np.testing.assert_allclose(got, expected, rtol=1e-9, atol=1e-15)


def test_fm_tends_to_rm_as_shaft_and_bearing_compliances_vanish(model, flexible, params):
    """The FM-RM difference is linear in the compliances of shaft, roller bodies and rings.

    Rotor at rest (no EHL film, no ring expansion), so FM differs from RM only by the shaft's
    flexibility, the rollers' body compliance and the rings' distortion. Once these are
    small the difference is linear in them: stiffening all by another 4 (from 16 to 64 times the
    default; shaft E I through d x f^(1/4), roller body through E x f, every ring K0, K1, K2 / f)
    must shrink it by 4 (we allow 3 to 5), statically and in a 5 ms run from rest.
    """
    base = params.replace(rotor_speed=0.0)

    rings = [f"{ring}_ring_distortion_k{k}_{end}" for ring in ("outer", "inner") for k in range(3)
             for end in ("db", "ndb")]

    def stiffened(factor):
        return base.replace(shaft_diameter=base["shaft_diameter"] * factor ** 0.25,
                            bearing_youngs_modulus=base["bearing_youngs_modulus"] * factor,
                            **{key: base[key] / factor for key in rings})

    factors = (16.0, 64.0)
    diff = {f: np.abs(flexible.static_equilibrium(stiffened(f)) - model.static_equilibrium(stiffened(f)))
            for f in factors}
    assert np.max(diff[1.0 * 16]) > 1e-4 * np.abs(model.static_equilibrium(base)).max()  # a real difference
    assert 3.0 < np.max(diff[16.0]) / np.max(diff[64.0]) < 5.0
    rotor = [model.state_names.index(s) for s in ("rotor_x", "rotor_z", "rotor_roll", "rotor_yaw")]
    np.testing.assert_array_less(3.0 * diff[64.0][rotor], diff[16.0][rotor])
    runs = {f: (model.simulate(stiffened(f), t_end=0.005).dataset, flexible.simulate(stiffened(f), t_end=0.005).dataset)
            for f in factors}
    for name in ("rotor_z", "bearing_force_z_db", "rotor_eccentricity"):
        gap = {f: float(np.abs(a[name].values - b[name].values).max()) for f, (a, b) in runs.items()}
        assert 3.0 < gap[16.0] / gap[64.0] < 5.0, (name, gap)


def test_gravity_sag_of_fm_exceeds_rm_by_the_shaft_and_bearing_compliance(model, flexible, params):
    """Rotor at rest, no unbalance, no magnetic pull, no torque: only the weight loads the motor.

    The core of the FM rotor sits lower than the RM rotor's by the shaft's deflection under the
    loads it carries (the weight and the mesh force the pinion still takes; zero backlash keeps
    the gear in contact), compared with the beam statics, plus the extra sag of the journals in
    the elastic bearings.
    """
    p = params.replace(rotor_speed=0.0, rotor_initial_eccentricity=0.0, mmf_amplitude=0.0, motor_torque=0.0,
                       gear_half_backlash=0.0)
    out_rm = model.outputs(model.static_equilibrium(p), np.zeros(model.n), 0.0, p)
    out_fm = flexible.outputs(flexible.static_equilibrium(p), np.zeros(flexible.n), 0.0, p)
    f_r, f_m = core_loads(out_fm, p)
    k = beam_coefficients(p)
    w_r = k["rr"] * f_r + k["rm"] * f_m
    sag_rm, sag_fm = -out_rm["rotor_eccentricity_z"], -out_fm["rotor_eccentricity_z"]
    assert w_r[1] < 0 and sag_fm > sag_rm
    assert out_fm["rotor_shaft_deflection_z"] == pytest.approx(w_r[1], rel=1e-4)

    def journal_chord_z(out):
        """Height of the journals' chord at the core, from the ring displacements in both bearings."""
        s = p["rotor_core_position"] / p["bearing_span"]
        return (1 - s) * out["bearing_ring_displacement_z_ndb"] + s * out["bearing_ring_displacement_z_db"]

    # the sag splits into the journals' chord (bearing compliance) and the shaft's deflection
    assert sag_rm == pytest.approx(-journal_chord_z(out_rm), rel=1e-9)
    assert sag_fm == pytest.approx(-journal_chord_z(out_fm) - w_r[1], rel=1e-6)
    bearing_part = journal_chord_z(out_rm) - journal_chord_z(out_fm)
    assert bearing_part > 0  # the elastic bearings (films off at rest, roller bodies, rings) let the journals sink
    assert sag_fm - sag_rm == pytest.approx(-w_r[1] + bearing_part, rel=1e-6)


@pytest.mark.parametrize("eccentricity_mm", [0.1, 0.6, 0.8])
def test_in_step_shaft_balance_converges_along_the_trajectory(flexible, params, eccentricity_mm):
    """The unrolled Newton steps leave a residual of the core-deflection balance that is
    negligible beside the deflection itself, at every sample of a run (Newton converges
    quadratically: a step from a residual r leaves ~r^2 / deflection scale)."""
    p = params.replace(rotor_initial_eccentricity=eccentricity_mm * 1e-3)
    ds = flexible.simulate(p, t_end=0.05).dataset
    deflection = np.hypot(ds["rotor_shaft_deflection_x"], ds["rotor_shaft_deflection_z"]).values
    residual = ds["shaft_balance_residual"].values
    assert deflection.max() > 1e-5  # a real deflection to resolve
    assert residual.max() < 1e-9 * deflection.max()


def test_a_rotor_pulled_onto_the_stator_stops_the_run_with_the_reason(flexible, params):
    """At 1.0 mm the UMP outgrows the shaft stiffness: no quasi-static balance exists, and the run
    must stop and say so (not integrate unconverged forces), keeping what it had computed."""
    from tmdyn.runtime import SimulationDiverged
    p = params.replace(rotor_initial_eccentricity=1.0e-3)
    with pytest.raises(SimulationDiverged) as info:
        flexible.simulate(p, t_end=0.01, initial_state="zero")
    assert "shaft_balance_residual" in info.value.states
    assert "pulled onto the stator" in str(info.value)
    assert info.value.partial.dataset.sizes["time"] >= 1
