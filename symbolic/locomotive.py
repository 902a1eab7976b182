"""The locomotive-track coupled system: a spatial B0-B0 unit with four traction motors on a ballasted track.

Zhai's vehicle-track coupled dynamics (paper Section 2, Fig. 2, its Ref. 26): the spatial vehicle of
``spatial_vehicle.py`` (car body, two bogie frames, four wheelsets in six DOFs each); on each axle an axle-hung
motor (``traction_motor.py`` in its RM or FM version, hung as in ``motor_suspension.py``) driving the axle gear
at its lateral place on the axle; the track of ``track.py``; the spatial wheel-rail contact
(``wheel_rail_spatial.py``) at both wheels of every wheelset, read from the contact table of the wheel and rail
profiles; the track irregularity under each wheel (vertical and lateral, per rail) read from a table (an
excitation appended to the parameter vector). Docs: docs/model/vehicle.md, docs/model/wheel-rail.md.

Running condition: straight track at the running speed V. Each motor drives its rotor with the torque T; the
train behind the unit resists with the drawbar force F_d = 4 T (z_g / z_p) / R_w, which balances the tractive
effort, so the unit runs at constant speed. The rotor speed follows from V: Omega = (V / R_w) z_g / z_p.

Motor i is the motor of ``traction_motor.py`` in its own frame, turned by 180 degrees about z against the
vehicle frame (x_m = -x, y_m = -y, z_m = z, so its rotations are roll_m = -roll, pitch_m = -pitch,
yaw_m = yaw), so that its rotor spins about +y_m while the wheels roll forwards about +y. Its pinion meshes
with the axle gear at the lateral position y_g of the axle (vehicle frame); a motor point at axial position
y_m (from the NDB) lies at y = y_g + (L1 + c) - y_m across the track. The housing moves along y_m with the
rotor (the rotor is located axially in the housing; its mass is lumped into the housing's lateral inertia)
and is held on the axle axially by the axle-hung bearings. Gear pair i has the side (-1)^i (``mesh_side``):
the motors lie between their bogie's axles, motors 1 and 3 behind their axles, 2 and 4 ahead.
"""
from __future__ import annotations

import sympy as sp

from . import (
    bearing_elasticity,
    gear_mesh,
    housing,
    mesh_stiffness,
    motor_suspension,
    rotor,
    spatial_vehicle,
    track,
    vehicle,
    wheel_rail,
    wheel_rail_spatial,
)
from .body import DOFS, GRAVITY, RigidBody
from .linear_elements import LinearElements
from .quantities import TIME, Relation, bounded, nonnegative, positive
from .system import Excitation, Interaction, Load, MechanicalSystem, Output
from .traction_motor import SHAFT_ITERATIONS, MotorPlacement, bearing_law, gear_base_radius, motor_laws, traction_motor
from .wheel_outputs import per_wheel_outputs, zone_sum

MOTORS = vehicle.WHEELSETS
TRACK_START = bounded("track_start_distance", "m",
                      "Position along the track (and the irregularity profile) of the car body centre at t = 0",
                      0.0, 1.0e5)
IRREGULARITY_SPACING = positive("irregularity_sample_spacing", "m",
                                "Spacing of the track-irregularity table handed to the model", upper=1.0)
GEAR_LATERAL_POSITION = bounded("gear_lateral_position", "m",
                                "Lateral position (+ left) of the gear mesh plane on the axle", -1.0, 1.0)
AXLE_BEARING_AXIAL_STIFFNESS = positive("axle_hung_bearing_axial_stiffness", "N/m",
                                        "Axial stiffness of one axle-hung bearing (the housing held on the axle)")
MOTOR_DRAG_TORQUE = nonnegative("motor_drag_torque", "N*m",
                                 "Friction and windage torque of one motor, against its rotor's spin")
MESH_STIFFNESS_HARMONICS = 10
IRREGULARITY_CHANNELS = ("vertical_left", "vertical_right", "lateral_left", "lateral_right")


