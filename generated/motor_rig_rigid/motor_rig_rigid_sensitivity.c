/* tmdyn generated model: motor_rig_rigid
 * Traction motor on a test rig, rigid rotor, shaft and bearing rings (the paper's RM)
 * symbolic source digest ba9bd10e38594ca39a5c9b529ab6060f58670ca530d29d6b00d9e7558cc176b7, CasADi 3.8.2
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
 *   acceleration_tangent(q[10, 1], q_dot[10, 1], time[1, 1], parameters[65, 1], dq[10, 4], dq_dot[10, 4], dparameters[65, 4]) -> (q_ddot[10, 1], dq_ddot[10, 4])
 *       q_ddot and its forward derivative along m directions (dq, dq_dot, dparameters); the excitation table gets no tangent
 *   outputs_tangent(q[10, 1], q_dot[10, 1], time[1, 1], parameters[65, 1], dq[10, 4], dq_dot[10, 4], dparameters[65, 4]) -> (y[114, 1], dy[114, 4])
 *       y and its forward derivative along m directions (dq, dq_dot, dparameters); the excitation table gets no tangent
 *   tangent_step_zhai(carry[31, 1], tangent[30, 4], dt[1, 1], parameters[65, 1], dparameters[65, 4]) -> (carry_next[31, 1], tangent_next[30, 4])
 *       One Zhai step of the carry and of its tangent [dq; dq_dot; da_prev] (m columns)
 *   tangent_chunk_zhai_1(carry[31, 1], tangent[30, 4], dt[1, 1], parameters[65, 1], dparameters[65, 4]) -> (carry_end[31, 1], tangent_end[30, 4], samples[135, 50], sample_tangents[134, 200])
 *       1 tangent Zhai steps per sample, 50 samples: rows [time; q; q_dot; y] and their tangents [dq; dq_dot; dy], m columns per sample
 *   tangent_chunk_zhai_<d> for every d in the manifest: same signature as tangent_chunk_zhai_1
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
  #define CASADI_PREFIX(ID) motor_rig_rigid_sensitivity_ ## ID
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
#define casadi_f11 CASADI_PREFIX(f11)
#define casadi_f12 CASADI_PREFIX(f12)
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
#define casadi_f4 CASADI_PREFIX(f4)
#define casadi_f5 CASADI_PREFIX(f5)
#define casadi_f6 CASADI_PREFIX(f6)
#define casadi_f7 CASADI_PREFIX(f7)
#define casadi_f8 CASADI_PREFIX(f8)
#define casadi_f9 CASADI_PREFIX(f9)
#define casadi_fmax CASADI_PREFIX(fmax)
#define casadi_s0 CASADI_PREFIX(s0)
#define casadi_s1 CASADI_PREFIX(s1)
#define casadi_s10 CASADI_PREFIX(s10)
#define casadi_s2 CASADI_PREFIX(s2)
#define casadi_s3 CASADI_PREFIX(s3)
#define casadi_s4 CASADI_PREFIX(s4)
#define casadi_s5 CASADI_PREFIX(s5)
#define casadi_s6 CASADI_PREFIX(s6)
#define casadi_s7 CASADI_PREFIX(s7)
#define casadi_s8 CASADI_PREFIX(s8)
#define casadi_s9 CASADI_PREFIX(s9)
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
CASADI_SYMBOL_EXPORT void motor_rig_rigid_sensitivity_casadi_version(int* major, int* minor, int* patch) {
  *major = 3;
  *minor = 8;
  *patch = 2;
}
CASADI_SYMBOL_EXPORT int motor_rig_rigid_sensitivity_casadi_int_size(void) { return (int) sizeof(casadi_int); }
CASADI_SYMBOL_EXPORT int motor_rig_rigid_sensitivity_casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {10, 1, 1};
static const casadi_int casadi_s1[3] = {1, 1, 1};
static const casadi_int casadi_s2[3] = {65, 1, 1};
static const casadi_int casadi_s3[3] = {10, 4, 1};
static const casadi_int casadi_s4[3] = {65, 4, 1};
static const casadi_int casadi_s5[3] = {114, 1, 1};
static const casadi_int casadi_s6[3] = {114, 4, 1};
static const casadi_int casadi_s7[3] = {31, 1, 1};
static const casadi_int casadi_s8[3] = {30, 4, 1};
static const casadi_int casadi_s9[3] = {135, 50, 1};
static const casadi_int casadi_s10[3] = {134, 200, 1};

static const casadi_real casadi_zeros[260] = 
  {0.};

/* acceleration_tangent:(q[10],q_dot[10],time,parameters[65],dq[10x4],dq_dot[10x4],dparameters[65x4])->(q_ddot[10],dq_ddot[10x4]) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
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
  casadi_real a180, a181, a182, a183, a184, a185, a186, a187, a188, a189, a190, a191;
  casadi_real a192, a193, a194, a195, a196, a197, a198, a199, a200, a201, a202, a203;
  casadi_real a204, a205, a206, a207, a208, a209, a210, a211, a212, a213, a214, a215;
  casadi_real a216, a217, a218, a219, a220, a221, a222, a223, a224, a225, a226, a227;
  casadi_real a228, a229, a230, a231, a232, a233, a234, a235, a236, a237, a238, a239;
  casadi_real a240, a241, a242, a243, a244, a245, a246, a247, a248, a249, a250, a251;
  casadi_real a252, a253, a254, a255, a256, a257, a258, a259, a260, a261, a262, a263;
  casadi_real a264, a265, a266, a267, a268, a269, a270, a271, a272, a273, a274, a275;
  casadi_real a276, a277, a278, a279, a280, a281, a282, a283, a284, a285, a286, a287;
  casadi_real a288, a289, a290, a291, a292, a293, a294, a295, a296, a297, a298, a299;
  casadi_real a300, a301, a302, a303, a304, a305, a306, a307, a308, a309, a310, a311;
  casadi_real a312, a313, a314, a315, a316, a317, a318, a319, a320, a321, a322, a323;
  casadi_real a324, a325, a326, a327, a328, a329, a330, a331, a332, a333, a334, a335;
  casadi_real a336, a337, a338, a339, a340, a341, a342, a343, a344, a345, a346, a347;
  casadi_real a348, a349, a350, a351, a352, a353, a354, a355, a356, a357, a358, a359;
  casadi_real a360, a361, a362, a363, a364, a365, a366, a367, a368, a369, a370, a371;
  casadi_real a372, a373, a374, a375, a376, a377, a378, a379, a380, a381, a382, a383;
  casadi_real a384, a385, a386, a387, a388, a389, a390, a391, a392, a393, a394, a395;
  casadi_real a396, a397, a398, a399, a400, a401, a402, a403, a404, a405, a406, a407;
  casadi_real a408, a409, a410, a411, a412, a413, a414, a415, a416, a417, a418, a419;
  casadi_real a420, a421, a422, a423, a424, a425, a426, a427, a428, a429, a430, a431;
  casadi_real a432, a433, a434, a435, a436, a437, a438, a439, a440, a441, a442, a443;
  casadi_real a444, a445, a446, a447, a448, a449, a450, a451, a452, a453, a454, a455;
  casadi_real a456, a457, a458, a459, a460, a461, a462, a463, a464, a465, a466, a467;
  casadi_real a468, a469, a470, a471, a472, a473, a474, a475, a476, a477, a478, a479;
  casadi_real a480, a481, a482, a483, a484, a485, a486, a487, a488, a489, a490, a491;
  casadi_real a492, a493, a494, a495, a496, a497, a498, a499, a500, a501, a502, a503;
  casadi_real a504, a505, a506, a507, a508, a509, a510, a511, a512, a513, a514, a515;
  casadi_real a516, a517, a518, a519, a520, a521, a522, a523, a524, a525, a526, a527;
  casadi_real a528, a529, a530, a531, a532, a533, a534, a535, a536, a537, a538, a539;
  casadi_real a540, a541, a542, a543, a544, a545, a546, a547, a548, a549, a550, a551;
  casadi_real a552, a553, a554, a555, a556, a557, a558, a559, a560, a561, a562, a563;
  casadi_real a564;
  a000=-4.6293735614364523e-01;
  a001=arg[3]? arg[3][46] : 0;
  a002=(a000*a001);
  a003=arg[3]? arg[3][43] : 0;
  a004=8.8888888888888884e-01;
  a005=pow(a003,a004);
  a006=(a002*a005);
  a007=0.;
  a008=-5.0000000000000000e-01;
  a009=arg[3]? arg[3][40] : 0;
  a009=(a008*a009);
  a010=arg[0]? arg[0][0] : 0;
  a011=arg[0]? arg[0][4] : 0;
  a012=(a010-a011);
  a013=arg[0]? arg[0][8] : 0;
  a014=arg[3]? arg[3][4] : 0;
  a015=arg[3]? arg[3][23] : 0;
  a016=(a014-a015);
  a017=(a013*a016);
  a017=(a012+a017);
  a018=arg[3]? arg[3][22] : 0;
  a019=arg[0]? arg[0][7] : 0;
  a020=(a018*a019);
  a017=(a017-a020);
  a021=arg[0]? arg[0][3] : 0;
  a022=arg[3]? arg[3][5] : 0;
  a023=(a014-a022);
  a024=(a021*a023);
  a017=(a017-a024);
  a024=9.0096886790241915e-01;
  a025=5.0000000000000000e-01;
  a026=arg[3]? arg[3][3] : 0;
  a027=(a025*a026);
  a028=arg[2]? arg[2][0] : 0;
  a027=(a027*a028);
  a029=1.;
  a030=arg[3]? arg[3][41] : 0;
  a031=arg[3]? arg[3][42] : 0;
  a030=(a030/a031);
  a032=(a029-a030);
  a033=(a027*a032);
  a034=cos(a033);
  a035=(a024*a034);
  a036=4.3388373911755812e-01;
  a033=sin(a033);
  a037=(a036*a033);
  a038=(a035+a037);
  a039=(a017*a038);
  a039=(a009+a039);
  a040=arg[0]? arg[0][1] : 0;
  a041=arg[0]? arg[0][5] : 0;
  a042=(a040-a041);
  a043=arg[3]? arg[3][21] : 0;
  a044=(a043*a019);
  a045=(a042+a044);
  a046=arg[0]? arg[0][2] : 0;
  a047=(a046*a023);
  a047=(a045+a047);
  a048=arg[0]? arg[0][6] : 0;
  a049=(a048*a016);
  a047=(a047-a049);
  a049=(a036*a034);
  a050=-9.0096886790241915e-01;
  a051=(a050*a033);
  a052=(a049+a051);
  a053=(a047*a052);
  a039=(a039+a053);
  a053=casadi_fmax(a007,a039);
  a054=1.1111111111111112e+00;
  a055=pow(a053,a054);
  a056=(a006*a055);
  a057=(a056*a038);
  a058=arg[3]? arg[3][45] : 0;
  a059=arg[1]? arg[1][0] : 0;
  a060=arg[1]? arg[1][4] : 0;
  a061=(a059-a060);
  a062=arg[1]? arg[1][8] : 0;
  a063=(a062*a016);
  a063=(a061+a063);
  a064=arg[1]? arg[1][7] : 0;
  a065=(a018*a064);
  a063=(a063-a065);
  a066=arg[1]? arg[1][3] : 0;
  a067=(a066*a023);
  a063=(a063-a067);
  a067=(a058*a063);
  a057=(a057-a067);
  a067=-4.3388373911755812e-01;
  a068=(a067*a033);
  a035=(a035+a068);
  a069=(a017*a035);
  a069=(a009+a069);
  a051=(a051-a049);
  a070=(a047*a051);
  a069=(a069+a070);
  a070=casadi_fmax(a007,a069);
  a071=pow(a070,a054);
  a072=(a006*a071);
  a073=(a072*a035);
  a057=(a057+a073);
  a073=6.2348980185873348e-01;
  a074=(a073*a034);
  a075=7.8183148246802980e-01;
  a076=(a075*a033);
  a077=(a074+a076);
  a078=(a017*a077);
  a078=(a009+a078);
  a079=(a075*a034);
  a080=-6.2348980185873348e-01;
  a081=(a080*a033);
  a082=(a079+a081);
  a083=(a047*a082);
  a078=(a078+a083);
  a083=casadi_fmax(a007,a078);
  a084=pow(a083,a054);
  a085=(a006*a084);
  a086=(a085*a077);
  a057=(a057+a086);
  a086=-7.8183148246802980e-01;
  a087=(a086*a033);
  a074=(a074+a087);
  a088=(a017*a074);
  a088=(a009+a088);
  a081=(a081-a079);
  a089=(a047*a081);
  a088=(a088+a089);
  a089=casadi_fmax(a007,a088);
  a090=pow(a089,a054);
  a091=(a006*a090);
  a092=(a091*a074);
  a057=(a057+a092);
  a092=2.2252093395631439e-01;
  a093=(a092*a034);
  a094=9.7492791218182362e-01;
  a095=(a094*a033);
  a096=(a093+a095);
  a097=(a017*a096);
  a097=(a009+a097);
  a098=(a094*a034);
  a099=-2.2252093395631439e-01;
  a100=(a099*a033);
  a101=(a098+a100);
  a102=(a047*a101);
  a097=(a097+a102);
  a102=casadi_fmax(a007,a097);
  a103=pow(a102,a054);
  a104=(a006*a103);
  a105=(a104*a096);
  a057=(a057+a105);
  a105=-9.7492791218182362e-01;
  a106=(a105*a033);
  a093=(a093+a106);
  a107=(a017*a093);
  a107=(a009+a107);
  a100=(a100-a098);
  a108=(a047*a100);
  a107=(a107+a108);
  a108=casadi_fmax(a007,a107);
  a109=pow(a108,a054);
  a110=(a006*a109);
  a111=(a110*a093);
  a057=(a057+a111);
  a111=(a050*a034);
  a037=(a037+a111);
  a112=(a017*a037);
  a112=(a009+a112);
  a113=(a024*a033);
  a114=(a113+a049);
  a115=(a047*a114);
  a112=(a112+a115);
  a115=casadi_fmax(a007,a112);
  a116=pow(a115,a054);
  a117=(a006*a116);
  a118=(a117*a037);
  a057=(a057+a118);
  a118=(a080*a034);
  a076=(a076+a118);
  a119=(a017*a076);
  a119=(a009+a119);
  a120=(a073*a033);
  a121=(a120+a079);
  a122=(a047*a121);
  a119=(a119+a122);
  a122=casadi_fmax(a007,a119);
  a123=pow(a122,a054);
  a124=(a006*a123);
  a125=(a124*a076);
  a057=(a057+a125);
  a125=(a099*a034);
  a095=(a095+a125);
  a126=(a017*a095);
  a126=(a009+a126);
  a127=(a092*a033);
  a128=(a127+a098);
  a129=(a047*a128);
  a126=(a126+a129);
  a129=casadi_fmax(a007,a126);
  a130=pow(a129,a054);
  a131=(a006*a130);
  a132=(a131*a095);
  a057=(a057+a132);
  a111=(a111+a068);
  a068=(a017*a111);
  a068=(a009+a068);
  a113=(a113-a049);
  a049=(a047*a113);
  a068=(a068+a049);
  a049=casadi_fmax(a007,a068);
  a132=pow(a049,a054);
  a133=(a006*a132);
  a134=(a133*a111);
  a057=(a057+a134);
  a118=(a118+a087);
  a087=(a017*a118);
  a087=(a009+a087);
  a120=(a120-a079);
  a079=(a047*a120);
  a087=(a087+a079);
  a079=casadi_fmax(a007,a087);
  a134=pow(a079,a054);
  a135=(a006*a134);
  a136=(a135*a118);
  a057=(a057+a136);
  a125=(a125+a106);
  a106=(a017*a125);
  a106=(a009+a106);
  a127=(a127-a098);
  a098=(a047*a127);
  a106=(a106+a098);
  a098=casadi_fmax(a007,a106);
  a136=pow(a098,a054);
  a137=(a006*a136);
  a138=(a137*a125);
  a057=(a057+a138);
  a138=(a017*a034);
  a139=(a009+a138);
  a140=(a047*a033);
  a139=(a139-a140);
  a141=casadi_fmax(a007,a139);
  a142=pow(a141,a054);
  a143=(a006*a142);
  a144=(a143*a034);
  a057=(a057+a144);
  a144=4.6293735614364523e-01;
  a001=(a144*a001);
  a145=(a001*a005);
  a009=(a009+a140);
  a009=(a009-a138);
  a138=casadi_fmax(a007,a009);
  a140=pow(a138,a054);
  a146=(a145*a140);
  a147=(a146*a034);
  a057=(a057+a147);
  a147=arg[3]? arg[3][37] : 0;
  a148=pow(a147,a004);
  a149=(a002*a148);
  a150=arg[3]? arg[3][34] : 0;
  a150=(a008*a150);
  a151=(a022*a021);
  a151=(a012+a151);
  a152=(a015*a013);
  a151=(a151-a152);
  a151=(a151-a020);
  a152=arg[3]? arg[3][35] : 0;
  a153=arg[3]? arg[3][36] : 0;
  a152=(a152/a153);
  a154=(a029-a152);
  a155=(a027*a154);
  a156=cos(a155);
  a157=(a024*a156);
  a155=sin(a155);
  a158=(a036*a155);
  a159=(a157+a158);
  a160=(a151*a159);
  a160=(a150+a160);
  a161=(a015*a048);
  a042=(a042+a161);
  a042=(a042+a044);
  a044=(a022*a046);
  a042=(a042-a044);
  a044=(a036*a156);
  a161=(a050*a155);
  a162=(a044+a161);
  a163=(a042*a162);
  a160=(a160+a163);
  a163=casadi_fmax(a007,a160);
  a164=pow(a163,a054);
  a165=(a149*a164);
  a166=(a165*a159);
  a167=arg[3]? arg[3][39] : 0;
  a168=(a022*a066);
  a061=(a061+a168);
  a168=(a015*a062);
  a061=(a061-a168);
  a061=(a061-a065);
  a065=(a167*a061);
  a166=(a166-a065);
  a065=(a067*a155);
  a157=(a157+a065);
  a168=(a151*a157);
  a168=(a150+a168);
  a161=(a161-a044);
  a169=(a042*a161);
  a168=(a168+a169);
  a169=casadi_fmax(a007,a168);
  a170=pow(a169,a054);
  a171=(a149*a170);
  a172=(a171*a157);
  a166=(a166+a172);
  a172=(a073*a156);
  a173=(a075*a155);
  a174=(a172+a173);
  a175=(a151*a174);
  a175=(a150+a175);
  a176=(a075*a156);
  a177=(a080*a155);
  a178=(a176+a177);
  a179=(a042*a178);
  a175=(a175+a179);
  a179=casadi_fmax(a007,a175);
  a180=pow(a179,a054);
  a181=(a149*a180);
  a182=(a181*a174);
  a166=(a166+a182);
  a182=(a086*a155);
  a172=(a172+a182);
  a183=(a151*a172);
  a183=(a150+a183);
  a177=(a177-a176);
  a184=(a042*a177);
  a183=(a183+a184);
  a184=casadi_fmax(a007,a183);
  a185=pow(a184,a054);
  a186=(a149*a185);
  a187=(a186*a172);
  a166=(a166+a187);
  a187=(a092*a156);
  a188=(a094*a155);
  a189=(a187+a188);
  a190=(a151*a189);
  a190=(a150+a190);
  a191=(a094*a156);
  a192=(a099*a155);
  a193=(a191+a192);
  a194=(a042*a193);
  a190=(a190+a194);
  a194=casadi_fmax(a007,a190);
  a195=pow(a194,a054);
  a196=(a149*a195);
  a197=(a196*a189);
  a166=(a166+a197);
  a197=(a105*a155);
  a187=(a187+a197);
  a198=(a151*a187);
  a198=(a150+a198);
  a192=(a192-a191);
  a199=(a042*a192);
  a198=(a198+a199);
  a199=casadi_fmax(a007,a198);
  a200=pow(a199,a054);
  a201=(a149*a200);
  a202=(a201*a187);
  a166=(a166+a202);
  a202=(a050*a156);
  a158=(a158+a202);
  a203=(a151*a158);
  a203=(a150+a203);
  a204=(a024*a155);
  a205=(a204+a044);
  a206=(a042*a205);
  a203=(a203+a206);
  a206=casadi_fmax(a007,a203);
  a207=pow(a206,a054);
  a208=(a149*a207);
  a209=(a208*a158);
  a166=(a166+a209);
  a209=(a080*a156);
  a173=(a173+a209);
  a210=(a151*a173);
  a210=(a150+a210);
  a211=(a073*a155);
  a212=(a211+a176);
  a213=(a042*a212);
  a210=(a210+a213);
  a213=casadi_fmax(a007,a210);
  a214=pow(a213,a054);
  a215=(a149*a214);
  a216=(a215*a173);
  a166=(a166+a216);
  a216=(a099*a156);
  a188=(a188+a216);
  a217=(a151*a188);
  a217=(a150+a217);
  a218=(a092*a155);
  a219=(a218+a191);
  a220=(a042*a219);
  a217=(a217+a220);
  a220=casadi_fmax(a007,a217);
  a221=pow(a220,a054);
  a222=(a149*a221);
  a223=(a222*a188);
  a166=(a166+a223);
  a202=(a202+a065);
  a065=(a151*a202);
  a065=(a150+a065);
  a204=(a204-a044);
  a044=(a042*a204);
  a065=(a065+a044);
  a044=casadi_fmax(a007,a065);
  a223=pow(a044,a054);
  a224=(a149*a223);
  a225=(a224*a202);
  a166=(a166+a225);
  a209=(a209+a182);
  a182=(a151*a209);
  a182=(a150+a182);
  a211=(a211-a176);
  a176=(a042*a211);
  a182=(a182+a176);
  a176=casadi_fmax(a007,a182);
  a225=pow(a176,a054);
  a226=(a149*a225);
  a227=(a226*a209);
  a166=(a166+a227);
  a216=(a216+a197);
  a197=(a151*a216);
  a197=(a150+a197);
  a218=(a218-a191);
  a191=(a042*a218);
  a197=(a197+a191);
  a191=casadi_fmax(a007,a197);
  a227=pow(a191,a054);
  a228=(a149*a227);
  a229=(a228*a216);
  a166=(a166+a229);
  a229=(a151*a156);
  a230=(a150+a229);
  a231=(a042*a155);
  a230=(a230-a231);
  a232=casadi_fmax(a007,a230);
  a233=pow(a232,a054);
  a234=(a149*a233);
  a235=(a234*a156);
  a166=(a166+a235);
  a235=(a001*a148);
  a150=(a150+a231);
  a150=(a150-a229);
  a229=casadi_fmax(a007,a150);
  a231=pow(a229,a054);
  a236=(a235*a231);
  a237=(a236*a156);
  a166=(a166+a237);
  a237=(a057+a166);
  a238=arg[3]? arg[3][0] : 0;
  a239=casadi_sq(a026);
  a240=(a238*a239);
  a241=(a022-a015);
  a242=(a013*a241);
  a012=(a012+a242);
  a242=(a012-a020);
  a243=arg[3]? arg[3][7] : 0;
  a244=arg[3]? arg[3][8] : 0;
  a245=(a026*a028);
  a244=(a244+a245);
  a245=sin(a244);
  a246=(a243*a245);
  a242=(a242+a246);
  a247=(a240*a242);
  a237=(a237+a247);
  a247=arg[0]? arg[0][9] : 0;
  a248=arg[3]? arg[3][48] : 0;
  a249=(a247*a248);
  a250=arg[3]? arg[3][50] : 0;
  a251=(a249*a250);
  a252=arg[3]? arg[3][47] : 0;
  a251=(a251/a252);
  a253=arg[3]? arg[3][59] : 0;
  a254=(a251-a253);
  a255=arg[3]? arg[3][55] : 0;
  a254=(a254-a255);
  a256=arg[3]? arg[3][6] : 0;
  a257=(a014+a256);
  a257=(a257-a022);
  a258=(a021*a257);
  a010=(a010-a258);
  a258=arg[3]? arg[3][49] : 0;
  a259=sin(a258);
  a260=(a010*a259);
  a254=(a254+a260);
  a261=arg[3]? arg[3][60] : 0;
  a262=arg[3]? arg[3][61] : 0;
  a263=(a252*a026);
  a263=(a263*a028);
  a262=(a262+a263);
  a264=sin(a262);
  a265=(a261*a264);
  a254=(a254-a265);
  a265=(a046*a257);
  a040=(a040+a265);
  a258=cos(a258);
  a265=(a040*a258);
  a254=(a254-a265);
  a266=casadi_fmax(a007,a254);
  a267=(a007<a266);
  a268=arg[3]? arg[3][54] : 0;
  a269=arg[1]? arg[1][9] : 0;
  a270=(a269*a248);
  a271=(a270*a250);
  a271=(a271/a252);
  a272=(a066*a257);
  a059=(a059-a272);
  a272=(a059*a259);
  a273=(a271+a272);
  a274=arg[1]? arg[1][1] : 0;
  a275=arg[1]? arg[1][2] : 0;
  a276=(a275*a257);
  a276=(a274+a276);
  a277=(a276*a258);
  a273=(a273-a277);
  a278=(a268*a273);
  a279=(-a278);
  a279=(a267?a279:0);
  a280=arg[3]? arg[3][57] : 0;
  a281=(a029+a280);
  a282=(a025*a252);
  a282=(a282*a026);
  a282=(a282*a028);
  a283=3.1415926535897931e+00;
  a282=(a282/a283);
  a280=(a280+a282);
  a280=floor(a280);
  a281=(a281-a280);
  a281=(a281+a282);
  a282=arg[3]? arg[3][53] : 0;
  a281=(a281<a282);
  a282=arg[3]? arg[3][52] : 0;
  a282=(a281?a282:0);
  a280=(!a281);
  a284=arg[3]? arg[3][51] : 0;
  a284=(a280?a284:0);
  a282=(a282+a284);
  a284=(a266*a282);
  a279=(a279-a284);
  a285=(a279*a259);
  a253=(a253+a255);
  a253=(a253+a251);
  a260=(a260-a253);
  a260=(a260+a265);
  a265=arg[3]? arg[3][62] : 0;
  a253=arg[3]? arg[3][63] : 0;
  a253=(a253+a263);
  a263=sin(a253);
  a255=(a265*a263);
  a260=(a260-a255);
  a255=casadi_fmax(a007,a260);
  a286=(a007<a255);
  a272=(a272-a271);
  a272=(a272+a277);
  a277=(a268*a272);
  a287=(a286?a277:0);
  a288=(a255*a282);
  a287=(a287+a288);
  a289=(a287*a259);
  a285=(a285-a289);
  a237=(a237+a285);
  a012=(a012+a246);
  a012=(a012-a020);
  a020=arg[3]? arg[3][15] : 0;
  a246=(a012*a020);
  a289=arg[3]? arg[3][9] : 0;
  a290=casadi_sq(a289);
  a291=casadi_sq(a012);
  a244=cos(a244);
  a292=(a243*a244);
  a293=(a045+a292);
  a294=(a048*a241);
  a293=(a293-a294);
  a295=casadi_sq(a293);
  a291=(a291+a295);
  a295=casadi_fmax(a290,a291);
  a295=sqrt(a295);
  a296=(a295-a289);
  a297=casadi_fmax(a007,a296);
  a298=(a246*a297);
  a298=(a298/a295);
  a299=(a293*a020);
  a300=arg[3]? arg[3][16] : 0;
  a301=(a299*a300);
  a302=(a301*a297);
  a303=casadi_sign(a026);
  a302=(a302*a303);
  a302=(a302/a295);
  a304=(a298+a302);
  a237=(a237-a304);
  a305=arg[3]? arg[3][10] : 0;
  a305=(a283*a305);
  a306=arg[3]? arg[3][11] : 0;
  a307=(a305*a306);
  a308=arg[3]? arg[3][12] : 0;
  a309=casadi_sq(a308);
  a310=(a307*a309);
  a311=arg[3]? arg[3][14] : 0;
  a310=(a310/a311);
  a312=4.;
  a313=(a310/a312);
  a314=(a311/a289);
  a315=casadi_sq(a314);
  a316=9.0249999999999997e-01;
  a317=(a291/a290);
  a318=(a316*a317);
  a319=casadi_fmax(a316,a317);
  a318=(a318/a319);
  a320=(a029-a318);
  a315=(a315/a320);
  a321=sqrt(a320);
  a029=(a029+a321);
  a322=(a315/a029);
  a323=(1./a029);
  a324=casadi_sq(a323);
  a325=(a318*a324);
  a326=casadi_sq(a325);
  a327=(a325+a326);
  a328=(a326*a325);
  a327=(a327+a328);
  a329=(a328*a325);
  a327=(a327+a329);
  a330=(a329*a325);
  a327=(a327+a330);
  a331=(a330*a325);
  a332=(a327+a331);
  a333=(a331*a325);
  a332=(a332+a333);
  a334=(a333*a325);
  a335=(a332+a334);
  a336=(a334*a325);
  a335=(a335+a336);
  a335=(a312*a335);
  a335=(a312+a335);
  a336=(a322*a335);
  a337=(a313*a336);
  a338=9.4999999999999996e-01;
  a339=sqrt(a319);
  a338=(a338/a339);
  a340=(a338*a012);
  a340=(a340/a289);
  a341=(a337*a340);
  a342=8.;
  a343=(a310/a342);
  a344=(a324/a029);
  a345=(a315*a344);
  a332=(a312*a332);
  a342=(a342+a332);
  a332=(a345*a342);
  a346=(a343*a332);
  a347=arg[3]? arg[3][13] : 0;
  a347=(2.*a347);
  a348=cos(a347);
  a349=(a346*a348);
  a350=(2.*a026);
  a351=(a350*a028);
  a351=(2.*a351);
  a352=sin(a351);
  a353=(a338*a293);
  a353=(a353/a289);
  a354=casadi_sq(a353);
  a355=casadi_sq(a340);
  a354=(a354-a355);
  a355=(a354*a353);
  a356=(a353*a340);
  a356=(2.*a356);
  a357=(a356*a340);
  a355=(a355-a357);
  a357=(a352*a355);
  a351=cos(a351);
  a358=(a354*a340);
  a359=(a356*a353);
  a358=(a358+a359);
  a359=(a351*a358);
  a357=(a357-a359);
  a359=(a349*a357);
  a341=(a341+a359);
  a347=sin(a347);
  a359=(a346*a347);
  a360=(a351*a355);
  a361=(a352*a358);
  a360=(a360+a361);
  a361=(a359*a360);
  a341=(a341-a361);
  a361=casadi_sq(a324);
  a361=(a361/a029);
  a362=(a315*a361);
  a363=12.;
  a327=(a312*a327);
  a363=(a363+a327);
  a327=(a362*a363);
  a364=(a343*a327);
  a365=(a364*a348);
  a366=(a355*a353);
  a367=(a358*a340);
  a366=(a366-a367);
  a367=(a366*a353);
  a368=(a355*a340);
  a369=(a358*a353);
  a368=(a368+a369);
  a369=(a368*a340);
  a367=(a367-a369);
  a369=(a352*a367);
  a370=(a366*a340);
  a371=(a368*a353);
  a370=(a370+a371);
  a371=(a351*a370);
  a369=(a369-a371);
  a371=(a365*a369);
  a341=(a341-a371);
  a371=(a364*a347);
  a372=(a351*a367);
  a373=(a352*a370);
  a372=(a372+a373);
  a373=(a371*a372);
  a341=(a341+a373);
  a341=(a341/a338);
  a237=(a237+a341);
  a237=(a237/a238);
  if (res[0]!=0) res[0][0]=a237;
  a373=(a056*a052);
  a374=arg[1]? arg[1][5] : 0;
  a274=(a274-a374);
  a375=(a043*a064);
  a376=(a274+a375);
  a377=(a275*a023);
  a376=(a376+a377);
  a377=arg[1]? arg[1][6] : 0;
  a378=(a377*a016);
  a376=(a376-a378);
  a378=(a058*a376);
  a373=(a373-a378);
  a378=(a072*a051);
  a373=(a373+a378);
  a378=(a085*a082);
  a373=(a373+a378);
  a378=(a091*a081);
  a373=(a373+a378);
  a378=(a104*a101);
  a373=(a373+a378);
  a378=(a110*a100);
  a373=(a373+a378);
  a378=(a117*a114);
  a373=(a373+a378);
  a378=(a124*a121);
  a373=(a373+a378);
  a378=(a131*a128);
  a373=(a373+a378);
  a378=(a133*a113);
  a373=(a373+a378);
  a378=(a135*a120);
  a373=(a373+a378);
  a378=(a137*a127);
  a373=(a373+a378);
  a378=(a006*a140);
  a379=(a378*a033);
  a373=(a373+a379);
  a379=(a145*a142);
  a380=(a379*a033);
  a373=(a373+a380);
  a380=(a165*a162);
  a381=(a015*a377);
  a274=(a274+a381);
  a274=(a274+a375);
  a375=(a022*a275);
  a274=(a274-a375);
  a375=(a167*a274);
  a380=(a380-a375);
  a375=(a171*a161);
  a380=(a380+a375);
  a375=(a181*a178);
  a380=(a380+a375);
  a375=(a186*a177);
  a380=(a380+a375);
  a375=(a196*a193);
  a380=(a380+a375);
  a375=(a201*a192);
  a380=(a380+a375);
  a375=(a208*a205);
  a380=(a380+a375);
  a375=(a215*a212);
  a380=(a380+a375);
  a375=(a222*a219);
  a380=(a380+a375);
  a375=(a224*a204);
  a380=(a380+a375);
  a375=(a226*a211);
  a380=(a380+a375);
  a375=(a228*a218);
  a380=(a380+a375);
  a375=(a149*a231);
  a381=(a375*a155);
  a380=(a380+a381);
  a381=(a235*a233);
  a382=(a381*a155);
  a380=(a380+a382);
  a382=(a373+a380);
  a045=(a045-a294);
  a045=(a045+a292);
  a292=(a240*a045);
  a382=(a382+a292);
  a292=(a287*a258);
  a294=(a279*a258);
  a292=(a292+a294);
  a382=(a382-a292);
  a294=(a246*a300);
  a383=(a294*a297);
  a383=(a383*a303);
  a383=(a383/a295);
  a384=(a299*a297);
  a384=(a384/a295);
  a385=(a383-a384);
  a382=(a382+a385);
  a386=(a337*a353);
  a387=(a349*a360);
  a386=(a386+a387);
  a387=(a359*a357);
  a386=(a386+a387);
  a387=(a365*a372);
  a386=(a386+a387);
  a387=(a371*a369);
  a386=(a386+a387);
  a386=(a386/a338);
  a382=(a382+a386);
  a387=arg[3]? arg[3][64] : 0;
  a388=(a387*a238);
  a382=(a382-a388);
  a382=(a382/a238);
  if (res[0]!=0) res[0][1]=a382;
  a388=(a373*a014);
  a389=(a014*a292);
  a389=(a388-a389);
  a390=(a292*a256);
  a389=(a389-a390);
  a390=(a373*a022);
  a389=(a389-a390);
  a390=(a380*a022);
  a389=(a389-a390);
  a390=(a292*a022);
  a389=(a389+a390);
  a390=arg[3]? arg[3][1] : 0;
  a391=(a390*a026);
  a392=(a391*a066);
  a389=(a389+a392);
  a392=arg[3]? arg[3][2] : 0;
  a389=(a389/a392);
  if (res[0]!=0) res[0][2]=a389;
  a393=(a057*a022);
  a394=(a166*a022);
  a393=(a393+a394);
  a394=(a285*a022);
  a393=(a393+a394);
  a394=(a057*a014);
  a393=(a393-a394);
  a395=(a014*a285);
  a393=(a393-a395);
  a395=(a285*a256);
  a393=(a393-a395);
  a395=(a390*a275);
  a396=(a395*a026);
  a393=(a393-a396);
  a393=(a393/a392);
  if (res[0]!=0) res[0][3]=a393;
  a396=arg[3]? arg[3][29] : 0;
  a397=(a060*a396);
  a398=arg[3]? arg[3][24] : 0;
  a399=(a011*a398);
  a400=(a166+a057);
  a400=(a400-a304);
  a400=(a341+a400);
  a399=(a399+a400);
  a397=(a397+a399);
  a399=arg[3]? arg[3][17] : 0;
  a397=(a397/a399);
  a400=(-a397);
  if (res[0]!=0) res[0][4]=a400;
  a400=arg[3]? arg[3][30] : 0;
  a401=(a374*a400);
  a402=arg[3]? arg[3][25] : 0;
  a403=(a041*a402);
  a404=(a387*a399);
  a405=(a380+a373);
  a405=(a385+a405);
  a405=(a386+a405);
  a404=(a404+a405);
  a403=(a403+a404);
  a401=(a401+a403);
  a401=(a401/a399);
  a403=(-a401);
  if (res[0]!=0) res[0][5]=a403;
  a403=(a373*a015);
  a404=(a380*a015);
  a403=(a403+a404);
  a404=(a015*a385);
  a403=(a403+a404);
  a404=(a015*a386);
  a403=(a403+a404);
  a403=(a403-a388);
  a388=arg[3]? arg[3][26] : 0;
  a404=(a048*a388);
  a403=(a403-a404);
  a404=arg[3]? arg[3][31] : 0;
  a405=(a377*a404);
  a403=(a403-a405);
  a405=(a022*a385);
  a403=(a403-a405);
  a405=(a022*a386);
  a403=(a403-a405);
  a405=arg[3]? arg[3][18] : 0;
  a403=(a403/a405);
  if (res[0]!=0) res[0][6]=a403;
  a406=(a373*a043);
  a407=arg[3]? arg[3][56] : 0;
  a406=(a406-a407);
  a408=(a380*a043);
  a406=(a406+a408);
  a408=(a043*a385);
  a406=(a406+a408);
  a408=(a043*a386);
  a406=(a406+a408);
  a408=(a057*a018);
  a406=(a406-a408);
  a408=(a166*a018);
  a406=(a406-a408);
  a408=(a018*a304);
  a406=(a406+a408);
  a408=(a018*a341);
  a406=(a406-a408);
  a408=arg[3]? arg[3][27] : 0;
  a409=(a019*a408);
  a406=(a406-a409);
  a409=arg[3]? arg[3][32] : 0;
  a410=(a064*a409);
  a406=(a406-a410);
  a410=arg[3]? arg[3][19] : 0;
  a406=(a406/a410);
  if (res[0]!=0) res[0][7]=a406;
  a411=(a022*a304);
  a394=(a394-a411);
  a411=(a022*a341);
  a394=(a394+a411);
  a411=(a057*a015);
  a394=(a394-a411);
  a411=(a166*a015);
  a394=(a394-a411);
  a411=(a015*a304);
  a394=(a394+a411);
  a411=(a015*a341);
  a394=(a394-a411);
  a411=arg[3]? arg[3][28] : 0;
  a412=(a013*a411);
  a394=(a394-a412);
  a412=arg[3]? arg[3][33] : 0;
  a413=(a062*a412);
  a394=(a394-a413);
  a413=arg[3]? arg[3][20] : 0;
  a394=(a394/a413);
  if (res[0]!=0) res[0][8]=a394;
  a414=(a248*a407);
  a414=(a414/a252);
  a278=(a267?a278:0);
  a278=(a278+a284);
  a277=(-a277);
  a277=(a286?a277:0);
  a278=(a278+a277);
  a278=(a278-a288);
  a288=(a248*a278);
  a277=(a288*a250);
  a277=(a277/a252);
  a284=(a414-a277);
  a415=arg[3]? arg[3][58] : 0;
  a284=(a284/a415);
  if (res[0]!=0) res[0][9]=a284;
  a416=arg[6]? arg[6][46] : 0;
  a417=(a000*a416);
  a418=(a005*a417);
  a419=-1.1111111111111116e-01;
  a003=pow(a003,a419);
  a003=(a004*a003);
  a420=arg[6]? arg[6][43] : 0;
  a420=(a003*a420);
  a421=(a002*a420);
  a418=(a418+a421);
  a421=(a055*a418);
  a422=1.1111111111111116e-01;
  a053=pow(a053,a422);
  a053=(a054*a053);
  a423=(a007<=a039);
  a039=(a039<=a007);
  a039=(a039+a423);
  a423=(a423/a039);
  a039=arg[6]? arg[6][40] : 0;
  a039=(a008*a039);
  a424=arg[4]? arg[4][0] : 0;
  a425=arg[4]? arg[4][4] : 0;
  a426=(a424-a425);
  a427=arg[4]? arg[4][8] : 0;
  a428=(a016*a427);
  a429=arg[6]? arg[6][4] : 0;
  a430=arg[6]? arg[6][23] : 0;
  a431=(a429-a430);
  a432=(a013*a431);
  a428=(a428+a432);
  a428=(a426+a428);
  a432=arg[6]? arg[6][22] : 0;
  a433=(a019*a432);
  a434=arg[4]? arg[4][7] : 0;
  a435=(a018*a434);
  a433=(a433+a435);
  a428=(a428-a433);
  a435=arg[4]? arg[4][3] : 0;
  a436=(a023*a435);
  a437=arg[6]? arg[6][5] : 0;
  a438=(a429-a437);
  a439=(a021*a438);
  a436=(a436+a439);
  a428=(a428-a436);
  a436=(a038*a428);
  a439=arg[6]? arg[6][3] : 0;
  a440=(a025*a439);
  a440=(a028*a440);
  a441=(a032*a440);
  a442=arg[6]? arg[6][41] : 0;
  a442=(a442/a031);
  a030=(a030/a031);
  a443=arg[6]? arg[6][42] : 0;
  a443=(a030*a443);
  a442=(a442-a443);
  a442=(a027*a442);
  a441=(a441-a442);
  a442=(a034*a441);
  a443=(a036*a442);
  a441=(a033*a441);
  a444=(a024*a441);
  a445=(a443-a444);
  a446=(a017*a445);
  a436=(a436+a446);
  a436=(a039+a436);
  a446=arg[4]? arg[4][1] : 0;
  a447=arg[4]? arg[4][5] : 0;
  a448=(a446-a447);
  a449=arg[6]? arg[6][21] : 0;
  a450=(a019*a449);
  a451=(a043*a434);
  a450=(a450+a451);
  a451=(a448+a450);
  a452=arg[4]? arg[4][2] : 0;
  a453=(a023*a452);
  a454=(a046*a438);
  a453=(a453+a454);
  a453=(a451+a453);
  a454=arg[4]? arg[4][6] : 0;
  a455=(a016*a454);
  a456=(a048*a431);
  a455=(a455+a456);
  a453=(a453-a455);
  a455=(a052*a453);
  a456=(a050*a442);
  a457=(a036*a441);
  a458=(a456-a457);
  a459=(a047*a458);
  a455=(a455+a459);
  a436=(a436+a455);
  a436=(a423*a436);
  a436=(a053*a436);
  a436=(a006*a436);
  a421=(a421+a436);
  a436=(a038*a421);
  a445=(a056*a445);
  a436=(a436+a445);
  a445=arg[6]? arg[6][45] : 0;
  a455=(a063*a445);
  a459=arg[5]? arg[5][0] : 0;
  a460=arg[5]? arg[5][4] : 0;
  a461=(a459-a460);
  a462=arg[5]? arg[5][8] : 0;
  a463=(a016*a462);
  a464=(a062*a431);
  a463=(a463+a464);
  a463=(a461+a463);
  a464=(a064*a432);
  a465=arg[5]? arg[5][7] : 0;
  a466=(a018*a465);
  a464=(a464+a466);
  a463=(a463-a464);
  a466=arg[5]? arg[5][3] : 0;
  a467=(a023*a466);
  a468=(a066*a438);
  a467=(a467+a468);
  a463=(a463-a467);
  a463=(a058*a463);
  a455=(a455+a463);
  a436=(a436-a455);
  a455=(a071*a418);
  a070=pow(a070,a422);
  a070=(a054*a070);
  a463=(a007<=a069);
  a069=(a069<=a007);
  a069=(a069+a463);
  a463=(a463/a069);
  a069=(a035*a428);
  a467=(a067*a442);
  a444=(a467-a444);
  a468=(a017*a444);
  a069=(a069+a468);
  a069=(a039+a069);
  a468=(a051*a453);
  a456=(a456+a457);
  a469=(a047*a456);
  a468=(a468+a469);
  a069=(a069+a468);
  a069=(a463*a069);
  a069=(a070*a069);
  a069=(a006*a069);
  a455=(a455+a069);
  a069=(a035*a455);
  a444=(a072*a444);
  a069=(a069+a444);
  a436=(a436+a069);
  a069=(a084*a418);
  a083=pow(a083,a422);
  a083=(a054*a083);
  a444=(a007<=a078);
  a078=(a078<=a007);
  a078=(a078+a444);
  a444=(a444/a078);
  a078=(a077*a428);
  a468=(a075*a442);
  a469=(a073*a441);
  a470=(a468-a469);
  a471=(a017*a470);
  a078=(a078+a471);
  a078=(a039+a078);
  a471=(a082*a453);
  a472=(a080*a442);
  a473=(a075*a441);
  a474=(a472-a473);
  a475=(a047*a474);
  a471=(a471+a475);
  a078=(a078+a471);
  a078=(a444*a078);
  a078=(a083*a078);
  a078=(a006*a078);
  a069=(a069+a078);
  a078=(a077*a069);
  a470=(a085*a470);
  a078=(a078+a470);
  a436=(a436+a078);
  a078=(a090*a418);
  a089=pow(a089,a422);
  a089=(a054*a089);
  a470=(a007<=a088);
  a088=(a088<=a007);
  a088=(a088+a470);
  a470=(a470/a088);
  a088=(a074*a428);
  a471=(a086*a442);
  a469=(a471-a469);
  a475=(a017*a469);
  a088=(a088+a475);
  a088=(a039+a088);
  a475=(a081*a453);
  a472=(a472+a473);
  a476=(a047*a472);
  a475=(a475+a476);
  a088=(a088+a475);
  a088=(a470*a088);
  a088=(a089*a088);
  a088=(a006*a088);
  a078=(a078+a088);
  a088=(a074*a078);
  a469=(a091*a469);
  a088=(a088+a469);
  a436=(a436+a088);
  a088=(a103*a418);
  a102=pow(a102,a422);
  a102=(a054*a102);
  a469=(a007<=a097);
  a097=(a097<=a007);
  a097=(a097+a469);
  a469=(a469/a097);
  a097=(a096*a428);
  a475=(a094*a442);
  a476=(a092*a441);
  a477=(a475-a476);
  a478=(a017*a477);
  a097=(a097+a478);
  a097=(a039+a097);
  a478=(a101*a453);
  a479=(a099*a442);
  a480=(a094*a441);
  a481=(a479-a480);
  a482=(a047*a481);
  a478=(a478+a482);
  a097=(a097+a478);
  a097=(a469*a097);
  a097=(a102*a097);
  a097=(a006*a097);
  a088=(a088+a097);
  a097=(a096*a088);
  a477=(a104*a477);
  a097=(a097+a477);
  a436=(a436+a097);
  a097=(a109*a418);
  a108=pow(a108,a422);
  a108=(a054*a108);
  a477=(a007<=a107);
  a107=(a107<=a007);
  a107=(a107+a477);
  a477=(a477/a107);
  a107=(a093*a428);
  a478=(a105*a442);
  a476=(a478-a476);
  a482=(a017*a476);
  a107=(a107+a482);
  a107=(a039+a107);
  a482=(a100*a453);
  a479=(a479+a480);
  a483=(a047*a479);
  a482=(a482+a483);
  a107=(a107+a482);
  a107=(a477*a107);
  a107=(a108*a107);
  a107=(a006*a107);
  a097=(a097+a107);
  a107=(a093*a097);
  a476=(a110*a476);
  a107=(a107+a476);
  a436=(a436+a107);
  a107=(a116*a418);
  a115=pow(a115,a422);
  a115=(a054*a115);
  a476=(a007<=a112);
  a112=(a112<=a007);
  a112=(a112+a476);
  a476=(a476/a112);
  a112=(a037*a428);
  a482=(a050*a441);
  a443=(a443-a482);
  a483=(a017*a443);
  a112=(a112+a483);
  a112=(a039+a112);
  a483=(a114*a453);
  a484=(a024*a442);
  a485=(a484-a457);
  a486=(a047*a485);
  a483=(a483+a486);
  a112=(a112+a483);
  a112=(a476*a112);
  a112=(a115*a112);
  a112=(a006*a112);
  a107=(a107+a112);
  a112=(a037*a107);
  a443=(a117*a443);
  a112=(a112+a443);
  a436=(a436+a112);
  a112=(a123*a418);
  a122=pow(a122,a422);
  a122=(a054*a122);
  a443=(a007<=a119);
  a119=(a119<=a007);
  a119=(a119+a443);
  a443=(a443/a119);
  a119=(a076*a428);
  a483=(a080*a441);
  a468=(a468-a483);
  a486=(a017*a468);
  a119=(a119+a486);
  a119=(a039+a119);
  a486=(a121*a453);
  a487=(a073*a442);
  a488=(a487-a473);
  a489=(a047*a488);
  a486=(a486+a489);
  a119=(a119+a486);
  a119=(a443*a119);
  a119=(a122*a119);
  a119=(a006*a119);
  a112=(a112+a119);
  a119=(a076*a112);
  a468=(a124*a468);
  a119=(a119+a468);
  a436=(a436+a119);
  a119=(a130*a418);
  a129=pow(a129,a422);
  a129=(a054*a129);
  a468=(a007<=a126);
  a126=(a126<=a007);
  a126=(a126+a468);
  a468=(a468/a126);
  a126=(a095*a428);
  a486=(a099*a441);
  a475=(a475-a486);
  a489=(a017*a475);
  a126=(a126+a489);
  a126=(a039+a126);
  a489=(a128*a453);
  a490=(a092*a442);
  a491=(a490-a480);
  a492=(a047*a491);
  a489=(a489+a492);
  a126=(a126+a489);
  a126=(a468*a126);
  a126=(a129*a126);
  a126=(a006*a126);
  a119=(a119+a126);
  a126=(a095*a119);
  a475=(a131*a475);
  a126=(a126+a475);
  a436=(a436+a126);
  a126=(a132*a418);
  a049=pow(a049,a422);
  a049=(a054*a049);
  a475=(a007<=a068);
  a068=(a068<=a007);
  a068=(a068+a475);
  a475=(a475/a068);
  a068=(a111*a428);
  a467=(a467-a482);
  a482=(a017*a467);
  a068=(a068+a482);
  a068=(a039+a068);
  a482=(a113*a453);
  a484=(a484+a457);
  a457=(a047*a484);
  a482=(a482+a457);
  a068=(a068+a482);
  a068=(a475*a068);
  a068=(a049*a068);
  a068=(a006*a068);
  a126=(a126+a068);
  a068=(a111*a126);
  a467=(a133*a467);
  a068=(a068+a467);
  a436=(a436+a068);
  a068=(a134*a418);
  a079=pow(a079,a422);
  a079=(a054*a079);
  a467=(a007<=a087);
  a087=(a087<=a007);
  a087=(a087+a467);
  a467=(a467/a087);
  a087=(a118*a428);
  a471=(a471-a483);
  a483=(a017*a471);
  a087=(a087+a483);
  a087=(a039+a087);
  a483=(a120*a453);
  a487=(a487+a473);
  a473=(a047*a487);
  a483=(a483+a473);
  a087=(a087+a483);
  a087=(a467*a087);
  a087=(a079*a087);
  a087=(a006*a087);
  a068=(a068+a087);
  a087=(a118*a068);
  a471=(a135*a471);
  a087=(a087+a471);
  a436=(a436+a087);
  a087=(a136*a418);
  a098=pow(a098,a422);
  a098=(a054*a098);
  a471=(a007<=a106);
  a106=(a106<=a007);
  a106=(a106+a471);
  a471=(a471/a106);
  a106=(a125*a428);
  a478=(a478-a486);
  a486=(a017*a478);
  a106=(a106+a486);
  a106=(a039+a106);
  a486=(a127*a453);
  a490=(a490+a480);
  a480=(a047*a490);
  a486=(a486+a480);
  a106=(a106+a486);
  a106=(a471*a106);
  a106=(a098*a106);
  a106=(a006*a106);
  a087=(a087+a106);
  a106=(a125*a087);
  a478=(a137*a478);
  a106=(a106+a478);
  a436=(a436+a106);
  a106=(a142*a418);
  a141=pow(a141,a422);
  a141=(a054*a141);
  a478=(a007<=a139);
  a139=(a139<=a007);
  a139=(a139+a478);
  a478=(a478/a139);
  a428=(a034*a428);
  a139=(a017*a441);
  a428=(a428-a139);
  a139=(a039+a428);
  a453=(a033*a453);
  a486=(a047*a442);
  a453=(a453+a486);
  a139=(a139-a453);
  a139=(a478*a139);
  a139=(a141*a139);
  a486=(a006*a139);
  a106=(a106+a486);
  a106=(a034*a106);
  a486=(a143*a441);
  a106=(a106-a486);
  a436=(a436+a106);
  a416=(a144*a416);
  a106=(a005*a416);
  a420=(a001*a420);
  a106=(a106+a420);
  a420=(a140*a106);
  a138=pow(a138,a422);
  a138=(a054*a138);
  a486=(a007<=a009);
  a009=(a009<=a007);
  a009=(a009+a486);
  a486=(a486/a009);
  a039=(a039+a453);
  a039=(a039-a428);
  a039=(a486*a039);
  a039=(a138*a039);
  a428=(a145*a039);
  a420=(a420+a428);
  a420=(a034*a420);
  a441=(a146*a441);
  a420=(a420-a441);
  a436=(a436+a420);
  a417=(a148*a417);
  a147=pow(a147,a419);
  a004=(a004*a147);
  a147=arg[6]? arg[6][37] : 0;
  a147=(a004*a147);
  a419=(a002*a147);
  a417=(a417+a419);
  a419=(a164*a417);
  a163=pow(a163,a422);
  a163=(a054*a163);
  a420=(a007<=a160);
  a160=(a160<=a007);
  a160=(a160+a420);
  a420=(a420/a160);
  a160=arg[6]? arg[6][34] : 0;
  a160=(a008*a160);
  a441=(a021*a437);
  a428=(a022*a435);
  a441=(a441+a428);
  a441=(a426+a441);
  a428=(a013*a430);
  a453=(a015*a427);
  a428=(a428+a453);
  a441=(a441-a428);
  a441=(a441-a433);
  a428=(a159*a441);
  a440=(a154*a440);
  a453=arg[6]? arg[6][35] : 0;
  a453=(a453/a153);
  a152=(a152/a153);
  a009=arg[6]? arg[6][36] : 0;
  a009=(a152*a009);
  a453=(a453-a009);
  a453=(a027*a453);
  a440=(a440-a453);
  a453=(a156*a440);
  a009=(a036*a453);
  a440=(a155*a440);
  a480=(a024*a440);
  a483=(a009-a480);
  a473=(a151*a483);
  a428=(a428+a473);
  a428=(a160+a428);
  a473=(a048*a430);
  a482=(a015*a454);
  a473=(a473+a482);
  a448=(a448+a473);
  a448=(a448+a450);
  a450=(a046*a437);
  a473=(a022*a452);
  a450=(a450+a473);
  a448=(a448-a450);
  a450=(a162*a448);
  a473=(a050*a453);
  a482=(a036*a440);
  a457=(a473-a482);
  a489=(a042*a457);
  a450=(a450+a489);
  a428=(a428+a450);
  a428=(a420*a428);
  a428=(a163*a428);
  a428=(a149*a428);
  a419=(a419+a428);
  a428=(a159*a419);
  a483=(a165*a483);
  a428=(a428+a483);
  a483=arg[6]? arg[6][39] : 0;
  a450=(a061*a483);
  a489=(a066*a437);
  a492=(a022*a466);
  a489=(a489+a492);
  a461=(a461+a489);
  a489=(a062*a430);
  a492=(a015*a462);
  a489=(a489+a492);
  a461=(a461-a489);
  a461=(a461-a464);
  a461=(a167*a461);
  a450=(a450+a461);
  a428=(a428-a450);
  a450=(a170*a417);
  a169=pow(a169,a422);
  a169=(a054*a169);
  a461=(a007<=a168);
  a168=(a168<=a007);
  a168=(a168+a461);
  a461=(a461/a168);
  a168=(a157*a441);
  a464=(a067*a453);
  a480=(a464-a480);
  a489=(a151*a480);
  a168=(a168+a489);
  a168=(a160+a168);
  a489=(a161*a448);
  a473=(a473+a482);
  a492=(a042*a473);
  a489=(a489+a492);
  a168=(a168+a489);
  a168=(a461*a168);
  a168=(a169*a168);
  a168=(a149*a168);
  a450=(a450+a168);
  a168=(a157*a450);
  a480=(a171*a480);
  a168=(a168+a480);
  a428=(a428+a168);
  a168=(a180*a417);
  a179=pow(a179,a422);
  a179=(a054*a179);
  a480=(a007<=a175);
  a175=(a175<=a007);
  a175=(a175+a480);
  a480=(a480/a175);
  a175=(a174*a441);
  a489=(a075*a453);
  a492=(a073*a440);
  a493=(a489-a492);
  a494=(a151*a493);
  a175=(a175+a494);
  a175=(a160+a175);
  a494=(a178*a448);
  a495=(a080*a453);
  a496=(a075*a440);
  a497=(a495-a496);
  a498=(a042*a497);
  a494=(a494+a498);
  a175=(a175+a494);
  a175=(a480*a175);
  a175=(a179*a175);
  a175=(a149*a175);
  a168=(a168+a175);
  a175=(a174*a168);
  a493=(a181*a493);
  a175=(a175+a493);
  a428=(a428+a175);
  a175=(a185*a417);
  a184=pow(a184,a422);
  a184=(a054*a184);
  a493=(a007<=a183);
  a183=(a183<=a007);
  a183=(a183+a493);
  a493=(a493/a183);
  a183=(a172*a441);
  a494=(a086*a453);
  a492=(a494-a492);
  a498=(a151*a492);
  a183=(a183+a498);
  a183=(a160+a183);
  a498=(a177*a448);
  a495=(a495+a496);
  a499=(a042*a495);
  a498=(a498+a499);
  a183=(a183+a498);
  a183=(a493*a183);
  a183=(a184*a183);
  a183=(a149*a183);
  a175=(a175+a183);
  a183=(a172*a175);
  a492=(a186*a492);
  a183=(a183+a492);
  a428=(a428+a183);
  a183=(a195*a417);
  a194=pow(a194,a422);
  a194=(a054*a194);
  a492=(a007<=a190);
  a190=(a190<=a007);
  a190=(a190+a492);
  a492=(a492/a190);
  a190=(a189*a441);
  a498=(a094*a453);
  a499=(a092*a440);
  a500=(a498-a499);
  a501=(a151*a500);
  a190=(a190+a501);
  a190=(a160+a190);
  a501=(a193*a448);
  a502=(a099*a453);
  a503=(a094*a440);
  a504=(a502-a503);
  a505=(a042*a504);
  a501=(a501+a505);
  a190=(a190+a501);
  a190=(a492*a190);
  a190=(a194*a190);
  a190=(a149*a190);
  a183=(a183+a190);
  a190=(a189*a183);
  a500=(a196*a500);
  a190=(a190+a500);
  a428=(a428+a190);
  a190=(a200*a417);
  a199=pow(a199,a422);
  a199=(a054*a199);
  a500=(a007<=a198);
  a198=(a198<=a007);
  a198=(a198+a500);
  a500=(a500/a198);
  a198=(a187*a441);
  a501=(a105*a453);
  a499=(a501-a499);
  a505=(a151*a499);
  a198=(a198+a505);
  a198=(a160+a198);
  a505=(a192*a448);
  a502=(a502+a503);
  a506=(a042*a502);
  a505=(a505+a506);
  a198=(a198+a505);
  a198=(a500*a198);
  a198=(a199*a198);
  a198=(a149*a198);
  a190=(a190+a198);
  a198=(a187*a190);
  a499=(a201*a499);
  a198=(a198+a499);
  a428=(a428+a198);
  a198=(a207*a417);
  a206=pow(a206,a422);
  a206=(a054*a206);
  a499=(a007<=a203);
  a203=(a203<=a007);
  a203=(a203+a499);
  a499=(a499/a203);
  a203=(a158*a441);
  a505=(a050*a440);
  a009=(a009-a505);
  a506=(a151*a009);
  a203=(a203+a506);
  a203=(a160+a203);
  a506=(a205*a448);
  a507=(a024*a453);
  a508=(a507-a482);
  a509=(a042*a508);
  a506=(a506+a509);
  a203=(a203+a506);
  a203=(a499*a203);
  a203=(a206*a203);
  a203=(a149*a203);
  a198=(a198+a203);
  a203=(a158*a198);
  a009=(a208*a009);
  a203=(a203+a009);
  a428=(a428+a203);
  a203=(a214*a417);
  a213=pow(a213,a422);
  a213=(a054*a213);
  a009=(a007<=a210);
  a210=(a210<=a007);
  a210=(a210+a009);
  a009=(a009/a210);
  a210=(a173*a441);
  a506=(a080*a440);
  a489=(a489-a506);
  a509=(a151*a489);
  a210=(a210+a509);
  a210=(a160+a210);
  a509=(a212*a448);
  a510=(a073*a453);
  a511=(a510-a496);
  a512=(a042*a511);
  a509=(a509+a512);
  a210=(a210+a509);
  a210=(a009*a210);
  a210=(a213*a210);
  a210=(a149*a210);
  a203=(a203+a210);
  a210=(a173*a203);
  a489=(a215*a489);
  a210=(a210+a489);
  a428=(a428+a210);
  a210=(a221*a417);
  a220=pow(a220,a422);
  a220=(a054*a220);
  a489=(a007<=a217);
  a217=(a217<=a007);
  a217=(a217+a489);
  a489=(a489/a217);
  a217=(a188*a441);
  a509=(a099*a440);
  a498=(a498-a509);
  a512=(a151*a498);
  a217=(a217+a512);
  a217=(a160+a217);
  a512=(a219*a448);
  a513=(a092*a453);
  a514=(a513-a503);
  a515=(a042*a514);
  a512=(a512+a515);
  a217=(a217+a512);
  a217=(a489*a217);
  a217=(a220*a217);
  a217=(a149*a217);
  a210=(a210+a217);
  a217=(a188*a210);
  a498=(a222*a498);
  a217=(a217+a498);
  a428=(a428+a217);
  a217=(a223*a417);
  a044=pow(a044,a422);
  a044=(a054*a044);
  a498=(a007<=a065);
  a065=(a065<=a007);
  a065=(a065+a498);
  a498=(a498/a065);
  a065=(a202*a441);
  a464=(a464-a505);
  a505=(a151*a464);
  a065=(a065+a505);
  a065=(a160+a065);
  a505=(a204*a448);
  a507=(a507+a482);
  a482=(a042*a507);
  a505=(a505+a482);
  a065=(a065+a505);
  a065=(a498*a065);
  a065=(a044*a065);
  a065=(a149*a065);
  a217=(a217+a065);
  a065=(a202*a217);
  a464=(a224*a464);
  a065=(a065+a464);
  a428=(a428+a065);
  a065=(a225*a417);
  a176=pow(a176,a422);
  a176=(a054*a176);
  a464=(a007<=a182);
  a182=(a182<=a007);
  a182=(a182+a464);
  a464=(a464/a182);
  a182=(a209*a441);
  a494=(a494-a506);
  a506=(a151*a494);
  a182=(a182+a506);
  a182=(a160+a182);
  a506=(a211*a448);
  a510=(a510+a496);
  a496=(a042*a510);
  a506=(a506+a496);
  a182=(a182+a506);
  a182=(a464*a182);
  a182=(a176*a182);
  a182=(a149*a182);
  a065=(a065+a182);
  a182=(a209*a065);
  a494=(a226*a494);
  a182=(a182+a494);
  a428=(a428+a182);
  a182=(a227*a417);
  a191=pow(a191,a422);
  a191=(a054*a191);
  a494=(a007<=a197);
  a197=(a197<=a007);
  a197=(a197+a494);
  a494=(a494/a197);
  a197=(a216*a441);
  a501=(a501-a509);
  a509=(a151*a501);
  a197=(a197+a509);
  a197=(a160+a197);
  a509=(a218*a448);
  a513=(a513+a503);
  a503=(a042*a513);
  a509=(a509+a503);
  a197=(a197+a509);
  a197=(a494*a197);
  a197=(a191*a197);
  a197=(a149*a197);
  a182=(a182+a197);
  a197=(a216*a182);
  a501=(a228*a501);
  a197=(a197+a501);
  a428=(a428+a197);
  a197=(a233*a417);
  a232=pow(a232,a422);
  a232=(a054*a232);
  a501=(a007<=a230);
  a230=(a230<=a007);
  a230=(a230+a501);
  a501=(a501/a230);
  a441=(a156*a441);
  a230=(a151*a440);
  a441=(a441-a230);
  a230=(a160+a441);
  a448=(a155*a448);
  a509=(a042*a453);
  a448=(a448+a509);
  a230=(a230-a448);
  a230=(a501*a230);
  a230=(a232*a230);
  a509=(a149*a230);
  a197=(a197+a509);
  a197=(a156*a197);
  a509=(a234*a440);
  a197=(a197-a509);
  a428=(a428+a197);
  a416=(a148*a416);
  a147=(a001*a147);
  a416=(a416+a147);
  a147=(a231*a416);
  a229=pow(a229,a422);
  a054=(a054*a229);
  a229=(a007<=a150);
  a150=(a150<=a007);
  a150=(a150+a229);
  a229=(a229/a150);
  a160=(a160+a448);
  a160=(a160-a441);
  a160=(a229*a160);
  a160=(a054*a160);
  a441=(a235*a160);
  a147=(a147+a441);
  a147=(a156*a147);
  a440=(a236*a440);
  a147=(a147-a440);
  a428=(a428+a147);
  a147=(a436+a428);
  a440=arg[6]? arg[6][0] : 0;
  a441=(a239*a440);
  a448=(a350*a439);
  a448=(a238*a448);
  a441=(a441+a448);
  a448=(a242*a441);
  a150=(a241*a427);
  a422=(a437-a430);
  a197=(a013*a422);
  a150=(a150+a197);
  a426=(a426+a150);
  a150=(a426-a433);
  a197=arg[6]? arg[6][7] : 0;
  a509=(a245*a197);
  a503=arg[6]? arg[6][8] : 0;
  a506=(a028*a439);
  a503=(a503+a506);
  a506=(a244*a503);
  a506=(a243*a506);
  a509=(a509+a506);
  a150=(a150+a509);
  a150=(a240*a150);
  a448=(a448+a150);
  a147=(a147+a448);
  a448=arg[6]? arg[6][54] : 0;
  a150=(a273*a448);
  a506=arg[5]? arg[5][9] : 0;
  a506=(a248*a506);
  a496=arg[6]? arg[6][48] : 0;
  a505=(a269*a496);
  a506=(a506+a505);
  a506=(a250*a506);
  a505=arg[6]? arg[6][50] : 0;
  a482=(a270*a505);
  a506=(a506+a482);
  a506=(a506/a252);
  a271=(a271/a252);
  a482=arg[6]? arg[6][47] : 0;
  a512=(a271*a482);
  a506=(a506-a512);
  a512=(a257*a466);
  a515=arg[6]? arg[6][6] : 0;
  a516=(a429+a515);
  a516=(a516-a437);
  a517=(a066*a516);
  a512=(a512+a517);
  a459=(a459-a512);
  a459=(a259*a459);
  a512=arg[6]? arg[6][49] : 0;
  a517=(a258*a512);
  a518=(a059*a517);
  a459=(a459+a518);
  a518=(a506+a459);
  a519=arg[5]? arg[5][1] : 0;
  a520=arg[5]? arg[5][2] : 0;
  a521=(a257*a520);
  a522=(a275*a516);
  a521=(a521+a522);
  a521=(a519+a521);
  a521=(a258*a521);
  a512=(a259*a512);
  a522=(a276*a512);
  a521=(a521-a522);
  a518=(a518-a521);
  a518=(a268*a518);
  a150=(a150+a518);
  a518=(-a150);
  a518=(a267?a518:0);
  a522=(a007<=a254);
  a254=(a254<=a007);
  a254=(a254+a522);
  a522=(a522/a254);
  a254=arg[4]? arg[4][9] : 0;
  a254=(a248*a254);
  a523=(a247*a496);
  a254=(a254+a523);
  a254=(a250*a254);
  a523=(a249*a505);
  a254=(a254+a523);
  a254=(a254/a252);
  a251=(a251/a252);
  a523=(a251*a482);
  a254=(a254-a523);
  a523=arg[6]? arg[6][59] : 0;
  a524=(a254-a523);
  a525=arg[6]? arg[6][55] : 0;
  a524=(a524-a525);
  a435=(a257*a435);
  a526=(a021*a516);
  a435=(a435+a526);
  a424=(a424-a435);
  a424=(a259*a424);
  a435=(a010*a517);
  a424=(a424+a435);
  a524=(a524+a424);
  a435=arg[6]? arg[6][60] : 0;
  a435=(a264*a435);
  a262=cos(a262);
  a526=arg[6]? arg[6][61] : 0;
  a527=(a026*a482);
  a528=(a252*a439);
  a527=(a527+a528);
  a527=(a028*a527);
  a526=(a526+a527);
  a526=(a262*a526);
  a526=(a261*a526);
  a435=(a435+a526);
  a524=(a524-a435);
  a452=(a257*a452);
  a516=(a046*a516);
  a452=(a452+a516);
  a446=(a446+a452);
  a446=(a258*a446);
  a452=(a040*a512);
  a446=(a446-a452);
  a524=(a524-a446);
  a524=(a522*a524);
  a524=(a282*a524);
  a452=arg[6]? arg[6][52] : 0;
  a452=(a281?a452:0);
  a516=arg[6]? arg[6][51] : 0;
  a516=(a280?a516:0);
  a452=(a452+a516);
  a516=(a266*a452);
  a524=(a524+a516);
  a518=(a518-a524);
  a516=(a259*a518);
  a435=(a279*a517);
  a516=(a516+a435);
  a448=(a272*a448);
  a459=(a459-a506);
  a459=(a459+a521);
  a459=(a268*a459);
  a448=(a448+a459);
  a459=(a286?a448:0);
  a521=(a007<=a260);
  a260=(a260<=a007);
  a260=(a260+a521);
  a521=(a521/a260);
  a523=(a523+a525);
  a523=(a523+a254);
  a424=(a424-a523);
  a424=(a424+a446);
  a446=arg[6]? arg[6][62] : 0;
  a446=(a263*a446);
  a253=cos(a253);
  a523=arg[6]? arg[6][63] : 0;
  a523=(a523+a527);
  a523=(a253*a523);
  a523=(a265*a523);
  a446=(a446+a523);
  a424=(a424-a446);
  a424=(a521*a424);
  a424=(a282*a424);
  a452=(a255*a452);
  a424=(a424+a452);
  a459=(a459+a424);
  a452=(a259*a459);
  a517=(a287*a517);
  a452=(a452+a517);
  a516=(a516-a452);
  a147=(a147+a516);
  a426=(a426+a509);
  a426=(a426-a433);
  a433=(a020*a426);
  a509=arg[6]? arg[6][15] : 0;
  a452=(a012*a509);
  a433=(a433+a452);
  a452=(a297*a433);
  a517=(a007<=a296);
  a296=(a296<=a007);
  a296=(a296+a517);
  a517=(a517/a296);
  a296=(a291<=a290);
  a291=(a290<=a291);
  a007=(a296+a291);
  a296=(a296/a007);
  a446=(2.*a289);
  a523=arg[6]? arg[6][9] : 0;
  a527=(a446*a523);
  a254=(a296*a527);
  a291=(a291/a007);
  a007=(2.*a012);
  a525=(a007*a426);
  a260=(2.*a293);
  a197=(a244*a197);
  a503=(a245*a503);
  a503=(a243*a503);
  a197=(a197-a503);
  a503=(a451+a197);
  a506=(a241*a454);
  a422=(a048*a422);
  a506=(a506+a422);
  a503=(a503-a506);
  a422=(a260*a503);
  a525=(a525+a422);
  a422=(a291*a525);
  a254=(a254+a422);
  a422=(2.*a295);
  a254=(a254/a422);
  a435=(a254-a523);
  a435=(a517*a435);
  a526=(a246*a435);
  a452=(a452+a526);
  a452=(a452/a295);
  a298=(a298/a295);
  a526=(a298*a254);
  a452=(a452-a526);
  a526=(a020*a503);
  a509=(a293*a509);
  a526=(a526+a509);
  a509=(a300*a526);
  a528=arg[6]? arg[6][16] : 0;
  a529=(a299*a528);
  a509=(a509+a529);
  a509=(a297*a509);
  a529=(a301*a435);
  a509=(a509+a529);
  a509=(a303*a509);
  a509=(a509/a295);
  a302=(a302/a295);
  a529=(a302*a254);
  a509=(a509-a529);
  a452=(a452+a509);
  a147=(a147-a452);
  a509=2.5000000000000000e-01;
  a529=arg[6]? arg[6][10] : 0;
  a529=(a283*a529);
  a529=(a306*a529);
  a530=arg[6]? arg[6][11] : 0;
  a530=(a305*a530);
  a529=(a529+a530);
  a529=(a309*a529);
  a308=(2.*a308);
  a530=arg[6]? arg[6][12] : 0;
  a530=(a308*a530);
  a530=(a307*a530);
  a529=(a529+a530);
  a529=(a529/a311);
  a310=(a310/a311);
  a530=arg[6]? arg[6][14] : 0;
  a531=(a310*a530);
  a529=(a529-a531);
  a531=(a509*a529);
  a531=(a336*a531);
  a532=(2.*a314);
  a530=(a530/a289);
  a314=(a314/a289);
  a533=(a314*a523);
  a530=(a530-a533);
  a530=(a532*a530);
  a530=(a530/a320);
  a533=(a315/a320);
  a525=(a525/a290);
  a534=(a317/a290);
  a527=(a534*a527);
  a525=(a525-a527);
  a527=(a316*a525);
  a527=(a527/a319);
  a535=(a318/a319);
  a536=(a316<=a317);
  a317=(a317<=a316);
  a317=(a317+a536);
  a536=(a536/a317);
  a525=(a536*a525);
  a317=(a535*a525);
  a527=(a527-a317);
  a317=(a533*a527);
  a530=(a530+a317);
  a317=(a530/a029);
  a537=(a322/a029);
  a321=(2.*a321);
  a538=(a527/a321);
  a539=(a537*a538);
  a317=(a317+a539);
  a317=(a335*a317);
  a527=(a324*a527);
  a539=2.;
  a539=(a539/a029);
  a323=(a323/a029);
  a540=(a323*a538);
  a540=(a539*a540);
  a541=(a318*a540);
  a527=(a527+a541);
  a541=(2.*a325);
  a542=(a541*a527);
  a543=(a527+a542);
  a542=(a325*a542);
  a544=(a326*a527);
  a542=(a542+a544);
  a543=(a543+a542);
  a542=(a325*a542);
  a544=(a328*a527);
  a542=(a542+a544);
  a543=(a543+a542);
  a542=(a325*a542);
  a544=(a329*a527);
  a542=(a542+a544);
  a543=(a543+a542);
  a542=(a325*a542);
  a544=(a330*a527);
  a542=(a542+a544);
  a544=(a543+a542);
  a542=(a325*a542);
  a545=(a331*a527);
  a542=(a542+a545);
  a544=(a544+a542);
  a542=(a325*a542);
  a545=(a333*a527);
  a542=(a542+a545);
  a545=(a544+a542);
  a542=(a325*a542);
  a527=(a334*a527);
  a542=(a542+a527);
  a545=(a545+a542);
  a545=(a312*a545);
  a545=(a322*a545);
  a317=(a317+a545);
  a317=(a313*a317);
  a531=(a531+a317);
  a317=(a340*a531);
  a426=(a338*a426);
  a545=(a338/a339);
  a339=(2.*a339);
  a525=(a525/a339);
  a525=(a545*a525);
  a542=(a012*a525);
  a426=(a426-a542);
  a426=(a426/a289);
  a542=(a340/a289);
  a527=(a542*a523);
  a426=(a426-a527);
  a527=(a337*a426);
  a317=(a317+a527);
  a527=1.2500000000000000e-01;
  a529=(a527*a529);
  a546=(a332*a529);
  a547=(a344*a530);
  a548=(a540/a029);
  a549=(a344/a029);
  a550=(a549*a538);
  a548=(a548+a550);
  a548=(a315*a548);
  a547=(a547+a548);
  a547=(a342*a547);
  a544=(a312*a544);
  a544=(a345*a544);
  a547=(a547+a544);
  a547=(a343*a547);
  a546=(a546+a547);
  a547=(a348*a546);
  a544=arg[6]? arg[6][13] : 0;
  a544=(2.*a544);
  a548=(a347*a544);
  a550=(a346*a548);
  a547=(a547-a550);
  a550=(a357*a547);
  a551=(2.*a439);
  a551=(a028*a551);
  a551=(2.*a551);
  a552=(a351*a551);
  a553=(a355*a552);
  a554=(2.*a353);
  a503=(a338*a503);
  a555=(a293*a525);
  a503=(a503-a555);
  a503=(a503/a289);
  a555=(a353/a289);
  a523=(a555*a523);
  a503=(a503-a523);
  a523=(a554*a503);
  a556=(2.*a340);
  a557=(a556*a426);
  a523=(a523-a557);
  a557=(a353*a523);
  a558=(a354*a503);
  a557=(a557+a558);
  a558=(a340*a503);
  a559=(a353*a426);
  a558=(a558+a559);
  a558=(2.*a558);
  a559=(a340*a558);
  a560=(a356*a426);
  a559=(a559+a560);
  a557=(a557-a559);
  a559=(a352*a557);
  a553=(a553+a559);
  a523=(a340*a523);
  a559=(a354*a426);
  a523=(a523+a559);
  a558=(a353*a558);
  a559=(a356*a503);
  a558=(a558+a559);
  a523=(a523+a558);
  a558=(a351*a523);
  a551=(a352*a551);
  a559=(a358*a551);
  a558=(a558-a559);
  a553=(a553-a558);
  a558=(a349*a553);
  a550=(a550+a558);
  a317=(a317+a550);
  a546=(a347*a546);
  a544=(a348*a544);
  a550=(a346*a544);
  a546=(a546+a550);
  a550=(a360*a546);
  a558=(a351*a557);
  a559=(a355*a551);
  a558=(a558-a559);
  a559=(a358*a552);
  a560=(a352*a523);
  a559=(a559+a560);
  a558=(a558+a559);
  a559=(a359*a558);
  a550=(a550+a559);
  a317=(a317-a550);
  a529=(a327*a529);
  a530=(a361*a530);
  a550=(2.*a324);
  a540=(a550*a540);
  a540=(a540/a029);
  a559=(a361/a029);
  a538=(a559*a538);
  a540=(a540+a538);
  a540=(a315*a540);
  a530=(a530+a540);
  a530=(a363*a530);
  a543=(a312*a543);
  a543=(a362*a543);
  a530=(a530+a543);
  a530=(a343*a530);
  a529=(a529+a530);
  a530=(a348*a529);
  a548=(a364*a548);
  a530=(a530-a548);
  a548=(a369*a530);
  a543=(a367*a552);
  a540=(a353*a557);
  a538=(a355*a503);
  a540=(a540+a538);
  a538=(a340*a523);
  a560=(a358*a426);
  a538=(a538+a560);
  a540=(a540-a538);
  a538=(a353*a540);
  a560=(a366*a503);
  a538=(a538+a560);
  a557=(a340*a557);
  a560=(a355*a426);
  a557=(a557+a560);
  a523=(a353*a523);
  a560=(a358*a503);
  a523=(a523+a560);
  a557=(a557+a523);
  a523=(a340*a557);
  a560=(a368*a426);
  a523=(a523+a560);
  a538=(a538-a523);
  a523=(a352*a538);
  a543=(a543+a523);
  a540=(a340*a540);
  a426=(a366*a426);
  a540=(a540+a426);
  a557=(a353*a557);
  a426=(a368*a503);
  a557=(a557+a426);
  a540=(a540+a557);
  a557=(a351*a540);
  a426=(a370*a551);
  a557=(a557-a426);
  a543=(a543-a557);
  a557=(a365*a543);
  a548=(a548+a557);
  a317=(a317-a548);
  a529=(a347*a529);
  a544=(a364*a544);
  a529=(a529+a544);
  a544=(a372*a529);
  a538=(a351*a538);
  a551=(a367*a551);
  a538=(a538-a551);
  a552=(a370*a552);
  a540=(a352*a540);
  a552=(a552+a540);
  a538=(a538+a552);
  a552=(a371*a538);
  a544=(a544+a552);
  a317=(a317+a544);
  a317=(a317/a338);
  a544=(a341/a338);
  a552=(a544*a525);
  a317=(a317+a552);
  a147=(a147+a317);
  a147=(a147/a238);
  a237=(a237/a238);
  a552=(a237*a440);
  a147=(a147-a552);
  if (res[1]!=0) res[1][0]=a147;
  a421=(a052*a421);
  a458=(a056*a458);
  a421=(a421+a458);
  a445=(a376*a445);
  a458=arg[5]? arg[5][5] : 0;
  a519=(a519-a458);
  a147=(a064*a449);
  a552=(a043*a465);
  a147=(a147+a552);
  a552=(a519+a147);
  a540=(a023*a520);
  a438=(a275*a438);
  a540=(a540+a438);
  a552=(a552+a540);
  a540=arg[5]? arg[5][6] : 0;
  a438=(a016*a540);
  a431=(a377*a431);
  a438=(a438+a431);
  a552=(a552-a438);
  a552=(a058*a552);
  a445=(a445+a552);
  a421=(a421-a445);
  a455=(a051*a455);
  a456=(a072*a456);
  a455=(a455+a456);
  a421=(a421+a455);
  a069=(a082*a069);
  a474=(a085*a474);
  a069=(a069+a474);
  a421=(a421+a069);
  a078=(a081*a078);
  a472=(a091*a472);
  a078=(a078+a472);
  a421=(a421+a078);
  a088=(a101*a088);
  a481=(a104*a481);
  a088=(a088+a481);
  a421=(a421+a088);
  a097=(a100*a097);
  a479=(a110*a479);
  a097=(a097+a479);
  a421=(a421+a097);
  a107=(a114*a107);
  a485=(a117*a485);
  a107=(a107+a485);
  a421=(a421+a107);
  a112=(a121*a112);
  a488=(a124*a488);
  a112=(a112+a488);
  a421=(a421+a112);
  a119=(a128*a119);
  a491=(a131*a491);
  a119=(a119+a491);
  a421=(a421+a119);
  a126=(a113*a126);
  a484=(a133*a484);
  a126=(a126+a484);
  a421=(a421+a126);
  a068=(a120*a068);
  a487=(a135*a487);
  a068=(a068+a487);
  a421=(a421+a068);
  a087=(a127*a087);
  a490=(a137*a490);
  a087=(a087+a490);
  a421=(a421+a087);
  a418=(a140*a418);
  a039=(a006*a039);
  a418=(a418+a039);
  a418=(a033*a418);
  a039=(a378*a442);
  a418=(a418+a039);
  a421=(a421+a418);
  a106=(a142*a106);
  a139=(a145*a139);
  a106=(a106+a139);
  a106=(a033*a106);
  a442=(a379*a442);
  a106=(a106+a442);
  a421=(a421+a106);
  a419=(a162*a419);
  a457=(a165*a457);
  a419=(a419+a457);
  a483=(a274*a483);
  a457=(a377*a430);
  a106=(a015*a540);
  a457=(a457+a106);
  a519=(a519+a457);
  a519=(a519+a147);
  a147=(a275*a437);
  a457=(a022*a520);
  a147=(a147+a457);
  a519=(a519-a147);
  a519=(a167*a519);
  a483=(a483+a519);
  a419=(a419-a483);
  a450=(a161*a450);
  a473=(a171*a473);
  a450=(a450+a473);
  a419=(a419+a450);
  a168=(a178*a168);
  a497=(a181*a497);
  a168=(a168+a497);
  a419=(a419+a168);
  a175=(a177*a175);
  a495=(a186*a495);
  a175=(a175+a495);
  a419=(a419+a175);
  a183=(a193*a183);
  a504=(a196*a504);
  a183=(a183+a504);
  a419=(a419+a183);
  a190=(a192*a190);
  a502=(a201*a502);
  a190=(a190+a502);
  a419=(a419+a190);
  a198=(a205*a198);
  a508=(a208*a508);
  a198=(a198+a508);
  a419=(a419+a198);
  a203=(a212*a203);
  a511=(a215*a511);
  a203=(a203+a511);
  a419=(a419+a203);
  a210=(a219*a210);
  a514=(a222*a514);
  a210=(a210+a514);
  a419=(a419+a210);
  a217=(a204*a217);
  a507=(a224*a507);
  a217=(a217+a507);
  a419=(a419+a217);
  a065=(a211*a065);
  a510=(a226*a510);
  a065=(a065+a510);
  a419=(a419+a065);
  a182=(a218*a182);
  a513=(a228*a513);
  a182=(a182+a513);
  a419=(a419+a182);
  a417=(a231*a417);
  a160=(a149*a160);
  a417=(a417+a160);
  a417=(a155*a417);
  a160=(a375*a453);
  a417=(a417+a160);
  a419=(a419+a417);
  a416=(a233*a416);
  a230=(a235*a230);
  a416=(a416+a230);
  a416=(a155*a416);
  a453=(a381*a453);
  a416=(a416+a453);
  a419=(a419+a416);
  a416=(a421+a419);
  a441=(a045*a441);
  a451=(a451-a506);
  a451=(a451+a197);
  a451=(a240*a451);
  a441=(a441+a451);
  a416=(a416+a441);
  a459=(a258*a459);
  a441=(a287*a512);
  a459=(a459-a441);
  a518=(a258*a518);
  a512=(a279*a512);
  a518=(a518-a512);
  a459=(a459+a518);
  a416=(a416-a459);
  a433=(a300*a433);
  a528=(a246*a528);
  a433=(a433+a528);
  a433=(a297*a433);
  a528=(a294*a435);
  a433=(a433+a528);
  a433=(a303*a433);
  a433=(a433/a295);
  a383=(a383/a295);
  a528=(a383*a254);
  a433=(a433-a528);
  a526=(a297*a526);
  a435=(a299*a435);
  a526=(a526+a435);
  a526=(a526/a295);
  a384=(a384/a295);
  a254=(a384*a254);
  a526=(a526-a254);
  a433=(a433-a526);
  a416=(a416+a433);
  a531=(a353*a531);
  a503=(a337*a503);
  a531=(a531+a503);
  a547=(a360*a547);
  a558=(a349*a558);
  a547=(a547+a558);
  a531=(a531+a547);
  a546=(a357*a546);
  a553=(a359*a553);
  a546=(a546+a553);
  a531=(a531+a546);
  a530=(a372*a530);
  a538=(a365*a538);
  a530=(a530+a538);
  a531=(a531+a530);
  a529=(a369*a529);
  a543=(a371*a543);
  a529=(a529+a543);
  a531=(a531+a529);
  a531=(a531/a338);
  a529=(a386/a338);
  a525=(a529*a525);
  a531=(a531+a525);
  a416=(a416+a531);
  a525=arg[6]? arg[6][64] : 0;
  a543=(a238*a525);
  a530=(a387*a440);
  a543=(a543+a530);
  a416=(a416-a543);
  a416=(a416/a238);
  a382=(a382/a238);
  a440=(a382*a440);
  a416=(a416-a440);
  if (res[1]!=0) res[1][1]=a416;
  a416=(a014*a421);
  a440=(a373*a429);
  a416=(a416+a440);
  a440=(a292*a429);
  a543=(a014*a459);
  a440=(a440+a543);
  a440=(a416-a440);
  a543=(a256*a459);
  a530=(a292*a515);
  a543=(a543+a530);
  a440=(a440-a543);
  a543=(a022*a421);
  a530=(a373*a437);
  a543=(a543+a530);
  a440=(a440-a543);
  a543=(a022*a419);
  a530=(a380*a437);
  a543=(a543+a530);
  a440=(a440-a543);
  a459=(a022*a459);
  a543=(a292*a437);
  a459=(a459+a543);
  a440=(a440+a459);
  a459=arg[6]? arg[6][1] : 0;
  a543=(a026*a459);
  a530=(a390*a439);
  a543=(a543+a530);
  a543=(a066*a543);
  a466=(a391*a466);
  a543=(a543+a466);
  a440=(a440+a543);
  a440=(a440/a392);
  a389=(a389/a392);
  a543=arg[6]? arg[6][2] : 0;
  a466=(a389*a543);
  a440=(a440-a466);
  if (res[1]!=0) res[1][2]=a440;
  a440=(a022*a436);
  a466=(a057*a437);
  a440=(a440+a466);
  a466=(a022*a428);
  a530=(a166*a437);
  a466=(a466+a530);
  a440=(a440+a466);
  a466=(a022*a516);
  a530=(a285*a437);
  a466=(a466+a530);
  a440=(a440+a466);
  a466=(a014*a436);
  a530=(a057*a429);
  a466=(a466+a530);
  a440=(a440-a466);
  a429=(a285*a429);
  a530=(a014*a516);
  a429=(a429+a530);
  a440=(a440-a429);
  a516=(a256*a516);
  a515=(a285*a515);
  a516=(a516+a515);
  a440=(a440-a516);
  a459=(a275*a459);
  a520=(a390*a520);
  a459=(a459+a520);
  a459=(a026*a459);
  a439=(a395*a439);
  a459=(a459+a439);
  a440=(a440-a459);
  a440=(a440/a392);
  a393=(a393/a392);
  a543=(a393*a543);
  a440=(a440-a543);
  if (res[1]!=0) res[1][3]=a440;
  a460=(a396*a460);
  a440=arg[6]? arg[6][29] : 0;
  a440=(a060*a440);
  a460=(a460+a440);
  a425=(a398*a425);
  a440=arg[6]? arg[6][24] : 0;
  a440=(a011*a440);
  a425=(a425+a440);
  a440=(a428+a436);
  a440=(a440-a452);
  a440=(a317+a440);
  a425=(a425+a440);
  a460=(a460+a425);
  a460=(a460/a399);
  a397=(a397/a399);
  a425=arg[6]? arg[6][17] : 0;
  a440=(a397*a425);
  a460=(a460-a440);
  a460=(-a460);
  if (res[1]!=0) res[1][4]=a460;
  a458=(a400*a458);
  a460=arg[6]? arg[6][30] : 0;
  a460=(a374*a460);
  a458=(a458+a460);
  a447=(a402*a447);
  a460=arg[6]? arg[6][25] : 0;
  a460=(a041*a460);
  a447=(a447+a460);
  a525=(a399*a525);
  a460=(a387*a425);
  a525=(a525+a460);
  a460=(a419+a421);
  a460=(a433+a460);
  a460=(a531+a460);
  a525=(a525+a460);
  a447=(a447+a525);
  a458=(a458+a447);
  a458=(a458/a399);
  a401=(a401/a399);
  a425=(a401*a425);
  a458=(a458-a425);
  a458=(-a458);
  if (res[1]!=0) res[1][5]=a458;
  a458=(a015*a421);
  a425=(a373*a430);
  a458=(a458+a425);
  a425=(a015*a419);
  a447=(a380*a430);
  a425=(a425+a447);
  a458=(a458+a425);
  a425=(a385*a430);
  a447=(a015*a433);
  a425=(a425+a447);
  a458=(a458+a425);
  a425=(a386*a430);
  a447=(a015*a531);
  a425=(a425+a447);
  a458=(a458+a425);
  a458=(a458-a416);
  a454=(a388*a454);
  a416=arg[6]? arg[6][26] : 0;
  a416=(a048*a416);
  a454=(a454+a416);
  a458=(a458-a454);
  a540=(a404*a540);
  a454=arg[6]? arg[6][31] : 0;
  a454=(a377*a454);
  a540=(a540+a454);
  a458=(a458-a540);
  a540=(a385*a437);
  a454=(a022*a433);
  a540=(a540+a454);
  a458=(a458-a540);
  a540=(a386*a437);
  a454=(a022*a531);
  a540=(a540+a454);
  a458=(a458-a540);
  a458=(a458/a405);
  a403=(a403/a405);
  a540=arg[6]? arg[6][18] : 0;
  a540=(a403*a540);
  a458=(a458-a540);
  if (res[1]!=0) res[1][6]=a458;
  a421=(a043*a421);
  a458=(a373*a449);
  a421=(a421+a458);
  a458=arg[6]? arg[6][56] : 0;
  a421=(a421-a458);
  a419=(a043*a419);
  a540=(a380*a449);
  a419=(a419+a540);
  a421=(a421+a419);
  a419=(a385*a449);
  a433=(a043*a433);
  a419=(a419+a433);
  a421=(a421+a419);
  a449=(a386*a449);
  a531=(a043*a531);
  a449=(a449+a531);
  a421=(a421+a449);
  a449=(a018*a436);
  a531=(a057*a432);
  a449=(a449+a531);
  a421=(a421-a449);
  a449=(a018*a428);
  a531=(a166*a432);
  a449=(a449+a531);
  a421=(a421-a449);
  a449=(a304*a432);
  a531=(a018*a452);
  a449=(a449+a531);
  a421=(a421+a449);
  a432=(a341*a432);
  a449=(a018*a317);
  a432=(a432+a449);
  a421=(a421-a432);
  a434=(a408*a434);
  a432=arg[6]? arg[6][27] : 0;
  a432=(a019*a432);
  a434=(a434+a432);
  a421=(a421-a434);
  a465=(a409*a465);
  a434=arg[6]? arg[6][32] : 0;
  a434=(a064*a434);
  a465=(a465+a434);
  a421=(a421-a465);
  a421=(a421/a410);
  a406=(a406/a410);
  a465=arg[6]? arg[6][19] : 0;
  a465=(a406*a465);
  a421=(a421-a465);
  if (res[1]!=0) res[1][7]=a421;
  a421=(a304*a437);
  a465=(a022*a452);
  a421=(a421+a465);
  a466=(a466-a421);
  a437=(a341*a437);
  a421=(a022*a317);
  a437=(a437+a421);
  a466=(a466+a437);
  a436=(a015*a436);
  a437=(a057*a430);
  a436=(a436+a437);
  a466=(a466-a436);
  a428=(a015*a428);
  a436=(a166*a430);
  a428=(a428+a436);
  a466=(a466-a428);
  a428=(a304*a430);
  a452=(a015*a452);
  a428=(a428+a452);
  a466=(a466+a428);
  a430=(a341*a430);
  a317=(a015*a317);
  a430=(a430+a317);
  a466=(a466-a430);
  a427=(a411*a427);
  a430=arg[6]? arg[6][28] : 0;
  a430=(a013*a430);
  a427=(a427+a430);
  a466=(a466-a427);
  a462=(a412*a462);
  a427=arg[6]? arg[6][33] : 0;
  a427=(a062*a427);
  a462=(a462+a427);
  a466=(a466-a462);
  a466=(a466/a413);
  a394=(a394/a413);
  a462=arg[6]? arg[6][20] : 0;
  a462=(a394*a462);
  a466=(a466-a462);
  if (res[1]!=0) res[1][8]=a466;
  a466=(a407*a496);
  a458=(a248*a458);
  a466=(a466+a458);
  a466=(a466/a252);
  a414=(a414/a252);
  a458=(a414*a482);
  a466=(a466-a458);
  a496=(a278*a496);
  a150=(a267?a150:0);
  a150=(a150+a524);
  a448=(-a448);
  a448=(a286?a448:0);
  a150=(a150+a448);
  a150=(a150-a424);
  a150=(a248*a150);
  a496=(a496+a150);
  a496=(a250*a496);
  a505=(a288*a505);
  a496=(a496+a505);
  a496=(a496/a252);
  a277=(a277/a252);
  a482=(a277*a482);
  a496=(a496-a482);
  a466=(a466-a496);
  a466=(a466/a415);
  a284=(a284/a415);
  a496=arg[6]? arg[6][58] : 0;
  a496=(a284*a496);
  a466=(a466-a496);
  if (res[1]!=0) res[1][9]=a466;
  a466=arg[6]? arg[6][111] : 0;
  a496=(a000*a466);
  a482=(a005*a496);
  a505=arg[6]? arg[6][108] : 0;
  a505=(a003*a505);
  a150=(a002*a505);
  a482=(a482+a150);
  a150=(a055*a482);
  a424=arg[6]? arg[6][105] : 0;
  a424=(a008*a424);
  a448=arg[4]? arg[4][10] : 0;
  a524=arg[4]? arg[4][14] : 0;
  a458=(a448-a524);
  a462=arg[4]? arg[4][18] : 0;
  a427=(a016*a462);
  a430=arg[6]? arg[6][69] : 0;
  a317=arg[6]? arg[6][88] : 0;
  a428=(a430-a317);
  a452=(a013*a428);
  a427=(a427+a452);
  a427=(a458+a427);
  a452=arg[6]? arg[6][87] : 0;
  a436=(a019*a452);
  a437=arg[4]? arg[4][17] : 0;
  a421=(a018*a437);
  a436=(a436+a421);
  a427=(a427-a436);
  a421=arg[4]? arg[4][13] : 0;
  a465=(a023*a421);
  a434=arg[6]? arg[6][70] : 0;
  a432=(a430-a434);
  a449=(a021*a432);
  a465=(a465+a449);
  a427=(a427-a465);
  a465=(a038*a427);
  a449=arg[6]? arg[6][68] : 0;
  a531=(a025*a449);
  a531=(a028*a531);
  a419=(a032*a531);
  a433=arg[6]? arg[6][106] : 0;
  a433=(a433/a031);
  a540=arg[6]? arg[6][107] : 0;
  a540=(a030*a540);
  a433=(a433-a540);
  a433=(a027*a433);
  a419=(a419-a433);
  a433=(a034*a419);
  a540=(a036*a433);
  a419=(a033*a419);
  a454=(a024*a419);
  a416=(a540-a454);
  a425=(a017*a416);
  a465=(a465+a425);
  a465=(a424+a465);
  a425=arg[4]? arg[4][11] : 0;
  a447=arg[4]? arg[4][15] : 0;
  a525=(a425-a447);
  a460=arg[6]? arg[6][86] : 0;
  a440=(a019*a460);
  a543=(a043*a437);
  a440=(a440+a543);
  a543=(a525+a440);
  a459=arg[4]? arg[4][12] : 0;
  a439=(a023*a459);
  a520=(a046*a432);
  a439=(a439+a520);
  a439=(a543+a439);
  a520=arg[4]? arg[4][16] : 0;
  a516=(a016*a520);
  a515=(a048*a428);
  a516=(a516+a515);
  a439=(a439-a516);
  a516=(a052*a439);
  a515=(a050*a433);
  a429=(a036*a419);
  a530=(a515-a429);
  a538=(a047*a530);
  a516=(a516+a538);
  a465=(a465+a516);
  a465=(a423*a465);
  a465=(a053*a465);
  a465=(a006*a465);
  a150=(a150+a465);
  a465=(a038*a150);
  a416=(a056*a416);
  a465=(a465+a416);
  a416=arg[6]? arg[6][110] : 0;
  a516=(a063*a416);
  a538=arg[5]? arg[5][10] : 0;
  a546=arg[5]? arg[5][14] : 0;
  a553=(a538-a546);
  a547=arg[5]? arg[5][18] : 0;
  a558=(a016*a547);
  a503=(a062*a428);
  a558=(a558+a503);
  a558=(a553+a558);
  a503=(a064*a452);
  a526=arg[5]? arg[5][17] : 0;
  a254=(a018*a526);
  a503=(a503+a254);
  a558=(a558-a503);
  a254=arg[5]? arg[5][13] : 0;
  a435=(a023*a254);
  a528=(a066*a432);
  a435=(a435+a528);
  a558=(a558-a435);
  a558=(a058*a558);
  a516=(a516+a558);
  a465=(a465-a516);
  a516=(a071*a482);
  a558=(a035*a427);
  a435=(a067*a433);
  a454=(a435-a454);
  a528=(a017*a454);
  a558=(a558+a528);
  a558=(a424+a558);
  a528=(a051*a439);
  a515=(a515+a429);
  a518=(a047*a515);
  a528=(a528+a518);
  a558=(a558+a528);
  a558=(a463*a558);
  a558=(a070*a558);
  a558=(a006*a558);
  a516=(a516+a558);
  a558=(a035*a516);
  a454=(a072*a454);
  a558=(a558+a454);
  a465=(a465+a558);
  a558=(a084*a482);
  a454=(a077*a427);
  a528=(a075*a433);
  a518=(a073*a419);
  a512=(a528-a518);
  a441=(a017*a512);
  a454=(a454+a441);
  a454=(a424+a454);
  a441=(a082*a439);
  a451=(a080*a433);
  a197=(a075*a419);
  a506=(a451-a197);
  a453=(a047*a506);
  a441=(a441+a453);
  a454=(a454+a441);
  a454=(a444*a454);
  a454=(a083*a454);
  a454=(a006*a454);
  a558=(a558+a454);
  a454=(a077*a558);
  a512=(a085*a512);
  a454=(a454+a512);
  a465=(a465+a454);
  a454=(a090*a482);
  a512=(a074*a427);
  a441=(a086*a433);
  a518=(a441-a518);
  a453=(a017*a518);
  a512=(a512+a453);
  a512=(a424+a512);
  a453=(a081*a439);
  a451=(a451+a197);
  a230=(a047*a451);
  a453=(a453+a230);
  a512=(a512+a453);
  a512=(a470*a512);
  a512=(a089*a512);
  a512=(a006*a512);
  a454=(a454+a512);
  a512=(a074*a454);
  a518=(a091*a518);
  a512=(a512+a518);
  a465=(a465+a512);
  a512=(a103*a482);
  a518=(a096*a427);
  a453=(a094*a433);
  a230=(a092*a419);
  a417=(a453-a230);
  a160=(a017*a417);
  a518=(a518+a160);
  a518=(a424+a518);
  a160=(a101*a439);
  a182=(a099*a433);
  a513=(a094*a419);
  a065=(a182-a513);
  a510=(a047*a065);
  a160=(a160+a510);
  a518=(a518+a160);
  a518=(a469*a518);
  a518=(a102*a518);
  a518=(a006*a518);
  a512=(a512+a518);
  a518=(a096*a512);
  a417=(a104*a417);
  a518=(a518+a417);
  a465=(a465+a518);
  a518=(a109*a482);
  a417=(a093*a427);
  a160=(a105*a433);
  a230=(a160-a230);
  a510=(a017*a230);
  a417=(a417+a510);
  a417=(a424+a417);
  a510=(a100*a439);
  a182=(a182+a513);
  a217=(a047*a182);
  a510=(a510+a217);
  a417=(a417+a510);
  a417=(a477*a417);
  a417=(a108*a417);
  a417=(a006*a417);
  a518=(a518+a417);
  a417=(a093*a518);
  a230=(a110*a230);
  a417=(a417+a230);
  a465=(a465+a417);
  a417=(a116*a482);
  a230=(a037*a427);
  a510=(a050*a419);
  a540=(a540-a510);
  a217=(a017*a540);
  a230=(a230+a217);
  a230=(a424+a230);
  a217=(a114*a439);
  a507=(a024*a433);
  a210=(a507-a429);
  a514=(a047*a210);
  a217=(a217+a514);
  a230=(a230+a217);
  a230=(a476*a230);
  a230=(a115*a230);
  a230=(a006*a230);
  a417=(a417+a230);
  a230=(a037*a417);
  a540=(a117*a540);
  a230=(a230+a540);
  a465=(a465+a230);
  a230=(a123*a482);
  a540=(a076*a427);
  a217=(a080*a419);
  a528=(a528-a217);
  a514=(a017*a528);
  a540=(a540+a514);
  a540=(a424+a540);
  a514=(a121*a439);
  a203=(a073*a433);
  a511=(a203-a197);
  a198=(a047*a511);
  a514=(a514+a198);
  a540=(a540+a514);
  a540=(a443*a540);
  a540=(a122*a540);
  a540=(a006*a540);
  a230=(a230+a540);
  a540=(a076*a230);
  a528=(a124*a528);
  a540=(a540+a528);
  a465=(a465+a540);
  a540=(a130*a482);
  a528=(a095*a427);
  a514=(a099*a419);
  a453=(a453-a514);
  a198=(a017*a453);
  a528=(a528+a198);
  a528=(a424+a528);
  a198=(a128*a439);
  a508=(a092*a433);
  a190=(a508-a513);
  a502=(a047*a190);
  a198=(a198+a502);
  a528=(a528+a198);
  a528=(a468*a528);
  a528=(a129*a528);
  a528=(a006*a528);
  a540=(a540+a528);
  a528=(a095*a540);
  a453=(a131*a453);
  a528=(a528+a453);
  a465=(a465+a528);
  a528=(a132*a482);
  a453=(a111*a427);
  a435=(a435-a510);
  a510=(a017*a435);
  a453=(a453+a510);
  a453=(a424+a453);
  a510=(a113*a439);
  a507=(a507+a429);
  a429=(a047*a507);
  a510=(a510+a429);
  a453=(a453+a510);
  a453=(a475*a453);
  a453=(a049*a453);
  a453=(a006*a453);
  a528=(a528+a453);
  a453=(a111*a528);
  a435=(a133*a435);
  a453=(a453+a435);
  a465=(a465+a453);
  a453=(a134*a482);
  a435=(a118*a427);
  a441=(a441-a217);
  a217=(a017*a441);
  a435=(a435+a217);
  a435=(a424+a435);
  a217=(a120*a439);
  a203=(a203+a197);
  a197=(a047*a203);
  a217=(a217+a197);
  a435=(a435+a217);
  a435=(a467*a435);
  a435=(a079*a435);
  a435=(a006*a435);
  a453=(a453+a435);
  a435=(a118*a453);
  a441=(a135*a441);
  a435=(a435+a441);
  a465=(a465+a435);
  a435=(a136*a482);
  a441=(a125*a427);
  a160=(a160-a514);
  a514=(a017*a160);
  a441=(a441+a514);
  a441=(a424+a441);
  a514=(a127*a439);
  a508=(a508+a513);
  a513=(a047*a508);
  a514=(a514+a513);
  a441=(a441+a514);
  a441=(a471*a441);
  a441=(a098*a441);
  a441=(a006*a441);
  a435=(a435+a441);
  a441=(a125*a435);
  a160=(a137*a160);
  a441=(a441+a160);
  a465=(a465+a441);
  a441=(a142*a482);
  a427=(a034*a427);
  a160=(a017*a419);
  a427=(a427-a160);
  a160=(a424+a427);
  a439=(a033*a439);
  a514=(a047*a433);
  a439=(a439+a514);
  a160=(a160-a439);
  a160=(a478*a160);
  a160=(a141*a160);
  a514=(a006*a160);
  a441=(a441+a514);
  a441=(a034*a441);
  a514=(a143*a419);
  a441=(a441-a514);
  a465=(a465+a441);
  a466=(a144*a466);
  a441=(a005*a466);
  a505=(a001*a505);
  a441=(a441+a505);
  a505=(a140*a441);
  a424=(a424+a439);
  a424=(a424-a427);
  a424=(a486*a424);
  a424=(a138*a424);
  a427=(a145*a424);
  a505=(a505+a427);
  a505=(a034*a505);
  a419=(a146*a419);
  a505=(a505-a419);
  a465=(a465+a505);
  a496=(a148*a496);
  a505=arg[6]? arg[6][102] : 0;
  a505=(a004*a505);
  a419=(a002*a505);
  a496=(a496+a419);
  a419=(a164*a496);
  a427=arg[6]? arg[6][99] : 0;
  a427=(a008*a427);
  a439=(a021*a434);
  a514=(a022*a421);
  a439=(a439+a514);
  a439=(a458+a439);
  a514=(a013*a317);
  a513=(a015*a462);
  a514=(a514+a513);
  a439=(a439-a514);
  a439=(a439-a436);
  a514=(a159*a439);
  a531=(a154*a531);
  a513=arg[6]? arg[6][100] : 0;
  a513=(a513/a153);
  a217=arg[6]? arg[6][101] : 0;
  a217=(a152*a217);
  a513=(a513-a217);
  a513=(a027*a513);
  a531=(a531-a513);
  a513=(a156*a531);
  a217=(a036*a513);
  a531=(a155*a531);
  a197=(a024*a531);
  a510=(a217-a197);
  a429=(a151*a510);
  a514=(a514+a429);
  a514=(a427+a514);
  a429=(a048*a317);
  a198=(a015*a520);
  a429=(a429+a198);
  a525=(a525+a429);
  a525=(a525+a440);
  a440=(a046*a434);
  a429=(a022*a459);
  a440=(a440+a429);
  a525=(a525-a440);
  a440=(a162*a525);
  a429=(a050*a513);
  a198=(a036*a531);
  a502=(a429-a198);
  a183=(a042*a502);
  a440=(a440+a183);
  a514=(a514+a440);
  a514=(a420*a514);
  a514=(a163*a514);
  a514=(a149*a514);
  a419=(a419+a514);
  a514=(a159*a419);
  a510=(a165*a510);
  a514=(a514+a510);
  a510=arg[6]? arg[6][104] : 0;
  a440=(a061*a510);
  a183=(a066*a434);
  a504=(a022*a254);
  a183=(a183+a504);
  a553=(a553+a183);
  a183=(a062*a317);
  a504=(a015*a547);
  a183=(a183+a504);
  a553=(a553-a183);
  a553=(a553-a503);
  a553=(a167*a553);
  a440=(a440+a553);
  a514=(a514-a440);
  a440=(a170*a496);
  a553=(a157*a439);
  a503=(a067*a513);
  a197=(a503-a197);
  a183=(a151*a197);
  a553=(a553+a183);
  a553=(a427+a553);
  a183=(a161*a525);
  a429=(a429+a198);
  a504=(a042*a429);
  a183=(a183+a504);
  a553=(a553+a183);
  a553=(a461*a553);
  a553=(a169*a553);
  a553=(a149*a553);
  a440=(a440+a553);
  a553=(a157*a440);
  a197=(a171*a197);
  a553=(a553+a197);
  a514=(a514+a553);
  a553=(a180*a496);
  a197=(a174*a439);
  a183=(a075*a513);
  a504=(a073*a531);
  a175=(a183-a504);
  a495=(a151*a175);
  a197=(a197+a495);
  a197=(a427+a197);
  a495=(a178*a525);
  a168=(a080*a513);
  a497=(a075*a531);
  a450=(a168-a497);
  a473=(a042*a450);
  a495=(a495+a473);
  a197=(a197+a495);
  a197=(a480*a197);
  a197=(a179*a197);
  a197=(a149*a197);
  a553=(a553+a197);
  a197=(a174*a553);
  a175=(a181*a175);
  a197=(a197+a175);
  a514=(a514+a197);
  a197=(a185*a496);
  a175=(a172*a439);
  a495=(a086*a513);
  a504=(a495-a504);
  a473=(a151*a504);
  a175=(a175+a473);
  a175=(a427+a175);
  a473=(a177*a525);
  a168=(a168+a497);
  a483=(a042*a168);
  a473=(a473+a483);
  a175=(a175+a473);
  a175=(a493*a175);
  a175=(a184*a175);
  a175=(a149*a175);
  a197=(a197+a175);
  a175=(a172*a197);
  a504=(a186*a504);
  a175=(a175+a504);
  a514=(a514+a175);
  a175=(a195*a496);
  a504=(a189*a439);
  a473=(a094*a513);
  a483=(a092*a531);
  a519=(a473-a483);
  a147=(a151*a519);
  a504=(a504+a147);
  a504=(a427+a504);
  a147=(a193*a525);
  a457=(a099*a513);
  a106=(a094*a531);
  a442=(a457-a106);
  a139=(a042*a442);
  a147=(a147+a139);
  a504=(a504+a147);
  a504=(a492*a504);
  a504=(a194*a504);
  a504=(a149*a504);
  a175=(a175+a504);
  a504=(a189*a175);
  a519=(a196*a519);
  a504=(a504+a519);
  a514=(a514+a504);
  a504=(a200*a496);
  a519=(a187*a439);
  a147=(a105*a513);
  a483=(a147-a483);
  a139=(a151*a483);
  a519=(a519+a139);
  a519=(a427+a519);
  a139=(a192*a525);
  a457=(a457+a106);
  a418=(a042*a457);
  a139=(a139+a418);
  a519=(a519+a139);
  a519=(a500*a519);
  a519=(a199*a519);
  a519=(a149*a519);
  a504=(a504+a519);
  a519=(a187*a504);
  a483=(a201*a483);
  a519=(a519+a483);
  a514=(a514+a519);
  a519=(a207*a496);
  a483=(a158*a439);
  a139=(a050*a531);
  a217=(a217-a139);
  a418=(a151*a217);
  a483=(a483+a418);
  a483=(a427+a483);
  a418=(a205*a525);
  a039=(a024*a513);
  a087=(a039-a198);
  a490=(a042*a087);
  a418=(a418+a490);
  a483=(a483+a418);
  a483=(a499*a483);
  a483=(a206*a483);
  a483=(a149*a483);
  a519=(a519+a483);
  a483=(a158*a519);
  a217=(a208*a217);
  a483=(a483+a217);
  a514=(a514+a483);
  a483=(a214*a496);
  a217=(a173*a439);
  a418=(a080*a531);
  a183=(a183-a418);
  a490=(a151*a183);
  a217=(a217+a490);
  a217=(a427+a217);
  a490=(a212*a525);
  a068=(a073*a513);
  a487=(a068-a497);
  a126=(a042*a487);
  a490=(a490+a126);
  a217=(a217+a490);
  a217=(a009*a217);
  a217=(a213*a217);
  a217=(a149*a217);
  a483=(a483+a217);
  a217=(a173*a483);
  a183=(a215*a183);
  a217=(a217+a183);
  a514=(a514+a217);
  a217=(a221*a496);
  a183=(a188*a439);
  a490=(a099*a531);
  a473=(a473-a490);
  a126=(a151*a473);
  a183=(a183+a126);
  a183=(a427+a183);
  a126=(a219*a525);
  a484=(a092*a513);
  a119=(a484-a106);
  a491=(a042*a119);
  a126=(a126+a491);
  a183=(a183+a126);
  a183=(a489*a183);
  a183=(a220*a183);
  a183=(a149*a183);
  a217=(a217+a183);
  a183=(a188*a217);
  a473=(a222*a473);
  a183=(a183+a473);
  a514=(a514+a183);
  a183=(a223*a496);
  a473=(a202*a439);
  a503=(a503-a139);
  a139=(a151*a503);
  a473=(a473+a139);
  a473=(a427+a473);
  a139=(a204*a525);
  a039=(a039+a198);
  a198=(a042*a039);
  a139=(a139+a198);
  a473=(a473+a139);
  a473=(a498*a473);
  a473=(a044*a473);
  a473=(a149*a473);
  a183=(a183+a473);
  a473=(a202*a183);
  a503=(a224*a503);
  a473=(a473+a503);
  a514=(a514+a473);
  a473=(a225*a496);
  a503=(a209*a439);
  a495=(a495-a418);
  a418=(a151*a495);
  a503=(a503+a418);
  a503=(a427+a503);
  a418=(a211*a525);
  a068=(a068+a497);
  a497=(a042*a068);
  a418=(a418+a497);
  a503=(a503+a418);
  a503=(a464*a503);
  a503=(a176*a503);
  a503=(a149*a503);
  a473=(a473+a503);
  a503=(a209*a473);
  a495=(a226*a495);
  a503=(a503+a495);
  a514=(a514+a503);
  a503=(a227*a496);
  a495=(a216*a439);
  a147=(a147-a490);
  a490=(a151*a147);
  a495=(a495+a490);
  a495=(a427+a495);
  a490=(a218*a525);
  a484=(a484+a106);
  a106=(a042*a484);
  a490=(a490+a106);
  a495=(a495+a490);
  a495=(a494*a495);
  a495=(a191*a495);
  a495=(a149*a495);
  a503=(a503+a495);
  a495=(a216*a503);
  a147=(a228*a147);
  a495=(a495+a147);
  a514=(a514+a495);
  a495=(a233*a496);
  a439=(a156*a439);
  a147=(a151*a531);
  a439=(a439-a147);
  a147=(a427+a439);
  a525=(a155*a525);
  a490=(a042*a513);
  a525=(a525+a490);
  a147=(a147-a525);
  a147=(a501*a147);
  a147=(a232*a147);
  a490=(a149*a147);
  a495=(a495+a490);
  a495=(a156*a495);
  a490=(a234*a531);
  a495=(a495-a490);
  a514=(a514+a495);
  a466=(a148*a466);
  a505=(a001*a505);
  a466=(a466+a505);
  a505=(a231*a466);
  a427=(a427+a525);
  a427=(a427-a439);
  a427=(a229*a427);
  a427=(a054*a427);
  a439=(a235*a427);
  a505=(a505+a439);
  a505=(a156*a505);
  a531=(a236*a531);
  a505=(a505-a531);
  a514=(a514+a505);
  a505=(a465+a514);
  a531=arg[6]? arg[6][65] : 0;
  a439=(a239*a531);
  a525=(a350*a449);
  a525=(a238*a525);
  a439=(a439+a525);
  a525=(a242*a439);
  a495=(a241*a462);
  a490=(a434-a317);
  a106=(a013*a490);
  a495=(a495+a106);
  a458=(a458+a495);
  a495=(a458-a436);
  a106=arg[6]? arg[6][72] : 0;
  a418=(a245*a106);
  a497=arg[6]? arg[6][73] : 0;
  a139=(a028*a449);
  a497=(a497+a139);
  a139=(a244*a497);
  a139=(a243*a139);
  a418=(a418+a139);
  a495=(a495+a418);
  a495=(a240*a495);
  a525=(a525+a495);
  a505=(a505+a525);
  a525=arg[6]? arg[6][119] : 0;
  a495=(a273*a525);
  a139=arg[5]? arg[5][19] : 0;
  a139=(a248*a139);
  a198=arg[6]? arg[6][113] : 0;
  a126=(a269*a198);
  a139=(a139+a126);
  a139=(a250*a139);
  a126=arg[6]? arg[6][115] : 0;
  a491=(a270*a126);
  a139=(a139+a491);
  a139=(a139/a252);
  a491=arg[6]? arg[6][112] : 0;
  a112=(a271*a491);
  a139=(a139-a112);
  a112=(a257*a254);
  a488=arg[6]? arg[6][71] : 0;
  a107=(a430+a488);
  a107=(a107-a434);
  a485=(a066*a107);
  a112=(a112+a485);
  a538=(a538-a112);
  a538=(a259*a538);
  a112=arg[6]? arg[6][114] : 0;
  a485=(a258*a112);
  a097=(a059*a485);
  a538=(a538+a097);
  a097=(a139+a538);
  a479=arg[5]? arg[5][11] : 0;
  a088=arg[5]? arg[5][12] : 0;
  a481=(a257*a088);
  a078=(a275*a107);
  a481=(a481+a078);
  a481=(a479+a481);
  a481=(a258*a481);
  a112=(a259*a112);
  a078=(a276*a112);
  a481=(a481-a078);
  a097=(a097-a481);
  a097=(a268*a097);
  a495=(a495+a097);
  a097=(-a495);
  a097=(a267?a097:0);
  a078=arg[4]? arg[4][19] : 0;
  a078=(a248*a078);
  a472=(a247*a198);
  a078=(a078+a472);
  a078=(a250*a078);
  a472=(a249*a126);
  a078=(a078+a472);
  a078=(a078/a252);
  a472=(a251*a491);
  a078=(a078-a472);
  a472=arg[6]? arg[6][124] : 0;
  a069=(a078-a472);
  a474=arg[6]? arg[6][120] : 0;
  a069=(a069-a474);
  a421=(a257*a421);
  a455=(a021*a107);
  a421=(a421+a455);
  a448=(a448-a421);
  a448=(a259*a448);
  a421=(a010*a485);
  a448=(a448+a421);
  a069=(a069+a448);
  a421=arg[6]? arg[6][125] : 0;
  a421=(a264*a421);
  a455=arg[6]? arg[6][126] : 0;
  a456=(a026*a491);
  a445=(a252*a449);
  a456=(a456+a445);
  a456=(a028*a456);
  a455=(a455+a456);
  a455=(a262*a455);
  a455=(a261*a455);
  a421=(a421+a455);
  a069=(a069-a421);
  a459=(a257*a459);
  a107=(a046*a107);
  a459=(a459+a107);
  a425=(a425+a459);
  a425=(a258*a425);
  a459=(a040*a112);
  a425=(a425-a459);
  a069=(a069-a425);
  a069=(a522*a069);
  a069=(a282*a069);
  a459=arg[6]? arg[6][117] : 0;
  a459=(a281?a459:0);
  a107=arg[6]? arg[6][116] : 0;
  a107=(a280?a107:0);
  a459=(a459+a107);
  a107=(a266*a459);
  a069=(a069+a107);
  a097=(a097-a069);
  a107=(a259*a097);
  a421=(a279*a485);
  a107=(a107+a421);
  a525=(a272*a525);
  a538=(a538-a139);
  a538=(a538+a481);
  a538=(a268*a538);
  a525=(a525+a538);
  a538=(a286?a525:0);
  a472=(a472+a474);
  a472=(a472+a078);
  a448=(a448-a472);
  a448=(a448+a425);
  a425=arg[6]? arg[6][127] : 0;
  a425=(a263*a425);
  a472=arg[6]? arg[6][128] : 0;
  a472=(a472+a456);
  a472=(a253*a472);
  a472=(a265*a472);
  a425=(a425+a472);
  a448=(a448-a425);
  a448=(a521*a448);
  a448=(a282*a448);
  a459=(a255*a459);
  a448=(a448+a459);
  a538=(a538+a448);
  a459=(a259*a538);
  a485=(a287*a485);
  a459=(a459+a485);
  a107=(a107-a459);
  a505=(a505+a107);
  a458=(a458+a418);
  a458=(a458-a436);
  a436=(a020*a458);
  a418=arg[6]? arg[6][80] : 0;
  a459=(a012*a418);
  a436=(a436+a459);
  a459=(a297*a436);
  a485=arg[6]? arg[6][74] : 0;
  a425=(a446*a485);
  a472=(a296*a425);
  a456=(a007*a458);
  a106=(a244*a106);
  a497=(a245*a497);
  a497=(a243*a497);
  a106=(a106-a497);
  a497=(a543+a106);
  a078=(a241*a520);
  a490=(a048*a490);
  a078=(a078+a490);
  a497=(a497-a078);
  a490=(a260*a497);
  a456=(a456+a490);
  a490=(a291*a456);
  a472=(a472+a490);
  a472=(a472/a422);
  a490=(a472-a485);
  a490=(a517*a490);
  a474=(a246*a490);
  a459=(a459+a474);
  a459=(a459/a295);
  a474=(a298*a472);
  a459=(a459-a474);
  a474=(a020*a497);
  a418=(a293*a418);
  a474=(a474+a418);
  a418=(a300*a474);
  a481=arg[6]? arg[6][81] : 0;
  a139=(a299*a481);
  a418=(a418+a139);
  a418=(a297*a418);
  a139=(a301*a490);
  a418=(a418+a139);
  a418=(a303*a418);
  a418=(a418/a295);
  a139=(a302*a472);
  a418=(a418-a139);
  a459=(a459+a418);
  a505=(a505-a459);
  a418=arg[6]? arg[6][75] : 0;
  a418=(a283*a418);
  a418=(a306*a418);
  a139=arg[6]? arg[6][76] : 0;
  a139=(a305*a139);
  a418=(a418+a139);
  a418=(a309*a418);
  a139=arg[6]? arg[6][77] : 0;
  a139=(a308*a139);
  a139=(a307*a139);
  a418=(a418+a139);
  a418=(a418/a311);
  a139=arg[6]? arg[6][79] : 0;
  a421=(a310*a139);
  a418=(a418-a421);
  a421=(a509*a418);
  a421=(a336*a421);
  a139=(a139/a289);
  a455=(a314*a485);
  a139=(a139-a455);
  a139=(a532*a139);
  a139=(a139/a320);
  a456=(a456/a290);
  a425=(a534*a425);
  a456=(a456-a425);
  a425=(a316*a456);
  a425=(a425/a319);
  a456=(a536*a456);
  a455=(a535*a456);
  a425=(a425-a455);
  a455=(a533*a425);
  a139=(a139+a455);
  a455=(a139/a029);
  a445=(a425/a321);
  a552=(a537*a445);
  a455=(a455+a552);
  a455=(a335*a455);
  a425=(a324*a425);
  a552=(a323*a445);
  a552=(a539*a552);
  a438=(a318*a552);
  a425=(a425+a438);
  a438=(a541*a425);
  a431=(a425+a438);
  a438=(a325*a438);
  a551=(a326*a425);
  a438=(a438+a551);
  a431=(a431+a438);
  a438=(a325*a438);
  a551=(a328*a425);
  a438=(a438+a551);
  a431=(a431+a438);
  a438=(a325*a438);
  a551=(a329*a425);
  a438=(a438+a551);
  a431=(a431+a438);
  a438=(a325*a438);
  a551=(a330*a425);
  a438=(a438+a551);
  a551=(a431+a438);
  a438=(a325*a438);
  a548=(a331*a425);
  a438=(a438+a548);
  a551=(a551+a438);
  a438=(a325*a438);
  a548=(a333*a425);
  a438=(a438+a548);
  a548=(a551+a438);
  a438=(a325*a438);
  a425=(a334*a425);
  a438=(a438+a425);
  a548=(a548+a438);
  a548=(a312*a548);
  a548=(a322*a548);
  a455=(a455+a548);
  a455=(a313*a455);
  a421=(a421+a455);
  a455=(a340*a421);
  a458=(a338*a458);
  a456=(a456/a339);
  a456=(a545*a456);
  a548=(a012*a456);
  a458=(a458-a548);
  a458=(a458/a289);
  a548=(a542*a485);
  a458=(a458-a548);
  a548=(a337*a458);
  a455=(a455+a548);
  a418=(a527*a418);
  a548=(a332*a418);
  a438=(a344*a139);
  a425=(a552/a029);
  a557=(a549*a445);
  a425=(a425+a557);
  a425=(a315*a425);
  a438=(a438+a425);
  a438=(a342*a438);
  a551=(a312*a551);
  a551=(a345*a551);
  a438=(a438+a551);
  a438=(a343*a438);
  a548=(a548+a438);
  a438=(a348*a548);
  a551=arg[6]? arg[6][78] : 0;
  a551=(2.*a551);
  a425=(a347*a551);
  a557=(a346*a425);
  a438=(a438-a557);
  a557=(a357*a438);
  a426=(2.*a449);
  a426=(a028*a426);
  a426=(2.*a426);
  a523=(a351*a426);
  a560=(a355*a523);
  a497=(a338*a497);
  a561=(a293*a456);
  a497=(a497-a561);
  a497=(a497/a289);
  a485=(a555*a485);
  a497=(a497-a485);
  a485=(a554*a497);
  a561=(a556*a458);
  a485=(a485-a561);
  a561=(a353*a485);
  a562=(a354*a497);
  a561=(a561+a562);
  a562=(a340*a497);
  a563=(a353*a458);
  a562=(a562+a563);
  a562=(2.*a562);
  a563=(a340*a562);
  a564=(a356*a458);
  a563=(a563+a564);
  a561=(a561-a563);
  a563=(a352*a561);
  a560=(a560+a563);
  a485=(a340*a485);
  a563=(a354*a458);
  a485=(a485+a563);
  a562=(a353*a562);
  a563=(a356*a497);
  a562=(a562+a563);
  a485=(a485+a562);
  a562=(a351*a485);
  a426=(a352*a426);
  a563=(a358*a426);
  a562=(a562-a563);
  a560=(a560-a562);
  a562=(a349*a560);
  a557=(a557+a562);
  a455=(a455+a557);
  a548=(a347*a548);
  a551=(a348*a551);
  a557=(a346*a551);
  a548=(a548+a557);
  a557=(a360*a548);
  a562=(a351*a561);
  a563=(a355*a426);
  a562=(a562-a563);
  a563=(a358*a523);
  a564=(a352*a485);
  a563=(a563+a564);
  a562=(a562+a563);
  a563=(a359*a562);
  a557=(a557+a563);
  a455=(a455-a557);
  a418=(a327*a418);
  a139=(a361*a139);
  a552=(a550*a552);
  a552=(a552/a029);
  a445=(a559*a445);
  a552=(a552+a445);
  a552=(a315*a552);
  a139=(a139+a552);
  a139=(a363*a139);
  a431=(a312*a431);
  a431=(a362*a431);
  a139=(a139+a431);
  a139=(a343*a139);
  a418=(a418+a139);
  a139=(a348*a418);
  a425=(a364*a425);
  a139=(a139-a425);
  a425=(a369*a139);
  a431=(a367*a523);
  a552=(a353*a561);
  a445=(a355*a497);
  a552=(a552+a445);
  a445=(a340*a485);
  a557=(a358*a458);
  a445=(a445+a557);
  a552=(a552-a445);
  a445=(a353*a552);
  a557=(a366*a497);
  a445=(a445+a557);
  a561=(a340*a561);
  a557=(a355*a458);
  a561=(a561+a557);
  a485=(a353*a485);
  a557=(a358*a497);
  a485=(a485+a557);
  a561=(a561+a485);
  a485=(a340*a561);
  a557=(a368*a458);
  a485=(a485+a557);
  a445=(a445-a485);
  a485=(a352*a445);
  a431=(a431+a485);
  a552=(a340*a552);
  a458=(a366*a458);
  a552=(a552+a458);
  a561=(a353*a561);
  a458=(a368*a497);
  a561=(a561+a458);
  a552=(a552+a561);
  a561=(a351*a552);
  a458=(a370*a426);
  a561=(a561-a458);
  a431=(a431-a561);
  a561=(a365*a431);
  a425=(a425+a561);
  a455=(a455-a425);
  a418=(a347*a418);
  a551=(a364*a551);
  a418=(a418+a551);
  a551=(a372*a418);
  a445=(a351*a445);
  a426=(a367*a426);
  a445=(a445-a426);
  a523=(a370*a523);
  a552=(a352*a552);
  a523=(a523+a552);
  a445=(a445+a523);
  a523=(a371*a445);
  a551=(a551+a523);
  a455=(a455+a551);
  a455=(a455/a338);
  a551=(a544*a456);
  a455=(a455+a551);
  a505=(a505+a455);
  a505=(a505/a238);
  a551=(a237*a531);
  a505=(a505-a551);
  if (res[1]!=0) res[1][10]=a505;
  a150=(a052*a150);
  a530=(a056*a530);
  a150=(a150+a530);
  a416=(a376*a416);
  a530=arg[5]? arg[5][15] : 0;
  a479=(a479-a530);
  a505=(a064*a460);
  a551=(a043*a526);
  a505=(a505+a551);
  a551=(a479+a505);
  a523=(a023*a088);
  a432=(a275*a432);
  a523=(a523+a432);
  a551=(a551+a523);
  a523=arg[5]? arg[5][16] : 0;
  a432=(a016*a523);
  a428=(a377*a428);
  a432=(a432+a428);
  a551=(a551-a432);
  a551=(a058*a551);
  a416=(a416+a551);
  a150=(a150-a416);
  a516=(a051*a516);
  a515=(a072*a515);
  a516=(a516+a515);
  a150=(a150+a516);
  a558=(a082*a558);
  a506=(a085*a506);
  a558=(a558+a506);
  a150=(a150+a558);
  a454=(a081*a454);
  a451=(a091*a451);
  a454=(a454+a451);
  a150=(a150+a454);
  a512=(a101*a512);
  a065=(a104*a065);
  a512=(a512+a065);
  a150=(a150+a512);
  a518=(a100*a518);
  a182=(a110*a182);
  a518=(a518+a182);
  a150=(a150+a518);
  a417=(a114*a417);
  a210=(a117*a210);
  a417=(a417+a210);
  a150=(a150+a417);
  a230=(a121*a230);
  a511=(a124*a511);
  a230=(a230+a511);
  a150=(a150+a230);
  a540=(a128*a540);
  a190=(a131*a190);
  a540=(a540+a190);
  a150=(a150+a540);
  a528=(a113*a528);
  a507=(a133*a507);
  a528=(a528+a507);
  a150=(a150+a528);
  a453=(a120*a453);
  a203=(a135*a203);
  a453=(a453+a203);
  a150=(a150+a453);
  a435=(a127*a435);
  a508=(a137*a508);
  a435=(a435+a508);
  a150=(a150+a435);
  a482=(a140*a482);
  a424=(a006*a424);
  a482=(a482+a424);
  a482=(a033*a482);
  a424=(a378*a433);
  a482=(a482+a424);
  a150=(a150+a482);
  a441=(a142*a441);
  a160=(a145*a160);
  a441=(a441+a160);
  a441=(a033*a441);
  a433=(a379*a433);
  a441=(a441+a433);
  a150=(a150+a441);
  a419=(a162*a419);
  a502=(a165*a502);
  a419=(a419+a502);
  a510=(a274*a510);
  a502=(a377*a317);
  a441=(a015*a523);
  a502=(a502+a441);
  a479=(a479+a502);
  a479=(a479+a505);
  a505=(a275*a434);
  a502=(a022*a088);
  a505=(a505+a502);
  a479=(a479-a505);
  a479=(a167*a479);
  a510=(a510+a479);
  a419=(a419-a510);
  a440=(a161*a440);
  a429=(a171*a429);
  a440=(a440+a429);
  a419=(a419+a440);
  a553=(a178*a553);
  a450=(a181*a450);
  a553=(a553+a450);
  a419=(a419+a553);
  a197=(a177*a197);
  a168=(a186*a168);
  a197=(a197+a168);
  a419=(a419+a197);
  a175=(a193*a175);
  a442=(a196*a442);
  a175=(a175+a442);
  a419=(a419+a175);
  a504=(a192*a504);
  a457=(a201*a457);
  a504=(a504+a457);
  a419=(a419+a504);
  a519=(a205*a519);
  a087=(a208*a087);
  a519=(a519+a087);
  a419=(a419+a519);
  a483=(a212*a483);
  a487=(a215*a487);
  a483=(a483+a487);
  a419=(a419+a483);
  a217=(a219*a217);
  a119=(a222*a119);
  a217=(a217+a119);
  a419=(a419+a217);
  a183=(a204*a183);
  a039=(a224*a039);
  a183=(a183+a039);
  a419=(a419+a183);
  a473=(a211*a473);
  a068=(a226*a068);
  a473=(a473+a068);
  a419=(a419+a473);
  a503=(a218*a503);
  a484=(a228*a484);
  a503=(a503+a484);
  a419=(a419+a503);
  a496=(a231*a496);
  a427=(a149*a427);
  a496=(a496+a427);
  a496=(a155*a496);
  a427=(a375*a513);
  a496=(a496+a427);
  a419=(a419+a496);
  a466=(a233*a466);
  a147=(a235*a147);
  a466=(a466+a147);
  a466=(a155*a466);
  a513=(a381*a513);
  a466=(a466+a513);
  a419=(a419+a466);
  a466=(a150+a419);
  a439=(a045*a439);
  a543=(a543-a078);
  a543=(a543+a106);
  a543=(a240*a543);
  a439=(a439+a543);
  a466=(a466+a439);
  a538=(a258*a538);
  a439=(a287*a112);
  a538=(a538-a439);
  a097=(a258*a097);
  a112=(a279*a112);
  a097=(a097-a112);
  a538=(a538+a097);
  a466=(a466-a538);
  a436=(a300*a436);
  a481=(a246*a481);
  a436=(a436+a481);
  a436=(a297*a436);
  a481=(a294*a490);
  a436=(a436+a481);
  a436=(a303*a436);
  a436=(a436/a295);
  a481=(a383*a472);
  a436=(a436-a481);
  a474=(a297*a474);
  a490=(a299*a490);
  a474=(a474+a490);
  a474=(a474/a295);
  a472=(a384*a472);
  a474=(a474-a472);
  a436=(a436-a474);
  a466=(a466+a436);
  a421=(a353*a421);
  a497=(a337*a497);
  a421=(a421+a497);
  a438=(a360*a438);
  a562=(a349*a562);
  a438=(a438+a562);
  a421=(a421+a438);
  a548=(a357*a548);
  a560=(a359*a560);
  a548=(a548+a560);
  a421=(a421+a548);
  a139=(a372*a139);
  a445=(a365*a445);
  a139=(a139+a445);
  a421=(a421+a139);
  a418=(a369*a418);
  a431=(a371*a431);
  a418=(a418+a431);
  a421=(a421+a418);
  a421=(a421/a338);
  a456=(a529*a456);
  a421=(a421+a456);
  a466=(a466+a421);
  a456=arg[6]? arg[6][129] : 0;
  a418=(a238*a456);
  a431=(a387*a531);
  a418=(a418+a431);
  a466=(a466-a418);
  a466=(a466/a238);
  a531=(a382*a531);
  a466=(a466-a531);
  if (res[1]!=0) res[1][11]=a466;
  a466=(a014*a150);
  a531=(a373*a430);
  a466=(a466+a531);
  a531=(a292*a430);
  a418=(a014*a538);
  a531=(a531+a418);
  a531=(a466-a531);
  a418=(a256*a538);
  a431=(a292*a488);
  a418=(a418+a431);
  a531=(a531-a418);
  a418=(a022*a150);
  a431=(a373*a434);
  a418=(a418+a431);
  a531=(a531-a418);
  a418=(a022*a419);
  a431=(a380*a434);
  a418=(a418+a431);
  a531=(a531-a418);
  a538=(a022*a538);
  a418=(a292*a434);
  a538=(a538+a418);
  a531=(a531+a538);
  a538=arg[6]? arg[6][66] : 0;
  a418=(a026*a538);
  a431=(a390*a449);
  a418=(a418+a431);
  a418=(a066*a418);
  a254=(a391*a254);
  a418=(a418+a254);
  a531=(a531+a418);
  a531=(a531/a392);
  a418=arg[6]? arg[6][67] : 0;
  a254=(a389*a418);
  a531=(a531-a254);
  if (res[1]!=0) res[1][12]=a531;
  a531=(a022*a465);
  a254=(a057*a434);
  a531=(a531+a254);
  a254=(a022*a514);
  a431=(a166*a434);
  a254=(a254+a431);
  a531=(a531+a254);
  a254=(a022*a107);
  a431=(a285*a434);
  a254=(a254+a431);
  a531=(a531+a254);
  a254=(a014*a465);
  a431=(a057*a430);
  a254=(a254+a431);
  a531=(a531-a254);
  a430=(a285*a430);
  a431=(a014*a107);
  a430=(a430+a431);
  a531=(a531-a430);
  a107=(a256*a107);
  a488=(a285*a488);
  a107=(a107+a488);
  a531=(a531-a107);
  a538=(a275*a538);
  a088=(a390*a088);
  a538=(a538+a088);
  a538=(a026*a538);
  a449=(a395*a449);
  a538=(a538+a449);
  a531=(a531-a538);
  a531=(a531/a392);
  a418=(a393*a418);
  a531=(a531-a418);
  if (res[1]!=0) res[1][13]=a531;
  a546=(a396*a546);
  a531=arg[6]? arg[6][94] : 0;
  a531=(a060*a531);
  a546=(a546+a531);
  a524=(a398*a524);
  a531=arg[6]? arg[6][89] : 0;
  a531=(a011*a531);
  a524=(a524+a531);
  a531=(a514+a465);
  a531=(a531-a459);
  a531=(a455+a531);
  a524=(a524+a531);
  a546=(a546+a524);
  a546=(a546/a399);
  a524=arg[6]? arg[6][82] : 0;
  a531=(a397*a524);
  a546=(a546-a531);
  a546=(-a546);
  if (res[1]!=0) res[1][14]=a546;
  a530=(a400*a530);
  a546=arg[6]? arg[6][95] : 0;
  a546=(a374*a546);
  a530=(a530+a546);
  a447=(a402*a447);
  a546=arg[6]? arg[6][90] : 0;
  a546=(a041*a546);
  a447=(a447+a546);
  a456=(a399*a456);
  a546=(a387*a524);
  a456=(a456+a546);
  a546=(a419+a150);
  a546=(a436+a546);
  a546=(a421+a546);
  a456=(a456+a546);
  a447=(a447+a456);
  a530=(a530+a447);
  a530=(a530/a399);
  a524=(a401*a524);
  a530=(a530-a524);
  a530=(-a530);
  if (res[1]!=0) res[1][15]=a530;
  a530=(a015*a150);
  a524=(a373*a317);
  a530=(a530+a524);
  a524=(a015*a419);
  a447=(a380*a317);
  a524=(a524+a447);
  a530=(a530+a524);
  a524=(a385*a317);
  a447=(a015*a436);
  a524=(a524+a447);
  a530=(a530+a524);
  a524=(a386*a317);
  a447=(a015*a421);
  a524=(a524+a447);
  a530=(a530+a524);
  a530=(a530-a466);
  a520=(a388*a520);
  a466=arg[6]? arg[6][91] : 0;
  a466=(a048*a466);
  a520=(a520+a466);
  a530=(a530-a520);
  a523=(a404*a523);
  a520=arg[6]? arg[6][96] : 0;
  a520=(a377*a520);
  a523=(a523+a520);
  a530=(a530-a523);
  a523=(a385*a434);
  a520=(a022*a436);
  a523=(a523+a520);
  a530=(a530-a523);
  a523=(a386*a434);
  a520=(a022*a421);
  a523=(a523+a520);
  a530=(a530-a523);
  a530=(a530/a405);
  a523=arg[6]? arg[6][83] : 0;
  a523=(a403*a523);
  a530=(a530-a523);
  if (res[1]!=0) res[1][16]=a530;
  a150=(a043*a150);
  a530=(a373*a460);
  a150=(a150+a530);
  a530=arg[6]? arg[6][121] : 0;
  a150=(a150-a530);
  a419=(a043*a419);
  a523=(a380*a460);
  a419=(a419+a523);
  a150=(a150+a419);
  a419=(a385*a460);
  a436=(a043*a436);
  a419=(a419+a436);
  a150=(a150+a419);
  a460=(a386*a460);
  a421=(a043*a421);
  a460=(a460+a421);
  a150=(a150+a460);
  a460=(a018*a465);
  a421=(a057*a452);
  a460=(a460+a421);
  a150=(a150-a460);
  a460=(a018*a514);
  a421=(a166*a452);
  a460=(a460+a421);
  a150=(a150-a460);
  a460=(a304*a452);
  a421=(a018*a459);
  a460=(a460+a421);
  a150=(a150+a460);
  a452=(a341*a452);
  a460=(a018*a455);
  a452=(a452+a460);
  a150=(a150-a452);
  a437=(a408*a437);
  a452=arg[6]? arg[6][92] : 0;
  a452=(a019*a452);
  a437=(a437+a452);
  a150=(a150-a437);
  a526=(a409*a526);
  a437=arg[6]? arg[6][97] : 0;
  a437=(a064*a437);
  a526=(a526+a437);
  a150=(a150-a526);
  a150=(a150/a410);
  a526=arg[6]? arg[6][84] : 0;
  a526=(a406*a526);
  a150=(a150-a526);
  if (res[1]!=0) res[1][17]=a150;
  a150=(a304*a434);
  a526=(a022*a459);
  a150=(a150+a526);
  a254=(a254-a150);
  a434=(a341*a434);
  a150=(a022*a455);
  a434=(a434+a150);
  a254=(a254+a434);
  a465=(a015*a465);
  a434=(a057*a317);
  a465=(a465+a434);
  a254=(a254-a465);
  a514=(a015*a514);
  a465=(a166*a317);
  a514=(a514+a465);
  a254=(a254-a514);
  a514=(a304*a317);
  a459=(a015*a459);
  a514=(a514+a459);
  a254=(a254+a514);
  a317=(a341*a317);
  a455=(a015*a455);
  a317=(a317+a455);
  a254=(a254-a317);
  a462=(a411*a462);
  a317=arg[6]? arg[6][93] : 0;
  a317=(a013*a317);
  a462=(a462+a317);
  a254=(a254-a462);
  a547=(a412*a547);
  a462=arg[6]? arg[6][98] : 0;
  a462=(a062*a462);
  a547=(a547+a462);
  a254=(a254-a547);
  a254=(a254/a413);
  a547=arg[6]? arg[6][85] : 0;
  a547=(a394*a547);
  a254=(a254-a547);
  if (res[1]!=0) res[1][18]=a254;
  a254=(a407*a198);
  a530=(a248*a530);
  a254=(a254+a530);
  a254=(a254/a252);
  a530=(a414*a491);
  a254=(a254-a530);
  a198=(a278*a198);
  a495=(a267?a495:0);
  a495=(a495+a069);
  a525=(-a525);
  a525=(a286?a525:0);
  a495=(a495+a525);
  a495=(a495-a448);
  a495=(a248*a495);
  a198=(a198+a495);
  a198=(a250*a198);
  a126=(a288*a126);
  a198=(a198+a126);
  a198=(a198/a252);
  a491=(a277*a491);
  a198=(a198-a491);
  a254=(a254-a198);
  a254=(a254/a415);
  a198=arg[6]? arg[6][123] : 0;
  a198=(a284*a198);
  a254=(a254-a198);
  if (res[1]!=0) res[1][19]=a254;
  a254=arg[6]? arg[6][176] : 0;
  a198=(a000*a254);
  a491=(a005*a198);
  a126=arg[6]? arg[6][173] : 0;
  a126=(a003*a126);
  a495=(a002*a126);
  a491=(a491+a495);
  a495=(a055*a491);
  a448=arg[6]? arg[6][170] : 0;
  a448=(a008*a448);
  a525=arg[4]? arg[4][20] : 0;
  a069=arg[4]? arg[4][24] : 0;
  a530=(a525-a069);
  a547=arg[4]? arg[4][28] : 0;
  a462=(a016*a547);
  a317=arg[6]? arg[6][134] : 0;
  a455=arg[6]? arg[6][153] : 0;
  a514=(a317-a455);
  a459=(a013*a514);
  a462=(a462+a459);
  a462=(a530+a462);
  a459=arg[6]? arg[6][152] : 0;
  a465=(a019*a459);
  a434=arg[4]? arg[4][27] : 0;
  a150=(a018*a434);
  a465=(a465+a150);
  a462=(a462-a465);
  a150=arg[4]? arg[4][23] : 0;
  a526=(a023*a150);
  a437=arg[6]? arg[6][135] : 0;
  a452=(a317-a437);
  a460=(a021*a452);
  a526=(a526+a460);
  a462=(a462-a526);
  a526=(a038*a462);
  a460=arg[6]? arg[6][133] : 0;
  a421=(a025*a460);
  a421=(a028*a421);
  a419=(a032*a421);
  a436=arg[6]? arg[6][171] : 0;
  a436=(a436/a031);
  a523=arg[6]? arg[6][172] : 0;
  a523=(a030*a523);
  a436=(a436-a523);
  a436=(a027*a436);
  a419=(a419-a436);
  a436=(a034*a419);
  a523=(a036*a436);
  a419=(a033*a419);
  a520=(a024*a419);
  a466=(a523-a520);
  a524=(a017*a466);
  a526=(a526+a524);
  a526=(a448+a526);
  a524=arg[4]? arg[4][21] : 0;
  a447=arg[4]? arg[4][25] : 0;
  a456=(a524-a447);
  a546=arg[6]? arg[6][151] : 0;
  a531=(a019*a546);
  a418=(a043*a434);
  a531=(a531+a418);
  a418=(a456+a531);
  a538=arg[4]? arg[4][22] : 0;
  a449=(a023*a538);
  a088=(a046*a452);
  a449=(a449+a088);
  a449=(a418+a449);
  a088=arg[4]? arg[4][26] : 0;
  a107=(a016*a088);
  a488=(a048*a514);
  a107=(a107+a488);
  a449=(a449-a107);
  a107=(a052*a449);
  a488=(a050*a436);
  a430=(a036*a419);
  a431=(a488-a430);
  a139=(a047*a431);
  a107=(a107+a139);
  a526=(a526+a107);
  a526=(a423*a526);
  a526=(a053*a526);
  a526=(a006*a526);
  a495=(a495+a526);
  a526=(a038*a495);
  a466=(a056*a466);
  a526=(a526+a466);
  a466=arg[6]? arg[6][175] : 0;
  a107=(a063*a466);
  a139=arg[5]? arg[5][20] : 0;
  a445=arg[5]? arg[5][24] : 0;
  a548=(a139-a445);
  a560=arg[5]? arg[5][28] : 0;
  a438=(a016*a560);
  a562=(a062*a514);
  a438=(a438+a562);
  a438=(a548+a438);
  a562=(a064*a459);
  a497=arg[5]? arg[5][27] : 0;
  a474=(a018*a497);
  a562=(a562+a474);
  a438=(a438-a562);
  a474=arg[5]? arg[5][23] : 0;
  a472=(a023*a474);
  a490=(a066*a452);
  a472=(a472+a490);
  a438=(a438-a472);
  a438=(a058*a438);
  a107=(a107+a438);
  a526=(a526-a107);
  a107=(a071*a491);
  a438=(a035*a462);
  a472=(a067*a436);
  a520=(a472-a520);
  a490=(a017*a520);
  a438=(a438+a490);
  a438=(a448+a438);
  a490=(a051*a449);
  a488=(a488+a430);
  a481=(a047*a488);
  a490=(a490+a481);
  a438=(a438+a490);
  a438=(a463*a438);
  a438=(a070*a438);
  a438=(a006*a438);
  a107=(a107+a438);
  a438=(a035*a107);
  a520=(a072*a520);
  a438=(a438+a520);
  a526=(a526+a438);
  a438=(a084*a491);
  a520=(a077*a462);
  a490=(a075*a436);
  a481=(a073*a419);
  a097=(a490-a481);
  a112=(a017*a097);
  a520=(a520+a112);
  a520=(a448+a520);
  a112=(a082*a449);
  a439=(a080*a436);
  a543=(a075*a419);
  a106=(a439-a543);
  a078=(a047*a106);
  a112=(a112+a078);
  a520=(a520+a112);
  a520=(a444*a520);
  a520=(a083*a520);
  a520=(a006*a520);
  a438=(a438+a520);
  a520=(a077*a438);
  a097=(a085*a097);
  a520=(a520+a097);
  a526=(a526+a520);
  a520=(a090*a491);
  a097=(a074*a462);
  a112=(a086*a436);
  a481=(a112-a481);
  a078=(a017*a481);
  a097=(a097+a078);
  a097=(a448+a097);
  a078=(a081*a449);
  a439=(a439+a543);
  a513=(a047*a439);
  a078=(a078+a513);
  a097=(a097+a078);
  a097=(a470*a097);
  a097=(a089*a097);
  a097=(a006*a097);
  a520=(a520+a097);
  a097=(a074*a520);
  a481=(a091*a481);
  a097=(a097+a481);
  a526=(a526+a097);
  a097=(a103*a491);
  a481=(a096*a462);
  a078=(a094*a436);
  a513=(a092*a419);
  a147=(a078-a513);
  a496=(a017*a147);
  a481=(a481+a496);
  a481=(a448+a481);
  a496=(a101*a449);
  a427=(a099*a436);
  a503=(a094*a419);
  a484=(a427-a503);
  a473=(a047*a484);
  a496=(a496+a473);
  a481=(a481+a496);
  a481=(a469*a481);
  a481=(a102*a481);
  a481=(a006*a481);
  a097=(a097+a481);
  a481=(a096*a097);
  a147=(a104*a147);
  a481=(a481+a147);
  a526=(a526+a481);
  a481=(a109*a491);
  a147=(a093*a462);
  a496=(a105*a436);
  a513=(a496-a513);
  a473=(a017*a513);
  a147=(a147+a473);
  a147=(a448+a147);
  a473=(a100*a449);
  a427=(a427+a503);
  a068=(a047*a427);
  a473=(a473+a068);
  a147=(a147+a473);
  a147=(a477*a147);
  a147=(a108*a147);
  a147=(a006*a147);
  a481=(a481+a147);
  a147=(a093*a481);
  a513=(a110*a513);
  a147=(a147+a513);
  a526=(a526+a147);
  a147=(a116*a491);
  a513=(a037*a462);
  a473=(a050*a419);
  a523=(a523-a473);
  a068=(a017*a523);
  a513=(a513+a068);
  a513=(a448+a513);
  a068=(a114*a449);
  a183=(a024*a436);
  a039=(a183-a430);
  a217=(a047*a039);
  a068=(a068+a217);
  a513=(a513+a068);
  a513=(a476*a513);
  a513=(a115*a513);
  a513=(a006*a513);
  a147=(a147+a513);
  a513=(a037*a147);
  a523=(a117*a523);
  a513=(a513+a523);
  a526=(a526+a513);
  a513=(a123*a491);
  a523=(a076*a462);
  a068=(a080*a419);
  a490=(a490-a068);
  a217=(a017*a490);
  a523=(a523+a217);
  a523=(a448+a523);
  a217=(a121*a449);
  a119=(a073*a436);
  a483=(a119-a543);
  a487=(a047*a483);
  a217=(a217+a487);
  a523=(a523+a217);
  a523=(a443*a523);
  a523=(a122*a523);
  a523=(a006*a523);
  a513=(a513+a523);
  a523=(a076*a513);
  a490=(a124*a490);
  a523=(a523+a490);
  a526=(a526+a523);
  a523=(a130*a491);
  a490=(a095*a462);
  a217=(a099*a419);
  a078=(a078-a217);
  a487=(a017*a078);
  a490=(a490+a487);
  a490=(a448+a490);
  a487=(a128*a449);
  a519=(a092*a436);
  a087=(a519-a503);
  a504=(a047*a087);
  a487=(a487+a504);
  a490=(a490+a487);
  a490=(a468*a490);
  a490=(a129*a490);
  a490=(a006*a490);
  a523=(a523+a490);
  a490=(a095*a523);
  a078=(a131*a078);
  a490=(a490+a078);
  a526=(a526+a490);
  a490=(a132*a491);
  a078=(a111*a462);
  a472=(a472-a473);
  a473=(a017*a472);
  a078=(a078+a473);
  a078=(a448+a078);
  a473=(a113*a449);
  a183=(a183+a430);
  a430=(a047*a183);
  a473=(a473+a430);
  a078=(a078+a473);
  a078=(a475*a078);
  a078=(a049*a078);
  a078=(a006*a078);
  a490=(a490+a078);
  a078=(a111*a490);
  a472=(a133*a472);
  a078=(a078+a472);
  a526=(a526+a078);
  a078=(a134*a491);
  a472=(a118*a462);
  a112=(a112-a068);
  a068=(a017*a112);
  a472=(a472+a068);
  a472=(a448+a472);
  a068=(a120*a449);
  a119=(a119+a543);
  a543=(a047*a119);
  a068=(a068+a543);
  a472=(a472+a068);
  a472=(a467*a472);
  a472=(a079*a472);
  a472=(a006*a472);
  a078=(a078+a472);
  a472=(a118*a078);
  a112=(a135*a112);
  a472=(a472+a112);
  a526=(a526+a472);
  a472=(a136*a491);
  a112=(a125*a462);
  a496=(a496-a217);
  a217=(a017*a496);
  a112=(a112+a217);
  a112=(a448+a112);
  a217=(a127*a449);
  a519=(a519+a503);
  a503=(a047*a519);
  a217=(a217+a503);
  a112=(a112+a217);
  a112=(a471*a112);
  a112=(a098*a112);
  a112=(a006*a112);
  a472=(a472+a112);
  a112=(a125*a472);
  a496=(a137*a496);
  a112=(a112+a496);
  a526=(a526+a112);
  a112=(a142*a491);
  a462=(a034*a462);
  a496=(a017*a419);
  a462=(a462-a496);
  a496=(a448+a462);
  a449=(a033*a449);
  a217=(a047*a436);
  a449=(a449+a217);
  a496=(a496-a449);
  a496=(a478*a496);
  a496=(a141*a496);
  a217=(a006*a496);
  a112=(a112+a217);
  a112=(a034*a112);
  a217=(a143*a419);
  a112=(a112-a217);
  a526=(a526+a112);
  a254=(a144*a254);
  a112=(a005*a254);
  a126=(a001*a126);
  a112=(a112+a126);
  a126=(a140*a112);
  a448=(a448+a449);
  a448=(a448-a462);
  a448=(a486*a448);
  a448=(a138*a448);
  a462=(a145*a448);
  a126=(a126+a462);
  a126=(a034*a126);
  a419=(a146*a419);
  a126=(a126-a419);
  a526=(a526+a126);
  a198=(a148*a198);
  a126=arg[6]? arg[6][167] : 0;
  a126=(a004*a126);
  a419=(a002*a126);
  a198=(a198+a419);
  a419=(a164*a198);
  a462=arg[6]? arg[6][164] : 0;
  a462=(a008*a462);
  a449=(a021*a437);
  a217=(a022*a150);
  a449=(a449+a217);
  a449=(a530+a449);
  a217=(a013*a455);
  a503=(a015*a547);
  a217=(a217+a503);
  a449=(a449-a217);
  a449=(a449-a465);
  a217=(a159*a449);
  a421=(a154*a421);
  a503=arg[6]? arg[6][165] : 0;
  a503=(a503/a153);
  a068=arg[6]? arg[6][166] : 0;
  a068=(a152*a068);
  a503=(a503-a068);
  a503=(a027*a503);
  a421=(a421-a503);
  a503=(a156*a421);
  a068=(a036*a503);
  a421=(a155*a421);
  a543=(a024*a421);
  a473=(a068-a543);
  a430=(a151*a473);
  a217=(a217+a430);
  a217=(a462+a217);
  a430=(a048*a455);
  a487=(a015*a088);
  a430=(a430+a487);
  a456=(a456+a430);
  a456=(a456+a531);
  a531=(a046*a437);
  a430=(a022*a538);
  a531=(a531+a430);
  a456=(a456-a531);
  a531=(a162*a456);
  a430=(a050*a503);
  a487=(a036*a421);
  a504=(a430-a487);
  a457=(a042*a504);
  a531=(a531+a457);
  a217=(a217+a531);
  a217=(a420*a217);
  a217=(a163*a217);
  a217=(a149*a217);
  a419=(a419+a217);
  a217=(a159*a419);
  a473=(a165*a473);
  a217=(a217+a473);
  a473=arg[6]? arg[6][169] : 0;
  a531=(a061*a473);
  a457=(a066*a437);
  a175=(a022*a474);
  a457=(a457+a175);
  a548=(a548+a457);
  a457=(a062*a455);
  a175=(a015*a560);
  a457=(a457+a175);
  a548=(a548-a457);
  a548=(a548-a562);
  a548=(a167*a548);
  a531=(a531+a548);
  a217=(a217-a531);
  a531=(a170*a198);
  a548=(a157*a449);
  a562=(a067*a503);
  a543=(a562-a543);
  a457=(a151*a543);
  a548=(a548+a457);
  a548=(a462+a548);
  a457=(a161*a456);
  a430=(a430+a487);
  a175=(a042*a430);
  a457=(a457+a175);
  a548=(a548+a457);
  a548=(a461*a548);
  a548=(a169*a548);
  a548=(a149*a548);
  a531=(a531+a548);
  a548=(a157*a531);
  a543=(a171*a543);
  a548=(a548+a543);
  a217=(a217+a548);
  a548=(a180*a198);
  a543=(a174*a449);
  a457=(a075*a503);
  a175=(a073*a421);
  a442=(a457-a175);
  a197=(a151*a442);
  a543=(a543+a197);
  a543=(a462+a543);
  a197=(a178*a456);
  a168=(a080*a503);
  a553=(a075*a421);
  a450=(a168-a553);
  a440=(a042*a450);
  a197=(a197+a440);
  a543=(a543+a197);
  a543=(a480*a543);
  a543=(a179*a543);
  a543=(a149*a543);
  a548=(a548+a543);
  a543=(a174*a548);
  a442=(a181*a442);
  a543=(a543+a442);
  a217=(a217+a543);
  a543=(a185*a198);
  a442=(a172*a449);
  a197=(a086*a503);
  a175=(a197-a175);
  a440=(a151*a175);
  a442=(a442+a440);
  a442=(a462+a442);
  a440=(a177*a456);
  a168=(a168+a553);
  a429=(a042*a168);
  a440=(a440+a429);
  a442=(a442+a440);
  a442=(a493*a442);
  a442=(a184*a442);
  a442=(a149*a442);
  a543=(a543+a442);
  a442=(a172*a543);
  a175=(a186*a175);
  a442=(a442+a175);
  a217=(a217+a442);
  a442=(a195*a198);
  a175=(a189*a449);
  a440=(a094*a503);
  a429=(a092*a421);
  a510=(a440-a429);
  a479=(a151*a510);
  a175=(a175+a479);
  a175=(a462+a175);
  a479=(a193*a456);
  a505=(a099*a503);
  a502=(a094*a421);
  a441=(a505-a502);
  a433=(a042*a441);
  a479=(a479+a433);
  a175=(a175+a479);
  a175=(a492*a175);
  a175=(a194*a175);
  a175=(a149*a175);
  a442=(a442+a175);
  a175=(a189*a442);
  a510=(a196*a510);
  a175=(a175+a510);
  a217=(a217+a175);
  a175=(a200*a198);
  a510=(a187*a449);
  a479=(a105*a503);
  a429=(a479-a429);
  a433=(a151*a429);
  a510=(a510+a433);
  a510=(a462+a510);
  a433=(a192*a456);
  a505=(a505+a502);
  a160=(a042*a505);
  a433=(a433+a160);
  a510=(a510+a433);
  a510=(a500*a510);
  a510=(a199*a510);
  a510=(a149*a510);
  a175=(a175+a510);
  a510=(a187*a175);
  a429=(a201*a429);
  a510=(a510+a429);
  a217=(a217+a510);
  a510=(a207*a198);
  a429=(a158*a449);
  a433=(a050*a421);
  a068=(a068-a433);
  a160=(a151*a068);
  a429=(a429+a160);
  a429=(a462+a429);
  a160=(a205*a456);
  a482=(a024*a503);
  a424=(a482-a487);
  a435=(a042*a424);
  a160=(a160+a435);
  a429=(a429+a160);
  a429=(a499*a429);
  a429=(a206*a429);
  a429=(a149*a429);
  a510=(a510+a429);
  a429=(a158*a510);
  a068=(a208*a068);
  a429=(a429+a068);
  a217=(a217+a429);
  a429=(a214*a198);
  a068=(a173*a449);
  a160=(a080*a421);
  a457=(a457-a160);
  a435=(a151*a457);
  a068=(a068+a435);
  a068=(a462+a068);
  a435=(a212*a456);
  a508=(a073*a503);
  a453=(a508-a553);
  a203=(a042*a453);
  a435=(a435+a203);
  a068=(a068+a435);
  a068=(a009*a068);
  a068=(a213*a068);
  a068=(a149*a068);
  a429=(a429+a068);
  a068=(a173*a429);
  a457=(a215*a457);
  a068=(a068+a457);
  a217=(a217+a068);
  a068=(a221*a198);
  a457=(a188*a449);
  a435=(a099*a421);
  a440=(a440-a435);
  a203=(a151*a440);
  a457=(a457+a203);
  a457=(a462+a457);
  a203=(a219*a456);
  a528=(a092*a503);
  a507=(a528-a502);
  a540=(a042*a507);
  a203=(a203+a540);
  a457=(a457+a203);
  a457=(a489*a457);
  a457=(a220*a457);
  a457=(a149*a457);
  a068=(a068+a457);
  a457=(a188*a068);
  a440=(a222*a440);
  a457=(a457+a440);
  a217=(a217+a457);
  a457=(a223*a198);
  a440=(a202*a449);
  a562=(a562-a433);
  a433=(a151*a562);
  a440=(a440+a433);
  a440=(a462+a440);
  a433=(a204*a456);
  a482=(a482+a487);
  a487=(a042*a482);
  a433=(a433+a487);
  a440=(a440+a433);
  a440=(a498*a440);
  a440=(a044*a440);
  a440=(a149*a440);
  a457=(a457+a440);
  a440=(a202*a457);
  a562=(a224*a562);
  a440=(a440+a562);
  a217=(a217+a440);
  a440=(a225*a198);
  a562=(a209*a449);
  a197=(a197-a160);
  a160=(a151*a197);
  a562=(a562+a160);
  a562=(a462+a562);
  a160=(a211*a456);
  a508=(a508+a553);
  a553=(a042*a508);
  a160=(a160+a553);
  a562=(a562+a160);
  a562=(a464*a562);
  a562=(a176*a562);
  a562=(a149*a562);
  a440=(a440+a562);
  a562=(a209*a440);
  a197=(a226*a197);
  a562=(a562+a197);
  a217=(a217+a562);
  a562=(a227*a198);
  a197=(a216*a449);
  a479=(a479-a435);
  a435=(a151*a479);
  a197=(a197+a435);
  a197=(a462+a197);
  a435=(a218*a456);
  a528=(a528+a502);
  a502=(a042*a528);
  a435=(a435+a502);
  a197=(a197+a435);
  a197=(a494*a197);
  a197=(a191*a197);
  a197=(a149*a197);
  a562=(a562+a197);
  a197=(a216*a562);
  a479=(a228*a479);
  a197=(a197+a479);
  a217=(a217+a197);
  a197=(a233*a198);
  a449=(a156*a449);
  a479=(a151*a421);
  a449=(a449-a479);
  a479=(a462+a449);
  a456=(a155*a456);
  a435=(a042*a503);
  a456=(a456+a435);
  a479=(a479-a456);
  a479=(a501*a479);
  a479=(a232*a479);
  a435=(a149*a479);
  a197=(a197+a435);
  a197=(a156*a197);
  a435=(a234*a421);
  a197=(a197-a435);
  a217=(a217+a197);
  a254=(a148*a254);
  a126=(a001*a126);
  a254=(a254+a126);
  a126=(a231*a254);
  a462=(a462+a456);
  a462=(a462-a449);
  a462=(a229*a462);
  a462=(a054*a462);
  a449=(a235*a462);
  a126=(a126+a449);
  a126=(a156*a126);
  a421=(a236*a421);
  a126=(a126-a421);
  a217=(a217+a126);
  a126=(a526+a217);
  a421=arg[6]? arg[6][130] : 0;
  a449=(a239*a421);
  a456=(a350*a460);
  a456=(a238*a456);
  a449=(a449+a456);
  a456=(a242*a449);
  a197=(a241*a547);
  a435=(a437-a455);
  a502=(a013*a435);
  a197=(a197+a502);
  a530=(a530+a197);
  a197=(a530-a465);
  a502=arg[6]? arg[6][137] : 0;
  a160=(a245*a502);
  a553=arg[6]? arg[6][138] : 0;
  a433=(a028*a460);
  a553=(a553+a433);
  a433=(a244*a553);
  a433=(a243*a433);
  a160=(a160+a433);
  a197=(a197+a160);
  a197=(a240*a197);
  a456=(a456+a197);
  a126=(a126+a456);
  a456=arg[6]? arg[6][184] : 0;
  a197=(a273*a456);
  a433=arg[5]? arg[5][29] : 0;
  a433=(a248*a433);
  a487=arg[6]? arg[6][178] : 0;
  a203=(a269*a487);
  a433=(a433+a203);
  a433=(a250*a433);
  a203=arg[6]? arg[6][180] : 0;
  a540=(a270*a203);
  a433=(a433+a540);
  a433=(a433/a252);
  a540=arg[6]? arg[6][177] : 0;
  a190=(a271*a540);
  a433=(a433-a190);
  a190=(a257*a474);
  a230=arg[6]? arg[6][136] : 0;
  a511=(a317+a230);
  a511=(a511-a437);
  a417=(a066*a511);
  a190=(a190+a417);
  a139=(a139-a190);
  a139=(a259*a139);
  a190=arg[6]? arg[6][179] : 0;
  a417=(a258*a190);
  a210=(a059*a417);
  a139=(a139+a210);
  a210=(a433+a139);
  a518=arg[5]? arg[5][21] : 0;
  a182=arg[5]? arg[5][22] : 0;
  a512=(a257*a182);
  a065=(a275*a511);
  a512=(a512+a065);
  a512=(a518+a512);
  a512=(a258*a512);
  a190=(a259*a190);
  a065=(a276*a190);
  a512=(a512-a065);
  a210=(a210-a512);
  a210=(a268*a210);
  a197=(a197+a210);
  a210=(-a197);
  a210=(a267?a210:0);
  a065=arg[4]? arg[4][29] : 0;
  a065=(a248*a065);
  a454=(a247*a487);
  a065=(a065+a454);
  a065=(a250*a065);
  a454=(a249*a203);
  a065=(a065+a454);
  a065=(a065/a252);
  a454=(a251*a540);
  a065=(a065-a454);
  a454=arg[6]? arg[6][189] : 0;
  a451=(a065-a454);
  a558=arg[6]? arg[6][185] : 0;
  a451=(a451-a558);
  a150=(a257*a150);
  a506=(a021*a511);
  a150=(a150+a506);
  a525=(a525-a150);
  a525=(a259*a525);
  a150=(a010*a417);
  a525=(a525+a150);
  a451=(a451+a525);
  a150=arg[6]? arg[6][190] : 0;
  a150=(a264*a150);
  a506=arg[6]? arg[6][191] : 0;
  a516=(a026*a540);
  a515=(a252*a460);
  a516=(a516+a515);
  a516=(a028*a516);
  a506=(a506+a516);
  a506=(a262*a506);
  a506=(a261*a506);
  a150=(a150+a506);
  a451=(a451-a150);
  a538=(a257*a538);
  a511=(a046*a511);
  a538=(a538+a511);
  a524=(a524+a538);
  a524=(a258*a524);
  a538=(a040*a190);
  a524=(a524-a538);
  a451=(a451-a524);
  a451=(a522*a451);
  a451=(a282*a451);
  a538=arg[6]? arg[6][182] : 0;
  a538=(a281?a538:0);
  a511=arg[6]? arg[6][181] : 0;
  a511=(a280?a511:0);
  a538=(a538+a511);
  a511=(a266*a538);
  a451=(a451+a511);
  a210=(a210-a451);
  a511=(a259*a210);
  a150=(a279*a417);
  a511=(a511+a150);
  a456=(a272*a456);
  a139=(a139-a433);
  a139=(a139+a512);
  a139=(a268*a139);
  a456=(a456+a139);
  a139=(a286?a456:0);
  a454=(a454+a558);
  a454=(a454+a065);
  a525=(a525-a454);
  a525=(a525+a524);
  a524=arg[6]? arg[6][192] : 0;
  a524=(a263*a524);
  a454=arg[6]? arg[6][193] : 0;
  a454=(a454+a516);
  a454=(a253*a454);
  a454=(a265*a454);
  a524=(a524+a454);
  a525=(a525-a524);
  a525=(a521*a525);
  a525=(a282*a525);
  a538=(a255*a538);
  a525=(a525+a538);
  a139=(a139+a525);
  a538=(a259*a139);
  a417=(a287*a417);
  a538=(a538+a417);
  a511=(a511-a538);
  a126=(a126+a511);
  a530=(a530+a160);
  a530=(a530-a465);
  a465=(a020*a530);
  a160=arg[6]? arg[6][145] : 0;
  a538=(a012*a160);
  a465=(a465+a538);
  a538=(a297*a465);
  a417=arg[6]? arg[6][139] : 0;
  a524=(a446*a417);
  a454=(a296*a524);
  a516=(a007*a530);
  a502=(a244*a502);
  a553=(a245*a553);
  a553=(a243*a553);
  a502=(a502-a553);
  a553=(a418+a502);
  a065=(a241*a088);
  a435=(a048*a435);
  a065=(a065+a435);
  a553=(a553-a065);
  a435=(a260*a553);
  a516=(a516+a435);
  a435=(a291*a516);
  a454=(a454+a435);
  a454=(a454/a422);
  a435=(a454-a417);
  a435=(a517*a435);
  a558=(a246*a435);
  a538=(a538+a558);
  a538=(a538/a295);
  a558=(a298*a454);
  a538=(a538-a558);
  a558=(a020*a553);
  a160=(a293*a160);
  a558=(a558+a160);
  a160=(a300*a558);
  a512=arg[6]? arg[6][146] : 0;
  a433=(a299*a512);
  a160=(a160+a433);
  a160=(a297*a160);
  a433=(a301*a435);
  a160=(a160+a433);
  a160=(a303*a160);
  a160=(a160/a295);
  a433=(a302*a454);
  a160=(a160-a433);
  a538=(a538+a160);
  a126=(a126-a538);
  a160=arg[6]? arg[6][140] : 0;
  a160=(a283*a160);
  a160=(a306*a160);
  a433=arg[6]? arg[6][141] : 0;
  a433=(a305*a433);
  a160=(a160+a433);
  a160=(a309*a160);
  a433=arg[6]? arg[6][142] : 0;
  a433=(a308*a433);
  a433=(a307*a433);
  a160=(a160+a433);
  a160=(a160/a311);
  a433=arg[6]? arg[6][144] : 0;
  a150=(a310*a433);
  a160=(a160-a150);
  a150=(a509*a160);
  a150=(a336*a150);
  a433=(a433/a289);
  a506=(a314*a417);
  a433=(a433-a506);
  a433=(a532*a433);
  a433=(a433/a320);
  a516=(a516/a290);
  a524=(a534*a524);
  a516=(a516-a524);
  a524=(a316*a516);
  a524=(a524/a319);
  a516=(a536*a516);
  a506=(a535*a516);
  a524=(a524-a506);
  a506=(a533*a524);
  a433=(a433+a506);
  a506=(a433/a029);
  a515=(a524/a321);
  a416=(a537*a515);
  a506=(a506+a416);
  a506=(a335*a506);
  a524=(a324*a524);
  a416=(a323*a515);
  a416=(a539*a416);
  a551=(a318*a416);
  a524=(a524+a551);
  a551=(a541*a524);
  a432=(a524+a551);
  a551=(a325*a551);
  a428=(a326*a524);
  a551=(a551+a428);
  a432=(a432+a551);
  a551=(a325*a551);
  a428=(a328*a524);
  a551=(a551+a428);
  a432=(a432+a551);
  a551=(a325*a551);
  a428=(a329*a524);
  a551=(a551+a428);
  a432=(a432+a551);
  a551=(a325*a551);
  a428=(a330*a524);
  a551=(a551+a428);
  a428=(a432+a551);
  a551=(a325*a551);
  a552=(a331*a524);
  a551=(a551+a552);
  a428=(a428+a551);
  a551=(a325*a551);
  a552=(a333*a524);
  a551=(a551+a552);
  a552=(a428+a551);
  a551=(a325*a551);
  a524=(a334*a524);
  a551=(a551+a524);
  a552=(a552+a551);
  a552=(a312*a552);
  a552=(a322*a552);
  a506=(a506+a552);
  a506=(a313*a506);
  a150=(a150+a506);
  a506=(a340*a150);
  a530=(a338*a530);
  a516=(a516/a339);
  a516=(a545*a516);
  a552=(a012*a516);
  a530=(a530-a552);
  a530=(a530/a289);
  a552=(a542*a417);
  a530=(a530-a552);
  a552=(a337*a530);
  a506=(a506+a552);
  a160=(a527*a160);
  a552=(a332*a160);
  a551=(a344*a433);
  a524=(a416/a029);
  a426=(a549*a515);
  a524=(a524+a426);
  a524=(a315*a524);
  a551=(a551+a524);
  a551=(a342*a551);
  a428=(a312*a428);
  a428=(a345*a428);
  a551=(a551+a428);
  a551=(a343*a551);
  a552=(a552+a551);
  a551=(a348*a552);
  a428=arg[6]? arg[6][143] : 0;
  a428=(2.*a428);
  a524=(a347*a428);
  a426=(a346*a524);
  a551=(a551-a426);
  a426=(a357*a551);
  a425=(2.*a460);
  a425=(a028*a425);
  a425=(2.*a425);
  a561=(a351*a425);
  a458=(a355*a561);
  a553=(a338*a553);
  a485=(a293*a516);
  a553=(a553-a485);
  a553=(a553/a289);
  a417=(a555*a417);
  a553=(a553-a417);
  a417=(a554*a553);
  a485=(a556*a530);
  a417=(a417-a485);
  a485=(a353*a417);
  a557=(a354*a553);
  a485=(a485+a557);
  a557=(a340*a553);
  a563=(a353*a530);
  a557=(a557+a563);
  a557=(2.*a557);
  a563=(a340*a557);
  a564=(a356*a530);
  a563=(a563+a564);
  a485=(a485-a563);
  a563=(a352*a485);
  a458=(a458+a563);
  a417=(a340*a417);
  a563=(a354*a530);
  a417=(a417+a563);
  a557=(a353*a557);
  a563=(a356*a553);
  a557=(a557+a563);
  a417=(a417+a557);
  a557=(a351*a417);
  a425=(a352*a425);
  a563=(a358*a425);
  a557=(a557-a563);
  a458=(a458-a557);
  a557=(a349*a458);
  a426=(a426+a557);
  a506=(a506+a426);
  a552=(a347*a552);
  a428=(a348*a428);
  a426=(a346*a428);
  a552=(a552+a426);
  a426=(a360*a552);
  a557=(a351*a485);
  a563=(a355*a425);
  a557=(a557-a563);
  a563=(a358*a561);
  a564=(a352*a417);
  a563=(a563+a564);
  a557=(a557+a563);
  a563=(a359*a557);
  a426=(a426+a563);
  a506=(a506-a426);
  a160=(a327*a160);
  a433=(a361*a433);
  a416=(a550*a416);
  a416=(a416/a029);
  a515=(a559*a515);
  a416=(a416+a515);
  a416=(a315*a416);
  a433=(a433+a416);
  a433=(a363*a433);
  a432=(a312*a432);
  a432=(a362*a432);
  a433=(a433+a432);
  a433=(a343*a433);
  a160=(a160+a433);
  a433=(a348*a160);
  a524=(a364*a524);
  a433=(a433-a524);
  a524=(a369*a433);
  a432=(a367*a561);
  a416=(a353*a485);
  a515=(a355*a553);
  a416=(a416+a515);
  a515=(a340*a417);
  a426=(a358*a530);
  a515=(a515+a426);
  a416=(a416-a515);
  a515=(a353*a416);
  a426=(a366*a553);
  a515=(a515+a426);
  a485=(a340*a485);
  a426=(a355*a530);
  a485=(a485+a426);
  a417=(a353*a417);
  a426=(a358*a553);
  a417=(a417+a426);
  a485=(a485+a417);
  a417=(a340*a485);
  a426=(a368*a530);
  a417=(a417+a426);
  a515=(a515-a417);
  a417=(a352*a515);
  a432=(a432+a417);
  a416=(a340*a416);
  a530=(a366*a530);
  a416=(a416+a530);
  a485=(a353*a485);
  a530=(a368*a553);
  a485=(a485+a530);
  a416=(a416+a485);
  a485=(a351*a416);
  a530=(a370*a425);
  a485=(a485-a530);
  a432=(a432-a485);
  a485=(a365*a432);
  a524=(a524+a485);
  a506=(a506-a524);
  a160=(a347*a160);
  a428=(a364*a428);
  a160=(a160+a428);
  a428=(a372*a160);
  a515=(a351*a515);
  a425=(a367*a425);
  a515=(a515-a425);
  a561=(a370*a561);
  a416=(a352*a416);
  a561=(a561+a416);
  a515=(a515+a561);
  a561=(a371*a515);
  a428=(a428+a561);
  a506=(a506+a428);
  a506=(a506/a338);
  a428=(a544*a516);
  a506=(a506+a428);
  a126=(a126+a506);
  a126=(a126/a238);
  a428=(a237*a421);
  a126=(a126-a428);
  if (res[1]!=0) res[1][20]=a126;
  a495=(a052*a495);
  a431=(a056*a431);
  a495=(a495+a431);
  a466=(a376*a466);
  a431=arg[5]? arg[5][25] : 0;
  a518=(a518-a431);
  a126=(a064*a546);
  a428=(a043*a497);
  a126=(a126+a428);
  a428=(a518+a126);
  a561=(a023*a182);
  a452=(a275*a452);
  a561=(a561+a452);
  a428=(a428+a561);
  a561=arg[5]? arg[5][26] : 0;
  a452=(a016*a561);
  a514=(a377*a514);
  a452=(a452+a514);
  a428=(a428-a452);
  a428=(a058*a428);
  a466=(a466+a428);
  a495=(a495-a466);
  a107=(a051*a107);
  a488=(a072*a488);
  a107=(a107+a488);
  a495=(a495+a107);
  a438=(a082*a438);
  a106=(a085*a106);
  a438=(a438+a106);
  a495=(a495+a438);
  a520=(a081*a520);
  a439=(a091*a439);
  a520=(a520+a439);
  a495=(a495+a520);
  a097=(a101*a097);
  a484=(a104*a484);
  a097=(a097+a484);
  a495=(a495+a097);
  a481=(a100*a481);
  a427=(a110*a427);
  a481=(a481+a427);
  a495=(a495+a481);
  a147=(a114*a147);
  a039=(a117*a039);
  a147=(a147+a039);
  a495=(a495+a147);
  a513=(a121*a513);
  a483=(a124*a483);
  a513=(a513+a483);
  a495=(a495+a513);
  a523=(a128*a523);
  a087=(a131*a087);
  a523=(a523+a087);
  a495=(a495+a523);
  a490=(a113*a490);
  a183=(a133*a183);
  a490=(a490+a183);
  a495=(a495+a490);
  a078=(a120*a078);
  a119=(a135*a119);
  a078=(a078+a119);
  a495=(a495+a078);
  a472=(a127*a472);
  a519=(a137*a519);
  a472=(a472+a519);
  a495=(a495+a472);
  a491=(a140*a491);
  a448=(a006*a448);
  a491=(a491+a448);
  a491=(a033*a491);
  a448=(a378*a436);
  a491=(a491+a448);
  a495=(a495+a491);
  a112=(a142*a112);
  a496=(a145*a496);
  a112=(a112+a496);
  a112=(a033*a112);
  a436=(a379*a436);
  a112=(a112+a436);
  a495=(a495+a112);
  a419=(a162*a419);
  a504=(a165*a504);
  a419=(a419+a504);
  a473=(a274*a473);
  a504=(a377*a455);
  a112=(a015*a561);
  a504=(a504+a112);
  a518=(a518+a504);
  a518=(a518+a126);
  a126=(a275*a437);
  a504=(a022*a182);
  a126=(a126+a504);
  a518=(a518-a126);
  a518=(a167*a518);
  a473=(a473+a518);
  a419=(a419-a473);
  a531=(a161*a531);
  a430=(a171*a430);
  a531=(a531+a430);
  a419=(a419+a531);
  a548=(a178*a548);
  a450=(a181*a450);
  a548=(a548+a450);
  a419=(a419+a548);
  a543=(a177*a543);
  a168=(a186*a168);
  a543=(a543+a168);
  a419=(a419+a543);
  a442=(a193*a442);
  a441=(a196*a441);
  a442=(a442+a441);
  a419=(a419+a442);
  a175=(a192*a175);
  a505=(a201*a505);
  a175=(a175+a505);
  a419=(a419+a175);
  a510=(a205*a510);
  a424=(a208*a424);
  a510=(a510+a424);
  a419=(a419+a510);
  a429=(a212*a429);
  a453=(a215*a453);
  a429=(a429+a453);
  a419=(a419+a429);
  a068=(a219*a068);
  a507=(a222*a507);
  a068=(a068+a507);
  a419=(a419+a068);
  a457=(a204*a457);
  a482=(a224*a482);
  a457=(a457+a482);
  a419=(a419+a457);
  a440=(a211*a440);
  a508=(a226*a508);
  a440=(a440+a508);
  a419=(a419+a440);
  a562=(a218*a562);
  a528=(a228*a528);
  a562=(a562+a528);
  a419=(a419+a562);
  a198=(a231*a198);
  a462=(a149*a462);
  a198=(a198+a462);
  a198=(a155*a198);
  a462=(a375*a503);
  a198=(a198+a462);
  a419=(a419+a198);
  a254=(a233*a254);
  a479=(a235*a479);
  a254=(a254+a479);
  a254=(a155*a254);
  a503=(a381*a503);
  a254=(a254+a503);
  a419=(a419+a254);
  a254=(a495+a419);
  a449=(a045*a449);
  a418=(a418-a065);
  a418=(a418+a502);
  a418=(a240*a418);
  a449=(a449+a418);
  a254=(a254+a449);
  a139=(a258*a139);
  a449=(a287*a190);
  a139=(a139-a449);
  a210=(a258*a210);
  a190=(a279*a190);
  a210=(a210-a190);
  a139=(a139+a210);
  a254=(a254-a139);
  a465=(a300*a465);
  a512=(a246*a512);
  a465=(a465+a512);
  a465=(a297*a465);
  a512=(a294*a435);
  a465=(a465+a512);
  a465=(a303*a465);
  a465=(a465/a295);
  a512=(a383*a454);
  a465=(a465-a512);
  a558=(a297*a558);
  a435=(a299*a435);
  a558=(a558+a435);
  a558=(a558/a295);
  a454=(a384*a454);
  a558=(a558-a454);
  a465=(a465-a558);
  a254=(a254+a465);
  a150=(a353*a150);
  a553=(a337*a553);
  a150=(a150+a553);
  a551=(a360*a551);
  a557=(a349*a557);
  a551=(a551+a557);
  a150=(a150+a551);
  a552=(a357*a552);
  a458=(a359*a458);
  a552=(a552+a458);
  a150=(a150+a552);
  a433=(a372*a433);
  a515=(a365*a515);
  a433=(a433+a515);
  a150=(a150+a433);
  a160=(a369*a160);
  a432=(a371*a432);
  a160=(a160+a432);
  a150=(a150+a160);
  a150=(a150/a338);
  a516=(a529*a516);
  a150=(a150+a516);
  a254=(a254+a150);
  a516=arg[6]? arg[6][194] : 0;
  a160=(a238*a516);
  a432=(a387*a421);
  a160=(a160+a432);
  a254=(a254-a160);
  a254=(a254/a238);
  a421=(a382*a421);
  a254=(a254-a421);
  if (res[1]!=0) res[1][21]=a254;
  a254=(a014*a495);
  a421=(a373*a317);
  a254=(a254+a421);
  a421=(a292*a317);
  a160=(a014*a139);
  a421=(a421+a160);
  a421=(a254-a421);
  a160=(a256*a139);
  a432=(a292*a230);
  a160=(a160+a432);
  a421=(a421-a160);
  a160=(a022*a495);
  a432=(a373*a437);
  a160=(a160+a432);
  a421=(a421-a160);
  a160=(a022*a419);
  a432=(a380*a437);
  a160=(a160+a432);
  a421=(a421-a160);
  a139=(a022*a139);
  a160=(a292*a437);
  a139=(a139+a160);
  a421=(a421+a139);
  a139=arg[6]? arg[6][131] : 0;
  a160=(a026*a139);
  a432=(a390*a460);
  a160=(a160+a432);
  a160=(a066*a160);
  a474=(a391*a474);
  a160=(a160+a474);
  a421=(a421+a160);
  a421=(a421/a392);
  a160=arg[6]? arg[6][132] : 0;
  a474=(a389*a160);
  a421=(a421-a474);
  if (res[1]!=0) res[1][22]=a421;
  a421=(a022*a526);
  a474=(a057*a437);
  a421=(a421+a474);
  a474=(a022*a217);
  a432=(a166*a437);
  a474=(a474+a432);
  a421=(a421+a474);
  a474=(a022*a511);
  a432=(a285*a437);
  a474=(a474+a432);
  a421=(a421+a474);
  a474=(a014*a526);
  a432=(a057*a317);
  a474=(a474+a432);
  a421=(a421-a474);
  a317=(a285*a317);
  a432=(a014*a511);
  a317=(a317+a432);
  a421=(a421-a317);
  a511=(a256*a511);
  a230=(a285*a230);
  a511=(a511+a230);
  a421=(a421-a511);
  a139=(a275*a139);
  a182=(a390*a182);
  a139=(a139+a182);
  a139=(a026*a139);
  a460=(a395*a460);
  a139=(a139+a460);
  a421=(a421-a139);
  a421=(a421/a392);
  a160=(a393*a160);
  a421=(a421-a160);
  if (res[1]!=0) res[1][23]=a421;
  a445=(a396*a445);
  a421=arg[6]? arg[6][159] : 0;
  a421=(a060*a421);
  a445=(a445+a421);
  a069=(a398*a069);
  a421=arg[6]? arg[6][154] : 0;
  a421=(a011*a421);
  a069=(a069+a421);
  a421=(a217+a526);
  a421=(a421-a538);
  a421=(a506+a421);
  a069=(a069+a421);
  a445=(a445+a069);
  a445=(a445/a399);
  a069=arg[6]? arg[6][147] : 0;
  a421=(a397*a069);
  a445=(a445-a421);
  a445=(-a445);
  if (res[1]!=0) res[1][24]=a445;
  a431=(a400*a431);
  a445=arg[6]? arg[6][160] : 0;
  a445=(a374*a445);
  a431=(a431+a445);
  a447=(a402*a447);
  a445=arg[6]? arg[6][155] : 0;
  a445=(a041*a445);
  a447=(a447+a445);
  a516=(a399*a516);
  a445=(a387*a069);
  a516=(a516+a445);
  a445=(a419+a495);
  a445=(a465+a445);
  a445=(a150+a445);
  a516=(a516+a445);
  a447=(a447+a516);
  a431=(a431+a447);
  a431=(a431/a399);
  a069=(a401*a069);
  a431=(a431-a069);
  a431=(-a431);
  if (res[1]!=0) res[1][25]=a431;
  a431=(a015*a495);
  a069=(a373*a455);
  a431=(a431+a069);
  a069=(a015*a419);
  a447=(a380*a455);
  a069=(a069+a447);
  a431=(a431+a069);
  a069=(a385*a455);
  a447=(a015*a465);
  a069=(a069+a447);
  a431=(a431+a069);
  a069=(a386*a455);
  a447=(a015*a150);
  a069=(a069+a447);
  a431=(a431+a069);
  a431=(a431-a254);
  a088=(a388*a088);
  a254=arg[6]? arg[6][156] : 0;
  a254=(a048*a254);
  a088=(a088+a254);
  a431=(a431-a088);
  a561=(a404*a561);
  a088=arg[6]? arg[6][161] : 0;
  a088=(a377*a088);
  a561=(a561+a088);
  a431=(a431-a561);
  a561=(a385*a437);
  a088=(a022*a465);
  a561=(a561+a088);
  a431=(a431-a561);
  a561=(a386*a437);
  a088=(a022*a150);
  a561=(a561+a088);
  a431=(a431-a561);
  a431=(a431/a405);
  a561=arg[6]? arg[6][148] : 0;
  a561=(a403*a561);
  a431=(a431-a561);
  if (res[1]!=0) res[1][26]=a431;
  a495=(a043*a495);
  a431=(a373*a546);
  a495=(a495+a431);
  a431=arg[6]? arg[6][186] : 0;
  a495=(a495-a431);
  a419=(a043*a419);
  a561=(a380*a546);
  a419=(a419+a561);
  a495=(a495+a419);
  a419=(a385*a546);
  a465=(a043*a465);
  a419=(a419+a465);
  a495=(a495+a419);
  a546=(a386*a546);
  a150=(a043*a150);
  a546=(a546+a150);
  a495=(a495+a546);
  a546=(a018*a526);
  a150=(a057*a459);
  a546=(a546+a150);
  a495=(a495-a546);
  a546=(a018*a217);
  a150=(a166*a459);
  a546=(a546+a150);
  a495=(a495-a546);
  a546=(a304*a459);
  a150=(a018*a538);
  a546=(a546+a150);
  a495=(a495+a546);
  a459=(a341*a459);
  a546=(a018*a506);
  a459=(a459+a546);
  a495=(a495-a459);
  a434=(a408*a434);
  a459=arg[6]? arg[6][157] : 0;
  a459=(a019*a459);
  a434=(a434+a459);
  a495=(a495-a434);
  a497=(a409*a497);
  a434=arg[6]? arg[6][162] : 0;
  a434=(a064*a434);
  a497=(a497+a434);
  a495=(a495-a497);
  a495=(a495/a410);
  a497=arg[6]? arg[6][149] : 0;
  a497=(a406*a497);
  a495=(a495-a497);
  if (res[1]!=0) res[1][27]=a495;
  a495=(a304*a437);
  a497=(a022*a538);
  a495=(a495+a497);
  a474=(a474-a495);
  a437=(a341*a437);
  a495=(a022*a506);
  a437=(a437+a495);
  a474=(a474+a437);
  a526=(a015*a526);
  a437=(a057*a455);
  a526=(a526+a437);
  a474=(a474-a526);
  a217=(a015*a217);
  a526=(a166*a455);
  a217=(a217+a526);
  a474=(a474-a217);
  a217=(a304*a455);
  a538=(a015*a538);
  a217=(a217+a538);
  a474=(a474+a217);
  a455=(a341*a455);
  a506=(a015*a506);
  a455=(a455+a506);
  a474=(a474-a455);
  a547=(a411*a547);
  a455=arg[6]? arg[6][158] : 0;
  a455=(a013*a455);
  a547=(a547+a455);
  a474=(a474-a547);
  a560=(a412*a560);
  a547=arg[6]? arg[6][163] : 0;
  a547=(a062*a547);
  a560=(a560+a547);
  a474=(a474-a560);
  a474=(a474/a413);
  a560=arg[6]? arg[6][150] : 0;
  a560=(a394*a560);
  a474=(a474-a560);
  if (res[1]!=0) res[1][28]=a474;
  a474=(a407*a487);
  a431=(a248*a431);
  a474=(a474+a431);
  a474=(a474/a252);
  a431=(a414*a540);
  a474=(a474-a431);
  a487=(a278*a487);
  a197=(a267?a197:0);
  a197=(a197+a451);
  a456=(-a456);
  a456=(a286?a456:0);
  a197=(a197+a456);
  a197=(a197-a525);
  a197=(a248*a197);
  a487=(a487+a197);
  a487=(a250*a487);
  a203=(a288*a203);
  a487=(a487+a203);
  a487=(a487/a252);
  a540=(a277*a540);
  a487=(a487-a540);
  a474=(a474-a487);
  a474=(a474/a415);
  a487=arg[6]? arg[6][188] : 0;
  a487=(a284*a487);
  a474=(a474-a487);
  if (res[1]!=0) res[1][29]=a474;
  a474=arg[6]? arg[6][241] : 0;
  a000=(a000*a474);
  a487=(a005*a000);
  a540=arg[6]? arg[6][238] : 0;
  a003=(a003*a540);
  a540=(a002*a003);
  a487=(a487+a540);
  a055=(a055*a487);
  a540=arg[6]? arg[6][235] : 0;
  a540=(a008*a540);
  a203=arg[4]? arg[4][30] : 0;
  a197=arg[4]? arg[4][34] : 0;
  a525=(a203-a197);
  a456=arg[4]? arg[4][38] : 0;
  a451=(a016*a456);
  a431=arg[6]? arg[6][199] : 0;
  a560=arg[6]? arg[6][218] : 0;
  a547=(a431-a560);
  a455=(a013*a547);
  a451=(a451+a455);
  a451=(a525+a451);
  a455=arg[6]? arg[6][217] : 0;
  a506=(a019*a455);
  a217=arg[4]? arg[4][37] : 0;
  a538=(a018*a217);
  a506=(a506+a538);
  a451=(a451-a506);
  a538=arg[4]? arg[4][33] : 0;
  a526=(a023*a538);
  a437=arg[6]? arg[6][200] : 0;
  a495=(a431-a437);
  a497=(a021*a495);
  a526=(a526+a497);
  a451=(a451-a526);
  a526=(a038*a451);
  a497=arg[6]? arg[6][198] : 0;
  a025=(a025*a497);
  a025=(a028*a025);
  a032=(a032*a025);
  a434=arg[6]? arg[6][236] : 0;
  a434=(a434/a031);
  a031=arg[6]? arg[6][237] : 0;
  a030=(a030*a031);
  a434=(a434-a030);
  a434=(a027*a434);
  a032=(a032-a434);
  a434=(a034*a032);
  a030=(a036*a434);
  a032=(a033*a032);
  a031=(a024*a032);
  a459=(a030-a031);
  a546=(a017*a459);
  a526=(a526+a546);
  a526=(a540+a526);
  a546=arg[4]? arg[4][31] : 0;
  a150=arg[4]? arg[4][35] : 0;
  a419=(a546-a150);
  a465=arg[6]? arg[6][216] : 0;
  a561=(a019*a465);
  a088=(a043*a217);
  a561=(a561+a088);
  a088=(a419+a561);
  a254=arg[4]? arg[4][32] : 0;
  a069=(a023*a254);
  a447=(a046*a495);
  a069=(a069+a447);
  a069=(a088+a069);
  a447=arg[4]? arg[4][36] : 0;
  a516=(a016*a447);
  a445=(a048*a547);
  a516=(a516+a445);
  a069=(a069-a516);
  a516=(a052*a069);
  a445=(a050*a434);
  a421=(a036*a032);
  a160=(a445-a421);
  a139=(a047*a160);
  a516=(a516+a139);
  a526=(a526+a516);
  a423=(a423*a526);
  a053=(a053*a423);
  a053=(a006*a053);
  a055=(a055+a053);
  a038=(a038*a055);
  a459=(a056*a459);
  a038=(a038+a459);
  a459=arg[6]? arg[6][240] : 0;
  a063=(a063*a459);
  a053=arg[5]? arg[5][30] : 0;
  a423=arg[5]? arg[5][34] : 0;
  a526=(a053-a423);
  a516=arg[5]? arg[5][38] : 0;
  a139=(a016*a516);
  a460=(a062*a547);
  a139=(a139+a460);
  a139=(a526+a139);
  a460=(a064*a455);
  a182=arg[5]? arg[5][37] : 0;
  a511=(a018*a182);
  a460=(a460+a511);
  a139=(a139-a460);
  a511=arg[5]? arg[5][33] : 0;
  a230=(a023*a511);
  a317=(a066*a495);
  a230=(a230+a317);
  a139=(a139-a230);
  a139=(a058*a139);
  a063=(a063+a139);
  a038=(a038-a063);
  a071=(a071*a487);
  a063=(a035*a451);
  a139=(a067*a434);
  a031=(a139-a031);
  a230=(a017*a031);
  a063=(a063+a230);
  a063=(a540+a063);
  a230=(a051*a069);
  a445=(a445+a421);
  a317=(a047*a445);
  a230=(a230+a317);
  a063=(a063+a230);
  a463=(a463*a063);
  a070=(a070*a463);
  a070=(a006*a070);
  a071=(a071+a070);
  a035=(a035*a071);
  a031=(a072*a031);
  a035=(a035+a031);
  a038=(a038+a035);
  a084=(a084*a487);
  a035=(a077*a451);
  a031=(a075*a434);
  a070=(a073*a032);
  a463=(a031-a070);
  a063=(a017*a463);
  a035=(a035+a063);
  a035=(a540+a035);
  a063=(a082*a069);
  a230=(a080*a434);
  a317=(a075*a032);
  a432=(a230-a317);
  a433=(a047*a432);
  a063=(a063+a433);
  a035=(a035+a063);
  a444=(a444*a035);
  a083=(a083*a444);
  a083=(a006*a083);
  a084=(a084+a083);
  a077=(a077*a084);
  a463=(a085*a463);
  a077=(a077+a463);
  a038=(a038+a077);
  a090=(a090*a487);
  a077=(a074*a451);
  a463=(a086*a434);
  a070=(a463-a070);
  a083=(a017*a070);
  a077=(a077+a083);
  a077=(a540+a077);
  a083=(a081*a069);
  a230=(a230+a317);
  a444=(a047*a230);
  a083=(a083+a444);
  a077=(a077+a083);
  a470=(a470*a077);
  a089=(a089*a470);
  a089=(a006*a089);
  a090=(a090+a089);
  a074=(a074*a090);
  a070=(a091*a070);
  a074=(a074+a070);
  a038=(a038+a074);
  a103=(a103*a487);
  a074=(a096*a451);
  a070=(a094*a434);
  a089=(a092*a032);
  a470=(a070-a089);
  a077=(a017*a470);
  a074=(a074+a077);
  a074=(a540+a074);
  a077=(a101*a069);
  a083=(a099*a434);
  a444=(a094*a032);
  a035=(a083-a444);
  a063=(a047*a035);
  a077=(a077+a063);
  a074=(a074+a077);
  a469=(a469*a074);
  a102=(a102*a469);
  a102=(a006*a102);
  a103=(a103+a102);
  a096=(a096*a103);
  a470=(a104*a470);
  a096=(a096+a470);
  a038=(a038+a096);
  a109=(a109*a487);
  a096=(a093*a451);
  a470=(a105*a434);
  a089=(a470-a089);
  a102=(a017*a089);
  a096=(a096+a102);
  a096=(a540+a096);
  a102=(a100*a069);
  a083=(a083+a444);
  a469=(a047*a083);
  a102=(a102+a469);
  a096=(a096+a102);
  a477=(a477*a096);
  a108=(a108*a477);
  a108=(a006*a108);
  a109=(a109+a108);
  a093=(a093*a109);
  a089=(a110*a089);
  a093=(a093+a089);
  a038=(a038+a093);
  a116=(a116*a487);
  a093=(a037*a451);
  a089=(a050*a032);
  a030=(a030-a089);
  a108=(a017*a030);
  a093=(a093+a108);
  a093=(a540+a093);
  a108=(a114*a069);
  a477=(a024*a434);
  a096=(a477-a421);
  a102=(a047*a096);
  a108=(a108+a102);
  a093=(a093+a108);
  a476=(a476*a093);
  a115=(a115*a476);
  a115=(a006*a115);
  a116=(a116+a115);
  a037=(a037*a116);
  a030=(a117*a030);
  a037=(a037+a030);
  a038=(a038+a037);
  a123=(a123*a487);
  a037=(a076*a451);
  a030=(a080*a032);
  a031=(a031-a030);
  a115=(a017*a031);
  a037=(a037+a115);
  a037=(a540+a037);
  a115=(a121*a069);
  a476=(a073*a434);
  a093=(a476-a317);
  a108=(a047*a093);
  a115=(a115+a108);
  a037=(a037+a115);
  a443=(a443*a037);
  a122=(a122*a443);
  a122=(a006*a122);
  a123=(a123+a122);
  a076=(a076*a123);
  a031=(a124*a031);
  a076=(a076+a031);
  a038=(a038+a076);
  a130=(a130*a487);
  a076=(a095*a451);
  a031=(a099*a032);
  a070=(a070-a031);
  a122=(a017*a070);
  a076=(a076+a122);
  a076=(a540+a076);
  a122=(a128*a069);
  a443=(a092*a434);
  a037=(a443-a444);
  a115=(a047*a037);
  a122=(a122+a115);
  a076=(a076+a122);
  a468=(a468*a076);
  a129=(a129*a468);
  a129=(a006*a129);
  a130=(a130+a129);
  a095=(a095*a130);
  a070=(a131*a070);
  a095=(a095+a070);
  a038=(a038+a095);
  a132=(a132*a487);
  a095=(a111*a451);
  a139=(a139-a089);
  a089=(a017*a139);
  a095=(a095+a089);
  a095=(a540+a095);
  a089=(a113*a069);
  a477=(a477+a421);
  a421=(a047*a477);
  a089=(a089+a421);
  a095=(a095+a089);
  a475=(a475*a095);
  a049=(a049*a475);
  a049=(a006*a049);
  a132=(a132+a049);
  a111=(a111*a132);
  a139=(a133*a139);
  a111=(a111+a139);
  a038=(a038+a111);
  a134=(a134*a487);
  a111=(a118*a451);
  a463=(a463-a030);
  a030=(a017*a463);
  a111=(a111+a030);
  a111=(a540+a111);
  a030=(a120*a069);
  a476=(a476+a317);
  a317=(a047*a476);
  a030=(a030+a317);
  a111=(a111+a030);
  a467=(a467*a111);
  a079=(a079*a467);
  a079=(a006*a079);
  a134=(a134+a079);
  a118=(a118*a134);
  a463=(a135*a463);
  a118=(a118+a463);
  a038=(a038+a118);
  a136=(a136*a487);
  a118=(a125*a451);
  a470=(a470-a031);
  a031=(a017*a470);
  a118=(a118+a031);
  a118=(a540+a118);
  a031=(a127*a069);
  a443=(a443+a444);
  a444=(a047*a443);
  a031=(a031+a444);
  a118=(a118+a031);
  a471=(a471*a118);
  a098=(a098*a471);
  a098=(a006*a098);
  a136=(a136+a098);
  a125=(a125*a136);
  a470=(a137*a470);
  a125=(a125+a470);
  a038=(a038+a125);
  a125=(a142*a487);
  a451=(a034*a451);
  a017=(a017*a032);
  a451=(a451-a017);
  a017=(a540+a451);
  a069=(a033*a069);
  a047=(a047*a434);
  a069=(a069+a047);
  a017=(a017-a069);
  a478=(a478*a017);
  a141=(a141*a478);
  a478=(a006*a141);
  a125=(a125+a478);
  a125=(a034*a125);
  a143=(a143*a032);
  a125=(a125-a143);
  a038=(a038+a125);
  a144=(a144*a474);
  a005=(a005*a144);
  a003=(a001*a003);
  a005=(a005+a003);
  a003=(a140*a005);
  a540=(a540+a069);
  a540=(a540-a451);
  a486=(a486*a540);
  a138=(a138*a486);
  a486=(a145*a138);
  a003=(a003+a486);
  a034=(a034*a003);
  a146=(a146*a032);
  a034=(a034-a146);
  a038=(a038+a034);
  a000=(a148*a000);
  a034=arg[6]? arg[6][232] : 0;
  a004=(a004*a034);
  a002=(a002*a004);
  a000=(a000+a002);
  a164=(a164*a000);
  a002=arg[6]? arg[6][229] : 0;
  a008=(a008*a002);
  a002=(a021*a437);
  a034=(a022*a538);
  a002=(a002+a034);
  a002=(a525+a002);
  a034=(a013*a560);
  a146=(a015*a456);
  a034=(a034+a146);
  a002=(a002-a034);
  a002=(a002-a506);
  a034=(a159*a002);
  a154=(a154*a025);
  a025=arg[6]? arg[6][230] : 0;
  a025=(a025/a153);
  a153=arg[6]? arg[6][231] : 0;
  a152=(a152*a153);
  a025=(a025-a152);
  a027=(a027*a025);
  a154=(a154-a027);
  a027=(a156*a154);
  a025=(a036*a027);
  a154=(a155*a154);
  a152=(a024*a154);
  a153=(a025-a152);
  a146=(a151*a153);
  a034=(a034+a146);
  a034=(a008+a034);
  a146=(a048*a560);
  a032=(a015*a447);
  a146=(a146+a032);
  a419=(a419+a146);
  a419=(a419+a561);
  a561=(a046*a437);
  a146=(a022*a254);
  a561=(a561+a146);
  a419=(a419-a561);
  a561=(a162*a419);
  a146=(a050*a027);
  a036=(a036*a154);
  a032=(a146-a036);
  a003=(a042*a032);
  a561=(a561+a003);
  a034=(a034+a561);
  a420=(a420*a034);
  a163=(a163*a420);
  a163=(a149*a163);
  a164=(a164+a163);
  a159=(a159*a164);
  a153=(a165*a153);
  a159=(a159+a153);
  a153=arg[6]? arg[6][234] : 0;
  a061=(a061*a153);
  a163=(a066*a437);
  a420=(a022*a511);
  a163=(a163+a420);
  a526=(a526+a163);
  a163=(a062*a560);
  a420=(a015*a516);
  a163=(a163+a420);
  a526=(a526-a163);
  a526=(a526-a460);
  a526=(a167*a526);
  a061=(a061+a526);
  a159=(a159-a061);
  a170=(a170*a000);
  a061=(a157*a002);
  a067=(a067*a027);
  a152=(a067-a152);
  a526=(a151*a152);
  a061=(a061+a526);
  a061=(a008+a061);
  a526=(a161*a419);
  a146=(a146+a036);
  a460=(a042*a146);
  a526=(a526+a460);
  a061=(a061+a526);
  a461=(a461*a061);
  a169=(a169*a461);
  a169=(a149*a169);
  a170=(a170+a169);
  a157=(a157*a170);
  a152=(a171*a152);
  a157=(a157+a152);
  a159=(a159+a157);
  a180=(a180*a000);
  a157=(a174*a002);
  a152=(a075*a027);
  a169=(a073*a154);
  a461=(a152-a169);
  a061=(a151*a461);
  a157=(a157+a061);
  a157=(a008+a157);
  a061=(a178*a419);
  a526=(a080*a027);
  a075=(a075*a154);
  a460=(a526-a075);
  a163=(a042*a460);
  a061=(a061+a163);
  a157=(a157+a061);
  a480=(a480*a157);
  a179=(a179*a480);
  a179=(a149*a179);
  a180=(a180+a179);
  a174=(a174*a180);
  a461=(a181*a461);
  a174=(a174+a461);
  a159=(a159+a174);
  a185=(a185*a000);
  a174=(a172*a002);
  a086=(a086*a027);
  a169=(a086-a169);
  a461=(a151*a169);
  a174=(a174+a461);
  a174=(a008+a174);
  a461=(a177*a419);
  a526=(a526+a075);
  a179=(a042*a526);
  a461=(a461+a179);
  a174=(a174+a461);
  a493=(a493*a174);
  a184=(a184*a493);
  a184=(a149*a184);
  a185=(a185+a184);
  a172=(a172*a185);
  a169=(a186*a169);
  a172=(a172+a169);
  a159=(a159+a172);
  a195=(a195*a000);
  a172=(a189*a002);
  a169=(a094*a027);
  a184=(a092*a154);
  a493=(a169-a184);
  a174=(a151*a493);
  a172=(a172+a174);
  a172=(a008+a172);
  a174=(a193*a419);
  a461=(a099*a027);
  a094=(a094*a154);
  a179=(a461-a094);
  a480=(a042*a179);
  a174=(a174+a480);
  a172=(a172+a174);
  a492=(a492*a172);
  a194=(a194*a492);
  a194=(a149*a194);
  a195=(a195+a194);
  a189=(a189*a195);
  a493=(a196*a493);
  a189=(a189+a493);
  a159=(a159+a189);
  a200=(a200*a000);
  a189=(a187*a002);
  a105=(a105*a027);
  a184=(a105-a184);
  a493=(a151*a184);
  a189=(a189+a493);
  a189=(a008+a189);
  a493=(a192*a419);
  a461=(a461+a094);
  a194=(a042*a461);
  a493=(a493+a194);
  a189=(a189+a493);
  a500=(a500*a189);
  a199=(a199*a500);
  a199=(a149*a199);
  a200=(a200+a199);
  a187=(a187*a200);
  a184=(a201*a184);
  a187=(a187+a184);
  a159=(a159+a187);
  a207=(a207*a000);
  a187=(a158*a002);
  a050=(a050*a154);
  a025=(a025-a050);
  a184=(a151*a025);
  a187=(a187+a184);
  a187=(a008+a187);
  a184=(a205*a419);
  a024=(a024*a027);
  a199=(a024-a036);
  a500=(a042*a199);
  a184=(a184+a500);
  a187=(a187+a184);
  a499=(a499*a187);
  a206=(a206*a499);
  a206=(a149*a206);
  a207=(a207+a206);
  a158=(a158*a207);
  a025=(a208*a025);
  a158=(a158+a025);
  a159=(a159+a158);
  a214=(a214*a000);
  a158=(a173*a002);
  a080=(a080*a154);
  a152=(a152-a080);
  a025=(a151*a152);
  a158=(a158+a025);
  a158=(a008+a158);
  a025=(a212*a419);
  a073=(a073*a027);
  a206=(a073-a075);
  a499=(a042*a206);
  a025=(a025+a499);
  a158=(a158+a025);
  a009=(a009*a158);
  a213=(a213*a009);
  a213=(a149*a213);
  a214=(a214+a213);
  a173=(a173*a214);
  a152=(a215*a152);
  a173=(a173+a152);
  a159=(a159+a173);
  a221=(a221*a000);
  a173=(a188*a002);
  a099=(a099*a154);
  a169=(a169-a099);
  a152=(a151*a169);
  a173=(a173+a152);
  a173=(a008+a173);
  a152=(a219*a419);
  a092=(a092*a027);
  a213=(a092-a094);
  a009=(a042*a213);
  a152=(a152+a009);
  a173=(a173+a152);
  a489=(a489*a173);
  a220=(a220*a489);
  a220=(a149*a220);
  a221=(a221+a220);
  a188=(a188*a221);
  a169=(a222*a169);
  a188=(a188+a169);
  a159=(a159+a188);
  a223=(a223*a000);
  a188=(a202*a002);
  a067=(a067-a050);
  a050=(a151*a067);
  a188=(a188+a050);
  a188=(a008+a188);
  a050=(a204*a419);
  a024=(a024+a036);
  a036=(a042*a024);
  a050=(a050+a036);
  a188=(a188+a050);
  a498=(a498*a188);
  a044=(a044*a498);
  a044=(a149*a044);
  a223=(a223+a044);
  a202=(a202*a223);
  a067=(a224*a067);
  a202=(a202+a067);
  a159=(a159+a202);
  a225=(a225*a000);
  a202=(a209*a002);
  a086=(a086-a080);
  a080=(a151*a086);
  a202=(a202+a080);
  a202=(a008+a202);
  a080=(a211*a419);
  a073=(a073+a075);
  a075=(a042*a073);
  a080=(a080+a075);
  a202=(a202+a080);
  a464=(a464*a202);
  a176=(a176*a464);
  a176=(a149*a176);
  a225=(a225+a176);
  a209=(a209*a225);
  a086=(a226*a086);
  a209=(a209+a086);
  a159=(a159+a209);
  a227=(a227*a000);
  a209=(a216*a002);
  a105=(a105-a099);
  a099=(a151*a105);
  a209=(a209+a099);
  a209=(a008+a209);
  a099=(a218*a419);
  a092=(a092+a094);
  a094=(a042*a092);
  a099=(a099+a094);
  a209=(a209+a099);
  a494=(a494*a209);
  a191=(a191*a494);
  a191=(a149*a191);
  a227=(a227+a191);
  a216=(a216*a227);
  a105=(a228*a105);
  a216=(a216+a105);
  a159=(a159+a216);
  a216=(a233*a000);
  a002=(a156*a002);
  a151=(a151*a154);
  a002=(a002-a151);
  a151=(a008+a002);
  a419=(a155*a419);
  a042=(a042*a027);
  a419=(a419+a042);
  a151=(a151-a419);
  a501=(a501*a151);
  a232=(a232*a501);
  a501=(a149*a232);
  a216=(a216+a501);
  a216=(a156*a216);
  a234=(a234*a154);
  a216=(a216-a234);
  a159=(a159+a216);
  a148=(a148*a144);
  a001=(a001*a004);
  a148=(a148+a001);
  a001=(a231*a148);
  a008=(a008+a419);
  a008=(a008-a002);
  a229=(a229*a008);
  a054=(a054*a229);
  a229=(a235*a054);
  a001=(a001+a229);
  a156=(a156*a001);
  a236=(a236*a154);
  a156=(a156-a236);
  a159=(a159+a156);
  a156=(a038+a159);
  a236=arg[6]? arg[6][195] : 0;
  a239=(a239*a236);
  a350=(a350*a497);
  a350=(a238*a350);
  a239=(a239+a350);
  a242=(a242*a239);
  a350=(a241*a456);
  a154=(a437-a560);
  a001=(a013*a154);
  a350=(a350+a001);
  a525=(a525+a350);
  a350=(a525-a506);
  a001=arg[6]? arg[6][202] : 0;
  a229=(a245*a001);
  a008=arg[6]? arg[6][203] : 0;
  a002=(a028*a497);
  a008=(a008+a002);
  a002=(a244*a008);
  a002=(a243*a002);
  a229=(a229+a002);
  a350=(a350+a229);
  a350=(a240*a350);
  a242=(a242+a350);
  a156=(a156+a242);
  a242=arg[6]? arg[6][249] : 0;
  a273=(a273*a242);
  a350=arg[5]? arg[5][39] : 0;
  a350=(a248*a350);
  a002=arg[6]? arg[6][243] : 0;
  a269=(a269*a002);
  a350=(a350+a269);
  a350=(a250*a350);
  a269=arg[6]? arg[6][245] : 0;
  a270=(a270*a269);
  a350=(a350+a270);
  a350=(a350/a252);
  a270=arg[6]? arg[6][242] : 0;
  a271=(a271*a270);
  a350=(a350-a271);
  a271=(a257*a511);
  a419=arg[6]? arg[6][201] : 0;
  a004=(a431+a419);
  a004=(a004-a437);
  a144=(a066*a004);
  a271=(a271+a144);
  a053=(a053-a271);
  a053=(a259*a053);
  a271=arg[6]? arg[6][244] : 0;
  a144=(a258*a271);
  a059=(a059*a144);
  a053=(a053+a059);
  a059=(a350+a053);
  a216=arg[5]? arg[5][31] : 0;
  a234=arg[5]? arg[5][32] : 0;
  a501=(a257*a234);
  a151=(a275*a004);
  a501=(a501+a151);
  a501=(a216+a501);
  a501=(a258*a501);
  a271=(a259*a271);
  a276=(a276*a271);
  a501=(a501-a276);
  a059=(a059-a501);
  a059=(a268*a059);
  a273=(a273+a059);
  a059=(-a273);
  a059=(a267?a059:0);
  a276=arg[4]? arg[4][39] : 0;
  a276=(a248*a276);
  a247=(a247*a002);
  a276=(a276+a247);
  a276=(a250*a276);
  a249=(a249*a269);
  a276=(a276+a249);
  a276=(a276/a252);
  a251=(a251*a270);
  a276=(a276-a251);
  a251=arg[6]? arg[6][254] : 0;
  a249=(a276-a251);
  a247=arg[6]? arg[6][250] : 0;
  a249=(a249-a247);
  a538=(a257*a538);
  a021=(a021*a004);
  a538=(a538+a021);
  a203=(a203-a538);
  a203=(a259*a203);
  a010=(a010*a144);
  a203=(a203+a010);
  a249=(a249+a203);
  a010=arg[6]? arg[6][255] : 0;
  a264=(a264*a010);
  a010=arg[6]? arg[6][256] : 0;
  a538=(a026*a270);
  a021=(a252*a497);
  a538=(a538+a021);
  a538=(a028*a538);
  a010=(a010+a538);
  a262=(a262*a010);
  a261=(a261*a262);
  a264=(a264+a261);
  a249=(a249-a264);
  a257=(a257*a254);
  a046=(a046*a004);
  a257=(a257+a046);
  a546=(a546+a257);
  a546=(a258*a546);
  a040=(a040*a271);
  a546=(a546-a040);
  a249=(a249-a546);
  a522=(a522*a249);
  a522=(a282*a522);
  a249=arg[6]? arg[6][247] : 0;
  a281=(a281?a249:0);
  a249=arg[6]? arg[6][246] : 0;
  a280=(a280?a249:0);
  a281=(a281+a280);
  a266=(a266*a281);
  a522=(a522+a266);
  a059=(a059-a522);
  a266=(a259*a059);
  a280=(a279*a144);
  a266=(a266+a280);
  a272=(a272*a242);
  a053=(a053-a350);
  a053=(a053+a501);
  a268=(a268*a053);
  a272=(a272+a268);
  a268=(a286?a272:0);
  a251=(a251+a247);
  a251=(a251+a276);
  a203=(a203-a251);
  a203=(a203+a546);
  a546=arg[6]? arg[6][257] : 0;
  a263=(a263*a546);
  a546=arg[6]? arg[6][258] : 0;
  a546=(a546+a538);
  a253=(a253*a546);
  a265=(a265*a253);
  a263=(a263+a265);
  a203=(a203-a263);
  a521=(a521*a203);
  a282=(a282*a521);
  a255=(a255*a281);
  a282=(a282+a255);
  a268=(a268+a282);
  a259=(a259*a268);
  a144=(a287*a144);
  a259=(a259+a144);
  a266=(a266-a259);
  a156=(a156+a266);
  a525=(a525+a229);
  a525=(a525-a506);
  a506=(a020*a525);
  a229=arg[6]? arg[6][210] : 0;
  a259=(a012*a229);
  a506=(a506+a259);
  a259=(a297*a506);
  a144=arg[6]? arg[6][204] : 0;
  a446=(a446*a144);
  a296=(a296*a446);
  a007=(a007*a525);
  a244=(a244*a001);
  a245=(a245*a008);
  a243=(a243*a245);
  a244=(a244-a243);
  a243=(a088+a244);
  a241=(a241*a447);
  a154=(a048*a154);
  a241=(a241+a154);
  a243=(a243-a241);
  a260=(a260*a243);
  a007=(a007+a260);
  a291=(a291*a007);
  a296=(a296+a291);
  a296=(a296/a422);
  a422=(a296-a144);
  a517=(a517*a422);
  a422=(a246*a517);
  a259=(a259+a422);
  a259=(a259/a295);
  a298=(a298*a296);
  a259=(a259-a298);
  a020=(a020*a243);
  a229=(a293*a229);
  a020=(a020+a229);
  a229=(a300*a020);
  a298=arg[6]? arg[6][211] : 0;
  a422=(a299*a298);
  a229=(a229+a422);
  a229=(a297*a229);
  a301=(a301*a517);
  a229=(a229+a301);
  a229=(a303*a229);
  a229=(a229/a295);
  a302=(a302*a296);
  a229=(a229-a302);
  a259=(a259+a229);
  a156=(a156-a259);
  a229=arg[6]? arg[6][205] : 0;
  a283=(a283*a229);
  a306=(a306*a283);
  a283=arg[6]? arg[6][206] : 0;
  a305=(a305*a283);
  a306=(a306+a305);
  a309=(a309*a306);
  a306=arg[6]? arg[6][207] : 0;
  a308=(a308*a306);
  a307=(a307*a308);
  a309=(a309+a307);
  a309=(a309/a311);
  a311=arg[6]? arg[6][209] : 0;
  a310=(a310*a311);
  a309=(a309-a310);
  a509=(a509*a309);
  a336=(a336*a509);
  a311=(a311/a289);
  a314=(a314*a144);
  a311=(a311-a314);
  a532=(a532*a311);
  a532=(a532/a320);
  a007=(a007/a290);
  a534=(a534*a446);
  a007=(a007-a534);
  a316=(a316*a007);
  a316=(a316/a319);
  a536=(a536*a007);
  a535=(a535*a536);
  a316=(a316-a535);
  a533=(a533*a316);
  a532=(a532+a533);
  a533=(a532/a029);
  a321=(a316/a321);
  a537=(a537*a321);
  a533=(a533+a537);
  a335=(a335*a533);
  a324=(a324*a316);
  a323=(a323*a321);
  a539=(a539*a323);
  a318=(a318*a539);
  a324=(a324+a318);
  a541=(a541*a324);
  a318=(a324+a541);
  a541=(a325*a541);
  a326=(a326*a324);
  a541=(a541+a326);
  a318=(a318+a541);
  a541=(a325*a541);
  a328=(a328*a324);
  a541=(a541+a328);
  a318=(a318+a541);
  a541=(a325*a541);
  a329=(a329*a324);
  a541=(a541+a329);
  a318=(a318+a541);
  a541=(a325*a541);
  a330=(a330*a324);
  a541=(a541+a330);
  a330=(a318+a541);
  a541=(a325*a541);
  a331=(a331*a324);
  a541=(a541+a331);
  a330=(a330+a541);
  a541=(a325*a541);
  a333=(a333*a324);
  a541=(a541+a333);
  a333=(a330+a541);
  a325=(a325*a541);
  a334=(a334*a324);
  a325=(a325+a334);
  a333=(a333+a325);
  a333=(a312*a333);
  a322=(a322*a333);
  a335=(a335+a322);
  a313=(a313*a335);
  a336=(a336+a313);
  a313=(a340*a336);
  a525=(a338*a525);
  a536=(a536/a339);
  a545=(a545*a536);
  a012=(a012*a545);
  a525=(a525-a012);
  a525=(a525/a289);
  a542=(a542*a144);
  a525=(a525-a542);
  a542=(a337*a525);
  a313=(a313+a542);
  a527=(a527*a309);
  a332=(a332*a527);
  a344=(a344*a532);
  a309=(a539/a029);
  a549=(a549*a321);
  a309=(a309+a549);
  a309=(a315*a309);
  a344=(a344+a309);
  a342=(a342*a344);
  a330=(a312*a330);
  a345=(a345*a330);
  a342=(a342+a345);
  a342=(a343*a342);
  a332=(a332+a342);
  a342=(a348*a332);
  a345=arg[6]? arg[6][208] : 0;
  a345=(2.*a345);
  a330=(a347*a345);
  a344=(a346*a330);
  a342=(a342-a344);
  a344=(a357*a342);
  a309=(2.*a497);
  a028=(a028*a309);
  a028=(2.*a028);
  a309=(a351*a028);
  a549=(a355*a309);
  a243=(a338*a243);
  a293=(a293*a545);
  a243=(a243-a293);
  a243=(a243/a289);
  a555=(a555*a144);
  a243=(a243-a555);
  a554=(a554*a243);
  a556=(a556*a525);
  a554=(a554-a556);
  a556=(a353*a554);
  a555=(a354*a243);
  a556=(a556+a555);
  a555=(a340*a243);
  a144=(a353*a525);
  a555=(a555+a144);
  a555=(2.*a555);
  a144=(a340*a555);
  a289=(a356*a525);
  a144=(a144+a289);
  a556=(a556-a144);
  a144=(a352*a556);
  a549=(a549+a144);
  a554=(a340*a554);
  a354=(a354*a525);
  a554=(a554+a354);
  a555=(a353*a555);
  a356=(a356*a243);
  a555=(a555+a356);
  a554=(a554+a555);
  a555=(a351*a554);
  a028=(a352*a028);
  a356=(a358*a028);
  a555=(a555-a356);
  a549=(a549-a555);
  a555=(a349*a549);
  a344=(a344+a555);
  a313=(a313+a344);
  a332=(a347*a332);
  a345=(a348*a345);
  a346=(a346*a345);
  a332=(a332+a346);
  a346=(a360*a332);
  a344=(a351*a556);
  a555=(a355*a028);
  a344=(a344-a555);
  a555=(a358*a309);
  a356=(a352*a554);
  a555=(a555+a356);
  a344=(a344+a555);
  a555=(a359*a344);
  a346=(a346+a555);
  a313=(a313-a346);
  a327=(a327*a527);
  a361=(a361*a532);
  a550=(a550*a539);
  a550=(a550/a029);
  a559=(a559*a321);
  a550=(a550+a559);
  a315=(a315*a550);
  a361=(a361+a315);
  a363=(a363*a361);
  a312=(a312*a318);
  a362=(a362*a312);
  a363=(a363+a362);
  a343=(a343*a363);
  a327=(a327+a343);
  a348=(a348*a327);
  a330=(a364*a330);
  a348=(a348-a330);
  a330=(a369*a348);
  a343=(a367*a309);
  a363=(a353*a556);
  a362=(a355*a243);
  a363=(a363+a362);
  a362=(a340*a554);
  a312=(a358*a525);
  a362=(a362+a312);
  a363=(a363-a362);
  a362=(a353*a363);
  a312=(a366*a243);
  a362=(a362+a312);
  a556=(a340*a556);
  a355=(a355*a525);
  a556=(a556+a355);
  a554=(a353*a554);
  a358=(a358*a243);
  a554=(a554+a358);
  a556=(a556+a554);
  a554=(a340*a556);
  a358=(a368*a525);
  a554=(a554+a358);
  a362=(a362-a554);
  a554=(a352*a362);
  a343=(a343+a554);
  a340=(a340*a363);
  a366=(a366*a525);
  a340=(a340+a366);
  a556=(a353*a556);
  a368=(a368*a243);
  a556=(a556+a368);
  a340=(a340+a556);
  a556=(a351*a340);
  a368=(a370*a028);
  a556=(a556-a368);
  a343=(a343-a556);
  a556=(a365*a343);
  a330=(a330+a556);
  a313=(a313-a330);
  a347=(a347*a327);
  a364=(a364*a345);
  a347=(a347+a364);
  a364=(a372*a347);
  a351=(a351*a362);
  a367=(a367*a028);
  a351=(a351-a367);
  a370=(a370*a309);
  a352=(a352*a340);
  a370=(a370+a352);
  a351=(a351+a370);
  a370=(a371*a351);
  a364=(a364+a370);
  a313=(a313+a364);
  a313=(a313/a338);
  a544=(a544*a545);
  a313=(a313+a544);
  a156=(a156+a313);
  a156=(a156/a238);
  a237=(a237*a236);
  a156=(a156-a237);
  if (res[1]!=0) res[1][30]=a156;
  a052=(a052*a055);
  a056=(a056*a160);
  a052=(a052+a056);
  a376=(a376*a459);
  a459=arg[5]? arg[5][35] : 0;
  a216=(a216-a459);
  a056=(a064*a465);
  a160=(a043*a182);
  a056=(a056+a160);
  a160=(a216+a056);
  a023=(a023*a234);
  a495=(a275*a495);
  a023=(a023+a495);
  a160=(a160+a023);
  a023=arg[5]? arg[5][36] : 0;
  a016=(a016*a023);
  a547=(a377*a547);
  a016=(a016+a547);
  a160=(a160-a016);
  a058=(a058*a160);
  a376=(a376+a058);
  a052=(a052-a376);
  a051=(a051*a071);
  a072=(a072*a445);
  a051=(a051+a072);
  a052=(a052+a051);
  a082=(a082*a084);
  a085=(a085*a432);
  a082=(a082+a085);
  a052=(a052+a082);
  a081=(a081*a090);
  a091=(a091*a230);
  a081=(a081+a091);
  a052=(a052+a081);
  a101=(a101*a103);
  a104=(a104*a035);
  a101=(a101+a104);
  a052=(a052+a101);
  a100=(a100*a109);
  a110=(a110*a083);
  a100=(a100+a110);
  a052=(a052+a100);
  a114=(a114*a116);
  a117=(a117*a096);
  a114=(a114+a117);
  a052=(a052+a114);
  a121=(a121*a123);
  a124=(a124*a093);
  a121=(a121+a124);
  a052=(a052+a121);
  a128=(a128*a130);
  a131=(a131*a037);
  a128=(a128+a131);
  a052=(a052+a128);
  a113=(a113*a132);
  a133=(a133*a477);
  a113=(a113+a133);
  a052=(a052+a113);
  a120=(a120*a134);
  a135=(a135*a476);
  a120=(a120+a135);
  a052=(a052+a120);
  a127=(a127*a136);
  a137=(a137*a443);
  a127=(a127+a137);
  a052=(a052+a127);
  a140=(a140*a487);
  a006=(a006*a138);
  a140=(a140+a006);
  a140=(a033*a140);
  a378=(a378*a434);
  a140=(a140+a378);
  a052=(a052+a140);
  a142=(a142*a005);
  a145=(a145*a141);
  a142=(a142+a145);
  a033=(a033*a142);
  a379=(a379*a434);
  a033=(a033+a379);
  a052=(a052+a033);
  a162=(a162*a164);
  a165=(a165*a032);
  a162=(a162+a165);
  a274=(a274*a153);
  a153=(a377*a560);
  a165=(a015*a023);
  a153=(a153+a165);
  a216=(a216+a153);
  a216=(a216+a056);
  a056=(a275*a437);
  a153=(a022*a234);
  a056=(a056+a153);
  a216=(a216-a056);
  a167=(a167*a216);
  a274=(a274+a167);
  a162=(a162-a274);
  a161=(a161*a170);
  a171=(a171*a146);
  a161=(a161+a171);
  a162=(a162+a161);
  a178=(a178*a180);
  a181=(a181*a460);
  a178=(a178+a181);
  a162=(a162+a178);
  a177=(a177*a185);
  a186=(a186*a526);
  a177=(a177+a186);
  a162=(a162+a177);
  a193=(a193*a195);
  a196=(a196*a179);
  a193=(a193+a196);
  a162=(a162+a193);
  a192=(a192*a200);
  a201=(a201*a461);
  a192=(a192+a201);
  a162=(a162+a192);
  a205=(a205*a207);
  a208=(a208*a199);
  a205=(a205+a208);
  a162=(a162+a205);
  a212=(a212*a214);
  a215=(a215*a206);
  a212=(a212+a215);
  a162=(a162+a212);
  a219=(a219*a221);
  a222=(a222*a213);
  a219=(a219+a222);
  a162=(a162+a219);
  a204=(a204*a223);
  a224=(a224*a024);
  a204=(a204+a224);
  a162=(a162+a204);
  a211=(a211*a225);
  a226=(a226*a073);
  a211=(a211+a226);
  a162=(a162+a211);
  a218=(a218*a227);
  a228=(a228*a092);
  a218=(a218+a228);
  a162=(a162+a218);
  a231=(a231*a000);
  a149=(a149*a054);
  a231=(a231+a149);
  a231=(a155*a231);
  a375=(a375*a027);
  a231=(a231+a375);
  a162=(a162+a231);
  a233=(a233*a148);
  a235=(a235*a232);
  a233=(a233+a235);
  a155=(a155*a233);
  a381=(a381*a027);
  a155=(a155+a381);
  a162=(a162+a155);
  a155=(a052+a162);
  a045=(a045*a239);
  a088=(a088-a241);
  a088=(a088+a244);
  a240=(a240*a088);
  a045=(a045+a240);
  a155=(a155+a045);
  a268=(a258*a268);
  a287=(a287*a271);
  a268=(a268-a287);
  a258=(a258*a059);
  a279=(a279*a271);
  a258=(a258-a279);
  a268=(a268+a258);
  a155=(a155-a268);
  a300=(a300*a506);
  a246=(a246*a298);
  a300=(a300+a246);
  a300=(a297*a300);
  a294=(a294*a517);
  a300=(a300+a294);
  a303=(a303*a300);
  a303=(a303/a295);
  a383=(a383*a296);
  a303=(a303-a383);
  a297=(a297*a020);
  a299=(a299*a517);
  a297=(a297+a299);
  a297=(a297/a295);
  a384=(a384*a296);
  a297=(a297-a384);
  a303=(a303-a297);
  a155=(a155+a303);
  a353=(a353*a336);
  a337=(a337*a243);
  a353=(a353+a337);
  a360=(a360*a342);
  a349=(a349*a344);
  a360=(a360+a349);
  a353=(a353+a360);
  a357=(a357*a332);
  a359=(a359*a549);
  a357=(a357+a359);
  a353=(a353+a357);
  a372=(a372*a348);
  a365=(a365*a351);
  a372=(a372+a365);
  a353=(a353+a372);
  a369=(a369*a347);
  a371=(a371*a343);
  a369=(a369+a371);
  a353=(a353+a369);
  a353=(a353/a338);
  a529=(a529*a545);
  a353=(a353+a529);
  a155=(a155+a353);
  a529=arg[6]? arg[6][259] : 0;
  a545=(a238*a529);
  a338=(a387*a236);
  a545=(a545+a338);
  a155=(a155-a545);
  a155=(a155/a238);
  a382=(a382*a236);
  a155=(a155-a382);
  if (res[1]!=0) res[1][31]=a155;
  a155=(a014*a052);
  a382=(a373*a431);
  a155=(a155+a382);
  a382=(a292*a431);
  a236=(a014*a268);
  a382=(a382+a236);
  a382=(a155-a382);
  a236=(a256*a268);
  a238=(a292*a419);
  a236=(a236+a238);
  a382=(a382-a236);
  a236=(a022*a052);
  a238=(a373*a437);
  a236=(a236+a238);
  a382=(a382-a236);
  a236=(a022*a162);
  a238=(a380*a437);
  a236=(a236+a238);
  a382=(a382-a236);
  a268=(a022*a268);
  a292=(a292*a437);
  a268=(a268+a292);
  a382=(a382+a268);
  a268=arg[6]? arg[6][196] : 0;
  a292=(a026*a268);
  a236=(a390*a497);
  a292=(a292+a236);
  a066=(a066*a292);
  a391=(a391*a511);
  a066=(a066+a391);
  a382=(a382+a066);
  a382=(a382/a392);
  a066=arg[6]? arg[6][197] : 0;
  a389=(a389*a066);
  a382=(a382-a389);
  if (res[1]!=0) res[1][32]=a382;
  a382=(a022*a038);
  a389=(a057*a437);
  a382=(a382+a389);
  a389=(a022*a159);
  a391=(a166*a437);
  a389=(a389+a391);
  a382=(a382+a389);
  a389=(a022*a266);
  a391=(a285*a437);
  a389=(a389+a391);
  a382=(a382+a389);
  a389=(a014*a038);
  a391=(a057*a431);
  a389=(a389+a391);
  a382=(a382-a389);
  a431=(a285*a431);
  a014=(a014*a266);
  a431=(a431+a014);
  a382=(a382-a431);
  a256=(a256*a266);
  a285=(a285*a419);
  a256=(a256+a285);
  a382=(a382-a256);
  a275=(a275*a268);
  a390=(a390*a234);
  a275=(a275+a390);
  a026=(a026*a275);
  a395=(a395*a497);
  a026=(a026+a395);
  a382=(a382-a026);
  a382=(a382/a392);
  a393=(a393*a066);
  a382=(a382-a393);
  if (res[1]!=0) res[1][33]=a382;
  a396=(a396*a423);
  a423=arg[6]? arg[6][224] : 0;
  a060=(a060*a423);
  a396=(a396+a060);
  a398=(a398*a197);
  a197=arg[6]? arg[6][219] : 0;
  a011=(a011*a197);
  a398=(a398+a011);
  a011=(a159+a038);
  a011=(a011-a259);
  a011=(a313+a011);
  a398=(a398+a011);
  a396=(a396+a398);
  a396=(a396/a399);
  a398=arg[6]? arg[6][212] : 0;
  a397=(a397*a398);
  a396=(a396-a397);
  a396=(-a396);
  if (res[1]!=0) res[1][34]=a396;
  a400=(a400*a459);
  a459=arg[6]? arg[6][225] : 0;
  a374=(a374*a459);
  a400=(a400+a374);
  a402=(a402*a150);
  a150=arg[6]? arg[6][220] : 0;
  a041=(a041*a150);
  a402=(a402+a041);
  a529=(a399*a529);
  a387=(a387*a398);
  a529=(a529+a387);
  a387=(a162+a052);
  a387=(a303+a387);
  a387=(a353+a387);
  a529=(a529+a387);
  a402=(a402+a529);
  a400=(a400+a402);
  a400=(a400/a399);
  a401=(a401*a398);
  a400=(a400-a401);
  a400=(-a400);
  if (res[1]!=0) res[1][35]=a400;
  a400=(a015*a052);
  a401=(a373*a560);
  a400=(a400+a401);
  a401=(a015*a162);
  a398=(a380*a560);
  a401=(a401+a398);
  a400=(a400+a401);
  a401=(a385*a560);
  a398=(a015*a303);
  a401=(a401+a398);
  a400=(a400+a401);
  a401=(a386*a560);
  a398=(a015*a353);
  a401=(a401+a398);
  a400=(a400+a401);
  a400=(a400-a155);
  a388=(a388*a447);
  a447=arg[6]? arg[6][221] : 0;
  a048=(a048*a447);
  a388=(a388+a048);
  a400=(a400-a388);
  a404=(a404*a023);
  a023=arg[6]? arg[6][226] : 0;
  a377=(a377*a023);
  a404=(a404+a377);
  a400=(a400-a404);
  a404=(a385*a437);
  a377=(a022*a303);
  a404=(a404+a377);
  a400=(a400-a404);
  a404=(a386*a437);
  a377=(a022*a353);
  a404=(a404+a377);
  a400=(a400-a404);
  a400=(a400/a405);
  a405=arg[6]? arg[6][213] : 0;
  a403=(a403*a405);
  a400=(a400-a403);
  if (res[1]!=0) res[1][36]=a400;
  a052=(a043*a052);
  a373=(a373*a465);
  a052=(a052+a373);
  a373=arg[6]? arg[6][251] : 0;
  a052=(a052-a373);
  a162=(a043*a162);
  a380=(a380*a465);
  a162=(a162+a380);
  a052=(a052+a162);
  a385=(a385*a465);
  a303=(a043*a303);
  a385=(a385+a303);
  a052=(a052+a385);
  a386=(a386*a465);
  a043=(a043*a353);
  a386=(a386+a043);
  a052=(a052+a386);
  a386=(a018*a038);
  a043=(a057*a455);
  a386=(a386+a043);
  a052=(a052-a386);
  a386=(a018*a159);
  a043=(a166*a455);
  a386=(a386+a043);
  a052=(a052-a386);
  a386=(a304*a455);
  a043=(a018*a259);
  a386=(a386+a043);
  a052=(a052+a386);
  a455=(a341*a455);
  a018=(a018*a313);
  a455=(a455+a018);
  a052=(a052-a455);
  a408=(a408*a217);
  a217=arg[6]? arg[6][222] : 0;
  a019=(a019*a217);
  a408=(a408+a019);
  a052=(a052-a408);
  a409=(a409*a182);
  a182=arg[6]? arg[6][227] : 0;
  a064=(a064*a182);
  a409=(a409+a064);
  a052=(a052-a409);
  a052=(a052/a410);
  a410=arg[6]? arg[6][214] : 0;
  a406=(a406*a410);
  a052=(a052-a406);
  if (res[1]!=0) res[1][37]=a052;
  a052=(a304*a437);
  a406=(a022*a259);
  a052=(a052+a406);
  a389=(a389-a052);
  a437=(a341*a437);
  a022=(a022*a313);
  a437=(a437+a022);
  a389=(a389+a437);
  a038=(a015*a038);
  a057=(a057*a560);
  a038=(a038+a057);
  a389=(a389-a038);
  a159=(a015*a159);
  a166=(a166*a560);
  a159=(a159+a166);
  a389=(a389-a159);
  a304=(a304*a560);
  a259=(a015*a259);
  a304=(a304+a259);
  a389=(a389+a304);
  a341=(a341*a560);
  a015=(a015*a313);
  a341=(a341+a015);
  a389=(a389-a341);
  a411=(a411*a456);
  a456=arg[6]? arg[6][223] : 0;
  a013=(a013*a456);
  a411=(a411+a013);
  a389=(a389-a411);
  a412=(a412*a516);
  a516=arg[6]? arg[6][228] : 0;
  a062=(a062*a516);
  a412=(a412+a062);
  a389=(a389-a412);
  a389=(a389/a413);
  a413=arg[6]? arg[6][215] : 0;
  a394=(a394*a413);
  a389=(a389-a394);
  if (res[1]!=0) res[1][38]=a389;
  a407=(a407*a002);
  a373=(a248*a373);
  a407=(a407+a373);
  a407=(a407/a252);
  a414=(a414*a270);
  a407=(a407-a414);
  a278=(a278*a002);
  a267=(a267?a273:0);
  a267=(a267+a522);
  a272=(-a272);
  a286=(a286?a272:0);
  a267=(a267+a286);
  a267=(a267-a282);
  a248=(a248*a267);
  a278=(a278+a248);
  a250=(a250*a278);
  a288=(a288*a269);
  a250=(a250+a288);
  a250=(a250/a252);
  a277=(a277*a270);
  a250=(a250-a277);
  a407=(a407-a250);
  a407=(a407/a415);
  a415=arg[6]? arg[6][253] : 0;
  a284=(a284*a415);
  a407=(a407-a284);
  if (res[1]!=0) res[1][39]=a407;
  return 0;
}

CASADI_SYMBOL_EXPORT int acceleration_tangent(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f0(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int acceleration_tangent_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void acceleration_tangent_release(int mem) {
}

CASADI_SYMBOL_EXPORT void acceleration_tangent_incref(void) {
}

CASADI_SYMBOL_EXPORT void acceleration_tangent_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int acceleration_tangent_n_in(void) { return 7;}

CASADI_SYMBOL_EXPORT casadi_int acceleration_tangent_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real acceleration_tangent_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* acceleration_tangent_name_in(casadi_int i) {
  switch (i) {
    case 0: return "q";
    case 1: return "q_dot";
    case 2: return "time";
    case 3: return "parameters";
    case 4: return "dq";
    case 5: return "dq_dot";
    case 6: return "dparameters";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* acceleration_tangent_name_out(casadi_int i) {
  switch (i) {
    case 0: return "q_ddot";
    case 1: return "dq_ddot";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* acceleration_tangent_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    case 2: return casadi_s1;
    case 3: return casadi_s2;
    case 4: return casadi_s3;
    case 5: return casadi_s3;
    case 6: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* acceleration_tangent_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int acceleration_tangent_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int acceleration_tangent_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* outputs_tangent:(q[10],q_dot[10],time,parameters[65],dq[10x4],dq_dot[10x4],dparameters[65x4])->(y[114],dy[114x4]) */
static int casadi_f1(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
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
  casadi_real a180, a181, a182, a183, a184, a185, a186, a187, a188, a189, a190, a191;
  casadi_real a192, a193, a194, a195, a196, a197, a198, a199, a200, a201, a202, a203;
  casadi_real a204, a205, a206, a207, a208, a209, a210, a211, a212, a213, a214, a215;
  casadi_real a216, a217, a218, a219, a220, a221, a222, a223, a224, a225, a226, a227;
  casadi_real a228, a229, a230, a231, a232, a233, a234, a235, a236, a237, a238, a239;
  casadi_real a240, a241, a242, a243, a244, a245, a246, a247, a248, a249, a250, a251;
  casadi_real a252, a253, a254, a255, a256, a257, a258, a259, a260, a261, a262, a263;
  casadi_real a264, a265, a266, a267, a268, a269, a270, a271, a272, a273, a274, a275;
  casadi_real a276, a277, a278, a279, a280, a281, a282, a283, a284, a285, a286, a287;
  casadi_real a288, a289, a290, a291, a292, a293, a294, a295, a296, a297, a298, a299;
  casadi_real a300, a301, a302, a303, a304, a305, a306, a307, a308, a309, a310, a311;
  casadi_real a312, a313, a314, a315, a316, a317, a318, a319, a320, a321, a322, a323;
  casadi_real a324, a325, a326, a327, a328, a329, a330, a331, a332, a333, a334, a335;
  casadi_real a336, a337, a338, a339, a340, a341, a342, a343, a344, a345, a346, a347;
  casadi_real a348, a349, a350, a351, a352, a353, a354, a355, a356, a357, a358, a359;
  casadi_real a360, a361, a362, a363, a364, a365, a366, a367, a368, a369, a370, a371;
  casadi_real a372, a373, a374, a375, a376, a377, a378, a379, a380, a381, a382, a383;
  casadi_real a384, a385, a386, a387, a388, a389, a390, a391, a392, a393, a394, a395;
  casadi_real a396, a397, a398, a399, a400, a401, a402, a403, a404, a405, a406, a407;
  casadi_real a408, a409, a410, a411, a412, a413, a414, a415, a416, a417, a418, a419;
  casadi_real a420, a421, a422, a423, a424, a425, a426, a427, a428, a429, a430, a431;
  casadi_real a432, a433, a434, a435, a436, a437, a438, a439, a440, a441, a442, a443;
  casadi_real a444, a445, a446, a447, a448, a449, a450, a451, a452, a453, a454, a455;
  casadi_real a456, a457, a458, a459, a460, a461, a462, a463, a464, a465, a466, a467;
  casadi_real a468, a469, a470, a471, a472, a473, a474, a475, a476, a477, a478, a479;
  casadi_real a480, a481, a482, a483, a484, a485, a486, a487, a488, a489, a490, a491;
  casadi_real a492, a493, a494, a495, a496, a497;
  a000=-4.6293735614364523e-01;
  a001=arg[3]? arg[3][46] : 0;
  a002=(a000*a001);
  a003=arg[3]? arg[3][37] : 0;
  a004=8.8888888888888884e-01;
  a005=pow(a003,a004);
  a006=(a002*a005);
  a007=0.;
  a008=-5.0000000000000000e-01;
  a009=arg[3]? arg[3][34] : 0;
  a009=(a008*a009);
  a010=arg[0]? arg[0][0] : 0;
  a011=arg[0]? arg[0][4] : 0;
  a011=(a010-a011);
  a012=arg[3]? arg[3][5] : 0;
  a013=arg[0]? arg[0][3] : 0;
  a014=(a012*a013);
  a014=(a011+a014);
  a015=arg[3]? arg[3][23] : 0;
  a016=arg[0]? arg[0][8] : 0;
  a017=(a015*a016);
  a014=(a014-a017);
  a017=arg[3]? arg[3][22] : 0;
  a018=arg[0]? arg[0][7] : 0;
  a019=(a017*a018);
  a014=(a014-a019);
  a020=9.0096886790241915e-01;
  a021=5.0000000000000000e-01;
  a022=arg[3]? arg[3][3] : 0;
  a023=(a021*a022);
  a024=arg[2]? arg[2][0] : 0;
  a023=(a023*a024);
  a025=1.;
  a026=arg[3]? arg[3][35] : 0;
  a027=arg[3]? arg[3][36] : 0;
  a026=(a026/a027);
  a028=(a025-a026);
  a029=(a023*a028);
  a030=cos(a029);
  a031=(a020*a030);
  a032=4.3388373911755812e-01;
  a029=sin(a029);
  a033=(a032*a029);
  a034=(a031+a033);
  a035=(a014*a034);
  a035=(a009+a035);
  a036=arg[0]? arg[0][1] : 0;
  a037=arg[0]? arg[0][5] : 0;
  a037=(a036-a037);
  a038=arg[0]? arg[0][6] : 0;
  a039=(a015*a038);
  a039=(a037+a039);
  a040=arg[3]? arg[3][21] : 0;
  a041=(a040*a018);
  a039=(a039+a041);
  a042=arg[0]? arg[0][2] : 0;
  a043=(a012*a042);
  a039=(a039-a043);
  a043=(a032*a030);
  a044=-9.0096886790241915e-01;
  a045=(a044*a029);
  a046=(a043+a045);
  a047=(a039*a046);
  a035=(a035+a047);
  a047=casadi_fmax(a007,a035);
  a048=1.1111111111111112e+00;
  a049=pow(a047,a048);
  a050=(a006*a049);
  a051=(a050*a034);
  a052=arg[3]? arg[3][39] : 0;
  a053=arg[1]? arg[1][0] : 0;
  a054=arg[1]? arg[1][4] : 0;
  a054=(a053-a054);
  a055=arg[1]? arg[1][3] : 0;
  a056=(a012*a055);
  a056=(a054+a056);
  a057=arg[1]? arg[1][8] : 0;
  a058=(a015*a057);
  a056=(a056-a058);
  a058=arg[1]? arg[1][7] : 0;
  a059=(a017*a058);
  a056=(a056-a059);
  a060=(a052*a056);
  a051=(a051-a060);
  a060=-4.3388373911755812e-01;
  a061=(a060*a029);
  a031=(a031+a061);
  a062=(a014*a031);
  a062=(a009+a062);
  a045=(a045-a043);
  a063=(a039*a045);
  a062=(a062+a063);
  a063=casadi_fmax(a007,a062);
  a064=pow(a063,a048);
  a065=(a006*a064);
  a066=(a065*a031);
  a051=(a051+a066);
  a066=6.2348980185873348e-01;
  a067=(a066*a030);
  a068=7.8183148246802980e-01;
  a069=(a068*a029);
  a070=(a067+a069);
  a071=(a014*a070);
  a071=(a009+a071);
  a072=(a068*a030);
  a073=-6.2348980185873348e-01;
  a074=(a073*a029);
  a075=(a072+a074);
  a076=(a039*a075);
  a071=(a071+a076);
  a076=casadi_fmax(a007,a071);
  a077=pow(a076,a048);
  a078=(a006*a077);
  a079=(a078*a070);
  a051=(a051+a079);
  a079=-7.8183148246802980e-01;
  a080=(a079*a029);
  a067=(a067+a080);
  a081=(a014*a067);
  a081=(a009+a081);
  a074=(a074-a072);
  a082=(a039*a074);
  a081=(a081+a082);
  a082=casadi_fmax(a007,a081);
  a083=pow(a082,a048);
  a084=(a006*a083);
  a085=(a084*a067);
  a051=(a051+a085);
  a085=2.2252093395631439e-01;
  a086=(a085*a030);
  a087=9.7492791218182362e-01;
  a088=(a087*a029);
  a089=(a086+a088);
  a090=(a014*a089);
  a090=(a009+a090);
  a091=(a087*a030);
  a092=-2.2252093395631439e-01;
  a093=(a092*a029);
  a094=(a091+a093);
  a095=(a039*a094);
  a090=(a090+a095);
  a095=casadi_fmax(a007,a090);
  a096=pow(a095,a048);
  a097=(a006*a096);
  a098=(a097*a089);
  a051=(a051+a098);
  a098=-9.7492791218182362e-01;
  a099=(a098*a029);
  a086=(a086+a099);
  a100=(a014*a086);
  a100=(a009+a100);
  a093=(a093-a091);
  a101=(a039*a093);
  a100=(a100+a101);
  a101=casadi_fmax(a007,a100);
  a102=pow(a101,a048);
  a103=(a006*a102);
  a104=(a103*a086);
  a051=(a051+a104);
  a104=(a044*a030);
  a033=(a033+a104);
  a105=(a014*a033);
  a105=(a009+a105);
  a106=(a020*a029);
  a107=(a106+a043);
  a108=(a039*a107);
  a105=(a105+a108);
  a108=casadi_fmax(a007,a105);
  a109=pow(a108,a048);
  a110=(a006*a109);
  a111=(a110*a033);
  a051=(a051+a111);
  a111=(a073*a030);
  a069=(a069+a111);
  a112=(a014*a069);
  a112=(a009+a112);
  a113=(a066*a029);
  a114=(a113+a072);
  a115=(a039*a114);
  a112=(a112+a115);
  a115=casadi_fmax(a007,a112);
  a116=pow(a115,a048);
  a117=(a006*a116);
  a118=(a117*a069);
  a051=(a051+a118);
  a118=(a092*a030);
  a088=(a088+a118);
  a119=(a014*a088);
  a119=(a009+a119);
  a120=(a085*a029);
  a121=(a120+a091);
  a122=(a039*a121);
  a119=(a119+a122);
  a122=casadi_fmax(a007,a119);
  a123=pow(a122,a048);
  a124=(a006*a123);
  a125=(a124*a088);
  a051=(a051+a125);
  a104=(a104+a061);
  a061=(a014*a104);
  a061=(a009+a061);
  a106=(a106-a043);
  a043=(a039*a106);
  a061=(a061+a043);
  a043=casadi_fmax(a007,a061);
  a125=pow(a043,a048);
  a126=(a006*a125);
  a127=(a126*a104);
  a051=(a051+a127);
  a111=(a111+a080);
  a080=(a014*a111);
  a080=(a009+a080);
  a113=(a113-a072);
  a072=(a039*a113);
  a080=(a080+a072);
  a072=casadi_fmax(a007,a080);
  a127=pow(a072,a048);
  a128=(a006*a127);
  a129=(a128*a111);
  a051=(a051+a129);
  a118=(a118+a099);
  a099=(a014*a118);
  a099=(a009+a099);
  a120=(a120-a091);
  a091=(a039*a120);
  a099=(a099+a091);
  a091=casadi_fmax(a007,a099);
  a129=pow(a091,a048);
  a130=(a006*a129);
  a131=(a130*a118);
  a051=(a051+a131);
  a131=(a014*a030);
  a132=(a009+a131);
  a133=(a039*a029);
  a132=(a132-a133);
  a134=casadi_fmax(a007,a132);
  a135=pow(a134,a048);
  a136=(a006*a135);
  a137=(a136*a030);
  a051=(a051+a137);
  a137=4.6293735614364523e-01;
  a001=(a137*a001);
  a138=(a001*a005);
  a009=(a009+a133);
  a009=(a009-a131);
  a131=casadi_fmax(a007,a009);
  a133=pow(a131,a048);
  a139=(a138*a133);
  a140=(a139*a030);
  a051=(a051+a140);
  if (res[0]!=0) res[0][0]=a051;
  a051=(a050*a046);
  a140=arg[1]? arg[1][1] : 0;
  a141=arg[1]? arg[1][5] : 0;
  a141=(a140-a141);
  a142=arg[1]? arg[1][6] : 0;
  a143=(a015*a142);
  a143=(a141+a143);
  a144=(a040*a058);
  a143=(a143+a144);
  a145=arg[1]? arg[1][2] : 0;
  a146=(a012*a145);
  a143=(a143-a146);
  a146=(a052*a143);
  a051=(a051-a146);
  a146=(a065*a045);
  a051=(a051+a146);
  a146=(a078*a075);
  a051=(a051+a146);
  a146=(a084*a074);
  a051=(a051+a146);
  a146=(a097*a094);
  a051=(a051+a146);
  a146=(a103*a093);
  a051=(a051+a146);
  a146=(a110*a107);
  a051=(a051+a146);
  a146=(a117*a114);
  a051=(a051+a146);
  a146=(a124*a121);
  a051=(a051+a146);
  a146=(a126*a106);
  a051=(a051+a146);
  a146=(a128*a113);
  a051=(a051+a146);
  a146=(a130*a120);
  a051=(a051+a146);
  a146=(a006*a133);
  a147=(a146*a029);
  a051=(a051+a147);
  a147=(a138*a135);
  a148=(a147*a029);
  a051=(a051+a148);
  if (res[0]!=0) res[0][1]=a051;
  if (res[0]!=0) res[0][2]=a147;
  a051=(a138*a049);
  if (res[0]!=0) res[0][3]=a051;
  a148=(a138*a077);
  if (res[0]!=0) res[0][4]=a148;
  a149=(a138*a096);
  if (res[0]!=0) res[0][5]=a149;
  a150=(a138*a123);
  if (res[0]!=0) res[0][6]=a150;
  a151=(a138*a116);
  if (res[0]!=0) res[0][7]=a151;
  a152=(a138*a109);
  if (res[0]!=0) res[0][8]=a152;
  if (res[0]!=0) res[0][9]=a139;
  a153=(a138*a125);
  if (res[0]!=0) res[0][10]=a153;
  a154=(a138*a127);
  if (res[0]!=0) res[0][11]=a154;
  a155=(a138*a129);
  if (res[0]!=0) res[0][12]=a155;
  a156=(a138*a102);
  if (res[0]!=0) res[0][13]=a156;
  a157=(a138*a083);
  if (res[0]!=0) res[0][14]=a157;
  a158=(a138*a064);
  if (res[0]!=0) res[0][15]=a158;
  a159=1.2500000000000000e-01;
  a160=(a159*a027);
  a161=arg[3]? arg[3][38] : 0;
  a162=(a160*a161);
  a163=casadi_sq(a022);
  a164=(a162*a163);
  a165=casadi_sq(a028);
  a166=(a164*a165);
  a167=(a147+a166);
  if (res[0]!=0) res[0][16]=a167;
  a051=(a051+a166);
  if (res[0]!=0) res[0][17]=a051;
  a148=(a148+a166);
  if (res[0]!=0) res[0][18]=a148;
  a149=(a149+a166);
  if (res[0]!=0) res[0][19]=a149;
  a150=(a150+a166);
  if (res[0]!=0) res[0][20]=a150;
  a151=(a151+a166);
  if (res[0]!=0) res[0][21]=a151;
  a152=(a152+a166);
  if (res[0]!=0) res[0][22]=a152;
  a152=(a139+a166);
  if (res[0]!=0) res[0][23]=a152;
  a153=(a153+a166);
  if (res[0]!=0) res[0][24]=a153;
  a154=(a154+a166);
  if (res[0]!=0) res[0][25]=a154;
  a155=(a155+a166);
  if (res[0]!=0) res[0][26]=a155;
  a156=(a156+a166);
  if (res[0]!=0) res[0][27]=a156;
  a157=(a157+a166);
  if (res[0]!=0) res[0][28]=a157;
  a158=(a158+a166);
  if (res[0]!=0) res[0][29]=a158;
  a158=(a008*a022);
  a158=(a158*a024);
  a166=(a158*a028);
  if (res[0]!=0) res[0][30]=a166;
  a157=4.4879895051282759e-01;
  a156=(a157+a166);
  if (res[0]!=0) res[0][31]=a156;
  a156=8.9759790102565518e-01;
  a155=(a156+a166);
  if (res[0]!=0) res[0][32]=a155;
  a155=1.3463968515384828e+00;
  a154=(a155+a166);
  if (res[0]!=0) res[0][33]=a154;
  a154=1.7951958020513104e+00;
  a153=(a154+a166);
  if (res[0]!=0) res[0][34]=a153;
  a153=2.2439947525641379e+00;
  a152=(a153+a166);
  if (res[0]!=0) res[0][35]=a152;
  a152=2.6927937030769655e+00;
  a151=(a152+a166);
  if (res[0]!=0) res[0][36]=a151;
  a151=3.1415926535897931e+00;
  a150=(a151+a166);
  if (res[0]!=0) res[0][37]=a150;
  a150=3.5903916041026207e+00;
  a149=(a150+a166);
  if (res[0]!=0) res[0][38]=a149;
  a149=4.0391905546154483e+00;
  a148=(a149+a166);
  if (res[0]!=0) res[0][39]=a148;
  a148=4.4879895051282759e+00;
  a051=(a148+a166);
  if (res[0]!=0) res[0][40]=a051;
  a051=4.9367884556411035e+00;
  a167=(a051+a166);
  if (res[0]!=0) res[0][41]=a167;
  a167=5.3855874061539311e+00;
  a168=(a167+a166);
  if (res[0]!=0) res[0][42]=a168;
  a168=5.8343863566667586e+00;
  a166=(a168+a166);
  if (res[0]!=0) res[0][43]=a166;
  a166=arg[3]? arg[3][43] : 0;
  a169=pow(a166,a004);
  a170=(a002*a169);
  a171=arg[3]? arg[3][40] : 0;
  a171=(a008*a171);
  a172=arg[3]? arg[3][4] : 0;
  a173=(a172-a015);
  a174=(a016*a173);
  a174=(a011+a174);
  a174=(a174-a019);
  a175=(a172-a012);
  a176=(a013*a175);
  a174=(a174-a176);
  a176=arg[3]? arg[3][41] : 0;
  a177=arg[3]? arg[3][42] : 0;
  a176=(a176/a177);
  a178=(a025-a176);
  a179=(a023*a178);
  a180=cos(a179);
  a181=(a020*a180);
  a179=sin(a179);
  a182=(a032*a179);
  a183=(a181+a182);
  a184=(a174*a183);
  a184=(a171+a184);
  a037=(a037+a041);
  a041=(a042*a175);
  a041=(a037+a041);
  a185=(a038*a173);
  a041=(a041-a185);
  a185=(a032*a180);
  a186=(a044*a179);
  a187=(a185+a186);
  a188=(a041*a187);
  a184=(a184+a188);
  a188=casadi_fmax(a007,a184);
  a189=pow(a188,a048);
  a190=(a170*a189);
  a191=(a190*a183);
  a192=arg[3]? arg[3][45] : 0;
  a193=(a057*a173);
  a054=(a054+a193);
  a054=(a054-a059);
  a059=(a055*a175);
  a054=(a054-a059);
  a059=(a192*a054);
  a191=(a191-a059);
  a059=(a060*a179);
  a181=(a181+a059);
  a193=(a174*a181);
  a193=(a171+a193);
  a186=(a186-a185);
  a194=(a041*a186);
  a193=(a193+a194);
  a194=casadi_fmax(a007,a193);
  a195=pow(a194,a048);
  a196=(a170*a195);
  a197=(a196*a181);
  a191=(a191+a197);
  a197=(a066*a180);
  a198=(a068*a179);
  a199=(a197+a198);
  a200=(a174*a199);
  a200=(a171+a200);
  a201=(a068*a180);
  a202=(a073*a179);
  a203=(a201+a202);
  a204=(a041*a203);
  a200=(a200+a204);
  a204=casadi_fmax(a007,a200);
  a205=pow(a204,a048);
  a206=(a170*a205);
  a207=(a206*a199);
  a191=(a191+a207);
  a207=(a079*a179);
  a197=(a197+a207);
  a208=(a174*a197);
  a208=(a171+a208);
  a202=(a202-a201);
  a209=(a041*a202);
  a208=(a208+a209);
  a209=casadi_fmax(a007,a208);
  a210=pow(a209,a048);
  a211=(a170*a210);
  a212=(a211*a197);
  a191=(a191+a212);
  a212=(a085*a180);
  a213=(a087*a179);
  a214=(a212+a213);
  a215=(a174*a214);
  a215=(a171+a215);
  a216=(a087*a180);
  a217=(a092*a179);
  a218=(a216+a217);
  a219=(a041*a218);
  a215=(a215+a219);
  a219=casadi_fmax(a007,a215);
  a220=pow(a219,a048);
  a221=(a170*a220);
  a222=(a221*a214);
  a191=(a191+a222);
  a222=(a098*a179);
  a212=(a212+a222);
  a223=(a174*a212);
  a223=(a171+a223);
  a217=(a217-a216);
  a224=(a041*a217);
  a223=(a223+a224);
  a224=casadi_fmax(a007,a223);
  a225=pow(a224,a048);
  a226=(a170*a225);
  a227=(a226*a212);
  a191=(a191+a227);
  a227=(a044*a180);
  a182=(a182+a227);
  a228=(a174*a182);
  a228=(a171+a228);
  a229=(a020*a179);
  a230=(a229+a185);
  a231=(a041*a230);
  a228=(a228+a231);
  a231=casadi_fmax(a007,a228);
  a232=pow(a231,a048);
  a233=(a170*a232);
  a234=(a233*a182);
  a191=(a191+a234);
  a234=(a073*a180);
  a198=(a198+a234);
  a235=(a174*a198);
  a235=(a171+a235);
  a236=(a066*a179);
  a237=(a236+a201);
  a238=(a041*a237);
  a235=(a235+a238);
  a238=casadi_fmax(a007,a235);
  a239=pow(a238,a048);
  a240=(a170*a239);
  a241=(a240*a198);
  a191=(a191+a241);
  a241=(a092*a180);
  a213=(a213+a241);
  a242=(a174*a213);
  a242=(a171+a242);
  a243=(a085*a179);
  a244=(a243+a216);
  a245=(a041*a244);
  a242=(a242+a245);
  a245=casadi_fmax(a007,a242);
  a246=pow(a245,a048);
  a247=(a170*a246);
  a248=(a247*a213);
  a191=(a191+a248);
  a227=(a227+a059);
  a059=(a174*a227);
  a059=(a171+a059);
  a229=(a229-a185);
  a185=(a041*a229);
  a059=(a059+a185);
  a185=casadi_fmax(a007,a059);
  a248=pow(a185,a048);
  a249=(a170*a248);
  a250=(a249*a227);
  a191=(a191+a250);
  a234=(a234+a207);
  a207=(a174*a234);
  a207=(a171+a207);
  a236=(a236-a201);
  a201=(a041*a236);
  a207=(a207+a201);
  a201=casadi_fmax(a007,a207);
  a250=pow(a201,a048);
  a251=(a170*a250);
  a252=(a251*a234);
  a191=(a191+a252);
  a241=(a241+a222);
  a222=(a174*a241);
  a222=(a171+a222);
  a243=(a243-a216);
  a216=(a041*a243);
  a222=(a222+a216);
  a216=casadi_fmax(a007,a222);
  a252=pow(a216,a048);
  a253=(a170*a252);
  a254=(a253*a241);
  a191=(a191+a254);
  a254=(a174*a180);
  a255=(a171+a254);
  a256=(a041*a179);
  a255=(a255-a256);
  a257=casadi_fmax(a007,a255);
  a258=pow(a257,a048);
  a259=(a170*a258);
  a260=(a259*a180);
  a191=(a191+a260);
  a260=(a001*a169);
  a171=(a171+a256);
  a171=(a171-a254);
  a254=casadi_fmax(a007,a171);
  a256=pow(a254,a048);
  a261=(a260*a256);
  a262=(a261*a180);
  a191=(a191+a262);
  if (res[0]!=0) res[0][44]=a191;
  a191=(a190*a187);
  a141=(a141+a144);
  a144=(a145*a175);
  a141=(a141+a144);
  a144=(a142*a173);
  a141=(a141-a144);
  a144=(a192*a141);
  a191=(a191-a144);
  a144=(a196*a186);
  a191=(a191+a144);
  a144=(a206*a203);
  a191=(a191+a144);
  a144=(a211*a202);
  a191=(a191+a144);
  a144=(a221*a218);
  a191=(a191+a144);
  a144=(a226*a217);
  a191=(a191+a144);
  a144=(a233*a230);
  a191=(a191+a144);
  a144=(a240*a237);
  a191=(a191+a144);
  a144=(a247*a244);
  a191=(a191+a144);
  a144=(a249*a229);
  a191=(a191+a144);
  a144=(a251*a236);
  a191=(a191+a144);
  a144=(a253*a243);
  a191=(a191+a144);
  a144=(a170*a256);
  a262=(a144*a179);
  a191=(a191+a262);
  a262=(a260*a258);
  a263=(a262*a179);
  a191=(a191+a263);
  if (res[0]!=0) res[0][45]=a191;
  if (res[0]!=0) res[0][46]=a262;
  a191=(a260*a189);
  if (res[0]!=0) res[0][47]=a191;
  a263=(a260*a205);
  if (res[0]!=0) res[0][48]=a263;
  a264=(a260*a220);
  if (res[0]!=0) res[0][49]=a264;
  a265=(a260*a246);
  if (res[0]!=0) res[0][50]=a265;
  a266=(a260*a239);
  if (res[0]!=0) res[0][51]=a266;
  a267=(a260*a232);
  if (res[0]!=0) res[0][52]=a267;
  if (res[0]!=0) res[0][53]=a261;
  a268=(a260*a248);
  if (res[0]!=0) res[0][54]=a268;
  a269=(a260*a250);
  if (res[0]!=0) res[0][55]=a269;
  a270=(a260*a252);
  if (res[0]!=0) res[0][56]=a270;
  a271=(a260*a225);
  if (res[0]!=0) res[0][57]=a271;
  a272=(a260*a210);
  if (res[0]!=0) res[0][58]=a272;
  a273=(a260*a195);
  if (res[0]!=0) res[0][59]=a273;
  a274=(a159*a177);
  a275=arg[3]? arg[3][44] : 0;
  a276=(a274*a275);
  a277=(a276*a163);
  a278=casadi_sq(a178);
  a279=(a277*a278);
  a280=(a262+a279);
  if (res[0]!=0) res[0][60]=a280;
  a191=(a191+a279);
  if (res[0]!=0) res[0][61]=a191;
  a263=(a263+a279);
  if (res[0]!=0) res[0][62]=a263;
  a264=(a264+a279);
  if (res[0]!=0) res[0][63]=a264;
  a265=(a265+a279);
  if (res[0]!=0) res[0][64]=a265;
  a266=(a266+a279);
  if (res[0]!=0) res[0][65]=a266;
  a267=(a267+a279);
  if (res[0]!=0) res[0][66]=a267;
  a267=(a261+a279);
  if (res[0]!=0) res[0][67]=a267;
  a268=(a268+a279);
  if (res[0]!=0) res[0][68]=a268;
  a269=(a269+a279);
  if (res[0]!=0) res[0][69]=a269;
  a270=(a270+a279);
  if (res[0]!=0) res[0][70]=a270;
  a271=(a271+a279);
  if (res[0]!=0) res[0][71]=a271;
  a272=(a272+a279);
  if (res[0]!=0) res[0][72]=a272;
  a273=(a273+a279);
  if (res[0]!=0) res[0][73]=a273;
  a273=(a158*a178);
  if (res[0]!=0) res[0][74]=a273;
  a157=(a157+a273);
  if (res[0]!=0) res[0][75]=a157;
  a156=(a156+a273);
  if (res[0]!=0) res[0][76]=a156;
  a155=(a155+a273);
  if (res[0]!=0) res[0][77]=a155;
  a154=(a154+a273);
  if (res[0]!=0) res[0][78]=a154;
  a153=(a153+a273);
  if (res[0]!=0) res[0][79]=a153;
  a152=(a152+a273);
  if (res[0]!=0) res[0][80]=a152;
  a152=(a151+a273);
  if (res[0]!=0) res[0][81]=a152;
  a150=(a150+a273);
  if (res[0]!=0) res[0][82]=a150;
  a149=(a149+a273);
  if (res[0]!=0) res[0][83]=a149;
  a148=(a148+a273);
  if (res[0]!=0) res[0][84]=a148;
  a051=(a051+a273);
  if (res[0]!=0) res[0][85]=a051;
  a167=(a167+a273);
  if (res[0]!=0) res[0][86]=a167;
  a168=(a168+a273);
  if (res[0]!=0) res[0][87]=a168;
  a168=arg[0]? arg[0][9] : 0;
  a273=arg[3]? arg[3][48] : 0;
  a167=(a168*a273);
  a051=arg[3]? arg[3][50] : 0;
  a148=(a167*a051);
  a149=arg[3]? arg[3][47] : 0;
  a148=(a148/a149);
  a150=arg[3]? arg[3][59] : 0;
  a152=(a148-a150);
  a153=arg[3]? arg[3][55] : 0;
  a152=(a152-a153);
  a154=arg[3]? arg[3][6] : 0;
  a172=(a172+a154);
  a172=(a172-a012);
  a154=(a013*a172);
  a010=(a010-a154);
  a154=arg[3]? arg[3][49] : 0;
  a155=sin(a154);
  a156=(a010*a155);
  a152=(a152+a156);
  a157=arg[3]? arg[3][60] : 0;
  a279=arg[3]? arg[3][61] : 0;
  a272=(a149*a022);
  a272=(a272*a024);
  a279=(a279+a272);
  a271=sin(a279);
  a270=(a157*a271);
  a152=(a152-a270);
  a270=(a042*a172);
  a036=(a036+a270);
  a154=cos(a154);
  a270=(a036*a154);
  a152=(a152-a270);
  a269=casadi_fmax(a007,a152);
  a268=(a007<a269);
  a267=arg[3]? arg[3][54] : 0;
  a266=arg[1]? arg[1][9] : 0;
  a265=(a266*a273);
  a264=(a265*a051);
  a264=(a264/a149);
  a263=(a055*a172);
  a053=(a053-a263);
  a263=(a053*a155);
  a191=(a264+a263);
  a280=(a145*a172);
  a140=(a140+a280);
  a280=(a140*a154);
  a191=(a191-a280);
  a281=(a267*a191);
  a281=(a268?a281:0);
  a282=arg[3]? arg[3][57] : 0;
  a283=(a025+a282);
  a284=(a021*a149);
  a284=(a284*a022);
  a284=(a284*a024);
  a284=(a284/a151);
  a282=(a282+a284);
  a282=floor(a282);
  a283=(a283-a282);
  a283=(a283+a284);
  a284=arg[3]? arg[3][53] : 0;
  a283=(a283<a284);
  a284=arg[3]? arg[3][52] : 0;
  a284=(a283?a284:0);
  a282=(!a283);
  a285=arg[3]? arg[3][51] : 0;
  a285=(a282?a285:0);
  a284=(a284+a285);
  a285=(a269*a284);
  a281=(a281+a285);
  a150=(a150+a153);
  a150=(a150+a148);
  a150=(a156-a150);
  a150=(a150+a270);
  a153=arg[3]? arg[3][62] : 0;
  a285=arg[3]? arg[3][63] : 0;
  a285=(a285+a272);
  a272=sin(a285);
  a286=(a153*a272);
  a150=(a150-a286);
  a286=casadi_fmax(a007,a150);
  a287=(a007<a286);
  a263=(a263-a264);
  a263=(a263+a280);
  a280=(a267*a263);
  a280=(-a280);
  a280=(a287?a280:0);
  a281=(a281+a280);
  a280=(a286*a284);
  a281=(a281-a280);
  if (res[0]!=0) res[0][88]=a281;
  if (res[0]!=0) res[0][89]=a284;
  a156=(a148+a156);
  a156=(a156-a270);
  if (res[0]!=0) res[0][90]=a156;
  a156=arg[3]? arg[3][0] : 0;
  a270=(a156*a163);
  a281=(a012-a015);
  a280=(a016*a281);
  a011=(a011+a280);
  a280=(a011-a019);
  a288=arg[3]? arg[3][7] : 0;
  a289=arg[3]? arg[3][8] : 0;
  a290=(a022*a024);
  a289=(a289+a290);
  a290=sin(a289);
  a291=(a288*a290);
  a280=(a280+a291);
  a292=(a270*a280);
  if (res[0]!=0) res[0][91]=a292;
  a292=(a038*a281);
  a293=(a037-a292);
  a289=cos(a289);
  a294=(a288*a289);
  a293=(a293+a294);
  a295=(a270*a293);
  if (res[0]!=0) res[0][92]=a295;
  if (res[0]!=0) res[0][93]=a280;
  if (res[0]!=0) res[0][94]=a293;
  a295=casadi_sq(a280);
  a296=casadi_sq(a293);
  a295=(a295+a296);
  a295=sqrt(a295);
  if (res[0]!=0) res[0][95]=a295;
  a296=arg[3]? arg[3][9] : 0;
  a297=(a296-a295);
  if (res[0]!=0) res[0][96]=a297;
  a297=arg[3]? arg[3][64] : 0;
  a298=(a297*a156);
  a299=(a298*a295);
  a300=(a299*a290);
  if (res[0]!=0) res[0][97]=a300;
  a300=arg[3]? arg[3][10] : 0;
  a300=(a151*a300);
  a301=arg[3]? arg[3][11] : 0;
  a302=(a300*a301);
  a303=arg[3]? arg[3][12] : 0;
  a304=casadi_sq(a303);
  a305=(a302*a304);
  a306=arg[3]? arg[3][14] : 0;
  a305=(a305/a306);
  a307=4.;
  a308=(a305/a307);
  a309=(a306/a296);
  a310=casadi_sq(a309);
  a311=9.0249999999999997e-01;
  a011=(a011+a291);
  a011=(a011-a019);
  a019=casadi_sq(a011);
  a037=(a037+a294);
  a037=(a037-a292);
  a292=casadi_sq(a037);
  a019=(a019+a292);
  a292=casadi_sq(a296);
  a294=(a019/a292);
  a291=(a311*a294);
  a312=casadi_fmax(a311,a294);
  a291=(a291/a312);
  a313=(a025-a291);
  a310=(a310/a313);
  a314=sqrt(a313);
  a025=(a025+a314);
  a315=(a310/a025);
  a316=(1./a025);
  a317=casadi_sq(a316);
  a318=(a291*a317);
  a319=casadi_sq(a318);
  a320=(a318+a319);
  a321=(a319*a318);
  a320=(a320+a321);
  a322=(a321*a318);
  a320=(a320+a322);
  a323=(a322*a318);
  a320=(a320+a323);
  a324=(a323*a318);
  a325=(a320+a324);
  a326=(a324*a318);
  a325=(a325+a326);
  a327=(a326*a318);
  a328=(a325+a327);
  a329=(a327*a318);
  a328=(a328+a329);
  a328=(a307*a328);
  a328=(a307+a328);
  a329=(a315*a328);
  a330=(a308*a329);
  a331=9.4999999999999996e-01;
  a332=sqrt(a312);
  a331=(a331/a332);
  a333=(a331*a011);
  a333=(a333/a296);
  a334=(a330*a333);
  a335=8.;
  a336=(a305/a335);
  a337=(a317/a025);
  a338=(a310*a337);
  a325=(a307*a325);
  a335=(a335+a325);
  a325=(a338*a335);
  a339=(a336*a325);
  a340=arg[3]? arg[3][13] : 0;
  a340=(2.*a340);
  a341=cos(a340);
  a342=(a339*a341);
  a343=(2.*a022);
  a344=(a343*a024);
  a344=(2.*a344);
  a345=sin(a344);
  a346=(a331*a037);
  a346=(a346/a296);
  a347=casadi_sq(a346);
  a348=casadi_sq(a333);
  a347=(a347-a348);
  a348=(a347*a346);
  a349=(a346*a333);
  a349=(2.*a349);
  a350=(a349*a333);
  a348=(a348-a350);
  a350=(a345*a348);
  a344=cos(a344);
  a351=(a347*a333);
  a352=(a349*a346);
  a351=(a351+a352);
  a352=(a344*a351);
  a350=(a350-a352);
  a352=(a342*a350);
  a334=(a334+a352);
  a340=sin(a340);
  a352=(a339*a340);
  a353=(a344*a348);
  a354=(a345*a351);
  a353=(a353+a354);
  a354=(a352*a353);
  a334=(a334-a354);
  a354=casadi_sq(a317);
  a354=(a354/a025);
  a355=(a310*a354);
  a356=12.;
  a320=(a307*a320);
  a356=(a356+a320);
  a320=(a355*a356);
  a357=(a336*a320);
  a358=(a357*a341);
  a359=(a348*a346);
  a360=(a351*a333);
  a359=(a359-a360);
  a360=(a359*a346);
  a361=(a348*a333);
  a362=(a351*a346);
  a361=(a361+a362);
  a362=(a361*a333);
  a360=(a360-a362);
  a362=(a345*a360);
  a363=(a359*a333);
  a364=(a361*a346);
  a363=(a363+a364);
  a364=(a344*a363);
  a362=(a362-a364);
  a364=(a358*a362);
  a334=(a334-a364);
  a364=(a357*a340);
  a365=(a344*a360);
  a366=(a345*a363);
  a365=(a365+a366);
  a366=(a364*a365);
  a334=(a334+a366);
  a334=(a334/a331);
  if (res[0]!=0) res[0][98]=a334;
  a366=(a330*a346);
  a367=(a342*a353);
  a366=(a366+a367);
  a367=(a352*a350);
  a366=(a366+a367);
  a367=(a358*a365);
  a366=(a366+a367);
  a367=(a364*a362);
  a366=(a366+a367);
  a366=(a366/a331);
  if (res[0]!=0) res[0][99]=a366;
  a367=sqrt(a294);
  a368=(a331*a367);
  a369=(a330*a368);
  a369=(a369/a331);
  if (res[0]!=0) res[0][100]=a369;
  a370=casadi_sq(a368);
  a371=(a368*a370);
  a372=(a342*a371);
  a372=(a372/a331);
  if (res[0]!=0) res[0][101]=a372;
  a373=(a352*a371);
  a373=(a373/a331);
  if (res[0]!=0) res[0][102]=a373;
  a374=casadi_sq(a370);
  a375=(a368*a374);
  a376=(a358*a375);
  a376=(a376/a331);
  if (res[0]!=0) res[0][103]=a376;
  a377=(a364*a375);
  a377=(a377/a331);
  if (res[0]!=0) res[0][104]=a377;
  a378=arg[3]? arg[3][15] : 0;
  a379=(a011*a378);
  a380=casadi_fmax(a292,a019);
  a380=sqrt(a380);
  a381=(a380-a296);
  a382=casadi_fmax(a007,a381);
  a383=(a379*a382);
  a383=(a383/a380);
  a384=(a037*a378);
  a385=arg[3]? arg[3][16] : 0;
  a386=(a384*a385);
  a387=(a386*a382);
  a388=casadi_sign(a022);
  a387=(a387*a388);
  a387=(a387/a380);
  a389=(a383+a387);
  a389=(-a389);
  if (res[0]!=0) res[0][105]=a389;
  a389=(a379*a385);
  a390=(a389*a382);
  a390=(a390*a388);
  a390=(a390/a380);
  a391=(a384*a382);
  a391=(a391/a380);
  a392=(a390-a391);
  if (res[0]!=0) res[0][106]=a392;
  a392=(a378*a382);
  if (res[0]!=0) res[0][107]=a392;
  if (res[0]!=0) res[0][108]=a010;
  if (res[0]!=0) res[0][109]=a036;
  if (res[0]!=0) res[0][110]=a014;
  if (res[0]!=0) res[0][111]=a039;
  if (res[0]!=0) res[0][112]=a174;
  if (res[0]!=0) res[0][113]=a041;
  a392=arg[6]? arg[6][46] : 0;
  a393=(a000*a392);
  a394=(a005*a393);
  a395=-1.1111111111111116e-01;
  a003=pow(a003,a395);
  a003=(a004*a003);
  a396=arg[6]? arg[6][37] : 0;
  a396=(a003*a396);
  a397=(a002*a396);
  a394=(a394+a397);
  a397=(a049*a394);
  a398=1.1111111111111116e-01;
  a047=pow(a047,a398);
  a047=(a048*a047);
  a399=(a007<=a035);
  a035=(a035<=a007);
  a035=(a035+a399);
  a399=(a399/a035);
  a035=arg[6]? arg[6][34] : 0;
  a035=(a008*a035);
  a400=arg[4]? arg[4][0] : 0;
  a401=arg[4]? arg[4][4] : 0;
  a401=(a400-a401);
  a402=arg[6]? arg[6][5] : 0;
  a403=(a013*a402);
  a404=arg[4]? arg[4][3] : 0;
  a405=(a012*a404);
  a403=(a403+a405);
  a403=(a401+a403);
  a405=arg[6]? arg[6][23] : 0;
  a406=(a016*a405);
  a407=arg[4]? arg[4][8] : 0;
  a408=(a015*a407);
  a406=(a406+a408);
  a403=(a403-a406);
  a406=arg[6]? arg[6][22] : 0;
  a408=(a018*a406);
  a409=arg[4]? arg[4][7] : 0;
  a410=(a017*a409);
  a408=(a408+a410);
  a403=(a403-a408);
  a410=(a034*a403);
  a411=arg[6]? arg[6][3] : 0;
  a412=(a021*a411);
  a412=(a024*a412);
  a413=(a028*a412);
  a414=arg[6]? arg[6][35] : 0;
  a414=(a414/a027);
  a026=(a026/a027);
  a415=arg[6]? arg[6][36] : 0;
  a416=(a026*a415);
  a414=(a414-a416);
  a416=(a023*a414);
  a413=(a413-a416);
  a416=(a030*a413);
  a417=(a032*a416);
  a413=(a029*a413);
  a418=(a020*a413);
  a419=(a417-a418);
  a420=(a014*a419);
  a410=(a410+a420);
  a410=(a035+a410);
  a420=arg[4]? arg[4][1] : 0;
  a421=arg[4]? arg[4][5] : 0;
  a421=(a420-a421);
  a422=(a038*a405);
  a423=arg[4]? arg[4][6] : 0;
  a424=(a015*a423);
  a422=(a422+a424);
  a422=(a421+a422);
  a424=arg[6]? arg[6][21] : 0;
  a425=(a018*a424);
  a409=(a040*a409);
  a425=(a425+a409);
  a422=(a422+a425);
  a409=(a042*a402);
  a426=arg[4]? arg[4][2] : 0;
  a427=(a012*a426);
  a409=(a409+a427);
  a422=(a422-a409);
  a409=(a046*a422);
  a427=(a044*a416);
  a428=(a032*a413);
  a429=(a427-a428);
  a430=(a039*a429);
  a409=(a409+a430);
  a410=(a410+a409);
  a410=(a399*a410);
  a410=(a047*a410);
  a409=(a006*a410);
  a397=(a397+a409);
  a409=(a034*a397);
  a419=(a050*a419);
  a409=(a409+a419);
  a419=arg[6]? arg[6][39] : 0;
  a430=(a056*a419);
  a431=arg[5]? arg[5][0] : 0;
  a432=arg[5]? arg[5][4] : 0;
  a432=(a431-a432);
  a433=(a055*a402);
  a434=arg[5]? arg[5][3] : 0;
  a435=(a012*a434);
  a433=(a433+a435);
  a433=(a432+a433);
  a435=(a057*a405);
  a436=arg[5]? arg[5][8] : 0;
  a437=(a015*a436);
  a435=(a435+a437);
  a433=(a433-a435);
  a406=(a058*a406);
  a435=arg[5]? arg[5][7] : 0;
  a437=(a017*a435);
  a406=(a406+a437);
  a433=(a433-a406);
  a433=(a052*a433);
  a430=(a430+a433);
  a409=(a409-a430);
  a430=(a064*a394);
  a063=pow(a063,a398);
  a063=(a048*a063);
  a433=(a007<=a062);
  a062=(a062<=a007);
  a062=(a062+a433);
  a433=(a433/a062);
  a062=(a031*a403);
  a437=(a060*a416);
  a418=(a437-a418);
  a438=(a014*a418);
  a062=(a062+a438);
  a062=(a035+a062);
  a438=(a045*a422);
  a427=(a427+a428);
  a439=(a039*a427);
  a438=(a438+a439);
  a062=(a062+a438);
  a062=(a433*a062);
  a062=(a063*a062);
  a438=(a006*a062);
  a430=(a430+a438);
  a438=(a031*a430);
  a418=(a065*a418);
  a438=(a438+a418);
  a409=(a409+a438);
  a438=(a077*a394);
  a076=pow(a076,a398);
  a076=(a048*a076);
  a418=(a007<=a071);
  a071=(a071<=a007);
  a071=(a071+a418);
  a418=(a418/a071);
  a071=(a070*a403);
  a439=(a068*a416);
  a440=(a066*a413);
  a441=(a439-a440);
  a442=(a014*a441);
  a071=(a071+a442);
  a071=(a035+a071);
  a442=(a075*a422);
  a443=(a073*a416);
  a444=(a068*a413);
  a445=(a443-a444);
  a446=(a039*a445);
  a442=(a442+a446);
  a071=(a071+a442);
  a071=(a418*a071);
  a071=(a076*a071);
  a442=(a006*a071);
  a438=(a438+a442);
  a442=(a070*a438);
  a441=(a078*a441);
  a442=(a442+a441);
  a409=(a409+a442);
  a442=(a083*a394);
  a082=pow(a082,a398);
  a082=(a048*a082);
  a441=(a007<=a081);
  a081=(a081<=a007);
  a081=(a081+a441);
  a441=(a441/a081);
  a081=(a067*a403);
  a446=(a079*a416);
  a440=(a446-a440);
  a447=(a014*a440);
  a081=(a081+a447);
  a081=(a035+a081);
  a447=(a074*a422);
  a443=(a443+a444);
  a448=(a039*a443);
  a447=(a447+a448);
  a081=(a081+a447);
  a081=(a441*a081);
  a081=(a082*a081);
  a447=(a006*a081);
  a442=(a442+a447);
  a447=(a067*a442);
  a440=(a084*a440);
  a447=(a447+a440);
  a409=(a409+a447);
  a447=(a096*a394);
  a095=pow(a095,a398);
  a095=(a048*a095);
  a440=(a007<=a090);
  a090=(a090<=a007);
  a090=(a090+a440);
  a440=(a440/a090);
  a090=(a089*a403);
  a448=(a087*a416);
  a449=(a085*a413);
  a450=(a448-a449);
  a451=(a014*a450);
  a090=(a090+a451);
  a090=(a035+a090);
  a451=(a094*a422);
  a452=(a092*a416);
  a453=(a087*a413);
  a454=(a452-a453);
  a455=(a039*a454);
  a451=(a451+a455);
  a090=(a090+a451);
  a090=(a440*a090);
  a090=(a095*a090);
  a451=(a006*a090);
  a447=(a447+a451);
  a451=(a089*a447);
  a450=(a097*a450);
  a451=(a451+a450);
  a409=(a409+a451);
  a451=(a102*a394);
  a101=pow(a101,a398);
  a101=(a048*a101);
  a450=(a007<=a100);
  a100=(a100<=a007);
  a100=(a100+a450);
  a450=(a450/a100);
  a100=(a086*a403);
  a455=(a098*a416);
  a449=(a455-a449);
  a456=(a014*a449);
  a100=(a100+a456);
  a100=(a035+a100);
  a456=(a093*a422);
  a452=(a452+a453);
  a457=(a039*a452);
  a456=(a456+a457);
  a100=(a100+a456);
  a100=(a450*a100);
  a100=(a101*a100);
  a456=(a006*a100);
  a451=(a451+a456);
  a456=(a086*a451);
  a449=(a103*a449);
  a456=(a456+a449);
  a409=(a409+a456);
  a456=(a109*a394);
  a108=pow(a108,a398);
  a108=(a048*a108);
  a449=(a007<=a105);
  a105=(a105<=a007);
  a105=(a105+a449);
  a449=(a449/a105);
  a105=(a033*a403);
  a457=(a044*a413);
  a417=(a417-a457);
  a458=(a014*a417);
  a105=(a105+a458);
  a105=(a035+a105);
  a458=(a107*a422);
  a459=(a020*a416);
  a460=(a459-a428);
  a461=(a039*a460);
  a458=(a458+a461);
  a105=(a105+a458);
  a105=(a449*a105);
  a105=(a108*a105);
  a458=(a006*a105);
  a456=(a456+a458);
  a458=(a033*a456);
  a417=(a110*a417);
  a458=(a458+a417);
  a409=(a409+a458);
  a458=(a116*a394);
  a115=pow(a115,a398);
  a115=(a048*a115);
  a417=(a007<=a112);
  a112=(a112<=a007);
  a112=(a112+a417);
  a417=(a417/a112);
  a112=(a069*a403);
  a461=(a073*a413);
  a439=(a439-a461);
  a462=(a014*a439);
  a112=(a112+a462);
  a112=(a035+a112);
  a462=(a114*a422);
  a463=(a066*a416);
  a464=(a463-a444);
  a465=(a039*a464);
  a462=(a462+a465);
  a112=(a112+a462);
  a112=(a417*a112);
  a112=(a115*a112);
  a462=(a006*a112);
  a458=(a458+a462);
  a462=(a069*a458);
  a439=(a117*a439);
  a462=(a462+a439);
  a409=(a409+a462);
  a462=(a123*a394);
  a122=pow(a122,a398);
  a122=(a048*a122);
  a439=(a007<=a119);
  a119=(a119<=a007);
  a119=(a119+a439);
  a439=(a439/a119);
  a119=(a088*a403);
  a465=(a092*a413);
  a448=(a448-a465);
  a466=(a014*a448);
  a119=(a119+a466);
  a119=(a035+a119);
  a466=(a121*a422);
  a467=(a085*a416);
  a468=(a467-a453);
  a469=(a039*a468);
  a466=(a466+a469);
  a119=(a119+a466);
  a119=(a439*a119);
  a119=(a122*a119);
  a466=(a006*a119);
  a462=(a462+a466);
  a466=(a088*a462);
  a448=(a124*a448);
  a466=(a466+a448);
  a409=(a409+a466);
  a466=(a125*a394);
  a043=pow(a043,a398);
  a043=(a048*a043);
  a448=(a007<=a061);
  a061=(a061<=a007);
  a061=(a061+a448);
  a448=(a448/a061);
  a061=(a104*a403);
  a437=(a437-a457);
  a457=(a014*a437);
  a061=(a061+a457);
  a061=(a035+a061);
  a457=(a106*a422);
  a459=(a459+a428);
  a428=(a039*a459);
  a457=(a457+a428);
  a061=(a061+a457);
  a061=(a448*a061);
  a061=(a043*a061);
  a457=(a006*a061);
  a466=(a466+a457);
  a457=(a104*a466);
  a437=(a126*a437);
  a457=(a457+a437);
  a409=(a409+a457);
  a457=(a127*a394);
  a072=pow(a072,a398);
  a072=(a048*a072);
  a437=(a007<=a080);
  a080=(a080<=a007);
  a080=(a080+a437);
  a437=(a437/a080);
  a080=(a111*a403);
  a446=(a446-a461);
  a461=(a014*a446);
  a080=(a080+a461);
  a080=(a035+a080);
  a461=(a113*a422);
  a463=(a463+a444);
  a444=(a039*a463);
  a461=(a461+a444);
  a080=(a080+a461);
  a080=(a437*a080);
  a080=(a072*a080);
  a461=(a006*a080);
  a457=(a457+a461);
  a461=(a111*a457);
  a446=(a128*a446);
  a461=(a461+a446);
  a409=(a409+a461);
  a461=(a129*a394);
  a091=pow(a091,a398);
  a091=(a048*a091);
  a446=(a007<=a099);
  a099=(a099<=a007);
  a099=(a099+a446);
  a446=(a446/a099);
  a099=(a118*a403);
  a455=(a455-a465);
  a465=(a014*a455);
  a099=(a099+a465);
  a099=(a035+a099);
  a465=(a120*a422);
  a467=(a467+a453);
  a453=(a039*a467);
  a465=(a465+a453);
  a099=(a099+a465);
  a099=(a446*a099);
  a099=(a091*a099);
  a465=(a006*a099);
  a461=(a461+a465);
  a465=(a118*a461);
  a455=(a130*a455);
  a465=(a465+a455);
  a409=(a409+a465);
  a465=(a135*a394);
  a134=pow(a134,a398);
  a134=(a048*a134);
  a455=(a007<=a132);
  a132=(a132<=a007);
  a132=(a132+a455);
  a455=(a455/a132);
  a132=(a030*a403);
  a453=(a014*a413);
  a132=(a132-a453);
  a453=(a035+a132);
  a444=(a029*a422);
  a428=(a039*a416);
  a444=(a444+a428);
  a453=(a453-a444);
  a453=(a455*a453);
  a453=(a134*a453);
  a428=(a006*a453);
  a465=(a465+a428);
  a465=(a030*a465);
  a428=(a136*a413);
  a465=(a465-a428);
  a409=(a409+a465);
  a392=(a137*a392);
  a465=(a005*a392);
  a396=(a001*a396);
  a465=(a465+a396);
  a396=(a133*a465);
  a131=pow(a131,a398);
  a131=(a048*a131);
  a428=(a007<=a009);
  a009=(a009<=a007);
  a009=(a009+a428);
  a428=(a428/a009);
  a035=(a035+a444);
  a035=(a035-a132);
  a035=(a428*a035);
  a035=(a131*a035);
  a132=(a138*a035);
  a396=(a396+a132);
  a132=(a030*a396);
  a413=(a139*a413);
  a132=(a132-a413);
  a409=(a409+a132);
  if (res[1]!=0) res[1][0]=a409;
  a397=(a046*a397);
  a429=(a050*a429);
  a397=(a397+a429);
  a419=(a143*a419);
  a429=arg[5]? arg[5][1] : 0;
  a409=arg[5]? arg[5][5] : 0;
  a409=(a429-a409);
  a132=(a142*a405);
  a413=arg[5]? arg[5][6] : 0;
  a444=(a015*a413);
  a132=(a132+a444);
  a132=(a409+a132);
  a424=(a058*a424);
  a435=(a040*a435);
  a424=(a424+a435);
  a132=(a132+a424);
  a435=(a145*a402);
  a444=arg[5]? arg[5][2] : 0;
  a009=(a012*a444);
  a435=(a435+a009);
  a132=(a132-a435);
  a132=(a052*a132);
  a419=(a419+a132);
  a397=(a397-a419);
  a430=(a045*a430);
  a427=(a065*a427);
  a430=(a430+a427);
  a397=(a397+a430);
  a438=(a075*a438);
  a445=(a078*a445);
  a438=(a438+a445);
  a397=(a397+a438);
  a442=(a074*a442);
  a443=(a084*a443);
  a442=(a442+a443);
  a397=(a397+a442);
  a447=(a094*a447);
  a454=(a097*a454);
  a447=(a447+a454);
  a397=(a397+a447);
  a451=(a093*a451);
  a452=(a103*a452);
  a451=(a451+a452);
  a397=(a397+a451);
  a456=(a107*a456);
  a460=(a110*a460);
  a456=(a456+a460);
  a397=(a397+a456);
  a458=(a114*a458);
  a464=(a117*a464);
  a458=(a458+a464);
  a397=(a397+a458);
  a462=(a121*a462);
  a468=(a124*a468);
  a462=(a462+a468);
  a397=(a397+a462);
  a466=(a106*a466);
  a459=(a126*a459);
  a466=(a466+a459);
  a397=(a397+a466);
  a457=(a113*a457);
  a463=(a128*a463);
  a457=(a457+a463);
  a397=(a397+a457);
  a461=(a120*a461);
  a467=(a130*a467);
  a461=(a461+a467);
  a397=(a397+a461);
  a394=(a133*a394);
  a035=(a006*a035);
  a394=(a394+a035);
  a394=(a029*a394);
  a035=(a146*a416);
  a394=(a394+a035);
  a397=(a397+a394);
  a394=(a135*a465);
  a453=(a138*a453);
  a394=(a394+a453);
  a453=(a029*a394);
  a416=(a147*a416);
  a453=(a453+a416);
  a397=(a397+a453);
  if (res[1]!=0) res[1][1]=a397;
  if (res[1]!=0) res[1][2]=a394;
  a397=(a049*a465);
  a410=(a138*a410);
  a397=(a397+a410);
  if (res[1]!=0) res[1][3]=a397;
  a410=(a077*a465);
  a071=(a138*a071);
  a410=(a410+a071);
  if (res[1]!=0) res[1][4]=a410;
  a071=(a096*a465);
  a090=(a138*a090);
  a071=(a071+a090);
  if (res[1]!=0) res[1][5]=a071;
  a090=(a123*a465);
  a119=(a138*a119);
  a090=(a090+a119);
  if (res[1]!=0) res[1][6]=a090;
  a119=(a116*a465);
  a112=(a138*a112);
  a119=(a119+a112);
  if (res[1]!=0) res[1][7]=a119;
  a112=(a109*a465);
  a105=(a138*a105);
  a112=(a112+a105);
  if (res[1]!=0) res[1][8]=a112;
  if (res[1]!=0) res[1][9]=a396;
  a105=(a125*a465);
  a061=(a138*a061);
  a105=(a105+a061);
  if (res[1]!=0) res[1][10]=a105;
  a061=(a127*a465);
  a080=(a138*a080);
  a061=(a061+a080);
  if (res[1]!=0) res[1][11]=a061;
  a080=(a129*a465);
  a099=(a138*a099);
  a080=(a080+a099);
  if (res[1]!=0) res[1][12]=a080;
  a099=(a102*a465);
  a100=(a138*a100);
  a099=(a099+a100);
  if (res[1]!=0) res[1][13]=a099;
  a100=(a083*a465);
  a081=(a138*a081);
  a100=(a100+a081);
  if (res[1]!=0) res[1][14]=a100;
  a465=(a064*a465);
  a062=(a138*a062);
  a465=(a465+a062);
  if (res[1]!=0) res[1][15]=a465;
  a415=(a159*a415);
  a415=(a161*a415);
  a062=arg[6]? arg[6][38] : 0;
  a062=(a160*a062);
  a415=(a415+a062);
  a415=(a163*a415);
  a062=(a343*a411);
  a081=(a162*a062);
  a415=(a415+a081);
  a415=(a165*a415);
  a081=(2.*a028);
  a453=(a081*a414);
  a453=(a164*a453);
  a415=(a415-a453);
  a394=(a394+a415);
  if (res[1]!=0) res[1][16]=a394;
  a397=(a397+a415);
  if (res[1]!=0) res[1][17]=a397;
  a410=(a410+a415);
  if (res[1]!=0) res[1][18]=a410;
  a071=(a071+a415);
  if (res[1]!=0) res[1][19]=a071;
  a090=(a090+a415);
  if (res[1]!=0) res[1][20]=a090;
  a119=(a119+a415);
  if (res[1]!=0) res[1][21]=a119;
  a112=(a112+a415);
  if (res[1]!=0) res[1][22]=a112;
  a396=(a396+a415);
  if (res[1]!=0) res[1][23]=a396;
  a105=(a105+a415);
  if (res[1]!=0) res[1][24]=a105;
  a061=(a061+a415);
  if (res[1]!=0) res[1][25]=a061;
  a080=(a080+a415);
  if (res[1]!=0) res[1][26]=a080;
  a099=(a099+a415);
  if (res[1]!=0) res[1][27]=a099;
  a100=(a100+a415);
  if (res[1]!=0) res[1][28]=a100;
  a465=(a465+a415);
  if (res[1]!=0) res[1][29]=a465;
  a465=(a008*a411);
  a465=(a024*a465);
  a415=(a028*a465);
  a414=(a158*a414);
  a415=(a415-a414);
  if (res[1]!=0) res[1][30]=a415;
  if (res[1]!=0) res[1][31]=a415;
  if (res[1]!=0) res[1][32]=a415;
  if (res[1]!=0) res[1][33]=a415;
  if (res[1]!=0) res[1][34]=a415;
  if (res[1]!=0) res[1][35]=a415;
  if (res[1]!=0) res[1][36]=a415;
  if (res[1]!=0) res[1][37]=a415;
  if (res[1]!=0) res[1][38]=a415;
  if (res[1]!=0) res[1][39]=a415;
  if (res[1]!=0) res[1][40]=a415;
  if (res[1]!=0) res[1][41]=a415;
  if (res[1]!=0) res[1][42]=a415;
  if (res[1]!=0) res[1][43]=a415;
  a393=(a169*a393);
  a166=pow(a166,a395);
  a004=(a004*a166);
  a166=arg[6]? arg[6][43] : 0;
  a166=(a004*a166);
  a395=(a002*a166);
  a393=(a393+a395);
  a395=(a189*a393);
  a188=pow(a188,a398);
  a188=(a048*a188);
  a415=(a007<=a184);
  a184=(a184<=a007);
  a184=(a184+a415);
  a415=(a415/a184);
  a184=arg[6]? arg[6][40] : 0;
  a184=(a008*a184);
  a414=(a173*a407);
  a100=arg[6]? arg[6][4] : 0;
  a099=(a100-a405);
  a080=(a016*a099);
  a414=(a414+a080);
  a414=(a401+a414);
  a414=(a414-a408);
  a080=(a175*a404);
  a061=(a100-a402);
  a105=(a013*a061);
  a080=(a080+a105);
  a414=(a414-a080);
  a080=(a183*a414);
  a412=(a178*a412);
  a105=arg[6]? arg[6][41] : 0;
  a105=(a105/a177);
  a176=(a176/a177);
  a396=arg[6]? arg[6][42] : 0;
  a112=(a176*a396);
  a105=(a105-a112);
  a112=(a023*a105);
  a412=(a412-a112);
  a112=(a180*a412);
  a119=(a032*a112);
  a412=(a179*a412);
  a090=(a020*a412);
  a071=(a119-a090);
  a410=(a174*a071);
  a080=(a080+a410);
  a080=(a184+a080);
  a421=(a421+a425);
  a425=(a175*a426);
  a410=(a042*a061);
  a425=(a425+a410);
  a425=(a421+a425);
  a410=(a173*a423);
  a397=(a038*a099);
  a410=(a410+a397);
  a425=(a425-a410);
  a410=(a187*a425);
  a397=(a044*a112);
  a394=(a032*a412);
  a453=(a397-a394);
  a416=(a041*a453);
  a410=(a410+a416);
  a080=(a080+a410);
  a080=(a415*a080);
  a080=(a188*a080);
  a410=(a170*a080);
  a395=(a395+a410);
  a410=(a183*a395);
  a071=(a190*a071);
  a410=(a410+a071);
  a071=arg[6]? arg[6][45] : 0;
  a416=(a054*a071);
  a436=(a173*a436);
  a035=(a057*a099);
  a436=(a436+a035);
  a432=(a432+a436);
  a432=(a432-a406);
  a406=(a175*a434);
  a436=(a055*a061);
  a406=(a406+a436);
  a432=(a432-a406);
  a432=(a192*a432);
  a416=(a416+a432);
  a410=(a410-a416);
  a416=(a195*a393);
  a194=pow(a194,a398);
  a194=(a048*a194);
  a432=(a007<=a193);
  a193=(a193<=a007);
  a193=(a193+a432);
  a432=(a432/a193);
  a193=(a181*a414);
  a406=(a060*a112);
  a090=(a406-a090);
  a436=(a174*a090);
  a193=(a193+a436);
  a193=(a184+a193);
  a436=(a186*a425);
  a397=(a397+a394);
  a035=(a041*a397);
  a436=(a436+a035);
  a193=(a193+a436);
  a193=(a432*a193);
  a193=(a194*a193);
  a436=(a170*a193);
  a416=(a416+a436);
  a436=(a181*a416);
  a090=(a196*a090);
  a436=(a436+a090);
  a410=(a410+a436);
  a436=(a205*a393);
  a204=pow(a204,a398);
  a204=(a048*a204);
  a090=(a007<=a200);
  a200=(a200<=a007);
  a200=(a200+a090);
  a090=(a090/a200);
  a200=(a199*a414);
  a035=(a068*a112);
  a461=(a066*a412);
  a467=(a035-a461);
  a457=(a174*a467);
  a200=(a200+a457);
  a200=(a184+a200);
  a457=(a203*a425);
  a463=(a073*a112);
  a466=(a068*a412);
  a459=(a463-a466);
  a462=(a041*a459);
  a457=(a457+a462);
  a200=(a200+a457);
  a200=(a090*a200);
  a200=(a204*a200);
  a457=(a170*a200);
  a436=(a436+a457);
  a457=(a199*a436);
  a467=(a206*a467);
  a457=(a457+a467);
  a410=(a410+a457);
  a457=(a210*a393);
  a209=pow(a209,a398);
  a209=(a048*a209);
  a467=(a007<=a208);
  a208=(a208<=a007);
  a208=(a208+a467);
  a467=(a467/a208);
  a208=(a197*a414);
  a462=(a079*a112);
  a461=(a462-a461);
  a468=(a174*a461);
  a208=(a208+a468);
  a208=(a184+a208);
  a468=(a202*a425);
  a463=(a463+a466);
  a458=(a041*a463);
  a468=(a468+a458);
  a208=(a208+a468);
  a208=(a467*a208);
  a208=(a209*a208);
  a468=(a170*a208);
  a457=(a457+a468);
  a468=(a197*a457);
  a461=(a211*a461);
  a468=(a468+a461);
  a410=(a410+a468);
  a468=(a220*a393);
  a219=pow(a219,a398);
  a219=(a048*a219);
  a461=(a007<=a215);
  a215=(a215<=a007);
  a215=(a215+a461);
  a461=(a461/a215);
  a215=(a214*a414);
  a458=(a087*a112);
  a464=(a085*a412);
  a456=(a458-a464);
  a460=(a174*a456);
  a215=(a215+a460);
  a215=(a184+a215);
  a460=(a218*a425);
  a451=(a092*a112);
  a452=(a087*a412);
  a447=(a451-a452);
  a454=(a041*a447);
  a460=(a460+a454);
  a215=(a215+a460);
  a215=(a461*a215);
  a215=(a219*a215);
  a460=(a170*a215);
  a468=(a468+a460);
  a460=(a214*a468);
  a456=(a221*a456);
  a460=(a460+a456);
  a410=(a410+a460);
  a460=(a225*a393);
  a224=pow(a224,a398);
  a224=(a048*a224);
  a456=(a007<=a223);
  a223=(a223<=a007);
  a223=(a223+a456);
  a456=(a456/a223);
  a223=(a212*a414);
  a454=(a098*a112);
  a464=(a454-a464);
  a442=(a174*a464);
  a223=(a223+a442);
  a223=(a184+a223);
  a442=(a217*a425);
  a451=(a451+a452);
  a443=(a041*a451);
  a442=(a442+a443);
  a223=(a223+a442);
  a223=(a456*a223);
  a223=(a224*a223);
  a442=(a170*a223);
  a460=(a460+a442);
  a442=(a212*a460);
  a464=(a226*a464);
  a442=(a442+a464);
  a410=(a410+a442);
  a442=(a232*a393);
  a231=pow(a231,a398);
  a231=(a048*a231);
  a464=(a007<=a228);
  a228=(a228<=a007);
  a228=(a228+a464);
  a464=(a464/a228);
  a228=(a182*a414);
  a443=(a044*a412);
  a119=(a119-a443);
  a438=(a174*a119);
  a228=(a228+a438);
  a228=(a184+a228);
  a438=(a230*a425);
  a445=(a020*a112);
  a430=(a445-a394);
  a427=(a041*a430);
  a438=(a438+a427);
  a228=(a228+a438);
  a228=(a464*a228);
  a228=(a231*a228);
  a438=(a170*a228);
  a442=(a442+a438);
  a438=(a182*a442);
  a119=(a233*a119);
  a438=(a438+a119);
  a410=(a410+a438);
  a438=(a239*a393);
  a238=pow(a238,a398);
  a238=(a048*a238);
  a119=(a007<=a235);
  a235=(a235<=a007);
  a235=(a235+a119);
  a119=(a119/a235);
  a235=(a198*a414);
  a427=(a073*a412);
  a035=(a035-a427);
  a419=(a174*a035);
  a235=(a235+a419);
  a235=(a184+a235);
  a419=(a237*a425);
  a132=(a066*a112);
  a435=(a132-a466);
  a009=(a041*a435);
  a419=(a419+a009);
  a235=(a235+a419);
  a235=(a119*a235);
  a235=(a238*a235);
  a419=(a170*a235);
  a438=(a438+a419);
  a419=(a198*a438);
  a035=(a240*a035);
  a419=(a419+a035);
  a410=(a410+a419);
  a419=(a246*a393);
  a245=pow(a245,a398);
  a245=(a048*a245);
  a035=(a007<=a242);
  a242=(a242<=a007);
  a242=(a242+a035);
  a035=(a035/a242);
  a242=(a213*a414);
  a009=(a092*a412);
  a458=(a458-a009);
  a469=(a174*a458);
  a242=(a242+a469);
  a242=(a184+a242);
  a469=(a244*a425);
  a470=(a085*a112);
  a471=(a470-a452);
  a472=(a041*a471);
  a469=(a469+a472);
  a242=(a242+a469);
  a242=(a035*a242);
  a242=(a245*a242);
  a469=(a170*a242);
  a419=(a419+a469);
  a469=(a213*a419);
  a458=(a247*a458);
  a469=(a469+a458);
  a410=(a410+a469);
  a469=(a248*a393);
  a185=pow(a185,a398);
  a185=(a048*a185);
  a458=(a007<=a059);
  a059=(a059<=a007);
  a059=(a059+a458);
  a458=(a458/a059);
  a059=(a227*a414);
  a406=(a406-a443);
  a443=(a174*a406);
  a059=(a059+a443);
  a059=(a184+a059);
  a443=(a229*a425);
  a445=(a445+a394);
  a394=(a041*a445);
  a443=(a443+a394);
  a059=(a059+a443);
  a059=(a458*a059);
  a059=(a185*a059);
  a443=(a170*a059);
  a469=(a469+a443);
  a443=(a227*a469);
  a406=(a249*a406);
  a443=(a443+a406);
  a410=(a410+a443);
  a443=(a250*a393);
  a201=pow(a201,a398);
  a201=(a048*a201);
  a406=(a007<=a207);
  a207=(a207<=a007);
  a207=(a207+a406);
  a406=(a406/a207);
  a207=(a234*a414);
  a462=(a462-a427);
  a427=(a174*a462);
  a207=(a207+a427);
  a207=(a184+a207);
  a427=(a236*a425);
  a132=(a132+a466);
  a466=(a041*a132);
  a427=(a427+a466);
  a207=(a207+a427);
  a207=(a406*a207);
  a207=(a201*a207);
  a427=(a170*a207);
  a443=(a443+a427);
  a427=(a234*a443);
  a462=(a251*a462);
  a427=(a427+a462);
  a410=(a410+a427);
  a427=(a252*a393);
  a216=pow(a216,a398);
  a216=(a048*a216);
  a462=(a007<=a222);
  a222=(a222<=a007);
  a222=(a222+a462);
  a462=(a462/a222);
  a222=(a241*a414);
  a454=(a454-a009);
  a009=(a174*a454);
  a222=(a222+a009);
  a222=(a184+a222);
  a009=(a243*a425);
  a470=(a470+a452);
  a452=(a041*a470);
  a009=(a009+a452);
  a222=(a222+a009);
  a222=(a462*a222);
  a222=(a216*a222);
  a009=(a170*a222);
  a427=(a427+a009);
  a009=(a241*a427);
  a454=(a253*a454);
  a009=(a009+a454);
  a410=(a410+a009);
  a009=(a258*a393);
  a257=pow(a257,a398);
  a257=(a048*a257);
  a454=(a007<=a255);
  a255=(a255<=a007);
  a255=(a255+a454);
  a454=(a454/a255);
  a255=(a180*a414);
  a452=(a174*a412);
  a255=(a255-a452);
  a452=(a184+a255);
  a466=(a179*a425);
  a394=(a041*a112);
  a466=(a466+a394);
  a452=(a452-a466);
  a452=(a454*a452);
  a452=(a257*a452);
  a394=(a170*a452);
  a009=(a009+a394);
  a009=(a180*a009);
  a394=(a259*a412);
  a009=(a009-a394);
  a410=(a410+a009);
  a392=(a169*a392);
  a166=(a001*a166);
  a392=(a392+a166);
  a166=(a256*a392);
  a254=pow(a254,a398);
  a048=(a048*a254);
  a254=(a007<=a171);
  a171=(a171<=a007);
  a171=(a171+a254);
  a254=(a254/a171);
  a184=(a184+a466);
  a184=(a184-a255);
  a184=(a254*a184);
  a184=(a048*a184);
  a255=(a260*a184);
  a166=(a166+a255);
  a255=(a180*a166);
  a412=(a261*a412);
  a255=(a255-a412);
  a410=(a410+a255);
  if (res[1]!=0) res[1][44]=a410;
  a395=(a187*a395);
  a453=(a190*a453);
  a395=(a395+a453);
  a071=(a141*a071);
  a409=(a409+a424);
  a424=(a175*a444);
  a061=(a145*a061);
  a424=(a424+a061);
  a409=(a409+a424);
  a413=(a173*a413);
  a099=(a142*a099);
  a413=(a413+a099);
  a409=(a409-a413);
  a409=(a192*a409);
  a071=(a071+a409);
  a395=(a395-a071);
  a416=(a186*a416);
  a397=(a196*a397);
  a416=(a416+a397);
  a395=(a395+a416);
  a436=(a203*a436);
  a459=(a206*a459);
  a436=(a436+a459);
  a395=(a395+a436);
  a457=(a202*a457);
  a463=(a211*a463);
  a457=(a457+a463);
  a395=(a395+a457);
  a468=(a218*a468);
  a447=(a221*a447);
  a468=(a468+a447);
  a395=(a395+a468);
  a460=(a217*a460);
  a451=(a226*a451);
  a460=(a460+a451);
  a395=(a395+a460);
  a442=(a230*a442);
  a430=(a233*a430);
  a442=(a442+a430);
  a395=(a395+a442);
  a438=(a237*a438);
  a435=(a240*a435);
  a438=(a438+a435);
  a395=(a395+a438);
  a419=(a244*a419);
  a471=(a247*a471);
  a419=(a419+a471);
  a395=(a395+a419);
  a469=(a229*a469);
  a445=(a249*a445);
  a469=(a469+a445);
  a395=(a395+a469);
  a443=(a236*a443);
  a132=(a251*a132);
  a443=(a443+a132);
  a395=(a395+a443);
  a427=(a243*a427);
  a470=(a253*a470);
  a427=(a427+a470);
  a395=(a395+a427);
  a393=(a256*a393);
  a184=(a170*a184);
  a393=(a393+a184);
  a393=(a179*a393);
  a184=(a144*a112);
  a393=(a393+a184);
  a395=(a395+a393);
  a393=(a258*a392);
  a452=(a260*a452);
  a393=(a393+a452);
  a452=(a179*a393);
  a112=(a262*a112);
  a452=(a452+a112);
  a395=(a395+a452);
  if (res[1]!=0) res[1][45]=a395;
  if (res[1]!=0) res[1][46]=a393;
  a395=(a189*a392);
  a080=(a260*a080);
  a395=(a395+a080);
  if (res[1]!=0) res[1][47]=a395;
  a080=(a205*a392);
  a200=(a260*a200);
  a080=(a080+a200);
  if (res[1]!=0) res[1][48]=a080;
  a200=(a220*a392);
  a215=(a260*a215);
  a200=(a200+a215);
  if (res[1]!=0) res[1][49]=a200;
  a215=(a246*a392);
  a242=(a260*a242);
  a215=(a215+a242);
  if (res[1]!=0) res[1][50]=a215;
  a242=(a239*a392);
  a235=(a260*a235);
  a242=(a242+a235);
  if (res[1]!=0) res[1][51]=a242;
  a235=(a232*a392);
  a228=(a260*a228);
  a235=(a235+a228);
  if (res[1]!=0) res[1][52]=a235;
  if (res[1]!=0) res[1][53]=a166;
  a228=(a248*a392);
  a059=(a260*a059);
  a228=(a228+a059);
  if (res[1]!=0) res[1][54]=a228;
  a059=(a250*a392);
  a207=(a260*a207);
  a059=(a059+a207);
  if (res[1]!=0) res[1][55]=a059;
  a207=(a252*a392);
  a222=(a260*a222);
  a207=(a207+a222);
  if (res[1]!=0) res[1][56]=a207;
  a222=(a225*a392);
  a223=(a260*a223);
  a222=(a222+a223);
  if (res[1]!=0) res[1][57]=a222;
  a223=(a210*a392);
  a208=(a260*a208);
  a223=(a223+a208);
  if (res[1]!=0) res[1][58]=a223;
  a392=(a195*a392);
  a193=(a260*a193);
  a392=(a392+a193);
  if (res[1]!=0) res[1][59]=a392;
  a396=(a159*a396);
  a396=(a275*a396);
  a193=arg[6]? arg[6][44] : 0;
  a193=(a274*a193);
  a396=(a396+a193);
  a396=(a163*a396);
  a193=(a276*a062);
  a396=(a396+a193);
  a396=(a278*a396);
  a193=(2.*a178);
  a208=(a193*a105);
  a208=(a277*a208);
  a396=(a396-a208);
  a393=(a393+a396);
  if (res[1]!=0) res[1][60]=a393;
  a395=(a395+a396);
  if (res[1]!=0) res[1][61]=a395;
  a080=(a080+a396);
  if (res[1]!=0) res[1][62]=a080;
  a200=(a200+a396);
  if (res[1]!=0) res[1][63]=a200;
  a215=(a215+a396);
  if (res[1]!=0) res[1][64]=a215;
  a242=(a242+a396);
  if (res[1]!=0) res[1][65]=a242;
  a235=(a235+a396);
  if (res[1]!=0) res[1][66]=a235;
  a166=(a166+a396);
  if (res[1]!=0) res[1][67]=a166;
  a228=(a228+a396);
  if (res[1]!=0) res[1][68]=a228;
  a059=(a059+a396);
  if (res[1]!=0) res[1][69]=a059;
  a207=(a207+a396);
  if (res[1]!=0) res[1][70]=a207;
  a222=(a222+a396);
  if (res[1]!=0) res[1][71]=a222;
  a223=(a223+a396);
  if (res[1]!=0) res[1][72]=a223;
  a392=(a392+a396);
  if (res[1]!=0) res[1][73]=a392;
  a465=(a178*a465);
  a105=(a158*a105);
  a465=(a465-a105);
  if (res[1]!=0) res[1][74]=a465;
  if (res[1]!=0) res[1][75]=a465;
  if (res[1]!=0) res[1][76]=a465;
  if (res[1]!=0) res[1][77]=a465;
  if (res[1]!=0) res[1][78]=a465;
  if (res[1]!=0) res[1][79]=a465;
  if (res[1]!=0) res[1][80]=a465;
  if (res[1]!=0) res[1][81]=a465;
  if (res[1]!=0) res[1][82]=a465;
  if (res[1]!=0) res[1][83]=a465;
  if (res[1]!=0) res[1][84]=a465;
  if (res[1]!=0) res[1][85]=a465;
  if (res[1]!=0) res[1][86]=a465;
  if (res[1]!=0) res[1][87]=a465;
  a465=arg[6]? arg[6][54] : 0;
  a105=(a191*a465);
  a392=arg[5]? arg[5][9] : 0;
  a392=(a273*a392);
  a396=arg[6]? arg[6][48] : 0;
  a223=(a266*a396);
  a392=(a392+a223);
  a392=(a051*a392);
  a223=arg[6]? arg[6][50] : 0;
  a222=(a265*a223);
  a392=(a392+a222);
  a392=(a392/a149);
  a264=(a264/a149);
  a222=arg[6]? arg[6][47] : 0;
  a207=(a264*a222);
  a392=(a392-a207);
  a434=(a172*a434);
  a207=arg[6]? arg[6][6] : 0;
  a100=(a100+a207);
  a100=(a100-a402);
  a207=(a055*a100);
  a434=(a434+a207);
  a431=(a431-a434);
  a431=(a155*a431);
  a434=arg[6]? arg[6][49] : 0;
  a207=(a154*a434);
  a059=(a053*a207);
  a431=(a431+a059);
  a059=(a392+a431);
  a444=(a172*a444);
  a228=(a145*a100);
  a444=(a444+a228);
  a429=(a429+a444);
  a429=(a154*a429);
  a434=(a155*a434);
  a444=(a140*a434);
  a429=(a429-a444);
  a059=(a059-a429);
  a059=(a267*a059);
  a105=(a105+a059);
  a105=(a268?a105:0);
  a059=(a007<=a152);
  a152=(a152<=a007);
  a152=(a152+a059);
  a059=(a059/a152);
  a152=arg[4]? arg[4][9] : 0;
  a152=(a273*a152);
  a396=(a168*a396);
  a152=(a152+a396);
  a152=(a051*a152);
  a223=(a167*a223);
  a152=(a152+a223);
  a152=(a152/a149);
  a148=(a148/a149);
  a223=(a148*a222);
  a152=(a152-a223);
  a223=arg[6]? arg[6][59] : 0;
  a396=(a152-a223);
  a444=arg[6]? arg[6][55] : 0;
  a396=(a396-a444);
  a404=(a172*a404);
  a228=(a013*a100);
  a404=(a404+a228);
  a400=(a400-a404);
  a404=(a155*a400);
  a207=(a010*a207);
  a404=(a404+a207);
  a396=(a396+a404);
  a207=arg[6]? arg[6][60] : 0;
  a207=(a271*a207);
  a279=cos(a279);
  a228=arg[6]? arg[6][61] : 0;
  a222=(a022*a222);
  a166=(a149*a411);
  a222=(a222+a166);
  a222=(a024*a222);
  a228=(a228+a222);
  a228=(a279*a228);
  a228=(a157*a228);
  a207=(a207+a228);
  a396=(a396-a207);
  a426=(a172*a426);
  a100=(a042*a100);
  a426=(a426+a100);
  a420=(a420+a426);
  a426=(a154*a420);
  a434=(a036*a434);
  a426=(a426-a434);
  a396=(a396-a426);
  a396=(a059*a396);
  a396=(a284*a396);
  a434=arg[6]? arg[6][52] : 0;
  a434=(a283?a434:0);
  a100=arg[6]? arg[6][51] : 0;
  a100=(a282?a100:0);
  a434=(a434+a100);
  a100=(a269*a434);
  a396=(a396+a100);
  a105=(a105+a396);
  a465=(a263*a465);
  a431=(a431-a392);
  a431=(a431+a429);
  a431=(a267*a431);
  a465=(a465+a431);
  a465=(-a465);
  a465=(a287?a465:0);
  a105=(a105+a465);
  a465=(a007<=a150);
  a150=(a150<=a007);
  a150=(a150+a465);
  a465=(a465/a150);
  a223=(a223+a444);
  a223=(a223+a152);
  a223=(a404-a223);
  a223=(a223+a426);
  a444=arg[6]? arg[6][62] : 0;
  a444=(a272*a444);
  a285=cos(a285);
  a150=arg[6]? arg[6][63] : 0;
  a150=(a150+a222);
  a150=(a285*a150);
  a150=(a153*a150);
  a444=(a444+a150);
  a223=(a223-a444);
  a223=(a465*a223);
  a223=(a284*a223);
  a444=(a286*a434);
  a223=(a223+a444);
  a105=(a105-a223);
  if (res[1]!=0) res[1][88]=a105;
  if (res[1]!=0) res[1][89]=a434;
  a152=(a152+a404);
  a152=(a152-a426);
  if (res[1]!=0) res[1][90]=a152;
  a152=arg[6]? arg[6][0] : 0;
  a426=(a163*a152);
  a062=(a156*a062);
  a426=(a426+a062);
  a062=(a280*a426);
  a407=(a281*a407);
  a402=(a402-a405);
  a405=(a016*a402);
  a407=(a407+a405);
  a401=(a401+a407);
  a407=(a401-a408);
  a405=arg[6]? arg[6][7] : 0;
  a404=(a290*a405);
  a434=arg[6]? arg[6][8] : 0;
  a105=(a024*a411);
  a434=(a434+a105);
  a105=(a289*a434);
  a223=(a288*a105);
  a404=(a404+a223);
  a407=(a407+a404);
  a223=(a270*a407);
  a062=(a062+a223);
  if (res[1]!=0) res[1][91]=a062;
  a426=(a293*a426);
  a423=(a281*a423);
  a402=(a038*a402);
  a423=(a423+a402);
  a402=(a421-a423);
  a405=(a289*a405);
  a434=(a290*a434);
  a434=(a288*a434);
  a405=(a405-a434);
  a402=(a402+a405);
  a434=(a270*a402);
  a426=(a426+a434);
  if (res[1]!=0) res[1][92]=a426;
  if (res[1]!=0) res[1][93]=a407;
  if (res[1]!=0) res[1][94]=a402;
  a426=(2.*a280);
  a407=(a426*a407);
  a434=(2.*a293);
  a402=(a434*a402);
  a407=(a407+a402);
  a402=(2.*a295);
  a407=(a407/a402);
  if (res[1]!=0) res[1][95]=a407;
  a062=arg[6]? arg[6][9] : 0;
  a223=(a062-a407);
  if (res[1]!=0) res[1][96]=a223;
  a223=arg[6]? arg[6][64] : 0;
  a223=(a156*a223);
  a152=(a297*a152);
  a223=(a223+a152);
  a223=(a295*a223);
  a407=(a298*a407);
  a223=(a223+a407);
  a223=(a290*a223);
  a105=(a299*a105);
  a223=(a223+a105);
  if (res[1]!=0) res[1][97]=a223;
  a223=2.5000000000000000e-01;
  a105=arg[6]? arg[6][10] : 0;
  a105=(a151*a105);
  a105=(a301*a105);
  a407=arg[6]? arg[6][11] : 0;
  a407=(a300*a407);
  a105=(a105+a407);
  a105=(a304*a105);
  a303=(2.*a303);
  a407=arg[6]? arg[6][12] : 0;
  a407=(a303*a407);
  a407=(a302*a407);
  a105=(a105+a407);
  a105=(a105/a306);
  a305=(a305/a306);
  a407=arg[6]? arg[6][14] : 0;
  a152=(a305*a407);
  a105=(a105-a152);
  a152=(a223*a105);
  a152=(a329*a152);
  a444=(2.*a309);
  a407=(a407/a296);
  a309=(a309/a296);
  a150=(a309*a062);
  a407=(a407-a150);
  a407=(a444*a407);
  a407=(a407/a313);
  a150=(a310/a313);
  a222=(2.*a011);
  a401=(a401+a404);
  a401=(a401-a408);
  a408=(a222*a401);
  a404=(2.*a037);
  a421=(a421+a405);
  a421=(a421-a423);
  a423=(a404*a421);
  a408=(a408+a423);
  a423=(a408/a292);
  a405=(a294/a292);
  a431=(2.*a296);
  a429=(a431*a062);
  a392=(a405*a429);
  a423=(a423-a392);
  a392=(a311*a423);
  a392=(a392/a312);
  a396=(a291/a312);
  a100=(a311<=a294);
  a294=(a294<=a311);
  a294=(a294+a100);
  a100=(a100/a294);
  a294=(a100*a423);
  a207=(a396*a294);
  a392=(a392-a207);
  a207=(a150*a392);
  a407=(a407+a207);
  a207=(a407/a025);
  a228=(a315/a025);
  a314=(2.*a314);
  a166=(a392/a314);
  a235=(a228*a166);
  a207=(a207+a235);
  a207=(a328*a207);
  a392=(a317*a392);
  a235=2.;
  a235=(a235/a025);
  a316=(a316/a025);
  a242=(a316*a166);
  a242=(a235*a242);
  a215=(a291*a242);
  a392=(a392+a215);
  a215=(2.*a318);
  a200=(a215*a392);
  a080=(a392+a200);
  a200=(a318*a200);
  a395=(a319*a392);
  a200=(a200+a395);
  a080=(a080+a200);
  a200=(a318*a200);
  a395=(a321*a392);
  a200=(a200+a395);
  a080=(a080+a200);
  a200=(a318*a200);
  a395=(a322*a392);
  a200=(a200+a395);
  a080=(a080+a200);
  a200=(a318*a200);
  a395=(a323*a392);
  a200=(a200+a395);
  a395=(a080+a200);
  a200=(a318*a200);
  a393=(a324*a392);
  a200=(a200+a393);
  a395=(a395+a200);
  a200=(a318*a200);
  a393=(a326*a392);
  a200=(a200+a393);
  a393=(a395+a200);
  a200=(a318*a200);
  a392=(a327*a392);
  a200=(a200+a392);
  a393=(a393+a200);
  a393=(a307*a393);
  a393=(a315*a393);
  a207=(a207+a393);
  a207=(a308*a207);
  a152=(a152+a207);
  a207=(a333*a152);
  a393=(a331*a401);
  a200=(a331/a332);
  a332=(2.*a332);
  a294=(a294/a332);
  a294=(a200*a294);
  a392=(a011*a294);
  a393=(a393-a392);
  a393=(a393/a296);
  a392=(a333/a296);
  a208=(a392*a062);
  a393=(a393-a208);
  a208=(a330*a393);
  a207=(a207+a208);
  a105=(a159*a105);
  a208=(a325*a105);
  a452=(a337*a407);
  a112=(a242/a025);
  a184=(a337/a025);
  a427=(a184*a166);
  a112=(a112+a427);
  a112=(a310*a112);
  a452=(a452+a112);
  a452=(a335*a452);
  a395=(a307*a395);
  a395=(a338*a395);
  a452=(a452+a395);
  a452=(a336*a452);
  a208=(a208+a452);
  a452=(a341*a208);
  a395=arg[6]? arg[6][13] : 0;
  a395=(2.*a395);
  a112=(a340*a395);
  a427=(a339*a112);
  a452=(a452-a427);
  a427=(a350*a452);
  a411=(2.*a411);
  a411=(a024*a411);
  a411=(2.*a411);
  a470=(a344*a411);
  a443=(a348*a470);
  a132=(2.*a346);
  a469=(a331*a421);
  a445=(a037*a294);
  a469=(a469-a445);
  a469=(a469/a296);
  a445=(a346/a296);
  a419=(a445*a062);
  a469=(a469-a419);
  a419=(a132*a469);
  a471=(2.*a333);
  a438=(a471*a393);
  a419=(a419-a438);
  a438=(a346*a419);
  a435=(a347*a469);
  a438=(a438+a435);
  a435=(a333*a469);
  a442=(a346*a393);
  a435=(a435+a442);
  a435=(2.*a435);
  a442=(a333*a435);
  a430=(a349*a393);
  a442=(a442+a430);
  a438=(a438-a442);
  a442=(a345*a438);
  a443=(a443+a442);
  a419=(a333*a419);
  a442=(a347*a393);
  a419=(a419+a442);
  a435=(a346*a435);
  a442=(a349*a469);
  a435=(a435+a442);
  a419=(a419+a435);
  a435=(a344*a419);
  a411=(a345*a411);
  a442=(a351*a411);
  a435=(a435-a442);
  a443=(a443-a435);
  a435=(a342*a443);
  a427=(a427+a435);
  a207=(a207+a427);
  a208=(a340*a208);
  a395=(a341*a395);
  a427=(a339*a395);
  a208=(a208+a427);
  a427=(a353*a208);
  a435=(a344*a438);
  a442=(a348*a411);
  a435=(a435-a442);
  a442=(a351*a470);
  a430=(a345*a419);
  a442=(a442+a430);
  a435=(a435+a442);
  a442=(a352*a435);
  a427=(a427+a442);
  a207=(a207-a427);
  a105=(a320*a105);
  a407=(a354*a407);
  a427=(2.*a317);
  a242=(a427*a242);
  a242=(a242/a025);
  a442=(a354/a025);
  a166=(a442*a166);
  a242=(a242+a166);
  a242=(a310*a242);
  a407=(a407+a242);
  a407=(a356*a407);
  a080=(a307*a080);
  a080=(a355*a080);
  a407=(a407+a080);
  a407=(a336*a407);
  a105=(a105+a407);
  a407=(a341*a105);
  a112=(a357*a112);
  a407=(a407-a112);
  a112=(a362*a407);
  a080=(a360*a470);
  a242=(a346*a438);
  a166=(a348*a469);
  a242=(a242+a166);
  a166=(a333*a419);
  a430=(a351*a393);
  a166=(a166+a430);
  a242=(a242-a166);
  a166=(a346*a242);
  a430=(a359*a469);
  a166=(a166+a430);
  a438=(a333*a438);
  a430=(a348*a393);
  a438=(a438+a430);
  a419=(a346*a419);
  a430=(a351*a469);
  a419=(a419+a430);
  a438=(a438+a419);
  a419=(a333*a438);
  a430=(a361*a393);
  a419=(a419+a430);
  a166=(a166-a419);
  a419=(a345*a166);
  a080=(a080+a419);
  a242=(a333*a242);
  a393=(a359*a393);
  a242=(a242+a393);
  a438=(a346*a438);
  a393=(a361*a469);
  a438=(a438+a393);
  a242=(a242+a438);
  a438=(a344*a242);
  a393=(a363*a411);
  a438=(a438-a393);
  a080=(a080-a438);
  a438=(a358*a080);
  a112=(a112+a438);
  a207=(a207-a112);
  a105=(a340*a105);
  a395=(a357*a395);
  a105=(a105+a395);
  a395=(a365*a105);
  a166=(a344*a166);
  a411=(a360*a411);
  a166=(a166-a411);
  a470=(a363*a470);
  a242=(a345*a242);
  a470=(a470+a242);
  a166=(a166+a470);
  a470=(a364*a166);
  a395=(a395+a470);
  a207=(a207+a395);
  a207=(a207/a331);
  a334=(a334/a331);
  a395=(a334*a294);
  a207=(a207+a395);
  if (res[1]!=0) res[1][98]=a207;
  a207=(a346*a152);
  a469=(a330*a469);
  a207=(a207+a469);
  a469=(a353*a452);
  a435=(a342*a435);
  a469=(a469+a435);
  a207=(a207+a469);
  a469=(a350*a208);
  a443=(a352*a443);
  a469=(a469+a443);
  a207=(a207+a469);
  a469=(a365*a407);
  a166=(a358*a166);
  a469=(a469+a166);
  a207=(a207+a469);
  a469=(a362*a105);
  a080=(a364*a080);
  a469=(a469+a080);
  a207=(a207+a469);
  a207=(a207/a331);
  a366=(a366/a331);
  a469=(a366*a294);
  a207=(a207+a469);
  if (res[1]!=0) res[1][99]=a207;
  a152=(a368*a152);
  a207=(2.*a367);
  a423=(a423/a207);
  a423=(a331*a423);
  a469=(a367*a294);
  a423=(a423-a469);
  a469=(a330*a423);
  a152=(a152+a469);
  a152=(a152/a331);
  a369=(a369/a331);
  a469=(a369*a294);
  a152=(a152+a469);
  if (res[1]!=0) res[1][100]=a152;
  a452=(a371*a452);
  a152=(a370*a423);
  a469=(2.*a368);
  a080=(a469*a423);
  a166=(a368*a080);
  a152=(a152+a166);
  a166=(a342*a152);
  a452=(a452+a166);
  a452=(a452/a331);
  a372=(a372/a331);
  a166=(a372*a294);
  a452=(a452+a166);
  if (res[1]!=0) res[1][101]=a452;
  a208=(a371*a208);
  a152=(a352*a152);
  a208=(a208+a152);
  a208=(a208/a331);
  a373=(a373/a331);
  a152=(a373*a294);
  a208=(a208+a152);
  if (res[1]!=0) res[1][102]=a208;
  a407=(a375*a407);
  a423=(a374*a423);
  a208=(2.*a370);
  a080=(a208*a080);
  a080=(a368*a080);
  a423=(a423+a080);
  a080=(a358*a423);
  a407=(a407+a080);
  a407=(a407/a331);
  a376=(a376/a331);
  a080=(a376*a294);
  a407=(a407+a080);
  if (res[1]!=0) res[1][103]=a407;
  a105=(a375*a105);
  a423=(a364*a423);
  a105=(a105+a423);
  a105=(a105/a331);
  a377=(a377/a331);
  a294=(a377*a294);
  a105=(a105+a294);
  if (res[1]!=0) res[1][104]=a105;
  a401=(a378*a401);
  a105=arg[6]? arg[6][15] : 0;
  a294=(a011*a105);
  a401=(a401+a294);
  a294=(a382*a401);
  a423=(a007<=a381);
  a381=(a381<=a007);
  a381=(a381+a423);
  a423=(a423/a381);
  a381=(a019<=a292);
  a019=(a292<=a019);
  a007=(a381+a019);
  a381=(a381/a007);
  a429=(a381*a429);
  a019=(a019/a007);
  a408=(a019*a408);
  a429=(a429+a408);
  a408=(2.*a380);
  a429=(a429/a408);
  a062=(a429-a062);
  a062=(a423*a062);
  a007=(a379*a062);
  a294=(a294+a007);
  a294=(a294/a380);
  a383=(a383/a380);
  a007=(a383*a429);
  a294=(a294-a007);
  a421=(a378*a421);
  a007=(a037*a105);
  a421=(a421+a007);
  a007=(a385*a421);
  a407=arg[6]? arg[6][16] : 0;
  a080=(a384*a407);
  a007=(a007+a080);
  a007=(a382*a007);
  a080=(a386*a062);
  a007=(a007+a080);
  a007=(a388*a007);
  a007=(a007/a380);
  a387=(a387/a380);
  a080=(a387*a429);
  a007=(a007-a080);
  a294=(a294+a007);
  a294=(-a294);
  if (res[1]!=0) res[1][105]=a294;
  a401=(a385*a401);
  a407=(a379*a407);
  a401=(a401+a407);
  a401=(a382*a401);
  a407=(a389*a062);
  a401=(a401+a407);
  a401=(a388*a401);
  a401=(a401/a380);
  a390=(a390/a380);
  a407=(a390*a429);
  a401=(a401-a407);
  a421=(a382*a421);
  a407=(a384*a062);
  a421=(a421+a407);
  a421=(a421/a380);
  a391=(a391/a380);
  a429=(a391*a429);
  a421=(a421-a429);
  a401=(a401-a421);
  if (res[1]!=0) res[1][106]=a401;
  a105=(a382*a105);
  a062=(a378*a062);
  a105=(a105+a062);
  if (res[1]!=0) res[1][107]=a105;
  if (res[1]!=0) res[1][108]=a400;
  if (res[1]!=0) res[1][109]=a420;
  if (res[1]!=0) res[1][110]=a403;
  if (res[1]!=0) res[1][111]=a422;
  if (res[1]!=0) res[1][112]=a414;
  if (res[1]!=0) res[1][113]=a425;
  a425=arg[6]? arg[6][111] : 0;
  a414=(a000*a425);
  a422=(a005*a414);
  a403=arg[6]? arg[6][102] : 0;
  a403=(a003*a403);
  a420=(a002*a403);
  a422=(a422+a420);
  a420=(a049*a422);
  a400=arg[6]? arg[6][99] : 0;
  a400=(a008*a400);
  a105=arg[4]? arg[4][10] : 0;
  a062=arg[4]? arg[4][14] : 0;
  a062=(a105-a062);
  a401=arg[6]? arg[6][70] : 0;
  a421=(a013*a401);
  a429=arg[4]? arg[4][13] : 0;
  a407=(a012*a429);
  a421=(a421+a407);
  a421=(a062+a421);
  a407=arg[6]? arg[6][88] : 0;
  a294=(a016*a407);
  a007=arg[4]? arg[4][18] : 0;
  a080=(a015*a007);
  a294=(a294+a080);
  a421=(a421-a294);
  a294=arg[6]? arg[6][87] : 0;
  a080=(a018*a294);
  a152=arg[4]? arg[4][17] : 0;
  a452=(a017*a152);
  a080=(a080+a452);
  a421=(a421-a080);
  a452=(a034*a421);
  a166=arg[6]? arg[6][68] : 0;
  a443=(a021*a166);
  a443=(a024*a443);
  a435=(a028*a443);
  a395=arg[6]? arg[6][100] : 0;
  a395=(a395/a027);
  a470=arg[6]? arg[6][101] : 0;
  a242=(a026*a470);
  a395=(a395-a242);
  a242=(a023*a395);
  a435=(a435-a242);
  a242=(a030*a435);
  a411=(a032*a242);
  a435=(a029*a435);
  a112=(a020*a435);
  a438=(a411-a112);
  a393=(a014*a438);
  a452=(a452+a393);
  a452=(a400+a452);
  a393=arg[4]? arg[4][11] : 0;
  a419=arg[4]? arg[4][15] : 0;
  a419=(a393-a419);
  a430=(a038*a407);
  a460=arg[4]? arg[4][16] : 0;
  a451=(a015*a460);
  a430=(a430+a451);
  a430=(a419+a430);
  a451=arg[6]? arg[6][86] : 0;
  a468=(a018*a451);
  a152=(a040*a152);
  a468=(a468+a152);
  a430=(a430+a468);
  a152=(a042*a401);
  a447=arg[4]? arg[4][12] : 0;
  a457=(a012*a447);
  a152=(a152+a457);
  a430=(a430-a152);
  a152=(a046*a430);
  a457=(a044*a242);
  a463=(a032*a435);
  a436=(a457-a463);
  a459=(a039*a436);
  a152=(a152+a459);
  a452=(a452+a152);
  a452=(a399*a452);
  a452=(a047*a452);
  a152=(a006*a452);
  a420=(a420+a152);
  a152=(a034*a420);
  a438=(a050*a438);
  a152=(a152+a438);
  a438=arg[6]? arg[6][104] : 0;
  a459=(a056*a438);
  a416=arg[5]? arg[5][10] : 0;
  a397=arg[5]? arg[5][14] : 0;
  a397=(a416-a397);
  a071=(a055*a401);
  a409=arg[5]? arg[5][13] : 0;
  a413=(a012*a409);
  a071=(a071+a413);
  a071=(a397+a071);
  a413=(a057*a407);
  a099=arg[5]? arg[5][18] : 0;
  a424=(a015*a099);
  a413=(a413+a424);
  a071=(a071-a413);
  a294=(a058*a294);
  a413=arg[5]? arg[5][17] : 0;
  a424=(a017*a413);
  a294=(a294+a424);
  a071=(a071-a294);
  a071=(a052*a071);
  a459=(a459+a071);
  a152=(a152-a459);
  a459=(a064*a422);
  a071=(a031*a421);
  a424=(a060*a242);
  a112=(a424-a112);
  a061=(a014*a112);
  a071=(a071+a061);
  a071=(a400+a071);
  a061=(a045*a430);
  a457=(a457+a463);
  a453=(a039*a457);
  a061=(a061+a453);
  a071=(a071+a061);
  a071=(a433*a071);
  a071=(a063*a071);
  a061=(a006*a071);
  a459=(a459+a061);
  a061=(a031*a459);
  a112=(a065*a112);
  a061=(a061+a112);
  a152=(a152+a061);
  a061=(a077*a422);
  a112=(a070*a421);
  a453=(a068*a242);
  a410=(a066*a435);
  a255=(a453-a410);
  a412=(a014*a255);
  a112=(a112+a412);
  a112=(a400+a112);
  a412=(a075*a430);
  a466=(a073*a242);
  a171=(a068*a435);
  a398=(a466-a171);
  a009=(a039*a398);
  a412=(a412+a009);
  a112=(a112+a412);
  a112=(a418*a112);
  a112=(a076*a112);
  a412=(a006*a112);
  a061=(a061+a412);
  a412=(a070*a061);
  a255=(a078*a255);
  a412=(a412+a255);
  a152=(a152+a412);
  a412=(a083*a422);
  a255=(a067*a421);
  a009=(a079*a242);
  a410=(a009-a410);
  a394=(a014*a410);
  a255=(a255+a394);
  a255=(a400+a255);
  a394=(a074*a430);
  a466=(a466+a171);
  a472=(a039*a466);
  a394=(a394+a472);
  a255=(a255+a394);
  a255=(a441*a255);
  a255=(a082*a255);
  a394=(a006*a255);
  a412=(a412+a394);
  a394=(a067*a412);
  a410=(a084*a410);
  a394=(a394+a410);
  a152=(a152+a394);
  a394=(a096*a422);
  a410=(a089*a421);
  a472=(a087*a242);
  a473=(a085*a435);
  a474=(a472-a473);
  a475=(a014*a474);
  a410=(a410+a475);
  a410=(a400+a410);
  a475=(a094*a430);
  a476=(a092*a242);
  a477=(a087*a435);
  a478=(a476-a477);
  a479=(a039*a478);
  a475=(a475+a479);
  a410=(a410+a475);
  a410=(a440*a410);
  a410=(a095*a410);
  a475=(a006*a410);
  a394=(a394+a475);
  a475=(a089*a394);
  a474=(a097*a474);
  a475=(a475+a474);
  a152=(a152+a475);
  a475=(a102*a422);
  a474=(a086*a421);
  a479=(a098*a242);
  a473=(a479-a473);
  a480=(a014*a473);
  a474=(a474+a480);
  a474=(a400+a474);
  a480=(a093*a430);
  a476=(a476+a477);
  a481=(a039*a476);
  a480=(a480+a481);
  a474=(a474+a480);
  a474=(a450*a474);
  a474=(a101*a474);
  a480=(a006*a474);
  a475=(a475+a480);
  a480=(a086*a475);
  a473=(a103*a473);
  a480=(a480+a473);
  a152=(a152+a480);
  a480=(a109*a422);
  a473=(a033*a421);
  a481=(a044*a435);
  a411=(a411-a481);
  a482=(a014*a411);
  a473=(a473+a482);
  a473=(a400+a473);
  a482=(a107*a430);
  a483=(a020*a242);
  a484=(a483-a463);
  a485=(a039*a484);
  a482=(a482+a485);
  a473=(a473+a482);
  a473=(a449*a473);
  a473=(a108*a473);
  a482=(a006*a473);
  a480=(a480+a482);
  a482=(a033*a480);
  a411=(a110*a411);
  a482=(a482+a411);
  a152=(a152+a482);
  a482=(a116*a422);
  a411=(a069*a421);
  a485=(a073*a435);
  a453=(a453-a485);
  a486=(a014*a453);
  a411=(a411+a486);
  a411=(a400+a411);
  a486=(a114*a430);
  a487=(a066*a242);
  a488=(a487-a171);
  a489=(a039*a488);
  a486=(a486+a489);
  a411=(a411+a486);
  a411=(a417*a411);
  a411=(a115*a411);
  a486=(a006*a411);
  a482=(a482+a486);
  a486=(a069*a482);
  a453=(a117*a453);
  a486=(a486+a453);
  a152=(a152+a486);
  a486=(a123*a422);
  a453=(a088*a421);
  a489=(a092*a435);
  a472=(a472-a489);
  a490=(a014*a472);
  a453=(a453+a490);
  a453=(a400+a453);
  a490=(a121*a430);
  a491=(a085*a242);
  a492=(a491-a477);
  a493=(a039*a492);
  a490=(a490+a493);
  a453=(a453+a490);
  a453=(a439*a453);
  a453=(a122*a453);
  a490=(a006*a453);
  a486=(a486+a490);
  a490=(a088*a486);
  a472=(a124*a472);
  a490=(a490+a472);
  a152=(a152+a490);
  a490=(a125*a422);
  a472=(a104*a421);
  a424=(a424-a481);
  a481=(a014*a424);
  a472=(a472+a481);
  a472=(a400+a472);
  a481=(a106*a430);
  a483=(a483+a463);
  a463=(a039*a483);
  a481=(a481+a463);
  a472=(a472+a481);
  a472=(a448*a472);
  a472=(a043*a472);
  a481=(a006*a472);
  a490=(a490+a481);
  a481=(a104*a490);
  a424=(a126*a424);
  a481=(a481+a424);
  a152=(a152+a481);
  a481=(a127*a422);
  a424=(a111*a421);
  a009=(a009-a485);
  a485=(a014*a009);
  a424=(a424+a485);
  a424=(a400+a424);
  a485=(a113*a430);
  a487=(a487+a171);
  a171=(a039*a487);
  a485=(a485+a171);
  a424=(a424+a485);
  a424=(a437*a424);
  a424=(a072*a424);
  a485=(a006*a424);
  a481=(a481+a485);
  a485=(a111*a481);
  a009=(a128*a009);
  a485=(a485+a009);
  a152=(a152+a485);
  a485=(a129*a422);
  a009=(a118*a421);
  a479=(a479-a489);
  a489=(a014*a479);
  a009=(a009+a489);
  a009=(a400+a009);
  a489=(a120*a430);
  a491=(a491+a477);
  a477=(a039*a491);
  a489=(a489+a477);
  a009=(a009+a489);
  a009=(a446*a009);
  a009=(a091*a009);
  a489=(a006*a009);
  a485=(a485+a489);
  a489=(a118*a485);
  a479=(a130*a479);
  a489=(a489+a479);
  a152=(a152+a489);
  a489=(a135*a422);
  a479=(a030*a421);
  a477=(a014*a435);
  a479=(a479-a477);
  a477=(a400+a479);
  a171=(a029*a430);
  a463=(a039*a242);
  a171=(a171+a463);
  a477=(a477-a171);
  a477=(a455*a477);
  a477=(a134*a477);
  a463=(a006*a477);
  a489=(a489+a463);
  a489=(a030*a489);
  a463=(a136*a435);
  a489=(a489-a463);
  a152=(a152+a489);
  a425=(a137*a425);
  a489=(a005*a425);
  a403=(a001*a403);
  a489=(a489+a403);
  a403=(a133*a489);
  a400=(a400+a171);
  a400=(a400-a479);
  a400=(a428*a400);
  a400=(a131*a400);
  a479=(a138*a400);
  a403=(a403+a479);
  a479=(a030*a403);
  a435=(a139*a435);
  a479=(a479-a435);
  a152=(a152+a479);
  if (res[1]!=0) res[1][114]=a152;
  a420=(a046*a420);
  a436=(a050*a436);
  a420=(a420+a436);
  a438=(a143*a438);
  a436=arg[5]? arg[5][11] : 0;
  a152=arg[5]? arg[5][15] : 0;
  a152=(a436-a152);
  a479=(a142*a407);
  a435=arg[5]? arg[5][16] : 0;
  a171=(a015*a435);
  a479=(a479+a171);
  a479=(a152+a479);
  a451=(a058*a451);
  a413=(a040*a413);
  a451=(a451+a413);
  a479=(a479+a451);
  a413=(a145*a401);
  a171=arg[5]? arg[5][12] : 0;
  a463=(a012*a171);
  a413=(a413+a463);
  a479=(a479-a413);
  a479=(a052*a479);
  a438=(a438+a479);
  a420=(a420-a438);
  a459=(a045*a459);
  a457=(a065*a457);
  a459=(a459+a457);
  a420=(a420+a459);
  a061=(a075*a061);
  a398=(a078*a398);
  a061=(a061+a398);
  a420=(a420+a061);
  a412=(a074*a412);
  a466=(a084*a466);
  a412=(a412+a466);
  a420=(a420+a412);
  a394=(a094*a394);
  a478=(a097*a478);
  a394=(a394+a478);
  a420=(a420+a394);
  a475=(a093*a475);
  a476=(a103*a476);
  a475=(a475+a476);
  a420=(a420+a475);
  a480=(a107*a480);
  a484=(a110*a484);
  a480=(a480+a484);
  a420=(a420+a480);
  a482=(a114*a482);
  a488=(a117*a488);
  a482=(a482+a488);
  a420=(a420+a482);
  a486=(a121*a486);
  a492=(a124*a492);
  a486=(a486+a492);
  a420=(a420+a486);
  a490=(a106*a490);
  a483=(a126*a483);
  a490=(a490+a483);
  a420=(a420+a490);
  a481=(a113*a481);
  a487=(a128*a487);
  a481=(a481+a487);
  a420=(a420+a481);
  a485=(a120*a485);
  a491=(a130*a491);
  a485=(a485+a491);
  a420=(a420+a485);
  a422=(a133*a422);
  a400=(a006*a400);
  a422=(a422+a400);
  a422=(a029*a422);
  a400=(a146*a242);
  a422=(a422+a400);
  a420=(a420+a422);
  a422=(a135*a489);
  a477=(a138*a477);
  a422=(a422+a477);
  a477=(a029*a422);
  a242=(a147*a242);
  a477=(a477+a242);
  a420=(a420+a477);
  if (res[1]!=0) res[1][115]=a420;
  if (res[1]!=0) res[1][116]=a422;
  a420=(a049*a489);
  a452=(a138*a452);
  a420=(a420+a452);
  if (res[1]!=0) res[1][117]=a420;
  a452=(a077*a489);
  a112=(a138*a112);
  a452=(a452+a112);
  if (res[1]!=0) res[1][118]=a452;
  a112=(a096*a489);
  a410=(a138*a410);
  a112=(a112+a410);
  if (res[1]!=0) res[1][119]=a112;
  a410=(a123*a489);
  a453=(a138*a453);
  a410=(a410+a453);
  if (res[1]!=0) res[1][120]=a410;
  a453=(a116*a489);
  a411=(a138*a411);
  a453=(a453+a411);
  if (res[1]!=0) res[1][121]=a453;
  a411=(a109*a489);
  a473=(a138*a473);
  a411=(a411+a473);
  if (res[1]!=0) res[1][122]=a411;
  if (res[1]!=0) res[1][123]=a403;
  a473=(a125*a489);
  a472=(a138*a472);
  a473=(a473+a472);
  if (res[1]!=0) res[1][124]=a473;
  a472=(a127*a489);
  a424=(a138*a424);
  a472=(a472+a424);
  if (res[1]!=0) res[1][125]=a472;
  a424=(a129*a489);
  a009=(a138*a009);
  a424=(a424+a009);
  if (res[1]!=0) res[1][126]=a424;
  a009=(a102*a489);
  a474=(a138*a474);
  a009=(a009+a474);
  if (res[1]!=0) res[1][127]=a009;
  a474=(a083*a489);
  a255=(a138*a255);
  a474=(a474+a255);
  if (res[1]!=0) res[1][128]=a474;
  a489=(a064*a489);
  a071=(a138*a071);
  a489=(a489+a071);
  if (res[1]!=0) res[1][129]=a489;
  a470=(a159*a470);
  a470=(a161*a470);
  a071=arg[6]? arg[6][103] : 0;
  a071=(a160*a071);
  a470=(a470+a071);
  a470=(a163*a470);
  a071=(a343*a166);
  a255=(a162*a071);
  a470=(a470+a255);
  a470=(a165*a470);
  a255=(a081*a395);
  a255=(a164*a255);
  a470=(a470-a255);
  a422=(a422+a470);
  if (res[1]!=0) res[1][130]=a422;
  a420=(a420+a470);
  if (res[1]!=0) res[1][131]=a420;
  a452=(a452+a470);
  if (res[1]!=0) res[1][132]=a452;
  a112=(a112+a470);
  if (res[1]!=0) res[1][133]=a112;
  a410=(a410+a470);
  if (res[1]!=0) res[1][134]=a410;
  a453=(a453+a470);
  if (res[1]!=0) res[1][135]=a453;
  a411=(a411+a470);
  if (res[1]!=0) res[1][136]=a411;
  a403=(a403+a470);
  if (res[1]!=0) res[1][137]=a403;
  a473=(a473+a470);
  if (res[1]!=0) res[1][138]=a473;
  a472=(a472+a470);
  if (res[1]!=0) res[1][139]=a472;
  a424=(a424+a470);
  if (res[1]!=0) res[1][140]=a424;
  a009=(a009+a470);
  if (res[1]!=0) res[1][141]=a009;
  a474=(a474+a470);
  if (res[1]!=0) res[1][142]=a474;
  a489=(a489+a470);
  if (res[1]!=0) res[1][143]=a489;
  a489=(a008*a166);
  a489=(a024*a489);
  a470=(a028*a489);
  a395=(a158*a395);
  a470=(a470-a395);
  if (res[1]!=0) res[1][144]=a470;
  if (res[1]!=0) res[1][145]=a470;
  if (res[1]!=0) res[1][146]=a470;
  if (res[1]!=0) res[1][147]=a470;
  if (res[1]!=0) res[1][148]=a470;
  if (res[1]!=0) res[1][149]=a470;
  if (res[1]!=0) res[1][150]=a470;
  if (res[1]!=0) res[1][151]=a470;
  if (res[1]!=0) res[1][152]=a470;
  if (res[1]!=0) res[1][153]=a470;
  if (res[1]!=0) res[1][154]=a470;
  if (res[1]!=0) res[1][155]=a470;
  if (res[1]!=0) res[1][156]=a470;
  if (res[1]!=0) res[1][157]=a470;
  a414=(a169*a414);
  a470=arg[6]? arg[6][108] : 0;
  a470=(a004*a470);
  a395=(a002*a470);
  a414=(a414+a395);
  a395=(a189*a414);
  a474=arg[6]? arg[6][105] : 0;
  a474=(a008*a474);
  a009=(a173*a007);
  a424=arg[6]? arg[6][69] : 0;
  a472=(a424-a407);
  a473=(a016*a472);
  a009=(a009+a473);
  a009=(a062+a009);
  a009=(a009-a080);
  a473=(a175*a429);
  a403=(a424-a401);
  a411=(a013*a403);
  a473=(a473+a411);
  a009=(a009-a473);
  a473=(a183*a009);
  a443=(a178*a443);
  a411=arg[6]? arg[6][106] : 0;
  a411=(a411/a177);
  a453=arg[6]? arg[6][107] : 0;
  a410=(a176*a453);
  a411=(a411-a410);
  a410=(a023*a411);
  a443=(a443-a410);
  a410=(a180*a443);
  a112=(a032*a410);
  a443=(a179*a443);
  a452=(a020*a443);
  a420=(a112-a452);
  a422=(a174*a420);
  a473=(a473+a422);
  a473=(a474+a473);
  a419=(a419+a468);
  a468=(a175*a447);
  a422=(a042*a403);
  a468=(a468+a422);
  a468=(a419+a468);
  a422=(a173*a460);
  a255=(a038*a472);
  a422=(a422+a255);
  a468=(a468-a422);
  a422=(a187*a468);
  a255=(a044*a410);
  a477=(a032*a443);
  a242=(a255-a477);
  a400=(a041*a242);
  a422=(a422+a400);
  a473=(a473+a422);
  a473=(a415*a473);
  a473=(a188*a473);
  a422=(a170*a473);
  a395=(a395+a422);
  a422=(a183*a395);
  a420=(a190*a420);
  a422=(a422+a420);
  a420=arg[6]? arg[6][110] : 0;
  a400=(a054*a420);
  a099=(a173*a099);
  a485=(a057*a472);
  a099=(a099+a485);
  a397=(a397+a099);
  a397=(a397-a294);
  a294=(a175*a409);
  a099=(a055*a403);
  a294=(a294+a099);
  a397=(a397-a294);
  a397=(a192*a397);
  a400=(a400+a397);
  a422=(a422-a400);
  a400=(a195*a414);
  a397=(a181*a009);
  a294=(a060*a410);
  a452=(a294-a452);
  a099=(a174*a452);
  a397=(a397+a099);
  a397=(a474+a397);
  a099=(a186*a468);
  a255=(a255+a477);
  a485=(a041*a255);
  a099=(a099+a485);
  a397=(a397+a099);
  a397=(a432*a397);
  a397=(a194*a397);
  a099=(a170*a397);
  a400=(a400+a099);
  a099=(a181*a400);
  a452=(a196*a452);
  a099=(a099+a452);
  a422=(a422+a099);
  a099=(a205*a414);
  a452=(a199*a009);
  a485=(a068*a410);
  a491=(a066*a443);
  a481=(a485-a491);
  a487=(a174*a481);
  a452=(a452+a487);
  a452=(a474+a452);
  a487=(a203*a468);
  a490=(a073*a410);
  a483=(a068*a443);
  a486=(a490-a483);
  a492=(a041*a486);
  a487=(a487+a492);
  a452=(a452+a487);
  a452=(a090*a452);
  a452=(a204*a452);
  a487=(a170*a452);
  a099=(a099+a487);
  a487=(a199*a099);
  a481=(a206*a481);
  a487=(a487+a481);
  a422=(a422+a487);
  a487=(a210*a414);
  a481=(a197*a009);
  a492=(a079*a410);
  a491=(a492-a491);
  a482=(a174*a491);
  a481=(a481+a482);
  a481=(a474+a481);
  a482=(a202*a468);
  a490=(a490+a483);
  a488=(a041*a490);
  a482=(a482+a488);
  a481=(a481+a482);
  a481=(a467*a481);
  a481=(a209*a481);
  a482=(a170*a481);
  a487=(a487+a482);
  a482=(a197*a487);
  a491=(a211*a491);
  a482=(a482+a491);
  a422=(a422+a482);
  a482=(a220*a414);
  a491=(a214*a009);
  a488=(a087*a410);
  a480=(a085*a443);
  a484=(a488-a480);
  a475=(a174*a484);
  a491=(a491+a475);
  a491=(a474+a491);
  a475=(a218*a468);
  a476=(a092*a410);
  a394=(a087*a443);
  a478=(a476-a394);
  a412=(a041*a478);
  a475=(a475+a412);
  a491=(a491+a475);
  a491=(a461*a491);
  a491=(a219*a491);
  a475=(a170*a491);
  a482=(a482+a475);
  a475=(a214*a482);
  a484=(a221*a484);
  a475=(a475+a484);
  a422=(a422+a475);
  a475=(a225*a414);
  a484=(a212*a009);
  a412=(a098*a410);
  a480=(a412-a480);
  a466=(a174*a480);
  a484=(a484+a466);
  a484=(a474+a484);
  a466=(a217*a468);
  a476=(a476+a394);
  a061=(a041*a476);
  a466=(a466+a061);
  a484=(a484+a466);
  a484=(a456*a484);
  a484=(a224*a484);
  a466=(a170*a484);
  a475=(a475+a466);
  a466=(a212*a475);
  a480=(a226*a480);
  a466=(a466+a480);
  a422=(a422+a466);
  a466=(a232*a414);
  a480=(a182*a009);
  a061=(a044*a443);
  a112=(a112-a061);
  a398=(a174*a112);
  a480=(a480+a398);
  a480=(a474+a480);
  a398=(a230*a468);
  a459=(a020*a410);
  a457=(a459-a477);
  a438=(a041*a457);
  a398=(a398+a438);
  a480=(a480+a398);
  a480=(a464*a480);
  a480=(a231*a480);
  a398=(a170*a480);
  a466=(a466+a398);
  a398=(a182*a466);
  a112=(a233*a112);
  a398=(a398+a112);
  a422=(a422+a398);
  a398=(a239*a414);
  a112=(a198*a009);
  a438=(a073*a443);
  a485=(a485-a438);
  a479=(a174*a485);
  a112=(a112+a479);
  a112=(a474+a112);
  a479=(a237*a468);
  a413=(a066*a410);
  a463=(a413-a483);
  a493=(a041*a463);
  a479=(a479+a493);
  a112=(a112+a479);
  a112=(a119*a112);
  a112=(a238*a112);
  a479=(a170*a112);
  a398=(a398+a479);
  a479=(a198*a398);
  a485=(a240*a485);
  a479=(a479+a485);
  a422=(a422+a479);
  a479=(a246*a414);
  a485=(a213*a009);
  a493=(a092*a443);
  a488=(a488-a493);
  a494=(a174*a488);
  a485=(a485+a494);
  a485=(a474+a485);
  a494=(a244*a468);
  a495=(a085*a410);
  a496=(a495-a394);
  a497=(a041*a496);
  a494=(a494+a497);
  a485=(a485+a494);
  a485=(a035*a485);
  a485=(a245*a485);
  a494=(a170*a485);
  a479=(a479+a494);
  a494=(a213*a479);
  a488=(a247*a488);
  a494=(a494+a488);
  a422=(a422+a494);
  a494=(a248*a414);
  a488=(a227*a009);
  a294=(a294-a061);
  a061=(a174*a294);
  a488=(a488+a061);
  a488=(a474+a488);
  a061=(a229*a468);
  a459=(a459+a477);
  a477=(a041*a459);
  a061=(a061+a477);
  a488=(a488+a061);
  a488=(a458*a488);
  a488=(a185*a488);
  a061=(a170*a488);
  a494=(a494+a061);
  a061=(a227*a494);
  a294=(a249*a294);
  a061=(a061+a294);
  a422=(a422+a061);
  a061=(a250*a414);
  a294=(a234*a009);
  a492=(a492-a438);
  a438=(a174*a492);
  a294=(a294+a438);
  a294=(a474+a294);
  a438=(a236*a468);
  a413=(a413+a483);
  a483=(a041*a413);
  a438=(a438+a483);
  a294=(a294+a438);
  a294=(a406*a294);
  a294=(a201*a294);
  a438=(a170*a294);
  a061=(a061+a438);
  a438=(a234*a061);
  a492=(a251*a492);
  a438=(a438+a492);
  a422=(a422+a438);
  a438=(a252*a414);
  a492=(a241*a009);
  a412=(a412-a493);
  a493=(a174*a412);
  a492=(a492+a493);
  a492=(a474+a492);
  a493=(a243*a468);
  a495=(a495+a394);
  a394=(a041*a495);
  a493=(a493+a394);
  a492=(a492+a493);
  a492=(a462*a492);
  a492=(a216*a492);
  a493=(a170*a492);
  a438=(a438+a493);
  a493=(a241*a438);
  a412=(a253*a412);
  a493=(a493+a412);
  a422=(a422+a493);
  a493=(a258*a414);
  a412=(a180*a009);
  a394=(a174*a443);
  a412=(a412-a394);
  a394=(a474+a412);
  a483=(a179*a468);
  a477=(a041*a410);
  a483=(a483+a477);
  a394=(a394-a483);
  a394=(a454*a394);
  a394=(a257*a394);
  a477=(a170*a394);
  a493=(a493+a477);
  a493=(a180*a493);
  a477=(a259*a443);
  a493=(a493-a477);
  a422=(a422+a493);
  a425=(a169*a425);
  a470=(a001*a470);
  a425=(a425+a470);
  a470=(a256*a425);
  a474=(a474+a483);
  a474=(a474-a412);
  a474=(a254*a474);
  a474=(a048*a474);
  a412=(a260*a474);
  a470=(a470+a412);
  a412=(a180*a470);
  a443=(a261*a443);
  a412=(a412-a443);
  a422=(a422+a412);
  if (res[1]!=0) res[1][158]=a422;
  a395=(a187*a395);
  a242=(a190*a242);
  a395=(a395+a242);
  a420=(a141*a420);
  a152=(a152+a451);
  a451=(a175*a171);
  a403=(a145*a403);
  a451=(a451+a403);
  a152=(a152+a451);
  a435=(a173*a435);
  a472=(a142*a472);
  a435=(a435+a472);
  a152=(a152-a435);
  a152=(a192*a152);
  a420=(a420+a152);
  a395=(a395-a420);
  a400=(a186*a400);
  a255=(a196*a255);
  a400=(a400+a255);
  a395=(a395+a400);
  a099=(a203*a099);
  a486=(a206*a486);
  a099=(a099+a486);
  a395=(a395+a099);
  a487=(a202*a487);
  a490=(a211*a490);
  a487=(a487+a490);
  a395=(a395+a487);
  a482=(a218*a482);
  a478=(a221*a478);
  a482=(a482+a478);
  a395=(a395+a482);
  a475=(a217*a475);
  a476=(a226*a476);
  a475=(a475+a476);
  a395=(a395+a475);
  a466=(a230*a466);
  a457=(a233*a457);
  a466=(a466+a457);
  a395=(a395+a466);
  a398=(a237*a398);
  a463=(a240*a463);
  a398=(a398+a463);
  a395=(a395+a398);
  a479=(a244*a479);
  a496=(a247*a496);
  a479=(a479+a496);
  a395=(a395+a479);
  a494=(a229*a494);
  a459=(a249*a459);
  a494=(a494+a459);
  a395=(a395+a494);
  a061=(a236*a061);
  a413=(a251*a413);
  a061=(a061+a413);
  a395=(a395+a061);
  a438=(a243*a438);
  a495=(a253*a495);
  a438=(a438+a495);
  a395=(a395+a438);
  a414=(a256*a414);
  a474=(a170*a474);
  a414=(a414+a474);
  a414=(a179*a414);
  a474=(a144*a410);
  a414=(a414+a474);
  a395=(a395+a414);
  a414=(a258*a425);
  a394=(a260*a394);
  a414=(a414+a394);
  a394=(a179*a414);
  a410=(a262*a410);
  a394=(a394+a410);
  a395=(a395+a394);
  if (res[1]!=0) res[1][159]=a395;
  if (res[1]!=0) res[1][160]=a414;
  a395=(a189*a425);
  a473=(a260*a473);
  a395=(a395+a473);
  if (res[1]!=0) res[1][161]=a395;
  a473=(a205*a425);
  a452=(a260*a452);
  a473=(a473+a452);
  if (res[1]!=0) res[1][162]=a473;
  a452=(a220*a425);
  a491=(a260*a491);
  a452=(a452+a491);
  if (res[1]!=0) res[1][163]=a452;
  a491=(a246*a425);
  a485=(a260*a485);
  a491=(a491+a485);
  if (res[1]!=0) res[1][164]=a491;
  a485=(a239*a425);
  a112=(a260*a112);
  a485=(a485+a112);
  if (res[1]!=0) res[1][165]=a485;
  a112=(a232*a425);
  a480=(a260*a480);
  a112=(a112+a480);
  if (res[1]!=0) res[1][166]=a112;
  if (res[1]!=0) res[1][167]=a470;
  a480=(a248*a425);
  a488=(a260*a488);
  a480=(a480+a488);
  if (res[1]!=0) res[1][168]=a480;
  a488=(a250*a425);
  a294=(a260*a294);
  a488=(a488+a294);
  if (res[1]!=0) res[1][169]=a488;
  a294=(a252*a425);
  a492=(a260*a492);
  a294=(a294+a492);
  if (res[1]!=0) res[1][170]=a294;
  a492=(a225*a425);
  a484=(a260*a484);
  a492=(a492+a484);
  if (res[1]!=0) res[1][171]=a492;
  a484=(a210*a425);
  a481=(a260*a481);
  a484=(a484+a481);
  if (res[1]!=0) res[1][172]=a484;
  a425=(a195*a425);
  a397=(a260*a397);
  a425=(a425+a397);
  if (res[1]!=0) res[1][173]=a425;
  a453=(a159*a453);
  a453=(a275*a453);
  a397=arg[6]? arg[6][109] : 0;
  a397=(a274*a397);
  a453=(a453+a397);
  a453=(a163*a453);
  a397=(a276*a071);
  a453=(a453+a397);
  a453=(a278*a453);
  a397=(a193*a411);
  a397=(a277*a397);
  a453=(a453-a397);
  a414=(a414+a453);
  if (res[1]!=0) res[1][174]=a414;
  a395=(a395+a453);
  if (res[1]!=0) res[1][175]=a395;
  a473=(a473+a453);
  if (res[1]!=0) res[1][176]=a473;
  a452=(a452+a453);
  if (res[1]!=0) res[1][177]=a452;
  a491=(a491+a453);
  if (res[1]!=0) res[1][178]=a491;
  a485=(a485+a453);
  if (res[1]!=0) res[1][179]=a485;
  a112=(a112+a453);
  if (res[1]!=0) res[1][180]=a112;
  a470=(a470+a453);
  if (res[1]!=0) res[1][181]=a470;
  a480=(a480+a453);
  if (res[1]!=0) res[1][182]=a480;
  a488=(a488+a453);
  if (res[1]!=0) res[1][183]=a488;
  a294=(a294+a453);
  if (res[1]!=0) res[1][184]=a294;
  a492=(a492+a453);
  if (res[1]!=0) res[1][185]=a492;
  a484=(a484+a453);
  if (res[1]!=0) res[1][186]=a484;
  a425=(a425+a453);
  if (res[1]!=0) res[1][187]=a425;
  a489=(a178*a489);
  a411=(a158*a411);
  a489=(a489-a411);
  if (res[1]!=0) res[1][188]=a489;
  if (res[1]!=0) res[1][189]=a489;
  if (res[1]!=0) res[1][190]=a489;
  if (res[1]!=0) res[1][191]=a489;
  if (res[1]!=0) res[1][192]=a489;
  if (res[1]!=0) res[1][193]=a489;
  if (res[1]!=0) res[1][194]=a489;
  if (res[1]!=0) res[1][195]=a489;
  if (res[1]!=0) res[1][196]=a489;
  if (res[1]!=0) res[1][197]=a489;
  if (res[1]!=0) res[1][198]=a489;
  if (res[1]!=0) res[1][199]=a489;
  if (res[1]!=0) res[1][200]=a489;
  if (res[1]!=0) res[1][201]=a489;
  a489=arg[6]? arg[6][119] : 0;
  a411=(a191*a489);
  a425=arg[5]? arg[5][19] : 0;
  a425=(a273*a425);
  a453=arg[6]? arg[6][113] : 0;
  a484=(a266*a453);
  a425=(a425+a484);
  a425=(a051*a425);
  a484=arg[6]? arg[6][115] : 0;
  a492=(a265*a484);
  a425=(a425+a492);
  a425=(a425/a149);
  a492=arg[6]? arg[6][112] : 0;
  a294=(a264*a492);
  a425=(a425-a294);
  a409=(a172*a409);
  a294=arg[6]? arg[6][71] : 0;
  a424=(a424+a294);
  a424=(a424-a401);
  a294=(a055*a424);
  a409=(a409+a294);
  a416=(a416-a409);
  a416=(a155*a416);
  a409=arg[6]? arg[6][114] : 0;
  a294=(a154*a409);
  a488=(a053*a294);
  a416=(a416+a488);
  a488=(a425+a416);
  a171=(a172*a171);
  a480=(a145*a424);
  a171=(a171+a480);
  a436=(a436+a171);
  a436=(a154*a436);
  a409=(a155*a409);
  a171=(a140*a409);
  a436=(a436-a171);
  a488=(a488-a436);
  a488=(a267*a488);
  a411=(a411+a488);
  a411=(a268?a411:0);
  a488=arg[4]? arg[4][19] : 0;
  a488=(a273*a488);
  a453=(a168*a453);
  a488=(a488+a453);
  a488=(a051*a488);
  a484=(a167*a484);
  a488=(a488+a484);
  a488=(a488/a149);
  a484=(a148*a492);
  a488=(a488-a484);
  a484=arg[6]? arg[6][124] : 0;
  a453=(a488-a484);
  a171=arg[6]? arg[6][120] : 0;
  a453=(a453-a171);
  a429=(a172*a429);
  a480=(a013*a424);
  a429=(a429+a480);
  a105=(a105-a429);
  a429=(a155*a105);
  a294=(a010*a294);
  a429=(a429+a294);
  a453=(a453+a429);
  a294=arg[6]? arg[6][125] : 0;
  a294=(a271*a294);
  a480=arg[6]? arg[6][126] : 0;
  a492=(a022*a492);
  a470=(a149*a166);
  a492=(a492+a470);
  a492=(a024*a492);
  a480=(a480+a492);
  a480=(a279*a480);
  a480=(a157*a480);
  a294=(a294+a480);
  a453=(a453-a294);
  a447=(a172*a447);
  a424=(a042*a424);
  a447=(a447+a424);
  a393=(a393+a447);
  a447=(a154*a393);
  a409=(a036*a409);
  a447=(a447-a409);
  a453=(a453-a447);
  a453=(a059*a453);
  a453=(a284*a453);
  a409=arg[6]? arg[6][117] : 0;
  a409=(a283?a409:0);
  a424=arg[6]? arg[6][116] : 0;
  a424=(a282?a424:0);
  a409=(a409+a424);
  a424=(a269*a409);
  a453=(a453+a424);
  a411=(a411+a453);
  a489=(a263*a489);
  a416=(a416-a425);
  a416=(a416+a436);
  a416=(a267*a416);
  a489=(a489+a416);
  a489=(-a489);
  a489=(a287?a489:0);
  a411=(a411+a489);
  a484=(a484+a171);
  a484=(a484+a488);
  a484=(a429-a484);
  a484=(a484+a447);
  a171=arg[6]? arg[6][127] : 0;
  a171=(a272*a171);
  a489=arg[6]? arg[6][128] : 0;
  a489=(a489+a492);
  a489=(a285*a489);
  a489=(a153*a489);
  a171=(a171+a489);
  a484=(a484-a171);
  a484=(a465*a484);
  a484=(a284*a484);
  a171=(a286*a409);
  a484=(a484+a171);
  a411=(a411-a484);
  if (res[1]!=0) res[1][202]=a411;
  if (res[1]!=0) res[1][203]=a409;
  a488=(a488+a429);
  a488=(a488-a447);
  if (res[1]!=0) res[1][204]=a488;
  a488=arg[6]? arg[6][65] : 0;
  a447=(a163*a488);
  a071=(a156*a071);
  a447=(a447+a071);
  a071=(a280*a447);
  a007=(a281*a007);
  a401=(a401-a407);
  a407=(a016*a401);
  a007=(a007+a407);
  a062=(a062+a007);
  a007=(a062-a080);
  a407=arg[6]? arg[6][72] : 0;
  a429=(a290*a407);
  a409=arg[6]? arg[6][73] : 0;
  a411=(a024*a166);
  a409=(a409+a411);
  a411=(a289*a409);
  a484=(a288*a411);
  a429=(a429+a484);
  a007=(a007+a429);
  a484=(a270*a007);
  a071=(a071+a484);
  if (res[1]!=0) res[1][205]=a071;
  a447=(a293*a447);
  a460=(a281*a460);
  a401=(a038*a401);
  a460=(a460+a401);
  a401=(a419-a460);
  a407=(a289*a407);
  a409=(a290*a409);
  a409=(a288*a409);
  a407=(a407-a409);
  a401=(a401+a407);
  a409=(a270*a401);
  a447=(a447+a409);
  if (res[1]!=0) res[1][206]=a447;
  if (res[1]!=0) res[1][207]=a007;
  if (res[1]!=0) res[1][208]=a401;
  a007=(a426*a007);
  a401=(a434*a401);
  a007=(a007+a401);
  a007=(a007/a402);
  if (res[1]!=0) res[1][209]=a007;
  a401=arg[6]? arg[6][74] : 0;
  a447=(a401-a007);
  if (res[1]!=0) res[1][210]=a447;
  a447=arg[6]? arg[6][129] : 0;
  a447=(a156*a447);
  a488=(a297*a488);
  a447=(a447+a488);
  a447=(a295*a447);
  a007=(a298*a007);
  a447=(a447+a007);
  a447=(a290*a447);
  a411=(a299*a411);
  a447=(a447+a411);
  if (res[1]!=0) res[1][211]=a447;
  a447=arg[6]? arg[6][75] : 0;
  a447=(a151*a447);
  a447=(a301*a447);
  a411=arg[6]? arg[6][76] : 0;
  a411=(a300*a411);
  a447=(a447+a411);
  a447=(a304*a447);
  a411=arg[6]? arg[6][77] : 0;
  a411=(a303*a411);
  a411=(a302*a411);
  a447=(a447+a411);
  a447=(a447/a306);
  a411=arg[6]? arg[6][79] : 0;
  a007=(a305*a411);
  a447=(a447-a007);
  a007=(a223*a447);
  a007=(a329*a007);
  a411=(a411/a296);
  a488=(a309*a401);
  a411=(a411-a488);
  a411=(a444*a411);
  a411=(a411/a313);
  a062=(a062+a429);
  a062=(a062-a080);
  a080=(a222*a062);
  a419=(a419+a407);
  a419=(a419-a460);
  a460=(a404*a419);
  a080=(a080+a460);
  a460=(a080/a292);
  a407=(a431*a401);
  a429=(a405*a407);
  a460=(a460-a429);
  a429=(a311*a460);
  a429=(a429/a312);
  a488=(a100*a460);
  a409=(a396*a488);
  a429=(a429-a409);
  a409=(a150*a429);
  a411=(a411+a409);
  a409=(a411/a025);
  a071=(a429/a314);
  a484=(a228*a071);
  a409=(a409+a484);
  a409=(a328*a409);
  a429=(a317*a429);
  a484=(a316*a071);
  a484=(a235*a484);
  a171=(a291*a484);
  a429=(a429+a171);
  a171=(a215*a429);
  a489=(a429+a171);
  a171=(a318*a171);
  a492=(a319*a429);
  a171=(a171+a492);
  a489=(a489+a171);
  a171=(a318*a171);
  a492=(a321*a429);
  a171=(a171+a492);
  a489=(a489+a171);
  a171=(a318*a171);
  a492=(a322*a429);
  a171=(a171+a492);
  a489=(a489+a171);
  a171=(a318*a171);
  a492=(a323*a429);
  a171=(a171+a492);
  a492=(a489+a171);
  a171=(a318*a171);
  a416=(a324*a429);
  a171=(a171+a416);
  a492=(a492+a171);
  a171=(a318*a171);
  a416=(a326*a429);
  a171=(a171+a416);
  a416=(a492+a171);
  a171=(a318*a171);
  a429=(a327*a429);
  a171=(a171+a429);
  a416=(a416+a171);
  a416=(a307*a416);
  a416=(a315*a416);
  a409=(a409+a416);
  a409=(a308*a409);
  a007=(a007+a409);
  a409=(a333*a007);
  a416=(a331*a062);
  a488=(a488/a332);
  a488=(a200*a488);
  a171=(a011*a488);
  a416=(a416-a171);
  a416=(a416/a296);
  a171=(a392*a401);
  a416=(a416-a171);
  a171=(a330*a416);
  a409=(a409+a171);
  a447=(a159*a447);
  a171=(a325*a447);
  a429=(a337*a411);
  a436=(a484/a025);
  a425=(a184*a071);
  a436=(a436+a425);
  a436=(a310*a436);
  a429=(a429+a436);
  a429=(a335*a429);
  a492=(a307*a492);
  a492=(a338*a492);
  a429=(a429+a492);
  a429=(a336*a429);
  a171=(a171+a429);
  a429=(a341*a171);
  a492=arg[6]? arg[6][78] : 0;
  a492=(2.*a492);
  a436=(a340*a492);
  a425=(a339*a436);
  a429=(a429-a425);
  a425=(a350*a429);
  a166=(2.*a166);
  a166=(a024*a166);
  a166=(2.*a166);
  a453=(a344*a166);
  a424=(a348*a453);
  a294=(a331*a419);
  a480=(a037*a488);
  a294=(a294-a480);
  a294=(a294/a296);
  a480=(a445*a401);
  a294=(a294-a480);
  a480=(a132*a294);
  a470=(a471*a416);
  a480=(a480-a470);
  a470=(a346*a480);
  a112=(a347*a294);
  a470=(a470+a112);
  a112=(a333*a294);
  a485=(a346*a416);
  a112=(a112+a485);
  a112=(2.*a112);
  a485=(a333*a112);
  a491=(a349*a416);
  a485=(a485+a491);
  a470=(a470-a485);
  a485=(a345*a470);
  a424=(a424+a485);
  a480=(a333*a480);
  a485=(a347*a416);
  a480=(a480+a485);
  a112=(a346*a112);
  a485=(a349*a294);
  a112=(a112+a485);
  a480=(a480+a112);
  a112=(a344*a480);
  a166=(a345*a166);
  a485=(a351*a166);
  a112=(a112-a485);
  a424=(a424-a112);
  a112=(a342*a424);
  a425=(a425+a112);
  a409=(a409+a425);
  a171=(a340*a171);
  a492=(a341*a492);
  a425=(a339*a492);
  a171=(a171+a425);
  a425=(a353*a171);
  a112=(a344*a470);
  a485=(a348*a166);
  a112=(a112-a485);
  a485=(a351*a453);
  a491=(a345*a480);
  a485=(a485+a491);
  a112=(a112+a485);
  a485=(a352*a112);
  a425=(a425+a485);
  a409=(a409-a425);
  a447=(a320*a447);
  a411=(a354*a411);
  a484=(a427*a484);
  a484=(a484/a025);
  a071=(a442*a071);
  a484=(a484+a071);
  a484=(a310*a484);
  a411=(a411+a484);
  a411=(a356*a411);
  a489=(a307*a489);
  a489=(a355*a489);
  a411=(a411+a489);
  a411=(a336*a411);
  a447=(a447+a411);
  a411=(a341*a447);
  a436=(a357*a436);
  a411=(a411-a436);
  a436=(a362*a411);
  a489=(a360*a453);
  a484=(a346*a470);
  a071=(a348*a294);
  a484=(a484+a071);
  a071=(a333*a480);
  a425=(a351*a416);
  a071=(a071+a425);
  a484=(a484-a071);
  a071=(a346*a484);
  a425=(a359*a294);
  a071=(a071+a425);
  a470=(a333*a470);
  a425=(a348*a416);
  a470=(a470+a425);
  a480=(a346*a480);
  a425=(a351*a294);
  a480=(a480+a425);
  a470=(a470+a480);
  a480=(a333*a470);
  a425=(a361*a416);
  a480=(a480+a425);
  a071=(a071-a480);
  a480=(a345*a071);
  a489=(a489+a480);
  a484=(a333*a484);
  a416=(a359*a416);
  a484=(a484+a416);
  a470=(a346*a470);
  a416=(a361*a294);
  a470=(a470+a416);
  a484=(a484+a470);
  a470=(a344*a484);
  a416=(a363*a166);
  a470=(a470-a416);
  a489=(a489-a470);
  a470=(a358*a489);
  a436=(a436+a470);
  a409=(a409-a436);
  a447=(a340*a447);
  a492=(a357*a492);
  a447=(a447+a492);
  a492=(a365*a447);
  a071=(a344*a071);
  a166=(a360*a166);
  a071=(a071-a166);
  a453=(a363*a453);
  a484=(a345*a484);
  a453=(a453+a484);
  a071=(a071+a453);
  a453=(a364*a071);
  a492=(a492+a453);
  a409=(a409+a492);
  a409=(a409/a331);
  a492=(a334*a488);
  a409=(a409+a492);
  if (res[1]!=0) res[1][212]=a409;
  a409=(a346*a007);
  a294=(a330*a294);
  a409=(a409+a294);
  a294=(a353*a429);
  a112=(a342*a112);
  a294=(a294+a112);
  a409=(a409+a294);
  a294=(a350*a171);
  a424=(a352*a424);
  a294=(a294+a424);
  a409=(a409+a294);
  a294=(a365*a411);
  a071=(a358*a071);
  a294=(a294+a071);
  a409=(a409+a294);
  a294=(a362*a447);
  a489=(a364*a489);
  a294=(a294+a489);
  a409=(a409+a294);
  a409=(a409/a331);
  a294=(a366*a488);
  a409=(a409+a294);
  if (res[1]!=0) res[1][213]=a409;
  a007=(a368*a007);
  a460=(a460/a207);
  a460=(a331*a460);
  a409=(a367*a488);
  a460=(a460-a409);
  a409=(a330*a460);
  a007=(a007+a409);
  a007=(a007/a331);
  a409=(a369*a488);
  a007=(a007+a409);
  if (res[1]!=0) res[1][214]=a007;
  a429=(a371*a429);
  a007=(a370*a460);
  a409=(a469*a460);
  a294=(a368*a409);
  a007=(a007+a294);
  a294=(a342*a007);
  a429=(a429+a294);
  a429=(a429/a331);
  a294=(a372*a488);
  a429=(a429+a294);
  if (res[1]!=0) res[1][215]=a429;
  a171=(a371*a171);
  a007=(a352*a007);
  a171=(a171+a007);
  a171=(a171/a331);
  a007=(a373*a488);
  a171=(a171+a007);
  if (res[1]!=0) res[1][216]=a171;
  a411=(a375*a411);
  a460=(a374*a460);
  a409=(a208*a409);
  a409=(a368*a409);
  a460=(a460+a409);
  a409=(a358*a460);
  a411=(a411+a409);
  a411=(a411/a331);
  a409=(a376*a488);
  a411=(a411+a409);
  if (res[1]!=0) res[1][217]=a411;
  a447=(a375*a447);
  a460=(a364*a460);
  a447=(a447+a460);
  a447=(a447/a331);
  a488=(a377*a488);
  a447=(a447+a488);
  if (res[1]!=0) res[1][218]=a447;
  a062=(a378*a062);
  a447=arg[6]? arg[6][80] : 0;
  a488=(a011*a447);
  a062=(a062+a488);
  a488=(a382*a062);
  a407=(a381*a407);
  a080=(a019*a080);
  a407=(a407+a080);
  a407=(a407/a408);
  a401=(a407-a401);
  a401=(a423*a401);
  a080=(a379*a401);
  a488=(a488+a080);
  a488=(a488/a380);
  a080=(a383*a407);
  a488=(a488-a080);
  a419=(a378*a419);
  a080=(a037*a447);
  a419=(a419+a080);
  a080=(a385*a419);
  a460=arg[6]? arg[6][81] : 0;
  a411=(a384*a460);
  a080=(a080+a411);
  a080=(a382*a080);
  a411=(a386*a401);
  a080=(a080+a411);
  a080=(a388*a080);
  a080=(a080/a380);
  a411=(a387*a407);
  a080=(a080-a411);
  a488=(a488+a080);
  a488=(-a488);
  if (res[1]!=0) res[1][219]=a488;
  a062=(a385*a062);
  a460=(a379*a460);
  a062=(a062+a460);
  a062=(a382*a062);
  a460=(a389*a401);
  a062=(a062+a460);
  a062=(a388*a062);
  a062=(a062/a380);
  a460=(a390*a407);
  a062=(a062-a460);
  a419=(a382*a419);
  a460=(a384*a401);
  a419=(a419+a460);
  a419=(a419/a380);
  a407=(a391*a407);
  a419=(a419-a407);
  a062=(a062-a419);
  if (res[1]!=0) res[1][220]=a062;
  a447=(a382*a447);
  a401=(a378*a401);
  a447=(a447+a401);
  if (res[1]!=0) res[1][221]=a447;
  if (res[1]!=0) res[1][222]=a105;
  if (res[1]!=0) res[1][223]=a393;
  if (res[1]!=0) res[1][224]=a421;
  if (res[1]!=0) res[1][225]=a430;
  if (res[1]!=0) res[1][226]=a009;
  if (res[1]!=0) res[1][227]=a468;
  a468=arg[6]? arg[6][176] : 0;
  a009=(a000*a468);
  a430=(a005*a009);
  a421=arg[6]? arg[6][167] : 0;
  a421=(a003*a421);
  a393=(a002*a421);
  a430=(a430+a393);
  a393=(a049*a430);
  a105=arg[6]? arg[6][164] : 0;
  a105=(a008*a105);
  a447=arg[4]? arg[4][20] : 0;
  a401=arg[4]? arg[4][24] : 0;
  a401=(a447-a401);
  a062=arg[6]? arg[6][135] : 0;
  a419=(a013*a062);
  a407=arg[4]? arg[4][23] : 0;
  a460=(a012*a407);
  a419=(a419+a460);
  a419=(a401+a419);
  a460=arg[6]? arg[6][153] : 0;
  a488=(a016*a460);
  a080=arg[4]? arg[4][28] : 0;
  a411=(a015*a080);
  a488=(a488+a411);
  a419=(a419-a488);
  a488=arg[6]? arg[6][152] : 0;
  a411=(a018*a488);
  a409=arg[4]? arg[4][27] : 0;
  a171=(a017*a409);
  a411=(a411+a171);
  a419=(a419-a411);
  a171=(a034*a419);
  a007=arg[6]? arg[6][133] : 0;
  a429=(a021*a007);
  a429=(a024*a429);
  a294=(a028*a429);
  a489=arg[6]? arg[6][165] : 0;
  a489=(a489/a027);
  a071=arg[6]? arg[6][166] : 0;
  a424=(a026*a071);
  a489=(a489-a424);
  a424=(a023*a489);
  a294=(a294-a424);
  a424=(a030*a294);
  a112=(a032*a424);
  a294=(a029*a294);
  a492=(a020*a294);
  a453=(a112-a492);
  a484=(a014*a453);
  a171=(a171+a484);
  a171=(a105+a171);
  a484=arg[4]? arg[4][21] : 0;
  a166=arg[4]? arg[4][25] : 0;
  a166=(a484-a166);
  a436=(a038*a460);
  a470=arg[4]? arg[4][26] : 0;
  a416=(a015*a470);
  a436=(a436+a416);
  a436=(a166+a436);
  a416=arg[6]? arg[6][151] : 0;
  a480=(a018*a416);
  a409=(a040*a409);
  a480=(a480+a409);
  a436=(a436+a480);
  a409=(a042*a062);
  a425=arg[4]? arg[4][22] : 0;
  a485=(a012*a425);
  a409=(a409+a485);
  a436=(a436-a409);
  a409=(a046*a436);
  a485=(a044*a424);
  a491=(a032*a294);
  a452=(a485-a491);
  a473=(a039*a452);
  a409=(a409+a473);
  a171=(a171+a409);
  a171=(a399*a171);
  a171=(a047*a171);
  a409=(a006*a171);
  a393=(a393+a409);
  a409=(a034*a393);
  a453=(a050*a453);
  a409=(a409+a453);
  a453=arg[6]? arg[6][169] : 0;
  a473=(a056*a453);
  a395=arg[5]? arg[5][20] : 0;
  a414=arg[5]? arg[5][24] : 0;
  a414=(a395-a414);
  a397=(a055*a062);
  a481=arg[5]? arg[5][23] : 0;
  a394=(a012*a481);
  a397=(a397+a394);
  a397=(a414+a397);
  a394=(a057*a460);
  a410=arg[5]? arg[5][28] : 0;
  a474=(a015*a410);
  a394=(a394+a474);
  a397=(a397-a394);
  a488=(a058*a488);
  a394=arg[5]? arg[5][27] : 0;
  a474=(a017*a394);
  a488=(a488+a474);
  a397=(a397-a488);
  a397=(a052*a397);
  a473=(a473+a397);
  a409=(a409-a473);
  a473=(a064*a430);
  a397=(a031*a419);
  a474=(a060*a424);
  a492=(a474-a492);
  a438=(a014*a492);
  a397=(a397+a438);
  a397=(a105+a397);
  a438=(a045*a436);
  a485=(a485+a491);
  a495=(a039*a485);
  a438=(a438+a495);
  a397=(a397+a438);
  a397=(a433*a397);
  a397=(a063*a397);
  a438=(a006*a397);
  a473=(a473+a438);
  a438=(a031*a473);
  a492=(a065*a492);
  a438=(a438+a492);
  a409=(a409+a438);
  a438=(a077*a430);
  a492=(a070*a419);
  a495=(a068*a424);
  a061=(a066*a294);
  a413=(a495-a061);
  a494=(a014*a413);
  a492=(a492+a494);
  a492=(a105+a492);
  a494=(a075*a436);
  a459=(a073*a424);
  a479=(a068*a294);
  a496=(a459-a479);
  a398=(a039*a496);
  a494=(a494+a398);
  a492=(a492+a494);
  a492=(a418*a492);
  a492=(a076*a492);
  a494=(a006*a492);
  a438=(a438+a494);
  a494=(a070*a438);
  a413=(a078*a413);
  a494=(a494+a413);
  a409=(a409+a494);
  a494=(a083*a430);
  a413=(a067*a419);
  a398=(a079*a424);
  a061=(a398-a061);
  a463=(a014*a061);
  a413=(a413+a463);
  a413=(a105+a413);
  a463=(a074*a436);
  a459=(a459+a479);
  a466=(a039*a459);
  a463=(a463+a466);
  a413=(a413+a463);
  a413=(a441*a413);
  a413=(a082*a413);
  a463=(a006*a413);
  a494=(a494+a463);
  a463=(a067*a494);
  a061=(a084*a061);
  a463=(a463+a061);
  a409=(a409+a463);
  a463=(a096*a430);
  a061=(a089*a419);
  a466=(a087*a424);
  a457=(a085*a294);
  a475=(a466-a457);
  a476=(a014*a475);
  a061=(a061+a476);
  a061=(a105+a061);
  a476=(a094*a436);
  a482=(a092*a424);
  a478=(a087*a294);
  a487=(a482-a478);
  a490=(a039*a487);
  a476=(a476+a490);
  a061=(a061+a476);
  a061=(a440*a061);
  a061=(a095*a061);
  a476=(a006*a061);
  a463=(a463+a476);
  a476=(a089*a463);
  a475=(a097*a475);
  a476=(a476+a475);
  a409=(a409+a476);
  a476=(a102*a430);
  a475=(a086*a419);
  a490=(a098*a424);
  a457=(a490-a457);
  a099=(a014*a457);
  a475=(a475+a099);
  a475=(a105+a475);
  a099=(a093*a436);
  a482=(a482+a478);
  a486=(a039*a482);
  a099=(a099+a486);
  a475=(a475+a099);
  a475=(a450*a475);
  a475=(a101*a475);
  a099=(a006*a475);
  a476=(a476+a099);
  a099=(a086*a476);
  a457=(a103*a457);
  a099=(a099+a457);
  a409=(a409+a099);
  a099=(a109*a430);
  a457=(a033*a419);
  a486=(a044*a294);
  a112=(a112-a486);
  a400=(a014*a112);
  a457=(a457+a400);
  a457=(a105+a457);
  a400=(a107*a436);
  a255=(a020*a424);
  a420=(a255-a491);
  a152=(a039*a420);
  a400=(a400+a152);
  a457=(a457+a400);
  a457=(a449*a457);
  a457=(a108*a457);
  a400=(a006*a457);
  a099=(a099+a400);
  a400=(a033*a099);
  a112=(a110*a112);
  a400=(a400+a112);
  a409=(a409+a400);
  a400=(a116*a430);
  a112=(a069*a419);
  a152=(a073*a294);
  a495=(a495-a152);
  a435=(a014*a495);
  a112=(a112+a435);
  a112=(a105+a112);
  a435=(a114*a436);
  a472=(a066*a424);
  a451=(a472-a479);
  a403=(a039*a451);
  a435=(a435+a403);
  a112=(a112+a435);
  a112=(a417*a112);
  a112=(a115*a112);
  a435=(a006*a112);
  a400=(a400+a435);
  a435=(a069*a400);
  a495=(a117*a495);
  a435=(a435+a495);
  a409=(a409+a435);
  a435=(a123*a430);
  a495=(a088*a419);
  a403=(a092*a294);
  a466=(a466-a403);
  a242=(a014*a466);
  a495=(a495+a242);
  a495=(a105+a495);
  a242=(a121*a436);
  a422=(a085*a424);
  a412=(a422-a478);
  a443=(a039*a412);
  a242=(a242+a443);
  a495=(a495+a242);
  a495=(a439*a495);
  a495=(a122*a495);
  a242=(a006*a495);
  a435=(a435+a242);
  a242=(a088*a435);
  a466=(a124*a466);
  a242=(a242+a466);
  a409=(a409+a242);
  a242=(a125*a430);
  a466=(a104*a419);
  a474=(a474-a486);
  a486=(a014*a474);
  a466=(a466+a486);
  a466=(a105+a466);
  a486=(a106*a436);
  a255=(a255+a491);
  a491=(a039*a255);
  a486=(a486+a491);
  a466=(a466+a486);
  a466=(a448*a466);
  a466=(a043*a466);
  a486=(a006*a466);
  a242=(a242+a486);
  a486=(a104*a242);
  a474=(a126*a474);
  a486=(a486+a474);
  a409=(a409+a486);
  a486=(a127*a430);
  a474=(a111*a419);
  a398=(a398-a152);
  a152=(a014*a398);
  a474=(a474+a152);
  a474=(a105+a474);
  a152=(a113*a436);
  a472=(a472+a479);
  a479=(a039*a472);
  a152=(a152+a479);
  a474=(a474+a152);
  a474=(a437*a474);
  a474=(a072*a474);
  a152=(a006*a474);
  a486=(a486+a152);
  a152=(a111*a486);
  a398=(a128*a398);
  a152=(a152+a398);
  a409=(a409+a152);
  a152=(a129*a430);
  a398=(a118*a419);
  a490=(a490-a403);
  a403=(a014*a490);
  a398=(a398+a403);
  a398=(a105+a398);
  a403=(a120*a436);
  a422=(a422+a478);
  a478=(a039*a422);
  a403=(a403+a478);
  a398=(a398+a403);
  a398=(a446*a398);
  a398=(a091*a398);
  a403=(a006*a398);
  a152=(a152+a403);
  a403=(a118*a152);
  a490=(a130*a490);
  a403=(a403+a490);
  a409=(a409+a403);
  a403=(a135*a430);
  a490=(a030*a419);
  a478=(a014*a294);
  a490=(a490-a478);
  a478=(a105+a490);
  a479=(a029*a436);
  a491=(a039*a424);
  a479=(a479+a491);
  a478=(a478-a479);
  a478=(a455*a478);
  a478=(a134*a478);
  a491=(a006*a478);
  a403=(a403+a491);
  a403=(a030*a403);
  a491=(a136*a294);
  a403=(a403-a491);
  a409=(a409+a403);
  a468=(a137*a468);
  a403=(a005*a468);
  a421=(a001*a421);
  a403=(a403+a421);
  a421=(a133*a403);
  a105=(a105+a479);
  a105=(a105-a490);
  a105=(a428*a105);
  a105=(a131*a105);
  a490=(a138*a105);
  a421=(a421+a490);
  a490=(a030*a421);
  a294=(a139*a294);
  a490=(a490-a294);
  a409=(a409+a490);
  if (res[1]!=0) res[1][228]=a409;
  a393=(a046*a393);
  a452=(a050*a452);
  a393=(a393+a452);
  a453=(a143*a453);
  a452=arg[5]? arg[5][21] : 0;
  a409=arg[5]? arg[5][25] : 0;
  a409=(a452-a409);
  a490=(a142*a460);
  a294=arg[5]? arg[5][26] : 0;
  a479=(a015*a294);
  a490=(a490+a479);
  a490=(a409+a490);
  a416=(a058*a416);
  a394=(a040*a394);
  a416=(a416+a394);
  a490=(a490+a416);
  a394=(a145*a062);
  a479=arg[5]? arg[5][22] : 0;
  a491=(a012*a479);
  a394=(a394+a491);
  a490=(a490-a394);
  a490=(a052*a490);
  a453=(a453+a490);
  a393=(a393-a453);
  a473=(a045*a473);
  a485=(a065*a485);
  a473=(a473+a485);
  a393=(a393+a473);
  a438=(a075*a438);
  a496=(a078*a496);
  a438=(a438+a496);
  a393=(a393+a438);
  a494=(a074*a494);
  a459=(a084*a459);
  a494=(a494+a459);
  a393=(a393+a494);
  a463=(a094*a463);
  a487=(a097*a487);
  a463=(a463+a487);
  a393=(a393+a463);
  a476=(a093*a476);
  a482=(a103*a482);
  a476=(a476+a482);
  a393=(a393+a476);
  a099=(a107*a099);
  a420=(a110*a420);
  a099=(a099+a420);
  a393=(a393+a099);
  a400=(a114*a400);
  a451=(a117*a451);
  a400=(a400+a451);
  a393=(a393+a400);
  a435=(a121*a435);
  a412=(a124*a412);
  a435=(a435+a412);
  a393=(a393+a435);
  a242=(a106*a242);
  a255=(a126*a255);
  a242=(a242+a255);
  a393=(a393+a242);
  a486=(a113*a486);
  a472=(a128*a472);
  a486=(a486+a472);
  a393=(a393+a486);
  a152=(a120*a152);
  a422=(a130*a422);
  a152=(a152+a422);
  a393=(a393+a152);
  a430=(a133*a430);
  a105=(a006*a105);
  a430=(a430+a105);
  a430=(a029*a430);
  a105=(a146*a424);
  a430=(a430+a105);
  a393=(a393+a430);
  a430=(a135*a403);
  a478=(a138*a478);
  a430=(a430+a478);
  a478=(a029*a430);
  a424=(a147*a424);
  a478=(a478+a424);
  a393=(a393+a478);
  if (res[1]!=0) res[1][229]=a393;
  if (res[1]!=0) res[1][230]=a430;
  a393=(a049*a403);
  a171=(a138*a171);
  a393=(a393+a171);
  if (res[1]!=0) res[1][231]=a393;
  a171=(a077*a403);
  a492=(a138*a492);
  a171=(a171+a492);
  if (res[1]!=0) res[1][232]=a171;
  a492=(a096*a403);
  a061=(a138*a061);
  a492=(a492+a061);
  if (res[1]!=0) res[1][233]=a492;
  a061=(a123*a403);
  a495=(a138*a495);
  a061=(a061+a495);
  if (res[1]!=0) res[1][234]=a061;
  a495=(a116*a403);
  a112=(a138*a112);
  a495=(a495+a112);
  if (res[1]!=0) res[1][235]=a495;
  a112=(a109*a403);
  a457=(a138*a457);
  a112=(a112+a457);
  if (res[1]!=0) res[1][236]=a112;
  if (res[1]!=0) res[1][237]=a421;
  a457=(a125*a403);
  a466=(a138*a466);
  a457=(a457+a466);
  if (res[1]!=0) res[1][238]=a457;
  a466=(a127*a403);
  a474=(a138*a474);
  a466=(a466+a474);
  if (res[1]!=0) res[1][239]=a466;
  a474=(a129*a403);
  a398=(a138*a398);
  a474=(a474+a398);
  if (res[1]!=0) res[1][240]=a474;
  a398=(a102*a403);
  a475=(a138*a475);
  a398=(a398+a475);
  if (res[1]!=0) res[1][241]=a398;
  a475=(a083*a403);
  a413=(a138*a413);
  a475=(a475+a413);
  if (res[1]!=0) res[1][242]=a475;
  a403=(a064*a403);
  a397=(a138*a397);
  a403=(a403+a397);
  if (res[1]!=0) res[1][243]=a403;
  a071=(a159*a071);
  a071=(a161*a071);
  a397=arg[6]? arg[6][168] : 0;
  a397=(a160*a397);
  a071=(a071+a397);
  a071=(a163*a071);
  a397=(a343*a007);
  a413=(a162*a397);
  a071=(a071+a413);
  a071=(a165*a071);
  a413=(a081*a489);
  a413=(a164*a413);
  a071=(a071-a413);
  a430=(a430+a071);
  if (res[1]!=0) res[1][244]=a430;
  a393=(a393+a071);
  if (res[1]!=0) res[1][245]=a393;
  a171=(a171+a071);
  if (res[1]!=0) res[1][246]=a171;
  a492=(a492+a071);
  if (res[1]!=0) res[1][247]=a492;
  a061=(a061+a071);
  if (res[1]!=0) res[1][248]=a061;
  a495=(a495+a071);
  if (res[1]!=0) res[1][249]=a495;
  a112=(a112+a071);
  if (res[1]!=0) res[1][250]=a112;
  a421=(a421+a071);
  if (res[1]!=0) res[1][251]=a421;
  a457=(a457+a071);
  if (res[1]!=0) res[1][252]=a457;
  a466=(a466+a071);
  if (res[1]!=0) res[1][253]=a466;
  a474=(a474+a071);
  if (res[1]!=0) res[1][254]=a474;
  a398=(a398+a071);
  if (res[1]!=0) res[1][255]=a398;
  a475=(a475+a071);
  if (res[1]!=0) res[1][256]=a475;
  a403=(a403+a071);
  if (res[1]!=0) res[1][257]=a403;
  a403=(a008*a007);
  a403=(a024*a403);
  a071=(a028*a403);
  a489=(a158*a489);
  a071=(a071-a489);
  if (res[1]!=0) res[1][258]=a071;
  if (res[1]!=0) res[1][259]=a071;
  if (res[1]!=0) res[1][260]=a071;
  if (res[1]!=0) res[1][261]=a071;
  if (res[1]!=0) res[1][262]=a071;
  if (res[1]!=0) res[1][263]=a071;
  if (res[1]!=0) res[1][264]=a071;
  if (res[1]!=0) res[1][265]=a071;
  if (res[1]!=0) res[1][266]=a071;
  if (res[1]!=0) res[1][267]=a071;
  if (res[1]!=0) res[1][268]=a071;
  if (res[1]!=0) res[1][269]=a071;
  if (res[1]!=0) res[1][270]=a071;
  if (res[1]!=0) res[1][271]=a071;
  a009=(a169*a009);
  a071=arg[6]? arg[6][173] : 0;
  a071=(a004*a071);
  a489=(a002*a071);
  a009=(a009+a489);
  a489=(a189*a009);
  a475=arg[6]? arg[6][170] : 0;
  a475=(a008*a475);
  a398=(a173*a080);
  a474=arg[6]? arg[6][134] : 0;
  a466=(a474-a460);
  a457=(a016*a466);
  a398=(a398+a457);
  a398=(a401+a398);
  a398=(a398-a411);
  a457=(a175*a407);
  a421=(a474-a062);
  a112=(a013*a421);
  a457=(a457+a112);
  a398=(a398-a457);
  a457=(a183*a398);
  a429=(a178*a429);
  a112=arg[6]? arg[6][171] : 0;
  a112=(a112/a177);
  a495=arg[6]? arg[6][172] : 0;
  a061=(a176*a495);
  a112=(a112-a061);
  a061=(a023*a112);
  a429=(a429-a061);
  a061=(a180*a429);
  a492=(a032*a061);
  a429=(a179*a429);
  a171=(a020*a429);
  a393=(a492-a171);
  a430=(a174*a393);
  a457=(a457+a430);
  a457=(a475+a457);
  a166=(a166+a480);
  a480=(a175*a425);
  a430=(a042*a421);
  a480=(a480+a430);
  a480=(a166+a480);
  a430=(a173*a470);
  a413=(a038*a466);
  a430=(a430+a413);
  a480=(a480-a430);
  a430=(a187*a480);
  a413=(a044*a061);
  a478=(a032*a429);
  a424=(a413-a478);
  a105=(a041*a424);
  a430=(a430+a105);
  a457=(a457+a430);
  a457=(a415*a457);
  a457=(a188*a457);
  a430=(a170*a457);
  a489=(a489+a430);
  a430=(a183*a489);
  a393=(a190*a393);
  a430=(a430+a393);
  a393=arg[6]? arg[6][175] : 0;
  a105=(a054*a393);
  a410=(a173*a410);
  a152=(a057*a466);
  a410=(a410+a152);
  a414=(a414+a410);
  a414=(a414-a488);
  a488=(a175*a481);
  a410=(a055*a421);
  a488=(a488+a410);
  a414=(a414-a488);
  a414=(a192*a414);
  a105=(a105+a414);
  a430=(a430-a105);
  a105=(a195*a009);
  a414=(a181*a398);
  a488=(a060*a061);
  a171=(a488-a171);
  a410=(a174*a171);
  a414=(a414+a410);
  a414=(a475+a414);
  a410=(a186*a480);
  a413=(a413+a478);
  a152=(a041*a413);
  a410=(a410+a152);
  a414=(a414+a410);
  a414=(a432*a414);
  a414=(a194*a414);
  a410=(a170*a414);
  a105=(a105+a410);
  a410=(a181*a105);
  a171=(a196*a171);
  a410=(a410+a171);
  a430=(a430+a410);
  a410=(a205*a009);
  a171=(a199*a398);
  a152=(a068*a061);
  a422=(a066*a429);
  a486=(a152-a422);
  a472=(a174*a486);
  a171=(a171+a472);
  a171=(a475+a171);
  a472=(a203*a480);
  a242=(a073*a061);
  a255=(a068*a429);
  a435=(a242-a255);
  a412=(a041*a435);
  a472=(a472+a412);
  a171=(a171+a472);
  a171=(a090*a171);
  a171=(a204*a171);
  a472=(a170*a171);
  a410=(a410+a472);
  a472=(a199*a410);
  a486=(a206*a486);
  a472=(a472+a486);
  a430=(a430+a472);
  a472=(a210*a009);
  a486=(a197*a398);
  a412=(a079*a061);
  a422=(a412-a422);
  a400=(a174*a422);
  a486=(a486+a400);
  a486=(a475+a486);
  a400=(a202*a480);
  a242=(a242+a255);
  a451=(a041*a242);
  a400=(a400+a451);
  a486=(a486+a400);
  a486=(a467*a486);
  a486=(a209*a486);
  a400=(a170*a486);
  a472=(a472+a400);
  a400=(a197*a472);
  a422=(a211*a422);
  a400=(a400+a422);
  a430=(a430+a400);
  a400=(a220*a009);
  a422=(a214*a398);
  a451=(a087*a061);
  a099=(a085*a429);
  a420=(a451-a099);
  a476=(a174*a420);
  a422=(a422+a476);
  a422=(a475+a422);
  a476=(a218*a480);
  a482=(a092*a061);
  a463=(a087*a429);
  a487=(a482-a463);
  a494=(a041*a487);
  a476=(a476+a494);
  a422=(a422+a476);
  a422=(a461*a422);
  a422=(a219*a422);
  a476=(a170*a422);
  a400=(a400+a476);
  a476=(a214*a400);
  a420=(a221*a420);
  a476=(a476+a420);
  a430=(a430+a476);
  a476=(a225*a009);
  a420=(a212*a398);
  a494=(a098*a061);
  a099=(a494-a099);
  a459=(a174*a099);
  a420=(a420+a459);
  a420=(a475+a420);
  a459=(a217*a480);
  a482=(a482+a463);
  a438=(a041*a482);
  a459=(a459+a438);
  a420=(a420+a459);
  a420=(a456*a420);
  a420=(a224*a420);
  a459=(a170*a420);
  a476=(a476+a459);
  a459=(a212*a476);
  a099=(a226*a099);
  a459=(a459+a099);
  a430=(a430+a459);
  a459=(a232*a009);
  a099=(a182*a398);
  a438=(a044*a429);
  a492=(a492-a438);
  a496=(a174*a492);
  a099=(a099+a496);
  a099=(a475+a099);
  a496=(a230*a480);
  a473=(a020*a061);
  a485=(a473-a478);
  a453=(a041*a485);
  a496=(a496+a453);
  a099=(a099+a496);
  a099=(a464*a099);
  a099=(a231*a099);
  a496=(a170*a099);
  a459=(a459+a496);
  a496=(a182*a459);
  a492=(a233*a492);
  a496=(a496+a492);
  a430=(a430+a496);
  a496=(a239*a009);
  a492=(a198*a398);
  a453=(a073*a429);
  a152=(a152-a453);
  a490=(a174*a152);
  a492=(a492+a490);
  a492=(a475+a492);
  a490=(a237*a480);
  a394=(a066*a061);
  a491=(a394-a255);
  a443=(a041*a491);
  a490=(a490+a443);
  a492=(a492+a490);
  a492=(a119*a492);
  a492=(a238*a492);
  a490=(a170*a492);
  a496=(a496+a490);
  a490=(a198*a496);
  a152=(a240*a152);
  a490=(a490+a152);
  a430=(a430+a490);
  a490=(a246*a009);
  a152=(a213*a398);
  a443=(a092*a429);
  a451=(a451-a443);
  a483=(a174*a451);
  a152=(a152+a483);
  a152=(a475+a152);
  a483=(a244*a480);
  a493=(a085*a061);
  a477=(a493-a463);
  a497=(a041*a477);
  a483=(a483+a497);
  a152=(a152+a483);
  a152=(a035*a152);
  a152=(a245*a152);
  a483=(a170*a152);
  a490=(a490+a483);
  a483=(a213*a490);
  a451=(a247*a451);
  a483=(a483+a451);
  a430=(a430+a483);
  a483=(a248*a009);
  a451=(a227*a398);
  a488=(a488-a438);
  a438=(a174*a488);
  a451=(a451+a438);
  a451=(a475+a451);
  a438=(a229*a480);
  a473=(a473+a478);
  a478=(a041*a473);
  a438=(a438+a478);
  a451=(a451+a438);
  a451=(a458*a451);
  a451=(a185*a451);
  a438=(a170*a451);
  a483=(a483+a438);
  a438=(a227*a483);
  a488=(a249*a488);
  a438=(a438+a488);
  a430=(a430+a438);
  a438=(a250*a009);
  a488=(a234*a398);
  a412=(a412-a453);
  a453=(a174*a412);
  a488=(a488+a453);
  a488=(a475+a488);
  a453=(a236*a480);
  a394=(a394+a255);
  a255=(a041*a394);
  a453=(a453+a255);
  a488=(a488+a453);
  a488=(a406*a488);
  a488=(a201*a488);
  a453=(a170*a488);
  a438=(a438+a453);
  a453=(a234*a438);
  a412=(a251*a412);
  a453=(a453+a412);
  a430=(a430+a453);
  a453=(a252*a009);
  a412=(a241*a398);
  a494=(a494-a443);
  a443=(a174*a494);
  a412=(a412+a443);
  a412=(a475+a412);
  a443=(a243*a480);
  a493=(a493+a463);
  a463=(a041*a493);
  a443=(a443+a463);
  a412=(a412+a443);
  a412=(a462*a412);
  a412=(a216*a412);
  a443=(a170*a412);
  a453=(a453+a443);
  a443=(a241*a453);
  a494=(a253*a494);
  a443=(a443+a494);
  a430=(a430+a443);
  a443=(a258*a009);
  a494=(a180*a398);
  a463=(a174*a429);
  a494=(a494-a463);
  a463=(a475+a494);
  a255=(a179*a480);
  a478=(a041*a061);
  a255=(a255+a478);
  a463=(a463-a255);
  a463=(a454*a463);
  a463=(a257*a463);
  a478=(a170*a463);
  a443=(a443+a478);
  a443=(a180*a443);
  a478=(a259*a429);
  a443=(a443-a478);
  a430=(a430+a443);
  a468=(a169*a468);
  a071=(a001*a071);
  a468=(a468+a071);
  a071=(a256*a468);
  a475=(a475+a255);
  a475=(a475-a494);
  a475=(a254*a475);
  a475=(a048*a475);
  a494=(a260*a475);
  a071=(a071+a494);
  a494=(a180*a071);
  a429=(a261*a429);
  a494=(a494-a429);
  a430=(a430+a494);
  if (res[1]!=0) res[1][272]=a430;
  a489=(a187*a489);
  a424=(a190*a424);
  a489=(a489+a424);
  a393=(a141*a393);
  a409=(a409+a416);
  a416=(a175*a479);
  a421=(a145*a421);
  a416=(a416+a421);
  a409=(a409+a416);
  a294=(a173*a294);
  a466=(a142*a466);
  a294=(a294+a466);
  a409=(a409-a294);
  a409=(a192*a409);
  a393=(a393+a409);
  a489=(a489-a393);
  a105=(a186*a105);
  a413=(a196*a413);
  a105=(a105+a413);
  a489=(a489+a105);
  a410=(a203*a410);
  a435=(a206*a435);
  a410=(a410+a435);
  a489=(a489+a410);
  a472=(a202*a472);
  a242=(a211*a242);
  a472=(a472+a242);
  a489=(a489+a472);
  a400=(a218*a400);
  a487=(a221*a487);
  a400=(a400+a487);
  a489=(a489+a400);
  a476=(a217*a476);
  a482=(a226*a482);
  a476=(a476+a482);
  a489=(a489+a476);
  a459=(a230*a459);
  a485=(a233*a485);
  a459=(a459+a485);
  a489=(a489+a459);
  a496=(a237*a496);
  a491=(a240*a491);
  a496=(a496+a491);
  a489=(a489+a496);
  a490=(a244*a490);
  a477=(a247*a477);
  a490=(a490+a477);
  a489=(a489+a490);
  a483=(a229*a483);
  a473=(a249*a473);
  a483=(a483+a473);
  a489=(a489+a483);
  a438=(a236*a438);
  a394=(a251*a394);
  a438=(a438+a394);
  a489=(a489+a438);
  a453=(a243*a453);
  a493=(a253*a493);
  a453=(a453+a493);
  a489=(a489+a453);
  a009=(a256*a009);
  a475=(a170*a475);
  a009=(a009+a475);
  a009=(a179*a009);
  a475=(a144*a061);
  a009=(a009+a475);
  a489=(a489+a009);
  a009=(a258*a468);
  a463=(a260*a463);
  a009=(a009+a463);
  a463=(a179*a009);
  a061=(a262*a061);
  a463=(a463+a061);
  a489=(a489+a463);
  if (res[1]!=0) res[1][273]=a489;
  if (res[1]!=0) res[1][274]=a009;
  a489=(a189*a468);
  a457=(a260*a457);
  a489=(a489+a457);
  if (res[1]!=0) res[1][275]=a489;
  a457=(a205*a468);
  a171=(a260*a171);
  a457=(a457+a171);
  if (res[1]!=0) res[1][276]=a457;
  a171=(a220*a468);
  a422=(a260*a422);
  a171=(a171+a422);
  if (res[1]!=0) res[1][277]=a171;
  a422=(a246*a468);
  a152=(a260*a152);
  a422=(a422+a152);
  if (res[1]!=0) res[1][278]=a422;
  a152=(a239*a468);
  a492=(a260*a492);
  a152=(a152+a492);
  if (res[1]!=0) res[1][279]=a152;
  a492=(a232*a468);
  a099=(a260*a099);
  a492=(a492+a099);
  if (res[1]!=0) res[1][280]=a492;
  if (res[1]!=0) res[1][281]=a071;
  a099=(a248*a468);
  a451=(a260*a451);
  a099=(a099+a451);
  if (res[1]!=0) res[1][282]=a099;
  a451=(a250*a468);
  a488=(a260*a488);
  a451=(a451+a488);
  if (res[1]!=0) res[1][283]=a451;
  a488=(a252*a468);
  a412=(a260*a412);
  a488=(a488+a412);
  if (res[1]!=0) res[1][284]=a488;
  a412=(a225*a468);
  a420=(a260*a420);
  a412=(a412+a420);
  if (res[1]!=0) res[1][285]=a412;
  a420=(a210*a468);
  a486=(a260*a486);
  a420=(a420+a486);
  if (res[1]!=0) res[1][286]=a420;
  a468=(a195*a468);
  a414=(a260*a414);
  a468=(a468+a414);
  if (res[1]!=0) res[1][287]=a468;
  a495=(a159*a495);
  a495=(a275*a495);
  a414=arg[6]? arg[6][174] : 0;
  a414=(a274*a414);
  a495=(a495+a414);
  a495=(a163*a495);
  a414=(a276*a397);
  a495=(a495+a414);
  a495=(a278*a495);
  a414=(a193*a112);
  a414=(a277*a414);
  a495=(a495-a414);
  a009=(a009+a495);
  if (res[1]!=0) res[1][288]=a009;
  a489=(a489+a495);
  if (res[1]!=0) res[1][289]=a489;
  a457=(a457+a495);
  if (res[1]!=0) res[1][290]=a457;
  a171=(a171+a495);
  if (res[1]!=0) res[1][291]=a171;
  a422=(a422+a495);
  if (res[1]!=0) res[1][292]=a422;
  a152=(a152+a495);
  if (res[1]!=0) res[1][293]=a152;
  a492=(a492+a495);
  if (res[1]!=0) res[1][294]=a492;
  a071=(a071+a495);
  if (res[1]!=0) res[1][295]=a071;
  a099=(a099+a495);
  if (res[1]!=0) res[1][296]=a099;
  a451=(a451+a495);
  if (res[1]!=0) res[1][297]=a451;
  a488=(a488+a495);
  if (res[1]!=0) res[1][298]=a488;
  a412=(a412+a495);
  if (res[1]!=0) res[1][299]=a412;
  a420=(a420+a495);
  if (res[1]!=0) res[1][300]=a420;
  a468=(a468+a495);
  if (res[1]!=0) res[1][301]=a468;
  a403=(a178*a403);
  a112=(a158*a112);
  a403=(a403-a112);
  if (res[1]!=0) res[1][302]=a403;
  if (res[1]!=0) res[1][303]=a403;
  if (res[1]!=0) res[1][304]=a403;
  if (res[1]!=0) res[1][305]=a403;
  if (res[1]!=0) res[1][306]=a403;
  if (res[1]!=0) res[1][307]=a403;
  if (res[1]!=0) res[1][308]=a403;
  if (res[1]!=0) res[1][309]=a403;
  if (res[1]!=0) res[1][310]=a403;
  if (res[1]!=0) res[1][311]=a403;
  if (res[1]!=0) res[1][312]=a403;
  if (res[1]!=0) res[1][313]=a403;
  if (res[1]!=0) res[1][314]=a403;
  if (res[1]!=0) res[1][315]=a403;
  a403=arg[6]? arg[6][184] : 0;
  a112=(a191*a403);
  a468=arg[5]? arg[5][29] : 0;
  a468=(a273*a468);
  a495=arg[6]? arg[6][178] : 0;
  a420=(a266*a495);
  a468=(a468+a420);
  a468=(a051*a468);
  a420=arg[6]? arg[6][180] : 0;
  a412=(a265*a420);
  a468=(a468+a412);
  a468=(a468/a149);
  a412=arg[6]? arg[6][177] : 0;
  a488=(a264*a412);
  a468=(a468-a488);
  a481=(a172*a481);
  a488=arg[6]? arg[6][136] : 0;
  a474=(a474+a488);
  a474=(a474-a062);
  a488=(a055*a474);
  a481=(a481+a488);
  a395=(a395-a481);
  a395=(a155*a395);
  a481=arg[6]? arg[6][179] : 0;
  a488=(a154*a481);
  a451=(a053*a488);
  a395=(a395+a451);
  a451=(a468+a395);
  a479=(a172*a479);
  a099=(a145*a474);
  a479=(a479+a099);
  a452=(a452+a479);
  a452=(a154*a452);
  a481=(a155*a481);
  a479=(a140*a481);
  a452=(a452-a479);
  a451=(a451-a452);
  a451=(a267*a451);
  a112=(a112+a451);
  a112=(a268?a112:0);
  a451=arg[4]? arg[4][29] : 0;
  a451=(a273*a451);
  a495=(a168*a495);
  a451=(a451+a495);
  a451=(a051*a451);
  a420=(a167*a420);
  a451=(a451+a420);
  a451=(a451/a149);
  a420=(a148*a412);
  a451=(a451-a420);
  a420=arg[6]? arg[6][189] : 0;
  a495=(a451-a420);
  a479=arg[6]? arg[6][185] : 0;
  a495=(a495-a479);
  a407=(a172*a407);
  a099=(a013*a474);
  a407=(a407+a099);
  a447=(a447-a407);
  a407=(a155*a447);
  a488=(a010*a488);
  a407=(a407+a488);
  a495=(a495+a407);
  a488=arg[6]? arg[6][190] : 0;
  a488=(a271*a488);
  a099=arg[6]? arg[6][191] : 0;
  a412=(a022*a412);
  a071=(a149*a007);
  a412=(a412+a071);
  a412=(a024*a412);
  a099=(a099+a412);
  a099=(a279*a099);
  a099=(a157*a099);
  a488=(a488+a099);
  a495=(a495-a488);
  a425=(a172*a425);
  a474=(a042*a474);
  a425=(a425+a474);
  a484=(a484+a425);
  a425=(a154*a484);
  a481=(a036*a481);
  a425=(a425-a481);
  a495=(a495-a425);
  a495=(a059*a495);
  a495=(a284*a495);
  a481=arg[6]? arg[6][182] : 0;
  a481=(a283?a481:0);
  a474=arg[6]? arg[6][181] : 0;
  a474=(a282?a474:0);
  a481=(a481+a474);
  a474=(a269*a481);
  a495=(a495+a474);
  a112=(a112+a495);
  a403=(a263*a403);
  a395=(a395-a468);
  a395=(a395+a452);
  a395=(a267*a395);
  a403=(a403+a395);
  a403=(-a403);
  a403=(a287?a403:0);
  a112=(a112+a403);
  a420=(a420+a479);
  a420=(a420+a451);
  a420=(a407-a420);
  a420=(a420+a425);
  a479=arg[6]? arg[6][192] : 0;
  a479=(a272*a479);
  a403=arg[6]? arg[6][193] : 0;
  a403=(a403+a412);
  a403=(a285*a403);
  a403=(a153*a403);
  a479=(a479+a403);
  a420=(a420-a479);
  a420=(a465*a420);
  a420=(a284*a420);
  a479=(a286*a481);
  a420=(a420+a479);
  a112=(a112-a420);
  if (res[1]!=0) res[1][316]=a112;
  if (res[1]!=0) res[1][317]=a481;
  a451=(a451+a407);
  a451=(a451-a425);
  if (res[1]!=0) res[1][318]=a451;
  a451=arg[6]? arg[6][130] : 0;
  a425=(a163*a451);
  a397=(a156*a397);
  a425=(a425+a397);
  a397=(a280*a425);
  a080=(a281*a080);
  a062=(a062-a460);
  a460=(a016*a062);
  a080=(a080+a460);
  a401=(a401+a080);
  a080=(a401-a411);
  a460=arg[6]? arg[6][137] : 0;
  a407=(a290*a460);
  a481=arg[6]? arg[6][138] : 0;
  a112=(a024*a007);
  a481=(a481+a112);
  a112=(a289*a481);
  a420=(a288*a112);
  a407=(a407+a420);
  a080=(a080+a407);
  a420=(a270*a080);
  a397=(a397+a420);
  if (res[1]!=0) res[1][319]=a397;
  a425=(a293*a425);
  a470=(a281*a470);
  a062=(a038*a062);
  a470=(a470+a062);
  a062=(a166-a470);
  a460=(a289*a460);
  a481=(a290*a481);
  a481=(a288*a481);
  a460=(a460-a481);
  a062=(a062+a460);
  a481=(a270*a062);
  a425=(a425+a481);
  if (res[1]!=0) res[1][320]=a425;
  if (res[1]!=0) res[1][321]=a080;
  if (res[1]!=0) res[1][322]=a062;
  a080=(a426*a080);
  a062=(a434*a062);
  a080=(a080+a062);
  a080=(a080/a402);
  if (res[1]!=0) res[1][323]=a080;
  a062=arg[6]? arg[6][139] : 0;
  a425=(a062-a080);
  if (res[1]!=0) res[1][324]=a425;
  a425=arg[6]? arg[6][194] : 0;
  a425=(a156*a425);
  a451=(a297*a451);
  a425=(a425+a451);
  a425=(a295*a425);
  a080=(a298*a080);
  a425=(a425+a080);
  a425=(a290*a425);
  a112=(a299*a112);
  a425=(a425+a112);
  if (res[1]!=0) res[1][325]=a425;
  a425=arg[6]? arg[6][140] : 0;
  a425=(a151*a425);
  a425=(a301*a425);
  a112=arg[6]? arg[6][141] : 0;
  a112=(a300*a112);
  a425=(a425+a112);
  a425=(a304*a425);
  a112=arg[6]? arg[6][142] : 0;
  a112=(a303*a112);
  a112=(a302*a112);
  a425=(a425+a112);
  a425=(a425/a306);
  a112=arg[6]? arg[6][144] : 0;
  a080=(a305*a112);
  a425=(a425-a080);
  a080=(a223*a425);
  a080=(a329*a080);
  a112=(a112/a296);
  a451=(a309*a062);
  a112=(a112-a451);
  a112=(a444*a112);
  a112=(a112/a313);
  a401=(a401+a407);
  a401=(a401-a411);
  a411=(a222*a401);
  a166=(a166+a460);
  a166=(a166-a470);
  a470=(a404*a166);
  a411=(a411+a470);
  a470=(a411/a292);
  a460=(a431*a062);
  a407=(a405*a460);
  a470=(a470-a407);
  a407=(a311*a470);
  a407=(a407/a312);
  a451=(a100*a470);
  a481=(a396*a451);
  a407=(a407-a481);
  a481=(a150*a407);
  a112=(a112+a481);
  a481=(a112/a025);
  a397=(a407/a314);
  a420=(a228*a397);
  a481=(a481+a420);
  a481=(a328*a481);
  a407=(a317*a407);
  a420=(a316*a397);
  a420=(a235*a420);
  a479=(a291*a420);
  a407=(a407+a479);
  a479=(a215*a407);
  a403=(a407+a479);
  a479=(a318*a479);
  a412=(a319*a407);
  a479=(a479+a412);
  a403=(a403+a479);
  a479=(a318*a479);
  a412=(a321*a407);
  a479=(a479+a412);
  a403=(a403+a479);
  a479=(a318*a479);
  a412=(a322*a407);
  a479=(a479+a412);
  a403=(a403+a479);
  a479=(a318*a479);
  a412=(a323*a407);
  a479=(a479+a412);
  a412=(a403+a479);
  a479=(a318*a479);
  a395=(a324*a407);
  a479=(a479+a395);
  a412=(a412+a479);
  a479=(a318*a479);
  a395=(a326*a407);
  a479=(a479+a395);
  a395=(a412+a479);
  a479=(a318*a479);
  a407=(a327*a407);
  a479=(a479+a407);
  a395=(a395+a479);
  a395=(a307*a395);
  a395=(a315*a395);
  a481=(a481+a395);
  a481=(a308*a481);
  a080=(a080+a481);
  a481=(a333*a080);
  a395=(a331*a401);
  a451=(a451/a332);
  a451=(a200*a451);
  a479=(a011*a451);
  a395=(a395-a479);
  a395=(a395/a296);
  a479=(a392*a062);
  a395=(a395-a479);
  a479=(a330*a395);
  a481=(a481+a479);
  a425=(a159*a425);
  a479=(a325*a425);
  a407=(a337*a112);
  a452=(a420/a025);
  a468=(a184*a397);
  a452=(a452+a468);
  a452=(a310*a452);
  a407=(a407+a452);
  a407=(a335*a407);
  a412=(a307*a412);
  a412=(a338*a412);
  a407=(a407+a412);
  a407=(a336*a407);
  a479=(a479+a407);
  a407=(a341*a479);
  a412=arg[6]? arg[6][143] : 0;
  a412=(2.*a412);
  a452=(a340*a412);
  a468=(a339*a452);
  a407=(a407-a468);
  a468=(a350*a407);
  a007=(2.*a007);
  a007=(a024*a007);
  a007=(2.*a007);
  a495=(a344*a007);
  a474=(a348*a495);
  a488=(a331*a166);
  a099=(a037*a451);
  a488=(a488-a099);
  a488=(a488/a296);
  a099=(a445*a062);
  a488=(a488-a099);
  a099=(a132*a488);
  a071=(a471*a395);
  a099=(a099-a071);
  a071=(a346*a099);
  a492=(a347*a488);
  a071=(a071+a492);
  a492=(a333*a488);
  a152=(a346*a395);
  a492=(a492+a152);
  a492=(2.*a492);
  a152=(a333*a492);
  a422=(a349*a395);
  a152=(a152+a422);
  a071=(a071-a152);
  a152=(a345*a071);
  a474=(a474+a152);
  a099=(a333*a099);
  a152=(a347*a395);
  a099=(a099+a152);
  a492=(a346*a492);
  a152=(a349*a488);
  a492=(a492+a152);
  a099=(a099+a492);
  a492=(a344*a099);
  a007=(a345*a007);
  a152=(a351*a007);
  a492=(a492-a152);
  a474=(a474-a492);
  a492=(a342*a474);
  a468=(a468+a492);
  a481=(a481+a468);
  a479=(a340*a479);
  a412=(a341*a412);
  a468=(a339*a412);
  a479=(a479+a468);
  a468=(a353*a479);
  a492=(a344*a071);
  a152=(a348*a007);
  a492=(a492-a152);
  a152=(a351*a495);
  a422=(a345*a099);
  a152=(a152+a422);
  a492=(a492+a152);
  a152=(a352*a492);
  a468=(a468+a152);
  a481=(a481-a468);
  a425=(a320*a425);
  a112=(a354*a112);
  a420=(a427*a420);
  a420=(a420/a025);
  a397=(a442*a397);
  a420=(a420+a397);
  a420=(a310*a420);
  a112=(a112+a420);
  a112=(a356*a112);
  a403=(a307*a403);
  a403=(a355*a403);
  a112=(a112+a403);
  a112=(a336*a112);
  a425=(a425+a112);
  a112=(a341*a425);
  a452=(a357*a452);
  a112=(a112-a452);
  a452=(a362*a112);
  a403=(a360*a495);
  a420=(a346*a071);
  a397=(a348*a488);
  a420=(a420+a397);
  a397=(a333*a099);
  a468=(a351*a395);
  a397=(a397+a468);
  a420=(a420-a397);
  a397=(a346*a420);
  a468=(a359*a488);
  a397=(a397+a468);
  a071=(a333*a071);
  a468=(a348*a395);
  a071=(a071+a468);
  a099=(a346*a099);
  a468=(a351*a488);
  a099=(a099+a468);
  a071=(a071+a099);
  a099=(a333*a071);
  a468=(a361*a395);
  a099=(a099+a468);
  a397=(a397-a099);
  a099=(a345*a397);
  a403=(a403+a099);
  a420=(a333*a420);
  a395=(a359*a395);
  a420=(a420+a395);
  a071=(a346*a071);
  a395=(a361*a488);
  a071=(a071+a395);
  a420=(a420+a071);
  a071=(a344*a420);
  a395=(a363*a007);
  a071=(a071-a395);
  a403=(a403-a071);
  a071=(a358*a403);
  a452=(a452+a071);
  a481=(a481-a452);
  a425=(a340*a425);
  a412=(a357*a412);
  a425=(a425+a412);
  a412=(a365*a425);
  a397=(a344*a397);
  a007=(a360*a007);
  a397=(a397-a007);
  a495=(a363*a495);
  a420=(a345*a420);
  a495=(a495+a420);
  a397=(a397+a495);
  a495=(a364*a397);
  a412=(a412+a495);
  a481=(a481+a412);
  a481=(a481/a331);
  a412=(a334*a451);
  a481=(a481+a412);
  if (res[1]!=0) res[1][326]=a481;
  a481=(a346*a080);
  a488=(a330*a488);
  a481=(a481+a488);
  a488=(a353*a407);
  a492=(a342*a492);
  a488=(a488+a492);
  a481=(a481+a488);
  a488=(a350*a479);
  a474=(a352*a474);
  a488=(a488+a474);
  a481=(a481+a488);
  a488=(a365*a112);
  a397=(a358*a397);
  a488=(a488+a397);
  a481=(a481+a488);
  a488=(a362*a425);
  a403=(a364*a403);
  a488=(a488+a403);
  a481=(a481+a488);
  a481=(a481/a331);
  a488=(a366*a451);
  a481=(a481+a488);
  if (res[1]!=0) res[1][327]=a481;
  a080=(a368*a080);
  a470=(a470/a207);
  a470=(a331*a470);
  a481=(a367*a451);
  a470=(a470-a481);
  a481=(a330*a470);
  a080=(a080+a481);
  a080=(a080/a331);
  a481=(a369*a451);
  a080=(a080+a481);
  if (res[1]!=0) res[1][328]=a080;
  a407=(a371*a407);
  a080=(a370*a470);
  a481=(a469*a470);
  a488=(a368*a481);
  a080=(a080+a488);
  a488=(a342*a080);
  a407=(a407+a488);
  a407=(a407/a331);
  a488=(a372*a451);
  a407=(a407+a488);
  if (res[1]!=0) res[1][329]=a407;
  a479=(a371*a479);
  a080=(a352*a080);
  a479=(a479+a080);
  a479=(a479/a331);
  a080=(a373*a451);
  a479=(a479+a080);
  if (res[1]!=0) res[1][330]=a479;
  a112=(a375*a112);
  a470=(a374*a470);
  a481=(a208*a481);
  a481=(a368*a481);
  a470=(a470+a481);
  a481=(a358*a470);
  a112=(a112+a481);
  a112=(a112/a331);
  a481=(a376*a451);
  a112=(a112+a481);
  if (res[1]!=0) res[1][331]=a112;
  a425=(a375*a425);
  a470=(a364*a470);
  a425=(a425+a470);
  a425=(a425/a331);
  a451=(a377*a451);
  a425=(a425+a451);
  if (res[1]!=0) res[1][332]=a425;
  a401=(a378*a401);
  a425=arg[6]? arg[6][145] : 0;
  a451=(a011*a425);
  a401=(a401+a451);
  a451=(a382*a401);
  a460=(a381*a460);
  a411=(a019*a411);
  a460=(a460+a411);
  a460=(a460/a408);
  a062=(a460-a062);
  a062=(a423*a062);
  a411=(a379*a062);
  a451=(a451+a411);
  a451=(a451/a380);
  a411=(a383*a460);
  a451=(a451-a411);
  a166=(a378*a166);
  a411=(a037*a425);
  a166=(a166+a411);
  a411=(a385*a166);
  a470=arg[6]? arg[6][146] : 0;
  a112=(a384*a470);
  a411=(a411+a112);
  a411=(a382*a411);
  a112=(a386*a062);
  a411=(a411+a112);
  a411=(a388*a411);
  a411=(a411/a380);
  a112=(a387*a460);
  a411=(a411-a112);
  a451=(a451+a411);
  a451=(-a451);
  if (res[1]!=0) res[1][333]=a451;
  a401=(a385*a401);
  a470=(a379*a470);
  a401=(a401+a470);
  a401=(a382*a401);
  a470=(a389*a062);
  a401=(a401+a470);
  a401=(a388*a401);
  a401=(a401/a380);
  a470=(a390*a460);
  a401=(a401-a470);
  a166=(a382*a166);
  a470=(a384*a062);
  a166=(a166+a470);
  a166=(a166/a380);
  a460=(a391*a460);
  a166=(a166-a460);
  a401=(a401-a166);
  if (res[1]!=0) res[1][334]=a401;
  a425=(a382*a425);
  a062=(a378*a062);
  a425=(a425+a062);
  if (res[1]!=0) res[1][335]=a425;
  if (res[1]!=0) res[1][336]=a447;
  if (res[1]!=0) res[1][337]=a484;
  if (res[1]!=0) res[1][338]=a419;
  if (res[1]!=0) res[1][339]=a436;
  if (res[1]!=0) res[1][340]=a398;
  if (res[1]!=0) res[1][341]=a480;
  a480=arg[6]? arg[6][241] : 0;
  a000=(a000*a480);
  a398=(a005*a000);
  a436=arg[6]? arg[6][232] : 0;
  a003=(a003*a436);
  a436=(a002*a003);
  a398=(a398+a436);
  a436=(a049*a398);
  a419=arg[6]? arg[6][229] : 0;
  a419=(a008*a419);
  a484=arg[4]? arg[4][30] : 0;
  a447=arg[4]? arg[4][34] : 0;
  a447=(a484-a447);
  a425=arg[6]? arg[6][200] : 0;
  a062=(a013*a425);
  a401=arg[4]? arg[4][33] : 0;
  a166=(a012*a401);
  a062=(a062+a166);
  a062=(a447+a062);
  a166=arg[6]? arg[6][218] : 0;
  a460=(a016*a166);
  a470=arg[4]? arg[4][38] : 0;
  a451=(a015*a470);
  a460=(a460+a451);
  a062=(a062-a460);
  a460=arg[6]? arg[6][217] : 0;
  a451=(a018*a460);
  a411=arg[4]? arg[4][37] : 0;
  a112=(a017*a411);
  a451=(a451+a112);
  a062=(a062-a451);
  a112=(a034*a062);
  a481=arg[6]? arg[6][198] : 0;
  a021=(a021*a481);
  a021=(a024*a021);
  a479=(a028*a021);
  a080=arg[6]? arg[6][230] : 0;
  a080=(a080/a027);
  a027=arg[6]? arg[6][231] : 0;
  a026=(a026*a027);
  a080=(a080-a026);
  a026=(a023*a080);
  a479=(a479-a026);
  a026=(a030*a479);
  a407=(a032*a026);
  a479=(a029*a479);
  a488=(a020*a479);
  a403=(a407-a488);
  a397=(a014*a403);
  a112=(a112+a397);
  a112=(a419+a112);
  a397=arg[4]? arg[4][31] : 0;
  a474=arg[4]? arg[4][35] : 0;
  a474=(a397-a474);
  a492=(a038*a166);
  a412=arg[4]? arg[4][36] : 0;
  a495=(a015*a412);
  a492=(a492+a495);
  a492=(a474+a492);
  a495=arg[6]? arg[6][216] : 0;
  a018=(a018*a495);
  a411=(a040*a411);
  a018=(a018+a411);
  a492=(a492+a018);
  a411=(a042*a425);
  a420=arg[4]? arg[4][32] : 0;
  a007=(a012*a420);
  a411=(a411+a007);
  a492=(a492-a411);
  a411=(a046*a492);
  a007=(a044*a026);
  a452=(a032*a479);
  a071=(a007-a452);
  a395=(a039*a071);
  a411=(a411+a395);
  a112=(a112+a411);
  a399=(a399*a112);
  a047=(a047*a399);
  a399=(a006*a047);
  a436=(a436+a399);
  a034=(a034*a436);
  a403=(a050*a403);
  a034=(a034+a403);
  a403=arg[6]? arg[6][234] : 0;
  a056=(a056*a403);
  a399=arg[5]? arg[5][30] : 0;
  a112=arg[5]? arg[5][34] : 0;
  a112=(a399-a112);
  a411=(a055*a425);
  a395=arg[5]? arg[5][33] : 0;
  a099=(a012*a395);
  a411=(a411+a099);
  a411=(a112+a411);
  a099=(a057*a166);
  a468=arg[5]? arg[5][38] : 0;
  a152=(a015*a468);
  a099=(a099+a152);
  a411=(a411-a099);
  a460=(a058*a460);
  a099=arg[5]? arg[5][37] : 0;
  a017=(a017*a099);
  a460=(a460+a017);
  a411=(a411-a460);
  a411=(a052*a411);
  a056=(a056+a411);
  a034=(a034-a056);
  a056=(a064*a398);
  a411=(a031*a062);
  a017=(a060*a026);
  a488=(a017-a488);
  a152=(a014*a488);
  a411=(a411+a152);
  a411=(a419+a411);
  a152=(a045*a492);
  a007=(a007+a452);
  a422=(a039*a007);
  a152=(a152+a422);
  a411=(a411+a152);
  a433=(a433*a411);
  a063=(a063*a433);
  a433=(a006*a063);
  a056=(a056+a433);
  a031=(a031*a056);
  a488=(a065*a488);
  a031=(a031+a488);
  a034=(a034+a031);
  a031=(a077*a398);
  a488=(a070*a062);
  a433=(a068*a026);
  a411=(a066*a479);
  a152=(a433-a411);
  a422=(a014*a152);
  a488=(a488+a422);
  a488=(a419+a488);
  a422=(a075*a492);
  a171=(a073*a026);
  a457=(a068*a479);
  a489=(a171-a457);
  a009=(a039*a489);
  a422=(a422+a009);
  a488=(a488+a422);
  a418=(a418*a488);
  a076=(a076*a418);
  a418=(a006*a076);
  a031=(a031+a418);
  a070=(a070*a031);
  a152=(a078*a152);
  a070=(a070+a152);
  a034=(a034+a070);
  a070=(a083*a398);
  a152=(a067*a062);
  a418=(a079*a026);
  a411=(a418-a411);
  a488=(a014*a411);
  a152=(a152+a488);
  a152=(a419+a152);
  a488=(a074*a492);
  a171=(a171+a457);
  a422=(a039*a171);
  a488=(a488+a422);
  a152=(a152+a488);
  a441=(a441*a152);
  a082=(a082*a441);
  a441=(a006*a082);
  a070=(a070+a441);
  a067=(a067*a070);
  a411=(a084*a411);
  a067=(a067+a411);
  a034=(a034+a067);
  a067=(a096*a398);
  a411=(a089*a062);
  a441=(a087*a026);
  a152=(a085*a479);
  a488=(a441-a152);
  a422=(a014*a488);
  a411=(a411+a422);
  a411=(a419+a411);
  a422=(a094*a492);
  a009=(a092*a026);
  a414=(a087*a479);
  a486=(a009-a414);
  a463=(a039*a486);
  a422=(a422+a463);
  a411=(a411+a422);
  a440=(a440*a411);
  a095=(a095*a440);
  a440=(a006*a095);
  a067=(a067+a440);
  a089=(a089*a067);
  a488=(a097*a488);
  a089=(a089+a488);
  a034=(a034+a089);
  a089=(a102*a398);
  a488=(a086*a062);
  a440=(a098*a026);
  a152=(a440-a152);
  a411=(a014*a152);
  a488=(a488+a411);
  a488=(a419+a488);
  a411=(a093*a492);
  a009=(a009+a414);
  a422=(a039*a009);
  a411=(a411+a422);
  a488=(a488+a411);
  a450=(a450*a488);
  a101=(a101*a450);
  a450=(a006*a101);
  a089=(a089+a450);
  a086=(a086*a089);
  a152=(a103*a152);
  a086=(a086+a152);
  a034=(a034+a086);
  a086=(a109*a398);
  a152=(a033*a062);
  a450=(a044*a479);
  a407=(a407-a450);
  a488=(a014*a407);
  a152=(a152+a488);
  a152=(a419+a152);
  a488=(a107*a492);
  a411=(a020*a026);
  a422=(a411-a452);
  a463=(a039*a422);
  a488=(a488+a463);
  a152=(a152+a488);
  a449=(a449*a152);
  a108=(a108*a449);
  a449=(a006*a108);
  a086=(a086+a449);
  a033=(a033*a086);
  a407=(a110*a407);
  a033=(a033+a407);
  a034=(a034+a033);
  a033=(a116*a398);
  a407=(a069*a062);
  a449=(a073*a479);
  a433=(a433-a449);
  a152=(a014*a433);
  a407=(a407+a152);
  a407=(a419+a407);
  a152=(a114*a492);
  a488=(a066*a026);
  a463=(a488-a457);
  a061=(a039*a463);
  a152=(a152+a061);
  a407=(a407+a152);
  a417=(a417*a407);
  a115=(a115*a417);
  a417=(a006*a115);
  a033=(a033+a417);
  a069=(a069*a033);
  a433=(a117*a433);
  a069=(a069+a433);
  a034=(a034+a069);
  a069=(a123*a398);
  a433=(a088*a062);
  a417=(a092*a479);
  a441=(a441-a417);
  a407=(a014*a441);
  a433=(a433+a407);
  a433=(a419+a433);
  a407=(a121*a492);
  a152=(a085*a026);
  a061=(a152-a414);
  a475=(a039*a061);
  a407=(a407+a475);
  a433=(a433+a407);
  a439=(a439*a433);
  a122=(a122*a439);
  a439=(a006*a122);
  a069=(a069+a439);
  a088=(a088*a069);
  a441=(a124*a441);
  a088=(a088+a441);
  a034=(a034+a088);
  a088=(a125*a398);
  a441=(a104*a062);
  a017=(a017-a450);
  a450=(a014*a017);
  a441=(a441+a450);
  a441=(a419+a441);
  a450=(a106*a492);
  a411=(a411+a452);
  a452=(a039*a411);
  a450=(a450+a452);
  a441=(a441+a450);
  a448=(a448*a441);
  a043=(a043*a448);
  a448=(a006*a043);
  a088=(a088+a448);
  a104=(a104*a088);
  a017=(a126*a017);
  a104=(a104+a017);
  a034=(a034+a104);
  a104=(a127*a398);
  a017=(a111*a062);
  a418=(a418-a449);
  a449=(a014*a418);
  a017=(a017+a449);
  a017=(a419+a017);
  a449=(a113*a492);
  a488=(a488+a457);
  a457=(a039*a488);
  a449=(a449+a457);
  a017=(a017+a449);
  a437=(a437*a017);
  a072=(a072*a437);
  a437=(a006*a072);
  a104=(a104+a437);
  a111=(a111*a104);
  a418=(a128*a418);
  a111=(a111+a418);
  a034=(a034+a111);
  a111=(a129*a398);
  a418=(a118*a062);
  a440=(a440-a417);
  a417=(a014*a440);
  a418=(a418+a417);
  a418=(a419+a418);
  a417=(a120*a492);
  a152=(a152+a414);
  a414=(a039*a152);
  a417=(a417+a414);
  a418=(a418+a417);
  a446=(a446*a418);
  a091=(a091*a446);
  a446=(a006*a091);
  a111=(a111+a446);
  a118=(a118*a111);
  a440=(a130*a440);
  a118=(a118+a440);
  a034=(a034+a118);
  a118=(a135*a398);
  a440=(a030*a062);
  a014=(a014*a479);
  a440=(a440-a014);
  a014=(a419+a440);
  a446=(a029*a492);
  a039=(a039*a026);
  a446=(a446+a039);
  a014=(a014-a446);
  a455=(a455*a014);
  a134=(a134*a455);
  a455=(a006*a134);
  a118=(a118+a455);
  a118=(a030*a118);
  a136=(a136*a479);
  a118=(a118-a136);
  a034=(a034+a118);
  a137=(a137*a480);
  a005=(a005*a137);
  a003=(a001*a003);
  a005=(a005+a003);
  a003=(a133*a005);
  a419=(a419+a446);
  a419=(a419-a440);
  a428=(a428*a419);
  a131=(a131*a428);
  a428=(a138*a131);
  a003=(a003+a428);
  a030=(a030*a003);
  a139=(a139*a479);
  a030=(a030-a139);
  a034=(a034+a030);
  if (res[1]!=0) res[1][342]=a034;
  a046=(a046*a436);
  a050=(a050*a071);
  a046=(a046+a050);
  a143=(a143*a403);
  a403=arg[5]? arg[5][31] : 0;
  a050=arg[5]? arg[5][35] : 0;
  a050=(a403-a050);
  a071=(a142*a166);
  a436=arg[5]? arg[5][36] : 0;
  a015=(a015*a436);
  a071=(a071+a015);
  a071=(a050+a071);
  a058=(a058*a495);
  a040=(a040*a099);
  a058=(a058+a040);
  a071=(a071+a058);
  a040=(a145*a425);
  a099=arg[5]? arg[5][32] : 0;
  a012=(a012*a099);
  a040=(a040+a012);
  a071=(a071-a040);
  a052=(a052*a071);
  a143=(a143+a052);
  a046=(a046-a143);
  a045=(a045*a056);
  a065=(a065*a007);
  a045=(a045+a065);
  a046=(a046+a045);
  a075=(a075*a031);
  a078=(a078*a489);
  a075=(a075+a078);
  a046=(a046+a075);
  a074=(a074*a070);
  a084=(a084*a171);
  a074=(a074+a084);
  a046=(a046+a074);
  a094=(a094*a067);
  a097=(a097*a486);
  a094=(a094+a097);
  a046=(a046+a094);
  a093=(a093*a089);
  a103=(a103*a009);
  a093=(a093+a103);
  a046=(a046+a093);
  a107=(a107*a086);
  a110=(a110*a422);
  a107=(a107+a110);
  a046=(a046+a107);
  a114=(a114*a033);
  a117=(a117*a463);
  a114=(a114+a117);
  a046=(a046+a114);
  a121=(a121*a069);
  a124=(a124*a061);
  a121=(a121+a124);
  a046=(a046+a121);
  a106=(a106*a088);
  a126=(a126*a411);
  a106=(a106+a126);
  a046=(a046+a106);
  a113=(a113*a104);
  a128=(a128*a488);
  a113=(a113+a128);
  a046=(a046+a113);
  a120=(a120*a111);
  a130=(a130*a152);
  a120=(a120+a130);
  a046=(a046+a120);
  a133=(a133*a398);
  a006=(a006*a131);
  a133=(a133+a006);
  a133=(a029*a133);
  a146=(a146*a026);
  a133=(a133+a146);
  a046=(a046+a133);
  a135=(a135*a005);
  a134=(a138*a134);
  a135=(a135+a134);
  a029=(a029*a135);
  a147=(a147*a026);
  a029=(a029+a147);
  a046=(a046+a029);
  if (res[1]!=0) res[1][343]=a046;
  if (res[1]!=0) res[1][344]=a135;
  a049=(a049*a005);
  a047=(a138*a047);
  a049=(a049+a047);
  if (res[1]!=0) res[1][345]=a049;
  a077=(a077*a005);
  a076=(a138*a076);
  a077=(a077+a076);
  if (res[1]!=0) res[1][346]=a077;
  a096=(a096*a005);
  a095=(a138*a095);
  a096=(a096+a095);
  if (res[1]!=0) res[1][347]=a096;
  a123=(a123*a005);
  a122=(a138*a122);
  a123=(a123+a122);
  if (res[1]!=0) res[1][348]=a123;
  a116=(a116*a005);
  a115=(a138*a115);
  a116=(a116+a115);
  if (res[1]!=0) res[1][349]=a116;
  a109=(a109*a005);
  a108=(a138*a108);
  a109=(a109+a108);
  if (res[1]!=0) res[1][350]=a109;
  if (res[1]!=0) res[1][351]=a003;
  a125=(a125*a005);
  a043=(a138*a043);
  a125=(a125+a043);
  if (res[1]!=0) res[1][352]=a125;
  a127=(a127*a005);
  a072=(a138*a072);
  a127=(a127+a072);
  if (res[1]!=0) res[1][353]=a127;
  a129=(a129*a005);
  a091=(a138*a091);
  a129=(a129+a091);
  if (res[1]!=0) res[1][354]=a129;
  a102=(a102*a005);
  a101=(a138*a101);
  a102=(a102+a101);
  if (res[1]!=0) res[1][355]=a102;
  a083=(a083*a005);
  a082=(a138*a082);
  a083=(a083+a082);
  if (res[1]!=0) res[1][356]=a083;
  a064=(a064*a005);
  a138=(a138*a063);
  a064=(a064+a138);
  if (res[1]!=0) res[1][357]=a064;
  a027=(a159*a027);
  a161=(a161*a027);
  a027=arg[6]? arg[6][233] : 0;
  a160=(a160*a027);
  a161=(a161+a160);
  a161=(a163*a161);
  a343=(a343*a481);
  a162=(a162*a343);
  a161=(a161+a162);
  a165=(a165*a161);
  a081=(a081*a080);
  a164=(a164*a081);
  a165=(a165-a164);
  a135=(a135+a165);
  if (res[1]!=0) res[1][358]=a135;
  a049=(a049+a165);
  if (res[1]!=0) res[1][359]=a049;
  a077=(a077+a165);
  if (res[1]!=0) res[1][360]=a077;
  a096=(a096+a165);
  if (res[1]!=0) res[1][361]=a096;
  a123=(a123+a165);
  if (res[1]!=0) res[1][362]=a123;
  a116=(a116+a165);
  if (res[1]!=0) res[1][363]=a116;
  a109=(a109+a165);
  if (res[1]!=0) res[1][364]=a109;
  a003=(a003+a165);
  if (res[1]!=0) res[1][365]=a003;
  a125=(a125+a165);
  if (res[1]!=0) res[1][366]=a125;
  a127=(a127+a165);
  if (res[1]!=0) res[1][367]=a127;
  a129=(a129+a165);
  if (res[1]!=0) res[1][368]=a129;
  a102=(a102+a165);
  if (res[1]!=0) res[1][369]=a102;
  a083=(a083+a165);
  if (res[1]!=0) res[1][370]=a083;
  a064=(a064+a165);
  if (res[1]!=0) res[1][371]=a064;
  a064=(a008*a481);
  a064=(a024*a064);
  a028=(a028*a064);
  a080=(a158*a080);
  a028=(a028-a080);
  if (res[1]!=0) res[1][372]=a028;
  if (res[1]!=0) res[1][373]=a028;
  if (res[1]!=0) res[1][374]=a028;
  if (res[1]!=0) res[1][375]=a028;
  if (res[1]!=0) res[1][376]=a028;
  if (res[1]!=0) res[1][377]=a028;
  if (res[1]!=0) res[1][378]=a028;
  if (res[1]!=0) res[1][379]=a028;
  if (res[1]!=0) res[1][380]=a028;
  if (res[1]!=0) res[1][381]=a028;
  if (res[1]!=0) res[1][382]=a028;
  if (res[1]!=0) res[1][383]=a028;
  if (res[1]!=0) res[1][384]=a028;
  if (res[1]!=0) res[1][385]=a028;
  a000=(a169*a000);
  a028=arg[6]? arg[6][238] : 0;
  a004=(a004*a028);
  a002=(a002*a004);
  a000=(a000+a002);
  a002=(a189*a000);
  a028=arg[6]? arg[6][235] : 0;
  a008=(a008*a028);
  a028=(a173*a470);
  a080=arg[6]? arg[6][199] : 0;
  a165=(a080-a166);
  a083=(a016*a165);
  a028=(a028+a083);
  a028=(a447+a028);
  a028=(a028-a451);
  a083=(a175*a401);
  a102=(a080-a425);
  a129=(a013*a102);
  a083=(a083+a129);
  a028=(a028-a083);
  a083=(a183*a028);
  a021=(a178*a021);
  a129=arg[6]? arg[6][236] : 0;
  a129=(a129/a177);
  a177=arg[6]? arg[6][237] : 0;
  a176=(a176*a177);
  a129=(a129-a176);
  a023=(a023*a129);
  a021=(a021-a023);
  a023=(a180*a021);
  a176=(a032*a023);
  a021=(a179*a021);
  a127=(a020*a021);
  a125=(a176-a127);
  a003=(a174*a125);
  a083=(a083+a003);
  a083=(a008+a083);
  a474=(a474+a018);
  a018=(a175*a420);
  a003=(a042*a102);
  a018=(a018+a003);
  a018=(a474+a018);
  a003=(a173*a412);
  a109=(a038*a165);
  a003=(a003+a109);
  a018=(a018-a003);
  a003=(a187*a018);
  a109=(a044*a023);
  a032=(a032*a021);
  a116=(a109-a032);
  a123=(a041*a116);
  a003=(a003+a123);
  a083=(a083+a003);
  a415=(a415*a083);
  a188=(a188*a415);
  a415=(a170*a188);
  a002=(a002+a415);
  a183=(a183*a002);
  a125=(a190*a125);
  a183=(a183+a125);
  a125=arg[6]? arg[6][240] : 0;
  a054=(a054*a125);
  a468=(a173*a468);
  a057=(a057*a165);
  a468=(a468+a057);
  a112=(a112+a468);
  a112=(a112-a460);
  a460=(a175*a395);
  a468=(a055*a102);
  a460=(a460+a468);
  a112=(a112-a460);
  a112=(a192*a112);
  a054=(a054+a112);
  a183=(a183-a054);
  a054=(a195*a000);
  a112=(a181*a028);
  a060=(a060*a023);
  a127=(a060-a127);
  a460=(a174*a127);
  a112=(a112+a460);
  a112=(a008+a112);
  a460=(a186*a018);
  a109=(a109+a032);
  a468=(a041*a109);
  a460=(a460+a468);
  a112=(a112+a460);
  a432=(a432*a112);
  a194=(a194*a432);
  a432=(a170*a194);
  a054=(a054+a432);
  a181=(a181*a054);
  a127=(a196*a127);
  a181=(a181+a127);
  a183=(a183+a181);
  a181=(a205*a000);
  a127=(a199*a028);
  a432=(a068*a023);
  a112=(a066*a021);
  a460=(a432-a112);
  a468=(a174*a460);
  a127=(a127+a468);
  a127=(a008+a127);
  a468=(a203*a018);
  a057=(a073*a023);
  a068=(a068*a021);
  a415=(a057-a068);
  a083=(a041*a415);
  a468=(a468+a083);
  a127=(a127+a468);
  a090=(a090*a127);
  a204=(a204*a090);
  a090=(a170*a204);
  a181=(a181+a090);
  a199=(a199*a181);
  a460=(a206*a460);
  a199=(a199+a460);
  a183=(a183+a199);
  a199=(a210*a000);
  a460=(a197*a028);
  a079=(a079*a023);
  a112=(a079-a112);
  a090=(a174*a112);
  a460=(a460+a090);
  a460=(a008+a460);
  a090=(a202*a018);
  a057=(a057+a068);
  a127=(a041*a057);
  a090=(a090+a127);
  a460=(a460+a090);
  a467=(a467*a460);
  a209=(a209*a467);
  a467=(a170*a209);
  a199=(a199+a467);
  a197=(a197*a199);
  a112=(a211*a112);
  a197=(a197+a112);
  a183=(a183+a197);
  a197=(a220*a000);
  a112=(a214*a028);
  a467=(a087*a023);
  a460=(a085*a021);
  a090=(a467-a460);
  a127=(a174*a090);
  a112=(a112+a127);
  a112=(a008+a112);
  a127=(a218*a018);
  a468=(a092*a023);
  a087=(a087*a021);
  a083=(a468-a087);
  a003=(a041*a083);
  a127=(a127+a003);
  a112=(a112+a127);
  a461=(a461*a112);
  a219=(a219*a461);
  a461=(a170*a219);
  a197=(a197+a461);
  a214=(a214*a197);
  a090=(a221*a090);
  a214=(a214+a090);
  a183=(a183+a214);
  a214=(a225*a000);
  a090=(a212*a028);
  a098=(a098*a023);
  a460=(a098-a460);
  a461=(a174*a460);
  a090=(a090+a461);
  a090=(a008+a090);
  a461=(a217*a018);
  a468=(a468+a087);
  a112=(a041*a468);
  a461=(a461+a112);
  a090=(a090+a461);
  a456=(a456*a090);
  a224=(a224*a456);
  a456=(a170*a224);
  a214=(a214+a456);
  a212=(a212*a214);
  a460=(a226*a460);
  a212=(a212+a460);
  a183=(a183+a212);
  a212=(a232*a000);
  a460=(a182*a028);
  a044=(a044*a021);
  a176=(a176-a044);
  a456=(a174*a176);
  a460=(a460+a456);
  a460=(a008+a460);
  a456=(a230*a018);
  a020=(a020*a023);
  a090=(a020-a032);
  a461=(a041*a090);
  a456=(a456+a461);
  a460=(a460+a456);
  a464=(a464*a460);
  a231=(a231*a464);
  a464=(a170*a231);
  a212=(a212+a464);
  a182=(a182*a212);
  a176=(a233*a176);
  a182=(a182+a176);
  a183=(a183+a182);
  a182=(a239*a000);
  a176=(a198*a028);
  a073=(a073*a021);
  a432=(a432-a073);
  a464=(a174*a432);
  a176=(a176+a464);
  a176=(a008+a176);
  a464=(a237*a018);
  a066=(a066*a023);
  a460=(a066-a068);
  a456=(a041*a460);
  a464=(a464+a456);
  a176=(a176+a464);
  a119=(a119*a176);
  a238=(a238*a119);
  a119=(a170*a238);
  a182=(a182+a119);
  a198=(a198*a182);
  a432=(a240*a432);
  a198=(a198+a432);
  a183=(a183+a198);
  a198=(a246*a000);
  a432=(a213*a028);
  a092=(a092*a021);
  a467=(a467-a092);
  a119=(a174*a467);
  a432=(a432+a119);
  a432=(a008+a432);
  a119=(a244*a018);
  a085=(a085*a023);
  a176=(a085-a087);
  a464=(a041*a176);
  a119=(a119+a464);
  a432=(a432+a119);
  a035=(a035*a432);
  a245=(a245*a035);
  a035=(a170*a245);
  a198=(a198+a035);
  a213=(a213*a198);
  a467=(a247*a467);
  a213=(a213+a467);
  a183=(a183+a213);
  a213=(a248*a000);
  a467=(a227*a028);
  a060=(a060-a044);
  a044=(a174*a060);
  a467=(a467+a044);
  a467=(a008+a467);
  a044=(a229*a018);
  a020=(a020+a032);
  a032=(a041*a020);
  a044=(a044+a032);
  a467=(a467+a044);
  a458=(a458*a467);
  a185=(a185*a458);
  a458=(a170*a185);
  a213=(a213+a458);
  a227=(a227*a213);
  a060=(a249*a060);
  a227=(a227+a060);
  a183=(a183+a227);
  a227=(a250*a000);
  a060=(a234*a028);
  a079=(a079-a073);
  a073=(a174*a079);
  a060=(a060+a073);
  a060=(a008+a060);
  a073=(a236*a018);
  a066=(a066+a068);
  a068=(a041*a066);
  a073=(a073+a068);
  a060=(a060+a073);
  a406=(a406*a060);
  a201=(a201*a406);
  a406=(a170*a201);
  a227=(a227+a406);
  a234=(a234*a227);
  a079=(a251*a079);
  a234=(a234+a079);
  a183=(a183+a234);
  a234=(a252*a000);
  a079=(a241*a028);
  a098=(a098-a092);
  a092=(a174*a098);
  a079=(a079+a092);
  a079=(a008+a079);
  a092=(a243*a018);
  a085=(a085+a087);
  a087=(a041*a085);
  a092=(a092+a087);
  a079=(a079+a092);
  a462=(a462*a079);
  a216=(a216*a462);
  a462=(a170*a216);
  a234=(a234+a462);
  a241=(a241*a234);
  a098=(a253*a098);
  a241=(a241+a098);
  a183=(a183+a241);
  a241=(a258*a000);
  a098=(a180*a028);
  a174=(a174*a021);
  a098=(a098-a174);
  a174=(a008+a098);
  a462=(a179*a018);
  a041=(a041*a023);
  a462=(a462+a041);
  a174=(a174-a462);
  a454=(a454*a174);
  a257=(a257*a454);
  a454=(a170*a257);
  a241=(a241+a454);
  a241=(a180*a241);
  a259=(a259*a021);
  a241=(a241-a259);
  a183=(a183+a241);
  a169=(a169*a137);
  a001=(a001*a004);
  a169=(a169+a001);
  a001=(a256*a169);
  a008=(a008+a462);
  a008=(a008-a098);
  a254=(a254*a008);
  a048=(a048*a254);
  a254=(a260*a048);
  a001=(a001+a254);
  a180=(a180*a001);
  a261=(a261*a021);
  a180=(a180-a261);
  a183=(a183+a180);
  if (res[1]!=0) res[1][386]=a183;
  a187=(a187*a002);
  a190=(a190*a116);
  a187=(a187+a190);
  a141=(a141*a125);
  a050=(a050+a058);
  a175=(a175*a099);
  a102=(a145*a102);
  a175=(a175+a102);
  a050=(a050+a175);
  a173=(a173*a436);
  a142=(a142*a165);
  a173=(a173+a142);
  a050=(a050-a173);
  a192=(a192*a050);
  a141=(a141+a192);
  a187=(a187-a141);
  a186=(a186*a054);
  a196=(a196*a109);
  a186=(a186+a196);
  a187=(a187+a186);
  a203=(a203*a181);
  a206=(a206*a415);
  a203=(a203+a206);
  a187=(a187+a203);
  a202=(a202*a199);
  a211=(a211*a057);
  a202=(a202+a211);
  a187=(a187+a202);
  a218=(a218*a197);
  a221=(a221*a083);
  a218=(a218+a221);
  a187=(a187+a218);
  a217=(a217*a214);
  a226=(a226*a468);
  a217=(a217+a226);
  a187=(a187+a217);
  a230=(a230*a212);
  a233=(a233*a090);
  a230=(a230+a233);
  a187=(a187+a230);
  a237=(a237*a182);
  a240=(a240*a460);
  a237=(a237+a240);
  a187=(a187+a237);
  a244=(a244*a198);
  a247=(a247*a176);
  a244=(a244+a247);
  a187=(a187+a244);
  a229=(a229*a213);
  a249=(a249*a020);
  a229=(a229+a249);
  a187=(a187+a229);
  a236=(a236*a227);
  a251=(a251*a066);
  a236=(a236+a251);
  a187=(a187+a236);
  a243=(a243*a234);
  a253=(a253*a085);
  a243=(a243+a253);
  a187=(a187+a243);
  a256=(a256*a000);
  a170=(a170*a048);
  a256=(a256+a170);
  a256=(a179*a256);
  a144=(a144*a023);
  a256=(a256+a144);
  a187=(a187+a256);
  a258=(a258*a169);
  a257=(a260*a257);
  a258=(a258+a257);
  a179=(a179*a258);
  a262=(a262*a023);
  a179=(a179+a262);
  a187=(a187+a179);
  if (res[1]!=0) res[1][387]=a187;
  if (res[1]!=0) res[1][388]=a258;
  a189=(a189*a169);
  a188=(a260*a188);
  a189=(a189+a188);
  if (res[1]!=0) res[1][389]=a189;
  a205=(a205*a169);
  a204=(a260*a204);
  a205=(a205+a204);
  if (res[1]!=0) res[1][390]=a205;
  a220=(a220*a169);
  a219=(a260*a219);
  a220=(a220+a219);
  if (res[1]!=0) res[1][391]=a220;
  a246=(a246*a169);
  a245=(a260*a245);
  a246=(a246+a245);
  if (res[1]!=0) res[1][392]=a246;
  a239=(a239*a169);
  a238=(a260*a238);
  a239=(a239+a238);
  if (res[1]!=0) res[1][393]=a239;
  a232=(a232*a169);
  a231=(a260*a231);
  a232=(a232+a231);
  if (res[1]!=0) res[1][394]=a232;
  if (res[1]!=0) res[1][395]=a001;
  a248=(a248*a169);
  a185=(a260*a185);
  a248=(a248+a185);
  if (res[1]!=0) res[1][396]=a248;
  a250=(a250*a169);
  a201=(a260*a201);
  a250=(a250+a201);
  if (res[1]!=0) res[1][397]=a250;
  a252=(a252*a169);
  a216=(a260*a216);
  a252=(a252+a216);
  if (res[1]!=0) res[1][398]=a252;
  a225=(a225*a169);
  a224=(a260*a224);
  a225=(a225+a224);
  if (res[1]!=0) res[1][399]=a225;
  a210=(a210*a169);
  a209=(a260*a209);
  a210=(a210+a209);
  if (res[1]!=0) res[1][400]=a210;
  a195=(a195*a169);
  a260=(a260*a194);
  a195=(a195+a260);
  if (res[1]!=0) res[1][401]=a195;
  a177=(a159*a177);
  a275=(a275*a177);
  a177=arg[6]? arg[6][239] : 0;
  a274=(a274*a177);
  a275=(a275+a274);
  a275=(a163*a275);
  a276=(a276*a343);
  a275=(a275+a276);
  a278=(a278*a275);
  a193=(a193*a129);
  a277=(a277*a193);
  a278=(a278-a277);
  a258=(a258+a278);
  if (res[1]!=0) res[1][402]=a258;
  a189=(a189+a278);
  if (res[1]!=0) res[1][403]=a189;
  a205=(a205+a278);
  if (res[1]!=0) res[1][404]=a205;
  a220=(a220+a278);
  if (res[1]!=0) res[1][405]=a220;
  a246=(a246+a278);
  if (res[1]!=0) res[1][406]=a246;
  a239=(a239+a278);
  if (res[1]!=0) res[1][407]=a239;
  a232=(a232+a278);
  if (res[1]!=0) res[1][408]=a232;
  a001=(a001+a278);
  if (res[1]!=0) res[1][409]=a001;
  a248=(a248+a278);
  if (res[1]!=0) res[1][410]=a248;
  a250=(a250+a278);
  if (res[1]!=0) res[1][411]=a250;
  a252=(a252+a278);
  if (res[1]!=0) res[1][412]=a252;
  a225=(a225+a278);
  if (res[1]!=0) res[1][413]=a225;
  a210=(a210+a278);
  if (res[1]!=0) res[1][414]=a210;
  a195=(a195+a278);
  if (res[1]!=0) res[1][415]=a195;
  a178=(a178*a064);
  a158=(a158*a129);
  a178=(a178-a158);
  if (res[1]!=0) res[1][416]=a178;
  if (res[1]!=0) res[1][417]=a178;
  if (res[1]!=0) res[1][418]=a178;
  if (res[1]!=0) res[1][419]=a178;
  if (res[1]!=0) res[1][420]=a178;
  if (res[1]!=0) res[1][421]=a178;
  if (res[1]!=0) res[1][422]=a178;
  if (res[1]!=0) res[1][423]=a178;
  if (res[1]!=0) res[1][424]=a178;
  if (res[1]!=0) res[1][425]=a178;
  if (res[1]!=0) res[1][426]=a178;
  if (res[1]!=0) res[1][427]=a178;
  if (res[1]!=0) res[1][428]=a178;
  if (res[1]!=0) res[1][429]=a178;
  a178=arg[6]? arg[6][249] : 0;
  a191=(a191*a178);
  a158=arg[5]? arg[5][39] : 0;
  a158=(a273*a158);
  a129=arg[6]? arg[6][243] : 0;
  a266=(a266*a129);
  a158=(a158+a266);
  a158=(a051*a158);
  a266=arg[6]? arg[6][245] : 0;
  a265=(a265*a266);
  a158=(a158+a265);
  a158=(a158/a149);
  a265=arg[6]? arg[6][242] : 0;
  a264=(a264*a265);
  a158=(a158-a264);
  a395=(a172*a395);
  a264=arg[6]? arg[6][201] : 0;
  a080=(a080+a264);
  a080=(a080-a425);
  a055=(a055*a080);
  a395=(a395+a055);
  a399=(a399-a395);
  a399=(a155*a399);
  a395=arg[6]? arg[6][244] : 0;
  a055=(a154*a395);
  a053=(a053*a055);
  a399=(a399+a053);
  a053=(a158+a399);
  a099=(a172*a099);
  a145=(a145*a080);
  a099=(a099+a145);
  a403=(a403+a099);
  a403=(a154*a403);
  a395=(a155*a395);
  a140=(a140*a395);
  a403=(a403-a140);
  a053=(a053-a403);
  a053=(a267*a053);
  a191=(a191+a053);
  a268=(a268?a191:0);
  a191=arg[4]? arg[4][39] : 0;
  a273=(a273*a191);
  a168=(a168*a129);
  a273=(a273+a168);
  a051=(a051*a273);
  a167=(a167*a266);
  a051=(a051+a167);
  a051=(a051/a149);
  a148=(a148*a265);
  a051=(a051-a148);
  a148=arg[6]? arg[6][254] : 0;
  a167=(a051-a148);
  a266=arg[6]? arg[6][250] : 0;
  a167=(a167-a266);
  a401=(a172*a401);
  a013=(a013*a080);
  a401=(a401+a013);
  a484=(a484-a401);
  a155=(a155*a484);
  a010=(a010*a055);
  a155=(a155+a010);
  a167=(a167+a155);
  a010=arg[6]? arg[6][255] : 0;
  a271=(a271*a010);
  a010=arg[6]? arg[6][256] : 0;
  a022=(a022*a265);
  a149=(a149*a481);
  a022=(a022+a149);
  a022=(a024*a022);
  a010=(a010+a022);
  a279=(a279*a010);
  a157=(a157*a279);
  a271=(a271+a157);
  a167=(a167-a271);
  a172=(a172*a420);
  a042=(a042*a080);
  a172=(a172+a042);
  a397=(a397+a172);
  a154=(a154*a397);
  a036=(a036*a395);
  a154=(a154-a036);
  a167=(a167-a154);
  a059=(a059*a167);
  a059=(a284*a059);
  a167=arg[6]? arg[6][247] : 0;
  a283=(a283?a167:0);
  a167=arg[6]? arg[6][246] : 0;
  a282=(a282?a167:0);
  a283=(a283+a282);
  a269=(a269*a283);
  a059=(a059+a269);
  a268=(a268+a059);
  a263=(a263*a178);
  a399=(a399-a158);
  a399=(a399+a403);
  a267=(a267*a399);
  a263=(a263+a267);
  a263=(-a263);
  a287=(a287?a263:0);
  a268=(a268+a287);
  a148=(a148+a266);
  a148=(a148+a051);
  a148=(a155-a148);
  a148=(a148+a154);
  a266=arg[6]? arg[6][257] : 0;
  a272=(a272*a266);
  a266=arg[6]? arg[6][258] : 0;
  a266=(a266+a022);
  a285=(a285*a266);
  a153=(a153*a285);
  a272=(a272+a153);
  a148=(a148-a272);
  a465=(a465*a148);
  a284=(a284*a465);
  a286=(a286*a283);
  a284=(a284+a286);
  a268=(a268-a284);
  if (res[1]!=0) res[1][430]=a268;
  if (res[1]!=0) res[1][431]=a283;
  a051=(a051+a155);
  a051=(a051-a154);
  if (res[1]!=0) res[1][432]=a051;
  a051=arg[6]? arg[6][195] : 0;
  a163=(a163*a051);
  a343=(a156*a343);
  a163=(a163+a343);
  a280=(a280*a163);
  a470=(a281*a470);
  a425=(a425-a166);
  a016=(a016*a425);
  a470=(a470+a016);
  a447=(a447+a470);
  a470=(a447-a451);
  a016=arg[6]? arg[6][202] : 0;
  a166=(a290*a016);
  a343=arg[6]? arg[6][203] : 0;
  a154=(a024*a481);
  a343=(a343+a154);
  a154=(a289*a343);
  a155=(a288*a154);
  a166=(a166+a155);
  a470=(a470+a166);
  a155=(a270*a470);
  a280=(a280+a155);
  if (res[1]!=0) res[1][433]=a280;
  a293=(a293*a163);
  a281=(a281*a412);
  a038=(a038*a425);
  a281=(a281+a038);
  a038=(a474-a281);
  a289=(a289*a016);
  a343=(a290*a343);
  a288=(a288*a343);
  a289=(a289-a288);
  a038=(a038+a289);
  a270=(a270*a038);
  a293=(a293+a270);
  if (res[1]!=0) res[1][434]=a293;
  if (res[1]!=0) res[1][435]=a470;
  if (res[1]!=0) res[1][436]=a038;
  a426=(a426*a470);
  a434=(a434*a038);
  a426=(a426+a434);
  a426=(a426/a402);
  if (res[1]!=0) res[1][437]=a426;
  a402=arg[6]? arg[6][204] : 0;
  a434=(a402-a426);
  if (res[1]!=0) res[1][438]=a434;
  a434=arg[6]? arg[6][259] : 0;
  a156=(a156*a434);
  a297=(a297*a051);
  a156=(a156+a297);
  a295=(a295*a156);
  a298=(a298*a426);
  a295=(a295+a298);
  a290=(a290*a295);
  a299=(a299*a154);
  a290=(a290+a299);
  if (res[1]!=0) res[1][439]=a290;
  a290=arg[6]? arg[6][205] : 0;
  a151=(a151*a290);
  a301=(a301*a151);
  a151=arg[6]? arg[6][206] : 0;
  a300=(a300*a151);
  a301=(a301+a300);
  a304=(a304*a301);
  a301=arg[6]? arg[6][207] : 0;
  a303=(a303*a301);
  a302=(a302*a303);
  a304=(a304+a302);
  a304=(a304/a306);
  a306=arg[6]? arg[6][209] : 0;
  a305=(a305*a306);
  a304=(a304-a305);
  a223=(a223*a304);
  a329=(a329*a223);
  a306=(a306/a296);
  a309=(a309*a402);
  a306=(a306-a309);
  a444=(a444*a306);
  a444=(a444/a313);
  a447=(a447+a166);
  a447=(a447-a451);
  a222=(a222*a447);
  a474=(a474+a289);
  a474=(a474-a281);
  a404=(a404*a474);
  a222=(a222+a404);
  a292=(a222/a292);
  a431=(a431*a402);
  a405=(a405*a431);
  a292=(a292-a405);
  a311=(a311*a292);
  a311=(a311/a312);
  a100=(a100*a292);
  a396=(a396*a100);
  a311=(a311-a396);
  a150=(a150*a311);
  a444=(a444+a150);
  a150=(a444/a025);
  a314=(a311/a314);
  a228=(a228*a314);
  a150=(a150+a228);
  a328=(a328*a150);
  a317=(a317*a311);
  a316=(a316*a314);
  a235=(a235*a316);
  a291=(a291*a235);
  a317=(a317+a291);
  a215=(a215*a317);
  a291=(a317+a215);
  a215=(a318*a215);
  a319=(a319*a317);
  a215=(a215+a319);
  a291=(a291+a215);
  a215=(a318*a215);
  a321=(a321*a317);
  a215=(a215+a321);
  a291=(a291+a215);
  a215=(a318*a215);
  a322=(a322*a317);
  a215=(a215+a322);
  a291=(a291+a215);
  a215=(a318*a215);
  a323=(a323*a317);
  a215=(a215+a323);
  a323=(a291+a215);
  a215=(a318*a215);
  a324=(a324*a317);
  a215=(a215+a324);
  a323=(a323+a215);
  a215=(a318*a215);
  a326=(a326*a317);
  a215=(a215+a326);
  a326=(a323+a215);
  a318=(a318*a215);
  a327=(a327*a317);
  a318=(a318+a327);
  a326=(a326+a318);
  a326=(a307*a326);
  a315=(a315*a326);
  a328=(a328+a315);
  a308=(a308*a328);
  a329=(a329+a308);
  a308=(a333*a329);
  a328=(a331*a447);
  a100=(a100/a332);
  a200=(a200*a100);
  a100=(a011*a200);
  a328=(a328-a100);
  a328=(a328/a296);
  a392=(a392*a402);
  a328=(a328-a392);
  a392=(a330*a328);
  a308=(a308+a392);
  a159=(a159*a304);
  a325=(a325*a159);
  a337=(a337*a444);
  a304=(a235/a025);
  a184=(a184*a314);
  a304=(a304+a184);
  a304=(a310*a304);
  a337=(a337+a304);
  a335=(a335*a337);
  a323=(a307*a323);
  a338=(a338*a323);
  a335=(a335+a338);
  a335=(a336*a335);
  a325=(a325+a335);
  a335=(a341*a325);
  a338=arg[6]? arg[6][208] : 0;
  a338=(2.*a338);
  a323=(a340*a338);
  a337=(a339*a323);
  a335=(a335-a337);
  a337=(a350*a335);
  a481=(2.*a481);
  a024=(a024*a481);
  a024=(2.*a024);
  a481=(a344*a024);
  a304=(a348*a481);
  a184=(a331*a474);
  a392=(a037*a200);
  a184=(a184-a392);
  a184=(a184/a296);
  a445=(a445*a402);
  a184=(a184-a445);
  a132=(a132*a184);
  a471=(a471*a328);
  a132=(a132-a471);
  a471=(a346*a132);
  a445=(a347*a184);
  a471=(a471+a445);
  a445=(a333*a184);
  a296=(a346*a328);
  a445=(a445+a296);
  a445=(2.*a445);
  a296=(a333*a445);
  a392=(a349*a328);
  a296=(a296+a392);
  a471=(a471-a296);
  a296=(a345*a471);
  a304=(a304+a296);
  a132=(a333*a132);
  a347=(a347*a328);
  a132=(a132+a347);
  a445=(a346*a445);
  a349=(a349*a184);
  a445=(a445+a349);
  a132=(a132+a445);
  a445=(a344*a132);
  a024=(a345*a024);
  a349=(a351*a024);
  a445=(a445-a349);
  a304=(a304-a445);
  a445=(a342*a304);
  a337=(a337+a445);
  a308=(a308+a337);
  a325=(a340*a325);
  a338=(a341*a338);
  a339=(a339*a338);
  a325=(a325+a339);
  a339=(a353*a325);
  a337=(a344*a471);
  a445=(a348*a024);
  a337=(a337-a445);
  a445=(a351*a481);
  a349=(a345*a132);
  a445=(a445+a349);
  a337=(a337+a445);
  a445=(a352*a337);
  a339=(a339+a445);
  a308=(a308-a339);
  a320=(a320*a159);
  a354=(a354*a444);
  a427=(a427*a235);
  a427=(a427/a025);
  a442=(a442*a314);
  a427=(a427+a442);
  a310=(a310*a427);
  a354=(a354+a310);
  a356=(a356*a354);
  a307=(a307*a291);
  a355=(a355*a307);
  a356=(a356+a355);
  a336=(a336*a356);
  a320=(a320+a336);
  a341=(a341*a320);
  a323=(a357*a323);
  a341=(a341-a323);
  a323=(a362*a341);
  a336=(a360*a481);
  a356=(a346*a471);
  a355=(a348*a184);
  a356=(a356+a355);
  a355=(a333*a132);
  a307=(a351*a328);
  a355=(a355+a307);
  a356=(a356-a355);
  a355=(a346*a356);
  a307=(a359*a184);
  a355=(a355+a307);
  a471=(a333*a471);
  a348=(a348*a328);
  a471=(a471+a348);
  a132=(a346*a132);
  a351=(a351*a184);
  a132=(a132+a351);
  a471=(a471+a132);
  a132=(a333*a471);
  a351=(a361*a328);
  a132=(a132+a351);
  a355=(a355-a132);
  a132=(a345*a355);
  a336=(a336+a132);
  a333=(a333*a356);
  a359=(a359*a328);
  a333=(a333+a359);
  a471=(a346*a471);
  a361=(a361*a184);
  a471=(a471+a361);
  a333=(a333+a471);
  a471=(a344*a333);
  a361=(a363*a024);
  a471=(a471-a361);
  a336=(a336-a471);
  a471=(a358*a336);
  a323=(a323+a471);
  a308=(a308-a323);
  a340=(a340*a320);
  a357=(a357*a338);
  a340=(a340+a357);
  a357=(a365*a340);
  a344=(a344*a355);
  a360=(a360*a024);
  a344=(a344-a360);
  a363=(a363*a481);
  a345=(a345*a333);
  a363=(a363+a345);
  a344=(a344+a363);
  a363=(a364*a344);
  a357=(a357+a363);
  a308=(a308+a357);
  a308=(a308/a331);
  a334=(a334*a200);
  a308=(a308+a334);
  if (res[1]!=0) res[1][440]=a308;
  a346=(a346*a329);
  a184=(a330*a184);
  a346=(a346+a184);
  a353=(a353*a335);
  a337=(a342*a337);
  a353=(a353+a337);
  a346=(a346+a353);
  a350=(a350*a325);
  a304=(a352*a304);
  a350=(a350+a304);
  a346=(a346+a350);
  a365=(a365*a341);
  a344=(a358*a344);
  a365=(a365+a344);
  a346=(a346+a365);
  a362=(a362*a340);
  a336=(a364*a336);
  a362=(a362+a336);
  a346=(a346+a362);
  a346=(a346/a331);
  a366=(a366*a200);
  a346=(a346+a366);
  if (res[1]!=0) res[1][441]=a346;
  a329=(a368*a329);
  a292=(a292/a207);
  a292=(a331*a292);
  a367=(a367*a200);
  a292=(a292-a367);
  a330=(a330*a292);
  a329=(a329+a330);
  a329=(a329/a331);
  a369=(a369*a200);
  a329=(a329+a369);
  if (res[1]!=0) res[1][442]=a329;
  a335=(a371*a335);
  a370=(a370*a292);
  a469=(a469*a292);
  a329=(a368*a469);
  a370=(a370+a329);
  a342=(a342*a370);
  a335=(a335+a342);
  a335=(a335/a331);
  a372=(a372*a200);
  a335=(a335+a372);
  if (res[1]!=0) res[1][443]=a335;
  a371=(a371*a325);
  a352=(a352*a370);
  a371=(a371+a352);
  a371=(a371/a331);
  a373=(a373*a200);
  a371=(a371+a373);
  if (res[1]!=0) res[1][444]=a371;
  a341=(a375*a341);
  a374=(a374*a292);
  a208=(a208*a469);
  a368=(a368*a208);
  a374=(a374+a368);
  a358=(a358*a374);
  a341=(a341+a358);
  a341=(a341/a331);
  a376=(a376*a200);
  a341=(a341+a376);
  if (res[1]!=0) res[1][445]=a341;
  a375=(a375*a340);
  a364=(a364*a374);
  a375=(a375+a364);
  a375=(a375/a331);
  a377=(a377*a200);
  a375=(a375+a377);
  if (res[1]!=0) res[1][446]=a375;
  a447=(a378*a447);
  a375=arg[6]? arg[6][210] : 0;
  a011=(a011*a375);
  a447=(a447+a011);
  a011=(a382*a447);
  a381=(a381*a431);
  a019=(a019*a222);
  a381=(a381+a019);
  a381=(a381/a408);
  a402=(a381-a402);
  a423=(a423*a402);
  a402=(a379*a423);
  a011=(a011+a402);
  a011=(a011/a380);
  a383=(a383*a381);
  a011=(a011-a383);
  a474=(a378*a474);
  a037=(a037*a375);
  a474=(a474+a037);
  a037=(a385*a474);
  a383=arg[6]? arg[6][211] : 0;
  a402=(a384*a383);
  a037=(a037+a402);
  a037=(a382*a037);
  a386=(a386*a423);
  a037=(a037+a386);
  a037=(a388*a037);
  a037=(a037/a380);
  a387=(a387*a381);
  a037=(a037-a387);
  a011=(a011+a037);
  a011=(-a011);
  if (res[1]!=0) res[1][447]=a011;
  a385=(a385*a447);
  a379=(a379*a383);
  a385=(a385+a379);
  a385=(a382*a385);
  a389=(a389*a423);
  a385=(a385+a389);
  a388=(a388*a385);
  a388=(a388/a380);
  a390=(a390*a381);
  a388=(a388-a390);
  a474=(a382*a474);
  a384=(a384*a423);
  a474=(a474+a384);
  a474=(a474/a380);
  a391=(a391*a381);
  a474=(a474-a391);
  a388=(a388-a474);
  if (res[1]!=0) res[1][448]=a388;
  a382=(a382*a375);
  a378=(a378*a423);
  a382=(a382+a378);
  if (res[1]!=0) res[1][449]=a382;
  if (res[1]!=0) res[1][450]=a484;
  if (res[1]!=0) res[1][451]=a397;
  if (res[1]!=0) res[1][452]=a062;
  if (res[1]!=0) res[1][453]=a492;
  if (res[1]!=0) res[1][454]=a028;
  if (res[1]!=0) res[1][455]=a018;
  return 0;
}

CASADI_SYMBOL_EXPORT int outputs_tangent(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f1(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int outputs_tangent_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void outputs_tangent_release(int mem) {
}

CASADI_SYMBOL_EXPORT void outputs_tangent_incref(void) {
}

CASADI_SYMBOL_EXPORT void outputs_tangent_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int outputs_tangent_n_in(void) { return 7;}

CASADI_SYMBOL_EXPORT casadi_int outputs_tangent_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real outputs_tangent_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* outputs_tangent_name_in(casadi_int i) {
  switch (i) {
    case 0: return "q";
    case 1: return "q_dot";
    case 2: return "time";
    case 3: return "parameters";
    case 4: return "dq";
    case 5: return "dq_dot";
    case 6: return "dparameters";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* outputs_tangent_name_out(casadi_int i) {
  switch (i) {
    case 0: return "y";
    case 1: return "dy";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* outputs_tangent_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    case 2: return casadi_s1;
    case 3: return casadi_s2;
    case 4: return casadi_s3;
    case 5: return casadi_s3;
    case 6: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* outputs_tangent_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s5;
    case 1: return casadi_s6;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int outputs_tangent_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int outputs_tangent_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* tangent_step_zhai:(carry[31],tangent[30x4],dt,parameters[65],dparameters[65x4])->(carry_next[31],tangent_next[30x4]) */
static int casadi_f2(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i, j;
  casadi_real **res1=res+2, *rr, *w01=w+565, *w02=w+575, w03, *w04=w+585, w05, w06, *w08=w+595, *w09=w+715, *w10=w+755, *w12=w+795;
  casadi_real *w13=w+805, *w14=w+845, *w15=w+855, *w16=w+895, *w17=w+935;
  const casadi_real **arg1=arg+5, *cr, *cs, *ct, *wr00, *wr01, *wr02, *wr07, *wr08, *wr11;
  /* #0: @0 = input[0][0] */
  wr00 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = @0[:10] */
  wr01 = wr00+0;
  /* #2: @2 = @0[10:20] */
  wr02 = wr00+10;
  /* #3: @3 = input[2][0] */
  w03 = arg[2] ? arg[2][0] : 0;
  /* #4: @4 = (@2*@3) */
  for (i=0, rr=w04, cr=wr02; i<10; ++i) (*rr++)  = ((*cr++)*w03);
  /* #5: @4 = (@1+@4) */
  for (i=0, rr=w04, cr=wr01, cs=w04; i<10; ++i) (*rr++)  = ((*cr++)+(*cs++));
  /* #6: @5 = @0[30] */
  w05 = wr00[30];
  /* #7: @6 = (@5*@3) */
  w06  = (w05*w03);
  /* #8: @7 = input[3][0] */
  wr07 = arg[3] ? arg[3] : casadi_zeros;
  /* #9: @8 = input[1][0] */
  wr08 = arg[1] ? arg[1] : casadi_zeros;
  /* #10: @9 = @8[:120:30;:10] */
  for (rr=w09, cs=wr08+0; cs!=wr08+120; cs+=30) for (ct=cs+0; ct!=cs+10; ct+=1) *rr++ = *ct;
  /* #11: @10 = @8[:120:30;10:20] */
  for (rr=w10, cs=wr08+0; cs!=wr08+120; cs+=30) for (ct=cs+10; ct!=cs+20; ct+=1) *rr++ = *ct;
  /* #12: @11 = input[4][0] */
  wr11 = arg[4] ? arg[4] : casadi_zeros;
  /* #13: {@12, @13} = acceleration_tangent(@1, @2, @6, @7, @9, @10, @11) */
  arg1[0]=wr01;
  arg1[1]=wr02;
  arg1[2]=(&w06);
  arg1[3]=wr07;
  arg1[4]=w09;
  arg1[5]=w10;
  arg1[6]=wr11;
  res1[0]=w12;
  res1[1]=w13;
  if (casadi_f0(arg1, res1, iw, w, 0)) return 1;
  /* #14: @6 = sq(@3) */
  w06 = casadi_sq( w03 );
  /* #15: @1 = (@12*@6) */
  for (i=0, rr=w01, cr=w12; i<10; ++i) (*rr++)  = ((*cr++)*w06);
  /* #16: @4 = (@4+@1) */
  for (i=0, rr=w04, cs=w01; i<10; ++i) (*rr++) += (*cs++);
  /* #17: @6 = 0.5 */
  w06 = 5.0000000000000000e-01;
  /* #18: @1 = @0[20:30] */
  wr01 = wr00+20;
  /* #19: @14 = (@6*@1) */
  for (i=0, rr=w14, cs=wr01; i<10; ++i) (*rr++)  = (w06*(*cs++));
  /* #20: @6 = sq(@3) */
  w06 = casadi_sq( w03 );
  /* #21: @14 = (@14*@6) */
  for (i=0, rr=w14; i<10; ++i) (*rr++) *= w06;
  /* #22: @4 = (@4-@14) */
  for (i=0, rr=w04, cs=w14; i<10; ++i) (*rr++) -= (*cs++);
  /* #23: output[0][0] = @4 */
  casadi_copy(w04, 10, res[0]);
  /* #24: @6 = 1.5 */
  w06 = 1.5000000000000000e+00;
  /* #25: @4 = (@6*@12) */
  for (i=0, rr=w04, cs=w12; i<10; ++i) (*rr++)  = (w06*(*cs++));
  /* #26: @4 = (@4*@3) */
  for (i=0, rr=w04; i<10; ++i) (*rr++) *= w03;
  /* #27: @2 = (@2+@4) */
  for (i=0, rr=w02, cr=wr02, cs=w04; i<10; ++i) (*rr++)  = ((*cr++)+(*cs++));
  /* #28: @6 = 0.5 */
  w06 = 5.0000000000000000e-01;
  /* #29: @1 = (@6*@1) */
  for (i=0, rr=w01, cs=wr01; i<10; ++i) (*rr++)  = (w06*(*cs++));
  /* #30: @1 = (@1*@3) */
  for (i=0, rr=w01; i<10; ++i) (*rr++) *= w03;
  /* #31: @2 = (@2-@1) */
  for (i=0, rr=w02, cs=w01; i<10; ++i) (*rr++) -= (*cs++);
  /* #32: output[0][1] = @2 */
  if (res[0]) casadi_copy(w02, 10, res[0]+10);
  /* #33: output[0][2] = @12 */
  if (res[0]) casadi_copy(w12, 10, res[0]+20);
  /* #34: @6 = 1 */
  w06 = 1.;
  /* #35: @6 = (@6+@5) */
  w06 += w05;
  /* #36: output[0][3] = @6 */
  if (res[0]) res[0][30] = w06;
  /* #37: @15 = (@10*@3) */
  for (i=0, rr=w15, cr=w10; i<40; ++i) (*rr++)  = ((*cr++)*w03);
  /* #38: @9 = (@9+@15) */
  for (i=0, rr=w09, cs=w15; i<40; ++i) (*rr++) += (*cs++);
  /* #39: @6 = sq(@3) */
  w06 = casadi_sq( w03 );
  /* #40: @15 = (@13*@6) */
  for (i=0, rr=w15, cr=w13; i<40; ++i) (*rr++)  = ((*cr++)*w06);
  /* #41: @9 = (@9+@15) */
  for (i=0, rr=w09, cs=w15; i<40; ++i) (*rr++) += (*cs++);
  /* #42: @6 = 0.5 */
  w06 = 5.0000000000000000e-01;
  /* #43: @15 = @8[:120:30;20:30] */
  for (rr=w15, cs=wr08+0; cs!=wr08+120; cs+=30) for (ct=cs+20; ct!=cs+30; ct+=1) *rr++ = *ct;
  /* #44: @16 = (@6*@15) */
  for (i=0, rr=w16, cs=w15; i<40; ++i) (*rr++)  = (w06*(*cs++));
  /* #45: @6 = sq(@3) */
  w06 = casadi_sq( w03 );
  /* #46: @16 = (@16*@6) */
  for (i=0, rr=w16; i<40; ++i) (*rr++) *= w06;
  /* #47: @9 = (@9-@16) */
  for (i=0, rr=w09, cs=w16; i<40; ++i) (*rr++) -= (*cs++);
  /* #48: @16 = @9' */
  for (i=0, rr=w16, cs=w09; i<4; ++i) for (j=0; j<10; ++j) rr[i+j*4] = *cs++;
  /* #49: @6 = 1.5 */
  w06 = 1.5000000000000000e+00;
  /* #50: @9 = (@6*@13) */
  for (i=0, rr=w09, cs=w13; i<40; ++i) (*rr++)  = (w06*(*cs++));
  /* #51: @9 = (@9*@3) */
  for (i=0, rr=w09; i<40; ++i) (*rr++) *= w03;
  /* #52: @10 = (@10+@9) */
  for (i=0, rr=w10, cs=w09; i<40; ++i) (*rr++) += (*cs++);
  /* #53: @6 = 0.5 */
  w06 = 5.0000000000000000e-01;
  /* #54: @15 = (@6*@15) */
  for (i=0, rr=w15, cs=w15; i<40; ++i) (*rr++)  = (w06*(*cs++));
  /* #55: @15 = (@15*@3) */
  for (i=0, rr=w15; i<40; ++i) (*rr++) *= w03;
  /* #56: @10 = (@10-@15) */
  for (i=0, rr=w10, cs=w15; i<40; ++i) (*rr++) -= (*cs++);
  /* #57: @15 = @10' */
  for (i=0, rr=w15, cs=w10; i<4; ++i) for (j=0; j<10; ++j) rr[i+j*4] = *cs++;
  /* #58: @10 = @13' */
  for (i=0, rr=w10, cs=w13; i<4; ++i) for (j=0; j<10; ++j) rr[i+j*4] = *cs++;
  /* #59: @8 = horzcat(@16, @15, @10) */
  rr=w08;
  for (i=0, cs=w16; i<40; ++i) *rr++ = *cs++;
  for (i=0, cs=w15; i<40; ++i) *rr++ = *cs++;
  for (i=0, cs=w10; i<40; ++i) *rr++ = *cs++;
  /* #60: @17 = @8' */
  for (i=0, rr=w17, cs=w08; i<30; ++i) for (j=0; j<4; ++j) rr[i+j*30] = *cs++;
  /* #61: output[1][0] = @17 */
  casadi_copy(w17, 120, res[1]);
  return 0;
}

CASADI_SYMBOL_EXPORT int tangent_step_zhai(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f2(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int tangent_step_zhai_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void tangent_step_zhai_release(int mem) {
}

CASADI_SYMBOL_EXPORT void tangent_step_zhai_incref(void) {
}

CASADI_SYMBOL_EXPORT void tangent_step_zhai_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int tangent_step_zhai_n_in(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_int tangent_step_zhai_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real tangent_step_zhai_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* tangent_step_zhai_name_in(casadi_int i) {
  switch (i) {
    case 0: return "carry";
    case 1: return "tangent";
    case 2: return "dt";
    case 3: return "parameters";
    case 4: return "dparameters";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* tangent_step_zhai_name_out(casadi_int i) {
  switch (i) {
    case 0: return "carry_next";
    case 1: return "tangent_next";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* tangent_step_zhai_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s7;
    case 1: return casadi_s8;
    case 2: return casadi_s1;
    case 3: return casadi_s2;
    case 4: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* tangent_step_zhai_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s7;
    case 1: return casadi_s8;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int tangent_step_zhai_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 12;
  if (sz_res) *sz_res = 4;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 1055;
  return 0;
}

CASADI_SYMBOL_EXPORT int tangent_step_zhai_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 12*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 4*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 1055*sizeof(casadi_real);
  return 0;
}

/* tangent_sample_zhai_1:(carry[31],tangent[30x4],dt,parameters[65],dparameters[65x4])->(carry_next[31],tangent_next[30x4],row[135],row_tangent[134x4]) */
static int casadi_f4(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i, j;
  casadi_real **res1=res+4, *rr, w02, *w05=w+1414, *w06=w+1445, w07, *w08=w+1565, *w09=w+1575, *w10=w+1585, *w11=w+1625, *w12=w+1665, *w13=w+1779;
  casadi_real *w14=w+2235, *w15=w+2275, *w16=w+2731, *w17=w+3267;
  const casadi_real **arg1=arg+5, *cs, *ct, *wr00, *wr01, *wr03, *wr04;
  /* #0: @0 = input[0][0] */
  wr00 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  wr01 = arg[1] ? arg[1] : casadi_zeros;
  /* #2: @2 = input[2][0] */
  w02 = arg[2] ? arg[2][0] : 0;
  /* #3: @3 = input[3][0] */
  wr03 = arg[3] ? arg[3] : casadi_zeros;
  /* #4: @4 = input[4][0] */
  wr04 = arg[4] ? arg[4] : casadi_zeros;
  /* #5: {@5, @6} = tangent_step_zhai(@0, @1, @2, @3, @4) */
  arg1[0]=wr00;
  arg1[1]=wr01;
  arg1[2]=(&w02);
  arg1[3]=wr03;
  arg1[4]=wr04;
  res1[0]=w05;
  res1[1]=w06;
  if (casadi_f2(arg1, res1, iw, w, 0)) return 1;
  /* #6: output[0][0] = @5 */
  casadi_copy(w05, 31, res[0]);
  /* #7: output[1][0] = @6 */
  casadi_copy(w06, 120, res[1]);
  /* #8: @7 = @5[30] */
  for (rr=(&w07), cs=w05+30; cs!=w05+31; cs+=1) *rr++ = *cs;
  /* #9: @7 = (@7*@2) */
  w07 *= w02;
  /* #10: output[2][0] = @7 */
  if (res[2]) res[2][0] = w07;
  /* #11: @8 = @5[:10] */
  for (rr=w08, cs=w05+0; cs!=w05+10; cs+=1) *rr++ = *cs;
  /* #12: output[2][1] = @8 */
  if (res[2]) casadi_copy(w08, 10, res[2]+1);
  /* #13: @9 = @5[10:20] */
  for (rr=w09, cs=w05+10; cs!=w05+20; cs+=1) *rr++ = *cs;
  /* #14: output[2][2] = @9 */
  if (res[2]) casadi_copy(w09, 10, res[2]+11);
  /* #15: @10 = @6[:120:30;:10] */
  for (rr=w10, cs=w06+0; cs!=w06+120; cs+=30) for (ct=cs+0; ct!=cs+10; ct+=1) *rr++ = *ct;
  /* #16: @11 = @6[:120:30;10:20] */
  for (rr=w11, cs=w06+0; cs!=w06+120; cs+=30) for (ct=cs+10; ct!=cs+20; ct+=1) *rr++ = *ct;
  /* #17: {@12, @13} = outputs_tangent(@8, @9, @7, @3, @10, @11, @4) */
  arg1[0]=w08;
  arg1[1]=w09;
  arg1[2]=(&w07);
  arg1[3]=wr03;
  arg1[4]=w10;
  arg1[5]=w11;
  arg1[6]=wr04;
  res1[0]=w12;
  res1[1]=w13;
  if (casadi_f1(arg1, res1, iw, w, 0)) return 1;
  /* #18: output[2][3] = @12 */
  if (res[2]) casadi_copy(w12, 114, res[2]+21);
  /* #19: @14 = @10' */
  for (i=0, rr=w14, cs=w10; i<4; ++i) for (j=0; j<10; ++j) rr[i+j*4] = *cs++;
  /* #20: @10 = @11' */
  for (i=0, rr=w10, cs=w11; i<4; ++i) for (j=0; j<10; ++j) rr[i+j*4] = *cs++;
  /* #21: @15 = @13' */
  for (i=0, rr=w15, cs=w13; i<4; ++i) for (j=0; j<114; ++j) rr[i+j*4] = *cs++;
  /* #22: @16 = horzcat(@14, @10, @15) */
  rr=w16;
  for (i=0, cs=w14; i<40; ++i) *rr++ = *cs++;
  for (i=0, cs=w10; i<40; ++i) *rr++ = *cs++;
  for (i=0, cs=w15; i<456; ++i) *rr++ = *cs++;
  /* #23: @17 = @16' */
  for (i=0, rr=w17, cs=w16; i<134; ++i) for (j=0; j<4; ++j) rr[i+j*134] = *cs++;
  /* #24: output[3][0] = @17 */
  casadi_copy(w17, 536, res[3]);
  return 0;
}

/* tangent_chunk_zhai_1:(carry[31],tangent[30x4],dt,parameters[65],dparameters[65x4])->(carry_end[31],tangent_end[30x4],samples[135x50],sample_tangents[134x200]) */
static int casadi_f3(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i, j;
  casadi_real **res1=res+4, *rr, *w000=w+4281, *w001=w+4312, w002, *w005=w+4432, *w006=w+4463, *w007=w+4583, *w008=w+4718, *w009=w+5254, *w010=w+5285, *w011=w+5405;
  casadi_real *w012=w+5540, *w013=w+6076, *w014=w+6211, *w015=w+6747, *w016=w+6882, *w017=w+7418, *w018=w+7553, *w019=w+8089, *w020=w+8224, *w021=w+8760, *w022=w+8895, *w023=w+9431;
  casadi_real *w024=w+9566, *w025=w+10102, *w026=w+10237, *w027=w+10773, *w028=w+10908, *w029=w+11444, *w030=w+11579, *w031=w+12115, *w032=w+12250, *w033=w+12786, *w034=w+12921, *w035=w+13457;
  casadi_real *w036=w+13592, *w037=w+14128, *w038=w+14263, *w039=w+14799, *w040=w+14934, *w041=w+15470, *w042=w+15605, *w043=w+16141, *w044=w+16276, *w045=w+16812, *w046=w+16947, *w047=w+17483;
  casadi_real *w048=w+17618, *w049=w+18154, *w050=w+18289, *w051=w+18825, *w052=w+18960, *w053=w+19496, *w054=w+19631, *w055=w+20167, *w056=w+20302, *w057=w+20838, *w058=w+20973, *w059=w+21509;
  casadi_real *w060=w+21644, *w061=w+22180, *w062=w+22315, *w063=w+22851, *w064=w+22986, *w065=w+23522, *w066=w+23657, *w067=w+24193, *w068=w+24328, *w069=w+24864, *w070=w+24999, *w071=w+25535;
  casadi_real *w072=w+25670, *w073=w+26206, *w074=w+26341, *w075=w+26877, *w076=w+27012, *w077=w+27548, *w078=w+27683, *w079=w+28219, *w080=w+28354, *w081=w+28890, *w082=w+29025, *w083=w+29561;
  casadi_real *w084=w+29696, *w085=w+30232, *w086=w+30367, *w087=w+30903, *w088=w+31038, *w089=w+31574, *w090=w+31709, *w091=w+32245, *w092=w+32380, *w093=w+32916, *w094=w+33051, *w095=w+33587;
  casadi_real *w096=w+33722, *w097=w+34258, *w098=w+34393, *w099=w+34929, *w100=w+35064, *w101=w+35600, *w102=w+35735, *w103=w+36271, *w104=w+36406, *w105=w+36942, *w106=w+37077, w107;
  casadi_real *w108=w+37613, *w109=w+37623, *w110=w+37633, *w111=w+37673, *w112=w+37713, *w113=w+37827, *w114=w+38283, *w115=w+38323, *w116=w+38779, *w117=w+39315;
  const casadi_real **arg1=arg+5, *cs, *ct, *wr000, *wr001, *wr003, *wr004;
  /* #0: @0 = input[0][0] */
  wr000 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  wr001 = arg[1] ? arg[1] : casadi_zeros;
  /* #2: @2 = input[2][0] */
  w002 = arg[2] ? arg[2][0] : 0;
  /* #3: @3 = input[3][0] */
  wr003 = arg[3] ? arg[3] : casadi_zeros;
  /* #4: @4 = input[4][0] */
  wr004 = arg[4] ? arg[4] : casadi_zeros;
  /* #5: {@5, @6} = tangent_step_zhai(@0, @1, @2, @3, @4) */
  arg1[0]=wr000;
  arg1[1]=wr001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w005;
  res1[1]=w006;
  if (casadi_f2(arg1, res1, iw, w, 0)) return 1;
  /* #6: {@0, @1, @7, @8} = tangent_sample_zhai_1(@5, @6, @2, @3, @4) */
  arg1[0]=w005;
  arg1[1]=w006;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w007;
  res1[3]=w008;
  if (casadi_f4(arg1, res1, iw, w, 0)) return 1;
  /* #7: {@9, @10, @11, @12} = tangent_sample_zhai_1(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w011;
  res1[3]=w012;
  if (casadi_f4(arg1, res1, iw, w, 0)) return 1;
  /* #8: {@0, @1, @13, @14} = tangent_sample_zhai_1(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w013;
  res1[3]=w014;
  if (casadi_f4(arg1, res1, iw, w, 0)) return 1;
  /* #9: {@9, @10, @15, @16} = tangent_sample_zhai_1(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w015;
  res1[3]=w016;
  if (casadi_f4(arg1, res1, iw, w, 0)) return 1;
  /* #10: {@0, @1, @17, @18} = tangent_sample_zhai_1(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w017;
  res1[3]=w018;
  if (casadi_f4(arg1, res1, iw, w, 0)) return 1;
  /* #11: {@9, @10, @19, @20} = tangent_sample_zhai_1(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w019;
  res1[3]=w020;
  if (casadi_f4(arg1, res1, iw, w, 0)) return 1;
  /* #12: {@0, @1, @21, @22} = tangent_sample_zhai_1(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w021;
  res1[3]=w022;
  if (casadi_f4(arg1, res1, iw, w, 0)) return 1;
  /* #13: {@9, @10, @23, @24} = tangent_sample_zhai_1(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w023;
  res1[3]=w024;
  if (casadi_f4(arg1, res1, iw, w, 0)) return 1;
  /* #14: {@0, @1, @25, @26} = tangent_sample_zhai_1(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w025;
  res1[3]=w026;
  if (casadi_f4(arg1, res1, iw, w, 0)) return 1;
  /* #15: {@9, @10, @27, @28} = tangent_sample_zhai_1(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w027;
  res1[3]=w028;
  if (casadi_f4(arg1, res1, iw, w, 0)) return 1;
  /* #16: {@0, @1, @29, @30} = tangent_sample_zhai_1(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w029;
  res1[3]=w030;
  if (casadi_f4(arg1, res1, iw, w, 0)) return 1;
  /* #17: {@9, @10, @31, @32} = tangent_sample_zhai_1(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w031;
  res1[3]=w032;
  if (casadi_f4(arg1, res1, iw, w, 0)) return 1;
  /* #18: {@0, @1, @33, @34} = tangent_sample_zhai_1(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w033;
  res1[3]=w034;
  if (casadi_f4(arg1, res1, iw, w, 0)) return 1;
  /* #19: {@9, @10, @35, @36} = tangent_sample_zhai_1(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w035;
  res1[3]=w036;
  if (casadi_f4(arg1, res1, iw, w, 0)) return 1;
  /* #20: {@0, @1, @37, @38} = tangent_sample_zhai_1(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w037;
  res1[3]=w038;
  if (casadi_f4(arg1, res1, iw, w, 0)) return 1;
  /* #21: {@9, @10, @39, @40} = tangent_sample_zhai_1(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w039;
  res1[3]=w040;
  if (casadi_f4(arg1, res1, iw, w, 0)) return 1;
  /* #22: {@0, @1, @41, @42} = tangent_sample_zhai_1(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w041;
  res1[3]=w042;
  if (casadi_f4(arg1, res1, iw, w, 0)) return 1;
  /* #23: {@9, @10, @43, @44} = tangent_sample_zhai_1(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w043;
  res1[3]=w044;
  if (casadi_f4(arg1, res1, iw, w, 0)) return 1;
  /* #24: {@0, @1, @45, @46} = tangent_sample_zhai_1(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w045;
  res1[3]=w046;
  if (casadi_f4(arg1, res1, iw, w, 0)) return 1;
  /* #25: {@9, @10, @47, @48} = tangent_sample_zhai_1(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w047;
  res1[3]=w048;
  if (casadi_f4(arg1, res1, iw, w, 0)) return 1;
  /* #26: {@0, @1, @49, @50} = tangent_sample_zhai_1(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w049;
  res1[3]=w050;
  if (casadi_f4(arg1, res1, iw, w, 0)) return 1;
  /* #27: {@9, @10, @51, @52} = tangent_sample_zhai_1(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w051;
  res1[3]=w052;
  if (casadi_f4(arg1, res1, iw, w, 0)) return 1;
  /* #28: {@0, @1, @53, @54} = tangent_sample_zhai_1(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w053;
  res1[3]=w054;
  if (casadi_f4(arg1, res1, iw, w, 0)) return 1;
  /* #29: {@9, @10, @55, @56} = tangent_sample_zhai_1(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w055;
  res1[3]=w056;
  if (casadi_f4(arg1, res1, iw, w, 0)) return 1;
  /* #30: {@0, @1, @57, @58} = tangent_sample_zhai_1(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w057;
  res1[3]=w058;
  if (casadi_f4(arg1, res1, iw, w, 0)) return 1;
  /* #31: {@9, @10, @59, @60} = tangent_sample_zhai_1(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w059;
  res1[3]=w060;
  if (casadi_f4(arg1, res1, iw, w, 0)) return 1;
  /* #32: {@0, @1, @61, @62} = tangent_sample_zhai_1(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w061;
  res1[3]=w062;
  if (casadi_f4(arg1, res1, iw, w, 0)) return 1;
  /* #33: {@9, @10, @63, @64} = tangent_sample_zhai_1(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w063;
  res1[3]=w064;
  if (casadi_f4(arg1, res1, iw, w, 0)) return 1;
  /* #34: {@0, @1, @65, @66} = tangent_sample_zhai_1(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w065;
  res1[3]=w066;
  if (casadi_f4(arg1, res1, iw, w, 0)) return 1;
  /* #35: {@9, @10, @67, @68} = tangent_sample_zhai_1(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w067;
  res1[3]=w068;
  if (casadi_f4(arg1, res1, iw, w, 0)) return 1;
  /* #36: {@0, @1, @69, @70} = tangent_sample_zhai_1(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w069;
  res1[3]=w070;
  if (casadi_f4(arg1, res1, iw, w, 0)) return 1;
  /* #37: {@9, @10, @71, @72} = tangent_sample_zhai_1(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w071;
  res1[3]=w072;
  if (casadi_f4(arg1, res1, iw, w, 0)) return 1;
  /* #38: {@0, @1, @73, @74} = tangent_sample_zhai_1(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w073;
  res1[3]=w074;
  if (casadi_f4(arg1, res1, iw, w, 0)) return 1;
  /* #39: {@9, @10, @75, @76} = tangent_sample_zhai_1(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w075;
  res1[3]=w076;
  if (casadi_f4(arg1, res1, iw, w, 0)) return 1;
  /* #40: {@0, @1, @77, @78} = tangent_sample_zhai_1(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w077;
  res1[3]=w078;
  if (casadi_f4(arg1, res1, iw, w, 0)) return 1;
  /* #41: {@9, @10, @79, @80} = tangent_sample_zhai_1(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w079;
  res1[3]=w080;
  if (casadi_f4(arg1, res1, iw, w, 0)) return 1;
  /* #42: {@0, @1, @81, @82} = tangent_sample_zhai_1(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w081;
  res1[3]=w082;
  if (casadi_f4(arg1, res1, iw, w, 0)) return 1;
  /* #43: {@9, @10, @83, @84} = tangent_sample_zhai_1(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w083;
  res1[3]=w084;
  if (casadi_f4(arg1, res1, iw, w, 0)) return 1;
  /* #44: {@0, @1, @85, @86} = tangent_sample_zhai_1(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w085;
  res1[3]=w086;
  if (casadi_f4(arg1, res1, iw, w, 0)) return 1;
  /* #45: {@9, @10, @87, @88} = tangent_sample_zhai_1(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w087;
  res1[3]=w088;
  if (casadi_f4(arg1, res1, iw, w, 0)) return 1;
  /* #46: {@0, @1, @89, @90} = tangent_sample_zhai_1(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w089;
  res1[3]=w090;
  if (casadi_f4(arg1, res1, iw, w, 0)) return 1;
  /* #47: {@9, @10, @91, @92} = tangent_sample_zhai_1(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w091;
  res1[3]=w092;
  if (casadi_f4(arg1, res1, iw, w, 0)) return 1;
  /* #48: {@0, @1, @93, @94} = tangent_sample_zhai_1(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w093;
  res1[3]=w094;
  if (casadi_f4(arg1, res1, iw, w, 0)) return 1;
  /* #49: {@9, @10, @95, @96} = tangent_sample_zhai_1(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w095;
  res1[3]=w096;
  if (casadi_f4(arg1, res1, iw, w, 0)) return 1;
  /* #50: {@0, @1, @97, @98} = tangent_sample_zhai_1(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w097;
  res1[3]=w098;
  if (casadi_f4(arg1, res1, iw, w, 0)) return 1;
  /* #51: {@9, @10, @99, @100} = tangent_sample_zhai_1(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w099;
  res1[3]=w100;
  if (casadi_f4(arg1, res1, iw, w, 0)) return 1;
  /* #52: {@0, @1, @101, @102} = tangent_sample_zhai_1(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w101;
  res1[3]=w102;
  if (casadi_f4(arg1, res1, iw, w, 0)) return 1;
  /* #53: {@9, @10, @103, @104} = tangent_sample_zhai_1(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w103;
  res1[3]=w104;
  if (casadi_f4(arg1, res1, iw, w, 0)) return 1;
  /* #54: {@0, @1, @105, @106} = tangent_sample_zhai_1(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w105;
  res1[3]=w106;
  if (casadi_f4(arg1, res1, iw, w, 0)) return 1;
  /* #55: output[0][0] = @0 */
  casadi_copy(w000, 31, res[0]);
  /* #56: output[1][0] = @1 */
  casadi_copy(w001, 120, res[1]);
  /* #57: @107 = @5[30] */
  for (rr=(&w107), cs=w005+30; cs!=w005+31; cs+=1) *rr++ = *cs;
  /* #58: @107 = (@107*@2) */
  w107 *= w002;
  /* #59: output[2][0] = @107 */
  if (res[2]) res[2][0] = w107;
  /* #60: @108 = @5[:10] */
  for (rr=w108, cs=w005+0; cs!=w005+10; cs+=1) *rr++ = *cs;
  /* #61: output[2][1] = @108 */
  if (res[2]) casadi_copy(w108, 10, res[2]+1);
  /* #62: @109 = @5[10:20] */
  for (rr=w109, cs=w005+10; cs!=w005+20; cs+=1) *rr++ = *cs;
  /* #63: output[2][2] = @109 */
  if (res[2]) casadi_copy(w109, 10, res[2]+11);
  /* #64: @110 = @6[:120:30;:10] */
  for (rr=w110, cs=w006+0; cs!=w006+120; cs+=30) for (ct=cs+0; ct!=cs+10; ct+=1) *rr++ = *ct;
  /* #65: @111 = @6[:120:30;10:20] */
  for (rr=w111, cs=w006+0; cs!=w006+120; cs+=30) for (ct=cs+10; ct!=cs+20; ct+=1) *rr++ = *ct;
  /* #66: {@112, @113} = outputs_tangent(@108, @109, @107, @3, @110, @111, @4) */
  arg1[0]=w108;
  arg1[1]=w109;
  arg1[2]=(&w107);
  arg1[3]=wr003;
  arg1[4]=w110;
  arg1[5]=w111;
  arg1[6]=wr004;
  res1[0]=w112;
  res1[1]=w113;
  if (casadi_f1(arg1, res1, iw, w, 0)) return 1;
  /* #67: output[2][3] = @112 */
  if (res[2]) casadi_copy(w112, 114, res[2]+21);
  /* #68: output[2][4] = @7 */
  if (res[2]) casadi_copy(w007, 135, res[2]+135);
  /* #69: output[2][5] = @11 */
  if (res[2]) casadi_copy(w011, 135, res[2]+270);
  /* #70: output[2][6] = @13 */
  if (res[2]) casadi_copy(w013, 135, res[2]+405);
  /* #71: output[2][7] = @15 */
  if (res[2]) casadi_copy(w015, 135, res[2]+540);
  /* #72: output[2][8] = @17 */
  if (res[2]) casadi_copy(w017, 135, res[2]+675);
  /* #73: output[2][9] = @19 */
  if (res[2]) casadi_copy(w019, 135, res[2]+810);
  /* #74: output[2][10] = @21 */
  if (res[2]) casadi_copy(w021, 135, res[2]+945);
  /* #75: output[2][11] = @23 */
  if (res[2]) casadi_copy(w023, 135, res[2]+1080);
  /* #76: output[2][12] = @25 */
  if (res[2]) casadi_copy(w025, 135, res[2]+1215);
  /* #77: output[2][13] = @27 */
  if (res[2]) casadi_copy(w027, 135, res[2]+1350);
  /* #78: output[2][14] = @29 */
  if (res[2]) casadi_copy(w029, 135, res[2]+1485);
  /* #79: output[2][15] = @31 */
  if (res[2]) casadi_copy(w031, 135, res[2]+1620);
  /* #80: output[2][16] = @33 */
  if (res[2]) casadi_copy(w033, 135, res[2]+1755);
  /* #81: output[2][17] = @35 */
  if (res[2]) casadi_copy(w035, 135, res[2]+1890);
  /* #82: output[2][18] = @37 */
  if (res[2]) casadi_copy(w037, 135, res[2]+2025);
  /* #83: output[2][19] = @39 */
  if (res[2]) casadi_copy(w039, 135, res[2]+2160);
  /* #84: output[2][20] = @41 */
  if (res[2]) casadi_copy(w041, 135, res[2]+2295);
  /* #85: output[2][21] = @43 */
  if (res[2]) casadi_copy(w043, 135, res[2]+2430);
  /* #86: output[2][22] = @45 */
  if (res[2]) casadi_copy(w045, 135, res[2]+2565);
  /* #87: output[2][23] = @47 */
  if (res[2]) casadi_copy(w047, 135, res[2]+2700);
  /* #88: output[2][24] = @49 */
  if (res[2]) casadi_copy(w049, 135, res[2]+2835);
  /* #89: output[2][25] = @51 */
  if (res[2]) casadi_copy(w051, 135, res[2]+2970);
  /* #90: output[2][26] = @53 */
  if (res[2]) casadi_copy(w053, 135, res[2]+3105);
  /* #91: output[2][27] = @55 */
  if (res[2]) casadi_copy(w055, 135, res[2]+3240);
  /* #92: output[2][28] = @57 */
  if (res[2]) casadi_copy(w057, 135, res[2]+3375);
  /* #93: output[2][29] = @59 */
  if (res[2]) casadi_copy(w059, 135, res[2]+3510);
  /* #94: output[2][30] = @61 */
  if (res[2]) casadi_copy(w061, 135, res[2]+3645);
  /* #95: output[2][31] = @63 */
  if (res[2]) casadi_copy(w063, 135, res[2]+3780);
  /* #96: output[2][32] = @65 */
  if (res[2]) casadi_copy(w065, 135, res[2]+3915);
  /* #97: output[2][33] = @67 */
  if (res[2]) casadi_copy(w067, 135, res[2]+4050);
  /* #98: output[2][34] = @69 */
  if (res[2]) casadi_copy(w069, 135, res[2]+4185);
  /* #99: output[2][35] = @71 */
  if (res[2]) casadi_copy(w071, 135, res[2]+4320);
  /* #100: output[2][36] = @73 */
  if (res[2]) casadi_copy(w073, 135, res[2]+4455);
  /* #101: output[2][37] = @75 */
  if (res[2]) casadi_copy(w075, 135, res[2]+4590);
  /* #102: output[2][38] = @77 */
  if (res[2]) casadi_copy(w077, 135, res[2]+4725);
  /* #103: output[2][39] = @79 */
  if (res[2]) casadi_copy(w079, 135, res[2]+4860);
  /* #104: output[2][40] = @81 */
  if (res[2]) casadi_copy(w081, 135, res[2]+4995);
  /* #105: output[2][41] = @83 */
  if (res[2]) casadi_copy(w083, 135, res[2]+5130);
  /* #106: output[2][42] = @85 */
  if (res[2]) casadi_copy(w085, 135, res[2]+5265);
  /* #107: output[2][43] = @87 */
  if (res[2]) casadi_copy(w087, 135, res[2]+5400);
  /* #108: output[2][44] = @89 */
  if (res[2]) casadi_copy(w089, 135, res[2]+5535);
  /* #109: output[2][45] = @91 */
  if (res[2]) casadi_copy(w091, 135, res[2]+5670);
  /* #110: output[2][46] = @93 */
  if (res[2]) casadi_copy(w093, 135, res[2]+5805);
  /* #111: output[2][47] = @95 */
  if (res[2]) casadi_copy(w095, 135, res[2]+5940);
  /* #112: output[2][48] = @97 */
  if (res[2]) casadi_copy(w097, 135, res[2]+6075);
  /* #113: output[2][49] = @99 */
  if (res[2]) casadi_copy(w099, 135, res[2]+6210);
  /* #114: output[2][50] = @101 */
  if (res[2]) casadi_copy(w101, 135, res[2]+6345);
  /* #115: output[2][51] = @103 */
  if (res[2]) casadi_copy(w103, 135, res[2]+6480);
  /* #116: output[2][52] = @105 */
  if (res[2]) casadi_copy(w105, 135, res[2]+6615);
  /* #117: @114 = @110' */
  for (i=0, rr=w114, cs=w110; i<4; ++i) for (j=0; j<10; ++j) rr[i+j*4] = *cs++;
  /* #118: @110 = @111' */
  for (i=0, rr=w110, cs=w111; i<4; ++i) for (j=0; j<10; ++j) rr[i+j*4] = *cs++;
  /* #119: @115 = @113' */
  for (i=0, rr=w115, cs=w113; i<4; ++i) for (j=0; j<114; ++j) rr[i+j*4] = *cs++;
  /* #120: @116 = horzcat(@114, @110, @115) */
  rr=w116;
  for (i=0, cs=w114; i<40; ++i) *rr++ = *cs++;
  for (i=0, cs=w110; i<40; ++i) *rr++ = *cs++;
  for (i=0, cs=w115; i<456; ++i) *rr++ = *cs++;
  /* #121: @117 = @116' */
  for (i=0, rr=w117, cs=w116; i<134; ++i) for (j=0; j<4; ++j) rr[i+j*134] = *cs++;
  /* #122: output[3][0] = @117 */
  casadi_copy(w117, 536, res[3]);
  /* #123: output[3][1] = @8 */
  if (res[3]) casadi_copy(w008, 536, res[3]+536);
  /* #124: output[3][2] = @12 */
  if (res[3]) casadi_copy(w012, 536, res[3]+1072);
  /* #125: output[3][3] = @14 */
  if (res[3]) casadi_copy(w014, 536, res[3]+1608);
  /* #126: output[3][4] = @16 */
  if (res[3]) casadi_copy(w016, 536, res[3]+2144);
  /* #127: output[3][5] = @18 */
  if (res[3]) casadi_copy(w018, 536, res[3]+2680);
  /* #128: output[3][6] = @20 */
  if (res[3]) casadi_copy(w020, 536, res[3]+3216);
  /* #129: output[3][7] = @22 */
  if (res[3]) casadi_copy(w022, 536, res[3]+3752);
  /* #130: output[3][8] = @24 */
  if (res[3]) casadi_copy(w024, 536, res[3]+4288);
  /* #131: output[3][9] = @26 */
  if (res[3]) casadi_copy(w026, 536, res[3]+4824);
  /* #132: output[3][10] = @28 */
  if (res[3]) casadi_copy(w028, 536, res[3]+5360);
  /* #133: output[3][11] = @30 */
  if (res[3]) casadi_copy(w030, 536, res[3]+5896);
  /* #134: output[3][12] = @32 */
  if (res[3]) casadi_copy(w032, 536, res[3]+6432);
  /* #135: output[3][13] = @34 */
  if (res[3]) casadi_copy(w034, 536, res[3]+6968);
  /* #136: output[3][14] = @36 */
  if (res[3]) casadi_copy(w036, 536, res[3]+7504);
  /* #137: output[3][15] = @38 */
  if (res[3]) casadi_copy(w038, 536, res[3]+8040);
  /* #138: output[3][16] = @40 */
  if (res[3]) casadi_copy(w040, 536, res[3]+8576);
  /* #139: output[3][17] = @42 */
  if (res[3]) casadi_copy(w042, 536, res[3]+9112);
  /* #140: output[3][18] = @44 */
  if (res[3]) casadi_copy(w044, 536, res[3]+9648);
  /* #141: output[3][19] = @46 */
  if (res[3]) casadi_copy(w046, 536, res[3]+10184);
  /* #142: output[3][20] = @48 */
  if (res[3]) casadi_copy(w048, 536, res[3]+10720);
  /* #143: output[3][21] = @50 */
  if (res[3]) casadi_copy(w050, 536, res[3]+11256);
  /* #144: output[3][22] = @52 */
  if (res[3]) casadi_copy(w052, 536, res[3]+11792);
  /* #145: output[3][23] = @54 */
  if (res[3]) casadi_copy(w054, 536, res[3]+12328);
  /* #146: output[3][24] = @56 */
  if (res[3]) casadi_copy(w056, 536, res[3]+12864);
  /* #147: output[3][25] = @58 */
  if (res[3]) casadi_copy(w058, 536, res[3]+13400);
  /* #148: output[3][26] = @60 */
  if (res[3]) casadi_copy(w060, 536, res[3]+13936);
  /* #149: output[3][27] = @62 */
  if (res[3]) casadi_copy(w062, 536, res[3]+14472);
  /* #150: output[3][28] = @64 */
  if (res[3]) casadi_copy(w064, 536, res[3]+15008);
  /* #151: output[3][29] = @66 */
  if (res[3]) casadi_copy(w066, 536, res[3]+15544);
  /* #152: output[3][30] = @68 */
  if (res[3]) casadi_copy(w068, 536, res[3]+16080);
  /* #153: output[3][31] = @70 */
  if (res[3]) casadi_copy(w070, 536, res[3]+16616);
  /* #154: output[3][32] = @72 */
  if (res[3]) casadi_copy(w072, 536, res[3]+17152);
  /* #155: output[3][33] = @74 */
  if (res[3]) casadi_copy(w074, 536, res[3]+17688);
  /* #156: output[3][34] = @76 */
  if (res[3]) casadi_copy(w076, 536, res[3]+18224);
  /* #157: output[3][35] = @78 */
  if (res[3]) casadi_copy(w078, 536, res[3]+18760);
  /* #158: output[3][36] = @80 */
  if (res[3]) casadi_copy(w080, 536, res[3]+19296);
  /* #159: output[3][37] = @82 */
  if (res[3]) casadi_copy(w082, 536, res[3]+19832);
  /* #160: output[3][38] = @84 */
  if (res[3]) casadi_copy(w084, 536, res[3]+20368);
  /* #161: output[3][39] = @86 */
  if (res[3]) casadi_copy(w086, 536, res[3]+20904);
  /* #162: output[3][40] = @88 */
  if (res[3]) casadi_copy(w088, 536, res[3]+21440);
  /* #163: output[3][41] = @90 */
  if (res[3]) casadi_copy(w090, 536, res[3]+21976);
  /* #164: output[3][42] = @92 */
  if (res[3]) casadi_copy(w092, 536, res[3]+22512);
  /* #165: output[3][43] = @94 */
  if (res[3]) casadi_copy(w094, 536, res[3]+23048);
  /* #166: output[3][44] = @96 */
  if (res[3]) casadi_copy(w096, 536, res[3]+23584);
  /* #167: output[3][45] = @98 */
  if (res[3]) casadi_copy(w098, 536, res[3]+24120);
  /* #168: output[3][46] = @100 */
  if (res[3]) casadi_copy(w100, 536, res[3]+24656);
  /* #169: output[3][47] = @102 */
  if (res[3]) casadi_copy(w102, 536, res[3]+25192);
  /* #170: output[3][48] = @104 */
  if (res[3]) casadi_copy(w104, 536, res[3]+25728);
  /* #171: output[3][49] = @106 */
  if (res[3]) casadi_copy(w106, 536, res[3]+26264);
  return 0;
}

CASADI_SYMBOL_EXPORT int tangent_chunk_zhai_1(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f3(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int tangent_chunk_zhai_1_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void tangent_chunk_zhai_1_release(int mem) {
}

CASADI_SYMBOL_EXPORT void tangent_chunk_zhai_1_incref(void) {
}

CASADI_SYMBOL_EXPORT void tangent_chunk_zhai_1_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int tangent_chunk_zhai_1_n_in(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_int tangent_chunk_zhai_1_n_out(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_real tangent_chunk_zhai_1_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* tangent_chunk_zhai_1_name_in(casadi_int i) {
  switch (i) {
    case 0: return "carry";
    case 1: return "tangent";
    case 2: return "dt";
    case 3: return "parameters";
    case 4: return "dparameters";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* tangent_chunk_zhai_1_name_out(casadi_int i) {
  switch (i) {
    case 0: return "carry_end";
    case 1: return "tangent_end";
    case 2: return "samples";
    case 3: return "sample_tangents";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* tangent_chunk_zhai_1_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s7;
    case 1: return casadi_s8;
    case 2: return casadi_s1;
    case 3: return casadi_s2;
    case 4: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* tangent_chunk_zhai_1_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s7;
    case 1: return casadi_s8;
    case 2: return casadi_s9;
    case 3: return casadi_s10;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int tangent_chunk_zhai_1_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 22;
  if (sz_res) *sz_res = 12;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 39851;
  return 0;
}

CASADI_SYMBOL_EXPORT int tangent_chunk_zhai_1_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 22*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 12*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 39851*sizeof(casadi_real);
  return 0;
}

/* tangent_steps_zhai_2:(carry[31],tangent[30x4],dt,parameters[65],dparameters[65x4])->(carry_next[31],tangent_next[30x4]) */
static int casadi_f6(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *w0=w+1414, *w1=w+1445, w2, *w5=w+1565, *w6=w+1596;
  const casadi_real **arg1=arg+5, *wr0, *wr1, *wr3, *wr4;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  wr1 = arg[1] ? arg[1] : casadi_zeros;
  /* #2: @2 = input[2][0] */
  w2 = arg[2] ? arg[2][0] : 0;
  /* #3: @3 = input[3][0] */
  wr3 = arg[3] ? arg[3] : casadi_zeros;
  /* #4: @4 = input[4][0] */
  wr4 = arg[4] ? arg[4] : casadi_zeros;
  /* #5: {@5, @6} = tangent_step_zhai(@0, @1, @2, @3, @4) */
  arg1[0]=wr0;
  arg1[1]=wr1;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w5;
  res1[1]=w6;
  if (casadi_f2(arg1, res1, iw, w, 0)) return 1;
  /* #6: {@0, @1} = tangent_step_zhai(@5, @6, @2, @3, @4) */
  arg1[0]=w5;
  arg1[1]=w6;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w0;
  res1[1]=w1;
  if (casadi_f2(arg1, res1, iw, w, 0)) return 1;
  /* #7: output[0][0] = @0 */
  casadi_copy(w0, 31, res[0]);
  /* #8: output[1][0] = @1 */
  casadi_copy(w1, 120, res[1]);
  return 0;
}

/* tangent_sample_zhai_2:(carry[31],tangent[30x4],dt,parameters[65],dparameters[65x4])->(carry_next[31],tangent_next[30x4],row[135],row_tangent[134x4]) */
static int casadi_f7(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i, j;
  casadi_real **res1=res+4, *rr, w02, *w05=w+2042, *w06=w+2073, w07, *w08=w+2193, *w09=w+2203, *w10=w+2213, *w11=w+2253, *w12=w+2293, *w13=w+2407;
  casadi_real *w14=w+2863, *w15=w+2903, *w16=w+3359, *w17=w+3895;
  const casadi_real **arg1=arg+5, *cs, *ct, *wr00, *wr01, *wr03, *wr04;
  /* #0: @0 = input[0][0] */
  wr00 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  wr01 = arg[1] ? arg[1] : casadi_zeros;
  /* #2: @2 = input[2][0] */
  w02 = arg[2] ? arg[2][0] : 0;
  /* #3: @3 = input[3][0] */
  wr03 = arg[3] ? arg[3] : casadi_zeros;
  /* #4: @4 = input[4][0] */
  wr04 = arg[4] ? arg[4] : casadi_zeros;
  /* #5: {@5, @6} = tangent_steps_zhai_2(@0, @1, @2, @3, @4) */
  arg1[0]=wr00;
  arg1[1]=wr01;
  arg1[2]=(&w02);
  arg1[3]=wr03;
  arg1[4]=wr04;
  res1[0]=w05;
  res1[1]=w06;
  if (casadi_f6(arg1, res1, iw, w, 0)) return 1;
  /* #6: output[0][0] = @5 */
  casadi_copy(w05, 31, res[0]);
  /* #7: output[1][0] = @6 */
  casadi_copy(w06, 120, res[1]);
  /* #8: @7 = @5[30] */
  for (rr=(&w07), cs=w05+30; cs!=w05+31; cs+=1) *rr++ = *cs;
  /* #9: @7 = (@7*@2) */
  w07 *= w02;
  /* #10: output[2][0] = @7 */
  if (res[2]) res[2][0] = w07;
  /* #11: @8 = @5[:10] */
  for (rr=w08, cs=w05+0; cs!=w05+10; cs+=1) *rr++ = *cs;
  /* #12: output[2][1] = @8 */
  if (res[2]) casadi_copy(w08, 10, res[2]+1);
  /* #13: @9 = @5[10:20] */
  for (rr=w09, cs=w05+10; cs!=w05+20; cs+=1) *rr++ = *cs;
  /* #14: output[2][2] = @9 */
  if (res[2]) casadi_copy(w09, 10, res[2]+11);
  /* #15: @10 = @6[:120:30;:10] */
  for (rr=w10, cs=w06+0; cs!=w06+120; cs+=30) for (ct=cs+0; ct!=cs+10; ct+=1) *rr++ = *ct;
  /* #16: @11 = @6[:120:30;10:20] */
  for (rr=w11, cs=w06+0; cs!=w06+120; cs+=30) for (ct=cs+10; ct!=cs+20; ct+=1) *rr++ = *ct;
  /* #17: {@12, @13} = outputs_tangent(@8, @9, @7, @3, @10, @11, @4) */
  arg1[0]=w08;
  arg1[1]=w09;
  arg1[2]=(&w07);
  arg1[3]=wr03;
  arg1[4]=w10;
  arg1[5]=w11;
  arg1[6]=wr04;
  res1[0]=w12;
  res1[1]=w13;
  if (casadi_f1(arg1, res1, iw, w, 0)) return 1;
  /* #18: output[2][3] = @12 */
  if (res[2]) casadi_copy(w12, 114, res[2]+21);
  /* #19: @14 = @10' */
  for (i=0, rr=w14, cs=w10; i<4; ++i) for (j=0; j<10; ++j) rr[i+j*4] = *cs++;
  /* #20: @10 = @11' */
  for (i=0, rr=w10, cs=w11; i<4; ++i) for (j=0; j<10; ++j) rr[i+j*4] = *cs++;
  /* #21: @15 = @13' */
  for (i=0, rr=w15, cs=w13; i<4; ++i) for (j=0; j<114; ++j) rr[i+j*4] = *cs++;
  /* #22: @16 = horzcat(@14, @10, @15) */
  rr=w16;
  for (i=0, cs=w14; i<40; ++i) *rr++ = *cs++;
  for (i=0, cs=w10; i<40; ++i) *rr++ = *cs++;
  for (i=0, cs=w15; i<456; ++i) *rr++ = *cs++;
  /* #23: @17 = @16' */
  for (i=0, rr=w17, cs=w16; i<134; ++i) for (j=0; j<4; ++j) rr[i+j*134] = *cs++;
  /* #24: output[3][0] = @17 */
  casadi_copy(w17, 536, res[3]);
  return 0;
}

/* tangent_chunk_zhai_2:(carry[31],tangent[30x4],dt,parameters[65],dparameters[65x4])->(carry_end[31],tangent_end[30x4],samples[135x50],sample_tangents[134x200]) */
static int casadi_f5(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i, j;
  casadi_real **res1=res+4, *rr, *w000=w+4909, *w001=w+4940, w002, *w005=w+5060, *w006=w+5091, *w007=w+5211, *w008=w+5346, *w009=w+5882, *w010=w+5913, *w011=w+6033;
  casadi_real *w012=w+6168, *w013=w+6704, *w014=w+6839, *w015=w+7375, *w016=w+7510, *w017=w+8046, *w018=w+8181, *w019=w+8717, *w020=w+8852, *w021=w+9388, *w022=w+9523, *w023=w+10059;
  casadi_real *w024=w+10194, *w025=w+10730, *w026=w+10865, *w027=w+11401, *w028=w+11536, *w029=w+12072, *w030=w+12207, *w031=w+12743, *w032=w+12878, *w033=w+13414, *w034=w+13549, *w035=w+14085;
  casadi_real *w036=w+14220, *w037=w+14756, *w038=w+14891, *w039=w+15427, *w040=w+15562, *w041=w+16098, *w042=w+16233, *w043=w+16769, *w044=w+16904, *w045=w+17440, *w046=w+17575, *w047=w+18111;
  casadi_real *w048=w+18246, *w049=w+18782, *w050=w+18917, *w051=w+19453, *w052=w+19588, *w053=w+20124, *w054=w+20259, *w055=w+20795, *w056=w+20930, *w057=w+21466, *w058=w+21601, *w059=w+22137;
  casadi_real *w060=w+22272, *w061=w+22808, *w062=w+22943, *w063=w+23479, *w064=w+23614, *w065=w+24150, *w066=w+24285, *w067=w+24821, *w068=w+24956, *w069=w+25492, *w070=w+25627, *w071=w+26163;
  casadi_real *w072=w+26298, *w073=w+26834, *w074=w+26969, *w075=w+27505, *w076=w+27640, *w077=w+28176, *w078=w+28311, *w079=w+28847, *w080=w+28982, *w081=w+29518, *w082=w+29653, *w083=w+30189;
  casadi_real *w084=w+30324, *w085=w+30860, *w086=w+30995, *w087=w+31531, *w088=w+31666, *w089=w+32202, *w090=w+32337, *w091=w+32873, *w092=w+33008, *w093=w+33544, *w094=w+33679, *w095=w+34215;
  casadi_real *w096=w+34350, *w097=w+34886, *w098=w+35021, *w099=w+35557, *w100=w+35692, *w101=w+36228, *w102=w+36363, *w103=w+36899, *w104=w+37034, *w105=w+37570, *w106=w+37705, w107;
  casadi_real *w108=w+38241, *w109=w+38251, *w110=w+38261, *w111=w+38301, *w112=w+38341, *w113=w+38455, *w114=w+38911, *w115=w+38951, *w116=w+39407, *w117=w+39943;
  const casadi_real **arg1=arg+5, *cs, *ct, *wr000, *wr001, *wr003, *wr004;
  /* #0: @0 = input[0][0] */
  wr000 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  wr001 = arg[1] ? arg[1] : casadi_zeros;
  /* #2: @2 = input[2][0] */
  w002 = arg[2] ? arg[2][0] : 0;
  /* #3: @3 = input[3][0] */
  wr003 = arg[3] ? arg[3] : casadi_zeros;
  /* #4: @4 = input[4][0] */
  wr004 = arg[4] ? arg[4] : casadi_zeros;
  /* #5: {@5, @6} = tangent_steps_zhai_2(@0, @1, @2, @3, @4) */
  arg1[0]=wr000;
  arg1[1]=wr001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w005;
  res1[1]=w006;
  if (casadi_f6(arg1, res1, iw, w, 0)) return 1;
  /* #6: {@0, @1, @7, @8} = tangent_sample_zhai_2(@5, @6, @2, @3, @4) */
  arg1[0]=w005;
  arg1[1]=w006;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w007;
  res1[3]=w008;
  if (casadi_f7(arg1, res1, iw, w, 0)) return 1;
  /* #7: {@9, @10, @11, @12} = tangent_sample_zhai_2(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w011;
  res1[3]=w012;
  if (casadi_f7(arg1, res1, iw, w, 0)) return 1;
  /* #8: {@0, @1, @13, @14} = tangent_sample_zhai_2(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w013;
  res1[3]=w014;
  if (casadi_f7(arg1, res1, iw, w, 0)) return 1;
  /* #9: {@9, @10, @15, @16} = tangent_sample_zhai_2(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w015;
  res1[3]=w016;
  if (casadi_f7(arg1, res1, iw, w, 0)) return 1;
  /* #10: {@0, @1, @17, @18} = tangent_sample_zhai_2(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w017;
  res1[3]=w018;
  if (casadi_f7(arg1, res1, iw, w, 0)) return 1;
  /* #11: {@9, @10, @19, @20} = tangent_sample_zhai_2(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w019;
  res1[3]=w020;
  if (casadi_f7(arg1, res1, iw, w, 0)) return 1;
  /* #12: {@0, @1, @21, @22} = tangent_sample_zhai_2(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w021;
  res1[3]=w022;
  if (casadi_f7(arg1, res1, iw, w, 0)) return 1;
  /* #13: {@9, @10, @23, @24} = tangent_sample_zhai_2(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w023;
  res1[3]=w024;
  if (casadi_f7(arg1, res1, iw, w, 0)) return 1;
  /* #14: {@0, @1, @25, @26} = tangent_sample_zhai_2(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w025;
  res1[3]=w026;
  if (casadi_f7(arg1, res1, iw, w, 0)) return 1;
  /* #15: {@9, @10, @27, @28} = tangent_sample_zhai_2(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w027;
  res1[3]=w028;
  if (casadi_f7(arg1, res1, iw, w, 0)) return 1;
  /* #16: {@0, @1, @29, @30} = tangent_sample_zhai_2(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w029;
  res1[3]=w030;
  if (casadi_f7(arg1, res1, iw, w, 0)) return 1;
  /* #17: {@9, @10, @31, @32} = tangent_sample_zhai_2(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w031;
  res1[3]=w032;
  if (casadi_f7(arg1, res1, iw, w, 0)) return 1;
  /* #18: {@0, @1, @33, @34} = tangent_sample_zhai_2(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w033;
  res1[3]=w034;
  if (casadi_f7(arg1, res1, iw, w, 0)) return 1;
  /* #19: {@9, @10, @35, @36} = tangent_sample_zhai_2(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w035;
  res1[3]=w036;
  if (casadi_f7(arg1, res1, iw, w, 0)) return 1;
  /* #20: {@0, @1, @37, @38} = tangent_sample_zhai_2(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w037;
  res1[3]=w038;
  if (casadi_f7(arg1, res1, iw, w, 0)) return 1;
  /* #21: {@9, @10, @39, @40} = tangent_sample_zhai_2(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w039;
  res1[3]=w040;
  if (casadi_f7(arg1, res1, iw, w, 0)) return 1;
  /* #22: {@0, @1, @41, @42} = tangent_sample_zhai_2(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w041;
  res1[3]=w042;
  if (casadi_f7(arg1, res1, iw, w, 0)) return 1;
  /* #23: {@9, @10, @43, @44} = tangent_sample_zhai_2(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w043;
  res1[3]=w044;
  if (casadi_f7(arg1, res1, iw, w, 0)) return 1;
  /* #24: {@0, @1, @45, @46} = tangent_sample_zhai_2(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w045;
  res1[3]=w046;
  if (casadi_f7(arg1, res1, iw, w, 0)) return 1;
  /* #25: {@9, @10, @47, @48} = tangent_sample_zhai_2(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w047;
  res1[3]=w048;
  if (casadi_f7(arg1, res1, iw, w, 0)) return 1;
  /* #26: {@0, @1, @49, @50} = tangent_sample_zhai_2(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w049;
  res1[3]=w050;
  if (casadi_f7(arg1, res1, iw, w, 0)) return 1;
  /* #27: {@9, @10, @51, @52} = tangent_sample_zhai_2(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w051;
  res1[3]=w052;
  if (casadi_f7(arg1, res1, iw, w, 0)) return 1;
  /* #28: {@0, @1, @53, @54} = tangent_sample_zhai_2(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w053;
  res1[3]=w054;
  if (casadi_f7(arg1, res1, iw, w, 0)) return 1;
  /* #29: {@9, @10, @55, @56} = tangent_sample_zhai_2(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w055;
  res1[3]=w056;
  if (casadi_f7(arg1, res1, iw, w, 0)) return 1;
  /* #30: {@0, @1, @57, @58} = tangent_sample_zhai_2(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w057;
  res1[3]=w058;
  if (casadi_f7(arg1, res1, iw, w, 0)) return 1;
  /* #31: {@9, @10, @59, @60} = tangent_sample_zhai_2(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w059;
  res1[3]=w060;
  if (casadi_f7(arg1, res1, iw, w, 0)) return 1;
  /* #32: {@0, @1, @61, @62} = tangent_sample_zhai_2(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w061;
  res1[3]=w062;
  if (casadi_f7(arg1, res1, iw, w, 0)) return 1;
  /* #33: {@9, @10, @63, @64} = tangent_sample_zhai_2(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w063;
  res1[3]=w064;
  if (casadi_f7(arg1, res1, iw, w, 0)) return 1;
  /* #34: {@0, @1, @65, @66} = tangent_sample_zhai_2(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w065;
  res1[3]=w066;
  if (casadi_f7(arg1, res1, iw, w, 0)) return 1;
  /* #35: {@9, @10, @67, @68} = tangent_sample_zhai_2(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w067;
  res1[3]=w068;
  if (casadi_f7(arg1, res1, iw, w, 0)) return 1;
  /* #36: {@0, @1, @69, @70} = tangent_sample_zhai_2(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w069;
  res1[3]=w070;
  if (casadi_f7(arg1, res1, iw, w, 0)) return 1;
  /* #37: {@9, @10, @71, @72} = tangent_sample_zhai_2(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w071;
  res1[3]=w072;
  if (casadi_f7(arg1, res1, iw, w, 0)) return 1;
  /* #38: {@0, @1, @73, @74} = tangent_sample_zhai_2(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w073;
  res1[3]=w074;
  if (casadi_f7(arg1, res1, iw, w, 0)) return 1;
  /* #39: {@9, @10, @75, @76} = tangent_sample_zhai_2(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w075;
  res1[3]=w076;
  if (casadi_f7(arg1, res1, iw, w, 0)) return 1;
  /* #40: {@0, @1, @77, @78} = tangent_sample_zhai_2(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w077;
  res1[3]=w078;
  if (casadi_f7(arg1, res1, iw, w, 0)) return 1;
  /* #41: {@9, @10, @79, @80} = tangent_sample_zhai_2(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w079;
  res1[3]=w080;
  if (casadi_f7(arg1, res1, iw, w, 0)) return 1;
  /* #42: {@0, @1, @81, @82} = tangent_sample_zhai_2(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w081;
  res1[3]=w082;
  if (casadi_f7(arg1, res1, iw, w, 0)) return 1;
  /* #43: {@9, @10, @83, @84} = tangent_sample_zhai_2(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w083;
  res1[3]=w084;
  if (casadi_f7(arg1, res1, iw, w, 0)) return 1;
  /* #44: {@0, @1, @85, @86} = tangent_sample_zhai_2(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w085;
  res1[3]=w086;
  if (casadi_f7(arg1, res1, iw, w, 0)) return 1;
  /* #45: {@9, @10, @87, @88} = tangent_sample_zhai_2(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w087;
  res1[3]=w088;
  if (casadi_f7(arg1, res1, iw, w, 0)) return 1;
  /* #46: {@0, @1, @89, @90} = tangent_sample_zhai_2(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w089;
  res1[3]=w090;
  if (casadi_f7(arg1, res1, iw, w, 0)) return 1;
  /* #47: {@9, @10, @91, @92} = tangent_sample_zhai_2(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w091;
  res1[3]=w092;
  if (casadi_f7(arg1, res1, iw, w, 0)) return 1;
  /* #48: {@0, @1, @93, @94} = tangent_sample_zhai_2(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w093;
  res1[3]=w094;
  if (casadi_f7(arg1, res1, iw, w, 0)) return 1;
  /* #49: {@9, @10, @95, @96} = tangent_sample_zhai_2(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w095;
  res1[3]=w096;
  if (casadi_f7(arg1, res1, iw, w, 0)) return 1;
  /* #50: {@0, @1, @97, @98} = tangent_sample_zhai_2(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w097;
  res1[3]=w098;
  if (casadi_f7(arg1, res1, iw, w, 0)) return 1;
  /* #51: {@9, @10, @99, @100} = tangent_sample_zhai_2(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w099;
  res1[3]=w100;
  if (casadi_f7(arg1, res1, iw, w, 0)) return 1;
  /* #52: {@0, @1, @101, @102} = tangent_sample_zhai_2(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w101;
  res1[3]=w102;
  if (casadi_f7(arg1, res1, iw, w, 0)) return 1;
  /* #53: {@9, @10, @103, @104} = tangent_sample_zhai_2(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w103;
  res1[3]=w104;
  if (casadi_f7(arg1, res1, iw, w, 0)) return 1;
  /* #54: {@0, @1, @105, @106} = tangent_sample_zhai_2(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w105;
  res1[3]=w106;
  if (casadi_f7(arg1, res1, iw, w, 0)) return 1;
  /* #55: output[0][0] = @0 */
  casadi_copy(w000, 31, res[0]);
  /* #56: output[1][0] = @1 */
  casadi_copy(w001, 120, res[1]);
  /* #57: @107 = @5[30] */
  for (rr=(&w107), cs=w005+30; cs!=w005+31; cs+=1) *rr++ = *cs;
  /* #58: @107 = (@107*@2) */
  w107 *= w002;
  /* #59: output[2][0] = @107 */
  if (res[2]) res[2][0] = w107;
  /* #60: @108 = @5[:10] */
  for (rr=w108, cs=w005+0; cs!=w005+10; cs+=1) *rr++ = *cs;
  /* #61: output[2][1] = @108 */
  if (res[2]) casadi_copy(w108, 10, res[2]+1);
  /* #62: @109 = @5[10:20] */
  for (rr=w109, cs=w005+10; cs!=w005+20; cs+=1) *rr++ = *cs;
  /* #63: output[2][2] = @109 */
  if (res[2]) casadi_copy(w109, 10, res[2]+11);
  /* #64: @110 = @6[:120:30;:10] */
  for (rr=w110, cs=w006+0; cs!=w006+120; cs+=30) for (ct=cs+0; ct!=cs+10; ct+=1) *rr++ = *ct;
  /* #65: @111 = @6[:120:30;10:20] */
  for (rr=w111, cs=w006+0; cs!=w006+120; cs+=30) for (ct=cs+10; ct!=cs+20; ct+=1) *rr++ = *ct;
  /* #66: {@112, @113} = outputs_tangent(@108, @109, @107, @3, @110, @111, @4) */
  arg1[0]=w108;
  arg1[1]=w109;
  arg1[2]=(&w107);
  arg1[3]=wr003;
  arg1[4]=w110;
  arg1[5]=w111;
  arg1[6]=wr004;
  res1[0]=w112;
  res1[1]=w113;
  if (casadi_f1(arg1, res1, iw, w, 0)) return 1;
  /* #67: output[2][3] = @112 */
  if (res[2]) casadi_copy(w112, 114, res[2]+21);
  /* #68: output[2][4] = @7 */
  if (res[2]) casadi_copy(w007, 135, res[2]+135);
  /* #69: output[2][5] = @11 */
  if (res[2]) casadi_copy(w011, 135, res[2]+270);
  /* #70: output[2][6] = @13 */
  if (res[2]) casadi_copy(w013, 135, res[2]+405);
  /* #71: output[2][7] = @15 */
  if (res[2]) casadi_copy(w015, 135, res[2]+540);
  /* #72: output[2][8] = @17 */
  if (res[2]) casadi_copy(w017, 135, res[2]+675);
  /* #73: output[2][9] = @19 */
  if (res[2]) casadi_copy(w019, 135, res[2]+810);
  /* #74: output[2][10] = @21 */
  if (res[2]) casadi_copy(w021, 135, res[2]+945);
  /* #75: output[2][11] = @23 */
  if (res[2]) casadi_copy(w023, 135, res[2]+1080);
  /* #76: output[2][12] = @25 */
  if (res[2]) casadi_copy(w025, 135, res[2]+1215);
  /* #77: output[2][13] = @27 */
  if (res[2]) casadi_copy(w027, 135, res[2]+1350);
  /* #78: output[2][14] = @29 */
  if (res[2]) casadi_copy(w029, 135, res[2]+1485);
  /* #79: output[2][15] = @31 */
  if (res[2]) casadi_copy(w031, 135, res[2]+1620);
  /* #80: output[2][16] = @33 */
  if (res[2]) casadi_copy(w033, 135, res[2]+1755);
  /* #81: output[2][17] = @35 */
  if (res[2]) casadi_copy(w035, 135, res[2]+1890);
  /* #82: output[2][18] = @37 */
  if (res[2]) casadi_copy(w037, 135, res[2]+2025);
  /* #83: output[2][19] = @39 */
  if (res[2]) casadi_copy(w039, 135, res[2]+2160);
  /* #84: output[2][20] = @41 */
  if (res[2]) casadi_copy(w041, 135, res[2]+2295);
  /* #85: output[2][21] = @43 */
  if (res[2]) casadi_copy(w043, 135, res[2]+2430);
  /* #86: output[2][22] = @45 */
  if (res[2]) casadi_copy(w045, 135, res[2]+2565);
  /* #87: output[2][23] = @47 */
  if (res[2]) casadi_copy(w047, 135, res[2]+2700);
  /* #88: output[2][24] = @49 */
  if (res[2]) casadi_copy(w049, 135, res[2]+2835);
  /* #89: output[2][25] = @51 */
  if (res[2]) casadi_copy(w051, 135, res[2]+2970);
  /* #90: output[2][26] = @53 */
  if (res[2]) casadi_copy(w053, 135, res[2]+3105);
  /* #91: output[2][27] = @55 */
  if (res[2]) casadi_copy(w055, 135, res[2]+3240);
  /* #92: output[2][28] = @57 */
  if (res[2]) casadi_copy(w057, 135, res[2]+3375);
  /* #93: output[2][29] = @59 */
  if (res[2]) casadi_copy(w059, 135, res[2]+3510);
  /* #94: output[2][30] = @61 */
  if (res[2]) casadi_copy(w061, 135, res[2]+3645);
  /* #95: output[2][31] = @63 */
  if (res[2]) casadi_copy(w063, 135, res[2]+3780);
  /* #96: output[2][32] = @65 */
  if (res[2]) casadi_copy(w065, 135, res[2]+3915);
  /* #97: output[2][33] = @67 */
  if (res[2]) casadi_copy(w067, 135, res[2]+4050);
  /* #98: output[2][34] = @69 */
  if (res[2]) casadi_copy(w069, 135, res[2]+4185);
  /* #99: output[2][35] = @71 */
  if (res[2]) casadi_copy(w071, 135, res[2]+4320);
  /* #100: output[2][36] = @73 */
  if (res[2]) casadi_copy(w073, 135, res[2]+4455);
  /* #101: output[2][37] = @75 */
  if (res[2]) casadi_copy(w075, 135, res[2]+4590);
  /* #102: output[2][38] = @77 */
  if (res[2]) casadi_copy(w077, 135, res[2]+4725);
  /* #103: output[2][39] = @79 */
  if (res[2]) casadi_copy(w079, 135, res[2]+4860);
  /* #104: output[2][40] = @81 */
  if (res[2]) casadi_copy(w081, 135, res[2]+4995);
  /* #105: output[2][41] = @83 */
  if (res[2]) casadi_copy(w083, 135, res[2]+5130);
  /* #106: output[2][42] = @85 */
  if (res[2]) casadi_copy(w085, 135, res[2]+5265);
  /* #107: output[2][43] = @87 */
  if (res[2]) casadi_copy(w087, 135, res[2]+5400);
  /* #108: output[2][44] = @89 */
  if (res[2]) casadi_copy(w089, 135, res[2]+5535);
  /* #109: output[2][45] = @91 */
  if (res[2]) casadi_copy(w091, 135, res[2]+5670);
  /* #110: output[2][46] = @93 */
  if (res[2]) casadi_copy(w093, 135, res[2]+5805);
  /* #111: output[2][47] = @95 */
  if (res[2]) casadi_copy(w095, 135, res[2]+5940);
  /* #112: output[2][48] = @97 */
  if (res[2]) casadi_copy(w097, 135, res[2]+6075);
  /* #113: output[2][49] = @99 */
  if (res[2]) casadi_copy(w099, 135, res[2]+6210);
  /* #114: output[2][50] = @101 */
  if (res[2]) casadi_copy(w101, 135, res[2]+6345);
  /* #115: output[2][51] = @103 */
  if (res[2]) casadi_copy(w103, 135, res[2]+6480);
  /* #116: output[2][52] = @105 */
  if (res[2]) casadi_copy(w105, 135, res[2]+6615);
  /* #117: @114 = @110' */
  for (i=0, rr=w114, cs=w110; i<4; ++i) for (j=0; j<10; ++j) rr[i+j*4] = *cs++;
  /* #118: @110 = @111' */
  for (i=0, rr=w110, cs=w111; i<4; ++i) for (j=0; j<10; ++j) rr[i+j*4] = *cs++;
  /* #119: @115 = @113' */
  for (i=0, rr=w115, cs=w113; i<4; ++i) for (j=0; j<114; ++j) rr[i+j*4] = *cs++;
  /* #120: @116 = horzcat(@114, @110, @115) */
  rr=w116;
  for (i=0, cs=w114; i<40; ++i) *rr++ = *cs++;
  for (i=0, cs=w110; i<40; ++i) *rr++ = *cs++;
  for (i=0, cs=w115; i<456; ++i) *rr++ = *cs++;
  /* #121: @117 = @116' */
  for (i=0, rr=w117, cs=w116; i<134; ++i) for (j=0; j<4; ++j) rr[i+j*134] = *cs++;
  /* #122: output[3][0] = @117 */
  casadi_copy(w117, 536, res[3]);
  /* #123: output[3][1] = @8 */
  if (res[3]) casadi_copy(w008, 536, res[3]+536);
  /* #124: output[3][2] = @12 */
  if (res[3]) casadi_copy(w012, 536, res[3]+1072);
  /* #125: output[3][3] = @14 */
  if (res[3]) casadi_copy(w014, 536, res[3]+1608);
  /* #126: output[3][4] = @16 */
  if (res[3]) casadi_copy(w016, 536, res[3]+2144);
  /* #127: output[3][5] = @18 */
  if (res[3]) casadi_copy(w018, 536, res[3]+2680);
  /* #128: output[3][6] = @20 */
  if (res[3]) casadi_copy(w020, 536, res[3]+3216);
  /* #129: output[3][7] = @22 */
  if (res[3]) casadi_copy(w022, 536, res[3]+3752);
  /* #130: output[3][8] = @24 */
  if (res[3]) casadi_copy(w024, 536, res[3]+4288);
  /* #131: output[3][9] = @26 */
  if (res[3]) casadi_copy(w026, 536, res[3]+4824);
  /* #132: output[3][10] = @28 */
  if (res[3]) casadi_copy(w028, 536, res[3]+5360);
  /* #133: output[3][11] = @30 */
  if (res[3]) casadi_copy(w030, 536, res[3]+5896);
  /* #134: output[3][12] = @32 */
  if (res[3]) casadi_copy(w032, 536, res[3]+6432);
  /* #135: output[3][13] = @34 */
  if (res[3]) casadi_copy(w034, 536, res[3]+6968);
  /* #136: output[3][14] = @36 */
  if (res[3]) casadi_copy(w036, 536, res[3]+7504);
  /* #137: output[3][15] = @38 */
  if (res[3]) casadi_copy(w038, 536, res[3]+8040);
  /* #138: output[3][16] = @40 */
  if (res[3]) casadi_copy(w040, 536, res[3]+8576);
  /* #139: output[3][17] = @42 */
  if (res[3]) casadi_copy(w042, 536, res[3]+9112);
  /* #140: output[3][18] = @44 */
  if (res[3]) casadi_copy(w044, 536, res[3]+9648);
  /* #141: output[3][19] = @46 */
  if (res[3]) casadi_copy(w046, 536, res[3]+10184);
  /* #142: output[3][20] = @48 */
  if (res[3]) casadi_copy(w048, 536, res[3]+10720);
  /* #143: output[3][21] = @50 */
  if (res[3]) casadi_copy(w050, 536, res[3]+11256);
  /* #144: output[3][22] = @52 */
  if (res[3]) casadi_copy(w052, 536, res[3]+11792);
  /* #145: output[3][23] = @54 */
  if (res[3]) casadi_copy(w054, 536, res[3]+12328);
  /* #146: output[3][24] = @56 */
  if (res[3]) casadi_copy(w056, 536, res[3]+12864);
  /* #147: output[3][25] = @58 */
  if (res[3]) casadi_copy(w058, 536, res[3]+13400);
  /* #148: output[3][26] = @60 */
  if (res[3]) casadi_copy(w060, 536, res[3]+13936);
  /* #149: output[3][27] = @62 */
  if (res[3]) casadi_copy(w062, 536, res[3]+14472);
  /* #150: output[3][28] = @64 */
  if (res[3]) casadi_copy(w064, 536, res[3]+15008);
  /* #151: output[3][29] = @66 */
  if (res[3]) casadi_copy(w066, 536, res[3]+15544);
  /* #152: output[3][30] = @68 */
  if (res[3]) casadi_copy(w068, 536, res[3]+16080);
  /* #153: output[3][31] = @70 */
  if (res[3]) casadi_copy(w070, 536, res[3]+16616);
  /* #154: output[3][32] = @72 */
  if (res[3]) casadi_copy(w072, 536, res[3]+17152);
  /* #155: output[3][33] = @74 */
  if (res[3]) casadi_copy(w074, 536, res[3]+17688);
  /* #156: output[3][34] = @76 */
  if (res[3]) casadi_copy(w076, 536, res[3]+18224);
  /* #157: output[3][35] = @78 */
  if (res[3]) casadi_copy(w078, 536, res[3]+18760);
  /* #158: output[3][36] = @80 */
  if (res[3]) casadi_copy(w080, 536, res[3]+19296);
  /* #159: output[3][37] = @82 */
  if (res[3]) casadi_copy(w082, 536, res[3]+19832);
  /* #160: output[3][38] = @84 */
  if (res[3]) casadi_copy(w084, 536, res[3]+20368);
  /* #161: output[3][39] = @86 */
  if (res[3]) casadi_copy(w086, 536, res[3]+20904);
  /* #162: output[3][40] = @88 */
  if (res[3]) casadi_copy(w088, 536, res[3]+21440);
  /* #163: output[3][41] = @90 */
  if (res[3]) casadi_copy(w090, 536, res[3]+21976);
  /* #164: output[3][42] = @92 */
  if (res[3]) casadi_copy(w092, 536, res[3]+22512);
  /* #165: output[3][43] = @94 */
  if (res[3]) casadi_copy(w094, 536, res[3]+23048);
  /* #166: output[3][44] = @96 */
  if (res[3]) casadi_copy(w096, 536, res[3]+23584);
  /* #167: output[3][45] = @98 */
  if (res[3]) casadi_copy(w098, 536, res[3]+24120);
  /* #168: output[3][46] = @100 */
  if (res[3]) casadi_copy(w100, 536, res[3]+24656);
  /* #169: output[3][47] = @102 */
  if (res[3]) casadi_copy(w102, 536, res[3]+25192);
  /* #170: output[3][48] = @104 */
  if (res[3]) casadi_copy(w104, 536, res[3]+25728);
  /* #171: output[3][49] = @106 */
  if (res[3]) casadi_copy(w106, 536, res[3]+26264);
  return 0;
}

CASADI_SYMBOL_EXPORT int tangent_chunk_zhai_2(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f5(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int tangent_chunk_zhai_2_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void tangent_chunk_zhai_2_release(int mem) {
}

CASADI_SYMBOL_EXPORT void tangent_chunk_zhai_2_incref(void) {
}

CASADI_SYMBOL_EXPORT void tangent_chunk_zhai_2_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int tangent_chunk_zhai_2_n_in(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_int tangent_chunk_zhai_2_n_out(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_real tangent_chunk_zhai_2_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* tangent_chunk_zhai_2_name_in(casadi_int i) {
  switch (i) {
    case 0: return "carry";
    case 1: return "tangent";
    case 2: return "dt";
    case 3: return "parameters";
    case 4: return "dparameters";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* tangent_chunk_zhai_2_name_out(casadi_int i) {
  switch (i) {
    case 0: return "carry_end";
    case 1: return "tangent_end";
    case 2: return "samples";
    case 3: return "sample_tangents";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* tangent_chunk_zhai_2_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s7;
    case 1: return casadi_s8;
    case 2: return casadi_s1;
    case 3: return casadi_s2;
    case 4: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* tangent_chunk_zhai_2_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s7;
    case 1: return casadi_s8;
    case 2: return casadi_s9;
    case 3: return casadi_s10;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int tangent_chunk_zhai_2_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 27;
  if (sz_res) *sz_res = 14;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 40479;
  return 0;
}

CASADI_SYMBOL_EXPORT int tangent_chunk_zhai_2_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 27*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 14*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 40479*sizeof(casadi_real);
  return 0;
}

/* tangent_steps_zhai_2:(carry[31],tangent[30x4],dt,parameters[65],dparameters[65x4])->(carry_next[31],tangent_next[30x4]) */
static int casadi_f10(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *w0=w+1414, *w1=w+1445, w2, *w5=w+1565, *w6=w+1596;
  const casadi_real **arg1=arg+5, *wr0, *wr1, *wr3, *wr4;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  wr1 = arg[1] ? arg[1] : casadi_zeros;
  /* #2: @2 = input[2][0] */
  w2 = arg[2] ? arg[2][0] : 0;
  /* #3: @3 = input[3][0] */
  wr3 = arg[3] ? arg[3] : casadi_zeros;
  /* #4: @4 = input[4][0] */
  wr4 = arg[4] ? arg[4] : casadi_zeros;
  /* #5: {@5, @6} = tangent_step_zhai(@0, @1, @2, @3, @4) */
  arg1[0]=wr0;
  arg1[1]=wr1;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w5;
  res1[1]=w6;
  if (casadi_f2(arg1, res1, iw, w, 0)) return 1;
  /* #6: {@0, @1} = tangent_step_zhai(@5, @6, @2, @3, @4) */
  arg1[0]=w5;
  arg1[1]=w6;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w0;
  res1[1]=w1;
  if (casadi_f2(arg1, res1, iw, w, 0)) return 1;
  /* #7: output[0][0] = @0 */
  casadi_copy(w0, 31, res[0]);
  /* #8: output[1][0] = @1 */
  casadi_copy(w1, 120, res[1]);
  return 0;
}

/* tangent_steps_zhai_5:(carry[31],tangent[30x4],dt,parameters[65],dparameters[65x4])->(carry_next[31],tangent_next[30x4]) */
static int casadi_f9(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *w0=w+2042, *w1=w+2073, w2, *w5=w+2193, *w6=w+2224;
  const casadi_real **arg1=arg+5, *wr0, *wr1, *wr3, *wr4;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  wr1 = arg[1] ? arg[1] : casadi_zeros;
  /* #2: @2 = input[2][0] */
  w2 = arg[2] ? arg[2][0] : 0;
  /* #3: @3 = input[3][0] */
  wr3 = arg[3] ? arg[3] : casadi_zeros;
  /* #4: @4 = input[4][0] */
  wr4 = arg[4] ? arg[4] : casadi_zeros;
  /* #5: {@5, @6} = tangent_step_zhai(@0, @1, @2, @3, @4) */
  arg1[0]=wr0;
  arg1[1]=wr1;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w5;
  res1[1]=w6;
  if (casadi_f2(arg1, res1, iw, w, 0)) return 1;
  /* #6: {@0, @1} = tangent_step_zhai(@5, @6, @2, @3, @4) */
  arg1[0]=w5;
  arg1[1]=w6;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w0;
  res1[1]=w1;
  if (casadi_f2(arg1, res1, iw, w, 0)) return 1;
  /* #7: {@5, @6} = tangent_steps_zhai_2(@0, @1, @2, @3, @4) */
  arg1[0]=w0;
  arg1[1]=w1;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w5;
  res1[1]=w6;
  if (casadi_f10(arg1, res1, iw, w, 0)) return 1;
  /* #8: {@0, @1} = tangent_step_zhai(@5, @6, @2, @3, @4) */
  arg1[0]=w5;
  arg1[1]=w6;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w0;
  res1[1]=w1;
  if (casadi_f2(arg1, res1, iw, w, 0)) return 1;
  /* #9: output[0][0] = @0 */
  casadi_copy(w0, 31, res[0]);
  /* #10: output[1][0] = @1 */
  casadi_copy(w1, 120, res[1]);
  return 0;
}

/* tangent_sample_zhai_5:(carry[31],tangent[30x4],dt,parameters[65],dparameters[65x4])->(carry_next[31],tangent_next[30x4],row[135],row_tangent[134x4]) */
static int casadi_f11(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i, j;
  casadi_real **res1=res+4, *rr, w02, *w05=w+2670, *w06=w+2701, w07, *w08=w+2821, *w09=w+2831, *w10=w+2841, *w11=w+2881, *w12=w+2921, *w13=w+3035;
  casadi_real *w14=w+3491, *w15=w+3531, *w16=w+3987, *w17=w+4523;
  const casadi_real **arg1=arg+5, *cs, *ct, *wr00, *wr01, *wr03, *wr04;
  /* #0: @0 = input[0][0] */
  wr00 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  wr01 = arg[1] ? arg[1] : casadi_zeros;
  /* #2: @2 = input[2][0] */
  w02 = arg[2] ? arg[2][0] : 0;
  /* #3: @3 = input[3][0] */
  wr03 = arg[3] ? arg[3] : casadi_zeros;
  /* #4: @4 = input[4][0] */
  wr04 = arg[4] ? arg[4] : casadi_zeros;
  /* #5: {@5, @6} = tangent_steps_zhai_5(@0, @1, @2, @3, @4) */
  arg1[0]=wr00;
  arg1[1]=wr01;
  arg1[2]=(&w02);
  arg1[3]=wr03;
  arg1[4]=wr04;
  res1[0]=w05;
  res1[1]=w06;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #6: output[0][0] = @5 */
  casadi_copy(w05, 31, res[0]);
  /* #7: output[1][0] = @6 */
  casadi_copy(w06, 120, res[1]);
  /* #8: @7 = @5[30] */
  for (rr=(&w07), cs=w05+30; cs!=w05+31; cs+=1) *rr++ = *cs;
  /* #9: @7 = (@7*@2) */
  w07 *= w02;
  /* #10: output[2][0] = @7 */
  if (res[2]) res[2][0] = w07;
  /* #11: @8 = @5[:10] */
  for (rr=w08, cs=w05+0; cs!=w05+10; cs+=1) *rr++ = *cs;
  /* #12: output[2][1] = @8 */
  if (res[2]) casadi_copy(w08, 10, res[2]+1);
  /* #13: @9 = @5[10:20] */
  for (rr=w09, cs=w05+10; cs!=w05+20; cs+=1) *rr++ = *cs;
  /* #14: output[2][2] = @9 */
  if (res[2]) casadi_copy(w09, 10, res[2]+11);
  /* #15: @10 = @6[:120:30;:10] */
  for (rr=w10, cs=w06+0; cs!=w06+120; cs+=30) for (ct=cs+0; ct!=cs+10; ct+=1) *rr++ = *ct;
  /* #16: @11 = @6[:120:30;10:20] */
  for (rr=w11, cs=w06+0; cs!=w06+120; cs+=30) for (ct=cs+10; ct!=cs+20; ct+=1) *rr++ = *ct;
  /* #17: {@12, @13} = outputs_tangent(@8, @9, @7, @3, @10, @11, @4) */
  arg1[0]=w08;
  arg1[1]=w09;
  arg1[2]=(&w07);
  arg1[3]=wr03;
  arg1[4]=w10;
  arg1[5]=w11;
  arg1[6]=wr04;
  res1[0]=w12;
  res1[1]=w13;
  if (casadi_f1(arg1, res1, iw, w, 0)) return 1;
  /* #18: output[2][3] = @12 */
  if (res[2]) casadi_copy(w12, 114, res[2]+21);
  /* #19: @14 = @10' */
  for (i=0, rr=w14, cs=w10; i<4; ++i) for (j=0; j<10; ++j) rr[i+j*4] = *cs++;
  /* #20: @10 = @11' */
  for (i=0, rr=w10, cs=w11; i<4; ++i) for (j=0; j<10; ++j) rr[i+j*4] = *cs++;
  /* #21: @15 = @13' */
  for (i=0, rr=w15, cs=w13; i<4; ++i) for (j=0; j<114; ++j) rr[i+j*4] = *cs++;
  /* #22: @16 = horzcat(@14, @10, @15) */
  rr=w16;
  for (i=0, cs=w14; i<40; ++i) *rr++ = *cs++;
  for (i=0, cs=w10; i<40; ++i) *rr++ = *cs++;
  for (i=0, cs=w15; i<456; ++i) *rr++ = *cs++;
  /* #23: @17 = @16' */
  for (i=0, rr=w17, cs=w16; i<134; ++i) for (j=0; j<4; ++j) rr[i+j*134] = *cs++;
  /* #24: output[3][0] = @17 */
  casadi_copy(w17, 536, res[3]);
  return 0;
}

/* tangent_chunk_zhai_5:(carry[31],tangent[30x4],dt,parameters[65],dparameters[65x4])->(carry_end[31],tangent_end[30x4],samples[135x50],sample_tangents[134x200]) */
static int casadi_f8(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i, j;
  casadi_real **res1=res+4, *rr, *w000=w+5537, *w001=w+5568, w002, *w005=w+5688, *w006=w+5719, *w007=w+5839, *w008=w+5974, *w009=w+6510, *w010=w+6541, *w011=w+6661;
  casadi_real *w012=w+6796, *w013=w+7332, *w014=w+7467, *w015=w+8003, *w016=w+8138, *w017=w+8674, *w018=w+8809, *w019=w+9345, *w020=w+9480, *w021=w+10016, *w022=w+10151, *w023=w+10687;
  casadi_real *w024=w+10822, *w025=w+11358, *w026=w+11493, *w027=w+12029, *w028=w+12164, *w029=w+12700, *w030=w+12835, *w031=w+13371, *w032=w+13506, *w033=w+14042, *w034=w+14177, *w035=w+14713;
  casadi_real *w036=w+14848, *w037=w+15384, *w038=w+15519, *w039=w+16055, *w040=w+16190, *w041=w+16726, *w042=w+16861, *w043=w+17397, *w044=w+17532, *w045=w+18068, *w046=w+18203, *w047=w+18739;
  casadi_real *w048=w+18874, *w049=w+19410, *w050=w+19545, *w051=w+20081, *w052=w+20216, *w053=w+20752, *w054=w+20887, *w055=w+21423, *w056=w+21558, *w057=w+22094, *w058=w+22229, *w059=w+22765;
  casadi_real *w060=w+22900, *w061=w+23436, *w062=w+23571, *w063=w+24107, *w064=w+24242, *w065=w+24778, *w066=w+24913, *w067=w+25449, *w068=w+25584, *w069=w+26120, *w070=w+26255, *w071=w+26791;
  casadi_real *w072=w+26926, *w073=w+27462, *w074=w+27597, *w075=w+28133, *w076=w+28268, *w077=w+28804, *w078=w+28939, *w079=w+29475, *w080=w+29610, *w081=w+30146, *w082=w+30281, *w083=w+30817;
  casadi_real *w084=w+30952, *w085=w+31488, *w086=w+31623, *w087=w+32159, *w088=w+32294, *w089=w+32830, *w090=w+32965, *w091=w+33501, *w092=w+33636, *w093=w+34172, *w094=w+34307, *w095=w+34843;
  casadi_real *w096=w+34978, *w097=w+35514, *w098=w+35649, *w099=w+36185, *w100=w+36320, *w101=w+36856, *w102=w+36991, *w103=w+37527, *w104=w+37662, *w105=w+38198, *w106=w+38333, w107;
  casadi_real *w108=w+38869, *w109=w+38879, *w110=w+38889, *w111=w+38929, *w112=w+38969, *w113=w+39083, *w114=w+39539, *w115=w+39579, *w116=w+40035, *w117=w+40571;
  const casadi_real **arg1=arg+5, *cs, *ct, *wr000, *wr001, *wr003, *wr004;
  /* #0: @0 = input[0][0] */
  wr000 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  wr001 = arg[1] ? arg[1] : casadi_zeros;
  /* #2: @2 = input[2][0] */
  w002 = arg[2] ? arg[2][0] : 0;
  /* #3: @3 = input[3][0] */
  wr003 = arg[3] ? arg[3] : casadi_zeros;
  /* #4: @4 = input[4][0] */
  wr004 = arg[4] ? arg[4] : casadi_zeros;
  /* #5: {@5, @6} = tangent_steps_zhai_5(@0, @1, @2, @3, @4) */
  arg1[0]=wr000;
  arg1[1]=wr001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w005;
  res1[1]=w006;
  if (casadi_f9(arg1, res1, iw, w, 0)) return 1;
  /* #6: {@0, @1, @7, @8} = tangent_sample_zhai_5(@5, @6, @2, @3, @4) */
  arg1[0]=w005;
  arg1[1]=w006;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w007;
  res1[3]=w008;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #7: {@9, @10, @11, @12} = tangent_sample_zhai_5(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w011;
  res1[3]=w012;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #8: {@0, @1, @13, @14} = tangent_sample_zhai_5(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w013;
  res1[3]=w014;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #9: {@9, @10, @15, @16} = tangent_sample_zhai_5(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w015;
  res1[3]=w016;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #10: {@0, @1, @17, @18} = tangent_sample_zhai_5(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w017;
  res1[3]=w018;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #11: {@9, @10, @19, @20} = tangent_sample_zhai_5(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w019;
  res1[3]=w020;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #12: {@0, @1, @21, @22} = tangent_sample_zhai_5(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w021;
  res1[3]=w022;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #13: {@9, @10, @23, @24} = tangent_sample_zhai_5(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w023;
  res1[3]=w024;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #14: {@0, @1, @25, @26} = tangent_sample_zhai_5(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w025;
  res1[3]=w026;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #15: {@9, @10, @27, @28} = tangent_sample_zhai_5(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w027;
  res1[3]=w028;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #16: {@0, @1, @29, @30} = tangent_sample_zhai_5(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w029;
  res1[3]=w030;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #17: {@9, @10, @31, @32} = tangent_sample_zhai_5(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w031;
  res1[3]=w032;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #18: {@0, @1, @33, @34} = tangent_sample_zhai_5(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w033;
  res1[3]=w034;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #19: {@9, @10, @35, @36} = tangent_sample_zhai_5(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w035;
  res1[3]=w036;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #20: {@0, @1, @37, @38} = tangent_sample_zhai_5(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w037;
  res1[3]=w038;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #21: {@9, @10, @39, @40} = tangent_sample_zhai_5(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w039;
  res1[3]=w040;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #22: {@0, @1, @41, @42} = tangent_sample_zhai_5(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w041;
  res1[3]=w042;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #23: {@9, @10, @43, @44} = tangent_sample_zhai_5(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w043;
  res1[3]=w044;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #24: {@0, @1, @45, @46} = tangent_sample_zhai_5(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w045;
  res1[3]=w046;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #25: {@9, @10, @47, @48} = tangent_sample_zhai_5(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w047;
  res1[3]=w048;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #26: {@0, @1, @49, @50} = tangent_sample_zhai_5(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w049;
  res1[3]=w050;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #27: {@9, @10, @51, @52} = tangent_sample_zhai_5(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w051;
  res1[3]=w052;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #28: {@0, @1, @53, @54} = tangent_sample_zhai_5(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w053;
  res1[3]=w054;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #29: {@9, @10, @55, @56} = tangent_sample_zhai_5(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w055;
  res1[3]=w056;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #30: {@0, @1, @57, @58} = tangent_sample_zhai_5(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w057;
  res1[3]=w058;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #31: {@9, @10, @59, @60} = tangent_sample_zhai_5(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w059;
  res1[3]=w060;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #32: {@0, @1, @61, @62} = tangent_sample_zhai_5(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w061;
  res1[3]=w062;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #33: {@9, @10, @63, @64} = tangent_sample_zhai_5(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w063;
  res1[3]=w064;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #34: {@0, @1, @65, @66} = tangent_sample_zhai_5(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w065;
  res1[3]=w066;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #35: {@9, @10, @67, @68} = tangent_sample_zhai_5(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w067;
  res1[3]=w068;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #36: {@0, @1, @69, @70} = tangent_sample_zhai_5(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w069;
  res1[3]=w070;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #37: {@9, @10, @71, @72} = tangent_sample_zhai_5(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w071;
  res1[3]=w072;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #38: {@0, @1, @73, @74} = tangent_sample_zhai_5(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w073;
  res1[3]=w074;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #39: {@9, @10, @75, @76} = tangent_sample_zhai_5(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w075;
  res1[3]=w076;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #40: {@0, @1, @77, @78} = tangent_sample_zhai_5(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w077;
  res1[3]=w078;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #41: {@9, @10, @79, @80} = tangent_sample_zhai_5(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w079;
  res1[3]=w080;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #42: {@0, @1, @81, @82} = tangent_sample_zhai_5(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w081;
  res1[3]=w082;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #43: {@9, @10, @83, @84} = tangent_sample_zhai_5(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w083;
  res1[3]=w084;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #44: {@0, @1, @85, @86} = tangent_sample_zhai_5(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w085;
  res1[3]=w086;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #45: {@9, @10, @87, @88} = tangent_sample_zhai_5(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w087;
  res1[3]=w088;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #46: {@0, @1, @89, @90} = tangent_sample_zhai_5(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w089;
  res1[3]=w090;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #47: {@9, @10, @91, @92} = tangent_sample_zhai_5(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w091;
  res1[3]=w092;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #48: {@0, @1, @93, @94} = tangent_sample_zhai_5(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w093;
  res1[3]=w094;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #49: {@9, @10, @95, @96} = tangent_sample_zhai_5(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w095;
  res1[3]=w096;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #50: {@0, @1, @97, @98} = tangent_sample_zhai_5(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w097;
  res1[3]=w098;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #51: {@9, @10, @99, @100} = tangent_sample_zhai_5(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w099;
  res1[3]=w100;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #52: {@0, @1, @101, @102} = tangent_sample_zhai_5(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w101;
  res1[3]=w102;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #53: {@9, @10, @103, @104} = tangent_sample_zhai_5(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w103;
  res1[3]=w104;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #54: {@0, @1, @105, @106} = tangent_sample_zhai_5(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w105;
  res1[3]=w106;
  if (casadi_f11(arg1, res1, iw, w, 0)) return 1;
  /* #55: output[0][0] = @0 */
  casadi_copy(w000, 31, res[0]);
  /* #56: output[1][0] = @1 */
  casadi_copy(w001, 120, res[1]);
  /* #57: @107 = @5[30] */
  for (rr=(&w107), cs=w005+30; cs!=w005+31; cs+=1) *rr++ = *cs;
  /* #58: @107 = (@107*@2) */
  w107 *= w002;
  /* #59: output[2][0] = @107 */
  if (res[2]) res[2][0] = w107;
  /* #60: @108 = @5[:10] */
  for (rr=w108, cs=w005+0; cs!=w005+10; cs+=1) *rr++ = *cs;
  /* #61: output[2][1] = @108 */
  if (res[2]) casadi_copy(w108, 10, res[2]+1);
  /* #62: @109 = @5[10:20] */
  for (rr=w109, cs=w005+10; cs!=w005+20; cs+=1) *rr++ = *cs;
  /* #63: output[2][2] = @109 */
  if (res[2]) casadi_copy(w109, 10, res[2]+11);
  /* #64: @110 = @6[:120:30;:10] */
  for (rr=w110, cs=w006+0; cs!=w006+120; cs+=30) for (ct=cs+0; ct!=cs+10; ct+=1) *rr++ = *ct;
  /* #65: @111 = @6[:120:30;10:20] */
  for (rr=w111, cs=w006+0; cs!=w006+120; cs+=30) for (ct=cs+10; ct!=cs+20; ct+=1) *rr++ = *ct;
  /* #66: {@112, @113} = outputs_tangent(@108, @109, @107, @3, @110, @111, @4) */
  arg1[0]=w108;
  arg1[1]=w109;
  arg1[2]=(&w107);
  arg1[3]=wr003;
  arg1[4]=w110;
  arg1[5]=w111;
  arg1[6]=wr004;
  res1[0]=w112;
  res1[1]=w113;
  if (casadi_f1(arg1, res1, iw, w, 0)) return 1;
  /* #67: output[2][3] = @112 */
  if (res[2]) casadi_copy(w112, 114, res[2]+21);
  /* #68: output[2][4] = @7 */
  if (res[2]) casadi_copy(w007, 135, res[2]+135);
  /* #69: output[2][5] = @11 */
  if (res[2]) casadi_copy(w011, 135, res[2]+270);
  /* #70: output[2][6] = @13 */
  if (res[2]) casadi_copy(w013, 135, res[2]+405);
  /* #71: output[2][7] = @15 */
  if (res[2]) casadi_copy(w015, 135, res[2]+540);
  /* #72: output[2][8] = @17 */
  if (res[2]) casadi_copy(w017, 135, res[2]+675);
  /* #73: output[2][9] = @19 */
  if (res[2]) casadi_copy(w019, 135, res[2]+810);
  /* #74: output[2][10] = @21 */
  if (res[2]) casadi_copy(w021, 135, res[2]+945);
  /* #75: output[2][11] = @23 */
  if (res[2]) casadi_copy(w023, 135, res[2]+1080);
  /* #76: output[2][12] = @25 */
  if (res[2]) casadi_copy(w025, 135, res[2]+1215);
  /* #77: output[2][13] = @27 */
  if (res[2]) casadi_copy(w027, 135, res[2]+1350);
  /* #78: output[2][14] = @29 */
  if (res[2]) casadi_copy(w029, 135, res[2]+1485);
  /* #79: output[2][15] = @31 */
  if (res[2]) casadi_copy(w031, 135, res[2]+1620);
  /* #80: output[2][16] = @33 */
  if (res[2]) casadi_copy(w033, 135, res[2]+1755);
  /* #81: output[2][17] = @35 */
  if (res[2]) casadi_copy(w035, 135, res[2]+1890);
  /* #82: output[2][18] = @37 */
  if (res[2]) casadi_copy(w037, 135, res[2]+2025);
  /* #83: output[2][19] = @39 */
  if (res[2]) casadi_copy(w039, 135, res[2]+2160);
  /* #84: output[2][20] = @41 */
  if (res[2]) casadi_copy(w041, 135, res[2]+2295);
  /* #85: output[2][21] = @43 */
  if (res[2]) casadi_copy(w043, 135, res[2]+2430);
  /* #86: output[2][22] = @45 */
  if (res[2]) casadi_copy(w045, 135, res[2]+2565);
  /* #87: output[2][23] = @47 */
  if (res[2]) casadi_copy(w047, 135, res[2]+2700);
  /* #88: output[2][24] = @49 */
  if (res[2]) casadi_copy(w049, 135, res[2]+2835);
  /* #89: output[2][25] = @51 */
  if (res[2]) casadi_copy(w051, 135, res[2]+2970);
  /* #90: output[2][26] = @53 */
  if (res[2]) casadi_copy(w053, 135, res[2]+3105);
  /* #91: output[2][27] = @55 */
  if (res[2]) casadi_copy(w055, 135, res[2]+3240);
  /* #92: output[2][28] = @57 */
  if (res[2]) casadi_copy(w057, 135, res[2]+3375);
  /* #93: output[2][29] = @59 */
  if (res[2]) casadi_copy(w059, 135, res[2]+3510);
  /* #94: output[2][30] = @61 */
  if (res[2]) casadi_copy(w061, 135, res[2]+3645);
  /* #95: output[2][31] = @63 */
  if (res[2]) casadi_copy(w063, 135, res[2]+3780);
  /* #96: output[2][32] = @65 */
  if (res[2]) casadi_copy(w065, 135, res[2]+3915);
  /* #97: output[2][33] = @67 */
  if (res[2]) casadi_copy(w067, 135, res[2]+4050);
  /* #98: output[2][34] = @69 */
  if (res[2]) casadi_copy(w069, 135, res[2]+4185);
  /* #99: output[2][35] = @71 */
  if (res[2]) casadi_copy(w071, 135, res[2]+4320);
  /* #100: output[2][36] = @73 */
  if (res[2]) casadi_copy(w073, 135, res[2]+4455);
  /* #101: output[2][37] = @75 */
  if (res[2]) casadi_copy(w075, 135, res[2]+4590);
  /* #102: output[2][38] = @77 */
  if (res[2]) casadi_copy(w077, 135, res[2]+4725);
  /* #103: output[2][39] = @79 */
  if (res[2]) casadi_copy(w079, 135, res[2]+4860);
  /* #104: output[2][40] = @81 */
  if (res[2]) casadi_copy(w081, 135, res[2]+4995);
  /* #105: output[2][41] = @83 */
  if (res[2]) casadi_copy(w083, 135, res[2]+5130);
  /* #106: output[2][42] = @85 */
  if (res[2]) casadi_copy(w085, 135, res[2]+5265);
  /* #107: output[2][43] = @87 */
  if (res[2]) casadi_copy(w087, 135, res[2]+5400);
  /* #108: output[2][44] = @89 */
  if (res[2]) casadi_copy(w089, 135, res[2]+5535);
  /* #109: output[2][45] = @91 */
  if (res[2]) casadi_copy(w091, 135, res[2]+5670);
  /* #110: output[2][46] = @93 */
  if (res[2]) casadi_copy(w093, 135, res[2]+5805);
  /* #111: output[2][47] = @95 */
  if (res[2]) casadi_copy(w095, 135, res[2]+5940);
  /* #112: output[2][48] = @97 */
  if (res[2]) casadi_copy(w097, 135, res[2]+6075);
  /* #113: output[2][49] = @99 */
  if (res[2]) casadi_copy(w099, 135, res[2]+6210);
  /* #114: output[2][50] = @101 */
  if (res[2]) casadi_copy(w101, 135, res[2]+6345);
  /* #115: output[2][51] = @103 */
  if (res[2]) casadi_copy(w103, 135, res[2]+6480);
  /* #116: output[2][52] = @105 */
  if (res[2]) casadi_copy(w105, 135, res[2]+6615);
  /* #117: @114 = @110' */
  for (i=0, rr=w114, cs=w110; i<4; ++i) for (j=0; j<10; ++j) rr[i+j*4] = *cs++;
  /* #118: @110 = @111' */
  for (i=0, rr=w110, cs=w111; i<4; ++i) for (j=0; j<10; ++j) rr[i+j*4] = *cs++;
  /* #119: @115 = @113' */
  for (i=0, rr=w115, cs=w113; i<4; ++i) for (j=0; j<114; ++j) rr[i+j*4] = *cs++;
  /* #120: @116 = horzcat(@114, @110, @115) */
  rr=w116;
  for (i=0, cs=w114; i<40; ++i) *rr++ = *cs++;
  for (i=0, cs=w110; i<40; ++i) *rr++ = *cs++;
  for (i=0, cs=w115; i<456; ++i) *rr++ = *cs++;
  /* #121: @117 = @116' */
  for (i=0, rr=w117, cs=w116; i<134; ++i) for (j=0; j<4; ++j) rr[i+j*134] = *cs++;
  /* #122: output[3][0] = @117 */
  casadi_copy(w117, 536, res[3]);
  /* #123: output[3][1] = @8 */
  if (res[3]) casadi_copy(w008, 536, res[3]+536);
  /* #124: output[3][2] = @12 */
  if (res[3]) casadi_copy(w012, 536, res[3]+1072);
  /* #125: output[3][3] = @14 */
  if (res[3]) casadi_copy(w014, 536, res[3]+1608);
  /* #126: output[3][4] = @16 */
  if (res[3]) casadi_copy(w016, 536, res[3]+2144);
  /* #127: output[3][5] = @18 */
  if (res[3]) casadi_copy(w018, 536, res[3]+2680);
  /* #128: output[3][6] = @20 */
  if (res[3]) casadi_copy(w020, 536, res[3]+3216);
  /* #129: output[3][7] = @22 */
  if (res[3]) casadi_copy(w022, 536, res[3]+3752);
  /* #130: output[3][8] = @24 */
  if (res[3]) casadi_copy(w024, 536, res[3]+4288);
  /* #131: output[3][9] = @26 */
  if (res[3]) casadi_copy(w026, 536, res[3]+4824);
  /* #132: output[3][10] = @28 */
  if (res[3]) casadi_copy(w028, 536, res[3]+5360);
  /* #133: output[3][11] = @30 */
  if (res[3]) casadi_copy(w030, 536, res[3]+5896);
  /* #134: output[3][12] = @32 */
  if (res[3]) casadi_copy(w032, 536, res[3]+6432);
  /* #135: output[3][13] = @34 */
  if (res[3]) casadi_copy(w034, 536, res[3]+6968);
  /* #136: output[3][14] = @36 */
  if (res[3]) casadi_copy(w036, 536, res[3]+7504);
  /* #137: output[3][15] = @38 */
  if (res[3]) casadi_copy(w038, 536, res[3]+8040);
  /* #138: output[3][16] = @40 */
  if (res[3]) casadi_copy(w040, 536, res[3]+8576);
  /* #139: output[3][17] = @42 */
  if (res[3]) casadi_copy(w042, 536, res[3]+9112);
  /* #140: output[3][18] = @44 */
  if (res[3]) casadi_copy(w044, 536, res[3]+9648);
  /* #141: output[3][19] = @46 */
  if (res[3]) casadi_copy(w046, 536, res[3]+10184);
  /* #142: output[3][20] = @48 */
  if (res[3]) casadi_copy(w048, 536, res[3]+10720);
  /* #143: output[3][21] = @50 */
  if (res[3]) casadi_copy(w050, 536, res[3]+11256);
  /* #144: output[3][22] = @52 */
  if (res[3]) casadi_copy(w052, 536, res[3]+11792);
  /* #145: output[3][23] = @54 */
  if (res[3]) casadi_copy(w054, 536, res[3]+12328);
  /* #146: output[3][24] = @56 */
  if (res[3]) casadi_copy(w056, 536, res[3]+12864);
  /* #147: output[3][25] = @58 */
  if (res[3]) casadi_copy(w058, 536, res[3]+13400);
  /* #148: output[3][26] = @60 */
  if (res[3]) casadi_copy(w060, 536, res[3]+13936);
  /* #149: output[3][27] = @62 */
  if (res[3]) casadi_copy(w062, 536, res[3]+14472);
  /* #150: output[3][28] = @64 */
  if (res[3]) casadi_copy(w064, 536, res[3]+15008);
  /* #151: output[3][29] = @66 */
  if (res[3]) casadi_copy(w066, 536, res[3]+15544);
  /* #152: output[3][30] = @68 */
  if (res[3]) casadi_copy(w068, 536, res[3]+16080);
  /* #153: output[3][31] = @70 */
  if (res[3]) casadi_copy(w070, 536, res[3]+16616);
  /* #154: output[3][32] = @72 */
  if (res[3]) casadi_copy(w072, 536, res[3]+17152);
  /* #155: output[3][33] = @74 */
  if (res[3]) casadi_copy(w074, 536, res[3]+17688);
  /* #156: output[3][34] = @76 */
  if (res[3]) casadi_copy(w076, 536, res[3]+18224);
  /* #157: output[3][35] = @78 */
  if (res[3]) casadi_copy(w078, 536, res[3]+18760);
  /* #158: output[3][36] = @80 */
  if (res[3]) casadi_copy(w080, 536, res[3]+19296);
  /* #159: output[3][37] = @82 */
  if (res[3]) casadi_copy(w082, 536, res[3]+19832);
  /* #160: output[3][38] = @84 */
  if (res[3]) casadi_copy(w084, 536, res[3]+20368);
  /* #161: output[3][39] = @86 */
  if (res[3]) casadi_copy(w086, 536, res[3]+20904);
  /* #162: output[3][40] = @88 */
  if (res[3]) casadi_copy(w088, 536, res[3]+21440);
  /* #163: output[3][41] = @90 */
  if (res[3]) casadi_copy(w090, 536, res[3]+21976);
  /* #164: output[3][42] = @92 */
  if (res[3]) casadi_copy(w092, 536, res[3]+22512);
  /* #165: output[3][43] = @94 */
  if (res[3]) casadi_copy(w094, 536, res[3]+23048);
  /* #166: output[3][44] = @96 */
  if (res[3]) casadi_copy(w096, 536, res[3]+23584);
  /* #167: output[3][45] = @98 */
  if (res[3]) casadi_copy(w098, 536, res[3]+24120);
  /* #168: output[3][46] = @100 */
  if (res[3]) casadi_copy(w100, 536, res[3]+24656);
  /* #169: output[3][47] = @102 */
  if (res[3]) casadi_copy(w102, 536, res[3]+25192);
  /* #170: output[3][48] = @104 */
  if (res[3]) casadi_copy(w104, 536, res[3]+25728);
  /* #171: output[3][49] = @106 */
  if (res[3]) casadi_copy(w106, 536, res[3]+26264);
  return 0;
}

CASADI_SYMBOL_EXPORT int tangent_chunk_zhai_5(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f8(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int tangent_chunk_zhai_5_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void tangent_chunk_zhai_5_release(int mem) {
}

CASADI_SYMBOL_EXPORT void tangent_chunk_zhai_5_incref(void) {
}

CASADI_SYMBOL_EXPORT void tangent_chunk_zhai_5_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int tangent_chunk_zhai_5_n_in(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_int tangent_chunk_zhai_5_n_out(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_real tangent_chunk_zhai_5_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* tangent_chunk_zhai_5_name_in(casadi_int i) {
  switch (i) {
    case 0: return "carry";
    case 1: return "tangent";
    case 2: return "dt";
    case 3: return "parameters";
    case 4: return "dparameters";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* tangent_chunk_zhai_5_name_out(casadi_int i) {
  switch (i) {
    case 0: return "carry_end";
    case 1: return "tangent_end";
    case 2: return "samples";
    case 3: return "sample_tangents";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* tangent_chunk_zhai_5_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s7;
    case 1: return casadi_s8;
    case 2: return casadi_s1;
    case 3: return casadi_s2;
    case 4: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* tangent_chunk_zhai_5_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s7;
    case 1: return casadi_s8;
    case 2: return casadi_s9;
    case 3: return casadi_s10;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int tangent_chunk_zhai_5_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 32;
  if (sz_res) *sz_res = 16;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 41107;
  return 0;
}

CASADI_SYMBOL_EXPORT int tangent_chunk_zhai_5_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 32*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 16*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 41107*sizeof(casadi_real);
  return 0;
}

/* tangent_steps_zhai_2:(carry[31],tangent[30x4],dt,parameters[65],dparameters[65x4])->(carry_next[31],tangent_next[30x4]) */
static int casadi_f14(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *w0=w+1414, *w1=w+1445, w2, *w5=w+1565, *w6=w+1596;
  const casadi_real **arg1=arg+5, *wr0, *wr1, *wr3, *wr4;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  wr1 = arg[1] ? arg[1] : casadi_zeros;
  /* #2: @2 = input[2][0] */
  w2 = arg[2] ? arg[2][0] : 0;
  /* #3: @3 = input[3][0] */
  wr3 = arg[3] ? arg[3] : casadi_zeros;
  /* #4: @4 = input[4][0] */
  wr4 = arg[4] ? arg[4] : casadi_zeros;
  /* #5: {@5, @6} = tangent_step_zhai(@0, @1, @2, @3, @4) */
  arg1[0]=wr0;
  arg1[1]=wr1;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w5;
  res1[1]=w6;
  if (casadi_f2(arg1, res1, iw, w, 0)) return 1;
  /* #6: {@0, @1} = tangent_step_zhai(@5, @6, @2, @3, @4) */
  arg1[0]=w5;
  arg1[1]=w6;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w0;
  res1[1]=w1;
  if (casadi_f2(arg1, res1, iw, w, 0)) return 1;
  /* #7: output[0][0] = @0 */
  casadi_copy(w0, 31, res[0]);
  /* #8: output[1][0] = @1 */
  casadi_copy(w1, 120, res[1]);
  return 0;
}

/* tangent_steps_zhai_4:(carry[31],tangent[30x4],dt,parameters[65],dparameters[65x4])->(carry_next[31],tangent_next[30x4]) */
static int casadi_f15(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *w0=w+2042, *w1=w+2073, w2, *w5=w+2193, *w6=w+2224;
  const casadi_real **arg1=arg+5, *wr0, *wr1, *wr3, *wr4;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  wr1 = arg[1] ? arg[1] : casadi_zeros;
  /* #2: @2 = input[2][0] */
  w2 = arg[2] ? arg[2][0] : 0;
  /* #3: @3 = input[3][0] */
  wr3 = arg[3] ? arg[3] : casadi_zeros;
  /* #4: @4 = input[4][0] */
  wr4 = arg[4] ? arg[4] : casadi_zeros;
  /* #5: {@5, @6} = tangent_step_zhai(@0, @1, @2, @3, @4) */
  arg1[0]=wr0;
  arg1[1]=wr1;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w5;
  res1[1]=w6;
  if (casadi_f2(arg1, res1, iw, w, 0)) return 1;
  /* #6: {@0, @1} = tangent_step_zhai(@5, @6, @2, @3, @4) */
  arg1[0]=w5;
  arg1[1]=w6;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w0;
  res1[1]=w1;
  if (casadi_f2(arg1, res1, iw, w, 0)) return 1;
  /* #7: {@5, @6} = tangent_steps_zhai_2(@0, @1, @2, @3, @4) */
  arg1[0]=w0;
  arg1[1]=w1;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w5;
  res1[1]=w6;
  if (casadi_f14(arg1, res1, iw, w, 0)) return 1;
  /* #8: output[0][0] = @5 */
  casadi_copy(w5, 31, res[0]);
  /* #9: output[1][0] = @6 */
  casadi_copy(w6, 120, res[1]);
  return 0;
}

/* tangent_steps_zhai_10:(carry[31],tangent[30x4],dt,parameters[65],dparameters[65x4])->(carry_next[31],tangent_next[30x4]) */
static int casadi_f13(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *w0=w+2670, *w1=w+2701, w2, *w5=w+2821, *w6=w+2852;
  const casadi_real **arg1=arg+5, *wr0, *wr1, *wr3, *wr4;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  wr1 = arg[1] ? arg[1] : casadi_zeros;
  /* #2: @2 = input[2][0] */
  w2 = arg[2] ? arg[2][0] : 0;
  /* #3: @3 = input[3][0] */
  wr3 = arg[3] ? arg[3] : casadi_zeros;
  /* #4: @4 = input[4][0] */
  wr4 = arg[4] ? arg[4] : casadi_zeros;
  /* #5: {@5, @6} = tangent_step_zhai(@0, @1, @2, @3, @4) */
  arg1[0]=wr0;
  arg1[1]=wr1;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w5;
  res1[1]=w6;
  if (casadi_f2(arg1, res1, iw, w, 0)) return 1;
  /* #6: {@0, @1} = tangent_step_zhai(@5, @6, @2, @3, @4) */
  arg1[0]=w5;
  arg1[1]=w6;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w0;
  res1[1]=w1;
  if (casadi_f2(arg1, res1, iw, w, 0)) return 1;
  /* #7: {@5, @6} = tangent_steps_zhai_2(@0, @1, @2, @3, @4) */
  arg1[0]=w0;
  arg1[1]=w1;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w5;
  res1[1]=w6;
  if (casadi_f14(arg1, res1, iw, w, 0)) return 1;
  /* #8: {@0, @1} = tangent_steps_zhai_4(@5, @6, @2, @3, @4) */
  arg1[0]=w5;
  arg1[1]=w6;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w0;
  res1[1]=w1;
  if (casadi_f15(arg1, res1, iw, w, 0)) return 1;
  /* #9: {@5, @6} = tangent_steps_zhai_2(@0, @1, @2, @3, @4) */
  arg1[0]=w0;
  arg1[1]=w1;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w5;
  res1[1]=w6;
  if (casadi_f14(arg1, res1, iw, w, 0)) return 1;
  /* #10: output[0][0] = @5 */
  casadi_copy(w5, 31, res[0]);
  /* #11: output[1][0] = @6 */
  casadi_copy(w6, 120, res[1]);
  return 0;
}

/* tangent_sample_zhai_10:(carry[31],tangent[30x4],dt,parameters[65],dparameters[65x4])->(carry_next[31],tangent_next[30x4],row[135],row_tangent[134x4]) */
static int casadi_f16(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i, j;
  casadi_real **res1=res+4, *rr, w02, *w05=w+3298, *w06=w+3329, w07, *w08=w+3449, *w09=w+3459, *w10=w+3469, *w11=w+3509, *w12=w+3549, *w13=w+3663;
  casadi_real *w14=w+4119, *w15=w+4159, *w16=w+4615, *w17=w+5151;
  const casadi_real **arg1=arg+5, *cs, *ct, *wr00, *wr01, *wr03, *wr04;
  /* #0: @0 = input[0][0] */
  wr00 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  wr01 = arg[1] ? arg[1] : casadi_zeros;
  /* #2: @2 = input[2][0] */
  w02 = arg[2] ? arg[2][0] : 0;
  /* #3: @3 = input[3][0] */
  wr03 = arg[3] ? arg[3] : casadi_zeros;
  /* #4: @4 = input[4][0] */
  wr04 = arg[4] ? arg[4] : casadi_zeros;
  /* #5: {@5, @6} = tangent_steps_zhai_10(@0, @1, @2, @3, @4) */
  arg1[0]=wr00;
  arg1[1]=wr01;
  arg1[2]=(&w02);
  arg1[3]=wr03;
  arg1[4]=wr04;
  res1[0]=w05;
  res1[1]=w06;
  if (casadi_f13(arg1, res1, iw, w, 0)) return 1;
  /* #6: output[0][0] = @5 */
  casadi_copy(w05, 31, res[0]);
  /* #7: output[1][0] = @6 */
  casadi_copy(w06, 120, res[1]);
  /* #8: @7 = @5[30] */
  for (rr=(&w07), cs=w05+30; cs!=w05+31; cs+=1) *rr++ = *cs;
  /* #9: @7 = (@7*@2) */
  w07 *= w02;
  /* #10: output[2][0] = @7 */
  if (res[2]) res[2][0] = w07;
  /* #11: @8 = @5[:10] */
  for (rr=w08, cs=w05+0; cs!=w05+10; cs+=1) *rr++ = *cs;
  /* #12: output[2][1] = @8 */
  if (res[2]) casadi_copy(w08, 10, res[2]+1);
  /* #13: @9 = @5[10:20] */
  for (rr=w09, cs=w05+10; cs!=w05+20; cs+=1) *rr++ = *cs;
  /* #14: output[2][2] = @9 */
  if (res[2]) casadi_copy(w09, 10, res[2]+11);
  /* #15: @10 = @6[:120:30;:10] */
  for (rr=w10, cs=w06+0; cs!=w06+120; cs+=30) for (ct=cs+0; ct!=cs+10; ct+=1) *rr++ = *ct;
  /* #16: @11 = @6[:120:30;10:20] */
  for (rr=w11, cs=w06+0; cs!=w06+120; cs+=30) for (ct=cs+10; ct!=cs+20; ct+=1) *rr++ = *ct;
  /* #17: {@12, @13} = outputs_tangent(@8, @9, @7, @3, @10, @11, @4) */
  arg1[0]=w08;
  arg1[1]=w09;
  arg1[2]=(&w07);
  arg1[3]=wr03;
  arg1[4]=w10;
  arg1[5]=w11;
  arg1[6]=wr04;
  res1[0]=w12;
  res1[1]=w13;
  if (casadi_f1(arg1, res1, iw, w, 0)) return 1;
  /* #18: output[2][3] = @12 */
  if (res[2]) casadi_copy(w12, 114, res[2]+21);
  /* #19: @14 = @10' */
  for (i=0, rr=w14, cs=w10; i<4; ++i) for (j=0; j<10; ++j) rr[i+j*4] = *cs++;
  /* #20: @10 = @11' */
  for (i=0, rr=w10, cs=w11; i<4; ++i) for (j=0; j<10; ++j) rr[i+j*4] = *cs++;
  /* #21: @15 = @13' */
  for (i=0, rr=w15, cs=w13; i<4; ++i) for (j=0; j<114; ++j) rr[i+j*4] = *cs++;
  /* #22: @16 = horzcat(@14, @10, @15) */
  rr=w16;
  for (i=0, cs=w14; i<40; ++i) *rr++ = *cs++;
  for (i=0, cs=w10; i<40; ++i) *rr++ = *cs++;
  for (i=0, cs=w15; i<456; ++i) *rr++ = *cs++;
  /* #23: @17 = @16' */
  for (i=0, rr=w17, cs=w16; i<134; ++i) for (j=0; j<4; ++j) rr[i+j*134] = *cs++;
  /* #24: output[3][0] = @17 */
  casadi_copy(w17, 536, res[3]);
  return 0;
}

/* tangent_chunk_zhai_10:(carry[31],tangent[30x4],dt,parameters[65],dparameters[65x4])->(carry_end[31],tangent_end[30x4],samples[135x50],sample_tangents[134x200]) */
static int casadi_f12(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i, j;
  casadi_real **res1=res+4, *rr, *w000=w+6165, *w001=w+6196, w002, *w005=w+6316, *w006=w+6347, *w007=w+6467, *w008=w+6602, *w009=w+7138, *w010=w+7169, *w011=w+7289;
  casadi_real *w012=w+7424, *w013=w+7960, *w014=w+8095, *w015=w+8631, *w016=w+8766, *w017=w+9302, *w018=w+9437, *w019=w+9973, *w020=w+10108, *w021=w+10644, *w022=w+10779, *w023=w+11315;
  casadi_real *w024=w+11450, *w025=w+11986, *w026=w+12121, *w027=w+12657, *w028=w+12792, *w029=w+13328, *w030=w+13463, *w031=w+13999, *w032=w+14134, *w033=w+14670, *w034=w+14805, *w035=w+15341;
  casadi_real *w036=w+15476, *w037=w+16012, *w038=w+16147, *w039=w+16683, *w040=w+16818, *w041=w+17354, *w042=w+17489, *w043=w+18025, *w044=w+18160, *w045=w+18696, *w046=w+18831, *w047=w+19367;
  casadi_real *w048=w+19502, *w049=w+20038, *w050=w+20173, *w051=w+20709, *w052=w+20844, *w053=w+21380, *w054=w+21515, *w055=w+22051, *w056=w+22186, *w057=w+22722, *w058=w+22857, *w059=w+23393;
  casadi_real *w060=w+23528, *w061=w+24064, *w062=w+24199, *w063=w+24735, *w064=w+24870, *w065=w+25406, *w066=w+25541, *w067=w+26077, *w068=w+26212, *w069=w+26748, *w070=w+26883, *w071=w+27419;
  casadi_real *w072=w+27554, *w073=w+28090, *w074=w+28225, *w075=w+28761, *w076=w+28896, *w077=w+29432, *w078=w+29567, *w079=w+30103, *w080=w+30238, *w081=w+30774, *w082=w+30909, *w083=w+31445;
  casadi_real *w084=w+31580, *w085=w+32116, *w086=w+32251, *w087=w+32787, *w088=w+32922, *w089=w+33458, *w090=w+33593, *w091=w+34129, *w092=w+34264, *w093=w+34800, *w094=w+34935, *w095=w+35471;
  casadi_real *w096=w+35606, *w097=w+36142, *w098=w+36277, *w099=w+36813, *w100=w+36948, *w101=w+37484, *w102=w+37619, *w103=w+38155, *w104=w+38290, *w105=w+38826, *w106=w+38961, w107;
  casadi_real *w108=w+39497, *w109=w+39507, *w110=w+39517, *w111=w+39557, *w112=w+39597, *w113=w+39711, *w114=w+40167, *w115=w+40207, *w116=w+40663, *w117=w+41199;
  const casadi_real **arg1=arg+5, *cs, *ct, *wr000, *wr001, *wr003, *wr004;
  /* #0: @0 = input[0][0] */
  wr000 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  wr001 = arg[1] ? arg[1] : casadi_zeros;
  /* #2: @2 = input[2][0] */
  w002 = arg[2] ? arg[2][0] : 0;
  /* #3: @3 = input[3][0] */
  wr003 = arg[3] ? arg[3] : casadi_zeros;
  /* #4: @4 = input[4][0] */
  wr004 = arg[4] ? arg[4] : casadi_zeros;
  /* #5: {@5, @6} = tangent_steps_zhai_10(@0, @1, @2, @3, @4) */
  arg1[0]=wr000;
  arg1[1]=wr001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w005;
  res1[1]=w006;
  if (casadi_f13(arg1, res1, iw, w, 0)) return 1;
  /* #6: {@0, @1, @7, @8} = tangent_sample_zhai_10(@5, @6, @2, @3, @4) */
  arg1[0]=w005;
  arg1[1]=w006;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w007;
  res1[3]=w008;
  if (casadi_f16(arg1, res1, iw, w, 0)) return 1;
  /* #7: {@9, @10, @11, @12} = tangent_sample_zhai_10(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w011;
  res1[3]=w012;
  if (casadi_f16(arg1, res1, iw, w, 0)) return 1;
  /* #8: {@0, @1, @13, @14} = tangent_sample_zhai_10(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w013;
  res1[3]=w014;
  if (casadi_f16(arg1, res1, iw, w, 0)) return 1;
  /* #9: {@9, @10, @15, @16} = tangent_sample_zhai_10(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w015;
  res1[3]=w016;
  if (casadi_f16(arg1, res1, iw, w, 0)) return 1;
  /* #10: {@0, @1, @17, @18} = tangent_sample_zhai_10(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w017;
  res1[3]=w018;
  if (casadi_f16(arg1, res1, iw, w, 0)) return 1;
  /* #11: {@9, @10, @19, @20} = tangent_sample_zhai_10(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w019;
  res1[3]=w020;
  if (casadi_f16(arg1, res1, iw, w, 0)) return 1;
  /* #12: {@0, @1, @21, @22} = tangent_sample_zhai_10(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w021;
  res1[3]=w022;
  if (casadi_f16(arg1, res1, iw, w, 0)) return 1;
  /* #13: {@9, @10, @23, @24} = tangent_sample_zhai_10(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w023;
  res1[3]=w024;
  if (casadi_f16(arg1, res1, iw, w, 0)) return 1;
  /* #14: {@0, @1, @25, @26} = tangent_sample_zhai_10(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w025;
  res1[3]=w026;
  if (casadi_f16(arg1, res1, iw, w, 0)) return 1;
  /* #15: {@9, @10, @27, @28} = tangent_sample_zhai_10(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w027;
  res1[3]=w028;
  if (casadi_f16(arg1, res1, iw, w, 0)) return 1;
  /* #16: {@0, @1, @29, @30} = tangent_sample_zhai_10(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w029;
  res1[3]=w030;
  if (casadi_f16(arg1, res1, iw, w, 0)) return 1;
  /* #17: {@9, @10, @31, @32} = tangent_sample_zhai_10(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w031;
  res1[3]=w032;
  if (casadi_f16(arg1, res1, iw, w, 0)) return 1;
  /* #18: {@0, @1, @33, @34} = tangent_sample_zhai_10(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w033;
  res1[3]=w034;
  if (casadi_f16(arg1, res1, iw, w, 0)) return 1;
  /* #19: {@9, @10, @35, @36} = tangent_sample_zhai_10(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w035;
  res1[3]=w036;
  if (casadi_f16(arg1, res1, iw, w, 0)) return 1;
  /* #20: {@0, @1, @37, @38} = tangent_sample_zhai_10(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w037;
  res1[3]=w038;
  if (casadi_f16(arg1, res1, iw, w, 0)) return 1;
  /* #21: {@9, @10, @39, @40} = tangent_sample_zhai_10(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w039;
  res1[3]=w040;
  if (casadi_f16(arg1, res1, iw, w, 0)) return 1;
  /* #22: {@0, @1, @41, @42} = tangent_sample_zhai_10(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w041;
  res1[3]=w042;
  if (casadi_f16(arg1, res1, iw, w, 0)) return 1;
  /* #23: {@9, @10, @43, @44} = tangent_sample_zhai_10(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w043;
  res1[3]=w044;
  if (casadi_f16(arg1, res1, iw, w, 0)) return 1;
  /* #24: {@0, @1, @45, @46} = tangent_sample_zhai_10(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w045;
  res1[3]=w046;
  if (casadi_f16(arg1, res1, iw, w, 0)) return 1;
  /* #25: {@9, @10, @47, @48} = tangent_sample_zhai_10(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w047;
  res1[3]=w048;
  if (casadi_f16(arg1, res1, iw, w, 0)) return 1;
  /* #26: {@0, @1, @49, @50} = tangent_sample_zhai_10(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w049;
  res1[3]=w050;
  if (casadi_f16(arg1, res1, iw, w, 0)) return 1;
  /* #27: {@9, @10, @51, @52} = tangent_sample_zhai_10(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w051;
  res1[3]=w052;
  if (casadi_f16(arg1, res1, iw, w, 0)) return 1;
  /* #28: {@0, @1, @53, @54} = tangent_sample_zhai_10(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w053;
  res1[3]=w054;
  if (casadi_f16(arg1, res1, iw, w, 0)) return 1;
  /* #29: {@9, @10, @55, @56} = tangent_sample_zhai_10(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w055;
  res1[3]=w056;
  if (casadi_f16(arg1, res1, iw, w, 0)) return 1;
  /* #30: {@0, @1, @57, @58} = tangent_sample_zhai_10(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w057;
  res1[3]=w058;
  if (casadi_f16(arg1, res1, iw, w, 0)) return 1;
  /* #31: {@9, @10, @59, @60} = tangent_sample_zhai_10(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w059;
  res1[3]=w060;
  if (casadi_f16(arg1, res1, iw, w, 0)) return 1;
  /* #32: {@0, @1, @61, @62} = tangent_sample_zhai_10(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w061;
  res1[3]=w062;
  if (casadi_f16(arg1, res1, iw, w, 0)) return 1;
  /* #33: {@9, @10, @63, @64} = tangent_sample_zhai_10(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w063;
  res1[3]=w064;
  if (casadi_f16(arg1, res1, iw, w, 0)) return 1;
  /* #34: {@0, @1, @65, @66} = tangent_sample_zhai_10(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w065;
  res1[3]=w066;
  if (casadi_f16(arg1, res1, iw, w, 0)) return 1;
  /* #35: {@9, @10, @67, @68} = tangent_sample_zhai_10(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w067;
  res1[3]=w068;
  if (casadi_f16(arg1, res1, iw, w, 0)) return 1;
  /* #36: {@0, @1, @69, @70} = tangent_sample_zhai_10(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w069;
  res1[3]=w070;
  if (casadi_f16(arg1, res1, iw, w, 0)) return 1;
  /* #37: {@9, @10, @71, @72} = tangent_sample_zhai_10(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w071;
  res1[3]=w072;
  if (casadi_f16(arg1, res1, iw, w, 0)) return 1;
  /* #38: {@0, @1, @73, @74} = tangent_sample_zhai_10(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w073;
  res1[3]=w074;
  if (casadi_f16(arg1, res1, iw, w, 0)) return 1;
  /* #39: {@9, @10, @75, @76} = tangent_sample_zhai_10(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w075;
  res1[3]=w076;
  if (casadi_f16(arg1, res1, iw, w, 0)) return 1;
  /* #40: {@0, @1, @77, @78} = tangent_sample_zhai_10(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w077;
  res1[3]=w078;
  if (casadi_f16(arg1, res1, iw, w, 0)) return 1;
  /* #41: {@9, @10, @79, @80} = tangent_sample_zhai_10(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w079;
  res1[3]=w080;
  if (casadi_f16(arg1, res1, iw, w, 0)) return 1;
  /* #42: {@0, @1, @81, @82} = tangent_sample_zhai_10(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w081;
  res1[3]=w082;
  if (casadi_f16(arg1, res1, iw, w, 0)) return 1;
  /* #43: {@9, @10, @83, @84} = tangent_sample_zhai_10(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w083;
  res1[3]=w084;
  if (casadi_f16(arg1, res1, iw, w, 0)) return 1;
  /* #44: {@0, @1, @85, @86} = tangent_sample_zhai_10(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w085;
  res1[3]=w086;
  if (casadi_f16(arg1, res1, iw, w, 0)) return 1;
  /* #45: {@9, @10, @87, @88} = tangent_sample_zhai_10(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w087;
  res1[3]=w088;
  if (casadi_f16(arg1, res1, iw, w, 0)) return 1;
  /* #46: {@0, @1, @89, @90} = tangent_sample_zhai_10(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w089;
  res1[3]=w090;
  if (casadi_f16(arg1, res1, iw, w, 0)) return 1;
  /* #47: {@9, @10, @91, @92} = tangent_sample_zhai_10(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w091;
  res1[3]=w092;
  if (casadi_f16(arg1, res1, iw, w, 0)) return 1;
  /* #48: {@0, @1, @93, @94} = tangent_sample_zhai_10(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w093;
  res1[3]=w094;
  if (casadi_f16(arg1, res1, iw, w, 0)) return 1;
  /* #49: {@9, @10, @95, @96} = tangent_sample_zhai_10(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w095;
  res1[3]=w096;
  if (casadi_f16(arg1, res1, iw, w, 0)) return 1;
  /* #50: {@0, @1, @97, @98} = tangent_sample_zhai_10(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w097;
  res1[3]=w098;
  if (casadi_f16(arg1, res1, iw, w, 0)) return 1;
  /* #51: {@9, @10, @99, @100} = tangent_sample_zhai_10(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w099;
  res1[3]=w100;
  if (casadi_f16(arg1, res1, iw, w, 0)) return 1;
  /* #52: {@0, @1, @101, @102} = tangent_sample_zhai_10(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w101;
  res1[3]=w102;
  if (casadi_f16(arg1, res1, iw, w, 0)) return 1;
  /* #53: {@9, @10, @103, @104} = tangent_sample_zhai_10(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w103;
  res1[3]=w104;
  if (casadi_f16(arg1, res1, iw, w, 0)) return 1;
  /* #54: {@0, @1, @105, @106} = tangent_sample_zhai_10(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w105;
  res1[3]=w106;
  if (casadi_f16(arg1, res1, iw, w, 0)) return 1;
  /* #55: output[0][0] = @0 */
  casadi_copy(w000, 31, res[0]);
  /* #56: output[1][0] = @1 */
  casadi_copy(w001, 120, res[1]);
  /* #57: @107 = @5[30] */
  for (rr=(&w107), cs=w005+30; cs!=w005+31; cs+=1) *rr++ = *cs;
  /* #58: @107 = (@107*@2) */
  w107 *= w002;
  /* #59: output[2][0] = @107 */
  if (res[2]) res[2][0] = w107;
  /* #60: @108 = @5[:10] */
  for (rr=w108, cs=w005+0; cs!=w005+10; cs+=1) *rr++ = *cs;
  /* #61: output[2][1] = @108 */
  if (res[2]) casadi_copy(w108, 10, res[2]+1);
  /* #62: @109 = @5[10:20] */
  for (rr=w109, cs=w005+10; cs!=w005+20; cs+=1) *rr++ = *cs;
  /* #63: output[2][2] = @109 */
  if (res[2]) casadi_copy(w109, 10, res[2]+11);
  /* #64: @110 = @6[:120:30;:10] */
  for (rr=w110, cs=w006+0; cs!=w006+120; cs+=30) for (ct=cs+0; ct!=cs+10; ct+=1) *rr++ = *ct;
  /* #65: @111 = @6[:120:30;10:20] */
  for (rr=w111, cs=w006+0; cs!=w006+120; cs+=30) for (ct=cs+10; ct!=cs+20; ct+=1) *rr++ = *ct;
  /* #66: {@112, @113} = outputs_tangent(@108, @109, @107, @3, @110, @111, @4) */
  arg1[0]=w108;
  arg1[1]=w109;
  arg1[2]=(&w107);
  arg1[3]=wr003;
  arg1[4]=w110;
  arg1[5]=w111;
  arg1[6]=wr004;
  res1[0]=w112;
  res1[1]=w113;
  if (casadi_f1(arg1, res1, iw, w, 0)) return 1;
  /* #67: output[2][3] = @112 */
  if (res[2]) casadi_copy(w112, 114, res[2]+21);
  /* #68: output[2][4] = @7 */
  if (res[2]) casadi_copy(w007, 135, res[2]+135);
  /* #69: output[2][5] = @11 */
  if (res[2]) casadi_copy(w011, 135, res[2]+270);
  /* #70: output[2][6] = @13 */
  if (res[2]) casadi_copy(w013, 135, res[2]+405);
  /* #71: output[2][7] = @15 */
  if (res[2]) casadi_copy(w015, 135, res[2]+540);
  /* #72: output[2][8] = @17 */
  if (res[2]) casadi_copy(w017, 135, res[2]+675);
  /* #73: output[2][9] = @19 */
  if (res[2]) casadi_copy(w019, 135, res[2]+810);
  /* #74: output[2][10] = @21 */
  if (res[2]) casadi_copy(w021, 135, res[2]+945);
  /* #75: output[2][11] = @23 */
  if (res[2]) casadi_copy(w023, 135, res[2]+1080);
  /* #76: output[2][12] = @25 */
  if (res[2]) casadi_copy(w025, 135, res[2]+1215);
  /* #77: output[2][13] = @27 */
  if (res[2]) casadi_copy(w027, 135, res[2]+1350);
  /* #78: output[2][14] = @29 */
  if (res[2]) casadi_copy(w029, 135, res[2]+1485);
  /* #79: output[2][15] = @31 */
  if (res[2]) casadi_copy(w031, 135, res[2]+1620);
  /* #80: output[2][16] = @33 */
  if (res[2]) casadi_copy(w033, 135, res[2]+1755);
  /* #81: output[2][17] = @35 */
  if (res[2]) casadi_copy(w035, 135, res[2]+1890);
  /* #82: output[2][18] = @37 */
  if (res[2]) casadi_copy(w037, 135, res[2]+2025);
  /* #83: output[2][19] = @39 */
  if (res[2]) casadi_copy(w039, 135, res[2]+2160);
  /* #84: output[2][20] = @41 */
  if (res[2]) casadi_copy(w041, 135, res[2]+2295);
  /* #85: output[2][21] = @43 */
  if (res[2]) casadi_copy(w043, 135, res[2]+2430);
  /* #86: output[2][22] = @45 */
  if (res[2]) casadi_copy(w045, 135, res[2]+2565);
  /* #87: output[2][23] = @47 */
  if (res[2]) casadi_copy(w047, 135, res[2]+2700);
  /* #88: output[2][24] = @49 */
  if (res[2]) casadi_copy(w049, 135, res[2]+2835);
  /* #89: output[2][25] = @51 */
  if (res[2]) casadi_copy(w051, 135, res[2]+2970);
  /* #90: output[2][26] = @53 */
  if (res[2]) casadi_copy(w053, 135, res[2]+3105);
  /* #91: output[2][27] = @55 */
  if (res[2]) casadi_copy(w055, 135, res[2]+3240);
  /* #92: output[2][28] = @57 */
  if (res[2]) casadi_copy(w057, 135, res[2]+3375);
  /* #93: output[2][29] = @59 */
  if (res[2]) casadi_copy(w059, 135, res[2]+3510);
  /* #94: output[2][30] = @61 */
  if (res[2]) casadi_copy(w061, 135, res[2]+3645);
  /* #95: output[2][31] = @63 */
  if (res[2]) casadi_copy(w063, 135, res[2]+3780);
  /* #96: output[2][32] = @65 */
  if (res[2]) casadi_copy(w065, 135, res[2]+3915);
  /* #97: output[2][33] = @67 */
  if (res[2]) casadi_copy(w067, 135, res[2]+4050);
  /* #98: output[2][34] = @69 */
  if (res[2]) casadi_copy(w069, 135, res[2]+4185);
  /* #99: output[2][35] = @71 */
  if (res[2]) casadi_copy(w071, 135, res[2]+4320);
  /* #100: output[2][36] = @73 */
  if (res[2]) casadi_copy(w073, 135, res[2]+4455);
  /* #101: output[2][37] = @75 */
  if (res[2]) casadi_copy(w075, 135, res[2]+4590);
  /* #102: output[2][38] = @77 */
  if (res[2]) casadi_copy(w077, 135, res[2]+4725);
  /* #103: output[2][39] = @79 */
  if (res[2]) casadi_copy(w079, 135, res[2]+4860);
  /* #104: output[2][40] = @81 */
  if (res[2]) casadi_copy(w081, 135, res[2]+4995);
  /* #105: output[2][41] = @83 */
  if (res[2]) casadi_copy(w083, 135, res[2]+5130);
  /* #106: output[2][42] = @85 */
  if (res[2]) casadi_copy(w085, 135, res[2]+5265);
  /* #107: output[2][43] = @87 */
  if (res[2]) casadi_copy(w087, 135, res[2]+5400);
  /* #108: output[2][44] = @89 */
  if (res[2]) casadi_copy(w089, 135, res[2]+5535);
  /* #109: output[2][45] = @91 */
  if (res[2]) casadi_copy(w091, 135, res[2]+5670);
  /* #110: output[2][46] = @93 */
  if (res[2]) casadi_copy(w093, 135, res[2]+5805);
  /* #111: output[2][47] = @95 */
  if (res[2]) casadi_copy(w095, 135, res[2]+5940);
  /* #112: output[2][48] = @97 */
  if (res[2]) casadi_copy(w097, 135, res[2]+6075);
  /* #113: output[2][49] = @99 */
  if (res[2]) casadi_copy(w099, 135, res[2]+6210);
  /* #114: output[2][50] = @101 */
  if (res[2]) casadi_copy(w101, 135, res[2]+6345);
  /* #115: output[2][51] = @103 */
  if (res[2]) casadi_copy(w103, 135, res[2]+6480);
  /* #116: output[2][52] = @105 */
  if (res[2]) casadi_copy(w105, 135, res[2]+6615);
  /* #117: @114 = @110' */
  for (i=0, rr=w114, cs=w110; i<4; ++i) for (j=0; j<10; ++j) rr[i+j*4] = *cs++;
  /* #118: @110 = @111' */
  for (i=0, rr=w110, cs=w111; i<4; ++i) for (j=0; j<10; ++j) rr[i+j*4] = *cs++;
  /* #119: @115 = @113' */
  for (i=0, rr=w115, cs=w113; i<4; ++i) for (j=0; j<114; ++j) rr[i+j*4] = *cs++;
  /* #120: @116 = horzcat(@114, @110, @115) */
  rr=w116;
  for (i=0, cs=w114; i<40; ++i) *rr++ = *cs++;
  for (i=0, cs=w110; i<40; ++i) *rr++ = *cs++;
  for (i=0, cs=w115; i<456; ++i) *rr++ = *cs++;
  /* #121: @117 = @116' */
  for (i=0, rr=w117, cs=w116; i<134; ++i) for (j=0; j<4; ++j) rr[i+j*134] = *cs++;
  /* #122: output[3][0] = @117 */
  casadi_copy(w117, 536, res[3]);
  /* #123: output[3][1] = @8 */
  if (res[3]) casadi_copy(w008, 536, res[3]+536);
  /* #124: output[3][2] = @12 */
  if (res[3]) casadi_copy(w012, 536, res[3]+1072);
  /* #125: output[3][3] = @14 */
  if (res[3]) casadi_copy(w014, 536, res[3]+1608);
  /* #126: output[3][4] = @16 */
  if (res[3]) casadi_copy(w016, 536, res[3]+2144);
  /* #127: output[3][5] = @18 */
  if (res[3]) casadi_copy(w018, 536, res[3]+2680);
  /* #128: output[3][6] = @20 */
  if (res[3]) casadi_copy(w020, 536, res[3]+3216);
  /* #129: output[3][7] = @22 */
  if (res[3]) casadi_copy(w022, 536, res[3]+3752);
  /* #130: output[3][8] = @24 */
  if (res[3]) casadi_copy(w024, 536, res[3]+4288);
  /* #131: output[3][9] = @26 */
  if (res[3]) casadi_copy(w026, 536, res[3]+4824);
  /* #132: output[3][10] = @28 */
  if (res[3]) casadi_copy(w028, 536, res[3]+5360);
  /* #133: output[3][11] = @30 */
  if (res[3]) casadi_copy(w030, 536, res[3]+5896);
  /* #134: output[3][12] = @32 */
  if (res[3]) casadi_copy(w032, 536, res[3]+6432);
  /* #135: output[3][13] = @34 */
  if (res[3]) casadi_copy(w034, 536, res[3]+6968);
  /* #136: output[3][14] = @36 */
  if (res[3]) casadi_copy(w036, 536, res[3]+7504);
  /* #137: output[3][15] = @38 */
  if (res[3]) casadi_copy(w038, 536, res[3]+8040);
  /* #138: output[3][16] = @40 */
  if (res[3]) casadi_copy(w040, 536, res[3]+8576);
  /* #139: output[3][17] = @42 */
  if (res[3]) casadi_copy(w042, 536, res[3]+9112);
  /* #140: output[3][18] = @44 */
  if (res[3]) casadi_copy(w044, 536, res[3]+9648);
  /* #141: output[3][19] = @46 */
  if (res[3]) casadi_copy(w046, 536, res[3]+10184);
  /* #142: output[3][20] = @48 */
  if (res[3]) casadi_copy(w048, 536, res[3]+10720);
  /* #143: output[3][21] = @50 */
  if (res[3]) casadi_copy(w050, 536, res[3]+11256);
  /* #144: output[3][22] = @52 */
  if (res[3]) casadi_copy(w052, 536, res[3]+11792);
  /* #145: output[3][23] = @54 */
  if (res[3]) casadi_copy(w054, 536, res[3]+12328);
  /* #146: output[3][24] = @56 */
  if (res[3]) casadi_copy(w056, 536, res[3]+12864);
  /* #147: output[3][25] = @58 */
  if (res[3]) casadi_copy(w058, 536, res[3]+13400);
  /* #148: output[3][26] = @60 */
  if (res[3]) casadi_copy(w060, 536, res[3]+13936);
  /* #149: output[3][27] = @62 */
  if (res[3]) casadi_copy(w062, 536, res[3]+14472);
  /* #150: output[3][28] = @64 */
  if (res[3]) casadi_copy(w064, 536, res[3]+15008);
  /* #151: output[3][29] = @66 */
  if (res[3]) casadi_copy(w066, 536, res[3]+15544);
  /* #152: output[3][30] = @68 */
  if (res[3]) casadi_copy(w068, 536, res[3]+16080);
  /* #153: output[3][31] = @70 */
  if (res[3]) casadi_copy(w070, 536, res[3]+16616);
  /* #154: output[3][32] = @72 */
  if (res[3]) casadi_copy(w072, 536, res[3]+17152);
  /* #155: output[3][33] = @74 */
  if (res[3]) casadi_copy(w074, 536, res[3]+17688);
  /* #156: output[3][34] = @76 */
  if (res[3]) casadi_copy(w076, 536, res[3]+18224);
  /* #157: output[3][35] = @78 */
  if (res[3]) casadi_copy(w078, 536, res[3]+18760);
  /* #158: output[3][36] = @80 */
  if (res[3]) casadi_copy(w080, 536, res[3]+19296);
  /* #159: output[3][37] = @82 */
  if (res[3]) casadi_copy(w082, 536, res[3]+19832);
  /* #160: output[3][38] = @84 */
  if (res[3]) casadi_copy(w084, 536, res[3]+20368);
  /* #161: output[3][39] = @86 */
  if (res[3]) casadi_copy(w086, 536, res[3]+20904);
  /* #162: output[3][40] = @88 */
  if (res[3]) casadi_copy(w088, 536, res[3]+21440);
  /* #163: output[3][41] = @90 */
  if (res[3]) casadi_copy(w090, 536, res[3]+21976);
  /* #164: output[3][42] = @92 */
  if (res[3]) casadi_copy(w092, 536, res[3]+22512);
  /* #165: output[3][43] = @94 */
  if (res[3]) casadi_copy(w094, 536, res[3]+23048);
  /* #166: output[3][44] = @96 */
  if (res[3]) casadi_copy(w096, 536, res[3]+23584);
  /* #167: output[3][45] = @98 */
  if (res[3]) casadi_copy(w098, 536, res[3]+24120);
  /* #168: output[3][46] = @100 */
  if (res[3]) casadi_copy(w100, 536, res[3]+24656);
  /* #169: output[3][47] = @102 */
  if (res[3]) casadi_copy(w102, 536, res[3]+25192);
  /* #170: output[3][48] = @104 */
  if (res[3]) casadi_copy(w104, 536, res[3]+25728);
  /* #171: output[3][49] = @106 */
  if (res[3]) casadi_copy(w106, 536, res[3]+26264);
  return 0;
}

CASADI_SYMBOL_EXPORT int tangent_chunk_zhai_10(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f12(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int tangent_chunk_zhai_10_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void tangent_chunk_zhai_10_release(int mem) {
}

CASADI_SYMBOL_EXPORT void tangent_chunk_zhai_10_incref(void) {
}

CASADI_SYMBOL_EXPORT void tangent_chunk_zhai_10_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int tangent_chunk_zhai_10_n_in(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_int tangent_chunk_zhai_10_n_out(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_real tangent_chunk_zhai_10_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* tangent_chunk_zhai_10_name_in(casadi_int i) {
  switch (i) {
    case 0: return "carry";
    case 1: return "tangent";
    case 2: return "dt";
    case 3: return "parameters";
    case 4: return "dparameters";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* tangent_chunk_zhai_10_name_out(casadi_int i) {
  switch (i) {
    case 0: return "carry_end";
    case 1: return "tangent_end";
    case 2: return "samples";
    case 3: return "sample_tangents";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* tangent_chunk_zhai_10_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s7;
    case 1: return casadi_s8;
    case 2: return casadi_s1;
    case 3: return casadi_s2;
    case 4: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* tangent_chunk_zhai_10_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s7;
    case 1: return casadi_s8;
    case 2: return casadi_s9;
    case 3: return casadi_s10;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int tangent_chunk_zhai_10_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 37;
  if (sz_res) *sz_res = 18;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 41735;
  return 0;
}

CASADI_SYMBOL_EXPORT int tangent_chunk_zhai_10_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 37*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 18*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 41735*sizeof(casadi_real);
  return 0;
}

/* tangent_steps_zhai_2:(carry[31],tangent[30x4],dt,parameters[65],dparameters[65x4])->(carry_next[31],tangent_next[30x4]) */
static int casadi_f19(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *w0=w+1414, *w1=w+1445, w2, *w5=w+1565, *w6=w+1596;
  const casadi_real **arg1=arg+5, *wr0, *wr1, *wr3, *wr4;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  wr1 = arg[1] ? arg[1] : casadi_zeros;
  /* #2: @2 = input[2][0] */
  w2 = arg[2] ? arg[2][0] : 0;
  /* #3: @3 = input[3][0] */
  wr3 = arg[3] ? arg[3] : casadi_zeros;
  /* #4: @4 = input[4][0] */
  wr4 = arg[4] ? arg[4] : casadi_zeros;
  /* #5: {@5, @6} = tangent_step_zhai(@0, @1, @2, @3, @4) */
  arg1[0]=wr0;
  arg1[1]=wr1;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w5;
  res1[1]=w6;
  if (casadi_f2(arg1, res1, iw, w, 0)) return 1;
  /* #6: {@0, @1} = tangent_step_zhai(@5, @6, @2, @3, @4) */
  arg1[0]=w5;
  arg1[1]=w6;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w0;
  res1[1]=w1;
  if (casadi_f2(arg1, res1, iw, w, 0)) return 1;
  /* #7: output[0][0] = @0 */
  casadi_copy(w0, 31, res[0]);
  /* #8: output[1][0] = @1 */
  casadi_copy(w1, 120, res[1]);
  return 0;
}

/* tangent_steps_zhai_4:(carry[31],tangent[30x4],dt,parameters[65],dparameters[65x4])->(carry_next[31],tangent_next[30x4]) */
static int casadi_f20(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *w0=w+2042, *w1=w+2073, w2, *w5=w+2193, *w6=w+2224;
  const casadi_real **arg1=arg+5, *wr0, *wr1, *wr3, *wr4;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  wr1 = arg[1] ? arg[1] : casadi_zeros;
  /* #2: @2 = input[2][0] */
  w2 = arg[2] ? arg[2][0] : 0;
  /* #3: @3 = input[3][0] */
  wr3 = arg[3] ? arg[3] : casadi_zeros;
  /* #4: @4 = input[4][0] */
  wr4 = arg[4] ? arg[4] : casadi_zeros;
  /* #5: {@5, @6} = tangent_step_zhai(@0, @1, @2, @3, @4) */
  arg1[0]=wr0;
  arg1[1]=wr1;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w5;
  res1[1]=w6;
  if (casadi_f2(arg1, res1, iw, w, 0)) return 1;
  /* #6: {@0, @1} = tangent_step_zhai(@5, @6, @2, @3, @4) */
  arg1[0]=w5;
  arg1[1]=w6;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w0;
  res1[1]=w1;
  if (casadi_f2(arg1, res1, iw, w, 0)) return 1;
  /* #7: {@5, @6} = tangent_steps_zhai_2(@0, @1, @2, @3, @4) */
  arg1[0]=w0;
  arg1[1]=w1;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w5;
  res1[1]=w6;
  if (casadi_f19(arg1, res1, iw, w, 0)) return 1;
  /* #8: output[0][0] = @5 */
  casadi_copy(w5, 31, res[0]);
  /* #9: output[1][0] = @6 */
  casadi_copy(w6, 120, res[1]);
  return 0;
}

/* tangent_steps_zhai_8:(carry[31],tangent[30x4],dt,parameters[65],dparameters[65x4])->(carry_next[31],tangent_next[30x4]) */
static int casadi_f21(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *w0=w+2670, *w1=w+2701, w2, *w5=w+2821, *w6=w+2852;
  const casadi_real **arg1=arg+5, *wr0, *wr1, *wr3, *wr4;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  wr1 = arg[1] ? arg[1] : casadi_zeros;
  /* #2: @2 = input[2][0] */
  w2 = arg[2] ? arg[2][0] : 0;
  /* #3: @3 = input[3][0] */
  wr3 = arg[3] ? arg[3] : casadi_zeros;
  /* #4: @4 = input[4][0] */
  wr4 = arg[4] ? arg[4] : casadi_zeros;
  /* #5: {@5, @6} = tangent_step_zhai(@0, @1, @2, @3, @4) */
  arg1[0]=wr0;
  arg1[1]=wr1;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w5;
  res1[1]=w6;
  if (casadi_f2(arg1, res1, iw, w, 0)) return 1;
  /* #6: {@0, @1} = tangent_step_zhai(@5, @6, @2, @3, @4) */
  arg1[0]=w5;
  arg1[1]=w6;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w0;
  res1[1]=w1;
  if (casadi_f2(arg1, res1, iw, w, 0)) return 1;
  /* #7: {@5, @6} = tangent_steps_zhai_2(@0, @1, @2, @3, @4) */
  arg1[0]=w0;
  arg1[1]=w1;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w5;
  res1[1]=w6;
  if (casadi_f19(arg1, res1, iw, w, 0)) return 1;
  /* #8: {@0, @1} = tangent_steps_zhai_4(@5, @6, @2, @3, @4) */
  arg1[0]=w5;
  arg1[1]=w6;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w0;
  res1[1]=w1;
  if (casadi_f20(arg1, res1, iw, w, 0)) return 1;
  /* #9: output[0][0] = @0 */
  casadi_copy(w0, 31, res[0]);
  /* #10: output[1][0] = @1 */
  casadi_copy(w1, 120, res[1]);
  return 0;
}

/* tangent_steps_zhai_20:(carry[31],tangent[30x4],dt,parameters[65],dparameters[65x4])->(carry_next[31],tangent_next[30x4]) */
static int casadi_f18(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *w0=w+3298, *w1=w+3329, w2, *w5=w+3449, *w6=w+3480;
  const casadi_real **arg1=arg+5, *wr0, *wr1, *wr3, *wr4;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  wr1 = arg[1] ? arg[1] : casadi_zeros;
  /* #2: @2 = input[2][0] */
  w2 = arg[2] ? arg[2][0] : 0;
  /* #3: @3 = input[3][0] */
  wr3 = arg[3] ? arg[3] : casadi_zeros;
  /* #4: @4 = input[4][0] */
  wr4 = arg[4] ? arg[4] : casadi_zeros;
  /* #5: {@5, @6} = tangent_step_zhai(@0, @1, @2, @3, @4) */
  arg1[0]=wr0;
  arg1[1]=wr1;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w5;
  res1[1]=w6;
  if (casadi_f2(arg1, res1, iw, w, 0)) return 1;
  /* #6: {@0, @1} = tangent_step_zhai(@5, @6, @2, @3, @4) */
  arg1[0]=w5;
  arg1[1]=w6;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w0;
  res1[1]=w1;
  if (casadi_f2(arg1, res1, iw, w, 0)) return 1;
  /* #7: {@5, @6} = tangent_steps_zhai_2(@0, @1, @2, @3, @4) */
  arg1[0]=w0;
  arg1[1]=w1;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w5;
  res1[1]=w6;
  if (casadi_f19(arg1, res1, iw, w, 0)) return 1;
  /* #8: {@0, @1} = tangent_steps_zhai_4(@5, @6, @2, @3, @4) */
  arg1[0]=w5;
  arg1[1]=w6;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w0;
  res1[1]=w1;
  if (casadi_f20(arg1, res1, iw, w, 0)) return 1;
  /* #9: {@5, @6} = tangent_steps_zhai_8(@0, @1, @2, @3, @4) */
  arg1[0]=w0;
  arg1[1]=w1;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w5;
  res1[1]=w6;
  if (casadi_f21(arg1, res1, iw, w, 0)) return 1;
  /* #10: {@0, @1} = tangent_steps_zhai_4(@5, @6, @2, @3, @4) */
  arg1[0]=w5;
  arg1[1]=w6;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w0;
  res1[1]=w1;
  if (casadi_f20(arg1, res1, iw, w, 0)) return 1;
  /* #11: output[0][0] = @0 */
  casadi_copy(w0, 31, res[0]);
  /* #12: output[1][0] = @1 */
  casadi_copy(w1, 120, res[1]);
  return 0;
}

/* tangent_sample_zhai_20:(carry[31],tangent[30x4],dt,parameters[65],dparameters[65x4])->(carry_next[31],tangent_next[30x4],row[135],row_tangent[134x4]) */
static int casadi_f22(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i, j;
  casadi_real **res1=res+4, *rr, w02, *w05=w+3926, *w06=w+3957, w07, *w08=w+4077, *w09=w+4087, *w10=w+4097, *w11=w+4137, *w12=w+4177, *w13=w+4291;
  casadi_real *w14=w+4747, *w15=w+4787, *w16=w+5243, *w17=w+5779;
  const casadi_real **arg1=arg+5, *cs, *ct, *wr00, *wr01, *wr03, *wr04;
  /* #0: @0 = input[0][0] */
  wr00 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  wr01 = arg[1] ? arg[1] : casadi_zeros;
  /* #2: @2 = input[2][0] */
  w02 = arg[2] ? arg[2][0] : 0;
  /* #3: @3 = input[3][0] */
  wr03 = arg[3] ? arg[3] : casadi_zeros;
  /* #4: @4 = input[4][0] */
  wr04 = arg[4] ? arg[4] : casadi_zeros;
  /* #5: {@5, @6} = tangent_steps_zhai_20(@0, @1, @2, @3, @4) */
  arg1[0]=wr00;
  arg1[1]=wr01;
  arg1[2]=(&w02);
  arg1[3]=wr03;
  arg1[4]=wr04;
  res1[0]=w05;
  res1[1]=w06;
  if (casadi_f18(arg1, res1, iw, w, 0)) return 1;
  /* #6: output[0][0] = @5 */
  casadi_copy(w05, 31, res[0]);
  /* #7: output[1][0] = @6 */
  casadi_copy(w06, 120, res[1]);
  /* #8: @7 = @5[30] */
  for (rr=(&w07), cs=w05+30; cs!=w05+31; cs+=1) *rr++ = *cs;
  /* #9: @7 = (@7*@2) */
  w07 *= w02;
  /* #10: output[2][0] = @7 */
  if (res[2]) res[2][0] = w07;
  /* #11: @8 = @5[:10] */
  for (rr=w08, cs=w05+0; cs!=w05+10; cs+=1) *rr++ = *cs;
  /* #12: output[2][1] = @8 */
  if (res[2]) casadi_copy(w08, 10, res[2]+1);
  /* #13: @9 = @5[10:20] */
  for (rr=w09, cs=w05+10; cs!=w05+20; cs+=1) *rr++ = *cs;
  /* #14: output[2][2] = @9 */
  if (res[2]) casadi_copy(w09, 10, res[2]+11);
  /* #15: @10 = @6[:120:30;:10] */
  for (rr=w10, cs=w06+0; cs!=w06+120; cs+=30) for (ct=cs+0; ct!=cs+10; ct+=1) *rr++ = *ct;
  /* #16: @11 = @6[:120:30;10:20] */
  for (rr=w11, cs=w06+0; cs!=w06+120; cs+=30) for (ct=cs+10; ct!=cs+20; ct+=1) *rr++ = *ct;
  /* #17: {@12, @13} = outputs_tangent(@8, @9, @7, @3, @10, @11, @4) */
  arg1[0]=w08;
  arg1[1]=w09;
  arg1[2]=(&w07);
  arg1[3]=wr03;
  arg1[4]=w10;
  arg1[5]=w11;
  arg1[6]=wr04;
  res1[0]=w12;
  res1[1]=w13;
  if (casadi_f1(arg1, res1, iw, w, 0)) return 1;
  /* #18: output[2][3] = @12 */
  if (res[2]) casadi_copy(w12, 114, res[2]+21);
  /* #19: @14 = @10' */
  for (i=0, rr=w14, cs=w10; i<4; ++i) for (j=0; j<10; ++j) rr[i+j*4] = *cs++;
  /* #20: @10 = @11' */
  for (i=0, rr=w10, cs=w11; i<4; ++i) for (j=0; j<10; ++j) rr[i+j*4] = *cs++;
  /* #21: @15 = @13' */
  for (i=0, rr=w15, cs=w13; i<4; ++i) for (j=0; j<114; ++j) rr[i+j*4] = *cs++;
  /* #22: @16 = horzcat(@14, @10, @15) */
  rr=w16;
  for (i=0, cs=w14; i<40; ++i) *rr++ = *cs++;
  for (i=0, cs=w10; i<40; ++i) *rr++ = *cs++;
  for (i=0, cs=w15; i<456; ++i) *rr++ = *cs++;
  /* #23: @17 = @16' */
  for (i=0, rr=w17, cs=w16; i<134; ++i) for (j=0; j<4; ++j) rr[i+j*134] = *cs++;
  /* #24: output[3][0] = @17 */
  casadi_copy(w17, 536, res[3]);
  return 0;
}

/* tangent_chunk_zhai_20:(carry[31],tangent[30x4],dt,parameters[65],dparameters[65x4])->(carry_end[31],tangent_end[30x4],samples[135x50],sample_tangents[134x200]) */
static int casadi_f17(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i, j;
  casadi_real **res1=res+4, *rr, *w000=w+6793, *w001=w+6824, w002, *w005=w+6944, *w006=w+6975, *w007=w+7095, *w008=w+7230, *w009=w+7766, *w010=w+7797, *w011=w+7917;
  casadi_real *w012=w+8052, *w013=w+8588, *w014=w+8723, *w015=w+9259, *w016=w+9394, *w017=w+9930, *w018=w+10065, *w019=w+10601, *w020=w+10736, *w021=w+11272, *w022=w+11407, *w023=w+11943;
  casadi_real *w024=w+12078, *w025=w+12614, *w026=w+12749, *w027=w+13285, *w028=w+13420, *w029=w+13956, *w030=w+14091, *w031=w+14627, *w032=w+14762, *w033=w+15298, *w034=w+15433, *w035=w+15969;
  casadi_real *w036=w+16104, *w037=w+16640, *w038=w+16775, *w039=w+17311, *w040=w+17446, *w041=w+17982, *w042=w+18117, *w043=w+18653, *w044=w+18788, *w045=w+19324, *w046=w+19459, *w047=w+19995;
  casadi_real *w048=w+20130, *w049=w+20666, *w050=w+20801, *w051=w+21337, *w052=w+21472, *w053=w+22008, *w054=w+22143, *w055=w+22679, *w056=w+22814, *w057=w+23350, *w058=w+23485, *w059=w+24021;
  casadi_real *w060=w+24156, *w061=w+24692, *w062=w+24827, *w063=w+25363, *w064=w+25498, *w065=w+26034, *w066=w+26169, *w067=w+26705, *w068=w+26840, *w069=w+27376, *w070=w+27511, *w071=w+28047;
  casadi_real *w072=w+28182, *w073=w+28718, *w074=w+28853, *w075=w+29389, *w076=w+29524, *w077=w+30060, *w078=w+30195, *w079=w+30731, *w080=w+30866, *w081=w+31402, *w082=w+31537, *w083=w+32073;
  casadi_real *w084=w+32208, *w085=w+32744, *w086=w+32879, *w087=w+33415, *w088=w+33550, *w089=w+34086, *w090=w+34221, *w091=w+34757, *w092=w+34892, *w093=w+35428, *w094=w+35563, *w095=w+36099;
  casadi_real *w096=w+36234, *w097=w+36770, *w098=w+36905, *w099=w+37441, *w100=w+37576, *w101=w+38112, *w102=w+38247, *w103=w+38783, *w104=w+38918, *w105=w+39454, *w106=w+39589, w107;
  casadi_real *w108=w+40125, *w109=w+40135, *w110=w+40145, *w111=w+40185, *w112=w+40225, *w113=w+40339, *w114=w+40795, *w115=w+40835, *w116=w+41291, *w117=w+41827;
  const casadi_real **arg1=arg+5, *cs, *ct, *wr000, *wr001, *wr003, *wr004;
  /* #0: @0 = input[0][0] */
  wr000 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  wr001 = arg[1] ? arg[1] : casadi_zeros;
  /* #2: @2 = input[2][0] */
  w002 = arg[2] ? arg[2][0] : 0;
  /* #3: @3 = input[3][0] */
  wr003 = arg[3] ? arg[3] : casadi_zeros;
  /* #4: @4 = input[4][0] */
  wr004 = arg[4] ? arg[4] : casadi_zeros;
  /* #5: {@5, @6} = tangent_steps_zhai_20(@0, @1, @2, @3, @4) */
  arg1[0]=wr000;
  arg1[1]=wr001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w005;
  res1[1]=w006;
  if (casadi_f18(arg1, res1, iw, w, 0)) return 1;
  /* #6: {@0, @1, @7, @8} = tangent_sample_zhai_20(@5, @6, @2, @3, @4) */
  arg1[0]=w005;
  arg1[1]=w006;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w007;
  res1[3]=w008;
  if (casadi_f22(arg1, res1, iw, w, 0)) return 1;
  /* #7: {@9, @10, @11, @12} = tangent_sample_zhai_20(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w011;
  res1[3]=w012;
  if (casadi_f22(arg1, res1, iw, w, 0)) return 1;
  /* #8: {@0, @1, @13, @14} = tangent_sample_zhai_20(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w013;
  res1[3]=w014;
  if (casadi_f22(arg1, res1, iw, w, 0)) return 1;
  /* #9: {@9, @10, @15, @16} = tangent_sample_zhai_20(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w015;
  res1[3]=w016;
  if (casadi_f22(arg1, res1, iw, w, 0)) return 1;
  /* #10: {@0, @1, @17, @18} = tangent_sample_zhai_20(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w017;
  res1[3]=w018;
  if (casadi_f22(arg1, res1, iw, w, 0)) return 1;
  /* #11: {@9, @10, @19, @20} = tangent_sample_zhai_20(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w019;
  res1[3]=w020;
  if (casadi_f22(arg1, res1, iw, w, 0)) return 1;
  /* #12: {@0, @1, @21, @22} = tangent_sample_zhai_20(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w021;
  res1[3]=w022;
  if (casadi_f22(arg1, res1, iw, w, 0)) return 1;
  /* #13: {@9, @10, @23, @24} = tangent_sample_zhai_20(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w023;
  res1[3]=w024;
  if (casadi_f22(arg1, res1, iw, w, 0)) return 1;
  /* #14: {@0, @1, @25, @26} = tangent_sample_zhai_20(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w025;
  res1[3]=w026;
  if (casadi_f22(arg1, res1, iw, w, 0)) return 1;
  /* #15: {@9, @10, @27, @28} = tangent_sample_zhai_20(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w027;
  res1[3]=w028;
  if (casadi_f22(arg1, res1, iw, w, 0)) return 1;
  /* #16: {@0, @1, @29, @30} = tangent_sample_zhai_20(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w029;
  res1[3]=w030;
  if (casadi_f22(arg1, res1, iw, w, 0)) return 1;
  /* #17: {@9, @10, @31, @32} = tangent_sample_zhai_20(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w031;
  res1[3]=w032;
  if (casadi_f22(arg1, res1, iw, w, 0)) return 1;
  /* #18: {@0, @1, @33, @34} = tangent_sample_zhai_20(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w033;
  res1[3]=w034;
  if (casadi_f22(arg1, res1, iw, w, 0)) return 1;
  /* #19: {@9, @10, @35, @36} = tangent_sample_zhai_20(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w035;
  res1[3]=w036;
  if (casadi_f22(arg1, res1, iw, w, 0)) return 1;
  /* #20: {@0, @1, @37, @38} = tangent_sample_zhai_20(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w037;
  res1[3]=w038;
  if (casadi_f22(arg1, res1, iw, w, 0)) return 1;
  /* #21: {@9, @10, @39, @40} = tangent_sample_zhai_20(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w039;
  res1[3]=w040;
  if (casadi_f22(arg1, res1, iw, w, 0)) return 1;
  /* #22: {@0, @1, @41, @42} = tangent_sample_zhai_20(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w041;
  res1[3]=w042;
  if (casadi_f22(arg1, res1, iw, w, 0)) return 1;
  /* #23: {@9, @10, @43, @44} = tangent_sample_zhai_20(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w043;
  res1[3]=w044;
  if (casadi_f22(arg1, res1, iw, w, 0)) return 1;
  /* #24: {@0, @1, @45, @46} = tangent_sample_zhai_20(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w045;
  res1[3]=w046;
  if (casadi_f22(arg1, res1, iw, w, 0)) return 1;
  /* #25: {@9, @10, @47, @48} = tangent_sample_zhai_20(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w047;
  res1[3]=w048;
  if (casadi_f22(arg1, res1, iw, w, 0)) return 1;
  /* #26: {@0, @1, @49, @50} = tangent_sample_zhai_20(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w049;
  res1[3]=w050;
  if (casadi_f22(arg1, res1, iw, w, 0)) return 1;
  /* #27: {@9, @10, @51, @52} = tangent_sample_zhai_20(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w051;
  res1[3]=w052;
  if (casadi_f22(arg1, res1, iw, w, 0)) return 1;
  /* #28: {@0, @1, @53, @54} = tangent_sample_zhai_20(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w053;
  res1[3]=w054;
  if (casadi_f22(arg1, res1, iw, w, 0)) return 1;
  /* #29: {@9, @10, @55, @56} = tangent_sample_zhai_20(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w055;
  res1[3]=w056;
  if (casadi_f22(arg1, res1, iw, w, 0)) return 1;
  /* #30: {@0, @1, @57, @58} = tangent_sample_zhai_20(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w057;
  res1[3]=w058;
  if (casadi_f22(arg1, res1, iw, w, 0)) return 1;
  /* #31: {@9, @10, @59, @60} = tangent_sample_zhai_20(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w059;
  res1[3]=w060;
  if (casadi_f22(arg1, res1, iw, w, 0)) return 1;
  /* #32: {@0, @1, @61, @62} = tangent_sample_zhai_20(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w061;
  res1[3]=w062;
  if (casadi_f22(arg1, res1, iw, w, 0)) return 1;
  /* #33: {@9, @10, @63, @64} = tangent_sample_zhai_20(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w063;
  res1[3]=w064;
  if (casadi_f22(arg1, res1, iw, w, 0)) return 1;
  /* #34: {@0, @1, @65, @66} = tangent_sample_zhai_20(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w065;
  res1[3]=w066;
  if (casadi_f22(arg1, res1, iw, w, 0)) return 1;
  /* #35: {@9, @10, @67, @68} = tangent_sample_zhai_20(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w067;
  res1[3]=w068;
  if (casadi_f22(arg1, res1, iw, w, 0)) return 1;
  /* #36: {@0, @1, @69, @70} = tangent_sample_zhai_20(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w069;
  res1[3]=w070;
  if (casadi_f22(arg1, res1, iw, w, 0)) return 1;
  /* #37: {@9, @10, @71, @72} = tangent_sample_zhai_20(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w071;
  res1[3]=w072;
  if (casadi_f22(arg1, res1, iw, w, 0)) return 1;
  /* #38: {@0, @1, @73, @74} = tangent_sample_zhai_20(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w073;
  res1[3]=w074;
  if (casadi_f22(arg1, res1, iw, w, 0)) return 1;
  /* #39: {@9, @10, @75, @76} = tangent_sample_zhai_20(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w075;
  res1[3]=w076;
  if (casadi_f22(arg1, res1, iw, w, 0)) return 1;
  /* #40: {@0, @1, @77, @78} = tangent_sample_zhai_20(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w077;
  res1[3]=w078;
  if (casadi_f22(arg1, res1, iw, w, 0)) return 1;
  /* #41: {@9, @10, @79, @80} = tangent_sample_zhai_20(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w079;
  res1[3]=w080;
  if (casadi_f22(arg1, res1, iw, w, 0)) return 1;
  /* #42: {@0, @1, @81, @82} = tangent_sample_zhai_20(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w081;
  res1[3]=w082;
  if (casadi_f22(arg1, res1, iw, w, 0)) return 1;
  /* #43: {@9, @10, @83, @84} = tangent_sample_zhai_20(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w083;
  res1[3]=w084;
  if (casadi_f22(arg1, res1, iw, w, 0)) return 1;
  /* #44: {@0, @1, @85, @86} = tangent_sample_zhai_20(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w085;
  res1[3]=w086;
  if (casadi_f22(arg1, res1, iw, w, 0)) return 1;
  /* #45: {@9, @10, @87, @88} = tangent_sample_zhai_20(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w087;
  res1[3]=w088;
  if (casadi_f22(arg1, res1, iw, w, 0)) return 1;
  /* #46: {@0, @1, @89, @90} = tangent_sample_zhai_20(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w089;
  res1[3]=w090;
  if (casadi_f22(arg1, res1, iw, w, 0)) return 1;
  /* #47: {@9, @10, @91, @92} = tangent_sample_zhai_20(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w091;
  res1[3]=w092;
  if (casadi_f22(arg1, res1, iw, w, 0)) return 1;
  /* #48: {@0, @1, @93, @94} = tangent_sample_zhai_20(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w093;
  res1[3]=w094;
  if (casadi_f22(arg1, res1, iw, w, 0)) return 1;
  /* #49: {@9, @10, @95, @96} = tangent_sample_zhai_20(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w095;
  res1[3]=w096;
  if (casadi_f22(arg1, res1, iw, w, 0)) return 1;
  /* #50: {@0, @1, @97, @98} = tangent_sample_zhai_20(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w097;
  res1[3]=w098;
  if (casadi_f22(arg1, res1, iw, w, 0)) return 1;
  /* #51: {@9, @10, @99, @100} = tangent_sample_zhai_20(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w099;
  res1[3]=w100;
  if (casadi_f22(arg1, res1, iw, w, 0)) return 1;
  /* #52: {@0, @1, @101, @102} = tangent_sample_zhai_20(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w101;
  res1[3]=w102;
  if (casadi_f22(arg1, res1, iw, w, 0)) return 1;
  /* #53: {@9, @10, @103, @104} = tangent_sample_zhai_20(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w103;
  res1[3]=w104;
  if (casadi_f22(arg1, res1, iw, w, 0)) return 1;
  /* #54: {@0, @1, @105, @106} = tangent_sample_zhai_20(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w105;
  res1[3]=w106;
  if (casadi_f22(arg1, res1, iw, w, 0)) return 1;
  /* #55: output[0][0] = @0 */
  casadi_copy(w000, 31, res[0]);
  /* #56: output[1][0] = @1 */
  casadi_copy(w001, 120, res[1]);
  /* #57: @107 = @5[30] */
  for (rr=(&w107), cs=w005+30; cs!=w005+31; cs+=1) *rr++ = *cs;
  /* #58: @107 = (@107*@2) */
  w107 *= w002;
  /* #59: output[2][0] = @107 */
  if (res[2]) res[2][0] = w107;
  /* #60: @108 = @5[:10] */
  for (rr=w108, cs=w005+0; cs!=w005+10; cs+=1) *rr++ = *cs;
  /* #61: output[2][1] = @108 */
  if (res[2]) casadi_copy(w108, 10, res[2]+1);
  /* #62: @109 = @5[10:20] */
  for (rr=w109, cs=w005+10; cs!=w005+20; cs+=1) *rr++ = *cs;
  /* #63: output[2][2] = @109 */
  if (res[2]) casadi_copy(w109, 10, res[2]+11);
  /* #64: @110 = @6[:120:30;:10] */
  for (rr=w110, cs=w006+0; cs!=w006+120; cs+=30) for (ct=cs+0; ct!=cs+10; ct+=1) *rr++ = *ct;
  /* #65: @111 = @6[:120:30;10:20] */
  for (rr=w111, cs=w006+0; cs!=w006+120; cs+=30) for (ct=cs+10; ct!=cs+20; ct+=1) *rr++ = *ct;
  /* #66: {@112, @113} = outputs_tangent(@108, @109, @107, @3, @110, @111, @4) */
  arg1[0]=w108;
  arg1[1]=w109;
  arg1[2]=(&w107);
  arg1[3]=wr003;
  arg1[4]=w110;
  arg1[5]=w111;
  arg1[6]=wr004;
  res1[0]=w112;
  res1[1]=w113;
  if (casadi_f1(arg1, res1, iw, w, 0)) return 1;
  /* #67: output[2][3] = @112 */
  if (res[2]) casadi_copy(w112, 114, res[2]+21);
  /* #68: output[2][4] = @7 */
  if (res[2]) casadi_copy(w007, 135, res[2]+135);
  /* #69: output[2][5] = @11 */
  if (res[2]) casadi_copy(w011, 135, res[2]+270);
  /* #70: output[2][6] = @13 */
  if (res[2]) casadi_copy(w013, 135, res[2]+405);
  /* #71: output[2][7] = @15 */
  if (res[2]) casadi_copy(w015, 135, res[2]+540);
  /* #72: output[2][8] = @17 */
  if (res[2]) casadi_copy(w017, 135, res[2]+675);
  /* #73: output[2][9] = @19 */
  if (res[2]) casadi_copy(w019, 135, res[2]+810);
  /* #74: output[2][10] = @21 */
  if (res[2]) casadi_copy(w021, 135, res[2]+945);
  /* #75: output[2][11] = @23 */
  if (res[2]) casadi_copy(w023, 135, res[2]+1080);
  /* #76: output[2][12] = @25 */
  if (res[2]) casadi_copy(w025, 135, res[2]+1215);
  /* #77: output[2][13] = @27 */
  if (res[2]) casadi_copy(w027, 135, res[2]+1350);
  /* #78: output[2][14] = @29 */
  if (res[2]) casadi_copy(w029, 135, res[2]+1485);
  /* #79: output[2][15] = @31 */
  if (res[2]) casadi_copy(w031, 135, res[2]+1620);
  /* #80: output[2][16] = @33 */
  if (res[2]) casadi_copy(w033, 135, res[2]+1755);
  /* #81: output[2][17] = @35 */
  if (res[2]) casadi_copy(w035, 135, res[2]+1890);
  /* #82: output[2][18] = @37 */
  if (res[2]) casadi_copy(w037, 135, res[2]+2025);
  /* #83: output[2][19] = @39 */
  if (res[2]) casadi_copy(w039, 135, res[2]+2160);
  /* #84: output[2][20] = @41 */
  if (res[2]) casadi_copy(w041, 135, res[2]+2295);
  /* #85: output[2][21] = @43 */
  if (res[2]) casadi_copy(w043, 135, res[2]+2430);
  /* #86: output[2][22] = @45 */
  if (res[2]) casadi_copy(w045, 135, res[2]+2565);
  /* #87: output[2][23] = @47 */
  if (res[2]) casadi_copy(w047, 135, res[2]+2700);
  /* #88: output[2][24] = @49 */
  if (res[2]) casadi_copy(w049, 135, res[2]+2835);
  /* #89: output[2][25] = @51 */
  if (res[2]) casadi_copy(w051, 135, res[2]+2970);
  /* #90: output[2][26] = @53 */
  if (res[2]) casadi_copy(w053, 135, res[2]+3105);
  /* #91: output[2][27] = @55 */
  if (res[2]) casadi_copy(w055, 135, res[2]+3240);
  /* #92: output[2][28] = @57 */
  if (res[2]) casadi_copy(w057, 135, res[2]+3375);
  /* #93: output[2][29] = @59 */
  if (res[2]) casadi_copy(w059, 135, res[2]+3510);
  /* #94: output[2][30] = @61 */
  if (res[2]) casadi_copy(w061, 135, res[2]+3645);
  /* #95: output[2][31] = @63 */
  if (res[2]) casadi_copy(w063, 135, res[2]+3780);
  /* #96: output[2][32] = @65 */
  if (res[2]) casadi_copy(w065, 135, res[2]+3915);
  /* #97: output[2][33] = @67 */
  if (res[2]) casadi_copy(w067, 135, res[2]+4050);
  /* #98: output[2][34] = @69 */
  if (res[2]) casadi_copy(w069, 135, res[2]+4185);
  /* #99: output[2][35] = @71 */
  if (res[2]) casadi_copy(w071, 135, res[2]+4320);
  /* #100: output[2][36] = @73 */
  if (res[2]) casadi_copy(w073, 135, res[2]+4455);
  /* #101: output[2][37] = @75 */
  if (res[2]) casadi_copy(w075, 135, res[2]+4590);
  /* #102: output[2][38] = @77 */
  if (res[2]) casadi_copy(w077, 135, res[2]+4725);
  /* #103: output[2][39] = @79 */
  if (res[2]) casadi_copy(w079, 135, res[2]+4860);
  /* #104: output[2][40] = @81 */
  if (res[2]) casadi_copy(w081, 135, res[2]+4995);
  /* #105: output[2][41] = @83 */
  if (res[2]) casadi_copy(w083, 135, res[2]+5130);
  /* #106: output[2][42] = @85 */
  if (res[2]) casadi_copy(w085, 135, res[2]+5265);
  /* #107: output[2][43] = @87 */
  if (res[2]) casadi_copy(w087, 135, res[2]+5400);
  /* #108: output[2][44] = @89 */
  if (res[2]) casadi_copy(w089, 135, res[2]+5535);
  /* #109: output[2][45] = @91 */
  if (res[2]) casadi_copy(w091, 135, res[2]+5670);
  /* #110: output[2][46] = @93 */
  if (res[2]) casadi_copy(w093, 135, res[2]+5805);
  /* #111: output[2][47] = @95 */
  if (res[2]) casadi_copy(w095, 135, res[2]+5940);
  /* #112: output[2][48] = @97 */
  if (res[2]) casadi_copy(w097, 135, res[2]+6075);
  /* #113: output[2][49] = @99 */
  if (res[2]) casadi_copy(w099, 135, res[2]+6210);
  /* #114: output[2][50] = @101 */
  if (res[2]) casadi_copy(w101, 135, res[2]+6345);
  /* #115: output[2][51] = @103 */
  if (res[2]) casadi_copy(w103, 135, res[2]+6480);
  /* #116: output[2][52] = @105 */
  if (res[2]) casadi_copy(w105, 135, res[2]+6615);
  /* #117: @114 = @110' */
  for (i=0, rr=w114, cs=w110; i<4; ++i) for (j=0; j<10; ++j) rr[i+j*4] = *cs++;
  /* #118: @110 = @111' */
  for (i=0, rr=w110, cs=w111; i<4; ++i) for (j=0; j<10; ++j) rr[i+j*4] = *cs++;
  /* #119: @115 = @113' */
  for (i=0, rr=w115, cs=w113; i<4; ++i) for (j=0; j<114; ++j) rr[i+j*4] = *cs++;
  /* #120: @116 = horzcat(@114, @110, @115) */
  rr=w116;
  for (i=0, cs=w114; i<40; ++i) *rr++ = *cs++;
  for (i=0, cs=w110; i<40; ++i) *rr++ = *cs++;
  for (i=0, cs=w115; i<456; ++i) *rr++ = *cs++;
  /* #121: @117 = @116' */
  for (i=0, rr=w117, cs=w116; i<134; ++i) for (j=0; j<4; ++j) rr[i+j*134] = *cs++;
  /* #122: output[3][0] = @117 */
  casadi_copy(w117, 536, res[3]);
  /* #123: output[3][1] = @8 */
  if (res[3]) casadi_copy(w008, 536, res[3]+536);
  /* #124: output[3][2] = @12 */
  if (res[3]) casadi_copy(w012, 536, res[3]+1072);
  /* #125: output[3][3] = @14 */
  if (res[3]) casadi_copy(w014, 536, res[3]+1608);
  /* #126: output[3][4] = @16 */
  if (res[3]) casadi_copy(w016, 536, res[3]+2144);
  /* #127: output[3][5] = @18 */
  if (res[3]) casadi_copy(w018, 536, res[3]+2680);
  /* #128: output[3][6] = @20 */
  if (res[3]) casadi_copy(w020, 536, res[3]+3216);
  /* #129: output[3][7] = @22 */
  if (res[3]) casadi_copy(w022, 536, res[3]+3752);
  /* #130: output[3][8] = @24 */
  if (res[3]) casadi_copy(w024, 536, res[3]+4288);
  /* #131: output[3][9] = @26 */
  if (res[3]) casadi_copy(w026, 536, res[3]+4824);
  /* #132: output[3][10] = @28 */
  if (res[3]) casadi_copy(w028, 536, res[3]+5360);
  /* #133: output[3][11] = @30 */
  if (res[3]) casadi_copy(w030, 536, res[3]+5896);
  /* #134: output[3][12] = @32 */
  if (res[3]) casadi_copy(w032, 536, res[3]+6432);
  /* #135: output[3][13] = @34 */
  if (res[3]) casadi_copy(w034, 536, res[3]+6968);
  /* #136: output[3][14] = @36 */
  if (res[3]) casadi_copy(w036, 536, res[3]+7504);
  /* #137: output[3][15] = @38 */
  if (res[3]) casadi_copy(w038, 536, res[3]+8040);
  /* #138: output[3][16] = @40 */
  if (res[3]) casadi_copy(w040, 536, res[3]+8576);
  /* #139: output[3][17] = @42 */
  if (res[3]) casadi_copy(w042, 536, res[3]+9112);
  /* #140: output[3][18] = @44 */
  if (res[3]) casadi_copy(w044, 536, res[3]+9648);
  /* #141: output[3][19] = @46 */
  if (res[3]) casadi_copy(w046, 536, res[3]+10184);
  /* #142: output[3][20] = @48 */
  if (res[3]) casadi_copy(w048, 536, res[3]+10720);
  /* #143: output[3][21] = @50 */
  if (res[3]) casadi_copy(w050, 536, res[3]+11256);
  /* #144: output[3][22] = @52 */
  if (res[3]) casadi_copy(w052, 536, res[3]+11792);
  /* #145: output[3][23] = @54 */
  if (res[3]) casadi_copy(w054, 536, res[3]+12328);
  /* #146: output[3][24] = @56 */
  if (res[3]) casadi_copy(w056, 536, res[3]+12864);
  /* #147: output[3][25] = @58 */
  if (res[3]) casadi_copy(w058, 536, res[3]+13400);
  /* #148: output[3][26] = @60 */
  if (res[3]) casadi_copy(w060, 536, res[3]+13936);
  /* #149: output[3][27] = @62 */
  if (res[3]) casadi_copy(w062, 536, res[3]+14472);
  /* #150: output[3][28] = @64 */
  if (res[3]) casadi_copy(w064, 536, res[3]+15008);
  /* #151: output[3][29] = @66 */
  if (res[3]) casadi_copy(w066, 536, res[3]+15544);
  /* #152: output[3][30] = @68 */
  if (res[3]) casadi_copy(w068, 536, res[3]+16080);
  /* #153: output[3][31] = @70 */
  if (res[3]) casadi_copy(w070, 536, res[3]+16616);
  /* #154: output[3][32] = @72 */
  if (res[3]) casadi_copy(w072, 536, res[3]+17152);
  /* #155: output[3][33] = @74 */
  if (res[3]) casadi_copy(w074, 536, res[3]+17688);
  /* #156: output[3][34] = @76 */
  if (res[3]) casadi_copy(w076, 536, res[3]+18224);
  /* #157: output[3][35] = @78 */
  if (res[3]) casadi_copy(w078, 536, res[3]+18760);
  /* #158: output[3][36] = @80 */
  if (res[3]) casadi_copy(w080, 536, res[3]+19296);
  /* #159: output[3][37] = @82 */
  if (res[3]) casadi_copy(w082, 536, res[3]+19832);
  /* #160: output[3][38] = @84 */
  if (res[3]) casadi_copy(w084, 536, res[3]+20368);
  /* #161: output[3][39] = @86 */
  if (res[3]) casadi_copy(w086, 536, res[3]+20904);
  /* #162: output[3][40] = @88 */
  if (res[3]) casadi_copy(w088, 536, res[3]+21440);
  /* #163: output[3][41] = @90 */
  if (res[3]) casadi_copy(w090, 536, res[3]+21976);
  /* #164: output[3][42] = @92 */
  if (res[3]) casadi_copy(w092, 536, res[3]+22512);
  /* #165: output[3][43] = @94 */
  if (res[3]) casadi_copy(w094, 536, res[3]+23048);
  /* #166: output[3][44] = @96 */
  if (res[3]) casadi_copy(w096, 536, res[3]+23584);
  /* #167: output[3][45] = @98 */
  if (res[3]) casadi_copy(w098, 536, res[3]+24120);
  /* #168: output[3][46] = @100 */
  if (res[3]) casadi_copy(w100, 536, res[3]+24656);
  /* #169: output[3][47] = @102 */
  if (res[3]) casadi_copy(w102, 536, res[3]+25192);
  /* #170: output[3][48] = @104 */
  if (res[3]) casadi_copy(w104, 536, res[3]+25728);
  /* #171: output[3][49] = @106 */
  if (res[3]) casadi_copy(w106, 536, res[3]+26264);
  return 0;
}

CASADI_SYMBOL_EXPORT int tangent_chunk_zhai_20(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f17(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int tangent_chunk_zhai_20_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void tangent_chunk_zhai_20_release(int mem) {
}

CASADI_SYMBOL_EXPORT void tangent_chunk_zhai_20_incref(void) {
}

CASADI_SYMBOL_EXPORT void tangent_chunk_zhai_20_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int tangent_chunk_zhai_20_n_in(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_int tangent_chunk_zhai_20_n_out(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_real tangent_chunk_zhai_20_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* tangent_chunk_zhai_20_name_in(casadi_int i) {
  switch (i) {
    case 0: return "carry";
    case 1: return "tangent";
    case 2: return "dt";
    case 3: return "parameters";
    case 4: return "dparameters";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* tangent_chunk_zhai_20_name_out(casadi_int i) {
  switch (i) {
    case 0: return "carry_end";
    case 1: return "tangent_end";
    case 2: return "samples";
    case 3: return "sample_tangents";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* tangent_chunk_zhai_20_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s7;
    case 1: return casadi_s8;
    case 2: return casadi_s1;
    case 3: return casadi_s2;
    case 4: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* tangent_chunk_zhai_20_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s7;
    case 1: return casadi_s8;
    case 2: return casadi_s9;
    case 3: return casadi_s10;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int tangent_chunk_zhai_20_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 42;
  if (sz_res) *sz_res = 20;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 42363;
  return 0;
}

CASADI_SYMBOL_EXPORT int tangent_chunk_zhai_20_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 42*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 20*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 42363*sizeof(casadi_real);
  return 0;
}

/* tangent_steps_zhai_2:(carry[31],tangent[30x4],dt,parameters[65],dparameters[65x4])->(carry_next[31],tangent_next[30x4]) */
static int casadi_f25(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *w0=w+1414, *w1=w+1445, w2, *w5=w+1565, *w6=w+1596;
  const casadi_real **arg1=arg+5, *wr0, *wr1, *wr3, *wr4;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  wr1 = arg[1] ? arg[1] : casadi_zeros;
  /* #2: @2 = input[2][0] */
  w2 = arg[2] ? arg[2][0] : 0;
  /* #3: @3 = input[3][0] */
  wr3 = arg[3] ? arg[3] : casadi_zeros;
  /* #4: @4 = input[4][0] */
  wr4 = arg[4] ? arg[4] : casadi_zeros;
  /* #5: {@5, @6} = tangent_step_zhai(@0, @1, @2, @3, @4) */
  arg1[0]=wr0;
  arg1[1]=wr1;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w5;
  res1[1]=w6;
  if (casadi_f2(arg1, res1, iw, w, 0)) return 1;
  /* #6: {@0, @1} = tangent_step_zhai(@5, @6, @2, @3, @4) */
  arg1[0]=w5;
  arg1[1]=w6;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w0;
  res1[1]=w1;
  if (casadi_f2(arg1, res1, iw, w, 0)) return 1;
  /* #7: output[0][0] = @0 */
  casadi_copy(w0, 31, res[0]);
  /* #8: output[1][0] = @1 */
  casadi_copy(w1, 120, res[1]);
  return 0;
}

/* tangent_steps_zhai_4:(carry[31],tangent[30x4],dt,parameters[65],dparameters[65x4])->(carry_next[31],tangent_next[30x4]) */
static int casadi_f26(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *w0=w+2042, *w1=w+2073, w2, *w5=w+2193, *w6=w+2224;
  const casadi_real **arg1=arg+5, *wr0, *wr1, *wr3, *wr4;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  wr1 = arg[1] ? arg[1] : casadi_zeros;
  /* #2: @2 = input[2][0] */
  w2 = arg[2] ? arg[2][0] : 0;
  /* #3: @3 = input[3][0] */
  wr3 = arg[3] ? arg[3] : casadi_zeros;
  /* #4: @4 = input[4][0] */
  wr4 = arg[4] ? arg[4] : casadi_zeros;
  /* #5: {@5, @6} = tangent_step_zhai(@0, @1, @2, @3, @4) */
  arg1[0]=wr0;
  arg1[1]=wr1;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w5;
  res1[1]=w6;
  if (casadi_f2(arg1, res1, iw, w, 0)) return 1;
  /* #6: {@0, @1} = tangent_step_zhai(@5, @6, @2, @3, @4) */
  arg1[0]=w5;
  arg1[1]=w6;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w0;
  res1[1]=w1;
  if (casadi_f2(arg1, res1, iw, w, 0)) return 1;
  /* #7: {@5, @6} = tangent_steps_zhai_2(@0, @1, @2, @3, @4) */
  arg1[0]=w0;
  arg1[1]=w1;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w5;
  res1[1]=w6;
  if (casadi_f25(arg1, res1, iw, w, 0)) return 1;
  /* #8: output[0][0] = @5 */
  casadi_copy(w5, 31, res[0]);
  /* #9: output[1][0] = @6 */
  casadi_copy(w6, 120, res[1]);
  return 0;
}

/* tangent_steps_zhai_8:(carry[31],tangent[30x4],dt,parameters[65],dparameters[65x4])->(carry_next[31],tangent_next[30x4]) */
static int casadi_f27(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *w0=w+2670, *w1=w+2701, w2, *w5=w+2821, *w6=w+2852;
  const casadi_real **arg1=arg+5, *wr0, *wr1, *wr3, *wr4;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  wr1 = arg[1] ? arg[1] : casadi_zeros;
  /* #2: @2 = input[2][0] */
  w2 = arg[2] ? arg[2][0] : 0;
  /* #3: @3 = input[3][0] */
  wr3 = arg[3] ? arg[3] : casadi_zeros;
  /* #4: @4 = input[4][0] */
  wr4 = arg[4] ? arg[4] : casadi_zeros;
  /* #5: {@5, @6} = tangent_step_zhai(@0, @1, @2, @3, @4) */
  arg1[0]=wr0;
  arg1[1]=wr1;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w5;
  res1[1]=w6;
  if (casadi_f2(arg1, res1, iw, w, 0)) return 1;
  /* #6: {@0, @1} = tangent_step_zhai(@5, @6, @2, @3, @4) */
  arg1[0]=w5;
  arg1[1]=w6;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w0;
  res1[1]=w1;
  if (casadi_f2(arg1, res1, iw, w, 0)) return 1;
  /* #7: {@5, @6} = tangent_steps_zhai_2(@0, @1, @2, @3, @4) */
  arg1[0]=w0;
  arg1[1]=w1;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w5;
  res1[1]=w6;
  if (casadi_f25(arg1, res1, iw, w, 0)) return 1;
  /* #8: {@0, @1} = tangent_steps_zhai_4(@5, @6, @2, @3, @4) */
  arg1[0]=w5;
  arg1[1]=w6;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w0;
  res1[1]=w1;
  if (casadi_f26(arg1, res1, iw, w, 0)) return 1;
  /* #9: output[0][0] = @0 */
  casadi_copy(w0, 31, res[0]);
  /* #10: output[1][0] = @1 */
  casadi_copy(w1, 120, res[1]);
  return 0;
}

/* tangent_steps_zhai_16:(carry[31],tangent[30x4],dt,parameters[65],dparameters[65x4])->(carry_next[31],tangent_next[30x4]) */
static int casadi_f28(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *w0=w+3298, *w1=w+3329, w2, *w5=w+3449, *w6=w+3480;
  const casadi_real **arg1=arg+5, *wr0, *wr1, *wr3, *wr4;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  wr1 = arg[1] ? arg[1] : casadi_zeros;
  /* #2: @2 = input[2][0] */
  w2 = arg[2] ? arg[2][0] : 0;
  /* #3: @3 = input[3][0] */
  wr3 = arg[3] ? arg[3] : casadi_zeros;
  /* #4: @4 = input[4][0] */
  wr4 = arg[4] ? arg[4] : casadi_zeros;
  /* #5: {@5, @6} = tangent_step_zhai(@0, @1, @2, @3, @4) */
  arg1[0]=wr0;
  arg1[1]=wr1;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w5;
  res1[1]=w6;
  if (casadi_f2(arg1, res1, iw, w, 0)) return 1;
  /* #6: {@0, @1} = tangent_step_zhai(@5, @6, @2, @3, @4) */
  arg1[0]=w5;
  arg1[1]=w6;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w0;
  res1[1]=w1;
  if (casadi_f2(arg1, res1, iw, w, 0)) return 1;
  /* #7: {@5, @6} = tangent_steps_zhai_2(@0, @1, @2, @3, @4) */
  arg1[0]=w0;
  arg1[1]=w1;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w5;
  res1[1]=w6;
  if (casadi_f25(arg1, res1, iw, w, 0)) return 1;
  /* #8: {@0, @1} = tangent_steps_zhai_4(@5, @6, @2, @3, @4) */
  arg1[0]=w5;
  arg1[1]=w6;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w0;
  res1[1]=w1;
  if (casadi_f26(arg1, res1, iw, w, 0)) return 1;
  /* #9: {@5, @6} = tangent_steps_zhai_8(@0, @1, @2, @3, @4) */
  arg1[0]=w0;
  arg1[1]=w1;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w5;
  res1[1]=w6;
  if (casadi_f27(arg1, res1, iw, w, 0)) return 1;
  /* #10: output[0][0] = @5 */
  casadi_copy(w5, 31, res[0]);
  /* #11: output[1][0] = @6 */
  casadi_copy(w6, 120, res[1]);
  return 0;
}

/* tangent_steps_zhai_50:(carry[31],tangent[30x4],dt,parameters[65],dparameters[65x4])->(carry_next[31],tangent_next[30x4]) */
static int casadi_f24(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *w0=w+3926, *w1=w+3957, w2, *w5=w+4077, *w6=w+4108;
  const casadi_real **arg1=arg+5, *wr0, *wr1, *wr3, *wr4;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  wr1 = arg[1] ? arg[1] : casadi_zeros;
  /* #2: @2 = input[2][0] */
  w2 = arg[2] ? arg[2][0] : 0;
  /* #3: @3 = input[3][0] */
  wr3 = arg[3] ? arg[3] : casadi_zeros;
  /* #4: @4 = input[4][0] */
  wr4 = arg[4] ? arg[4] : casadi_zeros;
  /* #5: {@5, @6} = tangent_step_zhai(@0, @1, @2, @3, @4) */
  arg1[0]=wr0;
  arg1[1]=wr1;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w5;
  res1[1]=w6;
  if (casadi_f2(arg1, res1, iw, w, 0)) return 1;
  /* #6: {@0, @1} = tangent_step_zhai(@5, @6, @2, @3, @4) */
  arg1[0]=w5;
  arg1[1]=w6;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w0;
  res1[1]=w1;
  if (casadi_f2(arg1, res1, iw, w, 0)) return 1;
  /* #7: {@5, @6} = tangent_steps_zhai_2(@0, @1, @2, @3, @4) */
  arg1[0]=w0;
  arg1[1]=w1;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w5;
  res1[1]=w6;
  if (casadi_f25(arg1, res1, iw, w, 0)) return 1;
  /* #8: {@0, @1} = tangent_steps_zhai_4(@5, @6, @2, @3, @4) */
  arg1[0]=w5;
  arg1[1]=w6;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w0;
  res1[1]=w1;
  if (casadi_f26(arg1, res1, iw, w, 0)) return 1;
  /* #9: {@5, @6} = tangent_steps_zhai_8(@0, @1, @2, @3, @4) */
  arg1[0]=w0;
  arg1[1]=w1;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w5;
  res1[1]=w6;
  if (casadi_f27(arg1, res1, iw, w, 0)) return 1;
  /* #10: {@0, @1} = tangent_steps_zhai_16(@5, @6, @2, @3, @4) */
  arg1[0]=w5;
  arg1[1]=w6;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w0;
  res1[1]=w1;
  if (casadi_f28(arg1, res1, iw, w, 0)) return 1;
  /* #11: {@5, @6} = tangent_steps_zhai_16(@0, @1, @2, @3, @4) */
  arg1[0]=w0;
  arg1[1]=w1;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w5;
  res1[1]=w6;
  if (casadi_f28(arg1, res1, iw, w, 0)) return 1;
  /* #12: {@0, @1} = tangent_steps_zhai_2(@5, @6, @2, @3, @4) */
  arg1[0]=w5;
  arg1[1]=w6;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w0;
  res1[1]=w1;
  if (casadi_f25(arg1, res1, iw, w, 0)) return 1;
  /* #13: output[0][0] = @0 */
  casadi_copy(w0, 31, res[0]);
  /* #14: output[1][0] = @1 */
  casadi_copy(w1, 120, res[1]);
  return 0;
}

/* tangent_sample_zhai_50:(carry[31],tangent[30x4],dt,parameters[65],dparameters[65x4])->(carry_next[31],tangent_next[30x4],row[135],row_tangent[134x4]) */
static int casadi_f29(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i, j;
  casadi_real **res1=res+4, *rr, w02, *w05=w+4554, *w06=w+4585, w07, *w08=w+4705, *w09=w+4715, *w10=w+4725, *w11=w+4765, *w12=w+4805, *w13=w+4919;
  casadi_real *w14=w+5375, *w15=w+5415, *w16=w+5871, *w17=w+6407;
  const casadi_real **arg1=arg+5, *cs, *ct, *wr00, *wr01, *wr03, *wr04;
  /* #0: @0 = input[0][0] */
  wr00 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  wr01 = arg[1] ? arg[1] : casadi_zeros;
  /* #2: @2 = input[2][0] */
  w02 = arg[2] ? arg[2][0] : 0;
  /* #3: @3 = input[3][0] */
  wr03 = arg[3] ? arg[3] : casadi_zeros;
  /* #4: @4 = input[4][0] */
  wr04 = arg[4] ? arg[4] : casadi_zeros;
  /* #5: {@5, @6} = tangent_steps_zhai_50(@0, @1, @2, @3, @4) */
  arg1[0]=wr00;
  arg1[1]=wr01;
  arg1[2]=(&w02);
  arg1[3]=wr03;
  arg1[4]=wr04;
  res1[0]=w05;
  res1[1]=w06;
  if (casadi_f24(arg1, res1, iw, w, 0)) return 1;
  /* #6: output[0][0] = @5 */
  casadi_copy(w05, 31, res[0]);
  /* #7: output[1][0] = @6 */
  casadi_copy(w06, 120, res[1]);
  /* #8: @7 = @5[30] */
  for (rr=(&w07), cs=w05+30; cs!=w05+31; cs+=1) *rr++ = *cs;
  /* #9: @7 = (@7*@2) */
  w07 *= w02;
  /* #10: output[2][0] = @7 */
  if (res[2]) res[2][0] = w07;
  /* #11: @8 = @5[:10] */
  for (rr=w08, cs=w05+0; cs!=w05+10; cs+=1) *rr++ = *cs;
  /* #12: output[2][1] = @8 */
  if (res[2]) casadi_copy(w08, 10, res[2]+1);
  /* #13: @9 = @5[10:20] */
  for (rr=w09, cs=w05+10; cs!=w05+20; cs+=1) *rr++ = *cs;
  /* #14: output[2][2] = @9 */
  if (res[2]) casadi_copy(w09, 10, res[2]+11);
  /* #15: @10 = @6[:120:30;:10] */
  for (rr=w10, cs=w06+0; cs!=w06+120; cs+=30) for (ct=cs+0; ct!=cs+10; ct+=1) *rr++ = *ct;
  /* #16: @11 = @6[:120:30;10:20] */
  for (rr=w11, cs=w06+0; cs!=w06+120; cs+=30) for (ct=cs+10; ct!=cs+20; ct+=1) *rr++ = *ct;
  /* #17: {@12, @13} = outputs_tangent(@8, @9, @7, @3, @10, @11, @4) */
  arg1[0]=w08;
  arg1[1]=w09;
  arg1[2]=(&w07);
  arg1[3]=wr03;
  arg1[4]=w10;
  arg1[5]=w11;
  arg1[6]=wr04;
  res1[0]=w12;
  res1[1]=w13;
  if (casadi_f1(arg1, res1, iw, w, 0)) return 1;
  /* #18: output[2][3] = @12 */
  if (res[2]) casadi_copy(w12, 114, res[2]+21);
  /* #19: @14 = @10' */
  for (i=0, rr=w14, cs=w10; i<4; ++i) for (j=0; j<10; ++j) rr[i+j*4] = *cs++;
  /* #20: @10 = @11' */
  for (i=0, rr=w10, cs=w11; i<4; ++i) for (j=0; j<10; ++j) rr[i+j*4] = *cs++;
  /* #21: @15 = @13' */
  for (i=0, rr=w15, cs=w13; i<4; ++i) for (j=0; j<114; ++j) rr[i+j*4] = *cs++;
  /* #22: @16 = horzcat(@14, @10, @15) */
  rr=w16;
  for (i=0, cs=w14; i<40; ++i) *rr++ = *cs++;
  for (i=0, cs=w10; i<40; ++i) *rr++ = *cs++;
  for (i=0, cs=w15; i<456; ++i) *rr++ = *cs++;
  /* #23: @17 = @16' */
  for (i=0, rr=w17, cs=w16; i<134; ++i) for (j=0; j<4; ++j) rr[i+j*134] = *cs++;
  /* #24: output[3][0] = @17 */
  casadi_copy(w17, 536, res[3]);
  return 0;
}

/* tangent_chunk_zhai_50:(carry[31],tangent[30x4],dt,parameters[65],dparameters[65x4])->(carry_end[31],tangent_end[30x4],samples[135x50],sample_tangents[134x200]) */
static int casadi_f23(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i, j;
  casadi_real **res1=res+4, *rr, *w000=w+7421, *w001=w+7452, w002, *w005=w+7572, *w006=w+7603, *w007=w+7723, *w008=w+7858, *w009=w+8394, *w010=w+8425, *w011=w+8545;
  casadi_real *w012=w+8680, *w013=w+9216, *w014=w+9351, *w015=w+9887, *w016=w+10022, *w017=w+10558, *w018=w+10693, *w019=w+11229, *w020=w+11364, *w021=w+11900, *w022=w+12035, *w023=w+12571;
  casadi_real *w024=w+12706, *w025=w+13242, *w026=w+13377, *w027=w+13913, *w028=w+14048, *w029=w+14584, *w030=w+14719, *w031=w+15255, *w032=w+15390, *w033=w+15926, *w034=w+16061, *w035=w+16597;
  casadi_real *w036=w+16732, *w037=w+17268, *w038=w+17403, *w039=w+17939, *w040=w+18074, *w041=w+18610, *w042=w+18745, *w043=w+19281, *w044=w+19416, *w045=w+19952, *w046=w+20087, *w047=w+20623;
  casadi_real *w048=w+20758, *w049=w+21294, *w050=w+21429, *w051=w+21965, *w052=w+22100, *w053=w+22636, *w054=w+22771, *w055=w+23307, *w056=w+23442, *w057=w+23978, *w058=w+24113, *w059=w+24649;
  casadi_real *w060=w+24784, *w061=w+25320, *w062=w+25455, *w063=w+25991, *w064=w+26126, *w065=w+26662, *w066=w+26797, *w067=w+27333, *w068=w+27468, *w069=w+28004, *w070=w+28139, *w071=w+28675;
  casadi_real *w072=w+28810, *w073=w+29346, *w074=w+29481, *w075=w+30017, *w076=w+30152, *w077=w+30688, *w078=w+30823, *w079=w+31359, *w080=w+31494, *w081=w+32030, *w082=w+32165, *w083=w+32701;
  casadi_real *w084=w+32836, *w085=w+33372, *w086=w+33507, *w087=w+34043, *w088=w+34178, *w089=w+34714, *w090=w+34849, *w091=w+35385, *w092=w+35520, *w093=w+36056, *w094=w+36191, *w095=w+36727;
  casadi_real *w096=w+36862, *w097=w+37398, *w098=w+37533, *w099=w+38069, *w100=w+38204, *w101=w+38740, *w102=w+38875, *w103=w+39411, *w104=w+39546, *w105=w+40082, *w106=w+40217, w107;
  casadi_real *w108=w+40753, *w109=w+40763, *w110=w+40773, *w111=w+40813, *w112=w+40853, *w113=w+40967, *w114=w+41423, *w115=w+41463, *w116=w+41919, *w117=w+42455;
  const casadi_real **arg1=arg+5, *cs, *ct, *wr000, *wr001, *wr003, *wr004;
  /* #0: @0 = input[0][0] */
  wr000 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  wr001 = arg[1] ? arg[1] : casadi_zeros;
  /* #2: @2 = input[2][0] */
  w002 = arg[2] ? arg[2][0] : 0;
  /* #3: @3 = input[3][0] */
  wr003 = arg[3] ? arg[3] : casadi_zeros;
  /* #4: @4 = input[4][0] */
  wr004 = arg[4] ? arg[4] : casadi_zeros;
  /* #5: {@5, @6} = tangent_steps_zhai_50(@0, @1, @2, @3, @4) */
  arg1[0]=wr000;
  arg1[1]=wr001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w005;
  res1[1]=w006;
  if (casadi_f24(arg1, res1, iw, w, 0)) return 1;
  /* #6: {@0, @1, @7, @8} = tangent_sample_zhai_50(@5, @6, @2, @3, @4) */
  arg1[0]=w005;
  arg1[1]=w006;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w007;
  res1[3]=w008;
  if (casadi_f29(arg1, res1, iw, w, 0)) return 1;
  /* #7: {@9, @10, @11, @12} = tangent_sample_zhai_50(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w011;
  res1[3]=w012;
  if (casadi_f29(arg1, res1, iw, w, 0)) return 1;
  /* #8: {@0, @1, @13, @14} = tangent_sample_zhai_50(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w013;
  res1[3]=w014;
  if (casadi_f29(arg1, res1, iw, w, 0)) return 1;
  /* #9: {@9, @10, @15, @16} = tangent_sample_zhai_50(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w015;
  res1[3]=w016;
  if (casadi_f29(arg1, res1, iw, w, 0)) return 1;
  /* #10: {@0, @1, @17, @18} = tangent_sample_zhai_50(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w017;
  res1[3]=w018;
  if (casadi_f29(arg1, res1, iw, w, 0)) return 1;
  /* #11: {@9, @10, @19, @20} = tangent_sample_zhai_50(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w019;
  res1[3]=w020;
  if (casadi_f29(arg1, res1, iw, w, 0)) return 1;
  /* #12: {@0, @1, @21, @22} = tangent_sample_zhai_50(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w021;
  res1[3]=w022;
  if (casadi_f29(arg1, res1, iw, w, 0)) return 1;
  /* #13: {@9, @10, @23, @24} = tangent_sample_zhai_50(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w023;
  res1[3]=w024;
  if (casadi_f29(arg1, res1, iw, w, 0)) return 1;
  /* #14: {@0, @1, @25, @26} = tangent_sample_zhai_50(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w025;
  res1[3]=w026;
  if (casadi_f29(arg1, res1, iw, w, 0)) return 1;
  /* #15: {@9, @10, @27, @28} = tangent_sample_zhai_50(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w027;
  res1[3]=w028;
  if (casadi_f29(arg1, res1, iw, w, 0)) return 1;
  /* #16: {@0, @1, @29, @30} = tangent_sample_zhai_50(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w029;
  res1[3]=w030;
  if (casadi_f29(arg1, res1, iw, w, 0)) return 1;
  /* #17: {@9, @10, @31, @32} = tangent_sample_zhai_50(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w031;
  res1[3]=w032;
  if (casadi_f29(arg1, res1, iw, w, 0)) return 1;
  /* #18: {@0, @1, @33, @34} = tangent_sample_zhai_50(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w033;
  res1[3]=w034;
  if (casadi_f29(arg1, res1, iw, w, 0)) return 1;
  /* #19: {@9, @10, @35, @36} = tangent_sample_zhai_50(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w035;
  res1[3]=w036;
  if (casadi_f29(arg1, res1, iw, w, 0)) return 1;
  /* #20: {@0, @1, @37, @38} = tangent_sample_zhai_50(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w037;
  res1[3]=w038;
  if (casadi_f29(arg1, res1, iw, w, 0)) return 1;
  /* #21: {@9, @10, @39, @40} = tangent_sample_zhai_50(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w039;
  res1[3]=w040;
  if (casadi_f29(arg1, res1, iw, w, 0)) return 1;
  /* #22: {@0, @1, @41, @42} = tangent_sample_zhai_50(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w041;
  res1[3]=w042;
  if (casadi_f29(arg1, res1, iw, w, 0)) return 1;
  /* #23: {@9, @10, @43, @44} = tangent_sample_zhai_50(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w043;
  res1[3]=w044;
  if (casadi_f29(arg1, res1, iw, w, 0)) return 1;
  /* #24: {@0, @1, @45, @46} = tangent_sample_zhai_50(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w045;
  res1[3]=w046;
  if (casadi_f29(arg1, res1, iw, w, 0)) return 1;
  /* #25: {@9, @10, @47, @48} = tangent_sample_zhai_50(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w047;
  res1[3]=w048;
  if (casadi_f29(arg1, res1, iw, w, 0)) return 1;
  /* #26: {@0, @1, @49, @50} = tangent_sample_zhai_50(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w049;
  res1[3]=w050;
  if (casadi_f29(arg1, res1, iw, w, 0)) return 1;
  /* #27: {@9, @10, @51, @52} = tangent_sample_zhai_50(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w051;
  res1[3]=w052;
  if (casadi_f29(arg1, res1, iw, w, 0)) return 1;
  /* #28: {@0, @1, @53, @54} = tangent_sample_zhai_50(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w053;
  res1[3]=w054;
  if (casadi_f29(arg1, res1, iw, w, 0)) return 1;
  /* #29: {@9, @10, @55, @56} = tangent_sample_zhai_50(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w055;
  res1[3]=w056;
  if (casadi_f29(arg1, res1, iw, w, 0)) return 1;
  /* #30: {@0, @1, @57, @58} = tangent_sample_zhai_50(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w057;
  res1[3]=w058;
  if (casadi_f29(arg1, res1, iw, w, 0)) return 1;
  /* #31: {@9, @10, @59, @60} = tangent_sample_zhai_50(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w059;
  res1[3]=w060;
  if (casadi_f29(arg1, res1, iw, w, 0)) return 1;
  /* #32: {@0, @1, @61, @62} = tangent_sample_zhai_50(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w061;
  res1[3]=w062;
  if (casadi_f29(arg1, res1, iw, w, 0)) return 1;
  /* #33: {@9, @10, @63, @64} = tangent_sample_zhai_50(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w063;
  res1[3]=w064;
  if (casadi_f29(arg1, res1, iw, w, 0)) return 1;
  /* #34: {@0, @1, @65, @66} = tangent_sample_zhai_50(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w065;
  res1[3]=w066;
  if (casadi_f29(arg1, res1, iw, w, 0)) return 1;
  /* #35: {@9, @10, @67, @68} = tangent_sample_zhai_50(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w067;
  res1[3]=w068;
  if (casadi_f29(arg1, res1, iw, w, 0)) return 1;
  /* #36: {@0, @1, @69, @70} = tangent_sample_zhai_50(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w069;
  res1[3]=w070;
  if (casadi_f29(arg1, res1, iw, w, 0)) return 1;
  /* #37: {@9, @10, @71, @72} = tangent_sample_zhai_50(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w071;
  res1[3]=w072;
  if (casadi_f29(arg1, res1, iw, w, 0)) return 1;
  /* #38: {@0, @1, @73, @74} = tangent_sample_zhai_50(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w073;
  res1[3]=w074;
  if (casadi_f29(arg1, res1, iw, w, 0)) return 1;
  /* #39: {@9, @10, @75, @76} = tangent_sample_zhai_50(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w075;
  res1[3]=w076;
  if (casadi_f29(arg1, res1, iw, w, 0)) return 1;
  /* #40: {@0, @1, @77, @78} = tangent_sample_zhai_50(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w077;
  res1[3]=w078;
  if (casadi_f29(arg1, res1, iw, w, 0)) return 1;
  /* #41: {@9, @10, @79, @80} = tangent_sample_zhai_50(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w079;
  res1[3]=w080;
  if (casadi_f29(arg1, res1, iw, w, 0)) return 1;
  /* #42: {@0, @1, @81, @82} = tangent_sample_zhai_50(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w081;
  res1[3]=w082;
  if (casadi_f29(arg1, res1, iw, w, 0)) return 1;
  /* #43: {@9, @10, @83, @84} = tangent_sample_zhai_50(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w083;
  res1[3]=w084;
  if (casadi_f29(arg1, res1, iw, w, 0)) return 1;
  /* #44: {@0, @1, @85, @86} = tangent_sample_zhai_50(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w085;
  res1[3]=w086;
  if (casadi_f29(arg1, res1, iw, w, 0)) return 1;
  /* #45: {@9, @10, @87, @88} = tangent_sample_zhai_50(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w087;
  res1[3]=w088;
  if (casadi_f29(arg1, res1, iw, w, 0)) return 1;
  /* #46: {@0, @1, @89, @90} = tangent_sample_zhai_50(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w089;
  res1[3]=w090;
  if (casadi_f29(arg1, res1, iw, w, 0)) return 1;
  /* #47: {@9, @10, @91, @92} = tangent_sample_zhai_50(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w091;
  res1[3]=w092;
  if (casadi_f29(arg1, res1, iw, w, 0)) return 1;
  /* #48: {@0, @1, @93, @94} = tangent_sample_zhai_50(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w093;
  res1[3]=w094;
  if (casadi_f29(arg1, res1, iw, w, 0)) return 1;
  /* #49: {@9, @10, @95, @96} = tangent_sample_zhai_50(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w095;
  res1[3]=w096;
  if (casadi_f29(arg1, res1, iw, w, 0)) return 1;
  /* #50: {@0, @1, @97, @98} = tangent_sample_zhai_50(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w097;
  res1[3]=w098;
  if (casadi_f29(arg1, res1, iw, w, 0)) return 1;
  /* #51: {@9, @10, @99, @100} = tangent_sample_zhai_50(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w099;
  res1[3]=w100;
  if (casadi_f29(arg1, res1, iw, w, 0)) return 1;
  /* #52: {@0, @1, @101, @102} = tangent_sample_zhai_50(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w101;
  res1[3]=w102;
  if (casadi_f29(arg1, res1, iw, w, 0)) return 1;
  /* #53: {@9, @10, @103, @104} = tangent_sample_zhai_50(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w103;
  res1[3]=w104;
  if (casadi_f29(arg1, res1, iw, w, 0)) return 1;
  /* #54: {@0, @1, @105, @106} = tangent_sample_zhai_50(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w105;
  res1[3]=w106;
  if (casadi_f29(arg1, res1, iw, w, 0)) return 1;
  /* #55: output[0][0] = @0 */
  casadi_copy(w000, 31, res[0]);
  /* #56: output[1][0] = @1 */
  casadi_copy(w001, 120, res[1]);
  /* #57: @107 = @5[30] */
  for (rr=(&w107), cs=w005+30; cs!=w005+31; cs+=1) *rr++ = *cs;
  /* #58: @107 = (@107*@2) */
  w107 *= w002;
  /* #59: output[2][0] = @107 */
  if (res[2]) res[2][0] = w107;
  /* #60: @108 = @5[:10] */
  for (rr=w108, cs=w005+0; cs!=w005+10; cs+=1) *rr++ = *cs;
  /* #61: output[2][1] = @108 */
  if (res[2]) casadi_copy(w108, 10, res[2]+1);
  /* #62: @109 = @5[10:20] */
  for (rr=w109, cs=w005+10; cs!=w005+20; cs+=1) *rr++ = *cs;
  /* #63: output[2][2] = @109 */
  if (res[2]) casadi_copy(w109, 10, res[2]+11);
  /* #64: @110 = @6[:120:30;:10] */
  for (rr=w110, cs=w006+0; cs!=w006+120; cs+=30) for (ct=cs+0; ct!=cs+10; ct+=1) *rr++ = *ct;
  /* #65: @111 = @6[:120:30;10:20] */
  for (rr=w111, cs=w006+0; cs!=w006+120; cs+=30) for (ct=cs+10; ct!=cs+20; ct+=1) *rr++ = *ct;
  /* #66: {@112, @113} = outputs_tangent(@108, @109, @107, @3, @110, @111, @4) */
  arg1[0]=w108;
  arg1[1]=w109;
  arg1[2]=(&w107);
  arg1[3]=wr003;
  arg1[4]=w110;
  arg1[5]=w111;
  arg1[6]=wr004;
  res1[0]=w112;
  res1[1]=w113;
  if (casadi_f1(arg1, res1, iw, w, 0)) return 1;
  /* #67: output[2][3] = @112 */
  if (res[2]) casadi_copy(w112, 114, res[2]+21);
  /* #68: output[2][4] = @7 */
  if (res[2]) casadi_copy(w007, 135, res[2]+135);
  /* #69: output[2][5] = @11 */
  if (res[2]) casadi_copy(w011, 135, res[2]+270);
  /* #70: output[2][6] = @13 */
  if (res[2]) casadi_copy(w013, 135, res[2]+405);
  /* #71: output[2][7] = @15 */
  if (res[2]) casadi_copy(w015, 135, res[2]+540);
  /* #72: output[2][8] = @17 */
  if (res[2]) casadi_copy(w017, 135, res[2]+675);
  /* #73: output[2][9] = @19 */
  if (res[2]) casadi_copy(w019, 135, res[2]+810);
  /* #74: output[2][10] = @21 */
  if (res[2]) casadi_copy(w021, 135, res[2]+945);
  /* #75: output[2][11] = @23 */
  if (res[2]) casadi_copy(w023, 135, res[2]+1080);
  /* #76: output[2][12] = @25 */
  if (res[2]) casadi_copy(w025, 135, res[2]+1215);
  /* #77: output[2][13] = @27 */
  if (res[2]) casadi_copy(w027, 135, res[2]+1350);
  /* #78: output[2][14] = @29 */
  if (res[2]) casadi_copy(w029, 135, res[2]+1485);
  /* #79: output[2][15] = @31 */
  if (res[2]) casadi_copy(w031, 135, res[2]+1620);
  /* #80: output[2][16] = @33 */
  if (res[2]) casadi_copy(w033, 135, res[2]+1755);
  /* #81: output[2][17] = @35 */
  if (res[2]) casadi_copy(w035, 135, res[2]+1890);
  /* #82: output[2][18] = @37 */
  if (res[2]) casadi_copy(w037, 135, res[2]+2025);
  /* #83: output[2][19] = @39 */
  if (res[2]) casadi_copy(w039, 135, res[2]+2160);
  /* #84: output[2][20] = @41 */
  if (res[2]) casadi_copy(w041, 135, res[2]+2295);
  /* #85: output[2][21] = @43 */
  if (res[2]) casadi_copy(w043, 135, res[2]+2430);
  /* #86: output[2][22] = @45 */
  if (res[2]) casadi_copy(w045, 135, res[2]+2565);
  /* #87: output[2][23] = @47 */
  if (res[2]) casadi_copy(w047, 135, res[2]+2700);
  /* #88: output[2][24] = @49 */
  if (res[2]) casadi_copy(w049, 135, res[2]+2835);
  /* #89: output[2][25] = @51 */
  if (res[2]) casadi_copy(w051, 135, res[2]+2970);
  /* #90: output[2][26] = @53 */
  if (res[2]) casadi_copy(w053, 135, res[2]+3105);
  /* #91: output[2][27] = @55 */
  if (res[2]) casadi_copy(w055, 135, res[2]+3240);
  /* #92: output[2][28] = @57 */
  if (res[2]) casadi_copy(w057, 135, res[2]+3375);
  /* #93: output[2][29] = @59 */
  if (res[2]) casadi_copy(w059, 135, res[2]+3510);
  /* #94: output[2][30] = @61 */
  if (res[2]) casadi_copy(w061, 135, res[2]+3645);
  /* #95: output[2][31] = @63 */
  if (res[2]) casadi_copy(w063, 135, res[2]+3780);
  /* #96: output[2][32] = @65 */
  if (res[2]) casadi_copy(w065, 135, res[2]+3915);
  /* #97: output[2][33] = @67 */
  if (res[2]) casadi_copy(w067, 135, res[2]+4050);
  /* #98: output[2][34] = @69 */
  if (res[2]) casadi_copy(w069, 135, res[2]+4185);
  /* #99: output[2][35] = @71 */
  if (res[2]) casadi_copy(w071, 135, res[2]+4320);
  /* #100: output[2][36] = @73 */
  if (res[2]) casadi_copy(w073, 135, res[2]+4455);
  /* #101: output[2][37] = @75 */
  if (res[2]) casadi_copy(w075, 135, res[2]+4590);
  /* #102: output[2][38] = @77 */
  if (res[2]) casadi_copy(w077, 135, res[2]+4725);
  /* #103: output[2][39] = @79 */
  if (res[2]) casadi_copy(w079, 135, res[2]+4860);
  /* #104: output[2][40] = @81 */
  if (res[2]) casadi_copy(w081, 135, res[2]+4995);
  /* #105: output[2][41] = @83 */
  if (res[2]) casadi_copy(w083, 135, res[2]+5130);
  /* #106: output[2][42] = @85 */
  if (res[2]) casadi_copy(w085, 135, res[2]+5265);
  /* #107: output[2][43] = @87 */
  if (res[2]) casadi_copy(w087, 135, res[2]+5400);
  /* #108: output[2][44] = @89 */
  if (res[2]) casadi_copy(w089, 135, res[2]+5535);
  /* #109: output[2][45] = @91 */
  if (res[2]) casadi_copy(w091, 135, res[2]+5670);
  /* #110: output[2][46] = @93 */
  if (res[2]) casadi_copy(w093, 135, res[2]+5805);
  /* #111: output[2][47] = @95 */
  if (res[2]) casadi_copy(w095, 135, res[2]+5940);
  /* #112: output[2][48] = @97 */
  if (res[2]) casadi_copy(w097, 135, res[2]+6075);
  /* #113: output[2][49] = @99 */
  if (res[2]) casadi_copy(w099, 135, res[2]+6210);
  /* #114: output[2][50] = @101 */
  if (res[2]) casadi_copy(w101, 135, res[2]+6345);
  /* #115: output[2][51] = @103 */
  if (res[2]) casadi_copy(w103, 135, res[2]+6480);
  /* #116: output[2][52] = @105 */
  if (res[2]) casadi_copy(w105, 135, res[2]+6615);
  /* #117: @114 = @110' */
  for (i=0, rr=w114, cs=w110; i<4; ++i) for (j=0; j<10; ++j) rr[i+j*4] = *cs++;
  /* #118: @110 = @111' */
  for (i=0, rr=w110, cs=w111; i<4; ++i) for (j=0; j<10; ++j) rr[i+j*4] = *cs++;
  /* #119: @115 = @113' */
  for (i=0, rr=w115, cs=w113; i<4; ++i) for (j=0; j<114; ++j) rr[i+j*4] = *cs++;
  /* #120: @116 = horzcat(@114, @110, @115) */
  rr=w116;
  for (i=0, cs=w114; i<40; ++i) *rr++ = *cs++;
  for (i=0, cs=w110; i<40; ++i) *rr++ = *cs++;
  for (i=0, cs=w115; i<456; ++i) *rr++ = *cs++;
  /* #121: @117 = @116' */
  for (i=0, rr=w117, cs=w116; i<134; ++i) for (j=0; j<4; ++j) rr[i+j*134] = *cs++;
  /* #122: output[3][0] = @117 */
  casadi_copy(w117, 536, res[3]);
  /* #123: output[3][1] = @8 */
  if (res[3]) casadi_copy(w008, 536, res[3]+536);
  /* #124: output[3][2] = @12 */
  if (res[3]) casadi_copy(w012, 536, res[3]+1072);
  /* #125: output[3][3] = @14 */
  if (res[3]) casadi_copy(w014, 536, res[3]+1608);
  /* #126: output[3][4] = @16 */
  if (res[3]) casadi_copy(w016, 536, res[3]+2144);
  /* #127: output[3][5] = @18 */
  if (res[3]) casadi_copy(w018, 536, res[3]+2680);
  /* #128: output[3][6] = @20 */
  if (res[3]) casadi_copy(w020, 536, res[3]+3216);
  /* #129: output[3][7] = @22 */
  if (res[3]) casadi_copy(w022, 536, res[3]+3752);
  /* #130: output[3][8] = @24 */
  if (res[3]) casadi_copy(w024, 536, res[3]+4288);
  /* #131: output[3][9] = @26 */
  if (res[3]) casadi_copy(w026, 536, res[3]+4824);
  /* #132: output[3][10] = @28 */
  if (res[3]) casadi_copy(w028, 536, res[3]+5360);
  /* #133: output[3][11] = @30 */
  if (res[3]) casadi_copy(w030, 536, res[3]+5896);
  /* #134: output[3][12] = @32 */
  if (res[3]) casadi_copy(w032, 536, res[3]+6432);
  /* #135: output[3][13] = @34 */
  if (res[3]) casadi_copy(w034, 536, res[3]+6968);
  /* #136: output[3][14] = @36 */
  if (res[3]) casadi_copy(w036, 536, res[3]+7504);
  /* #137: output[3][15] = @38 */
  if (res[3]) casadi_copy(w038, 536, res[3]+8040);
  /* #138: output[3][16] = @40 */
  if (res[3]) casadi_copy(w040, 536, res[3]+8576);
  /* #139: output[3][17] = @42 */
  if (res[3]) casadi_copy(w042, 536, res[3]+9112);
  /* #140: output[3][18] = @44 */
  if (res[3]) casadi_copy(w044, 536, res[3]+9648);
  /* #141: output[3][19] = @46 */
  if (res[3]) casadi_copy(w046, 536, res[3]+10184);
  /* #142: output[3][20] = @48 */
  if (res[3]) casadi_copy(w048, 536, res[3]+10720);
  /* #143: output[3][21] = @50 */
  if (res[3]) casadi_copy(w050, 536, res[3]+11256);
  /* #144: output[3][22] = @52 */
  if (res[3]) casadi_copy(w052, 536, res[3]+11792);
  /* #145: output[3][23] = @54 */
  if (res[3]) casadi_copy(w054, 536, res[3]+12328);
  /* #146: output[3][24] = @56 */
  if (res[3]) casadi_copy(w056, 536, res[3]+12864);
  /* #147: output[3][25] = @58 */
  if (res[3]) casadi_copy(w058, 536, res[3]+13400);
  /* #148: output[3][26] = @60 */
  if (res[3]) casadi_copy(w060, 536, res[3]+13936);
  /* #149: output[3][27] = @62 */
  if (res[3]) casadi_copy(w062, 536, res[3]+14472);
  /* #150: output[3][28] = @64 */
  if (res[3]) casadi_copy(w064, 536, res[3]+15008);
  /* #151: output[3][29] = @66 */
  if (res[3]) casadi_copy(w066, 536, res[3]+15544);
  /* #152: output[3][30] = @68 */
  if (res[3]) casadi_copy(w068, 536, res[3]+16080);
  /* #153: output[3][31] = @70 */
  if (res[3]) casadi_copy(w070, 536, res[3]+16616);
  /* #154: output[3][32] = @72 */
  if (res[3]) casadi_copy(w072, 536, res[3]+17152);
  /* #155: output[3][33] = @74 */
  if (res[3]) casadi_copy(w074, 536, res[3]+17688);
  /* #156: output[3][34] = @76 */
  if (res[3]) casadi_copy(w076, 536, res[3]+18224);
  /* #157: output[3][35] = @78 */
  if (res[3]) casadi_copy(w078, 536, res[3]+18760);
  /* #158: output[3][36] = @80 */
  if (res[3]) casadi_copy(w080, 536, res[3]+19296);
  /* #159: output[3][37] = @82 */
  if (res[3]) casadi_copy(w082, 536, res[3]+19832);
  /* #160: output[3][38] = @84 */
  if (res[3]) casadi_copy(w084, 536, res[3]+20368);
  /* #161: output[3][39] = @86 */
  if (res[3]) casadi_copy(w086, 536, res[3]+20904);
  /* #162: output[3][40] = @88 */
  if (res[3]) casadi_copy(w088, 536, res[3]+21440);
  /* #163: output[3][41] = @90 */
  if (res[3]) casadi_copy(w090, 536, res[3]+21976);
  /* #164: output[3][42] = @92 */
  if (res[3]) casadi_copy(w092, 536, res[3]+22512);
  /* #165: output[3][43] = @94 */
  if (res[3]) casadi_copy(w094, 536, res[3]+23048);
  /* #166: output[3][44] = @96 */
  if (res[3]) casadi_copy(w096, 536, res[3]+23584);
  /* #167: output[3][45] = @98 */
  if (res[3]) casadi_copy(w098, 536, res[3]+24120);
  /* #168: output[3][46] = @100 */
  if (res[3]) casadi_copy(w100, 536, res[3]+24656);
  /* #169: output[3][47] = @102 */
  if (res[3]) casadi_copy(w102, 536, res[3]+25192);
  /* #170: output[3][48] = @104 */
  if (res[3]) casadi_copy(w104, 536, res[3]+25728);
  /* #171: output[3][49] = @106 */
  if (res[3]) casadi_copy(w106, 536, res[3]+26264);
  return 0;
}

CASADI_SYMBOL_EXPORT int tangent_chunk_zhai_50(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f23(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int tangent_chunk_zhai_50_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void tangent_chunk_zhai_50_release(int mem) {
}

CASADI_SYMBOL_EXPORT void tangent_chunk_zhai_50_incref(void) {
}

CASADI_SYMBOL_EXPORT void tangent_chunk_zhai_50_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int tangent_chunk_zhai_50_n_in(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_int tangent_chunk_zhai_50_n_out(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_real tangent_chunk_zhai_50_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* tangent_chunk_zhai_50_name_in(casadi_int i) {
  switch (i) {
    case 0: return "carry";
    case 1: return "tangent";
    case 2: return "dt";
    case 3: return "parameters";
    case 4: return "dparameters";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* tangent_chunk_zhai_50_name_out(casadi_int i) {
  switch (i) {
    case 0: return "carry_end";
    case 1: return "tangent_end";
    case 2: return "samples";
    case 3: return "sample_tangents";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* tangent_chunk_zhai_50_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s7;
    case 1: return casadi_s8;
    case 2: return casadi_s1;
    case 3: return casadi_s2;
    case 4: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* tangent_chunk_zhai_50_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s7;
    case 1: return casadi_s8;
    case 2: return casadi_s9;
    case 3: return casadi_s10;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int tangent_chunk_zhai_50_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 47;
  if (sz_res) *sz_res = 22;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 42991;
  return 0;
}

CASADI_SYMBOL_EXPORT int tangent_chunk_zhai_50_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 47*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 22*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 42991*sizeof(casadi_real);
  return 0;
}

/* tangent_steps_zhai_2:(carry[31],tangent[30x4],dt,parameters[65],dparameters[65x4])->(carry_next[31],tangent_next[30x4]) */
static int casadi_f32(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *w0=w+1414, *w1=w+1445, w2, *w5=w+1565, *w6=w+1596;
  const casadi_real **arg1=arg+5, *wr0, *wr1, *wr3, *wr4;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  wr1 = arg[1] ? arg[1] : casadi_zeros;
  /* #2: @2 = input[2][0] */
  w2 = arg[2] ? arg[2][0] : 0;
  /* #3: @3 = input[3][0] */
  wr3 = arg[3] ? arg[3] : casadi_zeros;
  /* #4: @4 = input[4][0] */
  wr4 = arg[4] ? arg[4] : casadi_zeros;
  /* #5: {@5, @6} = tangent_step_zhai(@0, @1, @2, @3, @4) */
  arg1[0]=wr0;
  arg1[1]=wr1;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w5;
  res1[1]=w6;
  if (casadi_f2(arg1, res1, iw, w, 0)) return 1;
  /* #6: {@0, @1} = tangent_step_zhai(@5, @6, @2, @3, @4) */
  arg1[0]=w5;
  arg1[1]=w6;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w0;
  res1[1]=w1;
  if (casadi_f2(arg1, res1, iw, w, 0)) return 1;
  /* #7: output[0][0] = @0 */
  casadi_copy(w0, 31, res[0]);
  /* #8: output[1][0] = @1 */
  casadi_copy(w1, 120, res[1]);
  return 0;
}

/* tangent_steps_zhai_4:(carry[31],tangent[30x4],dt,parameters[65],dparameters[65x4])->(carry_next[31],tangent_next[30x4]) */
static int casadi_f33(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *w0=w+2042, *w1=w+2073, w2, *w5=w+2193, *w6=w+2224;
  const casadi_real **arg1=arg+5, *wr0, *wr1, *wr3, *wr4;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  wr1 = arg[1] ? arg[1] : casadi_zeros;
  /* #2: @2 = input[2][0] */
  w2 = arg[2] ? arg[2][0] : 0;
  /* #3: @3 = input[3][0] */
  wr3 = arg[3] ? arg[3] : casadi_zeros;
  /* #4: @4 = input[4][0] */
  wr4 = arg[4] ? arg[4] : casadi_zeros;
  /* #5: {@5, @6} = tangent_step_zhai(@0, @1, @2, @3, @4) */
  arg1[0]=wr0;
  arg1[1]=wr1;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w5;
  res1[1]=w6;
  if (casadi_f2(arg1, res1, iw, w, 0)) return 1;
  /* #6: {@0, @1} = tangent_step_zhai(@5, @6, @2, @3, @4) */
  arg1[0]=w5;
  arg1[1]=w6;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w0;
  res1[1]=w1;
  if (casadi_f2(arg1, res1, iw, w, 0)) return 1;
  /* #7: {@5, @6} = tangent_steps_zhai_2(@0, @1, @2, @3, @4) */
  arg1[0]=w0;
  arg1[1]=w1;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w5;
  res1[1]=w6;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #8: output[0][0] = @5 */
  casadi_copy(w5, 31, res[0]);
  /* #9: output[1][0] = @6 */
  casadi_copy(w6, 120, res[1]);
  return 0;
}

/* tangent_steps_zhai_8:(carry[31],tangent[30x4],dt,parameters[65],dparameters[65x4])->(carry_next[31],tangent_next[30x4]) */
static int casadi_f34(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *w0=w+2670, *w1=w+2701, w2, *w5=w+2821, *w6=w+2852;
  const casadi_real **arg1=arg+5, *wr0, *wr1, *wr3, *wr4;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  wr1 = arg[1] ? arg[1] : casadi_zeros;
  /* #2: @2 = input[2][0] */
  w2 = arg[2] ? arg[2][0] : 0;
  /* #3: @3 = input[3][0] */
  wr3 = arg[3] ? arg[3] : casadi_zeros;
  /* #4: @4 = input[4][0] */
  wr4 = arg[4] ? arg[4] : casadi_zeros;
  /* #5: {@5, @6} = tangent_step_zhai(@0, @1, @2, @3, @4) */
  arg1[0]=wr0;
  arg1[1]=wr1;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w5;
  res1[1]=w6;
  if (casadi_f2(arg1, res1, iw, w, 0)) return 1;
  /* #6: {@0, @1} = tangent_step_zhai(@5, @6, @2, @3, @4) */
  arg1[0]=w5;
  arg1[1]=w6;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w0;
  res1[1]=w1;
  if (casadi_f2(arg1, res1, iw, w, 0)) return 1;
  /* #7: {@5, @6} = tangent_steps_zhai_2(@0, @1, @2, @3, @4) */
  arg1[0]=w0;
  arg1[1]=w1;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w5;
  res1[1]=w6;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #8: {@0, @1} = tangent_steps_zhai_4(@5, @6, @2, @3, @4) */
  arg1[0]=w5;
  arg1[1]=w6;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w0;
  res1[1]=w1;
  if (casadi_f33(arg1, res1, iw, w, 0)) return 1;
  /* #9: output[0][0] = @0 */
  casadi_copy(w0, 31, res[0]);
  /* #10: output[1][0] = @1 */
  casadi_copy(w1, 120, res[1]);
  return 0;
}

/* tangent_steps_zhai_16:(carry[31],tangent[30x4],dt,parameters[65],dparameters[65x4])->(carry_next[31],tangent_next[30x4]) */
static int casadi_f35(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *w0=w+3298, *w1=w+3329, w2, *w5=w+3449, *w6=w+3480;
  const casadi_real **arg1=arg+5, *wr0, *wr1, *wr3, *wr4;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  wr1 = arg[1] ? arg[1] : casadi_zeros;
  /* #2: @2 = input[2][0] */
  w2 = arg[2] ? arg[2][0] : 0;
  /* #3: @3 = input[3][0] */
  wr3 = arg[3] ? arg[3] : casadi_zeros;
  /* #4: @4 = input[4][0] */
  wr4 = arg[4] ? arg[4] : casadi_zeros;
  /* #5: {@5, @6} = tangent_step_zhai(@0, @1, @2, @3, @4) */
  arg1[0]=wr0;
  arg1[1]=wr1;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w5;
  res1[1]=w6;
  if (casadi_f2(arg1, res1, iw, w, 0)) return 1;
  /* #6: {@0, @1} = tangent_step_zhai(@5, @6, @2, @3, @4) */
  arg1[0]=w5;
  arg1[1]=w6;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w0;
  res1[1]=w1;
  if (casadi_f2(arg1, res1, iw, w, 0)) return 1;
  /* #7: {@5, @6} = tangent_steps_zhai_2(@0, @1, @2, @3, @4) */
  arg1[0]=w0;
  arg1[1]=w1;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w5;
  res1[1]=w6;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #8: {@0, @1} = tangent_steps_zhai_4(@5, @6, @2, @3, @4) */
  arg1[0]=w5;
  arg1[1]=w6;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w0;
  res1[1]=w1;
  if (casadi_f33(arg1, res1, iw, w, 0)) return 1;
  /* #9: {@5, @6} = tangent_steps_zhai_8(@0, @1, @2, @3, @4) */
  arg1[0]=w0;
  arg1[1]=w1;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w5;
  res1[1]=w6;
  if (casadi_f34(arg1, res1, iw, w, 0)) return 1;
  /* #10: output[0][0] = @5 */
  casadi_copy(w5, 31, res[0]);
  /* #11: output[1][0] = @6 */
  casadi_copy(w6, 120, res[1]);
  return 0;
}

/* tangent_steps_zhai_32:(carry[31],tangent[30x4],dt,parameters[65],dparameters[65x4])->(carry_next[31],tangent_next[30x4]) */
static int casadi_f36(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *w0=w+3926, *w1=w+3957, w2, *w5=w+4077, *w6=w+4108;
  const casadi_real **arg1=arg+5, *wr0, *wr1, *wr3, *wr4;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  wr1 = arg[1] ? arg[1] : casadi_zeros;
  /* #2: @2 = input[2][0] */
  w2 = arg[2] ? arg[2][0] : 0;
  /* #3: @3 = input[3][0] */
  wr3 = arg[3] ? arg[3] : casadi_zeros;
  /* #4: @4 = input[4][0] */
  wr4 = arg[4] ? arg[4] : casadi_zeros;
  /* #5: {@5, @6} = tangent_step_zhai(@0, @1, @2, @3, @4) */
  arg1[0]=wr0;
  arg1[1]=wr1;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w5;
  res1[1]=w6;
  if (casadi_f2(arg1, res1, iw, w, 0)) return 1;
  /* #6: {@0, @1} = tangent_step_zhai(@5, @6, @2, @3, @4) */
  arg1[0]=w5;
  arg1[1]=w6;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w0;
  res1[1]=w1;
  if (casadi_f2(arg1, res1, iw, w, 0)) return 1;
  /* #7: {@5, @6} = tangent_steps_zhai_2(@0, @1, @2, @3, @4) */
  arg1[0]=w0;
  arg1[1]=w1;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w5;
  res1[1]=w6;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #8: {@0, @1} = tangent_steps_zhai_4(@5, @6, @2, @3, @4) */
  arg1[0]=w5;
  arg1[1]=w6;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w0;
  res1[1]=w1;
  if (casadi_f33(arg1, res1, iw, w, 0)) return 1;
  /* #9: {@5, @6} = tangent_steps_zhai_8(@0, @1, @2, @3, @4) */
  arg1[0]=w0;
  arg1[1]=w1;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w5;
  res1[1]=w6;
  if (casadi_f34(arg1, res1, iw, w, 0)) return 1;
  /* #10: {@0, @1} = tangent_steps_zhai_16(@5, @6, @2, @3, @4) */
  arg1[0]=w5;
  arg1[1]=w6;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w0;
  res1[1]=w1;
  if (casadi_f35(arg1, res1, iw, w, 0)) return 1;
  /* #11: output[0][0] = @0 */
  casadi_copy(w0, 31, res[0]);
  /* #12: output[1][0] = @1 */
  casadi_copy(w1, 120, res[1]);
  return 0;
}

/* tangent_steps_zhai_100:(carry[31],tangent[30x4],dt,parameters[65],dparameters[65x4])->(carry_next[31],tangent_next[30x4]) */
static int casadi_f31(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real **res1=res+2, *w0=w+4554, *w1=w+4585, w2, *w5=w+4705, *w6=w+4736;
  const casadi_real **arg1=arg+5, *wr0, *wr1, *wr3, *wr4;
  /* #0: @0 = input[0][0] */
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  wr1 = arg[1] ? arg[1] : casadi_zeros;
  /* #2: @2 = input[2][0] */
  w2 = arg[2] ? arg[2][0] : 0;
  /* #3: @3 = input[3][0] */
  wr3 = arg[3] ? arg[3] : casadi_zeros;
  /* #4: @4 = input[4][0] */
  wr4 = arg[4] ? arg[4] : casadi_zeros;
  /* #5: {@5, @6} = tangent_step_zhai(@0, @1, @2, @3, @4) */
  arg1[0]=wr0;
  arg1[1]=wr1;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w5;
  res1[1]=w6;
  if (casadi_f2(arg1, res1, iw, w, 0)) return 1;
  /* #6: {@0, @1} = tangent_step_zhai(@5, @6, @2, @3, @4) */
  arg1[0]=w5;
  arg1[1]=w6;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w0;
  res1[1]=w1;
  if (casadi_f2(arg1, res1, iw, w, 0)) return 1;
  /* #7: {@5, @6} = tangent_steps_zhai_2(@0, @1, @2, @3, @4) */
  arg1[0]=w0;
  arg1[1]=w1;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w5;
  res1[1]=w6;
  if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
  /* #8: {@0, @1} = tangent_steps_zhai_4(@5, @6, @2, @3, @4) */
  arg1[0]=w5;
  arg1[1]=w6;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w0;
  res1[1]=w1;
  if (casadi_f33(arg1, res1, iw, w, 0)) return 1;
  /* #9: {@5, @6} = tangent_steps_zhai_8(@0, @1, @2, @3, @4) */
  arg1[0]=w0;
  arg1[1]=w1;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w5;
  res1[1]=w6;
  if (casadi_f34(arg1, res1, iw, w, 0)) return 1;
  /* #10: {@0, @1} = tangent_steps_zhai_16(@5, @6, @2, @3, @4) */
  arg1[0]=w5;
  arg1[1]=w6;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w0;
  res1[1]=w1;
  if (casadi_f35(arg1, res1, iw, w, 0)) return 1;
  /* #11: {@5, @6} = tangent_steps_zhai_32(@0, @1, @2, @3, @4) */
  arg1[0]=w0;
  arg1[1]=w1;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w5;
  res1[1]=w6;
  if (casadi_f36(arg1, res1, iw, w, 0)) return 1;
  /* #12: {@0, @1} = tangent_steps_zhai_32(@5, @6, @2, @3, @4) */
  arg1[0]=w5;
  arg1[1]=w6;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w0;
  res1[1]=w1;
  if (casadi_f36(arg1, res1, iw, w, 0)) return 1;
  /* #13: {@5, @6} = tangent_steps_zhai_4(@0, @1, @2, @3, @4) */
  arg1[0]=w0;
  arg1[1]=w1;
  arg1[2]=(&w2);
  arg1[3]=wr3;
  arg1[4]=wr4;
  res1[0]=w5;
  res1[1]=w6;
  if (casadi_f33(arg1, res1, iw, w, 0)) return 1;
  /* #14: output[0][0] = @5 */
  casadi_copy(w5, 31, res[0]);
  /* #15: output[1][0] = @6 */
  casadi_copy(w6, 120, res[1]);
  return 0;
}

/* tangent_sample_zhai_100:(carry[31],tangent[30x4],dt,parameters[65],dparameters[65x4])->(carry_next[31],tangent_next[30x4],row[135],row_tangent[134x4]) */
static int casadi_f37(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i, j;
  casadi_real **res1=res+4, *rr, w02, *w05=w+5182, *w06=w+5213, w07, *w08=w+5333, *w09=w+5343, *w10=w+5353, *w11=w+5393, *w12=w+5433, *w13=w+5547;
  casadi_real *w14=w+6003, *w15=w+6043, *w16=w+6499, *w17=w+7035;
  const casadi_real **arg1=arg+5, *cs, *ct, *wr00, *wr01, *wr03, *wr04;
  /* #0: @0 = input[0][0] */
  wr00 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  wr01 = arg[1] ? arg[1] : casadi_zeros;
  /* #2: @2 = input[2][0] */
  w02 = arg[2] ? arg[2][0] : 0;
  /* #3: @3 = input[3][0] */
  wr03 = arg[3] ? arg[3] : casadi_zeros;
  /* #4: @4 = input[4][0] */
  wr04 = arg[4] ? arg[4] : casadi_zeros;
  /* #5: {@5, @6} = tangent_steps_zhai_100(@0, @1, @2, @3, @4) */
  arg1[0]=wr00;
  arg1[1]=wr01;
  arg1[2]=(&w02);
  arg1[3]=wr03;
  arg1[4]=wr04;
  res1[0]=w05;
  res1[1]=w06;
  if (casadi_f31(arg1, res1, iw, w, 0)) return 1;
  /* #6: output[0][0] = @5 */
  casadi_copy(w05, 31, res[0]);
  /* #7: output[1][0] = @6 */
  casadi_copy(w06, 120, res[1]);
  /* #8: @7 = @5[30] */
  for (rr=(&w07), cs=w05+30; cs!=w05+31; cs+=1) *rr++ = *cs;
  /* #9: @7 = (@7*@2) */
  w07 *= w02;
  /* #10: output[2][0] = @7 */
  if (res[2]) res[2][0] = w07;
  /* #11: @8 = @5[:10] */
  for (rr=w08, cs=w05+0; cs!=w05+10; cs+=1) *rr++ = *cs;
  /* #12: output[2][1] = @8 */
  if (res[2]) casadi_copy(w08, 10, res[2]+1);
  /* #13: @9 = @5[10:20] */
  for (rr=w09, cs=w05+10; cs!=w05+20; cs+=1) *rr++ = *cs;
  /* #14: output[2][2] = @9 */
  if (res[2]) casadi_copy(w09, 10, res[2]+11);
  /* #15: @10 = @6[:120:30;:10] */
  for (rr=w10, cs=w06+0; cs!=w06+120; cs+=30) for (ct=cs+0; ct!=cs+10; ct+=1) *rr++ = *ct;
  /* #16: @11 = @6[:120:30;10:20] */
  for (rr=w11, cs=w06+0; cs!=w06+120; cs+=30) for (ct=cs+10; ct!=cs+20; ct+=1) *rr++ = *ct;
  /* #17: {@12, @13} = outputs_tangent(@8, @9, @7, @3, @10, @11, @4) */
  arg1[0]=w08;
  arg1[1]=w09;
  arg1[2]=(&w07);
  arg1[3]=wr03;
  arg1[4]=w10;
  arg1[5]=w11;
  arg1[6]=wr04;
  res1[0]=w12;
  res1[1]=w13;
  if (casadi_f1(arg1, res1, iw, w, 0)) return 1;
  /* #18: output[2][3] = @12 */
  if (res[2]) casadi_copy(w12, 114, res[2]+21);
  /* #19: @14 = @10' */
  for (i=0, rr=w14, cs=w10; i<4; ++i) for (j=0; j<10; ++j) rr[i+j*4] = *cs++;
  /* #20: @10 = @11' */
  for (i=0, rr=w10, cs=w11; i<4; ++i) for (j=0; j<10; ++j) rr[i+j*4] = *cs++;
  /* #21: @15 = @13' */
  for (i=0, rr=w15, cs=w13; i<4; ++i) for (j=0; j<114; ++j) rr[i+j*4] = *cs++;
  /* #22: @16 = horzcat(@14, @10, @15) */
  rr=w16;
  for (i=0, cs=w14; i<40; ++i) *rr++ = *cs++;
  for (i=0, cs=w10; i<40; ++i) *rr++ = *cs++;
  for (i=0, cs=w15; i<456; ++i) *rr++ = *cs++;
  /* #23: @17 = @16' */
  for (i=0, rr=w17, cs=w16; i<134; ++i) for (j=0; j<4; ++j) rr[i+j*134] = *cs++;
  /* #24: output[3][0] = @17 */
  casadi_copy(w17, 536, res[3]);
  return 0;
}

/* tangent_chunk_zhai_100:(carry[31],tangent[30x4],dt,parameters[65],dparameters[65x4])->(carry_end[31],tangent_end[30x4],samples[135x50],sample_tangents[134x200]) */
static int casadi_f30(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i, j;
  casadi_real **res1=res+4, *rr, *w000=w+8049, *w001=w+8080, w002, *w005=w+8200, *w006=w+8231, *w007=w+8351, *w008=w+8486, *w009=w+9022, *w010=w+9053, *w011=w+9173;
  casadi_real *w012=w+9308, *w013=w+9844, *w014=w+9979, *w015=w+10515, *w016=w+10650, *w017=w+11186, *w018=w+11321, *w019=w+11857, *w020=w+11992, *w021=w+12528, *w022=w+12663, *w023=w+13199;
  casadi_real *w024=w+13334, *w025=w+13870, *w026=w+14005, *w027=w+14541, *w028=w+14676, *w029=w+15212, *w030=w+15347, *w031=w+15883, *w032=w+16018, *w033=w+16554, *w034=w+16689, *w035=w+17225;
  casadi_real *w036=w+17360, *w037=w+17896, *w038=w+18031, *w039=w+18567, *w040=w+18702, *w041=w+19238, *w042=w+19373, *w043=w+19909, *w044=w+20044, *w045=w+20580, *w046=w+20715, *w047=w+21251;
  casadi_real *w048=w+21386, *w049=w+21922, *w050=w+22057, *w051=w+22593, *w052=w+22728, *w053=w+23264, *w054=w+23399, *w055=w+23935, *w056=w+24070, *w057=w+24606, *w058=w+24741, *w059=w+25277;
  casadi_real *w060=w+25412, *w061=w+25948, *w062=w+26083, *w063=w+26619, *w064=w+26754, *w065=w+27290, *w066=w+27425, *w067=w+27961, *w068=w+28096, *w069=w+28632, *w070=w+28767, *w071=w+29303;
  casadi_real *w072=w+29438, *w073=w+29974, *w074=w+30109, *w075=w+30645, *w076=w+30780, *w077=w+31316, *w078=w+31451, *w079=w+31987, *w080=w+32122, *w081=w+32658, *w082=w+32793, *w083=w+33329;
  casadi_real *w084=w+33464, *w085=w+34000, *w086=w+34135, *w087=w+34671, *w088=w+34806, *w089=w+35342, *w090=w+35477, *w091=w+36013, *w092=w+36148, *w093=w+36684, *w094=w+36819, *w095=w+37355;
  casadi_real *w096=w+37490, *w097=w+38026, *w098=w+38161, *w099=w+38697, *w100=w+38832, *w101=w+39368, *w102=w+39503, *w103=w+40039, *w104=w+40174, *w105=w+40710, *w106=w+40845, w107;
  casadi_real *w108=w+41381, *w109=w+41391, *w110=w+41401, *w111=w+41441, *w112=w+41481, *w113=w+41595, *w114=w+42051, *w115=w+42091, *w116=w+42547, *w117=w+43083;
  const casadi_real **arg1=arg+5, *cs, *ct, *wr000, *wr001, *wr003, *wr004;
  /* #0: @0 = input[0][0] */
  wr000 = arg[0] ? arg[0] : casadi_zeros;
  /* #1: @1 = input[1][0] */
  wr001 = arg[1] ? arg[1] : casadi_zeros;
  /* #2: @2 = input[2][0] */
  w002 = arg[2] ? arg[2][0] : 0;
  /* #3: @3 = input[3][0] */
  wr003 = arg[3] ? arg[3] : casadi_zeros;
  /* #4: @4 = input[4][0] */
  wr004 = arg[4] ? arg[4] : casadi_zeros;
  /* #5: {@5, @6} = tangent_steps_zhai_100(@0, @1, @2, @3, @4) */
  arg1[0]=wr000;
  arg1[1]=wr001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w005;
  res1[1]=w006;
  if (casadi_f31(arg1, res1, iw, w, 0)) return 1;
  /* #6: {@0, @1, @7, @8} = tangent_sample_zhai_100(@5, @6, @2, @3, @4) */
  arg1[0]=w005;
  arg1[1]=w006;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w007;
  res1[3]=w008;
  if (casadi_f37(arg1, res1, iw, w, 0)) return 1;
  /* #7: {@9, @10, @11, @12} = tangent_sample_zhai_100(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w011;
  res1[3]=w012;
  if (casadi_f37(arg1, res1, iw, w, 0)) return 1;
  /* #8: {@0, @1, @13, @14} = tangent_sample_zhai_100(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w013;
  res1[3]=w014;
  if (casadi_f37(arg1, res1, iw, w, 0)) return 1;
  /* #9: {@9, @10, @15, @16} = tangent_sample_zhai_100(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w015;
  res1[3]=w016;
  if (casadi_f37(arg1, res1, iw, w, 0)) return 1;
  /* #10: {@0, @1, @17, @18} = tangent_sample_zhai_100(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w017;
  res1[3]=w018;
  if (casadi_f37(arg1, res1, iw, w, 0)) return 1;
  /* #11: {@9, @10, @19, @20} = tangent_sample_zhai_100(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w019;
  res1[3]=w020;
  if (casadi_f37(arg1, res1, iw, w, 0)) return 1;
  /* #12: {@0, @1, @21, @22} = tangent_sample_zhai_100(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w021;
  res1[3]=w022;
  if (casadi_f37(arg1, res1, iw, w, 0)) return 1;
  /* #13: {@9, @10, @23, @24} = tangent_sample_zhai_100(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w023;
  res1[3]=w024;
  if (casadi_f37(arg1, res1, iw, w, 0)) return 1;
  /* #14: {@0, @1, @25, @26} = tangent_sample_zhai_100(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w025;
  res1[3]=w026;
  if (casadi_f37(arg1, res1, iw, w, 0)) return 1;
  /* #15: {@9, @10, @27, @28} = tangent_sample_zhai_100(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w027;
  res1[3]=w028;
  if (casadi_f37(arg1, res1, iw, w, 0)) return 1;
  /* #16: {@0, @1, @29, @30} = tangent_sample_zhai_100(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w029;
  res1[3]=w030;
  if (casadi_f37(arg1, res1, iw, w, 0)) return 1;
  /* #17: {@9, @10, @31, @32} = tangent_sample_zhai_100(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w031;
  res1[3]=w032;
  if (casadi_f37(arg1, res1, iw, w, 0)) return 1;
  /* #18: {@0, @1, @33, @34} = tangent_sample_zhai_100(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w033;
  res1[3]=w034;
  if (casadi_f37(arg1, res1, iw, w, 0)) return 1;
  /* #19: {@9, @10, @35, @36} = tangent_sample_zhai_100(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w035;
  res1[3]=w036;
  if (casadi_f37(arg1, res1, iw, w, 0)) return 1;
  /* #20: {@0, @1, @37, @38} = tangent_sample_zhai_100(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w037;
  res1[3]=w038;
  if (casadi_f37(arg1, res1, iw, w, 0)) return 1;
  /* #21: {@9, @10, @39, @40} = tangent_sample_zhai_100(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w039;
  res1[3]=w040;
  if (casadi_f37(arg1, res1, iw, w, 0)) return 1;
  /* #22: {@0, @1, @41, @42} = tangent_sample_zhai_100(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w041;
  res1[3]=w042;
  if (casadi_f37(arg1, res1, iw, w, 0)) return 1;
  /* #23: {@9, @10, @43, @44} = tangent_sample_zhai_100(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w043;
  res1[3]=w044;
  if (casadi_f37(arg1, res1, iw, w, 0)) return 1;
  /* #24: {@0, @1, @45, @46} = tangent_sample_zhai_100(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w045;
  res1[3]=w046;
  if (casadi_f37(arg1, res1, iw, w, 0)) return 1;
  /* #25: {@9, @10, @47, @48} = tangent_sample_zhai_100(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w047;
  res1[3]=w048;
  if (casadi_f37(arg1, res1, iw, w, 0)) return 1;
  /* #26: {@0, @1, @49, @50} = tangent_sample_zhai_100(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w049;
  res1[3]=w050;
  if (casadi_f37(arg1, res1, iw, w, 0)) return 1;
  /* #27: {@9, @10, @51, @52} = tangent_sample_zhai_100(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w051;
  res1[3]=w052;
  if (casadi_f37(arg1, res1, iw, w, 0)) return 1;
  /* #28: {@0, @1, @53, @54} = tangent_sample_zhai_100(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w053;
  res1[3]=w054;
  if (casadi_f37(arg1, res1, iw, w, 0)) return 1;
  /* #29: {@9, @10, @55, @56} = tangent_sample_zhai_100(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w055;
  res1[3]=w056;
  if (casadi_f37(arg1, res1, iw, w, 0)) return 1;
  /* #30: {@0, @1, @57, @58} = tangent_sample_zhai_100(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w057;
  res1[3]=w058;
  if (casadi_f37(arg1, res1, iw, w, 0)) return 1;
  /* #31: {@9, @10, @59, @60} = tangent_sample_zhai_100(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w059;
  res1[3]=w060;
  if (casadi_f37(arg1, res1, iw, w, 0)) return 1;
  /* #32: {@0, @1, @61, @62} = tangent_sample_zhai_100(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w061;
  res1[3]=w062;
  if (casadi_f37(arg1, res1, iw, w, 0)) return 1;
  /* #33: {@9, @10, @63, @64} = tangent_sample_zhai_100(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w063;
  res1[3]=w064;
  if (casadi_f37(arg1, res1, iw, w, 0)) return 1;
  /* #34: {@0, @1, @65, @66} = tangent_sample_zhai_100(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w065;
  res1[3]=w066;
  if (casadi_f37(arg1, res1, iw, w, 0)) return 1;
  /* #35: {@9, @10, @67, @68} = tangent_sample_zhai_100(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w067;
  res1[3]=w068;
  if (casadi_f37(arg1, res1, iw, w, 0)) return 1;
  /* #36: {@0, @1, @69, @70} = tangent_sample_zhai_100(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w069;
  res1[3]=w070;
  if (casadi_f37(arg1, res1, iw, w, 0)) return 1;
  /* #37: {@9, @10, @71, @72} = tangent_sample_zhai_100(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w071;
  res1[3]=w072;
  if (casadi_f37(arg1, res1, iw, w, 0)) return 1;
  /* #38: {@0, @1, @73, @74} = tangent_sample_zhai_100(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w073;
  res1[3]=w074;
  if (casadi_f37(arg1, res1, iw, w, 0)) return 1;
  /* #39: {@9, @10, @75, @76} = tangent_sample_zhai_100(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w075;
  res1[3]=w076;
  if (casadi_f37(arg1, res1, iw, w, 0)) return 1;
  /* #40: {@0, @1, @77, @78} = tangent_sample_zhai_100(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w077;
  res1[3]=w078;
  if (casadi_f37(arg1, res1, iw, w, 0)) return 1;
  /* #41: {@9, @10, @79, @80} = tangent_sample_zhai_100(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w079;
  res1[3]=w080;
  if (casadi_f37(arg1, res1, iw, w, 0)) return 1;
  /* #42: {@0, @1, @81, @82} = tangent_sample_zhai_100(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w081;
  res1[3]=w082;
  if (casadi_f37(arg1, res1, iw, w, 0)) return 1;
  /* #43: {@9, @10, @83, @84} = tangent_sample_zhai_100(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w083;
  res1[3]=w084;
  if (casadi_f37(arg1, res1, iw, w, 0)) return 1;
  /* #44: {@0, @1, @85, @86} = tangent_sample_zhai_100(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w085;
  res1[3]=w086;
  if (casadi_f37(arg1, res1, iw, w, 0)) return 1;
  /* #45: {@9, @10, @87, @88} = tangent_sample_zhai_100(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w087;
  res1[3]=w088;
  if (casadi_f37(arg1, res1, iw, w, 0)) return 1;
  /* #46: {@0, @1, @89, @90} = tangent_sample_zhai_100(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w089;
  res1[3]=w090;
  if (casadi_f37(arg1, res1, iw, w, 0)) return 1;
  /* #47: {@9, @10, @91, @92} = tangent_sample_zhai_100(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w091;
  res1[3]=w092;
  if (casadi_f37(arg1, res1, iw, w, 0)) return 1;
  /* #48: {@0, @1, @93, @94} = tangent_sample_zhai_100(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w093;
  res1[3]=w094;
  if (casadi_f37(arg1, res1, iw, w, 0)) return 1;
  /* #49: {@9, @10, @95, @96} = tangent_sample_zhai_100(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w095;
  res1[3]=w096;
  if (casadi_f37(arg1, res1, iw, w, 0)) return 1;
  /* #50: {@0, @1, @97, @98} = tangent_sample_zhai_100(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w097;
  res1[3]=w098;
  if (casadi_f37(arg1, res1, iw, w, 0)) return 1;
  /* #51: {@9, @10, @99, @100} = tangent_sample_zhai_100(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w099;
  res1[3]=w100;
  if (casadi_f37(arg1, res1, iw, w, 0)) return 1;
  /* #52: {@0, @1, @101, @102} = tangent_sample_zhai_100(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w101;
  res1[3]=w102;
  if (casadi_f37(arg1, res1, iw, w, 0)) return 1;
  /* #53: {@9, @10, @103, @104} = tangent_sample_zhai_100(@0, @1, @2, @3, @4) */
  arg1[0]=w000;
  arg1[1]=w001;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w009;
  res1[1]=w010;
  res1[2]=w103;
  res1[3]=w104;
  if (casadi_f37(arg1, res1, iw, w, 0)) return 1;
  /* #54: {@0, @1, @105, @106} = tangent_sample_zhai_100(@9, @10, @2, @3, @4) */
  arg1[0]=w009;
  arg1[1]=w010;
  arg1[2]=(&w002);
  arg1[3]=wr003;
  arg1[4]=wr004;
  res1[0]=w000;
  res1[1]=w001;
  res1[2]=w105;
  res1[3]=w106;
  if (casadi_f37(arg1, res1, iw, w, 0)) return 1;
  /* #55: output[0][0] = @0 */
  casadi_copy(w000, 31, res[0]);
  /* #56: output[1][0] = @1 */
  casadi_copy(w001, 120, res[1]);
  /* #57: @107 = @5[30] */
  for (rr=(&w107), cs=w005+30; cs!=w005+31; cs+=1) *rr++ = *cs;
  /* #58: @107 = (@107*@2) */
  w107 *= w002;
  /* #59: output[2][0] = @107 */
  if (res[2]) res[2][0] = w107;
  /* #60: @108 = @5[:10] */
  for (rr=w108, cs=w005+0; cs!=w005+10; cs+=1) *rr++ = *cs;
  /* #61: output[2][1] = @108 */
  if (res[2]) casadi_copy(w108, 10, res[2]+1);
  /* #62: @109 = @5[10:20] */
  for (rr=w109, cs=w005+10; cs!=w005+20; cs+=1) *rr++ = *cs;
  /* #63: output[2][2] = @109 */
  if (res[2]) casadi_copy(w109, 10, res[2]+11);
  /* #64: @110 = @6[:120:30;:10] */
  for (rr=w110, cs=w006+0; cs!=w006+120; cs+=30) for (ct=cs+0; ct!=cs+10; ct+=1) *rr++ = *ct;
  /* #65: @111 = @6[:120:30;10:20] */
  for (rr=w111, cs=w006+0; cs!=w006+120; cs+=30) for (ct=cs+10; ct!=cs+20; ct+=1) *rr++ = *ct;
  /* #66: {@112, @113} = outputs_tangent(@108, @109, @107, @3, @110, @111, @4) */
  arg1[0]=w108;
  arg1[1]=w109;
  arg1[2]=(&w107);
  arg1[3]=wr003;
  arg1[4]=w110;
  arg1[5]=w111;
  arg1[6]=wr004;
  res1[0]=w112;
  res1[1]=w113;
  if (casadi_f1(arg1, res1, iw, w, 0)) return 1;
  /* #67: output[2][3] = @112 */
  if (res[2]) casadi_copy(w112, 114, res[2]+21);
  /* #68: output[2][4] = @7 */
  if (res[2]) casadi_copy(w007, 135, res[2]+135);
  /* #69: output[2][5] = @11 */
  if (res[2]) casadi_copy(w011, 135, res[2]+270);
  /* #70: output[2][6] = @13 */
  if (res[2]) casadi_copy(w013, 135, res[2]+405);
  /* #71: output[2][7] = @15 */
  if (res[2]) casadi_copy(w015, 135, res[2]+540);
  /* #72: output[2][8] = @17 */
  if (res[2]) casadi_copy(w017, 135, res[2]+675);
  /* #73: output[2][9] = @19 */
  if (res[2]) casadi_copy(w019, 135, res[2]+810);
  /* #74: output[2][10] = @21 */
  if (res[2]) casadi_copy(w021, 135, res[2]+945);
  /* #75: output[2][11] = @23 */
  if (res[2]) casadi_copy(w023, 135, res[2]+1080);
  /* #76: output[2][12] = @25 */
  if (res[2]) casadi_copy(w025, 135, res[2]+1215);
  /* #77: output[2][13] = @27 */
  if (res[2]) casadi_copy(w027, 135, res[2]+1350);
  /* #78: output[2][14] = @29 */
  if (res[2]) casadi_copy(w029, 135, res[2]+1485);
  /* #79: output[2][15] = @31 */
  if (res[2]) casadi_copy(w031, 135, res[2]+1620);
  /* #80: output[2][16] = @33 */
  if (res[2]) casadi_copy(w033, 135, res[2]+1755);
  /* #81: output[2][17] = @35 */
  if (res[2]) casadi_copy(w035, 135, res[2]+1890);
  /* #82: output[2][18] = @37 */
  if (res[2]) casadi_copy(w037, 135, res[2]+2025);
  /* #83: output[2][19] = @39 */
  if (res[2]) casadi_copy(w039, 135, res[2]+2160);
  /* #84: output[2][20] = @41 */
  if (res[2]) casadi_copy(w041, 135, res[2]+2295);
  /* #85: output[2][21] = @43 */
  if (res[2]) casadi_copy(w043, 135, res[2]+2430);
  /* #86: output[2][22] = @45 */
  if (res[2]) casadi_copy(w045, 135, res[2]+2565);
  /* #87: output[2][23] = @47 */
  if (res[2]) casadi_copy(w047, 135, res[2]+2700);
  /* #88: output[2][24] = @49 */
  if (res[2]) casadi_copy(w049, 135, res[2]+2835);
  /* #89: output[2][25] = @51 */
  if (res[2]) casadi_copy(w051, 135, res[2]+2970);
  /* #90: output[2][26] = @53 */
  if (res[2]) casadi_copy(w053, 135, res[2]+3105);
  /* #91: output[2][27] = @55 */
  if (res[2]) casadi_copy(w055, 135, res[2]+3240);
  /* #92: output[2][28] = @57 */
  if (res[2]) casadi_copy(w057, 135, res[2]+3375);
  /* #93: output[2][29] = @59 */
  if (res[2]) casadi_copy(w059, 135, res[2]+3510);
  /* #94: output[2][30] = @61 */
  if (res[2]) casadi_copy(w061, 135, res[2]+3645);
  /* #95: output[2][31] = @63 */
  if (res[2]) casadi_copy(w063, 135, res[2]+3780);
  /* #96: output[2][32] = @65 */
  if (res[2]) casadi_copy(w065, 135, res[2]+3915);
  /* #97: output[2][33] = @67 */
  if (res[2]) casadi_copy(w067, 135, res[2]+4050);
  /* #98: output[2][34] = @69 */
  if (res[2]) casadi_copy(w069, 135, res[2]+4185);
  /* #99: output[2][35] = @71 */
  if (res[2]) casadi_copy(w071, 135, res[2]+4320);
  /* #100: output[2][36] = @73 */
  if (res[2]) casadi_copy(w073, 135, res[2]+4455);
  /* #101: output[2][37] = @75 */
  if (res[2]) casadi_copy(w075, 135, res[2]+4590);
  /* #102: output[2][38] = @77 */
  if (res[2]) casadi_copy(w077, 135, res[2]+4725);
  /* #103: output[2][39] = @79 */
  if (res[2]) casadi_copy(w079, 135, res[2]+4860);
  /* #104: output[2][40] = @81 */
  if (res[2]) casadi_copy(w081, 135, res[2]+4995);
  /* #105: output[2][41] = @83 */
  if (res[2]) casadi_copy(w083, 135, res[2]+5130);
  /* #106: output[2][42] = @85 */
  if (res[2]) casadi_copy(w085, 135, res[2]+5265);
  /* #107: output[2][43] = @87 */
  if (res[2]) casadi_copy(w087, 135, res[2]+5400);
  /* #108: output[2][44] = @89 */
  if (res[2]) casadi_copy(w089, 135, res[2]+5535);
  /* #109: output[2][45] = @91 */
  if (res[2]) casadi_copy(w091, 135, res[2]+5670);
  /* #110: output[2][46] = @93 */
  if (res[2]) casadi_copy(w093, 135, res[2]+5805);
  /* #111: output[2][47] = @95 */
  if (res[2]) casadi_copy(w095, 135, res[2]+5940);
  /* #112: output[2][48] = @97 */
  if (res[2]) casadi_copy(w097, 135, res[2]+6075);
  /* #113: output[2][49] = @99 */
  if (res[2]) casadi_copy(w099, 135, res[2]+6210);
  /* #114: output[2][50] = @101 */
  if (res[2]) casadi_copy(w101, 135, res[2]+6345);
  /* #115: output[2][51] = @103 */
  if (res[2]) casadi_copy(w103, 135, res[2]+6480);
  /* #116: output[2][52] = @105 */
  if (res[2]) casadi_copy(w105, 135, res[2]+6615);
  /* #117: @114 = @110' */
  for (i=0, rr=w114, cs=w110; i<4; ++i) for (j=0; j<10; ++j) rr[i+j*4] = *cs++;
  /* #118: @110 = @111' */
  for (i=0, rr=w110, cs=w111; i<4; ++i) for (j=0; j<10; ++j) rr[i+j*4] = *cs++;
  /* #119: @115 = @113' */
  for (i=0, rr=w115, cs=w113; i<4; ++i) for (j=0; j<114; ++j) rr[i+j*4] = *cs++;
  /* #120: @116 = horzcat(@114, @110, @115) */
  rr=w116;
  for (i=0, cs=w114; i<40; ++i) *rr++ = *cs++;
  for (i=0, cs=w110; i<40; ++i) *rr++ = *cs++;
  for (i=0, cs=w115; i<456; ++i) *rr++ = *cs++;
  /* #121: @117 = @116' */
  for (i=0, rr=w117, cs=w116; i<134; ++i) for (j=0; j<4; ++j) rr[i+j*134] = *cs++;
  /* #122: output[3][0] = @117 */
  casadi_copy(w117, 536, res[3]);
  /* #123: output[3][1] = @8 */
  if (res[3]) casadi_copy(w008, 536, res[3]+536);
  /* #124: output[3][2] = @12 */
  if (res[3]) casadi_copy(w012, 536, res[3]+1072);
  /* #125: output[3][3] = @14 */
  if (res[3]) casadi_copy(w014, 536, res[3]+1608);
  /* #126: output[3][4] = @16 */
  if (res[3]) casadi_copy(w016, 536, res[3]+2144);
  /* #127: output[3][5] = @18 */
  if (res[3]) casadi_copy(w018, 536, res[3]+2680);
  /* #128: output[3][6] = @20 */
  if (res[3]) casadi_copy(w020, 536, res[3]+3216);
  /* #129: output[3][7] = @22 */
  if (res[3]) casadi_copy(w022, 536, res[3]+3752);
  /* #130: output[3][8] = @24 */
  if (res[3]) casadi_copy(w024, 536, res[3]+4288);
  /* #131: output[3][9] = @26 */
  if (res[3]) casadi_copy(w026, 536, res[3]+4824);
  /* #132: output[3][10] = @28 */
  if (res[3]) casadi_copy(w028, 536, res[3]+5360);
  /* #133: output[3][11] = @30 */
  if (res[3]) casadi_copy(w030, 536, res[3]+5896);
  /* #134: output[3][12] = @32 */
  if (res[3]) casadi_copy(w032, 536, res[3]+6432);
  /* #135: output[3][13] = @34 */
  if (res[3]) casadi_copy(w034, 536, res[3]+6968);
  /* #136: output[3][14] = @36 */
  if (res[3]) casadi_copy(w036, 536, res[3]+7504);
  /* #137: output[3][15] = @38 */
  if (res[3]) casadi_copy(w038, 536, res[3]+8040);
  /* #138: output[3][16] = @40 */
  if (res[3]) casadi_copy(w040, 536, res[3]+8576);
  /* #139: output[3][17] = @42 */
  if (res[3]) casadi_copy(w042, 536, res[3]+9112);
  /* #140: output[3][18] = @44 */
  if (res[3]) casadi_copy(w044, 536, res[3]+9648);
  /* #141: output[3][19] = @46 */
  if (res[3]) casadi_copy(w046, 536, res[3]+10184);
  /* #142: output[3][20] = @48 */
  if (res[3]) casadi_copy(w048, 536, res[3]+10720);
  /* #143: output[3][21] = @50 */
  if (res[3]) casadi_copy(w050, 536, res[3]+11256);
  /* #144: output[3][22] = @52 */
  if (res[3]) casadi_copy(w052, 536, res[3]+11792);
  /* #145: output[3][23] = @54 */
  if (res[3]) casadi_copy(w054, 536, res[3]+12328);
  /* #146: output[3][24] = @56 */
  if (res[3]) casadi_copy(w056, 536, res[3]+12864);
  /* #147: output[3][25] = @58 */
  if (res[3]) casadi_copy(w058, 536, res[3]+13400);
  /* #148: output[3][26] = @60 */
  if (res[3]) casadi_copy(w060, 536, res[3]+13936);
  /* #149: output[3][27] = @62 */
  if (res[3]) casadi_copy(w062, 536, res[3]+14472);
  /* #150: output[3][28] = @64 */
  if (res[3]) casadi_copy(w064, 536, res[3]+15008);
  /* #151: output[3][29] = @66 */
  if (res[3]) casadi_copy(w066, 536, res[3]+15544);
  /* #152: output[3][30] = @68 */
  if (res[3]) casadi_copy(w068, 536, res[3]+16080);
  /* #153: output[3][31] = @70 */
  if (res[3]) casadi_copy(w070, 536, res[3]+16616);
  /* #154: output[3][32] = @72 */
  if (res[3]) casadi_copy(w072, 536, res[3]+17152);
  /* #155: output[3][33] = @74 */
  if (res[3]) casadi_copy(w074, 536, res[3]+17688);
  /* #156: output[3][34] = @76 */
  if (res[3]) casadi_copy(w076, 536, res[3]+18224);
  /* #157: output[3][35] = @78 */
  if (res[3]) casadi_copy(w078, 536, res[3]+18760);
  /* #158: output[3][36] = @80 */
  if (res[3]) casadi_copy(w080, 536, res[3]+19296);
  /* #159: output[3][37] = @82 */
  if (res[3]) casadi_copy(w082, 536, res[3]+19832);
  /* #160: output[3][38] = @84 */
  if (res[3]) casadi_copy(w084, 536, res[3]+20368);
  /* #161: output[3][39] = @86 */
  if (res[3]) casadi_copy(w086, 536, res[3]+20904);
  /* #162: output[3][40] = @88 */
  if (res[3]) casadi_copy(w088, 536, res[3]+21440);
  /* #163: output[3][41] = @90 */
  if (res[3]) casadi_copy(w090, 536, res[3]+21976);
  /* #164: output[3][42] = @92 */
  if (res[3]) casadi_copy(w092, 536, res[3]+22512);
  /* #165: output[3][43] = @94 */
  if (res[3]) casadi_copy(w094, 536, res[3]+23048);
  /* #166: output[3][44] = @96 */
  if (res[3]) casadi_copy(w096, 536, res[3]+23584);
  /* #167: output[3][45] = @98 */
  if (res[3]) casadi_copy(w098, 536, res[3]+24120);
  /* #168: output[3][46] = @100 */
  if (res[3]) casadi_copy(w100, 536, res[3]+24656);
  /* #169: output[3][47] = @102 */
  if (res[3]) casadi_copy(w102, 536, res[3]+25192);
  /* #170: output[3][48] = @104 */
  if (res[3]) casadi_copy(w104, 536, res[3]+25728);
  /* #171: output[3][49] = @106 */
  if (res[3]) casadi_copy(w106, 536, res[3]+26264);
  return 0;
}

CASADI_SYMBOL_EXPORT int tangent_chunk_zhai_100(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f30(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int tangent_chunk_zhai_100_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void tangent_chunk_zhai_100_release(int mem) {
}

CASADI_SYMBOL_EXPORT void tangent_chunk_zhai_100_incref(void) {
}

CASADI_SYMBOL_EXPORT void tangent_chunk_zhai_100_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int tangent_chunk_zhai_100_n_in(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_int tangent_chunk_zhai_100_n_out(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_real tangent_chunk_zhai_100_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* tangent_chunk_zhai_100_name_in(casadi_int i) {
  switch (i) {
    case 0: return "carry";
    case 1: return "tangent";
    case 2: return "dt";
    case 3: return "parameters";
    case 4: return "dparameters";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* tangent_chunk_zhai_100_name_out(casadi_int i) {
  switch (i) {
    case 0: return "carry_end";
    case 1: return "tangent_end";
    case 2: return "samples";
    case 3: return "sample_tangents";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* tangent_chunk_zhai_100_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s7;
    case 1: return casadi_s8;
    case 2: return casadi_s1;
    case 3: return casadi_s2;
    case 4: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* tangent_chunk_zhai_100_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s7;
    case 1: return casadi_s8;
    case 2: return casadi_s9;
    case 3: return casadi_s10;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int tangent_chunk_zhai_100_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 52;
  if (sz_res) *sz_res = 24;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 43619;
  return 0;
}

CASADI_SYMBOL_EXPORT int tangent_chunk_zhai_100_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 52*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 24*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 43619*sizeof(casadi_real);
  return 0;
}


#ifdef __cplusplus
} /* extern "C" */
#endif
