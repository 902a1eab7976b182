"""Vector forward mode as C: the value of an SX function and its tangents along m directions in lanes.

CasADi's forward derivative of a function for m directions is m scalar copies of
the tangent code, one after the other. Here every tangent is a short vector of
m doubles (GCC/Clang vector extension), so one vector operation advances all
directions: the vector forward mode of Griewank & Walther, *Evaluating
Derivatives*, 2nd ed., SIAM 2008, Sec. 3.1 (Tapenade's and ADOL-C's
multi-directional mode). For each instruction of the function's SX algorithm
(``casadi.Function.instruction_id`` ...) the generator writes the nominal
operation, the same C operation as CasADi's code generator, so the values are
the same bit for bit, and the tangent rule of Griewank & Walther Table 2.3
(CasADi's partial derivatives). Activity analysis at generation time: a register
that holds a value independent of the seeded inputs carries no tangent code.

Rule differences from CasADi, same derivative: pow(x, c) with a constant c has
the partial c r / x (r = x^c) for x != 0, one division instead of a second pow
(CasADi: c pow(x, c - 1), kept at x = 0); a quotient's tangent is
(dx - r dy) / y.

Public pieces:

* :func:`dual_function_c`: a static C function ``(x, dx, y, dy)`` of an SX function;
* :func:`tangent_chunk_c`: ``tangent_chunk_zhai_<d>`` with CasADi's external calling
  convention (``casadi.external`` loads it), the Zhai loop over the dual step and
  the dual outputs at every sample (same signature and sample convention as
  :func:`symbolic.sensitivity.tangent_chunk`).
"""
from __future__ import annotations

import casadi as ca

LANE_TYPE = "tm_lane"

# nominal C of each operation (x, y: operand registers), as CasADi's code generator prints it
_NOMINAL = {
    ca.OP_ASSIGN: "{x}", ca.OP_ADD: "({x}+{y})", ca.OP_SUB: "({x}-{y})", ca.OP_MUL: "({x}*{y})",
    ca.OP_DIV: "({x}/{y})", ca.OP_NEG: "(-{x})", ca.OP_EXP: "exp({x})", ca.OP_LOG: "log({x})",
    ca.OP_POW: "pow({x},{y})", ca.OP_CONSTPOW: "pow({x},{y})", ca.OP_SQRT: "sqrt({x})",
    ca.OP_SQ: "({x}*{x})", ca.OP_TWICE: "(2.*{x})", ca.OP_SIN: "sin({x})", ca.OP_COS: "cos({x})",
    ca.OP_TAN: "tan({x})", ca.OP_ASIN: "asin({x})", ca.OP_ACOS: "acos({x})", ca.OP_ATAN: "atan({x})",
    ca.OP_LT: "({x}<{y})", ca.OP_LE: "({x}<={y})", ca.OP_EQ: "({x}=={y})", ca.OP_NE: "({x}!={y})",
    ca.OP_NOT: "(!{x})", ca.OP_AND: "({x}&&{y})", ca.OP_OR: "({x}||{y})", ca.OP_FLOOR: "floor({x})",
    ca.OP_CEIL: "ceil({x})", ca.OP_FMOD: "fmod({x},{y})", ca.OP_FABS: "fabs({x})",
    ca.OP_SIGN: "tm_sign({x})", ca.OP_COPYSIGN: "copysign({x},{y})", ca.OP_IF_ELSE_ZERO: "({x}?{y}:0)",
    ca.OP_ERF: "erf({x})", ca.OP_FMIN: "fmin({x},{y})", ca.OP_FMAX: "fmax({x},{y})", ca.OP_INV: "(1./{x})",
    ca.OP_SINH: "sinh({x})", ca.OP_COSH: "cosh({x})", ca.OP_TANH: "tanh({x})", ca.OP_ASINH: "asinh({x})",
    ca.OP_ACOSH: "acosh({x})", ca.OP_ATANH: "atanh({x})", ca.OP_ATAN2: "atan2({x},{y})",
    ca.OP_LOG1P: "log1p({x})", ca.OP_EXPM1: "expm1({x})", ca.OP_HYPOT: "hypot({x},{y})",
}
# operations whose value does not change with their operands almost everywhere: no tangent
_FLAT = {ca.OP_LT, ca.OP_LE, ca.OP_EQ, ca.OP_NE, ca.OP_NOT, ca.OP_AND, ca.OP_OR, ca.OP_FLOOR, ca.OP_CEIL,
         ca.OP_SIGN}
