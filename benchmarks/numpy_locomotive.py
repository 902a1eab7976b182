"""Independent plain-numpy equations of motion of the ``locomotive_rigid`` variant (RM motors, spatial vehicle).

A reference for the benchmark of issue 4 and for ``tests/test_numpy_locomotive.py``, written by hand from the
model description (docs/model/vehicle.md, wheel-rail.md#spatial-contact, housing-and-suspension.md, track.md,
bearings.md, gear-mesh.md, motor-forces.md, rotor-and-shaft.md) *without importing* the model: no sympy, no
CasADi, nothing from ``symbolic/`` or ``runtime/``. Only the *names* and *order* of the states and the layout
of the two tables (``generated/locomotive_rigid/manifest.json``) come from the generated manifest, so that the
result can be compared state by state; parameters are looked up by name in a plain mapping of SI floats, and
the contact-geometry table (the profiles' rigid contact over the wheelset's lateral displacement) and the
irregularity table are data handed in by the caller.

Where the symbolic model gets generalized forces by virtual work on point displacements (and the linear
elements as ``-G'(F0 + k o G q + c o G q_dot)``), this module writes each element's elongation gradient out as
a row of point Jacobians (small rotations: u = u_cm + theta x r), the contact and mesh forces as point
Jacobians transposed, vectorised over the 4 wheelsets / motors and 8 wheels, 2 bearings x 14 rollers per
motor, 2 rails x 73 modes, 60 sleepers, 2 x 60 ballast blocks and 4 x 2 rail heads.

What is modelled (all of the generated ``locomotive_rigid`` acceleration):

* car body, 2 bogie frames, 4 wheelsets in six DOFs (x, y, z, roll, pitch, yaw; a wheelset's pitch is its
  spin deviation); primary springs in x, y, z per axle box (the vertical ones preloaded with the box load);
  secondary flexicoil springs per side (vertical, preloaded with M_c g / 4, and in shear in x and y), yaw
  dampers, the lateral damper and the traction link (at its height) per bogie; the lateral bump stop (a
  spring beyond its clearance); the geometric potential of every vertical preload,
  F0 (u2_b - u2_a) with u2_z = (psi phi r_x + psi theta r_y - (phi^2 + theta^2) r_z) / 2; the wheelsets'
  gyroscopic moments +J Omega psi_dot (roll), -J Omega phi_dot (yaw), Omega = V / R_w + pitch_dot; gravity;
  the drawbar resistance ``-F_d = -4 (T - T_d) z_g / (z_p R_w)`` at the coupler height (T the motor torque,
  negative when braking, T_d the motor's drag);
* per motor i, in its own frame (x_m = -x, y_m = -y, z_m = z; gear side sigma_i = (-1)^i): rotor (x, z, roll,
  spin deviation "pitch", yaw) and housing (x, y along the motor axis with the rotor's mass, z, roll, pitch,
  yaw); two roller bearings (Palmgren 10/9 law, clearance, cage); the mesh (two flanks, backlash, gear errors,
  square-wave stiffness) against the axle gear at y = y_g on the axle; centrifugal force; unbalanced
  magnetic pull (Guo et al. series, N = 10, frozen at eps = 0.95); rub-impact; gyroscopic moments; torque T
  on the rotor and -T on the stator; the drag T_d (friction and windage) against the rotor's spin, -T_d on
  the rotor's pitch and +T_d on the housing's; the axle-hung bearings (radial x, z and axial y) at their
  places across the track (a motor-axis point at y_m lies at y = y_g + L1 + c - y_m) and the hung rod to its
  seat on the frame, with its preload's geometric term;
* the ring track: 2 rails by 73 periodic modes each, pads, sleepers (z, roll), ballast blocks, subgrade,
  ballast shear; the moving lateral track: under each of the 8 wheels a rail head u_s (lateral, + left) of mass
  m_y on a spring-damper (k_y, c_y) to the ground;
* the spatial wheel-rail contact at the 8 wheels, each with a tread and a flange contact: the contact table
  read by linear interpolation at the wheelset's lateral displacement minus its rail's lateral irregularity and
  its rail head's deflection, y_s = y_w - y_irr,s - u_s, plus R_w theta, theta = (z_L - z_R) / (2 b) the roll of
  the plane through the rails' irregular tops (z_s their vertical irregularity); per zone the vertical
  interference w_s - (h - z_0) - (l - s r tan(gamma)) (phi - theta - phi_0) - g with w_s the rail's deflection,
  h = z - (z_L + z_R) / 2 - theta y_s the wheelset's height over that plane (g the zone's gap over the treads'
  in the table's base configuration); the forces turned by theta into the track frame; Hertz along the normal
  with the zone's
  contact angle and Hertz constant; Kalker's
  linear creep (c11, c22, c23 from the table) with the Shen-Hedrick-Elkins saturation; the rail's rise = its
  deflection + its vertical irregularity; the slip velocity over the rail's material velocity
  (0, u_s_dot, w_s_dot); the force on the wheel's material point at the contact, its vertical part -F_z on
  the rail's modes, its lateral part -F_y on the rail head; the irregularity table's 4 channels
  (vertical_left, vertical_right, lateral_left, lateral_right) read by linear interpolation.
"""
from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
MANIFEST = ROOT / "generated" / "locomotive_rigid" / "manifest.json"

MOTORS = 4
WHEELSETS = 4
ROLLERS = 14
BEARING_ENDS = ("ndb", "db")
RAILS = ("left", "right")
RAIL_SIGN = np.array([1.0, -1.0])  # left at y = +b
SIDE = RAIL_SIGN  # wheel s: left +1, right -1
POLE_PAIRS = 2
PERMEANCE_TERMS = 10
ECCENTRICITY_LIMIT = 0.95
TINY_LOAD = 1e-6  # N, keeps the creep saturation finite without contact
TINY_FORCE = 1e-3  # N, |T'| = sqrt(T_x'^2 + T_y'^2 + TINY_FORCE^2): smooth at zero creepage
SPATIAL = ("x", "y", "z", "roll", "pitch", "yaw")
IRREGULARITY_CHANNELS = ("vertical_left", "vertical_right", "lateral_left", "lateral_right")
SIDE_CHANNELS = ("contact_gap", "rolling_radius_increase", "contact_angle", "contact_lateral", "hertz_constant",
                 "longitudinal_creep_factor", "lateral_creep_factor", "spin_creep_factor")
