"""Independent plain-numpy equations of motion of the ``bogie_rig`` variant on coned wheels and knife-edge rails.

A reference implementation for tests, written by hand from the model description (docs/model/vehicle.md,
docs/model/wheel-rail.md#spatial-contact) *without importing* ``symbolic/``, ``runtime/`` or CasADi. Where the
symbolic model obtains generalized forces from virtual work, this module writes each force's point Jacobian
out as a matrix (small rotations: u = u_cm + theta x r), so agreement with the generated code checks the
derivation, the table reading and the assembly.

Bodies (x forward, y left, z up): the bogie frame and wheelsets 1 (leading, x = +l_t) and 2, each with x, y, z,
roll, pitch, yaw (a wheelset's pitch is its spin deviation from V t / R_w); the car body is held. Contact
geometry of cones (conicity lambda) on knife-edge rails at y = +-b: rolling radius R_w + s lambda y, contact angle
atan(lambda), contact points fixed at +-b, rigid-contact roll lambda y / (b - R_w lambda), height 0; a roll
phi lifts a wheel's contact point by its lever l and moves its bottom by R phi across the knife edge, along the
cone, so the wheel rises by (l - s r lambda) phi.
"""
from __future__ import annotations

import math

import numpy as np

DOFS = ("x", "y", "z", "roll", "pitch", "yaw")
BODIES = ("bogie_1", "wheelset_1", "wheelset_2")
SIDES = {"left": 1, "right": -1}
TINY_FORCE = 1e-3  # N, as the model's smoothing of |F'| at zero creepage
TINY_LOAD = 1e-6  # N, as the model's guard of beta at lost contact


def state_names() -> list[str]:
    return [f"{b}_{d}" for b in BODIES for d in DOFS]


def point_jacobian(r) -> np.ndarray:
    """d u / d (x, y, z, roll, pitch, yaw) of the body point at r: u = u_cm + theta x r."""
    r_x, r_y, r_z = r
    return np.array([[1.0, 0, 0, 0, r_z, -r_y],
                     [0, 1.0, 0, -r_z, 0, r_x],
                     [0, 0, 1.0, r_y, -r_x, 0]])


def rise_gradient(r, rotations) -> np.ndarray:
    """d u2_z / d (roll, pitch, yaw) of the second-order rise u2_z = (1/2) e_z . [theta]x^2 r of a body point."""
    r_x, r_y, r_z = r
    phi, theta, psi = rotations
    return np.array([psi * r_x / 2 - phi * r_z, psi * r_y / 2 - theta * r_z, (phi * r_x + theta * r_y) / 2])


def she_ratio(beta: float) -> float:
    """Shen-Hedrick-Elkins eps(beta) / beta."""
    return 1 - beta / 3 + beta ** 2 / 27 if beta < 3 else 1 / beta


