"""The generated ``locomotive_rigid`` acceleration against the independent numpy equations.

``benchmarks/numpy_locomotive.py`` restates the whole model by hand (the spatial vehicle and its suspensions,
bump stops and preload geometry, four RM motors with bearings, mesh, gear errors, centrifugal force, UMP and
rub, the motors' drag torque, the axle-hung suspension at its places across the track, the ring track and the
moving lateral track (a rail head under each wheel), the spatial wheel-rail contact from the contact table, the
4-channel irregularity table) without sympy or CasADi; the contact table and the irregularity table reach it
as plain data. Both must agree state by state at the steady state and at perturbed states (other times,
mesh-stiffness levels, a random irregularity table, wheelsets moved sideways across the table's points, a wheel
in flange contact, wheels in flange contact with their rail heads deflected and moving, the bump stops engaged,
a rotor pushed into rub-impact, braking at negative motor torque from its own steady state, with more drag). The
tolerance is 1e-9 of each state's acceleration scale: the larger of |q_ddot_i| and the largest |q_ddot_i| over
the perturbed states (at the steady state the accelerations are residuals of cancelling forces, far below any
relative tolerance).
"""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "benchmarks"))

from numpy_locomotive import LocomotiveRigid, parameters_from  # noqa: E402

TOLERANCE = 1e-9


@pytest.fixture(scope="module")
def setup():
    from tmdyn.runtime import Model, Parameters
    model = Model.load("locomotive_rigid")
    params = Parameters.load("hx_locomotive")
    q, v = model.steady_state(params)
    return model, params, q, v


BRAKING_TORQUE = -3.5e3  # N*m: electric braking, the gears driving the rotors on their back flanks


@pytest.fixture(scope="module")
def braking(setup):
    """The braking steady state (the parameter set's drag) and its parameters."""
    model, params, _, _ = setup
    p = params.replace(motor_torque=BRAKING_TORQUE)
    q, v = model.steady_state(p)
    return p, q, v


def _reference(model, params, table=None) -> LocomotiveRigid:
    """The numpy model with the model's contact table and layout handed over as data."""
    return LocomotiveRigid(parameters_from(params, model.parameter_names), table=table,
                           contact=np.asarray(model.lookup("contact_geometry").values),
                           contact_grid=model.lookup_tables[0])


def _channel(model, channel: str, y: float) -> float:
    """A channel of the contact table at lateral displacement y (linear interpolation)."""
    entry = model.lookup_tables[0]
    values = np.asarray(model.lookup("contact_geometry").values).reshape(entry["samples"], -1)
    grid = entry["start"] + entry["spacing"] * np.arange(entry["samples"])
    return float(np.interp(y, grid, values[:, entry["channels"].index(channel)]))


def _rigid_contact(model, y: float) -> tuple[float, float]:
    """(phi_0, z_0) of the contact table at lateral displacement y: the roll and height of the wheelset on its
    treads there (to place a wheelset on its rails when moving it sideways)."""
    return _channel(model, "wheelset_roll", y), _channel(model, "wheelset_height", y)


def _deflected(model, q, moves: dict):
    """q with the rail heads under wheelset j deflected by (du_left, du_right) and the wheelset moved so that
    the table's argument y_w - u_s of its ``follow`` side's wheel changes by dy, its roll and height following
    the rigid contact there: moves[j] = (dy, (du_left, du_right), follow)."""
    names = model.state_names
    out = q.copy()
    for j, (dy, (du_left, du_right), follow) in moves.items():
        i_y = names.index(f"wheelset_{j}_y")
        heads = {"left": names.index(f"rail_left_lateral_{j}_y"), "right": names.index(f"rail_right_lateral_{j}_y")}
        du = {"left": du_left, "right": du_right}
        argument = q[i_y] - q[heads[follow]]
        roll_0, z_0 = _rigid_contact(model, argument)
        roll_1, z_1 = _rigid_contact(model, argument + dy)
        out[i_y] += dy + du[follow]
        for side, i in heads.items():
            out[i] += du[side]
        out[names.index(f"wheelset_{j}_roll")] += roll_1 - roll_0
        out[names.index(f"wheelset_{j}_z")] += z_1 - z_0
    return out


def _sideways(model, q, shifts: dict):
    """q with wheelset j moved by shifts[j] sideways, its roll and height following the rigid contact at the
    table's argument of the wheel it moves towards (the flange contact is stiff: the argument is y_w - u_s,
    and the rail heads are deflected a little at the steady state)."""
    return _deflected(model, q, {j: (dy, (0.0, 0.0), "left" if dy > 0 else "right") for j, dy in shifts.items()})