ZONE_PREFIXES = ("", "flange_")  # the tread's channels, the flange's
WHEELSET_CHANNELS = ("wheelset_roll", "wheelset_height")


def manifest(path: Path = MANIFEST) -> dict:
    with open(path) as fh:
        return json.load(fh)


def _clean(x: float) -> float:
    """Exact 0 and +-1 where the mode shapes at sleepers are (as the model writes them)."""
    if abs(x) < 1e-14:
        return 0.0
    if abs(abs(x) - 1.0) < 1e-14:
        return float(round(x))
    return x


def point_jacobian(r) -> np.ndarray:
    """d u / d (x, y, z, roll, pitch, yaw) of the body point at r: u = u_cm + theta x r (rows u_x, u_y, u_z)."""
    r_x, r_y, r_z = r
    return np.array([[1.0, 0.0, 0.0, 0.0, r_z, -r_y],
                     [0.0, 1.0, 0.0, -r_z, 0.0, r_x],
                     [0.0, 0.0, 1.0, r_y, -r_x, 0.0]])


def rise_gradient(r, rotations) -> np.ndarray:
    """d u2_z / d (roll, pitch, yaw) of the second-order rise u2_z = (psi phi r_x + psi theta r_y
    - (phi^2 + theta^2) r_z) / 2 of a body point; r, rotations of shape (..., 3)."""
    r_x, r_y, r_z = r[..., 0], r[..., 1], r[..., 2]
    phi, theta, psi = rotations[..., 0], rotations[..., 1], rotations[..., 2]
    return np.stack([psi * r_x / 2 - phi * r_z, psi * r_y / 2 - theta * r_z, (phi * r_x + theta * r_y) / 2],
                    axis=-1)


def she_ratio(beta):
    """Shen-Hedrick-Elkins eps(beta) / beta."""
    return np.where(beta < 3, 1 - beta / 3 + beta ** 2 / 27, 1 / np.where(beta < 3, 1.0, beta))


