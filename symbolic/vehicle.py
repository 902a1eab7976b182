"""B0-B0 locomotive unit: car body, two bogie frames, four wheelsets, and their suspensions.

Side view (x forward, z up, conventions.py), Zhai's vehicle model (Zhai 2020,
Ch. 2): every body moves longitudinally (x), vertically (z) and in pitch; a
wheelset's pitch is its rotation about its axle, measured from the nominal
rolling V t / R_w (positive when it turns faster forwards). Bogie 1 leads;
wheelsets 1 and 2 are in bogie 1, 3 and 4 in bogie 2, odd ones leading in
their bogie. The bodies carry lateral, roll and yaw in ``body.DOFS``; adding
them to a body's DOF tuple here, with lateral suspension elements, extends the
model without changing its structure.

Suspension elements act at points given by heights above the rail top and
half-distances across the track (left +, right -), each side its own element,
so that the same layout carries roll when it is added. The primary suspension
connects each axle box to the bogie frame, the secondary each side of a bogie
to the car body (a vertical spring-damper and a longitudinal traction link).
"""
from __future__ import annotations

from .body import GRAVITY, RigidBody
from .linear_elements import LinearElements
from .quantities import bounded, nonnegative, positive

CARBODY_MASS = positive("carbody_mass", "kg", "Mass of the car body")
CARBODY_PITCH_INERTIA = positive("carbody_pitch_inertia", "kg*m^2", "Car body moment of inertia about y")
BOGIE_MASS = positive("bogie_mass", "kg", "Mass of one bogie frame (without wheelsets and motors)")
BOGIE_PITCH_INERTIA = positive("bogie_pitch_inertia", "kg*m^2", "Bogie frame moment of inertia about y")
WHEELSET_MASS = positive("wheelset_mass", "kg", "Mass of one wheelset with its axle gear")
WHEELSET_POLAR_INERTIA = positive("wheelset_polar_inertia", "kg*m^2",
                                  "Wheelset moment of inertia about its axle (with the axle gear)")
WHEEL_RADIUS = positive("wheel_radius", "m", "Rolling radius of the wheels", upper=2.0)
BOGIE_HALF_DISTANCE = positive("bogie_centre_half_distance", "m", "Half the distance between the bogie centres",
                               upper=20.0)
AXLE_HALF_DISTANCE = positive("wheelbase_half_distance", "m", "Half the bogie wheelbase (axle to bogie centre)",
                              upper=5.0)
CARBODY_HEIGHT = positive("carbody_cog_height", "m", "Height of the car body's centre of mass above the rail top",
                          upper=5.0)
BOGIE_HEIGHT = positive("bogie_cog_height", "m", "Height of a bogie frame's centre of mass above the rail top",
                        upper=3.0)
COUPLER_HEIGHT = positive("coupler_height", "m", "Height of the couplers (drawbar) above the rail top", upper=3.0)
PRIMARY_HALF_DISTANCE = positive("primary_lateral_half_distance", "m",
                                 "Half the lateral distance between the axle-box springs", upper=2.0)
SECONDARY_HALF_DISTANCE = positive("secondary_lateral_half_distance", "m",
                                   "Half the lateral distance between the secondary springs", upper=2.0)
PRIMARY_VERTICAL_STIFFNESS = positive("primary_vertical_stiffness", "N/m", "Primary vertical stiffness per axle box")
PRIMARY_VERTICAL_DAMPING = nonnegative("primary_vertical_damping", "N*s/m", "Primary vertical damping per axle box")
PRIMARY_LONGITUDINAL_STIFFNESS = nonnegative("primary_longitudinal_stiffness", "N/m",
                                          "Primary longitudinal stiffness per axle box")
PRIMARY_LONGITUDINAL_DAMPING = nonnegative("primary_longitudinal_damping", "N*s/m",
                                           "Primary longitudinal damping per axle box")
SECONDARY_VERTICAL_STIFFNESS = positive("secondary_vertical_stiffness", "N/m",
                                        "Secondary vertical stiffness per side of a bogie")