_BINARY = {ca.OP_ADD, ca.OP_SUB, ca.OP_MUL, ca.OP_DIV, ca.OP_POW, ca.OP_CONSTPOW, ca.OP_LT, ca.OP_LE, ca.OP_EQ,
           ca.OP_NE, ca.OP_AND, ca.OP_OR, ca.OP_FMOD, ca.OP_COPYSIGN, ca.OP_IF_ELSE_ZERO, ca.OP_FMIN, ca.OP_FMAX,
           ca.OP_ATAN2, ca.OP_HYPOT}


def _tangent(op: int, x: str, y: str, r: str, dx: str | None, dy: str | None) -> str:
    """C of the tangent of r = op(x, y) from the operands' tangents dx, dy (None: inactive operand).

    Partial derivatives as in Griewank & Walther (2008) Table 2.3; x, y, r are scalars, dx, dy lanes.
    """
    def lin(a: str | None, b: str | None, da: str | None = dx, db: str | None = dy) -> str:
        terms = [f"({a})*{da}" if a is not None else da for a, da in ((a, da), (b, db)) if da is not None]
        return " + ".join(terms)

    if op == ca.OP_ASSIGN:
        return dx
    if op == ca.OP_ADD:
        return f"{dx} + {dy}" if dx and dy else (dx or dy)
    if op == ca.OP_SUB:
        return f"{dx} - {dy}" if dx and dy else (dx or f"-{dy}")
    if op == ca.OP_MUL:
        return lin(y, x)
    if op == ca.OP_DIV:  # (dx - r dy) / y
        return (f"({dx} - {r}*{dy})/{y}" if dx and dy else f"{dx}/{y}" if dx else f"(-{r}/{y})*{dy}")
    if op == ca.OP_NEG:
        return f"-{dx}"
    if op == ca.OP_EXP:
        return f"{r}*{dx}"
    if op == ca.OP_LOG:
        return f"{dx}/{x}"
    if op == ca.OP_CONSTPOW:  # c r / x, or c x^(c - 1) at x = 0 (CasADi's form, finite there when c >= 1)
        return f"({x} != 0.0 ? {y}*{r}/{x} : {y}*pow({x},{y}-1.0))*{dx}"
    if op == ca.OP_POW:
        return lin(f"{x} != 0.0 ? {y}*{r}/{x} : {y}*pow({x},{y}-1.0)", f"log({x})*{r}")
    if op == ca.OP_SQRT:
        return f"{dx}/(2.*{r})"
    if op == ca.OP_SQ:
        return f"(2.*{x})*{dx}"
    if op == ca.OP_TWICE:
        return f"2.*{dx}"
    if op == ca.OP_SIN:
        return f"cos({x})*{dx}"
    if op == ca.OP_COS:
        return f"(-sin({x}))*{dx}"
    if op == ca.OP_TAN:
        return f"{dx}/(cos({x})*cos({x}))"
    if op == ca.OP_ASIN:
        return f"{dx}/sqrt(1.-{x}*{x})"
    if op == ca.OP_ACOS:
        return f"-{dx}/sqrt(1.-{x}*{x})"
    if op == ca.OP_ATAN:
        return f"{dx}/(1.+{x}*{x})"
    if op == ca.OP_FMOD:
        return lin(None, f"({r}-{x})/{y}")
    if op == ca.OP_FABS:
        return f"tm_sign({x})*{dx}"
    if op == ca.OP_COPYSIGN:
        return f"copysign(1.0,{y})*{dx}"
    if op == ca.OP_IF_ELSE_ZERO:
        return f"({x} ? {dy} : {LANE_TYPE}_zero)"
    if op == ca.OP_ERF:
        return f"(1.1283791670955126*exp(-{x}*{x}))*{dx}"  # 2/sqrt(pi)
    if op in (ca.OP_FMIN, ca.OP_FMAX):
        comparison = "<=" if op == ca.OP_FMIN else ">="
        return f"({x} {comparison} {y} ? {dx or LANE_TYPE + '_zero'} : {dy or LANE_TYPE + '_zero'})"
    if op == ca.OP_INV:
        return f"(-{r}*{r})*{dx}"
    if op == ca.OP_SINH:
        return f"cosh({x})*{dx}"
    if op == ca.OP_COSH:
        return f"sinh({x})*{dx}"
    if op == ca.OP_TANH:
        return f"(1.-{r}*{r})*{dx}"
    if op == ca.OP_ASINH:
        return f"{dx}/sqrt(1.+{x}*{x})"
    if op == ca.OP_ACOSH:
        return f"{dx}/(sqrt({x}-1.)*sqrt({x}+1.))"
    if op == ca.OP_ATANH:
        return f"{dx}/(1.-{x}*{x})"
    if op == ca.OP_ATAN2:  # atan2(x, y): partials y / (x^2 + y^2), -x / (x^2 + y^2)
        return f"({lin(y, '-' + x)})/({x}*{x}+{y}*{y})"
    if op == ca.OP_LOG1P:
        return f"{dx}/(1.+{x})"
    if op == ca.OP_EXPM1:
        return f"({r}+1.)*{dx}"
    if op == ca.OP_HYPOT:
        return f"({lin(x, y)})/{r}"
    raise ValueError(f"no tangent rule for CasADi operation {op}")