class LocomotiveRigid:
    """M q'' = Q(q, q', t) of the spatial B0-B0 locomotive with rigid motors on the ring track.

    ``params``: {name: SI float}; ``contact``: the contact-geometry table's values (manifest
    ``lookup_tables[0]``: points of the grid, channels interleaved), e.g. ``model.lookup("contact_geometry")
    .values``; ``table``: the irregularity table (samples x 4 channels, interleaved point by point; None: level
    track); ``state_names``, ``structure``, ``contact_grid`` (the lookup table's manifest entry): from the
    manifest unless given."""

    def __init__(self, params, table=None, state_names=None, structure=None, *, contact=None, contact_grid=None):
        man = None
        if state_names is None or structure is None or contact_grid is None:
            man = manifest()
        self.state_names = list(state_names or [s["name"] for s in man["states"]])
        st = structure or man["structure"]
        self.sleepers, self.pairs = int(st["sleepers"]), int(st["mode_pairs"])
        self.samples = int(st["irregularity_samples"])
        assert int(st["rollers_per_bearing"]) == ROLLERS
        self.n = len(self.state_names)
        p = {k: float(params[k]) for k in _parameter_names(params)}
        self.p = p
        self._indices()
        self._constants(p)
        self._contact_table(contact, contact_grid or man["lookup_tables"][0])
        self._elements(p)
        self.table = np.zeros((self.samples, len(IRREGULARITY_CHANNELS))) if table is None else \
            np.asarray(table, dtype=float).reshape(self.samples, len(IRREGULARITY_CHANNELS))

    # ------------------------------------------------------------------ layout
    def _indices(self):
        ix = {name: i for i, name in enumerate(self.state_names)}
        self.ix = ix
        self.i_car = np.array([ix[f"carbody_{d}"] for d in SPATIAL])
        self.i_bog = np.array([[ix[f"bogie_{b}_{d}"] for d in SPATIAL] for b in (1, 2)])
        self.i_whl = np.array([[ix[f"wheelset_{j}_{d}"] for d in SPATIAL] for j in range(1, 5)])
        dofs = ("x", "z", "roll", "pitch", "yaw")
        self.i_rot = np.array([[ix[f"rotor_{i}_{d}"] for d in dofs] for i in range(1, 5)])
        self.i_hou6 = np.array([[ix[f"housing_{i}_{d}"] for d in SPATIAL] for i in range(1, 5)])
        self.i_hou = self.i_hou6[:, [0, 2, 3, 4, 5]]                      # x, z, roll, pitch, yaw
        modes = ["0"] + [f"{cs}{k}" for k in range(1, self.pairs + 1) for cs in ("c", "s")]
        self.i_rail = np.array([[ix[f"rail_{s}_mode_{m}"] for m in modes] for s in RAILS])
        self.i_slp_z = np.array([ix[f"sleeper_{i}_z"] for i in range(self.sleepers)])
        self.i_slp_r = np.array([ix[f"sleeper_{i}_roll"] for i in range(self.sleepers)])
        self.i_bal = np.array([[ix[f"ballast_{s}_{i}_z"] for i in range(self.sleepers)] for s in RAILS])
        self.i_head = np.array([[ix[f"rail_{s}_lateral_{j}_y"] for s in RAILS] for j in range(1, 5)])  # (4, 2)

    def _constants(self, p):
        g = p["gravitational_acceleration"]
        self.g = g
        n_modes = 2 * self.pairs + 1
        # --- vehicle geometry
        self.r_w = p["wheel_radius"]
        self.l_c, self.l_t = p["bogie_centre_half_distance"], p["wheelbase_half_distance"]
        self.h_c, self.h_b, self.h_d = p["carbody_cog_height"], p["bogie_cog_height"], p["coupler_height"]
        self.bogie_of = np.array([0, 0, 1, 1])                        # wheelset / motor -> bogie index
        self.lt_j = self.l_t * np.array([1.0, -1.0, 1.0, -1.0])      # axle x from its bogie centre (leading +)
        self.lc_b = np.array([self.l_c, -self.l_c])                   # bogie x from the car body centre
        self.axle_x = self.lc_b[self.bogie_of] + self.lt_j            # axle x from the car body centre
        self.V = p["running_speed"]
        # --- motors and gears
        z_p, z_g = p["pinion_teeth"], p["gear_teeth"]
        self.R_p = p["pinion_base_radius"]
        self.R_g = self.R_p * z_g / z_p
        self.alpha = p["pressure_angle"]
        self.omega = self.V / self.r_w * z_g / z_p                   # rotor speed
        self.T = p["motor_torque"]                                   # + traction, - electric braking
        self.T_d = p["motor_drag_torque"]                            # friction and windage, against the spin
        self.F_d = MOTORS * (self.T - self.T_d) * z_g / (z_p * self.r_w)  # drawbar (net tractive effort)
        self.sigma = np.array([(-1.0) ** i for i in range(1, MOTORS + 1)])  # gear side (-1)^i
        self.centre = (self.R_p + self.R_g) / math.cos(self.alpha)   # motor axis to axle, along x_m
        self.hox, self.hoz, self.hay = p["housing_axis_offset_x"], p["housing_axis_offset_z"], \
            p["housing_axial_position"]
        self.a_c, self.L1, self.c_p = p["rotor_core_position"], p["bearing_span"], p["pinion_overhang"]
        self.y_gear = p["gear_lateral_position"]
        # --- rotor: bearing, core, pinion offsets along the shaft
        y_b = np.array([0.0, self.L1])
        self.ry_rot_b = y_b - self.a_c                                # rotor shaft point (bearing) from CoM
        self.ry_hou_b = y_b - self.hay                                # housing axis point from CoM
        self.ry_pin = self.L1 + self.c_p - self.a_c
        self.ry_hou_core = self.a_c - self.hay
        self.l_r = p["hung_rod_arm"]
        # preloads at the design position: the hung rod's share of the motor weight (moments about the axle);
        # each axle box a quarter of its bogie's share of the car body, the frame and the two rods; each
        # secondary spring a quarter of the car body
        self.rod_load = g * (p["housing_mass"] * (self.centre + self.hox) + p["rotor_mass"] * self.centre) \
            / (self.centre + self.l_r)
        self.secondary_load = p["carbody_mass"] * g / 4
        self.primary_load = (p["carbody_mass"] * g / 2 + p["bogie_mass"] * g + 2 * self.rod_load) / 4
        # --- bearings (rows ndb, db)
        d_w = np.array([p[f"roller_diameter_{e}"] for e in BEARING_ENDS])
        d_m = np.array([p[f"pitch_diameter_{e}"] for e in BEARING_ENDS])
        self.cage = self.omega * (1.0 - d_w / d_m) / 2.0
        self.k_roll = np.array([p["palmgren_line_contact_coefficient"] * p[f"roller_effective_length_{e}"]
                                ** (8.0 / 9.0) / 2.0 ** (10.0 / 9.0) for e in BEARING_ENDS])
        self.half_clear = np.array([p[f"bearing_radial_clearance_{e}"] / 2.0 for e in BEARING_ENDS])
        self.c_bear = np.array([p[f"bearing_damping_{e}"] for e in BEARING_ENDS])
        phi = 2.0 * np.pi * np.arange(ROLLERS) / ROLLERS
        self.cos_phi, self.sin_phi = np.cos(phi), np.sin(phi)
        # --- mesh
        self.omega_m = z_p * self.omega
        # --- UMP and rub
        self.air_gap = p["air_gap"]
        self.mu0 = p["vacuum_permeability"]
        self.ump_scale = math.pi * p["rotor_radius"] * p["rotor_core_length"] * p["mmf_amplitude"] ** 2 / self.mu0
        # --- masses
        m = np.zeros(self.n)
        m_c, m_b, m_w = p["carbody_mass"], p["bogie_mass"], p["wheelset_mass"]
        m[self.i_car] = (m_c, m_c, m_c, p["carbody_roll_inertia"], p["carbody_pitch_inertia"],
                         p["carbody_yaw_inertia"])
        m[self.i_bog] = (m_b, m_b, m_b, p["bogie_roll_inertia"], p["bogie_pitch_inertia"], p["bogie_yaw_inertia"])
        m[self.i_whl] = (m_w, m_w, m_w, p["wheelset_roll_inertia"], p["wheelset_polar_inertia"],
                         p["wheelset_yaw_inertia"])
        m[self.i_rot] = (p["rotor_mass"], p["rotor_mass"], p["rotor_transverse_inertia"], p["rotor_polar_inertia"],
                         p["rotor_transverse_inertia"])
        m_h = p["housing_mass"]
        m[self.i_hou6] = (m_h, m_h + p["rotor_mass"], m_h, p["housing_roll_inertia"], p["housing_pitch_inertia"],
                          p["housing_yaw_inertia"])                  # the rotor rides along y_m with the housing
        self.L = self.sleepers * p["sleeper_spacing"]
        m_rail = p["rail_mass_per_length"] * self.L
        m[self.i_rail] = np.r_[m_rail, np.full(2 * self.pairs, m_rail / 2)]
        m[self.i_slp_z], m[self.i_slp_r] = p["sleeper_mass"], p["sleeper_roll_inertia"]
        m[self.i_bal] = p["ballast_mass"]
        m[self.i_head] = p["rail_lateral_mass"]
        self.mass = m
        self.inv_mass = 1.0 / m
        # --- constant forces: gravity, drawbar, torque
        f0 = np.zeros(self.n)
        f0[self.i_car[2]] -= m_c * g
        f0[self.i_bog[:, 2]] -= m_b * g
        f0[self.i_whl[:, 2]] -= m_w * g
        f0[self.i_rot[:, 1]] -= p["rotor_mass"] * g
        f0[self.i_hou6[:, 2]] -= m_h * g
        f0[self.i_car[0]] -= self.F_d
        f0[self.i_car[4]] -= self.F_d * (self.h_d - self.h_c)
        f0[self.i_rot[:, 3]] += self.T - self.T_d                    # the rotor spins about +y_m
        f0[self.i_hou[:, 3]] -= self.T - self.T_d
        self.constant_force = f0
        # --- track
        k = np.arange(1, self.pairs + 1)
        w_k = (2 * np.pi * k / self.L) ** 2 * math.sqrt(p["rail_youngs_modulus"] * p["rail_second_moment_of_area"]
                                                         / p["rail_mass_per_length"])
        self.rail_k = np.r_[0.0, np.repeat(m_rail / 2 * w_k ** 2, 2)]          # per mode, c and s alike
        self.rail_c = np.r_[0.0, np.repeat(m_rail / 2 * 2 * p["rail_modal_damping_ratio"] * w_k, 2)]
        shapes = np.empty((self.sleepers, n_modes))
        for i in range(self.sleepers):
            row = [1.0]
            for kk in range(1, self.pairs + 1):
                angle = 2 * math.pi * ((kk * i) % self.sleepers) / self.sleepers
                row += [_clean(math.cos(angle)), _clean(math.sin(angle))]
            shapes[i] = row
        self.sleeper_shapes = shapes                                          # (sleepers, modes)
        self.k_modes = k
        self.b_rail = p["rail_lateral_half_distance"]

    def _contact_table(self, values, entry):
        """The contact-geometry table as (samples, channels), and the channel columns per side."""
        if values is None:
            raise ValueError("the contact-geometry table is data: pass contact=<its values> "
                             "(e.g. model.lookup('contact_geometry').values)")
        channels = list(entry["channels"])
        self.contact_samples = int(entry["samples"])
        self.contact_start, self.contact_spacing = float(entry["start"]), float(entry["spacing"])
        self.contact = np.asarray(values, dtype=float).reshape(self.contact_samples, len(channels))
        # columns (side, zone, channel): the zone's own channels, then the wheelset's
        self.contact_columns = np.array([[[channels.index(f"{z}{c}_{s}") for c in SIDE_CHANNELS]
                                          + [channels.index(c) for c in WHEELSET_CHANNELS] for z in ZONE_PREFIXES]
                                         for s in RAILS])

    # ------------------------------------------------------------------ suspension elements
    def _body_columns(self, body: str) -> np.ndarray:
        return np.array([self.ix[f"{body}_{d}"] for d in SPATIAL])

    def _elements(self, p):
        """The linear spring-dampers as rows of G (elongation gradients) with k, c, F0, and the terms of the
        preloads' geometric potential V = sum w (u2 of the point r on the body with rotations at ``rot``)."""
        rows, stiff, damp, pre = [], [], [], []
        geo_rot, geo_r, geo_w = [], [], []
        self.coupled = np.unique(np.concatenate([self.i_car, self.i_bog.ravel(), self.i_whl.ravel(),
                                                 self.i_hou6.ravel()]))
        where = {c: k for k, c in enumerate(self.coupled)}

        def row(*terms):
            """A row of G from (coefficient, body, r, axis) terms: sum coefficient u_axis(body point r)."""
            out = np.zeros(len(self.coupled))
            for coefficient, body, r, axis in terms:
                cols = self._body_columns(body)
                out[[where[c] for c in cols]] += coefficient * point_jacobian(r)[axis]
            return out

        def element(terms, k, c, f0=0.0):
            rows.append(row(*terms))
            stiff.append(k)
            damp.append(c)
            pre.append(f0)

        def geometry(body, r, weight):
            geo_rot.append(self._body_columns(body)[3:])
            geo_r.append(r)
            geo_w.append(weight)

        X, Y, Z = 0, 1, 2
        r_w, h_b, h_c = self.r_w, self.h_b, self.h_c
        d_p, d_s, d_yd = p["primary_lateral_half_distance"], p["secondary_lateral_half_distance"], \
            p["yaw_damper_lateral_half_distance"]
        h_s, h_tl = p["secondary_spring_height"], p["traction_link_height"]
        # primary: axle box (0, +-d_p, 0) on the wheelset (a) to its seat (+-l_t, +-d_p, R_w - h_b) on the frame (b)
        for j in range(WHEELSETS):
            axle, frame = f"wheelset_{j + 1}", f"bogie_{self.bogie_of[j] + 1}"
            for s in SIDE:
                box, seat = (0.0, s * d_p, 0.0), (self.lt_j[j], s * d_p, r_w - h_b)
                for axis, k, c, f0 in ((Z, p["primary_vertical_stiffness"], p["primary_vertical_damping"],
                                        -self.primary_load),
                                       (Y, p["primary_lateral_stiffness"], p["primary_lateral_damping"], 0.0),
                                       (X, p["primary_longitudinal_stiffness"], p["primary_longitudinal_damping"],
                                        0.0)):
                    element(((-1.0, axle, box, axis), (1.0, frame, seat, axis)), k, c, f0)
                geometry(frame, seat, -self.primary_load)
                geometry(axle, box, self.primary_load)
        # secondary: frame (a) at (0, y, h - h_b) to the car body (b) at (+-l_c, y, h - h_c)
        for b in range(2):
            frame = f"bogie_{b + 1}"

            def between(y, h, axis, k, c, f0=0.0, frame=frame, b=b):
                on_frame, on_body = (0.0, y, h - h_b), (self.lc_b[b], y, h - h_c)
                element(((-1.0, frame, on_frame, axis), (1.0, "carbody", on_body, axis)), k, c, f0)
                if f0:
                    geometry("carbody", on_body, f0)
                    geometry(frame, on_frame, -f0)

            for s in SIDE:
                between(s * d_s, h_s, Z, p["secondary_vertical_stiffness"], p["secondary_vertical_damping"],
                        -self.secondary_load)
                between(s * d_s, h_s, Y, p["secondary_shear_stiffness"], 0.0)
                between(s * d_s, h_s, X, p["secondary_shear_stiffness"], 0.0)
                between(s * d_yd, h_s, X, 0.0, p["yaw_damper_damping"])
            between(0.0, h_s, Y, 0.0, p["secondary_lateral_damping"])
            between(0.0, h_tl, X, p["traction_link_stiffness"], p["traction_link_damping"])
        # motor suspension (housing points in the motor frame; the axle's x and y enter reversed)
        y_axial = {k: p[f"axle_hung_bearing_axial_position_{k}"] for k in (1, 2)}
        y_rod = p["hung_rod_axial_position"]
        for i in range(MOTORS):
            sig = self.sigma[i]
            housing, axle, frame = f"housing_{i + 1}", f"wheelset_{i + 1}", f"bogie_{self.bogie_of[i] + 1}"
            for k in (1, 2):
                bore = (sig * (self.hox + self.centre), y_axial[k] - self.hay, self.hoz)
                on_axle = (0.0, self.lateral_position(y_axial[k]), 0.0)
                element(((1.0, housing, bore, X), (1.0, axle, on_axle, X)), p["axle_hung_bearing_stiffness"],
                        p["axle_hung_bearing_damping"])
                element(((1.0, housing, bore, Z), (-1.0, axle, on_axle, Z)), p["axle_hung_bearing_stiffness"],
                        p["axle_hung_bearing_damping"])
                element(((-1.0, housing, bore, Y), (-1.0, axle, on_axle, Y)),
                        p["axle_hung_bearing_axial_stiffness"], p["axle_hung_bearing_damping"])
            nose = (sig * (self.hox - self.l_r), y_rod - self.hay, self.hoz)
            seat = (self.lt_j[i] + sig * (self.l_r + self.centre), self.lateral_position(y_rod), r_w - h_b)
            element(((1.0, housing, nose, Z), (-1.0, frame, seat, Z)), p["hung_rod_stiffness"],
                    p["hung_rod_damping"], -self.rod_load)
            geometry(housing, nose, -self.rod_load)
            geometry(frame, seat, self.rod_load)
        self.G = np.array(rows)
        self.k_el, self.c_el, self.f0_el = np.array(stiff), np.array(damp), np.array(pre)
        self.geo_rot, self.geo_r, self.geo_w = np.array(geo_rot), np.array(geo_r), np.array(geo_w)
        # bump stops: car body at (+-l_c, 0, h_s - h_c) over the frame at (0, 0, h_s - h_b), laterally
        self.stop_rows = np.array([row((1.0, "carbody", (self.lc_b[b], 0.0, h_s - h_c), Y),
                                       (-1.0, f"bogie_{b + 1}", (0.0, 0.0, h_s - h_b), Y)) for b in range(2)])

    def lateral_position(self, axial_position: float) -> float:
        """y (vehicle frame) of the motor-axis point at axial position y_m: y_g + (L1 + c) - y_m."""
        return self.y_gear + self.L1 + self.c_p - axial_position

    # ------------------------------------------------------------------ the laws
    def _bearings(self, d_x, d_z, v_x, v_z, t):
        """Force of the rollers on the inner ring, d and v of shape (4, 2) (motor, end)."""
        theta = self.cage * t                                            # (2,)
        c, s = np.cos(theta)[:, None], np.sin(theta)[:, None]
        cos_psi = self.cos_phi * c + self.sin_phi * s                    # (2, Z)
        sin_psi = self.sin_phi * c - self.cos_phi * s
        delta = d_x[..., None] * cos_psi + d_z[..., None] * sin_psi - self.half_clear[:, None]
        n_i = self.k_roll[:, None] * np.maximum(delta, 0.0) ** (10.0 / 9.0)  # (4, 2, Z)
        f_x = -self.c_bear * v_x - (n_i * cos_psi).sum(-1)
        f_z = -self.c_bear * v_z - (n_i * sin_psi).sum(-1)
        return f_x, f_z

    def _mesh(self, r_x, r_z, v_x, v_z, s_rot, s_rot_dot, t):
        """Mesh law in its side's frame: (mesh force, force on the pinion x, z), arrays over motors."""
        p = self.p
        cycle = self.omega_m * t / (2 * math.pi) + p["mesh_phase"]
        k = p["mesh_stiffness_double_pair"] if cycle - math.floor(cycle) < p["contact_ratio"] - 1 \
            else p["mesh_stiffness_single_pair"]
        sa, ca_ = math.sin(self.alpha), math.cos(self.alpha)
        b0, c_m = p["gear_half_backlash"], p["mesh_damping"]
        e_f = p["gear_assembly_error"] + p["gear_profile_error_amplitude"] * math.sin(
            self.omega_m * t + p["gear_profile_error_phase"])
        e_b = p["gear_assembly_error"] + p["gear_back_profile_error_amplitude"] * math.sin(
            self.omega_m * t + p["gear_back_profile_error_phase"])
        app_f = s_rot + sa * r_x - ca_ * r_z
        rate_f = s_rot_dot + sa * v_x - ca_ * v_z
        app_b = -(s_rot - sa * r_x - ca_ * r_z)
        rate_b = -(s_rot_dot - sa * v_x - ca_ * v_z)
        d_f, d_b = np.maximum(app_f - b0 - e_f, 0.0), np.maximum(app_b - b0 - e_b, 0.0)
        force_f = k * d_f + c_m * rate_f * (d_f > 0)
        force_b = k * d_b + c_m * rate_b * (d_b > 0)
        # on the pinion: -F_f n_f + F_b n_b, n_f = (sin a, -cos a), n_b = (-sin a, -cos a)
        return force_f - force_b, -force_f * sa - force_b * sa, force_f * ca_ - force_b * ca_

    def _ump(self, e_x, e_z, t):
        """Unbalanced magnetic pull (x, z) on each rotor, eccentricity vectors of shape (4,)."""
        if self.ump_scale == 0.0:
            return np.zeros_like(e_x), np.zeros_like(e_z)
        d0, lim = self.air_gap, ECCENTRICITY_LIMIT
        eps2 = (e_x ** 2 + e_z ** 2) / d0 ** 2
        rho = lim / np.sqrt(np.maximum(eps2, lim ** 2))
        eps = rho * np.sqrt(eps2)
        root = np.sqrt(1.0 - eps ** 2)
        q_over_eps = 1.0 / (1.0 + root)                                  # q = eps / (1 + sqrt(1 - eps^2))
        q2 = (eps * q_over_eps) ** 2
        amp2 = (2.0 * self.mu0 / (d0 * root)) ** 2                       # Lambda_n = amp q^n, Lambda_0 = amp / 2
        # Truncated at N: C_k = 2 L0 Lk + 1/2 sum_{n+m=k} Ln Lm + sum_{n<=N-k} Ln L(n+k)
        #               = amp^2 q^k [(k + 1)/2 + sum_{n=1}^{N-k} q^(2n)]   (k <= N), divided by eps^k here.
        powers = q2[None, :] ** np.arange(1, PERMEANCE_TERMS)[:, None]     # q^(2n), n = 1 .. N-1
        tail = np.cumsum(powers, axis=0)                                   # tail[m-1] = sum_{n=1}^{m} q^(2n)

        def coefficient(k):
            return amp2 * q_over_eps ** k * ((k + 1) / 2.0 + tail[PERMEANCE_TERMS - k - 1])

        c1, c3, c5 = coefficient(1), coefficient(2 * POLE_PAIRS - 1), coefficient(2 * POLE_PAIRS + 1)
        phase = self.p["mmf_phase"]
        cos2p, sin2p = math.cos(2 * phase), math.sin(2 * phase)
        g1 = self.ump_scale / 4 * c1
        g3c, g3s = self.ump_scale / 8 * c3 * cos2p, self.ump_scale / 8 * c3 * sin2p
        g4c, g4s = self.ump_scale / 8 * c5 * cos2p, self.ump_scale / 8 * c5 * sin2p
        z1 = (rho * e_z + 1j * rho * e_x) / d0                          # eps e^(i gamma), gamma from +z to +x
        h1, h3, h5 = z1, z1 ** 3, z1 ** 5
        th = 2.0 * POLE_PAIRS * self.omega * t                           # 2 omega_e t
        cos2, sin2 = math.cos(th), math.sin(th)
        cos3, sin3 = cos2 * h3.real + sin2 * h3.imag, sin2 * h3.real - cos2 * h3.imag
        cos5, sin5 = cos2 * h5.real + sin2 * h5.imag, sin2 * h5.real - cos2 * h5.imag
        force_z = g1 * h1.real + g3c * cos3 + g3s * sin3 + g4c * cos5 + g4s * sin5
        force_x = g1 * h1.imag + g3c * sin3 - g3s * cos3 - g4c * sin5 + g4s * cos5
        return force_x / rho, force_z / rho

    def _rub(self, e_x, e_z):
        p = self.p
        dist = np.sqrt(np.maximum(e_x ** 2 + e_z ** 2, self.air_gap ** 2))
        normal = p["rub_contact_stiffness"] * np.maximum(dist - self.air_gap, 0.0)
        n_x, n_z = e_x / dist, e_z / dist
        friction = p["rub_friction_coefficient"] * normal * np.sign(self.omega)
        return -normal * n_x - friction * n_z, -normal * n_z + friction * n_x

    def irregularity(self, x):
        """Table values (vertical_left, vertical_right, lateral_left, lateral_right) at track positions x
        (linear interpolation), shape (4, len(x))."""
        s = x / self.p["irregularity_sample_spacing"]
        k = np.clip(np.floor(s), 0, self.samples - 2)
        f = s - k
        k = k.astype(int)
        left, right = self.table[k], self.table[k + 1]                  # (J, 4)
        return (left + f[:, None] * (right - left)).T

    def contact_geometry(self, u):
        """The contact table at lateral displacements u of shape (J, 2) (wheelset, side): (J, 2, 2, 10) values
        per zone (tread, flange), the zone's channels (SIDE_CHANNELS) then the wheelset's (WHEELSET_CHANNELS);
        linear interpolation, the end segments extended."""
        s = (u - self.contact_start) / self.contact_spacing
        k = np.clip(np.floor(s), 0, self.contact_samples - 2)
        f = s - k
        k = k.astype(int)
        cols = self.contact_columns[None, :, :, :]                       # (1, 2, 2, 10)
        left = self.contact[k[..., None, None], cols]
        right = self.contact[k[..., None, None] + 1, cols]
        return left + f[..., None, None] * (right - left)

    # ------------------------------------------------------------------ the equations
    def _wheel_rail(self, q, v, t, Q):
        """The spatial contact at the 8 wheels: forces on the wheelsets and on the rails' modes."""
        p = self.p
        V, r_nom = self.V, self.r_w
        W, Wd = q[self.i_whl], v[self.i_whl]                              # (4, 6)
        x_j = p["track_start_distance"] + self.axle_x + V * t
        theta = 2 * np.pi * x_j / self.L
        kt = np.outer(theta, self.k_modes)                                 # (4, K)
        psi_w = np.empty((WHEELSETS, 2 * self.pairs + 1))
        psi_w[:, 0] = 1.0
        psi_w[:, 1::2], psi_w[:, 2::2] = np.cos(kt), np.sin(kt)
        Qr, Qrd = q[self.i_rail], v[self.i_rail]
        w_rail = (Qr @ psi_w.T).T                                           # (4 wheelsets, 2 rails)
        w_rail_dot = (Qrd @ psi_w.T).T
        irr = self.irregularity(x_j)                                        # (4 channels, 4 wheelsets)
        vertical, lateral = irr[0:2].T, irr[2:4].T                          # (4, 2)
        U, Ud = q[self.i_head], v[self.i_head]                              # rail heads (4, 2), + left
        rise = vertical                                                     # the irregular rail tops (4, 2)
        theta = (rise[:, 0:1] - rise[:, 1:2]) / (2 * p["rail_lateral_half_distance"])  # the track plane's roll
        relative = W[:, 1:2] - lateral - U                                  # y over each rail head
        u = relative + r_nom * theta                                        # the table's argument per wheel
        geo = self.contact_geometry(u)                                      # (4, 2 sides, 2 zones, 10)
        gap, d_r, gamma, y_c, hertz, c11, c22, c23, roll0, z0 = np.moveaxis(geo, -1, 0)
        # the wheelset's height and roll over the track plane, per wheel
        height = (W[:, 2:3] - 0.5 * (rise[:, 0:1] + rise[:, 1:2]) - theta * relative)[..., None]
        roll_r = (W[:, 3:4] - theta)[..., None]
        theta, u = theta[..., None], u[..., None]                          # (4, 1|2, 1): over the zones
        radius = r_nom + d_r
        lever = y_c - u
        x, y, z, roll, pitch, yaw = (W[:, k:k + 1, None] for k in range(6))
        x_d, y_d, z_d, roll_d, pitch_d, yaw_d = (Wd[:, k:k + 1, None] for k in range(6))
        s = SIDE[None, :, None]
        sg, cg = np.sin(gamma), np.cos(gamma)
        # a roll lifts the point by its lever and moves it by r across the rail's slope tan(gamma)
        wheel_rise = (height - z0) + (lever - s * radius * sg / cg) * (roll_r - roll0) + gap
        approach = (w_rail[..., None] - wheel_rise) * cg                     # the rail's deflection raises its top
        load_23 = np.maximum(approach, 0.0) / hertz                         # N^(2/3)
        normal = load_23 ** 1.5
        spin = V / r_nom + pitch_d
        # slip of the wheel's material point at (0, lever, -radius) over the rail, track frame
        v_x = V * (1 - radius / r_nom) + (x_d - pitch_d * radius - yaw_d * lever)
        v_y = (y_d + roll_d * radius) - V * radius / r_nom * yaw - Ud[..., None]
        v_z = (z_d + roll_d * lever) - w_rail_dot[..., None]
        xi_x = v_x / V
        xi_y = (v_y * cg + s * v_z * sg) / V
        xi_spin = (yaw_d * cg - s * spin * sg) / V
        kappa, mu = p["creep_reduction_factor"], p["wheel_rail_friction_coefficient"]
        f_x = -kappa * c11 * load_23 * xi_x
        f_y = -kappa * (c22 * load_23 * xi_y + c23 * normal * xi_spin)
        ratio = she_ratio(np.sqrt(f_x ** 2 + f_y ** 2 + TINY_FORCE ** 2) / (mu * normal + TINY_LOAD))
        t_x, t_y = f_x * ratio, f_y * ratio
        F_x = t_x
        F_y = -s * normal * sg + t_y * cg                                     # in the track plane
        F_z = normal * cg + s * t_y * sg
        F_y, F_z = F_y - theta * F_z, F_z + theta * F_y                       # turned into the track frame
        # on the wheelset: J(r)' F at r = (0, lever, -radius), the lever held (material point)
        r_y, r_z = lever, -radius
        QW = np.stack([F_x, F_y, F_z, F_z * r_y - F_y * r_z, F_x * r_z, -F_x * r_y], axis=-1).sum((1, 2))
        Q[self.i_whl] += QW
        F_y, F_z = F_y.sum(-1), F_z.sum(-1)                                   # each wheel's two zones
        Q[self.i_rail] -= F_z.T @ psi_w                                      # (2 rails, modes)
        Q[self.i_head] -= F_y                                                # the rail head under each wheel

    def _suspension(self, q, v, Q):
        c = self.coupled
        G = self.G
        stretch = G @ q[c]
        rate = G @ v[c]
        tension = self.f0_el + self.k_el * stretch + self.c_el * rate
        Q[c] -= G.T @ tension
        # geometric potential of the preloads: V = sum w u2(r, rotations), Q = -dV/d rotations
        grad = self.geo_w[:, None] * rise_gradient(self.geo_r, q[self.geo_rot])
        np.add.at(Q, self.geo_rot, -grad)
        # lateral bump stops, on the car body over each frame
        travel = self.stop_rows @ q[c]
        gap, k_b = self.p["lateral_bump_stop_clearance"], self.p["lateral_bump_stop_stiffness"]
        on_body = -k_b * (np.maximum(travel - gap, 0.0) - np.maximum(-travel - gap, 0.0))
        Q[c] += self.stop_rows.T @ on_body

    def _motors(self, q, v, t, Q):
        p = self.p
        W, Wd = q[self.i_whl], v[self.i_whl]
        R, Rd = q[self.i_rot], v[self.i_rot]
        Hh, Hd = q[self.i_hou], v[self.i_hou]
        QR, QH, QW = np.zeros((4, 5)), np.zeros((4, 5)), np.zeros((4, 6))
        sig = self.sigma
        xr, zr, rr, pr, yr = R.T
        xrd, zrd, rrd, prd, yrd = Rd.T
        xh, zh, rh, ph, yh = Hh.T
        xhd, zhd, rhd, phd, yhd = Hd.T

        def housing_axis(x, z, roll, pitch, yaw, ry):
            """Motion (x, z) of the housing's motor-axis point at axial offset ry from its CoM."""
            return (x[:, None] + pitch[:, None] * self.hoz - yaw[:, None] * ry,
                    z[:, None] + roll[:, None] * ry - pitch[:, None] * (sig * self.hox)[:, None])

        def load_housing(f_x, f_z, ry):
            """-F (f of shape (4, k)) at the housing axis points at axial offsets ry."""
            QH[:, 0] -= f_x.sum(1)
            QH[:, 1] -= f_z.sum(1)
            QH[:, 2] -= (f_z * ry).sum(1)
            QH[:, 3] += (-f_x * self.hoz + f_z * (sig * self.hox)[:, None]).sum(1)
            QH[:, 4] += (f_x * ry).sum(1)

        # bearings
        ryb = self.ry_rot_b[None, :]
        hx, hz = housing_axis(xh, zh, rh, ph, yh, self.ry_hou_b[None, :])
        hxd, hzd = housing_axis(xhd, zhd, rhd, phd, yhd, self.ry_hou_b[None, :])
        d_x = xr[:, None] - yr[:, None] * ryb - hx
        d_z = zr[:, None] + rr[:, None] * ryb - hz
        v_x = xrd[:, None] - yrd[:, None] * ryb - hxd
        v_z = zrd[:, None] + rrd[:, None] * ryb - hzd
        fb_x, fb_z = self._bearings(d_x, d_z, v_x, v_z, t)
        QR[:, 0] += fb_x.sum(1)
        QR[:, 1] += fb_z.sum(1)
        QR[:, 2] += (fb_z * ryb).sum(1)
        QR[:, 4] -= (fb_x * ryb).sum(1)
        load_housing(fb_x, fb_z, self.ry_hou_b[None, :])

        # mesh: pinion minus the gear centre (the axle point (0, y_g, 0): (-u_x, u_z) in the motor frame)
        y_g = self.y_gear
        gear_x, gear_z = W[:, 0] - W[:, 5] * y_g, W[:, 2] + W[:, 3] * y_g
        gear_xd, gear_zd = Wd[:, 0] - Wd[:, 5] * y_g, Wd[:, 2] + Wd[:, 3] * y_g
        pin_x, pin_z = xr - yr * self.ry_pin, zr + rr * self.ry_pin
        pin_xd, pin_zd = xrd - yrd * self.ry_pin, zrd + rrd * self.ry_pin
        f_mesh, fm_x, fm_z = self._mesh(sig * (pin_x + gear_x), sig * (pin_z - gear_z), sig * (pin_xd + gear_xd),
                                        sig * (pin_zd - gear_zd), self.R_p * pr - self.R_g * W[:, 4],
                                        self.R_p * prd - self.R_g * Wd[:, 4], t)
        fm_x, fm_z = sig * fm_x, sig * fm_z                               # on the pinion, motor frame
        QR[:, 0] += fm_x
        QR[:, 1] += fm_z
        QR[:, 2] += fm_z * self.ry_pin
        QR[:, 4] -= fm_x * self.ry_pin
        QR[:, 3] -= f_mesh * self.R_p
        # the reaction -F_m on the gear at (0, y_g, 0), vehicle frame (x = -x_m): (fm_x, 0, -fm_z)
        QW[:, 0] += fm_x
        QW[:, 2] -= fm_z
        QW[:, 3] -= fm_z * y_g
        QW[:, 5] -= fm_x * y_g
        QW[:, 4] += f_mesh * self.R_g

        # air-gap forces at the core
        ryc = np.array([[self.ry_hou_core]])
        cx, cz = housing_axis(xh, zh, rh, ph, yh, ryc)
        dc_x, dc_z = xr - cx[:, 0], zr - cz[:, 0]
        psi = self.omega * t + p["rotor_unbalance_phase"] + pr
        e_x = dc_x + p["rotor_initial_eccentricity"] * np.sin(psi)
        e_z = dc_z + p["rotor_initial_eccentricity"] * np.cos(psi)
        gain = p["rotor_mass"] * self.omega ** 2
        QR[:, 0] += gain * e_x
        QR[:, 1] += gain * e_z
        u_x, u_z = self._ump(e_x, e_z, t)
        r_x, r_z = self._rub(e_x, e_z)
        a_x, a_z = u_x + r_x, u_z + r_z
        QR[:, 0] += a_x
        QR[:, 1] += a_z
        load_housing(a_x[:, None], a_z[:, None], ryc)

        # gyroscopic moments of the rotors
        j_omega = p["rotor_polar_inertia"] * self.omega
        QR[:, 2] += j_omega * yrd
        QR[:, 4] -= j_omega * rrd

        Q[self.i_rot] += QR
        Q[self.i_hou] += QH
        Q[self.i_whl] += QW

    def _track(self, q, v, Q):
        p = self.p
        Qr, Qrd = q[self.i_rail], v[self.i_rail]
        Q_rail = -(self.rail_k * Qr + self.rail_c * Qrd)
        S, Sd = q[self.i_slp_z], v[self.i_slp_z]
        Sr, Srd = q[self.i_slp_r], v[self.i_slp_r]
        Bl, Bld = q[self.i_bal], v[self.i_bal]
        seat_r = S[None, :] + RAIL_SIGN[:, None] * self.b_rail * Sr[None, :]          # (2, sleepers)
        seat_rd = Sd[None, :] + RAIL_SIGN[:, None] * self.b_rail * Srd[None, :]
        pad = p["rail_pad_stiffness"] * (Qr @ self.sleeper_shapes.T - seat_r) \
            + p["rail_pad_damping"] * (Qrd @ self.sleeper_shapes.T - seat_rd)
        bal = p["ballast_stiffness"] * (seat_r - Bl) + p["ballast_damping"] * (seat_rd - Bld)
        sub = p["subgrade_stiffness"] * Bl + p["subgrade_damping"] * Bld
        stretch = np.concatenate((Bl[:, 1:], Bl[:, :1]), axis=1) - Bl      # block i+1 minus block i (ring)
        stretch_d = np.concatenate((Bld[:, 1:], Bld[:, :1]), axis=1) - Bld
        shear = p["ballast_shear_stiffness"] * stretch + p["ballast_shear_damping"] * stretch_d
        Q_rail -= pad @ self.sleeper_shapes
        Q[self.i_rail] += Q_rail
        Q[self.i_slp_z] += (pad - bal).sum(0)
        Q[self.i_slp_r] += (RAIL_SIGN[:, None] * self.b_rail * (pad - bal)).sum(0)
        Q[self.i_bal] += bal - sub + shear - np.concatenate((shear[:, -1:], shear[:, :-1]), axis=1)
        # the moving lateral track: each rail head on its spring-damper to the ground
        Q[self.i_head] -= p["rail_lateral_stiffness"] * q[self.i_head] + p["rail_lateral_damping"] * v[self.i_head]

    def generalized_forces(self, q, v, t):
        Q = self.constant_force.copy()
        # wheelset gyroscopic moments: +J Omega psi_dot on the roll, -J Omega phi_dot on the yaw
        Wd = v[self.i_whl]
        momentum = self.p["wheelset_polar_inertia"] * (self.V / self.r_w + Wd[:, 4])
        Q[self.i_whl[:, 3]] += momentum * Wd[:, 5]
        Q[self.i_whl[:, 5]] -= momentum * Wd[:, 3]
        self._suspension(q, v, Q)
        self._motors(q, v, t, Q)
        self._wheel_rail(q, v, t, Q)
        self._track(q, v, Q)
        return Q

    def acceleration(self, q, v, t):
        return self.generalized_forces(np.asarray(q, float), np.asarray(v, float), float(t)) * self.inv_mass

    def rhs(self, t, y):
        """First-order form for scipy.integrate.solve_ivp: y = [q; q_dot] -> [q_dot; q_ddot]."""
        n = self.n
        return np.concatenate((y[n:], self.generalized_forces(y[:n], y[n:], float(t)) * self.inv_mass))


def _parameter_names(params) -> list[str]:
    if hasattr(params, "keys"):
        return list(params.keys())
    return [p["name"] for p in manifest()["parameters"]]


def parameters_from(params, names=None) -> dict:
    """A plain {name: SI float} of the manifest's parameters from any mapping with [] (e.g. runtime.Parameters)."""
    names = names or [p["name"] for p in manifest()["parameters"]]
    return {n: float(params[n]) for n in names}
