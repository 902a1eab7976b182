"""The ring rail's modes at the sleepers as a fast real Fourier transform.

Sleeper i of a ring of N_s sleepers sits at theta_i = 2 pi i / N_s, where the rail's
displacement (``track.py``; Zhai, *Vehicle-Track Coupled Dynamics*, 2020, Ch. 2) is::

    w_i = q_0 + sum_{k=1..K} [q_ck cos(k theta_i) + q_sk sin(k theta_i)]          (synthesis)

and the pad tensions f_i load the modes with the transposed sums::

    Q_0 = sum_i f_i,   Q_ck = sum_i f_i cos(k theta_i),   Q_sk = sum_i f_i sin(k theta_i)   (analysis)

At the sleepers the modes alias: k and k + N_s take the same values, and k > N_s / 2 takes
those of N_s - k with the sine negated. What is left is the real discrete Fourier transform
F_m = sum_i f_i e^(-2 pi i m i / N_s) = C_m - i S_m for m = 0..N_s/2, evaluated here by a
mixed-radix Cooley-Tukey decimation in time (Cooley and Tukey, Math. Comp. 19, 1965) that
keeps only the Hermitian half of every sub-transform (real input: F_(n-m) = conj F_m), with
radix-2 and radix-4 butterflies and, for odd prime radices, the p-point sum taken over the
pairs t_r +- t_(p-r) (as in Singleton's mixed-radix FFT, IEEE Trans. Audio Electroacoust.
17, 1969). A prime N_s (or prime factor) leaves a p-point sum: the direct sum, halved by
that pairing. Of the orders of the radices the one with the fewest operations is used; the
plain direct sums are a candidate too, as a safeguard (pruned to the K modes asked for,
the transform has taken fewer operations in every case tried, K = 1 included).

The synthesis is the transpose of the analysis, obtained from it by the transposition
principle: reverse-mode differentiation of the linear network (Griewank and Walther,
*Evaluating Derivatives*, 2nd ed., 2008), which gives the transposed network with as many
operations and the same constants. The constants are pure numbers of the structure
(N_s, K), every physical quantity stays outside these functions. Both are CasADi SX
functions; ``linear_elements.py`` calls them with SX arguments, so they are inlined, once
per rail, into its expanded element network.
"""
from __future__ import annotations

import itertools
import math
from dataclasses import dataclass
from fractions import Fraction
from functools import lru_cache

# --- exact constants -----------------------------------------------------------------------


def unit_root(k: int, n: int) -> tuple[float, float]:
    """(cos(2 pi k / n), sin(2 pi k / n)), reduced to the first octant so that symmetric angles get
    bit-identical values, with exact 0, +-1 and +-sqrt(1/2) at multiples of n / 8."""
    t = Fraction(k % n, n)
    if t >= Fraction(1, 2):
        c, s = unit_root_of_fraction(t - Fraction(1, 2))
        return -c, -s
    return unit_root_of_fraction(t)


def unit_root_of_fraction(t: Fraction) -> tuple[float, float]:
    """(cos 2 pi t, sin 2 pi t) for 0 <= t < 1/2."""
    if t >= Fraction(1, 4):
        c, s = unit_root_of_fraction(t - Fraction(1, 4))
        return -s, c
    if t > Fraction(1, 8):
        c, s = unit_root_of_fraction(Fraction(1, 4) - t)
        return s, c
    if t == Fraction(1, 8):
        return math.sqrt(0.5), math.sqrt(0.5)
    if t == 0:
        return 1.0, 0.0
    angle = 2 * math.pi * t.numerator / t.denominator
    return math.cos(angle), math.sin(angle)


def mode_values(i: int, sleepers: int, pairs: int) -> list[float]:
    """[1, cos(k theta_i), sin(k theta_i) for k = 1..K] at theta_i = 2 pi i / N_s: row i of the synthesis."""
    values = [1.0]
    for k in range(1, pairs + 1):
        values += list(unit_root(k * i, sleepers))
    return values


# --- arithmetic with structural zeros (the int 0), on floats or CasADi SX scalars ----------

ZERO = 0


def _is_zero(x) -> bool:
    return isinstance(x, int) and x == 0


def add(x, y):
    return y if _is_zero(x) else x if _is_zero(y) else x + y


def sub(x, y):
    return negate(y) if _is_zero(x) else x if _is_zero(y) else x - y


def negate(x):
    return ZERO if _is_zero(x) else -x


def scale(c: float, x):
    """c x for a constant c (0, +-1 cost nothing)."""
    if _is_zero(x) or c == 0.0:
        return ZERO
    if c == 1.0:
        return x
    if c == -1.0:
        return -x
    return c * x


def total(terms):
    out = ZERO
    for t in terms:
        out = add(out, t)
    return out


# complex numbers are pairs (re, im)

def c_add(z, w):
    return add(z[0], w[0]), add(z[1], w[1])


def c_sub(z, w):
    return sub(z[0], w[0]), sub(z[1], w[1])


def conj(z):
    return z[0], negate(z[1])