def dual_function_c(f: ca.Function, name: str, seeded: list[int], tangents: list[int],
                    values: list[bool] | None = None) -> str:
    """A static C function ``name(x, dx, y, dy)``: f's values and tangents along the lanes.

    ``x[i]``: input i (dense); ``dx[i]``: the tangents of its first ``seeded[i]`` entries (the
    rest have none; not read if 0); ``y[j]``: output j, written if ``values[j]`` (default all);
    ``dy[j]``: the tangents of its first ``tangents[j]`` entries (zero lanes where independent of
    the seeds). What no written output needs is left out (the C compiler drops it).
    """
    values = [True] * f.n_out() if values is None else values
    if not f.is_a("SXFunction"):
        raise ValueError(f"{f.name()}: the lane generator takes an SX function (expand it first)")
    for i in range(f.n_in()):
        if not f.sparsity_in(i).is_dense():
            raise ValueError(f"{f.name()}: input {f.name_in(i)} is not dense")
    registers = f.sz_w()
    lines = [f"static void {name}(const double* const* x, const {LANE_TYPE}* const* dx, double* const* y, "
             f"{LANE_TYPE}* const* dy) {{"]
    if registers:
        lines.append("  double " + ", ".join(f"w{k}" for k in range(registers)) + ";")
        lines.append(f"  {LANE_TYPE} " + ", ".join(f"d{k}" for k in range(registers)) + ";")
    active = [False] * registers
    for k in range(f.n_instructions()):
        op = f.instruction_id(k)
        if op == ca.OP_CONST:
            (out,) = f.instruction_output(k)
            lines.append(f"  w{out} = {_c_double(f.instruction_constant(k))};")
            active[out] = False
        elif op == ca.OP_INPUT:
            i, nz = f.instruction_input(k)
            (out,) = f.instruction_output(k)
            lines.append(f"  w{out} = x[{i}][{nz}];")
            active[out] = nz < seeded[i]
            if active[out]:
                lines.append(f"  d{out} = dx[{i}][{nz}];")
        elif op == ca.OP_OUTPUT:
            (src,) = f.instruction_input(k)
            j, nz = f.instruction_output(k)
            if values[j]:
                lines.append(f"  y[{j}][{nz}] = w{src};")
            if nz < tangents[j]:
                lines.append(f"  dy[{j}][{nz}] = {f'd{src}' if active[src] else LANE_TYPE + '_zero'};")
        elif op in _NOMINAL:
            args = f.instruction_input(k)
            (out,) = f.instruction_output(k)
            x = f"w{args[0]}"
            y = f"w{args[1]}" if op in _BINARY else ""
            value = _NOMINAL[op].format(x=x, y=y)
            operands = [args[0]] + ([args[1]] if op in _BINARY else [])
            live = op not in _FLAT and any(active[a] for a in operands)
            if op == ca.OP_IF_ELSE_ZERO:
                live = active[args[1]]
            if not live:
                lines.append(f"  w{out} = {value};")
            else:
                dx = f"d{args[0]}" if active[args[0]] and op != ca.OP_IF_ELSE_ZERO else None
                dy = f"d{args[1]}" if op in _BINARY and active[args[1]] else None
                lines.append(f"  {{ double r = {value}; {LANE_TYPE} t = {_tangent(op, x, y, 'r', dx, dy)}; "
                             f"w{out} = r; d{out} = t; }}")
            active[out] = live
        else:
            raise ValueError(f"{f.name()}: CasADi operation {op} at instruction {k} has no lane form")
    lines.append("}")
    return "\n".join(lines) + "\n"


def _c_double(value: float) -> str:
    text = repr(float(value))
    if text in ("inf", "-inf", "nan"):
        return {"inf": "INFINITY", "-inf": "(-INFINITY)", "nan": "NAN"}[text]
    return text if any(c in text for c in ".e") else text + "."