def mesh_side(i: int) -> int:
    """(-1)^i: the side of gear pair i (paper Eq. 21's alternating sign), +1 where the motor lies ahead of its
    axle. The motors lie between their bogie's axles, their noses hung from the frame's middle (the usual
    B0 bogie layout): motors 1 and 3 behind their (leading) axles, 2 and 4 ahead of theirs, so that the
    reactions of the axle torques on the two hung rods of a bogie pitch its frame with the short lever
    between them rather than the long one outside the axles."""
    return -1 if i % 2 == 1 else 1


def rotor_speed():
    """Omega = (V / R_w) z_g / z_p."""
    return (vehicle.RUNNING_SPEED.symbol / vehicle.WHEEL_RADIUS.symbol
            * gear_mesh.GEAR_TEETH.symbol / gear_mesh.PINION_TEETH.symbol)


def tractive_effort():
    """F_d = 4 (T - T_d)(z_g / z_p) / R_w: what the four motors' net torque (less their drag) pushes at the rails,
    and the drawbar takes (negative when braking or coasting: the train pushes the unit)."""
    return (len(MOTORS) * (gear_mesh.MOTOR_TORQUE.symbol - MOTOR_DRAG_TORQUE.symbol) * gear_mesh.GEAR_TEETH.symbol
            / (gear_mesh.PINION_TEETH.symbol * vehicle.WHEEL_RADIUS.symbol))


def rotor_body(i: int) -> RigidBody:
    """Rotor i with its spin deviation as a DOF (``pitch``, about +y_m)."""
    return RigidBody(f"rotor_{i}", ("x", "z", "roll", "pitch", "yaw"),
                     {"x": rotor.MASS, "z": rotor.MASS, "roll": rotor.TRANSVERSE_INERTIA,
                      "pitch": rotor.POLAR_INERTIA, "yaw": rotor.TRANSVERSE_INERTIA})


def housing_body(i: int) -> RigidBody:
    """Housing i in the motor frame, with its axial (y_m) motion, which carries the rotor along."""
    return RigidBody(f"housing_{i}", ("x", "y", "z", "roll", "pitch", "yaw"),
                     {"x": housing.MASS, "y": housing.MASS, **{d: housing.HOUSING.inertia[d] for d in DOFS[1:]}})


def lateral_position(axial_position):
    """y (vehicle frame) of the motor-axis point at axial position y_m: y_g + (L1 + c) - y_m."""
    return GEAR_LATERAL_POSITION.symbol + rotor.BEARING_SPAN.symbol + rotor.PINION_OVERHANG.symbol - axial_position


def motor_placement(i: int) -> MotorPlacement:
    axle = spatial_vehicle.wheelset(i)
    side = mesh_side(i)
    gear = (0, GEAR_LATERAL_POSITION.symbol, 0)
    centre_x, centre_z = axle.point_displacement(gear)
    rate_x, rate_z = axle.point_displacement(gear, rates=True)
    return MotorPlacement(
        tag=f"_motor{i}", rotor_body=rotor_body(i), housing_body=housing_body(i), speed=rotor_speed(),
        # the vehicle frame's x is -x_m; the gear turns back (theta_g of Eq. 21) when the wheels roll forwards
        gear_centre=(-centre_x, centre_z), gear_centre_rate=(-rate_x, rate_z),
        gear_rotation=-axle.q("pitch"), gear_rotation_rate=-axle.q_dot("pitch"),
        mesh_side=side, housing_x_sign=side,
        gear_loads=(Load(axle, gear, -side, x_sign=-1),))


