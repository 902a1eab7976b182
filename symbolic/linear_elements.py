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

Rail pads: an element may say that its elongation contains sign * w_i, the ring rail's
displacement at sleeper i (a :class:`~symbolic.rail_transform.RailSeat`). Those gradient
entries (a dense row over the rail's 2K + 1 modes) are then left out of G and applied for
all the seats on one rail at once by the fast transform of ``rail_transform.py``::

    Delta = G_0 q + P Psi q_r,   T = F0 + k o Delta + c o Delta_dot,   Q = -G_0' T - E Psi' P' T

with G_0 the rest of G, P (elements x sleepers) the seats' signs, Psi (sleepers x modes) the
mode shapes at the sleepers (``rail_transform.sleeper_values_function``; Psi' is
``modal_sums_function``) and E the rail's columns among the coordinates. If all the seats
of a rail have the same stiffness and damping expressions, k and c, then
k Psi q_r + c Psi q_r_dot = Psi (k q_r + c q_r_dot), which is transformed once.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import sympy as sp

from .rail_transform import RailSeat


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
    rail_seat: RailSeat | None = None  # the part of the gradient that is sign * (mode shapes at a sleeper)


@dataclass
class LinearElements:
    """Collects linear spring-dampers by their elongations."""

    coordinates: list  # Coordinate objects, in system order
    elements: list = field(default_factory=list)

    def __post_init__(self):
        self._q = {c.symbol: c.name for c in self.coordinates}
        self._symbols = set(self._q)

    def add(self, name: str, elongation, stiffness, damping=0, preload=0, rail_seat: RailSeat | None = None) -> Element:
        """A spring-damper whose elongation (linear and homogeneous in q) is given; tension F0 + k D + c D_dot.

        ``rail_seat``: the elongation contains sign * w_i of a ring rail (checked against the gradient).
        """
        gradient = linear_coefficients(elongation, self._symbols)
        element = Element(name, {self._q[s]: c for s, c in gradient.items() if c != 0},
                          sp.sympify(stiffness), sp.sympify(damping), sp.sympify(preload), rail_seat)
        if rail_seat is not None:
            check_rail_seat(element)
        self.elements.append(element)
        return element

    def add_between(self, name: str, displacement_a, displacement_b, stiffness, damping=0, preload=0,
                    rail_seat: RailSeat | None = None) -> Element:
        """A spring-damper from a to b along one axis: elongation u_b - u_a."""
        return self.add(name, sp.sympify(displacement_b) - sp.sympify(displacement_a), stiffness, damping, preload,
                        rail_seat)

    def elongation(self, element: Element):
        """Delta = g . q as a sympy expression (for outputs)."""
        return sp.Add(*[c * sp.Symbol(n, real=True) for n, c in element.gradient.items()])

    def tension(self, element: Element):
        """k Delta + c Delta_dot as a sympy expression (for outputs)."""
        rate = sp.Add(*[c * sp.Symbol(f"{n}_dot", real=True) for n, c in element.gradient.items()])
        return element.preload + element.stiffness * self.elongation(element) + element.damping * rate


SEAT_TOLERANCE = 1e-15  # a few units in the last place of mode values |psi| <= 1 rounded by two routes


def check_rail_seat(element: Element) -> None:
    """The gradient's entries on the seat's rail modes must be sign * psi_j(theta_i), the transform's row."""
    seat = element.rail_seat
    for name, value in zip(seat.modes.coordinates, seat.modes.values_at(seat.sleeper)):
        coefficient = sp.sympify(element.gradient.get(name, 0))
        if not coefficient.is_number or abs(float(coefficient) - seat.sign * value) > SEAT_TOLERANCE:
            raise ValueError(f"{element.name}: d elongation / d {name} = {coefficient}, but the rail seat at "
                             f"sleeper {seat.sleeper} says {seat.sign * value!r}")


def rail_seat_groups(elements: list) -> dict:
    """Rows of the elements seated on each rail (SleeperModes -> rows), in order of first appearance."""
    groups: dict = {}
    for row, e in enumerate(elements):
        if e.rail_seat is not None:
            groups.setdefault(e.rail_seat.modes, []).append(row)
    return groups


def shared_stiffness_and_damping(elements: list, rows: list):
    """(k, c) if every element of ``rows`` has the same stiffness and damping expressions, else None."""
    first = elements[rows[0]]
    if all(elements[r].stiffness == first.stiffness and elements[r].damping == first.damping for r in rows):
        return first.stiffness, first.damping
    return None


def assemble(elements: list, coordinate_names: list, translate, q, q_dot):
    """(Q, V): generalized forces -G'(F0 + k o Gq + c o Gq_dot) and the strain energy F0.D + k D^2/2, as MX.

    Rail seats (``Element.rail_seat``) enter through the rail transform instead of dense rows of G.
    """
    import casadi as ca
    n_e, n = len(elements), len(coordinate_names)
    if n_e == 0:
        return ca.MX.zeros(n, 1), ca.MX(0)
    index = {name: i for i, name in enumerate(coordinate_names)}
    numeric, parametric = {}, {}
    for row, e in enumerate(elements):
        on_transform = set(e.rail_seat.modes.coordinates) if e.rail_seat is not None else set()
        for name, coefficient in e.gradient.items():
            if name in on_transform:
                continue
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
    seats = [RailSeatGroup.of(modes, rows, elements, index) for modes, rows in rail_seat_groups(elements).items()]
    for group in seats:
        rail_q, rail_q_dot = q[group.columns], q_dot[group.columns]
        rail = group.on_rows(group.modes.at_sleepers(rail_q))
        stretch = _add_at(stretch, group.rows, rail)
        shared = shared_stiffness_and_damping(elements, group.rows)
        if shared is not None:  # k Psi q_r + c Psi q_r_dot = Psi (k q_r + c q_r_dot): one transform
            k_seat, c_seat = (ca.MX(translate(x)) for x in shared)
            seated = group.on_rows(group.modes.at_sleepers(k_seat * rail_q + c_seat * rail_q_dot))
        else:
            seated = k[group.rows] * rail + c[group.rows] * group.on_rows(group.modes.at_sleepers(rail_q_dot))
        tension = _add_at(tension, group.rows, seated)
    energy = ca.dot(k, stretch ** 2) / 2
    preloaded = [i for i, e in enumerate(elements) if e.preload != 0]
    if preloaded:
        f0 = ca.MX.zeros(n_e, 1)
        for i in preloaded:
            f0[i] = ca.MX(translate(elements[i].preload))
        tension = tension + f0
        energy = energy + ca.dot(f0, stretch)
    forces = -times_g_transposed(tension)
    for group in seats:
        forces = _add_at(forces, group.columns, -group.modes.loads(group.at_sleepers(tension[group.rows])))
    return forces, energy


@dataclass(frozen=True)
class RailSeatGroup:
    """The elements seated on one rail: their rows, sleepers and signs, and the rail's coordinate columns.

    on_rows(w) = sign_r w_(i_r) for the rows r; at_sleepers(t) = sum_r sign_r t_r at each sleeper i
    (P' t, P the rows-by-sleepers matrix of the signs): plain indexing when every sleeper has one
    seat of sign +1, a small constant product otherwise.
    """

    modes: object  # rail_transform.SleeperModes
    rows: list
    sleepers: list
    signs: list
    columns: list

    @classmethod
    def of(cls, modes, rows: list, elements: list, index: dict) -> "RailSeatGroup":
        return cls(modes, list(rows), [elements[r].rail_seat.sleeper for r in rows],
                   [elements[r].rail_seat.sign for r in rows], [index[name] for name in modes.coordinates])

    def one_positive_seat_per_sleeper(self) -> bool:
        return sorted(self.sleepers) == list(range(self.modes.sleepers)) and all(s == 1 for s in self.signs)

    def on_rows(self, at_sleepers):
        import casadi as ca
        picked = at_sleepers[self.sleepers]
        return picked if all(s == 1 for s in self.signs) else ca.DM(self.signs) * picked

    def at_sleepers(self, on_rows):
        import casadi as ca
        if self.one_positive_seat_per_sleeper():
            position = {sleeper: j for j, sleeper in enumerate(self.sleepers)}
            return on_rows[[position[i] for i in range(self.modes.sleepers)]]
        signs = _sparse_dm({(i, j): float(s) for j, (i, s) in enumerate(zip(self.sleepers, self.signs))},
                           self.modes.sleepers, len(self.rows))
        return ca.mtimes(signs, on_rows)


def _add_at(vector, indices: list, values):
    """``vector`` with ``values`` added at ``indices`` (CasADi updates the work vector in place)."""
    import casadi as ca
    out = ca.MX(vector)
    out[indices] = vector[indices] + values
    return out


def _sparse_dm(entries: dict, rows: int, cols: int):
    import casadi as ca
    keys = sorted((rc for rc, v in entries.items() if v != 0.0), key=lambda rc: (rc[1], rc[0]))
    sparsity = ca.Sparsity.triplet(rows, cols, [r for r, _ in keys], [c for _, c in keys])
    return ca.DM(sparsity, [entries[rc] for rc in keys])
