"""The plane finite-element fit of the ring distortion coefficients (symbolic/ring_fe.py).

Closed forms: a free thin ring (mean radius R, E I) under two diametral point loads P changes its
diameter by -(pi/4 - 2/pi) P R^3/(E I) = -0.1488 along the loads and by (2/pi - 1/2) = +0.1366
across them (Roark, Formulas for Stress and Strain, circular rings; Timoshenko, Strength of
Materials I); the second harmonic of its response to one load is R^3/(9 pi E I)
(docs/model/bearings.md#thin-ring-k2). The thin-ring theory leaves out the ring's extension,
shear and curvature, corrections of order (h/R)^2 (0.25 % at R/h = 20): the FE is held to 0.5 %,
and two meshes (192 x 2 and 384 x 4 elements) agree to 0.02 %, far below that.
"""
import math

import pytest

pytest.importorskip("skfem")

from tmdyn.symbolic import ring_fe as rf  # noqa: E402

E, NU = 2.08e11, 0.3
R, H, B = 0.1, 0.005, 0.01  # R/h = 20
I = B * H ** 3 / 12


def thin_ring(n, layers):
    model = rf.RingModel((rf.Layer(R - H / 2, R + H / 2, E, NU, "ring"),), R - H / 2, False, B, False, "ring")
    return rf.Solver(model, n, layers)


def diameter_changes(solver):
    """Changes of the mean-radius diameter along and across two diametral point loads P = 1 N (inward,
    on the outside surface), per P R^3/(E I)."""
    out0, out1 = solver.vertex_at(R + H / 2, 0.0), solver.vertex_at(R + H / 2, math.pi)
    u = solver.solve([(out0, -1.0, 0.0), (out1, 1.0, 0.0)])
    at = {a: solver.displacement(u, solver.vertex_at(R, a)) for a in (0.0, math.pi / 2, math.pi, 1.5 * math.pi)}
    scale = R ** 3 / (E * I)
    return (at[0.0][0] - at[math.pi][0]) / scale, (at[math.pi / 2][1] - at[1.5 * math.pi][1]) / scale


def test_free_thin_ring_under_diametral_loads_gives_the_closed_forms_on_two_meshes():
    along_exact, across_exact = -(math.pi / 4 - 2 / math.pi), 2 / math.pi - 0.5
    results = [diameter_changes(thin_ring(n, layers)) for n, layers in ((192, 2), (384, 4))]
    for along, across in results:
        assert along == pytest.approx(along_exact, rel=5e-3)
        assert across == pytest.approx(across_exact, rel=5e-3)
    (a1, c1), (a2, c2) = results
    assert a1 == pytest.approx(a2, rel=5e-4) and c1 == pytest.approx(c2, rel=5e-4)  # mesh converged


def test_free_ring_k2_is_the_thin_ring_second_harmonic():
    k2 = R ** 3 / (9 * math.pi * E * I)
    fits = [thin_ring(n, layers).fit() for n, layers in ((192, 2), (384, 4))]
    for fit in fits:
        assert fit.k[2] == pytest.approx(k2, rel=5e-3)
        # the thin ring's harmonics fall as 1/(k^2 - 1)^2: K3/K2 = 9/64, K4/K2 = 9/225
        assert fit.k[3] / fit.k[2] == pytest.approx(9 / 64, rel=2e-2)
        assert fit.k[4] / fit.k[2] == pytest.approx(9 / 225, rel=2e-2)
    assert fits[0].k[2] == pytest.approx(fits[1].k[2], rel=5e-4)
    # the real bearing rings, thicker (h/R_m 0.13-0.22): within a few % of the thin-ring value
    for bearing in rf.bearings().values():
        for ring in ("outer", "inner"):
            model = bearing.outer_ring(False) if ring == "outer" else bearing.inner_ring(False)
            fit = rf.Solver(model).fit()
            assert fit.k[2] == pytest.approx(bearing.thin_ring_k2(ring), rel=5e-2), (bearing.end, ring)


def test_mounted_rings_are_stiffer_than_free_ones_and_the_fit_is_mesh_converged():
    fits = rf.coefficients()
    for (ring, end), fit in fits.items():
        bearing = rf.bearings()[end]
        free = rf.Solver(bearing.outer_ring(False) if ring == "outer" else bearing.inner_ring(False)).fit()
        for k in range(3):
            assert 0 < fit.k[k] < free.k[k], (ring, end, k)
        assert fit.k[2] < 0.05 * free.k[2]
    # the inner ring bonded on a shaft of the same steel: uniform part = solid disc under uniform pressure,
    # u = p R (1 - nu)/E in plane stress, p = W/(2 pi R B)
    db = rf.bearings()["db"]
    assert fits["inner", "db"].k[0] == pytest.approx((1 - NU) / (2 * math.pi * db.width * E), rel=1e-6)
    fine = rf.Solver(db.outer_ring(), 2 * rf.ANGULAR_ELEMENTS, 2 * rf.RING_LAYERS).fit()
    for k in range(3):
        assert fits["outer", "db"].k[k] == pytest.approx(fine.k[k], rel=5e-3)


def test_the_program_writes_the_parameter_set_deterministically(tmp_path):
    target = tmp_path / "hx_locomotive.toml"
    target.write_bytes(rf.PARAMETER_SET.read_bytes())
    assert rf.main(["--params", str(target), "--check"]) == 0  # the shipped set is what the fit writes
    text = target.read_text(encoding="utf-8").replace("outer_ring_distortion_k2_db = { value = ",
                                                      "outer_ring_distortion_k2_db = { value = 1",)
    target.write_text(text, encoding="utf-8")
    assert rf.main(["--params", str(target), "--check"]) == 1
    rf.main(["--params", str(target), "--write"])
    first = target.read_bytes()
    rf.main(["--params", str(target), "--write"])
    assert target.read_bytes() == first == rf.PARAMETER_SET.read_bytes()