SECONDARY_VERTICAL_DAMPING = nonnegative("secondary_vertical_damping", "N*s/m",
                                         "Secondary vertical damping per side of a bogie")
SECONDARY_LONGITUDINAL_STIFFNESS = positive("secondary_longitudinal_stiffness", "N/m",
                                            "Longitudinal stiffness of the traction link per side of a bogie")
SECONDARY_LONGITUDINAL_DAMPING = nonnegative("secondary_longitudinal_damping", "N*s/m",
                                             "Longitudinal damping of the traction link per side of a bogie")
WHEELSET_ROLL_INERTIA = positive("wheelset_roll_inertia", "kg*m^2", "Moment of inertia of a wheelset about x")
WHEELSET_YAW_INERTIA = positive("wheelset_yaw_inertia", "kg*m^2", "Moment of inertia of a wheelset about z")
PRIMARY_LATERAL_STIFFNESS = nonnegative("primary_lateral_stiffness", "N/m", "Primary lateral stiffness per axle box")
PRIMARY_LATERAL_DAMPING = nonnegative("primary_lateral_damping", "N*s/m", "Primary lateral damping per axle box")
RUNNING_SPEED = bounded("running_speed", "m/s", "Running speed V of the locomotive", 0.0, 120.0, lower_open=True)

PARAMETERS = (CARBODY_MASS, CARBODY_PITCH_INERTIA, BOGIE_MASS, BOGIE_PITCH_INERTIA, WHEELSET_MASS,
              WHEELSET_POLAR_INERTIA, WHEEL_RADIUS, BOGIE_HALF_DISTANCE, AXLE_HALF_DISTANCE, CARBODY_HEIGHT,
              BOGIE_HEIGHT, COUPLER_HEIGHT, PRIMARY_HALF_DISTANCE, SECONDARY_HALF_DISTANCE,
              PRIMARY_VERTICAL_STIFFNESS, PRIMARY_VERTICAL_DAMPING, PRIMARY_LONGITUDINAL_STIFFNESS,
              PRIMARY_LONGITUDINAL_DAMPING, SECONDARY_VERTICAL_STIFFNESS, SECONDARY_VERTICAL_DAMPING,
              SECONDARY_LONGITUDINAL_STIFFNESS, SECONDARY_LONGITUDINAL_DAMPING, RUNNING_SPEED)

# the spatial vehicle's own (the wheelset rig so far; the spatial locomotive next)
SPATIAL_PARAMETERS = (WHEELSET_ROLL_INERTIA, WHEELSET_YAW_INERTIA, PRIMARY_LATERAL_STIFFNESS,
                      PRIMARY_LATERAL_DAMPING)

SIDES = {"left": 1, "right": -1}
PLANAR_DOFS = ("x", "z", "pitch")
WHEELSETS = (1, 2, 3, 4)
BOGIES = (1, 2)

CARBODY = RigidBody("carbody", PLANAR_DOFS, {"x": CARBODY_MASS, "z": CARBODY_MASS, "pitch": CARBODY_PITCH_INERTIA})


def bogie(b: int) -> RigidBody:
    return RigidBody(f"bogie_{b}", PLANAR_DOFS, {"x": BOGIE_MASS, "z": BOGIE_MASS, "pitch": BOGIE_PITCH_INERTIA})


def wheelset(j: int) -> RigidBody:
    return RigidBody(f"wheelset_{j}", PLANAR_DOFS, {"x": WHEELSET_MASS, "z": WHEELSET_MASS,
                                                    "pitch": WHEELSET_POLAR_INERTIA})


def bogie_of(j: int) -> int:
    return 1 if j <= 2 else 2


def bogie_position(b: int):
    """x of bogie b's centre from the car body centre: +l_c (leading), -l_c."""
    return BOGIE_HALF_DISTANCE.symbol * (1 if b == 1 else -1)


def axle_position_in_bogie(j: int):
    """x of wheelset j's axle from its bogie centre: +l_t for the leading axle of the bogie, -l_t otherwise."""
    return AXLE_HALF_DISTANCE.symbol * (1 if j % 2 == 1 else -1)