def _add_motor_suspension(elements: LinearElements, i: int, m: MotorPlacement, geometry: list) -> None:
    """Two axle-hung bearings (housing bore to the axle at the bearing's place: radially in x and z, axially in y)
    and the hung rod (housing nose to the bogie frame, at its place across the track)."""
    axle, frame, h = spatial_vehicle.wheelset(i), spatial_vehicle.bogie(vehicle.bogie_of(i)), m.housing_body
    a_x, a_z = motor_suspension.axle_from_motor_axis(m.mesh_side)
    for k, y_par in enumerate(motor_suspension.AXLE_BEARING_POSITIONS, start=1):
        o_x, o_y, o_z = m.axis_point(y_par.symbol)
        bore = (o_x + a_x, o_y, o_z + a_z)
        bore_x, bore_z = h.point_displacement(bore)
        on_axle = (0, lateral_position(y_par.symbol), 0)
        centre_x, centre_z = axle.point_displacement(on_axle)
        # the axle centre in the motor frame is (-u_x, u_z); across the track, y = -y_m
        for axis, elongation, stiffness in (
                ("x", bore_x + centre_x, motor_suspension.AXLE_BEARING_STIFFNESS.symbol),
                ("z", bore_z - centre_z, motor_suspension.AXLE_BEARING_STIFFNESS.symbol),
                ("y", -h.lateral_displacement(bore) - axle.lateral_displacement(on_axle),
                 AXLE_BEARING_AXIAL_STIFFNESS.symbol)):
            elements.add(f"axle_hung_bearing_{k}_{axis}_motor{i}", elongation, stiffness,
                         motor_suspension.AXLE_BEARING_DAMPING.symbol)
    n_x, n_z = motor_suspension.nose_from_motor_axis(m.mesh_side)
    o_x, o_y, o_z = m.axis_point(motor_suspension.HUNG_ROD_POSITION.symbol)
    nose = (o_x + n_x, o_y, o_z + n_z)
    # the nose seen from the bogie centre, in the vehicle frame (x = -x_m)
    seat = (vehicle.axle_position_in_bogie(i) - (n_x - a_x),
            lateral_position(motor_suspension.HUNG_ROD_POSITION.symbol),
            vehicle.WHEEL_RADIUS.symbol - vehicle.BOGIE_HEIGHT.symbol)
    elements.add(f"hung_rod_motor{i}", h.point_displacement(nose)[1] - frame.point_displacement(seat)[1],
                 motor_suspension.HUNG_ROD_STIFFNESS.symbol, motor_suspension.HUNG_ROD_DAMPING.symbol,
                 preload=-hung_rod_load())
    geometry.append(spatial_vehicle.preload_geometry(frame, seat, h, nose, -hung_rod_load()))


def hung_rod_load():
    """The hung rod's static share of one motor's weight (``motor_suspension.hung_rod_load``)."""
    return motor_suspension.hung_rod_load(housing.MASS.symbol, rotor.MASS.symbol, GRAVITY.symbol,
                                          housing.AXIS_OFFSET_X.symbol)


def wheel_position(j: int):
    """Track position of wheelset j's contacts: x_j(t) = x_0 + x_axle,j + V t."""
    return TRACK_START.symbol + vehicle.axle_position(j) + vehicle.RUNNING_SPEED.symbol * TIME