# the rail heads pushed outward by the flanges (left wheel of 1, right wheel of 4), the others both ways;
# left and right differ everywhere (the gauge changes), so a swapped side or wheelset shows
HEAD_MOVES = {1: (6.2e-3, (1.0e-3, 0.7e-3), "left"), 2: (0.0, (0.3e-3, -0.2e-3), "left"),
              3: (0.0, (-0.25e-3, 0.35e-3), "right"), 4: (-6.25e-3, (-0.7e-3, -1.0e-3), "right")}
HEAD_RATES = (0.02, -0.015, 0.01, -0.03, 0.025, 0.005, -0.02, 0.012)  # m/s, wheelset by wheelset, left, right


def _cases(model, params, q, v, braking):
    rng = np.random.default_rng(4)
    n = model.n
    names = model.state_names
    period = 2 * np.pi / (params["pinion_teeth"] * params["running_speed"] / params["wheel_radius"]
                          * params["gear_teeth"] / params["pinion_teeth"])
    spec = model.excitation
    rough = rng.normal(0.0, 2e-4, spec["size"])  # every channel, every point
    pushed = q.copy()
    pushed[names.index("rotor_2_x")] += params["air_gap"] * 1.2  # past the air gap: rub and UMP freeze active
    yield "steady state", params, None, q, v, 0.0
    yield "steady state, t = 0.3 mesh periods", params, None, q, v, 0.3 * period  # double-pair stiffness
    for k, t in enumerate((1.7e-3, 4.1e-3, 0.0123)):
        yield (f"perturbed {k}", params, None, q + rng.normal(0, 2e-5, n), v + rng.normal(0, 2e-3, n), t)
    yield "perturbed, irregular track", params, rough, q + rng.normal(0, 1e-5, n), v, 2.2e-3
    sideways = _sideways(model, q, {1: 1.37e-3, 2: -2.71e-3, 3: 3.55e-3, 4: -0.83e-3})
    yield ("wheelsets moved across the table", params, None, sideways + rng.normal(0, 2e-6, n),
           v + rng.normal(0, 2e-3, n), 3.3e-3)
    flange = _sideways(model, q, {1: 6.2e-3, 4: -6.25e-3})  # left wheel of 1, right wheel of 4 on the flange
    yield "flange contact", params, None, flange + rng.normal(0, 1e-6, n), v + rng.normal(0, 1e-3, n), 5.1e-3
    heads = [names.index(f"rail_{s}_lateral_{j}_y") for j in range(1, 5) for s in ("left", "right")]
    rates = v + rng.normal(0, 1e-3, n)
    rates[heads] += HEAD_RATES
    yield ("flange contact, rail heads deflected", params, None,
           _deflected(model, q, HEAD_MOVES) + rng.normal(0, 1e-6, n), rates, 5.1e-3)
    stops = q.copy()
    stops[names.index("carbody_y")] += params["lateral_bump_stop_clearance"] + 0.012
    stops[names.index("carbody_yaw")] += 2e-4  # the two stops compressed by different amounts
    yield "bump stops engaged", params, None, stops + rng.normal(0, 1e-5, n), v + rng.normal(0, 2e-3, n), 7.7e-3
    yield "rotor 2 in rub-impact", params, None, pushed, v, 1e-3
    other = params.replace(mmf_phase=0.4, gear_assembly_error=2e-5, gear_profile_error_phase=1.0,
                           gear_back_profile_error_phase=-0.5, rotor_unbalance_phase=0.7, mesh_phase=0.25)
    yield "other phases and errors", other, None, q + rng.normal(0, 1e-5, n), v + rng.normal(0, 1e-3, n), 6e-3
    p_b, q_b, v_b = braking
    yield "braking steady state", p_b, None, q_b, v_b, 0.0
    yield ("braking, perturbed", p_b, None, q_b + rng.normal(0, 2e-5, n), v_b + rng.normal(0, 2e-3, n),
           2.9e-3)
    yield ("braking, more drag", p_b.replace(motor_drag_torque=400.0), None, q_b + rng.normal(0, 1e-5, n),
           v_b + rng.normal(0, 1e-3, n), 4.4e-3)


def test_state_order_and_parameters_follow_the_manifest(setup):
    model, params, _, _ = setup
    ref = _reference(model, params)
    assert ref.state_names == model.state_names
    assert ref.n == model.n == 480
    assert set(ref.p) == set(model.parameter_names)
    # the moving lateral track: a rail head under each wheel, after the track's states
    heads = [f"rail_{s}_lateral_{j}_y" for j in range(1, 5) for s in ("left", "right")]
    assert model.state_names[-9:] == ["ballast_right_59_z", *heads]
    assert [model.state_names[i] for i in ref.i_head.ravel()] == heads
    assert {"motor_drag_torque", "rail_lateral_mass", "rail_lateral_stiffness",
            "rail_lateral_damping"} <= set(model.parameter_names)
    torque = next(p for p in model.manifest["parameters"] if p["name"] == "motor_torque")
    assert torque["lower"] < 0 < torque["upper"]  # braking allowed
    outputs = {o["name"] for o in model.manifest["outputs"]}
    assert {"rail_lateral_displacement_left", "rail_lateral_displacement_right"} <= outputs
    # the vertical-plane model's contact constants and secondary longitudinal springs are gone
    assert not {"wheel_rail_hertz_constant", "longitudinal_creep_coefficient", "secondary_longitudinal_stiffness",
                "secondary_longitudinal_damping"} & set(model.parameter_names)
    assert model.excitation["channels"] == ["vertical_left", "vertical_right", "lateral_left", "lateral_right"]


