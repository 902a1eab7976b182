"""A two-axle bogie on straight, rigid, level track under a car body held at its design position.

The test bed of the spatial vehicle (``spatial_vehicle.py``; docs/model/vehicle.md#bogie-rig): the bogie frame
and its two wheelsets move in all six DOFs (the wheelsets' pitch is their spin deviation), on their primary
suspension, under the secondary suspension to a car body that runs at V without moving (its half of the car body
weight preloads the secondary springs). The wheels touch the rails through the spatial contact
(``wheel_rail_spatial.py``) read from the profiles' contact table. Its linear modes about steady running give the
bogie's hunting (kinematic) mode and its critical speed (runtime.linear_stability).

Static balance: the four wheel loads sum to M_c g / 2 + M_t g + 2 m_w g (less the secondary and primary springs'
departure from their preloads, zero at the design heights up to the Hertz settling).
"""
from __future__ import annotations

import sympy as sp

from . import spatial_vehicle, vehicle, wheel_rail, wheel_rail_spatial
from .body import GRAVITY
from .linear_elements import LinearElements
from .system import MechanicalSystem
from .wheel_outputs import per_wheel_outputs

BOGIE = 1
WHEELSETS = (1, 2)


def wheelset_contacts(axle, j: int, law, table) -> dict:
    """Both wheels of wheelset j on rigid rails: side -> WheelContact."""
    return {side: wheel_rail_spatial.wheel_contact(
        f"wheel_rail_{side}_{j}", law, axle, side, table, lateral_displacement=axle.q("y"), roll=axle.q("roll"),
        nominal_radius=vehicle.WHEEL_RADIUS.symbol, running_speed=vehicle.RUNNING_SPEED.symbol)
        for side in wheel_rail_spatial.SIDES}


def bogie_rig() -> MechanicalSystem:
    frame, body = spatial_vehicle.bogie(BOGIE), spatial_vehicle.held_carbody()
    axles = {j: spatial_vehicle.wheelset(j) for j in WHEELSETS}
    bodies = [frame, *axles.values()]
    coordinates = [c for b in bodies for c in b.coordinates(vehicle.coordinate_labels(b))]
    coordinates = [c.as_cyclic() if c.name.endswith("_pitch") and c.name.startswith("wheelset") else c
                   for c in coordinates]
    elements = LinearElements(coordinates)
    box_load = spatial_vehicle.primary_axle_box_load(sp.Rational(1, 2))
    geometry: list = []
    for j, axle in axles.items():
        spatial_vehicle.add_primary_suspension(elements, frame, axle, j, box_load, geometry)
    spatial_vehicle.add_secondary_suspension(elements, frame, body, BOGIE, geometry)
    geometric_potential = sp.Add(*geometry)

    table = wheel_rail_spatial.contact_lookup_table()
    law = wheel_rail_spatial.spatial_contact_law()
    interactions = [spatial_vehicle.lateral_bump_stop(spatial_vehicle.bump_stop_law(), frame, body, BOGIE)]
    contacts = {}
    for j, axle in axles.items():
        contacts[j] = wheelset_contacts(axle, j, law, table)
        interactions += [inter for contact in contacts[j].values() for inter in contact.interactions.values()]
    outputs = per_wheel_outputs(contacts) + [
        wheel_rail_spatial.table_range_output(f"wheelset_{j}_lateral_displacement", axle.q("y"),
                                              f"Lateral displacement of wheelset {j} relative to the track")
        for j, axle in axles.items()]

    direct: dict = {}
    for force in [b.gravity_force() for b in bodies] + [
            spatial_vehicle.wheelset_gyroscopic_forces(axle) for axle in axles.values()] + [
            spatial_vehicle.geometric_forces(geometric_potential, coordinates)]:
        for name, value in force.items():
            direct[name] = direct.get(name, 0) + value
    parameters = [vehicle.CARBODY_MASS, vehicle.BOGIE_MASS, vehicle.BOGIE_PITCH_INERTIA,
                  spatial_vehicle.BOGIE_ROLL_INERTIA, spatial_vehicle.BOGIE_YAW_INERTIA, vehicle.WHEELSET_MASS,
                  vehicle.WHEELSET_POLAR_INERTIA, vehicle.WHEELSET_ROLL_INERTIA, vehicle.WHEELSET_YAW_INERTIA,
                  vehicle.WHEEL_RADIUS, vehicle.RUNNING_SPEED, vehicle.AXLE_HALF_DISTANCE, vehicle.BOGIE_HEIGHT,
                  *spatial_vehicle.PRIMARY_PARAMETERS,
                  *spatial_vehicle.SECONDARY_PARAMETERS, wheel_rail.FRICTION, *wheel_rail_spatial.PARAMETERS,
                  GRAVITY]
    return MechanicalSystem(
        name="bogie_rig", coordinates=coordinates, mass=[m for b in bodies for m in b.mass_diagonal()],
        direct_forces=direct, direct_potential=sum(b.gravity_potential() for b in bodies) + geometric_potential,
        interactions=interactions, parameters=parameters, extra_outputs=outputs, expand_forces=False,
        steady_rates=[{f"wheelset_{j}_pitch": sp.Integer(1)} for j in WHEELSETS],
        linear_elements=elements.elements, lookup_tables=[table],
        structure={"contact_table_samples": table.samples, "contact_table_spacing_m": table.spacing,
                   "wheelsets": len(WHEELSETS)})