def times_minus_i(z):
    """-i z = (im, -re)."""
    return z[1], negate(z[0])


def rotate(z, k: int, n: int):
    """z e^(-2 pi i k / n) = (re c + im s, im c - re s) with (c, s) = unit_root(k, n)."""
    c, s = unit_root(k, n)
    return add(scale(c, z[0]), scale(s, z[1])), sub(scale(c, z[1]), scale(s, z[0]))


# --- the transform ---------------------------------------------------------------------------


def small_dft(t: list) -> list:
    """y_j = sum_r e^(-2 pi i j r / p) t_r, j = 0..p-1, for complex t of length p.

    p = 2, 4: butterflies without multiplications. Odd p: with s_r = t_r + t_(p-r) and
    d_r = t_r - t_(p-r) (r = 1..(p-1)/2), y_0 = t_0 + sum s_r and
    y_j, y_(p-j) = a_j -+ i b_j, a_j = t_0 + sum_r cos(2 pi j r / p) s_r, b_j = sum_r sin(2 pi j r / p) d_r.
    """
    p = len(t)
    if p == 1:
        return list(t)
    if p == 2:
        return [c_add(t[0], t[1]), c_sub(t[0], t[1])]
    if p == 4:
        even_sum, even_diff = c_add(t[0], t[2]), c_sub(t[0], t[2])
        odd_sum, odd_diff = c_add(t[1], t[3]), times_minus_i(c_sub(t[1], t[3]))
        return [c_add(even_sum, odd_sum), c_add(even_diff, odd_diff), c_sub(even_sum, odd_sum),
                c_sub(even_diff, odd_diff)]
    if p % 2 == 0:
        raise ValueError(f"no butterfly for the even radix {p}")
    half = (p - 1) // 2
    sums = [c_add(t[r], t[p - r]) for r in range(1, half + 1)]
    diffs = [c_sub(t[r], t[p - r]) for r in range(1, half + 1)]
    y = [None] * p
    y[0] = (total([t[0][0]] + [s[0] for s in sums]), total([t[0][1]] + [s[1] for s in sums]))
    for j in range(1, half + 1):
        cos_sin = [unit_root(j * r, p) for r in range(1, half + 1)]
        a = (total([t[0][0]] + [scale(c, s[0]) for (c, _), s in zip(cos_sin, sums)]),
             total([t[0][1]] + [scale(c, s[1]) for (c, _), s in zip(cos_sin, sums)]))
        b = (total([scale(sn, d[0]) for (_, sn), d in zip(cos_sin, diffs)]),
             total([scale(sn, d[1]) for (_, sn), d in zip(cos_sin, diffs)]))
        minus_i_b = times_minus_i(b)
        y[j], y[p - j] = c_add(a, minus_i_b), c_sub(a, minus_i_b)
    return y


