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
    interactions, readings = [], {}
    for side in wheel_rail_spatial.SIDES:
        inter, read = wheel_rail_spatial.wheel_contact(
            f"wheel_rail_{side}", law, axle, side, table, lateral_displacement=axle.q("y"), roll=axle.q("roll"),
            nominal_radius=vehicle.WHEEL_RADIUS.symbol, running_speed=vehicle.RUNNING_SPEED.symbol)
        interactions.append(inter)
        readings[side] = read
    outputs = _outputs(interactions, readings) + [wheel_rail_spatial.table_range_output(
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


def wheel_quantities(contact, read: dict, side: str) -> dict:
    """Per-wheel output expressions (contact an Interaction of the spatial contact law)."""
    sign = wheel_rail_spatial.SIDES[side]
    load, lateral = contact.output_symbol("force_z"), contact.output_symbol("force_y")
    return {"wheel_load": load, "wheel_lateral_force": lateral,
            "derailment_quotient": -sign * lateral / (load + wheel_rail.TINY_LOAD),
            "normal_force": contact.output_symbol("normal_force"),
            "creepage_longitudinal": contact.output_symbol("creepage_longitudinal"),
            "creepage_lateral": contact.output_symbol("creepage_lateral"),
            "creepage_spin": contact.output_symbol("creepage_spin"),
            "contact_angle": read["contact_angle"], "contact_lateral_position": read["contact_lateral"],
            "rolling_radius": vehicle.WHEEL_RADIUS.symbol + read["rolling_radius_increase"]}


OUTPUT_TEXT = {
    "wheel_load": ("N", "Vertical wheel-rail force P on the wheel"),
    "wheel_lateral_force": ("N", "Lateral wheel-rail force on the wheel, + to the left"),
    "derailment_quotient": ("1", "Q/P: the lateral force the wheel puts on the rail, outwards, over P"),
    "wheel_unloading_ratio": ("1", "Delta P / P_mean: the wheel's load below the mean of its axle's two"),
    "normal_force": ("N", "Normal force along the contact normal"),
    "creepage_longitudinal": ("1", "Longitudinal creepage xi_x"),
    "creepage_lateral": ("1", "Lateral creepage xi_y in the contact plane"),
    "creepage_spin": ("1/m", "Spin creepage phi"),
    "contact_angle": ("rad", "Contact angle gamma, + towards the flange"),
    "contact_lateral_position": ("m", "Lateral position of the contact point from the track centre line"),
    "rolling_radius": ("m", "Rolling radius at the contact"),
}


def _outputs(interactions, readings) -> list[Output]:
    per_side = {side: wheel_quantities(inter, readings[side], side)
                for side, inter in zip(wheel_rail_spatial.SIDES, interactions)}
    mean = (per_side["left"]["wheel_load"] + per_side["right"]["wheel_load"]) / 2
    outs = []
    for side, values in per_side.items():
        values["wheel_unloading_ratio"] = (mean - values["wheel_load"]) / (mean + wheel_rail.TINY_LOAD)
        for key, (unit, text) in OUTPUT_TEXT.items():
            outs.append(Output(f"{key}_{side}", unit, f"{text}, {side} wheel", values[key]))
    outs.append(Output("axle_lateral_force", "N", "Lateral force of the rails on the wheelset, + to the left",
                       per_side["left"]["wheel_lateral_force"] + per_side["right"]["wheel_lateral_force"]))
    return outs
