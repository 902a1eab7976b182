"""Ring distortion coefficients K0, K1, K2 of paper Eq. 11 from a plane finite-element model.

docs/model/bearings.md#ring-fe. The coefficients of

    u(psi) = W (K0 + K1 cos psi + K2 cos 2 psi)          (paper Eq. 11)

(u the raceway's radial displacement away from the roller, at angle psi from a radial
roller load W) are fitted here, not assumed, from a plane linear-elastic model solved with
scikit-fem (quadratic triangles, P2):

* **plane stress** with the ring's width B as the thickness: the ring's faces are free of
  axial stress, and it is the assumption of the thin-ring theory (E I, Roark) the model is
  checked against. Plane strain (E / (1 - nu^2)) would make every compliance 9 % smaller
  (:func:`main` prints it beside the written values);
* **outer ring in its housing**: the ring (raceway radius (d_m + D_w)/2 to the outside
  radius D/2) bonded, as by an interference fit, to a steel annulus of outer radius
  :data:`HOUSING_RADIUS_RATIO` x D/2 whose outer edge is clamped (the housing's rigid-body
  motion is the model's housing degree of freedom);
* **inner ring on the shaft**: the ring (bore d/2 to the raceway (d_m - D_w)/2) bonded to a
  solid steel disc of the journal diameter d (the inner-ring bore of the parameter set); the
  load is carried off by a uniform body force over the disc (the shear the shaft passes on to
  its neighbouring sections), and displacements are taken relative to the disc's mean
  translation (the rotor's translation in the model).

Load: a radial point force W at psi = 0 on the raceway node (outward on the outer ring,
inward on the inner ring). Response: the raceway's radial displacement at its 2n equally
spaced nodes; K0, K1, K2 are their Fourier coefficients (on equally spaced nodes the same as
least squares on 1, cos psi, cos 2 psi). A Hertz line load over the contact width 2b instead
of the point force multiplies the k-th coefficient by sin(k b/R)/(k b/R), 1 - 4e-7 for k = 2
here. The harmonics k >= 3 (and the logarithmic near field of the point force, which is the
local contact deformation the roller's Hertz law already counts) are left out of Eq. 11;
:func:`fit` reports K3..K8.

Free rings (no housing or shaft) are solved for the checks (tests/test_ring_fe.py): the load
is balanced by a uniform body force over the ring, the rigid-body motion is removed by three
point constraints and the ring's mean translation; K2 then tends to the thin ring's
R_m^3 / (9 pi E I), and two diametral point loads give Roark's changes of diameter.

Run ``python -m tmdyn.symbolic.ring_fe`` to print the coefficients, ``--write`` to write them
with their provenance into the parameter set (same bytes on every run), ``--check`` to fail if
the parameter set is not what the program writes. Needs scikit-fem (extra ``fit``); nothing in
``runtime/`` imports this module.
"""
from __future__ import annotations

import argparse
import math
import re
import sys
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

PARAMETER_SET = Path(__file__).resolve().parent.parent / "runtime" / "parameter_sets" / "hx_locomotive.toml"

#: Outside diameter D and width B of the bearings [m]: NU 2326 (130 x 280 x 93) at the drive end,
#: NU 2318 (90 x 190 x 64) at the other (docs/parameters.md#inner-ring-bore); the parameter set has
#: the bore, pitch and roller diameters, not these.
OUTER_DIAMETER = {"db": 0.280, "ndb": 0.190}
WIDTH = {"db": 0.093, "ndb": 0.064}
#: Housing: a steel annulus around the outer ring, outer radius = this x D/2, clamped there [E]
#: (the hub of a cast-steel end shield: 0.4 D/2 of wall, 56 mm at the DB, 38 mm at the NDB).
HOUSING_RADIUS_RATIO = 1.4
#: Default mesh: angular elements around the ring and element layers through its thickness.
ANGULAR_ELEMENTS = 192
RING_LAYERS = 4
HARMONICS = 8  # Fourier coefficients reported (K0..K8); Eq. 11 keeps K0..K2
#: Half-width [rad] over which the roller force is spread on the raceway (cos^2 pressure), a fixed angle
#: so that every mesh solves the same problem; its Fourier factors are divided out (:func:`spread_factor`).
LOAD_HALF_WIDTH = 2 * math.pi / 96


