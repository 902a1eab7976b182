"""The rotor: a rigid body on the shaft axis, spinning at a prescribed speed.

Four DOFs in the bearings' radial plane: translations x, z of its centre of
mass and the tilts roll (about x) and yaw (about z). The spin about +y is
prescribed, so the tilts couple through the gyroscopic moments
(Genta, *Dynamics of Rotating Systems*, 2005, Ch. 4)::

    I_d roll'' = M_x + J_p Omega yaw'
    I_d yaw''  = M_z - J_p Omega roll'

(from dH/dt = M with H = J_p Omega e_spin + I_d (roll', 0, yaw') and the
tilted spin axis e_spin = (-yaw, 1, roll)).
"""
from __future__ import annotations

from .body import RigidBody
from .quantities import Relation, bounded, nonnegative, positive

MASS = positive("rotor_mass", "kg", "Rotor mass (core, shaft and pinion)")
POLAR_INERTIA = positive("rotor_polar_inertia", "kg*m^2", "Rotor polar moment of inertia J_p about the spin axis")
TRANSVERSE_INERTIA = positive("rotor_transverse_inertia", "kg*m^2",
                              "Rotor transverse moment of inertia I_d about a diameter through the centre of mass")
SPEED = nonnegative("rotor_speed", "rad/s", "Prescribed rotor spin speed Omega about +y", upper=2000.0)
BEARING_SPAN = positive("bearing_span", "m", "Axial distance L1 from the NDB to the DB", upper=5.0)
CORE_POSITION = positive("rotor_core_position", "m",
                         "Axial position a of the rotor core (centre of mass) from the NDB", upper=5.0)
PINION_OVERHANG = positive("pinion_overhang", "m", "Axial distance c from the DB to the pinion mid-plane",
                           upper=2.0)
INITIAL_ECCENTRICITY = nonnegative("rotor_initial_eccentricity", "m",
                                   "Initial (mass) eccentricity e_rot of the rotor", upper=0.05)
UNBALANCE_PHASE = bounded("rotor_unbalance_phase", "rad", "Rotor angle psi_rot of the unbalance at t = 0",
                          -7.0, 7.0)

PARAMETERS = (MASS, POLAR_INERTIA, TRANSVERSE_INERTIA, SPEED, BEARING_SPAN, CORE_POSITION, PINION_OVERHANG,
              INITIAL_ECCENTRICITY, UNBALANCE_PHASE)
RELATIONS = (Relation(CORE_POSITION.name, "<", BEARING_SPAN.name, "the rotor core lies between the bearings"),)

ROTOR = RigidBody("rotor", ("x", "z", "roll", "yaw"),
                  {"x": MASS, "z": MASS, "roll": TRANSVERSE_INERTIA, "yaw": TRANSVERSE_INERTIA})


def rotor_angle(time):
    """psi_rot = Omega t + psi_0, measured from +z towards +x (paper Eq. 14)."""
    return SPEED.symbol * time + UNBALANCE_PHASE.symbol


def shaft_point(axial_position):
    """Offset from the rotor's centre of mass of the shaft-axis point at an axial position."""
    return (0, axial_position - CORE_POSITION.symbol, 0)


def gyroscopic_moments(body: RigidBody = ROTOR, speed=SPEED.symbol) -> dict:
    """Generalized gyroscopic moments of a rigid rotor spinning at ``speed`` (Genta 2005, Ch. 4)."""
    j_omega = POLAR_INERTIA.symbol * speed
    return {f"{body.name}_roll": j_omega * body.q_dot("yaw"),
            f"{body.name}_yaw": -j_omega * body.q_dot("roll")}
