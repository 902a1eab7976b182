"""Linear spring-dampers between body points, assembled as sparse matrix products.

A spring-damper of stiffness k and damping c whose elongation is a linear,
homogeneous function Delta = g . q of the coordinates stores V = k Delta^2 / 2
and dissipates with Rayleigh's function D = c Delta_dot^2 / 2; its generalized
forces are (Lagrange's equations with dissipation, e.g. Meirovitch, *Methods of
Analytical Dynamics*, 1970, Sec. 4.5)::

    Q = -(k Delta + c Delta_dot) g,   Delta_dot = g . q_dot

Stacking the gradients g_e of all elements as the rows of G, the whole set is
Q = -G' (k o G q + c o G q_dot), which the CasADi graph evaluates as two sparse
matrix products (the numeric part of G is a constant sparse matrix, the part
that depends on parameters, such as lever arms, a small parametric one). This
keeps the generated code small for the track's hundreds of elements.

Working from the elongation lets the two ends live in different frames (a motor
frame against the vehicle frame): only Delta has to be written in one frame.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import sympy as sp


def linear_coefficients(expr, symbols) -> dict:
    """d expr / d s for the ``symbols`` in ``expr``, term by term (fast for long linear sums)."""
    coefficients: dict = {}
    for term in sp.Add.make_args(sp.sympify(expr)):
        present = term.free_symbols & symbols
        if not present:
            continue
        if len(present) == 1:
            s = next(iter(present))
            c = term / s
            if s not in c.free_symbols:
                coefficients.setdefault(s, []).append(c)
                continue
        raise ValueError(f"elongation term {term} is not linear in the coordinates")
    return {s: sp.Add(*terms) for s, terms in coefficients.items()}


@dataclass(frozen=True)
class Element:
    name: str
    gradient: dict  # coordinate name -> d elongation / d q (a number or a parameter expression)
    stiffness: object
    damping: object
    preload: object = sp.Integer(0)  # tension at Delta = 0 (negative: a spring carrying weight in compression)


@dataclass
class LinearElements:
    """Collects linear spring-dampers by their elongations."""

    coordinates: list  # Coordinate objects, in system order
    elements: list = field(default_factory=list)

    def __post_init__(self):
        self._q = {c.symbol: c.name for c in self.coordinates}
        self._symbols = set(self._q)

    def add(self, name: str, elongation, stiffness, damping=0, preload=0) -> Element:
        """A spring-damper whose elongation (linear and homogeneous in q) is given; tension F0 + k D + c D_dot."""
        gradient = linear_coefficients(elongation, self._symbols)
        element = Element(name, {self._q[s]: c for s, c in gradient.items() if c != 0},
                          sp.sympify(stiffness), sp.sympify(damping), sp.sympify(preload))
        self.elements.append(element)
        return element

    def add_between(self, name: str, displacement_a, displacement_b, stiffness, damping=0, preload=0) -> Element:
        """A spring-damper from a to b along one axis: elongation u_b - u_a."""
        return self.add(name, sp.sympify(displacement_b) - sp.sympify(displacement_a), stiffness, damping, preload)

    def elongation(self, element: Element):
        """Delta = g . q as a sympy expression (for outputs)."""
        return sp.Add(*[c * sp.Symbol(n, real=True) for n, c in element.gradient.items()])

    def tension(self, element: Element):
        """k Delta + c Delta_dot as a sympy expression (for outputs)."""
        rate = sp.Add(*[c * sp.Symbol(f"{n}_dot", real=True) for n, c in element.gradient.items()])
        return element.preload + element.stiffness * self.elongation(element) + element.damping * rate


def assemble(elements: list, coordinate_names: list, translate, q, q_dot):
    """(Q, V): generalized forces -G'(F0 + k o Gq + c o Gq_dot) and the strain energy F0.D + k D^2/2, as MX."""
    import casadi as ca
    n_e, n = len(elements), len(coordinate_names)
    if n_e == 0:
        return ca.MX.zeros(n, 1), ca.MX(0)
    index = {name: i for i, name in enumerate(coordinate_names)}
    numeric, parametric = {}, {}
    for row, e in enumerate(elements):
        for name, coefficient in e.gradient.items():
            key = (row, index[name])
            if coefficient.is_number:
                numeric[key] = numeric.get(key, 0.0) + float(coefficient)
            else:
                parametric[key] = parametric.get(key, 0) + coefficient
    g = _sparse_dm(numeric, n_e, n)
    g_t = _sparse_dm({(c, r): v for (r, c), v in numeric.items()}, n, n_e)  # transposed at generation
    g_par = None
    if parametric:
        keys = sorted(parametric, key=lambda rc: (rc[1], rc[0]))  # column-major, as CasADi stores nonzeros
        sparsity = ca.Sparsity.triplet(n_e, n, [r for r, _ in keys], [c for _, c in keys])
        g_par = ca.MX(sparsity, ca.vertcat(*[ca.MX(translate(parametric[k])) for k in keys]))

    def times_g(x):
        return ca.mtimes(g, x) if g_par is None else ca.mtimes(g, x) + ca.mtimes(g_par, x)

    def times_g_transposed(f):
        return ca.mtimes(g_t, f) if g_par is None else ca.mtimes(g_t, f) + ca.mtimes(g_par.T, f)

    k = ca.vertcat(*[ca.MX(translate(e.stiffness)) for e in elements])
    c = ca.vertcat(*[ca.MX(translate(e.damping)) for e in elements])
    stretch = times_g(q)
    tension = k * stretch + c * times_g(q_dot)
    energy = ca.dot(k, stretch ** 2) / 2
    preloaded = [i for i, e in enumerate(elements) if e.preload != 0]
    if preloaded:
        f0 = ca.MX.zeros(n_e, 1)
        for i in preloaded:
            f0[i] = ca.MX(translate(elements[i].preload))
        tension = tension + f0
        energy = energy + ca.dot(f0, stretch)
    return -times_g_transposed(tension), energy


def _sparse_dm(entries: dict, rows: int, cols: int):
    import casadi as ca
    keys = sorted((rc for rc, v in entries.items() if v != 0.0), key=lambda rc: (rc[1], rc[0]))
    sparsity = ca.Sparsity.triplet(rows, cols, [r for r, _ in keys], [c for _, c in keys])
    return ca.DM(sparsity, [entries[rc] for rc in keys])