def test_numpy_acceleration_matches_generated_code(setup, braking):
    model, params, q, v = setup
    results = []
    for label, p, table, qq, vv, t in _cases(model, params, q, v, braking):
        compiled = np.asarray(model.function("acceleration")(qq, vv, t, model.parameter_vector(p, table))).ravel()
        ref = _reference(model, p, table)
        results.append((label, compiled, ref.acceleration(qq, vv, t)))
    steady = {"steady state", "steady state, t = 0.3 mesh periods", "braking steady state"}
    scale = np.max([np.abs(c) for label, c, _ in results if label not in steady], axis=0)  # each row's size
    assert np.all(scale > 0)
    names = model.state_names
    for label, compiled, mine in results:
        err = np.abs(compiled - mine) / np.maximum(np.abs(compiled), scale)
        worst = int(np.argmax(err))
        assert err[worst] < TOLERANCE, (f"{label}: {names[worst]} compiled {compiled[worst]!r} numpy "
                                        f"{mine[worst]!r} (relative {err[worst]:.2e})")


def test_the_special_states_do_what_they_say(setup, braking):
    """The cases reach what they are for: the sideways wheelsets read other table points, a wheel touches
    on its tread and its flange at once (both loaded, the flange's contact angle > 1 rad), also with its rail
    head deflected by 0.7-1 mm and the table read across the deflection, the bump stops push back, braking runs
    on the back flanks."""
    model, params, q, v = setup
    entry = model.lookup_tables[0]
    names = model.state_names
    cases = {label: (p, qq, vv, t, table) for label, p, table, qq, vv, t in _cases(model, params, q, v, braking)}
    for label in ("flange contact", "flange contact, rail heads deflected"):
        _, qq, vv, t, _ = cases[label]
        out = model.outputs(qq, vv, t, params)
        for side, j in (("left", 0), ("right", 3)):
            assert out[f"normal_force_{side}"][j] > 1e4 and out[f"flange_normal_force_{side}"][j] > 1e4, label
            assert out[f"wheel_load_{side}"][j] > 1e4
            argument = qq[names.index(f"wheelset_{j + 1}_y")] - qq[names.index(f"rail_{side}_lateral_{j + 1}_y")]
            assert _channel(model, f"flange_contact_angle_{side}", argument) > 1.0
    # in the last one the heads are deflected as asked (left and right apart, so the gauge changes), and the
    # flange wheels read the table 7-10 points (0.7-1 mm) away from where they would on rigid rails
    ref = _reference(model, params)
    deflection = np.stack([out["rail_lateral_displacement_left"], out["rail_lateral_displacement_right"]], 1)
    assert np.allclose(deflection - q[ref.i_head], [HEAD_MOVES[j][1] for j in range(1, 5)], rtol=0, atol=1e-5)
    assert np.all(np.abs(deflection[:, 0] - deflection[:, 1]) > 1.5e-4)
    assert np.all(np.abs(deflection[[0, 0, 3, 3], [0, 1, 0, 1]]) > 0.6e-3)
    p_b, qq, vv, t, _ = cases["braking steady state"]
    out = model.outputs(qq, vv, t, p_b)
    assert all(out[f"mesh_force_motor{i}"] < -1e4 for i in range(1, 5))
    assert _reference(model, p_b).F_d < 0  # the train pushes the unit
    _, qq, _, _, _ = cases["wheelsets moved across the table"]
    points = [(qq[names.index(f"wheelset_{j}_y")] - entry["start"]) / entry["spacing"] for j in range(1, 5)]
    assert len({int(np.floor(s)) for s in points}) == 4
    _, qq, vv, t, _ = cases["bump stops engaged"]
    travel = ref.stop_rows @ qq[ref.coupled]
    assert np.all(travel > params["lateral_bump_stop_clearance"])


def test_numpy_rhs_is_first_order_form(setup):
    model, params, q, v = setup
    ref = _reference(model, params)
    y = ref.rhs(0.001, np.concatenate([q, v]))
    assert np.array_equal(y[:model.n], v)
    assert np.allclose(y[model.n:], ref.acceleration(q, v, 0.001), rtol=0, atol=0)