class NumpyBogie:
    """q_ddot(q, q_dot) of the bogie rig; ``p`` a dict of SI parameter values; the cones' ``conicity``,
    ``hertz_constant`` and creep factors (c11, c22, c23) as the model's conical contact table."""

    def __init__(self, p: dict, conicity: float, hertz_constant: float, creep_factors: tuple):
        self.p, self.lam, self.g_hertz, self.c = dict(p), conicity, hertz_constant, creep_factors
        m_t, m_w = p["bogie_mass"], p["wheelset_mass"]
        frame = [m_t, m_t, m_t, p["bogie_roll_inertia"], p["bogie_pitch_inertia"], p["bogie_yaw_inertia"]]
        axle = [m_w, m_w, m_w, p["wheelset_roll_inertia"], p["wheelset_polar_inertia"], p["wheelset_yaw_inertia"]]
        self.mass = np.array(frame + axle + axle)
        self.elements = self._elements()

    # --- suspension: (body a or None, r_a, body b or None, r_b, axis, k, c, preload) -----------------
    def _elements(self) -> list:
        p, g = self.p, self.p["gravitational_acceleration"]
        r_w, h_b = p["wheel_radius"], p["bogie_cog_height"]
        box_load = (p["carbody_mass"] * g / 2 + p["bogie_mass"] * g) / 4
        out = []
        for k, x_axle in ((1, p["wheelbase_half_distance"]), (2, -p["wheelbase_half_distance"])):
            for s in SIDES.values():
                box, seat = (0.0, s * p["primary_lateral_half_distance"], 0.0), \
                    (x_axle, s * p["primary_lateral_half_distance"], r_w - h_b)
                out += [(k, box, 0, seat, 2, p["primary_vertical_stiffness"], p["primary_vertical_damping"],
                         -box_load),
                        (k, box, 0, seat, 1, p["primary_lateral_stiffness"], p["primary_lateral_damping"], 0.0),
                        (k, box, 0, seat, 0, p["primary_longitudinal_stiffness"],
                         p["primary_longitudinal_damping"], 0.0)]
        h = p["secondary_spring_height"] - h_b
        for s in SIDES.values():
            spring = (0.0, s * p["secondary_lateral_half_distance"], h)
            out += [(0, spring, None, None, 2, p["secondary_vertical_stiffness"], p["secondary_vertical_damping"],
                     -p["carbody_mass"] * g / 4),
                    (0, spring, None, None, 1, p["secondary_shear_stiffness"], 0.0, 0.0),
                    (0, spring, None, None, 0, p["secondary_shear_stiffness"], 0.0, 0.0),
                    (0, (0.0, s * p["yaw_damper_lateral_half_distance"], h), None, None, 0, 0.0,
                     p["yaw_damper_damping"], 0.0)]
        out += [(0, (0.0, 0.0, h), None, None, 1, 0.0, p["secondary_lateral_damping"], 0.0),
                (0, (0.0, 0.0, p["traction_link_height"] - h_b), None, None, 0, p["traction_link_stiffness"],
                 p["traction_link_damping"], 0.0)]
        return out

    def _suspension(self, q, v, force) -> None:
        for a, r_a, b, r_b, axis, k, c, preload in self.elements:
            ja, jb = point_jacobian(r_a)[axis], (point_jacobian(r_b)[axis] if b is not None else None)
            ia = slice(6 * a, 6 * a + 6)
            stretch = -ja @ q[ia]
            rate = -ja @ v[ia]
            if b is not None:
                ib = slice(6 * b, 6 * b + 6)
                stretch += jb @ q[ib]
                rate += jb @ v[ib]
                force[ib] -= (preload + k * stretch + c * rate) * jb
                force[6 * b + 3:6 * b + 6] -= preload * rise_gradient(r_b, q[6 * b + 3:6 * b + 6])
            force[ia] += (preload + k * stretch + c * rate) * ja
            # the preload's work on the ends' second-order rise as the bodies tilt (geometric stiffness)
            force[6 * a + 3:6 * a + 6] += preload * rise_gradient(r_a, q[6 * a + 3:6 * a + 6])

    def _bump_stop(self, q, force) -> None:
        p = self.p
        j = point_jacobian((0.0, 0.0, p["secondary_spring_height"] - p["bogie_cog_height"]))[1]
        travel = -j @ q[0:6]  # the held car body over the frame
        clearance, k = p["lateral_bump_stop_clearance"], p["lateral_bump_stop_stiffness"]
        on_body = -k * (max(travel - clearance, 0.0) - max(-travel - clearance, 0.0))
        force[0:6] -= on_body * j

    # --- wheel-rail contact on the cones ----------------------------------------------------------------
    def _contact(self, qw, vw) -> np.ndarray:
        """Generalized forces of both wheels' contacts on one wheelset (its six coordinates)."""
        p, lam = self.p, self.lam
        speed, r_nom, b = p["running_speed"], p["wheel_radius"], p["rail_lateral_half_distance"]
        x, y, z, roll, pitch, yaw = qw
        x_d, y_d, z_d, roll_d, pitch_d, yaw_d = vw
        gamma = math.atan(lam)
        sg, cg = math.sin(gamma), math.cos(gamma)
        c11, c22, c23 = self.c
        kappa, mu = p["creep_reduction_factor"], p["wheel_rail_friction_coefficient"]
        spin = speed / r_nom + pitch_d
        out = np.zeros(6)
        for s in SIDES.values():
            radius = r_nom + s * lam * y
            lever = s * b - y
            r = (0.0, lever, -radius)
            # a roll lifts the point by its lever and moves the wheel's bottom by r phi along the cone
            roll_lever = lever - s * radius * lam
            approach = -(z + roll_lever * (roll - lam * y / (b - r_nom * lam))) * cg
            load_23 = max(approach, 0.0) / self.g_hertz
            normal = load_23 ** 1.5
            point_rate = point_jacobian(r) @ vw
            slip = (speed * (1 - radius / r_nom) + point_rate[0],
                    point_rate[1] - speed * radius / r_nom * yaw, point_rate[2])
            xi_x = slip[0] / speed
            xi_y = (slip[1] * cg + s * slip[2] * sg) / speed
            spin_creep = (yaw_d * cg - s * spin * sg) / speed
            f_x = -kappa * c11 * load_23 * xi_x
            f_y = -kappa * (c22 * load_23 * xi_y + c23 * normal * spin_creep)
            ratio = she_ratio(math.sqrt(f_x ** 2 + f_y ** 2 + TINY_FORCE ** 2) / (mu * normal + TINY_LOAD))
            t_x, t_y = f_x * ratio, f_y * ratio
            force = np.array([t_x, -s * normal * sg + t_y * cg, normal * cg + s * t_y * sg])
            out += point_jacobian(r).T @ force
        return out

    def acceleration(self, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        p = self.p
        force = np.zeros(18)
        force[[2, 8, 14]] -= self.mass[[2, 8, 14]] * p["gravitational_acceleration"]
        self._suspension(q, v, force)
        self._bump_stop(q, force)
        for k in (1, 2):
            i = slice(6 * k, 6 * k + 6)
            force[i] += self._contact(q[i], v[i])
            spin = p["running_speed"] / p["wheel_radius"] + v[6 * k + 4]
            momentum = p["wheelset_polar_inertia"] * spin  # gyroscopic: I_y Omega psi_dot, -I_y Omega phi_dot
            force[6 * k + 3] += momentum * v[6 * k + 5]
            force[6 * k + 5] -= momentum * v[6 * k + 3]
        return force / self.mass

    def state_matrix(self, q: np.ndarray, v: np.ndarray, cyclic: list[int], steps=(1e-8, 1e-7)) -> np.ndarray:
        """A of x_dot = A x about (q, v), the cyclic positions left out, by central differences (steps for
        positions and rates; the error is O(h^2) of the smooth contact law)."""
        n = len(q)
        kept = [i for i in range(n) if i not in cyclic]
        d_q, d_v = np.zeros((n, n)), np.zeros((n, n))
        for i in range(n):
            e = np.zeros(n)
            e[i] = steps[0]
            d_q[:, i] = (self.acceleration(q + e, v) - self.acceleration(q - e, v)) / (2 * steps[0])
            e[i] = steps[1]
            d_v[:, i] = (self.acceleration(q, v + e) - self.acceleration(q, v - e)) / (2 * steps[1])
        m = len(kept)
        a = np.zeros((m + n, m + n))
        a[:m, m + np.array(kept)] = np.eye(m)
        a[m:, :m] = d_q[:, kept]
        a[m:, m:] = d_v
        return a