@dataclass(frozen=True)
class Layer:
    """A concentric annulus (a disc if r_inner = 0) of one linear-elastic material."""
    r_inner: float
    r_outer: float
    youngs_modulus: float
    poisson_ratio: float
    name: str


@dataclass(frozen=True)
class RingModel:
    """Concentric layers, the raceway (its radius and on which side of the ring the roller is), the support."""
    layers: tuple[Layer, ...]
    raceway_radius: float
    roller_outside: bool  # True: inner ring (the roller is outside the raceway, pushes inward)
    thickness: float  # B [m], plane stress thickness
    clamped_outside: bool  # True: the outermost radius is clamped; False: a free body
    reference: str  # name of the layer that carries the body-force reaction and the reference translation


@dataclass(frozen=True)
class Fit:
    """K_k [m/N] of u(psi) = W sum_k K_k cos k psi, k = 0..HARMONICS, and the mesh it came from."""
    k: tuple[float, ...]
    angular_elements: int
    elements: int
    nodes: int
    peak: float  # u at the load point per unit load [m/N], near field included


# --- mesh -----------------------------------------------------------------------------------------

def radial_levels(model: RingModel, n: int, ring_layers: int) -> list[tuple[float, int]]:
    """(radius, angular node count) of every mesh circle, innermost first.

    The ring layer (the one holding the raceway) gets ``ring_layers`` equal layers; a housing grows
    outward in geometric steps of about square cells; a disc gets equal layers of the ring's
    thickness step, its angular count halved inward where the cells become twice as long radially
    as around, and a centre node with a fan of triangles.
    """
    levels: list[tuple[float, int]] = []
    ring = next(layer for layer in model.layers if model.raceway_radius in (layer.r_inner, layer.r_outer))
    step = (ring.r_outer - ring.r_inner) / ring_layers
    for layer in model.layers:
        a, b = layer.r_inner, layer.r_outer
        if layer is ring:
            radii = list(np.linspace(a, b, ring_layers + 1))
        elif a == 0.0:
            m = max(2, math.ceil(b / step))
            radii = list(np.linspace(0.0, b, m + 1))
        else:
            growth = 1 + 2 * math.pi / n
            m = max(1, math.ceil(math.log(b / a) / math.log(growth)))
            radii = list(a * (b / a) ** (np.arange(m + 1) / m))
        for r in radii:
            if levels and math.isclose(r, levels[-1][0], rel_tol=1e-12, abs_tol=1e-15):
                continue
            levels.append((float(r), n))
    if levels[0][0] == 0.0:  # disc: coarsen inward, centre node
        counts = [n] * len(levels)
        for i in range(len(levels) - 2, 0, -1):
            c = counts[i + 1]
            dr = levels[i + 1][0] - levels[i][0]
            counts[i] = c // 2 if c % 2 == 0 and c >= 12 and 2 * math.pi * levels[i][0] / c < 0.5 * dr else c
        counts[0] = 1
        levels = [(r, c) for (r, _), c in zip(levels, counts)]
    return levels


