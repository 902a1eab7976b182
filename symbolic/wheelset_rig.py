"""A wheelset on straight, rigid, level track, its axle boxes sprung to a frame that runs at the speed V.

The test bed of the spatial wheel-rail contact (``wheel_rail_spatial.py``; docs/model/wheel-rail.md#wheelset-rig):
the wheelset moves laterally, vertically, in roll, spin and yaw (its longitudinal position is held by the frame,
which runs at V); each axle box, at y = +-d_p, is tied to the frame by a longitudinal, a lateral and a vertical
spring-damper, the vertical one preloaded with the static axle-box load F_b. With the longitudinal and lateral
stiffnesses zero the wheelset is free (Klingel's kinematic oscillation); with the primary suspension's it is the
wheelset of a bogie whose frame does not move.

Static balance: 2 F_b + m_w g = N_left cos(gamma_left) + N_right cos(gamma_right) (+ the creep forces' vertical
parts), the wheel loads summing to the axle load.
"""
from __future__ import annotations

import sympy as sp

from . import vehicle, wheel_rail, wheel_rail_spatial
from .body import GRAVITY, RigidBody
from .linear_elements import LinearElements
from .quantities import positive
from .system import MechanicalSystem, Output
from .wheel_outputs import OUTPUT_TEXT, axle_quantities

AXLE_BOX_LOAD = positive("axle_box_load", "N", "Static vertical load of the frame on each axle box")

WHEELSET = RigidBody("wheelset", ("y", "z", "roll", "pitch", "yaw"),
                     {"y": vehicle.WHEELSET_MASS, "z": vehicle.WHEELSET_MASS, "roll": vehicle.WHEELSET_ROLL_INERTIA,
                      "pitch": vehicle.WHEELSET_POLAR_INERTIA, "yaw": vehicle.WHEELSET_YAW_INERTIA})


def add_axle_box_springs(elements: LinearElements, axle: RigidBody) -> None:
    """Longitudinal, lateral and vertical spring-dampers from each axle box (0, +-d_p, 0) to the fixed frame."""
    for side, sign in vehicle.SIDES.items():
        box = (0, sign * vehicle.PRIMARY_HALF_DISTANCE.symbol, 0)
        u_x, u_z = axle.point_displacement(box)
        elements.add(f"primary_longitudinal_{side}", -u_x, vehicle.PRIMARY_LONGITUDINAL_STIFFNESS.symbol,
                     vehicle.PRIMARY_LONGITUDINAL_DAMPING.symbol)
        elements.add(f"primary_lateral_{side}", -axle.lateral_displacement(box),
                     vehicle.PRIMARY_LATERAL_STIFFNESS.symbol, vehicle.PRIMARY_LATERAL_DAMPING.symbol)
        elements.add(f"primary_vertical_{side}", -u_z, vehicle.PRIMARY_VERTICAL_STIFFNESS.symbol,
                     vehicle.PRIMARY_VERTICAL_DAMPING.symbol, preload=-AXLE_BOX_LOAD.symbol)


def wheelset_rig() -> MechanicalSystem:
    axle = WHEELSET
    coordinates = axle.coordinates({"pitch": "wheelset rotation about its axle, relative to the nominal V t / R_w"})
    coordinates = [c.as_cyclic() if c.name == "wheelset_pitch" else c for c in coordinates]
    elements = LinearElements(coordinates)
    add_axle_box_springs(elements, axle)
    table = wheel_rail_spatial.contact_lookup_table()
    law = wheel_rail_spatial.spatial_contact_law()
    contacts = {side: wheel_rail_spatial.wheel_contact(
        f"wheel_rail_{side}", law, axle, side, table, lateral_displacement=axle.q("y"), roll=axle.q("roll"),
        nominal_radius=vehicle.WHEEL_RADIUS.symbol, running_speed=vehicle.RUNNING_SPEED.symbol)
        for side in wheel_rail_spatial.SIDES}
    interactions = [inter for contact in contacts.values() for inter in contact.interactions.values()]
    outputs = _outputs(contacts) + [wheel_rail_spatial.table_range_output(
        "wheelset_lateral_displacement", axle.q("y"), "Lateral displacement of the wheelset relative to the track")]
    parameters = [vehicle.WHEELSET_MASS, vehicle.WHEELSET_POLAR_INERTIA, vehicle.WHEELSET_ROLL_INERTIA,
                  vehicle.WHEELSET_YAW_INERTIA, vehicle.WHEEL_RADIUS, vehicle.RUNNING_SPEED,
                  vehicle.PRIMARY_HALF_DISTANCE, vehicle.PRIMARY_LONGITUDINAL_STIFFNESS,
                  vehicle.PRIMARY_LONGITUDINAL_DAMPING, vehicle.PRIMARY_LATERAL_STIFFNESS,
                  vehicle.PRIMARY_LATERAL_DAMPING, vehicle.PRIMARY_VERTICAL_STIFFNESS,
                  vehicle.PRIMARY_VERTICAL_DAMPING, AXLE_BOX_LOAD, wheel_rail.FRICTION,
                  *wheel_rail_spatial.PARAMETERS, GRAVITY]
    return MechanicalSystem(
        name="wheelset_rig", coordinates=coordinates, mass=axle.mass_diagonal(), direct_forces=axle.gravity_force(),
        direct_potential=axle.gravity_potential(), interactions=interactions, parameters=parameters,
        extra_outputs=outputs, expand_forces=False, steady_rates=[{"wheelset_pitch": sp.Integer(1)}],
        linear_elements=elements.elements, lookup_tables=[table],
        structure={"contact_table_samples": table.samples, "contact_table_spacing_m": table.spacing})


def _outputs(contacts) -> list[Output]:
    per_side, axle_force = axle_quantities(contacts)
    outs = [Output(f"{key}_{side}", unit, f"{text}, {side} wheel", values[key])
            for side, values in per_side.items() for key, (unit, text) in OUTPUT_TEXT.items()]
    outs.append(Output("axle_lateral_force", "N", "Lateral force of the rails on the wheelset, + to the left",
                       axle_force))
    return outs
