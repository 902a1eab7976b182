/* tmdyn generated model: bogie_rig
 * A two-axle bogie on rigid straight track under a car body held at its design position: the spatial vehicle's suspensions and hunting (its test bed)
 * CasADi 3.8.2 (the symbolic sources' digest is in manifest.json)
 *
 * states q (in order):
 *     0 bogie_1_x [m]
 *     1 bogie_1_y [m]
 *     2 bogie_1_z [m]
 *     3 bogie_1_roll [rad]
 *     4 bogie_1_pitch [rad]
 *     5 bogie_1_yaw [rad]
 *     6 wheelset_1_x [m]
 *     7 wheelset_1_y [m]
 *     8 wheelset_1_z [m]
 *     9 wheelset_1_roll [rad]
 *    10 wheelset_1_pitch [rad]
 *    11 wheelset_1_yaw [rad]
 *    12 wheelset_2_x [m]
 *    13 wheelset_2_y [m]
 *    14 wheelset_2_z [m]
 *    15 wheelset_2_roll [rad]
 *    16 wheelset_2_pitch [rad]
 *    17 wheelset_2_yaw [rad]
 * parameters (in order):
 *     0 carbody_mass [kg]
 *     1 bogie_mass [kg]
 *     2 bogie_pitch_inertia [kg*m^2]
 *     3 bogie_roll_inertia [kg*m^2]
 *     4 bogie_yaw_inertia [kg*m^2]
 *     5 wheelset_mass [kg]
 *     6 wheelset_polar_inertia [kg*m^2]
 *     7 wheelset_roll_inertia [kg*m^2]
 *     8 wheelset_yaw_inertia [kg*m^2]
 *     9 wheel_radius [m]
 *    10 running_speed [m/s]
 *    11 wheelbase_half_distance [m]
 *    12 bogie_cog_height [m]
 *    13 primary_lateral_half_distance [m]
 *    14 primary_vertical_stiffness [N/m]
 *    15 primary_vertical_damping [N*s/m]
 *    16 primary_lateral_stiffness [N/m]
 *    17 primary_lateral_damping [N*s/m]
 *    18 primary_longitudinal_stiffness [N/m]
 *    19 primary_longitudinal_damping [N*s/m]
 *    20 secondary_lateral_half_distance [m]
 *    21 secondary_vertical_stiffness [N/m]
 *    22 secondary_vertical_damping [N*s/m]
 *    23 secondary_spring_height [m]
 *    24 secondary_shear_stiffness [N/m]
 *    25 secondary_lateral_damping [N*s/m]
 *    26 yaw_damper_damping [N*s/m]
 *    27 yaw_damper_lateral_half_distance [m]
 *    28 traction_link_stiffness [N/m]
 *    29 traction_link_damping [N*s/m]
 *    30 traction_link_height [m]
 *    31 lateral_bump_stop_clearance [m]
 *    32 lateral_bump_stop_stiffness [N/m]
 *    33 wheel_rail_friction_coefficient [1]
 *    34 creep_reduction_factor [1]
 *    35 gravitational_acceleration [m/s^2]
 *   then the excitation table (if any), the lookup tables and the time step [s] (manifest parameter_vector)
 * outputs y (offset, size):
 *     0   2 wheel_load_left [N]
 *     2   2 wheel_lateral_force_left [N]
 *     4   2 derailment_quotient_left [1]
 *     6   2 wheel_unloading_ratio_left [1]
 *     8   2 normal_force_left [N]
 *    10   2 flange_normal_force_left [N]
 *    12   2 creepage_longitudinal_left [1]
 *    14   2 creepage_lateral_left [1]
 *    16   2 creepage_spin_left [1/m]
 *    18   2 contact_angle_left [rad]
 *    20   2 contact_lateral_position_left [m]
 *    22   2 rolling_radius_left [m]
 *    24   2 wheel_load_right [N]
 *    26   2 wheel_lateral_force_right [N]
 *    28   2 derailment_quotient_right [1]
 *    30   2 wheel_unloading_ratio_right [1]
 *    32   2 normal_force_right [N]
 *    34   2 flange_normal_force_right [N]
 *    36   2 creepage_longitudinal_right [1]
 *    38   2 creepage_lateral_right [1]
 *    40   2 creepage_spin_right [1/m]
 *    42   2 contact_angle_right [rad]
 *    44   2 contact_lateral_position_right [m]
 *    46   2 rolling_radius_right [m]
 *    48   2 axle_lateral_force [N]
 *    50   1 wheelset_1_lateral_displacement [m]
 *    51   1 wheelset_2_lateral_displacement [m]
 * functions:
 *   acceleration_tangent(q[18, 1], q_dot[18, 1], time[1, 1], parameters[8231, 1], dq[18, 4], dq_dot[18, 4], dparameters[36, 4]) -> (q_ddot[18, 1], dq_ddot[18, 4])
 *   outputs_tangent(q[18, 1], q_dot[18, 1], time[1, 1], parameters[8231, 1], dq[18, 4], dq_dot[18, 4], dparameters[36, 4]) -> (y[52, 1], dy[52, 4])
 *   tangent_step_zhai(carry[55, 1], tangent[54, 4], dt[1, 1], parameters[8231, 1], dparameters[36, 4]) -> (carry_next[55, 1], tangent_next[54, 4])
 *   tangent_chunk_zhai_1(carry[55, 1], tangent[54, 4], dt[1, 1], parameters[8231, 1], dparameters[36, 4]) -> (carry_end[55, 1], tangent_end[54, 4], samples[89, 50], sample_tangents[88, 200])
 *   tangent_chunk_zhai_<d> for every d in the manifest: same signature as tangent_chunk_zhai_1
 *   all written by symbolic/codegen/lane_tangent.py (vector forward mode: the m directions in one vector
 *   of doubles); runtime/compiler.py adds its VECTOR_FLAGS where the CPU has them
 *   not compiled (serialized only): mechanical_energy, steady_velocity, excitation_positions; derived at load time: acceleration_jacobian
 */
/* vector forward mode, 4 lanes (symbolic/codegen/lane_tangent.py) */
#include <math.h>
#include <string.h>
#ifndef casadi_real
#define casadi_real double
#endif
#ifndef casadi_int
#define casadi_int long long int
#endif
#ifndef CASADI_SYMBOL_EXPORT
#if defined(__GNUC__)
#define CASADI_SYMBOL_EXPORT __attribute__((visibility("default")))
#else
#define CASADI_SYMBOL_EXPORT
#endif
#endif
typedef double tm_lane __attribute__((vector_size(32)));
static const tm_lane tm_lane_zero = {0};
static const tm_lane tm_lane_nan = {NAN, NAN, NAN, NAN};
static inline double tm_sign(double x) { return x < 0 ? -1. : x > 0 ? 1. : x; }
static double tm_zeros[8231];  /* an absent argument reads zeros */
static void tm_dual0_lateral_bump_stop_motion(const double* const* x, const tm_lane* const* dx, double* const* y, tm_lane* const* dy) {
  double w0, w1, w2, w3, w4;
  tm_lane d0, d1, d2, d3, d4;
  w0 = 0.0;
  y[0][0] = w0;
  dy[0][0] = tm_lane_zero;
  w1 = x[2][0];
  d1 = dx[2][0];
  w2 = x[0][0];
  d2 = dx[0][0];
  w3 = x[1][0];
  d3 = dx[1][0];
  { double r = (w2-w3); tm_lane t = d2 - d3; w4 = r; d4 = t; }
  { double r = fmax(w0,w4); tm_lane t = (w0 >= w4 ? tm_lane_zero : d4); w4 = r; d4 = t; }
  { double r = (w3+w2); tm_lane t = d3 + d2; w3 = r; d3 = t; }
  { double r = (-w3); tm_lane t = -d3; w3 = r; d3 = t; }
  { double r = fmax(w0,w3); tm_lane t = (w0 >= w3 ? tm_lane_zero : d3); w3 = r; d3 = t; }
  { double r = (w4-w3); tm_lane t = d4 - d3; w4 = r; d4 = t; }
  { double r = (w1*w4); tm_lane t = (w4)*d1 + (w1)*d4; w1 = r; d1 = t; }
  { double r = (-w1); tm_lane t = -d1; w1 = r; d1 = t; }
  y[1][0] = w1;
  dy[1][0] = d1;
  y[2][0] = w0;
  dy[2][0] = tm_lane_zero;
}
static void tm_dual1_wheel_rail_spatial_contact_motion(const double* const* x, const tm_lane* const* dx, double* const* y, tm_lane* const* dy) {
  double w0, w1, w2, w3, w4, w5, w6, w7, w8, w9, w10, w11, w12, w13, w14, w15, w16, w17, w18;
  tm_lane d0, d1, d2, d3, d4, d5, d6, d7, d8, d9, d10, d11, d12, d13, d14, d15, d16, d17, d18;
  w0 = x[15][0];
  d0 = dx[15][0];
  w1 = x[10][0];
  d1 = dx[10][0];
  { double r = (w0*w1); tm_lane t = (w1)*d0 + (w0)*d1; w2 = r; d2 = t; }
  w3 = x[4][0];
  d3 = dx[4][0];
  { double r = (w2*w3); tm_lane t = (w3)*d2 + (w2)*d3; w2 = r; d2 = t; }
  w4 = 0.0;
  w5 = x[1][0];
  d5 = dx[1][0];
  w6 = x[2][0];
  d6 = dx[2][0];
  { double r = cos(w6); tm_lane t = (-sin(w6))*d6; w7 = r; d7 = t; }
  { double r = (w5*w7); tm_lane t = (w7)*d5 + (w5)*d7; w5 = r; d5 = t; }
  { double r = fmax(w4,w5); tm_lane t = (w4 >= w5 ? tm_lane_zero : d5); w4 = r; d4 = t; }
  { double r = (w2*w4); tm_lane t = (w4)*d2 + (w2)*d4; w2 = r; d2 = t; }
  w5 = 1e-06;
  { double r = (w0*w0); tm_lane t = (2.*w0)*d0; w8 = r; d8 = t; }
  w9 = x[11][0];
  d9 = dx[11][0];
  w10 = x[5][0];
  d10 = dx[5][0];
  { double r = (w10*w7); tm_lane t = (w7)*d10 + (w10)*d7; w10 = r; d10 = t; }
  w11 = x[0][0];
  w12 = x[6][0];
  d12 = dx[6][0];
  { double r = (w11*w12); tm_lane t = (w11)*d12; w12 = r; d12 = t; }
  { double r = sin(w6); tm_lane t = cos(w6)*d6; w6 = r; d6 = t; }
  { double r = (w12*w6); tm_lane t = (w6)*d12 + (w12)*d6; w12 = r; d12 = t; }
  { double r = (w10+w12); tm_lane t = d10 + d12; w10 = r; d10 = t; }
  { double r = (w9*w10); tm_lane t = (w10)*d9 + (w9)*d10; w9 = r; d9 = t; }
  { double r = (w9*w4); tm_lane t = (w4)*d9 + (w9)*d4; w9 = r; d9 = t; }
  w10 = x[3][0];
  d10 = dx[3][0];
  w12 = x[9][0];
  d12 = dx[9][0];
  { double r = (w10*w12); tm_lane t = (w12)*d10 + (w10)*d12; w13 = r; d13 = t; }
  { double r = (w9/w13); tm_lane t = (d9 - r*d13)/w13; w9 = r; d9 = t; }
  w14 = x[12][0];
  d14 = dx[12][0];
  { double r = (1./w10); tm_lane t = (-r*r)*d10; w15 = r; d15 = t; }
  w16 = 1.5;
  { double r = pow(w15,w16); tm_lane t = (w15 != 0.0 ? w16*r/w15 : w16*pow(w15,w16-1.0))*d15; w15 = r; d15 = t; }
  { double r = (w14*w15); tm_lane t = (w15)*d14 + (w14)*d15; w14 = r; d14 = t; }
  { double r = pow(w4,w16); tm_lane t = (w4 != 0.0 ? w16*r/w4 : w16*pow(w4,w16-1.0))*d4; w16 = r; d16 = t; }
  { double r = (w14*w16); tm_lane t = (w16)*d14 + (w14)*d16; w14 = r; d14 = t; }
  w17 = x[7][0];
  d17 = dx[7][0];
  { double r = (w17*w7); tm_lane t = (w7)*d17 + (w17)*d7; w17 = r; d17 = t; }
  w18 = x[8][0];
  d18 = dx[8][0];
  { double r = (w11*w18); tm_lane t = (w11)*d18; w18 = r; d18 = t; }
  { double r = (w18*w6); tm_lane t = (w6)*d18 + (w18)*d6; w18 = r; d18 = t; }
  { double r = (w17-w18); tm_lane t = d17 - d18; w17 = r; d17 = t; }
  { double r = (w14*w17); tm_lane t = (w17)*d14 + (w14)*d17; w14 = r; d14 = t; }
  { double r = (w14/w12); tm_lane t = (d14 - r*d12)/w12; w14 = r; d14 = t; }
  { double r = (w9+w14); tm_lane t = d9 + d14; w9 = r; d9 = t; }
  { double r = (w9*w9); tm_lane t = (2.*w9)*d9; w14 = r; d14 = t; }
  { double r = (w8*w14); tm_lane t = (w14)*d8 + (w8)*d14; w14 = r; d14 = t; }
  { double r = (w5+w14); tm_lane t = d14; w14 = r; d14 = t; }
  { double r = (w1*w1); tm_lane t = (2.*w1)*d1; w1 = r; d1 = t; }
  { double r = (w8*w1); tm_lane t = (w1)*d8 + (w8)*d1; w8 = r; d8 = t; }
  { double r = (w3*w3); tm_lane t = (2.*w3)*d3; w3 = r; d3 = t; }
  { double r = (w8*w3); tm_lane t = (w3)*d8 + (w8)*d3; w8 = r; d8 = t; }
  { double r = (w4*w4); tm_lane t = (2.*w4)*d4; w4 = r; d4 = t; }
  { double r = (w8*w4); tm_lane t = (w4)*d8 + (w8)*d4; w8 = r; d8 = t; }
  { double r = (w10*w10); tm_lane t = (2.*w10)*d10; w10 = r; d10 = t; }
  { double r = (w12*w12); tm_lane t = (2.*w12)*d12; w12 = r; d12 = t; }
  { double r = (w10*w12); tm_lane t = (w12)*d10 + (w10)*d12; w10 = r; d10 = t; }
  { double r = (w8/w10); tm_lane t = (d8 - r*d10)/w10; w8 = r; d8 = t; }
  { double r = (w14+w8); tm_lane t = d14 + d8; w14 = r; d14 = t; }
  { double r = sqrt(w14); tm_lane t = d14/(2.*r); w8 = r; d8 = t; }
  w10 = x[14][0];
  d10 = dx[14][0];
  { double r = (w10*w15); tm_lane t = (w15)*d10 + (w10)*d15; w10 = r; d10 = t; }
  { double r = (w10*w16); tm_lane t = (w16)*d10 + (w10)*d16; w10 = r; d10 = t; }
  { double r = (w5+w10); tm_lane t = d10; w5 = r; d5 = t; }
  { double r = (w8/w5); tm_lane t = (d8 - r*d5)/w5; w10 = r; d10 = t; }
  w12 = 3.0;
  w10 = (w10<w12);
  w12 = 1.0;
  w4 = (-0.3333333333333333);
  { double r = (w4*w8); tm_lane t = (w4)*d8; w4 = r; d4 = t; }
  { double r = (w4/w5); tm_lane t = (d4 - r*d5)/w5; w4 = r; d4 = t; }
  { double r = (w12+w4); tm_lane t = d4; w12 = r; d12 = t; }
  w4 = 0.037037037037037035;
  { double r = (w4*w14); tm_lane t = (w4)*d14; w4 = r; d4 = t; }
  { double r = (w5*w5); tm_lane t = (2.*w5)*d5; w14 = r; d14 = t; }
  { double r = (w4/w14); tm_lane t = (d4 - r*d14)/w14; w4 = r; d4 = t; }
  { double r = (w12+w4); tm_lane t = d12 + d4; w12 = r; d12 = t; }
  { double r = (w10?w12:0); tm_lane t = (w10 ? d12 : tm_lane_zero); w12 = r; d12 = t; }
  w10 = (!w10);
  { double r = (w5/w8); tm_lane t = (d5 - r*d8)/w8; w5 = r; d5 = t; }
  { double r = (w10?w5:0); tm_lane t = (w10 ? d5 : tm_lane_zero); w10 = r; d10 = t; }
  { double r = (w12+w10); tm_lane t = d12 + d10; w12 = r; d12 = t; }
  { double r = (w2*w12); tm_lane t = (w12)*d2 + (w2)*d12; w2 = r; d2 = t; }
  { double r = (w2/w13); tm_lane t = (d2 - r*d13)/w13; w2 = r; d2 = t; }
  { double r = (-w2); tm_lane t = -d2; w2 = r; d2 = t; }
  y[0][0] = w2;
  dy[0][0] = d2;
  w2 = x[13][0];
  { double r = (w15*w16); tm_lane t = (w16)*d15 + (w15)*d16; w13 = r; d13 = t; }
  { double r = (w13*w7); tm_lane t = (w7)*d13 + (w13)*d7; w13 = r; d13 = t; }
  { double r = (w0*w11); tm_lane t = (w11)*d0; w10 = r; d10 = t; }
  { double r = (w10*w9); tm_lane t = (w9)*d10 + (w10)*d9; w10 = r; d10 = t; }
  { double r = (w10*w12); tm_lane t = (w12)*d10 + (w10)*d12; w10 = r; d10 = t; }
  { double r = (w10*w6); tm_lane t = (w6)*d10 + (w10)*d6; w10 = r; d10 = t; }
  { double r = (w13-w10); tm_lane t = d13 - d10; w5 = r; d5 = t; }
  { double r = (w2*w5); tm_lane t = (w2)*d5; w5 = r; d5 = t; }
  { double r = (w0*w9); tm_lane t = (w9)*d0 + (w0)*d9; w0 = r; d0 = t; }
  { double r = (w0*w12); tm_lane t = (w12)*d0 + (w0)*d12; w0 = r; d0 = t; }
  { double r = (w0*w7); tm_lane t = (w7)*d0 + (w0)*d7; w0 = r; d0 = t; }
  { double r = (w5+w0); tm_lane t = d5 + d0; w5 = r; d5 = t; }
  { double r = (w11*w15); tm_lane t = (w11)*d15; w11 = r; d11 = t; }
  { double r = (w11*w16); tm_lane t = (w16)*d11 + (w11)*d16; w11 = r; d11 = t; }
  { double r = (w11*w6); tm_lane t = (w6)*d11 + (w11)*d6; w11 = r; d11 = t; }
  { double r = (w5+w11); tm_lane t = d5 + d11; w5 = r; d5 = t; }
  { double r = (-w5); tm_lane t = -d5; w5 = r; d5 = t; }
  y[1][0] = w5;
  dy[1][0] = d5;
  { double r = (w0+w11); tm_lane t = d0 + d11; w0 = r; d0 = t; }
  { double r = (w2*w0); tm_lane t = (w2)*d0; w2 = r; d2 = t; }
  { double r = (w13-w2); tm_lane t = d13 - d2; w13 = r; d13 = t; }
  { double r = (w13-w10); tm_lane t = d13 - d10; w13 = r; d13 = t; }
  y[2][0] = w13;
  dy[2][0] = d13;
}
static void tm_dual2_linear_element_forces(const double* const* x, const tm_lane* const* dx, double* const* y, tm_lane* const* dy) {
  double w0, w1, w2, w3, w4, w5, w6, w7, w8, w9, w10, w11, w12, w13, w14, w15, w16, w17, w18, w19, w20, w21, w22, w23, w24, w25, w26, w27, w28, w29, w30, w31, w32, w33, w34, w35, w36, w37, w38, w39;
  tm_lane d0, d1, d2, d3, d4, d5, d6, d7, d8, d9, d10, d11, d12, d13, d14, d15, d16, d17, d18, d19, d20, d21, d22, d23, d24, d25, d26, d27, d28, d29, d30, d31, d32, d33, d34, d35, d36, d37, d38, d39;
  w0 = x[2][8];
  d0 = dx[2][8];
  w1 = x[0][0];
  d1 = dx[0][0];
  w2 = x[0][6];
  d2 = dx[0][6];
  { double r = (w1-w2); tm_lane t = d1 - d2; w2 = r; d2 = t; }
  w3 = x[2][5];
  d3 = dx[2][5];
  w4 = x[0][4];
  d4 = dx[0][4];
  { double r = (w3*w4); tm_lane t = (w4)*d3 + (w3)*d4; w5 = r; d5 = t; }
  w6 = x[2][0];
  d6 = dx[2][0];
  w7 = x[0][5];
  d7 = dx[0][5];
  { double r = (w6*w7); tm_lane t = (w7)*d6 + (w6)*d7; w8 = r; d8 = t; }
  { double r = (w5+w8); tm_lane t = d5 + d8; w9 = r; d9 = t; }
  w10 = x[0][11];
  d10 = dx[0][11];
  { double r = (w6*w10); tm_lane t = (w10)*d6 + (w6)*d10; w10 = r; d10 = t; }
  { double r = (w9-w10); tm_lane t = d9 - d10; w11 = r; d11 = t; }
  { double r = (w2-w11); tm_lane t = d2 - d11; w11 = r; d11 = t; }
  { double r = (w0*w11); tm_lane t = (w11)*d0 + (w0)*d11; w11 = r; d11 = t; }
  w12 = x[2][9];
  d12 = dx[2][9];
  w13 = x[1][0];
  d13 = dx[1][0];
  w14 = x[1][6];
  d14 = dx[1][6];
  { double r = (w13-w14); tm_lane t = d13 - d14; w14 = r; d14 = t; }
  w15 = x[1][4];
  d15 = dx[1][4];
  { double r = (w3*w15); tm_lane t = (w15)*d3 + (w3)*d15; w16 = r; d16 = t; }
  w17 = x[1][5];
  d17 = dx[1][5];
  { double r = (w6*w17); tm_lane t = (w17)*d6 + (w6)*d17; w18 = r; d18 = t; }
  { double r = (w16+w18); tm_lane t = d16 + d18; w19 = r; d19 = t; }
  w20 = x[1][11];
  d20 = dx[1][11];
  { double r = (w6*w20); tm_lane t = (w20)*d6 + (w6)*d20; w20 = r; d20 = t; }
  { double r = (w19-w20); tm_lane t = d19 - d20; w21 = r; d21 = t; }
  { double r = (w14-w21); tm_lane t = d14 - d21; w21 = r; d21 = t; }
  { double r = (w12*w21); tm_lane t = (w21)*d12 + (w12)*d21; w21 = r; d21 = t; }
  { double r = (w11+w21); tm_lane t = d11 + d21; w11 = r; d11 = t; }
  { double r = (w5-w8); tm_lane t = d5 - d8; w5 = r; d5 = t; }
  { double r = (w5+w10); tm_lane t = d5 + d10; w10 = r; d10 = t; }
  { double r = (w2-w10); tm_lane t = d2 - d10; w2 = r; d2 = t; }
  { double r = (w0*w2); tm_lane t = (w2)*d0 + (w0)*d2; w2 = r; d2 = t; }
  { double r = (w16-w18); tm_lane t = d16 - d18; w16 = r; d16 = t; }
  { double r = (w16+w20); tm_lane t = d16 + d20; w20 = r; d20 = t; }
  { double r = (w14-w20); tm_lane t = d14 - d20; w14 = r; d14 = t; }
  { double r = (w12*w14); tm_lane t = (w14)*d12 + (w12)*d14; w14 = r; d14 = t; }
  { double r = (w2+w14); tm_lane t = d2 + d14; w2 = r; d2 = t; }
  { double r = (w11+w2); tm_lane t = d11 + d2; w14 = r; d14 = t; }
  w20 = x[0][12];
  d20 = dx[0][12];
  { double r = (w1-w20); tm_lane t = d1 - d20; w20 = r; d20 = t; }
  w18 = x[0][17];
  d18 = dx[0][17];
  { double r = (w6*w18); tm_lane t = (w18)*d6 + (w6)*d18; w18 = r; d18 = t; }
  { double r = (w9-w18); tm_lane t = d9 - d18; w9 = r; d9 = t; }
  { double r = (w20-w9); tm_lane t = d20 - d9; w9 = r; d9 = t; }
  { double r = (w0*w9); tm_lane t = (w9)*d0 + (w0)*d9; w9 = r; d9 = t; }
  w10 = x[1][12];
  d10 = dx[1][12];
  { double r = (w13-w10); tm_lane t = d13 - d10; w10 = r; d10 = t; }
  w8 = x[1][17];
  d8 = dx[1][17];
  { double r = (w6*w8); tm_lane t = (w8)*d6 + (w6)*d8; w8 = r; d8 = t; }
  { double r = (w19-w8); tm_lane t = d19 - d8; w19 = r; d19 = t; }
  { double r = (w10-w19); tm_lane t = d10 - d19; w19 = r; d19 = t; }
  { double r = (w12*w19); tm_lane t = (w19)*d12 + (w12)*d19; w19 = r; d19 = t; }
  { double r = (w9+w19); tm_lane t = d9 + d19; w9 = r; d9 = t; }
  { double r = (w14+w9); tm_lane t = d14 + d9; w19 = r; d19 = t; }
  { double r = (w5+w18); tm_lane t = d5 + d18; w5 = r; d5 = t; }
  { double r = (w20-w5); tm_lane t = d20 - d5; w20 = r; d20 = t; }
  { double r = (w0*w20); tm_lane t = (w20)*d0 + (w0)*d20; w0 = r; d0 = t; }
  { double r = (w16+w8); tm_lane t = d16 + d8; w16 = r; d16 = t; }
  { double r = (w10-w16); tm_lane t = d10 - d16; w10 = r; d10 = t; }
  { double r = (w12*w10); tm_lane t = (w10)*d12 + (w12)*d10; w12 = r; d12 = t; }
  { double r = (w0+w12); tm_lane t = d0 + d12; w0 = r; d0 = t; }
  { double r = (w19+w0); tm_lane t = d19 + d0; w19 = r; d19 = t; }
  w12 = x[2][15];
  d12 = dx[2][15];
  w10 = x[2][14];
  d10 = dx[2][14];
  { double r = (w10*w4); tm_lane t = (w4)*d10 + (w10)*d4; w16 = r; d16 = t; }
  w8 = x[2][10];
  d8 = dx[2][10];
  { double r = (w8*w7); tm_lane t = (w7)*d8 + (w8)*d7; w20 = r; d20 = t; }
  { double r = (w16+w20); tm_lane t = d16 + d20; w5 = r; d5 = t; }
  { double r = (w1-w5); tm_lane t = d1 - d5; w5 = r; d5 = t; }
  { double r = (w12*w5); tm_lane t = (w5)*d12 + (w12)*d5; w5 = r; d5 = t; }
  { double r = (w19+w5); tm_lane t = d19 + d5; w19 = r; d19 = t; }
  w18 = x[2][17];
  d18 = dx[2][17];
  { double r = (w10*w15); tm_lane t = (w15)*d10 + (w10)*d15; w21 = r; d21 = t; }
  w22 = x[2][16];
  d22 = dx[2][16];
  { double r = (w22*w17); tm_lane t = (w17)*d22 + (w22)*d17; w23 = r; d23 = t; }
  { double r = (w21+w23); tm_lane t = d21 + d23; w24 = r; d24 = t; }
  { double r = (w13-w24); tm_lane t = d13 - d24; w24 = r; d24 = t; }
  { double r = (w18*w24); tm_lane t = (w24)*d18 + (w18)*d24; w24 = r; d24 = t; }
  { double r = (w19+w24); tm_lane t = d19 + d24; w19 = r; d19 = t; }
  { double r = (w16-w20); tm_lane t = d16 - d20; w16 = r; d16 = t; }
  { double r = (w1-w16); tm_lane t = d1 - d16; w16 = r; d16 = t; }
  { double r = (w12*w16); tm_lane t = (w16)*d12 + (w12)*d16; w16 = r; d16 = t; }
  { double r = (w19+w16); tm_lane t = d19 + d16; w19 = r; d19 = t; }
  { double r = (w21-w23); tm_lane t = d21 - d23; w21 = r; d21 = t; }
  { double r = (w13-w21); tm_lane t = d13 - d21; w21 = r; d21 = t; }
  { double r = (w18*w21); tm_lane t = (w21)*d18 + (w18)*d21; w18 = r; d18 = t; }
  { double r = (w19+w18); tm_lane t = d19 + d18; w19 = r; d19 = t; }
  w21 = x[2][20];
  d21 = dx[2][20];
  w23 = x[2][19];
  d23 = dx[2][19];
  { double r = (w23*w4); tm_lane t = (w4)*d23 + (w23)*d4; w20 = r; d20 = t; }
  { double r = (w1-w20); tm_lane t = d1 - d20; w1 = r; d1 = t; }
  { double r = (w21*w1); tm_lane t = (w1)*d21 + (w21)*d1; w21 = r; d21 = t; }
  w1 = x[2][21];
  d1 = dx[2][21];
  { double r = (w23*w15); tm_lane t = (w15)*d23 + (w23)*d15; w20 = r; d20 = t; }
  { double r = (w13-w20); tm_lane t = d13 - d20; w13 = r; d13 = t; }
  { double r = (w1*w13); tm_lane t = (w13)*d1 + (w1)*d13; w1 = r; d1 = t; }
  { double r = (w21+w1); tm_lane t = d21 + d1; w21 = r; d21 = t; }
  { double r = (w19+w21); tm_lane t = d19 + d21; w19 = r; d19 = t; }
  { double r = (-w19); tm_lane t = -d19; w19 = r; d19 = t; }
  y[0][0] = w19;
  dy[0][0] = d19;
  w19 = x[2][6];
  d19 = dx[2][6];
  w1 = x[0][1];
  d1 = dx[0][1];
  w13 = x[0][7];
  d13 = dx[0][7];
  { double r = (w1-w13); tm_lane t = d1 - d13; w13 = r; d13 = t; }
  w20 = x[0][3];
  d20 = dx[0][3];
  { double r = (w3*w20); tm_lane t = (w20)*d3 + (w3)*d20; w25 = r; d25 = t; }
  w26 = x[2][1];
  d26 = dx[2][1];
  { double r = (w26*w7); tm_lane t = (w7)*d26 + (w26)*d7; w7 = r; d7 = t; }
  { double r = (w25+w7); tm_lane t = d25 + d7; w27 = r; d27 = t; }
  { double r = (w13+w27); tm_lane t = d13 + d27; w13 = r; d13 = t; }
  { double r = (w19*w13); tm_lane t = (w13)*d19 + (w19)*d13; w13 = r; d13 = t; }
  w27 = x[2][7];
  d27 = dx[2][7];
  w28 = x[1][1];
  d28 = dx[1][1];
  w29 = x[1][7];
  d29 = dx[1][7];
  { double r = (w28-w29); tm_lane t = d28 - d29; w29 = r; d29 = t; }
  w30 = x[1][3];
  d30 = dx[1][3];
  { double r = (w3*w30); tm_lane t = (w30)*d3 + (w3)*d30; w31 = r; d31 = t; }
  { double r = (w26*w17); tm_lane t = (w17)*d26 + (w26)*d17; w17 = r; d17 = t; }
  { double r = (w31+w17); tm_lane t = d31 + d17; w32 = r; d32 = t; }
  { double r = (w29+w32); tm_lane t = d29 + d32; w29 = r; d29 = t; }
  { double r = (w27*w29); tm_lane t = (w29)*d27 + (w27)*d29; w29 = r; d29 = t; }
  { double r = (w13+w29); tm_lane t = d13 + d29; w13 = r; d13 = t; }
  { double r = (2.*w13); tm_lane t = 2.*d13; w29 = r; d29 = t; }
  w32 = x[0][13];
  d32 = dx[0][13];
  { double r = (w1-w32); tm_lane t = d1 - d32; w32 = r; d32 = t; }
  { double r = (w25-w7); tm_lane t = d25 - d7; w25 = r; d25 = t; }
  { double r = (w32+w25); tm_lane t = d32 + d25; w32 = r; d32 = t; }
  { double r = (w19*w32); tm_lane t = (w32)*d19 + (w19)*d32; w19 = r; d19 = t; }
  w32 = x[1][13];
  d32 = dx[1][13];
  { double r = (w28-w32); tm_lane t = d28 - d32; w32 = r; d32 = t; }
  { double r = (w31-w17); tm_lane t = d31 - d17; w31 = r; d31 = t; }
  { double r = (w32+w31); tm_lane t = d32 + d31; w32 = r; d32 = t; }
  { double r = (w27*w32); tm_lane t = (w32)*d27 + (w27)*d32; w27 = r; d27 = t; }
  { double r = (w19+w27); tm_lane t = d19 + d27; w19 = r; d19 = t; }
  { double r = (w29+w19); tm_lane t = d29 + d19; w27 = r; d27 = t; }
  { double r = (w27+w19); tm_lane t = d27 + d19; w27 = r; d27 = t; }
  { double r = (w10*w20); tm_lane t = (w20)*d10 + (w10)*d20; w32 = r; d32 = t; }
  { double r = (w1+w32); tm_lane t = d1 + d32; w1 = r; d1 = t; }
  { double r = (w12*w1); tm_lane t = (w1)*d12 + (w12)*d1; w12 = r; d12 = t; }
  { double r = (w27+w12); tm_lane t = d27 + d12; w27 = r; d27 = t; }
  { double r = (w27+w12); tm_lane t = d27 + d12; w27 = r; d27 = t; }
  w1 = x[2][18];
  d1 = dx[2][18];
  { double r = (w10*w30); tm_lane t = (w30)*d10 + (w10)*d30; w32 = r; d32 = t; }
  { double r = (w28+w32); tm_lane t = d28 + d32; w28 = r; d28 = t; }
  { double r = (w1*w28); tm_lane t = (w28)*d1 + (w1)*d28; w1 = r; d1 = t; }
  { double r = (w27+w1); tm_lane t = d27 + d1; w27 = r; d27 = t; }
  { double r = (-w27); tm_lane t = -d27; w27 = r; d27 = t; }
  y[0][1] = w27;
  dy[0][1] = d27;
  w27 = x[2][2];
  d27 = dx[2][2];
  w28 = x[0][2];
  d28 = dx[0][2];
  w32 = x[0][8];
  d32 = dx[0][8];
  { double r = (w28-w32); tm_lane t = d28 - d32; w32 = r; d32 = t; }
  { double r = (w6*w20); tm_lane t = (w20)*d6 + (w6)*d20; w31 = r; d31 = t; }
  { double r = (w26*w4); tm_lane t = (w4)*d26 + (w26)*d4; w4 = r; d4 = t; }
  { double r = (w31-w4); tm_lane t = d31 - d4; w17 = r; d17 = t; }
  w25 = x[0][9];
  d25 = dx[0][9];
  { double r = (w6*w25); tm_lane t = (w25)*d6 + (w6)*d25; w25 = r; d25 = t; }
  { double r = (w17-w25); tm_lane t = d17 - d25; w7 = r; d7 = t; }
  { double r = (w32+w7); tm_lane t = d32 + d7; w7 = r; d7 = t; }
  { double r = (w27*w7); tm_lane t = (w7)*d27 + (w27)*d7; w7 = r; d7 = t; }
  w33 = x[2][3];
  d33 = dx[2][3];
  w34 = x[1][2];
  d34 = dx[1][2];
  w35 = x[1][8];
  d35 = dx[1][8];
  { double r = (w34-w35); tm_lane t = d34 - d35; w35 = r; d35 = t; }
  { double r = (w6*w30); tm_lane t = (w30)*d6 + (w6)*d30; w36 = r; d36 = t; }
  { double r = (w26*w15); tm_lane t = (w15)*d26 + (w26)*d15; w15 = r; d15 = t; }
  { double r = (w36-w15); tm_lane t = d36 - d15; w37 = r; d37 = t; }
  w38 = x[1][9];
  d38 = dx[1][9];
  { double r = (w6*w38); tm_lane t = (w38)*d6 + (w6)*d38; w38 = r; d38 = t; }
  { double r = (w37-w38); tm_lane t = d37 - d38; w39 = r; d39 = t; }
  { double r = (w35+w39); tm_lane t = d35 + d39; w39 = r; d39 = t; }
  { double r = (w33*w39); tm_lane t = (w39)*d33 + (w33)*d39; w39 = r; d39 = t; }
  { double r = (w7+w39); tm_lane t = d7 + d39; w7 = r; d7 = t; }
  w39 = x[2][4];
  d39 = dx[2][4];
  { double r = (w7-w39); tm_lane t = d7 - d39; w7 = r; d7 = t; }
  { double r = (w31+w4); tm_lane t = d31 + d4; w31 = r; d31 = t; }
  { double r = (w31-w25); tm_lane t = d31 - d25; w25 = r; d25 = t; }
  { double r = (w32-w25); tm_lane t = d32 - d25; w32 = r; d32 = t; }
  { double r = (w27*w32); tm_lane t = (w32)*d27 + (w27)*d32; w32 = r; d32 = t; }
  { double r = (w36+w15); tm_lane t = d36 + d15; w36 = r; d36 = t; }
  { double r = (w36-w38); tm_lane t = d36 - d38; w38 = r; d38 = t; }
  { double r = (w35-w38); tm_lane t = d35 - d38; w35 = r; d35 = t; }
  { double r = (w33*w35); tm_lane t = (w35)*d33 + (w33)*d35; w35 = r; d35 = t; }
  { double r = (w32+w35); tm_lane t = d32 + d35; w32 = r; d32 = t; }
  { double r = (w32-w39); tm_lane t = d32 - d39; w32 = r; d32 = t; }
  { double r = (w7+w32); tm_lane t = d7 + d32; w35 = r; d35 = t; }
  w38 = x[0][14];
  d38 = dx[0][14];
  { double r = (w28-w38); tm_lane t = d28 - d38; w38 = r; d38 = t; }
  w15 = x[0][15];
  d15 = dx[0][15];
  { double r = (w6*w15); tm_lane t = (w15)*d6 + (w6)*d15; w15 = r; d15 = t; }
  { double r = (w31-w15); tm_lane t = d31 - d15; w31 = r; d31 = t; }
  { double r = (w38+w31); tm_lane t = d38 + d31; w31 = r; d31 = t; }
  { double r = (w27*w31); tm_lane t = (w31)*d27 + (w27)*d31; w31 = r; d31 = t; }
  w25 = x[1][14];
  d25 = dx[1][14];
  { double r = (w34-w25); tm_lane t = d34 - d25; w25 = r; d25 = t; }
  w4 = x[1][15];
  d4 = dx[1][15];
  { double r = (w6*w4); tm_lane t = (w4)*d6 + (w6)*d4; w4 = r; d4 = t; }
  { double r = (w36-w4); tm_lane t = d36 - d4; w36 = r; d36 = t; }
  { double r = (w25+w36); tm_lane t = d25 + d36; w36 = r; d36 = t; }
  { double r = (w33*w36); tm_lane t = (w36)*d33 + (w33)*d36; w36 = r; d36 = t; }
  { double r = (w31+w36); tm_lane t = d31 + d36; w31 = r; d31 = t; }
  { double r = (w31-w39); tm_lane t = d31 - d39; w31 = r; d31 = t; }
  { double r = (w35+w31); tm_lane t = d35 + d31; w36 = r; d36 = t; }
  { double r = (w17-w15); tm_lane t = d17 - d15; w17 = r; d17 = t; }
  { double r = (w38-w17); tm_lane t = d38 - d17; w38 = r; d38 = t; }
  { double r = (w27*w38); tm_lane t = (w38)*d27 + (w27)*d38; w27 = r; d27 = t; }
  { double r = (w37-w4); tm_lane t = d37 - d4; w37 = r; d37 = t; }
  { double r = (w25-w37); tm_lane t = d25 - d37; w25 = r; d25 = t; }
  { double r = (w33*w25); tm_lane t = (w25)*d33 + (w33)*d25; w33 = r; d33 = t; }
  { double r = (w27+w33); tm_lane t = d27 + d33; w27 = r; d27 = t; }
  { double r = (w27-w39); tm_lane t = d27 - d39; w27 = r; d27 = t; }
  { double r = (w36+w27); tm_lane t = d36 + d27; w36 = r; d36 = t; }
  w39 = x[2][11];
  d39 = dx[2][11];
  { double r = (w8*w20); tm_lane t = (w20)*d8 + (w8)*d20; w20 = r; d20 = t; }
  { double r = (w28+w20); tm_lane t = d28 + d20; w33 = r; d33 = t; }
  { double r = (w39*w33); tm_lane t = (w33)*d39 + (w39)*d33; w33 = r; d33 = t; }
  w25 = x[2][12];
  d25 = dx[2][12];
  { double r = (w8*w30); tm_lane t = (w30)*d8 + (w8)*d30; w30 = r; d30 = t; }
  { double r = (w34+w30); tm_lane t = d34 + d30; w37 = r; d37 = t; }
  { double r = (w25*w37); tm_lane t = (w37)*d25 + (w25)*d37; w37 = r; d37 = t; }
  { double r = (w33+w37); tm_lane t = d33 + d37; w33 = r; d33 = t; }
  w37 = x[2][13];
  d37 = dx[2][13];
  { double r = (w33+w37); tm_lane t = d33 + d37; w33 = r; d33 = t; }
  { double r = (w36+w33); tm_lane t = d36 + d33; w36 = r; d36 = t; }
  { double r = (w28-w20); tm_lane t = d28 - d20; w28 = r; d28 = t; }
  { double r = (w39*w28); tm_lane t = (w28)*d39 + (w39)*d28; w39 = r; d39 = t; }
  { double r = (w34-w30); tm_lane t = d34 - d30; w34 = r; d34 = t; }
  { double r = (w25*w34); tm_lane t = (w34)*d25 + (w25)*d34; w25 = r; d25 = t; }
  { double r = (w39+w25); tm_lane t = d39 + d25; w39 = r; d39 = t; }
  { double r = (w39+w37); tm_lane t = d39 + d37; w39 = r; d39 = t; }
  { double r = (w36+w39); tm_lane t = d36 + d39; w36 = r; d36 = t; }
  { double r = (-w36); tm_lane t = -d36; w36 = r; d36 = t; }
  y[0][2] = w36;
  dy[0][2] = d36;
  { double r = (w6*w7); tm_lane t = (w7)*d6 + (w6)*d7; w36 = r; d36 = t; }
  { double r = (w3*w13); tm_lane t = (w13)*d3 + (w3)*d13; w37 = r; d37 = t; }
  { double r = (w36+w37); tm_lane t = d36 + d37; w25 = r; d25 = t; }
  { double r = (w6*w32); tm_lane t = (w32)*d6 + (w6)*d32; w34 = r; d34 = t; }
  { double r = (w25-w34); tm_lane t = d25 - d34; w25 = r; d25 = t; }
  { double r = (w25+w37); tm_lane t = d25 + d37; w25 = r; d25 = t; }
  { double r = (w6*w31); tm_lane t = (w31)*d6 + (w6)*d31; w37 = r; d37 = t; }
  { double r = (w25+w37); tm_lane t = d25 + d37; w25 = r; d25 = t; }
  { double r = (w3*w19); tm_lane t = (w19)*d3 + (w3)*d19; w30 = r; d30 = t; }
  { double r = (w25+w30); tm_lane t = d25 + d30; w25 = r; d25 = t; }
  { double r = (w6*w27); tm_lane t = (w27)*d6 + (w6)*d27; w28 = r; d28 = t; }
  { double r = (w25-w28); tm_lane t = d25 - d28; w25 = r; d25 = t; }
  { double r = (w25+w30); tm_lane t = d25 + d30; w25 = r; d25 = t; }
  { double r = (w8*w33); tm_lane t = (w33)*d8 + (w8)*d33; w33 = r; d33 = t; }
  { double r = (w25+w33); tm_lane t = d25 + d33; w25 = r; d25 = t; }
  { double r = (w10*w12); tm_lane t = (w12)*d10 + (w10)*d12; w12 = r; d12 = t; }
  { double r = (w25+w12); tm_lane t = d25 + d12; w25 = r; d25 = t; }
  { double r = (w8*w39); tm_lane t = (w39)*d8 + (w8)*d39; w39 = r; d39 = t; }
  { double r = (w25-w39); tm_lane t = d25 - d39; w25 = r; d25 = t; }
  { double r = (w25+w12); tm_lane t = d25 + d12; w25 = r; d25 = t; }
  { double r = (w10*w1); tm_lane t = (w1)*d10 + (w10)*d1; w1 = r; d1 = t; }
  { double r = (w25+w1); tm_lane t = d25 + d1; w25 = r; d25 = t; }
  { double r = (-w25); tm_lane t = -d25; w25 = r; d25 = t; }
  y[0][3] = w25;
  dy[0][3] = d25;
  { double r = (w26*w7); tm_lane t = (w7)*d26 + (w26)*d7; w7 = r; d7 = t; }
  { double r = (w3*w11); tm_lane t = (w11)*d3 + (w3)*d11; w25 = r; d25 = t; }
  { double r = (w7+w25); tm_lane t = d7 + d25; w7 = r; d7 = t; }
  { double r = (w26*w32); tm_lane t = (w32)*d26 + (w26)*d32; w32 = r; d32 = t; }
  { double r = (w7+w32); tm_lane t = d7 + d32; w7 = r; d7 = t; }
  { double r = (w3*w2); tm_lane t = (w2)*d3 + (w3)*d2; w32 = r; d32 = t; }
  { double r = (w7+w32); tm_lane t = d7 + d32; w7 = r; d7 = t; }
  { double r = (w26*w31); tm_lane t = (w31)*d26 + (w26)*d31; w32 = r; d32 = t; }
  { double r = (w7-w32); tm_lane t = d7 - d32; w7 = r; d7 = t; }
  { double r = (w3*w9); tm_lane t = (w9)*d3 + (w3)*d9; w32 = r; d32 = t; }
  { double r = (w7+w32); tm_lane t = d7 + d32; w7 = r; d7 = t; }
  { double r = (w26*w27); tm_lane t = (w27)*d26 + (w26)*d27; w32 = r; d32 = t; }
  { double r = (w7-w32); tm_lane t = d7 - d32; w7 = r; d7 = t; }
  { double r = (w3*w0); tm_lane t = (w0)*d3 + (w3)*d0; w3 = r; d3 = t; }
  { double r = (w7+w3); tm_lane t = d7 + d3; w7 = r; d7 = t; }
  { double r = (w10*w5); tm_lane t = (w5)*d10 + (w10)*d5; w3 = r; d3 = t; }
  { double r = (w7+w3); tm_lane t = d7 + d3; w7 = r; d7 = t; }
  { double r = (w10*w24); tm_lane t = (w24)*d10 + (w10)*d24; w3 = r; d3 = t; }
  { double r = (w7+w3); tm_lane t = d7 + d3; w7 = r; d7 = t; }
  { double r = (w10*w16); tm_lane t = (w16)*d10 + (w10)*d16; w3 = r; d3 = t; }
  { double r = (w7+w3); tm_lane t = d7 + d3; w7 = r; d7 = t; }
  { double r = (w10*w18); tm_lane t = (w18)*d10 + (w10)*d18; w10 = r; d10 = t; }
  { double r = (w7+w10); tm_lane t = d7 + d10; w7 = r; d7 = t; }
  { double r = (w23*w21); tm_lane t = (w21)*d23 + (w23)*d21; w23 = r; d23 = t; }
  { double r = (w7+w23); tm_lane t = d7 + d23; w7 = r; d7 = t; }
  y[0][4] = w7;
  dy[0][4] = d7;
  { double r = (w26*w13); tm_lane t = (w13)*d26 + (w26)*d13; w13 = r; d13 = t; }
  { double r = (w6*w11); tm_lane t = (w11)*d6 + (w6)*d11; w11 = r; d11 = t; }
  { double r = (w13-w11); tm_lane t = d13 - d11; w7 = r; d7 = t; }
  { double r = (w7+w13); tm_lane t = d7 + d13; w7 = r; d7 = t; }
  { double r = (w6*w2); tm_lane t = (w2)*d6 + (w6)*d2; w2 = r; d2 = t; }
  { double r = (w7+w2); tm_lane t = d7 + d2; w7 = r; d7 = t; }
  { double r = (w26*w19); tm_lane t = (w19)*d26 + (w26)*d19; w26 = r; d26 = t; }
  { double r = (w7-w26); tm_lane t = d7 - d26; w7 = r; d7 = t; }
  { double r = (w6*w9); tm_lane t = (w9)*d6 + (w6)*d9; w13 = r; d13 = t; }
  { double r = (w7-w13); tm_lane t = d7 - d13; w7 = r; d7 = t; }
  { double r = (w7-w26); tm_lane t = d7 - d26; w7 = r; d7 = t; }
  { double r = (w6*w0); tm_lane t = (w0)*d6 + (w6)*d0; w6 = r; d6 = t; }
  { double r = (w7+w6); tm_lane t = d7 + d6; w7 = r; d7 = t; }
  { double r = (w8*w5); tm_lane t = (w5)*d8 + (w8)*d5; w5 = r; d5 = t; }
  { double r = (w7-w5); tm_lane t = d7 - d5; w7 = r; d7 = t; }
  { double r = (w22*w24); tm_lane t = (w24)*d22 + (w22)*d24; w24 = r; d24 = t; }
  { double r = (w7-w24); tm_lane t = d7 - d24; w7 = r; d7 = t; }
  { double r = (w8*w16); tm_lane t = (w16)*d8 + (w8)*d16; w8 = r; d8 = t; }
  { double r = (w7+w8); tm_lane t = d7 + d8; w7 = r; d7 = t; }
  { double r = (w22*w18); tm_lane t = (w18)*d22 + (w22)*d18; w22 = r; d22 = t; }
  { double r = (w7+w22); tm_lane t = d7 + d22; w7 = r; d7 = t; }
  { double r = (-w7); tm_lane t = -d7; w7 = r; d7 = t; }
  y[0][5] = w7;
  dy[0][5] = d7;
  y[0][6] = w14;
  dy[0][6] = d14;
  y[0][7] = w29;
  dy[0][7] = d29;
  y[0][8] = w35;
  dy[0][8] = d35;
  { double r = (w36-w34); tm_lane t = d36 - d34; w36 = r; d36 = t; }
  y[0][9] = w36;
  dy[0][9] = d36;
  w36 = 0.0;
  y[0][10] = w36;
  dy[0][10] = tm_lane_zero;
  { double r = (w11-w2); tm_lane t = d11 - d2; w11 = r; d11 = t; }
  { double r = (-w11); tm_lane t = -d11; w11 = r; d11 = t; }
  y[0][11] = w11;
  dy[0][11] = d11;
  { double r = (w9+w0); tm_lane t = d9 + d0; w9 = r; d9 = t; }
  y[0][12] = w9;
  dy[0][12] = d9;
  { double r = (2.*w19); tm_lane t = 2.*d19; w19 = r; d19 = t; }
  y[0][13] = w19;
  dy[0][13] = d19;
  { double r = (w31+w27); tm_lane t = d31 + d27; w31 = r; d31 = t; }
  y[0][14] = w31;
  dy[0][14] = d31;
  { double r = (w37-w28); tm_lane t = d37 - d28; w37 = r; d37 = t; }
  y[0][15] = w37;
  dy[0][15] = d37;
  y[0][16] = w36;
  dy[0][16] = tm_lane_zero;
  { double r = (w13-w6); tm_lane t = d13 - d6; w13 = r; d13 = t; }
  { double r = (-w13); tm_lane t = -d13; w13 = r; d13 = t; }
  y[0][17] = w13;
  dy[0][17] = d13;
}
static void tm_dual0_acceleration(const double* const* x, const tm_lane* const* dx, double* const* y, tm_lane* const* dy) {
  double W1[1];
  double W3[1];
  double W4[1];
  double W5[1];
  double W6[1];
  double W7[1];
  double W8[1];
  double W9[1];
  double W10[1];
  double W11[1];
  double W12[1];
  double W13[1];
  double W14[1];
  double W15[1];
  double W16[1];
  double W17[1];
  double W18[1];
  double W19[1];
  double W20[1];
  double W21[1];
  double W22[1];
  double W24[1];
  double W25[1];
  double W26[1];
  double W27[1];
  double W28[1];
  double W29[1];
  double W30[1];
  double W31[1];
  double W32[1];
  double W33[1];
  double W34[1];
  double W36[1];
  double W37[1];
  double W38[1];
  double W39[1];
  double W40[1];
  double W41[1];
  double W42[1];
  double W43[1];
  double W44[1];
  double W45[1];
  double W46[1];
  double W47[1];
  double W48[1];
  double W49[1];
  double W50[1];
  double W51[1];
  double W52[1];
  double W53[1];
  double W54[1];
  double W55[1];
  double W56[1];
  double W57[1];
  double W58[1];
  double W59[1];
  double W60[1];
  double W61[1];
  double W62[1];
  double W63[1];
  double W64[1];
  double W65[1];
  double W66[1];
  double W67[1];
  double W68[1];
  double W69[1];
  double W70[1];
  double W71[1];
  double W72[18];
  double W73[22];
  double W74[18];
  tm_lane D1[1];
  tm_lane D3[1];
  tm_lane D4[1];
  tm_lane D5[1];
  tm_lane D6[1];
  tm_lane D7[1];
  tm_lane D8[1];
  tm_lane D9[1];
  tm_lane D10[1];
  tm_lane D11[1];
  tm_lane D12[1];
  tm_lane D13[1];
  tm_lane D14[1];
  tm_lane D15[1];
  tm_lane D16[1];
  tm_lane D17[1];
  tm_lane D18[1];
  tm_lane D19[1];
  tm_lane D20[1];
  tm_lane D21[1];
  tm_lane D22[1];
  tm_lane D24[1];
  tm_lane D25[1];
  tm_lane D26[1];
  tm_lane D27[1];
  tm_lane D28[1];
  tm_lane D29[1];
  tm_lane D30[1];
  tm_lane D31[1];
  tm_lane D32[1];
  tm_lane D33[1];
  tm_lane D34[1];
  tm_lane D36[1];
  tm_lane D37[1];
  tm_lane D38[1];
  tm_lane D39[1];
  tm_lane D40[1];
  tm_lane D41[1];
  tm_lane D42[1];
  tm_lane D43[1];
  tm_lane D44[1];
  tm_lane D45[1];
  tm_lane D46[1];
  tm_lane D47[1];
  tm_lane D48[1];
  tm_lane D49[1];
  tm_lane D50[1];
  tm_lane D51[1];
  tm_lane D52[1];
  tm_lane D53[1];
  tm_lane D54[1];
  tm_lane D55[1];
  tm_lane D56[1];
  tm_lane D57[1];
  tm_lane D58[1];
  tm_lane D59[1];
  tm_lane D60[1];
  tm_lane D61[1];
  tm_lane D62[1];
  tm_lane D63[1];
  tm_lane D64[1];
  tm_lane D65[1];
  tm_lane D66[1];
  tm_lane D67[1];
  tm_lane D68[1];
  tm_lane D69[1];
  tm_lane D70[1];
  tm_lane D71[1];
  tm_lane D72[18];
  tm_lane D73[22];
  tm_lane D74[18];
  { double r0 = x[0][3]; tm_lane t0 = dx[0][3]; W1[0] = r0; D1[0] = t0; }
  { double r0 = x[3][23]; tm_lane t0 = dx[3][23]; W3[0] = r0; D3[0] = t0; }
  { double r0 = x[3][12]; tm_lane t0 = dx[3][12]; W4[0] = r0; D4[0] = t0; }
  { double r0 = (W3[0]-W4[0]); tm_lane t0 = D3[0] - D4[0]; W5[0] = r0; D5[0] = t0; }
  { double r0 = (W1[0]*W5[0]); tm_lane t0 = (W5[0])*D1[0] + (W1[0])*D5[0]; W6[0] = r0; D6[0] = t0; }
  { double r0 = x[0][1]; tm_lane t0 = dx[0][1]; W7[0] = r0; D7[0] = t0; }
  { double r0 = (W6[0]-W7[0]); tm_lane t0 = D6[0] - D7[0]; W6[0] = r0; D6[0] = t0; }
  { double r0 = x[3][31]; tm_lane t0 = dx[3][31]; W7[0] = r0; D7[0] = t0; }
  { double r0 = x[3][32]; tm_lane t0 = dx[3][32]; W8[0] = r0; D8[0] = t0; }
  { const double* cx[] = {W6, W7, W8}; const tm_lane* cdx[] = {D6, D7, D8}; double* cy[] = {W9, W10, W11}; tm_lane* cdy[] = {D9, D10, D11}; tm_dual0_lateral_bump_stop_motion(cx, cdx, cy, cdy); }
  { double r0 = (-W9[0]); tm_lane t0 = -D9[0]; W6[0] = r0; D6[0] = t0; }
  { double r0 = (-W10[0]); tm_lane t0 = -D10[0]; W7[0] = r0; D7[0] = t0; }
  { double r0 = x[3][1]; tm_lane t0 = dx[3][1]; W8[0] = r0; D8[0] = t0; }
  { double r0 = x[3][35]; tm_lane t0 = dx[3][35]; W12[0] = r0; D12[0] = t0; }
  { double r0 = (W8[0]*W12[0]); tm_lane t0 = (W12[0])*D8[0] + (W8[0])*D12[0]; W13[0] = r0; D13[0] = t0; }
  { double r0 = (W13[0]+W11[0]); tm_lane t0 = D13[0] + D11[0]; W13[0] = r0; D13[0] = t0; }
  { double r0 = (-W13[0]); tm_lane t0 = -D13[0]; W13[0] = r0; D13[0] = t0; }
  W11[0] = (-2.0);
  W14[0] = 0.5;
  { double r0 = x[0][5]; tm_lane t0 = dx[0][5]; W15[0] = r0; D15[0] = t0; }
  { double r0 = (0.5*W15[0]); tm_lane t0 = (0.5)*D15[0]; W14[0] = r0; D14[0] = t0; }
  { double r0 = x[3][11]; tm_lane t0 = dx[3][11]; W16[0] = r0; D16[0] = t0; }
  { double r0 = (W14[0]*W16[0]); tm_lane t0 = (W16[0])*D14[0] + (W14[0])*D16[0]; W14[0] = r0; D14[0] = t0; }
  { double r0 = x[3][9]; tm_lane t0 = dx[3][9]; W17[0] = r0; D17[0] = t0; }
  { double r0 = (W17[0]-W4[0]); tm_lane t0 = D17[0] - D4[0]; W18[0] = r0; D18[0] = t0; }
  { double r0 = (W1[0]*W18[0]); tm_lane t0 = (W18[0])*D1[0] + (W1[0])*D18[0]; W19[0] = r0; D19[0] = t0; }
  { double r0 = (W14[0]-W19[0]); tm_lane t0 = D14[0] - D19[0]; W14[0] = r0; D14[0] = t0; }
  { double r0 = ((-2.0)*W14[0]); tm_lane t0 = ((-2.0))*D14[0]; W11[0] = r0; D11[0] = t0; }
  W14[0] = (-0.25);
  { double r0 = ((-0.25)*W8[0]); tm_lane t0 = ((-0.25))*D8[0]; W14[0] = r0; D14[0] = t0; }
  { double r0 = (W14[0]*W12[0]); tm_lane t0 = (W12[0])*D14[0] + (W14[0])*D12[0]; W14[0] = r0; D14[0] = t0; }
  W20[0] = (-0.125);
  { double r0 = x[3][0]; tm_lane t0 = dx[3][0]; W21[0] = r0; D21[0] = t0; }
  { double r0 = ((-0.125)*W21[0]); tm_lane t0 = ((-0.125))*D21[0]; W20[0] = r0; D20[0] = t0; }
  { double r0 = (W20[0]*W12[0]); tm_lane t0 = (W12[0])*D20[0] + (W20[0])*D12[0]; W20[0] = r0; D20[0] = t0; }
  { double r0 = (W14[0]+W20[0]); tm_lane t0 = D14[0] + D20[0]; W14[0] = r0; D14[0] = t0; }
  { double r0 = (W11[0]*W14[0]); tm_lane t0 = (W14[0])*D11[0] + (W11[0])*D14[0]; W11[0] = r0; D11[0] = t0; }
  { double r0 = (W4[0]-W3[0]); tm_lane t0 = D4[0] - D3[0]; W3[0] = r0; D3[0] = t0; }
  { double r0 = (W10[0]*W3[0]); tm_lane t0 = (W3[0])*D10[0] + (W10[0])*D3[0]; W10[0] = r0; D10[0] = t0; }
  { double r0 = (W11[0]-W10[0]); tm_lane t0 = D11[0] - D10[0]; W11[0] = r0; D11[0] = t0; }
  W10[0] = (-2.0);
  W20[0] = (-0.5);
  { double r0 = ((-0.5)*W15[0]); tm_lane t0 = ((-0.5))*D15[0]; W20[0] = r0; D20[0] = t0; }
  { double r0 = (W20[0]*W16[0]); tm_lane t0 = (W16[0])*D20[0] + (W20[0])*D16[0]; W20[0] = r0; D20[0] = t0; }
  { double r0 = (W20[0]-W19[0]); tm_lane t0 = D20[0] - D19[0]; W20[0] = r0; D20[0] = t0; }
  { double r0 = ((-2.0)*W20[0]); tm_lane t0 = ((-2.0))*D20[0]; W10[0] = r0; D10[0] = t0; }
  { double r0 = (W10[0]*W14[0]); tm_lane t0 = (W14[0])*D10[0] + (W10[0])*D14[0]; W10[0] = r0; D10[0] = t0; }
  { double r0 = (W11[0]+W10[0]); tm_lane t0 = D11[0] + D10[0]; W11[0] = r0; D11[0] = t0; }
  W10[0] = 0.5;
  { double r0 = (0.5*W1[0]); tm_lane t0 = (0.5)*D1[0]; W10[0] = r0; D10[0] = t0; }
  { double r0 = (W10[0]*W21[0]); tm_lane t0 = (W21[0])*D10[0] + (W10[0])*D21[0]; W10[0] = r0; D10[0] = t0; }
  { double r0 = (W10[0]*W12[0]); tm_lane t0 = (W12[0])*D10[0] + (W10[0])*D12[0]; W10[0] = r0; D10[0] = t0; }
  { double r0 = (W10[0]*W5[0]); tm_lane t0 = (W5[0])*D10[0] + (W10[0])*D5[0]; W10[0] = r0; D10[0] = t0; }
  { double r0 = (W11[0]+W10[0]); tm_lane t0 = D11[0] + D10[0]; W11[0] = r0; D11[0] = t0; }
  W10[0] = (-2.0);
  W20[0] = 0.5;
  { double r0 = (0.5*W15[0]); tm_lane t0 = (0.5)*D15[0]; W20[0] = r0; D20[0] = t0; }
  { double r0 = x[3][13]; tm_lane t0 = dx[3][13]; W19[0] = r0; D19[0] = t0; }
  { double r0 = (W20[0]*W19[0]); tm_lane t0 = (W19[0])*D20[0] + (W20[0])*D19[0]; W20[0] = r0; D20[0] = t0; }
  { double r0 = x[0][4]; tm_lane t0 = dx[0][4]; W22[0] = r0; D22[0] = t0; }
  { double r0 = (W22[0]*W18[0]); tm_lane t0 = (W18[0])*D22[0] + (W22[0])*D18[0]; W18[0] = r0; D18[0] = t0; }
  { double r0 = (W20[0]-W18[0]); tm_lane t0 = D20[0] - D18[0]; W20[0] = r0; D20[0] = t0; }
  { double r0 = ((-2.0)*W20[0]); tm_lane t0 = ((-2.0))*D20[0]; W10[0] = r0; D10[0] = t0; }
  { double r0 = (W10[0]*W14[0]); tm_lane t0 = (W14[0])*D10[0] + (W10[0])*D14[0]; W10[0] = r0; D10[0] = t0; }
  { double r0 = (W9[0]*W5[0]); tm_lane t0 = (W5[0])*D9[0] + (W9[0])*D5[0]; W9[0] = r0; D9[0] = t0; }
  { double r0 = (W10[0]-W9[0]); tm_lane t0 = D10[0] - D9[0]; W10[0] = r0; D10[0] = t0; }
  W9[0] = (-2.0);
  W20[0] = (-0.5);
  { double r0 = ((-0.5)*W15[0]); tm_lane t0 = ((-0.5))*D15[0]; W20[0] = r0; D20[0] = t0; }
  { double r0 = (W20[0]*W19[0]); tm_lane t0 = (W19[0])*D20[0] + (W20[0])*D19[0]; W20[0] = r0; D20[0] = t0; }
  { double r0 = (W20[0]-W18[0]); tm_lane t0 = D20[0] - D18[0]; W20[0] = r0; D20[0] = t0; }
  { double r0 = ((-2.0)*W20[0]); tm_lane t0 = ((-2.0))*D20[0]; W9[0] = r0; D9[0] = t0; }
  { double r0 = (W9[0]*W14[0]); tm_lane t0 = (W14[0])*D9[0] + (W9[0])*D14[0]; W9[0] = r0; D9[0] = t0; }
  { double r0 = (W10[0]+W9[0]); tm_lane t0 = D10[0] + D9[0]; W10[0] = r0; D10[0] = t0; }
  W9[0] = 0.25;
  { double r0 = (0.25*W21[0]); tm_lane t0 = (0.25)*D21[0]; W9[0] = r0; D9[0] = t0; }
  { double r0 = (W9[0]*W12[0]); tm_lane t0 = (W12[0])*D9[0] + (W9[0])*D12[0]; W9[0] = r0; D9[0] = t0; }
  { double r0 = (W22[0]*W5[0]); tm_lane t0 = (W5[0])*D22[0] + (W22[0])*D5[0]; W5[0] = r0; D5[0] = t0; }
  W20[0] = 0.5;
  { double r0 = (0.5*W15[0]); tm_lane t0 = (0.5)*D15[0]; W20[0] = r0; D20[0] = t0; }
  { double r0 = x[3][20]; tm_lane t0 = dx[3][20]; W18[0] = r0; D18[0] = t0; }
  { double r0 = (W20[0]*W18[0]); tm_lane t0 = (W18[0])*D20[0] + (W20[0])*D18[0]; W20[0] = r0; D20[0] = t0; }
  { double r0 = (W5[0]+W20[0]); tm_lane t0 = D5[0] + D20[0]; W20[0] = r0; D20[0] = t0; }
  { double r0 = (W9[0]*W20[0]); tm_lane t0 = (W20[0])*D9[0] + (W9[0])*D20[0]; W9[0] = r0; D9[0] = t0; }
  { double r0 = (W10[0]+W9[0]); tm_lane t0 = D10[0] + D9[0]; W10[0] = r0; D10[0] = t0; }
  W9[0] = 0.25;
  { double r0 = (0.25*W21[0]); tm_lane t0 = (0.25)*D21[0]; W9[0] = r0; D9[0] = t0; }
  { double r0 = (W9[0]*W12[0]); tm_lane t0 = (W12[0])*D9[0] + (W9[0])*D12[0]; W9[0] = r0; D9[0] = t0; }
  W20[0] = (-0.5);
  { double r0 = ((-0.5)*W15[0]); tm_lane t0 = ((-0.5))*D15[0]; W20[0] = r0; D20[0] = t0; }
  { double r0 = (W20[0]*W18[0]); tm_lane t0 = (W18[0])*D20[0] + (W20[0])*D18[0]; W20[0] = r0; D20[0] = t0; }
  { double r0 = (W5[0]+W20[0]); tm_lane t0 = D5[0] + D20[0]; W5[0] = r0; D5[0] = t0; }
  { double r0 = (W9[0]*W5[0]); tm_lane t0 = (W5[0])*D9[0] + (W9[0])*D5[0]; W9[0] = r0; D9[0] = t0; }
  { double r0 = (W10[0]+W9[0]); tm_lane t0 = D10[0] + D9[0]; W10[0] = r0; D10[0] = t0; }
  W9[0] = (-0.5);
  { double r0 = ((-0.5)*W22[0]); tm_lane t0 = ((-0.5))*D22[0]; W9[0] = r0; D9[0] = t0; }
  { double r0 = (W9[0]*W19[0]); tm_lane t0 = (W19[0])*D9[0] + (W9[0])*D19[0]; W9[0] = r0; D9[0] = t0; }
  W5[0] = (-0.5);
  { double r0 = ((-0.5)*W1[0]); tm_lane t0 = ((-0.5))*D1[0]; W5[0] = r0; D5[0] = t0; }
  { double r0 = (W5[0]*W16[0]); tm_lane t0 = (W16[0])*D5[0] + (W5[0])*D16[0]; W5[0] = r0; D5[0] = t0; }
  { double r0 = (W9[0]+W5[0]); tm_lane t0 = D9[0] + D5[0]; W20[0] = r0; D20[0] = t0; }
  { double r0 = (W20[0]*W14[0]); tm_lane t0 = (W14[0])*D20[0] + (W20[0])*D14[0]; W20[0] = r0; D20[0] = t0; }
  W15[0] = 0.5;
  { double r0 = (0.5*W1[0]); tm_lane t0 = (0.5)*D1[0]; W15[0] = r0; D15[0] = t0; }
  { double r0 = (W15[0]*W16[0]); tm_lane t0 = (W16[0])*D15[0] + (W15[0])*D16[0]; W15[0] = r0; D15[0] = t0; }
  { double r0 = (W15[0]+W9[0]); tm_lane t0 = D15[0] + D9[0]; W9[0] = r0; D9[0] = t0; }
  { double r0 = (W9[0]*W14[0]); tm_lane t0 = (W14[0])*D9[0] + (W9[0])*D14[0]; W9[0] = r0; D9[0] = t0; }
  W1[0] = 0.5;
  { double r0 = (0.5*W22[0]); tm_lane t0 = (0.5)*D22[0]; W1[0] = r0; D1[0] = t0; }
  { double r0 = (W1[0]*W19[0]); tm_lane t0 = (W19[0])*D1[0] + (W1[0])*D19[0]; W1[0] = r0; D1[0] = t0; }
  { double r0 = (W1[0]+W5[0]); tm_lane t0 = D1[0] + D5[0]; W5[0] = r0; D5[0] = t0; }
  { double r0 = (W5[0]*W14[0]); tm_lane t0 = (W14[0])*D5[0] + (W5[0])*D14[0]; W5[0] = r0; D5[0] = t0; }
  { double r0 = (W1[0]+W15[0]); tm_lane t0 = D1[0] + D15[0]; W1[0] = r0; D1[0] = t0; }
  { double r0 = (W1[0]*W14[0]); tm_lane t0 = (W14[0])*D1[0] + (W1[0])*D14[0]; W1[0] = r0; D1[0] = t0; }
  { double r0 = (W5[0]+W1[0]); tm_lane t0 = D5[0] + D1[0]; W5[0] = r0; D5[0] = t0; }
  { double r0 = (W9[0]+W5[0]); tm_lane t0 = D9[0] + D5[0]; W9[0] = r0; D9[0] = t0; }
  { double r0 = (W20[0]+W9[0]); tm_lane t0 = D20[0] + D9[0]; W20[0] = r0; D20[0] = t0; }
  { double r0 = (-W20[0]); tm_lane t0 = -D20[0]; W20[0] = r0; D20[0] = t0; }
  W9[0] = 1.0;
  W5[0] = 33.0;
  W1[0] = 34.0;
  W14[0] = 239.0;
  W15[0] = 0.0;
  { double r0 = x[0][7]; tm_lane t0 = dx[0][7]; W22[0] = r0; D22[0] = t0; }
  W24[0] = (-0.012);
  { double r0 = (W22[0]-(-0.012)); tm_lane t0 = D22[0]; W24[0] = r0; D24[0] = t0; }
  W25[0] = 0.0001;
  { double r0 = (W24[0]/0.0001); tm_lane t0 = D24[0]/0.0001; W24[0] = r0; D24[0] = t0; }
  { double r0 = floor(W24[0]); W25[0] = r0; }
  { double r0 = fmax(0.0,W25[0]); W15[0] = r0; }
  { double r0 = fmin(239.0,W15[0]); W14[0] = r0; }
  { double r0 = (34.0*W14[0]); W1[0] = r0; }
  { double r0 = (33.0+W1[0]); W5[0] = r0; }
  { double r0 = (((casadi_int)W5[0]) >= 0 && ((casadi_int)W5[0]) < 8194 ? (x[3] + 36)[((casadi_int)W5[0])] : NAN); W1[0] = r0; }
  { double r0 = (W24[0]-W14[0]); tm_lane t0 = D24[0]; W24[0] = r0; D24[0] = t0; }
  W5[0] = 33.0;
  W15[0] = 34.0;
  W25[0] = 1.0;
  { double r0 = (1.0+W14[0]); W25[0] = r0; }
  { double r0 = (34.0*W25[0]); W15[0] = r0; }
  { double r0 = (33.0+W15[0]); W5[0] = r0; }
  { double r0 = (((casadi_int)W5[0]) >= 0 && ((casadi_int)W5[0]) < 8194 ? (x[3] + 36)[((casadi_int)W5[0])] : NAN); W15[0] = r0; }
  { double r0 = (W15[0]-W1[0]); W15[0] = r0; }
  { double r0 = (W24[0]*W15[0]); tm_lane t0 = (W15[0])*D24[0]; W15[0] = r0; D15[0] = t0; }
  { double r0 = (W1[0]+W15[0]); tm_lane t0 = D15[0]; W1[0] = r0; D1[0] = t0; }
  W15[0] = 34.0;
  { double r0 = (34.0*W14[0]); W15[0] = r0; }
  { double r0 = (((casadi_int)W15[0]) >= 0 && ((casadi_int)W15[0]) < 8194 ? (x[3] + 36)[((casadi_int)W15[0])] : NAN); W5[0] = r0; }
  W15[0] = 34.0;
  W25[0] = 1.0;
  { double r0 = (1.0+W14[0]); W25[0] = r0; }
  { double r0 = (34.0*W25[0]); W15[0] = r0; }
  { double r0 = (((casadi_int)W15[0]) >= 0 && ((casadi_int)W15[0]) < 8194 ? (x[3] + 36)[((casadi_int)W15[0])] : NAN); W25[0] = r0; }
  { double r0 = (W25[0]-W5[0]); W25[0] = r0; }
  { double r0 = (W24[0]*W25[0]); tm_lane t0 = (W25[0])*D24[0]; W25[0] = r0; D25[0] = t0; }
  { double r0 = (W5[0]+W25[0]); tm_lane t0 = D25[0]; W5[0] = r0; D5[0] = t0; }
  { double r0 = (W1[0]-W5[0]); tm_lane t0 = D1[0] - D5[0]; W5[0] = r0; D5[0] = t0; }
  { double r0 = x[0][8]; tm_lane t0 = dx[0][8]; W25[0] = r0; D25[0] = t0; }
  { double r0 = (W5[0]-W25[0]); tm_lane t0 = D5[0] - D25[0]; W5[0] = r0; D5[0] = t0; }
  { double r0 = x[0][9]; tm_lane t0 = dx[0][9]; W15[0] = r0; D15[0] = t0; }
  W26[0] = 32.0;
  W27[0] = 34.0;
  { double r0 = (34.0*W14[0]); W27[0] = r0; }
  { double r0 = (32.0+W27[0]); W26[0] = r0; }
  { double r0 = (((casadi_int)W26[0]) >= 0 && ((casadi_int)W26[0]) < 8194 ? (x[3] + 36)[((casadi_int)W26[0])] : NAN); W27[0] = r0; }
  W26[0] = 32.0;
  W28[0] = 34.0;
  W29[0] = 1.0;
  { double r0 = (1.0+W14[0]); W29[0] = r0; }
  { double r0 = (34.0*W29[0]); W28[0] = r0; }
  { double r0 = (32.0+W28[0]); W26[0] = r0; }
  { double r0 = (((casadi_int)W26[0]) >= 0 && ((casadi_int)W26[0]) < 8194 ? (x[3] + 36)[((casadi_int)W26[0])] : NAN); W28[0] = r0; }
  { double r0 = (W28[0]-W27[0]); W28[0] = r0; }
  { double r0 = (W24[0]*W28[0]); tm_lane t0 = (W28[0])*D24[0]; W28[0] = r0; D28[0] = t0; }
  { double r0 = (W27[0]+W28[0]); tm_lane t0 = D28[0]; W27[0] = r0; D27[0] = t0; }
  { double r0 = (W15[0]-W27[0]); tm_lane t0 = D15[0] - D27[0]; W27[0] = r0; D27[0] = t0; }
  W28[0] = 3.0;
  W26[0] = 34.0;
  { double r0 = (34.0*W14[0]); W26[0] = r0; }
  { double r0 = (3.0+W26[0]); W28[0] = r0; }
  { double r0 = (((casadi_int)W28[0]) >= 0 && ((casadi_int)W28[0]) < 8194 ? (x[3] + 36)[((casadi_int)W28[0])] : NAN); W26[0] = r0; }
  W28[0] = 3.0;
  W29[0] = 34.0;
  W30[0] = 1.0;
  { double r0 = (1.0+W14[0]); W30[0] = r0; }
  { double r0 = (34.0*W30[0]); W29[0] = r0; }
  { double r0 = (3.0+W29[0]); W28[0] = r0; }
  { double r0 = (((casadi_int)W28[0]) >= 0 && ((casadi_int)W28[0]) < 8194 ? (x[3] + 36)[((casadi_int)W28[0])] : NAN); W29[0] = r0; }
  { double r0 = (W29[0]-W26[0]); W29[0] = r0; }
  { double r0 = (W24[0]*W29[0]); tm_lane t0 = (W29[0])*D24[0]; W29[0] = r0; D29[0] = t0; }
  { double r0 = (W26[0]+W29[0]); tm_lane t0 = D29[0]; W26[0] = r0; D26[0] = t0; }
  { double r0 = (W26[0]-W22[0]); tm_lane t0 = D26[0] - D22[0]; W29[0] = r0; D29[0] = t0; }
  W28[0] = 1.0;
  W30[0] = 34.0;
  { double r0 = (34.0*W14[0]); W30[0] = r0; }
  { double r0 = (1.0+W30[0]); W28[0] = r0; }
  { double r0 = (((casadi_int)W28[0]) >= 0 && ((casadi_int)W28[0]) < 8194 ? (x[3] + 36)[((casadi_int)W28[0])] : NAN); W30[0] = r0; }
  W28[0] = 1.0;
  W31[0] = 34.0;
  W32[0] = 1.0;
  { double r0 = (1.0+W14[0]); W32[0] = r0; }
  { double r0 = (34.0*W32[0]); W31[0] = r0; }
  { double r0 = (1.0+W31[0]); W28[0] = r0; }
  { double r0 = (((casadi_int)W28[0]) >= 0 && ((casadi_int)W28[0]) < 8194 ? (x[3] + 36)[((casadi_int)W28[0])] : NAN); W31[0] = r0; }
  { double r0 = (W31[0]-W30[0]); W31[0] = r0; }
  { double r0 = (W24[0]*W31[0]); tm_lane t0 = (W31[0])*D24[0]; W31[0] = r0; D31[0] = t0; }
  { double r0 = (W30[0]+W31[0]); tm_lane t0 = D31[0]; W30[0] = r0; D30[0] = t0; }
  { double r0 = (W30[0]+W17[0]); tm_lane t0 = D30[0] + D17[0]; W31[0] = r0; D31[0] = t0; }
  W28[0] = 2.0;
  W32[0] = 34.0;
  { double r0 = (34.0*W14[0]); W32[0] = r0; }
  { double r0 = (2.0+W32[0]); W28[0] = r0; }
  { double r0 = (((casadi_int)W28[0]) >= 0 && ((casadi_int)W28[0]) < 8194 ? (x[3] + 36)[((casadi_int)W28[0])] : NAN); W32[0] = r0; }
  W28[0] = 2.0;
  W33[0] = 34.0;
  W34[0] = 1.0;
  { double r0 = (1.0+W14[0]); W34[0] = r0; }
  { double r0 = (34.0*W34[0]); W33[0] = r0; }
  { double r0 = (2.0+W33[0]); W28[0] = r0; }
  { double r0 = (((casadi_int)W28[0]) >= 0 && ((casadi_int)W28[0]) < 8194 ? (x[3] + 36)[((casadi_int)W28[0])] : NAN); W33[0] = r0; }
  { double r0 = (W33[0]-W32[0]); W33[0] = r0; }
  { double r0 = (W24[0]*W33[0]); tm_lane t0 = (W33[0])*D24[0]; W33[0] = r0; D33[0] = t0; }
  { double r0 = (W32[0]+W33[0]); tm_lane t0 = D33[0]; W32[0] = r0; D32[0] = t0; }
  { double r0 = tan(W32[0]); tm_lane t0 = D32[0]/(cos(W32[0])*cos(W32[0])); W33[0] = r0; D33[0] = t0; }
  { double r0 = (W31[0]*W33[0]); tm_lane t0 = (W33[0])*D31[0] + (W31[0])*D33[0]; W33[0] = r0; D33[0] = t0; }
  { double r0 = (W29[0]-W33[0]); tm_lane t0 = D29[0] - D33[0]; W29[0] = r0; D29[0] = t0; }
  { double r0 = (W27[0]*W29[0]); tm_lane t0 = (W29[0])*D27[0] + (W27[0])*D29[0]; W29[0] = r0; D29[0] = t0; }
  { double r0 = (W5[0]-W29[0]); tm_lane t0 = D5[0] - D29[0]; W5[0] = r0; D5[0] = t0; }
  W29[0] = 4.0;
  W33[0] = 34.0;
  { double r0 = (34.0*W14[0]); W33[0] = r0; }
  { double r0 = (4.0+W33[0]); W29[0] = r0; }
  { double r0 = (((casadi_int)W29[0]) >= 0 && ((casadi_int)W29[0]) < 8194 ? (x[3] + 36)[((casadi_int)W29[0])] : NAN); W33[0] = r0; }
  W29[0] = 4.0;
  W28[0] = 34.0;
  W34[0] = 1.0;
  { double r0 = (1.0+W14[0]); W34[0] = r0; }
  { double r0 = (34.0*W34[0]); W28[0] = r0; }
  { double r0 = (4.0+W28[0]); W29[0] = r0; }
  { double r0 = (((casadi_int)W29[0]) >= 0 && ((casadi_int)W29[0]) < 8194 ? (x[3] + 36)[((casadi_int)W29[0])] : NAN); W28[0] = r0; }
  { double r0 = (W28[0]-W33[0]); W28[0] = r0; }
  { double r0 = (W24[0]*W28[0]); tm_lane t0 = (W28[0])*D24[0]; W28[0] = r0; D28[0] = t0; }
  { double r0 = (W33[0]+W28[0]); tm_lane t0 = D28[0]; W33[0] = r0; D33[0] = t0; }
  { double r0 = x[1][6]; tm_lane t0 = dx[1][6]; W28[0] = r0; D28[0] = t0; }
  { double r0 = x[3][10]; tm_lane t0 = dx[3][10]; W29[0] = r0; D29[0] = t0; }
  W34[0] = 1.0;
  { double r0 = (W31[0]/W17[0]); tm_lane t0 = (D31[0] - r0*D17[0])/W17[0]; W36[0] = r0; D36[0] = t0; }
  { double r0 = (1.0-W36[0]); tm_lane t0 = -D36[0]; W34[0] = r0; D34[0] = t0; }
  { double r0 = (W29[0]*W34[0]); tm_lane t0 = (W34[0])*D29[0] + (W29[0])*D34[0]; W34[0] = r0; D34[0] = t0; }
  { double r0 = (W28[0]+W34[0]); tm_lane t0 = D28[0] + D34[0]; W34[0] = r0; D34[0] = t0; }
  { double r0 = x[1][10]; tm_lane t0 = dx[1][10]; W36[0] = r0; D36[0] = t0; }
  { double r0 = (W17[0]+W30[0]); tm_lane t0 = D17[0] + D30[0]; W30[0] = r0; D30[0] = t0; }
  { double r0 = (W36[0]*W30[0]); tm_lane t0 = (W30[0])*D36[0] + (W36[0])*D30[0]; W37[0] = r0; D37[0] = t0; }
  { double r0 = (W34[0]-W37[0]); tm_lane t0 = D34[0] - D37[0]; W34[0] = r0; D34[0] = t0; }
  { double r0 = x[1][11]; tm_lane t0 = dx[1][11]; W37[0] = r0; D37[0] = t0; }
  { double r0 = (W26[0]-W22[0]); tm_lane t0 = D26[0] - D22[0]; W26[0] = r0; D26[0] = t0; }
  { double r0 = (W37[0]*W26[0]); tm_lane t0 = (W26[0])*D37[0] + (W37[0])*D26[0]; W38[0] = r0; D38[0] = t0; }
  { double r0 = (W34[0]-W38[0]); tm_lane t0 = D34[0] - D38[0]; W34[0] = r0; D34[0] = t0; }
  { double r0 = x[1][7]; tm_lane t0 = dx[1][7]; W38[0] = r0; D38[0] = t0; }
  { double r0 = x[1][9]; tm_lane t0 = dx[1][9]; W39[0] = r0; D39[0] = t0; }
  { double r0 = (W39[0]*W30[0]); tm_lane t0 = (W30[0])*D39[0] + (W39[0])*D30[0]; W40[0] = r0; D40[0] = t0; }
  { double r0 = (W38[0]+W40[0]); tm_lane t0 = D38[0] + D40[0]; W40[0] = r0; D40[0] = t0; }
  { double r0 = x[0][11]; tm_lane t0 = dx[0][11]; W41[0] = r0; D41[0] = t0; }
  { double r0 = (W29[0]*W41[0]); tm_lane t0 = (W41[0])*D29[0] + (W29[0])*D41[0]; W42[0] = r0; D42[0] = t0; }
  { double r0 = (W42[0]*W31[0]); tm_lane t0 = (W31[0])*D42[0] + (W42[0])*D31[0]; W42[0] = r0; D42[0] = t0; }
  { double r0 = (W42[0]/W17[0]); tm_lane t0 = (D42[0] - r0*D17[0])/W17[0]; W42[0] = r0; D42[0] = t0; }
  { double r0 = (W40[0]-W42[0]); tm_lane t0 = D40[0] - D42[0]; W40[0] = r0; D40[0] = t0; }
  { double r0 = x[1][8]; tm_lane t0 = dx[1][8]; W42[0] = r0; D42[0] = t0; }
  { double r0 = (W39[0]*W26[0]); tm_lane t0 = (W26[0])*D39[0] + (W39[0])*D26[0]; W31[0] = r0; D31[0] = t0; }
  { double r0 = (W42[0]+W31[0]); tm_lane t0 = D42[0] + D31[0]; W31[0] = r0; D31[0] = t0; }
  { double r0 = (W29[0]/W17[0]); tm_lane t0 = (D29[0] - r0*D17[0])/W17[0]; W43[0] = r0; D43[0] = t0; }
  { double r0 = (W36[0]+W43[0]); tm_lane t0 = D36[0] + D43[0]; W44[0] = r0; D44[0] = t0; }
  W45[0] = 5.0;
  W46[0] = 34.0;
  { double r0 = (34.0*W14[0]); W46[0] = r0; }
  { double r0 = (5.0+W46[0]); W45[0] = r0; }
  { double r0 = (((casadi_int)W45[0]) >= 0 && ((casadi_int)W45[0]) < 8194 ? (x[3] + 36)[((casadi_int)W45[0])] : NAN); W46[0] = r0; }
  W45[0] = 5.0;
  W47[0] = 34.0;
  W48[0] = 1.0;
  { double r0 = (1.0+W14[0]); W48[0] = r0; }
  { double r0 = (34.0*W48[0]); W47[0] = r0; }
  { double r0 = (5.0+W47[0]); W45[0] = r0; }
  { double r0 = (((casadi_int)W45[0]) >= 0 && ((casadi_int)W45[0]) < 8194 ? (x[3] + 36)[((casadi_int)W45[0])] : NAN); W47[0] = r0; }
  { double r0 = (W47[0]-W46[0]); W47[0] = r0; }
  { double r0 = (W24[0]*W47[0]); tm_lane t0 = (W47[0])*D24[0]; W47[0] = r0; D47[0] = t0; }
  { double r0 = (W46[0]+W47[0]); tm_lane t0 = D47[0]; W46[0] = r0; D46[0] = t0; }
  W47[0] = 6.0;
  W45[0] = 34.0;
  { double r0 = (34.0*W14[0]); W45[0] = r0; }
  { double r0 = (6.0+W45[0]); W47[0] = r0; }
  { double r0 = (((casadi_int)W47[0]) >= 0 && ((casadi_int)W47[0]) < 8194 ? (x[3] + 36)[((casadi_int)W47[0])] : NAN); W45[0] = r0; }
  W47[0] = 6.0;
  W48[0] = 34.0;
  W49[0] = 1.0;
  { double r0 = (1.0+W14[0]); W49[0] = r0; }
  { double r0 = (34.0*W49[0]); W48[0] = r0; }
  { double r0 = (6.0+W48[0]); W47[0] = r0; }
  { double r0 = (((casadi_int)W47[0]) >= 0 && ((casadi_int)W47[0]) < 8194 ? (x[3] + 36)[((casadi_int)W47[0])] : NAN); W48[0] = r0; }
  { double r0 = (W48[0]-W45[0]); W48[0] = r0; }
  { double r0 = (W24[0]*W48[0]); tm_lane t0 = (W48[0])*D24[0]; W48[0] = r0; D48[0] = t0; }
  { double r0 = (W45[0]+W48[0]); tm_lane t0 = D48[0]; W45[0] = r0; D45[0] = t0; }
  W48[0] = 7.0;
  W47[0] = 34.0;
  { double r0 = (34.0*W14[0]); W47[0] = r0; }
  { double r0 = (7.0+W47[0]); W48[0] = r0; }
  { double r0 = (((casadi_int)W48[0]) >= 0 && ((casadi_int)W48[0]) < 8194 ? (x[3] + 36)[((casadi_int)W48[0])] : NAN); W47[0] = r0; }
  W48[0] = 7.0;
  W49[0] = 34.0;
  W50[0] = 1.0;
  { double r0 = (1.0+W14[0]); W50[0] = r0; }
  { double r0 = (34.0*W50[0]); W49[0] = r0; }
  { double r0 = (7.0+W49[0]); W48[0] = r0; }
  { double r0 = (((casadi_int)W48[0]) >= 0 && ((casadi_int)W48[0]) < 8194 ? (x[3] + 36)[((casadi_int)W48[0])] : NAN); W49[0] = r0; }
  { double r0 = (W49[0]-W47[0]); W49[0] = r0; }
  { double r0 = (W24[0]*W49[0]); tm_lane t0 = (W49[0])*D24[0]; W49[0] = r0; D49[0] = t0; }
  { double r0 = (W47[0]+W49[0]); tm_lane t0 = D49[0]; W47[0] = r0; D47[0] = t0; }
  W49[0] = 0.0;
  { double r0 = x[3][33]; tm_lane t0 = dx[3][33]; W48[0] = r0; D48[0] = t0; }
  { double r0 = x[3][34]; tm_lane t0 = dx[3][34]; W50[0] = r0; D50[0] = t0; }
  { const double* cx[] = {W9, W5, W32, W33, W34, W40, W31, W37, W44, W29, W46, W45, W47, W49, W48, W50}; const tm_lane* cdx[] = {0, D5, D32, D33, D34, D40, D31, D37, D44, D29, D46, D45, D47, 0, D48, D50}; double* cy[] = {W51, W52, W53}; tm_lane* cdy[] = {D51, D52, D53}; tm_dual1_wheel_rail_spatial_contact_motion(cx, cdx, cy, cdy); }
  W9[0] = 1.0;
  W5[0] = 8.0;
  W32[0] = 34.0;
  { double r0 = (34.0*W14[0]); W32[0] = r0; }
  { double r0 = (8.0+W32[0]); W5[0] = r0; }
  { double r0 = (((casadi_int)W5[0]) >= 0 && ((casadi_int)W5[0]) < 8194 ? (x[3] + 36)[((casadi_int)W5[0])] : NAN); W32[0] = r0; }
  W5[0] = 8.0;
  W33[0] = 34.0;
  W34[0] = 1.0;
  { double r0 = (1.0+W14[0]); W34[0] = r0; }
  { double r0 = (34.0*W34[0]); W33[0] = r0; }
  { double r0 = (8.0+W33[0]); W5[0] = r0; }
  { double r0 = (((casadi_int)W5[0]) >= 0 && ((casadi_int)W5[0]) < 8194 ? (x[3] + 36)[((casadi_int)W5[0])] : NAN); W33[0] = r0; }
  { double r0 = (W33[0]-W32[0]); W33[0] = r0; }
  { double r0 = (W24[0]*W33[0]); tm_lane t0 = (W33[0])*D24[0]; W33[0] = r0; D33[0] = t0; }
  { double r0 = (W32[0]+W33[0]); tm_lane t0 = D33[0]; W32[0] = r0; D32[0] = t0; }
  { double r0 = (W1[0]-W32[0]); tm_lane t0 = D1[0] - D32[0]; W1[0] = r0; D1[0] = t0; }
  { double r0 = (W1[0]-W25[0]); tm_lane t0 = D1[0] - D25[0]; W1[0] = r0; D1[0] = t0; }
  W32[0] = 11.0;
  W33[0] = 34.0;
  { double r0 = (34.0*W14[0]); W33[0] = r0; }
  { double r0 = (11.0+W33[0]); W32[0] = r0; }
  { double r0 = (((casadi_int)W32[0]) >= 0 && ((casadi_int)W32[0]) < 8194 ? (x[3] + 36)[((casadi_int)W32[0])] : NAN); W33[0] = r0; }
  W32[0] = 11.0;
  W5[0] = 34.0;
  W34[0] = 1.0;
  { double r0 = (1.0+W14[0]); W34[0] = r0; }
  { double r0 = (34.0*W34[0]); W5[0] = r0; }
  { double r0 = (11.0+W5[0]); W32[0] = r0; }
  { double r0 = (((casadi_int)W32[0]) >= 0 && ((casadi_int)W32[0]) < 8194 ? (x[3] + 36)[((casadi_int)W32[0])] : NAN); W5[0] = r0; }
  { double r0 = (W5[0]-W33[0]); W5[0] = r0; }
  { double r0 = (W24[0]*W5[0]); tm_lane t0 = (W5[0])*D24[0]; W5[0] = r0; D5[0] = t0; }
  { double r0 = (W33[0]+W5[0]); tm_lane t0 = D5[0]; W33[0] = r0; D33[0] = t0; }
  { double r0 = (W33[0]-W22[0]); tm_lane t0 = D33[0] - D22[0]; W5[0] = r0; D5[0] = t0; }
  W32[0] = 9.0;
  W34[0] = 34.0;
  { double r0 = (34.0*W14[0]); W34[0] = r0; }
  { double r0 = (9.0+W34[0]); W32[0] = r0; }
  { double r0 = (((casadi_int)W32[0]) >= 0 && ((casadi_int)W32[0]) < 8194 ? (x[3] + 36)[((casadi_int)W32[0])] : NAN); W34[0] = r0; }
  W32[0] = 9.0;
  W40[0] = 34.0;
  W31[0] = 1.0;
  { double r0 = (1.0+W14[0]); W31[0] = r0; }
  { double r0 = (34.0*W31[0]); W40[0] = r0; }
  { double r0 = (9.0+W40[0]); W32[0] = r0; }
  { double r0 = (((casadi_int)W32[0]) >= 0 && ((casadi_int)W32[0]) < 8194 ? (x[3] + 36)[((casadi_int)W32[0])] : NAN); W40[0] = r0; }
  { double r0 = (W40[0]-W34[0]); W40[0] = r0; }
  { double r0 = (W24[0]*W40[0]); tm_lane t0 = (W40[0])*D24[0]; W40[0] = r0; D40[0] = t0; }
  { double r0 = (W34[0]+W40[0]); tm_lane t0 = D40[0]; W34[0] = r0; D34[0] = t0; }
  { double r0 = (W34[0]+W17[0]); tm_lane t0 = D34[0] + D17[0]; W40[0] = r0; D40[0] = t0; }
  W32[0] = 10.0;
  W31[0] = 34.0;
  { double r0 = (34.0*W14[0]); W31[0] = r0; }
  { double r0 = (10.0+W31[0]); W32[0] = r0; }
  { double r0 = (((casadi_int)W32[0]) >= 0 && ((casadi_int)W32[0]) < 8194 ? (x[3] + 36)[((casadi_int)W32[0])] : NAN); W31[0] = r0; }
  W32[0] = 10.0;
  W46[0] = 34.0;
  W45[0] = 1.0;
  { double r0 = (1.0+W14[0]); W45[0] = r0; }
  { double r0 = (34.0*W45[0]); W46[0] = r0; }
  { double r0 = (10.0+W46[0]); W32[0] = r0; }
  { double r0 = (((casadi_int)W32[0]) >= 0 && ((casadi_int)W32[0]) < 8194 ? (x[3] + 36)[((casadi_int)W32[0])] : NAN); W46[0] = r0; }
  { double r0 = (W46[0]-W31[0]); W46[0] = r0; }
  { double r0 = (W24[0]*W46[0]); tm_lane t0 = (W46[0])*D24[0]; W46[0] = r0; D46[0] = t0; }
  { double r0 = (W31[0]+W46[0]); tm_lane t0 = D46[0]; W31[0] = r0; D31[0] = t0; }
  { double r0 = tan(W31[0]); tm_lane t0 = D31[0]/(cos(W31[0])*cos(W31[0])); W46[0] = r0; D46[0] = t0; }
  { double r0 = (W40[0]*W46[0]); tm_lane t0 = (W46[0])*D40[0] + (W40[0])*D46[0]; W46[0] = r0; D46[0] = t0; }
  { double r0 = (W5[0]-W46[0]); tm_lane t0 = D5[0] - D46[0]; W5[0] = r0; D5[0] = t0; }
  { double r0 = (W27[0]*W5[0]); tm_lane t0 = (W5[0])*D27[0] + (W27[0])*D5[0]; W27[0] = r0; D27[0] = t0; }
  { double r0 = (W1[0]-W27[0]); tm_lane t0 = D1[0] - D27[0]; W1[0] = r0; D1[0] = t0; }
  W27[0] = 12.0;
  W5[0] = 34.0;
  { double r0 = (34.0*W14[0]); W5[0] = r0; }
  { double r0 = (12.0+W5[0]); W27[0] = r0; }
  { double r0 = (((casadi_int)W27[0]) >= 0 && ((casadi_int)W27[0]) < 8194 ? (x[3] + 36)[((casadi_int)W27[0])] : NAN); W5[0] = r0; }
  W27[0] = 12.0;
  W46[0] = 34.0;
  W32[0] = 1.0;
  { double r0 = (1.0+W14[0]); W32[0] = r0; }
  { double r0 = (34.0*W32[0]); W46[0] = r0; }
  { double r0 = (12.0+W46[0]); W27[0] = r0; }
  { double r0 = (((casadi_int)W27[0]) >= 0 && ((casadi_int)W27[0]) < 8194 ? (x[3] + 36)[((casadi_int)W27[0])] : NAN); W46[0] = r0; }
  { double r0 = (W46[0]-W5[0]); W46[0] = r0; }
  { double r0 = (W24[0]*W46[0]); tm_lane t0 = (W46[0])*D24[0]; W46[0] = r0; D46[0] = t0; }
  { double r0 = (W5[0]+W46[0]); tm_lane t0 = D46[0]; W5[0] = r0; D5[0] = t0; }
  W46[0] = 1.0;
  { double r0 = (W40[0]/W17[0]); tm_lane t0 = (D40[0] - r0*D17[0])/W17[0]; W27[0] = r0; D27[0] = t0; }
  { double r0 = (1.0-W27[0]); tm_lane t0 = -D27[0]; W46[0] = r0; D46[0] = t0; }
  { double r0 = (W29[0]*W46[0]); tm_lane t0 = (W46[0])*D29[0] + (W29[0])*D46[0]; W46[0] = r0; D46[0] = t0; }
  { double r0 = (W28[0]+W46[0]); tm_lane t0 = D28[0] + D46[0]; W46[0] = r0; D46[0] = t0; }
  { double r0 = (W17[0]+W34[0]); tm_lane t0 = D17[0] + D34[0]; W34[0] = r0; D34[0] = t0; }
  { double r0 = (W36[0]*W34[0]); tm_lane t0 = (W34[0])*D36[0] + (W36[0])*D34[0]; W27[0] = r0; D27[0] = t0; }
  { double r0 = (W46[0]-W27[0]); tm_lane t0 = D46[0] - D27[0]; W46[0] = r0; D46[0] = t0; }
  { double r0 = (W33[0]-W22[0]); tm_lane t0 = D33[0] - D22[0]; W33[0] = r0; D33[0] = t0; }
  { double r0 = (W37[0]*W33[0]); tm_lane t0 = (W33[0])*D37[0] + (W37[0])*D33[0]; W27[0] = r0; D27[0] = t0; }
  { double r0 = (W46[0]-W27[0]); tm_lane t0 = D46[0] - D27[0]; W46[0] = r0; D46[0] = t0; }
  { double r0 = (W39[0]*W34[0]); tm_lane t0 = (W34[0])*D39[0] + (W39[0])*D34[0]; W27[0] = r0; D27[0] = t0; }
  { double r0 = (W38[0]+W27[0]); tm_lane t0 = D38[0] + D27[0]; W27[0] = r0; D27[0] = t0; }
  { double r0 = (W29[0]*W41[0]); tm_lane t0 = (W41[0])*D29[0] + (W29[0])*D41[0]; W32[0] = r0; D32[0] = t0; }
  { double r0 = (W32[0]*W40[0]); tm_lane t0 = (W40[0])*D32[0] + (W32[0])*D40[0]; W32[0] = r0; D32[0] = t0; }
  { double r0 = (W32[0]/W17[0]); tm_lane t0 = (D32[0] - r0*D17[0])/W17[0]; W32[0] = r0; D32[0] = t0; }
  { double r0 = (W27[0]-W32[0]); tm_lane t0 = D27[0] - D32[0]; W27[0] = r0; D27[0] = t0; }
  { double r0 = (W39[0]*W33[0]); tm_lane t0 = (W33[0])*D39[0] + (W39[0])*D33[0]; W32[0] = r0; D32[0] = t0; }
  { double r0 = (W42[0]+W32[0]); tm_lane t0 = D42[0] + D32[0]; W32[0] = r0; D32[0] = t0; }
  W40[0] = 13.0;
  W45[0] = 34.0;
  { double r0 = (34.0*W14[0]); W45[0] = r0; }
  { double r0 = (13.0+W45[0]); W40[0] = r0; }
  { double r0 = (((casadi_int)W40[0]) >= 0 && ((casadi_int)W40[0]) < 8194 ? (x[3] + 36)[((casadi_int)W40[0])] : NAN); W45[0] = r0; }
  W40[0] = 13.0;
  W47[0] = 34.0;
  W49[0] = 1.0;
  { double r0 = (1.0+W14[0]); W49[0] = r0; }
  { double r0 = (34.0*W49[0]); W47[0] = r0; }
  { double r0 = (13.0+W47[0]); W40[0] = r0; }
  { double r0 = (((casadi_int)W40[0]) >= 0 && ((casadi_int)W40[0]) < 8194 ? (x[3] + 36)[((casadi_int)W40[0])] : NAN); W47[0] = r0; }
  { double r0 = (W47[0]-W45[0]); W47[0] = r0; }
  { double r0 = (W24[0]*W47[0]); tm_lane t0 = (W47[0])*D24[0]; W47[0] = r0; D47[0] = t0; }
  { double r0 = (W45[0]+W47[0]); tm_lane t0 = D47[0]; W45[0] = r0; D45[0] = t0; }
  W47[0] = 14.0;
  W40[0] = 34.0;
  { double r0 = (34.0*W14[0]); W40[0] = r0; }
  { double r0 = (14.0+W40[0]); W47[0] = r0; }
  { double r0 = (((casadi_int)W47[0]) >= 0 && ((casadi_int)W47[0]) < 8194 ? (x[3] + 36)[((casadi_int)W47[0])] : NAN); W40[0] = r0; }
  W47[0] = 14.0;
  W49[0] = 34.0;
  W54[0] = 1.0;
  { double r0 = (1.0+W14[0]); W54[0] = r0; }
  { double r0 = (34.0*W54[0]); W49[0] = r0; }
  { double r0 = (14.0+W49[0]); W47[0] = r0; }
  { double r0 = (((casadi_int)W47[0]) >= 0 && ((casadi_int)W47[0]) < 8194 ? (x[3] + 36)[((casadi_int)W47[0])] : NAN); W49[0] = r0; }
  { double r0 = (W49[0]-W40[0]); W49[0] = r0; }
  { double r0 = (W24[0]*W49[0]); tm_lane t0 = (W49[0])*D24[0]; W49[0] = r0; D49[0] = t0; }
  { double r0 = (W40[0]+W49[0]); tm_lane t0 = D49[0]; W40[0] = r0; D40[0] = t0; }
  W49[0] = 15.0;
  W47[0] = 34.0;
  { double r0 = (34.0*W14[0]); W47[0] = r0; }
  { double r0 = (15.0+W47[0]); W49[0] = r0; }
  { double r0 = (((casadi_int)W49[0]) >= 0 && ((casadi_int)W49[0]) < 8194 ? (x[3] + 36)[((casadi_int)W49[0])] : NAN); W47[0] = r0; }
  W49[0] = 15.0;
  W54[0] = 34.0;
  W55[0] = 1.0;
  { double r0 = (1.0+W14[0]); W55[0] = r0; }
  { double r0 = (34.0*W55[0]); W54[0] = r0; }
  { double r0 = (15.0+W54[0]); W49[0] = r0; }
  { double r0 = (((casadi_int)W49[0]) >= 0 && ((casadi_int)W49[0]) < 8194 ? (x[3] + 36)[((casadi_int)W49[0])] : NAN); W54[0] = r0; }
  { double r0 = (W54[0]-W47[0]); W54[0] = r0; }
  { double r0 = (W24[0]*W54[0]); tm_lane t0 = (W54[0])*D24[0]; W54[0] = r0; D54[0] = t0; }
  { double r0 = (W47[0]+W54[0]); tm_lane t0 = D54[0]; W47[0] = r0; D47[0] = t0; }
  W54[0] = 0.0;
  { const double* cx[] = {W9, W1, W31, W5, W46, W27, W32, W37, W44, W29, W45, W40, W47, W54, W48, W50}; const tm_lane* cdx[] = {0, D1, D31, D5, D46, D27, D32, D37, D44, D29, D45, D40, D47, 0, D48, D50}; double* cy[] = {W49, W55, W56}; tm_lane* cdy[] = {D49, D55, D56}; tm_dual1_wheel_rail_spatial_contact_motion(cx, cdx, cy, cdy); }
  { double r0 = (W51[0]+W49[0]); tm_lane t0 = D51[0] + D49[0]; W9[0] = r0; D9[0] = t0; }
  W1[0] = (-1.0);
  W31[0] = 33.0;
  W5[0] = 34.0;
  { double r0 = (34.0*W14[0]); W5[0] = r0; }
  { double r0 = (33.0+W5[0]); W31[0] = r0; }
  { double r0 = (((casadi_int)W31[0]) >= 0 && ((casadi_int)W31[0]) < 8194 ? (x[3] + 36)[((casadi_int)W31[0])] : NAN); W5[0] = r0; }
  W31[0] = 33.0;
  W46[0] = 34.0;
  W27[0] = 1.0;
  { double r0 = (1.0+W14[0]); W27[0] = r0; }
  { double r0 = (34.0*W27[0]); W46[0] = r0; }
  { double r0 = (33.0+W46[0]); W31[0] = r0; }
  { double r0 = (((casadi_int)W31[0]) >= 0 && ((casadi_int)W31[0]) < 8194 ? (x[3] + 36)[((casadi_int)W31[0])] : NAN); W46[0] = r0; }
  { double r0 = (W46[0]-W5[0]); W46[0] = r0; }
  { double r0 = (W24[0]*W46[0]); tm_lane t0 = (W46[0])*D24[0]; W46[0] = r0; D46[0] = t0; }
  { double r0 = (W5[0]+W46[0]); tm_lane t0 = D46[0]; W5[0] = r0; D5[0] = t0; }
  W46[0] = 16.0;
  W31[0] = 34.0;
  { double r0 = (34.0*W14[0]); W31[0] = r0; }
  { double r0 = (16.0+W31[0]); W46[0] = r0; }
  { double r0 = (((casadi_int)W46[0]) >= 0 && ((casadi_int)W46[0]) < 8194 ? (x[3] + 36)[((casadi_int)W46[0])] : NAN); W31[0] = r0; }
  W46[0] = 16.0;
  W27[0] = 34.0;
  W32[0] = 1.0;
  { double r0 = (1.0+W14[0]); W32[0] = r0; }
  { double r0 = (34.0*W32[0]); W27[0] = r0; }
  { double r0 = (16.0+W27[0]); W46[0] = r0; }
  { double r0 = (((casadi_int)W46[0]) >= 0 && ((casadi_int)W46[0]) < 8194 ? (x[3] + 36)[((casadi_int)W46[0])] : NAN); W27[0] = r0; }
  { double r0 = (W27[0]-W31[0]); W27[0] = r0; }
  { double r0 = (W24[0]*W27[0]); tm_lane t0 = (W27[0])*D24[0]; W27[0] = r0; D27[0] = t0; }
  { double r0 = (W31[0]+W27[0]); tm_lane t0 = D27[0]; W31[0] = r0; D31[0] = t0; }
  { double r0 = (W5[0]-W31[0]); tm_lane t0 = D5[0] - D31[0]; W31[0] = r0; D31[0] = t0; }
  { double r0 = (W31[0]-W25[0]); tm_lane t0 = D31[0] - D25[0]; W31[0] = r0; D31[0] = t0; }
  W27[0] = 32.0;
  W46[0] = 34.0;
  { double r0 = (34.0*W14[0]); W46[0] = r0; }
  { double r0 = (32.0+W46[0]); W27[0] = r0; }
  { double r0 = (((casadi_int)W27[0]) >= 0 && ((casadi_int)W27[0]) < 8194 ? (x[3] + 36)[((casadi_int)W27[0])] : NAN); W46[0] = r0; }
  W27[0] = 32.0;
  W32[0] = 34.0;
  W45[0] = 1.0;
  { double r0 = (1.0+W14[0]); W45[0] = r0; }
  { double r0 = (34.0*W45[0]); W32[0] = r0; }
  { double r0 = (32.0+W32[0]); W27[0] = r0; }
  { double r0 = (((casadi_int)W27[0]) >= 0 && ((casadi_int)W27[0]) < 8194 ? (x[3] + 36)[((casadi_int)W27[0])] : NAN); W32[0] = r0; }
  { double r0 = (W32[0]-W46[0]); W32[0] = r0; }
  { double r0 = (W24[0]*W32[0]); tm_lane t0 = (W32[0])*D24[0]; W32[0] = r0; D32[0] = t0; }
  { double r0 = (W46[0]+W32[0]); tm_lane t0 = D32[0]; W46[0] = r0; D46[0] = t0; }
  { double r0 = (W15[0]-W46[0]); tm_lane t0 = D15[0] - D46[0]; W15[0] = r0; D15[0] = t0; }
  W46[0] = 19.0;
  W32[0] = 34.0;
  { double r0 = (34.0*W14[0]); W32[0] = r0; }
  { double r0 = (19.0+W32[0]); W46[0] = r0; }
  { double r0 = (((casadi_int)W46[0]) >= 0 && ((casadi_int)W46[0]) < 8194 ? (x[3] + 36)[((casadi_int)W46[0])] : NAN); W32[0] = r0; }
  W46[0] = 19.0;
  W27[0] = 34.0;
  W45[0] = 1.0;
  { double r0 = (1.0+W14[0]); W45[0] = r0; }
  { double r0 = (34.0*W45[0]); W27[0] = r0; }
  { double r0 = (19.0+W27[0]); W46[0] = r0; }
  { double r0 = (((casadi_int)W46[0]) >= 0 && ((casadi_int)W46[0]) < 8194 ? (x[3] + 36)[((casadi_int)W46[0])] : NAN); W27[0] = r0; }
  { double r0 = (W27[0]-W32[0]); W27[0] = r0; }
  { double r0 = (W24[0]*W27[0]); tm_lane t0 = (W27[0])*D24[0]; W27[0] = r0; D27[0] = t0; }
  { double r0 = (W32[0]+W27[0]); tm_lane t0 = D27[0]; W32[0] = r0; D32[0] = t0; }
  { double r0 = (W32[0]-W22[0]); tm_lane t0 = D32[0] - D22[0]; W27[0] = r0; D27[0] = t0; }
  W46[0] = 17.0;
  W45[0] = 34.0;
  { double r0 = (34.0*W14[0]); W45[0] = r0; }
  { double r0 = (17.0+W45[0]); W46[0] = r0; }
  { double r0 = (((casadi_int)W46[0]) >= 0 && ((casadi_int)W46[0]) < 8194 ? (x[3] + 36)[((casadi_int)W46[0])] : NAN); W45[0] = r0; }
  W46[0] = 17.0;
  W40[0] = 34.0;
  W47[0] = 1.0;
  { double r0 = (1.0+W14[0]); W47[0] = r0; }
  { double r0 = (34.0*W47[0]); W40[0] = r0; }
  { double r0 = (17.0+W40[0]); W46[0] = r0; }
  { double r0 = (((casadi_int)W46[0]) >= 0 && ((casadi_int)W46[0]) < 8194 ? (x[3] + 36)[((casadi_int)W46[0])] : NAN); W40[0] = r0; }
  { double r0 = (W40[0]-W45[0]); W40[0] = r0; }
  { double r0 = (W24[0]*W40[0]); tm_lane t0 = (W40[0])*D24[0]; W40[0] = r0; D40[0] = t0; }
  { double r0 = (W45[0]+W40[0]); tm_lane t0 = D40[0]; W45[0] = r0; D45[0] = t0; }
  { double r0 = (W17[0]+W45[0]); tm_lane t0 = D17[0] + D45[0]; W40[0] = r0; D40[0] = t0; }
  W46[0] = 18.0;
  W47[0] = 34.0;
  { double r0 = (34.0*W14[0]); W47[0] = r0; }
  { double r0 = (18.0+W47[0]); W46[0] = r0; }
  { double r0 = (((casadi_int)W46[0]) >= 0 && ((casadi_int)W46[0]) < 8194 ? (x[3] + 36)[((casadi_int)W46[0])] : NAN); W47[0] = r0; }
  W46[0] = 18.0;
  W54[0] = 34.0;
  W57[0] = 1.0;
  { double r0 = (1.0+W14[0]); W57[0] = r0; }
  { double r0 = (34.0*W57[0]); W54[0] = r0; }
  { double r0 = (18.0+W54[0]); W46[0] = r0; }
  { double r0 = (((casadi_int)W46[0]) >= 0 && ((casadi_int)W46[0]) < 8194 ? (x[3] + 36)[((casadi_int)W46[0])] : NAN); W54[0] = r0; }
  { double r0 = (W54[0]-W47[0]); W54[0] = r0; }
  { double r0 = (W24[0]*W54[0]); tm_lane t0 = (W54[0])*D24[0]; W54[0] = r0; D54[0] = t0; }
  { double r0 = (W47[0]+W54[0]); tm_lane t0 = D54[0]; W47[0] = r0; D47[0] = t0; }
  { double r0 = tan(W47[0]); tm_lane t0 = D47[0]/(cos(W47[0])*cos(W47[0])); W54[0] = r0; D54[0] = t0; }
  { double r0 = (W40[0]*W54[0]); tm_lane t0 = (W54[0])*D40[0] + (W40[0])*D54[0]; W54[0] = r0; D54[0] = t0; }
  { double r0 = (W27[0]+W54[0]); tm_lane t0 = D27[0] + D54[0]; W27[0] = r0; D27[0] = t0; }
  { double r0 = (W15[0]*W27[0]); tm_lane t0 = (W27[0])*D15[0] + (W15[0])*D27[0]; W27[0] = r0; D27[0] = t0; }
  { double r0 = (W31[0]-W27[0]); tm_lane t0 = D31[0] - D27[0]; W31[0] = r0; D31[0] = t0; }
  W27[0] = 20.0;
  W54[0] = 34.0;
  { double r0 = (34.0*W14[0]); W54[0] = r0; }
  { double r0 = (20.0+W54[0]); W27[0] = r0; }
  { double r0 = (((casadi_int)W27[0]) >= 0 && ((casadi_int)W27[0]) < 8194 ? (x[3] + 36)[((casadi_int)W27[0])] : NAN); W54[0] = r0; }
  W27[0] = 20.0;
  W46[0] = 34.0;
  W57[0] = 1.0;
  { double r0 = (1.0+W14[0]); W57[0] = r0; }
  { double r0 = (34.0*W57[0]); W46[0] = r0; }
  { double r0 = (20.0+W46[0]); W27[0] = r0; }
  { double r0 = (((casadi_int)W27[0]) >= 0 && ((casadi_int)W27[0]) < 8194 ? (x[3] + 36)[((casadi_int)W27[0])] : NAN); W46[0] = r0; }
  { double r0 = (W46[0]-W54[0]); W46[0] = r0; }
  { double r0 = (W24[0]*W46[0]); tm_lane t0 = (W46[0])*D24[0]; W46[0] = r0; D46[0] = t0; }
  { double r0 = (W54[0]+W46[0]); tm_lane t0 = D46[0]; W54[0] = r0; D54[0] = t0; }
  W46[0] = 1.0;
  { double r0 = (W45[0]+W17[0]); tm_lane t0 = D45[0] + D17[0]; W45[0] = r0; D45[0] = t0; }
  { double r0 = (W45[0]/W17[0]); tm_lane t0 = (D45[0] - r0*D17[0])/W17[0]; W27[0] = r0; D27[0] = t0; }
  { double r0 = (1.0-W27[0]); tm_lane t0 = -D27[0]; W46[0] = r0; D46[0] = t0; }
  { double r0 = (W29[0]*W46[0]); tm_lane t0 = (W46[0])*D29[0] + (W29[0])*D46[0]; W46[0] = r0; D46[0] = t0; }
  { double r0 = (W28[0]+W46[0]); tm_lane t0 = D28[0] + D46[0]; W46[0] = r0; D46[0] = t0; }
  { double r0 = (W36[0]*W40[0]); tm_lane t0 = (W40[0])*D36[0] + (W36[0])*D40[0]; W27[0] = r0; D27[0] = t0; }
  { double r0 = (W46[0]-W27[0]); tm_lane t0 = D46[0] - D27[0]; W46[0] = r0; D46[0] = t0; }
  { double r0 = (W32[0]-W22[0]); tm_lane t0 = D32[0] - D22[0]; W32[0] = r0; D32[0] = t0; }
  { double r0 = (W37[0]*W32[0]); tm_lane t0 = (W32[0])*D37[0] + (W37[0])*D32[0]; W27[0] = r0; D27[0] = t0; }
  { double r0 = (W46[0]-W27[0]); tm_lane t0 = D46[0] - D27[0]; W46[0] = r0; D46[0] = t0; }
  { double r0 = (W39[0]*W40[0]); tm_lane t0 = (W40[0])*D39[0] + (W39[0])*D40[0]; W27[0] = r0; D27[0] = t0; }
  { double r0 = (W38[0]+W27[0]); tm_lane t0 = D38[0] + D27[0]; W27[0] = r0; D27[0] = t0; }
  { double r0 = (W29[0]*W41[0]); tm_lane t0 = (W41[0])*D29[0] + (W29[0])*D41[0]; W57[0] = r0; D57[0] = t0; }
  { double r0 = (W57[0]*W45[0]); tm_lane t0 = (W45[0])*D57[0] + (W57[0])*D45[0]; W57[0] = r0; D57[0] = t0; }
  { double r0 = (W57[0]/W17[0]); tm_lane t0 = (D57[0] - r0*D17[0])/W17[0]; W57[0] = r0; D57[0] = t0; }
  { double r0 = (W27[0]-W57[0]); tm_lane t0 = D27[0] - D57[0]; W27[0] = r0; D27[0] = t0; }
  { double r0 = (W39[0]*W32[0]); tm_lane t0 = (W32[0])*D39[0] + (W39[0])*D32[0]; W57[0] = r0; D57[0] = t0; }
  { double r0 = (W42[0]+W57[0]); tm_lane t0 = D42[0] + D57[0]; W57[0] = r0; D57[0] = t0; }
  W45[0] = 21.0;
  W58[0] = 34.0;
  { double r0 = (34.0*W14[0]); W58[0] = r0; }
  { double r0 = (21.0+W58[0]); W45[0] = r0; }
  { double r0 = (((casadi_int)W45[0]) >= 0 && ((casadi_int)W45[0]) < 8194 ? (x[3] + 36)[((casadi_int)W45[0])] : NAN); W58[0] = r0; }
  W45[0] = 21.0;
  W59[0] = 34.0;
  W60[0] = 1.0;
  { double r0 = (1.0+W14[0]); W60[0] = r0; }
  { double r0 = (34.0*W60[0]); W59[0] = r0; }
  { double r0 = (21.0+W59[0]); W45[0] = r0; }
  { double r0 = (((casadi_int)W45[0]) >= 0 && ((casadi_int)W45[0]) < 8194 ? (x[3] + 36)[((casadi_int)W45[0])] : NAN); W59[0] = r0; }
  { double r0 = (W59[0]-W58[0]); W59[0] = r0; }
  { double r0 = (W24[0]*W59[0]); tm_lane t0 = (W59[0])*D24[0]; W59[0] = r0; D59[0] = t0; }
  { double r0 = (W58[0]+W59[0]); tm_lane t0 = D59[0]; W58[0] = r0; D58[0] = t0; }
  W59[0] = 22.0;
  W45[0] = 34.0;
  { double r0 = (34.0*W14[0]); W45[0] = r0; }
  { double r0 = (22.0+W45[0]); W59[0] = r0; }
  { double r0 = (((casadi_int)W59[0]) >= 0 && ((casadi_int)W59[0]) < 8194 ? (x[3] + 36)[((casadi_int)W59[0])] : NAN); W45[0] = r0; }
  W59[0] = 22.0;
  W60[0] = 34.0;
  W61[0] = 1.0;
  { double r0 = (1.0+W14[0]); W61[0] = r0; }
  { double r0 = (34.0*W61[0]); W60[0] = r0; }
  { double r0 = (22.0+W60[0]); W59[0] = r0; }
  { double r0 = (((casadi_int)W59[0]) >= 0 && ((casadi_int)W59[0]) < 8194 ? (x[3] + 36)[((casadi_int)W59[0])] : NAN); W60[0] = r0; }
  { double r0 = (W60[0]-W45[0]); W60[0] = r0; }
  { double r0 = (W24[0]*W60[0]); tm_lane t0 = (W60[0])*D24[0]; W60[0] = r0; D60[0] = t0; }
  { double r0 = (W45[0]+W60[0]); tm_lane t0 = D60[0]; W45[0] = r0; D45[0] = t0; }
  W60[0] = 23.0;
  W59[0] = 34.0;
  { double r0 = (34.0*W14[0]); W59[0] = r0; }
  { double r0 = (23.0+W59[0]); W60[0] = r0; }
  { double r0 = (((casadi_int)W60[0]) >= 0 && ((casadi_int)W60[0]) < 8194 ? (x[3] + 36)[((casadi_int)W60[0])] : NAN); W59[0] = r0; }
  W60[0] = 23.0;
  W61[0] = 34.0;
  W62[0] = 1.0;
  { double r0 = (1.0+W14[0]); W62[0] = r0; }
  { double r0 = (34.0*W62[0]); W61[0] = r0; }
  { double r0 = (23.0+W61[0]); W60[0] = r0; }
  { double r0 = (((casadi_int)W60[0]) >= 0 && ((casadi_int)W60[0]) < 8194 ? (x[3] + 36)[((casadi_int)W60[0])] : NAN); W61[0] = r0; }
  { double r0 = (W61[0]-W59[0]); W61[0] = r0; }
  { double r0 = (W24[0]*W61[0]); tm_lane t0 = (W61[0])*D24[0]; W61[0] = r0; D61[0] = t0; }
  { double r0 = (W59[0]+W61[0]); tm_lane t0 = D61[0]; W59[0] = r0; D59[0] = t0; }
  W61[0] = 0.0;
  { const double* cx[] = {W1, W31, W47, W54, W46, W27, W57, W37, W44, W29, W58, W45, W59, W61, W48, W50}; const tm_lane* cdx[] = {0, D31, D47, D54, D46, D27, D57, D37, D44, D29, D58, D45, D59, 0, D48, D50}; double* cy[] = {W60, W62, W63}; tm_lane* cdy[] = {D60, D62, D63}; tm_dual1_wheel_rail_spatial_contact_motion(cx, cdx, cy, cdy); }
  { double r0 = (W9[0]+W60[0]); tm_lane t0 = D9[0] + D60[0]; W9[0] = r0; D9[0] = t0; }
  W1[0] = (-1.0);
  W31[0] = 24.0;
  W47[0] = 34.0;
  { double r0 = (34.0*W14[0]); W47[0] = r0; }
  { double r0 = (24.0+W47[0]); W31[0] = r0; }
  { double r0 = (((casadi_int)W31[0]) >= 0 && ((casadi_int)W31[0]) < 8194 ? (x[3] + 36)[((casadi_int)W31[0])] : NAN); W47[0] = r0; }
  W31[0] = 24.0;
  W54[0] = 34.0;
  W46[0] = 1.0;
  { double r0 = (1.0+W14[0]); W46[0] = r0; }
  { double r0 = (34.0*W46[0]); W54[0] = r0; }
  { double r0 = (24.0+W54[0]); W31[0] = r0; }
  { double r0 = (((casadi_int)W31[0]) >= 0 && ((casadi_int)W31[0]) < 8194 ? (x[3] + 36)[((casadi_int)W31[0])] : NAN); W54[0] = r0; }
  { double r0 = (W54[0]-W47[0]); W54[0] = r0; }
  { double r0 = (W24[0]*W54[0]); tm_lane t0 = (W54[0])*D24[0]; W54[0] = r0; D54[0] = t0; }
  { double r0 = (W47[0]+W54[0]); tm_lane t0 = D54[0]; W47[0] = r0; D47[0] = t0; }
  { double r0 = (W5[0]-W47[0]); tm_lane t0 = D5[0] - D47[0]; W5[0] = r0; D5[0] = t0; }
  { double r0 = (W5[0]-W25[0]); tm_lane t0 = D5[0] - D25[0]; W5[0] = r0; D5[0] = t0; }
  W25[0] = 27.0;
  W47[0] = 34.0;
  { double r0 = (34.0*W14[0]); W47[0] = r0; }
  { double r0 = (27.0+W47[0]); W25[0] = r0; }
  { double r0 = (((casadi_int)W25[0]) >= 0 && ((casadi_int)W25[0]) < 8194 ? (x[3] + 36)[((casadi_int)W25[0])] : NAN); W47[0] = r0; }
  W25[0] = 27.0;
  W54[0] = 34.0;
  W31[0] = 1.0;
  { double r0 = (1.0+W14[0]); W31[0] = r0; }
  { double r0 = (34.0*W31[0]); W54[0] = r0; }
  { double r0 = (27.0+W54[0]); W25[0] = r0; }
  { double r0 = (((casadi_int)W25[0]) >= 0 && ((casadi_int)W25[0]) < 8194 ? (x[3] + 36)[((casadi_int)W25[0])] : NAN); W54[0] = r0; }
  { double r0 = (W54[0]-W47[0]); W54[0] = r0; }
  { double r0 = (W24[0]*W54[0]); tm_lane t0 = (W54[0])*D24[0]; W54[0] = r0; D54[0] = t0; }
  { double r0 = (W47[0]+W54[0]); tm_lane t0 = D54[0]; W47[0] = r0; D47[0] = t0; }
  { double r0 = (W47[0]-W22[0]); tm_lane t0 = D47[0] - D22[0]; W54[0] = r0; D54[0] = t0; }
  W25[0] = 25.0;
  W31[0] = 34.0;
  { double r0 = (34.0*W14[0]); W31[0] = r0; }
  { double r0 = (25.0+W31[0]); W25[0] = r0; }
  { double r0 = (((casadi_int)W25[0]) >= 0 && ((casadi_int)W25[0]) < 8194 ? (x[3] + 36)[((casadi_int)W25[0])] : NAN); W31[0] = r0; }
  W25[0] = 25.0;
  W46[0] = 34.0;
  W27[0] = 1.0;
  { double r0 = (1.0+W14[0]); W27[0] = r0; }
  { double r0 = (34.0*W27[0]); W46[0] = r0; }
  { double r0 = (25.0+W46[0]); W25[0] = r0; }
  { double r0 = (((casadi_int)W25[0]) >= 0 && ((casadi_int)W25[0]) < 8194 ? (x[3] + 36)[((casadi_int)W25[0])] : NAN); W46[0] = r0; }
  { double r0 = (W46[0]-W31[0]); W46[0] = r0; }
  { double r0 = (W24[0]*W46[0]); tm_lane t0 = (W46[0])*D24[0]; W46[0] = r0; D46[0] = t0; }
  { double r0 = (W31[0]+W46[0]); tm_lane t0 = D46[0]; W31[0] = r0; D31[0] = t0; }
  { double r0 = (W17[0]+W31[0]); tm_lane t0 = D17[0] + D31[0]; W46[0] = r0; D46[0] = t0; }
  W25[0] = 26.0;
  W27[0] = 34.0;
  { double r0 = (34.0*W14[0]); W27[0] = r0; }
  { double r0 = (26.0+W27[0]); W25[0] = r0; }
  { double r0 = (((casadi_int)W25[0]) >= 0 && ((casadi_int)W25[0]) < 8194 ? (x[3] + 36)[((casadi_int)W25[0])] : NAN); W27[0] = r0; }
  W25[0] = 26.0;
  W57[0] = 34.0;
  W58[0] = 1.0;
  { double r0 = (1.0+W14[0]); W58[0] = r0; }
  { double r0 = (34.0*W58[0]); W57[0] = r0; }
  { double r0 = (26.0+W57[0]); W25[0] = r0; }
  { double r0 = (((casadi_int)W25[0]) >= 0 && ((casadi_int)W25[0]) < 8194 ? (x[3] + 36)[((casadi_int)W25[0])] : NAN); W57[0] = r0; }
  { double r0 = (W57[0]-W27[0]); W57[0] = r0; }
  { double r0 = (W24[0]*W57[0]); tm_lane t0 = (W57[0])*D24[0]; W57[0] = r0; D57[0] = t0; }
  { double r0 = (W27[0]+W57[0]); tm_lane t0 = D57[0]; W27[0] = r0; D27[0] = t0; }
  { double r0 = tan(W27[0]); tm_lane t0 = D27[0]/(cos(W27[0])*cos(W27[0])); W57[0] = r0; D57[0] = t0; }
  { double r0 = (W46[0]*W57[0]); tm_lane t0 = (W57[0])*D46[0] + (W46[0])*D57[0]; W57[0] = r0; D57[0] = t0; }
  { double r0 = (W54[0]+W57[0]); tm_lane t0 = D54[0] + D57[0]; W54[0] = r0; D54[0] = t0; }
  { double r0 = (W15[0]*W54[0]); tm_lane t0 = (W54[0])*D15[0] + (W15[0])*D54[0]; W15[0] = r0; D15[0] = t0; }
  { double r0 = (W5[0]-W15[0]); tm_lane t0 = D5[0] - D15[0]; W5[0] = r0; D5[0] = t0; }
  W15[0] = 28.0;
  W54[0] = 34.0;
  { double r0 = (34.0*W14[0]); W54[0] = r0; }
  { double r0 = (28.0+W54[0]); W15[0] = r0; }
  { double r0 = (((casadi_int)W15[0]) >= 0 && ((casadi_int)W15[0]) < 8194 ? (x[3] + 36)[((casadi_int)W15[0])] : NAN); W54[0] = r0; }
  W15[0] = 28.0;
  W57[0] = 34.0;
  W25[0] = 1.0;
  { double r0 = (1.0+W14[0]); W25[0] = r0; }
  { double r0 = (34.0*W25[0]); W57[0] = r0; }
  { double r0 = (28.0+W57[0]); W15[0] = r0; }
  { double r0 = (((casadi_int)W15[0]) >= 0 && ((casadi_int)W15[0]) < 8194 ? (x[3] + 36)[((casadi_int)W15[0])] : NAN); W57[0] = r0; }
  { double r0 = (W57[0]-W54[0]); W57[0] = r0; }
  { double r0 = (W24[0]*W57[0]); tm_lane t0 = (W57[0])*D24[0]; W57[0] = r0; D57[0] = t0; }
  { double r0 = (W54[0]+W57[0]); tm_lane t0 = D57[0]; W54[0] = r0; D54[0] = t0; }
  W57[0] = 1.0;
  { double r0 = (W31[0]+W17[0]); tm_lane t0 = D31[0] + D17[0]; W31[0] = r0; D31[0] = t0; }
  { double r0 = (W31[0]/W17[0]); tm_lane t0 = (D31[0] - r0*D17[0])/W17[0]; W15[0] = r0; D15[0] = t0; }
  { double r0 = (1.0-W15[0]); tm_lane t0 = -D15[0]; W57[0] = r0; D57[0] = t0; }
  { double r0 = (W29[0]*W57[0]); tm_lane t0 = (W57[0])*D29[0] + (W29[0])*D57[0]; W57[0] = r0; D57[0] = t0; }
  { double r0 = (W28[0]+W57[0]); tm_lane t0 = D28[0] + D57[0]; W28[0] = r0; D28[0] = t0; }
  { double r0 = (W36[0]*W46[0]); tm_lane t0 = (W46[0])*D36[0] + (W36[0])*D46[0]; W36[0] = r0; D36[0] = t0; }
  { double r0 = (W28[0]-W36[0]); tm_lane t0 = D28[0] - D36[0]; W28[0] = r0; D28[0] = t0; }
  { double r0 = (W47[0]-W22[0]); tm_lane t0 = D47[0] - D22[0]; W47[0] = r0; D47[0] = t0; }
  { double r0 = (W37[0]*W47[0]); tm_lane t0 = (W47[0])*D37[0] + (W37[0])*D47[0]; W22[0] = r0; D22[0] = t0; }
  { double r0 = (W28[0]-W22[0]); tm_lane t0 = D28[0] - D22[0]; W28[0] = r0; D28[0] = t0; }
  { double r0 = (W39[0]*W46[0]); tm_lane t0 = (W46[0])*D39[0] + (W39[0])*D46[0]; W22[0] = r0; D22[0] = t0; }
  { double r0 = (W38[0]+W22[0]); tm_lane t0 = D38[0] + D22[0]; W38[0] = r0; D38[0] = t0; }
  { double r0 = (W29[0]*W41[0]); tm_lane t0 = (W41[0])*D29[0] + (W29[0])*D41[0]; W41[0] = r0; D41[0] = t0; }
  { double r0 = (W41[0]*W31[0]); tm_lane t0 = (W31[0])*D41[0] + (W41[0])*D31[0]; W41[0] = r0; D41[0] = t0; }
  { double r0 = (W41[0]/W17[0]); tm_lane t0 = (D41[0] - r0*D17[0])/W17[0]; W41[0] = r0; D41[0] = t0; }
  { double r0 = (W38[0]-W41[0]); tm_lane t0 = D38[0] - D41[0]; W38[0] = r0; D38[0] = t0; }
  { double r0 = (W39[0]*W47[0]); tm_lane t0 = (W47[0])*D39[0] + (W39[0])*D47[0]; W41[0] = r0; D41[0] = t0; }
  { double r0 = (W42[0]+W41[0]); tm_lane t0 = D42[0] + D41[0]; W42[0] = r0; D42[0] = t0; }
  W41[0] = 29.0;
  W31[0] = 34.0;
  { double r0 = (34.0*W14[0]); W31[0] = r0; }
  { double r0 = (29.0+W31[0]); W41[0] = r0; }
  { double r0 = (((casadi_int)W41[0]) >= 0 && ((casadi_int)W41[0]) < 8194 ? (x[3] + 36)[((casadi_int)W41[0])] : NAN); W31[0] = r0; }
  W41[0] = 29.0;
  W22[0] = 34.0;
  W36[0] = 1.0;
  { double r0 = (1.0+W14[0]); W36[0] = r0; }
  { double r0 = (34.0*W36[0]); W22[0] = r0; }
  { double r0 = (29.0+W22[0]); W41[0] = r0; }
  { double r0 = (((casadi_int)W41[0]) >= 0 && ((casadi_int)W41[0]) < 8194 ? (x[3] + 36)[((casadi_int)W41[0])] : NAN); W22[0] = r0; }
  { double r0 = (W22[0]-W31[0]); W22[0] = r0; }
  { double r0 = (W24[0]*W22[0]); tm_lane t0 = (W22[0])*D24[0]; W22[0] = r0; D22[0] = t0; }
  { double r0 = (W31[0]+W22[0]); tm_lane t0 = D22[0]; W31[0] = r0; D31[0] = t0; }
  W22[0] = 30.0;
  W41[0] = 34.0;
  { double r0 = (34.0*W14[0]); W41[0] = r0; }
  { double r0 = (30.0+W41[0]); W22[0] = r0; }
  { double r0 = (((casadi_int)W22[0]) >= 0 && ((casadi_int)W22[0]) < 8194 ? (x[3] + 36)[((casadi_int)W22[0])] : NAN); W41[0] = r0; }
  W22[0] = 30.0;
  W36[0] = 34.0;
  W57[0] = 1.0;
  { double r0 = (1.0+W14[0]); W57[0] = r0; }
  { double r0 = (34.0*W57[0]); W36[0] = r0; }
  { double r0 = (30.0+W36[0]); W22[0] = r0; }
  { double r0 = (((casadi_int)W22[0]) >= 0 && ((casadi_int)W22[0]) < 8194 ? (x[3] + 36)[((casadi_int)W22[0])] : NAN); W36[0] = r0; }
  { double r0 = (W36[0]-W41[0]); W36[0] = r0; }
  { double r0 = (W24[0]*W36[0]); tm_lane t0 = (W36[0])*D24[0]; W36[0] = r0; D36[0] = t0; }
  { double r0 = (W41[0]+W36[0]); tm_lane t0 = D36[0]; W41[0] = r0; D41[0] = t0; }
  W36[0] = 31.0;
  W22[0] = 34.0;
  { double r0 = (34.0*W14[0]); W22[0] = r0; }
  { double r0 = (31.0+W22[0]); W36[0] = r0; }
  { double r0 = (((casadi_int)W36[0]) >= 0 && ((casadi_int)W36[0]) < 8194 ? (x[3] + 36)[((casadi_int)W36[0])] : NAN); W22[0] = r0; }
  W36[0] = 31.0;
  W57[0] = 34.0;
  W15[0] = 1.0;
  { double r0 = (1.0+W14[0]); W15[0] = r0; }
  { double r0 = (34.0*W15[0]); W57[0] = r0; }
  { double r0 = (31.0+W57[0]); W36[0] = r0; }
  { double r0 = (((casadi_int)W36[0]) >= 0 && ((casadi_int)W36[0]) < 8194 ? (x[3] + 36)[((casadi_int)W36[0])] : NAN); W57[0] = r0; }
  { double r0 = (W57[0]-W22[0]); W57[0] = r0; }
  { double r0 = (W24[0]*W57[0]); tm_lane t0 = (W57[0])*D24[0]; W24[0] = r0; D24[0] = t0; }
  { double r0 = (W22[0]+W24[0]); tm_lane t0 = D24[0]; W22[0] = r0; D22[0] = t0; }
  W24[0] = 0.0;
  { const double* cx[] = {W1, W5, W27, W54, W28, W38, W42, W37, W44, W29, W31, W41, W22, W24, W48, W50}; const tm_lane* cdx[] = {0, D5, D27, D54, D28, D38, D42, D37, D44, D29, D31, D41, D22, 0, D48, D50}; double* cy[] = {W57, W36, W15}; tm_lane* cdy[] = {D57, D36, D15}; tm_dual1_wheel_rail_spatial_contact_motion(cx, cdx, cy, cdy); }
  { double r0 = (W9[0]+W57[0]); tm_lane t0 = D9[0] + D57[0]; W9[0] = r0; D9[0] = t0; }
  { double r0 = (W52[0]+W55[0]); tm_lane t0 = D52[0] + D55[0]; W1[0] = r0; D1[0] = t0; }
  { double r0 = (W1[0]+W62[0]); tm_lane t0 = D1[0] + D62[0]; W1[0] = r0; D1[0] = t0; }
  { double r0 = (W1[0]+W36[0]); tm_lane t0 = D1[0] + D36[0]; W1[0] = r0; D1[0] = t0; }
  { double r0 = (W53[0]+W56[0]); tm_lane t0 = D53[0] + D56[0]; W5[0] = r0; D5[0] = t0; }
  { double r0 = (W5[0]+W63[0]); tm_lane t0 = D5[0] + D63[0]; W5[0] = r0; D5[0] = t0; }
  { double r0 = (W5[0]+W15[0]); tm_lane t0 = D5[0] + D15[0]; W5[0] = r0; D5[0] = t0; }
  { double r0 = x[3][5]; tm_lane t0 = dx[3][5]; W27[0] = r0; D27[0] = t0; }
  { double r0 = (W12[0]*W27[0]); tm_lane t0 = (W27[0])*D12[0] + (W12[0])*D27[0]; W54[0] = r0; D54[0] = t0; }
  { double r0 = (W5[0]-W54[0]); tm_lane t0 = D5[0] - D54[0]; W5[0] = r0; D5[0] = t0; }
  { double r0 = (W53[0]*W26[0]); tm_lane t0 = (W26[0])*D53[0] + (W53[0])*D26[0]; W53[0] = r0; D53[0] = t0; }
  { double r0 = (W56[0]*W33[0]); tm_lane t0 = (W33[0])*D56[0] + (W56[0])*D33[0]; W56[0] = r0; D56[0] = t0; }
  { double r0 = (W53[0]+W56[0]); tm_lane t0 = D53[0] + D56[0]; W53[0] = r0; D53[0] = t0; }
  { double r0 = (W63[0]*W32[0]); tm_lane t0 = (W32[0])*D63[0] + (W63[0])*D32[0]; W63[0] = r0; D63[0] = t0; }
  { double r0 = (W53[0]+W63[0]); tm_lane t0 = D53[0] + D63[0]; W53[0] = r0; D53[0] = t0; }
  { double r0 = (W15[0]*W47[0]); tm_lane t0 = (W47[0])*D15[0] + (W15[0])*D47[0]; W15[0] = r0; D15[0] = t0; }
  { double r0 = (W53[0]+W15[0]); tm_lane t0 = D53[0] + D15[0]; W53[0] = r0; D53[0] = t0; }
  { double r0 = (W52[0]*W30[0]); tm_lane t0 = (W30[0])*D52[0] + (W52[0])*D30[0]; W52[0] = r0; D52[0] = t0; }
  { double r0 = (W53[0]+W52[0]); tm_lane t0 = D53[0] + D52[0]; W53[0] = r0; D53[0] = t0; }
  { double r0 = (W55[0]*W34[0]); tm_lane t0 = (W34[0])*D55[0] + (W55[0])*D34[0]; W55[0] = r0; D55[0] = t0; }
  { double r0 = (W53[0]+W55[0]); tm_lane t0 = D53[0] + D55[0]; W53[0] = r0; D53[0] = t0; }
  { double r0 = (W62[0]*W40[0]); tm_lane t0 = (W40[0])*D62[0] + (W62[0])*D40[0]; W62[0] = r0; D62[0] = t0; }
  { double r0 = (W53[0]+W62[0]); tm_lane t0 = D53[0] + D62[0]; W53[0] = r0; D53[0] = t0; }
  { double r0 = (W36[0]*W46[0]); tm_lane t0 = (W46[0])*D36[0] + (W36[0])*D46[0]; W36[0] = r0; D36[0] = t0; }
  { double r0 = (W53[0]+W36[0]); tm_lane t0 = D53[0] + D36[0]; W53[0] = r0; D53[0] = t0; }
  { double r0 = x[3][6]; tm_lane t0 = dx[3][6]; W36[0] = r0; D36[0] = t0; }
  { double r0 = (W37[0]*W36[0]); tm_lane t0 = (W36[0])*D37[0] + (W37[0])*D36[0]; W37[0] = r0; D37[0] = t0; }
  { double r0 = (W37[0]*W44[0]); tm_lane t0 = (W44[0])*D37[0] + (W37[0])*D44[0]; W37[0] = r0; D37[0] = t0; }
  { double r0 = (W53[0]+W37[0]); tm_lane t0 = D53[0] + D37[0]; W53[0] = r0; D53[0] = t0; }
  { double r0 = (W57[0]*W46[0]); tm_lane t0 = (W46[0])*D57[0] + (W57[0])*D46[0]; W46[0] = r0; D46[0] = t0; }
  { double r0 = (W60[0]*W40[0]); tm_lane t0 = (W40[0])*D60[0] + (W60[0])*D40[0]; W40[0] = r0; D40[0] = t0; }
  { double r0 = (W49[0]*W34[0]); tm_lane t0 = (W34[0])*D49[0] + (W49[0])*D34[0]; W34[0] = r0; D34[0] = t0; }
  { double r0 = (W51[0]*W30[0]); tm_lane t0 = (W30[0])*D51[0] + (W51[0])*D30[0]; W30[0] = r0; D30[0] = t0; }
  { double r0 = (W34[0]+W30[0]); tm_lane t0 = D34[0] + D30[0]; W34[0] = r0; D34[0] = t0; }
  { double r0 = (W40[0]+W34[0]); tm_lane t0 = D40[0] + D34[0]; W40[0] = r0; D40[0] = t0; }
  { double r0 = (W46[0]+W40[0]); tm_lane t0 = D46[0] + D40[0]; W46[0] = r0; D46[0] = t0; }
  { double r0 = (-W46[0]); tm_lane t0 = -D46[0]; W46[0] = r0; D46[0] = t0; }
  { double r0 = (W39[0]*W36[0]); tm_lane t0 = (W36[0])*D39[0] + (W39[0])*D36[0]; W39[0] = r0; D39[0] = t0; }
  { double r0 = (W39[0]*W44[0]); tm_lane t0 = (W44[0])*D39[0] + (W39[0])*D44[0]; W39[0] = r0; D39[0] = t0; }
  { double r0 = (W57[0]*W47[0]); tm_lane t0 = (W47[0])*D57[0] + (W57[0])*D47[0]; W57[0] = r0; D57[0] = t0; }
  { double r0 = (W60[0]*W32[0]); tm_lane t0 = (W32[0])*D60[0] + (W60[0])*D32[0]; W60[0] = r0; D60[0] = t0; }
  { double r0 = (W49[0]*W33[0]); tm_lane t0 = (W33[0])*D49[0] + (W49[0])*D33[0]; W49[0] = r0; D49[0] = t0; }
  { double r0 = (W51[0]*W26[0]); tm_lane t0 = (W26[0])*D51[0] + (W51[0])*D26[0]; W51[0] = r0; D51[0] = t0; }
  { double r0 = (W49[0]+W51[0]); tm_lane t0 = D49[0] + D51[0]; W49[0] = r0; D49[0] = t0; }
  { double r0 = (W60[0]+W49[0]); tm_lane t0 = D60[0] + D49[0]; W60[0] = r0; D60[0] = t0; }
  { double r0 = (W57[0]+W60[0]); tm_lane t0 = D57[0] + D60[0]; W57[0] = r0; D57[0] = t0; }
  { double r0 = (W39[0]+W57[0]); tm_lane t0 = D39[0] + D57[0]; W39[0] = r0; D39[0] = t0; }
  { double r0 = (-W39[0]); tm_lane t0 = -D39[0]; W39[0] = r0; D39[0] = t0; }
  W57[0] = 1.0;
  W60[0] = 33.0;
  W49[0] = 34.0;
  W51[0] = 239.0;
  W26[0] = 0.0;
  { double r0 = x[0][13]; tm_lane t0 = dx[0][13]; W33[0] = r0; D33[0] = t0; }
  W32[0] = (-0.012);
  { double r0 = (W33[0]-(-0.012)); tm_lane t0 = D33[0]; W32[0] = r0; D32[0] = t0; }
  W47[0] = 0.0001;
  { double r0 = (W32[0]/0.0001); tm_lane t0 = D32[0]/0.0001; W32[0] = r0; D32[0] = t0; }
  { double r0 = floor(W32[0]); W47[0] = r0; }
  { double r0 = fmax(0.0,W47[0]); W26[0] = r0; }
  { double r0 = fmin(239.0,W26[0]); W51[0] = r0; }
  { double r0 = (34.0*W51[0]); W49[0] = r0; }
  { double r0 = (33.0+W49[0]); W60[0] = r0; }
  { double r0 = (((casadi_int)W60[0]) >= 0 && ((casadi_int)W60[0]) < 8194 ? (x[3] + 36)[((casadi_int)W60[0])] : NAN); W49[0] = r0; }
  { double r0 = (W32[0]-W51[0]); tm_lane t0 = D32[0]; W32[0] = r0; D32[0] = t0; }
  W60[0] = 33.0;
  W26[0] = 34.0;
  W47[0] = 1.0;
  { double r0 = (1.0+W51[0]); W47[0] = r0; }
  { double r0 = (34.0*W47[0]); W26[0] = r0; }
  { double r0 = (33.0+W26[0]); W60[0] = r0; }
  { double r0 = (((casadi_int)W60[0]) >= 0 && ((casadi_int)W60[0]) < 8194 ? (x[3] + 36)[((casadi_int)W60[0])] : NAN); W26[0] = r0; }
  { double r0 = (W26[0]-W49[0]); W26[0] = r0; }
  { double r0 = (W32[0]*W26[0]); tm_lane t0 = (W26[0])*D32[0]; W26[0] = r0; D26[0] = t0; }
  { double r0 = (W49[0]+W26[0]); tm_lane t0 = D26[0]; W49[0] = r0; D49[0] = t0; }
  W26[0] = 34.0;
  { double r0 = (34.0*W51[0]); W26[0] = r0; }
  { double r0 = (((casadi_int)W26[0]) >= 0 && ((casadi_int)W26[0]) < 8194 ? (x[3] + 36)[((casadi_int)W26[0])] : NAN); W60[0] = r0; }
  W26[0] = 34.0;
  W47[0] = 1.0;
  { double r0 = (1.0+W51[0]); W47[0] = r0; }
  { double r0 = (34.0*W47[0]); W26[0] = r0; }
  { double r0 = (((casadi_int)W26[0]) >= 0 && ((casadi_int)W26[0]) < 8194 ? (x[3] + 36)[((casadi_int)W26[0])] : NAN); W47[0] = r0; }
  { double r0 = (W47[0]-W60[0]); W47[0] = r0; }
  { double r0 = (W32[0]*W47[0]); tm_lane t0 = (W47[0])*D32[0]; W47[0] = r0; D47[0] = t0; }
  { double r0 = (W60[0]+W47[0]); tm_lane t0 = D47[0]; W60[0] = r0; D60[0] = t0; }
  { double r0 = (W49[0]-W60[0]); tm_lane t0 = D49[0] - D60[0]; W60[0] = r0; D60[0] = t0; }
  { double r0 = x[0][14]; tm_lane t0 = dx[0][14]; W47[0] = r0; D47[0] = t0; }
  { double r0 = (W60[0]-W47[0]); tm_lane t0 = D60[0] - D47[0]; W60[0] = r0; D60[0] = t0; }
  { double r0 = x[0][15]; tm_lane t0 = dx[0][15]; W26[0] = r0; D26[0] = t0; }
  W44[0] = 32.0;
  W40[0] = 34.0;
  { double r0 = (34.0*W51[0]); W40[0] = r0; }
  { double r0 = (32.0+W40[0]); W44[0] = r0; }
  { double r0 = (((casadi_int)W44[0]) >= 0 && ((casadi_int)W44[0]) < 8194 ? (x[3] + 36)[((casadi_int)W44[0])] : NAN); W40[0] = r0; }
  W44[0] = 32.0;
  W34[0] = 34.0;
  W30[0] = 1.0;
  { double r0 = (1.0+W51[0]); W30[0] = r0; }
  { double r0 = (34.0*W30[0]); W34[0] = r0; }
  { double r0 = (32.0+W34[0]); W44[0] = r0; }
  { double r0 = (((casadi_int)W44[0]) >= 0 && ((casadi_int)W44[0]) < 8194 ? (x[3] + 36)[((casadi_int)W44[0])] : NAN); W34[0] = r0; }
  { double r0 = (W34[0]-W40[0]); W34[0] = r0; }
  { double r0 = (W32[0]*W34[0]); tm_lane t0 = (W34[0])*D32[0]; W34[0] = r0; D34[0] = t0; }
  { double r0 = (W40[0]+W34[0]); tm_lane t0 = D34[0]; W40[0] = r0; D40[0] = t0; }
  { double r0 = (W26[0]-W40[0]); tm_lane t0 = D26[0] - D40[0]; W40[0] = r0; D40[0] = t0; }
  W34[0] = 3.0;
  W44[0] = 34.0;
  { double r0 = (34.0*W51[0]); W44[0] = r0; }
  { double r0 = (3.0+W44[0]); W34[0] = r0; }
  { double r0 = (((casadi_int)W34[0]) >= 0 && ((casadi_int)W34[0]) < 8194 ? (x[3] + 36)[((casadi_int)W34[0])] : NAN); W44[0] = r0; }
  W34[0] = 3.0;
  W30[0] = 34.0;
  W37[0] = 1.0;
  { double r0 = (1.0+W51[0]); W37[0] = r0; }
  { double r0 = (34.0*W37[0]); W30[0] = r0; }
  { double r0 = (3.0+W30[0]); W34[0] = r0; }
  { double r0 = (((casadi_int)W34[0]) >= 0 && ((casadi_int)W34[0]) < 8194 ? (x[3] + 36)[((casadi_int)W34[0])] : NAN); W30[0] = r0; }
  { double r0 = (W30[0]-W44[0]); W30[0] = r0; }
  { double r0 = (W32[0]*W30[0]); tm_lane t0 = (W30[0])*D32[0]; W30[0] = r0; D30[0] = t0; }
  { double r0 = (W44[0]+W30[0]); tm_lane t0 = D30[0]; W44[0] = r0; D44[0] = t0; }
  { double r0 = (W44[0]-W33[0]); tm_lane t0 = D44[0] - D33[0]; W30[0] = r0; D30[0] = t0; }
  W34[0] = 1.0;
  W37[0] = 34.0;
  { double r0 = (34.0*W51[0]); W37[0] = r0; }
  { double r0 = (1.0+W37[0]); W34[0] = r0; }
  { double r0 = (((casadi_int)W34[0]) >= 0 && ((casadi_int)W34[0]) < 8194 ? (x[3] + 36)[((casadi_int)W34[0])] : NAN); W37[0] = r0; }
  W34[0] = 1.0;
  W62[0] = 34.0;
  W55[0] = 1.0;
  { double r0 = (1.0+W51[0]); W55[0] = r0; }
  { double r0 = (34.0*W55[0]); W62[0] = r0; }
  { double r0 = (1.0+W62[0]); W34[0] = r0; }
  { double r0 = (((casadi_int)W34[0]) >= 0 && ((casadi_int)W34[0]) < 8194 ? (x[3] + 36)[((casadi_int)W34[0])] : NAN); W62[0] = r0; }
  { double r0 = (W62[0]-W37[0]); W62[0] = r0; }
  { double r0 = (W32[0]*W62[0]); tm_lane t0 = (W62[0])*D32[0]; W62[0] = r0; D62[0] = t0; }
  { double r0 = (W37[0]+W62[0]); tm_lane t0 = D62[0]; W37[0] = r0; D37[0] = t0; }
  { double r0 = (W37[0]+W17[0]); tm_lane t0 = D37[0] + D17[0]; W62[0] = r0; D62[0] = t0; }
  W34[0] = 2.0;
  W55[0] = 34.0;
  { double r0 = (34.0*W51[0]); W55[0] = r0; }
  { double r0 = (2.0+W55[0]); W34[0] = r0; }
  { double r0 = (((casadi_int)W34[0]) >= 0 && ((casadi_int)W34[0]) < 8194 ? (x[3] + 36)[((casadi_int)W34[0])] : NAN); W55[0] = r0; }
  W34[0] = 2.0;
  W52[0] = 34.0;
  W15[0] = 1.0;
  { double r0 = (1.0+W51[0]); W15[0] = r0; }
  { double r0 = (34.0*W15[0]); W52[0] = r0; }
  { double r0 = (2.0+W52[0]); W34[0] = r0; }
  { double r0 = (((casadi_int)W34[0]) >= 0 && ((casadi_int)W34[0]) < 8194 ? (x[3] + 36)[((casadi_int)W34[0])] : NAN); W52[0] = r0; }
  { double r0 = (W52[0]-W55[0]); W52[0] = r0; }
  { double r0 = (W32[0]*W52[0]); tm_lane t0 = (W52[0])*D32[0]; W52[0] = r0; D52[0] = t0; }
  { double r0 = (W55[0]+W52[0]); tm_lane t0 = D52[0]; W55[0] = r0; D55[0] = t0; }
  { double r0 = tan(W55[0]); tm_lane t0 = D55[0]/(cos(W55[0])*cos(W55[0])); W52[0] = r0; D52[0] = t0; }
  { double r0 = (W62[0]*W52[0]); tm_lane t0 = (W52[0])*D62[0] + (W62[0])*D52[0]; W52[0] = r0; D52[0] = t0; }
  { double r0 = (W30[0]-W52[0]); tm_lane t0 = D30[0] - D52[0]; W30[0] = r0; D30[0] = t0; }
  { double r0 = (W40[0]*W30[0]); tm_lane t0 = (W30[0])*D40[0] + (W40[0])*D30[0]; W30[0] = r0; D30[0] = t0; }
  { double r0 = (W60[0]-W30[0]); tm_lane t0 = D60[0] - D30[0]; W60[0] = r0; D60[0] = t0; }
  W30[0] = 4.0;
  W52[0] = 34.0;
  { double r0 = (34.0*W51[0]); W52[0] = r0; }
  { double r0 = (4.0+W52[0]); W30[0] = r0; }
  { double r0 = (((casadi_int)W30[0]) >= 0 && ((casadi_int)W30[0]) < 8194 ? (x[3] + 36)[((casadi_int)W30[0])] : NAN); W52[0] = r0; }
  W30[0] = 4.0;
  W34[0] = 34.0;
  W15[0] = 1.0;
  { double r0 = (1.0+W51[0]); W15[0] = r0; }
  { double r0 = (34.0*W15[0]); W34[0] = r0; }
  { double r0 = (4.0+W34[0]); W30[0] = r0; }
  { double r0 = (((casadi_int)W30[0]) >= 0 && ((casadi_int)W30[0]) < 8194 ? (x[3] + 36)[((casadi_int)W30[0])] : NAN); W34[0] = r0; }
  { double r0 = (W34[0]-W52[0]); W34[0] = r0; }
  { double r0 = (W32[0]*W34[0]); tm_lane t0 = (W34[0])*D32[0]; W34[0] = r0; D34[0] = t0; }
  { double r0 = (W52[0]+W34[0]); tm_lane t0 = D34[0]; W52[0] = r0; D52[0] = t0; }
  { double r0 = x[1][12]; tm_lane t0 = dx[1][12]; W34[0] = r0; D34[0] = t0; }
  W30[0] = 1.0;
  { double r0 = (W62[0]/W17[0]); tm_lane t0 = (D62[0] - r0*D17[0])/W17[0]; W15[0] = r0; D15[0] = t0; }
  { double r0 = (1.0-W15[0]); tm_lane t0 = -D15[0]; W30[0] = r0; D30[0] = t0; }
  { double r0 = (W29[0]*W30[0]); tm_lane t0 = (W30[0])*D29[0] + (W29[0])*D30[0]; W30[0] = r0; D30[0] = t0; }
  { double r0 = (W34[0]+W30[0]); tm_lane t0 = D34[0] + D30[0]; W30[0] = r0; D30[0] = t0; }
  { double r0 = x[1][16]; tm_lane t0 = dx[1][16]; W15[0] = r0; D15[0] = t0; }
  { double r0 = (W17[0]+W37[0]); tm_lane t0 = D17[0] + D37[0]; W37[0] = r0; D37[0] = t0; }
  { double r0 = (W15[0]*W37[0]); tm_lane t0 = (W37[0])*D15[0] + (W15[0])*D37[0]; W63[0] = r0; D63[0] = t0; }
  { double r0 = (W30[0]-W63[0]); tm_lane t0 = D30[0] - D63[0]; W30[0] = r0; D30[0] = t0; }
  { double r0 = x[1][17]; tm_lane t0 = dx[1][17]; W63[0] = r0; D63[0] = t0; }
  { double r0 = (W44[0]-W33[0]); tm_lane t0 = D44[0] - D33[0]; W44[0] = r0; D44[0] = t0; }
  { double r0 = (W63[0]*W44[0]); tm_lane t0 = (W44[0])*D63[0] + (W63[0])*D44[0]; W56[0] = r0; D56[0] = t0; }
  { double r0 = (W30[0]-W56[0]); tm_lane t0 = D30[0] - D56[0]; W30[0] = r0; D30[0] = t0; }
  { double r0 = x[1][13]; tm_lane t0 = dx[1][13]; W56[0] = r0; D56[0] = t0; }
  { double r0 = x[1][15]; tm_lane t0 = dx[1][15]; W28[0] = r0; D28[0] = t0; }
  { double r0 = (W28[0]*W37[0]); tm_lane t0 = (W37[0])*D28[0] + (W28[0])*D37[0]; W38[0] = r0; D38[0] = t0; }
  { double r0 = (W56[0]+W38[0]); tm_lane t0 = D56[0] + D38[0]; W38[0] = r0; D38[0] = t0; }
  { double r0 = x[0][17]; tm_lane t0 = dx[0][17]; W42[0] = r0; D42[0] = t0; }
  { double r0 = (W29[0]*W42[0]); tm_lane t0 = (W42[0])*D29[0] + (W29[0])*D42[0]; W31[0] = r0; D31[0] = t0; }
  { double r0 = (W31[0]*W62[0]); tm_lane t0 = (W62[0])*D31[0] + (W31[0])*D62[0]; W31[0] = r0; D31[0] = t0; }
  { double r0 = (W31[0]/W17[0]); tm_lane t0 = (D31[0] - r0*D17[0])/W17[0]; W31[0] = r0; D31[0] = t0; }
  { double r0 = (W38[0]-W31[0]); tm_lane t0 = D38[0] - D31[0]; W38[0] = r0; D38[0] = t0; }
  { double r0 = x[1][14]; tm_lane t0 = dx[1][14]; W31[0] = r0; D31[0] = t0; }
  { double r0 = (W28[0]*W44[0]); tm_lane t0 = (W44[0])*D28[0] + (W28[0])*D44[0]; W62[0] = r0; D62[0] = t0; }
  { double r0 = (W31[0]+W62[0]); tm_lane t0 = D31[0] + D62[0]; W62[0] = r0; D62[0] = t0; }
  { double r0 = (W15[0]+W43[0]); tm_lane t0 = D15[0] + D43[0]; W43[0] = r0; D43[0] = t0; }
  W41[0] = 5.0;
  W22[0] = 34.0;
  { double r0 = (34.0*W51[0]); W22[0] = r0; }
  { double r0 = (5.0+W22[0]); W41[0] = r0; }
  { double r0 = (((casadi_int)W41[0]) >= 0 && ((casadi_int)W41[0]) < 8194 ? (x[3] + 36)[((casadi_int)W41[0])] : NAN); W22[0] = r0; }
  W41[0] = 5.0;
  W24[0] = 34.0;
  W14[0] = 1.0;
  { double r0 = (1.0+W51[0]); W14[0] = r0; }
  { double r0 = (34.0*W14[0]); W24[0] = r0; }
  { double r0 = (5.0+W24[0]); W41[0] = r0; }
  { double r0 = (((casadi_int)W41[0]) >= 0 && ((casadi_int)W41[0]) < 8194 ? (x[3] + 36)[((casadi_int)W41[0])] : NAN); W24[0] = r0; }
  { double r0 = (W24[0]-W22[0]); W24[0] = r0; }
  { double r0 = (W32[0]*W24[0]); tm_lane t0 = (W24[0])*D32[0]; W24[0] = r0; D24[0] = t0; }
  { double r0 = (W22[0]+W24[0]); tm_lane t0 = D24[0]; W22[0] = r0; D22[0] = t0; }
  W24[0] = 6.0;
  W41[0] = 34.0;
  { double r0 = (34.0*W51[0]); W41[0] = r0; }
  { double r0 = (6.0+W41[0]); W24[0] = r0; }
  { double r0 = (((casadi_int)W24[0]) >= 0 && ((casadi_int)W24[0]) < 8194 ? (x[3] + 36)[((casadi_int)W24[0])] : NAN); W41[0] = r0; }
  W24[0] = 6.0;
  W14[0] = 34.0;
  W25[0] = 1.0;
  { double r0 = (1.0+W51[0]); W25[0] = r0; }
  { double r0 = (34.0*W25[0]); W14[0] = r0; }
  { double r0 = (6.0+W14[0]); W24[0] = r0; }
  { double r0 = (((casadi_int)W24[0]) >= 0 && ((casadi_int)W24[0]) < 8194 ? (x[3] + 36)[((casadi_int)W24[0])] : NAN); W14[0] = r0; }
  { double r0 = (W14[0]-W41[0]); W14[0] = r0; }
  { double r0 = (W32[0]*W14[0]); tm_lane t0 = (W14[0])*D32[0]; W14[0] = r0; D14[0] = t0; }
  { double r0 = (W41[0]+W14[0]); tm_lane t0 = D14[0]; W41[0] = r0; D41[0] = t0; }
  W14[0] = 7.0;
  W24[0] = 34.0;
  { double r0 = (34.0*W51[0]); W24[0] = r0; }
  { double r0 = (7.0+W24[0]); W14[0] = r0; }
  { double r0 = (((casadi_int)W14[0]) >= 0 && ((casadi_int)W14[0]) < 8194 ? (x[3] + 36)[((casadi_int)W14[0])] : NAN); W24[0] = r0; }
  W14[0] = 7.0;
  W25[0] = 34.0;
  W58[0] = 1.0;
  { double r0 = (1.0+W51[0]); W58[0] = r0; }
  { double r0 = (34.0*W58[0]); W25[0] = r0; }
  { double r0 = (7.0+W25[0]); W14[0] = r0; }
  { double r0 = (((casadi_int)W14[0]) >= 0 && ((casadi_int)W14[0]) < 8194 ? (x[3] + 36)[((casadi_int)W14[0])] : NAN); W25[0] = r0; }
  { double r0 = (W25[0]-W24[0]); W25[0] = r0; }
  { double r0 = (W32[0]*W25[0]); tm_lane t0 = (W25[0])*D32[0]; W25[0] = r0; D25[0] = t0; }
  { double r0 = (W24[0]+W25[0]); tm_lane t0 = D25[0]; W24[0] = r0; D24[0] = t0; }
  W25[0] = 0.0;
  { const double* cx[] = {W57, W60, W55, W52, W30, W38, W62, W63, W43, W29, W22, W41, W24, W25, W48, W50}; const tm_lane* cdx[] = {0, D60, D55, D52, D30, D38, D62, D63, D43, D29, D22, D41, D24, 0, D48, D50}; double* cy[] = {W14, W58, W45}; tm_lane* cdy[] = {D14, D58, D45}; tm_dual1_wheel_rail_spatial_contact_motion(cx, cdx, cy, cdy); }
  W57[0] = 1.0;
  W60[0] = 8.0;
  W55[0] = 34.0;
  { double r0 = (34.0*W51[0]); W55[0] = r0; }
  { double r0 = (8.0+W55[0]); W60[0] = r0; }
  { double r0 = (((casadi_int)W60[0]) >= 0 && ((casadi_int)W60[0]) < 8194 ? (x[3] + 36)[((casadi_int)W60[0])] : NAN); W55[0] = r0; }
  W60[0] = 8.0;
  W52[0] = 34.0;
  W30[0] = 1.0;
  { double r0 = (1.0+W51[0]); W30[0] = r0; }
  { double r0 = (34.0*W30[0]); W52[0] = r0; }
  { double r0 = (8.0+W52[0]); W60[0] = r0; }
  { double r0 = (((casadi_int)W60[0]) >= 0 && ((casadi_int)W60[0]) < 8194 ? (x[3] + 36)[((casadi_int)W60[0])] : NAN); W52[0] = r0; }
  { double r0 = (W52[0]-W55[0]); W52[0] = r0; }
  { double r0 = (W32[0]*W52[0]); tm_lane t0 = (W52[0])*D32[0]; W52[0] = r0; D52[0] = t0; }
  { double r0 = (W55[0]+W52[0]); tm_lane t0 = D52[0]; W55[0] = r0; D55[0] = t0; }
  { double r0 = (W49[0]-W55[0]); tm_lane t0 = D49[0] - D55[0]; W49[0] = r0; D49[0] = t0; }
  { double r0 = (W49[0]-W47[0]); tm_lane t0 = D49[0] - D47[0]; W49[0] = r0; D49[0] = t0; }
  W55[0] = 11.0;
  W52[0] = 34.0;
  { double r0 = (34.0*W51[0]); W52[0] = r0; }
  { double r0 = (11.0+W52[0]); W55[0] = r0; }
  { double r0 = (((casadi_int)W55[0]) >= 0 && ((casadi_int)W55[0]) < 8194 ? (x[3] + 36)[((casadi_int)W55[0])] : NAN); W52[0] = r0; }
  W55[0] = 11.0;
  W60[0] = 34.0;
  W30[0] = 1.0;
  { double r0 = (1.0+W51[0]); W30[0] = r0; }
  { double r0 = (34.0*W30[0]); W60[0] = r0; }
  { double r0 = (11.0+W60[0]); W55[0] = r0; }
  { double r0 = (((casadi_int)W55[0]) >= 0 && ((casadi_int)W55[0]) < 8194 ? (x[3] + 36)[((casadi_int)W55[0])] : NAN); W60[0] = r0; }
  { double r0 = (W60[0]-W52[0]); W60[0] = r0; }
  { double r0 = (W32[0]*W60[0]); tm_lane t0 = (W60[0])*D32[0]; W60[0] = r0; D60[0] = t0; }
  { double r0 = (W52[0]+W60[0]); tm_lane t0 = D60[0]; W52[0] = r0; D52[0] = t0; }
  { double r0 = (W52[0]-W33[0]); tm_lane t0 = D52[0] - D33[0]; W60[0] = r0; D60[0] = t0; }
  W55[0] = 9.0;
  W30[0] = 34.0;
  { double r0 = (34.0*W51[0]); W30[0] = r0; }
  { double r0 = (9.0+W30[0]); W55[0] = r0; }
  { double r0 = (((casadi_int)W55[0]) >= 0 && ((casadi_int)W55[0]) < 8194 ? (x[3] + 36)[((casadi_int)W55[0])] : NAN); W30[0] = r0; }
  W55[0] = 9.0;
  W38[0] = 34.0;
  W62[0] = 1.0;
  { double r0 = (1.0+W51[0]); W62[0] = r0; }
  { double r0 = (34.0*W62[0]); W38[0] = r0; }
  { double r0 = (9.0+W38[0]); W55[0] = r0; }
  { double r0 = (((casadi_int)W55[0]) >= 0 && ((casadi_int)W55[0]) < 8194 ? (x[3] + 36)[((casadi_int)W55[0])] : NAN); W38[0] = r0; }
  { double r0 = (W38[0]-W30[0]); W38[0] = r0; }
  { double r0 = (W32[0]*W38[0]); tm_lane t0 = (W38[0])*D32[0]; W38[0] = r0; D38[0] = t0; }
  { double r0 = (W30[0]+W38[0]); tm_lane t0 = D38[0]; W30[0] = r0; D30[0] = t0; }
  { double r0 = (W30[0]+W17[0]); tm_lane t0 = D30[0] + D17[0]; W38[0] = r0; D38[0] = t0; }
  W55[0] = 10.0;
  W62[0] = 34.0;
  { double r0 = (34.0*W51[0]); W62[0] = r0; }
  { double r0 = (10.0+W62[0]); W55[0] = r0; }
  { double r0 = (((casadi_int)W55[0]) >= 0 && ((casadi_int)W55[0]) < 8194 ? (x[3] + 36)[((casadi_int)W55[0])] : NAN); W62[0] = r0; }
  W55[0] = 10.0;
  W22[0] = 34.0;
  W41[0] = 1.0;
  { double r0 = (1.0+W51[0]); W41[0] = r0; }
  { double r0 = (34.0*W41[0]); W22[0] = r0; }
  { double r0 = (10.0+W22[0]); W55[0] = r0; }
  { double r0 = (((casadi_int)W55[0]) >= 0 && ((casadi_int)W55[0]) < 8194 ? (x[3] + 36)[((casadi_int)W55[0])] : NAN); W22[0] = r0; }
  { double r0 = (W22[0]-W62[0]); W22[0] = r0; }
  { double r0 = (W32[0]*W22[0]); tm_lane t0 = (W22[0])*D32[0]; W22[0] = r0; D22[0] = t0; }
  { double r0 = (W62[0]+W22[0]); tm_lane t0 = D22[0]; W62[0] = r0; D62[0] = t0; }
  { double r0 = tan(W62[0]); tm_lane t0 = D62[0]/(cos(W62[0])*cos(W62[0])); W22[0] = r0; D22[0] = t0; }
  { double r0 = (W38[0]*W22[0]); tm_lane t0 = (W22[0])*D38[0] + (W38[0])*D22[0]; W22[0] = r0; D22[0] = t0; }
  { double r0 = (W60[0]-W22[0]); tm_lane t0 = D60[0] - D22[0]; W60[0] = r0; D60[0] = t0; }
  { double r0 = (W40[0]*W60[0]); tm_lane t0 = (W60[0])*D40[0] + (W40[0])*D60[0]; W40[0] = r0; D40[0] = t0; }
  { double r0 = (W49[0]-W40[0]); tm_lane t0 = D49[0] - D40[0]; W49[0] = r0; D49[0] = t0; }
  W40[0] = 12.0;
  W60[0] = 34.0;
  { double r0 = (34.0*W51[0]); W60[0] = r0; }
  { double r0 = (12.0+W60[0]); W40[0] = r0; }
  { double r0 = (((casadi_int)W40[0]) >= 0 && ((casadi_int)W40[0]) < 8194 ? (x[3] + 36)[((casadi_int)W40[0])] : NAN); W60[0] = r0; }
  W40[0] = 12.0;
  W22[0] = 34.0;
  W55[0] = 1.0;
  { double r0 = (1.0+W51[0]); W55[0] = r0; }
  { double r0 = (34.0*W55[0]); W22[0] = r0; }
  { double r0 = (12.0+W22[0]); W40[0] = r0; }
  { double r0 = (((casadi_int)W40[0]) >= 0 && ((casadi_int)W40[0]) < 8194 ? (x[3] + 36)[((casadi_int)W40[0])] : NAN); W22[0] = r0; }
  { double r0 = (W22[0]-W60[0]); W22[0] = r0; }
  { double r0 = (W32[0]*W22[0]); tm_lane t0 = (W22[0])*D32[0]; W22[0] = r0; D22[0] = t0; }
  { double r0 = (W60[0]+W22[0]); tm_lane t0 = D22[0]; W60[0] = r0; D60[0] = t0; }
  W22[0] = 1.0;
  { double r0 = (W38[0]/W17[0]); tm_lane t0 = (D38[0] - r0*D17[0])/W17[0]; W40[0] = r0; D40[0] = t0; }
  { double r0 = (1.0-W40[0]); tm_lane t0 = -D40[0]; W22[0] = r0; D22[0] = t0; }
  { double r0 = (W29[0]*W22[0]); tm_lane t0 = (W22[0])*D29[0] + (W29[0])*D22[0]; W22[0] = r0; D22[0] = t0; }
  { double r0 = (W34[0]+W22[0]); tm_lane t0 = D34[0] + D22[0]; W22[0] = r0; D22[0] = t0; }
  { double r0 = (W17[0]+W30[0]); tm_lane t0 = D17[0] + D30[0]; W30[0] = r0; D30[0] = t0; }
  { double r0 = (W15[0]*W30[0]); tm_lane t0 = (W30[0])*D15[0] + (W15[0])*D30[0]; W40[0] = r0; D40[0] = t0; }
  { double r0 = (W22[0]-W40[0]); tm_lane t0 = D22[0] - D40[0]; W22[0] = r0; D22[0] = t0; }
  { double r0 = (W52[0]-W33[0]); tm_lane t0 = D52[0] - D33[0]; W52[0] = r0; D52[0] = t0; }
  { double r0 = (W63[0]*W52[0]); tm_lane t0 = (W52[0])*D63[0] + (W63[0])*D52[0]; W40[0] = r0; D40[0] = t0; }
  { double r0 = (W22[0]-W40[0]); tm_lane t0 = D22[0] - D40[0]; W22[0] = r0; D22[0] = t0; }
  { double r0 = (W28[0]*W30[0]); tm_lane t0 = (W30[0])*D28[0] + (W28[0])*D30[0]; W40[0] = r0; D40[0] = t0; }
  { double r0 = (W56[0]+W40[0]); tm_lane t0 = D56[0] + D40[0]; W40[0] = r0; D40[0] = t0; }
  { double r0 = (W29[0]*W42[0]); tm_lane t0 = (W42[0])*D29[0] + (W29[0])*D42[0]; W55[0] = r0; D55[0] = t0; }
  { double r0 = (W55[0]*W38[0]); tm_lane t0 = (W38[0])*D55[0] + (W55[0])*D38[0]; W55[0] = r0; D55[0] = t0; }
  { double r0 = (W55[0]/W17[0]); tm_lane t0 = (D55[0] - r0*D17[0])/W17[0]; W55[0] = r0; D55[0] = t0; }
  { double r0 = (W40[0]-W55[0]); tm_lane t0 = D40[0] - D55[0]; W40[0] = r0; D40[0] = t0; }
  { double r0 = (W28[0]*W52[0]); tm_lane t0 = (W52[0])*D28[0] + (W28[0])*D52[0]; W55[0] = r0; D55[0] = t0; }
  { double r0 = (W31[0]+W55[0]); tm_lane t0 = D31[0] + D55[0]; W55[0] = r0; D55[0] = t0; }
  W38[0] = 13.0;
  W41[0] = 34.0;
  { double r0 = (34.0*W51[0]); W41[0] = r0; }
  { double r0 = (13.0+W41[0]); W38[0] = r0; }
  { double r0 = (((casadi_int)W38[0]) >= 0 && ((casadi_int)W38[0]) < 8194 ? (x[3] + 36)[((casadi_int)W38[0])] : NAN); W41[0] = r0; }
  W38[0] = 13.0;
  W24[0] = 34.0;
  W25[0] = 1.0;
  { double r0 = (1.0+W51[0]); W25[0] = r0; }
  { double r0 = (34.0*W25[0]); W24[0] = r0; }
  { double r0 = (13.0+W24[0]); W38[0] = r0; }
  { double r0 = (((casadi_int)W38[0]) >= 0 && ((casadi_int)W38[0]) < 8194 ? (x[3] + 36)[((casadi_int)W38[0])] : NAN); W24[0] = r0; }
  { double r0 = (W24[0]-W41[0]); W24[0] = r0; }
  { double r0 = (W32[0]*W24[0]); tm_lane t0 = (W24[0])*D32[0]; W24[0] = r0; D24[0] = t0; }
  { double r0 = (W41[0]+W24[0]); tm_lane t0 = D24[0]; W41[0] = r0; D41[0] = t0; }
  W24[0] = 14.0;
  W38[0] = 34.0;
  { double r0 = (34.0*W51[0]); W38[0] = r0; }
  { double r0 = (14.0+W38[0]); W24[0] = r0; }
  { double r0 = (((casadi_int)W24[0]) >= 0 && ((casadi_int)W24[0]) < 8194 ? (x[3] + 36)[((casadi_int)W24[0])] : NAN); W38[0] = r0; }
  W24[0] = 14.0;
  W25[0] = 34.0;
  W59[0] = 1.0;
  { double r0 = (1.0+W51[0]); W59[0] = r0; }
  { double r0 = (34.0*W59[0]); W25[0] = r0; }
  { double r0 = (14.0+W25[0]); W24[0] = r0; }
  { double r0 = (((casadi_int)W24[0]) >= 0 && ((casadi_int)W24[0]) < 8194 ? (x[3] + 36)[((casadi_int)W24[0])] : NAN); W25[0] = r0; }
  { double r0 = (W25[0]-W38[0]); W25[0] = r0; }
  { double r0 = (W32[0]*W25[0]); tm_lane t0 = (W25[0])*D32[0]; W25[0] = r0; D25[0] = t0; }
  { double r0 = (W38[0]+W25[0]); tm_lane t0 = D25[0]; W38[0] = r0; D38[0] = t0; }
  W25[0] = 15.0;
  W24[0] = 34.0;
  { double r0 = (34.0*W51[0]); W24[0] = r0; }
  { double r0 = (15.0+W24[0]); W25[0] = r0; }
  { double r0 = (((casadi_int)W25[0]) >= 0 && ((casadi_int)W25[0]) < 8194 ? (x[3] + 36)[((casadi_int)W25[0])] : NAN); W24[0] = r0; }
  W25[0] = 15.0;
  W59[0] = 34.0;
  W61[0] = 1.0;
  { double r0 = (1.0+W51[0]); W61[0] = r0; }
  { double r0 = (34.0*W61[0]); W59[0] = r0; }
  { double r0 = (15.0+W59[0]); W25[0] = r0; }
  { double r0 = (((casadi_int)W25[0]) >= 0 && ((casadi_int)W25[0]) < 8194 ? (x[3] + 36)[((casadi_int)W25[0])] : NAN); W59[0] = r0; }
  { double r0 = (W59[0]-W24[0]); W59[0] = r0; }
  { double r0 = (W32[0]*W59[0]); tm_lane t0 = (W59[0])*D32[0]; W59[0] = r0; D59[0] = t0; }
  { double r0 = (W24[0]+W59[0]); tm_lane t0 = D59[0]; W24[0] = r0; D24[0] = t0; }
  W59[0] = 0.0;
  { const double* cx[] = {W57, W49, W62, W60, W22, W40, W55, W63, W43, W29, W41, W38, W24, W59, W48, W50}; const tm_lane* cdx[] = {0, D49, D62, D60, D22, D40, D55, D63, D43, D29, D41, D38, D24, 0, D48, D50}; double* cy[] = {W25, W61, W64}; tm_lane* cdy[] = {D25, D61, D64}; tm_dual1_wheel_rail_spatial_contact_motion(cx, cdx, cy, cdy); }
  { double r0 = (W14[0]+W25[0]); tm_lane t0 = D14[0] + D25[0]; W57[0] = r0; D57[0] = t0; }
  W49[0] = (-1.0);
  W62[0] = 33.0;
  W60[0] = 34.0;
  { double r0 = (34.0*W51[0]); W60[0] = r0; }
  { double r0 = (33.0+W60[0]); W62[0] = r0; }
  { double r0 = (((casadi_int)W62[0]) >= 0 && ((casadi_int)W62[0]) < 8194 ? (x[3] + 36)[((casadi_int)W62[0])] : NAN); W60[0] = r0; }
  W62[0] = 33.0;
  W22[0] = 34.0;
  W40[0] = 1.0;
  { double r0 = (1.0+W51[0]); W40[0] = r0; }
  { double r0 = (34.0*W40[0]); W22[0] = r0; }
  { double r0 = (33.0+W22[0]); W62[0] = r0; }
  { double r0 = (((casadi_int)W62[0]) >= 0 && ((casadi_int)W62[0]) < 8194 ? (x[3] + 36)[((casadi_int)W62[0])] : NAN); W22[0] = r0; }
  { double r0 = (W22[0]-W60[0]); W22[0] = r0; }
  { double r0 = (W32[0]*W22[0]); tm_lane t0 = (W22[0])*D32[0]; W22[0] = r0; D22[0] = t0; }
  { double r0 = (W60[0]+W22[0]); tm_lane t0 = D22[0]; W60[0] = r0; D60[0] = t0; }
  W22[0] = 16.0;
  W62[0] = 34.0;
  { double r0 = (34.0*W51[0]); W62[0] = r0; }
  { double r0 = (16.0+W62[0]); W22[0] = r0; }
  { double r0 = (((casadi_int)W22[0]) >= 0 && ((casadi_int)W22[0]) < 8194 ? (x[3] + 36)[((casadi_int)W22[0])] : NAN); W62[0] = r0; }
  W22[0] = 16.0;
  W40[0] = 34.0;
  W55[0] = 1.0;
  { double r0 = (1.0+W51[0]); W55[0] = r0; }
  { double r0 = (34.0*W55[0]); W40[0] = r0; }
  { double r0 = (16.0+W40[0]); W22[0] = r0; }
  { double r0 = (((casadi_int)W22[0]) >= 0 && ((casadi_int)W22[0]) < 8194 ? (x[3] + 36)[((casadi_int)W22[0])] : NAN); W40[0] = r0; }
  { double r0 = (W40[0]-W62[0]); W40[0] = r0; }
  { double r0 = (W32[0]*W40[0]); tm_lane t0 = (W40[0])*D32[0]; W40[0] = r0; D40[0] = t0; }
  { double r0 = (W62[0]+W40[0]); tm_lane t0 = D40[0]; W62[0] = r0; D62[0] = t0; }
  { double r0 = (W60[0]-W62[0]); tm_lane t0 = D60[0] - D62[0]; W62[0] = r0; D62[0] = t0; }
  { double r0 = (W62[0]-W47[0]); tm_lane t0 = D62[0] - D47[0]; W62[0] = r0; D62[0] = t0; }
  W40[0] = 32.0;
  W22[0] = 34.0;
  { double r0 = (34.0*W51[0]); W22[0] = r0; }
  { double r0 = (32.0+W22[0]); W40[0] = r0; }
  { double r0 = (((casadi_int)W40[0]) >= 0 && ((casadi_int)W40[0]) < 8194 ? (x[3] + 36)[((casadi_int)W40[0])] : NAN); W22[0] = r0; }
  W40[0] = 32.0;
  W55[0] = 34.0;
  W41[0] = 1.0;
  { double r0 = (1.0+W51[0]); W41[0] = r0; }
  { double r0 = (34.0*W41[0]); W55[0] = r0; }
  { double r0 = (32.0+W55[0]); W40[0] = r0; }
  { double r0 = (((casadi_int)W40[0]) >= 0 && ((casadi_int)W40[0]) < 8194 ? (x[3] + 36)[((casadi_int)W40[0])] : NAN); W55[0] = r0; }
  { double r0 = (W55[0]-W22[0]); W55[0] = r0; }
  { double r0 = (W32[0]*W55[0]); tm_lane t0 = (W55[0])*D32[0]; W55[0] = r0; D55[0] = t0; }
  { double r0 = (W22[0]+W55[0]); tm_lane t0 = D55[0]; W22[0] = r0; D22[0] = t0; }
  { double r0 = (W26[0]-W22[0]); tm_lane t0 = D26[0] - D22[0]; W26[0] = r0; D26[0] = t0; }
  W22[0] = 19.0;
  W55[0] = 34.0;
  { double r0 = (34.0*W51[0]); W55[0] = r0; }
  { double r0 = (19.0+W55[0]); W22[0] = r0; }
  { double r0 = (((casadi_int)W22[0]) >= 0 && ((casadi_int)W22[0]) < 8194 ? (x[3] + 36)[((casadi_int)W22[0])] : NAN); W55[0] = r0; }
  W22[0] = 19.0;
  W40[0] = 34.0;
  W41[0] = 1.0;
  { double r0 = (1.0+W51[0]); W41[0] = r0; }
  { double r0 = (34.0*W41[0]); W40[0] = r0; }
  { double r0 = (19.0+W40[0]); W22[0] = r0; }
  { double r0 = (((casadi_int)W22[0]) >= 0 && ((casadi_int)W22[0]) < 8194 ? (x[3] + 36)[((casadi_int)W22[0])] : NAN); W40[0] = r0; }
  { double r0 = (W40[0]-W55[0]); W40[0] = r0; }
  { double r0 = (W32[0]*W40[0]); tm_lane t0 = (W40[0])*D32[0]; W40[0] = r0; D40[0] = t0; }
  { double r0 = (W55[0]+W40[0]); tm_lane t0 = D40[0]; W55[0] = r0; D55[0] = t0; }
  { double r0 = (W55[0]-W33[0]); tm_lane t0 = D55[0] - D33[0]; W40[0] = r0; D40[0] = t0; }
  W22[0] = 17.0;
  W41[0] = 34.0;
  { double r0 = (34.0*W51[0]); W41[0] = r0; }
  { double r0 = (17.0+W41[0]); W22[0] = r0; }
  { double r0 = (((casadi_int)W22[0]) >= 0 && ((casadi_int)W22[0]) < 8194 ? (x[3] + 36)[((casadi_int)W22[0])] : NAN); W41[0] = r0; }
  W22[0] = 17.0;
  W38[0] = 34.0;
  W24[0] = 1.0;
  { double r0 = (1.0+W51[0]); W24[0] = r0; }
  { double r0 = (34.0*W24[0]); W38[0] = r0; }
  { double r0 = (17.0+W38[0]); W22[0] = r0; }
  { double r0 = (((casadi_int)W22[0]) >= 0 && ((casadi_int)W22[0]) < 8194 ? (x[3] + 36)[((casadi_int)W22[0])] : NAN); W38[0] = r0; }
  { double r0 = (W38[0]-W41[0]); W38[0] = r0; }
  { double r0 = (W32[0]*W38[0]); tm_lane t0 = (W38[0])*D32[0]; W38[0] = r0; D38[0] = t0; }
  { double r0 = (W41[0]+W38[0]); tm_lane t0 = D38[0]; W41[0] = r0; D41[0] = t0; }
  { double r0 = (W17[0]+W41[0]); tm_lane t0 = D17[0] + D41[0]; W38[0] = r0; D38[0] = t0; }
  W22[0] = 18.0;
  W24[0] = 34.0;
  { double r0 = (34.0*W51[0]); W24[0] = r0; }
  { double r0 = (18.0+W24[0]); W22[0] = r0; }
  { double r0 = (((casadi_int)W22[0]) >= 0 && ((casadi_int)W22[0]) < 8194 ? (x[3] + 36)[((casadi_int)W22[0])] : NAN); W24[0] = r0; }
  W22[0] = 18.0;
  W59[0] = 34.0;
  W65[0] = 1.0;
  { double r0 = (1.0+W51[0]); W65[0] = r0; }
  { double r0 = (34.0*W65[0]); W59[0] = r0; }
  { double r0 = (18.0+W59[0]); W22[0] = r0; }
  { double r0 = (((casadi_int)W22[0]) >= 0 && ((casadi_int)W22[0]) < 8194 ? (x[3] + 36)[((casadi_int)W22[0])] : NAN); W59[0] = r0; }
  { double r0 = (W59[0]-W24[0]); W59[0] = r0; }
  { double r0 = (W32[0]*W59[0]); tm_lane t0 = (W59[0])*D32[0]; W59[0] = r0; D59[0] = t0; }
  { double r0 = (W24[0]+W59[0]); tm_lane t0 = D59[0]; W24[0] = r0; D24[0] = t0; }
  { double r0 = tan(W24[0]); tm_lane t0 = D24[0]/(cos(W24[0])*cos(W24[0])); W59[0] = r0; D59[0] = t0; }
  { double r0 = (W38[0]*W59[0]); tm_lane t0 = (W59[0])*D38[0] + (W38[0])*D59[0]; W59[0] = r0; D59[0] = t0; }
  { double r0 = (W40[0]+W59[0]); tm_lane t0 = D40[0] + D59[0]; W40[0] = r0; D40[0] = t0; }
  { double r0 = (W26[0]*W40[0]); tm_lane t0 = (W40[0])*D26[0] + (W26[0])*D40[0]; W40[0] = r0; D40[0] = t0; }
  { double r0 = (W62[0]-W40[0]); tm_lane t0 = D62[0] - D40[0]; W62[0] = r0; D62[0] = t0; }
  W40[0] = 20.0;
  W59[0] = 34.0;
  { double r0 = (34.0*W51[0]); W59[0] = r0; }
  { double r0 = (20.0+W59[0]); W40[0] = r0; }
  { double r0 = (((casadi_int)W40[0]) >= 0 && ((casadi_int)W40[0]) < 8194 ? (x[3] + 36)[((casadi_int)W40[0])] : NAN); W59[0] = r0; }
  W40[0] = 20.0;
  W22[0] = 34.0;
  W65[0] = 1.0;
  { double r0 = (1.0+W51[0]); W65[0] = r0; }
  { double r0 = (34.0*W65[0]); W22[0] = r0; }
  { double r0 = (20.0+W22[0]); W40[0] = r0; }
  { double r0 = (((casadi_int)W40[0]) >= 0 && ((casadi_int)W40[0]) < 8194 ? (x[3] + 36)[((casadi_int)W40[0])] : NAN); W22[0] = r0; }
  { double r0 = (W22[0]-W59[0]); W22[0] = r0; }
  { double r0 = (W32[0]*W22[0]); tm_lane t0 = (W22[0])*D32[0]; W22[0] = r0; D22[0] = t0; }
  { double r0 = (W59[0]+W22[0]); tm_lane t0 = D22[0]; W59[0] = r0; D59[0] = t0; }
  W22[0] = 1.0;
  { double r0 = (W41[0]+W17[0]); tm_lane t0 = D41[0] + D17[0]; W41[0] = r0; D41[0] = t0; }
  { double r0 = (W41[0]/W17[0]); tm_lane t0 = (D41[0] - r0*D17[0])/W17[0]; W40[0] = r0; D40[0] = t0; }
  { double r0 = (1.0-W40[0]); tm_lane t0 = -D40[0]; W22[0] = r0; D22[0] = t0; }
  { double r0 = (W29[0]*W22[0]); tm_lane t0 = (W22[0])*D29[0] + (W29[0])*D22[0]; W22[0] = r0; D22[0] = t0; }
  { double r0 = (W34[0]+W22[0]); tm_lane t0 = D34[0] + D22[0]; W22[0] = r0; D22[0] = t0; }
  { double r0 = (W15[0]*W38[0]); tm_lane t0 = (W38[0])*D15[0] + (W15[0])*D38[0]; W40[0] = r0; D40[0] = t0; }
  { double r0 = (W22[0]-W40[0]); tm_lane t0 = D22[0] - D40[0]; W22[0] = r0; D22[0] = t0; }
  { double r0 = (W55[0]-W33[0]); tm_lane t0 = D55[0] - D33[0]; W55[0] = r0; D55[0] = t0; }
  { double r0 = (W63[0]*W55[0]); tm_lane t0 = (W55[0])*D63[0] + (W63[0])*D55[0]; W40[0] = r0; D40[0] = t0; }
  { double r0 = (W22[0]-W40[0]); tm_lane t0 = D22[0] - D40[0]; W22[0] = r0; D22[0] = t0; }
  { double r0 = (W28[0]*W38[0]); tm_lane t0 = (W38[0])*D28[0] + (W28[0])*D38[0]; W40[0] = r0; D40[0] = t0; }
  { double r0 = (W56[0]+W40[0]); tm_lane t0 = D56[0] + D40[0]; W40[0] = r0; D40[0] = t0; }
  { double r0 = (W29[0]*W42[0]); tm_lane t0 = (W42[0])*D29[0] + (W29[0])*D42[0]; W65[0] = r0; D65[0] = t0; }
  { double r0 = (W65[0]*W41[0]); tm_lane t0 = (W41[0])*D65[0] + (W65[0])*D41[0]; W65[0] = r0; D65[0] = t0; }
  { double r0 = (W65[0]/W17[0]); tm_lane t0 = (D65[0] - r0*D17[0])/W17[0]; W65[0] = r0; D65[0] = t0; }
  { double r0 = (W40[0]-W65[0]); tm_lane t0 = D40[0] - D65[0]; W40[0] = r0; D40[0] = t0; }
  { double r0 = (W28[0]*W55[0]); tm_lane t0 = (W55[0])*D28[0] + (W28[0])*D55[0]; W65[0] = r0; D65[0] = t0; }
  { double r0 = (W31[0]+W65[0]); tm_lane t0 = D31[0] + D65[0]; W65[0] = r0; D65[0] = t0; }
  W41[0] = 21.0;
  W66[0] = 34.0;
  { double r0 = (34.0*W51[0]); W66[0] = r0; }
  { double r0 = (21.0+W66[0]); W41[0] = r0; }
  { double r0 = (((casadi_int)W41[0]) >= 0 && ((casadi_int)W41[0]) < 8194 ? (x[3] + 36)[((casadi_int)W41[0])] : NAN); W66[0] = r0; }
  W41[0] = 21.0;
  W67[0] = 34.0;
  W68[0] = 1.0;
  { double r0 = (1.0+W51[0]); W68[0] = r0; }
  { double r0 = (34.0*W68[0]); W67[0] = r0; }
  { double r0 = (21.0+W67[0]); W41[0] = r0; }
  { double r0 = (((casadi_int)W41[0]) >= 0 && ((casadi_int)W41[0]) < 8194 ? (x[3] + 36)[((casadi_int)W41[0])] : NAN); W67[0] = r0; }
  { double r0 = (W67[0]-W66[0]); W67[0] = r0; }
  { double r0 = (W32[0]*W67[0]); tm_lane t0 = (W67[0])*D32[0]; W67[0] = r0; D67[0] = t0; }
  { double r0 = (W66[0]+W67[0]); tm_lane t0 = D67[0]; W66[0] = r0; D66[0] = t0; }
  W67[0] = 22.0;
  W41[0] = 34.0;
  { double r0 = (34.0*W51[0]); W41[0] = r0; }
  { double r0 = (22.0+W41[0]); W67[0] = r0; }
  { double r0 = (((casadi_int)W67[0]) >= 0 && ((casadi_int)W67[0]) < 8194 ? (x[3] + 36)[((casadi_int)W67[0])] : NAN); W41[0] = r0; }
  W67[0] = 22.0;
  W68[0] = 34.0;
  W69[0] = 1.0;
  { double r0 = (1.0+W51[0]); W69[0] = r0; }
  { double r0 = (34.0*W69[0]); W68[0] = r0; }
  { double r0 = (22.0+W68[0]); W67[0] = r0; }
  { double r0 = (((casadi_int)W67[0]) >= 0 && ((casadi_int)W67[0]) < 8194 ? (x[3] + 36)[((casadi_int)W67[0])] : NAN); W68[0] = r0; }
  { double r0 = (W68[0]-W41[0]); W68[0] = r0; }
  { double r0 = (W32[0]*W68[0]); tm_lane t0 = (W68[0])*D32[0]; W68[0] = r0; D68[0] = t0; }
  { double r0 = (W41[0]+W68[0]); tm_lane t0 = D68[0]; W41[0] = r0; D41[0] = t0; }
  W68[0] = 23.0;
  W67[0] = 34.0;
  { double r0 = (34.0*W51[0]); W67[0] = r0; }
  { double r0 = (23.0+W67[0]); W68[0] = r0; }
  { double r0 = (((casadi_int)W68[0]) >= 0 && ((casadi_int)W68[0]) < 8194 ? (x[3] + 36)[((casadi_int)W68[0])] : NAN); W67[0] = r0; }
  W68[0] = 23.0;
  W69[0] = 34.0;
  W70[0] = 1.0;
  { double r0 = (1.0+W51[0]); W70[0] = r0; }
  { double r0 = (34.0*W70[0]); W69[0] = r0; }
  { double r0 = (23.0+W69[0]); W68[0] = r0; }
  { double r0 = (((casadi_int)W68[0]) >= 0 && ((casadi_int)W68[0]) < 8194 ? (x[3] + 36)[((casadi_int)W68[0])] : NAN); W69[0] = r0; }
  { double r0 = (W69[0]-W67[0]); W69[0] = r0; }
  { double r0 = (W32[0]*W69[0]); tm_lane t0 = (W69[0])*D32[0]; W69[0] = r0; D69[0] = t0; }
  { double r0 = (W67[0]+W69[0]); tm_lane t0 = D69[0]; W67[0] = r0; D67[0] = t0; }
  W69[0] = 0.0;
  { const double* cx[] = {W49, W62, W24, W59, W22, W40, W65, W63, W43, W29, W66, W41, W67, W69, W48, W50}; const tm_lane* cdx[] = {0, D62, D24, D59, D22, D40, D65, D63, D43, D29, D66, D41, D67, 0, D48, D50}; double* cy[] = {W68, W70, W71}; tm_lane* cdy[] = {D68, D70, D71}; tm_dual1_wheel_rail_spatial_contact_motion(cx, cdx, cy, cdy); }
  { double r0 = (W57[0]+W68[0]); tm_lane t0 = D57[0] + D68[0]; W57[0] = r0; D57[0] = t0; }
  W49[0] = (-1.0);
  W62[0] = 24.0;
  W24[0] = 34.0;
  { double r0 = (34.0*W51[0]); W24[0] = r0; }
  { double r0 = (24.0+W24[0]); W62[0] = r0; }
  { double r0 = (((casadi_int)W62[0]) >= 0 && ((casadi_int)W62[0]) < 8194 ? (x[3] + 36)[((casadi_int)W62[0])] : NAN); W24[0] = r0; }
  W62[0] = 24.0;
  W59[0] = 34.0;
  W22[0] = 1.0;
  { double r0 = (1.0+W51[0]); W22[0] = r0; }
  { double r0 = (34.0*W22[0]); W59[0] = r0; }
  { double r0 = (24.0+W59[0]); W62[0] = r0; }
  { double r0 = (((casadi_int)W62[0]) >= 0 && ((casadi_int)W62[0]) < 8194 ? (x[3] + 36)[((casadi_int)W62[0])] : NAN); W59[0] = r0; }
  { double r0 = (W59[0]-W24[0]); W59[0] = r0; }
  { double r0 = (W32[0]*W59[0]); tm_lane t0 = (W59[0])*D32[0]; W59[0] = r0; D59[0] = t0; }
  { double r0 = (W24[0]+W59[0]); tm_lane t0 = D59[0]; W24[0] = r0; D24[0] = t0; }
  { double r0 = (W60[0]-W24[0]); tm_lane t0 = D60[0] - D24[0]; W60[0] = r0; D60[0] = t0; }
  { double r0 = (W60[0]-W47[0]); tm_lane t0 = D60[0] - D47[0]; W60[0] = r0; D60[0] = t0; }
  W47[0] = 27.0;
  W24[0] = 34.0;
  { double r0 = (34.0*W51[0]); W24[0] = r0; }
  { double r0 = (27.0+W24[0]); W47[0] = r0; }
  { double r0 = (((casadi_int)W47[0]) >= 0 && ((casadi_int)W47[0]) < 8194 ? (x[3] + 36)[((casadi_int)W47[0])] : NAN); W24[0] = r0; }
  W47[0] = 27.0;
  W59[0] = 34.0;
  W62[0] = 1.0;
  { double r0 = (1.0+W51[0]); W62[0] = r0; }
  { double r0 = (34.0*W62[0]); W59[0] = r0; }
  { double r0 = (27.0+W59[0]); W47[0] = r0; }
  { double r0 = (((casadi_int)W47[0]) >= 0 && ((casadi_int)W47[0]) < 8194 ? (x[3] + 36)[((casadi_int)W47[0])] : NAN); W59[0] = r0; }
  { double r0 = (W59[0]-W24[0]); W59[0] = r0; }
  { double r0 = (W32[0]*W59[0]); tm_lane t0 = (W59[0])*D32[0]; W59[0] = r0; D59[0] = t0; }
  { double r0 = (W24[0]+W59[0]); tm_lane t0 = D59[0]; W24[0] = r0; D24[0] = t0; }
  { double r0 = (W24[0]-W33[0]); tm_lane t0 = D24[0] - D33[0]; W59[0] = r0; D59[0] = t0; }
  W47[0] = 25.0;
  W62[0] = 34.0;
  { double r0 = (34.0*W51[0]); W62[0] = r0; }
  { double r0 = (25.0+W62[0]); W47[0] = r0; }
  { double r0 = (((casadi_int)W47[0]) >= 0 && ((casadi_int)W47[0]) < 8194 ? (x[3] + 36)[((casadi_int)W47[0])] : NAN); W62[0] = r0; }
  W47[0] = 25.0;
  W22[0] = 34.0;
  W40[0] = 1.0;
  { double r0 = (1.0+W51[0]); W40[0] = r0; }
  { double r0 = (34.0*W40[0]); W22[0] = r0; }
  { double r0 = (25.0+W22[0]); W47[0] = r0; }
  { double r0 = (((casadi_int)W47[0]) >= 0 && ((casadi_int)W47[0]) < 8194 ? (x[3] + 36)[((casadi_int)W47[0])] : NAN); W22[0] = r0; }
  { double r0 = (W22[0]-W62[0]); W22[0] = r0; }
  { double r0 = (W32[0]*W22[0]); tm_lane t0 = (W22[0])*D32[0]; W22[0] = r0; D22[0] = t0; }
  { double r0 = (W62[0]+W22[0]); tm_lane t0 = D22[0]; W62[0] = r0; D62[0] = t0; }
  { double r0 = (W17[0]+W62[0]); tm_lane t0 = D17[0] + D62[0]; W22[0] = r0; D22[0] = t0; }
  W47[0] = 26.0;
  W40[0] = 34.0;
  { double r0 = (34.0*W51[0]); W40[0] = r0; }
  { double r0 = (26.0+W40[0]); W47[0] = r0; }
  { double r0 = (((casadi_int)W47[0]) >= 0 && ((casadi_int)W47[0]) < 8194 ? (x[3] + 36)[((casadi_int)W47[0])] : NAN); W40[0] = r0; }
  W47[0] = 26.0;
  W65[0] = 34.0;
  W66[0] = 1.0;
  { double r0 = (1.0+W51[0]); W66[0] = r0; }
  { double r0 = (34.0*W66[0]); W65[0] = r0; }
  { double r0 = (26.0+W65[0]); W47[0] = r0; }
  { double r0 = (((casadi_int)W47[0]) >= 0 && ((casadi_int)W47[0]) < 8194 ? (x[3] + 36)[((casadi_int)W47[0])] : NAN); W65[0] = r0; }
  { double r0 = (W65[0]-W40[0]); W65[0] = r0; }
  { double r0 = (W32[0]*W65[0]); tm_lane t0 = (W65[0])*D32[0]; W65[0] = r0; D65[0] = t0; }
  { double r0 = (W40[0]+W65[0]); tm_lane t0 = D65[0]; W40[0] = r0; D40[0] = t0; }
  { double r0 = tan(W40[0]); tm_lane t0 = D40[0]/(cos(W40[0])*cos(W40[0])); W65[0] = r0; D65[0] = t0; }
  { double r0 = (W22[0]*W65[0]); tm_lane t0 = (W65[0])*D22[0] + (W22[0])*D65[0]; W65[0] = r0; D65[0] = t0; }
  { double r0 = (W59[0]+W65[0]); tm_lane t0 = D59[0] + D65[0]; W59[0] = r0; D59[0] = t0; }
  { double r0 = (W26[0]*W59[0]); tm_lane t0 = (W59[0])*D26[0] + (W26[0])*D59[0]; W26[0] = r0; D26[0] = t0; }
  { double r0 = (W60[0]-W26[0]); tm_lane t0 = D60[0] - D26[0]; W60[0] = r0; D60[0] = t0; }
  W26[0] = 28.0;
  W59[0] = 34.0;
  { double r0 = (34.0*W51[0]); W59[0] = r0; }
  { double r0 = (28.0+W59[0]); W26[0] = r0; }
  { double r0 = (((casadi_int)W26[0]) >= 0 && ((casadi_int)W26[0]) < 8194 ? (x[3] + 36)[((casadi_int)W26[0])] : NAN); W59[0] = r0; }
  W26[0] = 28.0;
  W65[0] = 34.0;
  W47[0] = 1.0;
  { double r0 = (1.0+W51[0]); W47[0] = r0; }
  { double r0 = (34.0*W47[0]); W65[0] = r0; }
  { double r0 = (28.0+W65[0]); W26[0] = r0; }
  { double r0 = (((casadi_int)W26[0]) >= 0 && ((casadi_int)W26[0]) < 8194 ? (x[3] + 36)[((casadi_int)W26[0])] : NAN); W65[0] = r0; }
  { double r0 = (W65[0]-W59[0]); W65[0] = r0; }
  { double r0 = (W32[0]*W65[0]); tm_lane t0 = (W65[0])*D32[0]; W65[0] = r0; D65[0] = t0; }
  { double r0 = (W59[0]+W65[0]); tm_lane t0 = D65[0]; W59[0] = r0; D59[0] = t0; }
  W65[0] = 1.0;
  { double r0 = (W62[0]+W17[0]); tm_lane t0 = D62[0] + D17[0]; W62[0] = r0; D62[0] = t0; }
  { double r0 = (W62[0]/W17[0]); tm_lane t0 = (D62[0] - r0*D17[0])/W17[0]; W26[0] = r0; D26[0] = t0; }
  { double r0 = (1.0-W26[0]); tm_lane t0 = -D26[0]; W65[0] = r0; D65[0] = t0; }
  { double r0 = (W29[0]*W65[0]); tm_lane t0 = (W65[0])*D29[0] + (W29[0])*D65[0]; W65[0] = r0; D65[0] = t0; }
  { double r0 = (W34[0]+W65[0]); tm_lane t0 = D34[0] + D65[0]; W34[0] = r0; D34[0] = t0; }
  { double r0 = (W15[0]*W22[0]); tm_lane t0 = (W22[0])*D15[0] + (W15[0])*D22[0]; W15[0] = r0; D15[0] = t0; }
  { double r0 = (W34[0]-W15[0]); tm_lane t0 = D34[0] - D15[0]; W34[0] = r0; D34[0] = t0; }
  { double r0 = (W24[0]-W33[0]); tm_lane t0 = D24[0] - D33[0]; W24[0] = r0; D24[0] = t0; }
  { double r0 = (W63[0]*W24[0]); tm_lane t0 = (W24[0])*D63[0] + (W63[0])*D24[0]; W33[0] = r0; D33[0] = t0; }
  { double r0 = (W34[0]-W33[0]); tm_lane t0 = D34[0] - D33[0]; W34[0] = r0; D34[0] = t0; }
  { double r0 = (W28[0]*W22[0]); tm_lane t0 = (W22[0])*D28[0] + (W28[0])*D22[0]; W33[0] = r0; D33[0] = t0; }
  { double r0 = (W56[0]+W33[0]); tm_lane t0 = D56[0] + D33[0]; W56[0] = r0; D56[0] = t0; }
  { double r0 = (W29[0]*W42[0]); tm_lane t0 = (W42[0])*D29[0] + (W29[0])*D42[0]; W42[0] = r0; D42[0] = t0; }
  { double r0 = (W42[0]*W62[0]); tm_lane t0 = (W62[0])*D42[0] + (W42[0])*D62[0]; W42[0] = r0; D42[0] = t0; }
  { double r0 = (W42[0]/W17[0]); tm_lane t0 = (D42[0] - r0*D17[0])/W17[0]; W42[0] = r0; D42[0] = t0; }
  { double r0 = (W56[0]-W42[0]); tm_lane t0 = D56[0] - D42[0]; W56[0] = r0; D56[0] = t0; }
  { double r0 = (W28[0]*W24[0]); tm_lane t0 = (W24[0])*D28[0] + (W28[0])*D24[0]; W42[0] = r0; D42[0] = t0; }
  { double r0 = (W31[0]+W42[0]); tm_lane t0 = D31[0] + D42[0]; W31[0] = r0; D31[0] = t0; }
  W42[0] = 29.0;
  W62[0] = 34.0;
  { double r0 = (34.0*W51[0]); W62[0] = r0; }
  { double r0 = (29.0+W62[0]); W42[0] = r0; }
  { double r0 = (((casadi_int)W42[0]) >= 0 && ((casadi_int)W42[0]) < 8194 ? (x[3] + 36)[((casadi_int)W42[0])] : NAN); W62[0] = r0; }
  W42[0] = 29.0;
  W33[0] = 34.0;
  W15[0] = 1.0;
  { double r0 = (1.0+W51[0]); W15[0] = r0; }
  { double r0 = (34.0*W15[0]); W33[0] = r0; }
  { double r0 = (29.0+W33[0]); W42[0] = r0; }
  { double r0 = (((casadi_int)W42[0]) >= 0 && ((casadi_int)W42[0]) < 8194 ? (x[3] + 36)[((casadi_int)W42[0])] : NAN); W33[0] = r0; }
  { double r0 = (W33[0]-W62[0]); W33[0] = r0; }
  { double r0 = (W32[0]*W33[0]); tm_lane t0 = (W33[0])*D32[0]; W33[0] = r0; D33[0] = t0; }
  { double r0 = (W62[0]+W33[0]); tm_lane t0 = D33[0]; W62[0] = r0; D62[0] = t0; }
  W33[0] = 30.0;
  W42[0] = 34.0;
  { double r0 = (34.0*W51[0]); W42[0] = r0; }
  { double r0 = (30.0+W42[0]); W33[0] = r0; }
  { double r0 = (((casadi_int)W33[0]) >= 0 && ((casadi_int)W33[0]) < 8194 ? (x[3] + 36)[((casadi_int)W33[0])] : NAN); W42[0] = r0; }
  W33[0] = 30.0;
  W15[0] = 34.0;
  W65[0] = 1.0;
  { double r0 = (1.0+W51[0]); W65[0] = r0; }
  { double r0 = (34.0*W65[0]); W15[0] = r0; }
  { double r0 = (30.0+W15[0]); W33[0] = r0; }
  { double r0 = (((casadi_int)W33[0]) >= 0 && ((casadi_int)W33[0]) < 8194 ? (x[3] + 36)[((casadi_int)W33[0])] : NAN); W15[0] = r0; }
  { double r0 = (W15[0]-W42[0]); W15[0] = r0; }
  { double r0 = (W32[0]*W15[0]); tm_lane t0 = (W15[0])*D32[0]; W15[0] = r0; D15[0] = t0; }
  { double r0 = (W42[0]+W15[0]); tm_lane t0 = D15[0]; W42[0] = r0; D42[0] = t0; }
  W15[0] = 31.0;
  W33[0] = 34.0;
  { double r0 = (34.0*W51[0]); W33[0] = r0; }
  { double r0 = (31.0+W33[0]); W15[0] = r0; }
  { double r0 = (((casadi_int)W15[0]) >= 0 && ((casadi_int)W15[0]) < 8194 ? (x[3] + 36)[((casadi_int)W15[0])] : NAN); W33[0] = r0; }
  W15[0] = 31.0;
  W65[0] = 34.0;
  W26[0] = 1.0;
  { double r0 = (1.0+W51[0]); W26[0] = r0; }
  { double r0 = (34.0*W26[0]); W65[0] = r0; }
  { double r0 = (31.0+W65[0]); W15[0] = r0; }
  { double r0 = (((casadi_int)W15[0]) >= 0 && ((casadi_int)W15[0]) < 8194 ? (x[3] + 36)[((casadi_int)W15[0])] : NAN); W65[0] = r0; }
  { double r0 = (W65[0]-W33[0]); W65[0] = r0; }
  { double r0 = (W32[0]*W65[0]); tm_lane t0 = (W65[0])*D32[0]; W32[0] = r0; D32[0] = t0; }
  { double r0 = (W33[0]+W32[0]); tm_lane t0 = D32[0]; W33[0] = r0; D33[0] = t0; }
  W32[0] = 0.0;
  { const double* cx[] = {W49, W60, W40, W59, W34, W56, W31, W63, W43, W29, W62, W42, W33, W32, W48, W50}; const tm_lane* cdx[] = {0, D60, D40, D59, D34, D56, D31, D63, D43, D29, D62, D42, D33, 0, D48, D50}; double* cy[] = {W65, W15, W26}; tm_lane* cdy[] = {D65, D15, D26}; tm_dual1_wheel_rail_spatial_contact_motion(cx, cdx, cy, cdy); }
  { double r0 = (W57[0]+W65[0]); tm_lane t0 = D57[0] + D65[0]; W57[0] = r0; D57[0] = t0; }
  { double r0 = (W58[0]+W61[0]); tm_lane t0 = D58[0] + D61[0]; W49[0] = r0; D49[0] = t0; }
  { double r0 = (W49[0]+W70[0]); tm_lane t0 = D49[0] + D70[0]; W49[0] = r0; D49[0] = t0; }
  { double r0 = (W49[0]+W15[0]); tm_lane t0 = D49[0] + D15[0]; W49[0] = r0; D49[0] = t0; }
  { double r0 = (W45[0]+W64[0]); tm_lane t0 = D45[0] + D64[0]; W60[0] = r0; D60[0] = t0; }
  { double r0 = (W60[0]+W71[0]); tm_lane t0 = D60[0] + D71[0]; W60[0] = r0; D60[0] = t0; }
  { double r0 = (W60[0]+W26[0]); tm_lane t0 = D60[0] + D26[0]; W60[0] = r0; D60[0] = t0; }
  { double r0 = (W60[0]-W54[0]); tm_lane t0 = D60[0] - D54[0]; W60[0] = r0; D60[0] = t0; }
  { double r0 = (W45[0]*W44[0]); tm_lane t0 = (W44[0])*D45[0] + (W45[0])*D44[0]; W45[0] = r0; D45[0] = t0; }
  { double r0 = (W64[0]*W52[0]); tm_lane t0 = (W52[0])*D64[0] + (W64[0])*D52[0]; W64[0] = r0; D64[0] = t0; }
  { double r0 = (W45[0]+W64[0]); tm_lane t0 = D45[0] + D64[0]; W45[0] = r0; D45[0] = t0; }
  { double r0 = (W71[0]*W55[0]); tm_lane t0 = (W55[0])*D71[0] + (W71[0])*D55[0]; W71[0] = r0; D71[0] = t0; }
  { double r0 = (W45[0]+W71[0]); tm_lane t0 = D45[0] + D71[0]; W45[0] = r0; D45[0] = t0; }
  { double r0 = (W26[0]*W24[0]); tm_lane t0 = (W24[0])*D26[0] + (W26[0])*D24[0]; W26[0] = r0; D26[0] = t0; }
  { double r0 = (W45[0]+W26[0]); tm_lane t0 = D45[0] + D26[0]; W45[0] = r0; D45[0] = t0; }
  { double r0 = (W58[0]*W37[0]); tm_lane t0 = (W37[0])*D58[0] + (W58[0])*D37[0]; W58[0] = r0; D58[0] = t0; }
  { double r0 = (W45[0]+W58[0]); tm_lane t0 = D45[0] + D58[0]; W45[0] = r0; D45[0] = t0; }
  { double r0 = (W61[0]*W30[0]); tm_lane t0 = (W30[0])*D61[0] + (W61[0])*D30[0]; W61[0] = r0; D61[0] = t0; }
  { double r0 = (W45[0]+W61[0]); tm_lane t0 = D45[0] + D61[0]; W45[0] = r0; D45[0] = t0; }
  { double r0 = (W70[0]*W38[0]); tm_lane t0 = (W38[0])*D70[0] + (W70[0])*D38[0]; W70[0] = r0; D70[0] = t0; }
  { double r0 = (W45[0]+W70[0]); tm_lane t0 = D45[0] + D70[0]; W45[0] = r0; D45[0] = t0; }
  { double r0 = (W15[0]*W22[0]); tm_lane t0 = (W22[0])*D15[0] + (W15[0])*D22[0]; W15[0] = r0; D15[0] = t0; }
  { double r0 = (W45[0]+W15[0]); tm_lane t0 = D45[0] + D15[0]; W45[0] = r0; D45[0] = t0; }
  { double r0 = (W63[0]*W36[0]); tm_lane t0 = (W36[0])*D63[0] + (W63[0])*D36[0]; W63[0] = r0; D63[0] = t0; }
  { double r0 = (W63[0]*W43[0]); tm_lane t0 = (W43[0])*D63[0] + (W63[0])*D43[0]; W63[0] = r0; D63[0] = t0; }
  { double r0 = (W45[0]+W63[0]); tm_lane t0 = D45[0] + D63[0]; W45[0] = r0; D45[0] = t0; }
  { double r0 = (W65[0]*W22[0]); tm_lane t0 = (W22[0])*D65[0] + (W65[0])*D22[0]; W22[0] = r0; D22[0] = t0; }
  { double r0 = (W68[0]*W38[0]); tm_lane t0 = (W38[0])*D68[0] + (W68[0])*D38[0]; W38[0] = r0; D38[0] = t0; }
  { double r0 = (W25[0]*W30[0]); tm_lane t0 = (W30[0])*D25[0] + (W25[0])*D30[0]; W30[0] = r0; D30[0] = t0; }
  { double r0 = (W14[0]*W37[0]); tm_lane t0 = (W37[0])*D14[0] + (W14[0])*D37[0]; W37[0] = r0; D37[0] = t0; }
  { double r0 = (W30[0]+W37[0]); tm_lane t0 = D30[0] + D37[0]; W30[0] = r0; D30[0] = t0; }
  { double r0 = (W38[0]+W30[0]); tm_lane t0 = D38[0] + D30[0]; W38[0] = r0; D38[0] = t0; }
  { double r0 = (W22[0]+W38[0]); tm_lane t0 = D22[0] + D38[0]; W22[0] = r0; D22[0] = t0; }
  { double r0 = (-W22[0]); tm_lane t0 = -D22[0]; W22[0] = r0; D22[0] = t0; }
  { double r0 = (W28[0]*W36[0]); tm_lane t0 = (W36[0])*D28[0] + (W28[0])*D36[0]; W28[0] = r0; D28[0] = t0; }
  { double r0 = (W28[0]*W43[0]); tm_lane t0 = (W43[0])*D28[0] + (W28[0])*D43[0]; W28[0] = r0; D28[0] = t0; }
  { double r0 = (W65[0]*W24[0]); tm_lane t0 = (W24[0])*D65[0] + (W65[0])*D24[0]; W65[0] = r0; D65[0] = t0; }
  { double r0 = (W68[0]*W55[0]); tm_lane t0 = (W55[0])*D68[0] + (W68[0])*D55[0]; W68[0] = r0; D68[0] = t0; }
  { double r0 = (W25[0]*W52[0]); tm_lane t0 = (W52[0])*D25[0] + (W25[0])*D52[0]; W25[0] = r0; D25[0] = t0; }
  { double r0 = (W14[0]*W44[0]); tm_lane t0 = (W44[0])*D14[0] + (W14[0])*D44[0]; W14[0] = r0; D14[0] = t0; }
  { double r0 = (W25[0]+W14[0]); tm_lane t0 = D25[0] + D14[0]; W25[0] = r0; D25[0] = t0; }
  { double r0 = (W68[0]+W25[0]); tm_lane t0 = D68[0] + D25[0]; W68[0] = r0; D68[0] = t0; }
  { double r0 = (W65[0]+W68[0]); tm_lane t0 = D65[0] + D68[0]; W65[0] = r0; D65[0] = t0; }
  { double r0 = (W28[0]+W65[0]); tm_lane t0 = D28[0] + D65[0]; W28[0] = r0; D28[0] = t0; }
  { double r0 = (-W28[0]); tm_lane t0 = -D28[0]; W28[0] = r0; D28[0] = t0; }
  { double r0 = W6[0]; double r1 = W7[0]; double r2 = W13[0]; double r3 = W11[0]; double r4 = W10[0]; double r5 = W20[0]; double r6 = W9[0]; double r7 = W1[0]; double r8 = W5[0]; double r9 = W53[0]; double r10 = W46[0]; double r11 = W39[0]; double r12 = W57[0]; double r13 = W49[0]; double r14 = W60[0]; double r15 = W45[0]; double r16 = W22[0]; double r17 = W28[0]; tm_lane t0 = D6[0]; tm_lane t1 = D7[0]; tm_lane t2 = D13[0]; tm_lane t3 = D11[0]; tm_lane t4 = D10[0]; tm_lane t5 = D20[0]; tm_lane t6 = D9[0]; tm_lane t7 = D1[0]; tm_lane t8 = D5[0]; tm_lane t9 = D53[0]; tm_lane t10 = D46[0]; tm_lane t11 = D39[0]; tm_lane t12 = D57[0]; tm_lane t13 = D49[0]; tm_lane t14 = D60[0]; tm_lane t15 = D45[0]; tm_lane t16 = D22[0]; tm_lane t17 = D28[0]; W72[0] = r0; W72[1] = r1; W72[2] = r2; W72[3] = r3; W72[4] = r4; W72[5] = r5; W72[6] = r6; W72[7] = r7; W72[8] = r8; W72[9] = r9; W72[10] = r10; W72[11] = r11; W72[12] = r12; W72[13] = r13; W72[14] = r14; W72[15] = r15; W72[16] = r16; W72[17] = r17; D72[0] = t0; D72[1] = t1; D72[2] = t2; D72[3] = t3; D72[4] = t4; D72[5] = t5; D72[6] = t6; D72[7] = t7; D72[8] = t8; D72[9] = t9; D72[10] = t10; D72[11] = t11; D72[12] = t12; D72[13] = t13; D72[14] = t14; D72[15] = t15; D72[16] = t16; D72[17] = t17; }
  { double r0 = x[3][14]; tm_lane t0 = dx[3][14]; W6[0] = r0; D6[0] = t0; }
  { double r0 = x[3][15]; tm_lane t0 = dx[3][15]; W7[0] = r0; D7[0] = t0; }
  W13[0] = 0.25;
  { double r0 = (0.25*W8[0]); tm_lane t0 = (0.25)*D8[0]; W13[0] = r0; D13[0] = t0; }
  { double r0 = (W13[0]*W12[0]); tm_lane t0 = (W12[0])*D13[0] + (W13[0])*D12[0]; W13[0] = r0; D13[0] = t0; }
  W11[0] = 0.125;
  { double r0 = (0.125*W21[0]); tm_lane t0 = (0.125)*D21[0]; W11[0] = r0; D11[0] = t0; }
  { double r0 = (W11[0]*W12[0]); tm_lane t0 = (W12[0])*D11[0] + (W11[0])*D12[0]; W11[0] = r0; D11[0] = t0; }
  { double r0 = (W13[0]+W11[0]); tm_lane t0 = D13[0] + D11[0]; W13[0] = r0; D13[0] = t0; }
  { double r0 = (W4[0]-W17[0]); tm_lane t0 = D4[0] - D17[0]; W17[0] = r0; D17[0] = t0; }
  { double r0 = x[3][16]; tm_lane t0 = dx[3][16]; W11[0] = r0; D11[0] = t0; }
  { double r0 = x[3][17]; tm_lane t0 = dx[3][17]; W10[0] = r0; D10[0] = t0; }
  { double r0 = x[3][18]; tm_lane t0 = dx[3][18]; W20[0] = r0; D20[0] = t0; }
  { double r0 = x[3][19]; tm_lane t0 = dx[3][19]; W9[0] = r0; D9[0] = t0; }
  { double r0 = x[3][21]; tm_lane t0 = dx[3][21]; W1[0] = r0; D1[0] = t0; }
  { double r0 = x[3][22]; tm_lane t0 = dx[3][22]; W5[0] = r0; D5[0] = t0; }
  W53[0] = 0.25;
  { double r0 = (0.25*W21[0]); tm_lane t0 = (0.25)*D21[0]; W53[0] = r0; D53[0] = t0; }
  { double r0 = (W53[0]*W12[0]); tm_lane t0 = (W12[0])*D53[0] + (W53[0])*D12[0]; W53[0] = r0; D53[0] = t0; }
  { double r0 = x[3][24]; tm_lane t0 = dx[3][24]; W12[0] = r0; D12[0] = t0; }
  { double r0 = x[3][27]; tm_lane t0 = dx[3][27]; W21[0] = r0; D21[0] = t0; }
  { double r0 = x[3][26]; tm_lane t0 = dx[3][26]; W46[0] = r0; D46[0] = t0; }
  { double r0 = x[3][25]; tm_lane t0 = dx[3][25]; W39[0] = r0; D39[0] = t0; }
  { double r0 = x[3][30]; tm_lane t0 = dx[3][30]; W57[0] = r0; D57[0] = t0; }
  { double r0 = (W4[0]-W57[0]); tm_lane t0 = D4[0] - D57[0]; W4[0] = r0; D4[0] = t0; }
  { double r0 = x[3][28]; tm_lane t0 = dx[3][28]; W57[0] = r0; D57[0] = t0; }
  { double r0 = x[3][29]; tm_lane t0 = dx[3][29]; W49[0] = r0; D49[0] = t0; }
  { double r0 = W19[0]; double r1 = W16[0]; double r2 = W6[0]; double r3 = W7[0]; double r4 = W13[0]; double r5 = W17[0]; double r6 = W11[0]; double r7 = W10[0]; double r8 = W20[0]; double r9 = W9[0]; double r10 = W18[0]; double r11 = W1[0]; double r12 = W5[0]; double r13 = W53[0]; double r14 = W3[0]; double r15 = W12[0]; double r16 = W21[0]; double r17 = W46[0]; double r18 = W39[0]; double r19 = W4[0]; double r20 = W57[0]; double r21 = W49[0]; tm_lane t0 = D19[0]; tm_lane t1 = D16[0]; tm_lane t2 = D6[0]; tm_lane t3 = D7[0]; tm_lane t4 = D13[0]; tm_lane t5 = D17[0]; tm_lane t6 = D11[0]; tm_lane t7 = D10[0]; tm_lane t8 = D20[0]; tm_lane t9 = D9[0]; tm_lane t10 = D18[0]; tm_lane t11 = D1[0]; tm_lane t12 = D5[0]; tm_lane t13 = D53[0]; tm_lane t14 = D3[0]; tm_lane t15 = D12[0]; tm_lane t16 = D21[0]; tm_lane t17 = D46[0]; tm_lane t18 = D39[0]; tm_lane t19 = D4[0]; tm_lane t20 = D57[0]; tm_lane t21 = D49[0]; W73[0] = r0; W73[1] = r1; W73[2] = r2; W73[3] = r3; W73[4] = r4; W73[5] = r5; W73[6] = r6; W73[7] = r7; W73[8] = r8; W73[9] = r9; W73[10] = r10; W73[11] = r11; W73[12] = r12; W73[13] = r13; W73[14] = r14; W73[15] = r15; W73[16] = r16; W73[17] = r17; W73[18] = r18; W73[19] = r19; W73[20] = r20; W73[21] = r21; D73[0] = t0; D73[1] = t1; D73[2] = t2; D73[3] = t3; D73[4] = t4; D73[5] = t5; D73[6] = t6; D73[7] = t7; D73[8] = t8; D73[9] = t9; D73[10] = t10; D73[11] = t11; D73[12] = t12; D73[13] = t13; D73[14] = t14; D73[15] = t15; D73[16] = t16; D73[17] = t17; D73[18] = t18; D73[19] = t19; D73[20] = t20; D73[21] = t21; }
  { const double* cx[] = {x[0] + 0, x[1] + 0, W73}; const tm_lane* cdx[] = {dx[0] + 0, dx[1] + 0, D73}; double* cy[] = {W74}; tm_lane* cdy[] = {D74}; tm_dual2_linear_element_forces(cx, cdx, cy, cdy); }
  { double r0 = (W72[0]+W74[0]); double r1 = (W72[1]+W74[1]); double r2 = (W72[2]+W74[2]); double r3 = (W72[3]+W74[3]); double r4 = (W72[4]+W74[4]); double r5 = (W72[5]+W74[5]); double r6 = (W72[6]+W74[6]); double r7 = (W72[7]+W74[7]); double r8 = (W72[8]+W74[8]); double r9 = (W72[9]+W74[9]); double r10 = (W72[10]+W74[10]); double r11 = (W72[11]+W74[11]); double r12 = (W72[12]+W74[12]); double r13 = (W72[13]+W74[13]); double r14 = (W72[14]+W74[14]); double r15 = (W72[15]+W74[15]); double r16 = (W72[16]+W74[16]); double r17 = (W72[17]+W74[17]); tm_lane t0 = D72[0] + D74[0]; tm_lane t1 = D72[1] + D74[1]; tm_lane t2 = D72[2] + D74[2]; tm_lane t3 = D72[3] + D74[3]; tm_lane t4 = D72[4] + D74[4]; tm_lane t5 = D72[5] + D74[5]; tm_lane t6 = D72[6] + D74[6]; tm_lane t7 = D72[7] + D74[7]; tm_lane t8 = D72[8] + D74[8]; tm_lane t9 = D72[9] + D74[9]; tm_lane t10 = D72[10] + D74[10]; tm_lane t11 = D72[11] + D74[11]; tm_lane t12 = D72[12] + D74[12]; tm_lane t13 = D72[13] + D74[13]; tm_lane t14 = D72[14] + D74[14]; tm_lane t15 = D72[15] + D74[15]; tm_lane t16 = D72[16] + D74[16]; tm_lane t17 = D72[17] + D74[17]; W72[0] = r0; W72[1] = r1; W72[2] = r2; W72[3] = r3; W72[4] = r4; W72[5] = r5; W72[6] = r6; W72[7] = r7; W72[8] = r8; W72[9] = r9; W72[10] = r10; W72[11] = r11; W72[12] = r12; W72[13] = r13; W72[14] = r14; W72[15] = r15; W72[16] = r16; W72[17] = r17; D72[0] = t0; D72[1] = t1; D72[2] = t2; D72[3] = t3; D72[4] = t4; D72[5] = t5; D72[6] = t6; D72[7] = t7; D72[8] = t8; D72[9] = t9; D72[10] = t10; D72[11] = t11; D72[12] = t12; D72[13] = t13; D72[14] = t14; D72[15] = t15; D72[16] = t16; D72[17] = t17; }
  { double r0 = x[3][3]; tm_lane t0 = dx[3][3]; W19[0] = r0; D19[0] = t0; }
  { double r0 = x[3][2]; tm_lane t0 = dx[3][2]; W16[0] = r0; D16[0] = t0; }
  { double r0 = x[3][4]; tm_lane t0 = dx[3][4]; W6[0] = r0; D6[0] = t0; }
  { double r0 = x[3][7]; tm_lane t0 = dx[3][7]; W7[0] = r0; D7[0] = t0; }
  { double r0 = x[3][8]; tm_lane t0 = dx[3][8]; W13[0] = r0; D13[0] = t0; }
  { double r0 = W8[0]; double r1 = W8[0]; double r2 = W8[0]; double r3 = W19[0]; double r4 = W16[0]; double r5 = W6[0]; double r6 = W27[0]; double r7 = W27[0]; double r8 = W27[0]; double r9 = W7[0]; double r10 = W36[0]; double r11 = W13[0]; double r12 = W27[0]; double r13 = W27[0]; double r14 = W27[0]; double r15 = W7[0]; double r16 = W36[0]; double r17 = W13[0]; tm_lane t0 = D8[0]; tm_lane t1 = D8[0]; tm_lane t2 = D8[0]; tm_lane t3 = D19[0]; tm_lane t4 = D16[0]; tm_lane t5 = D6[0]; tm_lane t6 = D27[0]; tm_lane t7 = D27[0]; tm_lane t8 = D27[0]; tm_lane t9 = D7[0]; tm_lane t10 = D36[0]; tm_lane t11 = D13[0]; tm_lane t12 = D27[0]; tm_lane t13 = D27[0]; tm_lane t14 = D27[0]; tm_lane t15 = D7[0]; tm_lane t16 = D36[0]; tm_lane t17 = D13[0]; W74[0] = r0; W74[1] = r1; W74[2] = r2; W74[3] = r3; W74[4] = r4; W74[5] = r5; W74[6] = r6; W74[7] = r7; W74[8] = r8; W74[9] = r9; W74[10] = r10; W74[11] = r11; W74[12] = r12; W74[13] = r13; W74[14] = r14; W74[15] = r15; W74[16] = r16; W74[17] = r17; D74[0] = t0; D74[1] = t1; D74[2] = t2; D74[3] = t3; D74[4] = t4; D74[5] = t5; D74[6] = t6; D74[7] = t7; D74[8] = t8; D74[9] = t9; D74[10] = t10; D74[11] = t11; D74[12] = t12; D74[13] = t13; D74[14] = t14; D74[15] = t15; D74[16] = t16; D74[17] = t17; }
  { double r0 = (W72[0]/W74[0]); double r1 = (W72[1]/W74[1]); double r2 = (W72[2]/W74[2]); double r3 = (W72[3]/W74[3]); double r4 = (W72[4]/W74[4]); double r5 = (W72[5]/W74[5]); double r6 = (W72[6]/W74[6]); double r7 = (W72[7]/W74[7]); double r8 = (W72[8]/W74[8]); double r9 = (W72[9]/W74[9]); double r10 = (W72[10]/W74[10]); double r11 = (W72[11]/W74[11]); double r12 = (W72[12]/W74[12]); double r13 = (W72[13]/W74[13]); double r14 = (W72[14]/W74[14]); double r15 = (W72[15]/W74[15]); double r16 = (W72[16]/W74[16]); double r17 = (W72[17]/W74[17]); tm_lane t0 = (D72[0] - r0*D74[0])/W74[0]; tm_lane t1 = (D72[1] - r1*D74[1])/W74[1]; tm_lane t2 = (D72[2] - r2*D74[2])/W74[2]; tm_lane t3 = (D72[3] - r3*D74[3])/W74[3]; tm_lane t4 = (D72[4] - r4*D74[4])/W74[4]; tm_lane t5 = (D72[5] - r5*D74[5])/W74[5]; tm_lane t6 = (D72[6] - r6*D74[6])/W74[6]; tm_lane t7 = (D72[7] - r7*D74[7])/W74[7]; tm_lane t8 = (D72[8] - r8*D74[8])/W74[8]; tm_lane t9 = (D72[9] - r9*D74[9])/W74[9]; tm_lane t10 = (D72[10] - r10*D74[10])/W74[10]; tm_lane t11 = (D72[11] - r11*D74[11])/W74[11]; tm_lane t12 = (D72[12] - r12*D74[12])/W74[12]; tm_lane t13 = (D72[13] - r13*D74[13])/W74[13]; tm_lane t14 = (D72[14] - r14*D74[14])/W74[14]; tm_lane t15 = (D72[15] - r15*D74[15])/W74[15]; tm_lane t16 = (D72[16] - r16*D74[16])/W74[16]; tm_lane t17 = (D72[17] - r17*D74[17])/W74[17]; W72[0] = r0; W72[1] = r1; W72[2] = r2; W72[3] = r3; W72[4] = r4; W72[5] = r5; W72[6] = r6; W72[7] = r7; W72[8] = r8; W72[9] = r9; W72[10] = r10; W72[11] = r11; W72[12] = r12; W72[13] = r13; W72[14] = r14; W72[15] = r15; W72[16] = r16; W72[17] = r17; D72[0] = t0; D72[1] = t1; D72[2] = t2; D72[3] = t3; D72[4] = t4; D72[5] = t5; D72[6] = t6; D72[7] = t7; D72[8] = t8; D72[9] = t9; D72[10] = t10; D72[11] = t11; D72[12] = t12; D72[13] = t13; D72[14] = t14; D72[15] = t15; D72[16] = t16; D72[17] = t17; }
  y[0][0] = W72[0];
  dy[0][0] = D72[0];
  y[0][1] = W72[1];
  dy[0][1] = D72[1];
  y[0][2] = W72[2];
  dy[0][2] = D72[2];
  y[0][3] = W72[3];
  dy[0][3] = D72[3];
  y[0][4] = W72[4];
  dy[0][4] = D72[4];
  y[0][5] = W72[5];
  dy[0][5] = D72[5];
  y[0][6] = W72[6];
  dy[0][6] = D72[6];
  y[0][7] = W72[7];
  dy[0][7] = D72[7];
  y[0][8] = W72[8];
  dy[0][8] = D72[8];
  y[0][9] = W72[9];
  dy[0][9] = D72[9];
  y[0][10] = W72[10];
  dy[0][10] = D72[10];
  y[0][11] = W72[11];
  dy[0][11] = D72[11];
  y[0][12] = W72[12];
  dy[0][12] = D72[12];
  y[0][13] = W72[13];
  dy[0][13] = D72[13];
  y[0][14] = W72[14];
  dy[0][14] = D72[14];
  y[0][15] = W72[15];
  dy[0][15] = D72[15];
  y[0][16] = W72[16];
  dy[0][16] = D72[16];
  y[0][17] = W72[17];
  dy[0][17] = D72[17];
}
static void tm_dual0_step_zhai(const double* const* x, const tm_lane* const* dx, double* const* y, tm_lane* const* dy) {
  double W1[18];
  double W2[18];
  double W3[1];
  double W4[18];
  double W5[18];
  double W6[1];
  double W8[18];
  tm_lane D1[18];
  tm_lane D2[18];
  tm_lane D3[1];
  tm_lane D4[18];
  tm_lane D5[18];
  tm_lane D6[1];
  tm_lane D8[18];
  { double r0 = (x[0][18]*x[1][0]); double r1 = (x[0][19]*x[1][0]); double r2 = (x[0][20]*x[1][0]); double r3 = (x[0][21]*x[1][0]); double r4 = (x[0][22]*x[1][0]); double r5 = (x[0][23]*x[1][0]); double r6 = (x[0][24]*x[1][0]); double r7 = (x[0][25]*x[1][0]); double r8 = (x[0][26]*x[1][0]); double r9 = (x[0][27]*x[1][0]); double r10 = (x[0][28]*x[1][0]); double r11 = (x[0][29]*x[1][0]); double r12 = (x[0][30]*x[1][0]); double r13 = (x[0][31]*x[1][0]); double r14 = (x[0][32]*x[1][0]); double r15 = (x[0][33]*x[1][0]); double r16 = (x[0][34]*x[1][0]); double r17 = (x[0][35]*x[1][0]); tm_lane t0 = (x[1][0])*dx[0][18]; tm_lane t1 = (x[1][0])*dx[0][19]; tm_lane t2 = (x[1][0])*dx[0][20]; tm_lane t3 = (x[1][0])*dx[0][21]; tm_lane t4 = (x[1][0])*dx[0][22]; tm_lane t5 = (x[1][0])*dx[0][23]; tm_lane t6 = (x[1][0])*dx[0][24]; tm_lane t7 = (x[1][0])*dx[0][25]; tm_lane t8 = (x[1][0])*dx[0][26]; tm_lane t9 = (x[1][0])*dx[0][27]; tm_lane t10 = (x[1][0])*dx[0][28]; tm_lane t11 = (x[1][0])*dx[0][29]; tm_lane t12 = (x[1][0])*dx[0][30]; tm_lane t13 = (x[1][0])*dx[0][31]; tm_lane t14 = (x[1][0])*dx[0][32]; tm_lane t15 = (x[1][0])*dx[0][33]; tm_lane t16 = (x[1][0])*dx[0][34]; tm_lane t17 = (x[1][0])*dx[0][35]; W4[0] = r0; W4[1] = r1; W4[2] = r2; W4[3] = r3; W4[4] = r4; W4[5] = r5; W4[6] = r6; W4[7] = r7; W4[8] = r8; W4[9] = r9; W4[10] = r10; W4[11] = r11; W4[12] = r12; W4[13] = r13; W4[14] = r14; W4[15] = r15; W4[16] = r16; W4[17] = r17; D4[0] = t0; D4[1] = t1; D4[2] = t2; D4[3] = t3; D4[4] = t4; D4[5] = t5; D4[6] = t6; D4[7] = t7; D4[8] = t8; D4[9] = t9; D4[10] = t10; D4[11] = t11; D4[12] = t12; D4[13] = t13; D4[14] = t14; D4[15] = t15; D4[16] = t16; D4[17] = t17; }
  { double r0 = (x[0][0]+W4[0]); double r1 = (x[0][1]+W4[1]); double r2 = (x[0][2]+W4[2]); double r3 = (x[0][3]+W4[3]); double r4 = (x[0][4]+W4[4]); double r5 = (x[0][5]+W4[5]); double r6 = (x[0][6]+W4[6]); double r7 = (x[0][7]+W4[7]); double r8 = (x[0][8]+W4[8]); double r9 = (x[0][9]+W4[9]); double r10 = (x[0][10]+W4[10]); double r11 = (x[0][11]+W4[11]); double r12 = (x[0][12]+W4[12]); double r13 = (x[0][13]+W4[13]); double r14 = (x[0][14]+W4[14]); double r15 = (x[0][15]+W4[15]); double r16 = (x[0][16]+W4[16]); double r17 = (x[0][17]+W4[17]); tm_lane t0 = dx[0][0] + D4[0]; tm_lane t1 = dx[0][1] + D4[1]; tm_lane t2 = dx[0][2] + D4[2]; tm_lane t3 = dx[0][3] + D4[3]; tm_lane t4 = dx[0][4] + D4[4]; tm_lane t5 = dx[0][5] + D4[5]; tm_lane t6 = dx[0][6] + D4[6]; tm_lane t7 = dx[0][7] + D4[7]; tm_lane t8 = dx[0][8] + D4[8]; tm_lane t9 = dx[0][9] + D4[9]; tm_lane t10 = dx[0][10] + D4[10]; tm_lane t11 = dx[0][11] + D4[11]; tm_lane t12 = dx[0][12] + D4[12]; tm_lane t13 = dx[0][13] + D4[13]; tm_lane t14 = dx[0][14] + D4[14]; tm_lane t15 = dx[0][15] + D4[15]; tm_lane t16 = dx[0][16] + D4[16]; tm_lane t17 = dx[0][17] + D4[17]; W1[0] = r0; W1[1] = r1; W1[2] = r2; W1[3] = r3; W1[4] = r4; W1[5] = r5; W1[6] = r6; W1[7] = r7; W1[8] = r8; W1[9] = r9; W1[10] = r10; W1[11] = r11; W1[12] = r12; W1[13] = r13; W1[14] = r14; W1[15] = r15; W1[16] = r16; W1[17] = r17; D1[0] = t0; D1[1] = t1; D1[2] = t2; D1[3] = t3; D1[4] = t4; D1[5] = t5; D1[6] = t6; D1[7] = t7; D1[8] = t8; D1[9] = t9; D1[10] = t10; D1[11] = t11; D1[12] = t12; D1[13] = t13; D1[14] = t14; D1[15] = t15; D1[16] = t16; D1[17] = t17; }
  { double r0 = x[0][54]; W6[0] = r0; }
  { double r0 = (W6[0]*x[1][0]); W6[0] = r0; }
  { const double* cx[] = {x[0] + 0, x[0] + 18, W6, x[2] + 0}; const tm_lane* cdx[] = {dx[0] + 0, dx[0] + 18, 0, dx[2] + 0}; double* cy[] = {W8}; tm_lane* cdy[] = {D8}; tm_dual0_acceleration(cx, cdx, cy, cdy); }
  { double r0 = (x[1][0]*x[1][0]); W6[0] = r0; }
  { double r0 = (W8[0]*W6[0]); double r1 = (W8[1]*W6[0]); double r2 = (W8[2]*W6[0]); double r3 = (W8[3]*W6[0]); double r4 = (W8[4]*W6[0]); double r5 = (W8[5]*W6[0]); double r6 = (W8[6]*W6[0]); double r7 = (W8[7]*W6[0]); double r8 = (W8[8]*W6[0]); double r9 = (W8[9]*W6[0]); double r10 = (W8[10]*W6[0]); double r11 = (W8[11]*W6[0]); double r12 = (W8[12]*W6[0]); double r13 = (W8[13]*W6[0]); double r14 = (W8[14]*W6[0]); double r15 = (W8[15]*W6[0]); double r16 = (W8[16]*W6[0]); double r17 = (W8[17]*W6[0]); tm_lane t0 = (W6[0])*D8[0]; tm_lane t1 = (W6[0])*D8[1]; tm_lane t2 = (W6[0])*D8[2]; tm_lane t3 = (W6[0])*D8[3]; tm_lane t4 = (W6[0])*D8[4]; tm_lane t5 = (W6[0])*D8[5]; tm_lane t6 = (W6[0])*D8[6]; tm_lane t7 = (W6[0])*D8[7]; tm_lane t8 = (W6[0])*D8[8]; tm_lane t9 = (W6[0])*D8[9]; tm_lane t10 = (W6[0])*D8[10]; tm_lane t11 = (W6[0])*D8[11]; tm_lane t12 = (W6[0])*D8[12]; tm_lane t13 = (W6[0])*D8[13]; tm_lane t14 = (W6[0])*D8[14]; tm_lane t15 = (W6[0])*D8[15]; tm_lane t16 = (W6[0])*D8[16]; tm_lane t17 = (W6[0])*D8[17]; W4[0] = r0; W4[1] = r1; W4[2] = r2; W4[3] = r3; W4[4] = r4; W4[5] = r5; W4[6] = r6; W4[7] = r7; W4[8] = r8; W4[9] = r9; W4[10] = r10; W4[11] = r11; W4[12] = r12; W4[13] = r13; W4[14] = r14; W4[15] = r15; W4[16] = r16; W4[17] = r17; D4[0] = t0; D4[1] = t1; D4[2] = t2; D4[3] = t3; D4[4] = t4; D4[5] = t5; D4[6] = t6; D4[7] = t7; D4[8] = t8; D4[9] = t9; D4[10] = t10; D4[11] = t11; D4[12] = t12; D4[13] = t13; D4[14] = t14; D4[15] = t15; D4[16] = t16; D4[17] = t17; }
  { double r0 = (W1[0]+W4[0]); double r1 = (W1[1]+W4[1]); double r2 = (W1[2]+W4[2]); double r3 = (W1[3]+W4[3]); double r4 = (W1[4]+W4[4]); double r5 = (W1[5]+W4[5]); double r6 = (W1[6]+W4[6]); double r7 = (W1[7]+W4[7]); double r8 = (W1[8]+W4[8]); double r9 = (W1[9]+W4[9]); double r10 = (W1[10]+W4[10]); double r11 = (W1[11]+W4[11]); double r12 = (W1[12]+W4[12]); double r13 = (W1[13]+W4[13]); double r14 = (W1[14]+W4[14]); double r15 = (W1[15]+W4[15]); double r16 = (W1[16]+W4[16]); double r17 = (W1[17]+W4[17]); tm_lane t0 = D1[0] + D4[0]; tm_lane t1 = D1[1] + D4[1]; tm_lane t2 = D1[2] + D4[2]; tm_lane t3 = D1[3] + D4[3]; tm_lane t4 = D1[4] + D4[4]; tm_lane t5 = D1[5] + D4[5]; tm_lane t6 = D1[6] + D4[6]; tm_lane t7 = D1[7] + D4[7]; tm_lane t8 = D1[8] + D4[8]; tm_lane t9 = D1[9] + D4[9]; tm_lane t10 = D1[10] + D4[10]; tm_lane t11 = D1[11] + D4[11]; tm_lane t12 = D1[12] + D4[12]; tm_lane t13 = D1[13] + D4[13]; tm_lane t14 = D1[14] + D4[14]; tm_lane t15 = D1[15] + D4[15]; tm_lane t16 = D1[16] + D4[16]; tm_lane t17 = D1[17] + D4[17]; W1[0] = r0; W1[1] = r1; W1[2] = r2; W1[3] = r3; W1[4] = r4; W1[5] = r5; W1[6] = r6; W1[7] = r7; W1[8] = r8; W1[9] = r9; W1[10] = r10; W1[11] = r11; W1[12] = r12; W1[13] = r13; W1[14] = r14; W1[15] = r15; W1[16] = r16; W1[17] = r17; D1[0] = t0; D1[1] = t1; D1[2] = t2; D1[3] = t3; D1[4] = t4; D1[5] = t5; D1[6] = t6; D1[7] = t7; D1[8] = t8; D1[9] = t9; D1[10] = t10; D1[11] = t11; D1[12] = t12; D1[13] = t13; D1[14] = t14; D1[15] = t15; D1[16] = t16; D1[17] = t17; }
  W6[0] = 0.5;
  { double r0 = (0.5*x[0][36]); double r1 = (0.5*x[0][37]); double r2 = (0.5*x[0][38]); double r3 = (0.5*x[0][39]); double r4 = (0.5*x[0][40]); double r5 = (0.5*x[0][41]); double r6 = (0.5*x[0][42]); double r7 = (0.5*x[0][43]); double r8 = (0.5*x[0][44]); double r9 = (0.5*x[0][45]); double r10 = (0.5*x[0][46]); double r11 = (0.5*x[0][47]); double r12 = (0.5*x[0][48]); double r13 = (0.5*x[0][49]); double r14 = (0.5*x[0][50]); double r15 = (0.5*x[0][51]); double r16 = (0.5*x[0][52]); double r17 = (0.5*x[0][53]); tm_lane t0 = (0.5)*dx[0][36]; tm_lane t1 = (0.5)*dx[0][37]; tm_lane t2 = (0.5)*dx[0][38]; tm_lane t3 = (0.5)*dx[0][39]; tm_lane t4 = (0.5)*dx[0][40]; tm_lane t5 = (0.5)*dx[0][41]; tm_lane t6 = (0.5)*dx[0][42]; tm_lane t7 = (0.5)*dx[0][43]; tm_lane t8 = (0.5)*dx[0][44]; tm_lane t9 = (0.5)*dx[0][45]; tm_lane t10 = (0.5)*dx[0][46]; tm_lane t11 = (0.5)*dx[0][47]; tm_lane t12 = (0.5)*dx[0][48]; tm_lane t13 = (0.5)*dx[0][49]; tm_lane t14 = (0.5)*dx[0][50]; tm_lane t15 = (0.5)*dx[0][51]; tm_lane t16 = (0.5)*dx[0][52]; tm_lane t17 = (0.5)*dx[0][53]; W5[0] = r0; W5[1] = r1; W5[2] = r2; W5[3] = r3; W5[4] = r4; W5[5] = r5; W5[6] = r6; W5[7] = r7; W5[8] = r8; W5[9] = r9; W5[10] = r10; W5[11] = r11; W5[12] = r12; W5[13] = r13; W5[14] = r14; W5[15] = r15; W5[16] = r16; W5[17] = r17; D5[0] = t0; D5[1] = t1; D5[2] = t2; D5[3] = t3; D5[4] = t4; D5[5] = t5; D5[6] = t6; D5[7] = t7; D5[8] = t8; D5[9] = t9; D5[10] = t10; D5[11] = t11; D5[12] = t12; D5[13] = t13; D5[14] = t14; D5[15] = t15; D5[16] = t16; D5[17] = t17; }
  { double r0 = (x[1][0]*x[1][0]); W6[0] = r0; }
  { double r0 = (W5[0]*W6[0]); double r1 = (W5[1]*W6[0]); double r2 = (W5[2]*W6[0]); double r3 = (W5[3]*W6[0]); double r4 = (W5[4]*W6[0]); double r5 = (W5[5]*W6[0]); double r6 = (W5[6]*W6[0]); double r7 = (W5[7]*W6[0]); double r8 = (W5[8]*W6[0]); double r9 = (W5[9]*W6[0]); double r10 = (W5[10]*W6[0]); double r11 = (W5[11]*W6[0]); double r12 = (W5[12]*W6[0]); double r13 = (W5[13]*W6[0]); double r14 = (W5[14]*W6[0]); double r15 = (W5[15]*W6[0]); double r16 = (W5[16]*W6[0]); double r17 = (W5[17]*W6[0]); tm_lane t0 = (W6[0])*D5[0]; tm_lane t1 = (W6[0])*D5[1]; tm_lane t2 = (W6[0])*D5[2]; tm_lane t3 = (W6[0])*D5[3]; tm_lane t4 = (W6[0])*D5[4]; tm_lane t5 = (W6[0])*D5[5]; tm_lane t6 = (W6[0])*D5[6]; tm_lane t7 = (W6[0])*D5[7]; tm_lane t8 = (W6[0])*D5[8]; tm_lane t9 = (W6[0])*D5[9]; tm_lane t10 = (W6[0])*D5[10]; tm_lane t11 = (W6[0])*D5[11]; tm_lane t12 = (W6[0])*D5[12]; tm_lane t13 = (W6[0])*D5[13]; tm_lane t14 = (W6[0])*D5[14]; tm_lane t15 = (W6[0])*D5[15]; tm_lane t16 = (W6[0])*D5[16]; tm_lane t17 = (W6[0])*D5[17]; W5[0] = r0; W5[1] = r1; W5[2] = r2; W5[3] = r3; W5[4] = r4; W5[5] = r5; W5[6] = r6; W5[7] = r7; W5[8] = r8; W5[9] = r9; W5[10] = r10; W5[11] = r11; W5[12] = r12; W5[13] = r13; W5[14] = r14; W5[15] = r15; W5[16] = r16; W5[17] = r17; D5[0] = t0; D5[1] = t1; D5[2] = t2; D5[3] = t3; D5[4] = t4; D5[5] = t5; D5[6] = t6; D5[7] = t7; D5[8] = t8; D5[9] = t9; D5[10] = t10; D5[11] = t11; D5[12] = t12; D5[13] = t13; D5[14] = t14; D5[15] = t15; D5[16] = t16; D5[17] = t17; }
  { double r0 = (W1[0]-W5[0]); double r1 = (W1[1]-W5[1]); double r2 = (W1[2]-W5[2]); double r3 = (W1[3]-W5[3]); double r4 = (W1[4]-W5[4]); double r5 = (W1[5]-W5[5]); double r6 = (W1[6]-W5[6]); double r7 = (W1[7]-W5[7]); double r8 = (W1[8]-W5[8]); double r9 = (W1[9]-W5[9]); double r10 = (W1[10]-W5[10]); double r11 = (W1[11]-W5[11]); double r12 = (W1[12]-W5[12]); double r13 = (W1[13]-W5[13]); double r14 = (W1[14]-W5[14]); double r15 = (W1[15]-W5[15]); double r16 = (W1[16]-W5[16]); double r17 = (W1[17]-W5[17]); tm_lane t0 = D1[0] - D5[0]; tm_lane t1 = D1[1] - D5[1]; tm_lane t2 = D1[2] - D5[2]; tm_lane t3 = D1[3] - D5[3]; tm_lane t4 = D1[4] - D5[4]; tm_lane t5 = D1[5] - D5[5]; tm_lane t6 = D1[6] - D5[6]; tm_lane t7 = D1[7] - D5[7]; tm_lane t8 = D1[8] - D5[8]; tm_lane t9 = D1[9] - D5[9]; tm_lane t10 = D1[10] - D5[10]; tm_lane t11 = D1[11] - D5[11]; tm_lane t12 = D1[12] - D5[12]; tm_lane t13 = D1[13] - D5[13]; tm_lane t14 = D1[14] - D5[14]; tm_lane t15 = D1[15] - D5[15]; tm_lane t16 = D1[16] - D5[16]; tm_lane t17 = D1[17] - D5[17]; W1[0] = r0; W1[1] = r1; W1[2] = r2; W1[3] = r3; W1[4] = r4; W1[5] = r5; W1[6] = r6; W1[7] = r7; W1[8] = r8; W1[9] = r9; W1[10] = r10; W1[11] = r11; W1[12] = r12; W1[13] = r13; W1[14] = r14; W1[15] = r15; W1[16] = r16; W1[17] = r17; D1[0] = t0; D1[1] = t1; D1[2] = t2; D1[3] = t3; D1[4] = t4; D1[5] = t5; D1[6] = t6; D1[7] = t7; D1[8] = t8; D1[9] = t9; D1[10] = t10; D1[11] = t11; D1[12] = t12; D1[13] = t13; D1[14] = t14; D1[15] = t15; D1[16] = t16; D1[17] = t17; }
  y[0][0] = W1[0];
  dy[0][0] = D1[0];
  y[0][1] = W1[1];
  dy[0][1] = D1[1];
  y[0][2] = W1[2];
  dy[0][2] = D1[2];
  y[0][3] = W1[3];
  dy[0][3] = D1[3];
  y[0][4] = W1[4];
  dy[0][4] = D1[4];
  y[0][5] = W1[5];
  dy[0][5] = D1[5];
  y[0][6] = W1[6];
  dy[0][6] = D1[6];
  y[0][7] = W1[7];
  dy[0][7] = D1[7];
  y[0][8] = W1[8];
  dy[0][8] = D1[8];
  y[0][9] = W1[9];
  dy[0][9] = D1[9];
  y[0][10] = W1[10];
  dy[0][10] = D1[10];
  y[0][11] = W1[11];
  dy[0][11] = D1[11];
  y[0][12] = W1[12];
  dy[0][12] = D1[12];
  y[0][13] = W1[13];
  dy[0][13] = D1[13];
  y[0][14] = W1[14];
  dy[0][14] = D1[14];
  y[0][15] = W1[15];
  dy[0][15] = D1[15];
  y[0][16] = W1[16];
  dy[0][16] = D1[16];
  y[0][17] = W1[17];
  dy[0][17] = D1[17];
  W6[0] = 1.5;
  { double r0 = (1.5*W8[0]); double r1 = (1.5*W8[1]); double r2 = (1.5*W8[2]); double r3 = (1.5*W8[3]); double r4 = (1.5*W8[4]); double r5 = (1.5*W8[5]); double r6 = (1.5*W8[6]); double r7 = (1.5*W8[7]); double r8 = (1.5*W8[8]); double r9 = (1.5*W8[9]); double r10 = (1.5*W8[10]); double r11 = (1.5*W8[11]); double r12 = (1.5*W8[12]); double r13 = (1.5*W8[13]); double r14 = (1.5*W8[14]); double r15 = (1.5*W8[15]); double r16 = (1.5*W8[16]); double r17 = (1.5*W8[17]); tm_lane t0 = (1.5)*D8[0]; tm_lane t1 = (1.5)*D8[1]; tm_lane t2 = (1.5)*D8[2]; tm_lane t3 = (1.5)*D8[3]; tm_lane t4 = (1.5)*D8[4]; tm_lane t5 = (1.5)*D8[5]; tm_lane t6 = (1.5)*D8[6]; tm_lane t7 = (1.5)*D8[7]; tm_lane t8 = (1.5)*D8[8]; tm_lane t9 = (1.5)*D8[9]; tm_lane t10 = (1.5)*D8[10]; tm_lane t11 = (1.5)*D8[11]; tm_lane t12 = (1.5)*D8[12]; tm_lane t13 = (1.5)*D8[13]; tm_lane t14 = (1.5)*D8[14]; tm_lane t15 = (1.5)*D8[15]; tm_lane t16 = (1.5)*D8[16]; tm_lane t17 = (1.5)*D8[17]; W1[0] = r0; W1[1] = r1; W1[2] = r2; W1[3] = r3; W1[4] = r4; W1[5] = r5; W1[6] = r6; W1[7] = r7; W1[8] = r8; W1[9] = r9; W1[10] = r10; W1[11] = r11; W1[12] = r12; W1[13] = r13; W1[14] = r14; W1[15] = r15; W1[16] = r16; W1[17] = r17; D1[0] = t0; D1[1] = t1; D1[2] = t2; D1[3] = t3; D1[4] = t4; D1[5] = t5; D1[6] = t6; D1[7] = t7; D1[8] = t8; D1[9] = t9; D1[10] = t10; D1[11] = t11; D1[12] = t12; D1[13] = t13; D1[14] = t14; D1[15] = t15; D1[16] = t16; D1[17] = t17; }
  { double r0 = (W1[0]*x[1][0]); double r1 = (W1[1]*x[1][0]); double r2 = (W1[2]*x[1][0]); double r3 = (W1[3]*x[1][0]); double r4 = (W1[4]*x[1][0]); double r5 = (W1[5]*x[1][0]); double r6 = (W1[6]*x[1][0]); double r7 = (W1[7]*x[1][0]); double r8 = (W1[8]*x[1][0]); double r9 = (W1[9]*x[1][0]); double r10 = (W1[10]*x[1][0]); double r11 = (W1[11]*x[1][0]); double r12 = (W1[12]*x[1][0]); double r13 = (W1[13]*x[1][0]); double r14 = (W1[14]*x[1][0]); double r15 = (W1[15]*x[1][0]); double r16 = (W1[16]*x[1][0]); double r17 = (W1[17]*x[1][0]); tm_lane t0 = (x[1][0])*D1[0]; tm_lane t1 = (x[1][0])*D1[1]; tm_lane t2 = (x[1][0])*D1[2]; tm_lane t3 = (x[1][0])*D1[3]; tm_lane t4 = (x[1][0])*D1[4]; tm_lane t5 = (x[1][0])*D1[5]; tm_lane t6 = (x[1][0])*D1[6]; tm_lane t7 = (x[1][0])*D1[7]; tm_lane t8 = (x[1][0])*D1[8]; tm_lane t9 = (x[1][0])*D1[9]; tm_lane t10 = (x[1][0])*D1[10]; tm_lane t11 = (x[1][0])*D1[11]; tm_lane t12 = (x[1][0])*D1[12]; tm_lane t13 = (x[1][0])*D1[13]; tm_lane t14 = (x[1][0])*D1[14]; tm_lane t15 = (x[1][0])*D1[15]; tm_lane t16 = (x[1][0])*D1[16]; tm_lane t17 = (x[1][0])*D1[17]; W1[0] = r0; W1[1] = r1; W1[2] = r2; W1[3] = r3; W1[4] = r4; W1[5] = r5; W1[6] = r6; W1[7] = r7; W1[8] = r8; W1[9] = r9; W1[10] = r10; W1[11] = r11; W1[12] = r12; W1[13] = r13; W1[14] = r14; W1[15] = r15; W1[16] = r16; W1[17] = r17; D1[0] = t0; D1[1] = t1; D1[2] = t2; D1[3] = t3; D1[4] = t4; D1[5] = t5; D1[6] = t6; D1[7] = t7; D1[8] = t8; D1[9] = t9; D1[10] = t10; D1[11] = t11; D1[12] = t12; D1[13] = t13; D1[14] = t14; D1[15] = t15; D1[16] = t16; D1[17] = t17; }
  { double r0 = (x[0][18]+W1[0]); double r1 = (x[0][19]+W1[1]); double r2 = (x[0][20]+W1[2]); double r3 = (x[0][21]+W1[3]); double r4 = (x[0][22]+W1[4]); double r5 = (x[0][23]+W1[5]); double r6 = (x[0][24]+W1[6]); double r7 = (x[0][25]+W1[7]); double r8 = (x[0][26]+W1[8]); double r9 = (x[0][27]+W1[9]); double r10 = (x[0][28]+W1[10]); double r11 = (x[0][29]+W1[11]); double r12 = (x[0][30]+W1[12]); double r13 = (x[0][31]+W1[13]); double r14 = (x[0][32]+W1[14]); double r15 = (x[0][33]+W1[15]); double r16 = (x[0][34]+W1[16]); double r17 = (x[0][35]+W1[17]); tm_lane t0 = dx[0][18] + D1[0]; tm_lane t1 = dx[0][19] + D1[1]; tm_lane t2 = dx[0][20] + D1[2]; tm_lane t3 = dx[0][21] + D1[3]; tm_lane t4 = dx[0][22] + D1[4]; tm_lane t5 = dx[0][23] + D1[5]; tm_lane t6 = dx[0][24] + D1[6]; tm_lane t7 = dx[0][25] + D1[7]; tm_lane t8 = dx[0][26] + D1[8]; tm_lane t9 = dx[0][27] + D1[9]; tm_lane t10 = dx[0][28] + D1[10]; tm_lane t11 = dx[0][29] + D1[11]; tm_lane t12 = dx[0][30] + D1[12]; tm_lane t13 = dx[0][31] + D1[13]; tm_lane t14 = dx[0][32] + D1[14]; tm_lane t15 = dx[0][33] + D1[15]; tm_lane t16 = dx[0][34] + D1[16]; tm_lane t17 = dx[0][35] + D1[17]; W2[0] = r0; W2[1] = r1; W2[2] = r2; W2[3] = r3; W2[4] = r4; W2[5] = r5; W2[6] = r6; W2[7] = r7; W2[8] = r8; W2[9] = r9; W2[10] = r10; W2[11] = r11; W2[12] = r12; W2[13] = r13; W2[14] = r14; W2[15] = r15; W2[16] = r16; W2[17] = r17; D2[0] = t0; D2[1] = t1; D2[2] = t2; D2[3] = t3; D2[4] = t4; D2[5] = t5; D2[6] = t6; D2[7] = t7; D2[8] = t8; D2[9] = t9; D2[10] = t10; D2[11] = t11; D2[12] = t12; D2[13] = t13; D2[14] = t14; D2[15] = t15; D2[16] = t16; D2[17] = t17; }
  W6[0] = 0.5;
  { double r0 = (0.5*x[0][36]); double r1 = (0.5*x[0][37]); double r2 = (0.5*x[0][38]); double r3 = (0.5*x[0][39]); double r4 = (0.5*x[0][40]); double r5 = (0.5*x[0][41]); double r6 = (0.5*x[0][42]); double r7 = (0.5*x[0][43]); double r8 = (0.5*x[0][44]); double r9 = (0.5*x[0][45]); double r10 = (0.5*x[0][46]); double r11 = (0.5*x[0][47]); double r12 = (0.5*x[0][48]); double r13 = (0.5*x[0][49]); double r14 = (0.5*x[0][50]); double r15 = (0.5*x[0][51]); double r16 = (0.5*x[0][52]); double r17 = (0.5*x[0][53]); tm_lane t0 = (0.5)*dx[0][36]; tm_lane t1 = (0.5)*dx[0][37]; tm_lane t2 = (0.5)*dx[0][38]; tm_lane t3 = (0.5)*dx[0][39]; tm_lane t4 = (0.5)*dx[0][40]; tm_lane t5 = (0.5)*dx[0][41]; tm_lane t6 = (0.5)*dx[0][42]; tm_lane t7 = (0.5)*dx[0][43]; tm_lane t8 = (0.5)*dx[0][44]; tm_lane t9 = (0.5)*dx[0][45]; tm_lane t10 = (0.5)*dx[0][46]; tm_lane t11 = (0.5)*dx[0][47]; tm_lane t12 = (0.5)*dx[0][48]; tm_lane t13 = (0.5)*dx[0][49]; tm_lane t14 = (0.5)*dx[0][50]; tm_lane t15 = (0.5)*dx[0][51]; tm_lane t16 = (0.5)*dx[0][52]; tm_lane t17 = (0.5)*dx[0][53]; W4[0] = r0; W4[1] = r1; W4[2] = r2; W4[3] = r3; W4[4] = r4; W4[5] = r5; W4[6] = r6; W4[7] = r7; W4[8] = r8; W4[9] = r9; W4[10] = r10; W4[11] = r11; W4[12] = r12; W4[13] = r13; W4[14] = r14; W4[15] = r15; W4[16] = r16; W4[17] = r17; D4[0] = t0; D4[1] = t1; D4[2] = t2; D4[3] = t3; D4[4] = t4; D4[5] = t5; D4[6] = t6; D4[7] = t7; D4[8] = t8; D4[9] = t9; D4[10] = t10; D4[11] = t11; D4[12] = t12; D4[13] = t13; D4[14] = t14; D4[15] = t15; D4[16] = t16; D4[17] = t17; }
  { double r0 = (W4[0]*x[1][0]); double r1 = (W4[1]*x[1][0]); double r2 = (W4[2]*x[1][0]); double r3 = (W4[3]*x[1][0]); double r4 = (W4[4]*x[1][0]); double r5 = (W4[5]*x[1][0]); double r6 = (W4[6]*x[1][0]); double r7 = (W4[7]*x[1][0]); double r8 = (W4[8]*x[1][0]); double r9 = (W4[9]*x[1][0]); double r10 = (W4[10]*x[1][0]); double r11 = (W4[11]*x[1][0]); double r12 = (W4[12]*x[1][0]); double r13 = (W4[13]*x[1][0]); double r14 = (W4[14]*x[1][0]); double r15 = (W4[15]*x[1][0]); double r16 = (W4[16]*x[1][0]); double r17 = (W4[17]*x[1][0]); tm_lane t0 = (x[1][0])*D4[0]; tm_lane t1 = (x[1][0])*D4[1]; tm_lane t2 = (x[1][0])*D4[2]; tm_lane t3 = (x[1][0])*D4[3]; tm_lane t4 = (x[1][0])*D4[4]; tm_lane t5 = (x[1][0])*D4[5]; tm_lane t6 = (x[1][0])*D4[6]; tm_lane t7 = (x[1][0])*D4[7]; tm_lane t8 = (x[1][0])*D4[8]; tm_lane t9 = (x[1][0])*D4[9]; tm_lane t10 = (x[1][0])*D4[10]; tm_lane t11 = (x[1][0])*D4[11]; tm_lane t12 = (x[1][0])*D4[12]; tm_lane t13 = (x[1][0])*D4[13]; tm_lane t14 = (x[1][0])*D4[14]; tm_lane t15 = (x[1][0])*D4[15]; tm_lane t16 = (x[1][0])*D4[16]; tm_lane t17 = (x[1][0])*D4[17]; W4[0] = r0; W4[1] = r1; W4[2] = r2; W4[3] = r3; W4[4] = r4; W4[5] = r5; W4[6] = r6; W4[7] = r7; W4[8] = r8; W4[9] = r9; W4[10] = r10; W4[11] = r11; W4[12] = r12; W4[13] = r13; W4[14] = r14; W4[15] = r15; W4[16] = r16; W4[17] = r17; D4[0] = t0; D4[1] = t1; D4[2] = t2; D4[3] = t3; D4[4] = t4; D4[5] = t5; D4[6] = t6; D4[7] = t7; D4[8] = t8; D4[9] = t9; D4[10] = t10; D4[11] = t11; D4[12] = t12; D4[13] = t13; D4[14] = t14; D4[15] = t15; D4[16] = t16; D4[17] = t17; }
  { double r0 = (W2[0]-W4[0]); double r1 = (W2[1]-W4[1]); double r2 = (W2[2]-W4[2]); double r3 = (W2[3]-W4[3]); double r4 = (W2[4]-W4[4]); double r5 = (W2[5]-W4[5]); double r6 = (W2[6]-W4[6]); double r7 = (W2[7]-W4[7]); double r8 = (W2[8]-W4[8]); double r9 = (W2[9]-W4[9]); double r10 = (W2[10]-W4[10]); double r11 = (W2[11]-W4[11]); double r12 = (W2[12]-W4[12]); double r13 = (W2[13]-W4[13]); double r14 = (W2[14]-W4[14]); double r15 = (W2[15]-W4[15]); double r16 = (W2[16]-W4[16]); double r17 = (W2[17]-W4[17]); tm_lane t0 = D2[0] - D4[0]; tm_lane t1 = D2[1] - D4[1]; tm_lane t2 = D2[2] - D4[2]; tm_lane t3 = D2[3] - D4[3]; tm_lane t4 = D2[4] - D4[4]; tm_lane t5 = D2[5] - D4[5]; tm_lane t6 = D2[6] - D4[6]; tm_lane t7 = D2[7] - D4[7]; tm_lane t8 = D2[8] - D4[8]; tm_lane t9 = D2[9] - D4[9]; tm_lane t10 = D2[10] - D4[10]; tm_lane t11 = D2[11] - D4[11]; tm_lane t12 = D2[12] - D4[12]; tm_lane t13 = D2[13] - D4[13]; tm_lane t14 = D2[14] - D4[14]; tm_lane t15 = D2[15] - D4[15]; tm_lane t16 = D2[16] - D4[16]; tm_lane t17 = D2[17] - D4[17]; W2[0] = r0; W2[1] = r1; W2[2] = r2; W2[3] = r3; W2[4] = r4; W2[5] = r5; W2[6] = r6; W2[7] = r7; W2[8] = r8; W2[9] = r9; W2[10] = r10; W2[11] = r11; W2[12] = r12; W2[13] = r13; W2[14] = r14; W2[15] = r15; W2[16] = r16; W2[17] = r17; D2[0] = t0; D2[1] = t1; D2[2] = t2; D2[3] = t3; D2[4] = t4; D2[5] = t5; D2[6] = t6; D2[7] = t7; D2[8] = t8; D2[9] = t9; D2[10] = t10; D2[11] = t11; D2[12] = t12; D2[13] = t13; D2[14] = t14; D2[15] = t15; D2[16] = t16; D2[17] = t17; }
  y[0][18] = W2[0];
  dy[0][18] = D2[0];
  y[0][19] = W2[1];
  dy[0][19] = D2[1];
  y[0][20] = W2[2];
  dy[0][20] = D2[2];
  y[0][21] = W2[3];
  dy[0][21] = D2[3];
  y[0][22] = W2[4];
  dy[0][22] = D2[4];
  y[0][23] = W2[5];
  dy[0][23] = D2[5];
  y[0][24] = W2[6];
  dy[0][24] = D2[6];
  y[0][25] = W2[7];
  dy[0][25] = D2[7];
  y[0][26] = W2[8];
  dy[0][26] = D2[8];
  y[0][27] = W2[9];
  dy[0][27] = D2[9];
  y[0][28] = W2[10];
  dy[0][28] = D2[10];
  y[0][29] = W2[11];
  dy[0][29] = D2[11];
  y[0][30] = W2[12];
  dy[0][30] = D2[12];
  y[0][31] = W2[13];
  dy[0][31] = D2[13];
  y[0][32] = W2[14];
  dy[0][32] = D2[14];
  y[0][33] = W2[15];
  dy[0][33] = D2[15];
  y[0][34] = W2[16];
  dy[0][34] = D2[16];
  y[0][35] = W2[17];
  dy[0][35] = D2[17];
  y[0][36] = W8[0];
  dy[0][36] = D8[0];
  y[0][37] = W8[1];
  dy[0][37] = D8[1];
  y[0][38] = W8[2];
  dy[0][38] = D8[2];
  y[0][39] = W8[3];
  dy[0][39] = D8[3];
  y[0][40] = W8[4];
  dy[0][40] = D8[4];
  y[0][41] = W8[5];
  dy[0][41] = D8[5];
  y[0][42] = W8[6];
  dy[0][42] = D8[6];
  y[0][43] = W8[7];
  dy[0][43] = D8[7];
  y[0][44] = W8[8];
  dy[0][44] = D8[8];
  y[0][45] = W8[9];
  dy[0][45] = D8[9];
  y[0][46] = W8[10];
  dy[0][46] = D8[10];
  y[0][47] = W8[11];
  dy[0][47] = D8[11];
  y[0][48] = W8[12];
  dy[0][48] = D8[12];
  y[0][49] = W8[13];
  dy[0][49] = D8[13];
  y[0][50] = W8[14];
  dy[0][50] = D8[14];
  y[0][51] = W8[15];
  dy[0][51] = D8[15];
  y[0][52] = W8[16];
  dy[0][52] = D8[16];
  y[0][53] = W8[17];
  dy[0][53] = D8[17];
  W3[0] = 1.0;
  { double r0 = x[0][54]; W6[0] = r0; }
  { double r0 = (1.0+W6[0]); W3[0] = r0; }
  y[0][54] = W3[0];
}
static void tm_dual5_wheel_rail_spatial_contact_outputs(const double* const* x, const tm_lane* const* dx, double* const* y, tm_lane* const* dy) {
  double w0, w1, w2, w3, w4, w5, w6, w7, w8, w9, w10, w11, w12, w13, w14, w15, w16, w17, w18, w19, w20;
  tm_lane d0, d1, d2, d3, d4, d5, d6, d7, d8, d9, d10, d11, d12, d13, d14, d15, d16, d17, d18, d19, d20;
  w0 = x[3][0];
  d0 = dx[3][0];
  { double r = (1./w0); tm_lane t = (-r*r)*d0; w1 = r; d1 = t; }
  w2 = 1.5;
  { double r = pow(w1,w2); tm_lane t = (w1 != 0.0 ? w2*r/w1 : w2*pow(w1,w2-1.0))*d1; w1 = r; d1 = t; }
  w3 = 0.0;
  w4 = x[1][0];
  d4 = dx[1][0];
  w5 = x[2][0];
  d5 = dx[2][0];
  { double r = cos(w5); tm_lane t = (-sin(w5))*d5; w6 = r; d6 = t; }
  { double r = (w4*w6); tm_lane t = (w6)*d4 + (w4)*d6; w4 = r; d4 = t; }
  { double r = fmax(w3,w4); tm_lane t = (w3 >= w4 ? tm_lane_zero : d4); w3 = r; d3 = t; }
  { double r = pow(w3,w2); tm_lane t = (w3 != 0.0 ? w2*r/w3 : w2*pow(w3,w2-1.0))*d3; w2 = r; d2 = t; }
  { double r = (w1*w2); tm_lane t = (w2)*d1 + (w1)*d2; w4 = r; d4 = t; }
  y[0][0] = w4;
  dy[0][0] = d4;
  w7 = x[15][0];
  d7 = dx[15][0];
  w8 = x[10][0];
  d8 = dx[10][0];
  { double r = (w7*w8); tm_lane t = (w8)*d7 + (w7)*d8; w9 = r; d9 = t; }
  w10 = x[4][0];
  d10 = dx[4][0];
  { double r = (w9*w10); tm_lane t = (w10)*d9 + (w9)*d10; w9 = r; d9 = t; }
  { double r = (w9*w3); tm_lane t = (w3)*d9 + (w9)*d3; w9 = r; d9 = t; }
  w11 = 1e-06;
  { double r = (w7*w7); tm_lane t = (2.*w7)*d7; w12 = r; d12 = t; }
  w13 = x[11][0];
  d13 = dx[11][0];
  w14 = x[5][0];
  d14 = dx[5][0];
  { double r = (w14*w6); tm_lane t = (w6)*d14 + (w14)*d6; w14 = r; d14 = t; }
  w15 = x[0][0];
  w16 = x[6][0];
  d16 = dx[6][0];
  { double r = (w15*w16); tm_lane t = (w15)*d16; w16 = r; d16 = t; }
  { double r = sin(w5); tm_lane t = cos(w5)*d5; w5 = r; d5 = t; }
  { double r = (w16*w5); tm_lane t = (w5)*d16 + (w16)*d5; w16 = r; d16 = t; }
  { double r = (w14+w16); tm_lane t = d14 + d16; w14 = r; d14 = t; }
  { double r = (w13*w14); tm_lane t = (w14)*d13 + (w13)*d14; w13 = r; d13 = t; }
  { double r = (w13*w3); tm_lane t = (w3)*d13 + (w13)*d3; w13 = r; d13 = t; }
  w16 = x[9][0];
  d16 = dx[9][0];
  { double r = (w0*w16); tm_lane t = (w16)*d0 + (w0)*d16; w17 = r; d17 = t; }
  { double r = (w13/w17); tm_lane t = (d13 - r*d17)/w17; w13 = r; d13 = t; }
  w18 = x[12][0];
  d18 = dx[12][0];
  { double r = (w18*w1); tm_lane t = (w1)*d18 + (w18)*d1; w18 = r; d18 = t; }
  { double r = (w18*w2); tm_lane t = (w2)*d18 + (w18)*d2; w18 = r; d18 = t; }
  w19 = x[7][0];
  d19 = dx[7][0];
  { double r = (w19*w6); tm_lane t = (w6)*d19 + (w19)*d6; w19 = r; d19 = t; }
  w20 = x[8][0];
  d20 = dx[8][0];
  { double r = (w15*w20); tm_lane t = (w15)*d20; w20 = r; d20 = t; }
  { double r = (w20*w5); tm_lane t = (w5)*d20 + (w20)*d5; w20 = r; d20 = t; }
  { double r = (w19-w20); tm_lane t = d19 - d20; w19 = r; d19 = t; }
  { double r = (w18*w19); tm_lane t = (w19)*d18 + (w18)*d19; w18 = r; d18 = t; }
  { double r = (w18/w16); tm_lane t = (d18 - r*d16)/w16; w18 = r; d18 = t; }
  { double r = (w13+w18); tm_lane t = d13 + d18; w13 = r; d13 = t; }
  { double r = (w13*w13); tm_lane t = (2.*w13)*d13; w18 = r; d18 = t; }
  { double r = (w12*w18); tm_lane t = (w18)*d12 + (w12)*d18; w18 = r; d18 = t; }
  { double r = (w11+w18); tm_lane t = d18; w18 = r; d18 = t; }
  { double r = (w8*w8); tm_lane t = (2.*w8)*d8; w8 = r; d8 = t; }
  { double r = (w12*w8); tm_lane t = (w8)*d12 + (w12)*d8; w12 = r; d12 = t; }
  { double r = (w10*w10); tm_lane t = (2.*w10)*d10; w8 = r; d8 = t; }
  { double r = (w12*w8); tm_lane t = (w8)*d12 + (w12)*d8; w12 = r; d12 = t; }
  { double r = (w3*w3); tm_lane t = (2.*w3)*d3; w3 = r; d3 = t; }
  { double r = (w12*w3); tm_lane t = (w3)*d12 + (w12)*d3; w12 = r; d12 = t; }
  { double r = (w0*w0); tm_lane t = (2.*w0)*d0; w0 = r; d0 = t; }
  { double r = (w16*w16); tm_lane t = (2.*w16)*d16; w3 = r; d3 = t; }
  { double r = (w0*w3); tm_lane t = (w3)*d0 + (w0)*d3; w0 = r; d0 = t; }
  { double r = (w12/w0); tm_lane t = (d12 - r*d0)/w0; w12 = r; d12 = t; }
  { double r = (w18+w12); tm_lane t = d18 + d12; w18 = r; d18 = t; }
  { double r = sqrt(w18); tm_lane t = d18/(2.*r); w12 = r; d12 = t; }
  w0 = x[14][0];
  d0 = dx[14][0];
  { double r = (w0*w1); tm_lane t = (w1)*d0 + (w0)*d1; w0 = r; d0 = t; }
  { double r = (w0*w2); tm_lane t = (w2)*d0 + (w0)*d2; w0 = r; d0 = t; }
  { double r = (w11+w0); tm_lane t = d0; w11 = r; d11 = t; }
  { double r = (w12/w11); tm_lane t = (d12 - r*d11)/w11; w0 = r; d0 = t; }
  w3 = 3.0;
  w0 = (w0<w3);
  w3 = 1.0;
  w8 = (-0.3333333333333333);
  { double r = (w8*w12); tm_lane t = (w8)*d12; w8 = r; d8 = t; }
  { double r = (w8/w11); tm_lane t = (d8 - r*d11)/w11; w8 = r; d8 = t; }
  { double r = (w3+w8); tm_lane t = d8; w3 = r; d3 = t; }
  w8 = 0.037037037037037035;
  { double r = (w8*w18); tm_lane t = (w8)*d18; w8 = r; d8 = t; }
  { double r = (w11*w11); tm_lane t = (2.*w11)*d11; w18 = r; d18 = t; }
  { double r = (w8/w18); tm_lane t = (d8 - r*d18)/w18; w8 = r; d8 = t; }
  { double r = (w3+w8); tm_lane t = d3 + d8; w3 = r; d3 = t; }
  { double r = (w0?w3:0); tm_lane t = (w0 ? d3 : tm_lane_zero); w3 = r; d3 = t; }
  w0 = (!w0);
  { double r = (w11/w12); tm_lane t = (d11 - r*d12)/w12; w11 = r; d11 = t; }
  { double r = (w0?w11:0); tm_lane t = (w0 ? d11 : tm_lane_zero); w0 = r; d0 = t; }
  { double r = (w3+w0); tm_lane t = d3 + d0; w3 = r; d3 = t; }
  { double r = (w9*w3); tm_lane t = (w3)*d9 + (w9)*d3; w9 = r; d9 = t; }
  { double r = (w9/w17); tm_lane t = (d9 - r*d17)/w17; w9 = r; d9 = t; }
  { double r = (-w9); tm_lane t = -d9; w9 = r; d9 = t; }
  w9 = x[13][0];
  { double r = (w4*w6); tm_lane t = (w6)*d4 + (w4)*d6; w4 = r; d4 = t; }
  { double r = (w7*w15); tm_lane t = (w15)*d7; w17 = r; d17 = t; }
  { double r = (w17*w13); tm_lane t = (w13)*d17 + (w17)*d13; w17 = r; d17 = t; }
  { double r = (w17*w3); tm_lane t = (w3)*d17 + (w17)*d3; w17 = r; d17 = t; }
  { double r = (w17*w5); tm_lane t = (w5)*d17 + (w17)*d5; w17 = r; d17 = t; }
  { double r = (w4-w17); tm_lane t = d4 - d17; w0 = r; d0 = t; }
  { double r = (w9*w0); tm_lane t = (w9)*d0; w0 = r; d0 = t; }
  { double r = (w7*w13); tm_lane t = (w13)*d7 + (w7)*d13; w7 = r; d7 = t; }
  { double r = (w7*w3); tm_lane t = (w3)*d7 + (w7)*d3; w7 = r; d7 = t; }
  { double r = (w7*w6); tm_lane t = (w6)*d7 + (w7)*d6; w7 = r; d7 = t; }
  { double r = (w0+w7); tm_lane t = d0 + d7; w0 = r; d0 = t; }
  { double r = (w15*w1); tm_lane t = (w15)*d1; w15 = r; d15 = t; }
  { double r = (w15*w2); tm_lane t = (w2)*d15 + (w15)*d2; w15 = r; d15 = t; }
  { double r = (w15*w5); tm_lane t = (w5)*d15 + (w15)*d5; w15 = r; d15 = t; }
  { double r = (w0+w15); tm_lane t = d0 + d15; w0 = r; d0 = t; }
  { double r = (-w0); tm_lane t = -d0; w0 = r; d0 = t; }
  y[2][0] = w0;
  dy[2][0] = d0;
  { double r = (w7+w15); tm_lane t = d7 + d15; w7 = r; d7 = t; }
  { double r = (w9*w7); tm_lane t = (w9)*d7; w9 = r; d9 = t; }
  { double r = (w4-w9); tm_lane t = d4 - d9; w4 = r; d4 = t; }
  { double r = (w4-w17); tm_lane t = d4 - d17; w4 = r; d4 = t; }
  y[3][0] = w4;
  dy[3][0] = d4;
  { double r = (w10/w16); tm_lane t = (d10 - r*d16)/w16; w10 = r; d10 = t; }
  y[4][0] = w10;
  dy[4][0] = d10;
  { double r = (w14/w16); tm_lane t = (d14 - r*d16)/w16; w14 = r; d14 = t; }
  y[5][0] = w14;
  dy[5][0] = d14;
  { double r = (w19/w16); tm_lane t = (d19 - r*d16)/w16; w19 = r; d19 = t; }
  y[6][0] = w19;
  dy[6][0] = d19;
}
static void tm_dual6_wheel_rail_spatial_contact_outputs(const double* const* x, const tm_lane* const* dx, double* const* y, tm_lane* const* dy) {
  double w0, w1, w2, w3, w4, w5, w6, w7, w8, w9, w10, w11, w12, w13, w14, w15, w16, w17, w18, w19, w20;
  tm_lane d0, d1, d2, d3, d4, d5, d6, d7, d8, d9, d10, d11, d12, d13, d14, d15, d16, d17, d18, d19, d20;
  w0 = x[3][0];
  d0 = dx[3][0];
  { double r = (1./w0); tm_lane t = (-r*r)*d0; w1 = r; d1 = t; }
  w2 = 1.5;
  { double r = pow(w1,w2); tm_lane t = (w1 != 0.0 ? w2*r/w1 : w2*pow(w1,w2-1.0))*d1; w1 = r; d1 = t; }
  w3 = 0.0;
  w4 = x[1][0];
  d4 = dx[1][0];
  w5 = x[2][0];
  d5 = dx[2][0];
  { double r = cos(w5); tm_lane t = (-sin(w5))*d5; w6 = r; d6 = t; }
  { double r = (w4*w6); tm_lane t = (w6)*d4 + (w4)*d6; w4 = r; d4 = t; }
  { double r = fmax(w3,w4); tm_lane t = (w3 >= w4 ? tm_lane_zero : d4); w3 = r; d3 = t; }
  { double r = pow(w3,w2); tm_lane t = (w3 != 0.0 ? w2*r/w3 : w2*pow(w3,w2-1.0))*d3; w2 = r; d2 = t; }
  { double r = (w1*w2); tm_lane t = (w2)*d1 + (w1)*d2; w4 = r; d4 = t; }
  y[0][0] = w4;
  dy[0][0] = d4;
  w7 = x[15][0];
  d7 = dx[15][0];
  w8 = x[10][0];
  d8 = dx[10][0];
  { double r = (w7*w8); tm_lane t = (w8)*d7 + (w7)*d8; w9 = r; d9 = t; }
  w10 = x[4][0];
  d10 = dx[4][0];
  { double r = (w9*w10); tm_lane t = (w10)*d9 + (w9)*d10; w9 = r; d9 = t; }
  { double r = (w9*w3); tm_lane t = (w3)*d9 + (w9)*d3; w9 = r; d9 = t; }
  w11 = 1e-06;
  { double r = (w7*w7); tm_lane t = (2.*w7)*d7; w12 = r; d12 = t; }
  w13 = x[11][0];
  d13 = dx[11][0];
  w14 = x[5][0];
  d14 = dx[5][0];
  { double r = (w14*w6); tm_lane t = (w6)*d14 + (w14)*d6; w14 = r; d14 = t; }
  w15 = x[0][0];
  w16 = x[6][0];
  d16 = dx[6][0];
  { double r = (w15*w16); tm_lane t = (w15)*d16; w16 = r; d16 = t; }
  { double r = sin(w5); tm_lane t = cos(w5)*d5; w5 = r; d5 = t; }
  { double r = (w16*w5); tm_lane t = (w5)*d16 + (w16)*d5; w16 = r; d16 = t; }
  { double r = (w14+w16); tm_lane t = d14 + d16; w14 = r; d14 = t; }
  { double r = (w13*w14); tm_lane t = (w14)*d13 + (w13)*d14; w13 = r; d13 = t; }
  { double r = (w13*w3); tm_lane t = (w3)*d13 + (w13)*d3; w13 = r; d13 = t; }
  w16 = x[9][0];
  d16 = dx[9][0];
  { double r = (w0*w16); tm_lane t = (w16)*d0 + (w0)*d16; w17 = r; d17 = t; }
  { double r = (w13/w17); tm_lane t = (d13 - r*d17)/w17; w13 = r; d13 = t; }
  w18 = x[12][0];
  d18 = dx[12][0];
  { double r = (w18*w1); tm_lane t = (w1)*d18 + (w18)*d1; w18 = r; d18 = t; }
  { double r = (w18*w2); tm_lane t = (w2)*d18 + (w18)*d2; w18 = r; d18 = t; }
  w19 = x[7][0];
  d19 = dx[7][0];
  { double r = (w19*w6); tm_lane t = (w6)*d19 + (w19)*d6; w19 = r; d19 = t; }
  w20 = x[8][0];
  d20 = dx[8][0];
  { double r = (w15*w20); tm_lane t = (w15)*d20; w20 = r; d20 = t; }
  { double r = (w20*w5); tm_lane t = (w5)*d20 + (w20)*d5; w20 = r; d20 = t; }
  { double r = (w19-w20); tm_lane t = d19 - d20; w19 = r; d19 = t; }
  { double r = (w18*w19); tm_lane t = (w19)*d18 + (w18)*d19; w18 = r; d18 = t; }
  { double r = (w18/w16); tm_lane t = (d18 - r*d16)/w16; w18 = r; d18 = t; }
  { double r = (w13+w18); tm_lane t = d13 + d18; w13 = r; d13 = t; }
  { double r = (w13*w13); tm_lane t = (2.*w13)*d13; w18 = r; d18 = t; }
  { double r = (w12*w18); tm_lane t = (w18)*d12 + (w12)*d18; w18 = r; d18 = t; }
  { double r = (w11+w18); tm_lane t = d18; w18 = r; d18 = t; }
  { double r = (w8*w8); tm_lane t = (2.*w8)*d8; w8 = r; d8 = t; }
  { double r = (w12*w8); tm_lane t = (w8)*d12 + (w12)*d8; w12 = r; d12 = t; }
  { double r = (w10*w10); tm_lane t = (2.*w10)*d10; w8 = r; d8 = t; }
  { double r = (w12*w8); tm_lane t = (w8)*d12 + (w12)*d8; w12 = r; d12 = t; }
  { double r = (w3*w3); tm_lane t = (2.*w3)*d3; w3 = r; d3 = t; }
  { double r = (w12*w3); tm_lane t = (w3)*d12 + (w12)*d3; w12 = r; d12 = t; }
  { double r = (w0*w0); tm_lane t = (2.*w0)*d0; w0 = r; d0 = t; }
  { double r = (w16*w16); tm_lane t = (2.*w16)*d16; w3 = r; d3 = t; }
  { double r = (w0*w3); tm_lane t = (w3)*d0 + (w0)*d3; w0 = r; d0 = t; }
  { double r = (w12/w0); tm_lane t = (d12 - r*d0)/w0; w12 = r; d12 = t; }
  { double r = (w18+w12); tm_lane t = d18 + d12; w18 = r; d18 = t; }
  { double r = sqrt(w18); tm_lane t = d18/(2.*r); w12 = r; d12 = t; }
  w0 = x[14][0];
  d0 = dx[14][0];
  { double r = (w0*w1); tm_lane t = (w1)*d0 + (w0)*d1; w0 = r; d0 = t; }
  { double r = (w0*w2); tm_lane t = (w2)*d0 + (w0)*d2; w0 = r; d0 = t; }
  { double r = (w11+w0); tm_lane t = d0; w11 = r; d11 = t; }
  { double r = (w12/w11); tm_lane t = (d12 - r*d11)/w11; w0 = r; d0 = t; }
  w3 = 3.0;
  w0 = (w0<w3);
  w3 = 1.0;
  w8 = (-0.3333333333333333);
  { double r = (w8*w12); tm_lane t = (w8)*d12; w8 = r; d8 = t; }
  { double r = (w8/w11); tm_lane t = (d8 - r*d11)/w11; w8 = r; d8 = t; }
  { double r = (w3+w8); tm_lane t = d8; w3 = r; d3 = t; }
  w8 = 0.037037037037037035;
  { double r = (w8*w18); tm_lane t = (w8)*d18; w8 = r; d8 = t; }
  { double r = (w11*w11); tm_lane t = (2.*w11)*d11; w18 = r; d18 = t; }
  { double r = (w8/w18); tm_lane t = (d8 - r*d18)/w18; w8 = r; d8 = t; }
  { double r = (w3+w8); tm_lane t = d3 + d8; w3 = r; d3 = t; }
  { double r = (w0?w3:0); tm_lane t = (w0 ? d3 : tm_lane_zero); w3 = r; d3 = t; }
  w0 = (!w0);
  { double r = (w11/w12); tm_lane t = (d11 - r*d12)/w12; w11 = r; d11 = t; }
  { double r = (w0?w11:0); tm_lane t = (w0 ? d11 : tm_lane_zero); w0 = r; d0 = t; }
  { double r = (w3+w0); tm_lane t = d3 + d0; w3 = r; d3 = t; }
  { double r = (w9*w3); tm_lane t = (w3)*d9 + (w9)*d3; w9 = r; d9 = t; }
  { double r = (w9/w17); tm_lane t = (d9 - r*d17)/w17; w9 = r; d9 = t; }
  { double r = (-w9); tm_lane t = -d9; w9 = r; d9 = t; }
  w9 = x[13][0];
  { double r = (w4*w6); tm_lane t = (w6)*d4 + (w4)*d6; w4 = r; d4 = t; }
  { double r = (w7*w15); tm_lane t = (w15)*d7; w17 = r; d17 = t; }
  { double r = (w17*w13); tm_lane t = (w13)*d17 + (w17)*d13; w17 = r; d17 = t; }
  { double r = (w17*w3); tm_lane t = (w3)*d17 + (w17)*d3; w17 = r; d17 = t; }
  { double r = (w17*w5); tm_lane t = (w5)*d17 + (w17)*d5; w17 = r; d17 = t; }
  { double r = (w4-w17); tm_lane t = d4 - d17; w0 = r; d0 = t; }
  { double r = (w9*w0); tm_lane t = (w9)*d0; w0 = r; d0 = t; }
  { double r = (w7*w13); tm_lane t = (w13)*d7 + (w7)*d13; w7 = r; d7 = t; }
  { double r = (w7*w3); tm_lane t = (w3)*d7 + (w7)*d3; w7 = r; d7 = t; }
  { double r = (w7*w6); tm_lane t = (w6)*d7 + (w7)*d6; w7 = r; d7 = t; }
  { double r = (w0+w7); tm_lane t = d0 + d7; w0 = r; d0 = t; }
  { double r = (w15*w1); tm_lane t = (w15)*d1; w15 = r; d15 = t; }
  { double r = (w15*w2); tm_lane t = (w2)*d15 + (w15)*d2; w15 = r; d15 = t; }
  { double r = (w15*w5); tm_lane t = (w5)*d15 + (w15)*d5; w15 = r; d15 = t; }
  { double r = (w0+w15); tm_lane t = d0 + d15; w0 = r; d0 = t; }
  { double r = (-w0); tm_lane t = -d0; w0 = r; d0 = t; }
  y[2][0] = w0;
  dy[2][0] = d0;
  { double r = (w7+w15); tm_lane t = d7 + d15; w7 = r; d7 = t; }
  { double r = (w9*w7); tm_lane t = (w9)*d7; w9 = r; d9 = t; }
  { double r = (w4-w9); tm_lane t = d4 - d9; w4 = r; d4 = t; }
  { double r = (w4-w17); tm_lane t = d4 - d17; w4 = r; d4 = t; }
  y[3][0] = w4;
  dy[3][0] = d4;
  { double r = (w10/w16); tm_lane t = (d10 - r*d16)/w16; w10 = r; d10 = t; }
  { double r = (w14/w16); tm_lane t = (d14 - r*d16)/w16; w14 = r; d14 = t; }
  { double r = (w19/w16); tm_lane t = (d19 - r*d16)/w16; w19 = r; d19 = t; }
}
static void tm_dual5_outputs(const double* const* x, const tm_lane* const* dx, double* const* y, tm_lane* const* dy) {
  double W0[1];
  double W3[1];
  double W4[1];
  double W5[1];
  double W6[1];
  double W8[1];
  double W9[1];
  double W10[1];
  double W11[1];
  double W12[1];
  double W13[1];
  double W14[1];
  double W15[1];
  double W16[1];
  double W17[1];
  double W18[1];
  double W19[1];
  double W20[1];
  double W22[1];
  double W23[1];
  double W24[1];
  double W25[1];
  double W26[1];
  double W27[1];
  double W28[1];
  double W29[1];
  double W30[1];
  double W31[1];
  double W32[1];
  double W33[1];
  double W34[1];
  double W35[1];
  double W36[1];
  double W37[1];
  double W38[1];
  double W39[1];
  double W40[1];
  double W41[1];
  double W42[1];
  double W43[1];
  double W44[1];
  double W45[1];
  double W46[1];
  double W47[1];
  double W48[1];
  double W49[1];
  double W50[1];
  double W51[1];
  double W52[1];
  double W53[1];
  double W54[1];
  double W55[1];
  double W56[1];
  double W57[1];
  double W58[1];
  double W59[1];
  double W60[1];
  double W61[1];
  double W62[1];
  double W63[1];
  double W64[1];
  double W65[1];
  double W66[1];
  double W67[1];
  double W68[1];
  double W69[1];
  double W70[1];
  double W71[1];
  double W72[1];
  double W73[1];
  double W74[1];
  double W75[1];
  double W76[1];
  double W77[1];
  double W78[1];
  double W79[1];
  tm_lane D0[1];
  tm_lane D3[1];
  tm_lane D4[1];
  tm_lane D5[1];
  tm_lane D6[1];
  tm_lane D8[1];
  tm_lane D9[1];
  tm_lane D10[1];
  tm_lane D11[1];
  tm_lane D12[1];
  tm_lane D13[1];
  tm_lane D14[1];
  tm_lane D15[1];
  tm_lane D16[1];
  tm_lane D17[1];
  tm_lane D18[1];
  tm_lane D19[1];
  tm_lane D20[1];
  tm_lane D22[1];
  tm_lane D23[1];
  tm_lane D24[1];
  tm_lane D25[1];
  tm_lane D26[1];
  tm_lane D27[1];
  tm_lane D28[1];
  tm_lane D29[1];
  tm_lane D30[1];
  tm_lane D31[1];
  tm_lane D32[1];
  tm_lane D33[1];
  tm_lane D34[1];
  tm_lane D35[1];
  tm_lane D36[1];
  tm_lane D37[1];
  tm_lane D38[1];
  tm_lane D39[1];
  tm_lane D40[1];
  tm_lane D41[1];
  tm_lane D42[1];
  tm_lane D43[1];
  tm_lane D44[1];
  tm_lane D45[1];
  tm_lane D46[1];
  tm_lane D47[1];
  tm_lane D48[1];
  tm_lane D49[1];
  tm_lane D50[1];
  tm_lane D51[1];
  tm_lane D52[1];
  tm_lane D53[1];
  tm_lane D54[1];
  tm_lane D55[1];
  tm_lane D56[1];
  tm_lane D57[1];
  tm_lane D58[1];
  tm_lane D59[1];
  tm_lane D60[1];
  tm_lane D61[1];
  tm_lane D62[1];
  tm_lane D63[1];
  tm_lane D64[1];
  tm_lane D65[1];
  tm_lane D66[1];
  tm_lane D67[1];
  tm_lane D68[1];
  tm_lane D69[1];
  tm_lane D70[1];
  tm_lane D71[1];
  tm_lane D72[1];
  tm_lane D73[1];
  tm_lane D74[1];
  tm_lane D75[1];
  tm_lane D76[1];
  tm_lane D77[1];
  tm_lane D78[1];
  tm_lane D79[1];
  W0[0] = 1.0;
  W3[0] = 33.0;
  W4[0] = 34.0;
  W5[0] = 239.0;
  W6[0] = 0.0;
  { double r0 = x[0][7]; tm_lane t0 = dx[0][7]; W8[0] = r0; D8[0] = t0; }
  W9[0] = (-0.012);
  { double r0 = (W8[0]-(-0.012)); tm_lane t0 = D8[0]; W9[0] = r0; D9[0] = t0; }
  W10[0] = 0.0001;
  { double r0 = (W9[0]/0.0001); tm_lane t0 = D9[0]/0.0001; W9[0] = r0; D9[0] = t0; }
  { double r0 = floor(W9[0]); W10[0] = r0; }
  { double r0 = fmax(0.0,W10[0]); W6[0] = r0; }
  { double r0 = fmin(239.0,W6[0]); W5[0] = r0; }
  { double r0 = (34.0*W5[0]); W4[0] = r0; }
  { double r0 = (33.0+W4[0]); W3[0] = r0; }
  { double r0 = (((casadi_int)W3[0]) >= 0 && ((casadi_int)W3[0]) < 8194 ? (x[3] + 36)[((casadi_int)W3[0])] : NAN); W4[0] = r0; }
  { double r0 = (W9[0]-W5[0]); tm_lane t0 = D9[0]; W9[0] = r0; D9[0] = t0; }
  W3[0] = 33.0;
  W6[0] = 34.0;
  W10[0] = 1.0;
  { double r0 = (1.0+W5[0]); W10[0] = r0; }
  { double r0 = (34.0*W10[0]); W6[0] = r0; }
  { double r0 = (33.0+W6[0]); W3[0] = r0; }
  { double r0 = (((casadi_int)W3[0]) >= 0 && ((casadi_int)W3[0]) < 8194 ? (x[3] + 36)[((casadi_int)W3[0])] : NAN); W6[0] = r0; }
  { double r0 = (W6[0]-W4[0]); W6[0] = r0; }
  { double r0 = (W9[0]*W6[0]); tm_lane t0 = (W6[0])*D9[0]; W6[0] = r0; D6[0] = t0; }
  { double r0 = (W4[0]+W6[0]); tm_lane t0 = D6[0]; W4[0] = r0; D4[0] = t0; }
  W6[0] = 34.0;
  { double r0 = (34.0*W5[0]); W6[0] = r0; }
  { double r0 = (((casadi_int)W6[0]) >= 0 && ((casadi_int)W6[0]) < 8194 ? (x[3] + 36)[((casadi_int)W6[0])] : NAN); W3[0] = r0; }
  W6[0] = 34.0;
  W10[0] = 1.0;
  { double r0 = (1.0+W5[0]); W10[0] = r0; }
  { double r0 = (34.0*W10[0]); W6[0] = r0; }
  { double r0 = (((casadi_int)W6[0]) >= 0 && ((casadi_int)W6[0]) < 8194 ? (x[3] + 36)[((casadi_int)W6[0])] : NAN); W10[0] = r0; }
  { double r0 = (W10[0]-W3[0]); W10[0] = r0; }
  { double r0 = (W9[0]*W10[0]); tm_lane t0 = (W10[0])*D9[0]; W10[0] = r0; D10[0] = t0; }
  { double r0 = (W3[0]+W10[0]); tm_lane t0 = D10[0]; W3[0] = r0; D3[0] = t0; }
  { double r0 = (W4[0]-W3[0]); tm_lane t0 = D4[0] - D3[0]; W3[0] = r0; D3[0] = t0; }
  { double r0 = x[0][8]; tm_lane t0 = dx[0][8]; W10[0] = r0; D10[0] = t0; }
  { double r0 = (W3[0]-W10[0]); tm_lane t0 = D3[0] - D10[0]; W3[0] = r0; D3[0] = t0; }
  { double r0 = x[0][9]; tm_lane t0 = dx[0][9]; W6[0] = r0; D6[0] = t0; }
  W11[0] = 32.0;
  W12[0] = 34.0;
  { double r0 = (34.0*W5[0]); W12[0] = r0; }
  { double r0 = (32.0+W12[0]); W11[0] = r0; }
  { double r0 = (((casadi_int)W11[0]) >= 0 && ((casadi_int)W11[0]) < 8194 ? (x[3] + 36)[((casadi_int)W11[0])] : NAN); W12[0] = r0; }
  W11[0] = 32.0;
  W13[0] = 34.0;
  W14[0] = 1.0;
  { double r0 = (1.0+W5[0]); W14[0] = r0; }
  { double r0 = (34.0*W14[0]); W13[0] = r0; }
  { double r0 = (32.0+W13[0]); W11[0] = r0; }
  { double r0 = (((casadi_int)W11[0]) >= 0 && ((casadi_int)W11[0]) < 8194 ? (x[3] + 36)[((casadi_int)W11[0])] : NAN); W13[0] = r0; }
  { double r0 = (W13[0]-W12[0]); W13[0] = r0; }
  { double r0 = (W9[0]*W13[0]); tm_lane t0 = (W13[0])*D9[0]; W13[0] = r0; D13[0] = t0; }
  { double r0 = (W12[0]+W13[0]); tm_lane t0 = D13[0]; W12[0] = r0; D12[0] = t0; }
  { double r0 = (W6[0]-W12[0]); tm_lane t0 = D6[0] - D12[0]; W12[0] = r0; D12[0] = t0; }
  W13[0] = 3.0;
  W11[0] = 34.0;
  { double r0 = (34.0*W5[0]); W11[0] = r0; }
  { double r0 = (3.0+W11[0]); W13[0] = r0; }
  { double r0 = (((casadi_int)W13[0]) >= 0 && ((casadi_int)W13[0]) < 8194 ? (x[3] + 36)[((casadi_int)W13[0])] : NAN); W11[0] = r0; }
  W13[0] = 3.0;
  W14[0] = 34.0;
  W15[0] = 1.0;
  { double r0 = (1.0+W5[0]); W15[0] = r0; }
  { double r0 = (34.0*W15[0]); W14[0] = r0; }
  { double r0 = (3.0+W14[0]); W13[0] = r0; }
  { double r0 = (((casadi_int)W13[0]) >= 0 && ((casadi_int)W13[0]) < 8194 ? (x[3] + 36)[((casadi_int)W13[0])] : NAN); W14[0] = r0; }
  { double r0 = (W14[0]-W11[0]); W14[0] = r0; }
  { double r0 = (W9[0]*W14[0]); tm_lane t0 = (W14[0])*D9[0]; W14[0] = r0; D14[0] = t0; }
  { double r0 = (W11[0]+W14[0]); tm_lane t0 = D14[0]; W11[0] = r0; D11[0] = t0; }
  { double r0 = (W11[0]-W8[0]); tm_lane t0 = D11[0] - D8[0]; W14[0] = r0; D14[0] = t0; }
  W13[0] = 1.0;
  W15[0] = 34.0;
  { double r0 = (34.0*W5[0]); W15[0] = r0; }
  { double r0 = (1.0+W15[0]); W13[0] = r0; }
  { double r0 = (((casadi_int)W13[0]) >= 0 && ((casadi_int)W13[0]) < 8194 ? (x[3] + 36)[((casadi_int)W13[0])] : NAN); W15[0] = r0; }
  W13[0] = 1.0;
  W16[0] = 34.0;
  W17[0] = 1.0;
  { double r0 = (1.0+W5[0]); W17[0] = r0; }
  { double r0 = (34.0*W17[0]); W16[0] = r0; }
  { double r0 = (1.0+W16[0]); W13[0] = r0; }
  { double r0 = (((casadi_int)W13[0]) >= 0 && ((casadi_int)W13[0]) < 8194 ? (x[3] + 36)[((casadi_int)W13[0])] : NAN); W16[0] = r0; }
  { double r0 = (W16[0]-W15[0]); W16[0] = r0; }
  { double r0 = (W9[0]*W16[0]); tm_lane t0 = (W16[0])*D9[0]; W16[0] = r0; D16[0] = t0; }
  { double r0 = (W15[0]+W16[0]); tm_lane t0 = D16[0]; W15[0] = r0; D15[0] = t0; }
  { double r0 = x[3][9]; tm_lane t0 = dx[3][9]; W16[0] = r0; D16[0] = t0; }
  { double r0 = (W15[0]+W16[0]); tm_lane t0 = D15[0] + D16[0]; W13[0] = r0; D13[0] = t0; }
  W17[0] = 2.0;
  W18[0] = 34.0;
  { double r0 = (34.0*W5[0]); W18[0] = r0; }
  { double r0 = (2.0+W18[0]); W17[0] = r0; }
  { double r0 = (((casadi_int)W17[0]) >= 0 && ((casadi_int)W17[0]) < 8194 ? (x[3] + 36)[((casadi_int)W17[0])] : NAN); W18[0] = r0; }
  W17[0] = 2.0;
  W19[0] = 34.0;
  W20[0] = 1.0;
  { double r0 = (1.0+W5[0]); W20[0] = r0; }
  { double r0 = (34.0*W20[0]); W19[0] = r0; }
  { double r0 = (2.0+W19[0]); W17[0] = r0; }
  { double r0 = (((casadi_int)W17[0]) >= 0 && ((casadi_int)W17[0]) < 8194 ? (x[3] + 36)[((casadi_int)W17[0])] : NAN); W19[0] = r0; }
  { double r0 = (W19[0]-W18[0]); W19[0] = r0; }
  { double r0 = (W9[0]*W19[0]); tm_lane t0 = (W19[0])*D9[0]; W19[0] = r0; D19[0] = t0; }
  { double r0 = (W18[0]+W19[0]); tm_lane t0 = D19[0]; W18[0] = r0; D18[0] = t0; }
  { double r0 = tan(W18[0]); tm_lane t0 = D18[0]/(cos(W18[0])*cos(W18[0])); W19[0] = r0; D19[0] = t0; }
  { double r0 = (W13[0]*W19[0]); tm_lane t0 = (W19[0])*D13[0] + (W13[0])*D19[0]; W19[0] = r0; D19[0] = t0; }
  { double r0 = (W14[0]-W19[0]); tm_lane t0 = D14[0] - D19[0]; W14[0] = r0; D14[0] = t0; }
  { double r0 = (W12[0]*W14[0]); tm_lane t0 = (W14[0])*D12[0] + (W12[0])*D14[0]; W14[0] = r0; D14[0] = t0; }
  { double r0 = (W3[0]-W14[0]); tm_lane t0 = D3[0] - D14[0]; W3[0] = r0; D3[0] = t0; }
  W14[0] = 4.0;
  W19[0] = 34.0;
  { double r0 = (34.0*W5[0]); W19[0] = r0; }
  { double r0 = (4.0+W19[0]); W14[0] = r0; }
  { double r0 = (((casadi_int)W14[0]) >= 0 && ((casadi_int)W14[0]) < 8194 ? (x[3] + 36)[((casadi_int)W14[0])] : NAN); W19[0] = r0; }
  W14[0] = 4.0;
  W17[0] = 34.0;
  W20[0] = 1.0;
  { double r0 = (1.0+W5[0]); W20[0] = r0; }
  { double r0 = (34.0*W20[0]); W17[0] = r0; }
  { double r0 = (4.0+W17[0]); W14[0] = r0; }
  { double r0 = (((casadi_int)W14[0]) >= 0 && ((casadi_int)W14[0]) < 8194 ? (x[3] + 36)[((casadi_int)W14[0])] : NAN); W17[0] = r0; }
  { double r0 = (W17[0]-W19[0]); W17[0] = r0; }
  { double r0 = (W9[0]*W17[0]); tm_lane t0 = (W17[0])*D9[0]; W17[0] = r0; D17[0] = t0; }
  { double r0 = (W19[0]+W17[0]); tm_lane t0 = D17[0]; W19[0] = r0; D19[0] = t0; }
  { double r0 = x[1][6]; tm_lane t0 = dx[1][6]; W17[0] = r0; D17[0] = t0; }
  { double r0 = x[3][10]; tm_lane t0 = dx[3][10]; W14[0] = r0; D14[0] = t0; }
  W20[0] = 1.0;
  { double r0 = (W13[0]/W16[0]); tm_lane t0 = (D13[0] - r0*D16[0])/W16[0]; W22[0] = r0; D22[0] = t0; }
  { double r0 = (1.0-W22[0]); tm_lane t0 = -D22[0]; W20[0] = r0; D20[0] = t0; }
  { double r0 = (W14[0]*W20[0]); tm_lane t0 = (W20[0])*D14[0] + (W14[0])*D20[0]; W20[0] = r0; D20[0] = t0; }
  { double r0 = (W17[0]+W20[0]); tm_lane t0 = D17[0] + D20[0]; W20[0] = r0; D20[0] = t0; }
  { double r0 = x[1][10]; tm_lane t0 = dx[1][10]; W22[0] = r0; D22[0] = t0; }
  { double r0 = (W16[0]+W15[0]); tm_lane t0 = D16[0] + D15[0]; W15[0] = r0; D15[0] = t0; }
  { double r0 = (W22[0]*W15[0]); tm_lane t0 = (W15[0])*D22[0] + (W22[0])*D15[0]; W23[0] = r0; D23[0] = t0; }
  { double r0 = (W20[0]-W23[0]); tm_lane t0 = D20[0] - D23[0]; W20[0] = r0; D20[0] = t0; }
  { double r0 = x[1][11]; tm_lane t0 = dx[1][11]; W23[0] = r0; D23[0] = t0; }
  { double r0 = (W11[0]-W8[0]); tm_lane t0 = D11[0] - D8[0]; W24[0] = r0; D24[0] = t0; }
  { double r0 = (W23[0]*W24[0]); tm_lane t0 = (W24[0])*D23[0] + (W23[0])*D24[0]; W25[0] = r0; D25[0] = t0; }
  { double r0 = (W20[0]-W25[0]); tm_lane t0 = D20[0] - D25[0]; W20[0] = r0; D20[0] = t0; }
  { double r0 = x[1][7]; tm_lane t0 = dx[1][7]; W25[0] = r0; D25[0] = t0; }
  { double r0 = x[1][9]; tm_lane t0 = dx[1][9]; W26[0] = r0; D26[0] = t0; }
  { double r0 = (W26[0]*W15[0]); tm_lane t0 = (W15[0])*D26[0] + (W26[0])*D15[0]; W15[0] = r0; D15[0] = t0; }
  { double r0 = (W25[0]+W15[0]); tm_lane t0 = D25[0] + D15[0]; W15[0] = r0; D15[0] = t0; }
  { double r0 = x[0][11]; tm_lane t0 = dx[0][11]; W27[0] = r0; D27[0] = t0; }
  { double r0 = (W14[0]*W27[0]); tm_lane t0 = (W27[0])*D14[0] + (W14[0])*D27[0]; W28[0] = r0; D28[0] = t0; }
  { double r0 = (W28[0]*W13[0]); tm_lane t0 = (W13[0])*D28[0] + (W28[0])*D13[0]; W28[0] = r0; D28[0] = t0; }
  { double r0 = (W28[0]/W16[0]); tm_lane t0 = (D28[0] - r0*D16[0])/W16[0]; W28[0] = r0; D28[0] = t0; }
  { double r0 = (W15[0]-W28[0]); tm_lane t0 = D15[0] - D28[0]; W15[0] = r0; D15[0] = t0; }
  { double r0 = x[1][8]; tm_lane t0 = dx[1][8]; W28[0] = r0; D28[0] = t0; }
  { double r0 = (W26[0]*W24[0]); tm_lane t0 = (W24[0])*D26[0] + (W26[0])*D24[0]; W24[0] = r0; D24[0] = t0; }
  { double r0 = (W28[0]+W24[0]); tm_lane t0 = D28[0] + D24[0]; W24[0] = r0; D24[0] = t0; }
  { double r0 = (W14[0]/W16[0]); tm_lane t0 = (D14[0] - r0*D16[0])/W16[0]; W29[0] = r0; D29[0] = t0; }
  { double r0 = (W22[0]+W29[0]); tm_lane t0 = D22[0] + D29[0]; W30[0] = r0; D30[0] = t0; }
  W31[0] = 5.0;
  W32[0] = 34.0;
  { double r0 = (34.0*W5[0]); W32[0] = r0; }
  { double r0 = (5.0+W32[0]); W31[0] = r0; }
  { double r0 = (((casadi_int)W31[0]) >= 0 && ((casadi_int)W31[0]) < 8194 ? (x[3] + 36)[((casadi_int)W31[0])] : NAN); W32[0] = r0; }
  W31[0] = 5.0;
  W33[0] = 34.0;
  W34[0] = 1.0;
  { double r0 = (1.0+W5[0]); W34[0] = r0; }
  { double r0 = (34.0*W34[0]); W33[0] = r0; }
  { double r0 = (5.0+W33[0]); W31[0] = r0; }
  { double r0 = (((casadi_int)W31[0]) >= 0 && ((casadi_int)W31[0]) < 8194 ? (x[3] + 36)[((casadi_int)W31[0])] : NAN); W33[0] = r0; }
  { double r0 = (W33[0]-W32[0]); W33[0] = r0; }
  { double r0 = (W9[0]*W33[0]); tm_lane t0 = (W33[0])*D9[0]; W33[0] = r0; D33[0] = t0; }
  { double r0 = (W32[0]+W33[0]); tm_lane t0 = D33[0]; W32[0] = r0; D32[0] = t0; }
  W33[0] = 6.0;
  W31[0] = 34.0;
  { double r0 = (34.0*W5[0]); W31[0] = r0; }
  { double r0 = (6.0+W31[0]); W33[0] = r0; }
  { double r0 = (((casadi_int)W33[0]) >= 0 && ((casadi_int)W33[0]) < 8194 ? (x[3] + 36)[((casadi_int)W33[0])] : NAN); W31[0] = r0; }
  W33[0] = 6.0;
  W34[0] = 34.0;
  W35[0] = 1.0;
  { double r0 = (1.0+W5[0]); W35[0] = r0; }
  { double r0 = (34.0*W35[0]); W34[0] = r0; }
  { double r0 = (6.0+W34[0]); W33[0] = r0; }
  { double r0 = (((casadi_int)W33[0]) >= 0 && ((casadi_int)W33[0]) < 8194 ? (x[3] + 36)[((casadi_int)W33[0])] : NAN); W34[0] = r0; }
  { double r0 = (W34[0]-W31[0]); W34[0] = r0; }
  { double r0 = (W9[0]*W34[0]); tm_lane t0 = (W34[0])*D9[0]; W34[0] = r0; D34[0] = t0; }
  { double r0 = (W31[0]+W34[0]); tm_lane t0 = D34[0]; W31[0] = r0; D31[0] = t0; }
  W34[0] = 7.0;
  W33[0] = 34.0;
  { double r0 = (34.0*W5[0]); W33[0] = r0; }
  { double r0 = (7.0+W33[0]); W34[0] = r0; }
  { double r0 = (((casadi_int)W34[0]) >= 0 && ((casadi_int)W34[0]) < 8194 ? (x[3] + 36)[((casadi_int)W34[0])] : NAN); W33[0] = r0; }
  W34[0] = 7.0;
  W35[0] = 34.0;
  W36[0] = 1.0;
  { double r0 = (1.0+W5[0]); W36[0] = r0; }
  { double r0 = (34.0*W36[0]); W35[0] = r0; }
  { double r0 = (7.0+W35[0]); W34[0] = r0; }
  { double r0 = (((casadi_int)W34[0]) >= 0 && ((casadi_int)W34[0]) < 8194 ? (x[3] + 36)[((casadi_int)W34[0])] : NAN); W35[0] = r0; }
  { double r0 = (W35[0]-W33[0]); W35[0] = r0; }
  { double r0 = (W9[0]*W35[0]); tm_lane t0 = (W35[0])*D9[0]; W35[0] = r0; D35[0] = t0; }
  { double r0 = (W33[0]+W35[0]); tm_lane t0 = D35[0]; W33[0] = r0; D33[0] = t0; }
  W35[0] = 0.0;
  { double r0 = x[3][33]; tm_lane t0 = dx[3][33]; W34[0] = r0; D34[0] = t0; }
  { double r0 = x[3][34]; tm_lane t0 = dx[3][34]; W36[0] = r0; D36[0] = t0; }
  { const double* cx[] = {W0, W3, W18, W19, W20, W15, W24, W23, W30, W14, W32, W31, W33, W35, W34, W36}; const tm_lane* cdx[] = {0, D3, D18, D19, D20, D15, D24, D23, D30, D14, D32, D31, D33, 0, D34, D36}; double* cy[] = {W37, 0, W38, W39, W40, W41, W42}; tm_lane* cdy[] = {D37, 0, D38, D39, D40, D41, D42}; tm_dual5_wheel_rail_spatial_contact_outputs(cx, cdx, cy, cdy); }
  W0[0] = 1.0;
  W3[0] = 8.0;
  W19[0] = 34.0;
  { double r0 = (34.0*W5[0]); W19[0] = r0; }
  { double r0 = (8.0+W19[0]); W3[0] = r0; }
  { double r0 = (((casadi_int)W3[0]) >= 0 && ((casadi_int)W3[0]) < 8194 ? (x[3] + 36)[((casadi_int)W3[0])] : NAN); W19[0] = r0; }
  W3[0] = 8.0;
  W20[0] = 34.0;
  W15[0] = 1.0;
  { double r0 = (1.0+W5[0]); W15[0] = r0; }
  { double r0 = (34.0*W15[0]); W20[0] = r0; }
  { double r0 = (8.0+W20[0]); W3[0] = r0; }
  { double r0 = (((casadi_int)W3[0]) >= 0 && ((casadi_int)W3[0]) < 8194 ? (x[3] + 36)[((casadi_int)W3[0])] : NAN); W20[0] = r0; }
  { double r0 = (W20[0]-W19[0]); W20[0] = r0; }
  { double r0 = (W9[0]*W20[0]); tm_lane t0 = (W20[0])*D9[0]; W20[0] = r0; D20[0] = t0; }
  { double r0 = (W19[0]+W20[0]); tm_lane t0 = D20[0]; W19[0] = r0; D19[0] = t0; }
  { double r0 = (W4[0]-W19[0]); tm_lane t0 = D4[0] - D19[0]; W4[0] = r0; D4[0] = t0; }
  { double r0 = (W4[0]-W10[0]); tm_lane t0 = D4[0] - D10[0]; W4[0] = r0; D4[0] = t0; }
  W19[0] = 11.0;
  W20[0] = 34.0;
  { double r0 = (34.0*W5[0]); W20[0] = r0; }
  { double r0 = (11.0+W20[0]); W19[0] = r0; }
  { double r0 = (((casadi_int)W19[0]) >= 0 && ((casadi_int)W19[0]) < 8194 ? (x[3] + 36)[((casadi_int)W19[0])] : NAN); W20[0] = r0; }
  W19[0] = 11.0;
  W3[0] = 34.0;
  W15[0] = 1.0;
  { double r0 = (1.0+W5[0]); W15[0] = r0; }
  { double r0 = (34.0*W15[0]); W3[0] = r0; }
  { double r0 = (11.0+W3[0]); W19[0] = r0; }
  { double r0 = (((casadi_int)W19[0]) >= 0 && ((casadi_int)W19[0]) < 8194 ? (x[3] + 36)[((casadi_int)W19[0])] : NAN); W3[0] = r0; }
  { double r0 = (W3[0]-W20[0]); W3[0] = r0; }
  { double r0 = (W9[0]*W3[0]); tm_lane t0 = (W3[0])*D9[0]; W3[0] = r0; D3[0] = t0; }
  { double r0 = (W20[0]+W3[0]); tm_lane t0 = D3[0]; W20[0] = r0; D20[0] = t0; }
  { double r0 = (W20[0]-W8[0]); tm_lane t0 = D20[0] - D8[0]; W3[0] = r0; D3[0] = t0; }
  W19[0] = 9.0;
  W15[0] = 34.0;
  { double r0 = (34.0*W5[0]); W15[0] = r0; }
  { double r0 = (9.0+W15[0]); W19[0] = r0; }
  { double r0 = (((casadi_int)W19[0]) >= 0 && ((casadi_int)W19[0]) < 8194 ? (x[3] + 36)[((casadi_int)W19[0])] : NAN); W15[0] = r0; }
  W19[0] = 9.0;
  W24[0] = 34.0;
  W32[0] = 1.0;
  { double r0 = (1.0+W5[0]); W32[0] = r0; }
  { double r0 = (34.0*W32[0]); W24[0] = r0; }
  { double r0 = (9.0+W24[0]); W19[0] = r0; }
  { double r0 = (((casadi_int)W19[0]) >= 0 && ((casadi_int)W19[0]) < 8194 ? (x[3] + 36)[((casadi_int)W19[0])] : NAN); W24[0] = r0; }
  { double r0 = (W24[0]-W15[0]); W24[0] = r0; }
  { double r0 = (W9[0]*W24[0]); tm_lane t0 = (W24[0])*D9[0]; W24[0] = r0; D24[0] = t0; }
  { double r0 = (W15[0]+W24[0]); tm_lane t0 = D24[0]; W15[0] = r0; D15[0] = t0; }
  { double r0 = (W15[0]+W16[0]); tm_lane t0 = D15[0] + D16[0]; W24[0] = r0; D24[0] = t0; }
  W19[0] = 10.0;
  W32[0] = 34.0;
  { double r0 = (34.0*W5[0]); W32[0] = r0; }
  { double r0 = (10.0+W32[0]); W19[0] = r0; }
  { double r0 = (((casadi_int)W19[0]) >= 0 && ((casadi_int)W19[0]) < 8194 ? (x[3] + 36)[((casadi_int)W19[0])] : NAN); W32[0] = r0; }
  W19[0] = 10.0;
  W31[0] = 34.0;
  W33[0] = 1.0;
  { double r0 = (1.0+W5[0]); W33[0] = r0; }
  { double r0 = (34.0*W33[0]); W31[0] = r0; }
  { double r0 = (10.0+W31[0]); W19[0] = r0; }
  { double r0 = (((casadi_int)W19[0]) >= 0 && ((casadi_int)W19[0]) < 8194 ? (x[3] + 36)[((casadi_int)W19[0])] : NAN); W31[0] = r0; }
  { double r0 = (W31[0]-W32[0]); W31[0] = r0; }
  { double r0 = (W9[0]*W31[0]); tm_lane t0 = (W31[0])*D9[0]; W31[0] = r0; D31[0] = t0; }
  { double r0 = (W32[0]+W31[0]); tm_lane t0 = D31[0]; W32[0] = r0; D32[0] = t0; }
  { double r0 = tan(W32[0]); tm_lane t0 = D32[0]/(cos(W32[0])*cos(W32[0])); W31[0] = r0; D31[0] = t0; }
  { double r0 = (W24[0]*W31[0]); tm_lane t0 = (W31[0])*D24[0] + (W24[0])*D31[0]; W31[0] = r0; D31[0] = t0; }
  { double r0 = (W3[0]-W31[0]); tm_lane t0 = D3[0] - D31[0]; W3[0] = r0; D3[0] = t0; }
  { double r0 = (W12[0]*W3[0]); tm_lane t0 = (W3[0])*D12[0] + (W12[0])*D3[0]; W12[0] = r0; D12[0] = t0; }
  { double r0 = (W4[0]-W12[0]); tm_lane t0 = D4[0] - D12[0]; W4[0] = r0; D4[0] = t0; }
  W12[0] = 12.0;
  W3[0] = 34.0;
  { double r0 = (34.0*W5[0]); W3[0] = r0; }
  { double r0 = (12.0+W3[0]); W12[0] = r0; }
  { double r0 = (((casadi_int)W12[0]) >= 0 && ((casadi_int)W12[0]) < 8194 ? (x[3] + 36)[((casadi_int)W12[0])] : NAN); W3[0] = r0; }
  W12[0] = 12.0;
  W31[0] = 34.0;
  W19[0] = 1.0;
  { double r0 = (1.0+W5[0]); W19[0] = r0; }
  { double r0 = (34.0*W19[0]); W31[0] = r0; }
  { double r0 = (12.0+W31[0]); W12[0] = r0; }
  { double r0 = (((casadi_int)W12[0]) >= 0 && ((casadi_int)W12[0]) < 8194 ? (x[3] + 36)[((casadi_int)W12[0])] : NAN); W31[0] = r0; }
  { double r0 = (W31[0]-W3[0]); W31[0] = r0; }
  { double r0 = (W9[0]*W31[0]); tm_lane t0 = (W31[0])*D9[0]; W31[0] = r0; D31[0] = t0; }
  { double r0 = (W3[0]+W31[0]); tm_lane t0 = D31[0]; W3[0] = r0; D3[0] = t0; }
  W31[0] = 1.0;
  { double r0 = (W24[0]/W16[0]); tm_lane t0 = (D24[0] - r0*D16[0])/W16[0]; W12[0] = r0; D12[0] = t0; }
  { double r0 = (1.0-W12[0]); tm_lane t0 = -D12[0]; W31[0] = r0; D31[0] = t0; }
  { double r0 = (W14[0]*W31[0]); tm_lane t0 = (W31[0])*D14[0] + (W14[0])*D31[0]; W31[0] = r0; D31[0] = t0; }
  { double r0 = (W17[0]+W31[0]); tm_lane t0 = D17[0] + D31[0]; W31[0] = r0; D31[0] = t0; }
  { double r0 = (W16[0]+W15[0]); tm_lane t0 = D16[0] + D15[0]; W15[0] = r0; D15[0] = t0; }
  { double r0 = (W22[0]*W15[0]); tm_lane t0 = (W15[0])*D22[0] + (W22[0])*D15[0]; W12[0] = r0; D12[0] = t0; }
  { double r0 = (W31[0]-W12[0]); tm_lane t0 = D31[0] - D12[0]; W31[0] = r0; D31[0] = t0; }
  { double r0 = (W20[0]-W8[0]); tm_lane t0 = D20[0] - D8[0]; W20[0] = r0; D20[0] = t0; }
  { double r0 = (W23[0]*W20[0]); tm_lane t0 = (W20[0])*D23[0] + (W23[0])*D20[0]; W12[0] = r0; D12[0] = t0; }
  { double r0 = (W31[0]-W12[0]); tm_lane t0 = D31[0] - D12[0]; W31[0] = r0; D31[0] = t0; }
  { double r0 = (W26[0]*W15[0]); tm_lane t0 = (W15[0])*D26[0] + (W26[0])*D15[0]; W15[0] = r0; D15[0] = t0; }
  { double r0 = (W25[0]+W15[0]); tm_lane t0 = D25[0] + D15[0]; W15[0] = r0; D15[0] = t0; }
  { double r0 = (W14[0]*W27[0]); tm_lane t0 = (W27[0])*D14[0] + (W14[0])*D27[0]; W12[0] = r0; D12[0] = t0; }
  { double r0 = (W12[0]*W24[0]); tm_lane t0 = (W24[0])*D12[0] + (W12[0])*D24[0]; W12[0] = r0; D12[0] = t0; }
  { double r0 = (W12[0]/W16[0]); tm_lane t0 = (D12[0] - r0*D16[0])/W16[0]; W12[0] = r0; D12[0] = t0; }
  { double r0 = (W15[0]-W12[0]); tm_lane t0 = D15[0] - D12[0]; W15[0] = r0; D15[0] = t0; }
  { double r0 = (W26[0]*W20[0]); tm_lane t0 = (W20[0])*D26[0] + (W26[0])*D20[0]; W20[0] = r0; D20[0] = t0; }
  { double r0 = (W28[0]+W20[0]); tm_lane t0 = D28[0] + D20[0]; W20[0] = r0; D20[0] = t0; }
  W12[0] = 13.0;
  W24[0] = 34.0;
  { double r0 = (34.0*W5[0]); W24[0] = r0; }
  { double r0 = (13.0+W24[0]); W12[0] = r0; }
  { double r0 = (((casadi_int)W12[0]) >= 0 && ((casadi_int)W12[0]) < 8194 ? (x[3] + 36)[((casadi_int)W12[0])] : NAN); W24[0] = r0; }
  W12[0] = 13.0;
  W19[0] = 34.0;
  W33[0] = 1.0;
  { double r0 = (1.0+W5[0]); W33[0] = r0; }
  { double r0 = (34.0*W33[0]); W19[0] = r0; }
  { double r0 = (13.0+W19[0]); W12[0] = r0; }
  { double r0 = (((casadi_int)W12[0]) >= 0 && ((casadi_int)W12[0]) < 8194 ? (x[3] + 36)[((casadi_int)W12[0])] : NAN); W19[0] = r0; }
  { double r0 = (W19[0]-W24[0]); W19[0] = r0; }
  { double r0 = (W9[0]*W19[0]); tm_lane t0 = (W19[0])*D9[0]; W19[0] = r0; D19[0] = t0; }
  { double r0 = (W24[0]+W19[0]); tm_lane t0 = D19[0]; W24[0] = r0; D24[0] = t0; }
  W19[0] = 14.0;
  W12[0] = 34.0;
  { double r0 = (34.0*W5[0]); W12[0] = r0; }
  { double r0 = (14.0+W12[0]); W19[0] = r0; }
  { double r0 = (((casadi_int)W19[0]) >= 0 && ((casadi_int)W19[0]) < 8194 ? (x[3] + 36)[((casadi_int)W19[0])] : NAN); W12[0] = r0; }
  W19[0] = 14.0;
  W33[0] = 34.0;
  W35[0] = 1.0;
  { double r0 = (1.0+W5[0]); W35[0] = r0; }
  { double r0 = (34.0*W35[0]); W33[0] = r0; }
  { double r0 = (14.0+W33[0]); W19[0] = r0; }
  { double r0 = (((casadi_int)W19[0]) >= 0 && ((casadi_int)W19[0]) < 8194 ? (x[3] + 36)[((casadi_int)W19[0])] : NAN); W33[0] = r0; }
  { double r0 = (W33[0]-W12[0]); W33[0] = r0; }
  { double r0 = (W9[0]*W33[0]); tm_lane t0 = (W33[0])*D9[0]; W33[0] = r0; D33[0] = t0; }
  { double r0 = (W12[0]+W33[0]); tm_lane t0 = D33[0]; W12[0] = r0; D12[0] = t0; }
  W33[0] = 15.0;
  W19[0] = 34.0;
  { double r0 = (34.0*W5[0]); W19[0] = r0; }
  { double r0 = (15.0+W19[0]); W33[0] = r0; }
  { double r0 = (((casadi_int)W33[0]) >= 0 && ((casadi_int)W33[0]) < 8194 ? (x[3] + 36)[((casadi_int)W33[0])] : NAN); W19[0] = r0; }
  W33[0] = 15.0;
  W35[0] = 34.0;
  W43[0] = 1.0;
  { double r0 = (1.0+W5[0]); W43[0] = r0; }
  { double r0 = (34.0*W43[0]); W35[0] = r0; }
  { double r0 = (15.0+W35[0]); W33[0] = r0; }
  { double r0 = (((casadi_int)W33[0]) >= 0 && ((casadi_int)W33[0]) < 8194 ? (x[3] + 36)[((casadi_int)W33[0])] : NAN); W35[0] = r0; }
  { double r0 = (W35[0]-W19[0]); W35[0] = r0; }
  { double r0 = (W9[0]*W35[0]); tm_lane t0 = (W35[0])*D9[0]; W35[0] = r0; D35[0] = t0; }
  { double r0 = (W19[0]+W35[0]); tm_lane t0 = D35[0]; W19[0] = r0; D19[0] = t0; }
  W35[0] = 0.0;
  { const double* cx[] = {W0, W4, W32, W3, W31, W15, W20, W23, W30, W14, W24, W12, W19, W35, W34, W36}; const tm_lane* cdx[] = {0, D4, D32, D3, D31, D15, D20, D23, D30, D14, D24, D12, D19, 0, D34, D36}; double* cy[] = {W33, 0, W43, W44, 0, 0, 0}; tm_lane* cdy[] = {D33, 0, D43, D44, 0, 0, 0}; tm_dual6_wheel_rail_spatial_contact_outputs(cx, cdx, cy, cdy); }
  { double r0 = (W39[0]+W44[0]); tm_lane t0 = D39[0] + D44[0]; W0[0] = r0; D0[0] = t0; }
  y[0][0] = W0[0];
  dy[0][0] = D0[0];
  W0[0] = 1.0;
  W4[0] = 33.0;
  W32[0] = 34.0;
  W3[0] = 239.0;
  W31[0] = 0.0;
  { double r0 = x[0][13]; tm_lane t0 = dx[0][13]; W15[0] = r0; D15[0] = t0; }
  W20[0] = (-0.012);
  { double r0 = (W15[0]-(-0.012)); tm_lane t0 = D15[0]; W20[0] = r0; D20[0] = t0; }
  W24[0] = 0.0001;
  { double r0 = (W20[0]/0.0001); tm_lane t0 = D20[0]/0.0001; W20[0] = r0; D20[0] = t0; }
  { double r0 = floor(W20[0]); W24[0] = r0; }
  { double r0 = fmax(0.0,W24[0]); W31[0] = r0; }
  { double r0 = fmin(239.0,W31[0]); W3[0] = r0; }
  { double r0 = (34.0*W3[0]); W32[0] = r0; }
  { double r0 = (33.0+W32[0]); W4[0] = r0; }
  { double r0 = (((casadi_int)W4[0]) >= 0 && ((casadi_int)W4[0]) < 8194 ? (x[3] + 36)[((casadi_int)W4[0])] : NAN); W32[0] = r0; }
  { double r0 = (W20[0]-W3[0]); tm_lane t0 = D20[0]; W20[0] = r0; D20[0] = t0; }
  W4[0] = 33.0;
  W31[0] = 34.0;
  W24[0] = 1.0;
  { double r0 = (1.0+W3[0]); W24[0] = r0; }
  { double r0 = (34.0*W24[0]); W31[0] = r0; }
  { double r0 = (33.0+W31[0]); W4[0] = r0; }
  { double r0 = (((casadi_int)W4[0]) >= 0 && ((casadi_int)W4[0]) < 8194 ? (x[3] + 36)[((casadi_int)W4[0])] : NAN); W31[0] = r0; }
  { double r0 = (W31[0]-W32[0]); W31[0] = r0; }
  { double r0 = (W20[0]*W31[0]); tm_lane t0 = (W31[0])*D20[0]; W31[0] = r0; D31[0] = t0; }
  { double r0 = (W32[0]+W31[0]); tm_lane t0 = D31[0]; W32[0] = r0; D32[0] = t0; }
  W31[0] = 34.0;
  { double r0 = (34.0*W3[0]); W31[0] = r0; }
  { double r0 = (((casadi_int)W31[0]) >= 0 && ((casadi_int)W31[0]) < 8194 ? (x[3] + 36)[((casadi_int)W31[0])] : NAN); W4[0] = r0; }
  W31[0] = 34.0;
  W24[0] = 1.0;
  { double r0 = (1.0+W3[0]); W24[0] = r0; }
  { double r0 = (34.0*W24[0]); W31[0] = r0; }
  { double r0 = (((casadi_int)W31[0]) >= 0 && ((casadi_int)W31[0]) < 8194 ? (x[3] + 36)[((casadi_int)W31[0])] : NAN); W24[0] = r0; }
  { double r0 = (W24[0]-W4[0]); W24[0] = r0; }
  { double r0 = (W20[0]*W24[0]); tm_lane t0 = (W24[0])*D20[0]; W24[0] = r0; D24[0] = t0; }
  { double r0 = (W4[0]+W24[0]); tm_lane t0 = D24[0]; W4[0] = r0; D4[0] = t0; }
  { double r0 = (W32[0]-W4[0]); tm_lane t0 = D32[0] - D4[0]; W4[0] = r0; D4[0] = t0; }
  { double r0 = x[0][14]; tm_lane t0 = dx[0][14]; W24[0] = r0; D24[0] = t0; }
  { double r0 = (W4[0]-W24[0]); tm_lane t0 = D4[0] - D24[0]; W4[0] = r0; D4[0] = t0; }
  { double r0 = x[0][15]; tm_lane t0 = dx[0][15]; W31[0] = r0; D31[0] = t0; }
  W12[0] = 32.0;
  W19[0] = 34.0;
  { double r0 = (34.0*W3[0]); W19[0] = r0; }
  { double r0 = (32.0+W19[0]); W12[0] = r0; }
  { double r0 = (((casadi_int)W12[0]) >= 0 && ((casadi_int)W12[0]) < 8194 ? (x[3] + 36)[((casadi_int)W12[0])] : NAN); W19[0] = r0; }
  W12[0] = 32.0;
  W35[0] = 34.0;
  W45[0] = 1.0;
  { double r0 = (1.0+W3[0]); W45[0] = r0; }
  { double r0 = (34.0*W45[0]); W35[0] = r0; }
  { double r0 = (32.0+W35[0]); W12[0] = r0; }
  { double r0 = (((casadi_int)W12[0]) >= 0 && ((casadi_int)W12[0]) < 8194 ? (x[3] + 36)[((casadi_int)W12[0])] : NAN); W35[0] = r0; }
  { double r0 = (W35[0]-W19[0]); W35[0] = r0; }
  { double r0 = (W20[0]*W35[0]); tm_lane t0 = (W35[0])*D20[0]; W35[0] = r0; D35[0] = t0; }
  { double r0 = (W19[0]+W35[0]); tm_lane t0 = D35[0]; W19[0] = r0; D19[0] = t0; }
  { double r0 = (W31[0]-W19[0]); tm_lane t0 = D31[0] - D19[0]; W19[0] = r0; D19[0] = t0; }
  W35[0] = 3.0;
  W12[0] = 34.0;
  { double r0 = (34.0*W3[0]); W12[0] = r0; }
  { double r0 = (3.0+W12[0]); W35[0] = r0; }
  { double r0 = (((casadi_int)W35[0]) >= 0 && ((casadi_int)W35[0]) < 8194 ? (x[3] + 36)[((casadi_int)W35[0])] : NAN); W12[0] = r0; }
  W35[0] = 3.0;
  W45[0] = 34.0;
  W46[0] = 1.0;
  { double r0 = (1.0+W3[0]); W46[0] = r0; }
  { double r0 = (34.0*W46[0]); W45[0] = r0; }
  { double r0 = (3.0+W45[0]); W35[0] = r0; }
  { double r0 = (((casadi_int)W35[0]) >= 0 && ((casadi_int)W35[0]) < 8194 ? (x[3] + 36)[((casadi_int)W35[0])] : NAN); W45[0] = r0; }
  { double r0 = (W45[0]-W12[0]); W45[0] = r0; }
  { double r0 = (W20[0]*W45[0]); tm_lane t0 = (W45[0])*D20[0]; W45[0] = r0; D45[0] = t0; }
  { double r0 = (W12[0]+W45[0]); tm_lane t0 = D45[0]; W12[0] = r0; D12[0] = t0; }
  { double r0 = (W12[0]-W15[0]); tm_lane t0 = D12[0] - D15[0]; W45[0] = r0; D45[0] = t0; }
  W35[0] = 1.0;
  W46[0] = 34.0;
  { double r0 = (34.0*W3[0]); W46[0] = r0; }
  { double r0 = (1.0+W46[0]); W35[0] = r0; }
  { double r0 = (((casadi_int)W35[0]) >= 0 && ((casadi_int)W35[0]) < 8194 ? (x[3] + 36)[((casadi_int)W35[0])] : NAN); W46[0] = r0; }
  W35[0] = 1.0;
  W47[0] = 34.0;
  W48[0] = 1.0;
  { double r0 = (1.0+W3[0]); W48[0] = r0; }
  { double r0 = (34.0*W48[0]); W47[0] = r0; }
  { double r0 = (1.0+W47[0]); W35[0] = r0; }
  { double r0 = (((casadi_int)W35[0]) >= 0 && ((casadi_int)W35[0]) < 8194 ? (x[3] + 36)[((casadi_int)W35[0])] : NAN); W47[0] = r0; }
  { double r0 = (W47[0]-W46[0]); W47[0] = r0; }
  { double r0 = (W20[0]*W47[0]); tm_lane t0 = (W47[0])*D20[0]; W47[0] = r0; D47[0] = t0; }
  { double r0 = (W46[0]+W47[0]); tm_lane t0 = D47[0]; W46[0] = r0; D46[0] = t0; }
  { double r0 = (W46[0]+W16[0]); tm_lane t0 = D46[0] + D16[0]; W47[0] = r0; D47[0] = t0; }
  W35[0] = 2.0;
  W48[0] = 34.0;
  { double r0 = (34.0*W3[0]); W48[0] = r0; }
  { double r0 = (2.0+W48[0]); W35[0] = r0; }
  { double r0 = (((casadi_int)W35[0]) >= 0 && ((casadi_int)W35[0]) < 8194 ? (x[3] + 36)[((casadi_int)W35[0])] : NAN); W48[0] = r0; }
  W35[0] = 2.0;
  W49[0] = 34.0;
  W50[0] = 1.0;
  { double r0 = (1.0+W3[0]); W50[0] = r0; }
  { double r0 = (34.0*W50[0]); W49[0] = r0; }
  { double r0 = (2.0+W49[0]); W35[0] = r0; }
  { double r0 = (((casadi_int)W35[0]) >= 0 && ((casadi_int)W35[0]) < 8194 ? (x[3] + 36)[((casadi_int)W35[0])] : NAN); W49[0] = r0; }
  { double r0 = (W49[0]-W48[0]); W49[0] = r0; }
  { double r0 = (W20[0]*W49[0]); tm_lane t0 = (W49[0])*D20[0]; W49[0] = r0; D49[0] = t0; }
  { double r0 = (W48[0]+W49[0]); tm_lane t0 = D49[0]; W48[0] = r0; D48[0] = t0; }
  { double r0 = tan(W48[0]); tm_lane t0 = D48[0]/(cos(W48[0])*cos(W48[0])); W49[0] = r0; D49[0] = t0; }
  { double r0 = (W47[0]*W49[0]); tm_lane t0 = (W49[0])*D47[0] + (W47[0])*D49[0]; W49[0] = r0; D49[0] = t0; }
  { double r0 = (W45[0]-W49[0]); tm_lane t0 = D45[0] - D49[0]; W45[0] = r0; D45[0] = t0; }
  { double r0 = (W19[0]*W45[0]); tm_lane t0 = (W45[0])*D19[0] + (W19[0])*D45[0]; W45[0] = r0; D45[0] = t0; }
  { double r0 = (W4[0]-W45[0]); tm_lane t0 = D4[0] - D45[0]; W4[0] = r0; D4[0] = t0; }
  W45[0] = 4.0;
  W49[0] = 34.0;
  { double r0 = (34.0*W3[0]); W49[0] = r0; }
  { double r0 = (4.0+W49[0]); W45[0] = r0; }
  { double r0 = (((casadi_int)W45[0]) >= 0 && ((casadi_int)W45[0]) < 8194 ? (x[3] + 36)[((casadi_int)W45[0])] : NAN); W49[0] = r0; }
  W45[0] = 4.0;
  W35[0] = 34.0;
  W50[0] = 1.0;
  { double r0 = (1.0+W3[0]); W50[0] = r0; }
  { double r0 = (34.0*W50[0]); W35[0] = r0; }
  { double r0 = (4.0+W35[0]); W45[0] = r0; }
  { double r0 = (((casadi_int)W45[0]) >= 0 && ((casadi_int)W45[0]) < 8194 ? (x[3] + 36)[((casadi_int)W45[0])] : NAN); W35[0] = r0; }
  { double r0 = (W35[0]-W49[0]); W35[0] = r0; }
  { double r0 = (W20[0]*W35[0]); tm_lane t0 = (W35[0])*D20[0]; W35[0] = r0; D35[0] = t0; }
  { double r0 = (W49[0]+W35[0]); tm_lane t0 = D35[0]; W49[0] = r0; D49[0] = t0; }
  { double r0 = x[1][12]; tm_lane t0 = dx[1][12]; W35[0] = r0; D35[0] = t0; }
  W45[0] = 1.0;
  { double r0 = (W47[0]/W16[0]); tm_lane t0 = (D47[0] - r0*D16[0])/W16[0]; W50[0] = r0; D50[0] = t0; }
  { double r0 = (1.0-W50[0]); tm_lane t0 = -D50[0]; W45[0] = r0; D45[0] = t0; }
  { double r0 = (W14[0]*W45[0]); tm_lane t0 = (W45[0])*D14[0] + (W14[0])*D45[0]; W45[0] = r0; D45[0] = t0; }
  { double r0 = (W35[0]+W45[0]); tm_lane t0 = D35[0] + D45[0]; W45[0] = r0; D45[0] = t0; }
  { double r0 = x[1][16]; tm_lane t0 = dx[1][16]; W50[0] = r0; D50[0] = t0; }
  { double r0 = (W16[0]+W46[0]); tm_lane t0 = D16[0] + D46[0]; W46[0] = r0; D46[0] = t0; }
  { double r0 = (W50[0]*W46[0]); tm_lane t0 = (W46[0])*D50[0] + (W50[0])*D46[0]; W51[0] = r0; D51[0] = t0; }
  { double r0 = (W45[0]-W51[0]); tm_lane t0 = D45[0] - D51[0]; W45[0] = r0; D45[0] = t0; }
  { double r0 = x[1][17]; tm_lane t0 = dx[1][17]; W51[0] = r0; D51[0] = t0; }
  { double r0 = (W12[0]-W15[0]); tm_lane t0 = D12[0] - D15[0]; W52[0] = r0; D52[0] = t0; }
  { double r0 = (W51[0]*W52[0]); tm_lane t0 = (W52[0])*D51[0] + (W51[0])*D52[0]; W53[0] = r0; D53[0] = t0; }
  { double r0 = (W45[0]-W53[0]); tm_lane t0 = D45[0] - D53[0]; W45[0] = r0; D45[0] = t0; }
  { double r0 = x[1][13]; tm_lane t0 = dx[1][13]; W53[0] = r0; D53[0] = t0; }
  { double r0 = x[1][15]; tm_lane t0 = dx[1][15]; W54[0] = r0; D54[0] = t0; }
  { double r0 = (W54[0]*W46[0]); tm_lane t0 = (W46[0])*D54[0] + (W54[0])*D46[0]; W46[0] = r0; D46[0] = t0; }
  { double r0 = (W53[0]+W46[0]); tm_lane t0 = D53[0] + D46[0]; W46[0] = r0; D46[0] = t0; }
  { double r0 = x[0][17]; tm_lane t0 = dx[0][17]; W55[0] = r0; D55[0] = t0; }
  { double r0 = (W14[0]*W55[0]); tm_lane t0 = (W55[0])*D14[0] + (W14[0])*D55[0]; W56[0] = r0; D56[0] = t0; }
  { double r0 = (W56[0]*W47[0]); tm_lane t0 = (W47[0])*D56[0] + (W56[0])*D47[0]; W56[0] = r0; D56[0] = t0; }
  { double r0 = (W56[0]/W16[0]); tm_lane t0 = (D56[0] - r0*D16[0])/W16[0]; W56[0] = r0; D56[0] = t0; }
  { double r0 = (W46[0]-W56[0]); tm_lane t0 = D46[0] - D56[0]; W46[0] = r0; D46[0] = t0; }
  { double r0 = x[1][14]; tm_lane t0 = dx[1][14]; W56[0] = r0; D56[0] = t0; }
  { double r0 = (W54[0]*W52[0]); tm_lane t0 = (W52[0])*D54[0] + (W54[0])*D52[0]; W52[0] = r0; D52[0] = t0; }
  { double r0 = (W56[0]+W52[0]); tm_lane t0 = D56[0] + D52[0]; W52[0] = r0; D52[0] = t0; }
  { double r0 = (W50[0]+W29[0]); tm_lane t0 = D50[0] + D29[0]; W29[0] = r0; D29[0] = t0; }
  W57[0] = 5.0;
  W58[0] = 34.0;
  { double r0 = (34.0*W3[0]); W58[0] = r0; }
  { double r0 = (5.0+W58[0]); W57[0] = r0; }
  { double r0 = (((casadi_int)W57[0]) >= 0 && ((casadi_int)W57[0]) < 8194 ? (x[3] + 36)[((casadi_int)W57[0])] : NAN); W58[0] = r0; }
  W57[0] = 5.0;
  W59[0] = 34.0;
  W60[0] = 1.0;
  { double r0 = (1.0+W3[0]); W60[0] = r0; }
  { double r0 = (34.0*W60[0]); W59[0] = r0; }
  { double r0 = (5.0+W59[0]); W57[0] = r0; }
  { double r0 = (((casadi_int)W57[0]) >= 0 && ((casadi_int)W57[0]) < 8194 ? (x[3] + 36)[((casadi_int)W57[0])] : NAN); W59[0] = r0; }
  { double r0 = (W59[0]-W58[0]); W59[0] = r0; }
  { double r0 = (W20[0]*W59[0]); tm_lane t0 = (W59[0])*D20[0]; W59[0] = r0; D59[0] = t0; }
  { double r0 = (W58[0]+W59[0]); tm_lane t0 = D59[0]; W58[0] = r0; D58[0] = t0; }
  W59[0] = 6.0;
  W57[0] = 34.0;
  { double r0 = (34.0*W3[0]); W57[0] = r0; }
  { double r0 = (6.0+W57[0]); W59[0] = r0; }
  { double r0 = (((casadi_int)W59[0]) >= 0 && ((casadi_int)W59[0]) < 8194 ? (x[3] + 36)[((casadi_int)W59[0])] : NAN); W57[0] = r0; }
  W59[0] = 6.0;
  W60[0] = 34.0;
  W61[0] = 1.0;
  { double r0 = (1.0+W3[0]); W61[0] = r0; }
  { double r0 = (34.0*W61[0]); W60[0] = r0; }
  { double r0 = (6.0+W60[0]); W59[0] = r0; }
  { double r0 = (((casadi_int)W59[0]) >= 0 && ((casadi_int)W59[0]) < 8194 ? (x[3] + 36)[((casadi_int)W59[0])] : NAN); W60[0] = r0; }
  { double r0 = (W60[0]-W57[0]); W60[0] = r0; }
  { double r0 = (W20[0]*W60[0]); tm_lane t0 = (W60[0])*D20[0]; W60[0] = r0; D60[0] = t0; }
  { double r0 = (W57[0]+W60[0]); tm_lane t0 = D60[0]; W57[0] = r0; D57[0] = t0; }
  W60[0] = 7.0;
  W59[0] = 34.0;
  { double r0 = (34.0*W3[0]); W59[0] = r0; }
  { double r0 = (7.0+W59[0]); W60[0] = r0; }
  { double r0 = (((casadi_int)W60[0]) >= 0 && ((casadi_int)W60[0]) < 8194 ? (x[3] + 36)[((casadi_int)W60[0])] : NAN); W59[0] = r0; }
  W60[0] = 7.0;
  W61[0] = 34.0;
  W62[0] = 1.0;
  { double r0 = (1.0+W3[0]); W62[0] = r0; }
  { double r0 = (34.0*W62[0]); W61[0] = r0; }
  { double r0 = (7.0+W61[0]); W60[0] = r0; }
  { double r0 = (((casadi_int)W60[0]) >= 0 && ((casadi_int)W60[0]) < 8194 ? (x[3] + 36)[((casadi_int)W60[0])] : NAN); W61[0] = r0; }
  { double r0 = (W61[0]-W59[0]); W61[0] = r0; }
  { double r0 = (W20[0]*W61[0]); tm_lane t0 = (W61[0])*D20[0]; W61[0] = r0; D61[0] = t0; }
  { double r0 = (W59[0]+W61[0]); tm_lane t0 = D61[0]; W59[0] = r0; D59[0] = t0; }
  W61[0] = 0.0;
  { const double* cx[] = {W0, W4, W48, W49, W45, W46, W52, W51, W29, W14, W58, W57, W59, W61, W34, W36}; const tm_lane* cdx[] = {0, D4, D48, D49, D45, D46, D52, D51, D29, D14, D58, D57, D59, 0, D34, D36}; double* cy[] = {W60, 0, W62, W63, W64, W65, W66}; tm_lane* cdy[] = {D60, 0, D62, D63, D64, D65, D66}; tm_dual5_wheel_rail_spatial_contact_outputs(cx, cdx, cy, cdy); }
  W0[0] = 1.0;
  W4[0] = 8.0;
  W49[0] = 34.0;
  { double r0 = (34.0*W3[0]); W49[0] = r0; }
  { double r0 = (8.0+W49[0]); W4[0] = r0; }
  { double r0 = (((casadi_int)W4[0]) >= 0 && ((casadi_int)W4[0]) < 8194 ? (x[3] + 36)[((casadi_int)W4[0])] : NAN); W49[0] = r0; }
  W4[0] = 8.0;
  W45[0] = 34.0;
  W46[0] = 1.0;
  { double r0 = (1.0+W3[0]); W46[0] = r0; }
  { double r0 = (34.0*W46[0]); W45[0] = r0; }
  { double r0 = (8.0+W45[0]); W4[0] = r0; }
  { double r0 = (((casadi_int)W4[0]) >= 0 && ((casadi_int)W4[0]) < 8194 ? (x[3] + 36)[((casadi_int)W4[0])] : NAN); W45[0] = r0; }
  { double r0 = (W45[0]-W49[0]); W45[0] = r0; }
  { double r0 = (W20[0]*W45[0]); tm_lane t0 = (W45[0])*D20[0]; W45[0] = r0; D45[0] = t0; }
  { double r0 = (W49[0]+W45[0]); tm_lane t0 = D45[0]; W49[0] = r0; D49[0] = t0; }
  { double r0 = (W32[0]-W49[0]); tm_lane t0 = D32[0] - D49[0]; W32[0] = r0; D32[0] = t0; }
  { double r0 = (W32[0]-W24[0]); tm_lane t0 = D32[0] - D24[0]; W32[0] = r0; D32[0] = t0; }
  W49[0] = 11.0;
  W45[0] = 34.0;
  { double r0 = (34.0*W3[0]); W45[0] = r0; }
  { double r0 = (11.0+W45[0]); W49[0] = r0; }
  { double r0 = (((casadi_int)W49[0]) >= 0 && ((casadi_int)W49[0]) < 8194 ? (x[3] + 36)[((casadi_int)W49[0])] : NAN); W45[0] = r0; }
  W49[0] = 11.0;
  W4[0] = 34.0;
  W46[0] = 1.0;
  { double r0 = (1.0+W3[0]); W46[0] = r0; }
  { double r0 = (34.0*W46[0]); W4[0] = r0; }
  { double r0 = (11.0+W4[0]); W49[0] = r0; }
  { double r0 = (((casadi_int)W49[0]) >= 0 && ((casadi_int)W49[0]) < 8194 ? (x[3] + 36)[((casadi_int)W49[0])] : NAN); W4[0] = r0; }
  { double r0 = (W4[0]-W45[0]); W4[0] = r0; }
  { double r0 = (W20[0]*W4[0]); tm_lane t0 = (W4[0])*D20[0]; W4[0] = r0; D4[0] = t0; }
  { double r0 = (W45[0]+W4[0]); tm_lane t0 = D4[0]; W45[0] = r0; D45[0] = t0; }
  { double r0 = (W45[0]-W15[0]); tm_lane t0 = D45[0] - D15[0]; W4[0] = r0; D4[0] = t0; }
  W49[0] = 9.0;
  W46[0] = 34.0;
  { double r0 = (34.0*W3[0]); W46[0] = r0; }
  { double r0 = (9.0+W46[0]); W49[0] = r0; }
  { double r0 = (((casadi_int)W49[0]) >= 0 && ((casadi_int)W49[0]) < 8194 ? (x[3] + 36)[((casadi_int)W49[0])] : NAN); W46[0] = r0; }
  W49[0] = 9.0;
  W52[0] = 34.0;
  W58[0] = 1.0;
  { double r0 = (1.0+W3[0]); W58[0] = r0; }
  { double r0 = (34.0*W58[0]); W52[0] = r0; }
  { double r0 = (9.0+W52[0]); W49[0] = r0; }
  { double r0 = (((casadi_int)W49[0]) >= 0 && ((casadi_int)W49[0]) < 8194 ? (x[3] + 36)[((casadi_int)W49[0])] : NAN); W52[0] = r0; }
  { double r0 = (W52[0]-W46[0]); W52[0] = r0; }
  { double r0 = (W20[0]*W52[0]); tm_lane t0 = (W52[0])*D20[0]; W52[0] = r0; D52[0] = t0; }
  { double r0 = (W46[0]+W52[0]); tm_lane t0 = D52[0]; W46[0] = r0; D46[0] = t0; }
  { double r0 = (W46[0]+W16[0]); tm_lane t0 = D46[0] + D16[0]; W52[0] = r0; D52[0] = t0; }
  W49[0] = 10.0;
  W58[0] = 34.0;
  { double r0 = (34.0*W3[0]); W58[0] = r0; }
  { double r0 = (10.0+W58[0]); W49[0] = r0; }
  { double r0 = (((casadi_int)W49[0]) >= 0 && ((casadi_int)W49[0]) < 8194 ? (x[3] + 36)[((casadi_int)W49[0])] : NAN); W58[0] = r0; }
  W49[0] = 10.0;
  W57[0] = 34.0;
  W59[0] = 1.0;
  { double r0 = (1.0+W3[0]); W59[0] = r0; }
  { double r0 = (34.0*W59[0]); W57[0] = r0; }
  { double r0 = (10.0+W57[0]); W49[0] = r0; }
  { double r0 = (((casadi_int)W49[0]) >= 0 && ((casadi_int)W49[0]) < 8194 ? (x[3] + 36)[((casadi_int)W49[0])] : NAN); W57[0] = r0; }
  { double r0 = (W57[0]-W58[0]); W57[0] = r0; }
  { double r0 = (W20[0]*W57[0]); tm_lane t0 = (W57[0])*D20[0]; W57[0] = r0; D57[0] = t0; }
  { double r0 = (W58[0]+W57[0]); tm_lane t0 = D57[0]; W58[0] = r0; D58[0] = t0; }
  { double r0 = tan(W58[0]); tm_lane t0 = D58[0]/(cos(W58[0])*cos(W58[0])); W57[0] = r0; D57[0] = t0; }
  { double r0 = (W52[0]*W57[0]); tm_lane t0 = (W57[0])*D52[0] + (W52[0])*D57[0]; W57[0] = r0; D57[0] = t0; }
  { double r0 = (W4[0]-W57[0]); tm_lane t0 = D4[0] - D57[0]; W4[0] = r0; D4[0] = t0; }
  { double r0 = (W19[0]*W4[0]); tm_lane t0 = (W4[0])*D19[0] + (W19[0])*D4[0]; W19[0] = r0; D19[0] = t0; }
  { double r0 = (W32[0]-W19[0]); tm_lane t0 = D32[0] - D19[0]; W32[0] = r0; D32[0] = t0; }
  W19[0] = 12.0;
  W4[0] = 34.0;
  { double r0 = (34.0*W3[0]); W4[0] = r0; }
  { double r0 = (12.0+W4[0]); W19[0] = r0; }
  { double r0 = (((casadi_int)W19[0]) >= 0 && ((casadi_int)W19[0]) < 8194 ? (x[3] + 36)[((casadi_int)W19[0])] : NAN); W4[0] = r0; }
  W19[0] = 12.0;
  W57[0] = 34.0;
  W49[0] = 1.0;
  { double r0 = (1.0+W3[0]); W49[0] = r0; }
  { double r0 = (34.0*W49[0]); W57[0] = r0; }
  { double r0 = (12.0+W57[0]); W19[0] = r0; }
  { double r0 = (((casadi_int)W19[0]) >= 0 && ((casadi_int)W19[0]) < 8194 ? (x[3] + 36)[((casadi_int)W19[0])] : NAN); W57[0] = r0; }
  { double r0 = (W57[0]-W4[0]); W57[0] = r0; }
  { double r0 = (W20[0]*W57[0]); tm_lane t0 = (W57[0])*D20[0]; W57[0] = r0; D57[0] = t0; }
  { double r0 = (W4[0]+W57[0]); tm_lane t0 = D57[0]; W4[0] = r0; D4[0] = t0; }
  W57[0] = 1.0;
  { double r0 = (W52[0]/W16[0]); tm_lane t0 = (D52[0] - r0*D16[0])/W16[0]; W19[0] = r0; D19[0] = t0; }
  { double r0 = (1.0-W19[0]); tm_lane t0 = -D19[0]; W57[0] = r0; D57[0] = t0; }
  { double r0 = (W14[0]*W57[0]); tm_lane t0 = (W57[0])*D14[0] + (W14[0])*D57[0]; W57[0] = r0; D57[0] = t0; }
  { double r0 = (W35[0]+W57[0]); tm_lane t0 = D35[0] + D57[0]; W57[0] = r0; D57[0] = t0; }
  { double r0 = (W16[0]+W46[0]); tm_lane t0 = D16[0] + D46[0]; W46[0] = r0; D46[0] = t0; }
  { double r0 = (W50[0]*W46[0]); tm_lane t0 = (W46[0])*D50[0] + (W50[0])*D46[0]; W19[0] = r0; D19[0] = t0; }
  { double r0 = (W57[0]-W19[0]); tm_lane t0 = D57[0] - D19[0]; W57[0] = r0; D57[0] = t0; }
  { double r0 = (W45[0]-W15[0]); tm_lane t0 = D45[0] - D15[0]; W45[0] = r0; D45[0] = t0; }
  { double r0 = (W51[0]*W45[0]); tm_lane t0 = (W45[0])*D51[0] + (W51[0])*D45[0]; W19[0] = r0; D19[0] = t0; }
  { double r0 = (W57[0]-W19[0]); tm_lane t0 = D57[0] - D19[0]; W57[0] = r0; D57[0] = t0; }
  { double r0 = (W54[0]*W46[0]); tm_lane t0 = (W46[0])*D54[0] + (W54[0])*D46[0]; W46[0] = r0; D46[0] = t0; }
  { double r0 = (W53[0]+W46[0]); tm_lane t0 = D53[0] + D46[0]; W46[0] = r0; D46[0] = t0; }
  { double r0 = (W14[0]*W55[0]); tm_lane t0 = (W55[0])*D14[0] + (W14[0])*D55[0]; W19[0] = r0; D19[0] = t0; }
  { double r0 = (W19[0]*W52[0]); tm_lane t0 = (W52[0])*D19[0] + (W19[0])*D52[0]; W19[0] = r0; D19[0] = t0; }
  { double r0 = (W19[0]/W16[0]); tm_lane t0 = (D19[0] - r0*D16[0])/W16[0]; W19[0] = r0; D19[0] = t0; }
  { double r0 = (W46[0]-W19[0]); tm_lane t0 = D46[0] - D19[0]; W46[0] = r0; D46[0] = t0; }
  { double r0 = (W54[0]*W45[0]); tm_lane t0 = (W45[0])*D54[0] + (W54[0])*D45[0]; W45[0] = r0; D45[0] = t0; }
  { double r0 = (W56[0]+W45[0]); tm_lane t0 = D56[0] + D45[0]; W45[0] = r0; D45[0] = t0; }
  W19[0] = 13.0;
  W52[0] = 34.0;
  { double r0 = (34.0*W3[0]); W52[0] = r0; }
  { double r0 = (13.0+W52[0]); W19[0] = r0; }
  { double r0 = (((casadi_int)W19[0]) >= 0 && ((casadi_int)W19[0]) < 8194 ? (x[3] + 36)[((casadi_int)W19[0])] : NAN); W52[0] = r0; }
  W19[0] = 13.0;
  W49[0] = 34.0;
  W59[0] = 1.0;
  { double r0 = (1.0+W3[0]); W59[0] = r0; }
  { double r0 = (34.0*W59[0]); W49[0] = r0; }
  { double r0 = (13.0+W49[0]); W19[0] = r0; }
  { double r0 = (((casadi_int)W19[0]) >= 0 && ((casadi_int)W19[0]) < 8194 ? (x[3] + 36)[((casadi_int)W19[0])] : NAN); W49[0] = r0; }
  { double r0 = (W49[0]-W52[0]); W49[0] = r0; }
  { double r0 = (W20[0]*W49[0]); tm_lane t0 = (W49[0])*D20[0]; W49[0] = r0; D49[0] = t0; }
  { double r0 = (W52[0]+W49[0]); tm_lane t0 = D49[0]; W52[0] = r0; D52[0] = t0; }
  W49[0] = 14.0;
  W19[0] = 34.0;
  { double r0 = (34.0*W3[0]); W19[0] = r0; }
  { double r0 = (14.0+W19[0]); W49[0] = r0; }
  { double r0 = (((casadi_int)W49[0]) >= 0 && ((casadi_int)W49[0]) < 8194 ? (x[3] + 36)[((casadi_int)W49[0])] : NAN); W19[0] = r0; }
  W49[0] = 14.0;
  W59[0] = 34.0;
  W61[0] = 1.0;
  { double r0 = (1.0+W3[0]); W61[0] = r0; }
  { double r0 = (34.0*W61[0]); W59[0] = r0; }
  { double r0 = (14.0+W59[0]); W49[0] = r0; }
  { double r0 = (((casadi_int)W49[0]) >= 0 && ((casadi_int)W49[0]) < 8194 ? (x[3] + 36)[((casadi_int)W49[0])] : NAN); W59[0] = r0; }
  { double r0 = (W59[0]-W19[0]); W59[0] = r0; }
  { double r0 = (W20[0]*W59[0]); tm_lane t0 = (W59[0])*D20[0]; W59[0] = r0; D59[0] = t0; }
  { double r0 = (W19[0]+W59[0]); tm_lane t0 = D59[0]; W19[0] = r0; D19[0] = t0; }
  W59[0] = 15.0;
  W49[0] = 34.0;
  { double r0 = (34.0*W3[0]); W49[0] = r0; }
  { double r0 = (15.0+W49[0]); W59[0] = r0; }
  { double r0 = (((casadi_int)W59[0]) >= 0 && ((casadi_int)W59[0]) < 8194 ? (x[3] + 36)[((casadi_int)W59[0])] : NAN); W49[0] = r0; }
  W59[0] = 15.0;
  W61[0] = 34.0;
  W67[0] = 1.0;
  { double r0 = (1.0+W3[0]); W67[0] = r0; }
  { double r0 = (34.0*W67[0]); W61[0] = r0; }
  { double r0 = (15.0+W61[0]); W59[0] = r0; }
  { double r0 = (((casadi_int)W59[0]) >= 0 && ((casadi_int)W59[0]) < 8194 ? (x[3] + 36)[((casadi_int)W59[0])] : NAN); W61[0] = r0; }
  { double r0 = (W61[0]-W49[0]); W61[0] = r0; }
  { double r0 = (W20[0]*W61[0]); tm_lane t0 = (W61[0])*D20[0]; W61[0] = r0; D61[0] = t0; }
  { double r0 = (W49[0]+W61[0]); tm_lane t0 = D61[0]; W49[0] = r0; D49[0] = t0; }
  W61[0] = 0.0;
  { const double* cx[] = {W0, W32, W58, W4, W57, W46, W45, W51, W29, W14, W52, W19, W49, W61, W34, W36}; const tm_lane* cdx[] = {0, D32, D58, D4, D57, D46, D45, D51, D29, D14, D52, D19, D49, 0, D34, D36}; double* cy[] = {W59, 0, W67, W68, 0, 0, 0}; tm_lane* cdy[] = {D59, 0, D67, D68, 0, 0, 0}; tm_dual6_wheel_rail_spatial_contact_outputs(cx, cdx, cy, cdy); }
  { double r0 = (W63[0]+W68[0]); tm_lane t0 = D63[0] + D68[0]; W0[0] = r0; D0[0] = t0; }
  y[0][1] = W0[0];
  dy[0][1] = D0[0];
  { double r0 = (W38[0]+W43[0]); tm_lane t0 = D38[0] + D43[0]; W0[0] = r0; D0[0] = t0; }
  y[0][2] = W0[0];
  dy[0][2] = D0[0];
  { double r0 = (W62[0]+W67[0]); tm_lane t0 = D62[0] + D67[0]; W0[0] = r0; D0[0] = t0; }
  y[0][3] = W0[0];
  dy[0][3] = D0[0];
  { double r0 = (W43[0]+W38[0]); tm_lane t0 = D43[0] + D38[0]; W0[0] = r0; D0[0] = t0; }
  W32[0] = 1e-06;
  { double r0 = (1e-06+W39[0]); tm_lane t0 = D39[0]; W32[0] = r0; D32[0] = t0; }
  { double r0 = (W32[0]+W44[0]); tm_lane t0 = D32[0] + D44[0]; W32[0] = r0; D32[0] = t0; }
  { double r0 = (W0[0]/W32[0]); tm_lane t0 = (D0[0] - r0*D32[0])/W32[0]; W0[0] = r0; D0[0] = t0; }
  { double r0 = (-W0[0]); tm_lane t0 = -D0[0]; W0[0] = r0; D0[0] = t0; }
  y[0][4] = W0[0];
  dy[0][4] = D0[0];
  { double r0 = (W67[0]+W62[0]); tm_lane t0 = D67[0] + D62[0]; W0[0] = r0; D0[0] = t0; }
  W32[0] = 1e-06;
  { double r0 = (1e-06+W63[0]); tm_lane t0 = D63[0]; W32[0] = r0; D32[0] = t0; }
  { double r0 = (W32[0]+W68[0]); tm_lane t0 = D32[0] + D68[0]; W32[0] = r0; D32[0] = t0; }
  { double r0 = (W0[0]/W32[0]); tm_lane t0 = (D0[0] - r0*D32[0])/W32[0]; W0[0] = r0; D0[0] = t0; }
  { double r0 = (-W0[0]); tm_lane t0 = -D0[0]; W0[0] = r0; D0[0] = t0; }
  y[0][5] = W0[0];
  dy[0][5] = D0[0];
  W0[0] = 0.5;
  W32[0] = (-1.0);
  W58[0] = 33.0;
  W4[0] = 34.0;
  { double r0 = (34.0*W5[0]); W4[0] = r0; }
  { double r0 = (33.0+W4[0]); W58[0] = r0; }
  { double r0 = (((casadi_int)W58[0]) >= 0 && ((casadi_int)W58[0]) < 8194 ? (x[3] + 36)[((casadi_int)W58[0])] : NAN); W4[0] = r0; }
  W58[0] = 33.0;
  W57[0] = 34.0;
  W46[0] = 1.0;
  { double r0 = (1.0+W5[0]); W46[0] = r0; }
  { double r0 = (34.0*W46[0]); W57[0] = r0; }
  { double r0 = (33.0+W57[0]); W58[0] = r0; }
  { double r0 = (((casadi_int)W58[0]) >= 0 && ((casadi_int)W58[0]) < 8194 ? (x[3] + 36)[((casadi_int)W58[0])] : NAN); W57[0] = r0; }
  { double r0 = (W57[0]-W4[0]); W57[0] = r0; }
  { double r0 = (W9[0]*W57[0]); tm_lane t0 = (W57[0])*D9[0]; W57[0] = r0; D57[0] = t0; }
  { double r0 = (W4[0]+W57[0]); tm_lane t0 = D57[0]; W4[0] = r0; D4[0] = t0; }
  W57[0] = 16.0;
  W58[0] = 34.0;
  { double r0 = (34.0*W5[0]); W58[0] = r0; }
  { double r0 = (16.0+W58[0]); W57[0] = r0; }
  { double r0 = (((casadi_int)W57[0]) >= 0 && ((casadi_int)W57[0]) < 8194 ? (x[3] + 36)[((casadi_int)W57[0])] : NAN); W58[0] = r0; }
  W57[0] = 16.0;
  W46[0] = 34.0;
  W45[0] = 1.0;
  { double r0 = (1.0+W5[0]); W45[0] = r0; }
  { double r0 = (34.0*W45[0]); W46[0] = r0; }
  { double r0 = (16.0+W46[0]); W57[0] = r0; }
  { double r0 = (((casadi_int)W57[0]) >= 0 && ((casadi_int)W57[0]) < 8194 ? (x[3] + 36)[((casadi_int)W57[0])] : NAN); W46[0] = r0; }
  { double r0 = (W46[0]-W58[0]); W46[0] = r0; }
  { double r0 = (W9[0]*W46[0]); tm_lane t0 = (W46[0])*D9[0]; W46[0] = r0; D46[0] = t0; }
  { double r0 = (W58[0]+W46[0]); tm_lane t0 = D46[0]; W58[0] = r0; D58[0] = t0; }
  { double r0 = (W4[0]-W58[0]); tm_lane t0 = D4[0] - D58[0]; W58[0] = r0; D58[0] = t0; }
  { double r0 = (W58[0]-W10[0]); tm_lane t0 = D58[0] - D10[0]; W58[0] = r0; D58[0] = t0; }
  W46[0] = 32.0;
  W57[0] = 34.0;
  { double r0 = (34.0*W5[0]); W57[0] = r0; }
  { double r0 = (32.0+W57[0]); W46[0] = r0; }
  { double r0 = (((casadi_int)W46[0]) >= 0 && ((casadi_int)W46[0]) < 8194 ? (x[3] + 36)[((casadi_int)W46[0])] : NAN); W57[0] = r0; }
  W46[0] = 32.0;
  W45[0] = 34.0;
  W52[0] = 1.0;
  { double r0 = (1.0+W5[0]); W52[0] = r0; }
  { double r0 = (34.0*W52[0]); W45[0] = r0; }
  { double r0 = (32.0+W45[0]); W46[0] = r0; }
  { double r0 = (((casadi_int)W46[0]) >= 0 && ((casadi_int)W46[0]) < 8194 ? (x[3] + 36)[((casadi_int)W46[0])] : NAN); W45[0] = r0; }
  { double r0 = (W45[0]-W57[0]); W45[0] = r0; }
  { double r0 = (W9[0]*W45[0]); tm_lane t0 = (W45[0])*D9[0]; W45[0] = r0; D45[0] = t0; }
  { double r0 = (W57[0]+W45[0]); tm_lane t0 = D45[0]; W57[0] = r0; D57[0] = t0; }
  { double r0 = (W6[0]-W57[0]); tm_lane t0 = D6[0] - D57[0]; W6[0] = r0; D6[0] = t0; }
  W57[0] = 19.0;
  W45[0] = 34.0;
  { double r0 = (34.0*W5[0]); W45[0] = r0; }
  { double r0 = (19.0+W45[0]); W57[0] = r0; }
  { double r0 = (((casadi_int)W57[0]) >= 0 && ((casadi_int)W57[0]) < 8194 ? (x[3] + 36)[((casadi_int)W57[0])] : NAN); W45[0] = r0; }
  W57[0] = 19.0;
  W46[0] = 34.0;
  W52[0] = 1.0;
  { double r0 = (1.0+W5[0]); W52[0] = r0; }
  { double r0 = (34.0*W52[0]); W46[0] = r0; }
  { double r0 = (19.0+W46[0]); W57[0] = r0; }
  { double r0 = (((casadi_int)W57[0]) >= 0 && ((casadi_int)W57[0]) < 8194 ? (x[3] + 36)[((casadi_int)W57[0])] : NAN); W46[0] = r0; }
  { double r0 = (W46[0]-W45[0]); W46[0] = r0; }
  { double r0 = (W9[0]*W46[0]); tm_lane t0 = (W46[0])*D9[0]; W46[0] = r0; D46[0] = t0; }
  { double r0 = (W45[0]+W46[0]); tm_lane t0 = D46[0]; W45[0] = r0; D45[0] = t0; }
  { double r0 = (W45[0]-W8[0]); tm_lane t0 = D45[0] - D8[0]; W46[0] = r0; D46[0] = t0; }
  W57[0] = 17.0;
  W52[0] = 34.0;
  { double r0 = (34.0*W5[0]); W52[0] = r0; }
  { double r0 = (17.0+W52[0]); W57[0] = r0; }
  { double r0 = (((casadi_int)W57[0]) >= 0 && ((casadi_int)W57[0]) < 8194 ? (x[3] + 36)[((casadi_int)W57[0])] : NAN); W52[0] = r0; }
  W57[0] = 17.0;
  W19[0] = 34.0;
  W49[0] = 1.0;
  { double r0 = (1.0+W5[0]); W49[0] = r0; }
  { double r0 = (34.0*W49[0]); W19[0] = r0; }
  { double r0 = (17.0+W19[0]); W57[0] = r0; }
  { double r0 = (((casadi_int)W57[0]) >= 0 && ((casadi_int)W57[0]) < 8194 ? (x[3] + 36)[((casadi_int)W57[0])] : NAN); W19[0] = r0; }
  { double r0 = (W19[0]-W52[0]); W19[0] = r0; }
  { double r0 = (W9[0]*W19[0]); tm_lane t0 = (W19[0])*D9[0]; W19[0] = r0; D19[0] = t0; }
  { double r0 = (W52[0]+W19[0]); tm_lane t0 = D19[0]; W52[0] = r0; D52[0] = t0; }
  { double r0 = (W16[0]+W52[0]); tm_lane t0 = D16[0] + D52[0]; W19[0] = r0; D19[0] = t0; }
  W57[0] = 18.0;
  W49[0] = 34.0;
  { double r0 = (34.0*W5[0]); W49[0] = r0; }
  { double r0 = (18.0+W49[0]); W57[0] = r0; }
  { double r0 = (((casadi_int)W57[0]) >= 0 && ((casadi_int)W57[0]) < 8194 ? (x[3] + 36)[((casadi_int)W57[0])] : NAN); W49[0] = r0; }
  W57[0] = 18.0;
  W61[0] = 34.0;
  W69[0] = 1.0;
  { double r0 = (1.0+W5[0]); W69[0] = r0; }
  { double r0 = (34.0*W69[0]); W61[0] = r0; }
  { double r0 = (18.0+W61[0]); W57[0] = r0; }
  { double r0 = (((casadi_int)W57[0]) >= 0 && ((casadi_int)W57[0]) < 8194 ? (x[3] + 36)[((casadi_int)W57[0])] : NAN); W61[0] = r0; }
  { double r0 = (W61[0]-W49[0]); W61[0] = r0; }
  { double r0 = (W9[0]*W61[0]); tm_lane t0 = (W61[0])*D9[0]; W61[0] = r0; D61[0] = t0; }
  { double r0 = (W49[0]+W61[0]); tm_lane t0 = D61[0]; W49[0] = r0; D49[0] = t0; }
  { double r0 = tan(W49[0]); tm_lane t0 = D49[0]/(cos(W49[0])*cos(W49[0])); W61[0] = r0; D61[0] = t0; }
  { double r0 = (W19[0]*W61[0]); tm_lane t0 = (W61[0])*D19[0] + (W19[0])*D61[0]; W61[0] = r0; D61[0] = t0; }
  { double r0 = (W46[0]+W61[0]); tm_lane t0 = D46[0] + D61[0]; W46[0] = r0; D46[0] = t0; }
  { double r0 = (W6[0]*W46[0]); tm_lane t0 = (W46[0])*D6[0] + (W6[0])*D46[0]; W46[0] = r0; D46[0] = t0; }
  { double r0 = (W58[0]-W46[0]); tm_lane t0 = D58[0] - D46[0]; W58[0] = r0; D58[0] = t0; }
  W46[0] = 20.0;
  W61[0] = 34.0;
  { double r0 = (34.0*W5[0]); W61[0] = r0; }
  { double r0 = (20.0+W61[0]); W46[0] = r0; }
  { double r0 = (((casadi_int)W46[0]) >= 0 && ((casadi_int)W46[0]) < 8194 ? (x[3] + 36)[((casadi_int)W46[0])] : NAN); W61[0] = r0; }
  W46[0] = 20.0;
  W57[0] = 34.0;
  W69[0] = 1.0;
  { double r0 = (1.0+W5[0]); W69[0] = r0; }
  { double r0 = (34.0*W69[0]); W57[0] = r0; }
  { double r0 = (20.0+W57[0]); W46[0] = r0; }
  { double r0 = (((casadi_int)W46[0]) >= 0 && ((casadi_int)W46[0]) < 8194 ? (x[3] + 36)[((casadi_int)W46[0])] : NAN); W57[0] = r0; }
  { double r0 = (W57[0]-W61[0]); W57[0] = r0; }
  { double r0 = (W9[0]*W57[0]); tm_lane t0 = (W57[0])*D9[0]; W57[0] = r0; D57[0] = t0; }
  { double r0 = (W61[0]+W57[0]); tm_lane t0 = D57[0]; W61[0] = r0; D61[0] = t0; }
  W57[0] = 1.0;
  { double r0 = (W52[0]+W16[0]); tm_lane t0 = D52[0] + D16[0]; W52[0] = r0; D52[0] = t0; }
  { double r0 = (W52[0]/W16[0]); tm_lane t0 = (D52[0] - r0*D16[0])/W16[0]; W46[0] = r0; D46[0] = t0; }
  { double r0 = (1.0-W46[0]); tm_lane t0 = -D46[0]; W57[0] = r0; D57[0] = t0; }
  { double r0 = (W14[0]*W57[0]); tm_lane t0 = (W57[0])*D14[0] + (W14[0])*D57[0]; W57[0] = r0; D57[0] = t0; }
  { double r0 = (W17[0]+W57[0]); tm_lane t0 = D17[0] + D57[0]; W57[0] = r0; D57[0] = t0; }
  { double r0 = (W22[0]*W19[0]); tm_lane t0 = (W19[0])*D22[0] + (W22[0])*D19[0]; W46[0] = r0; D46[0] = t0; }
  { double r0 = (W57[0]-W46[0]); tm_lane t0 = D57[0] - D46[0]; W57[0] = r0; D57[0] = t0; }
  { double r0 = (W45[0]-W8[0]); tm_lane t0 = D45[0] - D8[0]; W46[0] = r0; D46[0] = t0; }
  { double r0 = (W23[0]*W46[0]); tm_lane t0 = (W46[0])*D23[0] + (W23[0])*D46[0]; W69[0] = r0; D69[0] = t0; }
  { double r0 = (W57[0]-W69[0]); tm_lane t0 = D57[0] - D69[0]; W57[0] = r0; D57[0] = t0; }
  { double r0 = (W26[0]*W19[0]); tm_lane t0 = (W19[0])*D26[0] + (W26[0])*D19[0]; W19[0] = r0; D19[0] = t0; }
  { double r0 = (W25[0]+W19[0]); tm_lane t0 = D25[0] + D19[0]; W19[0] = r0; D19[0] = t0; }
  { double r0 = (W14[0]*W27[0]); tm_lane t0 = (W27[0])*D14[0] + (W14[0])*D27[0]; W69[0] = r0; D69[0] = t0; }
  { double r0 = (W69[0]*W52[0]); tm_lane t0 = (W52[0])*D69[0] + (W69[0])*D52[0]; W69[0] = r0; D69[0] = t0; }
  { double r0 = (W69[0]/W16[0]); tm_lane t0 = (D69[0] - r0*D16[0])/W16[0]; W69[0] = r0; D69[0] = t0; }
  { double r0 = (W19[0]-W69[0]); tm_lane t0 = D19[0] - D69[0]; W19[0] = r0; D19[0] = t0; }
  { double r0 = (W26[0]*W46[0]); tm_lane t0 = (W46[0])*D26[0] + (W26[0])*D46[0]; W46[0] = r0; D46[0] = t0; }
  { double r0 = (W28[0]+W46[0]); tm_lane t0 = D28[0] + D46[0]; W46[0] = r0; D46[0] = t0; }
  W69[0] = 21.0;
  W70[0] = 34.0;
  { double r0 = (34.0*W5[0]); W70[0] = r0; }
  { double r0 = (21.0+W70[0]); W69[0] = r0; }
  { double r0 = (((casadi_int)W69[0]) >= 0 && ((casadi_int)W69[0]) < 8194 ? (x[3] + 36)[((casadi_int)W69[0])] : NAN); W70[0] = r0; }
  W69[0] = 21.0;
  W71[0] = 34.0;
  W72[0] = 1.0;
  { double r0 = (1.0+W5[0]); W72[0] = r0; }
  { double r0 = (34.0*W72[0]); W71[0] = r0; }
  { double r0 = (21.0+W71[0]); W69[0] = r0; }
  { double r0 = (((casadi_int)W69[0]) >= 0 && ((casadi_int)W69[0]) < 8194 ? (x[3] + 36)[((casadi_int)W69[0])] : NAN); W71[0] = r0; }
  { double r0 = (W71[0]-W70[0]); W71[0] = r0; }
  { double r0 = (W9[0]*W71[0]); tm_lane t0 = (W71[0])*D9[0]; W71[0] = r0; D71[0] = t0; }
  { double r0 = (W70[0]+W71[0]); tm_lane t0 = D71[0]; W70[0] = r0; D70[0] = t0; }
  W71[0] = 22.0;
  W69[0] = 34.0;
  { double r0 = (34.0*W5[0]); W69[0] = r0; }
  { double r0 = (22.0+W69[0]); W71[0] = r0; }
  { double r0 = (((casadi_int)W71[0]) >= 0 && ((casadi_int)W71[0]) < 8194 ? (x[3] + 36)[((casadi_int)W71[0])] : NAN); W69[0] = r0; }
  W71[0] = 22.0;
  W72[0] = 34.0;
  W73[0] = 1.0;
  { double r0 = (1.0+W5[0]); W73[0] = r0; }
  { double r0 = (34.0*W73[0]); W72[0] = r0; }
  { double r0 = (22.0+W72[0]); W71[0] = r0; }
  { double r0 = (((casadi_int)W71[0]) >= 0 && ((casadi_int)W71[0]) < 8194 ? (x[3] + 36)[((casadi_int)W71[0])] : NAN); W72[0] = r0; }
  { double r0 = (W72[0]-W69[0]); W72[0] = r0; }
  { double r0 = (W9[0]*W72[0]); tm_lane t0 = (W72[0])*D9[0]; W72[0] = r0; D72[0] = t0; }
  { double r0 = (W69[0]+W72[0]); tm_lane t0 = D72[0]; W69[0] = r0; D69[0] = t0; }
  W72[0] = 23.0;
  W71[0] = 34.0;
  { double r0 = (34.0*W5[0]); W71[0] = r0; }
  { double r0 = (23.0+W71[0]); W72[0] = r0; }
  { double r0 = (((casadi_int)W72[0]) >= 0 && ((casadi_int)W72[0]) < 8194 ? (x[3] + 36)[((casadi_int)W72[0])] : NAN); W71[0] = r0; }
  W72[0] = 23.0;
  W73[0] = 34.0;
  W74[0] = 1.0;
  { double r0 = (1.0+W5[0]); W74[0] = r0; }
  { double r0 = (34.0*W74[0]); W73[0] = r0; }
  { double r0 = (23.0+W73[0]); W72[0] = r0; }
  { double r0 = (((casadi_int)W72[0]) >= 0 && ((casadi_int)W72[0]) < 8194 ? (x[3] + 36)[((casadi_int)W72[0])] : NAN); W73[0] = r0; }
  { double r0 = (W73[0]-W71[0]); W73[0] = r0; }
  { double r0 = (W9[0]*W73[0]); tm_lane t0 = (W73[0])*D9[0]; W73[0] = r0; D73[0] = t0; }
  { double r0 = (W71[0]+W73[0]); tm_lane t0 = D73[0]; W71[0] = r0; D71[0] = t0; }
  W73[0] = 0.0;
  { const double* cx[] = {W32, W58, W49, W61, W57, W19, W46, W23, W30, W14, W70, W69, W71, W73, W34, W36}; const tm_lane* cdx[] = {0, D58, D49, D61, D57, D19, D46, D23, D30, D14, D70, D69, D71, 0, D34, D36}; double* cy[] = {W72, 0, W74, W75, W76, W77, W78}; tm_lane* cdy[] = {D72, 0, D74, D75, D76, D77, D78}; tm_dual5_wheel_rail_spatial_contact_outputs(cx, cdx, cy, cdy); }
  { double r0 = (0.5*W75[0]); tm_lane t0 = (0.5)*D75[0]; W0[0] = r0; D0[0] = t0; }
  W32[0] = 0.5;
  W58[0] = (-1.0);
  W61[0] = 24.0;
  W57[0] = 34.0;
  { double r0 = (34.0*W5[0]); W57[0] = r0; }
  { double r0 = (24.0+W57[0]); W61[0] = r0; }
  { double r0 = (((casadi_int)W61[0]) >= 0 && ((casadi_int)W61[0]) < 8194 ? (x[3] + 36)[((casadi_int)W61[0])] : NAN); W57[0] = r0; }
  W61[0] = 24.0;
  W19[0] = 34.0;
  W46[0] = 1.0;
  { double r0 = (1.0+W5[0]); W46[0] = r0; }
  { double r0 = (34.0*W46[0]); W19[0] = r0; }
  { double r0 = (24.0+W19[0]); W61[0] = r0; }
  { double r0 = (((casadi_int)W61[0]) >= 0 && ((casadi_int)W61[0]) < 8194 ? (x[3] + 36)[((casadi_int)W61[0])] : NAN); W19[0] = r0; }
  { double r0 = (W19[0]-W57[0]); W19[0] = r0; }
  { double r0 = (W9[0]*W19[0]); tm_lane t0 = (W19[0])*D9[0]; W19[0] = r0; D19[0] = t0; }
  { double r0 = (W57[0]+W19[0]); tm_lane t0 = D19[0]; W57[0] = r0; D57[0] = t0; }
  { double r0 = (W4[0]-W57[0]); tm_lane t0 = D4[0] - D57[0]; W4[0] = r0; D4[0] = t0; }
  { double r0 = (W4[0]-W10[0]); tm_lane t0 = D4[0] - D10[0]; W4[0] = r0; D4[0] = t0; }
  W10[0] = 27.0;
  W57[0] = 34.0;
  { double r0 = (34.0*W5[0]); W57[0] = r0; }
  { double r0 = (27.0+W57[0]); W10[0] = r0; }
  { double r0 = (((casadi_int)W10[0]) >= 0 && ((casadi_int)W10[0]) < 8194 ? (x[3] + 36)[((casadi_int)W10[0])] : NAN); W57[0] = r0; }
  W10[0] = 27.0;
  W19[0] = 34.0;
  W61[0] = 1.0;
  { double r0 = (1.0+W5[0]); W61[0] = r0; }
  { double r0 = (34.0*W61[0]); W19[0] = r0; }
  { double r0 = (27.0+W19[0]); W10[0] = r0; }
  { double r0 = (((casadi_int)W10[0]) >= 0 && ((casadi_int)W10[0]) < 8194 ? (x[3] + 36)[((casadi_int)W10[0])] : NAN); W19[0] = r0; }
  { double r0 = (W19[0]-W57[0]); W19[0] = r0; }
  { double r0 = (W9[0]*W19[0]); tm_lane t0 = (W19[0])*D9[0]; W19[0] = r0; D19[0] = t0; }
  { double r0 = (W57[0]+W19[0]); tm_lane t0 = D19[0]; W57[0] = r0; D57[0] = t0; }
  { double r0 = (W57[0]-W8[0]); tm_lane t0 = D57[0] - D8[0]; W19[0] = r0; D19[0] = t0; }
  W10[0] = 25.0;
  W61[0] = 34.0;
  { double r0 = (34.0*W5[0]); W61[0] = r0; }
  { double r0 = (25.0+W61[0]); W10[0] = r0; }
  { double r0 = (((casadi_int)W10[0]) >= 0 && ((casadi_int)W10[0]) < 8194 ? (x[3] + 36)[((casadi_int)W10[0])] : NAN); W61[0] = r0; }
  W10[0] = 25.0;
  W46[0] = 34.0;
  W70[0] = 1.0;
  { double r0 = (1.0+W5[0]); W70[0] = r0; }
  { double r0 = (34.0*W70[0]); W46[0] = r0; }
  { double r0 = (25.0+W46[0]); W10[0] = r0; }
  { double r0 = (((casadi_int)W10[0]) >= 0 && ((casadi_int)W10[0]) < 8194 ? (x[3] + 36)[((casadi_int)W10[0])] : NAN); W46[0] = r0; }
  { double r0 = (W46[0]-W61[0]); W46[0] = r0; }
  { double r0 = (W9[0]*W46[0]); tm_lane t0 = (W46[0])*D9[0]; W46[0] = r0; D46[0] = t0; }
  { double r0 = (W61[0]+W46[0]); tm_lane t0 = D46[0]; W61[0] = r0; D61[0] = t0; }
  { double r0 = (W16[0]+W61[0]); tm_lane t0 = D16[0] + D61[0]; W46[0] = r0; D46[0] = t0; }
  W10[0] = 26.0;
  W70[0] = 34.0;
  { double r0 = (34.0*W5[0]); W70[0] = r0; }
  { double r0 = (26.0+W70[0]); W10[0] = r0; }
  { double r0 = (((casadi_int)W10[0]) >= 0 && ((casadi_int)W10[0]) < 8194 ? (x[3] + 36)[((casadi_int)W10[0])] : NAN); W70[0] = r0; }
  W10[0] = 26.0;
  W69[0] = 34.0;
  W71[0] = 1.0;
  { double r0 = (1.0+W5[0]); W71[0] = r0; }
  { double r0 = (34.0*W71[0]); W69[0] = r0; }
  { double r0 = (26.0+W69[0]); W10[0] = r0; }
  { double r0 = (((casadi_int)W10[0]) >= 0 && ((casadi_int)W10[0]) < 8194 ? (x[3] + 36)[((casadi_int)W10[0])] : NAN); W69[0] = r0; }
  { double r0 = (W69[0]-W70[0]); W69[0] = r0; }
  { double r0 = (W9[0]*W69[0]); tm_lane t0 = (W69[0])*D9[0]; W69[0] = r0; D69[0] = t0; }
  { double r0 = (W70[0]+W69[0]); tm_lane t0 = D69[0]; W70[0] = r0; D70[0] = t0; }
  { double r0 = tan(W70[0]); tm_lane t0 = D70[0]/(cos(W70[0])*cos(W70[0])); W69[0] = r0; D69[0] = t0; }
  { double r0 = (W46[0]*W69[0]); tm_lane t0 = (W69[0])*D46[0] + (W46[0])*D69[0]; W69[0] = r0; D69[0] = t0; }
  { double r0 = (W19[0]+W69[0]); tm_lane t0 = D19[0] + D69[0]; W19[0] = r0; D19[0] = t0; }
  { double r0 = (W6[0]*W19[0]); tm_lane t0 = (W19[0])*D6[0] + (W6[0])*D19[0]; W6[0] = r0; D6[0] = t0; }
  { double r0 = (W4[0]-W6[0]); tm_lane t0 = D4[0] - D6[0]; W4[0] = r0; D4[0] = t0; }
  W6[0] = 28.0;
  W19[0] = 34.0;
  { double r0 = (34.0*W5[0]); W19[0] = r0; }
  { double r0 = (28.0+W19[0]); W6[0] = r0; }
  { double r0 = (((casadi_int)W6[0]) >= 0 && ((casadi_int)W6[0]) < 8194 ? (x[3] + 36)[((casadi_int)W6[0])] : NAN); W19[0] = r0; }
  W6[0] = 28.0;
  W69[0] = 34.0;
  W10[0] = 1.0;
  { double r0 = (1.0+W5[0]); W10[0] = r0; }
  { double r0 = (34.0*W10[0]); W69[0] = r0; }
  { double r0 = (28.0+W69[0]); W6[0] = r0; }
  { double r0 = (((casadi_int)W6[0]) >= 0 && ((casadi_int)W6[0]) < 8194 ? (x[3] + 36)[((casadi_int)W6[0])] : NAN); W69[0] = r0; }
  { double r0 = (W69[0]-W19[0]); W69[0] = r0; }
  { double r0 = (W9[0]*W69[0]); tm_lane t0 = (W69[0])*D9[0]; W69[0] = r0; D69[0] = t0; }
  { double r0 = (W19[0]+W69[0]); tm_lane t0 = D69[0]; W19[0] = r0; D19[0] = t0; }
  W69[0] = 1.0;
  { double r0 = (W61[0]+W16[0]); tm_lane t0 = D61[0] + D16[0]; W61[0] = r0; D61[0] = t0; }
  { double r0 = (W61[0]/W16[0]); tm_lane t0 = (D61[0] - r0*D16[0])/W16[0]; W6[0] = r0; D6[0] = t0; }
  { double r0 = (1.0-W6[0]); tm_lane t0 = -D6[0]; W69[0] = r0; D69[0] = t0; }
  { double r0 = (W14[0]*W69[0]); tm_lane t0 = (W69[0])*D14[0] + (W14[0])*D69[0]; W69[0] = r0; D69[0] = t0; }
  { double r0 = (W17[0]+W69[0]); tm_lane t0 = D17[0] + D69[0]; W17[0] = r0; D17[0] = t0; }
  { double r0 = (W22[0]*W46[0]); tm_lane t0 = (W46[0])*D22[0] + (W22[0])*D46[0]; W22[0] = r0; D22[0] = t0; }
  { double r0 = (W17[0]-W22[0]); tm_lane t0 = D17[0] - D22[0]; W17[0] = r0; D17[0] = t0; }
  { double r0 = (W57[0]-W8[0]); tm_lane t0 = D57[0] - D8[0]; W57[0] = r0; D57[0] = t0; }
  { double r0 = (W23[0]*W57[0]); tm_lane t0 = (W57[0])*D23[0] + (W23[0])*D57[0]; W22[0] = r0; D22[0] = t0; }
  { double r0 = (W17[0]-W22[0]); tm_lane t0 = D17[0] - D22[0]; W17[0] = r0; D17[0] = t0; }
  { double r0 = (W26[0]*W46[0]); tm_lane t0 = (W46[0])*D26[0] + (W26[0])*D46[0]; W46[0] = r0; D46[0] = t0; }
  { double r0 = (W25[0]+W46[0]); tm_lane t0 = D25[0] + D46[0]; W25[0] = r0; D25[0] = t0; }
  { double r0 = (W14[0]*W27[0]); tm_lane t0 = (W27[0])*D14[0] + (W14[0])*D27[0]; W27[0] = r0; D27[0] = t0; }
  { double r0 = (W27[0]*W61[0]); tm_lane t0 = (W61[0])*D27[0] + (W27[0])*D61[0]; W27[0] = r0; D27[0] = t0; }
  { double r0 = (W27[0]/W16[0]); tm_lane t0 = (D27[0] - r0*D16[0])/W16[0]; W27[0] = r0; D27[0] = t0; }
  { double r0 = (W25[0]-W27[0]); tm_lane t0 = D25[0] - D27[0]; W25[0] = r0; D25[0] = t0; }
  { double r0 = (W26[0]*W57[0]); tm_lane t0 = (W57[0])*D26[0] + (W26[0])*D57[0]; W26[0] = r0; D26[0] = t0; }
  { double r0 = (W28[0]+W26[0]); tm_lane t0 = D28[0] + D26[0]; W28[0] = r0; D28[0] = t0; }
  W26[0] = 29.0;
  W57[0] = 34.0;
  { double r0 = (34.0*W5[0]); W57[0] = r0; }
  { double r0 = (29.0+W57[0]); W26[0] = r0; }
  { double r0 = (((casadi_int)W26[0]) >= 0 && ((casadi_int)W26[0]) < 8194 ? (x[3] + 36)[((casadi_int)W26[0])] : NAN); W57[0] = r0; }
  W26[0] = 29.0;
  W27[0] = 34.0;
  W61[0] = 1.0;
  { double r0 = (1.0+W5[0]); W61[0] = r0; }
  { double r0 = (34.0*W61[0]); W27[0] = r0; }
  { double r0 = (29.0+W27[0]); W26[0] = r0; }
  { double r0 = (((casadi_int)W26[0]) >= 0 && ((casadi_int)W26[0]) < 8194 ? (x[3] + 36)[((casadi_int)W26[0])] : NAN); W27[0] = r0; }
  { double r0 = (W27[0]-W57[0]); W27[0] = r0; }
  { double r0 = (W9[0]*W27[0]); tm_lane t0 = (W27[0])*D9[0]; W27[0] = r0; D27[0] = t0; }
  { double r0 = (W57[0]+W27[0]); tm_lane t0 = D27[0]; W57[0] = r0; D57[0] = t0; }
  W27[0] = 30.0;
  W26[0] = 34.0;
  { double r0 = (34.0*W5[0]); W26[0] = r0; }
  { double r0 = (30.0+W26[0]); W27[0] = r0; }
  { double r0 = (((casadi_int)W27[0]) >= 0 && ((casadi_int)W27[0]) < 8194 ? (x[3] + 36)[((casadi_int)W27[0])] : NAN); W26[0] = r0; }
  W27[0] = 30.0;
  W61[0] = 34.0;
  W46[0] = 1.0;
  { double r0 = (1.0+W5[0]); W46[0] = r0; }
  { double r0 = (34.0*W46[0]); W61[0] = r0; }
  { double r0 = (30.0+W61[0]); W27[0] = r0; }
  { double r0 = (((casadi_int)W27[0]) >= 0 && ((casadi_int)W27[0]) < 8194 ? (x[3] + 36)[((casadi_int)W27[0])] : NAN); W61[0] = r0; }
  { double r0 = (W61[0]-W26[0]); W61[0] = r0; }
  { double r0 = (W9[0]*W61[0]); tm_lane t0 = (W61[0])*D9[0]; W61[0] = r0; D61[0] = t0; }
  { double r0 = (W26[0]+W61[0]); tm_lane t0 = D61[0]; W26[0] = r0; D26[0] = t0; }
  W61[0] = 31.0;
  W27[0] = 34.0;
  { double r0 = (34.0*W5[0]); W27[0] = r0; }
  { double r0 = (31.0+W27[0]); W61[0] = r0; }
  { double r0 = (((casadi_int)W61[0]) >= 0 && ((casadi_int)W61[0]) < 8194 ? (x[3] + 36)[((casadi_int)W61[0])] : NAN); W27[0] = r0; }
  W61[0] = 31.0;
  W46[0] = 34.0;
  W22[0] = 1.0;
  { double r0 = (1.0+W5[0]); W22[0] = r0; }
  { double r0 = (34.0*W22[0]); W46[0] = r0; }
  { double r0 = (31.0+W46[0]); W61[0] = r0; }
  { double r0 = (((casadi_int)W61[0]) >= 0 && ((casadi_int)W61[0]) < 8194 ? (x[3] + 36)[((casadi_int)W61[0])] : NAN); W46[0] = r0; }
  { double r0 = (W46[0]-W27[0]); W46[0] = r0; }
  { double r0 = (W9[0]*W46[0]); tm_lane t0 = (W46[0])*D9[0]; W9[0] = r0; D9[0] = t0; }
  { double r0 = (W27[0]+W9[0]); tm_lane t0 = D9[0]; W27[0] = r0; D27[0] = t0; }
  W9[0] = 0.0;
  { const double* cx[] = {W58, W4, W70, W19, W17, W25, W28, W23, W30, W14, W57, W26, W27, W9, W34, W36}; const tm_lane* cdx[] = {0, D4, D70, D19, D17, D25, D28, D23, D30, D14, D57, D26, D27, 0, D34, D36}; double* cy[] = {W46, 0, W61, W22, 0, 0, 0}; tm_lane* cdy[] = {D46, 0, D61, D22, 0, 0, 0}; tm_dual6_wheel_rail_spatial_contact_outputs(cx, cdx, cy, cdy); }
  { double r0 = (0.5*W22[0]); tm_lane t0 = (0.5)*D22[0]; W32[0] = r0; D32[0] = t0; }
  { double r0 = (W0[0]+W32[0]); tm_lane t0 = D0[0] + D32[0]; W58[0] = r0; D58[0] = t0; }
  W4[0] = (-0.5);
  { double r0 = ((-0.5)*W39[0]); tm_lane t0 = ((-0.5))*D39[0]; W4[0] = r0; D4[0] = t0; }
  { double r0 = (W58[0]+W4[0]); tm_lane t0 = D58[0] + D4[0]; W58[0] = r0; D58[0] = t0; }
  W4[0] = (-0.5);
  { double r0 = ((-0.5)*W44[0]); tm_lane t0 = ((-0.5))*D44[0]; W4[0] = r0; D4[0] = t0; }
  { double r0 = (W58[0]+W4[0]); tm_lane t0 = D58[0] + D4[0]; W58[0] = r0; D58[0] = t0; }
  W4[0] = 1e-06;
  W70[0] = 0.5;
  { double r0 = (0.5*W39[0]); tm_lane t0 = (0.5)*D39[0]; W70[0] = r0; D70[0] = t0; }
  { double r0 = (1e-06+W70[0]); tm_lane t0 = D70[0]; W4[0] = r0; D4[0] = t0; }
  W39[0] = 0.5;
  { double r0 = (0.5*W44[0]); tm_lane t0 = (0.5)*D44[0]; W39[0] = r0; D39[0] = t0; }
  { double r0 = (W4[0]+W39[0]); tm_lane t0 = D4[0] + D39[0]; W4[0] = r0; D4[0] = t0; }
  { double r0 = (W4[0]+W0[0]); tm_lane t0 = D4[0] + D0[0]; W4[0] = r0; D4[0] = t0; }
  { double r0 = (W4[0]+W32[0]); tm_lane t0 = D4[0] + D32[0]; W4[0] = r0; D4[0] = t0; }
  { double r0 = (W58[0]/W4[0]); tm_lane t0 = (D58[0] - r0*D4[0])/W4[0]; W58[0] = r0; D58[0] = t0; }
  y[0][6] = W58[0];
  dy[0][6] = D58[0];
  W58[0] = 0.5;
  W32[0] = (-1.0);
  W0[0] = 33.0;
  W44[0] = 34.0;
  { double r0 = (34.0*W3[0]); W44[0] = r0; }
  { double r0 = (33.0+W44[0]); W0[0] = r0; }
  { double r0 = (((casadi_int)W0[0]) >= 0 && ((casadi_int)W0[0]) < 8194 ? (x[3] + 36)[((casadi_int)W0[0])] : NAN); W44[0] = r0; }
  W0[0] = 33.0;
  W19[0] = 34.0;
  W17[0] = 1.0;
  { double r0 = (1.0+W3[0]); W17[0] = r0; }
  { double r0 = (34.0*W17[0]); W19[0] = r0; }
  { double r0 = (33.0+W19[0]); W0[0] = r0; }
  { double r0 = (((casadi_int)W0[0]) >= 0 && ((casadi_int)W0[0]) < 8194 ? (x[3] + 36)[((casadi_int)W0[0])] : NAN); W19[0] = r0; }
  { double r0 = (W19[0]-W44[0]); W19[0] = r0; }
  { double r0 = (W20[0]*W19[0]); tm_lane t0 = (W19[0])*D20[0]; W19[0] = r0; D19[0] = t0; }
  { double r0 = (W44[0]+W19[0]); tm_lane t0 = D19[0]; W44[0] = r0; D44[0] = t0; }
  W19[0] = 16.0;
  W0[0] = 34.0;
  { double r0 = (34.0*W3[0]); W0[0] = r0; }
  { double r0 = (16.0+W0[0]); W19[0] = r0; }
  { double r0 = (((casadi_int)W19[0]) >= 0 && ((casadi_int)W19[0]) < 8194 ? (x[3] + 36)[((casadi_int)W19[0])] : NAN); W0[0] = r0; }
  W19[0] = 16.0;
  W17[0] = 34.0;
  W25[0] = 1.0;
  { double r0 = (1.0+W3[0]); W25[0] = r0; }
  { double r0 = (34.0*W25[0]); W17[0] = r0; }
  { double r0 = (16.0+W17[0]); W19[0] = r0; }
  { double r0 = (((casadi_int)W19[0]) >= 0 && ((casadi_int)W19[0]) < 8194 ? (x[3] + 36)[((casadi_int)W19[0])] : NAN); W17[0] = r0; }
  { double r0 = (W17[0]-W0[0]); W17[0] = r0; }
  { double r0 = (W20[0]*W17[0]); tm_lane t0 = (W17[0])*D20[0]; W17[0] = r0; D17[0] = t0; }
  { double r0 = (W0[0]+W17[0]); tm_lane t0 = D17[0]; W0[0] = r0; D0[0] = t0; }
  { double r0 = (W44[0]-W0[0]); tm_lane t0 = D44[0] - D0[0]; W0[0] = r0; D0[0] = t0; }
  { double r0 = (W0[0]-W24[0]); tm_lane t0 = D0[0] - D24[0]; W0[0] = r0; D0[0] = t0; }
  W17[0] = 32.0;
  W19[0] = 34.0;
  { double r0 = (34.0*W3[0]); W19[0] = r0; }
  { double r0 = (32.0+W19[0]); W17[0] = r0; }
  { double r0 = (((casadi_int)W17[0]) >= 0 && ((casadi_int)W17[0]) < 8194 ? (x[3] + 36)[((casadi_int)W17[0])] : NAN); W19[0] = r0; }
  W17[0] = 32.0;
  W25[0] = 34.0;
  W28[0] = 1.0;
  { double r0 = (1.0+W3[0]); W28[0] = r0; }
  { double r0 = (34.0*W28[0]); W25[0] = r0; }
  { double r0 = (32.0+W25[0]); W17[0] = r0; }
  { double r0 = (((casadi_int)W17[0]) >= 0 && ((casadi_int)W17[0]) < 8194 ? (x[3] + 36)[((casadi_int)W17[0])] : NAN); W25[0] = r0; }
  { double r0 = (W25[0]-W19[0]); W25[0] = r0; }
  { double r0 = (W20[0]*W25[0]); tm_lane t0 = (W25[0])*D20[0]; W25[0] = r0; D25[0] = t0; }
  { double r0 = (W19[0]+W25[0]); tm_lane t0 = D25[0]; W19[0] = r0; D19[0] = t0; }
  { double r0 = (W31[0]-W19[0]); tm_lane t0 = D31[0] - D19[0]; W31[0] = r0; D31[0] = t0; }
  W19[0] = 19.0;
  W25[0] = 34.0;
  { double r0 = (34.0*W3[0]); W25[0] = r0; }
  { double r0 = (19.0+W25[0]); W19[0] = r0; }
  { double r0 = (((casadi_int)W19[0]) >= 0 && ((casadi_int)W19[0]) < 8194 ? (x[3] + 36)[((casadi_int)W19[0])] : NAN); W25[0] = r0; }
  W19[0] = 19.0;
  W17[0] = 34.0;
  W28[0] = 1.0;
  { double r0 = (1.0+W3[0]); W28[0] = r0; }
  { double r0 = (34.0*W28[0]); W17[0] = r0; }
  { double r0 = (19.0+W17[0]); W19[0] = r0; }
  { double r0 = (((casadi_int)W19[0]) >= 0 && ((casadi_int)W19[0]) < 8194 ? (x[3] + 36)[((casadi_int)W19[0])] : NAN); W17[0] = r0; }
  { double r0 = (W17[0]-W25[0]); W17[0] = r0; }
  { double r0 = (W20[0]*W17[0]); tm_lane t0 = (W17[0])*D20[0]; W17[0] = r0; D17[0] = t0; }
  { double r0 = (W25[0]+W17[0]); tm_lane t0 = D17[0]; W25[0] = r0; D25[0] = t0; }
  { double r0 = (W25[0]-W15[0]); tm_lane t0 = D25[0] - D15[0]; W17[0] = r0; D17[0] = t0; }
  W19[0] = 17.0;
  W28[0] = 34.0;
  { double r0 = (34.0*W3[0]); W28[0] = r0; }
  { double r0 = (17.0+W28[0]); W19[0] = r0; }
  { double r0 = (((casadi_int)W19[0]) >= 0 && ((casadi_int)W19[0]) < 8194 ? (x[3] + 36)[((casadi_int)W19[0])] : NAN); W28[0] = r0; }
  W19[0] = 17.0;
  W23[0] = 34.0;
  W30[0] = 1.0;
  { double r0 = (1.0+W3[0]); W30[0] = r0; }
  { double r0 = (34.0*W30[0]); W23[0] = r0; }
  { double r0 = (17.0+W23[0]); W19[0] = r0; }
  { double r0 = (((casadi_int)W19[0]) >= 0 && ((casadi_int)W19[0]) < 8194 ? (x[3] + 36)[((casadi_int)W19[0])] : NAN); W23[0] = r0; }
  { double r0 = (W23[0]-W28[0]); W23[0] = r0; }
  { double r0 = (W20[0]*W23[0]); tm_lane t0 = (W23[0])*D20[0]; W23[0] = r0; D23[0] = t0; }
  { double r0 = (W28[0]+W23[0]); tm_lane t0 = D23[0]; W28[0] = r0; D28[0] = t0; }
  { double r0 = (W16[0]+W28[0]); tm_lane t0 = D16[0] + D28[0]; W23[0] = r0; D23[0] = t0; }
  W19[0] = 18.0;
  W30[0] = 34.0;
  { double r0 = (34.0*W3[0]); W30[0] = r0; }
  { double r0 = (18.0+W30[0]); W19[0] = r0; }
  { double r0 = (((casadi_int)W19[0]) >= 0 && ((casadi_int)W19[0]) < 8194 ? (x[3] + 36)[((casadi_int)W19[0])] : NAN); W30[0] = r0; }
  W19[0] = 18.0;
  W57[0] = 34.0;
  W26[0] = 1.0;
  { double r0 = (1.0+W3[0]); W26[0] = r0; }
  { double r0 = (34.0*W26[0]); W57[0] = r0; }
  { double r0 = (18.0+W57[0]); W19[0] = r0; }
  { double r0 = (((casadi_int)W19[0]) >= 0 && ((casadi_int)W19[0]) < 8194 ? (x[3] + 36)[((casadi_int)W19[0])] : NAN); W57[0] = r0; }
  { double r0 = (W57[0]-W30[0]); W57[0] = r0; }
  { double r0 = (W20[0]*W57[0]); tm_lane t0 = (W57[0])*D20[0]; W57[0] = r0; D57[0] = t0; }
  { double r0 = (W30[0]+W57[0]); tm_lane t0 = D57[0]; W30[0] = r0; D30[0] = t0; }
  { double r0 = tan(W30[0]); tm_lane t0 = D30[0]/(cos(W30[0])*cos(W30[0])); W57[0] = r0; D57[0] = t0; }
  { double r0 = (W23[0]*W57[0]); tm_lane t0 = (W57[0])*D23[0] + (W23[0])*D57[0]; W57[0] = r0; D57[0] = t0; }
  { double r0 = (W17[0]+W57[0]); tm_lane t0 = D17[0] + D57[0]; W17[0] = r0; D17[0] = t0; }
  { double r0 = (W31[0]*W17[0]); tm_lane t0 = (W17[0])*D31[0] + (W31[0])*D17[0]; W17[0] = r0; D17[0] = t0; }
  { double r0 = (W0[0]-W17[0]); tm_lane t0 = D0[0] - D17[0]; W0[0] = r0; D0[0] = t0; }
  W17[0] = 20.0;
  W57[0] = 34.0;
  { double r0 = (34.0*W3[0]); W57[0] = r0; }
  { double r0 = (20.0+W57[0]); W17[0] = r0; }
  { double r0 = (((casadi_int)W17[0]) >= 0 && ((casadi_int)W17[0]) < 8194 ? (x[3] + 36)[((casadi_int)W17[0])] : NAN); W57[0] = r0; }
  W17[0] = 20.0;
  W19[0] = 34.0;
  W26[0] = 1.0;
  { double r0 = (1.0+W3[0]); W26[0] = r0; }
  { double r0 = (34.0*W26[0]); W19[0] = r0; }
  { double r0 = (20.0+W19[0]); W17[0] = r0; }
  { double r0 = (((casadi_int)W17[0]) >= 0 && ((casadi_int)W17[0]) < 8194 ? (x[3] + 36)[((casadi_int)W17[0])] : NAN); W19[0] = r0; }
  { double r0 = (W19[0]-W57[0]); W19[0] = r0; }
  { double r0 = (W20[0]*W19[0]); tm_lane t0 = (W19[0])*D20[0]; W19[0] = r0; D19[0] = t0; }
  { double r0 = (W57[0]+W19[0]); tm_lane t0 = D19[0]; W57[0] = r0; D57[0] = t0; }
  W19[0] = 1.0;
  { double r0 = (W28[0]+W16[0]); tm_lane t0 = D28[0] + D16[0]; W28[0] = r0; D28[0] = t0; }
  { double r0 = (W28[0]/W16[0]); tm_lane t0 = (D28[0] - r0*D16[0])/W16[0]; W17[0] = r0; D17[0] = t0; }
  { double r0 = (1.0-W17[0]); tm_lane t0 = -D17[0]; W19[0] = r0; D19[0] = t0; }
  { double r0 = (W14[0]*W19[0]); tm_lane t0 = (W19[0])*D14[0] + (W14[0])*D19[0]; W19[0] = r0; D19[0] = t0; }
  { double r0 = (W35[0]+W19[0]); tm_lane t0 = D35[0] + D19[0]; W19[0] = r0; D19[0] = t0; }
  { double r0 = (W50[0]*W23[0]); tm_lane t0 = (W23[0])*D50[0] + (W50[0])*D23[0]; W17[0] = r0; D17[0] = t0; }
  { double r0 = (W19[0]-W17[0]); tm_lane t0 = D19[0] - D17[0]; W19[0] = r0; D19[0] = t0; }
  { double r0 = (W25[0]-W15[0]); tm_lane t0 = D25[0] - D15[0]; W17[0] = r0; D17[0] = t0; }
  { double r0 = (W51[0]*W17[0]); tm_lane t0 = (W17[0])*D51[0] + (W51[0])*D17[0]; W26[0] = r0; D26[0] = t0; }
  { double r0 = (W19[0]-W26[0]); tm_lane t0 = D19[0] - D26[0]; W19[0] = r0; D19[0] = t0; }
  { double r0 = (W54[0]*W23[0]); tm_lane t0 = (W23[0])*D54[0] + (W54[0])*D23[0]; W23[0] = r0; D23[0] = t0; }
  { double r0 = (W53[0]+W23[0]); tm_lane t0 = D53[0] + D23[0]; W23[0] = r0; D23[0] = t0; }
  { double r0 = (W14[0]*W55[0]); tm_lane t0 = (W55[0])*D14[0] + (W14[0])*D55[0]; W26[0] = r0; D26[0] = t0; }
  { double r0 = (W26[0]*W28[0]); tm_lane t0 = (W28[0])*D26[0] + (W26[0])*D28[0]; W26[0] = r0; D26[0] = t0; }
  { double r0 = (W26[0]/W16[0]); tm_lane t0 = (D26[0] - r0*D16[0])/W16[0]; W26[0] = r0; D26[0] = t0; }
  { double r0 = (W23[0]-W26[0]); tm_lane t0 = D23[0] - D26[0]; W23[0] = r0; D23[0] = t0; }
  { double r0 = (W54[0]*W17[0]); tm_lane t0 = (W17[0])*D54[0] + (W54[0])*D17[0]; W17[0] = r0; D17[0] = t0; }
  { double r0 = (W56[0]+W17[0]); tm_lane t0 = D56[0] + D17[0]; W17[0] = r0; D17[0] = t0; }
  W26[0] = 21.0;
  W27[0] = 34.0;
  { double r0 = (34.0*W3[0]); W27[0] = r0; }
  { double r0 = (21.0+W27[0]); W26[0] = r0; }
  { double r0 = (((casadi_int)W26[0]) >= 0 && ((casadi_int)W26[0]) < 8194 ? (x[3] + 36)[((casadi_int)W26[0])] : NAN); W27[0] = r0; }
  W26[0] = 21.0;
  W9[0] = 34.0;
  W5[0] = 1.0;
  { double r0 = (1.0+W3[0]); W5[0] = r0; }
  { double r0 = (34.0*W5[0]); W9[0] = r0; }
  { double r0 = (21.0+W9[0]); W26[0] = r0; }
  { double r0 = (((casadi_int)W26[0]) >= 0 && ((casadi_int)W26[0]) < 8194 ? (x[3] + 36)[((casadi_int)W26[0])] : NAN); W9[0] = r0; }
  { double r0 = (W9[0]-W27[0]); W9[0] = r0; }
  { double r0 = (W20[0]*W9[0]); tm_lane t0 = (W9[0])*D20[0]; W9[0] = r0; D9[0] = t0; }
  { double r0 = (W27[0]+W9[0]); tm_lane t0 = D9[0]; W27[0] = r0; D27[0] = t0; }
  W9[0] = 22.0;
  W26[0] = 34.0;
  { double r0 = (34.0*W3[0]); W26[0] = r0; }
  { double r0 = (22.0+W26[0]); W9[0] = r0; }
  { double r0 = (((casadi_int)W9[0]) >= 0 && ((casadi_int)W9[0]) < 8194 ? (x[3] + 36)[((casadi_int)W9[0])] : NAN); W26[0] = r0; }
  W9[0] = 22.0;
  W5[0] = 34.0;
  W69[0] = 1.0;
  { double r0 = (1.0+W3[0]); W69[0] = r0; }
  { double r0 = (34.0*W69[0]); W5[0] = r0; }
  { double r0 = (22.0+W5[0]); W9[0] = r0; }
  { double r0 = (((casadi_int)W9[0]) >= 0 && ((casadi_int)W9[0]) < 8194 ? (x[3] + 36)[((casadi_int)W9[0])] : NAN); W5[0] = r0; }
  { double r0 = (W5[0]-W26[0]); W5[0] = r0; }
  { double r0 = (W20[0]*W5[0]); tm_lane t0 = (W5[0])*D20[0]; W5[0] = r0; D5[0] = t0; }
  { double r0 = (W26[0]+W5[0]); tm_lane t0 = D5[0]; W26[0] = r0; D26[0] = t0; }
  W5[0] = 23.0;
  W9[0] = 34.0;
  { double r0 = (34.0*W3[0]); W9[0] = r0; }
  { double r0 = (23.0+W9[0]); W5[0] = r0; }
  { double r0 = (((casadi_int)W5[0]) >= 0 && ((casadi_int)W5[0]) < 8194 ? (x[3] + 36)[((casadi_int)W5[0])] : NAN); W9[0] = r0; }
  W5[0] = 23.0;
  W69[0] = 34.0;
  W6[0] = 1.0;
  { double r0 = (1.0+W3[0]); W6[0] = r0; }
  { double r0 = (34.0*W6[0]); W69[0] = r0; }
  { double r0 = (23.0+W69[0]); W5[0] = r0; }
  { double r0 = (((casadi_int)W5[0]) >= 0 && ((casadi_int)W5[0]) < 8194 ? (x[3] + 36)[((casadi_int)W5[0])] : NAN); W69[0] = r0; }
  { double r0 = (W69[0]-W9[0]); W69[0] = r0; }
  { double r0 = (W20[0]*W69[0]); tm_lane t0 = (W69[0])*D20[0]; W69[0] = r0; D69[0] = t0; }
  { double r0 = (W9[0]+W69[0]); tm_lane t0 = D69[0]; W9[0] = r0; D9[0] = t0; }
  W69[0] = 0.0;
  { const double* cx[] = {W32, W0, W30, W57, W19, W23, W17, W51, W29, W14, W27, W26, W9, W69, W34, W36}; const tm_lane* cdx[] = {0, D0, D30, D57, D19, D23, D17, D51, D29, D14, D27, D26, D9, 0, D34, D36}; double* cy[] = {W5, 0, W6, W10, W71, W73, W79}; tm_lane* cdy[] = {D5, 0, D6, D10, D71, D73, D79}; tm_dual5_wheel_rail_spatial_contact_outputs(cx, cdx, cy, cdy); }
  { double r0 = (0.5*W10[0]); tm_lane t0 = (0.5)*D10[0]; W58[0] = r0; D58[0] = t0; }
  W32[0] = 0.5;
  W0[0] = (-1.0);
  W57[0] = 24.0;
  W19[0] = 34.0;
  { double r0 = (34.0*W3[0]); W19[0] = r0; }
  { double r0 = (24.0+W19[0]); W57[0] = r0; }
  { double r0 = (((casadi_int)W57[0]) >= 0 && ((casadi_int)W57[0]) < 8194 ? (x[3] + 36)[((casadi_int)W57[0])] : NAN); W19[0] = r0; }
  W57[0] = 24.0;
  W23[0] = 34.0;
  W17[0] = 1.0;
  { double r0 = (1.0+W3[0]); W17[0] = r0; }
  { double r0 = (34.0*W17[0]); W23[0] = r0; }
  { double r0 = (24.0+W23[0]); W57[0] = r0; }
  { double r0 = (((casadi_int)W57[0]) >= 0 && ((casadi_int)W57[0]) < 8194 ? (x[3] + 36)[((casadi_int)W57[0])] : NAN); W23[0] = r0; }
  { double r0 = (W23[0]-W19[0]); W23[0] = r0; }
  { double r0 = (W20[0]*W23[0]); tm_lane t0 = (W23[0])*D20[0]; W23[0] = r0; D23[0] = t0; }
  { double r0 = (W19[0]+W23[0]); tm_lane t0 = D23[0]; W19[0] = r0; D19[0] = t0; }
  { double r0 = (W44[0]-W19[0]); tm_lane t0 = D44[0] - D19[0]; W44[0] = r0; D44[0] = t0; }
  { double r0 = (W44[0]-W24[0]); tm_lane t0 = D44[0] - D24[0]; W44[0] = r0; D44[0] = t0; }
  W24[0] = 27.0;
  W19[0] = 34.0;
  { double r0 = (34.0*W3[0]); W19[0] = r0; }
  { double r0 = (27.0+W19[0]); W24[0] = r0; }
  { double r0 = (((casadi_int)W24[0]) >= 0 && ((casadi_int)W24[0]) < 8194 ? (x[3] + 36)[((casadi_int)W24[0])] : NAN); W19[0] = r0; }
  W24[0] = 27.0;
  W23[0] = 34.0;
  W57[0] = 1.0;
  { double r0 = (1.0+W3[0]); W57[0] = r0; }
  { double r0 = (34.0*W57[0]); W23[0] = r0; }
  { double r0 = (27.0+W23[0]); W24[0] = r0; }
  { double r0 = (((casadi_int)W24[0]) >= 0 && ((casadi_int)W24[0]) < 8194 ? (x[3] + 36)[((casadi_int)W24[0])] : NAN); W23[0] = r0; }
  { double r0 = (W23[0]-W19[0]); W23[0] = r0; }
  { double r0 = (W20[0]*W23[0]); tm_lane t0 = (W23[0])*D20[0]; W23[0] = r0; D23[0] = t0; }
  { double r0 = (W19[0]+W23[0]); tm_lane t0 = D23[0]; W19[0] = r0; D19[0] = t0; }
  { double r0 = (W19[0]-W15[0]); tm_lane t0 = D19[0] - D15[0]; W23[0] = r0; D23[0] = t0; }
  W24[0] = 25.0;
  W57[0] = 34.0;
  { double r0 = (34.0*W3[0]); W57[0] = r0; }
  { double r0 = (25.0+W57[0]); W24[0] = r0; }
  { double r0 = (((casadi_int)W24[0]) >= 0 && ((casadi_int)W24[0]) < 8194 ? (x[3] + 36)[((casadi_int)W24[0])] : NAN); W57[0] = r0; }
  W24[0] = 25.0;
  W17[0] = 34.0;
  W27[0] = 1.0;
  { double r0 = (1.0+W3[0]); W27[0] = r0; }
  { double r0 = (34.0*W27[0]); W17[0] = r0; }
  { double r0 = (25.0+W17[0]); W24[0] = r0; }
  { double r0 = (((casadi_int)W24[0]) >= 0 && ((casadi_int)W24[0]) < 8194 ? (x[3] + 36)[((casadi_int)W24[0])] : NAN); W17[0] = r0; }
  { double r0 = (W17[0]-W57[0]); W17[0] = r0; }
  { double r0 = (W20[0]*W17[0]); tm_lane t0 = (W17[0])*D20[0]; W17[0] = r0; D17[0] = t0; }
  { double r0 = (W57[0]+W17[0]); tm_lane t0 = D17[0]; W57[0] = r0; D57[0] = t0; }
  { double r0 = (W16[0]+W57[0]); tm_lane t0 = D16[0] + D57[0]; W17[0] = r0; D17[0] = t0; }
  W24[0] = 26.0;
  W27[0] = 34.0;
  { double r0 = (34.0*W3[0]); W27[0] = r0; }
  { double r0 = (26.0+W27[0]); W24[0] = r0; }
  { double r0 = (((casadi_int)W24[0]) >= 0 && ((casadi_int)W24[0]) < 8194 ? (x[3] + 36)[((casadi_int)W24[0])] : NAN); W27[0] = r0; }
  W24[0] = 26.0;
  W26[0] = 34.0;
  W9[0] = 1.0;
  { double r0 = (1.0+W3[0]); W9[0] = r0; }
  { double r0 = (34.0*W9[0]); W26[0] = r0; }
  { double r0 = (26.0+W26[0]); W24[0] = r0; }
  { double r0 = (((casadi_int)W24[0]) >= 0 && ((casadi_int)W24[0]) < 8194 ? (x[3] + 36)[((casadi_int)W24[0])] : NAN); W26[0] = r0; }
  { double r0 = (W26[0]-W27[0]); W26[0] = r0; }
  { double r0 = (W20[0]*W26[0]); tm_lane t0 = (W26[0])*D20[0]; W26[0] = r0; D26[0] = t0; }
  { double r0 = (W27[0]+W26[0]); tm_lane t0 = D26[0]; W27[0] = r0; D27[0] = t0; }
  { double r0 = tan(W27[0]); tm_lane t0 = D27[0]/(cos(W27[0])*cos(W27[0])); W26[0] = r0; D26[0] = t0; }
  { double r0 = (W17[0]*W26[0]); tm_lane t0 = (W26[0])*D17[0] + (W17[0])*D26[0]; W26[0] = r0; D26[0] = t0; }
  { double r0 = (W23[0]+W26[0]); tm_lane t0 = D23[0] + D26[0]; W23[0] = r0; D23[0] = t0; }
  { double r0 = (W31[0]*W23[0]); tm_lane t0 = (W23[0])*D31[0] + (W31[0])*D23[0]; W31[0] = r0; D31[0] = t0; }
  { double r0 = (W44[0]-W31[0]); tm_lane t0 = D44[0] - D31[0]; W44[0] = r0; D44[0] = t0; }
  W31[0] = 28.0;
  W23[0] = 34.0;
  { double r0 = (34.0*W3[0]); W23[0] = r0; }
  { double r0 = (28.0+W23[0]); W31[0] = r0; }
  { double r0 = (((casadi_int)W31[0]) >= 0 && ((casadi_int)W31[0]) < 8194 ? (x[3] + 36)[((casadi_int)W31[0])] : NAN); W23[0] = r0; }
  W31[0] = 28.0;
  W26[0] = 34.0;
  W24[0] = 1.0;
  { double r0 = (1.0+W3[0]); W24[0] = r0; }
  { double r0 = (34.0*W24[0]); W26[0] = r0; }
  { double r0 = (28.0+W26[0]); W31[0] = r0; }
  { double r0 = (((casadi_int)W31[0]) >= 0 && ((casadi_int)W31[0]) < 8194 ? (x[3] + 36)[((casadi_int)W31[0])] : NAN); W26[0] = r0; }
  { double r0 = (W26[0]-W23[0]); W26[0] = r0; }
  { double r0 = (W20[0]*W26[0]); tm_lane t0 = (W26[0])*D20[0]; W26[0] = r0; D26[0] = t0; }
  { double r0 = (W23[0]+W26[0]); tm_lane t0 = D26[0]; W23[0] = r0; D23[0] = t0; }
  W26[0] = 1.0;
  { double r0 = (W57[0]+W16[0]); tm_lane t0 = D57[0] + D16[0]; W57[0] = r0; D57[0] = t0; }
  { double r0 = (W57[0]/W16[0]); tm_lane t0 = (D57[0] - r0*D16[0])/W16[0]; W31[0] = r0; D31[0] = t0; }
  { double r0 = (1.0-W31[0]); tm_lane t0 = -D31[0]; W26[0] = r0; D26[0] = t0; }
  { double r0 = (W14[0]*W26[0]); tm_lane t0 = (W26[0])*D14[0] + (W14[0])*D26[0]; W26[0] = r0; D26[0] = t0; }
  { double r0 = (W35[0]+W26[0]); tm_lane t0 = D35[0] + D26[0]; W35[0] = r0; D35[0] = t0; }
  { double r0 = (W50[0]*W17[0]); tm_lane t0 = (W17[0])*D50[0] + (W50[0])*D17[0]; W50[0] = r0; D50[0] = t0; }
  { double r0 = (W35[0]-W50[0]); tm_lane t0 = D35[0] - D50[0]; W35[0] = r0; D35[0] = t0; }
  { double r0 = (W19[0]-W15[0]); tm_lane t0 = D19[0] - D15[0]; W19[0] = r0; D19[0] = t0; }
  { double r0 = (W51[0]*W19[0]); tm_lane t0 = (W19[0])*D51[0] + (W51[0])*D19[0]; W50[0] = r0; D50[0] = t0; }
  { double r0 = (W35[0]-W50[0]); tm_lane t0 = D35[0] - D50[0]; W35[0] = r0; D35[0] = t0; }
  { double r0 = (W54[0]*W17[0]); tm_lane t0 = (W17[0])*D54[0] + (W54[0])*D17[0]; W17[0] = r0; D17[0] = t0; }
  { double r0 = (W53[0]+W17[0]); tm_lane t0 = D53[0] + D17[0]; W53[0] = r0; D53[0] = t0; }
  { double r0 = (W14[0]*W55[0]); tm_lane t0 = (W55[0])*D14[0] + (W14[0])*D55[0]; W55[0] = r0; D55[0] = t0; }
  { double r0 = (W55[0]*W57[0]); tm_lane t0 = (W57[0])*D55[0] + (W55[0])*D57[0]; W55[0] = r0; D55[0] = t0; }
  { double r0 = (W55[0]/W16[0]); tm_lane t0 = (D55[0] - r0*D16[0])/W16[0]; W55[0] = r0; D55[0] = t0; }
  { double r0 = (W53[0]-W55[0]); tm_lane t0 = D53[0] - D55[0]; W53[0] = r0; D53[0] = t0; }
  { double r0 = (W54[0]*W19[0]); tm_lane t0 = (W19[0])*D54[0] + (W54[0])*D19[0]; W54[0] = r0; D54[0] = t0; }
  { double r0 = (W56[0]+W54[0]); tm_lane t0 = D56[0] + D54[0]; W56[0] = r0; D56[0] = t0; }
  W54[0] = 29.0;
  W19[0] = 34.0;
  { double r0 = (34.0*W3[0]); W19[0] = r0; }
  { double r0 = (29.0+W19[0]); W54[0] = r0; }
  { double r0 = (((casadi_int)W54[0]) >= 0 && ((casadi_int)W54[0]) < 8194 ? (x[3] + 36)[((casadi_int)W54[0])] : NAN); W19[0] = r0; }
  W54[0] = 29.0;
  W55[0] = 34.0;
  W16[0] = 1.0;
  { double r0 = (1.0+W3[0]); W16[0] = r0; }
  { double r0 = (34.0*W16[0]); W55[0] = r0; }
  { double r0 = (29.0+W55[0]); W54[0] = r0; }
  { double r0 = (((casadi_int)W54[0]) >= 0 && ((casadi_int)W54[0]) < 8194 ? (x[3] + 36)[((casadi_int)W54[0])] : NAN); W55[0] = r0; }
  { double r0 = (W55[0]-W19[0]); W55[0] = r0; }
  { double r0 = (W20[0]*W55[0]); tm_lane t0 = (W55[0])*D20[0]; W55[0] = r0; D55[0] = t0; }
  { double r0 = (W19[0]+W55[0]); tm_lane t0 = D55[0]; W19[0] = r0; D19[0] = t0; }
  W55[0] = 30.0;
  W54[0] = 34.0;
  { double r0 = (34.0*W3[0]); W54[0] = r0; }
  { double r0 = (30.0+W54[0]); W55[0] = r0; }
  { double r0 = (((casadi_int)W55[0]) >= 0 && ((casadi_int)W55[0]) < 8194 ? (x[3] + 36)[((casadi_int)W55[0])] : NAN); W54[0] = r0; }
  W55[0] = 30.0;
  W16[0] = 34.0;
  W57[0] = 1.0;
  { double r0 = (1.0+W3[0]); W57[0] = r0; }
  { double r0 = (34.0*W57[0]); W16[0] = r0; }
  { double r0 = (30.0+W16[0]); W55[0] = r0; }
  { double r0 = (((casadi_int)W55[0]) >= 0 && ((casadi_int)W55[0]) < 8194 ? (x[3] + 36)[((casadi_int)W55[0])] : NAN); W16[0] = r0; }
  { double r0 = (W16[0]-W54[0]); W16[0] = r0; }
  { double r0 = (W20[0]*W16[0]); tm_lane t0 = (W16[0])*D20[0]; W16[0] = r0; D16[0] = t0; }
  { double r0 = (W54[0]+W16[0]); tm_lane t0 = D16[0]; W54[0] = r0; D54[0] = t0; }
  W16[0] = 31.0;
  W55[0] = 34.0;
  { double r0 = (34.0*W3[0]); W55[0] = r0; }
  { double r0 = (31.0+W55[0]); W16[0] = r0; }
  { double r0 = (((casadi_int)W16[0]) >= 0 && ((casadi_int)W16[0]) < 8194 ? (x[3] + 36)[((casadi_int)W16[0])] : NAN); W55[0] = r0; }
  W16[0] = 31.0;
  W57[0] = 34.0;
  W17[0] = 1.0;
  { double r0 = (1.0+W3[0]); W17[0] = r0; }
  { double r0 = (34.0*W17[0]); W57[0] = r0; }
  { double r0 = (31.0+W57[0]); W16[0] = r0; }
  { double r0 = (((casadi_int)W16[0]) >= 0 && ((casadi_int)W16[0]) < 8194 ? (x[3] + 36)[((casadi_int)W16[0])] : NAN); W57[0] = r0; }
  { double r0 = (W57[0]-W55[0]); W57[0] = r0; }
  { double r0 = (W20[0]*W57[0]); tm_lane t0 = (W57[0])*D20[0]; W20[0] = r0; D20[0] = t0; }
  { double r0 = (W55[0]+W20[0]); tm_lane t0 = D20[0]; W55[0] = r0; D55[0] = t0; }
  W20[0] = 0.0;
  { const double* cx[] = {W0, W44, W27, W23, W35, W53, W56, W51, W29, W14, W19, W54, W55, W20, W34, W36}; const tm_lane* cdx[] = {0, D44, D27, D23, D35, D53, D56, D51, D29, D14, D19, D54, D55, 0, D34, D36}; double* cy[] = {W57, 0, W16, W17, 0, 0, 0}; tm_lane* cdy[] = {D57, 0, D16, D17, 0, 0, 0}; tm_dual6_wheel_rail_spatial_contact_outputs(cx, cdx, cy, cdy); }
  { double r0 = (0.5*W17[0]); tm_lane t0 = (0.5)*D17[0]; W32[0] = r0; D32[0] = t0; }
  { double r0 = (W58[0]+W32[0]); tm_lane t0 = D58[0] + D32[0]; W0[0] = r0; D0[0] = t0; }
  W44[0] = (-0.5);
  { double r0 = ((-0.5)*W63[0]); tm_lane t0 = ((-0.5))*D63[0]; W44[0] = r0; D44[0] = t0; }
  { double r0 = (W0[0]+W44[0]); tm_lane t0 = D0[0] + D44[0]; W0[0] = r0; D0[0] = t0; }
  W44[0] = (-0.5);
  { double r0 = ((-0.5)*W68[0]); tm_lane t0 = ((-0.5))*D68[0]; W44[0] = r0; D44[0] = t0; }
  { double r0 = (W0[0]+W44[0]); tm_lane t0 = D0[0] + D44[0]; W0[0] = r0; D0[0] = t0; }
  W44[0] = 1e-06;
  W27[0] = 0.5;
  { double r0 = (0.5*W63[0]); tm_lane t0 = (0.5)*D63[0]; W27[0] = r0; D27[0] = t0; }
  { double r0 = (1e-06+W27[0]); tm_lane t0 = D27[0]; W44[0] = r0; D44[0] = t0; }
  W63[0] = 0.5;
  { double r0 = (0.5*W68[0]); tm_lane t0 = (0.5)*D68[0]; W63[0] = r0; D63[0] = t0; }
  { double r0 = (W44[0]+W63[0]); tm_lane t0 = D44[0] + D63[0]; W44[0] = r0; D44[0] = t0; }
  { double r0 = (W44[0]+W58[0]); tm_lane t0 = D44[0] + D58[0]; W44[0] = r0; D44[0] = t0; }
  { double r0 = (W44[0]+W32[0]); tm_lane t0 = D44[0] + D32[0]; W44[0] = r0; D44[0] = t0; }
  { double r0 = (W0[0]/W44[0]); tm_lane t0 = (D0[0] - r0*D44[0])/W44[0]; W0[0] = r0; D0[0] = t0; }
  y[0][7] = W0[0];
  dy[0][7] = D0[0];
  y[0][8] = W37[0];
  dy[0][8] = D37[0];
  y[0][9] = W60[0];
  dy[0][9] = D60[0];
  y[0][10] = W33[0];
  dy[0][10] = D33[0];
  y[0][11] = W59[0];
  dy[0][11] = D59[0];
  y[0][12] = W40[0];
  dy[0][12] = D40[0];
  y[0][13] = W64[0];
  dy[0][13] = D64[0];
  y[0][14] = W41[0];
  dy[0][14] = D41[0];
  y[0][15] = W65[0];
  dy[0][15] = D65[0];
  y[0][16] = W42[0];
  dy[0][16] = D42[0];
  y[0][17] = W66[0];
  dy[0][17] = D66[0];
  y[0][18] = W18[0];
  dy[0][18] = D18[0];
  y[0][19] = W48[0];
  dy[0][19] = D48[0];
  y[0][20] = W11[0];
  dy[0][20] = D11[0];
  y[0][21] = W12[0];
  dy[0][21] = D12[0];
  y[0][22] = W13[0];
  dy[0][22] = D13[0];
  y[0][23] = W47[0];
  dy[0][23] = D47[0];
  { double r0 = (W75[0]+W22[0]); tm_lane t0 = D75[0] + D22[0]; W47[0] = r0; D47[0] = t0; }
  y[0][24] = W47[0];
  dy[0][24] = D47[0];
  { double r0 = (W10[0]+W17[0]); tm_lane t0 = D10[0] + D17[0]; W47[0] = r0; D47[0] = t0; }
  y[0][25] = W47[0];
  dy[0][25] = D47[0];
  { double r0 = (W74[0]+W61[0]); tm_lane t0 = D74[0] + D61[0]; W47[0] = r0; D47[0] = t0; }
  y[0][26] = W47[0];
  dy[0][26] = D47[0];
  { double r0 = (W6[0]+W16[0]); tm_lane t0 = D6[0] + D16[0]; W13[0] = r0; D13[0] = t0; }
  y[0][27] = W13[0];
  dy[0][27] = D13[0];
  W12[0] = 1e-06;
  { double r0 = (1e-06+W75[0]); tm_lane t0 = D75[0]; W12[0] = r0; D12[0] = t0; }
  { double r0 = (W12[0]+W22[0]); tm_lane t0 = D12[0] + D22[0]; W12[0] = r0; D12[0] = t0; }
  { double r0 = (W47[0]/W12[0]); tm_lane t0 = (D47[0] - r0*D12[0])/W12[0]; W47[0] = r0; D47[0] = t0; }
  y[0][28] = W47[0];
  dy[0][28] = D47[0];
  W47[0] = 1e-06;
  { double r0 = (1e-06+W10[0]); tm_lane t0 = D10[0]; W47[0] = r0; D47[0] = t0; }
  { double r0 = (W47[0]+W17[0]); tm_lane t0 = D47[0] + D17[0]; W47[0] = r0; D47[0] = t0; }
  { double r0 = (W13[0]/W47[0]); tm_lane t0 = (D13[0] - r0*D47[0])/W47[0]; W13[0] = r0; D13[0] = t0; }
  y[0][29] = W13[0];
  dy[0][29] = D13[0];
  { double r0 = (W70[0]+W39[0]); tm_lane t0 = D70[0] + D39[0]; W70[0] = r0; D70[0] = t0; }
  W39[0] = (-0.5);
  { double r0 = ((-0.5)*W75[0]); tm_lane t0 = ((-0.5))*D75[0]; W39[0] = r0; D39[0] = t0; }
  { double r0 = (W70[0]+W39[0]); tm_lane t0 = D70[0] + D39[0]; W70[0] = r0; D70[0] = t0; }
  W39[0] = (-0.5);
  { double r0 = ((-0.5)*W22[0]); tm_lane t0 = ((-0.5))*D22[0]; W39[0] = r0; D39[0] = t0; }
  { double r0 = (W70[0]+W39[0]); tm_lane t0 = D70[0] + D39[0]; W70[0] = r0; D70[0] = t0; }
  { double r0 = (W70[0]/W4[0]); tm_lane t0 = (D70[0] - r0*D4[0])/W4[0]; W70[0] = r0; D70[0] = t0; }
  y[0][30] = W70[0];
  dy[0][30] = D70[0];
  { double r0 = (W27[0]+W63[0]); tm_lane t0 = D27[0] + D63[0]; W27[0] = r0; D27[0] = t0; }
  W63[0] = (-0.5);
  { double r0 = ((-0.5)*W10[0]); tm_lane t0 = ((-0.5))*D10[0]; W63[0] = r0; D63[0] = t0; }
  { double r0 = (W27[0]+W63[0]); tm_lane t0 = D27[0] + D63[0]; W27[0] = r0; D27[0] = t0; }
  W63[0] = (-0.5);
  { double r0 = ((-0.5)*W17[0]); tm_lane t0 = ((-0.5))*D17[0]; W63[0] = r0; D63[0] = t0; }
  { double r0 = (W27[0]+W63[0]); tm_lane t0 = D27[0] + D63[0]; W27[0] = r0; D27[0] = t0; }
  { double r0 = (W27[0]/W44[0]); tm_lane t0 = (D27[0] - r0*D44[0])/W44[0]; W27[0] = r0; D27[0] = t0; }
  y[0][31] = W27[0];
  dy[0][31] = D27[0];
  y[0][32] = W72[0];
  dy[0][32] = D72[0];
  y[0][33] = W5[0];
  dy[0][33] = D5[0];
  y[0][34] = W46[0];
  dy[0][34] = D46[0];
  y[0][35] = W57[0];
  dy[0][35] = D57[0];
  y[0][36] = W76[0];
  dy[0][36] = D76[0];
  y[0][37] = W71[0];
  dy[0][37] = D71[0];
  y[0][38] = W77[0];
  dy[0][38] = D77[0];
  y[0][39] = W73[0];
  dy[0][39] = D73[0];
  y[0][40] = W78[0];
  dy[0][40] = D78[0];
  y[0][41] = W79[0];
  dy[0][41] = D79[0];
  y[0][42] = W49[0];
  dy[0][42] = D49[0];
  y[0][43] = W30[0];
  dy[0][43] = D30[0];
  y[0][44] = W45[0];
  dy[0][44] = D45[0];
  y[0][45] = W25[0];
  dy[0][45] = D25[0];
  y[0][46] = W52[0];
  dy[0][46] = D52[0];
  y[0][47] = W28[0];
  dy[0][47] = D28[0];
  { double r0 = (W38[0]+W43[0]); tm_lane t0 = D38[0] + D43[0]; W38[0] = r0; D38[0] = t0; }
  { double r0 = (W38[0]+W74[0]); tm_lane t0 = D38[0] + D74[0]; W38[0] = r0; D38[0] = t0; }
  { double r0 = (W38[0]+W61[0]); tm_lane t0 = D38[0] + D61[0]; W38[0] = r0; D38[0] = t0; }
  y[0][48] = W38[0];
  dy[0][48] = D38[0];
  { double r0 = (W62[0]+W67[0]); tm_lane t0 = D62[0] + D67[0]; W62[0] = r0; D62[0] = t0; }
  { double r0 = (W62[0]+W6[0]); tm_lane t0 = D62[0] + D6[0]; W62[0] = r0; D62[0] = t0; }
  { double r0 = (W62[0]+W16[0]); tm_lane t0 = D62[0] + D16[0]; W62[0] = r0; D62[0] = t0; }
  y[0][49] = W62[0];
  dy[0][49] = D62[0];
  y[0][50] = W8[0];
  dy[0][50] = D8[0];
  y[0][51] = W15[0];
  dy[0][51] = D15[0];
}

/* the tangent Zhai loop: S samples of `decimation` dual steps each (symbolic/codegen/tangent_linear.py) */
static int tm_tangent_chunk(const casadi_real** arg, casadi_real** res, int decimation) {
  enum { N = 18, NC = 55, NB = 36, NY = 52, M = 4, S = 50 };
  double c[NC], c_next[NC], t, dt, y_row[NY];
  tm_lane T[3 * N], T_next[3 * N], DP[NB], dy_row[NY];
  const double* p = arg[3];
  int i, j, s, k;
  for (i = 0; i < NC; ++i) c[i] = arg[0] ? arg[0][i] : 0.;
  for (i = 0; i < 3 * N; ++i) for (j = 0; j < M; ++j) T[i][j] = arg[1] ? arg[1][i + 3 * N * j] : 0.;
  dt = arg[2] ? arg[2][0] : 0.;
  for (i = 0; i < NB; ++i) for (j = 0; j < M; ++j) DP[i][j] = arg[4] ? arg[4][i + NB * j] : 0.;
  for (s = 0; s < S; ++s) {
    for (k = 0; k < decimation; ++k) {
      const double* x[3] = {c, &dt, p};
      const tm_lane* dx[3] = {T, 0, DP};
      double* y[1] = {c_next};
      tm_lane* dy[1] = {T_next};
      tm_dual0_step_zhai(x, dx, y, dy);
      memcpy(c, c_next, sizeof c);
      memcpy(T, T_next, sizeof T);
    }
    t = c[3 * N] * dt;
    {
      const double* x[] = {c, c + N, &t, p};
      const tm_lane* dx[] = {T, T + N, 0, DP};
      double* y[] = {y_row};
      tm_lane* dy[] = {dy_row};
      tm_dual5_outputs(x, dx, y, dy);
    }
    if (res[2]) {
      double* row = res[2] + (casadi_int)s * 89;
      row[0] = t;
      for (i = 0; i < 2 * N; ++i) row[1 + i] = c[i];
      for (i = 0; i < NY; ++i) row[1 + 2 * N + i] = y_row[i];
    }
    if (res[3]) for (j = 0; j < M; ++j) {
      double* col = res[3] + ((casadi_int)s * M + j) * 88;
      for (i = 0; i < 2 * N; ++i) col[i] = T[i][j];
      for (i = 0; i < NY; ++i) col[2 * N + i] = dy_row[i][j];
    }
  }
  if (res[0]) for (i = 0; i < NC; ++i) res[0][i] = c[i];
  if (res[1]) for (i = 0; i < 3 * N; ++i) for (j = 0; j < M; ++j) res[1][i + 3 * N * j] = T[i][j];
  return 0;
}
static const casadi_int tm_chunk_sp0[] = {55, 1, 1};
static const casadi_int tm_chunk_sp1[] = {54, 4, 1};
static const casadi_int tm_chunk_sp2[] = {1, 1, 1};
static const casadi_int tm_chunk_sp3[] = {8231, 1, 1};
static const casadi_int tm_chunk_sp4[] = {36, 4, 1};
static const casadi_int tm_chunk_sp5[] = {55, 1, 1};
static const casadi_int tm_chunk_sp6[] = {54, 4, 1};
static const casadi_int tm_chunk_sp7[] = {89, 50, 1};
static const casadi_int tm_chunk_sp8[] = {88, 200, 1};

CASADI_SYMBOL_EXPORT int tangent_chunk_zhai_1(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  (void)iw; (void)w; (void)mem;
  return tm_tangent_chunk(arg, res, 1);
}
CASADI_SYMBOL_EXPORT casadi_int tangent_chunk_zhai_1_n_in(void) { return 5; }
CASADI_SYMBOL_EXPORT casadi_int tangent_chunk_zhai_1_n_out(void) { return 4; }
CASADI_SYMBOL_EXPORT const char* tangent_chunk_zhai_1_name_in(casadi_int i) {
  static const char* names[] = {"carry", "tangent", "dt", "parameters", "dparameters"}; return i >= 0 && i < 5 ? names[i] : 0; }
CASADI_SYMBOL_EXPORT const char* tangent_chunk_zhai_1_name_out(casadi_int i) {
  static const char* names[] = {"carry_end", "tangent_end", "samples", "sample_tangents"}; return i >= 0 && i < 4 ? names[i] : 0; }
CASADI_SYMBOL_EXPORT const casadi_int* tangent_chunk_zhai_1_sparsity_in(casadi_int i) {
  switch (i) { case 0: return tm_chunk_sp0; case 1: return tm_chunk_sp1; case 2: return tm_chunk_sp2; case 3: return tm_chunk_sp3; case 4: return tm_chunk_sp4; default: return 0; } }
CASADI_SYMBOL_EXPORT const casadi_int* tangent_chunk_zhai_1_sparsity_out(casadi_int i) {
  switch (i) { case 0: return tm_chunk_sp5; case 1: return tm_chunk_sp6; case 2: return tm_chunk_sp7; case 3: return tm_chunk_sp8; default: return 0; } }
CASADI_SYMBOL_EXPORT int tangent_chunk_zhai_1_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w) {
  if (sz_arg) *sz_arg = 5; if (sz_res) *sz_res = 4; if (sz_iw) *sz_iw = 0; if (sz_w) *sz_w = 0; return 0; }

CASADI_SYMBOL_EXPORT int tangent_chunk_zhai_2(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  (void)iw; (void)w; (void)mem;
  return tm_tangent_chunk(arg, res, 2);
}
CASADI_SYMBOL_EXPORT casadi_int tangent_chunk_zhai_2_n_in(void) { return 5; }
CASADI_SYMBOL_EXPORT casadi_int tangent_chunk_zhai_2_n_out(void) { return 4; }
CASADI_SYMBOL_EXPORT const char* tangent_chunk_zhai_2_name_in(casadi_int i) {
  static const char* names[] = {"carry", "tangent", "dt", "parameters", "dparameters"}; return i >= 0 && i < 5 ? names[i] : 0; }
CASADI_SYMBOL_EXPORT const char* tangent_chunk_zhai_2_name_out(casadi_int i) {
  static const char* names[] = {"carry_end", "tangent_end", "samples", "sample_tangents"}; return i >= 0 && i < 4 ? names[i] : 0; }
CASADI_SYMBOL_EXPORT const casadi_int* tangent_chunk_zhai_2_sparsity_in(casadi_int i) {
  switch (i) { case 0: return tm_chunk_sp0; case 1: return tm_chunk_sp1; case 2: return tm_chunk_sp2; case 3: return tm_chunk_sp3; case 4: return tm_chunk_sp4; default: return 0; } }
CASADI_SYMBOL_EXPORT const casadi_int* tangent_chunk_zhai_2_sparsity_out(casadi_int i) {
  switch (i) { case 0: return tm_chunk_sp5; case 1: return tm_chunk_sp6; case 2: return tm_chunk_sp7; case 3: return tm_chunk_sp8; default: return 0; } }
CASADI_SYMBOL_EXPORT int tangent_chunk_zhai_2_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w) {
  if (sz_arg) *sz_arg = 5; if (sz_res) *sz_res = 4; if (sz_iw) *sz_iw = 0; if (sz_w) *sz_w = 0; return 0; }

CASADI_SYMBOL_EXPORT int tangent_chunk_zhai_5(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  (void)iw; (void)w; (void)mem;
  return tm_tangent_chunk(arg, res, 5);
}
CASADI_SYMBOL_EXPORT casadi_int tangent_chunk_zhai_5_n_in(void) { return 5; }
CASADI_SYMBOL_EXPORT casadi_int tangent_chunk_zhai_5_n_out(void) { return 4; }
CASADI_SYMBOL_EXPORT const char* tangent_chunk_zhai_5_name_in(casadi_int i) {
  static const char* names[] = {"carry", "tangent", "dt", "parameters", "dparameters"}; return i >= 0 && i < 5 ? names[i] : 0; }
CASADI_SYMBOL_EXPORT const char* tangent_chunk_zhai_5_name_out(casadi_int i) {
  static const char* names[] = {"carry_end", "tangent_end", "samples", "sample_tangents"}; return i >= 0 && i < 4 ? names[i] : 0; }
CASADI_SYMBOL_EXPORT const casadi_int* tangent_chunk_zhai_5_sparsity_in(casadi_int i) {
  switch (i) { case 0: return tm_chunk_sp0; case 1: return tm_chunk_sp1; case 2: return tm_chunk_sp2; case 3: return tm_chunk_sp3; case 4: return tm_chunk_sp4; default: return 0; } }
CASADI_SYMBOL_EXPORT const casadi_int* tangent_chunk_zhai_5_sparsity_out(casadi_int i) {
  switch (i) { case 0: return tm_chunk_sp5; case 1: return tm_chunk_sp6; case 2: return tm_chunk_sp7; case 3: return tm_chunk_sp8; default: return 0; } }
CASADI_SYMBOL_EXPORT int tangent_chunk_zhai_5_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w) {
  if (sz_arg) *sz_arg = 5; if (sz_res) *sz_res = 4; if (sz_iw) *sz_iw = 0; if (sz_w) *sz_w = 0; return 0; }

CASADI_SYMBOL_EXPORT int tangent_chunk_zhai_10(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  (void)iw; (void)w; (void)mem;
  return tm_tangent_chunk(arg, res, 10);
}
CASADI_SYMBOL_EXPORT casadi_int tangent_chunk_zhai_10_n_in(void) { return 5; }
CASADI_SYMBOL_EXPORT casadi_int tangent_chunk_zhai_10_n_out(void) { return 4; }
CASADI_SYMBOL_EXPORT const char* tangent_chunk_zhai_10_name_in(casadi_int i) {
  static const char* names[] = {"carry", "tangent", "dt", "parameters", "dparameters"}; return i >= 0 && i < 5 ? names[i] : 0; }
CASADI_SYMBOL_EXPORT const char* tangent_chunk_zhai_10_name_out(casadi_int i) {
  static const char* names[] = {"carry_end", "tangent_end", "samples", "sample_tangents"}; return i >= 0 && i < 4 ? names[i] : 0; }
CASADI_SYMBOL_EXPORT const casadi_int* tangent_chunk_zhai_10_sparsity_in(casadi_int i) {
  switch (i) { case 0: return tm_chunk_sp0; case 1: return tm_chunk_sp1; case 2: return tm_chunk_sp2; case 3: return tm_chunk_sp3; case 4: return tm_chunk_sp4; default: return 0; } }
CASADI_SYMBOL_EXPORT const casadi_int* tangent_chunk_zhai_10_sparsity_out(casadi_int i) {
  switch (i) { case 0: return tm_chunk_sp5; case 1: return tm_chunk_sp6; case 2: return tm_chunk_sp7; case 3: return tm_chunk_sp8; default: return 0; } }
CASADI_SYMBOL_EXPORT int tangent_chunk_zhai_10_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w) {
  if (sz_arg) *sz_arg = 5; if (sz_res) *sz_res = 4; if (sz_iw) *sz_iw = 0; if (sz_w) *sz_w = 0; return 0; }

CASADI_SYMBOL_EXPORT int tangent_chunk_zhai_20(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  (void)iw; (void)w; (void)mem;
  return tm_tangent_chunk(arg, res, 20);
}
CASADI_SYMBOL_EXPORT casadi_int tangent_chunk_zhai_20_n_in(void) { return 5; }
CASADI_SYMBOL_EXPORT casadi_int tangent_chunk_zhai_20_n_out(void) { return 4; }
CASADI_SYMBOL_EXPORT const char* tangent_chunk_zhai_20_name_in(casadi_int i) {
  static const char* names[] = {"carry", "tangent", "dt", "parameters", "dparameters"}; return i >= 0 && i < 5 ? names[i] : 0; }
CASADI_SYMBOL_EXPORT const char* tangent_chunk_zhai_20_name_out(casadi_int i) {
  static const char* names[] = {"carry_end", "tangent_end", "samples", "sample_tangents"}; return i >= 0 && i < 4 ? names[i] : 0; }
CASADI_SYMBOL_EXPORT const casadi_int* tangent_chunk_zhai_20_sparsity_in(casadi_int i) {
  switch (i) { case 0: return tm_chunk_sp0; case 1: return tm_chunk_sp1; case 2: return tm_chunk_sp2; case 3: return tm_chunk_sp3; case 4: return tm_chunk_sp4; default: return 0; } }
CASADI_SYMBOL_EXPORT const casadi_int* tangent_chunk_zhai_20_sparsity_out(casadi_int i) {
  switch (i) { case 0: return tm_chunk_sp5; case 1: return tm_chunk_sp6; case 2: return tm_chunk_sp7; case 3: return tm_chunk_sp8; default: return 0; } }
CASADI_SYMBOL_EXPORT int tangent_chunk_zhai_20_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w) {
  if (sz_arg) *sz_arg = 5; if (sz_res) *sz_res = 4; if (sz_iw) *sz_iw = 0; if (sz_w) *sz_w = 0; return 0; }

CASADI_SYMBOL_EXPORT int tangent_chunk_zhai_50(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  (void)iw; (void)w; (void)mem;
  return tm_tangent_chunk(arg, res, 50);
}
CASADI_SYMBOL_EXPORT casadi_int tangent_chunk_zhai_50_n_in(void) { return 5; }
CASADI_SYMBOL_EXPORT casadi_int tangent_chunk_zhai_50_n_out(void) { return 4; }
CASADI_SYMBOL_EXPORT const char* tangent_chunk_zhai_50_name_in(casadi_int i) {
  static const char* names[] = {"carry", "tangent", "dt", "parameters", "dparameters"}; return i >= 0 && i < 5 ? names[i] : 0; }
CASADI_SYMBOL_EXPORT const char* tangent_chunk_zhai_50_name_out(casadi_int i) {
  static const char* names[] = {"carry_end", "tangent_end", "samples", "sample_tangents"}; return i >= 0 && i < 4 ? names[i] : 0; }
CASADI_SYMBOL_EXPORT const casadi_int* tangent_chunk_zhai_50_sparsity_in(casadi_int i) {
  switch (i) { case 0: return tm_chunk_sp0; case 1: return tm_chunk_sp1; case 2: return tm_chunk_sp2; case 3: return tm_chunk_sp3; case 4: return tm_chunk_sp4; default: return 0; } }
CASADI_SYMBOL_EXPORT const casadi_int* tangent_chunk_zhai_50_sparsity_out(casadi_int i) {
  switch (i) { case 0: return tm_chunk_sp5; case 1: return tm_chunk_sp6; case 2: return tm_chunk_sp7; case 3: return tm_chunk_sp8; default: return 0; } }
CASADI_SYMBOL_EXPORT int tangent_chunk_zhai_50_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w) {
  if (sz_arg) *sz_arg = 5; if (sz_res) *sz_res = 4; if (sz_iw) *sz_iw = 0; if (sz_w) *sz_w = 0; return 0; }

CASADI_SYMBOL_EXPORT int tangent_chunk_zhai_100(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  (void)iw; (void)w; (void)mem;
  return tm_tangent_chunk(arg, res, 100);
}
CASADI_SYMBOL_EXPORT casadi_int tangent_chunk_zhai_100_n_in(void) { return 5; }
CASADI_SYMBOL_EXPORT casadi_int tangent_chunk_zhai_100_n_out(void) { return 4; }
CASADI_SYMBOL_EXPORT const char* tangent_chunk_zhai_100_name_in(casadi_int i) {
  static const char* names[] = {"carry", "tangent", "dt", "parameters", "dparameters"}; return i >= 0 && i < 5 ? names[i] : 0; }
CASADI_SYMBOL_EXPORT const char* tangent_chunk_zhai_100_name_out(casadi_int i) {
  static const char* names[] = {"carry_end", "tangent_end", "samples", "sample_tangents"}; return i >= 0 && i < 4 ? names[i] : 0; }
CASADI_SYMBOL_EXPORT const casadi_int* tangent_chunk_zhai_100_sparsity_in(casadi_int i) {
  switch (i) { case 0: return tm_chunk_sp0; case 1: return tm_chunk_sp1; case 2: return tm_chunk_sp2; case 3: return tm_chunk_sp3; case 4: return tm_chunk_sp4; default: return 0; } }
CASADI_SYMBOL_EXPORT const casadi_int* tangent_chunk_zhai_100_sparsity_out(casadi_int i) {
  switch (i) { case 0: return tm_chunk_sp5; case 1: return tm_chunk_sp6; case 2: return tm_chunk_sp7; case 3: return tm_chunk_sp8; default: return 0; } }
CASADI_SYMBOL_EXPORT int tangent_chunk_zhai_100_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w) {
  if (sz_arg) *sz_arg = 5; if (sz_res) *sz_res = 4; if (sz_iw) *sz_iw = 0; if (sz_w) *sz_w = 0; return 0; }
CASADI_SYMBOL_EXPORT int acceleration_tangent(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  int i, j;
  (void)iw; (void)w; (void)mem;
  tm_lane s0[18];
  for (i = 0; i < 18; ++i) for (j = 0; j < 4; ++j) s0[i][j] = arg[4] ? arg[4][i + 18 * j] : 0.;
  tm_lane s1[18];
  for (i = 0; i < 18; ++i) for (j = 0; j < 4; ++j) s1[i][j] = arg[5] ? arg[5][i + 18 * j] : 0.;
  tm_lane s3[36];
  for (i = 0; i < 36; ++i) for (j = 0; j < 4; ++j) s3[i][j] = arg[6] ? arg[6][i + 36 * j] : 0.;
  double v0[18];
  tm_lane t0[18];
  { const double* x[] = {arg[0] ? arg[0] : tm_zeros, arg[1] ? arg[1] : tm_zeros, arg[2] ? arg[2] : tm_zeros, arg[3] ? arg[3] : tm_zeros}; const tm_lane* dx[] = {s0, s1, 0, s3}; double* y[] = {v0}; tm_lane* dy[] = {t0}; tm_dual0_acceleration(x, dx, y, dy); }
  if (res[0]) for (i = 0; i < 18; ++i) res[0][i] = v0[i];
  if (res[1]) for (i = 0; i < 18; ++i) for (j = 0; j < 4; ++j) res[1][i + 18 * j] = t0[i][j];
  return 0;
}
static const casadi_int tm_acceleration_tangent_sp0[] = {18, 1, 1};
static const casadi_int tm_acceleration_tangent_sp1[] = {18, 1, 1};
static const casadi_int tm_acceleration_tangent_sp2[] = {1, 1, 1};
static const casadi_int tm_acceleration_tangent_sp3[] = {8231, 1, 1};
static const casadi_int tm_acceleration_tangent_sp4[] = {18, 4, 1};
static const casadi_int tm_acceleration_tangent_sp5[] = {18, 4, 1};
static const casadi_int tm_acceleration_tangent_sp6[] = {36, 4, 1};
static const casadi_int tm_acceleration_tangent_sp7[] = {18, 1, 1};
static const casadi_int tm_acceleration_tangent_sp8[] = {18, 4, 1};
CASADI_SYMBOL_EXPORT casadi_int acceleration_tangent_n_in(void) { return 7; }
CASADI_SYMBOL_EXPORT casadi_int acceleration_tangent_n_out(void) { return 2; }
CASADI_SYMBOL_EXPORT const char* acceleration_tangent_name_in(casadi_int i) {
  static const char* names[] = {"q", "q_dot", "time", "parameters", "dq", "dq_dot", "dparameters"}; return i >= 0 && i < 7 ? names[i] : 0; }
CASADI_SYMBOL_EXPORT const char* acceleration_tangent_name_out(casadi_int i) {
  static const char* names[] = {"q_ddot", "dq_ddot"}; return i >= 0 && i < 2 ? names[i] : 0; }
CASADI_SYMBOL_EXPORT const casadi_int* acceleration_tangent_sparsity_in(casadi_int i) {
  switch (i) { case 0: return tm_acceleration_tangent_sp0; case 1: return tm_acceleration_tangent_sp1; case 2: return tm_acceleration_tangent_sp2; case 3: return tm_acceleration_tangent_sp3; case 4: return tm_acceleration_tangent_sp4; case 5: return tm_acceleration_tangent_sp5; case 6: return tm_acceleration_tangent_sp6; default: return 0; } }
CASADI_SYMBOL_EXPORT const casadi_int* acceleration_tangent_sparsity_out(casadi_int i) {
  switch (i) { case 0: return tm_acceleration_tangent_sp7; case 1: return tm_acceleration_tangent_sp8; default: return 0; } }
CASADI_SYMBOL_EXPORT int acceleration_tangent_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w) {
  if (sz_arg) *sz_arg = 7; if (sz_res) *sz_res = 2; if (sz_iw) *sz_iw = 0; if (sz_w) *sz_w = 0; return 0; }
CASADI_SYMBOL_EXPORT int outputs_tangent(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  int i, j;
  (void)iw; (void)w; (void)mem;
  tm_lane s0[18];
  for (i = 0; i < 18; ++i) for (j = 0; j < 4; ++j) s0[i][j] = arg[4] ? arg[4][i + 18 * j] : 0.;
  tm_lane s1[18];
  for (i = 0; i < 18; ++i) for (j = 0; j < 4; ++j) s1[i][j] = arg[5] ? arg[5][i + 18 * j] : 0.;
  tm_lane s3[36];
  for (i = 0; i < 36; ++i) for (j = 0; j < 4; ++j) s3[i][j] = arg[6] ? arg[6][i + 36 * j] : 0.;
  double v0[52];
  tm_lane t0[52];
  { const double* x[] = {arg[0] ? arg[0] : tm_zeros, arg[1] ? arg[1] : tm_zeros, arg[2] ? arg[2] : tm_zeros, arg[3] ? arg[3] : tm_zeros}; const tm_lane* dx[] = {s0, s1, 0, s3}; double* y[] = {v0}; tm_lane* dy[] = {t0}; tm_dual5_outputs(x, dx, y, dy); }
  if (res[0]) for (i = 0; i < 52; ++i) res[0][i] = v0[i];
  if (res[1]) for (i = 0; i < 52; ++i) for (j = 0; j < 4; ++j) res[1][i + 52 * j] = t0[i][j];
  return 0;
}
static const casadi_int tm_outputs_tangent_sp0[] = {18, 1, 1};
static const casadi_int tm_outputs_tangent_sp1[] = {18, 1, 1};
static const casadi_int tm_outputs_tangent_sp2[] = {1, 1, 1};
static const casadi_int tm_outputs_tangent_sp3[] = {8231, 1, 1};
static const casadi_int tm_outputs_tangent_sp4[] = {18, 4, 1};
static const casadi_int tm_outputs_tangent_sp5[] = {18, 4, 1};
static const casadi_int tm_outputs_tangent_sp6[] = {36, 4, 1};
static const casadi_int tm_outputs_tangent_sp7[] = {52, 1, 1};
static const casadi_int tm_outputs_tangent_sp8[] = {52, 4, 1};
CASADI_SYMBOL_EXPORT casadi_int outputs_tangent_n_in(void) { return 7; }
CASADI_SYMBOL_EXPORT casadi_int outputs_tangent_n_out(void) { return 2; }
CASADI_SYMBOL_EXPORT const char* outputs_tangent_name_in(casadi_int i) {
  static const char* names[] = {"q", "q_dot", "time", "parameters", "dq", "dq_dot", "dparameters"}; return i >= 0 && i < 7 ? names[i] : 0; }
CASADI_SYMBOL_EXPORT const char* outputs_tangent_name_out(casadi_int i) {
  static const char* names[] = {"y", "dy"}; return i >= 0 && i < 2 ? names[i] : 0; }
CASADI_SYMBOL_EXPORT const casadi_int* outputs_tangent_sparsity_in(casadi_int i) {
  switch (i) { case 0: return tm_outputs_tangent_sp0; case 1: return tm_outputs_tangent_sp1; case 2: return tm_outputs_tangent_sp2; case 3: return tm_outputs_tangent_sp3; case 4: return tm_outputs_tangent_sp4; case 5: return tm_outputs_tangent_sp5; case 6: return tm_outputs_tangent_sp6; default: return 0; } }
CASADI_SYMBOL_EXPORT const casadi_int* outputs_tangent_sparsity_out(casadi_int i) {
  switch (i) { case 0: return tm_outputs_tangent_sp7; case 1: return tm_outputs_tangent_sp8; default: return 0; } }
CASADI_SYMBOL_EXPORT int outputs_tangent_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w) {
  if (sz_arg) *sz_arg = 7; if (sz_res) *sz_res = 2; if (sz_iw) *sz_iw = 0; if (sz_w) *sz_w = 0; return 0; }
CASADI_SYMBOL_EXPORT int tangent_step_zhai(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  int i, j;
  (void)iw; (void)w; (void)mem;
  tm_lane s0[54];
  for (i = 0; i < 54; ++i) for (j = 0; j < 4; ++j) s0[i][j] = arg[1] ? arg[1][i + 54 * j] : 0.;
  tm_lane s2[36];
  for (i = 0; i < 36; ++i) for (j = 0; j < 4; ++j) s2[i][j] = arg[4] ? arg[4][i + 36 * j] : 0.;
  double v0[55];
  tm_lane t0[54];
  { const double* x[] = {arg[0] ? arg[0] : tm_zeros, arg[2] ? arg[2] : tm_zeros, arg[3] ? arg[3] : tm_zeros}; const tm_lane* dx[] = {s0, 0, s2}; double* y[] = {v0}; tm_lane* dy[] = {t0}; tm_dual0_step_zhai(x, dx, y, dy); }
  if (res[0]) for (i = 0; i < 55; ++i) res[0][i] = v0[i];
  if (res[1]) for (i = 0; i < 54; ++i) for (j = 0; j < 4; ++j) res[1][i + 54 * j] = t0[i][j];
  return 0;
}
static const casadi_int tm_tangent_step_zhai_sp0[] = {55, 1, 1};
static const casadi_int tm_tangent_step_zhai_sp1[] = {54, 4, 1};
static const casadi_int tm_tangent_step_zhai_sp2[] = {1, 1, 1};
static const casadi_int tm_tangent_step_zhai_sp3[] = {8231, 1, 1};
static const casadi_int tm_tangent_step_zhai_sp4[] = {36, 4, 1};
static const casadi_int tm_tangent_step_zhai_sp5[] = {55, 1, 1};
static const casadi_int tm_tangent_step_zhai_sp6[] = {54, 4, 1};
CASADI_SYMBOL_EXPORT casadi_int tangent_step_zhai_n_in(void) { return 5; }
CASADI_SYMBOL_EXPORT casadi_int tangent_step_zhai_n_out(void) { return 2; }
CASADI_SYMBOL_EXPORT const char* tangent_step_zhai_name_in(casadi_int i) {
  static const char* names[] = {"carry", "tangent", "dt", "parameters", "dparameters"}; return i >= 0 && i < 5 ? names[i] : 0; }
CASADI_SYMBOL_EXPORT const char* tangent_step_zhai_name_out(casadi_int i) {
  static const char* names[] = {"carry_next", "tangent_next"}; return i >= 0 && i < 2 ? names[i] : 0; }
CASADI_SYMBOL_EXPORT const casadi_int* tangent_step_zhai_sparsity_in(casadi_int i) {
  switch (i) { case 0: return tm_tangent_step_zhai_sp0; case 1: return tm_tangent_step_zhai_sp1; case 2: return tm_tangent_step_zhai_sp2; case 3: return tm_tangent_step_zhai_sp3; case 4: return tm_tangent_step_zhai_sp4; default: return 0; } }
CASADI_SYMBOL_EXPORT const casadi_int* tangent_step_zhai_sparsity_out(casadi_int i) {
  switch (i) { case 0: return tm_tangent_step_zhai_sp5; case 1: return tm_tangent_step_zhai_sp6; default: return 0; } }
CASADI_SYMBOL_EXPORT int tangent_step_zhai_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w) {
  if (sz_arg) *sz_arg = 5; if (sz_res) *sz_res = 2; if (sz_iw) *sz_iw = 0; if (sz_w) *sz_w = 0; return 0; }