def radices(n: int) -> tuple[int, ...]:
    """The prime factors of n, pairs of 2 merged into 4 (radix-4 butterflies need no multiplications)."""
    factors, m, d = [], n, 2
    while d * d <= m:
        while m % d == 0:
            factors.append(d)
            m //= d
        d += 1
    if m > 1:
        factors.append(m)
    twos = factors.count(2)
    return tuple([4] * (twos // 2) + [2] * (twos % 2) + [f for f in factors if f != 2])


def real_dft(x: list, order: tuple[int, ...]) -> list:
    """F_m = sum_i x_i e^(-2 pi i m i / n) for m = 0..n//2, real x, by Cooley-Tukey decimation in time.

    With p = order[0], n = p n', and G_r the transform of x_(p i' + r):
    F_(m' + j n') = sum_r e^(-2 pi i j r / p) [e^(-2 pi i m' r / n) G_r(m')], one p-point butterfly
    per m' = 0..n'//2; G_r(m') for m' > n'/2 is conj G_r(n' - m'), and F_m beyond the butterflies
    is conj F_(n - m).
    """
    n = len(x)
    if n == 1:
        return [(x[0], ZERO)]
    p, rest = order[0], order[1:]
    n_sub = n // p
    subs = [real_dft(x[r::p], rest) for r in range(p)]

    def sub_spectrum(r: int, m: int):
        m %= n_sub
        return subs[r][m] if m <= n_sub // 2 else conj(subs[r][n_sub - m])

    spectrum = {}
    for m_sub in range(n_sub // 2 + 1):
        twiddled = [rotate(sub_spectrum(r, m_sub), m_sub * r, n) for r in range(p)]
        for j, y in enumerate(small_dft(twiddled)):
            spectrum[m_sub + j * n_sub] = y
    return [spectrum[m] if m in spectrum else conj(spectrum[n - m]) for m in range(n // 2 + 1)]


def alias(k: int, sleepers: int) -> tuple[int, int]:
    """(m, sign) with cos(k theta_i) = cos(m theta_i), sin(k theta_i) = sign sin(m theta_i) at every
    sleeper, 0 <= m <= N_s / 2 (sign 0 where the sine vanishes at all sleepers)."""
    r = k % sleepers
    m, sign = (r, 1) if 2 * r <= sleepers else (sleepers - r, -1)
    return m, (0 if m == 0 or 2 * m == sleepers else sign)


def modal_sums(f: list, sleepers: int, pairs: int, order: tuple[int, ...] | None = None) -> list:
    """[sum f_i, sum f_i cos(k theta_i), sum f_i sin(k theta_i) for k = 1..K] by the real FFT.

    C_m = Re F_m, S_m = -Im F_m; mode k reads its alias m (``alias``).
    """
    spectrum = real_dft(list(f), order or radices(sleepers))
    out = [spectrum[0][0]]
    for k in range(1, pairs + 1):
        m, sign = alias(k, sleepers)
        out += [spectrum[m][0], scale(-float(sign), spectrum[m][1]) if sign else ZERO]
    return out


def direct_modal_sums(f: list, sleepers: int, pairs: int) -> list:
    """The same sums term by term: sum_i f_i psi_j(theta_i), psi_j = [1, cos k theta, sin k theta]."""
    rows = [mode_values(i, sleepers, pairs) for i in range(sleepers)]
    return [total([scale(rows[i][j], f[i]) for i in range(sleepers)]) for j in range(2 * pairs + 1)]


# --- CasADi functions --------------------------------------------------------------------------

def operation_count(function) -> int:
    """Additions, subtractions, negations, multiplications and divisions of an SX function."""
    import casadi as ca
    arithmetic = {ca.OP_ADD, ca.OP_SUB, ca.OP_MUL, ca.OP_NEG, ca.OP_DIV}
    return sum(1 for k in range(function.n_instructions()) if function.instruction_id(k) in arithmetic)


def sx_column(values):
    """A CasADi SX column of scalars and structural zeros."""
    import casadi as ca
    return ca.vertcat(*[ca.SX(0) if _is_zero(v) else v for v in values])


def radix_orders(sleepers: int, limit: int = 24) -> list[tuple[int, ...]]:
    """Distinct orders of the radices (at most ``limit``, in a fixed order) for the fewest operations."""
    return sorted(set(itertools.permutations(radices(sleepers))))[:limit]


@lru_cache(maxsize=None)
def modal_sums_function(sleepers: int, pairs: int):
    """SX function sleeper_values[N_s] -> modal_sums[2K+1]: the cheapest of the radix orders and the direct sums."""
    import casadi as ca
    f = ca.SX.sym("sleeper_values", sleepers)
    entries = [f[i] for i in range(sleepers)]
    name = f"rail_modal_sums_{sleepers}_{pairs}"
    candidates = [sx_column(direct_modal_sums(entries, sleepers, pairs))]
    candidates += [sx_column(modal_sums(entries, sleepers, pairs, order)) for order in radix_orders(sleepers)]
    functions = [ca.Function(name, [f], [y], ["sleeper_values"], ["modal_sums"]) for y in candidates]
    counts = [operation_count(g) for g in functions]
    return functions[counts.index(min(counts))]  # first of the cheapest: deterministic


@lru_cache(maxsize=None)
def sleeper_values_function(sleepers: int, pairs: int):
    """SX function modal[2K+1] -> sleeper_values[N_s], w = Psi q: the transpose of ``modal_sums_function``.

    w = (d sums / d f)' q by reverse-mode differentiation of the linear analysis network: the
    transposed network, as many operations, exact constants.
    """
    import casadi as ca
    analysis = modal_sums_function(sleepers, pairs)
    f = ca.SX.sym("f", sleepers)
    modal = ca.SX.sym("modal", 2 * pairs + 1)
    w = ca.jtimes(analysis(f), f, modal, True)
    if ca.depends_on(w, f):
        raise AssertionError("the analysis network is not linear")
    return ca.Function(f"rail_sleeper_values_{sleepers}_{pairs}", [modal], [w], ["modal"], ["sleeper_values"])


# --- the rail-seat description used by linear_elements ------------------------------------------


@dataclass(frozen=True)
class SleeperModes:
    """Modal coordinates [q_0, q_c1, q_s1, ..., q_cK, q_sK] of a ring sampled at N_s equally spaced sleepers."""

    coordinates: tuple[str, ...]
    sleepers: int
    pairs: int

    def __post_init__(self):
        if len(self.coordinates) != 2 * self.pairs + 1:
            raise ValueError(f"{len(self.coordinates)} coordinates for {self.pairs} mode pairs")

    def values_at(self, sleeper: int) -> list[float]:
        return mode_values(sleeper, self.sleepers, self.pairs)

    def at_sleepers(self, modal):
        """w_i at all sleepers, from the modal amplitudes (a CasADi column of length 2K + 1)."""
        return sleeper_values_function(self.sleepers, self.pairs)(modal)

    def loads(self, at_sleepers):
        """The generalized forces sum_i f_i psi_j(theta_i) of sleeper loads f (a column of length N_s)."""
        return modal_sums_function(self.sleepers, self.pairs)(at_sleepers)


@dataclass(frozen=True)
class RailSeat:
    """An element whose elongation contains sign * w_i, the ring's displacement at sleeper i."""

    modes: SleeperModes
    sleeper: int
    sign: int = 1