def axle_position(j: int):
    """x of wheelset j's axle from the car body centre."""
    return bogie_position(bogie_of(j)) + axle_position_in_bogie(j)


def coordinate_labels(body: RigidBody) -> dict:
    if body.name.startswith("wheelset"):
        return {"pitch": f"{body.name} rotation about its axle, relative to the nominal rolling V t / R_w"}
    return {}


def bodies() -> list[RigidBody]:
    return [CARBODY, *(bogie(b) for b in BOGIES), *(wheelset(j) for j in WHEELSETS)]


def _along(body: RigidBody, offset, axis: int):
    """Displacement of a body point along x (axis 0) or z (axis 1)."""
    return body.point_displacement(offset)[axis]


def add_suspensions(elements: LinearElements, motors_per_bogie_load=0) -> None:
    """Primary (axle box to bogie frame) and secondary (bogie frame to car body) spring-dampers.

    The vertical springs carry their static loads at the design position (preloads, as a
    spring set to its loaded length): a quarter of the car body's weight on each secondary
    spring, and on each of a bogie's four axle boxes a quarter of half the car body, the
    frame and the hung-rod loads of its motors (``motors_per_bogie_load``). The unit then
    sits at its design heights and the coordinates stay small; the weight shares that the
    geometry does not split evenly (traction, unequal motor moments) come out of the statics.
    """
    r_w, h_b, h_c = WHEEL_RADIUS.symbol, BOGIE_HEIGHT.symbol, CARBODY_HEIGHT.symbol
    g = GRAVITY.symbol
    secondary_load = CARBODY_MASS.symbol * g / 4
    primary_load = (CARBODY_MASS.symbol * g / 2 + BOGIE_MASS.symbol * g + motors_per_bogie_load) / 4
    for j in WHEELSETS:
        frame, axle = bogie(bogie_of(j)), wheelset(j)
        for side, sign in SIDES.items():
            box = (0, sign * PRIMARY_HALF_DISTANCE.symbol, 0)
            seat = (axle_position_in_bogie(j), sign * PRIMARY_HALF_DISTANCE.symbol, r_w - h_b)
            elements.add_between(f"primary_vertical_{side}_{j}", _along(axle, box, 1), _along(frame, seat, 1),
                                 PRIMARY_VERTICAL_STIFFNESS.symbol, PRIMARY_VERTICAL_DAMPING.symbol,
                                 preload=-primary_load)
            elements.add_between(f"primary_longitudinal_{side}_{j}", _along(axle, box, 0), _along(frame, seat, 0),
                                 PRIMARY_LONGITUDINAL_STIFFNESS.symbol, PRIMARY_LONGITUDINAL_DAMPING.symbol)
    for b in BOGIES:
        frame = bogie(b)
        for side, sign in SIDES.items():
            bolster = (0, sign * SECONDARY_HALF_DISTANCE.symbol, 0)
            body_seat = (bogie_position(b), sign * SECONDARY_HALF_DISTANCE.symbol, h_b - h_c)
            elements.add_between(f"secondary_vertical_{side}_{b}", _along(frame, bolster, 1),
                                 _along(CARBODY, body_seat, 1),
                                 SECONDARY_VERTICAL_STIFFNESS.symbol, SECONDARY_VERTICAL_DAMPING.symbol,
                                 preload=-secondary_load)
            elements.add_between(f"secondary_longitudinal_{side}_{b}", _along(frame, bolster, 0),
                                 _along(CARBODY, body_seat, 0),
                                 SECONDARY_LONGITUDINAL_STIFFNESS.symbol, SECONDARY_LONGITUDINAL_DAMPING.symbol)


def drawbar_forces(total_tractive_effort) -> dict:
    """The train's resistance -F_d at the coupler: on x, and its moment -F_d (h_d - h_c) on the pitch."""
    arm = COUPLER_HEIGHT.symbol - CARBODY_HEIGHT.symbol
    return {"carbody_x": -total_tractive_effort, "carbody_pitch": -total_tractive_effort * arm}
