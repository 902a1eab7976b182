/* tmdyn generated model: motor_rig_rigid
 * Traction motor on a test rig, rigid rotor, shaft and bearing rings (the paper's RM)
 * symbolic source digest 59ec9ae8f00003dba8c2fcf2f9b0c1c09de30b4fb841b404e8fe684625981141, CasADi 3.8.2
 *
 * states q (in order):
 *     0 rotor_x [m]
 *     1 rotor_z [m]
 *     2 rotor_roll [rad]
 *     3 rotor_yaw [rad]
 *     4 housing_x [m]
 *     5 housing_z [m]
 *     6 housing_roll [rad]
 *     7 housing_pitch [rad]
 *     8 housing_yaw [rad]
 *     9 gear_pitch [rad]
 * parameters (in order):
 *     0 rotor_mass [kg]
 *     1 rotor_polar_inertia [kg*m^2]
 *     2 rotor_transverse_inertia [kg*m^2]
 *     3 rotor_speed [rad/s]
 *     4 bearing_span [m]
 *     5 rotor_core_position [m]
 *     6 pinion_overhang [m]
 *     7 rotor_initial_eccentricity [m]
 *     8 rotor_unbalance_phase [rad]
 *     9 air_gap [m]
 *    10 rotor_radius [m]
 *    11 rotor_core_length [m]
 *    12 mmf_amplitude [A]
 *    13 mmf_phase [rad]
 *    14 vacuum_permeability [H/m]
 *    15 rub_contact_stiffness [N/m]
 *    16 rub_friction_coefficient [1]
 *    17 housing_mass [kg]
 *    18 housing_roll_inertia [kg*m^2]
 *    19 housing_pitch_inertia [kg*m^2]
 *    20 housing_yaw_inertia [kg*m^2]
 *    21 housing_axis_offset_x [m]
 *    22 housing_axis_offset_z [m]
 *    23 housing_axial_position [m]
 *    24 mount_stiffness_x [N/m]
 *    25 mount_stiffness_z [N/m]
 *    26 mount_stiffness_roll [N*m/rad]
 *    27 mount_stiffness_pitch [N*m/rad]
 *    28 mount_stiffness_yaw [N*m/rad]
 *    29 mount_damping_x [N*s/m]
 *    30 mount_damping_z [N*s/m]
 *    31 mount_damping_roll [N*m*s/rad]
 *    32 mount_damping_pitch [N*m*s/rad]
 *    33 mount_damping_yaw [N*m*s/rad]
 *    34 bearing_radial_clearance_ndb [m]
 *    35 roller_diameter_ndb [m]
 *    36 pitch_diameter_ndb [m]
 *    37 roller_effective_length_ndb [m]
 *    38 roller_mass_ndb [kg]
 *    39 bearing_damping_ndb [N*s/m]
 *    40 bearing_radial_clearance_db [m]
 *    41 roller_diameter_db [m]
 *    42 pitch_diameter_db [m]
 *    43 roller_effective_length_db [m]
 *    44 roller_mass_db [kg]
 *    45 bearing_damping_db [N*s/m]
 *    46 palmgren_line_contact_coefficient [N/m^2]
 *    47 pinion_teeth [1]
 *    48 gear_teeth [1]
 *    49 pressure_angle [rad]
 *    50 pinion_base_radius [m]
 *    51 mesh_stiffness_single_pair [N/m]
 *    52 mesh_stiffness_double_pair [N/m]
 *    53 contact_ratio [1]
 *    54 mesh_damping [N*s/m]
 *    55 gear_half_backlash [m]
 *    56 motor_torque [N*m]
 *    57 mesh_phase [1]
 *    58 gear_polar_inertia [kg*m^2]
 *    59 gear_assembly_error [m]
 *    60 gear_profile_error_amplitude [m]
 *    61 gear_profile_error_phase [rad]
 *    62 gear_back_profile_error_amplitude [m]
 *    63 gear_back_profile_error_phase [rad]
 *    64 gravitational_acceleration [m/s^2]
 * outputs y (offset, size):
 *     0   1 bearing_force_x_ndb [N]
 *     1   1 bearing_force_z_ndb [N]
 *     2  14 roller_contact_force_ndb [N]
 *    16  14 roller_outer_contact_force_ndb [N]
 *    30  14 roller_azimuth_ndb [rad]
 *    44   1 bearing_force_x_db [N]
 *    45   1 bearing_force_z_db [N]
 *    46  14 roller_contact_force_db [N]
 *    60  14 roller_outer_contact_force_db [N]
 *    74  14 roller_azimuth_db [rad]
 *    88   1 mesh_force [N]
 *    89   1 mesh_stiffness [N/m]
 *    90   1 transmission_error [m]
 *    91   1 centrifugal_force_x [N]
 *    92   1 centrifugal_force_z [N]
 *    93   1 rotor_eccentricity_x [m]
 *    94   1 rotor_eccentricity_z [m]
 *    95   1 rotor_eccentricity [m]
 *    96   1 air_gap_margin [m]
 *    97   1 gravity_torque [N*m]
 *    98   1 ump_force_x [N]
 *    99   1 ump_force_z [N]
 *   100   1 ump_coefficient_f1 [N]
 *   101   1 ump_coefficient_f3c [N]
 *   102   1 ump_coefficient_f3s [N]
 *   103   1 ump_coefficient_f4c [N]
 *   104   1 ump_coefficient_f4s [N]
 *   105   1 rub_force_x [N]
 *   106   1 rub_force_z [N]
 *   107   1 rub_normal_force [N]
 *   108   1 pinion_displacement_x [m]
 *   109   1 pinion_displacement_z [m]
 *   110   1 bearing_ring_displacement_x_ndb [m]
 *   111   1 bearing_ring_displacement_z_ndb [m]
 *   112   1 bearing_ring_displacement_x_db [m]
 *   113   1 bearing_ring_displacement_z_db [m]
 * functions:
 *   bearing_forces(ring_displacement_x[1, 1], ring_displacement_z[1, 1], ring_velocity_x[1, 1], ring_velocity_z[1, 1], inner_ring_speed[1, 1], time[1, 1], radial_clearance[1, 1], roller_diameter[1, 1], pitch_diameter[1, 1], roller_length[1, 1], roller_mass[1, 1], damping[1, 1], palmgren_line_contact_coefficient[1, 1]) -> (force_x[1, 1], force_z[1, 1], roller_load[14, 1], roller_outer_load[14, 1], roller_azimuth[14, 1], potential_energy[1, 1])
 *       Cylindrical roller bearing, rigid rings: delta_j = X cos psi_j + Z sin psi_j - e/2, N_i = K max(delta_j, 0)^(10/9), N_o = N_i + m_r omega_c^2 d_m/2, F = -sum N_i (cos psi_j, sin psi_j) - c v (paper Eqs. 22-24; Harris & Kotzalas)
 *   centrifugal_force(rotor_stator_displacement_x[1, 1], rotor_stator_displacement_z[1, 1], rotor_angle[1, 1], rotor_mass[1, 1], rotor_speed[1, 1], rotor_initial_eccentricity[1, 1], air_gap[1, 1], gravitational_acceleration[1, 1]) -> (force_x[1, 1], force_z[1, 1], eccentricity_x[1, 1], eccentricity_z[1, 1], eccentricity[1, 1], air_gap_margin[1, 1], gravity_torque[1, 1], d_force_x_d_rotor_stator_displacement_x[1, 1], d_force_x_d_rotor_stator_displacement_z[1, 1], d_force_z_d_rotor_stator_displacement_x[1, 1], d_force_z_d_rotor_stator_displacement_z[1, 1])
 *       delta_rot = |(X_rm + e sin psi, Z_rm + e cos psi)|, F_c = M_rot omega^2 delta_rot along it (paper Eqs. 14-15); T_g = M g delta_rot sin psi (Eq. 16); with its force Jacobian
 *   film_thickness(roller_load[1, 1], inner_ring_speed[1, 1], roller_diameter[1, 1], pitch_diameter[1, 1], roller_length[1, 1], roller_mass[1, 1], bearing_youngs_modulus[1, 1], bearing_poisson_ratio[1, 1], lubricant_viscosity[1, 1], lubricant_pressure_viscosity[1, 1]) -> (film_thickness_inner[1, 1], film_thickness_outer[1, 1], entrainment_speed[1, 1])
 *       EHL central film thickness h_c = 3.533 l^0.13 R^0.43 alpha^0.54 (eta0 u)^0.7 / (E'^0.03 Q^0.13) (paper Eq. 12 = 4/3 Dowson-Higginson minimum), u = (d_m/4)(1 - gamma^2)|omega_i|; outer contact load N_i + m_r omega_c^2 d_m/2 (paper Eq. 22)
 *   mesh_force(pinion_displacement_x[1, 1], pinion_displacement_z[1, 1], pinion_velocity_x[1, 1], pinion_velocity_z[1, 1], rotational_transmission_error[1, 1], rotational_transmission_error_rate[1, 1], rotor_speed[1, 1], time[1, 1], series_compliance[1, 1], pinion_teeth[1, 1], pressure_angle[1, 1], mesh_stiffness_single_pair[1, 1], mesh_stiffness_double_pair[1, 1], contact_ratio[1, 1], mesh_damping[1, 1], gear_half_backlash[1, 1], mesh_phase[1, 1], gear_assembly_error[1, 1], gear_profile_error_amplitude[1, 1], gear_profile_error_phase[1, 1], gear_back_profile_error_amplitude[1, 1], gear_back_profile_error_phase[1, 1]) -> (mesh_force[1, 1], force_x[1, 1], force_z[1, 1], mesh_stiffness[1, 1], transmission_error[1, 1], potential_energy[1, 1], contact_stiffness[1, 1])
 *       Gear mesh, two flanks (paper Eq. 21, i = 1): forward approach s_f = s_rot + n_f.(r_p - r_g), n_f = (sin a, -cos a); back approach -(s_rot + n_b.(r_p - r_g)), n_b = (-sin a, -cos a); flank deflection max(approach - b0 - e(t), 0), e = e_a + e_p sin(omega_m t + phi); F = k_s d + C_m d_dot in contact, k_s = k(t)/(1 + k(t) c_s); mesh_force = F_f - F_b; force on pinion -F_f n_f + F_b n_b
 *   mesh_stiffness(time[1, 1], rotor_speed[1, 1], pinion_teeth[1, 1], mesh_phase[1, 1], mesh_stiffness_mean[1, 1], mesh_stiffness_cos_1[1, 1], mesh_stiffness_cos_2[1, 1], mesh_stiffness_cos_3[1, 1], mesh_stiffness_cos_4[1, 1], mesh_stiffness_cos_5[1, 1], mesh_stiffness_cos_6[1, 1], mesh_stiffness_cos_7[1, 1], mesh_stiffness_cos_8[1, 1], mesh_stiffness_cos_9[1, 1], mesh_stiffness_cos_10[1, 1], mesh_stiffness_sin_1[1, 1], mesh_stiffness_sin_2[1, 1], mesh_stiffness_sin_3[1, 1], mesh_stiffness_sin_4[1, 1], mesh_stiffness_sin_5[1, 1], mesh_stiffness_sin_6[1, 1], mesh_stiffness_sin_7[1, 1], mesh_stiffness_sin_8[1, 1], mesh_stiffness_sin_9[1, 1], mesh_stiffness_sin_10[1, 1]) -> (mesh_stiffness[1, 1])
 *       k(t) = k0 + sum_(n=1..10) a_n cos(2 pi n phi) + b_n sin(2 pi n phi), phi = z_p omega t / (2 pi) + mesh_phase; coefficients from the potential-energy mesh cycle
 *   roller_stiffness(roller_load[1, 1], inner_ring_speed[1, 1], roller_diameter[1, 1], pitch_diameter[1, 1], roller_length[1, 1], roller_mass[1, 1], bearing_youngs_modulus[1, 1], bearing_poisson_ratio[1, 1], roller_shear_form_factor[1, 1], palmgren_line_contact_coefficient[1, 1], lubricant_viscosity[1, 1], lubricant_pressure_viscosity[1, 1]) -> (contact_stiffness[1, 1], film_stiffness[1, 1], roller_body_stiffness[1, 1], equivalent_stiffness[1, 1], hertz_half_width_inner[1, 1], hertz_half_width_outer[1, 1])
 *       Per-roller stiffness of the elastic bearing: K_er = (1/K_dr + 1/K_cr + 1/K_cf)^-1 (paper Eq. 13), K_cr tangent Palmgren (10/9) K delta^(1/9) per contact, K_cf = Q/(0.13 h_c) per film (paper Eq. 12), K_dr = 8 G l/(pi zeta) (paper Eq. 6); outer contact carries N_i + m_r omega_c^2 d_m/2 (Eq. 22); Hertz b = sqrt(8 Q R_x/(pi l E'))
 *   rub_force(eccentricity_x[1, 1], eccentricity_z[1, 1], rotor_speed[1, 1], air_gap[1, 1], rub_contact_stiffness[1, 1], rub_friction_coefficient[1, 1]) -> (force_x[1, 1], force_z[1, 1], normal_force[1, 1], d_force_x_d_eccentricity_x[1, 1], d_force_x_d_eccentricity_z[1, 1], d_force_z_d_eccentricity_x[1, 1], d_force_z_d_eccentricity_z[1, 1])
 *       F_imp = K_rm max(delta_rot - delta0, 0) against the eccentricity direction n, F_rub = mu_rm F_imp along -sign(omega) (y x n), opposing the surface slip (paper Eqs. 19-20); with its force Jacobian
 *   shaft_deflection(rotor_load_x[1, 1], rotor_load_z[1, 1], mesh_load_x[1, 1], mesh_load_z[1, 1], rotor_core_position[1, 1], bearing_span[1, 1], pinion_overhang[1, 1], shaft_diameter[1, 1], shaft_youngs_modulus[1, 1]) -> (rotor_deflection_x[1, 1], rotor_deflection_z[1, 1], pinion_deflection_x[1, 1], pinion_deflection_z[1, 1], bearing_reaction_x_ndb[1, 1], bearing_reaction_x_db[1, 1], bearing_reaction_z_ndb[1, 1], bearing_reaction_z_db[1, 1])
 *       Elastic shaft, simply supported at the NDB (y = 0) and DB (y = L1), pinion on the overhang: per plane w_r = alpha_rr F_r + alpha_rm F_m, w_p = alpha_mr F_r + alpha_mm F_m with alpha_rr = a^2 (L1-a)^2/(3EI L1), alpha_mm = c^2 (L1+c)/(3EI), alpha_rm = alpha_mr = -a c (L1^2-a^2)/(6EI L1), I = pi d^4/64, derived from EI w'' = M(y); bearing forces on the shaft -[F_r (L1-a) - F_m c]/L1 (NDB), -[F_r a + F_m (L1+c)]/L1 (DB) (paper Eqs. 1-3; Roark Table 8.1, Gere App. G)
 *   ump(eccentricity_x[1, 1], eccentricity_z[1, 1], time[1, 1], rotor_speed[1, 1], air_gap[1, 1], rotor_radius[1, 1], rotor_core_length[1, 1], mmf_amplitude[1, 1], mmf_phase[1, 1], vacuum_permeability[1, 1]) -> (force_x[1, 1], force_z[1, 1], f1[1, 1], f3c[1, 1], f3s[1, 1], f4c[1, 1], f4s[1, 1], d_force_x_d_eccentricity_x[1, 1], d_force_x_d_eccentricity_z[1, 1], d_force_z_d_eccentricity_x[1, 1], d_force_z_d_eccentricity_z[1, 1])
 *       UMP of a 2-pole-pair motor, paper Eqs. 17-18 (force_z = Eq. 17, force_x = Eq. 18, gamma from +z towards +x), f1 = pi R L F_j^2 C_1/(4 mu0), f3/f4 = pi R L F_j^2 C_3/C_5 (cos 2phi, sin 2phi)/(8 mu0), C_k from the permeance series truncated at N = 10, omega_e = p omega_rot (Guo, Chu & Chen 2002); with its force Jacobian
 *   acceleration(q[10, 1], q_dot[10, 1], time[1, 1], parameters[65, 1]) -> (q_ddot[10, 1])
 *       q_ddot = M^-1 Q(q, q_dot, time, parameters): the equations of motion
 *   outputs(q[10, 1], q_dot[10, 1], time[1, 1], parameters[65, 1]) -> (y[114, 1])
 *       y(q, q_dot, time, parameters): stacked outputs, layout in manifest 'outputs'
 *   step_zhai(carry[31, 1], dt[1, 1], parameters[65, 1]) -> (carry_next[31, 1])
 *       One step of Zhai's explicit two-step method on carry [q; q_dot; a_prev; step_count]
 *   step_rk4(carry[31, 1], dt[1, 1], parameters[65, 1]) -> (carry_next[31, 1])
 *       One classical Runge-Kutta step on carry [q; q_dot; a_prev; step_count]
 *   chunk_zhai_1(carry[31, 1], dt[1, 1], parameters[65, 1]) -> (carry_end[31, 1], samples[135, 50])
 *       50 samples of 1 zhai steps each
 *   chunk_rk4_1(carry[31, 1], dt[1, 1], parameters[65, 1]) -> (carry_end[31, 1], samples[135, 50])
 *       50 samples of 1 rk4 steps each
 *   chunk_<method>_<d> for every d in the manifest: same signature as chunk_<method>_1
 *   not compiled (serialized only): mechanical_energy, steady_velocity, excitation_positions; derived at load time: acceleration_jacobian
 */
/* This file was automatically generated by CasADi 3.8.2.
 *  It consists of: 
 *   1) content generated by CasADi runtime: not copyrighted
 *   2) template code copied from CasADi source: permissively licensed (MIT-0)
 *   3) user code: owned by the user
 *
 */
#ifdef __cplusplus
extern "C" {
#endif

/* How to prefix internal symbols */
#ifdef CASADI_CODEGEN_PREFIX
  #define CASADI_NAMESPACE_CONCAT(NS, ID) _CASADI_NAMESPACE_CONCAT(NS, ID)
  #define _CASADI_NAMESPACE_CONCAT(NS, ID) NS ## ID
  #define CASADI_PREFIX(ID) CASADI_NAMESPACE_CONCAT(CODEGEN_PREFIX, ID)
#else
  #define CASADI_PREFIX(ID) motor_rig_rigid_ ## ID
#endif

#include <math.h>

#ifndef casadi_real
#define casadi_real double
#endif

#ifndef casadi_int
#define casadi_int long long int
#endif

/* Add prefix to internal symbols */
#define casadi_copy CASADI_PREFIX(copy)
#define casadi_f0 CASADI_PREFIX(f0)
#define casadi_f1 CASADI_PREFIX(f1)
#define casadi_f10 CASADI_PREFIX(f10)
#define casadi_f100 CASADI_PREFIX(f100)
#define casadi_f101 CASADI_PREFIX(f101)
#define casadi_f102 CASADI_PREFIX(f102)
#define casadi_f103 CASADI_PREFIX(f103)
#define casadi_f104 CASADI_PREFIX(f104)
#define casadi_f105 CASADI_PREFIX(f105)
#define casadi_f106 CASADI_PREFIX(f106)
#define casadi_f107 CASADI_PREFIX(f107)
#define casadi_f108 CASADI_PREFIX(f108)
#define casadi_f109 CASADI_PREFIX(f109)
#define casadi_f11 CASADI_PREFIX(f11)
#define casadi_f110 CASADI_PREFIX(f110)
#define casadi_f111 CASADI_PREFIX(f111)
#define casadi_f112 CASADI_PREFIX(f112)
#define casadi_f113 CASADI_PREFIX(f113)
#define casadi_f114 CASADI_PREFIX(f114)
#define casadi_f115 CASADI_PREFIX(f115)
#define casadi_f116 CASADI_PREFIX(f116)
#define casadi_f117 CASADI_PREFIX(f117)
#define casadi_f118 CASADI_PREFIX(f118)
#define casadi_f119 CASADI_PREFIX(f119)
#define casadi_f12 CASADI_PREFIX(f12)
#define casadi_f120 CASADI_PREFIX(f120)
#define casadi_f13 CASADI_PREFIX(f13)
#define casadi_f14 CASADI_PREFIX(f14)
#define casadi_f15 CASADI_PREFIX(f15)
#define casadi_f16 CASADI_PREFIX(f16)
#define casadi_f17 CASADI_PREFIX(f17)
#define casadi_f18 CASADI_PREFIX(f18)
#define casadi_f19 CASADI_PREFIX(f19)
#define casadi_f2 CASADI_PREFIX(f2)
#define casadi_f20 CASADI_PREFIX(f20)
#define casadi_f21 CASADI_PREFIX(f21)
#define casadi_f22 CASADI_PREFIX(f22)
#define casadi_f23 CASADI_PREFIX(f23)
#define casadi_f24 CASADI_PREFIX(f24)
#define casadi_f25 CASADI_PREFIX(f25)
#define casadi_f26 CASADI_PREFIX(f26)
#define casadi_f27 CASADI_PREFIX(f27)
#define casadi_f28 CASADI_PREFIX(f28)
#define casadi_f29 CASADI_PREFIX(f29)
#define casadi_f3 CASADI_PREFIX(f3)
#define casadi_f30 CASADI_PREFIX(f30)
#define casadi_f31 CASADI_PREFIX(f31)
#define casadi_f32 CASADI_PREFIX(f32)
#define casadi_f33 CASADI_PREFIX(f33)
#define casadi_f34 CASADI_PREFIX(f34)
#define casadi_f35 CASADI_PREFIX(f35)
#define casadi_f36 CASADI_PREFIX(f36)
#define casadi_f37 CASADI_PREFIX(f37)
#define casadi_f38 CASADI_PREFIX(f38)
#define casadi_f39 CASADI_PREFIX(f39)
#define casadi_f4 CASADI_PREFIX(f4)
#define casadi_f40 CASADI_PREFIX(f40)
#define casadi_f41 CASADI_PREFIX(f41)
#define casadi_f42 CASADI_PREFIX(f42)
#define casadi_f43 CASADI_PREFIX(f43)
#define casadi_f44 CASADI_PREFIX(f44)
#define casadi_f45 CASADI_PREFIX(f45)
#define casadi_f46 CASADI_PREFIX(f46)
#define casadi_f47 CASADI_PREFIX(f47)
#define casadi_f48 CASADI_PREFIX(f48)
#define casadi_f49 CASADI_PREFIX(f49)
#define casadi_f5 CASADI_PREFIX(f5)
#define casadi_f50 CASADI_PREFIX(f50)
#define casadi_f51 CASADI_PREFIX(f51)
#define casadi_f52 CASADI_PREFIX(f52)
#define casadi_f53 CASADI_PREFIX(f53)
#define casadi_f54 CASADI_PREFIX(f54)
#define casadi_f55 CASADI_PREFIX(f55)
#define casadi_f56 CASADI_PREFIX(f56)
#define casadi_f57 CASADI_PREFIX(f57)
#define casadi_f58 CASADI_PREFIX(f58)
#define casadi_f59 CASADI_PREFIX(f59)
#define casadi_f6 CASADI_PREFIX(f6)
#define casadi_f60 CASADI_PREFIX(f60)
#define casadi_f61 CASADI_PREFIX(f61)
#define casadi_f62 CASADI_PREFIX(f62)
#define casadi_f63 CASADI_PREFIX(f63)
#define casadi_f64 CASADI_PREFIX(f64)
#define casadi_f65 CASADI_PREFIX(f65)
#define casadi_f66 CASADI_PREFIX(f66)
#define casadi_f67 CASADI_PREFIX(f67)
#define casadi_f68 CASADI_PREFIX(f68)
#define casadi_f69 CASADI_PREFIX(f69)
#define casadi_f7 CASADI_PREFIX(f7)
#define casadi_f70 CASADI_PREFIX(f70)
#define casadi_f71 CASADI_PREFIX(f71)
#define casadi_f72 CASADI_PREFIX(f72)
#define casadi_f73 CASADI_PREFIX(f73)
#define casadi_f74 CASADI_PREFIX(f74)
#define casadi_f75 CASADI_PREFIX(f75)
#define casadi_f76 CASADI_PREFIX(f76)
#define casadi_f77 CASADI_PREFIX(f77)
#define casadi_f78 CASADI_PREFIX(f78)
#define casadi_f79 CASADI_PREFIX(f79)
#define casadi_f8 CASADI_PREFIX(f8)
#define casadi_f80 CASADI_PREFIX(f80)
#define casadi_f81 CASADI_PREFIX(f81)
#define casadi_f82 CASADI_PREFIX(f82)
#define casadi_f83 CASADI_PREFIX(f83)
#define casadi_f84 CASADI_PREFIX(f84)
#define casadi_f85 CASADI_PREFIX(f85)
#define casadi_f86 CASADI_PREFIX(f86)
#define casadi_f87 CASADI_PREFIX(f87)
#define casadi_f88 CASADI_PREFIX(f88)
#define casadi_f89 CASADI_PREFIX(f89)
#define casadi_f9 CASADI_PREFIX(f9)
#define casadi_f90 CASADI_PREFIX(f90)
#define casadi_f91 CASADI_PREFIX(f91)
#define casadi_f92 CASADI_PREFIX(f92)
#define casadi_f93 CASADI_PREFIX(f93)
#define casadi_f94 CASADI_PREFIX(f94)
#define casadi_f95 CASADI_PREFIX(f95)
#define casadi_f96 CASADI_PREFIX(f96)
#define casadi_f97 CASADI_PREFIX(f97)
#define casadi_f98 CASADI_PREFIX(f98)
#define casadi_f99 CASADI_PREFIX(f99)
#define casadi_fabs CASADI_PREFIX(fabs)
#define casadi_fmax CASADI_PREFIX(fmax)
#define casadi_s0 CASADI_PREFIX(s0)
#define casadi_s1 CASADI_PREFIX(s1)
#define casadi_s2 CASADI_PREFIX(s2)
#define casadi_s3 CASADI_PREFIX(s3)
#define casadi_s4 CASADI_PREFIX(s4)
#define casadi_s5 CASADI_PREFIX(s5)
#define casadi_s6 CASADI_PREFIX(s6)
#define casadi_sign CASADI_PREFIX(sign)
#define casadi_sq CASADI_PREFIX(sq)
#define casadi_zeros CASADI_PREFIX(zeros)

/* Symbol visibility in DLLs */
#ifndef CASADI_SYMBOL_EXPORT
  #if defined(_WIN32) || defined(__WIN32__) || defined(__CYGWIN__)
    #if defined(STATIC_LINKED)
      #define CASADI_SYMBOL_EXPORT
    #else
      #define CASADI_SYMBOL_EXPORT __declspec(dllexport)
    #endif
  #elif defined(__GNUC__) && defined(GCC_HASCLASSVISIBILITY)
    #define CASADI_SYMBOL_EXPORT __attribute__ ((visibility ("default")))
  #else
    #define CASADI_SYMBOL_EXPORT
  #endif
#endif

casadi_real casadi_fmax(casadi_real x, casadi_real y) {
/* Pre-c99 compatibility */
#if __STDC_VERSION__ < 199901L
  return x>y ? x : y;
#else
  return fmax(x, y);
#endif
}

casadi_real casadi_sq(casadi_real x) { return x*x;}

casadi_real casadi_fabs(casadi_real x) {
/* Pre-c99 compatibility */
#if __STDC_VERSION__ < 199901L
  return x>0 ? x : -x;
#else
  return fabs(x);
#endif
}

casadi_real casadi_sign(casadi_real x) { return x<0 ? -1 : x>0 ? 1 : x;}

void casadi_copy(const casadi_real* x, casadi_int n, casadi_real* y) {
  casadi_int i;
  if (y) {
    if (x) {
      for (i=0; i<n; ++i) *y++ = *x++;
    } else {
      for (i=0; i<n; ++i) *y++ = 0.;
    }
  }
}

/* Configuration this file was compiled with */
CASADI_SYMBOL_EXPORT void motor_rig_rigid_casadi_version(int* major, int* minor, int* patch) {
  *major = 3;
  *minor = 8;
  *patch = 2;
}
CASADI_SYMBOL_EXPORT int motor_rig_rigid_casadi_int_size(void) { return (int) sizeof(casadi_int); }
CASADI_SYMBOL_EXPORT int motor_rig_rigid_casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {1, 1, 1};
static const casadi_int casadi_s1[3] = {14, 1, 1};
static const casadi_int casadi_s2[3] = {10, 1, 1};
static const casadi_int casadi_s3[3] = {65, 1, 1};
static const casadi_int casadi_s4[3] = {114, 1, 1};
static const casadi_int casadi_s5[3] = {31, 1, 1};
static const casadi_int casadi_s6[3] = {135, 50, 1};

static const casadi_real casadi_zeros[65] = 
  {0.};

/* bearing_forces:(ring_displacement_x,ring_displacement_z,ring_velocity_x,ring_velocity_z,inner_ring_speed,time,radial_clearance,roller_diameter,pitch_diameter,roller_length,roller_mass,damping,palmgren_line_contact_coefficient)->(force_x,force_z,roller_load[14],roller_outer_load[14],roller_azimuth[14],potential_energy) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57;
  a00=-4.6293735614364523e-01;
  a01=arg[12]? arg[12][0] : 0;
  a02=(a00*a01);
  a03=arg[9]? arg[9][0] : 0;
  a04=8.8888888888888884e-01;
  a03=pow(a03,a04);
  a02=(a02*a03);
  a04=0.;
  a05=-5.0000000000000000e-01;
  a06=arg[6]? arg[6][0] : 0;
  a06=(a05*a06);
  a07=arg[0]? arg[0][0] : 0;
  a08=9.0096886790241915e-01;
  a09=5.0000000000000000e-01;
  a10=arg[4]? arg[4][0] : 0;
  a09=(a09*a10);
  a11=arg[5]? arg[5][0] : 0;
  a09=(a09*a11);
  a12=1.;
  a13=arg[7]? arg[7][0] : 0;
  a14=arg[8]? arg[8][0] : 0;
  a13=(a13/a14);
  a12=(a12-a13);
  a09=(a09*a12);
  a13=cos(a09);
  a15=(a08*a13);
  a16=4.3388373911755812e-01;
  a09=sin(a09);
  a17=(a16*a09);
  a18=(a15+a17);
  a19=(a07*a18);
  a19=(a06+a19);
  a20=arg[1]? arg[1][0] : 0;
  a21=(a16*a13);
  a22=-9.0096886790241915e-01;
  a23=(a22*a09);
  a24=(a21+a23);
  a25=(a20*a24);
  a19=(a19+a25);
  a19=casadi_fmax(a04,a19);
  a25=1.1111111111111112e+00;
  a26=pow(a19,a25);
  a02=(a02*a26);
  a02=(a02*a18);
  a18=arg[11]? arg[11][0] : 0;
  a27=arg[2]? arg[2][0] : 0;
  a27=(a18*a27);
  a02=(a02-a27);
  a27=(a00*a01);
  a27=(a27*a03);
  a28=-4.3388373911755812e-01;
  a28=(a28*a09);
  a15=(a15+a28);
  a29=(a07*a15);
  a29=(a06+a29);
  a16=(a16*a13);
  a23=(a23-a16);
  a30=(a20*a23);
  a29=(a29+a30);
  a29=casadi_fmax(a04,a29);
  a30=pow(a29,a25);
  a27=(a27*a30);
  a27=(a27*a15);
  a02=(a02+a27);
  a27=(a00*a01);
  a27=(a27*a03);
  a15=6.2348980185873348e-01;
  a31=(a15*a13);
  a32=7.8183148246802980e-01;
  a33=(a32*a09);
  a34=(a31+a33);
  a35=(a07*a34);
  a35=(a06+a35);
  a36=(a32*a13);
  a37=-6.2348980185873348e-01;
  a38=(a37*a09);
  a39=(a36+a38);
  a40=(a20*a39);
  a35=(a35+a40);
  a35=casadi_fmax(a04,a35);
  a40=pow(a35,a25);
  a27=(a27*a40);
  a27=(a27*a34);
  a02=(a02+a27);
  a27=(a00*a01);
  a27=(a27*a03);
  a34=-7.8183148246802980e-01;
  a34=(a34*a09);
  a31=(a31+a34);
  a41=(a07*a31);
  a41=(a06+a41);
  a32=(a32*a13);
  a38=(a38-a32);
  a42=(a20*a38);
  a41=(a41+a42);
  a41=casadi_fmax(a04,a41);
  a42=pow(a41,a25);
  a27=(a27*a42);
  a27=(a27*a31);
  a02=(a02+a27);
  a27=(a00*a01);
  a27=(a27*a03);
  a31=2.2252093395631439e-01;
  a43=(a31*a13);
  a44=9.7492791218182362e-01;
  a45=(a44*a09);
  a46=(a43+a45);
  a47=(a07*a46);
  a47=(a06+a47);
  a48=(a44*a13);
  a49=-2.2252093395631439e-01;
  a50=(a49*a09);
  a51=(a48+a50);
  a52=(a20*a51);
  a47=(a47+a52);
  a47=casadi_fmax(a04,a47);
  a52=pow(a47,a25);
  a27=(a27*a52);
  a27=(a27*a46);
  a02=(a02+a27);
  a27=(a00*a01);
  a27=(a27*a03);
  a46=-9.7492791218182362e-01;
  a46=(a46*a09);
  a43=(a43+a46);
  a53=(a07*a43);
  a53=(a06+a53);
  a44=(a44*a13);
  a50=(a50-a44);
  a54=(a20*a50);
  a53=(a53+a54);
  a53=casadi_fmax(a04,a53);
  a54=pow(a53,a25);
  a27=(a27*a54);
  a27=(a27*a43);
  a02=(a02+a27);
  a27=(a00*a01);
  a27=(a27*a03);
  a22=(a22*a13);
  a17=(a17+a22);
  a43=(a07*a17);
  a43=(a06+a43);
  a08=(a08*a09);
  a21=(a08+a21);
  a55=(a20*a21);
  a43=(a43+a55);
  a43=casadi_fmax(a04,a43);
  a55=pow(a43,a25);
  a27=(a27*a55);
  a27=(a27*a17);
  a02=(a02+a27);
  a27=(a00*a01);
  a27=(a27*a03);
  a37=(a37*a13);
  a33=(a33+a37);
  a17=(a07*a33);
  a17=(a06+a17);
  a15=(a15*a09);
  a36=(a15+a36);
  a56=(a20*a36);
  a17=(a17+a56);
  a17=casadi_fmax(a04,a17);
  a56=pow(a17,a25);
  a27=(a27*a56);
  a27=(a27*a33);
  a02=(a02+a27);
  a27=(a00*a01);
  a27=(a27*a03);
  a49=(a49*a13);
  a45=(a45+a49);
  a33=(a07*a45);
  a33=(a06+a33);
  a31=(a31*a09);
  a48=(a31+a48);
  a57=(a20*a48);
  a33=(a33+a57);
  a33=casadi_fmax(a04,a33);
  a57=pow(a33,a25);
  a27=(a27*a57);
  a27=(a27*a45);
  a02=(a02+a27);
  a27=(a00*a01);
  a27=(a27*a03);
  a22=(a22+a28);
  a28=(a07*a22);
  a28=(a06+a28);
  a08=(a08-a16);
  a16=(a20*a08);
  a28=(a28+a16);
  a28=casadi_fmax(a04,a28);
  a16=pow(a28,a25);
  a27=(a27*a16);
  a27=(a27*a22);
  a02=(a02+a27);
  a27=(a00*a01);
  a27=(a27*a03);
  a37=(a37+a34);
  a34=(a07*a37);
  a34=(a06+a34);
  a15=(a15-a32);
  a32=(a20*a15);
  a34=(a34+a32);
  a34=casadi_fmax(a04,a34);
  a32=pow(a34,a25);
  a27=(a27*a32);
  a27=(a27*a37);
  a02=(a02+a27);
  a27=(a00*a01);
  a27=(a27*a03);
  a49=(a49+a46);
  a46=(a07*a49);
  a46=(a06+a46);
  a31=(a31-a44);
  a44=(a20*a31);
  a46=(a46+a44);
  a46=casadi_fmax(a04,a46);
  a44=pow(a46,a25);
  a27=(a27*a44);
  a27=(a27*a49);
  a02=(a02+a27);
  a27=(a00*a01);
  a27=(a27*a03);
  a49=(a07*a13);
  a49=(a06+a49);
  a37=(a20*a09);
  a49=(a49-a37);
  a49=casadi_fmax(a04,a49);
  a37=pow(a49,a25);
  a27=(a27*a37);
  a27=(a27*a13);
  a02=(a02+a27);
  a27=4.6293735614364523e-01;
  a22=(a27*a01);
  a22=(a22*a03);
  a20=(a20*a09);
  a06=(a06+a20);
  a07=(a07*a13);
  a06=(a06-a07);
  a04=casadi_fmax(a04,a06);
  a25=pow(a04,a25);
  a22=(a22*a25);
  a22=(a22*a13);
  a02=(a02+a22);
  if (res[0]!=0) res[0][0]=a02;
  a02=(a00*a01);
  a02=(a02*a03);
  a02=(a02*a26);
  a02=(a02*a24);
  a24=arg[3]? arg[3][0] : 0;
  a18=(a18*a24);
  a02=(a02-a18);
  a18=(a00*a01);
  a18=(a18*a03);
  a18=(a18*a30);
  a18=(a18*a23);
  a02=(a02+a18);
  a18=(a00*a01);
  a18=(a18*a03);
  a18=(a18*a40);
  a18=(a18*a39);
  a02=(a02+a18);
  a18=(a00*a01);
  a18=(a18*a03);
  a18=(a18*a42);
  a18=(a18*a38);
  a02=(a02+a18);
  a18=(a00*a01);
  a18=(a18*a03);
  a18=(a18*a52);
  a18=(a18*a51);
  a02=(a02+a18);
  a18=(a00*a01);
  a18=(a18*a03);
  a18=(a18*a54);
  a18=(a18*a50);
  a02=(a02+a18);
  a18=(a00*a01);
  a18=(a18*a03);
  a18=(a18*a55);
  a18=(a18*a21);
  a02=(a02+a18);
  a18=(a00*a01);
  a18=(a18*a03);
  a18=(a18*a56);
  a18=(a18*a36);
  a02=(a02+a18);
  a18=(a00*a01);
  a18=(a18*a03);
  a18=(a18*a57);
  a18=(a18*a48);
  a02=(a02+a18);
  a18=(a00*a01);
  a18=(a18*a03);
  a18=(a18*a16);
  a18=(a18*a08);
  a02=(a02+a18);
  a18=(a00*a01);
  a18=(a18*a03);
  a18=(a18*a32);
  a18=(a18*a15);
  a02=(a02+a18);
  a18=(a00*a01);
  a18=(a18*a03);
  a18=(a18*a44);
  a18=(a18*a31);
  a02=(a02+a18);
  a00=(a00*a01);
  a00=(a00*a03);
  a00=(a00*a25);
  a00=(a00*a09);
  a02=(a02+a00);
  a00=(a27*a01);
  a00=(a00*a03);
  a00=(a00*a37);
  a00=(a00*a09);
  a02=(a02+a00);
  if (res[1]!=0) res[1][0]=a02;
  a02=(a27*a01);
  a02=(a02*a03);
  a02=(a02*a37);
  if (res[2]!=0) res[2][0]=a02;
  a37=(a27*a01);
  a37=(a37*a03);
  a37=(a37*a26);
  if (res[2]!=0) res[2][1]=a37;
  a26=(a27*a01);
  a26=(a26*a03);
  a26=(a26*a40);
  if (res[2]!=0) res[2][2]=a26;
  a40=(a27*a01);
  a40=(a40*a03);
  a40=(a40*a52);
  if (res[2]!=0) res[2][3]=a40;
  a52=(a27*a01);
  a52=(a52*a03);
  a52=(a52*a57);
  if (res[2]!=0) res[2][4]=a52;
  a57=(a27*a01);
  a57=(a57*a03);
  a57=(a57*a56);
  if (res[2]!=0) res[2][5]=a57;
  a56=(a27*a01);
  a56=(a56*a03);
  a56=(a56*a55);
  if (res[2]!=0) res[2][6]=a56;
  a55=(a27*a01);
  a55=(a55*a03);
  a55=(a55*a25);
  if (res[2]!=0) res[2][7]=a55;
  a25=(a27*a01);
  a25=(a25*a03);
  a25=(a25*a16);
  if (res[2]!=0) res[2][8]=a25;
  a16=(a27*a01);
  a16=(a16*a03);
  a16=(a16*a32);
  if (res[2]!=0) res[2][9]=a16;
  a32=(a27*a01);
  a32=(a32*a03);
  a32=(a32*a44);
  if (res[2]!=0) res[2][10]=a32;
  a44=(a27*a01);
  a44=(a44*a03);
  a44=(a44*a54);
  if (res[2]!=0) res[2][11]=a44;
  a54=(a27*a01);
  a54=(a54*a03);
  a54=(a54*a42);
  if (res[2]!=0) res[2][12]=a54;
  a27=(a27*a01);
  a27=(a27*a03);
  a27=(a27*a30);
  if (res[2]!=0) res[2][13]=a27;
  a30=1.2500000000000000e-01;
  a30=(a30*a14);
  a14=arg[10]? arg[10][0] : 0;
  a30=(a30*a14);
  a14=casadi_sq(a10);
  a30=(a30*a14);
  a14=casadi_sq(a12);
  a30=(a30*a14);
  a02=(a02+a30);
  if (res[3]!=0) res[3][0]=a02;
  a37=(a37+a30);
  if (res[3]!=0) res[3][1]=a37;
  a26=(a26+a30);
  if (res[3]!=0) res[3][2]=a26;
  a40=(a40+a30);
  if (res[3]!=0) res[3][3]=a40;
  a52=(a52+a30);
  if (res[3]!=0) res[3][4]=a52;
  a57=(a57+a30);
  if (res[3]!=0) res[3][5]=a57;
  a56=(a56+a30);
  if (res[3]!=0) res[3][6]=a56;
  a55=(a55+a30);
  if (res[3]!=0) res[3][7]=a55;
  a25=(a25+a30);
  if (res[3]!=0) res[3][8]=a25;
  a16=(a16+a30);
  if (res[3]!=0) res[3][9]=a16;
  a32=(a32+a30);
  if (res[3]!=0) res[3][10]=a32;
  a44=(a44+a30);
  if (res[3]!=0) res[3][11]=a44;
  a54=(a54+a30);
  if (res[3]!=0) res[3][12]=a54;
  a27=(a27+a30);
  if (res[3]!=0) res[3][13]=a27;
  a05=(a05*a10);
  a05=(a05*a11);
  a05=(a05*a12);
  if (res[4]!=0) res[4][0]=a05;
  a12=4.4879895051282759e-01;
  a12=(a12+a05);
  if (res[4]!=0) res[4][1]=a12;
  a12=8.9759790102565518e-01;
  a12=(a12+a05);
  if (res[4]!=0) res[4][2]=a12;
  a12=1.3463968515384828e+00;
  a12=(a12+a05);
  if (res[4]!=0) res[4][3]=a12;
  a12=1.7951958020513104e+00;
  a12=(a12+a05);
  if (res[4]!=0) res[4][4]=a12;
  a12=2.2439947525641379e+00;
  a12=(a12+a05);
  if (res[4]!=0) res[4][5]=a12;
  a12=2.6927937030769655e+00;
  a12=(a12+a05);
  if (res[4]!=0) res[4][6]=a12;
  a12=3.1415926535897931e+00;
  a12=(a12+a05);
  if (res[4]!=0) res[4][7]=a12;
  a12=3.5903916041026207e+00;
  a12=(a12+a05);
  if (res[4]!=0) res[4][8]=a12;
  a12=4.0391905546154483e+00;
  a12=(a12+a05);
  if (res[4]!=0) res[4][9]=a12;
  a12=4.4879895051282759e+00;
  a12=(a12+a05);
  if (res[4]!=0) res[4][10]=a12;
  a12=4.9367884556411035e+00;
  a12=(a12+a05);
  if (res[4]!=0) res[4][11]=a12;
  a12=5.3855874061539311e+00;
  a12=(a12+a05);
  if (res[4]!=0) res[4][12]=a12;
  a12=5.8343863566667586e+00;
  a12=(a12+a05);
  if (res[4]!=0) res[4][13]=a12;
  a12=2.1928611606804246e-01;
  a05=(a12*a01);
  a05=(a05*a03);
  a11=2.1111111111111112e+00;
  a19=pow(a19,a11);
  a05=(a05*a19);
  a19=(a12*a01);
  a19=(a19*a03);
  a29=pow(a29,a11);
  a19=(a19*a29);
  a05=(a05+a19);
  a19=(a12*a01);
  a19=(a19*a03);
  a35=pow(a35,a11);
  a19=(a19*a35);
  a05=(a05+a19);
  a19=(a12*a01);
  a19=(a19*a03);
  a41=pow(a41,a11);
  a19=(a19*a41);
  a05=(a05+a19);
  a19=(a12*a01);
  a19=(a19*a03);
  a47=pow(a47,a11);
  a19=(a19*a47);
  a05=(a05+a19);
  a19=(a12*a01);
  a19=(a19*a03);
  a53=pow(a53,a11);
  a19=(a19*a53);
  a05=(a05+a19);
  a19=(a12*a01);
  a19=(a19*a03);
  a43=pow(a43,a11);
  a19=(a19*a43);
  a05=(a05+a19);
  a19=(a12*a01);
  a19=(a19*a03);
  a17=pow(a17,a11);
  a19=(a19*a17);
  a05=(a05+a19);
  a19=(a12*a01);
  a19=(a19*a03);
  a33=pow(a33,a11);
  a19=(a19*a33);
  a05=(a05+a19);
  a19=(a12*a01);
  a19=(a19*a03);
  a28=pow(a28,a11);
  a19=(a19*a28);
  a05=(a05+a19);
  a19=(a12*a01);
  a19=(a19*a03);
  a34=pow(a34,a11);
  a19=(a19*a34);
  a05=(a05+a19);
  a19=(a12*a01);
  a19=(a19*a03);
  a46=pow(a46,a11);
  a19=(a19*a46);
  a05=(a05+a19);
  a19=(a12*a01);
  a19=(a19*a03);
  a49=pow(a49,a11);
  a19=(a19*a49);
  a05=(a05+a19);
  a12=(a12*a01);
  a12=(a12*a03);
  a04=pow(a04,a11);
  a12=(a12*a04);
  a05=(a05+a12);
  if (res[5]!=0) res[5][0]=a05;
  return 0;
}

CASADI_SYMBOL_EXPORT int bearing_forces(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f0(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int bearing_forces_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void bearing_forces_release(int mem) {
}

CASADI_SYMBOL_EXPORT void bearing_forces_incref(void) {
}

CASADI_SYMBOL_EXPORT void bearing_forces_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int bearing_forces_n_in(void) { return 13;}

CASADI_SYMBOL_EXPORT casadi_int bearing_forces_n_out(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_real bearing_forces_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* bearing_forces_name_in(casadi_int i) {
  switch (i) {
    case 0: return "ring_displacement_x";
    case 1: return "ring_displacement_z";
    case 2: return "ring_velocity_x";
    case 3: return "ring_velocity_z";
    case 4: return "inner_ring_speed";
    case 5: return "time";
    case 6: return "radial_clearance";
    case 7: return "roller_diameter";
    case 8: return "pitch_diameter";
    case 9: return "roller_length";
    case 10: return "roller_mass";
    case 11: return "damping";
    case 12: return "palmgren_line_contact_coefficient";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* bearing_forces_name_out(casadi_int i) {
  switch (i) {
    case 0: return "force_x";
    case 1: return "force_z";
    case 2: return "roller_load";
    case 3: return "roller_outer_load";
    case 4: return "roller_azimuth";
    case 5: return "potential_energy";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* bearing_forces_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    case 2: return casadi_s0;
    case 3: return casadi_s0;
    case 4: return casadi_s0;
    case 5: return casadi_s0;
    case 6: return casadi_s0;
    case 7: return casadi_s0;
    case 8: return casadi_s0;
    case 9: return casadi_s0;
    case 10: return casadi_s0;
    case 11: return casadi_s0;
    case 12: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* bearing_forces_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    case 2: return casadi_s1;
    case 3: return casadi_s1;
    case 4: return casadi_s1;
    case 5: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int bearing_forces_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 13;
  if (sz_res) *sz_res = 6;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int bearing_forces_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 13*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 6*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* centrifugal_force:(rotor_stator_displacement_x,rotor_stator_displacement_z,rotor_angle,rotor_mass,rotor_speed,rotor_initial_eccentricity,air_gap,gravitational_acceleration)->(force_x,force_z,eccentricity_x,eccentricity_z,eccentricity,air_gap_margin,gravity_torque,d_force_x_d_rotor_stator_displacement_x,d_force_x_d_rotor_stator_displacement_z,d_force_z_d_rotor_stator_displacement_x,d_force_z_d_rotor_stator_displacement_z) */
static int casadi_f1(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a0, a1, a2, a3, a4, a5, a6, a7;
  a0=arg[3]? arg[3][0] : 0;
  a1=arg[4]? arg[4][0] : 0;
  a1=casadi_sq(a1);
  a2=(a0*a1);
  a3=arg[0]? arg[0][0] : 0;
  a4=arg[5]? arg[5][0] : 0;
  a5=arg[2]? arg[2][0] : 0;
  a6=sin(a5);
  a7=(a4*a6);
  a3=(a3+a7);
  a2=(a2*a3);
  if (res[0]!=0) res[0][0]=a2;
  a2=(a0*a1);
  a7=arg[1]? arg[1][0] : 0;
  a5=cos(a5);
  a4=(a4*a5);
  a7=(a7+a4);
  a2=(a2*a7);
  if (res[1]!=0) res[1][0]=a2;
  if (res[2]!=0) res[2][0]=a3;
  if (res[3]!=0) res[3][0]=a7;
  a3=casadi_sq(a3);
  a7=casadi_sq(a7);
  a3=(a3+a7);
  a3=sqrt(a3);
  if (res[4]!=0) res[4][0]=a3;
  a7=arg[6]? arg[6][0] : 0;
  a7=(a7-a3);
  if (res[5]!=0) res[5][0]=a7;
  a7=arg[7]? arg[7][0] : 0;
  a7=(a7*a0);
  a7=(a7*a3);
  a7=(a7*a6);
  if (res[6]!=0) res[6][0]=a7;
  a0=(a0*a1);
  if (res[7]!=0) res[7][0]=a0;
  a1=0.;
  if (res[8]!=0) res[8][0]=a1;
  if (res[9]!=0) res[9][0]=a1;
  if (res[10]!=0) res[10][0]=a0;
  return 0;
}

CASADI_SYMBOL_EXPORT int centrifugal_force(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f1(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int centrifugal_force_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void centrifugal_force_release(int mem) {
}

CASADI_SYMBOL_EXPORT void centrifugal_force_incref(void) {
}

CASADI_SYMBOL_EXPORT void centrifugal_force_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int centrifugal_force_n_in(void) { return 8;}

CASADI_SYMBOL_EXPORT casadi_int centrifugal_force_n_out(void) { return 11;}

CASADI_SYMBOL_EXPORT casadi_real centrifugal_force_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* centrifugal_force_name_in(casadi_int i) {
  switch (i) {
    case 0: return "rotor_stator_displacement_x";
    case 1: return "rotor_stator_displacement_z";
    case 2: return "rotor_angle";
    case 3: return "rotor_mass";
    case 4: return "rotor_speed";
    case 5: return "rotor_initial_eccentricity";
    case 6: return "air_gap";
    case 7: return "gravitational_acceleration";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* centrifugal_force_name_out(casadi_int i) {
  switch (i) {
    case 0: return "force_x";
    case 1: return "force_z";
    case 2: return "eccentricity_x";
    case 3: return "eccentricity_z";
    case 4: return "eccentricity";
    case 5: return "air_gap_margin";
    case 6: return "gravity_torque";
    case 7: return "d_force_x_d_rotor_stator_displacement_x";
    case 8: return "d_force_x_d_rotor_stator_displacement_z";
    case 9: return "d_force_z_d_rotor_stator_displacement_x";
    case 10: return "d_force_z_d_rotor_stator_displacement_z";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* centrifugal_force_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    case 2: return casadi_s0;
    case 3: return casadi_s0;
    case 4: return casadi_s0;
    case 5: return casadi_s0;
    case 6: return casadi_s0;
    case 7: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* centrifugal_force_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    case 2: return casadi_s0;
    case 3: return casadi_s0;
    case 4: return casadi_s0;
    case 5: return casadi_s0;
    case 6: return casadi_s0;
    case 7: return casadi_s0;
    case 8: return casadi_s0;
    case 9: return casadi_s0;
    case 10: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int centrifugal_force_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 8;
  if (sz_res) *sz_res = 11;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int centrifugal_force_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 8*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 11*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* film_thickness:(roller_load,inner_ring_speed,roller_diameter,pitch_diameter,roller_length,roller_mass,bearing_youngs_modulus,bearing_poisson_ratio,lubricant_viscosity,lubricant_pressure_viscosity)->(film_thickness_inner,film_thickness_outer,entrainment_speed) */
static int casadi_f2(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15;
  a00=9.9370790660139086e-01;
  a01=arg[9]? arg[9][0] : 0;
  a02=5.4000000000000004e-01;
  a01=pow(a01,a02);
  a02=(a00*a01);
  a03=arg[4]? arg[4][0] : 0;
  a04=1.3000000000000000e-01;
  a03=pow(a03,a04);
  a02=(a02*a03);
  a04=arg[0]? arg[0][0] : 0;
  a05=-1.3000000000000000e-01;
  a06=pow(a04,a05);
  a02=(a02*a06);
  a06=arg[6]? arg[6][0] : 0;
  a07=1.;
  a08=arg[7]? arg[7][0] : 0;
  a08=casadi_sq(a08);
  a08=(a07-a08);
  a06=(a06/a08);
  a08=-2.9999999999999999e-02;
  a06=pow(a06,a08);
  a02=(a02*a06);
  a08=arg[8]? arg[8][0] : 0;
  a09=arg[3]? arg[3][0] : 0;
  a08=(a08*a09);
  a10=arg[2]? arg[2][0] : 0;
  a11=casadi_sq(a10);
  a12=casadi_sq(a09);
  a11=(a11/a12);
  a11=(a07-a11);
  a08=(a08*a11);
  a12=6.9999999999999996e-01;
  a08=pow(a08,a12);
  a02=(a02*a08);
  a13=(a10/a09);
  a14=(a09-a10);
  a13=(a13*a14);
  a14=4.2999999999999999e-01;
  a13=pow(a13,a14);
  a02=(a02*a13);
  a13=arg[1]? arg[1][0] : 0;
  a15=casadi_fabs(a13);
  a12=pow(a15,a12);
  a02=(a02*a12);
  if (res[0]!=0) res[0][0]=a02;
  a00=(a00*a01);
  a00=(a00*a03);
  a00=(a00*a06);
  a00=(a00*a08);
  a08=(a10/a09);
  a06=(a09+a10);
  a08=(a08*a06);
  a08=pow(a08,a14);
  a00=(a00*a08);
  a08=1.2500000000000000e-01;
  a08=(a08*a09);
  a14=arg[5]? arg[5][0] : 0;
  a08=(a08*a14);
  a13=casadi_sq(a13);
  a08=(a08*a13);
  a10=(a10/a09);
  a07=(a07-a10);
  a07=casadi_sq(a07);
  a08=(a08*a07);
  a04=(a04+a08);
  a04=pow(a04,a05);
  a00=(a00*a04);
  a00=(a00*a12);
  if (res[1]!=0) res[1][0]=a00;
  a00=2.5000000000000000e-01;
  a00=(a00*a09);
  a00=(a00*a11);
  a00=(a00*a15);
  if (res[2]!=0) res[2][0]=a00;
  return 0;
}

CASADI_SYMBOL_EXPORT int film_thickness(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f2(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int film_thickness_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void film_thickness_release(int mem) {
}

CASADI_SYMBOL_EXPORT void film_thickness_incref(void) {
}

CASADI_SYMBOL_EXPORT void film_thickness_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int film_thickness_n_in(void) { return 10;}

CASADI_SYMBOL_EXPORT casadi_int film_thickness_n_out(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_real film_thickness_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* film_thickness_name_in(casadi_int i) {
  switch (i) {
    case 0: return "roller_load";
    case 1: return "inner_ring_speed";
    case 2: return "roller_diameter";
    case 3: return "pitch_diameter";
    case 4: return "roller_length";
    case 5: return "roller_mass";
    case 6: return "bearing_youngs_modulus";
    case 7: return "bearing_poisson_ratio";
    case 8: return "lubricant_viscosity";
    case 9: return "lubricant_pressure_viscosity";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* film_thickness_name_out(casadi_int i) {
  switch (i) {
    case 0: return "film_thickness_inner";
    case 1: return "film_thickness_outer";
    case 2: return "entrainment_speed";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* film_thickness_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    case 2: return casadi_s0;
    case 3: return casadi_s0;
    case 4: return casadi_s0;
    case 5: return casadi_s0;
    case 6: return casadi_s0;
    case 7: return casadi_s0;
    case 8: return casadi_s0;
    case 9: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* film_thickness_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    case 2: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int film_thickness_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 10;
  if (sz_res) *sz_res = 3;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int film_thickness_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 10*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 3*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* mesh_force:(pinion_displacement_x,pinion_displacement_z,pinion_velocity_x,pinion_velocity_z,rotational_transmission_error,rotational_transmission_error_rate,rotor_speed,time,series_compliance,pinion_teeth,pressure_angle,mesh_stiffness_single_pair,mesh_stiffness_double_pair,contact_ratio,mesh_damping,gear_half_backlash,mesh_phase,gear_assembly_error,gear_profile_error_amplitude,gear_profile_error_phase,gear_back_profile_error_amplitude,gear_back_profile_error_phase)->(mesh_force,force_x,force_z,mesh_stiffness,transmission_error,potential_energy,contact_stiffness) */
static int casadi_f3(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26;
  a00=0.;
  a01=arg[4]? arg[4][0] : 0;
  a02=arg[17]? arg[17][0] : 0;
  a03=(a01-a02);
  a04=arg[15]? arg[15][0] : 0;
  a03=(a03-a04);
  a05=arg[0]? arg[0][0] : 0;
  a06=arg[10]? arg[10][0] : 0;
  a07=sin(a06);
  a05=(a05*a07);
  a03=(a03+a05);
  a08=arg[18]? arg[18][0] : 0;
  a09=arg[19]? arg[19][0] : 0;
  a10=arg[9]? arg[9][0] : 0;
  a11=arg[6]? arg[6][0] : 0;
  a12=(a10*a11);
  a13=arg[7]? arg[7][0] : 0;
  a12=(a12*a13);
  a09=(a09+a12);
  a09=sin(a09);
  a08=(a08*a09);
  a03=(a03-a08);
  a08=arg[1]? arg[1][0] : 0;
  a06=cos(a06);
  a09=(a08*a06);
  a03=(a03-a09);
  a03=casadi_fmax(a00,a03);
  a14=(a00<a03);
  a15=arg[14]? arg[14][0] : 0;
  a16=arg[5]? arg[5][0] : 0;
  a17=arg[2]? arg[2][0] : 0;
  a17=(a17*a07);
  a18=(a16+a17);
  a19=arg[3]? arg[3][0] : 0;
  a20=(a19*a06);
  a18=(a18-a20);
  a20=(a15*a18);
  a20=(a14?a20:0);
  a21=1.;
  a22=arg[8]? arg[8][0] : 0;
  a23=arg[16]? arg[16][0] : 0;
  a24=(a21+a23);
  a25=3.1830988618379069e-01;
  a26=5.0000000000000000e-01;
  a10=(a26*a10);
  a10=(a10*a11);
  a10=(a10*a13);
  a25=(a25*a10);
  a23=(a23+a25);
  a23=floor(a23);
  a24=(a24-a23);
  a24=(a24+a25);
  a25=arg[13]? arg[13][0] : 0;
  a24=(a24<a25);
  a25=arg[12]? arg[12][0] : 0;
  a25=(a24?a25:0);
  a24=(!a24);
  a23=arg[11]? arg[11][0] : 0;
  a24=(a24?a23:0);
  a25=(a25+a24);
  a24=(a22*a25);
  a21=(a21+a24);
  a24=(a03/a21);
  a24=(a24*a25);
  a20=(a20+a24);
  a02=(a02+a04);
  a02=(a02+a01);
  a02=(a05-a02);
  a08=(a08*a06);
  a02=(a02+a08);
  a08=arg[20]? arg[20][0] : 0;
  a04=arg[21]? arg[21][0] : 0;
  a04=(a04+a12);
  a04=sin(a04);
  a08=(a08*a04);
  a02=(a02-a08);
  a02=casadi_fmax(a00,a02);
  a00=(a00<a02);
  a17=(a17-a16);
  a19=(a19*a06);
  a17=(a17+a19);
  a19=(a15*a17);
  a19=(-a19);
  a19=(a00?a19:0);
  a20=(a20+a19);
  a19=(a02/a21);
  a19=(a19*a25);
  a20=(a20-a19);
  if (res[0]!=0) res[0][0]=a20;
  a18=(a15*a18);
  a18=(-a18);
  a18=(a14?a18:0);
  a20=(a03/a21);
  a20=(a20*a25);
  a18=(a18-a20);
  a20=(a18*a07);
  a15=(a15*a17);
  a00=(a00?a15:0);
  a15=(a02/a21);
  a15=(a15*a25);
  a00=(a00+a15);
  a07=(a00*a07);
  a20=(a20-a07);
  if (res[1]!=0) res[1][0]=a20;
  a00=(a00*a06);
  a18=(a18*a06);
  a00=(a00+a18);
  a00=(-a00);
  if (res[2]!=0) res[2][0]=a00;
  if (res[3]!=0) res[3][0]=a25;
  a01=(a01+a05);
  a01=(a01-a09);
  a22=(a22/a21);
  a22=(a22*a03);
  a22=(a22*a25);
  a01=(a01-a22);
  if (res[4]!=0) res[4][0]=a01;
  a01=(a26/a21);
  a03=casadi_sq(a03);
  a01=(a01*a03);
  a01=(a01*a25);
  a26=(a26/a21);
  a02=casadi_sq(a02);
  a26=(a26*a02);
  a26=(a26*a25);
  a01=(a01+a26);
  if (res[5]!=0) res[5][0]=a01;
  a25=(a25/a21);
  a14=(a14?a25:0);
  if (res[6]!=0) res[6][0]=a14;
  return 0;
}

CASADI_SYMBOL_EXPORT int mesh_force(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f3(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int mesh_force_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void mesh_force_release(int mem) {
}

CASADI_SYMBOL_EXPORT void mesh_force_incref(void) {
}

CASADI_SYMBOL_EXPORT void mesh_force_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int mesh_force_n_in(void) { return 22;}

CASADI_SYMBOL_EXPORT casadi_int mesh_force_n_out(void) { return 7;}

CASADI_SYMBOL_EXPORT casadi_real mesh_force_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* mesh_force_name_in(casadi_int i) {
  switch (i) {
    case 0: return "pinion_displacement_x";
    case 1: return "pinion_displacement_z";
    case 2: return "pinion_velocity_x";
    case 3: return "pinion_velocity_z";
    case 4: return "rotational_transmission_error";
    case 5: return "rotational_transmission_error_rate";
    case 6: return "rotor_speed";
    case 7: return "time";
    case 8: return "series_compliance";
    case 9: return "pinion_teeth";
    case 10: return "pressure_angle";
    case 11: return "mesh_stiffness_single_pair";
    case 12: return "mesh_stiffness_double_pair";
    case 13: return "contact_ratio";
    case 14: return "mesh_damping";
    case 15: return "gear_half_backlash";
    case 16: return "mesh_phase";
    case 17: return "gear_assembly_error";
    case 18: return "gear_profile_error_amplitude";
    case 19: return "gear_profile_error_phase";
    case 20: return "gear_back_profile_error_amplitude";
    case 21: return "gear_back_profile_error_phase";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* mesh_force_name_out(casadi_int i) {
  switch (i) {
    case 0: return "mesh_force";
    case 1: return "force_x";
    case 2: return "force_z";
    case 3: return "mesh_stiffness";
    case 4: return "transmission_error";
    case 5: return "potential_energy";
    case 6: return "contact_stiffness";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* mesh_force_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    case 2: return casadi_s0;
    case 3: return casadi_s0;
    case 4: return casadi_s0;
    case 5: return casadi_s0;
    case 6: return casadi_s0;
    case 7: return casadi_s0;
    case 8: return casadi_s0;
    case 9: return casadi_s0;
    case 10: return casadi_s0;
    case 11: return casadi_s0;
    case 12: return casadi_s0;
    case 13: return casadi_s0;
    case 14: return casadi_s0;
    case 15: return casadi_s0;
    case 16: return casadi_s0;
    case 17: return casadi_s0;
    case 18: return casadi_s0;
    case 19: return casadi_s0;
    case 20: return casadi_s0;
    case 21: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* mesh_force_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    case 2: return casadi_s0;
    case 3: return casadi_s0;
    case 4: return casadi_s0;
    case 5: return casadi_s0;
    case 6: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int mesh_force_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 22;
  if (sz_res) *sz_res = 7;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int mesh_force_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 22*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 7*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* mesh_stiffness:(time,rotor_speed,pinion_teeth,mesh_phase,mesh_stiffness_mean,mesh_stiffness_cos_1,mesh_stiffness_cos_2,mesh_stiffness_cos_3,mesh_stiffness_cos_4,mesh_stiffness_cos_5,mesh_stiffness_cos_6,mesh_stiffness_cos_7,mesh_stiffness_cos_8,mesh_stiffness_cos_9,mesh_stiffness_cos_10,mesh_stiffness_sin_1,mesh_stiffness_sin_2,mesh_stiffness_sin_3,mesh_stiffness_sin_4,mesh_stiffness_sin_5,mesh_stiffness_sin_6,mesh_stiffness_sin_7,mesh_stiffness_sin_8,mesh_stiffness_sin_9,mesh_stiffness_sin_10)->(mesh_stiffness) */
static int casadi_f4(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17;
  a00=arg[4]? arg[4][0] : 0;
  a01=arg[5]? arg[5][0] : 0;
  a02=3.1415926535897931e+00;
  a03=arg[3]? arg[3][0] : 0;
  a04=(2.*a03);
  a05=3.1830988618379069e-01;
  a06=arg[2]? arg[2][0] : 0;
  a07=arg[1]? arg[1][0] : 0;
  a08=(a06*a07);
  a09=arg[0]? arg[0][0] : 0;
  a08=(a08*a09);
  a08=(a05*a08);
  a04=(a04+a08);
  a04=(a02*a04);
  a08=cos(a04);
  a01=(a01*a08);
  a00=(a00+a01);
  a01=arg[14]? arg[14][0] : 0;
  a08=20.;
  a08=(a08*a03);
  a10=10.;
  a11=(a10*a06);
  a11=(a11*a07);
  a11=(a11*a09);
  a11=(a05*a11);
  a08=(a08+a11);
  a08=(a02*a08);
  a11=cos(a08);
  a01=(a01*a11);
  a00=(a00+a01);
  a01=arg[6]? arg[6][0] : 0;
  a11=4.;
  a12=(a11*a03);
  a13=(2.*a06);
  a13=(a13*a07);
  a13=(a13*a09);
  a13=(a05*a13);
  a12=(a12+a13);
  a12=(a02*a12);
  a13=cos(a12);
  a01=(a01*a13);
  a00=(a00+a01);
  a01=arg[7]? arg[7][0] : 0;
  a13=6.;
  a14=(a13*a03);
  a15=3.;
  a15=(a15*a06);
  a15=(a15*a07);
  a15=(a15*a09);
  a15=(a05*a15);
  a14=(a14+a15);
  a14=(a02*a14);
  a15=cos(a14);
  a01=(a01*a15);
  a00=(a00+a01);
  a01=arg[8]? arg[8][0] : 0;
  a15=8.;
  a16=(a15*a03);
  a11=(a11*a06);
  a11=(a11*a07);
  a11=(a11*a09);
  a11=(a05*a11);
  a16=(a16+a11);
  a16=(a02*a16);
  a11=cos(a16);
  a01=(a01*a11);
  a00=(a00+a01);
  a01=arg[9]? arg[9][0] : 0;
  a10=(a10*a03);
  a11=5.;
  a11=(a11*a06);
  a11=(a11*a07);
  a11=(a11*a09);
  a11=(a05*a11);
  a10=(a10+a11);
  a10=(a02*a10);
  a11=cos(a10);
  a01=(a01*a11);
  a00=(a00+a01);
  a01=arg[10]? arg[10][0] : 0;
  a11=12.;
  a11=(a11*a03);
  a13=(a13*a06);
  a13=(a13*a07);
  a13=(a13*a09);
  a13=(a05*a13);
  a11=(a11+a13);
  a11=(a02*a11);
  a13=cos(a11);
  a01=(a01*a13);
  a00=(a00+a01);
  a01=arg[11]? arg[11][0] : 0;
  a13=14.;
  a13=(a13*a03);
  a17=7.;
  a17=(a17*a06);
  a17=(a17*a07);
  a17=(a17*a09);
  a17=(a05*a17);
  a13=(a13+a17);
  a13=(a02*a13);
  a17=cos(a13);
  a01=(a01*a17);
  a00=(a00+a01);
  a01=arg[12]? arg[12][0] : 0;
  a17=16.;
  a17=(a17*a03);
  a15=(a15*a06);
  a15=(a15*a07);
  a15=(a15*a09);
  a15=(a05*a15);
  a17=(a17+a15);
  a17=(a02*a17);
  a15=cos(a17);
  a01=(a01*a15);
  a00=(a00+a01);
  a01=arg[13]? arg[13][0] : 0;
  a15=18.;
  a15=(a15*a03);
  a03=9.;
  a03=(a03*a06);
  a03=(a03*a07);
  a03=(a03*a09);
  a05=(a05*a03);
  a15=(a15+a05);
  a02=(a02*a15);
  a15=cos(a02);
  a01=(a01*a15);
  a00=(a00+a01);
  a01=arg[15]? arg[15][0] : 0;
  a04=sin(a04);
  a01=(a01*a04);
  a00=(a00+a01);
  a01=arg[24]? arg[24][0] : 0;
  a08=sin(a08);
  a01=(a01*a08);
  a00=(a00+a01);
  a01=arg[16]? arg[16][0] : 0;
  a12=sin(a12);
  a01=(a01*a12);
  a00=(a00+a01);
  a01=arg[17]? arg[17][0] : 0;
  a14=sin(a14);
  a01=(a01*a14);
  a00=(a00+a01);
  a01=arg[18]? arg[18][0] : 0;
  a16=sin(a16);
  a01=(a01*a16);
  a00=(a00+a01);
  a01=arg[19]? arg[19][0] : 0;
  a10=sin(a10);
  a01=(a01*a10);
  a00=(a00+a01);
  a01=arg[20]? arg[20][0] : 0;
  a11=sin(a11);
  a01=(a01*a11);
  a00=(a00+a01);
  a01=arg[21]? arg[21][0] : 0;
  a13=sin(a13);
  a01=(a01*a13);
  a00=(a00+a01);
  a01=arg[22]? arg[22][0] : 0;
  a17=sin(a17);
  a01=(a01*a17);
  a00=(a00+a01);
  a01=arg[23]? arg[23][0] : 0;
  a02=sin(a02);
  a01=(a01*a02);
  a00=(a00+a01);
  if (res[0]!=0) res[0][0]=a00;
  return 0;
}

CASADI_SYMBOL_EXPORT int mesh_stiffness(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f4(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int mesh_stiffness_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void mesh_stiffness_release(int mem) {
}

CASADI_SYMBOL_EXPORT void mesh_stiffness_incref(void) {
}

CASADI_SYMBOL_EXPORT void mesh_stiffness_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int mesh_stiffness_n_in(void) { return 25;}

CASADI_SYMBOL_EXPORT casadi_int mesh_stiffness_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real mesh_stiffness_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* mesh_stiffness_name_in(casadi_int i) {
  switch (i) {
    case 0: return "time";
    case 1: return "rotor_speed";
    case 2: return "pinion_teeth";
    case 3: return "mesh_phase";
    case 4: return "mesh_stiffness_mean";
    case 5: return "mesh_stiffness_cos_1";
    case 6: return "mesh_stiffness_cos_2";
    case 7: return "mesh_stiffness_cos_3";
    case 8: return "mesh_stiffness_cos_4";
    case 9: return "mesh_stiffness_cos_5";
    case 10: return "mesh_stiffness_cos_6";
    case 11: return "mesh_stiffness_cos_7";
    case 12: return "mesh_stiffness_cos_8";
    case 13: return "mesh_stiffness_cos_9";
    case 14: return "mesh_stiffness_cos_10";
    case 15: return "mesh_stiffness_sin_1";
    case 16: return "mesh_stiffness_sin_2";
    case 17: return "mesh_stiffness_sin_3";
    case 18: return "mesh_stiffness_sin_4";
    case 19: return "mesh_stiffness_sin_5";
    case 20: return "mesh_stiffness_sin_6";
    case 21: return "mesh_stiffness_sin_7";
    case 22: return "mesh_stiffness_sin_8";
    case 23: return "mesh_stiffness_sin_9";
    case 24: return "mesh_stiffness_sin_10";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* mesh_stiffness_name_out(casadi_int i) {
  switch (i) {
    case 0: return "mesh_stiffness";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* mesh_stiffness_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    case 2: return casadi_s0;
    case 3: return casadi_s0;
    case 4: return casadi_s0;
    case 5: return casadi_s0;
    case 6: return casadi_s0;
    case 7: return casadi_s0;
    case 8: return casadi_s0;
    case 9: return casadi_s0;
    case 10: return casadi_s0;
    case 11: return casadi_s0;
    case 12: return casadi_s0;
    case 13: return casadi_s0;
    case 14: return casadi_s0;
    case 15: return casadi_s0;
    case 16: return casadi_s0;
    case 17: return casadi_s0;
    case 18: return casadi_s0;
    case 19: return casadi_s0;
    case 20: return casadi_s0;
    case 21: return casadi_s0;
    case 22: return casadi_s0;
    case 23: return casadi_s0;
    case 24: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* mesh_stiffness_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int mesh_stiffness_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 25;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int mesh_stiffness_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 25*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* roller_stiffness:(roller_load,inner_ring_speed,roller_diameter,pitch_diameter,roller_length,roller_mass,bearing_youngs_modulus,bearing_poisson_ratio,roller_shear_form_factor,palmgren_line_contact_coefficient,lubricant_viscosity,lubricant_pressure_viscosity)->(contact_stiffness,film_stiffness,roller_body_stiffness,equivalent_stiffness,hertz_half_width_inner,hertz_half_width_outer) */
static int casadi_f5(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24;
  a00=9.0000000000000002e-01;
  a01=arg[9]? arg[9][0] : 0;
  a02=(a00/a01);
  a03=arg[4]? arg[4][0] : 0;
  a04=-8.8888888888888884e-01;
  a04=pow(a03,a04);
  a02=(a02*a04);
  a05=arg[0]? arg[0][0] : 0;
  a06=(a05/a01);
  a06=(a06*a04);
  a07=-1.0000000000000001e-01;
  a06=pow(a06,a07);
  a02=(a02*a06);
  a00=(a00/a01);
  a00=(a00*a04);
  a04=(a04/a01);
  a01=1.2500000000000000e-01;
  a06=arg[3]? arg[3][0] : 0;
  a01=(a01*a06);
  a08=arg[5]? arg[5][0] : 0;
  a01=(a01*a08);
  a09=arg[1]? arg[1][0] : 0;
  a10=casadi_sq(a09);
  a01=(a01*a10);
  a11=1.;
  a12=arg[2]? arg[2][0] : 0;
  a13=(a12/a06);
  a13=(a11-a13);
  a13=casadi_sq(a13);
  a01=(a01*a13);
  a01=(a05+a01);
  a04=(a04*a01);
  a04=pow(a04,a07);
  a00=(a00*a04);
  a04=(a02+a00);
  a04=(1./a04);
  if (res[0]!=0) res[0][0]=a04;
  a04=1.2918202785818081e-01;
  a07=arg[11]? arg[11][0] : 0;
  a14=5.4000000000000004e-01;
  a07=pow(a07,a14);
  a14=(a04*a07);
  a15=1.3000000000000000e-01;
  a15=pow(a03,a15);
  a14=(a14*a15);
  a16=-1.1299999999999999e+00;
  a17=pow(a05,a16);
  a14=(a14*a17);
  a17=arg[6]? arg[6][0] : 0;
  a18=arg[7]? arg[7][0] : 0;
  a19=casadi_sq(a18);
  a19=(a11-a19);
  a20=(a17/a19);
  a21=-2.9999999999999999e-02;
  a20=pow(a20,a21);
  a14=(a14*a20);
  a21=arg[10]? arg[10][0] : 0;
  a21=(a21*a06);
  a22=casadi_sq(a12);
  a23=casadi_sq(a06);
  a22=(a22/a23);
  a11=(a11-a22);
  a21=(a21*a11);
  a11=6.9999999999999996e-01;
  a21=pow(a21,a11);
  a14=(a14*a21);
  a22=(a12/a06);
  a23=(a06-a12);
  a22=(a22*a23);
  a24=4.2999999999999999e-01;
  a22=pow(a22,a24);
  a14=(a14*a22);
  a09=casadi_fabs(a09);
  a09=pow(a09,a11);
  a14=(a14*a09);
  a04=(a04*a07);
  a04=(a04*a15);
  a04=(a04*a20);
  a04=(a04*a21);
  a21=(a12/a06);
  a20=(a06+a12);
  a21=(a21*a20);
  a21=pow(a21,a24);
  a04=(a04*a21);
  a01=pow(a01,a16);
  a04=(a04*a01);
  a04=(a04*a09);
  a09=(a14+a04);
  a09=(1./a09);
  if (res[1]!=0) res[1][0]=a09;
  a09=3.1830988618379069e-01;
  a01=8.;
  a16=(a01*a17);
  a16=(a16*a03);
  a09=(a09*a16);
  a16=arg[8]? arg[8][0] : 0;
  a09=(a09/a16);
  a21=2.;
  a18=(2.*a18);
  a21=(a21+a18);
  a09=(a09/a21);
  if (res[2]!=0) res[2][0]=a09;
  a02=(a02+a00);
  a00=3.9269908169872414e-01;
  a00=(a00*a16);
  a00=(a00/a17);
  a00=(a00/a03);
  a00=(a00*a21);
  a02=(a02+a00);
  a02=(a02+a14);
  a02=(a02+a04);
  a02=(1./a02);
  if (res[3]!=0) res[3][0]=a02;
  a02=1.1283791670955126e+00;
  a04=(a12*a05);
  a04=(a04/a17);
  a04=(a04/a06);
  a04=(a04/a03);
  a04=(a04*a19);
  a04=(a04*a23);
  a04=sqrt(a04);
  a02=(a02*a04);
  if (res[4]!=0) res[4][0]=a02;
  a02=3.9894228040143270e-01;
  a12=(a12/a17);
  a12=(a12/a06);
  a12=(a12/a03);
  a12=(a12*a19);
  a12=(a12*a20);
  a01=(a01*a05);
  a06=(a06*a08);
  a06=(a06*a10);
  a06=(a06*a13);
  a01=(a01+a06);
  a12=(a12*a01);
  a12=sqrt(a12);
  a02=(a02*a12);
  if (res[5]!=0) res[5][0]=a02;
  return 0;
}

CASADI_SYMBOL_EXPORT int roller_stiffness(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f5(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int roller_stiffness_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void roller_stiffness_release(int mem) {
}

CASADI_SYMBOL_EXPORT void roller_stiffness_incref(void) {
}

CASADI_SYMBOL_EXPORT void roller_stiffness_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int roller_stiffness_n_in(void) { return 12;}

CASADI_SYMBOL_EXPORT casadi_int roller_stiffness_n_out(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_real roller_stiffness_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* roller_stiffness_name_in(casadi_int i) {
  switch (i) {
    case 0: return "roller_load";
    case 1: return "inner_ring_speed";
    case 2: return "roller_diameter";
    case 3: return "pitch_diameter";
    case 4: return "roller_length";
    case 5: return "roller_mass";
    case 6: return "bearing_youngs_modulus";
    case 7: return "bearing_poisson_ratio";
    case 8: return "roller_shear_form_factor";
    case 9: return "palmgren_line_contact_coefficient";
    case 10: return "lubricant_viscosity";
    case 11: return "lubricant_pressure_viscosity";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* roller_stiffness_name_out(casadi_int i) {
  switch (i) {
    case 0: return "contact_stiffness";
    case 1: return "film_stiffness";
    case 2: return "roller_body_stiffness";
    case 3: return "equivalent_stiffness";
    case 4: return "hertz_half_width_inner";
    case 5: return "hertz_half_width_outer";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* roller_stiffness_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    case 2: return casadi_s0;
    case 3: return casadi_s0;
    case 4: return casadi_s0;
    case 5: return casadi_s0;
    case 6: return casadi_s0;
    case 7: return casadi_s0;
    case 8: return casadi_s0;
    case 9: return casadi_s0;
    case 10: return casadi_s0;
    case 11: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* roller_stiffness_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    case 2: return casadi_s0;
    case 3: return casadi_s0;
    case 4: return casadi_s0;
    case 5: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int roller_stiffness_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 12;
  if (sz_res) *sz_res = 6;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int roller_stiffness_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 12*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 6*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* rub_force:(eccentricity_x,eccentricity_z,rotor_speed,air_gap,rub_contact_stiffness,rub_friction_coefficient)->(force_x,force_z,normal_force,d_force_x_d_eccentricity_x,d_force_x_d_eccentricity_z,d_force_z_d_eccentricity_x,d_force_z_d_eccentricity_z) */
static int casadi_f6(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19;
  a00=arg[0]? arg[0][0] : 0;
  a01=arg[4]? arg[4][0] : 0;
  a02=(a00*a01);
  a03=arg[3]? arg[3][0] : 0;
  a04=casadi_sq(a03);
  a05=casadi_sq(a00);
  a06=arg[1]? arg[1][0] : 0;
  a07=casadi_sq(a06);
  a08=(a05+a07);
  a08=casadi_fmax(a04,a08);
  a09=sqrt(a08);
  a02=(a02/a09);
  a10=0.;
  a11=sqrt(a08);
  a11=(a11-a03);
  a03=casadi_fmax(a10,a11);
  a02=(a02*a03);
  a12=(a06*a01);
  a13=arg[5]? arg[5][0] : 0;
  a12=(a12*a13);
  a12=(a12/a09);
  a12=(a12*a03);
  a14=arg[2]? arg[2][0] : 0;
  a14=casadi_sign(a14);
  a12=(a12*a14);
  a02=(a02+a12);
  a02=(-a02);
  if (res[0]!=0) res[0][0]=a02;
  a02=(a00*a01);
  a02=(a02*a13);
  a02=(a02/a09);
  a02=(a02*a03);
  a02=(a02*a14);
  a12=(a06*a01);
  a12=(a12/a09);
  a12=(a12*a03);
  a02=(a02-a12);
  if (res[1]!=0) res[1][0]=a02;
  a02=(a01*a03);
  if (res[2]!=0) res[2][0]=a02;
  a02=(a01*a05);
  a12=-1.5000000000000000e+00;
  a12=pow(a08,a12);
  a02=(a02*a12);
  a15=(a05+a07);
  a15=(a15-a04);
  a04=(a10<a15);
  a16=1.;
  a17=(a04?a16:0);
  a04=(!a04);
  a15=(a15<a10);
  a15=(!a15);
  a18=5.0000000000000000e-01;
  a15=(a15?a18:0);
  a04=(a04?a15:0);
  a17=(a17+a04);
  a02=(a02*a17);
  a02=(a02*a03);
  a04=(a01/a09);
  a04=(a04*a03);
  a02=(a02-a04);
  a15=(a01*a05);
  a15=(a15/a08);
  a19=(a10<a11);
  a16=(a19?a16:0);
  a19=(!a19);
  a11=(a11<a10);
  a11=(!a11);
  a11=(a11?a18:0);
  a19=(a19?a11:0);
  a16=(a16+a19);
  a15=(a15*a16);
  a15=(a15*a17);
  a02=(a02-a15);
  a15=(a00*a06);
  a15=(a15*a01);
  a15=(a15*a13);
  a15=(a15*a12);
  a15=(a15*a17);
  a15=(a15*a03);
  a15=(a15*a14);
  a02=(a02+a15);
  a15=(a00*a06);
  a15=(a15*a01);
  a15=(a15*a13);
  a15=(a15/a08);
  a15=(a15*a16);
  a15=(a15*a17);
  a15=(a15*a14);
  a02=(a02-a15);
  if (res[3]!=0) res[3][0]=a02;
  a02=(a00*a06);
  a02=(a02*a01);
  a02=(a02*a12);
  a02=(a02*a17);
  a02=(a02*a03);
  a15=(a01*a13);
  a15=(a15/a09);
  a15=(a15*a03);
  a15=(a15*a14);
  a15=(a02-a15);
  a19=(a00*a06);
  a19=(a19*a01);
  a19=(a19/a08);
  a19=(a19*a16);
  a19=(a19*a17);
  a15=(a15-a19);
  a11=(a01*a13);
  a11=(a11*a07);
  a11=(a11*a12);
  a11=(a11*a17);
  a11=(a11*a03);
  a11=(a11*a14);
  a15=(a15+a11);
  a11=(a01*a13);
  a11=(a11*a07);
  a11=(a11/a08);
  a11=(a11*a16);
  a11=(a11*a17);
  a11=(a11*a14);
  a15=(a15-a11);
  if (res[4]!=0) res[4][0]=a15;
  a15=(a01*a13);
  a15=(a15/a09);
  a15=(a15*a03);
  a15=(a15*a14);
  a15=(a15+a02);
  a15=(a15-a19);
  a19=(a01*a13);
  a19=(a19*a05);
  a19=(a19/a08);
  a19=(a19*a16);
  a19=(a19*a17);
  a19=(a19*a14);
  a15=(a15+a19);
  a19=(a01*a13);
  a19=(a19*a05);
  a19=(a19*a12);
  a19=(a19*a17);
  a19=(a19*a03);
  a19=(a19*a14);
  a15=(a15-a19);
  if (res[5]!=0) res[5][0]=a15;
  a15=(a01*a07);
  a15=(a15*a12);
  a15=(a15*a17);
  a15=(a15*a03);
  a15=(a15-a04);
  a07=(a01*a07);
  a07=(a07/a08);
  a07=(a07*a16);
  a07=(a07*a17);
  a15=(a15-a07);
  a07=(a00*a06);
  a07=(a07*a01);
  a07=(a07*a13);
  a07=(a07/a08);
  a07=(a07*a16);
  a07=(a07*a17);
  a07=(a07*a14);
  a15=(a15+a07);
  a00=(a00*a06);
  a00=(a00*a01);
  a00=(a00*a13);
  a00=(a00*a12);
  a00=(a00*a17);
  a00=(a00*a03);
  a00=(a00*a14);
  a15=(a15-a00);
  if (res[6]!=0) res[6][0]=a15;
  return 0;
}

CASADI_SYMBOL_EXPORT int rub_force(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f6(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int rub_force_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void rub_force_release(int mem) {
}

CASADI_SYMBOL_EXPORT void rub_force_incref(void) {
}

CASADI_SYMBOL_EXPORT void rub_force_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int rub_force_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int rub_force_n_out(void) { return 7;}

CASADI_SYMBOL_EXPORT casadi_real rub_force_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* rub_force_name_in(casadi_int i) {
  switch (i) {
    case 0: return "eccentricity_x";
    case 1: return "eccentricity_z";
    case 2: return "rotor_speed";
    case 3: return "air_gap";
    case 4: return "rub_contact_stiffness";
    case 5: return "rub_friction_coefficient";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* rub_force_name_out(casadi_int i) {
  switch (i) {
    case 0: return "force_x";
    case 1: return "force_z";
    case 2: return "normal_force";
    case 3: return "d_force_x_d_eccentricity_x";
    case 4: return "d_force_x_d_eccentricity_z";
    case 5: return "d_force_z_d_eccentricity_x";
    case 6: return "d_force_z_d_eccentricity_z";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* rub_force_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    case 2: return casadi_s0;
    case 3: return casadi_s0;
    case 4: return casadi_s0;
    case 5: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* rub_force_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    case 2: return casadi_s0;
    case 3: return casadi_s0;
    case 4: return casadi_s0;
    case 5: return casadi_s0;
    case 6: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int rub_force_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 7;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int rub_force_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 7*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* shaft_deflection:(rotor_load_x,rotor_load_z,mesh_load_x,mesh_load_z,rotor_core_position,bearing_span,pinion_overhang,shaft_diameter,shaft_youngs_modulus)->(rotor_deflection_x,rotor_deflection_z,pinion_deflection_x,pinion_deflection_z,bearing_reaction_x_ndb,bearing_reaction_x_db,bearing_reaction_z_ndb,bearing_reaction_z_db) */
static int casadi_f7(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17;
  a00=6.7906109052542014e+00;
  a01=arg[0]? arg[0][0] : 0;
  a02=(a00*a01);
  a03=arg[5]? arg[5][0] : 0;
  a02=(a02/a03);
  a04=arg[4]? arg[4][0] : 0;
  a05=casadi_sq(a04);
  a02=(a02*a05);
  a06=arg[7]? arg[7][0] : 0;
  a06=casadi_sq(a06);
  a06=casadi_sq(a06);
  a02=(a02/a06);
  a07=arg[8]? arg[8][0] : 0;
  a02=(a02/a07);
  a08=(a03-a04);
  a09=casadi_sq(a08);
  a02=(a02*a09);
  a10=3.1830988618379069e-01;
  a11=-1.0666666666666666e+01;
  a12=arg[2]? arg[2][0] : 0;
  a13=(a11*a12);
  a14=arg[6]? arg[6][0] : 0;
  a13=(a13*a14);
  a13=(a13*a04);
  a13=(a10*a13);
  a13=(a13/a03);
  a13=(a13/a06);
  a13=(a13/a07);
  a15=(a03+a04);
  a13=(a13*a15);
  a13=(a13*a08);
  a02=(a02+a13);
  if (res[0]!=0) res[0][0]=a02;
  a02=arg[1]? arg[1][0] : 0;
  a13=(a00*a02);
  a13=(a13/a03);
  a13=(a13*a05);
  a13=(a13/a06);
  a13=(a13/a07);
  a13=(a13*a09);
  a09=arg[3]? arg[3][0] : 0;
  a05=(a11*a09);
  a05=(a05*a14);
  a05=(a05*a04);
  a05=(a10*a05);
  a05=(a05/a03);
  a05=(a05/a06);
  a05=(a05/a07);
  a05=(a05*a15);
  a05=(a05*a08);
  a13=(a13+a05);
  if (res[1]!=0) res[1][0]=a13;
  a13=(a00*a12);
  a05=casadi_sq(a14);
  a13=(a13*a05);
  a13=(a13/a06);
  a13=(a13/a07);
  a16=(a03+a14);
  a13=(a13*a16);
  a17=(a11*a14);
  a17=(a17*a04);
  a17=(a17*a01);
  a17=(a10*a17);
  a17=(a17/a03);
  a17=(a17/a06);
  a17=(a17/a07);
  a17=(a17*a15);
  a17=(a17*a08);
  a13=(a13+a17);
  if (res[2]!=0) res[2][0]=a13;
  a00=(a00*a09);
  a00=(a00*a05);
  a00=(a00/a06);
  a00=(a00/a07);
  a00=(a00*a16);
  a11=(a11*a14);
  a11=(a11*a04);
  a11=(a11*a02);
  a10=(a10*a11);
  a10=(a10/a03);
  a10=(a10/a06);
  a10=(a10/a07);
  a10=(a10*a15);
  a10=(a10*a08);
  a00=(a00+a10);
  if (res[3]!=0) res[3][0]=a00;
  a00=(a12*a14);
  a10=(a04*a01);
  a08=(a00+a10);
  a01=(a03*a01);
  a08=(a08-a01);
  a08=(a08/a03);
  if (res[4]!=0) res[4][0]=a08;
  a12=(a03*a12);
  a12=(a12+a00);
  a12=(a12+a10);
  a12=(a12/a03);
  a12=(-a12);
  if (res[5]!=0) res[5][0]=a12;
  a14=(a09*a14);
  a04=(a04*a02);
  a12=(a14+a04);
  a02=(a03*a02);
  a12=(a12-a02);
  a12=(a12/a03);
  if (res[6]!=0) res[6][0]=a12;
  a09=(a03*a09);
  a09=(a09+a14);
  a09=(a09+a04);
  a09=(a09/a03);
  a09=(-a09);
  if (res[7]!=0) res[7][0]=a09;
  return 0;
}

CASADI_SYMBOL_EXPORT int shaft_deflection(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f7(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int shaft_deflection_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void shaft_deflection_release(int mem) {
}

CASADI_SYMBOL_EXPORT void shaft_deflection_incref(void) {
}

CASADI_SYMBOL_EXPORT void shaft_deflection_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int shaft_deflection_n_in(void) { return 9;}

CASADI_SYMBOL_EXPORT casadi_int shaft_deflection_n_out(void) { return 8;}

CASADI_SYMBOL_EXPORT casadi_real shaft_deflection_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* shaft_deflection_name_in(casadi_int i) {
  switch (i) {
    case 0: return "rotor_load_x";
    case 1: return "rotor_load_z";
    case 2: return "mesh_load_x";
    case 3: return "mesh_load_z";
    case 4: return "rotor_core_position";
    case 5: return "bearing_span";
    case 6: return "pinion_overhang";
    case 7: return "shaft_diameter";
    case 8: return "shaft_youngs_modulus";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* shaft_deflection_name_out(casadi_int i) {
  switch (i) {
    case 0: return "rotor_deflection_x";
    case 1: return "rotor_deflection_z";
    case 2: return "pinion_deflection_x";
    case 3: return "pinion_deflection_z";
    case 4: return "bearing_reaction_x_ndb";
    case 5: return "bearing_reaction_x_db";
    case 6: return "bearing_reaction_z_ndb";
    case 7: return "bearing_reaction_z_db";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* shaft_deflection_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    case 2: return casadi_s0;
    case 3: return casadi_s0;
    case 4: return casadi_s0;
    case 5: return casadi_s0;
    case 6: return casadi_s0;
    case 7: return casadi_s0;
    case 8: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* shaft_deflection_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    case 2: return casadi_s0;
    case 3: return casadi_s0;
    case 4: return casadi_s0;
    case 5: return casadi_s0;
    case 6: return casadi_s0;
    case 7: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int shaft_deflection_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 9;
  if (sz_res) *sz_res = 8;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int shaft_deflection_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 9*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 8*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* ump:(eccentricity_x,eccentricity_z,time,rotor_speed,air_gap,rotor_radius,rotor_core_length,mmf_amplitude,mmf_phase,vacuum_permeability)->(force_x,force_z,f1,f3c,f3s,f4c,f4s,d_force_x_d_eccentricity_x,d_force_x_d_eccentricity_z,d_force_z_d_eccentricity_x,d_force_z_d_eccentricity_z) */
static int casadi_f8(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a000, a001, a002, a003, a004, a005, a006, a007, a008, a009, a010, a011;
  casadi_real a012, a013, a014, a015, a016, a017, a018, a019, a020, a021, a022, a023;
  casadi_real a024, a025, a026, a027, a028, a029, a030, a031, a032, a033, a034, a035;
  casadi_real a036, a037, a038, a039, a040, a041, a042, a043, a044, a045, a046, a047;
  casadi_real a048, a049, a050, a051, a052, a053, a054, a055, a056, a057, a058, a059;
  casadi_real a060, a061, a062, a063, a064, a065, a066, a067, a068, a069, a070, a071;
  casadi_real a072, a073, a074, a075, a076, a077, a078, a079, a080, a081, a082, a083;
  casadi_real a084, a085, a086, a087, a088, a089, a090, a091, a092, a093, a094, a095;
  casadi_real a096, a097, a098, a099, a100, a101, a102, a103, a104, a105, a106, a107;
  casadi_real a108, a109, a110, a111, a112, a113, a114, a115, a116, a117, a118, a119;
  casadi_real a120, a121, a122, a123, a124, a125, a126, a127, a128, a129, a130, a131;
  casadi_real a132, a133, a134, a135, a136, a137, a138, a139, a140, a141, a142, a143;
  casadi_real a144, a145, a146, a147, a148, a149, a150, a151, a152, a153, a154, a155;
  casadi_real a156, a157, a158, a159, a160, a161, a162, a163, a164, a165, a166, a167;
  casadi_real a168, a169, a170, a171, a172;
  a000=1.0526315789473684e+00;
  a001=9.0249999999999997e-01;
  a002=arg[0]? arg[0][0] : 0;
  a003=casadi_sq(a002);
  a004=arg[1]? arg[1][0] : 0;
  a005=casadi_sq(a004);
  a006=(a003+a005);
  a007=arg[4]? arg[4][0] : 0;
  a008=casadi_sq(a007);
  a009=(a006/a008);
  a010=casadi_fmax(a001,a009);
  a011=sqrt(a010);
  a012=(a000*a011);
  a013=-3.9269908169872414e-01;
  a014=arg[6]? arg[6][0] : 0;
  a015=(a013*a014);
  a016=arg[5]? arg[5][0] : 0;
  a015=(a015*a016);
  a017=arg[7]? arg[7][0] : 0;
  a017=casadi_sq(a017);
  a015=(a015*a017);
  a018=arg[9]? arg[9][0] : 0;
  a015=(a015/a018);
  a019=9.4999999999999996e-01;
  a020=(a019*a002);
  a020=(a020/a007);
  a021=sqrt(a010);
  a020=(a020/a021);
  a022=(a001/a008);
  a022=(a022*a005);
  a022=(a022/a010);
  a023=-9.0249999999999997e-01;
  a024=(a023/a008);
  a024=(a024*a003);
  a024=(a024/a010);
  a022=(a022+a024);
  a020=(a020*a022);
  a024=1.7147499999999998e+00;
  a025=(a024*a002);
  a026=casadi_sq(a007);
  a026=(a007*a026);
  a025=(a025/a026);
  a025=(a025*a005);
  a027=-1.5000000000000000e+00;
  a028=pow(a010,a027);
  a025=(a025*a028);
  a020=(a020+a025);
  a025=4.;
  a029=arg[3]? arg[3][0] : 0;
  a029=(a025*a029);
  a030=arg[2]? arg[2][0] : 0;
  a029=(a029*a030);
  a030=sin(a029);
  a031=(a020*a030);
  a032=(a019*a004);
  a032=(a032/a007);
  a032=(a032/a021);
  a032=(a032*a022);
  a033=-1.7147499999999998e+00;
  a034=(a033*a004);
  a034=(a034/a026);
  a034=(a034*a003);
  a034=(a034*a028);
  a032=(a032+a034);
  a029=cos(a029);
  a034=(a032*a029);
  a031=(a031+a034);
  a015=(a015*a031);
  a034=8.;
  a035=(a034/a008);
  a036=casadi_sq(a018);
  a035=(a035*a036);
  a037=1.;
  a038=(a023/a008);
  a038=(a038/a010);
  a038=(a038*a006);
  a038=(a037+a038);
  a039=sqrt(a038);
  a039=(a037+a039);
  a040=casadi_sq(a039);
  a040=(a039*a040);
  a035=(a035/a040);
  a035=(a035/a038);
  a041=2.1614403506505475e+00;
  a042=casadi_sq(a007);
  a042=(a007*a042);
  a042=casadi_sq(a042);
  a042=(a007*a042);
  a042=casadi_sq(a042);
  a043=(a041/a042);
  a043=(a043*a036);
  a044=casadi_sq(a039);
  a044=(a039*a044);
  a044=casadi_sq(a044);
  a044=(a039*a044);
  a044=casadi_sq(a044);
  a044=(a039*a044);
  a043=(a043/a044);
  a043=(a043/a038);
  a045=casadi_sq(a006);
  a045=(a006*a045);
  a045=casadi_sq(a045);
  a043=(a043*a045);
  a046=casadi_sq(a010);
  a046=(a010*a046);
  a046=casadi_sq(a046);
  a043=(a043/a046);
  a035=(a035+a043);
  a043=3.2580249999999999e+00;
  a047=casadi_sq(a007);
  a047=(a007*a047);
  a047=casadi_sq(a047);
  a048=(a043/a047);
  a048=(a048*a036);
  a049=casadi_sq(a039);
  a049=(a039*a049);
  a049=casadi_sq(a049);
  a049=(a039*a049);
  a048=(a048/a049);
  a048=(a048/a038);
  a050=casadi_sq(a006);
  a048=(a048*a050);
  a051=casadi_sq(a010);
  a048=(a048/a051);
  a035=(a035+a048);
  a048=2.3949477569535151e+00;
  a052=casadi_sq(a007);
  a052=(a007*a052);
  a052=casadi_sq(a052);
  a052=casadi_sq(a052);
  a053=(a048/a052);
  a053=(a053*a036);
  a054=casadi_sq(a039);
  a054=(a039*a054);
  a054=casadi_sq(a054);
  a054=casadi_sq(a054);
  a054=(a039*a054);
  a053=(a053/a054);
  a053=(a053/a038);
  a055=casadi_sq(a006);
  a055=casadi_sq(a055);
  a055=(a006*a055);
  a053=(a053*a055);
  a056=casadi_sq(a010);
  a056=casadi_sq(a056);
  a056=(a010*a056);
  a053=(a053/a056);
  a035=(a035+a053);
  a053=2.6536817251562494e+00;
  a057=casadi_sq(a007);
  a057=casadi_sq(a057);
  a057=(a007*a057);
  a057=casadi_sq(a057);
  a058=(a053/a057);
  a058=(a058*a036);
  a059=casadi_sq(a039);
  a059=casadi_sq(a059);
  a059=(a039*a059);
  a059=casadi_sq(a059);
  a059=(a039*a059);
  a058=(a058/a059);
  a058=(a058/a038);
  a060=casadi_sq(a006);
  a060=casadi_sq(a060);
  a058=(a058*a060);
  a061=casadi_sq(a010);
  a061=casadi_sq(a061);
  a058=(a058/a061);
  a035=(a035+a058);
  a058=2.9403675624999996e+00;
  a062=casadi_sq(a007);
  a062=casadi_sq(a062);
  a062=casadi_sq(a062);
  a063=(a058/a062);
  a063=(a063*a036);
  a064=casadi_sq(a039);
  a064=casadi_sq(a064);
  a064=casadi_sq(a064);
  a064=(a039*a064);
  a063=(a063/a064);
  a063=(a063/a038);
  a065=casadi_sq(a006);
  a065=(a006*a065);
  a063=(a063*a065);
  a066=casadi_sq(a010);
  a066=(a010*a066);
  a063=(a063/a066);
  a035=(a035+a063);
  a063=3.6099999999999999e+00;
  a067=casadi_sq(a007);
  a067=casadi_sq(a067);
  a068=(a063/a067);
  a068=(a068*a036);
  a069=casadi_sq(a039);
  a069=casadi_sq(a069);
  a069=(a039*a069);
  a068=(a068/a069);
  a068=(a068/a038);
  a068=(a068/a010);
  a068=(a068*a006);
  a035=(a035+a068);
  a068=1.9506999164621190e+00;
  a070=casadi_sq(a007);
  a070=casadi_sq(a070);
  a070=casadi_sq(a070);
  a070=casadi_sq(a070);
  a071=(a068/a070);
  a071=(a071*a036);
  a072=casadi_sq(a039);
  a072=casadi_sq(a072);
  a072=casadi_sq(a072);
  a072=casadi_sq(a072);
  a072=(a039*a072);
  a071=(a071/a072);
  a071=(a071/a038);
  a073=casadi_sq(a006);
  a073=(a006*a073);
  a073=casadi_sq(a073);
  a073=(a006*a073);
  a071=(a071*a073);
  a074=casadi_sq(a010);
  a074=(a010*a074);
  a074=casadi_sq(a074);
  a074=(a010*a074);
  a071=(a071/a074);
  a035=(a035+a071);
  a015=(a015*a035);
  a071=arg[8]? arg[8][0] : 0;
  a071=(2.*a071);
  a075=sin(a071);
  a015=(a015*a075);
  a076=(a013*a014);
  a076=(a076*a016);
  a076=(a076*a017);
  a076=(a076/a018);
  a077=(a019*a004);
  a077=(a077/a007);
  a077=(a077/a021);
  a078=(a019*a004);
  a078=(a078/a007);
  a078=(a078/a021);
  a078=(a078*a032);
  a079=-9.4999999999999996e-01;
  a080=(a079*a002);
  a080=(a080/a007);
  a080=(a080/a021);
  a080=(a080*a020);
  a078=(a078+a080);
  a077=(a077*a078);
  a080=(a079*a002);
  a080=(a080/a007);
  a080=(a080/a021);
  a081=(a019*a002);
  a081=(a081/a007);
  a081=(a081/a021);
  a081=(a081*a032);
  a082=(a019*a004);
  a082=(a082/a007);
  a082=(a082/a021);
  a082=(a082*a020);
  a081=(a081+a082);
  a080=(a080*a081);
  a077=(a077+a080);
  a080=(a077*a030);
  a082=(a019*a002);
  a082=(a082/a007);
  a082=(a082/a021);
  a082=(a082*a078);
  a083=(a019*a004);
  a083=(a083/a007);
  a083=(a083/a021);
  a083=(a083*a081);
  a082=(a082+a083);
  a083=(a082*a029);
  a080=(a080-a083);
  a076=(a076*a080);
  a083=12.;
  a084=(a083/a008);
  a084=(a084*a036);
  a084=(a084/a069);
  a084=(a084/a038);
  a085=(a043/a047);
  a085=(a085*a036);
  a085=(a085/a064);
  a085=(a085/a038);
  a085=(a085*a050);
  a085=(a085/a051);
  a084=(a084+a085);
  a085=(a048/a052);
  a085=(a085*a036);
  a085=(a085/a044);
  a085=(a085/a038);
  a085=(a085*a055);
  a085=(a085/a056);
  a084=(a084+a085);
  a085=(a053/a057);
  a085=(a085*a036);
  a085=(a085/a054);
  a085=(a085/a038);
  a085=(a085*a060);
  a085=(a085/a061);
  a084=(a084+a085);
  a085=(a058/a062);
  a085=(a085*a036);
  a085=(a085/a059);
  a085=(a085/a038);
  a085=(a085*a065);
  a085=(a085/a066);
  a084=(a084+a085);
  a085=(a063/a067);
  a085=(a085*a036);
  a085=(a085/a049);
  a085=(a085/a038);
  a085=(a085/a010);
  a085=(a085*a006);
  a084=(a084+a085);
  a076=(a076*a084);
  a071=cos(a071);
  a076=(a076*a071);
  a015=(a015+a076);
  a076=3.9269908169872414e-01;
  a085=(a076*a014);
  a085=(a085*a016);
  a085=(a085*a017);
  a085=(a085/a018);
  a082=(a082*a030);
  a077=(a077*a029);
  a082=(a082+a077);
  a085=(a085*a082);
  a085=(a085*a084);
  a085=(a085*a075);
  a015=(a015+a085);
  a085=(a076*a014);
  a085=(a085*a016);
  a085=(a085*a017);
  a085=(a085/a018);
  a077=(a032*a030);
  a086=(a020*a029);
  a077=(a077-a086);
  a085=(a085*a077);
  a085=(a085*a035);
  a085=(a085*a071);
  a015=(a015+a085);
  a085=7.4612825522757587e-01;
  a086=(a085*a002);
  a086=(a086*a014);
  a086=(a086*a016);
  a086=(a086/a007);
  a086=(a086*a017);
  a086=(a086/a018);
  a086=(a086/a021);
  a087=(a025/a008);
  a087=(a087*a036);
  a087=(a087/a039);
  a087=(a087/a038);
  a088=(a041/a042);
  a088=(a088*a036);
  a088=(a088/a054);
  a088=(a088/a038);
  a088=(a088*a045);
  a088=(a088/a046);
  a087=(a087+a088);
  a088=1.5888572738328737e+00;
  a089=casadi_sq(a007);
  a089=casadi_sq(a089);
  a089=(a007*a089);
  a089=casadi_sq(a089);
  a089=casadi_sq(a089);
  a090=(a088/a089);
  a090=(a090*a036);
  a091=casadi_sq(a039);
  a091=casadi_sq(a091);
  a091=casadi_sq(a091);
  a091=(a039*a091);
  a091=casadi_sq(a091);
  a091=(a039*a091);
  a090=(a090/a091);
  a090=(a090/a038);
  a092=casadi_sq(a006);
  a092=casadi_sq(a092);
  a092=casadi_sq(a092);
  a092=(a006*a092);
  a090=(a090*a092);
  a093=casadi_sq(a010);
  a093=casadi_sq(a093);
  a093=casadi_sq(a093);
  a093=(a010*a093);
  a090=(a090/a093);
  a087=(a087+a090);
  a090=(a043/a047);
  a090=(a090*a036);
  a090=(a090/a069);
  a090=(a090/a038);
  a090=(a090*a050);
  a090=(a090/a051);
  a087=(a087+a090);
  a090=(a048/a052);
  a090=(a090*a036);
  a090=(a090/a059);
  a090=(a090/a038);
  a090=(a090*a055);
  a090=(a090/a056);
  a087=(a087+a090);
  a090=(a053/a057);
  a090=(a090*a036);
  a090=(a090/a064);
  a090=(a090/a038);
  a090=(a090*a060);
  a090=(a090/a061);
  a087=(a087+a090);
  a090=(a058/a062);
  a090=(a090*a036);
  a090=(a090/a049);
  a090=(a090/a038);
  a090=(a090*a065);
  a090=(a090/a066);
  a087=(a087+a090);
  a090=1.7605066746070623e+00;
  a094=casadi_sq(a007);
  a094=casadi_sq(a094);
  a094=casadi_sq(a094);
  a094=(a007*a094);
  a094=casadi_sq(a094);
  a095=(a090/a094);
  a095=(a095*a036);
  a095=(a095/a072);
  a095=(a095/a038);
  a096=casadi_sq(a006);
  a096=casadi_sq(a096);
  a096=casadi_sq(a096);
  a095=(a095*a096);
  a097=casadi_sq(a010);
  a097=casadi_sq(a097);
  a097=casadi_sq(a097);
  a095=(a095/a097);
  a087=(a087+a095);
  a095=(a063/a067);
  a095=(a095*a036);
  a095=(a095/a040);
  a095=(a095/a038);
  a095=(a095/a010);
  a095=(a095*a006);
  a087=(a087+a095);
  a095=(a068/a070);
  a095=(a095*a036);
  a095=(a095/a044);
  a095=(a095/a038);
  a095=(a095*a073);
  a095=(a095/a074);
  a087=(a087+a095);
  a086=(a086*a087);
  a015=(a015+a086);
  a012=(a012*a015);
  if (res[0]!=0) res[0][0]=a012;
  a012=(a000*a011);
  a086=(a076*a014);
  a086=(a086*a016);
  a086=(a086*a017);
  a086=(a086/a018);
  a086=(a086*a031);
  a086=(a086*a035);
  a086=(a086*a071);
  a095=(a076*a014);
  a095=(a095*a016);
  a095=(a095*a017);
  a095=(a095/a018);
  a095=(a095*a082);
  a095=(a095*a084);
  a095=(a095*a071);
  a086=(a086+a095);
  a095=(a076*a014);
  a095=(a095*a016);
  a095=(a095*a017);
  a095=(a095/a018);
  a095=(a095*a077);
  a095=(a095*a035);
  a095=(a095*a075);
  a086=(a086+a095);
  a095=(a076*a014);
  a095=(a095*a016);
  a095=(a095*a017);
  a095=(a095/a018);
  a095=(a095*a080);
  a095=(a095*a084);
  a095=(a095*a075);
  a086=(a086+a095);
  a095=(a085*a004);
  a095=(a095*a014);
  a095=(a095*a016);
  a095=(a095/a007);
  a095=(a095*a017);
  a095=(a095/a018);
  a095=(a095/a021);
  a095=(a095*a087);
  a086=(a086+a095);
  a012=(a012*a086);
  if (res[1]!=0) res[1][0]=a012;
  a012=7.8539816339744817e-01;
  a012=(a012*a014);
  a012=(a012*a016);
  a012=(a012*a017);
  a012=(a012/a018);
  a095=sqrt(a006);
  a012=(a012*a095);
  a095=casadi_fabs(a007);
  a012=(a012/a095);
  a012=(a012*a087);
  if (res[2]!=0) res[2][0]=a012;
  a012=3.5441092123309847e-01;
  a098=(a012*a014);
  a098=(a098*a016);
  a098=(a098/a067);
  a098=(a098*a017);
  a098=(a098/a018);
  a099=1.5000000000000000e+00;
  a099=pow(a006,a099);
  a098=(a098*a099);
  a098=(a098/a010);
  a098=(a098*a035);
  a098=(a098*a095);
  a098=(a098*a071);
  if (res[3]!=0) res[3][0]=a098;
  a012=(a012*a014);
  a012=(a012*a016);
  a012=(a012/a067);
  a012=(a012*a017);
  a012=(a012/a018);
  a012=(a012*a099);
  a012=(a012/a010);
  a012=(a012*a035);
  a012=(a012*a095);
  a012=(a012*a075);
  if (res[4]!=0) res[4][0]=a012;
  a012=3.1985585641287129e-01;
  a099=(a012*a014);
  a099=(a099*a016);
  a099=(a099/a047);
  a099=(a099*a017);
  a099=(a099/a018);
  a098=2.5000000000000000e+00;
  a098=pow(a006,a098);
  a099=(a099*a098);
  a099=(a099/a051);
  a099=(a099*a084);
  a099=(a099*a095);
  a099=(a099*a071);
  if (res[5]!=0) res[5][0]=a099;
  a012=(a012*a014);
  a012=(a012*a016);
  a012=(a012/a047);
  a012=(a012*a017);
  a012=(a012/a018);
  a012=(a012*a098);
  a012=(a012/a051);
  a012=(a012*a084);
  a012=(a012*a095);
  a012=(a012*a075);
  if (res[6]!=0) res[6][0]=a012;
  a012=(a000*a011);
  a095=(a013*a014);
  a095=(a095*a016);
  a095=(a095*a017);
  a095=(a095/a018);
  a095=(a095*a031);
  a098=-24.;
  a099=(a098/a008);
  a099=(a099*a036);
  a100=casadi_sq(a039);
  a100=casadi_sq(a100);
  a099=(a099/a100);
  a027=pow(a038,a027);
  a099=(a099*a027);
  a101=(a023*a002);
  a101=(a101/a008);
  a101=(a101/a010);
  a102=(a001*a002);
  a102=(a102/a067);
  a102=(a102/a051);
  a102=(a102*a006);
  a103=0.;
  a009=(a023+a009);
  a104=(a103<a009);
  a037=(a104?a037:0);
  a104=(!a104);
  a009=(a009<a103);
  a009=(!a009);
  a103=5.0000000000000000e-01;
  a009=(a009?a103:0);
  a104=(a104?a009:0);
  a037=(a037+a104);
  a102=(a102*a037);
  a101=(a101+a102);
  a099=(a099*a101);
  a102=(a034/a008);
  a102=(a102*a036);
  a102=(a102/a040);
  a104=casadi_sq(a038);
  a102=(a102/a104);
  a009=1.8049999999999999e+00;
  a103=(a009*a002);
  a103=(a103/a008);
  a103=(a103/a010);
  a105=-1.8049999999999999e+00;
  a106=(a105*a002);
  a106=(a106/a067);
  a106=(a106/a051);
  a106=(a106*a006);
  a106=(a106*a037);
  a103=(a103+a106);
  a102=(a102*a103);
  a099=(a099+a102);
  a102=7.2199999999999998e+00;
  a106=(a102*a002);
  a106=(a106/a067);
  a106=(a106*a036);
  a106=(a106/a069);
  a106=(a106/a038);
  a106=(a106/a010);
  a099=(a099+a106);
  a106=(a041/a042);
  a106=(a106*a036);
  a106=(a106/a044);
  a106=(a106/a104);
  a106=(a106*a045);
  a106=(a106/a046);
  a106=(a106*a103);
  a099=(a099+a106);
  a106=(a043/a047);
  a106=(a106*a036);
  a106=(a106/a049);
  a106=(a106/a104);
  a106=(a106*a050);
  a106=(a106/a051);
  a106=(a106*a103);
  a099=(a099+a106);
  a106=1.3032100000000000e+01;
  a107=(a106*a002);
  a107=(a107/a047);
  a107=(a107*a036);
  a107=(a107/a049);
  a107=(a107/a038);
  a107=(a107/a051);
  a107=(a107*a006);
  a099=(a099+a107);
  a107=(a048/a052);
  a107=(a107*a036);
  a107=(a107/a054);
  a107=(a107/a104);
  a107=(a107*a055);
  a107=(a107/a056);
  a107=(a107*a103);
  a099=(a099+a107);
  a107=2.5937284207806570e+01;
  a108=(a107*a002);
  a108=(a108/a042);
  a108=(a108*a036);
  a108=(a108/a044);
  a108=(a108/a038);
  a108=(a108*a055);
  a108=(a108/a046);
  a099=(a099+a108);
  a108=1.7642205374999996e+01;
  a109=(a108*a002);
  a109=(a109/a062);
  a109=(a109*a036);
  a109=(a109/a064);
  a109=(a109/a038);
  a109=(a109*a050);
  a109=(a109/a066);
  a099=(a099+a109);
  a109=(a053/a057);
  a109=(a109*a036);
  a109=(a109/a059);
  a109=(a109/a104);
  a109=(a109*a060);
  a109=(a109/a061);
  a109=(a109*a103);
  a099=(a099+a109);
  a109=2.1229453801249996e+01;
  a110=(a109*a002);
  a110=(a110/a057);
  a110=(a110*a036);
  a110=(a110/a059);
  a110=(a110/a038);
  a110=(a110*a065);
  a110=(a110/a061);
  a099=(a099+a110);
  a110=(a058/a062);
  a110=(a110*a036);
  a110=(a110/a064);
  a110=(a110/a104);
  a110=(a110*a065);
  a110=(a110/a066);
  a110=(a110*a103);
  a099=(a099+a110);
  a110=2.7309798830469667e+01;
  a111=(a110*a002);
  a111=(a111/a070);
  a111=(a111*a036);
  a111=(a111/a072);
  a111=(a111/a038);
  a111=(a111*a045);
  a111=(a111/a074);
  a099=(a099+a111);
  a111=2.3949477569535151e+01;
  a112=(a111*a002);
  a112=(a112/a052);
  a112=(a112*a036);
  a112=(a112/a054);
  a112=(a112/a038);
  a112=(a112*a060);
  a112=(a112/a056);
  a099=(a099+a112);
  a112=(a063/a067);
  a112=(a112*a036);
  a112=(a112/a069);
  a112=(a112/a104);
  a112=(a112/a010);
  a112=(a112*a006);
  a112=(a112*a103);
  a099=(a099+a112);
  a112=(a068/a070);
  a112=(a112*a036);
  a112=(a112/a072);
  a112=(a112/a104);
  a112=(a112*a073);
  a112=(a112/a074);
  a112=(a112*a103);
  a099=(a099+a112);
  a112=-2.9190498976718743e+01;
  a113=(a112/a057);
  a113=(a113*a036);
  a114=casadi_sq(a039);
  a114=(a039*a114);
  a114=casadi_sq(a114);
  a114=casadi_sq(a114);
  a113=(a113/a114);
  a113=(a113*a027);
  a113=(a113*a060);
  a113=(a113/a061);
  a113=(a113*a101);
  a099=(a099+a113);
  a113=-3.2421605259758209e+01;
  a115=(a113/a042);
  a115=(a115*a036);
  a116=casadi_sq(a039);
  a116=casadi_sq(a116);
  a116=casadi_sq(a116);
  a116=casadi_sq(a116);
  a115=(a115/a116);
  a115=(a115*a027);
  a115=(a115*a045);
  a115=(a115/a046);
  a115=(a115*a101);
  a099=(a099+a115);
  a115=-2.6463308062499998e+01;
  a117=(a115/a062);
  a117=(a117*a036);
  a118=casadi_sq(a039);
  a118=casadi_sq(a118);
  a118=(a039*a118);
  a118=casadi_sq(a118);
  a117=(a117/a118);
  a117=(a117*a027);
  a117=(a117*a065);
  a117=(a117/a066);
  a117=(a117*a101);
  a099=(a099+a117);
  a117=-3.1134320840395695e+01;
  a119=(a117/a052);
  a119=(a119*a036);
  a120=casadi_sq(a039);
  a120=(a039*a120);
  a120=casadi_sq(a120);
  a120=(a039*a120);
  a120=casadi_sq(a120);
  a119=(a119/a120);
  a119=(a119*a027);
  a119=(a119*a055);
  a119=(a119/a056);
  a119=(a119*a101);
  a099=(a099+a119);
  a119=-3.3161898579856022e+01;
  a121=(a119/a070);
  a121=(a121*a036);
  a122=casadi_sq(a039);
  a122=casadi_sq(a122);
  a122=casadi_sq(a122);
  a122=(a039*a122);
  a122=casadi_sq(a122);
  a121=(a121/a122);
  a121=(a121*a027);
  a121=(a121*a073);
  a121=(a121/a074);
  a121=(a121*a101);
  a099=(a099+a121);
  a121=-1.8050000000000001e+01;
  a123=(a121/a067);
  a123=(a123*a036);
  a124=casadi_sq(a039);
  a124=(a039*a124);
  a124=casadi_sq(a124);
  a123=(a123/a124);
  a123=(a123*a027);
  a123=(a123/a010);
  a123=(a123*a006);
  a123=(a123*a101);
  a099=(a099+a123);
  a123=-2.2806175000000000e+01;
  a125=(a123/a047);
  a125=(a125*a036);
  a126=casadi_sq(a039);
  a126=casadi_sq(a126);
  a126=casadi_sq(a126);
  a125=(a125/a126);
  a125=(a125*a027);
  a125=(a125*a050);
  a125=(a125/a051);
  a125=(a125*a101);
  a099=(a099+a125);
  a125=-1.3032100000000000e+01;
  a127=(a125*a002);
  a127=(a127/a062);
  a127=(a127*a036);
  a127=(a127/a049);
  a127=(a127/a038);
  a127=(a127*a050);
  a127=(a127/a066);
  a127=(a127*a037);
  a099=(a099+a127);
  a127=-2.5937284207806570e+01;
  a128=(a127*a002);
  a128=(a128/a070);
  a128=(a128*a036);
  a128=(a128/a044);
  a128=(a128/a038);
  a128=(a128*a045);
  a128=(a128/a074);
  a128=(a128*a037);
  a099=(a099+a128);
  a128=-1.7642205374999996e+01;
  a129=(a128*a002);
  a129=(a129/a057);
  a129=(a129*a036);
  a129=(a129/a064);
  a129=(a129/a038);
  a129=(a129*a065);
  a129=(a129/a061);
  a129=(a129*a037);
  a099=(a099+a129);
  a129=-2.1229453801249996e+01;
  a130=(a129*a002);
  a130=(a130/a052);
  a130=(a130*a036);
  a130=(a130/a059);
  a130=(a130/a038);
  a130=(a130*a060);
  a130=(a130/a056);
  a130=(a130*a037);
  a099=(a099+a130);
  a130=-2.7309798830469667e+01;
  a131=(a130*a002);
  a131=(a131/a094);
  a131=(a131*a036);
  a131=(a131/a072);
  a131=(a131/a038);
  a131=(a131*a073);
  a131=(a131/a097);
  a131=(a131*a037);
  a099=(a099+a131);
  a131=-2.3949477569535151e+01;
  a132=(a131*a002);
  a132=(a132/a042);
  a132=(a132*a036);
  a132=(a132/a054);
  a132=(a132/a038);
  a132=(a132*a055);
  a132=(a132/a046);
  a132=(a132*a037);
  a099=(a099+a132);
  a132=-7.2199999999999998e+00;
  a133=(a132*a002);
  a133=(a133/a047);
  a133=(a133*a036);
  a133=(a133/a069);
  a133=(a133/a038);
  a133=(a133/a051);
  a133=(a133*a006);
  a133=(a133*a037);
  a099=(a099+a133);
  a095=(a095*a099);
  a095=(a095*a075);
  a133=(a013*a014);
  a133=(a133*a016);
  a133=(a133*a017);
  a133=(a133/a018);
  a133=(a133*a080);
  a134=-60.;
  a135=(a134/a008);
  a135=(a135*a036);
  a135=(a135/a124);
  a135=(a135*a027);
  a135=(a135*a101);
  a136=(a083/a008);
  a136=(a136*a036);
  a136=(a136/a069);
  a136=(a136/a104);
  a136=(a136*a103);
  a135=(a135+a136);
  a136=(a102*a002);
  a136=(a136/a067);
  a136=(a136*a036);
  a136=(a136/a049);
  a136=(a136/a038);
  a136=(a136/a010);
  a135=(a135+a136);
  a136=(a043/a047);
  a136=(a136*a036);
  a136=(a136/a064);
  a136=(a136/a104);
  a136=(a136*a050);
  a136=(a136/a051);
  a136=(a136*a103);
  a135=(a135+a136);
  a136=(a106*a002);
  a136=(a136/a047);
  a136=(a136*a036);
  a136=(a136/a064);
  a136=(a136/a038);
  a136=(a136/a051);
  a136=(a136*a006);
  a135=(a135+a136);
  a136=(a048/a052);
  a136=(a136*a036);
  a136=(a136/a044);
  a136=(a136/a104);
  a136=(a136*a055);
  a136=(a136/a056);
  a136=(a136*a103);
  a135=(a135+a136);
  a136=(a108*a002);
  a136=(a136/a062);
  a136=(a136*a036);
  a136=(a136/a059);
  a136=(a136/a038);
  a136=(a136*a050);
  a136=(a136/a066);
  a135=(a135+a136);
  a136=(a053/a057);
  a136=(a136*a036);
  a136=(a136/a054);
  a136=(a136/a104);
  a136=(a136*a060);
  a136=(a136/a061);
  a136=(a136*a103);
  a135=(a135+a136);
  a136=(a109*a002);
  a136=(a136/a057);
  a136=(a136*a036);
  a136=(a136/a054);
  a136=(a136/a038);
  a136=(a136*a065);
  a136=(a136/a061);
  a135=(a135+a136);
  a136=(a058/a062);
  a136=(a136*a036);
  a136=(a136/a059);
  a136=(a136/a104);
  a136=(a136*a065);
  a136=(a136/a066);
  a136=(a136*a103);
  a135=(a135+a136);
  a136=(a111*a002);
  a136=(a136/a052);
  a136=(a136*a036);
  a136=(a136/a044);
  a136=(a136/a038);
  a136=(a136*a060);
  a136=(a136/a056);
  a135=(a135+a136);
  a136=(a063/a067);
  a136=(a136*a036);
  a136=(a136/a049);
  a136=(a136/a104);
  a136=(a136/a010);
  a136=(a136*a006);
  a136=(a136*a103);
  a135=(a135+a136);
  a136=-3.5924216354302729e+01;
  a137=(a136/a052);
  a137=(a137*a036);
  a137=(a137/a116);
  a137=(a137*a027);
  a137=(a137*a055);
  a137=(a137/a056);
  a137=(a137*a101);
  a135=(a135+a137);
  a137=-3.2344043187499999e+01;
  a138=(a137/a062);
  a138=(a138*a036);
  a138=(a138/a114);
  a138=(a138*a027);
  a138=(a138*a065);
  a138=(a138/a066);
  a138=(a138*a101);
  a135=(a135+a138);
  a138=-3.4497862427031244e+01;
  a139=(a138/a057);
  a139=(a139*a036);
  a139=(a139/a120);
  a139=(a139*a027);
  a139=(a139*a060);
  a139=(a139/a061);
  a139=(a139*a101);
  a135=(a135+a139);
  a139=-2.5270000000000000e+01;
  a140=(a139/a067);
  a140=(a140*a036);
  a140=(a140/a126);
  a140=(a140*a027);
  a140=(a140/a010);
  a140=(a140*a006);
  a140=(a140*a101);
  a135=(a135+a140);
  a140=-2.9322225000000000e+01;
  a141=(a140/a047);
  a141=(a141*a036);
  a141=(a141/a118);
  a141=(a141*a027);
  a141=(a141*a050);
  a141=(a141/a051);
  a141=(a141*a101);
  a135=(a135+a141);
  a141=(a125*a002);
  a141=(a141/a062);
  a141=(a141*a036);
  a141=(a141/a064);
  a141=(a141/a038);
  a141=(a141*a050);
  a141=(a141/a066);
  a141=(a141*a037);
  a135=(a135+a141);
  a141=(a128*a002);
  a141=(a141/a057);
  a141=(a141*a036);
  a141=(a141/a059);
  a141=(a141/a038);
  a141=(a141*a065);
  a141=(a141/a061);
  a141=(a141*a037);
  a135=(a135+a141);
  a141=(a129*a002);
  a141=(a141/a052);
  a141=(a141*a036);
  a141=(a141/a054);
  a141=(a141/a038);
  a141=(a141*a060);
  a141=(a141/a056);
  a141=(a141*a037);
  a135=(a135+a141);
  a141=(a131*a002);
  a141=(a141/a042);
  a141=(a141*a036);
  a141=(a141/a044);
  a141=(a141/a038);
  a141=(a141*a055);
  a141=(a141/a046);
  a141=(a141*a037);
  a135=(a135+a141);
  a141=(a132*a002);
  a141=(a141/a047);
  a141=(a141*a036);
  a141=(a141/a049);
  a141=(a141/a038);
  a141=(a141/a051);
  a141=(a141*a006);
  a141=(a141*a037);
  a135=(a135+a141);
  a133=(a133*a135);
  a133=(a133*a071);
  a095=(a095+a133);
  a133=(a013*a014);
  a133=(a133*a016);
  a133=(a133*a017);
  a133=(a133/a018);
  a141=(a019*a004);
  a141=(a141/a007);
  a141=(a141/a021);
  a142=(a105*a002);
  a142=(a142/a008);
  a142=(a142/a010);
  a143=(a009/a067);
  a144=casadi_sq(a002);
  a144=(a002*a144);
  a143=(a143*a144);
  a143=(a143/a051);
  a143=(a143*a037);
  a142=(a142+a143);
  a143=(a105*a002);
  a143=(a143/a067);
  a143=(a143*a005);
  a143=(a143/a051);
  a143=(a143*a037);
  a142=(a142+a143);
  a141=(a141*a142);
  a143=-3.4294999999999995e+00;
  a143=(a143*a002);
  a143=(a143*a004);
  a143=(a143/a026);
  a143=(a143*a028);
  a141=(a141+a143);
  a143=5.1442499999999995e+00;
  a145=(a143*a004);
  a146=casadi_sq(a007);
  a146=casadi_sq(a146);
  a146=(a007*a146);
  a145=(a145/a146);
  a145=(a145*a144);
  a144=-2.5000000000000000e+00;
  a144=pow(a010,a144);
  a145=(a145*a144);
  a145=(a145*a037);
  a141=(a141+a145);
  a145=(a079*a002);
  a145=(a145*a004);
  a145=(a145/a026);
  a145=(a145*a028);
  a145=(a145*a022);
  a145=(a145*a037);
  a141=(a141+a145);
  a147=(a141*a029);
  a148=(a019/a007);
  a148=(a148/a021);
  a148=(a148*a022);
  a024=(a024/a026);
  a024=(a024*a005);
  a024=(a024*a028);
  a024=(a148+a024);
  a149=(a019*a002);
  a149=(a149/a007);
  a149=(a149/a021);
  a149=(a149*a142);
  a024=(a024+a149);
  a149=-5.1442499999999995e+00;
  a142=(a149/a146);
  a142=(a142*a003);
  a142=(a142*a005);
  a142=(a142*a144);
  a142=(a142*a037);
  a024=(a024+a142);
  a142=(a079/a026);
  a142=(a142*a003);
  a142=(a142*a028);
  a142=(a142*a022);
  a142=(a142*a037);
  a024=(a024+a142);
  a142=(a024*a030);
  a147=(a147+a142);
  a133=(a133*a147);
  a133=(a133*a035);
  a133=(a133*a075);
  a095=(a095+a133);
  a133=(a013*a014);
  a133=(a133*a016);
  a133=(a133*a017);
  a133=(a133/a018);
  a142=(a079/a007);
  a142=(a142/a021);
  a142=(a142*a081);
  a150=(a019*a004);
  a150=(a150/a007);
  a150=(a150/a021);
  a151=(a079/a007);
  a151=(a151/a021);
  a151=(a151*a020);
  a152=(a019*a004);
  a152=(a152/a007);
  a152=(a152/a021);
  a152=(a152*a141);
  a151=(a151+a152);
  a152=(a079*a002);
  a152=(a152/a007);
  a152=(a152/a021);
  a152=(a152*a024);
  a151=(a151+a152);
  a152=(a019/a026);
  a152=(a152*a003);
  a152=(a152*a028);
  a152=(a152*a020);
  a152=(a152*a037);
  a151=(a151+a152);
  a152=(a079*a002);
  a152=(a152*a004);
  a152=(a152/a026);
  a152=(a152*a028);
  a152=(a152*a032);
  a152=(a152*a037);
  a151=(a151+a152);
  a150=(a150*a151);
  a142=(a142+a150);
  a150=(a079*a002);
  a150=(a150/a007);
  a150=(a150/a021);
  a153=(a019/a007);
  a153=(a153/a021);
  a153=(a153*a032);
  a154=(a019*a002);
  a154=(a154/a007);
  a154=(a154/a021);
  a154=(a154*a141);
  a154=(a153+a154);
  a155=(a019*a004);
  a155=(a155/a007);
  a155=(a155/a021);
  a155=(a155*a024);
  a154=(a154+a155);
  a155=(a079/a026);
  a155=(a155*a003);
  a155=(a155*a028);
  a155=(a155*a032);
  a155=(a155*a037);
  a154=(a154+a155);
  a155=(a079*a002);
  a155=(a155*a004);
  a155=(a155/a026);
  a155=(a155*a028);
  a155=(a155*a020);
  a155=(a155*a037);
  a154=(a154+a155);
  a150=(a150*a154);
  a142=(a142+a150);
  a150=(a019/a026);
  a150=(a150*a003);
  a150=(a150*a028);
  a150=(a150*a081);
  a150=(a150*a037);
  a142=(a142+a150);
  a150=(a079*a002);
  a150=(a150*a004);
  a150=(a150/a026);
  a150=(a150*a028);
  a150=(a150*a078);
  a150=(a150*a037);
  a142=(a142+a150);
  a155=(a142*a030);
  a156=(a019/a007);
  a156=(a156/a021);
  a156=(a156*a078);
  a157=(a019*a002);
  a157=(a157/a007);
  a157=(a157/a021);
  a157=(a157*a151);
  a157=(a156+a157);
  a151=(a019*a004);
  a151=(a151/a007);
  a151=(a151/a021);
  a151=(a151*a154);
  a157=(a157+a151);
  a151=(a079/a026);
  a151=(a151*a003);
  a151=(a151*a028);
  a151=(a151*a078);
  a151=(a151*a037);
  a157=(a157+a151);
  a151=(a079*a002);
  a151=(a151*a004);
  a151=(a151/a026);
  a151=(a151*a028);
  a151=(a151*a081);
  a151=(a151*a037);
  a157=(a157+a151);
  a151=(a157*a029);
  a155=(a155-a151);
  a133=(a133*a155);
  a133=(a133*a084);
  a133=(a133*a071);
  a095=(a095+a133);
  a133=(a076*a014);
  a133=(a133*a016);
  a133=(a133*a017);
  a133=(a133/a018);
  a133=(a133*a082);
  a133=(a133*a135);
  a133=(a133*a075);
  a095=(a095+a133);
  a133=(a076*a014);
  a133=(a133*a016);
  a133=(a133*a017);
  a133=(a133/a018);
  a133=(a133*a077);
  a133=(a133*a099);
  a133=(a133*a071);
  a095=(a095+a133);
  a133=(a076*a014);
  a133=(a133*a016);
  a133=(a133*a017);
  a133=(a133/a018);
  a141=(a141*a030);
  a024=(a024*a029);
  a141=(a141-a024);
  a133=(a133*a141);
  a133=(a133*a035);
  a133=(a133*a071);
  a095=(a095+a133);
  a133=(a076*a014);
  a133=(a133*a016);
  a133=(a133*a017);
  a133=(a133/a018);
  a157=(a157*a030);
  a142=(a142*a029);
  a157=(a157+a142);
  a133=(a133*a157);
  a133=(a133*a084);
  a133=(a133*a075);
  a095=(a095+a133);
  a133=(a085*a014);
  a133=(a133*a016);
  a133=(a133/a007);
  a133=(a133*a017);
  a133=(a133/a018);
  a133=(a133/a021);
  a133=(a133*a087);
  a095=(a095+a133);
  a142=(a085*a002);
  a142=(a142*a014);
  a142=(a142*a016);
  a142=(a142/a007);
  a142=(a142*a017);
  a142=(a142/a018);
  a142=(a142/a021);
  a024=-4.;
  a151=(a024/a008);
  a151=(a151*a036);
  a154=casadi_sq(a039);
  a151=(a151/a154);
  a151=(a151*a027);
  a151=(a151*a101);
  a158=(a025/a008);
  a158=(a158*a036);
  a158=(a158/a039);
  a158=(a158/a104);
  a158=(a158*a103);
  a151=(a151+a158);
  a158=(a102*a002);
  a158=(a158/a067);
  a158=(a158*a036);
  a158=(a158/a040);
  a158=(a158/a038);
  a158=(a158/a010);
  a151=(a151+a158);
  a158=(a041/a042);
  a158=(a158*a036);
  a158=(a158/a054);
  a158=(a158/a104);
  a158=(a158*a045);
  a158=(a158/a046);
  a158=(a158*a103);
  a151=(a151+a158);
  a158=(a088/a089);
  a158=(a158*a036);
  a158=(a158/a091);
  a158=(a158/a104);
  a158=(a158*a092);
  a158=(a158/a093);
  a158=(a158*a103);
  a151=(a151+a158);
  a158=(a043/a047);
  a158=(a158*a036);
  a158=(a158/a069);
  a158=(a158/a104);
  a158=(a158*a050);
  a158=(a158/a051);
  a158=(a158*a103);
  a151=(a151+a158);
  a158=(a106*a002);
  a158=(a158/a047);
  a158=(a158*a036);
  a158=(a158/a069);
  a158=(a158/a038);
  a158=(a158/a051);
  a158=(a158*a006);
  a151=(a151+a158);
  a158=(a048/a052);
  a158=(a158*a036);
  a158=(a158/a059);
  a158=(a158/a104);
  a158=(a158*a055);
  a158=(a158/a056);
  a158=(a158*a103);
  a151=(a151+a158);
  a158=(a107*a002);
  a158=(a158/a042);
  a158=(a158*a036);
  a158=(a158/a054);
  a158=(a158/a038);
  a158=(a158*a055);
  a158=(a158/a046);
  a151=(a151+a158);
  a158=(a108*a002);
  a158=(a158/a062);
  a158=(a158*a036);
  a158=(a158/a049);
  a158=(a158/a038);
  a158=(a158*a050);
  a158=(a158/a066);
  a151=(a151+a158);
  a158=(a053/a057);
  a158=(a158*a036);
  a158=(a158/a064);
  a158=(a158/a104);
  a158=(a158*a060);
  a158=(a158/a061);
  a158=(a158*a103);
  a151=(a151+a158);
  a158=(a109*a002);
  a158=(a158/a057);
  a158=(a158*a036);
  a158=(a158/a064);
  a158=(a158/a038);
  a158=(a158*a065);
  a158=(a158/a061);
  a151=(a151+a158);
  a158=(a058/a062);
  a158=(a158*a036);
  a158=(a158/a049);
  a158=(a158/a104);
  a158=(a158*a065);
  a158=(a158/a066);
  a158=(a158*a103);
  a151=(a151+a158);
  a158=(a110*a002);
  a158=(a158/a070);
  a158=(a158*a036);
  a158=(a158/a044);
  a158=(a158/a038);
  a158=(a158*a045);
  a158=(a158/a074);
  a151=(a151+a158);
  a158=(a111*a002);
  a158=(a158/a052);
  a158=(a158*a036);
  a158=(a158/a059);
  a158=(a158/a038);
  a158=(a158*a060);
  a158=(a158/a056);
  a151=(a151+a158);
  a158=(a090/a094);
  a158=(a158*a036);
  a158=(a158/a072);
  a158=(a158/a104);
  a158=(a158*a096);
  a158=(a158/a097);
  a158=(a158*a103);
  a151=(a151+a158);
  a158=2.8168106793712997e+01;
  a159=(a158*a002);
  a159=(a159/a094);
  a159=(a159*a036);
  a159=(a159/a072);
  a159=(a159/a038);
  a159=(a159*a073);
  a159=(a159/a097);
  a151=(a151+a159);
  a159=2.8599430928991726e+01;
  a160=(a159*a002);
  a160=(a160/a089);
  a160=(a160*a036);
  a160=(a160/a091);
  a160=(a160/a038);
  a160=(a160*a096);
  a160=(a160/a093);
  a151=(a151+a160);
  a160=(a063/a067);
  a160=(a160*a036);
  a160=(a160/a040);
  a160=(a160/a104);
  a160=(a160/a010);
  a160=(a160*a006);
  a160=(a160*a103);
  a151=(a151+a160);
  a160=(a068/a070);
  a160=(a160*a036);
  a160=(a160/a044);
  a160=(a160/a104);
  a160=(a160*a073);
  a160=(a160/a074);
  a160=(a160*a103);
  a151=(a151+a160);
  a160=-2.0582572937499997e+01;
  a103=(a160/a062);
  a103=(a103*a036);
  a103=(a103/a126);
  a103=(a103*a027);
  a103=(a103*a065);
  a103=(a103/a066);
  a103=(a103*a101);
  a151=(a151+a103);
  a103=-2.6344425326488668e+01;
  a161=(a103/a052);
  a161=(a161*a036);
  a161=(a161/a114);
  a161=(a161*a027);
  a161=(a161*a055);
  a161=(a161/a056);
  a161=(a161*a101);
  a151=(a151+a161);
  a161=-2.9928613468320059e+01;
  a162=(a161/a094);
  a162=(a162*a036);
  a162=(a162/a122);
  a162=(a162*a027);
  a162=(a162*a096);
  a162=(a162/a097);
  a162=(a162*a101);
  a151=(a151+a162);
  a162=-3.0188288202824602e+01;
  a163=(a162/a089);
  a163=(a163*a036);
  a164=casadi_sq(a039);
  a164=casadi_sq(a164);
  a164=(a039*a164);
  a164=casadi_sq(a164);
  a164=casadi_sq(a164);
  a163=(a163/a164);
  a163=(a163*a027);
  a163=(a163*a092);
  a163=(a163/a093);
  a163=(a163*a101);
  a151=(a151+a163);
  a163=-1.6290125000000000e+01;
  a165=(a163/a047);
  a165=(a165*a036);
  a165=(a165/a124);
  a165=(a165*a027);
  a165=(a165*a050);
  a165=(a165/a051);
  a165=(a165*a101);
  a151=(a151+a165);
  a165=-1.0830000000000000e+01;
  a166=(a165/a067);
  a166=(a166*a036);
  a166=(a166/a100);
  a166=(a166*a027);
  a166=(a166/a010);
  a166=(a166*a006);
  a166=(a166*a101);
  a151=(a151+a166);
  a166=-2.3883135526406246e+01;
  a167=(a166/a057);
  a167=(a167*a036);
  a167=(a167/a118);
  a167=(a167*a027);
  a167=(a167*a060);
  a167=(a167/a061);
  a167=(a167*a101);
  a151=(a151+a167);
  a167=-2.8098724558457118e+01;
  a168=(a167/a042);
  a168=(a168*a036);
  a168=(a168/a120);
  a168=(a168*a027);
  a168=(a168*a045);
  a168=(a168/a046);
  a168=(a168*a101);
  a151=(a151+a168);
  a168=-2.9260498746931784e+01;
  a169=(a168/a070);
  a169=(a169*a036);
  a169=(a169/a116);
  a169=(a169*a027);
  a169=(a169*a073);
  a169=(a169/a074);
  a169=(a169*a101);
  a151=(a151+a169);
  a169=(a125*a002);
  a169=(a169/a062);
  a169=(a169*a036);
  a169=(a169/a069);
  a169=(a169/a038);
  a169=(a169*a050);
  a169=(a169/a066);
  a169=(a169*a037);
  a151=(a151+a169);
  a169=(a127*a002);
  a169=(a169/a070);
  a169=(a169*a036);
  a169=(a169/a054);
  a169=(a169/a038);
  a169=(a169*a045);
  a169=(a169/a074);
  a169=(a169*a037);
  a151=(a151+a169);
  a169=(a128*a002);
  a169=(a169/a057);
  a169=(a169*a036);
  a169=(a169/a049);
  a169=(a169/a038);
  a169=(a169*a065);
  a169=(a169/a061);
  a169=(a169*a037);
  a151=(a151+a169);
  a169=(a129*a002);
  a169=(a169/a052);
  a169=(a169*a036);
  a169=(a169/a064);
  a169=(a169/a038);
  a169=(a169*a060);
  a169=(a169/a056);
  a169=(a169*a037);
  a151=(a151+a169);
  a169=(a130*a002);
  a169=(a169/a094);
  a169=(a169*a036);
  a169=(a169/a044);
  a169=(a169/a038);
  a169=(a169*a073);
  a169=(a169/a097);
  a169=(a169*a037);
  a151=(a151+a169);
  a169=(a131*a002);
  a169=(a169/a042);
  a169=(a169*a036);
  a169=(a169/a059);
  a169=(a169/a038);
  a169=(a169*a055);
  a169=(a169/a046);
  a169=(a169*a037);
  a151=(a151+a169);
  a169=-2.8168106793712997e+01;
  a101=(a169*a002);
  a101=(a101/a089);
  a101=(a101*a036);
  a101=(a101/a072);
  a101=(a101/a038);
  a101=(a101*a096);
  a101=(a101/a093);
  a101=(a101*a037);
  a151=(a151+a101);
  a101=-2.8599430928991726e+01;
  a170=(a101*a002);
  a171=casadi_sq(a007);
  a171=casadi_sq(a171);
  a171=(a007*a171);
  a171=casadi_sq(a171);
  a171=(a007*a171);
  a171=casadi_sq(a171);
  a170=(a170/a171);
  a170=(a170*a036);
  a170=(a170/a091);
  a170=(a170/a038);
  a170=(a170*a092);
  a172=casadi_sq(a010);
  a172=casadi_sq(a172);
  a172=(a010*a172);
  a172=casadi_sq(a172);
  a170=(a170/a172);
  a170=(a170*a037);
  a151=(a151+a170);
  a170=(a132*a002);
  a170=(a170/a047);
  a170=(a170*a036);
  a170=(a170/a040);
  a170=(a170/a038);
  a170=(a170/a051);
  a170=(a170*a006);
  a170=(a170*a037);
  a151=(a151+a170);
  a142=(a142*a151);
  a095=(a095+a142);
  a142=-7.4612825522757587e-01;
  a170=(a142*a014);
  a170=(a170*a016);
  a170=(a170/a026);
  a170=(a170*a003);
  a170=(a170*a017);
  a170=(a170/a018);
  a170=(a170*a028);
  a170=(a170*a087);
  a170=(a170*a037);
  a095=(a095+a170);
  a012=(a012*a095);
  a095=(a000*a002);
  a095=(a095/a008);
  a095=(a095/a021);
  a095=(a095*a015);
  a095=(a095*a037);
  a012=(a012+a095);
  if (res[7]!=0) res[7][0]=a012;
  a012=(a000*a011);
  a095=(a013*a014);
  a095=(a095*a016);
  a095=(a095*a017);
  a095=(a095/a018);
  a095=(a095*a031);
  a098=(a098/a008);
  a098=(a098*a036);
  a098=(a098/a100);
  a098=(a098*a027);
  a023=(a023*a004);
  a023=(a023/a008);
  a023=(a023/a010);
  a001=(a001*a004);
  a001=(a001/a067);
  a001=(a001/a051);
  a001=(a001*a006);
  a001=(a001*a037);
  a023=(a023+a001);
  a098=(a098*a023);
  a034=(a034/a008);
  a034=(a034*a036);
  a034=(a034/a040);
  a034=(a034/a104);
  a001=(a009*a004);
  a001=(a001/a008);
  a001=(a001/a010);
  a170=(a105*a004);
  a170=(a170/a067);
  a170=(a170/a051);
  a170=(a170*a006);
  a170=(a170*a037);
  a170=(a001+a170);
  a034=(a034*a170);
  a098=(a098+a034);
  a034=(a102*a004);
  a034=(a034/a067);
  a034=(a034*a036);
  a034=(a034/a069);
  a034=(a034/a038);
  a034=(a034/a010);
  a098=(a098+a034);
  a034=(a041/a042);
  a034=(a034*a036);
  a034=(a034/a044);
  a034=(a034/a104);
  a034=(a034*a045);
  a034=(a034/a046);
  a034=(a034*a170);
  a098=(a098+a034);
  a034=(a043/a047);
  a034=(a034*a036);
  a034=(a034/a049);
  a034=(a034/a104);
  a034=(a034*a050);
  a034=(a034/a051);
  a034=(a034*a170);
  a098=(a098+a034);
  a034=(a106*a004);
  a034=(a034/a047);
  a034=(a034*a036);
  a034=(a034/a049);
  a034=(a034/a038);
  a034=(a034/a051);
  a034=(a034*a006);
  a098=(a098+a034);
  a034=(a048/a052);
  a034=(a034*a036);
  a034=(a034/a054);
  a034=(a034/a104);
  a034=(a034*a055);
  a034=(a034/a056);
  a034=(a034*a170);
  a098=(a098+a034);
  a034=(a107*a004);
  a034=(a034/a042);
  a034=(a034*a036);
  a034=(a034/a044);
  a034=(a034/a038);
  a034=(a034*a055);
  a034=(a034/a046);
  a098=(a098+a034);
  a034=(a108*a004);
  a034=(a034/a062);
  a034=(a034*a036);
  a034=(a034/a064);
  a034=(a034/a038);
  a034=(a034*a050);
  a034=(a034/a066);
  a098=(a098+a034);
  a034=(a053/a057);
  a034=(a034*a036);
  a034=(a034/a059);
  a034=(a034/a104);
  a034=(a034*a060);
  a034=(a034/a061);
  a034=(a034*a170);
  a098=(a098+a034);
  a034=(a109*a004);
  a034=(a034/a057);
  a034=(a034*a036);
  a034=(a034/a059);
  a034=(a034/a038);
  a034=(a034*a065);
  a034=(a034/a061);
  a098=(a098+a034);
  a034=(a058/a062);
  a034=(a034*a036);
  a034=(a034/a064);
  a034=(a034/a104);
  a034=(a034*a065);
  a034=(a034/a066);
  a034=(a034*a170);
  a098=(a098+a034);
  a034=(a110*a004);
  a034=(a034/a070);
  a034=(a034*a036);
  a034=(a034/a072);
  a034=(a034/a038);
  a034=(a034*a045);
  a034=(a034/a074);
  a098=(a098+a034);
  a034=(a111*a004);
  a034=(a034/a052);
  a034=(a034*a036);
  a034=(a034/a054);
  a034=(a034/a038);
  a034=(a034*a060);
  a034=(a034/a056);
  a098=(a098+a034);
  a034=(a063/a067);
  a034=(a034*a036);
  a034=(a034/a069);
  a034=(a034/a104);
  a034=(a034/a010);
  a034=(a034*a006);
  a034=(a034*a170);
  a098=(a098+a034);
  a034=(a068/a070);
  a034=(a034*a036);
  a034=(a034/a072);
  a034=(a034/a104);
  a034=(a034*a073);
  a034=(a034/a074);
  a034=(a034*a170);
  a098=(a098+a034);
  a112=(a112/a057);
  a112=(a112*a036);
  a112=(a112/a114);
  a112=(a112*a027);
  a112=(a112*a060);
  a112=(a112/a061);
  a112=(a112*a023);
  a098=(a098+a112);
  a113=(a113/a042);
  a113=(a113*a036);
  a113=(a113/a116);
  a113=(a113*a027);
  a113=(a113*a045);
  a113=(a113/a046);
  a113=(a113*a023);
  a098=(a098+a113);
  a115=(a115/a062);
  a115=(a115*a036);
  a115=(a115/a118);
  a115=(a115*a027);
  a115=(a115*a065);
  a115=(a115/a066);
  a115=(a115*a023);
  a098=(a098+a115);
  a117=(a117/a052);
  a117=(a117*a036);
  a117=(a117/a120);
  a117=(a117*a027);
  a117=(a117*a055);
  a117=(a117/a056);
  a117=(a117*a023);
  a098=(a098+a117);
  a119=(a119/a070);
  a119=(a119*a036);
  a119=(a119/a122);
  a119=(a119*a027);
  a119=(a119*a073);
  a119=(a119/a074);
  a119=(a119*a023);
  a098=(a098+a119);
  a121=(a121/a067);
  a121=(a121*a036);
  a121=(a121/a124);
  a121=(a121*a027);
  a121=(a121/a010);
  a121=(a121*a006);
  a121=(a121*a023);
  a098=(a098+a121);
  a123=(a123/a047);
  a123=(a123*a036);
  a123=(a123/a126);
  a123=(a123*a027);
  a123=(a123*a050);
  a123=(a123/a051);
  a123=(a123*a023);
  a098=(a098+a123);
  a123=(a125*a004);
  a123=(a123/a062);
  a123=(a123*a036);
  a123=(a123/a049);
  a123=(a123/a038);
  a123=(a123*a050);
  a123=(a123/a066);
  a123=(a123*a037);
  a098=(a098+a123);
  a123=(a127*a004);
  a123=(a123/a070);
  a123=(a123*a036);
  a123=(a123/a044);
  a123=(a123/a038);
  a123=(a123*a045);
  a123=(a123/a074);
  a123=(a123*a037);
  a098=(a098+a123);
  a123=(a128*a004);
  a123=(a123/a057);
  a123=(a123*a036);
  a123=(a123/a064);
  a123=(a123/a038);
  a123=(a123*a065);
  a123=(a123/a061);
  a123=(a123*a037);
  a098=(a098+a123);
  a123=(a129*a004);
  a123=(a123/a052);
  a123=(a123*a036);
  a123=(a123/a059);
  a123=(a123/a038);
  a123=(a123*a060);
  a123=(a123/a056);
  a123=(a123*a037);
  a098=(a098+a123);
  a123=(a130*a004);
  a123=(a123/a094);
  a123=(a123*a036);
  a123=(a123/a072);
  a123=(a123/a038);
  a123=(a123*a073);
  a123=(a123/a097);
  a123=(a123*a037);
  a098=(a098+a123);
  a123=(a131*a004);
  a123=(a123/a042);
  a123=(a123*a036);
  a123=(a123/a054);
  a123=(a123/a038);
  a123=(a123*a055);
  a123=(a123/a046);
  a123=(a123*a037);
  a098=(a098+a123);
  a123=(a132*a004);
  a123=(a123/a047);
  a123=(a123*a036);
  a123=(a123/a069);
  a123=(a123/a038);
  a123=(a123/a051);
  a123=(a123*a006);
  a123=(a123*a037);
  a098=(a098+a123);
  a095=(a095*a098);
  a095=(a095*a075);
  a123=(a013*a014);
  a123=(a123*a016);
  a123=(a123*a017);
  a123=(a123/a018);
  a123=(a123*a080);
  a134=(a134/a008);
  a134=(a134*a036);
  a134=(a134/a124);
  a134=(a134*a027);
  a134=(a134*a023);
  a083=(a083/a008);
  a083=(a083*a036);
  a083=(a083/a069);
  a083=(a083/a104);
  a083=(a083*a170);
  a134=(a134+a083);
  a083=(a102*a004);
  a083=(a083/a067);
  a083=(a083*a036);
  a083=(a083/a049);
  a083=(a083/a038);
  a083=(a083/a010);
  a134=(a134+a083);
  a083=(a043/a047);
  a083=(a083*a036);
  a083=(a083/a064);
  a083=(a083/a104);
  a083=(a083*a050);
  a083=(a083/a051);
  a083=(a083*a170);
  a134=(a134+a083);
  a083=(a106*a004);
  a083=(a083/a047);
  a083=(a083*a036);
  a083=(a083/a064);
  a083=(a083/a038);
  a083=(a083/a051);
  a083=(a083*a006);
  a134=(a134+a083);
  a083=(a048/a052);
  a083=(a083*a036);
  a083=(a083/a044);
  a083=(a083/a104);
  a083=(a083*a055);
  a083=(a083/a056);
  a083=(a083*a170);
  a134=(a134+a083);
  a083=(a108*a004);
  a083=(a083/a062);
  a083=(a083*a036);
  a083=(a083/a059);
  a083=(a083/a038);
  a083=(a083*a050);
  a083=(a083/a066);
  a134=(a134+a083);
  a083=(a053/a057);
  a083=(a083*a036);
  a083=(a083/a054);
  a083=(a083/a104);
  a083=(a083*a060);
  a083=(a083/a061);
  a083=(a083*a170);
  a134=(a134+a083);
  a083=(a109*a004);
  a083=(a083/a057);
  a083=(a083*a036);
  a083=(a083/a054);
  a083=(a083/a038);
  a083=(a083*a065);
  a083=(a083/a061);
  a134=(a134+a083);
  a083=(a058/a062);
  a083=(a083*a036);
  a083=(a083/a059);
  a083=(a083/a104);
  a083=(a083*a065);
  a083=(a083/a066);
  a083=(a083*a170);
  a134=(a134+a083);
  a083=(a111*a004);
  a083=(a083/a052);
  a083=(a083*a036);
  a083=(a083/a044);
  a083=(a083/a038);
  a083=(a083*a060);
  a083=(a083/a056);
  a134=(a134+a083);
  a083=(a063/a067);
  a083=(a083*a036);
  a083=(a083/a049);
  a083=(a083/a104);
  a083=(a083/a010);
  a083=(a083*a006);
  a083=(a083*a170);
  a134=(a134+a083);
  a136=(a136/a052);
  a136=(a136*a036);
  a136=(a136/a116);
  a136=(a136*a027);
  a136=(a136*a055);
  a136=(a136/a056);
  a136=(a136*a023);
  a134=(a134+a136);
  a137=(a137/a062);
  a137=(a137*a036);
  a137=(a137/a114);
  a137=(a137*a027);
  a137=(a137*a065);
  a137=(a137/a066);
  a137=(a137*a023);
  a134=(a134+a137);
  a138=(a138/a057);
  a138=(a138*a036);
  a138=(a138/a120);
  a138=(a138*a027);
  a138=(a138*a060);
  a138=(a138/a061);
  a138=(a138*a023);
  a134=(a134+a138);
  a139=(a139/a067);
  a139=(a139*a036);
  a139=(a139/a126);
  a139=(a139*a027);
  a139=(a139/a010);
  a139=(a139*a006);
  a139=(a139*a023);
  a134=(a134+a139);
  a140=(a140/a047);
  a140=(a140*a036);
  a140=(a140/a118);
  a140=(a140*a027);
  a140=(a140*a050);
  a140=(a140/a051);
  a140=(a140*a023);
  a134=(a134+a140);
  a140=(a125*a004);
  a140=(a140/a062);
  a140=(a140*a036);
  a140=(a140/a064);
  a140=(a140/a038);
  a140=(a140*a050);
  a140=(a140/a066);
  a140=(a140*a037);
  a134=(a134+a140);
  a140=(a128*a004);
  a140=(a140/a057);
  a140=(a140*a036);
  a140=(a140/a059);
  a140=(a140/a038);
  a140=(a140*a065);
  a140=(a140/a061);
  a140=(a140*a037);
  a134=(a134+a140);
  a140=(a129*a004);
  a140=(a140/a052);
  a140=(a140*a036);
  a140=(a140/a054);
  a140=(a140/a038);
  a140=(a140*a060);
  a140=(a140/a056);
  a140=(a140*a037);
  a134=(a134+a140);
  a140=(a131*a004);
  a140=(a140/a042);
  a140=(a140*a036);
  a140=(a140/a044);
  a140=(a140/a038);
  a140=(a140*a055);
  a140=(a140/a046);
  a140=(a140*a037);
  a134=(a134+a140);
  a140=(a132*a004);
  a140=(a140/a047);
  a140=(a140*a036);
  a140=(a140/a049);
  a140=(a140/a038);
  a140=(a140/a051);
  a140=(a140*a006);
  a140=(a140*a037);
  a134=(a134+a140);
  a123=(a123*a134);
  a123=(a123*a071);
  a095=(a095+a123);
  a123=(a013*a014);
  a123=(a123*a016);
  a123=(a123*a017);
  a123=(a123/a018);
  a140=(a019*a002);
  a140=(a140/a007);
  a140=(a140/a021);
  a105=(a105/a067);
  a139=casadi_sq(a004);
  a139=(a004*a139);
  a105=(a105*a139);
  a105=(a105/a051);
  a105=(a105*a037);
  a001=(a001+a105);
  a009=(a009*a004);
  a009=(a009/a067);
  a009=(a009*a003);
  a009=(a009/a051);
  a009=(a009*a037);
  a001=(a001+a009);
  a140=(a140*a001);
  a009=3.4294999999999995e+00;
  a009=(a009*a002);
  a009=(a009*a004);
  a009=(a009/a026);
  a009=(a009*a028);
  a140=(a140+a009);
  a149=(a149*a002);
  a149=(a149/a146);
  a149=(a149*a139);
  a149=(a149*a144);
  a149=(a149*a037);
  a140=(a140+a149);
  a140=(a140+a145);
  a145=(a140*a030);
  a033=(a033/a026);
  a033=(a033*a003);
  a033=(a033*a028);
  a148=(a148+a033);
  a033=(a019*a004);
  a033=(a033/a007);
  a033=(a033/a021);
  a033=(a033*a001);
  a148=(a148+a033);
  a143=(a143/a146);
  a143=(a143*a003);
  a143=(a143*a005);
  a143=(a143*a144);
  a143=(a143*a037);
  a148=(a148+a143);
  a143=(a079/a026);
  a143=(a143*a005);
  a143=(a143*a028);
  a143=(a143*a022);
  a143=(a143*a037);
  a148=(a148+a143);
  a143=(a148*a029);
  a145=(a145+a143);
  a123=(a123*a145);
  a123=(a123*a035);
  a123=(a123*a075);
  a095=(a095+a123);
  a013=(a013*a014);
  a013=(a013*a016);
  a013=(a013*a017);
  a013=(a013/a018);
  a123=(a019*a004);
  a123=(a123/a007);
  a123=(a123/a021);
  a143=(a019*a004);
  a143=(a143/a007);
  a143=(a143/a021);
  a143=(a143*a148);
  a153=(a153+a143);
  a143=(a079*a002);
  a143=(a143/a007);
  a143=(a143/a021);
  a143=(a143*a140);
  a153=(a153+a143);
  a143=(a079/a026);
  a143=(a143*a005);
  a143=(a143*a028);
  a143=(a143*a032);
  a143=(a143*a037);
  a153=(a153+a143);
  a143=(a019*a002);
  a143=(a143*a004);
  a143=(a143/a026);
  a143=(a143*a028);
  a143=(a143*a020);
  a143=(a143*a037);
  a153=(a153+a143);
  a123=(a123*a153);
  a156=(a156+a123);
  a123=(a079*a002);
  a123=(a123/a007);
  a123=(a123/a021);
  a143=(a019/a007);
  a143=(a143/a021);
  a143=(a143*a020);
  a032=(a019*a002);
  a032=(a032/a007);
  a032=(a032/a021);
  a032=(a032*a148);
  a143=(a143+a032);
  a032=(a019*a004);
  a032=(a032/a007);
  a032=(a032/a021);
  a032=(a032*a140);
  a143=(a143+a032);
  a032=(a079/a026);
  a032=(a032*a005);
  a032=(a032*a028);
  a032=(a032*a020);
  a032=(a032*a037);
  a143=(a143+a032);
  a143=(a143+a152);
  a123=(a123*a143);
  a156=(a156+a123);
  a123=(a079/a026);
  a123=(a123*a005);
  a123=(a123*a028);
  a123=(a123*a078);
  a123=(a123*a037);
  a156=(a156+a123);
  a123=(a019*a002);
  a123=(a123*a004);
  a123=(a123/a026);
  a123=(a123*a028);
  a123=(a123*a081);
  a123=(a123*a037);
  a156=(a156+a123);
  a123=(a156*a030);
  a078=(a019/a007);
  a078=(a078/a021);
  a078=(a078*a081);
  a152=(a019*a002);
  a152=(a152/a007);
  a152=(a152/a021);
  a152=(a152*a153);
  a078=(a078+a152);
  a019=(a019*a004);
  a019=(a019/a007);
  a019=(a019/a021);
  a019=(a019*a143);
  a078=(a078+a019);
  a079=(a079/a026);
  a079=(a079*a005);
  a079=(a079*a028);
  a079=(a079*a081);
  a079=(a079*a037);
  a078=(a078+a079);
  a078=(a078+a150);
  a150=(a078*a029);
  a123=(a123-a150);
  a013=(a013*a123);
  a013=(a013*a084);
  a013=(a013*a071);
  a095=(a095+a013);
  a013=(a076*a014);
  a013=(a013*a016);
  a013=(a013*a017);
  a013=(a013/a018);
  a013=(a013*a082);
  a013=(a013*a134);
  a013=(a013*a075);
  a095=(a095+a013);
  a013=(a076*a014);
  a013=(a013*a016);
  a013=(a013*a017);
  a013=(a013/a018);
  a013=(a013*a077);
  a013=(a013*a098);
  a013=(a013*a071);
  a095=(a095+a013);
  a013=(a076*a014);
  a013=(a013*a016);
  a013=(a013*a017);
  a013=(a013/a018);
  a148=(a148*a030);
  a140=(a140*a029);
  a148=(a148-a140);
  a013=(a013*a148);
  a013=(a013*a035);
  a013=(a013*a071);
  a095=(a095+a013);
  a013=(a076*a014);
  a013=(a013*a016);
  a013=(a013*a017);
  a013=(a013/a018);
  a078=(a078*a030);
  a156=(a156*a029);
  a078=(a078+a156);
  a013=(a013*a078);
  a013=(a013*a084);
  a013=(a013*a075);
  a095=(a095+a013);
  a013=(a085*a002);
  a013=(a013*a014);
  a013=(a013*a016);
  a013=(a013/a007);
  a013=(a013*a017);
  a013=(a013/a018);
  a013=(a013/a021);
  a024=(a024/a008);
  a024=(a024*a036);
  a024=(a024/a154);
  a024=(a024*a027);
  a024=(a024*a023);
  a025=(a025/a008);
  a025=(a025*a036);
  a025=(a025/a039);
  a025=(a025/a104);
  a025=(a025*a170);
  a024=(a024+a025);
  a102=(a102*a004);
  a102=(a102/a067);
  a102=(a102*a036);
  a102=(a102/a040);
  a102=(a102/a038);
  a102=(a102/a010);
  a024=(a024+a102);
  a041=(a041/a042);
  a041=(a041*a036);
  a041=(a041/a054);
  a041=(a041/a104);
  a041=(a041*a045);
  a041=(a041/a046);
  a041=(a041*a170);
  a024=(a024+a041);
  a088=(a088/a089);
  a088=(a088*a036);
  a088=(a088/a091);
  a088=(a088/a104);
  a088=(a088*a092);
  a088=(a088/a093);
  a088=(a088*a170);
  a024=(a024+a088);
  a043=(a043/a047);
  a043=(a043*a036);
  a043=(a043/a069);
  a043=(a043/a104);
  a043=(a043*a050);
  a043=(a043/a051);
  a043=(a043*a170);
  a024=(a024+a043);
  a106=(a106*a004);
  a106=(a106/a047);
  a106=(a106*a036);
  a106=(a106/a069);
  a106=(a106/a038);
  a106=(a106/a051);
  a106=(a106*a006);
  a024=(a024+a106);
  a048=(a048/a052);
  a048=(a048*a036);
  a048=(a048/a059);
  a048=(a048/a104);
  a048=(a048*a055);
  a048=(a048/a056);
  a048=(a048*a170);
  a024=(a024+a048);
  a107=(a107*a004);
  a107=(a107/a042);
  a107=(a107*a036);
  a107=(a107/a054);
  a107=(a107/a038);
  a107=(a107*a055);
  a107=(a107/a046);
  a024=(a024+a107);
  a108=(a108*a004);
  a108=(a108/a062);
  a108=(a108*a036);
  a108=(a108/a049);
  a108=(a108/a038);
  a108=(a108*a050);
  a108=(a108/a066);
  a024=(a024+a108);
  a053=(a053/a057);
  a053=(a053*a036);
  a053=(a053/a064);
  a053=(a053/a104);
  a053=(a053*a060);
  a053=(a053/a061);
  a053=(a053*a170);
  a024=(a024+a053);
  a109=(a109*a004);
  a109=(a109/a057);
  a109=(a109*a036);
  a109=(a109/a064);
  a109=(a109/a038);
  a109=(a109*a065);
  a109=(a109/a061);
  a024=(a024+a109);
  a058=(a058/a062);
  a058=(a058*a036);
  a058=(a058/a049);
  a058=(a058/a104);
  a058=(a058*a065);
  a058=(a058/a066);
  a058=(a058*a170);
  a024=(a024+a058);
  a110=(a110*a004);
  a110=(a110/a070);
  a110=(a110*a036);
  a110=(a110/a044);
  a110=(a110/a038);
  a110=(a110*a045);
  a110=(a110/a074);
  a024=(a024+a110);
  a111=(a111*a004);
  a111=(a111/a052);
  a111=(a111*a036);
  a111=(a111/a059);
  a111=(a111/a038);
  a111=(a111*a060);
  a111=(a111/a056);
  a024=(a024+a111);
  a090=(a090/a094);
  a090=(a090*a036);
  a090=(a090/a072);
  a090=(a090/a104);
  a090=(a090*a096);
  a090=(a090/a097);
  a090=(a090*a170);
  a024=(a024+a090);
  a158=(a158*a004);
  a158=(a158/a094);
  a158=(a158*a036);
  a158=(a158/a072);
  a158=(a158/a038);
  a158=(a158*a073);
  a158=(a158/a097);
  a024=(a024+a158);
  a159=(a159*a004);
  a159=(a159/a089);
  a159=(a159*a036);
  a159=(a159/a091);
  a159=(a159/a038);
  a159=(a159*a096);
  a159=(a159/a093);
  a024=(a024+a159);
  a063=(a063/a067);
  a063=(a063*a036);
  a063=(a063/a040);
  a063=(a063/a104);
  a063=(a063/a010);
  a063=(a063*a006);
  a063=(a063*a170);
  a024=(a024+a063);
  a068=(a068/a070);
  a068=(a068*a036);
  a068=(a068/a044);
  a068=(a068/a104);
  a068=(a068*a073);
  a068=(a068/a074);
  a068=(a068*a170);
  a024=(a024+a068);
  a160=(a160/a062);
  a160=(a160*a036);
  a160=(a160/a126);
  a160=(a160*a027);
  a160=(a160*a065);
  a160=(a160/a066);
  a160=(a160*a023);
  a024=(a024+a160);
  a103=(a103/a052);
  a103=(a103*a036);
  a103=(a103/a114);
  a103=(a103*a027);
  a103=(a103*a055);
  a103=(a103/a056);
  a103=(a103*a023);
  a024=(a024+a103);
  a161=(a161/a094);
  a161=(a161*a036);
  a161=(a161/a122);
  a161=(a161*a027);
  a161=(a161*a096);
  a161=(a161/a097);
  a161=(a161*a023);
  a024=(a024+a161);
  a162=(a162/a089);
  a162=(a162*a036);
  a162=(a162/a164);
  a162=(a162*a027);
  a162=(a162*a092);
  a162=(a162/a093);
  a162=(a162*a023);
  a024=(a024+a162);
  a163=(a163/a047);
  a163=(a163*a036);
  a163=(a163/a124);
  a163=(a163*a027);
  a163=(a163*a050);
  a163=(a163/a051);
  a163=(a163*a023);
  a024=(a024+a163);
  a165=(a165/a067);
  a165=(a165*a036);
  a165=(a165/a100);
  a165=(a165*a027);
  a165=(a165/a010);
  a165=(a165*a006);
  a165=(a165*a023);
  a024=(a024+a165);
  a166=(a166/a057);
  a166=(a166*a036);
  a166=(a166/a118);
  a166=(a166*a027);
  a166=(a166*a060);
  a166=(a166/a061);
  a166=(a166*a023);
  a024=(a024+a166);
  a167=(a167/a042);
  a167=(a167*a036);
  a167=(a167/a120);
  a167=(a167*a027);
  a167=(a167*a045);
  a167=(a167/a046);
  a167=(a167*a023);
  a024=(a024+a167);
  a168=(a168/a070);
  a168=(a168*a036);
  a168=(a168/a116);
  a168=(a168*a027);
  a168=(a168*a073);
  a168=(a168/a074);
  a168=(a168*a023);
  a024=(a024+a168);
  a125=(a125*a004);
  a125=(a125/a062);
  a125=(a125*a036);
  a125=(a125/a069);
  a125=(a125/a038);
  a125=(a125*a050);
  a125=(a125/a066);
  a125=(a125*a037);
  a024=(a024+a125);
  a127=(a127*a004);
  a127=(a127/a070);
  a127=(a127*a036);
  a127=(a127/a054);
  a127=(a127/a038);
  a127=(a127*a045);
  a127=(a127/a074);
  a127=(a127*a037);
  a024=(a024+a127);
  a128=(a128*a004);
  a128=(a128/a057);
  a128=(a128*a036);
  a128=(a128/a049);
  a128=(a128/a038);
  a128=(a128*a065);
  a128=(a128/a061);
  a128=(a128*a037);
  a024=(a024+a128);
  a129=(a129*a004);
  a129=(a129/a052);
  a129=(a129*a036);
  a129=(a129/a064);
  a129=(a129/a038);
  a129=(a129*a060);
  a129=(a129/a056);
  a129=(a129*a037);
  a024=(a024+a129);
  a130=(a130*a004);
  a130=(a130/a094);
  a130=(a130*a036);
  a130=(a130/a044);
  a130=(a130/a038);
  a130=(a130*a073);
  a130=(a130/a097);
  a130=(a130*a037);
  a024=(a024+a130);
  a131=(a131*a004);
  a131=(a131/a042);
  a131=(a131*a036);
  a131=(a131/a059);
  a131=(a131/a038);
  a131=(a131*a055);
  a131=(a131/a046);
  a131=(a131*a037);
  a024=(a024+a131);
  a169=(a169*a004);
  a169=(a169/a089);
  a169=(a169*a036);
  a169=(a169/a072);
  a169=(a169/a038);
  a169=(a169*a096);
  a169=(a169/a093);
  a169=(a169*a037);
  a024=(a024+a169);
  a101=(a101*a004);
  a101=(a101/a171);
  a101=(a101*a036);
  a101=(a101/a091);
  a101=(a101/a038);
  a101=(a101*a092);
  a101=(a101/a172);
  a101=(a101*a037);
  a024=(a024+a101);
  a132=(a132*a004);
  a132=(a132/a047);
  a132=(a132*a036);
  a132=(a132/a040);
  a132=(a132/a038);
  a132=(a132/a051);
  a132=(a132*a006);
  a132=(a132*a037);
  a024=(a024+a132);
  a013=(a013*a024);
  a095=(a095+a013);
  a013=(a142*a002);
  a013=(a013*a004);
  a013=(a013*a014);
  a013=(a013*a016);
  a013=(a013/a026);
  a013=(a013*a017);
  a013=(a013/a018);
  a013=(a013*a028);
  a013=(a013*a087);
  a013=(a013*a037);
  a095=(a095+a013);
  a012=(a012*a095);
  a095=(a000*a004);
  a095=(a095/a008);
  a095=(a095/a021);
  a095=(a095*a015);
  a095=(a095*a037);
  a012=(a012+a095);
  if (res[8]!=0) res[8][0]=a012;
  a012=(a000*a011);
  a095=(a076*a014);
  a095=(a095*a016);
  a095=(a095*a017);
  a095=(a095/a018);
  a095=(a095*a031);
  a095=(a095*a099);
  a095=(a095*a071);
  a015=(a076*a014);
  a015=(a015*a016);
  a015=(a015*a017);
  a015=(a015/a018);
  a015=(a015*a082);
  a015=(a015*a135);
  a015=(a015*a071);
  a095=(a095+a015);
  a015=(a076*a014);
  a015=(a015*a016);
  a015=(a015*a017);
  a015=(a015/a018);
  a015=(a015*a077);
  a015=(a015*a099);
  a015=(a015*a075);
  a095=(a095+a015);
  a015=(a076*a014);
  a015=(a015*a016);
  a015=(a015*a017);
  a015=(a015/a018);
  a015=(a015*a080);
  a015=(a015*a135);
  a015=(a015*a075);
  a095=(a095+a015);
  a015=(a076*a014);
  a015=(a015*a016);
  a015=(a015*a017);
  a015=(a015/a018);
  a015=(a015*a147);
  a015=(a015*a035);
  a015=(a015*a071);
  a095=(a095+a015);
  a015=(a076*a014);
  a015=(a015*a016);
  a015=(a015*a017);
  a015=(a015/a018);
  a015=(a015*a141);
  a015=(a015*a035);
  a015=(a015*a075);
  a095=(a095+a015);
  a015=(a076*a014);
  a015=(a015*a016);
  a015=(a015*a017);
  a015=(a015/a018);
  a015=(a015*a157);
  a015=(a015*a084);
  a015=(a015*a071);
  a095=(a095+a015);
  a015=(a076*a014);
  a015=(a015*a016);
  a015=(a015*a017);
  a015=(a015/a018);
  a015=(a015*a155);
  a015=(a015*a084);
  a015=(a015*a075);
  a095=(a095+a015);
  a015=(a085*a004);
  a015=(a015*a014);
  a015=(a015*a016);
  a015=(a015/a007);
  a015=(a015*a017);
  a015=(a015/a018);
  a015=(a015/a021);
  a015=(a015*a151);
  a095=(a095+a015);
  a095=(a095+a013);
  a012=(a012*a095);
  a002=(a000*a002);
  a002=(a002/a008);
  a002=(a002/a021);
  a002=(a002*a086);
  a002=(a002*a037);
  a012=(a012+a002);
  if (res[9]!=0) res[9][0]=a012;
  a011=(a000*a011);
  a012=(a076*a014);
  a012=(a012*a016);
  a012=(a012*a017);
  a012=(a012/a018);
  a012=(a012*a031);
  a012=(a012*a098);
  a012=(a012*a071);
  a031=(a076*a014);
  a031=(a031*a016);
  a031=(a031*a017);
  a031=(a031/a018);
  a031=(a031*a082);
  a031=(a031*a134);
  a031=(a031*a071);
  a012=(a012+a031);
  a031=(a076*a014);
  a031=(a031*a016);
  a031=(a031*a017);
  a031=(a031/a018);
  a031=(a031*a077);
  a031=(a031*a098);
  a031=(a031*a075);
  a012=(a012+a031);
  a031=(a076*a014);
  a031=(a031*a016);
  a031=(a031*a017);
  a031=(a031/a018);
  a031=(a031*a080);
  a031=(a031*a134);
  a031=(a031*a075);
  a012=(a012+a031);
  a031=(a076*a014);
  a031=(a031*a016);
  a031=(a031*a017);
  a031=(a031/a018);
  a031=(a031*a145);
  a031=(a031*a035);
  a031=(a031*a071);
  a012=(a012+a031);
  a031=(a076*a014);
  a031=(a031*a016);
  a031=(a031*a017);
  a031=(a031/a018);
  a031=(a031*a148);
  a031=(a031*a035);
  a031=(a031*a075);
  a012=(a012+a031);
  a031=(a076*a014);
  a031=(a031*a016);
  a031=(a031*a017);
  a031=(a031/a018);
  a031=(a031*a078);
  a031=(a031*a084);
  a031=(a031*a071);
  a012=(a012+a031);
  a076=(a076*a014);
  a076=(a076*a016);
  a076=(a076*a017);
  a076=(a076/a018);
  a076=(a076*a123);
  a076=(a076*a084);
  a076=(a076*a075);
  a012=(a012+a076);
  a012=(a012+a133);
  a085=(a085*a004);
  a085=(a085*a014);
  a085=(a085*a016);
  a085=(a085/a007);
  a085=(a085*a017);
  a085=(a085/a018);
  a085=(a085/a021);
  a085=(a085*a024);
  a012=(a012+a085);
  a142=(a142*a014);
  a142=(a142*a016);
  a142=(a142/a026);
  a142=(a142*a005);
  a142=(a142*a017);
  a142=(a142/a018);
  a142=(a142*a028);
  a142=(a142*a087);
  a142=(a142*a037);
  a012=(a012+a142);
  a011=(a011*a012);
  a000=(a000*a004);
  a000=(a000/a008);
  a000=(a000/a021);
  a000=(a000*a086);
  a000=(a000*a037);
  a011=(a011+a000);
  if (res[10]!=0) res[10][0]=a011;
  return 0;
}

CASADI_SYMBOL_EXPORT int ump(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f8(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int ump_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void ump_release(int mem) {
}

CASADI_SYMBOL_EXPORT void ump_incref(void) {
}

CASADI_SYMBOL_EXPORT void ump_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int ump_n_in(void) { return 10;}

CASADI_SYMBOL_EXPORT casadi_int ump_n_out(void) { return 11;}

CASADI_SYMBOL_EXPORT casadi_real ump_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* ump_name_in(casadi_int i) {
  switch (i) {
    case 0: return "eccentricity_x";
    case 1: return "eccentricity_z";
    case 2: return "time";
    case 3: return "rotor_speed";
    case 4: return "air_gap";
    case 5: return "rotor_radius";
    case 6: return "rotor_core_length";
    case 7: return "mmf_amplitude";
    case 8: return "mmf_phase";
    case 9: return "vacuum_permeability";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* ump_name_out(casadi_int i) {
  switch (i) {
    case 0: return "force_x";
    case 1: return "force_z";
    case 2: return "f1";
    case 3: return "f3c";
    case 4: return "f3s";
    case 5: return "f4c";
    case 6: return "f4s";
    case 7: return "d_force_x_d_eccentricity_x";
    case 8: return "d_force_x_d_eccentricity_z";
    case 9: return "d_force_z_d_eccentricity_x";
    case 10: return "d_force_z_d_eccentricity_z";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* ump_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    case 2: return casadi_s0;
    case 3: return casadi_s0;
    case 4: return casadi_s0;
    case 5: return casadi_s0;
    case 6: return casadi_s0;
    case 7: return casadi_s0;
    case 8: return casadi_s0;
    case 9: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* ump_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    case 2: return casadi_s0;
    case 3: return casadi_s0;
    case 4: return casadi_s0;
    case 5: return casadi_s0;
    case 6: return casadi_s0;
    case 7: return casadi_s0;
    case 8: return casadi_s0;
    case 9: return casadi_s0;
    case 10: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int ump_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 10;
  if (sz_res) *sz_res = 11;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int ump_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 10*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 11*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* acceleration:(q[10],q_dot[10],time,parameters[65])->(q_ddot[10]) */
static int casadi_f9(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a000, a001, a002, a003, a004, a005, a006, a007, a008, a009, a010, a011;
  casadi_real a012, a013, a014, a015, a016, a017, a018, a019, a020, a021, a022, a023;
  casadi_real a024, a025, a026, a027, a028, a029, a030, a031, a032, a033, a034, a035;
  casadi_real a036, a037, a038, a039, a040, a041, a042, a043, a044, a045, a046, a047;
  casadi_real a048, a049, a050, a051, a052, a053, a054, a055, a056, a057, a058, a059;
  casadi_real a060, a061, a062, a063, a064, a065, a066, a067, a068, a069, a070, a071;
  casadi_real a072, a073, a074, a075, a076, a077, a078, a079, a080, a081, a082, a083;
  casadi_real a084, a085, a086, a087, a088, a089, a090, a091, a092, a093, a094, a095;
  casadi_real a096, a097, a098, a099, a100, a101, a102, a103, a104, a105, a106, a107;
  casadi_real a108, a109, a110, a111, a112, a113, a114, a115, a116, a117, a118, a119;
  casadi_real a120, a121, a122, a123, a124, a125, a126, a127, a128, a129, a130, a131;
  casadi_real a132, a133, a134, a135, a136, a137, a138, a139, a140, a141, a142, a143;
  casadi_real a144, a145, a146, a147, a148, a149, a150, a151, a152, a153, a154, a155;
  casadi_real a156, a157, a158, a159, a160, a161, a162, a163, a164, a165, a166, a167;
  casadi_real a168, a169, a170, a171, a172, a173, a174, a175, a176, a177, a178, a179;
  a000=-4.6293735614364523e-01;
  a001=arg[3]? arg[3][46] : 0;
  a002=(a000*a001);
  a003=arg[3]? arg[3][43] : 0;
  a004=8.8888888888888884e-01;
  a003=pow(a003,a004);
  a002=(a002*a003);
  a005=0.;
  a006=-5.0000000000000000e-01;
  a007=arg[3]? arg[3][40] : 0;
  a007=(a006*a007);
  a008=arg[0]? arg[0][0] : 0;
  a009=arg[0]? arg[0][4] : 0;
  a010=(a008-a009);
  a011=arg[0]? arg[0][8] : 0;
  a012=arg[3]? arg[3][4] : 0;
  a013=arg[3]? arg[3][23] : 0;
  a014=(a012-a013);
  a015=(a011*a014);
  a010=(a010+a015);
  a015=arg[3]? arg[3][22] : 0;
  a016=arg[0]? arg[0][7] : 0;
  a017=(a015*a016);
  a010=(a010-a017);
  a018=arg[0]? arg[0][3] : 0;
  a019=arg[3]? arg[3][5] : 0;
  a020=(a012-a019);
  a021=(a018*a020);
  a010=(a010-a021);
  a021=9.0096886790241915e-01;
  a022=5.0000000000000000e-01;
  a023=arg[3]? arg[3][3] : 0;
  a024=(a022*a023);
  a025=arg[2]? arg[2][0] : 0;
  a024=(a024*a025);
  a026=1.;
  a027=arg[3]? arg[3][41] : 0;
  a028=arg[3]? arg[3][42] : 0;
  a027=(a027/a028);
  a027=(a026-a027);
  a024=(a024*a027);
  a027=cos(a024);
  a028=(a021*a027);
  a029=4.3388373911755812e-01;
  a024=sin(a024);
  a030=(a029*a024);
  a031=(a028+a030);
  a032=(a010*a031);
  a032=(a007+a032);
  a033=arg[0]? arg[0][1] : 0;
  a034=arg[0]? arg[0][5] : 0;
  a035=(a033-a034);
  a036=arg[3]? arg[3][21] : 0;
  a037=(a036*a016);
  a035=(a035+a037);
  a038=arg[0]? arg[0][2] : 0;
  a039=(a038*a020);
  a035=(a035+a039);
  a039=arg[0]? arg[0][6] : 0;
  a040=(a039*a014);
  a035=(a035-a040);
  a040=(a029*a027);
  a041=-9.0096886790241915e-01;
  a042=(a041*a024);
  a043=(a040+a042);
  a044=(a035*a043);
  a032=(a032+a044);
  a032=casadi_fmax(a005,a032);
  a044=1.1111111111111112e+00;
  a032=pow(a032,a044);
  a002=(a002*a032);
  a002=(a002*a031);
  a031=arg[3]? arg[3][45] : 0;
  a045=arg[1]? arg[1][0] : 0;
  a046=arg[1]? arg[1][4] : 0;
  a047=(a045-a046);
  a048=arg[1]? arg[1][8] : 0;
  a049=(a048*a014);
  a047=(a047+a049);
  a049=arg[1]? arg[1][7] : 0;
  a050=(a015*a049);
  a047=(a047-a050);
  a051=arg[1]? arg[1][3] : 0;
  a052=(a051*a020);
  a047=(a047-a052);
  a047=(a031*a047);
  a002=(a002-a047);
  a047=(a000*a001);
  a047=(a047*a003);
  a052=-4.3388373911755812e-01;
  a053=(a052*a024);
  a028=(a028+a053);
  a054=(a010*a028);
  a054=(a007+a054);
  a055=(a029*a027);
  a042=(a042-a055);
  a056=(a035*a042);
  a054=(a054+a056);
  a054=casadi_fmax(a005,a054);
  a054=pow(a054,a044);
  a047=(a047*a054);
  a047=(a047*a028);
  a002=(a002+a047);
  a047=(a000*a001);
  a047=(a047*a003);
  a028=6.2348980185873348e-01;
  a056=(a028*a027);
  a057=7.8183148246802980e-01;
  a058=(a057*a024);
  a059=(a056+a058);
  a060=(a010*a059);
  a060=(a007+a060);
  a061=(a057*a027);
  a062=-6.2348980185873348e-01;
  a063=(a062*a024);
  a064=(a061+a063);
  a065=(a035*a064);
  a060=(a060+a065);
  a060=casadi_fmax(a005,a060);
  a060=pow(a060,a044);
  a047=(a047*a060);
  a047=(a047*a059);
  a002=(a002+a047);
  a047=(a000*a001);
  a047=(a047*a003);
  a059=-7.8183148246802980e-01;
  a065=(a059*a024);
  a056=(a056+a065);
  a066=(a010*a056);
  a066=(a007+a066);
  a067=(a057*a027);
  a063=(a063-a067);
  a068=(a035*a063);
  a066=(a066+a068);
  a066=casadi_fmax(a005,a066);
  a066=pow(a066,a044);
  a047=(a047*a066);
  a047=(a047*a056);
  a002=(a002+a047);
  a047=(a000*a001);
  a047=(a047*a003);
  a056=2.2252093395631439e-01;
  a068=(a056*a027);
  a069=9.7492791218182362e-01;
  a070=(a069*a024);
  a071=(a068+a070);
  a072=(a010*a071);
  a072=(a007+a072);
  a073=(a069*a027);
  a074=-2.2252093395631439e-01;
  a075=(a074*a024);
  a076=(a073+a075);
  a077=(a035*a076);
  a072=(a072+a077);
  a072=casadi_fmax(a005,a072);
  a072=pow(a072,a044);
  a047=(a047*a072);
  a047=(a047*a071);
  a002=(a002+a047);
  a047=(a000*a001);
  a047=(a047*a003);
  a071=-9.7492791218182362e-01;
  a077=(a071*a024);
  a068=(a068+a077);
  a078=(a010*a068);
  a078=(a007+a078);
  a079=(a069*a027);
  a075=(a075-a079);
  a080=(a035*a075);
  a078=(a078+a080);
  a078=casadi_fmax(a005,a078);
  a078=pow(a078,a044);
  a047=(a047*a078);
  a047=(a047*a068);
  a002=(a002+a047);
  a047=(a000*a001);
  a047=(a047*a003);
  a068=(a041*a027);
  a030=(a030+a068);
  a080=(a010*a030);
  a080=(a007+a080);
  a081=(a021*a024);
  a040=(a081+a040);
  a082=(a035*a040);
  a080=(a080+a082);
  a080=casadi_fmax(a005,a080);
  a080=pow(a080,a044);
  a047=(a047*a080);
  a047=(a047*a030);
  a002=(a002+a047);
  a047=(a000*a001);
  a047=(a047*a003);
  a030=(a062*a027);
  a058=(a058+a030);
  a082=(a010*a058);
  a082=(a007+a082);
  a083=(a028*a024);
  a061=(a083+a061);
  a084=(a035*a061);
  a082=(a082+a084);
  a082=casadi_fmax(a005,a082);
  a082=pow(a082,a044);
  a047=(a047*a082);
  a047=(a047*a058);
  a002=(a002+a047);
  a047=(a000*a001);
  a047=(a047*a003);
  a058=(a074*a027);
  a070=(a070+a058);
  a084=(a010*a070);
  a084=(a007+a084);
  a085=(a056*a024);
  a073=(a085+a073);
  a086=(a035*a073);
  a084=(a084+a086);
  a084=casadi_fmax(a005,a084);
  a084=pow(a084,a044);
  a047=(a047*a084);
  a047=(a047*a070);
  a002=(a002+a047);
  a047=(a000*a001);
  a047=(a047*a003);
  a068=(a068+a053);
  a053=(a010*a068);
  a053=(a007+a053);
  a081=(a081-a055);
  a055=(a035*a081);
  a053=(a053+a055);
  a053=casadi_fmax(a005,a053);
  a053=pow(a053,a044);
  a047=(a047*a053);
  a047=(a047*a068);
  a002=(a002+a047);
  a047=(a000*a001);
  a047=(a047*a003);
  a030=(a030+a065);
  a065=(a010*a030);
  a065=(a007+a065);
  a083=(a083-a067);
  a067=(a035*a083);
  a065=(a065+a067);
  a065=casadi_fmax(a005,a065);
  a065=pow(a065,a044);
  a047=(a047*a065);
  a047=(a047*a030);
  a002=(a002+a047);
  a047=(a000*a001);
  a047=(a047*a003);
  a058=(a058+a077);
  a077=(a010*a058);
  a077=(a007+a077);
  a085=(a085-a079);
  a079=(a035*a085);
  a077=(a077+a079);
  a077=casadi_fmax(a005,a077);
  a077=pow(a077,a044);
  a047=(a047*a077);
  a047=(a047*a058);
  a002=(a002+a047);
  a047=(a000*a001);
  a047=(a047*a003);
  a058=(a010*a027);
  a058=(a007+a058);
  a079=(a035*a024);
  a058=(a058-a079);
  a058=casadi_fmax(a005,a058);
  a058=pow(a058,a044);
  a047=(a047*a058);
  a047=(a047*a027);
  a002=(a002+a047);
  a047=4.6293735614364523e-01;
  a079=(a047*a001);
  a079=(a079*a003);
  a035=(a035*a024);
  a007=(a007+a035);
  a010=(a010*a027);
  a007=(a007-a010);
  a007=casadi_fmax(a005,a007);
  a007=pow(a007,a044);
  a079=(a079*a007);
  a079=(a079*a027);
  a002=(a002+a079);
  a079=(a000*a001);
  a027=arg[3]? arg[3][37] : 0;
  a027=pow(a027,a004);
  a079=(a079*a027);
  a004=arg[3]? arg[3][34] : 0;
  a006=(a006*a004);
  a004=(a008-a009);
  a010=(a019*a018);
  a004=(a004+a010);
  a010=(a013*a011);
  a004=(a004-a010);
  a004=(a004-a017);
  a010=(a022*a023);
  a010=(a010*a025);
  a035=arg[3]? arg[3][35] : 0;
  a030=arg[3]? arg[3][36] : 0;
  a035=(a035/a030);
  a035=(a026-a035);
  a010=(a010*a035);
  a035=cos(a010);
  a030=(a021*a035);
  a010=sin(a010);
  a067=(a029*a010);
  a068=(a030+a067);
  a055=(a004*a068);
  a055=(a006+a055);
  a070=(a033-a034);
  a086=(a013*a039);
  a070=(a070+a086);
  a070=(a070+a037);
  a086=(a019*a038);
  a070=(a070-a086);
  a086=(a029*a035);
  a087=(a041*a010);
  a088=(a086+a087);
  a089=(a070*a088);
  a055=(a055+a089);
  a055=casadi_fmax(a005,a055);
  a055=pow(a055,a044);
  a079=(a079*a055);
  a079=(a079*a068);
  a068=arg[3]? arg[3][39] : 0;
  a089=(a045-a046);
  a090=(a019*a051);
  a089=(a089+a090);
  a090=(a013*a048);
  a089=(a089-a090);
  a089=(a089-a050);
  a089=(a068*a089);
  a079=(a079-a089);
  a089=(a000*a001);
  a089=(a089*a027);
  a052=(a052*a010);
  a030=(a030+a052);
  a050=(a004*a030);
  a050=(a006+a050);
  a029=(a029*a035);
  a087=(a087-a029);
  a090=(a070*a087);
  a050=(a050+a090);
  a050=casadi_fmax(a005,a050);
  a050=pow(a050,a044);
  a089=(a089*a050);
  a089=(a089*a030);
  a079=(a079+a089);
  a089=(a000*a001);
  a089=(a089*a027);
  a030=(a028*a035);
  a090=(a057*a010);
  a091=(a030+a090);
  a092=(a004*a091);
  a092=(a006+a092);
  a093=(a057*a035);
  a094=(a062*a010);
  a095=(a093+a094);
  a096=(a070*a095);
  a092=(a092+a096);
  a092=casadi_fmax(a005,a092);
  a092=pow(a092,a044);
  a089=(a089*a092);
  a089=(a089*a091);
  a079=(a079+a089);
  a089=(a000*a001);
  a089=(a089*a027);
  a059=(a059*a010);
  a030=(a030+a059);
  a091=(a004*a030);
  a091=(a006+a091);
  a057=(a057*a035);
  a094=(a094-a057);
  a096=(a070*a094);
  a091=(a091+a096);
  a091=casadi_fmax(a005,a091);
  a091=pow(a091,a044);
  a089=(a089*a091);
  a089=(a089*a030);
  a079=(a079+a089);
  a089=(a000*a001);
  a089=(a089*a027);
  a030=(a056*a035);
  a096=(a069*a010);
  a097=(a030+a096);
  a098=(a004*a097);
  a098=(a006+a098);
  a099=(a069*a035);
  a100=(a074*a010);
  a101=(a099+a100);
  a102=(a070*a101);
  a098=(a098+a102);
  a098=casadi_fmax(a005,a098);
  a098=pow(a098,a044);
  a089=(a089*a098);
  a089=(a089*a097);
  a079=(a079+a089);
  a089=(a000*a001);
  a089=(a089*a027);
  a071=(a071*a010);
  a030=(a030+a071);
  a097=(a004*a030);
  a097=(a006+a097);
  a069=(a069*a035);
  a100=(a100-a069);
  a102=(a070*a100);
  a097=(a097+a102);
  a097=casadi_fmax(a005,a097);
  a097=pow(a097,a044);
  a089=(a089*a097);
  a089=(a089*a030);
  a079=(a079+a089);
  a089=(a000*a001);
  a089=(a089*a027);
  a041=(a041*a035);
  a067=(a067+a041);
  a030=(a004*a067);
  a030=(a006+a030);
  a021=(a021*a010);
  a086=(a021+a086);
  a102=(a070*a086);
  a030=(a030+a102);
  a030=casadi_fmax(a005,a030);
  a030=pow(a030,a044);
  a089=(a089*a030);
  a089=(a089*a067);
  a079=(a079+a089);
  a089=(a000*a001);
  a089=(a089*a027);
  a062=(a062*a035);
  a090=(a090+a062);
  a067=(a004*a090);
  a067=(a006+a067);
  a028=(a028*a010);
  a093=(a028+a093);
  a102=(a070*a093);
  a067=(a067+a102);
  a067=casadi_fmax(a005,a067);
  a067=pow(a067,a044);
  a089=(a089*a067);
  a089=(a089*a090);
  a079=(a079+a089);
  a089=(a000*a001);
  a089=(a089*a027);
  a074=(a074*a035);
  a096=(a096+a074);
  a090=(a004*a096);
  a090=(a006+a090);
  a056=(a056*a010);
  a099=(a056+a099);
  a102=(a070*a099);
  a090=(a090+a102);
  a090=casadi_fmax(a005,a090);
  a090=pow(a090,a044);
  a089=(a089*a090);
  a089=(a089*a096);
  a079=(a079+a089);
  a089=(a000*a001);
  a089=(a089*a027);
  a041=(a041+a052);
  a052=(a004*a041);
  a052=(a006+a052);
  a021=(a021-a029);
  a029=(a070*a021);
  a052=(a052+a029);
  a052=casadi_fmax(a005,a052);
  a052=pow(a052,a044);
  a089=(a089*a052);
  a089=(a089*a041);
  a079=(a079+a089);
  a089=(a000*a001);
  a089=(a089*a027);
  a062=(a062+a059);
  a059=(a004*a062);
  a059=(a006+a059);
  a028=(a028-a057);
  a057=(a070*a028);
  a059=(a059+a057);
  a059=casadi_fmax(a005,a059);
  a059=pow(a059,a044);
  a089=(a089*a059);
  a089=(a089*a062);
  a079=(a079+a089);
  a089=(a000*a001);
  a089=(a089*a027);
  a074=(a074+a071);
  a071=(a004*a074);
  a071=(a006+a071);
  a056=(a056-a069);
  a069=(a070*a056);
  a071=(a071+a069);
  a071=casadi_fmax(a005,a071);
  a071=pow(a071,a044);
  a089=(a089*a071);
  a089=(a089*a074);
  a079=(a079+a089);
  a089=(a000*a001);
  a089=(a089*a027);
  a074=(a004*a035);
  a074=(a006+a074);
  a069=(a070*a010);
  a074=(a074-a069);
  a074=casadi_fmax(a005,a074);
  a074=pow(a074,a044);
  a089=(a089*a074);
  a089=(a089*a035);
  a079=(a079+a089);
  a089=(a047*a001);
  a089=(a089*a027);
  a070=(a070*a010);
  a006=(a006+a070);
  a004=(a004*a035);
  a006=(a006-a004);
  a006=casadi_fmax(a005,a006);
  a006=pow(a006,a044);
  a089=(a089*a006);
  a089=(a089*a035);
  a079=(a079+a089);
  a089=(a002+a079);
  a035=arg[3]? arg[3][0] : 0;
  a044=casadi_sq(a023);
  a004=(a035*a044);
  a070=(a008-a009);
  a069=(a019-a013);
  a062=(a011*a069);
  a070=(a070+a062);
  a070=(a070-a017);
  a057=arg[3]? arg[3][7] : 0;
  a041=arg[3]? arg[3][8] : 0;
  a029=(a023*a025);
  a041=(a041+a029);
  a029=sin(a041);
  a029=(a057*a029);
  a070=(a070+a029);
  a004=(a004*a070);
  a089=(a089+a004);
  a004=arg[0]? arg[0][9] : 0;
  a070=arg[3]? arg[3][48] : 0;
  a004=(a004*a070);
  a029=arg[3]? arg[3][50] : 0;
  a004=(a004*a029);
  a096=arg[3]? arg[3][47] : 0;
  a004=(a004/a096);
  a102=arg[3]? arg[3][59] : 0;
  a103=(a004-a102);
  a104=arg[3]? arg[3][55] : 0;
  a103=(a103-a104);
  a105=arg[3]? arg[3][6] : 0;
  a106=(a012+a105);
  a106=(a106-a019);
  a018=(a018*a106);
  a018=(a008-a018);
  a107=arg[3]? arg[3][49] : 0;
  a108=sin(a107);
  a018=(a018*a108);
  a103=(a103+a018);
  a109=arg[3]? arg[3][60] : 0;
  a110=arg[3]? arg[3][61] : 0;
  a111=(a096*a023);
  a111=(a111*a025);
  a110=(a110+a111);
  a110=sin(a110);
  a109=(a109*a110);
  a103=(a103-a109);
  a038=(a038*a106);
  a038=(a033+a038);
  a107=cos(a107);
  a109=(a038*a107);
  a103=(a103-a109);
  a103=casadi_fmax(a005,a103);
  a109=(a005<a103);
  a110=arg[3]? arg[3][54] : 0;
  a112=arg[1]? arg[1][9] : 0;
  a112=(a112*a070);
  a112=(a112*a029);
  a112=(a112/a096);
  a113=(a051*a106);
  a045=(a045-a113);
  a045=(a045*a108);
  a113=(a112+a045);
  a114=arg[1]? arg[1][1] : 0;
  a115=arg[1]? arg[1][2] : 0;
  a106=(a115*a106);
  a106=(a114+a106);
  a116=(a106*a107);
  a113=(a113-a116);
  a116=(a110*a113);
  a116=(-a116);
  a116=(a109?a116:0);
  a117=arg[3]? arg[3][57] : 0;
  a118=(a026+a117);
  a119=3.1830988618379069e-01;
  a022=(a022*a096);
  a022=(a022*a023);
  a022=(a022*a025);
  a119=(a119*a022);
  a117=(a117+a119);
  a117=floor(a117);
  a118=(a118-a117);
  a118=(a118+a119);
  a119=arg[3]? arg[3][53] : 0;
  a118=(a118<a119);
  a119=arg[3]? arg[3][52] : 0;
  a119=(a118?a119:0);
  a118=(!a118);
  a117=arg[3]? arg[3][51] : 0;
  a118=(a118?a117:0);
  a119=(a119+a118);
  a118=(a103*a119);
  a116=(a116-a118);
  a118=(a116*a108);
  a102=(a102+a104);
  a102=(a102+a004);
  a018=(a018-a102);
  a038=(a038*a107);
  a018=(a018+a038);
  a038=arg[3]? arg[3][62] : 0;
  a102=arg[3]? arg[3][63] : 0;
  a102=(a102+a111);
  a102=sin(a102);
  a038=(a038*a102);
  a018=(a018-a038);
  a018=casadi_fmax(a005,a018);
  a038=(a005<a018);
  a045=(a045-a112);
  a106=(a106*a107);
  a045=(a045+a106);
  a106=(a110*a045);
  a106=(a038?a106:0);
  a112=(a018*a119);
  a106=(a106+a112);
  a108=(a106*a108);
  a118=(a118-a108);
  a089=(a089+a118);
  a008=(a008-a009);
  a008=(a008+a062);
  a062=sin(a041);
  a062=(a057*a062);
  a008=(a008+a062);
  a008=(a008-a017);
  a017=arg[3]? arg[3][15] : 0;
  a062=(a008*a017);
  a108=arg[3]? arg[3][9] : 0;
  a112=casadi_sq(a108);
  a102=casadi_sq(a008);
  a111=(a033-a034);
  a111=(a111+a037);
  a004=cos(a041);
  a004=(a057*a004);
  a111=(a111+a004);
  a069=(a039*a069);
  a111=(a111-a069);
  a004=casadi_sq(a111);
  a102=(a102+a004);
  a112=casadi_fmax(a112,a102);
  a102=sqrt(a112);
  a062=(a062/a102);
  a112=sqrt(a112);
  a112=(a112-a108);
  a005=casadi_fmax(a005,a112);
  a062=(a062*a005);
  a112=(a111*a017);
  a004=arg[3]? arg[3][16] : 0;
  a112=(a112*a004);
  a112=(a112/a102);
  a112=(a112*a005);
  a104=casadi_sign(a023);
  a112=(a112*a104);
  a062=(a062+a112);
  a089=(a089-a062);
  a112=1.0526315789473684e+00;
  a117=9.0249999999999997e-01;
  a022=casadi_sq(a008);
  a120=casadi_sq(a111);
  a121=(a022+a120);
  a122=casadi_sq(a108);
  a123=(a121/a122);
  a123=casadi_fmax(a117,a123);
  a124=sqrt(a123);
  a125=(a112*a124);
  a126=-3.9269908169872414e-01;
  a127=arg[3]? arg[3][11] : 0;
  a128=(a126*a127);
  a129=arg[3]? arg[3][10] : 0;
  a128=(a128*a129);
  a130=arg[3]? arg[3][12] : 0;
  a130=casadi_sq(a130);
  a128=(a128*a130);
  a131=arg[3]? arg[3][14] : 0;
  a128=(a128/a131);
  a132=9.4999999999999996e-01;
  a133=(a132*a008);
  a133=(a133/a108);
  a134=sqrt(a123);
  a133=(a133/a134);
  a117=(a117/a122);
  a117=(a117*a120);
  a117=(a117/a123);
  a135=-9.0249999999999997e-01;
  a136=(a135/a122);
  a136=(a136*a022);
  a136=(a136/a123);
  a117=(a117+a136);
  a133=(a133*a117);
  a136=1.7147499999999998e+00;
  a136=(a136*a008);
  a137=casadi_sq(a108);
  a137=(a108*a137);
  a136=(a136/a137);
  a136=(a136*a120);
  a120=-1.5000000000000000e+00;
  a120=pow(a123,a120);
  a136=(a136*a120);
  a133=(a133+a136);
  a136=4.;
  a138=(a136*a023);
  a138=(a138*a025);
  a025=sin(a138);
  a139=(a133*a025);
  a140=(a132*a111);
  a140=(a140/a108);
  a140=(a140/a134);
  a140=(a140*a117);
  a117=-1.7147499999999998e+00;
  a117=(a117*a111);
  a117=(a117/a137);
  a117=(a117*a022);
  a117=(a117*a120);
  a140=(a140+a117);
  a138=cos(a138);
  a117=(a140*a138);
  a139=(a139+a117);
  a128=(a128*a139);
  a117=8.;
  a117=(a117/a122);
  a120=casadi_sq(a131);
  a117=(a117*a120);
  a135=(a135/a122);
  a135=(a135/a123);
  a135=(a135*a121);
  a135=(a026+a135);
  a022=sqrt(a135);
  a026=(a026+a022);
  a022=casadi_sq(a026);
  a022=(a026*a022);
  a117=(a117/a022);
  a117=(a117/a135);
  a137=2.1614403506505475e+00;
  a141=casadi_sq(a108);
  a141=(a108*a141);
  a141=casadi_sq(a141);
  a141=(a108*a141);
  a141=casadi_sq(a141);
  a142=(a137/a141);
  a142=(a142*a120);
  a143=casadi_sq(a026);
  a143=(a026*a143);
  a143=casadi_sq(a143);
  a143=(a026*a143);
  a143=casadi_sq(a143);
  a143=(a026*a143);
  a142=(a142/a143);
  a142=(a142/a135);
  a144=casadi_sq(a121);
  a144=(a121*a144);
  a144=casadi_sq(a144);
  a142=(a142*a144);
  a145=casadi_sq(a123);
  a145=(a123*a145);
  a145=casadi_sq(a145);
  a142=(a142/a145);
  a117=(a117+a142);
  a142=3.2580249999999999e+00;
  a146=casadi_sq(a108);
  a146=(a108*a146);
  a146=casadi_sq(a146);
  a147=(a142/a146);
  a147=(a147*a120);
  a148=casadi_sq(a026);
  a148=(a026*a148);
  a148=casadi_sq(a148);
  a148=(a026*a148);
  a147=(a147/a148);
  a147=(a147/a135);
  a149=casadi_sq(a121);
  a147=(a147*a149);
  a150=casadi_sq(a123);
  a147=(a147/a150);
  a117=(a117+a147);
  a147=2.3949477569535151e+00;
  a151=casadi_sq(a108);
  a151=(a108*a151);
  a151=casadi_sq(a151);
  a151=casadi_sq(a151);
  a152=(a147/a151);
  a152=(a152*a120);
  a153=casadi_sq(a026);
  a153=(a026*a153);
  a153=casadi_sq(a153);
  a153=casadi_sq(a153);
  a153=(a026*a153);
  a152=(a152/a153);
  a152=(a152/a135);
  a154=casadi_sq(a121);
  a154=casadi_sq(a154);
  a154=(a121*a154);
  a152=(a152*a154);
  a155=casadi_sq(a123);
  a155=casadi_sq(a155);
  a155=(a123*a155);
  a152=(a152/a155);
  a117=(a117+a152);
  a152=2.6536817251562494e+00;
  a156=casadi_sq(a108);
  a156=casadi_sq(a156);
  a156=(a108*a156);
  a156=casadi_sq(a156);
  a157=(a152/a156);
  a157=(a157*a120);
  a158=casadi_sq(a026);
  a158=casadi_sq(a158);
  a158=(a026*a158);
  a158=casadi_sq(a158);
  a158=(a026*a158);
  a157=(a157/a158);
  a157=(a157/a135);
  a159=casadi_sq(a121);
  a159=casadi_sq(a159);
  a157=(a157*a159);
  a160=casadi_sq(a123);
  a160=casadi_sq(a160);
  a157=(a157/a160);
  a117=(a117+a157);
  a157=2.9403675624999996e+00;
  a161=casadi_sq(a108);
  a161=casadi_sq(a161);
  a161=casadi_sq(a161);
  a162=(a157/a161);
  a162=(a162*a120);
  a163=casadi_sq(a026);
  a163=casadi_sq(a163);
  a163=casadi_sq(a163);
  a163=(a026*a163);
  a162=(a162/a163);
  a162=(a162/a135);
  a164=casadi_sq(a121);
  a164=(a121*a164);
  a162=(a162*a164);
  a165=casadi_sq(a123);
  a165=(a123*a165);
  a162=(a162/a165);
  a117=(a117+a162);
  a162=3.6099999999999999e+00;
  a166=casadi_sq(a108);
  a166=casadi_sq(a166);
  a167=(a162/a166);
  a167=(a167*a120);
  a168=casadi_sq(a026);
  a168=casadi_sq(a168);
  a168=(a026*a168);
  a167=(a167/a168);
  a167=(a167/a135);
  a167=(a167/a123);
  a167=(a167*a121);
  a117=(a117+a167);
  a167=1.9506999164621190e+00;
  a169=casadi_sq(a108);
  a169=casadi_sq(a169);
  a169=casadi_sq(a169);
  a169=casadi_sq(a169);
  a170=(a167/a169);
  a170=(a170*a120);
  a171=casadi_sq(a026);
  a171=casadi_sq(a171);
  a171=casadi_sq(a171);
  a171=casadi_sq(a171);
  a171=(a026*a171);
  a170=(a170/a171);
  a170=(a170/a135);
  a172=casadi_sq(a121);
  a172=(a121*a172);
  a172=casadi_sq(a172);
  a172=(a121*a172);
  a170=(a170*a172);
  a173=casadi_sq(a123);
  a173=(a123*a173);
  a173=casadi_sq(a173);
  a173=(a123*a173);
  a170=(a170/a173);
  a117=(a117+a170);
  a128=(a128*a117);
  a170=arg[3]? arg[3][13] : 0;
  a170=(2.*a170);
  a174=sin(a170);
  a128=(a128*a174);
  a126=(a126*a127);
  a126=(a126*a129);
  a126=(a126*a130);
  a126=(a126/a131);
  a175=(a132*a111);
  a175=(a175/a108);
  a175=(a175/a134);
  a176=(a132*a111);
  a176=(a176/a108);
  a176=(a176/a134);
  a176=(a176*a140);
  a177=-9.4999999999999996e-01;
  a178=(a177*a008);
  a178=(a178/a108);
  a178=(a178/a134);
  a178=(a178*a133);
  a176=(a176+a178);
  a175=(a175*a176);
  a177=(a177*a008);
  a177=(a177/a108);
  a177=(a177/a134);
  a178=(a132*a008);
  a178=(a178/a108);
  a178=(a178/a134);
  a178=(a178*a140);
  a179=(a132*a111);
  a179=(a179/a108);
  a179=(a179/a134);
  a179=(a179*a133);
  a178=(a178+a179);
  a177=(a177*a178);
  a175=(a175+a177);
  a177=(a175*a025);
  a179=(a132*a008);
  a179=(a179/a108);
  a179=(a179/a134);
  a179=(a179*a176);
  a132=(a132*a111);
  a132=(a132/a108);
  a132=(a132/a134);
  a132=(a132*a178);
  a179=(a179+a132);
  a132=(a179*a138);
  a177=(a177-a132);
  a126=(a126*a177);
  a132=12.;
  a132=(a132/a122);
  a132=(a132*a120);
  a132=(a132/a168);
  a132=(a132/a135);
  a178=(a142/a146);
  a178=(a178*a120);
  a178=(a178/a163);
  a178=(a178/a135);
  a178=(a178*a149);
  a178=(a178/a150);
  a132=(a132+a178);
  a178=(a147/a151);
  a178=(a178*a120);
  a178=(a178/a143);
  a178=(a178/a135);
  a178=(a178*a154);
  a178=(a178/a155);
  a132=(a132+a178);
  a178=(a152/a156);
  a178=(a178*a120);
  a178=(a178/a153);
  a178=(a178/a135);
  a178=(a178*a159);
  a178=(a178/a160);
  a132=(a132+a178);
  a178=(a157/a161);
  a178=(a178*a120);
  a178=(a178/a158);
  a178=(a178/a135);
  a178=(a178*a164);
  a178=(a178/a165);
  a132=(a132+a178);
  a178=(a162/a166);
  a178=(a178*a120);
  a178=(a178/a148);
  a178=(a178/a135);
  a178=(a178/a123);
  a178=(a178*a121);
  a132=(a132+a178);
  a126=(a126*a132);
  a170=cos(a170);
  a126=(a126*a170);
  a128=(a128+a126);
  a126=3.9269908169872414e-01;
  a178=(a126*a127);
  a178=(a178*a129);
  a178=(a178*a130);
  a178=(a178/a131);
  a179=(a179*a025);
  a175=(a175*a138);
  a179=(a179+a175);
  a178=(a178*a179);
  a178=(a178*a132);
  a178=(a178*a174);
  a128=(a128+a178);
  a178=(a126*a127);
  a178=(a178*a129);
  a178=(a178*a130);
  a178=(a178/a131);
  a140=(a140*a025);
  a133=(a133*a138);
  a140=(a140-a133);
  a178=(a178*a140);
  a178=(a178*a117);
  a178=(a178*a170);
  a128=(a128+a178);
  a178=7.4612825522757587e-01;
  a133=(a178*a008);
  a133=(a133*a127);
  a133=(a133*a129);
  a133=(a133/a108);
  a133=(a133*a130);
  a133=(a133/a131);
  a133=(a133/a134);
  a136=(a136/a122);
  a136=(a136*a120);
  a136=(a136/a026);
  a136=(a136/a135);
  a137=(a137/a141);
  a137=(a137*a120);
  a137=(a137/a153);
  a137=(a137/a135);
  a137=(a137*a144);
  a137=(a137/a145);
  a136=(a136+a137);
  a137=1.5888572738328737e+00;
  a145=casadi_sq(a108);
  a145=casadi_sq(a145);
  a145=(a108*a145);
  a145=casadi_sq(a145);
  a145=casadi_sq(a145);
  a137=(a137/a145);
  a137=(a137*a120);
  a145=casadi_sq(a026);
  a145=casadi_sq(a145);
  a145=casadi_sq(a145);
  a145=(a026*a145);
  a145=casadi_sq(a145);
  a026=(a026*a145);
  a137=(a137/a026);
  a137=(a137/a135);
  a026=casadi_sq(a121);
  a026=casadi_sq(a026);
  a026=casadi_sq(a026);
  a026=(a121*a026);
  a137=(a137*a026);
  a026=casadi_sq(a123);
  a026=casadi_sq(a026);
  a026=casadi_sq(a026);
  a026=(a123*a026);
  a137=(a137/a026);
  a136=(a136+a137);
  a142=(a142/a146);
  a142=(a142*a120);
  a142=(a142/a168);
  a142=(a142/a135);
  a142=(a142*a149);
  a142=(a142/a150);
  a136=(a136+a142);
  a147=(a147/a151);
  a147=(a147*a120);
  a147=(a147/a158);
  a147=(a147/a135);
  a147=(a147*a154);
  a147=(a147/a155);
  a136=(a136+a147);
  a152=(a152/a156);
  a152=(a152*a120);
  a152=(a152/a163);
  a152=(a152/a135);
  a152=(a152*a159);
  a152=(a152/a160);
  a136=(a136+a152);
  a157=(a157/a161);
  a157=(a157*a120);
  a157=(a157/a148);
  a157=(a157/a135);
  a157=(a157*a164);
  a157=(a157/a165);
  a136=(a136+a157);
  a157=1.7605066746070623e+00;
  a165=casadi_sq(a108);
  a165=casadi_sq(a165);
  a165=casadi_sq(a165);
  a165=(a108*a165);
  a165=casadi_sq(a165);
  a157=(a157/a165);
  a157=(a157*a120);
  a157=(a157/a171);
  a157=(a157/a135);
  a171=casadi_sq(a121);
  a171=casadi_sq(a171);
  a171=casadi_sq(a171);
  a157=(a157*a171);
  a171=casadi_sq(a123);
  a171=casadi_sq(a171);
  a171=casadi_sq(a171);
  a157=(a157/a171);
  a136=(a136+a157);
  a162=(a162/a166);
  a162=(a162*a120);
  a162=(a162/a022);
  a162=(a162/a135);
  a162=(a162/a123);
  a162=(a162*a121);
  a136=(a136+a162);
  a167=(a167/a169);
  a167=(a167*a120);
  a167=(a167/a143);
  a167=(a167/a135);
  a167=(a167*a172);
  a167=(a167/a173);
  a136=(a136+a167);
  a133=(a133*a136);
  a128=(a128+a133);
  a125=(a125*a128);
  a089=(a089+a125);
  a089=(a089/a035);
  if (res[0]!=0) res[0][0]=a089;
  a089=(a000*a001);
  a089=(a089*a003);
  a089=(a089*a032);
  a089=(a089*a043);
  a043=arg[1]? arg[1][5] : 0;
  a032=(a114-a043);
  a128=(a036*a049);
  a032=(a032+a128);
  a020=(a115*a020);
  a032=(a032+a020);
  a020=arg[1]? arg[1][6] : 0;
  a014=(a020*a014);
  a032=(a032-a014);
  a031=(a031*a032);
  a089=(a089-a031);
  a031=(a000*a001);
  a031=(a031*a003);
  a031=(a031*a054);
  a031=(a031*a042);
  a089=(a089+a031);
  a031=(a000*a001);
  a031=(a031*a003);
  a031=(a031*a060);
  a031=(a031*a064);
  a089=(a089+a031);
  a031=(a000*a001);
  a031=(a031*a003);
  a031=(a031*a066);
  a031=(a031*a063);
  a089=(a089+a031);
  a031=(a000*a001);
  a031=(a031*a003);
  a031=(a031*a072);
  a031=(a031*a076);
  a089=(a089+a031);
  a031=(a000*a001);
  a031=(a031*a003);
  a031=(a031*a078);
  a031=(a031*a075);
  a089=(a089+a031);
  a031=(a000*a001);
  a031=(a031*a003);
  a031=(a031*a080);
  a031=(a031*a040);
  a089=(a089+a031);
  a031=(a000*a001);
  a031=(a031*a003);
  a031=(a031*a082);
  a031=(a031*a061);
  a089=(a089+a031);
  a031=(a000*a001);
  a031=(a031*a003);
  a031=(a031*a084);
  a031=(a031*a073);
  a089=(a089+a031);
  a031=(a000*a001);
  a031=(a031*a003);
  a031=(a031*a053);
  a031=(a031*a081);
  a089=(a089+a031);
  a031=(a000*a001);
  a031=(a031*a003);
  a031=(a031*a065);
  a031=(a031*a083);
  a089=(a089+a031);
  a031=(a000*a001);
  a031=(a031*a003);
  a031=(a031*a077);
  a031=(a031*a085);
  a089=(a089+a031);
  a031=(a000*a001);
  a031=(a031*a003);
  a031=(a031*a007);
  a031=(a031*a024);
  a089=(a089+a031);
  a031=(a047*a001);
  a031=(a031*a003);
  a031=(a031*a058);
  a031=(a031*a024);
  a089=(a089+a031);
  a031=(a000*a001);
  a031=(a031*a027);
  a031=(a031*a055);
  a031=(a031*a088);
  a114=(a114-a043);
  a088=(a013*a020);
  a114=(a114+a088);
  a114=(a114+a128);
  a128=(a019*a115);
  a114=(a114-a128);
  a068=(a068*a114);
  a031=(a031-a068);
  a068=(a000*a001);
  a068=(a068*a027);
  a068=(a068*a050);
  a068=(a068*a087);
  a031=(a031+a068);
  a068=(a000*a001);
  a068=(a068*a027);
  a068=(a068*a092);
  a068=(a068*a095);
  a031=(a031+a068);
  a068=(a000*a001);
  a068=(a068*a027);
  a068=(a068*a091);
  a068=(a068*a094);
  a031=(a031+a068);
  a068=(a000*a001);
  a068=(a068*a027);
  a068=(a068*a098);
  a068=(a068*a101);
  a031=(a031+a068);
  a068=(a000*a001);
  a068=(a068*a027);
  a068=(a068*a097);
  a068=(a068*a100);
  a031=(a031+a068);
  a068=(a000*a001);
  a068=(a068*a027);
  a068=(a068*a030);
  a068=(a068*a086);
  a031=(a031+a068);
  a068=(a000*a001);
  a068=(a068*a027);
  a068=(a068*a067);
  a068=(a068*a093);
  a031=(a031+a068);
  a068=(a000*a001);
  a068=(a068*a027);
  a068=(a068*a090);
  a068=(a068*a099);
  a031=(a031+a068);
  a068=(a000*a001);
  a068=(a068*a027);
  a068=(a068*a052);
  a068=(a068*a021);
  a031=(a031+a068);
  a068=(a000*a001);
  a068=(a068*a027);
  a068=(a068*a059);
  a068=(a068*a028);
  a031=(a031+a068);
  a068=(a000*a001);
  a068=(a068*a027);
  a068=(a068*a071);
  a068=(a068*a056);
  a031=(a031+a068);
  a000=(a000*a001);
  a000=(a000*a027);
  a000=(a000*a006);
  a000=(a000*a010);
  a031=(a031+a000);
  a047=(a047*a001);
  a047=(a047*a027);
  a047=(a047*a074);
  a047=(a047*a010);
  a031=(a031+a047);
  a047=(a089+a031);
  a044=(a035*a044);
  a033=(a033-a034);
  a033=(a033+a037);
  a033=(a033-a069);
  a041=cos(a041);
  a057=(a057*a041);
  a033=(a033+a057);
  a044=(a044*a033);
  a047=(a047+a044);
  a106=(a106*a107);
  a116=(a116*a107);
  a106=(a106+a116);
  a047=(a047-a106);
  a008=(a008*a017);
  a008=(a008*a004);
  a008=(a008/a102);
  a008=(a008*a005);
  a008=(a008*a104);
  a017=(a111*a017);
  a017=(a017/a102);
  a017=(a017*a005);
  a008=(a008-a017);
  a047=(a047+a008);
  a112=(a112*a124);
  a124=(a126*a127);
  a124=(a124*a129);
  a124=(a124*a130);
  a124=(a124/a131);
  a124=(a124*a139);
  a124=(a124*a117);
  a124=(a124*a170);
  a139=(a126*a127);
  a139=(a139*a129);
  a139=(a139*a130);
  a139=(a139/a131);
  a139=(a139*a179);
  a139=(a139*a132);
  a139=(a139*a170);
  a124=(a124+a139);
  a139=(a126*a127);
  a139=(a139*a129);
  a139=(a139*a130);
  a139=(a139/a131);
  a139=(a139*a140);
  a139=(a139*a117);
  a139=(a139*a174);
  a124=(a124+a139);
  a126=(a126*a127);
  a126=(a126*a129);
  a126=(a126*a130);
  a126=(a126/a131);
  a126=(a126*a177);
  a126=(a126*a132);
  a126=(a126*a174);
  a124=(a124+a126);
  a178=(a178*a111);
  a178=(a178*a127);
  a178=(a178*a129);
  a178=(a178/a108);
  a178=(a178*a130);
  a178=(a178/a131);
  a178=(a178/a134);
  a178=(a178*a136);
  a124=(a124+a178);
  a112=(a112*a124);
  a047=(a047+a112);
  a124=arg[3]? arg[3][64] : 0;
  a178=(a124*a035);
  a047=(a047-a178);
  a047=(a047/a035);
  if (res[0]!=0) res[0][1]=a047;
  a047=(a089*a012);
  a035=(a012*a106);
  a047=(a047-a035);
  a035=(a106*a105);
  a047=(a047-a035);
  a035=(a089*a019);
  a047=(a047-a035);
  a035=(a031*a019);
  a047=(a047-a035);
  a106=(a106*a019);
  a047=(a047+a106);
  a106=arg[3]? arg[3][1] : 0;
  a035=(a106*a023);
  a035=(a035*a051);
  a047=(a047+a035);
  a035=arg[3]? arg[3][2] : 0;
  a047=(a047/a035);
  if (res[0]!=0) res[0][2]=a047;
  a047=(a002*a019);
  a051=(a079*a019);
  a047=(a047+a051);
  a051=(a118*a019);
  a047=(a047+a051);
  a051=(a002*a012);
  a047=(a047-a051);
  a051=(a012*a118);
  a047=(a047-a051);
  a118=(a118*a105);
  a047=(a047-a118);
  a106=(a106*a115);
  a106=(a106*a023);
  a047=(a047-a106);
  a047=(a047/a035);
  if (res[0]!=0) res[0][3]=a047;
  a047=arg[3]? arg[3][29] : 0;
  a046=(a046*a047);
  a047=arg[3]? arg[3][24] : 0;
  a009=(a009*a047);
  a047=(a079+a002);
  a047=(a047-a062);
  a047=(a125+a047);
  a009=(a009+a047);
  a046=(a046+a009);
  a009=arg[3]? arg[3][17] : 0;
  a046=(a046/a009);
  a046=(-a046);
  if (res[0]!=0) res[0][4]=a046;
  a046=arg[3]? arg[3][30] : 0;
  a043=(a043*a046);
  a046=arg[3]? arg[3][25] : 0;
  a034=(a034*a046);
  a124=(a124*a009);
  a046=(a031+a089);
  a046=(a008+a046);
  a046=(a112+a046);
  a124=(a124+a046);
  a034=(a034+a124);
  a043=(a043+a034);
  a043=(a043/a009);
  a043=(-a043);
  if (res[0]!=0) res[0][5]=a043;
  a043=(a089*a013);
  a009=(a031*a013);
  a043=(a043+a009);
  a009=(a013*a008);
  a043=(a043+a009);
  a009=(a013*a112);
  a043=(a043+a009);
  a009=(a089*a012);
  a043=(a043-a009);
  a009=arg[3]? arg[3][26] : 0;
  a039=(a039*a009);
  a043=(a043-a039);
  a039=arg[3]? arg[3][31] : 0;
  a020=(a020*a039);
  a043=(a043-a020);
  a020=(a019*a008);
  a043=(a043-a020);
  a020=(a019*a112);
  a043=(a043-a020);
  a020=arg[3]? arg[3][18] : 0;
  a043=(a043/a020);
  if (res[0]!=0) res[0][6]=a043;
  a089=(a089*a036);
  a043=arg[3]? arg[3][56] : 0;
  a089=(a089-a043);
  a031=(a031*a036);
  a089=(a089+a031);
  a008=(a036*a008);
  a089=(a089+a008);
  a036=(a036*a112);
  a089=(a089+a036);
  a036=(a002*a015);
  a089=(a089-a036);
  a036=(a079*a015);
  a089=(a089-a036);
  a036=(a015*a062);
  a089=(a089+a036);
  a015=(a015*a125);
  a089=(a089-a015);
  a015=arg[3]? arg[3][27] : 0;
  a016=(a016*a015);
  a089=(a089-a016);
  a016=arg[3]? arg[3][32] : 0;
  a049=(a049*a016);
  a089=(a089-a049);
  a049=arg[3]? arg[3][19] : 0;
  a089=(a089/a049);
  if (res[0]!=0) res[0][7]=a089;
  a012=(a002*a012);
  a089=(a019*a062);
  a012=(a012-a089);
  a019=(a019*a125);
  a012=(a012+a019);
  a002=(a002*a013);
  a012=(a012-a002);
  a079=(a079*a013);
  a012=(a012-a079);
  a062=(a013*a062);
  a012=(a012+a062);
  a013=(a013*a125);
  a012=(a012-a013);
  a013=arg[3]? arg[3][28] : 0;
  a011=(a011*a013);
  a012=(a012-a011);
  a011=arg[3]? arg[3][33] : 0;
  a048=(a048*a011);
  a012=(a012-a048);
  a048=arg[3]? arg[3][20] : 0;
  a012=(a012/a048);
  if (res[0]!=0) res[0][8]=a012;
  a043=(a070*a043);
  a043=(a043/a096);
  a113=(a110*a113);
  a109=(a109?a113:0);
  a103=(a103*a119);
  a109=(a109+a103);
  a110=(a110*a045);
  a110=(-a110);
  a038=(a038?a110:0);
  a109=(a109+a038);
  a018=(a018*a119);
  a109=(a109-a018);
  a070=(a070*a109);
  a070=(a070*a029);
  a070=(a070/a096);
  a043=(a043-a070);
  a070=arg[3]? arg[3][58] : 0;
  a043=(a043/a070);
  if (res[0]!=0) res[0][9]=a043;
  return 0;
}

CASADI_SYMBOL_EXPORT int acceleration(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f9(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int acceleration_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void acceleration_release(int mem) {
}

CASADI_SYMBOL_EXPORT void acceleration_incref(void) {
}

CASADI_SYMBOL_EXPORT void acceleration_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int acceleration_n_in(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_int acceleration_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real acceleration_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* acceleration_name_in(casadi_int i) {
  switch (i) {
    case 0: return "q";
    case 1: return "q_dot";
    case 2: return "time";
    case 3: return "parameters";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* acceleration_name_out(casadi_int i) {
  switch (i) {
    case 0: return "q_ddot";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* acceleration_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s2;
    case 1: return casadi_s2;
    case 2: return casadi_s0;
    case 3: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* acceleration_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int acceleration_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int acceleration_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* outputs:(q[10],q_dot[10],time,parameters[65])->(y[114]) */
static int casadi_f10(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  casadi_real a60, a61, a62, a63, a64, a65, a66, a67, a68, a69, a70, a71;
  casadi_real a72, a73, a74, a75, a76, a77, a78, a79, a80, a81, a82, a83;
  casadi_real a84, a85, a86, a87, a88, a89, a90;
  a00=-4.6293735614364523e-01;
  a01=arg[3]? arg[3][46] : 0;
  a02=(a00*a01);
  a03=arg[3]? arg[3][37] : 0;
  a04=8.8888888888888884e-01;
  a03=pow(a03,a04);
  a02=(a02*a03);
  a05=0.;
  a06=-5.0000000000000000e-01;
  a07=arg[3]? arg[3][34] : 0;
  a07=(a06*a07);
  a08=arg[0]? arg[0][0] : 0;
  a09=arg[0]? arg[0][4] : 0;
  a10=(a08-a09);
  a11=arg[3]? arg[3][5] : 0;
  a12=arg[0]? arg[0][3] : 0;
  a13=(a11*a12);
  a10=(a10+a13);
  a13=arg[3]? arg[3][23] : 0;
  a14=arg[0]? arg[0][8] : 0;
  a15=(a13*a14);
  a10=(a10-a15);
  a15=arg[3]? arg[3][22] : 0;
  a16=arg[0]? arg[0][7] : 0;
  a17=(a15*a16);
  a10=(a10-a17);
  a18=9.0096886790241915e-01;
  a19=5.0000000000000000e-01;
  a20=arg[3]? arg[3][3] : 0;
  a21=(a19*a20);
  a22=arg[2]? arg[2][0] : 0;
  a21=(a21*a22);
  a23=1.;
  a24=arg[3]? arg[3][35] : 0;
  a25=arg[3]? arg[3][36] : 0;
  a24=(a24/a25);
  a24=(a23-a24);
  a21=(a21*a24);
  a26=cos(a21);
  a27=(a18*a26);
  a28=4.3388373911755812e-01;
  a21=sin(a21);
  a29=(a28*a21);
  a30=(a27+a29);
  a31=(a10*a30);
  a31=(a07+a31);
  a32=arg[0]? arg[0][1] : 0;
  a33=arg[0]? arg[0][5] : 0;
  a34=(a32-a33);
  a35=arg[0]? arg[0][6] : 0;
  a36=(a13*a35);
  a34=(a34+a36);
  a36=arg[3]? arg[3][21] : 0;
  a16=(a36*a16);
  a34=(a34+a16);
  a37=arg[0]? arg[0][2] : 0;
  a38=(a11*a37);
  a34=(a34-a38);
  a38=(a28*a26);
  a39=-9.0096886790241915e-01;
  a40=(a39*a21);
  a41=(a38+a40);
  a42=(a34*a41);
  a31=(a31+a42);
  a31=casadi_fmax(a05,a31);
  a42=1.1111111111111112e+00;
  a31=pow(a31,a42);
  a02=(a02*a31);
  a02=(a02*a30);
  a30=arg[3]? arg[3][39] : 0;
  a43=arg[1]? arg[1][0] : 0;
  a44=arg[1]? arg[1][4] : 0;
  a45=(a43-a44);
  a46=arg[1]? arg[1][3] : 0;
  a47=(a11*a46);
  a45=(a45+a47);
  a47=arg[1]? arg[1][8] : 0;
  a48=(a13*a47);
  a45=(a45-a48);
  a48=arg[1]? arg[1][7] : 0;
  a15=(a15*a48);
  a45=(a45-a15);
  a45=(a30*a45);
  a02=(a02-a45);
  a45=(a00*a01);
  a45=(a45*a03);
  a49=-4.3388373911755812e-01;
  a50=(a49*a21);
  a27=(a27+a50);
  a51=(a10*a27);
  a51=(a07+a51);
  a52=(a28*a26);
  a40=(a40-a52);
  a53=(a34*a40);
  a51=(a51+a53);
  a51=casadi_fmax(a05,a51);
  a51=pow(a51,a42);
  a45=(a45*a51);
  a45=(a45*a27);
  a02=(a02+a45);
  a45=(a00*a01);
  a45=(a45*a03);
  a27=6.2348980185873348e-01;
  a53=(a27*a26);
  a54=7.8183148246802980e-01;
  a55=(a54*a21);
  a56=(a53+a55);
  a57=(a10*a56);
  a57=(a07+a57);
  a58=(a54*a26);
  a59=-6.2348980185873348e-01;
  a60=(a59*a21);
  a61=(a58+a60);
  a62=(a34*a61);
  a57=(a57+a62);
  a57=casadi_fmax(a05,a57);
  a57=pow(a57,a42);
  a45=(a45*a57);
  a45=(a45*a56);
  a02=(a02+a45);
  a45=(a00*a01);
  a45=(a45*a03);
  a56=-7.8183148246802980e-01;
  a62=(a56*a21);
  a53=(a53+a62);
  a63=(a10*a53);
  a63=(a07+a63);
  a64=(a54*a26);
  a60=(a60-a64);
  a65=(a34*a60);
  a63=(a63+a65);
  a63=casadi_fmax(a05,a63);
  a63=pow(a63,a42);
  a45=(a45*a63);
  a45=(a45*a53);
  a02=(a02+a45);
  a45=(a00*a01);
  a45=(a45*a03);
  a53=2.2252093395631439e-01;
  a65=(a53*a26);
  a66=9.7492791218182362e-01;
  a67=(a66*a21);
  a68=(a65+a67);
  a69=(a10*a68);
  a69=(a07+a69);
  a70=(a66*a26);
  a71=-2.2252093395631439e-01;
  a72=(a71*a21);
  a73=(a70+a72);
  a74=(a34*a73);
  a69=(a69+a74);
  a69=casadi_fmax(a05,a69);
  a69=pow(a69,a42);
  a45=(a45*a69);
  a45=(a45*a68);
  a02=(a02+a45);
  a45=(a00*a01);
  a45=(a45*a03);
  a68=-9.7492791218182362e-01;
  a74=(a68*a21);
  a65=(a65+a74);
  a75=(a10*a65);
  a75=(a07+a75);
  a76=(a66*a26);
  a72=(a72-a76);
  a77=(a34*a72);
  a75=(a75+a77);
  a75=casadi_fmax(a05,a75);
  a75=pow(a75,a42);
  a45=(a45*a75);
  a45=(a45*a65);
  a02=(a02+a45);
  a45=(a00*a01);
  a45=(a45*a03);
  a65=(a39*a26);
  a29=(a29+a65);
  a77=(a10*a29);
  a77=(a07+a77);
  a78=(a18*a21);
  a38=(a78+a38);
  a79=(a34*a38);
  a77=(a77+a79);
  a77=casadi_fmax(a05,a77);
  a77=pow(a77,a42);
  a45=(a45*a77);
  a45=(a45*a29);
  a02=(a02+a45);
  a45=(a00*a01);
  a45=(a45*a03);
  a29=(a59*a26);
  a55=(a55+a29);
  a79=(a10*a55);
  a79=(a07+a79);
  a80=(a27*a21);
  a58=(a80+a58);
  a81=(a34*a58);
  a79=(a79+a81);
  a79=casadi_fmax(a05,a79);
  a79=pow(a79,a42);
  a45=(a45*a79);
  a45=(a45*a55);
  a02=(a02+a45);
  a45=(a00*a01);
  a45=(a45*a03);
  a55=(a71*a26);
  a67=(a67+a55);
  a81=(a10*a67);
  a81=(a07+a81);
  a82=(a53*a21);
  a70=(a82+a70);
  a83=(a34*a70);
  a81=(a81+a83);
  a81=casadi_fmax(a05,a81);
  a81=pow(a81,a42);
  a45=(a45*a81);
  a45=(a45*a67);
  a02=(a02+a45);
  a45=(a00*a01);
  a45=(a45*a03);
  a65=(a65+a50);
  a50=(a10*a65);
  a50=(a07+a50);
  a78=(a78-a52);
  a52=(a34*a78);
  a50=(a50+a52);
  a50=casadi_fmax(a05,a50);
  a50=pow(a50,a42);
  a45=(a45*a50);
  a45=(a45*a65);
  a02=(a02+a45);
  a45=(a00*a01);
  a45=(a45*a03);
  a29=(a29+a62);
  a62=(a10*a29);
  a62=(a07+a62);
  a80=(a80-a64);
  a64=(a34*a80);
  a62=(a62+a64);
  a62=casadi_fmax(a05,a62);
  a62=pow(a62,a42);
  a45=(a45*a62);
  a45=(a45*a29);
  a02=(a02+a45);
  a45=(a00*a01);
  a45=(a45*a03);
  a55=(a55+a74);
  a74=(a10*a55);
  a74=(a07+a74);
  a82=(a82-a76);
  a76=(a34*a82);
  a74=(a74+a76);
  a74=casadi_fmax(a05,a74);
  a74=pow(a74,a42);
  a45=(a45*a74);
  a45=(a45*a55);
  a02=(a02+a45);
  a45=(a00*a01);
  a45=(a45*a03);
  a55=(a10*a26);
  a55=(a07+a55);
  a76=(a34*a21);
  a55=(a55-a76);
  a55=casadi_fmax(a05,a55);
  a55=pow(a55,a42);
  a45=(a45*a55);
  a45=(a45*a26);
  a02=(a02+a45);
  a45=4.6293735614364523e-01;
  a76=(a45*a01);
  a76=(a76*a03);
  a29=(a34*a21);
  a07=(a07+a29);
  a29=(a10*a26);
  a07=(a07-a29);
  a07=casadi_fmax(a05,a07);
  a07=pow(a07,a42);
  a76=(a76*a07);
  a76=(a76*a26);
  a02=(a02+a76);
  if (res[0]!=0) res[0][0]=a02;
  a02=(a00*a01);
  a02=(a02*a03);
  a02=(a02*a31);
  a02=(a02*a41);
  a41=arg[1]? arg[1][1] : 0;
  a76=arg[1]? arg[1][5] : 0;
  a26=(a41-a76);
  a29=arg[1]? arg[1][6] : 0;
  a64=(a13*a29);
  a26=(a26+a64);
  a36=(a36*a48);
  a26=(a26+a36);
  a48=arg[1]? arg[1][2] : 0;
  a64=(a11*a48);
  a26=(a26-a64);
  a30=(a30*a26);
  a02=(a02-a30);
  a30=(a00*a01);
  a30=(a30*a03);
  a30=(a30*a51);
  a30=(a30*a40);
  a02=(a02+a30);
  a30=(a00*a01);
  a30=(a30*a03);
  a30=(a30*a57);
  a30=(a30*a61);
  a02=(a02+a30);
  a30=(a00*a01);
  a30=(a30*a03);
  a30=(a30*a63);
  a30=(a30*a60);
  a02=(a02+a30);
  a30=(a00*a01);
  a30=(a30*a03);
  a30=(a30*a69);
  a30=(a30*a73);
  a02=(a02+a30);
  a30=(a00*a01);
  a30=(a30*a03);
  a30=(a30*a75);
  a30=(a30*a72);
  a02=(a02+a30);
  a30=(a00*a01);
  a30=(a30*a03);
  a30=(a30*a77);
  a30=(a30*a38);
  a02=(a02+a30);
  a30=(a00*a01);
  a30=(a30*a03);
  a30=(a30*a79);
  a30=(a30*a58);
  a02=(a02+a30);
  a30=(a00*a01);
  a30=(a30*a03);
  a30=(a30*a81);
  a30=(a30*a70);
  a02=(a02+a30);
  a30=(a00*a01);
  a30=(a30*a03);
  a30=(a30*a50);
  a30=(a30*a78);
  a02=(a02+a30);
  a30=(a00*a01);
  a30=(a30*a03);
  a30=(a30*a62);
  a30=(a30*a80);
  a02=(a02+a30);
  a30=(a00*a01);
  a30=(a30*a03);
  a30=(a30*a74);
  a30=(a30*a82);
  a02=(a02+a30);
  a30=(a00*a01);
  a30=(a30*a03);
  a30=(a30*a07);
  a30=(a30*a21);
  a02=(a02+a30);
  a30=(a45*a01);
  a30=(a30*a03);
  a30=(a30*a55);
  a30=(a30*a21);
  a02=(a02+a30);
  if (res[0]!=0) res[0][1]=a02;
  a02=(a45*a01);
  a02=(a02*a03);
  a02=(a02*a55);
  if (res[0]!=0) res[0][2]=a02;
  a55=(a45*a01);
  a55=(a55*a03);
  a55=(a55*a31);
  if (res[0]!=0) res[0][3]=a55;
  a31=(a45*a01);
  a31=(a31*a03);
  a31=(a31*a57);
  if (res[0]!=0) res[0][4]=a31;
  a57=(a45*a01);
  a57=(a57*a03);
  a57=(a57*a69);
  if (res[0]!=0) res[0][5]=a57;
  a69=(a45*a01);
  a69=(a69*a03);
  a69=(a69*a81);
  if (res[0]!=0) res[0][6]=a69;
  a81=(a45*a01);
  a81=(a81*a03);
  a81=(a81*a79);
  if (res[0]!=0) res[0][7]=a81;
  a79=(a45*a01);
  a79=(a79*a03);
  a79=(a79*a77);
  if (res[0]!=0) res[0][8]=a79;
  a77=(a45*a01);
  a77=(a77*a03);
  a77=(a77*a07);
  if (res[0]!=0) res[0][9]=a77;
  a07=(a45*a01);
  a07=(a07*a03);
  a07=(a07*a50);
  if (res[0]!=0) res[0][10]=a07;
  a50=(a45*a01);
  a50=(a50*a03);
  a50=(a50*a62);
  if (res[0]!=0) res[0][11]=a50;
  a62=(a45*a01);
  a62=(a62*a03);
  a62=(a62*a74);
  if (res[0]!=0) res[0][12]=a62;
  a74=(a45*a01);
  a74=(a74*a03);
  a74=(a74*a75);
  if (res[0]!=0) res[0][13]=a74;
  a75=(a45*a01);
  a75=(a75*a03);
  a75=(a75*a63);
  if (res[0]!=0) res[0][14]=a75;
  a63=(a45*a01);
  a63=(a63*a03);
  a63=(a63*a51);
  if (res[0]!=0) res[0][15]=a63;
  a51=1.2500000000000000e-01;
  a25=(a51*a25);
  a03=arg[3]? arg[3][38] : 0;
  a25=(a25*a03);
  a03=casadi_sq(a20);
  a25=(a25*a03);
  a03=casadi_sq(a24);
  a25=(a25*a03);
  a02=(a02+a25);
  if (res[0]!=0) res[0][16]=a02;
  a55=(a55+a25);
  if (res[0]!=0) res[0][17]=a55;
  a31=(a31+a25);
  if (res[0]!=0) res[0][18]=a31;
  a57=(a57+a25);
  if (res[0]!=0) res[0][19]=a57;
  a69=(a69+a25);
  if (res[0]!=0) res[0][20]=a69;
  a81=(a81+a25);
  if (res[0]!=0) res[0][21]=a81;
  a79=(a79+a25);
  if (res[0]!=0) res[0][22]=a79;
  a77=(a77+a25);
  if (res[0]!=0) res[0][23]=a77;
  a07=(a07+a25);
  if (res[0]!=0) res[0][24]=a07;
  a50=(a50+a25);
  if (res[0]!=0) res[0][25]=a50;
  a62=(a62+a25);
  if (res[0]!=0) res[0][26]=a62;
  a74=(a74+a25);
  if (res[0]!=0) res[0][27]=a74;
  a75=(a75+a25);
  if (res[0]!=0) res[0][28]=a75;
  a63=(a63+a25);
  if (res[0]!=0) res[0][29]=a63;
  a63=(a06*a20);
  a63=(a63*a22);
  a63=(a63*a24);
  if (res[0]!=0) res[0][30]=a63;
  a24=4.4879895051282759e-01;
  a25=(a24+a63);
  if (res[0]!=0) res[0][31]=a25;
  a25=8.9759790102565518e-01;
  a75=(a25+a63);
  if (res[0]!=0) res[0][32]=a75;
  a75=1.3463968515384828e+00;
  a74=(a75+a63);
  if (res[0]!=0) res[0][33]=a74;
  a74=1.7951958020513104e+00;
  a62=(a74+a63);
  if (res[0]!=0) res[0][34]=a62;
  a62=2.2439947525641379e+00;
  a50=(a62+a63);
  if (res[0]!=0) res[0][35]=a50;
  a50=2.6927937030769655e+00;
  a07=(a50+a63);
  if (res[0]!=0) res[0][36]=a07;
  a07=3.1415926535897931e+00;
  a77=(a07+a63);
  if (res[0]!=0) res[0][37]=a77;
  a77=3.5903916041026207e+00;
  a79=(a77+a63);
  if (res[0]!=0) res[0][38]=a79;
  a79=4.0391905546154483e+00;
  a81=(a79+a63);
  if (res[0]!=0) res[0][39]=a81;
  a81=4.4879895051282759e+00;
  a69=(a81+a63);
  if (res[0]!=0) res[0][40]=a69;
  a69=4.9367884556411035e+00;
  a57=(a69+a63);
  if (res[0]!=0) res[0][41]=a57;
  a57=5.3855874061539311e+00;
  a31=(a57+a63);
  if (res[0]!=0) res[0][42]=a31;
  a31=5.8343863566667586e+00;
  a63=(a31+a63);
  if (res[0]!=0) res[0][43]=a63;
  a63=(a00*a01);
  a55=arg[3]? arg[3][43] : 0;
  a55=pow(a55,a04);
  a63=(a63*a55);
  a04=arg[3]? arg[3][40] : 0;
  a04=(a06*a04);
  a02=(a08-a09);
  a03=arg[3]? arg[3][4] : 0;
  a30=(a03-a13);
  a21=(a14*a30);
  a02=(a02+a21);
  a02=(a02-a17);
  a21=(a03-a11);
  a82=(a12*a21);
  a02=(a02-a82);
  a82=(a19*a20);
  a82=(a82*a22);
  a80=arg[3]? arg[3][41] : 0;
  a78=arg[3]? arg[3][42] : 0;
  a80=(a80/a78);
  a80=(a23-a80);
  a82=(a82*a80);
  a70=cos(a82);
  a58=(a18*a70);
  a82=sin(a82);
  a38=(a28*a82);
  a72=(a58+a38);
  a73=(a02*a72);
  a73=(a04+a73);
  a60=(a32-a33);
  a60=(a60+a16);
  a61=(a37*a21);
  a60=(a60+a61);
  a61=(a35*a30);
  a60=(a60-a61);
  a61=(a28*a70);
  a40=(a39*a82);
  a26=(a61+a40);
  a64=(a60*a26);
  a73=(a73+a64);
  a73=casadi_fmax(a05,a73);
  a73=pow(a73,a42);
  a63=(a63*a73);
  a63=(a63*a72);
  a72=arg[3]? arg[3][45] : 0;
  a44=(a43-a44);
  a47=(a47*a30);
  a44=(a44+a47);
  a44=(a44-a15);
  a15=(a46*a21);
  a44=(a44-a15);
  a44=(a72*a44);
  a63=(a63-a44);
  a44=(a00*a01);
  a44=(a44*a55);
  a49=(a49*a82);
  a58=(a58+a49);
  a15=(a02*a58);
  a15=(a04+a15);
  a28=(a28*a70);
  a40=(a40-a28);
  a47=(a60*a40);
  a15=(a15+a47);
  a15=casadi_fmax(a05,a15);
  a15=pow(a15,a42);
  a44=(a44*a15);
  a44=(a44*a58);
  a63=(a63+a44);
  a44=(a00*a01);
  a44=(a44*a55);
  a58=(a27*a70);
  a47=(a54*a82);
  a64=(a58+a47);
  a65=(a02*a64);
  a65=(a04+a65);
  a52=(a54*a70);
  a67=(a59*a82);
  a83=(a52+a67);
  a84=(a60*a83);
  a65=(a65+a84);
  a65=casadi_fmax(a05,a65);
  a65=pow(a65,a42);
  a44=(a44*a65);
  a44=(a44*a64);
  a63=(a63+a44);
  a44=(a00*a01);
  a44=(a44*a55);
  a56=(a56*a82);
  a58=(a58+a56);
  a64=(a02*a58);
  a64=(a04+a64);
  a54=(a54*a70);
  a67=(a67-a54);
  a84=(a60*a67);
  a64=(a64+a84);
  a64=casadi_fmax(a05,a64);
  a64=pow(a64,a42);
  a44=(a44*a64);
  a44=(a44*a58);
  a63=(a63+a44);
  a44=(a00*a01);
  a44=(a44*a55);
  a58=(a53*a70);
  a84=(a66*a82);
  a85=(a58+a84);
  a86=(a02*a85);
  a86=(a04+a86);
  a87=(a66*a70);
  a88=(a71*a82);
  a89=(a87+a88);
  a90=(a60*a89);
  a86=(a86+a90);
  a86=casadi_fmax(a05,a86);
  a86=pow(a86,a42);
  a44=(a44*a86);
  a44=(a44*a85);
  a63=(a63+a44);
  a44=(a00*a01);
  a44=(a44*a55);
  a68=(a68*a82);
  a58=(a58+a68);
  a85=(a02*a58);
  a85=(a04+a85);
  a66=(a66*a70);
  a88=(a88-a66);
  a90=(a60*a88);
  a85=(a85+a90);
  a85=casadi_fmax(a05,a85);
  a85=pow(a85,a42);
  a44=(a44*a85);
  a44=(a44*a58);
  a63=(a63+a44);
  a44=(a00*a01);
  a44=(a44*a55);
  a39=(a39*a70);
  a38=(a38+a39);
  a58=(a02*a38);
  a58=(a04+a58);
  a18=(a18*a82);
  a61=(a18+a61);
  a90=(a60*a61);
  a58=(a58+a90);
  a58=casadi_fmax(a05,a58);
  a58=pow(a58,a42);
  a44=(a44*a58);
  a44=(a44*a38);
  a63=(a63+a44);
  a44=(a00*a01);
  a44=(a44*a55);
  a59=(a59*a70);
  a47=(a47+a59);
  a38=(a02*a47);
  a38=(a04+a38);
  a27=(a27*a82);
  a52=(a27+a52);
  a90=(a60*a52);
  a38=(a38+a90);
  a38=casadi_fmax(a05,a38);
  a38=pow(a38,a42);
  a44=(a44*a38);
  a44=(a44*a47);
  a63=(a63+a44);
  a44=(a00*a01);
  a44=(a44*a55);
  a71=(a71*a70);
  a84=(a84+a71);
  a47=(a02*a84);
  a47=(a04+a47);
  a53=(a53*a82);
  a87=(a53+a87);
  a90=(a60*a87);
  a47=(a47+a90);
  a47=casadi_fmax(a05,a47);
  a47=pow(a47,a42);
  a44=(a44*a47);
  a44=(a44*a84);
  a63=(a63+a44);
  a44=(a00*a01);
  a44=(a44*a55);
  a39=(a39+a49);
  a49=(a02*a39);
  a49=(a04+a49);
  a18=(a18-a28);
  a28=(a60*a18);
  a49=(a49+a28);
  a49=casadi_fmax(a05,a49);
  a49=pow(a49,a42);
  a44=(a44*a49);
  a44=(a44*a39);
  a63=(a63+a44);
  a44=(a00*a01);
  a44=(a44*a55);
  a59=(a59+a56);
  a56=(a02*a59);
  a56=(a04+a56);
  a27=(a27-a54);
  a54=(a60*a27);
  a56=(a56+a54);
  a56=casadi_fmax(a05,a56);
  a56=pow(a56,a42);
  a44=(a44*a56);
  a44=(a44*a59);
  a63=(a63+a44);
  a44=(a00*a01);
  a44=(a44*a55);
  a71=(a71+a68);
  a68=(a02*a71);
  a68=(a04+a68);
  a53=(a53-a66);
  a66=(a60*a53);
  a68=(a68+a66);
  a68=casadi_fmax(a05,a68);
  a68=pow(a68,a42);
  a44=(a44*a68);
  a44=(a44*a71);
  a63=(a63+a44);
  a44=(a00*a01);
  a44=(a44*a55);
  a71=(a02*a70);
  a71=(a04+a71);
  a66=(a60*a82);
  a71=(a71-a66);
  a71=casadi_fmax(a05,a71);
  a71=pow(a71,a42);
  a44=(a44*a71);
  a44=(a44*a70);
  a63=(a63+a44);
  a44=(a45*a01);
  a44=(a44*a55);
  a66=(a60*a82);
  a04=(a04+a66);
  a66=(a02*a70);
  a04=(a04-a66);
  a04=casadi_fmax(a05,a04);
  a04=pow(a04,a42);
  a44=(a44*a04);
  a44=(a44*a70);
  a63=(a63+a44);
  if (res[0]!=0) res[0][44]=a63;
  a63=(a00*a01);
  a63=(a63*a55);
  a63=(a63*a73);
  a63=(a63*a26);
  a76=(a41-a76);
  a76=(a76+a36);
  a21=(a48*a21);
  a76=(a76+a21);
  a29=(a29*a30);
  a76=(a76-a29);
  a72=(a72*a76);
  a63=(a63-a72);
  a72=(a00*a01);
  a72=(a72*a55);
  a72=(a72*a15);
  a72=(a72*a40);
  a63=(a63+a72);
  a72=(a00*a01);
  a72=(a72*a55);
  a72=(a72*a65);
  a72=(a72*a83);
  a63=(a63+a72);
  a72=(a00*a01);
  a72=(a72*a55);
  a72=(a72*a64);
  a72=(a72*a67);
  a63=(a63+a72);
  a72=(a00*a01);
  a72=(a72*a55);
  a72=(a72*a86);
  a72=(a72*a89);
  a63=(a63+a72);
  a72=(a00*a01);
  a72=(a72*a55);
  a72=(a72*a85);
  a72=(a72*a88);
  a63=(a63+a72);
  a72=(a00*a01);
  a72=(a72*a55);
  a72=(a72*a58);
  a72=(a72*a61);
  a63=(a63+a72);
  a72=(a00*a01);
  a72=(a72*a55);
  a72=(a72*a38);
  a72=(a72*a52);
  a63=(a63+a72);
  a72=(a00*a01);
  a72=(a72*a55);
  a72=(a72*a47);
  a72=(a72*a87);
  a63=(a63+a72);
  a72=(a00*a01);
  a72=(a72*a55);
  a72=(a72*a49);
  a72=(a72*a18);
  a63=(a63+a72);
  a72=(a00*a01);
  a72=(a72*a55);
  a72=(a72*a56);
  a72=(a72*a27);
  a63=(a63+a72);
  a72=(a00*a01);
  a72=(a72*a55);
  a72=(a72*a68);
  a72=(a72*a53);
  a63=(a63+a72);
  a00=(a00*a01);
  a00=(a00*a55);
  a00=(a00*a04);
  a00=(a00*a82);
  a63=(a63+a00);
  a00=(a45*a01);
  a00=(a00*a55);
  a00=(a00*a71);
  a00=(a00*a82);
  a63=(a63+a00);
  if (res[0]!=0) res[0][45]=a63;
  a63=(a45*a01);
  a63=(a63*a55);
  a63=(a63*a71);
  if (res[0]!=0) res[0][46]=a63;
  a71=(a45*a01);
  a71=(a71*a55);
  a71=(a71*a73);
  if (res[0]!=0) res[0][47]=a71;
  a73=(a45*a01);
  a73=(a73*a55);
  a73=(a73*a65);
  if (res[0]!=0) res[0][48]=a73;
  a65=(a45*a01);
  a65=(a65*a55);
  a65=(a65*a86);
  if (res[0]!=0) res[0][49]=a65;
  a86=(a45*a01);
  a86=(a86*a55);
  a86=(a86*a47);
  if (res[0]!=0) res[0][50]=a86;
  a47=(a45*a01);
  a47=(a47*a55);
  a47=(a47*a38);
  if (res[0]!=0) res[0][51]=a47;
  a38=(a45*a01);
  a38=(a38*a55);
  a38=(a38*a58);
  if (res[0]!=0) res[0][52]=a38;
  a58=(a45*a01);
  a58=(a58*a55);
  a58=(a58*a04);
  if (res[0]!=0) res[0][53]=a58;
  a04=(a45*a01);
  a04=(a04*a55);
  a04=(a04*a49);
  if (res[0]!=0) res[0][54]=a04;
  a49=(a45*a01);
  a49=(a49*a55);
  a49=(a49*a56);
  if (res[0]!=0) res[0][55]=a49;
  a56=(a45*a01);
  a56=(a56*a55);
  a56=(a56*a68);
  if (res[0]!=0) res[0][56]=a56;
  a68=(a45*a01);
  a68=(a68*a55);
  a68=(a68*a85);
  if (res[0]!=0) res[0][57]=a68;
  a85=(a45*a01);
  a85=(a85*a55);
  a85=(a85*a64);
  if (res[0]!=0) res[0][58]=a85;
  a45=(a45*a01);
  a45=(a45*a55);
  a45=(a45*a15);
  if (res[0]!=0) res[0][59]=a45;
  a51=(a51*a78);
  a78=arg[3]? arg[3][44] : 0;
  a51=(a51*a78);
  a78=casadi_sq(a20);
  a51=(a51*a78);
  a78=casadi_sq(a80);
  a51=(a51*a78);
  a63=(a63+a51);
  if (res[0]!=0) res[0][60]=a63;
  a71=(a71+a51);
  if (res[0]!=0) res[0][61]=a71;
  a73=(a73+a51);
  if (res[0]!=0) res[0][62]=a73;
  a65=(a65+a51);
  if (res[0]!=0) res[0][63]=a65;
  a86=(a86+a51);
  if (res[0]!=0) res[0][64]=a86;
  a47=(a47+a51);
  if (res[0]!=0) res[0][65]=a47;
  a38=(a38+a51);
  if (res[0]!=0) res[0][66]=a38;
  a58=(a58+a51);
  if (res[0]!=0) res[0][67]=a58;
  a04=(a04+a51);
  if (res[0]!=0) res[0][68]=a04;
  a49=(a49+a51);
  if (res[0]!=0) res[0][69]=a49;
  a56=(a56+a51);
  if (res[0]!=0) res[0][70]=a56;
  a68=(a68+a51);
  if (res[0]!=0) res[0][71]=a68;
  a85=(a85+a51);
  if (res[0]!=0) res[0][72]=a85;
  a45=(a45+a51);
  if (res[0]!=0) res[0][73]=a45;
  a06=(a06*a20);
  a06=(a06*a22);
  a06=(a06*a80);
  if (res[0]!=0) res[0][74]=a06;
  a24=(a24+a06);
  if (res[0]!=0) res[0][75]=a24;
  a25=(a25+a06);
  if (res[0]!=0) res[0][76]=a25;
  a75=(a75+a06);
  if (res[0]!=0) res[0][77]=a75;
  a74=(a74+a06);
  if (res[0]!=0) res[0][78]=a74;
  a62=(a62+a06);
  if (res[0]!=0) res[0][79]=a62;
  a50=(a50+a06);
  if (res[0]!=0) res[0][80]=a50;
  a07=(a07+a06);
  if (res[0]!=0) res[0][81]=a07;
  a77=(a77+a06);
  if (res[0]!=0) res[0][82]=a77;
  a79=(a79+a06);
  if (res[0]!=0) res[0][83]=a79;
  a81=(a81+a06);
  if (res[0]!=0) res[0][84]=a81;
  a69=(a69+a06);
  if (res[0]!=0) res[0][85]=a69;
  a57=(a57+a06);
  if (res[0]!=0) res[0][86]=a57;
  a31=(a31+a06);
  if (res[0]!=0) res[0][87]=a31;
  a31=arg[0]? arg[0][9] : 0;
  a06=arg[3]? arg[3][48] : 0;
  a31=(a31*a06);
  a57=arg[3]? arg[3][50] : 0;
  a31=(a31*a57);
  a69=arg[3]? arg[3][47] : 0;
  a31=(a31/a69);
  a81=arg[3]? arg[3][59] : 0;
  a79=(a31-a81);
  a77=arg[3]? arg[3][55] : 0;
  a79=(a79-a77);
  a07=arg[3]? arg[3][6] : 0;
  a03=(a03+a07);
  a03=(a03-a11);
  a12=(a12*a03);
  a12=(a08-a12);
  a07=arg[3]? arg[3][49] : 0;
  a50=sin(a07);
  a62=(a12*a50);
  a79=(a79+a62);
  a74=arg[3]? arg[3][60] : 0;
  a75=arg[3]? arg[3][61] : 0;
  a25=(a69*a20);
  a25=(a25*a22);
  a75=(a75+a25);
  a75=sin(a75);
  a74=(a74*a75);
  a79=(a79-a74);
  a37=(a37*a03);
  a37=(a32+a37);
  a07=cos(a07);
  a74=(a37*a07);
  a79=(a79-a74);
  a79=casadi_fmax(a05,a79);
  a75=(a05<a79);
  a24=arg[3]? arg[3][54] : 0;
  a80=arg[1]? arg[1][9] : 0;
  a80=(a80*a06);
  a80=(a80*a57);
  a80=(a80/a69);
  a46=(a46*a03);
  a43=(a43-a46);
  a43=(a43*a50);
  a50=(a80+a43);
  a48=(a48*a03);
  a41=(a41+a48);
  a48=(a41*a07);
  a50=(a50-a48);
  a50=(a24*a50);
  a75=(a75?a50:0);
  a50=arg[3]? arg[3][57] : 0;
  a48=(a23+a50);
  a03=3.1830988618379069e-01;
  a19=(a19*a69);
  a19=(a19*a20);
  a19=(a19*a22);
  a03=(a03*a19);
  a50=(a50+a03);
  a50=floor(a50);
  a48=(a48-a50);
  a48=(a48+a03);
  a03=arg[3]? arg[3][53] : 0;
  a48=(a48<a03);
  a03=arg[3]? arg[3][52] : 0;
  a03=(a48?a03:0);
  a48=(!a48);
  a50=arg[3]? arg[3][51] : 0;
  a48=(a48?a50:0);
  a03=(a03+a48);
  a79=(a79*a03);
  a75=(a75+a79);
  a81=(a81+a77);
  a81=(a81+a31);
  a81=(a62-a81);
  a77=(a37*a07);
  a81=(a81+a77);
  a77=arg[3]? arg[3][62] : 0;
  a79=arg[3]? arg[3][63] : 0;
  a79=(a79+a25);
  a79=sin(a79);
  a77=(a77*a79);
  a81=(a81-a77);
  a81=casadi_fmax(a05,a81);
  a77=(a05<a81);
  a43=(a43-a80);
  a41=(a41*a07);
  a43=(a43+a41);
  a24=(a24*a43);
  a24=(-a24);
  a77=(a77?a24:0);
  a75=(a75+a77);
  a81=(a81*a03);
  a75=(a75-a81);
  if (res[0]!=0) res[0][88]=a75;
  if (res[0]!=0) res[0][89]=a03;
  a31=(a31+a62);
  a31=(a31-a74);
  if (res[0]!=0) res[0][90]=a31;
  a31=arg[3]? arg[3][0] : 0;
  a74=casadi_sq(a20);
  a62=(a31*a74);
  a03=(a08-a09);
  a11=(a11-a13);
  a14=(a14*a11);
  a03=(a03+a14);
  a03=(a03-a17);
  a13=arg[3]? arg[3][7] : 0;
  a75=arg[3]? arg[3][8] : 0;
  a81=(a20*a22);
  a75=(a75+a81);
  a81=sin(a75);
  a77=(a13*a81);
  a03=(a03+a77);
  a62=(a62*a03);
  if (res[0]!=0) res[0][91]=a62;
  a74=(a31*a74);
  a62=(a32-a33);
  a62=(a62+a16);
  a35=(a35*a11);
  a62=(a62-a35);
  a11=cos(a75);
  a11=(a13*a11);
  a62=(a62+a11);
  a74=(a74*a62);
  if (res[0]!=0) res[0][92]=a74;
  if (res[0]!=0) res[0][93]=a03;
  if (res[0]!=0) res[0][94]=a62;
  a03=casadi_sq(a03);
  a62=casadi_sq(a62);
  a03=(a03+a62);
  a03=sqrt(a03);
  if (res[0]!=0) res[0][95]=a03;
  a62=arg[3]? arg[3][9] : 0;
  a74=(a62-a03);
  if (res[0]!=0) res[0][96]=a74;
  a74=arg[3]? arg[3][64] : 0;
  a74=(a74*a31);
  a74=(a74*a03);
  a74=(a74*a81);
  if (res[0]!=0) res[0][97]=a74;
  a74=1.0526315789473684e+00;
  a81=9.0249999999999997e-01;
  a08=(a08-a09);
  a08=(a08+a14);
  a14=sin(a75);
  a14=(a13*a14);
  a08=(a08+a14);
  a08=(a08-a17);
  a17=casadi_sq(a08);
  a32=(a32-a33);
  a32=(a32+a16);
  a75=cos(a75);
  a13=(a13*a75);
  a32=(a32+a13);
  a32=(a32-a35);
  a35=casadi_sq(a32);
  a13=(a17+a35);
  a75=casadi_sq(a62);
  a16=(a13/a75);
  a16=casadi_fmax(a81,a16);
  a33=sqrt(a16);
  a14=(a74*a33);
  a09=-3.9269908169872414e-01;
  a03=arg[3]? arg[3][11] : 0;
  a31=(a09*a03);
  a11=arg[3]? arg[3][10] : 0;
  a31=(a31*a11);
  a77=arg[3]? arg[3][12] : 0;
  a77=casadi_sq(a77);
  a31=(a31*a77);
  a24=arg[3]? arg[3][14] : 0;
  a31=(a31/a24);
  a43=9.4999999999999996e-01;
  a41=(a43*a08);
  a41=(a41/a62);
  a07=sqrt(a16);
  a41=(a41/a07);
  a81=(a81/a75);
  a81=(a81*a35);
  a81=(a81/a16);
  a80=-9.0249999999999997e-01;
  a79=(a80/a75);
  a79=(a79*a17);
  a79=(a79/a16);
  a81=(a81+a79);
  a41=(a41*a81);
  a79=1.7147499999999998e+00;
  a79=(a79*a08);
  a25=casadi_sq(a62);
  a25=(a62*a25);
  a79=(a79/a25);
  a79=(a79*a35);
  a35=-1.5000000000000000e+00;
  a35=pow(a16,a35);
  a79=(a79*a35);
  a41=(a41+a79);
  a79=4.;
  a48=(a79*a20);
  a48=(a48*a22);
  a22=sin(a48);
  a50=(a41*a22);
  a19=(a43*a32);
  a19=(a19/a62);
  a19=(a19/a07);
  a19=(a19*a81);
  a81=-1.7147499999999998e+00;
  a81=(a81*a32);
  a81=(a81/a25);
  a81=(a81*a17);
  a81=(a81*a35);
  a19=(a19+a81);
  a48=cos(a48);
  a81=(a19*a48);
  a50=(a50+a81);
  a31=(a31*a50);
  a81=8.;
  a81=(a81/a75);
  a35=casadi_sq(a24);
  a81=(a81*a35);
  a80=(a80/a75);
  a80=(a80/a16);
  a80=(a80*a13);
  a80=(a23+a80);
  a17=sqrt(a80);
  a23=(a23+a17);
  a17=casadi_sq(a23);
  a17=(a23*a17);
  a81=(a81/a17);
  a81=(a81/a80);
  a25=2.1614403506505475e+00;
  a69=casadi_sq(a62);
  a69=(a62*a69);
  a69=casadi_sq(a69);
  a69=(a62*a69);
  a69=casadi_sq(a69);
  a46=(a25/a69);
  a46=(a46*a35);
  a57=casadi_sq(a23);
  a57=(a23*a57);
  a57=casadi_sq(a57);
  a57=(a23*a57);
  a57=casadi_sq(a57);
  a57=(a23*a57);
  a46=(a46/a57);
  a46=(a46/a80);
  a06=casadi_sq(a13);
  a06=(a13*a06);
  a06=casadi_sq(a06);
  a46=(a46*a06);
  a45=casadi_sq(a16);
  a45=(a16*a45);
  a45=casadi_sq(a45);
  a46=(a46/a45);
  a81=(a81+a46);
  a46=3.2580249999999999e+00;
  a51=casadi_sq(a62);
  a51=(a62*a51);
  a51=casadi_sq(a51);
  a85=(a46/a51);
  a85=(a85*a35);
  a68=casadi_sq(a23);
  a68=(a23*a68);
  a68=casadi_sq(a68);
  a68=(a23*a68);
  a85=(a85/a68);
  a85=(a85/a80);
  a56=casadi_sq(a13);
  a85=(a85*a56);
  a49=casadi_sq(a16);
  a85=(a85/a49);
  a81=(a81+a85);
  a85=2.3949477569535151e+00;
  a04=casadi_sq(a62);
  a04=(a62*a04);
  a04=casadi_sq(a04);
  a04=casadi_sq(a04);
  a58=(a85/a04);
  a58=(a58*a35);
  a38=casadi_sq(a23);
  a38=(a23*a38);
  a38=casadi_sq(a38);
  a38=casadi_sq(a38);
  a38=(a23*a38);
  a58=(a58/a38);
  a58=(a58/a80);
  a47=casadi_sq(a13);
  a47=casadi_sq(a47);
  a47=(a13*a47);
  a58=(a58*a47);
  a86=casadi_sq(a16);
  a86=casadi_sq(a86);
  a86=(a16*a86);
  a58=(a58/a86);
  a81=(a81+a58);
  a58=2.6536817251562494e+00;
  a65=casadi_sq(a62);
  a65=casadi_sq(a65);
  a65=(a62*a65);
  a65=casadi_sq(a65);
  a73=(a58/a65);
  a73=(a73*a35);
  a71=casadi_sq(a23);
  a71=casadi_sq(a71);
  a71=(a23*a71);
  a71=casadi_sq(a71);
  a71=(a23*a71);
  a73=(a73/a71);
  a73=(a73/a80);
  a63=casadi_sq(a13);
  a63=casadi_sq(a63);
  a73=(a73*a63);
  a78=casadi_sq(a16);
  a78=casadi_sq(a78);
  a73=(a73/a78);
  a81=(a81+a73);
  a73=2.9403675624999996e+00;
  a15=casadi_sq(a62);
  a15=casadi_sq(a15);
  a15=casadi_sq(a15);
  a55=(a73/a15);
  a55=(a55*a35);
  a01=casadi_sq(a23);
  a01=casadi_sq(a01);
  a01=casadi_sq(a01);
  a01=(a23*a01);
  a55=(a55/a01);
  a55=(a55/a80);
  a64=casadi_sq(a13);
  a64=(a13*a64);
  a55=(a55*a64);
  a00=casadi_sq(a16);
  a00=(a16*a00);
  a55=(a55/a00);
  a81=(a81+a55);
  a55=3.6099999999999999e+00;
  a82=casadi_sq(a62);
  a82=casadi_sq(a82);
  a72=(a55/a82);
  a72=(a72*a35);
  a53=casadi_sq(a23);
  a53=casadi_sq(a53);
  a53=(a23*a53);
  a72=(a72/a53);
  a72=(a72/a80);
  a72=(a72/a16);
  a72=(a72*a13);
  a81=(a81+a72);
  a72=1.9506999164621190e+00;
  a27=casadi_sq(a62);
  a27=casadi_sq(a27);
  a27=casadi_sq(a27);
  a27=casadi_sq(a27);
  a18=(a72/a27);
  a18=(a18*a35);
  a87=casadi_sq(a23);
  a87=casadi_sq(a87);
  a87=casadi_sq(a87);
  a87=casadi_sq(a87);
  a87=(a23*a87);
  a18=(a18/a87);
  a18=(a18/a80);
  a52=casadi_sq(a13);
  a52=(a13*a52);
  a52=casadi_sq(a52);
  a52=(a13*a52);
  a18=(a18*a52);
  a61=casadi_sq(a16);
  a61=(a16*a61);
  a61=casadi_sq(a61);
  a61=(a16*a61);
  a18=(a18/a61);
  a81=(a81+a18);
  a31=(a31*a81);
  a18=arg[3]? arg[3][13] : 0;
  a18=(2.*a18);
  a88=sin(a18);
  a31=(a31*a88);
  a09=(a09*a03);
  a09=(a09*a11);
  a09=(a09*a77);
  a09=(a09/a24);
  a89=(a43*a32);
  a89=(a89/a62);
  a89=(a89/a07);
  a67=(a43*a32);
  a67=(a67/a62);
  a67=(a67/a07);
  a67=(a67*a19);
  a83=-9.4999999999999996e-01;
  a40=(a83*a08);
  a40=(a40/a62);
  a40=(a40/a07);
  a40=(a40*a41);
  a67=(a67+a40);
  a89=(a89*a67);
  a83=(a83*a08);
  a83=(a83/a62);
  a83=(a83/a07);
  a40=(a43*a08);
  a40=(a40/a62);
  a40=(a40/a07);
  a40=(a40*a19);
  a76=(a43*a32);
  a76=(a76/a62);
  a76=(a76/a07);
  a76=(a76*a41);
  a40=(a40+a76);
  a83=(a83*a40);
  a89=(a89+a83);
  a83=(a89*a22);
  a76=(a43*a08);
  a76=(a76/a62);
  a76=(a76/a07);
  a76=(a76*a67);
  a43=(a43*a32);
  a43=(a43/a62);
  a43=(a43/a07);
  a43=(a43*a40);
  a76=(a76+a43);
  a43=(a76*a48);
  a83=(a83-a43);
  a09=(a09*a83);
  a43=12.;
  a43=(a43/a75);
  a43=(a43*a35);
  a43=(a43/a53);
  a43=(a43/a80);
  a40=(a46/a51);
  a40=(a40*a35);
  a40=(a40/a01);
  a40=(a40/a80);
  a40=(a40*a56);
  a40=(a40/a49);
  a43=(a43+a40);
  a40=(a85/a04);
  a40=(a40*a35);
  a40=(a40/a57);
  a40=(a40/a80);
  a40=(a40*a47);
  a40=(a40/a86);
  a43=(a43+a40);
  a40=(a58/a65);
  a40=(a40*a35);
  a40=(a40/a38);
  a40=(a40/a80);
  a40=(a40*a63);
  a40=(a40/a78);
  a43=(a43+a40);
  a40=(a73/a15);
  a40=(a40*a35);
  a40=(a40/a71);
  a40=(a40/a80);
  a40=(a40*a64);
  a40=(a40/a00);
  a43=(a43+a40);
  a40=(a55/a82);
  a40=(a40*a35);
  a40=(a40/a68);
  a40=(a40/a80);
  a40=(a40/a16);
  a40=(a40*a13);
  a43=(a43+a40);
  a09=(a09*a43);
  a18=cos(a18);
  a09=(a09*a18);
  a31=(a31+a09);
  a09=3.9269908169872414e-01;
  a40=(a09*a03);
  a40=(a40*a11);
  a40=(a40*a77);
  a40=(a40/a24);
  a76=(a76*a22);
  a89=(a89*a48);
  a76=(a76+a89);
  a40=(a40*a76);
  a40=(a40*a43);
  a40=(a40*a88);
  a31=(a31+a40);
  a40=(a09*a03);
  a40=(a40*a11);
  a40=(a40*a77);
  a40=(a40/a24);
  a19=(a19*a22);
  a41=(a41*a48);
  a19=(a19-a41);
  a40=(a40*a19);
  a40=(a40*a81);
  a40=(a40*a18);
  a31=(a31+a40);
  a40=7.4612825522757587e-01;
  a41=(a40*a08);
  a41=(a41*a03);
  a41=(a41*a11);
  a41=(a41/a62);
  a41=(a41*a77);
  a41=(a41/a24);
  a41=(a41/a07);
  a79=(a79/a75);
  a79=(a79*a35);
  a79=(a79/a23);
  a79=(a79/a80);
  a25=(a25/a69);
  a25=(a25*a35);
  a25=(a25/a38);
  a25=(a25/a80);
  a25=(a25*a06);
  a25=(a25/a45);
  a79=(a79+a25);
  a25=1.5888572738328737e+00;
  a45=casadi_sq(a62);
  a45=casadi_sq(a45);
  a45=(a62*a45);
  a45=casadi_sq(a45);
  a45=casadi_sq(a45);
  a25=(a25/a45);
  a25=(a25*a35);
  a45=casadi_sq(a23);
  a45=casadi_sq(a45);
  a45=casadi_sq(a45);
  a45=(a23*a45);
  a45=casadi_sq(a45);
  a23=(a23*a45);
  a25=(a25/a23);
  a25=(a25/a80);
  a23=casadi_sq(a13);
  a23=casadi_sq(a23);
  a23=casadi_sq(a23);
  a23=(a13*a23);
  a25=(a25*a23);
  a23=casadi_sq(a16);
  a23=casadi_sq(a23);
  a23=casadi_sq(a23);
  a23=(a16*a23);
  a25=(a25/a23);
  a79=(a79+a25);
  a46=(a46/a51);
  a46=(a46*a35);
  a46=(a46/a53);
  a46=(a46/a80);
  a46=(a46*a56);
  a46=(a46/a49);
  a79=(a79+a46);
  a85=(a85/a04);
  a85=(a85*a35);
  a85=(a85/a71);
  a85=(a85/a80);
  a85=(a85*a47);
  a85=(a85/a86);
  a79=(a79+a85);
  a58=(a58/a65);
  a58=(a58*a35);
  a58=(a58/a01);
  a58=(a58/a80);
  a58=(a58*a63);
  a58=(a58/a78);
  a79=(a79+a58);
  a73=(a73/a15);
  a73=(a73*a35);
  a73=(a73/a68);
  a73=(a73/a80);
  a73=(a73*a64);
  a73=(a73/a00);
  a79=(a79+a73);
  a73=1.7605066746070623e+00;
  a00=casadi_sq(a62);
  a00=casadi_sq(a00);
  a00=casadi_sq(a00);
  a00=(a62*a00);
  a00=casadi_sq(a00);
  a73=(a73/a00);
  a73=(a73*a35);
  a73=(a73/a87);
  a73=(a73/a80);
  a87=casadi_sq(a13);
  a87=casadi_sq(a87);
  a87=casadi_sq(a87);
  a73=(a73*a87);
  a87=casadi_sq(a16);
  a87=casadi_sq(a87);
  a87=casadi_sq(a87);
  a73=(a73/a87);
  a79=(a79+a73);
  a55=(a55/a82);
  a55=(a55*a35);
  a55=(a55/a17);
  a55=(a55/a80);
  a55=(a55/a16);
  a55=(a55*a13);
  a79=(a79+a55);
  a72=(a72/a27);
  a72=(a72*a35);
  a72=(a72/a57);
  a72=(a72/a80);
  a72=(a72*a52);
  a72=(a72/a61);
  a79=(a79+a72);
  a41=(a41*a79);
  a31=(a31+a41);
  a14=(a14*a31);
  if (res[0]!=0) res[0][98]=a14;
  a74=(a74*a33);
  a33=(a09*a03);
  a33=(a33*a11);
  a33=(a33*a77);
  a33=(a33/a24);
  a33=(a33*a50);
  a33=(a33*a81);
  a33=(a33*a18);
  a50=(a09*a03);
  a50=(a50*a11);
  a50=(a50*a77);
  a50=(a50/a24);
  a50=(a50*a76);
  a50=(a50*a43);
  a50=(a50*a18);
  a33=(a33+a50);
  a50=(a09*a03);
  a50=(a50*a11);
  a50=(a50*a77);
  a50=(a50/a24);
  a50=(a50*a19);
  a50=(a50*a81);
  a50=(a50*a88);
  a33=(a33+a50);
  a09=(a09*a03);
  a09=(a09*a11);
  a09=(a09*a77);
  a09=(a09/a24);
  a09=(a09*a83);
  a09=(a09*a43);
  a09=(a09*a88);
  a33=(a33+a09);
  a40=(a40*a32);
  a40=(a40*a03);
  a40=(a40*a11);
  a40=(a40/a62);
  a40=(a40*a77);
  a40=(a40/a24);
  a40=(a40/a07);
  a40=(a40*a79);
  a33=(a33+a40);
  a74=(a74*a33);
  if (res[0]!=0) res[0][99]=a74;
  a74=7.8539816339744817e-01;
  a74=(a74*a03);
  a74=(a74*a11);
  a74=(a74*a77);
  a74=(a74/a24);
  a33=sqrt(a13);
  a74=(a74*a33);
  a33=casadi_fabs(a62);
  a74=(a74/a33);
  a74=(a74*a79);
  if (res[0]!=0) res[0][100]=a74;
  a74=3.5441092123309847e-01;
  a79=(a74*a03);
  a79=(a79*a11);
  a79=(a79/a82);
  a79=(a79*a77);
  a79=(a79/a24);
  a40=1.5000000000000000e+00;
  a40=pow(a13,a40);
  a79=(a79*a40);
  a79=(a79/a16);
  a79=(a79*a81);
  a79=(a79*a33);
  a79=(a79*a18);
  if (res[0]!=0) res[0][101]=a79;
  a74=(a74*a03);
  a74=(a74*a11);
  a74=(a74/a82);
  a74=(a74*a77);
  a74=(a74/a24);
  a74=(a74*a40);
  a74=(a74/a16);
  a74=(a74*a81);
  a74=(a74*a33);
  a74=(a74*a88);
  if (res[0]!=0) res[0][102]=a74;
  a74=3.1985585641287129e-01;
  a81=(a74*a03);
  a81=(a81*a11);
  a81=(a81/a51);
  a81=(a81*a77);
  a81=(a81/a24);
  a16=2.5000000000000000e+00;
  a13=pow(a13,a16);
  a81=(a81*a13);
  a81=(a81/a49);
  a81=(a81*a43);
  a81=(a81*a33);
  a81=(a81*a18);
  if (res[0]!=0) res[0][103]=a81;
  a74=(a74*a03);
  a74=(a74*a11);
  a74=(a74/a51);
  a74=(a74*a77);
  a74=(a74/a24);
  a74=(a74*a13);
  a74=(a74/a49);
  a74=(a74*a43);
  a74=(a74*a33);
  a74=(a74*a88);
  if (res[0]!=0) res[0][104]=a74;
  a74=arg[3]? arg[3][15] : 0;
  a88=(a08*a74);
  a33=casadi_sq(a62);
  a43=casadi_sq(a08);
  a49=casadi_sq(a32);
  a43=(a43+a49);
  a33=casadi_fmax(a33,a43);
  a43=sqrt(a33);
  a88=(a88/a43);
  a33=sqrt(a33);
  a33=(a33-a62);
  a05=casadi_fmax(a05,a33);
  a88=(a88*a05);
  a33=(a32*a74);
  a62=arg[3]? arg[3][16] : 0;
  a33=(a33*a62);
  a33=(a33/a43);
  a33=(a33*a05);
  a20=casadi_sign(a20);
  a33=(a33*a20);
  a88=(a88+a33);
  a88=(-a88);
  if (res[0]!=0) res[0][105]=a88;
  a08=(a08*a74);
  a08=(a08*a62);
  a08=(a08/a43);
  a08=(a08*a05);
  a08=(a08*a20);
  a32=(a32*a74);
  a32=(a32/a43);
  a32=(a32*a05);
  a08=(a08-a32);
  if (res[0]!=0) res[0][106]=a08;
  a74=(a74*a05);
  if (res[0]!=0) res[0][107]=a74;
  if (res[0]!=0) res[0][108]=a12;
  if (res[0]!=0) res[0][109]=a37;
  if (res[0]!=0) res[0][110]=a10;
  if (res[0]!=0) res[0][111]=a34;
  if (res[0]!=0) res[0][112]=a02;
  if (res[0]!=0) res[0][113]=a60;
  return 0;
}

CASADI_SYMBOL_EXPORT int outputs(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f10(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int outputs_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void outputs_release(int mem) {
}

CASADI_SYMBOL_EXPORT void outputs_incref(void) {
}

CASADI_SYMBOL_EXPORT void outputs_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int outputs_n_in(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_int outputs_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real outputs_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* outputs_name_in(casadi_int i) {
  switch (i) {
    case 0: return "q";
    case 1: return "q_dot";
    case 2: return "time";
    case 3: return "parameters";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* outputs_name_out(casadi_int i) {
  switch (i) {
    case 0: return "y";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* outputs_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s2;
    case 1: return casadi_s2;
    case 2: return casadi_s0;
    case 3: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* outputs_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int outputs_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int outputs_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* step_zhai:(carry[31],dt,parameters[65])->(carry_next[31]) */
static int casadi_f11(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real **res1=res+1, *rr, *w1=w+180, *w2=w+190, w3, *w4=w+200, w5, w6, *w8=w+210, *w9=w+220;
  const casadi_real **arg1=arg+3, *cr, *cs, *wr0, *wr1, *wr2, *wr7;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = @0[:10] */
  wr1 = wr0+0;
  /* #2: @2 = @0[10:20] */
  wr2 = wr0+10;
  /* #3: @3 = input[1][0] */
  w3 = arg[1] ? arg[1][0] : 0;
  /* #4: @4 = (@2*@3) */
  for (i=0, rr=w4, cr=wr2; i<10; ++i) (*rr++)  = ((*cr++)*w3);
  /* #5: @4 = (@1+@4) */
  for (i=0, rr=w4, cr=wr1, cs=w4; i<10; ++i) (*rr++)  = ((*cr++)+(*cs++));
  /* #6: @5 = @0[30] */
  w5 = wr0[30];
  /* #7: @6 = (@5*@3) */
  w6  = (w5*w3);
  /* #8: @7 = input[2][0] */
  wr7 = arg[2] ? arg[2] : casadi_zeros;
  /* #9: @8 = acceleration(@1, @2, @6, @7) */
  arg1[0]=wr1;
  arg1[1]=wr2;
  arg1[2]=(&w6);
  arg1[3]=wr7;
  res1[0]=w8;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #10: @6 = sq(@3) */
  w6 = casadi_sq( w3 );
  /* #11: @1 = (@8*@6) */
  for (i=0, rr=w1, cr=w8; i<10; ++i) (*rr++)  = ((*cr++)*w6);
  /* #12: @4 = (@4+@1) */
  for (i=0, rr=w4, cs=w1; i<10; ++i) (*rr++) += (*cs++);
  /* #13: @6 = 0.5 */
  w6 = 5.0000000000000000e-01;
  /* #14: @1 = @0[20:30] */
  wr1 = wr0+20;
  /* #15: @9 = (@6*@1) */
  for (i=0, rr=w9, cs=wr1; i<10; ++i) (*rr++)  = (w6*(*cs++));
  /* #16: @6 = sq(@3) */
  w6 = casadi_sq( w3 );
  /* #17: @9 = (@9*@6) */
  for (i=0, rr=w9; i<10; ++i) (*rr++) *= w6;
  /* #18: @4 = (@4-@9) */
  for (i=0, rr=w4, cs=w9; i<10; ++i) (*rr++) -= (*cs++);
  /* #19: output[0][0] = @4 */
  casadi_copy(w4, 10, res[0]);
  /* #20: @6 = 1.5 */
  w6 = 1.5000000000000000e+00;
  /* #21: @4 = (@6*@8) */
  for (i=0, rr=w4, cs=w8; i<10; ++i) (*rr++)  = (w6*(*cs++));
  /* #22: @4 = (@4*@3) */
  for (i=0, rr=w4; i<10; ++i) (*rr++) *= w3;
  /* #23: @2 = (@2+@4) */
  for (i=0, rr=w2, cr=wr2, cs=w4; i<10; ++i) (*rr++)  = ((*cr++)+(*cs++));
  /* #24: @6 = 0.5 */
  w6 = 5.0000000000000000e-01;
  /* #25: @1 = (@6*@1) */
  for (i=0, rr=w1, cs=wr1; i<10; ++i) (*rr++)  = (w6*(*cs++));
  /* #26: @1 = (@1*@3) */
  for (i=0, rr=w1; i<10; ++i) (*rr++) *= w3;
  /* #27: @2 = (@2-@1) */
  for (i=0, rr=w2, cs=w1; i<10; ++i) (*rr++) -= (*cs++);
  /* #28: output[0][1] = @2 */
  if (res[0]) casadi_copy(w2, 10, res[0]+10);
  /* #29: output[0][2] = @8 */
  if (res[0]) casadi_copy(w8, 10, res[0]+20);
  /* #30: @3 = 1 */
  w3 = 1.;
  /* #31: @3 = (@3+@5) */
  w3 += w5;
  /* #32: output[0][3] = @3 */
  if (res[0]) res[0][30] = w3;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_zhai(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f11(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int step_zhai_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void step_zhai_release(int mem) {
}

CASADI_SYMBOL_EXPORT void step_zhai_incref(void) {
}

CASADI_SYMBOL_EXPORT void step_zhai_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int step_zhai_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int step_zhai_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real step_zhai_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_zhai_name_in(casadi_int i) {
  switch (i) {
    case 0: return "carry";
    case 1: return "dt";
    case 2: return "parameters";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_zhai_name_out(casadi_int i) {
  switch (i) {
    case 0: return "carry_next";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_zhai_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s5;
    case 1: return casadi_s0;
    case 2: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_zhai_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s5;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int step_zhai_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 230;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_zhai_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 230*sizeof(casadi_real);
  return 0;
}

/* step_rk4:(carry[31],dt,parameters[65])->(carry_next[31]) */
static int casadi_f12(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real **res1=res+1, *rr, *w01=w+180, w02, w03, *w04=w+190, w05, w06, w07, *w09=w+200, *w10=w+210, *w11=w+220;
  casadi_real w12, *w13=w+230, *w14=w+240, *w15=w+250;
  const casadi_real **arg1=arg+3, *cr, *cs, *wr00, *wr01, *wr04, *wr08;
  /* #0: @0 = input[0][0] */
  wr00 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = @0[:10] */
  wr01 = wr00+0;
  /* #2: @2 = input[1][0] */
  w02 = arg[1] ? arg[1][0] : 0;
  /* #3: @3 = 6 */
  w03 = 6.;
  /* #4: @3 = (@2/@3) */
  w03  = (w02/w03);
  /* #5: @4 = @0[10:20] */
  wr04 = wr00+10;
  /* #6: @5 = 2 */
  w05 = 2.;
  /* #7: @5 = (@2/@5) */
  w05  = (w02/w05);
  /* #8: @6 = @0[30] */
  w06 = wr00[30];
  /* #9: @7 = (@6*@2) */
  w07  = (w06*w02);
  /* #10: @8 = input[2][0] */
  wr08 = arg[2] ? arg[2] : casadi_zeros;
  /* #11: @9 = acceleration(@1, @4, @7, @8) */
  arg1[0]=wr01;
  arg1[1]=wr04;
  arg1[2]=(&w07);
  arg1[3]=wr08;
  res1[0]=w09;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #12: @10 = (@5*@9) */
  for (i=0, rr=w10, cs=w09; i<10; ++i) (*rr++)  = (w05*(*cs++));
  /* #13: @10 = (@4+@10) */
  for (i=0, rr=w10, cr=wr04, cs=w10; i<10; ++i) (*rr++)  = ((*cr++)+(*cs++));
  /* #14: @11 = (2.*@10) */
  for (i=0, rr=w11, cs=w10; i<10; ++i) *rr++ = (2.* *cs++ );
  /* #15: @11 = (@4+@11) */
  for (i=0, rr=w11, cr=wr04, cs=w11; i<10; ++i) (*rr++)  = ((*cr++)+(*cs++));
  /* #16: @5 = 2 */
  w05 = 2.;
  /* #17: @5 = (@2/@5) */
  w05  = (w02/w05);
  /* #18: @12 = 2 */
  w12 = 2.;
  /* #19: @12 = (@2/@12) */
  w12  = (w02/w12);
  /* #20: @13 = (@12*@4) */
  for (i=0, rr=w13, cs=wr04; i<10; ++i) (*rr++)  = (w12*(*cs++));
  /* #21: @13 = (@1+@13) */
  for (i=0, rr=w13, cr=wr01, cs=w13; i<10; ++i) (*rr++)  = ((*cr++)+(*cs++));
  /* #22: @12 = 2 */
  w12 = 2.;
  /* #23: @12 = (@2/@12) */
  w12  = (w02/w12);
  /* #24: @12 = (@7+@12) */
  w12  = (w07+w12);
  /* #25: @14 = acceleration(@13, @10, @12, @8) */
  arg1[0]=w13;
  arg1[1]=w10;
  arg1[2]=(&w12);
  arg1[3]=wr08;
  res1[0]=w14;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #26: @13 = (@5*@14) */
  for (i=0, rr=w13, cs=w14; i<10; ++i) (*rr++)  = (w05*(*cs++));
  /* #27: @13 = (@4+@13) */
  for (i=0, rr=w13, cr=wr04, cs=w13; i<10; ++i) (*rr++)  = ((*cr++)+(*cs++));
  /* #28: @15 = (2.*@13) */
  for (i=0, rr=w15, cs=w13; i<10; ++i) *rr++ = (2.* *cs++ );
  /* #29: @11 = (@11+@15) */
  for (i=0, rr=w11, cs=w15; i<10; ++i) (*rr++) += (*cs++);
  /* #30: @5 = 2 */
  w05 = 2.;
  /* #31: @5 = (@2/@5) */
  w05  = (w02/w05);
  /* #32: @10 = (@5*@10) */
  for (i=0, rr=w10, cs=w10; i<10; ++i) (*rr++)  = (w05*(*cs++));
  /* #33: @10 = (@1+@10) */
  for (i=0, rr=w10, cr=wr01, cs=w10; i<10; ++i) (*rr++)  = ((*cr++)+(*cs++));
  /* #34: @5 = 2 */
  w05 = 2.;
  /* #35: @5 = (@2/@5) */
  w05  = (w02/w05);
  /* #36: @5 = (@7+@5) */
  w05  = (w07+w05);
  /* #37: @15 = acceleration(@10, @13, @5, @8) */
  arg1[0]=w10;
  arg1[1]=w13;
  arg1[2]=(&w05);
  arg1[3]=wr08;
  res1[0]=w15;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #38: @10 = (@2*@15) */
  for (i=0, rr=w10, cs=w15; i<10; ++i) (*rr++)  = (w02*(*cs++));
  /* #39: @10 = (@4+@10) */
  for (i=0, rr=w10, cr=wr04, cs=w10; i<10; ++i) (*rr++)  = ((*cr++)+(*cs++));
  /* #40: @11 = (@11+@10) */
  for (i=0, rr=w11, cs=w10; i<10; ++i) (*rr++) += (*cs++);
  /* #41: @11 = (@3*@11) */
  for (i=0, rr=w11, cs=w11; i<10; ++i) (*rr++)  = (w03*(*cs++));
  /* #42: @11 = (@1+@11) */
  for (i=0, rr=w11, cr=wr01, cs=w11; i<10; ++i) (*rr++)  = ((*cr++)+(*cs++));
  /* #43: output[0][0] = @11 */
  casadi_copy(w11, 10, res[0]);
  /* #44: @3 = 6 */
  w03 = 6.;
  /* #45: @3 = (@2/@3) */
  w03  = (w02/w03);
  /* #46: @14 = (2.*@14) */
  for (i=0, rr=w14, cs=w14; i<10; ++i) *rr++ = (2.* *cs++ );
  /* #47: @14 = (@9+@14) */
  for (i=0, rr=w14, cr=w09, cs=w14; i<10; ++i) (*rr++)  = ((*cr++)+(*cs++));
  /* #48: @15 = (2.*@15) */
  for (i=0, rr=w15, cs=w15; i<10; ++i) *rr++ = (2.* *cs++ );
  /* #49: @14 = (@14+@15) */
  for (i=0, rr=w14, cs=w15; i<10; ++i) (*rr++) += (*cs++);
  /* #50: @13 = (@2*@13) */
  for (i=0, rr=w13, cs=w13; i<10; ++i) (*rr++)  = (w02*(*cs++));
  /* #51: @1 = (@1+@13) */
  for (i=0, rr=w01, cr=wr01, cs=w13; i<10; ++i) (*rr++)  = ((*cr++)+(*cs++));
  /* #52: @7 = (@7+@2) */
  w07 += w02;
  /* #53: @13 = acceleration(@1, @10, @7, @8) */
  arg1[0]=w01;
  arg1[1]=w10;
  arg1[2]=(&w07);
  arg1[3]=wr08;
  res1[0]=w13;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #54: @14 = (@14+@13) */
  for (i=0, rr=w14, cs=w13; i<10; ++i) (*rr++) += (*cs++);
  /* #55: @14 = (@3*@14) */
  for (i=0, rr=w14, cs=w14; i<10; ++i) (*rr++)  = (w03*(*cs++));
  /* #56: @4 = (@4+@14) */
  for (i=0, rr=w04, cr=wr04, cs=w14; i<10; ++i) (*rr++)  = ((*cr++)+(*cs++));
  /* #57: output[0][1] = @4 */
  if (res[0]) casadi_copy(w04, 10, res[0]+10);
  /* #58: output[0][2] = @9 */
  if (res[0]) casadi_copy(w09, 10, res[0]+20);
  /* #59: @3 = 1 */
  w03 = 1.;
  /* #60: @3 = (@3+@6) */
  w03 += w06;
  /* #61: output[0][3] = @3 */
  if (res[0]) res[0][30] = w03;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_rk4(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f12(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int step_rk4_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void step_rk4_release(int mem) {
}

CASADI_SYMBOL_EXPORT void step_rk4_incref(void) {
}

CASADI_SYMBOL_EXPORT void step_rk4_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int step_rk4_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int step_rk4_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real step_rk4_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_rk4_name_in(casadi_int i) {
  switch (i) {
    case 0: return "carry";
    case 1: return "dt";
    case 2: return "parameters";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_rk4_name_out(casadi_int i) {
  switch (i) {
    case 0: return "carry_next";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_rk4_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s5;
    case 1: return casadi_s0;
    case 2: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_rk4_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s5;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int step_rk4_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 260;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_rk4_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 260*sizeof(casadi_real);
  return 0;
}

/* sample_zhai_1:(carry[31],dt,parameters[65])->(carry_next[31],row[135]) */
static int casadi_f14(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *rr, w1, *w3=w+329, w4, *w5=w+360, *w6=w+370, *w7=w+380;
  const casadi_real **arg1=arg+3, *cs, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = step_zhai(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #4: output[0][0] = @3 */
  casadi_copy(w3, 31, res[0]);
  /* #5: @4 = @3[30] */
  for (rr=(&w4), cs=w3+30; cs!=w3+31; cs+=1) *rr++ = *cs;
  /* #6: @4 = (@4*@1) */
  w4 *= w1;
  /* #7: output[1][0] = @4 */
  if (res[1]) res[1][0] = w4;
  /* #8: @5 = @3[:10] */
  for (rr=w5, cs=w3+0; cs!=w3+10; cs+=1) *rr++ = *cs;
  /* #9: output[1][1] = @5 */
  if (res[1]) casadi_copy(w5, 10, res[1]+1);
  /* #10: @6 = @3[10:20] */
  for (rr=w6, cs=w3+10; cs!=w3+20; cs+=1) *rr++ = *cs;
  /* #11: output[1][2] = @6 */
  if (res[1]) casadi_copy(w6, 10, res[1]+11);
  /* #12: @7 = outputs(@5, @6, @4, @2) */
  arg1[0]=w5;
  arg1[1]=w6;
  arg1[2]=(&w4);
  arg1[3]=wr2;
  res1[0]=w7;
  if (casadi_f10(arg1, res1, iw, w, 0)) return 1;
  /* #13: output[1][3] = @7 */
  if (res[1]) casadi_copy(w7, 114, res[1]+21);
  return 0;
}

/* chunk_zhai_1:(carry[31],dt,parameters[65])->(carry_end[31],samples[135x50]) */
static int casadi_f13(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *rr, *w00=w+592, w01, *w03=w+623, *w04=w+654, *w05=w+789, *w06=w+820, *w07=w+955, *w08=w+1090, *w09=w+1225, *w10=w+1360;
  casadi_real *w11=w+1495, *w12=w+1630, *w13=w+1765, *w14=w+1900, *w15=w+2035, *w16=w+2170, *w17=w+2305, *w18=w+2440, *w19=w+2575, *w20=w+2710, *w21=w+2845, *w22=w+2980;
  casadi_real *w23=w+3115, *w24=w+3250, *w25=w+3385, *w26=w+3520, *w27=w+3655, *w28=w+3790, *w29=w+3925, *w30=w+4060, *w31=w+4195, *w32=w+4330, *w33=w+4465, *w34=w+4600;
  casadi_real *w35=w+4735, *w36=w+4870, *w37=w+5005, *w38=w+5140, *w39=w+5275, *w40=w+5410, *w41=w+5545, *w42=w+5680, *w43=w+5815, *w44=w+5950, *w45=w+6085, *w46=w+6220;
  casadi_real *w47=w+6355, *w48=w+6490, *w49=w+6625, *w50=w+6760, *w51=w+6895, *w52=w+7030, *w53=w+7165, w54, *w55=w+7300, *w56=w+7310, *w57=w+7320;
  const casadi_real **arg1=arg+3, *cs, *wr00, *wr02;
  /* #0: @0 = input[0][0] */
  wr00 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w01 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr02 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = step_zhai(@0, @1, @2) */
  arg1[0]=wr00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #4: {@0, @4} = sample_zhai_1(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w04;
  if (casadi_f14(arg1, res1, iw, w, 0)) return 1;
  /* #5: {@5, @6} = sample_zhai_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w06;
  if (casadi_f14(arg1, res1, iw, w, 0)) return 1;
  /* #6: {@0, @7} = sample_zhai_1(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w07;
  if (casadi_f14(arg1, res1, iw, w, 0)) return 1;
  /* #7: {@5, @8} = sample_zhai_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w08;
  if (casadi_f14(arg1, res1, iw, w, 0)) return 1;
  /* #8: {@0, @9} = sample_zhai_1(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w09;
  if (casadi_f14(arg1, res1, iw, w, 0)) return 1;
  /* #9: {@5, @10} = sample_zhai_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w10;
  if (casadi_f14(arg1, res1, iw, w, 0)) return 1;
  /* #10: {@0, @11} = sample_zhai_1(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w11;
  if (casadi_f14(arg1, res1, iw, w, 0)) return 1;
  /* #11: {@5, @12} = sample_zhai_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w12;
  if (casadi_f14(arg1, res1, iw, w, 0)) return 1;
  /* #12: {@0, @13} = sample_zhai_1(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w13;
  if (casadi_f14(arg1, res1, iw, w, 0)) return 1;
  /* #13: {@5, @14} = sample_zhai_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w14;
  if (casadi_f14(arg1, res1, iw, w, 0)) return 1;
  /* #14: {@0, @15} = sample_zhai_1(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w15;
  if (casadi_f14(arg1, res1, iw, w, 0)) return 1;
  /* #15: {@5, @16} = sample_zhai_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w16;
  if (casadi_f14(arg1, res1, iw, w, 0)) return 1;
  /* #16: {@0, @17} = sample_zhai_1(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w17;
  if (casadi_f14(arg1, res1, iw, w, 0)) return 1;
  /* #17: {@5, @18} = sample_zhai_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w18;
  if (casadi_f14(arg1, res1, iw, w, 0)) return 1;
  /* #18: {@0, @19} = sample_zhai_1(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w19;
  if (casadi_f14(arg1, res1, iw, w, 0)) return 1;
  /* #19: {@5, @20} = sample_zhai_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w20;
  if (casadi_f14(arg1, res1, iw, w, 0)) return 1;
  /* #20: {@0, @21} = sample_zhai_1(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w21;
  if (casadi_f14(arg1, res1, iw, w, 0)) return 1;
  /* #21: {@5, @22} = sample_zhai_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w22;
  if (casadi_f14(arg1, res1, iw, w, 0)) return 1;
  /* #22: {@0, @23} = sample_zhai_1(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w23;
  if (casadi_f14(arg1, res1, iw, w, 0)) return 1;
  /* #23: {@5, @24} = sample_zhai_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w24;
  if (casadi_f14(arg1, res1, iw, w, 0)) return 1;
  /* #24: {@0, @25} = sample_zhai_1(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w25;
  if (casadi_f14(arg1, res1, iw, w, 0)) return 1;
  /* #25: {@5, @26} = sample_zhai_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w26;
  if (casadi_f14(arg1, res1, iw, w, 0)) return 1;
  /* #26: {@0, @27} = sample_zhai_1(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w27;
  if (casadi_f14(arg1, res1, iw, w, 0)) return 1;
  /* #27: {@5, @28} = sample_zhai_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w28;
  if (casadi_f14(arg1, res1, iw, w, 0)) return 1;
  /* #28: {@0, @29} = sample_zhai_1(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w29;
  if (casadi_f14(arg1, res1, iw, w, 0)) return 1;
  /* #29: {@5, @30} = sample_zhai_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w30;
  if (casadi_f14(arg1, res1, iw, w, 0)) return 1;
  /* #30: {@0, @31} = sample_zhai_1(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w31;
  if (casadi_f14(arg1, res1, iw, w, 0)) return 1;
  /* #31: {@5, @32} = sample_zhai_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w32;
  if (casadi_f14(arg1, res1, iw, w, 0)) return 1;
  /* #32: {@0, @33} = sample_zhai_1(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w33;
  if (casadi_f14(arg1, res1, iw, w, 0)) return 1;
  /* #33: {@5, @34} = sample_zhai_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w34;
  if (casadi_f14(arg1, res1, iw, w, 0)) return 1;
  /* #34: {@0, @35} = sample_zhai_1(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w35;
  if (casadi_f14(arg1, res1, iw, w, 0)) return 1;
  /* #35: {@5, @36} = sample_zhai_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w36;
  if (casadi_f14(arg1, res1, iw, w, 0)) return 1;
  /* #36: {@0, @37} = sample_zhai_1(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w37;
  if (casadi_f14(arg1, res1, iw, w, 0)) return 1;
  /* #37: {@5, @38} = sample_zhai_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w38;
  if (casadi_f14(arg1, res1, iw, w, 0)) return 1;
  /* #38: {@0, @39} = sample_zhai_1(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w39;
  if (casadi_f14(arg1, res1, iw, w, 0)) return 1;
  /* #39: {@5, @40} = sample_zhai_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w40;
  if (casadi_f14(arg1, res1, iw, w, 0)) return 1;
  /* #40: {@0, @41} = sample_zhai_1(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w41;
  if (casadi_f14(arg1, res1, iw, w, 0)) return 1;
  /* #41: {@5, @42} = sample_zhai_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w42;
  if (casadi_f14(arg1, res1, iw, w, 0)) return 1;
  /* #42: {@0, @43} = sample_zhai_1(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w43;
  if (casadi_f14(arg1, res1, iw, w, 0)) return 1;
  /* #43: {@5, @44} = sample_zhai_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w44;
  if (casadi_f14(arg1, res1, iw, w, 0)) return 1;
  /* #44: {@0, @45} = sample_zhai_1(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w45;
  if (casadi_f14(arg1, res1, iw, w, 0)) return 1;
  /* #45: {@5, @46} = sample_zhai_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w46;
  if (casadi_f14(arg1, res1, iw, w, 0)) return 1;
  /* #46: {@0, @47} = sample_zhai_1(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w47;
  if (casadi_f14(arg1, res1, iw, w, 0)) return 1;
  /* #47: {@5, @48} = sample_zhai_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w48;
  if (casadi_f14(arg1, res1, iw, w, 0)) return 1;
  /* #48: {@0, @49} = sample_zhai_1(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w49;
  if (casadi_f14(arg1, res1, iw, w, 0)) return 1;
  /* #49: {@5, @50} = sample_zhai_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w50;
  if (casadi_f14(arg1, res1, iw, w, 0)) return 1;
  /* #50: {@0, @51} = sample_zhai_1(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w51;
  if (casadi_f14(arg1, res1, iw, w, 0)) return 1;
  /* #51: {@5, @52} = sample_zhai_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w52;
  if (casadi_f14(arg1, res1, iw, w, 0)) return 1;
  /* #52: {@0, @53} = sample_zhai_1(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w53;
  if (casadi_f14(arg1, res1, iw, w, 0)) return 1;
  /* #53: output[0][0] = @0 */
  casadi_copy(w00, 31, res[0]);
  /* #54: @54 = @3[30] */
  for (rr=(&w54), cs=w03+30; cs!=w03+31; cs+=1) *rr++ = *cs;
  /* #55: @54 = (@54*@1) */
  w54 *= w01;
  /* #56: output[1][0] = @54 */
  if (res[1]) res[1][0] = w54;
  /* #57: @55 = @3[:10] */
  for (rr=w55, cs=w03+0; cs!=w03+10; cs+=1) *rr++ = *cs;
  /* #58: output[1][1] = @55 */
  if (res[1]) casadi_copy(w55, 10, res[1]+1);
  /* #59: @56 = @3[10:20] */
  for (rr=w56, cs=w03+10; cs!=w03+20; cs+=1) *rr++ = *cs;
  /* #60: output[1][2] = @56 */
  if (res[1]) casadi_copy(w56, 10, res[1]+11);
  /* #61: @57 = outputs(@55, @56, @54, @2) */
  arg1[0]=w55;
  arg1[1]=w56;
  arg1[2]=(&w54);
  arg1[3]=wr02;
  res1[0]=w57;
  if (casadi_f10(arg1, res1, iw, w, 0)) return 1;
  /* #62: output[1][3] = @57 */
  if (res[1]) casadi_copy(w57, 114, res[1]+21);
  /* #63: output[1][4] = @4 */
  if (res[1]) casadi_copy(w04, 135, res[1]+135);
  /* #64: output[1][5] = @6 */
  if (res[1]) casadi_copy(w06, 135, res[1]+270);
  /* #65: output[1][6] = @7 */
  if (res[1]) casadi_copy(w07, 135, res[1]+405);
  /* #66: output[1][7] = @8 */
  if (res[1]) casadi_copy(w08, 135, res[1]+540);
  /* #67: output[1][8] = @9 */
  if (res[1]) casadi_copy(w09, 135, res[1]+675);
  /* #68: output[1][9] = @10 */
  if (res[1]) casadi_copy(w10, 135, res[1]+810);
  /* #69: output[1][10] = @11 */
  if (res[1]) casadi_copy(w11, 135, res[1]+945);
  /* #70: output[1][11] = @12 */
  if (res[1]) casadi_copy(w12, 135, res[1]+1080);
  /* #71: output[1][12] = @13 */
  if (res[1]) casadi_copy(w13, 135, res[1]+1215);
  /* #72: output[1][13] = @14 */
  if (res[1]) casadi_copy(w14, 135, res[1]+1350);
  /* #73: output[1][14] = @15 */
  if (res[1]) casadi_copy(w15, 135, res[1]+1485);
  /* #74: output[1][15] = @16 */
  if (res[1]) casadi_copy(w16, 135, res[1]+1620);
  /* #75: output[1][16] = @17 */
  if (res[1]) casadi_copy(w17, 135, res[1]+1755);
  /* #76: output[1][17] = @18 */
  if (res[1]) casadi_copy(w18, 135, res[1]+1890);
  /* #77: output[1][18] = @19 */
  if (res[1]) casadi_copy(w19, 135, res[1]+2025);
  /* #78: output[1][19] = @20 */
  if (res[1]) casadi_copy(w20, 135, res[1]+2160);
  /* #79: output[1][20] = @21 */
  if (res[1]) casadi_copy(w21, 135, res[1]+2295);
  /* #80: output[1][21] = @22 */
  if (res[1]) casadi_copy(w22, 135, res[1]+2430);
  /* #81: output[1][22] = @23 */
  if (res[1]) casadi_copy(w23, 135, res[1]+2565);
  /* #82: output[1][23] = @24 */
  if (res[1]) casadi_copy(w24, 135, res[1]+2700);
  /* #83: output[1][24] = @25 */
  if (res[1]) casadi_copy(w25, 135, res[1]+2835);
  /* #84: output[1][25] = @26 */
  if (res[1]) casadi_copy(w26, 135, res[1]+2970);
  /* #85: output[1][26] = @27 */
  if (res[1]) casadi_copy(w27, 135, res[1]+3105);
  /* #86: output[1][27] = @28 */
  if (res[1]) casadi_copy(w28, 135, res[1]+3240);
  /* #87: output[1][28] = @29 */
  if (res[1]) casadi_copy(w29, 135, res[1]+3375);
  /* #88: output[1][29] = @30 */
  if (res[1]) casadi_copy(w30, 135, res[1]+3510);
  /* #89: output[1][30] = @31 */
  if (res[1]) casadi_copy(w31, 135, res[1]+3645);
  /* #90: output[1][31] = @32 */
  if (res[1]) casadi_copy(w32, 135, res[1]+3780);
  /* #91: output[1][32] = @33 */
  if (res[1]) casadi_copy(w33, 135, res[1]+3915);
  /* #92: output[1][33] = @34 */
  if (res[1]) casadi_copy(w34, 135, res[1]+4050);
  /* #93: output[1][34] = @35 */
  if (res[1]) casadi_copy(w35, 135, res[1]+4185);
  /* #94: output[1][35] = @36 */
  if (res[1]) casadi_copy(w36, 135, res[1]+4320);
  /* #95: output[1][36] = @37 */
  if (res[1]) casadi_copy(w37, 135, res[1]+4455);
  /* #96: output[1][37] = @38 */
  if (res[1]) casadi_copy(w38, 135, res[1]+4590);
  /* #97: output[1][38] = @39 */
  if (res[1]) casadi_copy(w39, 135, res[1]+4725);
  /* #98: output[1][39] = @40 */
  if (res[1]) casadi_copy(w40, 135, res[1]+4860);
  /* #99: output[1][40] = @41 */
  if (res[1]) casadi_copy(w41, 135, res[1]+4995);
  /* #100: output[1][41] = @42 */
  if (res[1]) casadi_copy(w42, 135, res[1]+5130);
  /* #101: output[1][42] = @43 */
  if (res[1]) casadi_copy(w43, 135, res[1]+5265);
  /* #102: output[1][43] = @44 */
  if (res[1]) casadi_copy(w44, 135, res[1]+5400);
  /* #103: output[1][44] = @45 */
  if (res[1]) casadi_copy(w45, 135, res[1]+5535);
  /* #104: output[1][45] = @46 */
  if (res[1]) casadi_copy(w46, 135, res[1]+5670);
  /* #105: output[1][46] = @47 */
  if (res[1]) casadi_copy(w47, 135, res[1]+5805);
  /* #106: output[1][47] = @48 */
  if (res[1]) casadi_copy(w48, 135, res[1]+5940);
  /* #107: output[1][48] = @49 */
  if (res[1]) casadi_copy(w49, 135, res[1]+6075);
  /* #108: output[1][49] = @50 */
  if (res[1]) casadi_copy(w50, 135, res[1]+6210);
  /* #109: output[1][50] = @51 */
  if (res[1]) casadi_copy(w51, 135, res[1]+6345);
  /* #110: output[1][51] = @52 */
  if (res[1]) casadi_copy(w52, 135, res[1]+6480);
  /* #111: output[1][52] = @53 */
  if (res[1]) casadi_copy(w53, 135, res[1]+6615);
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_zhai_1(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f13(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int chunk_zhai_1_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void chunk_zhai_1_release(int mem) {
}

CASADI_SYMBOL_EXPORT void chunk_zhai_1_incref(void) {
}

CASADI_SYMBOL_EXPORT void chunk_zhai_1_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int chunk_zhai_1_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int chunk_zhai_1_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real chunk_zhai_1_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* chunk_zhai_1_name_in(casadi_int i) {
  switch (i) {
    case 0: return "carry";
    case 1: return "dt";
    case 2: return "parameters";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* chunk_zhai_1_name_out(casadi_int i) {
  switch (i) {
    case 0: return "carry_end";
    case 1: return "samples";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* chunk_zhai_1_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s5;
    case 1: return casadi_s0;
    case 2: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* chunk_zhai_1_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s5;
    case 1: return casadi_s6;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int chunk_zhai_1_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 13;
  if (sz_res) *sz_res = 6;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 7434;
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_zhai_1_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 13*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 6*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 7434*sizeof(casadi_real);
  return 0;
}

/* steps_zhai_2:(carry[31],dt,parameters[65])->(carry_next[31]) */
static int casadi_f16(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+329, w1, *w3=w+360;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = step_zhai(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #5: output[0][0] = @0 */
  casadi_copy(w0, 31, res[0]);
  return 0;
}

/* sample_zhai_2:(carry[31],dt,parameters[65])->(carry_next[31],row[135]) */
static int casadi_f17(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *rr, w1, *w3=w+457, w4, *w5=w+488, *w6=w+498, *w7=w+508;
  const casadi_real **arg1=arg+3, *cs, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = steps_zhai_2(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f16(arg1, res1, iw, w, 0)) return 1;
  /* #4: output[0][0] = @3 */
  casadi_copy(w3, 31, res[0]);
  /* #5: @4 = @3[30] */
  for (rr=(&w4), cs=w3+30; cs!=w3+31; cs+=1) *rr++ = *cs;
  /* #6: @4 = (@4*@1) */
  w4 *= w1;
  /* #7: output[1][0] = @4 */
  if (res[1]) res[1][0] = w4;
  /* #8: @5 = @3[:10] */
  for (rr=w5, cs=w3+0; cs!=w3+10; cs+=1) *rr++ = *cs;
  /* #9: output[1][1] = @5 */
  if (res[1]) casadi_copy(w5, 10, res[1]+1);
  /* #10: @6 = @3[10:20] */
  for (rr=w6, cs=w3+10; cs!=w3+20; cs+=1) *rr++ = *cs;
  /* #11: output[1][2] = @6 */
  if (res[1]) casadi_copy(w6, 10, res[1]+11);
  /* #12: @7 = outputs(@5, @6, @4, @2) */
  arg1[0]=w5;
  arg1[1]=w6;
  arg1[2]=(&w4);
  arg1[3]=wr2;
  res1[0]=w7;
  if (casadi_f10(arg1, res1, iw, w, 0)) return 1;
  /* #13: output[1][3] = @7 */
  if (res[1]) casadi_copy(w7, 114, res[1]+21);
  return 0;
}

/* chunk_zhai_2:(carry[31],dt,parameters[65])->(carry_end[31],samples[135x50]) */
static int casadi_f15(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *rr, *w00=w+720, w01, *w03=w+751, *w04=w+782, *w05=w+917, *w06=w+948, *w07=w+1083, *w08=w+1218, *w09=w+1353, *w10=w+1488;
  casadi_real *w11=w+1623, *w12=w+1758, *w13=w+1893, *w14=w+2028, *w15=w+2163, *w16=w+2298, *w17=w+2433, *w18=w+2568, *w19=w+2703, *w20=w+2838, *w21=w+2973, *w22=w+3108;
  casadi_real *w23=w+3243, *w24=w+3378, *w25=w+3513, *w26=w+3648, *w27=w+3783, *w28=w+3918, *w29=w+4053, *w30=w+4188, *w31=w+4323, *w32=w+4458, *w33=w+4593, *w34=w+4728;
  casadi_real *w35=w+4863, *w36=w+4998, *w37=w+5133, *w38=w+5268, *w39=w+5403, *w40=w+5538, *w41=w+5673, *w42=w+5808, *w43=w+5943, *w44=w+6078, *w45=w+6213, *w46=w+6348;
  casadi_real *w47=w+6483, *w48=w+6618, *w49=w+6753, *w50=w+6888, *w51=w+7023, *w52=w+7158, *w53=w+7293, w54, *w55=w+7428, *w56=w+7438, *w57=w+7448;
  const casadi_real **arg1=arg+3, *cs, *wr00, *wr02;
  /* #0: @0 = input[0][0] */
  wr00 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w01 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr02 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = steps_zhai_2(@0, @1, @2) */
  arg1[0]=wr00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  if (casadi_f16(arg1, res1, iw, w, 0)) return 1;
  /* #4: {@0, @4} = sample_zhai_2(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w04;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #5: {@5, @6} = sample_zhai_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w06;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #6: {@0, @7} = sample_zhai_2(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w07;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #7: {@5, @8} = sample_zhai_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w08;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #8: {@0, @9} = sample_zhai_2(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w09;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #9: {@5, @10} = sample_zhai_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w10;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #10: {@0, @11} = sample_zhai_2(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w11;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #11: {@5, @12} = sample_zhai_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w12;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #12: {@0, @13} = sample_zhai_2(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w13;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #13: {@5, @14} = sample_zhai_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w14;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #14: {@0, @15} = sample_zhai_2(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w15;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #15: {@5, @16} = sample_zhai_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w16;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #16: {@0, @17} = sample_zhai_2(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w17;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #17: {@5, @18} = sample_zhai_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w18;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #18: {@0, @19} = sample_zhai_2(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w19;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #19: {@5, @20} = sample_zhai_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w20;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #20: {@0, @21} = sample_zhai_2(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w21;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #21: {@5, @22} = sample_zhai_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w22;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #22: {@0, @23} = sample_zhai_2(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w23;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #23: {@5, @24} = sample_zhai_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w24;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #24: {@0, @25} = sample_zhai_2(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w25;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #25: {@5, @26} = sample_zhai_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w26;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #26: {@0, @27} = sample_zhai_2(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w27;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #27: {@5, @28} = sample_zhai_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w28;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #28: {@0, @29} = sample_zhai_2(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w29;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #29: {@5, @30} = sample_zhai_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w30;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #30: {@0, @31} = sample_zhai_2(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w31;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #31: {@5, @32} = sample_zhai_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w32;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #32: {@0, @33} = sample_zhai_2(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w33;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #33: {@5, @34} = sample_zhai_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w34;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #34: {@0, @35} = sample_zhai_2(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w35;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #35: {@5, @36} = sample_zhai_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w36;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #36: {@0, @37} = sample_zhai_2(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w37;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #37: {@5, @38} = sample_zhai_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w38;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #38: {@0, @39} = sample_zhai_2(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w39;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #39: {@5, @40} = sample_zhai_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w40;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #40: {@0, @41} = sample_zhai_2(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w41;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #41: {@5, @42} = sample_zhai_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w42;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #42: {@0, @43} = sample_zhai_2(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w43;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #43: {@5, @44} = sample_zhai_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w44;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #44: {@0, @45} = sample_zhai_2(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w45;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #45: {@5, @46} = sample_zhai_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w46;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #46: {@0, @47} = sample_zhai_2(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w47;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #47: {@5, @48} = sample_zhai_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w48;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #48: {@0, @49} = sample_zhai_2(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w49;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #49: {@5, @50} = sample_zhai_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w50;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #50: {@0, @51} = sample_zhai_2(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w51;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #51: {@5, @52} = sample_zhai_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w52;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #52: {@0, @53} = sample_zhai_2(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w53;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #53: output[0][0] = @0 */
  casadi_copy(w00, 31, res[0]);
  /* #54: @54 = @3[30] */
  for (rr=(&w54), cs=w03+30; cs!=w03+31; cs+=1) *rr++ = *cs;
  /* #55: @54 = (@54*@1) */
  w54 *= w01;
  /* #56: output[1][0] = @54 */
  if (res[1]) res[1][0] = w54;
  /* #57: @55 = @3[:10] */
  for (rr=w55, cs=w03+0; cs!=w03+10; cs+=1) *rr++ = *cs;
  /* #58: output[1][1] = @55 */
  if (res[1]) casadi_copy(w55, 10, res[1]+1);
  /* #59: @56 = @3[10:20] */
  for (rr=w56, cs=w03+10; cs!=w03+20; cs+=1) *rr++ = *cs;
  /* #60: output[1][2] = @56 */
  if (res[1]) casadi_copy(w56, 10, res[1]+11);
  /* #61: @57 = outputs(@55, @56, @54, @2) */
  arg1[0]=w55;
  arg1[1]=w56;
  arg1[2]=(&w54);
  arg1[3]=wr02;
  res1[0]=w57;
  if (casadi_f10(arg1, res1, iw, w, 0)) return 1;
  /* #62: output[1][3] = @57 */
  if (res[1]) casadi_copy(w57, 114, res[1]+21);
  /* #63: output[1][4] = @4 */
  if (res[1]) casadi_copy(w04, 135, res[1]+135);
  /* #64: output[1][5] = @6 */
  if (res[1]) casadi_copy(w06, 135, res[1]+270);
  /* #65: output[1][6] = @7 */
  if (res[1]) casadi_copy(w07, 135, res[1]+405);
  /* #66: output[1][7] = @8 */
  if (res[1]) casadi_copy(w08, 135, res[1]+540);
  /* #67: output[1][8] = @9 */
  if (res[1]) casadi_copy(w09, 135, res[1]+675);
  /* #68: output[1][9] = @10 */
  if (res[1]) casadi_copy(w10, 135, res[1]+810);
  /* #69: output[1][10] = @11 */
  if (res[1]) casadi_copy(w11, 135, res[1]+945);
  /* #70: output[1][11] = @12 */
  if (res[1]) casadi_copy(w12, 135, res[1]+1080);
  /* #71: output[1][12] = @13 */
  if (res[1]) casadi_copy(w13, 135, res[1]+1215);
  /* #72: output[1][13] = @14 */
  if (res[1]) casadi_copy(w14, 135, res[1]+1350);
  /* #73: output[1][14] = @15 */
  if (res[1]) casadi_copy(w15, 135, res[1]+1485);
  /* #74: output[1][15] = @16 */
  if (res[1]) casadi_copy(w16, 135, res[1]+1620);
  /* #75: output[1][16] = @17 */
  if (res[1]) casadi_copy(w17, 135, res[1]+1755);
  /* #76: output[1][17] = @18 */
  if (res[1]) casadi_copy(w18, 135, res[1]+1890);
  /* #77: output[1][18] = @19 */
  if (res[1]) casadi_copy(w19, 135, res[1]+2025);
  /* #78: output[1][19] = @20 */
  if (res[1]) casadi_copy(w20, 135, res[1]+2160);
  /* #79: output[1][20] = @21 */
  if (res[1]) casadi_copy(w21, 135, res[1]+2295);
  /* #80: output[1][21] = @22 */
  if (res[1]) casadi_copy(w22, 135, res[1]+2430);
  /* #81: output[1][22] = @23 */
  if (res[1]) casadi_copy(w23, 135, res[1]+2565);
  /* #82: output[1][23] = @24 */
  if (res[1]) casadi_copy(w24, 135, res[1]+2700);
  /* #83: output[1][24] = @25 */
  if (res[1]) casadi_copy(w25, 135, res[1]+2835);
  /* #84: output[1][25] = @26 */
  if (res[1]) casadi_copy(w26, 135, res[1]+2970);
  /* #85: output[1][26] = @27 */
  if (res[1]) casadi_copy(w27, 135, res[1]+3105);
  /* #86: output[1][27] = @28 */
  if (res[1]) casadi_copy(w28, 135, res[1]+3240);
  /* #87: output[1][28] = @29 */
  if (res[1]) casadi_copy(w29, 135, res[1]+3375);
  /* #88: output[1][29] = @30 */
  if (res[1]) casadi_copy(w30, 135, res[1]+3510);
  /* #89: output[1][30] = @31 */
  if (res[1]) casadi_copy(w31, 135, res[1]+3645);
  /* #90: output[1][31] = @32 */
  if (res[1]) casadi_copy(w32, 135, res[1]+3780);
  /* #91: output[1][32] = @33 */
  if (res[1]) casadi_copy(w33, 135, res[1]+3915);
  /* #92: output[1][33] = @34 */
  if (res[1]) casadi_copy(w34, 135, res[1]+4050);
  /* #93: output[1][34] = @35 */
  if (res[1]) casadi_copy(w35, 135, res[1]+4185);
  /* #94: output[1][35] = @36 */
  if (res[1]) casadi_copy(w36, 135, res[1]+4320);
  /* #95: output[1][36] = @37 */
  if (res[1]) casadi_copy(w37, 135, res[1]+4455);
  /* #96: output[1][37] = @38 */
  if (res[1]) casadi_copy(w38, 135, res[1]+4590);
  /* #97: output[1][38] = @39 */
  if (res[1]) casadi_copy(w39, 135, res[1]+4725);
  /* #98: output[1][39] = @40 */
  if (res[1]) casadi_copy(w40, 135, res[1]+4860);
  /* #99: output[1][40] = @41 */
  if (res[1]) casadi_copy(w41, 135, res[1]+4995);
  /* #100: output[1][41] = @42 */
  if (res[1]) casadi_copy(w42, 135, res[1]+5130);
  /* #101: output[1][42] = @43 */
  if (res[1]) casadi_copy(w43, 135, res[1]+5265);
  /* #102: output[1][43] = @44 */
  if (res[1]) casadi_copy(w44, 135, res[1]+5400);
  /* #103: output[1][44] = @45 */
  if (res[1]) casadi_copy(w45, 135, res[1]+5535);
  /* #104: output[1][45] = @46 */
  if (res[1]) casadi_copy(w46, 135, res[1]+5670);
  /* #105: output[1][46] = @47 */
  if (res[1]) casadi_copy(w47, 135, res[1]+5805);
  /* #106: output[1][47] = @48 */
  if (res[1]) casadi_copy(w48, 135, res[1]+5940);
  /* #107: output[1][48] = @49 */
  if (res[1]) casadi_copy(w49, 135, res[1]+6075);
  /* #108: output[1][49] = @50 */
  if (res[1]) casadi_copy(w50, 135, res[1]+6210);
  /* #109: output[1][50] = @51 */
  if (res[1]) casadi_copy(w51, 135, res[1]+6345);
  /* #110: output[1][51] = @52 */
  if (res[1]) casadi_copy(w52, 135, res[1]+6480);
  /* #111: output[1][52] = @53 */
  if (res[1]) casadi_copy(w53, 135, res[1]+6615);
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_zhai_2(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f15(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int chunk_zhai_2_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void chunk_zhai_2_release(int mem) {
}

CASADI_SYMBOL_EXPORT void chunk_zhai_2_incref(void) {
}

CASADI_SYMBOL_EXPORT void chunk_zhai_2_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int chunk_zhai_2_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int chunk_zhai_2_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real chunk_zhai_2_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* chunk_zhai_2_name_in(casadi_int i) {
  switch (i) {
    case 0: return "carry";
    case 1: return "dt";
    case 2: return "parameters";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* chunk_zhai_2_name_out(casadi_int i) {
  switch (i) {
    case 0: return "carry_end";
    case 1: return "samples";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* chunk_zhai_2_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s5;
    case 1: return casadi_s0;
    case 2: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* chunk_zhai_2_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s5;
    case 1: return casadi_s6;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int chunk_zhai_2_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 16;
  if (sz_res) *sz_res = 7;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 7562;
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_zhai_2_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 16*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 7*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 7562*sizeof(casadi_real);
  return 0;
}

/* steps_zhai_2:(carry[31],dt,parameters[65])->(carry_next[31]) */
static int casadi_f20(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+329, w1, *w3=w+360;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = step_zhai(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #5: output[0][0] = @0 */
  casadi_copy(w0, 31, res[0]);
  return 0;
}

/* steps_zhai_5:(carry[31],dt,parameters[65])->(carry_next[31]) */
static int casadi_f19(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+457, w1, *w3=w+488;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = step_zhai(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_zhai_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f20(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #7: output[0][0] = @0 */
  casadi_copy(w0, 31, res[0]);
  return 0;
}

/* sample_zhai_5:(carry[31],dt,parameters[65])->(carry_next[31],row[135]) */
static int casadi_f21(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *rr, w1, *w3=w+585, w4, *w5=w+616, *w6=w+626, *w7=w+636;
  const casadi_real **arg1=arg+3, *cs, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = steps_zhai_5(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f19(arg1, res1, iw, w, 0)) return 1;
  /* #4: output[0][0] = @3 */
  casadi_copy(w3, 31, res[0]);
  /* #5: @4 = @3[30] */
  for (rr=(&w4), cs=w3+30; cs!=w3+31; cs+=1) *rr++ = *cs;
  /* #6: @4 = (@4*@1) */
  w4 *= w1;
  /* #7: output[1][0] = @4 */
  if (res[1]) res[1][0] = w4;
  /* #8: @5 = @3[:10] */
  for (rr=w5, cs=w3+0; cs!=w3+10; cs+=1) *rr++ = *cs;
  /* #9: output[1][1] = @5 */
  if (res[1]) casadi_copy(w5, 10, res[1]+1);
  /* #10: @6 = @3[10:20] */
  for (rr=w6, cs=w3+10; cs!=w3+20; cs+=1) *rr++ = *cs;
  /* #11: output[1][2] = @6 */
  if (res[1]) casadi_copy(w6, 10, res[1]+11);
  /* #12: @7 = outputs(@5, @6, @4, @2) */
  arg1[0]=w5;
  arg1[1]=w6;
  arg1[2]=(&w4);
  arg1[3]=wr2;
  res1[0]=w7;
  if (casadi_f10(arg1, res1, iw, w, 0)) return 1;
  /* #13: output[1][3] = @7 */
  if (res[1]) casadi_copy(w7, 114, res[1]+21);
  return 0;
}

/* chunk_zhai_5:(carry[31],dt,parameters[65])->(carry_end[31],samples[135x50]) */
static int casadi_f18(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *rr, *w00=w+848, w01, *w03=w+879, *w04=w+910, *w05=w+1045, *w06=w+1076, *w07=w+1211, *w08=w+1346, *w09=w+1481, *w10=w+1616;
  casadi_real *w11=w+1751, *w12=w+1886, *w13=w+2021, *w14=w+2156, *w15=w+2291, *w16=w+2426, *w17=w+2561, *w18=w+2696, *w19=w+2831, *w20=w+2966, *w21=w+3101, *w22=w+3236;
  casadi_real *w23=w+3371, *w24=w+3506, *w25=w+3641, *w26=w+3776, *w27=w+3911, *w28=w+4046, *w29=w+4181, *w30=w+4316, *w31=w+4451, *w32=w+4586, *w33=w+4721, *w34=w+4856;
  casadi_real *w35=w+4991, *w36=w+5126, *w37=w+5261, *w38=w+5396, *w39=w+5531, *w40=w+5666, *w41=w+5801, *w42=w+5936, *w43=w+6071, *w44=w+6206, *w45=w+6341, *w46=w+6476;
  casadi_real *w47=w+6611, *w48=w+6746, *w49=w+6881, *w50=w+7016, *w51=w+7151, *w52=w+7286, *w53=w+7421, w54, *w55=w+7556, *w56=w+7566, *w57=w+7576;
  const casadi_real **arg1=arg+3, *cs, *wr00, *wr02;
  /* #0: @0 = input[0][0] */
  wr00 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w01 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr02 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = steps_zhai_5(@0, @1, @2) */
  arg1[0]=wr00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  if (casadi_f19(arg1, res1, iw, w, 0)) return 1;
  /* #4: {@0, @4} = sample_zhai_5(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w04;
  if (casadi_f21(arg1, res1, iw, w, 0)) return 1;
  /* #5: {@5, @6} = sample_zhai_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w06;
  if (casadi_f21(arg1, res1, iw, w, 0)) return 1;
  /* #6: {@0, @7} = sample_zhai_5(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w07;
  if (casadi_f21(arg1, res1, iw, w, 0)) return 1;
  /* #7: {@5, @8} = sample_zhai_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w08;
  if (casadi_f21(arg1, res1, iw, w, 0)) return 1;
  /* #8: {@0, @9} = sample_zhai_5(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w09;
  if (casadi_f21(arg1, res1, iw, w, 0)) return 1;
  /* #9: {@5, @10} = sample_zhai_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w10;
  if (casadi_f21(arg1, res1, iw, w, 0)) return 1;
  /* #10: {@0, @11} = sample_zhai_5(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w11;
  if (casadi_f21(arg1, res1, iw, w, 0)) return 1;
  /* #11: {@5, @12} = sample_zhai_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w12;
  if (casadi_f21(arg1, res1, iw, w, 0)) return 1;
  /* #12: {@0, @13} = sample_zhai_5(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w13;
  if (casadi_f21(arg1, res1, iw, w, 0)) return 1;
  /* #13: {@5, @14} = sample_zhai_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w14;
  if (casadi_f21(arg1, res1, iw, w, 0)) return 1;
  /* #14: {@0, @15} = sample_zhai_5(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w15;
  if (casadi_f21(arg1, res1, iw, w, 0)) return 1;
  /* #15: {@5, @16} = sample_zhai_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w16;
  if (casadi_f21(arg1, res1, iw, w, 0)) return 1;
  /* #16: {@0, @17} = sample_zhai_5(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w17;
  if (casadi_f21(arg1, res1, iw, w, 0)) return 1;
  /* #17: {@5, @18} = sample_zhai_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w18;
  if (casadi_f21(arg1, res1, iw, w, 0)) return 1;
  /* #18: {@0, @19} = sample_zhai_5(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w19;
  if (casadi_f21(arg1, res1, iw, w, 0)) return 1;
  /* #19: {@5, @20} = sample_zhai_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w20;
  if (casadi_f21(arg1, res1, iw, w, 0)) return 1;
  /* #20: {@0, @21} = sample_zhai_5(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w21;
  if (casadi_f21(arg1, res1, iw, w, 0)) return 1;
  /* #21: {@5, @22} = sample_zhai_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w22;
  if (casadi_f21(arg1, res1, iw, w, 0)) return 1;
  /* #22: {@0, @23} = sample_zhai_5(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w23;
  if (casadi_f21(arg1, res1, iw, w, 0)) return 1;
  /* #23: {@5, @24} = sample_zhai_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w24;
  if (casadi_f21(arg1, res1, iw, w, 0)) return 1;
  /* #24: {@0, @25} = sample_zhai_5(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w25;
  if (casadi_f21(arg1, res1, iw, w, 0)) return 1;
  /* #25: {@5, @26} = sample_zhai_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w26;
  if (casadi_f21(arg1, res1, iw, w, 0)) return 1;
  /* #26: {@0, @27} = sample_zhai_5(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w27;
  if (casadi_f21(arg1, res1, iw, w, 0)) return 1;
  /* #27: {@5, @28} = sample_zhai_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w28;
  if (casadi_f21(arg1, res1, iw, w, 0)) return 1;
  /* #28: {@0, @29} = sample_zhai_5(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w29;
  if (casadi_f21(arg1, res1, iw, w, 0)) return 1;
  /* #29: {@5, @30} = sample_zhai_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w30;
  if (casadi_f21(arg1, res1, iw, w, 0)) return 1;
  /* #30: {@0, @31} = sample_zhai_5(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w31;
  if (casadi_f21(arg1, res1, iw, w, 0)) return 1;
  /* #31: {@5, @32} = sample_zhai_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w32;
  if (casadi_f21(arg1, res1, iw, w, 0)) return 1;
  /* #32: {@0, @33} = sample_zhai_5(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w33;
  if (casadi_f21(arg1, res1, iw, w, 0)) return 1;
  /* #33: {@5, @34} = sample_zhai_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w34;
  if (casadi_f21(arg1, res1, iw, w, 0)) return 1;
  /* #34: {@0, @35} = sample_zhai_5(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w35;
  if (casadi_f21(arg1, res1, iw, w, 0)) return 1;
  /* #35: {@5, @36} = sample_zhai_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w36;
  if (casadi_f21(arg1, res1, iw, w, 0)) return 1;
  /* #36: {@0, @37} = sample_zhai_5(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w37;
  if (casadi_f21(arg1, res1, iw, w, 0)) return 1;
  /* #37: {@5, @38} = sample_zhai_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w38;
  if (casadi_f21(arg1, res1, iw, w, 0)) return 1;
  /* #38: {@0, @39} = sample_zhai_5(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w39;
  if (casadi_f21(arg1, res1, iw, w, 0)) return 1;
  /* #39: {@5, @40} = sample_zhai_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w40;
  if (casadi_f21(arg1, res1, iw, w, 0)) return 1;
  /* #40: {@0, @41} = sample_zhai_5(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w41;
  if (casadi_f21(arg1, res1, iw, w, 0)) return 1;
  /* #41: {@5, @42} = sample_zhai_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w42;
  if (casadi_f21(arg1, res1, iw, w, 0)) return 1;
  /* #42: {@0, @43} = sample_zhai_5(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w43;
  if (casadi_f21(arg1, res1, iw, w, 0)) return 1;
  /* #43: {@5, @44} = sample_zhai_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w44;
  if (casadi_f21(arg1, res1, iw, w, 0)) return 1;
  /* #44: {@0, @45} = sample_zhai_5(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w45;
  if (casadi_f21(arg1, res1, iw, w, 0)) return 1;
  /* #45: {@5, @46} = sample_zhai_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w46;
  if (casadi_f21(arg1, res1, iw, w, 0)) return 1;
  /* #46: {@0, @47} = sample_zhai_5(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w47;
  if (casadi_f21(arg1, res1, iw, w, 0)) return 1;
  /* #47: {@5, @48} = sample_zhai_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w48;
  if (casadi_f21(arg1, res1, iw, w, 0)) return 1;
  /* #48: {@0, @49} = sample_zhai_5(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w49;
  if (casadi_f21(arg1, res1, iw, w, 0)) return 1;
  /* #49: {@5, @50} = sample_zhai_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w50;
  if (casadi_f21(arg1, res1, iw, w, 0)) return 1;
  /* #50: {@0, @51} = sample_zhai_5(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w51;
  if (casadi_f21(arg1, res1, iw, w, 0)) return 1;
  /* #51: {@5, @52} = sample_zhai_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w52;
  if (casadi_f21(arg1, res1, iw, w, 0)) return 1;
  /* #52: {@0, @53} = sample_zhai_5(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w53;
  if (casadi_f21(arg1, res1, iw, w, 0)) return 1;
  /* #53: output[0][0] = @0 */
  casadi_copy(w00, 31, res[0]);
  /* #54: @54 = @3[30] */
  for (rr=(&w54), cs=w03+30; cs!=w03+31; cs+=1) *rr++ = *cs;
  /* #55: @54 = (@54*@1) */
  w54 *= w01;
  /* #56: output[1][0] = @54 */
  if (res[1]) res[1][0] = w54;
  /* #57: @55 = @3[:10] */
  for (rr=w55, cs=w03+0; cs!=w03+10; cs+=1) *rr++ = *cs;
  /* #58: output[1][1] = @55 */
  if (res[1]) casadi_copy(w55, 10, res[1]+1);
  /* #59: @56 = @3[10:20] */
  for (rr=w56, cs=w03+10; cs!=w03+20; cs+=1) *rr++ = *cs;
  /* #60: output[1][2] = @56 */
  if (res[1]) casadi_copy(w56, 10, res[1]+11);
  /* #61: @57 = outputs(@55, @56, @54, @2) */
  arg1[0]=w55;
  arg1[1]=w56;
  arg1[2]=(&w54);
  arg1[3]=wr02;
  res1[0]=w57;
  if (casadi_f10(arg1, res1, iw, w, 0)) return 1;
  /* #62: output[1][3] = @57 */
  if (res[1]) casadi_copy(w57, 114, res[1]+21);
  /* #63: output[1][4] = @4 */
  if (res[1]) casadi_copy(w04, 135, res[1]+135);
  /* #64: output[1][5] = @6 */
  if (res[1]) casadi_copy(w06, 135, res[1]+270);
  /* #65: output[1][6] = @7 */
  if (res[1]) casadi_copy(w07, 135, res[1]+405);
  /* #66: output[1][7] = @8 */
  if (res[1]) casadi_copy(w08, 135, res[1]+540);
  /* #67: output[1][8] = @9 */
  if (res[1]) casadi_copy(w09, 135, res[1]+675);
  /* #68: output[1][9] = @10 */
  if (res[1]) casadi_copy(w10, 135, res[1]+810);
  /* #69: output[1][10] = @11 */
  if (res[1]) casadi_copy(w11, 135, res[1]+945);
  /* #70: output[1][11] = @12 */
  if (res[1]) casadi_copy(w12, 135, res[1]+1080);
  /* #71: output[1][12] = @13 */
  if (res[1]) casadi_copy(w13, 135, res[1]+1215);
  /* #72: output[1][13] = @14 */
  if (res[1]) casadi_copy(w14, 135, res[1]+1350);
  /* #73: output[1][14] = @15 */
  if (res[1]) casadi_copy(w15, 135, res[1]+1485);
  /* #74: output[1][15] = @16 */
  if (res[1]) casadi_copy(w16, 135, res[1]+1620);
  /* #75: output[1][16] = @17 */
  if (res[1]) casadi_copy(w17, 135, res[1]+1755);
  /* #76: output[1][17] = @18 */
  if (res[1]) casadi_copy(w18, 135, res[1]+1890);
  /* #77: output[1][18] = @19 */
  if (res[1]) casadi_copy(w19, 135, res[1]+2025);
  /* #78: output[1][19] = @20 */
  if (res[1]) casadi_copy(w20, 135, res[1]+2160);
  /* #79: output[1][20] = @21 */
  if (res[1]) casadi_copy(w21, 135, res[1]+2295);
  /* #80: output[1][21] = @22 */
  if (res[1]) casadi_copy(w22, 135, res[1]+2430);
  /* #81: output[1][22] = @23 */
  if (res[1]) casadi_copy(w23, 135, res[1]+2565);
  /* #82: output[1][23] = @24 */
  if (res[1]) casadi_copy(w24, 135, res[1]+2700);
  /* #83: output[1][24] = @25 */
  if (res[1]) casadi_copy(w25, 135, res[1]+2835);
  /* #84: output[1][25] = @26 */
  if (res[1]) casadi_copy(w26, 135, res[1]+2970);
  /* #85: output[1][26] = @27 */
  if (res[1]) casadi_copy(w27, 135, res[1]+3105);
  /* #86: output[1][27] = @28 */
  if (res[1]) casadi_copy(w28, 135, res[1]+3240);
  /* #87: output[1][28] = @29 */
  if (res[1]) casadi_copy(w29, 135, res[1]+3375);
  /* #88: output[1][29] = @30 */
  if (res[1]) casadi_copy(w30, 135, res[1]+3510);
  /* #89: output[1][30] = @31 */
  if (res[1]) casadi_copy(w31, 135, res[1]+3645);
  /* #90: output[1][31] = @32 */
  if (res[1]) casadi_copy(w32, 135, res[1]+3780);
  /* #91: output[1][32] = @33 */
  if (res[1]) casadi_copy(w33, 135, res[1]+3915);
  /* #92: output[1][33] = @34 */
  if (res[1]) casadi_copy(w34, 135, res[1]+4050);
  /* #93: output[1][34] = @35 */
  if (res[1]) casadi_copy(w35, 135, res[1]+4185);
  /* #94: output[1][35] = @36 */
  if (res[1]) casadi_copy(w36, 135, res[1]+4320);
  /* #95: output[1][36] = @37 */
  if (res[1]) casadi_copy(w37, 135, res[1]+4455);
  /* #96: output[1][37] = @38 */
  if (res[1]) casadi_copy(w38, 135, res[1]+4590);
  /* #97: output[1][38] = @39 */
  if (res[1]) casadi_copy(w39, 135, res[1]+4725);
  /* #98: output[1][39] = @40 */
  if (res[1]) casadi_copy(w40, 135, res[1]+4860);
  /* #99: output[1][40] = @41 */
  if (res[1]) casadi_copy(w41, 135, res[1]+4995);
  /* #100: output[1][41] = @42 */
  if (res[1]) casadi_copy(w42, 135, res[1]+5130);
  /* #101: output[1][42] = @43 */
  if (res[1]) casadi_copy(w43, 135, res[1]+5265);
  /* #102: output[1][43] = @44 */
  if (res[1]) casadi_copy(w44, 135, res[1]+5400);
  /* #103: output[1][44] = @45 */
  if (res[1]) casadi_copy(w45, 135, res[1]+5535);
  /* #104: output[1][45] = @46 */
  if (res[1]) casadi_copy(w46, 135, res[1]+5670);
  /* #105: output[1][46] = @47 */
  if (res[1]) casadi_copy(w47, 135, res[1]+5805);
  /* #106: output[1][47] = @48 */
  if (res[1]) casadi_copy(w48, 135, res[1]+5940);
  /* #107: output[1][48] = @49 */
  if (res[1]) casadi_copy(w49, 135, res[1]+6075);
  /* #108: output[1][49] = @50 */
  if (res[1]) casadi_copy(w50, 135, res[1]+6210);
  /* #109: output[1][50] = @51 */
  if (res[1]) casadi_copy(w51, 135, res[1]+6345);
  /* #110: output[1][51] = @52 */
  if (res[1]) casadi_copy(w52, 135, res[1]+6480);
  /* #111: output[1][52] = @53 */
  if (res[1]) casadi_copy(w53, 135, res[1]+6615);
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_zhai_5(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f18(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int chunk_zhai_5_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void chunk_zhai_5_release(int mem) {
}

CASADI_SYMBOL_EXPORT void chunk_zhai_5_incref(void) {
}

CASADI_SYMBOL_EXPORT void chunk_zhai_5_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int chunk_zhai_5_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int chunk_zhai_5_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real chunk_zhai_5_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* chunk_zhai_5_name_in(casadi_int i) {
  switch (i) {
    case 0: return "carry";
    case 1: return "dt";
    case 2: return "parameters";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* chunk_zhai_5_name_out(casadi_int i) {
  switch (i) {
    case 0: return "carry_end";
    case 1: return "samples";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* chunk_zhai_5_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s5;
    case 1: return casadi_s0;
    case 2: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* chunk_zhai_5_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s5;
    case 1: return casadi_s6;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int chunk_zhai_5_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 19;
  if (sz_res) *sz_res = 8;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 7690;
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_zhai_5_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 19*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 8*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 7690*sizeof(casadi_real);
  return 0;
}

/* steps_zhai_2:(carry[31],dt,parameters[65])->(carry_next[31]) */
static int casadi_f24(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+329, w1, *w3=w+360;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = step_zhai(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #5: output[0][0] = @0 */
  casadi_copy(w0, 31, res[0]);
  return 0;
}

/* steps_zhai_4:(carry[31],dt,parameters[65])->(carry_next[31]) */
static int casadi_f25(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+457, w1, *w3=w+488;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = step_zhai(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_zhai_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f24(arg1, res1, iw, w, 0)) return 1;
  /* #6: output[0][0] = @3 */
  casadi_copy(w3, 31, res[0]);
  return 0;
}

/* steps_zhai_10:(carry[31],dt,parameters[65])->(carry_next[31]) */
static int casadi_f23(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+585, w1, *w3=w+616;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = step_zhai(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_zhai_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f24(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_zhai_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f25(arg1, res1, iw, w, 0)) return 1;
  /* #7: @3 = steps_zhai_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f24(arg1, res1, iw, w, 0)) return 1;
  /* #8: output[0][0] = @3 */
  casadi_copy(w3, 31, res[0]);
  return 0;
}

/* sample_zhai_10:(carry[31],dt,parameters[65])->(carry_next[31],row[135]) */
static int casadi_f26(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *rr, w1, *w3=w+713, w4, *w5=w+744, *w6=w+754, *w7=w+764;
  const casadi_real **arg1=arg+3, *cs, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = steps_zhai_10(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f23(arg1, res1, iw, w, 0)) return 1;
  /* #4: output[0][0] = @3 */
  casadi_copy(w3, 31, res[0]);
  /* #5: @4 = @3[30] */
  for (rr=(&w4), cs=w3+30; cs!=w3+31; cs+=1) *rr++ = *cs;
  /* #6: @4 = (@4*@1) */
  w4 *= w1;
  /* #7: output[1][0] = @4 */
  if (res[1]) res[1][0] = w4;
  /* #8: @5 = @3[:10] */
  for (rr=w5, cs=w3+0; cs!=w3+10; cs+=1) *rr++ = *cs;
  /* #9: output[1][1] = @5 */
  if (res[1]) casadi_copy(w5, 10, res[1]+1);
  /* #10: @6 = @3[10:20] */
  for (rr=w6, cs=w3+10; cs!=w3+20; cs+=1) *rr++ = *cs;
  /* #11: output[1][2] = @6 */
  if (res[1]) casadi_copy(w6, 10, res[1]+11);
  /* #12: @7 = outputs(@5, @6, @4, @2) */
  arg1[0]=w5;
  arg1[1]=w6;
  arg1[2]=(&w4);
  arg1[3]=wr2;
  res1[0]=w7;
  if (casadi_f10(arg1, res1, iw, w, 0)) return 1;
  /* #13: output[1][3] = @7 */
  if (res[1]) casadi_copy(w7, 114, res[1]+21);
  return 0;
}

/* chunk_zhai_10:(carry[31],dt,parameters[65])->(carry_end[31],samples[135x50]) */
static int casadi_f22(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *rr, *w00=w+976, w01, *w03=w+1007, *w04=w+1038, *w05=w+1173, *w06=w+1204, *w07=w+1339, *w08=w+1474, *w09=w+1609, *w10=w+1744;
  casadi_real *w11=w+1879, *w12=w+2014, *w13=w+2149, *w14=w+2284, *w15=w+2419, *w16=w+2554, *w17=w+2689, *w18=w+2824, *w19=w+2959, *w20=w+3094, *w21=w+3229, *w22=w+3364;
  casadi_real *w23=w+3499, *w24=w+3634, *w25=w+3769, *w26=w+3904, *w27=w+4039, *w28=w+4174, *w29=w+4309, *w30=w+4444, *w31=w+4579, *w32=w+4714, *w33=w+4849, *w34=w+4984;
  casadi_real *w35=w+5119, *w36=w+5254, *w37=w+5389, *w38=w+5524, *w39=w+5659, *w40=w+5794, *w41=w+5929, *w42=w+6064, *w43=w+6199, *w44=w+6334, *w45=w+6469, *w46=w+6604;
  casadi_real *w47=w+6739, *w48=w+6874, *w49=w+7009, *w50=w+7144, *w51=w+7279, *w52=w+7414, *w53=w+7549, w54, *w55=w+7684, *w56=w+7694, *w57=w+7704;
  const casadi_real **arg1=arg+3, *cs, *wr00, *wr02;
  /* #0: @0 = input[0][0] */
  wr00 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w01 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr02 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = steps_zhai_10(@0, @1, @2) */
  arg1[0]=wr00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  if (casadi_f23(arg1, res1, iw, w, 0)) return 1;
  /* #4: {@0, @4} = sample_zhai_10(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w04;
  if (casadi_f26(arg1, res1, iw, w, 0)) return 1;
  /* #5: {@5, @6} = sample_zhai_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w06;
  if (casadi_f26(arg1, res1, iw, w, 0)) return 1;
  /* #6: {@0, @7} = sample_zhai_10(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w07;
  if (casadi_f26(arg1, res1, iw, w, 0)) return 1;
  /* #7: {@5, @8} = sample_zhai_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w08;
  if (casadi_f26(arg1, res1, iw, w, 0)) return 1;
  /* #8: {@0, @9} = sample_zhai_10(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w09;
  if (casadi_f26(arg1, res1, iw, w, 0)) return 1;
  /* #9: {@5, @10} = sample_zhai_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w10;
  if (casadi_f26(arg1, res1, iw, w, 0)) return 1;
  /* #10: {@0, @11} = sample_zhai_10(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w11;
  if (casadi_f26(arg1, res1, iw, w, 0)) return 1;
  /* #11: {@5, @12} = sample_zhai_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w12;
  if (casadi_f26(arg1, res1, iw, w, 0)) return 1;
  /* #12: {@0, @13} = sample_zhai_10(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w13;
  if (casadi_f26(arg1, res1, iw, w, 0)) return 1;
  /* #13: {@5, @14} = sample_zhai_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w14;
  if (casadi_f26(arg1, res1, iw, w, 0)) return 1;
  /* #14: {@0, @15} = sample_zhai_10(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w15;
  if (casadi_f26(arg1, res1, iw, w, 0)) return 1;
  /* #15: {@5, @16} = sample_zhai_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w16;
  if (casadi_f26(arg1, res1, iw, w, 0)) return 1;
  /* #16: {@0, @17} = sample_zhai_10(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w17;
  if (casadi_f26(arg1, res1, iw, w, 0)) return 1;
  /* #17: {@5, @18} = sample_zhai_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w18;
  if (casadi_f26(arg1, res1, iw, w, 0)) return 1;
  /* #18: {@0, @19} = sample_zhai_10(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w19;
  if (casadi_f26(arg1, res1, iw, w, 0)) return 1;
  /* #19: {@5, @20} = sample_zhai_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w20;
  if (casadi_f26(arg1, res1, iw, w, 0)) return 1;
  /* #20: {@0, @21} = sample_zhai_10(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w21;
  if (casadi_f26(arg1, res1, iw, w, 0)) return 1;
  /* #21: {@5, @22} = sample_zhai_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w22;
  if (casadi_f26(arg1, res1, iw, w, 0)) return 1;
  /* #22: {@0, @23} = sample_zhai_10(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w23;
  if (casadi_f26(arg1, res1, iw, w, 0)) return 1;
  /* #23: {@5, @24} = sample_zhai_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w24;
  if (casadi_f26(arg1, res1, iw, w, 0)) return 1;
  /* #24: {@0, @25} = sample_zhai_10(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w25;
  if (casadi_f26(arg1, res1, iw, w, 0)) return 1;
  /* #25: {@5, @26} = sample_zhai_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w26;
  if (casadi_f26(arg1, res1, iw, w, 0)) return 1;
  /* #26: {@0, @27} = sample_zhai_10(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w27;
  if (casadi_f26(arg1, res1, iw, w, 0)) return 1;
  /* #27: {@5, @28} = sample_zhai_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w28;
  if (casadi_f26(arg1, res1, iw, w, 0)) return 1;
  /* #28: {@0, @29} = sample_zhai_10(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w29;
  if (casadi_f26(arg1, res1, iw, w, 0)) return 1;
  /* #29: {@5, @30} = sample_zhai_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w30;
  if (casadi_f26(arg1, res1, iw, w, 0)) return 1;
  /* #30: {@0, @31} = sample_zhai_10(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w31;
  if (casadi_f26(arg1, res1, iw, w, 0)) return 1;
  /* #31: {@5, @32} = sample_zhai_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w32;
  if (casadi_f26(arg1, res1, iw, w, 0)) return 1;
  /* #32: {@0, @33} = sample_zhai_10(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w33;
  if (casadi_f26(arg1, res1, iw, w, 0)) return 1;
  /* #33: {@5, @34} = sample_zhai_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w34;
  if (casadi_f26(arg1, res1, iw, w, 0)) return 1;
  /* #34: {@0, @35} = sample_zhai_10(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w35;
  if (casadi_f26(arg1, res1, iw, w, 0)) return 1;
  /* #35: {@5, @36} = sample_zhai_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w36;
  if (casadi_f26(arg1, res1, iw, w, 0)) return 1;
  /* #36: {@0, @37} = sample_zhai_10(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w37;
  if (casadi_f26(arg1, res1, iw, w, 0)) return 1;
  /* #37: {@5, @38} = sample_zhai_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w38;
  if (casadi_f26(arg1, res1, iw, w, 0)) return 1;
  /* #38: {@0, @39} = sample_zhai_10(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w39;
  if (casadi_f26(arg1, res1, iw, w, 0)) return 1;
  /* #39: {@5, @40} = sample_zhai_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w40;
  if (casadi_f26(arg1, res1, iw, w, 0)) return 1;
  /* #40: {@0, @41} = sample_zhai_10(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w41;
  if (casadi_f26(arg1, res1, iw, w, 0)) return 1;
  /* #41: {@5, @42} = sample_zhai_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w42;
  if (casadi_f26(arg1, res1, iw, w, 0)) return 1;
  /* #42: {@0, @43} = sample_zhai_10(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w43;
  if (casadi_f26(arg1, res1, iw, w, 0)) return 1;
  /* #43: {@5, @44} = sample_zhai_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w44;
  if (casadi_f26(arg1, res1, iw, w, 0)) return 1;
  /* #44: {@0, @45} = sample_zhai_10(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w45;
  if (casadi_f26(arg1, res1, iw, w, 0)) return 1;
  /* #45: {@5, @46} = sample_zhai_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w46;
  if (casadi_f26(arg1, res1, iw, w, 0)) return 1;
  /* #46: {@0, @47} = sample_zhai_10(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w47;
  if (casadi_f26(arg1, res1, iw, w, 0)) return 1;
  /* #47: {@5, @48} = sample_zhai_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w48;
  if (casadi_f26(arg1, res1, iw, w, 0)) return 1;
  /* #48: {@0, @49} = sample_zhai_10(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w49;
  if (casadi_f26(arg1, res1, iw, w, 0)) return 1;
  /* #49: {@5, @50} = sample_zhai_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w50;
  if (casadi_f26(arg1, res1, iw, w, 0)) return 1;
  /* #50: {@0, @51} = sample_zhai_10(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w51;
  if (casadi_f26(arg1, res1, iw, w, 0)) return 1;
  /* #51: {@5, @52} = sample_zhai_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w52;
  if (casadi_f26(arg1, res1, iw, w, 0)) return 1;
  /* #52: {@0, @53} = sample_zhai_10(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w53;
  if (casadi_f26(arg1, res1, iw, w, 0)) return 1;
  /* #53: output[0][0] = @0 */
  casadi_copy(w00, 31, res[0]);
  /* #54: @54 = @3[30] */
  for (rr=(&w54), cs=w03+30; cs!=w03+31; cs+=1) *rr++ = *cs;
  /* #55: @54 = (@54*@1) */
  w54 *= w01;
  /* #56: output[1][0] = @54 */
  if (res[1]) res[1][0] = w54;
  /* #57: @55 = @3[:10] */
  for (rr=w55, cs=w03+0; cs!=w03+10; cs+=1) *rr++ = *cs;
  /* #58: output[1][1] = @55 */
  if (res[1]) casadi_copy(w55, 10, res[1]+1);
  /* #59: @56 = @3[10:20] */
  for (rr=w56, cs=w03+10; cs!=w03+20; cs+=1) *rr++ = *cs;
  /* #60: output[1][2] = @56 */
  if (res[1]) casadi_copy(w56, 10, res[1]+11);
  /* #61: @57 = outputs(@55, @56, @54, @2) */
  arg1[0]=w55;
  arg1[1]=w56;
  arg1[2]=(&w54);
  arg1[3]=wr02;
  res1[0]=w57;
  if (casadi_f10(arg1, res1, iw, w, 0)) return 1;
  /* #62: output[1][3] = @57 */
  if (res[1]) casadi_copy(w57, 114, res[1]+21);
  /* #63: output[1][4] = @4 */
  if (res[1]) casadi_copy(w04, 135, res[1]+135);
  /* #64: output[1][5] = @6 */
  if (res[1]) casadi_copy(w06, 135, res[1]+270);
  /* #65: output[1][6] = @7 */
  if (res[1]) casadi_copy(w07, 135, res[1]+405);
  /* #66: output[1][7] = @8 */
  if (res[1]) casadi_copy(w08, 135, res[1]+540);
  /* #67: output[1][8] = @9 */
  if (res[1]) casadi_copy(w09, 135, res[1]+675);
  /* #68: output[1][9] = @10 */
  if (res[1]) casadi_copy(w10, 135, res[1]+810);
  /* #69: output[1][10] = @11 */
  if (res[1]) casadi_copy(w11, 135, res[1]+945);
  /* #70: output[1][11] = @12 */
  if (res[1]) casadi_copy(w12, 135, res[1]+1080);
  /* #71: output[1][12] = @13 */
  if (res[1]) casadi_copy(w13, 135, res[1]+1215);
  /* #72: output[1][13] = @14 */
  if (res[1]) casadi_copy(w14, 135, res[1]+1350);
  /* #73: output[1][14] = @15 */
  if (res[1]) casadi_copy(w15, 135, res[1]+1485);
  /* #74: output[1][15] = @16 */
  if (res[1]) casadi_copy(w16, 135, res[1]+1620);
  /* #75: output[1][16] = @17 */
  if (res[1]) casadi_copy(w17, 135, res[1]+1755);
  /* #76: output[1][17] = @18 */
  if (res[1]) casadi_copy(w18, 135, res[1]+1890);
  /* #77: output[1][18] = @19 */
  if (res[1]) casadi_copy(w19, 135, res[1]+2025);
  /* #78: output[1][19] = @20 */
  if (res[1]) casadi_copy(w20, 135, res[1]+2160);
  /* #79: output[1][20] = @21 */
  if (res[1]) casadi_copy(w21, 135, res[1]+2295);
  /* #80: output[1][21] = @22 */
  if (res[1]) casadi_copy(w22, 135, res[1]+2430);
  /* #81: output[1][22] = @23 */
  if (res[1]) casadi_copy(w23, 135, res[1]+2565);
  /* #82: output[1][23] = @24 */
  if (res[1]) casadi_copy(w24, 135, res[1]+2700);
  /* #83: output[1][24] = @25 */
  if (res[1]) casadi_copy(w25, 135, res[1]+2835);
  /* #84: output[1][25] = @26 */
  if (res[1]) casadi_copy(w26, 135, res[1]+2970);
  /* #85: output[1][26] = @27 */
  if (res[1]) casadi_copy(w27, 135, res[1]+3105);
  /* #86: output[1][27] = @28 */
  if (res[1]) casadi_copy(w28, 135, res[1]+3240);
  /* #87: output[1][28] = @29 */
  if (res[1]) casadi_copy(w29, 135, res[1]+3375);
  /* #88: output[1][29] = @30 */
  if (res[1]) casadi_copy(w30, 135, res[1]+3510);
  /* #89: output[1][30] = @31 */
  if (res[1]) casadi_copy(w31, 135, res[1]+3645);
  /* #90: output[1][31] = @32 */
  if (res[1]) casadi_copy(w32, 135, res[1]+3780);
  /* #91: output[1][32] = @33 */
  if (res[1]) casadi_copy(w33, 135, res[1]+3915);
  /* #92: output[1][33] = @34 */
  if (res[1]) casadi_copy(w34, 135, res[1]+4050);
  /* #93: output[1][34] = @35 */
  if (res[1]) casadi_copy(w35, 135, res[1]+4185);
  /* #94: output[1][35] = @36 */
  if (res[1]) casadi_copy(w36, 135, res[1]+4320);
  /* #95: output[1][36] = @37 */
  if (res[1]) casadi_copy(w37, 135, res[1]+4455);
  /* #96: output[1][37] = @38 */
  if (res[1]) casadi_copy(w38, 135, res[1]+4590);
  /* #97: output[1][38] = @39 */
  if (res[1]) casadi_copy(w39, 135, res[1]+4725);
  /* #98: output[1][39] = @40 */
  if (res[1]) casadi_copy(w40, 135, res[1]+4860);
  /* #99: output[1][40] = @41 */
  if (res[1]) casadi_copy(w41, 135, res[1]+4995);
  /* #100: output[1][41] = @42 */
  if (res[1]) casadi_copy(w42, 135, res[1]+5130);
  /* #101: output[1][42] = @43 */
  if (res[1]) casadi_copy(w43, 135, res[1]+5265);
  /* #102: output[1][43] = @44 */
  if (res[1]) casadi_copy(w44, 135, res[1]+5400);
  /* #103: output[1][44] = @45 */
  if (res[1]) casadi_copy(w45, 135, res[1]+5535);
  /* #104: output[1][45] = @46 */
  if (res[1]) casadi_copy(w46, 135, res[1]+5670);
  /* #105: output[1][46] = @47 */
  if (res[1]) casadi_copy(w47, 135, res[1]+5805);
  /* #106: output[1][47] = @48 */
  if (res[1]) casadi_copy(w48, 135, res[1]+5940);
  /* #107: output[1][48] = @49 */
  if (res[1]) casadi_copy(w49, 135, res[1]+6075);
  /* #108: output[1][49] = @50 */
  if (res[1]) casadi_copy(w50, 135, res[1]+6210);
  /* #109: output[1][50] = @51 */
  if (res[1]) casadi_copy(w51, 135, res[1]+6345);
  /* #110: output[1][51] = @52 */
  if (res[1]) casadi_copy(w52, 135, res[1]+6480);
  /* #111: output[1][52] = @53 */
  if (res[1]) casadi_copy(w53, 135, res[1]+6615);
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_zhai_10(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f22(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int chunk_zhai_10_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void chunk_zhai_10_release(int mem) {
}

CASADI_SYMBOL_EXPORT void chunk_zhai_10_incref(void) {
}

CASADI_SYMBOL_EXPORT void chunk_zhai_10_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int chunk_zhai_10_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int chunk_zhai_10_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real chunk_zhai_10_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* chunk_zhai_10_name_in(casadi_int i) {
  switch (i) {
    case 0: return "carry";
    case 1: return "dt";
    case 2: return "parameters";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* chunk_zhai_10_name_out(casadi_int i) {
  switch (i) {
    case 0: return "carry_end";
    case 1: return "samples";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* chunk_zhai_10_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s5;
    case 1: return casadi_s0;
    case 2: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* chunk_zhai_10_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s5;
    case 1: return casadi_s6;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int chunk_zhai_10_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 22;
  if (sz_res) *sz_res = 9;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 7818;
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_zhai_10_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 22*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 9*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 7818*sizeof(casadi_real);
  return 0;
}

/* steps_zhai_2:(carry[31],dt,parameters[65])->(carry_next[31]) */
static int casadi_f29(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+329, w1, *w3=w+360;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = step_zhai(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #5: output[0][0] = @0 */
  casadi_copy(w0, 31, res[0]);
  return 0;
}

/* steps_zhai_4:(carry[31],dt,parameters[65])->(carry_next[31]) */
static int casadi_f30(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+457, w1, *w3=w+488;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = step_zhai(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_zhai_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f29(arg1, res1, iw, w, 0)) return 1;
  /* #6: output[0][0] = @3 */
  casadi_copy(w3, 31, res[0]);
  return 0;
}

/* steps_zhai_8:(carry[31],dt,parameters[65])->(carry_next[31]) */
static int casadi_f31(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+585, w1, *w3=w+616;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = step_zhai(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_zhai_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f29(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_zhai_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f30(arg1, res1, iw, w, 0)) return 1;
  /* #7: output[0][0] = @0 */
  casadi_copy(w0, 31, res[0]);
  return 0;
}

/* steps_zhai_20:(carry[31],dt,parameters[65])->(carry_next[31]) */
static int casadi_f28(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+713, w1, *w3=w+744;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = step_zhai(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_zhai_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f29(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_zhai_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f30(arg1, res1, iw, w, 0)) return 1;
  /* #7: @3 = steps_zhai_8(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f31(arg1, res1, iw, w, 0)) return 1;
  /* #8: @0 = steps_zhai_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f30(arg1, res1, iw, w, 0)) return 1;
  /* #9: output[0][0] = @0 */
  casadi_copy(w0, 31, res[0]);
  return 0;
}

/* sample_zhai_20:(carry[31],dt,parameters[65])->(carry_next[31],row[135]) */
static int casadi_f32(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *rr, w1, *w3=w+841, w4, *w5=w+872, *w6=w+882, *w7=w+892;
  const casadi_real **arg1=arg+3, *cs, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = steps_zhai_20(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f28(arg1, res1, iw, w, 0)) return 1;
  /* #4: output[0][0] = @3 */
  casadi_copy(w3, 31, res[0]);
  /* #5: @4 = @3[30] */
  for (rr=(&w4), cs=w3+30; cs!=w3+31; cs+=1) *rr++ = *cs;
  /* #6: @4 = (@4*@1) */
  w4 *= w1;
  /* #7: output[1][0] = @4 */
  if (res[1]) res[1][0] = w4;
  /* #8: @5 = @3[:10] */
  for (rr=w5, cs=w3+0; cs!=w3+10; cs+=1) *rr++ = *cs;
  /* #9: output[1][1] = @5 */
  if (res[1]) casadi_copy(w5, 10, res[1]+1);
  /* #10: @6 = @3[10:20] */
  for (rr=w6, cs=w3+10; cs!=w3+20; cs+=1) *rr++ = *cs;
  /* #11: output[1][2] = @6 */
  if (res[1]) casadi_copy(w6, 10, res[1]+11);
  /* #12: @7 = outputs(@5, @6, @4, @2) */
  arg1[0]=w5;
  arg1[1]=w6;
  arg1[2]=(&w4);
  arg1[3]=wr2;
  res1[0]=w7;
  if (casadi_f10(arg1, res1, iw, w, 0)) return 1;
  /* #13: output[1][3] = @7 */
  if (res[1]) casadi_copy(w7, 114, res[1]+21);
  return 0;
}

/* chunk_zhai_20:(carry[31],dt,parameters[65])->(carry_end[31],samples[135x50]) */
static int casadi_f27(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *rr, *w00=w+1104, w01, *w03=w+1135, *w04=w+1166, *w05=w+1301, *w06=w+1332, *w07=w+1467, *w08=w+1602, *w09=w+1737, *w10=w+1872;
  casadi_real *w11=w+2007, *w12=w+2142, *w13=w+2277, *w14=w+2412, *w15=w+2547, *w16=w+2682, *w17=w+2817, *w18=w+2952, *w19=w+3087, *w20=w+3222, *w21=w+3357, *w22=w+3492;
  casadi_real *w23=w+3627, *w24=w+3762, *w25=w+3897, *w26=w+4032, *w27=w+4167, *w28=w+4302, *w29=w+4437, *w30=w+4572, *w31=w+4707, *w32=w+4842, *w33=w+4977, *w34=w+5112;
  casadi_real *w35=w+5247, *w36=w+5382, *w37=w+5517, *w38=w+5652, *w39=w+5787, *w40=w+5922, *w41=w+6057, *w42=w+6192, *w43=w+6327, *w44=w+6462, *w45=w+6597, *w46=w+6732;
  casadi_real *w47=w+6867, *w48=w+7002, *w49=w+7137, *w50=w+7272, *w51=w+7407, *w52=w+7542, *w53=w+7677, w54, *w55=w+7812, *w56=w+7822, *w57=w+7832;
  const casadi_real **arg1=arg+3, *cs, *wr00, *wr02;
  /* #0: @0 = input[0][0] */
  wr00 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w01 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr02 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = steps_zhai_20(@0, @1, @2) */
  arg1[0]=wr00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  if (casadi_f28(arg1, res1, iw, w, 0)) return 1;
  /* #4: {@0, @4} = sample_zhai_20(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w04;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #5: {@5, @6} = sample_zhai_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w06;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #6: {@0, @7} = sample_zhai_20(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w07;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #7: {@5, @8} = sample_zhai_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w08;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #8: {@0, @9} = sample_zhai_20(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w09;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #9: {@5, @10} = sample_zhai_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w10;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #10: {@0, @11} = sample_zhai_20(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w11;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #11: {@5, @12} = sample_zhai_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w12;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #12: {@0, @13} = sample_zhai_20(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w13;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #13: {@5, @14} = sample_zhai_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w14;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #14: {@0, @15} = sample_zhai_20(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w15;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #15: {@5, @16} = sample_zhai_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w16;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #16: {@0, @17} = sample_zhai_20(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w17;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #17: {@5, @18} = sample_zhai_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w18;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #18: {@0, @19} = sample_zhai_20(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w19;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #19: {@5, @20} = sample_zhai_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w20;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #20: {@0, @21} = sample_zhai_20(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w21;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #21: {@5, @22} = sample_zhai_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w22;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #22: {@0, @23} = sample_zhai_20(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w23;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #23: {@5, @24} = sample_zhai_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w24;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #24: {@0, @25} = sample_zhai_20(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w25;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #25: {@5, @26} = sample_zhai_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w26;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #26: {@0, @27} = sample_zhai_20(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w27;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #27: {@5, @28} = sample_zhai_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w28;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #28: {@0, @29} = sample_zhai_20(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w29;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #29: {@5, @30} = sample_zhai_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w30;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #30: {@0, @31} = sample_zhai_20(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w31;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #31: {@5, @32} = sample_zhai_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w32;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #32: {@0, @33} = sample_zhai_20(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w33;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #33: {@5, @34} = sample_zhai_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w34;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #34: {@0, @35} = sample_zhai_20(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w35;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #35: {@5, @36} = sample_zhai_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w36;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #36: {@0, @37} = sample_zhai_20(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w37;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #37: {@5, @38} = sample_zhai_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w38;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #38: {@0, @39} = sample_zhai_20(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w39;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #39: {@5, @40} = sample_zhai_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w40;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #40: {@0, @41} = sample_zhai_20(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w41;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #41: {@5, @42} = sample_zhai_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w42;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #42: {@0, @43} = sample_zhai_20(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w43;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #43: {@5, @44} = sample_zhai_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w44;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #44: {@0, @45} = sample_zhai_20(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w45;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #45: {@5, @46} = sample_zhai_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w46;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #46: {@0, @47} = sample_zhai_20(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w47;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #47: {@5, @48} = sample_zhai_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w48;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #48: {@0, @49} = sample_zhai_20(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w49;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #49: {@5, @50} = sample_zhai_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w50;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #50: {@0, @51} = sample_zhai_20(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w51;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #51: {@5, @52} = sample_zhai_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w52;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #52: {@0, @53} = sample_zhai_20(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w53;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #53: output[0][0] = @0 */
  casadi_copy(w00, 31, res[0]);
  /* #54: @54 = @3[30] */
  for (rr=(&w54), cs=w03+30; cs!=w03+31; cs+=1) *rr++ = *cs;
  /* #55: @54 = (@54*@1) */
  w54 *= w01;
  /* #56: output[1][0] = @54 */
  if (res[1]) res[1][0] = w54;
  /* #57: @55 = @3[:10] */
  for (rr=w55, cs=w03+0; cs!=w03+10; cs+=1) *rr++ = *cs;
  /* #58: output[1][1] = @55 */
  if (res[1]) casadi_copy(w55, 10, res[1]+1);
  /* #59: @56 = @3[10:20] */
  for (rr=w56, cs=w03+10; cs!=w03+20; cs+=1) *rr++ = *cs;
  /* #60: output[1][2] = @56 */
  if (res[1]) casadi_copy(w56, 10, res[1]+11);
  /* #61: @57 = outputs(@55, @56, @54, @2) */
  arg1[0]=w55;
  arg1[1]=w56;
  arg1[2]=(&w54);
  arg1[3]=wr02;
  res1[0]=w57;
  if (casadi_f10(arg1, res1, iw, w, 0)) return 1;
  /* #62: output[1][3] = @57 */
  if (res[1]) casadi_copy(w57, 114, res[1]+21);
  /* #63: output[1][4] = @4 */
  if (res[1]) casadi_copy(w04, 135, res[1]+135);
  /* #64: output[1][5] = @6 */
  if (res[1]) casadi_copy(w06, 135, res[1]+270);
  /* #65: output[1][6] = @7 */
  if (res[1]) casadi_copy(w07, 135, res[1]+405);
  /* #66: output[1][7] = @8 */
  if (res[1]) casadi_copy(w08, 135, res[1]+540);
  /* #67: output[1][8] = @9 */
  if (res[1]) casadi_copy(w09, 135, res[1]+675);
  /* #68: output[1][9] = @10 */
  if (res[1]) casadi_copy(w10, 135, res[1]+810);
  /* #69: output[1][10] = @11 */
  if (res[1]) casadi_copy(w11, 135, res[1]+945);
  /* #70: output[1][11] = @12 */
  if (res[1]) casadi_copy(w12, 135, res[1]+1080);
  /* #71: output[1][12] = @13 */
  if (res[1]) casadi_copy(w13, 135, res[1]+1215);
  /* #72: output[1][13] = @14 */
  if (res[1]) casadi_copy(w14, 135, res[1]+1350);
  /* #73: output[1][14] = @15 */
  if (res[1]) casadi_copy(w15, 135, res[1]+1485);
  /* #74: output[1][15] = @16 */
  if (res[1]) casadi_copy(w16, 135, res[1]+1620);
  /* #75: output[1][16] = @17 */
  if (res[1]) casadi_copy(w17, 135, res[1]+1755);
  /* #76: output[1][17] = @18 */
  if (res[1]) casadi_copy(w18, 135, res[1]+1890);
  /* #77: output[1][18] = @19 */
  if (res[1]) casadi_copy(w19, 135, res[1]+2025);
  /* #78: output[1][19] = @20 */
  if (res[1]) casadi_copy(w20, 135, res[1]+2160);
  /* #79: output[1][20] = @21 */
  if (res[1]) casadi_copy(w21, 135, res[1]+2295);
  /* #80: output[1][21] = @22 */
  if (res[1]) casadi_copy(w22, 135, res[1]+2430);
  /* #81: output[1][22] = @23 */
  if (res[1]) casadi_copy(w23, 135, res[1]+2565);
  /* #82: output[1][23] = @24 */
  if (res[1]) casadi_copy(w24, 135, res[1]+2700);
  /* #83: output[1][24] = @25 */
  if (res[1]) casadi_copy(w25, 135, res[1]+2835);
  /* #84: output[1][25] = @26 */
  if (res[1]) casadi_copy(w26, 135, res[1]+2970);
  /* #85: output[1][26] = @27 */
  if (res[1]) casadi_copy(w27, 135, res[1]+3105);
  /* #86: output[1][27] = @28 */
  if (res[1]) casadi_copy(w28, 135, res[1]+3240);
  /* #87: output[1][28] = @29 */
  if (res[1]) casadi_copy(w29, 135, res[1]+3375);
  /* #88: output[1][29] = @30 */
  if (res[1]) casadi_copy(w30, 135, res[1]+3510);
  /* #89: output[1][30] = @31 */
  if (res[1]) casadi_copy(w31, 135, res[1]+3645);
  /* #90: output[1][31] = @32 */
  if (res[1]) casadi_copy(w32, 135, res[1]+3780);
  /* #91: output[1][32] = @33 */
  if (res[1]) casadi_copy(w33, 135, res[1]+3915);
  /* #92: output[1][33] = @34 */
  if (res[1]) casadi_copy(w34, 135, res[1]+4050);
  /* #93: output[1][34] = @35 */
  if (res[1]) casadi_copy(w35, 135, res[1]+4185);
  /* #94: output[1][35] = @36 */
  if (res[1]) casadi_copy(w36, 135, res[1]+4320);
  /* #95: output[1][36] = @37 */
  if (res[1]) casadi_copy(w37, 135, res[1]+4455);
  /* #96: output[1][37] = @38 */
  if (res[1]) casadi_copy(w38, 135, res[1]+4590);
  /* #97: output[1][38] = @39 */
  if (res[1]) casadi_copy(w39, 135, res[1]+4725);
  /* #98: output[1][39] = @40 */
  if (res[1]) casadi_copy(w40, 135, res[1]+4860);
  /* #99: output[1][40] = @41 */
  if (res[1]) casadi_copy(w41, 135, res[1]+4995);
  /* #100: output[1][41] = @42 */
  if (res[1]) casadi_copy(w42, 135, res[1]+5130);
  /* #101: output[1][42] = @43 */
  if (res[1]) casadi_copy(w43, 135, res[1]+5265);
  /* #102: output[1][43] = @44 */
  if (res[1]) casadi_copy(w44, 135, res[1]+5400);
  /* #103: output[1][44] = @45 */
  if (res[1]) casadi_copy(w45, 135, res[1]+5535);
  /* #104: output[1][45] = @46 */
  if (res[1]) casadi_copy(w46, 135, res[1]+5670);
  /* #105: output[1][46] = @47 */
  if (res[1]) casadi_copy(w47, 135, res[1]+5805);
  /* #106: output[1][47] = @48 */
  if (res[1]) casadi_copy(w48, 135, res[1]+5940);
  /* #107: output[1][48] = @49 */
  if (res[1]) casadi_copy(w49, 135, res[1]+6075);
  /* #108: output[1][49] = @50 */
  if (res[1]) casadi_copy(w50, 135, res[1]+6210);
  /* #109: output[1][50] = @51 */
  if (res[1]) casadi_copy(w51, 135, res[1]+6345);
  /* #110: output[1][51] = @52 */
  if (res[1]) casadi_copy(w52, 135, res[1]+6480);
  /* #111: output[1][52] = @53 */
  if (res[1]) casadi_copy(w53, 135, res[1]+6615);
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_zhai_20(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f27(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int chunk_zhai_20_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void chunk_zhai_20_release(int mem) {
}

CASADI_SYMBOL_EXPORT void chunk_zhai_20_incref(void) {
}

CASADI_SYMBOL_EXPORT void chunk_zhai_20_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int chunk_zhai_20_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int chunk_zhai_20_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real chunk_zhai_20_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* chunk_zhai_20_name_in(casadi_int i) {
  switch (i) {
    case 0: return "carry";
    case 1: return "dt";
    case 2: return "parameters";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* chunk_zhai_20_name_out(casadi_int i) {
  switch (i) {
    case 0: return "carry_end";
    case 1: return "samples";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* chunk_zhai_20_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s5;
    case 1: return casadi_s0;
    case 2: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* chunk_zhai_20_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s5;
    case 1: return casadi_s6;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int chunk_zhai_20_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 25;
  if (sz_res) *sz_res = 10;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 7946;
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_zhai_20_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 25*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 10*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 7946*sizeof(casadi_real);
  return 0;
}

/* steps_zhai_2:(carry[31],dt,parameters[65])->(carry_next[31]) */
static int casadi_f35(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+329, w1, *w3=w+360;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = step_zhai(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #5: output[0][0] = @0 */
  casadi_copy(w0, 31, res[0]);
  return 0;
}

/* steps_zhai_4:(carry[31],dt,parameters[65])->(carry_next[31]) */
static int casadi_f36(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+457, w1, *w3=w+488;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = step_zhai(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_zhai_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f35(arg1, res1, iw, w, 0)) return 1;
  /* #6: output[0][0] = @3 */
  casadi_copy(w3, 31, res[0]);
  return 0;
}

/* steps_zhai_8:(carry[31],dt,parameters[65])->(carry_next[31]) */
static int casadi_f37(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+585, w1, *w3=w+616;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = step_zhai(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_zhai_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f35(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_zhai_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f36(arg1, res1, iw, w, 0)) return 1;
  /* #7: output[0][0] = @0 */
  casadi_copy(w0, 31, res[0]);
  return 0;
}

/* steps_zhai_16:(carry[31],dt,parameters[65])->(carry_next[31]) */
static int casadi_f38(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+713, w1, *w3=w+744;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = step_zhai(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_zhai_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f35(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_zhai_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f36(arg1, res1, iw, w, 0)) return 1;
  /* #7: @3 = steps_zhai_8(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f37(arg1, res1, iw, w, 0)) return 1;
  /* #8: output[0][0] = @3 */
  casadi_copy(w3, 31, res[0]);
  return 0;
}

/* steps_zhai_50:(carry[31],dt,parameters[65])->(carry_next[31]) */
static int casadi_f34(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+841, w1, *w3=w+872;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = step_zhai(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_zhai_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f35(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_zhai_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f36(arg1, res1, iw, w, 0)) return 1;
  /* #7: @3 = steps_zhai_8(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f37(arg1, res1, iw, w, 0)) return 1;
  /* #8: @0 = steps_zhai_16(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f38(arg1, res1, iw, w, 0)) return 1;
  /* #9: @3 = steps_zhai_16(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f38(arg1, res1, iw, w, 0)) return 1;
  /* #10: @0 = steps_zhai_2(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f35(arg1, res1, iw, w, 0)) return 1;
  /* #11: output[0][0] = @0 */
  casadi_copy(w0, 31, res[0]);
  return 0;
}

/* sample_zhai_50:(carry[31],dt,parameters[65])->(carry_next[31],row[135]) */
static int casadi_f39(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *rr, w1, *w3=w+969, w4, *w5=w+1000, *w6=w+1010, *w7=w+1020;
  const casadi_real **arg1=arg+3, *cs, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = steps_zhai_50(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f34(arg1, res1, iw, w, 0)) return 1;
  /* #4: output[0][0] = @3 */
  casadi_copy(w3, 31, res[0]);
  /* #5: @4 = @3[30] */
  for (rr=(&w4), cs=w3+30; cs!=w3+31; cs+=1) *rr++ = *cs;
  /* #6: @4 = (@4*@1) */
  w4 *= w1;
  /* #7: output[1][0] = @4 */
  if (res[1]) res[1][0] = w4;
  /* #8: @5 = @3[:10] */
  for (rr=w5, cs=w3+0; cs!=w3+10; cs+=1) *rr++ = *cs;
  /* #9: output[1][1] = @5 */
  if (res[1]) casadi_copy(w5, 10, res[1]+1);
  /* #10: @6 = @3[10:20] */
  for (rr=w6, cs=w3+10; cs!=w3+20; cs+=1) *rr++ = *cs;
  /* #11: output[1][2] = @6 */
  if (res[1]) casadi_copy(w6, 10, res[1]+11);
  /* #12: @7 = outputs(@5, @6, @4, @2) */
  arg1[0]=w5;
  arg1[1]=w6;
  arg1[2]=(&w4);
  arg1[3]=wr2;
  res1[0]=w7;
  if (casadi_f10(arg1, res1, iw, w, 0)) return 1;
  /* #13: output[1][3] = @7 */
  if (res[1]) casadi_copy(w7, 114, res[1]+21);
  return 0;
}

/* chunk_zhai_50:(carry[31],dt,parameters[65])->(carry_end[31],samples[135x50]) */
static int casadi_f33(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *rr, *w00=w+1232, w01, *w03=w+1263, *w04=w+1294, *w05=w+1429, *w06=w+1460, *w07=w+1595, *w08=w+1730, *w09=w+1865, *w10=w+2000;
  casadi_real *w11=w+2135, *w12=w+2270, *w13=w+2405, *w14=w+2540, *w15=w+2675, *w16=w+2810, *w17=w+2945, *w18=w+3080, *w19=w+3215, *w20=w+3350, *w21=w+3485, *w22=w+3620;
  casadi_real *w23=w+3755, *w24=w+3890, *w25=w+4025, *w26=w+4160, *w27=w+4295, *w28=w+4430, *w29=w+4565, *w30=w+4700, *w31=w+4835, *w32=w+4970, *w33=w+5105, *w34=w+5240;
  casadi_real *w35=w+5375, *w36=w+5510, *w37=w+5645, *w38=w+5780, *w39=w+5915, *w40=w+6050, *w41=w+6185, *w42=w+6320, *w43=w+6455, *w44=w+6590, *w45=w+6725, *w46=w+6860;
  casadi_real *w47=w+6995, *w48=w+7130, *w49=w+7265, *w50=w+7400, *w51=w+7535, *w52=w+7670, *w53=w+7805, w54, *w55=w+7940, *w56=w+7950, *w57=w+7960;
  const casadi_real **arg1=arg+3, *cs, *wr00, *wr02;
  /* #0: @0 = input[0][0] */
  wr00 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w01 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr02 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = steps_zhai_50(@0, @1, @2) */
  arg1[0]=wr00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  if (casadi_f34(arg1, res1, iw, w, 0)) return 1;
  /* #4: {@0, @4} = sample_zhai_50(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w04;
  if (casadi_f39(arg1, res1, iw, w, 0)) return 1;
  /* #5: {@5, @6} = sample_zhai_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w06;
  if (casadi_f39(arg1, res1, iw, w, 0)) return 1;
  /* #6: {@0, @7} = sample_zhai_50(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w07;
  if (casadi_f39(arg1, res1, iw, w, 0)) return 1;
  /* #7: {@5, @8} = sample_zhai_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w08;
  if (casadi_f39(arg1, res1, iw, w, 0)) return 1;
  /* #8: {@0, @9} = sample_zhai_50(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w09;
  if (casadi_f39(arg1, res1, iw, w, 0)) return 1;
  /* #9: {@5, @10} = sample_zhai_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w10;
  if (casadi_f39(arg1, res1, iw, w, 0)) return 1;
  /* #10: {@0, @11} = sample_zhai_50(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w11;
  if (casadi_f39(arg1, res1, iw, w, 0)) return 1;
  /* #11: {@5, @12} = sample_zhai_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w12;
  if (casadi_f39(arg1, res1, iw, w, 0)) return 1;
  /* #12: {@0, @13} = sample_zhai_50(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w13;
  if (casadi_f39(arg1, res1, iw, w, 0)) return 1;
  /* #13: {@5, @14} = sample_zhai_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w14;
  if (casadi_f39(arg1, res1, iw, w, 0)) return 1;
  /* #14: {@0, @15} = sample_zhai_50(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w15;
  if (casadi_f39(arg1, res1, iw, w, 0)) return 1;
  /* #15: {@5, @16} = sample_zhai_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w16;
  if (casadi_f39(arg1, res1, iw, w, 0)) return 1;
  /* #16: {@0, @17} = sample_zhai_50(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w17;
  if (casadi_f39(arg1, res1, iw, w, 0)) return 1;
  /* #17: {@5, @18} = sample_zhai_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w18;
  if (casadi_f39(arg1, res1, iw, w, 0)) return 1;
  /* #18: {@0, @19} = sample_zhai_50(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w19;
  if (casadi_f39(arg1, res1, iw, w, 0)) return 1;
  /* #19: {@5, @20} = sample_zhai_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w20;
  if (casadi_f39(arg1, res1, iw, w, 0)) return 1;
  /* #20: {@0, @21} = sample_zhai_50(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w21;
  if (casadi_f39(arg1, res1, iw, w, 0)) return 1;
  /* #21: {@5, @22} = sample_zhai_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w22;
  if (casadi_f39(arg1, res1, iw, w, 0)) return 1;
  /* #22: {@0, @23} = sample_zhai_50(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w23;
  if (casadi_f39(arg1, res1, iw, w, 0)) return 1;
  /* #23: {@5, @24} = sample_zhai_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w24;
  if (casadi_f39(arg1, res1, iw, w, 0)) return 1;
  /* #24: {@0, @25} = sample_zhai_50(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w25;
  if (casadi_f39(arg1, res1, iw, w, 0)) return 1;
  /* #25: {@5, @26} = sample_zhai_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w26;
  if (casadi_f39(arg1, res1, iw, w, 0)) return 1;
  /* #26: {@0, @27} = sample_zhai_50(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w27;
  if (casadi_f39(arg1, res1, iw, w, 0)) return 1;
  /* #27: {@5, @28} = sample_zhai_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w28;
  if (casadi_f39(arg1, res1, iw, w, 0)) return 1;
  /* #28: {@0, @29} = sample_zhai_50(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w29;
  if (casadi_f39(arg1, res1, iw, w, 0)) return 1;
  /* #29: {@5, @30} = sample_zhai_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w30;
  if (casadi_f39(arg1, res1, iw, w, 0)) return 1;
  /* #30: {@0, @31} = sample_zhai_50(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w31;
  if (casadi_f39(arg1, res1, iw, w, 0)) return 1;
  /* #31: {@5, @32} = sample_zhai_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w32;
  if (casadi_f39(arg1, res1, iw, w, 0)) return 1;
  /* #32: {@0, @33} = sample_zhai_50(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w33;
  if (casadi_f39(arg1, res1, iw, w, 0)) return 1;
  /* #33: {@5, @34} = sample_zhai_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w34;
  if (casadi_f39(arg1, res1, iw, w, 0)) return 1;
  /* #34: {@0, @35} = sample_zhai_50(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w35;
  if (casadi_f39(arg1, res1, iw, w, 0)) return 1;
  /* #35: {@5, @36} = sample_zhai_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w36;
  if (casadi_f39(arg1, res1, iw, w, 0)) return 1;
  /* #36: {@0, @37} = sample_zhai_50(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w37;
  if (casadi_f39(arg1, res1, iw, w, 0)) return 1;
  /* #37: {@5, @38} = sample_zhai_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w38;
  if (casadi_f39(arg1, res1, iw, w, 0)) return 1;
  /* #38: {@0, @39} = sample_zhai_50(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w39;
  if (casadi_f39(arg1, res1, iw, w, 0)) return 1;
  /* #39: {@5, @40} = sample_zhai_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w40;
  if (casadi_f39(arg1, res1, iw, w, 0)) return 1;
  /* #40: {@0, @41} = sample_zhai_50(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w41;
  if (casadi_f39(arg1, res1, iw, w, 0)) return 1;
  /* #41: {@5, @42} = sample_zhai_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w42;
  if (casadi_f39(arg1, res1, iw, w, 0)) return 1;
  /* #42: {@0, @43} = sample_zhai_50(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w43;
  if (casadi_f39(arg1, res1, iw, w, 0)) return 1;
  /* #43: {@5, @44} = sample_zhai_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w44;
  if (casadi_f39(arg1, res1, iw, w, 0)) return 1;
  /* #44: {@0, @45} = sample_zhai_50(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w45;
  if (casadi_f39(arg1, res1, iw, w, 0)) return 1;
  /* #45: {@5, @46} = sample_zhai_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w46;
  if (casadi_f39(arg1, res1, iw, w, 0)) return 1;
  /* #46: {@0, @47} = sample_zhai_50(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w47;
  if (casadi_f39(arg1, res1, iw, w, 0)) return 1;
  /* #47: {@5, @48} = sample_zhai_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w48;
  if (casadi_f39(arg1, res1, iw, w, 0)) return 1;
  /* #48: {@0, @49} = sample_zhai_50(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w49;
  if (casadi_f39(arg1, res1, iw, w, 0)) return 1;
  /* #49: {@5, @50} = sample_zhai_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w50;
  if (casadi_f39(arg1, res1, iw, w, 0)) return 1;
  /* #50: {@0, @51} = sample_zhai_50(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w51;
  if (casadi_f39(arg1, res1, iw, w, 0)) return 1;
  /* #51: {@5, @52} = sample_zhai_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w52;
  if (casadi_f39(arg1, res1, iw, w, 0)) return 1;
  /* #52: {@0, @53} = sample_zhai_50(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w53;
  if (casadi_f39(arg1, res1, iw, w, 0)) return 1;
  /* #53: output[0][0] = @0 */
  casadi_copy(w00, 31, res[0]);
  /* #54: @54 = @3[30] */
  for (rr=(&w54), cs=w03+30; cs!=w03+31; cs+=1) *rr++ = *cs;
  /* #55: @54 = (@54*@1) */
  w54 *= w01;
  /* #56: output[1][0] = @54 */
  if (res[1]) res[1][0] = w54;
  /* #57: @55 = @3[:10] */
  for (rr=w55, cs=w03+0; cs!=w03+10; cs+=1) *rr++ = *cs;
  /* #58: output[1][1] = @55 */
  if (res[1]) casadi_copy(w55, 10, res[1]+1);
  /* #59: @56 = @3[10:20] */
  for (rr=w56, cs=w03+10; cs!=w03+20; cs+=1) *rr++ = *cs;
  /* #60: output[1][2] = @56 */
  if (res[1]) casadi_copy(w56, 10, res[1]+11);
  /* #61: @57 = outputs(@55, @56, @54, @2) */
  arg1[0]=w55;
  arg1[1]=w56;
  arg1[2]=(&w54);
  arg1[3]=wr02;
  res1[0]=w57;
  if (casadi_f10(arg1, res1, iw, w, 0)) return 1;
  /* #62: output[1][3] = @57 */
  if (res[1]) casadi_copy(w57, 114, res[1]+21);
  /* #63: output[1][4] = @4 */
  if (res[1]) casadi_copy(w04, 135, res[1]+135);
  /* #64: output[1][5] = @6 */
  if (res[1]) casadi_copy(w06, 135, res[1]+270);
  /* #65: output[1][6] = @7 */
  if (res[1]) casadi_copy(w07, 135, res[1]+405);
  /* #66: output[1][7] = @8 */
  if (res[1]) casadi_copy(w08, 135, res[1]+540);
  /* #67: output[1][8] = @9 */
  if (res[1]) casadi_copy(w09, 135, res[1]+675);
  /* #68: output[1][9] = @10 */
  if (res[1]) casadi_copy(w10, 135, res[1]+810);
  /* #69: output[1][10] = @11 */
  if (res[1]) casadi_copy(w11, 135, res[1]+945);
  /* #70: output[1][11] = @12 */
  if (res[1]) casadi_copy(w12, 135, res[1]+1080);
  /* #71: output[1][12] = @13 */
  if (res[1]) casadi_copy(w13, 135, res[1]+1215);
  /* #72: output[1][13] = @14 */
  if (res[1]) casadi_copy(w14, 135, res[1]+1350);
  /* #73: output[1][14] = @15 */
  if (res[1]) casadi_copy(w15, 135, res[1]+1485);
  /* #74: output[1][15] = @16 */
  if (res[1]) casadi_copy(w16, 135, res[1]+1620);
  /* #75: output[1][16] = @17 */
  if (res[1]) casadi_copy(w17, 135, res[1]+1755);
  /* #76: output[1][17] = @18 */
  if (res[1]) casadi_copy(w18, 135, res[1]+1890);
  /* #77: output[1][18] = @19 */
  if (res[1]) casadi_copy(w19, 135, res[1]+2025);
  /* #78: output[1][19] = @20 */
  if (res[1]) casadi_copy(w20, 135, res[1]+2160);
  /* #79: output[1][20] = @21 */
  if (res[1]) casadi_copy(w21, 135, res[1]+2295);
  /* #80: output[1][21] = @22 */
  if (res[1]) casadi_copy(w22, 135, res[1]+2430);
  /* #81: output[1][22] = @23 */
  if (res[1]) casadi_copy(w23, 135, res[1]+2565);
  /* #82: output[1][23] = @24 */
  if (res[1]) casadi_copy(w24, 135, res[1]+2700);
  /* #83: output[1][24] = @25 */
  if (res[1]) casadi_copy(w25, 135, res[1]+2835);
  /* #84: output[1][25] = @26 */
  if (res[1]) casadi_copy(w26, 135, res[1]+2970);
  /* #85: output[1][26] = @27 */
  if (res[1]) casadi_copy(w27, 135, res[1]+3105);
  /* #86: output[1][27] = @28 */
  if (res[1]) casadi_copy(w28, 135, res[1]+3240);
  /* #87: output[1][28] = @29 */
  if (res[1]) casadi_copy(w29, 135, res[1]+3375);
  /* #88: output[1][29] = @30 */
  if (res[1]) casadi_copy(w30, 135, res[1]+3510);
  /* #89: output[1][30] = @31 */
  if (res[1]) casadi_copy(w31, 135, res[1]+3645);
  /* #90: output[1][31] = @32 */
  if (res[1]) casadi_copy(w32, 135, res[1]+3780);
  /* #91: output[1][32] = @33 */
  if (res[1]) casadi_copy(w33, 135, res[1]+3915);
  /* #92: output[1][33] = @34 */
  if (res[1]) casadi_copy(w34, 135, res[1]+4050);
  /* #93: output[1][34] = @35 */
  if (res[1]) casadi_copy(w35, 135, res[1]+4185);
  /* #94: output[1][35] = @36 */
  if (res[1]) casadi_copy(w36, 135, res[1]+4320);
  /* #95: output[1][36] = @37 */
  if (res[1]) casadi_copy(w37, 135, res[1]+4455);
  /* #96: output[1][37] = @38 */
  if (res[1]) casadi_copy(w38, 135, res[1]+4590);
  /* #97: output[1][38] = @39 */
  if (res[1]) casadi_copy(w39, 135, res[1]+4725);
  /* #98: output[1][39] = @40 */
  if (res[1]) casadi_copy(w40, 135, res[1]+4860);
  /* #99: output[1][40] = @41 */
  if (res[1]) casadi_copy(w41, 135, res[1]+4995);
  /* #100: output[1][41] = @42 */
  if (res[1]) casadi_copy(w42, 135, res[1]+5130);
  /* #101: output[1][42] = @43 */
  if (res[1]) casadi_copy(w43, 135, res[1]+5265);
  /* #102: output[1][43] = @44 */
  if (res[1]) casadi_copy(w44, 135, res[1]+5400);
  /* #103: output[1][44] = @45 */
  if (res[1]) casadi_copy(w45, 135, res[1]+5535);
  /* #104: output[1][45] = @46 */
  if (res[1]) casadi_copy(w46, 135, res[1]+5670);
  /* #105: output[1][46] = @47 */
  if (res[1]) casadi_copy(w47, 135, res[1]+5805);
  /* #106: output[1][47] = @48 */
  if (res[1]) casadi_copy(w48, 135, res[1]+5940);
  /* #107: output[1][48] = @49 */
  if (res[1]) casadi_copy(w49, 135, res[1]+6075);
  /* #108: output[1][49] = @50 */
  if (res[1]) casadi_copy(w50, 135, res[1]+6210);
  /* #109: output[1][50] = @51 */
  if (res[1]) casadi_copy(w51, 135, res[1]+6345);
  /* #110: output[1][51] = @52 */
  if (res[1]) casadi_copy(w52, 135, res[1]+6480);
  /* #111: output[1][52] = @53 */
  if (res[1]) casadi_copy(w53, 135, res[1]+6615);
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_zhai_50(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f33(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int chunk_zhai_50_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void chunk_zhai_50_release(int mem) {
}

CASADI_SYMBOL_EXPORT void chunk_zhai_50_incref(void) {
}

CASADI_SYMBOL_EXPORT void chunk_zhai_50_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int chunk_zhai_50_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int chunk_zhai_50_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real chunk_zhai_50_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* chunk_zhai_50_name_in(casadi_int i) {
  switch (i) {
    case 0: return "carry";
    case 1: return "dt";
    case 2: return "parameters";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* chunk_zhai_50_name_out(casadi_int i) {
  switch (i) {
    case 0: return "carry_end";
    case 1: return "samples";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* chunk_zhai_50_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s5;
    case 1: return casadi_s0;
    case 2: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* chunk_zhai_50_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s5;
    case 1: return casadi_s6;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int chunk_zhai_50_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 28;
  if (sz_res) *sz_res = 11;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 8074;
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_zhai_50_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 28*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 11*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 8074*sizeof(casadi_real);
  return 0;
}

/* steps_zhai_2:(carry[31],dt,parameters[65])->(carry_next[31]) */
static int casadi_f42(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+329, w1, *w3=w+360;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = step_zhai(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #5: output[0][0] = @0 */
  casadi_copy(w0, 31, res[0]);
  return 0;
}

/* steps_zhai_4:(carry[31],dt,parameters[65])->(carry_next[31]) */
static int casadi_f43(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+457, w1, *w3=w+488;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = step_zhai(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_zhai_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f42(arg1, res1, iw, w, 0)) return 1;
  /* #6: output[0][0] = @3 */
  casadi_copy(w3, 31, res[0]);
  return 0;
}

/* steps_zhai_8:(carry[31],dt,parameters[65])->(carry_next[31]) */
static int casadi_f44(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+585, w1, *w3=w+616;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = step_zhai(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_zhai_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f42(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_zhai_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f43(arg1, res1, iw, w, 0)) return 1;
  /* #7: output[0][0] = @0 */
  casadi_copy(w0, 31, res[0]);
  return 0;
}

/* steps_zhai_16:(carry[31],dt,parameters[65])->(carry_next[31]) */
static int casadi_f45(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+713, w1, *w3=w+744;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = step_zhai(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_zhai_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f42(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_zhai_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f43(arg1, res1, iw, w, 0)) return 1;
  /* #7: @3 = steps_zhai_8(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f44(arg1, res1, iw, w, 0)) return 1;
  /* #8: output[0][0] = @3 */
  casadi_copy(w3, 31, res[0]);
  return 0;
}

/* steps_zhai_32:(carry[31],dt,parameters[65])->(carry_next[31]) */
static int casadi_f46(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+841, w1, *w3=w+872;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = step_zhai(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_zhai_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f42(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_zhai_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f43(arg1, res1, iw, w, 0)) return 1;
  /* #7: @3 = steps_zhai_8(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f44(arg1, res1, iw, w, 0)) return 1;
  /* #8: @0 = steps_zhai_16(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f45(arg1, res1, iw, w, 0)) return 1;
  /* #9: output[0][0] = @0 */
  casadi_copy(w0, 31, res[0]);
  return 0;
}

/* steps_zhai_100:(carry[31],dt,parameters[65])->(carry_next[31]) */
static int casadi_f41(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+969, w1, *w3=w+1000;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = step_zhai(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_zhai_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f42(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_zhai_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f43(arg1, res1, iw, w, 0)) return 1;
  /* #7: @3 = steps_zhai_8(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f44(arg1, res1, iw, w, 0)) return 1;
  /* #8: @0 = steps_zhai_16(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f45(arg1, res1, iw, w, 0)) return 1;
  /* #9: @3 = steps_zhai_32(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f46(arg1, res1, iw, w, 0)) return 1;
  /* #10: @0 = steps_zhai_32(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f46(arg1, res1, iw, w, 0)) return 1;
  /* #11: @3 = steps_zhai_4(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f43(arg1, res1, iw, w, 0)) return 1;
  /* #12: output[0][0] = @3 */
  casadi_copy(w3, 31, res[0]);
  return 0;
}

/* sample_zhai_100:(carry[31],dt,parameters[65])->(carry_next[31],row[135]) */
static int casadi_f47(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *rr, w1, *w3=w+1097, w4, *w5=w+1128, *w6=w+1138, *w7=w+1148;
  const casadi_real **arg1=arg+3, *cs, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = steps_zhai_100(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f41(arg1, res1, iw, w, 0)) return 1;
  /* #4: output[0][0] = @3 */
  casadi_copy(w3, 31, res[0]);
  /* #5: @4 = @3[30] */
  for (rr=(&w4), cs=w3+30; cs!=w3+31; cs+=1) *rr++ = *cs;
  /* #6: @4 = (@4*@1) */
  w4 *= w1;
  /* #7: output[1][0] = @4 */
  if (res[1]) res[1][0] = w4;
  /* #8: @5 = @3[:10] */
  for (rr=w5, cs=w3+0; cs!=w3+10; cs+=1) *rr++ = *cs;
  /* #9: output[1][1] = @5 */
  if (res[1]) casadi_copy(w5, 10, res[1]+1);
  /* #10: @6 = @3[10:20] */
  for (rr=w6, cs=w3+10; cs!=w3+20; cs+=1) *rr++ = *cs;
  /* #11: output[1][2] = @6 */
  if (res[1]) casadi_copy(w6, 10, res[1]+11);
  /* #12: @7 = outputs(@5, @6, @4, @2) */
  arg1[0]=w5;
  arg1[1]=w6;
  arg1[2]=(&w4);
  arg1[3]=wr2;
  res1[0]=w7;
  if (casadi_f10(arg1, res1, iw, w, 0)) return 1;
  /* #13: output[1][3] = @7 */
  if (res[1]) casadi_copy(w7, 114, res[1]+21);
  return 0;
}

/* chunk_zhai_100:(carry[31],dt,parameters[65])->(carry_end[31],samples[135x50]) */
static int casadi_f40(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *rr, *w00=w+1360, w01, *w03=w+1391, *w04=w+1422, *w05=w+1557, *w06=w+1588, *w07=w+1723, *w08=w+1858, *w09=w+1993, *w10=w+2128;
  casadi_real *w11=w+2263, *w12=w+2398, *w13=w+2533, *w14=w+2668, *w15=w+2803, *w16=w+2938, *w17=w+3073, *w18=w+3208, *w19=w+3343, *w20=w+3478, *w21=w+3613, *w22=w+3748;
  casadi_real *w23=w+3883, *w24=w+4018, *w25=w+4153, *w26=w+4288, *w27=w+4423, *w28=w+4558, *w29=w+4693, *w30=w+4828, *w31=w+4963, *w32=w+5098, *w33=w+5233, *w34=w+5368;
  casadi_real *w35=w+5503, *w36=w+5638, *w37=w+5773, *w38=w+5908, *w39=w+6043, *w40=w+6178, *w41=w+6313, *w42=w+6448, *w43=w+6583, *w44=w+6718, *w45=w+6853, *w46=w+6988;
  casadi_real *w47=w+7123, *w48=w+7258, *w49=w+7393, *w50=w+7528, *w51=w+7663, *w52=w+7798, *w53=w+7933, w54, *w55=w+8068, *w56=w+8078, *w57=w+8088;
  const casadi_real **arg1=arg+3, *cs, *wr00, *wr02;
  /* #0: @0 = input[0][0] */
  wr00 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w01 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr02 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = steps_zhai_100(@0, @1, @2) */
  arg1[0]=wr00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  if (casadi_f41(arg1, res1, iw, w, 0)) return 1;
  /* #4: {@0, @4} = sample_zhai_100(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w04;
  if (casadi_f47(arg1, res1, iw, w, 0)) return 1;
  /* #5: {@5, @6} = sample_zhai_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w06;
  if (casadi_f47(arg1, res1, iw, w, 0)) return 1;
  /* #6: {@0, @7} = sample_zhai_100(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w07;
  if (casadi_f47(arg1, res1, iw, w, 0)) return 1;
  /* #7: {@5, @8} = sample_zhai_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w08;
  if (casadi_f47(arg1, res1, iw, w, 0)) return 1;
  /* #8: {@0, @9} = sample_zhai_100(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w09;
  if (casadi_f47(arg1, res1, iw, w, 0)) return 1;
  /* #9: {@5, @10} = sample_zhai_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w10;
  if (casadi_f47(arg1, res1, iw, w, 0)) return 1;
  /* #10: {@0, @11} = sample_zhai_100(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w11;
  if (casadi_f47(arg1, res1, iw, w, 0)) return 1;
  /* #11: {@5, @12} = sample_zhai_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w12;
  if (casadi_f47(arg1, res1, iw, w, 0)) return 1;
  /* #12: {@0, @13} = sample_zhai_100(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w13;
  if (casadi_f47(arg1, res1, iw, w, 0)) return 1;
  /* #13: {@5, @14} = sample_zhai_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w14;
  if (casadi_f47(arg1, res1, iw, w, 0)) return 1;
  /* #14: {@0, @15} = sample_zhai_100(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w15;
  if (casadi_f47(arg1, res1, iw, w, 0)) return 1;
  /* #15: {@5, @16} = sample_zhai_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w16;
  if (casadi_f47(arg1, res1, iw, w, 0)) return 1;
  /* #16: {@0, @17} = sample_zhai_100(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w17;
  if (casadi_f47(arg1, res1, iw, w, 0)) return 1;
  /* #17: {@5, @18} = sample_zhai_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w18;
  if (casadi_f47(arg1, res1, iw, w, 0)) return 1;
  /* #18: {@0, @19} = sample_zhai_100(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w19;
  if (casadi_f47(arg1, res1, iw, w, 0)) return 1;
  /* #19: {@5, @20} = sample_zhai_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w20;
  if (casadi_f47(arg1, res1, iw, w, 0)) return 1;
  /* #20: {@0, @21} = sample_zhai_100(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w21;
  if (casadi_f47(arg1, res1, iw, w, 0)) return 1;
  /* #21: {@5, @22} = sample_zhai_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w22;
  if (casadi_f47(arg1, res1, iw, w, 0)) return 1;
  /* #22: {@0, @23} = sample_zhai_100(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w23;
  if (casadi_f47(arg1, res1, iw, w, 0)) return 1;
  /* #23: {@5, @24} = sample_zhai_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w24;
  if (casadi_f47(arg1, res1, iw, w, 0)) return 1;
  /* #24: {@0, @25} = sample_zhai_100(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w25;
  if (casadi_f47(arg1, res1, iw, w, 0)) return 1;
  /* #25: {@5, @26} = sample_zhai_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w26;
  if (casadi_f47(arg1, res1, iw, w, 0)) return 1;
  /* #26: {@0, @27} = sample_zhai_100(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w27;
  if (casadi_f47(arg1, res1, iw, w, 0)) return 1;
  /* #27: {@5, @28} = sample_zhai_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w28;
  if (casadi_f47(arg1, res1, iw, w, 0)) return 1;
  /* #28: {@0, @29} = sample_zhai_100(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w29;
  if (casadi_f47(arg1, res1, iw, w, 0)) return 1;
  /* #29: {@5, @30} = sample_zhai_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w30;
  if (casadi_f47(arg1, res1, iw, w, 0)) return 1;
  /* #30: {@0, @31} = sample_zhai_100(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w31;
  if (casadi_f47(arg1, res1, iw, w, 0)) return 1;
  /* #31: {@5, @32} = sample_zhai_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w32;
  if (casadi_f47(arg1, res1, iw, w, 0)) return 1;
  /* #32: {@0, @33} = sample_zhai_100(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w33;
  if (casadi_f47(arg1, res1, iw, w, 0)) return 1;
  /* #33: {@5, @34} = sample_zhai_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w34;
  if (casadi_f47(arg1, res1, iw, w, 0)) return 1;
  /* #34: {@0, @35} = sample_zhai_100(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w35;
  if (casadi_f47(arg1, res1, iw, w, 0)) return 1;
  /* #35: {@5, @36} = sample_zhai_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w36;
  if (casadi_f47(arg1, res1, iw, w, 0)) return 1;
  /* #36: {@0, @37} = sample_zhai_100(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w37;
  if (casadi_f47(arg1, res1, iw, w, 0)) return 1;
  /* #37: {@5, @38} = sample_zhai_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w38;
  if (casadi_f47(arg1, res1, iw, w, 0)) return 1;
  /* #38: {@0, @39} = sample_zhai_100(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w39;
  if (casadi_f47(arg1, res1, iw, w, 0)) return 1;
  /* #39: {@5, @40} = sample_zhai_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w40;
  if (casadi_f47(arg1, res1, iw, w, 0)) return 1;
  /* #40: {@0, @41} = sample_zhai_100(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w41;
  if (casadi_f47(arg1, res1, iw, w, 0)) return 1;
  /* #41: {@5, @42} = sample_zhai_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w42;
  if (casadi_f47(arg1, res1, iw, w, 0)) return 1;
  /* #42: {@0, @43} = sample_zhai_100(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w43;
  if (casadi_f47(arg1, res1, iw, w, 0)) return 1;
  /* #43: {@5, @44} = sample_zhai_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w44;
  if (casadi_f47(arg1, res1, iw, w, 0)) return 1;
  /* #44: {@0, @45} = sample_zhai_100(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w45;
  if (casadi_f47(arg1, res1, iw, w, 0)) return 1;
  /* #45: {@5, @46} = sample_zhai_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w46;
  if (casadi_f47(arg1, res1, iw, w, 0)) return 1;
  /* #46: {@0, @47} = sample_zhai_100(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w47;
  if (casadi_f47(arg1, res1, iw, w, 0)) return 1;
  /* #47: {@5, @48} = sample_zhai_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w48;
  if (casadi_f47(arg1, res1, iw, w, 0)) return 1;
  /* #48: {@0, @49} = sample_zhai_100(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w49;
  if (casadi_f47(arg1, res1, iw, w, 0)) return 1;
  /* #49: {@5, @50} = sample_zhai_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w50;
  if (casadi_f47(arg1, res1, iw, w, 0)) return 1;
  /* #50: {@0, @51} = sample_zhai_100(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w51;
  if (casadi_f47(arg1, res1, iw, w, 0)) return 1;
  /* #51: {@5, @52} = sample_zhai_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w52;
  if (casadi_f47(arg1, res1, iw, w, 0)) return 1;
  /* #52: {@0, @53} = sample_zhai_100(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w53;
  if (casadi_f47(arg1, res1, iw, w, 0)) return 1;
  /* #53: output[0][0] = @0 */
  casadi_copy(w00, 31, res[0]);
  /* #54: @54 = @3[30] */
  for (rr=(&w54), cs=w03+30; cs!=w03+31; cs+=1) *rr++ = *cs;
  /* #55: @54 = (@54*@1) */
  w54 *= w01;
  /* #56: output[1][0] = @54 */
  if (res[1]) res[1][0] = w54;
  /* #57: @55 = @3[:10] */
  for (rr=w55, cs=w03+0; cs!=w03+10; cs+=1) *rr++ = *cs;
  /* #58: output[1][1] = @55 */
  if (res[1]) casadi_copy(w55, 10, res[1]+1);
  /* #59: @56 = @3[10:20] */
  for (rr=w56, cs=w03+10; cs!=w03+20; cs+=1) *rr++ = *cs;
  /* #60: output[1][2] = @56 */
  if (res[1]) casadi_copy(w56, 10, res[1]+11);
  /* #61: @57 = outputs(@55, @56, @54, @2) */
  arg1[0]=w55;
  arg1[1]=w56;
  arg1[2]=(&w54);
  arg1[3]=wr02;
  res1[0]=w57;
  if (casadi_f10(arg1, res1, iw, w, 0)) return 1;
  /* #62: output[1][3] = @57 */
  if (res[1]) casadi_copy(w57, 114, res[1]+21);
  /* #63: output[1][4] = @4 */
  if (res[1]) casadi_copy(w04, 135, res[1]+135);
  /* #64: output[1][5] = @6 */
  if (res[1]) casadi_copy(w06, 135, res[1]+270);
  /* #65: output[1][6] = @7 */
  if (res[1]) casadi_copy(w07, 135, res[1]+405);
  /* #66: output[1][7] = @8 */
  if (res[1]) casadi_copy(w08, 135, res[1]+540);
  /* #67: output[1][8] = @9 */
  if (res[1]) casadi_copy(w09, 135, res[1]+675);
  /* #68: output[1][9] = @10 */
  if (res[1]) casadi_copy(w10, 135, res[1]+810);
  /* #69: output[1][10] = @11 */
  if (res[1]) casadi_copy(w11, 135, res[1]+945);
  /* #70: output[1][11] = @12 */
  if (res[1]) casadi_copy(w12, 135, res[1]+1080);
  /* #71: output[1][12] = @13 */
  if (res[1]) casadi_copy(w13, 135, res[1]+1215);
  /* #72: output[1][13] = @14 */
  if (res[1]) casadi_copy(w14, 135, res[1]+1350);
  /* #73: output[1][14] = @15 */
  if (res[1]) casadi_copy(w15, 135, res[1]+1485);
  /* #74: output[1][15] = @16 */
  if (res[1]) casadi_copy(w16, 135, res[1]+1620);
  /* #75: output[1][16] = @17 */
  if (res[1]) casadi_copy(w17, 135, res[1]+1755);
  /* #76: output[1][17] = @18 */
  if (res[1]) casadi_copy(w18, 135, res[1]+1890);
  /* #77: output[1][18] = @19 */
  if (res[1]) casadi_copy(w19, 135, res[1]+2025);
  /* #78: output[1][19] = @20 */
  if (res[1]) casadi_copy(w20, 135, res[1]+2160);
  /* #79: output[1][20] = @21 */
  if (res[1]) casadi_copy(w21, 135, res[1]+2295);
  /* #80: output[1][21] = @22 */
  if (res[1]) casadi_copy(w22, 135, res[1]+2430);
  /* #81: output[1][22] = @23 */
  if (res[1]) casadi_copy(w23, 135, res[1]+2565);
  /* #82: output[1][23] = @24 */
  if (res[1]) casadi_copy(w24, 135, res[1]+2700);
  /* #83: output[1][24] = @25 */
  if (res[1]) casadi_copy(w25, 135, res[1]+2835);
  /* #84: output[1][25] = @26 */
  if (res[1]) casadi_copy(w26, 135, res[1]+2970);
  /* #85: output[1][26] = @27 */
  if (res[1]) casadi_copy(w27, 135, res[1]+3105);
  /* #86: output[1][27] = @28 */
  if (res[1]) casadi_copy(w28, 135, res[1]+3240);
  /* #87: output[1][28] = @29 */
  if (res[1]) casadi_copy(w29, 135, res[1]+3375);
  /* #88: output[1][29] = @30 */
  if (res[1]) casadi_copy(w30, 135, res[1]+3510);
  /* #89: output[1][30] = @31 */
  if (res[1]) casadi_copy(w31, 135, res[1]+3645);
  /* #90: output[1][31] = @32 */
  if (res[1]) casadi_copy(w32, 135, res[1]+3780);
  /* #91: output[1][32] = @33 */
  if (res[1]) casadi_copy(w33, 135, res[1]+3915);
  /* #92: output[1][33] = @34 */
  if (res[1]) casadi_copy(w34, 135, res[1]+4050);
  /* #93: output[1][34] = @35 */
  if (res[1]) casadi_copy(w35, 135, res[1]+4185);
  /* #94: output[1][35] = @36 */
  if (res[1]) casadi_copy(w36, 135, res[1]+4320);
  /* #95: output[1][36] = @37 */
  if (res[1]) casadi_copy(w37, 135, res[1]+4455);
  /* #96: output[1][37] = @38 */
  if (res[1]) casadi_copy(w38, 135, res[1]+4590);
  /* #97: output[1][38] = @39 */
  if (res[1]) casadi_copy(w39, 135, res[1]+4725);
  /* #98: output[1][39] = @40 */
  if (res[1]) casadi_copy(w40, 135, res[1]+4860);
  /* #99: output[1][40] = @41 */
  if (res[1]) casadi_copy(w41, 135, res[1]+4995);
  /* #100: output[1][41] = @42 */
  if (res[1]) casadi_copy(w42, 135, res[1]+5130);
  /* #101: output[1][42] = @43 */
  if (res[1]) casadi_copy(w43, 135, res[1]+5265);
  /* #102: output[1][43] = @44 */
  if (res[1]) casadi_copy(w44, 135, res[1]+5400);
  /* #103: output[1][44] = @45 */
  if (res[1]) casadi_copy(w45, 135, res[1]+5535);
  /* #104: output[1][45] = @46 */
  if (res[1]) casadi_copy(w46, 135, res[1]+5670);
  /* #105: output[1][46] = @47 */
  if (res[1]) casadi_copy(w47, 135, res[1]+5805);
  /* #106: output[1][47] = @48 */
  if (res[1]) casadi_copy(w48, 135, res[1]+5940);
  /* #107: output[1][48] = @49 */
  if (res[1]) casadi_copy(w49, 135, res[1]+6075);
  /* #108: output[1][49] = @50 */
  if (res[1]) casadi_copy(w50, 135, res[1]+6210);
  /* #109: output[1][50] = @51 */
  if (res[1]) casadi_copy(w51, 135, res[1]+6345);
  /* #110: output[1][51] = @52 */
  if (res[1]) casadi_copy(w52, 135, res[1]+6480);
  /* #111: output[1][52] = @53 */
  if (res[1]) casadi_copy(w53, 135, res[1]+6615);
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_zhai_100(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f40(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int chunk_zhai_100_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void chunk_zhai_100_release(int mem) {
}

CASADI_SYMBOL_EXPORT void chunk_zhai_100_incref(void) {
}

CASADI_SYMBOL_EXPORT void chunk_zhai_100_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int chunk_zhai_100_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int chunk_zhai_100_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real chunk_zhai_100_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* chunk_zhai_100_name_in(casadi_int i) {
  switch (i) {
    case 0: return "carry";
    case 1: return "dt";
    case 2: return "parameters";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* chunk_zhai_100_name_out(casadi_int i) {
  switch (i) {
    case 0: return "carry_end";
    case 1: return "samples";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* chunk_zhai_100_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s5;
    case 1: return casadi_s0;
    case 2: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* chunk_zhai_100_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s5;
    case 1: return casadi_s6;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int chunk_zhai_100_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 31;
  if (sz_res) *sz_res = 12;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 8202;
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_zhai_100_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 31*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 12*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 8202*sizeof(casadi_real);
  return 0;
}

/* steps_zhai_2:(carry[31],dt,parameters[65])->(carry_next[31]) */
static int casadi_f50(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+329, w1, *w3=w+360;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = step_zhai(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #5: output[0][0] = @0 */
  casadi_copy(w0, 31, res[0]);
  return 0;
}

/* steps_zhai_4:(carry[31],dt,parameters[65])->(carry_next[31]) */
static int casadi_f51(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+457, w1, *w3=w+488;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = step_zhai(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_zhai_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f50(arg1, res1, iw, w, 0)) return 1;
  /* #6: output[0][0] = @3 */
  casadi_copy(w3, 31, res[0]);
  return 0;
}

/* steps_zhai_8:(carry[31],dt,parameters[65])->(carry_next[31]) */
static int casadi_f52(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+585, w1, *w3=w+616;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = step_zhai(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_zhai_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f50(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_zhai_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f51(arg1, res1, iw, w, 0)) return 1;
  /* #7: output[0][0] = @0 */
  casadi_copy(w0, 31, res[0]);
  return 0;
}

/* steps_zhai_16:(carry[31],dt,parameters[65])->(carry_next[31]) */
static int casadi_f53(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+713, w1, *w3=w+744;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = step_zhai(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_zhai_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f50(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_zhai_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f51(arg1, res1, iw, w, 0)) return 1;
  /* #7: @3 = steps_zhai_8(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f52(arg1, res1, iw, w, 0)) return 1;
  /* #8: output[0][0] = @3 */
  casadi_copy(w3, 31, res[0]);
  return 0;
}

/* steps_zhai_32:(carry[31],dt,parameters[65])->(carry_next[31]) */
static int casadi_f54(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+841, w1, *w3=w+872;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = step_zhai(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_zhai_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f50(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_zhai_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f51(arg1, res1, iw, w, 0)) return 1;
  /* #7: @3 = steps_zhai_8(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f52(arg1, res1, iw, w, 0)) return 1;
  /* #8: @0 = steps_zhai_16(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f53(arg1, res1, iw, w, 0)) return 1;
  /* #9: output[0][0] = @0 */
  casadi_copy(w0, 31, res[0]);
  return 0;
}

/* steps_zhai_64:(carry[31],dt,parameters[65])->(carry_next[31]) */
static int casadi_f55(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+969, w1, *w3=w+1000;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = step_zhai(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_zhai_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f50(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_zhai_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f51(arg1, res1, iw, w, 0)) return 1;
  /* #7: @3 = steps_zhai_8(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f52(arg1, res1, iw, w, 0)) return 1;
  /* #8: @0 = steps_zhai_16(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f53(arg1, res1, iw, w, 0)) return 1;
  /* #9: @3 = steps_zhai_32(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f54(arg1, res1, iw, w, 0)) return 1;
  /* #10: output[0][0] = @3 */
  casadi_copy(w3, 31, res[0]);
  return 0;
}

/* steps_zhai_200:(carry[31],dt,parameters[65])->(carry_next[31]) */
static int casadi_f49(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+1097, w1, *w3=w+1128;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = step_zhai(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_zhai_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f50(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_zhai_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f51(arg1, res1, iw, w, 0)) return 1;
  /* #7: @3 = steps_zhai_8(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f52(arg1, res1, iw, w, 0)) return 1;
  /* #8: @0 = steps_zhai_16(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f53(arg1, res1, iw, w, 0)) return 1;
  /* #9: @3 = steps_zhai_32(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f54(arg1, res1, iw, w, 0)) return 1;
  /* #10: @0 = steps_zhai_64(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f55(arg1, res1, iw, w, 0)) return 1;
  /* #11: @3 = steps_zhai_64(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f55(arg1, res1, iw, w, 0)) return 1;
  /* #12: @0 = steps_zhai_8(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f52(arg1, res1, iw, w, 0)) return 1;
  /* #13: output[0][0] = @0 */
  casadi_copy(w0, 31, res[0]);
  return 0;
}

/* sample_zhai_200:(carry[31],dt,parameters[65])->(carry_next[31],row[135]) */
static int casadi_f56(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *rr, w1, *w3=w+1225, w4, *w5=w+1256, *w6=w+1266, *w7=w+1276;
  const casadi_real **arg1=arg+3, *cs, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = steps_zhai_200(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f49(arg1, res1, iw, w, 0)) return 1;
  /* #4: output[0][0] = @3 */
  casadi_copy(w3, 31, res[0]);
  /* #5: @4 = @3[30] */
  for (rr=(&w4), cs=w3+30; cs!=w3+31; cs+=1) *rr++ = *cs;
  /* #6: @4 = (@4*@1) */
  w4 *= w1;
  /* #7: output[1][0] = @4 */
  if (res[1]) res[1][0] = w4;
  /* #8: @5 = @3[:10] */
  for (rr=w5, cs=w3+0; cs!=w3+10; cs+=1) *rr++ = *cs;
  /* #9: output[1][1] = @5 */
  if (res[1]) casadi_copy(w5, 10, res[1]+1);
  /* #10: @6 = @3[10:20] */
  for (rr=w6, cs=w3+10; cs!=w3+20; cs+=1) *rr++ = *cs;
  /* #11: output[1][2] = @6 */
  if (res[1]) casadi_copy(w6, 10, res[1]+11);
  /* #12: @7 = outputs(@5, @6, @4, @2) */
  arg1[0]=w5;
  arg1[1]=w6;
  arg1[2]=(&w4);
  arg1[3]=wr2;
  res1[0]=w7;
  if (casadi_f10(arg1, res1, iw, w, 0)) return 1;
  /* #13: output[1][3] = @7 */
  if (res[1]) casadi_copy(w7, 114, res[1]+21);
  return 0;
}

/* chunk_zhai_200:(carry[31],dt,parameters[65])->(carry_end[31],samples[135x50]) */
static int casadi_f48(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *rr, *w00=w+1488, w01, *w03=w+1519, *w04=w+1550, *w05=w+1685, *w06=w+1716, *w07=w+1851, *w08=w+1986, *w09=w+2121, *w10=w+2256;
  casadi_real *w11=w+2391, *w12=w+2526, *w13=w+2661, *w14=w+2796, *w15=w+2931, *w16=w+3066, *w17=w+3201, *w18=w+3336, *w19=w+3471, *w20=w+3606, *w21=w+3741, *w22=w+3876;
  casadi_real *w23=w+4011, *w24=w+4146, *w25=w+4281, *w26=w+4416, *w27=w+4551, *w28=w+4686, *w29=w+4821, *w30=w+4956, *w31=w+5091, *w32=w+5226, *w33=w+5361, *w34=w+5496;
  casadi_real *w35=w+5631, *w36=w+5766, *w37=w+5901, *w38=w+6036, *w39=w+6171, *w40=w+6306, *w41=w+6441, *w42=w+6576, *w43=w+6711, *w44=w+6846, *w45=w+6981, *w46=w+7116;
  casadi_real *w47=w+7251, *w48=w+7386, *w49=w+7521, *w50=w+7656, *w51=w+7791, *w52=w+7926, *w53=w+8061, w54, *w55=w+8196, *w56=w+8206, *w57=w+8216;
  const casadi_real **arg1=arg+3, *cs, *wr00, *wr02;
  /* #0: @0 = input[0][0] */
  wr00 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w01 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr02 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = steps_zhai_200(@0, @1, @2) */
  arg1[0]=wr00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  if (casadi_f49(arg1, res1, iw, w, 0)) return 1;
  /* #4: {@0, @4} = sample_zhai_200(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w04;
  if (casadi_f56(arg1, res1, iw, w, 0)) return 1;
  /* #5: {@5, @6} = sample_zhai_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w06;
  if (casadi_f56(arg1, res1, iw, w, 0)) return 1;
  /* #6: {@0, @7} = sample_zhai_200(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w07;
  if (casadi_f56(arg1, res1, iw, w, 0)) return 1;
  /* #7: {@5, @8} = sample_zhai_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w08;
  if (casadi_f56(arg1, res1, iw, w, 0)) return 1;
  /* #8: {@0, @9} = sample_zhai_200(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w09;
  if (casadi_f56(arg1, res1, iw, w, 0)) return 1;
  /* #9: {@5, @10} = sample_zhai_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w10;
  if (casadi_f56(arg1, res1, iw, w, 0)) return 1;
  /* #10: {@0, @11} = sample_zhai_200(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w11;
  if (casadi_f56(arg1, res1, iw, w, 0)) return 1;
  /* #11: {@5, @12} = sample_zhai_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w12;
  if (casadi_f56(arg1, res1, iw, w, 0)) return 1;
  /* #12: {@0, @13} = sample_zhai_200(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w13;
  if (casadi_f56(arg1, res1, iw, w, 0)) return 1;
  /* #13: {@5, @14} = sample_zhai_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w14;
  if (casadi_f56(arg1, res1, iw, w, 0)) return 1;
  /* #14: {@0, @15} = sample_zhai_200(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w15;
  if (casadi_f56(arg1, res1, iw, w, 0)) return 1;
  /* #15: {@5, @16} = sample_zhai_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w16;
  if (casadi_f56(arg1, res1, iw, w, 0)) return 1;
  /* #16: {@0, @17} = sample_zhai_200(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w17;
  if (casadi_f56(arg1, res1, iw, w, 0)) return 1;
  /* #17: {@5, @18} = sample_zhai_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w18;
  if (casadi_f56(arg1, res1, iw, w, 0)) return 1;
  /* #18: {@0, @19} = sample_zhai_200(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w19;
  if (casadi_f56(arg1, res1, iw, w, 0)) return 1;
  /* #19: {@5, @20} = sample_zhai_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w20;
  if (casadi_f56(arg1, res1, iw, w, 0)) return 1;
  /* #20: {@0, @21} = sample_zhai_200(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w21;
  if (casadi_f56(arg1, res1, iw, w, 0)) return 1;
  /* #21: {@5, @22} = sample_zhai_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w22;
  if (casadi_f56(arg1, res1, iw, w, 0)) return 1;
  /* #22: {@0, @23} = sample_zhai_200(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w23;
  if (casadi_f56(arg1, res1, iw, w, 0)) return 1;
  /* #23: {@5, @24} = sample_zhai_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w24;
  if (casadi_f56(arg1, res1, iw, w, 0)) return 1;
  /* #24: {@0, @25} = sample_zhai_200(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w25;
  if (casadi_f56(arg1, res1, iw, w, 0)) return 1;
  /* #25: {@5, @26} = sample_zhai_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w26;
  if (casadi_f56(arg1, res1, iw, w, 0)) return 1;
  /* #26: {@0, @27} = sample_zhai_200(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w27;
  if (casadi_f56(arg1, res1, iw, w, 0)) return 1;
  /* #27: {@5, @28} = sample_zhai_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w28;
  if (casadi_f56(arg1, res1, iw, w, 0)) return 1;
  /* #28: {@0, @29} = sample_zhai_200(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w29;
  if (casadi_f56(arg1, res1, iw, w, 0)) return 1;
  /* #29: {@5, @30} = sample_zhai_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w30;
  if (casadi_f56(arg1, res1, iw, w, 0)) return 1;
  /* #30: {@0, @31} = sample_zhai_200(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w31;
  if (casadi_f56(arg1, res1, iw, w, 0)) return 1;
  /* #31: {@5, @32} = sample_zhai_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w32;
  if (casadi_f56(arg1, res1, iw, w, 0)) return 1;
  /* #32: {@0, @33} = sample_zhai_200(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w33;
  if (casadi_f56(arg1, res1, iw, w, 0)) return 1;
  /* #33: {@5, @34} = sample_zhai_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w34;
  if (casadi_f56(arg1, res1, iw, w, 0)) return 1;
  /* #34: {@0, @35} = sample_zhai_200(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w35;
  if (casadi_f56(arg1, res1, iw, w, 0)) return 1;
  /* #35: {@5, @36} = sample_zhai_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w36;
  if (casadi_f56(arg1, res1, iw, w, 0)) return 1;
  /* #36: {@0, @37} = sample_zhai_200(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w37;
  if (casadi_f56(arg1, res1, iw, w, 0)) return 1;
  /* #37: {@5, @38} = sample_zhai_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w38;
  if (casadi_f56(arg1, res1, iw, w, 0)) return 1;
  /* #38: {@0, @39} = sample_zhai_200(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w39;
  if (casadi_f56(arg1, res1, iw, w, 0)) return 1;
  /* #39: {@5, @40} = sample_zhai_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w40;
  if (casadi_f56(arg1, res1, iw, w, 0)) return 1;
  /* #40: {@0, @41} = sample_zhai_200(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w41;
  if (casadi_f56(arg1, res1, iw, w, 0)) return 1;
  /* #41: {@5, @42} = sample_zhai_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w42;
  if (casadi_f56(arg1, res1, iw, w, 0)) return 1;
  /* #42: {@0, @43} = sample_zhai_200(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w43;
  if (casadi_f56(arg1, res1, iw, w, 0)) return 1;
  /* #43: {@5, @44} = sample_zhai_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w44;
  if (casadi_f56(arg1, res1, iw, w, 0)) return 1;
  /* #44: {@0, @45} = sample_zhai_200(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w45;
  if (casadi_f56(arg1, res1, iw, w, 0)) return 1;
  /* #45: {@5, @46} = sample_zhai_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w46;
  if (casadi_f56(arg1, res1, iw, w, 0)) return 1;
  /* #46: {@0, @47} = sample_zhai_200(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w47;
  if (casadi_f56(arg1, res1, iw, w, 0)) return 1;
  /* #47: {@5, @48} = sample_zhai_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w48;
  if (casadi_f56(arg1, res1, iw, w, 0)) return 1;
  /* #48: {@0, @49} = sample_zhai_200(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w49;
  if (casadi_f56(arg1, res1, iw, w, 0)) return 1;
  /* #49: {@5, @50} = sample_zhai_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w50;
  if (casadi_f56(arg1, res1, iw, w, 0)) return 1;
  /* #50: {@0, @51} = sample_zhai_200(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w51;
  if (casadi_f56(arg1, res1, iw, w, 0)) return 1;
  /* #51: {@5, @52} = sample_zhai_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w52;
  if (casadi_f56(arg1, res1, iw, w, 0)) return 1;
  /* #52: {@0, @53} = sample_zhai_200(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w53;
  if (casadi_f56(arg1, res1, iw, w, 0)) return 1;
  /* #53: output[0][0] = @0 */
  casadi_copy(w00, 31, res[0]);
  /* #54: @54 = @3[30] */
  for (rr=(&w54), cs=w03+30; cs!=w03+31; cs+=1) *rr++ = *cs;
  /* #55: @54 = (@54*@1) */
  w54 *= w01;
  /* #56: output[1][0] = @54 */
  if (res[1]) res[1][0] = w54;
  /* #57: @55 = @3[:10] */
  for (rr=w55, cs=w03+0; cs!=w03+10; cs+=1) *rr++ = *cs;
  /* #58: output[1][1] = @55 */
  if (res[1]) casadi_copy(w55, 10, res[1]+1);
  /* #59: @56 = @3[10:20] */
  for (rr=w56, cs=w03+10; cs!=w03+20; cs+=1) *rr++ = *cs;
  /* #60: output[1][2] = @56 */
  if (res[1]) casadi_copy(w56, 10, res[1]+11);
  /* #61: @57 = outputs(@55, @56, @54, @2) */
  arg1[0]=w55;
  arg1[1]=w56;
  arg1[2]=(&w54);
  arg1[3]=wr02;
  res1[0]=w57;
  if (casadi_f10(arg1, res1, iw, w, 0)) return 1;
  /* #62: output[1][3] = @57 */
  if (res[1]) casadi_copy(w57, 114, res[1]+21);
  /* #63: output[1][4] = @4 */
  if (res[1]) casadi_copy(w04, 135, res[1]+135);
  /* #64: output[1][5] = @6 */
  if (res[1]) casadi_copy(w06, 135, res[1]+270);
  /* #65: output[1][6] = @7 */
  if (res[1]) casadi_copy(w07, 135, res[1]+405);
  /* #66: output[1][7] = @8 */
  if (res[1]) casadi_copy(w08, 135, res[1]+540);
  /* #67: output[1][8] = @9 */
  if (res[1]) casadi_copy(w09, 135, res[1]+675);
  /* #68: output[1][9] = @10 */
  if (res[1]) casadi_copy(w10, 135, res[1]+810);
  /* #69: output[1][10] = @11 */
  if (res[1]) casadi_copy(w11, 135, res[1]+945);
  /* #70: output[1][11] = @12 */
  if (res[1]) casadi_copy(w12, 135, res[1]+1080);
  /* #71: output[1][12] = @13 */
  if (res[1]) casadi_copy(w13, 135, res[1]+1215);
  /* #72: output[1][13] = @14 */
  if (res[1]) casadi_copy(w14, 135, res[1]+1350);
  /* #73: output[1][14] = @15 */
  if (res[1]) casadi_copy(w15, 135, res[1]+1485);
  /* #74: output[1][15] = @16 */
  if (res[1]) casadi_copy(w16, 135, res[1]+1620);
  /* #75: output[1][16] = @17 */
  if (res[1]) casadi_copy(w17, 135, res[1]+1755);
  /* #76: output[1][17] = @18 */
  if (res[1]) casadi_copy(w18, 135, res[1]+1890);
  /* #77: output[1][18] = @19 */
  if (res[1]) casadi_copy(w19, 135, res[1]+2025);
  /* #78: output[1][19] = @20 */
  if (res[1]) casadi_copy(w20, 135, res[1]+2160);
  /* #79: output[1][20] = @21 */
  if (res[1]) casadi_copy(w21, 135, res[1]+2295);
  /* #80: output[1][21] = @22 */
  if (res[1]) casadi_copy(w22, 135, res[1]+2430);
  /* #81: output[1][22] = @23 */
  if (res[1]) casadi_copy(w23, 135, res[1]+2565);
  /* #82: output[1][23] = @24 */
  if (res[1]) casadi_copy(w24, 135, res[1]+2700);
  /* #83: output[1][24] = @25 */
  if (res[1]) casadi_copy(w25, 135, res[1]+2835);
  /* #84: output[1][25] = @26 */
  if (res[1]) casadi_copy(w26, 135, res[1]+2970);
  /* #85: output[1][26] = @27 */
  if (res[1]) casadi_copy(w27, 135, res[1]+3105);
  /* #86: output[1][27] = @28 */
  if (res[1]) casadi_copy(w28, 135, res[1]+3240);
  /* #87: output[1][28] = @29 */
  if (res[1]) casadi_copy(w29, 135, res[1]+3375);
  /* #88: output[1][29] = @30 */
  if (res[1]) casadi_copy(w30, 135, res[1]+3510);
  /* #89: output[1][30] = @31 */
  if (res[1]) casadi_copy(w31, 135, res[1]+3645);
  /* #90: output[1][31] = @32 */
  if (res[1]) casadi_copy(w32, 135, res[1]+3780);
  /* #91: output[1][32] = @33 */
  if (res[1]) casadi_copy(w33, 135, res[1]+3915);
  /* #92: output[1][33] = @34 */
  if (res[1]) casadi_copy(w34, 135, res[1]+4050);
  /* #93: output[1][34] = @35 */
  if (res[1]) casadi_copy(w35, 135, res[1]+4185);
  /* #94: output[1][35] = @36 */
  if (res[1]) casadi_copy(w36, 135, res[1]+4320);
  /* #95: output[1][36] = @37 */
  if (res[1]) casadi_copy(w37, 135, res[1]+4455);
  /* #96: output[1][37] = @38 */
  if (res[1]) casadi_copy(w38, 135, res[1]+4590);
  /* #97: output[1][38] = @39 */
  if (res[1]) casadi_copy(w39, 135, res[1]+4725);
  /* #98: output[1][39] = @40 */
  if (res[1]) casadi_copy(w40, 135, res[1]+4860);
  /* #99: output[1][40] = @41 */
  if (res[1]) casadi_copy(w41, 135, res[1]+4995);
  /* #100: output[1][41] = @42 */
  if (res[1]) casadi_copy(w42, 135, res[1]+5130);
  /* #101: output[1][42] = @43 */
  if (res[1]) casadi_copy(w43, 135, res[1]+5265);
  /* #102: output[1][43] = @44 */
  if (res[1]) casadi_copy(w44, 135, res[1]+5400);
  /* #103: output[1][44] = @45 */
  if (res[1]) casadi_copy(w45, 135, res[1]+5535);
  /* #104: output[1][45] = @46 */
  if (res[1]) casadi_copy(w46, 135, res[1]+5670);
  /* #105: output[1][46] = @47 */
  if (res[1]) casadi_copy(w47, 135, res[1]+5805);
  /* #106: output[1][47] = @48 */
  if (res[1]) casadi_copy(w48, 135, res[1]+5940);
  /* #107: output[1][48] = @49 */
  if (res[1]) casadi_copy(w49, 135, res[1]+6075);
  /* #108: output[1][49] = @50 */
  if (res[1]) casadi_copy(w50, 135, res[1]+6210);
  /* #109: output[1][50] = @51 */
  if (res[1]) casadi_copy(w51, 135, res[1]+6345);
  /* #110: output[1][51] = @52 */
  if (res[1]) casadi_copy(w52, 135, res[1]+6480);
  /* #111: output[1][52] = @53 */
  if (res[1]) casadi_copy(w53, 135, res[1]+6615);
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_zhai_200(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f48(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int chunk_zhai_200_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void chunk_zhai_200_release(int mem) {
}

CASADI_SYMBOL_EXPORT void chunk_zhai_200_incref(void) {
}

CASADI_SYMBOL_EXPORT void chunk_zhai_200_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int chunk_zhai_200_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int chunk_zhai_200_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real chunk_zhai_200_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* chunk_zhai_200_name_in(casadi_int i) {
  switch (i) {
    case 0: return "carry";
    case 1: return "dt";
    case 2: return "parameters";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* chunk_zhai_200_name_out(casadi_int i) {
  switch (i) {
    case 0: return "carry_end";
    case 1: return "samples";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* chunk_zhai_200_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s5;
    case 1: return casadi_s0;
    case 2: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* chunk_zhai_200_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s5;
    case 1: return casadi_s6;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int chunk_zhai_200_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 34;
  if (sz_res) *sz_res = 13;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 8330;
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_zhai_200_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 34*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 13*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 8330*sizeof(casadi_real);
  return 0;
}

/* steps_zhai_2:(carry[31],dt,parameters[65])->(carry_next[31]) */
static int casadi_f59(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+329, w1, *w3=w+360;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = step_zhai(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #5: output[0][0] = @0 */
  casadi_copy(w0, 31, res[0]);
  return 0;
}

/* steps_zhai_4:(carry[31],dt,parameters[65])->(carry_next[31]) */
static int casadi_f60(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+457, w1, *w3=w+488;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = step_zhai(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_zhai_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f59(arg1, res1, iw, w, 0)) return 1;
  /* #6: output[0][0] = @3 */
  casadi_copy(w3, 31, res[0]);
  return 0;
}

/* steps_zhai_8:(carry[31],dt,parameters[65])->(carry_next[31]) */
static int casadi_f61(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+585, w1, *w3=w+616;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = step_zhai(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_zhai_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f59(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_zhai_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f60(arg1, res1, iw, w, 0)) return 1;
  /* #7: output[0][0] = @0 */
  casadi_copy(w0, 31, res[0]);
  return 0;
}

/* steps_zhai_16:(carry[31],dt,parameters[65])->(carry_next[31]) */
static int casadi_f62(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+713, w1, *w3=w+744;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = step_zhai(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_zhai_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f59(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_zhai_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f60(arg1, res1, iw, w, 0)) return 1;
  /* #7: @3 = steps_zhai_8(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f61(arg1, res1, iw, w, 0)) return 1;
  /* #8: output[0][0] = @3 */
  casadi_copy(w3, 31, res[0]);
  return 0;
}

/* steps_zhai_32:(carry[31],dt,parameters[65])->(carry_next[31]) */
static int casadi_f63(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+841, w1, *w3=w+872;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = step_zhai(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_zhai_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f59(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_zhai_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f60(arg1, res1, iw, w, 0)) return 1;
  /* #7: @3 = steps_zhai_8(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f61(arg1, res1, iw, w, 0)) return 1;
  /* #8: @0 = steps_zhai_16(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f62(arg1, res1, iw, w, 0)) return 1;
  /* #9: output[0][0] = @0 */
  casadi_copy(w0, 31, res[0]);
  return 0;
}

/* steps_zhai_64:(carry[31],dt,parameters[65])->(carry_next[31]) */
static int casadi_f64(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+969, w1, *w3=w+1000;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = step_zhai(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_zhai_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f59(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_zhai_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f60(arg1, res1, iw, w, 0)) return 1;
  /* #7: @3 = steps_zhai_8(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f61(arg1, res1, iw, w, 0)) return 1;
  /* #8: @0 = steps_zhai_16(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f62(arg1, res1, iw, w, 0)) return 1;
  /* #9: @3 = steps_zhai_32(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f63(arg1, res1, iw, w, 0)) return 1;
  /* #10: output[0][0] = @3 */
  casadi_copy(w3, 31, res[0]);
  return 0;
}

/* steps_zhai_128:(carry[31],dt,parameters[65])->(carry_next[31]) */
static int casadi_f65(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+1097, w1, *w3=w+1128;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = step_zhai(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_zhai_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f59(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_zhai_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f60(arg1, res1, iw, w, 0)) return 1;
  /* #7: @3 = steps_zhai_8(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f61(arg1, res1, iw, w, 0)) return 1;
  /* #8: @0 = steps_zhai_16(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f62(arg1, res1, iw, w, 0)) return 1;
  /* #9: @3 = steps_zhai_32(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f63(arg1, res1, iw, w, 0)) return 1;
  /* #10: @0 = steps_zhai_64(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f64(arg1, res1, iw, w, 0)) return 1;
  /* #11: output[0][0] = @0 */
  casadi_copy(w0, 31, res[0]);
  return 0;
}

/* steps_zhai_500:(carry[31],dt,parameters[65])->(carry_next[31]) */
static int casadi_f58(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+1225, w1, *w3=w+1256;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = step_zhai(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_zhai_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f59(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_zhai_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f60(arg1, res1, iw, w, 0)) return 1;
  /* #7: @3 = steps_zhai_8(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f61(arg1, res1, iw, w, 0)) return 1;
  /* #8: @0 = steps_zhai_16(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f62(arg1, res1, iw, w, 0)) return 1;
  /* #9: @3 = steps_zhai_32(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f63(arg1, res1, iw, w, 0)) return 1;
  /* #10: @0 = steps_zhai_64(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f64(arg1, res1, iw, w, 0)) return 1;
  /* #11: @3 = steps_zhai_128(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f65(arg1, res1, iw, w, 0)) return 1;
  /* #12: @0 = steps_zhai_128(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f65(arg1, res1, iw, w, 0)) return 1;
  /* #13: @3 = steps_zhai_64(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f64(arg1, res1, iw, w, 0)) return 1;
  /* #14: @0 = steps_zhai_32(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f63(arg1, res1, iw, w, 0)) return 1;
  /* #15: @3 = steps_zhai_16(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f62(arg1, res1, iw, w, 0)) return 1;
  /* #16: @0 = steps_zhai_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f60(arg1, res1, iw, w, 0)) return 1;
  /* #17: output[0][0] = @0 */
  casadi_copy(w0, 31, res[0]);
  return 0;
}

/* sample_zhai_500:(carry[31],dt,parameters[65])->(carry_next[31],row[135]) */
static int casadi_f66(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *rr, w1, *w3=w+1353, w4, *w5=w+1384, *w6=w+1394, *w7=w+1404;
  const casadi_real **arg1=arg+3, *cs, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = steps_zhai_500(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f58(arg1, res1, iw, w, 0)) return 1;
  /* #4: output[0][0] = @3 */
  casadi_copy(w3, 31, res[0]);
  /* #5: @4 = @3[30] */
  for (rr=(&w4), cs=w3+30; cs!=w3+31; cs+=1) *rr++ = *cs;
  /* #6: @4 = (@4*@1) */
  w4 *= w1;
  /* #7: output[1][0] = @4 */
  if (res[1]) res[1][0] = w4;
  /* #8: @5 = @3[:10] */
  for (rr=w5, cs=w3+0; cs!=w3+10; cs+=1) *rr++ = *cs;
  /* #9: output[1][1] = @5 */
  if (res[1]) casadi_copy(w5, 10, res[1]+1);
  /* #10: @6 = @3[10:20] */
  for (rr=w6, cs=w3+10; cs!=w3+20; cs+=1) *rr++ = *cs;
  /* #11: output[1][2] = @6 */
  if (res[1]) casadi_copy(w6, 10, res[1]+11);
  /* #12: @7 = outputs(@5, @6, @4, @2) */
  arg1[0]=w5;
  arg1[1]=w6;
  arg1[2]=(&w4);
  arg1[3]=wr2;
  res1[0]=w7;
  if (casadi_f10(arg1, res1, iw, w, 0)) return 1;
  /* #13: output[1][3] = @7 */
  if (res[1]) casadi_copy(w7, 114, res[1]+21);
  return 0;
}

/* chunk_zhai_500:(carry[31],dt,parameters[65])->(carry_end[31],samples[135x50]) */
static int casadi_f57(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *rr, *w00=w+1616, w01, *w03=w+1647, *w04=w+1678, *w05=w+1813, *w06=w+1844, *w07=w+1979, *w08=w+2114, *w09=w+2249, *w10=w+2384;
  casadi_real *w11=w+2519, *w12=w+2654, *w13=w+2789, *w14=w+2924, *w15=w+3059, *w16=w+3194, *w17=w+3329, *w18=w+3464, *w19=w+3599, *w20=w+3734, *w21=w+3869, *w22=w+4004;
  casadi_real *w23=w+4139, *w24=w+4274, *w25=w+4409, *w26=w+4544, *w27=w+4679, *w28=w+4814, *w29=w+4949, *w30=w+5084, *w31=w+5219, *w32=w+5354, *w33=w+5489, *w34=w+5624;
  casadi_real *w35=w+5759, *w36=w+5894, *w37=w+6029, *w38=w+6164, *w39=w+6299, *w40=w+6434, *w41=w+6569, *w42=w+6704, *w43=w+6839, *w44=w+6974, *w45=w+7109, *w46=w+7244;
  casadi_real *w47=w+7379, *w48=w+7514, *w49=w+7649, *w50=w+7784, *w51=w+7919, *w52=w+8054, *w53=w+8189, w54, *w55=w+8324, *w56=w+8334, *w57=w+8344;
  const casadi_real **arg1=arg+3, *cs, *wr00, *wr02;
  /* #0: @0 = input[0][0] */
  wr00 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w01 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr02 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = steps_zhai_500(@0, @1, @2) */
  arg1[0]=wr00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  if (casadi_f58(arg1, res1, iw, w, 0)) return 1;
  /* #4: {@0, @4} = sample_zhai_500(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w04;
  if (casadi_f66(arg1, res1, iw, w, 0)) return 1;
  /* #5: {@5, @6} = sample_zhai_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w06;
  if (casadi_f66(arg1, res1, iw, w, 0)) return 1;
  /* #6: {@0, @7} = sample_zhai_500(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w07;
  if (casadi_f66(arg1, res1, iw, w, 0)) return 1;
  /* #7: {@5, @8} = sample_zhai_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w08;
  if (casadi_f66(arg1, res1, iw, w, 0)) return 1;
  /* #8: {@0, @9} = sample_zhai_500(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w09;
  if (casadi_f66(arg1, res1, iw, w, 0)) return 1;
  /* #9: {@5, @10} = sample_zhai_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w10;
  if (casadi_f66(arg1, res1, iw, w, 0)) return 1;
  /* #10: {@0, @11} = sample_zhai_500(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w11;
  if (casadi_f66(arg1, res1, iw, w, 0)) return 1;
  /* #11: {@5, @12} = sample_zhai_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w12;
  if (casadi_f66(arg1, res1, iw, w, 0)) return 1;
  /* #12: {@0, @13} = sample_zhai_500(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w13;
  if (casadi_f66(arg1, res1, iw, w, 0)) return 1;
  /* #13: {@5, @14} = sample_zhai_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w14;
  if (casadi_f66(arg1, res1, iw, w, 0)) return 1;
  /* #14: {@0, @15} = sample_zhai_500(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w15;
  if (casadi_f66(arg1, res1, iw, w, 0)) return 1;
  /* #15: {@5, @16} = sample_zhai_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w16;
  if (casadi_f66(arg1, res1, iw, w, 0)) return 1;
  /* #16: {@0, @17} = sample_zhai_500(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w17;
  if (casadi_f66(arg1, res1, iw, w, 0)) return 1;
  /* #17: {@5, @18} = sample_zhai_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w18;
  if (casadi_f66(arg1, res1, iw, w, 0)) return 1;
  /* #18: {@0, @19} = sample_zhai_500(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w19;
  if (casadi_f66(arg1, res1, iw, w, 0)) return 1;
  /* #19: {@5, @20} = sample_zhai_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w20;
  if (casadi_f66(arg1, res1, iw, w, 0)) return 1;
  /* #20: {@0, @21} = sample_zhai_500(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w21;
  if (casadi_f66(arg1, res1, iw, w, 0)) return 1;
  /* #21: {@5, @22} = sample_zhai_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w22;
  if (casadi_f66(arg1, res1, iw, w, 0)) return 1;
  /* #22: {@0, @23} = sample_zhai_500(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w23;
  if (casadi_f66(arg1, res1, iw, w, 0)) return 1;
  /* #23: {@5, @24} = sample_zhai_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w24;
  if (casadi_f66(arg1, res1, iw, w, 0)) return 1;
  /* #24: {@0, @25} = sample_zhai_500(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w25;
  if (casadi_f66(arg1, res1, iw, w, 0)) return 1;
  /* #25: {@5, @26} = sample_zhai_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w26;
  if (casadi_f66(arg1, res1, iw, w, 0)) return 1;
  /* #26: {@0, @27} = sample_zhai_500(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w27;
  if (casadi_f66(arg1, res1, iw, w, 0)) return 1;
  /* #27: {@5, @28} = sample_zhai_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w28;
  if (casadi_f66(arg1, res1, iw, w, 0)) return 1;
  /* #28: {@0, @29} = sample_zhai_500(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w29;
  if (casadi_f66(arg1, res1, iw, w, 0)) return 1;
  /* #29: {@5, @30} = sample_zhai_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w30;
  if (casadi_f66(arg1, res1, iw, w, 0)) return 1;
  /* #30: {@0, @31} = sample_zhai_500(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w31;
  if (casadi_f66(arg1, res1, iw, w, 0)) return 1;
  /* #31: {@5, @32} = sample_zhai_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w32;
  if (casadi_f66(arg1, res1, iw, w, 0)) return 1;
  /* #32: {@0, @33} = sample_zhai_500(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w33;
  if (casadi_f66(arg1, res1, iw, w, 0)) return 1;
  /* #33: {@5, @34} = sample_zhai_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w34;
  if (casadi_f66(arg1, res1, iw, w, 0)) return 1;
  /* #34: {@0, @35} = sample_zhai_500(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w35;
  if (casadi_f66(arg1, res1, iw, w, 0)) return 1;
  /* #35: {@5, @36} = sample_zhai_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w36;
  if (casadi_f66(arg1, res1, iw, w, 0)) return 1;
  /* #36: {@0, @37} = sample_zhai_500(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w37;
  if (casadi_f66(arg1, res1, iw, w, 0)) return 1;
  /* #37: {@5, @38} = sample_zhai_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w38;
  if (casadi_f66(arg1, res1, iw, w, 0)) return 1;
  /* #38: {@0, @39} = sample_zhai_500(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w39;
  if (casadi_f66(arg1, res1, iw, w, 0)) return 1;
  /* #39: {@5, @40} = sample_zhai_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w40;
  if (casadi_f66(arg1, res1, iw, w, 0)) return 1;
  /* #40: {@0, @41} = sample_zhai_500(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w41;
  if (casadi_f66(arg1, res1, iw, w, 0)) return 1;
  /* #41: {@5, @42} = sample_zhai_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w42;
  if (casadi_f66(arg1, res1, iw, w, 0)) return 1;
  /* #42: {@0, @43} = sample_zhai_500(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w43;
  if (casadi_f66(arg1, res1, iw, w, 0)) return 1;
  /* #43: {@5, @44} = sample_zhai_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w44;
  if (casadi_f66(arg1, res1, iw, w, 0)) return 1;
  /* #44: {@0, @45} = sample_zhai_500(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w45;
  if (casadi_f66(arg1, res1, iw, w, 0)) return 1;
  /* #45: {@5, @46} = sample_zhai_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w46;
  if (casadi_f66(arg1, res1, iw, w, 0)) return 1;
  /* #46: {@0, @47} = sample_zhai_500(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w47;
  if (casadi_f66(arg1, res1, iw, w, 0)) return 1;
  /* #47: {@5, @48} = sample_zhai_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w48;
  if (casadi_f66(arg1, res1, iw, w, 0)) return 1;
  /* #48: {@0, @49} = sample_zhai_500(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w49;
  if (casadi_f66(arg1, res1, iw, w, 0)) return 1;
  /* #49: {@5, @50} = sample_zhai_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w50;
  if (casadi_f66(arg1, res1, iw, w, 0)) return 1;
  /* #50: {@0, @51} = sample_zhai_500(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w51;
  if (casadi_f66(arg1, res1, iw, w, 0)) return 1;
  /* #51: {@5, @52} = sample_zhai_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w52;
  if (casadi_f66(arg1, res1, iw, w, 0)) return 1;
  /* #52: {@0, @53} = sample_zhai_500(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w53;
  if (casadi_f66(arg1, res1, iw, w, 0)) return 1;
  /* #53: output[0][0] = @0 */
  casadi_copy(w00, 31, res[0]);
  /* #54: @54 = @3[30] */
  for (rr=(&w54), cs=w03+30; cs!=w03+31; cs+=1) *rr++ = *cs;
  /* #55: @54 = (@54*@1) */
  w54 *= w01;
  /* #56: output[1][0] = @54 */
  if (res[1]) res[1][0] = w54;
  /* #57: @55 = @3[:10] */
  for (rr=w55, cs=w03+0; cs!=w03+10; cs+=1) *rr++ = *cs;
  /* #58: output[1][1] = @55 */
  if (res[1]) casadi_copy(w55, 10, res[1]+1);
  /* #59: @56 = @3[10:20] */
  for (rr=w56, cs=w03+10; cs!=w03+20; cs+=1) *rr++ = *cs;
  /* #60: output[1][2] = @56 */
  if (res[1]) casadi_copy(w56, 10, res[1]+11);
  /* #61: @57 = outputs(@55, @56, @54, @2) */
  arg1[0]=w55;
  arg1[1]=w56;
  arg1[2]=(&w54);
  arg1[3]=wr02;
  res1[0]=w57;
  if (casadi_f10(arg1, res1, iw, w, 0)) return 1;
  /* #62: output[1][3] = @57 */
  if (res[1]) casadi_copy(w57, 114, res[1]+21);
  /* #63: output[1][4] = @4 */
  if (res[1]) casadi_copy(w04, 135, res[1]+135);
  /* #64: output[1][5] = @6 */
  if (res[1]) casadi_copy(w06, 135, res[1]+270);
  /* #65: output[1][6] = @7 */
  if (res[1]) casadi_copy(w07, 135, res[1]+405);
  /* #66: output[1][7] = @8 */
  if (res[1]) casadi_copy(w08, 135, res[1]+540);
  /* #67: output[1][8] = @9 */
  if (res[1]) casadi_copy(w09, 135, res[1]+675);
  /* #68: output[1][9] = @10 */
  if (res[1]) casadi_copy(w10, 135, res[1]+810);
  /* #69: output[1][10] = @11 */
  if (res[1]) casadi_copy(w11, 135, res[1]+945);
  /* #70: output[1][11] = @12 */
  if (res[1]) casadi_copy(w12, 135, res[1]+1080);
  /* #71: output[1][12] = @13 */
  if (res[1]) casadi_copy(w13, 135, res[1]+1215);
  /* #72: output[1][13] = @14 */
  if (res[1]) casadi_copy(w14, 135, res[1]+1350);
  /* #73: output[1][14] = @15 */
  if (res[1]) casadi_copy(w15, 135, res[1]+1485);
  /* #74: output[1][15] = @16 */
  if (res[1]) casadi_copy(w16, 135, res[1]+1620);
  /* #75: output[1][16] = @17 */
  if (res[1]) casadi_copy(w17, 135, res[1]+1755);
  /* #76: output[1][17] = @18 */
  if (res[1]) casadi_copy(w18, 135, res[1]+1890);
  /* #77: output[1][18] = @19 */
  if (res[1]) casadi_copy(w19, 135, res[1]+2025);
  /* #78: output[1][19] = @20 */
  if (res[1]) casadi_copy(w20, 135, res[1]+2160);
  /* #79: output[1][20] = @21 */
  if (res[1]) casadi_copy(w21, 135, res[1]+2295);
  /* #80: output[1][21] = @22 */
  if (res[1]) casadi_copy(w22, 135, res[1]+2430);
  /* #81: output[1][22] = @23 */
  if (res[1]) casadi_copy(w23, 135, res[1]+2565);
  /* #82: output[1][23] = @24 */
  if (res[1]) casadi_copy(w24, 135, res[1]+2700);
  /* #83: output[1][24] = @25 */
  if (res[1]) casadi_copy(w25, 135, res[1]+2835);
  /* #84: output[1][25] = @26 */
  if (res[1]) casadi_copy(w26, 135, res[1]+2970);
  /* #85: output[1][26] = @27 */
  if (res[1]) casadi_copy(w27, 135, res[1]+3105);
  /* #86: output[1][27] = @28 */
  if (res[1]) casadi_copy(w28, 135, res[1]+3240);
  /* #87: output[1][28] = @29 */
  if (res[1]) casadi_copy(w29, 135, res[1]+3375);
  /* #88: output[1][29] = @30 */
  if (res[1]) casadi_copy(w30, 135, res[1]+3510);
  /* #89: output[1][30] = @31 */
  if (res[1]) casadi_copy(w31, 135, res[1]+3645);
  /* #90: output[1][31] = @32 */
  if (res[1]) casadi_copy(w32, 135, res[1]+3780);
  /* #91: output[1][32] = @33 */
  if (res[1]) casadi_copy(w33, 135, res[1]+3915);
  /* #92: output[1][33] = @34 */
  if (res[1]) casadi_copy(w34, 135, res[1]+4050);
  /* #93: output[1][34] = @35 */
  if (res[1]) casadi_copy(w35, 135, res[1]+4185);
  /* #94: output[1][35] = @36 */
  if (res[1]) casadi_copy(w36, 135, res[1]+4320);
  /* #95: output[1][36] = @37 */
  if (res[1]) casadi_copy(w37, 135, res[1]+4455);
  /* #96: output[1][37] = @38 */
  if (res[1]) casadi_copy(w38, 135, res[1]+4590);
  /* #97: output[1][38] = @39 */
  if (res[1]) casadi_copy(w39, 135, res[1]+4725);
  /* #98: output[1][39] = @40 */
  if (res[1]) casadi_copy(w40, 135, res[1]+4860);
  /* #99: output[1][40] = @41 */
  if (res[1]) casadi_copy(w41, 135, res[1]+4995);
  /* #100: output[1][41] = @42 */
  if (res[1]) casadi_copy(w42, 135, res[1]+5130);
  /* #101: output[1][42] = @43 */
  if (res[1]) casadi_copy(w43, 135, res[1]+5265);
  /* #102: output[1][43] = @44 */
  if (res[1]) casadi_copy(w44, 135, res[1]+5400);
  /* #103: output[1][44] = @45 */
  if (res[1]) casadi_copy(w45, 135, res[1]+5535);
  /* #104: output[1][45] = @46 */
  if (res[1]) casadi_copy(w46, 135, res[1]+5670);
  /* #105: output[1][46] = @47 */
  if (res[1]) casadi_copy(w47, 135, res[1]+5805);
  /* #106: output[1][47] = @48 */
  if (res[1]) casadi_copy(w48, 135, res[1]+5940);
  /* #107: output[1][48] = @49 */
  if (res[1]) casadi_copy(w49, 135, res[1]+6075);
  /* #108: output[1][49] = @50 */
  if (res[1]) casadi_copy(w50, 135, res[1]+6210);
  /* #109: output[1][50] = @51 */
  if (res[1]) casadi_copy(w51, 135, res[1]+6345);
  /* #110: output[1][51] = @52 */
  if (res[1]) casadi_copy(w52, 135, res[1]+6480);
  /* #111: output[1][52] = @53 */
  if (res[1]) casadi_copy(w53, 135, res[1]+6615);
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_zhai_500(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f57(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int chunk_zhai_500_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void chunk_zhai_500_release(int mem) {
}

CASADI_SYMBOL_EXPORT void chunk_zhai_500_incref(void) {
}

CASADI_SYMBOL_EXPORT void chunk_zhai_500_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int chunk_zhai_500_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int chunk_zhai_500_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real chunk_zhai_500_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* chunk_zhai_500_name_in(casadi_int i) {
  switch (i) {
    case 0: return "carry";
    case 1: return "dt";
    case 2: return "parameters";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* chunk_zhai_500_name_out(casadi_int i) {
  switch (i) {
    case 0: return "carry_end";
    case 1: return "samples";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* chunk_zhai_500_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s5;
    case 1: return casadi_s0;
    case 2: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* chunk_zhai_500_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s5;
    case 1: return casadi_s6;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int chunk_zhai_500_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 37;
  if (sz_res) *sz_res = 14;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 8458;
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_zhai_500_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 37*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 14*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 8458*sizeof(casadi_real);
  return 0;
}

/* sample_rk4_1:(carry[31],dt,parameters[65])->(carry_next[31],row[135]) */
static int casadi_f68(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *rr, w1, *w3=w+362, w4, *w5=w+393, *w6=w+403, *w7=w+413;
  const casadi_real **arg1=arg+3, *cs, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = step_rk4(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #4: output[0][0] = @3 */
  casadi_copy(w3, 31, res[0]);
  /* #5: @4 = @3[30] */
  for (rr=(&w4), cs=w3+30; cs!=w3+31; cs+=1) *rr++ = *cs;
  /* #6: @4 = (@4*@1) */
  w4 *= w1;
  /* #7: output[1][0] = @4 */
  if (res[1]) res[1][0] = w4;
  /* #8: @5 = @3[:10] */
  for (rr=w5, cs=w3+0; cs!=w3+10; cs+=1) *rr++ = *cs;
  /* #9: output[1][1] = @5 */
  if (res[1]) casadi_copy(w5, 10, res[1]+1);
  /* #10: @6 = @3[10:20] */
  for (rr=w6, cs=w3+10; cs!=w3+20; cs+=1) *rr++ = *cs;
  /* #11: output[1][2] = @6 */
  if (res[1]) casadi_copy(w6, 10, res[1]+11);
  /* #12: @7 = outputs(@5, @6, @4, @2) */
  arg1[0]=w5;
  arg1[1]=w6;
  arg1[2]=(&w4);
  arg1[3]=wr2;
  res1[0]=w7;
  if (casadi_f10(arg1, res1, iw, w, 0)) return 1;
  /* #13: output[1][3] = @7 */
  if (res[1]) casadi_copy(w7, 114, res[1]+21);
  return 0;
}

/* chunk_rk4_1:(carry[31],dt,parameters[65])->(carry_end[31],samples[135x50]) */
static int casadi_f67(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *rr, *w00=w+625, w01, *w03=w+656, *w04=w+687, *w05=w+822, *w06=w+853, *w07=w+988, *w08=w+1123, *w09=w+1258, *w10=w+1393;
  casadi_real *w11=w+1528, *w12=w+1663, *w13=w+1798, *w14=w+1933, *w15=w+2068, *w16=w+2203, *w17=w+2338, *w18=w+2473, *w19=w+2608, *w20=w+2743, *w21=w+2878, *w22=w+3013;
  casadi_real *w23=w+3148, *w24=w+3283, *w25=w+3418, *w26=w+3553, *w27=w+3688, *w28=w+3823, *w29=w+3958, *w30=w+4093, *w31=w+4228, *w32=w+4363, *w33=w+4498, *w34=w+4633;
  casadi_real *w35=w+4768, *w36=w+4903, *w37=w+5038, *w38=w+5173, *w39=w+5308, *w40=w+5443, *w41=w+5578, *w42=w+5713, *w43=w+5848, *w44=w+5983, *w45=w+6118, *w46=w+6253;
  casadi_real *w47=w+6388, *w48=w+6523, *w49=w+6658, *w50=w+6793, *w51=w+6928, *w52=w+7063, *w53=w+7198, w54, *w55=w+7333, *w56=w+7343, *w57=w+7353;
  const casadi_real **arg1=arg+3, *cs, *wr00, *wr02;
  /* #0: @0 = input[0][0] */
  wr00 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w01 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr02 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = step_rk4(@0, @1, @2) */
  arg1[0]=wr00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #4: {@0, @4} = sample_rk4_1(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w04;
  if (casadi_f68(arg1, res1, iw, w, 0)) return 1;
  /* #5: {@5, @6} = sample_rk4_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w06;
  if (casadi_f68(arg1, res1, iw, w, 0)) return 1;
  /* #6: {@0, @7} = sample_rk4_1(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w07;
  if (casadi_f68(arg1, res1, iw, w, 0)) return 1;
  /* #7: {@5, @8} = sample_rk4_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w08;
  if (casadi_f68(arg1, res1, iw, w, 0)) return 1;
  /* #8: {@0, @9} = sample_rk4_1(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w09;
  if (casadi_f68(arg1, res1, iw, w, 0)) return 1;
  /* #9: {@5, @10} = sample_rk4_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w10;
  if (casadi_f68(arg1, res1, iw, w, 0)) return 1;
  /* #10: {@0, @11} = sample_rk4_1(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w11;
  if (casadi_f68(arg1, res1, iw, w, 0)) return 1;
  /* #11: {@5, @12} = sample_rk4_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w12;
  if (casadi_f68(arg1, res1, iw, w, 0)) return 1;
  /* #12: {@0, @13} = sample_rk4_1(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w13;
  if (casadi_f68(arg1, res1, iw, w, 0)) return 1;
  /* #13: {@5, @14} = sample_rk4_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w14;
  if (casadi_f68(arg1, res1, iw, w, 0)) return 1;
  /* #14: {@0, @15} = sample_rk4_1(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w15;
  if (casadi_f68(arg1, res1, iw, w, 0)) return 1;
  /* #15: {@5, @16} = sample_rk4_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w16;
  if (casadi_f68(arg1, res1, iw, w, 0)) return 1;
  /* #16: {@0, @17} = sample_rk4_1(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w17;
  if (casadi_f68(arg1, res1, iw, w, 0)) return 1;
  /* #17: {@5, @18} = sample_rk4_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w18;
  if (casadi_f68(arg1, res1, iw, w, 0)) return 1;
  /* #18: {@0, @19} = sample_rk4_1(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w19;
  if (casadi_f68(arg1, res1, iw, w, 0)) return 1;
  /* #19: {@5, @20} = sample_rk4_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w20;
  if (casadi_f68(arg1, res1, iw, w, 0)) return 1;
  /* #20: {@0, @21} = sample_rk4_1(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w21;
  if (casadi_f68(arg1, res1, iw, w, 0)) return 1;
  /* #21: {@5, @22} = sample_rk4_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w22;
  if (casadi_f68(arg1, res1, iw, w, 0)) return 1;
  /* #22: {@0, @23} = sample_rk4_1(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w23;
  if (casadi_f68(arg1, res1, iw, w, 0)) return 1;
  /* #23: {@5, @24} = sample_rk4_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w24;
  if (casadi_f68(arg1, res1, iw, w, 0)) return 1;
  /* #24: {@0, @25} = sample_rk4_1(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w25;
  if (casadi_f68(arg1, res1, iw, w, 0)) return 1;
  /* #25: {@5, @26} = sample_rk4_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w26;
  if (casadi_f68(arg1, res1, iw, w, 0)) return 1;
  /* #26: {@0, @27} = sample_rk4_1(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w27;
  if (casadi_f68(arg1, res1, iw, w, 0)) return 1;
  /* #27: {@5, @28} = sample_rk4_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w28;
  if (casadi_f68(arg1, res1, iw, w, 0)) return 1;
  /* #28: {@0, @29} = sample_rk4_1(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w29;
  if (casadi_f68(arg1, res1, iw, w, 0)) return 1;
  /* #29: {@5, @30} = sample_rk4_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w30;
  if (casadi_f68(arg1, res1, iw, w, 0)) return 1;
  /* #30: {@0, @31} = sample_rk4_1(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w31;
  if (casadi_f68(arg1, res1, iw, w, 0)) return 1;
  /* #31: {@5, @32} = sample_rk4_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w32;
  if (casadi_f68(arg1, res1, iw, w, 0)) return 1;
  /* #32: {@0, @33} = sample_rk4_1(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w33;
  if (casadi_f68(arg1, res1, iw, w, 0)) return 1;
  /* #33: {@5, @34} = sample_rk4_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w34;
  if (casadi_f68(arg1, res1, iw, w, 0)) return 1;
  /* #34: {@0, @35} = sample_rk4_1(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w35;
  if (casadi_f68(arg1, res1, iw, w, 0)) return 1;
  /* #35: {@5, @36} = sample_rk4_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w36;
  if (casadi_f68(arg1, res1, iw, w, 0)) return 1;
  /* #36: {@0, @37} = sample_rk4_1(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w37;
  if (casadi_f68(arg1, res1, iw, w, 0)) return 1;
  /* #37: {@5, @38} = sample_rk4_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w38;
  if (casadi_f68(arg1, res1, iw, w, 0)) return 1;
  /* #38: {@0, @39} = sample_rk4_1(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w39;
  if (casadi_f68(arg1, res1, iw, w, 0)) return 1;
  /* #39: {@5, @40} = sample_rk4_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w40;
  if (casadi_f68(arg1, res1, iw, w, 0)) return 1;
  /* #40: {@0, @41} = sample_rk4_1(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w41;
  if (casadi_f68(arg1, res1, iw, w, 0)) return 1;
  /* #41: {@5, @42} = sample_rk4_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w42;
  if (casadi_f68(arg1, res1, iw, w, 0)) return 1;
  /* #42: {@0, @43} = sample_rk4_1(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w43;
  if (casadi_f68(arg1, res1, iw, w, 0)) return 1;
  /* #43: {@5, @44} = sample_rk4_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w44;
  if (casadi_f68(arg1, res1, iw, w, 0)) return 1;
  /* #44: {@0, @45} = sample_rk4_1(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w45;
  if (casadi_f68(arg1, res1, iw, w, 0)) return 1;
  /* #45: {@5, @46} = sample_rk4_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w46;
  if (casadi_f68(arg1, res1, iw, w, 0)) return 1;
  /* #46: {@0, @47} = sample_rk4_1(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w47;
  if (casadi_f68(arg1, res1, iw, w, 0)) return 1;
  /* #47: {@5, @48} = sample_rk4_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w48;
  if (casadi_f68(arg1, res1, iw, w, 0)) return 1;
  /* #48: {@0, @49} = sample_rk4_1(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w49;
  if (casadi_f68(arg1, res1, iw, w, 0)) return 1;
  /* #49: {@5, @50} = sample_rk4_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w50;
  if (casadi_f68(arg1, res1, iw, w, 0)) return 1;
  /* #50: {@0, @51} = sample_rk4_1(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w51;
  if (casadi_f68(arg1, res1, iw, w, 0)) return 1;
  /* #51: {@5, @52} = sample_rk4_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w52;
  if (casadi_f68(arg1, res1, iw, w, 0)) return 1;
  /* #52: {@0, @53} = sample_rk4_1(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w53;
  if (casadi_f68(arg1, res1, iw, w, 0)) return 1;
  /* #53: output[0][0] = @0 */
  casadi_copy(w00, 31, res[0]);
  /* #54: @54 = @3[30] */
  for (rr=(&w54), cs=w03+30; cs!=w03+31; cs+=1) *rr++ = *cs;
  /* #55: @54 = (@54*@1) */
  w54 *= w01;
  /* #56: output[1][0] = @54 */
  if (res[1]) res[1][0] = w54;
  /* #57: @55 = @3[:10] */
  for (rr=w55, cs=w03+0; cs!=w03+10; cs+=1) *rr++ = *cs;
  /* #58: output[1][1] = @55 */
  if (res[1]) casadi_copy(w55, 10, res[1]+1);
  /* #59: @56 = @3[10:20] */
  for (rr=w56, cs=w03+10; cs!=w03+20; cs+=1) *rr++ = *cs;
  /* #60: output[1][2] = @56 */
  if (res[1]) casadi_copy(w56, 10, res[1]+11);
  /* #61: @57 = outputs(@55, @56, @54, @2) */
  arg1[0]=w55;
  arg1[1]=w56;
  arg1[2]=(&w54);
  arg1[3]=wr02;
  res1[0]=w57;
  if (casadi_f10(arg1, res1, iw, w, 0)) return 1;
  /* #62: output[1][3] = @57 */
  if (res[1]) casadi_copy(w57, 114, res[1]+21);
  /* #63: output[1][4] = @4 */
  if (res[1]) casadi_copy(w04, 135, res[1]+135);
  /* #64: output[1][5] = @6 */
  if (res[1]) casadi_copy(w06, 135, res[1]+270);
  /* #65: output[1][6] = @7 */
  if (res[1]) casadi_copy(w07, 135, res[1]+405);
  /* #66: output[1][7] = @8 */
  if (res[1]) casadi_copy(w08, 135, res[1]+540);
  /* #67: output[1][8] = @9 */
  if (res[1]) casadi_copy(w09, 135, res[1]+675);
  /* #68: output[1][9] = @10 */
  if (res[1]) casadi_copy(w10, 135, res[1]+810);
  /* #69: output[1][10] = @11 */
  if (res[1]) casadi_copy(w11, 135, res[1]+945);
  /* #70: output[1][11] = @12 */
  if (res[1]) casadi_copy(w12, 135, res[1]+1080);
  /* #71: output[1][12] = @13 */
  if (res[1]) casadi_copy(w13, 135, res[1]+1215);
  /* #72: output[1][13] = @14 */
  if (res[1]) casadi_copy(w14, 135, res[1]+1350);
  /* #73: output[1][14] = @15 */
  if (res[1]) casadi_copy(w15, 135, res[1]+1485);
  /* #74: output[1][15] = @16 */
  if (res[1]) casadi_copy(w16, 135, res[1]+1620);
  /* #75: output[1][16] = @17 */
  if (res[1]) casadi_copy(w17, 135, res[1]+1755);
  /* #76: output[1][17] = @18 */
  if (res[1]) casadi_copy(w18, 135, res[1]+1890);
  /* #77: output[1][18] = @19 */
  if (res[1]) casadi_copy(w19, 135, res[1]+2025);
  /* #78: output[1][19] = @20 */
  if (res[1]) casadi_copy(w20, 135, res[1]+2160);
  /* #79: output[1][20] = @21 */
  if (res[1]) casadi_copy(w21, 135, res[1]+2295);
  /* #80: output[1][21] = @22 */
  if (res[1]) casadi_copy(w22, 135, res[1]+2430);
  /* #81: output[1][22] = @23 */
  if (res[1]) casadi_copy(w23, 135, res[1]+2565);
  /* #82: output[1][23] = @24 */
  if (res[1]) casadi_copy(w24, 135, res[1]+2700);
  /* #83: output[1][24] = @25 */
  if (res[1]) casadi_copy(w25, 135, res[1]+2835);
  /* #84: output[1][25] = @26 */
  if (res[1]) casadi_copy(w26, 135, res[1]+2970);
  /* #85: output[1][26] = @27 */
  if (res[1]) casadi_copy(w27, 135, res[1]+3105);
  /* #86: output[1][27] = @28 */
  if (res[1]) casadi_copy(w28, 135, res[1]+3240);
  /* #87: output[1][28] = @29 */
  if (res[1]) casadi_copy(w29, 135, res[1]+3375);
  /* #88: output[1][29] = @30 */
  if (res[1]) casadi_copy(w30, 135, res[1]+3510);
  /* #89: output[1][30] = @31 */
  if (res[1]) casadi_copy(w31, 135, res[1]+3645);
  /* #90: output[1][31] = @32 */
  if (res[1]) casadi_copy(w32, 135, res[1]+3780);
  /* #91: output[1][32] = @33 */
  if (res[1]) casadi_copy(w33, 135, res[1]+3915);
  /* #92: output[1][33] = @34 */
  if (res[1]) casadi_copy(w34, 135, res[1]+4050);
  /* #93: output[1][34] = @35 */
  if (res[1]) casadi_copy(w35, 135, res[1]+4185);
  /* #94: output[1][35] = @36 */
  if (res[1]) casadi_copy(w36, 135, res[1]+4320);
  /* #95: output[1][36] = @37 */
  if (res[1]) casadi_copy(w37, 135, res[1]+4455);
  /* #96: output[1][37] = @38 */
  if (res[1]) casadi_copy(w38, 135, res[1]+4590);
  /* #97: output[1][38] = @39 */
  if (res[1]) casadi_copy(w39, 135, res[1]+4725);
  /* #98: output[1][39] = @40 */
  if (res[1]) casadi_copy(w40, 135, res[1]+4860);
  /* #99: output[1][40] = @41 */
  if (res[1]) casadi_copy(w41, 135, res[1]+4995);
  /* #100: output[1][41] = @42 */
  if (res[1]) casadi_copy(w42, 135, res[1]+5130);
  /* #101: output[1][42] = @43 */
  if (res[1]) casadi_copy(w43, 135, res[1]+5265);
  /* #102: output[1][43] = @44 */
  if (res[1]) casadi_copy(w44, 135, res[1]+5400);
  /* #103: output[1][44] = @45 */
  if (res[1]) casadi_copy(w45, 135, res[1]+5535);
  /* #104: output[1][45] = @46 */
  if (res[1]) casadi_copy(w46, 135, res[1]+5670);
  /* #105: output[1][46] = @47 */
  if (res[1]) casadi_copy(w47, 135, res[1]+5805);
  /* #106: output[1][47] = @48 */
  if (res[1]) casadi_copy(w48, 135, res[1]+5940);
  /* #107: output[1][48] = @49 */
  if (res[1]) casadi_copy(w49, 135, res[1]+6075);
  /* #108: output[1][49] = @50 */
  if (res[1]) casadi_copy(w50, 135, res[1]+6210);
  /* #109: output[1][50] = @51 */
  if (res[1]) casadi_copy(w51, 135, res[1]+6345);
  /* #110: output[1][51] = @52 */
  if (res[1]) casadi_copy(w52, 135, res[1]+6480);
  /* #111: output[1][52] = @53 */
  if (res[1]) casadi_copy(w53, 135, res[1]+6615);
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_rk4_1(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f67(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int chunk_rk4_1_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void chunk_rk4_1_release(int mem) {
}

CASADI_SYMBOL_EXPORT void chunk_rk4_1_incref(void) {
}

CASADI_SYMBOL_EXPORT void chunk_rk4_1_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int chunk_rk4_1_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int chunk_rk4_1_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real chunk_rk4_1_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* chunk_rk4_1_name_in(casadi_int i) {
  switch (i) {
    case 0: return "carry";
    case 1: return "dt";
    case 2: return "parameters";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* chunk_rk4_1_name_out(casadi_int i) {
  switch (i) {
    case 0: return "carry_end";
    case 1: return "samples";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* chunk_rk4_1_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s5;
    case 1: return casadi_s0;
    case 2: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* chunk_rk4_1_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s5;
    case 1: return casadi_s6;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int chunk_rk4_1_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 13;
  if (sz_res) *sz_res = 6;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 7467;
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_rk4_1_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 13*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 6*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 7467*sizeof(casadi_real);
  return 0;
}

/* steps_rk4_2:(carry[31],dt,parameters[65])->(carry_next[31]) */
static int casadi_f70(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+362, w1, *w3=w+393;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = step_rk4(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_rk4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #5: output[0][0] = @0 */
  casadi_copy(w0, 31, res[0]);
  return 0;
}

/* sample_rk4_2:(carry[31],dt,parameters[65])->(carry_next[31],row[135]) */
static int casadi_f71(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *rr, w1, *w3=w+490, w4, *w5=w+521, *w6=w+531, *w7=w+541;
  const casadi_real **arg1=arg+3, *cs, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = steps_rk4_2(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f70(arg1, res1, iw, w, 0)) return 1;
  /* #4: output[0][0] = @3 */
  casadi_copy(w3, 31, res[0]);
  /* #5: @4 = @3[30] */
  for (rr=(&w4), cs=w3+30; cs!=w3+31; cs+=1) *rr++ = *cs;
  /* #6: @4 = (@4*@1) */
  w4 *= w1;
  /* #7: output[1][0] = @4 */
  if (res[1]) res[1][0] = w4;
  /* #8: @5 = @3[:10] */
  for (rr=w5, cs=w3+0; cs!=w3+10; cs+=1) *rr++ = *cs;
  /* #9: output[1][1] = @5 */
  if (res[1]) casadi_copy(w5, 10, res[1]+1);
  /* #10: @6 = @3[10:20] */
  for (rr=w6, cs=w3+10; cs!=w3+20; cs+=1) *rr++ = *cs;
  /* #11: output[1][2] = @6 */
  if (res[1]) casadi_copy(w6, 10, res[1]+11);
  /* #12: @7 = outputs(@5, @6, @4, @2) */
  arg1[0]=w5;
  arg1[1]=w6;
  arg1[2]=(&w4);
  arg1[3]=wr2;
  res1[0]=w7;
  if (casadi_f10(arg1, res1, iw, w, 0)) return 1;
  /* #13: output[1][3] = @7 */
  if (res[1]) casadi_copy(w7, 114, res[1]+21);
  return 0;
}

/* chunk_rk4_2:(carry[31],dt,parameters[65])->(carry_end[31],samples[135x50]) */
static int casadi_f69(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *rr, *w00=w+753, w01, *w03=w+784, *w04=w+815, *w05=w+950, *w06=w+981, *w07=w+1116, *w08=w+1251, *w09=w+1386, *w10=w+1521;
  casadi_real *w11=w+1656, *w12=w+1791, *w13=w+1926, *w14=w+2061, *w15=w+2196, *w16=w+2331, *w17=w+2466, *w18=w+2601, *w19=w+2736, *w20=w+2871, *w21=w+3006, *w22=w+3141;
  casadi_real *w23=w+3276, *w24=w+3411, *w25=w+3546, *w26=w+3681, *w27=w+3816, *w28=w+3951, *w29=w+4086, *w30=w+4221, *w31=w+4356, *w32=w+4491, *w33=w+4626, *w34=w+4761;
  casadi_real *w35=w+4896, *w36=w+5031, *w37=w+5166, *w38=w+5301, *w39=w+5436, *w40=w+5571, *w41=w+5706, *w42=w+5841, *w43=w+5976, *w44=w+6111, *w45=w+6246, *w46=w+6381;
  casadi_real *w47=w+6516, *w48=w+6651, *w49=w+6786, *w50=w+6921, *w51=w+7056, *w52=w+7191, *w53=w+7326, w54, *w55=w+7461, *w56=w+7471, *w57=w+7481;
  const casadi_real **arg1=arg+3, *cs, *wr00, *wr02;
  /* #0: @0 = input[0][0] */
  wr00 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w01 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr02 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = steps_rk4_2(@0, @1, @2) */
  arg1[0]=wr00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  if (casadi_f70(arg1, res1, iw, w, 0)) return 1;
  /* #4: {@0, @4} = sample_rk4_2(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w04;
  if (casadi_f71(arg1, res1, iw, w, 0)) return 1;
  /* #5: {@5, @6} = sample_rk4_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w06;
  if (casadi_f71(arg1, res1, iw, w, 0)) return 1;
  /* #6: {@0, @7} = sample_rk4_2(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w07;
  if (casadi_f71(arg1, res1, iw, w, 0)) return 1;
  /* #7: {@5, @8} = sample_rk4_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w08;
  if (casadi_f71(arg1, res1, iw, w, 0)) return 1;
  /* #8: {@0, @9} = sample_rk4_2(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w09;
  if (casadi_f71(arg1, res1, iw, w, 0)) return 1;
  /* #9: {@5, @10} = sample_rk4_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w10;
  if (casadi_f71(arg1, res1, iw, w, 0)) return 1;
  /* #10: {@0, @11} = sample_rk4_2(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w11;
  if (casadi_f71(arg1, res1, iw, w, 0)) return 1;
  /* #11: {@5, @12} = sample_rk4_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w12;
  if (casadi_f71(arg1, res1, iw, w, 0)) return 1;
  /* #12: {@0, @13} = sample_rk4_2(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w13;
  if (casadi_f71(arg1, res1, iw, w, 0)) return 1;
  /* #13: {@5, @14} = sample_rk4_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w14;
  if (casadi_f71(arg1, res1, iw, w, 0)) return 1;
  /* #14: {@0, @15} = sample_rk4_2(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w15;
  if (casadi_f71(arg1, res1, iw, w, 0)) return 1;
  /* #15: {@5, @16} = sample_rk4_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w16;
  if (casadi_f71(arg1, res1, iw, w, 0)) return 1;
  /* #16: {@0, @17} = sample_rk4_2(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w17;
  if (casadi_f71(arg1, res1, iw, w, 0)) return 1;
  /* #17: {@5, @18} = sample_rk4_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w18;
  if (casadi_f71(arg1, res1, iw, w, 0)) return 1;
  /* #18: {@0, @19} = sample_rk4_2(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w19;
  if (casadi_f71(arg1, res1, iw, w, 0)) return 1;
  /* #19: {@5, @20} = sample_rk4_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w20;
  if (casadi_f71(arg1, res1, iw, w, 0)) return 1;
  /* #20: {@0, @21} = sample_rk4_2(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w21;
  if (casadi_f71(arg1, res1, iw, w, 0)) return 1;
  /* #21: {@5, @22} = sample_rk4_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w22;
  if (casadi_f71(arg1, res1, iw, w, 0)) return 1;
  /* #22: {@0, @23} = sample_rk4_2(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w23;
  if (casadi_f71(arg1, res1, iw, w, 0)) return 1;
  /* #23: {@5, @24} = sample_rk4_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w24;
  if (casadi_f71(arg1, res1, iw, w, 0)) return 1;
  /* #24: {@0, @25} = sample_rk4_2(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w25;
  if (casadi_f71(arg1, res1, iw, w, 0)) return 1;
  /* #25: {@5, @26} = sample_rk4_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w26;
  if (casadi_f71(arg1, res1, iw, w, 0)) return 1;
  /* #26: {@0, @27} = sample_rk4_2(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w27;
  if (casadi_f71(arg1, res1, iw, w, 0)) return 1;
  /* #27: {@5, @28} = sample_rk4_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w28;
  if (casadi_f71(arg1, res1, iw, w, 0)) return 1;
  /* #28: {@0, @29} = sample_rk4_2(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w29;
  if (casadi_f71(arg1, res1, iw, w, 0)) return 1;
  /* #29: {@5, @30} = sample_rk4_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w30;
  if (casadi_f71(arg1, res1, iw, w, 0)) return 1;
  /* #30: {@0, @31} = sample_rk4_2(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w31;
  if (casadi_f71(arg1, res1, iw, w, 0)) return 1;
  /* #31: {@5, @32} = sample_rk4_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w32;
  if (casadi_f71(arg1, res1, iw, w, 0)) return 1;
  /* #32: {@0, @33} = sample_rk4_2(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w33;
  if (casadi_f71(arg1, res1, iw, w, 0)) return 1;
  /* #33: {@5, @34} = sample_rk4_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w34;
  if (casadi_f71(arg1, res1, iw, w, 0)) return 1;
  /* #34: {@0, @35} = sample_rk4_2(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w35;
  if (casadi_f71(arg1, res1, iw, w, 0)) return 1;
  /* #35: {@5, @36} = sample_rk4_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w36;
  if (casadi_f71(arg1, res1, iw, w, 0)) return 1;
  /* #36: {@0, @37} = sample_rk4_2(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w37;
  if (casadi_f71(arg1, res1, iw, w, 0)) return 1;
  /* #37: {@5, @38} = sample_rk4_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w38;
  if (casadi_f71(arg1, res1, iw, w, 0)) return 1;
  /* #38: {@0, @39} = sample_rk4_2(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w39;
  if (casadi_f71(arg1, res1, iw, w, 0)) return 1;
  /* #39: {@5, @40} = sample_rk4_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w40;
  if (casadi_f71(arg1, res1, iw, w, 0)) return 1;
  /* #40: {@0, @41} = sample_rk4_2(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w41;
  if (casadi_f71(arg1, res1, iw, w, 0)) return 1;
  /* #41: {@5, @42} = sample_rk4_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w42;
  if (casadi_f71(arg1, res1, iw, w, 0)) return 1;
  /* #42: {@0, @43} = sample_rk4_2(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w43;
  if (casadi_f71(arg1, res1, iw, w, 0)) return 1;
  /* #43: {@5, @44} = sample_rk4_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w44;
  if (casadi_f71(arg1, res1, iw, w, 0)) return 1;
  /* #44: {@0, @45} = sample_rk4_2(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w45;
  if (casadi_f71(arg1, res1, iw, w, 0)) return 1;
  /* #45: {@5, @46} = sample_rk4_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w46;
  if (casadi_f71(arg1, res1, iw, w, 0)) return 1;
  /* #46: {@0, @47} = sample_rk4_2(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w47;
  if (casadi_f71(arg1, res1, iw, w, 0)) return 1;
  /* #47: {@5, @48} = sample_rk4_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w48;
  if (casadi_f71(arg1, res1, iw, w, 0)) return 1;
  /* #48: {@0, @49} = sample_rk4_2(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w49;
  if (casadi_f71(arg1, res1, iw, w, 0)) return 1;
  /* #49: {@5, @50} = sample_rk4_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w50;
  if (casadi_f71(arg1, res1, iw, w, 0)) return 1;
  /* #50: {@0, @51} = sample_rk4_2(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w51;
  if (casadi_f71(arg1, res1, iw, w, 0)) return 1;
  /* #51: {@5, @52} = sample_rk4_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w52;
  if (casadi_f71(arg1, res1, iw, w, 0)) return 1;
  /* #52: {@0, @53} = sample_rk4_2(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w53;
  if (casadi_f71(arg1, res1, iw, w, 0)) return 1;
  /* #53: output[0][0] = @0 */
  casadi_copy(w00, 31, res[0]);
  /* #54: @54 = @3[30] */
  for (rr=(&w54), cs=w03+30; cs!=w03+31; cs+=1) *rr++ = *cs;
  /* #55: @54 = (@54*@1) */
  w54 *= w01;
  /* #56: output[1][0] = @54 */
  if (res[1]) res[1][0] = w54;
  /* #57: @55 = @3[:10] */
  for (rr=w55, cs=w03+0; cs!=w03+10; cs+=1) *rr++ = *cs;
  /* #58: output[1][1] = @55 */
  if (res[1]) casadi_copy(w55, 10, res[1]+1);
  /* #59: @56 = @3[10:20] */
  for (rr=w56, cs=w03+10; cs!=w03+20; cs+=1) *rr++ = *cs;
  /* #60: output[1][2] = @56 */
  if (res[1]) casadi_copy(w56, 10, res[1]+11);
  /* #61: @57 = outputs(@55, @56, @54, @2) */
  arg1[0]=w55;
  arg1[1]=w56;
  arg1[2]=(&w54);
  arg1[3]=wr02;
  res1[0]=w57;
  if (casadi_f10(arg1, res1, iw, w, 0)) return 1;
  /* #62: output[1][3] = @57 */
  if (res[1]) casadi_copy(w57, 114, res[1]+21);
  /* #63: output[1][4] = @4 */
  if (res[1]) casadi_copy(w04, 135, res[1]+135);
  /* #64: output[1][5] = @6 */
  if (res[1]) casadi_copy(w06, 135, res[1]+270);
  /* #65: output[1][6] = @7 */
  if (res[1]) casadi_copy(w07, 135, res[1]+405);
  /* #66: output[1][7] = @8 */
  if (res[1]) casadi_copy(w08, 135, res[1]+540);
  /* #67: output[1][8] = @9 */
  if (res[1]) casadi_copy(w09, 135, res[1]+675);
  /* #68: output[1][9] = @10 */
  if (res[1]) casadi_copy(w10, 135, res[1]+810);
  /* #69: output[1][10] = @11 */
  if (res[1]) casadi_copy(w11, 135, res[1]+945);
  /* #70: output[1][11] = @12 */
  if (res[1]) casadi_copy(w12, 135, res[1]+1080);
  /* #71: output[1][12] = @13 */
  if (res[1]) casadi_copy(w13, 135, res[1]+1215);
  /* #72: output[1][13] = @14 */
  if (res[1]) casadi_copy(w14, 135, res[1]+1350);
  /* #73: output[1][14] = @15 */
  if (res[1]) casadi_copy(w15, 135, res[1]+1485);
  /* #74: output[1][15] = @16 */
  if (res[1]) casadi_copy(w16, 135, res[1]+1620);
  /* #75: output[1][16] = @17 */
  if (res[1]) casadi_copy(w17, 135, res[1]+1755);
  /* #76: output[1][17] = @18 */
  if (res[1]) casadi_copy(w18, 135, res[1]+1890);
  /* #77: output[1][18] = @19 */
  if (res[1]) casadi_copy(w19, 135, res[1]+2025);
  /* #78: output[1][19] = @20 */
  if (res[1]) casadi_copy(w20, 135, res[1]+2160);
  /* #79: output[1][20] = @21 */
  if (res[1]) casadi_copy(w21, 135, res[1]+2295);
  /* #80: output[1][21] = @22 */
  if (res[1]) casadi_copy(w22, 135, res[1]+2430);
  /* #81: output[1][22] = @23 */
  if (res[1]) casadi_copy(w23, 135, res[1]+2565);
  /* #82: output[1][23] = @24 */
  if (res[1]) casadi_copy(w24, 135, res[1]+2700);
  /* #83: output[1][24] = @25 */
  if (res[1]) casadi_copy(w25, 135, res[1]+2835);
  /* #84: output[1][25] = @26 */
  if (res[1]) casadi_copy(w26, 135, res[1]+2970);
  /* #85: output[1][26] = @27 */
  if (res[1]) casadi_copy(w27, 135, res[1]+3105);
  /* #86: output[1][27] = @28 */
  if (res[1]) casadi_copy(w28, 135, res[1]+3240);
  /* #87: output[1][28] = @29 */
  if (res[1]) casadi_copy(w29, 135, res[1]+3375);
  /* #88: output[1][29] = @30 */
  if (res[1]) casadi_copy(w30, 135, res[1]+3510);
  /* #89: output[1][30] = @31 */
  if (res[1]) casadi_copy(w31, 135, res[1]+3645);
  /* #90: output[1][31] = @32 */
  if (res[1]) casadi_copy(w32, 135, res[1]+3780);
  /* #91: output[1][32] = @33 */
  if (res[1]) casadi_copy(w33, 135, res[1]+3915);
  /* #92: output[1][33] = @34 */
  if (res[1]) casadi_copy(w34, 135, res[1]+4050);
  /* #93: output[1][34] = @35 */
  if (res[1]) casadi_copy(w35, 135, res[1]+4185);
  /* #94: output[1][35] = @36 */
  if (res[1]) casadi_copy(w36, 135, res[1]+4320);
  /* #95: output[1][36] = @37 */
  if (res[1]) casadi_copy(w37, 135, res[1]+4455);
  /* #96: output[1][37] = @38 */
  if (res[1]) casadi_copy(w38, 135, res[1]+4590);
  /* #97: output[1][38] = @39 */
  if (res[1]) casadi_copy(w39, 135, res[1]+4725);
  /* #98: output[1][39] = @40 */
  if (res[1]) casadi_copy(w40, 135, res[1]+4860);
  /* #99: output[1][40] = @41 */
  if (res[1]) casadi_copy(w41, 135, res[1]+4995);
  /* #100: output[1][41] = @42 */
  if (res[1]) casadi_copy(w42, 135, res[1]+5130);
  /* #101: output[1][42] = @43 */
  if (res[1]) casadi_copy(w43, 135, res[1]+5265);
  /* #102: output[1][43] = @44 */
  if (res[1]) casadi_copy(w44, 135, res[1]+5400);
  /* #103: output[1][44] = @45 */
  if (res[1]) casadi_copy(w45, 135, res[1]+5535);
  /* #104: output[1][45] = @46 */
  if (res[1]) casadi_copy(w46, 135, res[1]+5670);
  /* #105: output[1][46] = @47 */
  if (res[1]) casadi_copy(w47, 135, res[1]+5805);
  /* #106: output[1][47] = @48 */
  if (res[1]) casadi_copy(w48, 135, res[1]+5940);
  /* #107: output[1][48] = @49 */
  if (res[1]) casadi_copy(w49, 135, res[1]+6075);
  /* #108: output[1][49] = @50 */
  if (res[1]) casadi_copy(w50, 135, res[1]+6210);
  /* #109: output[1][50] = @51 */
  if (res[1]) casadi_copy(w51, 135, res[1]+6345);
  /* #110: output[1][51] = @52 */
  if (res[1]) casadi_copy(w52, 135, res[1]+6480);
  /* #111: output[1][52] = @53 */
  if (res[1]) casadi_copy(w53, 135, res[1]+6615);
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_rk4_2(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f69(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int chunk_rk4_2_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void chunk_rk4_2_release(int mem) {
}

CASADI_SYMBOL_EXPORT void chunk_rk4_2_incref(void) {
}

CASADI_SYMBOL_EXPORT void chunk_rk4_2_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int chunk_rk4_2_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int chunk_rk4_2_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real chunk_rk4_2_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* chunk_rk4_2_name_in(casadi_int i) {
  switch (i) {
    case 0: return "carry";
    case 1: return "dt";
    case 2: return "parameters";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* chunk_rk4_2_name_out(casadi_int i) {
  switch (i) {
    case 0: return "carry_end";
    case 1: return "samples";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* chunk_rk4_2_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s5;
    case 1: return casadi_s0;
    case 2: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* chunk_rk4_2_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s5;
    case 1: return casadi_s6;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int chunk_rk4_2_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 16;
  if (sz_res) *sz_res = 7;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 7595;
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_rk4_2_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 16*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 7*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 7595*sizeof(casadi_real);
  return 0;
}

/* steps_rk4_2:(carry[31],dt,parameters[65])->(carry_next[31]) */
static int casadi_f74(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+362, w1, *w3=w+393;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = step_rk4(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_rk4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #5: output[0][0] = @0 */
  casadi_copy(w0, 31, res[0]);
  return 0;
}

/* steps_rk4_5:(carry[31],dt,parameters[65])->(carry_next[31]) */
static int casadi_f73(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+490, w1, *w3=w+521;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = step_rk4(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_rk4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_rk4_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f74(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = step_rk4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #7: output[0][0] = @0 */
  casadi_copy(w0, 31, res[0]);
  return 0;
}

/* sample_rk4_5:(carry[31],dt,parameters[65])->(carry_next[31],row[135]) */
static int casadi_f75(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *rr, w1, *w3=w+618, w4, *w5=w+649, *w6=w+659, *w7=w+669;
  const casadi_real **arg1=arg+3, *cs, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = steps_rk4_5(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f73(arg1, res1, iw, w, 0)) return 1;
  /* #4: output[0][0] = @3 */
  casadi_copy(w3, 31, res[0]);
  /* #5: @4 = @3[30] */
  for (rr=(&w4), cs=w3+30; cs!=w3+31; cs+=1) *rr++ = *cs;
  /* #6: @4 = (@4*@1) */
  w4 *= w1;
  /* #7: output[1][0] = @4 */
  if (res[1]) res[1][0] = w4;
  /* #8: @5 = @3[:10] */
  for (rr=w5, cs=w3+0; cs!=w3+10; cs+=1) *rr++ = *cs;
  /* #9: output[1][1] = @5 */
  if (res[1]) casadi_copy(w5, 10, res[1]+1);
  /* #10: @6 = @3[10:20] */
  for (rr=w6, cs=w3+10; cs!=w3+20; cs+=1) *rr++ = *cs;
  /* #11: output[1][2] = @6 */
  if (res[1]) casadi_copy(w6, 10, res[1]+11);
  /* #12: @7 = outputs(@5, @6, @4, @2) */
  arg1[0]=w5;
  arg1[1]=w6;
  arg1[2]=(&w4);
  arg1[3]=wr2;
  res1[0]=w7;
  if (casadi_f10(arg1, res1, iw, w, 0)) return 1;
  /* #13: output[1][3] = @7 */
  if (res[1]) casadi_copy(w7, 114, res[1]+21);
  return 0;
}

/* chunk_rk4_5:(carry[31],dt,parameters[65])->(carry_end[31],samples[135x50]) */
static int casadi_f72(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *rr, *w00=w+881, w01, *w03=w+912, *w04=w+943, *w05=w+1078, *w06=w+1109, *w07=w+1244, *w08=w+1379, *w09=w+1514, *w10=w+1649;
  casadi_real *w11=w+1784, *w12=w+1919, *w13=w+2054, *w14=w+2189, *w15=w+2324, *w16=w+2459, *w17=w+2594, *w18=w+2729, *w19=w+2864, *w20=w+2999, *w21=w+3134, *w22=w+3269;
  casadi_real *w23=w+3404, *w24=w+3539, *w25=w+3674, *w26=w+3809, *w27=w+3944, *w28=w+4079, *w29=w+4214, *w30=w+4349, *w31=w+4484, *w32=w+4619, *w33=w+4754, *w34=w+4889;
  casadi_real *w35=w+5024, *w36=w+5159, *w37=w+5294, *w38=w+5429, *w39=w+5564, *w40=w+5699, *w41=w+5834, *w42=w+5969, *w43=w+6104, *w44=w+6239, *w45=w+6374, *w46=w+6509;
  casadi_real *w47=w+6644, *w48=w+6779, *w49=w+6914, *w50=w+7049, *w51=w+7184, *w52=w+7319, *w53=w+7454, w54, *w55=w+7589, *w56=w+7599, *w57=w+7609;
  const casadi_real **arg1=arg+3, *cs, *wr00, *wr02;
  /* #0: @0 = input[0][0] */
  wr00 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w01 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr02 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = steps_rk4_5(@0, @1, @2) */
  arg1[0]=wr00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  if (casadi_f73(arg1, res1, iw, w, 0)) return 1;
  /* #4: {@0, @4} = sample_rk4_5(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w04;
  if (casadi_f75(arg1, res1, iw, w, 0)) return 1;
  /* #5: {@5, @6} = sample_rk4_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w06;
  if (casadi_f75(arg1, res1, iw, w, 0)) return 1;
  /* #6: {@0, @7} = sample_rk4_5(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w07;
  if (casadi_f75(arg1, res1, iw, w, 0)) return 1;
  /* #7: {@5, @8} = sample_rk4_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w08;
  if (casadi_f75(arg1, res1, iw, w, 0)) return 1;
  /* #8: {@0, @9} = sample_rk4_5(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w09;
  if (casadi_f75(arg1, res1, iw, w, 0)) return 1;
  /* #9: {@5, @10} = sample_rk4_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w10;
  if (casadi_f75(arg1, res1, iw, w, 0)) return 1;
  /* #10: {@0, @11} = sample_rk4_5(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w11;
  if (casadi_f75(arg1, res1, iw, w, 0)) return 1;
  /* #11: {@5, @12} = sample_rk4_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w12;
  if (casadi_f75(arg1, res1, iw, w, 0)) return 1;
  /* #12: {@0, @13} = sample_rk4_5(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w13;
  if (casadi_f75(arg1, res1, iw, w, 0)) return 1;
  /* #13: {@5, @14} = sample_rk4_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w14;
  if (casadi_f75(arg1, res1, iw, w, 0)) return 1;
  /* #14: {@0, @15} = sample_rk4_5(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w15;
  if (casadi_f75(arg1, res1, iw, w, 0)) return 1;
  /* #15: {@5, @16} = sample_rk4_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w16;
  if (casadi_f75(arg1, res1, iw, w, 0)) return 1;
  /* #16: {@0, @17} = sample_rk4_5(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w17;
  if (casadi_f75(arg1, res1, iw, w, 0)) return 1;
  /* #17: {@5, @18} = sample_rk4_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w18;
  if (casadi_f75(arg1, res1, iw, w, 0)) return 1;
  /* #18: {@0, @19} = sample_rk4_5(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w19;
  if (casadi_f75(arg1, res1, iw, w, 0)) return 1;
  /* #19: {@5, @20} = sample_rk4_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w20;
  if (casadi_f75(arg1, res1, iw, w, 0)) return 1;
  /* #20: {@0, @21} = sample_rk4_5(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w21;
  if (casadi_f75(arg1, res1, iw, w, 0)) return 1;
  /* #21: {@5, @22} = sample_rk4_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w22;
  if (casadi_f75(arg1, res1, iw, w, 0)) return 1;
  /* #22: {@0, @23} = sample_rk4_5(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w23;
  if (casadi_f75(arg1, res1, iw, w, 0)) return 1;
  /* #23: {@5, @24} = sample_rk4_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w24;
  if (casadi_f75(arg1, res1, iw, w, 0)) return 1;
  /* #24: {@0, @25} = sample_rk4_5(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w25;
  if (casadi_f75(arg1, res1, iw, w, 0)) return 1;
  /* #25: {@5, @26} = sample_rk4_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w26;
  if (casadi_f75(arg1, res1, iw, w, 0)) return 1;
  /* #26: {@0, @27} = sample_rk4_5(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w27;
  if (casadi_f75(arg1, res1, iw, w, 0)) return 1;
  /* #27: {@5, @28} = sample_rk4_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w28;
  if (casadi_f75(arg1, res1, iw, w, 0)) return 1;
  /* #28: {@0, @29} = sample_rk4_5(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w29;
  if (casadi_f75(arg1, res1, iw, w, 0)) return 1;
  /* #29: {@5, @30} = sample_rk4_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w30;
  if (casadi_f75(arg1, res1, iw, w, 0)) return 1;
  /* #30: {@0, @31} = sample_rk4_5(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w31;
  if (casadi_f75(arg1, res1, iw, w, 0)) return 1;
  /* #31: {@5, @32} = sample_rk4_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w32;
  if (casadi_f75(arg1, res1, iw, w, 0)) return 1;
  /* #32: {@0, @33} = sample_rk4_5(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w33;
  if (casadi_f75(arg1, res1, iw, w, 0)) return 1;
  /* #33: {@5, @34} = sample_rk4_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w34;
  if (casadi_f75(arg1, res1, iw, w, 0)) return 1;
  /* #34: {@0, @35} = sample_rk4_5(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w35;
  if (casadi_f75(arg1, res1, iw, w, 0)) return 1;
  /* #35: {@5, @36} = sample_rk4_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w36;
  if (casadi_f75(arg1, res1, iw, w, 0)) return 1;
  /* #36: {@0, @37} = sample_rk4_5(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w37;
  if (casadi_f75(arg1, res1, iw, w, 0)) return 1;
  /* #37: {@5, @38} = sample_rk4_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w38;
  if (casadi_f75(arg1, res1, iw, w, 0)) return 1;
  /* #38: {@0, @39} = sample_rk4_5(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w39;
  if (casadi_f75(arg1, res1, iw, w, 0)) return 1;
  /* #39: {@5, @40} = sample_rk4_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w40;
  if (casadi_f75(arg1, res1, iw, w, 0)) return 1;
  /* #40: {@0, @41} = sample_rk4_5(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w41;
  if (casadi_f75(arg1, res1, iw, w, 0)) return 1;
  /* #41: {@5, @42} = sample_rk4_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w42;
  if (casadi_f75(arg1, res1, iw, w, 0)) return 1;
  /* #42: {@0, @43} = sample_rk4_5(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w43;
  if (casadi_f75(arg1, res1, iw, w, 0)) return 1;
  /* #43: {@5, @44} = sample_rk4_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w44;
  if (casadi_f75(arg1, res1, iw, w, 0)) return 1;
  /* #44: {@0, @45} = sample_rk4_5(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w45;
  if (casadi_f75(arg1, res1, iw, w, 0)) return 1;
  /* #45: {@5, @46} = sample_rk4_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w46;
  if (casadi_f75(arg1, res1, iw, w, 0)) return 1;
  /* #46: {@0, @47} = sample_rk4_5(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w47;
  if (casadi_f75(arg1, res1, iw, w, 0)) return 1;
  /* #47: {@5, @48} = sample_rk4_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w48;
  if (casadi_f75(arg1, res1, iw, w, 0)) return 1;
  /* #48: {@0, @49} = sample_rk4_5(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w49;
  if (casadi_f75(arg1, res1, iw, w, 0)) return 1;
  /* #49: {@5, @50} = sample_rk4_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w50;
  if (casadi_f75(arg1, res1, iw, w, 0)) return 1;
  /* #50: {@0, @51} = sample_rk4_5(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w51;
  if (casadi_f75(arg1, res1, iw, w, 0)) return 1;
  /* #51: {@5, @52} = sample_rk4_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w52;
  if (casadi_f75(arg1, res1, iw, w, 0)) return 1;
  /* #52: {@0, @53} = sample_rk4_5(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w53;
  if (casadi_f75(arg1, res1, iw, w, 0)) return 1;
  /* #53: output[0][0] = @0 */
  casadi_copy(w00, 31, res[0]);
  /* #54: @54 = @3[30] */
  for (rr=(&w54), cs=w03+30; cs!=w03+31; cs+=1) *rr++ = *cs;
  /* #55: @54 = (@54*@1) */
  w54 *= w01;
  /* #56: output[1][0] = @54 */
  if (res[1]) res[1][0] = w54;
  /* #57: @55 = @3[:10] */
  for (rr=w55, cs=w03+0; cs!=w03+10; cs+=1) *rr++ = *cs;
  /* #58: output[1][1] = @55 */
  if (res[1]) casadi_copy(w55, 10, res[1]+1);
  /* #59: @56 = @3[10:20] */
  for (rr=w56, cs=w03+10; cs!=w03+20; cs+=1) *rr++ = *cs;
  /* #60: output[1][2] = @56 */
  if (res[1]) casadi_copy(w56, 10, res[1]+11);
  /* #61: @57 = outputs(@55, @56, @54, @2) */
  arg1[0]=w55;
  arg1[1]=w56;
  arg1[2]=(&w54);
  arg1[3]=wr02;
  res1[0]=w57;
  if (casadi_f10(arg1, res1, iw, w, 0)) return 1;
  /* #62: output[1][3] = @57 */
  if (res[1]) casadi_copy(w57, 114, res[1]+21);
  /* #63: output[1][4] = @4 */
  if (res[1]) casadi_copy(w04, 135, res[1]+135);
  /* #64: output[1][5] = @6 */
  if (res[1]) casadi_copy(w06, 135, res[1]+270);
  /* #65: output[1][6] = @7 */
  if (res[1]) casadi_copy(w07, 135, res[1]+405);
  /* #66: output[1][7] = @8 */
  if (res[1]) casadi_copy(w08, 135, res[1]+540);
  /* #67: output[1][8] = @9 */
  if (res[1]) casadi_copy(w09, 135, res[1]+675);
  /* #68: output[1][9] = @10 */
  if (res[1]) casadi_copy(w10, 135, res[1]+810);
  /* #69: output[1][10] = @11 */
  if (res[1]) casadi_copy(w11, 135, res[1]+945);
  /* #70: output[1][11] = @12 */
  if (res[1]) casadi_copy(w12, 135, res[1]+1080);
  /* #71: output[1][12] = @13 */
  if (res[1]) casadi_copy(w13, 135, res[1]+1215);
  /* #72: output[1][13] = @14 */
  if (res[1]) casadi_copy(w14, 135, res[1]+1350);
  /* #73: output[1][14] = @15 */
  if (res[1]) casadi_copy(w15, 135, res[1]+1485);
  /* #74: output[1][15] = @16 */
  if (res[1]) casadi_copy(w16, 135, res[1]+1620);
  /* #75: output[1][16] = @17 */
  if (res[1]) casadi_copy(w17, 135, res[1]+1755);
  /* #76: output[1][17] = @18 */
  if (res[1]) casadi_copy(w18, 135, res[1]+1890);
  /* #77: output[1][18] = @19 */
  if (res[1]) casadi_copy(w19, 135, res[1]+2025);
  /* #78: output[1][19] = @20 */
  if (res[1]) casadi_copy(w20, 135, res[1]+2160);
  /* #79: output[1][20] = @21 */
  if (res[1]) casadi_copy(w21, 135, res[1]+2295);
  /* #80: output[1][21] = @22 */
  if (res[1]) casadi_copy(w22, 135, res[1]+2430);
  /* #81: output[1][22] = @23 */
  if (res[1]) casadi_copy(w23, 135, res[1]+2565);
  /* #82: output[1][23] = @24 */
  if (res[1]) casadi_copy(w24, 135, res[1]+2700);
  /* #83: output[1][24] = @25 */
  if (res[1]) casadi_copy(w25, 135, res[1]+2835);
  /* #84: output[1][25] = @26 */
  if (res[1]) casadi_copy(w26, 135, res[1]+2970);
  /* #85: output[1][26] = @27 */
  if (res[1]) casadi_copy(w27, 135, res[1]+3105);
  /* #86: output[1][27] = @28 */
  if (res[1]) casadi_copy(w28, 135, res[1]+3240);
  /* #87: output[1][28] = @29 */
  if (res[1]) casadi_copy(w29, 135, res[1]+3375);
  /* #88: output[1][29] = @30 */
  if (res[1]) casadi_copy(w30, 135, res[1]+3510);
  /* #89: output[1][30] = @31 */
  if (res[1]) casadi_copy(w31, 135, res[1]+3645);
  /* #90: output[1][31] = @32 */
  if (res[1]) casadi_copy(w32, 135, res[1]+3780);
  /* #91: output[1][32] = @33 */
  if (res[1]) casadi_copy(w33, 135, res[1]+3915);
  /* #92: output[1][33] = @34 */
  if (res[1]) casadi_copy(w34, 135, res[1]+4050);
  /* #93: output[1][34] = @35 */
  if (res[1]) casadi_copy(w35, 135, res[1]+4185);
  /* #94: output[1][35] = @36 */
  if (res[1]) casadi_copy(w36, 135, res[1]+4320);
  /* #95: output[1][36] = @37 */
  if (res[1]) casadi_copy(w37, 135, res[1]+4455);
  /* #96: output[1][37] = @38 */
  if (res[1]) casadi_copy(w38, 135, res[1]+4590);
  /* #97: output[1][38] = @39 */
  if (res[1]) casadi_copy(w39, 135, res[1]+4725);
  /* #98: output[1][39] = @40 */
  if (res[1]) casadi_copy(w40, 135, res[1]+4860);
  /* #99: output[1][40] = @41 */
  if (res[1]) casadi_copy(w41, 135, res[1]+4995);
  /* #100: output[1][41] = @42 */
  if (res[1]) casadi_copy(w42, 135, res[1]+5130);
  /* #101: output[1][42] = @43 */
  if (res[1]) casadi_copy(w43, 135, res[1]+5265);
  /* #102: output[1][43] = @44 */
  if (res[1]) casadi_copy(w44, 135, res[1]+5400);
  /* #103: output[1][44] = @45 */
  if (res[1]) casadi_copy(w45, 135, res[1]+5535);
  /* #104: output[1][45] = @46 */
  if (res[1]) casadi_copy(w46, 135, res[1]+5670);
  /* #105: output[1][46] = @47 */
  if (res[1]) casadi_copy(w47, 135, res[1]+5805);
  /* #106: output[1][47] = @48 */
  if (res[1]) casadi_copy(w48, 135, res[1]+5940);
  /* #107: output[1][48] = @49 */
  if (res[1]) casadi_copy(w49, 135, res[1]+6075);
  /* #108: output[1][49] = @50 */
  if (res[1]) casadi_copy(w50, 135, res[1]+6210);
  /* #109: output[1][50] = @51 */
  if (res[1]) casadi_copy(w51, 135, res[1]+6345);
  /* #110: output[1][51] = @52 */
  if (res[1]) casadi_copy(w52, 135, res[1]+6480);
  /* #111: output[1][52] = @53 */
  if (res[1]) casadi_copy(w53, 135, res[1]+6615);
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_rk4_5(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f72(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int chunk_rk4_5_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void chunk_rk4_5_release(int mem) {
}

CASADI_SYMBOL_EXPORT void chunk_rk4_5_incref(void) {
}

CASADI_SYMBOL_EXPORT void chunk_rk4_5_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int chunk_rk4_5_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int chunk_rk4_5_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real chunk_rk4_5_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* chunk_rk4_5_name_in(casadi_int i) {
  switch (i) {
    case 0: return "carry";
    case 1: return "dt";
    case 2: return "parameters";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* chunk_rk4_5_name_out(casadi_int i) {
  switch (i) {
    case 0: return "carry_end";
    case 1: return "samples";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* chunk_rk4_5_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s5;
    case 1: return casadi_s0;
    case 2: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* chunk_rk4_5_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s5;
    case 1: return casadi_s6;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int chunk_rk4_5_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 19;
  if (sz_res) *sz_res = 8;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 7723;
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_rk4_5_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 19*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 8*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 7723*sizeof(casadi_real);
  return 0;
}

/* steps_rk4_2:(carry[31],dt,parameters[65])->(carry_next[31]) */
static int casadi_f78(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+362, w1, *w3=w+393;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = step_rk4(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_rk4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #5: output[0][0] = @0 */
  casadi_copy(w0, 31, res[0]);
  return 0;
}

/* steps_rk4_4:(carry[31],dt,parameters[65])->(carry_next[31]) */
static int casadi_f79(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+490, w1, *w3=w+521;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = step_rk4(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_rk4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_rk4_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f78(arg1, res1, iw, w, 0)) return 1;
  /* #6: output[0][0] = @3 */
  casadi_copy(w3, 31, res[0]);
  return 0;
}

/* steps_rk4_10:(carry[31],dt,parameters[65])->(carry_next[31]) */
static int casadi_f77(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+618, w1, *w3=w+649;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = step_rk4(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_rk4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_rk4_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f78(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_rk4_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f79(arg1, res1, iw, w, 0)) return 1;
  /* #7: @3 = steps_rk4_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f78(arg1, res1, iw, w, 0)) return 1;
  /* #8: output[0][0] = @3 */
  casadi_copy(w3, 31, res[0]);
  return 0;
}

/* sample_rk4_10:(carry[31],dt,parameters[65])->(carry_next[31],row[135]) */
static int casadi_f80(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *rr, w1, *w3=w+746, w4, *w5=w+777, *w6=w+787, *w7=w+797;
  const casadi_real **arg1=arg+3, *cs, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = steps_rk4_10(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f77(arg1, res1, iw, w, 0)) return 1;
  /* #4: output[0][0] = @3 */
  casadi_copy(w3, 31, res[0]);
  /* #5: @4 = @3[30] */
  for (rr=(&w4), cs=w3+30; cs!=w3+31; cs+=1) *rr++ = *cs;
  /* #6: @4 = (@4*@1) */
  w4 *= w1;
  /* #7: output[1][0] = @4 */
  if (res[1]) res[1][0] = w4;
  /* #8: @5 = @3[:10] */
  for (rr=w5, cs=w3+0; cs!=w3+10; cs+=1) *rr++ = *cs;
  /* #9: output[1][1] = @5 */
  if (res[1]) casadi_copy(w5, 10, res[1]+1);
  /* #10: @6 = @3[10:20] */
  for (rr=w6, cs=w3+10; cs!=w3+20; cs+=1) *rr++ = *cs;
  /* #11: output[1][2] = @6 */
  if (res[1]) casadi_copy(w6, 10, res[1]+11);
  /* #12: @7 = outputs(@5, @6, @4, @2) */
  arg1[0]=w5;
  arg1[1]=w6;
  arg1[2]=(&w4);
  arg1[3]=wr2;
  res1[0]=w7;
  if (casadi_f10(arg1, res1, iw, w, 0)) return 1;
  /* #13: output[1][3] = @7 */
  if (res[1]) casadi_copy(w7, 114, res[1]+21);
  return 0;
}

/* chunk_rk4_10:(carry[31],dt,parameters[65])->(carry_end[31],samples[135x50]) */
static int casadi_f76(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *rr, *w00=w+1009, w01, *w03=w+1040, *w04=w+1071, *w05=w+1206, *w06=w+1237, *w07=w+1372, *w08=w+1507, *w09=w+1642, *w10=w+1777;
  casadi_real *w11=w+1912, *w12=w+2047, *w13=w+2182, *w14=w+2317, *w15=w+2452, *w16=w+2587, *w17=w+2722, *w18=w+2857, *w19=w+2992, *w20=w+3127, *w21=w+3262, *w22=w+3397;
  casadi_real *w23=w+3532, *w24=w+3667, *w25=w+3802, *w26=w+3937, *w27=w+4072, *w28=w+4207, *w29=w+4342, *w30=w+4477, *w31=w+4612, *w32=w+4747, *w33=w+4882, *w34=w+5017;
  casadi_real *w35=w+5152, *w36=w+5287, *w37=w+5422, *w38=w+5557, *w39=w+5692, *w40=w+5827, *w41=w+5962, *w42=w+6097, *w43=w+6232, *w44=w+6367, *w45=w+6502, *w46=w+6637;
  casadi_real *w47=w+6772, *w48=w+6907, *w49=w+7042, *w50=w+7177, *w51=w+7312, *w52=w+7447, *w53=w+7582, w54, *w55=w+7717, *w56=w+7727, *w57=w+7737;
  const casadi_real **arg1=arg+3, *cs, *wr00, *wr02;
  /* #0: @0 = input[0][0] */
  wr00 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w01 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr02 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = steps_rk4_10(@0, @1, @2) */
  arg1[0]=wr00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  if (casadi_f77(arg1, res1, iw, w, 0)) return 1;
  /* #4: {@0, @4} = sample_rk4_10(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w04;
  if (casadi_f80(arg1, res1, iw, w, 0)) return 1;
  /* #5: {@5, @6} = sample_rk4_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w06;
  if (casadi_f80(arg1, res1, iw, w, 0)) return 1;
  /* #6: {@0, @7} = sample_rk4_10(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w07;
  if (casadi_f80(arg1, res1, iw, w, 0)) return 1;
  /* #7: {@5, @8} = sample_rk4_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w08;
  if (casadi_f80(arg1, res1, iw, w, 0)) return 1;
  /* #8: {@0, @9} = sample_rk4_10(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w09;
  if (casadi_f80(arg1, res1, iw, w, 0)) return 1;
  /* #9: {@5, @10} = sample_rk4_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w10;
  if (casadi_f80(arg1, res1, iw, w, 0)) return 1;
  /* #10: {@0, @11} = sample_rk4_10(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w11;
  if (casadi_f80(arg1, res1, iw, w, 0)) return 1;
  /* #11: {@5, @12} = sample_rk4_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w12;
  if (casadi_f80(arg1, res1, iw, w, 0)) return 1;
  /* #12: {@0, @13} = sample_rk4_10(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w13;
  if (casadi_f80(arg1, res1, iw, w, 0)) return 1;
  /* #13: {@5, @14} = sample_rk4_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w14;
  if (casadi_f80(arg1, res1, iw, w, 0)) return 1;
  /* #14: {@0, @15} = sample_rk4_10(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w15;
  if (casadi_f80(arg1, res1, iw, w, 0)) return 1;
  /* #15: {@5, @16} = sample_rk4_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w16;
  if (casadi_f80(arg1, res1, iw, w, 0)) return 1;
  /* #16: {@0, @17} = sample_rk4_10(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w17;
  if (casadi_f80(arg1, res1, iw, w, 0)) return 1;
  /* #17: {@5, @18} = sample_rk4_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w18;
  if (casadi_f80(arg1, res1, iw, w, 0)) return 1;
  /* #18: {@0, @19} = sample_rk4_10(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w19;
  if (casadi_f80(arg1, res1, iw, w, 0)) return 1;
  /* #19: {@5, @20} = sample_rk4_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w20;
  if (casadi_f80(arg1, res1, iw, w, 0)) return 1;
  /* #20: {@0, @21} = sample_rk4_10(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w21;
  if (casadi_f80(arg1, res1, iw, w, 0)) return 1;
  /* #21: {@5, @22} = sample_rk4_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w22;
  if (casadi_f80(arg1, res1, iw, w, 0)) return 1;
  /* #22: {@0, @23} = sample_rk4_10(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w23;
  if (casadi_f80(arg1, res1, iw, w, 0)) return 1;
  /* #23: {@5, @24} = sample_rk4_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w24;
  if (casadi_f80(arg1, res1, iw, w, 0)) return 1;
  /* #24: {@0, @25} = sample_rk4_10(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w25;
  if (casadi_f80(arg1, res1, iw, w, 0)) return 1;
  /* #25: {@5, @26} = sample_rk4_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w26;
  if (casadi_f80(arg1, res1, iw, w, 0)) return 1;
  /* #26: {@0, @27} = sample_rk4_10(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w27;
  if (casadi_f80(arg1, res1, iw, w, 0)) return 1;
  /* #27: {@5, @28} = sample_rk4_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w28;
  if (casadi_f80(arg1, res1, iw, w, 0)) return 1;
  /* #28: {@0, @29} = sample_rk4_10(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w29;
  if (casadi_f80(arg1, res1, iw, w, 0)) return 1;
  /* #29: {@5, @30} = sample_rk4_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w30;
  if (casadi_f80(arg1, res1, iw, w, 0)) return 1;
  /* #30: {@0, @31} = sample_rk4_10(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w31;
  if (casadi_f80(arg1, res1, iw, w, 0)) return 1;
  /* #31: {@5, @32} = sample_rk4_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w32;
  if (casadi_f80(arg1, res1, iw, w, 0)) return 1;
  /* #32: {@0, @33} = sample_rk4_10(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w33;
  if (casadi_f80(arg1, res1, iw, w, 0)) return 1;
  /* #33: {@5, @34} = sample_rk4_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w34;
  if (casadi_f80(arg1, res1, iw, w, 0)) return 1;
  /* #34: {@0, @35} = sample_rk4_10(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w35;
  if (casadi_f80(arg1, res1, iw, w, 0)) return 1;
  /* #35: {@5, @36} = sample_rk4_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w36;
  if (casadi_f80(arg1, res1, iw, w, 0)) return 1;
  /* #36: {@0, @37} = sample_rk4_10(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w37;
  if (casadi_f80(arg1, res1, iw, w, 0)) return 1;
  /* #37: {@5, @38} = sample_rk4_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w38;
  if (casadi_f80(arg1, res1, iw, w, 0)) return 1;
  /* #38: {@0, @39} = sample_rk4_10(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w39;
  if (casadi_f80(arg1, res1, iw, w, 0)) return 1;
  /* #39: {@5, @40} = sample_rk4_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w40;
  if (casadi_f80(arg1, res1, iw, w, 0)) return 1;
  /* #40: {@0, @41} = sample_rk4_10(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w41;
  if (casadi_f80(arg1, res1, iw, w, 0)) return 1;
  /* #41: {@5, @42} = sample_rk4_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w42;
  if (casadi_f80(arg1, res1, iw, w, 0)) return 1;
  /* #42: {@0, @43} = sample_rk4_10(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w43;
  if (casadi_f80(arg1, res1, iw, w, 0)) return 1;
  /* #43: {@5, @44} = sample_rk4_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w44;
  if (casadi_f80(arg1, res1, iw, w, 0)) return 1;
  /* #44: {@0, @45} = sample_rk4_10(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w45;
  if (casadi_f80(arg1, res1, iw, w, 0)) return 1;
  /* #45: {@5, @46} = sample_rk4_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w46;
  if (casadi_f80(arg1, res1, iw, w, 0)) return 1;
  /* #46: {@0, @47} = sample_rk4_10(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w47;
  if (casadi_f80(arg1, res1, iw, w, 0)) return 1;
  /* #47: {@5, @48} = sample_rk4_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w48;
  if (casadi_f80(arg1, res1, iw, w, 0)) return 1;
  /* #48: {@0, @49} = sample_rk4_10(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w49;
  if (casadi_f80(arg1, res1, iw, w, 0)) return 1;
  /* #49: {@5, @50} = sample_rk4_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w50;
  if (casadi_f80(arg1, res1, iw, w, 0)) return 1;
  /* #50: {@0, @51} = sample_rk4_10(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w51;
  if (casadi_f80(arg1, res1, iw, w, 0)) return 1;
  /* #51: {@5, @52} = sample_rk4_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w52;
  if (casadi_f80(arg1, res1, iw, w, 0)) return 1;
  /* #52: {@0, @53} = sample_rk4_10(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w53;
  if (casadi_f80(arg1, res1, iw, w, 0)) return 1;
  /* #53: output[0][0] = @0 */
  casadi_copy(w00, 31, res[0]);
  /* #54: @54 = @3[30] */
  for (rr=(&w54), cs=w03+30; cs!=w03+31; cs+=1) *rr++ = *cs;
  /* #55: @54 = (@54*@1) */
  w54 *= w01;
  /* #56: output[1][0] = @54 */
  if (res[1]) res[1][0] = w54;
  /* #57: @55 = @3[:10] */
  for (rr=w55, cs=w03+0; cs!=w03+10; cs+=1) *rr++ = *cs;
  /* #58: output[1][1] = @55 */
  if (res[1]) casadi_copy(w55, 10, res[1]+1);
  /* #59: @56 = @3[10:20] */
  for (rr=w56, cs=w03+10; cs!=w03+20; cs+=1) *rr++ = *cs;
  /* #60: output[1][2] = @56 */
  if (res[1]) casadi_copy(w56, 10, res[1]+11);
  /* #61: @57 = outputs(@55, @56, @54, @2) */
  arg1[0]=w55;
  arg1[1]=w56;
  arg1[2]=(&w54);
  arg1[3]=wr02;
  res1[0]=w57;
  if (casadi_f10(arg1, res1, iw, w, 0)) return 1;
  /* #62: output[1][3] = @57 */
  if (res[1]) casadi_copy(w57, 114, res[1]+21);
  /* #63: output[1][4] = @4 */
  if (res[1]) casadi_copy(w04, 135, res[1]+135);
  /* #64: output[1][5] = @6 */
  if (res[1]) casadi_copy(w06, 135, res[1]+270);
  /* #65: output[1][6] = @7 */
  if (res[1]) casadi_copy(w07, 135, res[1]+405);
  /* #66: output[1][7] = @8 */
  if (res[1]) casadi_copy(w08, 135, res[1]+540);
  /* #67: output[1][8] = @9 */
  if (res[1]) casadi_copy(w09, 135, res[1]+675);
  /* #68: output[1][9] = @10 */
  if (res[1]) casadi_copy(w10, 135, res[1]+810);
  /* #69: output[1][10] = @11 */
  if (res[1]) casadi_copy(w11, 135, res[1]+945);
  /* #70: output[1][11] = @12 */
  if (res[1]) casadi_copy(w12, 135, res[1]+1080);
  /* #71: output[1][12] = @13 */
  if (res[1]) casadi_copy(w13, 135, res[1]+1215);
  /* #72: output[1][13] = @14 */
  if (res[1]) casadi_copy(w14, 135, res[1]+1350);
  /* #73: output[1][14] = @15 */
  if (res[1]) casadi_copy(w15, 135, res[1]+1485);
  /* #74: output[1][15] = @16 */
  if (res[1]) casadi_copy(w16, 135, res[1]+1620);
  /* #75: output[1][16] = @17 */
  if (res[1]) casadi_copy(w17, 135, res[1]+1755);
  /* #76: output[1][17] = @18 */
  if (res[1]) casadi_copy(w18, 135, res[1]+1890);
  /* #77: output[1][18] = @19 */
  if (res[1]) casadi_copy(w19, 135, res[1]+2025);
  /* #78: output[1][19] = @20 */
  if (res[1]) casadi_copy(w20, 135, res[1]+2160);
  /* #79: output[1][20] = @21 */
  if (res[1]) casadi_copy(w21, 135, res[1]+2295);
  /* #80: output[1][21] = @22 */
  if (res[1]) casadi_copy(w22, 135, res[1]+2430);
  /* #81: output[1][22] = @23 */
  if (res[1]) casadi_copy(w23, 135, res[1]+2565);
  /* #82: output[1][23] = @24 */
  if (res[1]) casadi_copy(w24, 135, res[1]+2700);
  /* #83: output[1][24] = @25 */
  if (res[1]) casadi_copy(w25, 135, res[1]+2835);
  /* #84: output[1][25] = @26 */
  if (res[1]) casadi_copy(w26, 135, res[1]+2970);
  /* #85: output[1][26] = @27 */
  if (res[1]) casadi_copy(w27, 135, res[1]+3105);
  /* #86: output[1][27] = @28 */
  if (res[1]) casadi_copy(w28, 135, res[1]+3240);
  /* #87: output[1][28] = @29 */
  if (res[1]) casadi_copy(w29, 135, res[1]+3375);
  /* #88: output[1][29] = @30 */
  if (res[1]) casadi_copy(w30, 135, res[1]+3510);
  /* #89: output[1][30] = @31 */
  if (res[1]) casadi_copy(w31, 135, res[1]+3645);
  /* #90: output[1][31] = @32 */
  if (res[1]) casadi_copy(w32, 135, res[1]+3780);
  /* #91: output[1][32] = @33 */
  if (res[1]) casadi_copy(w33, 135, res[1]+3915);
  /* #92: output[1][33] = @34 */
  if (res[1]) casadi_copy(w34, 135, res[1]+4050);
  /* #93: output[1][34] = @35 */
  if (res[1]) casadi_copy(w35, 135, res[1]+4185);
  /* #94: output[1][35] = @36 */
  if (res[1]) casadi_copy(w36, 135, res[1]+4320);
  /* #95: output[1][36] = @37 */
  if (res[1]) casadi_copy(w37, 135, res[1]+4455);
  /* #96: output[1][37] = @38 */
  if (res[1]) casadi_copy(w38, 135, res[1]+4590);
  /* #97: output[1][38] = @39 */
  if (res[1]) casadi_copy(w39, 135, res[1]+4725);
  /* #98: output[1][39] = @40 */
  if (res[1]) casadi_copy(w40, 135, res[1]+4860);
  /* #99: output[1][40] = @41 */
  if (res[1]) casadi_copy(w41, 135, res[1]+4995);
  /* #100: output[1][41] = @42 */
  if (res[1]) casadi_copy(w42, 135, res[1]+5130);
  /* #101: output[1][42] = @43 */
  if (res[1]) casadi_copy(w43, 135, res[1]+5265);
  /* #102: output[1][43] = @44 */
  if (res[1]) casadi_copy(w44, 135, res[1]+5400);
  /* #103: output[1][44] = @45 */
  if (res[1]) casadi_copy(w45, 135, res[1]+5535);
  /* #104: output[1][45] = @46 */
  if (res[1]) casadi_copy(w46, 135, res[1]+5670);
  /* #105: output[1][46] = @47 */
  if (res[1]) casadi_copy(w47, 135, res[1]+5805);
  /* #106: output[1][47] = @48 */
  if (res[1]) casadi_copy(w48, 135, res[1]+5940);
  /* #107: output[1][48] = @49 */
  if (res[1]) casadi_copy(w49, 135, res[1]+6075);
  /* #108: output[1][49] = @50 */
  if (res[1]) casadi_copy(w50, 135, res[1]+6210);
  /* #109: output[1][50] = @51 */
  if (res[1]) casadi_copy(w51, 135, res[1]+6345);
  /* #110: output[1][51] = @52 */
  if (res[1]) casadi_copy(w52, 135, res[1]+6480);
  /* #111: output[1][52] = @53 */
  if (res[1]) casadi_copy(w53, 135, res[1]+6615);
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_rk4_10(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f76(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int chunk_rk4_10_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void chunk_rk4_10_release(int mem) {
}

CASADI_SYMBOL_EXPORT void chunk_rk4_10_incref(void) {
}

CASADI_SYMBOL_EXPORT void chunk_rk4_10_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int chunk_rk4_10_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int chunk_rk4_10_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real chunk_rk4_10_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* chunk_rk4_10_name_in(casadi_int i) {
  switch (i) {
    case 0: return "carry";
    case 1: return "dt";
    case 2: return "parameters";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* chunk_rk4_10_name_out(casadi_int i) {
  switch (i) {
    case 0: return "carry_end";
    case 1: return "samples";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* chunk_rk4_10_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s5;
    case 1: return casadi_s0;
    case 2: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* chunk_rk4_10_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s5;
    case 1: return casadi_s6;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int chunk_rk4_10_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 22;
  if (sz_res) *sz_res = 9;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 7851;
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_rk4_10_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 22*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 9*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 7851*sizeof(casadi_real);
  return 0;
}

/* steps_rk4_2:(carry[31],dt,parameters[65])->(carry_next[31]) */
static int casadi_f83(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+362, w1, *w3=w+393;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = step_rk4(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_rk4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #5: output[0][0] = @0 */
  casadi_copy(w0, 31, res[0]);
  return 0;
}

/* steps_rk4_4:(carry[31],dt,parameters[65])->(carry_next[31]) */
static int casadi_f84(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+490, w1, *w3=w+521;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = step_rk4(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_rk4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_rk4_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f83(arg1, res1, iw, w, 0)) return 1;
  /* #6: output[0][0] = @3 */
  casadi_copy(w3, 31, res[0]);
  return 0;
}

/* steps_rk4_8:(carry[31],dt,parameters[65])->(carry_next[31]) */
static int casadi_f85(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+618, w1, *w3=w+649;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = step_rk4(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_rk4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_rk4_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f83(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_rk4_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f84(arg1, res1, iw, w, 0)) return 1;
  /* #7: output[0][0] = @0 */
  casadi_copy(w0, 31, res[0]);
  return 0;
}

/* steps_rk4_20:(carry[31],dt,parameters[65])->(carry_next[31]) */
static int casadi_f82(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+746, w1, *w3=w+777;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = step_rk4(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_rk4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_rk4_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f83(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_rk4_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f84(arg1, res1, iw, w, 0)) return 1;
  /* #7: @3 = steps_rk4_8(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f85(arg1, res1, iw, w, 0)) return 1;
  /* #8: @0 = steps_rk4_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f84(arg1, res1, iw, w, 0)) return 1;
  /* #9: output[0][0] = @0 */
  casadi_copy(w0, 31, res[0]);
  return 0;
}

/* sample_rk4_20:(carry[31],dt,parameters[65])->(carry_next[31],row[135]) */
static int casadi_f86(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *rr, w1, *w3=w+874, w4, *w5=w+905, *w6=w+915, *w7=w+925;
  const casadi_real **arg1=arg+3, *cs, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = steps_rk4_20(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f82(arg1, res1, iw, w, 0)) return 1;
  /* #4: output[0][0] = @3 */
  casadi_copy(w3, 31, res[0]);
  /* #5: @4 = @3[30] */
  for (rr=(&w4), cs=w3+30; cs!=w3+31; cs+=1) *rr++ = *cs;
  /* #6: @4 = (@4*@1) */
  w4 *= w1;
  /* #7: output[1][0] = @4 */
  if (res[1]) res[1][0] = w4;
  /* #8: @5 = @3[:10] */
  for (rr=w5, cs=w3+0; cs!=w3+10; cs+=1) *rr++ = *cs;
  /* #9: output[1][1] = @5 */
  if (res[1]) casadi_copy(w5, 10, res[1]+1);
  /* #10: @6 = @3[10:20] */
  for (rr=w6, cs=w3+10; cs!=w3+20; cs+=1) *rr++ = *cs;
  /* #11: output[1][2] = @6 */
  if (res[1]) casadi_copy(w6, 10, res[1]+11);
  /* #12: @7 = outputs(@5, @6, @4, @2) */
  arg1[0]=w5;
  arg1[1]=w6;
  arg1[2]=(&w4);
  arg1[3]=wr2;
  res1[0]=w7;
  if (casadi_f10(arg1, res1, iw, w, 0)) return 1;
  /* #13: output[1][3] = @7 */
  if (res[1]) casadi_copy(w7, 114, res[1]+21);
  return 0;
}

/* chunk_rk4_20:(carry[31],dt,parameters[65])->(carry_end[31],samples[135x50]) */
static int casadi_f81(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *rr, *w00=w+1137, w01, *w03=w+1168, *w04=w+1199, *w05=w+1334, *w06=w+1365, *w07=w+1500, *w08=w+1635, *w09=w+1770, *w10=w+1905;
  casadi_real *w11=w+2040, *w12=w+2175, *w13=w+2310, *w14=w+2445, *w15=w+2580, *w16=w+2715, *w17=w+2850, *w18=w+2985, *w19=w+3120, *w20=w+3255, *w21=w+3390, *w22=w+3525;
  casadi_real *w23=w+3660, *w24=w+3795, *w25=w+3930, *w26=w+4065, *w27=w+4200, *w28=w+4335, *w29=w+4470, *w30=w+4605, *w31=w+4740, *w32=w+4875, *w33=w+5010, *w34=w+5145;
  casadi_real *w35=w+5280, *w36=w+5415, *w37=w+5550, *w38=w+5685, *w39=w+5820, *w40=w+5955, *w41=w+6090, *w42=w+6225, *w43=w+6360, *w44=w+6495, *w45=w+6630, *w46=w+6765;
  casadi_real *w47=w+6900, *w48=w+7035, *w49=w+7170, *w50=w+7305, *w51=w+7440, *w52=w+7575, *w53=w+7710, w54, *w55=w+7845, *w56=w+7855, *w57=w+7865;
  const casadi_real **arg1=arg+3, *cs, *wr00, *wr02;
  /* #0: @0 = input[0][0] */
  wr00 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w01 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr02 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = steps_rk4_20(@0, @1, @2) */
  arg1[0]=wr00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  if (casadi_f82(arg1, res1, iw, w, 0)) return 1;
  /* #4: {@0, @4} = sample_rk4_20(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w04;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #5: {@5, @6} = sample_rk4_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w06;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #6: {@0, @7} = sample_rk4_20(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w07;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #7: {@5, @8} = sample_rk4_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w08;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #8: {@0, @9} = sample_rk4_20(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w09;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #9: {@5, @10} = sample_rk4_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w10;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #10: {@0, @11} = sample_rk4_20(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w11;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #11: {@5, @12} = sample_rk4_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w12;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #12: {@0, @13} = sample_rk4_20(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w13;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #13: {@5, @14} = sample_rk4_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w14;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #14: {@0, @15} = sample_rk4_20(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w15;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #15: {@5, @16} = sample_rk4_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w16;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #16: {@0, @17} = sample_rk4_20(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w17;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #17: {@5, @18} = sample_rk4_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w18;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #18: {@0, @19} = sample_rk4_20(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w19;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #19: {@5, @20} = sample_rk4_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w20;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #20: {@0, @21} = sample_rk4_20(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w21;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #21: {@5, @22} = sample_rk4_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w22;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #22: {@0, @23} = sample_rk4_20(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w23;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #23: {@5, @24} = sample_rk4_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w24;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #24: {@0, @25} = sample_rk4_20(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w25;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #25: {@5, @26} = sample_rk4_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w26;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #26: {@0, @27} = sample_rk4_20(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w27;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #27: {@5, @28} = sample_rk4_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w28;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #28: {@0, @29} = sample_rk4_20(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w29;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #29: {@5, @30} = sample_rk4_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w30;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #30: {@0, @31} = sample_rk4_20(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w31;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #31: {@5, @32} = sample_rk4_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w32;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #32: {@0, @33} = sample_rk4_20(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w33;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #33: {@5, @34} = sample_rk4_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w34;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #34: {@0, @35} = sample_rk4_20(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w35;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #35: {@5, @36} = sample_rk4_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w36;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #36: {@0, @37} = sample_rk4_20(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w37;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #37: {@5, @38} = sample_rk4_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w38;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #38: {@0, @39} = sample_rk4_20(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w39;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #39: {@5, @40} = sample_rk4_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w40;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #40: {@0, @41} = sample_rk4_20(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w41;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #41: {@5, @42} = sample_rk4_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w42;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #42: {@0, @43} = sample_rk4_20(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w43;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #43: {@5, @44} = sample_rk4_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w44;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #44: {@0, @45} = sample_rk4_20(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w45;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #45: {@5, @46} = sample_rk4_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w46;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #46: {@0, @47} = sample_rk4_20(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w47;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #47: {@5, @48} = sample_rk4_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w48;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #48: {@0, @49} = sample_rk4_20(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w49;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #49: {@5, @50} = sample_rk4_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w50;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #50: {@0, @51} = sample_rk4_20(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w51;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #51: {@5, @52} = sample_rk4_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w52;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #52: {@0, @53} = sample_rk4_20(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w53;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #53: output[0][0] = @0 */
  casadi_copy(w00, 31, res[0]);
  /* #54: @54 = @3[30] */
  for (rr=(&w54), cs=w03+30; cs!=w03+31; cs+=1) *rr++ = *cs;
  /* #55: @54 = (@54*@1) */
  w54 *= w01;
  /* #56: output[1][0] = @54 */
  if (res[1]) res[1][0] = w54;
  /* #57: @55 = @3[:10] */
  for (rr=w55, cs=w03+0; cs!=w03+10; cs+=1) *rr++ = *cs;
  /* #58: output[1][1] = @55 */
  if (res[1]) casadi_copy(w55, 10, res[1]+1);
  /* #59: @56 = @3[10:20] */
  for (rr=w56, cs=w03+10; cs!=w03+20; cs+=1) *rr++ = *cs;
  /* #60: output[1][2] = @56 */
  if (res[1]) casadi_copy(w56, 10, res[1]+11);
  /* #61: @57 = outputs(@55, @56, @54, @2) */
  arg1[0]=w55;
  arg1[1]=w56;
  arg1[2]=(&w54);
  arg1[3]=wr02;
  res1[0]=w57;
  if (casadi_f10(arg1, res1, iw, w, 0)) return 1;
  /* #62: output[1][3] = @57 */
  if (res[1]) casadi_copy(w57, 114, res[1]+21);
  /* #63: output[1][4] = @4 */
  if (res[1]) casadi_copy(w04, 135, res[1]+135);
  /* #64: output[1][5] = @6 */
  if (res[1]) casadi_copy(w06, 135, res[1]+270);
  /* #65: output[1][6] = @7 */
  if (res[1]) casadi_copy(w07, 135, res[1]+405);
  /* #66: output[1][7] = @8 */
  if (res[1]) casadi_copy(w08, 135, res[1]+540);
  /* #67: output[1][8] = @9 */
  if (res[1]) casadi_copy(w09, 135, res[1]+675);
  /* #68: output[1][9] = @10 */
  if (res[1]) casadi_copy(w10, 135, res[1]+810);
  /* #69: output[1][10] = @11 */
  if (res[1]) casadi_copy(w11, 135, res[1]+945);
  /* #70: output[1][11] = @12 */
  if (res[1]) casadi_copy(w12, 135, res[1]+1080);
  /* #71: output[1][12] = @13 */
  if (res[1]) casadi_copy(w13, 135, res[1]+1215);
  /* #72: output[1][13] = @14 */
  if (res[1]) casadi_copy(w14, 135, res[1]+1350);
  /* #73: output[1][14] = @15 */
  if (res[1]) casadi_copy(w15, 135, res[1]+1485);
  /* #74: output[1][15] = @16 */
  if (res[1]) casadi_copy(w16, 135, res[1]+1620);
  /* #75: output[1][16] = @17 */
  if (res[1]) casadi_copy(w17, 135, res[1]+1755);
  /* #76: output[1][17] = @18 */
  if (res[1]) casadi_copy(w18, 135, res[1]+1890);
  /* #77: output[1][18] = @19 */
  if (res[1]) casadi_copy(w19, 135, res[1]+2025);
  /* #78: output[1][19] = @20 */
  if (res[1]) casadi_copy(w20, 135, res[1]+2160);
  /* #79: output[1][20] = @21 */
  if (res[1]) casadi_copy(w21, 135, res[1]+2295);
  /* #80: output[1][21] = @22 */
  if (res[1]) casadi_copy(w22, 135, res[1]+2430);
  /* #81: output[1][22] = @23 */
  if (res[1]) casadi_copy(w23, 135, res[1]+2565);
  /* #82: output[1][23] = @24 */
  if (res[1]) casadi_copy(w24, 135, res[1]+2700);
  /* #83: output[1][24] = @25 */
  if (res[1]) casadi_copy(w25, 135, res[1]+2835);
  /* #84: output[1][25] = @26 */
  if (res[1]) casadi_copy(w26, 135, res[1]+2970);
  /* #85: output[1][26] = @27 */
  if (res[1]) casadi_copy(w27, 135, res[1]+3105);
  /* #86: output[1][27] = @28 */
  if (res[1]) casadi_copy(w28, 135, res[1]+3240);
  /* #87: output[1][28] = @29 */
  if (res[1]) casadi_copy(w29, 135, res[1]+3375);
  /* #88: output[1][29] = @30 */
  if (res[1]) casadi_copy(w30, 135, res[1]+3510);
  /* #89: output[1][30] = @31 */
  if (res[1]) casadi_copy(w31, 135, res[1]+3645);
  /* #90: output[1][31] = @32 */
  if (res[1]) casadi_copy(w32, 135, res[1]+3780);
  /* #91: output[1][32] = @33 */
  if (res[1]) casadi_copy(w33, 135, res[1]+3915);
  /* #92: output[1][33] = @34 */
  if (res[1]) casadi_copy(w34, 135, res[1]+4050);
  /* #93: output[1][34] = @35 */
  if (res[1]) casadi_copy(w35, 135, res[1]+4185);
  /* #94: output[1][35] = @36 */
  if (res[1]) casadi_copy(w36, 135, res[1]+4320);
  /* #95: output[1][36] = @37 */
  if (res[1]) casadi_copy(w37, 135, res[1]+4455);
  /* #96: output[1][37] = @38 */
  if (res[1]) casadi_copy(w38, 135, res[1]+4590);
  /* #97: output[1][38] = @39 */
  if (res[1]) casadi_copy(w39, 135, res[1]+4725);
  /* #98: output[1][39] = @40 */
  if (res[1]) casadi_copy(w40, 135, res[1]+4860);
  /* #99: output[1][40] = @41 */
  if (res[1]) casadi_copy(w41, 135, res[1]+4995);
  /* #100: output[1][41] = @42 */
  if (res[1]) casadi_copy(w42, 135, res[1]+5130);
  /* #101: output[1][42] = @43 */
  if (res[1]) casadi_copy(w43, 135, res[1]+5265);
  /* #102: output[1][43] = @44 */
  if (res[1]) casadi_copy(w44, 135, res[1]+5400);
  /* #103: output[1][44] = @45 */
  if (res[1]) casadi_copy(w45, 135, res[1]+5535);
  /* #104: output[1][45] = @46 */
  if (res[1]) casadi_copy(w46, 135, res[1]+5670);
  /* #105: output[1][46] = @47 */
  if (res[1]) casadi_copy(w47, 135, res[1]+5805);
  /* #106: output[1][47] = @48 */
  if (res[1]) casadi_copy(w48, 135, res[1]+5940);
  /* #107: output[1][48] = @49 */
  if (res[1]) casadi_copy(w49, 135, res[1]+6075);
  /* #108: output[1][49] = @50 */
  if (res[1]) casadi_copy(w50, 135, res[1]+6210);
  /* #109: output[1][50] = @51 */
  if (res[1]) casadi_copy(w51, 135, res[1]+6345);
  /* #110: output[1][51] = @52 */
  if (res[1]) casadi_copy(w52, 135, res[1]+6480);
  /* #111: output[1][52] = @53 */
  if (res[1]) casadi_copy(w53, 135, res[1]+6615);
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_rk4_20(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f81(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int chunk_rk4_20_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void chunk_rk4_20_release(int mem) {
}

CASADI_SYMBOL_EXPORT void chunk_rk4_20_incref(void) {
}

CASADI_SYMBOL_EXPORT void chunk_rk4_20_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int chunk_rk4_20_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int chunk_rk4_20_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real chunk_rk4_20_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* chunk_rk4_20_name_in(casadi_int i) {
  switch (i) {
    case 0: return "carry";
    case 1: return "dt";
    case 2: return "parameters";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* chunk_rk4_20_name_out(casadi_int i) {
  switch (i) {
    case 0: return "carry_end";
    case 1: return "samples";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* chunk_rk4_20_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s5;
    case 1: return casadi_s0;
    case 2: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* chunk_rk4_20_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s5;
    case 1: return casadi_s6;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int chunk_rk4_20_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 25;
  if (sz_res) *sz_res = 10;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 7979;
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_rk4_20_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 25*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 10*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 7979*sizeof(casadi_real);
  return 0;
}

/* steps_rk4_2:(carry[31],dt,parameters[65])->(carry_next[31]) */
static int casadi_f89(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+362, w1, *w3=w+393;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = step_rk4(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_rk4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #5: output[0][0] = @0 */
  casadi_copy(w0, 31, res[0]);
  return 0;
}

/* steps_rk4_4:(carry[31],dt,parameters[65])->(carry_next[31]) */
static int casadi_f90(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+490, w1, *w3=w+521;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = step_rk4(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_rk4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_rk4_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f89(arg1, res1, iw, w, 0)) return 1;
  /* #6: output[0][0] = @3 */
  casadi_copy(w3, 31, res[0]);
  return 0;
}

/* steps_rk4_8:(carry[31],dt,parameters[65])->(carry_next[31]) */
static int casadi_f91(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+618, w1, *w3=w+649;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = step_rk4(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_rk4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_rk4_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f89(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_rk4_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f90(arg1, res1, iw, w, 0)) return 1;
  /* #7: output[0][0] = @0 */
  casadi_copy(w0, 31, res[0]);
  return 0;
}

/* steps_rk4_16:(carry[31],dt,parameters[65])->(carry_next[31]) */
static int casadi_f92(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+746, w1, *w3=w+777;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = step_rk4(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_rk4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_rk4_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f89(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_rk4_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f90(arg1, res1, iw, w, 0)) return 1;
  /* #7: @3 = steps_rk4_8(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f91(arg1, res1, iw, w, 0)) return 1;
  /* #8: output[0][0] = @3 */
  casadi_copy(w3, 31, res[0]);
  return 0;
}

/* steps_rk4_50:(carry[31],dt,parameters[65])->(carry_next[31]) */
static int casadi_f88(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+874, w1, *w3=w+905;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = step_rk4(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_rk4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_rk4_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f89(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_rk4_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f90(arg1, res1, iw, w, 0)) return 1;
  /* #7: @3 = steps_rk4_8(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f91(arg1, res1, iw, w, 0)) return 1;
  /* #8: @0 = steps_rk4_16(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f92(arg1, res1, iw, w, 0)) return 1;
  /* #9: @3 = steps_rk4_16(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f92(arg1, res1, iw, w, 0)) return 1;
  /* #10: @0 = steps_rk4_2(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f89(arg1, res1, iw, w, 0)) return 1;
  /* #11: output[0][0] = @0 */
  casadi_copy(w0, 31, res[0]);
  return 0;
}

/* sample_rk4_50:(carry[31],dt,parameters[65])->(carry_next[31],row[135]) */
static int casadi_f93(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *rr, w1, *w3=w+1002, w4, *w5=w+1033, *w6=w+1043, *w7=w+1053;
  const casadi_real **arg1=arg+3, *cs, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = steps_rk4_50(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f88(arg1, res1, iw, w, 0)) return 1;
  /* #4: output[0][0] = @3 */
  casadi_copy(w3, 31, res[0]);
  /* #5: @4 = @3[30] */
  for (rr=(&w4), cs=w3+30; cs!=w3+31; cs+=1) *rr++ = *cs;
  /* #6: @4 = (@4*@1) */
  w4 *= w1;
  /* #7: output[1][0] = @4 */
  if (res[1]) res[1][0] = w4;
  /* #8: @5 = @3[:10] */
  for (rr=w5, cs=w3+0; cs!=w3+10; cs+=1) *rr++ = *cs;
  /* #9: output[1][1] = @5 */
  if (res[1]) casadi_copy(w5, 10, res[1]+1);
  /* #10: @6 = @3[10:20] */
  for (rr=w6, cs=w3+10; cs!=w3+20; cs+=1) *rr++ = *cs;
  /* #11: output[1][2] = @6 */
  if (res[1]) casadi_copy(w6, 10, res[1]+11);
  /* #12: @7 = outputs(@5, @6, @4, @2) */
  arg1[0]=w5;
  arg1[1]=w6;
  arg1[2]=(&w4);
  arg1[3]=wr2;
  res1[0]=w7;
  if (casadi_f10(arg1, res1, iw, w, 0)) return 1;
  /* #13: output[1][3] = @7 */
  if (res[1]) casadi_copy(w7, 114, res[1]+21);
  return 0;
}

/* chunk_rk4_50:(carry[31],dt,parameters[65])->(carry_end[31],samples[135x50]) */
static int casadi_f87(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *rr, *w00=w+1265, w01, *w03=w+1296, *w04=w+1327, *w05=w+1462, *w06=w+1493, *w07=w+1628, *w08=w+1763, *w09=w+1898, *w10=w+2033;
  casadi_real *w11=w+2168, *w12=w+2303, *w13=w+2438, *w14=w+2573, *w15=w+2708, *w16=w+2843, *w17=w+2978, *w18=w+3113, *w19=w+3248, *w20=w+3383, *w21=w+3518, *w22=w+3653;
  casadi_real *w23=w+3788, *w24=w+3923, *w25=w+4058, *w26=w+4193, *w27=w+4328, *w28=w+4463, *w29=w+4598, *w30=w+4733, *w31=w+4868, *w32=w+5003, *w33=w+5138, *w34=w+5273;
  casadi_real *w35=w+5408, *w36=w+5543, *w37=w+5678, *w38=w+5813, *w39=w+5948, *w40=w+6083, *w41=w+6218, *w42=w+6353, *w43=w+6488, *w44=w+6623, *w45=w+6758, *w46=w+6893;
  casadi_real *w47=w+7028, *w48=w+7163, *w49=w+7298, *w50=w+7433, *w51=w+7568, *w52=w+7703, *w53=w+7838, w54, *w55=w+7973, *w56=w+7983, *w57=w+7993;
  const casadi_real **arg1=arg+3, *cs, *wr00, *wr02;
  /* #0: @0 = input[0][0] */
  wr00 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w01 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr02 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = steps_rk4_50(@0, @1, @2) */
  arg1[0]=wr00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  if (casadi_f88(arg1, res1, iw, w, 0)) return 1;
  /* #4: {@0, @4} = sample_rk4_50(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w04;
  if (casadi_f93(arg1, res1, iw, w, 0)) return 1;
  /* #5: {@5, @6} = sample_rk4_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w06;
  if (casadi_f93(arg1, res1, iw, w, 0)) return 1;
  /* #6: {@0, @7} = sample_rk4_50(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w07;
  if (casadi_f93(arg1, res1, iw, w, 0)) return 1;
  /* #7: {@5, @8} = sample_rk4_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w08;
  if (casadi_f93(arg1, res1, iw, w, 0)) return 1;
  /* #8: {@0, @9} = sample_rk4_50(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w09;
  if (casadi_f93(arg1, res1, iw, w, 0)) return 1;
  /* #9: {@5, @10} = sample_rk4_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w10;
  if (casadi_f93(arg1, res1, iw, w, 0)) return 1;
  /* #10: {@0, @11} = sample_rk4_50(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w11;
  if (casadi_f93(arg1, res1, iw, w, 0)) return 1;
  /* #11: {@5, @12} = sample_rk4_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w12;
  if (casadi_f93(arg1, res1, iw, w, 0)) return 1;
  /* #12: {@0, @13} = sample_rk4_50(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w13;
  if (casadi_f93(arg1, res1, iw, w, 0)) return 1;
  /* #13: {@5, @14} = sample_rk4_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w14;
  if (casadi_f93(arg1, res1, iw, w, 0)) return 1;
  /* #14: {@0, @15} = sample_rk4_50(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w15;
  if (casadi_f93(arg1, res1, iw, w, 0)) return 1;
  /* #15: {@5, @16} = sample_rk4_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w16;
  if (casadi_f93(arg1, res1, iw, w, 0)) return 1;
  /* #16: {@0, @17} = sample_rk4_50(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w17;
  if (casadi_f93(arg1, res1, iw, w, 0)) return 1;
  /* #17: {@5, @18} = sample_rk4_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w18;
  if (casadi_f93(arg1, res1, iw, w, 0)) return 1;
  /* #18: {@0, @19} = sample_rk4_50(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w19;
  if (casadi_f93(arg1, res1, iw, w, 0)) return 1;
  /* #19: {@5, @20} = sample_rk4_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w20;
  if (casadi_f93(arg1, res1, iw, w, 0)) return 1;
  /* #20: {@0, @21} = sample_rk4_50(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w21;
  if (casadi_f93(arg1, res1, iw, w, 0)) return 1;
  /* #21: {@5, @22} = sample_rk4_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w22;
  if (casadi_f93(arg1, res1, iw, w, 0)) return 1;
  /* #22: {@0, @23} = sample_rk4_50(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w23;
  if (casadi_f93(arg1, res1, iw, w, 0)) return 1;
  /* #23: {@5, @24} = sample_rk4_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w24;
  if (casadi_f93(arg1, res1, iw, w, 0)) return 1;
  /* #24: {@0, @25} = sample_rk4_50(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w25;
  if (casadi_f93(arg1, res1, iw, w, 0)) return 1;
  /* #25: {@5, @26} = sample_rk4_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w26;
  if (casadi_f93(arg1, res1, iw, w, 0)) return 1;
  /* #26: {@0, @27} = sample_rk4_50(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w27;
  if (casadi_f93(arg1, res1, iw, w, 0)) return 1;
  /* #27: {@5, @28} = sample_rk4_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w28;
  if (casadi_f93(arg1, res1, iw, w, 0)) return 1;
  /* #28: {@0, @29} = sample_rk4_50(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w29;
  if (casadi_f93(arg1, res1, iw, w, 0)) return 1;
  /* #29: {@5, @30} = sample_rk4_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w30;
  if (casadi_f93(arg1, res1, iw, w, 0)) return 1;
  /* #30: {@0, @31} = sample_rk4_50(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w31;
  if (casadi_f93(arg1, res1, iw, w, 0)) return 1;
  /* #31: {@5, @32} = sample_rk4_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w32;
  if (casadi_f93(arg1, res1, iw, w, 0)) return 1;
  /* #32: {@0, @33} = sample_rk4_50(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w33;
  if (casadi_f93(arg1, res1, iw, w, 0)) return 1;
  /* #33: {@5, @34} = sample_rk4_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w34;
  if (casadi_f93(arg1, res1, iw, w, 0)) return 1;
  /* #34: {@0, @35} = sample_rk4_50(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w35;
  if (casadi_f93(arg1, res1, iw, w, 0)) return 1;
  /* #35: {@5, @36} = sample_rk4_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w36;
  if (casadi_f93(arg1, res1, iw, w, 0)) return 1;
  /* #36: {@0, @37} = sample_rk4_50(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w37;
  if (casadi_f93(arg1, res1, iw, w, 0)) return 1;
  /* #37: {@5, @38} = sample_rk4_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w38;
  if (casadi_f93(arg1, res1, iw, w, 0)) return 1;
  /* #38: {@0, @39} = sample_rk4_50(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w39;
  if (casadi_f93(arg1, res1, iw, w, 0)) return 1;
  /* #39: {@5, @40} = sample_rk4_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w40;
  if (casadi_f93(arg1, res1, iw, w, 0)) return 1;
  /* #40: {@0, @41} = sample_rk4_50(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w41;
  if (casadi_f93(arg1, res1, iw, w, 0)) return 1;
  /* #41: {@5, @42} = sample_rk4_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w42;
  if (casadi_f93(arg1, res1, iw, w, 0)) return 1;
  /* #42: {@0, @43} = sample_rk4_50(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w43;
  if (casadi_f93(arg1, res1, iw, w, 0)) return 1;
  /* #43: {@5, @44} = sample_rk4_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w44;
  if (casadi_f93(arg1, res1, iw, w, 0)) return 1;
  /* #44: {@0, @45} = sample_rk4_50(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w45;
  if (casadi_f93(arg1, res1, iw, w, 0)) return 1;
  /* #45: {@5, @46} = sample_rk4_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w46;
  if (casadi_f93(arg1, res1, iw, w, 0)) return 1;
  /* #46: {@0, @47} = sample_rk4_50(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w47;
  if (casadi_f93(arg1, res1, iw, w, 0)) return 1;
  /* #47: {@5, @48} = sample_rk4_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w48;
  if (casadi_f93(arg1, res1, iw, w, 0)) return 1;
  /* #48: {@0, @49} = sample_rk4_50(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w49;
  if (casadi_f93(arg1, res1, iw, w, 0)) return 1;
  /* #49: {@5, @50} = sample_rk4_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w50;
  if (casadi_f93(arg1, res1, iw, w, 0)) return 1;
  /* #50: {@0, @51} = sample_rk4_50(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w51;
  if (casadi_f93(arg1, res1, iw, w, 0)) return 1;
  /* #51: {@5, @52} = sample_rk4_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w52;
  if (casadi_f93(arg1, res1, iw, w, 0)) return 1;
  /* #52: {@0, @53} = sample_rk4_50(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w53;
  if (casadi_f93(arg1, res1, iw, w, 0)) return 1;
  /* #53: output[0][0] = @0 */
  casadi_copy(w00, 31, res[0]);
  /* #54: @54 = @3[30] */
  for (rr=(&w54), cs=w03+30; cs!=w03+31; cs+=1) *rr++ = *cs;
  /* #55: @54 = (@54*@1) */
  w54 *= w01;
  /* #56: output[1][0] = @54 */
  if (res[1]) res[1][0] = w54;
  /* #57: @55 = @3[:10] */
  for (rr=w55, cs=w03+0; cs!=w03+10; cs+=1) *rr++ = *cs;
  /* #58: output[1][1] = @55 */
  if (res[1]) casadi_copy(w55, 10, res[1]+1);
  /* #59: @56 = @3[10:20] */
  for (rr=w56, cs=w03+10; cs!=w03+20; cs+=1) *rr++ = *cs;
  /* #60: output[1][2] = @56 */
  if (res[1]) casadi_copy(w56, 10, res[1]+11);
  /* #61: @57 = outputs(@55, @56, @54, @2) */
  arg1[0]=w55;
  arg1[1]=w56;
  arg1[2]=(&w54);
  arg1[3]=wr02;
  res1[0]=w57;
  if (casadi_f10(arg1, res1, iw, w, 0)) return 1;
  /* #62: output[1][3] = @57 */
  if (res[1]) casadi_copy(w57, 114, res[1]+21);
  /* #63: output[1][4] = @4 */
  if (res[1]) casadi_copy(w04, 135, res[1]+135);
  /* #64: output[1][5] = @6 */
  if (res[1]) casadi_copy(w06, 135, res[1]+270);
  /* #65: output[1][6] = @7 */
  if (res[1]) casadi_copy(w07, 135, res[1]+405);
  /* #66: output[1][7] = @8 */
  if (res[1]) casadi_copy(w08, 135, res[1]+540);
  /* #67: output[1][8] = @9 */
  if (res[1]) casadi_copy(w09, 135, res[1]+675);
  /* #68: output[1][9] = @10 */
  if (res[1]) casadi_copy(w10, 135, res[1]+810);
  /* #69: output[1][10] = @11 */
  if (res[1]) casadi_copy(w11, 135, res[1]+945);
  /* #70: output[1][11] = @12 */
  if (res[1]) casadi_copy(w12, 135, res[1]+1080);
  /* #71: output[1][12] = @13 */
  if (res[1]) casadi_copy(w13, 135, res[1]+1215);
  /* #72: output[1][13] = @14 */
  if (res[1]) casadi_copy(w14, 135, res[1]+1350);
  /* #73: output[1][14] = @15 */
  if (res[1]) casadi_copy(w15, 135, res[1]+1485);
  /* #74: output[1][15] = @16 */
  if (res[1]) casadi_copy(w16, 135, res[1]+1620);
  /* #75: output[1][16] = @17 */
  if (res[1]) casadi_copy(w17, 135, res[1]+1755);
  /* #76: output[1][17] = @18 */
  if (res[1]) casadi_copy(w18, 135, res[1]+1890);
  /* #77: output[1][18] = @19 */
  if (res[1]) casadi_copy(w19, 135, res[1]+2025);
  /* #78: output[1][19] = @20 */
  if (res[1]) casadi_copy(w20, 135, res[1]+2160);
  /* #79: output[1][20] = @21 */
  if (res[1]) casadi_copy(w21, 135, res[1]+2295);
  /* #80: output[1][21] = @22 */
  if (res[1]) casadi_copy(w22, 135, res[1]+2430);
  /* #81: output[1][22] = @23 */
  if (res[1]) casadi_copy(w23, 135, res[1]+2565);
  /* #82: output[1][23] = @24 */
  if (res[1]) casadi_copy(w24, 135, res[1]+2700);
  /* #83: output[1][24] = @25 */
  if (res[1]) casadi_copy(w25, 135, res[1]+2835);
  /* #84: output[1][25] = @26 */
  if (res[1]) casadi_copy(w26, 135, res[1]+2970);
  /* #85: output[1][26] = @27 */
  if (res[1]) casadi_copy(w27, 135, res[1]+3105);
  /* #86: output[1][27] = @28 */
  if (res[1]) casadi_copy(w28, 135, res[1]+3240);
  /* #87: output[1][28] = @29 */
  if (res[1]) casadi_copy(w29, 135, res[1]+3375);
  /* #88: output[1][29] = @30 */
  if (res[1]) casadi_copy(w30, 135, res[1]+3510);
  /* #89: output[1][30] = @31 */
  if (res[1]) casadi_copy(w31, 135, res[1]+3645);
  /* #90: output[1][31] = @32 */
  if (res[1]) casadi_copy(w32, 135, res[1]+3780);
  /* #91: output[1][32] = @33 */
  if (res[1]) casadi_copy(w33, 135, res[1]+3915);
  /* #92: output[1][33] = @34 */
  if (res[1]) casadi_copy(w34, 135, res[1]+4050);
  /* #93: output[1][34] = @35 */
  if (res[1]) casadi_copy(w35, 135, res[1]+4185);
  /* #94: output[1][35] = @36 */
  if (res[1]) casadi_copy(w36, 135, res[1]+4320);
  /* #95: output[1][36] = @37 */
  if (res[1]) casadi_copy(w37, 135, res[1]+4455);
  /* #96: output[1][37] = @38 */
  if (res[1]) casadi_copy(w38, 135, res[1]+4590);
  /* #97: output[1][38] = @39 */
  if (res[1]) casadi_copy(w39, 135, res[1]+4725);
  /* #98: output[1][39] = @40 */
  if (res[1]) casadi_copy(w40, 135, res[1]+4860);
  /* #99: output[1][40] = @41 */
  if (res[1]) casadi_copy(w41, 135, res[1]+4995);
  /* #100: output[1][41] = @42 */
  if (res[1]) casadi_copy(w42, 135, res[1]+5130);
  /* #101: output[1][42] = @43 */
  if (res[1]) casadi_copy(w43, 135, res[1]+5265);
  /* #102: output[1][43] = @44 */
  if (res[1]) casadi_copy(w44, 135, res[1]+5400);
  /* #103: output[1][44] = @45 */
  if (res[1]) casadi_copy(w45, 135, res[1]+5535);
  /* #104: output[1][45] = @46 */
  if (res[1]) casadi_copy(w46, 135, res[1]+5670);
  /* #105: output[1][46] = @47 */
  if (res[1]) casadi_copy(w47, 135, res[1]+5805);
  /* #106: output[1][47] = @48 */
  if (res[1]) casadi_copy(w48, 135, res[1]+5940);
  /* #107: output[1][48] = @49 */
  if (res[1]) casadi_copy(w49, 135, res[1]+6075);
  /* #108: output[1][49] = @50 */
  if (res[1]) casadi_copy(w50, 135, res[1]+6210);
  /* #109: output[1][50] = @51 */
  if (res[1]) casadi_copy(w51, 135, res[1]+6345);
  /* #110: output[1][51] = @52 */
  if (res[1]) casadi_copy(w52, 135, res[1]+6480);
  /* #111: output[1][52] = @53 */
  if (res[1]) casadi_copy(w53, 135, res[1]+6615);
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_rk4_50(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f87(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int chunk_rk4_50_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void chunk_rk4_50_release(int mem) {
}

CASADI_SYMBOL_EXPORT void chunk_rk4_50_incref(void) {
}

CASADI_SYMBOL_EXPORT void chunk_rk4_50_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int chunk_rk4_50_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int chunk_rk4_50_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real chunk_rk4_50_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* chunk_rk4_50_name_in(casadi_int i) {
  switch (i) {
    case 0: return "carry";
    case 1: return "dt";
    case 2: return "parameters";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* chunk_rk4_50_name_out(casadi_int i) {
  switch (i) {
    case 0: return "carry_end";
    case 1: return "samples";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* chunk_rk4_50_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s5;
    case 1: return casadi_s0;
    case 2: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* chunk_rk4_50_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s5;
    case 1: return casadi_s6;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int chunk_rk4_50_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 28;
  if (sz_res) *sz_res = 11;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 8107;
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_rk4_50_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 28*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 11*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 8107*sizeof(casadi_real);
  return 0;
}

/* steps_rk4_2:(carry[31],dt,parameters[65])->(carry_next[31]) */
static int casadi_f96(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+362, w1, *w3=w+393;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = step_rk4(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_rk4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #5: output[0][0] = @0 */
  casadi_copy(w0, 31, res[0]);
  return 0;
}

/* steps_rk4_4:(carry[31],dt,parameters[65])->(carry_next[31]) */
static int casadi_f97(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+490, w1, *w3=w+521;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = step_rk4(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_rk4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_rk4_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f96(arg1, res1, iw, w, 0)) return 1;
  /* #6: output[0][0] = @3 */
  casadi_copy(w3, 31, res[0]);
  return 0;
}

/* steps_rk4_8:(carry[31],dt,parameters[65])->(carry_next[31]) */
static int casadi_f98(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+618, w1, *w3=w+649;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = step_rk4(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_rk4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_rk4_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f96(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_rk4_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f97(arg1, res1, iw, w, 0)) return 1;
  /* #7: output[0][0] = @0 */
  casadi_copy(w0, 31, res[0]);
  return 0;
}

/* steps_rk4_16:(carry[31],dt,parameters[65])->(carry_next[31]) */
static int casadi_f99(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+746, w1, *w3=w+777;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = step_rk4(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_rk4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_rk4_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f96(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_rk4_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f97(arg1, res1, iw, w, 0)) return 1;
  /* #7: @3 = steps_rk4_8(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f98(arg1, res1, iw, w, 0)) return 1;
  /* #8: output[0][0] = @3 */
  casadi_copy(w3, 31, res[0]);
  return 0;
}

/* steps_rk4_32:(carry[31],dt,parameters[65])->(carry_next[31]) */
static int casadi_f100(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+874, w1, *w3=w+905;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = step_rk4(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_rk4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_rk4_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f96(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_rk4_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f97(arg1, res1, iw, w, 0)) return 1;
  /* #7: @3 = steps_rk4_8(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f98(arg1, res1, iw, w, 0)) return 1;
  /* #8: @0 = steps_rk4_16(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f99(arg1, res1, iw, w, 0)) return 1;
  /* #9: output[0][0] = @0 */
  casadi_copy(w0, 31, res[0]);
  return 0;
}

/* steps_rk4_100:(carry[31],dt,parameters[65])->(carry_next[31]) */
static int casadi_f95(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+1002, w1, *w3=w+1033;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = step_rk4(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_rk4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_rk4_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f96(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_rk4_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f97(arg1, res1, iw, w, 0)) return 1;
  /* #7: @3 = steps_rk4_8(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f98(arg1, res1, iw, w, 0)) return 1;
  /* #8: @0 = steps_rk4_16(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f99(arg1, res1, iw, w, 0)) return 1;
  /* #9: @3 = steps_rk4_32(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f100(arg1, res1, iw, w, 0)) return 1;
  /* #10: @0 = steps_rk4_32(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f100(arg1, res1, iw, w, 0)) return 1;
  /* #11: @3 = steps_rk4_4(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f97(arg1, res1, iw, w, 0)) return 1;
  /* #12: output[0][0] = @3 */
  casadi_copy(w3, 31, res[0]);
  return 0;
}

/* sample_rk4_100:(carry[31],dt,parameters[65])->(carry_next[31],row[135]) */
static int casadi_f101(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *rr, w1, *w3=w+1130, w4, *w5=w+1161, *w6=w+1171, *w7=w+1181;
  const casadi_real **arg1=arg+3, *cs, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = steps_rk4_100(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f95(arg1, res1, iw, w, 0)) return 1;
  /* #4: output[0][0] = @3 */
  casadi_copy(w3, 31, res[0]);
  /* #5: @4 = @3[30] */
  for (rr=(&w4), cs=w3+30; cs!=w3+31; cs+=1) *rr++ = *cs;
  /* #6: @4 = (@4*@1) */
  w4 *= w1;
  /* #7: output[1][0] = @4 */
  if (res[1]) res[1][0] = w4;
  /* #8: @5 = @3[:10] */
  for (rr=w5, cs=w3+0; cs!=w3+10; cs+=1) *rr++ = *cs;
  /* #9: output[1][1] = @5 */
  if (res[1]) casadi_copy(w5, 10, res[1]+1);
  /* #10: @6 = @3[10:20] */
  for (rr=w6, cs=w3+10; cs!=w3+20; cs+=1) *rr++ = *cs;
  /* #11: output[1][2] = @6 */
  if (res[1]) casadi_copy(w6, 10, res[1]+11);
  /* #12: @7 = outputs(@5, @6, @4, @2) */
  arg1[0]=w5;
  arg1[1]=w6;
  arg1[2]=(&w4);
  arg1[3]=wr2;
  res1[0]=w7;
  if (casadi_f10(arg1, res1, iw, w, 0)) return 1;
  /* #13: output[1][3] = @7 */
  if (res[1]) casadi_copy(w7, 114, res[1]+21);
  return 0;
}

/* chunk_rk4_100:(carry[31],dt,parameters[65])->(carry_end[31],samples[135x50]) */
static int casadi_f94(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *rr, *w00=w+1393, w01, *w03=w+1424, *w04=w+1455, *w05=w+1590, *w06=w+1621, *w07=w+1756, *w08=w+1891, *w09=w+2026, *w10=w+2161;
  casadi_real *w11=w+2296, *w12=w+2431, *w13=w+2566, *w14=w+2701, *w15=w+2836, *w16=w+2971, *w17=w+3106, *w18=w+3241, *w19=w+3376, *w20=w+3511, *w21=w+3646, *w22=w+3781;
  casadi_real *w23=w+3916, *w24=w+4051, *w25=w+4186, *w26=w+4321, *w27=w+4456, *w28=w+4591, *w29=w+4726, *w30=w+4861, *w31=w+4996, *w32=w+5131, *w33=w+5266, *w34=w+5401;
  casadi_real *w35=w+5536, *w36=w+5671, *w37=w+5806, *w38=w+5941, *w39=w+6076, *w40=w+6211, *w41=w+6346, *w42=w+6481, *w43=w+6616, *w44=w+6751, *w45=w+6886, *w46=w+7021;
  casadi_real *w47=w+7156, *w48=w+7291, *w49=w+7426, *w50=w+7561, *w51=w+7696, *w52=w+7831, *w53=w+7966, w54, *w55=w+8101, *w56=w+8111, *w57=w+8121;
  const casadi_real **arg1=arg+3, *cs, *wr00, *wr02;
  /* #0: @0 = input[0][0] */
  wr00 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w01 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr02 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = steps_rk4_100(@0, @1, @2) */
  arg1[0]=wr00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  if (casadi_f95(arg1, res1, iw, w, 0)) return 1;
  /* #4: {@0, @4} = sample_rk4_100(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w04;
  if (casadi_f101(arg1, res1, iw, w, 0)) return 1;
  /* #5: {@5, @6} = sample_rk4_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w06;
  if (casadi_f101(arg1, res1, iw, w, 0)) return 1;
  /* #6: {@0, @7} = sample_rk4_100(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w07;
  if (casadi_f101(arg1, res1, iw, w, 0)) return 1;
  /* #7: {@5, @8} = sample_rk4_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w08;
  if (casadi_f101(arg1, res1, iw, w, 0)) return 1;
  /* #8: {@0, @9} = sample_rk4_100(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w09;
  if (casadi_f101(arg1, res1, iw, w, 0)) return 1;
  /* #9: {@5, @10} = sample_rk4_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w10;
  if (casadi_f101(arg1, res1, iw, w, 0)) return 1;
  /* #10: {@0, @11} = sample_rk4_100(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w11;
  if (casadi_f101(arg1, res1, iw, w, 0)) return 1;
  /* #11: {@5, @12} = sample_rk4_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w12;
  if (casadi_f101(arg1, res1, iw, w, 0)) return 1;
  /* #12: {@0, @13} = sample_rk4_100(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w13;
  if (casadi_f101(arg1, res1, iw, w, 0)) return 1;
  /* #13: {@5, @14} = sample_rk4_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w14;
  if (casadi_f101(arg1, res1, iw, w, 0)) return 1;
  /* #14: {@0, @15} = sample_rk4_100(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w15;
  if (casadi_f101(arg1, res1, iw, w, 0)) return 1;
  /* #15: {@5, @16} = sample_rk4_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w16;
  if (casadi_f101(arg1, res1, iw, w, 0)) return 1;
  /* #16: {@0, @17} = sample_rk4_100(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w17;
  if (casadi_f101(arg1, res1, iw, w, 0)) return 1;
  /* #17: {@5, @18} = sample_rk4_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w18;
  if (casadi_f101(arg1, res1, iw, w, 0)) return 1;
  /* #18: {@0, @19} = sample_rk4_100(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w19;
  if (casadi_f101(arg1, res1, iw, w, 0)) return 1;
  /* #19: {@5, @20} = sample_rk4_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w20;
  if (casadi_f101(arg1, res1, iw, w, 0)) return 1;
  /* #20: {@0, @21} = sample_rk4_100(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w21;
  if (casadi_f101(arg1, res1, iw, w, 0)) return 1;
  /* #21: {@5, @22} = sample_rk4_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w22;
  if (casadi_f101(arg1, res1, iw, w, 0)) return 1;
  /* #22: {@0, @23} = sample_rk4_100(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w23;
  if (casadi_f101(arg1, res1, iw, w, 0)) return 1;
  /* #23: {@5, @24} = sample_rk4_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w24;
  if (casadi_f101(arg1, res1, iw, w, 0)) return 1;
  /* #24: {@0, @25} = sample_rk4_100(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w25;
  if (casadi_f101(arg1, res1, iw, w, 0)) return 1;
  /* #25: {@5, @26} = sample_rk4_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w26;
  if (casadi_f101(arg1, res1, iw, w, 0)) return 1;
  /* #26: {@0, @27} = sample_rk4_100(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w27;
  if (casadi_f101(arg1, res1, iw, w, 0)) return 1;
  /* #27: {@5, @28} = sample_rk4_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w28;
  if (casadi_f101(arg1, res1, iw, w, 0)) return 1;
  /* #28: {@0, @29} = sample_rk4_100(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w29;
  if (casadi_f101(arg1, res1, iw, w, 0)) return 1;
  /* #29: {@5, @30} = sample_rk4_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w30;
  if (casadi_f101(arg1, res1, iw, w, 0)) return 1;
  /* #30: {@0, @31} = sample_rk4_100(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w31;
  if (casadi_f101(arg1, res1, iw, w, 0)) return 1;
  /* #31: {@5, @32} = sample_rk4_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w32;
  if (casadi_f101(arg1, res1, iw, w, 0)) return 1;
  /* #32: {@0, @33} = sample_rk4_100(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w33;
  if (casadi_f101(arg1, res1, iw, w, 0)) return 1;
  /* #33: {@5, @34} = sample_rk4_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w34;
  if (casadi_f101(arg1, res1, iw, w, 0)) return 1;
  /* #34: {@0, @35} = sample_rk4_100(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w35;
  if (casadi_f101(arg1, res1, iw, w, 0)) return 1;
  /* #35: {@5, @36} = sample_rk4_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w36;
  if (casadi_f101(arg1, res1, iw, w, 0)) return 1;
  /* #36: {@0, @37} = sample_rk4_100(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w37;
  if (casadi_f101(arg1, res1, iw, w, 0)) return 1;
  /* #37: {@5, @38} = sample_rk4_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w38;
  if (casadi_f101(arg1, res1, iw, w, 0)) return 1;
  /* #38: {@0, @39} = sample_rk4_100(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w39;
  if (casadi_f101(arg1, res1, iw, w, 0)) return 1;
  /* #39: {@5, @40} = sample_rk4_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w40;
  if (casadi_f101(arg1, res1, iw, w, 0)) return 1;
  /* #40: {@0, @41} = sample_rk4_100(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w41;
  if (casadi_f101(arg1, res1, iw, w, 0)) return 1;
  /* #41: {@5, @42} = sample_rk4_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w42;
  if (casadi_f101(arg1, res1, iw, w, 0)) return 1;
  /* #42: {@0, @43} = sample_rk4_100(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w43;
  if (casadi_f101(arg1, res1, iw, w, 0)) return 1;
  /* #43: {@5, @44} = sample_rk4_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w44;
  if (casadi_f101(arg1, res1, iw, w, 0)) return 1;
  /* #44: {@0, @45} = sample_rk4_100(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w45;
  if (casadi_f101(arg1, res1, iw, w, 0)) return 1;
  /* #45: {@5, @46} = sample_rk4_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w46;
  if (casadi_f101(arg1, res1, iw, w, 0)) return 1;
  /* #46: {@0, @47} = sample_rk4_100(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w47;
  if (casadi_f101(arg1, res1, iw, w, 0)) return 1;
  /* #47: {@5, @48} = sample_rk4_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w48;
  if (casadi_f101(arg1, res1, iw, w, 0)) return 1;
  /* #48: {@0, @49} = sample_rk4_100(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w49;
  if (casadi_f101(arg1, res1, iw, w, 0)) return 1;
  /* #49: {@5, @50} = sample_rk4_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w50;
  if (casadi_f101(arg1, res1, iw, w, 0)) return 1;
  /* #50: {@0, @51} = sample_rk4_100(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w51;
  if (casadi_f101(arg1, res1, iw, w, 0)) return 1;
  /* #51: {@5, @52} = sample_rk4_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w52;
  if (casadi_f101(arg1, res1, iw, w, 0)) return 1;
  /* #52: {@0, @53} = sample_rk4_100(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w53;
  if (casadi_f101(arg1, res1, iw, w, 0)) return 1;
  /* #53: output[0][0] = @0 */
  casadi_copy(w00, 31, res[0]);
  /* #54: @54 = @3[30] */
  for (rr=(&w54), cs=w03+30; cs!=w03+31; cs+=1) *rr++ = *cs;
  /* #55: @54 = (@54*@1) */
  w54 *= w01;
  /* #56: output[1][0] = @54 */
  if (res[1]) res[1][0] = w54;
  /* #57: @55 = @3[:10] */
  for (rr=w55, cs=w03+0; cs!=w03+10; cs+=1) *rr++ = *cs;
  /* #58: output[1][1] = @55 */
  if (res[1]) casadi_copy(w55, 10, res[1]+1);
  /* #59: @56 = @3[10:20] */
  for (rr=w56, cs=w03+10; cs!=w03+20; cs+=1) *rr++ = *cs;
  /* #60: output[1][2] = @56 */
  if (res[1]) casadi_copy(w56, 10, res[1]+11);
  /* #61: @57 = outputs(@55, @56, @54, @2) */
  arg1[0]=w55;
  arg1[1]=w56;
  arg1[2]=(&w54);
  arg1[3]=wr02;
  res1[0]=w57;
  if (casadi_f10(arg1, res1, iw, w, 0)) return 1;
  /* #62: output[1][3] = @57 */
  if (res[1]) casadi_copy(w57, 114, res[1]+21);
  /* #63: output[1][4] = @4 */
  if (res[1]) casadi_copy(w04, 135, res[1]+135);
  /* #64: output[1][5] = @6 */
  if (res[1]) casadi_copy(w06, 135, res[1]+270);
  /* #65: output[1][6] = @7 */
  if (res[1]) casadi_copy(w07, 135, res[1]+405);
  /* #66: output[1][7] = @8 */
  if (res[1]) casadi_copy(w08, 135, res[1]+540);
  /* #67: output[1][8] = @9 */
  if (res[1]) casadi_copy(w09, 135, res[1]+675);
  /* #68: output[1][9] = @10 */
  if (res[1]) casadi_copy(w10, 135, res[1]+810);
  /* #69: output[1][10] = @11 */
  if (res[1]) casadi_copy(w11, 135, res[1]+945);
  /* #70: output[1][11] = @12 */
  if (res[1]) casadi_copy(w12, 135, res[1]+1080);
  /* #71: output[1][12] = @13 */
  if (res[1]) casadi_copy(w13, 135, res[1]+1215);
  /* #72: output[1][13] = @14 */
  if (res[1]) casadi_copy(w14, 135, res[1]+1350);
  /* #73: output[1][14] = @15 */
  if (res[1]) casadi_copy(w15, 135, res[1]+1485);
  /* #74: output[1][15] = @16 */
  if (res[1]) casadi_copy(w16, 135, res[1]+1620);
  /* #75: output[1][16] = @17 */
  if (res[1]) casadi_copy(w17, 135, res[1]+1755);
  /* #76: output[1][17] = @18 */
  if (res[1]) casadi_copy(w18, 135, res[1]+1890);
  /* #77: output[1][18] = @19 */
  if (res[1]) casadi_copy(w19, 135, res[1]+2025);
  /* #78: output[1][19] = @20 */
  if (res[1]) casadi_copy(w20, 135, res[1]+2160);
  /* #79: output[1][20] = @21 */
  if (res[1]) casadi_copy(w21, 135, res[1]+2295);
  /* #80: output[1][21] = @22 */
  if (res[1]) casadi_copy(w22, 135, res[1]+2430);
  /* #81: output[1][22] = @23 */
  if (res[1]) casadi_copy(w23, 135, res[1]+2565);
  /* #82: output[1][23] = @24 */
  if (res[1]) casadi_copy(w24, 135, res[1]+2700);
  /* #83: output[1][24] = @25 */
  if (res[1]) casadi_copy(w25, 135, res[1]+2835);
  /* #84: output[1][25] = @26 */
  if (res[1]) casadi_copy(w26, 135, res[1]+2970);
  /* #85: output[1][26] = @27 */
  if (res[1]) casadi_copy(w27, 135, res[1]+3105);
  /* #86: output[1][27] = @28 */
  if (res[1]) casadi_copy(w28, 135, res[1]+3240);
  /* #87: output[1][28] = @29 */
  if (res[1]) casadi_copy(w29, 135, res[1]+3375);
  /* #88: output[1][29] = @30 */
  if (res[1]) casadi_copy(w30, 135, res[1]+3510);
  /* #89: output[1][30] = @31 */
  if (res[1]) casadi_copy(w31, 135, res[1]+3645);
  /* #90: output[1][31] = @32 */
  if (res[1]) casadi_copy(w32, 135, res[1]+3780);
  /* #91: output[1][32] = @33 */
  if (res[1]) casadi_copy(w33, 135, res[1]+3915);
  /* #92: output[1][33] = @34 */
  if (res[1]) casadi_copy(w34, 135, res[1]+4050);
  /* #93: output[1][34] = @35 */
  if (res[1]) casadi_copy(w35, 135, res[1]+4185);
  /* #94: output[1][35] = @36 */
  if (res[1]) casadi_copy(w36, 135, res[1]+4320);
  /* #95: output[1][36] = @37 */
  if (res[1]) casadi_copy(w37, 135, res[1]+4455);
  /* #96: output[1][37] = @38 */
  if (res[1]) casadi_copy(w38, 135, res[1]+4590);
  /* #97: output[1][38] = @39 */
  if (res[1]) casadi_copy(w39, 135, res[1]+4725);
  /* #98: output[1][39] = @40 */
  if (res[1]) casadi_copy(w40, 135, res[1]+4860);
  /* #99: output[1][40] = @41 */
  if (res[1]) casadi_copy(w41, 135, res[1]+4995);
  /* #100: output[1][41] = @42 */
  if (res[1]) casadi_copy(w42, 135, res[1]+5130);
  /* #101: output[1][42] = @43 */
  if (res[1]) casadi_copy(w43, 135, res[1]+5265);
  /* #102: output[1][43] = @44 */
  if (res[1]) casadi_copy(w44, 135, res[1]+5400);
  /* #103: output[1][44] = @45 */
  if (res[1]) casadi_copy(w45, 135, res[1]+5535);
  /* #104: output[1][45] = @46 */
  if (res[1]) casadi_copy(w46, 135, res[1]+5670);
  /* #105: output[1][46] = @47 */
  if (res[1]) casadi_copy(w47, 135, res[1]+5805);
  /* #106: output[1][47] = @48 */
  if (res[1]) casadi_copy(w48, 135, res[1]+5940);
  /* #107: output[1][48] = @49 */
  if (res[1]) casadi_copy(w49, 135, res[1]+6075);
  /* #108: output[1][49] = @50 */
  if (res[1]) casadi_copy(w50, 135, res[1]+6210);
  /* #109: output[1][50] = @51 */
  if (res[1]) casadi_copy(w51, 135, res[1]+6345);
  /* #110: output[1][51] = @52 */
  if (res[1]) casadi_copy(w52, 135, res[1]+6480);
  /* #111: output[1][52] = @53 */
  if (res[1]) casadi_copy(w53, 135, res[1]+6615);
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_rk4_100(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f94(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int chunk_rk4_100_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void chunk_rk4_100_release(int mem) {
}

CASADI_SYMBOL_EXPORT void chunk_rk4_100_incref(void) {
}

CASADI_SYMBOL_EXPORT void chunk_rk4_100_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int chunk_rk4_100_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int chunk_rk4_100_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real chunk_rk4_100_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* chunk_rk4_100_name_in(casadi_int i) {
  switch (i) {
    case 0: return "carry";
    case 1: return "dt";
    case 2: return "parameters";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* chunk_rk4_100_name_out(casadi_int i) {
  switch (i) {
    case 0: return "carry_end";
    case 1: return "samples";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* chunk_rk4_100_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s5;
    case 1: return casadi_s0;
    case 2: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* chunk_rk4_100_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s5;
    case 1: return casadi_s6;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int chunk_rk4_100_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 31;
  if (sz_res) *sz_res = 12;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 8235;
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_rk4_100_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 31*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 12*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 8235*sizeof(casadi_real);
  return 0;
}

/* steps_rk4_2:(carry[31],dt,parameters[65])->(carry_next[31]) */
static int casadi_f104(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+362, w1, *w3=w+393;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = step_rk4(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_rk4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #5: output[0][0] = @0 */
  casadi_copy(w0, 31, res[0]);
  return 0;
}

/* steps_rk4_4:(carry[31],dt,parameters[65])->(carry_next[31]) */
static int casadi_f105(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+490, w1, *w3=w+521;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = step_rk4(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_rk4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_rk4_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f104(arg1, res1, iw, w, 0)) return 1;
  /* #6: output[0][0] = @3 */
  casadi_copy(w3, 31, res[0]);
  return 0;
}

/* steps_rk4_8:(carry[31],dt,parameters[65])->(carry_next[31]) */
static int casadi_f106(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+618, w1, *w3=w+649;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = step_rk4(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_rk4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_rk4_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f104(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_rk4_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f105(arg1, res1, iw, w, 0)) return 1;
  /* #7: output[0][0] = @0 */
  casadi_copy(w0, 31, res[0]);
  return 0;
}

/* steps_rk4_16:(carry[31],dt,parameters[65])->(carry_next[31]) */
static int casadi_f107(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+746, w1, *w3=w+777;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = step_rk4(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_rk4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_rk4_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f104(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_rk4_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f105(arg1, res1, iw, w, 0)) return 1;
  /* #7: @3 = steps_rk4_8(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f106(arg1, res1, iw, w, 0)) return 1;
  /* #8: output[0][0] = @3 */
  casadi_copy(w3, 31, res[0]);
  return 0;
}

/* steps_rk4_32:(carry[31],dt,parameters[65])->(carry_next[31]) */
static int casadi_f108(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+874, w1, *w3=w+905;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = step_rk4(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_rk4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_rk4_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f104(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_rk4_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f105(arg1, res1, iw, w, 0)) return 1;
  /* #7: @3 = steps_rk4_8(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f106(arg1, res1, iw, w, 0)) return 1;
  /* #8: @0 = steps_rk4_16(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f107(arg1, res1, iw, w, 0)) return 1;
  /* #9: output[0][0] = @0 */
  casadi_copy(w0, 31, res[0]);
  return 0;
}

/* steps_rk4_64:(carry[31],dt,parameters[65])->(carry_next[31]) */
static int casadi_f109(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+1002, w1, *w3=w+1033;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = step_rk4(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_rk4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_rk4_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f104(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_rk4_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f105(arg1, res1, iw, w, 0)) return 1;
  /* #7: @3 = steps_rk4_8(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f106(arg1, res1, iw, w, 0)) return 1;
  /* #8: @0 = steps_rk4_16(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f107(arg1, res1, iw, w, 0)) return 1;
  /* #9: @3 = steps_rk4_32(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f108(arg1, res1, iw, w, 0)) return 1;
  /* #10: output[0][0] = @3 */
  casadi_copy(w3, 31, res[0]);
  return 0;
}

/* steps_rk4_200:(carry[31],dt,parameters[65])->(carry_next[31]) */
static int casadi_f103(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+1130, w1, *w3=w+1161;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = step_rk4(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_rk4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_rk4_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f104(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_rk4_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f105(arg1, res1, iw, w, 0)) return 1;
  /* #7: @3 = steps_rk4_8(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f106(arg1, res1, iw, w, 0)) return 1;
  /* #8: @0 = steps_rk4_16(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f107(arg1, res1, iw, w, 0)) return 1;
  /* #9: @3 = steps_rk4_32(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f108(arg1, res1, iw, w, 0)) return 1;
  /* #10: @0 = steps_rk4_64(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f109(arg1, res1, iw, w, 0)) return 1;
  /* #11: @3 = steps_rk4_64(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f109(arg1, res1, iw, w, 0)) return 1;
  /* #12: @0 = steps_rk4_8(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f106(arg1, res1, iw, w, 0)) return 1;
  /* #13: output[0][0] = @0 */
  casadi_copy(w0, 31, res[0]);
  return 0;
}

/* sample_rk4_200:(carry[31],dt,parameters[65])->(carry_next[31],row[135]) */
static int casadi_f110(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *rr, w1, *w3=w+1258, w4, *w5=w+1289, *w6=w+1299, *w7=w+1309;
  const casadi_real **arg1=arg+3, *cs, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = steps_rk4_200(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f103(arg1, res1, iw, w, 0)) return 1;
  /* #4: output[0][0] = @3 */
  casadi_copy(w3, 31, res[0]);
  /* #5: @4 = @3[30] */
  for (rr=(&w4), cs=w3+30; cs!=w3+31; cs+=1) *rr++ = *cs;
  /* #6: @4 = (@4*@1) */
  w4 *= w1;
  /* #7: output[1][0] = @4 */
  if (res[1]) res[1][0] = w4;
  /* #8: @5 = @3[:10] */
  for (rr=w5, cs=w3+0; cs!=w3+10; cs+=1) *rr++ = *cs;
  /* #9: output[1][1] = @5 */
  if (res[1]) casadi_copy(w5, 10, res[1]+1);
  /* #10: @6 = @3[10:20] */
  for (rr=w6, cs=w3+10; cs!=w3+20; cs+=1) *rr++ = *cs;
  /* #11: output[1][2] = @6 */
  if (res[1]) casadi_copy(w6, 10, res[1]+11);
  /* #12: @7 = outputs(@5, @6, @4, @2) */
  arg1[0]=w5;
  arg1[1]=w6;
  arg1[2]=(&w4);
  arg1[3]=wr2;
  res1[0]=w7;
  if (casadi_f10(arg1, res1, iw, w, 0)) return 1;
  /* #13: output[1][3] = @7 */
  if (res[1]) casadi_copy(w7, 114, res[1]+21);
  return 0;
}

/* chunk_rk4_200:(carry[31],dt,parameters[65])->(carry_end[31],samples[135x50]) */
static int casadi_f102(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *rr, *w00=w+1521, w01, *w03=w+1552, *w04=w+1583, *w05=w+1718, *w06=w+1749, *w07=w+1884, *w08=w+2019, *w09=w+2154, *w10=w+2289;
  casadi_real *w11=w+2424, *w12=w+2559, *w13=w+2694, *w14=w+2829, *w15=w+2964, *w16=w+3099, *w17=w+3234, *w18=w+3369, *w19=w+3504, *w20=w+3639, *w21=w+3774, *w22=w+3909;
  casadi_real *w23=w+4044, *w24=w+4179, *w25=w+4314, *w26=w+4449, *w27=w+4584, *w28=w+4719, *w29=w+4854, *w30=w+4989, *w31=w+5124, *w32=w+5259, *w33=w+5394, *w34=w+5529;
  casadi_real *w35=w+5664, *w36=w+5799, *w37=w+5934, *w38=w+6069, *w39=w+6204, *w40=w+6339, *w41=w+6474, *w42=w+6609, *w43=w+6744, *w44=w+6879, *w45=w+7014, *w46=w+7149;
  casadi_real *w47=w+7284, *w48=w+7419, *w49=w+7554, *w50=w+7689, *w51=w+7824, *w52=w+7959, *w53=w+8094, w54, *w55=w+8229, *w56=w+8239, *w57=w+8249;
  const casadi_real **arg1=arg+3, *cs, *wr00, *wr02;
  /* #0: @0 = input[0][0] */
  wr00 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w01 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr02 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = steps_rk4_200(@0, @1, @2) */
  arg1[0]=wr00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  if (casadi_f103(arg1, res1, iw, w, 0)) return 1;
  /* #4: {@0, @4} = sample_rk4_200(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w04;
  if (casadi_f110(arg1, res1, iw, w, 0)) return 1;
  /* #5: {@5, @6} = sample_rk4_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w06;
  if (casadi_f110(arg1, res1, iw, w, 0)) return 1;
  /* #6: {@0, @7} = sample_rk4_200(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w07;
  if (casadi_f110(arg1, res1, iw, w, 0)) return 1;
  /* #7: {@5, @8} = sample_rk4_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w08;
  if (casadi_f110(arg1, res1, iw, w, 0)) return 1;
  /* #8: {@0, @9} = sample_rk4_200(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w09;
  if (casadi_f110(arg1, res1, iw, w, 0)) return 1;
  /* #9: {@5, @10} = sample_rk4_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w10;
  if (casadi_f110(arg1, res1, iw, w, 0)) return 1;
  /* #10: {@0, @11} = sample_rk4_200(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w11;
  if (casadi_f110(arg1, res1, iw, w, 0)) return 1;
  /* #11: {@5, @12} = sample_rk4_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w12;
  if (casadi_f110(arg1, res1, iw, w, 0)) return 1;
  /* #12: {@0, @13} = sample_rk4_200(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w13;
  if (casadi_f110(arg1, res1, iw, w, 0)) return 1;
  /* #13: {@5, @14} = sample_rk4_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w14;
  if (casadi_f110(arg1, res1, iw, w, 0)) return 1;
  /* #14: {@0, @15} = sample_rk4_200(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w15;
  if (casadi_f110(arg1, res1, iw, w, 0)) return 1;
  /* #15: {@5, @16} = sample_rk4_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w16;
  if (casadi_f110(arg1, res1, iw, w, 0)) return 1;
  /* #16: {@0, @17} = sample_rk4_200(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w17;
  if (casadi_f110(arg1, res1, iw, w, 0)) return 1;
  /* #17: {@5, @18} = sample_rk4_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w18;
  if (casadi_f110(arg1, res1, iw, w, 0)) return 1;
  /* #18: {@0, @19} = sample_rk4_200(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w19;
  if (casadi_f110(arg1, res1, iw, w, 0)) return 1;
  /* #19: {@5, @20} = sample_rk4_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w20;
  if (casadi_f110(arg1, res1, iw, w, 0)) return 1;
  /* #20: {@0, @21} = sample_rk4_200(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w21;
  if (casadi_f110(arg1, res1, iw, w, 0)) return 1;
  /* #21: {@5, @22} = sample_rk4_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w22;
  if (casadi_f110(arg1, res1, iw, w, 0)) return 1;
  /* #22: {@0, @23} = sample_rk4_200(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w23;
  if (casadi_f110(arg1, res1, iw, w, 0)) return 1;
  /* #23: {@5, @24} = sample_rk4_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w24;
  if (casadi_f110(arg1, res1, iw, w, 0)) return 1;
  /* #24: {@0, @25} = sample_rk4_200(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w25;
  if (casadi_f110(arg1, res1, iw, w, 0)) return 1;
  /* #25: {@5, @26} = sample_rk4_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w26;
  if (casadi_f110(arg1, res1, iw, w, 0)) return 1;
  /* #26: {@0, @27} = sample_rk4_200(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w27;
  if (casadi_f110(arg1, res1, iw, w, 0)) return 1;
  /* #27: {@5, @28} = sample_rk4_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w28;
  if (casadi_f110(arg1, res1, iw, w, 0)) return 1;
  /* #28: {@0, @29} = sample_rk4_200(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w29;
  if (casadi_f110(arg1, res1, iw, w, 0)) return 1;
  /* #29: {@5, @30} = sample_rk4_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w30;
  if (casadi_f110(arg1, res1, iw, w, 0)) return 1;
  /* #30: {@0, @31} = sample_rk4_200(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w31;
  if (casadi_f110(arg1, res1, iw, w, 0)) return 1;
  /* #31: {@5, @32} = sample_rk4_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w32;
  if (casadi_f110(arg1, res1, iw, w, 0)) return 1;
  /* #32: {@0, @33} = sample_rk4_200(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w33;
  if (casadi_f110(arg1, res1, iw, w, 0)) return 1;
  /* #33: {@5, @34} = sample_rk4_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w34;
  if (casadi_f110(arg1, res1, iw, w, 0)) return 1;
  /* #34: {@0, @35} = sample_rk4_200(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w35;
  if (casadi_f110(arg1, res1, iw, w, 0)) return 1;
  /* #35: {@5, @36} = sample_rk4_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w36;
  if (casadi_f110(arg1, res1, iw, w, 0)) return 1;
  /* #36: {@0, @37} = sample_rk4_200(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w37;
  if (casadi_f110(arg1, res1, iw, w, 0)) return 1;
  /* #37: {@5, @38} = sample_rk4_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w38;
  if (casadi_f110(arg1, res1, iw, w, 0)) return 1;
  /* #38: {@0, @39} = sample_rk4_200(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w39;
  if (casadi_f110(arg1, res1, iw, w, 0)) return 1;
  /* #39: {@5, @40} = sample_rk4_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w40;
  if (casadi_f110(arg1, res1, iw, w, 0)) return 1;
  /* #40: {@0, @41} = sample_rk4_200(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w41;
  if (casadi_f110(arg1, res1, iw, w, 0)) return 1;
  /* #41: {@5, @42} = sample_rk4_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w42;
  if (casadi_f110(arg1, res1, iw, w, 0)) return 1;
  /* #42: {@0, @43} = sample_rk4_200(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w43;
  if (casadi_f110(arg1, res1, iw, w, 0)) return 1;
  /* #43: {@5, @44} = sample_rk4_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w44;
  if (casadi_f110(arg1, res1, iw, w, 0)) return 1;
  /* #44: {@0, @45} = sample_rk4_200(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w45;
  if (casadi_f110(arg1, res1, iw, w, 0)) return 1;
  /* #45: {@5, @46} = sample_rk4_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w46;
  if (casadi_f110(arg1, res1, iw, w, 0)) return 1;
  /* #46: {@0, @47} = sample_rk4_200(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w47;
  if (casadi_f110(arg1, res1, iw, w, 0)) return 1;
  /* #47: {@5, @48} = sample_rk4_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w48;
  if (casadi_f110(arg1, res1, iw, w, 0)) return 1;
  /* #48: {@0, @49} = sample_rk4_200(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w49;
  if (casadi_f110(arg1, res1, iw, w, 0)) return 1;
  /* #49: {@5, @50} = sample_rk4_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w50;
  if (casadi_f110(arg1, res1, iw, w, 0)) return 1;
  /* #50: {@0, @51} = sample_rk4_200(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w51;
  if (casadi_f110(arg1, res1, iw, w, 0)) return 1;
  /* #51: {@5, @52} = sample_rk4_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w52;
  if (casadi_f110(arg1, res1, iw, w, 0)) return 1;
  /* #52: {@0, @53} = sample_rk4_200(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w53;
  if (casadi_f110(arg1, res1, iw, w, 0)) return 1;
  /* #53: output[0][0] = @0 */
  casadi_copy(w00, 31, res[0]);
  /* #54: @54 = @3[30] */
  for (rr=(&w54), cs=w03+30; cs!=w03+31; cs+=1) *rr++ = *cs;
  /* #55: @54 = (@54*@1) */
  w54 *= w01;
  /* #56: output[1][0] = @54 */
  if (res[1]) res[1][0] = w54;
  /* #57: @55 = @3[:10] */
  for (rr=w55, cs=w03+0; cs!=w03+10; cs+=1) *rr++ = *cs;
  /* #58: output[1][1] = @55 */
  if (res[1]) casadi_copy(w55, 10, res[1]+1);
  /* #59: @56 = @3[10:20] */
  for (rr=w56, cs=w03+10; cs!=w03+20; cs+=1) *rr++ = *cs;
  /* #60: output[1][2] = @56 */
  if (res[1]) casadi_copy(w56, 10, res[1]+11);
  /* #61: @57 = outputs(@55, @56, @54, @2) */
  arg1[0]=w55;
  arg1[1]=w56;
  arg1[2]=(&w54);
  arg1[3]=wr02;
  res1[0]=w57;
  if (casadi_f10(arg1, res1, iw, w, 0)) return 1;
  /* #62: output[1][3] = @57 */
  if (res[1]) casadi_copy(w57, 114, res[1]+21);
  /* #63: output[1][4] = @4 */
  if (res[1]) casadi_copy(w04, 135, res[1]+135);
  /* #64: output[1][5] = @6 */
  if (res[1]) casadi_copy(w06, 135, res[1]+270);
  /* #65: output[1][6] = @7 */
  if (res[1]) casadi_copy(w07, 135, res[1]+405);
  /* #66: output[1][7] = @8 */
  if (res[1]) casadi_copy(w08, 135, res[1]+540);
  /* #67: output[1][8] = @9 */
  if (res[1]) casadi_copy(w09, 135, res[1]+675);
  /* #68: output[1][9] = @10 */
  if (res[1]) casadi_copy(w10, 135, res[1]+810);
  /* #69: output[1][10] = @11 */
  if (res[1]) casadi_copy(w11, 135, res[1]+945);
  /* #70: output[1][11] = @12 */
  if (res[1]) casadi_copy(w12, 135, res[1]+1080);
  /* #71: output[1][12] = @13 */
  if (res[1]) casadi_copy(w13, 135, res[1]+1215);
  /* #72: output[1][13] = @14 */
  if (res[1]) casadi_copy(w14, 135, res[1]+1350);
  /* #73: output[1][14] = @15 */
  if (res[1]) casadi_copy(w15, 135, res[1]+1485);
  /* #74: output[1][15] = @16 */
  if (res[1]) casadi_copy(w16, 135, res[1]+1620);
  /* #75: output[1][16] = @17 */
  if (res[1]) casadi_copy(w17, 135, res[1]+1755);
  /* #76: output[1][17] = @18 */
  if (res[1]) casadi_copy(w18, 135, res[1]+1890);
  /* #77: output[1][18] = @19 */
  if (res[1]) casadi_copy(w19, 135, res[1]+2025);
  /* #78: output[1][19] = @20 */
  if (res[1]) casadi_copy(w20, 135, res[1]+2160);
  /* #79: output[1][20] = @21 */
  if (res[1]) casadi_copy(w21, 135, res[1]+2295);
  /* #80: output[1][21] = @22 */
  if (res[1]) casadi_copy(w22, 135, res[1]+2430);
  /* #81: output[1][22] = @23 */
  if (res[1]) casadi_copy(w23, 135, res[1]+2565);
  /* #82: output[1][23] = @24 */
  if (res[1]) casadi_copy(w24, 135, res[1]+2700);
  /* #83: output[1][24] = @25 */
  if (res[1]) casadi_copy(w25, 135, res[1]+2835);
  /* #84: output[1][25] = @26 */
  if (res[1]) casadi_copy(w26, 135, res[1]+2970);
  /* #85: output[1][26] = @27 */
  if (res[1]) casadi_copy(w27, 135, res[1]+3105);
  /* #86: output[1][27] = @28 */
  if (res[1]) casadi_copy(w28, 135, res[1]+3240);
  /* #87: output[1][28] = @29 */
  if (res[1]) casadi_copy(w29, 135, res[1]+3375);
  /* #88: output[1][29] = @30 */
  if (res[1]) casadi_copy(w30, 135, res[1]+3510);
  /* #89: output[1][30] = @31 */
  if (res[1]) casadi_copy(w31, 135, res[1]+3645);
  /* #90: output[1][31] = @32 */
  if (res[1]) casadi_copy(w32, 135, res[1]+3780);
  /* #91: output[1][32] = @33 */
  if (res[1]) casadi_copy(w33, 135, res[1]+3915);
  /* #92: output[1][33] = @34 */
  if (res[1]) casadi_copy(w34, 135, res[1]+4050);
  /* #93: output[1][34] = @35 */
  if (res[1]) casadi_copy(w35, 135, res[1]+4185);
  /* #94: output[1][35] = @36 */
  if (res[1]) casadi_copy(w36, 135, res[1]+4320);
  /* #95: output[1][36] = @37 */
  if (res[1]) casadi_copy(w37, 135, res[1]+4455);
  /* #96: output[1][37] = @38 */
  if (res[1]) casadi_copy(w38, 135, res[1]+4590);
  /* #97: output[1][38] = @39 */
  if (res[1]) casadi_copy(w39, 135, res[1]+4725);
  /* #98: output[1][39] = @40 */
  if (res[1]) casadi_copy(w40, 135, res[1]+4860);
  /* #99: output[1][40] = @41 */
  if (res[1]) casadi_copy(w41, 135, res[1]+4995);
  /* #100: output[1][41] = @42 */
  if (res[1]) casadi_copy(w42, 135, res[1]+5130);
  /* #101: output[1][42] = @43 */
  if (res[1]) casadi_copy(w43, 135, res[1]+5265);
  /* #102: output[1][43] = @44 */
  if (res[1]) casadi_copy(w44, 135, res[1]+5400);
  /* #103: output[1][44] = @45 */
  if (res[1]) casadi_copy(w45, 135, res[1]+5535);
  /* #104: output[1][45] = @46 */
  if (res[1]) casadi_copy(w46, 135, res[1]+5670);
  /* #105: output[1][46] = @47 */
  if (res[1]) casadi_copy(w47, 135, res[1]+5805);
  /* #106: output[1][47] = @48 */
  if (res[1]) casadi_copy(w48, 135, res[1]+5940);
  /* #107: output[1][48] = @49 */
  if (res[1]) casadi_copy(w49, 135, res[1]+6075);
  /* #108: output[1][49] = @50 */
  if (res[1]) casadi_copy(w50, 135, res[1]+6210);
  /* #109: output[1][50] = @51 */
  if (res[1]) casadi_copy(w51, 135, res[1]+6345);
  /* #110: output[1][51] = @52 */
  if (res[1]) casadi_copy(w52, 135, res[1]+6480);
  /* #111: output[1][52] = @53 */
  if (res[1]) casadi_copy(w53, 135, res[1]+6615);
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_rk4_200(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f102(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int chunk_rk4_200_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void chunk_rk4_200_release(int mem) {
}

CASADI_SYMBOL_EXPORT void chunk_rk4_200_incref(void) {
}

CASADI_SYMBOL_EXPORT void chunk_rk4_200_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int chunk_rk4_200_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int chunk_rk4_200_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real chunk_rk4_200_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* chunk_rk4_200_name_in(casadi_int i) {
  switch (i) {
    case 0: return "carry";
    case 1: return "dt";
    case 2: return "parameters";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* chunk_rk4_200_name_out(casadi_int i) {
  switch (i) {
    case 0: return "carry_end";
    case 1: return "samples";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* chunk_rk4_200_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s5;
    case 1: return casadi_s0;
    case 2: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* chunk_rk4_200_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s5;
    case 1: return casadi_s6;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int chunk_rk4_200_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 34;
  if (sz_res) *sz_res = 13;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 8363;
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_rk4_200_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 34*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 13*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 8363*sizeof(casadi_real);
  return 0;
}

/* steps_rk4_2:(carry[31],dt,parameters[65])->(carry_next[31]) */
static int casadi_f113(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+362, w1, *w3=w+393;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = step_rk4(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_rk4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #5: output[0][0] = @0 */
  casadi_copy(w0, 31, res[0]);
  return 0;
}

/* steps_rk4_4:(carry[31],dt,parameters[65])->(carry_next[31]) */
static int casadi_f114(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+490, w1, *w3=w+521;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = step_rk4(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_rk4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_rk4_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f113(arg1, res1, iw, w, 0)) return 1;
  /* #6: output[0][0] = @3 */
  casadi_copy(w3, 31, res[0]);
  return 0;
}

/* steps_rk4_8:(carry[31],dt,parameters[65])->(carry_next[31]) */
static int casadi_f115(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+618, w1, *w3=w+649;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = step_rk4(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_rk4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_rk4_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f113(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_rk4_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f114(arg1, res1, iw, w, 0)) return 1;
  /* #7: output[0][0] = @0 */
  casadi_copy(w0, 31, res[0]);
  return 0;
}

/* steps_rk4_16:(carry[31],dt,parameters[65])->(carry_next[31]) */
static int casadi_f116(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+746, w1, *w3=w+777;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = step_rk4(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_rk4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_rk4_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f113(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_rk4_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f114(arg1, res1, iw, w, 0)) return 1;
  /* #7: @3 = steps_rk4_8(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f115(arg1, res1, iw, w, 0)) return 1;
  /* #8: output[0][0] = @3 */
  casadi_copy(w3, 31, res[0]);
  return 0;
}

/* steps_rk4_32:(carry[31],dt,parameters[65])->(carry_next[31]) */
static int casadi_f117(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+874, w1, *w3=w+905;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = step_rk4(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_rk4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_rk4_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f113(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_rk4_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f114(arg1, res1, iw, w, 0)) return 1;
  /* #7: @3 = steps_rk4_8(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f115(arg1, res1, iw, w, 0)) return 1;
  /* #8: @0 = steps_rk4_16(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f116(arg1, res1, iw, w, 0)) return 1;
  /* #9: output[0][0] = @0 */
  casadi_copy(w0, 31, res[0]);
  return 0;
}

/* steps_rk4_64:(carry[31],dt,parameters[65])->(carry_next[31]) */
static int casadi_f118(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+1002, w1, *w3=w+1033;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = step_rk4(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_rk4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_rk4_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f113(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_rk4_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f114(arg1, res1, iw, w, 0)) return 1;
  /* #7: @3 = steps_rk4_8(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f115(arg1, res1, iw, w, 0)) return 1;
  /* #8: @0 = steps_rk4_16(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f116(arg1, res1, iw, w, 0)) return 1;
  /* #9: @3 = steps_rk4_32(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f117(arg1, res1, iw, w, 0)) return 1;
  /* #10: output[0][0] = @3 */
  casadi_copy(w3, 31, res[0]);
  return 0;
}

/* steps_rk4_128:(carry[31],dt,parameters[65])->(carry_next[31]) */
static int casadi_f119(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+1130, w1, *w3=w+1161;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = step_rk4(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_rk4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_rk4_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f113(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_rk4_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f114(arg1, res1, iw, w, 0)) return 1;
  /* #7: @3 = steps_rk4_8(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f115(arg1, res1, iw, w, 0)) return 1;
  /* #8: @0 = steps_rk4_16(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f116(arg1, res1, iw, w, 0)) return 1;
  /* #9: @3 = steps_rk4_32(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f117(arg1, res1, iw, w, 0)) return 1;
  /* #10: @0 = steps_rk4_64(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f118(arg1, res1, iw, w, 0)) return 1;
  /* #11: output[0][0] = @0 */
  casadi_copy(w0, 31, res[0]);
  return 0;
}

/* steps_rk4_500:(carry[31],dt,parameters[65])->(carry_next[31]) */
static int casadi_f112(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+1258, w1, *w3=w+1289;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = step_rk4(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_rk4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_rk4_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f113(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_rk4_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f114(arg1, res1, iw, w, 0)) return 1;
  /* #7: @3 = steps_rk4_8(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f115(arg1, res1, iw, w, 0)) return 1;
  /* #8: @0 = steps_rk4_16(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f116(arg1, res1, iw, w, 0)) return 1;
  /* #9: @3 = steps_rk4_32(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f117(arg1, res1, iw, w, 0)) return 1;
  /* #10: @0 = steps_rk4_64(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f118(arg1, res1, iw, w, 0)) return 1;
  /* #11: @3 = steps_rk4_128(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f119(arg1, res1, iw, w, 0)) return 1;
  /* #12: @0 = steps_rk4_128(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f119(arg1, res1, iw, w, 0)) return 1;
  /* #13: @3 = steps_rk4_64(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f118(arg1, res1, iw, w, 0)) return 1;
  /* #14: @0 = steps_rk4_32(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f117(arg1, res1, iw, w, 0)) return 1;
  /* #15: @3 = steps_rk4_16(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f116(arg1, res1, iw, w, 0)) return 1;
  /* #16: @0 = steps_rk4_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f114(arg1, res1, iw, w, 0)) return 1;
  /* #17: output[0][0] = @0 */
  casadi_copy(w0, 31, res[0]);
  return 0;
}

/* sample_rk4_500:(carry[31],dt,parameters[65])->(carry_next[31],row[135]) */
static int casadi_f120(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *rr, w1, *w3=w+1386, w4, *w5=w+1417, *w6=w+1427, *w7=w+1437;
  const casadi_real **arg1=arg+3, *cs, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = steps_rk4_500(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f112(arg1, res1, iw, w, 0)) return 1;
  /* #4: output[0][0] = @3 */
  casadi_copy(w3, 31, res[0]);
  /* #5: @4 = @3[30] */
  for (rr=(&w4), cs=w3+30; cs!=w3+31; cs+=1) *rr++ = *cs;
  /* #6: @4 = (@4*@1) */
  w4 *= w1;
  /* #7: output[1][0] = @4 */
  if (res[1]) res[1][0] = w4;
  /* #8: @5 = @3[:10] */
  for (rr=w5, cs=w3+0; cs!=w3+10; cs+=1) *rr++ = *cs;
  /* #9: output[1][1] = @5 */
  if (res[1]) casadi_copy(w5, 10, res[1]+1);
  /* #10: @6 = @3[10:20] */
  for (rr=w6, cs=w3+10; cs!=w3+20; cs+=1) *rr++ = *cs;
  /* #11: output[1][2] = @6 */
  if (res[1]) casadi_copy(w6, 10, res[1]+11);
  /* #12: @7 = outputs(@5, @6, @4, @2) */
  arg1[0]=w5;
  arg1[1]=w6;
  arg1[2]=(&w4);
  arg1[3]=wr2;
  res1[0]=w7;
  if (casadi_f10(arg1, res1, iw, w, 0)) return 1;
  /* #13: output[1][3] = @7 */
  if (res[1]) casadi_copy(w7, 114, res[1]+21);
  return 0;
}

/* chunk_rk4_500:(carry[31],dt,parameters[65])->(carry_end[31],samples[135x50]) */
static int casadi_f111(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *rr, *w00=w+1649, w01, *w03=w+1680, *w04=w+1711, *w05=w+1846, *w06=w+1877, *w07=w+2012, *w08=w+2147, *w09=w+2282, *w10=w+2417;
  casadi_real *w11=w+2552, *w12=w+2687, *w13=w+2822, *w14=w+2957, *w15=w+3092, *w16=w+3227, *w17=w+3362, *w18=w+3497, *w19=w+3632, *w20=w+3767, *w21=w+3902, *w22=w+4037;
  casadi_real *w23=w+4172, *w24=w+4307, *w25=w+4442, *w26=w+4577, *w27=w+4712, *w28=w+4847, *w29=w+4982, *w30=w+5117, *w31=w+5252, *w32=w+5387, *w33=w+5522, *w34=w+5657;
  casadi_real *w35=w+5792, *w36=w+5927, *w37=w+6062, *w38=w+6197, *w39=w+6332, *w40=w+6467, *w41=w+6602, *w42=w+6737, *w43=w+6872, *w44=w+7007, *w45=w+7142, *w46=w+7277;
  casadi_real *w47=w+7412, *w48=w+7547, *w49=w+7682, *w50=w+7817, *w51=w+7952, *w52=w+8087, *w53=w+8222, w54, *w55=w+8357, *w56=w+8367, *w57=w+8377;
  const casadi_real **arg1=arg+3, *cs, *wr00, *wr02;
  /* #0: @0 = input[0][0] */
  wr00 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w01 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr02 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: @3 = steps_rk4_500(@0, @1, @2) */
  arg1[0]=wr00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  if (casadi_f112(arg1, res1, iw, w, 0)) return 1;
  /* #4: {@0, @4} = sample_rk4_500(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w04;
  if (casadi_f120(arg1, res1, iw, w, 0)) return 1;
  /* #5: {@5, @6} = sample_rk4_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w06;
  if (casadi_f120(arg1, res1, iw, w, 0)) return 1;
  /* #6: {@0, @7} = sample_rk4_500(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w07;
  if (casadi_f120(arg1, res1, iw, w, 0)) return 1;
  /* #7: {@5, @8} = sample_rk4_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w08;
  if (casadi_f120(arg1, res1, iw, w, 0)) return 1;
  /* #8: {@0, @9} = sample_rk4_500(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w09;
  if (casadi_f120(arg1, res1, iw, w, 0)) return 1;
  /* #9: {@5, @10} = sample_rk4_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w10;
  if (casadi_f120(arg1, res1, iw, w, 0)) return 1;
  /* #10: {@0, @11} = sample_rk4_500(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w11;
  if (casadi_f120(arg1, res1, iw, w, 0)) return 1;
  /* #11: {@5, @12} = sample_rk4_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w12;
  if (casadi_f120(arg1, res1, iw, w, 0)) return 1;
  /* #12: {@0, @13} = sample_rk4_500(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w13;
  if (casadi_f120(arg1, res1, iw, w, 0)) return 1;
  /* #13: {@5, @14} = sample_rk4_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w14;
  if (casadi_f120(arg1, res1, iw, w, 0)) return 1;
  /* #14: {@0, @15} = sample_rk4_500(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w15;
  if (casadi_f120(arg1, res1, iw, w, 0)) return 1;
  /* #15: {@5, @16} = sample_rk4_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w16;
  if (casadi_f120(arg1, res1, iw, w, 0)) return 1;
  /* #16: {@0, @17} = sample_rk4_500(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w17;
  if (casadi_f120(arg1, res1, iw, w, 0)) return 1;
  /* #17: {@5, @18} = sample_rk4_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w18;
  if (casadi_f120(arg1, res1, iw, w, 0)) return 1;
  /* #18: {@0, @19} = sample_rk4_500(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w19;
  if (casadi_f120(arg1, res1, iw, w, 0)) return 1;
  /* #19: {@5, @20} = sample_rk4_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w20;
  if (casadi_f120(arg1, res1, iw, w, 0)) return 1;
  /* #20: {@0, @21} = sample_rk4_500(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w21;
  if (casadi_f120(arg1, res1, iw, w, 0)) return 1;
  /* #21: {@5, @22} = sample_rk4_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w22;
  if (casadi_f120(arg1, res1, iw, w, 0)) return 1;
  /* #22: {@0, @23} = sample_rk4_500(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w23;
  if (casadi_f120(arg1, res1, iw, w, 0)) return 1;
  /* #23: {@5, @24} = sample_rk4_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w24;
  if (casadi_f120(arg1, res1, iw, w, 0)) return 1;
  /* #24: {@0, @25} = sample_rk4_500(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w25;
  if (casadi_f120(arg1, res1, iw, w, 0)) return 1;
  /* #25: {@5, @26} = sample_rk4_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w26;
  if (casadi_f120(arg1, res1, iw, w, 0)) return 1;
  /* #26: {@0, @27} = sample_rk4_500(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w27;
  if (casadi_f120(arg1, res1, iw, w, 0)) return 1;
  /* #27: {@5, @28} = sample_rk4_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w28;
  if (casadi_f120(arg1, res1, iw, w, 0)) return 1;
  /* #28: {@0, @29} = sample_rk4_500(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w29;
  if (casadi_f120(arg1, res1, iw, w, 0)) return 1;
  /* #29: {@5, @30} = sample_rk4_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w30;
  if (casadi_f120(arg1, res1, iw, w, 0)) return 1;
  /* #30: {@0, @31} = sample_rk4_500(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w31;
  if (casadi_f120(arg1, res1, iw, w, 0)) return 1;
  /* #31: {@5, @32} = sample_rk4_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w32;
  if (casadi_f120(arg1, res1, iw, w, 0)) return 1;
  /* #32: {@0, @33} = sample_rk4_500(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w33;
  if (casadi_f120(arg1, res1, iw, w, 0)) return 1;
  /* #33: {@5, @34} = sample_rk4_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w34;
  if (casadi_f120(arg1, res1, iw, w, 0)) return 1;
  /* #34: {@0, @35} = sample_rk4_500(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w35;
  if (casadi_f120(arg1, res1, iw, w, 0)) return 1;
  /* #35: {@5, @36} = sample_rk4_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w36;
  if (casadi_f120(arg1, res1, iw, w, 0)) return 1;
  /* #36: {@0, @37} = sample_rk4_500(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w37;
  if (casadi_f120(arg1, res1, iw, w, 0)) return 1;
  /* #37: {@5, @38} = sample_rk4_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w38;
  if (casadi_f120(arg1, res1, iw, w, 0)) return 1;
  /* #38: {@0, @39} = sample_rk4_500(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w39;
  if (casadi_f120(arg1, res1, iw, w, 0)) return 1;
  /* #39: {@5, @40} = sample_rk4_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w40;
  if (casadi_f120(arg1, res1, iw, w, 0)) return 1;
  /* #40: {@0, @41} = sample_rk4_500(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w41;
  if (casadi_f120(arg1, res1, iw, w, 0)) return 1;
  /* #41: {@5, @42} = sample_rk4_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w42;
  if (casadi_f120(arg1, res1, iw, w, 0)) return 1;
  /* #42: {@0, @43} = sample_rk4_500(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w43;
  if (casadi_f120(arg1, res1, iw, w, 0)) return 1;
  /* #43: {@5, @44} = sample_rk4_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w44;
  if (casadi_f120(arg1, res1, iw, w, 0)) return 1;
  /* #44: {@0, @45} = sample_rk4_500(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w45;
  if (casadi_f120(arg1, res1, iw, w, 0)) return 1;
  /* #45: {@5, @46} = sample_rk4_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w46;
  if (casadi_f120(arg1, res1, iw, w, 0)) return 1;
  /* #46: {@0, @47} = sample_rk4_500(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w47;
  if (casadi_f120(arg1, res1, iw, w, 0)) return 1;
  /* #47: {@5, @48} = sample_rk4_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w48;
  if (casadi_f120(arg1, res1, iw, w, 0)) return 1;
  /* #48: {@0, @49} = sample_rk4_500(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w49;
  if (casadi_f120(arg1, res1, iw, w, 0)) return 1;
  /* #49: {@5, @50} = sample_rk4_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w50;
  if (casadi_f120(arg1, res1, iw, w, 0)) return 1;
  /* #50: {@0, @51} = sample_rk4_500(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w51;
  if (casadi_f120(arg1, res1, iw, w, 0)) return 1;
  /* #51: {@5, @52} = sample_rk4_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w05;
  res1[1]=w52;
  if (casadi_f120(arg1, res1, iw, w, 0)) return 1;
  /* #52: {@0, @53} = sample_rk4_500(@5, @1, @2) */
  arg1[0]=w05;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w53;
  if (casadi_f120(arg1, res1, iw, w, 0)) return 1;
  /* #53: output[0][0] = @0 */
  casadi_copy(w00, 31, res[0]);
  /* #54: @54 = @3[30] */
  for (rr=(&w54), cs=w03+30; cs!=w03+31; cs+=1) *rr++ = *cs;
  /* #55: @54 = (@54*@1) */
  w54 *= w01;
  /* #56: output[1][0] = @54 */
  if (res[1]) res[1][0] = w54;
  /* #57: @55 = @3[:10] */
  for (rr=w55, cs=w03+0; cs!=w03+10; cs+=1) *rr++ = *cs;
  /* #58: output[1][1] = @55 */
  if (res[1]) casadi_copy(w55, 10, res[1]+1);
  /* #59: @56 = @3[10:20] */
  for (rr=w56, cs=w03+10; cs!=w03+20; cs+=1) *rr++ = *cs;
  /* #60: output[1][2] = @56 */
  if (res[1]) casadi_copy(w56, 10, res[1]+11);
  /* #61: @57 = outputs(@55, @56, @54, @2) */
  arg1[0]=w55;
  arg1[1]=w56;
  arg1[2]=(&w54);
  arg1[3]=wr02;
  res1[0]=w57;
  if (casadi_f10(arg1, res1, iw, w, 0)) return 1;
  /* #62: output[1][3] = @57 */
  if (res[1]) casadi_copy(w57, 114, res[1]+21);
  /* #63: output[1][4] = @4 */
  if (res[1]) casadi_copy(w04, 135, res[1]+135);
  /* #64: output[1][5] = @6 */
  if (res[1]) casadi_copy(w06, 135, res[1]+270);
  /* #65: output[1][6] = @7 */
  if (res[1]) casadi_copy(w07, 135, res[1]+405);
  /* #66: output[1][7] = @8 */
  if (res[1]) casadi_copy(w08, 135, res[1]+540);
  /* #67: output[1][8] = @9 */
  if (res[1]) casadi_copy(w09, 135, res[1]+675);
  /* #68: output[1][9] = @10 */
  if (res[1]) casadi_copy(w10, 135, res[1]+810);
  /* #69: output[1][10] = @11 */
  if (res[1]) casadi_copy(w11, 135, res[1]+945);
  /* #70: output[1][11] = @12 */
  if (res[1]) casadi_copy(w12, 135, res[1]+1080);
  /* #71: output[1][12] = @13 */
  if (res[1]) casadi_copy(w13, 135, res[1]+1215);
  /* #72: output[1][13] = @14 */
  if (res[1]) casadi_copy(w14, 135, res[1]+1350);
  /* #73: output[1][14] = @15 */
  if (res[1]) casadi_copy(w15, 135, res[1]+1485);
  /* #74: output[1][15] = @16 */
  if (res[1]) casadi_copy(w16, 135, res[1]+1620);
  /* #75: output[1][16] = @17 */
  if (res[1]) casadi_copy(w17, 135, res[1]+1755);
  /* #76: output[1][17] = @18 */
  if (res[1]) casadi_copy(w18, 135, res[1]+1890);
  /* #77: output[1][18] = @19 */
  if (res[1]) casadi_copy(w19, 135, res[1]+2025);
  /* #78: output[1][19] = @20 */
  if (res[1]) casadi_copy(w20, 135, res[1]+2160);
  /* #79: output[1][20] = @21 */
  if (res[1]) casadi_copy(w21, 135, res[1]+2295);
  /* #80: output[1][21] = @22 */
  if (res[1]) casadi_copy(w22, 135, res[1]+2430);
  /* #81: output[1][22] = @23 */
  if (res[1]) casadi_copy(w23, 135, res[1]+2565);
  /* #82: output[1][23] = @24 */
  if (res[1]) casadi_copy(w24, 135, res[1]+2700);
  /* #83: output[1][24] = @25 */
  if (res[1]) casadi_copy(w25, 135, res[1]+2835);
  /* #84: output[1][25] = @26 */
  if (res[1]) casadi_copy(w26, 135, res[1]+2970);
  /* #85: output[1][26] = @27 */
  if (res[1]) casadi_copy(w27, 135, res[1]+3105);
  /* #86: output[1][27] = @28 */
  if (res[1]) casadi_copy(w28, 135, res[1]+3240);
  /* #87: output[1][28] = @29 */
  if (res[1]) casadi_copy(w29, 135, res[1]+3375);
  /* #88: output[1][29] = @30 */
  if (res[1]) casadi_copy(w30, 135, res[1]+3510);
  /* #89: output[1][30] = @31 */
  if (res[1]) casadi_copy(w31, 135, res[1]+3645);
  /* #90: output[1][31] = @32 */
  if (res[1]) casadi_copy(w32, 135, res[1]+3780);
  /* #91: output[1][32] = @33 */
  if (res[1]) casadi_copy(w33, 135, res[1]+3915);
  /* #92: output[1][33] = @34 */
  if (res[1]) casadi_copy(w34, 135, res[1]+4050);
  /* #93: output[1][34] = @35 */
  if (res[1]) casadi_copy(w35, 135, res[1]+4185);
  /* #94: output[1][35] = @36 */
  if (res[1]) casadi_copy(w36, 135, res[1]+4320);
  /* #95: output[1][36] = @37 */
  if (res[1]) casadi_copy(w37, 135, res[1]+4455);
  /* #96: output[1][37] = @38 */
  if (res[1]) casadi_copy(w38, 135, res[1]+4590);
  /* #97: output[1][38] = @39 */
  if (res[1]) casadi_copy(w39, 135, res[1]+4725);
  /* #98: output[1][39] = @40 */
  if (res[1]) casadi_copy(w40, 135, res[1]+4860);
  /* #99: output[1][40] = @41 */
  if (res[1]) casadi_copy(w41, 135, res[1]+4995);
  /* #100: output[1][41] = @42 */
  if (res[1]) casadi_copy(w42, 135, res[1]+5130);
  /* #101: output[1][42] = @43 */
  if (res[1]) casadi_copy(w43, 135, res[1]+5265);
  /* #102: output[1][43] = @44 */
  if (res[1]) casadi_copy(w44, 135, res[1]+5400);
  /* #103: output[1][44] = @45 */
  if (res[1]) casadi_copy(w45, 135, res[1]+5535);
  /* #104: output[1][45] = @46 */
  if (res[1]) casadi_copy(w46, 135, res[1]+5670);
  /* #105: output[1][46] = @47 */
  if (res[1]) casadi_copy(w47, 135, res[1]+5805);
  /* #106: output[1][47] = @48 */
  if (res[1]) casadi_copy(w48, 135, res[1]+5940);
  /* #107: output[1][48] = @49 */
  if (res[1]) casadi_copy(w49, 135, res[1]+6075);
  /* #108: output[1][49] = @50 */
  if (res[1]) casadi_copy(w50, 135, res[1]+6210);
  /* #109: output[1][50] = @51 */
  if (res[1]) casadi_copy(w51, 135, res[1]+6345);
  /* #110: output[1][51] = @52 */
  if (res[1]) casadi_copy(w52, 135, res[1]+6480);
  /* #111: output[1][52] = @53 */
  if (res[1]) casadi_copy(w53, 135, res[1]+6615);
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_rk4_500(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f111(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int chunk_rk4_500_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void chunk_rk4_500_release(int mem) {
}

CASADI_SYMBOL_EXPORT void chunk_rk4_500_incref(void) {
}

CASADI_SYMBOL_EXPORT void chunk_rk4_500_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int chunk_rk4_500_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int chunk_rk4_500_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real chunk_rk4_500_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* chunk_rk4_500_name_in(casadi_int i) {
  switch (i) {
    case 0: return "carry";
    case 1: return "dt";
    case 2: return "parameters";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* chunk_rk4_500_name_out(casadi_int i) {
  switch (i) {
    case 0: return "carry_end";
    case 1: return "samples";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* chunk_rk4_500_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s5;
    case 1: return casadi_s0;
    case 2: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* chunk_rk4_500_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s5;
    case 1: return casadi_s6;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int chunk_rk4_500_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 37;
  if (sz_res) *sz_res = 14;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 8491;
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_rk4_500_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 37*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 14*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 8491*sizeof(casadi_real);
  return 0;
}


#ifdef __cplusplus
} /* extern "C" */
#endif
