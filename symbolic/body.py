"""Rigid bodies with small displacements and small rotations.

A body's generalized coordinates are a subset of ``x, y, z, roll, pitch, yaw``
(translations of its centre of mass and rotations about x, y, z). Point
kinematics follow ``symbolic.conventions``: ``du = theta x r``. The motors and
the vertical-plane vehicle use x, z and the rotations; the spatial vehicle adds y.
"""
from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from .quantities import Coordinate, positive

DOFS = ("x", "z", "roll", "pitch", "yaw")  # the motors' bodies
SPATIAL_DOFS = ("x", "y", "z", "roll", "pitch", "yaw")
_UNITS = {"x": "m", "y": "m", "z": "m", "roll": "rad", "pitch": "rad", "yaw": "rad"}
_WORDS = {"x": "longitudinal displacement", "y": "lateral displacement", "z": "vertical displacement",
          "roll": "rotation about the longitudinal x axis",
          "pitch": "rotation about the lateral y axis",
          "yaw": "rotation about the vertical z axis"}

GRAVITY = positive("gravitational_acceleration", "m/s^2", "Gravitational acceleration (acts along -z)")


@dataclass(frozen=True)
class RigidBody:
    """A rigid body: its name, which DOFs it has, and its inertia parameters.

    ``inertia`` maps each DOF to the parameter of its mass (x, z) or moment of
    inertia about the centre of mass (roll, pitch, yaw).
    """

    name: str
    dofs: tuple[str, ...]
    inertia: dict

    def __post_init__(self):
        unknown = set(self.dofs) - set(SPATIAL_DOFS)
        if unknown:
            raise ValueError(f"{self.name}: unknown DOFs {sorted(unknown)}; allowed {SPATIAL_DOFS}")

    def coordinates(self, labels: dict | None = None) -> list[Coordinate]:
        labels = labels or {}
        return [Coordinate(f"{self.name}_{dof}", _UNITS[dof],
                           labels.get(dof, f"{self.name} {_WORDS[dof]}")) for dof in self.dofs]

    def q(self, dof: str):
        """The coordinate symbol of a DOF, or 0 if the body does not have it."""
        return sp.Symbol(f"{self.name}_{dof}", real=True) if dof in self.dofs else sp.Integer(0)

    def q_dot(self, dof: str):
        return sp.Symbol(f"{self.name}_{dof}_dot", real=True) if dof in self.dofs else sp.Integer(0)

    def point_displacement(self, offset, rates: bool = False):
        """(u_x, u_z) of the point at ``offset = (r_x, r_y, r_z)`` from the centre of mass.

        Small-angle rigid-body kinematics: u = u_cm + theta x r.
        """
        c = self.q_dot if rates else self.q
        r_x, r_y, r_z = offset
        u_x = c("x") + c("pitch") * r_z - c("yaw") * r_y
        u_z = c("z") + c("roll") * r_y - c("pitch") * r_x
        return u_x, u_z

    def lateral_displacement(self, offset, rates: bool = False):
        """u_y of the point at ``offset``: u_y = y + yaw r_x - roll r_z (the y row of theta x r)."""
        c = self.q_dot if rates else self.q
        r_x, _, r_z = offset
        return c("y") + c("yaw") * r_x - c("roll") * r_z

    def mass_diagonal(self) -> list[sp.Expr]:
        return [self.inertia[dof].symbol for dof in self.dofs]

    def gravity_potential(self):
        """V = m g z of the centre of mass."""
        return self.inertia["z"].symbol * GRAVITY.symbol * self.q("z")

    def gravity_force(self) -> dict:
        """Generalized gravity force: -m g on the z coordinate."""
        return {f"{self.name}_z": -self.inertia["z"].symbol * GRAVITY.symbol}
