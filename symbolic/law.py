"""A law: a small, named, pure function from physical inputs to outputs.

Each law becomes its own CasADi function (an expanded SX kernel) in the
generated code, reachable by name from the runtime (``Model.function(name)``),
and is called from the assembled system graph, so the structure of the model
survives into the C code.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Mapping, Sequence

import casadi as ca
import sympy as sp

from .quantities import Parameter, Port
from .to_casadi import Translator

Values = Mapping[str, object]


def parameter_port(parameter: Parameter, name: str | None = None) -> Port:
    """The input port that carries a parameter into a law (generic name allowed)."""
    return Port(name or parameter.name, parameter.unit, parameter.description)


def port_symbols(port: Port):
    """Sympy symbol(s) standing for a port: a scalar or a list for vectors."""
    if port.size == 1:
        return sp.Symbol(port.name, real=True)
    return [sp.Symbol(f"{port.name}_{i}", real=True) for i in range(port.size)]


@dataclass(frozen=True)
class Law:
    name: str
    doc: str
    inputs: tuple[Port, ...]
    outputs: tuple[Port, ...]
    build: Callable[[dict], dict]

    def input_symbols(self) -> dict:
        return {port.name: port_symbols(port) for port in self.inputs}

    def expressions(self, values: Values | None = None) -> dict:
        """Output expressions, in terms of the input symbols or of given values."""
        symbols = self.input_symbols() if values is None else dict(values)
        missing = [p.name for p in self.inputs if p.name not in symbols]
        if missing:
            raise KeyError(f"law {self.name!r}: missing inputs {missing}")
        out = self.build(symbols)
        names = [p.name for p in self.outputs]
        if sorted(out) != sorted(names):
            raise ValueError(f"law {self.name!r} built outputs {sorted(out)}, declared {sorted(names)}")
        for port in self.outputs:
            size = 1 if not isinstance(out[port.name], (list, tuple)) else len(out[port.name])
            if size != port.size:
                raise ValueError(f"law {self.name!r}: output {port.name} has size {size}, declared {port.size}")
        return out

    def to_casadi(self) -> ca.Function:
        """The law as an expanded SX CasADi function with named inputs/outputs."""
        sx_inputs = [ca.SX.sym(port.name, port.size) for port in self.inputs]
        bindings = {}
        for port, sx in zip(self.inputs, sx_inputs):
            syms = port_symbols(port)
            if port.size == 1:
                bindings[syms] = sx
            else:
                for i, s in enumerate(syms):
                    bindings[s] = sx[i]
        tr = Translator(bindings)
        exprs = self.expressions()
        sx_outputs = []
        for port in self.outputs:
            e = exprs[port.name]
            sx_outputs.append(ca.vertcat(*[tr(x) for x in e]) if port.size > 1 else ca.SX(tr(e)))
        # sympy shares a node only where the build reused it; equal pieces built twice (e.g. a
        # distance in a force and in its direction) are merged here, so each is evaluated once.
        sx_outputs = ca.cse(sx_outputs)
        return ca.Function(self.name, sx_inputs, sx_outputs,
                           [p.name for p in self.inputs], [p.name for p in self.outputs])

    def manifest_entry(self) -> dict:
        return {"doc": self.doc,
                "inputs": [p.manifest_entry() for p in self.inputs],
                "outputs": [p.manifest_entry() for p in self.outputs]}


def ports(parameters: Sequence[Parameter], generic_names: Mapping[str, str] | None = None) -> tuple[Port, ...]:
    generic_names = generic_names or {}
    return tuple(parameter_port(p, generic_names.get(p.name)) for p in parameters)


def with_stiffness(law: Law, wrt: tuple[str, str], forces: tuple[str, str] = ("force_x", "force_z")) -> Law:
    """The law with its force Jacobian as extra outputs ``d_force_<i>_d_<j>`` (sympy derivatives).

    Used where a quasi-static balance is solved by Newton steps inside the model (elastic shaft).
    """
    wrt_unit = next(p.unit for p in law.inputs if p.name == wrt[0])
    extra = tuple(Port(f"d_{f}_d_{w}", f"N/{wrt_unit}", f"Derivative of {f} with respect to {w}")
                  for f in forces for w in wrt)

    def build(v):
        out = law.build(v)
        for f in forces:
            for w in wrt:
                out[f"d_{f}_d_{w}"] = sp.diff(out[f], v[w])
        return out

    return Law(law.name, law.doc + "; with its force Jacobian", law.inputs, law.outputs + extra, build)