def _wheel_rail(j: int, rails: dict, laws: dict, table, lateral_rails: dict):
    """The spatial contact at both wheels of wheelset j on its rails; the irregularity readings they use.

    The rails' vertical irregularity under the wheelset (profile and cross-level, z_L and z_R) rolls the track
    plane by theta = (z_L - z_R) / (2 b) about its centre line at height z_m = (z_L + z_R) / 2. Each wheel reads
    the contact table in that plane, at the wheelset's lateral displacement relative to its own rail head
    y_s = y_w - y_irr,s - u_s (alignment, gauge and the rail's lateral deflection under the wheel) plus R_w theta
    (the wheelset's centre, R_w above the rolled plane), with its roll phi - theta and its height
    z - z_m - theta y_s over the plane; the rail's deflection w_s raises the rail top in it
    (docs/model/wheel-rail.md#track-plane). The contact force, turned by theta into the track frame, loads the
    rail's vertical modes and its lateral head under the wheel."""
    axle = spatial_vehicle.wheelset(j)
    x = wheel_position(j)
    shapes = Interaction(f"rail_modes_{j}", laws["modes"], {"track_position": x, "ring_length": laws["ring_length"]},
                         (), {})
    interactions, readings, symbols, contacts = [shapes], {}, {}, {}
    irregularity = {}
    for channel, name in enumerate(IRREGULARITY_CHANNELS):
        irregularity[name] = sp.Symbol(f"irregularity_{name}_{j}", real=True)
        readings[irregularity[name]] = (channel, x)
    rail_at = {side: rails[side].at(shapes.output_symbol("mode_values")) for side in track.RAILS}
    deflection = {side: rail_at[side].point_displacement()[1] for side in track.RAILS}
    rise = {side: irregularity[f"vertical_{side}"] for side in track.RAILS}
    track_roll = (rise["left"] - rise["right"]) / (2 * track.RAIL_HALF_GAUGE.symbol)
    track_height = (rise["left"] + rise["right"]) / 2
    for side in track.RAILS:
        rail, head = rail_at[side], lateral_rails[side]
        relative = axle.q("y") - irregularity[f"lateral_{side}"] - head.q("y")
        argument = relative + vehicle.WHEEL_RADIUS.symbol * track_roll
        contact = wheel_rail_spatial.wheel_contact(
            f"wheel_rail_{side}_{j}", laws["contact"], axle, side, table, lateral_displacement=argument,
            roll=axle.q("roll") - track_roll, height=axle.q("z") - track_height - track_roll * relative,
            track_roll=track_roll, rail_rise=deflection[side],
            rail_velocity=(0, head.q_dot("y"), rail.point_displacement(rates=True)[1]),
            nominal_radius=vehicle.WHEEL_RADIUS.symbol, running_speed=vehicle.RUNNING_SPEED.symbol,
            rail_loads=(Load(rail, None, -1), Load(head, (0, 0, 0), -1, force_y="force_y")))
        interactions += contact.interactions.values()
        contacts[side] = contact
        symbols[side] = {"rail": deflection[side], "vertical": irregularity[f"vertical_{side}"],
                         "lateral": irregularity[f"lateral_{side}"], "head": head.q("y"), "argument": argument,
                         "creep": zone_sum(contact, "creep_force_longitudinal"),
                         "compression": contact.interactions["tread"].output_symbol("compression")}
    return interactions, readings, symbols, contacts