def prelude(m: int) -> str:
    """Types and helpers of the lane code (after CasADi's own definitions of casadi_real, casadi_int)."""
    return (f"/* vector forward mode, {m} lanes (symbolic/lane_tangent.py) */\n"
            f"#include <math.h>\n#include <string.h>\n"
            f"typedef double {LANE_TYPE} __attribute__((vector_size({8 * m})));\n"
            f"static const {LANE_TYPE} {LANE_TYPE}_zero = {{0}};\n"
            f"static inline double tm_sign(double x) {{ return x < 0 ? -1. : x > 0 ? 1. : x; }}\n")


def _sparsity_literal(rows: int, cols: int) -> str:
    """CasADi's compressed-column sparsity of a dense rows x cols matrix: [rows, cols, colind, row]."""
    colind = ", ".join(str(rows * j) for j in range(cols + 1))
    row = ", ".join(str(i) for _ in range(cols) for i in range(rows))
    return f"{{{rows}, {cols}, {colind}{', ' + row if row else ''}}}"


def _interface_c(name: str, f: ca.Function, sparsity: str) -> str:
    """The entry points besides the evaluation that casadi.external reads, for f's (dense) signature;
    ``sparsity``: the prefix of the shared sparsity arrays (inputs, then outputs)."""
    n_in, n_out = f.n_in(), f.n_out()
    names_in = ", ".join(f'"{f.name_in(i)}"' for i in range(n_in))
    names_out = ", ".join(f'"{f.name_out(j)}"' for j in range(n_out))
    cases_in = " ".join(f"case {i}: return {sparsity}{i};" for i in range(n_in))
    cases_out = " ".join(f"case {j}: return {sparsity}{n_in + j};" for j in range(n_out))
    return "\n".join([
        f"CASADI_SYMBOL_EXPORT casadi_int {name}_n_in(void) {{ return {n_in}; }}",
        f"CASADI_SYMBOL_EXPORT casadi_int {name}_n_out(void) {{ return {n_out}; }}",
        f"CASADI_SYMBOL_EXPORT const char* {name}_name_in(casadi_int i) {{",
        f"  static const char* names[] = {{{names_in}}}; return i >= 0 && i < {n_in} ? names[i] : 0; }}",
        f"CASADI_SYMBOL_EXPORT const char* {name}_name_out(casadi_int i) {{",
        f"  static const char* names[] = {{{names_out}}}; return i >= 0 && i < {n_out} ? names[i] : 0; }}",
        f"CASADI_SYMBOL_EXPORT const casadi_int* {name}_sparsity_in(casadi_int i) {{",
        f"  switch (i) {{ {cases_in} default: return 0; }} }}",
        f"CASADI_SYMBOL_EXPORT const casadi_int* {name}_sparsity_out(casadi_int i) {{",
        f"  switch (i) {{ {cases_out} default: return 0; }} }}",
        f"CASADI_SYMBOL_EXPORT int {name}_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, "
        f"casadi_int* sz_w) {{",
        f"  if (sz_arg) *sz_arg = {n_in}; if (sz_res) *sz_res = {n_out}; if (sz_iw) *sz_iw = 0; "
        f"if (sz_w) *sz_w = 0; return 0; }}",
    ]) + "\n"


_CHUNK = """
/* the tangent Zhai loop: S samples of `decimation` dual steps each (symbolic/sensitivity.py) */
static int tm_tangent_chunk(const casadi_real** arg, casadi_real** res, int decimation) {{
  enum {{ N = {n}, NC = {n_carry}, NB = {n_base}, NY = {n_y}, M = {m}, S = {samples} }};
  double c[NC], c_next[NC], t, dt, y_row[NY];
  {lane} T[3 * N], T_next[3 * N], DP[NB], dy_row[NY];
  const double* p = arg[3];
  int i, j, s, k;
  for (i = 0; i < NC; ++i) c[i] = arg[0] ? arg[0][i] : 0.;
  for (i = 0; i < 3 * N; ++i) for (j = 0; j < M; ++j) T[i][j] = arg[1] ? arg[1][i + 3 * N * j] : 0.;
  dt = arg[2] ? arg[2][0] : 0.;
  for (i = 0; i < NB; ++i) for (j = 0; j < M; ++j) DP[i][j] = arg[4] ? arg[4][i + NB * j] : 0.;
  for (s = 0; s < S; ++s) {{
    for (k = 0; k < decimation; ++k) {{
      const double* x[3] = {{c, &dt, p}};
      const {lane}* dx[3] = {{T, 0, DP}};
      double* y[1] = {{c_next}};
      {lane}* dy[1] = {{T_next}};
      tm_step_dual(x, dx, y, dy);
      memcpy(c, c_next, sizeof c);
      memcpy(T, T_next, sizeof T);
    }}
    t = c[3 * N] * dt;
    {{
      const double* x[] = {{{outputs_x}}};
      const {lane}* dx[] = {{{outputs_dx}}};
      double* y[] = {{{outputs_y}}};
      {lane}* dy[] = {{{outputs_dy}}};
      tm_outputs_dual(x, dx, y, dy);
    }}
    if (res[2]) {{
      double* row = res[2] + (casadi_int)s * {rows};
      row[0] = t;
      for (i = 0; i < 2 * N; ++i) row[1 + i] = c[i];
      for (i = 0; i < NY; ++i) row[1 + 2 * N + i] = y_row[i];
    }}
    if (res[3]) for (j = 0; j < M; ++j) {{
      double* col = res[3] + ((casadi_int)s * M + j) * {tangent_rows};
      for (i = 0; i < 2 * N; ++i) col[i] = T[i][j];
      for (i = 0; i < NY; ++i) col[2 * N + i] = dy_row[i][j];
    }}
  }}
  if (res[0]) for (i = 0; i < NC; ++i) res[0][i] = c[i];
  if (res[1]) for (i = 0; i < 3 * N; ++i) for (j = 0; j < M; ++j) res[1][i + 3 * N * j] = T[i][j];
  return 0;
}}
"""