def polar_mesh(levels: list[tuple[float, int]]):
    """A MeshTri2 on the circles ``levels`` [(r, n)]; mid-side nodes of edges along a circle lie on it."""
    from skfem import MeshTri1, MeshTri2

    points, offsets = [], []
    for r, n in levels:
        offsets.append(len(points))
        theta = 2 * np.pi * np.arange(n) / n
        points.extend(zip(r * np.cos(theta), r * np.sin(theta)))
    triangles = []
    for (_, na), (_, nb), oa, ob in zip(levels[:-1], levels[1:], offsets[:-1], offsets[1:]):
        if na == 1:
            triangles += [(oa, ob + j, ob + (j + 1) % nb) for j in range(nb)]
        elif na == nb:
            for j in range(na):
                p0, p1, q0, q1 = oa + j, oa + (j + 1) % na, ob + j, ob + (j + 1) % nb
                triangles += ([(p0, q1, p1), (p0, q0, q1)] if j % 2 == 0 else [(p0, q0, p1), (p1, q0, q1)])
        elif nb == 2 * na:
            for j in range(na):
                p0, p1 = oa + j, oa + (j + 1) % na
                q0, q1, q2 = ob + 2 * j, ob + 2 * j + 1, ob + (2 * j + 2) % nb
                triangles += [(p0, q0, q1), (p0, q1, p1), (p1, q1, q2)]
        else:
            raise ValueError(f"angular counts {na} -> {nb}: equal or doubling outward only")
    p = np.array(points, dtype=float).T
    t = np.array(triangles, dtype=np.int64).T
    a, b, c = p[:, t[0]], p[:, t[1]], p[:, t[2]]  # orient every triangle counter-clockwise
    flip = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]) < 0
    t[1, flip], t[2, flip] = t[2, flip], t[1, flip].copy()
    mesh = MeshTri2.from_mesh(MeshTri1(p, t))
    radius = np.hypot(p[0], p[1])
    f = mesh.facets
    on_circle = np.isclose(radius[f[0]], radius[f[1]], rtol=1e-12) & (radius[f[0]] > 0)
    dofs = mesh.dofs.facet_dofs[0, on_circle]
    doflocs = mesh.doflocs.copy()
    target = radius[f[0, on_circle]]
    doflocs[:, dofs] *= target / np.linalg.norm(doflocs[:, dofs], axis=0)
    return replace(mesh, doflocs=doflocs)


# --- solve ----------------------------------------------------------------------------------------

def _lame(e: float, nu: float, plane: str) -> tuple[float, float]:
    mu = e / (2 * (1 + nu))
    if plane == "stress":
        return e * nu / (1 - nu ** 2), mu
    if plane == "strain":
        return e * nu / ((1 + nu) * (1 - 2 * nu)), mu
    raise ValueError(f"plane must be 'stress' or 'strain', not {plane!r}")


