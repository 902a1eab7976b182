"""The spatial vehicle on its test bed, the bogie rig (symbolic/bogie_rig.py, symbolic/spatial_vehicle.py;
docs/model/vehicle.md#bogie-rig).

References, each independent of the generated code: tests/numpy_bogie.py (the same equations written again in
plain numpy, with the cones' contact geometry in closed form instead of the table) and the weight.
"""
from __future__ import annotations

import numpy as np
import pytest
from numpy_bogie import NumpyBogie, state_names
from scipy.optimize import linear_sum_assignment

from tmdyn import Model, Parameters
from tmdyn.runtime import contact_lookup, linearisation

CONES = ((0.05, 4.0e-8, (1.5e4, 1.3e4, 2.0)), (0.15, 3.5e-8, (1.6e4, 1.4e4, 1.0)))  # lambda, G, (c11, c22, c23)


@pytest.fixture(scope="module")
def rig():
    return Model.load("bogie_rig")


@pytest.fixture(scope="module")
def params():
    return Parameters.load("hx_locomotive")


def _with_cones(rig, params, cone):
    conicity, hertz, factors = cone
    entry = rig.lookup_tables[0]
    rig.use_lookup(contact_lookup.conical(entry, conicity, params["rail_lateral_half_distance"], hertz, factors,
                                          rolling_radius=params["wheel_radius"]))
    return NumpyBogie(dict(params.items()), conicity, hertz, factors)


@pytest.fixture
def restore_profiles(rig):
    yield
    rig.use_lookup(contact_lookup.default_lookup(rig.lookup_tables[0]))


def _outputs(model, q, v, p) -> dict:
    y = model.evaluate("outputs", q, v, 0.0, p)[0]
    return {o["name"]: np.asarray(y[o["offset"]:o["offset"] + o["size"]]) for o in model.manifest["outputs"]}


def test_the_state_names_are_the_independent_models(rig):
    assert rig.state_names == state_names()


@pytest.mark.parametrize("cone", CONES, ids=("lambda0.05", "lambda0.15"))
def test_the_accelerations_equal_an_independent_numpy_model_at_any_state(rig, params, cone, restore_profiles):
    """q_ddot of the compiled model against the numpy equations at random states: displaced bodies, a wheel
    lifted off its rail, the bump stop engaged (frame 40 mm off the held car body, beyond its 25 mm clearance),
    large creepages in saturation. The two evaluate the same arithmetic in different orders, so they agree to
    rounding: 1e-9 of the largest term (the Hertz and spring forces over the masses, ~1e3 m/s^2)."""
    reference = _with_cones(rig, params, cone)
    p = rig.parameter_vector(params)
    q0, v0 = rig.steady_state(params)
    generator = np.random.default_rng(7)
    acceleration = rig.function("acceleration")
    names = rig.state_names
    for trial in range(6):
        q = q0 + generator.normal(0, 1e-3, rig.n) * np.array([1e-2 if n.endswith("_z") else 1 for n in names])
        v = v0 + generator.normal(0, 0.05, rig.n)
        if trial == 1:
            q[names.index("wheelset_1_z")] += 1e-3  # both wheels of wheelset 1 in the air
        if trial == 2:
            q[names.index("bogie_1_y")] = 0.04  # the bump stop engaged
        if trial == 3:
            v[names.index("wheelset_2_pitch")] += 5.0  # spinning: saturated longitudinal creep
        model_acc = np.asarray(acceleration(q, v, 0.0, p)).ravel()
        numpy_acc = reference.acceleration(q, v)
        scale = max(1e3, float(np.max(np.abs(numpy_acc))))
        assert np.max(np.abs(model_acc - numpy_acc)) < 1e-9 * scale, trial


@pytest.mark.parametrize("cone", CONES, ids=("lambda0.05", "lambda0.15"))
@pytest.mark.parametrize("speed", (20.0, 60.0))
def test_the_bogie_eigenvalues_equal_those_of_an_independent_numpy_linear_model(rig, params, cone, speed,
                                                                                 restore_profiles):
    """The state matrix about steady running (AD Jacobian of the compiled model) against the numpy model's
    (central differences, steps 1e-8 m / 1e-7 m/s: truncation O(h^2) and rounding eps |a| / h ~ 1e-5 of
    Jacobian entries of order 1e6), the cyclic spin angles left out: every one of the 34 eigenvalues, wheel
    bounce at 190 Hz down to the hunting mode, paired one to one, to 1e-6 of its modulus. And the steady
    state is an equilibrium of the numpy equations too (accelerations below 1e-6 m/s^2)."""
    reference = _with_cones(rig, params, cone)
    running = params.replace(running_speed=speed)
    reference.p["running_speed"] = speed
    p = rig.parameter_vector(running)
    q, v = rig.steady_state(running)
    assert np.max(np.abs(reference.acceleration(q, v))) < 1e-6
    cyclic = [i for i, s in enumerate(rig.manifest["states"]) if s.get("cyclic")]
    kept = [i for i in range(rig.n) if i not in cyclic]
    d_q, d_v = linearisation.jacobians(rig, q, v, 0.0, p)
    m = len(kept)
    a = np.zeros((m + rig.n, m + rig.n))
    a[:m, m + np.array(kept)] = np.eye(m)
    a[m:, :m] = d_q[:, kept]
    a[m:, m:] = d_v
    model_values = np.linalg.eigvals(a)
    numpy_values = np.linalg.eigvals(reference.state_matrix(q, v, cyclic))
    distance = np.abs(model_values[:, None] - numpy_values[None, :])
    rows, cols = linear_sum_assignment(distance)
    relative = distance[rows, cols] / np.maximum(np.abs(model_values[rows]), 1.0)
    assert len(model_values) == 2 * rig.n - len(cyclic)
    assert np.max(relative) < 1e-6


def test_static_wheel_loads_sum_to_the_weight_on_the_profiles(rig, params):
    """Steady running on S1002/60E1: the four wheel loads P sum to the weight the rails carry,
    2 (M_c g / 4 + k_sz z_t) + M_t g + 2 m_w g (the secondary springs preloaded with a quarter of the held car
    body's weight each and relaxed by the frame's settling z_t < 0), to 1e-9; all four alike; the frame and
    wheelsets centred; the quasi-static Q/P of the centred wheels (the spin creep against the contact angle's
    normal-force component) below 0.05."""
    p = rig.parameter_vector(params)
    q, v = rig.steady_state(params)
    out = _outputs(rig, q, v, p)
    g = params["gravitational_acceleration"]
    z_frame = q[rig.state_names.index("bogie_1_z")]
    weight = (2 * (params["carbody_mass"] * g / 4 + params["secondary_vertical_stiffness"] * z_frame)
              + params["bogie_mass"] * g + 2 * params["wheelset_mass"] * g)
    loads = np.concatenate([out["wheel_load_left"], out["wheel_load_right"]])
    assert loads.sum() == pytest.approx(weight, rel=1e-9)
    assert np.ptp(loads) < 1e-9 * loads.mean()
    for name in ("bogie_1_y", "wheelset_1_y", "wheelset_2_y", "bogie_1_roll", "bogie_1_yaw"):
        assert abs(q[rig.state_names.index(name)]) < 1e-12
    quotients = np.concatenate([out["derailment_quotient_left"], out["derailment_quotient_right"]])
    assert np.all(np.abs(quotients) < 0.05)