def tangent_chunks_c(step: ca.Function, outputs: ca.Function, chunks: list[ca.Function], n: int, n_base: int,
                     m: int, samples: int) -> str:
    """C of every ``tangent_chunk_zhai_<d>`` in ``chunks`` (the CasADi versions: their signatures), in
    CasADi's external convention, over the dual of the Zhai step and of the sample outputs.

    ``step`` (carry, dt, parameters) -> carry_next and ``outputs`` (q, q_dot, t, parameters[, z]) -> (y, ...)
    are SX functions. Seeds: the carry's [q; q_dot; a_prev] by the tangent, the first n_base
    parameters by dparameters; the solver memory z and the excitation table have none (as in
    :func:`symbolic.sensitivity.tangent_function`). Samples as in :func:`symbolic.sensitivity.tangent_chunk`:
    rows [t; q; q_dot; y] at the end of each sample's steps and their tangents [dq; dq_dot; dy],
    m columns per sample (sample-major).
    """
    n_carry, n_y = step.size1_in(0), outputs.size1_out(0)
    warm = outputs.n_in() > 4
    extra = outputs.n_out() - 1
    out = [prelude(m),
           dual_function_c(step, "tm_step_dual", [3 * n, 0, n_base], [3 * n]),
           dual_function_c(outputs, "tm_outputs_dual", [n, n, 0, n_base] + [0] * (outputs.n_in() - 4),
                           [n_y] + [0] * extra, [True] + [False] * extra),
           _CHUNK.format(n=n, n_carry=n_carry, n_base=n_base, n_y=n_y, m=m, samples=samples, lane=LANE_TYPE,
                         rows=1 + 2 * n + n_y, tangent_rows=2 * n + n_y,
                         outputs_x="c, c + N, &t, p" + (", c + 3 * N + 1" if warm else ""),
                         outputs_dx="T, T + N, 0, DP" + (", 0" if warm else ""),
                         outputs_y=", ".join(["y_row"] + ["0"] * extra),
                         outputs_dy=", ".join(["dy_row"] + ["0"] * extra))]
    reference = chunks[0]
    signature = [reference.sparsity_in(i) for i in range(reference.n_in())] + \
        [reference.sparsity_out(j) for j in range(reference.n_out())]
    for k, sp in enumerate(signature):
        out.append(f"static const casadi_int tm_chunk_sp{k}[] = {_sparsity_literal(sp.size1(), sp.size2())};\n")
    for chunk in chunks:
        for k, sp in enumerate([chunk.sparsity_in(i) for i in range(chunk.n_in())]
                               + [chunk.sparsity_out(j) for j in range(chunk.n_out())]):
            if sp != signature[k]:
                raise ValueError(f"{chunk.name()}: signature differs from {reference.name()}'s")
        name, decimation = chunk.name(), int(chunk.name().rsplit("_", 1)[1])
        out.append(f"\nCASADI_SYMBOL_EXPORT int {name}(const casadi_real** arg, casadi_real** res, casadi_int* iw, "
                   f"casadi_real* w, int mem) {{\n  (void)iw; (void)w; (void)mem;\n"
                   f"  return tm_tangent_chunk(arg, res, {decimation});\n}}\n")
        out.append(_interface_c(name, chunk, "tm_chunk_sp"))
    return "".join(out)