def locomotive(flexible: bool = False, rollers_per_bearing: int = 14, sleepers: int = 60, mode_pairs: int = 36,
               irregularity_samples: int = 16384, shaft_iterations: int = SHAFT_ITERATIONS) -> MechanicalSystem:
    """The coupled system; structural choices: motor version, rollers, sleepers, rail mode pairs, table length."""
    ring = track.Track(sleepers, mode_pairs)
    rails = ring.rails
    placements = {i: motor_placement(i) for i in MOTORS}
    body = spatial_vehicle.carbody()
    frames = {b: spatial_vehicle.bogie(b) for b in vehicle.BOGIES}
    axles = {j: spatial_vehicle.wheelset(j) for j in vehicle.WHEELSETS}
    vehicle_bodies = [body, *frames.values(), *axles.values()]

    coordinates = [c for b in vehicle_bodies for c in b.coordinates(vehicle.coordinate_labels(b))]
    masses = [m for b in vehicle_bodies for m in b.mass_diagonal()]
    for i, m in placements.items():
        coordinates += m.rotor_body.coordinates({"pitch": f"rotor {i} spin deviation from the nominal (V / R_w) "
                                                          f"z_g / z_p t, about +y_m"})
        coordinates += m.housing_body.coordinates({"y": f"housing {i} (with its rotor) displacement along the "
                                                        f"motor axis y_m = -y"})
        housing_masses = m.housing_body.mass_diagonal()
        housing_masses[1] = housing.MASS.symbol + rotor.MASS.symbol  # the rotor rides axially with the housing
        masses += m.rotor_body.mass_diagonal() + housing_masses
    coordinates += ring.coordinates()
    masses += ring.masses()
    heads = {j: {side: track.lateral_rail(side, j) for side in track.RAILS} for j in vehicle.WHEELSETS}
    for j, pair in heads.items():
        for side, head in pair.items():
            coordinates += head.coordinates({"y": f"{side} rail head's lateral deflection under wheelset {j}"})
            masses += head.mass_diagonal()
    cyclic = {f"wheelset_{j}_pitch" for j in vehicle.WHEELSETS} | {f"rotor_{i}_pitch" for i in MOTORS}
    coordinates = [c.as_cyclic() if c.name in cyclic else c for c in coordinates]

    elements = LinearElements(coordinates)
    box_load = spatial_vehicle.primary_axle_box_load(sp.Rational(1, 2), motor_load=2 * hung_rod_load())
    geometry: list = []  # the geometric potential of the preloads that carry the weights
    for j, axle in axles.items():
        spatial_vehicle.add_primary_suspension(elements, frames[vehicle.bogie_of(j)], axle, j, box_load, geometry)
    stop_law = spatial_vehicle.bump_stop_law()
    interactions = []
    for b, frame in frames.items():
        spatial_vehicle.add_secondary_suspension(elements, frame, body, b, geometry)
        interactions.append(spatial_vehicle.lateral_bump_stop(stop_law, frame, body, b))
    ring.add_elements(elements)
    for pair in heads.values():
        for head in pair.values():
            track.add_lateral_rail(elements, head)
    for i, m in placements.items():
        _add_motor_suspension(elements, i, m, geometry)
    geometric_potential = sp.Add(*geometry)

    shared_laws = {**motor_laws(), "bearing": bearing_law(rollers_per_bearing, flexible)}  # one kernel each
    outputs, direct = [], dict(ring.modal_forces())
    motors = {}
    for i, m in placements.items():
        motor = traction_motor(m, rollers_per_bearing, flexible, shared_laws, shaft_iterations)
        motors[i] = motor
        interactions += motor.interactions
        outputs += motor.outputs
        # the motor's losses brake its rotor (it spins about +y_m); its housing takes them
        drag = {f"rotor_{i}_pitch": -MOTOR_DRAG_TORQUE.symbol, f"housing_{i}_pitch": MOTOR_DRAG_TORQUE.symbol}
        for forces in (motor.direct_forces, drag,
                       {f"wheelset_{i}_pitch": motor.mesh.output_symbol("mesh_force") * gear_base_radius()}):
            for name, value in forces.items():
                direct[name] = direct.get(name, 0) + value
    for force in [b.gravity_force() for b in vehicle_bodies] + [
            spatial_vehicle.wheelset_gyroscopic_forces(axle) for axle in axles.values()] + [
            spatial_vehicle.geometric_forces(geometric_potential, coordinates)]:
        for name, value in force.items():
            direct[name] = direct.get(name, 0) + value
    for name, value in vehicle.drawbar_forces(tractive_effort()).items():
        direct[name] = direct.get(name, 0) + value

    table = wheel_rail_spatial.contact_lookup_table()
    contact_laws = {"contact": wheel_rail_spatial.spatial_contact_law(), "modes": track.mode_shape_law(mode_pairs),
                    "ring_length": track.ring_length(sleepers)}
    readings, wheels, contacts = {}, {}, {}
    for j in vehicle.WHEELSETS:
        inter, read, symbols, contacts[j] = _wheel_rail(j, rails, contact_laws, table, heads[j])
        interactions += inter
        readings.update(read)
        wheels[j] = symbols
    outputs += per_wheel_outputs(contacts) + _vehicle_outputs(wheels, placements) + [
        Output(f"wheelset_{j}_lateral_displacement", "m",
               f"Lateral displacement of wheelset {j} relative to the nominal track centre line", axle.q("y"))
        for j, axle in axles.items()] + [
        wheel_rail_spatial.table_range_output(
            f"wheelset_{j}_lateral_displacement_{side}_rail", wheels[j][side]["argument"],
            f"Lateral displacement of wheelset {j} relative to its {side} rail head, y_w - y_irr - u (the contact "
            f"table's argument: the alignment, the gauge and the rail's deflection taken off)")
        for j in axles for side in track.RAILS]

    potential = ring.modal_potential() + geometric_potential + sum(b.gravity_potential() for b in vehicle_bodies) + sum(
        m.rotor_body.gravity_potential() + m.housing_body.gravity_potential() for m in placements.values())
    first = motors[MOTORS[0]]
    drop = {rotor.SPEED.name} | {p.name for p in (*housing.MOUNT_STIFFNESS.values(), *housing.MOUNT_DAMPING.values())}
    parameters = [p for p in first.parameters if p.name not in drop]
    parameters += list(vehicle.PARAMETERS)
    parameters += [*vehicle.SPATIAL_PARAMETERS, *spatial_vehicle.BODY_PARAMETERS,
                   *[p for p in spatial_vehicle.SECONDARY_PARAMETERS if p not in vehicle.PARAMETERS],
                   *motor_suspension.PARAMETERS, GEAR_LATERAL_POSITION, AXLE_BEARING_AXIAL_STIFFNESS, MOTOR_DRAG_TORQUE,
                   *track.PARAMETERS, *track.LATERAL_PARAMETERS, wheel_rail.FRICTION, *wheel_rail_spatial.PARAMETERS,
                   TRACK_START, IRREGULARITY_SPACING, GRAVITY]
    relations = [*first.relations,
                 Relation(vehicle.AXLE_HALF_DISTANCE.name, "<", vehicle.BOGIE_HALF_DISTANCE.name,
                          "the two bogies' wheelsets must not overlap"),
                 Relation(vehicle.BOGIE_HEIGHT.name, "<", vehicle.CARBODY_HEIGHT.name,
                          "the car body sits above the bogie frames")]
    excitation = Excitation("track_irregularity", "m",
                            "Irregularity of the left and right rails on a uniform grid from distance 0: vertical "
                            "(+ rail top raised) and lateral (+ to the left), per rail",
                            IRREGULARITY_CHANNELS, irregularity_samples, IRREGULARITY_SPACING, readings)
    steady = [{f"wheelset_{j}_pitch": sp.Integer(1),
               f"rotor_{j}_pitch": gear_mesh.GEAR_TEETH.symbol / gear_mesh.PINION_TEETH.symbol}
              for j in vehicle.WHEELSETS]
    extra_laws = [bearing_elasticity.roller_stiffness_law(), bearing_elasticity.film_thickness_law(),
                  mesh_stiffness.mesh_stiffness_law(MESH_STIFFNESS_HARMONICS)]
    return MechanicalSystem(
        name=f"locomotive_{'flexible' if flexible else 'rigid'}", coordinates=coordinates, mass=masses,
        direct_forces=direct, direct_potential=potential, interactions=interactions, parameters=parameters,
        relations=relations, extra_outputs=outputs, extra_laws=extra_laws, expand_forces=False,
        excitation=excitation, steady_rates=steady, linear_elements=elements.elements, lookup_tables=[table],
        structure={"motor": "flexible" if flexible else "rigid", "vehicle": "spatial",
                   "rollers_per_bearing": rollers_per_bearing,
                   "sleepers": sleepers, "rail_mode_pairs": mode_pairs, "rail_modes": 2 * mode_pairs + 1,
                   "pinned_pinned_mode_pair": ring.pinned_pinned_pair(), "motors": len(MOTORS),
                   "wheelsets": len(vehicle.WHEELSETS), "irregularity_samples": irregularity_samples,
                   "contact_table_samples": table.samples, "contact_table_spacing_m": table.spacing,
                   "bearings": ["ndb", "db"]})


