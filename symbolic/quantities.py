"""Declarations of named physical quantities: parameters, coordinates, outputs.

Every physical number of the model is a :class:`Parameter`: a sympy symbol with
an SI unit, a description and an allowed range. The ranges and the
:class:`Relation` constraints travel into the manifest, where the runtime uses
them to validate parameter sets without importing sympy.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import sympy as sp


@dataclass(frozen=True)
class Parameter:
    name: str
    unit: str
    description: str
    lower: float = -math.inf
    upper: float = math.inf
    lower_open: bool = False
    upper_open: bool = False

    @property
    def symbol(self) -> sp.Symbol:
        return sp.Symbol(self.name, real=True)

    def manifest_entry(self) -> dict:
        return {
            "name": self.name,
            "unit": self.unit,
            "description": self.description,
            "lower": None if math.isinf(self.lower) else self.lower,
            "upper": None if math.isinf(self.upper) else self.upper,
            "lower_open": self.lower_open,
            "upper_open": self.upper_open,
        }


def positive(name: str, unit: str, description: str, upper: float = math.inf) -> Parameter:
    """A strictly positive parameter (masses, stiffnesses, lengths)."""
    return Parameter(name, unit, description, lower=0.0, lower_open=True, upper=upper)


def nonnegative(name: str, unit: str, description: str, upper: float = math.inf) -> Parameter:
    """A parameter that may be zero (damping, eccentricity, torque, speed)."""
    return Parameter(name, unit, description, lower=0.0, upper=upper)


def bounded(name: str, unit: str, description: str, lower: float, upper: float,
            lower_open: bool = False, upper_open: bool = False) -> Parameter:
    return Parameter(name, unit, description, lower, upper, lower_open, upper_open)


@dataclass(frozen=True)
class Relation:
    """A constraint between parameters: ``left  op  factor * right``."""

    left: str
    op: str  # one of "<", "<=", ">", ">="
    right: str
    reason: str
    factor: float = 1.0

    def manifest_entry(self) -> dict:
        return {"left": self.left, "op": self.op, "right": self.right,
                "factor": self.factor, "reason": self.reason}


@dataclass(frozen=True)
class Coordinate:
    """A generalized coordinate ``q`` with its velocity ``q_dot``.

    ``cyclic``: an angle that drifts in steady running (a wheelset's or rotor's rotation
    deviation under creep); its size says nothing about divergence.
    """

    name: str
    unit: str
    description: str
    cyclic: bool = False

    def as_cyclic(self) -> "Coordinate":
        return Coordinate(self.name, self.unit, self.description, cyclic=True)

    @property
    def symbol(self) -> sp.Symbol:
        return sp.Symbol(self.name, real=True)

    @property
    def rate_name(self) -> str:
        return f"{self.name}_dot"

    @property
    def rate_unit(self) -> str:
        return f"{self.unit}/s"

    @property
    def rate_symbol(self) -> sp.Symbol:
        return sp.Symbol(self.rate_name, real=True)


@dataclass(frozen=True)
class Port:
    """A named input or output of a law kernel, with unit and length."""

    name: str
    unit: str
    description: str
    size: int = 1
    dims: tuple[str, ...] = field(default=())

    def manifest_entry(self) -> dict:
        return {"name": self.name, "unit": self.unit, "description": self.description,
                "size": self.size, "dims": list(self.dims)}


TIME = sp.Symbol("time", real=True)
# The step of the fixed-step integrator that evaluates the equations [s], or 0 for the equations
# themselves: laws with coefficients that jump in time average them over the step's weight
# (symbolic.gear_mesh.averaged_square_wave_mesh_stiffness); the last entry of the parameter vector.
TIME_STEP = sp.Symbol("time_step", real=True)
