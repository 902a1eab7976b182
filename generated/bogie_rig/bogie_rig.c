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
 *   lateral_bump_stop(travel[1, 1], lateral_bump_stop_clearance[1, 1], lateral_bump_stop_stiffness[1, 1]) -> (force_x[1, 1], force_y[1, 1], force_z[1, 1], potential_energy[1, 1])
 *   wheel_rail_spatial_contact(side_sign[1, 1], vertical_interference[1, 1], contact_angle[1, 1], hertz_constant[1, 1], slip_velocity_x[1, 1], slip_velocity_y[1, 1], slip_velocity_z[1, 1], yaw_rate[1, 1], spin_rate[1, 1], running_speed[1, 1], longitudinal_creep_factor[1, 1], lateral_creep_factor[1, 1], spin_creep_factor[1, 1], track_roll[1, 1], wheel_rail_friction_coefficient[1, 1], creep_reduction_factor[1, 1]) -> (normal_force[1, 1], force_x[1, 1], force_y[1, 1], force_z[1, 1], creepage_longitudinal[1, 1], creepage_lateral[1, 1], creepage_spin[1, 1], creep_force_longitudinal[1, 1], creep_force_lateral[1, 1], compression[1, 1], potential_energy[1, 1])
 *   acceleration(q[18, 1], q_dot[18, 1], time[1, 1], parameters[8231, 1]) -> (q_ddot[18, 1])
 *   outputs(q[18, 1], q_dot[18, 1], time[1, 1], parameters[8231, 1]) -> (y[52, 1])
 *   step_zhai(carry[55, 1], dt[1, 1], parameters[8231, 1]) -> (carry_next[55, 1])
 *   sample_zhai(carry[55, 1], dt[1, 1], parameters[8231, 1]) -> (carry_next[55, 1], row[89, 1])
 *   step_rk4(carry[55, 1], dt[1, 1], parameters[8231, 1]) -> (carry_next[55, 1])
 *   sample_rk4(carry[55, 1], dt[1, 1], parameters[8231, 1]) -> (carry_next[55, 1], row[89, 1])
 *   chunk_zhai_1(carry[55, 1], dt[1, 1], parameters[8231, 1]) -> (carry_end[55, 1], samples[89, 50])
 *   chunk_rk4_1(carry[55, 1], dt[1, 1], parameters[8231, 1]) -> (carry_end[55, 1], samples[89, 50])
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
  #define CASADI_PREFIX(ID) bogie_rig_ ## ID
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
#define casadi_f121 CASADI_PREFIX(f121)
#define casadi_f122 CASADI_PREFIX(f122)
#define casadi_f123 CASADI_PREFIX(f123)
#define casadi_f124 CASADI_PREFIX(f124)
#define casadi_f125 CASADI_PREFIX(f125)
#define casadi_f126 CASADI_PREFIX(f126)
#define casadi_f127 CASADI_PREFIX(f127)
#define casadi_f128 CASADI_PREFIX(f128)
#define casadi_f129 CASADI_PREFIX(f129)
#define casadi_f13 CASADI_PREFIX(f13)
#define casadi_f130 CASADI_PREFIX(f130)
#define casadi_f131 CASADI_PREFIX(f131)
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
#define casadi_fmax CASADI_PREFIX(fmax)
#define casadi_fmin CASADI_PREFIX(fmin)
#define casadi_s0 CASADI_PREFIX(s0)
#define casadi_s1 CASADI_PREFIX(s1)
#define casadi_s2 CASADI_PREFIX(s2)
#define casadi_s3 CASADI_PREFIX(s3)
#define casadi_s4 CASADI_PREFIX(s4)
#define casadi_s5 CASADI_PREFIX(s5)
#define casadi_s6 CASADI_PREFIX(s6)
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

casadi_real casadi_fmin(casadi_real x, casadi_real y) {
/* Pre-c99 compatibility */
#if __STDC_VERSION__ < 199901L
  return x<y ? x : y;
#else
  return fmin(x, y);
#endif
}

#ifndef casadi_nan
  #define casadi_nan NAN
#endif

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
CASADI_SYMBOL_EXPORT void bogie_rig_casadi_version(int* major, int* minor, int* patch) {
  *major = 3;
  *minor = 8;
  *patch = 2;
}
CASADI_SYMBOL_EXPORT int bogie_rig_casadi_int_size(void) { return (int) sizeof(casadi_int); }
CASADI_SYMBOL_EXPORT int bogie_rig_casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {1, 1, 1};
static const casadi_int casadi_s1[3] = {18, 1, 1};
static const casadi_int casadi_s2[3] = {8231, 1, 1};
static const casadi_int casadi_s3[3] = {52, 1, 1};
static const casadi_int casadi_s4[3] = {55, 1, 1};
static const casadi_int casadi_s5[3] = {89, 1, 1};
static const casadi_int casadi_s6[3] = {89, 50, 1};

static const casadi_real casadi_zeros[8231] = 
  {0.};

/* lateral_bump_stop:(travel,lateral_bump_stop_clearance,lateral_bump_stop_stiffness)->(force_x,force_y,force_z,potential_energy) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a0, a1, a2, a3, a4;
  a0=0.;
  if (res[0]!=0) res[0][0]=a0;
  a1=arg[2]? arg[2][0] : 0;
  a2=arg[0]? arg[0][0] : 0;
  a3=arg[1]? arg[1][0] : 0;
  a4=(a2-a3);
  a4=casadi_fmax(a0,a4);
  a3=(a3+a2);
  a3=(-a3);
  a3=casadi_fmax(a0,a3);
  a2=(a4-a3);
  a2=(a1*a2);
  a2=(-a2);
  if (res[1]!=0) res[1][0]=a2;
  if (res[2]!=0) res[2][0]=a0;
  a0=5.0000000000000000e-01;
  a0=(a0*a1);
  a4=casadi_sq(a4);
  a3=casadi_sq(a3);
  a4=(a4+a3);
  a0=(a0*a4);
  if (res[3]!=0) res[3][0]=a0;
  return 0;
}

CASADI_SYMBOL_EXPORT int lateral_bump_stop(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f0(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int lateral_bump_stop_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void lateral_bump_stop_release(int mem) {
}

CASADI_SYMBOL_EXPORT void lateral_bump_stop_incref(void) {
}

CASADI_SYMBOL_EXPORT void lateral_bump_stop_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int lateral_bump_stop_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int lateral_bump_stop_n_out(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_real lateral_bump_stop_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* lateral_bump_stop_name_in(casadi_int i) {
  switch (i) {
    case 0: return "travel";
    case 1: return "lateral_bump_stop_clearance";
    case 2: return "lateral_bump_stop_stiffness";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* lateral_bump_stop_name_out(casadi_int i) {
  switch (i) {
    case 0: return "force_x";
    case 1: return "force_y";
    case 2: return "force_z";
    case 3: return "potential_energy";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* lateral_bump_stop_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    case 2: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* lateral_bump_stop_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    case 2: return casadi_s0;
    case 3: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int lateral_bump_stop_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 4;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int lateral_bump_stop_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 4*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* wheel_rail_spatial_contact:(side_sign,vertical_interference,contact_angle,hertz_constant,slip_velocity_x,slip_velocity_y,slip_velocity_z,yaw_rate,spin_rate,running_speed,longitudinal_creep_factor,lateral_creep_factor,spin_creep_factor,track_roll,wheel_rail_friction_coefficient,creep_reduction_factor)->(normal_force,force_x,force_y,force_z,creepage_longitudinal,creepage_lateral,creepage_spin,creep_force_longitudinal,creep_force_lateral,compression,potential_energy) */
static int casadi_f1(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22;
  a00=arg[3]? arg[3][0] : 0;
  a01=(1./a00);
  a02=1.5000000000000000e+00;
  a01=pow(a01,a02);
  a03=0.;
  a04=arg[1]? arg[1][0] : 0;
  a05=arg[2]? arg[2][0] : 0;
  a06=cos(a05);
  a04=(a04*a06);
  a03=casadi_fmax(a03,a04);
  a02=pow(a03,a02);
  a07=(a01*a02);
  if (res[0]!=0) res[0][0]=a07;
  a08=arg[15]? arg[15][0] : 0;
  a09=arg[10]? arg[10][0] : 0;
  a10=(a08*a09);
  a11=arg[4]? arg[4][0] : 0;
  a10=(a10*a11);
  a10=(a10*a03);
  a12=9.9999999999999995e-07;
  a13=casadi_sq(a08);
  a14=arg[11]? arg[11][0] : 0;
  a15=arg[5]? arg[5][0] : 0;
  a15=(a15*a06);
  a16=arg[0]? arg[0][0] : 0;
  a17=arg[6]? arg[6][0] : 0;
  a17=(a16*a17);
  a05=sin(a05);
  a17=(a17*a05);
  a15=(a15+a17);
  a14=(a14*a15);
  a14=(a14*a03);
  a17=arg[9]? arg[9][0] : 0;
  a18=(a00*a17);
  a14=(a14/a18);
  a19=arg[12]? arg[12][0] : 0;
  a19=(a19*a01);
  a19=(a19*a02);
  a20=arg[7]? arg[7][0] : 0;
  a20=(a20*a06);
  a21=arg[8]? arg[8][0] : 0;
  a21=(a16*a21);
  a21=(a21*a05);
  a20=(a20-a21);
  a19=(a19*a20);
  a19=(a19/a17);
  a14=(a14+a19);
  a19=casadi_sq(a14);
  a19=(a13*a19);
  a19=(a12+a19);
  a09=casadi_sq(a09);
  a13=(a13*a09);
  a09=casadi_sq(a11);
  a13=(a13*a09);
  a09=casadi_sq(a03);
  a13=(a13*a09);
  a09=casadi_sq(a00);
  a21=casadi_sq(a17);
  a09=(a09*a21);
  a13=(a13/a09);
  a19=(a19+a13);
  a13=sqrt(a19);
  a09=arg[14]? arg[14][0] : 0;
  a09=(a09*a01);
  a09=(a09*a02);
  a12=(a12+a09);
  a09=(a13/a12);
  a21=3.;
  a09=(a09<a21);
  a21=1.;
  a22=-3.3333333333333331e-01;
  a22=(a22*a13);
  a22=(a22/a12);
  a21=(a21+a22);
  a22=3.7037037037037035e-02;
  a22=(a22*a19);
  a19=casadi_sq(a12);
  a22=(a22/a19);
  a21=(a21+a22);
  a21=(a09?a21:0);
  a09=(!a09);
  a12=(a12/a13);
  a09=(a09?a12:0);
  a21=(a21+a09);
  a10=(a10*a21);
  a10=(a10/a18);
  a10=(-a10);
  if (res[1]!=0) res[1][0]=a10;
  a18=arg[13]? arg[13][0] : 0;
  a07=(a07*a06);
  a09=(a08*a16);
  a09=(a09*a14);
  a09=(a09*a21);
  a09=(a09*a05);
  a12=(a07-a09);
  a12=(a18*a12);
  a08=(a08*a14);
  a08=(a08*a21);
  a06=(a08*a06);
  a12=(a12+a06);
  a16=(a16*a01);
  a16=(a16*a02);
  a16=(a16*a05);
  a12=(a12+a16);
  a12=(-a12);
  if (res[2]!=0) res[2][0]=a12;
  a06=(a06+a16);
  a18=(a18*a06);
  a07=(a07-a18);
  a07=(a07-a09);
  if (res[3]!=0) res[3][0]=a07;
  a11=(a11/a17);
  if (res[4]!=0) res[4][0]=a11;
  a15=(a15/a17);
  if (res[5]!=0) res[5][0]=a15;
  a20=(a20/a17);
  if (res[6]!=0) res[6][0]=a20;
  if (res[7]!=0) res[7][0]=a10;
  a08=(-a08);
  if (res[8]!=0) res[8][0]=a08;
  if (res[9]!=0) res[9][0]=a04;
  a04=4.0000000000000002e-01;
  a08=-1.5000000000000000e+00;
  a00=pow(a00,a08);
  a04=(a04*a00);
  a00=2.5000000000000000e+00;
  a03=pow(a03,a00);
  a04=(a04*a03);
  if (res[10]!=0) res[10][0]=a04;
  return 0;
}

CASADI_SYMBOL_EXPORT int wheel_rail_spatial_contact(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f1(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int wheel_rail_spatial_contact_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void wheel_rail_spatial_contact_release(int mem) {
}

CASADI_SYMBOL_EXPORT void wheel_rail_spatial_contact_incref(void) {
}

CASADI_SYMBOL_EXPORT void wheel_rail_spatial_contact_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int wheel_rail_spatial_contact_n_in(void) { return 16;}

CASADI_SYMBOL_EXPORT casadi_int wheel_rail_spatial_contact_n_out(void) { return 11;}

CASADI_SYMBOL_EXPORT casadi_real wheel_rail_spatial_contact_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* wheel_rail_spatial_contact_name_in(casadi_int i) {
  switch (i) {
    case 0: return "side_sign";
    case 1: return "vertical_interference";
    case 2: return "contact_angle";
    case 3: return "hertz_constant";
    case 4: return "slip_velocity_x";
    case 5: return "slip_velocity_y";
    case 6: return "slip_velocity_z";
    case 7: return "yaw_rate";
    case 8: return "spin_rate";
    case 9: return "running_speed";
    case 10: return "longitudinal_creep_factor";
    case 11: return "lateral_creep_factor";
    case 12: return "spin_creep_factor";
    case 13: return "track_roll";
    case 14: return "wheel_rail_friction_coefficient";
    case 15: return "creep_reduction_factor";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* wheel_rail_spatial_contact_name_out(casadi_int i) {
  switch (i) {
    case 0: return "normal_force";
    case 1: return "force_x";
    case 2: return "force_y";
    case 3: return "force_z";
    case 4: return "creepage_longitudinal";
    case 5: return "creepage_lateral";
    case 6: return "creepage_spin";
    case 7: return "creep_force_longitudinal";
    case 8: return "creep_force_lateral";
    case 9: return "compression";
    case 10: return "potential_energy";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* wheel_rail_spatial_contact_sparsity_in(casadi_int i) {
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
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* wheel_rail_spatial_contact_sparsity_out(casadi_int i) {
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

CASADI_SYMBOL_EXPORT int wheel_rail_spatial_contact_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 16;
  if (sz_res) *sz_res = 11;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int wheel_rail_spatial_contact_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 16*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 11*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* lateral_bump_stop_motion:(travel,lateral_bump_stop_clearance,lateral_bump_stop_stiffness)->(force_x,force_y,force_z) */
static int casadi_f3(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a0, a1, a2, a3, a4;
  a0=0.;
  if (res[0]!=0) res[0][0]=a0;
  a1=arg[2]? arg[2][0] : 0;
  a2=arg[0]? arg[0][0] : 0;
  a3=arg[1]? arg[1][0] : 0;
  a4=(a2-a3);
  a4=casadi_fmax(a0,a4);
  a3=(a3+a2);
  a3=(-a3);
  a3=casadi_fmax(a0,a3);
  a4=(a4-a3);
  a1=(a1*a4);
  a1=(-a1);
  if (res[1]!=0) res[1][0]=a1;
  if (res[2]!=0) res[2][0]=a0;
  return 0;
}

/* wheel_rail_spatial_contact_motion:(side_sign,vertical_interference,contact_angle,hertz_constant,slip_velocity_x,slip_velocity_y,slip_velocity_z,yaw_rate,spin_rate,running_speed,longitudinal_creep_factor,lateral_creep_factor,spin_creep_factor,track_roll,wheel_rail_friction_coefficient,creep_reduction_factor)->(force_x,force_y,force_z) */
static int casadi_f4(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18;
  a00=arg[15]? arg[15][0] : 0;
  a01=arg[10]? arg[10][0] : 0;
  a02=(a00*a01);
  a03=arg[4]? arg[4][0] : 0;
  a02=(a02*a03);
  a04=0.;
  a05=arg[1]? arg[1][0] : 0;
  a06=arg[2]? arg[2][0] : 0;
  a07=cos(a06);
  a05=(a05*a07);
  a04=casadi_fmax(a04,a05);
  a02=(a02*a04);
  a05=9.9999999999999995e-07;
  a08=casadi_sq(a00);
  a09=arg[11]? arg[11][0] : 0;
  a10=arg[5]? arg[5][0] : 0;
  a10=(a10*a07);
  a11=arg[0]? arg[0][0] : 0;
  a12=arg[6]? arg[6][0] : 0;
  a12=(a11*a12);
  a06=sin(a06);
  a12=(a12*a06);
  a10=(a10+a12);
  a09=(a09*a10);
  a09=(a09*a04);
  a10=arg[3]? arg[3][0] : 0;
  a12=arg[9]? arg[9][0] : 0;
  a13=(a10*a12);
  a09=(a09/a13);
  a14=arg[12]? arg[12][0] : 0;
  a15=(1./a10);
  a16=1.5000000000000000e+00;
  a15=pow(a15,a16);
  a14=(a14*a15);
  a16=pow(a04,a16);
  a14=(a14*a16);
  a17=arg[7]? arg[7][0] : 0;
  a17=(a17*a07);
  a18=arg[8]? arg[8][0] : 0;
  a18=(a11*a18);
  a18=(a18*a06);
  a17=(a17-a18);
  a14=(a14*a17);
  a14=(a14/a12);
  a09=(a09+a14);
  a14=casadi_sq(a09);
  a14=(a08*a14);
  a14=(a05+a14);
  a01=casadi_sq(a01);
  a08=(a08*a01);
  a03=casadi_sq(a03);
  a08=(a08*a03);
  a04=casadi_sq(a04);
  a08=(a08*a04);
  a10=casadi_sq(a10);
  a12=casadi_sq(a12);
  a10=(a10*a12);
  a08=(a08/a10);
  a14=(a14+a08);
  a08=sqrt(a14);
  a10=arg[14]? arg[14][0] : 0;
  a10=(a10*a15);
  a10=(a10*a16);
  a05=(a05+a10);
  a10=(a08/a05);
  a12=3.;
  a10=(a10<a12);
  a12=1.;
  a04=-3.3333333333333331e-01;
  a04=(a04*a08);
  a04=(a04/a05);
  a12=(a12+a04);
  a04=3.7037037037037035e-02;
  a04=(a04*a14);
  a14=casadi_sq(a05);
  a04=(a04/a14);
  a12=(a12+a04);
  a12=(a10?a12:0);
  a10=(!a10);
  a05=(a05/a08);
  a10=(a10?a05:0);
  a12=(a12+a10);
  a02=(a02*a12);
  a02=(a02/a13);
  a02=(-a02);
  if (res[0]!=0) res[0][0]=a02;
  a02=arg[13]? arg[13][0] : 0;
  a13=(a15*a16);
  a13=(a13*a07);
  a10=(a00*a11);
  a10=(a10*a09);
  a10=(a10*a12);
  a10=(a10*a06);
  a05=(a13-a10);
  a05=(a02*a05);
  a00=(a00*a09);
  a00=(a00*a12);
  a00=(a00*a07);
  a05=(a05+a00);
  a11=(a11*a15);
  a11=(a11*a16);
  a11=(a11*a06);
  a05=(a05+a11);
  a05=(-a05);
  if (res[1]!=0) res[1][0]=a05;
  a00=(a00+a11);
  a02=(a02*a00);
  a13=(a13-a02);
  a13=(a13-a10);
  if (res[2]!=0) res[2][0]=a13;
  return 0;
}

/* linear_element_forces:(q[18],q_dot[18],coefficients[22])->(generalized_forces[18]) */
static int casadi_f5(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39;
  a00=arg[2]? arg[2][8] : 0;
  a01=arg[0]? arg[0][0] : 0;
  a02=arg[0]? arg[0][6] : 0;
  a02=(a01-a02);
  a03=arg[2]? arg[2][5] : 0;
  a04=arg[0]? arg[0][4] : 0;
  a05=(a03*a04);
  a06=arg[2]? arg[2][0] : 0;
  a07=arg[0]? arg[0][5] : 0;
  a08=(a06*a07);
  a09=(a05+a08);
  a10=arg[0]? arg[0][11] : 0;
  a10=(a06*a10);
  a11=(a09-a10);
  a11=(a02-a11);
  a11=(a00*a11);
  a12=arg[2]? arg[2][9] : 0;
  a13=arg[1]? arg[1][0] : 0;
  a14=arg[1]? arg[1][6] : 0;
  a14=(a13-a14);
  a15=arg[1]? arg[1][4] : 0;
  a16=(a03*a15);
  a17=arg[1]? arg[1][5] : 0;
  a18=(a06*a17);
  a19=(a16+a18);
  a20=arg[1]? arg[1][11] : 0;
  a20=(a06*a20);
  a21=(a19-a20);
  a21=(a14-a21);
  a21=(a12*a21);
  a11=(a11+a21);
  a05=(a05-a08);
  a10=(a05+a10);
  a02=(a02-a10);
  a02=(a00*a02);
  a16=(a16-a18);
  a20=(a16+a20);
  a14=(a14-a20);
  a14=(a12*a14);
  a02=(a02+a14);
  a14=(a11+a02);
  a20=arg[0]? arg[0][12] : 0;
  a20=(a01-a20);
  a18=arg[0]? arg[0][17] : 0;
  a18=(a06*a18);
  a09=(a09-a18);
  a09=(a20-a09);
  a09=(a00*a09);
  a10=arg[1]? arg[1][12] : 0;
  a10=(a13-a10);
  a08=arg[1]? arg[1][17] : 0;
  a08=(a06*a08);
  a19=(a19-a08);
  a19=(a10-a19);
  a19=(a12*a19);
  a09=(a09+a19);
  a19=(a14+a09);
  a05=(a05+a18);
  a20=(a20-a05);
  a00=(a00*a20);
  a16=(a16+a08);
  a10=(a10-a16);
  a12=(a12*a10);
  a00=(a00+a12);
  a19=(a19+a00);
  a12=arg[2]? arg[2][15] : 0;
  a10=arg[2]? arg[2][14] : 0;
  a16=(a10*a04);
  a08=arg[2]? arg[2][10] : 0;
  a20=(a08*a07);
  a05=(a16+a20);
  a05=(a01-a05);
  a05=(a12*a05);
  a19=(a19+a05);
  a18=arg[2]? arg[2][17] : 0;
  a21=(a10*a15);
  a22=arg[2]? arg[2][16] : 0;
  a23=(a22*a17);
  a24=(a21+a23);
  a24=(a13-a24);
  a24=(a18*a24);
  a19=(a19+a24);
  a16=(a16-a20);
  a16=(a01-a16);
  a16=(a12*a16);
  a19=(a19+a16);
  a21=(a21-a23);
  a21=(a13-a21);
  a18=(a18*a21);
  a19=(a19+a18);
  a21=arg[2]? arg[2][20] : 0;
  a23=arg[2]? arg[2][19] : 0;
  a20=(a23*a04);
  a01=(a01-a20);
  a21=(a21*a01);
  a01=arg[2]? arg[2][21] : 0;
  a20=(a23*a15);
  a13=(a13-a20);
  a01=(a01*a13);
  a21=(a21+a01);
  a19=(a19+a21);
  a19=(-a19);
  if (res[0]!=0) res[0][0]=a19;
  a19=arg[2]? arg[2][6] : 0;
  a01=arg[0]? arg[0][1] : 0;
  a13=arg[0]? arg[0][7] : 0;
  a13=(a01-a13);
  a20=arg[0]? arg[0][3] : 0;
  a25=(a03*a20);
  a26=arg[2]? arg[2][1] : 0;
  a07=(a26*a07);
  a27=(a25+a07);
  a13=(a13+a27);
  a13=(a19*a13);
  a27=arg[2]? arg[2][7] : 0;
  a28=arg[1]? arg[1][1] : 0;
  a29=arg[1]? arg[1][7] : 0;
  a29=(a28-a29);
  a30=arg[1]? arg[1][3] : 0;
  a31=(a03*a30);
  a17=(a26*a17);
  a32=(a31+a17);
  a29=(a29+a32);
  a29=(a27*a29);
  a13=(a13+a29);
  a29=(2.*a13);
  a32=arg[0]? arg[0][13] : 0;
  a32=(a01-a32);
  a25=(a25-a07);
  a32=(a32+a25);
  a19=(a19*a32);
  a32=arg[1]? arg[1][13] : 0;
  a32=(a28-a32);
  a31=(a31-a17);
  a32=(a32+a31);
  a27=(a27*a32);
  a19=(a19+a27);
  a27=(a29+a19);
  a27=(a27+a19);
  a32=(a10*a20);
  a01=(a01+a32);
  a12=(a12*a01);
  a27=(a27+a12);
  a27=(a27+a12);
  a01=arg[2]? arg[2][18] : 0;
  a32=(a10*a30);
  a28=(a28+a32);
  a01=(a01*a28);
  a27=(a27+a01);
  a27=(-a27);
  if (res[0]!=0) res[0][1]=a27;
  a27=arg[2]? arg[2][2] : 0;
  a28=arg[0]? arg[0][2] : 0;
  a32=arg[0]? arg[0][8] : 0;
  a32=(a28-a32);
  a31=(a06*a20);
  a04=(a26*a04);
  a17=(a31-a04);
  a25=arg[0]? arg[0][9] : 0;
  a25=(a06*a25);
  a07=(a17-a25);
  a07=(a32+a07);
  a07=(a27*a07);
  a33=arg[2]? arg[2][3] : 0;
  a34=arg[1]? arg[1][2] : 0;
  a35=arg[1]? arg[1][8] : 0;
  a35=(a34-a35);
  a36=(a06*a30);
  a15=(a26*a15);
  a37=(a36-a15);
  a38=arg[1]? arg[1][9] : 0;
  a38=(a06*a38);
  a39=(a37-a38);
  a39=(a35+a39);
  a39=(a33*a39);
  a07=(a07+a39);
  a39=arg[2]? arg[2][4] : 0;
  a07=(a07-a39);
  a31=(a31+a04);
  a25=(a31-a25);
  a32=(a32-a25);
  a32=(a27*a32);
  a36=(a36+a15);
  a38=(a36-a38);
  a35=(a35-a38);
  a35=(a33*a35);
  a32=(a32+a35);
  a32=(a32-a39);
  a35=(a07+a32);
  a38=arg[0]? arg[0][14] : 0;
  a38=(a28-a38);
  a15=arg[0]? arg[0][15] : 0;
  a15=(a06*a15);
  a31=(a31-a15);
  a31=(a38+a31);
  a31=(a27*a31);
  a25=arg[1]? arg[1][14] : 0;
  a25=(a34-a25);
  a04=arg[1]? arg[1][15] : 0;
  a04=(a06*a04);
  a36=(a36-a04);
  a36=(a25+a36);
  a36=(a33*a36);
  a31=(a31+a36);
  a31=(a31-a39);
  a36=(a35+a31);
  a17=(a17-a15);
  a38=(a38-a17);
  a27=(a27*a38);
  a37=(a37-a04);
  a25=(a25-a37);
  a33=(a33*a25);
  a27=(a27+a33);
  a27=(a27-a39);
  a36=(a36+a27);
  a39=arg[2]? arg[2][11] : 0;
  a20=(a08*a20);
  a33=(a28+a20);
  a33=(a39*a33);
  a25=arg[2]? arg[2][12] : 0;
  a30=(a08*a30);
  a37=(a34+a30);
  a37=(a25*a37);
  a33=(a33+a37);
  a37=arg[2]? arg[2][13] : 0;
  a33=(a33+a37);
  a36=(a36+a33);
  a28=(a28-a20);
  a39=(a39*a28);
  a34=(a34-a30);
  a25=(a25*a34);
  a39=(a39+a25);
  a39=(a39+a37);
  a36=(a36+a39);
  a36=(-a36);
  if (res[0]!=0) res[0][2]=a36;
  a36=(a06*a07);
  a37=(a03*a13);
  a25=(a36+a37);
  a34=(a06*a32);
  a25=(a25-a34);
  a25=(a25+a37);
  a37=(a06*a31);
  a25=(a25+a37);
  a30=(a03*a19);
  a25=(a25+a30);
  a28=(a06*a27);
  a25=(a25-a28);
  a25=(a25+a30);
  a33=(a08*a33);
  a25=(a25+a33);
  a12=(a10*a12);
  a25=(a25+a12);
  a39=(a08*a39);
  a25=(a25-a39);
  a25=(a25+a12);
  a01=(a10*a01);
  a25=(a25+a01);
  a25=(-a25);
  if (res[0]!=0) res[0][3]=a25;
  a07=(a26*a07);
  a25=(a03*a11);
  a07=(a07+a25);
  a32=(a26*a32);
  a07=(a07+a32);
  a32=(a03*a02);
  a07=(a07+a32);
  a32=(a26*a31);
  a07=(a07-a32);
  a32=(a03*a09);
  a07=(a07+a32);
  a32=(a26*a27);
  a07=(a07-a32);
  a03=(a03*a00);
  a07=(a07+a03);
  a03=(a10*a05);
  a07=(a07+a03);
  a03=(a10*a24);
  a07=(a07+a03);
  a03=(a10*a16);
  a07=(a07+a03);
  a10=(a10*a18);
  a07=(a07+a10);
  a23=(a23*a21);
  a07=(a07+a23);
  if (res[0]!=0) res[0][4]=a07;
  a13=(a26*a13);
  a11=(a06*a11);
  a07=(a13-a11);
  a07=(a07+a13);
  a02=(a06*a02);
  a07=(a07+a02);
  a26=(a26*a19);
  a07=(a07-a26);
  a13=(a06*a09);
  a07=(a07-a13);
  a07=(a07-a26);
  a06=(a06*a00);
  a07=(a07+a06);
  a05=(a08*a05);
  a07=(a07-a05);
  a24=(a22*a24);
  a07=(a07-a24);
  a08=(a08*a16);
  a07=(a07+a08);
  a22=(a22*a18);
  a07=(a07+a22);
  a07=(-a07);
  if (res[0]!=0) res[0][5]=a07;
  if (res[0]!=0) res[0][6]=a14;
  if (res[0]!=0) res[0][7]=a29;
  if (res[0]!=0) res[0][8]=a35;
  a36=(a36-a34);
  if (res[0]!=0) res[0][9]=a36;
  a36=0.;
  if (res[0]!=0) res[0][10]=a36;
  a11=(a11-a02);
  a11=(-a11);
  if (res[0]!=0) res[0][11]=a11;
  a09=(a09+a00);
  if (res[0]!=0) res[0][12]=a09;
  a19=(2.*a19);
  if (res[0]!=0) res[0][13]=a19;
  a31=(a31+a27);
  if (res[0]!=0) res[0][14]=a31;
  a37=(a37-a28);
  if (res[0]!=0) res[0][15]=a37;
  if (res[0]!=0) res[0][16]=a36;
  a13=(a13-a06);
  a13=(-a13);
  if (res[0]!=0) res[0][17]=a13;
  return 0;
}

/* acceleration:(q[18],q_dot[18],time,parameters[8231])->(q_ddot[18]) */
static int casadi_f2(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real **res1=res+1, *rr, w01, w03, w04, w05, w06, w07, w08, w09, w10, w11;
  casadi_real w12, w13, w14, w15, w16, w17, w18, w19, w20, w21, w22, w24;
  casadi_real w25, w26, w27, w28, w29, w30, w31, w32, w33, w34, w36, w37;
  casadi_real w38, w39, w40, w41, w42, w43, w44, w45, w46, w47, w48, w49;
  casadi_real w50, w51, w52, w53, w54, w55, w56, w57, w58, w59, w60, w61;
  casadi_real w62, w63, w64, w65, w66, w67, w68, w69, w70, w71, *w72=w+40, *w73=w+58;
  casadi_real *w74=w+80;
  const casadi_real **arg1=arg+4, *cr, *cs, *wr00, *wr02, *wr23, *wr35;
  /* #0: @0 = input[0][0] */
  wr00 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = @0[3] */
  w01 = wr00[3];
  /* #2: @2 = input[3][0] */
  wr02 = arg[3] ? arg[3] : casadi_zeros;
  /* #3: @3 = @2[23] */
  w03 = wr02[23];
  /* #4: @4 = @2[12] */
  w04 = wr02[12];
  /* #5: @5 = (@3-@4) */
  w05  = (w03-w04);
  /* #6: @6 = (@1*@5) */
  w06  = (w01*w05);
  /* #7: @7 = @0[1] */
  w07 = wr00[1];
  /* #8: @6 = (@6-@7) */
  w06 -= w07;
  /* #9: @7 = @2[31] */
  w07 = wr02[31];
  /* #10: @8 = @2[32] */
  w08 = wr02[32];
  /* #11: {@9, @10, @11} = lateral_bump_stop_motion(@6, @7, @8) */
  arg1[0]=(&w06);
  arg1[1]=(&w07);
  arg1[2]=(&w08);
  res1[0]=(&w09);
  res1[1]=(&w10);
  res1[2]=(&w11);
  if (casadi_f3(arg1, res1, iw, w, 0)) return 1;
  /* #12: @6 = (-@9) */
  w06 = (- w09 );
  /* #13: @7 = (-@10) */
  w07 = (- w10 );
  /* #14: @8 = @2[1] */
  w08 = wr02[1];
  /* #15: @12 = @2[35] */
  w12 = wr02[35];
  /* #16: @13 = (@8*@12) */
  w13  = (w08*w12);
  /* #17: @13 = (@13+@11) */
  w13 += w11;
  /* #18: @13 = (-@13) */
  w13 = (- w13 );
  /* #19: @11 = -2 */
  w11 = -2.;
  /* #20: @14 = 0.5 */
  w14 = 5.0000000000000000e-01;
  /* #21: @15 = @0[5] */
  w15 = wr00[5];
  /* #22: @14 = (@14*@15) */
  w14 *= w15;
  /* #23: @16 = @2[11] */
  w16 = wr02[11];
  /* #24: @14 = (@14*@16) */
  w14 *= w16;
  /* #25: @17 = @2[9] */
  w17 = wr02[9];
  /* #26: @18 = (@17-@4) */
  w18  = (w17-w04);
  /* #27: @19 = (@1*@18) */
  w19  = (w01*w18);
  /* #28: @14 = (@14-@19) */
  w14 -= w19;
  /* #29: @11 = (@11*@14) */
  w11 *= w14;
  /* #30: @14 = -0.25 */
  w14 = -2.5000000000000000e-01;
  /* #31: @14 = (@14*@8) */
  w14 *= w08;
  /* #32: @14 = (@14*@12) */
  w14 *= w12;
  /* #33: @20 = -0.125 */
  w20 = -1.2500000000000000e-01;
  /* #34: @21 = @2[0] */
  w21 = wr02[0];
  /* #35: @20 = (@20*@21) */
  w20 *= w21;
  /* #36: @20 = (@20*@12) */
  w20 *= w12;
  /* #37: @14 = (@14+@20) */
  w14 += w20;
  /* #38: @11 = (@11*@14) */
  w11 *= w14;
  /* #39: @3 = (@4-@3) */
  w03  = (w04-w03);
  /* #40: @10 = (@10*@3) */
  w10 *= w03;
  /* #41: @11 = (@11-@10) */
  w11 -= w10;
  /* #42: @10 = -2 */
  w10 = -2.;
  /* #43: @20 = -0.5 */
  w20 = -5.0000000000000000e-01;
  /* #44: @20 = (@20*@15) */
  w20 *= w15;
  /* #45: @20 = (@20*@16) */
  w20 *= w16;
  /* #46: @20 = (@20-@19) */
  w20 -= w19;
  /* #47: @10 = (@10*@20) */
  w10 *= w20;
  /* #48: @10 = (@10*@14) */
  w10 *= w14;
  /* #49: @11 = (@11+@10) */
  w11 += w10;
  /* #50: @10 = 0.5 */
  w10 = 5.0000000000000000e-01;
  /* #51: @10 = (@10*@1) */
  w10 *= w01;
  /* #52: @10 = (@10*@21) */
  w10 *= w21;
  /* #53: @10 = (@10*@12) */
  w10 *= w12;
  /* #54: @10 = (@10*@5) */
  w10 *= w05;
  /* #55: @11 = (@11+@10) */
  w11 += w10;
  /* #56: @10 = -2 */
  w10 = -2.;
  /* #57: @20 = 0.5 */
  w20 = 5.0000000000000000e-01;
  /* #58: @20 = (@20*@15) */
  w20 *= w15;
  /* #59: @19 = @2[13] */
  w19 = wr02[13];
  /* #60: @20 = (@20*@19) */
  w20 *= w19;
  /* #61: @22 = @0[4] */
  w22 = wr00[4];
  /* #62: @18 = (@22*@18) */
  w18  = (w22*w18);
  /* #63: @20 = (@20-@18) */
  w20 -= w18;
  /* #64: @10 = (@10*@20) */
  w10 *= w20;
  /* #65: @10 = (@10*@14) */
  w10 *= w14;
  /* #66: @9 = (@9*@5) */
  w09 *= w05;
  /* #67: @10 = (@10-@9) */
  w10 -= w09;
  /* #68: @9 = -2 */
  w09 = -2.;
  /* #69: @20 = -0.5 */
  w20 = -5.0000000000000000e-01;
  /* #70: @20 = (@20*@15) */
  w20 *= w15;
  /* #71: @20 = (@20*@19) */
  w20 *= w19;
  /* #72: @20 = (@20-@18) */
  w20 -= w18;
  /* #73: @9 = (@9*@20) */
  w09 *= w20;
  /* #74: @9 = (@9*@14) */
  w09 *= w14;
  /* #75: @10 = (@10+@9) */
  w10 += w09;
  /* #76: @9 = 0.25 */
  w09 = 2.5000000000000000e-01;
  /* #77: @9 = (@9*@21) */
  w09 *= w21;
  /* #78: @9 = (@9*@12) */
  w09 *= w12;
  /* #79: @5 = (@22*@5) */
  w05  = (w22*w05);
  /* #80: @20 = 0.5 */
  w20 = 5.0000000000000000e-01;
  /* #81: @20 = (@20*@15) */
  w20 *= w15;
  /* #82: @18 = @2[20] */
  w18 = wr02[20];
  /* #83: @20 = (@20*@18) */
  w20 *= w18;
  /* #84: @20 = (@5+@20) */
  w20  = (w05+w20);
  /* #85: @9 = (@9*@20) */
  w09 *= w20;
  /* #86: @10 = (@10+@9) */
  w10 += w09;
  /* #87: @9 = 0.25 */
  w09 = 2.5000000000000000e-01;
  /* #88: @9 = (@9*@21) */
  w09 *= w21;
  /* #89: @9 = (@9*@12) */
  w09 *= w12;
  /* #90: @20 = -0.5 */
  w20 = -5.0000000000000000e-01;
  /* #91: @20 = (@20*@15) */
  w20 *= w15;
  /* #92: @20 = (@20*@18) */
  w20 *= w18;
  /* #93: @5 = (@5+@20) */
  w05 += w20;
  /* #94: @9 = (@9*@5) */
  w09 *= w05;
  /* #95: @10 = (@10+@9) */
  w10 += w09;
  /* #96: @9 = -0.5 */
  w09 = -5.0000000000000000e-01;
  /* #97: @9 = (@9*@22) */
  w09 *= w22;
  /* #98: @9 = (@9*@19) */
  w09 *= w19;
  /* #99: @5 = -0.5 */
  w05 = -5.0000000000000000e-01;
  /* #100: @5 = (@5*@1) */
  w05 *= w01;
  /* #101: @5 = (@5*@16) */
  w05 *= w16;
  /* #102: @20 = (@9+@5) */
  w20  = (w09+w05);
  /* #103: @20 = (@20*@14) */
  w20 *= w14;
  /* #104: @15 = 0.5 */
  w15 = 5.0000000000000000e-01;
  /* #105: @15 = (@15*@1) */
  w15 *= w01;
  /* #106: @15 = (@15*@16) */
  w15 *= w16;
  /* #107: @9 = (@15+@9) */
  w09  = (w15+w09);
  /* #108: @9 = (@9*@14) */
  w09 *= w14;
  /* #109: @1 = 0.5 */
  w01 = 5.0000000000000000e-01;
  /* #110: @1 = (@1*@22) */
  w01 *= w22;
  /* #111: @1 = (@1*@19) */
  w01 *= w19;
  /* #112: @5 = (@1+@5) */
  w05  = (w01+w05);
  /* #113: @5 = (@5*@14) */
  w05 *= w14;
  /* #114: @1 = (@1+@15) */
  w01 += w15;
  /* #115: @1 = (@1*@14) */
  w01 *= w14;
  /* #116: @5 = (@5+@1) */
  w05 += w01;
  /* #117: @9 = (@9+@5) */
  w09 += w05;
  /* #118: @20 = (@20+@9) */
  w20 += w09;
  /* #119: @20 = (-@20) */
  w20 = (- w20 );
  /* #120: @9 = 1 */
  w09 = 1.;
  /* #121: @23 = @2[36:8230] */
  wr23 = wr02+36;
  /* #122: @5 = 33 */
  w05 = 33.;
  /* #123: @1 = 34 */
  w01 = 34.;
  /* #124: @14 = 239 */
  w14 = 239.;
  /* #125: @15 = 0 */
  w15 = 0.;
  /* #126: @22 = @0[7] */
  w22 = wr00[7];
  /* #127: @24 = -0.012 */
  w24 = -1.2000000000000000e-02;
  /* #128: @24 = (@22-@24) */
  w24  = (w22-w24);
  /* #129: @25 = 0.0001 */
  w25 = 1.0000000000000000e-04;
  /* #130: @24 = (@24/@25) */
  w24 /= w25;
  /* #131: @25 = floor(@24) */
  w25 = floor( w24 );
  /* #132: @15 = fmax(@15,@25) */
  w15  = casadi_fmax(w15,w25);
  /* #133: @14 = fmin(@14,@15) */
  w14  = casadi_fmin(w14,w15);
  /* #134: @1 = (@1*@14) */
  w01 *= w14;
  /* #135: @5 = (@5+@1) */
  w05 += w01;
  /* #136: @1 = @23[@5] */
  for (rr=(&w01), cr=(&w05); rr!=(&w01)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #137: @24 = (@24-@14) */
  w24 -= w14;
  /* #138: @5 = 33 */
  w05 = 33.;
  /* #139: @15 = 34 */
  w15 = 34.;
  /* #140: @25 = 1 */
  w25 = 1.;
  /* #141: @25 = (@25+@14) */
  w25 += w14;
  /* #142: @15 = (@15*@25) */
  w15 *= w25;
  /* #143: @5 = (@5+@15) */
  w05 += w15;
  /* #144: @15 = @23[@5] */
  for (rr=(&w15), cr=(&w05); rr!=(&w15)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #145: @15 = (@15-@1) */
  w15 -= w01;
  /* #146: @15 = (@24*@15) */
  w15  = (w24*w15);
  /* #147: @1 = (@1+@15) */
  w01 += w15;
  /* #148: @15 = 34 */
  w15 = 34.;
  /* #149: @15 = (@15*@14) */
  w15 *= w14;
  /* #150: @5 = @23[@15] */
  for (rr=(&w05), cr=(&w15); rr!=(&w05)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #151: @15 = 34 */
  w15 = 34.;
  /* #152: @25 = 1 */
  w25 = 1.;
  /* #153: @25 = (@25+@14) */
  w25 += w14;
  /* #154: @15 = (@15*@25) */
  w15 *= w25;
  /* #155: @25 = @23[@15] */
  for (rr=(&w25), cr=(&w15); rr!=(&w25)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #156: @25 = (@25-@5) */
  w25 -= w05;
  /* #157: @25 = (@24*@25) */
  w25  = (w24*w25);
  /* #158: @5 = (@5+@25) */
  w05 += w25;
  /* #159: @5 = (@1-@5) */
  w05  = (w01-w05);
  /* #160: @25 = @0[8] */
  w25 = wr00[8];
  /* #161: @5 = (@5-@25) */
  w05 -= w25;
  /* #162: @15 = @0[9] */
  w15 = wr00[9];
  /* #163: @26 = 32 */
  w26 = 32.;
  /* #164: @27 = 34 */
  w27 = 34.;
  /* #165: @27 = (@27*@14) */
  w27 *= w14;
  /* #166: @26 = (@26+@27) */
  w26 += w27;
  /* #167: @27 = @23[@26] */
  for (rr=(&w27), cr=(&w26); rr!=(&w27)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #168: @26 = 32 */
  w26 = 32.;
  /* #169: @28 = 34 */
  w28 = 34.;
  /* #170: @29 = 1 */
  w29 = 1.;
  /* #171: @29 = (@29+@14) */
  w29 += w14;
  /* #172: @28 = (@28*@29) */
  w28 *= w29;
  /* #173: @26 = (@26+@28) */
  w26 += w28;
  /* #174: @28 = @23[@26] */
  for (rr=(&w28), cr=(&w26); rr!=(&w28)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #175: @28 = (@28-@27) */
  w28 -= w27;
  /* #176: @28 = (@24*@28) */
  w28  = (w24*w28);
  /* #177: @27 = (@27+@28) */
  w27 += w28;
  /* #178: @27 = (@15-@27) */
  w27  = (w15-w27);
  /* #179: @28 = 3 */
  w28 = 3.;
  /* #180: @26 = 34 */
  w26 = 34.;
  /* #181: @26 = (@26*@14) */
  w26 *= w14;
  /* #182: @28 = (@28+@26) */
  w28 += w26;
  /* #183: @26 = @23[@28] */
  for (rr=(&w26), cr=(&w28); rr!=(&w26)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #184: @28 = 3 */
  w28 = 3.;
  /* #185: @29 = 34 */
  w29 = 34.;
  /* #186: @30 = 1 */
  w30 = 1.;
  /* #187: @30 = (@30+@14) */
  w30 += w14;
  /* #188: @29 = (@29*@30) */
  w29 *= w30;
  /* #189: @28 = (@28+@29) */
  w28 += w29;
  /* #190: @29 = @23[@28] */
  for (rr=(&w29), cr=(&w28); rr!=(&w29)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #191: @29 = (@29-@26) */
  w29 -= w26;
  /* #192: @29 = (@24*@29) */
  w29  = (w24*w29);
  /* #193: @26 = (@26+@29) */
  w26 += w29;
  /* #194: @29 = (@26-@22) */
  w29  = (w26-w22);
  /* #195: @28 = 1 */
  w28 = 1.;
  /* #196: @30 = 34 */
  w30 = 34.;
  /* #197: @30 = (@30*@14) */
  w30 *= w14;
  /* #198: @28 = (@28+@30) */
  w28 += w30;
  /* #199: @30 = @23[@28] */
  for (rr=(&w30), cr=(&w28); rr!=(&w30)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #200: @28 = 1 */
  w28 = 1.;
  /* #201: @31 = 34 */
  w31 = 34.;
  /* #202: @32 = 1 */
  w32 = 1.;
  /* #203: @32 = (@32+@14) */
  w32 += w14;
  /* #204: @31 = (@31*@32) */
  w31 *= w32;
  /* #205: @28 = (@28+@31) */
  w28 += w31;
  /* #206: @31 = @23[@28] */
  for (rr=(&w31), cr=(&w28); rr!=(&w31)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #207: @31 = (@31-@30) */
  w31 -= w30;
  /* #208: @31 = (@24*@31) */
  w31  = (w24*w31);
  /* #209: @30 = (@30+@31) */
  w30 += w31;
  /* #210: @31 = (@30+@17) */
  w31  = (w30+w17);
  /* #211: @28 = 2 */
  w28 = 2.;
  /* #212: @32 = 34 */
  w32 = 34.;
  /* #213: @32 = (@32*@14) */
  w32 *= w14;
  /* #214: @28 = (@28+@32) */
  w28 += w32;
  /* #215: @32 = @23[@28] */
  for (rr=(&w32), cr=(&w28); rr!=(&w32)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #216: @28 = 2 */
  w28 = 2.;
  /* #217: @33 = 34 */
  w33 = 34.;
  /* #218: @34 = 1 */
  w34 = 1.;
  /* #219: @34 = (@34+@14) */
  w34 += w14;
  /* #220: @33 = (@33*@34) */
  w33 *= w34;
  /* #221: @28 = (@28+@33) */
  w28 += w33;
  /* #222: @33 = @23[@28] */
  for (rr=(&w33), cr=(&w28); rr!=(&w33)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #223: @33 = (@33-@32) */
  w33 -= w32;
  /* #224: @33 = (@24*@33) */
  w33  = (w24*w33);
  /* #225: @32 = (@32+@33) */
  w32 += w33;
  /* #226: @33 = tan(@32) */
  w33 = tan( w32 );
  /* #227: @33 = (@31*@33) */
  w33  = (w31*w33);
  /* #228: @29 = (@29-@33) */
  w29 -= w33;
  /* #229: @29 = (@27*@29) */
  w29  = (w27*w29);
  /* #230: @5 = (@5-@29) */
  w05 -= w29;
  /* #231: @29 = 4 */
  w29 = 4.;
  /* #232: @33 = 34 */
  w33 = 34.;
  /* #233: @33 = (@33*@14) */
  w33 *= w14;
  /* #234: @29 = (@29+@33) */
  w29 += w33;
  /* #235: @33 = @23[@29] */
  for (rr=(&w33), cr=(&w29); rr!=(&w33)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #236: @29 = 4 */
  w29 = 4.;
  /* #237: @28 = 34 */
  w28 = 34.;
  /* #238: @34 = 1 */
  w34 = 1.;
  /* #239: @34 = (@34+@14) */
  w34 += w14;
  /* #240: @28 = (@28*@34) */
  w28 *= w34;
  /* #241: @29 = (@29+@28) */
  w29 += w28;
  /* #242: @28 = @23[@29] */
  for (rr=(&w28), cr=(&w29); rr!=(&w28)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #243: @28 = (@28-@33) */
  w28 -= w33;
  /* #244: @28 = (@24*@28) */
  w28  = (w24*w28);
  /* #245: @33 = (@33+@28) */
  w33 += w28;
  /* #246: @35 = input[1][0] */
  wr35 = arg[1] ? arg[1] : casadi_zeros;
  /* #247: @28 = @35[6] */
  w28 = wr35[6];
  /* #248: @29 = @2[10] */
  w29 = wr02[10];
  /* #249: @34 = 1 */
  w34 = 1.;
  /* #250: @36 = (@31/@17) */
  w36  = (w31/w17);
  /* #251: @34 = (@34-@36) */
  w34 -= w36;
  /* #252: @34 = (@29*@34) */
  w34  = (w29*w34);
  /* #253: @34 = (@28+@34) */
  w34  = (w28+w34);
  /* #254: @36 = @35[10] */
  w36 = wr35[10];
  /* #255: @30 = (@17+@30) */
  w30  = (w17+w30);
  /* #256: @37 = (@36*@30) */
  w37  = (w36*w30);
  /* #257: @34 = (@34-@37) */
  w34 -= w37;
  /* #258: @37 = @35[11] */
  w37 = wr35[11];
  /* #259: @26 = (@26-@22) */
  w26 -= w22;
  /* #260: @38 = (@37*@26) */
  w38  = (w37*w26);
  /* #261: @34 = (@34-@38) */
  w34 -= w38;
  /* #262: @38 = @35[7] */
  w38 = wr35[7];
  /* #263: @39 = @35[9] */
  w39 = wr35[9];
  /* #264: @40 = (@39*@30) */
  w40  = (w39*w30);
  /* #265: @40 = (@38+@40) */
  w40  = (w38+w40);
  /* #266: @41 = @0[11] */
  w41 = wr00[11];
  /* #267: @42 = (@29*@41) */
  w42  = (w29*w41);
  /* #268: @42 = (@42*@31) */
  w42 *= w31;
  /* #269: @42 = (@42/@17) */
  w42 /= w17;
  /* #270: @40 = (@40-@42) */
  w40 -= w42;
  /* #271: @42 = @35[8] */
  w42 = wr35[8];
  /* #272: @31 = (@39*@26) */
  w31  = (w39*w26);
  /* #273: @31 = (@42+@31) */
  w31  = (w42+w31);
  /* #274: @43 = (@29/@17) */
  w43  = (w29/w17);
  /* #275: @44 = (@36+@43) */
  w44  = (w36+w43);
  /* #276: @45 = 5 */
  w45 = 5.;
  /* #277: @46 = 34 */
  w46 = 34.;
  /* #278: @46 = (@46*@14) */
  w46 *= w14;
  /* #279: @45 = (@45+@46) */
  w45 += w46;
  /* #280: @46 = @23[@45] */
  for (rr=(&w46), cr=(&w45); rr!=(&w46)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #281: @45 = 5 */
  w45 = 5.;
  /* #282: @47 = 34 */
  w47 = 34.;
  /* #283: @48 = 1 */
  w48 = 1.;
  /* #284: @48 = (@48+@14) */
  w48 += w14;
  /* #285: @47 = (@47*@48) */
  w47 *= w48;
  /* #286: @45 = (@45+@47) */
  w45 += w47;
  /* #287: @47 = @23[@45] */
  for (rr=(&w47), cr=(&w45); rr!=(&w47)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #288: @47 = (@47-@46) */
  w47 -= w46;
  /* #289: @47 = (@24*@47) */
  w47  = (w24*w47);
  /* #290: @46 = (@46+@47) */
  w46 += w47;
  /* #291: @47 = 6 */
  w47 = 6.;
  /* #292: @45 = 34 */
  w45 = 34.;
  /* #293: @45 = (@45*@14) */
  w45 *= w14;
  /* #294: @47 = (@47+@45) */
  w47 += w45;
  /* #295: @45 = @23[@47] */
  for (rr=(&w45), cr=(&w47); rr!=(&w45)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #296: @47 = 6 */
  w47 = 6.;
  /* #297: @48 = 34 */
  w48 = 34.;
  /* #298: @49 = 1 */
  w49 = 1.;
  /* #299: @49 = (@49+@14) */
  w49 += w14;
  /* #300: @48 = (@48*@49) */
  w48 *= w49;
  /* #301: @47 = (@47+@48) */
  w47 += w48;
  /* #302: @48 = @23[@47] */
  for (rr=(&w48), cr=(&w47); rr!=(&w48)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #303: @48 = (@48-@45) */
  w48 -= w45;
  /* #304: @48 = (@24*@48) */
  w48  = (w24*w48);
  /* #305: @45 = (@45+@48) */
  w45 += w48;
  /* #306: @48 = 7 */
  w48 = 7.;
  /* #307: @47 = 34 */
  w47 = 34.;
  /* #308: @47 = (@47*@14) */
  w47 *= w14;
  /* #309: @48 = (@48+@47) */
  w48 += w47;
  /* #310: @47 = @23[@48] */
  for (rr=(&w47), cr=(&w48); rr!=(&w47)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #311: @48 = 7 */
  w48 = 7.;
  /* #312: @49 = 34 */
  w49 = 34.;
  /* #313: @50 = 1 */
  w50 = 1.;
  /* #314: @50 = (@50+@14) */
  w50 += w14;
  /* #315: @49 = (@49*@50) */
  w49 *= w50;
  /* #316: @48 = (@48+@49) */
  w48 += w49;
  /* #317: @49 = @23[@48] */
  for (rr=(&w49), cr=(&w48); rr!=(&w49)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #318: @49 = (@49-@47) */
  w49 -= w47;
  /* #319: @49 = (@24*@49) */
  w49  = (w24*w49);
  /* #320: @47 = (@47+@49) */
  w47 += w49;
  /* #321: @49 = 0 */
  w49 = 0.;
  /* #322: @48 = @2[33] */
  w48 = wr02[33];
  /* #323: @50 = @2[34] */
  w50 = wr02[34];
  /* #324: {@51, @52, @53} = wheel_rail_spatial_contact_motion(@9, @5, @32, @33, @34, @40, @31, @37, @44, @29, @46, @45, @47, @49, @48, @50) */
  arg1[0]=(&w09);
  arg1[1]=(&w05);
  arg1[2]=(&w32);
  arg1[3]=(&w33);
  arg1[4]=(&w34);
  arg1[5]=(&w40);
  arg1[6]=(&w31);
  arg1[7]=(&w37);
  arg1[8]=(&w44);
  arg1[9]=(&w29);
  arg1[10]=(&w46);
  arg1[11]=(&w45);
  arg1[12]=(&w47);
  arg1[13]=(&w49);
  arg1[14]=(&w48);
  arg1[15]=(&w50);
  res1[0]=(&w51);
  res1[1]=(&w52);
  res1[2]=(&w53);
  if (casadi_f4(arg1, res1, iw, w, 0)) return 1;
  /* #325: @9 = 1 */
  w09 = 1.;
  /* #326: @5 = 8 */
  w05 = 8.;
  /* #327: @32 = 34 */
  w32 = 34.;
  /* #328: @32 = (@32*@14) */
  w32 *= w14;
  /* #329: @5 = (@5+@32) */
  w05 += w32;
  /* #330: @32 = @23[@5] */
  for (rr=(&w32), cr=(&w05); rr!=(&w32)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #331: @5 = 8 */
  w05 = 8.;
  /* #332: @33 = 34 */
  w33 = 34.;
  /* #333: @34 = 1 */
  w34 = 1.;
  /* #334: @34 = (@34+@14) */
  w34 += w14;
  /* #335: @33 = (@33*@34) */
  w33 *= w34;
  /* #336: @5 = (@5+@33) */
  w05 += w33;
  /* #337: @33 = @23[@5] */
  for (rr=(&w33), cr=(&w05); rr!=(&w33)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #338: @33 = (@33-@32) */
  w33 -= w32;
  /* #339: @33 = (@24*@33) */
  w33  = (w24*w33);
  /* #340: @32 = (@32+@33) */
  w32 += w33;
  /* #341: @1 = (@1-@32) */
  w01 -= w32;
  /* #342: @1 = (@1-@25) */
  w01 -= w25;
  /* #343: @32 = 11 */
  w32 = 11.;
  /* #344: @33 = 34 */
  w33 = 34.;
  /* #345: @33 = (@33*@14) */
  w33 *= w14;
  /* #346: @32 = (@32+@33) */
  w32 += w33;
  /* #347: @33 = @23[@32] */
  for (rr=(&w33), cr=(&w32); rr!=(&w33)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #348: @32 = 11 */
  w32 = 11.;
  /* #349: @5 = 34 */
  w05 = 34.;
  /* #350: @34 = 1 */
  w34 = 1.;
  /* #351: @34 = (@34+@14) */
  w34 += w14;
  /* #352: @5 = (@5*@34) */
  w05 *= w34;
  /* #353: @32 = (@32+@5) */
  w32 += w05;
  /* #354: @5 = @23[@32] */
  for (rr=(&w05), cr=(&w32); rr!=(&w05)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #355: @5 = (@5-@33) */
  w05 -= w33;
  /* #356: @5 = (@24*@5) */
  w05  = (w24*w05);
  /* #357: @33 = (@33+@5) */
  w33 += w05;
  /* #358: @5 = (@33-@22) */
  w05  = (w33-w22);
  /* #359: @32 = 9 */
  w32 = 9.;
  /* #360: @34 = 34 */
  w34 = 34.;
  /* #361: @34 = (@34*@14) */
  w34 *= w14;
  /* #362: @32 = (@32+@34) */
  w32 += w34;
  /* #363: @34 = @23[@32] */
  for (rr=(&w34), cr=(&w32); rr!=(&w34)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #364: @32 = 9 */
  w32 = 9.;
  /* #365: @40 = 34 */
  w40 = 34.;
  /* #366: @31 = 1 */
  w31 = 1.;
  /* #367: @31 = (@31+@14) */
  w31 += w14;
  /* #368: @40 = (@40*@31) */
  w40 *= w31;
  /* #369: @32 = (@32+@40) */
  w32 += w40;
  /* #370: @40 = @23[@32] */
  for (rr=(&w40), cr=(&w32); rr!=(&w40)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #371: @40 = (@40-@34) */
  w40 -= w34;
  /* #372: @40 = (@24*@40) */
  w40  = (w24*w40);
  /* #373: @34 = (@34+@40) */
  w34 += w40;
  /* #374: @40 = (@34+@17) */
  w40  = (w34+w17);
  /* #375: @32 = 10 */
  w32 = 10.;
  /* #376: @31 = 34 */
  w31 = 34.;
  /* #377: @31 = (@31*@14) */
  w31 *= w14;
  /* #378: @32 = (@32+@31) */
  w32 += w31;
  /* #379: @31 = @23[@32] */
  for (rr=(&w31), cr=(&w32); rr!=(&w31)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #380: @32 = 10 */
  w32 = 10.;
  /* #381: @46 = 34 */
  w46 = 34.;
  /* #382: @45 = 1 */
  w45 = 1.;
  /* #383: @45 = (@45+@14) */
  w45 += w14;
  /* #384: @46 = (@46*@45) */
  w46 *= w45;
  /* #385: @32 = (@32+@46) */
  w32 += w46;
  /* #386: @46 = @23[@32] */
  for (rr=(&w46), cr=(&w32); rr!=(&w46)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #387: @46 = (@46-@31) */
  w46 -= w31;
  /* #388: @46 = (@24*@46) */
  w46  = (w24*w46);
  /* #389: @31 = (@31+@46) */
  w31 += w46;
  /* #390: @46 = tan(@31) */
  w46 = tan( w31 );
  /* #391: @46 = (@40*@46) */
  w46  = (w40*w46);
  /* #392: @5 = (@5-@46) */
  w05 -= w46;
  /* #393: @27 = (@27*@5) */
  w27 *= w05;
  /* #394: @1 = (@1-@27) */
  w01 -= w27;
  /* #395: @27 = 12 */
  w27 = 12.;
  /* #396: @5 = 34 */
  w05 = 34.;
  /* #397: @5 = (@5*@14) */
  w05 *= w14;
  /* #398: @27 = (@27+@5) */
  w27 += w05;
  /* #399: @5 = @23[@27] */
  for (rr=(&w05), cr=(&w27); rr!=(&w05)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #400: @27 = 12 */
  w27 = 12.;
  /* #401: @46 = 34 */
  w46 = 34.;
  /* #402: @32 = 1 */
  w32 = 1.;
  /* #403: @32 = (@32+@14) */
  w32 += w14;
  /* #404: @46 = (@46*@32) */
  w46 *= w32;
  /* #405: @27 = (@27+@46) */
  w27 += w46;
  /* #406: @46 = @23[@27] */
  for (rr=(&w46), cr=(&w27); rr!=(&w46)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #407: @46 = (@46-@5) */
  w46 -= w05;
  /* #408: @46 = (@24*@46) */
  w46  = (w24*w46);
  /* #409: @5 = (@5+@46) */
  w05 += w46;
  /* #410: @46 = 1 */
  w46 = 1.;
  /* #411: @27 = (@40/@17) */
  w27  = (w40/w17);
  /* #412: @46 = (@46-@27) */
  w46 -= w27;
  /* #413: @46 = (@29*@46) */
  w46  = (w29*w46);
  /* #414: @46 = (@28+@46) */
  w46  = (w28+w46);
  /* #415: @34 = (@17+@34) */
  w34  = (w17+w34);
  /* #416: @27 = (@36*@34) */
  w27  = (w36*w34);
  /* #417: @46 = (@46-@27) */
  w46 -= w27;
  /* #418: @33 = (@33-@22) */
  w33 -= w22;
  /* #419: @27 = (@37*@33) */
  w27  = (w37*w33);
  /* #420: @46 = (@46-@27) */
  w46 -= w27;
  /* #421: @27 = (@39*@34) */
  w27  = (w39*w34);
  /* #422: @27 = (@38+@27) */
  w27  = (w38+w27);
  /* #423: @32 = (@29*@41) */
  w32  = (w29*w41);
  /* #424: @32 = (@32*@40) */
  w32 *= w40;
  /* #425: @32 = (@32/@17) */
  w32 /= w17;
  /* #426: @27 = (@27-@32) */
  w27 -= w32;
  /* #427: @32 = (@39*@33) */
  w32  = (w39*w33);
  /* #428: @32 = (@42+@32) */
  w32  = (w42+w32);
  /* #429: @40 = 13 */
  w40 = 13.;
  /* #430: @45 = 34 */
  w45 = 34.;
  /* #431: @45 = (@45*@14) */
  w45 *= w14;
  /* #432: @40 = (@40+@45) */
  w40 += w45;
  /* #433: @45 = @23[@40] */
  for (rr=(&w45), cr=(&w40); rr!=(&w45)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #434: @40 = 13 */
  w40 = 13.;
  /* #435: @47 = 34 */
  w47 = 34.;
  /* #436: @49 = 1 */
  w49 = 1.;
  /* #437: @49 = (@49+@14) */
  w49 += w14;
  /* #438: @47 = (@47*@49) */
  w47 *= w49;
  /* #439: @40 = (@40+@47) */
  w40 += w47;
  /* #440: @47 = @23[@40] */
  for (rr=(&w47), cr=(&w40); rr!=(&w47)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #441: @47 = (@47-@45) */
  w47 -= w45;
  /* #442: @47 = (@24*@47) */
  w47  = (w24*w47);
  /* #443: @45 = (@45+@47) */
  w45 += w47;
  /* #444: @47 = 14 */
  w47 = 14.;
  /* #445: @40 = 34 */
  w40 = 34.;
  /* #446: @40 = (@40*@14) */
  w40 *= w14;
  /* #447: @47 = (@47+@40) */
  w47 += w40;
  /* #448: @40 = @23[@47] */
  for (rr=(&w40), cr=(&w47); rr!=(&w40)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #449: @47 = 14 */
  w47 = 14.;
  /* #450: @49 = 34 */
  w49 = 34.;
  /* #451: @54 = 1 */
  w54 = 1.;
  /* #452: @54 = (@54+@14) */
  w54 += w14;
  /* #453: @49 = (@49*@54) */
  w49 *= w54;
  /* #454: @47 = (@47+@49) */
  w47 += w49;
  /* #455: @49 = @23[@47] */
  for (rr=(&w49), cr=(&w47); rr!=(&w49)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #456: @49 = (@49-@40) */
  w49 -= w40;
  /* #457: @49 = (@24*@49) */
  w49  = (w24*w49);
  /* #458: @40 = (@40+@49) */
  w40 += w49;
  /* #459: @49 = 15 */
  w49 = 15.;
  /* #460: @47 = 34 */
  w47 = 34.;
  /* #461: @47 = (@47*@14) */
  w47 *= w14;
  /* #462: @49 = (@49+@47) */
  w49 += w47;
  /* #463: @47 = @23[@49] */
  for (rr=(&w47), cr=(&w49); rr!=(&w47)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #464: @49 = 15 */
  w49 = 15.;
  /* #465: @54 = 34 */
  w54 = 34.;
  /* #466: @55 = 1 */
  w55 = 1.;
  /* #467: @55 = (@55+@14) */
  w55 += w14;
  /* #468: @54 = (@54*@55) */
  w54 *= w55;
  /* #469: @49 = (@49+@54) */
  w49 += w54;
  /* #470: @54 = @23[@49] */
  for (rr=(&w54), cr=(&w49); rr!=(&w54)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #471: @54 = (@54-@47) */
  w54 -= w47;
  /* #472: @54 = (@24*@54) */
  w54  = (w24*w54);
  /* #473: @47 = (@47+@54) */
  w47 += w54;
  /* #474: @54 = 0 */
  w54 = 0.;
  /* #475: {@49, @55, @56} = wheel_rail_spatial_contact_motion(@9, @1, @31, @5, @46, @27, @32, @37, @44, @29, @45, @40, @47, @54, @48, @50) */
  arg1[0]=(&w09);
  arg1[1]=(&w01);
  arg1[2]=(&w31);
  arg1[3]=(&w05);
  arg1[4]=(&w46);
  arg1[5]=(&w27);
  arg1[6]=(&w32);
  arg1[7]=(&w37);
  arg1[8]=(&w44);
  arg1[9]=(&w29);
  arg1[10]=(&w45);
  arg1[11]=(&w40);
  arg1[12]=(&w47);
  arg1[13]=(&w54);
  arg1[14]=(&w48);
  arg1[15]=(&w50);
  res1[0]=(&w49);
  res1[1]=(&w55);
  res1[2]=(&w56);
  if (casadi_f4(arg1, res1, iw, w, 0)) return 1;
  /* #476: @9 = (@51+@49) */
  w09  = (w51+w49);
  /* #477: @1 = -1 */
  w01 = -1.;
  /* #478: @31 = 33 */
  w31 = 33.;
  /* #479: @5 = 34 */
  w05 = 34.;
  /* #480: @5 = (@5*@14) */
  w05 *= w14;
  /* #481: @31 = (@31+@5) */
  w31 += w05;
  /* #482: @5 = @23[@31] */
  for (rr=(&w05), cr=(&w31); rr!=(&w05)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #483: @31 = 33 */
  w31 = 33.;
  /* #484: @46 = 34 */
  w46 = 34.;
  /* #485: @27 = 1 */
  w27 = 1.;
  /* #486: @27 = (@27+@14) */
  w27 += w14;
  /* #487: @46 = (@46*@27) */
  w46 *= w27;
  /* #488: @31 = (@31+@46) */
  w31 += w46;
  /* #489: @46 = @23[@31] */
  for (rr=(&w46), cr=(&w31); rr!=(&w46)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #490: @46 = (@46-@5) */
  w46 -= w05;
  /* #491: @46 = (@24*@46) */
  w46  = (w24*w46);
  /* #492: @5 = (@5+@46) */
  w05 += w46;
  /* #493: @46 = 16 */
  w46 = 16.;
  /* #494: @31 = 34 */
  w31 = 34.;
  /* #495: @31 = (@31*@14) */
  w31 *= w14;
  /* #496: @46 = (@46+@31) */
  w46 += w31;
  /* #497: @31 = @23[@46] */
  for (rr=(&w31), cr=(&w46); rr!=(&w31)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #498: @46 = 16 */
  w46 = 16.;
  /* #499: @27 = 34 */
  w27 = 34.;
  /* #500: @32 = 1 */
  w32 = 1.;
  /* #501: @32 = (@32+@14) */
  w32 += w14;
  /* #502: @27 = (@27*@32) */
  w27 *= w32;
  /* #503: @46 = (@46+@27) */
  w46 += w27;
  /* #504: @27 = @23[@46] */
  for (rr=(&w27), cr=(&w46); rr!=(&w27)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #505: @27 = (@27-@31) */
  w27 -= w31;
  /* #506: @27 = (@24*@27) */
  w27  = (w24*w27);
  /* #507: @31 = (@31+@27) */
  w31 += w27;
  /* #508: @31 = (@5-@31) */
  w31  = (w05-w31);
  /* #509: @31 = (@31-@25) */
  w31 -= w25;
  /* #510: @27 = 32 */
  w27 = 32.;
  /* #511: @46 = 34 */
  w46 = 34.;
  /* #512: @46 = (@46*@14) */
  w46 *= w14;
  /* #513: @27 = (@27+@46) */
  w27 += w46;
  /* #514: @46 = @23[@27] */
  for (rr=(&w46), cr=(&w27); rr!=(&w46)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #515: @27 = 32 */
  w27 = 32.;
  /* #516: @32 = 34 */
  w32 = 34.;
  /* #517: @45 = 1 */
  w45 = 1.;
  /* #518: @45 = (@45+@14) */
  w45 += w14;
  /* #519: @32 = (@32*@45) */
  w32 *= w45;
  /* #520: @27 = (@27+@32) */
  w27 += w32;
  /* #521: @32 = @23[@27] */
  for (rr=(&w32), cr=(&w27); rr!=(&w32)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #522: @32 = (@32-@46) */
  w32 -= w46;
  /* #523: @32 = (@24*@32) */
  w32  = (w24*w32);
  /* #524: @46 = (@46+@32) */
  w46 += w32;
  /* #525: @15 = (@15-@46) */
  w15 -= w46;
  /* #526: @46 = 19 */
  w46 = 19.;
  /* #527: @32 = 34 */
  w32 = 34.;
  /* #528: @32 = (@32*@14) */
  w32 *= w14;
  /* #529: @46 = (@46+@32) */
  w46 += w32;
  /* #530: @32 = @23[@46] */
  for (rr=(&w32), cr=(&w46); rr!=(&w32)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #531: @46 = 19 */
  w46 = 19.;
  /* #532: @27 = 34 */
  w27 = 34.;
  /* #533: @45 = 1 */
  w45 = 1.;
  /* #534: @45 = (@45+@14) */
  w45 += w14;
  /* #535: @27 = (@27*@45) */
  w27 *= w45;
  /* #536: @46 = (@46+@27) */
  w46 += w27;
  /* #537: @27 = @23[@46] */
  for (rr=(&w27), cr=(&w46); rr!=(&w27)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #538: @27 = (@27-@32) */
  w27 -= w32;
  /* #539: @27 = (@24*@27) */
  w27  = (w24*w27);
  /* #540: @32 = (@32+@27) */
  w32 += w27;
  /* #541: @27 = (@32-@22) */
  w27  = (w32-w22);
  /* #542: @46 = 17 */
  w46 = 17.;
  /* #543: @45 = 34 */
  w45 = 34.;
  /* #544: @45 = (@45*@14) */
  w45 *= w14;
  /* #545: @46 = (@46+@45) */
  w46 += w45;
  /* #546: @45 = @23[@46] */
  for (rr=(&w45), cr=(&w46); rr!=(&w45)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #547: @46 = 17 */
  w46 = 17.;
  /* #548: @40 = 34 */
  w40 = 34.;
  /* #549: @47 = 1 */
  w47 = 1.;
  /* #550: @47 = (@47+@14) */
  w47 += w14;
  /* #551: @40 = (@40*@47) */
  w40 *= w47;
  /* #552: @46 = (@46+@40) */
  w46 += w40;
  /* #553: @40 = @23[@46] */
  for (rr=(&w40), cr=(&w46); rr!=(&w40)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #554: @40 = (@40-@45) */
  w40 -= w45;
  /* #555: @40 = (@24*@40) */
  w40  = (w24*w40);
  /* #556: @45 = (@45+@40) */
  w45 += w40;
  /* #557: @40 = (@17+@45) */
  w40  = (w17+w45);
  /* #558: @46 = 18 */
  w46 = 18.;
  /* #559: @47 = 34 */
  w47 = 34.;
  /* #560: @47 = (@47*@14) */
  w47 *= w14;
  /* #561: @46 = (@46+@47) */
  w46 += w47;
  /* #562: @47 = @23[@46] */
  for (rr=(&w47), cr=(&w46); rr!=(&w47)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #563: @46 = 18 */
  w46 = 18.;
  /* #564: @54 = 34 */
  w54 = 34.;
  /* #565: @57 = 1 */
  w57 = 1.;
  /* #566: @57 = (@57+@14) */
  w57 += w14;
  /* #567: @54 = (@54*@57) */
  w54 *= w57;
  /* #568: @46 = (@46+@54) */
  w46 += w54;
  /* #569: @54 = @23[@46] */
  for (rr=(&w54), cr=(&w46); rr!=(&w54)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #570: @54 = (@54-@47) */
  w54 -= w47;
  /* #571: @54 = (@24*@54) */
  w54  = (w24*w54);
  /* #572: @47 = (@47+@54) */
  w47 += w54;
  /* #573: @54 = tan(@47) */
  w54 = tan( w47 );
  /* #574: @54 = (@40*@54) */
  w54  = (w40*w54);
  /* #575: @27 = (@27+@54) */
  w27 += w54;
  /* #576: @27 = (@15*@27) */
  w27  = (w15*w27);
  /* #577: @31 = (@31-@27) */
  w31 -= w27;
  /* #578: @27 = 20 */
  w27 = 20.;
  /* #579: @54 = 34 */
  w54 = 34.;
  /* #580: @54 = (@54*@14) */
  w54 *= w14;
  /* #581: @27 = (@27+@54) */
  w27 += w54;
  /* #582: @54 = @23[@27] */
  for (rr=(&w54), cr=(&w27); rr!=(&w54)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #583: @27 = 20 */
  w27 = 20.;
  /* #584: @46 = 34 */
  w46 = 34.;
  /* #585: @57 = 1 */
  w57 = 1.;
  /* #586: @57 = (@57+@14) */
  w57 += w14;
  /* #587: @46 = (@46*@57) */
  w46 *= w57;
  /* #588: @27 = (@27+@46) */
  w27 += w46;
  /* #589: @46 = @23[@27] */
  for (rr=(&w46), cr=(&w27); rr!=(&w46)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #590: @46 = (@46-@54) */
  w46 -= w54;
  /* #591: @46 = (@24*@46) */
  w46  = (w24*w46);
  /* #592: @54 = (@54+@46) */
  w54 += w46;
  /* #593: @46 = 1 */
  w46 = 1.;
  /* #594: @45 = (@45+@17) */
  w45 += w17;
  /* #595: @27 = (@45/@17) */
  w27  = (w45/w17);
  /* #596: @46 = (@46-@27) */
  w46 -= w27;
  /* #597: @46 = (@29*@46) */
  w46  = (w29*w46);
  /* #598: @46 = (@28+@46) */
  w46  = (w28+w46);
  /* #599: @27 = (@36*@40) */
  w27  = (w36*w40);
  /* #600: @46 = (@46-@27) */
  w46 -= w27;
  /* #601: @32 = (@32-@22) */
  w32 -= w22;
  /* #602: @27 = (@37*@32) */
  w27  = (w37*w32);
  /* #603: @46 = (@46-@27) */
  w46 -= w27;
  /* #604: @27 = (@39*@40) */
  w27  = (w39*w40);
  /* #605: @27 = (@38+@27) */
  w27  = (w38+w27);
  /* #606: @57 = (@29*@41) */
  w57  = (w29*w41);
  /* #607: @57 = (@57*@45) */
  w57 *= w45;
  /* #608: @57 = (@57/@17) */
  w57 /= w17;
  /* #609: @27 = (@27-@57) */
  w27 -= w57;
  /* #610: @57 = (@39*@32) */
  w57  = (w39*w32);
  /* #611: @57 = (@42+@57) */
  w57  = (w42+w57);
  /* #612: @45 = 21 */
  w45 = 21.;
  /* #613: @58 = 34 */
  w58 = 34.;
  /* #614: @58 = (@58*@14) */
  w58 *= w14;
  /* #615: @45 = (@45+@58) */
  w45 += w58;
  /* #616: @58 = @23[@45] */
  for (rr=(&w58), cr=(&w45); rr!=(&w58)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #617: @45 = 21 */
  w45 = 21.;
  /* #618: @59 = 34 */
  w59 = 34.;
  /* #619: @60 = 1 */
  w60 = 1.;
  /* #620: @60 = (@60+@14) */
  w60 += w14;
  /* #621: @59 = (@59*@60) */
  w59 *= w60;
  /* #622: @45 = (@45+@59) */
  w45 += w59;
  /* #623: @59 = @23[@45] */
  for (rr=(&w59), cr=(&w45); rr!=(&w59)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #624: @59 = (@59-@58) */
  w59 -= w58;
  /* #625: @59 = (@24*@59) */
  w59  = (w24*w59);
  /* #626: @58 = (@58+@59) */
  w58 += w59;
  /* #627: @59 = 22 */
  w59 = 22.;
  /* #628: @45 = 34 */
  w45 = 34.;
  /* #629: @45 = (@45*@14) */
  w45 *= w14;
  /* #630: @59 = (@59+@45) */
  w59 += w45;
  /* #631: @45 = @23[@59] */
  for (rr=(&w45), cr=(&w59); rr!=(&w45)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #632: @59 = 22 */
  w59 = 22.;
  /* #633: @60 = 34 */
  w60 = 34.;
  /* #634: @61 = 1 */
  w61 = 1.;
  /* #635: @61 = (@61+@14) */
  w61 += w14;
  /* #636: @60 = (@60*@61) */
  w60 *= w61;
  /* #637: @59 = (@59+@60) */
  w59 += w60;
  /* #638: @60 = @23[@59] */
  for (rr=(&w60), cr=(&w59); rr!=(&w60)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #639: @60 = (@60-@45) */
  w60 -= w45;
  /* #640: @60 = (@24*@60) */
  w60  = (w24*w60);
  /* #641: @45 = (@45+@60) */
  w45 += w60;
  /* #642: @60 = 23 */
  w60 = 23.;
  /* #643: @59 = 34 */
  w59 = 34.;
  /* #644: @59 = (@59*@14) */
  w59 *= w14;
  /* #645: @60 = (@60+@59) */
  w60 += w59;
  /* #646: @59 = @23[@60] */
  for (rr=(&w59), cr=(&w60); rr!=(&w59)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #647: @60 = 23 */
  w60 = 23.;
  /* #648: @61 = 34 */
  w61 = 34.;
  /* #649: @62 = 1 */
  w62 = 1.;
  /* #650: @62 = (@62+@14) */
  w62 += w14;
  /* #651: @61 = (@61*@62) */
  w61 *= w62;
  /* #652: @60 = (@60+@61) */
  w60 += w61;
  /* #653: @61 = @23[@60] */
  for (rr=(&w61), cr=(&w60); rr!=(&w61)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #654: @61 = (@61-@59) */
  w61 -= w59;
  /* #655: @61 = (@24*@61) */
  w61  = (w24*w61);
  /* #656: @59 = (@59+@61) */
  w59 += w61;
  /* #657: @61 = 0 */
  w61 = 0.;
  /* #658: {@60, @62, @63} = wheel_rail_spatial_contact_motion(@1, @31, @47, @54, @46, @27, @57, @37, @44, @29, @58, @45, @59, @61, @48, @50) */
  arg1[0]=(&w01);
  arg1[1]=(&w31);
  arg1[2]=(&w47);
  arg1[3]=(&w54);
  arg1[4]=(&w46);
  arg1[5]=(&w27);
  arg1[6]=(&w57);
  arg1[7]=(&w37);
  arg1[8]=(&w44);
  arg1[9]=(&w29);
  arg1[10]=(&w58);
  arg1[11]=(&w45);
  arg1[12]=(&w59);
  arg1[13]=(&w61);
  arg1[14]=(&w48);
  arg1[15]=(&w50);
  res1[0]=(&w60);
  res1[1]=(&w62);
  res1[2]=(&w63);
  if (casadi_f4(arg1, res1, iw, w, 0)) return 1;
  /* #659: @9 = (@9+@60) */
  w09 += w60;
  /* #660: @1 = -1 */
  w01 = -1.;
  /* #661: @31 = 24 */
  w31 = 24.;
  /* #662: @47 = 34 */
  w47 = 34.;
  /* #663: @47 = (@47*@14) */
  w47 *= w14;
  /* #664: @31 = (@31+@47) */
  w31 += w47;
  /* #665: @47 = @23[@31] */
  for (rr=(&w47), cr=(&w31); rr!=(&w47)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #666: @31 = 24 */
  w31 = 24.;
  /* #667: @54 = 34 */
  w54 = 34.;
  /* #668: @46 = 1 */
  w46 = 1.;
  /* #669: @46 = (@46+@14) */
  w46 += w14;
  /* #670: @54 = (@54*@46) */
  w54 *= w46;
  /* #671: @31 = (@31+@54) */
  w31 += w54;
  /* #672: @54 = @23[@31] */
  for (rr=(&w54), cr=(&w31); rr!=(&w54)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #673: @54 = (@54-@47) */
  w54 -= w47;
  /* #674: @54 = (@24*@54) */
  w54  = (w24*w54);
  /* #675: @47 = (@47+@54) */
  w47 += w54;
  /* #676: @5 = (@5-@47) */
  w05 -= w47;
  /* #677: @5 = (@5-@25) */
  w05 -= w25;
  /* #678: @25 = 27 */
  w25 = 27.;
  /* #679: @47 = 34 */
  w47 = 34.;
  /* #680: @47 = (@47*@14) */
  w47 *= w14;
  /* #681: @25 = (@25+@47) */
  w25 += w47;
  /* #682: @47 = @23[@25] */
  for (rr=(&w47), cr=(&w25); rr!=(&w47)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #683: @25 = 27 */
  w25 = 27.;
  /* #684: @54 = 34 */
  w54 = 34.;
  /* #685: @31 = 1 */
  w31 = 1.;
  /* #686: @31 = (@31+@14) */
  w31 += w14;
  /* #687: @54 = (@54*@31) */
  w54 *= w31;
  /* #688: @25 = (@25+@54) */
  w25 += w54;
  /* #689: @54 = @23[@25] */
  for (rr=(&w54), cr=(&w25); rr!=(&w54)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #690: @54 = (@54-@47) */
  w54 -= w47;
  /* #691: @54 = (@24*@54) */
  w54  = (w24*w54);
  /* #692: @47 = (@47+@54) */
  w47 += w54;
  /* #693: @54 = (@47-@22) */
  w54  = (w47-w22);
  /* #694: @25 = 25 */
  w25 = 25.;
  /* #695: @31 = 34 */
  w31 = 34.;
  /* #696: @31 = (@31*@14) */
  w31 *= w14;
  /* #697: @25 = (@25+@31) */
  w25 += w31;
  /* #698: @31 = @23[@25] */
  for (rr=(&w31), cr=(&w25); rr!=(&w31)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #699: @25 = 25 */
  w25 = 25.;
  /* #700: @46 = 34 */
  w46 = 34.;
  /* #701: @27 = 1 */
  w27 = 1.;
  /* #702: @27 = (@27+@14) */
  w27 += w14;
  /* #703: @46 = (@46*@27) */
  w46 *= w27;
  /* #704: @25 = (@25+@46) */
  w25 += w46;
  /* #705: @46 = @23[@25] */
  for (rr=(&w46), cr=(&w25); rr!=(&w46)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #706: @46 = (@46-@31) */
  w46 -= w31;
  /* #707: @46 = (@24*@46) */
  w46  = (w24*w46);
  /* #708: @31 = (@31+@46) */
  w31 += w46;
  /* #709: @46 = (@17+@31) */
  w46  = (w17+w31);
  /* #710: @25 = 26 */
  w25 = 26.;
  /* #711: @27 = 34 */
  w27 = 34.;
  /* #712: @27 = (@27*@14) */
  w27 *= w14;
  /* #713: @25 = (@25+@27) */
  w25 += w27;
  /* #714: @27 = @23[@25] */
  for (rr=(&w27), cr=(&w25); rr!=(&w27)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #715: @25 = 26 */
  w25 = 26.;
  /* #716: @57 = 34 */
  w57 = 34.;
  /* #717: @58 = 1 */
  w58 = 1.;
  /* #718: @58 = (@58+@14) */
  w58 += w14;
  /* #719: @57 = (@57*@58) */
  w57 *= w58;
  /* #720: @25 = (@25+@57) */
  w25 += w57;
  /* #721: @57 = @23[@25] */
  for (rr=(&w57), cr=(&w25); rr!=(&w57)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #722: @57 = (@57-@27) */
  w57 -= w27;
  /* #723: @57 = (@24*@57) */
  w57  = (w24*w57);
  /* #724: @27 = (@27+@57) */
  w27 += w57;
  /* #725: @57 = tan(@27) */
  w57 = tan( w27 );
  /* #726: @57 = (@46*@57) */
  w57  = (w46*w57);
  /* #727: @54 = (@54+@57) */
  w54 += w57;
  /* #728: @15 = (@15*@54) */
  w15 *= w54;
  /* #729: @5 = (@5-@15) */
  w05 -= w15;
  /* #730: @15 = 28 */
  w15 = 28.;
  /* #731: @54 = 34 */
  w54 = 34.;
  /* #732: @54 = (@54*@14) */
  w54 *= w14;
  /* #733: @15 = (@15+@54) */
  w15 += w54;
  /* #734: @54 = @23[@15] */
  for (rr=(&w54), cr=(&w15); rr!=(&w54)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #735: @15 = 28 */
  w15 = 28.;
  /* #736: @57 = 34 */
  w57 = 34.;
  /* #737: @25 = 1 */
  w25 = 1.;
  /* #738: @25 = (@25+@14) */
  w25 += w14;
  /* #739: @57 = (@57*@25) */
  w57 *= w25;
  /* #740: @15 = (@15+@57) */
  w15 += w57;
  /* #741: @57 = @23[@15] */
  for (rr=(&w57), cr=(&w15); rr!=(&w57)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #742: @57 = (@57-@54) */
  w57 -= w54;
  /* #743: @57 = (@24*@57) */
  w57  = (w24*w57);
  /* #744: @54 = (@54+@57) */
  w54 += w57;
  /* #745: @57 = 1 */
  w57 = 1.;
  /* #746: @31 = (@31+@17) */
  w31 += w17;
  /* #747: @15 = (@31/@17) */
  w15  = (w31/w17);
  /* #748: @57 = (@57-@15) */
  w57 -= w15;
  /* #749: @57 = (@29*@57) */
  w57  = (w29*w57);
  /* #750: @28 = (@28+@57) */
  w28 += w57;
  /* #751: @36 = (@36*@46) */
  w36 *= w46;
  /* #752: @28 = (@28-@36) */
  w28 -= w36;
  /* #753: @47 = (@47-@22) */
  w47 -= w22;
  /* #754: @22 = (@37*@47) */
  w22  = (w37*w47);
  /* #755: @28 = (@28-@22) */
  w28 -= w22;
  /* #756: @22 = (@39*@46) */
  w22  = (w39*w46);
  /* #757: @38 = (@38+@22) */
  w38 += w22;
  /* #758: @41 = (@29*@41) */
  w41  = (w29*w41);
  /* #759: @41 = (@41*@31) */
  w41 *= w31;
  /* #760: @41 = (@41/@17) */
  w41 /= w17;
  /* #761: @38 = (@38-@41) */
  w38 -= w41;
  /* #762: @41 = (@39*@47) */
  w41  = (w39*w47);
  /* #763: @42 = (@42+@41) */
  w42 += w41;
  /* #764: @41 = 29 */
  w41 = 29.;
  /* #765: @31 = 34 */
  w31 = 34.;
  /* #766: @31 = (@31*@14) */
  w31 *= w14;
  /* #767: @41 = (@41+@31) */
  w41 += w31;
  /* #768: @31 = @23[@41] */
  for (rr=(&w31), cr=(&w41); rr!=(&w31)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #769: @41 = 29 */
  w41 = 29.;
  /* #770: @22 = 34 */
  w22 = 34.;
  /* #771: @36 = 1 */
  w36 = 1.;
  /* #772: @36 = (@36+@14) */
  w36 += w14;
  /* #773: @22 = (@22*@36) */
  w22 *= w36;
  /* #774: @41 = (@41+@22) */
  w41 += w22;
  /* #775: @22 = @23[@41] */
  for (rr=(&w22), cr=(&w41); rr!=(&w22)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #776: @22 = (@22-@31) */
  w22 -= w31;
  /* #777: @22 = (@24*@22) */
  w22  = (w24*w22);
  /* #778: @31 = (@31+@22) */
  w31 += w22;
  /* #779: @22 = 30 */
  w22 = 30.;
  /* #780: @41 = 34 */
  w41 = 34.;
  /* #781: @41 = (@41*@14) */
  w41 *= w14;
  /* #782: @22 = (@22+@41) */
  w22 += w41;
  /* #783: @41 = @23[@22] */
  for (rr=(&w41), cr=(&w22); rr!=(&w41)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #784: @22 = 30 */
  w22 = 30.;
  /* #785: @36 = 34 */
  w36 = 34.;
  /* #786: @57 = 1 */
  w57 = 1.;
  /* #787: @57 = (@57+@14) */
  w57 += w14;
  /* #788: @36 = (@36*@57) */
  w36 *= w57;
  /* #789: @22 = (@22+@36) */
  w22 += w36;
  /* #790: @36 = @23[@22] */
  for (rr=(&w36), cr=(&w22); rr!=(&w36)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #791: @36 = (@36-@41) */
  w36 -= w41;
  /* #792: @36 = (@24*@36) */
  w36  = (w24*w36);
  /* #793: @41 = (@41+@36) */
  w41 += w36;
  /* #794: @36 = 31 */
  w36 = 31.;
  /* #795: @22 = 34 */
  w22 = 34.;
  /* #796: @22 = (@22*@14) */
  w22 *= w14;
  /* #797: @36 = (@36+@22) */
  w36 += w22;
  /* #798: @22 = @23[@36] */
  for (rr=(&w22), cr=(&w36); rr!=(&w22)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #799: @36 = 31 */
  w36 = 31.;
  /* #800: @57 = 34 */
  w57 = 34.;
  /* #801: @15 = 1 */
  w15 = 1.;
  /* #802: @15 = (@15+@14) */
  w15 += w14;
  /* #803: @57 = (@57*@15) */
  w57 *= w15;
  /* #804: @36 = (@36+@57) */
  w36 += w57;
  /* #805: @57 = @23[@36] */
  for (rr=(&w57), cr=(&w36); rr!=(&w57)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #806: @57 = (@57-@22) */
  w57 -= w22;
  /* #807: @24 = (@24*@57) */
  w24 *= w57;
  /* #808: @22 = (@22+@24) */
  w22 += w24;
  /* #809: @24 = 0 */
  w24 = 0.;
  /* #810: {@57, @36, @15} = wheel_rail_spatial_contact_motion(@1, @5, @27, @54, @28, @38, @42, @37, @44, @29, @31, @41, @22, @24, @48, @50) */
  arg1[0]=(&w01);
  arg1[1]=(&w05);
  arg1[2]=(&w27);
  arg1[3]=(&w54);
  arg1[4]=(&w28);
  arg1[5]=(&w38);
  arg1[6]=(&w42);
  arg1[7]=(&w37);
  arg1[8]=(&w44);
  arg1[9]=(&w29);
  arg1[10]=(&w31);
  arg1[11]=(&w41);
  arg1[12]=(&w22);
  arg1[13]=(&w24);
  arg1[14]=(&w48);
  arg1[15]=(&w50);
  res1[0]=(&w57);
  res1[1]=(&w36);
  res1[2]=(&w15);
  if (casadi_f4(arg1, res1, iw, w, 0)) return 1;
  /* #811: @9 = (@9+@57) */
  w09 += w57;
  /* #812: @1 = (@52+@55) */
  w01  = (w52+w55);
  /* #813: @1 = (@1+@62) */
  w01 += w62;
  /* #814: @1 = (@1+@36) */
  w01 += w36;
  /* #815: @5 = (@53+@56) */
  w05  = (w53+w56);
  /* #816: @5 = (@5+@63) */
  w05 += w63;
  /* #817: @5 = (@5+@15) */
  w05 += w15;
  /* #818: @27 = @2[5] */
  w27 = wr02[5];
  /* #819: @54 = (@12*@27) */
  w54  = (w12*w27);
  /* #820: @5 = (@5-@54) */
  w05 -= w54;
  /* #821: @53 = (@53*@26) */
  w53 *= w26;
  /* #822: @56 = (@56*@33) */
  w56 *= w33;
  /* #823: @53 = (@53+@56) */
  w53 += w56;
  /* #824: @63 = (@63*@32) */
  w63 *= w32;
  /* #825: @53 = (@53+@63) */
  w53 += w63;
  /* #826: @15 = (@15*@47) */
  w15 *= w47;
  /* #827: @53 = (@53+@15) */
  w53 += w15;
  /* #828: @52 = (@52*@30) */
  w52 *= w30;
  /* #829: @53 = (@53+@52) */
  w53 += w52;
  /* #830: @55 = (@55*@34) */
  w55 *= w34;
  /* #831: @53 = (@53+@55) */
  w53 += w55;
  /* #832: @62 = (@62*@40) */
  w62 *= w40;
  /* #833: @53 = (@53+@62) */
  w53 += w62;
  /* #834: @36 = (@36*@46) */
  w36 *= w46;
  /* #835: @53 = (@53+@36) */
  w53 += w36;
  /* #836: @36 = @2[6] */
  w36 = wr02[6];
  /* #837: @37 = (@37*@36) */
  w37 *= w36;
  /* #838: @37 = (@37*@44) */
  w37 *= w44;
  /* #839: @53 = (@53+@37) */
  w53 += w37;
  /* #840: @46 = (@57*@46) */
  w46  = (w57*w46);
  /* #841: @40 = (@60*@40) */
  w40  = (w60*w40);
  /* #842: @34 = (@49*@34) */
  w34  = (w49*w34);
  /* #843: @30 = (@51*@30) */
  w30  = (w51*w30);
  /* #844: @34 = (@34+@30) */
  w34 += w30;
  /* #845: @40 = (@40+@34) */
  w40 += w34;
  /* #846: @46 = (@46+@40) */
  w46 += w40;
  /* #847: @46 = (-@46) */
  w46 = (- w46 );
  /* #848: @39 = (@39*@36) */
  w39 *= w36;
  /* #849: @39 = (@39*@44) */
  w39 *= w44;
  /* #850: @57 = (@57*@47) */
  w57 *= w47;
  /* #851: @60 = (@60*@32) */
  w60 *= w32;
  /* #852: @49 = (@49*@33) */
  w49 *= w33;
  /* #853: @51 = (@51*@26) */
  w51 *= w26;
  /* #854: @49 = (@49+@51) */
  w49 += w51;
  /* #855: @60 = (@60+@49) */
  w60 += w49;
  /* #856: @57 = (@57+@60) */
  w57 += w60;
  /* #857: @39 = (@39+@57) */
  w39 += w57;
  /* #858: @39 = (-@39) */
  w39 = (- w39 );
  /* #859: @57 = 1 */
  w57 = 1.;
  /* #860: @60 = 33 */
  w60 = 33.;
  /* #861: @49 = 34 */
  w49 = 34.;
  /* #862: @51 = 239 */
  w51 = 239.;
  /* #863: @26 = 0 */
  w26 = 0.;
  /* #864: @33 = @0[13] */
  w33 = wr00[13];
  /* #865: @32 = -0.012 */
  w32 = -1.2000000000000000e-02;
  /* #866: @32 = (@33-@32) */
  w32  = (w33-w32);
  /* #867: @47 = 0.0001 */
  w47 = 1.0000000000000000e-04;
  /* #868: @32 = (@32/@47) */
  w32 /= w47;
  /* #869: @47 = floor(@32) */
  w47 = floor( w32 );
  /* #870: @26 = fmax(@26,@47) */
  w26  = casadi_fmax(w26,w47);
  /* #871: @51 = fmin(@51,@26) */
  w51  = casadi_fmin(w51,w26);
  /* #872: @49 = (@49*@51) */
  w49 *= w51;
  /* #873: @60 = (@60+@49) */
  w60 += w49;
  /* #874: @49 = @23[@60] */
  for (rr=(&w49), cr=(&w60); rr!=(&w49)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #875: @32 = (@32-@51) */
  w32 -= w51;
  /* #876: @60 = 33 */
  w60 = 33.;
  /* #877: @26 = 34 */
  w26 = 34.;
  /* #878: @47 = 1 */
  w47 = 1.;
  /* #879: @47 = (@47+@51) */
  w47 += w51;
  /* #880: @26 = (@26*@47) */
  w26 *= w47;
  /* #881: @60 = (@60+@26) */
  w60 += w26;
  /* #882: @26 = @23[@60] */
  for (rr=(&w26), cr=(&w60); rr!=(&w26)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #883: @26 = (@26-@49) */
  w26 -= w49;
  /* #884: @26 = (@32*@26) */
  w26  = (w32*w26);
  /* #885: @49 = (@49+@26) */
  w49 += w26;
  /* #886: @26 = 34 */
  w26 = 34.;
  /* #887: @26 = (@26*@51) */
  w26 *= w51;
  /* #888: @60 = @23[@26] */
  for (rr=(&w60), cr=(&w26); rr!=(&w60)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #889: @26 = 34 */
  w26 = 34.;
  /* #890: @47 = 1 */
  w47 = 1.;
  /* #891: @47 = (@47+@51) */
  w47 += w51;
  /* #892: @26 = (@26*@47) */
  w26 *= w47;
  /* #893: @47 = @23[@26] */
  for (rr=(&w47), cr=(&w26); rr!=(&w47)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #894: @47 = (@47-@60) */
  w47 -= w60;
  /* #895: @47 = (@32*@47) */
  w47  = (w32*w47);
  /* #896: @60 = (@60+@47) */
  w60 += w47;
  /* #897: @60 = (@49-@60) */
  w60  = (w49-w60);
  /* #898: @47 = @0[14] */
  w47 = wr00[14];
  /* #899: @60 = (@60-@47) */
  w60 -= w47;
  /* #900: @26 = @0[15] */
  w26 = wr00[15];
  /* #901: @44 = 32 */
  w44 = 32.;
  /* #902: @40 = 34 */
  w40 = 34.;
  /* #903: @40 = (@40*@51) */
  w40 *= w51;
  /* #904: @44 = (@44+@40) */
  w44 += w40;
  /* #905: @40 = @23[@44] */
  for (rr=(&w40), cr=(&w44); rr!=(&w40)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #906: @44 = 32 */
  w44 = 32.;
  /* #907: @34 = 34 */
  w34 = 34.;
  /* #908: @30 = 1 */
  w30 = 1.;
  /* #909: @30 = (@30+@51) */
  w30 += w51;
  /* #910: @34 = (@34*@30) */
  w34 *= w30;
  /* #911: @44 = (@44+@34) */
  w44 += w34;
  /* #912: @34 = @23[@44] */
  for (rr=(&w34), cr=(&w44); rr!=(&w34)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #913: @34 = (@34-@40) */
  w34 -= w40;
  /* #914: @34 = (@32*@34) */
  w34  = (w32*w34);
  /* #915: @40 = (@40+@34) */
  w40 += w34;
  /* #916: @40 = (@26-@40) */
  w40  = (w26-w40);
  /* #917: @34 = 3 */
  w34 = 3.;
  /* #918: @44 = 34 */
  w44 = 34.;
  /* #919: @44 = (@44*@51) */
  w44 *= w51;
  /* #920: @34 = (@34+@44) */
  w34 += w44;
  /* #921: @44 = @23[@34] */
  for (rr=(&w44), cr=(&w34); rr!=(&w44)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #922: @34 = 3 */
  w34 = 3.;
  /* #923: @30 = 34 */
  w30 = 34.;
  /* #924: @37 = 1 */
  w37 = 1.;
  /* #925: @37 = (@37+@51) */
  w37 += w51;
  /* #926: @30 = (@30*@37) */
  w30 *= w37;
  /* #927: @34 = (@34+@30) */
  w34 += w30;
  /* #928: @30 = @23[@34] */
  for (rr=(&w30), cr=(&w34); rr!=(&w30)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #929: @30 = (@30-@44) */
  w30 -= w44;
  /* #930: @30 = (@32*@30) */
  w30  = (w32*w30);
  /* #931: @44 = (@44+@30) */
  w44 += w30;
  /* #932: @30 = (@44-@33) */
  w30  = (w44-w33);
  /* #933: @34 = 1 */
  w34 = 1.;
  /* #934: @37 = 34 */
  w37 = 34.;
  /* #935: @37 = (@37*@51) */
  w37 *= w51;
  /* #936: @34 = (@34+@37) */
  w34 += w37;
  /* #937: @37 = @23[@34] */
  for (rr=(&w37), cr=(&w34); rr!=(&w37)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #938: @34 = 1 */
  w34 = 1.;
  /* #939: @62 = 34 */
  w62 = 34.;
  /* #940: @55 = 1 */
  w55 = 1.;
  /* #941: @55 = (@55+@51) */
  w55 += w51;
  /* #942: @62 = (@62*@55) */
  w62 *= w55;
  /* #943: @34 = (@34+@62) */
  w34 += w62;
  /* #944: @62 = @23[@34] */
  for (rr=(&w62), cr=(&w34); rr!=(&w62)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #945: @62 = (@62-@37) */
  w62 -= w37;
  /* #946: @62 = (@32*@62) */
  w62  = (w32*w62);
  /* #947: @37 = (@37+@62) */
  w37 += w62;
  /* #948: @62 = (@37+@17) */
  w62  = (w37+w17);
  /* #949: @34 = 2 */
  w34 = 2.;
  /* #950: @55 = 34 */
  w55 = 34.;
  /* #951: @55 = (@55*@51) */
  w55 *= w51;
  /* #952: @34 = (@34+@55) */
  w34 += w55;
  /* #953: @55 = @23[@34] */
  for (rr=(&w55), cr=(&w34); rr!=(&w55)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #954: @34 = 2 */
  w34 = 2.;
  /* #955: @52 = 34 */
  w52 = 34.;
  /* #956: @15 = 1 */
  w15 = 1.;
  /* #957: @15 = (@15+@51) */
  w15 += w51;
  /* #958: @52 = (@52*@15) */
  w52 *= w15;
  /* #959: @34 = (@34+@52) */
  w34 += w52;
  /* #960: @52 = @23[@34] */
  for (rr=(&w52), cr=(&w34); rr!=(&w52)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #961: @52 = (@52-@55) */
  w52 -= w55;
  /* #962: @52 = (@32*@52) */
  w52  = (w32*w52);
  /* #963: @55 = (@55+@52) */
  w55 += w52;
  /* #964: @52 = tan(@55) */
  w52 = tan( w55 );
  /* #965: @52 = (@62*@52) */
  w52  = (w62*w52);
  /* #966: @30 = (@30-@52) */
  w30 -= w52;
  /* #967: @30 = (@40*@30) */
  w30  = (w40*w30);
  /* #968: @60 = (@60-@30) */
  w60 -= w30;
  /* #969: @30 = 4 */
  w30 = 4.;
  /* #970: @52 = 34 */
  w52 = 34.;
  /* #971: @52 = (@52*@51) */
  w52 *= w51;
  /* #972: @30 = (@30+@52) */
  w30 += w52;
  /* #973: @52 = @23[@30] */
  for (rr=(&w52), cr=(&w30); rr!=(&w52)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #974: @30 = 4 */
  w30 = 4.;
  /* #975: @34 = 34 */
  w34 = 34.;
  /* #976: @15 = 1 */
  w15 = 1.;
  /* #977: @15 = (@15+@51) */
  w15 += w51;
  /* #978: @34 = (@34*@15) */
  w34 *= w15;
  /* #979: @30 = (@30+@34) */
  w30 += w34;
  /* #980: @34 = @23[@30] */
  for (rr=(&w34), cr=(&w30); rr!=(&w34)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #981: @34 = (@34-@52) */
  w34 -= w52;
  /* #982: @34 = (@32*@34) */
  w34  = (w32*w34);
  /* #983: @52 = (@52+@34) */
  w52 += w34;
  /* #984: @34 = @35[12] */
  w34 = wr35[12];
  /* #985: @30 = 1 */
  w30 = 1.;
  /* #986: @15 = (@62/@17) */
  w15  = (w62/w17);
  /* #987: @30 = (@30-@15) */
  w30 -= w15;
  /* #988: @30 = (@29*@30) */
  w30  = (w29*w30);
  /* #989: @30 = (@34+@30) */
  w30  = (w34+w30);
  /* #990: @15 = @35[16] */
  w15 = wr35[16];
  /* #991: @37 = (@17+@37) */
  w37  = (w17+w37);
  /* #992: @63 = (@15*@37) */
  w63  = (w15*w37);
  /* #993: @30 = (@30-@63) */
  w30 -= w63;
  /* #994: @63 = @35[17] */
  w63 = wr35[17];
  /* #995: @44 = (@44-@33) */
  w44 -= w33;
  /* #996: @56 = (@63*@44) */
  w56  = (w63*w44);
  /* #997: @30 = (@30-@56) */
  w30 -= w56;
  /* #998: @56 = @35[13] */
  w56 = wr35[13];
  /* #999: @28 = @35[15] */
  w28 = wr35[15];
  /* #1000: @38 = (@28*@37) */
  w38  = (w28*w37);
  /* #1001: @38 = (@56+@38) */
  w38  = (w56+w38);
  /* #1002: @42 = @0[17] */
  w42 = wr00[17];
  /* #1003: @31 = (@29*@42) */
  w31  = (w29*w42);
  /* #1004: @31 = (@31*@62) */
  w31 *= w62;
  /* #1005: @31 = (@31/@17) */
  w31 /= w17;
  /* #1006: @38 = (@38-@31) */
  w38 -= w31;
  /* #1007: @31 = @35[14] */
  w31 = wr35[14];
  /* #1008: @62 = (@28*@44) */
  w62  = (w28*w44);
  /* #1009: @62 = (@31+@62) */
  w62  = (w31+w62);
  /* #1010: @43 = (@15+@43) */
  w43  = (w15+w43);
  /* #1011: @41 = 5 */
  w41 = 5.;
  /* #1012: @22 = 34 */
  w22 = 34.;
  /* #1013: @22 = (@22*@51) */
  w22 *= w51;
  /* #1014: @41 = (@41+@22) */
  w41 += w22;
  /* #1015: @22 = @23[@41] */
  for (rr=(&w22), cr=(&w41); rr!=(&w22)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #1016: @41 = 5 */
  w41 = 5.;
  /* #1017: @24 = 34 */
  w24 = 34.;
  /* #1018: @14 = 1 */
  w14 = 1.;
  /* #1019: @14 = (@14+@51) */
  w14 += w51;
  /* #1020: @24 = (@24*@14) */
  w24 *= w14;
  /* #1021: @41 = (@41+@24) */
  w41 += w24;
  /* #1022: @24 = @23[@41] */
  for (rr=(&w24), cr=(&w41); rr!=(&w24)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #1023: @24 = (@24-@22) */
  w24 -= w22;
  /* #1024: @24 = (@32*@24) */
  w24  = (w32*w24);
  /* #1025: @22 = (@22+@24) */
  w22 += w24;
  /* #1026: @24 = 6 */
  w24 = 6.;
  /* #1027: @41 = 34 */
  w41 = 34.;
  /* #1028: @41 = (@41*@51) */
  w41 *= w51;
  /* #1029: @24 = (@24+@41) */
  w24 += w41;
  /* #1030: @41 = @23[@24] */
  for (rr=(&w41), cr=(&w24); rr!=(&w41)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #1031: @24 = 6 */
  w24 = 6.;
  /* #1032: @14 = 34 */
  w14 = 34.;
  /* #1033: @25 = 1 */
  w25 = 1.;
  /* #1034: @25 = (@25+@51) */
  w25 += w51;
  /* #1035: @14 = (@14*@25) */
  w14 *= w25;
  /* #1036: @24 = (@24+@14) */
  w24 += w14;
  /* #1037: @14 = @23[@24] */
  for (rr=(&w14), cr=(&w24); rr!=(&w14)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #1038: @14 = (@14-@41) */
  w14 -= w41;
  /* #1039: @14 = (@32*@14) */
  w14  = (w32*w14);
  /* #1040: @41 = (@41+@14) */
  w41 += w14;
  /* #1041: @14 = 7 */
  w14 = 7.;
  /* #1042: @24 = 34 */
  w24 = 34.;
  /* #1043: @24 = (@24*@51) */
  w24 *= w51;
  /* #1044: @14 = (@14+@24) */
  w14 += w24;
  /* #1045: @24 = @23[@14] */
  for (rr=(&w24), cr=(&w14); rr!=(&w24)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #1046: @14 = 7 */
  w14 = 7.;
  /* #1047: @25 = 34 */
  w25 = 34.;
  /* #1048: @58 = 1 */
  w58 = 1.;
  /* #1049: @58 = (@58+@51) */
  w58 += w51;
  /* #1050: @25 = (@25*@58) */
  w25 *= w58;
  /* #1051: @14 = (@14+@25) */
  w14 += w25;
  /* #1052: @25 = @23[@14] */
  for (rr=(&w25), cr=(&w14); rr!=(&w25)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #1053: @25 = (@25-@24) */
  w25 -= w24;
  /* #1054: @25 = (@32*@25) */
  w25  = (w32*w25);
  /* #1055: @24 = (@24+@25) */
  w24 += w25;
  /* #1056: @25 = 0 */
  w25 = 0.;
  /* #1057: {@14, @58, @45} = wheel_rail_spatial_contact_motion(@57, @60, @55, @52, @30, @38, @62, @63, @43, @29, @22, @41, @24, @25, @48, @50) */
  arg1[0]=(&w57);
  arg1[1]=(&w60);
  arg1[2]=(&w55);
  arg1[3]=(&w52);
  arg1[4]=(&w30);
  arg1[5]=(&w38);
  arg1[6]=(&w62);
  arg1[7]=(&w63);
  arg1[8]=(&w43);
  arg1[9]=(&w29);
  arg1[10]=(&w22);
  arg1[11]=(&w41);
  arg1[12]=(&w24);
  arg1[13]=(&w25);
  arg1[14]=(&w48);
  arg1[15]=(&w50);
  res1[0]=(&w14);
  res1[1]=(&w58);
  res1[2]=(&w45);
  if (casadi_f4(arg1, res1, iw, w, 0)) return 1;
  /* #1058: @57 = 1 */
  w57 = 1.;
  /* #1059: @60 = 8 */
  w60 = 8.;
  /* #1060: @55 = 34 */
  w55 = 34.;
  /* #1061: @55 = (@55*@51) */
  w55 *= w51;
  /* #1062: @60 = (@60+@55) */
  w60 += w55;
  /* #1063: @55 = @23[@60] */
  for (rr=(&w55), cr=(&w60); rr!=(&w55)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #1064: @60 = 8 */
  w60 = 8.;
  /* #1065: @52 = 34 */
  w52 = 34.;
  /* #1066: @30 = 1 */
  w30 = 1.;
  /* #1067: @30 = (@30+@51) */
  w30 += w51;
  /* #1068: @52 = (@52*@30) */
  w52 *= w30;
  /* #1069: @60 = (@60+@52) */
  w60 += w52;
  /* #1070: @52 = @23[@60] */
  for (rr=(&w52), cr=(&w60); rr!=(&w52)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #1071: @52 = (@52-@55) */
  w52 -= w55;
  /* #1072: @52 = (@32*@52) */
  w52  = (w32*w52);
  /* #1073: @55 = (@55+@52) */
  w55 += w52;
  /* #1074: @49 = (@49-@55) */
  w49 -= w55;
  /* #1075: @49 = (@49-@47) */
  w49 -= w47;
  /* #1076: @55 = 11 */
  w55 = 11.;
  /* #1077: @52 = 34 */
  w52 = 34.;
  /* #1078: @52 = (@52*@51) */
  w52 *= w51;
  /* #1079: @55 = (@55+@52) */
  w55 += w52;
  /* #1080: @52 = @23[@55] */
  for (rr=(&w52), cr=(&w55); rr!=(&w52)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #1081: @55 = 11 */
  w55 = 11.;
  /* #1082: @60 = 34 */
  w60 = 34.;
  /* #1083: @30 = 1 */
  w30 = 1.;
  /* #1084: @30 = (@30+@51) */
  w30 += w51;
  /* #1085: @60 = (@60*@30) */
  w60 *= w30;
  /* #1086: @55 = (@55+@60) */
  w55 += w60;
  /* #1087: @60 = @23[@55] */
  for (rr=(&w60), cr=(&w55); rr!=(&w60)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #1088: @60 = (@60-@52) */
  w60 -= w52;
  /* #1089: @60 = (@32*@60) */
  w60  = (w32*w60);
  /* #1090: @52 = (@52+@60) */
  w52 += w60;
  /* #1091: @60 = (@52-@33) */
  w60  = (w52-w33);
  /* #1092: @55 = 9 */
  w55 = 9.;
  /* #1093: @30 = 34 */
  w30 = 34.;
  /* #1094: @30 = (@30*@51) */
  w30 *= w51;
  /* #1095: @55 = (@55+@30) */
  w55 += w30;
  /* #1096: @30 = @23[@55] */
  for (rr=(&w30), cr=(&w55); rr!=(&w30)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #1097: @55 = 9 */
  w55 = 9.;
  /* #1098: @38 = 34 */
  w38 = 34.;
  /* #1099: @62 = 1 */
  w62 = 1.;
  /* #1100: @62 = (@62+@51) */
  w62 += w51;
  /* #1101: @38 = (@38*@62) */
  w38 *= w62;
  /* #1102: @55 = (@55+@38) */
  w55 += w38;
  /* #1103: @38 = @23[@55] */
  for (rr=(&w38), cr=(&w55); rr!=(&w38)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #1104: @38 = (@38-@30) */
  w38 -= w30;
  /* #1105: @38 = (@32*@38) */
  w38  = (w32*w38);
  /* #1106: @30 = (@30+@38) */
  w30 += w38;
  /* #1107: @38 = (@30+@17) */
  w38  = (w30+w17);
  /* #1108: @55 = 10 */
  w55 = 10.;
  /* #1109: @62 = 34 */
  w62 = 34.;
  /* #1110: @62 = (@62*@51) */
  w62 *= w51;
  /* #1111: @55 = (@55+@62) */
  w55 += w62;
  /* #1112: @62 = @23[@55] */
  for (rr=(&w62), cr=(&w55); rr!=(&w62)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #1113: @55 = 10 */
  w55 = 10.;
  /* #1114: @22 = 34 */
  w22 = 34.;
  /* #1115: @41 = 1 */
  w41 = 1.;
  /* #1116: @41 = (@41+@51) */
  w41 += w51;
  /* #1117: @22 = (@22*@41) */
  w22 *= w41;
  /* #1118: @55 = (@55+@22) */
  w55 += w22;
  /* #1119: @22 = @23[@55] */
  for (rr=(&w22), cr=(&w55); rr!=(&w22)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #1120: @22 = (@22-@62) */
  w22 -= w62;
  /* #1121: @22 = (@32*@22) */
  w22  = (w32*w22);
  /* #1122: @62 = (@62+@22) */
  w62 += w22;
  /* #1123: @22 = tan(@62) */
  w22 = tan( w62 );
  /* #1124: @22 = (@38*@22) */
  w22  = (w38*w22);
  /* #1125: @60 = (@60-@22) */
  w60 -= w22;
  /* #1126: @40 = (@40*@60) */
  w40 *= w60;
  /* #1127: @49 = (@49-@40) */
  w49 -= w40;
  /* #1128: @40 = 12 */
  w40 = 12.;
  /* #1129: @60 = 34 */
  w60 = 34.;
  /* #1130: @60 = (@60*@51) */
  w60 *= w51;
  /* #1131: @40 = (@40+@60) */
  w40 += w60;
  /* #1132: @60 = @23[@40] */
  for (rr=(&w60), cr=(&w40); rr!=(&w60)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #1133: @40 = 12 */
  w40 = 12.;
  /* #1134: @22 = 34 */
  w22 = 34.;
  /* #1135: @55 = 1 */
  w55 = 1.;
  /* #1136: @55 = (@55+@51) */
  w55 += w51;
  /* #1137: @22 = (@22*@55) */
  w22 *= w55;
  /* #1138: @40 = (@40+@22) */
  w40 += w22;
  /* #1139: @22 = @23[@40] */
  for (rr=(&w22), cr=(&w40); rr!=(&w22)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #1140: @22 = (@22-@60) */
  w22 -= w60;
  /* #1141: @22 = (@32*@22) */
  w22  = (w32*w22);
  /* #1142: @60 = (@60+@22) */
  w60 += w22;
  /* #1143: @22 = 1 */
  w22 = 1.;
  /* #1144: @40 = (@38/@17) */
  w40  = (w38/w17);
  /* #1145: @22 = (@22-@40) */
  w22 -= w40;
  /* #1146: @22 = (@29*@22) */
  w22  = (w29*w22);
  /* #1147: @22 = (@34+@22) */
  w22  = (w34+w22);
  /* #1148: @30 = (@17+@30) */
  w30  = (w17+w30);
  /* #1149: @40 = (@15*@30) */
  w40  = (w15*w30);
  /* #1150: @22 = (@22-@40) */
  w22 -= w40;
  /* #1151: @52 = (@52-@33) */
  w52 -= w33;
  /* #1152: @40 = (@63*@52) */
  w40  = (w63*w52);
  /* #1153: @22 = (@22-@40) */
  w22 -= w40;
  /* #1154: @40 = (@28*@30) */
  w40  = (w28*w30);
  /* #1155: @40 = (@56+@40) */
  w40  = (w56+w40);
  /* #1156: @55 = (@29*@42) */
  w55  = (w29*w42);
  /* #1157: @55 = (@55*@38) */
  w55 *= w38;
  /* #1158: @55 = (@55/@17) */
  w55 /= w17;
  /* #1159: @40 = (@40-@55) */
  w40 -= w55;
  /* #1160: @55 = (@28*@52) */
  w55  = (w28*w52);
  /* #1161: @55 = (@31+@55) */
  w55  = (w31+w55);
  /* #1162: @38 = 13 */
  w38 = 13.;
  /* #1163: @41 = 34 */
  w41 = 34.;
  /* #1164: @41 = (@41*@51) */
  w41 *= w51;
  /* #1165: @38 = (@38+@41) */
  w38 += w41;
  /* #1166: @41 = @23[@38] */
  for (rr=(&w41), cr=(&w38); rr!=(&w41)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #1167: @38 = 13 */
  w38 = 13.;
  /* #1168: @24 = 34 */
  w24 = 34.;
  /* #1169: @25 = 1 */
  w25 = 1.;
  /* #1170: @25 = (@25+@51) */
  w25 += w51;
  /* #1171: @24 = (@24*@25) */
  w24 *= w25;
  /* #1172: @38 = (@38+@24) */
  w38 += w24;
  /* #1173: @24 = @23[@38] */
  for (rr=(&w24), cr=(&w38); rr!=(&w24)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #1174: @24 = (@24-@41) */
  w24 -= w41;
  /* #1175: @24 = (@32*@24) */
  w24  = (w32*w24);
  /* #1176: @41 = (@41+@24) */
  w41 += w24;
  /* #1177: @24 = 14 */
  w24 = 14.;
  /* #1178: @38 = 34 */
  w38 = 34.;
  /* #1179: @38 = (@38*@51) */
  w38 *= w51;
  /* #1180: @24 = (@24+@38) */
  w24 += w38;
  /* #1181: @38 = @23[@24] */
  for (rr=(&w38), cr=(&w24); rr!=(&w38)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #1182: @24 = 14 */
  w24 = 14.;
  /* #1183: @25 = 34 */
  w25 = 34.;
  /* #1184: @59 = 1 */
  w59 = 1.;
  /* #1185: @59 = (@59+@51) */
  w59 += w51;
  /* #1186: @25 = (@25*@59) */
  w25 *= w59;
  /* #1187: @24 = (@24+@25) */
  w24 += w25;
  /* #1188: @25 = @23[@24] */
  for (rr=(&w25), cr=(&w24); rr!=(&w25)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #1189: @25 = (@25-@38) */
  w25 -= w38;
  /* #1190: @25 = (@32*@25) */
  w25  = (w32*w25);
  /* #1191: @38 = (@38+@25) */
  w38 += w25;
  /* #1192: @25 = 15 */
  w25 = 15.;
  /* #1193: @24 = 34 */
  w24 = 34.;
  /* #1194: @24 = (@24*@51) */
  w24 *= w51;
  /* #1195: @25 = (@25+@24) */
  w25 += w24;
  /* #1196: @24 = @23[@25] */
  for (rr=(&w24), cr=(&w25); rr!=(&w24)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #1197: @25 = 15 */
  w25 = 15.;
  /* #1198: @59 = 34 */
  w59 = 34.;
  /* #1199: @61 = 1 */
  w61 = 1.;
  /* #1200: @61 = (@61+@51) */
  w61 += w51;
  /* #1201: @59 = (@59*@61) */
  w59 *= w61;
  /* #1202: @25 = (@25+@59) */
  w25 += w59;
  /* #1203: @59 = @23[@25] */
  for (rr=(&w59), cr=(&w25); rr!=(&w59)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #1204: @59 = (@59-@24) */
  w59 -= w24;
  /* #1205: @59 = (@32*@59) */
  w59  = (w32*w59);
  /* #1206: @24 = (@24+@59) */
  w24 += w59;
  /* #1207: @59 = 0 */
  w59 = 0.;
  /* #1208: {@25, @61, @64} = wheel_rail_spatial_contact_motion(@57, @49, @62, @60, @22, @40, @55, @63, @43, @29, @41, @38, @24, @59, @48, @50) */
  arg1[0]=(&w57);
  arg1[1]=(&w49);
  arg1[2]=(&w62);
  arg1[3]=(&w60);
  arg1[4]=(&w22);
  arg1[5]=(&w40);
  arg1[6]=(&w55);
  arg1[7]=(&w63);
  arg1[8]=(&w43);
  arg1[9]=(&w29);
  arg1[10]=(&w41);
  arg1[11]=(&w38);
  arg1[12]=(&w24);
  arg1[13]=(&w59);
  arg1[14]=(&w48);
  arg1[15]=(&w50);
  res1[0]=(&w25);
  res1[1]=(&w61);
  res1[2]=(&w64);
  if (casadi_f4(arg1, res1, iw, w, 0)) return 1;
  /* #1209: @57 = (@14+@25) */
  w57  = (w14+w25);
  /* #1210: @49 = -1 */
  w49 = -1.;
  /* #1211: @62 = 33 */
  w62 = 33.;
  /* #1212: @60 = 34 */
  w60 = 34.;
  /* #1213: @60 = (@60*@51) */
  w60 *= w51;
  /* #1214: @62 = (@62+@60) */
  w62 += w60;
  /* #1215: @60 = @23[@62] */
  for (rr=(&w60), cr=(&w62); rr!=(&w60)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #1216: @62 = 33 */
  w62 = 33.;
  /* #1217: @22 = 34 */
  w22 = 34.;
  /* #1218: @40 = 1 */
  w40 = 1.;
  /* #1219: @40 = (@40+@51) */
  w40 += w51;
  /* #1220: @22 = (@22*@40) */
  w22 *= w40;
  /* #1221: @62 = (@62+@22) */
  w62 += w22;
  /* #1222: @22 = @23[@62] */
  for (rr=(&w22), cr=(&w62); rr!=(&w22)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #1223: @22 = (@22-@60) */
  w22 -= w60;
  /* #1224: @22 = (@32*@22) */
  w22  = (w32*w22);
  /* #1225: @60 = (@60+@22) */
  w60 += w22;
  /* #1226: @22 = 16 */
  w22 = 16.;
  /* #1227: @62 = 34 */
  w62 = 34.;
  /* #1228: @62 = (@62*@51) */
  w62 *= w51;
  /* #1229: @22 = (@22+@62) */
  w22 += w62;
  /* #1230: @62 = @23[@22] */
  for (rr=(&w62), cr=(&w22); rr!=(&w62)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #1231: @22 = 16 */
  w22 = 16.;
  /* #1232: @40 = 34 */
  w40 = 34.;
  /* #1233: @55 = 1 */
  w55 = 1.;
  /* #1234: @55 = (@55+@51) */
  w55 += w51;
  /* #1235: @40 = (@40*@55) */
  w40 *= w55;
  /* #1236: @22 = (@22+@40) */
  w22 += w40;
  /* #1237: @40 = @23[@22] */
  for (rr=(&w40), cr=(&w22); rr!=(&w40)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #1238: @40 = (@40-@62) */
  w40 -= w62;
  /* #1239: @40 = (@32*@40) */
  w40  = (w32*w40);
  /* #1240: @62 = (@62+@40) */
  w62 += w40;
  /* #1241: @62 = (@60-@62) */
  w62  = (w60-w62);
  /* #1242: @62 = (@62-@47) */
  w62 -= w47;
  /* #1243: @40 = 32 */
  w40 = 32.;
  /* #1244: @22 = 34 */
  w22 = 34.;
  /* #1245: @22 = (@22*@51) */
  w22 *= w51;
  /* #1246: @40 = (@40+@22) */
  w40 += w22;
  /* #1247: @22 = @23[@40] */
  for (rr=(&w22), cr=(&w40); rr!=(&w22)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #1248: @40 = 32 */
  w40 = 32.;
  /* #1249: @55 = 34 */
  w55 = 34.;
  /* #1250: @41 = 1 */
  w41 = 1.;
  /* #1251: @41 = (@41+@51) */
  w41 += w51;
  /* #1252: @55 = (@55*@41) */
  w55 *= w41;
  /* #1253: @40 = (@40+@55) */
  w40 += w55;
  /* #1254: @55 = @23[@40] */
  for (rr=(&w55), cr=(&w40); rr!=(&w55)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #1255: @55 = (@55-@22) */
  w55 -= w22;
  /* #1256: @55 = (@32*@55) */
  w55  = (w32*w55);
  /* #1257: @22 = (@22+@55) */
  w22 += w55;
  /* #1258: @26 = (@26-@22) */
  w26 -= w22;
  /* #1259: @22 = 19 */
  w22 = 19.;
  /* #1260: @55 = 34 */
  w55 = 34.;
  /* #1261: @55 = (@55*@51) */
  w55 *= w51;
  /* #1262: @22 = (@22+@55) */
  w22 += w55;
  /* #1263: @55 = @23[@22] */
  for (rr=(&w55), cr=(&w22); rr!=(&w55)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #1264: @22 = 19 */
  w22 = 19.;
  /* #1265: @40 = 34 */
  w40 = 34.;
  /* #1266: @41 = 1 */
  w41 = 1.;
  /* #1267: @41 = (@41+@51) */
  w41 += w51;
  /* #1268: @40 = (@40*@41) */
  w40 *= w41;
  /* #1269: @22 = (@22+@40) */
  w22 += w40;
  /* #1270: @40 = @23[@22] */
  for (rr=(&w40), cr=(&w22); rr!=(&w40)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #1271: @40 = (@40-@55) */
  w40 -= w55;
  /* #1272: @40 = (@32*@40) */
  w40  = (w32*w40);
  /* #1273: @55 = (@55+@40) */
  w55 += w40;
  /* #1274: @40 = (@55-@33) */
  w40  = (w55-w33);
  /* #1275: @22 = 17 */
  w22 = 17.;
  /* #1276: @41 = 34 */
  w41 = 34.;
  /* #1277: @41 = (@41*@51) */
  w41 *= w51;
  /* #1278: @22 = (@22+@41) */
  w22 += w41;
  /* #1279: @41 = @23[@22] */
  for (rr=(&w41), cr=(&w22); rr!=(&w41)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #1280: @22 = 17 */
  w22 = 17.;
  /* #1281: @38 = 34 */
  w38 = 34.;
  /* #1282: @24 = 1 */
  w24 = 1.;
  /* #1283: @24 = (@24+@51) */
  w24 += w51;
  /* #1284: @38 = (@38*@24) */
  w38 *= w24;
  /* #1285: @22 = (@22+@38) */
  w22 += w38;
  /* #1286: @38 = @23[@22] */
  for (rr=(&w38), cr=(&w22); rr!=(&w38)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #1287: @38 = (@38-@41) */
  w38 -= w41;
  /* #1288: @38 = (@32*@38) */
  w38  = (w32*w38);
  /* #1289: @41 = (@41+@38) */
  w41 += w38;
  /* #1290: @38 = (@17+@41) */
  w38  = (w17+w41);
  /* #1291: @22 = 18 */
  w22 = 18.;
  /* #1292: @24 = 34 */
  w24 = 34.;
  /* #1293: @24 = (@24*@51) */
  w24 *= w51;
  /* #1294: @22 = (@22+@24) */
  w22 += w24;
  /* #1295: @24 = @23[@22] */
  for (rr=(&w24), cr=(&w22); rr!=(&w24)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #1296: @22 = 18 */
  w22 = 18.;
  /* #1297: @59 = 34 */
  w59 = 34.;
  /* #1298: @65 = 1 */
  w65 = 1.;
  /* #1299: @65 = (@65+@51) */
  w65 += w51;
  /* #1300: @59 = (@59*@65) */
  w59 *= w65;
  /* #1301: @22 = (@22+@59) */
  w22 += w59;
  /* #1302: @59 = @23[@22] */
  for (rr=(&w59), cr=(&w22); rr!=(&w59)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #1303: @59 = (@59-@24) */
  w59 -= w24;
  /* #1304: @59 = (@32*@59) */
  w59  = (w32*w59);
  /* #1305: @24 = (@24+@59) */
  w24 += w59;
  /* #1306: @59 = tan(@24) */
  w59 = tan( w24 );
  /* #1307: @59 = (@38*@59) */
  w59  = (w38*w59);
  /* #1308: @40 = (@40+@59) */
  w40 += w59;
  /* #1309: @40 = (@26*@40) */
  w40  = (w26*w40);
  /* #1310: @62 = (@62-@40) */
  w62 -= w40;
  /* #1311: @40 = 20 */
  w40 = 20.;
  /* #1312: @59 = 34 */
  w59 = 34.;
  /* #1313: @59 = (@59*@51) */
  w59 *= w51;
  /* #1314: @40 = (@40+@59) */
  w40 += w59;
  /* #1315: @59 = @23[@40] */
  for (rr=(&w59), cr=(&w40); rr!=(&w59)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #1316: @40 = 20 */
  w40 = 20.;
  /* #1317: @22 = 34 */
  w22 = 34.;
  /* #1318: @65 = 1 */
  w65 = 1.;
  /* #1319: @65 = (@65+@51) */
  w65 += w51;
  /* #1320: @22 = (@22*@65) */
  w22 *= w65;
  /* #1321: @40 = (@40+@22) */
  w40 += w22;
  /* #1322: @22 = @23[@40] */
  for (rr=(&w22), cr=(&w40); rr!=(&w22)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #1323: @22 = (@22-@59) */
  w22 -= w59;
  /* #1324: @22 = (@32*@22) */
  w22  = (w32*w22);
  /* #1325: @59 = (@59+@22) */
  w59 += w22;
  /* #1326: @22 = 1 */
  w22 = 1.;
  /* #1327: @41 = (@41+@17) */
  w41 += w17;
  /* #1328: @40 = (@41/@17) */
  w40  = (w41/w17);
  /* #1329: @22 = (@22-@40) */
  w22 -= w40;
  /* #1330: @22 = (@29*@22) */
  w22  = (w29*w22);
  /* #1331: @22 = (@34+@22) */
  w22  = (w34+w22);
  /* #1332: @40 = (@15*@38) */
  w40  = (w15*w38);
  /* #1333: @22 = (@22-@40) */
  w22 -= w40;
  /* #1334: @55 = (@55-@33) */
  w55 -= w33;
  /* #1335: @40 = (@63*@55) */
  w40  = (w63*w55);
  /* #1336: @22 = (@22-@40) */
  w22 -= w40;
  /* #1337: @40 = (@28*@38) */
  w40  = (w28*w38);
  /* #1338: @40 = (@56+@40) */
  w40  = (w56+w40);
  /* #1339: @65 = (@29*@42) */
  w65  = (w29*w42);
  /* #1340: @65 = (@65*@41) */
  w65 *= w41;
  /* #1341: @65 = (@65/@17) */
  w65 /= w17;
  /* #1342: @40 = (@40-@65) */
  w40 -= w65;
  /* #1343: @65 = (@28*@55) */
  w65  = (w28*w55);
  /* #1344: @65 = (@31+@65) */
  w65  = (w31+w65);
  /* #1345: @41 = 21 */
  w41 = 21.;
  /* #1346: @66 = 34 */
  w66 = 34.;
  /* #1347: @66 = (@66*@51) */
  w66 *= w51;
  /* #1348: @41 = (@41+@66) */
  w41 += w66;
  /* #1349: @66 = @23[@41] */
  for (rr=(&w66), cr=(&w41); rr!=(&w66)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #1350: @41 = 21 */
  w41 = 21.;
  /* #1351: @67 = 34 */
  w67 = 34.;
  /* #1352: @68 = 1 */
  w68 = 1.;
  /* #1353: @68 = (@68+@51) */
  w68 += w51;
  /* #1354: @67 = (@67*@68) */
  w67 *= w68;
  /* #1355: @41 = (@41+@67) */
  w41 += w67;
  /* #1356: @67 = @23[@41] */
  for (rr=(&w67), cr=(&w41); rr!=(&w67)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #1357: @67 = (@67-@66) */
  w67 -= w66;
  /* #1358: @67 = (@32*@67) */
  w67  = (w32*w67);
  /* #1359: @66 = (@66+@67) */
  w66 += w67;
  /* #1360: @67 = 22 */
  w67 = 22.;
  /* #1361: @41 = 34 */
  w41 = 34.;
  /* #1362: @41 = (@41*@51) */
  w41 *= w51;
  /* #1363: @67 = (@67+@41) */
  w67 += w41;
  /* #1364: @41 = @23[@67] */
  for (rr=(&w41), cr=(&w67); rr!=(&w41)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #1365: @67 = 22 */
  w67 = 22.;
  /* #1366: @68 = 34 */
  w68 = 34.;
  /* #1367: @69 = 1 */
  w69 = 1.;
  /* #1368: @69 = (@69+@51) */
  w69 += w51;
  /* #1369: @68 = (@68*@69) */
  w68 *= w69;
  /* #1370: @67 = (@67+@68) */
  w67 += w68;
  /* #1371: @68 = @23[@67] */
  for (rr=(&w68), cr=(&w67); rr!=(&w68)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #1372: @68 = (@68-@41) */
  w68 -= w41;
  /* #1373: @68 = (@32*@68) */
  w68  = (w32*w68);
  /* #1374: @41 = (@41+@68) */
  w41 += w68;
  /* #1375: @68 = 23 */
  w68 = 23.;
  /* #1376: @67 = 34 */
  w67 = 34.;
  /* #1377: @67 = (@67*@51) */
  w67 *= w51;
  /* #1378: @68 = (@68+@67) */
  w68 += w67;
  /* #1379: @67 = @23[@68] */
  for (rr=(&w67), cr=(&w68); rr!=(&w67)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #1380: @68 = 23 */
  w68 = 23.;
  /* #1381: @69 = 34 */
  w69 = 34.;
  /* #1382: @70 = 1 */
  w70 = 1.;
  /* #1383: @70 = (@70+@51) */
  w70 += w51;
  /* #1384: @69 = (@69*@70) */
  w69 *= w70;
  /* #1385: @68 = (@68+@69) */
  w68 += w69;
  /* #1386: @69 = @23[@68] */
  for (rr=(&w69), cr=(&w68); rr!=(&w69)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #1387: @69 = (@69-@67) */
  w69 -= w67;
  /* #1388: @69 = (@32*@69) */
  w69  = (w32*w69);
  /* #1389: @67 = (@67+@69) */
  w67 += w69;
  /* #1390: @69 = 0 */
  w69 = 0.;
  /* #1391: {@68, @70, @71} = wheel_rail_spatial_contact_motion(@49, @62, @24, @59, @22, @40, @65, @63, @43, @29, @66, @41, @67, @69, @48, @50) */
  arg1[0]=(&w49);
  arg1[1]=(&w62);
  arg1[2]=(&w24);
  arg1[3]=(&w59);
  arg1[4]=(&w22);
  arg1[5]=(&w40);
  arg1[6]=(&w65);
  arg1[7]=(&w63);
  arg1[8]=(&w43);
  arg1[9]=(&w29);
  arg1[10]=(&w66);
  arg1[11]=(&w41);
  arg1[12]=(&w67);
  arg1[13]=(&w69);
  arg1[14]=(&w48);
  arg1[15]=(&w50);
  res1[0]=(&w68);
  res1[1]=(&w70);
  res1[2]=(&w71);
  if (casadi_f4(arg1, res1, iw, w, 0)) return 1;
  /* #1392: @57 = (@57+@68) */
  w57 += w68;
  /* #1393: @49 = -1 */
  w49 = -1.;
  /* #1394: @62 = 24 */
  w62 = 24.;
  /* #1395: @24 = 34 */
  w24 = 34.;
  /* #1396: @24 = (@24*@51) */
  w24 *= w51;
  /* #1397: @62 = (@62+@24) */
  w62 += w24;
  /* #1398: @24 = @23[@62] */
  for (rr=(&w24), cr=(&w62); rr!=(&w24)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #1399: @62 = 24 */
  w62 = 24.;
  /* #1400: @59 = 34 */
  w59 = 34.;
  /* #1401: @22 = 1 */
  w22 = 1.;
  /* #1402: @22 = (@22+@51) */
  w22 += w51;
  /* #1403: @59 = (@59*@22) */
  w59 *= w22;
  /* #1404: @62 = (@62+@59) */
  w62 += w59;
  /* #1405: @59 = @23[@62] */
  for (rr=(&w59), cr=(&w62); rr!=(&w59)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #1406: @59 = (@59-@24) */
  w59 -= w24;
  /* #1407: @59 = (@32*@59) */
  w59  = (w32*w59);
  /* #1408: @24 = (@24+@59) */
  w24 += w59;
  /* #1409: @60 = (@60-@24) */
  w60 -= w24;
  /* #1410: @60 = (@60-@47) */
  w60 -= w47;
  /* #1411: @47 = 27 */
  w47 = 27.;
  /* #1412: @24 = 34 */
  w24 = 34.;
  /* #1413: @24 = (@24*@51) */
  w24 *= w51;
  /* #1414: @47 = (@47+@24) */
  w47 += w24;
  /* #1415: @24 = @23[@47] */
  for (rr=(&w24), cr=(&w47); rr!=(&w24)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #1416: @47 = 27 */
  w47 = 27.;
  /* #1417: @59 = 34 */
  w59 = 34.;
  /* #1418: @62 = 1 */
  w62 = 1.;
  /* #1419: @62 = (@62+@51) */
  w62 += w51;
  /* #1420: @59 = (@59*@62) */
  w59 *= w62;
  /* #1421: @47 = (@47+@59) */
  w47 += w59;
  /* #1422: @59 = @23[@47] */
  for (rr=(&w59), cr=(&w47); rr!=(&w59)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #1423: @59 = (@59-@24) */
  w59 -= w24;
  /* #1424: @59 = (@32*@59) */
  w59  = (w32*w59);
  /* #1425: @24 = (@24+@59) */
  w24 += w59;
  /* #1426: @59 = (@24-@33) */
  w59  = (w24-w33);
  /* #1427: @47 = 25 */
  w47 = 25.;
  /* #1428: @62 = 34 */
  w62 = 34.;
  /* #1429: @62 = (@62*@51) */
  w62 *= w51;
  /* #1430: @47 = (@47+@62) */
  w47 += w62;
  /* #1431: @62 = @23[@47] */
  for (rr=(&w62), cr=(&w47); rr!=(&w62)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #1432: @47 = 25 */
  w47 = 25.;
  /* #1433: @22 = 34 */
  w22 = 34.;
  /* #1434: @40 = 1 */
  w40 = 1.;
  /* #1435: @40 = (@40+@51) */
  w40 += w51;
  /* #1436: @22 = (@22*@40) */
  w22 *= w40;
  /* #1437: @47 = (@47+@22) */
  w47 += w22;
  /* #1438: @22 = @23[@47] */
  for (rr=(&w22), cr=(&w47); rr!=(&w22)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #1439: @22 = (@22-@62) */
  w22 -= w62;
  /* #1440: @22 = (@32*@22) */
  w22  = (w32*w22);
  /* #1441: @62 = (@62+@22) */
  w62 += w22;
  /* #1442: @22 = (@17+@62) */
  w22  = (w17+w62);
  /* #1443: @47 = 26 */
  w47 = 26.;
  /* #1444: @40 = 34 */
  w40 = 34.;
  /* #1445: @40 = (@40*@51) */
  w40 *= w51;
  /* #1446: @47 = (@47+@40) */
  w47 += w40;
  /* #1447: @40 = @23[@47] */
  for (rr=(&w40), cr=(&w47); rr!=(&w40)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #1448: @47 = 26 */
  w47 = 26.;
  /* #1449: @65 = 34 */
  w65 = 34.;
  /* #1450: @66 = 1 */
  w66 = 1.;
  /* #1451: @66 = (@66+@51) */
  w66 += w51;
  /* #1452: @65 = (@65*@66) */
  w65 *= w66;
  /* #1453: @47 = (@47+@65) */
  w47 += w65;
  /* #1454: @65 = @23[@47] */
  for (rr=(&w65), cr=(&w47); rr!=(&w65)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #1455: @65 = (@65-@40) */
  w65 -= w40;
  /* #1456: @65 = (@32*@65) */
  w65  = (w32*w65);
  /* #1457: @40 = (@40+@65) */
  w40 += w65;
  /* #1458: @65 = tan(@40) */
  w65 = tan( w40 );
  /* #1459: @65 = (@22*@65) */
  w65  = (w22*w65);
  /* #1460: @59 = (@59+@65) */
  w59 += w65;
  /* #1461: @26 = (@26*@59) */
  w26 *= w59;
  /* #1462: @60 = (@60-@26) */
  w60 -= w26;
  /* #1463: @26 = 28 */
  w26 = 28.;
  /* #1464: @59 = 34 */
  w59 = 34.;
  /* #1465: @59 = (@59*@51) */
  w59 *= w51;
  /* #1466: @26 = (@26+@59) */
  w26 += w59;
  /* #1467: @59 = @23[@26] */
  for (rr=(&w59), cr=(&w26); rr!=(&w59)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #1468: @26 = 28 */
  w26 = 28.;
  /* #1469: @65 = 34 */
  w65 = 34.;
  /* #1470: @47 = 1 */
  w47 = 1.;
  /* #1471: @47 = (@47+@51) */
  w47 += w51;
  /* #1472: @65 = (@65*@47) */
  w65 *= w47;
  /* #1473: @26 = (@26+@65) */
  w26 += w65;
  /* #1474: @65 = @23[@26] */
  for (rr=(&w65), cr=(&w26); rr!=(&w65)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #1475: @65 = (@65-@59) */
  w65 -= w59;
  /* #1476: @65 = (@32*@65) */
  w65  = (w32*w65);
  /* #1477: @59 = (@59+@65) */
  w59 += w65;
  /* #1478: @65 = 1 */
  w65 = 1.;
  /* #1479: @62 = (@62+@17) */
  w62 += w17;
  /* #1480: @26 = (@62/@17) */
  w26  = (w62/w17);
  /* #1481: @65 = (@65-@26) */
  w65 -= w26;
  /* #1482: @65 = (@29*@65) */
  w65  = (w29*w65);
  /* #1483: @34 = (@34+@65) */
  w34 += w65;
  /* #1484: @15 = (@15*@22) */
  w15 *= w22;
  /* #1485: @34 = (@34-@15) */
  w34 -= w15;
  /* #1486: @24 = (@24-@33) */
  w24 -= w33;
  /* #1487: @33 = (@63*@24) */
  w33  = (w63*w24);
  /* #1488: @34 = (@34-@33) */
  w34 -= w33;
  /* #1489: @33 = (@28*@22) */
  w33  = (w28*w22);
  /* #1490: @56 = (@56+@33) */
  w56 += w33;
  /* #1491: @42 = (@29*@42) */
  w42  = (w29*w42);
  /* #1492: @42 = (@42*@62) */
  w42 *= w62;
  /* #1493: @42 = (@42/@17) */
  w42 /= w17;
  /* #1494: @56 = (@56-@42) */
  w56 -= w42;
  /* #1495: @42 = (@28*@24) */
  w42  = (w28*w24);
  /* #1496: @31 = (@31+@42) */
  w31 += w42;
  /* #1497: @42 = 29 */
  w42 = 29.;
  /* #1498: @62 = 34 */
  w62 = 34.;
  /* #1499: @62 = (@62*@51) */
  w62 *= w51;
  /* #1500: @42 = (@42+@62) */
  w42 += w62;
  /* #1501: @62 = @23[@42] */
  for (rr=(&w62), cr=(&w42); rr!=(&w62)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #1502: @42 = 29 */
  w42 = 29.;
  /* #1503: @33 = 34 */
  w33 = 34.;
  /* #1504: @15 = 1 */
  w15 = 1.;
  /* #1505: @15 = (@15+@51) */
  w15 += w51;
  /* #1506: @33 = (@33*@15) */
  w33 *= w15;
  /* #1507: @42 = (@42+@33) */
  w42 += w33;
  /* #1508: @33 = @23[@42] */
  for (rr=(&w33), cr=(&w42); rr!=(&w33)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #1509: @33 = (@33-@62) */
  w33 -= w62;
  /* #1510: @33 = (@32*@33) */
  w33  = (w32*w33);
  /* #1511: @62 = (@62+@33) */
  w62 += w33;
  /* #1512: @33 = 30 */
  w33 = 30.;
  /* #1513: @42 = 34 */
  w42 = 34.;
  /* #1514: @42 = (@42*@51) */
  w42 *= w51;
  /* #1515: @33 = (@33+@42) */
  w33 += w42;
  /* #1516: @42 = @23[@33] */
  for (rr=(&w42), cr=(&w33); rr!=(&w42)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #1517: @33 = 30 */
  w33 = 30.;
  /* #1518: @15 = 34 */
  w15 = 34.;
  /* #1519: @65 = 1 */
  w65 = 1.;
  /* #1520: @65 = (@65+@51) */
  w65 += w51;
  /* #1521: @15 = (@15*@65) */
  w15 *= w65;
  /* #1522: @33 = (@33+@15) */
  w33 += w15;
  /* #1523: @15 = @23[@33] */
  for (rr=(&w15), cr=(&w33); rr!=(&w15)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #1524: @15 = (@15-@42) */
  w15 -= w42;
  /* #1525: @15 = (@32*@15) */
  w15  = (w32*w15);
  /* #1526: @42 = (@42+@15) */
  w42 += w15;
  /* #1527: @15 = 31 */
  w15 = 31.;
  /* #1528: @33 = 34 */
  w33 = 34.;
  /* #1529: @33 = (@33*@51) */
  w33 *= w51;
  /* #1530: @15 = (@15+@33) */
  w15 += w33;
  /* #1531: @33 = @23[@15] */
  for (rr=(&w33), cr=(&w15); rr!=(&w33)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #1532: @15 = 31 */
  w15 = 31.;
  /* #1533: @65 = 34 */
  w65 = 34.;
  /* #1534: @26 = 1 */
  w26 = 1.;
  /* #1535: @26 = (@26+@51) */
  w26 += w51;
  /* #1536: @65 = (@65*@26) */
  w65 *= w26;
  /* #1537: @15 = (@15+@65) */
  w15 += w65;
  /* #1538: @65 = @23[@15] */
  for (rr=(&w65), cr=(&w15); rr!=(&w65)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr23[i] : casadi_nan; }
  /* #1539: @65 = (@65-@33) */
  w65 -= w33;
  /* #1540: @32 = (@32*@65) */
  w32 *= w65;
  /* #1541: @33 = (@33+@32) */
  w33 += w32;
  /* #1542: @32 = 0 */
  w32 = 0.;
  /* #1543: {@65, @15, @26} = wheel_rail_spatial_contact_motion(@49, @60, @40, @59, @34, @56, @31, @63, @43, @29, @62, @42, @33, @32, @48, @50) */
  arg1[0]=(&w49);
  arg1[1]=(&w60);
  arg1[2]=(&w40);
  arg1[3]=(&w59);
  arg1[4]=(&w34);
  arg1[5]=(&w56);
  arg1[6]=(&w31);
  arg1[7]=(&w63);
  arg1[8]=(&w43);
  arg1[9]=(&w29);
  arg1[10]=(&w62);
  arg1[11]=(&w42);
  arg1[12]=(&w33);
  arg1[13]=(&w32);
  arg1[14]=(&w48);
  arg1[15]=(&w50);
  res1[0]=(&w65);
  res1[1]=(&w15);
  res1[2]=(&w26);
  if (casadi_f4(arg1, res1, iw, w, 0)) return 1;
  /* #1544: @57 = (@57+@65) */
  w57 += w65;
  /* #1545: @49 = (@58+@61) */
  w49  = (w58+w61);
  /* #1546: @49 = (@49+@70) */
  w49 += w70;
  /* #1547: @49 = (@49+@15) */
  w49 += w15;
  /* #1548: @60 = (@45+@64) */
  w60  = (w45+w64);
  /* #1549: @60 = (@60+@71) */
  w60 += w71;
  /* #1550: @60 = (@60+@26) */
  w60 += w26;
  /* #1551: @60 = (@60-@54) */
  w60 -= w54;
  /* #1552: @45 = (@45*@44) */
  w45 *= w44;
  /* #1553: @64 = (@64*@52) */
  w64 *= w52;
  /* #1554: @45 = (@45+@64) */
  w45 += w64;
  /* #1555: @71 = (@71*@55) */
  w71 *= w55;
  /* #1556: @45 = (@45+@71) */
  w45 += w71;
  /* #1557: @26 = (@26*@24) */
  w26 *= w24;
  /* #1558: @45 = (@45+@26) */
  w45 += w26;
  /* #1559: @58 = (@58*@37) */
  w58 *= w37;
  /* #1560: @45 = (@45+@58) */
  w45 += w58;
  /* #1561: @61 = (@61*@30) */
  w61 *= w30;
  /* #1562: @45 = (@45+@61) */
  w45 += w61;
  /* #1563: @70 = (@70*@38) */
  w70 *= w38;
  /* #1564: @45 = (@45+@70) */
  w45 += w70;
  /* #1565: @15 = (@15*@22) */
  w15 *= w22;
  /* #1566: @45 = (@45+@15) */
  w45 += w15;
  /* #1567: @63 = (@63*@36) */
  w63 *= w36;
  /* #1568: @63 = (@63*@43) */
  w63 *= w43;
  /* #1569: @45 = (@45+@63) */
  w45 += w63;
  /* #1570: @22 = (@65*@22) */
  w22  = (w65*w22);
  /* #1571: @38 = (@68*@38) */
  w38  = (w68*w38);
  /* #1572: @30 = (@25*@30) */
  w30  = (w25*w30);
  /* #1573: @37 = (@14*@37) */
  w37  = (w14*w37);
  /* #1574: @30 = (@30+@37) */
  w30 += w37;
  /* #1575: @38 = (@38+@30) */
  w38 += w30;
  /* #1576: @22 = (@22+@38) */
  w22 += w38;
  /* #1577: @22 = (-@22) */
  w22 = (- w22 );
  /* #1578: @28 = (@28*@36) */
  w28 *= w36;
  /* #1579: @28 = (@28*@43) */
  w28 *= w43;
  /* #1580: @65 = (@65*@24) */
  w65 *= w24;
  /* #1581: @68 = (@68*@55) */
  w68 *= w55;
  /* #1582: @25 = (@25*@52) */
  w25 *= w52;
  /* #1583: @14 = (@14*@44) */
  w14 *= w44;
  /* #1584: @25 = (@25+@14) */
  w25 += w14;
  /* #1585: @68 = (@68+@25) */
  w68 += w25;
  /* #1586: @65 = (@65+@68) */
  w65 += w68;
  /* #1587: @28 = (@28+@65) */
  w28 += w65;
  /* #1588: @28 = (-@28) */
  w28 = (- w28 );
  /* #1589: @72 = vertcat(@6, @7, @13, @11, @10, @20, @9, @1, @5, @53, @46, @39, @57, @49, @60, @45, @22, @28) */
  rr=w72;
  *rr++ = w06;
  *rr++ = w07;
  *rr++ = w13;
  *rr++ = w11;
  *rr++ = w10;
  *rr++ = w20;
  *rr++ = w09;
  *rr++ = w01;
  *rr++ = w05;
  *rr++ = w53;
  *rr++ = w46;
  *rr++ = w39;
  *rr++ = w57;
  *rr++ = w49;
  *rr++ = w60;
  *rr++ = w45;
  *rr++ = w22;
  *rr++ = w28;
  /* #1590: @6 = @2[14] */
  w06 = wr02[14];
  /* #1591: @7 = @2[15] */
  w07 = wr02[15];
  /* #1592: @13 = 0.25 */
  w13 = 2.5000000000000000e-01;
  /* #1593: @13 = (@13*@8) */
  w13 *= w08;
  /* #1594: @13 = (@13*@12) */
  w13 *= w12;
  /* #1595: @11 = 0.125 */
  w11 = 1.2500000000000000e-01;
  /* #1596: @11 = (@11*@21) */
  w11 *= w21;
  /* #1597: @11 = (@11*@12) */
  w11 *= w12;
  /* #1598: @13 = (@13+@11) */
  w13 += w11;
  /* #1599: @17 = (@4-@17) */
  w17  = (w04-w17);
  /* #1600: @11 = @2[16] */
  w11 = wr02[16];
  /* #1601: @10 = @2[17] */
  w10 = wr02[17];
  /* #1602: @20 = @2[18] */
  w20 = wr02[18];
  /* #1603: @9 = @2[19] */
  w09 = wr02[19];
  /* #1604: @1 = @2[21] */
  w01 = wr02[21];
  /* #1605: @5 = @2[22] */
  w05 = wr02[22];
  /* #1606: @53 = 0.25 */
  w53 = 2.5000000000000000e-01;
  /* #1607: @53 = (@53*@21) */
  w53 *= w21;
  /* #1608: @53 = (@53*@12) */
  w53 *= w12;
  /* #1609: @12 = @2[24] */
  w12 = wr02[24];
  /* #1610: @21 = @2[27] */
  w21 = wr02[27];
  /* #1611: @46 = @2[26] */
  w46 = wr02[26];
  /* #1612: @39 = @2[25] */
  w39 = wr02[25];
  /* #1613: @57 = @2[30] */
  w57 = wr02[30];
  /* #1614: @4 = (@4-@57) */
  w04 -= w57;
  /* #1615: @57 = @2[28] */
  w57 = wr02[28];
  /* #1616: @49 = @2[29] */
  w49 = wr02[29];
  /* #1617: @73 = vertcat(@19, @16, @6, @7, @13, @17, @11, @10, @20, @9, @18, @1, @5, @53, @3, @12, @21, @46, @39, @4, @57, @49) */
  rr=w73;
  *rr++ = w19;
  *rr++ = w16;
  *rr++ = w06;
  *rr++ = w07;
  *rr++ = w13;
  *rr++ = w17;
  *rr++ = w11;
  *rr++ = w10;
  *rr++ = w20;
  *rr++ = w09;
  *rr++ = w18;
  *rr++ = w01;
  *rr++ = w05;
  *rr++ = w53;
  *rr++ = w03;
  *rr++ = w12;
  *rr++ = w21;
  *rr++ = w46;
  *rr++ = w39;
  *rr++ = w04;
  *rr++ = w57;
  *rr++ = w49;
  /* #1618: @74 = linear_element_forces(@0, @35, @73) */
  arg1[0]=wr00;
  arg1[1]=wr35;
  arg1[2]=w73;
  res1[0]=w74;
  if (casadi_f5(arg1, res1, iw, w, 0)) return 1;
  /* #1619: @72 = (@72+@74) */
  for (i=0, rr=w72, cs=w74; i<18; ++i) (*rr++) += (*cs++);
  /* #1620: @19 = @2[3] */
  w19 = wr02[3];
  /* #1621: @16 = @2[2] */
  w16 = wr02[2];
  /* #1622: @6 = @2[4] */
  w06 = wr02[4];
  /* #1623: @7 = @2[7] */
  w07 = wr02[7];
  /* #1624: @13 = @2[8] */
  w13 = wr02[8];
  /* #1625: @74 = vertcat(@8, @8, @8, @19, @16, @6, @27, @27, @27, @7, @36, @13, @27, @27, @27, @7, @36, @13) */
  rr=w74;
  *rr++ = w08;
  *rr++ = w08;
  *rr++ = w08;
  *rr++ = w19;
  *rr++ = w16;
  *rr++ = w06;
  *rr++ = w27;
  *rr++ = w27;
  *rr++ = w27;
  *rr++ = w07;
  *rr++ = w36;
  *rr++ = w13;
  *rr++ = w27;
  *rr++ = w27;
  *rr++ = w27;
  *rr++ = w07;
  *rr++ = w36;
  *rr++ = w13;
  /* #1626: @72 = (@72/@74) */
  for (i=0, rr=w72, cs=w74; i<18; ++i) (*rr++) /= (*cs++);
  /* #1627: output[0][0] = @72 */
  casadi_copy(w72, 18, res[0]);
  return 0;
}

CASADI_SYMBOL_EXPORT int acceleration(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f2(arg, res, iw, w, mem);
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
    case 0: return casadi_s1;
    case 1: return casadi_s1;
    case 2: return casadi_s0;
    case 3: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* acceleration_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int acceleration_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 26;
  if (sz_res) *sz_res = 4;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 98;
  return 0;
}

CASADI_SYMBOL_EXPORT int acceleration_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 26*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 4*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 98*sizeof(casadi_real);
  return 0;
}

/* wheel_rail_spatial_contact_outputs:(side_sign,vertical_interference,contact_angle,hertz_constant,slip_velocity_x,slip_velocity_y,slip_velocity_z,yaw_rate,spin_rate,running_speed,longitudinal_creep_factor,lateral_creep_factor,spin_creep_factor,track_roll,wheel_rail_friction_coefficient,creep_reduction_factor)->(normal_force,force_x,force_y,force_z,creepage_longitudinal,creepage_lateral,creepage_spin) */
static int casadi_f7(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20;
  a00=arg[3]? arg[3][0] : 0;
  a01=(1./a00);
  a02=1.5000000000000000e+00;
  a01=pow(a01,a02);
  a03=0.;
  a04=arg[1]? arg[1][0] : 0;
  a05=arg[2]? arg[2][0] : 0;
  a06=cos(a05);
  a04=(a04*a06);
  a03=casadi_fmax(a03,a04);
  a02=pow(a03,a02);
  a04=(a01*a02);
  if (res[0]!=0) res[0][0]=a04;
  a07=arg[15]? arg[15][0] : 0;
  a08=arg[10]? arg[10][0] : 0;
  a09=(a07*a08);
  a10=arg[4]? arg[4][0] : 0;
  a09=(a09*a10);
  a09=(a09*a03);
  a11=9.9999999999999995e-07;
  a12=casadi_sq(a07);
  a13=arg[11]? arg[11][0] : 0;
  a14=arg[5]? arg[5][0] : 0;
  a14=(a14*a06);
  a15=arg[0]? arg[0][0] : 0;
  a16=arg[6]? arg[6][0] : 0;
  a16=(a15*a16);
  a05=sin(a05);
  a16=(a16*a05);
  a14=(a14+a16);
  a13=(a13*a14);
  a13=(a13*a03);
  a16=arg[9]? arg[9][0] : 0;
  a17=(a00*a16);
  a13=(a13/a17);
  a18=arg[12]? arg[12][0] : 0;
  a18=(a18*a01);
  a18=(a18*a02);
  a19=arg[7]? arg[7][0] : 0;
  a19=(a19*a06);
  a20=arg[8]? arg[8][0] : 0;
  a20=(a15*a20);
  a20=(a20*a05);
  a19=(a19-a20);
  a18=(a18*a19);
  a18=(a18/a16);
  a13=(a13+a18);
  a18=casadi_sq(a13);
  a18=(a12*a18);
  a18=(a11+a18);
  a08=casadi_sq(a08);
  a12=(a12*a08);
  a08=casadi_sq(a10);
  a12=(a12*a08);
  a03=casadi_sq(a03);
  a12=(a12*a03);
  a00=casadi_sq(a00);
  a03=casadi_sq(a16);
  a00=(a00*a03);
  a12=(a12/a00);
  a18=(a18+a12);
  a12=sqrt(a18);
  a00=arg[14]? arg[14][0] : 0;
  a00=(a00*a01);
  a00=(a00*a02);
  a11=(a11+a00);
  a00=(a12/a11);
  a03=3.;
  a00=(a00<a03);
  a03=1.;
  a08=-3.3333333333333331e-01;
  a08=(a08*a12);
  a08=(a08/a11);
  a03=(a03+a08);
  a08=3.7037037037037035e-02;
  a08=(a08*a18);
  a18=casadi_sq(a11);
  a08=(a08/a18);
  a03=(a03+a08);
  a03=(a00?a03:0);
  a00=(!a00);
  a11=(a11/a12);
  a00=(a00?a11:0);
  a03=(a03+a00);
  a09=(a09*a03);
  a09=(a09/a17);
  a09=(-a09);
  if (res[1]!=0) res[1][0]=a09;
  a09=arg[13]? arg[13][0] : 0;
  a04=(a04*a06);
  a17=(a07*a15);
  a17=(a17*a13);
  a17=(a17*a03);
  a17=(a17*a05);
  a00=(a04-a17);
  a00=(a09*a00);
  a07=(a07*a13);
  a07=(a07*a03);
  a07=(a07*a06);
  a00=(a00+a07);
  a15=(a15*a01);
  a15=(a15*a02);
  a15=(a15*a05);
  a00=(a00+a15);
  a00=(-a00);
  if (res[2]!=0) res[2][0]=a00;
  a07=(a07+a15);
  a09=(a09*a07);
  a04=(a04-a09);
  a04=(a04-a17);
  if (res[3]!=0) res[3][0]=a04;
  a10=(a10/a16);
  if (res[4]!=0) res[4][0]=a10;
  a14=(a14/a16);
  if (res[5]!=0) res[5][0]=a14;
  a19=(a19/a16);
  if (res[6]!=0) res[6][0]=a19;
  return 0;
}

/* outputs:(q[18],q_dot[18],time,parameters[8231])->(y[52]) */
static int casadi_f6(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real **res1=res+1, *rr, w00, w03, w04, w05, w06, w08, w09, w10, w11, w12;
  casadi_real w13, w14, w15, w16, w17, w18, w19, w20, w22, w23, w24, w25;
  casadi_real w26, w27, w28, w29, w30, w31, w32, w33, w34, w35, w36, w37;
  casadi_real w38, w39, w40, w41, w42, w43, w44, w45, w46, w47, w48, w49;
  casadi_real w50, w51, w52, w53, w54, w55, w56, w57, w58, w59, w60, w61;
  casadi_real w62, w63, w64, w65, w66, w67, w68, w69, w70, w71, w72, w73;
  casadi_real w74, w75, w76, w77, w78, w79;
  const casadi_real **arg1=arg+4, *cr, *wr01, *wr02, *wr07, *wr21;
  /* #0: @0 = 1 */
  w00 = 1.;
  /* #1: @1 = input[3][0] */
  wr01 = arg[3] ? arg[3] : casadi_zeros;
  /* #2: @2 = @1[36:8230] */
  wr02 = wr01+36;
  /* #3: @3 = 33 */
  w03 = 33.;
  /* #4: @4 = 34 */
  w04 = 34.;
  /* #5: @5 = 239 */
  w05 = 239.;
  /* #6: @6 = 0 */
  w06 = 0.;
  /* #7: @7 = input[0][0] */
  wr07 = arg[0] ? arg[0] : casadi_zeros;
  /* #8: @8 = @7[7] */
  w08 = wr07[7];
  /* #9: @9 = -0.012 */
  w09 = -1.2000000000000000e-02;
  /* #10: @9 = (@8-@9) */
  w09  = (w08-w09);
  /* #11: @10 = 0.0001 */
  w10 = 1.0000000000000000e-04;
  /* #12: @9 = (@9/@10) */
  w09 /= w10;
  /* #13: @10 = floor(@9) */
  w10 = floor( w09 );
  /* #14: @6 = fmax(@6,@10) */
  w06  = casadi_fmax(w06,w10);
  /* #15: @5 = fmin(@5,@6) */
  w05  = casadi_fmin(w05,w06);
  /* #16: @4 = (@4*@5) */
  w04 *= w05;
  /* #17: @3 = (@3+@4) */
  w03 += w04;
  /* #18: @4 = @2[@3] */
  for (rr=(&w04), cr=(&w03); rr!=(&w04)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #19: @9 = (@9-@5) */
  w09 -= w05;
  /* #20: @3 = 33 */
  w03 = 33.;
  /* #21: @6 = 34 */
  w06 = 34.;
  /* #22: @10 = 1 */
  w10 = 1.;
  /* #23: @10 = (@10+@5) */
  w10 += w05;
  /* #24: @6 = (@6*@10) */
  w06 *= w10;
  /* #25: @3 = (@3+@6) */
  w03 += w06;
  /* #26: @6 = @2[@3] */
  for (rr=(&w06), cr=(&w03); rr!=(&w06)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #27: @6 = (@6-@4) */
  w06 -= w04;
  /* #28: @6 = (@9*@6) */
  w06  = (w09*w06);
  /* #29: @4 = (@4+@6) */
  w04 += w06;
  /* #30: @6 = 34 */
  w06 = 34.;
  /* #31: @6 = (@6*@5) */
  w06 *= w05;
  /* #32: @3 = @2[@6] */
  for (rr=(&w03), cr=(&w06); rr!=(&w03)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #33: @6 = 34 */
  w06 = 34.;
  /* #34: @10 = 1 */
  w10 = 1.;
  /* #35: @10 = (@10+@5) */
  w10 += w05;
  /* #36: @6 = (@6*@10) */
  w06 *= w10;
  /* #37: @10 = @2[@6] */
  for (rr=(&w10), cr=(&w06); rr!=(&w10)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #38: @10 = (@10-@3) */
  w10 -= w03;
  /* #39: @10 = (@9*@10) */
  w10  = (w09*w10);
  /* #40: @3 = (@3+@10) */
  w03 += w10;
  /* #41: @3 = (@4-@3) */
  w03  = (w04-w03);
  /* #42: @10 = @7[8] */
  w10 = wr07[8];
  /* #43: @3 = (@3-@10) */
  w03 -= w10;
  /* #44: @6 = @7[9] */
  w06 = wr07[9];
  /* #45: @11 = 32 */
  w11 = 32.;
  /* #46: @12 = 34 */
  w12 = 34.;
  /* #47: @12 = (@12*@5) */
  w12 *= w05;
  /* #48: @11 = (@11+@12) */
  w11 += w12;
  /* #49: @12 = @2[@11] */
  for (rr=(&w12), cr=(&w11); rr!=(&w12)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #50: @11 = 32 */
  w11 = 32.;
  /* #51: @13 = 34 */
  w13 = 34.;
  /* #52: @14 = 1 */
  w14 = 1.;
  /* #53: @14 = (@14+@5) */
  w14 += w05;
  /* #54: @13 = (@13*@14) */
  w13 *= w14;
  /* #55: @11 = (@11+@13) */
  w11 += w13;
  /* #56: @13 = @2[@11] */
  for (rr=(&w13), cr=(&w11); rr!=(&w13)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #57: @13 = (@13-@12) */
  w13 -= w12;
  /* #58: @13 = (@9*@13) */
  w13  = (w09*w13);
  /* #59: @12 = (@12+@13) */
  w12 += w13;
  /* #60: @12 = (@6-@12) */
  w12  = (w06-w12);
  /* #61: @13 = 3 */
  w13 = 3.;
  /* #62: @11 = 34 */
  w11 = 34.;
  /* #63: @11 = (@11*@5) */
  w11 *= w05;
  /* #64: @13 = (@13+@11) */
  w13 += w11;
  /* #65: @11 = @2[@13] */
  for (rr=(&w11), cr=(&w13); rr!=(&w11)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #66: @13 = 3 */
  w13 = 3.;
  /* #67: @14 = 34 */
  w14 = 34.;
  /* #68: @15 = 1 */
  w15 = 1.;
  /* #69: @15 = (@15+@5) */
  w15 += w05;
  /* #70: @14 = (@14*@15) */
  w14 *= w15;
  /* #71: @13 = (@13+@14) */
  w13 += w14;
  /* #72: @14 = @2[@13] */
  for (rr=(&w14), cr=(&w13); rr!=(&w14)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #73: @14 = (@14-@11) */
  w14 -= w11;
  /* #74: @14 = (@9*@14) */
  w14  = (w09*w14);
  /* #75: @11 = (@11+@14) */
  w11 += w14;
  /* #76: @14 = (@11-@8) */
  w14  = (w11-w08);
  /* #77: @13 = 1 */
  w13 = 1.;
  /* #78: @15 = 34 */
  w15 = 34.;
  /* #79: @15 = (@15*@5) */
  w15 *= w05;
  /* #80: @13 = (@13+@15) */
  w13 += w15;
  /* #81: @15 = @2[@13] */
  for (rr=(&w15), cr=(&w13); rr!=(&w15)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #82: @13 = 1 */
  w13 = 1.;
  /* #83: @16 = 34 */
  w16 = 34.;
  /* #84: @17 = 1 */
  w17 = 1.;
  /* #85: @17 = (@17+@5) */
  w17 += w05;
  /* #86: @16 = (@16*@17) */
  w16 *= w17;
  /* #87: @13 = (@13+@16) */
  w13 += w16;
  /* #88: @16 = @2[@13] */
  for (rr=(&w16), cr=(&w13); rr!=(&w16)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #89: @16 = (@16-@15) */
  w16 -= w15;
  /* #90: @16 = (@9*@16) */
  w16  = (w09*w16);
  /* #91: @15 = (@15+@16) */
  w15 += w16;
  /* #92: @16 = @1[9] */
  w16 = wr01[9];
  /* #93: @13 = (@15+@16) */
  w13  = (w15+w16);
  /* #94: @17 = 2 */
  w17 = 2.;
  /* #95: @18 = 34 */
  w18 = 34.;
  /* #96: @18 = (@18*@5) */
  w18 *= w05;
  /* #97: @17 = (@17+@18) */
  w17 += w18;
  /* #98: @18 = @2[@17] */
  for (rr=(&w18), cr=(&w17); rr!=(&w18)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #99: @17 = 2 */
  w17 = 2.;
  /* #100: @19 = 34 */
  w19 = 34.;
  /* #101: @20 = 1 */
  w20 = 1.;
  /* #102: @20 = (@20+@5) */
  w20 += w05;
  /* #103: @19 = (@19*@20) */
  w19 *= w20;
  /* #104: @17 = (@17+@19) */
  w17 += w19;
  /* #105: @19 = @2[@17] */
  for (rr=(&w19), cr=(&w17); rr!=(&w19)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #106: @19 = (@19-@18) */
  w19 -= w18;
  /* #107: @19 = (@9*@19) */
  w19  = (w09*w19);
  /* #108: @18 = (@18+@19) */
  w18 += w19;
  /* #109: @19 = tan(@18) */
  w19 = tan( w18 );
  /* #110: @19 = (@13*@19) */
  w19  = (w13*w19);
  /* #111: @14 = (@14-@19) */
  w14 -= w19;
  /* #112: @14 = (@12*@14) */
  w14  = (w12*w14);
  /* #113: @3 = (@3-@14) */
  w03 -= w14;
  /* #114: @14 = 4 */
  w14 = 4.;
  /* #115: @19 = 34 */
  w19 = 34.;
  /* #116: @19 = (@19*@5) */
  w19 *= w05;
  /* #117: @14 = (@14+@19) */
  w14 += w19;
  /* #118: @19 = @2[@14] */
  for (rr=(&w19), cr=(&w14); rr!=(&w19)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #119: @14 = 4 */
  w14 = 4.;
  /* #120: @17 = 34 */
  w17 = 34.;
  /* #121: @20 = 1 */
  w20 = 1.;
  /* #122: @20 = (@20+@5) */
  w20 += w05;
  /* #123: @17 = (@17*@20) */
  w17 *= w20;
  /* #124: @14 = (@14+@17) */
  w14 += w17;
  /* #125: @17 = @2[@14] */
  for (rr=(&w17), cr=(&w14); rr!=(&w17)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #126: @17 = (@17-@19) */
  w17 -= w19;
  /* #127: @17 = (@9*@17) */
  w17  = (w09*w17);
  /* #128: @19 = (@19+@17) */
  w19 += w17;
  /* #129: @21 = input[1][0] */
  wr21 = arg[1] ? arg[1] : casadi_zeros;
  /* #130: @17 = @21[6] */
  w17 = wr21[6];
  /* #131: @14 = @1[10] */
  w14 = wr01[10];
  /* #132: @20 = 1 */
  w20 = 1.;
  /* #133: @22 = (@13/@16) */
  w22  = (w13/w16);
  /* #134: @20 = (@20-@22) */
  w20 -= w22;
  /* #135: @20 = (@14*@20) */
  w20  = (w14*w20);
  /* #136: @20 = (@17+@20) */
  w20  = (w17+w20);
  /* #137: @22 = @21[10] */
  w22 = wr21[10];
  /* #138: @15 = (@16+@15) */
  w15  = (w16+w15);
  /* #139: @23 = (@22*@15) */
  w23  = (w22*w15);
  /* #140: @20 = (@20-@23) */
  w20 -= w23;
  /* #141: @23 = @21[11] */
  w23 = wr21[11];
  /* #142: @24 = (@11-@8) */
  w24  = (w11-w08);
  /* #143: @25 = (@23*@24) */
  w25  = (w23*w24);
  /* #144: @20 = (@20-@25) */
  w20 -= w25;
  /* #145: @25 = @21[7] */
  w25 = wr21[7];
  /* #146: @26 = @21[9] */
  w26 = wr21[9];
  /* #147: @15 = (@26*@15) */
  w15  = (w26*w15);
  /* #148: @15 = (@25+@15) */
  w15  = (w25+w15);
  /* #149: @27 = @7[11] */
  w27 = wr07[11];
  /* #150: @28 = (@14*@27) */
  w28  = (w14*w27);
  /* #151: @28 = (@28*@13) */
  w28 *= w13;
  /* #152: @28 = (@28/@16) */
  w28 /= w16;
  /* #153: @15 = (@15-@28) */
  w15 -= w28;
  /* #154: @28 = @21[8] */
  w28 = wr21[8];
  /* #155: @24 = (@26*@24) */
  w24  = (w26*w24);
  /* #156: @24 = (@28+@24) */
  w24  = (w28+w24);
  /* #157: @29 = (@14/@16) */
  w29  = (w14/w16);
  /* #158: @30 = (@22+@29) */
  w30  = (w22+w29);
  /* #159: @31 = 5 */
  w31 = 5.;
  /* #160: @32 = 34 */
  w32 = 34.;
  /* #161: @32 = (@32*@5) */
  w32 *= w05;
  /* #162: @31 = (@31+@32) */
  w31 += w32;
  /* #163: @32 = @2[@31] */
  for (rr=(&w32), cr=(&w31); rr!=(&w32)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #164: @31 = 5 */
  w31 = 5.;
  /* #165: @33 = 34 */
  w33 = 34.;
  /* #166: @34 = 1 */
  w34 = 1.;
  /* #167: @34 = (@34+@5) */
  w34 += w05;
  /* #168: @33 = (@33*@34) */
  w33 *= w34;
  /* #169: @31 = (@31+@33) */
  w31 += w33;
  /* #170: @33 = @2[@31] */
  for (rr=(&w33), cr=(&w31); rr!=(&w33)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #171: @33 = (@33-@32) */
  w33 -= w32;
  /* #172: @33 = (@9*@33) */
  w33  = (w09*w33);
  /* #173: @32 = (@32+@33) */
  w32 += w33;
  /* #174: @33 = 6 */
  w33 = 6.;
  /* #175: @31 = 34 */
  w31 = 34.;
  /* #176: @31 = (@31*@5) */
  w31 *= w05;
  /* #177: @33 = (@33+@31) */
  w33 += w31;
  /* #178: @31 = @2[@33] */
  for (rr=(&w31), cr=(&w33); rr!=(&w31)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #179: @33 = 6 */
  w33 = 6.;
  /* #180: @34 = 34 */
  w34 = 34.;
  /* #181: @35 = 1 */
  w35 = 1.;
  /* #182: @35 = (@35+@5) */
  w35 += w05;
  /* #183: @34 = (@34*@35) */
  w34 *= w35;
  /* #184: @33 = (@33+@34) */
  w33 += w34;
  /* #185: @34 = @2[@33] */
  for (rr=(&w34), cr=(&w33); rr!=(&w34)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #186: @34 = (@34-@31) */
  w34 -= w31;
  /* #187: @34 = (@9*@34) */
  w34  = (w09*w34);
  /* #188: @31 = (@31+@34) */
  w31 += w34;
  /* #189: @34 = 7 */
  w34 = 7.;
  /* #190: @33 = 34 */
  w33 = 34.;
  /* #191: @33 = (@33*@5) */
  w33 *= w05;
  /* #192: @34 = (@34+@33) */
  w34 += w33;
  /* #193: @33 = @2[@34] */
  for (rr=(&w33), cr=(&w34); rr!=(&w33)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #194: @34 = 7 */
  w34 = 7.;
  /* #195: @35 = 34 */
  w35 = 34.;
  /* #196: @36 = 1 */
  w36 = 1.;
  /* #197: @36 = (@36+@5) */
  w36 += w05;
  /* #198: @35 = (@35*@36) */
  w35 *= w36;
  /* #199: @34 = (@34+@35) */
  w34 += w35;
  /* #200: @35 = @2[@34] */
  for (rr=(&w35), cr=(&w34); rr!=(&w35)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #201: @35 = (@35-@33) */
  w35 -= w33;
  /* #202: @35 = (@9*@35) */
  w35  = (w09*w35);
  /* #203: @33 = (@33+@35) */
  w33 += w35;
  /* #204: @35 = 0 */
  w35 = 0.;
  /* #205: @34 = @1[33] */
  w34 = wr01[33];
  /* #206: @36 = @1[34] */
  w36 = wr01[34];
  /* #207: {@37, NULL, @38, @39, @40, @41, @42} = wheel_rail_spatial_contact_outputs(@0, @3, @18, @19, @20, @15, @24, @23, @30, @14, @32, @31, @33, @35, @34, @36) */
  arg1[0]=(&w00);
  arg1[1]=(&w03);
  arg1[2]=(&w18);
  arg1[3]=(&w19);
  arg1[4]=(&w20);
  arg1[5]=(&w15);
  arg1[6]=(&w24);
  arg1[7]=(&w23);
  arg1[8]=(&w30);
  arg1[9]=(&w14);
  arg1[10]=(&w32);
  arg1[11]=(&w31);
  arg1[12]=(&w33);
  arg1[13]=(&w35);
  arg1[14]=(&w34);
  arg1[15]=(&w36);
  res1[0]=(&w37);
  res1[1]=0;
  res1[2]=(&w38);
  res1[3]=(&w39);
  res1[4]=(&w40);
  res1[5]=(&w41);
  res1[6]=(&w42);
  if (casadi_f7(arg1, res1, iw, w, 0)) return 1;
  /* #208: @0 = 1 */
  w00 = 1.;
  /* #209: @3 = 8 */
  w03 = 8.;
  /* #210: @19 = 34 */
  w19 = 34.;
  /* #211: @19 = (@19*@5) */
  w19 *= w05;
  /* #212: @3 = (@3+@19) */
  w03 += w19;
  /* #213: @19 = @2[@3] */
  for (rr=(&w19), cr=(&w03); rr!=(&w19)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #214: @3 = 8 */
  w03 = 8.;
  /* #215: @20 = 34 */
  w20 = 34.;
  /* #216: @15 = 1 */
  w15 = 1.;
  /* #217: @15 = (@15+@5) */
  w15 += w05;
  /* #218: @20 = (@20*@15) */
  w20 *= w15;
  /* #219: @3 = (@3+@20) */
  w03 += w20;
  /* #220: @20 = @2[@3] */
  for (rr=(&w20), cr=(&w03); rr!=(&w20)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #221: @20 = (@20-@19) */
  w20 -= w19;
  /* #222: @20 = (@9*@20) */
  w20  = (w09*w20);
  /* #223: @19 = (@19+@20) */
  w19 += w20;
  /* #224: @4 = (@4-@19) */
  w04 -= w19;
  /* #225: @4 = (@4-@10) */
  w04 -= w10;
  /* #226: @19 = 11 */
  w19 = 11.;
  /* #227: @20 = 34 */
  w20 = 34.;
  /* #228: @20 = (@20*@5) */
  w20 *= w05;
  /* #229: @19 = (@19+@20) */
  w19 += w20;
  /* #230: @20 = @2[@19] */
  for (rr=(&w20), cr=(&w19); rr!=(&w20)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #231: @19 = 11 */
  w19 = 11.;
  /* #232: @3 = 34 */
  w03 = 34.;
  /* #233: @15 = 1 */
  w15 = 1.;
  /* #234: @15 = (@15+@5) */
  w15 += w05;
  /* #235: @3 = (@3*@15) */
  w03 *= w15;
  /* #236: @19 = (@19+@3) */
  w19 += w03;
  /* #237: @3 = @2[@19] */
  for (rr=(&w03), cr=(&w19); rr!=(&w03)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #238: @3 = (@3-@20) */
  w03 -= w20;
  /* #239: @3 = (@9*@3) */
  w03  = (w09*w03);
  /* #240: @20 = (@20+@3) */
  w20 += w03;
  /* #241: @3 = (@20-@8) */
  w03  = (w20-w08);
  /* #242: @19 = 9 */
  w19 = 9.;
  /* #243: @15 = 34 */
  w15 = 34.;
  /* #244: @15 = (@15*@5) */
  w15 *= w05;
  /* #245: @19 = (@19+@15) */
  w19 += w15;
  /* #246: @15 = @2[@19] */
  for (rr=(&w15), cr=(&w19); rr!=(&w15)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #247: @19 = 9 */
  w19 = 9.;
  /* #248: @24 = 34 */
  w24 = 34.;
  /* #249: @32 = 1 */
  w32 = 1.;
  /* #250: @32 = (@32+@5) */
  w32 += w05;
  /* #251: @24 = (@24*@32) */
  w24 *= w32;
  /* #252: @19 = (@19+@24) */
  w19 += w24;
  /* #253: @24 = @2[@19] */
  for (rr=(&w24), cr=(&w19); rr!=(&w24)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #254: @24 = (@24-@15) */
  w24 -= w15;
  /* #255: @24 = (@9*@24) */
  w24  = (w09*w24);
  /* #256: @15 = (@15+@24) */
  w15 += w24;
  /* #257: @24 = (@15+@16) */
  w24  = (w15+w16);
  /* #258: @19 = 10 */
  w19 = 10.;
  /* #259: @32 = 34 */
  w32 = 34.;
  /* #260: @32 = (@32*@5) */
  w32 *= w05;
  /* #261: @19 = (@19+@32) */
  w19 += w32;
  /* #262: @32 = @2[@19] */
  for (rr=(&w32), cr=(&w19); rr!=(&w32)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #263: @19 = 10 */
  w19 = 10.;
  /* #264: @31 = 34 */
  w31 = 34.;
  /* #265: @33 = 1 */
  w33 = 1.;
  /* #266: @33 = (@33+@5) */
  w33 += w05;
  /* #267: @31 = (@31*@33) */
  w31 *= w33;
  /* #268: @19 = (@19+@31) */
  w19 += w31;
  /* #269: @31 = @2[@19] */
  for (rr=(&w31), cr=(&w19); rr!=(&w31)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #270: @31 = (@31-@32) */
  w31 -= w32;
  /* #271: @31 = (@9*@31) */
  w31  = (w09*w31);
  /* #272: @32 = (@32+@31) */
  w32 += w31;
  /* #273: @31 = tan(@32) */
  w31 = tan( w32 );
  /* #274: @31 = (@24*@31) */
  w31  = (w24*w31);
  /* #275: @3 = (@3-@31) */
  w03 -= w31;
  /* #276: @12 = (@12*@3) */
  w12 *= w03;
  /* #277: @4 = (@4-@12) */
  w04 -= w12;
  /* #278: @12 = 12 */
  w12 = 12.;
  /* #279: @3 = 34 */
  w03 = 34.;
  /* #280: @3 = (@3*@5) */
  w03 *= w05;
  /* #281: @12 = (@12+@3) */
  w12 += w03;
  /* #282: @3 = @2[@12] */
  for (rr=(&w03), cr=(&w12); rr!=(&w03)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #283: @12 = 12 */
  w12 = 12.;
  /* #284: @31 = 34 */
  w31 = 34.;
  /* #285: @19 = 1 */
  w19 = 1.;
  /* #286: @19 = (@19+@5) */
  w19 += w05;
  /* #287: @31 = (@31*@19) */
  w31 *= w19;
  /* #288: @12 = (@12+@31) */
  w12 += w31;
  /* #289: @31 = @2[@12] */
  for (rr=(&w31), cr=(&w12); rr!=(&w31)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #290: @31 = (@31-@3) */
  w31 -= w03;
  /* #291: @31 = (@9*@31) */
  w31  = (w09*w31);
  /* #292: @3 = (@3+@31) */
  w03 += w31;
  /* #293: @31 = 1 */
  w31 = 1.;
  /* #294: @12 = (@24/@16) */
  w12  = (w24/w16);
  /* #295: @31 = (@31-@12) */
  w31 -= w12;
  /* #296: @31 = (@14*@31) */
  w31  = (w14*w31);
  /* #297: @31 = (@17+@31) */
  w31  = (w17+w31);
  /* #298: @15 = (@16+@15) */
  w15  = (w16+w15);
  /* #299: @12 = (@22*@15) */
  w12  = (w22*w15);
  /* #300: @31 = (@31-@12) */
  w31 -= w12;
  /* #301: @20 = (@20-@8) */
  w20 -= w08;
  /* #302: @12 = (@23*@20) */
  w12  = (w23*w20);
  /* #303: @31 = (@31-@12) */
  w31 -= w12;
  /* #304: @15 = (@26*@15) */
  w15  = (w26*w15);
  /* #305: @15 = (@25+@15) */
  w15  = (w25+w15);
  /* #306: @12 = (@14*@27) */
  w12  = (w14*w27);
  /* #307: @12 = (@12*@24) */
  w12 *= w24;
  /* #308: @12 = (@12/@16) */
  w12 /= w16;
  /* #309: @15 = (@15-@12) */
  w15 -= w12;
  /* #310: @20 = (@26*@20) */
  w20  = (w26*w20);
  /* #311: @20 = (@28+@20) */
  w20  = (w28+w20);
  /* #312: @12 = 13 */
  w12 = 13.;
  /* #313: @24 = 34 */
  w24 = 34.;
  /* #314: @24 = (@24*@5) */
  w24 *= w05;
  /* #315: @12 = (@12+@24) */
  w12 += w24;
  /* #316: @24 = @2[@12] */
  for (rr=(&w24), cr=(&w12); rr!=(&w24)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #317: @12 = 13 */
  w12 = 13.;
  /* #318: @19 = 34 */
  w19 = 34.;
  /* #319: @33 = 1 */
  w33 = 1.;
  /* #320: @33 = (@33+@5) */
  w33 += w05;
  /* #321: @19 = (@19*@33) */
  w19 *= w33;
  /* #322: @12 = (@12+@19) */
  w12 += w19;
  /* #323: @19 = @2[@12] */
  for (rr=(&w19), cr=(&w12); rr!=(&w19)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #324: @19 = (@19-@24) */
  w19 -= w24;
  /* #325: @19 = (@9*@19) */
  w19  = (w09*w19);
  /* #326: @24 = (@24+@19) */
  w24 += w19;
  /* #327: @19 = 14 */
  w19 = 14.;
  /* #328: @12 = 34 */
  w12 = 34.;
  /* #329: @12 = (@12*@5) */
  w12 *= w05;
  /* #330: @19 = (@19+@12) */
  w19 += w12;
  /* #331: @12 = @2[@19] */
  for (rr=(&w12), cr=(&w19); rr!=(&w12)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #332: @19 = 14 */
  w19 = 14.;
  /* #333: @33 = 34 */
  w33 = 34.;
  /* #334: @35 = 1 */
  w35 = 1.;
  /* #335: @35 = (@35+@5) */
  w35 += w05;
  /* #336: @33 = (@33*@35) */
  w33 *= w35;
  /* #337: @19 = (@19+@33) */
  w19 += w33;
  /* #338: @33 = @2[@19] */
  for (rr=(&w33), cr=(&w19); rr!=(&w33)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #339: @33 = (@33-@12) */
  w33 -= w12;
  /* #340: @33 = (@9*@33) */
  w33  = (w09*w33);
  /* #341: @12 = (@12+@33) */
  w12 += w33;
  /* #342: @33 = 15 */
  w33 = 15.;
  /* #343: @19 = 34 */
  w19 = 34.;
  /* #344: @19 = (@19*@5) */
  w19 *= w05;
  /* #345: @33 = (@33+@19) */
  w33 += w19;
  /* #346: @19 = @2[@33] */
  for (rr=(&w19), cr=(&w33); rr!=(&w19)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #347: @33 = 15 */
  w33 = 15.;
  /* #348: @35 = 34 */
  w35 = 34.;
  /* #349: @43 = 1 */
  w43 = 1.;
  /* #350: @43 = (@43+@5) */
  w43 += w05;
  /* #351: @35 = (@35*@43) */
  w35 *= w43;
  /* #352: @33 = (@33+@35) */
  w33 += w35;
  /* #353: @35 = @2[@33] */
  for (rr=(&w35), cr=(&w33); rr!=(&w35)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #354: @35 = (@35-@19) */
  w35 -= w19;
  /* #355: @35 = (@9*@35) */
  w35  = (w09*w35);
  /* #356: @19 = (@19+@35) */
  w19 += w35;
  /* #357: @35 = 0 */
  w35 = 0.;
  /* #358: {@33, NULL, @43, @44, NULL, NULL, NULL} = wheel_rail_spatial_contact_outputs(@0, @4, @32, @3, @31, @15, @20, @23, @30, @14, @24, @12, @19, @35, @34, @36) */
  arg1[0]=(&w00);
  arg1[1]=(&w04);
  arg1[2]=(&w32);
  arg1[3]=(&w03);
  arg1[4]=(&w31);
  arg1[5]=(&w15);
  arg1[6]=(&w20);
  arg1[7]=(&w23);
  arg1[8]=(&w30);
  arg1[9]=(&w14);
  arg1[10]=(&w24);
  arg1[11]=(&w12);
  arg1[12]=(&w19);
  arg1[13]=(&w35);
  arg1[14]=(&w34);
  arg1[15]=(&w36);
  res1[0]=(&w33);
  res1[1]=0;
  res1[2]=(&w43);
  res1[3]=(&w44);
  res1[4]=0;
  res1[5]=0;
  res1[6]=0;
  if (casadi_f7(arg1, res1, iw, w, 0)) return 1;
  /* #359: @0 = (@39+@44) */
  w00  = (w39+w44);
  /* #360: output[0][0] = @0 */
  if (res[0]) res[0][0] = w00;
  /* #361: @0 = 1 */
  w00 = 1.;
  /* #362: @4 = 33 */
  w04 = 33.;
  /* #363: @32 = 34 */
  w32 = 34.;
  /* #364: @3 = 239 */
  w03 = 239.;
  /* #365: @31 = 0 */
  w31 = 0.;
  /* #366: @15 = @7[13] */
  w15 = wr07[13];
  /* #367: @20 = -0.012 */
  w20 = -1.2000000000000000e-02;
  /* #368: @20 = (@15-@20) */
  w20  = (w15-w20);
  /* #369: @24 = 0.0001 */
  w24 = 1.0000000000000000e-04;
  /* #370: @20 = (@20/@24) */
  w20 /= w24;
  /* #371: @24 = floor(@20) */
  w24 = floor( w20 );
  /* #372: @31 = fmax(@31,@24) */
  w31  = casadi_fmax(w31,w24);
  /* #373: @3 = fmin(@3,@31) */
  w03  = casadi_fmin(w03,w31);
  /* #374: @32 = (@32*@3) */
  w32 *= w03;
  /* #375: @4 = (@4+@32) */
  w04 += w32;
  /* #376: @32 = @2[@4] */
  for (rr=(&w32), cr=(&w04); rr!=(&w32)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #377: @20 = (@20-@3) */
  w20 -= w03;
  /* #378: @4 = 33 */
  w04 = 33.;
  /* #379: @31 = 34 */
  w31 = 34.;
  /* #380: @24 = 1 */
  w24 = 1.;
  /* #381: @24 = (@24+@3) */
  w24 += w03;
  /* #382: @31 = (@31*@24) */
  w31 *= w24;
  /* #383: @4 = (@4+@31) */
  w04 += w31;
  /* #384: @31 = @2[@4] */
  for (rr=(&w31), cr=(&w04); rr!=(&w31)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #385: @31 = (@31-@32) */
  w31 -= w32;
  /* #386: @31 = (@20*@31) */
  w31  = (w20*w31);
  /* #387: @32 = (@32+@31) */
  w32 += w31;
  /* #388: @31 = 34 */
  w31 = 34.;
  /* #389: @31 = (@31*@3) */
  w31 *= w03;
  /* #390: @4 = @2[@31] */
  for (rr=(&w04), cr=(&w31); rr!=(&w04)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #391: @31 = 34 */
  w31 = 34.;
  /* #392: @24 = 1 */
  w24 = 1.;
  /* #393: @24 = (@24+@3) */
  w24 += w03;
  /* #394: @31 = (@31*@24) */
  w31 *= w24;
  /* #395: @24 = @2[@31] */
  for (rr=(&w24), cr=(&w31); rr!=(&w24)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #396: @24 = (@24-@4) */
  w24 -= w04;
  /* #397: @24 = (@20*@24) */
  w24  = (w20*w24);
  /* #398: @4 = (@4+@24) */
  w04 += w24;
  /* #399: @4 = (@32-@4) */
  w04  = (w32-w04);
  /* #400: @24 = @7[14] */
  w24 = wr07[14];
  /* #401: @4 = (@4-@24) */
  w04 -= w24;
  /* #402: @31 = @7[15] */
  w31 = wr07[15];
  /* #403: @12 = 32 */
  w12 = 32.;
  /* #404: @19 = 34 */
  w19 = 34.;
  /* #405: @19 = (@19*@3) */
  w19 *= w03;
  /* #406: @12 = (@12+@19) */
  w12 += w19;
  /* #407: @19 = @2[@12] */
  for (rr=(&w19), cr=(&w12); rr!=(&w19)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #408: @12 = 32 */
  w12 = 32.;
  /* #409: @35 = 34 */
  w35 = 34.;
  /* #410: @45 = 1 */
  w45 = 1.;
  /* #411: @45 = (@45+@3) */
  w45 += w03;
  /* #412: @35 = (@35*@45) */
  w35 *= w45;
  /* #413: @12 = (@12+@35) */
  w12 += w35;
  /* #414: @35 = @2[@12] */
  for (rr=(&w35), cr=(&w12); rr!=(&w35)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #415: @35 = (@35-@19) */
  w35 -= w19;
  /* #416: @35 = (@20*@35) */
  w35  = (w20*w35);
  /* #417: @19 = (@19+@35) */
  w19 += w35;
  /* #418: @19 = (@31-@19) */
  w19  = (w31-w19);
  /* #419: @35 = 3 */
  w35 = 3.;
  /* #420: @12 = 34 */
  w12 = 34.;
  /* #421: @12 = (@12*@3) */
  w12 *= w03;
  /* #422: @35 = (@35+@12) */
  w35 += w12;
  /* #423: @12 = @2[@35] */
  for (rr=(&w12), cr=(&w35); rr!=(&w12)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #424: @35 = 3 */
  w35 = 3.;
  /* #425: @45 = 34 */
  w45 = 34.;
  /* #426: @46 = 1 */
  w46 = 1.;
  /* #427: @46 = (@46+@3) */
  w46 += w03;
  /* #428: @45 = (@45*@46) */
  w45 *= w46;
  /* #429: @35 = (@35+@45) */
  w35 += w45;
  /* #430: @45 = @2[@35] */
  for (rr=(&w45), cr=(&w35); rr!=(&w45)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #431: @45 = (@45-@12) */
  w45 -= w12;
  /* #432: @45 = (@20*@45) */
  w45  = (w20*w45);
  /* #433: @12 = (@12+@45) */
  w12 += w45;
  /* #434: @45 = (@12-@15) */
  w45  = (w12-w15);
  /* #435: @35 = 1 */
  w35 = 1.;
  /* #436: @46 = 34 */
  w46 = 34.;
  /* #437: @46 = (@46*@3) */
  w46 *= w03;
  /* #438: @35 = (@35+@46) */
  w35 += w46;
  /* #439: @46 = @2[@35] */
  for (rr=(&w46), cr=(&w35); rr!=(&w46)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #440: @35 = 1 */
  w35 = 1.;
  /* #441: @47 = 34 */
  w47 = 34.;
  /* #442: @48 = 1 */
  w48 = 1.;
  /* #443: @48 = (@48+@3) */
  w48 += w03;
  /* #444: @47 = (@47*@48) */
  w47 *= w48;
  /* #445: @35 = (@35+@47) */
  w35 += w47;
  /* #446: @47 = @2[@35] */
  for (rr=(&w47), cr=(&w35); rr!=(&w47)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #447: @47 = (@47-@46) */
  w47 -= w46;
  /* #448: @47 = (@20*@47) */
  w47  = (w20*w47);
  /* #449: @46 = (@46+@47) */
  w46 += w47;
  /* #450: @47 = (@46+@16) */
  w47  = (w46+w16);
  /* #451: @35 = 2 */
  w35 = 2.;
  /* #452: @48 = 34 */
  w48 = 34.;
  /* #453: @48 = (@48*@3) */
  w48 *= w03;
  /* #454: @35 = (@35+@48) */
  w35 += w48;
  /* #455: @48 = @2[@35] */
  for (rr=(&w48), cr=(&w35); rr!=(&w48)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #456: @35 = 2 */
  w35 = 2.;
  /* #457: @49 = 34 */
  w49 = 34.;
  /* #458: @50 = 1 */
  w50 = 1.;
  /* #459: @50 = (@50+@3) */
  w50 += w03;
  /* #460: @49 = (@49*@50) */
  w49 *= w50;
  /* #461: @35 = (@35+@49) */
  w35 += w49;
  /* #462: @49 = @2[@35] */
  for (rr=(&w49), cr=(&w35); rr!=(&w49)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #463: @49 = (@49-@48) */
  w49 -= w48;
  /* #464: @49 = (@20*@49) */
  w49  = (w20*w49);
  /* #465: @48 = (@48+@49) */
  w48 += w49;
  /* #466: @49 = tan(@48) */
  w49 = tan( w48 );
  /* #467: @49 = (@47*@49) */
  w49  = (w47*w49);
  /* #468: @45 = (@45-@49) */
  w45 -= w49;
  /* #469: @45 = (@19*@45) */
  w45  = (w19*w45);
  /* #470: @4 = (@4-@45) */
  w04 -= w45;
  /* #471: @45 = 4 */
  w45 = 4.;
  /* #472: @49 = 34 */
  w49 = 34.;
  /* #473: @49 = (@49*@3) */
  w49 *= w03;
  /* #474: @45 = (@45+@49) */
  w45 += w49;
  /* #475: @49 = @2[@45] */
  for (rr=(&w49), cr=(&w45); rr!=(&w49)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #476: @45 = 4 */
  w45 = 4.;
  /* #477: @35 = 34 */
  w35 = 34.;
  /* #478: @50 = 1 */
  w50 = 1.;
  /* #479: @50 = (@50+@3) */
  w50 += w03;
  /* #480: @35 = (@35*@50) */
  w35 *= w50;
  /* #481: @45 = (@45+@35) */
  w45 += w35;
  /* #482: @35 = @2[@45] */
  for (rr=(&w35), cr=(&w45); rr!=(&w35)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #483: @35 = (@35-@49) */
  w35 -= w49;
  /* #484: @35 = (@20*@35) */
  w35  = (w20*w35);
  /* #485: @49 = (@49+@35) */
  w49 += w35;
  /* #486: @35 = @21[12] */
  w35 = wr21[12];
  /* #487: @45 = 1 */
  w45 = 1.;
  /* #488: @50 = (@47/@16) */
  w50  = (w47/w16);
  /* #489: @45 = (@45-@50) */
  w45 -= w50;
  /* #490: @45 = (@14*@45) */
  w45  = (w14*w45);
  /* #491: @45 = (@35+@45) */
  w45  = (w35+w45);
  /* #492: @50 = @21[16] */
  w50 = wr21[16];
  /* #493: @46 = (@16+@46) */
  w46  = (w16+w46);
  /* #494: @51 = (@50*@46) */
  w51  = (w50*w46);
  /* #495: @45 = (@45-@51) */
  w45 -= w51;
  /* #496: @51 = @21[17] */
  w51 = wr21[17];
  /* #497: @52 = (@12-@15) */
  w52  = (w12-w15);
  /* #498: @53 = (@51*@52) */
  w53  = (w51*w52);
  /* #499: @45 = (@45-@53) */
  w45 -= w53;
  /* #500: @53 = @21[13] */
  w53 = wr21[13];
  /* #501: @54 = @21[15] */
  w54 = wr21[15];
  /* #502: @46 = (@54*@46) */
  w46  = (w54*w46);
  /* #503: @46 = (@53+@46) */
  w46  = (w53+w46);
  /* #504: @55 = @7[17] */
  w55 = wr07[17];
  /* #505: @56 = (@14*@55) */
  w56  = (w14*w55);
  /* #506: @56 = (@56*@47) */
  w56 *= w47;
  /* #507: @56 = (@56/@16) */
  w56 /= w16;
  /* #508: @46 = (@46-@56) */
  w46 -= w56;
  /* #509: @56 = @21[14] */
  w56 = wr21[14];
  /* #510: @52 = (@54*@52) */
  w52  = (w54*w52);
  /* #511: @52 = (@56+@52) */
  w52  = (w56+w52);
  /* #512: @29 = (@50+@29) */
  w29  = (w50+w29);
  /* #513: @57 = 5 */
  w57 = 5.;
  /* #514: @58 = 34 */
  w58 = 34.;
  /* #515: @58 = (@58*@3) */
  w58 *= w03;
  /* #516: @57 = (@57+@58) */
  w57 += w58;
  /* #517: @58 = @2[@57] */
  for (rr=(&w58), cr=(&w57); rr!=(&w58)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #518: @57 = 5 */
  w57 = 5.;
  /* #519: @59 = 34 */
  w59 = 34.;
  /* #520: @60 = 1 */
  w60 = 1.;
  /* #521: @60 = (@60+@3) */
  w60 += w03;
  /* #522: @59 = (@59*@60) */
  w59 *= w60;
  /* #523: @57 = (@57+@59) */
  w57 += w59;
  /* #524: @59 = @2[@57] */
  for (rr=(&w59), cr=(&w57); rr!=(&w59)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #525: @59 = (@59-@58) */
  w59 -= w58;
  /* #526: @59 = (@20*@59) */
  w59  = (w20*w59);
  /* #527: @58 = (@58+@59) */
  w58 += w59;
  /* #528: @59 = 6 */
  w59 = 6.;
  /* #529: @57 = 34 */
  w57 = 34.;
  /* #530: @57 = (@57*@3) */
  w57 *= w03;
  /* #531: @59 = (@59+@57) */
  w59 += w57;
  /* #532: @57 = @2[@59] */
  for (rr=(&w57), cr=(&w59); rr!=(&w57)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #533: @59 = 6 */
  w59 = 6.;
  /* #534: @60 = 34 */
  w60 = 34.;
  /* #535: @61 = 1 */
  w61 = 1.;
  /* #536: @61 = (@61+@3) */
  w61 += w03;
  /* #537: @60 = (@60*@61) */
  w60 *= w61;
  /* #538: @59 = (@59+@60) */
  w59 += w60;
  /* #539: @60 = @2[@59] */
  for (rr=(&w60), cr=(&w59); rr!=(&w60)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #540: @60 = (@60-@57) */
  w60 -= w57;
  /* #541: @60 = (@20*@60) */
  w60  = (w20*w60);
  /* #542: @57 = (@57+@60) */
  w57 += w60;
  /* #543: @60 = 7 */
  w60 = 7.;
  /* #544: @59 = 34 */
  w59 = 34.;
  /* #545: @59 = (@59*@3) */
  w59 *= w03;
  /* #546: @60 = (@60+@59) */
  w60 += w59;
  /* #547: @59 = @2[@60] */
  for (rr=(&w59), cr=(&w60); rr!=(&w59)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #548: @60 = 7 */
  w60 = 7.;
  /* #549: @61 = 34 */
  w61 = 34.;
  /* #550: @62 = 1 */
  w62 = 1.;
  /* #551: @62 = (@62+@3) */
  w62 += w03;
  /* #552: @61 = (@61*@62) */
  w61 *= w62;
  /* #553: @60 = (@60+@61) */
  w60 += w61;
  /* #554: @61 = @2[@60] */
  for (rr=(&w61), cr=(&w60); rr!=(&w61)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #555: @61 = (@61-@59) */
  w61 -= w59;
  /* #556: @61 = (@20*@61) */
  w61  = (w20*w61);
  /* #557: @59 = (@59+@61) */
  w59 += w61;
  /* #558: @61 = 0 */
  w61 = 0.;
  /* #559: {@60, NULL, @62, @63, @64, @65, @66} = wheel_rail_spatial_contact_outputs(@0, @4, @48, @49, @45, @46, @52, @51, @29, @14, @58, @57, @59, @61, @34, @36) */
  arg1[0]=(&w00);
  arg1[1]=(&w04);
  arg1[2]=(&w48);
  arg1[3]=(&w49);
  arg1[4]=(&w45);
  arg1[5]=(&w46);
  arg1[6]=(&w52);
  arg1[7]=(&w51);
  arg1[8]=(&w29);
  arg1[9]=(&w14);
  arg1[10]=(&w58);
  arg1[11]=(&w57);
  arg1[12]=(&w59);
  arg1[13]=(&w61);
  arg1[14]=(&w34);
  arg1[15]=(&w36);
  res1[0]=(&w60);
  res1[1]=0;
  res1[2]=(&w62);
  res1[3]=(&w63);
  res1[4]=(&w64);
  res1[5]=(&w65);
  res1[6]=(&w66);
  if (casadi_f7(arg1, res1, iw, w, 0)) return 1;
  /* #560: @0 = 1 */
  w00 = 1.;
  /* #561: @4 = 8 */
  w04 = 8.;
  /* #562: @49 = 34 */
  w49 = 34.;
  /* #563: @49 = (@49*@3) */
  w49 *= w03;
  /* #564: @4 = (@4+@49) */
  w04 += w49;
  /* #565: @49 = @2[@4] */
  for (rr=(&w49), cr=(&w04); rr!=(&w49)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #566: @4 = 8 */
  w04 = 8.;
  /* #567: @45 = 34 */
  w45 = 34.;
  /* #568: @46 = 1 */
  w46 = 1.;
  /* #569: @46 = (@46+@3) */
  w46 += w03;
  /* #570: @45 = (@45*@46) */
  w45 *= w46;
  /* #571: @4 = (@4+@45) */
  w04 += w45;
  /* #572: @45 = @2[@4] */
  for (rr=(&w45), cr=(&w04); rr!=(&w45)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #573: @45 = (@45-@49) */
  w45 -= w49;
  /* #574: @45 = (@20*@45) */
  w45  = (w20*w45);
  /* #575: @49 = (@49+@45) */
  w49 += w45;
  /* #576: @32 = (@32-@49) */
  w32 -= w49;
  /* #577: @32 = (@32-@24) */
  w32 -= w24;
  /* #578: @49 = 11 */
  w49 = 11.;
  /* #579: @45 = 34 */
  w45 = 34.;
  /* #580: @45 = (@45*@3) */
  w45 *= w03;
  /* #581: @49 = (@49+@45) */
  w49 += w45;
  /* #582: @45 = @2[@49] */
  for (rr=(&w45), cr=(&w49); rr!=(&w45)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #583: @49 = 11 */
  w49 = 11.;
  /* #584: @4 = 34 */
  w04 = 34.;
  /* #585: @46 = 1 */
  w46 = 1.;
  /* #586: @46 = (@46+@3) */
  w46 += w03;
  /* #587: @4 = (@4*@46) */
  w04 *= w46;
  /* #588: @49 = (@49+@4) */
  w49 += w04;
  /* #589: @4 = @2[@49] */
  for (rr=(&w04), cr=(&w49); rr!=(&w04)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #590: @4 = (@4-@45) */
  w04 -= w45;
  /* #591: @4 = (@20*@4) */
  w04  = (w20*w04);
  /* #592: @45 = (@45+@4) */
  w45 += w04;
  /* #593: @4 = (@45-@15) */
  w04  = (w45-w15);
  /* #594: @49 = 9 */
  w49 = 9.;
  /* #595: @46 = 34 */
  w46 = 34.;
  /* #596: @46 = (@46*@3) */
  w46 *= w03;
  /* #597: @49 = (@49+@46) */
  w49 += w46;
  /* #598: @46 = @2[@49] */
  for (rr=(&w46), cr=(&w49); rr!=(&w46)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #599: @49 = 9 */
  w49 = 9.;
  /* #600: @52 = 34 */
  w52 = 34.;
  /* #601: @58 = 1 */
  w58 = 1.;
  /* #602: @58 = (@58+@3) */
  w58 += w03;
  /* #603: @52 = (@52*@58) */
  w52 *= w58;
  /* #604: @49 = (@49+@52) */
  w49 += w52;
  /* #605: @52 = @2[@49] */
  for (rr=(&w52), cr=(&w49); rr!=(&w52)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #606: @52 = (@52-@46) */
  w52 -= w46;
  /* #607: @52 = (@20*@52) */
  w52  = (w20*w52);
  /* #608: @46 = (@46+@52) */
  w46 += w52;
  /* #609: @52 = (@46+@16) */
  w52  = (w46+w16);
  /* #610: @49 = 10 */
  w49 = 10.;
  /* #611: @58 = 34 */
  w58 = 34.;
  /* #612: @58 = (@58*@3) */
  w58 *= w03;
  /* #613: @49 = (@49+@58) */
  w49 += w58;
  /* #614: @58 = @2[@49] */
  for (rr=(&w58), cr=(&w49); rr!=(&w58)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #615: @49 = 10 */
  w49 = 10.;
  /* #616: @57 = 34 */
  w57 = 34.;
  /* #617: @59 = 1 */
  w59 = 1.;
  /* #618: @59 = (@59+@3) */
  w59 += w03;
  /* #619: @57 = (@57*@59) */
  w57 *= w59;
  /* #620: @49 = (@49+@57) */
  w49 += w57;
  /* #621: @57 = @2[@49] */
  for (rr=(&w57), cr=(&w49); rr!=(&w57)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #622: @57 = (@57-@58) */
  w57 -= w58;
  /* #623: @57 = (@20*@57) */
  w57  = (w20*w57);
  /* #624: @58 = (@58+@57) */
  w58 += w57;
  /* #625: @57 = tan(@58) */
  w57 = tan( w58 );
  /* #626: @57 = (@52*@57) */
  w57  = (w52*w57);
  /* #627: @4 = (@4-@57) */
  w04 -= w57;
  /* #628: @19 = (@19*@4) */
  w19 *= w04;
  /* #629: @32 = (@32-@19) */
  w32 -= w19;
  /* #630: @19 = 12 */
  w19 = 12.;
  /* #631: @4 = 34 */
  w04 = 34.;
  /* #632: @4 = (@4*@3) */
  w04 *= w03;
  /* #633: @19 = (@19+@4) */
  w19 += w04;
  /* #634: @4 = @2[@19] */
  for (rr=(&w04), cr=(&w19); rr!=(&w04)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #635: @19 = 12 */
  w19 = 12.;
  /* #636: @57 = 34 */
  w57 = 34.;
  /* #637: @49 = 1 */
  w49 = 1.;
  /* #638: @49 = (@49+@3) */
  w49 += w03;
  /* #639: @57 = (@57*@49) */
  w57 *= w49;
  /* #640: @19 = (@19+@57) */
  w19 += w57;
  /* #641: @57 = @2[@19] */
  for (rr=(&w57), cr=(&w19); rr!=(&w57)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #642: @57 = (@57-@4) */
  w57 -= w04;
  /* #643: @57 = (@20*@57) */
  w57  = (w20*w57);
  /* #644: @4 = (@4+@57) */
  w04 += w57;
  /* #645: @57 = 1 */
  w57 = 1.;
  /* #646: @19 = (@52/@16) */
  w19  = (w52/w16);
  /* #647: @57 = (@57-@19) */
  w57 -= w19;
  /* #648: @57 = (@14*@57) */
  w57  = (w14*w57);
  /* #649: @57 = (@35+@57) */
  w57  = (w35+w57);
  /* #650: @46 = (@16+@46) */
  w46  = (w16+w46);
  /* #651: @19 = (@50*@46) */
  w19  = (w50*w46);
  /* #652: @57 = (@57-@19) */
  w57 -= w19;
  /* #653: @45 = (@45-@15) */
  w45 -= w15;
  /* #654: @19 = (@51*@45) */
  w19  = (w51*w45);
  /* #655: @57 = (@57-@19) */
  w57 -= w19;
  /* #656: @46 = (@54*@46) */
  w46  = (w54*w46);
  /* #657: @46 = (@53+@46) */
  w46  = (w53+w46);
  /* #658: @19 = (@14*@55) */
  w19  = (w14*w55);
  /* #659: @19 = (@19*@52) */
  w19 *= w52;
  /* #660: @19 = (@19/@16) */
  w19 /= w16;
  /* #661: @46 = (@46-@19) */
  w46 -= w19;
  /* #662: @45 = (@54*@45) */
  w45  = (w54*w45);
  /* #663: @45 = (@56+@45) */
  w45  = (w56+w45);
  /* #664: @19 = 13 */
  w19 = 13.;
  /* #665: @52 = 34 */
  w52 = 34.;
  /* #666: @52 = (@52*@3) */
  w52 *= w03;
  /* #667: @19 = (@19+@52) */
  w19 += w52;
  /* #668: @52 = @2[@19] */
  for (rr=(&w52), cr=(&w19); rr!=(&w52)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #669: @19 = 13 */
  w19 = 13.;
  /* #670: @49 = 34 */
  w49 = 34.;
  /* #671: @59 = 1 */
  w59 = 1.;
  /* #672: @59 = (@59+@3) */
  w59 += w03;
  /* #673: @49 = (@49*@59) */
  w49 *= w59;
  /* #674: @19 = (@19+@49) */
  w19 += w49;
  /* #675: @49 = @2[@19] */
  for (rr=(&w49), cr=(&w19); rr!=(&w49)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #676: @49 = (@49-@52) */
  w49 -= w52;
  /* #677: @49 = (@20*@49) */
  w49  = (w20*w49);
  /* #678: @52 = (@52+@49) */
  w52 += w49;
  /* #679: @49 = 14 */
  w49 = 14.;
  /* #680: @19 = 34 */
  w19 = 34.;
  /* #681: @19 = (@19*@3) */
  w19 *= w03;
  /* #682: @49 = (@49+@19) */
  w49 += w19;
  /* #683: @19 = @2[@49] */
  for (rr=(&w19), cr=(&w49); rr!=(&w19)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #684: @49 = 14 */
  w49 = 14.;
  /* #685: @59 = 34 */
  w59 = 34.;
  /* #686: @61 = 1 */
  w61 = 1.;
  /* #687: @61 = (@61+@3) */
  w61 += w03;
  /* #688: @59 = (@59*@61) */
  w59 *= w61;
  /* #689: @49 = (@49+@59) */
  w49 += w59;
  /* #690: @59 = @2[@49] */
  for (rr=(&w59), cr=(&w49); rr!=(&w59)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #691: @59 = (@59-@19) */
  w59 -= w19;
  /* #692: @59 = (@20*@59) */
  w59  = (w20*w59);
  /* #693: @19 = (@19+@59) */
  w19 += w59;
  /* #694: @59 = 15 */
  w59 = 15.;
  /* #695: @49 = 34 */
  w49 = 34.;
  /* #696: @49 = (@49*@3) */
  w49 *= w03;
  /* #697: @59 = (@59+@49) */
  w59 += w49;
  /* #698: @49 = @2[@59] */
  for (rr=(&w49), cr=(&w59); rr!=(&w49)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #699: @59 = 15 */
  w59 = 15.;
  /* #700: @61 = 34 */
  w61 = 34.;
  /* #701: @67 = 1 */
  w67 = 1.;
  /* #702: @67 = (@67+@3) */
  w67 += w03;
  /* #703: @61 = (@61*@67) */
  w61 *= w67;
  /* #704: @59 = (@59+@61) */
  w59 += w61;
  /* #705: @61 = @2[@59] */
  for (rr=(&w61), cr=(&w59); rr!=(&w61)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #706: @61 = (@61-@49) */
  w61 -= w49;
  /* #707: @61 = (@20*@61) */
  w61  = (w20*w61);
  /* #708: @49 = (@49+@61) */
  w49 += w61;
  /* #709: @61 = 0 */
  w61 = 0.;
  /* #710: {@59, NULL, @67, @68, NULL, NULL, NULL} = wheel_rail_spatial_contact_outputs(@0, @32, @58, @4, @57, @46, @45, @51, @29, @14, @52, @19, @49, @61, @34, @36) */
  arg1[0]=(&w00);
  arg1[1]=(&w32);
  arg1[2]=(&w58);
  arg1[3]=(&w04);
  arg1[4]=(&w57);
  arg1[5]=(&w46);
  arg1[6]=(&w45);
  arg1[7]=(&w51);
  arg1[8]=(&w29);
  arg1[9]=(&w14);
  arg1[10]=(&w52);
  arg1[11]=(&w19);
  arg1[12]=(&w49);
  arg1[13]=(&w61);
  arg1[14]=(&w34);
  arg1[15]=(&w36);
  res1[0]=(&w59);
  res1[1]=0;
  res1[2]=(&w67);
  res1[3]=(&w68);
  res1[4]=0;
  res1[5]=0;
  res1[6]=0;
  if (casadi_f7(arg1, res1, iw, w, 0)) return 1;
  /* #711: @0 = (@63+@68) */
  w00  = (w63+w68);
  /* #712: output[0][1] = @0 */
  if (res[0]) res[0][1] = w00;
  /* #713: @0 = (@38+@43) */
  w00  = (w38+w43);
  /* #714: output[0][2] = @0 */
  if (res[0]) res[0][2] = w00;
  /* #715: @0 = (@62+@67) */
  w00  = (w62+w67);
  /* #716: output[0][3] = @0 */
  if (res[0]) res[0][3] = w00;
  /* #717: @0 = (@43+@38) */
  w00  = (w43+w38);
  /* #718: @32 = 1e-06 */
  w32 = 9.9999999999999995e-07;
  /* #719: @32 = (@32+@39) */
  w32 += w39;
  /* #720: @32 = (@32+@44) */
  w32 += w44;
  /* #721: @0 = (@0/@32) */
  w00 /= w32;
  /* #722: @0 = (-@0) */
  w00 = (- w00 );
  /* #723: output[0][4] = @0 */
  if (res[0]) res[0][4] = w00;
  /* #724: @0 = (@67+@62) */
  w00  = (w67+w62);
  /* #725: @32 = 1e-06 */
  w32 = 9.9999999999999995e-07;
  /* #726: @32 = (@32+@63) */
  w32 += w63;
  /* #727: @32 = (@32+@68) */
  w32 += w68;
  /* #728: @0 = (@0/@32) */
  w00 /= w32;
  /* #729: @0 = (-@0) */
  w00 = (- w00 );
  /* #730: output[0][5] = @0 */
  if (res[0]) res[0][5] = w00;
  /* #731: @0 = 0.5 */
  w00 = 5.0000000000000000e-01;
  /* #732: @32 = -1 */
  w32 = -1.;
  /* #733: @58 = 33 */
  w58 = 33.;
  /* #734: @4 = 34 */
  w04 = 34.;
  /* #735: @4 = (@4*@5) */
  w04 *= w05;
  /* #736: @58 = (@58+@4) */
  w58 += w04;
  /* #737: @4 = @2[@58] */
  for (rr=(&w04), cr=(&w58); rr!=(&w04)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #738: @58 = 33 */
  w58 = 33.;
  /* #739: @57 = 34 */
  w57 = 34.;
  /* #740: @46 = 1 */
  w46 = 1.;
  /* #741: @46 = (@46+@5) */
  w46 += w05;
  /* #742: @57 = (@57*@46) */
  w57 *= w46;
  /* #743: @58 = (@58+@57) */
  w58 += w57;
  /* #744: @57 = @2[@58] */
  for (rr=(&w57), cr=(&w58); rr!=(&w57)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #745: @57 = (@57-@4) */
  w57 -= w04;
  /* #746: @57 = (@9*@57) */
  w57  = (w09*w57);
  /* #747: @4 = (@4+@57) */
  w04 += w57;
  /* #748: @57 = 16 */
  w57 = 16.;
  /* #749: @58 = 34 */
  w58 = 34.;
  /* #750: @58 = (@58*@5) */
  w58 *= w05;
  /* #751: @57 = (@57+@58) */
  w57 += w58;
  /* #752: @58 = @2[@57] */
  for (rr=(&w58), cr=(&w57); rr!=(&w58)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #753: @57 = 16 */
  w57 = 16.;
  /* #754: @46 = 34 */
  w46 = 34.;
  /* #755: @45 = 1 */
  w45 = 1.;
  /* #756: @45 = (@45+@5) */
  w45 += w05;
  /* #757: @46 = (@46*@45) */
  w46 *= w45;
  /* #758: @57 = (@57+@46) */
  w57 += w46;
  /* #759: @46 = @2[@57] */
  for (rr=(&w46), cr=(&w57); rr!=(&w46)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #760: @46 = (@46-@58) */
  w46 -= w58;
  /* #761: @46 = (@9*@46) */
  w46  = (w09*w46);
  /* #762: @58 = (@58+@46) */
  w58 += w46;
  /* #763: @58 = (@4-@58) */
  w58  = (w04-w58);
  /* #764: @58 = (@58-@10) */
  w58 -= w10;
  /* #765: @46 = 32 */
  w46 = 32.;
  /* #766: @57 = 34 */
  w57 = 34.;
  /* #767: @57 = (@57*@5) */
  w57 *= w05;
  /* #768: @46 = (@46+@57) */
  w46 += w57;
  /* #769: @57 = @2[@46] */
  for (rr=(&w57), cr=(&w46); rr!=(&w57)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #770: @46 = 32 */
  w46 = 32.;
  /* #771: @45 = 34 */
  w45 = 34.;
  /* #772: @52 = 1 */
  w52 = 1.;
  /* #773: @52 = (@52+@5) */
  w52 += w05;
  /* #774: @45 = (@45*@52) */
  w45 *= w52;
  /* #775: @46 = (@46+@45) */
  w46 += w45;
  /* #776: @45 = @2[@46] */
  for (rr=(&w45), cr=(&w46); rr!=(&w45)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #777: @45 = (@45-@57) */
  w45 -= w57;
  /* #778: @45 = (@9*@45) */
  w45  = (w09*w45);
  /* #779: @57 = (@57+@45) */
  w57 += w45;
  /* #780: @6 = (@6-@57) */
  w06 -= w57;
  /* #781: @57 = 19 */
  w57 = 19.;
  /* #782: @45 = 34 */
  w45 = 34.;
  /* #783: @45 = (@45*@5) */
  w45 *= w05;
  /* #784: @57 = (@57+@45) */
  w57 += w45;
  /* #785: @45 = @2[@57] */
  for (rr=(&w45), cr=(&w57); rr!=(&w45)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #786: @57 = 19 */
  w57 = 19.;
  /* #787: @46 = 34 */
  w46 = 34.;
  /* #788: @52 = 1 */
  w52 = 1.;
  /* #789: @52 = (@52+@5) */
  w52 += w05;
  /* #790: @46 = (@46*@52) */
  w46 *= w52;
  /* #791: @57 = (@57+@46) */
  w57 += w46;
  /* #792: @46 = @2[@57] */
  for (rr=(&w46), cr=(&w57); rr!=(&w46)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #793: @46 = (@46-@45) */
  w46 -= w45;
  /* #794: @46 = (@9*@46) */
  w46  = (w09*w46);
  /* #795: @45 = (@45+@46) */
  w45 += w46;
  /* #796: @46 = (@45-@8) */
  w46  = (w45-w08);
  /* #797: @57 = 17 */
  w57 = 17.;
  /* #798: @52 = 34 */
  w52 = 34.;
  /* #799: @52 = (@52*@5) */
  w52 *= w05;
  /* #800: @57 = (@57+@52) */
  w57 += w52;
  /* #801: @52 = @2[@57] */
  for (rr=(&w52), cr=(&w57); rr!=(&w52)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #802: @57 = 17 */
  w57 = 17.;
  /* #803: @19 = 34 */
  w19 = 34.;
  /* #804: @49 = 1 */
  w49 = 1.;
  /* #805: @49 = (@49+@5) */
  w49 += w05;
  /* #806: @19 = (@19*@49) */
  w19 *= w49;
  /* #807: @57 = (@57+@19) */
  w57 += w19;
  /* #808: @19 = @2[@57] */
  for (rr=(&w19), cr=(&w57); rr!=(&w19)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #809: @19 = (@19-@52) */
  w19 -= w52;
  /* #810: @19 = (@9*@19) */
  w19  = (w09*w19);
  /* #811: @52 = (@52+@19) */
  w52 += w19;
  /* #812: @19 = (@16+@52) */
  w19  = (w16+w52);
  /* #813: @57 = 18 */
  w57 = 18.;
  /* #814: @49 = 34 */
  w49 = 34.;
  /* #815: @49 = (@49*@5) */
  w49 *= w05;
  /* #816: @57 = (@57+@49) */
  w57 += w49;
  /* #817: @49 = @2[@57] */
  for (rr=(&w49), cr=(&w57); rr!=(&w49)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #818: @57 = 18 */
  w57 = 18.;
  /* #819: @61 = 34 */
  w61 = 34.;
  /* #820: @69 = 1 */
  w69 = 1.;
  /* #821: @69 = (@69+@5) */
  w69 += w05;
  /* #822: @61 = (@61*@69) */
  w61 *= w69;
  /* #823: @57 = (@57+@61) */
  w57 += w61;
  /* #824: @61 = @2[@57] */
  for (rr=(&w61), cr=(&w57); rr!=(&w61)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #825: @61 = (@61-@49) */
  w61 -= w49;
  /* #826: @61 = (@9*@61) */
  w61  = (w09*w61);
  /* #827: @49 = (@49+@61) */
  w49 += w61;
  /* #828: @61 = tan(@49) */
  w61 = tan( w49 );
  /* #829: @61 = (@19*@61) */
  w61  = (w19*w61);
  /* #830: @46 = (@46+@61) */
  w46 += w61;
  /* #831: @46 = (@6*@46) */
  w46  = (w06*w46);
  /* #832: @58 = (@58-@46) */
  w58 -= w46;
  /* #833: @46 = 20 */
  w46 = 20.;
  /* #834: @61 = 34 */
  w61 = 34.;
  /* #835: @61 = (@61*@5) */
  w61 *= w05;
  /* #836: @46 = (@46+@61) */
  w46 += w61;
  /* #837: @61 = @2[@46] */
  for (rr=(&w61), cr=(&w46); rr!=(&w61)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #838: @46 = 20 */
  w46 = 20.;
  /* #839: @57 = 34 */
  w57 = 34.;
  /* #840: @69 = 1 */
  w69 = 1.;
  /* #841: @69 = (@69+@5) */
  w69 += w05;
  /* #842: @57 = (@57*@69) */
  w57 *= w69;
  /* #843: @46 = (@46+@57) */
  w46 += w57;
  /* #844: @57 = @2[@46] */
  for (rr=(&w57), cr=(&w46); rr!=(&w57)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #845: @57 = (@57-@61) */
  w57 -= w61;
  /* #846: @57 = (@9*@57) */
  w57  = (w09*w57);
  /* #847: @61 = (@61+@57) */
  w61 += w57;
  /* #848: @57 = 1 */
  w57 = 1.;
  /* #849: @52 = (@52+@16) */
  w52 += w16;
  /* #850: @46 = (@52/@16) */
  w46  = (w52/w16);
  /* #851: @57 = (@57-@46) */
  w57 -= w46;
  /* #852: @57 = (@14*@57) */
  w57  = (w14*w57);
  /* #853: @57 = (@17+@57) */
  w57  = (w17+w57);
  /* #854: @46 = (@22*@19) */
  w46  = (w22*w19);
  /* #855: @57 = (@57-@46) */
  w57 -= w46;
  /* #856: @46 = (@45-@8) */
  w46  = (w45-w08);
  /* #857: @69 = (@23*@46) */
  w69  = (w23*w46);
  /* #858: @57 = (@57-@69) */
  w57 -= w69;
  /* #859: @19 = (@26*@19) */
  w19  = (w26*w19);
  /* #860: @19 = (@25+@19) */
  w19  = (w25+w19);
  /* #861: @69 = (@14*@27) */
  w69  = (w14*w27);
  /* #862: @69 = (@69*@52) */
  w69 *= w52;
  /* #863: @69 = (@69/@16) */
  w69 /= w16;
  /* #864: @19 = (@19-@69) */
  w19 -= w69;
  /* #865: @46 = (@26*@46) */
  w46  = (w26*w46);
  /* #866: @46 = (@28+@46) */
  w46  = (w28+w46);
  /* #867: @69 = 21 */
  w69 = 21.;
  /* #868: @70 = 34 */
  w70 = 34.;
  /* #869: @70 = (@70*@5) */
  w70 *= w05;
  /* #870: @69 = (@69+@70) */
  w69 += w70;
  /* #871: @70 = @2[@69] */
  for (rr=(&w70), cr=(&w69); rr!=(&w70)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #872: @69 = 21 */
  w69 = 21.;
  /* #873: @71 = 34 */
  w71 = 34.;
  /* #874: @72 = 1 */
  w72 = 1.;
  /* #875: @72 = (@72+@5) */
  w72 += w05;
  /* #876: @71 = (@71*@72) */
  w71 *= w72;
  /* #877: @69 = (@69+@71) */
  w69 += w71;
  /* #878: @71 = @2[@69] */
  for (rr=(&w71), cr=(&w69); rr!=(&w71)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #879: @71 = (@71-@70) */
  w71 -= w70;
  /* #880: @71 = (@9*@71) */
  w71  = (w09*w71);
  /* #881: @70 = (@70+@71) */
  w70 += w71;
  /* #882: @71 = 22 */
  w71 = 22.;
  /* #883: @69 = 34 */
  w69 = 34.;
  /* #884: @69 = (@69*@5) */
  w69 *= w05;
  /* #885: @71 = (@71+@69) */
  w71 += w69;
  /* #886: @69 = @2[@71] */
  for (rr=(&w69), cr=(&w71); rr!=(&w69)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #887: @71 = 22 */
  w71 = 22.;
  /* #888: @72 = 34 */
  w72 = 34.;
  /* #889: @73 = 1 */
  w73 = 1.;
  /* #890: @73 = (@73+@5) */
  w73 += w05;
  /* #891: @72 = (@72*@73) */
  w72 *= w73;
  /* #892: @71 = (@71+@72) */
  w71 += w72;
  /* #893: @72 = @2[@71] */
  for (rr=(&w72), cr=(&w71); rr!=(&w72)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #894: @72 = (@72-@69) */
  w72 -= w69;
  /* #895: @72 = (@9*@72) */
  w72  = (w09*w72);
  /* #896: @69 = (@69+@72) */
  w69 += w72;
  /* #897: @72 = 23 */
  w72 = 23.;
  /* #898: @71 = 34 */
  w71 = 34.;
  /* #899: @71 = (@71*@5) */
  w71 *= w05;
  /* #900: @72 = (@72+@71) */
  w72 += w71;
  /* #901: @71 = @2[@72] */
  for (rr=(&w71), cr=(&w72); rr!=(&w71)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #902: @72 = 23 */
  w72 = 23.;
  /* #903: @73 = 34 */
  w73 = 34.;
  /* #904: @74 = 1 */
  w74 = 1.;
  /* #905: @74 = (@74+@5) */
  w74 += w05;
  /* #906: @73 = (@73*@74) */
  w73 *= w74;
  /* #907: @72 = (@72+@73) */
  w72 += w73;
  /* #908: @73 = @2[@72] */
  for (rr=(&w73), cr=(&w72); rr!=(&w73)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #909: @73 = (@73-@71) */
  w73 -= w71;
  /* #910: @73 = (@9*@73) */
  w73  = (w09*w73);
  /* #911: @71 = (@71+@73) */
  w71 += w73;
  /* #912: @73 = 0 */
  w73 = 0.;
  /* #913: {@72, NULL, @74, @75, @76, @77, @78} = wheel_rail_spatial_contact_outputs(@32, @58, @49, @61, @57, @19, @46, @23, @30, @14, @70, @69, @71, @73, @34, @36) */
  arg1[0]=(&w32);
  arg1[1]=(&w58);
  arg1[2]=(&w49);
  arg1[3]=(&w61);
  arg1[4]=(&w57);
  arg1[5]=(&w19);
  arg1[6]=(&w46);
  arg1[7]=(&w23);
  arg1[8]=(&w30);
  arg1[9]=(&w14);
  arg1[10]=(&w70);
  arg1[11]=(&w69);
  arg1[12]=(&w71);
  arg1[13]=(&w73);
  arg1[14]=(&w34);
  arg1[15]=(&w36);
  res1[0]=(&w72);
  res1[1]=0;
  res1[2]=(&w74);
  res1[3]=(&w75);
  res1[4]=(&w76);
  res1[5]=(&w77);
  res1[6]=(&w78);
  if (casadi_f7(arg1, res1, iw, w, 0)) return 1;
  /* #914: @0 = (@0*@75) */
  w00 *= w75;
  /* #915: @32 = 0.5 */
  w32 = 5.0000000000000000e-01;
  /* #916: @58 = -1 */
  w58 = -1.;
  /* #917: @61 = 24 */
  w61 = 24.;
  /* #918: @57 = 34 */
  w57 = 34.;
  /* #919: @57 = (@57*@5) */
  w57 *= w05;
  /* #920: @61 = (@61+@57) */
  w61 += w57;
  /* #921: @57 = @2[@61] */
  for (rr=(&w57), cr=(&w61); rr!=(&w57)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #922: @61 = 24 */
  w61 = 24.;
  /* #923: @19 = 34 */
  w19 = 34.;
  /* #924: @46 = 1 */
  w46 = 1.;
  /* #925: @46 = (@46+@5) */
  w46 += w05;
  /* #926: @19 = (@19*@46) */
  w19 *= w46;
  /* #927: @61 = (@61+@19) */
  w61 += w19;
  /* #928: @19 = @2[@61] */
  for (rr=(&w19), cr=(&w61); rr!=(&w19)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #929: @19 = (@19-@57) */
  w19 -= w57;
  /* #930: @19 = (@9*@19) */
  w19  = (w09*w19);
  /* #931: @57 = (@57+@19) */
  w57 += w19;
  /* #932: @4 = (@4-@57) */
  w04 -= w57;
  /* #933: @4 = (@4-@10) */
  w04 -= w10;
  /* #934: @10 = 27 */
  w10 = 27.;
  /* #935: @57 = 34 */
  w57 = 34.;
  /* #936: @57 = (@57*@5) */
  w57 *= w05;
  /* #937: @10 = (@10+@57) */
  w10 += w57;
  /* #938: @57 = @2[@10] */
  for (rr=(&w57), cr=(&w10); rr!=(&w57)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #939: @10 = 27 */
  w10 = 27.;
  /* #940: @19 = 34 */
  w19 = 34.;
  /* #941: @61 = 1 */
  w61 = 1.;
  /* #942: @61 = (@61+@5) */
  w61 += w05;
  /* #943: @19 = (@19*@61) */
  w19 *= w61;
  /* #944: @10 = (@10+@19) */
  w10 += w19;
  /* #945: @19 = @2[@10] */
  for (rr=(&w19), cr=(&w10); rr!=(&w19)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #946: @19 = (@19-@57) */
  w19 -= w57;
  /* #947: @19 = (@9*@19) */
  w19  = (w09*w19);
  /* #948: @57 = (@57+@19) */
  w57 += w19;
  /* #949: @19 = (@57-@8) */
  w19  = (w57-w08);
  /* #950: @10 = 25 */
  w10 = 25.;
  /* #951: @61 = 34 */
  w61 = 34.;
  /* #952: @61 = (@61*@5) */
  w61 *= w05;
  /* #953: @10 = (@10+@61) */
  w10 += w61;
  /* #954: @61 = @2[@10] */
  for (rr=(&w61), cr=(&w10); rr!=(&w61)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #955: @10 = 25 */
  w10 = 25.;
  /* #956: @46 = 34 */
  w46 = 34.;
  /* #957: @70 = 1 */
  w70 = 1.;
  /* #958: @70 = (@70+@5) */
  w70 += w05;
  /* #959: @46 = (@46*@70) */
  w46 *= w70;
  /* #960: @10 = (@10+@46) */
  w10 += w46;
  /* #961: @46 = @2[@10] */
  for (rr=(&w46), cr=(&w10); rr!=(&w46)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #962: @46 = (@46-@61) */
  w46 -= w61;
  /* #963: @46 = (@9*@46) */
  w46  = (w09*w46);
  /* #964: @61 = (@61+@46) */
  w61 += w46;
  /* #965: @46 = (@16+@61) */
  w46  = (w16+w61);
  /* #966: @10 = 26 */
  w10 = 26.;
  /* #967: @70 = 34 */
  w70 = 34.;
  /* #968: @70 = (@70*@5) */
  w70 *= w05;
  /* #969: @10 = (@10+@70) */
  w10 += w70;
  /* #970: @70 = @2[@10] */
  for (rr=(&w70), cr=(&w10); rr!=(&w70)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #971: @10 = 26 */
  w10 = 26.;
  /* #972: @69 = 34 */
  w69 = 34.;
  /* #973: @71 = 1 */
  w71 = 1.;
  /* #974: @71 = (@71+@5) */
  w71 += w05;
  /* #975: @69 = (@69*@71) */
  w69 *= w71;
  /* #976: @10 = (@10+@69) */
  w10 += w69;
  /* #977: @69 = @2[@10] */
  for (rr=(&w69), cr=(&w10); rr!=(&w69)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #978: @69 = (@69-@70) */
  w69 -= w70;
  /* #979: @69 = (@9*@69) */
  w69  = (w09*w69);
  /* #980: @70 = (@70+@69) */
  w70 += w69;
  /* #981: @69 = tan(@70) */
  w69 = tan( w70 );
  /* #982: @69 = (@46*@69) */
  w69  = (w46*w69);
  /* #983: @19 = (@19+@69) */
  w19 += w69;
  /* #984: @6 = (@6*@19) */
  w06 *= w19;
  /* #985: @4 = (@4-@6) */
  w04 -= w06;
  /* #986: @6 = 28 */
  w06 = 28.;
  /* #987: @19 = 34 */
  w19 = 34.;
  /* #988: @19 = (@19*@5) */
  w19 *= w05;
  /* #989: @6 = (@6+@19) */
  w06 += w19;
  /* #990: @19 = @2[@6] */
  for (rr=(&w19), cr=(&w06); rr!=(&w19)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #991: @6 = 28 */
  w06 = 28.;
  /* #992: @69 = 34 */
  w69 = 34.;
  /* #993: @10 = 1 */
  w10 = 1.;
  /* #994: @10 = (@10+@5) */
  w10 += w05;
  /* #995: @69 = (@69*@10) */
  w69 *= w10;
  /* #996: @6 = (@6+@69) */
  w06 += w69;
  /* #997: @69 = @2[@6] */
  for (rr=(&w69), cr=(&w06); rr!=(&w69)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #998: @69 = (@69-@19) */
  w69 -= w19;
  /* #999: @69 = (@9*@69) */
  w69  = (w09*w69);
  /* #1000: @19 = (@19+@69) */
  w19 += w69;
  /* #1001: @69 = 1 */
  w69 = 1.;
  /* #1002: @61 = (@61+@16) */
  w61 += w16;
  /* #1003: @6 = (@61/@16) */
  w06  = (w61/w16);
  /* #1004: @69 = (@69-@6) */
  w69 -= w06;
  /* #1005: @69 = (@14*@69) */
  w69  = (w14*w69);
  /* #1006: @17 = (@17+@69) */
  w17 += w69;
  /* #1007: @22 = (@22*@46) */
  w22 *= w46;
  /* #1008: @17 = (@17-@22) */
  w17 -= w22;
  /* #1009: @57 = (@57-@8) */
  w57 -= w08;
  /* #1010: @22 = (@23*@57) */
  w22  = (w23*w57);
  /* #1011: @17 = (@17-@22) */
  w17 -= w22;
  /* #1012: @46 = (@26*@46) */
  w46  = (w26*w46);
  /* #1013: @25 = (@25+@46) */
  w25 += w46;
  /* #1014: @27 = (@14*@27) */
  w27  = (w14*w27);
  /* #1015: @27 = (@27*@61) */
  w27 *= w61;
  /* #1016: @27 = (@27/@16) */
  w27 /= w16;
  /* #1017: @25 = (@25-@27) */
  w25 -= w27;
  /* #1018: @26 = (@26*@57) */
  w26 *= w57;
  /* #1019: @28 = (@28+@26) */
  w28 += w26;
  /* #1020: @26 = 29 */
  w26 = 29.;
  /* #1021: @57 = 34 */
  w57 = 34.;
  /* #1022: @57 = (@57*@5) */
  w57 *= w05;
  /* #1023: @26 = (@26+@57) */
  w26 += w57;
  /* #1024: @57 = @2[@26] */
  for (rr=(&w57), cr=(&w26); rr!=(&w57)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #1025: @26 = 29 */
  w26 = 29.;
  /* #1026: @27 = 34 */
  w27 = 34.;
  /* #1027: @61 = 1 */
  w61 = 1.;
  /* #1028: @61 = (@61+@5) */
  w61 += w05;
  /* #1029: @27 = (@27*@61) */
  w27 *= w61;
  /* #1030: @26 = (@26+@27) */
  w26 += w27;
  /* #1031: @27 = @2[@26] */
  for (rr=(&w27), cr=(&w26); rr!=(&w27)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #1032: @27 = (@27-@57) */
  w27 -= w57;
  /* #1033: @27 = (@9*@27) */
  w27  = (w09*w27);
  /* #1034: @57 = (@57+@27) */
  w57 += w27;
  /* #1035: @27 = 30 */
  w27 = 30.;
  /* #1036: @26 = 34 */
  w26 = 34.;
  /* #1037: @26 = (@26*@5) */
  w26 *= w05;
  /* #1038: @27 = (@27+@26) */
  w27 += w26;
  /* #1039: @26 = @2[@27] */
  for (rr=(&w26), cr=(&w27); rr!=(&w26)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #1040: @27 = 30 */
  w27 = 30.;
  /* #1041: @61 = 34 */
  w61 = 34.;
  /* #1042: @46 = 1 */
  w46 = 1.;
  /* #1043: @46 = (@46+@5) */
  w46 += w05;
  /* #1044: @61 = (@61*@46) */
  w61 *= w46;
  /* #1045: @27 = (@27+@61) */
  w27 += w61;
  /* #1046: @61 = @2[@27] */
  for (rr=(&w61), cr=(&w27); rr!=(&w61)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #1047: @61 = (@61-@26) */
  w61 -= w26;
  /* #1048: @61 = (@9*@61) */
  w61  = (w09*w61);
  /* #1049: @26 = (@26+@61) */
  w26 += w61;
  /* #1050: @61 = 31 */
  w61 = 31.;
  /* #1051: @27 = 34 */
  w27 = 34.;
  /* #1052: @27 = (@27*@5) */
  w27 *= w05;
  /* #1053: @61 = (@61+@27) */
  w61 += w27;
  /* #1054: @27 = @2[@61] */
  for (rr=(&w27), cr=(&w61); rr!=(&w27)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #1055: @61 = 31 */
  w61 = 31.;
  /* #1056: @46 = 34 */
  w46 = 34.;
  /* #1057: @22 = 1 */
  w22 = 1.;
  /* #1058: @22 = (@22+@5) */
  w22 += w05;
  /* #1059: @46 = (@46*@22) */
  w46 *= w22;
  /* #1060: @61 = (@61+@46) */
  w61 += w46;
  /* #1061: @46 = @2[@61] */
  for (rr=(&w46), cr=(&w61); rr!=(&w46)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #1062: @46 = (@46-@27) */
  w46 -= w27;
  /* #1063: @9 = (@9*@46) */
  w09 *= w46;
  /* #1064: @27 = (@27+@9) */
  w27 += w09;
  /* #1065: @9 = 0 */
  w09 = 0.;
  /* #1066: {@46, NULL, @61, @22, NULL, NULL, NULL} = wheel_rail_spatial_contact_outputs(@58, @4, @70, @19, @17, @25, @28, @23, @30, @14, @57, @26, @27, @9, @34, @36) */
  arg1[0]=(&w58);
  arg1[1]=(&w04);
  arg1[2]=(&w70);
  arg1[3]=(&w19);
  arg1[4]=(&w17);
  arg1[5]=(&w25);
  arg1[6]=(&w28);
  arg1[7]=(&w23);
  arg1[8]=(&w30);
  arg1[9]=(&w14);
  arg1[10]=(&w57);
  arg1[11]=(&w26);
  arg1[12]=(&w27);
  arg1[13]=(&w09);
  arg1[14]=(&w34);
  arg1[15]=(&w36);
  res1[0]=(&w46);
  res1[1]=0;
  res1[2]=(&w61);
  res1[3]=(&w22);
  res1[4]=0;
  res1[5]=0;
  res1[6]=0;
  if (casadi_f7(arg1, res1, iw, w, 0)) return 1;
  /* #1067: @32 = (@32*@22) */
  w32 *= w22;
  /* #1068: @58 = (@0+@32) */
  w58  = (w00+w32);
  /* #1069: @4 = -0.5 */
  w04 = -5.0000000000000000e-01;
  /* #1070: @4 = (@4*@39) */
  w04 *= w39;
  /* #1071: @58 = (@58+@4) */
  w58 += w04;
  /* #1072: @4 = -0.5 */
  w04 = -5.0000000000000000e-01;
  /* #1073: @4 = (@4*@44) */
  w04 *= w44;
  /* #1074: @58 = (@58+@4) */
  w58 += w04;
  /* #1075: @4 = 1e-06 */
  w04 = 9.9999999999999995e-07;
  /* #1076: @70 = 0.5 */
  w70 = 5.0000000000000000e-01;
  /* #1077: @70 = (@70*@39) */
  w70 *= w39;
  /* #1078: @4 = (@4+@70) */
  w04 += w70;
  /* #1079: @39 = 0.5 */
  w39 = 5.0000000000000000e-01;
  /* #1080: @39 = (@39*@44) */
  w39 *= w44;
  /* #1081: @4 = (@4+@39) */
  w04 += w39;
  /* #1082: @4 = (@4+@0) */
  w04 += w00;
  /* #1083: @4 = (@4+@32) */
  w04 += w32;
  /* #1084: @58 = (@58/@4) */
  w58 /= w04;
  /* #1085: output[0][6] = @58 */
  if (res[0]) res[0][6] = w58;
  /* #1086: @58 = 0.5 */
  w58 = 5.0000000000000000e-01;
  /* #1087: @32 = -1 */
  w32 = -1.;
  /* #1088: @0 = 33 */
  w00 = 33.;
  /* #1089: @44 = 34 */
  w44 = 34.;
  /* #1090: @44 = (@44*@3) */
  w44 *= w03;
  /* #1091: @0 = (@0+@44) */
  w00 += w44;
  /* #1092: @44 = @2[@0] */
  for (rr=(&w44), cr=(&w00); rr!=(&w44)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #1093: @0 = 33 */
  w00 = 33.;
  /* #1094: @19 = 34 */
  w19 = 34.;
  /* #1095: @17 = 1 */
  w17 = 1.;
  /* #1096: @17 = (@17+@3) */
  w17 += w03;
  /* #1097: @19 = (@19*@17) */
  w19 *= w17;
  /* #1098: @0 = (@0+@19) */
  w00 += w19;
  /* #1099: @19 = @2[@0] */
  for (rr=(&w19), cr=(&w00); rr!=(&w19)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #1100: @19 = (@19-@44) */
  w19 -= w44;
  /* #1101: @19 = (@20*@19) */
  w19  = (w20*w19);
  /* #1102: @44 = (@44+@19) */
  w44 += w19;
  /* #1103: @19 = 16 */
  w19 = 16.;
  /* #1104: @0 = 34 */
  w00 = 34.;
  /* #1105: @0 = (@0*@3) */
  w00 *= w03;
  /* #1106: @19 = (@19+@0) */
  w19 += w00;
  /* #1107: @0 = @2[@19] */
  for (rr=(&w00), cr=(&w19); rr!=(&w00)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #1108: @19 = 16 */
  w19 = 16.;
  /* #1109: @17 = 34 */
  w17 = 34.;
  /* #1110: @25 = 1 */
  w25 = 1.;
  /* #1111: @25 = (@25+@3) */
  w25 += w03;
  /* #1112: @17 = (@17*@25) */
  w17 *= w25;
  /* #1113: @19 = (@19+@17) */
  w19 += w17;
  /* #1114: @17 = @2[@19] */
  for (rr=(&w17), cr=(&w19); rr!=(&w17)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #1115: @17 = (@17-@0) */
  w17 -= w00;
  /* #1116: @17 = (@20*@17) */
  w17  = (w20*w17);
  /* #1117: @0 = (@0+@17) */
  w00 += w17;
  /* #1118: @0 = (@44-@0) */
  w00  = (w44-w00);
  /* #1119: @0 = (@0-@24) */
  w00 -= w24;
  /* #1120: @17 = 32 */
  w17 = 32.;
  /* #1121: @19 = 34 */
  w19 = 34.;
  /* #1122: @19 = (@19*@3) */
  w19 *= w03;
  /* #1123: @17 = (@17+@19) */
  w17 += w19;
  /* #1124: @19 = @2[@17] */
  for (rr=(&w19), cr=(&w17); rr!=(&w19)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #1125: @17 = 32 */
  w17 = 32.;
  /* #1126: @25 = 34 */
  w25 = 34.;
  /* #1127: @28 = 1 */
  w28 = 1.;
  /* #1128: @28 = (@28+@3) */
  w28 += w03;
  /* #1129: @25 = (@25*@28) */
  w25 *= w28;
  /* #1130: @17 = (@17+@25) */
  w17 += w25;
  /* #1131: @25 = @2[@17] */
  for (rr=(&w25), cr=(&w17); rr!=(&w25)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #1132: @25 = (@25-@19) */
  w25 -= w19;
  /* #1133: @25 = (@20*@25) */
  w25  = (w20*w25);
  /* #1134: @19 = (@19+@25) */
  w19 += w25;
  /* #1135: @31 = (@31-@19) */
  w31 -= w19;
  /* #1136: @19 = 19 */
  w19 = 19.;
  /* #1137: @25 = 34 */
  w25 = 34.;
  /* #1138: @25 = (@25*@3) */
  w25 *= w03;
  /* #1139: @19 = (@19+@25) */
  w19 += w25;
  /* #1140: @25 = @2[@19] */
  for (rr=(&w25), cr=(&w19); rr!=(&w25)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #1141: @19 = 19 */
  w19 = 19.;
  /* #1142: @17 = 34 */
  w17 = 34.;
  /* #1143: @28 = 1 */
  w28 = 1.;
  /* #1144: @28 = (@28+@3) */
  w28 += w03;
  /* #1145: @17 = (@17*@28) */
  w17 *= w28;
  /* #1146: @19 = (@19+@17) */
  w19 += w17;
  /* #1147: @17 = @2[@19] */
  for (rr=(&w17), cr=(&w19); rr!=(&w17)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #1148: @17 = (@17-@25) */
  w17 -= w25;
  /* #1149: @17 = (@20*@17) */
  w17  = (w20*w17);
  /* #1150: @25 = (@25+@17) */
  w25 += w17;
  /* #1151: @17 = (@25-@15) */
  w17  = (w25-w15);
  /* #1152: @19 = 17 */
  w19 = 17.;
  /* #1153: @28 = 34 */
  w28 = 34.;
  /* #1154: @28 = (@28*@3) */
  w28 *= w03;
  /* #1155: @19 = (@19+@28) */
  w19 += w28;
  /* #1156: @28 = @2[@19] */
  for (rr=(&w28), cr=(&w19); rr!=(&w28)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #1157: @19 = 17 */
  w19 = 17.;
  /* #1158: @23 = 34 */
  w23 = 34.;
  /* #1159: @30 = 1 */
  w30 = 1.;
  /* #1160: @30 = (@30+@3) */
  w30 += w03;
  /* #1161: @23 = (@23*@30) */
  w23 *= w30;
  /* #1162: @19 = (@19+@23) */
  w19 += w23;
  /* #1163: @23 = @2[@19] */
  for (rr=(&w23), cr=(&w19); rr!=(&w23)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #1164: @23 = (@23-@28) */
  w23 -= w28;
  /* #1165: @23 = (@20*@23) */
  w23  = (w20*w23);
  /* #1166: @28 = (@28+@23) */
  w28 += w23;
  /* #1167: @23 = (@16+@28) */
  w23  = (w16+w28);
  /* #1168: @19 = 18 */
  w19 = 18.;
  /* #1169: @30 = 34 */
  w30 = 34.;
  /* #1170: @30 = (@30*@3) */
  w30 *= w03;
  /* #1171: @19 = (@19+@30) */
  w19 += w30;
  /* #1172: @30 = @2[@19] */
  for (rr=(&w30), cr=(&w19); rr!=(&w30)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #1173: @19 = 18 */
  w19 = 18.;
  /* #1174: @57 = 34 */
  w57 = 34.;
  /* #1175: @26 = 1 */
  w26 = 1.;
  /* #1176: @26 = (@26+@3) */
  w26 += w03;
  /* #1177: @57 = (@57*@26) */
  w57 *= w26;
  /* #1178: @19 = (@19+@57) */
  w19 += w57;
  /* #1179: @57 = @2[@19] */
  for (rr=(&w57), cr=(&w19); rr!=(&w57)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #1180: @57 = (@57-@30) */
  w57 -= w30;
  /* #1181: @57 = (@20*@57) */
  w57  = (w20*w57);
  /* #1182: @30 = (@30+@57) */
  w30 += w57;
  /* #1183: @57 = tan(@30) */
  w57 = tan( w30 );
  /* #1184: @57 = (@23*@57) */
  w57  = (w23*w57);
  /* #1185: @17 = (@17+@57) */
  w17 += w57;
  /* #1186: @17 = (@31*@17) */
  w17  = (w31*w17);
  /* #1187: @0 = (@0-@17) */
  w00 -= w17;
  /* #1188: @17 = 20 */
  w17 = 20.;
  /* #1189: @57 = 34 */
  w57 = 34.;
  /* #1190: @57 = (@57*@3) */
  w57 *= w03;
  /* #1191: @17 = (@17+@57) */
  w17 += w57;
  /* #1192: @57 = @2[@17] */
  for (rr=(&w57), cr=(&w17); rr!=(&w57)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #1193: @17 = 20 */
  w17 = 20.;
  /* #1194: @19 = 34 */
  w19 = 34.;
  /* #1195: @26 = 1 */
  w26 = 1.;
  /* #1196: @26 = (@26+@3) */
  w26 += w03;
  /* #1197: @19 = (@19*@26) */
  w19 *= w26;
  /* #1198: @17 = (@17+@19) */
  w17 += w19;
  /* #1199: @19 = @2[@17] */
  for (rr=(&w19), cr=(&w17); rr!=(&w19)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #1200: @19 = (@19-@57) */
  w19 -= w57;
  /* #1201: @19 = (@20*@19) */
  w19  = (w20*w19);
  /* #1202: @57 = (@57+@19) */
  w57 += w19;
  /* #1203: @19 = 1 */
  w19 = 1.;
  /* #1204: @28 = (@28+@16) */
  w28 += w16;
  /* #1205: @17 = (@28/@16) */
  w17  = (w28/w16);
  /* #1206: @19 = (@19-@17) */
  w19 -= w17;
  /* #1207: @19 = (@14*@19) */
  w19  = (w14*w19);
  /* #1208: @19 = (@35+@19) */
  w19  = (w35+w19);
  /* #1209: @17 = (@50*@23) */
  w17  = (w50*w23);
  /* #1210: @19 = (@19-@17) */
  w19 -= w17;
  /* #1211: @17 = (@25-@15) */
  w17  = (w25-w15);
  /* #1212: @26 = (@51*@17) */
  w26  = (w51*w17);
  /* #1213: @19 = (@19-@26) */
  w19 -= w26;
  /* #1214: @23 = (@54*@23) */
  w23  = (w54*w23);
  /* #1215: @23 = (@53+@23) */
  w23  = (w53+w23);
  /* #1216: @26 = (@14*@55) */
  w26  = (w14*w55);
  /* #1217: @26 = (@26*@28) */
  w26 *= w28;
  /* #1218: @26 = (@26/@16) */
  w26 /= w16;
  /* #1219: @23 = (@23-@26) */
  w23 -= w26;
  /* #1220: @17 = (@54*@17) */
  w17  = (w54*w17);
  /* #1221: @17 = (@56+@17) */
  w17  = (w56+w17);
  /* #1222: @26 = 21 */
  w26 = 21.;
  /* #1223: @27 = 34 */
  w27 = 34.;
  /* #1224: @27 = (@27*@3) */
  w27 *= w03;
  /* #1225: @26 = (@26+@27) */
  w26 += w27;
  /* #1226: @27 = @2[@26] */
  for (rr=(&w27), cr=(&w26); rr!=(&w27)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #1227: @26 = 21 */
  w26 = 21.;
  /* #1228: @9 = 34 */
  w09 = 34.;
  /* #1229: @5 = 1 */
  w05 = 1.;
  /* #1230: @5 = (@5+@3) */
  w05 += w03;
  /* #1231: @9 = (@9*@5) */
  w09 *= w05;
  /* #1232: @26 = (@26+@9) */
  w26 += w09;
  /* #1233: @9 = @2[@26] */
  for (rr=(&w09), cr=(&w26); rr!=(&w09)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #1234: @9 = (@9-@27) */
  w09 -= w27;
  /* #1235: @9 = (@20*@9) */
  w09  = (w20*w09);
  /* #1236: @27 = (@27+@9) */
  w27 += w09;
  /* #1237: @9 = 22 */
  w09 = 22.;
  /* #1238: @26 = 34 */
  w26 = 34.;
  /* #1239: @26 = (@26*@3) */
  w26 *= w03;
  /* #1240: @9 = (@9+@26) */
  w09 += w26;
  /* #1241: @26 = @2[@9] */
  for (rr=(&w26), cr=(&w09); rr!=(&w26)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #1242: @9 = 22 */
  w09 = 22.;
  /* #1243: @5 = 34 */
  w05 = 34.;
  /* #1244: @69 = 1 */
  w69 = 1.;
  /* #1245: @69 = (@69+@3) */
  w69 += w03;
  /* #1246: @5 = (@5*@69) */
  w05 *= w69;
  /* #1247: @9 = (@9+@5) */
  w09 += w05;
  /* #1248: @5 = @2[@9] */
  for (rr=(&w05), cr=(&w09); rr!=(&w05)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #1249: @5 = (@5-@26) */
  w05 -= w26;
  /* #1250: @5 = (@20*@5) */
  w05  = (w20*w05);
  /* #1251: @26 = (@26+@5) */
  w26 += w05;
  /* #1252: @5 = 23 */
  w05 = 23.;
  /* #1253: @9 = 34 */
  w09 = 34.;
  /* #1254: @9 = (@9*@3) */
  w09 *= w03;
  /* #1255: @5 = (@5+@9) */
  w05 += w09;
  /* #1256: @9 = @2[@5] */
  for (rr=(&w09), cr=(&w05); rr!=(&w09)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #1257: @5 = 23 */
  w05 = 23.;
  /* #1258: @69 = 34 */
  w69 = 34.;
  /* #1259: @6 = 1 */
  w06 = 1.;
  /* #1260: @6 = (@6+@3) */
  w06 += w03;
  /* #1261: @69 = (@69*@6) */
  w69 *= w06;
  /* #1262: @5 = (@5+@69) */
  w05 += w69;
  /* #1263: @69 = @2[@5] */
  for (rr=(&w69), cr=(&w05); rr!=(&w69)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #1264: @69 = (@69-@9) */
  w69 -= w09;
  /* #1265: @69 = (@20*@69) */
  w69  = (w20*w69);
  /* #1266: @9 = (@9+@69) */
  w09 += w69;
  /* #1267: @69 = 0 */
  w69 = 0.;
  /* #1268: {@5, NULL, @6, @10, @71, @73, @79} = wheel_rail_spatial_contact_outputs(@32, @0, @30, @57, @19, @23, @17, @51, @29, @14, @27, @26, @9, @69, @34, @36) */
  arg1[0]=(&w32);
  arg1[1]=(&w00);
  arg1[2]=(&w30);
  arg1[3]=(&w57);
  arg1[4]=(&w19);
  arg1[5]=(&w23);
  arg1[6]=(&w17);
  arg1[7]=(&w51);
  arg1[8]=(&w29);
  arg1[9]=(&w14);
  arg1[10]=(&w27);
  arg1[11]=(&w26);
  arg1[12]=(&w09);
  arg1[13]=(&w69);
  arg1[14]=(&w34);
  arg1[15]=(&w36);
  res1[0]=(&w05);
  res1[1]=0;
  res1[2]=(&w06);
  res1[3]=(&w10);
  res1[4]=(&w71);
  res1[5]=(&w73);
  res1[6]=(&w79);
  if (casadi_f7(arg1, res1, iw, w, 0)) return 1;
  /* #1269: @58 = (@58*@10) */
  w58 *= w10;
  /* #1270: @32 = 0.5 */
  w32 = 5.0000000000000000e-01;
  /* #1271: @0 = -1 */
  w00 = -1.;
  /* #1272: @57 = 24 */
  w57 = 24.;
  /* #1273: @19 = 34 */
  w19 = 34.;
  /* #1274: @19 = (@19*@3) */
  w19 *= w03;
  /* #1275: @57 = (@57+@19) */
  w57 += w19;
  /* #1276: @19 = @2[@57] */
  for (rr=(&w19), cr=(&w57); rr!=(&w19)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #1277: @57 = 24 */
  w57 = 24.;
  /* #1278: @23 = 34 */
  w23 = 34.;
  /* #1279: @17 = 1 */
  w17 = 1.;
  /* #1280: @17 = (@17+@3) */
  w17 += w03;
  /* #1281: @23 = (@23*@17) */
  w23 *= w17;
  /* #1282: @57 = (@57+@23) */
  w57 += w23;
  /* #1283: @23 = @2[@57] */
  for (rr=(&w23), cr=(&w57); rr!=(&w23)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #1284: @23 = (@23-@19) */
  w23 -= w19;
  /* #1285: @23 = (@20*@23) */
  w23  = (w20*w23);
  /* #1286: @19 = (@19+@23) */
  w19 += w23;
  /* #1287: @44 = (@44-@19) */
  w44 -= w19;
  /* #1288: @44 = (@44-@24) */
  w44 -= w24;
  /* #1289: @24 = 27 */
  w24 = 27.;
  /* #1290: @19 = 34 */
  w19 = 34.;
  /* #1291: @19 = (@19*@3) */
  w19 *= w03;
  /* #1292: @24 = (@24+@19) */
  w24 += w19;
  /* #1293: @19 = @2[@24] */
  for (rr=(&w19), cr=(&w24); rr!=(&w19)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #1294: @24 = 27 */
  w24 = 27.;
  /* #1295: @23 = 34 */
  w23 = 34.;
  /* #1296: @57 = 1 */
  w57 = 1.;
  /* #1297: @57 = (@57+@3) */
  w57 += w03;
  /* #1298: @23 = (@23*@57) */
  w23 *= w57;
  /* #1299: @24 = (@24+@23) */
  w24 += w23;
  /* #1300: @23 = @2[@24] */
  for (rr=(&w23), cr=(&w24); rr!=(&w23)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #1301: @23 = (@23-@19) */
  w23 -= w19;
  /* #1302: @23 = (@20*@23) */
  w23  = (w20*w23);
  /* #1303: @19 = (@19+@23) */
  w19 += w23;
  /* #1304: @23 = (@19-@15) */
  w23  = (w19-w15);
  /* #1305: @24 = 25 */
  w24 = 25.;
  /* #1306: @57 = 34 */
  w57 = 34.;
  /* #1307: @57 = (@57*@3) */
  w57 *= w03;
  /* #1308: @24 = (@24+@57) */
  w24 += w57;
  /* #1309: @57 = @2[@24] */
  for (rr=(&w57), cr=(&w24); rr!=(&w57)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #1310: @24 = 25 */
  w24 = 25.;
  /* #1311: @17 = 34 */
  w17 = 34.;
  /* #1312: @27 = 1 */
  w27 = 1.;
  /* #1313: @27 = (@27+@3) */
  w27 += w03;
  /* #1314: @17 = (@17*@27) */
  w17 *= w27;
  /* #1315: @24 = (@24+@17) */
  w24 += w17;
  /* #1316: @17 = @2[@24] */
  for (rr=(&w17), cr=(&w24); rr!=(&w17)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #1317: @17 = (@17-@57) */
  w17 -= w57;
  /* #1318: @17 = (@20*@17) */
  w17  = (w20*w17);
  /* #1319: @57 = (@57+@17) */
  w57 += w17;
  /* #1320: @17 = (@16+@57) */
  w17  = (w16+w57);
  /* #1321: @24 = 26 */
  w24 = 26.;
  /* #1322: @27 = 34 */
  w27 = 34.;
  /* #1323: @27 = (@27*@3) */
  w27 *= w03;
  /* #1324: @24 = (@24+@27) */
  w24 += w27;
  /* #1325: @27 = @2[@24] */
  for (rr=(&w27), cr=(&w24); rr!=(&w27)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #1326: @24 = 26 */
  w24 = 26.;
  /* #1327: @26 = 34 */
  w26 = 34.;
  /* #1328: @9 = 1 */
  w09 = 1.;
  /* #1329: @9 = (@9+@3) */
  w09 += w03;
  /* #1330: @26 = (@26*@9) */
  w26 *= w09;
  /* #1331: @24 = (@24+@26) */
  w24 += w26;
  /* #1332: @26 = @2[@24] */
  for (rr=(&w26), cr=(&w24); rr!=(&w26)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #1333: @26 = (@26-@27) */
  w26 -= w27;
  /* #1334: @26 = (@20*@26) */
  w26  = (w20*w26);
  /* #1335: @27 = (@27+@26) */
  w27 += w26;
  /* #1336: @26 = tan(@27) */
  w26 = tan( w27 );
  /* #1337: @26 = (@17*@26) */
  w26  = (w17*w26);
  /* #1338: @23 = (@23+@26) */
  w23 += w26;
  /* #1339: @31 = (@31*@23) */
  w31 *= w23;
  /* #1340: @44 = (@44-@31) */
  w44 -= w31;
  /* #1341: @31 = 28 */
  w31 = 28.;
  /* #1342: @23 = 34 */
  w23 = 34.;
  /* #1343: @23 = (@23*@3) */
  w23 *= w03;
  /* #1344: @31 = (@31+@23) */
  w31 += w23;
  /* #1345: @23 = @2[@31] */
  for (rr=(&w23), cr=(&w31); rr!=(&w23)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #1346: @31 = 28 */
  w31 = 28.;
  /* #1347: @26 = 34 */
  w26 = 34.;
  /* #1348: @24 = 1 */
  w24 = 1.;
  /* #1349: @24 = (@24+@3) */
  w24 += w03;
  /* #1350: @26 = (@26*@24) */
  w26 *= w24;
  /* #1351: @31 = (@31+@26) */
  w31 += w26;
  /* #1352: @26 = @2[@31] */
  for (rr=(&w26), cr=(&w31); rr!=(&w26)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #1353: @26 = (@26-@23) */
  w26 -= w23;
  /* #1354: @26 = (@20*@26) */
  w26  = (w20*w26);
  /* #1355: @23 = (@23+@26) */
  w23 += w26;
  /* #1356: @26 = 1 */
  w26 = 1.;
  /* #1357: @57 = (@57+@16) */
  w57 += w16;
  /* #1358: @31 = (@57/@16) */
  w31  = (w57/w16);
  /* #1359: @26 = (@26-@31) */
  w26 -= w31;
  /* #1360: @26 = (@14*@26) */
  w26  = (w14*w26);
  /* #1361: @35 = (@35+@26) */
  w35 += w26;
  /* #1362: @50 = (@50*@17) */
  w50 *= w17;
  /* #1363: @35 = (@35-@50) */
  w35 -= w50;
  /* #1364: @19 = (@19-@15) */
  w19 -= w15;
  /* #1365: @50 = (@51*@19) */
  w50  = (w51*w19);
  /* #1366: @35 = (@35-@50) */
  w35 -= w50;
  /* #1367: @17 = (@54*@17) */
  w17  = (w54*w17);
  /* #1368: @53 = (@53+@17) */
  w53 += w17;
  /* #1369: @55 = (@14*@55) */
  w55  = (w14*w55);
  /* #1370: @55 = (@55*@57) */
  w55 *= w57;
  /* #1371: @55 = (@55/@16) */
  w55 /= w16;
  /* #1372: @53 = (@53-@55) */
  w53 -= w55;
  /* #1373: @54 = (@54*@19) */
  w54 *= w19;
  /* #1374: @56 = (@56+@54) */
  w56 += w54;
  /* #1375: @54 = 29 */
  w54 = 29.;
  /* #1376: @19 = 34 */
  w19 = 34.;
  /* #1377: @19 = (@19*@3) */
  w19 *= w03;
  /* #1378: @54 = (@54+@19) */
  w54 += w19;
  /* #1379: @19 = @2[@54] */
  for (rr=(&w19), cr=(&w54); rr!=(&w19)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #1380: @54 = 29 */
  w54 = 29.;
  /* #1381: @55 = 34 */
  w55 = 34.;
  /* #1382: @16 = 1 */
  w16 = 1.;
  /* #1383: @16 = (@16+@3) */
  w16 += w03;
  /* #1384: @55 = (@55*@16) */
  w55 *= w16;
  /* #1385: @54 = (@54+@55) */
  w54 += w55;
  /* #1386: @55 = @2[@54] */
  for (rr=(&w55), cr=(&w54); rr!=(&w55)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #1387: @55 = (@55-@19) */
  w55 -= w19;
  /* #1388: @55 = (@20*@55) */
  w55  = (w20*w55);
  /* #1389: @19 = (@19+@55) */
  w19 += w55;
  /* #1390: @55 = 30 */
  w55 = 30.;
  /* #1391: @54 = 34 */
  w54 = 34.;
  /* #1392: @54 = (@54*@3) */
  w54 *= w03;
  /* #1393: @55 = (@55+@54) */
  w55 += w54;
  /* #1394: @54 = @2[@55] */
  for (rr=(&w54), cr=(&w55); rr!=(&w54)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #1395: @55 = 30 */
  w55 = 30.;
  /* #1396: @16 = 34 */
  w16 = 34.;
  /* #1397: @57 = 1 */
  w57 = 1.;
  /* #1398: @57 = (@57+@3) */
  w57 += w03;
  /* #1399: @16 = (@16*@57) */
  w16 *= w57;
  /* #1400: @55 = (@55+@16) */
  w55 += w16;
  /* #1401: @16 = @2[@55] */
  for (rr=(&w16), cr=(&w55); rr!=(&w16)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #1402: @16 = (@16-@54) */
  w16 -= w54;
  /* #1403: @16 = (@20*@16) */
  w16  = (w20*w16);
  /* #1404: @54 = (@54+@16) */
  w54 += w16;
  /* #1405: @16 = 31 */
  w16 = 31.;
  /* #1406: @55 = 34 */
  w55 = 34.;
  /* #1407: @55 = (@55*@3) */
  w55 *= w03;
  /* #1408: @16 = (@16+@55) */
  w16 += w55;
  /* #1409: @55 = @2[@16] */
  for (rr=(&w55), cr=(&w16); rr!=(&w55)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #1410: @16 = 31 */
  w16 = 31.;
  /* #1411: @57 = 34 */
  w57 = 34.;
  /* #1412: @17 = 1 */
  w17 = 1.;
  /* #1413: @17 = (@17+@3) */
  w17 += w03;
  /* #1414: @57 = (@57*@17) */
  w57 *= w17;
  /* #1415: @16 = (@16+@57) */
  w16 += w57;
  /* #1416: @57 = @2[@16] */
  for (rr=(&w57), cr=(&w16); rr!=(&w57)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr02[i] : casadi_nan; }
  /* #1417: @57 = (@57-@55) */
  w57 -= w55;
  /* #1418: @20 = (@20*@57) */
  w20 *= w57;
  /* #1419: @55 = (@55+@20) */
  w55 += w20;
  /* #1420: @20 = 0 */
  w20 = 0.;
  /* #1421: {@57, NULL, @16, @17, NULL, NULL, NULL} = wheel_rail_spatial_contact_outputs(@0, @44, @27, @23, @35, @53, @56, @51, @29, @14, @19, @54, @55, @20, @34, @36) */
  arg1[0]=(&w00);
  arg1[1]=(&w44);
  arg1[2]=(&w27);
  arg1[3]=(&w23);
  arg1[4]=(&w35);
  arg1[5]=(&w53);
  arg1[6]=(&w56);
  arg1[7]=(&w51);
  arg1[8]=(&w29);
  arg1[9]=(&w14);
  arg1[10]=(&w19);
  arg1[11]=(&w54);
  arg1[12]=(&w55);
  arg1[13]=(&w20);
  arg1[14]=(&w34);
  arg1[15]=(&w36);
  res1[0]=(&w57);
  res1[1]=0;
  res1[2]=(&w16);
  res1[3]=(&w17);
  res1[4]=0;
  res1[5]=0;
  res1[6]=0;
  if (casadi_f7(arg1, res1, iw, w, 0)) return 1;
  /* #1422: @32 = (@32*@17) */
  w32 *= w17;
  /* #1423: @0 = (@58+@32) */
  w00  = (w58+w32);
  /* #1424: @44 = -0.5 */
  w44 = -5.0000000000000000e-01;
  /* #1425: @44 = (@44*@63) */
  w44 *= w63;
  /* #1426: @0 = (@0+@44) */
  w00 += w44;
  /* #1427: @44 = -0.5 */
  w44 = -5.0000000000000000e-01;
  /* #1428: @44 = (@44*@68) */
  w44 *= w68;
  /* #1429: @0 = (@0+@44) */
  w00 += w44;
  /* #1430: @44 = 1e-06 */
  w44 = 9.9999999999999995e-07;
  /* #1431: @27 = 0.5 */
  w27 = 5.0000000000000000e-01;
  /* #1432: @27 = (@27*@63) */
  w27 *= w63;
  /* #1433: @44 = (@44+@27) */
  w44 += w27;
  /* #1434: @63 = 0.5 */
  w63 = 5.0000000000000000e-01;
  /* #1435: @63 = (@63*@68) */
  w63 *= w68;
  /* #1436: @44 = (@44+@63) */
  w44 += w63;
  /* #1437: @44 = (@44+@58) */
  w44 += w58;
  /* #1438: @44 = (@44+@32) */
  w44 += w32;
  /* #1439: @0 = (@0/@44) */
  w00 /= w44;
  /* #1440: output[0][7] = @0 */
  if (res[0]) res[0][7] = w00;
  /* #1441: output[0][8] = @37 */
  if (res[0]) res[0][8] = w37;
  /* #1442: output[0][9] = @60 */
  if (res[0]) res[0][9] = w60;
  /* #1443: output[0][10] = @33 */
  if (res[0]) res[0][10] = w33;
  /* #1444: output[0][11] = @59 */
  if (res[0]) res[0][11] = w59;
  /* #1445: output[0][12] = @40 */
  if (res[0]) res[0][12] = w40;
  /* #1446: output[0][13] = @64 */
  if (res[0]) res[0][13] = w64;
  /* #1447: output[0][14] = @41 */
  if (res[0]) res[0][14] = w41;
  /* #1448: output[0][15] = @65 */
  if (res[0]) res[0][15] = w65;
  /* #1449: output[0][16] = @42 */
  if (res[0]) res[0][16] = w42;
  /* #1450: output[0][17] = @66 */
  if (res[0]) res[0][17] = w66;
  /* #1451: output[0][18] = @18 */
  if (res[0]) res[0][18] = w18;
  /* #1452: output[0][19] = @48 */
  if (res[0]) res[0][19] = w48;
  /* #1453: output[0][20] = @11 */
  if (res[0]) res[0][20] = w11;
  /* #1454: output[0][21] = @12 */
  if (res[0]) res[0][21] = w12;
  /* #1455: output[0][22] = @13 */
  if (res[0]) res[0][22] = w13;
  /* #1456: output[0][23] = @47 */
  if (res[0]) res[0][23] = w47;
  /* #1457: @47 = (@75+@22) */
  w47  = (w75+w22);
  /* #1458: output[0][24] = @47 */
  if (res[0]) res[0][24] = w47;
  /* #1459: @47 = (@10+@17) */
  w47  = (w10+w17);
  /* #1460: output[0][25] = @47 */
  if (res[0]) res[0][25] = w47;
  /* #1461: @47 = (@74+@61) */
  w47  = (w74+w61);
  /* #1462: output[0][26] = @47 */
  if (res[0]) res[0][26] = w47;
  /* #1463: @13 = (@6+@16) */
  w13  = (w06+w16);
  /* #1464: output[0][27] = @13 */
  if (res[0]) res[0][27] = w13;
  /* #1465: @12 = 1e-06 */
  w12 = 9.9999999999999995e-07;
  /* #1466: @12 = (@12+@75) */
  w12 += w75;
  /* #1467: @12 = (@12+@22) */
  w12 += w22;
  /* #1468: @47 = (@47/@12) */
  w47 /= w12;
  /* #1469: output[0][28] = @47 */
  if (res[0]) res[0][28] = w47;
  /* #1470: @47 = 1e-06 */
  w47 = 9.9999999999999995e-07;
  /* #1471: @47 = (@47+@10) */
  w47 += w10;
  /* #1472: @47 = (@47+@17) */
  w47 += w17;
  /* #1473: @13 = (@13/@47) */
  w13 /= w47;
  /* #1474: output[0][29] = @13 */
  if (res[0]) res[0][29] = w13;
  /* #1475: @70 = (@70+@39) */
  w70 += w39;
  /* #1476: @39 = -0.5 */
  w39 = -5.0000000000000000e-01;
  /* #1477: @39 = (@39*@75) */
  w39 *= w75;
  /* #1478: @70 = (@70+@39) */
  w70 += w39;
  /* #1479: @39 = -0.5 */
  w39 = -5.0000000000000000e-01;
  /* #1480: @39 = (@39*@22) */
  w39 *= w22;
  /* #1481: @70 = (@70+@39) */
  w70 += w39;
  /* #1482: @70 = (@70/@4) */
  w70 /= w04;
  /* #1483: output[0][30] = @70 */
  if (res[0]) res[0][30] = w70;
  /* #1484: @27 = (@27+@63) */
  w27 += w63;
  /* #1485: @63 = -0.5 */
  w63 = -5.0000000000000000e-01;
  /* #1486: @63 = (@63*@10) */
  w63 *= w10;
  /* #1487: @27 = (@27+@63) */
  w27 += w63;
  /* #1488: @63 = -0.5 */
  w63 = -5.0000000000000000e-01;
  /* #1489: @63 = (@63*@17) */
  w63 *= w17;
  /* #1490: @27 = (@27+@63) */
  w27 += w63;
  /* #1491: @27 = (@27/@44) */
  w27 /= w44;
  /* #1492: output[0][31] = @27 */
  if (res[0]) res[0][31] = w27;
  /* #1493: output[0][32] = @72 */
  if (res[0]) res[0][32] = w72;
  /* #1494: output[0][33] = @5 */
  if (res[0]) res[0][33] = w05;
  /* #1495: output[0][34] = @46 */
  if (res[0]) res[0][34] = w46;
  /* #1496: output[0][35] = @57 */
  if (res[0]) res[0][35] = w57;
  /* #1497: output[0][36] = @76 */
  if (res[0]) res[0][36] = w76;
  /* #1498: output[0][37] = @71 */
  if (res[0]) res[0][37] = w71;
  /* #1499: output[0][38] = @77 */
  if (res[0]) res[0][38] = w77;
  /* #1500: output[0][39] = @73 */
  if (res[0]) res[0][39] = w73;
  /* #1501: output[0][40] = @78 */
  if (res[0]) res[0][40] = w78;
  /* #1502: output[0][41] = @79 */
  if (res[0]) res[0][41] = w79;
  /* #1503: output[0][42] = @49 */
  if (res[0]) res[0][42] = w49;
  /* #1504: output[0][43] = @30 */
  if (res[0]) res[0][43] = w30;
  /* #1505: output[0][44] = @45 */
  if (res[0]) res[0][44] = w45;
  /* #1506: output[0][45] = @25 */
  if (res[0]) res[0][45] = w25;
  /* #1507: output[0][46] = @52 */
  if (res[0]) res[0][46] = w52;
  /* #1508: output[0][47] = @28 */
  if (res[0]) res[0][47] = w28;
  /* #1509: @38 = (@38+@43) */
  w38 += w43;
  /* #1510: @38 = (@38+@74) */
  w38 += w74;
  /* #1511: @38 = (@38+@61) */
  w38 += w61;
  /* #1512: output[0][48] = @38 */
  if (res[0]) res[0][48] = w38;
  /* #1513: @62 = (@62+@67) */
  w62 += w67;
  /* #1514: @62 = (@62+@6) */
  w62 += w06;
  /* #1515: @62 = (@62+@16) */
  w62 += w16;
  /* #1516: output[0][49] = @62 */
  if (res[0]) res[0][49] = w62;
  /* #1517: output[0][50] = @8 */
  if (res[0]) res[0][50] = w08;
  /* #1518: output[0][51] = @15 */
  if (res[0]) res[0][51] = w15;
  return 0;
}

CASADI_SYMBOL_EXPORT int outputs(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f6(arg, res, iw, w, mem);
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
    case 0: return casadi_s1;
    case 1: return casadi_s1;
    case 2: return casadi_s0;
    case 3: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* outputs_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int outputs_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 20;
  if (sz_res) *sz_res = 8;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 21;
  return 0;
}

CASADI_SYMBOL_EXPORT int outputs_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 20*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 8*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 21*sizeof(casadi_real);
  return 0;
}

/* step_zhai:(carry[55],dt,parameters[8231])->(carry_next[55]) */
static int casadi_f8(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real **res1=res+1, *rr, *w1=w+16627, *w2=w+16645, w3, *w4=w+16663, *w5=w+16681, w6, *w8=w+16699;
  const casadi_real **arg1=arg+3, *cr, *cs, *wr0, *wr1, *wr2, *wr4, *wr5, *wr7;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = @0[:18] */
  wr1 = wr0+0;
  /* #2: @2 = @0[18:36] */
  wr2 = wr0+18;
  /* #3: @3 = input[1][0] */
  w3 = arg[1] ? arg[1][0] : 0;
  /* #4: @4 = (@2*@3) */
  for (i=0, rr=w4, cr=wr2; i<18; ++i) (*rr++)  = ((*cr++)*w3);
  /* #5: @1 = (@1+@4) */
  for (i=0, rr=w1, cr=wr1, cs=w4; i<18; ++i) (*rr++)  = ((*cr++)+(*cs++));
  /* #6: @4 = @0[:18] */
  wr4 = wr0+0;
  /* #7: @5 = @0[18:36] */
  wr5 = wr0+18;
  /* #8: @6 = @0[54] */
  w6 = wr0[54];
  /* #9: @6 = (@6*@3) */
  w6 *= w3;
  /* #10: @7 = input[2][0] */
  wr7 = arg[2] ? arg[2] : casadi_zeros;
  /* #11: @8 = acceleration(@4, @5, @6, @7) */
  arg1[0]=wr4;
  arg1[1]=wr5;
  arg1[2]=(&w6);
  arg1[3]=wr7;
  res1[0]=w8;
  if (casadi_f2(arg1, res1, iw, w, 0)) return 1;
  /* #12: @6 = sq(@3) */
  w6 = casadi_sq( w3 );
  /* #13: @4 = (@8*@6) */
  for (i=0, rr=w4, cr=w8; i<18; ++i) (*rr++)  = ((*cr++)*w6);
  /* #14: @1 = (@1+@4) */
  for (i=0, rr=w1, cs=w4; i<18; ++i) (*rr++) += (*cs++);
  /* #15: @6 = 0.5 */
  w6 = 5.0000000000000000e-01;
  /* #16: @4 = @0[36:54] */
  wr4 = wr0+36;
  /* #17: @5 = (@6*@4) */
  for (i=0, rr=w5, cs=wr4; i<18; ++i) (*rr++)  = (w6*(*cs++));
  /* #18: @6 = sq(@3) */
  w6 = casadi_sq( w3 );
  /* #19: @5 = (@5*@6) */
  for (i=0, rr=w5; i<18; ++i) (*rr++) *= w6;
  /* #20: @1 = (@1-@5) */
  for (i=0, rr=w1, cs=w5; i<18; ++i) (*rr++) -= (*cs++);
  /* #21: output[0][0] = @1 */
  casadi_copy(w1, 18, res[0]);
  /* #22: @6 = 1.5 */
  w6 = 1.5000000000000000e+00;
  /* #23: @1 = (@6*@8) */
  for (i=0, rr=w1, cs=w8; i<18; ++i) (*rr++)  = (w6*(*cs++));
  /* #24: @1 = (@1*@3) */
  for (i=0, rr=w1; i<18; ++i) (*rr++) *= w3;
  /* #25: @2 = (@2+@1) */
  for (i=0, rr=w2, cr=wr2, cs=w1; i<18; ++i) (*rr++)  = ((*cr++)+(*cs++));
  /* #26: @6 = 0.5 */
  w6 = 5.0000000000000000e-01;
  /* #27: @4 = (@6*@4) */
  for (i=0, rr=w4, cs=wr4; i<18; ++i) (*rr++)  = (w6*(*cs++));
  /* #28: @4 = (@4*@3) */
  for (i=0, rr=w4; i<18; ++i) (*rr++) *= w3;
  /* #29: @2 = (@2-@4) */
  for (i=0, rr=w2, cs=w4; i<18; ++i) (*rr++) -= (*cs++);
  /* #30: output[0][1] = @2 */
  if (res[0]) casadi_copy(w2, 18, res[0]+18);
  /* #31: output[0][2] = @8 */
  if (res[0]) casadi_copy(w8, 18, res[0]+36);
  /* #32: @3 = 1 */
  w3 = 1.;
  /* #33: @6 = @0[54] */
  w6 = wr0[54];
  /* #34: @3 = (@3+@6) */
  w3 += w6;
  /* #35: output[0][3] = @3 */
  if (res[0]) res[0][54] = w3;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_zhai(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f8(arg, res, iw, w, mem);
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
    case 0: return casadi_s4;
    case 1: return casadi_s0;
    case 2: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_zhai_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int step_zhai_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 29;
  if (sz_res) *sz_res = 5;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 16717;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_zhai_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 29*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 5*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 16717*sizeof(casadi_real);
  return 0;
}

/* lateral_bump_stop_outputs:(travel,lateral_bump_stop_clearance,lateral_bump_stop_stiffness)->(force_x,force_y,force_z) */
static int casadi_f11(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a0, a1, a2, a3, a4;
  a0=0.;
  if (res[0]!=0) res[0][0]=a0;
  a1=arg[2]? arg[2][0] : 0;
  a2=arg[0]? arg[0][0] : 0;
  a3=arg[1]? arg[1][0] : 0;
  a4=(a2-a3);
  a4=casadi_fmax(a0,a4);
  a3=(a3+a2);
  a3=(-a3);
  a3=casadi_fmax(a0,a3);
  a4=(a4-a3);
  a1=(a1*a4);
  a1=(-a1);
  if (res[1]!=0) res[1][0]=a1;
  if (res[2]!=0) res[2][0]=a0;
  return 0;
}

/* acceleration_outputs:(q[18],q_dot[18],time,parameters[8231])->(q_ddot[18],y[52]) */
static int casadi_f10(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real **res1=res+2, *rr, w001, w003, w004, w005, w006, w007, w008, w009, w010, w011;
  casadi_real w012, w013, w014, w015, w016, w017, w018, w019, w020, w021, w022, w024;
  casadi_real w025, w026, w027, w028, w029, w030, w031, w032, w033, w034, w036, w037;
  casadi_real w038, w039, w040, w041, w042, w043, w044, w045, w046, w047, w048, w049;
  casadi_real w050, w051, w052, w053, w054, w055, w056, w057, w058, w059, w060, w061;
  casadi_real w062, w063, w064, w065, w066, w067, w068, w069, w070, w071, w072, w073;
  casadi_real w074, w075, w076, w077, w078, w079, w080, w081, w082, w083, w084, w085;
  casadi_real w086, w087, w088, w089, w090, w091, w092, w093, w094, w095, w096, w097;
  casadi_real w098, w099, w100, w101, w102, w103, w104, w105, w106, w107, w108, w109;
  casadi_real w110, *w111=w+40, *w112=w+58, *w113=w+80;
  const casadi_real **arg1=arg+4, *cr, *cs, *wr000, *wr002, *wr023, *wr035;
  /* #0: @0 = input[0][0] */
  wr000 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = @0[3] */
  w001 = wr000[3];
  /* #2: @2 = input[3][0] */
  wr002 = arg[3] ? arg[3] : casadi_zeros;
  /* #3: @3 = @2[23] */
  w003 = wr002[23];
  /* #4: @4 = @2[12] */
  w004 = wr002[12];
  /* #5: @5 = (@3-@4) */
  w005  = (w003-w004);
  /* #6: @6 = (@1*@5) */
  w006  = (w001*w005);
  /* #7: @7 = @0[1] */
  w007 = wr000[1];
  /* #8: @6 = (@6-@7) */
  w006 -= w007;
  /* #9: @7 = @2[31] */
  w007 = wr002[31];
  /* #10: @8 = @2[32] */
  w008 = wr002[32];
  /* #11: {@9, @10, @11} = lateral_bump_stop_outputs(@6, @7, @8) */
  arg1[0]=(&w006);
  arg1[1]=(&w007);
  arg1[2]=(&w008);
  res1[0]=(&w009);
  res1[1]=(&w010);
  res1[2]=(&w011);
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #12: @6 = (-@9) */
  w006 = (- w009 );
  /* #13: @7 = (-@10) */
  w007 = (- w010 );
  /* #14: @8 = @2[1] */
  w008 = wr002[1];
  /* #15: @12 = @2[35] */
  w012 = wr002[35];
  /* #16: @13 = (@8*@12) */
  w013  = (w008*w012);
  /* #17: @13 = (@13+@11) */
  w013 += w011;
  /* #18: @13 = (-@13) */
  w013 = (- w013 );
  /* #19: @11 = -2 */
  w011 = -2.;
  /* #20: @14 = 0.5 */
  w014 = 5.0000000000000000e-01;
  /* #21: @15 = @0[5] */
  w015 = wr000[5];
  /* #22: @14 = (@14*@15) */
  w014 *= w015;
  /* #23: @16 = @2[11] */
  w016 = wr002[11];
  /* #24: @14 = (@14*@16) */
  w014 *= w016;
  /* #25: @17 = @2[9] */
  w017 = wr002[9];
  /* #26: @18 = (@17-@4) */
  w018  = (w017-w004);
  /* #27: @19 = (@1*@18) */
  w019  = (w001*w018);
  /* #28: @14 = (@14-@19) */
  w014 -= w019;
  /* #29: @11 = (@11*@14) */
  w011 *= w014;
  /* #30: @14 = -0.25 */
  w014 = -2.5000000000000000e-01;
  /* #31: @14 = (@14*@8) */
  w014 *= w008;
  /* #32: @14 = (@14*@12) */
  w014 *= w012;
  /* #33: @20 = -0.125 */
  w020 = -1.2500000000000000e-01;
  /* #34: @21 = @2[0] */
  w021 = wr002[0];
  /* #35: @20 = (@20*@21) */
  w020 *= w021;
  /* #36: @20 = (@20*@12) */
  w020 *= w012;
  /* #37: @14 = (@14+@20) */
  w014 += w020;
  /* #38: @11 = (@11*@14) */
  w011 *= w014;
  /* #39: @20 = (@4-@3) */
  w020  = (w004-w003);
  /* #40: @10 = (@10*@20) */
  w010 *= w020;
  /* #41: @11 = (@11-@10) */
  w011 -= w010;
  /* #42: @10 = -2 */
  w010 = -2.;
  /* #43: @20 = -0.5 */
  w020 = -5.0000000000000000e-01;
  /* #44: @20 = (@20*@15) */
  w020 *= w015;
  /* #45: @20 = (@20*@16) */
  w020 *= w016;
  /* #46: @20 = (@20-@19) */
  w020 -= w019;
  /* #47: @10 = (@10*@20) */
  w010 *= w020;
  /* #48: @10 = (@10*@14) */
  w010 *= w014;
  /* #49: @11 = (@11+@10) */
  w011 += w010;
  /* #50: @10 = 0.5 */
  w010 = 5.0000000000000000e-01;
  /* #51: @10 = (@10*@1) */
  w010 *= w001;
  /* #52: @10 = (@10*@21) */
  w010 *= w021;
  /* #53: @10 = (@10*@12) */
  w010 *= w012;
  /* #54: @10 = (@10*@5) */
  w010 *= w005;
  /* #55: @11 = (@11+@10) */
  w011 += w010;
  /* #56: @10 = -2 */
  w010 = -2.;
  /* #57: @20 = 0.5 */
  w020 = 5.0000000000000000e-01;
  /* #58: @20 = (@20*@15) */
  w020 *= w015;
  /* #59: @19 = @2[13] */
  w019 = wr002[13];
  /* #60: @20 = (@20*@19) */
  w020 *= w019;
  /* #61: @22 = @0[4] */
  w022 = wr000[4];
  /* #62: @18 = (@22*@18) */
  w018  = (w022*w018);
  /* #63: @20 = (@20-@18) */
  w020 -= w018;
  /* #64: @10 = (@10*@20) */
  w010 *= w020;
  /* #65: @10 = (@10*@14) */
  w010 *= w014;
  /* #66: @9 = (@9*@5) */
  w009 *= w005;
  /* #67: @10 = (@10-@9) */
  w010 -= w009;
  /* #68: @9 = -2 */
  w009 = -2.;
  /* #69: @20 = -0.5 */
  w020 = -5.0000000000000000e-01;
  /* #70: @20 = (@20*@15) */
  w020 *= w015;
  /* #71: @20 = (@20*@19) */
  w020 *= w019;
  /* #72: @20 = (@20-@18) */
  w020 -= w018;
  /* #73: @9 = (@9*@20) */
  w009 *= w020;
  /* #74: @9 = (@9*@14) */
  w009 *= w014;
  /* #75: @10 = (@10+@9) */
  w010 += w009;
  /* #76: @9 = 0.25 */
  w009 = 2.5000000000000000e-01;
  /* #77: @9 = (@9*@21) */
  w009 *= w021;
  /* #78: @9 = (@9*@12) */
  w009 *= w012;
  /* #79: @5 = (@22*@5) */
  w005  = (w022*w005);
  /* #80: @20 = 0.5 */
  w020 = 5.0000000000000000e-01;
  /* #81: @20 = (@20*@15) */
  w020 *= w015;
  /* #82: @18 = @2[20] */
  w018 = wr002[20];
  /* #83: @20 = (@20*@18) */
  w020 *= w018;
  /* #84: @20 = (@5+@20) */
  w020  = (w005+w020);
  /* #85: @9 = (@9*@20) */
  w009 *= w020;
  /* #86: @10 = (@10+@9) */
  w010 += w009;
  /* #87: @9 = 0.25 */
  w009 = 2.5000000000000000e-01;
  /* #88: @9 = (@9*@21) */
  w009 *= w021;
  /* #89: @9 = (@9*@12) */
  w009 *= w012;
  /* #90: @20 = -0.5 */
  w020 = -5.0000000000000000e-01;
  /* #91: @20 = (@20*@15) */
  w020 *= w015;
  /* #92: @20 = (@20*@18) */
  w020 *= w018;
  /* #93: @5 = (@5+@20) */
  w005 += w020;
  /* #94: @9 = (@9*@5) */
  w009 *= w005;
  /* #95: @10 = (@10+@9) */
  w010 += w009;
  /* #96: @9 = -0.5 */
  w009 = -5.0000000000000000e-01;
  /* #97: @9 = (@9*@22) */
  w009 *= w022;
  /* #98: @9 = (@9*@19) */
  w009 *= w019;
  /* #99: @5 = -0.5 */
  w005 = -5.0000000000000000e-01;
  /* #100: @5 = (@5*@1) */
  w005 *= w001;
  /* #101: @5 = (@5*@16) */
  w005 *= w016;
  /* #102: @20 = (@9+@5) */
  w020  = (w009+w005);
  /* #103: @20 = (@20*@14) */
  w020 *= w014;
  /* #104: @15 = 0.5 */
  w015 = 5.0000000000000000e-01;
  /* #105: @15 = (@15*@1) */
  w015 *= w001;
  /* #106: @15 = (@15*@16) */
  w015 *= w016;
  /* #107: @9 = (@15+@9) */
  w009  = (w015+w009);
  /* #108: @9 = (@9*@14) */
  w009 *= w014;
  /* #109: @1 = 0.5 */
  w001 = 5.0000000000000000e-01;
  /* #110: @1 = (@1*@22) */
  w001 *= w022;
  /* #111: @1 = (@1*@19) */
  w001 *= w019;
  /* #112: @5 = (@1+@5) */
  w005  = (w001+w005);
  /* #113: @5 = (@5*@14) */
  w005 *= w014;
  /* #114: @1 = (@1+@15) */
  w001 += w015;
  /* #115: @1 = (@1*@14) */
  w001 *= w014;
  /* #116: @5 = (@5+@1) */
  w005 += w001;
  /* #117: @9 = (@9+@5) */
  w009 += w005;
  /* #118: @20 = (@20+@9) */
  w020 += w009;
  /* #119: @20 = (-@20) */
  w020 = (- w020 );
  /* #120: @9 = 1 */
  w009 = 1.;
  /* #121: @23 = @2[36:8230] */
  wr023 = wr002+36;
  /* #122: @5 = 33 */
  w005 = 33.;
  /* #123: @1 = 34 */
  w001 = 34.;
  /* #124: @14 = 239 */
  w014 = 239.;
  /* #125: @15 = 0 */
  w015 = 0.;
  /* #126: @22 = @0[7] */
  w022 = wr000[7];
  /* #127: @24 = -0.012 */
  w024 = -1.2000000000000000e-02;
  /* #128: @24 = (@22-@24) */
  w024  = (w022-w024);
  /* #129: @25 = 0.0001 */
  w025 = 1.0000000000000000e-04;
  /* #130: @24 = (@24/@25) */
  w024 /= w025;
  /* #131: @25 = floor(@24) */
  w025 = floor( w024 );
  /* #132: @15 = fmax(@15,@25) */
  w015  = casadi_fmax(w015,w025);
  /* #133: @14 = fmin(@14,@15) */
  w014  = casadi_fmin(w014,w015);
  /* #134: @1 = (@1*@14) */
  w001 *= w014;
  /* #135: @5 = (@5+@1) */
  w005 += w001;
  /* #136: @1 = @23[@5] */
  for (rr=(&w001), cr=(&w005); rr!=(&w001)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #137: @24 = (@24-@14) */
  w024 -= w014;
  /* #138: @5 = 33 */
  w005 = 33.;
  /* #139: @15 = 34 */
  w015 = 34.;
  /* #140: @25 = 1 */
  w025 = 1.;
  /* #141: @25 = (@25+@14) */
  w025 += w014;
  /* #142: @15 = (@15*@25) */
  w015 *= w025;
  /* #143: @5 = (@5+@15) */
  w005 += w015;
  /* #144: @15 = @23[@5] */
  for (rr=(&w015), cr=(&w005); rr!=(&w015)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #145: @15 = (@15-@1) */
  w015 -= w001;
  /* #146: @15 = (@24*@15) */
  w015  = (w024*w015);
  /* #147: @1 = (@1+@15) */
  w001 += w015;
  /* #148: @15 = 34 */
  w015 = 34.;
  /* #149: @15 = (@15*@14) */
  w015 *= w014;
  /* #150: @5 = @23[@15] */
  for (rr=(&w005), cr=(&w015); rr!=(&w005)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #151: @15 = 34 */
  w015 = 34.;
  /* #152: @25 = 1 */
  w025 = 1.;
  /* #153: @25 = (@25+@14) */
  w025 += w014;
  /* #154: @15 = (@15*@25) */
  w015 *= w025;
  /* #155: @25 = @23[@15] */
  for (rr=(&w025), cr=(&w015); rr!=(&w025)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #156: @25 = (@25-@5) */
  w025 -= w005;
  /* #157: @25 = (@24*@25) */
  w025  = (w024*w025);
  /* #158: @5 = (@5+@25) */
  w005 += w025;
  /* #159: @5 = (@1-@5) */
  w005  = (w001-w005);
  /* #160: @25 = @0[8] */
  w025 = wr000[8];
  /* #161: @5 = (@5-@25) */
  w005 -= w025;
  /* #162: @15 = @0[9] */
  w015 = wr000[9];
  /* #163: @26 = 32 */
  w026 = 32.;
  /* #164: @27 = 34 */
  w027 = 34.;
  /* #165: @27 = (@27*@14) */
  w027 *= w014;
  /* #166: @26 = (@26+@27) */
  w026 += w027;
  /* #167: @27 = @23[@26] */
  for (rr=(&w027), cr=(&w026); rr!=(&w027)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #168: @26 = 32 */
  w026 = 32.;
  /* #169: @28 = 34 */
  w028 = 34.;
  /* #170: @29 = 1 */
  w029 = 1.;
  /* #171: @29 = (@29+@14) */
  w029 += w014;
  /* #172: @28 = (@28*@29) */
  w028 *= w029;
  /* #173: @26 = (@26+@28) */
  w026 += w028;
  /* #174: @28 = @23[@26] */
  for (rr=(&w028), cr=(&w026); rr!=(&w028)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #175: @28 = (@28-@27) */
  w028 -= w027;
  /* #176: @28 = (@24*@28) */
  w028  = (w024*w028);
  /* #177: @27 = (@27+@28) */
  w027 += w028;
  /* #178: @27 = (@15-@27) */
  w027  = (w015-w027);
  /* #179: @28 = 3 */
  w028 = 3.;
  /* #180: @26 = 34 */
  w026 = 34.;
  /* #181: @26 = (@26*@14) */
  w026 *= w014;
  /* #182: @28 = (@28+@26) */
  w028 += w026;
  /* #183: @26 = @23[@28] */
  for (rr=(&w026), cr=(&w028); rr!=(&w026)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #184: @28 = 3 */
  w028 = 3.;
  /* #185: @29 = 34 */
  w029 = 34.;
  /* #186: @30 = 1 */
  w030 = 1.;
  /* #187: @30 = (@30+@14) */
  w030 += w014;
  /* #188: @29 = (@29*@30) */
  w029 *= w030;
  /* #189: @28 = (@28+@29) */
  w028 += w029;
  /* #190: @29 = @23[@28] */
  for (rr=(&w029), cr=(&w028); rr!=(&w029)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #191: @29 = (@29-@26) */
  w029 -= w026;
  /* #192: @29 = (@24*@29) */
  w029  = (w024*w029);
  /* #193: @26 = (@26+@29) */
  w026 += w029;
  /* #194: @29 = (@26-@22) */
  w029  = (w026-w022);
  /* #195: @28 = 1 */
  w028 = 1.;
  /* #196: @30 = 34 */
  w030 = 34.;
  /* #197: @30 = (@30*@14) */
  w030 *= w014;
  /* #198: @28 = (@28+@30) */
  w028 += w030;
  /* #199: @30 = @23[@28] */
  for (rr=(&w030), cr=(&w028); rr!=(&w030)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #200: @28 = 1 */
  w028 = 1.;
  /* #201: @31 = 34 */
  w031 = 34.;
  /* #202: @32 = 1 */
  w032 = 1.;
  /* #203: @32 = (@32+@14) */
  w032 += w014;
  /* #204: @31 = (@31*@32) */
  w031 *= w032;
  /* #205: @28 = (@28+@31) */
  w028 += w031;
  /* #206: @31 = @23[@28] */
  for (rr=(&w031), cr=(&w028); rr!=(&w031)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #207: @31 = (@31-@30) */
  w031 -= w030;
  /* #208: @31 = (@24*@31) */
  w031  = (w024*w031);
  /* #209: @30 = (@30+@31) */
  w030 += w031;
  /* #210: @31 = (@30+@17) */
  w031  = (w030+w017);
  /* #211: @28 = 2 */
  w028 = 2.;
  /* #212: @32 = 34 */
  w032 = 34.;
  /* #213: @32 = (@32*@14) */
  w032 *= w014;
  /* #214: @28 = (@28+@32) */
  w028 += w032;
  /* #215: @32 = @23[@28] */
  for (rr=(&w032), cr=(&w028); rr!=(&w032)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #216: @28 = 2 */
  w028 = 2.;
  /* #217: @33 = 34 */
  w033 = 34.;
  /* #218: @34 = 1 */
  w034 = 1.;
  /* #219: @34 = (@34+@14) */
  w034 += w014;
  /* #220: @33 = (@33*@34) */
  w033 *= w034;
  /* #221: @28 = (@28+@33) */
  w028 += w033;
  /* #222: @33 = @23[@28] */
  for (rr=(&w033), cr=(&w028); rr!=(&w033)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #223: @33 = (@33-@32) */
  w033 -= w032;
  /* #224: @33 = (@24*@33) */
  w033  = (w024*w033);
  /* #225: @32 = (@32+@33) */
  w032 += w033;
  /* #226: @33 = tan(@32) */
  w033 = tan( w032 );
  /* #227: @33 = (@31*@33) */
  w033  = (w031*w033);
  /* #228: @29 = (@29-@33) */
  w029 -= w033;
  /* #229: @29 = (@27*@29) */
  w029  = (w027*w029);
  /* #230: @5 = (@5-@29) */
  w005 -= w029;
  /* #231: @29 = 4 */
  w029 = 4.;
  /* #232: @33 = 34 */
  w033 = 34.;
  /* #233: @33 = (@33*@14) */
  w033 *= w014;
  /* #234: @29 = (@29+@33) */
  w029 += w033;
  /* #235: @33 = @23[@29] */
  for (rr=(&w033), cr=(&w029); rr!=(&w033)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #236: @29 = 4 */
  w029 = 4.;
  /* #237: @28 = 34 */
  w028 = 34.;
  /* #238: @34 = 1 */
  w034 = 1.;
  /* #239: @34 = (@34+@14) */
  w034 += w014;
  /* #240: @28 = (@28*@34) */
  w028 *= w034;
  /* #241: @29 = (@29+@28) */
  w029 += w028;
  /* #242: @28 = @23[@29] */
  for (rr=(&w028), cr=(&w029); rr!=(&w028)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #243: @28 = (@28-@33) */
  w028 -= w033;
  /* #244: @28 = (@24*@28) */
  w028  = (w024*w028);
  /* #245: @33 = (@33+@28) */
  w033 += w028;
  /* #246: @35 = input[1][0] */
  wr035 = arg[1] ? arg[1] : casadi_zeros;
  /* #247: @28 = @35[6] */
  w028 = wr035[6];
  /* #248: @29 = @2[10] */
  w029 = wr002[10];
  /* #249: @34 = 1 */
  w034 = 1.;
  /* #250: @36 = (@31/@17) */
  w036  = (w031/w017);
  /* #251: @34 = (@34-@36) */
  w034 -= w036;
  /* #252: @34 = (@29*@34) */
  w034  = (w029*w034);
  /* #253: @34 = (@28+@34) */
  w034  = (w028+w034);
  /* #254: @36 = @35[10] */
  w036 = wr035[10];
  /* #255: @30 = (@17+@30) */
  w030  = (w017+w030);
  /* #256: @37 = (@36*@30) */
  w037  = (w036*w030);
  /* #257: @34 = (@34-@37) */
  w034 -= w037;
  /* #258: @37 = @35[11] */
  w037 = wr035[11];
  /* #259: @38 = (@26-@22) */
  w038  = (w026-w022);
  /* #260: @39 = (@37*@38) */
  w039  = (w037*w038);
  /* #261: @34 = (@34-@39) */
  w034 -= w039;
  /* #262: @39 = @35[7] */
  w039 = wr035[7];
  /* #263: @40 = @35[9] */
  w040 = wr035[9];
  /* #264: @41 = (@40*@30) */
  w041  = (w040*w030);
  /* #265: @41 = (@39+@41) */
  w041  = (w039+w041);
  /* #266: @42 = @0[11] */
  w042 = wr000[11];
  /* #267: @43 = (@29*@42) */
  w043  = (w029*w042);
  /* #268: @43 = (@43*@31) */
  w043 *= w031;
  /* #269: @43 = (@43/@17) */
  w043 /= w017;
  /* #270: @41 = (@41-@43) */
  w041 -= w043;
  /* #271: @43 = @35[8] */
  w043 = wr035[8];
  /* #272: @44 = (@40*@38) */
  w044  = (w040*w038);
  /* #273: @44 = (@43+@44) */
  w044  = (w043+w044);
  /* #274: @45 = (@29/@17) */
  w045  = (w029/w017);
  /* #275: @46 = (@36+@45) */
  w046  = (w036+w045);
  /* #276: @47 = 5 */
  w047 = 5.;
  /* #277: @48 = 34 */
  w048 = 34.;
  /* #278: @48 = (@48*@14) */
  w048 *= w014;
  /* #279: @47 = (@47+@48) */
  w047 += w048;
  /* #280: @48 = @23[@47] */
  for (rr=(&w048), cr=(&w047); rr!=(&w048)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #281: @47 = 5 */
  w047 = 5.;
  /* #282: @49 = 34 */
  w049 = 34.;
  /* #283: @50 = 1 */
  w050 = 1.;
  /* #284: @50 = (@50+@14) */
  w050 += w014;
  /* #285: @49 = (@49*@50) */
  w049 *= w050;
  /* #286: @47 = (@47+@49) */
  w047 += w049;
  /* #287: @49 = @23[@47] */
  for (rr=(&w049), cr=(&w047); rr!=(&w049)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #288: @49 = (@49-@48) */
  w049 -= w048;
  /* #289: @49 = (@24*@49) */
  w049  = (w024*w049);
  /* #290: @48 = (@48+@49) */
  w048 += w049;
  /* #291: @49 = 6 */
  w049 = 6.;
  /* #292: @47 = 34 */
  w047 = 34.;
  /* #293: @47 = (@47*@14) */
  w047 *= w014;
  /* #294: @49 = (@49+@47) */
  w049 += w047;
  /* #295: @47 = @23[@49] */
  for (rr=(&w047), cr=(&w049); rr!=(&w047)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #296: @49 = 6 */
  w049 = 6.;
  /* #297: @50 = 34 */
  w050 = 34.;
  /* #298: @51 = 1 */
  w051 = 1.;
  /* #299: @51 = (@51+@14) */
  w051 += w014;
  /* #300: @50 = (@50*@51) */
  w050 *= w051;
  /* #301: @49 = (@49+@50) */
  w049 += w050;
  /* #302: @50 = @23[@49] */
  for (rr=(&w050), cr=(&w049); rr!=(&w050)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #303: @50 = (@50-@47) */
  w050 -= w047;
  /* #304: @50 = (@24*@50) */
  w050  = (w024*w050);
  /* #305: @47 = (@47+@50) */
  w047 += w050;
  /* #306: @50 = 7 */
  w050 = 7.;
  /* #307: @49 = 34 */
  w049 = 34.;
  /* #308: @49 = (@49*@14) */
  w049 *= w014;
  /* #309: @50 = (@50+@49) */
  w050 += w049;
  /* #310: @49 = @23[@50] */
  for (rr=(&w049), cr=(&w050); rr!=(&w049)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #311: @50 = 7 */
  w050 = 7.;
  /* #312: @51 = 34 */
  w051 = 34.;
  /* #313: @52 = 1 */
  w052 = 1.;
  /* #314: @52 = (@52+@14) */
  w052 += w014;
  /* #315: @51 = (@51*@52) */
  w051 *= w052;
  /* #316: @50 = (@50+@51) */
  w050 += w051;
  /* #317: @51 = @23[@50] */
  for (rr=(&w051), cr=(&w050); rr!=(&w051)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #318: @51 = (@51-@49) */
  w051 -= w049;
  /* #319: @51 = (@24*@51) */
  w051  = (w024*w051);
  /* #320: @49 = (@49+@51) */
  w049 += w051;
  /* #321: @51 = 0 */
  w051 = 0.;
  /* #322: @50 = @2[33] */
  w050 = wr002[33];
  /* #323: @52 = @2[34] */
  w052 = wr002[34];
  /* #324: {@53, @54, @55, @56, @57, @58, @59} = wheel_rail_spatial_contact_outputs(@9, @5, @32, @33, @34, @41, @44, @37, @46, @29, @48, @47, @49, @51, @50, @52) */
  arg1[0]=(&w009);
  arg1[1]=(&w005);
  arg1[2]=(&w032);
  arg1[3]=(&w033);
  arg1[4]=(&w034);
  arg1[5]=(&w041);
  arg1[6]=(&w044);
  arg1[7]=(&w037);
  arg1[8]=(&w046);
  arg1[9]=(&w029);
  arg1[10]=(&w048);
  arg1[11]=(&w047);
  arg1[12]=(&w049);
  arg1[13]=(&w051);
  arg1[14]=(&w050);
  arg1[15]=(&w052);
  res1[0]=(&w053);
  res1[1]=(&w054);
  res1[2]=(&w055);
  res1[3]=(&w056);
  res1[4]=(&w057);
  res1[5]=(&w058);
  res1[6]=(&w059);
  if (casadi_f7(arg1, res1, iw, w, 0)) return 1;
  /* #325: @9 = 1 */
  w009 = 1.;
  /* #326: @5 = 8 */
  w005 = 8.;
  /* #327: @33 = 34 */
  w033 = 34.;
  /* #328: @33 = (@33*@14) */
  w033 *= w014;
  /* #329: @5 = (@5+@33) */
  w005 += w033;
  /* #330: @33 = @23[@5] */
  for (rr=(&w033), cr=(&w005); rr!=(&w033)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #331: @5 = 8 */
  w005 = 8.;
  /* #332: @34 = 34 */
  w034 = 34.;
  /* #333: @41 = 1 */
  w041 = 1.;
  /* #334: @41 = (@41+@14) */
  w041 += w014;
  /* #335: @34 = (@34*@41) */
  w034 *= w041;
  /* #336: @5 = (@5+@34) */
  w005 += w034;
  /* #337: @34 = @23[@5] */
  for (rr=(&w034), cr=(&w005); rr!=(&w034)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #338: @34 = (@34-@33) */
  w034 -= w033;
  /* #339: @34 = (@24*@34) */
  w034  = (w024*w034);
  /* #340: @33 = (@33+@34) */
  w033 += w034;
  /* #341: @1 = (@1-@33) */
  w001 -= w033;
  /* #342: @1 = (@1-@25) */
  w001 -= w025;
  /* #343: @33 = 11 */
  w033 = 11.;
  /* #344: @34 = 34 */
  w034 = 34.;
  /* #345: @34 = (@34*@14) */
  w034 *= w014;
  /* #346: @33 = (@33+@34) */
  w033 += w034;
  /* #347: @34 = @23[@33] */
  for (rr=(&w034), cr=(&w033); rr!=(&w034)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #348: @33 = 11 */
  w033 = 11.;
  /* #349: @5 = 34 */
  w005 = 34.;
  /* #350: @41 = 1 */
  w041 = 1.;
  /* #351: @41 = (@41+@14) */
  w041 += w014;
  /* #352: @5 = (@5*@41) */
  w005 *= w041;
  /* #353: @33 = (@33+@5) */
  w033 += w005;
  /* #354: @5 = @23[@33] */
  for (rr=(&w005), cr=(&w033); rr!=(&w005)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #355: @5 = (@5-@34) */
  w005 -= w034;
  /* #356: @5 = (@24*@5) */
  w005  = (w024*w005);
  /* #357: @34 = (@34+@5) */
  w034 += w005;
  /* #358: @5 = (@34-@22) */
  w005  = (w034-w022);
  /* #359: @33 = 9 */
  w033 = 9.;
  /* #360: @41 = 34 */
  w041 = 34.;
  /* #361: @41 = (@41*@14) */
  w041 *= w014;
  /* #362: @33 = (@33+@41) */
  w033 += w041;
  /* #363: @41 = @23[@33] */
  for (rr=(&w041), cr=(&w033); rr!=(&w041)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #364: @33 = 9 */
  w033 = 9.;
  /* #365: @44 = 34 */
  w044 = 34.;
  /* #366: @48 = 1 */
  w048 = 1.;
  /* #367: @48 = (@48+@14) */
  w048 += w014;
  /* #368: @44 = (@44*@48) */
  w044 *= w048;
  /* #369: @33 = (@33+@44) */
  w033 += w044;
  /* #370: @44 = @23[@33] */
  for (rr=(&w044), cr=(&w033); rr!=(&w044)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #371: @44 = (@44-@41) */
  w044 -= w041;
  /* #372: @44 = (@24*@44) */
  w044  = (w024*w044);
  /* #373: @41 = (@41+@44) */
  w041 += w044;
  /* #374: @44 = (@41+@17) */
  w044  = (w041+w017);
  /* #375: @33 = 10 */
  w033 = 10.;
  /* #376: @48 = 34 */
  w048 = 34.;
  /* #377: @48 = (@48*@14) */
  w048 *= w014;
  /* #378: @33 = (@33+@48) */
  w033 += w048;
  /* #379: @48 = @23[@33] */
  for (rr=(&w048), cr=(&w033); rr!=(&w048)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #380: @33 = 10 */
  w033 = 10.;
  /* #381: @47 = 34 */
  w047 = 34.;
  /* #382: @49 = 1 */
  w049 = 1.;
  /* #383: @49 = (@49+@14) */
  w049 += w014;
  /* #384: @47 = (@47*@49) */
  w047 *= w049;
  /* #385: @33 = (@33+@47) */
  w033 += w047;
  /* #386: @47 = @23[@33] */
  for (rr=(&w047), cr=(&w033); rr!=(&w047)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #387: @47 = (@47-@48) */
  w047 -= w048;
  /* #388: @47 = (@24*@47) */
  w047  = (w024*w047);
  /* #389: @48 = (@48+@47) */
  w048 += w047;
  /* #390: @47 = tan(@48) */
  w047 = tan( w048 );
  /* #391: @47 = (@44*@47) */
  w047  = (w044*w047);
  /* #392: @5 = (@5-@47) */
  w005 -= w047;
  /* #393: @27 = (@27*@5) */
  w027 *= w005;
  /* #394: @1 = (@1-@27) */
  w001 -= w027;
  /* #395: @27 = 12 */
  w027 = 12.;
  /* #396: @5 = 34 */
  w005 = 34.;
  /* #397: @5 = (@5*@14) */
  w005 *= w014;
  /* #398: @27 = (@27+@5) */
  w027 += w005;
  /* #399: @5 = @23[@27] */
  for (rr=(&w005), cr=(&w027); rr!=(&w005)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #400: @27 = 12 */
  w027 = 12.;
  /* #401: @47 = 34 */
  w047 = 34.;
  /* #402: @33 = 1 */
  w033 = 1.;
  /* #403: @33 = (@33+@14) */
  w033 += w014;
  /* #404: @47 = (@47*@33) */
  w047 *= w033;
  /* #405: @27 = (@27+@47) */
  w027 += w047;
  /* #406: @47 = @23[@27] */
  for (rr=(&w047), cr=(&w027); rr!=(&w047)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #407: @47 = (@47-@5) */
  w047 -= w005;
  /* #408: @47 = (@24*@47) */
  w047  = (w024*w047);
  /* #409: @5 = (@5+@47) */
  w005 += w047;
  /* #410: @47 = 1 */
  w047 = 1.;
  /* #411: @27 = (@44/@17) */
  w027  = (w044/w017);
  /* #412: @47 = (@47-@27) */
  w047 -= w027;
  /* #413: @47 = (@29*@47) */
  w047  = (w029*w047);
  /* #414: @47 = (@28+@47) */
  w047  = (w028+w047);
  /* #415: @41 = (@17+@41) */
  w041  = (w017+w041);
  /* #416: @27 = (@36*@41) */
  w027  = (w036*w041);
  /* #417: @47 = (@47-@27) */
  w047 -= w027;
  /* #418: @34 = (@34-@22) */
  w034 -= w022;
  /* #419: @27 = (@37*@34) */
  w027  = (w037*w034);
  /* #420: @47 = (@47-@27) */
  w047 -= w027;
  /* #421: @27 = (@40*@41) */
  w027  = (w040*w041);
  /* #422: @27 = (@39+@27) */
  w027  = (w039+w027);
  /* #423: @33 = (@29*@42) */
  w033  = (w029*w042);
  /* #424: @33 = (@33*@44) */
  w033 *= w044;
  /* #425: @33 = (@33/@17) */
  w033 /= w017;
  /* #426: @27 = (@27-@33) */
  w027 -= w033;
  /* #427: @33 = (@40*@34) */
  w033  = (w040*w034);
  /* #428: @33 = (@43+@33) */
  w033  = (w043+w033);
  /* #429: @44 = 13 */
  w044 = 13.;
  /* #430: @49 = 34 */
  w049 = 34.;
  /* #431: @49 = (@49*@14) */
  w049 *= w014;
  /* #432: @44 = (@44+@49) */
  w044 += w049;
  /* #433: @49 = @23[@44] */
  for (rr=(&w049), cr=(&w044); rr!=(&w049)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #434: @44 = 13 */
  w044 = 13.;
  /* #435: @51 = 34 */
  w051 = 34.;
  /* #436: @60 = 1 */
  w060 = 1.;
  /* #437: @60 = (@60+@14) */
  w060 += w014;
  /* #438: @51 = (@51*@60) */
  w051 *= w060;
  /* #439: @44 = (@44+@51) */
  w044 += w051;
  /* #440: @51 = @23[@44] */
  for (rr=(&w051), cr=(&w044); rr!=(&w051)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #441: @51 = (@51-@49) */
  w051 -= w049;
  /* #442: @51 = (@24*@51) */
  w051  = (w024*w051);
  /* #443: @49 = (@49+@51) */
  w049 += w051;
  /* #444: @51 = 14 */
  w051 = 14.;
  /* #445: @44 = 34 */
  w044 = 34.;
  /* #446: @44 = (@44*@14) */
  w044 *= w014;
  /* #447: @51 = (@51+@44) */
  w051 += w044;
  /* #448: @44 = @23[@51] */
  for (rr=(&w044), cr=(&w051); rr!=(&w044)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #449: @51 = 14 */
  w051 = 14.;
  /* #450: @60 = 34 */
  w060 = 34.;
  /* #451: @61 = 1 */
  w061 = 1.;
  /* #452: @61 = (@61+@14) */
  w061 += w014;
  /* #453: @60 = (@60*@61) */
  w060 *= w061;
  /* #454: @51 = (@51+@60) */
  w051 += w060;
  /* #455: @60 = @23[@51] */
  for (rr=(&w060), cr=(&w051); rr!=(&w060)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #456: @60 = (@60-@44) */
  w060 -= w044;
  /* #457: @60 = (@24*@60) */
  w060  = (w024*w060);
  /* #458: @44 = (@44+@60) */
  w044 += w060;
  /* #459: @60 = 15 */
  w060 = 15.;
  /* #460: @51 = 34 */
  w051 = 34.;
  /* #461: @51 = (@51*@14) */
  w051 *= w014;
  /* #462: @60 = (@60+@51) */
  w060 += w051;
  /* #463: @51 = @23[@60] */
  for (rr=(&w051), cr=(&w060); rr!=(&w051)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #464: @60 = 15 */
  w060 = 15.;
  /* #465: @61 = 34 */
  w061 = 34.;
  /* #466: @62 = 1 */
  w062 = 1.;
  /* #467: @62 = (@62+@14) */
  w062 += w014;
  /* #468: @61 = (@61*@62) */
  w061 *= w062;
  /* #469: @60 = (@60+@61) */
  w060 += w061;
  /* #470: @61 = @23[@60] */
  for (rr=(&w061), cr=(&w060); rr!=(&w061)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #471: @61 = (@61-@51) */
  w061 -= w051;
  /* #472: @61 = (@24*@61) */
  w061  = (w024*w061);
  /* #473: @51 = (@51+@61) */
  w051 += w061;
  /* #474: @61 = 0 */
  w061 = 0.;
  /* #475: {@60, @62, @63, @64, NULL, NULL, NULL} = wheel_rail_spatial_contact_outputs(@9, @1, @48, @5, @47, @27, @33, @37, @46, @29, @49, @44, @51, @61, @50, @52) */
  arg1[0]=(&w009);
  arg1[1]=(&w001);
  arg1[2]=(&w048);
  arg1[3]=(&w005);
  arg1[4]=(&w047);
  arg1[5]=(&w027);
  arg1[6]=(&w033);
  arg1[7]=(&w037);
  arg1[8]=(&w046);
  arg1[9]=(&w029);
  arg1[10]=(&w049);
  arg1[11]=(&w044);
  arg1[12]=(&w051);
  arg1[13]=(&w061);
  arg1[14]=(&w050);
  arg1[15]=(&w052);
  res1[0]=(&w060);
  res1[1]=(&w062);
  res1[2]=(&w063);
  res1[3]=(&w064);
  res1[4]=0;
  res1[5]=0;
  res1[6]=0;
  if (casadi_f7(arg1, res1, iw, w, 0)) return 1;
  /* #476: @9 = (@54+@62) */
  w009  = (w054+w062);
  /* #477: @1 = -1 */
  w001 = -1.;
  /* #478: @48 = 33 */
  w048 = 33.;
  /* #479: @5 = 34 */
  w005 = 34.;
  /* #480: @5 = (@5*@14) */
  w005 *= w014;
  /* #481: @48 = (@48+@5) */
  w048 += w005;
  /* #482: @5 = @23[@48] */
  for (rr=(&w005), cr=(&w048); rr!=(&w005)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #483: @48 = 33 */
  w048 = 33.;
  /* #484: @47 = 34 */
  w047 = 34.;
  /* #485: @27 = 1 */
  w027 = 1.;
  /* #486: @27 = (@27+@14) */
  w027 += w014;
  /* #487: @47 = (@47*@27) */
  w047 *= w027;
  /* #488: @48 = (@48+@47) */
  w048 += w047;
  /* #489: @47 = @23[@48] */
  for (rr=(&w047), cr=(&w048); rr!=(&w047)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #490: @47 = (@47-@5) */
  w047 -= w005;
  /* #491: @47 = (@24*@47) */
  w047  = (w024*w047);
  /* #492: @5 = (@5+@47) */
  w005 += w047;
  /* #493: @47 = 16 */
  w047 = 16.;
  /* #494: @48 = 34 */
  w048 = 34.;
  /* #495: @48 = (@48*@14) */
  w048 *= w014;
  /* #496: @47 = (@47+@48) */
  w047 += w048;
  /* #497: @48 = @23[@47] */
  for (rr=(&w048), cr=(&w047); rr!=(&w048)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #498: @47 = 16 */
  w047 = 16.;
  /* #499: @27 = 34 */
  w027 = 34.;
  /* #500: @33 = 1 */
  w033 = 1.;
  /* #501: @33 = (@33+@14) */
  w033 += w014;
  /* #502: @27 = (@27*@33) */
  w027 *= w033;
  /* #503: @47 = (@47+@27) */
  w047 += w027;
  /* #504: @27 = @23[@47] */
  for (rr=(&w027), cr=(&w047); rr!=(&w027)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #505: @27 = (@27-@48) */
  w027 -= w048;
  /* #506: @27 = (@24*@27) */
  w027  = (w024*w027);
  /* #507: @48 = (@48+@27) */
  w048 += w027;
  /* #508: @48 = (@5-@48) */
  w048  = (w005-w048);
  /* #509: @48 = (@48-@25) */
  w048 -= w025;
  /* #510: @27 = 32 */
  w027 = 32.;
  /* #511: @47 = 34 */
  w047 = 34.;
  /* #512: @47 = (@47*@14) */
  w047 *= w014;
  /* #513: @27 = (@27+@47) */
  w027 += w047;
  /* #514: @47 = @23[@27] */
  for (rr=(&w047), cr=(&w027); rr!=(&w047)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #515: @27 = 32 */
  w027 = 32.;
  /* #516: @33 = 34 */
  w033 = 34.;
  /* #517: @49 = 1 */
  w049 = 1.;
  /* #518: @49 = (@49+@14) */
  w049 += w014;
  /* #519: @33 = (@33*@49) */
  w033 *= w049;
  /* #520: @27 = (@27+@33) */
  w027 += w033;
  /* #521: @33 = @23[@27] */
  for (rr=(&w033), cr=(&w027); rr!=(&w033)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #522: @33 = (@33-@47) */
  w033 -= w047;
  /* #523: @33 = (@24*@33) */
  w033  = (w024*w033);
  /* #524: @47 = (@47+@33) */
  w047 += w033;
  /* #525: @15 = (@15-@47) */
  w015 -= w047;
  /* #526: @47 = 19 */
  w047 = 19.;
  /* #527: @33 = 34 */
  w033 = 34.;
  /* #528: @33 = (@33*@14) */
  w033 *= w014;
  /* #529: @47 = (@47+@33) */
  w047 += w033;
  /* #530: @33 = @23[@47] */
  for (rr=(&w033), cr=(&w047); rr!=(&w033)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #531: @47 = 19 */
  w047 = 19.;
  /* #532: @27 = 34 */
  w027 = 34.;
  /* #533: @49 = 1 */
  w049 = 1.;
  /* #534: @49 = (@49+@14) */
  w049 += w014;
  /* #535: @27 = (@27*@49) */
  w027 *= w049;
  /* #536: @47 = (@47+@27) */
  w047 += w027;
  /* #537: @27 = @23[@47] */
  for (rr=(&w027), cr=(&w047); rr!=(&w027)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #538: @27 = (@27-@33) */
  w027 -= w033;
  /* #539: @27 = (@24*@27) */
  w027  = (w024*w027);
  /* #540: @33 = (@33+@27) */
  w033 += w027;
  /* #541: @27 = (@33-@22) */
  w027  = (w033-w022);
  /* #542: @47 = 17 */
  w047 = 17.;
  /* #543: @49 = 34 */
  w049 = 34.;
  /* #544: @49 = (@49*@14) */
  w049 *= w014;
  /* #545: @47 = (@47+@49) */
  w047 += w049;
  /* #546: @49 = @23[@47] */
  for (rr=(&w049), cr=(&w047); rr!=(&w049)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #547: @47 = 17 */
  w047 = 17.;
  /* #548: @44 = 34 */
  w044 = 34.;
  /* #549: @51 = 1 */
  w051 = 1.;
  /* #550: @51 = (@51+@14) */
  w051 += w014;
  /* #551: @44 = (@44*@51) */
  w044 *= w051;
  /* #552: @47 = (@47+@44) */
  w047 += w044;
  /* #553: @44 = @23[@47] */
  for (rr=(&w044), cr=(&w047); rr!=(&w044)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #554: @44 = (@44-@49) */
  w044 -= w049;
  /* #555: @44 = (@24*@44) */
  w044  = (w024*w044);
  /* #556: @49 = (@49+@44) */
  w049 += w044;
  /* #557: @44 = (@17+@49) */
  w044  = (w017+w049);
  /* #558: @47 = 18 */
  w047 = 18.;
  /* #559: @51 = 34 */
  w051 = 34.;
  /* #560: @51 = (@51*@14) */
  w051 *= w014;
  /* #561: @47 = (@47+@51) */
  w047 += w051;
  /* #562: @51 = @23[@47] */
  for (rr=(&w051), cr=(&w047); rr!=(&w051)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #563: @47 = 18 */
  w047 = 18.;
  /* #564: @61 = 34 */
  w061 = 34.;
  /* #565: @65 = 1 */
  w065 = 1.;
  /* #566: @65 = (@65+@14) */
  w065 += w014;
  /* #567: @61 = (@61*@65) */
  w061 *= w065;
  /* #568: @47 = (@47+@61) */
  w047 += w061;
  /* #569: @61 = @23[@47] */
  for (rr=(&w061), cr=(&w047); rr!=(&w061)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #570: @61 = (@61-@51) */
  w061 -= w051;
  /* #571: @61 = (@24*@61) */
  w061  = (w024*w061);
  /* #572: @51 = (@51+@61) */
  w051 += w061;
  /* #573: @61 = tan(@51) */
  w061 = tan( w051 );
  /* #574: @61 = (@44*@61) */
  w061  = (w044*w061);
  /* #575: @27 = (@27+@61) */
  w027 += w061;
  /* #576: @27 = (@15*@27) */
  w027  = (w015*w027);
  /* #577: @48 = (@48-@27) */
  w048 -= w027;
  /* #578: @27 = 20 */
  w027 = 20.;
  /* #579: @61 = 34 */
  w061 = 34.;
  /* #580: @61 = (@61*@14) */
  w061 *= w014;
  /* #581: @27 = (@27+@61) */
  w027 += w061;
  /* #582: @61 = @23[@27] */
  for (rr=(&w061), cr=(&w027); rr!=(&w061)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #583: @27 = 20 */
  w027 = 20.;
  /* #584: @47 = 34 */
  w047 = 34.;
  /* #585: @65 = 1 */
  w065 = 1.;
  /* #586: @65 = (@65+@14) */
  w065 += w014;
  /* #587: @47 = (@47*@65) */
  w047 *= w065;
  /* #588: @27 = (@27+@47) */
  w027 += w047;
  /* #589: @47 = @23[@27] */
  for (rr=(&w047), cr=(&w027); rr!=(&w047)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #590: @47 = (@47-@61) */
  w047 -= w061;
  /* #591: @47 = (@24*@47) */
  w047  = (w024*w047);
  /* #592: @61 = (@61+@47) */
  w061 += w047;
  /* #593: @47 = 1 */
  w047 = 1.;
  /* #594: @49 = (@49+@17) */
  w049 += w017;
  /* #595: @27 = (@49/@17) */
  w027  = (w049/w017);
  /* #596: @47 = (@47-@27) */
  w047 -= w027;
  /* #597: @47 = (@29*@47) */
  w047  = (w029*w047);
  /* #598: @47 = (@28+@47) */
  w047  = (w028+w047);
  /* #599: @27 = (@36*@44) */
  w027  = (w036*w044);
  /* #600: @47 = (@47-@27) */
  w047 -= w027;
  /* #601: @27 = (@33-@22) */
  w027  = (w033-w022);
  /* #602: @65 = (@37*@27) */
  w065  = (w037*w027);
  /* #603: @47 = (@47-@65) */
  w047 -= w065;
  /* #604: @65 = (@40*@44) */
  w065  = (w040*w044);
  /* #605: @65 = (@39+@65) */
  w065  = (w039+w065);
  /* #606: @66 = (@29*@42) */
  w066  = (w029*w042);
  /* #607: @66 = (@66*@49) */
  w066 *= w049;
  /* #608: @66 = (@66/@17) */
  w066 /= w017;
  /* #609: @65 = (@65-@66) */
  w065 -= w066;
  /* #610: @66 = (@40*@27) */
  w066  = (w040*w027);
  /* #611: @66 = (@43+@66) */
  w066  = (w043+w066);
  /* #612: @67 = 21 */
  w067 = 21.;
  /* #613: @68 = 34 */
  w068 = 34.;
  /* #614: @68 = (@68*@14) */
  w068 *= w014;
  /* #615: @67 = (@67+@68) */
  w067 += w068;
  /* #616: @68 = @23[@67] */
  for (rr=(&w068), cr=(&w067); rr!=(&w068)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #617: @67 = 21 */
  w067 = 21.;
  /* #618: @69 = 34 */
  w069 = 34.;
  /* #619: @70 = 1 */
  w070 = 1.;
  /* #620: @70 = (@70+@14) */
  w070 += w014;
  /* #621: @69 = (@69*@70) */
  w069 *= w070;
  /* #622: @67 = (@67+@69) */
  w067 += w069;
  /* #623: @69 = @23[@67] */
  for (rr=(&w069), cr=(&w067); rr!=(&w069)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #624: @69 = (@69-@68) */
  w069 -= w068;
  /* #625: @69 = (@24*@69) */
  w069  = (w024*w069);
  /* #626: @68 = (@68+@69) */
  w068 += w069;
  /* #627: @69 = 22 */
  w069 = 22.;
  /* #628: @67 = 34 */
  w067 = 34.;
  /* #629: @67 = (@67*@14) */
  w067 *= w014;
  /* #630: @69 = (@69+@67) */
  w069 += w067;
  /* #631: @67 = @23[@69] */
  for (rr=(&w067), cr=(&w069); rr!=(&w067)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #632: @69 = 22 */
  w069 = 22.;
  /* #633: @70 = 34 */
  w070 = 34.;
  /* #634: @71 = 1 */
  w071 = 1.;
  /* #635: @71 = (@71+@14) */
  w071 += w014;
  /* #636: @70 = (@70*@71) */
  w070 *= w071;
  /* #637: @69 = (@69+@70) */
  w069 += w070;
  /* #638: @70 = @23[@69] */
  for (rr=(&w070), cr=(&w069); rr!=(&w070)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #639: @70 = (@70-@67) */
  w070 -= w067;
  /* #640: @70 = (@24*@70) */
  w070  = (w024*w070);
  /* #641: @67 = (@67+@70) */
  w067 += w070;
  /* #642: @70 = 23 */
  w070 = 23.;
  /* #643: @69 = 34 */
  w069 = 34.;
  /* #644: @69 = (@69*@14) */
  w069 *= w014;
  /* #645: @70 = (@70+@69) */
  w070 += w069;
  /* #646: @69 = @23[@70] */
  for (rr=(&w069), cr=(&w070); rr!=(&w069)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #647: @70 = 23 */
  w070 = 23.;
  /* #648: @71 = 34 */
  w071 = 34.;
  /* #649: @72 = 1 */
  w072 = 1.;
  /* #650: @72 = (@72+@14) */
  w072 += w014;
  /* #651: @71 = (@71*@72) */
  w071 *= w072;
  /* #652: @70 = (@70+@71) */
  w070 += w071;
  /* #653: @71 = @23[@70] */
  for (rr=(&w071), cr=(&w070); rr!=(&w071)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #654: @71 = (@71-@69) */
  w071 -= w069;
  /* #655: @71 = (@24*@71) */
  w071  = (w024*w071);
  /* #656: @69 = (@69+@71) */
  w069 += w071;
  /* #657: @71 = 0 */
  w071 = 0.;
  /* #658: {@70, @72, @73, @74, @75, @76, @77} = wheel_rail_spatial_contact_outputs(@1, @48, @51, @61, @47, @65, @66, @37, @46, @29, @68, @67, @69, @71, @50, @52) */
  arg1[0]=(&w001);
  arg1[1]=(&w048);
  arg1[2]=(&w051);
  arg1[3]=(&w061);
  arg1[4]=(&w047);
  arg1[5]=(&w065);
  arg1[6]=(&w066);
  arg1[7]=(&w037);
  arg1[8]=(&w046);
  arg1[9]=(&w029);
  arg1[10]=(&w068);
  arg1[11]=(&w067);
  arg1[12]=(&w069);
  arg1[13]=(&w071);
  arg1[14]=(&w050);
  arg1[15]=(&w052);
  res1[0]=(&w070);
  res1[1]=(&w072);
  res1[2]=(&w073);
  res1[3]=(&w074);
  res1[4]=(&w075);
  res1[5]=(&w076);
  res1[6]=(&w077);
  if (casadi_f7(arg1, res1, iw, w, 0)) return 1;
  /* #659: @9 = (@9+@72) */
  w009 += w072;
  /* #660: @1 = -1 */
  w001 = -1.;
  /* #661: @48 = 24 */
  w048 = 24.;
  /* #662: @61 = 34 */
  w061 = 34.;
  /* #663: @61 = (@61*@14) */
  w061 *= w014;
  /* #664: @48 = (@48+@61) */
  w048 += w061;
  /* #665: @61 = @23[@48] */
  for (rr=(&w061), cr=(&w048); rr!=(&w061)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #666: @48 = 24 */
  w048 = 24.;
  /* #667: @47 = 34 */
  w047 = 34.;
  /* #668: @65 = 1 */
  w065 = 1.;
  /* #669: @65 = (@65+@14) */
  w065 += w014;
  /* #670: @47 = (@47*@65) */
  w047 *= w065;
  /* #671: @48 = (@48+@47) */
  w048 += w047;
  /* #672: @47 = @23[@48] */
  for (rr=(&w047), cr=(&w048); rr!=(&w047)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #673: @47 = (@47-@61) */
  w047 -= w061;
  /* #674: @47 = (@24*@47) */
  w047  = (w024*w047);
  /* #675: @61 = (@61+@47) */
  w061 += w047;
  /* #676: @5 = (@5-@61) */
  w005 -= w061;
  /* #677: @5 = (@5-@25) */
  w005 -= w025;
  /* #678: @25 = 27 */
  w025 = 27.;
  /* #679: @61 = 34 */
  w061 = 34.;
  /* #680: @61 = (@61*@14) */
  w061 *= w014;
  /* #681: @25 = (@25+@61) */
  w025 += w061;
  /* #682: @61 = @23[@25] */
  for (rr=(&w061), cr=(&w025); rr!=(&w061)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #683: @25 = 27 */
  w025 = 27.;
  /* #684: @47 = 34 */
  w047 = 34.;
  /* #685: @48 = 1 */
  w048 = 1.;
  /* #686: @48 = (@48+@14) */
  w048 += w014;
  /* #687: @47 = (@47*@48) */
  w047 *= w048;
  /* #688: @25 = (@25+@47) */
  w025 += w047;
  /* #689: @47 = @23[@25] */
  for (rr=(&w047), cr=(&w025); rr!=(&w047)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #690: @47 = (@47-@61) */
  w047 -= w061;
  /* #691: @47 = (@24*@47) */
  w047  = (w024*w047);
  /* #692: @61 = (@61+@47) */
  w061 += w047;
  /* #693: @47 = (@61-@22) */
  w047  = (w061-w022);
  /* #694: @25 = 25 */
  w025 = 25.;
  /* #695: @48 = 34 */
  w048 = 34.;
  /* #696: @48 = (@48*@14) */
  w048 *= w014;
  /* #697: @25 = (@25+@48) */
  w025 += w048;
  /* #698: @48 = @23[@25] */
  for (rr=(&w048), cr=(&w025); rr!=(&w048)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #699: @25 = 25 */
  w025 = 25.;
  /* #700: @65 = 34 */
  w065 = 34.;
  /* #701: @66 = 1 */
  w066 = 1.;
  /* #702: @66 = (@66+@14) */
  w066 += w014;
  /* #703: @65 = (@65*@66) */
  w065 *= w066;
  /* #704: @25 = (@25+@65) */
  w025 += w065;
  /* #705: @65 = @23[@25] */
  for (rr=(&w065), cr=(&w025); rr!=(&w065)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #706: @65 = (@65-@48) */
  w065 -= w048;
  /* #707: @65 = (@24*@65) */
  w065  = (w024*w065);
  /* #708: @48 = (@48+@65) */
  w048 += w065;
  /* #709: @65 = (@17+@48) */
  w065  = (w017+w048);
  /* #710: @25 = 26 */
  w025 = 26.;
  /* #711: @66 = 34 */
  w066 = 34.;
  /* #712: @66 = (@66*@14) */
  w066 *= w014;
  /* #713: @25 = (@25+@66) */
  w025 += w066;
  /* #714: @66 = @23[@25] */
  for (rr=(&w066), cr=(&w025); rr!=(&w066)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #715: @25 = 26 */
  w025 = 26.;
  /* #716: @68 = 34 */
  w068 = 34.;
  /* #717: @67 = 1 */
  w067 = 1.;
  /* #718: @67 = (@67+@14) */
  w067 += w014;
  /* #719: @68 = (@68*@67) */
  w068 *= w067;
  /* #720: @25 = (@25+@68) */
  w025 += w068;
  /* #721: @68 = @23[@25] */
  for (rr=(&w068), cr=(&w025); rr!=(&w068)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #722: @68 = (@68-@66) */
  w068 -= w066;
  /* #723: @68 = (@24*@68) */
  w068  = (w024*w068);
  /* #724: @66 = (@66+@68) */
  w066 += w068;
  /* #725: @68 = tan(@66) */
  w068 = tan( w066 );
  /* #726: @68 = (@65*@68) */
  w068  = (w065*w068);
  /* #727: @47 = (@47+@68) */
  w047 += w068;
  /* #728: @15 = (@15*@47) */
  w015 *= w047;
  /* #729: @5 = (@5-@15) */
  w005 -= w015;
  /* #730: @15 = 28 */
  w015 = 28.;
  /* #731: @47 = 34 */
  w047 = 34.;
  /* #732: @47 = (@47*@14) */
  w047 *= w014;
  /* #733: @15 = (@15+@47) */
  w015 += w047;
  /* #734: @47 = @23[@15] */
  for (rr=(&w047), cr=(&w015); rr!=(&w047)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #735: @15 = 28 */
  w015 = 28.;
  /* #736: @68 = 34 */
  w068 = 34.;
  /* #737: @25 = 1 */
  w025 = 1.;
  /* #738: @25 = (@25+@14) */
  w025 += w014;
  /* #739: @68 = (@68*@25) */
  w068 *= w025;
  /* #740: @15 = (@15+@68) */
  w015 += w068;
  /* #741: @68 = @23[@15] */
  for (rr=(&w068), cr=(&w015); rr!=(&w068)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #742: @68 = (@68-@47) */
  w068 -= w047;
  /* #743: @68 = (@24*@68) */
  w068  = (w024*w068);
  /* #744: @47 = (@47+@68) */
  w047 += w068;
  /* #745: @68 = 1 */
  w068 = 1.;
  /* #746: @48 = (@48+@17) */
  w048 += w017;
  /* #747: @15 = (@48/@17) */
  w015  = (w048/w017);
  /* #748: @68 = (@68-@15) */
  w068 -= w015;
  /* #749: @68 = (@29*@68) */
  w068  = (w029*w068);
  /* #750: @28 = (@28+@68) */
  w028 += w068;
  /* #751: @36 = (@36*@65) */
  w036 *= w065;
  /* #752: @28 = (@28-@36) */
  w028 -= w036;
  /* #753: @61 = (@61-@22) */
  w061 -= w022;
  /* #754: @36 = (@37*@61) */
  w036  = (w037*w061);
  /* #755: @28 = (@28-@36) */
  w028 -= w036;
  /* #756: @36 = (@40*@65) */
  w036  = (w040*w065);
  /* #757: @39 = (@39+@36) */
  w039 += w036;
  /* #758: @42 = (@29*@42) */
  w042  = (w029*w042);
  /* #759: @42 = (@42*@48) */
  w042 *= w048;
  /* #760: @42 = (@42/@17) */
  w042 /= w017;
  /* #761: @39 = (@39-@42) */
  w039 -= w042;
  /* #762: @42 = (@40*@61) */
  w042  = (w040*w061);
  /* #763: @43 = (@43+@42) */
  w043 += w042;
  /* #764: @42 = 29 */
  w042 = 29.;
  /* #765: @48 = 34 */
  w048 = 34.;
  /* #766: @48 = (@48*@14) */
  w048 *= w014;
  /* #767: @42 = (@42+@48) */
  w042 += w048;
  /* #768: @48 = @23[@42] */
  for (rr=(&w048), cr=(&w042); rr!=(&w048)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #769: @42 = 29 */
  w042 = 29.;
  /* #770: @36 = 34 */
  w036 = 34.;
  /* #771: @68 = 1 */
  w068 = 1.;
  /* #772: @68 = (@68+@14) */
  w068 += w014;
  /* #773: @36 = (@36*@68) */
  w036 *= w068;
  /* #774: @42 = (@42+@36) */
  w042 += w036;
  /* #775: @36 = @23[@42] */
  for (rr=(&w036), cr=(&w042); rr!=(&w036)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #776: @36 = (@36-@48) */
  w036 -= w048;
  /* #777: @36 = (@24*@36) */
  w036  = (w024*w036);
  /* #778: @48 = (@48+@36) */
  w048 += w036;
  /* #779: @36 = 30 */
  w036 = 30.;
  /* #780: @42 = 34 */
  w042 = 34.;
  /* #781: @42 = (@42*@14) */
  w042 *= w014;
  /* #782: @36 = (@36+@42) */
  w036 += w042;
  /* #783: @42 = @23[@36] */
  for (rr=(&w042), cr=(&w036); rr!=(&w042)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #784: @36 = 30 */
  w036 = 30.;
  /* #785: @68 = 34 */
  w068 = 34.;
  /* #786: @15 = 1 */
  w015 = 1.;
  /* #787: @15 = (@15+@14) */
  w015 += w014;
  /* #788: @68 = (@68*@15) */
  w068 *= w015;
  /* #789: @36 = (@36+@68) */
  w036 += w068;
  /* #790: @68 = @23[@36] */
  for (rr=(&w068), cr=(&w036); rr!=(&w068)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #791: @68 = (@68-@42) */
  w068 -= w042;
  /* #792: @68 = (@24*@68) */
  w068  = (w024*w068);
  /* #793: @42 = (@42+@68) */
  w042 += w068;
  /* #794: @68 = 31 */
  w068 = 31.;
  /* #795: @36 = 34 */
  w036 = 34.;
  /* #796: @36 = (@36*@14) */
  w036 *= w014;
  /* #797: @68 = (@68+@36) */
  w068 += w036;
  /* #798: @36 = @23[@68] */
  for (rr=(&w036), cr=(&w068); rr!=(&w036)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #799: @68 = 31 */
  w068 = 31.;
  /* #800: @15 = 34 */
  w015 = 34.;
  /* #801: @25 = 1 */
  w025 = 1.;
  /* #802: @25 = (@25+@14) */
  w025 += w014;
  /* #803: @15 = (@15*@25) */
  w015 *= w025;
  /* #804: @68 = (@68+@15) */
  w068 += w015;
  /* #805: @15 = @23[@68] */
  for (rr=(&w015), cr=(&w068); rr!=(&w015)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #806: @15 = (@15-@36) */
  w015 -= w036;
  /* #807: @24 = (@24*@15) */
  w024 *= w015;
  /* #808: @36 = (@36+@24) */
  w036 += w024;
  /* #809: @24 = 0 */
  w024 = 0.;
  /* #810: {@15, @68, @25, @14, NULL, NULL, NULL} = wheel_rail_spatial_contact_outputs(@1, @5, @66, @47, @28, @39, @43, @37, @46, @29, @48, @42, @36, @24, @50, @52) */
  arg1[0]=(&w001);
  arg1[1]=(&w005);
  arg1[2]=(&w066);
  arg1[3]=(&w047);
  arg1[4]=(&w028);
  arg1[5]=(&w039);
  arg1[6]=(&w043);
  arg1[7]=(&w037);
  arg1[8]=(&w046);
  arg1[9]=(&w029);
  arg1[10]=(&w048);
  arg1[11]=(&w042);
  arg1[12]=(&w036);
  arg1[13]=(&w024);
  arg1[14]=(&w050);
  arg1[15]=(&w052);
  res1[0]=(&w015);
  res1[1]=(&w068);
  res1[2]=(&w025);
  res1[3]=(&w014);
  res1[4]=0;
  res1[5]=0;
  res1[6]=0;
  if (casadi_f7(arg1, res1, iw, w, 0)) return 1;
  /* #811: @9 = (@9+@68) */
  w009 += w068;
  /* #812: @1 = (@55+@63) */
  w001  = (w055+w063);
  /* #813: @1 = (@1+@73) */
  w001 += w073;
  /* #814: @1 = (@1+@25) */
  w001 += w025;
  /* #815: @5 = (@56+@64) */
  w005  = (w056+w064);
  /* #816: @5 = (@5+@74) */
  w005 += w074;
  /* #817: @5 = (@5+@14) */
  w005 += w014;
  /* #818: @66 = @2[5] */
  w066 = wr002[5];
  /* #819: @47 = (@12*@66) */
  w047  = (w012*w066);
  /* #820: @5 = (@5-@47) */
  w005 -= w047;
  /* #821: @28 = (@56*@38) */
  w028  = (w056*w038);
  /* #822: @39 = (@64*@34) */
  w039  = (w064*w034);
  /* #823: @28 = (@28+@39) */
  w028 += w039;
  /* #824: @39 = (@74*@27) */
  w039  = (w074*w027);
  /* #825: @28 = (@28+@39) */
  w028 += w039;
  /* #826: @39 = (@14*@61) */
  w039  = (w014*w061);
  /* #827: @28 = (@28+@39) */
  w028 += w039;
  /* #828: @39 = (@55*@30) */
  w039  = (w055*w030);
  /* #829: @28 = (@28+@39) */
  w028 += w039;
  /* #830: @39 = (@63*@41) */
  w039  = (w063*w041);
  /* #831: @28 = (@28+@39) */
  w028 += w039;
  /* #832: @39 = (@73*@44) */
  w039  = (w073*w044);
  /* #833: @28 = (@28+@39) */
  w028 += w039;
  /* #834: @39 = (@25*@65) */
  w039  = (w025*w065);
  /* #835: @28 = (@28+@39) */
  w028 += w039;
  /* #836: @39 = @2[6] */
  w039 = wr002[6];
  /* #837: @37 = (@37*@39) */
  w037 *= w039;
  /* #838: @37 = (@37*@46) */
  w037 *= w046;
  /* #839: @28 = (@28+@37) */
  w028 += w037;
  /* #840: @65 = (@68*@65) */
  w065  = (w068*w065);
  /* #841: @44 = (@72*@44) */
  w044  = (w072*w044);
  /* #842: @41 = (@62*@41) */
  w041  = (w062*w041);
  /* #843: @30 = (@54*@30) */
  w030  = (w054*w030);
  /* #844: @41 = (@41+@30) */
  w041 += w030;
  /* #845: @44 = (@44+@41) */
  w044 += w041;
  /* #846: @65 = (@65+@44) */
  w065 += w044;
  /* #847: @65 = (-@65) */
  w065 = (- w065 );
  /* #848: @40 = (@40*@39) */
  w040 *= w039;
  /* #849: @40 = (@40*@46) */
  w040 *= w046;
  /* #850: @68 = (@68*@61) */
  w068 *= w061;
  /* #851: @72 = (@72*@27) */
  w072 *= w027;
  /* #852: @62 = (@62*@34) */
  w062 *= w034;
  /* #853: @54 = (@54*@38) */
  w054 *= w038;
  /* #854: @62 = (@62+@54) */
  w062 += w054;
  /* #855: @72 = (@72+@62) */
  w072 += w062;
  /* #856: @68 = (@68+@72) */
  w068 += w072;
  /* #857: @40 = (@40+@68) */
  w040 += w068;
  /* #858: @40 = (-@40) */
  w040 = (- w040 );
  /* #859: @68 = 1 */
  w068 = 1.;
  /* #860: @72 = 33 */
  w072 = 33.;
  /* #861: @62 = 34 */
  w062 = 34.;
  /* #862: @54 = 239 */
  w054 = 239.;
  /* #863: @38 = 0 */
  w038 = 0.;
  /* #864: @34 = @0[13] */
  w034 = wr000[13];
  /* #865: @27 = -0.012 */
  w027 = -1.2000000000000000e-02;
  /* #866: @27 = (@34-@27) */
  w027  = (w034-w027);
  /* #867: @61 = 0.0001 */
  w061 = 1.0000000000000000e-04;
  /* #868: @27 = (@27/@61) */
  w027 /= w061;
  /* #869: @61 = floor(@27) */
  w061 = floor( w027 );
  /* #870: @38 = fmax(@38,@61) */
  w038  = casadi_fmax(w038,w061);
  /* #871: @54 = fmin(@54,@38) */
  w054  = casadi_fmin(w054,w038);
  /* #872: @62 = (@62*@54) */
  w062 *= w054;
  /* #873: @72 = (@72+@62) */
  w072 += w062;
  /* #874: @62 = @23[@72] */
  for (rr=(&w062), cr=(&w072); rr!=(&w062)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #875: @27 = (@27-@54) */
  w027 -= w054;
  /* #876: @72 = 33 */
  w072 = 33.;
  /* #877: @38 = 34 */
  w038 = 34.;
  /* #878: @61 = 1 */
  w061 = 1.;
  /* #879: @61 = (@61+@54) */
  w061 += w054;
  /* #880: @38 = (@38*@61) */
  w038 *= w061;
  /* #881: @72 = (@72+@38) */
  w072 += w038;
  /* #882: @38 = @23[@72] */
  for (rr=(&w038), cr=(&w072); rr!=(&w038)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #883: @38 = (@38-@62) */
  w038 -= w062;
  /* #884: @38 = (@27*@38) */
  w038  = (w027*w038);
  /* #885: @62 = (@62+@38) */
  w062 += w038;
  /* #886: @38 = 34 */
  w038 = 34.;
  /* #887: @38 = (@38*@54) */
  w038 *= w054;
  /* #888: @72 = @23[@38] */
  for (rr=(&w072), cr=(&w038); rr!=(&w072)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #889: @38 = 34 */
  w038 = 34.;
  /* #890: @61 = 1 */
  w061 = 1.;
  /* #891: @61 = (@61+@54) */
  w061 += w054;
  /* #892: @38 = (@38*@61) */
  w038 *= w061;
  /* #893: @61 = @23[@38] */
  for (rr=(&w061), cr=(&w038); rr!=(&w061)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #894: @61 = (@61-@72) */
  w061 -= w072;
  /* #895: @61 = (@27*@61) */
  w061  = (w027*w061);
  /* #896: @72 = (@72+@61) */
  w072 += w061;
  /* #897: @72 = (@62-@72) */
  w072  = (w062-w072);
  /* #898: @61 = @0[14] */
  w061 = wr000[14];
  /* #899: @72 = (@72-@61) */
  w072 -= w061;
  /* #900: @38 = @0[15] */
  w038 = wr000[15];
  /* #901: @46 = 32 */
  w046 = 32.;
  /* #902: @44 = 34 */
  w044 = 34.;
  /* #903: @44 = (@44*@54) */
  w044 *= w054;
  /* #904: @46 = (@46+@44) */
  w046 += w044;
  /* #905: @44 = @23[@46] */
  for (rr=(&w044), cr=(&w046); rr!=(&w044)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #906: @46 = 32 */
  w046 = 32.;
  /* #907: @41 = 34 */
  w041 = 34.;
  /* #908: @30 = 1 */
  w030 = 1.;
  /* #909: @30 = (@30+@54) */
  w030 += w054;
  /* #910: @41 = (@41*@30) */
  w041 *= w030;
  /* #911: @46 = (@46+@41) */
  w046 += w041;
  /* #912: @41 = @23[@46] */
  for (rr=(&w041), cr=(&w046); rr!=(&w041)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #913: @41 = (@41-@44) */
  w041 -= w044;
  /* #914: @41 = (@27*@41) */
  w041  = (w027*w041);
  /* #915: @44 = (@44+@41) */
  w044 += w041;
  /* #916: @44 = (@38-@44) */
  w044  = (w038-w044);
  /* #917: @41 = 3 */
  w041 = 3.;
  /* #918: @46 = 34 */
  w046 = 34.;
  /* #919: @46 = (@46*@54) */
  w046 *= w054;
  /* #920: @41 = (@41+@46) */
  w041 += w046;
  /* #921: @46 = @23[@41] */
  for (rr=(&w046), cr=(&w041); rr!=(&w046)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #922: @41 = 3 */
  w041 = 3.;
  /* #923: @30 = 34 */
  w030 = 34.;
  /* #924: @37 = 1 */
  w037 = 1.;
  /* #925: @37 = (@37+@54) */
  w037 += w054;
  /* #926: @30 = (@30*@37) */
  w030 *= w037;
  /* #927: @41 = (@41+@30) */
  w041 += w030;
  /* #928: @30 = @23[@41] */
  for (rr=(&w030), cr=(&w041); rr!=(&w030)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #929: @30 = (@30-@46) */
  w030 -= w046;
  /* #930: @30 = (@27*@30) */
  w030  = (w027*w030);
  /* #931: @46 = (@46+@30) */
  w046 += w030;
  /* #932: @30 = (@46-@34) */
  w030  = (w046-w034);
  /* #933: @41 = 1 */
  w041 = 1.;
  /* #934: @37 = 34 */
  w037 = 34.;
  /* #935: @37 = (@37*@54) */
  w037 *= w054;
  /* #936: @41 = (@41+@37) */
  w041 += w037;
  /* #937: @37 = @23[@41] */
  for (rr=(&w037), cr=(&w041); rr!=(&w037)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #938: @41 = 1 */
  w041 = 1.;
  /* #939: @43 = 34 */
  w043 = 34.;
  /* #940: @48 = 1 */
  w048 = 1.;
  /* #941: @48 = (@48+@54) */
  w048 += w054;
  /* #942: @43 = (@43*@48) */
  w043 *= w048;
  /* #943: @41 = (@41+@43) */
  w041 += w043;
  /* #944: @43 = @23[@41] */
  for (rr=(&w043), cr=(&w041); rr!=(&w043)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #945: @43 = (@43-@37) */
  w043 -= w037;
  /* #946: @43 = (@27*@43) */
  w043  = (w027*w043);
  /* #947: @37 = (@37+@43) */
  w037 += w043;
  /* #948: @43 = (@37+@17) */
  w043  = (w037+w017);
  /* #949: @41 = 2 */
  w041 = 2.;
  /* #950: @48 = 34 */
  w048 = 34.;
  /* #951: @48 = (@48*@54) */
  w048 *= w054;
  /* #952: @41 = (@41+@48) */
  w041 += w048;
  /* #953: @48 = @23[@41] */
  for (rr=(&w048), cr=(&w041); rr!=(&w048)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #954: @41 = 2 */
  w041 = 2.;
  /* #955: @42 = 34 */
  w042 = 34.;
  /* #956: @36 = 1 */
  w036 = 1.;
  /* #957: @36 = (@36+@54) */
  w036 += w054;
  /* #958: @42 = (@42*@36) */
  w042 *= w036;
  /* #959: @41 = (@41+@42) */
  w041 += w042;
  /* #960: @42 = @23[@41] */
  for (rr=(&w042), cr=(&w041); rr!=(&w042)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #961: @42 = (@42-@48) */
  w042 -= w048;
  /* #962: @42 = (@27*@42) */
  w042  = (w027*w042);
  /* #963: @48 = (@48+@42) */
  w048 += w042;
  /* #964: @42 = tan(@48) */
  w042 = tan( w048 );
  /* #965: @42 = (@43*@42) */
  w042  = (w043*w042);
  /* #966: @30 = (@30-@42) */
  w030 -= w042;
  /* #967: @30 = (@44*@30) */
  w030  = (w044*w030);
  /* #968: @72 = (@72-@30) */
  w072 -= w030;
  /* #969: @30 = 4 */
  w030 = 4.;
  /* #970: @42 = 34 */
  w042 = 34.;
  /* #971: @42 = (@42*@54) */
  w042 *= w054;
  /* #972: @30 = (@30+@42) */
  w030 += w042;
  /* #973: @42 = @23[@30] */
  for (rr=(&w042), cr=(&w030); rr!=(&w042)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #974: @30 = 4 */
  w030 = 4.;
  /* #975: @41 = 34 */
  w041 = 34.;
  /* #976: @36 = 1 */
  w036 = 1.;
  /* #977: @36 = (@36+@54) */
  w036 += w054;
  /* #978: @41 = (@41*@36) */
  w041 *= w036;
  /* #979: @30 = (@30+@41) */
  w030 += w041;
  /* #980: @41 = @23[@30] */
  for (rr=(&w041), cr=(&w030); rr!=(&w041)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #981: @41 = (@41-@42) */
  w041 -= w042;
  /* #982: @41 = (@27*@41) */
  w041  = (w027*w041);
  /* #983: @42 = (@42+@41) */
  w042 += w041;
  /* #984: @41 = @35[12] */
  w041 = wr035[12];
  /* #985: @30 = 1 */
  w030 = 1.;
  /* #986: @36 = (@43/@17) */
  w036  = (w043/w017);
  /* #987: @30 = (@30-@36) */
  w030 -= w036;
  /* #988: @30 = (@29*@30) */
  w030  = (w029*w030);
  /* #989: @30 = (@41+@30) */
  w030  = (w041+w030);
  /* #990: @36 = @35[16] */
  w036 = wr035[16];
  /* #991: @37 = (@17+@37) */
  w037  = (w017+w037);
  /* #992: @24 = (@36*@37) */
  w024  = (w036*w037);
  /* #993: @30 = (@30-@24) */
  w030 -= w024;
  /* #994: @24 = @35[17] */
  w024 = wr035[17];
  /* #995: @67 = (@46-@34) */
  w067  = (w046-w034);
  /* #996: @69 = (@24*@67) */
  w069  = (w024*w067);
  /* #997: @30 = (@30-@69) */
  w030 -= w069;
  /* #998: @69 = @35[13] */
  w069 = wr035[13];
  /* #999: @71 = @35[15] */
  w071 = wr035[15];
  /* #1000: @78 = (@71*@37) */
  w078  = (w071*w037);
  /* #1001: @78 = (@69+@78) */
  w078  = (w069+w078);
  /* #1002: @79 = @0[17] */
  w079 = wr000[17];
  /* #1003: @80 = (@29*@79) */
  w080  = (w029*w079);
  /* #1004: @80 = (@80*@43) */
  w080 *= w043;
  /* #1005: @80 = (@80/@17) */
  w080 /= w017;
  /* #1006: @78 = (@78-@80) */
  w078 -= w080;
  /* #1007: @80 = @35[14] */
  w080 = wr035[14];
  /* #1008: @81 = (@71*@67) */
  w081  = (w071*w067);
  /* #1009: @81 = (@80+@81) */
  w081  = (w080+w081);
  /* #1010: @45 = (@36+@45) */
  w045  = (w036+w045);
  /* #1011: @82 = 5 */
  w082 = 5.;
  /* #1012: @83 = 34 */
  w083 = 34.;
  /* #1013: @83 = (@83*@54) */
  w083 *= w054;
  /* #1014: @82 = (@82+@83) */
  w082 += w083;
  /* #1015: @83 = @23[@82] */
  for (rr=(&w083), cr=(&w082); rr!=(&w083)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #1016: @82 = 5 */
  w082 = 5.;
  /* #1017: @84 = 34 */
  w084 = 34.;
  /* #1018: @85 = 1 */
  w085 = 1.;
  /* #1019: @85 = (@85+@54) */
  w085 += w054;
  /* #1020: @84 = (@84*@85) */
  w084 *= w085;
  /* #1021: @82 = (@82+@84) */
  w082 += w084;
  /* #1022: @84 = @23[@82] */
  for (rr=(&w084), cr=(&w082); rr!=(&w084)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #1023: @84 = (@84-@83) */
  w084 -= w083;
  /* #1024: @84 = (@27*@84) */
  w084  = (w027*w084);
  /* #1025: @83 = (@83+@84) */
  w083 += w084;
  /* #1026: @84 = 6 */
  w084 = 6.;
  /* #1027: @82 = 34 */
  w082 = 34.;
  /* #1028: @82 = (@82*@54) */
  w082 *= w054;
  /* #1029: @84 = (@84+@82) */
  w084 += w082;
  /* #1030: @82 = @23[@84] */
  for (rr=(&w082), cr=(&w084); rr!=(&w082)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #1031: @84 = 6 */
  w084 = 6.;
  /* #1032: @85 = 34 */
  w085 = 34.;
  /* #1033: @86 = 1 */
  w086 = 1.;
  /* #1034: @86 = (@86+@54) */
  w086 += w054;
  /* #1035: @85 = (@85*@86) */
  w085 *= w086;
  /* #1036: @84 = (@84+@85) */
  w084 += w085;
  /* #1037: @85 = @23[@84] */
  for (rr=(&w085), cr=(&w084); rr!=(&w085)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #1038: @85 = (@85-@82) */
  w085 -= w082;
  /* #1039: @85 = (@27*@85) */
  w085  = (w027*w085);
  /* #1040: @82 = (@82+@85) */
  w082 += w085;
  /* #1041: @85 = 7 */
  w085 = 7.;
  /* #1042: @84 = 34 */
  w084 = 34.;
  /* #1043: @84 = (@84*@54) */
  w084 *= w054;
  /* #1044: @85 = (@85+@84) */
  w085 += w084;
  /* #1045: @84 = @23[@85] */
  for (rr=(&w084), cr=(&w085); rr!=(&w084)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #1046: @85 = 7 */
  w085 = 7.;
  /* #1047: @86 = 34 */
  w086 = 34.;
  /* #1048: @87 = 1 */
  w087 = 1.;
  /* #1049: @87 = (@87+@54) */
  w087 += w054;
  /* #1050: @86 = (@86*@87) */
  w086 *= w087;
  /* #1051: @85 = (@85+@86) */
  w085 += w086;
  /* #1052: @86 = @23[@85] */
  for (rr=(&w086), cr=(&w085); rr!=(&w086)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #1053: @86 = (@86-@84) */
  w086 -= w084;
  /* #1054: @86 = (@27*@86) */
  w086  = (w027*w086);
  /* #1055: @84 = (@84+@86) */
  w084 += w086;
  /* #1056: @86 = 0 */
  w086 = 0.;
  /* #1057: {@85, @87, @88, @89, @90, @91, @92} = wheel_rail_spatial_contact_outputs(@68, @72, @48, @42, @30, @78, @81, @24, @45, @29, @83, @82, @84, @86, @50, @52) */
  arg1[0]=(&w068);
  arg1[1]=(&w072);
  arg1[2]=(&w048);
  arg1[3]=(&w042);
  arg1[4]=(&w030);
  arg1[5]=(&w078);
  arg1[6]=(&w081);
  arg1[7]=(&w024);
  arg1[8]=(&w045);
  arg1[9]=(&w029);
  arg1[10]=(&w083);
  arg1[11]=(&w082);
  arg1[12]=(&w084);
  arg1[13]=(&w086);
  arg1[14]=(&w050);
  arg1[15]=(&w052);
  res1[0]=(&w085);
  res1[1]=(&w087);
  res1[2]=(&w088);
  res1[3]=(&w089);
  res1[4]=(&w090);
  res1[5]=(&w091);
  res1[6]=(&w092);
  if (casadi_f7(arg1, res1, iw, w, 0)) return 1;
  /* #1058: @68 = 1 */
  w068 = 1.;
  /* #1059: @72 = 8 */
  w072 = 8.;
  /* #1060: @42 = 34 */
  w042 = 34.;
  /* #1061: @42 = (@42*@54) */
  w042 *= w054;
  /* #1062: @72 = (@72+@42) */
  w072 += w042;
  /* #1063: @42 = @23[@72] */
  for (rr=(&w042), cr=(&w072); rr!=(&w042)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #1064: @72 = 8 */
  w072 = 8.;
  /* #1065: @30 = 34 */
  w030 = 34.;
  /* #1066: @78 = 1 */
  w078 = 1.;
  /* #1067: @78 = (@78+@54) */
  w078 += w054;
  /* #1068: @30 = (@30*@78) */
  w030 *= w078;
  /* #1069: @72 = (@72+@30) */
  w072 += w030;
  /* #1070: @30 = @23[@72] */
  for (rr=(&w030), cr=(&w072); rr!=(&w030)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #1071: @30 = (@30-@42) */
  w030 -= w042;
  /* #1072: @30 = (@27*@30) */
  w030  = (w027*w030);
  /* #1073: @42 = (@42+@30) */
  w042 += w030;
  /* #1074: @62 = (@62-@42) */
  w062 -= w042;
  /* #1075: @62 = (@62-@61) */
  w062 -= w061;
  /* #1076: @42 = 11 */
  w042 = 11.;
  /* #1077: @30 = 34 */
  w030 = 34.;
  /* #1078: @30 = (@30*@54) */
  w030 *= w054;
  /* #1079: @42 = (@42+@30) */
  w042 += w030;
  /* #1080: @30 = @23[@42] */
  for (rr=(&w030), cr=(&w042); rr!=(&w030)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #1081: @42 = 11 */
  w042 = 11.;
  /* #1082: @72 = 34 */
  w072 = 34.;
  /* #1083: @78 = 1 */
  w078 = 1.;
  /* #1084: @78 = (@78+@54) */
  w078 += w054;
  /* #1085: @72 = (@72*@78) */
  w072 *= w078;
  /* #1086: @42 = (@42+@72) */
  w042 += w072;
  /* #1087: @72 = @23[@42] */
  for (rr=(&w072), cr=(&w042); rr!=(&w072)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #1088: @72 = (@72-@30) */
  w072 -= w030;
  /* #1089: @72 = (@27*@72) */
  w072  = (w027*w072);
  /* #1090: @30 = (@30+@72) */
  w030 += w072;
  /* #1091: @72 = (@30-@34) */
  w072  = (w030-w034);
  /* #1092: @42 = 9 */
  w042 = 9.;
  /* #1093: @78 = 34 */
  w078 = 34.;
  /* #1094: @78 = (@78*@54) */
  w078 *= w054;
  /* #1095: @42 = (@42+@78) */
  w042 += w078;
  /* #1096: @78 = @23[@42] */
  for (rr=(&w078), cr=(&w042); rr!=(&w078)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #1097: @42 = 9 */
  w042 = 9.;
  /* #1098: @81 = 34 */
  w081 = 34.;
  /* #1099: @83 = 1 */
  w083 = 1.;
  /* #1100: @83 = (@83+@54) */
  w083 += w054;
  /* #1101: @81 = (@81*@83) */
  w081 *= w083;
  /* #1102: @42 = (@42+@81) */
  w042 += w081;
  /* #1103: @81 = @23[@42] */
  for (rr=(&w081), cr=(&w042); rr!=(&w081)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #1104: @81 = (@81-@78) */
  w081 -= w078;
  /* #1105: @81 = (@27*@81) */
  w081  = (w027*w081);
  /* #1106: @78 = (@78+@81) */
  w078 += w081;
  /* #1107: @81 = (@78+@17) */
  w081  = (w078+w017);
  /* #1108: @42 = 10 */
  w042 = 10.;
  /* #1109: @83 = 34 */
  w083 = 34.;
  /* #1110: @83 = (@83*@54) */
  w083 *= w054;
  /* #1111: @42 = (@42+@83) */
  w042 += w083;
  /* #1112: @83 = @23[@42] */
  for (rr=(&w083), cr=(&w042); rr!=(&w083)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #1113: @42 = 10 */
  w042 = 10.;
  /* #1114: @82 = 34 */
  w082 = 34.;
  /* #1115: @84 = 1 */
  w084 = 1.;
  /* #1116: @84 = (@84+@54) */
  w084 += w054;
  /* #1117: @82 = (@82*@84) */
  w082 *= w084;
  /* #1118: @42 = (@42+@82) */
  w042 += w082;
  /* #1119: @82 = @23[@42] */
  for (rr=(&w082), cr=(&w042); rr!=(&w082)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #1120: @82 = (@82-@83) */
  w082 -= w083;
  /* #1121: @82 = (@27*@82) */
  w082  = (w027*w082);
  /* #1122: @83 = (@83+@82) */
  w083 += w082;
  /* #1123: @82 = tan(@83) */
  w082 = tan( w083 );
  /* #1124: @82 = (@81*@82) */
  w082  = (w081*w082);
  /* #1125: @72 = (@72-@82) */
  w072 -= w082;
  /* #1126: @44 = (@44*@72) */
  w044 *= w072;
  /* #1127: @62 = (@62-@44) */
  w062 -= w044;
  /* #1128: @44 = 12 */
  w044 = 12.;
  /* #1129: @72 = 34 */
  w072 = 34.;
  /* #1130: @72 = (@72*@54) */
  w072 *= w054;
  /* #1131: @44 = (@44+@72) */
  w044 += w072;
  /* #1132: @72 = @23[@44] */
  for (rr=(&w072), cr=(&w044); rr!=(&w072)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #1133: @44 = 12 */
  w044 = 12.;
  /* #1134: @82 = 34 */
  w082 = 34.;
  /* #1135: @42 = 1 */
  w042 = 1.;
  /* #1136: @42 = (@42+@54) */
  w042 += w054;
  /* #1137: @82 = (@82*@42) */
  w082 *= w042;
  /* #1138: @44 = (@44+@82) */
  w044 += w082;
  /* #1139: @82 = @23[@44] */
  for (rr=(&w082), cr=(&w044); rr!=(&w082)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #1140: @82 = (@82-@72) */
  w082 -= w072;
  /* #1141: @82 = (@27*@82) */
  w082  = (w027*w082);
  /* #1142: @72 = (@72+@82) */
  w072 += w082;
  /* #1143: @82 = 1 */
  w082 = 1.;
  /* #1144: @44 = (@81/@17) */
  w044  = (w081/w017);
  /* #1145: @82 = (@82-@44) */
  w082 -= w044;
  /* #1146: @82 = (@29*@82) */
  w082  = (w029*w082);
  /* #1147: @82 = (@41+@82) */
  w082  = (w041+w082);
  /* #1148: @78 = (@17+@78) */
  w078  = (w017+w078);
  /* #1149: @44 = (@36*@78) */
  w044  = (w036*w078);
  /* #1150: @82 = (@82-@44) */
  w082 -= w044;
  /* #1151: @30 = (@30-@34) */
  w030 -= w034;
  /* #1152: @44 = (@24*@30) */
  w044  = (w024*w030);
  /* #1153: @82 = (@82-@44) */
  w082 -= w044;
  /* #1154: @44 = (@71*@78) */
  w044  = (w071*w078);
  /* #1155: @44 = (@69+@44) */
  w044  = (w069+w044);
  /* #1156: @42 = (@29*@79) */
  w042  = (w029*w079);
  /* #1157: @42 = (@42*@81) */
  w042 *= w081;
  /* #1158: @42 = (@42/@17) */
  w042 /= w017;
  /* #1159: @44 = (@44-@42) */
  w044 -= w042;
  /* #1160: @42 = (@71*@30) */
  w042  = (w071*w030);
  /* #1161: @42 = (@80+@42) */
  w042  = (w080+w042);
  /* #1162: @81 = 13 */
  w081 = 13.;
  /* #1163: @84 = 34 */
  w084 = 34.;
  /* #1164: @84 = (@84*@54) */
  w084 *= w054;
  /* #1165: @81 = (@81+@84) */
  w081 += w084;
  /* #1166: @84 = @23[@81] */
  for (rr=(&w084), cr=(&w081); rr!=(&w084)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #1167: @81 = 13 */
  w081 = 13.;
  /* #1168: @86 = 34 */
  w086 = 34.;
  /* #1169: @93 = 1 */
  w093 = 1.;
  /* #1170: @93 = (@93+@54) */
  w093 += w054;
  /* #1171: @86 = (@86*@93) */
  w086 *= w093;
  /* #1172: @81 = (@81+@86) */
  w081 += w086;
  /* #1173: @86 = @23[@81] */
  for (rr=(&w086), cr=(&w081); rr!=(&w086)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #1174: @86 = (@86-@84) */
  w086 -= w084;
  /* #1175: @86 = (@27*@86) */
  w086  = (w027*w086);
  /* #1176: @84 = (@84+@86) */
  w084 += w086;
  /* #1177: @86 = 14 */
  w086 = 14.;
  /* #1178: @81 = 34 */
  w081 = 34.;
  /* #1179: @81 = (@81*@54) */
  w081 *= w054;
  /* #1180: @86 = (@86+@81) */
  w086 += w081;
  /* #1181: @81 = @23[@86] */
  for (rr=(&w081), cr=(&w086); rr!=(&w081)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #1182: @86 = 14 */
  w086 = 14.;
  /* #1183: @93 = 34 */
  w093 = 34.;
  /* #1184: @94 = 1 */
  w094 = 1.;
  /* #1185: @94 = (@94+@54) */
  w094 += w054;
  /* #1186: @93 = (@93*@94) */
  w093 *= w094;
  /* #1187: @86 = (@86+@93) */
  w086 += w093;
  /* #1188: @93 = @23[@86] */
  for (rr=(&w093), cr=(&w086); rr!=(&w093)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #1189: @93 = (@93-@81) */
  w093 -= w081;
  /* #1190: @93 = (@27*@93) */
  w093  = (w027*w093);
  /* #1191: @81 = (@81+@93) */
  w081 += w093;
  /* #1192: @93 = 15 */
  w093 = 15.;
  /* #1193: @86 = 34 */
  w086 = 34.;
  /* #1194: @86 = (@86*@54) */
  w086 *= w054;
  /* #1195: @93 = (@93+@86) */
  w093 += w086;
  /* #1196: @86 = @23[@93] */
  for (rr=(&w086), cr=(&w093); rr!=(&w086)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #1197: @93 = 15 */
  w093 = 15.;
  /* #1198: @94 = 34 */
  w094 = 34.;
  /* #1199: @95 = 1 */
  w095 = 1.;
  /* #1200: @95 = (@95+@54) */
  w095 += w054;
  /* #1201: @94 = (@94*@95) */
  w094 *= w095;
  /* #1202: @93 = (@93+@94) */
  w093 += w094;
  /* #1203: @94 = @23[@93] */
  for (rr=(&w094), cr=(&w093); rr!=(&w094)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #1204: @94 = (@94-@86) */
  w094 -= w086;
  /* #1205: @94 = (@27*@94) */
  w094  = (w027*w094);
  /* #1206: @86 = (@86+@94) */
  w086 += w094;
  /* #1207: @94 = 0 */
  w094 = 0.;
  /* #1208: {@93, @95, @96, @97, NULL, NULL, NULL} = wheel_rail_spatial_contact_outputs(@68, @62, @83, @72, @82, @44, @42, @24, @45, @29, @84, @81, @86, @94, @50, @52) */
  arg1[0]=(&w068);
  arg1[1]=(&w062);
  arg1[2]=(&w083);
  arg1[3]=(&w072);
  arg1[4]=(&w082);
  arg1[5]=(&w044);
  arg1[6]=(&w042);
  arg1[7]=(&w024);
  arg1[8]=(&w045);
  arg1[9]=(&w029);
  arg1[10]=(&w084);
  arg1[11]=(&w081);
  arg1[12]=(&w086);
  arg1[13]=(&w094);
  arg1[14]=(&w050);
  arg1[15]=(&w052);
  res1[0]=(&w093);
  res1[1]=(&w095);
  res1[2]=(&w096);
  res1[3]=(&w097);
  res1[4]=0;
  res1[5]=0;
  res1[6]=0;
  if (casadi_f7(arg1, res1, iw, w, 0)) return 1;
  /* #1209: @68 = (@87+@95) */
  w068  = (w087+w095);
  /* #1210: @62 = -1 */
  w062 = -1.;
  /* #1211: @83 = 33 */
  w083 = 33.;
  /* #1212: @72 = 34 */
  w072 = 34.;
  /* #1213: @72 = (@72*@54) */
  w072 *= w054;
  /* #1214: @83 = (@83+@72) */
  w083 += w072;
  /* #1215: @72 = @23[@83] */
  for (rr=(&w072), cr=(&w083); rr!=(&w072)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #1216: @83 = 33 */
  w083 = 33.;
  /* #1217: @82 = 34 */
  w082 = 34.;
  /* #1218: @44 = 1 */
  w044 = 1.;
  /* #1219: @44 = (@44+@54) */
  w044 += w054;
  /* #1220: @82 = (@82*@44) */
  w082 *= w044;
  /* #1221: @83 = (@83+@82) */
  w083 += w082;
  /* #1222: @82 = @23[@83] */
  for (rr=(&w082), cr=(&w083); rr!=(&w082)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #1223: @82 = (@82-@72) */
  w082 -= w072;
  /* #1224: @82 = (@27*@82) */
  w082  = (w027*w082);
  /* #1225: @72 = (@72+@82) */
  w072 += w082;
  /* #1226: @82 = 16 */
  w082 = 16.;
  /* #1227: @83 = 34 */
  w083 = 34.;
  /* #1228: @83 = (@83*@54) */
  w083 *= w054;
  /* #1229: @82 = (@82+@83) */
  w082 += w083;
  /* #1230: @83 = @23[@82] */
  for (rr=(&w083), cr=(&w082); rr!=(&w083)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #1231: @82 = 16 */
  w082 = 16.;
  /* #1232: @44 = 34 */
  w044 = 34.;
  /* #1233: @42 = 1 */
  w042 = 1.;
  /* #1234: @42 = (@42+@54) */
  w042 += w054;
  /* #1235: @44 = (@44*@42) */
  w044 *= w042;
  /* #1236: @82 = (@82+@44) */
  w082 += w044;
  /* #1237: @44 = @23[@82] */
  for (rr=(&w044), cr=(&w082); rr!=(&w044)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #1238: @44 = (@44-@83) */
  w044 -= w083;
  /* #1239: @44 = (@27*@44) */
  w044  = (w027*w044);
  /* #1240: @83 = (@83+@44) */
  w083 += w044;
  /* #1241: @83 = (@72-@83) */
  w083  = (w072-w083);
  /* #1242: @83 = (@83-@61) */
  w083 -= w061;
  /* #1243: @44 = 32 */
  w044 = 32.;
  /* #1244: @82 = 34 */
  w082 = 34.;
  /* #1245: @82 = (@82*@54) */
  w082 *= w054;
  /* #1246: @44 = (@44+@82) */
  w044 += w082;
  /* #1247: @82 = @23[@44] */
  for (rr=(&w082), cr=(&w044); rr!=(&w082)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #1248: @44 = 32 */
  w044 = 32.;
  /* #1249: @42 = 34 */
  w042 = 34.;
  /* #1250: @84 = 1 */
  w084 = 1.;
  /* #1251: @84 = (@84+@54) */
  w084 += w054;
  /* #1252: @42 = (@42*@84) */
  w042 *= w084;
  /* #1253: @44 = (@44+@42) */
  w044 += w042;
  /* #1254: @42 = @23[@44] */
  for (rr=(&w042), cr=(&w044); rr!=(&w042)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #1255: @42 = (@42-@82) */
  w042 -= w082;
  /* #1256: @42 = (@27*@42) */
  w042  = (w027*w042);
  /* #1257: @82 = (@82+@42) */
  w082 += w042;
  /* #1258: @38 = (@38-@82) */
  w038 -= w082;
  /* #1259: @82 = 19 */
  w082 = 19.;
  /* #1260: @42 = 34 */
  w042 = 34.;
  /* #1261: @42 = (@42*@54) */
  w042 *= w054;
  /* #1262: @82 = (@82+@42) */
  w082 += w042;
  /* #1263: @42 = @23[@82] */
  for (rr=(&w042), cr=(&w082); rr!=(&w042)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #1264: @82 = 19 */
  w082 = 19.;
  /* #1265: @44 = 34 */
  w044 = 34.;
  /* #1266: @84 = 1 */
  w084 = 1.;
  /* #1267: @84 = (@84+@54) */
  w084 += w054;
  /* #1268: @44 = (@44*@84) */
  w044 *= w084;
  /* #1269: @82 = (@82+@44) */
  w082 += w044;
  /* #1270: @44 = @23[@82] */
  for (rr=(&w044), cr=(&w082); rr!=(&w044)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #1271: @44 = (@44-@42) */
  w044 -= w042;
  /* #1272: @44 = (@27*@44) */
  w044  = (w027*w044);
  /* #1273: @42 = (@42+@44) */
  w042 += w044;
  /* #1274: @44 = (@42-@34) */
  w044  = (w042-w034);
  /* #1275: @82 = 17 */
  w082 = 17.;
  /* #1276: @84 = 34 */
  w084 = 34.;
  /* #1277: @84 = (@84*@54) */
  w084 *= w054;
  /* #1278: @82 = (@82+@84) */
  w082 += w084;
  /* #1279: @84 = @23[@82] */
  for (rr=(&w084), cr=(&w082); rr!=(&w084)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #1280: @82 = 17 */
  w082 = 17.;
  /* #1281: @81 = 34 */
  w081 = 34.;
  /* #1282: @86 = 1 */
  w086 = 1.;
  /* #1283: @86 = (@86+@54) */
  w086 += w054;
  /* #1284: @81 = (@81*@86) */
  w081 *= w086;
  /* #1285: @82 = (@82+@81) */
  w082 += w081;
  /* #1286: @81 = @23[@82] */
  for (rr=(&w081), cr=(&w082); rr!=(&w081)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #1287: @81 = (@81-@84) */
  w081 -= w084;
  /* #1288: @81 = (@27*@81) */
  w081  = (w027*w081);
  /* #1289: @84 = (@84+@81) */
  w084 += w081;
  /* #1290: @81 = (@17+@84) */
  w081  = (w017+w084);
  /* #1291: @82 = 18 */
  w082 = 18.;
  /* #1292: @86 = 34 */
  w086 = 34.;
  /* #1293: @86 = (@86*@54) */
  w086 *= w054;
  /* #1294: @82 = (@82+@86) */
  w082 += w086;
  /* #1295: @86 = @23[@82] */
  for (rr=(&w086), cr=(&w082); rr!=(&w086)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #1296: @82 = 18 */
  w082 = 18.;
  /* #1297: @94 = 34 */
  w094 = 34.;
  /* #1298: @98 = 1 */
  w098 = 1.;
  /* #1299: @98 = (@98+@54) */
  w098 += w054;
  /* #1300: @94 = (@94*@98) */
  w094 *= w098;
  /* #1301: @82 = (@82+@94) */
  w082 += w094;
  /* #1302: @94 = @23[@82] */
  for (rr=(&w094), cr=(&w082); rr!=(&w094)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #1303: @94 = (@94-@86) */
  w094 -= w086;
  /* #1304: @94 = (@27*@94) */
  w094  = (w027*w094);
  /* #1305: @86 = (@86+@94) */
  w086 += w094;
  /* #1306: @94 = tan(@86) */
  w094 = tan( w086 );
  /* #1307: @94 = (@81*@94) */
  w094  = (w081*w094);
  /* #1308: @44 = (@44+@94) */
  w044 += w094;
  /* #1309: @44 = (@38*@44) */
  w044  = (w038*w044);
  /* #1310: @83 = (@83-@44) */
  w083 -= w044;
  /* #1311: @44 = 20 */
  w044 = 20.;
  /* #1312: @94 = 34 */
  w094 = 34.;
  /* #1313: @94 = (@94*@54) */
  w094 *= w054;
  /* #1314: @44 = (@44+@94) */
  w044 += w094;
  /* #1315: @94 = @23[@44] */
  for (rr=(&w094), cr=(&w044); rr!=(&w094)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #1316: @44 = 20 */
  w044 = 20.;
  /* #1317: @82 = 34 */
  w082 = 34.;
  /* #1318: @98 = 1 */
  w098 = 1.;
  /* #1319: @98 = (@98+@54) */
  w098 += w054;
  /* #1320: @82 = (@82*@98) */
  w082 *= w098;
  /* #1321: @44 = (@44+@82) */
  w044 += w082;
  /* #1322: @82 = @23[@44] */
  for (rr=(&w082), cr=(&w044); rr!=(&w082)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #1323: @82 = (@82-@94) */
  w082 -= w094;
  /* #1324: @82 = (@27*@82) */
  w082  = (w027*w082);
  /* #1325: @94 = (@94+@82) */
  w094 += w082;
  /* #1326: @82 = 1 */
  w082 = 1.;
  /* #1327: @84 = (@84+@17) */
  w084 += w017;
  /* #1328: @44 = (@84/@17) */
  w044  = (w084/w017);
  /* #1329: @82 = (@82-@44) */
  w082 -= w044;
  /* #1330: @82 = (@29*@82) */
  w082  = (w029*w082);
  /* #1331: @82 = (@41+@82) */
  w082  = (w041+w082);
  /* #1332: @44 = (@36*@81) */
  w044  = (w036*w081);
  /* #1333: @82 = (@82-@44) */
  w082 -= w044;
  /* #1334: @44 = (@42-@34) */
  w044  = (w042-w034);
  /* #1335: @98 = (@24*@44) */
  w098  = (w024*w044);
  /* #1336: @82 = (@82-@98) */
  w082 -= w098;
  /* #1337: @98 = (@71*@81) */
  w098  = (w071*w081);
  /* #1338: @98 = (@69+@98) */
  w098  = (w069+w098);
  /* #1339: @99 = (@29*@79) */
  w099  = (w029*w079);
  /* #1340: @99 = (@99*@84) */
  w099 *= w084;
  /* #1341: @99 = (@99/@17) */
  w099 /= w017;
  /* #1342: @98 = (@98-@99) */
  w098 -= w099;
  /* #1343: @99 = (@71*@44) */
  w099  = (w071*w044);
  /* #1344: @99 = (@80+@99) */
  w099  = (w080+w099);
  /* #1345: @100 = 21 */
  w100 = 21.;
  /* #1346: @101 = 34 */
  w101 = 34.;
  /* #1347: @101 = (@101*@54) */
  w101 *= w054;
  /* #1348: @100 = (@100+@101) */
  w100 += w101;
  /* #1349: @101 = @23[@100] */
  for (rr=(&w101), cr=(&w100); rr!=(&w101)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #1350: @100 = 21 */
  w100 = 21.;
  /* #1351: @102 = 34 */
  w102 = 34.;
  /* #1352: @103 = 1 */
  w103 = 1.;
  /* #1353: @103 = (@103+@54) */
  w103 += w054;
  /* #1354: @102 = (@102*@103) */
  w102 *= w103;
  /* #1355: @100 = (@100+@102) */
  w100 += w102;
  /* #1356: @102 = @23[@100] */
  for (rr=(&w102), cr=(&w100); rr!=(&w102)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #1357: @102 = (@102-@101) */
  w102 -= w101;
  /* #1358: @102 = (@27*@102) */
  w102  = (w027*w102);
  /* #1359: @101 = (@101+@102) */
  w101 += w102;
  /* #1360: @102 = 22 */
  w102 = 22.;
  /* #1361: @100 = 34 */
  w100 = 34.;
  /* #1362: @100 = (@100*@54) */
  w100 *= w054;
  /* #1363: @102 = (@102+@100) */
  w102 += w100;
  /* #1364: @100 = @23[@102] */
  for (rr=(&w100), cr=(&w102); rr!=(&w100)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #1365: @102 = 22 */
  w102 = 22.;
  /* #1366: @103 = 34 */
  w103 = 34.;
  /* #1367: @104 = 1 */
  w104 = 1.;
  /* #1368: @104 = (@104+@54) */
  w104 += w054;
  /* #1369: @103 = (@103*@104) */
  w103 *= w104;
  /* #1370: @102 = (@102+@103) */
  w102 += w103;
  /* #1371: @103 = @23[@102] */
  for (rr=(&w103), cr=(&w102); rr!=(&w103)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #1372: @103 = (@103-@100) */
  w103 -= w100;
  /* #1373: @103 = (@27*@103) */
  w103  = (w027*w103);
  /* #1374: @100 = (@100+@103) */
  w100 += w103;
  /* #1375: @103 = 23 */
  w103 = 23.;
  /* #1376: @102 = 34 */
  w102 = 34.;
  /* #1377: @102 = (@102*@54) */
  w102 *= w054;
  /* #1378: @103 = (@103+@102) */
  w103 += w102;
  /* #1379: @102 = @23[@103] */
  for (rr=(&w102), cr=(&w103); rr!=(&w102)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #1380: @103 = 23 */
  w103 = 23.;
  /* #1381: @104 = 34 */
  w104 = 34.;
  /* #1382: @105 = 1 */
  w105 = 1.;
  /* #1383: @105 = (@105+@54) */
  w105 += w054;
  /* #1384: @104 = (@104*@105) */
  w104 *= w105;
  /* #1385: @103 = (@103+@104) */
  w103 += w104;
  /* #1386: @104 = @23[@103] */
  for (rr=(&w104), cr=(&w103); rr!=(&w104)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #1387: @104 = (@104-@102) */
  w104 -= w102;
  /* #1388: @104 = (@27*@104) */
  w104  = (w027*w104);
  /* #1389: @102 = (@102+@104) */
  w102 += w104;
  /* #1390: @104 = 0 */
  w104 = 0.;
  /* #1391: {@103, @105, @106, @107, @108, @109, @110} = wheel_rail_spatial_contact_outputs(@62, @83, @86, @94, @82, @98, @99, @24, @45, @29, @101, @100, @102, @104, @50, @52) */
  arg1[0]=(&w062);
  arg1[1]=(&w083);
  arg1[2]=(&w086);
  arg1[3]=(&w094);
  arg1[4]=(&w082);
  arg1[5]=(&w098);
  arg1[6]=(&w099);
  arg1[7]=(&w024);
  arg1[8]=(&w045);
  arg1[9]=(&w029);
  arg1[10]=(&w101);
  arg1[11]=(&w100);
  arg1[12]=(&w102);
  arg1[13]=(&w104);
  arg1[14]=(&w050);
  arg1[15]=(&w052);
  res1[0]=(&w103);
  res1[1]=(&w105);
  res1[2]=(&w106);
  res1[3]=(&w107);
  res1[4]=(&w108);
  res1[5]=(&w109);
  res1[6]=(&w110);
  if (casadi_f7(arg1, res1, iw, w, 0)) return 1;
  /* #1392: @68 = (@68+@105) */
  w068 += w105;
  /* #1393: @62 = -1 */
  w062 = -1.;
  /* #1394: @83 = 24 */
  w083 = 24.;
  /* #1395: @94 = 34 */
  w094 = 34.;
  /* #1396: @94 = (@94*@54) */
  w094 *= w054;
  /* #1397: @83 = (@83+@94) */
  w083 += w094;
  /* #1398: @94 = @23[@83] */
  for (rr=(&w094), cr=(&w083); rr!=(&w094)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #1399: @83 = 24 */
  w083 = 24.;
  /* #1400: @82 = 34 */
  w082 = 34.;
  /* #1401: @98 = 1 */
  w098 = 1.;
  /* #1402: @98 = (@98+@54) */
  w098 += w054;
  /* #1403: @82 = (@82*@98) */
  w082 *= w098;
  /* #1404: @83 = (@83+@82) */
  w083 += w082;
  /* #1405: @82 = @23[@83] */
  for (rr=(&w082), cr=(&w083); rr!=(&w082)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #1406: @82 = (@82-@94) */
  w082 -= w094;
  /* #1407: @82 = (@27*@82) */
  w082  = (w027*w082);
  /* #1408: @94 = (@94+@82) */
  w094 += w082;
  /* #1409: @72 = (@72-@94) */
  w072 -= w094;
  /* #1410: @72 = (@72-@61) */
  w072 -= w061;
  /* #1411: @61 = 27 */
  w061 = 27.;
  /* #1412: @94 = 34 */
  w094 = 34.;
  /* #1413: @94 = (@94*@54) */
  w094 *= w054;
  /* #1414: @61 = (@61+@94) */
  w061 += w094;
  /* #1415: @94 = @23[@61] */
  for (rr=(&w094), cr=(&w061); rr!=(&w094)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #1416: @61 = 27 */
  w061 = 27.;
  /* #1417: @82 = 34 */
  w082 = 34.;
  /* #1418: @83 = 1 */
  w083 = 1.;
  /* #1419: @83 = (@83+@54) */
  w083 += w054;
  /* #1420: @82 = (@82*@83) */
  w082 *= w083;
  /* #1421: @61 = (@61+@82) */
  w061 += w082;
  /* #1422: @82 = @23[@61] */
  for (rr=(&w082), cr=(&w061); rr!=(&w082)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #1423: @82 = (@82-@94) */
  w082 -= w094;
  /* #1424: @82 = (@27*@82) */
  w082  = (w027*w082);
  /* #1425: @94 = (@94+@82) */
  w094 += w082;
  /* #1426: @82 = (@94-@34) */
  w082  = (w094-w034);
  /* #1427: @61 = 25 */
  w061 = 25.;
  /* #1428: @83 = 34 */
  w083 = 34.;
  /* #1429: @83 = (@83*@54) */
  w083 *= w054;
  /* #1430: @61 = (@61+@83) */
  w061 += w083;
  /* #1431: @83 = @23[@61] */
  for (rr=(&w083), cr=(&w061); rr!=(&w083)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #1432: @61 = 25 */
  w061 = 25.;
  /* #1433: @98 = 34 */
  w098 = 34.;
  /* #1434: @99 = 1 */
  w099 = 1.;
  /* #1435: @99 = (@99+@54) */
  w099 += w054;
  /* #1436: @98 = (@98*@99) */
  w098 *= w099;
  /* #1437: @61 = (@61+@98) */
  w061 += w098;
  /* #1438: @98 = @23[@61] */
  for (rr=(&w098), cr=(&w061); rr!=(&w098)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #1439: @98 = (@98-@83) */
  w098 -= w083;
  /* #1440: @98 = (@27*@98) */
  w098  = (w027*w098);
  /* #1441: @83 = (@83+@98) */
  w083 += w098;
  /* #1442: @98 = (@17+@83) */
  w098  = (w017+w083);
  /* #1443: @61 = 26 */
  w061 = 26.;
  /* #1444: @99 = 34 */
  w099 = 34.;
  /* #1445: @99 = (@99*@54) */
  w099 *= w054;
  /* #1446: @61 = (@61+@99) */
  w061 += w099;
  /* #1447: @99 = @23[@61] */
  for (rr=(&w099), cr=(&w061); rr!=(&w099)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #1448: @61 = 26 */
  w061 = 26.;
  /* #1449: @101 = 34 */
  w101 = 34.;
  /* #1450: @100 = 1 */
  w100 = 1.;
  /* #1451: @100 = (@100+@54) */
  w100 += w054;
  /* #1452: @101 = (@101*@100) */
  w101 *= w100;
  /* #1453: @61 = (@61+@101) */
  w061 += w101;
  /* #1454: @101 = @23[@61] */
  for (rr=(&w101), cr=(&w061); rr!=(&w101)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #1455: @101 = (@101-@99) */
  w101 -= w099;
  /* #1456: @101 = (@27*@101) */
  w101  = (w027*w101);
  /* #1457: @99 = (@99+@101) */
  w099 += w101;
  /* #1458: @101 = tan(@99) */
  w101 = tan( w099 );
  /* #1459: @101 = (@98*@101) */
  w101  = (w098*w101);
  /* #1460: @82 = (@82+@101) */
  w082 += w101;
  /* #1461: @38 = (@38*@82) */
  w038 *= w082;
  /* #1462: @72 = (@72-@38) */
  w072 -= w038;
  /* #1463: @38 = 28 */
  w038 = 28.;
  /* #1464: @82 = 34 */
  w082 = 34.;
  /* #1465: @82 = (@82*@54) */
  w082 *= w054;
  /* #1466: @38 = (@38+@82) */
  w038 += w082;
  /* #1467: @82 = @23[@38] */
  for (rr=(&w082), cr=(&w038); rr!=(&w082)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #1468: @38 = 28 */
  w038 = 28.;
  /* #1469: @101 = 34 */
  w101 = 34.;
  /* #1470: @61 = 1 */
  w061 = 1.;
  /* #1471: @61 = (@61+@54) */
  w061 += w054;
  /* #1472: @101 = (@101*@61) */
  w101 *= w061;
  /* #1473: @38 = (@38+@101) */
  w038 += w101;
  /* #1474: @101 = @23[@38] */
  for (rr=(&w101), cr=(&w038); rr!=(&w101)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #1475: @101 = (@101-@82) */
  w101 -= w082;
  /* #1476: @101 = (@27*@101) */
  w101  = (w027*w101);
  /* #1477: @82 = (@82+@101) */
  w082 += w101;
  /* #1478: @101 = 1 */
  w101 = 1.;
  /* #1479: @83 = (@83+@17) */
  w083 += w017;
  /* #1480: @38 = (@83/@17) */
  w038  = (w083/w017);
  /* #1481: @101 = (@101-@38) */
  w101 -= w038;
  /* #1482: @101 = (@29*@101) */
  w101  = (w029*w101);
  /* #1483: @41 = (@41+@101) */
  w041 += w101;
  /* #1484: @36 = (@36*@98) */
  w036 *= w098;
  /* #1485: @41 = (@41-@36) */
  w041 -= w036;
  /* #1486: @94 = (@94-@34) */
  w094 -= w034;
  /* #1487: @36 = (@24*@94) */
  w036  = (w024*w094);
  /* #1488: @41 = (@41-@36) */
  w041 -= w036;
  /* #1489: @36 = (@71*@98) */
  w036  = (w071*w098);
  /* #1490: @69 = (@69+@36) */
  w069 += w036;
  /* #1491: @79 = (@29*@79) */
  w079  = (w029*w079);
  /* #1492: @79 = (@79*@83) */
  w079 *= w083;
  /* #1493: @79 = (@79/@17) */
  w079 /= w017;
  /* #1494: @69 = (@69-@79) */
  w069 -= w079;
  /* #1495: @79 = (@71*@94) */
  w079  = (w071*w094);
  /* #1496: @80 = (@80+@79) */
  w080 += w079;
  /* #1497: @79 = 29 */
  w079 = 29.;
  /* #1498: @83 = 34 */
  w083 = 34.;
  /* #1499: @83 = (@83*@54) */
  w083 *= w054;
  /* #1500: @79 = (@79+@83) */
  w079 += w083;
  /* #1501: @83 = @23[@79] */
  for (rr=(&w083), cr=(&w079); rr!=(&w083)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #1502: @79 = 29 */
  w079 = 29.;
  /* #1503: @36 = 34 */
  w036 = 34.;
  /* #1504: @101 = 1 */
  w101 = 1.;
  /* #1505: @101 = (@101+@54) */
  w101 += w054;
  /* #1506: @36 = (@36*@101) */
  w036 *= w101;
  /* #1507: @79 = (@79+@36) */
  w079 += w036;
  /* #1508: @36 = @23[@79] */
  for (rr=(&w036), cr=(&w079); rr!=(&w036)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #1509: @36 = (@36-@83) */
  w036 -= w083;
  /* #1510: @36 = (@27*@36) */
  w036  = (w027*w036);
  /* #1511: @83 = (@83+@36) */
  w083 += w036;
  /* #1512: @36 = 30 */
  w036 = 30.;
  /* #1513: @79 = 34 */
  w079 = 34.;
  /* #1514: @79 = (@79*@54) */
  w079 *= w054;
  /* #1515: @36 = (@36+@79) */
  w036 += w079;
  /* #1516: @79 = @23[@36] */
  for (rr=(&w079), cr=(&w036); rr!=(&w079)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #1517: @36 = 30 */
  w036 = 30.;
  /* #1518: @101 = 34 */
  w101 = 34.;
  /* #1519: @38 = 1 */
  w038 = 1.;
  /* #1520: @38 = (@38+@54) */
  w038 += w054;
  /* #1521: @101 = (@101*@38) */
  w101 *= w038;
  /* #1522: @36 = (@36+@101) */
  w036 += w101;
  /* #1523: @101 = @23[@36] */
  for (rr=(&w101), cr=(&w036); rr!=(&w101)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #1524: @101 = (@101-@79) */
  w101 -= w079;
  /* #1525: @101 = (@27*@101) */
  w101  = (w027*w101);
  /* #1526: @79 = (@79+@101) */
  w079 += w101;
  /* #1527: @101 = 31 */
  w101 = 31.;
  /* #1528: @36 = 34 */
  w036 = 34.;
  /* #1529: @36 = (@36*@54) */
  w036 *= w054;
  /* #1530: @101 = (@101+@36) */
  w101 += w036;
  /* #1531: @36 = @23[@101] */
  for (rr=(&w036), cr=(&w101); rr!=(&w036)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #1532: @101 = 31 */
  w101 = 31.;
  /* #1533: @38 = 34 */
  w038 = 34.;
  /* #1534: @61 = 1 */
  w061 = 1.;
  /* #1535: @61 = (@61+@54) */
  w061 += w054;
  /* #1536: @38 = (@38*@61) */
  w038 *= w061;
  /* #1537: @101 = (@101+@38) */
  w101 += w038;
  /* #1538: @38 = @23[@101] */
  for (rr=(&w038), cr=(&w101); rr!=(&w038)+1; ++rr) { i=(int) *cr++; *rr = i>=0 && i<8194 ? wr023[i] : casadi_nan; }
  /* #1539: @38 = (@38-@36) */
  w038 -= w036;
  /* #1540: @27 = (@27*@38) */
  w027 *= w038;
  /* #1541: @36 = (@36+@27) */
  w036 += w027;
  /* #1542: @27 = 0 */
  w027 = 0.;
  /* #1543: {@38, @101, @61, @54, NULL, NULL, NULL} = wheel_rail_spatial_contact_outputs(@62, @72, @99, @82, @41, @69, @80, @24, @45, @29, @83, @79, @36, @27, @50, @52) */
  arg1[0]=(&w062);
  arg1[1]=(&w072);
  arg1[2]=(&w099);
  arg1[3]=(&w082);
  arg1[4]=(&w041);
  arg1[5]=(&w069);
  arg1[6]=(&w080);
  arg1[7]=(&w024);
  arg1[8]=(&w045);
  arg1[9]=(&w029);
  arg1[10]=(&w083);
  arg1[11]=(&w079);
  arg1[12]=(&w036);
  arg1[13]=(&w027);
  arg1[14]=(&w050);
  arg1[15]=(&w052);
  res1[0]=(&w038);
  res1[1]=(&w101);
  res1[2]=(&w061);
  res1[3]=(&w054);
  res1[4]=0;
  res1[5]=0;
  res1[6]=0;
  if (casadi_f7(arg1, res1, iw, w, 0)) return 1;
  /* #1544: @68 = (@68+@101) */
  w068 += w101;
  /* #1545: @62 = (@88+@96) */
  w062  = (w088+w096);
  /* #1546: @62 = (@62+@106) */
  w062 += w106;
  /* #1547: @62 = (@62+@61) */
  w062 += w061;
  /* #1548: @72 = (@89+@97) */
  w072  = (w089+w097);
  /* #1549: @72 = (@72+@107) */
  w072 += w107;
  /* #1550: @72 = (@72+@54) */
  w072 += w054;
  /* #1551: @72 = (@72-@47) */
  w072 -= w047;
  /* #1552: @47 = (@89*@67) */
  w047  = (w089*w067);
  /* #1553: @99 = (@97*@30) */
  w099  = (w097*w030);
  /* #1554: @47 = (@47+@99) */
  w047 += w099;
  /* #1555: @99 = (@107*@44) */
  w099  = (w107*w044);
  /* #1556: @47 = (@47+@99) */
  w047 += w099;
  /* #1557: @99 = (@54*@94) */
  w099  = (w054*w094);
  /* #1558: @47 = (@47+@99) */
  w047 += w099;
  /* #1559: @99 = (@88*@37) */
  w099  = (w088*w037);
  /* #1560: @47 = (@47+@99) */
  w047 += w099;
  /* #1561: @99 = (@96*@78) */
  w099  = (w096*w078);
  /* #1562: @47 = (@47+@99) */
  w047 += w099;
  /* #1563: @99 = (@106*@81) */
  w099  = (w106*w081);
  /* #1564: @47 = (@47+@99) */
  w047 += w099;
  /* #1565: @99 = (@61*@98) */
  w099  = (w061*w098);
  /* #1566: @47 = (@47+@99) */
  w047 += w099;
  /* #1567: @24 = (@24*@39) */
  w024 *= w039;
  /* #1568: @24 = (@24*@45) */
  w024 *= w045;
  /* #1569: @47 = (@47+@24) */
  w047 += w024;
  /* #1570: @98 = (@101*@98) */
  w098  = (w101*w098);
  /* #1571: @81 = (@105*@81) */
  w081  = (w105*w081);
  /* #1572: @78 = (@95*@78) */
  w078  = (w095*w078);
  /* #1573: @37 = (@87*@37) */
  w037  = (w087*w037);
  /* #1574: @78 = (@78+@37) */
  w078 += w037;
  /* #1575: @81 = (@81+@78) */
  w081 += w078;
  /* #1576: @98 = (@98+@81) */
  w098 += w081;
  /* #1577: @98 = (-@98) */
  w098 = (- w098 );
  /* #1578: @71 = (@71*@39) */
  w071 *= w039;
  /* #1579: @71 = (@71*@45) */
  w071 *= w045;
  /* #1580: @101 = (@101*@94) */
  w101 *= w094;
  /* #1581: @105 = (@105*@44) */
  w105 *= w044;
  /* #1582: @95 = (@95*@30) */
  w095 *= w030;
  /* #1583: @87 = (@87*@67) */
  w087 *= w067;
  /* #1584: @95 = (@95+@87) */
  w095 += w087;
  /* #1585: @105 = (@105+@95) */
  w105 += w095;
  /* #1586: @101 = (@101+@105) */
  w101 += w105;
  /* #1587: @71 = (@71+@101) */
  w071 += w101;
  /* #1588: @71 = (-@71) */
  w071 = (- w071 );
  /* #1589: @111 = vertcat(@6, @7, @13, @11, @10, @20, @9, @1, @5, @28, @65, @40, @68, @62, @72, @47, @98, @71) */
  rr=w111;
  *rr++ = w006;
  *rr++ = w007;
  *rr++ = w013;
  *rr++ = w011;
  *rr++ = w010;
  *rr++ = w020;
  *rr++ = w009;
  *rr++ = w001;
  *rr++ = w005;
  *rr++ = w028;
  *rr++ = w065;
  *rr++ = w040;
  *rr++ = w068;
  *rr++ = w062;
  *rr++ = w072;
  *rr++ = w047;
  *rr++ = w098;
  *rr++ = w071;
  /* #1590: @6 = @2[14] */
  w006 = wr002[14];
  /* #1591: @7 = @2[15] */
  w007 = wr002[15];
  /* #1592: @13 = 0.25 */
  w013 = 2.5000000000000000e-01;
  /* #1593: @13 = (@13*@8) */
  w013 *= w008;
  /* #1594: @13 = (@13*@12) */
  w013 *= w012;
  /* #1595: @11 = 0.125 */
  w011 = 1.2500000000000000e-01;
  /* #1596: @11 = (@11*@21) */
  w011 *= w021;
  /* #1597: @11 = (@11*@12) */
  w011 *= w012;
  /* #1598: @13 = (@13+@11) */
  w013 += w011;
  /* #1599: @17 = (@4-@17) */
  w017  = (w004-w017);
  /* #1600: @11 = @2[16] */
  w011 = wr002[16];
  /* #1601: @10 = @2[17] */
  w010 = wr002[17];
  /* #1602: @20 = @2[18] */
  w020 = wr002[18];
  /* #1603: @9 = @2[19] */
  w009 = wr002[19];
  /* #1604: @5 = @2[21] */
  w005 = wr002[21];
  /* #1605: @28 = @2[22] */
  w028 = wr002[22];
  /* #1606: @65 = 0.25 */
  w065 = 2.5000000000000000e-01;
  /* #1607: @65 = (@65*@21) */
  w065 *= w021;
  /* #1608: @65 = (@65*@12) */
  w065 *= w012;
  /* #1609: @3 = (@4-@3) */
  w003  = (w004-w003);
  /* #1610: @12 = @2[24] */
  w012 = wr002[24];
  /* #1611: @21 = @2[27] */
  w021 = wr002[27];
  /* #1612: @40 = @2[26] */
  w040 = wr002[26];
  /* #1613: @68 = @2[25] */
  w068 = wr002[25];
  /* #1614: @72 = @2[30] */
  w072 = wr002[30];
  /* #1615: @4 = (@4-@72) */
  w004 -= w072;
  /* #1616: @72 = @2[28] */
  w072 = wr002[28];
  /* #1617: @47 = @2[29] */
  w047 = wr002[29];
  /* #1618: @112 = vertcat(@19, @16, @6, @7, @13, @17, @11, @10, @20, @9, @18, @5, @28, @65, @3, @12, @21, @40, @68, @4, @72, @47) */
  rr=w112;
  *rr++ = w019;
  *rr++ = w016;
  *rr++ = w006;
  *rr++ = w007;
  *rr++ = w013;
  *rr++ = w017;
  *rr++ = w011;
  *rr++ = w010;
  *rr++ = w020;
  *rr++ = w009;
  *rr++ = w018;
  *rr++ = w005;
  *rr++ = w028;
  *rr++ = w065;
  *rr++ = w003;
  *rr++ = w012;
  *rr++ = w021;
  *rr++ = w040;
  *rr++ = w068;
  *rr++ = w004;
  *rr++ = w072;
  *rr++ = w047;
  /* #1619: @113 = linear_element_forces(@0, @35, @112) */
  arg1[0]=wr000;
  arg1[1]=wr035;
  arg1[2]=w112;
  res1[0]=w113;
  if (casadi_f5(arg1, res1, iw, w, 0)) return 1;
  /* #1620: @111 = (@111+@113) */
  for (i=0, rr=w111, cs=w113; i<18; ++i) (*rr++) += (*cs++);
  /* #1621: @19 = @2[3] */
  w019 = wr002[3];
  /* #1622: @16 = @2[2] */
  w016 = wr002[2];
  /* #1623: @6 = @2[4] */
  w006 = wr002[4];
  /* #1624: @7 = @2[7] */
  w007 = wr002[7];
  /* #1625: @13 = @2[8] */
  w013 = wr002[8];
  /* #1626: @113 = vertcat(@8, @8, @8, @19, @16, @6, @66, @66, @66, @7, @39, @13, @66, @66, @66, @7, @39, @13) */
  rr=w113;
  *rr++ = w008;
  *rr++ = w008;
  *rr++ = w008;
  *rr++ = w019;
  *rr++ = w016;
  *rr++ = w006;
  *rr++ = w066;
  *rr++ = w066;
  *rr++ = w066;
  *rr++ = w007;
  *rr++ = w039;
  *rr++ = w013;
  *rr++ = w066;
  *rr++ = w066;
  *rr++ = w066;
  *rr++ = w007;
  *rr++ = w039;
  *rr++ = w013;
  /* #1627: @111 = (@111/@113) */
  for (i=0, rr=w111, cs=w113; i<18; ++i) (*rr++) /= (*cs++);
  /* #1628: output[0][0] = @111 */
  casadi_copy(w111, 18, res[0]);
  /* #1629: @8 = (@56+@64) */
  w008  = (w056+w064);
  /* #1630: output[1][0] = @8 */
  if (res[1]) res[1][0] = w008;
  /* #1631: @8 = (@89+@97) */
  w008  = (w089+w097);
  /* #1632: output[1][1] = @8 */
  if (res[1]) res[1][1] = w008;
  /* #1633: @8 = (@55+@63) */
  w008  = (w055+w063);
  /* #1634: output[1][2] = @8 */
  if (res[1]) res[1][2] = w008;
  /* #1635: @8 = (@88+@96) */
  w008  = (w088+w096);
  /* #1636: output[1][3] = @8 */
  if (res[1]) res[1][3] = w008;
  /* #1637: @63 = (@63+@55) */
  w063 += w055;
  /* #1638: @55 = 1e-06 */
  w055 = 9.9999999999999995e-07;
  /* #1639: @55 = (@55+@56) */
  w055 += w056;
  /* #1640: @55 = (@55+@64) */
  w055 += w064;
  /* #1641: @63 = (@63/@55) */
  w063 /= w055;
  /* #1642: @63 = (-@63) */
  w063 = (- w063 );
  /* #1643: output[1][4] = @63 */
  if (res[1]) res[1][4] = w063;
  /* #1644: @96 = (@96+@88) */
  w096 += w088;
  /* #1645: @88 = 1e-06 */
  w088 = 9.9999999999999995e-07;
  /* #1646: @88 = (@88+@89) */
  w088 += w089;
  /* #1647: @88 = (@88+@97) */
  w088 += w097;
  /* #1648: @96 = (@96/@88) */
  w096 /= w088;
  /* #1649: @96 = (-@96) */
  w096 = (- w096 );
  /* #1650: output[1][5] = @96 */
  if (res[1]) res[1][5] = w096;
  /* #1651: @96 = 0.5 */
  w096 = 5.0000000000000000e-01;
  /* #1652: @96 = (@96*@74) */
  w096 *= w074;
  /* #1653: @88 = 0.5 */
  w088 = 5.0000000000000000e-01;
  /* #1654: @88 = (@88*@14) */
  w088 *= w014;
  /* #1655: @63 = (@96+@88) */
  w063  = (w096+w088);
  /* #1656: @55 = -0.5 */
  w055 = -5.0000000000000000e-01;
  /* #1657: @55 = (@55*@56) */
  w055 *= w056;
  /* #1658: @63 = (@63+@55) */
  w063 += w055;
  /* #1659: @55 = -0.5 */
  w055 = -5.0000000000000000e-01;
  /* #1660: @55 = (@55*@64) */
  w055 *= w064;
  /* #1661: @63 = (@63+@55) */
  w063 += w055;
  /* #1662: @55 = 1e-06 */
  w055 = 9.9999999999999995e-07;
  /* #1663: @8 = 0.5 */
  w008 = 5.0000000000000000e-01;
  /* #1664: @8 = (@8*@56) */
  w008 *= w056;
  /* #1665: @55 = (@55+@8) */
  w055 += w008;
  /* #1666: @56 = 0.5 */
  w056 = 5.0000000000000000e-01;
  /* #1667: @56 = (@56*@64) */
  w056 *= w064;
  /* #1668: @55 = (@55+@56) */
  w055 += w056;
  /* #1669: @55 = (@55+@96) */
  w055 += w096;
  /* #1670: @55 = (@55+@88) */
  w055 += w088;
  /* #1671: @63 = (@63/@55) */
  w063 /= w055;
  /* #1672: output[1][6] = @63 */
  if (res[1]) res[1][6] = w063;
  /* #1673: @63 = 0.5 */
  w063 = 5.0000000000000000e-01;
  /* #1674: @63 = (@63*@107) */
  w063 *= w107;
  /* #1675: @88 = 0.5 */
  w088 = 5.0000000000000000e-01;
  /* #1676: @88 = (@88*@54) */
  w088 *= w054;
  /* #1677: @96 = (@63+@88) */
  w096  = (w063+w088);
  /* #1678: @64 = -0.5 */
  w064 = -5.0000000000000000e-01;
  /* #1679: @64 = (@64*@89) */
  w064 *= w089;
  /* #1680: @96 = (@96+@64) */
  w096 += w064;
  /* #1681: @64 = -0.5 */
  w064 = -5.0000000000000000e-01;
  /* #1682: @64 = (@64*@97) */
  w064 *= w097;
  /* #1683: @96 = (@96+@64) */
  w096 += w064;
  /* #1684: @64 = 1e-06 */
  w064 = 9.9999999999999995e-07;
  /* #1685: @19 = 0.5 */
  w019 = 5.0000000000000000e-01;
  /* #1686: @19 = (@19*@89) */
  w019 *= w089;
  /* #1687: @64 = (@64+@19) */
  w064 += w019;
  /* #1688: @89 = 0.5 */
  w089 = 5.0000000000000000e-01;
  /* #1689: @89 = (@89*@97) */
  w089 *= w097;
  /* #1690: @64 = (@64+@89) */
  w064 += w089;
  /* #1691: @64 = (@64+@63) */
  w064 += w063;
  /* #1692: @64 = (@64+@88) */
  w064 += w088;
  /* #1693: @96 = (@96/@64) */
  w096 /= w064;
  /* #1694: output[1][7] = @96 */
  if (res[1]) res[1][7] = w096;
  /* #1695: output[1][8] = @53 */
  if (res[1]) res[1][8] = w053;
  /* #1696: output[1][9] = @85 */
  if (res[1]) res[1][9] = w085;
  /* #1697: output[1][10] = @60 */
  if (res[1]) res[1][10] = w060;
  /* #1698: output[1][11] = @93 */
  if (res[1]) res[1][11] = w093;
  /* #1699: output[1][12] = @57 */
  if (res[1]) res[1][12] = w057;
  /* #1700: output[1][13] = @90 */
  if (res[1]) res[1][13] = w090;
  /* #1701: output[1][14] = @58 */
  if (res[1]) res[1][14] = w058;
  /* #1702: output[1][15] = @91 */
  if (res[1]) res[1][15] = w091;
  /* #1703: output[1][16] = @59 */
  if (res[1]) res[1][16] = w059;
  /* #1704: output[1][17] = @92 */
  if (res[1]) res[1][17] = w092;
  /* #1705: output[1][18] = @32 */
  if (res[1]) res[1][18] = w032;
  /* #1706: output[1][19] = @48 */
  if (res[1]) res[1][19] = w048;
  /* #1707: output[1][20] = @26 */
  if (res[1]) res[1][20] = w026;
  /* #1708: output[1][21] = @46 */
  if (res[1]) res[1][21] = w046;
  /* #1709: output[1][22] = @31 */
  if (res[1]) res[1][22] = w031;
  /* #1710: output[1][23] = @43 */
  if (res[1]) res[1][23] = w043;
  /* #1711: @43 = (@74+@14) */
  w043  = (w074+w014);
  /* #1712: output[1][24] = @43 */
  if (res[1]) res[1][24] = w043;
  /* #1713: @43 = (@107+@54) */
  w043  = (w107+w054);
  /* #1714: output[1][25] = @43 */
  if (res[1]) res[1][25] = w043;
  /* #1715: @73 = (@73+@25) */
  w073 += w025;
  /* #1716: output[1][26] = @73 */
  if (res[1]) res[1][26] = w073;
  /* #1717: @106 = (@106+@61) */
  w106 += w061;
  /* #1718: output[1][27] = @106 */
  if (res[1]) res[1][27] = w106;
  /* #1719: @61 = 1e-06 */
  w061 = 9.9999999999999995e-07;
  /* #1720: @61 = (@61+@74) */
  w061 += w074;
  /* #1721: @61 = (@61+@14) */
  w061 += w014;
  /* #1722: @73 = (@73/@61) */
  w073 /= w061;
  /* #1723: output[1][28] = @73 */
  if (res[1]) res[1][28] = w073;
  /* #1724: @73 = 1e-06 */
  w073 = 9.9999999999999995e-07;
  /* #1725: @73 = (@73+@107) */
  w073 += w107;
  /* #1726: @73 = (@73+@54) */
  w073 += w054;
  /* #1727: @106 = (@106/@73) */
  w106 /= w073;
  /* #1728: output[1][29] = @106 */
  if (res[1]) res[1][29] = w106;
  /* #1729: @8 = (@8+@56) */
  w008 += w056;
  /* #1730: @56 = -0.5 */
  w056 = -5.0000000000000000e-01;
  /* #1731: @56 = (@56*@74) */
  w056 *= w074;
  /* #1732: @8 = (@8+@56) */
  w008 += w056;
  /* #1733: @56 = -0.5 */
  w056 = -5.0000000000000000e-01;
  /* #1734: @56 = (@56*@14) */
  w056 *= w014;
  /* #1735: @8 = (@8+@56) */
  w008 += w056;
  /* #1736: @8 = (@8/@55) */
  w008 /= w055;
  /* #1737: output[1][30] = @8 */
  if (res[1]) res[1][30] = w008;
  /* #1738: @19 = (@19+@89) */
  w019 += w089;
  /* #1739: @89 = -0.5 */
  w089 = -5.0000000000000000e-01;
  /* #1740: @89 = (@89*@107) */
  w089 *= w107;
  /* #1741: @19 = (@19+@89) */
  w019 += w089;
  /* #1742: @89 = -0.5 */
  w089 = -5.0000000000000000e-01;
  /* #1743: @89 = (@89*@54) */
  w089 *= w054;
  /* #1744: @19 = (@19+@89) */
  w019 += w089;
  /* #1745: @19 = (@19/@64) */
  w019 /= w064;
  /* #1746: output[1][31] = @19 */
  if (res[1]) res[1][31] = w019;
  /* #1747: output[1][32] = @70 */
  if (res[1]) res[1][32] = w070;
  /* #1748: output[1][33] = @103 */
  if (res[1]) res[1][33] = w103;
  /* #1749: output[1][34] = @15 */
  if (res[1]) res[1][34] = w015;
  /* #1750: output[1][35] = @38 */
  if (res[1]) res[1][35] = w038;
  /* #1751: output[1][36] = @75 */
  if (res[1]) res[1][36] = w075;
  /* #1752: output[1][37] = @108 */
  if (res[1]) res[1][37] = w108;
  /* #1753: output[1][38] = @76 */
  if (res[1]) res[1][38] = w076;
  /* #1754: output[1][39] = @109 */
  if (res[1]) res[1][39] = w109;
  /* #1755: output[1][40] = @77 */
  if (res[1]) res[1][40] = w077;
  /* #1756: output[1][41] = @110 */
  if (res[1]) res[1][41] = w110;
  /* #1757: output[1][42] = @51 */
  if (res[1]) res[1][42] = w051;
  /* #1758: output[1][43] = @86 */
  if (res[1]) res[1][43] = w086;
  /* #1759: output[1][44] = @33 */
  if (res[1]) res[1][44] = w033;
  /* #1760: output[1][45] = @42 */
  if (res[1]) res[1][45] = w042;
  /* #1761: output[1][46] = @49 */
  if (res[1]) res[1][46] = w049;
  /* #1762: output[1][47] = @84 */
  if (res[1]) res[1][47] = w084;
  /* #1763: output[1][48] = @1 */
  if (res[1]) res[1][48] = w001;
  /* #1764: output[1][49] = @62 */
  if (res[1]) res[1][49] = w062;
  /* #1765: output[1][50] = @22 */
  if (res[1]) res[1][50] = w022;
  /* #1766: output[1][51] = @34 */
  if (res[1]) res[1][51] = w034;
  return 0;
}

/* sample_zhai:(carry[55],dt,parameters[8231])->(carry_next[55],row[89]) */
static int casadi_f9(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real **res1=res+2, *rr, *w01=w+16666, *w02=w+16684, w03, *w04=w+16702, w06, *w08=w+16720, *w09=w+16738, w10, *w11=w+16790, *w12=w+16808;
  const casadi_real **arg1=arg+3, *cr, *cs, *wr00, *wr01, *wr02, *wr04, *wr05, *wr07, *wr11;
  /* #0: @0 = input[0][0] */
  wr00 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = @0[:18] */
  wr01 = wr00+0;
  /* #2: @2 = @0[18:36] */
  wr02 = wr00+18;
  /* #3: @3 = input[1][0] */
  w03 = arg[1] ? arg[1][0] : 0;
  /* #4: @4 = (@2*@3) */
  for (i=0, rr=w04, cr=wr02; i<18; ++i) (*rr++)  = ((*cr++)*w03);
  /* #5: @1 = (@1+@4) */
  for (i=0, rr=w01, cr=wr01, cs=w04; i<18; ++i) (*rr++)  = ((*cr++)+(*cs++));
  /* #6: @4 = @0[:18] */
  wr04 = wr00+0;
  /* #7: @5 = @0[18:36] */
  wr05 = wr00+18;
  /* #8: @6 = @0[54] */
  w06 = wr00[54];
  /* #9: @6 = (@6*@3) */
  w06 *= w03;
  /* #10: @7 = input[2][0] */
  wr07 = arg[2] ? arg[2] : casadi_zeros;
  /* #11: {@8, @9} = acceleration_outputs(@4, @5, @6, @7) */
  arg1[0]=wr04;
  arg1[1]=wr05;
  arg1[2]=(&w06);
  arg1[3]=wr07;
  res1[0]=w08;
  res1[1]=w09;
  if (casadi_f10(arg1, res1, iw, w, 0)) return 1;
  /* #12: @10 = sq(@3) */
  w10 = casadi_sq( w03 );
  /* #13: @11 = (@8*@10) */
  for (i=0, rr=w11, cr=w08; i<18; ++i) (*rr++)  = ((*cr++)*w10);
  /* #14: @1 = (@1+@11) */
  for (i=0, rr=w01, cs=w11; i<18; ++i) (*rr++) += (*cs++);
  /* #15: @10 = 0.5 */
  w10 = 5.0000000000000000e-01;
  /* #16: @11 = @0[36:54] */
  wr11 = wr00+36;
  /* #17: @12 = (@10*@11) */
  for (i=0, rr=w12, cs=wr11; i<18; ++i) (*rr++)  = (w10*(*cs++));
  /* #18: @10 = sq(@3) */
  w10 = casadi_sq( w03 );
  /* #19: @12 = (@12*@10) */
  for (i=0, rr=w12; i<18; ++i) (*rr++) *= w10;
  /* #20: @1 = (@1-@12) */
  for (i=0, rr=w01, cs=w12; i<18; ++i) (*rr++) -= (*cs++);
  /* #21: output[0][0] = @1 */
  casadi_copy(w01, 18, res[0]);
  /* #22: @10 = 1.5 */
  w10 = 1.5000000000000000e+00;
  /* #23: @1 = (@10*@8) */
  for (i=0, rr=w01, cs=w08; i<18; ++i) (*rr++)  = (w10*(*cs++));
  /* #24: @1 = (@1*@3) */
  for (i=0, rr=w01; i<18; ++i) (*rr++) *= w03;
  /* #25: @2 = (@2+@1) */
  for (i=0, rr=w02, cr=wr02, cs=w01; i<18; ++i) (*rr++)  = ((*cr++)+(*cs++));
  /* #26: @10 = 0.5 */
  w10 = 5.0000000000000000e-01;
  /* #27: @11 = (@10*@11) */
  for (i=0, rr=w11, cs=wr11; i<18; ++i) (*rr++)  = (w10*(*cs++));
  /* #28: @11 = (@11*@3) */
  for (i=0, rr=w11; i<18; ++i) (*rr++) *= w03;
  /* #29: @2 = (@2-@11) */
  for (i=0, rr=w02, cs=w11; i<18; ++i) (*rr++) -= (*cs++);
  /* #30: output[0][1] = @2 */
  if (res[0]) casadi_copy(w02, 18, res[0]+18);
  /* #31: output[0][2] = @8 */
  if (res[0]) casadi_copy(w08, 18, res[0]+36);
  /* #32: @3 = 1 */
  w03 = 1.;
  /* #33: @10 = @0[54] */
  w10 = wr00[54];
  /* #34: @3 = (@3+@10) */
  w03 += w10;
  /* #35: output[0][3] = @3 */
  if (res[0]) res[0][54] = w03;
  /* #36: output[1][0] = @6 */
  if (res[1]) res[1][0] = w06;
  /* #37: output[1][1] = @4 */
  if (res[1]) casadi_copy(wr04, 18, res[1]+1);
  /* #38: output[1][2] = @5 */
  if (res[1]) casadi_copy(wr05, 18, res[1]+19);
  /* #39: output[1][3] = @9 */
  if (res[1]) casadi_copy(w09, 52, res[1]+37);
  return 0;
}

CASADI_SYMBOL_EXPORT int sample_zhai(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f9(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int sample_zhai_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void sample_zhai_release(int mem) {
}

CASADI_SYMBOL_EXPORT void sample_zhai_incref(void) {
}

CASADI_SYMBOL_EXPORT void sample_zhai_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int sample_zhai_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int sample_zhai_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real sample_zhai_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* sample_zhai_name_in(casadi_int i) {
  switch (i) {
    case 0: return "carry";
    case 1: return "dt";
    case 2: return "parameters";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* sample_zhai_name_out(casadi_int i) {
  switch (i) {
    case 0: return "carry_next";
    case 1: return "row";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* sample_zhai_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s4;
    case 1: return casadi_s0;
    case 2: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* sample_zhai_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s4;
    case 1: return casadi_s5;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int sample_zhai_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 29;
  if (sz_res) *sz_res = 11;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 16826;
  return 0;
}

CASADI_SYMBOL_EXPORT int sample_zhai_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 29*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 11*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 16826*sizeof(casadi_real);
  return 0;
}

/* step_rk4:(carry[55],dt,parameters[8231])->(carry_next[55]) */
static int casadi_f12(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real **res1=res+1, *rr, *w01=w+16627, w02, w03, *w04=w+16645, w05, *w06=w+16663, *w07=w+16681, w08, *w10=w+16699, *w11=w+16717;
  casadi_real w12, w13, *w14=w+16735, *w15=w+16753;
  const casadi_real **arg1=arg+3, *cr, *cs, *wr00, *wr01, *wr04, *wr06, *wr07, *wr09;
  /* #0: @0 = input[0][0] */
  wr00 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = @0[:18] */
  wr01 = wr00+0;
  /* #2: @2 = input[1][0] */
  w02 = arg[1] ? arg[1][0] : 0;
  /* #3: @3 = 6 */
  w03 = 6.;
  /* #4: @3 = (@2/@3) */
  w03  = (w02/w03);
  /* #5: @4 = @0[18:36] */
  wr04 = wr00+18;
  /* #6: @5 = 2 */
  w05 = 2.;
  /* #7: @5 = (@2/@5) */
  w05  = (w02/w05);
  /* #8: @6 = @0[:18] */
  wr06 = wr00+0;
  /* #9: @7 = @0[18:36] */
  wr07 = wr00+18;
  /* #10: @8 = @0[54] */
  w08 = wr00[54];
  /* #11: @8 = (@8*@2) */
  w08 *= w02;
  /* #12: @9 = input[2][0] */
  wr09 = arg[2] ? arg[2] : casadi_zeros;
  /* #13: @10 = acceleration(@6, @7, @8, @9) */
  arg1[0]=wr06;
  arg1[1]=wr07;
  arg1[2]=(&w08);
  arg1[3]=wr09;
  res1[0]=w10;
  if (casadi_f2(arg1, res1, iw, w, 0)) return 1;
  /* #14: @6 = (@5*@10) */
  for (i=0, rr=w06, cs=w10; i<18; ++i) (*rr++)  = (w05*(*cs++));
  /* #15: @6 = (@4+@6) */
  for (i=0, rr=w06, cr=wr04, cs=w06; i<18; ++i) (*rr++)  = ((*cr++)+(*cs++));
  /* #16: @7 = (2.*@6) */
  for (i=0, rr=w07, cs=w06; i<18; ++i) *rr++ = (2.* *cs++ );
  /* #17: @7 = (@4+@7) */
  for (i=0, rr=w07, cr=wr04, cs=w07; i<18; ++i) (*rr++)  = ((*cr++)+(*cs++));
  /* #18: @5 = 2 */
  w05 = 2.;
  /* #19: @5 = (@2/@5) */
  w05  = (w02/w05);
  /* #20: @8 = 2 */
  w08 = 2.;
  /* #21: @8 = (@2/@8) */
  w08  = (w02/w08);
  /* #22: @11 = (@8*@4) */
  for (i=0, rr=w11, cs=wr04; i<18; ++i) (*rr++)  = (w08*(*cs++));
  /* #23: @11 = (@1+@11) */
  for (i=0, rr=w11, cr=wr01, cs=w11; i<18; ++i) (*rr++)  = ((*cr++)+(*cs++));
  /* #24: @8 = @0[54] */
  w08 = wr00[54];
  /* #25: @12 = (@8*@2) */
  w12  = (w08*w02);
  /* #26: @13 = 2 */
  w13 = 2.;
  /* #27: @13 = (@2/@13) */
  w13  = (w02/w13);
  /* #28: @13 = (@12+@13) */
  w13  = (w12+w13);
  /* #29: @14 = acceleration(@11, @6, @13, @9) */
  arg1[0]=w11;
  arg1[1]=w06;
  arg1[2]=(&w13);
  arg1[3]=wr09;
  res1[0]=w14;
  if (casadi_f2(arg1, res1, iw, w, 0)) return 1;
  /* #30: @11 = (@5*@14) */
  for (i=0, rr=w11, cs=w14; i<18; ++i) (*rr++)  = (w05*(*cs++));
  /* #31: @11 = (@4+@11) */
  for (i=0, rr=w11, cr=wr04, cs=w11; i<18; ++i) (*rr++)  = ((*cr++)+(*cs++));
  /* #32: @15 = (2.*@11) */
  for (i=0, rr=w15, cs=w11; i<18; ++i) *rr++ = (2.* *cs++ );
  /* #33: @7 = (@7+@15) */
  for (i=0, rr=w07, cs=w15; i<18; ++i) (*rr++) += (*cs++);
  /* #34: @5 = 2 */
  w05 = 2.;
  /* #35: @5 = (@2/@5) */
  w05  = (w02/w05);
  /* #36: @6 = (@5*@6) */
  for (i=0, rr=w06, cs=w06; i<18; ++i) (*rr++)  = (w05*(*cs++));
  /* #37: @6 = (@1+@6) */
  for (i=0, rr=w06, cr=wr01, cs=w06; i<18; ++i) (*rr++)  = ((*cr++)+(*cs++));
  /* #38: @5 = 2 */
  w05 = 2.;
  /* #39: @5 = (@2/@5) */
  w05  = (w02/w05);
  /* #40: @5 = (@12+@5) */
  w05  = (w12+w05);
  /* #41: @15 = acceleration(@6, @11, @5, @9) */
  arg1[0]=w06;
  arg1[1]=w11;
  arg1[2]=(&w05);
  arg1[3]=wr09;
  res1[0]=w15;
  if (casadi_f2(arg1, res1, iw, w, 0)) return 1;
  /* #42: @6 = (@2*@15) */
  for (i=0, rr=w06, cs=w15; i<18; ++i) (*rr++)  = (w02*(*cs++));
  /* #43: @6 = (@4+@6) */
  for (i=0, rr=w06, cr=wr04, cs=w06; i<18; ++i) (*rr++)  = ((*cr++)+(*cs++));
  /* #44: @7 = (@7+@6) */
  for (i=0, rr=w07, cs=w06; i<18; ++i) (*rr++) += (*cs++);
  /* #45: @7 = (@3*@7) */
  for (i=0, rr=w07, cs=w07; i<18; ++i) (*rr++)  = (w03*(*cs++));
  /* #46: @7 = (@1+@7) */
  for (i=0, rr=w07, cr=wr01, cs=w07; i<18; ++i) (*rr++)  = ((*cr++)+(*cs++));
  /* #47: output[0][0] = @7 */
  casadi_copy(w07, 18, res[0]);
  /* #48: @3 = 6 */
  w03 = 6.;
  /* #49: @3 = (@2/@3) */
  w03  = (w02/w03);
  /* #50: @14 = (2.*@14) */
  for (i=0, rr=w14, cs=w14; i<18; ++i) *rr++ = (2.* *cs++ );
  /* #51: @14 = (@10+@14) */
  for (i=0, rr=w14, cr=w10, cs=w14; i<18; ++i) (*rr++)  = ((*cr++)+(*cs++));
  /* #52: @15 = (2.*@15) */
  for (i=0, rr=w15, cs=w15; i<18; ++i) *rr++ = (2.* *cs++ );
  /* #53: @14 = (@14+@15) */
  for (i=0, rr=w14, cs=w15; i<18; ++i) (*rr++) += (*cs++);
  /* #54: @11 = (@2*@11) */
  for (i=0, rr=w11, cs=w11; i<18; ++i) (*rr++)  = (w02*(*cs++));
  /* #55: @1 = (@1+@11) */
  for (i=0, rr=w01, cr=wr01, cs=w11; i<18; ++i) (*rr++)  = ((*cr++)+(*cs++));
  /* #56: @12 = (@12+@2) */
  w12 += w02;
  /* #57: @11 = acceleration(@1, @6, @12, @9) */
  arg1[0]=w01;
  arg1[1]=w06;
  arg1[2]=(&w12);
  arg1[3]=wr09;
  res1[0]=w11;
  if (casadi_f2(arg1, res1, iw, w, 0)) return 1;
  /* #58: @14 = (@14+@11) */
  for (i=0, rr=w14, cs=w11; i<18; ++i) (*rr++) += (*cs++);
  /* #59: @14 = (@3*@14) */
  for (i=0, rr=w14, cs=w14; i<18; ++i) (*rr++)  = (w03*(*cs++));
  /* #60: @4 = (@4+@14) */
  for (i=0, rr=w04, cr=wr04, cs=w14; i<18; ++i) (*rr++)  = ((*cr++)+(*cs++));
  /* #61: output[0][1] = @4 */
  if (res[0]) casadi_copy(w04, 18, res[0]+18);
  /* #62: output[0][2] = @10 */
  if (res[0]) casadi_copy(w10, 18, res[0]+36);
  /* #63: @3 = 1 */
  w03 = 1.;
  /* #64: @3 = (@3+@8) */
  w03 += w08;
  /* #65: output[0][3] = @3 */
  if (res[0]) res[0][54] = w03;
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
    case 0: return casadi_s4;
    case 1: return casadi_s0;
    case 2: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_rk4_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int step_rk4_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 29;
  if (sz_res) *sz_res = 5;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 16771;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_rk4_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 29*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 5*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 16771*sizeof(casadi_real);
  return 0;
}

/* sample_rk4:(carry[55],dt,parameters[8231])->(carry_next[55],row[89]) */
static int casadi_f13(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real **res1=res+2, *rr, *w01=w+16666, w02, w03, *w04=w+16684, w05, w08, *w10=w+16702, *w11=w+16720, *w12=w+16772, *w13=w+16790;
  casadi_real w14, *w15=w+16808, w16, w17, *w18=w+16826, *w19=w+16844;
  const casadi_real **arg1=arg+3, *cr, *cs, *wr00, *wr01, *wr04, *wr06, *wr07, *wr09;
  /* #0: @0 = input[0][0] */
  wr00 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = @0[:18] */
  wr01 = wr00+0;
  /* #2: @2 = input[1][0] */
  w02 = arg[1] ? arg[1][0] : 0;
  /* #3: @3 = 6 */
  w03 = 6.;
  /* #4: @3 = (@2/@3) */
  w03  = (w02/w03);
  /* #5: @4 = @0[18:36] */
  wr04 = wr00+18;
  /* #6: @5 = 2 */
  w05 = 2.;
  /* #7: @5 = (@2/@5) */
  w05  = (w02/w05);
  /* #8: @6 = @0[:18] */
  wr06 = wr00+0;
  /* #9: @7 = @0[18:36] */
  wr07 = wr00+18;
  /* #10: @8 = @0[54] */
  w08 = wr00[54];
  /* #11: @8 = (@8*@2) */
  w08 *= w02;
  /* #12: @9 = input[2][0] */
  wr09 = arg[2] ? arg[2] : casadi_zeros;
  /* #13: {@10, @11} = acceleration_outputs(@6, @7, @8, @9) */
  arg1[0]=wr06;
  arg1[1]=wr07;
  arg1[2]=(&w08);
  arg1[3]=wr09;
  res1[0]=w10;
  res1[1]=w11;
  if (casadi_f10(arg1, res1, iw, w, 0)) return 1;
  /* #14: @12 = (@5*@10) */
  for (i=0, rr=w12, cs=w10; i<18; ++i) (*rr++)  = (w05*(*cs++));
  /* #15: @12 = (@4+@12) */
  for (i=0, rr=w12, cr=wr04, cs=w12; i<18; ++i) (*rr++)  = ((*cr++)+(*cs++));
  /* #16: @13 = (2.*@12) */
  for (i=0, rr=w13, cs=w12; i<18; ++i) *rr++ = (2.* *cs++ );
  /* #17: @13 = (@4+@13) */
  for (i=0, rr=w13, cr=wr04, cs=w13; i<18; ++i) (*rr++)  = ((*cr++)+(*cs++));
  /* #18: @5 = 2 */
  w05 = 2.;
  /* #19: @5 = (@2/@5) */
  w05  = (w02/w05);
  /* #20: @14 = 2 */
  w14 = 2.;
  /* #21: @14 = (@2/@14) */
  w14  = (w02/w14);
  /* #22: @15 = (@14*@4) */
  for (i=0, rr=w15, cs=wr04; i<18; ++i) (*rr++)  = (w14*(*cs++));
  /* #23: @15 = (@1+@15) */
  for (i=0, rr=w15, cr=wr01, cs=w15; i<18; ++i) (*rr++)  = ((*cr++)+(*cs++));
  /* #24: @14 = @0[54] */
  w14 = wr00[54];
  /* #25: @16 = (@14*@2) */
  w16  = (w14*w02);
  /* #26: @17 = 2 */
  w17 = 2.;
  /* #27: @17 = (@2/@17) */
  w17  = (w02/w17);
  /* #28: @17 = (@16+@17) */
  w17  = (w16+w17);
  /* #29: @18 = acceleration(@15, @12, @17, @9) */
  arg1[0]=w15;
  arg1[1]=w12;
  arg1[2]=(&w17);
  arg1[3]=wr09;
  res1[0]=w18;
  if (casadi_f2(arg1, res1, iw, w, 0)) return 1;
  /* #30: @15 = (@5*@18) */
  for (i=0, rr=w15, cs=w18; i<18; ++i) (*rr++)  = (w05*(*cs++));
  /* #31: @15 = (@4+@15) */
  for (i=0, rr=w15, cr=wr04, cs=w15; i<18; ++i) (*rr++)  = ((*cr++)+(*cs++));
  /* #32: @19 = (2.*@15) */
  for (i=0, rr=w19, cs=w15; i<18; ++i) *rr++ = (2.* *cs++ );
  /* #33: @13 = (@13+@19) */
  for (i=0, rr=w13, cs=w19; i<18; ++i) (*rr++) += (*cs++);
  /* #34: @5 = 2 */
  w05 = 2.;
  /* #35: @5 = (@2/@5) */
  w05  = (w02/w05);
  /* #36: @12 = (@5*@12) */
  for (i=0, rr=w12, cs=w12; i<18; ++i) (*rr++)  = (w05*(*cs++));
  /* #37: @12 = (@1+@12) */
  for (i=0, rr=w12, cr=wr01, cs=w12; i<18; ++i) (*rr++)  = ((*cr++)+(*cs++));
  /* #38: @5 = 2 */
  w05 = 2.;
  /* #39: @5 = (@2/@5) */
  w05  = (w02/w05);
  /* #40: @5 = (@16+@5) */
  w05  = (w16+w05);
  /* #41: @19 = acceleration(@12, @15, @5, @9) */
  arg1[0]=w12;
  arg1[1]=w15;
  arg1[2]=(&w05);
  arg1[3]=wr09;
  res1[0]=w19;
  if (casadi_f2(arg1, res1, iw, w, 0)) return 1;
  /* #42: @12 = (@2*@19) */
  for (i=0, rr=w12, cs=w19; i<18; ++i) (*rr++)  = (w02*(*cs++));
  /* #43: @12 = (@4+@12) */
  for (i=0, rr=w12, cr=wr04, cs=w12; i<18; ++i) (*rr++)  = ((*cr++)+(*cs++));
  /* #44: @13 = (@13+@12) */
  for (i=0, rr=w13, cs=w12; i<18; ++i) (*rr++) += (*cs++);
  /* #45: @13 = (@3*@13) */
  for (i=0, rr=w13, cs=w13; i<18; ++i) (*rr++)  = (w03*(*cs++));
  /* #46: @13 = (@1+@13) */
  for (i=0, rr=w13, cr=wr01, cs=w13; i<18; ++i) (*rr++)  = ((*cr++)+(*cs++));
  /* #47: output[0][0] = @13 */
  casadi_copy(w13, 18, res[0]);
  /* #48: @3 = 6 */
  w03 = 6.;
  /* #49: @3 = (@2/@3) */
  w03  = (w02/w03);
  /* #50: @18 = (2.*@18) */
  for (i=0, rr=w18, cs=w18; i<18; ++i) *rr++ = (2.* *cs++ );
  /* #51: @18 = (@10+@18) */
  for (i=0, rr=w18, cr=w10, cs=w18; i<18; ++i) (*rr++)  = ((*cr++)+(*cs++));
  /* #52: @19 = (2.*@19) */
  for (i=0, rr=w19, cs=w19; i<18; ++i) *rr++ = (2.* *cs++ );
  /* #53: @18 = (@18+@19) */
  for (i=0, rr=w18, cs=w19; i<18; ++i) (*rr++) += (*cs++);
  /* #54: @15 = (@2*@15) */
  for (i=0, rr=w15, cs=w15; i<18; ++i) (*rr++)  = (w02*(*cs++));
  /* #55: @1 = (@1+@15) */
  for (i=0, rr=w01, cr=wr01, cs=w15; i<18; ++i) (*rr++)  = ((*cr++)+(*cs++));
  /* #56: @16 = (@16+@2) */
  w16 += w02;
  /* #57: @15 = acceleration(@1, @12, @16, @9) */
  arg1[0]=w01;
  arg1[1]=w12;
  arg1[2]=(&w16);
  arg1[3]=wr09;
  res1[0]=w15;
  if (casadi_f2(arg1, res1, iw, w, 0)) return 1;
  /* #58: @18 = (@18+@15) */
  for (i=0, rr=w18, cs=w15; i<18; ++i) (*rr++) += (*cs++);
  /* #59: @18 = (@3*@18) */
  for (i=0, rr=w18, cs=w18; i<18; ++i) (*rr++)  = (w03*(*cs++));
  /* #60: @4 = (@4+@18) */
  for (i=0, rr=w04, cr=wr04, cs=w18; i<18; ++i) (*rr++)  = ((*cr++)+(*cs++));
  /* #61: output[0][1] = @4 */
  if (res[0]) casadi_copy(w04, 18, res[0]+18);
  /* #62: output[0][2] = @10 */
  if (res[0]) casadi_copy(w10, 18, res[0]+36);
  /* #63: @3 = 1 */
  w03 = 1.;
  /* #64: @3 = (@3+@14) */
  w03 += w14;
  /* #65: output[0][3] = @3 */
  if (res[0]) res[0][54] = w03;
  /* #66: output[1][0] = @8 */
  if (res[1]) res[1][0] = w08;
  /* #67: output[1][1] = @6 */
  if (res[1]) casadi_copy(wr06, 18, res[1]+1);
  /* #68: output[1][2] = @7 */
  if (res[1]) casadi_copy(wr07, 18, res[1]+19);
  /* #69: output[1][3] = @11 */
  if (res[1]) casadi_copy(w11, 52, res[1]+37);
  return 0;
}

CASADI_SYMBOL_EXPORT int sample_rk4(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f13(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int sample_rk4_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void sample_rk4_release(int mem) {
}

CASADI_SYMBOL_EXPORT void sample_rk4_incref(void) {
}

CASADI_SYMBOL_EXPORT void sample_rk4_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int sample_rk4_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int sample_rk4_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real sample_rk4_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* sample_rk4_name_in(casadi_int i) {
  switch (i) {
    case 0: return "carry";
    case 1: return "dt";
    case 2: return "parameters";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* sample_rk4_name_out(casadi_int i) {
  switch (i) {
    case 0: return "carry_next";
    case 1: return "row";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* sample_rk4_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s4;
    case 1: return casadi_s0;
    case 2: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* sample_rk4_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s4;
    case 1: return casadi_s5;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int sample_rk4_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 29;
  if (sz_res) *sz_res = 11;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 16862;
  return 0;
}

CASADI_SYMBOL_EXPORT int sample_rk4_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 29*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 11*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 16862*sizeof(casadi_real);
  return 0;
}

/* sample_zhai_1:(carry[55],dt,parameters[8231])->(carry_next[55],row[89]) */
static int casadi_f15(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, w1, *w3=w+25133, *w4=w+25188;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: {@3, @4} = sample_zhai(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  res1[1]=w4;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #4: output[0][0] = @3 */
  casadi_copy(w3, 55, res[0]);
  /* #5: output[1][0] = @4 */
  casadi_copy(w4, 89, res[1]);
  return 0;
}

/* chunk_zhai_1:(carry[55],dt,parameters[8231])->(carry_end[55],samples[89x50]) */
static int casadi_f14(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *w00=w+33564, w01, *w03=w+33619, *w04=w+33674, *w05=w+33763, *w06=w+33852, *w07=w+33941, *w08=w+34030, *w09=w+34119, *w10=w+34208, *w11=w+34297;
  casadi_real *w12=w+34386, *w13=w+34475, *w14=w+34564, *w15=w+34653, *w16=w+34742, *w17=w+34831, *w18=w+34920, *w19=w+35009, *w20=w+35098, *w21=w+35187, *w22=w+35276, *w23=w+35365;
  casadi_real *w24=w+35454, *w25=w+35543, *w26=w+35632, *w27=w+35721, *w28=w+35810, *w29=w+35899, *w30=w+35988, *w31=w+36077, *w32=w+36166, *w33=w+36255, *w34=w+36344, *w35=w+36433;
  casadi_real *w36=w+36522, *w37=w+36611, *w38=w+36700, *w39=w+36789, *w40=w+36878, *w41=w+36967, *w42=w+37056, *w43=w+37145, *w44=w+37234, *w45=w+37323, *w46=w+37412, *w47=w+37501;
  casadi_real *w48=w+37590, *w49=w+37679, *w50=w+37768, *w51=w+37857, *w52=w+37946, *w53=w+38035;
  const casadi_real **arg1=arg+3, *wr00, *wr02;
  /* #0: @0 = input[0][0] */
  wr00 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w01 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr02 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: {@3, @4} = sample_zhai(@0, @1, @2) */
  arg1[0]=wr00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w04;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #4: {@0, @5} = sample_zhai_1(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w05;
  if (casadi_f15(arg1, res1, iw, w, 0)) return 1;
  /* #5: {@3, @6} = sample_zhai_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w06;
  if (casadi_f15(arg1, res1, iw, w, 0)) return 1;
  /* #6: {@0, @7} = sample_zhai_1(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w07;
  if (casadi_f15(arg1, res1, iw, w, 0)) return 1;
  /* #7: {@3, @8} = sample_zhai_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w08;
  if (casadi_f15(arg1, res1, iw, w, 0)) return 1;
  /* #8: {@0, @9} = sample_zhai_1(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w09;
  if (casadi_f15(arg1, res1, iw, w, 0)) return 1;
  /* #9: {@3, @10} = sample_zhai_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w10;
  if (casadi_f15(arg1, res1, iw, w, 0)) return 1;
  /* #10: {@0, @11} = sample_zhai_1(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w11;
  if (casadi_f15(arg1, res1, iw, w, 0)) return 1;
  /* #11: {@3, @12} = sample_zhai_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w12;
  if (casadi_f15(arg1, res1, iw, w, 0)) return 1;
  /* #12: {@0, @13} = sample_zhai_1(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w13;
  if (casadi_f15(arg1, res1, iw, w, 0)) return 1;
  /* #13: {@3, @14} = sample_zhai_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w14;
  if (casadi_f15(arg1, res1, iw, w, 0)) return 1;
  /* #14: {@0, @15} = sample_zhai_1(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w15;
  if (casadi_f15(arg1, res1, iw, w, 0)) return 1;
  /* #15: {@3, @16} = sample_zhai_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w16;
  if (casadi_f15(arg1, res1, iw, w, 0)) return 1;
  /* #16: {@0, @17} = sample_zhai_1(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w17;
  if (casadi_f15(arg1, res1, iw, w, 0)) return 1;
  /* #17: {@3, @18} = sample_zhai_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w18;
  if (casadi_f15(arg1, res1, iw, w, 0)) return 1;
  /* #18: {@0, @19} = sample_zhai_1(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w19;
  if (casadi_f15(arg1, res1, iw, w, 0)) return 1;
  /* #19: {@3, @20} = sample_zhai_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w20;
  if (casadi_f15(arg1, res1, iw, w, 0)) return 1;
  /* #20: {@0, @21} = sample_zhai_1(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w21;
  if (casadi_f15(arg1, res1, iw, w, 0)) return 1;
  /* #21: {@3, @22} = sample_zhai_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w22;
  if (casadi_f15(arg1, res1, iw, w, 0)) return 1;
  /* #22: {@0, @23} = sample_zhai_1(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w23;
  if (casadi_f15(arg1, res1, iw, w, 0)) return 1;
  /* #23: {@3, @24} = sample_zhai_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w24;
  if (casadi_f15(arg1, res1, iw, w, 0)) return 1;
  /* #24: {@0, @25} = sample_zhai_1(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w25;
  if (casadi_f15(arg1, res1, iw, w, 0)) return 1;
  /* #25: {@3, @26} = sample_zhai_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w26;
  if (casadi_f15(arg1, res1, iw, w, 0)) return 1;
  /* #26: {@0, @27} = sample_zhai_1(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w27;
  if (casadi_f15(arg1, res1, iw, w, 0)) return 1;
  /* #27: {@3, @28} = sample_zhai_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w28;
  if (casadi_f15(arg1, res1, iw, w, 0)) return 1;
  /* #28: {@0, @29} = sample_zhai_1(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w29;
  if (casadi_f15(arg1, res1, iw, w, 0)) return 1;
  /* #29: {@3, @30} = sample_zhai_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w30;
  if (casadi_f15(arg1, res1, iw, w, 0)) return 1;
  /* #30: {@0, @31} = sample_zhai_1(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w31;
  if (casadi_f15(arg1, res1, iw, w, 0)) return 1;
  /* #31: {@3, @32} = sample_zhai_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w32;
  if (casadi_f15(arg1, res1, iw, w, 0)) return 1;
  /* #32: {@0, @33} = sample_zhai_1(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w33;
  if (casadi_f15(arg1, res1, iw, w, 0)) return 1;
  /* #33: {@3, @34} = sample_zhai_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w34;
  if (casadi_f15(arg1, res1, iw, w, 0)) return 1;
  /* #34: {@0, @35} = sample_zhai_1(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w35;
  if (casadi_f15(arg1, res1, iw, w, 0)) return 1;
  /* #35: {@3, @36} = sample_zhai_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w36;
  if (casadi_f15(arg1, res1, iw, w, 0)) return 1;
  /* #36: {@0, @37} = sample_zhai_1(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w37;
  if (casadi_f15(arg1, res1, iw, w, 0)) return 1;
  /* #37: {@3, @38} = sample_zhai_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w38;
  if (casadi_f15(arg1, res1, iw, w, 0)) return 1;
  /* #38: {@0, @39} = sample_zhai_1(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w39;
  if (casadi_f15(arg1, res1, iw, w, 0)) return 1;
  /* #39: {@3, @40} = sample_zhai_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w40;
  if (casadi_f15(arg1, res1, iw, w, 0)) return 1;
  /* #40: {@0, @41} = sample_zhai_1(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w41;
  if (casadi_f15(arg1, res1, iw, w, 0)) return 1;
  /* #41: {@3, @42} = sample_zhai_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w42;
  if (casadi_f15(arg1, res1, iw, w, 0)) return 1;
  /* #42: {@0, @43} = sample_zhai_1(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w43;
  if (casadi_f15(arg1, res1, iw, w, 0)) return 1;
  /* #43: {@3, @44} = sample_zhai_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w44;
  if (casadi_f15(arg1, res1, iw, w, 0)) return 1;
  /* #44: {@0, @45} = sample_zhai_1(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w45;
  if (casadi_f15(arg1, res1, iw, w, 0)) return 1;
  /* #45: {@3, @46} = sample_zhai_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w46;
  if (casadi_f15(arg1, res1, iw, w, 0)) return 1;
  /* #46: {@0, @47} = sample_zhai_1(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w47;
  if (casadi_f15(arg1, res1, iw, w, 0)) return 1;
  /* #47: {@3, @48} = sample_zhai_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w48;
  if (casadi_f15(arg1, res1, iw, w, 0)) return 1;
  /* #48: {@0, @49} = sample_zhai_1(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w49;
  if (casadi_f15(arg1, res1, iw, w, 0)) return 1;
  /* #49: {@3, @50} = sample_zhai_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w50;
  if (casadi_f15(arg1, res1, iw, w, 0)) return 1;
  /* #50: {@0, @51} = sample_zhai_1(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w51;
  if (casadi_f15(arg1, res1, iw, w, 0)) return 1;
  /* #51: {@3, @52} = sample_zhai_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w52;
  if (casadi_f15(arg1, res1, iw, w, 0)) return 1;
  /* #52: {@0, @53} = sample_zhai_1(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w53;
  if (casadi_f15(arg1, res1, iw, w, 0)) return 1;
  /* #53: output[0][0] = @0 */
  casadi_copy(w00, 55, res[0]);
  /* #54: output[1][0] = @4 */
  casadi_copy(w04, 89, res[1]);
  /* #55: output[1][1] = @5 */
  if (res[1]) casadi_copy(w05, 89, res[1]+89);
  /* #56: output[1][2] = @6 */
  if (res[1]) casadi_copy(w06, 89, res[1]+178);
  /* #57: output[1][3] = @7 */
  if (res[1]) casadi_copy(w07, 89, res[1]+267);
  /* #58: output[1][4] = @8 */
  if (res[1]) casadi_copy(w08, 89, res[1]+356);
  /* #59: output[1][5] = @9 */
  if (res[1]) casadi_copy(w09, 89, res[1]+445);
  /* #60: output[1][6] = @10 */
  if (res[1]) casadi_copy(w10, 89, res[1]+534);
  /* #61: output[1][7] = @11 */
  if (res[1]) casadi_copy(w11, 89, res[1]+623);
  /* #62: output[1][8] = @12 */
  if (res[1]) casadi_copy(w12, 89, res[1]+712);
  /* #63: output[1][9] = @13 */
  if (res[1]) casadi_copy(w13, 89, res[1]+801);
  /* #64: output[1][10] = @14 */
  if (res[1]) casadi_copy(w14, 89, res[1]+890);
  /* #65: output[1][11] = @15 */
  if (res[1]) casadi_copy(w15, 89, res[1]+979);
  /* #66: output[1][12] = @16 */
  if (res[1]) casadi_copy(w16, 89, res[1]+1068);
  /* #67: output[1][13] = @17 */
  if (res[1]) casadi_copy(w17, 89, res[1]+1157);
  /* #68: output[1][14] = @18 */
  if (res[1]) casadi_copy(w18, 89, res[1]+1246);
  /* #69: output[1][15] = @19 */
  if (res[1]) casadi_copy(w19, 89, res[1]+1335);
  /* #70: output[1][16] = @20 */
  if (res[1]) casadi_copy(w20, 89, res[1]+1424);
  /* #71: output[1][17] = @21 */
  if (res[1]) casadi_copy(w21, 89, res[1]+1513);
  /* #72: output[1][18] = @22 */
  if (res[1]) casadi_copy(w22, 89, res[1]+1602);
  /* #73: output[1][19] = @23 */
  if (res[1]) casadi_copy(w23, 89, res[1]+1691);
  /* #74: output[1][20] = @24 */
  if (res[1]) casadi_copy(w24, 89, res[1]+1780);
  /* #75: output[1][21] = @25 */
  if (res[1]) casadi_copy(w25, 89, res[1]+1869);
  /* #76: output[1][22] = @26 */
  if (res[1]) casadi_copy(w26, 89, res[1]+1958);
  /* #77: output[1][23] = @27 */
  if (res[1]) casadi_copy(w27, 89, res[1]+2047);
  /* #78: output[1][24] = @28 */
  if (res[1]) casadi_copy(w28, 89, res[1]+2136);
  /* #79: output[1][25] = @29 */
  if (res[1]) casadi_copy(w29, 89, res[1]+2225);
  /* #80: output[1][26] = @30 */
  if (res[1]) casadi_copy(w30, 89, res[1]+2314);
  /* #81: output[1][27] = @31 */
  if (res[1]) casadi_copy(w31, 89, res[1]+2403);
  /* #82: output[1][28] = @32 */
  if (res[1]) casadi_copy(w32, 89, res[1]+2492);
  /* #83: output[1][29] = @33 */
  if (res[1]) casadi_copy(w33, 89, res[1]+2581);
  /* #84: output[1][30] = @34 */
  if (res[1]) casadi_copy(w34, 89, res[1]+2670);
  /* #85: output[1][31] = @35 */
  if (res[1]) casadi_copy(w35, 89, res[1]+2759);
  /* #86: output[1][32] = @36 */
  if (res[1]) casadi_copy(w36, 89, res[1]+2848);
  /* #87: output[1][33] = @37 */
  if (res[1]) casadi_copy(w37, 89, res[1]+2937);
  /* #88: output[1][34] = @38 */
  if (res[1]) casadi_copy(w38, 89, res[1]+3026);
  /* #89: output[1][35] = @39 */
  if (res[1]) casadi_copy(w39, 89, res[1]+3115);
  /* #90: output[1][36] = @40 */
  if (res[1]) casadi_copy(w40, 89, res[1]+3204);
  /* #91: output[1][37] = @41 */
  if (res[1]) casadi_copy(w41, 89, res[1]+3293);
  /* #92: output[1][38] = @42 */
  if (res[1]) casadi_copy(w42, 89, res[1]+3382);
  /* #93: output[1][39] = @43 */
  if (res[1]) casadi_copy(w43, 89, res[1]+3471);
  /* #94: output[1][40] = @44 */
  if (res[1]) casadi_copy(w44, 89, res[1]+3560);
  /* #95: output[1][41] = @45 */
  if (res[1]) casadi_copy(w45, 89, res[1]+3649);
  /* #96: output[1][42] = @46 */
  if (res[1]) casadi_copy(w46, 89, res[1]+3738);
  /* #97: output[1][43] = @47 */
  if (res[1]) casadi_copy(w47, 89, res[1]+3827);
  /* #98: output[1][44] = @48 */
  if (res[1]) casadi_copy(w48, 89, res[1]+3916);
  /* #99: output[1][45] = @49 */
  if (res[1]) casadi_copy(w49, 89, res[1]+4005);
  /* #100: output[1][46] = @50 */
  if (res[1]) casadi_copy(w50, 89, res[1]+4094);
  /* #101: output[1][47] = @51 */
  if (res[1]) casadi_copy(w51, 89, res[1]+4183);
  /* #102: output[1][48] = @52 */
  if (res[1]) casadi_copy(w52, 89, res[1]+4272);
  /* #103: output[1][49] = @53 */
  if (res[1]) casadi_copy(w53, 89, res[1]+4361);
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_zhai_1(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f14(arg, res, iw, w, mem);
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
    case 0: return casadi_s4;
    case 1: return casadi_s0;
    case 2: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* chunk_zhai_1_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s4;
    case 1: return casadi_s6;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int chunk_zhai_1_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 35;
  if (sz_res) *sz_res = 15;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 38124;
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_zhai_1_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 35*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 15*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 38124*sizeof(casadi_real);
  return 0;
}

/* sample_zhai_2:(carry[55],dt,parameters[8231])->(carry_next[55],row[89]) */
static int casadi_f17(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *w0=w+25133, w1, *w3=w+25188, *w4=w+25243;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: {@3, @4} = sample_zhai(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  res1[1]=w4;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #5: output[0][0] = @0 */
  casadi_copy(w0, 55, res[0]);
  /* #6: output[1][0] = @4 */
  casadi_copy(w4, 89, res[1]);
  return 0;
}

/* chunk_zhai_2:(carry[55],dt,parameters[8231])->(carry_end[55],samples[89x50]) */
static int casadi_f16(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *w00=w+33564, w01, *w03=w+33619, *w04=w+33674, *w05=w+33763, *w06=w+33852, *w07=w+33941, *w08=w+34030, *w09=w+34119, *w10=w+34208, *w11=w+34297;
  casadi_real *w12=w+34386, *w13=w+34475, *w14=w+34564, *w15=w+34653, *w16=w+34742, *w17=w+34831, *w18=w+34920, *w19=w+35009, *w20=w+35098, *w21=w+35187, *w22=w+35276, *w23=w+35365;
  casadi_real *w24=w+35454, *w25=w+35543, *w26=w+35632, *w27=w+35721, *w28=w+35810, *w29=w+35899, *w30=w+35988, *w31=w+36077, *w32=w+36166, *w33=w+36255, *w34=w+36344, *w35=w+36433;
  casadi_real *w36=w+36522, *w37=w+36611, *w38=w+36700, *w39=w+36789, *w40=w+36878, *w41=w+36967, *w42=w+37056, *w43=w+37145, *w44=w+37234, *w45=w+37323, *w46=w+37412, *w47=w+37501;
  casadi_real *w48=w+37590, *w49=w+37679, *w50=w+37768, *w51=w+37857, *w52=w+37946, *w53=w+38035;
  const casadi_real **arg1=arg+3, *wr00, *wr02;
  /* #0: @0 = input[0][0] */
  wr00 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w01 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr02 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: {@3, @4} = sample_zhai(@0, @1, @2) */
  arg1[0]=wr00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w04;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #5: {@3, @5} = sample_zhai_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w05;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #6: {@0, @6} = sample_zhai_2(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w06;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #7: {@3, @7} = sample_zhai_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w07;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #8: {@0, @8} = sample_zhai_2(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w08;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #9: {@3, @9} = sample_zhai_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w09;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #10: {@0, @10} = sample_zhai_2(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w10;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #11: {@3, @11} = sample_zhai_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w11;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #12: {@0, @12} = sample_zhai_2(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w12;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #13: {@3, @13} = sample_zhai_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w13;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #14: {@0, @14} = sample_zhai_2(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w14;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #15: {@3, @15} = sample_zhai_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w15;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #16: {@0, @16} = sample_zhai_2(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w16;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #17: {@3, @17} = sample_zhai_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w17;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #18: {@0, @18} = sample_zhai_2(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w18;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #19: {@3, @19} = sample_zhai_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w19;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #20: {@0, @20} = sample_zhai_2(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w20;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #21: {@3, @21} = sample_zhai_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w21;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #22: {@0, @22} = sample_zhai_2(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w22;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #23: {@3, @23} = sample_zhai_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w23;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #24: {@0, @24} = sample_zhai_2(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w24;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #25: {@3, @25} = sample_zhai_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w25;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #26: {@0, @26} = sample_zhai_2(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w26;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #27: {@3, @27} = sample_zhai_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w27;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #28: {@0, @28} = sample_zhai_2(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w28;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #29: {@3, @29} = sample_zhai_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w29;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #30: {@0, @30} = sample_zhai_2(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w30;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #31: {@3, @31} = sample_zhai_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w31;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #32: {@0, @32} = sample_zhai_2(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w32;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #33: {@3, @33} = sample_zhai_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w33;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #34: {@0, @34} = sample_zhai_2(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w34;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #35: {@3, @35} = sample_zhai_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w35;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #36: {@0, @36} = sample_zhai_2(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w36;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #37: {@3, @37} = sample_zhai_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w37;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #38: {@0, @38} = sample_zhai_2(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w38;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #39: {@3, @39} = sample_zhai_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w39;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #40: {@0, @40} = sample_zhai_2(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w40;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #41: {@3, @41} = sample_zhai_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w41;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #42: {@0, @42} = sample_zhai_2(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w42;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #43: {@3, @43} = sample_zhai_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w43;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #44: {@0, @44} = sample_zhai_2(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w44;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #45: {@3, @45} = sample_zhai_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w45;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #46: {@0, @46} = sample_zhai_2(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w46;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #47: {@3, @47} = sample_zhai_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w47;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #48: {@0, @48} = sample_zhai_2(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w48;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #49: {@3, @49} = sample_zhai_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w49;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #50: {@0, @50} = sample_zhai_2(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w50;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #51: {@3, @51} = sample_zhai_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w51;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #52: {@0, @52} = sample_zhai_2(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w52;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #53: {@3, @53} = sample_zhai_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w53;
  if (casadi_f17(arg1, res1, iw, w, 0)) return 1;
  /* #54: output[0][0] = @3 */
  casadi_copy(w03, 55, res[0]);
  /* #55: output[1][0] = @4 */
  casadi_copy(w04, 89, res[1]);
  /* #56: output[1][1] = @5 */
  if (res[1]) casadi_copy(w05, 89, res[1]+89);
  /* #57: output[1][2] = @6 */
  if (res[1]) casadi_copy(w06, 89, res[1]+178);
  /* #58: output[1][3] = @7 */
  if (res[1]) casadi_copy(w07, 89, res[1]+267);
  /* #59: output[1][4] = @8 */
  if (res[1]) casadi_copy(w08, 89, res[1]+356);
  /* #60: output[1][5] = @9 */
  if (res[1]) casadi_copy(w09, 89, res[1]+445);
  /* #61: output[1][6] = @10 */
  if (res[1]) casadi_copy(w10, 89, res[1]+534);
  /* #62: output[1][7] = @11 */
  if (res[1]) casadi_copy(w11, 89, res[1]+623);
  /* #63: output[1][8] = @12 */
  if (res[1]) casadi_copy(w12, 89, res[1]+712);
  /* #64: output[1][9] = @13 */
  if (res[1]) casadi_copy(w13, 89, res[1]+801);
  /* #65: output[1][10] = @14 */
  if (res[1]) casadi_copy(w14, 89, res[1]+890);
  /* #66: output[1][11] = @15 */
  if (res[1]) casadi_copy(w15, 89, res[1]+979);
  /* #67: output[1][12] = @16 */
  if (res[1]) casadi_copy(w16, 89, res[1]+1068);
  /* #68: output[1][13] = @17 */
  if (res[1]) casadi_copy(w17, 89, res[1]+1157);
  /* #69: output[1][14] = @18 */
  if (res[1]) casadi_copy(w18, 89, res[1]+1246);
  /* #70: output[1][15] = @19 */
  if (res[1]) casadi_copy(w19, 89, res[1]+1335);
  /* #71: output[1][16] = @20 */
  if (res[1]) casadi_copy(w20, 89, res[1]+1424);
  /* #72: output[1][17] = @21 */
  if (res[1]) casadi_copy(w21, 89, res[1]+1513);
  /* #73: output[1][18] = @22 */
  if (res[1]) casadi_copy(w22, 89, res[1]+1602);
  /* #74: output[1][19] = @23 */
  if (res[1]) casadi_copy(w23, 89, res[1]+1691);
  /* #75: output[1][20] = @24 */
  if (res[1]) casadi_copy(w24, 89, res[1]+1780);
  /* #76: output[1][21] = @25 */
  if (res[1]) casadi_copy(w25, 89, res[1]+1869);
  /* #77: output[1][22] = @26 */
  if (res[1]) casadi_copy(w26, 89, res[1]+1958);
  /* #78: output[1][23] = @27 */
  if (res[1]) casadi_copy(w27, 89, res[1]+2047);
  /* #79: output[1][24] = @28 */
  if (res[1]) casadi_copy(w28, 89, res[1]+2136);
  /* #80: output[1][25] = @29 */
  if (res[1]) casadi_copy(w29, 89, res[1]+2225);
  /* #81: output[1][26] = @30 */
  if (res[1]) casadi_copy(w30, 89, res[1]+2314);
  /* #82: output[1][27] = @31 */
  if (res[1]) casadi_copy(w31, 89, res[1]+2403);
  /* #83: output[1][28] = @32 */
  if (res[1]) casadi_copy(w32, 89, res[1]+2492);
  /* #84: output[1][29] = @33 */
  if (res[1]) casadi_copy(w33, 89, res[1]+2581);
  /* #85: output[1][30] = @34 */
  if (res[1]) casadi_copy(w34, 89, res[1]+2670);
  /* #86: output[1][31] = @35 */
  if (res[1]) casadi_copy(w35, 89, res[1]+2759);
  /* #87: output[1][32] = @36 */
  if (res[1]) casadi_copy(w36, 89, res[1]+2848);
  /* #88: output[1][33] = @37 */
  if (res[1]) casadi_copy(w37, 89, res[1]+2937);
  /* #89: output[1][34] = @38 */
  if (res[1]) casadi_copy(w38, 89, res[1]+3026);
  /* #90: output[1][35] = @39 */
  if (res[1]) casadi_copy(w39, 89, res[1]+3115);
  /* #91: output[1][36] = @40 */
  if (res[1]) casadi_copy(w40, 89, res[1]+3204);
  /* #92: output[1][37] = @41 */
  if (res[1]) casadi_copy(w41, 89, res[1]+3293);
  /* #93: output[1][38] = @42 */
  if (res[1]) casadi_copy(w42, 89, res[1]+3382);
  /* #94: output[1][39] = @43 */
  if (res[1]) casadi_copy(w43, 89, res[1]+3471);
  /* #95: output[1][40] = @44 */
  if (res[1]) casadi_copy(w44, 89, res[1]+3560);
  /* #96: output[1][41] = @45 */
  if (res[1]) casadi_copy(w45, 89, res[1]+3649);
  /* #97: output[1][42] = @46 */
  if (res[1]) casadi_copy(w46, 89, res[1]+3738);
  /* #98: output[1][43] = @47 */
  if (res[1]) casadi_copy(w47, 89, res[1]+3827);
  /* #99: output[1][44] = @48 */
  if (res[1]) casadi_copy(w48, 89, res[1]+3916);
  /* #100: output[1][45] = @49 */
  if (res[1]) casadi_copy(w49, 89, res[1]+4005);
  /* #101: output[1][46] = @50 */
  if (res[1]) casadi_copy(w50, 89, res[1]+4094);
  /* #102: output[1][47] = @51 */
  if (res[1]) casadi_copy(w51, 89, res[1]+4183);
  /* #103: output[1][48] = @52 */
  if (res[1]) casadi_copy(w52, 89, res[1]+4272);
  /* #104: output[1][49] = @53 */
  if (res[1]) casadi_copy(w53, 89, res[1]+4361);
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_zhai_2(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f16(arg, res, iw, w, mem);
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
    case 0: return casadi_s4;
    case 1: return casadi_s0;
    case 2: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* chunk_zhai_2_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s4;
    case 1: return casadi_s6;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int chunk_zhai_2_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 35;
  if (sz_res) *sz_res = 15;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 38124;
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_zhai_2_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 35*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 15*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 38124*sizeof(casadi_real);
  return 0;
}

/* steps_zhai_2:(carry[55],dt,parameters[8231])->(carry_next[55]) */
static int casadi_f19(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+25005, w1, *w3=w+25060;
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
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #5: output[0][0] = @0 */
  casadi_copy(w0, 55, res[0]);
  return 0;
}

/* sample_zhai_3:(carry[55],dt,parameters[8231])->(carry_next[55],row[89]) */
static int casadi_f20(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *w0=w+33347, w1, *w3=w+33402, *w4=w+33457;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: {@3, @4} = sample_zhai(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  res1[1]=w4;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = steps_zhai_2(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f19(arg1, res1, iw, w, 0)) return 1;
  /* #5: output[0][0] = @0 */
  casadi_copy(w0, 55, res[0]);
  /* #6: output[1][0] = @4 */
  casadi_copy(w4, 89, res[1]);
  return 0;
}

/* chunk_zhai_3:(carry[55],dt,parameters[8231])->(carry_end[55],samples[89x50]) */
static int casadi_f18(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *w00=w+41778, w01, *w03=w+41833, *w04=w+41888, *w05=w+41977, *w06=w+42066, *w07=w+42155, *w08=w+42244, *w09=w+42333, *w10=w+42422, *w11=w+42511;
  casadi_real *w12=w+42600, *w13=w+42689, *w14=w+42778, *w15=w+42867, *w16=w+42956, *w17=w+43045, *w18=w+43134, *w19=w+43223, *w20=w+43312, *w21=w+43401, *w22=w+43490, *w23=w+43579;
  casadi_real *w24=w+43668, *w25=w+43757, *w26=w+43846, *w27=w+43935, *w28=w+44024, *w29=w+44113, *w30=w+44202, *w31=w+44291, *w32=w+44380, *w33=w+44469, *w34=w+44558, *w35=w+44647;
  casadi_real *w36=w+44736, *w37=w+44825, *w38=w+44914, *w39=w+45003, *w40=w+45092, *w41=w+45181, *w42=w+45270, *w43=w+45359, *w44=w+45448, *w45=w+45537, *w46=w+45626, *w47=w+45715;
  casadi_real *w48=w+45804, *w49=w+45893, *w50=w+45982, *w51=w+46071, *w52=w+46160, *w53=w+46249;
  const casadi_real **arg1=arg+3, *wr00, *wr02;
  /* #0: @0 = input[0][0] */
  wr00 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w01 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr02 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: {@3, @4} = sample_zhai(@0, @1, @2) */
  arg1[0]=wr00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w04;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = steps_zhai_2(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  if (casadi_f19(arg1, res1, iw, w, 0)) return 1;
  /* #5: {@3, @5} = sample_zhai_3(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w05;
  if (casadi_f20(arg1, res1, iw, w, 0)) return 1;
  /* #6: {@0, @6} = sample_zhai_3(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w06;
  if (casadi_f20(arg1, res1, iw, w, 0)) return 1;
  /* #7: {@3, @7} = sample_zhai_3(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w07;
  if (casadi_f20(arg1, res1, iw, w, 0)) return 1;
  /* #8: {@0, @8} = sample_zhai_3(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w08;
  if (casadi_f20(arg1, res1, iw, w, 0)) return 1;
  /* #9: {@3, @9} = sample_zhai_3(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w09;
  if (casadi_f20(arg1, res1, iw, w, 0)) return 1;
  /* #10: {@0, @10} = sample_zhai_3(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w10;
  if (casadi_f20(arg1, res1, iw, w, 0)) return 1;
  /* #11: {@3, @11} = sample_zhai_3(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w11;
  if (casadi_f20(arg1, res1, iw, w, 0)) return 1;
  /* #12: {@0, @12} = sample_zhai_3(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w12;
  if (casadi_f20(arg1, res1, iw, w, 0)) return 1;
  /* #13: {@3, @13} = sample_zhai_3(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w13;
  if (casadi_f20(arg1, res1, iw, w, 0)) return 1;
  /* #14: {@0, @14} = sample_zhai_3(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w14;
  if (casadi_f20(arg1, res1, iw, w, 0)) return 1;
  /* #15: {@3, @15} = sample_zhai_3(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w15;
  if (casadi_f20(arg1, res1, iw, w, 0)) return 1;
  /* #16: {@0, @16} = sample_zhai_3(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w16;
  if (casadi_f20(arg1, res1, iw, w, 0)) return 1;
  /* #17: {@3, @17} = sample_zhai_3(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w17;
  if (casadi_f20(arg1, res1, iw, w, 0)) return 1;
  /* #18: {@0, @18} = sample_zhai_3(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w18;
  if (casadi_f20(arg1, res1, iw, w, 0)) return 1;
  /* #19: {@3, @19} = sample_zhai_3(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w19;
  if (casadi_f20(arg1, res1, iw, w, 0)) return 1;
  /* #20: {@0, @20} = sample_zhai_3(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w20;
  if (casadi_f20(arg1, res1, iw, w, 0)) return 1;
  /* #21: {@3, @21} = sample_zhai_3(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w21;
  if (casadi_f20(arg1, res1, iw, w, 0)) return 1;
  /* #22: {@0, @22} = sample_zhai_3(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w22;
  if (casadi_f20(arg1, res1, iw, w, 0)) return 1;
  /* #23: {@3, @23} = sample_zhai_3(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w23;
  if (casadi_f20(arg1, res1, iw, w, 0)) return 1;
  /* #24: {@0, @24} = sample_zhai_3(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w24;
  if (casadi_f20(arg1, res1, iw, w, 0)) return 1;
  /* #25: {@3, @25} = sample_zhai_3(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w25;
  if (casadi_f20(arg1, res1, iw, w, 0)) return 1;
  /* #26: {@0, @26} = sample_zhai_3(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w26;
  if (casadi_f20(arg1, res1, iw, w, 0)) return 1;
  /* #27: {@3, @27} = sample_zhai_3(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w27;
  if (casadi_f20(arg1, res1, iw, w, 0)) return 1;
  /* #28: {@0, @28} = sample_zhai_3(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w28;
  if (casadi_f20(arg1, res1, iw, w, 0)) return 1;
  /* #29: {@3, @29} = sample_zhai_3(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w29;
  if (casadi_f20(arg1, res1, iw, w, 0)) return 1;
  /* #30: {@0, @30} = sample_zhai_3(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w30;
  if (casadi_f20(arg1, res1, iw, w, 0)) return 1;
  /* #31: {@3, @31} = sample_zhai_3(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w31;
  if (casadi_f20(arg1, res1, iw, w, 0)) return 1;
  /* #32: {@0, @32} = sample_zhai_3(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w32;
  if (casadi_f20(arg1, res1, iw, w, 0)) return 1;
  /* #33: {@3, @33} = sample_zhai_3(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w33;
  if (casadi_f20(arg1, res1, iw, w, 0)) return 1;
  /* #34: {@0, @34} = sample_zhai_3(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w34;
  if (casadi_f20(arg1, res1, iw, w, 0)) return 1;
  /* #35: {@3, @35} = sample_zhai_3(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w35;
  if (casadi_f20(arg1, res1, iw, w, 0)) return 1;
  /* #36: {@0, @36} = sample_zhai_3(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w36;
  if (casadi_f20(arg1, res1, iw, w, 0)) return 1;
  /* #37: {@3, @37} = sample_zhai_3(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w37;
  if (casadi_f20(arg1, res1, iw, w, 0)) return 1;
  /* #38: {@0, @38} = sample_zhai_3(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w38;
  if (casadi_f20(arg1, res1, iw, w, 0)) return 1;
  /* #39: {@3, @39} = sample_zhai_3(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w39;
  if (casadi_f20(arg1, res1, iw, w, 0)) return 1;
  /* #40: {@0, @40} = sample_zhai_3(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w40;
  if (casadi_f20(arg1, res1, iw, w, 0)) return 1;
  /* #41: {@3, @41} = sample_zhai_3(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w41;
  if (casadi_f20(arg1, res1, iw, w, 0)) return 1;
  /* #42: {@0, @42} = sample_zhai_3(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w42;
  if (casadi_f20(arg1, res1, iw, w, 0)) return 1;
  /* #43: {@3, @43} = sample_zhai_3(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w43;
  if (casadi_f20(arg1, res1, iw, w, 0)) return 1;
  /* #44: {@0, @44} = sample_zhai_3(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w44;
  if (casadi_f20(arg1, res1, iw, w, 0)) return 1;
  /* #45: {@3, @45} = sample_zhai_3(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w45;
  if (casadi_f20(arg1, res1, iw, w, 0)) return 1;
  /* #46: {@0, @46} = sample_zhai_3(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w46;
  if (casadi_f20(arg1, res1, iw, w, 0)) return 1;
  /* #47: {@3, @47} = sample_zhai_3(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w47;
  if (casadi_f20(arg1, res1, iw, w, 0)) return 1;
  /* #48: {@0, @48} = sample_zhai_3(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w48;
  if (casadi_f20(arg1, res1, iw, w, 0)) return 1;
  /* #49: {@3, @49} = sample_zhai_3(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w49;
  if (casadi_f20(arg1, res1, iw, w, 0)) return 1;
  /* #50: {@0, @50} = sample_zhai_3(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w50;
  if (casadi_f20(arg1, res1, iw, w, 0)) return 1;
  /* #51: {@3, @51} = sample_zhai_3(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w51;
  if (casadi_f20(arg1, res1, iw, w, 0)) return 1;
  /* #52: {@0, @52} = sample_zhai_3(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w52;
  if (casadi_f20(arg1, res1, iw, w, 0)) return 1;
  /* #53: {@3, @53} = sample_zhai_3(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w53;
  if (casadi_f20(arg1, res1, iw, w, 0)) return 1;
  /* #54: output[0][0] = @3 */
  casadi_copy(w03, 55, res[0]);
  /* #55: output[1][0] = @4 */
  casadi_copy(w04, 89, res[1]);
  /* #56: output[1][1] = @5 */
  if (res[1]) casadi_copy(w05, 89, res[1]+89);
  /* #57: output[1][2] = @6 */
  if (res[1]) casadi_copy(w06, 89, res[1]+178);
  /* #58: output[1][3] = @7 */
  if (res[1]) casadi_copy(w07, 89, res[1]+267);
  /* #59: output[1][4] = @8 */
  if (res[1]) casadi_copy(w08, 89, res[1]+356);
  /* #60: output[1][5] = @9 */
  if (res[1]) casadi_copy(w09, 89, res[1]+445);
  /* #61: output[1][6] = @10 */
  if (res[1]) casadi_copy(w10, 89, res[1]+534);
  /* #62: output[1][7] = @11 */
  if (res[1]) casadi_copy(w11, 89, res[1]+623);
  /* #63: output[1][8] = @12 */
  if (res[1]) casadi_copy(w12, 89, res[1]+712);
  /* #64: output[1][9] = @13 */
  if (res[1]) casadi_copy(w13, 89, res[1]+801);
  /* #65: output[1][10] = @14 */
  if (res[1]) casadi_copy(w14, 89, res[1]+890);
  /* #66: output[1][11] = @15 */
  if (res[1]) casadi_copy(w15, 89, res[1]+979);
  /* #67: output[1][12] = @16 */
  if (res[1]) casadi_copy(w16, 89, res[1]+1068);
  /* #68: output[1][13] = @17 */
  if (res[1]) casadi_copy(w17, 89, res[1]+1157);
  /* #69: output[1][14] = @18 */
  if (res[1]) casadi_copy(w18, 89, res[1]+1246);
  /* #70: output[1][15] = @19 */
  if (res[1]) casadi_copy(w19, 89, res[1]+1335);
  /* #71: output[1][16] = @20 */
  if (res[1]) casadi_copy(w20, 89, res[1]+1424);
  /* #72: output[1][17] = @21 */
  if (res[1]) casadi_copy(w21, 89, res[1]+1513);
  /* #73: output[1][18] = @22 */
  if (res[1]) casadi_copy(w22, 89, res[1]+1602);
  /* #74: output[1][19] = @23 */
  if (res[1]) casadi_copy(w23, 89, res[1]+1691);
  /* #75: output[1][20] = @24 */
  if (res[1]) casadi_copy(w24, 89, res[1]+1780);
  /* #76: output[1][21] = @25 */
  if (res[1]) casadi_copy(w25, 89, res[1]+1869);
  /* #77: output[1][22] = @26 */
  if (res[1]) casadi_copy(w26, 89, res[1]+1958);
  /* #78: output[1][23] = @27 */
  if (res[1]) casadi_copy(w27, 89, res[1]+2047);
  /* #79: output[1][24] = @28 */
  if (res[1]) casadi_copy(w28, 89, res[1]+2136);
  /* #80: output[1][25] = @29 */
  if (res[1]) casadi_copy(w29, 89, res[1]+2225);
  /* #81: output[1][26] = @30 */
  if (res[1]) casadi_copy(w30, 89, res[1]+2314);
  /* #82: output[1][27] = @31 */
  if (res[1]) casadi_copy(w31, 89, res[1]+2403);
  /* #83: output[1][28] = @32 */
  if (res[1]) casadi_copy(w32, 89, res[1]+2492);
  /* #84: output[1][29] = @33 */
  if (res[1]) casadi_copy(w33, 89, res[1]+2581);
  /* #85: output[1][30] = @34 */
  if (res[1]) casadi_copy(w34, 89, res[1]+2670);
  /* #86: output[1][31] = @35 */
  if (res[1]) casadi_copy(w35, 89, res[1]+2759);
  /* #87: output[1][32] = @36 */
  if (res[1]) casadi_copy(w36, 89, res[1]+2848);
  /* #88: output[1][33] = @37 */
  if (res[1]) casadi_copy(w37, 89, res[1]+2937);
  /* #89: output[1][34] = @38 */
  if (res[1]) casadi_copy(w38, 89, res[1]+3026);
  /* #90: output[1][35] = @39 */
  if (res[1]) casadi_copy(w39, 89, res[1]+3115);
  /* #91: output[1][36] = @40 */
  if (res[1]) casadi_copy(w40, 89, res[1]+3204);
  /* #92: output[1][37] = @41 */
  if (res[1]) casadi_copy(w41, 89, res[1]+3293);
  /* #93: output[1][38] = @42 */
  if (res[1]) casadi_copy(w42, 89, res[1]+3382);
  /* #94: output[1][39] = @43 */
  if (res[1]) casadi_copy(w43, 89, res[1]+3471);
  /* #95: output[1][40] = @44 */
  if (res[1]) casadi_copy(w44, 89, res[1]+3560);
  /* #96: output[1][41] = @45 */
  if (res[1]) casadi_copy(w45, 89, res[1]+3649);
  /* #97: output[1][42] = @46 */
  if (res[1]) casadi_copy(w46, 89, res[1]+3738);
  /* #98: output[1][43] = @47 */
  if (res[1]) casadi_copy(w47, 89, res[1]+3827);
  /* #99: output[1][44] = @48 */
  if (res[1]) casadi_copy(w48, 89, res[1]+3916);
  /* #100: output[1][45] = @49 */
  if (res[1]) casadi_copy(w49, 89, res[1]+4005);
  /* #101: output[1][46] = @50 */
  if (res[1]) casadi_copy(w50, 89, res[1]+4094);
  /* #102: output[1][47] = @51 */
  if (res[1]) casadi_copy(w51, 89, res[1]+4183);
  /* #103: output[1][48] = @52 */
  if (res[1]) casadi_copy(w52, 89, res[1]+4272);
  /* #104: output[1][49] = @53 */
  if (res[1]) casadi_copy(w53, 89, res[1]+4361);
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_zhai_3(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f18(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int chunk_zhai_3_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void chunk_zhai_3_release(int mem) {
}

CASADI_SYMBOL_EXPORT void chunk_zhai_3_incref(void) {
}

CASADI_SYMBOL_EXPORT void chunk_zhai_3_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int chunk_zhai_3_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int chunk_zhai_3_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real chunk_zhai_3_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* chunk_zhai_3_name_in(casadi_int i) {
  switch (i) {
    case 0: return "carry";
    case 1: return "dt";
    case 2: return "parameters";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* chunk_zhai_3_name_out(casadi_int i) {
  switch (i) {
    case 0: return "carry_end";
    case 1: return "samples";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* chunk_zhai_3_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s4;
    case 1: return casadi_s0;
    case 2: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* chunk_zhai_3_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s4;
    case 1: return casadi_s6;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int chunk_zhai_3_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 38;
  if (sz_res) *sz_res = 15;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 46338;
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_zhai_3_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 38*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 15*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 46338*sizeof(casadi_real);
  return 0;
}

/* steps_zhai_3:(carry[55],dt,parameters[8231])->(carry_next[55]) */
static int casadi_f22(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+25005, w1, *w3=w+25060;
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
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = step_zhai(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #6: output[0][0] = @3 */
  casadi_copy(w3, 55, res[0]);
  return 0;
}

/* sample_zhai_4:(carry[55],dt,parameters[8231])->(carry_next[55],row[89]) */
static int casadi_f23(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *w0=w+33347, w1, *w3=w+33402, *w4=w+33457;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: {@3, @4} = sample_zhai(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  res1[1]=w4;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = steps_zhai_3(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f22(arg1, res1, iw, w, 0)) return 1;
  /* #5: output[0][0] = @0 */
  casadi_copy(w0, 55, res[0]);
  /* #6: output[1][0] = @4 */
  casadi_copy(w4, 89, res[1]);
  return 0;
}

/* chunk_zhai_4:(carry[55],dt,parameters[8231])->(carry_end[55],samples[89x50]) */
static int casadi_f21(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *w00=w+41778, w01, *w03=w+41833, *w04=w+41888, *w05=w+41977, *w06=w+42066, *w07=w+42155, *w08=w+42244, *w09=w+42333, *w10=w+42422, *w11=w+42511;
  casadi_real *w12=w+42600, *w13=w+42689, *w14=w+42778, *w15=w+42867, *w16=w+42956, *w17=w+43045, *w18=w+43134, *w19=w+43223, *w20=w+43312, *w21=w+43401, *w22=w+43490, *w23=w+43579;
  casadi_real *w24=w+43668, *w25=w+43757, *w26=w+43846, *w27=w+43935, *w28=w+44024, *w29=w+44113, *w30=w+44202, *w31=w+44291, *w32=w+44380, *w33=w+44469, *w34=w+44558, *w35=w+44647;
  casadi_real *w36=w+44736, *w37=w+44825, *w38=w+44914, *w39=w+45003, *w40=w+45092, *w41=w+45181, *w42=w+45270, *w43=w+45359, *w44=w+45448, *w45=w+45537, *w46=w+45626, *w47=w+45715;
  casadi_real *w48=w+45804, *w49=w+45893, *w50=w+45982, *w51=w+46071, *w52=w+46160, *w53=w+46249;
  const casadi_real **arg1=arg+3, *wr00, *wr02;
  /* #0: @0 = input[0][0] */
  wr00 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w01 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr02 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: {@3, @4} = sample_zhai(@0, @1, @2) */
  arg1[0]=wr00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w04;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = steps_zhai_3(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  if (casadi_f22(arg1, res1, iw, w, 0)) return 1;
  /* #5: {@3, @5} = sample_zhai_4(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w05;
  if (casadi_f23(arg1, res1, iw, w, 0)) return 1;
  /* #6: {@0, @6} = sample_zhai_4(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w06;
  if (casadi_f23(arg1, res1, iw, w, 0)) return 1;
  /* #7: {@3, @7} = sample_zhai_4(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w07;
  if (casadi_f23(arg1, res1, iw, w, 0)) return 1;
  /* #8: {@0, @8} = sample_zhai_4(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w08;
  if (casadi_f23(arg1, res1, iw, w, 0)) return 1;
  /* #9: {@3, @9} = sample_zhai_4(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w09;
  if (casadi_f23(arg1, res1, iw, w, 0)) return 1;
  /* #10: {@0, @10} = sample_zhai_4(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w10;
  if (casadi_f23(arg1, res1, iw, w, 0)) return 1;
  /* #11: {@3, @11} = sample_zhai_4(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w11;
  if (casadi_f23(arg1, res1, iw, w, 0)) return 1;
  /* #12: {@0, @12} = sample_zhai_4(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w12;
  if (casadi_f23(arg1, res1, iw, w, 0)) return 1;
  /* #13: {@3, @13} = sample_zhai_4(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w13;
  if (casadi_f23(arg1, res1, iw, w, 0)) return 1;
  /* #14: {@0, @14} = sample_zhai_4(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w14;
  if (casadi_f23(arg1, res1, iw, w, 0)) return 1;
  /* #15: {@3, @15} = sample_zhai_4(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w15;
  if (casadi_f23(arg1, res1, iw, w, 0)) return 1;
  /* #16: {@0, @16} = sample_zhai_4(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w16;
  if (casadi_f23(arg1, res1, iw, w, 0)) return 1;
  /* #17: {@3, @17} = sample_zhai_4(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w17;
  if (casadi_f23(arg1, res1, iw, w, 0)) return 1;
  /* #18: {@0, @18} = sample_zhai_4(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w18;
  if (casadi_f23(arg1, res1, iw, w, 0)) return 1;
  /* #19: {@3, @19} = sample_zhai_4(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w19;
  if (casadi_f23(arg1, res1, iw, w, 0)) return 1;
  /* #20: {@0, @20} = sample_zhai_4(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w20;
  if (casadi_f23(arg1, res1, iw, w, 0)) return 1;
  /* #21: {@3, @21} = sample_zhai_4(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w21;
  if (casadi_f23(arg1, res1, iw, w, 0)) return 1;
  /* #22: {@0, @22} = sample_zhai_4(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w22;
  if (casadi_f23(arg1, res1, iw, w, 0)) return 1;
  /* #23: {@3, @23} = sample_zhai_4(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w23;
  if (casadi_f23(arg1, res1, iw, w, 0)) return 1;
  /* #24: {@0, @24} = sample_zhai_4(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w24;
  if (casadi_f23(arg1, res1, iw, w, 0)) return 1;
  /* #25: {@3, @25} = sample_zhai_4(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w25;
  if (casadi_f23(arg1, res1, iw, w, 0)) return 1;
  /* #26: {@0, @26} = sample_zhai_4(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w26;
  if (casadi_f23(arg1, res1, iw, w, 0)) return 1;
  /* #27: {@3, @27} = sample_zhai_4(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w27;
  if (casadi_f23(arg1, res1, iw, w, 0)) return 1;
  /* #28: {@0, @28} = sample_zhai_4(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w28;
  if (casadi_f23(arg1, res1, iw, w, 0)) return 1;
  /* #29: {@3, @29} = sample_zhai_4(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w29;
  if (casadi_f23(arg1, res1, iw, w, 0)) return 1;
  /* #30: {@0, @30} = sample_zhai_4(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w30;
  if (casadi_f23(arg1, res1, iw, w, 0)) return 1;
  /* #31: {@3, @31} = sample_zhai_4(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w31;
  if (casadi_f23(arg1, res1, iw, w, 0)) return 1;
  /* #32: {@0, @32} = sample_zhai_4(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w32;
  if (casadi_f23(arg1, res1, iw, w, 0)) return 1;
  /* #33: {@3, @33} = sample_zhai_4(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w33;
  if (casadi_f23(arg1, res1, iw, w, 0)) return 1;
  /* #34: {@0, @34} = sample_zhai_4(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w34;
  if (casadi_f23(arg1, res1, iw, w, 0)) return 1;
  /* #35: {@3, @35} = sample_zhai_4(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w35;
  if (casadi_f23(arg1, res1, iw, w, 0)) return 1;
  /* #36: {@0, @36} = sample_zhai_4(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w36;
  if (casadi_f23(arg1, res1, iw, w, 0)) return 1;
  /* #37: {@3, @37} = sample_zhai_4(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w37;
  if (casadi_f23(arg1, res1, iw, w, 0)) return 1;
  /* #38: {@0, @38} = sample_zhai_4(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w38;
  if (casadi_f23(arg1, res1, iw, w, 0)) return 1;
  /* #39: {@3, @39} = sample_zhai_4(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w39;
  if (casadi_f23(arg1, res1, iw, w, 0)) return 1;
  /* #40: {@0, @40} = sample_zhai_4(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w40;
  if (casadi_f23(arg1, res1, iw, w, 0)) return 1;
  /* #41: {@3, @41} = sample_zhai_4(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w41;
  if (casadi_f23(arg1, res1, iw, w, 0)) return 1;
  /* #42: {@0, @42} = sample_zhai_4(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w42;
  if (casadi_f23(arg1, res1, iw, w, 0)) return 1;
  /* #43: {@3, @43} = sample_zhai_4(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w43;
  if (casadi_f23(arg1, res1, iw, w, 0)) return 1;
  /* #44: {@0, @44} = sample_zhai_4(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w44;
  if (casadi_f23(arg1, res1, iw, w, 0)) return 1;
  /* #45: {@3, @45} = sample_zhai_4(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w45;
  if (casadi_f23(arg1, res1, iw, w, 0)) return 1;
  /* #46: {@0, @46} = sample_zhai_4(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w46;
  if (casadi_f23(arg1, res1, iw, w, 0)) return 1;
  /* #47: {@3, @47} = sample_zhai_4(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w47;
  if (casadi_f23(arg1, res1, iw, w, 0)) return 1;
  /* #48: {@0, @48} = sample_zhai_4(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w48;
  if (casadi_f23(arg1, res1, iw, w, 0)) return 1;
  /* #49: {@3, @49} = sample_zhai_4(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w49;
  if (casadi_f23(arg1, res1, iw, w, 0)) return 1;
  /* #50: {@0, @50} = sample_zhai_4(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w50;
  if (casadi_f23(arg1, res1, iw, w, 0)) return 1;
  /* #51: {@3, @51} = sample_zhai_4(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w51;
  if (casadi_f23(arg1, res1, iw, w, 0)) return 1;
  /* #52: {@0, @52} = sample_zhai_4(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w52;
  if (casadi_f23(arg1, res1, iw, w, 0)) return 1;
  /* #53: {@3, @53} = sample_zhai_4(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w53;
  if (casadi_f23(arg1, res1, iw, w, 0)) return 1;
  /* #54: output[0][0] = @3 */
  casadi_copy(w03, 55, res[0]);
  /* #55: output[1][0] = @4 */
  casadi_copy(w04, 89, res[1]);
  /* #56: output[1][1] = @5 */
  if (res[1]) casadi_copy(w05, 89, res[1]+89);
  /* #57: output[1][2] = @6 */
  if (res[1]) casadi_copy(w06, 89, res[1]+178);
  /* #58: output[1][3] = @7 */
  if (res[1]) casadi_copy(w07, 89, res[1]+267);
  /* #59: output[1][4] = @8 */
  if (res[1]) casadi_copy(w08, 89, res[1]+356);
  /* #60: output[1][5] = @9 */
  if (res[1]) casadi_copy(w09, 89, res[1]+445);
  /* #61: output[1][6] = @10 */
  if (res[1]) casadi_copy(w10, 89, res[1]+534);
  /* #62: output[1][7] = @11 */
  if (res[1]) casadi_copy(w11, 89, res[1]+623);
  /* #63: output[1][8] = @12 */
  if (res[1]) casadi_copy(w12, 89, res[1]+712);
  /* #64: output[1][9] = @13 */
  if (res[1]) casadi_copy(w13, 89, res[1]+801);
  /* #65: output[1][10] = @14 */
  if (res[1]) casadi_copy(w14, 89, res[1]+890);
  /* #66: output[1][11] = @15 */
  if (res[1]) casadi_copy(w15, 89, res[1]+979);
  /* #67: output[1][12] = @16 */
  if (res[1]) casadi_copy(w16, 89, res[1]+1068);
  /* #68: output[1][13] = @17 */
  if (res[1]) casadi_copy(w17, 89, res[1]+1157);
  /* #69: output[1][14] = @18 */
  if (res[1]) casadi_copy(w18, 89, res[1]+1246);
  /* #70: output[1][15] = @19 */
  if (res[1]) casadi_copy(w19, 89, res[1]+1335);
  /* #71: output[1][16] = @20 */
  if (res[1]) casadi_copy(w20, 89, res[1]+1424);
  /* #72: output[1][17] = @21 */
  if (res[1]) casadi_copy(w21, 89, res[1]+1513);
  /* #73: output[1][18] = @22 */
  if (res[1]) casadi_copy(w22, 89, res[1]+1602);
  /* #74: output[1][19] = @23 */
  if (res[1]) casadi_copy(w23, 89, res[1]+1691);
  /* #75: output[1][20] = @24 */
  if (res[1]) casadi_copy(w24, 89, res[1]+1780);
  /* #76: output[1][21] = @25 */
  if (res[1]) casadi_copy(w25, 89, res[1]+1869);
  /* #77: output[1][22] = @26 */
  if (res[1]) casadi_copy(w26, 89, res[1]+1958);
  /* #78: output[1][23] = @27 */
  if (res[1]) casadi_copy(w27, 89, res[1]+2047);
  /* #79: output[1][24] = @28 */
  if (res[1]) casadi_copy(w28, 89, res[1]+2136);
  /* #80: output[1][25] = @29 */
  if (res[1]) casadi_copy(w29, 89, res[1]+2225);
  /* #81: output[1][26] = @30 */
  if (res[1]) casadi_copy(w30, 89, res[1]+2314);
  /* #82: output[1][27] = @31 */
  if (res[1]) casadi_copy(w31, 89, res[1]+2403);
  /* #83: output[1][28] = @32 */
  if (res[1]) casadi_copy(w32, 89, res[1]+2492);
  /* #84: output[1][29] = @33 */
  if (res[1]) casadi_copy(w33, 89, res[1]+2581);
  /* #85: output[1][30] = @34 */
  if (res[1]) casadi_copy(w34, 89, res[1]+2670);
  /* #86: output[1][31] = @35 */
  if (res[1]) casadi_copy(w35, 89, res[1]+2759);
  /* #87: output[1][32] = @36 */
  if (res[1]) casadi_copy(w36, 89, res[1]+2848);
  /* #88: output[1][33] = @37 */
  if (res[1]) casadi_copy(w37, 89, res[1]+2937);
  /* #89: output[1][34] = @38 */
  if (res[1]) casadi_copy(w38, 89, res[1]+3026);
  /* #90: output[1][35] = @39 */
  if (res[1]) casadi_copy(w39, 89, res[1]+3115);
  /* #91: output[1][36] = @40 */
  if (res[1]) casadi_copy(w40, 89, res[1]+3204);
  /* #92: output[1][37] = @41 */
  if (res[1]) casadi_copy(w41, 89, res[1]+3293);
  /* #93: output[1][38] = @42 */
  if (res[1]) casadi_copy(w42, 89, res[1]+3382);
  /* #94: output[1][39] = @43 */
  if (res[1]) casadi_copy(w43, 89, res[1]+3471);
  /* #95: output[1][40] = @44 */
  if (res[1]) casadi_copy(w44, 89, res[1]+3560);
  /* #96: output[1][41] = @45 */
  if (res[1]) casadi_copy(w45, 89, res[1]+3649);
  /* #97: output[1][42] = @46 */
  if (res[1]) casadi_copy(w46, 89, res[1]+3738);
  /* #98: output[1][43] = @47 */
  if (res[1]) casadi_copy(w47, 89, res[1]+3827);
  /* #99: output[1][44] = @48 */
  if (res[1]) casadi_copy(w48, 89, res[1]+3916);
  /* #100: output[1][45] = @49 */
  if (res[1]) casadi_copy(w49, 89, res[1]+4005);
  /* #101: output[1][46] = @50 */
  if (res[1]) casadi_copy(w50, 89, res[1]+4094);
  /* #102: output[1][47] = @51 */
  if (res[1]) casadi_copy(w51, 89, res[1]+4183);
  /* #103: output[1][48] = @52 */
  if (res[1]) casadi_copy(w52, 89, res[1]+4272);
  /* #104: output[1][49] = @53 */
  if (res[1]) casadi_copy(w53, 89, res[1]+4361);
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_zhai_4(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f21(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int chunk_zhai_4_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void chunk_zhai_4_release(int mem) {
}

CASADI_SYMBOL_EXPORT void chunk_zhai_4_incref(void) {
}

CASADI_SYMBOL_EXPORT void chunk_zhai_4_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int chunk_zhai_4_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int chunk_zhai_4_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real chunk_zhai_4_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* chunk_zhai_4_name_in(casadi_int i) {
  switch (i) {
    case 0: return "carry";
    case 1: return "dt";
    case 2: return "parameters";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* chunk_zhai_4_name_out(casadi_int i) {
  switch (i) {
    case 0: return "carry_end";
    case 1: return "samples";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* chunk_zhai_4_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s4;
    case 1: return casadi_s0;
    case 2: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* chunk_zhai_4_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s4;
    case 1: return casadi_s6;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int chunk_zhai_4_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 38;
  if (sz_res) *sz_res = 15;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 46338;
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_zhai_4_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 38*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 15*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 46338*sizeof(casadi_real);
  return 0;
}

/* steps_zhai_2:(carry[55],dt,parameters[8231])->(carry_next[55]) */
static int casadi_f26(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+25005, w1, *w3=w+25060;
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
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #5: output[0][0] = @0 */
  casadi_copy(w0, 55, res[0]);
  return 0;
}

/* steps_zhai_4:(carry[55],dt,parameters[8231])->(carry_next[55]) */
static int casadi_f25(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+33347, w1, *w3=w+33402;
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
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_zhai_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f26(arg1, res1, iw, w, 0)) return 1;
  /* #6: output[0][0] = @3 */
  casadi_copy(w3, 55, res[0]);
  return 0;
}

/* sample_zhai_5:(carry[55],dt,parameters[8231])->(carry_next[55],row[89]) */
static int casadi_f27(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *w0=w+41689, w1, *w3=w+41744, *w4=w+41799;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: {@3, @4} = sample_zhai(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  res1[1]=w4;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = steps_zhai_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f25(arg1, res1, iw, w, 0)) return 1;
  /* #5: output[0][0] = @0 */
  casadi_copy(w0, 55, res[0]);
  /* #6: output[1][0] = @4 */
  casadi_copy(w4, 89, res[1]);
  return 0;
}

/* chunk_zhai_5:(carry[55],dt,parameters[8231])->(carry_end[55],samples[89x50]) */
static int casadi_f24(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *w00=w+50120, w01, *w03=w+50175, *w04=w+50230, *w05=w+50319, *w06=w+50408, *w07=w+50497, *w08=w+50586, *w09=w+50675, *w10=w+50764, *w11=w+50853;
  casadi_real *w12=w+50942, *w13=w+51031, *w14=w+51120, *w15=w+51209, *w16=w+51298, *w17=w+51387, *w18=w+51476, *w19=w+51565, *w20=w+51654, *w21=w+51743, *w22=w+51832, *w23=w+51921;
  casadi_real *w24=w+52010, *w25=w+52099, *w26=w+52188, *w27=w+52277, *w28=w+52366, *w29=w+52455, *w30=w+52544, *w31=w+52633, *w32=w+52722, *w33=w+52811, *w34=w+52900, *w35=w+52989;
  casadi_real *w36=w+53078, *w37=w+53167, *w38=w+53256, *w39=w+53345, *w40=w+53434, *w41=w+53523, *w42=w+53612, *w43=w+53701, *w44=w+53790, *w45=w+53879, *w46=w+53968, *w47=w+54057;
  casadi_real *w48=w+54146, *w49=w+54235, *w50=w+54324, *w51=w+54413, *w52=w+54502, *w53=w+54591;
  const casadi_real **arg1=arg+3, *wr00, *wr02;
  /* #0: @0 = input[0][0] */
  wr00 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w01 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr02 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: {@3, @4} = sample_zhai(@0, @1, @2) */
  arg1[0]=wr00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w04;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = steps_zhai_4(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  if (casadi_f25(arg1, res1, iw, w, 0)) return 1;
  /* #5: {@3, @5} = sample_zhai_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w05;
  if (casadi_f27(arg1, res1, iw, w, 0)) return 1;
  /* #6: {@0, @6} = sample_zhai_5(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w06;
  if (casadi_f27(arg1, res1, iw, w, 0)) return 1;
  /* #7: {@3, @7} = sample_zhai_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w07;
  if (casadi_f27(arg1, res1, iw, w, 0)) return 1;
  /* #8: {@0, @8} = sample_zhai_5(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w08;
  if (casadi_f27(arg1, res1, iw, w, 0)) return 1;
  /* #9: {@3, @9} = sample_zhai_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w09;
  if (casadi_f27(arg1, res1, iw, w, 0)) return 1;
  /* #10: {@0, @10} = sample_zhai_5(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w10;
  if (casadi_f27(arg1, res1, iw, w, 0)) return 1;
  /* #11: {@3, @11} = sample_zhai_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w11;
  if (casadi_f27(arg1, res1, iw, w, 0)) return 1;
  /* #12: {@0, @12} = sample_zhai_5(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w12;
  if (casadi_f27(arg1, res1, iw, w, 0)) return 1;
  /* #13: {@3, @13} = sample_zhai_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w13;
  if (casadi_f27(arg1, res1, iw, w, 0)) return 1;
  /* #14: {@0, @14} = sample_zhai_5(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w14;
  if (casadi_f27(arg1, res1, iw, w, 0)) return 1;
  /* #15: {@3, @15} = sample_zhai_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w15;
  if (casadi_f27(arg1, res1, iw, w, 0)) return 1;
  /* #16: {@0, @16} = sample_zhai_5(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w16;
  if (casadi_f27(arg1, res1, iw, w, 0)) return 1;
  /* #17: {@3, @17} = sample_zhai_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w17;
  if (casadi_f27(arg1, res1, iw, w, 0)) return 1;
  /* #18: {@0, @18} = sample_zhai_5(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w18;
  if (casadi_f27(arg1, res1, iw, w, 0)) return 1;
  /* #19: {@3, @19} = sample_zhai_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w19;
  if (casadi_f27(arg1, res1, iw, w, 0)) return 1;
  /* #20: {@0, @20} = sample_zhai_5(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w20;
  if (casadi_f27(arg1, res1, iw, w, 0)) return 1;
  /* #21: {@3, @21} = sample_zhai_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w21;
  if (casadi_f27(arg1, res1, iw, w, 0)) return 1;
  /* #22: {@0, @22} = sample_zhai_5(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w22;
  if (casadi_f27(arg1, res1, iw, w, 0)) return 1;
  /* #23: {@3, @23} = sample_zhai_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w23;
  if (casadi_f27(arg1, res1, iw, w, 0)) return 1;
  /* #24: {@0, @24} = sample_zhai_5(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w24;
  if (casadi_f27(arg1, res1, iw, w, 0)) return 1;
  /* #25: {@3, @25} = sample_zhai_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w25;
  if (casadi_f27(arg1, res1, iw, w, 0)) return 1;
  /* #26: {@0, @26} = sample_zhai_5(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w26;
  if (casadi_f27(arg1, res1, iw, w, 0)) return 1;
  /* #27: {@3, @27} = sample_zhai_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w27;
  if (casadi_f27(arg1, res1, iw, w, 0)) return 1;
  /* #28: {@0, @28} = sample_zhai_5(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w28;
  if (casadi_f27(arg1, res1, iw, w, 0)) return 1;
  /* #29: {@3, @29} = sample_zhai_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w29;
  if (casadi_f27(arg1, res1, iw, w, 0)) return 1;
  /* #30: {@0, @30} = sample_zhai_5(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w30;
  if (casadi_f27(arg1, res1, iw, w, 0)) return 1;
  /* #31: {@3, @31} = sample_zhai_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w31;
  if (casadi_f27(arg1, res1, iw, w, 0)) return 1;
  /* #32: {@0, @32} = sample_zhai_5(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w32;
  if (casadi_f27(arg1, res1, iw, w, 0)) return 1;
  /* #33: {@3, @33} = sample_zhai_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w33;
  if (casadi_f27(arg1, res1, iw, w, 0)) return 1;
  /* #34: {@0, @34} = sample_zhai_5(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w34;
  if (casadi_f27(arg1, res1, iw, w, 0)) return 1;
  /* #35: {@3, @35} = sample_zhai_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w35;
  if (casadi_f27(arg1, res1, iw, w, 0)) return 1;
  /* #36: {@0, @36} = sample_zhai_5(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w36;
  if (casadi_f27(arg1, res1, iw, w, 0)) return 1;
  /* #37: {@3, @37} = sample_zhai_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w37;
  if (casadi_f27(arg1, res1, iw, w, 0)) return 1;
  /* #38: {@0, @38} = sample_zhai_5(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w38;
  if (casadi_f27(arg1, res1, iw, w, 0)) return 1;
  /* #39: {@3, @39} = sample_zhai_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w39;
  if (casadi_f27(arg1, res1, iw, w, 0)) return 1;
  /* #40: {@0, @40} = sample_zhai_5(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w40;
  if (casadi_f27(arg1, res1, iw, w, 0)) return 1;
  /* #41: {@3, @41} = sample_zhai_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w41;
  if (casadi_f27(arg1, res1, iw, w, 0)) return 1;
  /* #42: {@0, @42} = sample_zhai_5(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w42;
  if (casadi_f27(arg1, res1, iw, w, 0)) return 1;
  /* #43: {@3, @43} = sample_zhai_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w43;
  if (casadi_f27(arg1, res1, iw, w, 0)) return 1;
  /* #44: {@0, @44} = sample_zhai_5(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w44;
  if (casadi_f27(arg1, res1, iw, w, 0)) return 1;
  /* #45: {@3, @45} = sample_zhai_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w45;
  if (casadi_f27(arg1, res1, iw, w, 0)) return 1;
  /* #46: {@0, @46} = sample_zhai_5(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w46;
  if (casadi_f27(arg1, res1, iw, w, 0)) return 1;
  /* #47: {@3, @47} = sample_zhai_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w47;
  if (casadi_f27(arg1, res1, iw, w, 0)) return 1;
  /* #48: {@0, @48} = sample_zhai_5(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w48;
  if (casadi_f27(arg1, res1, iw, w, 0)) return 1;
  /* #49: {@3, @49} = sample_zhai_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w49;
  if (casadi_f27(arg1, res1, iw, w, 0)) return 1;
  /* #50: {@0, @50} = sample_zhai_5(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w50;
  if (casadi_f27(arg1, res1, iw, w, 0)) return 1;
  /* #51: {@3, @51} = sample_zhai_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w51;
  if (casadi_f27(arg1, res1, iw, w, 0)) return 1;
  /* #52: {@0, @52} = sample_zhai_5(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w52;
  if (casadi_f27(arg1, res1, iw, w, 0)) return 1;
  /* #53: {@3, @53} = sample_zhai_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w53;
  if (casadi_f27(arg1, res1, iw, w, 0)) return 1;
  /* #54: output[0][0] = @3 */
  casadi_copy(w03, 55, res[0]);
  /* #55: output[1][0] = @4 */
  casadi_copy(w04, 89, res[1]);
  /* #56: output[1][1] = @5 */
  if (res[1]) casadi_copy(w05, 89, res[1]+89);
  /* #57: output[1][2] = @6 */
  if (res[1]) casadi_copy(w06, 89, res[1]+178);
  /* #58: output[1][3] = @7 */
  if (res[1]) casadi_copy(w07, 89, res[1]+267);
  /* #59: output[1][4] = @8 */
  if (res[1]) casadi_copy(w08, 89, res[1]+356);
  /* #60: output[1][5] = @9 */
  if (res[1]) casadi_copy(w09, 89, res[1]+445);
  /* #61: output[1][6] = @10 */
  if (res[1]) casadi_copy(w10, 89, res[1]+534);
  /* #62: output[1][7] = @11 */
  if (res[1]) casadi_copy(w11, 89, res[1]+623);
  /* #63: output[1][8] = @12 */
  if (res[1]) casadi_copy(w12, 89, res[1]+712);
  /* #64: output[1][9] = @13 */
  if (res[1]) casadi_copy(w13, 89, res[1]+801);
  /* #65: output[1][10] = @14 */
  if (res[1]) casadi_copy(w14, 89, res[1]+890);
  /* #66: output[1][11] = @15 */
  if (res[1]) casadi_copy(w15, 89, res[1]+979);
  /* #67: output[1][12] = @16 */
  if (res[1]) casadi_copy(w16, 89, res[1]+1068);
  /* #68: output[1][13] = @17 */
  if (res[1]) casadi_copy(w17, 89, res[1]+1157);
  /* #69: output[1][14] = @18 */
  if (res[1]) casadi_copy(w18, 89, res[1]+1246);
  /* #70: output[1][15] = @19 */
  if (res[1]) casadi_copy(w19, 89, res[1]+1335);
  /* #71: output[1][16] = @20 */
  if (res[1]) casadi_copy(w20, 89, res[1]+1424);
  /* #72: output[1][17] = @21 */
  if (res[1]) casadi_copy(w21, 89, res[1]+1513);
  /* #73: output[1][18] = @22 */
  if (res[1]) casadi_copy(w22, 89, res[1]+1602);
  /* #74: output[1][19] = @23 */
  if (res[1]) casadi_copy(w23, 89, res[1]+1691);
  /* #75: output[1][20] = @24 */
  if (res[1]) casadi_copy(w24, 89, res[1]+1780);
  /* #76: output[1][21] = @25 */
  if (res[1]) casadi_copy(w25, 89, res[1]+1869);
  /* #77: output[1][22] = @26 */
  if (res[1]) casadi_copy(w26, 89, res[1]+1958);
  /* #78: output[1][23] = @27 */
  if (res[1]) casadi_copy(w27, 89, res[1]+2047);
  /* #79: output[1][24] = @28 */
  if (res[1]) casadi_copy(w28, 89, res[1]+2136);
  /* #80: output[1][25] = @29 */
  if (res[1]) casadi_copy(w29, 89, res[1]+2225);
  /* #81: output[1][26] = @30 */
  if (res[1]) casadi_copy(w30, 89, res[1]+2314);
  /* #82: output[1][27] = @31 */
  if (res[1]) casadi_copy(w31, 89, res[1]+2403);
  /* #83: output[1][28] = @32 */
  if (res[1]) casadi_copy(w32, 89, res[1]+2492);
  /* #84: output[1][29] = @33 */
  if (res[1]) casadi_copy(w33, 89, res[1]+2581);
  /* #85: output[1][30] = @34 */
  if (res[1]) casadi_copy(w34, 89, res[1]+2670);
  /* #86: output[1][31] = @35 */
  if (res[1]) casadi_copy(w35, 89, res[1]+2759);
  /* #87: output[1][32] = @36 */
  if (res[1]) casadi_copy(w36, 89, res[1]+2848);
  /* #88: output[1][33] = @37 */
  if (res[1]) casadi_copy(w37, 89, res[1]+2937);
  /* #89: output[1][34] = @38 */
  if (res[1]) casadi_copy(w38, 89, res[1]+3026);
  /* #90: output[1][35] = @39 */
  if (res[1]) casadi_copy(w39, 89, res[1]+3115);
  /* #91: output[1][36] = @40 */
  if (res[1]) casadi_copy(w40, 89, res[1]+3204);
  /* #92: output[1][37] = @41 */
  if (res[1]) casadi_copy(w41, 89, res[1]+3293);
  /* #93: output[1][38] = @42 */
  if (res[1]) casadi_copy(w42, 89, res[1]+3382);
  /* #94: output[1][39] = @43 */
  if (res[1]) casadi_copy(w43, 89, res[1]+3471);
  /* #95: output[1][40] = @44 */
  if (res[1]) casadi_copy(w44, 89, res[1]+3560);
  /* #96: output[1][41] = @45 */
  if (res[1]) casadi_copy(w45, 89, res[1]+3649);
  /* #97: output[1][42] = @46 */
  if (res[1]) casadi_copy(w46, 89, res[1]+3738);
  /* #98: output[1][43] = @47 */
  if (res[1]) casadi_copy(w47, 89, res[1]+3827);
  /* #99: output[1][44] = @48 */
  if (res[1]) casadi_copy(w48, 89, res[1]+3916);
  /* #100: output[1][45] = @49 */
  if (res[1]) casadi_copy(w49, 89, res[1]+4005);
  /* #101: output[1][46] = @50 */
  if (res[1]) casadi_copy(w50, 89, res[1]+4094);
  /* #102: output[1][47] = @51 */
  if (res[1]) casadi_copy(w51, 89, res[1]+4183);
  /* #103: output[1][48] = @52 */
  if (res[1]) casadi_copy(w52, 89, res[1]+4272);
  /* #104: output[1][49] = @53 */
  if (res[1]) casadi_copy(w53, 89, res[1]+4361);
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_zhai_5(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f24(arg, res, iw, w, mem);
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
    case 0: return casadi_s4;
    case 1: return casadi_s0;
    case 2: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* chunk_zhai_5_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s4;
    case 1: return casadi_s6;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int chunk_zhai_5_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 41;
  if (sz_res) *sz_res = 15;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 54680;
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_zhai_5_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 41*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 15*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 54680*sizeof(casadi_real);
  return 0;
}

/* steps_zhai_2:(carry[55],dt,parameters[8231])->(carry_next[55]) */
static int casadi_f30(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+25005, w1, *w3=w+25060;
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
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #5: output[0][0] = @0 */
  casadi_copy(w0, 55, res[0]);
  return 0;
}

/* steps_zhai_4:(carry[55],dt,parameters[8231])->(carry_next[55]) */
static int casadi_f31(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+33347, w1, *w3=w+33402;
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
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_zhai_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f30(arg1, res1, iw, w, 0)) return 1;
  /* #6: output[0][0] = @3 */
  casadi_copy(w3, 55, res[0]);
  return 0;
}

/* steps_zhai_9:(carry[55],dt,parameters[8231])->(carry_next[55]) */
static int casadi_f29(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+41689, w1, *w3=w+41744;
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
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_zhai_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f30(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_zhai_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f31(arg1, res1, iw, w, 0)) return 1;
  /* #7: @3 = step_zhai(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #8: output[0][0] = @3 */
  casadi_copy(w3, 55, res[0]);
  return 0;
}

/* sample_zhai_10:(carry[55],dt,parameters[8231])->(carry_next[55],row[89]) */
static int casadi_f32(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *w0=w+50031, w1, *w3=w+50086, *w4=w+50141;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: {@3, @4} = sample_zhai(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  res1[1]=w4;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = steps_zhai_9(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f29(arg1, res1, iw, w, 0)) return 1;
  /* #5: output[0][0] = @0 */
  casadi_copy(w0, 55, res[0]);
  /* #6: output[1][0] = @4 */
  casadi_copy(w4, 89, res[1]);
  return 0;
}

/* chunk_zhai_10:(carry[55],dt,parameters[8231])->(carry_end[55],samples[89x50]) */
static int casadi_f28(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *w00=w+58462, w01, *w03=w+58517, *w04=w+58572, *w05=w+58661, *w06=w+58750, *w07=w+58839, *w08=w+58928, *w09=w+59017, *w10=w+59106, *w11=w+59195;
  casadi_real *w12=w+59284, *w13=w+59373, *w14=w+59462, *w15=w+59551, *w16=w+59640, *w17=w+59729, *w18=w+59818, *w19=w+59907, *w20=w+59996, *w21=w+60085, *w22=w+60174, *w23=w+60263;
  casadi_real *w24=w+60352, *w25=w+60441, *w26=w+60530, *w27=w+60619, *w28=w+60708, *w29=w+60797, *w30=w+60886, *w31=w+60975, *w32=w+61064, *w33=w+61153, *w34=w+61242, *w35=w+61331;
  casadi_real *w36=w+61420, *w37=w+61509, *w38=w+61598, *w39=w+61687, *w40=w+61776, *w41=w+61865, *w42=w+61954, *w43=w+62043, *w44=w+62132, *w45=w+62221, *w46=w+62310, *w47=w+62399;
  casadi_real *w48=w+62488, *w49=w+62577, *w50=w+62666, *w51=w+62755, *w52=w+62844, *w53=w+62933;
  const casadi_real **arg1=arg+3, *wr00, *wr02;
  /* #0: @0 = input[0][0] */
  wr00 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w01 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr02 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: {@3, @4} = sample_zhai(@0, @1, @2) */
  arg1[0]=wr00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w04;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = steps_zhai_9(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  if (casadi_f29(arg1, res1, iw, w, 0)) return 1;
  /* #5: {@3, @5} = sample_zhai_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w05;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #6: {@0, @6} = sample_zhai_10(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w06;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #7: {@3, @7} = sample_zhai_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w07;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #8: {@0, @8} = sample_zhai_10(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w08;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #9: {@3, @9} = sample_zhai_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w09;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #10: {@0, @10} = sample_zhai_10(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w10;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #11: {@3, @11} = sample_zhai_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w11;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #12: {@0, @12} = sample_zhai_10(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w12;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #13: {@3, @13} = sample_zhai_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w13;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #14: {@0, @14} = sample_zhai_10(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w14;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #15: {@3, @15} = sample_zhai_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w15;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #16: {@0, @16} = sample_zhai_10(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w16;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #17: {@3, @17} = sample_zhai_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w17;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #18: {@0, @18} = sample_zhai_10(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w18;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #19: {@3, @19} = sample_zhai_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w19;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #20: {@0, @20} = sample_zhai_10(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w20;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #21: {@3, @21} = sample_zhai_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w21;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #22: {@0, @22} = sample_zhai_10(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w22;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #23: {@3, @23} = sample_zhai_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w23;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #24: {@0, @24} = sample_zhai_10(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w24;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #25: {@3, @25} = sample_zhai_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w25;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #26: {@0, @26} = sample_zhai_10(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w26;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #27: {@3, @27} = sample_zhai_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w27;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #28: {@0, @28} = sample_zhai_10(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w28;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #29: {@3, @29} = sample_zhai_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w29;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #30: {@0, @30} = sample_zhai_10(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w30;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #31: {@3, @31} = sample_zhai_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w31;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #32: {@0, @32} = sample_zhai_10(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w32;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #33: {@3, @33} = sample_zhai_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w33;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #34: {@0, @34} = sample_zhai_10(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w34;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #35: {@3, @35} = sample_zhai_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w35;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #36: {@0, @36} = sample_zhai_10(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w36;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #37: {@3, @37} = sample_zhai_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w37;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #38: {@0, @38} = sample_zhai_10(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w38;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #39: {@3, @39} = sample_zhai_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w39;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #40: {@0, @40} = sample_zhai_10(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w40;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #41: {@3, @41} = sample_zhai_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w41;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #42: {@0, @42} = sample_zhai_10(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w42;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #43: {@3, @43} = sample_zhai_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w43;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #44: {@0, @44} = sample_zhai_10(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w44;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #45: {@3, @45} = sample_zhai_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w45;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #46: {@0, @46} = sample_zhai_10(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w46;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #47: {@3, @47} = sample_zhai_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w47;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #48: {@0, @48} = sample_zhai_10(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w48;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #49: {@3, @49} = sample_zhai_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w49;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #50: {@0, @50} = sample_zhai_10(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w50;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #51: {@3, @51} = sample_zhai_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w51;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #52: {@0, @52} = sample_zhai_10(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w52;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #53: {@3, @53} = sample_zhai_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w53;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #54: output[0][0] = @3 */
  casadi_copy(w03, 55, res[0]);
  /* #55: output[1][0] = @4 */
  casadi_copy(w04, 89, res[1]);
  /* #56: output[1][1] = @5 */
  if (res[1]) casadi_copy(w05, 89, res[1]+89);
  /* #57: output[1][2] = @6 */
  if (res[1]) casadi_copy(w06, 89, res[1]+178);
  /* #58: output[1][3] = @7 */
  if (res[1]) casadi_copy(w07, 89, res[1]+267);
  /* #59: output[1][4] = @8 */
  if (res[1]) casadi_copy(w08, 89, res[1]+356);
  /* #60: output[1][5] = @9 */
  if (res[1]) casadi_copy(w09, 89, res[1]+445);
  /* #61: output[1][6] = @10 */
  if (res[1]) casadi_copy(w10, 89, res[1]+534);
  /* #62: output[1][7] = @11 */
  if (res[1]) casadi_copy(w11, 89, res[1]+623);
  /* #63: output[1][8] = @12 */
  if (res[1]) casadi_copy(w12, 89, res[1]+712);
  /* #64: output[1][9] = @13 */
  if (res[1]) casadi_copy(w13, 89, res[1]+801);
  /* #65: output[1][10] = @14 */
  if (res[1]) casadi_copy(w14, 89, res[1]+890);
  /* #66: output[1][11] = @15 */
  if (res[1]) casadi_copy(w15, 89, res[1]+979);
  /* #67: output[1][12] = @16 */
  if (res[1]) casadi_copy(w16, 89, res[1]+1068);
  /* #68: output[1][13] = @17 */
  if (res[1]) casadi_copy(w17, 89, res[1]+1157);
  /* #69: output[1][14] = @18 */
  if (res[1]) casadi_copy(w18, 89, res[1]+1246);
  /* #70: output[1][15] = @19 */
  if (res[1]) casadi_copy(w19, 89, res[1]+1335);
  /* #71: output[1][16] = @20 */
  if (res[1]) casadi_copy(w20, 89, res[1]+1424);
  /* #72: output[1][17] = @21 */
  if (res[1]) casadi_copy(w21, 89, res[1]+1513);
  /* #73: output[1][18] = @22 */
  if (res[1]) casadi_copy(w22, 89, res[1]+1602);
  /* #74: output[1][19] = @23 */
  if (res[1]) casadi_copy(w23, 89, res[1]+1691);
  /* #75: output[1][20] = @24 */
  if (res[1]) casadi_copy(w24, 89, res[1]+1780);
  /* #76: output[1][21] = @25 */
  if (res[1]) casadi_copy(w25, 89, res[1]+1869);
  /* #77: output[1][22] = @26 */
  if (res[1]) casadi_copy(w26, 89, res[1]+1958);
  /* #78: output[1][23] = @27 */
  if (res[1]) casadi_copy(w27, 89, res[1]+2047);
  /* #79: output[1][24] = @28 */
  if (res[1]) casadi_copy(w28, 89, res[1]+2136);
  /* #80: output[1][25] = @29 */
  if (res[1]) casadi_copy(w29, 89, res[1]+2225);
  /* #81: output[1][26] = @30 */
  if (res[1]) casadi_copy(w30, 89, res[1]+2314);
  /* #82: output[1][27] = @31 */
  if (res[1]) casadi_copy(w31, 89, res[1]+2403);
  /* #83: output[1][28] = @32 */
  if (res[1]) casadi_copy(w32, 89, res[1]+2492);
  /* #84: output[1][29] = @33 */
  if (res[1]) casadi_copy(w33, 89, res[1]+2581);
  /* #85: output[1][30] = @34 */
  if (res[1]) casadi_copy(w34, 89, res[1]+2670);
  /* #86: output[1][31] = @35 */
  if (res[1]) casadi_copy(w35, 89, res[1]+2759);
  /* #87: output[1][32] = @36 */
  if (res[1]) casadi_copy(w36, 89, res[1]+2848);
  /* #88: output[1][33] = @37 */
  if (res[1]) casadi_copy(w37, 89, res[1]+2937);
  /* #89: output[1][34] = @38 */
  if (res[1]) casadi_copy(w38, 89, res[1]+3026);
  /* #90: output[1][35] = @39 */
  if (res[1]) casadi_copy(w39, 89, res[1]+3115);
  /* #91: output[1][36] = @40 */
  if (res[1]) casadi_copy(w40, 89, res[1]+3204);
  /* #92: output[1][37] = @41 */
  if (res[1]) casadi_copy(w41, 89, res[1]+3293);
  /* #93: output[1][38] = @42 */
  if (res[1]) casadi_copy(w42, 89, res[1]+3382);
  /* #94: output[1][39] = @43 */
  if (res[1]) casadi_copy(w43, 89, res[1]+3471);
  /* #95: output[1][40] = @44 */
  if (res[1]) casadi_copy(w44, 89, res[1]+3560);
  /* #96: output[1][41] = @45 */
  if (res[1]) casadi_copy(w45, 89, res[1]+3649);
  /* #97: output[1][42] = @46 */
  if (res[1]) casadi_copy(w46, 89, res[1]+3738);
  /* #98: output[1][43] = @47 */
  if (res[1]) casadi_copy(w47, 89, res[1]+3827);
  /* #99: output[1][44] = @48 */
  if (res[1]) casadi_copy(w48, 89, res[1]+3916);
  /* #100: output[1][45] = @49 */
  if (res[1]) casadi_copy(w49, 89, res[1]+4005);
  /* #101: output[1][46] = @50 */
  if (res[1]) casadi_copy(w50, 89, res[1]+4094);
  /* #102: output[1][47] = @51 */
  if (res[1]) casadi_copy(w51, 89, res[1]+4183);
  /* #103: output[1][48] = @52 */
  if (res[1]) casadi_copy(w52, 89, res[1]+4272);
  /* #104: output[1][49] = @53 */
  if (res[1]) casadi_copy(w53, 89, res[1]+4361);
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_zhai_10(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f28(arg, res, iw, w, mem);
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
    case 0: return casadi_s4;
    case 1: return casadi_s0;
    case 2: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* chunk_zhai_10_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s4;
    case 1: return casadi_s6;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int chunk_zhai_10_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 44;
  if (sz_res) *sz_res = 15;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 63022;
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_zhai_10_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 44*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 15*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 63022*sizeof(casadi_real);
  return 0;
}

/* steps_zhai_2:(carry[55],dt,parameters[8231])->(carry_next[55]) */
static int casadi_f35(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+25005, w1, *w3=w+25060;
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
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #5: output[0][0] = @0 */
  casadi_copy(w0, 55, res[0]);
  return 0;
}

/* steps_zhai_4:(carry[55],dt,parameters[8231])->(carry_next[55]) */
static int casadi_f36(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+33347, w1, *w3=w+33402;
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
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_zhai_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f35(arg1, res1, iw, w, 0)) return 1;
  /* #6: output[0][0] = @3 */
  casadi_copy(w3, 55, res[0]);
  return 0;
}

/* steps_zhai_8:(carry[55],dt,parameters[8231])->(carry_next[55]) */
static int casadi_f37(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+41689, w1, *w3=w+41744;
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
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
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
  casadi_copy(w0, 55, res[0]);
  return 0;
}

/* steps_zhai_19:(carry[55],dt,parameters[8231])->(carry_next[55]) */
static int casadi_f34(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+50031, w1, *w3=w+50086;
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
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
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
  /* #8: @0 = steps_zhai_2(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f35(arg1, res1, iw, w, 0)) return 1;
  /* #9: @3 = step_zhai(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #10: output[0][0] = @3 */
  casadi_copy(w3, 55, res[0]);
  return 0;
}

/* sample_zhai_20:(carry[55],dt,parameters[8231])->(carry_next[55],row[89]) */
static int casadi_f38(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *w0=w+58373, w1, *w3=w+58428, *w4=w+58483;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: {@3, @4} = sample_zhai(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  res1[1]=w4;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = steps_zhai_19(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f34(arg1, res1, iw, w, 0)) return 1;
  /* #5: output[0][0] = @0 */
  casadi_copy(w0, 55, res[0]);
  /* #6: output[1][0] = @4 */
  casadi_copy(w4, 89, res[1]);
  return 0;
}

/* chunk_zhai_20:(carry[55],dt,parameters[8231])->(carry_end[55],samples[89x50]) */
static int casadi_f33(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *w00=w+66804, w01, *w03=w+66859, *w04=w+66914, *w05=w+67003, *w06=w+67092, *w07=w+67181, *w08=w+67270, *w09=w+67359, *w10=w+67448, *w11=w+67537;
  casadi_real *w12=w+67626, *w13=w+67715, *w14=w+67804, *w15=w+67893, *w16=w+67982, *w17=w+68071, *w18=w+68160, *w19=w+68249, *w20=w+68338, *w21=w+68427, *w22=w+68516, *w23=w+68605;
  casadi_real *w24=w+68694, *w25=w+68783, *w26=w+68872, *w27=w+68961, *w28=w+69050, *w29=w+69139, *w30=w+69228, *w31=w+69317, *w32=w+69406, *w33=w+69495, *w34=w+69584, *w35=w+69673;
  casadi_real *w36=w+69762, *w37=w+69851, *w38=w+69940, *w39=w+70029, *w40=w+70118, *w41=w+70207, *w42=w+70296, *w43=w+70385, *w44=w+70474, *w45=w+70563, *w46=w+70652, *w47=w+70741;
  casadi_real *w48=w+70830, *w49=w+70919, *w50=w+71008, *w51=w+71097, *w52=w+71186, *w53=w+71275;
  const casadi_real **arg1=arg+3, *wr00, *wr02;
  /* #0: @0 = input[0][0] */
  wr00 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w01 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr02 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: {@3, @4} = sample_zhai(@0, @1, @2) */
  arg1[0]=wr00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w04;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = steps_zhai_19(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  if (casadi_f34(arg1, res1, iw, w, 0)) return 1;
  /* #5: {@3, @5} = sample_zhai_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w05;
  if (casadi_f38(arg1, res1, iw, w, 0)) return 1;
  /* #6: {@0, @6} = sample_zhai_20(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w06;
  if (casadi_f38(arg1, res1, iw, w, 0)) return 1;
  /* #7: {@3, @7} = sample_zhai_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w07;
  if (casadi_f38(arg1, res1, iw, w, 0)) return 1;
  /* #8: {@0, @8} = sample_zhai_20(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w08;
  if (casadi_f38(arg1, res1, iw, w, 0)) return 1;
  /* #9: {@3, @9} = sample_zhai_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w09;
  if (casadi_f38(arg1, res1, iw, w, 0)) return 1;
  /* #10: {@0, @10} = sample_zhai_20(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w10;
  if (casadi_f38(arg1, res1, iw, w, 0)) return 1;
  /* #11: {@3, @11} = sample_zhai_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w11;
  if (casadi_f38(arg1, res1, iw, w, 0)) return 1;
  /* #12: {@0, @12} = sample_zhai_20(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w12;
  if (casadi_f38(arg1, res1, iw, w, 0)) return 1;
  /* #13: {@3, @13} = sample_zhai_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w13;
  if (casadi_f38(arg1, res1, iw, w, 0)) return 1;
  /* #14: {@0, @14} = sample_zhai_20(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w14;
  if (casadi_f38(arg1, res1, iw, w, 0)) return 1;
  /* #15: {@3, @15} = sample_zhai_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w15;
  if (casadi_f38(arg1, res1, iw, w, 0)) return 1;
  /* #16: {@0, @16} = sample_zhai_20(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w16;
  if (casadi_f38(arg1, res1, iw, w, 0)) return 1;
  /* #17: {@3, @17} = sample_zhai_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w17;
  if (casadi_f38(arg1, res1, iw, w, 0)) return 1;
  /* #18: {@0, @18} = sample_zhai_20(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w18;
  if (casadi_f38(arg1, res1, iw, w, 0)) return 1;
  /* #19: {@3, @19} = sample_zhai_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w19;
  if (casadi_f38(arg1, res1, iw, w, 0)) return 1;
  /* #20: {@0, @20} = sample_zhai_20(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w20;
  if (casadi_f38(arg1, res1, iw, w, 0)) return 1;
  /* #21: {@3, @21} = sample_zhai_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w21;
  if (casadi_f38(arg1, res1, iw, w, 0)) return 1;
  /* #22: {@0, @22} = sample_zhai_20(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w22;
  if (casadi_f38(arg1, res1, iw, w, 0)) return 1;
  /* #23: {@3, @23} = sample_zhai_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w23;
  if (casadi_f38(arg1, res1, iw, w, 0)) return 1;
  /* #24: {@0, @24} = sample_zhai_20(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w24;
  if (casadi_f38(arg1, res1, iw, w, 0)) return 1;
  /* #25: {@3, @25} = sample_zhai_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w25;
  if (casadi_f38(arg1, res1, iw, w, 0)) return 1;
  /* #26: {@0, @26} = sample_zhai_20(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w26;
  if (casadi_f38(arg1, res1, iw, w, 0)) return 1;
  /* #27: {@3, @27} = sample_zhai_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w27;
  if (casadi_f38(arg1, res1, iw, w, 0)) return 1;
  /* #28: {@0, @28} = sample_zhai_20(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w28;
  if (casadi_f38(arg1, res1, iw, w, 0)) return 1;
  /* #29: {@3, @29} = sample_zhai_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w29;
  if (casadi_f38(arg1, res1, iw, w, 0)) return 1;
  /* #30: {@0, @30} = sample_zhai_20(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w30;
  if (casadi_f38(arg1, res1, iw, w, 0)) return 1;
  /* #31: {@3, @31} = sample_zhai_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w31;
  if (casadi_f38(arg1, res1, iw, w, 0)) return 1;
  /* #32: {@0, @32} = sample_zhai_20(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w32;
  if (casadi_f38(arg1, res1, iw, w, 0)) return 1;
  /* #33: {@3, @33} = sample_zhai_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w33;
  if (casadi_f38(arg1, res1, iw, w, 0)) return 1;
  /* #34: {@0, @34} = sample_zhai_20(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w34;
  if (casadi_f38(arg1, res1, iw, w, 0)) return 1;
  /* #35: {@3, @35} = sample_zhai_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w35;
  if (casadi_f38(arg1, res1, iw, w, 0)) return 1;
  /* #36: {@0, @36} = sample_zhai_20(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w36;
  if (casadi_f38(arg1, res1, iw, w, 0)) return 1;
  /* #37: {@3, @37} = sample_zhai_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w37;
  if (casadi_f38(arg1, res1, iw, w, 0)) return 1;
  /* #38: {@0, @38} = sample_zhai_20(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w38;
  if (casadi_f38(arg1, res1, iw, w, 0)) return 1;
  /* #39: {@3, @39} = sample_zhai_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w39;
  if (casadi_f38(arg1, res1, iw, w, 0)) return 1;
  /* #40: {@0, @40} = sample_zhai_20(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w40;
  if (casadi_f38(arg1, res1, iw, w, 0)) return 1;
  /* #41: {@3, @41} = sample_zhai_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w41;
  if (casadi_f38(arg1, res1, iw, w, 0)) return 1;
  /* #42: {@0, @42} = sample_zhai_20(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w42;
  if (casadi_f38(arg1, res1, iw, w, 0)) return 1;
  /* #43: {@3, @43} = sample_zhai_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w43;
  if (casadi_f38(arg1, res1, iw, w, 0)) return 1;
  /* #44: {@0, @44} = sample_zhai_20(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w44;
  if (casadi_f38(arg1, res1, iw, w, 0)) return 1;
  /* #45: {@3, @45} = sample_zhai_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w45;
  if (casadi_f38(arg1, res1, iw, w, 0)) return 1;
  /* #46: {@0, @46} = sample_zhai_20(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w46;
  if (casadi_f38(arg1, res1, iw, w, 0)) return 1;
  /* #47: {@3, @47} = sample_zhai_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w47;
  if (casadi_f38(arg1, res1, iw, w, 0)) return 1;
  /* #48: {@0, @48} = sample_zhai_20(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w48;
  if (casadi_f38(arg1, res1, iw, w, 0)) return 1;
  /* #49: {@3, @49} = sample_zhai_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w49;
  if (casadi_f38(arg1, res1, iw, w, 0)) return 1;
  /* #50: {@0, @50} = sample_zhai_20(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w50;
  if (casadi_f38(arg1, res1, iw, w, 0)) return 1;
  /* #51: {@3, @51} = sample_zhai_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w51;
  if (casadi_f38(arg1, res1, iw, w, 0)) return 1;
  /* #52: {@0, @52} = sample_zhai_20(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w52;
  if (casadi_f38(arg1, res1, iw, w, 0)) return 1;
  /* #53: {@3, @53} = sample_zhai_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w53;
  if (casadi_f38(arg1, res1, iw, w, 0)) return 1;
  /* #54: output[0][0] = @3 */
  casadi_copy(w03, 55, res[0]);
  /* #55: output[1][0] = @4 */
  casadi_copy(w04, 89, res[1]);
  /* #56: output[1][1] = @5 */
  if (res[1]) casadi_copy(w05, 89, res[1]+89);
  /* #57: output[1][2] = @6 */
  if (res[1]) casadi_copy(w06, 89, res[1]+178);
  /* #58: output[1][3] = @7 */
  if (res[1]) casadi_copy(w07, 89, res[1]+267);
  /* #59: output[1][4] = @8 */
  if (res[1]) casadi_copy(w08, 89, res[1]+356);
  /* #60: output[1][5] = @9 */
  if (res[1]) casadi_copy(w09, 89, res[1]+445);
  /* #61: output[1][6] = @10 */
  if (res[1]) casadi_copy(w10, 89, res[1]+534);
  /* #62: output[1][7] = @11 */
  if (res[1]) casadi_copy(w11, 89, res[1]+623);
  /* #63: output[1][8] = @12 */
  if (res[1]) casadi_copy(w12, 89, res[1]+712);
  /* #64: output[1][9] = @13 */
  if (res[1]) casadi_copy(w13, 89, res[1]+801);
  /* #65: output[1][10] = @14 */
  if (res[1]) casadi_copy(w14, 89, res[1]+890);
  /* #66: output[1][11] = @15 */
  if (res[1]) casadi_copy(w15, 89, res[1]+979);
  /* #67: output[1][12] = @16 */
  if (res[1]) casadi_copy(w16, 89, res[1]+1068);
  /* #68: output[1][13] = @17 */
  if (res[1]) casadi_copy(w17, 89, res[1]+1157);
  /* #69: output[1][14] = @18 */
  if (res[1]) casadi_copy(w18, 89, res[1]+1246);
  /* #70: output[1][15] = @19 */
  if (res[1]) casadi_copy(w19, 89, res[1]+1335);
  /* #71: output[1][16] = @20 */
  if (res[1]) casadi_copy(w20, 89, res[1]+1424);
  /* #72: output[1][17] = @21 */
  if (res[1]) casadi_copy(w21, 89, res[1]+1513);
  /* #73: output[1][18] = @22 */
  if (res[1]) casadi_copy(w22, 89, res[1]+1602);
  /* #74: output[1][19] = @23 */
  if (res[1]) casadi_copy(w23, 89, res[1]+1691);
  /* #75: output[1][20] = @24 */
  if (res[1]) casadi_copy(w24, 89, res[1]+1780);
  /* #76: output[1][21] = @25 */
  if (res[1]) casadi_copy(w25, 89, res[1]+1869);
  /* #77: output[1][22] = @26 */
  if (res[1]) casadi_copy(w26, 89, res[1]+1958);
  /* #78: output[1][23] = @27 */
  if (res[1]) casadi_copy(w27, 89, res[1]+2047);
  /* #79: output[1][24] = @28 */
  if (res[1]) casadi_copy(w28, 89, res[1]+2136);
  /* #80: output[1][25] = @29 */
  if (res[1]) casadi_copy(w29, 89, res[1]+2225);
  /* #81: output[1][26] = @30 */
  if (res[1]) casadi_copy(w30, 89, res[1]+2314);
  /* #82: output[1][27] = @31 */
  if (res[1]) casadi_copy(w31, 89, res[1]+2403);
  /* #83: output[1][28] = @32 */
  if (res[1]) casadi_copy(w32, 89, res[1]+2492);
  /* #84: output[1][29] = @33 */
  if (res[1]) casadi_copy(w33, 89, res[1]+2581);
  /* #85: output[1][30] = @34 */
  if (res[1]) casadi_copy(w34, 89, res[1]+2670);
  /* #86: output[1][31] = @35 */
  if (res[1]) casadi_copy(w35, 89, res[1]+2759);
  /* #87: output[1][32] = @36 */
  if (res[1]) casadi_copy(w36, 89, res[1]+2848);
  /* #88: output[1][33] = @37 */
  if (res[1]) casadi_copy(w37, 89, res[1]+2937);
  /* #89: output[1][34] = @38 */
  if (res[1]) casadi_copy(w38, 89, res[1]+3026);
  /* #90: output[1][35] = @39 */
  if (res[1]) casadi_copy(w39, 89, res[1]+3115);
  /* #91: output[1][36] = @40 */
  if (res[1]) casadi_copy(w40, 89, res[1]+3204);
  /* #92: output[1][37] = @41 */
  if (res[1]) casadi_copy(w41, 89, res[1]+3293);
  /* #93: output[1][38] = @42 */
  if (res[1]) casadi_copy(w42, 89, res[1]+3382);
  /* #94: output[1][39] = @43 */
  if (res[1]) casadi_copy(w43, 89, res[1]+3471);
  /* #95: output[1][40] = @44 */
  if (res[1]) casadi_copy(w44, 89, res[1]+3560);
  /* #96: output[1][41] = @45 */
  if (res[1]) casadi_copy(w45, 89, res[1]+3649);
  /* #97: output[1][42] = @46 */
  if (res[1]) casadi_copy(w46, 89, res[1]+3738);
  /* #98: output[1][43] = @47 */
  if (res[1]) casadi_copy(w47, 89, res[1]+3827);
  /* #99: output[1][44] = @48 */
  if (res[1]) casadi_copy(w48, 89, res[1]+3916);
  /* #100: output[1][45] = @49 */
  if (res[1]) casadi_copy(w49, 89, res[1]+4005);
  /* #101: output[1][46] = @50 */
  if (res[1]) casadi_copy(w50, 89, res[1]+4094);
  /* #102: output[1][47] = @51 */
  if (res[1]) casadi_copy(w51, 89, res[1]+4183);
  /* #103: output[1][48] = @52 */
  if (res[1]) casadi_copy(w52, 89, res[1]+4272);
  /* #104: output[1][49] = @53 */
  if (res[1]) casadi_copy(w53, 89, res[1]+4361);
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_zhai_20(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f33(arg, res, iw, w, mem);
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
    case 0: return casadi_s4;
    case 1: return casadi_s0;
    case 2: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* chunk_zhai_20_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s4;
    case 1: return casadi_s6;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int chunk_zhai_20_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 47;
  if (sz_res) *sz_res = 15;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 71364;
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_zhai_20_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 47*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 15*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 71364*sizeof(casadi_real);
  return 0;
}

/* steps_zhai_2:(carry[55],dt,parameters[8231])->(carry_next[55]) */
static int casadi_f41(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+25005, w1, *w3=w+25060;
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
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #5: output[0][0] = @0 */
  casadi_copy(w0, 55, res[0]);
  return 0;
}

/* steps_zhai_4:(carry[55],dt,parameters[8231])->(carry_next[55]) */
static int casadi_f42(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+33347, w1, *w3=w+33402;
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
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_zhai_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f41(arg1, res1, iw, w, 0)) return 1;
  /* #6: output[0][0] = @3 */
  casadi_copy(w3, 55, res[0]);
  return 0;
}

/* steps_zhai_8:(carry[55],dt,parameters[8231])->(carry_next[55]) */
static int casadi_f43(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+41689, w1, *w3=w+41744;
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
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_zhai_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f41(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_zhai_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f42(arg1, res1, iw, w, 0)) return 1;
  /* #7: output[0][0] = @0 */
  casadi_copy(w0, 55, res[0]);
  return 0;
}

/* steps_zhai_16:(carry[55],dt,parameters[8231])->(carry_next[55]) */
static int casadi_f44(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+50031, w1, *w3=w+50086;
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
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_zhai_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f41(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_zhai_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f42(arg1, res1, iw, w, 0)) return 1;
  /* #7: @3 = steps_zhai_8(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f43(arg1, res1, iw, w, 0)) return 1;
  /* #8: output[0][0] = @3 */
  casadi_copy(w3, 55, res[0]);
  return 0;
}

/* steps_zhai_49:(carry[55],dt,parameters[8231])->(carry_next[55]) */
static int casadi_f40(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+58373, w1, *w3=w+58428;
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
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_zhai_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f41(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_zhai_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f42(arg1, res1, iw, w, 0)) return 1;
  /* #7: @3 = steps_zhai_8(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f43(arg1, res1, iw, w, 0)) return 1;
  /* #8: @0 = steps_zhai_16(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f44(arg1, res1, iw, w, 0)) return 1;
  /* #9: @3 = steps_zhai_16(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f44(arg1, res1, iw, w, 0)) return 1;
  /* #10: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #11: output[0][0] = @0 */
  casadi_copy(w0, 55, res[0]);
  return 0;
}

/* sample_zhai_50:(carry[55],dt,parameters[8231])->(carry_next[55],row[89]) */
static int casadi_f45(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *w0=w+66715, w1, *w3=w+66770, *w4=w+66825;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: {@3, @4} = sample_zhai(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  res1[1]=w4;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = steps_zhai_49(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f40(arg1, res1, iw, w, 0)) return 1;
  /* #5: output[0][0] = @0 */
  casadi_copy(w0, 55, res[0]);
  /* #6: output[1][0] = @4 */
  casadi_copy(w4, 89, res[1]);
  return 0;
}

/* chunk_zhai_50:(carry[55],dt,parameters[8231])->(carry_end[55],samples[89x50]) */
static int casadi_f39(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *w00=w+75146, w01, *w03=w+75201, *w04=w+75256, *w05=w+75345, *w06=w+75434, *w07=w+75523, *w08=w+75612, *w09=w+75701, *w10=w+75790, *w11=w+75879;
  casadi_real *w12=w+75968, *w13=w+76057, *w14=w+76146, *w15=w+76235, *w16=w+76324, *w17=w+76413, *w18=w+76502, *w19=w+76591, *w20=w+76680, *w21=w+76769, *w22=w+76858, *w23=w+76947;
  casadi_real *w24=w+77036, *w25=w+77125, *w26=w+77214, *w27=w+77303, *w28=w+77392, *w29=w+77481, *w30=w+77570, *w31=w+77659, *w32=w+77748, *w33=w+77837, *w34=w+77926, *w35=w+78015;
  casadi_real *w36=w+78104, *w37=w+78193, *w38=w+78282, *w39=w+78371, *w40=w+78460, *w41=w+78549, *w42=w+78638, *w43=w+78727, *w44=w+78816, *w45=w+78905, *w46=w+78994, *w47=w+79083;
  casadi_real *w48=w+79172, *w49=w+79261, *w50=w+79350, *w51=w+79439, *w52=w+79528, *w53=w+79617;
  const casadi_real **arg1=arg+3, *wr00, *wr02;
  /* #0: @0 = input[0][0] */
  wr00 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w01 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr02 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: {@3, @4} = sample_zhai(@0, @1, @2) */
  arg1[0]=wr00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w04;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = steps_zhai_49(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  if (casadi_f40(arg1, res1, iw, w, 0)) return 1;
  /* #5: {@3, @5} = sample_zhai_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w05;
  if (casadi_f45(arg1, res1, iw, w, 0)) return 1;
  /* #6: {@0, @6} = sample_zhai_50(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w06;
  if (casadi_f45(arg1, res1, iw, w, 0)) return 1;
  /* #7: {@3, @7} = sample_zhai_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w07;
  if (casadi_f45(arg1, res1, iw, w, 0)) return 1;
  /* #8: {@0, @8} = sample_zhai_50(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w08;
  if (casadi_f45(arg1, res1, iw, w, 0)) return 1;
  /* #9: {@3, @9} = sample_zhai_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w09;
  if (casadi_f45(arg1, res1, iw, w, 0)) return 1;
  /* #10: {@0, @10} = sample_zhai_50(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w10;
  if (casadi_f45(arg1, res1, iw, w, 0)) return 1;
  /* #11: {@3, @11} = sample_zhai_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w11;
  if (casadi_f45(arg1, res1, iw, w, 0)) return 1;
  /* #12: {@0, @12} = sample_zhai_50(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w12;
  if (casadi_f45(arg1, res1, iw, w, 0)) return 1;
  /* #13: {@3, @13} = sample_zhai_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w13;
  if (casadi_f45(arg1, res1, iw, w, 0)) return 1;
  /* #14: {@0, @14} = sample_zhai_50(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w14;
  if (casadi_f45(arg1, res1, iw, w, 0)) return 1;
  /* #15: {@3, @15} = sample_zhai_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w15;
  if (casadi_f45(arg1, res1, iw, w, 0)) return 1;
  /* #16: {@0, @16} = sample_zhai_50(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w16;
  if (casadi_f45(arg1, res1, iw, w, 0)) return 1;
  /* #17: {@3, @17} = sample_zhai_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w17;
  if (casadi_f45(arg1, res1, iw, w, 0)) return 1;
  /* #18: {@0, @18} = sample_zhai_50(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w18;
  if (casadi_f45(arg1, res1, iw, w, 0)) return 1;
  /* #19: {@3, @19} = sample_zhai_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w19;
  if (casadi_f45(arg1, res1, iw, w, 0)) return 1;
  /* #20: {@0, @20} = sample_zhai_50(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w20;
  if (casadi_f45(arg1, res1, iw, w, 0)) return 1;
  /* #21: {@3, @21} = sample_zhai_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w21;
  if (casadi_f45(arg1, res1, iw, w, 0)) return 1;
  /* #22: {@0, @22} = sample_zhai_50(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w22;
  if (casadi_f45(arg1, res1, iw, w, 0)) return 1;
  /* #23: {@3, @23} = sample_zhai_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w23;
  if (casadi_f45(arg1, res1, iw, w, 0)) return 1;
  /* #24: {@0, @24} = sample_zhai_50(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w24;
  if (casadi_f45(arg1, res1, iw, w, 0)) return 1;
  /* #25: {@3, @25} = sample_zhai_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w25;
  if (casadi_f45(arg1, res1, iw, w, 0)) return 1;
  /* #26: {@0, @26} = sample_zhai_50(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w26;
  if (casadi_f45(arg1, res1, iw, w, 0)) return 1;
  /* #27: {@3, @27} = sample_zhai_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w27;
  if (casadi_f45(arg1, res1, iw, w, 0)) return 1;
  /* #28: {@0, @28} = sample_zhai_50(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w28;
  if (casadi_f45(arg1, res1, iw, w, 0)) return 1;
  /* #29: {@3, @29} = sample_zhai_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w29;
  if (casadi_f45(arg1, res1, iw, w, 0)) return 1;
  /* #30: {@0, @30} = sample_zhai_50(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w30;
  if (casadi_f45(arg1, res1, iw, w, 0)) return 1;
  /* #31: {@3, @31} = sample_zhai_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w31;
  if (casadi_f45(arg1, res1, iw, w, 0)) return 1;
  /* #32: {@0, @32} = sample_zhai_50(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w32;
  if (casadi_f45(arg1, res1, iw, w, 0)) return 1;
  /* #33: {@3, @33} = sample_zhai_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w33;
  if (casadi_f45(arg1, res1, iw, w, 0)) return 1;
  /* #34: {@0, @34} = sample_zhai_50(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w34;
  if (casadi_f45(arg1, res1, iw, w, 0)) return 1;
  /* #35: {@3, @35} = sample_zhai_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w35;
  if (casadi_f45(arg1, res1, iw, w, 0)) return 1;
  /* #36: {@0, @36} = sample_zhai_50(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w36;
  if (casadi_f45(arg1, res1, iw, w, 0)) return 1;
  /* #37: {@3, @37} = sample_zhai_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w37;
  if (casadi_f45(arg1, res1, iw, w, 0)) return 1;
  /* #38: {@0, @38} = sample_zhai_50(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w38;
  if (casadi_f45(arg1, res1, iw, w, 0)) return 1;
  /* #39: {@3, @39} = sample_zhai_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w39;
  if (casadi_f45(arg1, res1, iw, w, 0)) return 1;
  /* #40: {@0, @40} = sample_zhai_50(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w40;
  if (casadi_f45(arg1, res1, iw, w, 0)) return 1;
  /* #41: {@3, @41} = sample_zhai_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w41;
  if (casadi_f45(arg1, res1, iw, w, 0)) return 1;
  /* #42: {@0, @42} = sample_zhai_50(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w42;
  if (casadi_f45(arg1, res1, iw, w, 0)) return 1;
  /* #43: {@3, @43} = sample_zhai_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w43;
  if (casadi_f45(arg1, res1, iw, w, 0)) return 1;
  /* #44: {@0, @44} = sample_zhai_50(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w44;
  if (casadi_f45(arg1, res1, iw, w, 0)) return 1;
  /* #45: {@3, @45} = sample_zhai_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w45;
  if (casadi_f45(arg1, res1, iw, w, 0)) return 1;
  /* #46: {@0, @46} = sample_zhai_50(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w46;
  if (casadi_f45(arg1, res1, iw, w, 0)) return 1;
  /* #47: {@3, @47} = sample_zhai_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w47;
  if (casadi_f45(arg1, res1, iw, w, 0)) return 1;
  /* #48: {@0, @48} = sample_zhai_50(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w48;
  if (casadi_f45(arg1, res1, iw, w, 0)) return 1;
  /* #49: {@3, @49} = sample_zhai_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w49;
  if (casadi_f45(arg1, res1, iw, w, 0)) return 1;
  /* #50: {@0, @50} = sample_zhai_50(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w50;
  if (casadi_f45(arg1, res1, iw, w, 0)) return 1;
  /* #51: {@3, @51} = sample_zhai_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w51;
  if (casadi_f45(arg1, res1, iw, w, 0)) return 1;
  /* #52: {@0, @52} = sample_zhai_50(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w52;
  if (casadi_f45(arg1, res1, iw, w, 0)) return 1;
  /* #53: {@3, @53} = sample_zhai_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w53;
  if (casadi_f45(arg1, res1, iw, w, 0)) return 1;
  /* #54: output[0][0] = @3 */
  casadi_copy(w03, 55, res[0]);
  /* #55: output[1][0] = @4 */
  casadi_copy(w04, 89, res[1]);
  /* #56: output[1][1] = @5 */
  if (res[1]) casadi_copy(w05, 89, res[1]+89);
  /* #57: output[1][2] = @6 */
  if (res[1]) casadi_copy(w06, 89, res[1]+178);
  /* #58: output[1][3] = @7 */
  if (res[1]) casadi_copy(w07, 89, res[1]+267);
  /* #59: output[1][4] = @8 */
  if (res[1]) casadi_copy(w08, 89, res[1]+356);
  /* #60: output[1][5] = @9 */
  if (res[1]) casadi_copy(w09, 89, res[1]+445);
  /* #61: output[1][6] = @10 */
  if (res[1]) casadi_copy(w10, 89, res[1]+534);
  /* #62: output[1][7] = @11 */
  if (res[1]) casadi_copy(w11, 89, res[1]+623);
  /* #63: output[1][8] = @12 */
  if (res[1]) casadi_copy(w12, 89, res[1]+712);
  /* #64: output[1][9] = @13 */
  if (res[1]) casadi_copy(w13, 89, res[1]+801);
  /* #65: output[1][10] = @14 */
  if (res[1]) casadi_copy(w14, 89, res[1]+890);
  /* #66: output[1][11] = @15 */
  if (res[1]) casadi_copy(w15, 89, res[1]+979);
  /* #67: output[1][12] = @16 */
  if (res[1]) casadi_copy(w16, 89, res[1]+1068);
  /* #68: output[1][13] = @17 */
  if (res[1]) casadi_copy(w17, 89, res[1]+1157);
  /* #69: output[1][14] = @18 */
  if (res[1]) casadi_copy(w18, 89, res[1]+1246);
  /* #70: output[1][15] = @19 */
  if (res[1]) casadi_copy(w19, 89, res[1]+1335);
  /* #71: output[1][16] = @20 */
  if (res[1]) casadi_copy(w20, 89, res[1]+1424);
  /* #72: output[1][17] = @21 */
  if (res[1]) casadi_copy(w21, 89, res[1]+1513);
  /* #73: output[1][18] = @22 */
  if (res[1]) casadi_copy(w22, 89, res[1]+1602);
  /* #74: output[1][19] = @23 */
  if (res[1]) casadi_copy(w23, 89, res[1]+1691);
  /* #75: output[1][20] = @24 */
  if (res[1]) casadi_copy(w24, 89, res[1]+1780);
  /* #76: output[1][21] = @25 */
  if (res[1]) casadi_copy(w25, 89, res[1]+1869);
  /* #77: output[1][22] = @26 */
  if (res[1]) casadi_copy(w26, 89, res[1]+1958);
  /* #78: output[1][23] = @27 */
  if (res[1]) casadi_copy(w27, 89, res[1]+2047);
  /* #79: output[1][24] = @28 */
  if (res[1]) casadi_copy(w28, 89, res[1]+2136);
  /* #80: output[1][25] = @29 */
  if (res[1]) casadi_copy(w29, 89, res[1]+2225);
  /* #81: output[1][26] = @30 */
  if (res[1]) casadi_copy(w30, 89, res[1]+2314);
  /* #82: output[1][27] = @31 */
  if (res[1]) casadi_copy(w31, 89, res[1]+2403);
  /* #83: output[1][28] = @32 */
  if (res[1]) casadi_copy(w32, 89, res[1]+2492);
  /* #84: output[1][29] = @33 */
  if (res[1]) casadi_copy(w33, 89, res[1]+2581);
  /* #85: output[1][30] = @34 */
  if (res[1]) casadi_copy(w34, 89, res[1]+2670);
  /* #86: output[1][31] = @35 */
  if (res[1]) casadi_copy(w35, 89, res[1]+2759);
  /* #87: output[1][32] = @36 */
  if (res[1]) casadi_copy(w36, 89, res[1]+2848);
  /* #88: output[1][33] = @37 */
  if (res[1]) casadi_copy(w37, 89, res[1]+2937);
  /* #89: output[1][34] = @38 */
  if (res[1]) casadi_copy(w38, 89, res[1]+3026);
  /* #90: output[1][35] = @39 */
  if (res[1]) casadi_copy(w39, 89, res[1]+3115);
  /* #91: output[1][36] = @40 */
  if (res[1]) casadi_copy(w40, 89, res[1]+3204);
  /* #92: output[1][37] = @41 */
  if (res[1]) casadi_copy(w41, 89, res[1]+3293);
  /* #93: output[1][38] = @42 */
  if (res[1]) casadi_copy(w42, 89, res[1]+3382);
  /* #94: output[1][39] = @43 */
  if (res[1]) casadi_copy(w43, 89, res[1]+3471);
  /* #95: output[1][40] = @44 */
  if (res[1]) casadi_copy(w44, 89, res[1]+3560);
  /* #96: output[1][41] = @45 */
  if (res[1]) casadi_copy(w45, 89, res[1]+3649);
  /* #97: output[1][42] = @46 */
  if (res[1]) casadi_copy(w46, 89, res[1]+3738);
  /* #98: output[1][43] = @47 */
  if (res[1]) casadi_copy(w47, 89, res[1]+3827);
  /* #99: output[1][44] = @48 */
  if (res[1]) casadi_copy(w48, 89, res[1]+3916);
  /* #100: output[1][45] = @49 */
  if (res[1]) casadi_copy(w49, 89, res[1]+4005);
  /* #101: output[1][46] = @50 */
  if (res[1]) casadi_copy(w50, 89, res[1]+4094);
  /* #102: output[1][47] = @51 */
  if (res[1]) casadi_copy(w51, 89, res[1]+4183);
  /* #103: output[1][48] = @52 */
  if (res[1]) casadi_copy(w52, 89, res[1]+4272);
  /* #104: output[1][49] = @53 */
  if (res[1]) casadi_copy(w53, 89, res[1]+4361);
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_zhai_50(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f39(arg, res, iw, w, mem);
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
    case 0: return casadi_s4;
    case 1: return casadi_s0;
    case 2: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* chunk_zhai_50_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s4;
    case 1: return casadi_s6;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int chunk_zhai_50_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 50;
  if (sz_res) *sz_res = 15;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 79706;
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_zhai_50_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 50*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 15*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 79706*sizeof(casadi_real);
  return 0;
}

/* steps_zhai_2:(carry[55],dt,parameters[8231])->(carry_next[55]) */
static int casadi_f48(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+25005, w1, *w3=w+25060;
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
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #5: output[0][0] = @0 */
  casadi_copy(w0, 55, res[0]);
  return 0;
}

/* steps_zhai_4:(carry[55],dt,parameters[8231])->(carry_next[55]) */
static int casadi_f49(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+33347, w1, *w3=w+33402;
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
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_zhai_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f48(arg1, res1, iw, w, 0)) return 1;
  /* #6: output[0][0] = @3 */
  casadi_copy(w3, 55, res[0]);
  return 0;
}

/* steps_zhai_8:(carry[55],dt,parameters[8231])->(carry_next[55]) */
static int casadi_f50(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+41689, w1, *w3=w+41744;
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
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_zhai_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f48(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_zhai_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f49(arg1, res1, iw, w, 0)) return 1;
  /* #7: output[0][0] = @0 */
  casadi_copy(w0, 55, res[0]);
  return 0;
}

/* steps_zhai_16:(carry[55],dt,parameters[8231])->(carry_next[55]) */
static int casadi_f51(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+50031, w1, *w3=w+50086;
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
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_zhai_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f48(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_zhai_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f49(arg1, res1, iw, w, 0)) return 1;
  /* #7: @3 = steps_zhai_8(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f50(arg1, res1, iw, w, 0)) return 1;
  /* #8: output[0][0] = @3 */
  casadi_copy(w3, 55, res[0]);
  return 0;
}

/* steps_zhai_32:(carry[55],dt,parameters[8231])->(carry_next[55]) */
static int casadi_f52(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+58373, w1, *w3=w+58428;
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
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_zhai_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f48(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_zhai_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f49(arg1, res1, iw, w, 0)) return 1;
  /* #7: @3 = steps_zhai_8(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f50(arg1, res1, iw, w, 0)) return 1;
  /* #8: @0 = steps_zhai_16(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f51(arg1, res1, iw, w, 0)) return 1;
  /* #9: output[0][0] = @0 */
  casadi_copy(w0, 55, res[0]);
  return 0;
}

/* steps_zhai_99:(carry[55],dt,parameters[8231])->(carry_next[55]) */
static int casadi_f47(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+66715, w1, *w3=w+66770;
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
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_zhai_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f48(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_zhai_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f49(arg1, res1, iw, w, 0)) return 1;
  /* #7: @3 = steps_zhai_8(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f50(arg1, res1, iw, w, 0)) return 1;
  /* #8: @0 = steps_zhai_16(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f51(arg1, res1, iw, w, 0)) return 1;
  /* #9: @3 = steps_zhai_32(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f52(arg1, res1, iw, w, 0)) return 1;
  /* #10: @0 = steps_zhai_32(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f52(arg1, res1, iw, w, 0)) return 1;
  /* #11: @3 = steps_zhai_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f48(arg1, res1, iw, w, 0)) return 1;
  /* #12: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #13: output[0][0] = @0 */
  casadi_copy(w0, 55, res[0]);
  return 0;
}

/* sample_zhai_100:(carry[55],dt,parameters[8231])->(carry_next[55],row[89]) */
static int casadi_f53(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *w0=w+75057, w1, *w3=w+75112, *w4=w+75167;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: {@3, @4} = sample_zhai(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  res1[1]=w4;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = steps_zhai_99(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f47(arg1, res1, iw, w, 0)) return 1;
  /* #5: output[0][0] = @0 */
  casadi_copy(w0, 55, res[0]);
  /* #6: output[1][0] = @4 */
  casadi_copy(w4, 89, res[1]);
  return 0;
}

/* chunk_zhai_100:(carry[55],dt,parameters[8231])->(carry_end[55],samples[89x50]) */
static int casadi_f46(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *w00=w+83488, w01, *w03=w+83543, *w04=w+83598, *w05=w+83687, *w06=w+83776, *w07=w+83865, *w08=w+83954, *w09=w+84043, *w10=w+84132, *w11=w+84221;
  casadi_real *w12=w+84310, *w13=w+84399, *w14=w+84488, *w15=w+84577, *w16=w+84666, *w17=w+84755, *w18=w+84844, *w19=w+84933, *w20=w+85022, *w21=w+85111, *w22=w+85200, *w23=w+85289;
  casadi_real *w24=w+85378, *w25=w+85467, *w26=w+85556, *w27=w+85645, *w28=w+85734, *w29=w+85823, *w30=w+85912, *w31=w+86001, *w32=w+86090, *w33=w+86179, *w34=w+86268, *w35=w+86357;
  casadi_real *w36=w+86446, *w37=w+86535, *w38=w+86624, *w39=w+86713, *w40=w+86802, *w41=w+86891, *w42=w+86980, *w43=w+87069, *w44=w+87158, *w45=w+87247, *w46=w+87336, *w47=w+87425;
  casadi_real *w48=w+87514, *w49=w+87603, *w50=w+87692, *w51=w+87781, *w52=w+87870, *w53=w+87959;
  const casadi_real **arg1=arg+3, *wr00, *wr02;
  /* #0: @0 = input[0][0] */
  wr00 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w01 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr02 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: {@3, @4} = sample_zhai(@0, @1, @2) */
  arg1[0]=wr00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w04;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = steps_zhai_99(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  if (casadi_f47(arg1, res1, iw, w, 0)) return 1;
  /* #5: {@3, @5} = sample_zhai_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w05;
  if (casadi_f53(arg1, res1, iw, w, 0)) return 1;
  /* #6: {@0, @6} = sample_zhai_100(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w06;
  if (casadi_f53(arg1, res1, iw, w, 0)) return 1;
  /* #7: {@3, @7} = sample_zhai_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w07;
  if (casadi_f53(arg1, res1, iw, w, 0)) return 1;
  /* #8: {@0, @8} = sample_zhai_100(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w08;
  if (casadi_f53(arg1, res1, iw, w, 0)) return 1;
  /* #9: {@3, @9} = sample_zhai_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w09;
  if (casadi_f53(arg1, res1, iw, w, 0)) return 1;
  /* #10: {@0, @10} = sample_zhai_100(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w10;
  if (casadi_f53(arg1, res1, iw, w, 0)) return 1;
  /* #11: {@3, @11} = sample_zhai_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w11;
  if (casadi_f53(arg1, res1, iw, w, 0)) return 1;
  /* #12: {@0, @12} = sample_zhai_100(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w12;
  if (casadi_f53(arg1, res1, iw, w, 0)) return 1;
  /* #13: {@3, @13} = sample_zhai_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w13;
  if (casadi_f53(arg1, res1, iw, w, 0)) return 1;
  /* #14: {@0, @14} = sample_zhai_100(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w14;
  if (casadi_f53(arg1, res1, iw, w, 0)) return 1;
  /* #15: {@3, @15} = sample_zhai_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w15;
  if (casadi_f53(arg1, res1, iw, w, 0)) return 1;
  /* #16: {@0, @16} = sample_zhai_100(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w16;
  if (casadi_f53(arg1, res1, iw, w, 0)) return 1;
  /* #17: {@3, @17} = sample_zhai_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w17;
  if (casadi_f53(arg1, res1, iw, w, 0)) return 1;
  /* #18: {@0, @18} = sample_zhai_100(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w18;
  if (casadi_f53(arg1, res1, iw, w, 0)) return 1;
  /* #19: {@3, @19} = sample_zhai_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w19;
  if (casadi_f53(arg1, res1, iw, w, 0)) return 1;
  /* #20: {@0, @20} = sample_zhai_100(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w20;
  if (casadi_f53(arg1, res1, iw, w, 0)) return 1;
  /* #21: {@3, @21} = sample_zhai_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w21;
  if (casadi_f53(arg1, res1, iw, w, 0)) return 1;
  /* #22: {@0, @22} = sample_zhai_100(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w22;
  if (casadi_f53(arg1, res1, iw, w, 0)) return 1;
  /* #23: {@3, @23} = sample_zhai_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w23;
  if (casadi_f53(arg1, res1, iw, w, 0)) return 1;
  /* #24: {@0, @24} = sample_zhai_100(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w24;
  if (casadi_f53(arg1, res1, iw, w, 0)) return 1;
  /* #25: {@3, @25} = sample_zhai_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w25;
  if (casadi_f53(arg1, res1, iw, w, 0)) return 1;
  /* #26: {@0, @26} = sample_zhai_100(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w26;
  if (casadi_f53(arg1, res1, iw, w, 0)) return 1;
  /* #27: {@3, @27} = sample_zhai_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w27;
  if (casadi_f53(arg1, res1, iw, w, 0)) return 1;
  /* #28: {@0, @28} = sample_zhai_100(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w28;
  if (casadi_f53(arg1, res1, iw, w, 0)) return 1;
  /* #29: {@3, @29} = sample_zhai_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w29;
  if (casadi_f53(arg1, res1, iw, w, 0)) return 1;
  /* #30: {@0, @30} = sample_zhai_100(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w30;
  if (casadi_f53(arg1, res1, iw, w, 0)) return 1;
  /* #31: {@3, @31} = sample_zhai_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w31;
  if (casadi_f53(arg1, res1, iw, w, 0)) return 1;
  /* #32: {@0, @32} = sample_zhai_100(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w32;
  if (casadi_f53(arg1, res1, iw, w, 0)) return 1;
  /* #33: {@3, @33} = sample_zhai_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w33;
  if (casadi_f53(arg1, res1, iw, w, 0)) return 1;
  /* #34: {@0, @34} = sample_zhai_100(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w34;
  if (casadi_f53(arg1, res1, iw, w, 0)) return 1;
  /* #35: {@3, @35} = sample_zhai_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w35;
  if (casadi_f53(arg1, res1, iw, w, 0)) return 1;
  /* #36: {@0, @36} = sample_zhai_100(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w36;
  if (casadi_f53(arg1, res1, iw, w, 0)) return 1;
  /* #37: {@3, @37} = sample_zhai_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w37;
  if (casadi_f53(arg1, res1, iw, w, 0)) return 1;
  /* #38: {@0, @38} = sample_zhai_100(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w38;
  if (casadi_f53(arg1, res1, iw, w, 0)) return 1;
  /* #39: {@3, @39} = sample_zhai_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w39;
  if (casadi_f53(arg1, res1, iw, w, 0)) return 1;
  /* #40: {@0, @40} = sample_zhai_100(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w40;
  if (casadi_f53(arg1, res1, iw, w, 0)) return 1;
  /* #41: {@3, @41} = sample_zhai_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w41;
  if (casadi_f53(arg1, res1, iw, w, 0)) return 1;
  /* #42: {@0, @42} = sample_zhai_100(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w42;
  if (casadi_f53(arg1, res1, iw, w, 0)) return 1;
  /* #43: {@3, @43} = sample_zhai_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w43;
  if (casadi_f53(arg1, res1, iw, w, 0)) return 1;
  /* #44: {@0, @44} = sample_zhai_100(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w44;
  if (casadi_f53(arg1, res1, iw, w, 0)) return 1;
  /* #45: {@3, @45} = sample_zhai_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w45;
  if (casadi_f53(arg1, res1, iw, w, 0)) return 1;
  /* #46: {@0, @46} = sample_zhai_100(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w46;
  if (casadi_f53(arg1, res1, iw, w, 0)) return 1;
  /* #47: {@3, @47} = sample_zhai_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w47;
  if (casadi_f53(arg1, res1, iw, w, 0)) return 1;
  /* #48: {@0, @48} = sample_zhai_100(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w48;
  if (casadi_f53(arg1, res1, iw, w, 0)) return 1;
  /* #49: {@3, @49} = sample_zhai_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w49;
  if (casadi_f53(arg1, res1, iw, w, 0)) return 1;
  /* #50: {@0, @50} = sample_zhai_100(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w50;
  if (casadi_f53(arg1, res1, iw, w, 0)) return 1;
  /* #51: {@3, @51} = sample_zhai_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w51;
  if (casadi_f53(arg1, res1, iw, w, 0)) return 1;
  /* #52: {@0, @52} = sample_zhai_100(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w52;
  if (casadi_f53(arg1, res1, iw, w, 0)) return 1;
  /* #53: {@3, @53} = sample_zhai_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w53;
  if (casadi_f53(arg1, res1, iw, w, 0)) return 1;
  /* #54: output[0][0] = @3 */
  casadi_copy(w03, 55, res[0]);
  /* #55: output[1][0] = @4 */
  casadi_copy(w04, 89, res[1]);
  /* #56: output[1][1] = @5 */
  if (res[1]) casadi_copy(w05, 89, res[1]+89);
  /* #57: output[1][2] = @6 */
  if (res[1]) casadi_copy(w06, 89, res[1]+178);
  /* #58: output[1][3] = @7 */
  if (res[1]) casadi_copy(w07, 89, res[1]+267);
  /* #59: output[1][4] = @8 */
  if (res[1]) casadi_copy(w08, 89, res[1]+356);
  /* #60: output[1][5] = @9 */
  if (res[1]) casadi_copy(w09, 89, res[1]+445);
  /* #61: output[1][6] = @10 */
  if (res[1]) casadi_copy(w10, 89, res[1]+534);
  /* #62: output[1][7] = @11 */
  if (res[1]) casadi_copy(w11, 89, res[1]+623);
  /* #63: output[1][8] = @12 */
  if (res[1]) casadi_copy(w12, 89, res[1]+712);
  /* #64: output[1][9] = @13 */
  if (res[1]) casadi_copy(w13, 89, res[1]+801);
  /* #65: output[1][10] = @14 */
  if (res[1]) casadi_copy(w14, 89, res[1]+890);
  /* #66: output[1][11] = @15 */
  if (res[1]) casadi_copy(w15, 89, res[1]+979);
  /* #67: output[1][12] = @16 */
  if (res[1]) casadi_copy(w16, 89, res[1]+1068);
  /* #68: output[1][13] = @17 */
  if (res[1]) casadi_copy(w17, 89, res[1]+1157);
  /* #69: output[1][14] = @18 */
  if (res[1]) casadi_copy(w18, 89, res[1]+1246);
  /* #70: output[1][15] = @19 */
  if (res[1]) casadi_copy(w19, 89, res[1]+1335);
  /* #71: output[1][16] = @20 */
  if (res[1]) casadi_copy(w20, 89, res[1]+1424);
  /* #72: output[1][17] = @21 */
  if (res[1]) casadi_copy(w21, 89, res[1]+1513);
  /* #73: output[1][18] = @22 */
  if (res[1]) casadi_copy(w22, 89, res[1]+1602);
  /* #74: output[1][19] = @23 */
  if (res[1]) casadi_copy(w23, 89, res[1]+1691);
  /* #75: output[1][20] = @24 */
  if (res[1]) casadi_copy(w24, 89, res[1]+1780);
  /* #76: output[1][21] = @25 */
  if (res[1]) casadi_copy(w25, 89, res[1]+1869);
  /* #77: output[1][22] = @26 */
  if (res[1]) casadi_copy(w26, 89, res[1]+1958);
  /* #78: output[1][23] = @27 */
  if (res[1]) casadi_copy(w27, 89, res[1]+2047);
  /* #79: output[1][24] = @28 */
  if (res[1]) casadi_copy(w28, 89, res[1]+2136);
  /* #80: output[1][25] = @29 */
  if (res[1]) casadi_copy(w29, 89, res[1]+2225);
  /* #81: output[1][26] = @30 */
  if (res[1]) casadi_copy(w30, 89, res[1]+2314);
  /* #82: output[1][27] = @31 */
  if (res[1]) casadi_copy(w31, 89, res[1]+2403);
  /* #83: output[1][28] = @32 */
  if (res[1]) casadi_copy(w32, 89, res[1]+2492);
  /* #84: output[1][29] = @33 */
  if (res[1]) casadi_copy(w33, 89, res[1]+2581);
  /* #85: output[1][30] = @34 */
  if (res[1]) casadi_copy(w34, 89, res[1]+2670);
  /* #86: output[1][31] = @35 */
  if (res[1]) casadi_copy(w35, 89, res[1]+2759);
  /* #87: output[1][32] = @36 */
  if (res[1]) casadi_copy(w36, 89, res[1]+2848);
  /* #88: output[1][33] = @37 */
  if (res[1]) casadi_copy(w37, 89, res[1]+2937);
  /* #89: output[1][34] = @38 */
  if (res[1]) casadi_copy(w38, 89, res[1]+3026);
  /* #90: output[1][35] = @39 */
  if (res[1]) casadi_copy(w39, 89, res[1]+3115);
  /* #91: output[1][36] = @40 */
  if (res[1]) casadi_copy(w40, 89, res[1]+3204);
  /* #92: output[1][37] = @41 */
  if (res[1]) casadi_copy(w41, 89, res[1]+3293);
  /* #93: output[1][38] = @42 */
  if (res[1]) casadi_copy(w42, 89, res[1]+3382);
  /* #94: output[1][39] = @43 */
  if (res[1]) casadi_copy(w43, 89, res[1]+3471);
  /* #95: output[1][40] = @44 */
  if (res[1]) casadi_copy(w44, 89, res[1]+3560);
  /* #96: output[1][41] = @45 */
  if (res[1]) casadi_copy(w45, 89, res[1]+3649);
  /* #97: output[1][42] = @46 */
  if (res[1]) casadi_copy(w46, 89, res[1]+3738);
  /* #98: output[1][43] = @47 */
  if (res[1]) casadi_copy(w47, 89, res[1]+3827);
  /* #99: output[1][44] = @48 */
  if (res[1]) casadi_copy(w48, 89, res[1]+3916);
  /* #100: output[1][45] = @49 */
  if (res[1]) casadi_copy(w49, 89, res[1]+4005);
  /* #101: output[1][46] = @50 */
  if (res[1]) casadi_copy(w50, 89, res[1]+4094);
  /* #102: output[1][47] = @51 */
  if (res[1]) casadi_copy(w51, 89, res[1]+4183);
  /* #103: output[1][48] = @52 */
  if (res[1]) casadi_copy(w52, 89, res[1]+4272);
  /* #104: output[1][49] = @53 */
  if (res[1]) casadi_copy(w53, 89, res[1]+4361);
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_zhai_100(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f46(arg, res, iw, w, mem);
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
    case 0: return casadi_s4;
    case 1: return casadi_s0;
    case 2: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* chunk_zhai_100_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s4;
    case 1: return casadi_s6;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int chunk_zhai_100_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 53;
  if (sz_res) *sz_res = 15;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 88048;
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_zhai_100_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 53*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 15*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 88048*sizeof(casadi_real);
  return 0;
}

/* steps_zhai_2:(carry[55],dt,parameters[8231])->(carry_next[55]) */
static int casadi_f56(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+25005, w1, *w3=w+25060;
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
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #5: output[0][0] = @0 */
  casadi_copy(w0, 55, res[0]);
  return 0;
}

/* steps_zhai_4:(carry[55],dt,parameters[8231])->(carry_next[55]) */
static int casadi_f57(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+33347, w1, *w3=w+33402;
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
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_zhai_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f56(arg1, res1, iw, w, 0)) return 1;
  /* #6: output[0][0] = @3 */
  casadi_copy(w3, 55, res[0]);
  return 0;
}

/* steps_zhai_8:(carry[55],dt,parameters[8231])->(carry_next[55]) */
static int casadi_f58(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+41689, w1, *w3=w+41744;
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
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_zhai_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f56(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_zhai_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f57(arg1, res1, iw, w, 0)) return 1;
  /* #7: output[0][0] = @0 */
  casadi_copy(w0, 55, res[0]);
  return 0;
}

/* steps_zhai_16:(carry[55],dt,parameters[8231])->(carry_next[55]) */
static int casadi_f59(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+50031, w1, *w3=w+50086;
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
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_zhai_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f56(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_zhai_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f57(arg1, res1, iw, w, 0)) return 1;
  /* #7: @3 = steps_zhai_8(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f58(arg1, res1, iw, w, 0)) return 1;
  /* #8: output[0][0] = @3 */
  casadi_copy(w3, 55, res[0]);
  return 0;
}

/* steps_zhai_32:(carry[55],dt,parameters[8231])->(carry_next[55]) */
static int casadi_f60(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+58373, w1, *w3=w+58428;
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
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_zhai_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f56(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_zhai_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f57(arg1, res1, iw, w, 0)) return 1;
  /* #7: @3 = steps_zhai_8(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f58(arg1, res1, iw, w, 0)) return 1;
  /* #8: @0 = steps_zhai_16(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f59(arg1, res1, iw, w, 0)) return 1;
  /* #9: output[0][0] = @0 */
  casadi_copy(w0, 55, res[0]);
  return 0;
}

/* steps_zhai_64:(carry[55],dt,parameters[8231])->(carry_next[55]) */
static int casadi_f61(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+66715, w1, *w3=w+66770;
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
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_zhai_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f56(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_zhai_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f57(arg1, res1, iw, w, 0)) return 1;
  /* #7: @3 = steps_zhai_8(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f58(arg1, res1, iw, w, 0)) return 1;
  /* #8: @0 = steps_zhai_16(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f59(arg1, res1, iw, w, 0)) return 1;
  /* #9: @3 = steps_zhai_32(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f60(arg1, res1, iw, w, 0)) return 1;
  /* #10: output[0][0] = @3 */
  casadi_copy(w3, 55, res[0]);
  return 0;
}

/* steps_zhai_199:(carry[55],dt,parameters[8231])->(carry_next[55]) */
static int casadi_f55(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+75057, w1, *w3=w+75112;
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
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_zhai_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f56(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_zhai_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f57(arg1, res1, iw, w, 0)) return 1;
  /* #7: @3 = steps_zhai_8(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f58(arg1, res1, iw, w, 0)) return 1;
  /* #8: @0 = steps_zhai_16(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f59(arg1, res1, iw, w, 0)) return 1;
  /* #9: @3 = steps_zhai_32(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f60(arg1, res1, iw, w, 0)) return 1;
  /* #10: @0 = steps_zhai_64(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f61(arg1, res1, iw, w, 0)) return 1;
  /* #11: @3 = steps_zhai_64(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f61(arg1, res1, iw, w, 0)) return 1;
  /* #12: @0 = steps_zhai_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f57(arg1, res1, iw, w, 0)) return 1;
  /* #13: @3 = steps_zhai_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f56(arg1, res1, iw, w, 0)) return 1;
  /* #14: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #15: output[0][0] = @0 */
  casadi_copy(w0, 55, res[0]);
  return 0;
}

/* sample_zhai_200:(carry[55],dt,parameters[8231])->(carry_next[55],row[89]) */
static int casadi_f62(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *w0=w+83399, w1, *w3=w+83454, *w4=w+83509;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: {@3, @4} = sample_zhai(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  res1[1]=w4;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = steps_zhai_199(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f55(arg1, res1, iw, w, 0)) return 1;
  /* #5: output[0][0] = @0 */
  casadi_copy(w0, 55, res[0]);
  /* #6: output[1][0] = @4 */
  casadi_copy(w4, 89, res[1]);
  return 0;
}

/* chunk_zhai_200:(carry[55],dt,parameters[8231])->(carry_end[55],samples[89x50]) */
static int casadi_f54(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *w00=w+91830, w01, *w03=w+91885, *w04=w+91940, *w05=w+92029, *w06=w+92118, *w07=w+92207, *w08=w+92296, *w09=w+92385, *w10=w+92474, *w11=w+92563;
  casadi_real *w12=w+92652, *w13=w+92741, *w14=w+92830, *w15=w+92919, *w16=w+93008, *w17=w+93097, *w18=w+93186, *w19=w+93275, *w20=w+93364, *w21=w+93453, *w22=w+93542, *w23=w+93631;
  casadi_real *w24=w+93720, *w25=w+93809, *w26=w+93898, *w27=w+93987, *w28=w+94076, *w29=w+94165, *w30=w+94254, *w31=w+94343, *w32=w+94432, *w33=w+94521, *w34=w+94610, *w35=w+94699;
  casadi_real *w36=w+94788, *w37=w+94877, *w38=w+94966, *w39=w+95055, *w40=w+95144, *w41=w+95233, *w42=w+95322, *w43=w+95411, *w44=w+95500, *w45=w+95589, *w46=w+95678, *w47=w+95767;
  casadi_real *w48=w+95856, *w49=w+95945, *w50=w+96034, *w51=w+96123, *w52=w+96212, *w53=w+96301;
  const casadi_real **arg1=arg+3, *wr00, *wr02;
  /* #0: @0 = input[0][0] */
  wr00 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w01 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr02 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: {@3, @4} = sample_zhai(@0, @1, @2) */
  arg1[0]=wr00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w04;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = steps_zhai_199(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  if (casadi_f55(arg1, res1, iw, w, 0)) return 1;
  /* #5: {@3, @5} = sample_zhai_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w05;
  if (casadi_f62(arg1, res1, iw, w, 0)) return 1;
  /* #6: {@0, @6} = sample_zhai_200(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w06;
  if (casadi_f62(arg1, res1, iw, w, 0)) return 1;
  /* #7: {@3, @7} = sample_zhai_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w07;
  if (casadi_f62(arg1, res1, iw, w, 0)) return 1;
  /* #8: {@0, @8} = sample_zhai_200(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w08;
  if (casadi_f62(arg1, res1, iw, w, 0)) return 1;
  /* #9: {@3, @9} = sample_zhai_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w09;
  if (casadi_f62(arg1, res1, iw, w, 0)) return 1;
  /* #10: {@0, @10} = sample_zhai_200(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w10;
  if (casadi_f62(arg1, res1, iw, w, 0)) return 1;
  /* #11: {@3, @11} = sample_zhai_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w11;
  if (casadi_f62(arg1, res1, iw, w, 0)) return 1;
  /* #12: {@0, @12} = sample_zhai_200(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w12;
  if (casadi_f62(arg1, res1, iw, w, 0)) return 1;
  /* #13: {@3, @13} = sample_zhai_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w13;
  if (casadi_f62(arg1, res1, iw, w, 0)) return 1;
  /* #14: {@0, @14} = sample_zhai_200(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w14;
  if (casadi_f62(arg1, res1, iw, w, 0)) return 1;
  /* #15: {@3, @15} = sample_zhai_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w15;
  if (casadi_f62(arg1, res1, iw, w, 0)) return 1;
  /* #16: {@0, @16} = sample_zhai_200(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w16;
  if (casadi_f62(arg1, res1, iw, w, 0)) return 1;
  /* #17: {@3, @17} = sample_zhai_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w17;
  if (casadi_f62(arg1, res1, iw, w, 0)) return 1;
  /* #18: {@0, @18} = sample_zhai_200(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w18;
  if (casadi_f62(arg1, res1, iw, w, 0)) return 1;
  /* #19: {@3, @19} = sample_zhai_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w19;
  if (casadi_f62(arg1, res1, iw, w, 0)) return 1;
  /* #20: {@0, @20} = sample_zhai_200(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w20;
  if (casadi_f62(arg1, res1, iw, w, 0)) return 1;
  /* #21: {@3, @21} = sample_zhai_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w21;
  if (casadi_f62(arg1, res1, iw, w, 0)) return 1;
  /* #22: {@0, @22} = sample_zhai_200(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w22;
  if (casadi_f62(arg1, res1, iw, w, 0)) return 1;
  /* #23: {@3, @23} = sample_zhai_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w23;
  if (casadi_f62(arg1, res1, iw, w, 0)) return 1;
  /* #24: {@0, @24} = sample_zhai_200(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w24;
  if (casadi_f62(arg1, res1, iw, w, 0)) return 1;
  /* #25: {@3, @25} = sample_zhai_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w25;
  if (casadi_f62(arg1, res1, iw, w, 0)) return 1;
  /* #26: {@0, @26} = sample_zhai_200(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w26;
  if (casadi_f62(arg1, res1, iw, w, 0)) return 1;
  /* #27: {@3, @27} = sample_zhai_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w27;
  if (casadi_f62(arg1, res1, iw, w, 0)) return 1;
  /* #28: {@0, @28} = sample_zhai_200(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w28;
  if (casadi_f62(arg1, res1, iw, w, 0)) return 1;
  /* #29: {@3, @29} = sample_zhai_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w29;
  if (casadi_f62(arg1, res1, iw, w, 0)) return 1;
  /* #30: {@0, @30} = sample_zhai_200(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w30;
  if (casadi_f62(arg1, res1, iw, w, 0)) return 1;
  /* #31: {@3, @31} = sample_zhai_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w31;
  if (casadi_f62(arg1, res1, iw, w, 0)) return 1;
  /* #32: {@0, @32} = sample_zhai_200(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w32;
  if (casadi_f62(arg1, res1, iw, w, 0)) return 1;
  /* #33: {@3, @33} = sample_zhai_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w33;
  if (casadi_f62(arg1, res1, iw, w, 0)) return 1;
  /* #34: {@0, @34} = sample_zhai_200(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w34;
  if (casadi_f62(arg1, res1, iw, w, 0)) return 1;
  /* #35: {@3, @35} = sample_zhai_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w35;
  if (casadi_f62(arg1, res1, iw, w, 0)) return 1;
  /* #36: {@0, @36} = sample_zhai_200(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w36;
  if (casadi_f62(arg1, res1, iw, w, 0)) return 1;
  /* #37: {@3, @37} = sample_zhai_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w37;
  if (casadi_f62(arg1, res1, iw, w, 0)) return 1;
  /* #38: {@0, @38} = sample_zhai_200(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w38;
  if (casadi_f62(arg1, res1, iw, w, 0)) return 1;
  /* #39: {@3, @39} = sample_zhai_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w39;
  if (casadi_f62(arg1, res1, iw, w, 0)) return 1;
  /* #40: {@0, @40} = sample_zhai_200(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w40;
  if (casadi_f62(arg1, res1, iw, w, 0)) return 1;
  /* #41: {@3, @41} = sample_zhai_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w41;
  if (casadi_f62(arg1, res1, iw, w, 0)) return 1;
  /* #42: {@0, @42} = sample_zhai_200(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w42;
  if (casadi_f62(arg1, res1, iw, w, 0)) return 1;
  /* #43: {@3, @43} = sample_zhai_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w43;
  if (casadi_f62(arg1, res1, iw, w, 0)) return 1;
  /* #44: {@0, @44} = sample_zhai_200(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w44;
  if (casadi_f62(arg1, res1, iw, w, 0)) return 1;
  /* #45: {@3, @45} = sample_zhai_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w45;
  if (casadi_f62(arg1, res1, iw, w, 0)) return 1;
  /* #46: {@0, @46} = sample_zhai_200(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w46;
  if (casadi_f62(arg1, res1, iw, w, 0)) return 1;
  /* #47: {@3, @47} = sample_zhai_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w47;
  if (casadi_f62(arg1, res1, iw, w, 0)) return 1;
  /* #48: {@0, @48} = sample_zhai_200(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w48;
  if (casadi_f62(arg1, res1, iw, w, 0)) return 1;
  /* #49: {@3, @49} = sample_zhai_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w49;
  if (casadi_f62(arg1, res1, iw, w, 0)) return 1;
  /* #50: {@0, @50} = sample_zhai_200(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w50;
  if (casadi_f62(arg1, res1, iw, w, 0)) return 1;
  /* #51: {@3, @51} = sample_zhai_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w51;
  if (casadi_f62(arg1, res1, iw, w, 0)) return 1;
  /* #52: {@0, @52} = sample_zhai_200(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w52;
  if (casadi_f62(arg1, res1, iw, w, 0)) return 1;
  /* #53: {@3, @53} = sample_zhai_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w53;
  if (casadi_f62(arg1, res1, iw, w, 0)) return 1;
  /* #54: output[0][0] = @3 */
  casadi_copy(w03, 55, res[0]);
  /* #55: output[1][0] = @4 */
  casadi_copy(w04, 89, res[1]);
  /* #56: output[1][1] = @5 */
  if (res[1]) casadi_copy(w05, 89, res[1]+89);
  /* #57: output[1][2] = @6 */
  if (res[1]) casadi_copy(w06, 89, res[1]+178);
  /* #58: output[1][3] = @7 */
  if (res[1]) casadi_copy(w07, 89, res[1]+267);
  /* #59: output[1][4] = @8 */
  if (res[1]) casadi_copy(w08, 89, res[1]+356);
  /* #60: output[1][5] = @9 */
  if (res[1]) casadi_copy(w09, 89, res[1]+445);
  /* #61: output[1][6] = @10 */
  if (res[1]) casadi_copy(w10, 89, res[1]+534);
  /* #62: output[1][7] = @11 */
  if (res[1]) casadi_copy(w11, 89, res[1]+623);
  /* #63: output[1][8] = @12 */
  if (res[1]) casadi_copy(w12, 89, res[1]+712);
  /* #64: output[1][9] = @13 */
  if (res[1]) casadi_copy(w13, 89, res[1]+801);
  /* #65: output[1][10] = @14 */
  if (res[1]) casadi_copy(w14, 89, res[1]+890);
  /* #66: output[1][11] = @15 */
  if (res[1]) casadi_copy(w15, 89, res[1]+979);
  /* #67: output[1][12] = @16 */
  if (res[1]) casadi_copy(w16, 89, res[1]+1068);
  /* #68: output[1][13] = @17 */
  if (res[1]) casadi_copy(w17, 89, res[1]+1157);
  /* #69: output[1][14] = @18 */
  if (res[1]) casadi_copy(w18, 89, res[1]+1246);
  /* #70: output[1][15] = @19 */
  if (res[1]) casadi_copy(w19, 89, res[1]+1335);
  /* #71: output[1][16] = @20 */
  if (res[1]) casadi_copy(w20, 89, res[1]+1424);
  /* #72: output[1][17] = @21 */
  if (res[1]) casadi_copy(w21, 89, res[1]+1513);
  /* #73: output[1][18] = @22 */
  if (res[1]) casadi_copy(w22, 89, res[1]+1602);
  /* #74: output[1][19] = @23 */
  if (res[1]) casadi_copy(w23, 89, res[1]+1691);
  /* #75: output[1][20] = @24 */
  if (res[1]) casadi_copy(w24, 89, res[1]+1780);
  /* #76: output[1][21] = @25 */
  if (res[1]) casadi_copy(w25, 89, res[1]+1869);
  /* #77: output[1][22] = @26 */
  if (res[1]) casadi_copy(w26, 89, res[1]+1958);
  /* #78: output[1][23] = @27 */
  if (res[1]) casadi_copy(w27, 89, res[1]+2047);
  /* #79: output[1][24] = @28 */
  if (res[1]) casadi_copy(w28, 89, res[1]+2136);
  /* #80: output[1][25] = @29 */
  if (res[1]) casadi_copy(w29, 89, res[1]+2225);
  /* #81: output[1][26] = @30 */
  if (res[1]) casadi_copy(w30, 89, res[1]+2314);
  /* #82: output[1][27] = @31 */
  if (res[1]) casadi_copy(w31, 89, res[1]+2403);
  /* #83: output[1][28] = @32 */
  if (res[1]) casadi_copy(w32, 89, res[1]+2492);
  /* #84: output[1][29] = @33 */
  if (res[1]) casadi_copy(w33, 89, res[1]+2581);
  /* #85: output[1][30] = @34 */
  if (res[1]) casadi_copy(w34, 89, res[1]+2670);
  /* #86: output[1][31] = @35 */
  if (res[1]) casadi_copy(w35, 89, res[1]+2759);
  /* #87: output[1][32] = @36 */
  if (res[1]) casadi_copy(w36, 89, res[1]+2848);
  /* #88: output[1][33] = @37 */
  if (res[1]) casadi_copy(w37, 89, res[1]+2937);
  /* #89: output[1][34] = @38 */
  if (res[1]) casadi_copy(w38, 89, res[1]+3026);
  /* #90: output[1][35] = @39 */
  if (res[1]) casadi_copy(w39, 89, res[1]+3115);
  /* #91: output[1][36] = @40 */
  if (res[1]) casadi_copy(w40, 89, res[1]+3204);
  /* #92: output[1][37] = @41 */
  if (res[1]) casadi_copy(w41, 89, res[1]+3293);
  /* #93: output[1][38] = @42 */
  if (res[1]) casadi_copy(w42, 89, res[1]+3382);
  /* #94: output[1][39] = @43 */
  if (res[1]) casadi_copy(w43, 89, res[1]+3471);
  /* #95: output[1][40] = @44 */
  if (res[1]) casadi_copy(w44, 89, res[1]+3560);
  /* #96: output[1][41] = @45 */
  if (res[1]) casadi_copy(w45, 89, res[1]+3649);
  /* #97: output[1][42] = @46 */
  if (res[1]) casadi_copy(w46, 89, res[1]+3738);
  /* #98: output[1][43] = @47 */
  if (res[1]) casadi_copy(w47, 89, res[1]+3827);
  /* #99: output[1][44] = @48 */
  if (res[1]) casadi_copy(w48, 89, res[1]+3916);
  /* #100: output[1][45] = @49 */
  if (res[1]) casadi_copy(w49, 89, res[1]+4005);
  /* #101: output[1][46] = @50 */
  if (res[1]) casadi_copy(w50, 89, res[1]+4094);
  /* #102: output[1][47] = @51 */
  if (res[1]) casadi_copy(w51, 89, res[1]+4183);
  /* #103: output[1][48] = @52 */
  if (res[1]) casadi_copy(w52, 89, res[1]+4272);
  /* #104: output[1][49] = @53 */
  if (res[1]) casadi_copy(w53, 89, res[1]+4361);
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_zhai_200(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f54(arg, res, iw, w, mem);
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
    case 0: return casadi_s4;
    case 1: return casadi_s0;
    case 2: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* chunk_zhai_200_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s4;
    case 1: return casadi_s6;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int chunk_zhai_200_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 56;
  if (sz_res) *sz_res = 16;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 96390;
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_zhai_200_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 56*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 16*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 96390*sizeof(casadi_real);
  return 0;
}

/* steps_zhai_2:(carry[55],dt,parameters[8231])->(carry_next[55]) */
static int casadi_f65(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+25005, w1, *w3=w+25060;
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
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #5: output[0][0] = @0 */
  casadi_copy(w0, 55, res[0]);
  return 0;
}

/* steps_zhai_4:(carry[55],dt,parameters[8231])->(carry_next[55]) */
static int casadi_f66(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+33347, w1, *w3=w+33402;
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
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_zhai_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f65(arg1, res1, iw, w, 0)) return 1;
  /* #6: output[0][0] = @3 */
  casadi_copy(w3, 55, res[0]);
  return 0;
}

/* steps_zhai_8:(carry[55],dt,parameters[8231])->(carry_next[55]) */
static int casadi_f67(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+41689, w1, *w3=w+41744;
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
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_zhai_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f65(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_zhai_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f66(arg1, res1, iw, w, 0)) return 1;
  /* #7: output[0][0] = @0 */
  casadi_copy(w0, 55, res[0]);
  return 0;
}

/* steps_zhai_16:(carry[55],dt,parameters[8231])->(carry_next[55]) */
static int casadi_f68(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+50031, w1, *w3=w+50086;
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
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_zhai_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f65(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_zhai_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f66(arg1, res1, iw, w, 0)) return 1;
  /* #7: @3 = steps_zhai_8(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f67(arg1, res1, iw, w, 0)) return 1;
  /* #8: output[0][0] = @3 */
  casadi_copy(w3, 55, res[0]);
  return 0;
}

/* steps_zhai_32:(carry[55],dt,parameters[8231])->(carry_next[55]) */
static int casadi_f69(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+58373, w1, *w3=w+58428;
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
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_zhai_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f65(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_zhai_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f66(arg1, res1, iw, w, 0)) return 1;
  /* #7: @3 = steps_zhai_8(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f67(arg1, res1, iw, w, 0)) return 1;
  /* #8: @0 = steps_zhai_16(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f68(arg1, res1, iw, w, 0)) return 1;
  /* #9: output[0][0] = @0 */
  casadi_copy(w0, 55, res[0]);
  return 0;
}

/* steps_zhai_64:(carry[55],dt,parameters[8231])->(carry_next[55]) */
static int casadi_f70(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+66715, w1, *w3=w+66770;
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
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_zhai_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f65(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_zhai_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f66(arg1, res1, iw, w, 0)) return 1;
  /* #7: @3 = steps_zhai_8(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f67(arg1, res1, iw, w, 0)) return 1;
  /* #8: @0 = steps_zhai_16(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f68(arg1, res1, iw, w, 0)) return 1;
  /* #9: @3 = steps_zhai_32(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f69(arg1, res1, iw, w, 0)) return 1;
  /* #10: output[0][0] = @3 */
  casadi_copy(w3, 55, res[0]);
  return 0;
}

/* steps_zhai_128:(carry[55],dt,parameters[8231])->(carry_next[55]) */
static int casadi_f71(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+75057, w1, *w3=w+75112;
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
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_zhai_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f65(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_zhai_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f66(arg1, res1, iw, w, 0)) return 1;
  /* #7: @3 = steps_zhai_8(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f67(arg1, res1, iw, w, 0)) return 1;
  /* #8: @0 = steps_zhai_16(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f68(arg1, res1, iw, w, 0)) return 1;
  /* #9: @3 = steps_zhai_32(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f69(arg1, res1, iw, w, 0)) return 1;
  /* #10: @0 = steps_zhai_64(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f70(arg1, res1, iw, w, 0)) return 1;
  /* #11: output[0][0] = @0 */
  casadi_copy(w0, 55, res[0]);
  return 0;
}

/* steps_zhai_499:(carry[55],dt,parameters[8231])->(carry_next[55]) */
static int casadi_f64(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+83399, w1, *w3=w+83454;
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
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_zhai(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #5: @3 = steps_zhai_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f65(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_zhai_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f66(arg1, res1, iw, w, 0)) return 1;
  /* #7: @3 = steps_zhai_8(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f67(arg1, res1, iw, w, 0)) return 1;
  /* #8: @0 = steps_zhai_16(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f68(arg1, res1, iw, w, 0)) return 1;
  /* #9: @3 = steps_zhai_32(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f69(arg1, res1, iw, w, 0)) return 1;
  /* #10: @0 = steps_zhai_64(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f70(arg1, res1, iw, w, 0)) return 1;
  /* #11: @3 = steps_zhai_128(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f71(arg1, res1, iw, w, 0)) return 1;
  /* #12: @0 = steps_zhai_128(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f71(arg1, res1, iw, w, 0)) return 1;
  /* #13: @3 = steps_zhai_64(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f70(arg1, res1, iw, w, 0)) return 1;
  /* #14: @0 = steps_zhai_32(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f69(arg1, res1, iw, w, 0)) return 1;
  /* #15: @3 = steps_zhai_16(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f68(arg1, res1, iw, w, 0)) return 1;
  /* #16: @0 = steps_zhai_2(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f65(arg1, res1, iw, w, 0)) return 1;
  /* #17: @3 = step_zhai(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f8(arg1, res1, iw, w, 0)) return 1;
  /* #18: output[0][0] = @3 */
  casadi_copy(w3, 55, res[0]);
  return 0;
}

/* sample_zhai_500:(carry[55],dt,parameters[8231])->(carry_next[55],row[89]) */
static int casadi_f72(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *w0=w+91741, w1, *w3=w+91796, *w4=w+91851;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: {@3, @4} = sample_zhai(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  res1[1]=w4;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = steps_zhai_499(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f64(arg1, res1, iw, w, 0)) return 1;
  /* #5: output[0][0] = @0 */
  casadi_copy(w0, 55, res[0]);
  /* #6: output[1][0] = @4 */
  casadi_copy(w4, 89, res[1]);
  return 0;
}

/* chunk_zhai_500:(carry[55],dt,parameters[8231])->(carry_end[55],samples[89x50]) */
static int casadi_f63(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *w00=w+100172, w01, *w03=w+100227, *w04=w+100282, *w05=w+100371, *w06=w+100460, *w07=w+100549, *w08=w+100638, *w09=w+100727, *w10=w+100816, *w11=w+100905;
  casadi_real *w12=w+100994, *w13=w+101083, *w14=w+101172, *w15=w+101261, *w16=w+101350, *w17=w+101439, *w18=w+101528, *w19=w+101617, *w20=w+101706, *w21=w+101795, *w22=w+101884, *w23=w+101973;
  casadi_real *w24=w+102062, *w25=w+102151, *w26=w+102240, *w27=w+102329, *w28=w+102418, *w29=w+102507, *w30=w+102596, *w31=w+102685, *w32=w+102774, *w33=w+102863, *w34=w+102952, *w35=w+103041;
  casadi_real *w36=w+103130, *w37=w+103219, *w38=w+103308, *w39=w+103397, *w40=w+103486, *w41=w+103575, *w42=w+103664, *w43=w+103753, *w44=w+103842, *w45=w+103931, *w46=w+104020, *w47=w+104109;
  casadi_real *w48=w+104198, *w49=w+104287, *w50=w+104376, *w51=w+104465, *w52=w+104554, *w53=w+104643;
  const casadi_real **arg1=arg+3, *wr00, *wr02;
  /* #0: @0 = input[0][0] */
  wr00 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w01 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr02 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: {@3, @4} = sample_zhai(@0, @1, @2) */
  arg1[0]=wr00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w04;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = steps_zhai_499(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  if (casadi_f64(arg1, res1, iw, w, 0)) return 1;
  /* #5: {@3, @5} = sample_zhai_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w05;
  if (casadi_f72(arg1, res1, iw, w, 0)) return 1;
  /* #6: {@0, @6} = sample_zhai_500(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w06;
  if (casadi_f72(arg1, res1, iw, w, 0)) return 1;
  /* #7: {@3, @7} = sample_zhai_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w07;
  if (casadi_f72(arg1, res1, iw, w, 0)) return 1;
  /* #8: {@0, @8} = sample_zhai_500(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w08;
  if (casadi_f72(arg1, res1, iw, w, 0)) return 1;
  /* #9: {@3, @9} = sample_zhai_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w09;
  if (casadi_f72(arg1, res1, iw, w, 0)) return 1;
  /* #10: {@0, @10} = sample_zhai_500(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w10;
  if (casadi_f72(arg1, res1, iw, w, 0)) return 1;
  /* #11: {@3, @11} = sample_zhai_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w11;
  if (casadi_f72(arg1, res1, iw, w, 0)) return 1;
  /* #12: {@0, @12} = sample_zhai_500(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w12;
  if (casadi_f72(arg1, res1, iw, w, 0)) return 1;
  /* #13: {@3, @13} = sample_zhai_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w13;
  if (casadi_f72(arg1, res1, iw, w, 0)) return 1;
  /* #14: {@0, @14} = sample_zhai_500(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w14;
  if (casadi_f72(arg1, res1, iw, w, 0)) return 1;
  /* #15: {@3, @15} = sample_zhai_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w15;
  if (casadi_f72(arg1, res1, iw, w, 0)) return 1;
  /* #16: {@0, @16} = sample_zhai_500(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w16;
  if (casadi_f72(arg1, res1, iw, w, 0)) return 1;
  /* #17: {@3, @17} = sample_zhai_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w17;
  if (casadi_f72(arg1, res1, iw, w, 0)) return 1;
  /* #18: {@0, @18} = sample_zhai_500(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w18;
  if (casadi_f72(arg1, res1, iw, w, 0)) return 1;
  /* #19: {@3, @19} = sample_zhai_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w19;
  if (casadi_f72(arg1, res1, iw, w, 0)) return 1;
  /* #20: {@0, @20} = sample_zhai_500(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w20;
  if (casadi_f72(arg1, res1, iw, w, 0)) return 1;
  /* #21: {@3, @21} = sample_zhai_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w21;
  if (casadi_f72(arg1, res1, iw, w, 0)) return 1;
  /* #22: {@0, @22} = sample_zhai_500(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w22;
  if (casadi_f72(arg1, res1, iw, w, 0)) return 1;
  /* #23: {@3, @23} = sample_zhai_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w23;
  if (casadi_f72(arg1, res1, iw, w, 0)) return 1;
  /* #24: {@0, @24} = sample_zhai_500(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w24;
  if (casadi_f72(arg1, res1, iw, w, 0)) return 1;
  /* #25: {@3, @25} = sample_zhai_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w25;
  if (casadi_f72(arg1, res1, iw, w, 0)) return 1;
  /* #26: {@0, @26} = sample_zhai_500(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w26;
  if (casadi_f72(arg1, res1, iw, w, 0)) return 1;
  /* #27: {@3, @27} = sample_zhai_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w27;
  if (casadi_f72(arg1, res1, iw, w, 0)) return 1;
  /* #28: {@0, @28} = sample_zhai_500(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w28;
  if (casadi_f72(arg1, res1, iw, w, 0)) return 1;
  /* #29: {@3, @29} = sample_zhai_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w29;
  if (casadi_f72(arg1, res1, iw, w, 0)) return 1;
  /* #30: {@0, @30} = sample_zhai_500(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w30;
  if (casadi_f72(arg1, res1, iw, w, 0)) return 1;
  /* #31: {@3, @31} = sample_zhai_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w31;
  if (casadi_f72(arg1, res1, iw, w, 0)) return 1;
  /* #32: {@0, @32} = sample_zhai_500(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w32;
  if (casadi_f72(arg1, res1, iw, w, 0)) return 1;
  /* #33: {@3, @33} = sample_zhai_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w33;
  if (casadi_f72(arg1, res1, iw, w, 0)) return 1;
  /* #34: {@0, @34} = sample_zhai_500(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w34;
  if (casadi_f72(arg1, res1, iw, w, 0)) return 1;
  /* #35: {@3, @35} = sample_zhai_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w35;
  if (casadi_f72(arg1, res1, iw, w, 0)) return 1;
  /* #36: {@0, @36} = sample_zhai_500(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w36;
  if (casadi_f72(arg1, res1, iw, w, 0)) return 1;
  /* #37: {@3, @37} = sample_zhai_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w37;
  if (casadi_f72(arg1, res1, iw, w, 0)) return 1;
  /* #38: {@0, @38} = sample_zhai_500(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w38;
  if (casadi_f72(arg1, res1, iw, w, 0)) return 1;
  /* #39: {@3, @39} = sample_zhai_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w39;
  if (casadi_f72(arg1, res1, iw, w, 0)) return 1;
  /* #40: {@0, @40} = sample_zhai_500(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w40;
  if (casadi_f72(arg1, res1, iw, w, 0)) return 1;
  /* #41: {@3, @41} = sample_zhai_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w41;
  if (casadi_f72(arg1, res1, iw, w, 0)) return 1;
  /* #42: {@0, @42} = sample_zhai_500(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w42;
  if (casadi_f72(arg1, res1, iw, w, 0)) return 1;
  /* #43: {@3, @43} = sample_zhai_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w43;
  if (casadi_f72(arg1, res1, iw, w, 0)) return 1;
  /* #44: {@0, @44} = sample_zhai_500(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w44;
  if (casadi_f72(arg1, res1, iw, w, 0)) return 1;
  /* #45: {@3, @45} = sample_zhai_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w45;
  if (casadi_f72(arg1, res1, iw, w, 0)) return 1;
  /* #46: {@0, @46} = sample_zhai_500(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w46;
  if (casadi_f72(arg1, res1, iw, w, 0)) return 1;
  /* #47: {@3, @47} = sample_zhai_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w47;
  if (casadi_f72(arg1, res1, iw, w, 0)) return 1;
  /* #48: {@0, @48} = sample_zhai_500(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w48;
  if (casadi_f72(arg1, res1, iw, w, 0)) return 1;
  /* #49: {@3, @49} = sample_zhai_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w49;
  if (casadi_f72(arg1, res1, iw, w, 0)) return 1;
  /* #50: {@0, @50} = sample_zhai_500(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w50;
  if (casadi_f72(arg1, res1, iw, w, 0)) return 1;
  /* #51: {@3, @51} = sample_zhai_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w51;
  if (casadi_f72(arg1, res1, iw, w, 0)) return 1;
  /* #52: {@0, @52} = sample_zhai_500(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w52;
  if (casadi_f72(arg1, res1, iw, w, 0)) return 1;
  /* #53: {@3, @53} = sample_zhai_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w53;
  if (casadi_f72(arg1, res1, iw, w, 0)) return 1;
  /* #54: output[0][0] = @3 */
  casadi_copy(w03, 55, res[0]);
  /* #55: output[1][0] = @4 */
  casadi_copy(w04, 89, res[1]);
  /* #56: output[1][1] = @5 */
  if (res[1]) casadi_copy(w05, 89, res[1]+89);
  /* #57: output[1][2] = @6 */
  if (res[1]) casadi_copy(w06, 89, res[1]+178);
  /* #58: output[1][3] = @7 */
  if (res[1]) casadi_copy(w07, 89, res[1]+267);
  /* #59: output[1][4] = @8 */
  if (res[1]) casadi_copy(w08, 89, res[1]+356);
  /* #60: output[1][5] = @9 */
  if (res[1]) casadi_copy(w09, 89, res[1]+445);
  /* #61: output[1][6] = @10 */
  if (res[1]) casadi_copy(w10, 89, res[1]+534);
  /* #62: output[1][7] = @11 */
  if (res[1]) casadi_copy(w11, 89, res[1]+623);
  /* #63: output[1][8] = @12 */
  if (res[1]) casadi_copy(w12, 89, res[1]+712);
  /* #64: output[1][9] = @13 */
  if (res[1]) casadi_copy(w13, 89, res[1]+801);
  /* #65: output[1][10] = @14 */
  if (res[1]) casadi_copy(w14, 89, res[1]+890);
  /* #66: output[1][11] = @15 */
  if (res[1]) casadi_copy(w15, 89, res[1]+979);
  /* #67: output[1][12] = @16 */
  if (res[1]) casadi_copy(w16, 89, res[1]+1068);
  /* #68: output[1][13] = @17 */
  if (res[1]) casadi_copy(w17, 89, res[1]+1157);
  /* #69: output[1][14] = @18 */
  if (res[1]) casadi_copy(w18, 89, res[1]+1246);
  /* #70: output[1][15] = @19 */
  if (res[1]) casadi_copy(w19, 89, res[1]+1335);
  /* #71: output[1][16] = @20 */
  if (res[1]) casadi_copy(w20, 89, res[1]+1424);
  /* #72: output[1][17] = @21 */
  if (res[1]) casadi_copy(w21, 89, res[1]+1513);
  /* #73: output[1][18] = @22 */
  if (res[1]) casadi_copy(w22, 89, res[1]+1602);
  /* #74: output[1][19] = @23 */
  if (res[1]) casadi_copy(w23, 89, res[1]+1691);
  /* #75: output[1][20] = @24 */
  if (res[1]) casadi_copy(w24, 89, res[1]+1780);
  /* #76: output[1][21] = @25 */
  if (res[1]) casadi_copy(w25, 89, res[1]+1869);
  /* #77: output[1][22] = @26 */
  if (res[1]) casadi_copy(w26, 89, res[1]+1958);
  /* #78: output[1][23] = @27 */
  if (res[1]) casadi_copy(w27, 89, res[1]+2047);
  /* #79: output[1][24] = @28 */
  if (res[1]) casadi_copy(w28, 89, res[1]+2136);
  /* #80: output[1][25] = @29 */
  if (res[1]) casadi_copy(w29, 89, res[1]+2225);
  /* #81: output[1][26] = @30 */
  if (res[1]) casadi_copy(w30, 89, res[1]+2314);
  /* #82: output[1][27] = @31 */
  if (res[1]) casadi_copy(w31, 89, res[1]+2403);
  /* #83: output[1][28] = @32 */
  if (res[1]) casadi_copy(w32, 89, res[1]+2492);
  /* #84: output[1][29] = @33 */
  if (res[1]) casadi_copy(w33, 89, res[1]+2581);
  /* #85: output[1][30] = @34 */
  if (res[1]) casadi_copy(w34, 89, res[1]+2670);
  /* #86: output[1][31] = @35 */
  if (res[1]) casadi_copy(w35, 89, res[1]+2759);
  /* #87: output[1][32] = @36 */
  if (res[1]) casadi_copy(w36, 89, res[1]+2848);
  /* #88: output[1][33] = @37 */
  if (res[1]) casadi_copy(w37, 89, res[1]+2937);
  /* #89: output[1][34] = @38 */
  if (res[1]) casadi_copy(w38, 89, res[1]+3026);
  /* #90: output[1][35] = @39 */
  if (res[1]) casadi_copy(w39, 89, res[1]+3115);
  /* #91: output[1][36] = @40 */
  if (res[1]) casadi_copy(w40, 89, res[1]+3204);
  /* #92: output[1][37] = @41 */
  if (res[1]) casadi_copy(w41, 89, res[1]+3293);
  /* #93: output[1][38] = @42 */
  if (res[1]) casadi_copy(w42, 89, res[1]+3382);
  /* #94: output[1][39] = @43 */
  if (res[1]) casadi_copy(w43, 89, res[1]+3471);
  /* #95: output[1][40] = @44 */
  if (res[1]) casadi_copy(w44, 89, res[1]+3560);
  /* #96: output[1][41] = @45 */
  if (res[1]) casadi_copy(w45, 89, res[1]+3649);
  /* #97: output[1][42] = @46 */
  if (res[1]) casadi_copy(w46, 89, res[1]+3738);
  /* #98: output[1][43] = @47 */
  if (res[1]) casadi_copy(w47, 89, res[1]+3827);
  /* #99: output[1][44] = @48 */
  if (res[1]) casadi_copy(w48, 89, res[1]+3916);
  /* #100: output[1][45] = @49 */
  if (res[1]) casadi_copy(w49, 89, res[1]+4005);
  /* #101: output[1][46] = @50 */
  if (res[1]) casadi_copy(w50, 89, res[1]+4094);
  /* #102: output[1][47] = @51 */
  if (res[1]) casadi_copy(w51, 89, res[1]+4183);
  /* #103: output[1][48] = @52 */
  if (res[1]) casadi_copy(w52, 89, res[1]+4272);
  /* #104: output[1][49] = @53 */
  if (res[1]) casadi_copy(w53, 89, res[1]+4361);
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_zhai_500(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f63(arg, res, iw, w, mem);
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
    case 0: return casadi_s4;
    case 1: return casadi_s0;
    case 2: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* chunk_zhai_500_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s4;
    case 1: return casadi_s6;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int chunk_zhai_500_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 59;
  if (sz_res) *sz_res = 17;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 104732;
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_zhai_500_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 59*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 17*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 104732*sizeof(casadi_real);
  return 0;
}

/* sample_rk4_1:(carry[55],dt,parameters[8231])->(carry_next[55],row[89]) */
static int casadi_f74(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, w1, *w3=w+25191, *w4=w+25246;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: {@3, @4} = sample_rk4(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  res1[1]=w4;
  if (casadi_f13(arg1, res1, iw, w, 0)) return 1;
  /* #4: output[0][0] = @3 */
  casadi_copy(w3, 55, res[0]);
  /* #5: output[1][0] = @4 */
  casadi_copy(w4, 89, res[1]);
  return 0;
}

/* chunk_rk4_1:(carry[55],dt,parameters[8231])->(carry_end[55],samples[89x50]) */
static int casadi_f73(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *w00=w+33622, w01, *w03=w+33677, *w04=w+33732, *w05=w+33821, *w06=w+33910, *w07=w+33999, *w08=w+34088, *w09=w+34177, *w10=w+34266, *w11=w+34355;
  casadi_real *w12=w+34444, *w13=w+34533, *w14=w+34622, *w15=w+34711, *w16=w+34800, *w17=w+34889, *w18=w+34978, *w19=w+35067, *w20=w+35156, *w21=w+35245, *w22=w+35334, *w23=w+35423;
  casadi_real *w24=w+35512, *w25=w+35601, *w26=w+35690, *w27=w+35779, *w28=w+35868, *w29=w+35957, *w30=w+36046, *w31=w+36135, *w32=w+36224, *w33=w+36313, *w34=w+36402, *w35=w+36491;
  casadi_real *w36=w+36580, *w37=w+36669, *w38=w+36758, *w39=w+36847, *w40=w+36936, *w41=w+37025, *w42=w+37114, *w43=w+37203, *w44=w+37292, *w45=w+37381, *w46=w+37470, *w47=w+37559;
  casadi_real *w48=w+37648, *w49=w+37737, *w50=w+37826, *w51=w+37915, *w52=w+38004, *w53=w+38093;
  const casadi_real **arg1=arg+3, *wr00, *wr02;
  /* #0: @0 = input[0][0] */
  wr00 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w01 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr02 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: {@3, @4} = sample_rk4(@0, @1, @2) */
  arg1[0]=wr00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w04;
  if (casadi_f13(arg1, res1, iw, w, 0)) return 1;
  /* #4: {@0, @5} = sample_rk4_1(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w05;
  if (casadi_f74(arg1, res1, iw, w, 0)) return 1;
  /* #5: {@3, @6} = sample_rk4_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w06;
  if (casadi_f74(arg1, res1, iw, w, 0)) return 1;
  /* #6: {@0, @7} = sample_rk4_1(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w07;
  if (casadi_f74(arg1, res1, iw, w, 0)) return 1;
  /* #7: {@3, @8} = sample_rk4_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w08;
  if (casadi_f74(arg1, res1, iw, w, 0)) return 1;
  /* #8: {@0, @9} = sample_rk4_1(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w09;
  if (casadi_f74(arg1, res1, iw, w, 0)) return 1;
  /* #9: {@3, @10} = sample_rk4_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w10;
  if (casadi_f74(arg1, res1, iw, w, 0)) return 1;
  /* #10: {@0, @11} = sample_rk4_1(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w11;
  if (casadi_f74(arg1, res1, iw, w, 0)) return 1;
  /* #11: {@3, @12} = sample_rk4_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w12;
  if (casadi_f74(arg1, res1, iw, w, 0)) return 1;
  /* #12: {@0, @13} = sample_rk4_1(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w13;
  if (casadi_f74(arg1, res1, iw, w, 0)) return 1;
  /* #13: {@3, @14} = sample_rk4_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w14;
  if (casadi_f74(arg1, res1, iw, w, 0)) return 1;
  /* #14: {@0, @15} = sample_rk4_1(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w15;
  if (casadi_f74(arg1, res1, iw, w, 0)) return 1;
  /* #15: {@3, @16} = sample_rk4_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w16;
  if (casadi_f74(arg1, res1, iw, w, 0)) return 1;
  /* #16: {@0, @17} = sample_rk4_1(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w17;
  if (casadi_f74(arg1, res1, iw, w, 0)) return 1;
  /* #17: {@3, @18} = sample_rk4_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w18;
  if (casadi_f74(arg1, res1, iw, w, 0)) return 1;
  /* #18: {@0, @19} = sample_rk4_1(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w19;
  if (casadi_f74(arg1, res1, iw, w, 0)) return 1;
  /* #19: {@3, @20} = sample_rk4_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w20;
  if (casadi_f74(arg1, res1, iw, w, 0)) return 1;
  /* #20: {@0, @21} = sample_rk4_1(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w21;
  if (casadi_f74(arg1, res1, iw, w, 0)) return 1;
  /* #21: {@3, @22} = sample_rk4_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w22;
  if (casadi_f74(arg1, res1, iw, w, 0)) return 1;
  /* #22: {@0, @23} = sample_rk4_1(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w23;
  if (casadi_f74(arg1, res1, iw, w, 0)) return 1;
  /* #23: {@3, @24} = sample_rk4_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w24;
  if (casadi_f74(arg1, res1, iw, w, 0)) return 1;
  /* #24: {@0, @25} = sample_rk4_1(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w25;
  if (casadi_f74(arg1, res1, iw, w, 0)) return 1;
  /* #25: {@3, @26} = sample_rk4_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w26;
  if (casadi_f74(arg1, res1, iw, w, 0)) return 1;
  /* #26: {@0, @27} = sample_rk4_1(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w27;
  if (casadi_f74(arg1, res1, iw, w, 0)) return 1;
  /* #27: {@3, @28} = sample_rk4_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w28;
  if (casadi_f74(arg1, res1, iw, w, 0)) return 1;
  /* #28: {@0, @29} = sample_rk4_1(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w29;
  if (casadi_f74(arg1, res1, iw, w, 0)) return 1;
  /* #29: {@3, @30} = sample_rk4_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w30;
  if (casadi_f74(arg1, res1, iw, w, 0)) return 1;
  /* #30: {@0, @31} = sample_rk4_1(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w31;
  if (casadi_f74(arg1, res1, iw, w, 0)) return 1;
  /* #31: {@3, @32} = sample_rk4_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w32;
  if (casadi_f74(arg1, res1, iw, w, 0)) return 1;
  /* #32: {@0, @33} = sample_rk4_1(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w33;
  if (casadi_f74(arg1, res1, iw, w, 0)) return 1;
  /* #33: {@3, @34} = sample_rk4_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w34;
  if (casadi_f74(arg1, res1, iw, w, 0)) return 1;
  /* #34: {@0, @35} = sample_rk4_1(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w35;
  if (casadi_f74(arg1, res1, iw, w, 0)) return 1;
  /* #35: {@3, @36} = sample_rk4_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w36;
  if (casadi_f74(arg1, res1, iw, w, 0)) return 1;
  /* #36: {@0, @37} = sample_rk4_1(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w37;
  if (casadi_f74(arg1, res1, iw, w, 0)) return 1;
  /* #37: {@3, @38} = sample_rk4_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w38;
  if (casadi_f74(arg1, res1, iw, w, 0)) return 1;
  /* #38: {@0, @39} = sample_rk4_1(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w39;
  if (casadi_f74(arg1, res1, iw, w, 0)) return 1;
  /* #39: {@3, @40} = sample_rk4_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w40;
  if (casadi_f74(arg1, res1, iw, w, 0)) return 1;
  /* #40: {@0, @41} = sample_rk4_1(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w41;
  if (casadi_f74(arg1, res1, iw, w, 0)) return 1;
  /* #41: {@3, @42} = sample_rk4_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w42;
  if (casadi_f74(arg1, res1, iw, w, 0)) return 1;
  /* #42: {@0, @43} = sample_rk4_1(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w43;
  if (casadi_f74(arg1, res1, iw, w, 0)) return 1;
  /* #43: {@3, @44} = sample_rk4_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w44;
  if (casadi_f74(arg1, res1, iw, w, 0)) return 1;
  /* #44: {@0, @45} = sample_rk4_1(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w45;
  if (casadi_f74(arg1, res1, iw, w, 0)) return 1;
  /* #45: {@3, @46} = sample_rk4_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w46;
  if (casadi_f74(arg1, res1, iw, w, 0)) return 1;
  /* #46: {@0, @47} = sample_rk4_1(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w47;
  if (casadi_f74(arg1, res1, iw, w, 0)) return 1;
  /* #47: {@3, @48} = sample_rk4_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w48;
  if (casadi_f74(arg1, res1, iw, w, 0)) return 1;
  /* #48: {@0, @49} = sample_rk4_1(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w49;
  if (casadi_f74(arg1, res1, iw, w, 0)) return 1;
  /* #49: {@3, @50} = sample_rk4_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w50;
  if (casadi_f74(arg1, res1, iw, w, 0)) return 1;
  /* #50: {@0, @51} = sample_rk4_1(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w51;
  if (casadi_f74(arg1, res1, iw, w, 0)) return 1;
  /* #51: {@3, @52} = sample_rk4_1(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w52;
  if (casadi_f74(arg1, res1, iw, w, 0)) return 1;
  /* #52: {@0, @53} = sample_rk4_1(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w53;
  if (casadi_f74(arg1, res1, iw, w, 0)) return 1;
  /* #53: output[0][0] = @0 */
  casadi_copy(w00, 55, res[0]);
  /* #54: output[1][0] = @4 */
  casadi_copy(w04, 89, res[1]);
  /* #55: output[1][1] = @5 */
  if (res[1]) casadi_copy(w05, 89, res[1]+89);
  /* #56: output[1][2] = @6 */
  if (res[1]) casadi_copy(w06, 89, res[1]+178);
  /* #57: output[1][3] = @7 */
  if (res[1]) casadi_copy(w07, 89, res[1]+267);
  /* #58: output[1][4] = @8 */
  if (res[1]) casadi_copy(w08, 89, res[1]+356);
  /* #59: output[1][5] = @9 */
  if (res[1]) casadi_copy(w09, 89, res[1]+445);
  /* #60: output[1][6] = @10 */
  if (res[1]) casadi_copy(w10, 89, res[1]+534);
  /* #61: output[1][7] = @11 */
  if (res[1]) casadi_copy(w11, 89, res[1]+623);
  /* #62: output[1][8] = @12 */
  if (res[1]) casadi_copy(w12, 89, res[1]+712);
  /* #63: output[1][9] = @13 */
  if (res[1]) casadi_copy(w13, 89, res[1]+801);
  /* #64: output[1][10] = @14 */
  if (res[1]) casadi_copy(w14, 89, res[1]+890);
  /* #65: output[1][11] = @15 */
  if (res[1]) casadi_copy(w15, 89, res[1]+979);
  /* #66: output[1][12] = @16 */
  if (res[1]) casadi_copy(w16, 89, res[1]+1068);
  /* #67: output[1][13] = @17 */
  if (res[1]) casadi_copy(w17, 89, res[1]+1157);
  /* #68: output[1][14] = @18 */
  if (res[1]) casadi_copy(w18, 89, res[1]+1246);
  /* #69: output[1][15] = @19 */
  if (res[1]) casadi_copy(w19, 89, res[1]+1335);
  /* #70: output[1][16] = @20 */
  if (res[1]) casadi_copy(w20, 89, res[1]+1424);
  /* #71: output[1][17] = @21 */
  if (res[1]) casadi_copy(w21, 89, res[1]+1513);
  /* #72: output[1][18] = @22 */
  if (res[1]) casadi_copy(w22, 89, res[1]+1602);
  /* #73: output[1][19] = @23 */
  if (res[1]) casadi_copy(w23, 89, res[1]+1691);
  /* #74: output[1][20] = @24 */
  if (res[1]) casadi_copy(w24, 89, res[1]+1780);
  /* #75: output[1][21] = @25 */
  if (res[1]) casadi_copy(w25, 89, res[1]+1869);
  /* #76: output[1][22] = @26 */
  if (res[1]) casadi_copy(w26, 89, res[1]+1958);
  /* #77: output[1][23] = @27 */
  if (res[1]) casadi_copy(w27, 89, res[1]+2047);
  /* #78: output[1][24] = @28 */
  if (res[1]) casadi_copy(w28, 89, res[1]+2136);
  /* #79: output[1][25] = @29 */
  if (res[1]) casadi_copy(w29, 89, res[1]+2225);
  /* #80: output[1][26] = @30 */
  if (res[1]) casadi_copy(w30, 89, res[1]+2314);
  /* #81: output[1][27] = @31 */
  if (res[1]) casadi_copy(w31, 89, res[1]+2403);
  /* #82: output[1][28] = @32 */
  if (res[1]) casadi_copy(w32, 89, res[1]+2492);
  /* #83: output[1][29] = @33 */
  if (res[1]) casadi_copy(w33, 89, res[1]+2581);
  /* #84: output[1][30] = @34 */
  if (res[1]) casadi_copy(w34, 89, res[1]+2670);
  /* #85: output[1][31] = @35 */
  if (res[1]) casadi_copy(w35, 89, res[1]+2759);
  /* #86: output[1][32] = @36 */
  if (res[1]) casadi_copy(w36, 89, res[1]+2848);
  /* #87: output[1][33] = @37 */
  if (res[1]) casadi_copy(w37, 89, res[1]+2937);
  /* #88: output[1][34] = @38 */
  if (res[1]) casadi_copy(w38, 89, res[1]+3026);
  /* #89: output[1][35] = @39 */
  if (res[1]) casadi_copy(w39, 89, res[1]+3115);
  /* #90: output[1][36] = @40 */
  if (res[1]) casadi_copy(w40, 89, res[1]+3204);
  /* #91: output[1][37] = @41 */
  if (res[1]) casadi_copy(w41, 89, res[1]+3293);
  /* #92: output[1][38] = @42 */
  if (res[1]) casadi_copy(w42, 89, res[1]+3382);
  /* #93: output[1][39] = @43 */
  if (res[1]) casadi_copy(w43, 89, res[1]+3471);
  /* #94: output[1][40] = @44 */
  if (res[1]) casadi_copy(w44, 89, res[1]+3560);
  /* #95: output[1][41] = @45 */
  if (res[1]) casadi_copy(w45, 89, res[1]+3649);
  /* #96: output[1][42] = @46 */
  if (res[1]) casadi_copy(w46, 89, res[1]+3738);
  /* #97: output[1][43] = @47 */
  if (res[1]) casadi_copy(w47, 89, res[1]+3827);
  /* #98: output[1][44] = @48 */
  if (res[1]) casadi_copy(w48, 89, res[1]+3916);
  /* #99: output[1][45] = @49 */
  if (res[1]) casadi_copy(w49, 89, res[1]+4005);
  /* #100: output[1][46] = @50 */
  if (res[1]) casadi_copy(w50, 89, res[1]+4094);
  /* #101: output[1][47] = @51 */
  if (res[1]) casadi_copy(w51, 89, res[1]+4183);
  /* #102: output[1][48] = @52 */
  if (res[1]) casadi_copy(w52, 89, res[1]+4272);
  /* #103: output[1][49] = @53 */
  if (res[1]) casadi_copy(w53, 89, res[1]+4361);
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_rk4_1(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f73(arg, res, iw, w, mem);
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
    case 0: return casadi_s4;
    case 1: return casadi_s0;
    case 2: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* chunk_rk4_1_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s4;
    case 1: return casadi_s6;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int chunk_rk4_1_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 35;
  if (sz_res) *sz_res = 15;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 38182;
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_rk4_1_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 35*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 15*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 38182*sizeof(casadi_real);
  return 0;
}

/* sample_rk4_2:(carry[55],dt,parameters[8231])->(carry_next[55],row[89]) */
static int casadi_f76(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *w0=w+25191, w1, *w3=w+25246, *w4=w+25301;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: {@3, @4} = sample_rk4(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  res1[1]=w4;
  if (casadi_f13(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_rk4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #5: output[0][0] = @0 */
  casadi_copy(w0, 55, res[0]);
  /* #6: output[1][0] = @4 */
  casadi_copy(w4, 89, res[1]);
  return 0;
}

/* chunk_rk4_2:(carry[55],dt,parameters[8231])->(carry_end[55],samples[89x50]) */
static int casadi_f75(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *w00=w+33622, w01, *w03=w+33677, *w04=w+33732, *w05=w+33821, *w06=w+33910, *w07=w+33999, *w08=w+34088, *w09=w+34177, *w10=w+34266, *w11=w+34355;
  casadi_real *w12=w+34444, *w13=w+34533, *w14=w+34622, *w15=w+34711, *w16=w+34800, *w17=w+34889, *w18=w+34978, *w19=w+35067, *w20=w+35156, *w21=w+35245, *w22=w+35334, *w23=w+35423;
  casadi_real *w24=w+35512, *w25=w+35601, *w26=w+35690, *w27=w+35779, *w28=w+35868, *w29=w+35957, *w30=w+36046, *w31=w+36135, *w32=w+36224, *w33=w+36313, *w34=w+36402, *w35=w+36491;
  casadi_real *w36=w+36580, *w37=w+36669, *w38=w+36758, *w39=w+36847, *w40=w+36936, *w41=w+37025, *w42=w+37114, *w43=w+37203, *w44=w+37292, *w45=w+37381, *w46=w+37470, *w47=w+37559;
  casadi_real *w48=w+37648, *w49=w+37737, *w50=w+37826, *w51=w+37915, *w52=w+38004, *w53=w+38093;
  const casadi_real **arg1=arg+3, *wr00, *wr02;
  /* #0: @0 = input[0][0] */
  wr00 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w01 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr02 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: {@3, @4} = sample_rk4(@0, @1, @2) */
  arg1[0]=wr00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w04;
  if (casadi_f13(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = step_rk4(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #5: {@3, @5} = sample_rk4_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w05;
  if (casadi_f76(arg1, res1, iw, w, 0)) return 1;
  /* #6: {@0, @6} = sample_rk4_2(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w06;
  if (casadi_f76(arg1, res1, iw, w, 0)) return 1;
  /* #7: {@3, @7} = sample_rk4_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w07;
  if (casadi_f76(arg1, res1, iw, w, 0)) return 1;
  /* #8: {@0, @8} = sample_rk4_2(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w08;
  if (casadi_f76(arg1, res1, iw, w, 0)) return 1;
  /* #9: {@3, @9} = sample_rk4_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w09;
  if (casadi_f76(arg1, res1, iw, w, 0)) return 1;
  /* #10: {@0, @10} = sample_rk4_2(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w10;
  if (casadi_f76(arg1, res1, iw, w, 0)) return 1;
  /* #11: {@3, @11} = sample_rk4_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w11;
  if (casadi_f76(arg1, res1, iw, w, 0)) return 1;
  /* #12: {@0, @12} = sample_rk4_2(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w12;
  if (casadi_f76(arg1, res1, iw, w, 0)) return 1;
  /* #13: {@3, @13} = sample_rk4_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w13;
  if (casadi_f76(arg1, res1, iw, w, 0)) return 1;
  /* #14: {@0, @14} = sample_rk4_2(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w14;
  if (casadi_f76(arg1, res1, iw, w, 0)) return 1;
  /* #15: {@3, @15} = sample_rk4_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w15;
  if (casadi_f76(arg1, res1, iw, w, 0)) return 1;
  /* #16: {@0, @16} = sample_rk4_2(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w16;
  if (casadi_f76(arg1, res1, iw, w, 0)) return 1;
  /* #17: {@3, @17} = sample_rk4_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w17;
  if (casadi_f76(arg1, res1, iw, w, 0)) return 1;
  /* #18: {@0, @18} = sample_rk4_2(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w18;
  if (casadi_f76(arg1, res1, iw, w, 0)) return 1;
  /* #19: {@3, @19} = sample_rk4_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w19;
  if (casadi_f76(arg1, res1, iw, w, 0)) return 1;
  /* #20: {@0, @20} = sample_rk4_2(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w20;
  if (casadi_f76(arg1, res1, iw, w, 0)) return 1;
  /* #21: {@3, @21} = sample_rk4_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w21;
  if (casadi_f76(arg1, res1, iw, w, 0)) return 1;
  /* #22: {@0, @22} = sample_rk4_2(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w22;
  if (casadi_f76(arg1, res1, iw, w, 0)) return 1;
  /* #23: {@3, @23} = sample_rk4_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w23;
  if (casadi_f76(arg1, res1, iw, w, 0)) return 1;
  /* #24: {@0, @24} = sample_rk4_2(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w24;
  if (casadi_f76(arg1, res1, iw, w, 0)) return 1;
  /* #25: {@3, @25} = sample_rk4_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w25;
  if (casadi_f76(arg1, res1, iw, w, 0)) return 1;
  /* #26: {@0, @26} = sample_rk4_2(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w26;
  if (casadi_f76(arg1, res1, iw, w, 0)) return 1;
  /* #27: {@3, @27} = sample_rk4_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w27;
  if (casadi_f76(arg1, res1, iw, w, 0)) return 1;
  /* #28: {@0, @28} = sample_rk4_2(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w28;
  if (casadi_f76(arg1, res1, iw, w, 0)) return 1;
  /* #29: {@3, @29} = sample_rk4_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w29;
  if (casadi_f76(arg1, res1, iw, w, 0)) return 1;
  /* #30: {@0, @30} = sample_rk4_2(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w30;
  if (casadi_f76(arg1, res1, iw, w, 0)) return 1;
  /* #31: {@3, @31} = sample_rk4_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w31;
  if (casadi_f76(arg1, res1, iw, w, 0)) return 1;
  /* #32: {@0, @32} = sample_rk4_2(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w32;
  if (casadi_f76(arg1, res1, iw, w, 0)) return 1;
  /* #33: {@3, @33} = sample_rk4_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w33;
  if (casadi_f76(arg1, res1, iw, w, 0)) return 1;
  /* #34: {@0, @34} = sample_rk4_2(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w34;
  if (casadi_f76(arg1, res1, iw, w, 0)) return 1;
  /* #35: {@3, @35} = sample_rk4_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w35;
  if (casadi_f76(arg1, res1, iw, w, 0)) return 1;
  /* #36: {@0, @36} = sample_rk4_2(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w36;
  if (casadi_f76(arg1, res1, iw, w, 0)) return 1;
  /* #37: {@3, @37} = sample_rk4_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w37;
  if (casadi_f76(arg1, res1, iw, w, 0)) return 1;
  /* #38: {@0, @38} = sample_rk4_2(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w38;
  if (casadi_f76(arg1, res1, iw, w, 0)) return 1;
  /* #39: {@3, @39} = sample_rk4_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w39;
  if (casadi_f76(arg1, res1, iw, w, 0)) return 1;
  /* #40: {@0, @40} = sample_rk4_2(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w40;
  if (casadi_f76(arg1, res1, iw, w, 0)) return 1;
  /* #41: {@3, @41} = sample_rk4_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w41;
  if (casadi_f76(arg1, res1, iw, w, 0)) return 1;
  /* #42: {@0, @42} = sample_rk4_2(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w42;
  if (casadi_f76(arg1, res1, iw, w, 0)) return 1;
  /* #43: {@3, @43} = sample_rk4_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w43;
  if (casadi_f76(arg1, res1, iw, w, 0)) return 1;
  /* #44: {@0, @44} = sample_rk4_2(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w44;
  if (casadi_f76(arg1, res1, iw, w, 0)) return 1;
  /* #45: {@3, @45} = sample_rk4_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w45;
  if (casadi_f76(arg1, res1, iw, w, 0)) return 1;
  /* #46: {@0, @46} = sample_rk4_2(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w46;
  if (casadi_f76(arg1, res1, iw, w, 0)) return 1;
  /* #47: {@3, @47} = sample_rk4_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w47;
  if (casadi_f76(arg1, res1, iw, w, 0)) return 1;
  /* #48: {@0, @48} = sample_rk4_2(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w48;
  if (casadi_f76(arg1, res1, iw, w, 0)) return 1;
  /* #49: {@3, @49} = sample_rk4_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w49;
  if (casadi_f76(arg1, res1, iw, w, 0)) return 1;
  /* #50: {@0, @50} = sample_rk4_2(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w50;
  if (casadi_f76(arg1, res1, iw, w, 0)) return 1;
  /* #51: {@3, @51} = sample_rk4_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w51;
  if (casadi_f76(arg1, res1, iw, w, 0)) return 1;
  /* #52: {@0, @52} = sample_rk4_2(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w52;
  if (casadi_f76(arg1, res1, iw, w, 0)) return 1;
  /* #53: {@3, @53} = sample_rk4_2(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w53;
  if (casadi_f76(arg1, res1, iw, w, 0)) return 1;
  /* #54: output[0][0] = @3 */
  casadi_copy(w03, 55, res[0]);
  /* #55: output[1][0] = @4 */
  casadi_copy(w04, 89, res[1]);
  /* #56: output[1][1] = @5 */
  if (res[1]) casadi_copy(w05, 89, res[1]+89);
  /* #57: output[1][2] = @6 */
  if (res[1]) casadi_copy(w06, 89, res[1]+178);
  /* #58: output[1][3] = @7 */
  if (res[1]) casadi_copy(w07, 89, res[1]+267);
  /* #59: output[1][4] = @8 */
  if (res[1]) casadi_copy(w08, 89, res[1]+356);
  /* #60: output[1][5] = @9 */
  if (res[1]) casadi_copy(w09, 89, res[1]+445);
  /* #61: output[1][6] = @10 */
  if (res[1]) casadi_copy(w10, 89, res[1]+534);
  /* #62: output[1][7] = @11 */
  if (res[1]) casadi_copy(w11, 89, res[1]+623);
  /* #63: output[1][8] = @12 */
  if (res[1]) casadi_copy(w12, 89, res[1]+712);
  /* #64: output[1][9] = @13 */
  if (res[1]) casadi_copy(w13, 89, res[1]+801);
  /* #65: output[1][10] = @14 */
  if (res[1]) casadi_copy(w14, 89, res[1]+890);
  /* #66: output[1][11] = @15 */
  if (res[1]) casadi_copy(w15, 89, res[1]+979);
  /* #67: output[1][12] = @16 */
  if (res[1]) casadi_copy(w16, 89, res[1]+1068);
  /* #68: output[1][13] = @17 */
  if (res[1]) casadi_copy(w17, 89, res[1]+1157);
  /* #69: output[1][14] = @18 */
  if (res[1]) casadi_copy(w18, 89, res[1]+1246);
  /* #70: output[1][15] = @19 */
  if (res[1]) casadi_copy(w19, 89, res[1]+1335);
  /* #71: output[1][16] = @20 */
  if (res[1]) casadi_copy(w20, 89, res[1]+1424);
  /* #72: output[1][17] = @21 */
  if (res[1]) casadi_copy(w21, 89, res[1]+1513);
  /* #73: output[1][18] = @22 */
  if (res[1]) casadi_copy(w22, 89, res[1]+1602);
  /* #74: output[1][19] = @23 */
  if (res[1]) casadi_copy(w23, 89, res[1]+1691);
  /* #75: output[1][20] = @24 */
  if (res[1]) casadi_copy(w24, 89, res[1]+1780);
  /* #76: output[1][21] = @25 */
  if (res[1]) casadi_copy(w25, 89, res[1]+1869);
  /* #77: output[1][22] = @26 */
  if (res[1]) casadi_copy(w26, 89, res[1]+1958);
  /* #78: output[1][23] = @27 */
  if (res[1]) casadi_copy(w27, 89, res[1]+2047);
  /* #79: output[1][24] = @28 */
  if (res[1]) casadi_copy(w28, 89, res[1]+2136);
  /* #80: output[1][25] = @29 */
  if (res[1]) casadi_copy(w29, 89, res[1]+2225);
  /* #81: output[1][26] = @30 */
  if (res[1]) casadi_copy(w30, 89, res[1]+2314);
  /* #82: output[1][27] = @31 */
  if (res[1]) casadi_copy(w31, 89, res[1]+2403);
  /* #83: output[1][28] = @32 */
  if (res[1]) casadi_copy(w32, 89, res[1]+2492);
  /* #84: output[1][29] = @33 */
  if (res[1]) casadi_copy(w33, 89, res[1]+2581);
  /* #85: output[1][30] = @34 */
  if (res[1]) casadi_copy(w34, 89, res[1]+2670);
  /* #86: output[1][31] = @35 */
  if (res[1]) casadi_copy(w35, 89, res[1]+2759);
  /* #87: output[1][32] = @36 */
  if (res[1]) casadi_copy(w36, 89, res[1]+2848);
  /* #88: output[1][33] = @37 */
  if (res[1]) casadi_copy(w37, 89, res[1]+2937);
  /* #89: output[1][34] = @38 */
  if (res[1]) casadi_copy(w38, 89, res[1]+3026);
  /* #90: output[1][35] = @39 */
  if (res[1]) casadi_copy(w39, 89, res[1]+3115);
  /* #91: output[1][36] = @40 */
  if (res[1]) casadi_copy(w40, 89, res[1]+3204);
  /* #92: output[1][37] = @41 */
  if (res[1]) casadi_copy(w41, 89, res[1]+3293);
  /* #93: output[1][38] = @42 */
  if (res[1]) casadi_copy(w42, 89, res[1]+3382);
  /* #94: output[1][39] = @43 */
  if (res[1]) casadi_copy(w43, 89, res[1]+3471);
  /* #95: output[1][40] = @44 */
  if (res[1]) casadi_copy(w44, 89, res[1]+3560);
  /* #96: output[1][41] = @45 */
  if (res[1]) casadi_copy(w45, 89, res[1]+3649);
  /* #97: output[1][42] = @46 */
  if (res[1]) casadi_copy(w46, 89, res[1]+3738);
  /* #98: output[1][43] = @47 */
  if (res[1]) casadi_copy(w47, 89, res[1]+3827);
  /* #99: output[1][44] = @48 */
  if (res[1]) casadi_copy(w48, 89, res[1]+3916);
  /* #100: output[1][45] = @49 */
  if (res[1]) casadi_copy(w49, 89, res[1]+4005);
  /* #101: output[1][46] = @50 */
  if (res[1]) casadi_copy(w50, 89, res[1]+4094);
  /* #102: output[1][47] = @51 */
  if (res[1]) casadi_copy(w51, 89, res[1]+4183);
  /* #103: output[1][48] = @52 */
  if (res[1]) casadi_copy(w52, 89, res[1]+4272);
  /* #104: output[1][49] = @53 */
  if (res[1]) casadi_copy(w53, 89, res[1]+4361);
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_rk4_2(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f75(arg, res, iw, w, mem);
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
    case 0: return casadi_s4;
    case 1: return casadi_s0;
    case 2: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* chunk_rk4_2_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s4;
    case 1: return casadi_s6;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int chunk_rk4_2_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 35;
  if (sz_res) *sz_res = 15;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 38182;
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_rk4_2_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 35*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 15*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 38182*sizeof(casadi_real);
  return 0;
}

/* steps_rk4_2:(carry[55],dt,parameters[8231])->(carry_next[55]) */
static int casadi_f78(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+25063, w1, *w3=w+25118;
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
  casadi_copy(w0, 55, res[0]);
  return 0;
}

/* sample_rk4_3:(carry[55],dt,parameters[8231])->(carry_next[55],row[89]) */
static int casadi_f79(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *w0=w+33405, w1, *w3=w+33460, *w4=w+33515;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: {@3, @4} = sample_rk4(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  res1[1]=w4;
  if (casadi_f13(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = steps_rk4_2(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f78(arg1, res1, iw, w, 0)) return 1;
  /* #5: output[0][0] = @0 */
  casadi_copy(w0, 55, res[0]);
  /* #6: output[1][0] = @4 */
  casadi_copy(w4, 89, res[1]);
  return 0;
}

/* chunk_rk4_3:(carry[55],dt,parameters[8231])->(carry_end[55],samples[89x50]) */
static int casadi_f77(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *w00=w+41836, w01, *w03=w+41891, *w04=w+41946, *w05=w+42035, *w06=w+42124, *w07=w+42213, *w08=w+42302, *w09=w+42391, *w10=w+42480, *w11=w+42569;
  casadi_real *w12=w+42658, *w13=w+42747, *w14=w+42836, *w15=w+42925, *w16=w+43014, *w17=w+43103, *w18=w+43192, *w19=w+43281, *w20=w+43370, *w21=w+43459, *w22=w+43548, *w23=w+43637;
  casadi_real *w24=w+43726, *w25=w+43815, *w26=w+43904, *w27=w+43993, *w28=w+44082, *w29=w+44171, *w30=w+44260, *w31=w+44349, *w32=w+44438, *w33=w+44527, *w34=w+44616, *w35=w+44705;
  casadi_real *w36=w+44794, *w37=w+44883, *w38=w+44972, *w39=w+45061, *w40=w+45150, *w41=w+45239, *w42=w+45328, *w43=w+45417, *w44=w+45506, *w45=w+45595, *w46=w+45684, *w47=w+45773;
  casadi_real *w48=w+45862, *w49=w+45951, *w50=w+46040, *w51=w+46129, *w52=w+46218, *w53=w+46307;
  const casadi_real **arg1=arg+3, *wr00, *wr02;
  /* #0: @0 = input[0][0] */
  wr00 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w01 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr02 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: {@3, @4} = sample_rk4(@0, @1, @2) */
  arg1[0]=wr00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w04;
  if (casadi_f13(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = steps_rk4_2(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  if (casadi_f78(arg1, res1, iw, w, 0)) return 1;
  /* #5: {@3, @5} = sample_rk4_3(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w05;
  if (casadi_f79(arg1, res1, iw, w, 0)) return 1;
  /* #6: {@0, @6} = sample_rk4_3(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w06;
  if (casadi_f79(arg1, res1, iw, w, 0)) return 1;
  /* #7: {@3, @7} = sample_rk4_3(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w07;
  if (casadi_f79(arg1, res1, iw, w, 0)) return 1;
  /* #8: {@0, @8} = sample_rk4_3(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w08;
  if (casadi_f79(arg1, res1, iw, w, 0)) return 1;
  /* #9: {@3, @9} = sample_rk4_3(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w09;
  if (casadi_f79(arg1, res1, iw, w, 0)) return 1;
  /* #10: {@0, @10} = sample_rk4_3(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w10;
  if (casadi_f79(arg1, res1, iw, w, 0)) return 1;
  /* #11: {@3, @11} = sample_rk4_3(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w11;
  if (casadi_f79(arg1, res1, iw, w, 0)) return 1;
  /* #12: {@0, @12} = sample_rk4_3(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w12;
  if (casadi_f79(arg1, res1, iw, w, 0)) return 1;
  /* #13: {@3, @13} = sample_rk4_3(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w13;
  if (casadi_f79(arg1, res1, iw, w, 0)) return 1;
  /* #14: {@0, @14} = sample_rk4_3(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w14;
  if (casadi_f79(arg1, res1, iw, w, 0)) return 1;
  /* #15: {@3, @15} = sample_rk4_3(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w15;
  if (casadi_f79(arg1, res1, iw, w, 0)) return 1;
  /* #16: {@0, @16} = sample_rk4_3(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w16;
  if (casadi_f79(arg1, res1, iw, w, 0)) return 1;
  /* #17: {@3, @17} = sample_rk4_3(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w17;
  if (casadi_f79(arg1, res1, iw, w, 0)) return 1;
  /* #18: {@0, @18} = sample_rk4_3(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w18;
  if (casadi_f79(arg1, res1, iw, w, 0)) return 1;
  /* #19: {@3, @19} = sample_rk4_3(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w19;
  if (casadi_f79(arg1, res1, iw, w, 0)) return 1;
  /* #20: {@0, @20} = sample_rk4_3(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w20;
  if (casadi_f79(arg1, res1, iw, w, 0)) return 1;
  /* #21: {@3, @21} = sample_rk4_3(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w21;
  if (casadi_f79(arg1, res1, iw, w, 0)) return 1;
  /* #22: {@0, @22} = sample_rk4_3(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w22;
  if (casadi_f79(arg1, res1, iw, w, 0)) return 1;
  /* #23: {@3, @23} = sample_rk4_3(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w23;
  if (casadi_f79(arg1, res1, iw, w, 0)) return 1;
  /* #24: {@0, @24} = sample_rk4_3(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w24;
  if (casadi_f79(arg1, res1, iw, w, 0)) return 1;
  /* #25: {@3, @25} = sample_rk4_3(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w25;
  if (casadi_f79(arg1, res1, iw, w, 0)) return 1;
  /* #26: {@0, @26} = sample_rk4_3(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w26;
  if (casadi_f79(arg1, res1, iw, w, 0)) return 1;
  /* #27: {@3, @27} = sample_rk4_3(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w27;
  if (casadi_f79(arg1, res1, iw, w, 0)) return 1;
  /* #28: {@0, @28} = sample_rk4_3(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w28;
  if (casadi_f79(arg1, res1, iw, w, 0)) return 1;
  /* #29: {@3, @29} = sample_rk4_3(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w29;
  if (casadi_f79(arg1, res1, iw, w, 0)) return 1;
  /* #30: {@0, @30} = sample_rk4_3(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w30;
  if (casadi_f79(arg1, res1, iw, w, 0)) return 1;
  /* #31: {@3, @31} = sample_rk4_3(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w31;
  if (casadi_f79(arg1, res1, iw, w, 0)) return 1;
  /* #32: {@0, @32} = sample_rk4_3(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w32;
  if (casadi_f79(arg1, res1, iw, w, 0)) return 1;
  /* #33: {@3, @33} = sample_rk4_3(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w33;
  if (casadi_f79(arg1, res1, iw, w, 0)) return 1;
  /* #34: {@0, @34} = sample_rk4_3(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w34;
  if (casadi_f79(arg1, res1, iw, w, 0)) return 1;
  /* #35: {@3, @35} = sample_rk4_3(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w35;
  if (casadi_f79(arg1, res1, iw, w, 0)) return 1;
  /* #36: {@0, @36} = sample_rk4_3(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w36;
  if (casadi_f79(arg1, res1, iw, w, 0)) return 1;
  /* #37: {@3, @37} = sample_rk4_3(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w37;
  if (casadi_f79(arg1, res1, iw, w, 0)) return 1;
  /* #38: {@0, @38} = sample_rk4_3(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w38;
  if (casadi_f79(arg1, res1, iw, w, 0)) return 1;
  /* #39: {@3, @39} = sample_rk4_3(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w39;
  if (casadi_f79(arg1, res1, iw, w, 0)) return 1;
  /* #40: {@0, @40} = sample_rk4_3(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w40;
  if (casadi_f79(arg1, res1, iw, w, 0)) return 1;
  /* #41: {@3, @41} = sample_rk4_3(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w41;
  if (casadi_f79(arg1, res1, iw, w, 0)) return 1;
  /* #42: {@0, @42} = sample_rk4_3(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w42;
  if (casadi_f79(arg1, res1, iw, w, 0)) return 1;
  /* #43: {@3, @43} = sample_rk4_3(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w43;
  if (casadi_f79(arg1, res1, iw, w, 0)) return 1;
  /* #44: {@0, @44} = sample_rk4_3(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w44;
  if (casadi_f79(arg1, res1, iw, w, 0)) return 1;
  /* #45: {@3, @45} = sample_rk4_3(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w45;
  if (casadi_f79(arg1, res1, iw, w, 0)) return 1;
  /* #46: {@0, @46} = sample_rk4_3(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w46;
  if (casadi_f79(arg1, res1, iw, w, 0)) return 1;
  /* #47: {@3, @47} = sample_rk4_3(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w47;
  if (casadi_f79(arg1, res1, iw, w, 0)) return 1;
  /* #48: {@0, @48} = sample_rk4_3(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w48;
  if (casadi_f79(arg1, res1, iw, w, 0)) return 1;
  /* #49: {@3, @49} = sample_rk4_3(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w49;
  if (casadi_f79(arg1, res1, iw, w, 0)) return 1;
  /* #50: {@0, @50} = sample_rk4_3(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w50;
  if (casadi_f79(arg1, res1, iw, w, 0)) return 1;
  /* #51: {@3, @51} = sample_rk4_3(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w51;
  if (casadi_f79(arg1, res1, iw, w, 0)) return 1;
  /* #52: {@0, @52} = sample_rk4_3(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w52;
  if (casadi_f79(arg1, res1, iw, w, 0)) return 1;
  /* #53: {@3, @53} = sample_rk4_3(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w53;
  if (casadi_f79(arg1, res1, iw, w, 0)) return 1;
  /* #54: output[0][0] = @3 */
  casadi_copy(w03, 55, res[0]);
  /* #55: output[1][0] = @4 */
  casadi_copy(w04, 89, res[1]);
  /* #56: output[1][1] = @5 */
  if (res[1]) casadi_copy(w05, 89, res[1]+89);
  /* #57: output[1][2] = @6 */
  if (res[1]) casadi_copy(w06, 89, res[1]+178);
  /* #58: output[1][3] = @7 */
  if (res[1]) casadi_copy(w07, 89, res[1]+267);
  /* #59: output[1][4] = @8 */
  if (res[1]) casadi_copy(w08, 89, res[1]+356);
  /* #60: output[1][5] = @9 */
  if (res[1]) casadi_copy(w09, 89, res[1]+445);
  /* #61: output[1][6] = @10 */
  if (res[1]) casadi_copy(w10, 89, res[1]+534);
  /* #62: output[1][7] = @11 */
  if (res[1]) casadi_copy(w11, 89, res[1]+623);
  /* #63: output[1][8] = @12 */
  if (res[1]) casadi_copy(w12, 89, res[1]+712);
  /* #64: output[1][9] = @13 */
  if (res[1]) casadi_copy(w13, 89, res[1]+801);
  /* #65: output[1][10] = @14 */
  if (res[1]) casadi_copy(w14, 89, res[1]+890);
  /* #66: output[1][11] = @15 */
  if (res[1]) casadi_copy(w15, 89, res[1]+979);
  /* #67: output[1][12] = @16 */
  if (res[1]) casadi_copy(w16, 89, res[1]+1068);
  /* #68: output[1][13] = @17 */
  if (res[1]) casadi_copy(w17, 89, res[1]+1157);
  /* #69: output[1][14] = @18 */
  if (res[1]) casadi_copy(w18, 89, res[1]+1246);
  /* #70: output[1][15] = @19 */
  if (res[1]) casadi_copy(w19, 89, res[1]+1335);
  /* #71: output[1][16] = @20 */
  if (res[1]) casadi_copy(w20, 89, res[1]+1424);
  /* #72: output[1][17] = @21 */
  if (res[1]) casadi_copy(w21, 89, res[1]+1513);
  /* #73: output[1][18] = @22 */
  if (res[1]) casadi_copy(w22, 89, res[1]+1602);
  /* #74: output[1][19] = @23 */
  if (res[1]) casadi_copy(w23, 89, res[1]+1691);
  /* #75: output[1][20] = @24 */
  if (res[1]) casadi_copy(w24, 89, res[1]+1780);
  /* #76: output[1][21] = @25 */
  if (res[1]) casadi_copy(w25, 89, res[1]+1869);
  /* #77: output[1][22] = @26 */
  if (res[1]) casadi_copy(w26, 89, res[1]+1958);
  /* #78: output[1][23] = @27 */
  if (res[1]) casadi_copy(w27, 89, res[1]+2047);
  /* #79: output[1][24] = @28 */
  if (res[1]) casadi_copy(w28, 89, res[1]+2136);
  /* #80: output[1][25] = @29 */
  if (res[1]) casadi_copy(w29, 89, res[1]+2225);
  /* #81: output[1][26] = @30 */
  if (res[1]) casadi_copy(w30, 89, res[1]+2314);
  /* #82: output[1][27] = @31 */
  if (res[1]) casadi_copy(w31, 89, res[1]+2403);
  /* #83: output[1][28] = @32 */
  if (res[1]) casadi_copy(w32, 89, res[1]+2492);
  /* #84: output[1][29] = @33 */
  if (res[1]) casadi_copy(w33, 89, res[1]+2581);
  /* #85: output[1][30] = @34 */
  if (res[1]) casadi_copy(w34, 89, res[1]+2670);
  /* #86: output[1][31] = @35 */
  if (res[1]) casadi_copy(w35, 89, res[1]+2759);
  /* #87: output[1][32] = @36 */
  if (res[1]) casadi_copy(w36, 89, res[1]+2848);
  /* #88: output[1][33] = @37 */
  if (res[1]) casadi_copy(w37, 89, res[1]+2937);
  /* #89: output[1][34] = @38 */
  if (res[1]) casadi_copy(w38, 89, res[1]+3026);
  /* #90: output[1][35] = @39 */
  if (res[1]) casadi_copy(w39, 89, res[1]+3115);
  /* #91: output[1][36] = @40 */
  if (res[1]) casadi_copy(w40, 89, res[1]+3204);
  /* #92: output[1][37] = @41 */
  if (res[1]) casadi_copy(w41, 89, res[1]+3293);
  /* #93: output[1][38] = @42 */
  if (res[1]) casadi_copy(w42, 89, res[1]+3382);
  /* #94: output[1][39] = @43 */
  if (res[1]) casadi_copy(w43, 89, res[1]+3471);
  /* #95: output[1][40] = @44 */
  if (res[1]) casadi_copy(w44, 89, res[1]+3560);
  /* #96: output[1][41] = @45 */
  if (res[1]) casadi_copy(w45, 89, res[1]+3649);
  /* #97: output[1][42] = @46 */
  if (res[1]) casadi_copy(w46, 89, res[1]+3738);
  /* #98: output[1][43] = @47 */
  if (res[1]) casadi_copy(w47, 89, res[1]+3827);
  /* #99: output[1][44] = @48 */
  if (res[1]) casadi_copy(w48, 89, res[1]+3916);
  /* #100: output[1][45] = @49 */
  if (res[1]) casadi_copy(w49, 89, res[1]+4005);
  /* #101: output[1][46] = @50 */
  if (res[1]) casadi_copy(w50, 89, res[1]+4094);
  /* #102: output[1][47] = @51 */
  if (res[1]) casadi_copy(w51, 89, res[1]+4183);
  /* #103: output[1][48] = @52 */
  if (res[1]) casadi_copy(w52, 89, res[1]+4272);
  /* #104: output[1][49] = @53 */
  if (res[1]) casadi_copy(w53, 89, res[1]+4361);
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_rk4_3(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f77(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int chunk_rk4_3_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void chunk_rk4_3_release(int mem) {
}

CASADI_SYMBOL_EXPORT void chunk_rk4_3_incref(void) {
}

CASADI_SYMBOL_EXPORT void chunk_rk4_3_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int chunk_rk4_3_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int chunk_rk4_3_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real chunk_rk4_3_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* chunk_rk4_3_name_in(casadi_int i) {
  switch (i) {
    case 0: return "carry";
    case 1: return "dt";
    case 2: return "parameters";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* chunk_rk4_3_name_out(casadi_int i) {
  switch (i) {
    case 0: return "carry_end";
    case 1: return "samples";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* chunk_rk4_3_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s4;
    case 1: return casadi_s0;
    case 2: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* chunk_rk4_3_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s4;
    case 1: return casadi_s6;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int chunk_rk4_3_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 38;
  if (sz_res) *sz_res = 15;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 46396;
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_rk4_3_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 38*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 15*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 46396*sizeof(casadi_real);
  return 0;
}

/* steps_rk4_3:(carry[55],dt,parameters[8231])->(carry_next[55]) */
static int casadi_f81(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+25063, w1, *w3=w+25118;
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
  /* #5: @3 = step_rk4(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #6: output[0][0] = @3 */
  casadi_copy(w3, 55, res[0]);
  return 0;
}

/* sample_rk4_4:(carry[55],dt,parameters[8231])->(carry_next[55],row[89]) */
static int casadi_f82(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *w0=w+33405, w1, *w3=w+33460, *w4=w+33515;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: {@3, @4} = sample_rk4(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  res1[1]=w4;
  if (casadi_f13(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = steps_rk4_3(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f81(arg1, res1, iw, w, 0)) return 1;
  /* #5: output[0][0] = @0 */
  casadi_copy(w0, 55, res[0]);
  /* #6: output[1][0] = @4 */
  casadi_copy(w4, 89, res[1]);
  return 0;
}

/* chunk_rk4_4:(carry[55],dt,parameters[8231])->(carry_end[55],samples[89x50]) */
static int casadi_f80(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *w00=w+41836, w01, *w03=w+41891, *w04=w+41946, *w05=w+42035, *w06=w+42124, *w07=w+42213, *w08=w+42302, *w09=w+42391, *w10=w+42480, *w11=w+42569;
  casadi_real *w12=w+42658, *w13=w+42747, *w14=w+42836, *w15=w+42925, *w16=w+43014, *w17=w+43103, *w18=w+43192, *w19=w+43281, *w20=w+43370, *w21=w+43459, *w22=w+43548, *w23=w+43637;
  casadi_real *w24=w+43726, *w25=w+43815, *w26=w+43904, *w27=w+43993, *w28=w+44082, *w29=w+44171, *w30=w+44260, *w31=w+44349, *w32=w+44438, *w33=w+44527, *w34=w+44616, *w35=w+44705;
  casadi_real *w36=w+44794, *w37=w+44883, *w38=w+44972, *w39=w+45061, *w40=w+45150, *w41=w+45239, *w42=w+45328, *w43=w+45417, *w44=w+45506, *w45=w+45595, *w46=w+45684, *w47=w+45773;
  casadi_real *w48=w+45862, *w49=w+45951, *w50=w+46040, *w51=w+46129, *w52=w+46218, *w53=w+46307;
  const casadi_real **arg1=arg+3, *wr00, *wr02;
  /* #0: @0 = input[0][0] */
  wr00 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w01 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr02 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: {@3, @4} = sample_rk4(@0, @1, @2) */
  arg1[0]=wr00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w04;
  if (casadi_f13(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = steps_rk4_3(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  if (casadi_f81(arg1, res1, iw, w, 0)) return 1;
  /* #5: {@3, @5} = sample_rk4_4(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w05;
  if (casadi_f82(arg1, res1, iw, w, 0)) return 1;
  /* #6: {@0, @6} = sample_rk4_4(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w06;
  if (casadi_f82(arg1, res1, iw, w, 0)) return 1;
  /* #7: {@3, @7} = sample_rk4_4(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w07;
  if (casadi_f82(arg1, res1, iw, w, 0)) return 1;
  /* #8: {@0, @8} = sample_rk4_4(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w08;
  if (casadi_f82(arg1, res1, iw, w, 0)) return 1;
  /* #9: {@3, @9} = sample_rk4_4(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w09;
  if (casadi_f82(arg1, res1, iw, w, 0)) return 1;
  /* #10: {@0, @10} = sample_rk4_4(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w10;
  if (casadi_f82(arg1, res1, iw, w, 0)) return 1;
  /* #11: {@3, @11} = sample_rk4_4(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w11;
  if (casadi_f82(arg1, res1, iw, w, 0)) return 1;
  /* #12: {@0, @12} = sample_rk4_4(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w12;
  if (casadi_f82(arg1, res1, iw, w, 0)) return 1;
  /* #13: {@3, @13} = sample_rk4_4(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w13;
  if (casadi_f82(arg1, res1, iw, w, 0)) return 1;
  /* #14: {@0, @14} = sample_rk4_4(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w14;
  if (casadi_f82(arg1, res1, iw, w, 0)) return 1;
  /* #15: {@3, @15} = sample_rk4_4(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w15;
  if (casadi_f82(arg1, res1, iw, w, 0)) return 1;
  /* #16: {@0, @16} = sample_rk4_4(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w16;
  if (casadi_f82(arg1, res1, iw, w, 0)) return 1;
  /* #17: {@3, @17} = sample_rk4_4(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w17;
  if (casadi_f82(arg1, res1, iw, w, 0)) return 1;
  /* #18: {@0, @18} = sample_rk4_4(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w18;
  if (casadi_f82(arg1, res1, iw, w, 0)) return 1;
  /* #19: {@3, @19} = sample_rk4_4(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w19;
  if (casadi_f82(arg1, res1, iw, w, 0)) return 1;
  /* #20: {@0, @20} = sample_rk4_4(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w20;
  if (casadi_f82(arg1, res1, iw, w, 0)) return 1;
  /* #21: {@3, @21} = sample_rk4_4(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w21;
  if (casadi_f82(arg1, res1, iw, w, 0)) return 1;
  /* #22: {@0, @22} = sample_rk4_4(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w22;
  if (casadi_f82(arg1, res1, iw, w, 0)) return 1;
  /* #23: {@3, @23} = sample_rk4_4(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w23;
  if (casadi_f82(arg1, res1, iw, w, 0)) return 1;
  /* #24: {@0, @24} = sample_rk4_4(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w24;
  if (casadi_f82(arg1, res1, iw, w, 0)) return 1;
  /* #25: {@3, @25} = sample_rk4_4(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w25;
  if (casadi_f82(arg1, res1, iw, w, 0)) return 1;
  /* #26: {@0, @26} = sample_rk4_4(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w26;
  if (casadi_f82(arg1, res1, iw, w, 0)) return 1;
  /* #27: {@3, @27} = sample_rk4_4(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w27;
  if (casadi_f82(arg1, res1, iw, w, 0)) return 1;
  /* #28: {@0, @28} = sample_rk4_4(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w28;
  if (casadi_f82(arg1, res1, iw, w, 0)) return 1;
  /* #29: {@3, @29} = sample_rk4_4(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w29;
  if (casadi_f82(arg1, res1, iw, w, 0)) return 1;
  /* #30: {@0, @30} = sample_rk4_4(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w30;
  if (casadi_f82(arg1, res1, iw, w, 0)) return 1;
  /* #31: {@3, @31} = sample_rk4_4(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w31;
  if (casadi_f82(arg1, res1, iw, w, 0)) return 1;
  /* #32: {@0, @32} = sample_rk4_4(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w32;
  if (casadi_f82(arg1, res1, iw, w, 0)) return 1;
  /* #33: {@3, @33} = sample_rk4_4(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w33;
  if (casadi_f82(arg1, res1, iw, w, 0)) return 1;
  /* #34: {@0, @34} = sample_rk4_4(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w34;
  if (casadi_f82(arg1, res1, iw, w, 0)) return 1;
  /* #35: {@3, @35} = sample_rk4_4(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w35;
  if (casadi_f82(arg1, res1, iw, w, 0)) return 1;
  /* #36: {@0, @36} = sample_rk4_4(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w36;
  if (casadi_f82(arg1, res1, iw, w, 0)) return 1;
  /* #37: {@3, @37} = sample_rk4_4(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w37;
  if (casadi_f82(arg1, res1, iw, w, 0)) return 1;
  /* #38: {@0, @38} = sample_rk4_4(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w38;
  if (casadi_f82(arg1, res1, iw, w, 0)) return 1;
  /* #39: {@3, @39} = sample_rk4_4(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w39;
  if (casadi_f82(arg1, res1, iw, w, 0)) return 1;
  /* #40: {@0, @40} = sample_rk4_4(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w40;
  if (casadi_f82(arg1, res1, iw, w, 0)) return 1;
  /* #41: {@3, @41} = sample_rk4_4(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w41;
  if (casadi_f82(arg1, res1, iw, w, 0)) return 1;
  /* #42: {@0, @42} = sample_rk4_4(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w42;
  if (casadi_f82(arg1, res1, iw, w, 0)) return 1;
  /* #43: {@3, @43} = sample_rk4_4(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w43;
  if (casadi_f82(arg1, res1, iw, w, 0)) return 1;
  /* #44: {@0, @44} = sample_rk4_4(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w44;
  if (casadi_f82(arg1, res1, iw, w, 0)) return 1;
  /* #45: {@3, @45} = sample_rk4_4(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w45;
  if (casadi_f82(arg1, res1, iw, w, 0)) return 1;
  /* #46: {@0, @46} = sample_rk4_4(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w46;
  if (casadi_f82(arg1, res1, iw, w, 0)) return 1;
  /* #47: {@3, @47} = sample_rk4_4(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w47;
  if (casadi_f82(arg1, res1, iw, w, 0)) return 1;
  /* #48: {@0, @48} = sample_rk4_4(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w48;
  if (casadi_f82(arg1, res1, iw, w, 0)) return 1;
  /* #49: {@3, @49} = sample_rk4_4(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w49;
  if (casadi_f82(arg1, res1, iw, w, 0)) return 1;
  /* #50: {@0, @50} = sample_rk4_4(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w50;
  if (casadi_f82(arg1, res1, iw, w, 0)) return 1;
  /* #51: {@3, @51} = sample_rk4_4(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w51;
  if (casadi_f82(arg1, res1, iw, w, 0)) return 1;
  /* #52: {@0, @52} = sample_rk4_4(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w52;
  if (casadi_f82(arg1, res1, iw, w, 0)) return 1;
  /* #53: {@3, @53} = sample_rk4_4(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w53;
  if (casadi_f82(arg1, res1, iw, w, 0)) return 1;
  /* #54: output[0][0] = @3 */
  casadi_copy(w03, 55, res[0]);
  /* #55: output[1][0] = @4 */
  casadi_copy(w04, 89, res[1]);
  /* #56: output[1][1] = @5 */
  if (res[1]) casadi_copy(w05, 89, res[1]+89);
  /* #57: output[1][2] = @6 */
  if (res[1]) casadi_copy(w06, 89, res[1]+178);
  /* #58: output[1][3] = @7 */
  if (res[1]) casadi_copy(w07, 89, res[1]+267);
  /* #59: output[1][4] = @8 */
  if (res[1]) casadi_copy(w08, 89, res[1]+356);
  /* #60: output[1][5] = @9 */
  if (res[1]) casadi_copy(w09, 89, res[1]+445);
  /* #61: output[1][6] = @10 */
  if (res[1]) casadi_copy(w10, 89, res[1]+534);
  /* #62: output[1][7] = @11 */
  if (res[1]) casadi_copy(w11, 89, res[1]+623);
  /* #63: output[1][8] = @12 */
  if (res[1]) casadi_copy(w12, 89, res[1]+712);
  /* #64: output[1][9] = @13 */
  if (res[1]) casadi_copy(w13, 89, res[1]+801);
  /* #65: output[1][10] = @14 */
  if (res[1]) casadi_copy(w14, 89, res[1]+890);
  /* #66: output[1][11] = @15 */
  if (res[1]) casadi_copy(w15, 89, res[1]+979);
  /* #67: output[1][12] = @16 */
  if (res[1]) casadi_copy(w16, 89, res[1]+1068);
  /* #68: output[1][13] = @17 */
  if (res[1]) casadi_copy(w17, 89, res[1]+1157);
  /* #69: output[1][14] = @18 */
  if (res[1]) casadi_copy(w18, 89, res[1]+1246);
  /* #70: output[1][15] = @19 */
  if (res[1]) casadi_copy(w19, 89, res[1]+1335);
  /* #71: output[1][16] = @20 */
  if (res[1]) casadi_copy(w20, 89, res[1]+1424);
  /* #72: output[1][17] = @21 */
  if (res[1]) casadi_copy(w21, 89, res[1]+1513);
  /* #73: output[1][18] = @22 */
  if (res[1]) casadi_copy(w22, 89, res[1]+1602);
  /* #74: output[1][19] = @23 */
  if (res[1]) casadi_copy(w23, 89, res[1]+1691);
  /* #75: output[1][20] = @24 */
  if (res[1]) casadi_copy(w24, 89, res[1]+1780);
  /* #76: output[1][21] = @25 */
  if (res[1]) casadi_copy(w25, 89, res[1]+1869);
  /* #77: output[1][22] = @26 */
  if (res[1]) casadi_copy(w26, 89, res[1]+1958);
  /* #78: output[1][23] = @27 */
  if (res[1]) casadi_copy(w27, 89, res[1]+2047);
  /* #79: output[1][24] = @28 */
  if (res[1]) casadi_copy(w28, 89, res[1]+2136);
  /* #80: output[1][25] = @29 */
  if (res[1]) casadi_copy(w29, 89, res[1]+2225);
  /* #81: output[1][26] = @30 */
  if (res[1]) casadi_copy(w30, 89, res[1]+2314);
  /* #82: output[1][27] = @31 */
  if (res[1]) casadi_copy(w31, 89, res[1]+2403);
  /* #83: output[1][28] = @32 */
  if (res[1]) casadi_copy(w32, 89, res[1]+2492);
  /* #84: output[1][29] = @33 */
  if (res[1]) casadi_copy(w33, 89, res[1]+2581);
  /* #85: output[1][30] = @34 */
  if (res[1]) casadi_copy(w34, 89, res[1]+2670);
  /* #86: output[1][31] = @35 */
  if (res[1]) casadi_copy(w35, 89, res[1]+2759);
  /* #87: output[1][32] = @36 */
  if (res[1]) casadi_copy(w36, 89, res[1]+2848);
  /* #88: output[1][33] = @37 */
  if (res[1]) casadi_copy(w37, 89, res[1]+2937);
  /* #89: output[1][34] = @38 */
  if (res[1]) casadi_copy(w38, 89, res[1]+3026);
  /* #90: output[1][35] = @39 */
  if (res[1]) casadi_copy(w39, 89, res[1]+3115);
  /* #91: output[1][36] = @40 */
  if (res[1]) casadi_copy(w40, 89, res[1]+3204);
  /* #92: output[1][37] = @41 */
  if (res[1]) casadi_copy(w41, 89, res[1]+3293);
  /* #93: output[1][38] = @42 */
  if (res[1]) casadi_copy(w42, 89, res[1]+3382);
  /* #94: output[1][39] = @43 */
  if (res[1]) casadi_copy(w43, 89, res[1]+3471);
  /* #95: output[1][40] = @44 */
  if (res[1]) casadi_copy(w44, 89, res[1]+3560);
  /* #96: output[1][41] = @45 */
  if (res[1]) casadi_copy(w45, 89, res[1]+3649);
  /* #97: output[1][42] = @46 */
  if (res[1]) casadi_copy(w46, 89, res[1]+3738);
  /* #98: output[1][43] = @47 */
  if (res[1]) casadi_copy(w47, 89, res[1]+3827);
  /* #99: output[1][44] = @48 */
  if (res[1]) casadi_copy(w48, 89, res[1]+3916);
  /* #100: output[1][45] = @49 */
  if (res[1]) casadi_copy(w49, 89, res[1]+4005);
  /* #101: output[1][46] = @50 */
  if (res[1]) casadi_copy(w50, 89, res[1]+4094);
  /* #102: output[1][47] = @51 */
  if (res[1]) casadi_copy(w51, 89, res[1]+4183);
  /* #103: output[1][48] = @52 */
  if (res[1]) casadi_copy(w52, 89, res[1]+4272);
  /* #104: output[1][49] = @53 */
  if (res[1]) casadi_copy(w53, 89, res[1]+4361);
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_rk4_4(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f80(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int chunk_rk4_4_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void chunk_rk4_4_release(int mem) {
}

CASADI_SYMBOL_EXPORT void chunk_rk4_4_incref(void) {
}

CASADI_SYMBOL_EXPORT void chunk_rk4_4_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int chunk_rk4_4_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int chunk_rk4_4_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real chunk_rk4_4_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* chunk_rk4_4_name_in(casadi_int i) {
  switch (i) {
    case 0: return "carry";
    case 1: return "dt";
    case 2: return "parameters";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* chunk_rk4_4_name_out(casadi_int i) {
  switch (i) {
    case 0: return "carry_end";
    case 1: return "samples";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* chunk_rk4_4_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s4;
    case 1: return casadi_s0;
    case 2: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* chunk_rk4_4_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s4;
    case 1: return casadi_s6;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int chunk_rk4_4_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 38;
  if (sz_res) *sz_res = 15;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 46396;
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_rk4_4_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 38*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 15*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 46396*sizeof(casadi_real);
  return 0;
}

/* steps_rk4_2:(carry[55],dt,parameters[8231])->(carry_next[55]) */
static int casadi_f85(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+25063, w1, *w3=w+25118;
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
  casadi_copy(w0, 55, res[0]);
  return 0;
}

/* steps_rk4_4:(carry[55],dt,parameters[8231])->(carry_next[55]) */
static int casadi_f84(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+33405, w1, *w3=w+33460;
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
  if (casadi_f85(arg1, res1, iw, w, 0)) return 1;
  /* #6: output[0][0] = @3 */
  casadi_copy(w3, 55, res[0]);
  return 0;
}

/* sample_rk4_5:(carry[55],dt,parameters[8231])->(carry_next[55],row[89]) */
static int casadi_f86(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *w0=w+41747, w1, *w3=w+41802, *w4=w+41857;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: {@3, @4} = sample_rk4(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  res1[1]=w4;
  if (casadi_f13(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = steps_rk4_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f84(arg1, res1, iw, w, 0)) return 1;
  /* #5: output[0][0] = @0 */
  casadi_copy(w0, 55, res[0]);
  /* #6: output[1][0] = @4 */
  casadi_copy(w4, 89, res[1]);
  return 0;
}

/* chunk_rk4_5:(carry[55],dt,parameters[8231])->(carry_end[55],samples[89x50]) */
static int casadi_f83(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *w00=w+50178, w01, *w03=w+50233, *w04=w+50288, *w05=w+50377, *w06=w+50466, *w07=w+50555, *w08=w+50644, *w09=w+50733, *w10=w+50822, *w11=w+50911;
  casadi_real *w12=w+51000, *w13=w+51089, *w14=w+51178, *w15=w+51267, *w16=w+51356, *w17=w+51445, *w18=w+51534, *w19=w+51623, *w20=w+51712, *w21=w+51801, *w22=w+51890, *w23=w+51979;
  casadi_real *w24=w+52068, *w25=w+52157, *w26=w+52246, *w27=w+52335, *w28=w+52424, *w29=w+52513, *w30=w+52602, *w31=w+52691, *w32=w+52780, *w33=w+52869, *w34=w+52958, *w35=w+53047;
  casadi_real *w36=w+53136, *w37=w+53225, *w38=w+53314, *w39=w+53403, *w40=w+53492, *w41=w+53581, *w42=w+53670, *w43=w+53759, *w44=w+53848, *w45=w+53937, *w46=w+54026, *w47=w+54115;
  casadi_real *w48=w+54204, *w49=w+54293, *w50=w+54382, *w51=w+54471, *w52=w+54560, *w53=w+54649;
  const casadi_real **arg1=arg+3, *wr00, *wr02;
  /* #0: @0 = input[0][0] */
  wr00 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w01 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr02 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: {@3, @4} = sample_rk4(@0, @1, @2) */
  arg1[0]=wr00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w04;
  if (casadi_f13(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = steps_rk4_4(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  if (casadi_f84(arg1, res1, iw, w, 0)) return 1;
  /* #5: {@3, @5} = sample_rk4_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w05;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #6: {@0, @6} = sample_rk4_5(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w06;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #7: {@3, @7} = sample_rk4_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w07;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #8: {@0, @8} = sample_rk4_5(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w08;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #9: {@3, @9} = sample_rk4_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w09;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #10: {@0, @10} = sample_rk4_5(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w10;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #11: {@3, @11} = sample_rk4_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w11;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #12: {@0, @12} = sample_rk4_5(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w12;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #13: {@3, @13} = sample_rk4_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w13;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #14: {@0, @14} = sample_rk4_5(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w14;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #15: {@3, @15} = sample_rk4_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w15;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #16: {@0, @16} = sample_rk4_5(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w16;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #17: {@3, @17} = sample_rk4_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w17;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #18: {@0, @18} = sample_rk4_5(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w18;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #19: {@3, @19} = sample_rk4_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w19;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #20: {@0, @20} = sample_rk4_5(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w20;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #21: {@3, @21} = sample_rk4_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w21;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #22: {@0, @22} = sample_rk4_5(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w22;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #23: {@3, @23} = sample_rk4_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w23;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #24: {@0, @24} = sample_rk4_5(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w24;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #25: {@3, @25} = sample_rk4_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w25;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #26: {@0, @26} = sample_rk4_5(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w26;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #27: {@3, @27} = sample_rk4_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w27;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #28: {@0, @28} = sample_rk4_5(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w28;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #29: {@3, @29} = sample_rk4_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w29;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #30: {@0, @30} = sample_rk4_5(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w30;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #31: {@3, @31} = sample_rk4_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w31;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #32: {@0, @32} = sample_rk4_5(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w32;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #33: {@3, @33} = sample_rk4_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w33;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #34: {@0, @34} = sample_rk4_5(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w34;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #35: {@3, @35} = sample_rk4_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w35;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #36: {@0, @36} = sample_rk4_5(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w36;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #37: {@3, @37} = sample_rk4_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w37;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #38: {@0, @38} = sample_rk4_5(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w38;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #39: {@3, @39} = sample_rk4_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w39;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #40: {@0, @40} = sample_rk4_5(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w40;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #41: {@3, @41} = sample_rk4_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w41;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #42: {@0, @42} = sample_rk4_5(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w42;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #43: {@3, @43} = sample_rk4_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w43;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #44: {@0, @44} = sample_rk4_5(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w44;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #45: {@3, @45} = sample_rk4_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w45;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #46: {@0, @46} = sample_rk4_5(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w46;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #47: {@3, @47} = sample_rk4_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w47;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #48: {@0, @48} = sample_rk4_5(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w48;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #49: {@3, @49} = sample_rk4_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w49;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #50: {@0, @50} = sample_rk4_5(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w50;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #51: {@3, @51} = sample_rk4_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w51;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #52: {@0, @52} = sample_rk4_5(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w52;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #53: {@3, @53} = sample_rk4_5(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w53;
  if (casadi_f86(arg1, res1, iw, w, 0)) return 1;
  /* #54: output[0][0] = @3 */
  casadi_copy(w03, 55, res[0]);
  /* #55: output[1][0] = @4 */
  casadi_copy(w04, 89, res[1]);
  /* #56: output[1][1] = @5 */
  if (res[1]) casadi_copy(w05, 89, res[1]+89);
  /* #57: output[1][2] = @6 */
  if (res[1]) casadi_copy(w06, 89, res[1]+178);
  /* #58: output[1][3] = @7 */
  if (res[1]) casadi_copy(w07, 89, res[1]+267);
  /* #59: output[1][4] = @8 */
  if (res[1]) casadi_copy(w08, 89, res[1]+356);
  /* #60: output[1][5] = @9 */
  if (res[1]) casadi_copy(w09, 89, res[1]+445);
  /* #61: output[1][6] = @10 */
  if (res[1]) casadi_copy(w10, 89, res[1]+534);
  /* #62: output[1][7] = @11 */
  if (res[1]) casadi_copy(w11, 89, res[1]+623);
  /* #63: output[1][8] = @12 */
  if (res[1]) casadi_copy(w12, 89, res[1]+712);
  /* #64: output[1][9] = @13 */
  if (res[1]) casadi_copy(w13, 89, res[1]+801);
  /* #65: output[1][10] = @14 */
  if (res[1]) casadi_copy(w14, 89, res[1]+890);
  /* #66: output[1][11] = @15 */
  if (res[1]) casadi_copy(w15, 89, res[1]+979);
  /* #67: output[1][12] = @16 */
  if (res[1]) casadi_copy(w16, 89, res[1]+1068);
  /* #68: output[1][13] = @17 */
  if (res[1]) casadi_copy(w17, 89, res[1]+1157);
  /* #69: output[1][14] = @18 */
  if (res[1]) casadi_copy(w18, 89, res[1]+1246);
  /* #70: output[1][15] = @19 */
  if (res[1]) casadi_copy(w19, 89, res[1]+1335);
  /* #71: output[1][16] = @20 */
  if (res[1]) casadi_copy(w20, 89, res[1]+1424);
  /* #72: output[1][17] = @21 */
  if (res[1]) casadi_copy(w21, 89, res[1]+1513);
  /* #73: output[1][18] = @22 */
  if (res[1]) casadi_copy(w22, 89, res[1]+1602);
  /* #74: output[1][19] = @23 */
  if (res[1]) casadi_copy(w23, 89, res[1]+1691);
  /* #75: output[1][20] = @24 */
  if (res[1]) casadi_copy(w24, 89, res[1]+1780);
  /* #76: output[1][21] = @25 */
  if (res[1]) casadi_copy(w25, 89, res[1]+1869);
  /* #77: output[1][22] = @26 */
  if (res[1]) casadi_copy(w26, 89, res[1]+1958);
  /* #78: output[1][23] = @27 */
  if (res[1]) casadi_copy(w27, 89, res[1]+2047);
  /* #79: output[1][24] = @28 */
  if (res[1]) casadi_copy(w28, 89, res[1]+2136);
  /* #80: output[1][25] = @29 */
  if (res[1]) casadi_copy(w29, 89, res[1]+2225);
  /* #81: output[1][26] = @30 */
  if (res[1]) casadi_copy(w30, 89, res[1]+2314);
  /* #82: output[1][27] = @31 */
  if (res[1]) casadi_copy(w31, 89, res[1]+2403);
  /* #83: output[1][28] = @32 */
  if (res[1]) casadi_copy(w32, 89, res[1]+2492);
  /* #84: output[1][29] = @33 */
  if (res[1]) casadi_copy(w33, 89, res[1]+2581);
  /* #85: output[1][30] = @34 */
  if (res[1]) casadi_copy(w34, 89, res[1]+2670);
  /* #86: output[1][31] = @35 */
  if (res[1]) casadi_copy(w35, 89, res[1]+2759);
  /* #87: output[1][32] = @36 */
  if (res[1]) casadi_copy(w36, 89, res[1]+2848);
  /* #88: output[1][33] = @37 */
  if (res[1]) casadi_copy(w37, 89, res[1]+2937);
  /* #89: output[1][34] = @38 */
  if (res[1]) casadi_copy(w38, 89, res[1]+3026);
  /* #90: output[1][35] = @39 */
  if (res[1]) casadi_copy(w39, 89, res[1]+3115);
  /* #91: output[1][36] = @40 */
  if (res[1]) casadi_copy(w40, 89, res[1]+3204);
  /* #92: output[1][37] = @41 */
  if (res[1]) casadi_copy(w41, 89, res[1]+3293);
  /* #93: output[1][38] = @42 */
  if (res[1]) casadi_copy(w42, 89, res[1]+3382);
  /* #94: output[1][39] = @43 */
  if (res[1]) casadi_copy(w43, 89, res[1]+3471);
  /* #95: output[1][40] = @44 */
  if (res[1]) casadi_copy(w44, 89, res[1]+3560);
  /* #96: output[1][41] = @45 */
  if (res[1]) casadi_copy(w45, 89, res[1]+3649);
  /* #97: output[1][42] = @46 */
  if (res[1]) casadi_copy(w46, 89, res[1]+3738);
  /* #98: output[1][43] = @47 */
  if (res[1]) casadi_copy(w47, 89, res[1]+3827);
  /* #99: output[1][44] = @48 */
  if (res[1]) casadi_copy(w48, 89, res[1]+3916);
  /* #100: output[1][45] = @49 */
  if (res[1]) casadi_copy(w49, 89, res[1]+4005);
  /* #101: output[1][46] = @50 */
  if (res[1]) casadi_copy(w50, 89, res[1]+4094);
  /* #102: output[1][47] = @51 */
  if (res[1]) casadi_copy(w51, 89, res[1]+4183);
  /* #103: output[1][48] = @52 */
  if (res[1]) casadi_copy(w52, 89, res[1]+4272);
  /* #104: output[1][49] = @53 */
  if (res[1]) casadi_copy(w53, 89, res[1]+4361);
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_rk4_5(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f83(arg, res, iw, w, mem);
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
    case 0: return casadi_s4;
    case 1: return casadi_s0;
    case 2: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* chunk_rk4_5_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s4;
    case 1: return casadi_s6;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int chunk_rk4_5_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 41;
  if (sz_res) *sz_res = 15;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 54738;
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_rk4_5_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 41*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 15*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 54738*sizeof(casadi_real);
  return 0;
}

/* steps_rk4_2:(carry[55],dt,parameters[8231])->(carry_next[55]) */
static int casadi_f89(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+25063, w1, *w3=w+25118;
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
  casadi_copy(w0, 55, res[0]);
  return 0;
}

/* steps_rk4_4:(carry[55],dt,parameters[8231])->(carry_next[55]) */
static int casadi_f90(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+33405, w1, *w3=w+33460;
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
  casadi_copy(w3, 55, res[0]);
  return 0;
}

/* steps_rk4_9:(carry[55],dt,parameters[8231])->(carry_next[55]) */
static int casadi_f88(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+41747, w1, *w3=w+41802;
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
  /* #7: @3 = step_rk4(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #8: output[0][0] = @3 */
  casadi_copy(w3, 55, res[0]);
  return 0;
}

/* sample_rk4_10:(carry[55],dt,parameters[8231])->(carry_next[55],row[89]) */
static int casadi_f91(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *w0=w+50089, w1, *w3=w+50144, *w4=w+50199;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: {@3, @4} = sample_rk4(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  res1[1]=w4;
  if (casadi_f13(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = steps_rk4_9(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f88(arg1, res1, iw, w, 0)) return 1;
  /* #5: output[0][0] = @0 */
  casadi_copy(w0, 55, res[0]);
  /* #6: output[1][0] = @4 */
  casadi_copy(w4, 89, res[1]);
  return 0;
}

/* chunk_rk4_10:(carry[55],dt,parameters[8231])->(carry_end[55],samples[89x50]) */
static int casadi_f87(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *w00=w+58520, w01, *w03=w+58575, *w04=w+58630, *w05=w+58719, *w06=w+58808, *w07=w+58897, *w08=w+58986, *w09=w+59075, *w10=w+59164, *w11=w+59253;
  casadi_real *w12=w+59342, *w13=w+59431, *w14=w+59520, *w15=w+59609, *w16=w+59698, *w17=w+59787, *w18=w+59876, *w19=w+59965, *w20=w+60054, *w21=w+60143, *w22=w+60232, *w23=w+60321;
  casadi_real *w24=w+60410, *w25=w+60499, *w26=w+60588, *w27=w+60677, *w28=w+60766, *w29=w+60855, *w30=w+60944, *w31=w+61033, *w32=w+61122, *w33=w+61211, *w34=w+61300, *w35=w+61389;
  casadi_real *w36=w+61478, *w37=w+61567, *w38=w+61656, *w39=w+61745, *w40=w+61834, *w41=w+61923, *w42=w+62012, *w43=w+62101, *w44=w+62190, *w45=w+62279, *w46=w+62368, *w47=w+62457;
  casadi_real *w48=w+62546, *w49=w+62635, *w50=w+62724, *w51=w+62813, *w52=w+62902, *w53=w+62991;
  const casadi_real **arg1=arg+3, *wr00, *wr02;
  /* #0: @0 = input[0][0] */
  wr00 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w01 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr02 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: {@3, @4} = sample_rk4(@0, @1, @2) */
  arg1[0]=wr00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w04;
  if (casadi_f13(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = steps_rk4_9(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  if (casadi_f88(arg1, res1, iw, w, 0)) return 1;
  /* #5: {@3, @5} = sample_rk4_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w05;
  if (casadi_f91(arg1, res1, iw, w, 0)) return 1;
  /* #6: {@0, @6} = sample_rk4_10(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w06;
  if (casadi_f91(arg1, res1, iw, w, 0)) return 1;
  /* #7: {@3, @7} = sample_rk4_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w07;
  if (casadi_f91(arg1, res1, iw, w, 0)) return 1;
  /* #8: {@0, @8} = sample_rk4_10(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w08;
  if (casadi_f91(arg1, res1, iw, w, 0)) return 1;
  /* #9: {@3, @9} = sample_rk4_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w09;
  if (casadi_f91(arg1, res1, iw, w, 0)) return 1;
  /* #10: {@0, @10} = sample_rk4_10(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w10;
  if (casadi_f91(arg1, res1, iw, w, 0)) return 1;
  /* #11: {@3, @11} = sample_rk4_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w11;
  if (casadi_f91(arg1, res1, iw, w, 0)) return 1;
  /* #12: {@0, @12} = sample_rk4_10(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w12;
  if (casadi_f91(arg1, res1, iw, w, 0)) return 1;
  /* #13: {@3, @13} = sample_rk4_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w13;
  if (casadi_f91(arg1, res1, iw, w, 0)) return 1;
  /* #14: {@0, @14} = sample_rk4_10(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w14;
  if (casadi_f91(arg1, res1, iw, w, 0)) return 1;
  /* #15: {@3, @15} = sample_rk4_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w15;
  if (casadi_f91(arg1, res1, iw, w, 0)) return 1;
  /* #16: {@0, @16} = sample_rk4_10(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w16;
  if (casadi_f91(arg1, res1, iw, w, 0)) return 1;
  /* #17: {@3, @17} = sample_rk4_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w17;
  if (casadi_f91(arg1, res1, iw, w, 0)) return 1;
  /* #18: {@0, @18} = sample_rk4_10(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w18;
  if (casadi_f91(arg1, res1, iw, w, 0)) return 1;
  /* #19: {@3, @19} = sample_rk4_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w19;
  if (casadi_f91(arg1, res1, iw, w, 0)) return 1;
  /* #20: {@0, @20} = sample_rk4_10(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w20;
  if (casadi_f91(arg1, res1, iw, w, 0)) return 1;
  /* #21: {@3, @21} = sample_rk4_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w21;
  if (casadi_f91(arg1, res1, iw, w, 0)) return 1;
  /* #22: {@0, @22} = sample_rk4_10(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w22;
  if (casadi_f91(arg1, res1, iw, w, 0)) return 1;
  /* #23: {@3, @23} = sample_rk4_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w23;
  if (casadi_f91(arg1, res1, iw, w, 0)) return 1;
  /* #24: {@0, @24} = sample_rk4_10(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w24;
  if (casadi_f91(arg1, res1, iw, w, 0)) return 1;
  /* #25: {@3, @25} = sample_rk4_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w25;
  if (casadi_f91(arg1, res1, iw, w, 0)) return 1;
  /* #26: {@0, @26} = sample_rk4_10(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w26;
  if (casadi_f91(arg1, res1, iw, w, 0)) return 1;
  /* #27: {@3, @27} = sample_rk4_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w27;
  if (casadi_f91(arg1, res1, iw, w, 0)) return 1;
  /* #28: {@0, @28} = sample_rk4_10(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w28;
  if (casadi_f91(arg1, res1, iw, w, 0)) return 1;
  /* #29: {@3, @29} = sample_rk4_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w29;
  if (casadi_f91(arg1, res1, iw, w, 0)) return 1;
  /* #30: {@0, @30} = sample_rk4_10(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w30;
  if (casadi_f91(arg1, res1, iw, w, 0)) return 1;
  /* #31: {@3, @31} = sample_rk4_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w31;
  if (casadi_f91(arg1, res1, iw, w, 0)) return 1;
  /* #32: {@0, @32} = sample_rk4_10(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w32;
  if (casadi_f91(arg1, res1, iw, w, 0)) return 1;
  /* #33: {@3, @33} = sample_rk4_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w33;
  if (casadi_f91(arg1, res1, iw, w, 0)) return 1;
  /* #34: {@0, @34} = sample_rk4_10(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w34;
  if (casadi_f91(arg1, res1, iw, w, 0)) return 1;
  /* #35: {@3, @35} = sample_rk4_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w35;
  if (casadi_f91(arg1, res1, iw, w, 0)) return 1;
  /* #36: {@0, @36} = sample_rk4_10(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w36;
  if (casadi_f91(arg1, res1, iw, w, 0)) return 1;
  /* #37: {@3, @37} = sample_rk4_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w37;
  if (casadi_f91(arg1, res1, iw, w, 0)) return 1;
  /* #38: {@0, @38} = sample_rk4_10(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w38;
  if (casadi_f91(arg1, res1, iw, w, 0)) return 1;
  /* #39: {@3, @39} = sample_rk4_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w39;
  if (casadi_f91(arg1, res1, iw, w, 0)) return 1;
  /* #40: {@0, @40} = sample_rk4_10(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w40;
  if (casadi_f91(arg1, res1, iw, w, 0)) return 1;
  /* #41: {@3, @41} = sample_rk4_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w41;
  if (casadi_f91(arg1, res1, iw, w, 0)) return 1;
  /* #42: {@0, @42} = sample_rk4_10(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w42;
  if (casadi_f91(arg1, res1, iw, w, 0)) return 1;
  /* #43: {@3, @43} = sample_rk4_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w43;
  if (casadi_f91(arg1, res1, iw, w, 0)) return 1;
  /* #44: {@0, @44} = sample_rk4_10(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w44;
  if (casadi_f91(arg1, res1, iw, w, 0)) return 1;
  /* #45: {@3, @45} = sample_rk4_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w45;
  if (casadi_f91(arg1, res1, iw, w, 0)) return 1;
  /* #46: {@0, @46} = sample_rk4_10(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w46;
  if (casadi_f91(arg1, res1, iw, w, 0)) return 1;
  /* #47: {@3, @47} = sample_rk4_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w47;
  if (casadi_f91(arg1, res1, iw, w, 0)) return 1;
  /* #48: {@0, @48} = sample_rk4_10(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w48;
  if (casadi_f91(arg1, res1, iw, w, 0)) return 1;
  /* #49: {@3, @49} = sample_rk4_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w49;
  if (casadi_f91(arg1, res1, iw, w, 0)) return 1;
  /* #50: {@0, @50} = sample_rk4_10(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w50;
  if (casadi_f91(arg1, res1, iw, w, 0)) return 1;
  /* #51: {@3, @51} = sample_rk4_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w51;
  if (casadi_f91(arg1, res1, iw, w, 0)) return 1;
  /* #52: {@0, @52} = sample_rk4_10(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w52;
  if (casadi_f91(arg1, res1, iw, w, 0)) return 1;
  /* #53: {@3, @53} = sample_rk4_10(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w53;
  if (casadi_f91(arg1, res1, iw, w, 0)) return 1;
  /* #54: output[0][0] = @3 */
  casadi_copy(w03, 55, res[0]);
  /* #55: output[1][0] = @4 */
  casadi_copy(w04, 89, res[1]);
  /* #56: output[1][1] = @5 */
  if (res[1]) casadi_copy(w05, 89, res[1]+89);
  /* #57: output[1][2] = @6 */
  if (res[1]) casadi_copy(w06, 89, res[1]+178);
  /* #58: output[1][3] = @7 */
  if (res[1]) casadi_copy(w07, 89, res[1]+267);
  /* #59: output[1][4] = @8 */
  if (res[1]) casadi_copy(w08, 89, res[1]+356);
  /* #60: output[1][5] = @9 */
  if (res[1]) casadi_copy(w09, 89, res[1]+445);
  /* #61: output[1][6] = @10 */
  if (res[1]) casadi_copy(w10, 89, res[1]+534);
  /* #62: output[1][7] = @11 */
  if (res[1]) casadi_copy(w11, 89, res[1]+623);
  /* #63: output[1][8] = @12 */
  if (res[1]) casadi_copy(w12, 89, res[1]+712);
  /* #64: output[1][9] = @13 */
  if (res[1]) casadi_copy(w13, 89, res[1]+801);
  /* #65: output[1][10] = @14 */
  if (res[1]) casadi_copy(w14, 89, res[1]+890);
  /* #66: output[1][11] = @15 */
  if (res[1]) casadi_copy(w15, 89, res[1]+979);
  /* #67: output[1][12] = @16 */
  if (res[1]) casadi_copy(w16, 89, res[1]+1068);
  /* #68: output[1][13] = @17 */
  if (res[1]) casadi_copy(w17, 89, res[1]+1157);
  /* #69: output[1][14] = @18 */
  if (res[1]) casadi_copy(w18, 89, res[1]+1246);
  /* #70: output[1][15] = @19 */
  if (res[1]) casadi_copy(w19, 89, res[1]+1335);
  /* #71: output[1][16] = @20 */
  if (res[1]) casadi_copy(w20, 89, res[1]+1424);
  /* #72: output[1][17] = @21 */
  if (res[1]) casadi_copy(w21, 89, res[1]+1513);
  /* #73: output[1][18] = @22 */
  if (res[1]) casadi_copy(w22, 89, res[1]+1602);
  /* #74: output[1][19] = @23 */
  if (res[1]) casadi_copy(w23, 89, res[1]+1691);
  /* #75: output[1][20] = @24 */
  if (res[1]) casadi_copy(w24, 89, res[1]+1780);
  /* #76: output[1][21] = @25 */
  if (res[1]) casadi_copy(w25, 89, res[1]+1869);
  /* #77: output[1][22] = @26 */
  if (res[1]) casadi_copy(w26, 89, res[1]+1958);
  /* #78: output[1][23] = @27 */
  if (res[1]) casadi_copy(w27, 89, res[1]+2047);
  /* #79: output[1][24] = @28 */
  if (res[1]) casadi_copy(w28, 89, res[1]+2136);
  /* #80: output[1][25] = @29 */
  if (res[1]) casadi_copy(w29, 89, res[1]+2225);
  /* #81: output[1][26] = @30 */
  if (res[1]) casadi_copy(w30, 89, res[1]+2314);
  /* #82: output[1][27] = @31 */
  if (res[1]) casadi_copy(w31, 89, res[1]+2403);
  /* #83: output[1][28] = @32 */
  if (res[1]) casadi_copy(w32, 89, res[1]+2492);
  /* #84: output[1][29] = @33 */
  if (res[1]) casadi_copy(w33, 89, res[1]+2581);
  /* #85: output[1][30] = @34 */
  if (res[1]) casadi_copy(w34, 89, res[1]+2670);
  /* #86: output[1][31] = @35 */
  if (res[1]) casadi_copy(w35, 89, res[1]+2759);
  /* #87: output[1][32] = @36 */
  if (res[1]) casadi_copy(w36, 89, res[1]+2848);
  /* #88: output[1][33] = @37 */
  if (res[1]) casadi_copy(w37, 89, res[1]+2937);
  /* #89: output[1][34] = @38 */
  if (res[1]) casadi_copy(w38, 89, res[1]+3026);
  /* #90: output[1][35] = @39 */
  if (res[1]) casadi_copy(w39, 89, res[1]+3115);
  /* #91: output[1][36] = @40 */
  if (res[1]) casadi_copy(w40, 89, res[1]+3204);
  /* #92: output[1][37] = @41 */
  if (res[1]) casadi_copy(w41, 89, res[1]+3293);
  /* #93: output[1][38] = @42 */
  if (res[1]) casadi_copy(w42, 89, res[1]+3382);
  /* #94: output[1][39] = @43 */
  if (res[1]) casadi_copy(w43, 89, res[1]+3471);
  /* #95: output[1][40] = @44 */
  if (res[1]) casadi_copy(w44, 89, res[1]+3560);
  /* #96: output[1][41] = @45 */
  if (res[1]) casadi_copy(w45, 89, res[1]+3649);
  /* #97: output[1][42] = @46 */
  if (res[1]) casadi_copy(w46, 89, res[1]+3738);
  /* #98: output[1][43] = @47 */
  if (res[1]) casadi_copy(w47, 89, res[1]+3827);
  /* #99: output[1][44] = @48 */
  if (res[1]) casadi_copy(w48, 89, res[1]+3916);
  /* #100: output[1][45] = @49 */
  if (res[1]) casadi_copy(w49, 89, res[1]+4005);
  /* #101: output[1][46] = @50 */
  if (res[1]) casadi_copy(w50, 89, res[1]+4094);
  /* #102: output[1][47] = @51 */
  if (res[1]) casadi_copy(w51, 89, res[1]+4183);
  /* #103: output[1][48] = @52 */
  if (res[1]) casadi_copy(w52, 89, res[1]+4272);
  /* #104: output[1][49] = @53 */
  if (res[1]) casadi_copy(w53, 89, res[1]+4361);
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_rk4_10(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f87(arg, res, iw, w, mem);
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
    case 0: return casadi_s4;
    case 1: return casadi_s0;
    case 2: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* chunk_rk4_10_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s4;
    case 1: return casadi_s6;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int chunk_rk4_10_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 44;
  if (sz_res) *sz_res = 15;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 63080;
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_rk4_10_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 44*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 15*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 63080*sizeof(casadi_real);
  return 0;
}

/* steps_rk4_2:(carry[55],dt,parameters[8231])->(carry_next[55]) */
static int casadi_f94(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+25063, w1, *w3=w+25118;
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
  casadi_copy(w0, 55, res[0]);
  return 0;
}

/* steps_rk4_4:(carry[55],dt,parameters[8231])->(carry_next[55]) */
static int casadi_f95(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+33405, w1, *w3=w+33460;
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
  if (casadi_f94(arg1, res1, iw, w, 0)) return 1;
  /* #6: output[0][0] = @3 */
  casadi_copy(w3, 55, res[0]);
  return 0;
}

/* steps_rk4_8:(carry[55],dt,parameters[8231])->(carry_next[55]) */
static int casadi_f96(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+41747, w1, *w3=w+41802;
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
  if (casadi_f94(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_rk4_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f95(arg1, res1, iw, w, 0)) return 1;
  /* #7: output[0][0] = @0 */
  casadi_copy(w0, 55, res[0]);
  return 0;
}

/* steps_rk4_19:(carry[55],dt,parameters[8231])->(carry_next[55]) */
static int casadi_f93(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+50089, w1, *w3=w+50144;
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
  if (casadi_f94(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_rk4_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f95(arg1, res1, iw, w, 0)) return 1;
  /* #7: @3 = steps_rk4_8(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f96(arg1, res1, iw, w, 0)) return 1;
  /* #8: @0 = steps_rk4_2(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f94(arg1, res1, iw, w, 0)) return 1;
  /* #9: @3 = step_rk4(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #10: output[0][0] = @3 */
  casadi_copy(w3, 55, res[0]);
  return 0;
}

/* sample_rk4_20:(carry[55],dt,parameters[8231])->(carry_next[55],row[89]) */
static int casadi_f97(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *w0=w+58431, w1, *w3=w+58486, *w4=w+58541;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: {@3, @4} = sample_rk4(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  res1[1]=w4;
  if (casadi_f13(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = steps_rk4_19(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f93(arg1, res1, iw, w, 0)) return 1;
  /* #5: output[0][0] = @0 */
  casadi_copy(w0, 55, res[0]);
  /* #6: output[1][0] = @4 */
  casadi_copy(w4, 89, res[1]);
  return 0;
}

/* chunk_rk4_20:(carry[55],dt,parameters[8231])->(carry_end[55],samples[89x50]) */
static int casadi_f92(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *w00=w+66862, w01, *w03=w+66917, *w04=w+66972, *w05=w+67061, *w06=w+67150, *w07=w+67239, *w08=w+67328, *w09=w+67417, *w10=w+67506, *w11=w+67595;
  casadi_real *w12=w+67684, *w13=w+67773, *w14=w+67862, *w15=w+67951, *w16=w+68040, *w17=w+68129, *w18=w+68218, *w19=w+68307, *w20=w+68396, *w21=w+68485, *w22=w+68574, *w23=w+68663;
  casadi_real *w24=w+68752, *w25=w+68841, *w26=w+68930, *w27=w+69019, *w28=w+69108, *w29=w+69197, *w30=w+69286, *w31=w+69375, *w32=w+69464, *w33=w+69553, *w34=w+69642, *w35=w+69731;
  casadi_real *w36=w+69820, *w37=w+69909, *w38=w+69998, *w39=w+70087, *w40=w+70176, *w41=w+70265, *w42=w+70354, *w43=w+70443, *w44=w+70532, *w45=w+70621, *w46=w+70710, *w47=w+70799;
  casadi_real *w48=w+70888, *w49=w+70977, *w50=w+71066, *w51=w+71155, *w52=w+71244, *w53=w+71333;
  const casadi_real **arg1=arg+3, *wr00, *wr02;
  /* #0: @0 = input[0][0] */
  wr00 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w01 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr02 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: {@3, @4} = sample_rk4(@0, @1, @2) */
  arg1[0]=wr00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w04;
  if (casadi_f13(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = steps_rk4_19(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  if (casadi_f93(arg1, res1, iw, w, 0)) return 1;
  /* #5: {@3, @5} = sample_rk4_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w05;
  if (casadi_f97(arg1, res1, iw, w, 0)) return 1;
  /* #6: {@0, @6} = sample_rk4_20(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w06;
  if (casadi_f97(arg1, res1, iw, w, 0)) return 1;
  /* #7: {@3, @7} = sample_rk4_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w07;
  if (casadi_f97(arg1, res1, iw, w, 0)) return 1;
  /* #8: {@0, @8} = sample_rk4_20(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w08;
  if (casadi_f97(arg1, res1, iw, w, 0)) return 1;
  /* #9: {@3, @9} = sample_rk4_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w09;
  if (casadi_f97(arg1, res1, iw, w, 0)) return 1;
  /* #10: {@0, @10} = sample_rk4_20(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w10;
  if (casadi_f97(arg1, res1, iw, w, 0)) return 1;
  /* #11: {@3, @11} = sample_rk4_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w11;
  if (casadi_f97(arg1, res1, iw, w, 0)) return 1;
  /* #12: {@0, @12} = sample_rk4_20(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w12;
  if (casadi_f97(arg1, res1, iw, w, 0)) return 1;
  /* #13: {@3, @13} = sample_rk4_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w13;
  if (casadi_f97(arg1, res1, iw, w, 0)) return 1;
  /* #14: {@0, @14} = sample_rk4_20(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w14;
  if (casadi_f97(arg1, res1, iw, w, 0)) return 1;
  /* #15: {@3, @15} = sample_rk4_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w15;
  if (casadi_f97(arg1, res1, iw, w, 0)) return 1;
  /* #16: {@0, @16} = sample_rk4_20(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w16;
  if (casadi_f97(arg1, res1, iw, w, 0)) return 1;
  /* #17: {@3, @17} = sample_rk4_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w17;
  if (casadi_f97(arg1, res1, iw, w, 0)) return 1;
  /* #18: {@0, @18} = sample_rk4_20(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w18;
  if (casadi_f97(arg1, res1, iw, w, 0)) return 1;
  /* #19: {@3, @19} = sample_rk4_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w19;
  if (casadi_f97(arg1, res1, iw, w, 0)) return 1;
  /* #20: {@0, @20} = sample_rk4_20(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w20;
  if (casadi_f97(arg1, res1, iw, w, 0)) return 1;
  /* #21: {@3, @21} = sample_rk4_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w21;
  if (casadi_f97(arg1, res1, iw, w, 0)) return 1;
  /* #22: {@0, @22} = sample_rk4_20(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w22;
  if (casadi_f97(arg1, res1, iw, w, 0)) return 1;
  /* #23: {@3, @23} = sample_rk4_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w23;
  if (casadi_f97(arg1, res1, iw, w, 0)) return 1;
  /* #24: {@0, @24} = sample_rk4_20(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w24;
  if (casadi_f97(arg1, res1, iw, w, 0)) return 1;
  /* #25: {@3, @25} = sample_rk4_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w25;
  if (casadi_f97(arg1, res1, iw, w, 0)) return 1;
  /* #26: {@0, @26} = sample_rk4_20(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w26;
  if (casadi_f97(arg1, res1, iw, w, 0)) return 1;
  /* #27: {@3, @27} = sample_rk4_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w27;
  if (casadi_f97(arg1, res1, iw, w, 0)) return 1;
  /* #28: {@0, @28} = sample_rk4_20(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w28;
  if (casadi_f97(arg1, res1, iw, w, 0)) return 1;
  /* #29: {@3, @29} = sample_rk4_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w29;
  if (casadi_f97(arg1, res1, iw, w, 0)) return 1;
  /* #30: {@0, @30} = sample_rk4_20(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w30;
  if (casadi_f97(arg1, res1, iw, w, 0)) return 1;
  /* #31: {@3, @31} = sample_rk4_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w31;
  if (casadi_f97(arg1, res1, iw, w, 0)) return 1;
  /* #32: {@0, @32} = sample_rk4_20(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w32;
  if (casadi_f97(arg1, res1, iw, w, 0)) return 1;
  /* #33: {@3, @33} = sample_rk4_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w33;
  if (casadi_f97(arg1, res1, iw, w, 0)) return 1;
  /* #34: {@0, @34} = sample_rk4_20(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w34;
  if (casadi_f97(arg1, res1, iw, w, 0)) return 1;
  /* #35: {@3, @35} = sample_rk4_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w35;
  if (casadi_f97(arg1, res1, iw, w, 0)) return 1;
  /* #36: {@0, @36} = sample_rk4_20(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w36;
  if (casadi_f97(arg1, res1, iw, w, 0)) return 1;
  /* #37: {@3, @37} = sample_rk4_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w37;
  if (casadi_f97(arg1, res1, iw, w, 0)) return 1;
  /* #38: {@0, @38} = sample_rk4_20(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w38;
  if (casadi_f97(arg1, res1, iw, w, 0)) return 1;
  /* #39: {@3, @39} = sample_rk4_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w39;
  if (casadi_f97(arg1, res1, iw, w, 0)) return 1;
  /* #40: {@0, @40} = sample_rk4_20(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w40;
  if (casadi_f97(arg1, res1, iw, w, 0)) return 1;
  /* #41: {@3, @41} = sample_rk4_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w41;
  if (casadi_f97(arg1, res1, iw, w, 0)) return 1;
  /* #42: {@0, @42} = sample_rk4_20(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w42;
  if (casadi_f97(arg1, res1, iw, w, 0)) return 1;
  /* #43: {@3, @43} = sample_rk4_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w43;
  if (casadi_f97(arg1, res1, iw, w, 0)) return 1;
  /* #44: {@0, @44} = sample_rk4_20(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w44;
  if (casadi_f97(arg1, res1, iw, w, 0)) return 1;
  /* #45: {@3, @45} = sample_rk4_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w45;
  if (casadi_f97(arg1, res1, iw, w, 0)) return 1;
  /* #46: {@0, @46} = sample_rk4_20(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w46;
  if (casadi_f97(arg1, res1, iw, w, 0)) return 1;
  /* #47: {@3, @47} = sample_rk4_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w47;
  if (casadi_f97(arg1, res1, iw, w, 0)) return 1;
  /* #48: {@0, @48} = sample_rk4_20(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w48;
  if (casadi_f97(arg1, res1, iw, w, 0)) return 1;
  /* #49: {@3, @49} = sample_rk4_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w49;
  if (casadi_f97(arg1, res1, iw, w, 0)) return 1;
  /* #50: {@0, @50} = sample_rk4_20(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w50;
  if (casadi_f97(arg1, res1, iw, w, 0)) return 1;
  /* #51: {@3, @51} = sample_rk4_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w51;
  if (casadi_f97(arg1, res1, iw, w, 0)) return 1;
  /* #52: {@0, @52} = sample_rk4_20(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w52;
  if (casadi_f97(arg1, res1, iw, w, 0)) return 1;
  /* #53: {@3, @53} = sample_rk4_20(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w53;
  if (casadi_f97(arg1, res1, iw, w, 0)) return 1;
  /* #54: output[0][0] = @3 */
  casadi_copy(w03, 55, res[0]);
  /* #55: output[1][0] = @4 */
  casadi_copy(w04, 89, res[1]);
  /* #56: output[1][1] = @5 */
  if (res[1]) casadi_copy(w05, 89, res[1]+89);
  /* #57: output[1][2] = @6 */
  if (res[1]) casadi_copy(w06, 89, res[1]+178);
  /* #58: output[1][3] = @7 */
  if (res[1]) casadi_copy(w07, 89, res[1]+267);
  /* #59: output[1][4] = @8 */
  if (res[1]) casadi_copy(w08, 89, res[1]+356);
  /* #60: output[1][5] = @9 */
  if (res[1]) casadi_copy(w09, 89, res[1]+445);
  /* #61: output[1][6] = @10 */
  if (res[1]) casadi_copy(w10, 89, res[1]+534);
  /* #62: output[1][7] = @11 */
  if (res[1]) casadi_copy(w11, 89, res[1]+623);
  /* #63: output[1][8] = @12 */
  if (res[1]) casadi_copy(w12, 89, res[1]+712);
  /* #64: output[1][9] = @13 */
  if (res[1]) casadi_copy(w13, 89, res[1]+801);
  /* #65: output[1][10] = @14 */
  if (res[1]) casadi_copy(w14, 89, res[1]+890);
  /* #66: output[1][11] = @15 */
  if (res[1]) casadi_copy(w15, 89, res[1]+979);
  /* #67: output[1][12] = @16 */
  if (res[1]) casadi_copy(w16, 89, res[1]+1068);
  /* #68: output[1][13] = @17 */
  if (res[1]) casadi_copy(w17, 89, res[1]+1157);
  /* #69: output[1][14] = @18 */
  if (res[1]) casadi_copy(w18, 89, res[1]+1246);
  /* #70: output[1][15] = @19 */
  if (res[1]) casadi_copy(w19, 89, res[1]+1335);
  /* #71: output[1][16] = @20 */
  if (res[1]) casadi_copy(w20, 89, res[1]+1424);
  /* #72: output[1][17] = @21 */
  if (res[1]) casadi_copy(w21, 89, res[1]+1513);
  /* #73: output[1][18] = @22 */
  if (res[1]) casadi_copy(w22, 89, res[1]+1602);
  /* #74: output[1][19] = @23 */
  if (res[1]) casadi_copy(w23, 89, res[1]+1691);
  /* #75: output[1][20] = @24 */
  if (res[1]) casadi_copy(w24, 89, res[1]+1780);
  /* #76: output[1][21] = @25 */
  if (res[1]) casadi_copy(w25, 89, res[1]+1869);
  /* #77: output[1][22] = @26 */
  if (res[1]) casadi_copy(w26, 89, res[1]+1958);
  /* #78: output[1][23] = @27 */
  if (res[1]) casadi_copy(w27, 89, res[1]+2047);
  /* #79: output[1][24] = @28 */
  if (res[1]) casadi_copy(w28, 89, res[1]+2136);
  /* #80: output[1][25] = @29 */
  if (res[1]) casadi_copy(w29, 89, res[1]+2225);
  /* #81: output[1][26] = @30 */
  if (res[1]) casadi_copy(w30, 89, res[1]+2314);
  /* #82: output[1][27] = @31 */
  if (res[1]) casadi_copy(w31, 89, res[1]+2403);
  /* #83: output[1][28] = @32 */
  if (res[1]) casadi_copy(w32, 89, res[1]+2492);
  /* #84: output[1][29] = @33 */
  if (res[1]) casadi_copy(w33, 89, res[1]+2581);
  /* #85: output[1][30] = @34 */
  if (res[1]) casadi_copy(w34, 89, res[1]+2670);
  /* #86: output[1][31] = @35 */
  if (res[1]) casadi_copy(w35, 89, res[1]+2759);
  /* #87: output[1][32] = @36 */
  if (res[1]) casadi_copy(w36, 89, res[1]+2848);
  /* #88: output[1][33] = @37 */
  if (res[1]) casadi_copy(w37, 89, res[1]+2937);
  /* #89: output[1][34] = @38 */
  if (res[1]) casadi_copy(w38, 89, res[1]+3026);
  /* #90: output[1][35] = @39 */
  if (res[1]) casadi_copy(w39, 89, res[1]+3115);
  /* #91: output[1][36] = @40 */
  if (res[1]) casadi_copy(w40, 89, res[1]+3204);
  /* #92: output[1][37] = @41 */
  if (res[1]) casadi_copy(w41, 89, res[1]+3293);
  /* #93: output[1][38] = @42 */
  if (res[1]) casadi_copy(w42, 89, res[1]+3382);
  /* #94: output[1][39] = @43 */
  if (res[1]) casadi_copy(w43, 89, res[1]+3471);
  /* #95: output[1][40] = @44 */
  if (res[1]) casadi_copy(w44, 89, res[1]+3560);
  /* #96: output[1][41] = @45 */
  if (res[1]) casadi_copy(w45, 89, res[1]+3649);
  /* #97: output[1][42] = @46 */
  if (res[1]) casadi_copy(w46, 89, res[1]+3738);
  /* #98: output[1][43] = @47 */
  if (res[1]) casadi_copy(w47, 89, res[1]+3827);
  /* #99: output[1][44] = @48 */
  if (res[1]) casadi_copy(w48, 89, res[1]+3916);
  /* #100: output[1][45] = @49 */
  if (res[1]) casadi_copy(w49, 89, res[1]+4005);
  /* #101: output[1][46] = @50 */
  if (res[1]) casadi_copy(w50, 89, res[1]+4094);
  /* #102: output[1][47] = @51 */
  if (res[1]) casadi_copy(w51, 89, res[1]+4183);
  /* #103: output[1][48] = @52 */
  if (res[1]) casadi_copy(w52, 89, res[1]+4272);
  /* #104: output[1][49] = @53 */
  if (res[1]) casadi_copy(w53, 89, res[1]+4361);
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_rk4_20(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f92(arg, res, iw, w, mem);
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
    case 0: return casadi_s4;
    case 1: return casadi_s0;
    case 2: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* chunk_rk4_20_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s4;
    case 1: return casadi_s6;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int chunk_rk4_20_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 47;
  if (sz_res) *sz_res = 15;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 71422;
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_rk4_20_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 47*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 15*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 71422*sizeof(casadi_real);
  return 0;
}

/* steps_rk4_2:(carry[55],dt,parameters[8231])->(carry_next[55]) */
static int casadi_f100(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+25063, w1, *w3=w+25118;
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
  casadi_copy(w0, 55, res[0]);
  return 0;
}

/* steps_rk4_4:(carry[55],dt,parameters[8231])->(carry_next[55]) */
static int casadi_f101(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+33405, w1, *w3=w+33460;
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
  if (casadi_f100(arg1, res1, iw, w, 0)) return 1;
  /* #6: output[0][0] = @3 */
  casadi_copy(w3, 55, res[0]);
  return 0;
}

/* steps_rk4_8:(carry[55],dt,parameters[8231])->(carry_next[55]) */
static int casadi_f102(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+41747, w1, *w3=w+41802;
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
  if (casadi_f100(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_rk4_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f101(arg1, res1, iw, w, 0)) return 1;
  /* #7: output[0][0] = @0 */
  casadi_copy(w0, 55, res[0]);
  return 0;
}

/* steps_rk4_16:(carry[55],dt,parameters[8231])->(carry_next[55]) */
static int casadi_f103(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+50089, w1, *w3=w+50144;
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
  if (casadi_f100(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_rk4_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f101(arg1, res1, iw, w, 0)) return 1;
  /* #7: @3 = steps_rk4_8(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f102(arg1, res1, iw, w, 0)) return 1;
  /* #8: output[0][0] = @3 */
  casadi_copy(w3, 55, res[0]);
  return 0;
}

/* steps_rk4_49:(carry[55],dt,parameters[8231])->(carry_next[55]) */
static int casadi_f99(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+58431, w1, *w3=w+58486;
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
  if (casadi_f100(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_rk4_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f101(arg1, res1, iw, w, 0)) return 1;
  /* #7: @3 = steps_rk4_8(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f102(arg1, res1, iw, w, 0)) return 1;
  /* #8: @0 = steps_rk4_16(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f103(arg1, res1, iw, w, 0)) return 1;
  /* #9: @3 = steps_rk4_16(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f103(arg1, res1, iw, w, 0)) return 1;
  /* #10: @0 = step_rk4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #11: output[0][0] = @0 */
  casadi_copy(w0, 55, res[0]);
  return 0;
}

/* sample_rk4_50:(carry[55],dt,parameters[8231])->(carry_next[55],row[89]) */
static int casadi_f104(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *w0=w+66773, w1, *w3=w+66828, *w4=w+66883;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: {@3, @4} = sample_rk4(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  res1[1]=w4;
  if (casadi_f13(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = steps_rk4_49(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f99(arg1, res1, iw, w, 0)) return 1;
  /* #5: output[0][0] = @0 */
  casadi_copy(w0, 55, res[0]);
  /* #6: output[1][0] = @4 */
  casadi_copy(w4, 89, res[1]);
  return 0;
}

/* chunk_rk4_50:(carry[55],dt,parameters[8231])->(carry_end[55],samples[89x50]) */
static int casadi_f98(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *w00=w+75204, w01, *w03=w+75259, *w04=w+75314, *w05=w+75403, *w06=w+75492, *w07=w+75581, *w08=w+75670, *w09=w+75759, *w10=w+75848, *w11=w+75937;
  casadi_real *w12=w+76026, *w13=w+76115, *w14=w+76204, *w15=w+76293, *w16=w+76382, *w17=w+76471, *w18=w+76560, *w19=w+76649, *w20=w+76738, *w21=w+76827, *w22=w+76916, *w23=w+77005;
  casadi_real *w24=w+77094, *w25=w+77183, *w26=w+77272, *w27=w+77361, *w28=w+77450, *w29=w+77539, *w30=w+77628, *w31=w+77717, *w32=w+77806, *w33=w+77895, *w34=w+77984, *w35=w+78073;
  casadi_real *w36=w+78162, *w37=w+78251, *w38=w+78340, *w39=w+78429, *w40=w+78518, *w41=w+78607, *w42=w+78696, *w43=w+78785, *w44=w+78874, *w45=w+78963, *w46=w+79052, *w47=w+79141;
  casadi_real *w48=w+79230, *w49=w+79319, *w50=w+79408, *w51=w+79497, *w52=w+79586, *w53=w+79675;
  const casadi_real **arg1=arg+3, *wr00, *wr02;
  /* #0: @0 = input[0][0] */
  wr00 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w01 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr02 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: {@3, @4} = sample_rk4(@0, @1, @2) */
  arg1[0]=wr00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w04;
  if (casadi_f13(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = steps_rk4_49(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  if (casadi_f99(arg1, res1, iw, w, 0)) return 1;
  /* #5: {@3, @5} = sample_rk4_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w05;
  if (casadi_f104(arg1, res1, iw, w, 0)) return 1;
  /* #6: {@0, @6} = sample_rk4_50(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w06;
  if (casadi_f104(arg1, res1, iw, w, 0)) return 1;
  /* #7: {@3, @7} = sample_rk4_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w07;
  if (casadi_f104(arg1, res1, iw, w, 0)) return 1;
  /* #8: {@0, @8} = sample_rk4_50(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w08;
  if (casadi_f104(arg1, res1, iw, w, 0)) return 1;
  /* #9: {@3, @9} = sample_rk4_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w09;
  if (casadi_f104(arg1, res1, iw, w, 0)) return 1;
  /* #10: {@0, @10} = sample_rk4_50(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w10;
  if (casadi_f104(arg1, res1, iw, w, 0)) return 1;
  /* #11: {@3, @11} = sample_rk4_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w11;
  if (casadi_f104(arg1, res1, iw, w, 0)) return 1;
  /* #12: {@0, @12} = sample_rk4_50(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w12;
  if (casadi_f104(arg1, res1, iw, w, 0)) return 1;
  /* #13: {@3, @13} = sample_rk4_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w13;
  if (casadi_f104(arg1, res1, iw, w, 0)) return 1;
  /* #14: {@0, @14} = sample_rk4_50(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w14;
  if (casadi_f104(arg1, res1, iw, w, 0)) return 1;
  /* #15: {@3, @15} = sample_rk4_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w15;
  if (casadi_f104(arg1, res1, iw, w, 0)) return 1;
  /* #16: {@0, @16} = sample_rk4_50(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w16;
  if (casadi_f104(arg1, res1, iw, w, 0)) return 1;
  /* #17: {@3, @17} = sample_rk4_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w17;
  if (casadi_f104(arg1, res1, iw, w, 0)) return 1;
  /* #18: {@0, @18} = sample_rk4_50(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w18;
  if (casadi_f104(arg1, res1, iw, w, 0)) return 1;
  /* #19: {@3, @19} = sample_rk4_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w19;
  if (casadi_f104(arg1, res1, iw, w, 0)) return 1;
  /* #20: {@0, @20} = sample_rk4_50(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w20;
  if (casadi_f104(arg1, res1, iw, w, 0)) return 1;
  /* #21: {@3, @21} = sample_rk4_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w21;
  if (casadi_f104(arg1, res1, iw, w, 0)) return 1;
  /* #22: {@0, @22} = sample_rk4_50(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w22;
  if (casadi_f104(arg1, res1, iw, w, 0)) return 1;
  /* #23: {@3, @23} = sample_rk4_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w23;
  if (casadi_f104(arg1, res1, iw, w, 0)) return 1;
  /* #24: {@0, @24} = sample_rk4_50(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w24;
  if (casadi_f104(arg1, res1, iw, w, 0)) return 1;
  /* #25: {@3, @25} = sample_rk4_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w25;
  if (casadi_f104(arg1, res1, iw, w, 0)) return 1;
  /* #26: {@0, @26} = sample_rk4_50(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w26;
  if (casadi_f104(arg1, res1, iw, w, 0)) return 1;
  /* #27: {@3, @27} = sample_rk4_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w27;
  if (casadi_f104(arg1, res1, iw, w, 0)) return 1;
  /* #28: {@0, @28} = sample_rk4_50(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w28;
  if (casadi_f104(arg1, res1, iw, w, 0)) return 1;
  /* #29: {@3, @29} = sample_rk4_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w29;
  if (casadi_f104(arg1, res1, iw, w, 0)) return 1;
  /* #30: {@0, @30} = sample_rk4_50(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w30;
  if (casadi_f104(arg1, res1, iw, w, 0)) return 1;
  /* #31: {@3, @31} = sample_rk4_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w31;
  if (casadi_f104(arg1, res1, iw, w, 0)) return 1;
  /* #32: {@0, @32} = sample_rk4_50(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w32;
  if (casadi_f104(arg1, res1, iw, w, 0)) return 1;
  /* #33: {@3, @33} = sample_rk4_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w33;
  if (casadi_f104(arg1, res1, iw, w, 0)) return 1;
  /* #34: {@0, @34} = sample_rk4_50(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w34;
  if (casadi_f104(arg1, res1, iw, w, 0)) return 1;
  /* #35: {@3, @35} = sample_rk4_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w35;
  if (casadi_f104(arg1, res1, iw, w, 0)) return 1;
  /* #36: {@0, @36} = sample_rk4_50(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w36;
  if (casadi_f104(arg1, res1, iw, w, 0)) return 1;
  /* #37: {@3, @37} = sample_rk4_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w37;
  if (casadi_f104(arg1, res1, iw, w, 0)) return 1;
  /* #38: {@0, @38} = sample_rk4_50(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w38;
  if (casadi_f104(arg1, res1, iw, w, 0)) return 1;
  /* #39: {@3, @39} = sample_rk4_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w39;
  if (casadi_f104(arg1, res1, iw, w, 0)) return 1;
  /* #40: {@0, @40} = sample_rk4_50(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w40;
  if (casadi_f104(arg1, res1, iw, w, 0)) return 1;
  /* #41: {@3, @41} = sample_rk4_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w41;
  if (casadi_f104(arg1, res1, iw, w, 0)) return 1;
  /* #42: {@0, @42} = sample_rk4_50(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w42;
  if (casadi_f104(arg1, res1, iw, w, 0)) return 1;
  /* #43: {@3, @43} = sample_rk4_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w43;
  if (casadi_f104(arg1, res1, iw, w, 0)) return 1;
  /* #44: {@0, @44} = sample_rk4_50(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w44;
  if (casadi_f104(arg1, res1, iw, w, 0)) return 1;
  /* #45: {@3, @45} = sample_rk4_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w45;
  if (casadi_f104(arg1, res1, iw, w, 0)) return 1;
  /* #46: {@0, @46} = sample_rk4_50(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w46;
  if (casadi_f104(arg1, res1, iw, w, 0)) return 1;
  /* #47: {@3, @47} = sample_rk4_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w47;
  if (casadi_f104(arg1, res1, iw, w, 0)) return 1;
  /* #48: {@0, @48} = sample_rk4_50(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w48;
  if (casadi_f104(arg1, res1, iw, w, 0)) return 1;
  /* #49: {@3, @49} = sample_rk4_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w49;
  if (casadi_f104(arg1, res1, iw, w, 0)) return 1;
  /* #50: {@0, @50} = sample_rk4_50(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w50;
  if (casadi_f104(arg1, res1, iw, w, 0)) return 1;
  /* #51: {@3, @51} = sample_rk4_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w51;
  if (casadi_f104(arg1, res1, iw, w, 0)) return 1;
  /* #52: {@0, @52} = sample_rk4_50(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w52;
  if (casadi_f104(arg1, res1, iw, w, 0)) return 1;
  /* #53: {@3, @53} = sample_rk4_50(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w53;
  if (casadi_f104(arg1, res1, iw, w, 0)) return 1;
  /* #54: output[0][0] = @3 */
  casadi_copy(w03, 55, res[0]);
  /* #55: output[1][0] = @4 */
  casadi_copy(w04, 89, res[1]);
  /* #56: output[1][1] = @5 */
  if (res[1]) casadi_copy(w05, 89, res[1]+89);
  /* #57: output[1][2] = @6 */
  if (res[1]) casadi_copy(w06, 89, res[1]+178);
  /* #58: output[1][3] = @7 */
  if (res[1]) casadi_copy(w07, 89, res[1]+267);
  /* #59: output[1][4] = @8 */
  if (res[1]) casadi_copy(w08, 89, res[1]+356);
  /* #60: output[1][5] = @9 */
  if (res[1]) casadi_copy(w09, 89, res[1]+445);
  /* #61: output[1][6] = @10 */
  if (res[1]) casadi_copy(w10, 89, res[1]+534);
  /* #62: output[1][7] = @11 */
  if (res[1]) casadi_copy(w11, 89, res[1]+623);
  /* #63: output[1][8] = @12 */
  if (res[1]) casadi_copy(w12, 89, res[1]+712);
  /* #64: output[1][9] = @13 */
  if (res[1]) casadi_copy(w13, 89, res[1]+801);
  /* #65: output[1][10] = @14 */
  if (res[1]) casadi_copy(w14, 89, res[1]+890);
  /* #66: output[1][11] = @15 */
  if (res[1]) casadi_copy(w15, 89, res[1]+979);
  /* #67: output[1][12] = @16 */
  if (res[1]) casadi_copy(w16, 89, res[1]+1068);
  /* #68: output[1][13] = @17 */
  if (res[1]) casadi_copy(w17, 89, res[1]+1157);
  /* #69: output[1][14] = @18 */
  if (res[1]) casadi_copy(w18, 89, res[1]+1246);
  /* #70: output[1][15] = @19 */
  if (res[1]) casadi_copy(w19, 89, res[1]+1335);
  /* #71: output[1][16] = @20 */
  if (res[1]) casadi_copy(w20, 89, res[1]+1424);
  /* #72: output[1][17] = @21 */
  if (res[1]) casadi_copy(w21, 89, res[1]+1513);
  /* #73: output[1][18] = @22 */
  if (res[1]) casadi_copy(w22, 89, res[1]+1602);
  /* #74: output[1][19] = @23 */
  if (res[1]) casadi_copy(w23, 89, res[1]+1691);
  /* #75: output[1][20] = @24 */
  if (res[1]) casadi_copy(w24, 89, res[1]+1780);
  /* #76: output[1][21] = @25 */
  if (res[1]) casadi_copy(w25, 89, res[1]+1869);
  /* #77: output[1][22] = @26 */
  if (res[1]) casadi_copy(w26, 89, res[1]+1958);
  /* #78: output[1][23] = @27 */
  if (res[1]) casadi_copy(w27, 89, res[1]+2047);
  /* #79: output[1][24] = @28 */
  if (res[1]) casadi_copy(w28, 89, res[1]+2136);
  /* #80: output[1][25] = @29 */
  if (res[1]) casadi_copy(w29, 89, res[1]+2225);
  /* #81: output[1][26] = @30 */
  if (res[1]) casadi_copy(w30, 89, res[1]+2314);
  /* #82: output[1][27] = @31 */
  if (res[1]) casadi_copy(w31, 89, res[1]+2403);
  /* #83: output[1][28] = @32 */
  if (res[1]) casadi_copy(w32, 89, res[1]+2492);
  /* #84: output[1][29] = @33 */
  if (res[1]) casadi_copy(w33, 89, res[1]+2581);
  /* #85: output[1][30] = @34 */
  if (res[1]) casadi_copy(w34, 89, res[1]+2670);
  /* #86: output[1][31] = @35 */
  if (res[1]) casadi_copy(w35, 89, res[1]+2759);
  /* #87: output[1][32] = @36 */
  if (res[1]) casadi_copy(w36, 89, res[1]+2848);
  /* #88: output[1][33] = @37 */
  if (res[1]) casadi_copy(w37, 89, res[1]+2937);
  /* #89: output[1][34] = @38 */
  if (res[1]) casadi_copy(w38, 89, res[1]+3026);
  /* #90: output[1][35] = @39 */
  if (res[1]) casadi_copy(w39, 89, res[1]+3115);
  /* #91: output[1][36] = @40 */
  if (res[1]) casadi_copy(w40, 89, res[1]+3204);
  /* #92: output[1][37] = @41 */
  if (res[1]) casadi_copy(w41, 89, res[1]+3293);
  /* #93: output[1][38] = @42 */
  if (res[1]) casadi_copy(w42, 89, res[1]+3382);
  /* #94: output[1][39] = @43 */
  if (res[1]) casadi_copy(w43, 89, res[1]+3471);
  /* #95: output[1][40] = @44 */
  if (res[1]) casadi_copy(w44, 89, res[1]+3560);
  /* #96: output[1][41] = @45 */
  if (res[1]) casadi_copy(w45, 89, res[1]+3649);
  /* #97: output[1][42] = @46 */
  if (res[1]) casadi_copy(w46, 89, res[1]+3738);
  /* #98: output[1][43] = @47 */
  if (res[1]) casadi_copy(w47, 89, res[1]+3827);
  /* #99: output[1][44] = @48 */
  if (res[1]) casadi_copy(w48, 89, res[1]+3916);
  /* #100: output[1][45] = @49 */
  if (res[1]) casadi_copy(w49, 89, res[1]+4005);
  /* #101: output[1][46] = @50 */
  if (res[1]) casadi_copy(w50, 89, res[1]+4094);
  /* #102: output[1][47] = @51 */
  if (res[1]) casadi_copy(w51, 89, res[1]+4183);
  /* #103: output[1][48] = @52 */
  if (res[1]) casadi_copy(w52, 89, res[1]+4272);
  /* #104: output[1][49] = @53 */
  if (res[1]) casadi_copy(w53, 89, res[1]+4361);
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_rk4_50(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f98(arg, res, iw, w, mem);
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
    case 0: return casadi_s4;
    case 1: return casadi_s0;
    case 2: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* chunk_rk4_50_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s4;
    case 1: return casadi_s6;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int chunk_rk4_50_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 50;
  if (sz_res) *sz_res = 15;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 79764;
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_rk4_50_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 50*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 15*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 79764*sizeof(casadi_real);
  return 0;
}

/* steps_rk4_2:(carry[55],dt,parameters[8231])->(carry_next[55]) */
static int casadi_f107(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+25063, w1, *w3=w+25118;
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
  casadi_copy(w0, 55, res[0]);
  return 0;
}

/* steps_rk4_4:(carry[55],dt,parameters[8231])->(carry_next[55]) */
static int casadi_f108(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+33405, w1, *w3=w+33460;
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
  if (casadi_f107(arg1, res1, iw, w, 0)) return 1;
  /* #6: output[0][0] = @3 */
  casadi_copy(w3, 55, res[0]);
  return 0;
}

/* steps_rk4_8:(carry[55],dt,parameters[8231])->(carry_next[55]) */
static int casadi_f109(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+41747, w1, *w3=w+41802;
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
  if (casadi_f107(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_rk4_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f108(arg1, res1, iw, w, 0)) return 1;
  /* #7: output[0][0] = @0 */
  casadi_copy(w0, 55, res[0]);
  return 0;
}

/* steps_rk4_16:(carry[55],dt,parameters[8231])->(carry_next[55]) */
static int casadi_f110(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+50089, w1, *w3=w+50144;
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
  if (casadi_f107(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_rk4_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f108(arg1, res1, iw, w, 0)) return 1;
  /* #7: @3 = steps_rk4_8(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f109(arg1, res1, iw, w, 0)) return 1;
  /* #8: output[0][0] = @3 */
  casadi_copy(w3, 55, res[0]);
  return 0;
}

/* steps_rk4_32:(carry[55],dt,parameters[8231])->(carry_next[55]) */
static int casadi_f111(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+58431, w1, *w3=w+58486;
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
  if (casadi_f107(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_rk4_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f108(arg1, res1, iw, w, 0)) return 1;
  /* #7: @3 = steps_rk4_8(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f109(arg1, res1, iw, w, 0)) return 1;
  /* #8: @0 = steps_rk4_16(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f110(arg1, res1, iw, w, 0)) return 1;
  /* #9: output[0][0] = @0 */
  casadi_copy(w0, 55, res[0]);
  return 0;
}

/* steps_rk4_99:(carry[55],dt,parameters[8231])->(carry_next[55]) */
static int casadi_f106(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+66773, w1, *w3=w+66828;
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
  if (casadi_f107(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_rk4_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f108(arg1, res1, iw, w, 0)) return 1;
  /* #7: @3 = steps_rk4_8(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f109(arg1, res1, iw, w, 0)) return 1;
  /* #8: @0 = steps_rk4_16(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f110(arg1, res1, iw, w, 0)) return 1;
  /* #9: @3 = steps_rk4_32(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f111(arg1, res1, iw, w, 0)) return 1;
  /* #10: @0 = steps_rk4_32(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f111(arg1, res1, iw, w, 0)) return 1;
  /* #11: @3 = steps_rk4_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f107(arg1, res1, iw, w, 0)) return 1;
  /* #12: @0 = step_rk4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #13: output[0][0] = @0 */
  casadi_copy(w0, 55, res[0]);
  return 0;
}

/* sample_rk4_100:(carry[55],dt,parameters[8231])->(carry_next[55],row[89]) */
static int casadi_f112(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *w0=w+75115, w1, *w3=w+75170, *w4=w+75225;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: {@3, @4} = sample_rk4(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  res1[1]=w4;
  if (casadi_f13(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = steps_rk4_99(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f106(arg1, res1, iw, w, 0)) return 1;
  /* #5: output[0][0] = @0 */
  casadi_copy(w0, 55, res[0]);
  /* #6: output[1][0] = @4 */
  casadi_copy(w4, 89, res[1]);
  return 0;
}

/* chunk_rk4_100:(carry[55],dt,parameters[8231])->(carry_end[55],samples[89x50]) */
static int casadi_f105(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *w00=w+83546, w01, *w03=w+83601, *w04=w+83656, *w05=w+83745, *w06=w+83834, *w07=w+83923, *w08=w+84012, *w09=w+84101, *w10=w+84190, *w11=w+84279;
  casadi_real *w12=w+84368, *w13=w+84457, *w14=w+84546, *w15=w+84635, *w16=w+84724, *w17=w+84813, *w18=w+84902, *w19=w+84991, *w20=w+85080, *w21=w+85169, *w22=w+85258, *w23=w+85347;
  casadi_real *w24=w+85436, *w25=w+85525, *w26=w+85614, *w27=w+85703, *w28=w+85792, *w29=w+85881, *w30=w+85970, *w31=w+86059, *w32=w+86148, *w33=w+86237, *w34=w+86326, *w35=w+86415;
  casadi_real *w36=w+86504, *w37=w+86593, *w38=w+86682, *w39=w+86771, *w40=w+86860, *w41=w+86949, *w42=w+87038, *w43=w+87127, *w44=w+87216, *w45=w+87305, *w46=w+87394, *w47=w+87483;
  casadi_real *w48=w+87572, *w49=w+87661, *w50=w+87750, *w51=w+87839, *w52=w+87928, *w53=w+88017;
  const casadi_real **arg1=arg+3, *wr00, *wr02;
  /* #0: @0 = input[0][0] */
  wr00 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w01 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr02 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: {@3, @4} = sample_rk4(@0, @1, @2) */
  arg1[0]=wr00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w04;
  if (casadi_f13(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = steps_rk4_99(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  if (casadi_f106(arg1, res1, iw, w, 0)) return 1;
  /* #5: {@3, @5} = sample_rk4_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w05;
  if (casadi_f112(arg1, res1, iw, w, 0)) return 1;
  /* #6: {@0, @6} = sample_rk4_100(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w06;
  if (casadi_f112(arg1, res1, iw, w, 0)) return 1;
  /* #7: {@3, @7} = sample_rk4_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w07;
  if (casadi_f112(arg1, res1, iw, w, 0)) return 1;
  /* #8: {@0, @8} = sample_rk4_100(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w08;
  if (casadi_f112(arg1, res1, iw, w, 0)) return 1;
  /* #9: {@3, @9} = sample_rk4_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w09;
  if (casadi_f112(arg1, res1, iw, w, 0)) return 1;
  /* #10: {@0, @10} = sample_rk4_100(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w10;
  if (casadi_f112(arg1, res1, iw, w, 0)) return 1;
  /* #11: {@3, @11} = sample_rk4_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w11;
  if (casadi_f112(arg1, res1, iw, w, 0)) return 1;
  /* #12: {@0, @12} = sample_rk4_100(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w12;
  if (casadi_f112(arg1, res1, iw, w, 0)) return 1;
  /* #13: {@3, @13} = sample_rk4_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w13;
  if (casadi_f112(arg1, res1, iw, w, 0)) return 1;
  /* #14: {@0, @14} = sample_rk4_100(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w14;
  if (casadi_f112(arg1, res1, iw, w, 0)) return 1;
  /* #15: {@3, @15} = sample_rk4_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w15;
  if (casadi_f112(arg1, res1, iw, w, 0)) return 1;
  /* #16: {@0, @16} = sample_rk4_100(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w16;
  if (casadi_f112(arg1, res1, iw, w, 0)) return 1;
  /* #17: {@3, @17} = sample_rk4_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w17;
  if (casadi_f112(arg1, res1, iw, w, 0)) return 1;
  /* #18: {@0, @18} = sample_rk4_100(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w18;
  if (casadi_f112(arg1, res1, iw, w, 0)) return 1;
  /* #19: {@3, @19} = sample_rk4_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w19;
  if (casadi_f112(arg1, res1, iw, w, 0)) return 1;
  /* #20: {@0, @20} = sample_rk4_100(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w20;
  if (casadi_f112(arg1, res1, iw, w, 0)) return 1;
  /* #21: {@3, @21} = sample_rk4_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w21;
  if (casadi_f112(arg1, res1, iw, w, 0)) return 1;
  /* #22: {@0, @22} = sample_rk4_100(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w22;
  if (casadi_f112(arg1, res1, iw, w, 0)) return 1;
  /* #23: {@3, @23} = sample_rk4_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w23;
  if (casadi_f112(arg1, res1, iw, w, 0)) return 1;
  /* #24: {@0, @24} = sample_rk4_100(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w24;
  if (casadi_f112(arg1, res1, iw, w, 0)) return 1;
  /* #25: {@3, @25} = sample_rk4_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w25;
  if (casadi_f112(arg1, res1, iw, w, 0)) return 1;
  /* #26: {@0, @26} = sample_rk4_100(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w26;
  if (casadi_f112(arg1, res1, iw, w, 0)) return 1;
  /* #27: {@3, @27} = sample_rk4_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w27;
  if (casadi_f112(arg1, res1, iw, w, 0)) return 1;
  /* #28: {@0, @28} = sample_rk4_100(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w28;
  if (casadi_f112(arg1, res1, iw, w, 0)) return 1;
  /* #29: {@3, @29} = sample_rk4_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w29;
  if (casadi_f112(arg1, res1, iw, w, 0)) return 1;
  /* #30: {@0, @30} = sample_rk4_100(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w30;
  if (casadi_f112(arg1, res1, iw, w, 0)) return 1;
  /* #31: {@3, @31} = sample_rk4_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w31;
  if (casadi_f112(arg1, res1, iw, w, 0)) return 1;
  /* #32: {@0, @32} = sample_rk4_100(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w32;
  if (casadi_f112(arg1, res1, iw, w, 0)) return 1;
  /* #33: {@3, @33} = sample_rk4_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w33;
  if (casadi_f112(arg1, res1, iw, w, 0)) return 1;
  /* #34: {@0, @34} = sample_rk4_100(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w34;
  if (casadi_f112(arg1, res1, iw, w, 0)) return 1;
  /* #35: {@3, @35} = sample_rk4_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w35;
  if (casadi_f112(arg1, res1, iw, w, 0)) return 1;
  /* #36: {@0, @36} = sample_rk4_100(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w36;
  if (casadi_f112(arg1, res1, iw, w, 0)) return 1;
  /* #37: {@3, @37} = sample_rk4_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w37;
  if (casadi_f112(arg1, res1, iw, w, 0)) return 1;
  /* #38: {@0, @38} = sample_rk4_100(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w38;
  if (casadi_f112(arg1, res1, iw, w, 0)) return 1;
  /* #39: {@3, @39} = sample_rk4_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w39;
  if (casadi_f112(arg1, res1, iw, w, 0)) return 1;
  /* #40: {@0, @40} = sample_rk4_100(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w40;
  if (casadi_f112(arg1, res1, iw, w, 0)) return 1;
  /* #41: {@3, @41} = sample_rk4_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w41;
  if (casadi_f112(arg1, res1, iw, w, 0)) return 1;
  /* #42: {@0, @42} = sample_rk4_100(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w42;
  if (casadi_f112(arg1, res1, iw, w, 0)) return 1;
  /* #43: {@3, @43} = sample_rk4_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w43;
  if (casadi_f112(arg1, res1, iw, w, 0)) return 1;
  /* #44: {@0, @44} = sample_rk4_100(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w44;
  if (casadi_f112(arg1, res1, iw, w, 0)) return 1;
  /* #45: {@3, @45} = sample_rk4_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w45;
  if (casadi_f112(arg1, res1, iw, w, 0)) return 1;
  /* #46: {@0, @46} = sample_rk4_100(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w46;
  if (casadi_f112(arg1, res1, iw, w, 0)) return 1;
  /* #47: {@3, @47} = sample_rk4_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w47;
  if (casadi_f112(arg1, res1, iw, w, 0)) return 1;
  /* #48: {@0, @48} = sample_rk4_100(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w48;
  if (casadi_f112(arg1, res1, iw, w, 0)) return 1;
  /* #49: {@3, @49} = sample_rk4_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w49;
  if (casadi_f112(arg1, res1, iw, w, 0)) return 1;
  /* #50: {@0, @50} = sample_rk4_100(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w50;
  if (casadi_f112(arg1, res1, iw, w, 0)) return 1;
  /* #51: {@3, @51} = sample_rk4_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w51;
  if (casadi_f112(arg1, res1, iw, w, 0)) return 1;
  /* #52: {@0, @52} = sample_rk4_100(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w52;
  if (casadi_f112(arg1, res1, iw, w, 0)) return 1;
  /* #53: {@3, @53} = sample_rk4_100(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w53;
  if (casadi_f112(arg1, res1, iw, w, 0)) return 1;
  /* #54: output[0][0] = @3 */
  casadi_copy(w03, 55, res[0]);
  /* #55: output[1][0] = @4 */
  casadi_copy(w04, 89, res[1]);
  /* #56: output[1][1] = @5 */
  if (res[1]) casadi_copy(w05, 89, res[1]+89);
  /* #57: output[1][2] = @6 */
  if (res[1]) casadi_copy(w06, 89, res[1]+178);
  /* #58: output[1][3] = @7 */
  if (res[1]) casadi_copy(w07, 89, res[1]+267);
  /* #59: output[1][4] = @8 */
  if (res[1]) casadi_copy(w08, 89, res[1]+356);
  /* #60: output[1][5] = @9 */
  if (res[1]) casadi_copy(w09, 89, res[1]+445);
  /* #61: output[1][6] = @10 */
  if (res[1]) casadi_copy(w10, 89, res[1]+534);
  /* #62: output[1][7] = @11 */
  if (res[1]) casadi_copy(w11, 89, res[1]+623);
  /* #63: output[1][8] = @12 */
  if (res[1]) casadi_copy(w12, 89, res[1]+712);
  /* #64: output[1][9] = @13 */
  if (res[1]) casadi_copy(w13, 89, res[1]+801);
  /* #65: output[1][10] = @14 */
  if (res[1]) casadi_copy(w14, 89, res[1]+890);
  /* #66: output[1][11] = @15 */
  if (res[1]) casadi_copy(w15, 89, res[1]+979);
  /* #67: output[1][12] = @16 */
  if (res[1]) casadi_copy(w16, 89, res[1]+1068);
  /* #68: output[1][13] = @17 */
  if (res[1]) casadi_copy(w17, 89, res[1]+1157);
  /* #69: output[1][14] = @18 */
  if (res[1]) casadi_copy(w18, 89, res[1]+1246);
  /* #70: output[1][15] = @19 */
  if (res[1]) casadi_copy(w19, 89, res[1]+1335);
  /* #71: output[1][16] = @20 */
  if (res[1]) casadi_copy(w20, 89, res[1]+1424);
  /* #72: output[1][17] = @21 */
  if (res[1]) casadi_copy(w21, 89, res[1]+1513);
  /* #73: output[1][18] = @22 */
  if (res[1]) casadi_copy(w22, 89, res[1]+1602);
  /* #74: output[1][19] = @23 */
  if (res[1]) casadi_copy(w23, 89, res[1]+1691);
  /* #75: output[1][20] = @24 */
  if (res[1]) casadi_copy(w24, 89, res[1]+1780);
  /* #76: output[1][21] = @25 */
  if (res[1]) casadi_copy(w25, 89, res[1]+1869);
  /* #77: output[1][22] = @26 */
  if (res[1]) casadi_copy(w26, 89, res[1]+1958);
  /* #78: output[1][23] = @27 */
  if (res[1]) casadi_copy(w27, 89, res[1]+2047);
  /* #79: output[1][24] = @28 */
  if (res[1]) casadi_copy(w28, 89, res[1]+2136);
  /* #80: output[1][25] = @29 */
  if (res[1]) casadi_copy(w29, 89, res[1]+2225);
  /* #81: output[1][26] = @30 */
  if (res[1]) casadi_copy(w30, 89, res[1]+2314);
  /* #82: output[1][27] = @31 */
  if (res[1]) casadi_copy(w31, 89, res[1]+2403);
  /* #83: output[1][28] = @32 */
  if (res[1]) casadi_copy(w32, 89, res[1]+2492);
  /* #84: output[1][29] = @33 */
  if (res[1]) casadi_copy(w33, 89, res[1]+2581);
  /* #85: output[1][30] = @34 */
  if (res[1]) casadi_copy(w34, 89, res[1]+2670);
  /* #86: output[1][31] = @35 */
  if (res[1]) casadi_copy(w35, 89, res[1]+2759);
  /* #87: output[1][32] = @36 */
  if (res[1]) casadi_copy(w36, 89, res[1]+2848);
  /* #88: output[1][33] = @37 */
  if (res[1]) casadi_copy(w37, 89, res[1]+2937);
  /* #89: output[1][34] = @38 */
  if (res[1]) casadi_copy(w38, 89, res[1]+3026);
  /* #90: output[1][35] = @39 */
  if (res[1]) casadi_copy(w39, 89, res[1]+3115);
  /* #91: output[1][36] = @40 */
  if (res[1]) casadi_copy(w40, 89, res[1]+3204);
  /* #92: output[1][37] = @41 */
  if (res[1]) casadi_copy(w41, 89, res[1]+3293);
  /* #93: output[1][38] = @42 */
  if (res[1]) casadi_copy(w42, 89, res[1]+3382);
  /* #94: output[1][39] = @43 */
  if (res[1]) casadi_copy(w43, 89, res[1]+3471);
  /* #95: output[1][40] = @44 */
  if (res[1]) casadi_copy(w44, 89, res[1]+3560);
  /* #96: output[1][41] = @45 */
  if (res[1]) casadi_copy(w45, 89, res[1]+3649);
  /* #97: output[1][42] = @46 */
  if (res[1]) casadi_copy(w46, 89, res[1]+3738);
  /* #98: output[1][43] = @47 */
  if (res[1]) casadi_copy(w47, 89, res[1]+3827);
  /* #99: output[1][44] = @48 */
  if (res[1]) casadi_copy(w48, 89, res[1]+3916);
  /* #100: output[1][45] = @49 */
  if (res[1]) casadi_copy(w49, 89, res[1]+4005);
  /* #101: output[1][46] = @50 */
  if (res[1]) casadi_copy(w50, 89, res[1]+4094);
  /* #102: output[1][47] = @51 */
  if (res[1]) casadi_copy(w51, 89, res[1]+4183);
  /* #103: output[1][48] = @52 */
  if (res[1]) casadi_copy(w52, 89, res[1]+4272);
  /* #104: output[1][49] = @53 */
  if (res[1]) casadi_copy(w53, 89, res[1]+4361);
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_rk4_100(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f105(arg, res, iw, w, mem);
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
    case 0: return casadi_s4;
    case 1: return casadi_s0;
    case 2: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* chunk_rk4_100_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s4;
    case 1: return casadi_s6;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int chunk_rk4_100_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 53;
  if (sz_res) *sz_res = 15;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 88106;
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_rk4_100_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 53*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 15*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 88106*sizeof(casadi_real);
  return 0;
}

/* steps_rk4_2:(carry[55],dt,parameters[8231])->(carry_next[55]) */
static int casadi_f115(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+25063, w1, *w3=w+25118;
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
  casadi_copy(w0, 55, res[0]);
  return 0;
}

/* steps_rk4_4:(carry[55],dt,parameters[8231])->(carry_next[55]) */
static int casadi_f116(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+33405, w1, *w3=w+33460;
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
  if (casadi_f115(arg1, res1, iw, w, 0)) return 1;
  /* #6: output[0][0] = @3 */
  casadi_copy(w3, 55, res[0]);
  return 0;
}

/* steps_rk4_8:(carry[55],dt,parameters[8231])->(carry_next[55]) */
static int casadi_f117(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+41747, w1, *w3=w+41802;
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
  if (casadi_f115(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_rk4_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f116(arg1, res1, iw, w, 0)) return 1;
  /* #7: output[0][0] = @0 */
  casadi_copy(w0, 55, res[0]);
  return 0;
}

/* steps_rk4_16:(carry[55],dt,parameters[8231])->(carry_next[55]) */
static int casadi_f118(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+50089, w1, *w3=w+50144;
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
  if (casadi_f115(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_rk4_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f116(arg1, res1, iw, w, 0)) return 1;
  /* #7: @3 = steps_rk4_8(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f117(arg1, res1, iw, w, 0)) return 1;
  /* #8: output[0][0] = @3 */
  casadi_copy(w3, 55, res[0]);
  return 0;
}

/* steps_rk4_32:(carry[55],dt,parameters[8231])->(carry_next[55]) */
static int casadi_f119(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+58431, w1, *w3=w+58486;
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
  if (casadi_f115(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_rk4_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f116(arg1, res1, iw, w, 0)) return 1;
  /* #7: @3 = steps_rk4_8(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f117(arg1, res1, iw, w, 0)) return 1;
  /* #8: @0 = steps_rk4_16(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f118(arg1, res1, iw, w, 0)) return 1;
  /* #9: output[0][0] = @0 */
  casadi_copy(w0, 55, res[0]);
  return 0;
}

/* steps_rk4_64:(carry[55],dt,parameters[8231])->(carry_next[55]) */
static int casadi_f120(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+66773, w1, *w3=w+66828;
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
  if (casadi_f115(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_rk4_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f116(arg1, res1, iw, w, 0)) return 1;
  /* #7: @3 = steps_rk4_8(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f117(arg1, res1, iw, w, 0)) return 1;
  /* #8: @0 = steps_rk4_16(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f118(arg1, res1, iw, w, 0)) return 1;
  /* #9: @3 = steps_rk4_32(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f119(arg1, res1, iw, w, 0)) return 1;
  /* #10: output[0][0] = @3 */
  casadi_copy(w3, 55, res[0]);
  return 0;
}

/* steps_rk4_199:(carry[55],dt,parameters[8231])->(carry_next[55]) */
static int casadi_f114(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+75115, w1, *w3=w+75170;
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
  if (casadi_f115(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_rk4_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f116(arg1, res1, iw, w, 0)) return 1;
  /* #7: @3 = steps_rk4_8(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f117(arg1, res1, iw, w, 0)) return 1;
  /* #8: @0 = steps_rk4_16(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f118(arg1, res1, iw, w, 0)) return 1;
  /* #9: @3 = steps_rk4_32(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f119(arg1, res1, iw, w, 0)) return 1;
  /* #10: @0 = steps_rk4_64(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f120(arg1, res1, iw, w, 0)) return 1;
  /* #11: @3 = steps_rk4_64(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f120(arg1, res1, iw, w, 0)) return 1;
  /* #12: @0 = steps_rk4_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f116(arg1, res1, iw, w, 0)) return 1;
  /* #13: @3 = steps_rk4_2(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f115(arg1, res1, iw, w, 0)) return 1;
  /* #14: @0 = step_rk4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #15: output[0][0] = @0 */
  casadi_copy(w0, 55, res[0]);
  return 0;
}

/* sample_rk4_200:(carry[55],dt,parameters[8231])->(carry_next[55],row[89]) */
static int casadi_f121(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *w0=w+83457, w1, *w3=w+83512, *w4=w+83567;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: {@3, @4} = sample_rk4(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  res1[1]=w4;
  if (casadi_f13(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = steps_rk4_199(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f114(arg1, res1, iw, w, 0)) return 1;
  /* #5: output[0][0] = @0 */
  casadi_copy(w0, 55, res[0]);
  /* #6: output[1][0] = @4 */
  casadi_copy(w4, 89, res[1]);
  return 0;
}

/* chunk_rk4_200:(carry[55],dt,parameters[8231])->(carry_end[55],samples[89x50]) */
static int casadi_f113(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *w00=w+91888, w01, *w03=w+91943, *w04=w+91998, *w05=w+92087, *w06=w+92176, *w07=w+92265, *w08=w+92354, *w09=w+92443, *w10=w+92532, *w11=w+92621;
  casadi_real *w12=w+92710, *w13=w+92799, *w14=w+92888, *w15=w+92977, *w16=w+93066, *w17=w+93155, *w18=w+93244, *w19=w+93333, *w20=w+93422, *w21=w+93511, *w22=w+93600, *w23=w+93689;
  casadi_real *w24=w+93778, *w25=w+93867, *w26=w+93956, *w27=w+94045, *w28=w+94134, *w29=w+94223, *w30=w+94312, *w31=w+94401, *w32=w+94490, *w33=w+94579, *w34=w+94668, *w35=w+94757;
  casadi_real *w36=w+94846, *w37=w+94935, *w38=w+95024, *w39=w+95113, *w40=w+95202, *w41=w+95291, *w42=w+95380, *w43=w+95469, *w44=w+95558, *w45=w+95647, *w46=w+95736, *w47=w+95825;
  casadi_real *w48=w+95914, *w49=w+96003, *w50=w+96092, *w51=w+96181, *w52=w+96270, *w53=w+96359;
  const casadi_real **arg1=arg+3, *wr00, *wr02;
  /* #0: @0 = input[0][0] */
  wr00 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w01 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr02 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: {@3, @4} = sample_rk4(@0, @1, @2) */
  arg1[0]=wr00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w04;
  if (casadi_f13(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = steps_rk4_199(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  if (casadi_f114(arg1, res1, iw, w, 0)) return 1;
  /* #5: {@3, @5} = sample_rk4_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w05;
  if (casadi_f121(arg1, res1, iw, w, 0)) return 1;
  /* #6: {@0, @6} = sample_rk4_200(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w06;
  if (casadi_f121(arg1, res1, iw, w, 0)) return 1;
  /* #7: {@3, @7} = sample_rk4_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w07;
  if (casadi_f121(arg1, res1, iw, w, 0)) return 1;
  /* #8: {@0, @8} = sample_rk4_200(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w08;
  if (casadi_f121(arg1, res1, iw, w, 0)) return 1;
  /* #9: {@3, @9} = sample_rk4_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w09;
  if (casadi_f121(arg1, res1, iw, w, 0)) return 1;
  /* #10: {@0, @10} = sample_rk4_200(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w10;
  if (casadi_f121(arg1, res1, iw, w, 0)) return 1;
  /* #11: {@3, @11} = sample_rk4_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w11;
  if (casadi_f121(arg1, res1, iw, w, 0)) return 1;
  /* #12: {@0, @12} = sample_rk4_200(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w12;
  if (casadi_f121(arg1, res1, iw, w, 0)) return 1;
  /* #13: {@3, @13} = sample_rk4_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w13;
  if (casadi_f121(arg1, res1, iw, w, 0)) return 1;
  /* #14: {@0, @14} = sample_rk4_200(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w14;
  if (casadi_f121(arg1, res1, iw, w, 0)) return 1;
  /* #15: {@3, @15} = sample_rk4_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w15;
  if (casadi_f121(arg1, res1, iw, w, 0)) return 1;
  /* #16: {@0, @16} = sample_rk4_200(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w16;
  if (casadi_f121(arg1, res1, iw, w, 0)) return 1;
  /* #17: {@3, @17} = sample_rk4_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w17;
  if (casadi_f121(arg1, res1, iw, w, 0)) return 1;
  /* #18: {@0, @18} = sample_rk4_200(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w18;
  if (casadi_f121(arg1, res1, iw, w, 0)) return 1;
  /* #19: {@3, @19} = sample_rk4_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w19;
  if (casadi_f121(arg1, res1, iw, w, 0)) return 1;
  /* #20: {@0, @20} = sample_rk4_200(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w20;
  if (casadi_f121(arg1, res1, iw, w, 0)) return 1;
  /* #21: {@3, @21} = sample_rk4_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w21;
  if (casadi_f121(arg1, res1, iw, w, 0)) return 1;
  /* #22: {@0, @22} = sample_rk4_200(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w22;
  if (casadi_f121(arg1, res1, iw, w, 0)) return 1;
  /* #23: {@3, @23} = sample_rk4_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w23;
  if (casadi_f121(arg1, res1, iw, w, 0)) return 1;
  /* #24: {@0, @24} = sample_rk4_200(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w24;
  if (casadi_f121(arg1, res1, iw, w, 0)) return 1;
  /* #25: {@3, @25} = sample_rk4_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w25;
  if (casadi_f121(arg1, res1, iw, w, 0)) return 1;
  /* #26: {@0, @26} = sample_rk4_200(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w26;
  if (casadi_f121(arg1, res1, iw, w, 0)) return 1;
  /* #27: {@3, @27} = sample_rk4_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w27;
  if (casadi_f121(arg1, res1, iw, w, 0)) return 1;
  /* #28: {@0, @28} = sample_rk4_200(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w28;
  if (casadi_f121(arg1, res1, iw, w, 0)) return 1;
  /* #29: {@3, @29} = sample_rk4_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w29;
  if (casadi_f121(arg1, res1, iw, w, 0)) return 1;
  /* #30: {@0, @30} = sample_rk4_200(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w30;
  if (casadi_f121(arg1, res1, iw, w, 0)) return 1;
  /* #31: {@3, @31} = sample_rk4_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w31;
  if (casadi_f121(arg1, res1, iw, w, 0)) return 1;
  /* #32: {@0, @32} = sample_rk4_200(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w32;
  if (casadi_f121(arg1, res1, iw, w, 0)) return 1;
  /* #33: {@3, @33} = sample_rk4_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w33;
  if (casadi_f121(arg1, res1, iw, w, 0)) return 1;
  /* #34: {@0, @34} = sample_rk4_200(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w34;
  if (casadi_f121(arg1, res1, iw, w, 0)) return 1;
  /* #35: {@3, @35} = sample_rk4_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w35;
  if (casadi_f121(arg1, res1, iw, w, 0)) return 1;
  /* #36: {@0, @36} = sample_rk4_200(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w36;
  if (casadi_f121(arg1, res1, iw, w, 0)) return 1;
  /* #37: {@3, @37} = sample_rk4_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w37;
  if (casadi_f121(arg1, res1, iw, w, 0)) return 1;
  /* #38: {@0, @38} = sample_rk4_200(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w38;
  if (casadi_f121(arg1, res1, iw, w, 0)) return 1;
  /* #39: {@3, @39} = sample_rk4_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w39;
  if (casadi_f121(arg1, res1, iw, w, 0)) return 1;
  /* #40: {@0, @40} = sample_rk4_200(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w40;
  if (casadi_f121(arg1, res1, iw, w, 0)) return 1;
  /* #41: {@3, @41} = sample_rk4_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w41;
  if (casadi_f121(arg1, res1, iw, w, 0)) return 1;
  /* #42: {@0, @42} = sample_rk4_200(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w42;
  if (casadi_f121(arg1, res1, iw, w, 0)) return 1;
  /* #43: {@3, @43} = sample_rk4_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w43;
  if (casadi_f121(arg1, res1, iw, w, 0)) return 1;
  /* #44: {@0, @44} = sample_rk4_200(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w44;
  if (casadi_f121(arg1, res1, iw, w, 0)) return 1;
  /* #45: {@3, @45} = sample_rk4_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w45;
  if (casadi_f121(arg1, res1, iw, w, 0)) return 1;
  /* #46: {@0, @46} = sample_rk4_200(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w46;
  if (casadi_f121(arg1, res1, iw, w, 0)) return 1;
  /* #47: {@3, @47} = sample_rk4_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w47;
  if (casadi_f121(arg1, res1, iw, w, 0)) return 1;
  /* #48: {@0, @48} = sample_rk4_200(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w48;
  if (casadi_f121(arg1, res1, iw, w, 0)) return 1;
  /* #49: {@3, @49} = sample_rk4_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w49;
  if (casadi_f121(arg1, res1, iw, w, 0)) return 1;
  /* #50: {@0, @50} = sample_rk4_200(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w50;
  if (casadi_f121(arg1, res1, iw, w, 0)) return 1;
  /* #51: {@3, @51} = sample_rk4_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w51;
  if (casadi_f121(arg1, res1, iw, w, 0)) return 1;
  /* #52: {@0, @52} = sample_rk4_200(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w52;
  if (casadi_f121(arg1, res1, iw, w, 0)) return 1;
  /* #53: {@3, @53} = sample_rk4_200(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w53;
  if (casadi_f121(arg1, res1, iw, w, 0)) return 1;
  /* #54: output[0][0] = @3 */
  casadi_copy(w03, 55, res[0]);
  /* #55: output[1][0] = @4 */
  casadi_copy(w04, 89, res[1]);
  /* #56: output[1][1] = @5 */
  if (res[1]) casadi_copy(w05, 89, res[1]+89);
  /* #57: output[1][2] = @6 */
  if (res[1]) casadi_copy(w06, 89, res[1]+178);
  /* #58: output[1][3] = @7 */
  if (res[1]) casadi_copy(w07, 89, res[1]+267);
  /* #59: output[1][4] = @8 */
  if (res[1]) casadi_copy(w08, 89, res[1]+356);
  /* #60: output[1][5] = @9 */
  if (res[1]) casadi_copy(w09, 89, res[1]+445);
  /* #61: output[1][6] = @10 */
  if (res[1]) casadi_copy(w10, 89, res[1]+534);
  /* #62: output[1][7] = @11 */
  if (res[1]) casadi_copy(w11, 89, res[1]+623);
  /* #63: output[1][8] = @12 */
  if (res[1]) casadi_copy(w12, 89, res[1]+712);
  /* #64: output[1][9] = @13 */
  if (res[1]) casadi_copy(w13, 89, res[1]+801);
  /* #65: output[1][10] = @14 */
  if (res[1]) casadi_copy(w14, 89, res[1]+890);
  /* #66: output[1][11] = @15 */
  if (res[1]) casadi_copy(w15, 89, res[1]+979);
  /* #67: output[1][12] = @16 */
  if (res[1]) casadi_copy(w16, 89, res[1]+1068);
  /* #68: output[1][13] = @17 */
  if (res[1]) casadi_copy(w17, 89, res[1]+1157);
  /* #69: output[1][14] = @18 */
  if (res[1]) casadi_copy(w18, 89, res[1]+1246);
  /* #70: output[1][15] = @19 */
  if (res[1]) casadi_copy(w19, 89, res[1]+1335);
  /* #71: output[1][16] = @20 */
  if (res[1]) casadi_copy(w20, 89, res[1]+1424);
  /* #72: output[1][17] = @21 */
  if (res[1]) casadi_copy(w21, 89, res[1]+1513);
  /* #73: output[1][18] = @22 */
  if (res[1]) casadi_copy(w22, 89, res[1]+1602);
  /* #74: output[1][19] = @23 */
  if (res[1]) casadi_copy(w23, 89, res[1]+1691);
  /* #75: output[1][20] = @24 */
  if (res[1]) casadi_copy(w24, 89, res[1]+1780);
  /* #76: output[1][21] = @25 */
  if (res[1]) casadi_copy(w25, 89, res[1]+1869);
  /* #77: output[1][22] = @26 */
  if (res[1]) casadi_copy(w26, 89, res[1]+1958);
  /* #78: output[1][23] = @27 */
  if (res[1]) casadi_copy(w27, 89, res[1]+2047);
  /* #79: output[1][24] = @28 */
  if (res[1]) casadi_copy(w28, 89, res[1]+2136);
  /* #80: output[1][25] = @29 */
  if (res[1]) casadi_copy(w29, 89, res[1]+2225);
  /* #81: output[1][26] = @30 */
  if (res[1]) casadi_copy(w30, 89, res[1]+2314);
  /* #82: output[1][27] = @31 */
  if (res[1]) casadi_copy(w31, 89, res[1]+2403);
  /* #83: output[1][28] = @32 */
  if (res[1]) casadi_copy(w32, 89, res[1]+2492);
  /* #84: output[1][29] = @33 */
  if (res[1]) casadi_copy(w33, 89, res[1]+2581);
  /* #85: output[1][30] = @34 */
  if (res[1]) casadi_copy(w34, 89, res[1]+2670);
  /* #86: output[1][31] = @35 */
  if (res[1]) casadi_copy(w35, 89, res[1]+2759);
  /* #87: output[1][32] = @36 */
  if (res[1]) casadi_copy(w36, 89, res[1]+2848);
  /* #88: output[1][33] = @37 */
  if (res[1]) casadi_copy(w37, 89, res[1]+2937);
  /* #89: output[1][34] = @38 */
  if (res[1]) casadi_copy(w38, 89, res[1]+3026);
  /* #90: output[1][35] = @39 */
  if (res[1]) casadi_copy(w39, 89, res[1]+3115);
  /* #91: output[1][36] = @40 */
  if (res[1]) casadi_copy(w40, 89, res[1]+3204);
  /* #92: output[1][37] = @41 */
  if (res[1]) casadi_copy(w41, 89, res[1]+3293);
  /* #93: output[1][38] = @42 */
  if (res[1]) casadi_copy(w42, 89, res[1]+3382);
  /* #94: output[1][39] = @43 */
  if (res[1]) casadi_copy(w43, 89, res[1]+3471);
  /* #95: output[1][40] = @44 */
  if (res[1]) casadi_copy(w44, 89, res[1]+3560);
  /* #96: output[1][41] = @45 */
  if (res[1]) casadi_copy(w45, 89, res[1]+3649);
  /* #97: output[1][42] = @46 */
  if (res[1]) casadi_copy(w46, 89, res[1]+3738);
  /* #98: output[1][43] = @47 */
  if (res[1]) casadi_copy(w47, 89, res[1]+3827);
  /* #99: output[1][44] = @48 */
  if (res[1]) casadi_copy(w48, 89, res[1]+3916);
  /* #100: output[1][45] = @49 */
  if (res[1]) casadi_copy(w49, 89, res[1]+4005);
  /* #101: output[1][46] = @50 */
  if (res[1]) casadi_copy(w50, 89, res[1]+4094);
  /* #102: output[1][47] = @51 */
  if (res[1]) casadi_copy(w51, 89, res[1]+4183);
  /* #103: output[1][48] = @52 */
  if (res[1]) casadi_copy(w52, 89, res[1]+4272);
  /* #104: output[1][49] = @53 */
  if (res[1]) casadi_copy(w53, 89, res[1]+4361);
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_rk4_200(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f113(arg, res, iw, w, mem);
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
    case 0: return casadi_s4;
    case 1: return casadi_s0;
    case 2: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* chunk_rk4_200_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s4;
    case 1: return casadi_s6;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int chunk_rk4_200_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 56;
  if (sz_res) *sz_res = 16;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 96448;
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_rk4_200_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 56*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 16*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 96448*sizeof(casadi_real);
  return 0;
}

/* steps_rk4_2:(carry[55],dt,parameters[8231])->(carry_next[55]) */
static int casadi_f124(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+25063, w1, *w3=w+25118;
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
  casadi_copy(w0, 55, res[0]);
  return 0;
}

/* steps_rk4_4:(carry[55],dt,parameters[8231])->(carry_next[55]) */
static int casadi_f125(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+33405, w1, *w3=w+33460;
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
  if (casadi_f124(arg1, res1, iw, w, 0)) return 1;
  /* #6: output[0][0] = @3 */
  casadi_copy(w3, 55, res[0]);
  return 0;
}

/* steps_rk4_8:(carry[55],dt,parameters[8231])->(carry_next[55]) */
static int casadi_f126(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+41747, w1, *w3=w+41802;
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
  if (casadi_f124(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_rk4_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f125(arg1, res1, iw, w, 0)) return 1;
  /* #7: output[0][0] = @0 */
  casadi_copy(w0, 55, res[0]);
  return 0;
}

/* steps_rk4_16:(carry[55],dt,parameters[8231])->(carry_next[55]) */
static int casadi_f127(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+50089, w1, *w3=w+50144;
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
  if (casadi_f124(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_rk4_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f125(arg1, res1, iw, w, 0)) return 1;
  /* #7: @3 = steps_rk4_8(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f126(arg1, res1, iw, w, 0)) return 1;
  /* #8: output[0][0] = @3 */
  casadi_copy(w3, 55, res[0]);
  return 0;
}

/* steps_rk4_32:(carry[55],dt,parameters[8231])->(carry_next[55]) */
static int casadi_f128(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+58431, w1, *w3=w+58486;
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
  if (casadi_f124(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_rk4_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f125(arg1, res1, iw, w, 0)) return 1;
  /* #7: @3 = steps_rk4_8(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f126(arg1, res1, iw, w, 0)) return 1;
  /* #8: @0 = steps_rk4_16(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f127(arg1, res1, iw, w, 0)) return 1;
  /* #9: output[0][0] = @0 */
  casadi_copy(w0, 55, res[0]);
  return 0;
}

/* steps_rk4_64:(carry[55],dt,parameters[8231])->(carry_next[55]) */
static int casadi_f129(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+66773, w1, *w3=w+66828;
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
  if (casadi_f124(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_rk4_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f125(arg1, res1, iw, w, 0)) return 1;
  /* #7: @3 = steps_rk4_8(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f126(arg1, res1, iw, w, 0)) return 1;
  /* #8: @0 = steps_rk4_16(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f127(arg1, res1, iw, w, 0)) return 1;
  /* #9: @3 = steps_rk4_32(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f128(arg1, res1, iw, w, 0)) return 1;
  /* #10: output[0][0] = @3 */
  casadi_copy(w3, 55, res[0]);
  return 0;
}

/* steps_rk4_128:(carry[55],dt,parameters[8231])->(carry_next[55]) */
static int casadi_f130(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+75115, w1, *w3=w+75170;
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
  if (casadi_f124(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_rk4_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f125(arg1, res1, iw, w, 0)) return 1;
  /* #7: @3 = steps_rk4_8(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f126(arg1, res1, iw, w, 0)) return 1;
  /* #8: @0 = steps_rk4_16(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f127(arg1, res1, iw, w, 0)) return 1;
  /* #9: @3 = steps_rk4_32(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f128(arg1, res1, iw, w, 0)) return 1;
  /* #10: @0 = steps_rk4_64(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f129(arg1, res1, iw, w, 0)) return 1;
  /* #11: output[0][0] = @0 */
  casadi_copy(w0, 55, res[0]);
  return 0;
}

/* steps_rk4_499:(carry[55],dt,parameters[8231])->(carry_next[55]) */
static int casadi_f123(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+1, *w0=w+83457, w1, *w3=w+83512;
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
  if (casadi_f124(arg1, res1, iw, w, 0)) return 1;
  /* #6: @0 = steps_rk4_4(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f125(arg1, res1, iw, w, 0)) return 1;
  /* #7: @3 = steps_rk4_8(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f126(arg1, res1, iw, w, 0)) return 1;
  /* #8: @0 = steps_rk4_16(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f127(arg1, res1, iw, w, 0)) return 1;
  /* #9: @3 = steps_rk4_32(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f128(arg1, res1, iw, w, 0)) return 1;
  /* #10: @0 = steps_rk4_64(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f129(arg1, res1, iw, w, 0)) return 1;
  /* #11: @3 = steps_rk4_128(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f130(arg1, res1, iw, w, 0)) return 1;
  /* #12: @0 = steps_rk4_128(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f130(arg1, res1, iw, w, 0)) return 1;
  /* #13: @3 = steps_rk4_64(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f129(arg1, res1, iw, w, 0)) return 1;
  /* #14: @0 = steps_rk4_32(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f128(arg1, res1, iw, w, 0)) return 1;
  /* #15: @3 = steps_rk4_16(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f127(arg1, res1, iw, w, 0)) return 1;
  /* #16: @0 = steps_rk4_2(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f124(arg1, res1, iw, w, 0)) return 1;
  /* #17: @3 = step_rk4(@0, @1, @2) */
  arg1[0]=w0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
  /* #18: output[0][0] = @3 */
  casadi_copy(w3, 55, res[0]);
  return 0;
}

/* sample_rk4_500:(carry[55],dt,parameters[8231])->(carry_next[55],row[89]) */
static int casadi_f131(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *w0=w+91799, w1, *w3=w+91854, *w4=w+91909;
  const casadi_real **arg1=arg+3, *wr0, *wr2;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w1 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr2 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: {@3, @4} = sample_rk4(@0, @1, @2) */
  arg1[0]=wr0;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w3;
  res1[1]=w4;
  if (casadi_f13(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = steps_rk4_499(@3, @1, @2) */
  arg1[0]=w3;
  arg1[1]=(&w1);
  arg1[2]=wr2;
  res1[0]=w0;
  if (casadi_f123(arg1, res1, iw, w, 0)) return 1;
  /* #5: output[0][0] = @0 */
  casadi_copy(w0, 55, res[0]);
  /* #6: output[1][0] = @4 */
  casadi_copy(w4, 89, res[1]);
  return 0;
}

/* chunk_rk4_500:(carry[55],dt,parameters[8231])->(carry_end[55],samples[89x50]) */
static int casadi_f122(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *w00=w+100230, w01, *w03=w+100285, *w04=w+100340, *w05=w+100429, *w06=w+100518, *w07=w+100607, *w08=w+100696, *w09=w+100785, *w10=w+100874, *w11=w+100963;
  casadi_real *w12=w+101052, *w13=w+101141, *w14=w+101230, *w15=w+101319, *w16=w+101408, *w17=w+101497, *w18=w+101586, *w19=w+101675, *w20=w+101764, *w21=w+101853, *w22=w+101942, *w23=w+102031;
  casadi_real *w24=w+102120, *w25=w+102209, *w26=w+102298, *w27=w+102387, *w28=w+102476, *w29=w+102565, *w30=w+102654, *w31=w+102743, *w32=w+102832, *w33=w+102921, *w34=w+103010, *w35=w+103099;
  casadi_real *w36=w+103188, *w37=w+103277, *w38=w+103366, *w39=w+103455, *w40=w+103544, *w41=w+103633, *w42=w+103722, *w43=w+103811, *w44=w+103900, *w45=w+103989, *w46=w+104078, *w47=w+104167;
  casadi_real *w48=w+104256, *w49=w+104345, *w50=w+104434, *w51=w+104523, *w52=w+104612, *w53=w+104701;
  const casadi_real **arg1=arg+3, *wr00, *wr02;
  /* #0: @0 = input[0][0] */
  wr00 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  w01 = arg[1] ? arg[1][0] : 0;
  /* #2: @2 = input[2][0] */
  wr02 = arg[2] ? arg[2] : casadi_zeros;
  /* #3: {@3, @4} = sample_rk4(@0, @1, @2) */
  arg1[0]=wr00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w04;
  if (casadi_f13(arg1, res1, iw, w, 0)) return 1;
  /* #4: @0 = steps_rk4_499(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  if (casadi_f123(arg1, res1, iw, w, 0)) return 1;
  /* #5: {@3, @5} = sample_rk4_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w05;
  if (casadi_f131(arg1, res1, iw, w, 0)) return 1;
  /* #6: {@0, @6} = sample_rk4_500(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w06;
  if (casadi_f131(arg1, res1, iw, w, 0)) return 1;
  /* #7: {@3, @7} = sample_rk4_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w07;
  if (casadi_f131(arg1, res1, iw, w, 0)) return 1;
  /* #8: {@0, @8} = sample_rk4_500(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w08;
  if (casadi_f131(arg1, res1, iw, w, 0)) return 1;
  /* #9: {@3, @9} = sample_rk4_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w09;
  if (casadi_f131(arg1, res1, iw, w, 0)) return 1;
  /* #10: {@0, @10} = sample_rk4_500(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w10;
  if (casadi_f131(arg1, res1, iw, w, 0)) return 1;
  /* #11: {@3, @11} = sample_rk4_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w11;
  if (casadi_f131(arg1, res1, iw, w, 0)) return 1;
  /* #12: {@0, @12} = sample_rk4_500(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w12;
  if (casadi_f131(arg1, res1, iw, w, 0)) return 1;
  /* #13: {@3, @13} = sample_rk4_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w13;
  if (casadi_f131(arg1, res1, iw, w, 0)) return 1;
  /* #14: {@0, @14} = sample_rk4_500(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w14;
  if (casadi_f131(arg1, res1, iw, w, 0)) return 1;
  /* #15: {@3, @15} = sample_rk4_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w15;
  if (casadi_f131(arg1, res1, iw, w, 0)) return 1;
  /* #16: {@0, @16} = sample_rk4_500(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w16;
  if (casadi_f131(arg1, res1, iw, w, 0)) return 1;
  /* #17: {@3, @17} = sample_rk4_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w17;
  if (casadi_f131(arg1, res1, iw, w, 0)) return 1;
  /* #18: {@0, @18} = sample_rk4_500(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w18;
  if (casadi_f131(arg1, res1, iw, w, 0)) return 1;
  /* #19: {@3, @19} = sample_rk4_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w19;
  if (casadi_f131(arg1, res1, iw, w, 0)) return 1;
  /* #20: {@0, @20} = sample_rk4_500(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w20;
  if (casadi_f131(arg1, res1, iw, w, 0)) return 1;
  /* #21: {@3, @21} = sample_rk4_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w21;
  if (casadi_f131(arg1, res1, iw, w, 0)) return 1;
  /* #22: {@0, @22} = sample_rk4_500(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w22;
  if (casadi_f131(arg1, res1, iw, w, 0)) return 1;
  /* #23: {@3, @23} = sample_rk4_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w23;
  if (casadi_f131(arg1, res1, iw, w, 0)) return 1;
  /* #24: {@0, @24} = sample_rk4_500(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w24;
  if (casadi_f131(arg1, res1, iw, w, 0)) return 1;
  /* #25: {@3, @25} = sample_rk4_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w25;
  if (casadi_f131(arg1, res1, iw, w, 0)) return 1;
  /* #26: {@0, @26} = sample_rk4_500(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w26;
  if (casadi_f131(arg1, res1, iw, w, 0)) return 1;
  /* #27: {@3, @27} = sample_rk4_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w27;
  if (casadi_f131(arg1, res1, iw, w, 0)) return 1;
  /* #28: {@0, @28} = sample_rk4_500(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w28;
  if (casadi_f131(arg1, res1, iw, w, 0)) return 1;
  /* #29: {@3, @29} = sample_rk4_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w29;
  if (casadi_f131(arg1, res1, iw, w, 0)) return 1;
  /* #30: {@0, @30} = sample_rk4_500(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w30;
  if (casadi_f131(arg1, res1, iw, w, 0)) return 1;
  /* #31: {@3, @31} = sample_rk4_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w31;
  if (casadi_f131(arg1, res1, iw, w, 0)) return 1;
  /* #32: {@0, @32} = sample_rk4_500(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w32;
  if (casadi_f131(arg1, res1, iw, w, 0)) return 1;
  /* #33: {@3, @33} = sample_rk4_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w33;
  if (casadi_f131(arg1, res1, iw, w, 0)) return 1;
  /* #34: {@0, @34} = sample_rk4_500(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w34;
  if (casadi_f131(arg1, res1, iw, w, 0)) return 1;
  /* #35: {@3, @35} = sample_rk4_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w35;
  if (casadi_f131(arg1, res1, iw, w, 0)) return 1;
  /* #36: {@0, @36} = sample_rk4_500(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w36;
  if (casadi_f131(arg1, res1, iw, w, 0)) return 1;
  /* #37: {@3, @37} = sample_rk4_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w37;
  if (casadi_f131(arg1, res1, iw, w, 0)) return 1;
  /* #38: {@0, @38} = sample_rk4_500(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w38;
  if (casadi_f131(arg1, res1, iw, w, 0)) return 1;
  /* #39: {@3, @39} = sample_rk4_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w39;
  if (casadi_f131(arg1, res1, iw, w, 0)) return 1;
  /* #40: {@0, @40} = sample_rk4_500(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w40;
  if (casadi_f131(arg1, res1, iw, w, 0)) return 1;
  /* #41: {@3, @41} = sample_rk4_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w41;
  if (casadi_f131(arg1, res1, iw, w, 0)) return 1;
  /* #42: {@0, @42} = sample_rk4_500(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w42;
  if (casadi_f131(arg1, res1, iw, w, 0)) return 1;
  /* #43: {@3, @43} = sample_rk4_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w43;
  if (casadi_f131(arg1, res1, iw, w, 0)) return 1;
  /* #44: {@0, @44} = sample_rk4_500(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w44;
  if (casadi_f131(arg1, res1, iw, w, 0)) return 1;
  /* #45: {@3, @45} = sample_rk4_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w45;
  if (casadi_f131(arg1, res1, iw, w, 0)) return 1;
  /* #46: {@0, @46} = sample_rk4_500(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w46;
  if (casadi_f131(arg1, res1, iw, w, 0)) return 1;
  /* #47: {@3, @47} = sample_rk4_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w47;
  if (casadi_f131(arg1, res1, iw, w, 0)) return 1;
  /* #48: {@0, @48} = sample_rk4_500(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w48;
  if (casadi_f131(arg1, res1, iw, w, 0)) return 1;
  /* #49: {@3, @49} = sample_rk4_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w49;
  if (casadi_f131(arg1, res1, iw, w, 0)) return 1;
  /* #50: {@0, @50} = sample_rk4_500(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w50;
  if (casadi_f131(arg1, res1, iw, w, 0)) return 1;
  /* #51: {@3, @51} = sample_rk4_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w51;
  if (casadi_f131(arg1, res1, iw, w, 0)) return 1;
  /* #52: {@0, @52} = sample_rk4_500(@3, @1, @2) */
  arg1[0]=w03;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w00;
  res1[1]=w52;
  if (casadi_f131(arg1, res1, iw, w, 0)) return 1;
  /* #53: {@3, @53} = sample_rk4_500(@0, @1, @2) */
  arg1[0]=w00;
  arg1[1]=(&w01);
  arg1[2]=wr02;
  res1[0]=w03;
  res1[1]=w53;
  if (casadi_f131(arg1, res1, iw, w, 0)) return 1;
  /* #54: output[0][0] = @3 */
  casadi_copy(w03, 55, res[0]);
  /* #55: output[1][0] = @4 */
  casadi_copy(w04, 89, res[1]);
  /* #56: output[1][1] = @5 */
  if (res[1]) casadi_copy(w05, 89, res[1]+89);
  /* #57: output[1][2] = @6 */
  if (res[1]) casadi_copy(w06, 89, res[1]+178);
  /* #58: output[1][3] = @7 */
  if (res[1]) casadi_copy(w07, 89, res[1]+267);
  /* #59: output[1][4] = @8 */
  if (res[1]) casadi_copy(w08, 89, res[1]+356);
  /* #60: output[1][5] = @9 */
  if (res[1]) casadi_copy(w09, 89, res[1]+445);
  /* #61: output[1][6] = @10 */
  if (res[1]) casadi_copy(w10, 89, res[1]+534);
  /* #62: output[1][7] = @11 */
  if (res[1]) casadi_copy(w11, 89, res[1]+623);
  /* #63: output[1][8] = @12 */
  if (res[1]) casadi_copy(w12, 89, res[1]+712);
  /* #64: output[1][9] = @13 */
  if (res[1]) casadi_copy(w13, 89, res[1]+801);
  /* #65: output[1][10] = @14 */
  if (res[1]) casadi_copy(w14, 89, res[1]+890);
  /* #66: output[1][11] = @15 */
  if (res[1]) casadi_copy(w15, 89, res[1]+979);
  /* #67: output[1][12] = @16 */
  if (res[1]) casadi_copy(w16, 89, res[1]+1068);
  /* #68: output[1][13] = @17 */
  if (res[1]) casadi_copy(w17, 89, res[1]+1157);
  /* #69: output[1][14] = @18 */
  if (res[1]) casadi_copy(w18, 89, res[1]+1246);
  /* #70: output[1][15] = @19 */
  if (res[1]) casadi_copy(w19, 89, res[1]+1335);
  /* #71: output[1][16] = @20 */
  if (res[1]) casadi_copy(w20, 89, res[1]+1424);
  /* #72: output[1][17] = @21 */
  if (res[1]) casadi_copy(w21, 89, res[1]+1513);
  /* #73: output[1][18] = @22 */
  if (res[1]) casadi_copy(w22, 89, res[1]+1602);
  /* #74: output[1][19] = @23 */
  if (res[1]) casadi_copy(w23, 89, res[1]+1691);
  /* #75: output[1][20] = @24 */
  if (res[1]) casadi_copy(w24, 89, res[1]+1780);
  /* #76: output[1][21] = @25 */
  if (res[1]) casadi_copy(w25, 89, res[1]+1869);
  /* #77: output[1][22] = @26 */
  if (res[1]) casadi_copy(w26, 89, res[1]+1958);
  /* #78: output[1][23] = @27 */
  if (res[1]) casadi_copy(w27, 89, res[1]+2047);
  /* #79: output[1][24] = @28 */
  if (res[1]) casadi_copy(w28, 89, res[1]+2136);
  /* #80: output[1][25] = @29 */
  if (res[1]) casadi_copy(w29, 89, res[1]+2225);
  /* #81: output[1][26] = @30 */
  if (res[1]) casadi_copy(w30, 89, res[1]+2314);
  /* #82: output[1][27] = @31 */
  if (res[1]) casadi_copy(w31, 89, res[1]+2403);
  /* #83: output[1][28] = @32 */
  if (res[1]) casadi_copy(w32, 89, res[1]+2492);
  /* #84: output[1][29] = @33 */
  if (res[1]) casadi_copy(w33, 89, res[1]+2581);
  /* #85: output[1][30] = @34 */
  if (res[1]) casadi_copy(w34, 89, res[1]+2670);
  /* #86: output[1][31] = @35 */
  if (res[1]) casadi_copy(w35, 89, res[1]+2759);
  /* #87: output[1][32] = @36 */
  if (res[1]) casadi_copy(w36, 89, res[1]+2848);
  /* #88: output[1][33] = @37 */
  if (res[1]) casadi_copy(w37, 89, res[1]+2937);
  /* #89: output[1][34] = @38 */
  if (res[1]) casadi_copy(w38, 89, res[1]+3026);
  /* #90: output[1][35] = @39 */
  if (res[1]) casadi_copy(w39, 89, res[1]+3115);
  /* #91: output[1][36] = @40 */
  if (res[1]) casadi_copy(w40, 89, res[1]+3204);
  /* #92: output[1][37] = @41 */
  if (res[1]) casadi_copy(w41, 89, res[1]+3293);
  /* #93: output[1][38] = @42 */
  if (res[1]) casadi_copy(w42, 89, res[1]+3382);
  /* #94: output[1][39] = @43 */
  if (res[1]) casadi_copy(w43, 89, res[1]+3471);
  /* #95: output[1][40] = @44 */
  if (res[1]) casadi_copy(w44, 89, res[1]+3560);
  /* #96: output[1][41] = @45 */
  if (res[1]) casadi_copy(w45, 89, res[1]+3649);
  /* #97: output[1][42] = @46 */
  if (res[1]) casadi_copy(w46, 89, res[1]+3738);
  /* #98: output[1][43] = @47 */
  if (res[1]) casadi_copy(w47, 89, res[1]+3827);
  /* #99: output[1][44] = @48 */
  if (res[1]) casadi_copy(w48, 89, res[1]+3916);
  /* #100: output[1][45] = @49 */
  if (res[1]) casadi_copy(w49, 89, res[1]+4005);
  /* #101: output[1][46] = @50 */
  if (res[1]) casadi_copy(w50, 89, res[1]+4094);
  /* #102: output[1][47] = @51 */
  if (res[1]) casadi_copy(w51, 89, res[1]+4183);
  /* #103: output[1][48] = @52 */
  if (res[1]) casadi_copy(w52, 89, res[1]+4272);
  /* #104: output[1][49] = @53 */
  if (res[1]) casadi_copy(w53, 89, res[1]+4361);
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_rk4_500(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f122(arg, res, iw, w, mem);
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
    case 0: return casadi_s4;
    case 1: return casadi_s0;
    case 2: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* chunk_rk4_500_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s4;
    case 1: return casadi_s6;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int chunk_rk4_500_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 59;
  if (sz_res) *sz_res = 17;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 104790;
  return 0;
}

CASADI_SYMBOL_EXPORT int chunk_rk4_500_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 59*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 17*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 104790*sizeof(casadi_real);
  return 0;
}


#ifdef __cplusplus
} /* extern "C" */
#endif