def locomotive_rigid(**structure) -> MechanicalSystem:
    """The paper's RM in the locomotive."""
    return locomotive(flexible=False, **structure)


def locomotive_flexible(**structure) -> MechanicalSystem:
    """The paper's FM in the locomotive."""
    return locomotive(flexible=True, **structure)


def _vehicle_outputs(wheels: dict, placements: dict) -> list[Output]:
    outs = []
    js = list(vehicle.WHEELSETS)
    for side in track.RAILS:
        outs += [
            Output(f"creep_force_{side}", "N", f"Longitudinal creep force on the {side} wheels",
                   [wheels[j][side]["creep"] for j in js], ("wheelset",)),
            Output(f"rail_displacement_{side}", "m", f"Vertical displacement of the {side} rail under each wheel",
                   [wheels[j][side]["rail"] for j in js], ("wheelset",)),
            Output(f"irregularity_{side}", "m", f"Vertical irregularity of the {side} rail under each wheel",
                   [wheels[j][side]["vertical"] for j in js], ("wheelset",)),
            Output(f"lateral_irregularity_{side}", "m", f"Lateral irregularity of the {side} rail under each "
                   f"wheel, + to the left", [wheels[j][side]["lateral"] for j in js], ("wheelset",)),
            Output(f"rail_lateral_displacement_{side}", "m", f"Lateral deflection of the {side} rail head under "
                   f"each wheel, + to the left", [wheels[j][side]["head"] for j in js], ("wheelset",)),
            Output(f"wheel_rail_compression_{side}", "m", f"Normal approach of the {side} wheels' tread contacts",
                   [wheels[j][side]["compression"] for j in js], ("wheelset",)),
        ]
    outs.append(Output("irregularity_vertical_profile", "m", "Vertical profile under each wheelset, the mean of "
                       "the two rails' vertical irregularities",
                       [(wheels[j]["left"]["vertical"] + wheels[j]["right"]["vertical"]) / 2 for j in js],
                       ("wheelset",)))
    ddot = lambda name: sp.Symbol(f"{name}_ddot", real=True)  # noqa: E731 (bound to q_ddot by build_functions)
    outs += [
        Output("rotor_vertical_acceleration", "m/s^2", "Vertical acceleration of each rotor's centre of mass",
               [ddot(f"rotor_{i}_z") for i in placements], ("motor",)),
        Output("motor_vertical_acceleration", "m/s^2", "Vertical acceleration of each motor housing's centre of mass",
               [ddot(f"housing_{i}_z") for i in placements], ("motor",)),
        Output("wheelset_vertical_acceleration", "m/s^2", "Vertical acceleration of each wheelset",
               [ddot(f"wheelset_{j}_z") for j in js], ("wheelset",)),
        Output("wheelset_lateral_acceleration", "m/s^2", "Lateral acceleration of each wheelset",
               [ddot(f"wheelset_{j}_y") for j in js], ("wheelset",)),
        Output("bogie_vertical_acceleration", "m/s^2", "Vertical acceleration of each bogie frame's centre of mass",
               [ddot(f"bogie_{b}_z") for b in vehicle.BOGIES], ("bogie",)),
        Output("bogie_lateral_acceleration", "m/s^2", "Lateral acceleration of each bogie frame's centre of mass",
               [ddot(f"bogie_{b}_y") for b in vehicle.BOGIES], ("bogie",)),
        Output("carbody_vertical_acceleration", "m/s^2", "Vertical acceleration of the car body's centre of mass",
               ddot("carbody_z")),
        Output("carbody_lateral_acceleration", "m/s^2", "Lateral acceleration of the car body's centre of mass",
               ddot("carbody_y")),
    ]
    return outs