class Solver:
    """The assembled model of one RingModel on one mesh: displacements under raceway point loads."""

    def __init__(self, model: RingModel, n: int = ANGULAR_ELEMENTS, ring_layers: int = RING_LAYERS,
                 plane: str = "stress"):
        from skfem import Basis, ElementTriP2, ElementVector, LinearForm, asm
        from skfem.models.elasticity import linear_elasticity

        self.model, self.n = model, n
        self.levels = radial_levels(model, n, ring_layers)
        self.mesh = mesh = polar_mesh(self.levels)
        element = ElementVector(ElementTriP2())
        self.basis = Basis(mesh, element, intorder=4)
        centroid = np.hypot(*mesh.p[:, mesh.t].mean(axis=1))
        self.stiffness = None
        self.layer_of = {}
        for layer in model.layers:
            cells = np.nonzero((centroid > layer.r_inner) & (centroid < layer.r_outer))[0]
            self.layer_of[layer.name] = cells
            lam, mu = _lame(layer.youngs_modulus, layer.poisson_ratio, plane)
            part = asm(linear_elasticity(lam, mu), Basis(mesh, element, intorder=4, elements=cells))
            self.stiffness = part if self.stiffness is None else self.stiffness + part
        self.stiffness = self.stiffness * model.thickness
        ref = Basis(mesh, element, intorder=4, elements=self.layer_of[model.reference])

        @LinearForm
        def unit_x(v, w):
            return v[0]

        @LinearForm
        def unit_y(v, w):
            return v[1]

        self.mean_x, self.mean_y = asm(unit_x, ref), asm(unit_y, ref)
        self.reference_area = float(self.mean_x.sum())  # sum of the x-weights = area of the reference
        radius = np.hypot(*mesh.p)
        self._vertex_level = {}
        start = 0
        for r, count in self.levels:
            self._vertex_level[r] = np.arange(start, start + count)
            start += count
        self.outer_radius = self.levels[-1][0]
        self.nodal = self.basis.nodal_dofs  # (2, vertices): x, y dofs
        if model.clamped_outside:
            facets = mesh.facets
            outer = np.nonzero(np.isclose(radius[facets[0]], self.outer_radius, rtol=1e-12)
                               & np.isclose(radius[facets[1]], self.outer_radius, rtol=1e-12))[0]
            self.fixed = self.basis.get_dofs(facets=outer).flatten()
        else:  # three point constraints: x, y at (0, R), x at (0, -R) (the loads are in equilibrium)
            rim = self._vertex_level[self.outer_radius]
            top, bottom = rim[len(rim) // 4], rim[3 * len(rim) // 4]
            self.fixed = np.array([self.nodal[0, top], self.nodal[1, top], self.nodal[0, bottom]])
        # raceway nodes: the vertices on its circle and the mid-side nodes of its edges, by angle
        race = self._vertex_level[self._level_radius(model.raceway_radius)]
        facets = mesh.facets
        on = np.nonzero(np.isin(facets[0], race) & np.isin(facets[1], race))[0]
        mids = self.basis.facet_dofs[:, on]
        dofs = np.concatenate([self.nodal[:, race], mids], axis=1)
        where = self.basis.doflocs[:, dofs[0]]
        angle = np.mod(np.arctan2(where[1], where[0]), 2 * np.pi)
        order = np.argsort(angle)
        self.race_dofs, self.race_angle = dofs[:, order], angle[order]
        self.race_vertices = race

    def _level_radius(self, r: float) -> float:
        return min(self._vertex_level, key=lambda x: abs(x - r))

    def vertex_at(self, radius: float, angle: float) -> int:
        """The vertex on the mesh circle nearest ``radius`` at the angle nearest ``angle``."""
        nodes = self._vertex_level[self._level_radius(radius)]
        count = len(nodes)
        return int(nodes[int(round(np.mod(angle, 2 * np.pi) / (2 * np.pi) * count)) % count])

    def solve(self, forces: list[tuple[int, float, float]], balance: bool = False,
              rhs: np.ndarray | None = None) -> np.ndarray:
        """Displacement under vertex forces [(vertex, F_x, F_y)] (plus the load vector ``rhs``); with
        ``balance`` the resultant is carried off by a uniform body force over the reference layer (needed
        for a free body)."""
        from skfem import condense, solve

        rhs = np.zeros(self.basis.N) if rhs is None else np.array(rhs, dtype=float)
        for vertex, fx, fy in forces:
            rhs[self.nodal[0, vertex]] += fx
            rhs[self.nodal[1, vertex]] += fy
        # the resultant: the x (y) weights of a P2 vector field sum to its integral (partition of unity)
        total = np.array([rhs[self.nodal[0]].sum() + rhs[self.basis.facet_dofs[0]].sum(),
                          rhs[self.nodal[1]].sum() + rhs[self.basis.facet_dofs[1]].sum()])
        if balance:
            rhs -= (total[0] * self.mean_x + total[1] * self.mean_y) / self.reference_area
        u = solve(*condense(self.stiffness, rhs, D=self.fixed))
        if not self.model.clamped_outside:  # remove the reference's mean translation
            tx = self.mean_x @ u / self.reference_area
            ty = self.mean_y @ u / self.reference_area
            u = u.copy()
            u[self.nodal[0]] -= tx
            u[self.nodal[1]] -= ty
            u[self.basis.facet_dofs[0]] -= tx
            u[self.basis.facet_dofs[1]] -= ty
        return u

    def radial(self, u: np.ndarray) -> np.ndarray:
        """Radial displacement (outward) at the raceway nodes, in the order of ``race_angle``."""
        c, s = np.cos(self.race_angle), np.sin(self.race_angle)
        return u[self.race_dofs[0]] * c + u[self.race_dofs[1]] * s

    def displacement(self, u: np.ndarray, vertex: int) -> np.ndarray:
        return np.array([u[self.nodal[0, vertex]], u[self.nodal[1, vertex]]])

    def raceway_load(self, half_width: float = LOAD_HALF_WIDTH) -> np.ndarray:
        """Load vector of a unit radial force at psi = 0 spread over the raceway as the pressure
        (1/(R a)) cos^2(pi psi/(2 a)), |psi| < a = ``half_width``, towards the ring (away from the roller)."""
        from skfem import FacetBasis, LinearForm, asm

        facets = self.mesh.facets
        race = self.race_vertices
        on = np.nonzero(np.isin(facets[0], race) & np.isin(facets[1], race))[0]
        sign = -1.0 if self.model.roller_outside else 1.0
        r = self.model.raceway_radius

        @LinearForm
        def pressure(v, w):
            x, y = w.x
            psi = np.arctan2(y, x)
            p = np.where(np.abs(psi) < half_width, np.cos(np.pi * psi / (2 * half_width)) ** 2, 0.0) / (r * half_width)
            rad = np.hypot(x, y)
            return sign * p * (x / rad * v[0] + y / rad * v[1])

        return asm(pressure, FacetBasis(self.mesh, self.basis.elem, facets=on, intorder=12))

    def fit(self, half_width: float = LOAD_HALF_WIDTH) -> Fit:
        """K_0..K_HARMONICS of a unit radial load at psi = 0 on the raceway (away from the roller positive).

        The load is spread over +-``half_width`` (:meth:`raceway_load`), which removes the logarithmic
        singularity of a point force, and its Fourier coefficients are then divided by those of the
        spread: for an axisymmetric structure the k-th harmonic of the response is the spread's k-th
        harmonic times that of the point force, so the K_k are the point force's. The raceway's
        radial displacement at its 2n nodes is fitted by least squares on cos k psi, sin k psi (k <= 8;
        on equally spaced nodes the Fourier sums; the sine terms vanish by symmetry to rounding).
        """
        sign = -1.0 if self.model.roller_outside else 1.0  # inner ring: the roller pushes inward
        u = self.radial(self.solve([], balance=not self.model.clamped_outside,
                                   rhs=self.raceway_load(half_width))) * sign
        psi = self.race_angle
        columns = [np.ones_like(psi)] + [f(j * psi) for j in range(1, HARMONICS + 1) for f in (np.cos, np.sin)]
        coef = np.linalg.lstsq(np.array(columns).T, u, rcond=None)[0]
        cosines = [coef[0]] + [coef[2 * j - 1] for j in range(1, HARMONICS + 1)]
        k = tuple(float(c / spread_factor(j, half_width)) for j, c in enumerate(cosines))
        return Fit(k, self.n, self.mesh.t.shape[1], self.mesh.p.shape[1], float(u[0]))


def spread_factor(k: int, half_width: float) -> float:
    """k-th Fourier coefficient of the spread load relative to a point force: the mean of cos k psi
    under the weight cos^2(pi psi / (2 a)) / a over |psi| < a (1 - 0.003 for k = 2 at a = 3.75 deg)."""
    if k == 0:
        return 1.0
    x = k * half_width
    # int_{-a}^{a} cos^2(pi psi/2a) cos(k psi) dpsi / a = sin(x)/x * pi^2 / (pi^2 - x^2)
    return math.sin(x) / x * math.pi ** 2 / (math.pi ** 2 - x ** 2)


# --- the bearings of the parameter set --------------------------------------------------------------

@dataclass(frozen=True)
class Bearing:
    end: str
    pitch_diameter: float
    roller_diameter: float
    bore_diameter: float
    outer_diameter: float
    width: float
    youngs_modulus: float
    poisson_ratio: float
    shaft_youngs_modulus: float

    @property
    def outer_raceway(self) -> float:
        return (self.pitch_diameter + self.roller_diameter) / 2

    @property
    def inner_raceway(self) -> float:
        return (self.pitch_diameter - self.roller_diameter) / 2

    @property
    def housing_radius(self) -> float:
        return HOUSING_RADIUS_RATIO * self.outer_diameter / 2

    def outer_ring(self, mounted: bool = True) -> RingModel:
        e, nu = self.youngs_modulus, self.poisson_ratio
        ring = Layer(self.outer_raceway, self.outer_diameter / 2, e, nu, "ring")
        layers = (ring,) + ((Layer(self.outer_diameter / 2, self.housing_radius, e, nu, "housing"),) if mounted else ())
        return RingModel(layers, self.outer_raceway, False, self.width, mounted, "ring")

    def inner_ring(self, mounted: bool = True) -> RingModel:
        e, nu = self.youngs_modulus, self.poisson_ratio
        ring = Layer(self.bore_diameter / 2, self.inner_raceway, e, nu, "ring")
        if not mounted:
            return RingModel((ring,), self.inner_raceway, True, self.width, False, "ring")
        shaft = Layer(0.0, self.bore_diameter / 2, self.shaft_youngs_modulus, nu, "shaft")
        return RingModel((shaft, ring), self.inner_raceway, True, self.width, False, "shaft")

    def thin_ring_k2(self, ring: str) -> float:
        """R_m^3 / (9 pi E I) of the free ring (docs/model/bearings.md#thin-ring-k2)."""
        a, b = ((self.outer_raceway, self.outer_diameter / 2) if ring == "outer"
                else (self.bore_diameter / 2, self.inner_raceway))
        h, r_m = b - a, (a + b) / 2
        return r_m ** 3 / (9 * math.pi * self.youngs_modulus * self.width * h ** 3 / 12)


def bearings(path: Path = PARAMETER_SET) -> dict[str, Bearing]:
    from tmdyn.runtime import Parameters

    p = Parameters.load(path)
    return {end: Bearing(end, p[f"pitch_diameter_{end}"], p[f"roller_diameter_{end}"],
                         p[f"inner_ring_bore_diameter_{end}"], OUTER_DIAMETER[end], WIDTH[end],
                         p["bearing_youngs_modulus"], p["bearing_poisson_ratio"], p["shaft_youngs_modulus"])
            for end in ("db", "ndb")}


def coefficients(path: Path = PARAMETER_SET, n: int = ANGULAR_ELEMENTS, ring_layers: int = RING_LAYERS,
                 plane: str = "stress") -> dict[tuple[str, str], Fit]:
    """{(ring, end): Fit} of the mounted rings: ring 'outer' (in its housing) or 'inner' (on the shaft)."""
    out = {}
    for end, bearing in bearings(path).items():
        for ring in ("outer", "inner"):
            model = bearing.outer_ring() if ring == "outer" else bearing.inner_ring()
            out[ring, end] = Solver(model, n, ring_layers, plane).fit()
    return out


# --- writing the parameter set ------------------------------------------------------------------------

def _number(x: float) -> str:
    """Three significant digits, as TOML floats (the same text for the same value)."""
    text = f"{x:.3g}"
    if text in ("-0", "0"):
        return "0.0"
    return text if any(ch in text for ch in ".e") else text + ".0"


def _mm(x: float) -> str:
    return f"{x * 1e3:g} mm"


def provenance(ring: str, end: str, k: int, fit: Fit, bearing: Bearing, ring_layers: int) -> str:
    e, nu = bearing.youngs_modulus, bearing.poisson_ratio
    if ring == "outer":
        geometry = (f"outer ring raceway R {_mm(bearing.outer_raceway)} to OD {_mm(bearing.outer_diameter)}, "
                    f"B {_mm(bearing.width)}, bonded in a steel housing annulus to R {_mm(bearing.housing_radius)} "
                    f"(1.4 x D/2) clamped there [E]")
    else:
        geometry = (f"inner ring bore {_mm(bearing.bore_diameter)} to raceway R {_mm(bearing.inner_raceway)}, "
                    f"B {_mm(bearing.width)}, bonded on a solid steel shaft disc of the bore diameter "
                    f"(E {bearing.shaft_youngs_modulus:.3g} Pa) carrying the load off by a uniform body force, "
                    f"u relative to its mean translation [E]")
    higher = ", ".join(f"K{j} {_number(fit.k[j])}" for j in (3, 4))
    return (f"[D] plane-stress FE fit (symbolic/ring_fe.py, scikit-fem P2 triangles, {fit.angular_elements} x "
            f"{ring_layers} over the ring, {fit.elements} elements): {geometry}; E {e:.3g} Pa, nu {nu:g}; "
            f"Fourier term {k} of the raceway's radial displacement under a radial point load (spread over "
            f"+-3.75 deg, its Fourier factors divided out)"
            + (f" (left out: {higher})" if k == 2 else "")
            + "; docs/model/bearings.md#ring-fe")


def render(text: str, fits: dict[tuple[str, str], Fit], bearing_by_end: dict[str, Bearing],
           ring_layers: int = RING_LAYERS) -> str:
    """``text`` (the parameter set) with the twelve ring distortion entries replaced by the fitted ones."""
    for (ring, end), fit in sorted(fits.items()):
        for k in range(3):
            key = f"{ring}_ring_distortion_k{k}_{end}"
            source = provenance(ring, end, k, fit, bearing_by_end[end], ring_layers).replace('"', "'")
            line = f'{key} = {{ value = {_number(fit.k[k])}, unit = "m/N", source = "{source}" }}'
            pattern = re.compile(rf"^{re.escape(key)} = .*$", re.MULTILINE)
            if len(pattern.findall(text)) != 1:
                raise ValueError(f"the parameter set must have exactly one line {key} = ...")
            text = pattern.sub(lambda _m, line=line: line, text)
    return text


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m tmdyn.symbolic.ring_fe", description=__doc__.splitlines()[0])
    parser.add_argument("--params", type=Path, default=PARAMETER_SET, help="parameter set TOML file (read, and "
                        "with --write rewritten)")
    parser.add_argument("--write", action="store_true", help="write the coefficients into the parameter set")
    parser.add_argument("--check", action="store_true", help="exit 1 if the parameter set differs from what "
                        "--write would write")
    parser.add_argument("-n", type=int, default=ANGULAR_ELEMENTS, help="angular elements around the ring")
    parser.add_argument("--layers", type=int, default=RING_LAYERS, help="element layers through the ring")
    args = parser.parse_args(argv)
    geometry = bearings(args.params)
    fits = coefficients(args.params, args.n, args.layers)
    strain = coefficients(args.params, args.n, args.layers, plane="strain") if not (args.write or args.check) else None
    for end, bearing in geometry.items():
        for ring in ("outer", "inner"):
            fit = fits[ring, end]
            free_model = bearing.outer_ring(False) if ring == "outer" else bearing.inner_ring(False)
            free = Solver(free_model, args.n, args.layers).fit()
            line = "  ".join(f"K{j} {fit.k[j]:.3e}" for j in range(HARMONICS + 1))
            print(f"{ring:5s} {end:3s} mounted: {line}  (peak {fit.peak:.3e} m/N)")
            print(f"{'':9s} free:    K0 {free.k[0]:.3e}  K1 {free.k[1]:.3e}  K2 {free.k[2]:.3e}  "
                  f"thin ring K2 {bearing.thin_ring_k2(ring):.3e}")
            if strain is not None:
                s = strain[ring, end]
                print(f"{'':9s} plane strain: K0 {s.k[0]:.3e}  K1 {s.k[1]:.3e}  K2 {s.k[2]:.3e}")
    text = args.params.read_text(encoding="utf-8")
    new = render(text, fits, geometry, args.layers)
    if args.check:
        if new != text:
            print(f"{args.params.name} is not what the fit writes; run with --write", file=sys.stderr)
            return 1
        return 0
    if args.write and new != text:
        args.params.write_text(new, encoding="utf-8")
    return 0


if __name__ == "__main__":
    sys.exit(main())
