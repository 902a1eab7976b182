/* tmdyn generated model: wheelset_rig
 * A wheelset on rigid straight track, sprung to a frame running at V: the spatial wheel-rail contact from profile tables (its test bed)
 * CasADi 3.8.2 (the symbolic sources' digest is in manifest.json)
 *
 * states q (in order):
 *     0 wheelset_y [m]
 *     1 wheelset_z [m]
 *     2 wheelset_roll [rad]
 *     3 wheelset_pitch [rad]
 *     4 wheelset_yaw [rad]
 * parameters (in order):
 *     0 wheelset_mass [kg]
 *     1 wheelset_polar_inertia [kg*m^2]
 *     2 wheelset_roll_inertia [kg*m^2]
 *     3 wheelset_yaw_inertia [kg*m^2]
 *     4 wheel_radius [m]
 *     5 running_speed [m/s]
 *     6 primary_lateral_half_distance [m]
 *     7 primary_longitudinal_stiffness [N/m]
 *     8 primary_longitudinal_damping [N*s/m]
 *     9 primary_lateral_stiffness [N/m]
 *    10 primary_lateral_damping [N*s/m]
 *    11 primary_vertical_stiffness [N/m]
 *    12 primary_vertical_damping [N*s/m]
 *    13 axle_box_load [N]
 *    14 wheel_rail_friction_coefficient [1]
 *    15 creep_reduction_factor [1]
 *    16 gravitational_acceleration [m/s^2]
 *   then the excitation table (if any), the lookup tables and the time step [s] (manifest parameter_vector)
 * outputs y (offset, size):
 *     0   1 wheel_load_left [N]
 *     1   1 wheel_lateral_force_left [N]
 *     2   1 derailment_quotient_left [1]
 *     3   1 wheel_unloading_ratio_left [1]
 *     4   1 normal_force_left [N]
 *     5   1 flange_normal_force_left [N]
 *     6   1 creepage_longitudinal_left [1]
 *     7   1 creepage_lateral_left [1]
 *     8   1 creepage_spin_left [1/m]
 *     9   1 contact_angle_left [rad]
 *    10   1 contact_lateral_position_left [m]
 *    11   1 rolling_radius_left [m]
 *    12   1 wheel_load_right [N]
 *    13   1 wheel_lateral_force_right [N]
 *    14   1 derailment_quotient_right [1]
 *    15   1 wheel_unloading_ratio_right [1]
 *    16   1 normal_force_right [N]
 *    17   1 flange_normal_force_right [N]
 *    18   1 creepage_longitudinal_right [1]
 *    19   1 creepage_lateral_right [1]
 *    20   1 creepage_spin_right [1/m]
 *    21   1 contact_angle_right [rad]
 *    22   1 contact_lateral_position_right [m]
 *    23   1 rolling_radius_right [m]
 *    24   1 axle_lateral_force [N]
 *    25   1 wheelset_lateral_displacement [m]
 * functions:
 *   acceleration_tangent(q[5, 1], q_dot[5, 1], time[1, 1], parameters[8212, 1], dq[5, 4], dq_dot[5, 4], dparameters[17, 4]) -> (q_ddot[5, 1], dq_ddot[5, 4])
 *   outputs_tangent(q[5, 1], q_dot[5, 1], time[1, 1], parameters[8212, 1], dq[5, 4], dq_dot[5, 4], dparameters[17, 4]) -> (y[26, 1], dy[26, 4])
 *   tangent_step_zhai(carry[16, 1], tangent[15, 4], dt[1, 1], parameters[8212, 1], dparameters[17, 4]) -> (carry_next[16, 1], tangent_next[15, 4])
 *   tangent_chunk_zhai_1(carry[16, 1], tangent[15, 4], dt[1, 1], parameters[8212, 1], dparameters[17, 4]) -> (carry_end[16, 1], tangent_end[15, 4], samples[37, 50], sample_tangents[36, 200])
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
static double tm_zeros[8212];  /* an absent argument reads zeros */
static void tm_dual0_wheel_rail_spatial_contact_motion(const double* const* x, const tm_lane* const* dx, double* const* y, tm_lane* const* dy) {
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
static void tm_dual1_linear_element_forces(const double* const* x, const tm_lane* const* dx, double* const* y, tm_lane* const* dy) {
  double w0, w1, w2, w3, w4, w5, w6, w7, w8;
  tm_lane d0, d1, d2, d3, d4, d5, d6, d7, d8;
  w0 = x[2][3];
  d0 = dx[2][3];
  w1 = x[0][0];
  d1 = dx[0][0];
  { double r = (w0*w1); tm_lane t = (w1)*d0 + (w0)*d1; w0 = r; d0 = t; }
  w1 = x[2][4];
  d1 = dx[2][4];
  w2 = x[1][0];
  d2 = dx[1][0];
  { double r = (w1*w2); tm_lane t = (w2)*d1 + (w1)*d2; w1 = r; d1 = t; }
  { double r = (w0+w1); tm_lane t = d0 + d1; w0 = r; d0 = t; }
  { double r = (2.*w0); tm_lane t = 2.*d0; w0 = r; d0 = t; }
  { double r = (-w0); tm_lane t = -d0; w0 = r; d0 = t; }
  y[0][0] = w0;
  dy[0][0] = d0;
  w0 = x[2][5];
  d0 = dx[2][5];
  w1 = x[0][1];
  d1 = dx[0][1];
  w2 = x[2][0];
  d2 = dx[2][0];
  w3 = x[0][2];
  d3 = dx[0][2];
  { double r = (w2*w3); tm_lane t = (w3)*d2 + (w2)*d3; w3 = r; d3 = t; }
  { double r = (w1+w3); tm_lane t = d1 + d3; w4 = r; d4 = t; }
  { double r = (w0*w4); tm_lane t = (w4)*d0 + (w0)*d4; w4 = r; d4 = t; }
  w5 = x[2][6];
  d5 = dx[2][6];
  w6 = x[1][1];
  d6 = dx[1][1];
  w7 = x[1][2];
  d7 = dx[1][2];
  { double r = (w2*w7); tm_lane t = (w7)*d2 + (w2)*d7; w7 = r; d7 = t; }
  { double r = (w6+w7); tm_lane t = d6 + d7; w8 = r; d8 = t; }
  { double r = (w5*w8); tm_lane t = (w8)*d5 + (w5)*d8; w8 = r; d8 = t; }
  { double r = (w4+w8); tm_lane t = d4 + d8; w4 = r; d4 = t; }
  w8 = x[2][7];
  d8 = dx[2][7];
  { double r = (w4+w8); tm_lane t = d4 + d8; w4 = r; d4 = t; }
  { double r = (w1-w3); tm_lane t = d1 - d3; w1 = r; d1 = t; }
  { double r = (w0*w1); tm_lane t = (w1)*d0 + (w0)*d1; w0 = r; d0 = t; }
  { double r = (w6-w7); tm_lane t = d6 - d7; w6 = r; d6 = t; }
  { double r = (w5*w6); tm_lane t = (w6)*d5 + (w5)*d6; w5 = r; d5 = t; }
  { double r = (w0+w5); tm_lane t = d0 + d5; w0 = r; d0 = t; }
  { double r = (w0+w8); tm_lane t = d0 + d8; w0 = r; d0 = t; }
  { double r = (w4+w0); tm_lane t = d4 + d0; w8 = r; d8 = t; }
  { double r = (-w8); tm_lane t = -d8; w8 = r; d8 = t; }
  y[0][1] = w8;
  dy[0][1] = d8;
  { double r = (w2*w4); tm_lane t = (w4)*d2 + (w2)*d4; w4 = r; d4 = t; }
  { double r = (w2*w0); tm_lane t = (w0)*d2 + (w2)*d0; w0 = r; d0 = t; }
  { double r = (w4-w0); tm_lane t = d4 - d0; w4 = r; d4 = t; }
  { double r = (-w4); tm_lane t = -d4; w4 = r; d4 = t; }
  y[0][2] = w4;
  dy[0][2] = d4;
  w4 = 0.0;
  y[0][3] = w4;
  dy[0][3] = tm_lane_zero;
  w4 = x[2][1];
  d4 = dx[2][1];
  w0 = x[0][4];
  d0 = dx[0][4];
  { double r = (w2*w0); tm_lane t = (w0)*d2 + (w2)*d0; w0 = r; d0 = t; }
  { double r = (w4*w0); tm_lane t = (w0)*d4 + (w4)*d0; w4 = r; d4 = t; }
  w0 = x[2][2];
  d0 = dx[2][2];
  w8 = x[1][4];
  d8 = dx[1][4];
  { double r = (w2*w8); tm_lane t = (w8)*d2 + (w2)*d8; w8 = r; d8 = t; }
  { double r = (w0*w8); tm_lane t = (w8)*d0 + (w0)*d8; w0 = r; d0 = t; }
  { double r = (w4+w0); tm_lane t = d4 + d0; w4 = r; d4 = t; }
  { double r = (w2*w4); tm_lane t = (w4)*d2 + (w2)*d4; w2 = r; d2 = t; }
  { double r = (2.*w2); tm_lane t = 2.*d2; w2 = r; d2 = t; }
  { double r = (-w2); tm_lane t = -d2; w2 = r; d2 = t; }
  y[0][4] = w2;
  dy[0][4] = d2;
}
static void tm_dual0_acceleration(const double* const* x, const tm_lane* const* dx, double* const* y, tm_lane* const* dy) {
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
  double W48[5];
  double W49[8];
  double W50[5];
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
  tm_lane D48[5];
  tm_lane D49[8];
  tm_lane D50[5];
  W0[0] = 1.0;
  W3[0] = 33.0;
  W4[0] = 34.0;
  W5[0] = 239.0;
  W6[0] = 0.0;
  { double r0 = x[0][0]; tm_lane t0 = dx[0][0]; W8[0] = r0; D8[0] = t0; }
  W9[0] = (-0.012);
  { double r0 = (W8[0]-(-0.012)); tm_lane t0 = D8[0]; W9[0] = r0; D9[0] = t0; }
  W10[0] = 0.0001;
  { double r0 = (W9[0]/0.0001); tm_lane t0 = D9[0]/0.0001; W9[0] = r0; D9[0] = t0; }
  { double r0 = floor(W9[0]); W10[0] = r0; }
  { double r0 = fmax(0.0,W10[0]); W6[0] = r0; }
  { double r0 = fmin(239.0,W6[0]); W5[0] = r0; }
  { double r0 = (34.0*W5[0]); W4[0] = r0; }
  { double r0 = (33.0+W4[0]); W3[0] = r0; }
  { double r0 = (((casadi_int)W3[0]) >= 0 && ((casadi_int)W3[0]) < 8194 ? (x[3] + 17)[((casadi_int)W3[0])] : NAN); W4[0] = r0; }
  { double r0 = (W9[0]-W5[0]); tm_lane t0 = D9[0]; W9[0] = r0; D9[0] = t0; }
  W3[0] = 33.0;
  W6[0] = 34.0;
  W10[0] = 1.0;
  { double r0 = (1.0+W5[0]); W10[0] = r0; }
  { double r0 = (34.0*W10[0]); W6[0] = r0; }
  { double r0 = (33.0+W6[0]); W3[0] = r0; }
  { double r0 = (((casadi_int)W3[0]) >= 0 && ((casadi_int)W3[0]) < 8194 ? (x[3] + 17)[((casadi_int)W3[0])] : NAN); W6[0] = r0; }
  { double r0 = (W6[0]-W4[0]); W6[0] = r0; }
  { double r0 = (W9[0]*W6[0]); tm_lane t0 = (W6[0])*D9[0]; W6[0] = r0; D6[0] = t0; }
  { double r0 = (W4[0]+W6[0]); tm_lane t0 = D6[0]; W4[0] = r0; D4[0] = t0; }
  W6[0] = 34.0;
  { double r0 = (34.0*W5[0]); W6[0] = r0; }
  { double r0 = (((casadi_int)W6[0]) >= 0 && ((casadi_int)W6[0]) < 8194 ? (x[3] + 17)[((casadi_int)W6[0])] : NAN); W3[0] = r0; }
  W6[0] = 34.0;
  W10[0] = 1.0;
  { double r0 = (1.0+W5[0]); W10[0] = r0; }
  { double r0 = (34.0*W10[0]); W6[0] = r0; }
  { double r0 = (((casadi_int)W6[0]) >= 0 && ((casadi_int)W6[0]) < 8194 ? (x[3] + 17)[((casadi_int)W6[0])] : NAN); W10[0] = r0; }
  { double r0 = (W10[0]-W3[0]); W10[0] = r0; }
  { double r0 = (W9[0]*W10[0]); tm_lane t0 = (W10[0])*D9[0]; W10[0] = r0; D10[0] = t0; }
  { double r0 = (W3[0]+W10[0]); tm_lane t0 = D10[0]; W3[0] = r0; D3[0] = t0; }
  { double r0 = (W4[0]-W3[0]); tm_lane t0 = D4[0] - D3[0]; W3[0] = r0; D3[0] = t0; }
  { double r0 = x[0][1]; tm_lane t0 = dx[0][1]; W10[0] = r0; D10[0] = t0; }
  { double r0 = (W3[0]-W10[0]); tm_lane t0 = D3[0] - D10[0]; W3[0] = r0; D3[0] = t0; }
  { double r0 = x[0][2]; tm_lane t0 = dx[0][2]; W6[0] = r0; D6[0] = t0; }
  W11[0] = 32.0;
  W12[0] = 34.0;
  { double r0 = (34.0*W5[0]); W12[0] = r0; }
  { double r0 = (32.0+W12[0]); W11[0] = r0; }
  { double r0 = (((casadi_int)W11[0]) >= 0 && ((casadi_int)W11[0]) < 8194 ? (x[3] + 17)[((casadi_int)W11[0])] : NAN); W12[0] = r0; }
  W11[0] = 32.0;
  W13[0] = 34.0;
  W14[0] = 1.0;
  { double r0 = (1.0+W5[0]); W14[0] = r0; }
  { double r0 = (34.0*W14[0]); W13[0] = r0; }
  { double r0 = (32.0+W13[0]); W11[0] = r0; }
  { double r0 = (((casadi_int)W11[0]) >= 0 && ((casadi_int)W11[0]) < 8194 ? (x[3] + 17)[((casadi_int)W11[0])] : NAN); W13[0] = r0; }
  { double r0 = (W13[0]-W12[0]); W13[0] = r0; }
  { double r0 = (W9[0]*W13[0]); tm_lane t0 = (W13[0])*D9[0]; W13[0] = r0; D13[0] = t0; }
  { double r0 = (W12[0]+W13[0]); tm_lane t0 = D13[0]; W12[0] = r0; D12[0] = t0; }
  { double r0 = (W6[0]-W12[0]); tm_lane t0 = D6[0] - D12[0]; W12[0] = r0; D12[0] = t0; }
  W13[0] = 3.0;
  W11[0] = 34.0;
  { double r0 = (34.0*W5[0]); W11[0] = r0; }
  { double r0 = (3.0+W11[0]); W13[0] = r0; }
  { double r0 = (((casadi_int)W13[0]) >= 0 && ((casadi_int)W13[0]) < 8194 ? (x[3] + 17)[((casadi_int)W13[0])] : NAN); W11[0] = r0; }
  W13[0] = 3.0;
  W14[0] = 34.0;
  W15[0] = 1.0;
  { double r0 = (1.0+W5[0]); W15[0] = r0; }
  { double r0 = (34.0*W15[0]); W14[0] = r0; }
  { double r0 = (3.0+W14[0]); W13[0] = r0; }
  { double r0 = (((casadi_int)W13[0]) >= 0 && ((casadi_int)W13[0]) < 8194 ? (x[3] + 17)[((casadi_int)W13[0])] : NAN); W14[0] = r0; }
  { double r0 = (W14[0]-W11[0]); W14[0] = r0; }
  { double r0 = (W9[0]*W14[0]); tm_lane t0 = (W14[0])*D9[0]; W14[0] = r0; D14[0] = t0; }
  { double r0 = (W11[0]+W14[0]); tm_lane t0 = D14[0]; W11[0] = r0; D11[0] = t0; }
  { double r0 = (W11[0]-W8[0]); tm_lane t0 = D11[0] - D8[0]; W14[0] = r0; D14[0] = t0; }
  W13[0] = 1.0;
  W15[0] = 34.0;
  { double r0 = (34.0*W5[0]); W15[0] = r0; }
  { double r0 = (1.0+W15[0]); W13[0] = r0; }
  { double r0 = (((casadi_int)W13[0]) >= 0 && ((casadi_int)W13[0]) < 8194 ? (x[3] + 17)[((casadi_int)W13[0])] : NAN); W15[0] = r0; }
  W13[0] = 1.0;
  W16[0] = 34.0;
  W17[0] = 1.0;
  { double r0 = (1.0+W5[0]); W17[0] = r0; }
  { double r0 = (34.0*W17[0]); W16[0] = r0; }
  { double r0 = (1.0+W16[0]); W13[0] = r0; }
  { double r0 = (((casadi_int)W13[0]) >= 0 && ((casadi_int)W13[0]) < 8194 ? (x[3] + 17)[((casadi_int)W13[0])] : NAN); W16[0] = r0; }
  { double r0 = (W16[0]-W15[0]); W16[0] = r0; }
  { double r0 = (W9[0]*W16[0]); tm_lane t0 = (W16[0])*D9[0]; W16[0] = r0; D16[0] = t0; }
  { double r0 = (W15[0]+W16[0]); tm_lane t0 = D16[0]; W15[0] = r0; D15[0] = t0; }
  { double r0 = x[3][4]; tm_lane t0 = dx[3][4]; W16[0] = r0; D16[0] = t0; }
  { double r0 = (W15[0]+W16[0]); tm_lane t0 = D15[0] + D16[0]; W13[0] = r0; D13[0] = t0; }
  W17[0] = 2.0;
  W18[0] = 34.0;
  { double r0 = (34.0*W5[0]); W18[0] = r0; }
  { double r0 = (2.0+W18[0]); W17[0] = r0; }
  { double r0 = (((casadi_int)W17[0]) >= 0 && ((casadi_int)W17[0]) < 8194 ? (x[3] + 17)[((casadi_int)W17[0])] : NAN); W18[0] = r0; }
  W17[0] = 2.0;
  W19[0] = 34.0;
  W20[0] = 1.0;
  { double r0 = (1.0+W5[0]); W20[0] = r0; }
  { double r0 = (34.0*W20[0]); W19[0] = r0; }
  { double r0 = (2.0+W19[0]); W17[0] = r0; }
  { double r0 = (((casadi_int)W17[0]) >= 0 && ((casadi_int)W17[0]) < 8194 ? (x[3] + 17)[((casadi_int)W17[0])] : NAN); W19[0] = r0; }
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
  { double r0 = (((casadi_int)W14[0]) >= 0 && ((casadi_int)W14[0]) < 8194 ? (x[3] + 17)[((casadi_int)W14[0])] : NAN); W19[0] = r0; }
  W14[0] = 4.0;
  W17[0] = 34.0;
  W20[0] = 1.0;
  { double r0 = (1.0+W5[0]); W20[0] = r0; }
  { double r0 = (34.0*W20[0]); W17[0] = r0; }
  { double r0 = (4.0+W17[0]); W14[0] = r0; }
  { double r0 = (((casadi_int)W14[0]) >= 0 && ((casadi_int)W14[0]) < 8194 ? (x[3] + 17)[((casadi_int)W14[0])] : NAN); W17[0] = r0; }
  { double r0 = (W17[0]-W19[0]); W17[0] = r0; }
  { double r0 = (W9[0]*W17[0]); tm_lane t0 = (W17[0])*D9[0]; W17[0] = r0; D17[0] = t0; }
  { double r0 = (W19[0]+W17[0]); tm_lane t0 = D17[0]; W19[0] = r0; D19[0] = t0; }
  { double r0 = x[3][5]; tm_lane t0 = dx[3][5]; W17[0] = r0; D17[0] = t0; }
  W14[0] = 1.0;
  { double r0 = (W13[0]/W16[0]); tm_lane t0 = (D13[0] - r0*D16[0])/W16[0]; W20[0] = r0; D20[0] = t0; }
  { double r0 = (1.0-W20[0]); tm_lane t0 = -D20[0]; W14[0] = r0; D14[0] = t0; }
  { double r0 = (W17[0]*W14[0]); tm_lane t0 = (W14[0])*D17[0] + (W17[0])*D14[0]; W14[0] = r0; D14[0] = t0; }
  { double r0 = x[1][3]; tm_lane t0 = dx[1][3]; W20[0] = r0; D20[0] = t0; }
  { double r0 = (W16[0]+W15[0]); tm_lane t0 = D16[0] + D15[0]; W15[0] = r0; D15[0] = t0; }
  { double r0 = (W20[0]*W15[0]); tm_lane t0 = (W15[0])*D20[0] + (W20[0])*D15[0]; W22[0] = r0; D22[0] = t0; }
  { double r0 = (W14[0]-W22[0]); tm_lane t0 = D14[0] - D22[0]; W14[0] = r0; D14[0] = t0; }
  { double r0 = x[1][4]; tm_lane t0 = dx[1][4]; W22[0] = r0; D22[0] = t0; }
  { double r0 = (W11[0]-W8[0]); tm_lane t0 = D11[0] - D8[0]; W11[0] = r0; D11[0] = t0; }
  { double r0 = (W22[0]*W11[0]); tm_lane t0 = (W11[0])*D22[0] + (W22[0])*D11[0]; W23[0] = r0; D23[0] = t0; }
  { double r0 = (W14[0]-W23[0]); tm_lane t0 = D14[0] - D23[0]; W14[0] = r0; D14[0] = t0; }
  { double r0 = x[1][0]; tm_lane t0 = dx[1][0]; W23[0] = r0; D23[0] = t0; }
  { double r0 = x[1][2]; tm_lane t0 = dx[1][2]; W24[0] = r0; D24[0] = t0; }
  { double r0 = (W24[0]*W15[0]); tm_lane t0 = (W15[0])*D24[0] + (W24[0])*D15[0]; W25[0] = r0; D25[0] = t0; }
  { double r0 = (W23[0]+W25[0]); tm_lane t0 = D23[0] + D25[0]; W25[0] = r0; D25[0] = t0; }
  { double r0 = x[0][4]; tm_lane t0 = dx[0][4]; W26[0] = r0; D26[0] = t0; }
  { double r0 = (W17[0]*W26[0]); tm_lane t0 = (W26[0])*D17[0] + (W17[0])*D26[0]; W27[0] = r0; D27[0] = t0; }
  { double r0 = (W27[0]*W13[0]); tm_lane t0 = (W13[0])*D27[0] + (W27[0])*D13[0]; W27[0] = r0; D27[0] = t0; }
  { double r0 = (W27[0]/W16[0]); tm_lane t0 = (D27[0] - r0*D16[0])/W16[0]; W27[0] = r0; D27[0] = t0; }
  { double r0 = (W25[0]-W27[0]); tm_lane t0 = D25[0] - D27[0]; W25[0] = r0; D25[0] = t0; }
  { double r0 = x[1][1]; tm_lane t0 = dx[1][1]; W27[0] = r0; D27[0] = t0; }
  { double r0 = (W24[0]*W11[0]); tm_lane t0 = (W11[0])*D24[0] + (W24[0])*D11[0]; W13[0] = r0; D13[0] = t0; }
  { double r0 = (W27[0]+W13[0]); tm_lane t0 = D27[0] + D13[0]; W13[0] = r0; D13[0] = t0; }
  { double r0 = (W17[0]/W16[0]); tm_lane t0 = (D17[0] - r0*D16[0])/W16[0]; W28[0] = r0; D28[0] = t0; }
  { double r0 = (W20[0]+W28[0]); tm_lane t0 = D20[0] + D28[0]; W28[0] = r0; D28[0] = t0; }
  W29[0] = 5.0;
  W30[0] = 34.0;
  { double r0 = (34.0*W5[0]); W30[0] = r0; }
  { double r0 = (5.0+W30[0]); W29[0] = r0; }
  { double r0 = (((casadi_int)W29[0]) >= 0 && ((casadi_int)W29[0]) < 8194 ? (x[3] + 17)[((casadi_int)W29[0])] : NAN); W30[0] = r0; }
  W29[0] = 5.0;
  W31[0] = 34.0;
  W32[0] = 1.0;
  { double r0 = (1.0+W5[0]); W32[0] = r0; }
  { double r0 = (34.0*W32[0]); W31[0] = r0; }
  { double r0 = (5.0+W31[0]); W29[0] = r0; }
  { double r0 = (((casadi_int)W29[0]) >= 0 && ((casadi_int)W29[0]) < 8194 ? (x[3] + 17)[((casadi_int)W29[0])] : NAN); W31[0] = r0; }
  { double r0 = (W31[0]-W30[0]); W31[0] = r0; }
  { double r0 = (W9[0]*W31[0]); tm_lane t0 = (W31[0])*D9[0]; W31[0] = r0; D31[0] = t0; }
  { double r0 = (W30[0]+W31[0]); tm_lane t0 = D31[0]; W30[0] = r0; D30[0] = t0; }
  W31[0] = 6.0;
  W29[0] = 34.0;
  { double r0 = (34.0*W5[0]); W29[0] = r0; }
  { double r0 = (6.0+W29[0]); W31[0] = r0; }
  { double r0 = (((casadi_int)W31[0]) >= 0 && ((casadi_int)W31[0]) < 8194 ? (x[3] + 17)[((casadi_int)W31[0])] : NAN); W29[0] = r0; }
  W31[0] = 6.0;
  W32[0] = 34.0;
  W33[0] = 1.0;
  { double r0 = (1.0+W5[0]); W33[0] = r0; }
  { double r0 = (34.0*W33[0]); W32[0] = r0; }
  { double r0 = (6.0+W32[0]); W31[0] = r0; }
  { double r0 = (((casadi_int)W31[0]) >= 0 && ((casadi_int)W31[0]) < 8194 ? (x[3] + 17)[((casadi_int)W31[0])] : NAN); W32[0] = r0; }
  { double r0 = (W32[0]-W29[0]); W32[0] = r0; }
  { double r0 = (W9[0]*W32[0]); tm_lane t0 = (W32[0])*D9[0]; W32[0] = r0; D32[0] = t0; }
  { double r0 = (W29[0]+W32[0]); tm_lane t0 = D32[0]; W29[0] = r0; D29[0] = t0; }
  W32[0] = 7.0;
  W31[0] = 34.0;
  { double r0 = (34.0*W5[0]); W31[0] = r0; }
  { double r0 = (7.0+W31[0]); W32[0] = r0; }
  { double r0 = (((casadi_int)W32[0]) >= 0 && ((casadi_int)W32[0]) < 8194 ? (x[3] + 17)[((casadi_int)W32[0])] : NAN); W31[0] = r0; }
  W32[0] = 7.0;
  W33[0] = 34.0;
  W34[0] = 1.0;
  { double r0 = (1.0+W5[0]); W34[0] = r0; }
  { double r0 = (34.0*W34[0]); W33[0] = r0; }
  { double r0 = (7.0+W33[0]); W32[0] = r0; }
  { double r0 = (((casadi_int)W32[0]) >= 0 && ((casadi_int)W32[0]) < 8194 ? (x[3] + 17)[((casadi_int)W32[0])] : NAN); W33[0] = r0; }
  { double r0 = (W33[0]-W31[0]); W33[0] = r0; }
  { double r0 = (W9[0]*W33[0]); tm_lane t0 = (W33[0])*D9[0]; W33[0] = r0; D33[0] = t0; }
  { double r0 = (W31[0]+W33[0]); tm_lane t0 = D33[0]; W31[0] = r0; D31[0] = t0; }
  W33[0] = 0.0;
  { double r0 = x[3][14]; tm_lane t0 = dx[3][14]; W32[0] = r0; D32[0] = t0; }
  { double r0 = x[3][15]; tm_lane t0 = dx[3][15]; W34[0] = r0; D34[0] = t0; }
  { const double* cx[] = {W0, W3, W18, W19, W14, W25, W13, W22, W28, W17, W30, W29, W31, W33, W32, W34}; const tm_lane* cdx[] = {0, D3, D18, D19, D14, D25, D13, D22, D28, D17, D30, D29, D31, 0, D32, D34}; double* cy[] = {W35, W36, W37}; tm_lane* cdy[] = {D35, D36, D37}; tm_dual0_wheel_rail_spatial_contact_motion(cx, cdx, cy, cdy); }
  W0[0] = 1.0;
  W3[0] = 8.0;
  W18[0] = 34.0;
  { double r0 = (34.0*W5[0]); W18[0] = r0; }
  { double r0 = (8.0+W18[0]); W3[0] = r0; }
  { double r0 = (((casadi_int)W3[0]) >= 0 && ((casadi_int)W3[0]) < 8194 ? (x[3] + 17)[((casadi_int)W3[0])] : NAN); W18[0] = r0; }
  W3[0] = 8.0;
  W19[0] = 34.0;
  W14[0] = 1.0;
  { double r0 = (1.0+W5[0]); W14[0] = r0; }
  { double r0 = (34.0*W14[0]); W19[0] = r0; }
  { double r0 = (8.0+W19[0]); W3[0] = r0; }
  { double r0 = (((casadi_int)W3[0]) >= 0 && ((casadi_int)W3[0]) < 8194 ? (x[3] + 17)[((casadi_int)W3[0])] : NAN); W19[0] = r0; }
  { double r0 = (W19[0]-W18[0]); W19[0] = r0; }
  { double r0 = (W9[0]*W19[0]); tm_lane t0 = (W19[0])*D9[0]; W19[0] = r0; D19[0] = t0; }
  { double r0 = (W18[0]+W19[0]); tm_lane t0 = D19[0]; W18[0] = r0; D18[0] = t0; }
  { double r0 = (W4[0]-W18[0]); tm_lane t0 = D4[0] - D18[0]; W4[0] = r0; D4[0] = t0; }
  { double r0 = (W4[0]-W10[0]); tm_lane t0 = D4[0] - D10[0]; W4[0] = r0; D4[0] = t0; }
  W18[0] = 11.0;
  W19[0] = 34.0;
  { double r0 = (34.0*W5[0]); W19[0] = r0; }
  { double r0 = (11.0+W19[0]); W18[0] = r0; }
  { double r0 = (((casadi_int)W18[0]) >= 0 && ((casadi_int)W18[0]) < 8194 ? (x[3] + 17)[((casadi_int)W18[0])] : NAN); W19[0] = r0; }
  W18[0] = 11.0;
  W3[0] = 34.0;
  W14[0] = 1.0;
  { double r0 = (1.0+W5[0]); W14[0] = r0; }
  { double r0 = (34.0*W14[0]); W3[0] = r0; }
  { double r0 = (11.0+W3[0]); W18[0] = r0; }
  { double r0 = (((casadi_int)W18[0]) >= 0 && ((casadi_int)W18[0]) < 8194 ? (x[3] + 17)[((casadi_int)W18[0])] : NAN); W3[0] = r0; }
  { double r0 = (W3[0]-W19[0]); W3[0] = r0; }
  { double r0 = (W9[0]*W3[0]); tm_lane t0 = (W3[0])*D9[0]; W3[0] = r0; D3[0] = t0; }
  { double r0 = (W19[0]+W3[0]); tm_lane t0 = D3[0]; W19[0] = r0; D19[0] = t0; }
  { double r0 = (W19[0]-W8[0]); tm_lane t0 = D19[0] - D8[0]; W3[0] = r0; D3[0] = t0; }
  W18[0] = 9.0;
  W14[0] = 34.0;
  { double r0 = (34.0*W5[0]); W14[0] = r0; }
  { double r0 = (9.0+W14[0]); W18[0] = r0; }
  { double r0 = (((casadi_int)W18[0]) >= 0 && ((casadi_int)W18[0]) < 8194 ? (x[3] + 17)[((casadi_int)W18[0])] : NAN); W14[0] = r0; }
  W18[0] = 9.0;
  W25[0] = 34.0;
  W13[0] = 1.0;
  { double r0 = (1.0+W5[0]); W13[0] = r0; }
  { double r0 = (34.0*W13[0]); W25[0] = r0; }
  { double r0 = (9.0+W25[0]); W18[0] = r0; }
  { double r0 = (((casadi_int)W18[0]) >= 0 && ((casadi_int)W18[0]) < 8194 ? (x[3] + 17)[((casadi_int)W18[0])] : NAN); W25[0] = r0; }
  { double r0 = (W25[0]-W14[0]); W25[0] = r0; }
  { double r0 = (W9[0]*W25[0]); tm_lane t0 = (W25[0])*D9[0]; W25[0] = r0; D25[0] = t0; }
  { double r0 = (W14[0]+W25[0]); tm_lane t0 = D25[0]; W14[0] = r0; D14[0] = t0; }
  { double r0 = (W14[0]+W16[0]); tm_lane t0 = D14[0] + D16[0]; W25[0] = r0; D25[0] = t0; }
  W18[0] = 10.0;
  W13[0] = 34.0;
  { double r0 = (34.0*W5[0]); W13[0] = r0; }
  { double r0 = (10.0+W13[0]); W18[0] = r0; }
  { double r0 = (((casadi_int)W18[0]) >= 0 && ((casadi_int)W18[0]) < 8194 ? (x[3] + 17)[((casadi_int)W18[0])] : NAN); W13[0] = r0; }
  W18[0] = 10.0;
  W30[0] = 34.0;
  W29[0] = 1.0;
  { double r0 = (1.0+W5[0]); W29[0] = r0; }
  { double r0 = (34.0*W29[0]); W30[0] = r0; }
  { double r0 = (10.0+W30[0]); W18[0] = r0; }
  { double r0 = (((casadi_int)W18[0]) >= 0 && ((casadi_int)W18[0]) < 8194 ? (x[3] + 17)[((casadi_int)W18[0])] : NAN); W30[0] = r0; }
  { double r0 = (W30[0]-W13[0]); W30[0] = r0; }
  { double r0 = (W9[0]*W30[0]); tm_lane t0 = (W30[0])*D9[0]; W30[0] = r0; D30[0] = t0; }
  { double r0 = (W13[0]+W30[0]); tm_lane t0 = D30[0]; W13[0] = r0; D13[0] = t0; }
  { double r0 = tan(W13[0]); tm_lane t0 = D13[0]/(cos(W13[0])*cos(W13[0])); W30[0] = r0; D30[0] = t0; }
  { double r0 = (W25[0]*W30[0]); tm_lane t0 = (W30[0])*D25[0] + (W25[0])*D30[0]; W30[0] = r0; D30[0] = t0; }
  { double r0 = (W3[0]-W30[0]); tm_lane t0 = D3[0] - D30[0]; W3[0] = r0; D3[0] = t0; }
  { double r0 = (W12[0]*W3[0]); tm_lane t0 = (W3[0])*D12[0] + (W12[0])*D3[0]; W12[0] = r0; D12[0] = t0; }
  { double r0 = (W4[0]-W12[0]); tm_lane t0 = D4[0] - D12[0]; W4[0] = r0; D4[0] = t0; }
  W12[0] = 12.0;
  W3[0] = 34.0;
  { double r0 = (34.0*W5[0]); W3[0] = r0; }
  { double r0 = (12.0+W3[0]); W12[0] = r0; }
  { double r0 = (((casadi_int)W12[0]) >= 0 && ((casadi_int)W12[0]) < 8194 ? (x[3] + 17)[((casadi_int)W12[0])] : NAN); W3[0] = r0; }
  W12[0] = 12.0;
  W30[0] = 34.0;
  W18[0] = 1.0;
  { double r0 = (1.0+W5[0]); W18[0] = r0; }
  { double r0 = (34.0*W18[0]); W30[0] = r0; }
  { double r0 = (12.0+W30[0]); W12[0] = r0; }
  { double r0 = (((casadi_int)W12[0]) >= 0 && ((casadi_int)W12[0]) < 8194 ? (x[3] + 17)[((casadi_int)W12[0])] : NAN); W30[0] = r0; }
  { double r0 = (W30[0]-W3[0]); W30[0] = r0; }
  { double r0 = (W9[0]*W30[0]); tm_lane t0 = (W30[0])*D9[0]; W30[0] = r0; D30[0] = t0; }
  { double r0 = (W3[0]+W30[0]); tm_lane t0 = D30[0]; W3[0] = r0; D3[0] = t0; }
  W30[0] = 1.0;
  { double r0 = (W25[0]/W16[0]); tm_lane t0 = (D25[0] - r0*D16[0])/W16[0]; W12[0] = r0; D12[0] = t0; }
  { double r0 = (1.0-W12[0]); tm_lane t0 = -D12[0]; W30[0] = r0; D30[0] = t0; }
  { double r0 = (W17[0]*W30[0]); tm_lane t0 = (W30[0])*D17[0] + (W17[0])*D30[0]; W30[0] = r0; D30[0] = t0; }
  { double r0 = (W16[0]+W14[0]); tm_lane t0 = D16[0] + D14[0]; W14[0] = r0; D14[0] = t0; }
  { double r0 = (W20[0]*W14[0]); tm_lane t0 = (W14[0])*D20[0] + (W20[0])*D14[0]; W12[0] = r0; D12[0] = t0; }
  { double r0 = (W30[0]-W12[0]); tm_lane t0 = D30[0] - D12[0]; W30[0] = r0; D30[0] = t0; }
  { double r0 = (W19[0]-W8[0]); tm_lane t0 = D19[0] - D8[0]; W19[0] = r0; D19[0] = t0; }
  { double r0 = (W22[0]*W19[0]); tm_lane t0 = (W19[0])*D22[0] + (W22[0])*D19[0]; W12[0] = r0; D12[0] = t0; }
  { double r0 = (W30[0]-W12[0]); tm_lane t0 = D30[0] - D12[0]; W30[0] = r0; D30[0] = t0; }
  { double r0 = (W24[0]*W14[0]); tm_lane t0 = (W14[0])*D24[0] + (W24[0])*D14[0]; W12[0] = r0; D12[0] = t0; }
  { double r0 = (W23[0]+W12[0]); tm_lane t0 = D23[0] + D12[0]; W12[0] = r0; D12[0] = t0; }
  { double r0 = (W17[0]*W26[0]); tm_lane t0 = (W26[0])*D17[0] + (W17[0])*D26[0]; W18[0] = r0; D18[0] = t0; }
  { double r0 = (W18[0]*W25[0]); tm_lane t0 = (W25[0])*D18[0] + (W18[0])*D25[0]; W18[0] = r0; D18[0] = t0; }
  { double r0 = (W18[0]/W16[0]); tm_lane t0 = (D18[0] - r0*D16[0])/W16[0]; W18[0] = r0; D18[0] = t0; }
  { double r0 = (W12[0]-W18[0]); tm_lane t0 = D12[0] - D18[0]; W12[0] = r0; D12[0] = t0; }
  { double r0 = (W24[0]*W19[0]); tm_lane t0 = (W19[0])*D24[0] + (W24[0])*D19[0]; W18[0] = r0; D18[0] = t0; }
  { double r0 = (W27[0]+W18[0]); tm_lane t0 = D27[0] + D18[0]; W18[0] = r0; D18[0] = t0; }
  W25[0] = 13.0;
  W29[0] = 34.0;
  { double r0 = (34.0*W5[0]); W29[0] = r0; }
  { double r0 = (13.0+W29[0]); W25[0] = r0; }
  { double r0 = (((casadi_int)W25[0]) >= 0 && ((casadi_int)W25[0]) < 8194 ? (x[3] + 17)[((casadi_int)W25[0])] : NAN); W29[0] = r0; }
  W25[0] = 13.0;
  W31[0] = 34.0;
  W33[0] = 1.0;
  { double r0 = (1.0+W5[0]); W33[0] = r0; }
  { double r0 = (34.0*W33[0]); W31[0] = r0; }
  { double r0 = (13.0+W31[0]); W25[0] = r0; }
  { double r0 = (((casadi_int)W25[0]) >= 0 && ((casadi_int)W25[0]) < 8194 ? (x[3] + 17)[((casadi_int)W25[0])] : NAN); W31[0] = r0; }
  { double r0 = (W31[0]-W29[0]); W31[0] = r0; }
  { double r0 = (W9[0]*W31[0]); tm_lane t0 = (W31[0])*D9[0]; W31[0] = r0; D31[0] = t0; }
  { double r0 = (W29[0]+W31[0]); tm_lane t0 = D31[0]; W29[0] = r0; D29[0] = t0; }
  W31[0] = 14.0;
  W25[0] = 34.0;
  { double r0 = (34.0*W5[0]); W25[0] = r0; }
  { double r0 = (14.0+W25[0]); W31[0] = r0; }
  { double r0 = (((casadi_int)W31[0]) >= 0 && ((casadi_int)W31[0]) < 8194 ? (x[3] + 17)[((casadi_int)W31[0])] : NAN); W25[0] = r0; }
  W31[0] = 14.0;
  W33[0] = 34.0;
  W38[0] = 1.0;
  { double r0 = (1.0+W5[0]); W38[0] = r0; }
  { double r0 = (34.0*W38[0]); W33[0] = r0; }
  { double r0 = (14.0+W33[0]); W31[0] = r0; }
  { double r0 = (((casadi_int)W31[0]) >= 0 && ((casadi_int)W31[0]) < 8194 ? (x[3] + 17)[((casadi_int)W31[0])] : NAN); W33[0] = r0; }
  { double r0 = (W33[0]-W25[0]); W33[0] = r0; }
  { double r0 = (W9[0]*W33[0]); tm_lane t0 = (W33[0])*D9[0]; W33[0] = r0; D33[0] = t0; }
  { double r0 = (W25[0]+W33[0]); tm_lane t0 = D33[0]; W25[0] = r0; D25[0] = t0; }
  W33[0] = 15.0;
  W31[0] = 34.0;
  { double r0 = (34.0*W5[0]); W31[0] = r0; }
  { double r0 = (15.0+W31[0]); W33[0] = r0; }
  { double r0 = (((casadi_int)W33[0]) >= 0 && ((casadi_int)W33[0]) < 8194 ? (x[3] + 17)[((casadi_int)W33[0])] : NAN); W31[0] = r0; }
  W33[0] = 15.0;
  W38[0] = 34.0;
  W39[0] = 1.0;
  { double r0 = (1.0+W5[0]); W39[0] = r0; }
  { double r0 = (34.0*W39[0]); W38[0] = r0; }
  { double r0 = (15.0+W38[0]); W33[0] = r0; }
  { double r0 = (((casadi_int)W33[0]) >= 0 && ((casadi_int)W33[0]) < 8194 ? (x[3] + 17)[((casadi_int)W33[0])] : NAN); W38[0] = r0; }
  { double r0 = (W38[0]-W31[0]); W38[0] = r0; }
  { double r0 = (W9[0]*W38[0]); tm_lane t0 = (W38[0])*D9[0]; W38[0] = r0; D38[0] = t0; }
  { double r0 = (W31[0]+W38[0]); tm_lane t0 = D38[0]; W31[0] = r0; D31[0] = t0; }
  W38[0] = 0.0;
  { const double* cx[] = {W0, W4, W13, W3, W30, W12, W18, W22, W28, W17, W29, W25, W31, W38, W32, W34}; const tm_lane* cdx[] = {0, D4, D13, D3, D30, D12, D18, D22, D28, D17, D29, D25, D31, 0, D32, D34}; double* cy[] = {W33, W39, W40}; tm_lane* cdy[] = {D33, D39, D40}; tm_dual0_wheel_rail_spatial_contact_motion(cx, cdx, cy, cdy); }
  { double r0 = (W36[0]+W39[0]); tm_lane t0 = D36[0] + D39[0]; W0[0] = r0; D0[0] = t0; }
  W4[0] = (-1.0);
  W13[0] = 33.0;
  W3[0] = 34.0;
  { double r0 = (34.0*W5[0]); W3[0] = r0; }
  { double r0 = (33.0+W3[0]); W13[0] = r0; }
  { double r0 = (((casadi_int)W13[0]) >= 0 && ((casadi_int)W13[0]) < 8194 ? (x[3] + 17)[((casadi_int)W13[0])] : NAN); W3[0] = r0; }
  W13[0] = 33.0;
  W30[0] = 34.0;
  W12[0] = 1.0;
  { double r0 = (1.0+W5[0]); W12[0] = r0; }
  { double r0 = (34.0*W12[0]); W30[0] = r0; }
  { double r0 = (33.0+W30[0]); W13[0] = r0; }
  { double r0 = (((casadi_int)W13[0]) >= 0 && ((casadi_int)W13[0]) < 8194 ? (x[3] + 17)[((casadi_int)W13[0])] : NAN); W30[0] = r0; }
  { double r0 = (W30[0]-W3[0]); W30[0] = r0; }
  { double r0 = (W9[0]*W30[0]); tm_lane t0 = (W30[0])*D9[0]; W30[0] = r0; D30[0] = t0; }
  { double r0 = (W3[0]+W30[0]); tm_lane t0 = D30[0]; W3[0] = r0; D3[0] = t0; }
  W30[0] = 16.0;
  W13[0] = 34.0;
  { double r0 = (34.0*W5[0]); W13[0] = r0; }
  { double r0 = (16.0+W13[0]); W30[0] = r0; }
  { double r0 = (((casadi_int)W30[0]) >= 0 && ((casadi_int)W30[0]) < 8194 ? (x[3] + 17)[((casadi_int)W30[0])] : NAN); W13[0] = r0; }
  W30[0] = 16.0;
  W12[0] = 34.0;
  W18[0] = 1.0;
  { double r0 = (1.0+W5[0]); W18[0] = r0; }
  { double r0 = (34.0*W18[0]); W12[0] = r0; }
  { double r0 = (16.0+W12[0]); W30[0] = r0; }
  { double r0 = (((casadi_int)W30[0]) >= 0 && ((casadi_int)W30[0]) < 8194 ? (x[3] + 17)[((casadi_int)W30[0])] : NAN); W12[0] = r0; }
  { double r0 = (W12[0]-W13[0]); W12[0] = r0; }
  { double r0 = (W9[0]*W12[0]); tm_lane t0 = (W12[0])*D9[0]; W12[0] = r0; D12[0] = t0; }
  { double r0 = (W13[0]+W12[0]); tm_lane t0 = D12[0]; W13[0] = r0; D13[0] = t0; }
  { double r0 = (W3[0]-W13[0]); tm_lane t0 = D3[0] - D13[0]; W13[0] = r0; D13[0] = t0; }
  { double r0 = (W13[0]-W10[0]); tm_lane t0 = D13[0] - D10[0]; W13[0] = r0; D13[0] = t0; }
  W12[0] = 32.0;
  W30[0] = 34.0;
  { double r0 = (34.0*W5[0]); W30[0] = r0; }
  { double r0 = (32.0+W30[0]); W12[0] = r0; }
  { double r0 = (((casadi_int)W12[0]) >= 0 && ((casadi_int)W12[0]) < 8194 ? (x[3] + 17)[((casadi_int)W12[0])] : NAN); W30[0] = r0; }
  W12[0] = 32.0;
  W18[0] = 34.0;
  W29[0] = 1.0;
  { double r0 = (1.0+W5[0]); W29[0] = r0; }
  { double r0 = (34.0*W29[0]); W18[0] = r0; }
  { double r0 = (32.0+W18[0]); W12[0] = r0; }
  { double r0 = (((casadi_int)W12[0]) >= 0 && ((casadi_int)W12[0]) < 8194 ? (x[3] + 17)[((casadi_int)W12[0])] : NAN); W18[0] = r0; }
  { double r0 = (W18[0]-W30[0]); W18[0] = r0; }
  { double r0 = (W9[0]*W18[0]); tm_lane t0 = (W18[0])*D9[0]; W18[0] = r0; D18[0] = t0; }
  { double r0 = (W30[0]+W18[0]); tm_lane t0 = D18[0]; W30[0] = r0; D30[0] = t0; }
  { double r0 = (W6[0]-W30[0]); tm_lane t0 = D6[0] - D30[0]; W6[0] = r0; D6[0] = t0; }
  W30[0] = 19.0;
  W18[0] = 34.0;
  { double r0 = (34.0*W5[0]); W18[0] = r0; }
  { double r0 = (19.0+W18[0]); W30[0] = r0; }
  { double r0 = (((casadi_int)W30[0]) >= 0 && ((casadi_int)W30[0]) < 8194 ? (x[3] + 17)[((casadi_int)W30[0])] : NAN); W18[0] = r0; }
  W30[0] = 19.0;
  W12[0] = 34.0;
  W29[0] = 1.0;
  { double r0 = (1.0+W5[0]); W29[0] = r0; }
  { double r0 = (34.0*W29[0]); W12[0] = r0; }
  { double r0 = (19.0+W12[0]); W30[0] = r0; }
  { double r0 = (((casadi_int)W30[0]) >= 0 && ((casadi_int)W30[0]) < 8194 ? (x[3] + 17)[((casadi_int)W30[0])] : NAN); W12[0] = r0; }
  { double r0 = (W12[0]-W18[0]); W12[0] = r0; }
  { double r0 = (W9[0]*W12[0]); tm_lane t0 = (W12[0])*D9[0]; W12[0] = r0; D12[0] = t0; }
  { double r0 = (W18[0]+W12[0]); tm_lane t0 = D12[0]; W18[0] = r0; D18[0] = t0; }
  { double r0 = (W18[0]-W8[0]); tm_lane t0 = D18[0] - D8[0]; W12[0] = r0; D12[0] = t0; }
  W30[0] = 17.0;
  W29[0] = 34.0;
  { double r0 = (34.0*W5[0]); W29[0] = r0; }
  { double r0 = (17.0+W29[0]); W30[0] = r0; }
  { double r0 = (((casadi_int)W30[0]) >= 0 && ((casadi_int)W30[0]) < 8194 ? (x[3] + 17)[((casadi_int)W30[0])] : NAN); W29[0] = r0; }
  W30[0] = 17.0;
  W25[0] = 34.0;
  W31[0] = 1.0;
  { double r0 = (1.0+W5[0]); W31[0] = r0; }
  { double r0 = (34.0*W31[0]); W25[0] = r0; }
  { double r0 = (17.0+W25[0]); W30[0] = r0; }
  { double r0 = (((casadi_int)W30[0]) >= 0 && ((casadi_int)W30[0]) < 8194 ? (x[3] + 17)[((casadi_int)W30[0])] : NAN); W25[0] = r0; }
  { double r0 = (W25[0]-W29[0]); W25[0] = r0; }
  { double r0 = (W9[0]*W25[0]); tm_lane t0 = (W25[0])*D9[0]; W25[0] = r0; D25[0] = t0; }
  { double r0 = (W29[0]+W25[0]); tm_lane t0 = D25[0]; W29[0] = r0; D29[0] = t0; }
  { double r0 = (W16[0]+W29[0]); tm_lane t0 = D16[0] + D29[0]; W25[0] = r0; D25[0] = t0; }
  W30[0] = 18.0;
  W31[0] = 34.0;
  { double r0 = (34.0*W5[0]); W31[0] = r0; }
  { double r0 = (18.0+W31[0]); W30[0] = r0; }
  { double r0 = (((casadi_int)W30[0]) >= 0 && ((casadi_int)W30[0]) < 8194 ? (x[3] + 17)[((casadi_int)W30[0])] : NAN); W31[0] = r0; }
  W30[0] = 18.0;
  W38[0] = 34.0;
  W41[0] = 1.0;
  { double r0 = (1.0+W5[0]); W41[0] = r0; }
  { double r0 = (34.0*W41[0]); W38[0] = r0; }
  { double r0 = (18.0+W38[0]); W30[0] = r0; }
  { double r0 = (((casadi_int)W30[0]) >= 0 && ((casadi_int)W30[0]) < 8194 ? (x[3] + 17)[((casadi_int)W30[0])] : NAN); W38[0] = r0; }
  { double r0 = (W38[0]-W31[0]); W38[0] = r0; }
  { double r0 = (W9[0]*W38[0]); tm_lane t0 = (W38[0])*D9[0]; W38[0] = r0; D38[0] = t0; }
  { double r0 = (W31[0]+W38[0]); tm_lane t0 = D38[0]; W31[0] = r0; D31[0] = t0; }
  { double r0 = tan(W31[0]); tm_lane t0 = D31[0]/(cos(W31[0])*cos(W31[0])); W38[0] = r0; D38[0] = t0; }
  { double r0 = (W25[0]*W38[0]); tm_lane t0 = (W38[0])*D25[0] + (W25[0])*D38[0]; W38[0] = r0; D38[0] = t0; }
  { double r0 = (W12[0]+W38[0]); tm_lane t0 = D12[0] + D38[0]; W12[0] = r0; D12[0] = t0; }
  { double r0 = (W6[0]*W12[0]); tm_lane t0 = (W12[0])*D6[0] + (W6[0])*D12[0]; W12[0] = r0; D12[0] = t0; }
  { double r0 = (W13[0]-W12[0]); tm_lane t0 = D13[0] - D12[0]; W13[0] = r0; D13[0] = t0; }
  W12[0] = 20.0;
  W38[0] = 34.0;
  { double r0 = (34.0*W5[0]); W38[0] = r0; }
  { double r0 = (20.0+W38[0]); W12[0] = r0; }
  { double r0 = (((casadi_int)W12[0]) >= 0 && ((casadi_int)W12[0]) < 8194 ? (x[3] + 17)[((casadi_int)W12[0])] : NAN); W38[0] = r0; }
  W12[0] = 20.0;
  W30[0] = 34.0;
  W41[0] = 1.0;
  { double r0 = (1.0+W5[0]); W41[0] = r0; }
  { double r0 = (34.0*W41[0]); W30[0] = r0; }
  { double r0 = (20.0+W30[0]); W12[0] = r0; }
  { double r0 = (((casadi_int)W12[0]) >= 0 && ((casadi_int)W12[0]) < 8194 ? (x[3] + 17)[((casadi_int)W12[0])] : NAN); W30[0] = r0; }
  { double r0 = (W30[0]-W38[0]); W30[0] = r0; }
  { double r0 = (W9[0]*W30[0]); tm_lane t0 = (W30[0])*D9[0]; W30[0] = r0; D30[0] = t0; }
  { double r0 = (W38[0]+W30[0]); tm_lane t0 = D30[0]; W38[0] = r0; D38[0] = t0; }
  W30[0] = 1.0;
  { double r0 = (W29[0]+W16[0]); tm_lane t0 = D29[0] + D16[0]; W29[0] = r0; D29[0] = t0; }
  { double r0 = (W29[0]/W16[0]); tm_lane t0 = (D29[0] - r0*D16[0])/W16[0]; W12[0] = r0; D12[0] = t0; }
  { double r0 = (1.0-W12[0]); tm_lane t0 = -D12[0]; W30[0] = r0; D30[0] = t0; }
  { double r0 = (W17[0]*W30[0]); tm_lane t0 = (W30[0])*D17[0] + (W17[0])*D30[0]; W30[0] = r0; D30[0] = t0; }
  { double r0 = (W20[0]*W25[0]); tm_lane t0 = (W25[0])*D20[0] + (W20[0])*D25[0]; W12[0] = r0; D12[0] = t0; }
  { double r0 = (W30[0]-W12[0]); tm_lane t0 = D30[0] - D12[0]; W30[0] = r0; D30[0] = t0; }
  { double r0 = (W18[0]-W8[0]); tm_lane t0 = D18[0] - D8[0]; W18[0] = r0; D18[0] = t0; }
  { double r0 = (W22[0]*W18[0]); tm_lane t0 = (W18[0])*D22[0] + (W22[0])*D18[0]; W12[0] = r0; D12[0] = t0; }
  { double r0 = (W30[0]-W12[0]); tm_lane t0 = D30[0] - D12[0]; W30[0] = r0; D30[0] = t0; }
  { double r0 = (W24[0]*W25[0]); tm_lane t0 = (W25[0])*D24[0] + (W24[0])*D25[0]; W12[0] = r0; D12[0] = t0; }
  { double r0 = (W23[0]+W12[0]); tm_lane t0 = D23[0] + D12[0]; W12[0] = r0; D12[0] = t0; }
  { double r0 = (W17[0]*W26[0]); tm_lane t0 = (W26[0])*D17[0] + (W17[0])*D26[0]; W41[0] = r0; D41[0] = t0; }
  { double r0 = (W41[0]*W29[0]); tm_lane t0 = (W29[0])*D41[0] + (W41[0])*D29[0]; W41[0] = r0; D41[0] = t0; }
  { double r0 = (W41[0]/W16[0]); tm_lane t0 = (D41[0] - r0*D16[0])/W16[0]; W41[0] = r0; D41[0] = t0; }
  { double r0 = (W12[0]-W41[0]); tm_lane t0 = D12[0] - D41[0]; W12[0] = r0; D12[0] = t0; }
  { double r0 = (W24[0]*W18[0]); tm_lane t0 = (W18[0])*D24[0] + (W24[0])*D18[0]; W41[0] = r0; D41[0] = t0; }
  { double r0 = (W27[0]+W41[0]); tm_lane t0 = D27[0] + D41[0]; W41[0] = r0; D41[0] = t0; }
  W29[0] = 21.0;
  W42[0] = 34.0;
  { double r0 = (34.0*W5[0]); W42[0] = r0; }
  { double r0 = (21.0+W42[0]); W29[0] = r0; }
  { double r0 = (((casadi_int)W29[0]) >= 0 && ((casadi_int)W29[0]) < 8194 ? (x[3] + 17)[((casadi_int)W29[0])] : NAN); W42[0] = r0; }
  W29[0] = 21.0;
  W43[0] = 34.0;
  W44[0] = 1.0;
  { double r0 = (1.0+W5[0]); W44[0] = r0; }
  { double r0 = (34.0*W44[0]); W43[0] = r0; }
  { double r0 = (21.0+W43[0]); W29[0] = r0; }
  { double r0 = (((casadi_int)W29[0]) >= 0 && ((casadi_int)W29[0]) < 8194 ? (x[3] + 17)[((casadi_int)W29[0])] : NAN); W43[0] = r0; }
  { double r0 = (W43[0]-W42[0]); W43[0] = r0; }
  { double r0 = (W9[0]*W43[0]); tm_lane t0 = (W43[0])*D9[0]; W43[0] = r0; D43[0] = t0; }
  { double r0 = (W42[0]+W43[0]); tm_lane t0 = D43[0]; W42[0] = r0; D42[0] = t0; }
  W43[0] = 22.0;
  W29[0] = 34.0;
  { double r0 = (34.0*W5[0]); W29[0] = r0; }
  { double r0 = (22.0+W29[0]); W43[0] = r0; }
  { double r0 = (((casadi_int)W43[0]) >= 0 && ((casadi_int)W43[0]) < 8194 ? (x[3] + 17)[((casadi_int)W43[0])] : NAN); W29[0] = r0; }
  W43[0] = 22.0;
  W44[0] = 34.0;
  W45[0] = 1.0;
  { double r0 = (1.0+W5[0]); W45[0] = r0; }
  { double r0 = (34.0*W45[0]); W44[0] = r0; }
  { double r0 = (22.0+W44[0]); W43[0] = r0; }
  { double r0 = (((casadi_int)W43[0]) >= 0 && ((casadi_int)W43[0]) < 8194 ? (x[3] + 17)[((casadi_int)W43[0])] : NAN); W44[0] = r0; }
  { double r0 = (W44[0]-W29[0]); W44[0] = r0; }
  { double r0 = (W9[0]*W44[0]); tm_lane t0 = (W44[0])*D9[0]; W44[0] = r0; D44[0] = t0; }
  { double r0 = (W29[0]+W44[0]); tm_lane t0 = D44[0]; W29[0] = r0; D29[0] = t0; }
  W44[0] = 23.0;
  W43[0] = 34.0;
  { double r0 = (34.0*W5[0]); W43[0] = r0; }
  { double r0 = (23.0+W43[0]); W44[0] = r0; }
  { double r0 = (((casadi_int)W44[0]) >= 0 && ((casadi_int)W44[0]) < 8194 ? (x[3] + 17)[((casadi_int)W44[0])] : NAN); W43[0] = r0; }
  W44[0] = 23.0;
  W45[0] = 34.0;
  W46[0] = 1.0;
  { double r0 = (1.0+W5[0]); W46[0] = r0; }
  { double r0 = (34.0*W46[0]); W45[0] = r0; }
  { double r0 = (23.0+W45[0]); W44[0] = r0; }
  { double r0 = (((casadi_int)W44[0]) >= 0 && ((casadi_int)W44[0]) < 8194 ? (x[3] + 17)[((casadi_int)W44[0])] : NAN); W45[0] = r0; }
  { double r0 = (W45[0]-W43[0]); W45[0] = r0; }
  { double r0 = (W9[0]*W45[0]); tm_lane t0 = (W45[0])*D9[0]; W45[0] = r0; D45[0] = t0; }
  { double r0 = (W43[0]+W45[0]); tm_lane t0 = D45[0]; W43[0] = r0; D43[0] = t0; }
  W45[0] = 0.0;
  { const double* cx[] = {W4, W13, W31, W38, W30, W12, W41, W22, W28, W17, W42, W29, W43, W45, W32, W34}; const tm_lane* cdx[] = {0, D13, D31, D38, D30, D12, D41, D22, D28, D17, D42, D29, D43, 0, D32, D34}; double* cy[] = {W44, W46, W47}; tm_lane* cdy[] = {D44, D46, D47}; tm_dual0_wheel_rail_spatial_contact_motion(cx, cdx, cy, cdy); }
  { double r0 = (W0[0]+W46[0]); tm_lane t0 = D0[0] + D46[0]; W0[0] = r0; D0[0] = t0; }
  W4[0] = (-1.0);
  W13[0] = 24.0;
  W31[0] = 34.0;
  { double r0 = (34.0*W5[0]); W31[0] = r0; }
  { double r0 = (24.0+W31[0]); W13[0] = r0; }
  { double r0 = (((casadi_int)W13[0]) >= 0 && ((casadi_int)W13[0]) < 8194 ? (x[3] + 17)[((casadi_int)W13[0])] : NAN); W31[0] = r0; }
  W13[0] = 24.0;
  W38[0] = 34.0;
  W30[0] = 1.0;
  { double r0 = (1.0+W5[0]); W30[0] = r0; }
  { double r0 = (34.0*W30[0]); W38[0] = r0; }
  { double r0 = (24.0+W38[0]); W13[0] = r0; }
  { double r0 = (((casadi_int)W13[0]) >= 0 && ((casadi_int)W13[0]) < 8194 ? (x[3] + 17)[((casadi_int)W13[0])] : NAN); W38[0] = r0; }
  { double r0 = (W38[0]-W31[0]); W38[0] = r0; }
  { double r0 = (W9[0]*W38[0]); tm_lane t0 = (W38[0])*D9[0]; W38[0] = r0; D38[0] = t0; }
  { double r0 = (W31[0]+W38[0]); tm_lane t0 = D38[0]; W31[0] = r0; D31[0] = t0; }
  { double r0 = (W3[0]-W31[0]); tm_lane t0 = D3[0] - D31[0]; W3[0] = r0; D3[0] = t0; }
  { double r0 = (W3[0]-W10[0]); tm_lane t0 = D3[0] - D10[0]; W3[0] = r0; D3[0] = t0; }
  W10[0] = 27.0;
  W31[0] = 34.0;
  { double r0 = (34.0*W5[0]); W31[0] = r0; }
  { double r0 = (27.0+W31[0]); W10[0] = r0; }
  { double r0 = (((casadi_int)W10[0]) >= 0 && ((casadi_int)W10[0]) < 8194 ? (x[3] + 17)[((casadi_int)W10[0])] : NAN); W31[0] = r0; }
  W10[0] = 27.0;
  W38[0] = 34.0;
  W13[0] = 1.0;
  { double r0 = (1.0+W5[0]); W13[0] = r0; }
  { double r0 = (34.0*W13[0]); W38[0] = r0; }
  { double r0 = (27.0+W38[0]); W10[0] = r0; }
  { double r0 = (((casadi_int)W10[0]) >= 0 && ((casadi_int)W10[0]) < 8194 ? (x[3] + 17)[((casadi_int)W10[0])] : NAN); W38[0] = r0; }
  { double r0 = (W38[0]-W31[0]); W38[0] = r0; }
  { double r0 = (W9[0]*W38[0]); tm_lane t0 = (W38[0])*D9[0]; W38[0] = r0; D38[0] = t0; }
  { double r0 = (W31[0]+W38[0]); tm_lane t0 = D38[0]; W31[0] = r0; D31[0] = t0; }
  { double r0 = (W31[0]-W8[0]); tm_lane t0 = D31[0] - D8[0]; W38[0] = r0; D38[0] = t0; }
  W10[0] = 25.0;
  W13[0] = 34.0;
  { double r0 = (34.0*W5[0]); W13[0] = r0; }
  { double r0 = (25.0+W13[0]); W10[0] = r0; }
  { double r0 = (((casadi_int)W10[0]) >= 0 && ((casadi_int)W10[0]) < 8194 ? (x[3] + 17)[((casadi_int)W10[0])] : NAN); W13[0] = r0; }
  W10[0] = 25.0;
  W30[0] = 34.0;
  W12[0] = 1.0;
  { double r0 = (1.0+W5[0]); W12[0] = r0; }
  { double r0 = (34.0*W12[0]); W30[0] = r0; }
  { double r0 = (25.0+W30[0]); W10[0] = r0; }
  { double r0 = (((casadi_int)W10[0]) >= 0 && ((casadi_int)W10[0]) < 8194 ? (x[3] + 17)[((casadi_int)W10[0])] : NAN); W30[0] = r0; }
  { double r0 = (W30[0]-W13[0]); W30[0] = r0; }
  { double r0 = (W9[0]*W30[0]); tm_lane t0 = (W30[0])*D9[0]; W30[0] = r0; D30[0] = t0; }
  { double r0 = (W13[0]+W30[0]); tm_lane t0 = D30[0]; W13[0] = r0; D13[0] = t0; }
  { double r0 = (W16[0]+W13[0]); tm_lane t0 = D16[0] + D13[0]; W30[0] = r0; D30[0] = t0; }
  W10[0] = 26.0;
  W12[0] = 34.0;
  { double r0 = (34.0*W5[0]); W12[0] = r0; }
  { double r0 = (26.0+W12[0]); W10[0] = r0; }
  { double r0 = (((casadi_int)W10[0]) >= 0 && ((casadi_int)W10[0]) < 8194 ? (x[3] + 17)[((casadi_int)W10[0])] : NAN); W12[0] = r0; }
  W10[0] = 26.0;
  W41[0] = 34.0;
  W42[0] = 1.0;
  { double r0 = (1.0+W5[0]); W42[0] = r0; }
  { double r0 = (34.0*W42[0]); W41[0] = r0; }
  { double r0 = (26.0+W41[0]); W10[0] = r0; }
  { double r0 = (((casadi_int)W10[0]) >= 0 && ((casadi_int)W10[0]) < 8194 ? (x[3] + 17)[((casadi_int)W10[0])] : NAN); W41[0] = r0; }
  { double r0 = (W41[0]-W12[0]); W41[0] = r0; }
  { double r0 = (W9[0]*W41[0]); tm_lane t0 = (W41[0])*D9[0]; W41[0] = r0; D41[0] = t0; }
  { double r0 = (W12[0]+W41[0]); tm_lane t0 = D41[0]; W12[0] = r0; D12[0] = t0; }
  { double r0 = tan(W12[0]); tm_lane t0 = D12[0]/(cos(W12[0])*cos(W12[0])); W41[0] = r0; D41[0] = t0; }
  { double r0 = (W30[0]*W41[0]); tm_lane t0 = (W41[0])*D30[0] + (W30[0])*D41[0]; W41[0] = r0; D41[0] = t0; }
  { double r0 = (W38[0]+W41[0]); tm_lane t0 = D38[0] + D41[0]; W38[0] = r0; D38[0] = t0; }
  { double r0 = (W6[0]*W38[0]); tm_lane t0 = (W38[0])*D6[0] + (W6[0])*D38[0]; W6[0] = r0; D6[0] = t0; }
  { double r0 = (W3[0]-W6[0]); tm_lane t0 = D3[0] - D6[0]; W3[0] = r0; D3[0] = t0; }
  W6[0] = 28.0;
  W38[0] = 34.0;
  { double r0 = (34.0*W5[0]); W38[0] = r0; }
  { double r0 = (28.0+W38[0]); W6[0] = r0; }
  { double r0 = (((casadi_int)W6[0]) >= 0 && ((casadi_int)W6[0]) < 8194 ? (x[3] + 17)[((casadi_int)W6[0])] : NAN); W38[0] = r0; }
  W6[0] = 28.0;
  W41[0] = 34.0;
  W10[0] = 1.0;
  { double r0 = (1.0+W5[0]); W10[0] = r0; }
  { double r0 = (34.0*W10[0]); W41[0] = r0; }
  { double r0 = (28.0+W41[0]); W6[0] = r0; }
  { double r0 = (((casadi_int)W6[0]) >= 0 && ((casadi_int)W6[0]) < 8194 ? (x[3] + 17)[((casadi_int)W6[0])] : NAN); W41[0] = r0; }
  { double r0 = (W41[0]-W38[0]); W41[0] = r0; }
  { double r0 = (W9[0]*W41[0]); tm_lane t0 = (W41[0])*D9[0]; W41[0] = r0; D41[0] = t0; }
  { double r0 = (W38[0]+W41[0]); tm_lane t0 = D41[0]; W38[0] = r0; D38[0] = t0; }
  W41[0] = 1.0;
  { double r0 = (W13[0]+W16[0]); tm_lane t0 = D13[0] + D16[0]; W13[0] = r0; D13[0] = t0; }
  { double r0 = (W13[0]/W16[0]); tm_lane t0 = (D13[0] - r0*D16[0])/W16[0]; W6[0] = r0; D6[0] = t0; }
  { double r0 = (1.0-W6[0]); tm_lane t0 = -D6[0]; W41[0] = r0; D41[0] = t0; }
  { double r0 = (W17[0]*W41[0]); tm_lane t0 = (W41[0])*D17[0] + (W17[0])*D41[0]; W41[0] = r0; D41[0] = t0; }
  { double r0 = (W20[0]*W30[0]); tm_lane t0 = (W30[0])*D20[0] + (W20[0])*D30[0]; W20[0] = r0; D20[0] = t0; }
  { double r0 = (W41[0]-W20[0]); tm_lane t0 = D41[0] - D20[0]; W41[0] = r0; D41[0] = t0; }
  { double r0 = (W31[0]-W8[0]); tm_lane t0 = D31[0] - D8[0]; W31[0] = r0; D31[0] = t0; }
  { double r0 = (W22[0]*W31[0]); tm_lane t0 = (W31[0])*D22[0] + (W22[0])*D31[0]; W8[0] = r0; D8[0] = t0; }
  { double r0 = (W41[0]-W8[0]); tm_lane t0 = D41[0] - D8[0]; W41[0] = r0; D41[0] = t0; }
  { double r0 = (W24[0]*W30[0]); tm_lane t0 = (W30[0])*D24[0] + (W24[0])*D30[0]; W8[0] = r0; D8[0] = t0; }
  { double r0 = (W23[0]+W8[0]); tm_lane t0 = D23[0] + D8[0]; W23[0] = r0; D23[0] = t0; }
  { double r0 = (W17[0]*W26[0]); tm_lane t0 = (W26[0])*D17[0] + (W17[0])*D26[0]; W26[0] = r0; D26[0] = t0; }
  { double r0 = (W26[0]*W13[0]); tm_lane t0 = (W13[0])*D26[0] + (W26[0])*D13[0]; W26[0] = r0; D26[0] = t0; }
  { double r0 = (W26[0]/W16[0]); tm_lane t0 = (D26[0] - r0*D16[0])/W16[0]; W26[0] = r0; D26[0] = t0; }
  { double r0 = (W23[0]-W26[0]); tm_lane t0 = D23[0] - D26[0]; W23[0] = r0; D23[0] = t0; }
  { double r0 = (W24[0]*W31[0]); tm_lane t0 = (W31[0])*D24[0] + (W24[0])*D31[0]; W24[0] = r0; D24[0] = t0; }
  { double r0 = (W27[0]+W24[0]); tm_lane t0 = D27[0] + D24[0]; W27[0] = r0; D27[0] = t0; }
  W24[0] = 29.0;
  W26[0] = 34.0;
  { double r0 = (34.0*W5[0]); W26[0] = r0; }
  { double r0 = (29.0+W26[0]); W24[0] = r0; }
  { double r0 = (((casadi_int)W24[0]) >= 0 && ((casadi_int)W24[0]) < 8194 ? (x[3] + 17)[((casadi_int)W24[0])] : NAN); W26[0] = r0; }
  W24[0] = 29.0;
  W16[0] = 34.0;
  W13[0] = 1.0;
  { double r0 = (1.0+W5[0]); W13[0] = r0; }
  { double r0 = (34.0*W13[0]); W16[0] = r0; }
  { double r0 = (29.0+W16[0]); W24[0] = r0; }
  { double r0 = (((casadi_int)W24[0]) >= 0 && ((casadi_int)W24[0]) < 8194 ? (x[3] + 17)[((casadi_int)W24[0])] : NAN); W16[0] = r0; }
  { double r0 = (W16[0]-W26[0]); W16[0] = r0; }
  { double r0 = (W9[0]*W16[0]); tm_lane t0 = (W16[0])*D9[0]; W16[0] = r0; D16[0] = t0; }
  { double r0 = (W26[0]+W16[0]); tm_lane t0 = D16[0]; W26[0] = r0; D26[0] = t0; }
  W16[0] = 30.0;
  W24[0] = 34.0;
  { double r0 = (34.0*W5[0]); W24[0] = r0; }
  { double r0 = (30.0+W24[0]); W16[0] = r0; }
  { double r0 = (((casadi_int)W16[0]) >= 0 && ((casadi_int)W16[0]) < 8194 ? (x[3] + 17)[((casadi_int)W16[0])] : NAN); W24[0] = r0; }
  W16[0] = 30.0;
  W13[0] = 34.0;
  W8[0] = 1.0;
  { double r0 = (1.0+W5[0]); W8[0] = r0; }
  { double r0 = (34.0*W8[0]); W13[0] = r0; }
  { double r0 = (30.0+W13[0]); W16[0] = r0; }
  { double r0 = (((casadi_int)W16[0]) >= 0 && ((casadi_int)W16[0]) < 8194 ? (x[3] + 17)[((casadi_int)W16[0])] : NAN); W13[0] = r0; }
  { double r0 = (W13[0]-W24[0]); W13[0] = r0; }
  { double r0 = (W9[0]*W13[0]); tm_lane t0 = (W13[0])*D9[0]; W13[0] = r0; D13[0] = t0; }
  { double r0 = (W24[0]+W13[0]); tm_lane t0 = D13[0]; W24[0] = r0; D24[0] = t0; }
  W13[0] = 31.0;
  W16[0] = 34.0;
  { double r0 = (34.0*W5[0]); W16[0] = r0; }
  { double r0 = (31.0+W16[0]); W13[0] = r0; }
  { double r0 = (((casadi_int)W13[0]) >= 0 && ((casadi_int)W13[0]) < 8194 ? (x[3] + 17)[((casadi_int)W13[0])] : NAN); W16[0] = r0; }
  W13[0] = 31.0;
  W8[0] = 34.0;
  W20[0] = 1.0;
  { double r0 = (1.0+W5[0]); W20[0] = r0; }
  { double r0 = (34.0*W20[0]); W8[0] = r0; }
  { double r0 = (31.0+W8[0]); W13[0] = r0; }
  { double r0 = (((casadi_int)W13[0]) >= 0 && ((casadi_int)W13[0]) < 8194 ? (x[3] + 17)[((casadi_int)W13[0])] : NAN); W8[0] = r0; }
  { double r0 = (W8[0]-W16[0]); W8[0] = r0; }
  { double r0 = (W9[0]*W8[0]); tm_lane t0 = (W8[0])*D9[0]; W9[0] = r0; D9[0] = t0; }
  { double r0 = (W16[0]+W9[0]); tm_lane t0 = D9[0]; W16[0] = r0; D16[0] = t0; }
  W9[0] = 0.0;
  { const double* cx[] = {W4, W3, W12, W38, W41, W23, W27, W22, W28, W17, W26, W24, W16, W9, W32, W34}; const tm_lane* cdx[] = {0, D3, D12, D38, D41, D23, D27, D22, D28, D17, D26, D24, D16, 0, D32, D34}; double* cy[] = {W8, W13, W20}; tm_lane* cdy[] = {D8, D13, D20}; tm_dual0_wheel_rail_spatial_contact_motion(cx, cdx, cy, cdy); }
  { double r0 = (W0[0]+W13[0]); tm_lane t0 = D0[0] + D13[0]; W0[0] = r0; D0[0] = t0; }
  { double r0 = (W37[0]+W40[0]); tm_lane t0 = D37[0] + D40[0]; W4[0] = r0; D4[0] = t0; }
  { double r0 = (W4[0]+W47[0]); tm_lane t0 = D4[0] + D47[0]; W4[0] = r0; D4[0] = t0; }
  { double r0 = (W4[0]+W20[0]); tm_lane t0 = D4[0] + D20[0]; W4[0] = r0; D4[0] = t0; }
  { double r0 = x[3][16]; tm_lane t0 = dx[3][16]; W3[0] = r0; D3[0] = t0; }
  { double r0 = x[3][0]; tm_lane t0 = dx[3][0]; W12[0] = r0; D12[0] = t0; }
  { double r0 = (W3[0]*W12[0]); tm_lane t0 = (W12[0])*D3[0] + (W3[0])*D12[0]; W3[0] = r0; D3[0] = t0; }
  { double r0 = (W4[0]-W3[0]); tm_lane t0 = D4[0] - D3[0]; W4[0] = r0; D4[0] = t0; }
  { double r0 = (W37[0]*W11[0]); tm_lane t0 = (W11[0])*D37[0] + (W37[0])*D11[0]; W37[0] = r0; D37[0] = t0; }
  { double r0 = (W40[0]*W19[0]); tm_lane t0 = (W19[0])*D40[0] + (W40[0])*D19[0]; W40[0] = r0; D40[0] = t0; }
  { double r0 = (W37[0]+W40[0]); tm_lane t0 = D37[0] + D40[0]; W37[0] = r0; D37[0] = t0; }
  { double r0 = (W47[0]*W18[0]); tm_lane t0 = (W18[0])*D47[0] + (W47[0])*D18[0]; W47[0] = r0; D47[0] = t0; }
  { double r0 = (W37[0]+W47[0]); tm_lane t0 = D37[0] + D47[0]; W37[0] = r0; D37[0] = t0; }
  { double r0 = (W20[0]*W31[0]); tm_lane t0 = (W31[0])*D20[0] + (W20[0])*D31[0]; W20[0] = r0; D20[0] = t0; }
  { double r0 = (W37[0]+W20[0]); tm_lane t0 = D37[0] + D20[0]; W37[0] = r0; D37[0] = t0; }
  { double r0 = (W36[0]*W15[0]); tm_lane t0 = (W15[0])*D36[0] + (W36[0])*D15[0]; W36[0] = r0; D36[0] = t0; }
  { double r0 = (W37[0]+W36[0]); tm_lane t0 = D37[0] + D36[0]; W37[0] = r0; D37[0] = t0; }
  { double r0 = (W39[0]*W14[0]); tm_lane t0 = (W14[0])*D39[0] + (W39[0])*D14[0]; W39[0] = r0; D39[0] = t0; }
  { double r0 = (W37[0]+W39[0]); tm_lane t0 = D37[0] + D39[0]; W37[0] = r0; D37[0] = t0; }
  { double r0 = (W46[0]*W25[0]); tm_lane t0 = (W25[0])*D46[0] + (W46[0])*D25[0]; W46[0] = r0; D46[0] = t0; }
  { double r0 = (W37[0]+W46[0]); tm_lane t0 = D37[0] + D46[0]; W37[0] = r0; D37[0] = t0; }
  { double r0 = (W13[0]*W30[0]); tm_lane t0 = (W30[0])*D13[0] + (W13[0])*D30[0]; W13[0] = r0; D13[0] = t0; }
  { double r0 = (W37[0]+W13[0]); tm_lane t0 = D37[0] + D13[0]; W37[0] = r0; D37[0] = t0; }
  { double r0 = (W8[0]*W30[0]); tm_lane t0 = (W30[0])*D8[0] + (W8[0])*D30[0]; W30[0] = r0; D30[0] = t0; }
  { double r0 = (W44[0]*W25[0]); tm_lane t0 = (W25[0])*D44[0] + (W44[0])*D25[0]; W25[0] = r0; D25[0] = t0; }
  { double r0 = (W33[0]*W14[0]); tm_lane t0 = (W14[0])*D33[0] + (W33[0])*D14[0]; W14[0] = r0; D14[0] = t0; }
  { double r0 = (W35[0]*W15[0]); tm_lane t0 = (W15[0])*D35[0] + (W35[0])*D15[0]; W15[0] = r0; D15[0] = t0; }
  { double r0 = (W14[0]+W15[0]); tm_lane t0 = D14[0] + D15[0]; W14[0] = r0; D14[0] = t0; }
  { double r0 = (W25[0]+W14[0]); tm_lane t0 = D25[0] + D14[0]; W25[0] = r0; D25[0] = t0; }
  { double r0 = (W30[0]+W25[0]); tm_lane t0 = D30[0] + D25[0]; W30[0] = r0; D30[0] = t0; }
  { double r0 = (-W30[0]); tm_lane t0 = -D30[0]; W30[0] = r0; D30[0] = t0; }
  { double r0 = (W8[0]*W31[0]); tm_lane t0 = (W31[0])*D8[0] + (W8[0])*D31[0]; W8[0] = r0; D8[0] = t0; }
  { double r0 = (W44[0]*W18[0]); tm_lane t0 = (W18[0])*D44[0] + (W44[0])*D18[0]; W44[0] = r0; D44[0] = t0; }
  { double r0 = (W33[0]*W19[0]); tm_lane t0 = (W19[0])*D33[0] + (W33[0])*D19[0]; W33[0] = r0; D33[0] = t0; }
  { double r0 = (W35[0]*W11[0]); tm_lane t0 = (W11[0])*D35[0] + (W35[0])*D11[0]; W35[0] = r0; D35[0] = t0; }
  { double r0 = (W33[0]+W35[0]); tm_lane t0 = D33[0] + D35[0]; W33[0] = r0; D33[0] = t0; }
  { double r0 = (W44[0]+W33[0]); tm_lane t0 = D44[0] + D33[0]; W44[0] = r0; D44[0] = t0; }
  { double r0 = (W8[0]+W44[0]); tm_lane t0 = D8[0] + D44[0]; W8[0] = r0; D8[0] = t0; }
  { double r0 = (-W8[0]); tm_lane t0 = -D8[0]; W8[0] = r0; D8[0] = t0; }
  { double r0 = W0[0]; double r1 = W4[0]; double r2 = W37[0]; double r3 = W30[0]; double r4 = W8[0]; tm_lane t0 = D0[0]; tm_lane t1 = D4[0]; tm_lane t2 = D37[0]; tm_lane t3 = D30[0]; tm_lane t4 = D8[0]; W48[0] = r0; W48[1] = r1; W48[2] = r2; W48[3] = r3; W48[4] = r4; D48[0] = t0; D48[1] = t1; D48[2] = t2; D48[3] = t3; D48[4] = t4; }
  { double r0 = x[3][6]; tm_lane t0 = dx[3][6]; W0[0] = r0; D0[0] = t0; }
  { double r0 = x[3][7]; tm_lane t0 = dx[3][7]; W4[0] = r0; D4[0] = t0; }
  { double r0 = x[3][8]; tm_lane t0 = dx[3][8]; W37[0] = r0; D37[0] = t0; }
  { double r0 = x[3][9]; tm_lane t0 = dx[3][9]; W30[0] = r0; D30[0] = t0; }
  { double r0 = x[3][10]; tm_lane t0 = dx[3][10]; W8[0] = r0; D8[0] = t0; }
  { double r0 = x[3][11]; tm_lane t0 = dx[3][11]; W44[0] = r0; D44[0] = t0; }
  { double r0 = x[3][12]; tm_lane t0 = dx[3][12]; W33[0] = r0; D33[0] = t0; }
  { double r0 = x[3][13]; tm_lane t0 = dx[3][13]; W35[0] = r0; D35[0] = t0; }
  { double r0 = W0[0]; double r1 = W4[0]; double r2 = W37[0]; double r3 = W30[0]; double r4 = W8[0]; double r5 = W44[0]; double r6 = W33[0]; double r7 = W35[0]; tm_lane t0 = D0[0]; tm_lane t1 = D4[0]; tm_lane t2 = D37[0]; tm_lane t3 = D30[0]; tm_lane t4 = D8[0]; tm_lane t5 = D44[0]; tm_lane t6 = D33[0]; tm_lane t7 = D35[0]; W49[0] = r0; W49[1] = r1; W49[2] = r2; W49[3] = r3; W49[4] = r4; W49[5] = r5; W49[6] = r6; W49[7] = r7; D49[0] = t0; D49[1] = t1; D49[2] = t2; D49[3] = t3; D49[4] = t4; D49[5] = t5; D49[6] = t6; D49[7] = t7; }
  { const double* cx[] = {x[0] + 0, x[1] + 0, W49}; const tm_lane* cdx[] = {dx[0] + 0, dx[1] + 0, D49}; double* cy[] = {W50}; tm_lane* cdy[] = {D50}; tm_dual1_linear_element_forces(cx, cdx, cy, cdy); }
  { double r0 = (W48[0]+W50[0]); double r1 = (W48[1]+W50[1]); double r2 = (W48[2]+W50[2]); double r3 = (W48[3]+W50[3]); double r4 = (W48[4]+W50[4]); tm_lane t0 = D48[0] + D50[0]; tm_lane t1 = D48[1] + D50[1]; tm_lane t2 = D48[2] + D50[2]; tm_lane t3 = D48[3] + D50[3]; tm_lane t4 = D48[4] + D50[4]; W48[0] = r0; W48[1] = r1; W48[2] = r2; W48[3] = r3; W48[4] = r4; D48[0] = t0; D48[1] = t1; D48[2] = t2; D48[3] = t3; D48[4] = t4; }
  { double r0 = x[3][2]; tm_lane t0 = dx[3][2]; W0[0] = r0; D0[0] = t0; }
  { double r0 = x[3][1]; tm_lane t0 = dx[3][1]; W4[0] = r0; D4[0] = t0; }
  { double r0 = x[3][3]; tm_lane t0 = dx[3][3]; W37[0] = r0; D37[0] = t0; }
  { double r0 = W12[0]; double r1 = W12[0]; double r2 = W0[0]; double r3 = W4[0]; double r4 = W37[0]; tm_lane t0 = D12[0]; tm_lane t1 = D12[0]; tm_lane t2 = D0[0]; tm_lane t3 = D4[0]; tm_lane t4 = D37[0]; W50[0] = r0; W50[1] = r1; W50[2] = r2; W50[3] = r3; W50[4] = r4; D50[0] = t0; D50[1] = t1; D50[2] = t2; D50[3] = t3; D50[4] = t4; }
  { double r0 = (W48[0]/W50[0]); double r1 = (W48[1]/W50[1]); double r2 = (W48[2]/W50[2]); double r3 = (W48[3]/W50[3]); double r4 = (W48[4]/W50[4]); tm_lane t0 = (D48[0] - r0*D50[0])/W50[0]; tm_lane t1 = (D48[1] - r1*D50[1])/W50[1]; tm_lane t2 = (D48[2] - r2*D50[2])/W50[2]; tm_lane t3 = (D48[3] - r3*D50[3])/W50[3]; tm_lane t4 = (D48[4] - r4*D50[4])/W50[4]; W48[0] = r0; W48[1] = r1; W48[2] = r2; W48[3] = r3; W48[4] = r4; D48[0] = t0; D48[1] = t1; D48[2] = t2; D48[3] = t3; D48[4] = t4; }
  y[0][0] = W48[0];
  dy[0][0] = D48[0];
  y[0][1] = W48[1];
  dy[0][1] = D48[1];
  y[0][2] = W48[2];
  dy[0][2] = D48[2];
  y[0][3] = W48[3];
  dy[0][3] = D48[3];
  y[0][4] = W48[4];
  dy[0][4] = D48[4];
}
static void tm_dual0_step_zhai(const double* const* x, const tm_lane* const* dx, double* const* y, tm_lane* const* dy) {
  double W1[5];
  double W2[5];
  double W3[1];
  double W4[5];
  double W5[5];
  double W6[1];
  double W8[5];
  tm_lane D1[5];
  tm_lane D2[5];
  tm_lane D3[1];
  tm_lane D4[5];
  tm_lane D5[5];
  tm_lane D6[1];
  tm_lane D8[5];
  { double r0 = (x[0][5]*x[1][0]); double r1 = (x[0][6]*x[1][0]); double r2 = (x[0][7]*x[1][0]); double r3 = (x[0][8]*x[1][0]); double r4 = (x[0][9]*x[1][0]); tm_lane t0 = (x[1][0])*dx[0][5]; tm_lane t1 = (x[1][0])*dx[0][6]; tm_lane t2 = (x[1][0])*dx[0][7]; tm_lane t3 = (x[1][0])*dx[0][8]; tm_lane t4 = (x[1][0])*dx[0][9]; W4[0] = r0; W4[1] = r1; W4[2] = r2; W4[3] = r3; W4[4] = r4; D4[0] = t0; D4[1] = t1; D4[2] = t2; D4[3] = t3; D4[4] = t4; }
  { double r0 = (x[0][0]+W4[0]); double r1 = (x[0][1]+W4[1]); double r2 = (x[0][2]+W4[2]); double r3 = (x[0][3]+W4[3]); double r4 = (x[0][4]+W4[4]); tm_lane t0 = dx[0][0] + D4[0]; tm_lane t1 = dx[0][1] + D4[1]; tm_lane t2 = dx[0][2] + D4[2]; tm_lane t3 = dx[0][3] + D4[3]; tm_lane t4 = dx[0][4] + D4[4]; W1[0] = r0; W1[1] = r1; W1[2] = r2; W1[3] = r3; W1[4] = r4; D1[0] = t0; D1[1] = t1; D1[2] = t2; D1[3] = t3; D1[4] = t4; }
  { double r0 = x[0][15]; W6[0] = r0; }
  { double r0 = (W6[0]*x[1][0]); W6[0] = r0; }
  { const double* cx[] = {x[0] + 0, x[0] + 5, W6, x[2] + 0}; const tm_lane* cdx[] = {dx[0] + 0, dx[0] + 5, 0, dx[2] + 0}; double* cy[] = {W8}; tm_lane* cdy[] = {D8}; tm_dual0_acceleration(cx, cdx, cy, cdy); }
  { double r0 = (x[1][0]*x[1][0]); W6[0] = r0; }
  { double r0 = (W8[0]*W6[0]); double r1 = (W8[1]*W6[0]); double r2 = (W8[2]*W6[0]); double r3 = (W8[3]*W6[0]); double r4 = (W8[4]*W6[0]); tm_lane t0 = (W6[0])*D8[0]; tm_lane t1 = (W6[0])*D8[1]; tm_lane t2 = (W6[0])*D8[2]; tm_lane t3 = (W6[0])*D8[3]; tm_lane t4 = (W6[0])*D8[4]; W4[0] = r0; W4[1] = r1; W4[2] = r2; W4[3] = r3; W4[4] = r4; D4[0] = t0; D4[1] = t1; D4[2] = t2; D4[3] = t3; D4[4] = t4; }
  { double r0 = (W1[0]+W4[0]); double r1 = (W1[1]+W4[1]); double r2 = (W1[2]+W4[2]); double r3 = (W1[3]+W4[3]); double r4 = (W1[4]+W4[4]); tm_lane t0 = D1[0] + D4[0]; tm_lane t1 = D1[1] + D4[1]; tm_lane t2 = D1[2] + D4[2]; tm_lane t3 = D1[3] + D4[3]; tm_lane t4 = D1[4] + D4[4]; W1[0] = r0; W1[1] = r1; W1[2] = r2; W1[3] = r3; W1[4] = r4; D1[0] = t0; D1[1] = t1; D1[2] = t2; D1[3] = t3; D1[4] = t4; }
  W6[0] = 0.5;
  { double r0 = (0.5*x[0][10]); double r1 = (0.5*x[0][11]); double r2 = (0.5*x[0][12]); double r3 = (0.5*x[0][13]); double r4 = (0.5*x[0][14]); tm_lane t0 = (0.5)*dx[0][10]; tm_lane t1 = (0.5)*dx[0][11]; tm_lane t2 = (0.5)*dx[0][12]; tm_lane t3 = (0.5)*dx[0][13]; tm_lane t4 = (0.5)*dx[0][14]; W5[0] = r0; W5[1] = r1; W5[2] = r2; W5[3] = r3; W5[4] = r4; D5[0] = t0; D5[1] = t1; D5[2] = t2; D5[3] = t3; D5[4] = t4; }
  { double r0 = (x[1][0]*x[1][0]); W6[0] = r0; }
  { double r0 = (W5[0]*W6[0]); double r1 = (W5[1]*W6[0]); double r2 = (W5[2]*W6[0]); double r3 = (W5[3]*W6[0]); double r4 = (W5[4]*W6[0]); tm_lane t0 = (W6[0])*D5[0]; tm_lane t1 = (W6[0])*D5[1]; tm_lane t2 = (W6[0])*D5[2]; tm_lane t3 = (W6[0])*D5[3]; tm_lane t4 = (W6[0])*D5[4]; W5[0] = r0; W5[1] = r1; W5[2] = r2; W5[3] = r3; W5[4] = r4; D5[0] = t0; D5[1] = t1; D5[2] = t2; D5[3] = t3; D5[4] = t4; }
  { double r0 = (W1[0]-W5[0]); double r1 = (W1[1]-W5[1]); double r2 = (W1[2]-W5[2]); double r3 = (W1[3]-W5[3]); double r4 = (W1[4]-W5[4]); tm_lane t0 = D1[0] - D5[0]; tm_lane t1 = D1[1] - D5[1]; tm_lane t2 = D1[2] - D5[2]; tm_lane t3 = D1[3] - D5[3]; tm_lane t4 = D1[4] - D5[4]; W1[0] = r0; W1[1] = r1; W1[2] = r2; W1[3] = r3; W1[4] = r4; D1[0] = t0; D1[1] = t1; D1[2] = t2; D1[3] = t3; D1[4] = t4; }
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
  W6[0] = 1.5;
  { double r0 = (1.5*W8[0]); double r1 = (1.5*W8[1]); double r2 = (1.5*W8[2]); double r3 = (1.5*W8[3]); double r4 = (1.5*W8[4]); tm_lane t0 = (1.5)*D8[0]; tm_lane t1 = (1.5)*D8[1]; tm_lane t2 = (1.5)*D8[2]; tm_lane t3 = (1.5)*D8[3]; tm_lane t4 = (1.5)*D8[4]; W1[0] = r0; W1[1] = r1; W1[2] = r2; W1[3] = r3; W1[4] = r4; D1[0] = t0; D1[1] = t1; D1[2] = t2; D1[3] = t3; D1[4] = t4; }
  { double r0 = (W1[0]*x[1][0]); double r1 = (W1[1]*x[1][0]); double r2 = (W1[2]*x[1][0]); double r3 = (W1[3]*x[1][0]); double r4 = (W1[4]*x[1][0]); tm_lane t0 = (x[1][0])*D1[0]; tm_lane t1 = (x[1][0])*D1[1]; tm_lane t2 = (x[1][0])*D1[2]; tm_lane t3 = (x[1][0])*D1[3]; tm_lane t4 = (x[1][0])*D1[4]; W1[0] = r0; W1[1] = r1; W1[2] = r2; W1[3] = r3; W1[4] = r4; D1[0] = t0; D1[1] = t1; D1[2] = t2; D1[3] = t3; D1[4] = t4; }
  { double r0 = (x[0][5]+W1[0]); double r1 = (x[0][6]+W1[1]); double r2 = (x[0][7]+W1[2]); double r3 = (x[0][8]+W1[3]); double r4 = (x[0][9]+W1[4]); tm_lane t0 = dx[0][5] + D1[0]; tm_lane t1 = dx[0][6] + D1[1]; tm_lane t2 = dx[0][7] + D1[2]; tm_lane t3 = dx[0][8] + D1[3]; tm_lane t4 = dx[0][9] + D1[4]; W2[0] = r0; W2[1] = r1; W2[2] = r2; W2[3] = r3; W2[4] = r4; D2[0] = t0; D2[1] = t1; D2[2] = t2; D2[3] = t3; D2[4] = t4; }
  W6[0] = 0.5;
  { double r0 = (0.5*x[0][10]); double r1 = (0.5*x[0][11]); double r2 = (0.5*x[0][12]); double r3 = (0.5*x[0][13]); double r4 = (0.5*x[0][14]); tm_lane t0 = (0.5)*dx[0][10]; tm_lane t1 = (0.5)*dx[0][11]; tm_lane t2 = (0.5)*dx[0][12]; tm_lane t3 = (0.5)*dx[0][13]; tm_lane t4 = (0.5)*dx[0][14]; W4[0] = r0; W4[1] = r1; W4[2] = r2; W4[3] = r3; W4[4] = r4; D4[0] = t0; D4[1] = t1; D4[2] = t2; D4[3] = t3; D4[4] = t4; }
  { double r0 = (W4[0]*x[1][0]); double r1 = (W4[1]*x[1][0]); double r2 = (W4[2]*x[1][0]); double r3 = (W4[3]*x[1][0]); double r4 = (W4[4]*x[1][0]); tm_lane t0 = (x[1][0])*D4[0]; tm_lane t1 = (x[1][0])*D4[1]; tm_lane t2 = (x[1][0])*D4[2]; tm_lane t3 = (x[1][0])*D4[3]; tm_lane t4 = (x[1][0])*D4[4]; W4[0] = r0; W4[1] = r1; W4[2] = r2; W4[3] = r3; W4[4] = r4; D4[0] = t0; D4[1] = t1; D4[2] = t2; D4[3] = t3; D4[4] = t4; }
  { double r0 = (W2[0]-W4[0]); double r1 = (W2[1]-W4[1]); double r2 = (W2[2]-W4[2]); double r3 = (W2[3]-W4[3]); double r4 = (W2[4]-W4[4]); tm_lane t0 = D2[0] - D4[0]; tm_lane t1 = D2[1] - D4[1]; tm_lane t2 = D2[2] - D4[2]; tm_lane t3 = D2[3] - D4[3]; tm_lane t4 = D2[4] - D4[4]; W2[0] = r0; W2[1] = r1; W2[2] = r2; W2[3] = r3; W2[4] = r4; D2[0] = t0; D2[1] = t1; D2[2] = t2; D2[3] = t3; D2[4] = t4; }
  y[0][5] = W2[0];
  dy[0][5] = D2[0];
  y[0][6] = W2[1];
  dy[0][6] = D2[1];
  y[0][7] = W2[2];
  dy[0][7] = D2[2];
  y[0][8] = W2[3];
  dy[0][8] = D2[3];
  y[0][9] = W2[4];
  dy[0][9] = D2[4];
  y[0][10] = W8[0];
  dy[0][10] = D8[0];
  y[0][11] = W8[1];
  dy[0][11] = D8[1];
  y[0][12] = W8[2];
  dy[0][12] = D8[2];
  y[0][13] = W8[3];
  dy[0][13] = D8[3];
  y[0][14] = W8[4];
  dy[0][14] = D8[4];
  W3[0] = 1.0;
  { double r0 = x[0][15]; W6[0] = r0; }
  { double r0 = (1.0+W6[0]); W3[0] = r0; }
  y[0][15] = W3[0];
}
static void tm_dual4_wheel_rail_spatial_contact_outputs(const double* const* x, const tm_lane* const* dx, double* const* y, tm_lane* const* dy) {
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
  { double r = (w14/w16); tm_lane t = (d14 - r*d16)/w16; w14 = r; d14 = t; }
  { double r = (w19/w16); tm_lane t = (d19 - r*d16)/w16; w19 = r; d19 = t; }
}
static void tm_dual4_outputs(const double* const* x, const tm_lane* const* dx, double* const* y, tm_lane* const* dy) {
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
  W0[0] = 1.0;
  W3[0] = 33.0;
  W4[0] = 34.0;
  W5[0] = 239.0;
  W6[0] = 0.0;
  { double r0 = x[0][0]; tm_lane t0 = dx[0][0]; W8[0] = r0; D8[0] = t0; }
  W9[0] = (-0.012);
  { double r0 = (W8[0]-(-0.012)); tm_lane t0 = D8[0]; W9[0] = r0; D9[0] = t0; }
  W10[0] = 0.0001;
  { double r0 = (W9[0]/0.0001); tm_lane t0 = D9[0]/0.0001; W9[0] = r0; D9[0] = t0; }
  { double r0 = floor(W9[0]); W10[0] = r0; }
  { double r0 = fmax(0.0,W10[0]); W6[0] = r0; }
  { double r0 = fmin(239.0,W6[0]); W5[0] = r0; }
  { double r0 = (34.0*W5[0]); W4[0] = r0; }
  { double r0 = (33.0+W4[0]); W3[0] = r0; }
  { double r0 = (((casadi_int)W3[0]) >= 0 && ((casadi_int)W3[0]) < 8194 ? (x[3] + 17)[((casadi_int)W3[0])] : NAN); W4[0] = r0; }
  { double r0 = (W9[0]-W5[0]); tm_lane t0 = D9[0]; W9[0] = r0; D9[0] = t0; }
  W3[0] = 33.0;
  W6[0] = 34.0;
  W10[0] = 1.0;
  { double r0 = (1.0+W5[0]); W10[0] = r0; }
  { double r0 = (34.0*W10[0]); W6[0] = r0; }
  { double r0 = (33.0+W6[0]); W3[0] = r0; }
  { double r0 = (((casadi_int)W3[0]) >= 0 && ((casadi_int)W3[0]) < 8194 ? (x[3] + 17)[((casadi_int)W3[0])] : NAN); W6[0] = r0; }
  { double r0 = (W6[0]-W4[0]); W6[0] = r0; }
  { double r0 = (W9[0]*W6[0]); tm_lane t0 = (W6[0])*D9[0]; W6[0] = r0; D6[0] = t0; }
  { double r0 = (W4[0]+W6[0]); tm_lane t0 = D6[0]; W4[0] = r0; D4[0] = t0; }
  W6[0] = 34.0;
  { double r0 = (34.0*W5[0]); W6[0] = r0; }
  { double r0 = (((casadi_int)W6[0]) >= 0 && ((casadi_int)W6[0]) < 8194 ? (x[3] + 17)[((casadi_int)W6[0])] : NAN); W3[0] = r0; }
  W6[0] = 34.0;
  W10[0] = 1.0;
  { double r0 = (1.0+W5[0]); W10[0] = r0; }
  { double r0 = (34.0*W10[0]); W6[0] = r0; }
  { double r0 = (((casadi_int)W6[0]) >= 0 && ((casadi_int)W6[0]) < 8194 ? (x[3] + 17)[((casadi_int)W6[0])] : NAN); W10[0] = r0; }
  { double r0 = (W10[0]-W3[0]); W10[0] = r0; }
  { double r0 = (W9[0]*W10[0]); tm_lane t0 = (W10[0])*D9[0]; W10[0] = r0; D10[0] = t0; }
  { double r0 = (W3[0]+W10[0]); tm_lane t0 = D10[0]; W3[0] = r0; D3[0] = t0; }
  { double r0 = (W4[0]-W3[0]); tm_lane t0 = D4[0] - D3[0]; W3[0] = r0; D3[0] = t0; }
  { double r0 = x[0][1]; tm_lane t0 = dx[0][1]; W10[0] = r0; D10[0] = t0; }
  { double r0 = (W3[0]-W10[0]); tm_lane t0 = D3[0] - D10[0]; W3[0] = r0; D3[0] = t0; }
  { double r0 = x[0][2]; tm_lane t0 = dx[0][2]; W6[0] = r0; D6[0] = t0; }
  W11[0] = 32.0;
  W12[0] = 34.0;
  { double r0 = (34.0*W5[0]); W12[0] = r0; }
  { double r0 = (32.0+W12[0]); W11[0] = r0; }
  { double r0 = (((casadi_int)W11[0]) >= 0 && ((casadi_int)W11[0]) < 8194 ? (x[3] + 17)[((casadi_int)W11[0])] : NAN); W12[0] = r0; }
  W11[0] = 32.0;
  W13[0] = 34.0;
  W14[0] = 1.0;
  { double r0 = (1.0+W5[0]); W14[0] = r0; }
  { double r0 = (34.0*W14[0]); W13[0] = r0; }
  { double r0 = (32.0+W13[0]); W11[0] = r0; }
  { double r0 = (((casadi_int)W11[0]) >= 0 && ((casadi_int)W11[0]) < 8194 ? (x[3] + 17)[((casadi_int)W11[0])] : NAN); W13[0] = r0; }
  { double r0 = (W13[0]-W12[0]); W13[0] = r0; }
  { double r0 = (W9[0]*W13[0]); tm_lane t0 = (W13[0])*D9[0]; W13[0] = r0; D13[0] = t0; }
  { double r0 = (W12[0]+W13[0]); tm_lane t0 = D13[0]; W12[0] = r0; D12[0] = t0; }
  { double r0 = (W6[0]-W12[0]); tm_lane t0 = D6[0] - D12[0]; W12[0] = r0; D12[0] = t0; }
  W13[0] = 3.0;
  W11[0] = 34.0;
  { double r0 = (34.0*W5[0]); W11[0] = r0; }
  { double r0 = (3.0+W11[0]); W13[0] = r0; }
  { double r0 = (((casadi_int)W13[0]) >= 0 && ((casadi_int)W13[0]) < 8194 ? (x[3] + 17)[((casadi_int)W13[0])] : NAN); W11[0] = r0; }
  W13[0] = 3.0;
  W14[0] = 34.0;
  W15[0] = 1.0;
  { double r0 = (1.0+W5[0]); W15[0] = r0; }
  { double r0 = (34.0*W15[0]); W14[0] = r0; }
  { double r0 = (3.0+W14[0]); W13[0] = r0; }
  { double r0 = (((casadi_int)W13[0]) >= 0 && ((casadi_int)W13[0]) < 8194 ? (x[3] + 17)[((casadi_int)W13[0])] : NAN); W14[0] = r0; }
  { double r0 = (W14[0]-W11[0]); W14[0] = r0; }
  { double r0 = (W9[0]*W14[0]); tm_lane t0 = (W14[0])*D9[0]; W14[0] = r0; D14[0] = t0; }
  { double r0 = (W11[0]+W14[0]); tm_lane t0 = D14[0]; W11[0] = r0; D11[0] = t0; }
  { double r0 = (W11[0]-W8[0]); tm_lane t0 = D11[0] - D8[0]; W14[0] = r0; D14[0] = t0; }
  W13[0] = 1.0;
  W15[0] = 34.0;
  { double r0 = (34.0*W5[0]); W15[0] = r0; }
  { double r0 = (1.0+W15[0]); W13[0] = r0; }
  { double r0 = (((casadi_int)W13[0]) >= 0 && ((casadi_int)W13[0]) < 8194 ? (x[3] + 17)[((casadi_int)W13[0])] : NAN); W15[0] = r0; }
  W13[0] = 1.0;
  W16[0] = 34.0;
  W17[0] = 1.0;
  { double r0 = (1.0+W5[0]); W17[0] = r0; }
  { double r0 = (34.0*W17[0]); W16[0] = r0; }
  { double r0 = (1.0+W16[0]); W13[0] = r0; }
  { double r0 = (((casadi_int)W13[0]) >= 0 && ((casadi_int)W13[0]) < 8194 ? (x[3] + 17)[((casadi_int)W13[0])] : NAN); W16[0] = r0; }
  { double r0 = (W16[0]-W15[0]); W16[0] = r0; }
  { double r0 = (W9[0]*W16[0]); tm_lane t0 = (W16[0])*D9[0]; W16[0] = r0; D16[0] = t0; }
  { double r0 = (W15[0]+W16[0]); tm_lane t0 = D16[0]; W15[0] = r0; D15[0] = t0; }
  { double r0 = x[3][4]; tm_lane t0 = dx[3][4]; W16[0] = r0; D16[0] = t0; }
  { double r0 = (W15[0]+W16[0]); tm_lane t0 = D15[0] + D16[0]; W13[0] = r0; D13[0] = t0; }
  W17[0] = 2.0;
  W18[0] = 34.0;
  { double r0 = (34.0*W5[0]); W18[0] = r0; }
  { double r0 = (2.0+W18[0]); W17[0] = r0; }
  { double r0 = (((casadi_int)W17[0]) >= 0 && ((casadi_int)W17[0]) < 8194 ? (x[3] + 17)[((casadi_int)W17[0])] : NAN); W18[0] = r0; }
  W17[0] = 2.0;
  W19[0] = 34.0;
  W20[0] = 1.0;
  { double r0 = (1.0+W5[0]); W20[0] = r0; }
  { double r0 = (34.0*W20[0]); W19[0] = r0; }
  { double r0 = (2.0+W19[0]); W17[0] = r0; }
  { double r0 = (((casadi_int)W17[0]) >= 0 && ((casadi_int)W17[0]) < 8194 ? (x[3] + 17)[((casadi_int)W17[0])] : NAN); W19[0] = r0; }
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
  { double r0 = (((casadi_int)W14[0]) >= 0 && ((casadi_int)W14[0]) < 8194 ? (x[3] + 17)[((casadi_int)W14[0])] : NAN); W19[0] = r0; }
  W14[0] = 4.0;
  W17[0] = 34.0;
  W20[0] = 1.0;
  { double r0 = (1.0+W5[0]); W20[0] = r0; }
  { double r0 = (34.0*W20[0]); W17[0] = r0; }
  { double r0 = (4.0+W17[0]); W14[0] = r0; }
  { double r0 = (((casadi_int)W14[0]) >= 0 && ((casadi_int)W14[0]) < 8194 ? (x[3] + 17)[((casadi_int)W14[0])] : NAN); W17[0] = r0; }
  { double r0 = (W17[0]-W19[0]); W17[0] = r0; }
  { double r0 = (W9[0]*W17[0]); tm_lane t0 = (W17[0])*D9[0]; W17[0] = r0; D17[0] = t0; }
  { double r0 = (W19[0]+W17[0]); tm_lane t0 = D17[0]; W19[0] = r0; D19[0] = t0; }
  { double r0 = x[3][5]; tm_lane t0 = dx[3][5]; W17[0] = r0; D17[0] = t0; }
  W14[0] = 1.0;
  { double r0 = (W13[0]/W16[0]); tm_lane t0 = (D13[0] - r0*D16[0])/W16[0]; W20[0] = r0; D20[0] = t0; }
  { double r0 = (1.0-W20[0]); tm_lane t0 = -D20[0]; W14[0] = r0; D14[0] = t0; }
  { double r0 = (W17[0]*W14[0]); tm_lane t0 = (W14[0])*D17[0] + (W17[0])*D14[0]; W14[0] = r0; D14[0] = t0; }
  { double r0 = x[1][3]; tm_lane t0 = dx[1][3]; W20[0] = r0; D20[0] = t0; }
  { double r0 = (W16[0]+W15[0]); tm_lane t0 = D16[0] + D15[0]; W15[0] = r0; D15[0] = t0; }
  { double r0 = (W20[0]*W15[0]); tm_lane t0 = (W15[0])*D20[0] + (W20[0])*D15[0]; W22[0] = r0; D22[0] = t0; }
  { double r0 = (W14[0]-W22[0]); tm_lane t0 = D14[0] - D22[0]; W14[0] = r0; D14[0] = t0; }
  { double r0 = x[1][4]; tm_lane t0 = dx[1][4]; W22[0] = r0; D22[0] = t0; }
  { double r0 = (W11[0]-W8[0]); tm_lane t0 = D11[0] - D8[0]; W23[0] = r0; D23[0] = t0; }
  { double r0 = (W22[0]*W23[0]); tm_lane t0 = (W23[0])*D22[0] + (W22[0])*D23[0]; W24[0] = r0; D24[0] = t0; }
  { double r0 = (W14[0]-W24[0]); tm_lane t0 = D14[0] - D24[0]; W14[0] = r0; D14[0] = t0; }
  { double r0 = x[1][0]; tm_lane t0 = dx[1][0]; W24[0] = r0; D24[0] = t0; }
  { double r0 = x[1][2]; tm_lane t0 = dx[1][2]; W25[0] = r0; D25[0] = t0; }
  { double r0 = (W25[0]*W15[0]); tm_lane t0 = (W15[0])*D25[0] + (W25[0])*D15[0]; W15[0] = r0; D15[0] = t0; }
  { double r0 = (W24[0]+W15[0]); tm_lane t0 = D24[0] + D15[0]; W15[0] = r0; D15[0] = t0; }
  { double r0 = x[0][4]; tm_lane t0 = dx[0][4]; W26[0] = r0; D26[0] = t0; }
  { double r0 = (W17[0]*W26[0]); tm_lane t0 = (W26[0])*D17[0] + (W17[0])*D26[0]; W27[0] = r0; D27[0] = t0; }
  { double r0 = (W27[0]*W13[0]); tm_lane t0 = (W13[0])*D27[0] + (W27[0])*D13[0]; W27[0] = r0; D27[0] = t0; }
  { double r0 = (W27[0]/W16[0]); tm_lane t0 = (D27[0] - r0*D16[0])/W16[0]; W27[0] = r0; D27[0] = t0; }
  { double r0 = (W15[0]-W27[0]); tm_lane t0 = D15[0] - D27[0]; W15[0] = r0; D15[0] = t0; }
  { double r0 = x[1][1]; tm_lane t0 = dx[1][1]; W27[0] = r0; D27[0] = t0; }
  { double r0 = (W25[0]*W23[0]); tm_lane t0 = (W23[0])*D25[0] + (W25[0])*D23[0]; W23[0] = r0; D23[0] = t0; }
  { double r0 = (W27[0]+W23[0]); tm_lane t0 = D27[0] + D23[0]; W23[0] = r0; D23[0] = t0; }
  { double r0 = (W17[0]/W16[0]); tm_lane t0 = (D17[0] - r0*D16[0])/W16[0]; W28[0] = r0; D28[0] = t0; }
  { double r0 = (W20[0]+W28[0]); tm_lane t0 = D20[0] + D28[0]; W28[0] = r0; D28[0] = t0; }
  W29[0] = 5.0;
  W30[0] = 34.0;
  { double r0 = (34.0*W5[0]); W30[0] = r0; }
  { double r0 = (5.0+W30[0]); W29[0] = r0; }
  { double r0 = (((casadi_int)W29[0]) >= 0 && ((casadi_int)W29[0]) < 8194 ? (x[3] + 17)[((casadi_int)W29[0])] : NAN); W30[0] = r0; }
  W29[0] = 5.0;
  W31[0] = 34.0;
  W32[0] = 1.0;
  { double r0 = (1.0+W5[0]); W32[0] = r0; }
  { double r0 = (34.0*W32[0]); W31[0] = r0; }
  { double r0 = (5.0+W31[0]); W29[0] = r0; }
  { double r0 = (((casadi_int)W29[0]) >= 0 && ((casadi_int)W29[0]) < 8194 ? (x[3] + 17)[((casadi_int)W29[0])] : NAN); W31[0] = r0; }
  { double r0 = (W31[0]-W30[0]); W31[0] = r0; }
  { double r0 = (W9[0]*W31[0]); tm_lane t0 = (W31[0])*D9[0]; W31[0] = r0; D31[0] = t0; }
  { double r0 = (W30[0]+W31[0]); tm_lane t0 = D31[0]; W30[0] = r0; D30[0] = t0; }
  W31[0] = 6.0;
  W29[0] = 34.0;
  { double r0 = (34.0*W5[0]); W29[0] = r0; }
  { double r0 = (6.0+W29[0]); W31[0] = r0; }
  { double r0 = (((casadi_int)W31[0]) >= 0 && ((casadi_int)W31[0]) < 8194 ? (x[3] + 17)[((casadi_int)W31[0])] : NAN); W29[0] = r0; }
  W31[0] = 6.0;
  W32[0] = 34.0;
  W33[0] = 1.0;
  { double r0 = (1.0+W5[0]); W33[0] = r0; }
  { double r0 = (34.0*W33[0]); W32[0] = r0; }
  { double r0 = (6.0+W32[0]); W31[0] = r0; }
  { double r0 = (((casadi_int)W31[0]) >= 0 && ((casadi_int)W31[0]) < 8194 ? (x[3] + 17)[((casadi_int)W31[0])] : NAN); W32[0] = r0; }
  { double r0 = (W32[0]-W29[0]); W32[0] = r0; }
  { double r0 = (W9[0]*W32[0]); tm_lane t0 = (W32[0])*D9[0]; W32[0] = r0; D32[0] = t0; }
  { double r0 = (W29[0]+W32[0]); tm_lane t0 = D32[0]; W29[0] = r0; D29[0] = t0; }
  W32[0] = 7.0;
  W31[0] = 34.0;
  { double r0 = (34.0*W5[0]); W31[0] = r0; }
  { double r0 = (7.0+W31[0]); W32[0] = r0; }
  { double r0 = (((casadi_int)W32[0]) >= 0 && ((casadi_int)W32[0]) < 8194 ? (x[3] + 17)[((casadi_int)W32[0])] : NAN); W31[0] = r0; }
  W32[0] = 7.0;
  W33[0] = 34.0;
  W34[0] = 1.0;
  { double r0 = (1.0+W5[0]); W34[0] = r0; }
  { double r0 = (34.0*W34[0]); W33[0] = r0; }
  { double r0 = (7.0+W33[0]); W32[0] = r0; }
  { double r0 = (((casadi_int)W32[0]) >= 0 && ((casadi_int)W32[0]) < 8194 ? (x[3] + 17)[((casadi_int)W32[0])] : NAN); W33[0] = r0; }
  { double r0 = (W33[0]-W31[0]); W33[0] = r0; }
  { double r0 = (W9[0]*W33[0]); tm_lane t0 = (W33[0])*D9[0]; W33[0] = r0; D33[0] = t0; }
  { double r0 = (W31[0]+W33[0]); tm_lane t0 = D33[0]; W31[0] = r0; D31[0] = t0; }
  W33[0] = 0.0;
  { double r0 = x[3][14]; tm_lane t0 = dx[3][14]; W32[0] = r0; D32[0] = t0; }
  { double r0 = x[3][15]; tm_lane t0 = dx[3][15]; W34[0] = r0; D34[0] = t0; }
  { const double* cx[] = {W0, W3, W18, W19, W14, W15, W23, W22, W28, W17, W30, W29, W31, W33, W32, W34}; const tm_lane* cdx[] = {0, D3, D18, D19, D14, D15, D23, D22, D28, D17, D30, D29, D31, 0, D32, D34}; double* cy[] = {W35, 0, W36, W37, W38, W39, W40}; tm_lane* cdy[] = {D35, 0, D36, D37, D38, D39, D40}; tm_dual4_wheel_rail_spatial_contact_outputs(cx, cdx, cy, cdy); }
  W0[0] = 1.0;
  W3[0] = 8.0;
  W19[0] = 34.0;
  { double r0 = (34.0*W5[0]); W19[0] = r0; }
  { double r0 = (8.0+W19[0]); W3[0] = r0; }
  { double r0 = (((casadi_int)W3[0]) >= 0 && ((casadi_int)W3[0]) < 8194 ? (x[3] + 17)[((casadi_int)W3[0])] : NAN); W19[0] = r0; }
  W3[0] = 8.0;
  W14[0] = 34.0;
  W15[0] = 1.0;
  { double r0 = (1.0+W5[0]); W15[0] = r0; }
  { double r0 = (34.0*W15[0]); W14[0] = r0; }
  { double r0 = (8.0+W14[0]); W3[0] = r0; }
  { double r0 = (((casadi_int)W3[0]) >= 0 && ((casadi_int)W3[0]) < 8194 ? (x[3] + 17)[((casadi_int)W3[0])] : NAN); W14[0] = r0; }
  { double r0 = (W14[0]-W19[0]); W14[0] = r0; }
  { double r0 = (W9[0]*W14[0]); tm_lane t0 = (W14[0])*D9[0]; W14[0] = r0; D14[0] = t0; }
  { double r0 = (W19[0]+W14[0]); tm_lane t0 = D14[0]; W19[0] = r0; D19[0] = t0; }
  { double r0 = (W4[0]-W19[0]); tm_lane t0 = D4[0] - D19[0]; W4[0] = r0; D4[0] = t0; }
  { double r0 = (W4[0]-W10[0]); tm_lane t0 = D4[0] - D10[0]; W4[0] = r0; D4[0] = t0; }
  W19[0] = 11.0;
  W14[0] = 34.0;
  { double r0 = (34.0*W5[0]); W14[0] = r0; }
  { double r0 = (11.0+W14[0]); W19[0] = r0; }
  { double r0 = (((casadi_int)W19[0]) >= 0 && ((casadi_int)W19[0]) < 8194 ? (x[3] + 17)[((casadi_int)W19[0])] : NAN); W14[0] = r0; }
  W19[0] = 11.0;
  W3[0] = 34.0;
  W15[0] = 1.0;
  { double r0 = (1.0+W5[0]); W15[0] = r0; }
  { double r0 = (34.0*W15[0]); W3[0] = r0; }
  { double r0 = (11.0+W3[0]); W19[0] = r0; }
  { double r0 = (((casadi_int)W19[0]) >= 0 && ((casadi_int)W19[0]) < 8194 ? (x[3] + 17)[((casadi_int)W19[0])] : NAN); W3[0] = r0; }
  { double r0 = (W3[0]-W14[0]); W3[0] = r0; }
  { double r0 = (W9[0]*W3[0]); tm_lane t0 = (W3[0])*D9[0]; W3[0] = r0; D3[0] = t0; }
  { double r0 = (W14[0]+W3[0]); tm_lane t0 = D3[0]; W14[0] = r0; D14[0] = t0; }
  { double r0 = (W14[0]-W8[0]); tm_lane t0 = D14[0] - D8[0]; W3[0] = r0; D3[0] = t0; }
  W19[0] = 9.0;
  W15[0] = 34.0;
  { double r0 = (34.0*W5[0]); W15[0] = r0; }
  { double r0 = (9.0+W15[0]); W19[0] = r0; }
  { double r0 = (((casadi_int)W19[0]) >= 0 && ((casadi_int)W19[0]) < 8194 ? (x[3] + 17)[((casadi_int)W19[0])] : NAN); W15[0] = r0; }
  W19[0] = 9.0;
  W23[0] = 34.0;
  W30[0] = 1.0;
  { double r0 = (1.0+W5[0]); W30[0] = r0; }
  { double r0 = (34.0*W30[0]); W23[0] = r0; }
  { double r0 = (9.0+W23[0]); W19[0] = r0; }
  { double r0 = (((casadi_int)W19[0]) >= 0 && ((casadi_int)W19[0]) < 8194 ? (x[3] + 17)[((casadi_int)W19[0])] : NAN); W23[0] = r0; }
  { double r0 = (W23[0]-W15[0]); W23[0] = r0; }
  { double r0 = (W9[0]*W23[0]); tm_lane t0 = (W23[0])*D9[0]; W23[0] = r0; D23[0] = t0; }
  { double r0 = (W15[0]+W23[0]); tm_lane t0 = D23[0]; W15[0] = r0; D15[0] = t0; }
  { double r0 = (W15[0]+W16[0]); tm_lane t0 = D15[0] + D16[0]; W23[0] = r0; D23[0] = t0; }
  W19[0] = 10.0;
  W30[0] = 34.0;
  { double r0 = (34.0*W5[0]); W30[0] = r0; }
  { double r0 = (10.0+W30[0]); W19[0] = r0; }
  { double r0 = (((casadi_int)W19[0]) >= 0 && ((casadi_int)W19[0]) < 8194 ? (x[3] + 17)[((casadi_int)W19[0])] : NAN); W30[0] = r0; }
  W19[0] = 10.0;
  W29[0] = 34.0;
  W31[0] = 1.0;
  { double r0 = (1.0+W5[0]); W31[0] = r0; }
  { double r0 = (34.0*W31[0]); W29[0] = r0; }
  { double r0 = (10.0+W29[0]); W19[0] = r0; }
  { double r0 = (((casadi_int)W19[0]) >= 0 && ((casadi_int)W19[0]) < 8194 ? (x[3] + 17)[((casadi_int)W19[0])] : NAN); W29[0] = r0; }
  { double r0 = (W29[0]-W30[0]); W29[0] = r0; }
  { double r0 = (W9[0]*W29[0]); tm_lane t0 = (W29[0])*D9[0]; W29[0] = r0; D29[0] = t0; }
  { double r0 = (W30[0]+W29[0]); tm_lane t0 = D29[0]; W30[0] = r0; D30[0] = t0; }
  { double r0 = tan(W30[0]); tm_lane t0 = D30[0]/(cos(W30[0])*cos(W30[0])); W29[0] = r0; D29[0] = t0; }
  { double r0 = (W23[0]*W29[0]); tm_lane t0 = (W29[0])*D23[0] + (W23[0])*D29[0]; W29[0] = r0; D29[0] = t0; }
  { double r0 = (W3[0]-W29[0]); tm_lane t0 = D3[0] - D29[0]; W3[0] = r0; D3[0] = t0; }
  { double r0 = (W12[0]*W3[0]); tm_lane t0 = (W3[0])*D12[0] + (W12[0])*D3[0]; W12[0] = r0; D12[0] = t0; }
  { double r0 = (W4[0]-W12[0]); tm_lane t0 = D4[0] - D12[0]; W4[0] = r0; D4[0] = t0; }
  W12[0] = 12.0;
  W3[0] = 34.0;
  { double r0 = (34.0*W5[0]); W3[0] = r0; }
  { double r0 = (12.0+W3[0]); W12[0] = r0; }
  { double r0 = (((casadi_int)W12[0]) >= 0 && ((casadi_int)W12[0]) < 8194 ? (x[3] + 17)[((casadi_int)W12[0])] : NAN); W3[0] = r0; }
  W12[0] = 12.0;
  W29[0] = 34.0;
  W19[0] = 1.0;
  { double r0 = (1.0+W5[0]); W19[0] = r0; }
  { double r0 = (34.0*W19[0]); W29[0] = r0; }
  { double r0 = (12.0+W29[0]); W12[0] = r0; }
  { double r0 = (((casadi_int)W12[0]) >= 0 && ((casadi_int)W12[0]) < 8194 ? (x[3] + 17)[((casadi_int)W12[0])] : NAN); W29[0] = r0; }
  { double r0 = (W29[0]-W3[0]); W29[0] = r0; }
  { double r0 = (W9[0]*W29[0]); tm_lane t0 = (W29[0])*D9[0]; W29[0] = r0; D29[0] = t0; }
  { double r0 = (W3[0]+W29[0]); tm_lane t0 = D29[0]; W3[0] = r0; D3[0] = t0; }
  W29[0] = 1.0;
  { double r0 = (W23[0]/W16[0]); tm_lane t0 = (D23[0] - r0*D16[0])/W16[0]; W12[0] = r0; D12[0] = t0; }
  { double r0 = (1.0-W12[0]); tm_lane t0 = -D12[0]; W29[0] = r0; D29[0] = t0; }
  { double r0 = (W17[0]*W29[0]); tm_lane t0 = (W29[0])*D17[0] + (W17[0])*D29[0]; W29[0] = r0; D29[0] = t0; }
  { double r0 = (W16[0]+W15[0]); tm_lane t0 = D16[0] + D15[0]; W15[0] = r0; D15[0] = t0; }
  { double r0 = (W20[0]*W15[0]); tm_lane t0 = (W15[0])*D20[0] + (W20[0])*D15[0]; W12[0] = r0; D12[0] = t0; }
  { double r0 = (W29[0]-W12[0]); tm_lane t0 = D29[0] - D12[0]; W29[0] = r0; D29[0] = t0; }
  { double r0 = (W14[0]-W8[0]); tm_lane t0 = D14[0] - D8[0]; W14[0] = r0; D14[0] = t0; }
  { double r0 = (W22[0]*W14[0]); tm_lane t0 = (W14[0])*D22[0] + (W22[0])*D14[0]; W12[0] = r0; D12[0] = t0; }
  { double r0 = (W29[0]-W12[0]); tm_lane t0 = D29[0] - D12[0]; W29[0] = r0; D29[0] = t0; }
  { double r0 = (W25[0]*W15[0]); tm_lane t0 = (W15[0])*D25[0] + (W25[0])*D15[0]; W15[0] = r0; D15[0] = t0; }
  { double r0 = (W24[0]+W15[0]); tm_lane t0 = D24[0] + D15[0]; W15[0] = r0; D15[0] = t0; }
  { double r0 = (W17[0]*W26[0]); tm_lane t0 = (W26[0])*D17[0] + (W17[0])*D26[0]; W12[0] = r0; D12[0] = t0; }
  { double r0 = (W12[0]*W23[0]); tm_lane t0 = (W23[0])*D12[0] + (W12[0])*D23[0]; W12[0] = r0; D12[0] = t0; }
  { double r0 = (W12[0]/W16[0]); tm_lane t0 = (D12[0] - r0*D16[0])/W16[0]; W12[0] = r0; D12[0] = t0; }
  { double r0 = (W15[0]-W12[0]); tm_lane t0 = D15[0] - D12[0]; W15[0] = r0; D15[0] = t0; }
  { double r0 = (W25[0]*W14[0]); tm_lane t0 = (W14[0])*D25[0] + (W25[0])*D14[0]; W14[0] = r0; D14[0] = t0; }
  { double r0 = (W27[0]+W14[0]); tm_lane t0 = D27[0] + D14[0]; W14[0] = r0; D14[0] = t0; }
  W12[0] = 13.0;
  W23[0] = 34.0;
  { double r0 = (34.0*W5[0]); W23[0] = r0; }
  { double r0 = (13.0+W23[0]); W12[0] = r0; }
  { double r0 = (((casadi_int)W12[0]) >= 0 && ((casadi_int)W12[0]) < 8194 ? (x[3] + 17)[((casadi_int)W12[0])] : NAN); W23[0] = r0; }
  W12[0] = 13.0;
  W19[0] = 34.0;
  W31[0] = 1.0;
  { double r0 = (1.0+W5[0]); W31[0] = r0; }
  { double r0 = (34.0*W31[0]); W19[0] = r0; }
  { double r0 = (13.0+W19[0]); W12[0] = r0; }
  { double r0 = (((casadi_int)W12[0]) >= 0 && ((casadi_int)W12[0]) < 8194 ? (x[3] + 17)[((casadi_int)W12[0])] : NAN); W19[0] = r0; }
  { double r0 = (W19[0]-W23[0]); W19[0] = r0; }
  { double r0 = (W9[0]*W19[0]); tm_lane t0 = (W19[0])*D9[0]; W19[0] = r0; D19[0] = t0; }
  { double r0 = (W23[0]+W19[0]); tm_lane t0 = D19[0]; W23[0] = r0; D23[0] = t0; }
  W19[0] = 14.0;
  W12[0] = 34.0;
  { double r0 = (34.0*W5[0]); W12[0] = r0; }
  { double r0 = (14.0+W12[0]); W19[0] = r0; }
  { double r0 = (((casadi_int)W19[0]) >= 0 && ((casadi_int)W19[0]) < 8194 ? (x[3] + 17)[((casadi_int)W19[0])] : NAN); W12[0] = r0; }
  W19[0] = 14.0;
  W31[0] = 34.0;
  W33[0] = 1.0;
  { double r0 = (1.0+W5[0]); W33[0] = r0; }
  { double r0 = (34.0*W33[0]); W31[0] = r0; }
  { double r0 = (14.0+W31[0]); W19[0] = r0; }
  { double r0 = (((casadi_int)W19[0]) >= 0 && ((casadi_int)W19[0]) < 8194 ? (x[3] + 17)[((casadi_int)W19[0])] : NAN); W31[0] = r0; }
  { double r0 = (W31[0]-W12[0]); W31[0] = r0; }
  { double r0 = (W9[0]*W31[0]); tm_lane t0 = (W31[0])*D9[0]; W31[0] = r0; D31[0] = t0; }
  { double r0 = (W12[0]+W31[0]); tm_lane t0 = D31[0]; W12[0] = r0; D12[0] = t0; }
  W31[0] = 15.0;
  W19[0] = 34.0;
  { double r0 = (34.0*W5[0]); W19[0] = r0; }
  { double r0 = (15.0+W19[0]); W31[0] = r0; }
  { double r0 = (((casadi_int)W31[0]) >= 0 && ((casadi_int)W31[0]) < 8194 ? (x[3] + 17)[((casadi_int)W31[0])] : NAN); W19[0] = r0; }
  W31[0] = 15.0;
  W33[0] = 34.0;
  W41[0] = 1.0;
  { double r0 = (1.0+W5[0]); W41[0] = r0; }
  { double r0 = (34.0*W41[0]); W33[0] = r0; }
  { double r0 = (15.0+W33[0]); W31[0] = r0; }
  { double r0 = (((casadi_int)W31[0]) >= 0 && ((casadi_int)W31[0]) < 8194 ? (x[3] + 17)[((casadi_int)W31[0])] : NAN); W33[0] = r0; }
  { double r0 = (W33[0]-W19[0]); W33[0] = r0; }
  { double r0 = (W9[0]*W33[0]); tm_lane t0 = (W33[0])*D9[0]; W33[0] = r0; D33[0] = t0; }
  { double r0 = (W19[0]+W33[0]); tm_lane t0 = D33[0]; W19[0] = r0; D19[0] = t0; }
  W33[0] = 0.0;
  { const double* cx[] = {W0, W4, W30, W3, W29, W15, W14, W22, W28, W17, W23, W12, W19, W33, W32, W34}; const tm_lane* cdx[] = {0, D4, D30, D3, D29, D15, D14, D22, D28, D17, D23, D12, D19, 0, D32, D34}; double* cy[] = {W31, 0, W41, W42, 0, 0, 0}; tm_lane* cdy[] = {D31, 0, D41, D42, 0, 0, 0}; tm_dual5_wheel_rail_spatial_contact_outputs(cx, cdx, cy, cdy); }
  { double r0 = (W37[0]+W42[0]); tm_lane t0 = D37[0] + D42[0]; W0[0] = r0; D0[0] = t0; }
  y[0][0] = W0[0];
  dy[0][0] = D0[0];
  { double r0 = (W36[0]+W41[0]); tm_lane t0 = D36[0] + D41[0]; W0[0] = r0; D0[0] = t0; }
  y[0][1] = W0[0];
  dy[0][1] = D0[0];
  { double r0 = (W41[0]+W36[0]); tm_lane t0 = D41[0] + D36[0]; W0[0] = r0; D0[0] = t0; }
  W4[0] = 1e-06;
  { double r0 = (1e-06+W37[0]); tm_lane t0 = D37[0]; W4[0] = r0; D4[0] = t0; }
  { double r0 = (W4[0]+W42[0]); tm_lane t0 = D4[0] + D42[0]; W4[0] = r0; D4[0] = t0; }
  { double r0 = (W0[0]/W4[0]); tm_lane t0 = (D0[0] - r0*D4[0])/W4[0]; W0[0] = r0; D0[0] = t0; }
  { double r0 = (-W0[0]); tm_lane t0 = -D0[0]; W0[0] = r0; D0[0] = t0; }
  y[0][2] = W0[0];
  dy[0][2] = D0[0];
  W0[0] = 0.5;
  W4[0] = (-1.0);
  W30[0] = 33.0;
  W3[0] = 34.0;
  { double r0 = (34.0*W5[0]); W3[0] = r0; }
  { double r0 = (33.0+W3[0]); W30[0] = r0; }
  { double r0 = (((casadi_int)W30[0]) >= 0 && ((casadi_int)W30[0]) < 8194 ? (x[3] + 17)[((casadi_int)W30[0])] : NAN); W3[0] = r0; }
  W30[0] = 33.0;
  W29[0] = 34.0;
  W15[0] = 1.0;
  { double r0 = (1.0+W5[0]); W15[0] = r0; }
  { double r0 = (34.0*W15[0]); W29[0] = r0; }
  { double r0 = (33.0+W29[0]); W30[0] = r0; }
  { double r0 = (((casadi_int)W30[0]) >= 0 && ((casadi_int)W30[0]) < 8194 ? (x[3] + 17)[((casadi_int)W30[0])] : NAN); W29[0] = r0; }
  { double r0 = (W29[0]-W3[0]); W29[0] = r0; }
  { double r0 = (W9[0]*W29[0]); tm_lane t0 = (W29[0])*D9[0]; W29[0] = r0; D29[0] = t0; }
  { double r0 = (W3[0]+W29[0]); tm_lane t0 = D29[0]; W3[0] = r0; D3[0] = t0; }
  W29[0] = 16.0;
  W30[0] = 34.0;
  { double r0 = (34.0*W5[0]); W30[0] = r0; }
  { double r0 = (16.0+W30[0]); W29[0] = r0; }
  { double r0 = (((casadi_int)W29[0]) >= 0 && ((casadi_int)W29[0]) < 8194 ? (x[3] + 17)[((casadi_int)W29[0])] : NAN); W30[0] = r0; }
  W29[0] = 16.0;
  W15[0] = 34.0;
  W14[0] = 1.0;
  { double r0 = (1.0+W5[0]); W14[0] = r0; }
  { double r0 = (34.0*W14[0]); W15[0] = r0; }
  { double r0 = (16.0+W15[0]); W29[0] = r0; }
  { double r0 = (((casadi_int)W29[0]) >= 0 && ((casadi_int)W29[0]) < 8194 ? (x[3] + 17)[((casadi_int)W29[0])] : NAN); W15[0] = r0; }
  { double r0 = (W15[0]-W30[0]); W15[0] = r0; }
  { double r0 = (W9[0]*W15[0]); tm_lane t0 = (W15[0])*D9[0]; W15[0] = r0; D15[0] = t0; }
  { double r0 = (W30[0]+W15[0]); tm_lane t0 = D15[0]; W30[0] = r0; D30[0] = t0; }
  { double r0 = (W3[0]-W30[0]); tm_lane t0 = D3[0] - D30[0]; W30[0] = r0; D30[0] = t0; }
  { double r0 = (W30[0]-W10[0]); tm_lane t0 = D30[0] - D10[0]; W30[0] = r0; D30[0] = t0; }
  W15[0] = 32.0;
  W29[0] = 34.0;
  { double r0 = (34.0*W5[0]); W29[0] = r0; }
  { double r0 = (32.0+W29[0]); W15[0] = r0; }
  { double r0 = (((casadi_int)W15[0]) >= 0 && ((casadi_int)W15[0]) < 8194 ? (x[3] + 17)[((casadi_int)W15[0])] : NAN); W29[0] = r0; }
  W15[0] = 32.0;
  W14[0] = 34.0;
  W23[0] = 1.0;
  { double r0 = (1.0+W5[0]); W23[0] = r0; }
  { double r0 = (34.0*W23[0]); W14[0] = r0; }
  { double r0 = (32.0+W14[0]); W15[0] = r0; }
  { double r0 = (((casadi_int)W15[0]) >= 0 && ((casadi_int)W15[0]) < 8194 ? (x[3] + 17)[((casadi_int)W15[0])] : NAN); W14[0] = r0; }
  { double r0 = (W14[0]-W29[0]); W14[0] = r0; }
  { double r0 = (W9[0]*W14[0]); tm_lane t0 = (W14[0])*D9[0]; W14[0] = r0; D14[0] = t0; }
  { double r0 = (W29[0]+W14[0]); tm_lane t0 = D14[0]; W29[0] = r0; D29[0] = t0; }
  { double r0 = (W6[0]-W29[0]); tm_lane t0 = D6[0] - D29[0]; W6[0] = r0; D6[0] = t0; }
  W29[0] = 19.0;
  W14[0] = 34.0;
  { double r0 = (34.0*W5[0]); W14[0] = r0; }
  { double r0 = (19.0+W14[0]); W29[0] = r0; }
  { double r0 = (((casadi_int)W29[0]) >= 0 && ((casadi_int)W29[0]) < 8194 ? (x[3] + 17)[((casadi_int)W29[0])] : NAN); W14[0] = r0; }
  W29[0] = 19.0;
  W15[0] = 34.0;
  W23[0] = 1.0;
  { double r0 = (1.0+W5[0]); W23[0] = r0; }
  { double r0 = (34.0*W23[0]); W15[0] = r0; }
  { double r0 = (19.0+W15[0]); W29[0] = r0; }
  { double r0 = (((casadi_int)W29[0]) >= 0 && ((casadi_int)W29[0]) < 8194 ? (x[3] + 17)[((casadi_int)W29[0])] : NAN); W15[0] = r0; }
  { double r0 = (W15[0]-W14[0]); W15[0] = r0; }
  { double r0 = (W9[0]*W15[0]); tm_lane t0 = (W15[0])*D9[0]; W15[0] = r0; D15[0] = t0; }
  { double r0 = (W14[0]+W15[0]); tm_lane t0 = D15[0]; W14[0] = r0; D14[0] = t0; }
  { double r0 = (W14[0]-W8[0]); tm_lane t0 = D14[0] - D8[0]; W15[0] = r0; D15[0] = t0; }
  W29[0] = 17.0;
  W23[0] = 34.0;
  { double r0 = (34.0*W5[0]); W23[0] = r0; }
  { double r0 = (17.0+W23[0]); W29[0] = r0; }
  { double r0 = (((casadi_int)W29[0]) >= 0 && ((casadi_int)W29[0]) < 8194 ? (x[3] + 17)[((casadi_int)W29[0])] : NAN); W23[0] = r0; }
  W29[0] = 17.0;
  W12[0] = 34.0;
  W19[0] = 1.0;
  { double r0 = (1.0+W5[0]); W19[0] = r0; }
  { double r0 = (34.0*W19[0]); W12[0] = r0; }
  { double r0 = (17.0+W12[0]); W29[0] = r0; }
  { double r0 = (((casadi_int)W29[0]) >= 0 && ((casadi_int)W29[0]) < 8194 ? (x[3] + 17)[((casadi_int)W29[0])] : NAN); W12[0] = r0; }
  { double r0 = (W12[0]-W23[0]); W12[0] = r0; }
  { double r0 = (W9[0]*W12[0]); tm_lane t0 = (W12[0])*D9[0]; W12[0] = r0; D12[0] = t0; }
  { double r0 = (W23[0]+W12[0]); tm_lane t0 = D12[0]; W23[0] = r0; D23[0] = t0; }
  { double r0 = (W16[0]+W23[0]); tm_lane t0 = D16[0] + D23[0]; W12[0] = r0; D12[0] = t0; }
  W29[0] = 18.0;
  W19[0] = 34.0;
  { double r0 = (34.0*W5[0]); W19[0] = r0; }
  { double r0 = (18.0+W19[0]); W29[0] = r0; }
  { double r0 = (((casadi_int)W29[0]) >= 0 && ((casadi_int)W29[0]) < 8194 ? (x[3] + 17)[((casadi_int)W29[0])] : NAN); W19[0] = r0; }
  W29[0] = 18.0;
  W33[0] = 34.0;
  W43[0] = 1.0;
  { double r0 = (1.0+W5[0]); W43[0] = r0; }
  { double r0 = (34.0*W43[0]); W33[0] = r0; }
  { double r0 = (18.0+W33[0]); W29[0] = r0; }
  { double r0 = (((casadi_int)W29[0]) >= 0 && ((casadi_int)W29[0]) < 8194 ? (x[3] + 17)[((casadi_int)W29[0])] : NAN); W33[0] = r0; }
  { double r0 = (W33[0]-W19[0]); W33[0] = r0; }
  { double r0 = (W9[0]*W33[0]); tm_lane t0 = (W33[0])*D9[0]; W33[0] = r0; D33[0] = t0; }
  { double r0 = (W19[0]+W33[0]); tm_lane t0 = D33[0]; W19[0] = r0; D19[0] = t0; }
  { double r0 = tan(W19[0]); tm_lane t0 = D19[0]/(cos(W19[0])*cos(W19[0])); W33[0] = r0; D33[0] = t0; }
  { double r0 = (W12[0]*W33[0]); tm_lane t0 = (W33[0])*D12[0] + (W12[0])*D33[0]; W33[0] = r0; D33[0] = t0; }
  { double r0 = (W15[0]+W33[0]); tm_lane t0 = D15[0] + D33[0]; W15[0] = r0; D15[0] = t0; }
  { double r0 = (W6[0]*W15[0]); tm_lane t0 = (W15[0])*D6[0] + (W6[0])*D15[0]; W15[0] = r0; D15[0] = t0; }
  { double r0 = (W30[0]-W15[0]); tm_lane t0 = D30[0] - D15[0]; W30[0] = r0; D30[0] = t0; }
  W15[0] = 20.0;
  W33[0] = 34.0;
  { double r0 = (34.0*W5[0]); W33[0] = r0; }
  { double r0 = (20.0+W33[0]); W15[0] = r0; }
  { double r0 = (((casadi_int)W15[0]) >= 0 && ((casadi_int)W15[0]) < 8194 ? (x[3] + 17)[((casadi_int)W15[0])] : NAN); W33[0] = r0; }
  W15[0] = 20.0;
  W29[0] = 34.0;
  W43[0] = 1.0;
  { double r0 = (1.0+W5[0]); W43[0] = r0; }
  { double r0 = (34.0*W43[0]); W29[0] = r0; }
  { double r0 = (20.0+W29[0]); W15[0] = r0; }
  { double r0 = (((casadi_int)W15[0]) >= 0 && ((casadi_int)W15[0]) < 8194 ? (x[3] + 17)[((casadi_int)W15[0])] : NAN); W29[0] = r0; }
  { double r0 = (W29[0]-W33[0]); W29[0] = r0; }
  { double r0 = (W9[0]*W29[0]); tm_lane t0 = (W29[0])*D9[0]; W29[0] = r0; D29[0] = t0; }
  { double r0 = (W33[0]+W29[0]); tm_lane t0 = D29[0]; W33[0] = r0; D33[0] = t0; }
  W29[0] = 1.0;
  { double r0 = (W23[0]+W16[0]); tm_lane t0 = D23[0] + D16[0]; W23[0] = r0; D23[0] = t0; }
  { double r0 = (W23[0]/W16[0]); tm_lane t0 = (D23[0] - r0*D16[0])/W16[0]; W15[0] = r0; D15[0] = t0; }
  { double r0 = (1.0-W15[0]); tm_lane t0 = -D15[0]; W29[0] = r0; D29[0] = t0; }
  { double r0 = (W17[0]*W29[0]); tm_lane t0 = (W29[0])*D17[0] + (W17[0])*D29[0]; W29[0] = r0; D29[0] = t0; }
  { double r0 = (W20[0]*W12[0]); tm_lane t0 = (W12[0])*D20[0] + (W20[0])*D12[0]; W15[0] = r0; D15[0] = t0; }
  { double r0 = (W29[0]-W15[0]); tm_lane t0 = D29[0] - D15[0]; W29[0] = r0; D29[0] = t0; }
  { double r0 = (W14[0]-W8[0]); tm_lane t0 = D14[0] - D8[0]; W15[0] = r0; D15[0] = t0; }
  { double r0 = (W22[0]*W15[0]); tm_lane t0 = (W15[0])*D22[0] + (W22[0])*D15[0]; W43[0] = r0; D43[0] = t0; }
  { double r0 = (W29[0]-W43[0]); tm_lane t0 = D29[0] - D43[0]; W29[0] = r0; D29[0] = t0; }
  { double r0 = (W25[0]*W12[0]); tm_lane t0 = (W12[0])*D25[0] + (W25[0])*D12[0]; W12[0] = r0; D12[0] = t0; }
  { double r0 = (W24[0]+W12[0]); tm_lane t0 = D24[0] + D12[0]; W12[0] = r0; D12[0] = t0; }
  { double r0 = (W17[0]*W26[0]); tm_lane t0 = (W26[0])*D17[0] + (W17[0])*D26[0]; W43[0] = r0; D43[0] = t0; }
  { double r0 = (W43[0]*W23[0]); tm_lane t0 = (W23[0])*D43[0] + (W43[0])*D23[0]; W43[0] = r0; D43[0] = t0; }
  { double r0 = (W43[0]/W16[0]); tm_lane t0 = (D43[0] - r0*D16[0])/W16[0]; W43[0] = r0; D43[0] = t0; }
  { double r0 = (W12[0]-W43[0]); tm_lane t0 = D12[0] - D43[0]; W12[0] = r0; D12[0] = t0; }
  { double r0 = (W25[0]*W15[0]); tm_lane t0 = (W15[0])*D25[0] + (W25[0])*D15[0]; W15[0] = r0; D15[0] = t0; }
  { double r0 = (W27[0]+W15[0]); tm_lane t0 = D27[0] + D15[0]; W15[0] = r0; D15[0] = t0; }
  W43[0] = 21.0;
  W44[0] = 34.0;
  { double r0 = (34.0*W5[0]); W44[0] = r0; }
  { double r0 = (21.0+W44[0]); W43[0] = r0; }
  { double r0 = (((casadi_int)W43[0]) >= 0 && ((casadi_int)W43[0]) < 8194 ? (x[3] + 17)[((casadi_int)W43[0])] : NAN); W44[0] = r0; }
  W43[0] = 21.0;
  W45[0] = 34.0;
  W46[0] = 1.0;
  { double r0 = (1.0+W5[0]); W46[0] = r0; }
  { double r0 = (34.0*W46[0]); W45[0] = r0; }
  { double r0 = (21.0+W45[0]); W43[0] = r0; }
  { double r0 = (((casadi_int)W43[0]) >= 0 && ((casadi_int)W43[0]) < 8194 ? (x[3] + 17)[((casadi_int)W43[0])] : NAN); W45[0] = r0; }
  { double r0 = (W45[0]-W44[0]); W45[0] = r0; }
  { double r0 = (W9[0]*W45[0]); tm_lane t0 = (W45[0])*D9[0]; W45[0] = r0; D45[0] = t0; }
  { double r0 = (W44[0]+W45[0]); tm_lane t0 = D45[0]; W44[0] = r0; D44[0] = t0; }
  W45[0] = 22.0;
  W43[0] = 34.0;
  { double r0 = (34.0*W5[0]); W43[0] = r0; }
  { double r0 = (22.0+W43[0]); W45[0] = r0; }
  { double r0 = (((casadi_int)W45[0]) >= 0 && ((casadi_int)W45[0]) < 8194 ? (x[3] + 17)[((casadi_int)W45[0])] : NAN); W43[0] = r0; }
  W45[0] = 22.0;
  W46[0] = 34.0;
  W47[0] = 1.0;
  { double r0 = (1.0+W5[0]); W47[0] = r0; }
  { double r0 = (34.0*W47[0]); W46[0] = r0; }
  { double r0 = (22.0+W46[0]); W45[0] = r0; }
  { double r0 = (((casadi_int)W45[0]) >= 0 && ((casadi_int)W45[0]) < 8194 ? (x[3] + 17)[((casadi_int)W45[0])] : NAN); W46[0] = r0; }
  { double r0 = (W46[0]-W43[0]); W46[0] = r0; }
  { double r0 = (W9[0]*W46[0]); tm_lane t0 = (W46[0])*D9[0]; W46[0] = r0; D46[0] = t0; }
  { double r0 = (W43[0]+W46[0]); tm_lane t0 = D46[0]; W43[0] = r0; D43[0] = t0; }
  W46[0] = 23.0;
  W45[0] = 34.0;
  { double r0 = (34.0*W5[0]); W45[0] = r0; }
  { double r0 = (23.0+W45[0]); W46[0] = r0; }
  { double r0 = (((casadi_int)W46[0]) >= 0 && ((casadi_int)W46[0]) < 8194 ? (x[3] + 17)[((casadi_int)W46[0])] : NAN); W45[0] = r0; }
  W46[0] = 23.0;
  W47[0] = 34.0;
  W48[0] = 1.0;
  { double r0 = (1.0+W5[0]); W48[0] = r0; }
  { double r0 = (34.0*W48[0]); W47[0] = r0; }
  { double r0 = (23.0+W47[0]); W46[0] = r0; }
  { double r0 = (((casadi_int)W46[0]) >= 0 && ((casadi_int)W46[0]) < 8194 ? (x[3] + 17)[((casadi_int)W46[0])] : NAN); W47[0] = r0; }
  { double r0 = (W47[0]-W45[0]); W47[0] = r0; }
  { double r0 = (W9[0]*W47[0]); tm_lane t0 = (W47[0])*D9[0]; W47[0] = r0; D47[0] = t0; }
  { double r0 = (W45[0]+W47[0]); tm_lane t0 = D47[0]; W45[0] = r0; D45[0] = t0; }
  W47[0] = 0.0;
  { const double* cx[] = {W4, W30, W19, W33, W29, W12, W15, W22, W28, W17, W44, W43, W45, W47, W32, W34}; const tm_lane* cdx[] = {0, D30, D19, D33, D29, D12, D15, D22, D28, D17, D44, D43, D45, 0, D32, D34}; double* cy[] = {W46, 0, W48, W49, W50, W51, W52}; tm_lane* cdy[] = {D46, 0, D48, D49, D50, D51, D52}; tm_dual4_wheel_rail_spatial_contact_outputs(cx, cdx, cy, cdy); }
  { double r0 = (0.5*W49[0]); tm_lane t0 = (0.5)*D49[0]; W0[0] = r0; D0[0] = t0; }
  W4[0] = 0.5;
  W30[0] = (-1.0);
  W33[0] = 24.0;
  W29[0] = 34.0;
  { double r0 = (34.0*W5[0]); W29[0] = r0; }
  { double r0 = (24.0+W29[0]); W33[0] = r0; }
  { double r0 = (((casadi_int)W33[0]) >= 0 && ((casadi_int)W33[0]) < 8194 ? (x[3] + 17)[((casadi_int)W33[0])] : NAN); W29[0] = r0; }
  W33[0] = 24.0;
  W12[0] = 34.0;
  W15[0] = 1.0;
  { double r0 = (1.0+W5[0]); W15[0] = r0; }
  { double r0 = (34.0*W15[0]); W12[0] = r0; }
  { double r0 = (24.0+W12[0]); W33[0] = r0; }
  { double r0 = (((casadi_int)W33[0]) >= 0 && ((casadi_int)W33[0]) < 8194 ? (x[3] + 17)[((casadi_int)W33[0])] : NAN); W12[0] = r0; }
  { double r0 = (W12[0]-W29[0]); W12[0] = r0; }
  { double r0 = (W9[0]*W12[0]); tm_lane t0 = (W12[0])*D9[0]; W12[0] = r0; D12[0] = t0; }
  { double r0 = (W29[0]+W12[0]); tm_lane t0 = D12[0]; W29[0] = r0; D29[0] = t0; }
  { double r0 = (W3[0]-W29[0]); tm_lane t0 = D3[0] - D29[0]; W3[0] = r0; D3[0] = t0; }
  { double r0 = (W3[0]-W10[0]); tm_lane t0 = D3[0] - D10[0]; W3[0] = r0; D3[0] = t0; }
  W10[0] = 27.0;
  W29[0] = 34.0;
  { double r0 = (34.0*W5[0]); W29[0] = r0; }
  { double r0 = (27.0+W29[0]); W10[0] = r0; }
  { double r0 = (((casadi_int)W10[0]) >= 0 && ((casadi_int)W10[0]) < 8194 ? (x[3] + 17)[((casadi_int)W10[0])] : NAN); W29[0] = r0; }
  W10[0] = 27.0;
  W12[0] = 34.0;
  W33[0] = 1.0;
  { double r0 = (1.0+W5[0]); W33[0] = r0; }
  { double r0 = (34.0*W33[0]); W12[0] = r0; }
  { double r0 = (27.0+W12[0]); W10[0] = r0; }
  { double r0 = (((casadi_int)W10[0]) >= 0 && ((casadi_int)W10[0]) < 8194 ? (x[3] + 17)[((casadi_int)W10[0])] : NAN); W12[0] = r0; }
  { double r0 = (W12[0]-W29[0]); W12[0] = r0; }
  { double r0 = (W9[0]*W12[0]); tm_lane t0 = (W12[0])*D9[0]; W12[0] = r0; D12[0] = t0; }
  { double r0 = (W29[0]+W12[0]); tm_lane t0 = D12[0]; W29[0] = r0; D29[0] = t0; }
  { double r0 = (W29[0]-W8[0]); tm_lane t0 = D29[0] - D8[0]; W12[0] = r0; D12[0] = t0; }
  W10[0] = 25.0;
  W33[0] = 34.0;
  { double r0 = (34.0*W5[0]); W33[0] = r0; }
  { double r0 = (25.0+W33[0]); W10[0] = r0; }
  { double r0 = (((casadi_int)W10[0]) >= 0 && ((casadi_int)W10[0]) < 8194 ? (x[3] + 17)[((casadi_int)W10[0])] : NAN); W33[0] = r0; }
  W10[0] = 25.0;
  W15[0] = 34.0;
  W44[0] = 1.0;
  { double r0 = (1.0+W5[0]); W44[0] = r0; }
  { double r0 = (34.0*W44[0]); W15[0] = r0; }
  { double r0 = (25.0+W15[0]); W10[0] = r0; }
  { double r0 = (((casadi_int)W10[0]) >= 0 && ((casadi_int)W10[0]) < 8194 ? (x[3] + 17)[((casadi_int)W10[0])] : NAN); W15[0] = r0; }
  { double r0 = (W15[0]-W33[0]); W15[0] = r0; }
  { double r0 = (W9[0]*W15[0]); tm_lane t0 = (W15[0])*D9[0]; W15[0] = r0; D15[0] = t0; }
  { double r0 = (W33[0]+W15[0]); tm_lane t0 = D15[0]; W33[0] = r0; D33[0] = t0; }
  { double r0 = (W16[0]+W33[0]); tm_lane t0 = D16[0] + D33[0]; W15[0] = r0; D15[0] = t0; }
  W10[0] = 26.0;
  W44[0] = 34.0;
  { double r0 = (34.0*W5[0]); W44[0] = r0; }
  { double r0 = (26.0+W44[0]); W10[0] = r0; }
  { double r0 = (((casadi_int)W10[0]) >= 0 && ((casadi_int)W10[0]) < 8194 ? (x[3] + 17)[((casadi_int)W10[0])] : NAN); W44[0] = r0; }
  W10[0] = 26.0;
  W43[0] = 34.0;
  W45[0] = 1.0;
  { double r0 = (1.0+W5[0]); W45[0] = r0; }
  { double r0 = (34.0*W45[0]); W43[0] = r0; }
  { double r0 = (26.0+W43[0]); W10[0] = r0; }
  { double r0 = (((casadi_int)W10[0]) >= 0 && ((casadi_int)W10[0]) < 8194 ? (x[3] + 17)[((casadi_int)W10[0])] : NAN); W43[0] = r0; }
  { double r0 = (W43[0]-W44[0]); W43[0] = r0; }
  { double r0 = (W9[0]*W43[0]); tm_lane t0 = (W43[0])*D9[0]; W43[0] = r0; D43[0] = t0; }
  { double r0 = (W44[0]+W43[0]); tm_lane t0 = D43[0]; W44[0] = r0; D44[0] = t0; }
  { double r0 = tan(W44[0]); tm_lane t0 = D44[0]/(cos(W44[0])*cos(W44[0])); W43[0] = r0; D43[0] = t0; }
  { double r0 = (W15[0]*W43[0]); tm_lane t0 = (W43[0])*D15[0] + (W15[0])*D43[0]; W43[0] = r0; D43[0] = t0; }
  { double r0 = (W12[0]+W43[0]); tm_lane t0 = D12[0] + D43[0]; W12[0] = r0; D12[0] = t0; }
  { double r0 = (W6[0]*W12[0]); tm_lane t0 = (W12[0])*D6[0] + (W6[0])*D12[0]; W6[0] = r0; D6[0] = t0; }
  { double r0 = (W3[0]-W6[0]); tm_lane t0 = D3[0] - D6[0]; W3[0] = r0; D3[0] = t0; }
  W6[0] = 28.0;
  W12[0] = 34.0;
  { double r0 = (34.0*W5[0]); W12[0] = r0; }
  { double r0 = (28.0+W12[0]); W6[0] = r0; }
  { double r0 = (((casadi_int)W6[0]) >= 0 && ((casadi_int)W6[0]) < 8194 ? (x[3] + 17)[((casadi_int)W6[0])] : NAN); W12[0] = r0; }
  W6[0] = 28.0;
  W43[0] = 34.0;
  W10[0] = 1.0;
  { double r0 = (1.0+W5[0]); W10[0] = r0; }
  { double r0 = (34.0*W10[0]); W43[0] = r0; }
  { double r0 = (28.0+W43[0]); W6[0] = r0; }
  { double r0 = (((casadi_int)W6[0]) >= 0 && ((casadi_int)W6[0]) < 8194 ? (x[3] + 17)[((casadi_int)W6[0])] : NAN); W43[0] = r0; }
  { double r0 = (W43[0]-W12[0]); W43[0] = r0; }
  { double r0 = (W9[0]*W43[0]); tm_lane t0 = (W43[0])*D9[0]; W43[0] = r0; D43[0] = t0; }
  { double r0 = (W12[0]+W43[0]); tm_lane t0 = D43[0]; W12[0] = r0; D12[0] = t0; }
  W43[0] = 1.0;
  { double r0 = (W33[0]+W16[0]); tm_lane t0 = D33[0] + D16[0]; W33[0] = r0; D33[0] = t0; }
  { double r0 = (W33[0]/W16[0]); tm_lane t0 = (D33[0] - r0*D16[0])/W16[0]; W6[0] = r0; D6[0] = t0; }
  { double r0 = (1.0-W6[0]); tm_lane t0 = -D6[0]; W43[0] = r0; D43[0] = t0; }
  { double r0 = (W17[0]*W43[0]); tm_lane t0 = (W43[0])*D17[0] + (W17[0])*D43[0]; W43[0] = r0; D43[0] = t0; }
  { double r0 = (W20[0]*W15[0]); tm_lane t0 = (W15[0])*D20[0] + (W20[0])*D15[0]; W20[0] = r0; D20[0] = t0; }
  { double r0 = (W43[0]-W20[0]); tm_lane t0 = D43[0] - D20[0]; W43[0] = r0; D43[0] = t0; }
  { double r0 = (W29[0]-W8[0]); tm_lane t0 = D29[0] - D8[0]; W29[0] = r0; D29[0] = t0; }
  { double r0 = (W22[0]*W29[0]); tm_lane t0 = (W29[0])*D22[0] + (W22[0])*D29[0]; W20[0] = r0; D20[0] = t0; }
  { double r0 = (W43[0]-W20[0]); tm_lane t0 = D43[0] - D20[0]; W43[0] = r0; D43[0] = t0; }
  { double r0 = (W25[0]*W15[0]); tm_lane t0 = (W15[0])*D25[0] + (W25[0])*D15[0]; W15[0] = r0; D15[0] = t0; }
  { double r0 = (W24[0]+W15[0]); tm_lane t0 = D24[0] + D15[0]; W24[0] = r0; D24[0] = t0; }
  { double r0 = (W17[0]*W26[0]); tm_lane t0 = (W26[0])*D17[0] + (W17[0])*D26[0]; W26[0] = r0; D26[0] = t0; }
  { double r0 = (W26[0]*W33[0]); tm_lane t0 = (W33[0])*D26[0] + (W26[0])*D33[0]; W26[0] = r0; D26[0] = t0; }
  { double r0 = (W26[0]/W16[0]); tm_lane t0 = (D26[0] - r0*D16[0])/W16[0]; W26[0] = r0; D26[0] = t0; }
  { double r0 = (W24[0]-W26[0]); tm_lane t0 = D24[0] - D26[0]; W24[0] = r0; D24[0] = t0; }
  { double r0 = (W25[0]*W29[0]); tm_lane t0 = (W29[0])*D25[0] + (W25[0])*D29[0]; W25[0] = r0; D25[0] = t0; }
  { double r0 = (W27[0]+W25[0]); tm_lane t0 = D27[0] + D25[0]; W27[0] = r0; D27[0] = t0; }
  W25[0] = 29.0;
  W29[0] = 34.0;
  { double r0 = (34.0*W5[0]); W29[0] = r0; }
  { double r0 = (29.0+W29[0]); W25[0] = r0; }
  { double r0 = (((casadi_int)W25[0]) >= 0 && ((casadi_int)W25[0]) < 8194 ? (x[3] + 17)[((casadi_int)W25[0])] : NAN); W29[0] = r0; }
  W25[0] = 29.0;
  W26[0] = 34.0;
  W16[0] = 1.0;
  { double r0 = (1.0+W5[0]); W16[0] = r0; }
  { double r0 = (34.0*W16[0]); W26[0] = r0; }
  { double r0 = (29.0+W26[0]); W25[0] = r0; }
  { double r0 = (((casadi_int)W25[0]) >= 0 && ((casadi_int)W25[0]) < 8194 ? (x[3] + 17)[((casadi_int)W25[0])] : NAN); W26[0] = r0; }
  { double r0 = (W26[0]-W29[0]); W26[0] = r0; }
  { double r0 = (W9[0]*W26[0]); tm_lane t0 = (W26[0])*D9[0]; W26[0] = r0; D26[0] = t0; }
  { double r0 = (W29[0]+W26[0]); tm_lane t0 = D26[0]; W29[0] = r0; D29[0] = t0; }
  W26[0] = 30.0;
  W25[0] = 34.0;
  { double r0 = (34.0*W5[0]); W25[0] = r0; }
  { double r0 = (30.0+W25[0]); W26[0] = r0; }
  { double r0 = (((casadi_int)W26[0]) >= 0 && ((casadi_int)W26[0]) < 8194 ? (x[3] + 17)[((casadi_int)W26[0])] : NAN); W25[0] = r0; }
  W26[0] = 30.0;
  W16[0] = 34.0;
  W33[0] = 1.0;
  { double r0 = (1.0+W5[0]); W33[0] = r0; }
  { double r0 = (34.0*W33[0]); W16[0] = r0; }
  { double r0 = (30.0+W16[0]); W26[0] = r0; }
  { double r0 = (((casadi_int)W26[0]) >= 0 && ((casadi_int)W26[0]) < 8194 ? (x[3] + 17)[((casadi_int)W26[0])] : NAN); W16[0] = r0; }
  { double r0 = (W16[0]-W25[0]); W16[0] = r0; }
  { double r0 = (W9[0]*W16[0]); tm_lane t0 = (W16[0])*D9[0]; W16[0] = r0; D16[0] = t0; }
  { double r0 = (W25[0]+W16[0]); tm_lane t0 = D16[0]; W25[0] = r0; D25[0] = t0; }
  W16[0] = 31.0;
  W26[0] = 34.0;
  { double r0 = (34.0*W5[0]); W26[0] = r0; }
  { double r0 = (31.0+W26[0]); W16[0] = r0; }
  { double r0 = (((casadi_int)W16[0]) >= 0 && ((casadi_int)W16[0]) < 8194 ? (x[3] + 17)[((casadi_int)W16[0])] : NAN); W26[0] = r0; }
  W16[0] = 31.0;
  W33[0] = 34.0;
  W15[0] = 1.0;
  { double r0 = (1.0+W5[0]); W15[0] = r0; }
  { double r0 = (34.0*W15[0]); W33[0] = r0; }
  { double r0 = (31.0+W33[0]); W16[0] = r0; }
  { double r0 = (((casadi_int)W16[0]) >= 0 && ((casadi_int)W16[0]) < 8194 ? (x[3] + 17)[((casadi_int)W16[0])] : NAN); W33[0] = r0; }
  { double r0 = (W33[0]-W26[0]); W33[0] = r0; }
  { double r0 = (W9[0]*W33[0]); tm_lane t0 = (W33[0])*D9[0]; W9[0] = r0; D9[0] = t0; }
  { double r0 = (W26[0]+W9[0]); tm_lane t0 = D9[0]; W26[0] = r0; D26[0] = t0; }
  W9[0] = 0.0;
  { const double* cx[] = {W30, W3, W44, W12, W43, W24, W27, W22, W28, W17, W29, W25, W26, W9, W32, W34}; const tm_lane* cdx[] = {0, D3, D44, D12, D43, D24, D27, D22, D28, D17, D29, D25, D26, 0, D32, D34}; double* cy[] = {W33, 0, W16, W15, 0, 0, 0}; tm_lane* cdy[] = {D33, 0, D16, D15, 0, 0, 0}; tm_dual5_wheel_rail_spatial_contact_outputs(cx, cdx, cy, cdy); }
  { double r0 = (0.5*W15[0]); tm_lane t0 = (0.5)*D15[0]; W4[0] = r0; D4[0] = t0; }
  { double r0 = (W0[0]+W4[0]); tm_lane t0 = D0[0] + D4[0]; W30[0] = r0; D30[0] = t0; }
  W3[0] = (-0.5);
  { double r0 = ((-0.5)*W37[0]); tm_lane t0 = ((-0.5))*D37[0]; W3[0] = r0; D3[0] = t0; }
  { double r0 = (W30[0]+W3[0]); tm_lane t0 = D30[0] + D3[0]; W30[0] = r0; D30[0] = t0; }
  W3[0] = (-0.5);
  { double r0 = ((-0.5)*W42[0]); tm_lane t0 = ((-0.5))*D42[0]; W3[0] = r0; D3[0] = t0; }
  { double r0 = (W30[0]+W3[0]); tm_lane t0 = D30[0] + D3[0]; W30[0] = r0; D30[0] = t0; }
  W3[0] = 1e-06;
  W44[0] = 0.5;
  { double r0 = (0.5*W37[0]); tm_lane t0 = (0.5)*D37[0]; W44[0] = r0; D44[0] = t0; }
  { double r0 = (1e-06+W44[0]); tm_lane t0 = D44[0]; W3[0] = r0; D3[0] = t0; }
  W37[0] = 0.5;
  { double r0 = (0.5*W42[0]); tm_lane t0 = (0.5)*D42[0]; W37[0] = r0; D37[0] = t0; }
  { double r0 = (W3[0]+W37[0]); tm_lane t0 = D3[0] + D37[0]; W3[0] = r0; D3[0] = t0; }
  { double r0 = (W3[0]+W0[0]); tm_lane t0 = D3[0] + D0[0]; W3[0] = r0; D3[0] = t0; }
  { double r0 = (W3[0]+W4[0]); tm_lane t0 = D3[0] + D4[0]; W3[0] = r0; D3[0] = t0; }
  { double r0 = (W30[0]/W3[0]); tm_lane t0 = (D30[0] - r0*D3[0])/W3[0]; W30[0] = r0; D30[0] = t0; }
  y[0][3] = W30[0];
  dy[0][3] = D30[0];
  y[0][4] = W35[0];
  dy[0][4] = D35[0];
  y[0][5] = W31[0];
  dy[0][5] = D31[0];
  y[0][6] = W38[0];
  dy[0][6] = D38[0];
  y[0][7] = W39[0];
  dy[0][7] = D39[0];
  y[0][8] = W40[0];
  dy[0][8] = D40[0];
  y[0][9] = W18[0];
  dy[0][9] = D18[0];
  y[0][10] = W11[0];
  dy[0][10] = D11[0];
  y[0][11] = W13[0];
  dy[0][11] = D13[0];
  { double r0 = (W49[0]+W15[0]); tm_lane t0 = D49[0] + D15[0]; W13[0] = r0; D13[0] = t0; }
  y[0][12] = W13[0];
  dy[0][12] = D13[0];
  { double r0 = (W48[0]+W16[0]); tm_lane t0 = D48[0] + D16[0]; W13[0] = r0; D13[0] = t0; }
  y[0][13] = W13[0];
  dy[0][13] = D13[0];
  W11[0] = 1e-06;
  { double r0 = (1e-06+W49[0]); tm_lane t0 = D49[0]; W11[0] = r0; D11[0] = t0; }
  { double r0 = (W11[0]+W15[0]); tm_lane t0 = D11[0] + D15[0]; W11[0] = r0; D11[0] = t0; }
  { double r0 = (W13[0]/W11[0]); tm_lane t0 = (D13[0] - r0*D11[0])/W11[0]; W13[0] = r0; D13[0] = t0; }
  y[0][14] = W13[0];
  dy[0][14] = D13[0];
  { double r0 = (W44[0]+W37[0]); tm_lane t0 = D44[0] + D37[0]; W44[0] = r0; D44[0] = t0; }
  W37[0] = (-0.5);
  { double r0 = ((-0.5)*W49[0]); tm_lane t0 = ((-0.5))*D49[0]; W37[0] = r0; D37[0] = t0; }
  { double r0 = (W44[0]+W37[0]); tm_lane t0 = D44[0] + D37[0]; W44[0] = r0; D44[0] = t0; }
  W37[0] = (-0.5);
  { double r0 = ((-0.5)*W15[0]); tm_lane t0 = ((-0.5))*D15[0]; W37[0] = r0; D37[0] = t0; }
  { double r0 = (W44[0]+W37[0]); tm_lane t0 = D44[0] + D37[0]; W44[0] = r0; D44[0] = t0; }
  { double r0 = (W44[0]/W3[0]); tm_lane t0 = (D44[0] - r0*D3[0])/W3[0]; W44[0] = r0; D44[0] = t0; }
  y[0][15] = W44[0];
  dy[0][15] = D44[0];
  y[0][16] = W46[0];
  dy[0][16] = D46[0];
  y[0][17] = W33[0];
  dy[0][17] = D33[0];
  y[0][18] = W50[0];
  dy[0][18] = D50[0];
  y[0][19] = W51[0];
  dy[0][19] = D51[0];
  y[0][20] = W52[0];
  dy[0][20] = D52[0];
  y[0][21] = W19[0];
  dy[0][21] = D19[0];
  y[0][22] = W14[0];
  dy[0][22] = D14[0];
  y[0][23] = W23[0];
  dy[0][23] = D23[0];
  { double r0 = (W36[0]+W41[0]); tm_lane t0 = D36[0] + D41[0]; W36[0] = r0; D36[0] = t0; }
  { double r0 = (W36[0]+W48[0]); tm_lane t0 = D36[0] + D48[0]; W36[0] = r0; D36[0] = t0; }
  { double r0 = (W36[0]+W16[0]); tm_lane t0 = D36[0] + D16[0]; W36[0] = r0; D36[0] = t0; }
  y[0][24] = W36[0];
  dy[0][24] = D36[0];
  y[0][25] = W8[0];
  dy[0][25] = D8[0];
}

/* the tangent Zhai loop: S samples of `decimation` dual steps each (symbolic/codegen/tangent_linear.py) */
static int tm_tangent_chunk(const casadi_real** arg, casadi_real** res, int decimation) {
  enum { N = 5, NC = 16, NB = 17, NY = 26, M = 4, S = 50 };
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
      tm_dual4_outputs(x, dx, y, dy);
    }
    if (res[2]) {
      double* row = res[2] + (casadi_int)s * 37;
      row[0] = t;
      for (i = 0; i < 2 * N; ++i) row[1 + i] = c[i];
      for (i = 0; i < NY; ++i) row[1 + 2 * N + i] = y_row[i];
    }
    if (res[3]) for (j = 0; j < M; ++j) {
      double* col = res[3] + ((casadi_int)s * M + j) * 36;
      for (i = 0; i < 2 * N; ++i) col[i] = T[i][j];
      for (i = 0; i < NY; ++i) col[2 * N + i] = dy_row[i][j];
    }
  }
  if (res[0]) for (i = 0; i < NC; ++i) res[0][i] = c[i];
  if (res[1]) for (i = 0; i < 3 * N; ++i) for (j = 0; j < M; ++j) res[1][i + 3 * N * j] = T[i][j];
  return 0;
}
static const casadi_int tm_chunk_sp0[] = {16, 1, 1};
static const casadi_int tm_chunk_sp1[] = {15, 4, 1};
static const casadi_int tm_chunk_sp2[] = {1, 1, 1};
static const casadi_int tm_chunk_sp3[] = {8212, 1, 1};
static const casadi_int tm_chunk_sp4[] = {17, 4, 1};
static const casadi_int tm_chunk_sp5[] = {16, 1, 1};
static const casadi_int tm_chunk_sp6[] = {15, 4, 1};
static const casadi_int tm_chunk_sp7[] = {37, 50, 1};
static const casadi_int tm_chunk_sp8[] = {36, 200, 1};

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
  tm_lane s0[5];
  for (i = 0; i < 5; ++i) for (j = 0; j < 4; ++j) s0[i][j] = arg[4] ? arg[4][i + 5 * j] : 0.;
  tm_lane s1[5];
  for (i = 0; i < 5; ++i) for (j = 0; j < 4; ++j) s1[i][j] = arg[5] ? arg[5][i + 5 * j] : 0.;
  tm_lane s3[17];
  for (i = 0; i < 17; ++i) for (j = 0; j < 4; ++j) s3[i][j] = arg[6] ? arg[6][i + 17 * j] : 0.;
  double v0[5];
  tm_lane t0[5];
  { const double* x[] = {arg[0] ? arg[0] : tm_zeros, arg[1] ? arg[1] : tm_zeros, arg[2] ? arg[2] : tm_zeros, arg[3] ? arg[3] : tm_zeros}; const tm_lane* dx[] = {s0, s1, 0, s3}; double* y[] = {v0}; tm_lane* dy[] = {t0}; tm_dual0_acceleration(x, dx, y, dy); }
  if (res[0]) for (i = 0; i < 5; ++i) res[0][i] = v0[i];
  if (res[1]) for (i = 0; i < 5; ++i) for (j = 0; j < 4; ++j) res[1][i + 5 * j] = t0[i][j];
  return 0;
}
static const casadi_int tm_acceleration_tangent_sp0[] = {5, 1, 1};
static const casadi_int tm_acceleration_tangent_sp1[] = {5, 1, 1};
static const casadi_int tm_acceleration_tangent_sp2[] = {1, 1, 1};
static const casadi_int tm_acceleration_tangent_sp3[] = {8212, 1, 1};
static const casadi_int tm_acceleration_tangent_sp4[] = {5, 4, 1};
static const casadi_int tm_acceleration_tangent_sp5[] = {5, 4, 1};
static const casadi_int tm_acceleration_tangent_sp6[] = {17, 4, 1};
static const casadi_int tm_acceleration_tangent_sp7[] = {5, 1, 1};
static const casadi_int tm_acceleration_tangent_sp8[] = {5, 4, 1};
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
  tm_lane s0[5];
  for (i = 0; i < 5; ++i) for (j = 0; j < 4; ++j) s0[i][j] = arg[4] ? arg[4][i + 5 * j] : 0.;
  tm_lane s1[5];
  for (i = 0; i < 5; ++i) for (j = 0; j < 4; ++j) s1[i][j] = arg[5] ? arg[5][i + 5 * j] : 0.;
  tm_lane s3[17];
  for (i = 0; i < 17; ++i) for (j = 0; j < 4; ++j) s3[i][j] = arg[6] ? arg[6][i + 17 * j] : 0.;
  double v0[26];
  tm_lane t0[26];
  { const double* x[] = {arg[0] ? arg[0] : tm_zeros, arg[1] ? arg[1] : tm_zeros, arg[2] ? arg[2] : tm_zeros, arg[3] ? arg[3] : tm_zeros}; const tm_lane* dx[] = {s0, s1, 0, s3}; double* y[] = {v0}; tm_lane* dy[] = {t0}; tm_dual4_outputs(x, dx, y, dy); }
  if (res[0]) for (i = 0; i < 26; ++i) res[0][i] = v0[i];
  if (res[1]) for (i = 0; i < 26; ++i) for (j = 0; j < 4; ++j) res[1][i + 26 * j] = t0[i][j];
  return 0;
}
static const casadi_int tm_outputs_tangent_sp0[] = {5, 1, 1};
static const casadi_int tm_outputs_tangent_sp1[] = {5, 1, 1};
static const casadi_int tm_outputs_tangent_sp2[] = {1, 1, 1};
static const casadi_int tm_outputs_tangent_sp3[] = {8212, 1, 1};
static const casadi_int tm_outputs_tangent_sp4[] = {5, 4, 1};
static const casadi_int tm_outputs_tangent_sp5[] = {5, 4, 1};
static const casadi_int tm_outputs_tangent_sp6[] = {17, 4, 1};
static const casadi_int tm_outputs_tangent_sp7[] = {26, 1, 1};
static const casadi_int tm_outputs_tangent_sp8[] = {26, 4, 1};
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
  tm_lane s0[15];
  for (i = 0; i < 15; ++i) for (j = 0; j < 4; ++j) s0[i][j] = arg[1] ? arg[1][i + 15 * j] : 0.;
  tm_lane s2[17];
  for (i = 0; i < 17; ++i) for (j = 0; j < 4; ++j) s2[i][j] = arg[4] ? arg[4][i + 17 * j] : 0.;
  double v0[16];
  tm_lane t0[15];
  { const double* x[] = {arg[0] ? arg[0] : tm_zeros, arg[2] ? arg[2] : tm_zeros, arg[3] ? arg[3] : tm_zeros}; const tm_lane* dx[] = {s0, 0, s2}; double* y[] = {v0}; tm_lane* dy[] = {t0}; tm_dual0_step_zhai(x, dx, y, dy); }
  if (res[0]) for (i = 0; i < 16; ++i) res[0][i] = v0[i];
  if (res[1]) for (i = 0; i < 15; ++i) for (j = 0; j < 4; ++j) res[1][i + 15 * j] = t0[i][j];
  return 0;
}
static const casadi_int tm_tangent_step_zhai_sp0[] = {16, 1, 1};
static const casadi_int tm_tangent_step_zhai_sp1[] = {15, 4, 1};
static const casadi_int tm_tangent_step_zhai_sp2[] = {1, 1, 1};
static const casadi_int tm_tangent_step_zhai_sp3[] = {8212, 1, 1};
static const casadi_int tm_tangent_step_zhai_sp4[] = {17, 4, 1};
static const casadi_int tm_tangent_step_zhai_sp5[] = {16, 1, 1};
static const casadi_int tm_tangent_step_zhai_sp6[] = {15, 4, 1};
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
