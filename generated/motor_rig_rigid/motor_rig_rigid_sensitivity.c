/* tmdyn generated model: motor_rig_rigid
 * Traction motor on a test rig, rigid rotor, shaft and bearing rings (the paper's RM)
 * symbolic source digest 63f56aae7809375449de22da80ee643c65abbc4eaf2b5198aca658fbc25d0ff9, CasADi 3.8.2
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
 *   then the excitation table (if any) and the time step [s] (manifest parameter_vector)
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
 *   acceleration_tangent(q[10, 1], q_dot[10, 1], time[1, 1], parameters[66, 1], dq[10, 4], dq_dot[10, 4], dparameters[65, 4]) -> (q_ddot[10, 1], dq_ddot[10, 4])
 *       q_ddot and its forward derivative along m directions (dq, dq_dot, dparameters); the excitation table gets no tangent
 *   outputs_tangent(q[10, 1], q_dot[10, 1], time[1, 1], parameters[66, 1], dq[10, 4], dq_dot[10, 4], dparameters[65, 4]) -> (y[114, 1], dy[114, 4])
 *       y and its forward derivative along m directions (dq, dq_dot, dparameters); the excitation table gets no tangent
 *   tangent_step_zhai(carry[31, 1], tangent[30, 4], dt[1, 1], parameters[66, 1], dparameters[65, 4]) -> (carry_next[31, 1], tangent_next[30, 4])
 *       One Zhai step of the carry and of its tangent [dq; dq_dot; da_prev] (m columns)
 *   tangent_chunk_zhai_1(carry[31, 1], tangent[30, 4], dt[1, 1], parameters[66, 1], dparameters[65, 4]) -> (carry_end[31, 1], tangent_end[30, 4], samples[135, 50], sample_tangents[134, 200])
 *       1 tangent Zhai steps per sample, 50 samples: rows [time; q; q_dot; y] and their tangents [dq; dq_dot; dy], m columns per sample
 *   tangent_chunk_zhai_<d> for every d in the manifest: same signature as tangent_chunk_zhai_1
 *   (at the end of this file, written by symbolic/lane_tangent.py: vector forward mode, the m
 *   directions in one vector; runtime/compiler.py adds its VECTOR_FLAGS where the CPU has them)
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
#define casadi_f2 CASADI_PREFIX(f2)
#define casadi_fabs CASADI_PREFIX(fabs)
#define casadi_fmax CASADI_PREFIX(fmax)
#define casadi_fmin CASADI_PREFIX(fmin)
#define casadi_s0 CASADI_PREFIX(s0)
#define casadi_s1 CASADI_PREFIX(s1)
#define casadi_s2 CASADI_PREFIX(s2)
#define casadi_s3 CASADI_PREFIX(s3)
#define casadi_s4 CASADI_PREFIX(s4)
#define casadi_s5 CASADI_PREFIX(s5)
#define casadi_s6 CASADI_PREFIX(s6)
#define casadi_s7 CASADI_PREFIX(s7)
#define casadi_s8 CASADI_PREFIX(s8)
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

casadi_real casadi_fmin(casadi_real x, casadi_real y) {
/* Pre-c99 compatibility */
#if __STDC_VERSION__ < 199901L
  return x<y ? x : y;
#else
  return fmin(x, y);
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
CASADI_SYMBOL_EXPORT void motor_rig_rigid_sensitivity_casadi_version(int* major, int* minor, int* patch) {
  *major = 3;
  *minor = 8;
  *patch = 2;
}
CASADI_SYMBOL_EXPORT int motor_rig_rigid_sensitivity_casadi_int_size(void) { return (int) sizeof(casadi_int); }
CASADI_SYMBOL_EXPORT int motor_rig_rigid_sensitivity_casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {10, 1, 1};
static const casadi_int casadi_s1[3] = {1, 1, 1};
static const casadi_int casadi_s2[3] = {66, 1, 1};
static const casadi_int casadi_s3[3] = {10, 4, 1};
static const casadi_int casadi_s4[3] = {65, 4, 1};
static const casadi_int casadi_s5[3] = {114, 1, 1};
static const casadi_int casadi_s6[3] = {114, 4, 1};
static const casadi_int casadi_s7[3] = {31, 1, 1};
static const casadi_int casadi_s8[3] = {30, 4, 1};

static const casadi_real casadi_zeros[260] = 
  {0.};

/* acceleration_tangent:(q[10],q_dot[10],time,parameters[66],dq[10x4],dq_dot[10x4],dparameters[65x4])->(q_ddot[10],dq_ddot[10x4]) */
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
  casadi_real a564, a565, a566, a567, a568, a569, a570, a571, a572, a573, a574, a575;
  casadi_real a576, a577, a578, a579, a580, a581, a582, a583, a584, a585, a586, a587;
  casadi_real a588, a589, a590, a591, a592, a593, a594, a595, a596, a597, a598, a599;
  casadi_real a600, a601, a602, a603, a604, a605, a606, a607, a608, a609, a610, a611;
  casadi_real a612, a613, a614, a615, a616, a617, a618, a619, a620, a621, a622, a623;
  casadi_real a624, a625, a626;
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
  a264=(a263*a028);
  a262=(a262+a264);
  a265=sin(a262);
  a266=(a261*a265);
  a254=(a254-a266);
  a266=(a046*a257);
  a040=(a040+a266);
  a258=cos(a258);
  a266=(a040*a258);
  a254=(a254-a266);
  a267=casadi_fmax(a007,a254);
  a268=(a007<a267);
  a269=arg[3]? arg[3][54] : 0;
  a270=arg[1]? arg[1][9] : 0;
  a271=(a270*a248);
  a272=(a271*a250);
  a272=(a272/a252);
  a273=(a066*a257);
  a059=(a059-a273);
  a273=(a059*a259);
  a274=(a272+a273);
  a275=arg[1]? arg[1][1] : 0;
  a276=arg[1]? arg[1][2] : 0;
  a277=(a276*a257);
  a277=(a275+a277);
  a278=(a277*a258);
  a274=(a274-a278);
  a279=(a269*a274);
  a280=(-a279);
  a280=(a268?a280:0);
  a281=arg[3]? arg[3][65] : 0;
  a282=casadi_fabs(a263);
  a283=(a281*a282);
  a284=3.1415926535897931e+00;
  a283=(a283/a284);
  a283=(a007<a283);
  a285=arg[3]? arg[3][51] : 0;
  a286=arg[3]? arg[3][52] : 0;
  a287=(a286-a285);
  a288=(a007==a028);
  a289=-1.;
  a290=arg[3]? arg[3][53] : 0;
  a291=arg[3]? arg[3][57] : 0;
  a292=(a290-a291);
  a293=(a008*a252);
  a294=(a293*a026);
  a294=(a294*a028);
  a294=(a294/a284);
  a292=(a292+a294);
  a295=(a025*a252);
  a295=(a295*a026);
  a295=(a295*a028);
  a295=(a295/a284);
  a296=(a291+a295);
  a296=floor(a296);
  a292=(a292+a296);
  a297=9.9999999999999998e-201;
  a281=(a025*a281);
  a282=(a281*a282);
  a282=(a282/a284);
  a298=casadi_fmax(a297,a282);
  a299=casadi_fmin(a029,a298);
  a292=(a292/a299);
  a300=casadi_fmax(a289,a292);
  a301=casadi_fmin(a029,a300);
  a302=(2.*a301);
  a303=casadi_fabs(a301);
  a304=(a303*a301);
  a302=(a302-a304);
  a304=casadi_fmax(a007,a302);
  a305=(a294-a291);
  a305=(a305+a296);
  a305=(a305/a299);
  a306=casadi_fmax(a289,a305);
  a307=casadi_fmin(a029,a306);
  a308=(2.*a307);
  a309=casadi_fabs(a307);
  a310=(a309*a307);
  a308=(a308-a310);
  a310=casadi_fmax(a007,a308);
  a311=(a029-a291);
  a311=(a311+a294);
  a311=(a311+a296);
  a311=(a311/a299);
  a312=casadi_fmax(a289,a311);
  a313=casadi_fmin(a029,a312);
  a314=(2.*a313);
  a315=casadi_fabs(a313);
  a316=(a315*a313);
  a314=(a314-a316);
  a316=casadi_fmax(a007,a314);
  a310=(a310+a316);
  a316=(a289-a291);
  a316=(a316+a294);
  a316=(a316+a296);
  a316=(a316/a299);
  a317=casadi_fmax(a289,a316);
  a318=casadi_fmin(a029,a317);
  a319=(2.*a318);
  a320=casadi_fabs(a318);
  a321=(a320*a318);
  a319=(a319-a321);
  a321=casadi_fmax(a007,a319);
  a310=(a310+a321);
  a304=(a304-a310);
  a310=(a289+a290);
  a310=(a310-a291);
  a310=(a310+a294);
  a310=(a310+a296);
  a310=(a310/a299);
  a321=casadi_fmax(a289,a310);
  a322=casadi_fmin(a029,a321);
  a323=(2.*a322);
  a324=casadi_fabs(a322);
  a325=(a324*a322);
  a323=(a323-a325);
  a325=casadi_fmax(a007,a323);
  a304=(a304+a325);
  a325=-2.;
  a325=(a325+a290);
  a325=(a325-a291);
  a325=(a325+a294);
  a325=(a325+a296);
  a325=(a325/a299);
  a294=casadi_fmax(a289,a325);
  a326=casadi_fmin(a029,a294);
  a327=(2.*a326);
  a328=casadi_fabs(a326);
  a329=(a328*a326);
  a327=(a327-a329);
  a329=casadi_fmax(a007,a327);
  a304=(a304+a329);
  a304=(a288?a304:0);
  a329=(!a288);
  a330=(a025*a309);
  a331=(a330*a307);
  a332=(a307+a313);
  a332=(a332+a318);
  a331=(a331-a332);
  a332=(a025*a315);
  a333=(a332*a313);
  a331=(a331+a333);
  a333=(a025*a320);
  a334=(a333*a318);
  a331=(a331+a334);
  a334=(a008*a303);
  a335=(a334*a301);
  a331=(a331+a335);
  a335=(a008*a324);
  a336=(a335*a322);
  a331=(a331+a336);
  a336=(a008*a328);
  a337=(a336*a326);
  a331=(a331+a337);
  a331=(a331+a301);
  a331=(a331+a322);
  a331=(a331+a326);
  a331=(a329?a331:0);
  a304=(a304+a331);
  a331=(a287*a304);
  a331=(a285+a331);
  a331=(a283?a331:0);
  a337=(!a283);
  a291=(a029+a291);
  a291=(a291-a296);
  a291=(a291+a295);
  a291=(a291<a290);
  a286=(a291?a286:0);
  a290=(!a291);
  a285=(a290?a285:0);
  a286=(a286+a285);
  a286=(a337?a286:0);
  a331=(a331+a286);
  a286=(a267*a331);
  a280=(a280-a286);
  a285=(a280*a259);
  a253=(a253+a255);
  a253=(a253+a251);
  a260=(a260-a253);
  a260=(a260+a266);
  a266=arg[3]? arg[3][62] : 0;
  a253=arg[3]? arg[3][63] : 0;
  a253=(a253+a264);
  a264=sin(a253);
  a255=(a266*a264);
  a260=(a260-a255);
  a255=casadi_fmax(a007,a260);
  a295=(a007<a255);
  a273=(a273-a272);
  a273=(a273+a278);
  a278=(a269*a273);
  a296=(a295?a278:0);
  a338=(a255*a331);
  a296=(a296+a338);
  a339=(a296*a259);
  a285=(a285-a339);
  a237=(a237+a285);
  a012=(a012+a246);
  a012=(a012-a020);
  a020=arg[3]? arg[3][15] : 0;
  a246=(a012*a020);
  a339=arg[3]? arg[3][9] : 0;
  a340=casadi_sq(a339);
  a341=casadi_sq(a012);
  a244=cos(a244);
  a342=(a243*a244);
  a343=(a045+a342);
  a344=(a048*a241);
  a343=(a343-a344);
  a345=casadi_sq(a343);
  a341=(a341+a345);
  a345=casadi_fmax(a340,a341);
  a345=sqrt(a345);
  a346=(a345-a339);
  a347=casadi_fmax(a007,a346);
  a348=(a246*a347);
  a348=(a348/a345);
  a349=(a343*a020);
  a350=arg[3]? arg[3][16] : 0;
  a351=(a349*a350);
  a352=(a351*a347);
  a353=casadi_sign(a026);
  a352=(a352*a353);
  a352=(a352/a345);
  a354=(a348+a352);
  a237=(a237-a354);
  a355=arg[3]? arg[3][10] : 0;
  a355=(a284*a355);
  a356=arg[3]? arg[3][11] : 0;
  a357=(a355*a356);
  a358=arg[3]? arg[3][12] : 0;
  a359=casadi_sq(a358);
  a360=(a357*a359);
  a361=arg[3]? arg[3][14] : 0;
  a360=(a360/a361);
  a362=4.;
  a363=(a360/a362);
  a364=(a361/a339);
  a365=casadi_sq(a364);
  a366=9.0249999999999997e-01;
  a367=(a341/a340);
  a368=(a366*a367);
  a369=casadi_fmax(a366,a367);
  a368=(a368/a369);
  a370=(a029-a368);
  a365=(a365/a370);
  a371=sqrt(a370);
  a372=(a029+a371);
  a373=(a365/a372);
  a374=(1./a372);
  a375=casadi_sq(a374);
  a376=(a368*a375);
  a377=casadi_sq(a376);
  a378=(a376+a377);
  a379=(a377*a376);
  a378=(a378+a379);
  a380=(a379*a376);
  a378=(a378+a380);
  a381=(a380*a376);
  a378=(a378+a381);
  a382=(a381*a376);
  a383=(a378+a382);
  a384=(a382*a376);
  a383=(a383+a384);
  a385=(a384*a376);
  a386=(a383+a385);
  a387=(a385*a376);
  a386=(a386+a387);
  a386=(a362*a386);
  a386=(a362+a386);
  a387=(a373*a386);
  a388=(a363*a387);
  a389=9.4999999999999996e-01;
  a390=sqrt(a369);
  a389=(a389/a390);
  a391=(a389*a012);
  a391=(a391/a339);
  a392=(a388*a391);
  a393=8.;
  a394=(a360/a393);
  a395=(a375/a372);
  a396=(a365*a395);
  a383=(a362*a383);
  a393=(a393+a383);
  a383=(a396*a393);
  a397=(a394*a383);
  a398=arg[3]? arg[3][13] : 0;
  a398=(2.*a398);
  a399=cos(a398);
  a400=(a397*a399);
  a401=(2.*a026);
  a402=(a401*a028);
  a402=(2.*a402);
  a403=sin(a402);
  a404=(a389*a343);
  a404=(a404/a339);
  a405=casadi_sq(a404);
  a406=casadi_sq(a391);
  a405=(a405-a406);
  a406=(a405*a404);
  a407=(a404*a391);
  a407=(2.*a407);
  a408=(a407*a391);
  a406=(a406-a408);
  a408=(a403*a406);
  a402=cos(a402);
  a409=(a405*a391);
  a410=(a407*a404);
  a409=(a409+a410);
  a410=(a402*a409);
  a408=(a408-a410);
  a410=(a400*a408);
  a392=(a392+a410);
  a398=sin(a398);
  a410=(a397*a398);
  a411=(a402*a406);
  a412=(a403*a409);
  a411=(a411+a412);
  a412=(a410*a411);
  a392=(a392-a412);
  a412=casadi_sq(a375);
  a412=(a412/a372);
  a413=(a365*a412);
  a414=12.;
  a378=(a362*a378);
  a414=(a414+a378);
  a378=(a413*a414);
  a415=(a394*a378);
  a416=(a415*a399);
  a417=(a406*a404);
  a418=(a409*a391);
  a417=(a417-a418);
  a418=(a417*a404);
  a419=(a406*a391);
  a420=(a409*a404);
  a419=(a419+a420);
  a420=(a419*a391);
  a418=(a418-a420);
  a420=(a403*a418);
  a421=(a417*a391);
  a422=(a419*a404);
  a421=(a421+a422);
  a422=(a402*a421);
  a420=(a420-a422);
  a422=(a416*a420);
  a392=(a392-a422);
  a422=(a415*a398);
  a423=(a402*a418);
  a424=(a403*a421);
  a423=(a423+a424);
  a424=(a422*a423);
  a392=(a392+a424);
  a392=(a392/a389);
  a237=(a237+a392);
  a237=(a237/a238);
  if (res[0]!=0) res[0][0]=a237;
  a424=(a056*a052);
  a425=arg[1]? arg[1][5] : 0;
  a275=(a275-a425);
  a426=(a043*a064);
  a427=(a275+a426);
  a428=(a276*a023);
  a427=(a427+a428);
  a428=arg[1]? arg[1][6] : 0;
  a429=(a428*a016);
  a427=(a427-a429);
  a429=(a058*a427);
  a424=(a424-a429);
  a429=(a072*a051);
  a424=(a424+a429);
  a429=(a085*a082);
  a424=(a424+a429);
  a429=(a091*a081);
  a424=(a424+a429);
  a429=(a104*a101);
  a424=(a424+a429);
  a429=(a110*a100);
  a424=(a424+a429);
  a429=(a117*a114);
  a424=(a424+a429);
  a429=(a124*a121);
  a424=(a424+a429);
  a429=(a131*a128);
  a424=(a424+a429);
  a429=(a133*a113);
  a424=(a424+a429);
  a429=(a135*a120);
  a424=(a424+a429);
  a429=(a137*a127);
  a424=(a424+a429);
  a429=(a006*a140);
  a430=(a429*a033);
  a424=(a424+a430);
  a430=(a145*a142);
  a431=(a430*a033);
  a424=(a424+a431);
  a431=(a165*a162);
  a432=(a015*a428);
  a275=(a275+a432);
  a275=(a275+a426);
  a426=(a022*a276);
  a275=(a275-a426);
  a426=(a167*a275);
  a431=(a431-a426);
  a426=(a171*a161);
  a431=(a431+a426);
  a426=(a181*a178);
  a431=(a431+a426);
  a426=(a186*a177);
  a431=(a431+a426);
  a426=(a196*a193);
  a431=(a431+a426);
  a426=(a201*a192);
  a431=(a431+a426);
  a426=(a208*a205);
  a431=(a431+a426);
  a426=(a215*a212);
  a431=(a431+a426);
  a426=(a222*a219);
  a431=(a431+a426);
  a426=(a224*a204);
  a431=(a431+a426);
  a426=(a226*a211);
  a431=(a431+a426);
  a426=(a228*a218);
  a431=(a431+a426);
  a426=(a149*a231);
  a432=(a426*a155);
  a431=(a431+a432);
  a432=(a235*a233);
  a433=(a432*a155);
  a431=(a431+a433);
  a433=(a424+a431);
  a045=(a045-a344);
  a045=(a045+a342);
  a342=(a240*a045);
  a433=(a433+a342);
  a342=(a296*a258);
  a344=(a280*a258);
  a342=(a342+a344);
  a433=(a433-a342);
  a344=(a246*a350);
  a434=(a344*a347);
  a434=(a434*a353);
  a434=(a434/a345);
  a435=(a349*a347);
  a435=(a435/a345);
  a436=(a434-a435);
  a433=(a433+a436);
  a437=(a388*a404);
  a438=(a400*a411);
  a437=(a437+a438);
  a438=(a410*a408);
  a437=(a437+a438);
  a438=(a416*a423);
  a437=(a437+a438);
  a438=(a422*a420);
  a437=(a437+a438);
  a437=(a437/a389);
  a433=(a433+a437);
  a438=arg[3]? arg[3][64] : 0;
  a439=(a438*a238);
  a433=(a433-a439);
  a433=(a433/a238);
  if (res[0]!=0) res[0][1]=a433;
  a439=(a424*a014);
  a440=(a014*a342);
  a440=(a439-a440);
  a441=(a342*a256);
  a440=(a440-a441);
  a441=(a424*a022);
  a440=(a440-a441);
  a441=(a431*a022);
  a440=(a440-a441);
  a441=(a342*a022);
  a440=(a440+a441);
  a441=arg[3]? arg[3][1] : 0;
  a442=(a441*a026);
  a443=(a442*a066);
  a440=(a440+a443);
  a443=arg[3]? arg[3][2] : 0;
  a440=(a440/a443);
  if (res[0]!=0) res[0][2]=a440;
  a444=(a057*a022);
  a445=(a166*a022);
  a444=(a444+a445);
  a445=(a285*a022);
  a444=(a444+a445);
  a445=(a057*a014);
  a444=(a444-a445);
  a446=(a014*a285);
  a444=(a444-a446);
  a446=(a285*a256);
  a444=(a444-a446);
  a446=(a441*a276);
  a447=(a446*a026);
  a444=(a444-a447);
  a444=(a444/a443);
  if (res[0]!=0) res[0][3]=a444;
  a447=arg[3]? arg[3][29] : 0;
  a448=(a060*a447);
  a449=arg[3]? arg[3][24] : 0;
  a450=(a011*a449);
  a451=(a166+a057);
  a451=(a451-a354);
  a451=(a392+a451);
  a450=(a450+a451);
  a448=(a448+a450);
  a450=arg[3]? arg[3][17] : 0;
  a448=(a448/a450);
  a451=(-a448);
  if (res[0]!=0) res[0][4]=a451;
  a451=arg[3]? arg[3][30] : 0;
  a452=(a425*a451);
  a453=arg[3]? arg[3][25] : 0;
  a454=(a041*a453);
  a455=(a438*a450);
  a456=(a431+a424);
  a456=(a436+a456);
  a456=(a437+a456);
  a455=(a455+a456);
  a454=(a454+a455);
  a452=(a452+a454);
  a452=(a452/a450);
  a454=(-a452);
  if (res[0]!=0) res[0][5]=a454;
  a454=(a424*a015);
  a455=(a431*a015);
  a454=(a454+a455);
  a455=(a015*a436);
  a454=(a454+a455);
  a455=(a015*a437);
  a454=(a454+a455);
  a454=(a454-a439);
  a439=arg[3]? arg[3][26] : 0;
  a455=(a048*a439);
  a454=(a454-a455);
  a455=arg[3]? arg[3][31] : 0;
  a456=(a428*a455);
  a454=(a454-a456);
  a456=(a022*a436);
  a454=(a454-a456);
  a456=(a022*a437);
  a454=(a454-a456);
  a456=arg[3]? arg[3][18] : 0;
  a454=(a454/a456);
  if (res[0]!=0) res[0][6]=a454;
  a457=(a424*a043);
  a458=arg[3]? arg[3][56] : 0;
  a457=(a457-a458);
  a459=(a431*a043);
  a457=(a457+a459);
  a459=(a043*a436);
  a457=(a457+a459);
  a459=(a043*a437);
  a457=(a457+a459);
  a459=(a057*a018);
  a457=(a457-a459);
  a459=(a166*a018);
  a457=(a457-a459);
  a459=(a018*a354);
  a457=(a457+a459);
  a459=(a018*a392);
  a457=(a457-a459);
  a459=arg[3]? arg[3][27] : 0;
  a460=(a019*a459);
  a457=(a457-a460);
  a460=arg[3]? arg[3][32] : 0;
  a461=(a064*a460);
  a457=(a457-a461);
  a461=arg[3]? arg[3][19] : 0;
  a457=(a457/a461);
  if (res[0]!=0) res[0][7]=a457;
  a462=(a022*a354);
  a445=(a445-a462);
  a462=(a022*a392);
  a445=(a445+a462);
  a462=(a057*a015);
  a445=(a445-a462);
  a462=(a166*a015);
  a445=(a445-a462);
  a462=(a015*a354);
  a445=(a445+a462);
  a462=(a015*a392);
  a445=(a445-a462);
  a462=arg[3]? arg[3][28] : 0;
  a463=(a013*a462);
  a445=(a445-a463);
  a463=arg[3]? arg[3][33] : 0;
  a464=(a062*a463);
  a445=(a445-a464);
  a464=arg[3]? arg[3][20] : 0;
  a445=(a445/a464);
  if (res[0]!=0) res[0][8]=a445;
  a465=(a248*a458);
  a465=(a465/a252);
  a279=(a268?a279:0);
  a279=(a279+a286);
  a278=(-a278);
  a278=(a295?a278:0);
  a279=(a279+a278);
  a279=(a279-a338);
  a338=(a248*a279);
  a278=(a338*a250);
  a278=(a278/a252);
  a286=(a465-a278);
  a466=arg[3]? arg[3][58] : 0;
  a286=(a286/a466);
  if (res[0]!=0) res[0][9]=a286;
  a467=arg[6]? arg[6][46] : 0;
  a468=(a000*a467);
  a469=(a005*a468);
  a470=-1.1111111111111116e-01;
  a003=pow(a003,a470);
  a003=(a004*a003);
  a471=arg[6]? arg[6][43] : 0;
  a471=(a003*a471);
  a472=(a002*a471);
  a469=(a469+a472);
  a472=(a055*a469);
  a473=1.1111111111111116e-01;
  a053=pow(a053,a473);
  a053=(a054*a053);
  a474=(a007<=a039);
  a039=(a039<=a007);
  a039=(a039+a474);
  a474=(a474/a039);
  a039=arg[6]? arg[6][40] : 0;
  a039=(a008*a039);
  a475=arg[4]? arg[4][0] : 0;
  a476=arg[4]? arg[4][4] : 0;
  a477=(a475-a476);
  a478=arg[4]? arg[4][8] : 0;
  a479=(a016*a478);
  a480=arg[6]? arg[6][4] : 0;
  a481=arg[6]? arg[6][23] : 0;
  a482=(a480-a481);
  a483=(a013*a482);
  a479=(a479+a483);
  a479=(a477+a479);
  a483=arg[6]? arg[6][22] : 0;
  a484=(a019*a483);
  a485=arg[4]? arg[4][7] : 0;
  a486=(a018*a485);
  a484=(a484+a486);
  a479=(a479-a484);
  a486=arg[4]? arg[4][3] : 0;
  a487=(a023*a486);
  a488=arg[6]? arg[6][5] : 0;
  a489=(a480-a488);
  a490=(a021*a489);
  a487=(a487+a490);
  a479=(a479-a487);
  a487=(a038*a479);
  a490=arg[6]? arg[6][3] : 0;
  a491=(a025*a490);
  a491=(a028*a491);
  a492=(a032*a491);
  a493=arg[6]? arg[6][41] : 0;
  a493=(a493/a031);
  a030=(a030/a031);
  a494=arg[6]? arg[6][42] : 0;
  a494=(a030*a494);
  a493=(a493-a494);
  a493=(a027*a493);
  a492=(a492-a493);
  a493=(a034*a492);
  a494=(a036*a493);
  a492=(a033*a492);
  a495=(a024*a492);
  a496=(a494-a495);
  a497=(a017*a496);
  a487=(a487+a497);
  a487=(a039+a487);
  a497=arg[4]? arg[4][1] : 0;
  a498=arg[4]? arg[4][5] : 0;
  a499=(a497-a498);
  a500=arg[6]? arg[6][21] : 0;
  a501=(a019*a500);
  a502=(a043*a485);
  a501=(a501+a502);
  a502=(a499+a501);
  a503=arg[4]? arg[4][2] : 0;
  a504=(a023*a503);
  a505=(a046*a489);
  a504=(a504+a505);
  a504=(a502+a504);
  a505=arg[4]? arg[4][6] : 0;
  a506=(a016*a505);
  a507=(a048*a482);
  a506=(a506+a507);
  a504=(a504-a506);
  a506=(a052*a504);
  a507=(a050*a493);
  a508=(a036*a492);
  a509=(a507-a508);
  a510=(a047*a509);
  a506=(a506+a510);
  a487=(a487+a506);
  a487=(a474*a487);
  a487=(a053*a487);
  a487=(a006*a487);
  a472=(a472+a487);
  a487=(a038*a472);
  a496=(a056*a496);
  a487=(a487+a496);
  a496=arg[6]? arg[6][45] : 0;
  a506=(a063*a496);
  a510=arg[5]? arg[5][0] : 0;
  a511=arg[5]? arg[5][4] : 0;
  a512=(a510-a511);
  a513=arg[5]? arg[5][8] : 0;
  a514=(a016*a513);
  a515=(a062*a482);
  a514=(a514+a515);
  a514=(a512+a514);
  a515=(a064*a483);
  a516=arg[5]? arg[5][7] : 0;
  a517=(a018*a516);
  a515=(a515+a517);
  a514=(a514-a515);
  a517=arg[5]? arg[5][3] : 0;
  a518=(a023*a517);
  a519=(a066*a489);
  a518=(a518+a519);
  a514=(a514-a518);
  a514=(a058*a514);
  a506=(a506+a514);
  a487=(a487-a506);
  a506=(a071*a469);
  a070=pow(a070,a473);
  a070=(a054*a070);
  a514=(a007<=a069);
  a069=(a069<=a007);
  a069=(a069+a514);
  a514=(a514/a069);
  a069=(a035*a479);
  a518=(a067*a493);
  a495=(a518-a495);
  a519=(a017*a495);
  a069=(a069+a519);
  a069=(a039+a069);
  a519=(a051*a504);
  a507=(a507+a508);
  a520=(a047*a507);
  a519=(a519+a520);
  a069=(a069+a519);
  a069=(a514*a069);
  a069=(a070*a069);
  a069=(a006*a069);
  a506=(a506+a069);
  a069=(a035*a506);
  a495=(a072*a495);
  a069=(a069+a495);
  a487=(a487+a069);
  a069=(a084*a469);
  a083=pow(a083,a473);
  a083=(a054*a083);
  a495=(a007<=a078);
  a078=(a078<=a007);
  a078=(a078+a495);
  a495=(a495/a078);
  a078=(a077*a479);
  a519=(a075*a493);
  a520=(a073*a492);
  a521=(a519-a520);
  a522=(a017*a521);
  a078=(a078+a522);
  a078=(a039+a078);
  a522=(a082*a504);
  a523=(a080*a493);
  a524=(a075*a492);
  a525=(a523-a524);
  a526=(a047*a525);
  a522=(a522+a526);
  a078=(a078+a522);
  a078=(a495*a078);
  a078=(a083*a078);
  a078=(a006*a078);
  a069=(a069+a078);
  a078=(a077*a069);
  a521=(a085*a521);
  a078=(a078+a521);
  a487=(a487+a078);
  a078=(a090*a469);
  a089=pow(a089,a473);
  a089=(a054*a089);
  a521=(a007<=a088);
  a088=(a088<=a007);
  a088=(a088+a521);
  a521=(a521/a088);
  a088=(a074*a479);
  a522=(a086*a493);
  a520=(a522-a520);
  a526=(a017*a520);
  a088=(a088+a526);
  a088=(a039+a088);
  a526=(a081*a504);
  a523=(a523+a524);
  a527=(a047*a523);
  a526=(a526+a527);
  a088=(a088+a526);
  a088=(a521*a088);
  a088=(a089*a088);
  a088=(a006*a088);
  a078=(a078+a088);
  a088=(a074*a078);
  a520=(a091*a520);
  a088=(a088+a520);
  a487=(a487+a088);
  a088=(a103*a469);
  a102=pow(a102,a473);
  a102=(a054*a102);
  a520=(a007<=a097);
  a097=(a097<=a007);
  a097=(a097+a520);
  a520=(a520/a097);
  a097=(a096*a479);
  a526=(a094*a493);
  a527=(a092*a492);
  a528=(a526-a527);
  a529=(a017*a528);
  a097=(a097+a529);
  a097=(a039+a097);
  a529=(a101*a504);
  a530=(a099*a493);
  a531=(a094*a492);
  a532=(a530-a531);
  a533=(a047*a532);
  a529=(a529+a533);
  a097=(a097+a529);
  a097=(a520*a097);
  a097=(a102*a097);
  a097=(a006*a097);
  a088=(a088+a097);
  a097=(a096*a088);
  a528=(a104*a528);
  a097=(a097+a528);
  a487=(a487+a097);
  a097=(a109*a469);
  a108=pow(a108,a473);
  a108=(a054*a108);
  a528=(a007<=a107);
  a107=(a107<=a007);
  a107=(a107+a528);
  a528=(a528/a107);
  a107=(a093*a479);
  a529=(a105*a493);
  a527=(a529-a527);
  a533=(a017*a527);
  a107=(a107+a533);
  a107=(a039+a107);
  a533=(a100*a504);
  a530=(a530+a531);
  a534=(a047*a530);
  a533=(a533+a534);
  a107=(a107+a533);
  a107=(a528*a107);
  a107=(a108*a107);
  a107=(a006*a107);
  a097=(a097+a107);
  a107=(a093*a097);
  a527=(a110*a527);
  a107=(a107+a527);
  a487=(a487+a107);
  a107=(a116*a469);
  a115=pow(a115,a473);
  a115=(a054*a115);
  a527=(a007<=a112);
  a112=(a112<=a007);
  a112=(a112+a527);
  a527=(a527/a112);
  a112=(a037*a479);
  a533=(a050*a492);
  a494=(a494-a533);
  a534=(a017*a494);
  a112=(a112+a534);
  a112=(a039+a112);
  a534=(a114*a504);
  a535=(a024*a493);
  a536=(a535-a508);
  a537=(a047*a536);
  a534=(a534+a537);
  a112=(a112+a534);
  a112=(a527*a112);
  a112=(a115*a112);
  a112=(a006*a112);
  a107=(a107+a112);
  a112=(a037*a107);
  a494=(a117*a494);
  a112=(a112+a494);
  a487=(a487+a112);
  a112=(a123*a469);
  a122=pow(a122,a473);
  a122=(a054*a122);
  a494=(a007<=a119);
  a119=(a119<=a007);
  a119=(a119+a494);
  a494=(a494/a119);
  a119=(a076*a479);
  a534=(a080*a492);
  a519=(a519-a534);
  a537=(a017*a519);
  a119=(a119+a537);
  a119=(a039+a119);
  a537=(a121*a504);
  a538=(a073*a493);
  a539=(a538-a524);
  a540=(a047*a539);
  a537=(a537+a540);
  a119=(a119+a537);
  a119=(a494*a119);
  a119=(a122*a119);
  a119=(a006*a119);
  a112=(a112+a119);
  a119=(a076*a112);
  a519=(a124*a519);
  a119=(a119+a519);
  a487=(a487+a119);
  a119=(a130*a469);
  a129=pow(a129,a473);
  a129=(a054*a129);
  a519=(a007<=a126);
  a126=(a126<=a007);
  a126=(a126+a519);
  a519=(a519/a126);
  a126=(a095*a479);
  a537=(a099*a492);
  a526=(a526-a537);
  a540=(a017*a526);
  a126=(a126+a540);
  a126=(a039+a126);
  a540=(a128*a504);
  a541=(a092*a493);
  a542=(a541-a531);
  a543=(a047*a542);
  a540=(a540+a543);
  a126=(a126+a540);
  a126=(a519*a126);
  a126=(a129*a126);
  a126=(a006*a126);
  a119=(a119+a126);
  a126=(a095*a119);
  a526=(a131*a526);
  a126=(a126+a526);
  a487=(a487+a126);
  a126=(a132*a469);
  a049=pow(a049,a473);
  a049=(a054*a049);
  a526=(a007<=a068);
  a068=(a068<=a007);
  a068=(a068+a526);
  a526=(a526/a068);
  a068=(a111*a479);
  a518=(a518-a533);
  a533=(a017*a518);
  a068=(a068+a533);
  a068=(a039+a068);
  a533=(a113*a504);
  a535=(a535+a508);
  a508=(a047*a535);
  a533=(a533+a508);
  a068=(a068+a533);
  a068=(a526*a068);
  a068=(a049*a068);
  a068=(a006*a068);
  a126=(a126+a068);
  a068=(a111*a126);
  a518=(a133*a518);
  a068=(a068+a518);
  a487=(a487+a068);
  a068=(a134*a469);
  a079=pow(a079,a473);
  a079=(a054*a079);
  a518=(a007<=a087);
  a087=(a087<=a007);
  a087=(a087+a518);
  a518=(a518/a087);
  a087=(a118*a479);
  a522=(a522-a534);
  a534=(a017*a522);
  a087=(a087+a534);
  a087=(a039+a087);
  a534=(a120*a504);
  a538=(a538+a524);
  a524=(a047*a538);
  a534=(a534+a524);
  a087=(a087+a534);
  a087=(a518*a087);
  a087=(a079*a087);
  a087=(a006*a087);
  a068=(a068+a087);
  a087=(a118*a068);
  a522=(a135*a522);
  a087=(a087+a522);
  a487=(a487+a087);
  a087=(a136*a469);
  a098=pow(a098,a473);
  a098=(a054*a098);
  a522=(a007<=a106);
  a106=(a106<=a007);
  a106=(a106+a522);
  a522=(a522/a106);
  a106=(a125*a479);
  a529=(a529-a537);
  a537=(a017*a529);
  a106=(a106+a537);
  a106=(a039+a106);
  a537=(a127*a504);
  a541=(a541+a531);
  a531=(a047*a541);
  a537=(a537+a531);
  a106=(a106+a537);
  a106=(a522*a106);
  a106=(a098*a106);
  a106=(a006*a106);
  a087=(a087+a106);
  a106=(a125*a087);
  a529=(a137*a529);
  a106=(a106+a529);
  a487=(a487+a106);
  a106=(a142*a469);
  a141=pow(a141,a473);
  a141=(a054*a141);
  a529=(a007<=a139);
  a139=(a139<=a007);
  a139=(a139+a529);
  a529=(a529/a139);
  a479=(a034*a479);
  a139=(a017*a492);
  a479=(a479-a139);
  a139=(a039+a479);
  a504=(a033*a504);
  a537=(a047*a493);
  a504=(a504+a537);
  a139=(a139-a504);
  a139=(a529*a139);
  a139=(a141*a139);
  a537=(a006*a139);
  a106=(a106+a537);
  a106=(a034*a106);
  a537=(a143*a492);
  a106=(a106-a537);
  a487=(a487+a106);
  a467=(a144*a467);
  a106=(a005*a467);
  a471=(a001*a471);
  a106=(a106+a471);
  a471=(a140*a106);
  a138=pow(a138,a473);
  a138=(a054*a138);
  a537=(a007<=a009);
  a009=(a009<=a007);
  a009=(a009+a537);
  a537=(a537/a009);
  a039=(a039+a504);
  a039=(a039-a479);
  a039=(a537*a039);
  a039=(a138*a039);
  a479=(a145*a039);
  a471=(a471+a479);
  a471=(a034*a471);
  a492=(a146*a492);
  a471=(a471-a492);
  a487=(a487+a471);
  a468=(a148*a468);
  a147=pow(a147,a470);
  a004=(a004*a147);
  a147=arg[6]? arg[6][37] : 0;
  a147=(a004*a147);
  a470=(a002*a147);
  a468=(a468+a470);
  a470=(a164*a468);
  a163=pow(a163,a473);
  a163=(a054*a163);
  a471=(a007<=a160);
  a160=(a160<=a007);
  a160=(a160+a471);
  a471=(a471/a160);
  a160=arg[6]? arg[6][34] : 0;
  a160=(a008*a160);
  a492=(a021*a488);
  a479=(a022*a486);
  a492=(a492+a479);
  a492=(a477+a492);
  a479=(a013*a481);
  a504=(a015*a478);
  a479=(a479+a504);
  a492=(a492-a479);
  a492=(a492-a484);
  a479=(a159*a492);
  a491=(a154*a491);
  a504=arg[6]? arg[6][35] : 0;
  a504=(a504/a153);
  a152=(a152/a153);
  a009=arg[6]? arg[6][36] : 0;
  a009=(a152*a009);
  a504=(a504-a009);
  a504=(a027*a504);
  a491=(a491-a504);
  a504=(a156*a491);
  a009=(a036*a504);
  a491=(a155*a491);
  a531=(a024*a491);
  a534=(a009-a531);
  a524=(a151*a534);
  a479=(a479+a524);
  a479=(a160+a479);
  a524=(a048*a481);
  a533=(a015*a505);
  a524=(a524+a533);
  a499=(a499+a524);
  a499=(a499+a501);
  a501=(a046*a488);
  a524=(a022*a503);
  a501=(a501+a524);
  a499=(a499-a501);
  a501=(a162*a499);
  a524=(a050*a504);
  a533=(a036*a491);
  a508=(a524-a533);
  a540=(a042*a508);
  a501=(a501+a540);
  a479=(a479+a501);
  a479=(a471*a479);
  a479=(a163*a479);
  a479=(a149*a479);
  a470=(a470+a479);
  a479=(a159*a470);
  a534=(a165*a534);
  a479=(a479+a534);
  a534=arg[6]? arg[6][39] : 0;
  a501=(a061*a534);
  a540=(a066*a488);
  a543=(a022*a517);
  a540=(a540+a543);
  a512=(a512+a540);
  a540=(a062*a481);
  a543=(a015*a513);
  a540=(a540+a543);
  a512=(a512-a540);
  a512=(a512-a515);
  a512=(a167*a512);
  a501=(a501+a512);
  a479=(a479-a501);
  a501=(a170*a468);
  a169=pow(a169,a473);
  a169=(a054*a169);
  a512=(a007<=a168);
  a168=(a168<=a007);
  a168=(a168+a512);
  a512=(a512/a168);
  a168=(a157*a492);
  a515=(a067*a504);
  a531=(a515-a531);
  a540=(a151*a531);
  a168=(a168+a540);
  a168=(a160+a168);
  a540=(a161*a499);
  a524=(a524+a533);
  a543=(a042*a524);
  a540=(a540+a543);
  a168=(a168+a540);
  a168=(a512*a168);
  a168=(a169*a168);
  a168=(a149*a168);
  a501=(a501+a168);
  a168=(a157*a501);
  a531=(a171*a531);
  a168=(a168+a531);
  a479=(a479+a168);
  a168=(a180*a468);
  a179=pow(a179,a473);
  a179=(a054*a179);
  a531=(a007<=a175);
  a175=(a175<=a007);
  a175=(a175+a531);
  a531=(a531/a175);
  a175=(a174*a492);
  a540=(a075*a504);
  a543=(a073*a491);
  a544=(a540-a543);
  a545=(a151*a544);
  a175=(a175+a545);
  a175=(a160+a175);
  a545=(a178*a499);
  a546=(a080*a504);
  a547=(a075*a491);
  a548=(a546-a547);
  a549=(a042*a548);
  a545=(a545+a549);
  a175=(a175+a545);
  a175=(a531*a175);
  a175=(a179*a175);
  a175=(a149*a175);
  a168=(a168+a175);
  a175=(a174*a168);
  a544=(a181*a544);
  a175=(a175+a544);
  a479=(a479+a175);
  a175=(a185*a468);
  a184=pow(a184,a473);
  a184=(a054*a184);
  a544=(a007<=a183);
  a183=(a183<=a007);
  a183=(a183+a544);
  a544=(a544/a183);
  a183=(a172*a492);
  a545=(a086*a504);
  a543=(a545-a543);
  a549=(a151*a543);
  a183=(a183+a549);
  a183=(a160+a183);
  a549=(a177*a499);
  a546=(a546+a547);
  a550=(a042*a546);
  a549=(a549+a550);
  a183=(a183+a549);
  a183=(a544*a183);
  a183=(a184*a183);
  a183=(a149*a183);
  a175=(a175+a183);
  a183=(a172*a175);
  a543=(a186*a543);
  a183=(a183+a543);
  a479=(a479+a183);
  a183=(a195*a468);
  a194=pow(a194,a473);
  a194=(a054*a194);
  a543=(a007<=a190);
  a190=(a190<=a007);
  a190=(a190+a543);
  a543=(a543/a190);
  a190=(a189*a492);
  a549=(a094*a504);
  a550=(a092*a491);
  a551=(a549-a550);
  a552=(a151*a551);
  a190=(a190+a552);
  a190=(a160+a190);
  a552=(a193*a499);
  a553=(a099*a504);
  a554=(a094*a491);
  a555=(a553-a554);
  a556=(a042*a555);
  a552=(a552+a556);
  a190=(a190+a552);
  a190=(a543*a190);
  a190=(a194*a190);
  a190=(a149*a190);
  a183=(a183+a190);
  a190=(a189*a183);
  a551=(a196*a551);
  a190=(a190+a551);
  a479=(a479+a190);
  a190=(a200*a468);
  a199=pow(a199,a473);
  a199=(a054*a199);
  a551=(a007<=a198);
  a198=(a198<=a007);
  a198=(a198+a551);
  a551=(a551/a198);
  a198=(a187*a492);
  a552=(a105*a504);
  a550=(a552-a550);
  a556=(a151*a550);
  a198=(a198+a556);
  a198=(a160+a198);
  a556=(a192*a499);
  a553=(a553+a554);
  a557=(a042*a553);
  a556=(a556+a557);
  a198=(a198+a556);
  a198=(a551*a198);
  a198=(a199*a198);
  a198=(a149*a198);
  a190=(a190+a198);
  a198=(a187*a190);
  a550=(a201*a550);
  a198=(a198+a550);
  a479=(a479+a198);
  a198=(a207*a468);
  a206=pow(a206,a473);
  a206=(a054*a206);
  a550=(a007<=a203);
  a203=(a203<=a007);
  a203=(a203+a550);
  a550=(a550/a203);
  a203=(a158*a492);
  a556=(a050*a491);
  a009=(a009-a556);
  a557=(a151*a009);
  a203=(a203+a557);
  a203=(a160+a203);
  a557=(a205*a499);
  a558=(a024*a504);
  a559=(a558-a533);
  a560=(a042*a559);
  a557=(a557+a560);
  a203=(a203+a557);
  a203=(a550*a203);
  a203=(a206*a203);
  a203=(a149*a203);
  a198=(a198+a203);
  a203=(a158*a198);
  a009=(a208*a009);
  a203=(a203+a009);
  a479=(a479+a203);
  a203=(a214*a468);
  a213=pow(a213,a473);
  a213=(a054*a213);
  a009=(a007<=a210);
  a210=(a210<=a007);
  a210=(a210+a009);
  a009=(a009/a210);
  a210=(a173*a492);
  a557=(a080*a491);
  a540=(a540-a557);
  a560=(a151*a540);
  a210=(a210+a560);
  a210=(a160+a210);
  a560=(a212*a499);
  a561=(a073*a504);
  a562=(a561-a547);
  a563=(a042*a562);
  a560=(a560+a563);
  a210=(a210+a560);
  a210=(a009*a210);
  a210=(a213*a210);
  a210=(a149*a210);
  a203=(a203+a210);
  a210=(a173*a203);
  a540=(a215*a540);
  a210=(a210+a540);
  a479=(a479+a210);
  a210=(a221*a468);
  a220=pow(a220,a473);
  a220=(a054*a220);
  a540=(a007<=a217);
  a217=(a217<=a007);
  a217=(a217+a540);
  a540=(a540/a217);
  a217=(a188*a492);
  a560=(a099*a491);
  a549=(a549-a560);
  a563=(a151*a549);
  a217=(a217+a563);
  a217=(a160+a217);
  a563=(a219*a499);
  a564=(a092*a504);
  a565=(a564-a554);
  a566=(a042*a565);
  a563=(a563+a566);
  a217=(a217+a563);
  a217=(a540*a217);
  a217=(a220*a217);
  a217=(a149*a217);
  a210=(a210+a217);
  a217=(a188*a210);
  a549=(a222*a549);
  a217=(a217+a549);
  a479=(a479+a217);
  a217=(a223*a468);
  a044=pow(a044,a473);
  a044=(a054*a044);
  a549=(a007<=a065);
  a065=(a065<=a007);
  a065=(a065+a549);
  a549=(a549/a065);
  a065=(a202*a492);
  a515=(a515-a556);
  a556=(a151*a515);
  a065=(a065+a556);
  a065=(a160+a065);
  a556=(a204*a499);
  a558=(a558+a533);
  a533=(a042*a558);
  a556=(a556+a533);
  a065=(a065+a556);
  a065=(a549*a065);
  a065=(a044*a065);
  a065=(a149*a065);
  a217=(a217+a065);
  a065=(a202*a217);
  a515=(a224*a515);
  a065=(a065+a515);
  a479=(a479+a065);
  a065=(a225*a468);
  a176=pow(a176,a473);
  a176=(a054*a176);
  a515=(a007<=a182);
  a182=(a182<=a007);
  a182=(a182+a515);
  a515=(a515/a182);
  a182=(a209*a492);
  a545=(a545-a557);
  a557=(a151*a545);
  a182=(a182+a557);
  a182=(a160+a182);
  a557=(a211*a499);
  a561=(a561+a547);
  a547=(a042*a561);
  a557=(a557+a547);
  a182=(a182+a557);
  a182=(a515*a182);
  a182=(a176*a182);
  a182=(a149*a182);
  a065=(a065+a182);
  a182=(a209*a065);
  a545=(a226*a545);
  a182=(a182+a545);
  a479=(a479+a182);
  a182=(a227*a468);
  a191=pow(a191,a473);
  a191=(a054*a191);
  a545=(a007<=a197);
  a197=(a197<=a007);
  a197=(a197+a545);
  a545=(a545/a197);
  a197=(a216*a492);
  a552=(a552-a560);
  a560=(a151*a552);
  a197=(a197+a560);
  a197=(a160+a197);
  a560=(a218*a499);
  a564=(a564+a554);
  a554=(a042*a564);
  a560=(a560+a554);
  a197=(a197+a560);
  a197=(a545*a197);
  a197=(a191*a197);
  a197=(a149*a197);
  a182=(a182+a197);
  a197=(a216*a182);
  a552=(a228*a552);
  a197=(a197+a552);
  a479=(a479+a197);
  a197=(a233*a468);
  a232=pow(a232,a473);
  a232=(a054*a232);
  a552=(a007<=a230);
  a230=(a230<=a007);
  a230=(a230+a552);
  a552=(a552/a230);
  a492=(a156*a492);
  a230=(a151*a491);
  a492=(a492-a230);
  a230=(a160+a492);
  a499=(a155*a499);
  a560=(a042*a504);
  a499=(a499+a560);
  a230=(a230-a499);
  a230=(a552*a230);
  a230=(a232*a230);
  a560=(a149*a230);
  a197=(a197+a560);
  a197=(a156*a197);
  a560=(a234*a491);
  a197=(a197-a560);
  a479=(a479+a197);
  a467=(a148*a467);
  a147=(a001*a147);
  a467=(a467+a147);
  a147=(a231*a467);
  a229=pow(a229,a473);
  a054=(a054*a229);
  a229=(a007<=a150);
  a150=(a150<=a007);
  a150=(a150+a229);
  a229=(a229/a150);
  a160=(a160+a499);
  a160=(a160-a492);
  a160=(a229*a160);
  a160=(a054*a160);
  a492=(a235*a160);
  a147=(a147+a492);
  a147=(a156*a147);
  a491=(a236*a491);
  a147=(a147-a491);
  a479=(a479+a147);
  a147=(a487+a479);
  a491=arg[6]? arg[6][0] : 0;
  a492=(a239*a491);
  a499=(a401*a490);
  a499=(a238*a499);
  a492=(a492+a499);
  a499=(a242*a492);
  a150=(a241*a478);
  a473=(a488-a481);
  a197=(a013*a473);
  a150=(a150+a197);
  a477=(a477+a150);
  a150=(a477-a484);
  a197=arg[6]? arg[6][7] : 0;
  a560=(a245*a197);
  a554=arg[6]? arg[6][8] : 0;
  a557=(a028*a490);
  a554=(a554+a557);
  a557=(a244*a554);
  a557=(a243*a557);
  a560=(a560+a557);
  a150=(a150+a560);
  a150=(a240*a150);
  a499=(a499+a150);
  a147=(a147+a499);
  a499=arg[6]? arg[6][54] : 0;
  a150=(a274*a499);
  a557=arg[5]? arg[5][9] : 0;
  a557=(a248*a557);
  a547=arg[6]? arg[6][48] : 0;
  a556=(a270*a547);
  a557=(a557+a556);
  a557=(a250*a557);
  a556=arg[6]? arg[6][50] : 0;
  a533=(a271*a556);
  a557=(a557+a533);
  a557=(a557/a252);
  a272=(a272/a252);
  a533=arg[6]? arg[6][47] : 0;
  a563=(a272*a533);
  a557=(a557-a563);
  a563=(a257*a517);
  a566=arg[6]? arg[6][6] : 0;
  a567=(a480+a566);
  a567=(a567-a488);
  a568=(a066*a567);
  a563=(a563+a568);
  a510=(a510-a563);
  a510=(a259*a510);
  a563=arg[6]? arg[6][49] : 0;
  a568=(a258*a563);
  a569=(a059*a568);
  a510=(a510+a569);
  a569=(a557+a510);
  a570=arg[5]? arg[5][1] : 0;
  a571=arg[5]? arg[5][2] : 0;
  a572=(a257*a571);
  a573=(a276*a567);
  a572=(a572+a573);
  a572=(a570+a572);
  a572=(a258*a572);
  a563=(a259*a563);
  a573=(a277*a563);
  a572=(a572-a573);
  a569=(a569-a572);
  a569=(a269*a569);
  a150=(a150+a569);
  a569=(-a150);
  a569=(a268?a569:0);
  a573=(a007<=a254);
  a254=(a254<=a007);
  a254=(a254+a573);
  a573=(a573/a254);
  a254=arg[4]? arg[4][9] : 0;
  a254=(a248*a254);
  a574=(a247*a547);
  a254=(a254+a574);
  a254=(a250*a254);
  a574=(a249*a556);
  a254=(a254+a574);
  a254=(a254/a252);
  a251=(a251/a252);
  a574=(a251*a533);
  a254=(a254-a574);
  a574=arg[6]? arg[6][59] : 0;
  a575=(a254-a574);
  a576=arg[6]? arg[6][55] : 0;
  a575=(a575-a576);
  a486=(a257*a486);
  a577=(a021*a567);
  a486=(a486+a577);
  a475=(a475-a486);
  a475=(a259*a475);
  a486=(a010*a568);
  a475=(a475+a486);
  a575=(a575+a475);
  a486=arg[6]? arg[6][60] : 0;
  a486=(a265*a486);
  a262=cos(a262);
  a577=arg[6]? arg[6][61] : 0;
  a578=(a026*a533);
  a579=(a252*a490);
  a578=(a578+a579);
  a579=(a028*a578);
  a577=(a577+a579);
  a577=(a262*a577);
  a577=(a261*a577);
  a486=(a486+a577);
  a575=(a575-a486);
  a503=(a257*a503);
  a567=(a046*a567);
  a503=(a503+a567);
  a497=(a497+a503);
  a497=(a258*a497);
  a503=(a040*a563);
  a497=(a497-a503);
  a575=(a575-a497);
  a575=(a573*a575);
  a575=(a331*a575);
  a503=arg[6]? arg[6][51] : 0;
  a567=arg[6]? arg[6][52] : 0;
  a486=(a567-a503);
  a486=(a304*a486);
  a577=(a007<=a302);
  a302=(a302<=a007);
  a302=(a302+a577);
  a577=(a577/a302);
  a302=(a300<=a029);
  a300=(a029<=a300);
  a300=(a300+a302);
  a302=(a302/a300);
  a300=(a289<=a292);
  a580=(a292<=a289);
  a580=(a580+a300);
  a300=(a300/a580);
  a580=arg[6]? arg[6][53] : 0;
  a581=arg[6]? arg[6][57] : 0;
  a580=(a580-a581);
  a582=3.1830988618379069e-01;
  a583=(a008*a533);
  a583=(a026*a583);
  a584=(a293*a490);
  a583=(a583+a584);
  a583=(a028*a583);
  a583=(a582*a583);
  a580=(a580+a583);
  a580=(a580/a299);
  a292=(a292/a299);
  a584=(a298<=a029);
  a298=(a029<=a298);
  a298=(a298+a584);
  a584=(a584/a298);
  a298=(a297<=a282);
  a282=(a282<=a297);
  a282=(a282+a298);
  a298=(a298/a282);
  a263=casadi_sign(a263);
  a578=(a263*a578);
  a578=(a281*a578);
  a578=(a582*a578);
  a578=(a298*a578);
  a578=(a584*a578);
  a282=(a292*a578);
  a282=(a580-a282);
  a282=(a300*a282);
  a282=(a302*a282);
  a297=(2.*a282);
  a585=casadi_sign(a301);
  a586=(a585*a282);
  a587=(a301*a586);
  a588=(a303*a282);
  a587=(a587+a588);
  a297=(a297-a587);
  a297=(a577*a297);
  a587=(a007<=a308);
  a308=(a308<=a007);
  a308=(a308+a587);
  a587=(a587/a308);
  a308=(a306<=a029);
  a306=(a029<=a306);
  a306=(a306+a308);
  a308=(a308/a306);
  a306=(a289<=a305);
  a588=(a305<=a289);
  a588=(a588+a306);
  a306=(a306/a588);
  a583=(a583-a581);
  a583=(a583/a299);
  a305=(a305/a299);
  a581=(a305*a578);
  a581=(a583-a581);
  a581=(a306*a581);
  a581=(a308*a581);
  a588=(2.*a581);
  a589=casadi_sign(a307);
  a590=(a589*a581);
  a591=(a307*a590);
  a592=(a309*a581);
  a591=(a591+a592);
  a588=(a588-a591);
  a588=(a587*a588);
  a591=(a007<=a314);
  a314=(a314<=a007);
  a314=(a314+a591);
  a591=(a591/a314);
  a314=(a312<=a029);
  a312=(a029<=a312);
  a312=(a312+a314);
  a314=(a314/a312);
  a312=(a289<=a311);
  a592=(a311<=a289);
  a592=(a592+a312);
  a312=(a312/a592);
  a311=(a311/a299);
  a592=(a311*a578);
  a592=(a583-a592);
  a592=(a312*a592);
  a592=(a314*a592);
  a593=(2.*a592);
  a594=casadi_sign(a313);
  a595=(a594*a592);
  a596=(a313*a595);
  a597=(a315*a592);
  a596=(a596+a597);
  a593=(a593-a596);
  a593=(a591*a593);
  a588=(a588+a593);
  a593=(a007<=a319);
  a319=(a319<=a007);
  a319=(a319+a593);
  a593=(a593/a319);
  a319=(a317<=a029);
  a317=(a029<=a317);
  a317=(a317+a319);
  a319=(a319/a317);
  a317=(a289<=a316);
  a596=(a316<=a289);
  a596=(a596+a317);
  a317=(a317/a596);
  a316=(a316/a299);
  a596=(a316*a578);
  a583=(a583-a596);
  a583=(a317*a583);
  a583=(a319*a583);
  a596=(2.*a583);
  a597=casadi_sign(a318);
  a598=(a597*a583);
  a599=(a318*a598);
  a600=(a320*a583);
  a599=(a599+a600);
  a596=(a596-a599);
  a596=(a593*a596);
  a588=(a588+a596);
  a297=(a297-a588);
  a588=(a007<=a323);
  a323=(a323<=a007);
  a323=(a323+a588);
  a588=(a588/a323);
  a323=(a321<=a029);
  a321=(a029<=a321);
  a321=(a321+a323);
  a323=(a323/a321);
  a321=(a289<=a310);
  a596=(a310<=a289);
  a596=(a596+a321);
  a321=(a321/a596);
  a310=(a310/a299);
  a596=(a310*a578);
  a596=(a580-a596);
  a596=(a321*a596);
  a596=(a323*a596);
  a599=(2.*a596);
  a600=casadi_sign(a322);
  a601=(a600*a596);
  a602=(a322*a601);
  a603=(a324*a596);
  a602=(a602+a603);
  a599=(a599-a602);
  a599=(a588*a599);
  a297=(a297+a599);
  a599=(a007<=a327);
  a327=(a327<=a007);
  a327=(a327+a599);
  a599=(a599/a327);
  a327=(a294<=a029);
  a029=(a029<=a294);
  a029=(a029+a327);
  a327=(a327/a029);
  a029=(a289<=a325);
  a289=(a325<=a289);
  a289=(a289+a029);
  a029=(a029/a289);
  a325=(a325/a299);
  a578=(a325*a578);
  a580=(a580-a578);
  a580=(a029*a580);
  a580=(a327*a580);
  a578=(2.*a580);
  a289=casadi_sign(a326);
  a294=(a289*a580);
  a602=(a326*a294);
  a603=(a328*a580);
  a602=(a602+a603);
  a578=(a578-a602);
  a578=(a599*a578);
  a297=(a297+a578);
  a297=(a288?a297:0);
  a590=(a025*a590);
  a590=(a307*a590);
  a578=(a330*a581);
  a590=(a590+a578);
  a581=(a581+a592);
  a581=(a581+a583);
  a590=(a590-a581);
  a595=(a025*a595);
  a595=(a313*a595);
  a592=(a332*a592);
  a595=(a595+a592);
  a590=(a590+a595);
  a598=(a025*a598);
  a598=(a318*a598);
  a583=(a333*a583);
  a598=(a598+a583);
  a590=(a590+a598);
  a586=(a008*a586);
  a586=(a301*a586);
  a598=(a334*a282);
  a586=(a586+a598);
  a590=(a590+a586);
  a601=(a008*a601);
  a601=(a322*a601);
  a586=(a335*a596);
  a601=(a601+a586);
  a590=(a590+a601);
  a294=(a008*a294);
  a294=(a326*a294);
  a601=(a336*a580);
  a294=(a294+a601);
  a590=(a590+a294);
  a590=(a590+a282);
  a590=(a590+a596);
  a590=(a590+a580);
  a590=(a329?a590:0);
  a297=(a297+a590);
  a297=(a287*a297);
  a486=(a486+a297);
  a486=(a503+a486);
  a486=(a283?a486:0);
  a567=(a291?a567:0);
  a503=(a290?a503:0);
  a567=(a567+a503);
  a567=(a337?a567:0);
  a486=(a486+a567);
  a567=(a267*a486);
  a575=(a575+a567);
  a569=(a569-a575);
  a567=(a259*a569);
  a503=(a280*a568);
  a567=(a567+a503);
  a499=(a273*a499);
  a510=(a510-a557);
  a510=(a510+a572);
  a510=(a269*a510);
  a499=(a499+a510);
  a510=(a295?a499:0);
  a572=(a007<=a260);
  a260=(a260<=a007);
  a260=(a260+a572);
  a572=(a572/a260);
  a574=(a574+a576);
  a574=(a574+a254);
  a475=(a475-a574);
  a475=(a475+a497);
  a497=arg[6]? arg[6][62] : 0;
  a497=(a264*a497);
  a253=cos(a253);
  a574=arg[6]? arg[6][63] : 0;
  a574=(a574+a579);
  a574=(a253*a574);
  a574=(a266*a574);
  a497=(a497+a574);
  a475=(a475-a497);
  a475=(a572*a475);
  a475=(a331*a475);
  a486=(a255*a486);
  a475=(a475+a486);
  a510=(a510+a475);
  a486=(a259*a510);
  a568=(a296*a568);
  a486=(a486+a568);
  a567=(a567-a486);
  a147=(a147+a567);
  a477=(a477+a560);
  a477=(a477-a484);
  a484=(a020*a477);
  a560=arg[6]? arg[6][15] : 0;
  a486=(a012*a560);
  a484=(a484+a486);
  a486=(a347*a484);
  a568=(a007<=a346);
  a346=(a346<=a007);
  a346=(a346+a568);
  a568=(a568/a346);
  a346=(a341<=a340);
  a341=(a340<=a341);
  a007=(a346+a341);
  a346=(a346/a007);
  a497=(2.*a339);
  a574=arg[6]? arg[6][9] : 0;
  a579=(a497*a574);
  a254=(a346*a579);
  a341=(a341/a007);
  a007=(2.*a012);
  a576=(a007*a477);
  a260=(2.*a343);
  a197=(a244*a197);
  a554=(a245*a554);
  a554=(a243*a554);
  a197=(a197-a554);
  a554=(a502+a197);
  a557=(a241*a505);
  a473=(a048*a473);
  a557=(a557+a473);
  a554=(a554-a557);
  a473=(a260*a554);
  a576=(a576+a473);
  a473=(a341*a576);
  a254=(a254+a473);
  a473=(2.*a345);
  a254=(a254/a473);
  a503=(a254-a574);
  a503=(a568*a503);
  a297=(a246*a503);
  a486=(a486+a297);
  a486=(a486/a345);
  a348=(a348/a345);
  a297=(a348*a254);
  a486=(a486-a297);
  a297=(a020*a554);
  a560=(a343*a560);
  a297=(a297+a560);
  a560=(a350*a297);
  a590=arg[6]? arg[6][16] : 0;
  a580=(a349*a590);
  a560=(a560+a580);
  a560=(a347*a560);
  a580=(a351*a503);
  a560=(a560+a580);
  a560=(a353*a560);
  a560=(a560/a345);
  a352=(a352/a345);
  a580=(a352*a254);
  a560=(a560-a580);
  a486=(a486+a560);
  a147=(a147-a486);
  a560=2.5000000000000000e-01;
  a580=arg[6]? arg[6][10] : 0;
  a580=(a284*a580);
  a580=(a356*a580);
  a596=arg[6]? arg[6][11] : 0;
  a596=(a355*a596);
  a580=(a580+a596);
  a580=(a359*a580);
  a358=(2.*a358);
  a596=arg[6]? arg[6][12] : 0;
  a596=(a358*a596);
  a596=(a357*a596);
  a580=(a580+a596);
  a580=(a580/a361);
  a360=(a360/a361);
  a596=arg[6]? arg[6][14] : 0;
  a282=(a360*a596);
  a580=(a580-a282);
  a282=(a560*a580);
  a282=(a387*a282);
  a294=(2.*a364);
  a596=(a596/a339);
  a364=(a364/a339);
  a601=(a364*a574);
  a596=(a596-a601);
  a596=(a294*a596);
  a596=(a596/a370);
  a601=(a365/a370);
  a576=(a576/a340);
  a586=(a367/a340);
  a579=(a586*a579);
  a576=(a576-a579);
  a579=(a366*a576);
  a579=(a579/a369);
  a598=(a368/a369);
  a583=(a366<=a367);
  a367=(a367<=a366);
  a367=(a367+a583);
  a583=(a583/a367);
  a576=(a583*a576);
  a367=(a598*a576);
  a579=(a579-a367);
  a367=(a601*a579);
  a596=(a596+a367);
  a367=(a596/a372);
  a595=(a373/a372);
  a371=(2.*a371);
  a592=(a579/a371);
  a581=(a595*a592);
  a367=(a367+a581);
  a367=(a386*a367);
  a579=(a375*a579);
  a581=2.;
  a581=(a581/a372);
  a374=(a374/a372);
  a578=(a374*a592);
  a578=(a581*a578);
  a602=(a368*a578);
  a579=(a579+a602);
  a602=(2.*a376);
  a603=(a602*a579);
  a604=(a579+a603);
  a603=(a376*a603);
  a605=(a377*a579);
  a603=(a603+a605);
  a604=(a604+a603);
  a603=(a376*a603);
  a605=(a379*a579);
  a603=(a603+a605);
  a604=(a604+a603);
  a603=(a376*a603);
  a605=(a380*a579);
  a603=(a603+a605);
  a604=(a604+a603);
  a603=(a376*a603);
  a605=(a381*a579);
  a603=(a603+a605);
  a605=(a604+a603);
  a603=(a376*a603);
  a606=(a382*a579);
  a603=(a603+a606);
  a605=(a605+a603);
  a603=(a376*a603);
  a606=(a384*a579);
  a603=(a603+a606);
  a606=(a605+a603);
  a603=(a376*a603);
  a579=(a385*a579);
  a603=(a603+a579);
  a606=(a606+a603);
  a606=(a362*a606);
  a606=(a373*a606);
  a367=(a367+a606);
  a367=(a363*a367);
  a282=(a282+a367);
  a367=(a391*a282);
  a477=(a389*a477);
  a606=(a389/a390);
  a390=(2.*a390);
  a576=(a576/a390);
  a576=(a606*a576);
  a603=(a012*a576);
  a477=(a477-a603);
  a477=(a477/a339);
  a603=(a391/a339);
  a579=(a603*a574);
  a477=(a477-a579);
  a579=(a388*a477);
  a367=(a367+a579);
  a579=1.2500000000000000e-01;
  a580=(a579*a580);
  a607=(a383*a580);
  a608=(a395*a596);
  a609=(a578/a372);
  a610=(a395/a372);
  a611=(a610*a592);
  a609=(a609+a611);
  a609=(a365*a609);
  a608=(a608+a609);
  a608=(a393*a608);
  a605=(a362*a605);
  a605=(a396*a605);
  a608=(a608+a605);
  a608=(a394*a608);
  a607=(a607+a608);
  a608=(a399*a607);
  a605=arg[6]? arg[6][13] : 0;
  a605=(2.*a605);
  a609=(a398*a605);
  a611=(a397*a609);
  a608=(a608-a611);
  a611=(a408*a608);
  a612=(2.*a490);
  a612=(a028*a612);
  a612=(2.*a612);
  a613=(a402*a612);
  a614=(a406*a613);
  a615=(2.*a404);
  a554=(a389*a554);
  a616=(a343*a576);
  a554=(a554-a616);
  a554=(a554/a339);
  a616=(a404/a339);
  a574=(a616*a574);
  a554=(a554-a574);
  a574=(a615*a554);
  a617=(2.*a391);
  a618=(a617*a477);
  a574=(a574-a618);
  a618=(a404*a574);
  a619=(a405*a554);
  a618=(a618+a619);
  a619=(a391*a554);
  a620=(a404*a477);
  a619=(a619+a620);
  a619=(2.*a619);
  a620=(a391*a619);
  a621=(a407*a477);
  a620=(a620+a621);
  a618=(a618-a620);
  a620=(a403*a618);
  a614=(a614+a620);
  a574=(a391*a574);
  a620=(a405*a477);
  a574=(a574+a620);
  a619=(a404*a619);
  a620=(a407*a554);
  a619=(a619+a620);
  a574=(a574+a619);
  a619=(a402*a574);
  a612=(a403*a612);
  a620=(a409*a612);
  a619=(a619-a620);
  a614=(a614-a619);
  a619=(a400*a614);
  a611=(a611+a619);
  a367=(a367+a611);
  a607=(a398*a607);
  a605=(a399*a605);
  a611=(a397*a605);
  a607=(a607+a611);
  a611=(a411*a607);
  a619=(a402*a618);
  a620=(a406*a612);
  a619=(a619-a620);
  a620=(a409*a613);
  a621=(a403*a574);
  a620=(a620+a621);
  a619=(a619+a620);
  a620=(a410*a619);
  a611=(a611+a620);
  a367=(a367-a611);
  a580=(a378*a580);
  a596=(a412*a596);
  a611=(2.*a375);
  a578=(a611*a578);
  a578=(a578/a372);
  a620=(a412/a372);
  a592=(a620*a592);
  a578=(a578+a592);
  a578=(a365*a578);
  a596=(a596+a578);
  a596=(a414*a596);
  a604=(a362*a604);
  a604=(a413*a604);
  a596=(a596+a604);
  a596=(a394*a596);
  a580=(a580+a596);
  a596=(a399*a580);
  a609=(a415*a609);
  a596=(a596-a609);
  a609=(a420*a596);
  a604=(a418*a613);
  a578=(a404*a618);
  a592=(a406*a554);
  a578=(a578+a592);
  a592=(a391*a574);
  a621=(a409*a477);
  a592=(a592+a621);
  a578=(a578-a592);
  a592=(a404*a578);
  a621=(a417*a554);
  a592=(a592+a621);
  a618=(a391*a618);
  a621=(a406*a477);
  a618=(a618+a621);
  a574=(a404*a574);
  a621=(a409*a554);
  a574=(a574+a621);
  a618=(a618+a574);
  a574=(a391*a618);
  a621=(a419*a477);
  a574=(a574+a621);
  a592=(a592-a574);
  a574=(a403*a592);
  a604=(a604+a574);
  a578=(a391*a578);
  a477=(a417*a477);
  a578=(a578+a477);
  a618=(a404*a618);
  a477=(a419*a554);
  a618=(a618+a477);
  a578=(a578+a618);
  a618=(a402*a578);
  a477=(a421*a612);
  a618=(a618-a477);
  a604=(a604-a618);
  a618=(a416*a604);
  a609=(a609+a618);
  a367=(a367-a609);
  a580=(a398*a580);
  a605=(a415*a605);
  a580=(a580+a605);
  a605=(a423*a580);
  a592=(a402*a592);
  a612=(a418*a612);
  a592=(a592-a612);
  a613=(a421*a613);
  a578=(a403*a578);
  a613=(a613+a578);
  a592=(a592+a613);
  a613=(a422*a592);
  a605=(a605+a613);
  a367=(a367+a605);
  a367=(a367/a389);
  a605=(a392/a389);
  a613=(a605*a576);
  a367=(a367+a613);
  a147=(a147+a367);
  a147=(a147/a238);
  a237=(a237/a238);
  a613=(a237*a491);
  a147=(a147-a613);
  if (res[1]!=0) res[1][0]=a147;
  a472=(a052*a472);
  a509=(a056*a509);
  a472=(a472+a509);
  a496=(a427*a496);
  a509=arg[5]? arg[5][5] : 0;
  a570=(a570-a509);
  a147=(a064*a500);
  a613=(a043*a516);
  a147=(a147+a613);
  a613=(a570+a147);
  a578=(a023*a571);
  a489=(a276*a489);
  a578=(a578+a489);
  a613=(a613+a578);
  a578=arg[5]? arg[5][6] : 0;
  a489=(a016*a578);
  a482=(a428*a482);
  a489=(a489+a482);
  a613=(a613-a489);
  a613=(a058*a613);
  a496=(a496+a613);
  a472=(a472-a496);
  a506=(a051*a506);
  a507=(a072*a507);
  a506=(a506+a507);
  a472=(a472+a506);
  a069=(a082*a069);
  a525=(a085*a525);
  a069=(a069+a525);
  a472=(a472+a069);
  a078=(a081*a078);
  a523=(a091*a523);
  a078=(a078+a523);
  a472=(a472+a078);
  a088=(a101*a088);
  a532=(a104*a532);
  a088=(a088+a532);
  a472=(a472+a088);
  a097=(a100*a097);
  a530=(a110*a530);
  a097=(a097+a530);
  a472=(a472+a097);
  a107=(a114*a107);
  a536=(a117*a536);
  a107=(a107+a536);
  a472=(a472+a107);
  a112=(a121*a112);
  a539=(a124*a539);
  a112=(a112+a539);
  a472=(a472+a112);
  a119=(a128*a119);
  a542=(a131*a542);
  a119=(a119+a542);
  a472=(a472+a119);
  a126=(a113*a126);
  a535=(a133*a535);
  a126=(a126+a535);
  a472=(a472+a126);
  a068=(a120*a068);
  a538=(a135*a538);
  a068=(a068+a538);
  a472=(a472+a068);
  a087=(a127*a087);
  a541=(a137*a541);
  a087=(a087+a541);
  a472=(a472+a087);
  a469=(a140*a469);
  a039=(a006*a039);
  a469=(a469+a039);
  a469=(a033*a469);
  a039=(a429*a493);
  a469=(a469+a039);
  a472=(a472+a469);
  a106=(a142*a106);
  a139=(a145*a139);
  a106=(a106+a139);
  a106=(a033*a106);
  a493=(a430*a493);
  a106=(a106+a493);
  a472=(a472+a106);
  a470=(a162*a470);
  a508=(a165*a508);
  a470=(a470+a508);
  a534=(a275*a534);
  a508=(a428*a481);
  a106=(a015*a578);
  a508=(a508+a106);
  a570=(a570+a508);
  a570=(a570+a147);
  a147=(a276*a488);
  a508=(a022*a571);
  a147=(a147+a508);
  a570=(a570-a147);
  a570=(a167*a570);
  a534=(a534+a570);
  a470=(a470-a534);
  a501=(a161*a501);
  a524=(a171*a524);
  a501=(a501+a524);
  a470=(a470+a501);
  a168=(a178*a168);
  a548=(a181*a548);
  a168=(a168+a548);
  a470=(a470+a168);
  a175=(a177*a175);
  a546=(a186*a546);
  a175=(a175+a546);
  a470=(a470+a175);
  a183=(a193*a183);
  a555=(a196*a555);
  a183=(a183+a555);
  a470=(a470+a183);
  a190=(a192*a190);
  a553=(a201*a553);
  a190=(a190+a553);
  a470=(a470+a190);
  a198=(a205*a198);
  a559=(a208*a559);
  a198=(a198+a559);
  a470=(a470+a198);
  a203=(a212*a203);
  a562=(a215*a562);
  a203=(a203+a562);
  a470=(a470+a203);
  a210=(a219*a210);
  a565=(a222*a565);
  a210=(a210+a565);
  a470=(a470+a210);
  a217=(a204*a217);
  a558=(a224*a558);
  a217=(a217+a558);
  a470=(a470+a217);
  a065=(a211*a065);
  a561=(a226*a561);
  a065=(a065+a561);
  a470=(a470+a065);
  a182=(a218*a182);
  a564=(a228*a564);
  a182=(a182+a564);
  a470=(a470+a182);
  a468=(a231*a468);
  a160=(a149*a160);
  a468=(a468+a160);
  a468=(a155*a468);
  a160=(a426*a504);
  a468=(a468+a160);
  a470=(a470+a468);
  a467=(a233*a467);
  a230=(a235*a230);
  a467=(a467+a230);
  a467=(a155*a467);
  a504=(a432*a504);
  a467=(a467+a504);
  a470=(a470+a467);
  a467=(a472+a470);
  a492=(a045*a492);
  a502=(a502-a557);
  a502=(a502+a197);
  a502=(a240*a502);
  a492=(a492+a502);
  a467=(a467+a492);
  a510=(a258*a510);
  a492=(a296*a563);
  a510=(a510-a492);
  a569=(a258*a569);
  a563=(a280*a563);
  a569=(a569-a563);
  a510=(a510+a569);
  a467=(a467-a510);
  a484=(a350*a484);
  a590=(a246*a590);
  a484=(a484+a590);
  a484=(a347*a484);
  a590=(a344*a503);
  a484=(a484+a590);
  a484=(a353*a484);
  a484=(a484/a345);
  a434=(a434/a345);
  a590=(a434*a254);
  a484=(a484-a590);
  a297=(a347*a297);
  a503=(a349*a503);
  a297=(a297+a503);
  a297=(a297/a345);
  a435=(a435/a345);
  a254=(a435*a254);
  a297=(a297-a254);
  a484=(a484-a297);
  a467=(a467+a484);
  a282=(a404*a282);
  a554=(a388*a554);
  a282=(a282+a554);
  a608=(a411*a608);
  a619=(a400*a619);
  a608=(a608+a619);
  a282=(a282+a608);
  a607=(a408*a607);
  a614=(a410*a614);
  a607=(a607+a614);
  a282=(a282+a607);
  a596=(a423*a596);
  a592=(a416*a592);
  a596=(a596+a592);
  a282=(a282+a596);
  a580=(a420*a580);
  a604=(a422*a604);
  a580=(a580+a604);
  a282=(a282+a580);
  a282=(a282/a389);
  a580=(a437/a389);
  a576=(a580*a576);
  a282=(a282+a576);
  a467=(a467+a282);
  a576=arg[6]? arg[6][64] : 0;
  a604=(a238*a576);
  a596=(a438*a491);
  a604=(a604+a596);
  a467=(a467-a604);
  a467=(a467/a238);
  a433=(a433/a238);
  a491=(a433*a491);
  a467=(a467-a491);
  if (res[1]!=0) res[1][1]=a467;
  a467=(a014*a472);
  a491=(a424*a480);
  a467=(a467+a491);
  a491=(a342*a480);
  a604=(a014*a510);
  a491=(a491+a604);
  a491=(a467-a491);
  a604=(a256*a510);
  a596=(a342*a566);
  a604=(a604+a596);
  a491=(a491-a604);
  a604=(a022*a472);
  a596=(a424*a488);
  a604=(a604+a596);
  a491=(a491-a604);
  a604=(a022*a470);
  a596=(a431*a488);
  a604=(a604+a596);
  a491=(a491-a604);
  a510=(a022*a510);
  a604=(a342*a488);
  a510=(a510+a604);
  a491=(a491+a510);
  a510=arg[6]? arg[6][1] : 0;
  a604=(a026*a510);
  a596=(a441*a490);
  a604=(a604+a596);
  a604=(a066*a604);
  a517=(a442*a517);
  a604=(a604+a517);
  a491=(a491+a604);
  a491=(a491/a443);
  a440=(a440/a443);
  a604=arg[6]? arg[6][2] : 0;
  a517=(a440*a604);
  a491=(a491-a517);
  if (res[1]!=0) res[1][2]=a491;
  a491=(a022*a487);
  a517=(a057*a488);
  a491=(a491+a517);
  a517=(a022*a479);
  a596=(a166*a488);
  a517=(a517+a596);
  a491=(a491+a517);
  a517=(a022*a567);
  a596=(a285*a488);
  a517=(a517+a596);
  a491=(a491+a517);
  a517=(a014*a487);
  a596=(a057*a480);
  a517=(a517+a596);
  a491=(a491-a517);
  a480=(a285*a480);
  a596=(a014*a567);
  a480=(a480+a596);
  a491=(a491-a480);
  a567=(a256*a567);
  a566=(a285*a566);
  a567=(a567+a566);
  a491=(a491-a567);
  a510=(a276*a510);
  a571=(a441*a571);
  a510=(a510+a571);
  a510=(a026*a510);
  a490=(a446*a490);
  a510=(a510+a490);
  a491=(a491-a510);
  a491=(a491/a443);
  a444=(a444/a443);
  a604=(a444*a604);
  a491=(a491-a604);
  if (res[1]!=0) res[1][3]=a491;
  a511=(a447*a511);
  a491=arg[6]? arg[6][29] : 0;
  a491=(a060*a491);
  a511=(a511+a491);
  a476=(a449*a476);
  a491=arg[6]? arg[6][24] : 0;
  a491=(a011*a491);
  a476=(a476+a491);
  a491=(a479+a487);
  a491=(a491-a486);
  a491=(a367+a491);
  a476=(a476+a491);
  a511=(a511+a476);
  a511=(a511/a450);
  a448=(a448/a450);
  a476=arg[6]? arg[6][17] : 0;
  a491=(a448*a476);
  a511=(a511-a491);
  a511=(-a511);
  if (res[1]!=0) res[1][4]=a511;
  a509=(a451*a509);
  a511=arg[6]? arg[6][30] : 0;
  a511=(a425*a511);
  a509=(a509+a511);
  a498=(a453*a498);
  a511=arg[6]? arg[6][25] : 0;
  a511=(a041*a511);
  a498=(a498+a511);
  a576=(a450*a576);
  a511=(a438*a476);
  a576=(a576+a511);
  a511=(a470+a472);
  a511=(a484+a511);
  a511=(a282+a511);
  a576=(a576+a511);
  a498=(a498+a576);
  a509=(a509+a498);
  a509=(a509/a450);
  a452=(a452/a450);
  a476=(a452*a476);
  a509=(a509-a476);
  a509=(-a509);
  if (res[1]!=0) res[1][5]=a509;
  a509=(a015*a472);
  a476=(a424*a481);
  a509=(a509+a476);
  a476=(a015*a470);
  a498=(a431*a481);
  a476=(a476+a498);
  a509=(a509+a476);
  a476=(a436*a481);
  a498=(a015*a484);
  a476=(a476+a498);
  a509=(a509+a476);
  a476=(a437*a481);
  a498=(a015*a282);
  a476=(a476+a498);
  a509=(a509+a476);
  a509=(a509-a467);
  a505=(a439*a505);
  a467=arg[6]? arg[6][26] : 0;
  a467=(a048*a467);
  a505=(a505+a467);
  a509=(a509-a505);
  a578=(a455*a578);
  a505=arg[6]? arg[6][31] : 0;
  a505=(a428*a505);
  a578=(a578+a505);
  a509=(a509-a578);
  a578=(a436*a488);
  a505=(a022*a484);
  a578=(a578+a505);
  a509=(a509-a578);
  a578=(a437*a488);
  a505=(a022*a282);
  a578=(a578+a505);
  a509=(a509-a578);
  a509=(a509/a456);
  a454=(a454/a456);
  a578=arg[6]? arg[6][18] : 0;
  a578=(a454*a578);
  a509=(a509-a578);
  if (res[1]!=0) res[1][6]=a509;
  a472=(a043*a472);
  a509=(a424*a500);
  a472=(a472+a509);
  a509=arg[6]? arg[6][56] : 0;
  a472=(a472-a509);
  a470=(a043*a470);
  a578=(a431*a500);
  a470=(a470+a578);
  a472=(a472+a470);
  a470=(a436*a500);
  a484=(a043*a484);
  a470=(a470+a484);
  a472=(a472+a470);
  a500=(a437*a500);
  a282=(a043*a282);
  a500=(a500+a282);
  a472=(a472+a500);
  a500=(a018*a487);
  a282=(a057*a483);
  a500=(a500+a282);
  a472=(a472-a500);
  a500=(a018*a479);
  a282=(a166*a483);
  a500=(a500+a282);
  a472=(a472-a500);
  a500=(a354*a483);
  a282=(a018*a486);
  a500=(a500+a282);
  a472=(a472+a500);
  a483=(a392*a483);
  a500=(a018*a367);
  a483=(a483+a500);
  a472=(a472-a483);
  a485=(a459*a485);
  a483=arg[6]? arg[6][27] : 0;
  a483=(a019*a483);
  a485=(a485+a483);
  a472=(a472-a485);
  a516=(a460*a516);
  a485=arg[6]? arg[6][32] : 0;
  a485=(a064*a485);
  a516=(a516+a485);
  a472=(a472-a516);
  a472=(a472/a461);
  a457=(a457/a461);
  a516=arg[6]? arg[6][19] : 0;
  a516=(a457*a516);
  a472=(a472-a516);
  if (res[1]!=0) res[1][7]=a472;
  a472=(a354*a488);
  a516=(a022*a486);
  a472=(a472+a516);
  a517=(a517-a472);
  a488=(a392*a488);
  a472=(a022*a367);
  a488=(a488+a472);
  a517=(a517+a488);
  a487=(a015*a487);
  a488=(a057*a481);
  a487=(a487+a488);
  a517=(a517-a487);
  a479=(a015*a479);
  a487=(a166*a481);
  a479=(a479+a487);
  a517=(a517-a479);
  a479=(a354*a481);
  a486=(a015*a486);
  a479=(a479+a486);
  a517=(a517+a479);
  a481=(a392*a481);
  a367=(a015*a367);
  a481=(a481+a367);
  a517=(a517-a481);
  a478=(a462*a478);
  a481=arg[6]? arg[6][28] : 0;
  a481=(a013*a481);
  a478=(a478+a481);
  a517=(a517-a478);
  a513=(a463*a513);
  a478=arg[6]? arg[6][33] : 0;
  a478=(a062*a478);
  a513=(a513+a478);
  a517=(a517-a513);
  a517=(a517/a464);
  a445=(a445/a464);
  a513=arg[6]? arg[6][20] : 0;
  a513=(a445*a513);
  a517=(a517-a513);
  if (res[1]!=0) res[1][8]=a517;
  a517=(a458*a547);
  a509=(a248*a509);
  a517=(a517+a509);
  a517=(a517/a252);
  a465=(a465/a252);
  a509=(a465*a533);
  a517=(a517-a509);
  a547=(a279*a547);
  a150=(a268?a150:0);
  a150=(a150+a575);
  a499=(-a499);
  a499=(a295?a499:0);
  a150=(a150+a499);
  a150=(a150-a475);
  a150=(a248*a150);
  a547=(a547+a150);
  a547=(a250*a547);
  a556=(a338*a556);
  a547=(a547+a556);
  a547=(a547/a252);
  a278=(a278/a252);
  a533=(a278*a533);
  a547=(a547-a533);
  a517=(a517-a547);
  a517=(a517/a466);
  a286=(a286/a466);
  a547=arg[6]? arg[6][58] : 0;
  a547=(a286*a547);
  a517=(a517-a547);
  if (res[1]!=0) res[1][9]=a517;
  a517=arg[6]? arg[6][111] : 0;
  a547=(a000*a517);
  a533=(a005*a547);
  a556=arg[6]? arg[6][108] : 0;
  a556=(a003*a556);
  a150=(a002*a556);
  a533=(a533+a150);
  a150=(a055*a533);
  a475=arg[6]? arg[6][105] : 0;
  a475=(a008*a475);
  a499=arg[4]? arg[4][10] : 0;
  a575=arg[4]? arg[4][14] : 0;
  a509=(a499-a575);
  a513=arg[4]? arg[4][18] : 0;
  a478=(a016*a513);
  a481=arg[6]? arg[6][69] : 0;
  a367=arg[6]? arg[6][88] : 0;
  a479=(a481-a367);
  a486=(a013*a479);
  a478=(a478+a486);
  a478=(a509+a478);
  a486=arg[6]? arg[6][87] : 0;
  a487=(a019*a486);
  a488=arg[4]? arg[4][17] : 0;
  a472=(a018*a488);
  a487=(a487+a472);
  a478=(a478-a487);
  a472=arg[4]? arg[4][13] : 0;
  a516=(a023*a472);
  a485=arg[6]? arg[6][70] : 0;
  a483=(a481-a485);
  a500=(a021*a483);
  a516=(a516+a500);
  a478=(a478-a516);
  a516=(a038*a478);
  a500=arg[6]? arg[6][68] : 0;
  a282=(a025*a500);
  a282=(a028*a282);
  a470=(a032*a282);
  a484=arg[6]? arg[6][106] : 0;
  a484=(a484/a031);
  a578=arg[6]? arg[6][107] : 0;
  a578=(a030*a578);
  a484=(a484-a578);
  a484=(a027*a484);
  a470=(a470-a484);
  a484=(a034*a470);
  a578=(a036*a484);
  a470=(a033*a470);
  a505=(a024*a470);
  a467=(a578-a505);
  a476=(a017*a467);
  a516=(a516+a476);
  a516=(a475+a516);
  a476=arg[4]? arg[4][11] : 0;
  a498=arg[4]? arg[4][15] : 0;
  a576=(a476-a498);
  a511=arg[6]? arg[6][86] : 0;
  a491=(a019*a511);
  a604=(a043*a488);
  a491=(a491+a604);
  a604=(a576+a491);
  a510=arg[4]? arg[4][12] : 0;
  a490=(a023*a510);
  a571=(a046*a483);
  a490=(a490+a571);
  a490=(a604+a490);
  a571=arg[4]? arg[4][16] : 0;
  a567=(a016*a571);
  a566=(a048*a479);
  a567=(a567+a566);
  a490=(a490-a567);
  a567=(a052*a490);
  a566=(a050*a484);
  a480=(a036*a470);
  a596=(a566-a480);
  a592=(a047*a596);
  a567=(a567+a592);
  a516=(a516+a567);
  a516=(a474*a516);
  a516=(a053*a516);
  a516=(a006*a516);
  a150=(a150+a516);
  a516=(a038*a150);
  a467=(a056*a467);
  a516=(a516+a467);
  a467=arg[6]? arg[6][110] : 0;
  a567=(a063*a467);
  a592=arg[5]? arg[5][10] : 0;
  a607=arg[5]? arg[5][14] : 0;
  a614=(a592-a607);
  a608=arg[5]? arg[5][18] : 0;
  a619=(a016*a608);
  a554=(a062*a479);
  a619=(a619+a554);
  a619=(a614+a619);
  a554=(a064*a486);
  a297=arg[5]? arg[5][17] : 0;
  a254=(a018*a297);
  a554=(a554+a254);
  a619=(a619-a554);
  a254=arg[5]? arg[5][13] : 0;
  a503=(a023*a254);
  a590=(a066*a483);
  a503=(a503+a590);
  a619=(a619-a503);
  a619=(a058*a619);
  a567=(a567+a619);
  a516=(a516-a567);
  a567=(a071*a533);
  a619=(a035*a478);
  a503=(a067*a484);
  a505=(a503-a505);
  a590=(a017*a505);
  a619=(a619+a590);
  a619=(a475+a619);
  a590=(a051*a490);
  a566=(a566+a480);
  a569=(a047*a566);
  a590=(a590+a569);
  a619=(a619+a590);
  a619=(a514*a619);
  a619=(a070*a619);
  a619=(a006*a619);
  a567=(a567+a619);
  a619=(a035*a567);
  a505=(a072*a505);
  a619=(a619+a505);
  a516=(a516+a619);
  a619=(a084*a533);
  a505=(a077*a478);
  a590=(a075*a484);
  a569=(a073*a470);
  a563=(a590-a569);
  a492=(a017*a563);
  a505=(a505+a492);
  a505=(a475+a505);
  a492=(a082*a490);
  a502=(a080*a484);
  a197=(a075*a470);
  a557=(a502-a197);
  a504=(a047*a557);
  a492=(a492+a504);
  a505=(a505+a492);
  a505=(a495*a505);
  a505=(a083*a505);
  a505=(a006*a505);
  a619=(a619+a505);
  a505=(a077*a619);
  a563=(a085*a563);
  a505=(a505+a563);
  a516=(a516+a505);
  a505=(a090*a533);
  a563=(a074*a478);
  a492=(a086*a484);
  a569=(a492-a569);
  a504=(a017*a569);
  a563=(a563+a504);
  a563=(a475+a563);
  a504=(a081*a490);
  a502=(a502+a197);
  a230=(a047*a502);
  a504=(a504+a230);
  a563=(a563+a504);
  a563=(a521*a563);
  a563=(a089*a563);
  a563=(a006*a563);
  a505=(a505+a563);
  a563=(a074*a505);
  a569=(a091*a569);
  a563=(a563+a569);
  a516=(a516+a563);
  a563=(a103*a533);
  a569=(a096*a478);
  a504=(a094*a484);
  a230=(a092*a470);
  a468=(a504-a230);
  a160=(a017*a468);
  a569=(a569+a160);
  a569=(a475+a569);
  a160=(a101*a490);
  a182=(a099*a484);
  a564=(a094*a470);
  a065=(a182-a564);
  a561=(a047*a065);
  a160=(a160+a561);
  a569=(a569+a160);
  a569=(a520*a569);
  a569=(a102*a569);
  a569=(a006*a569);
  a563=(a563+a569);
  a569=(a096*a563);
  a468=(a104*a468);
  a569=(a569+a468);
  a516=(a516+a569);
  a569=(a109*a533);
  a468=(a093*a478);
  a160=(a105*a484);
  a230=(a160-a230);
  a561=(a017*a230);
  a468=(a468+a561);
  a468=(a475+a468);
  a561=(a100*a490);
  a182=(a182+a564);
  a217=(a047*a182);
  a561=(a561+a217);
  a468=(a468+a561);
  a468=(a528*a468);
  a468=(a108*a468);
  a468=(a006*a468);
  a569=(a569+a468);
  a468=(a093*a569);
  a230=(a110*a230);
  a468=(a468+a230);
  a516=(a516+a468);
  a468=(a116*a533);
  a230=(a037*a478);
  a561=(a050*a470);
  a578=(a578-a561);
  a217=(a017*a578);
  a230=(a230+a217);
  a230=(a475+a230);
  a217=(a114*a490);
  a558=(a024*a484);
  a210=(a558-a480);
  a565=(a047*a210);
  a217=(a217+a565);
  a230=(a230+a217);
  a230=(a527*a230);
  a230=(a115*a230);
  a230=(a006*a230);
  a468=(a468+a230);
  a230=(a037*a468);
  a578=(a117*a578);
  a230=(a230+a578);
  a516=(a516+a230);
  a230=(a123*a533);
  a578=(a076*a478);
  a217=(a080*a470);
  a590=(a590-a217);
  a565=(a017*a590);
  a578=(a578+a565);
  a578=(a475+a578);
  a565=(a121*a490);
  a203=(a073*a484);
  a562=(a203-a197);
  a198=(a047*a562);
  a565=(a565+a198);
  a578=(a578+a565);
  a578=(a494*a578);
  a578=(a122*a578);
  a578=(a006*a578);
  a230=(a230+a578);
  a578=(a076*a230);
  a590=(a124*a590);
  a578=(a578+a590);
  a516=(a516+a578);
  a578=(a130*a533);
  a590=(a095*a478);
  a565=(a099*a470);
  a504=(a504-a565);
  a198=(a017*a504);
  a590=(a590+a198);
  a590=(a475+a590);
  a198=(a128*a490);
  a559=(a092*a484);
  a190=(a559-a564);
  a553=(a047*a190);
  a198=(a198+a553);
  a590=(a590+a198);
  a590=(a519*a590);
  a590=(a129*a590);
  a590=(a006*a590);
  a578=(a578+a590);
  a590=(a095*a578);
  a504=(a131*a504);
  a590=(a590+a504);
  a516=(a516+a590);
  a590=(a132*a533);
  a504=(a111*a478);
  a503=(a503-a561);
  a561=(a017*a503);
  a504=(a504+a561);
  a504=(a475+a504);
  a561=(a113*a490);
  a558=(a558+a480);
  a480=(a047*a558);
  a561=(a561+a480);
  a504=(a504+a561);
  a504=(a526*a504);
  a504=(a049*a504);
  a504=(a006*a504);
  a590=(a590+a504);
  a504=(a111*a590);
  a503=(a133*a503);
  a504=(a504+a503);
  a516=(a516+a504);
  a504=(a134*a533);
  a503=(a118*a478);
  a492=(a492-a217);
  a217=(a017*a492);
  a503=(a503+a217);
  a503=(a475+a503);
  a217=(a120*a490);
  a203=(a203+a197);
  a197=(a047*a203);
  a217=(a217+a197);
  a503=(a503+a217);
  a503=(a518*a503);
  a503=(a079*a503);
  a503=(a006*a503);
  a504=(a504+a503);
  a503=(a118*a504);
  a492=(a135*a492);
  a503=(a503+a492);
  a516=(a516+a503);
  a503=(a136*a533);
  a492=(a125*a478);
  a160=(a160-a565);
  a565=(a017*a160);
  a492=(a492+a565);
  a492=(a475+a492);
  a565=(a127*a490);
  a559=(a559+a564);
  a564=(a047*a559);
  a565=(a565+a564);
  a492=(a492+a565);
  a492=(a522*a492);
  a492=(a098*a492);
  a492=(a006*a492);
  a503=(a503+a492);
  a492=(a125*a503);
  a160=(a137*a160);
  a492=(a492+a160);
  a516=(a516+a492);
  a492=(a142*a533);
  a478=(a034*a478);
  a160=(a017*a470);
  a478=(a478-a160);
  a160=(a475+a478);
  a490=(a033*a490);
  a565=(a047*a484);
  a490=(a490+a565);
  a160=(a160-a490);
  a160=(a529*a160);
  a160=(a141*a160);
  a565=(a006*a160);
  a492=(a492+a565);
  a492=(a034*a492);
  a565=(a143*a470);
  a492=(a492-a565);
  a516=(a516+a492);
  a517=(a144*a517);
  a492=(a005*a517);
  a556=(a001*a556);
  a492=(a492+a556);
  a556=(a140*a492);
  a475=(a475+a490);
  a475=(a475-a478);
  a475=(a537*a475);
  a475=(a138*a475);
  a478=(a145*a475);
  a556=(a556+a478);
  a556=(a034*a556);
  a470=(a146*a470);
  a556=(a556-a470);
  a516=(a516+a556);
  a547=(a148*a547);
  a556=arg[6]? arg[6][102] : 0;
  a556=(a004*a556);
  a470=(a002*a556);
  a547=(a547+a470);
  a470=(a164*a547);
  a478=arg[6]? arg[6][99] : 0;
  a478=(a008*a478);
  a490=(a021*a485);
  a565=(a022*a472);
  a490=(a490+a565);
  a490=(a509+a490);
  a565=(a013*a367);
  a564=(a015*a513);
  a565=(a565+a564);
  a490=(a490-a565);
  a490=(a490-a487);
  a565=(a159*a490);
  a282=(a154*a282);
  a564=arg[6]? arg[6][100] : 0;
  a564=(a564/a153);
  a217=arg[6]? arg[6][101] : 0;
  a217=(a152*a217);
  a564=(a564-a217);
  a564=(a027*a564);
  a282=(a282-a564);
  a564=(a156*a282);
  a217=(a036*a564);
  a282=(a155*a282);
  a197=(a024*a282);
  a561=(a217-a197);
  a480=(a151*a561);
  a565=(a565+a480);
  a565=(a478+a565);
  a480=(a048*a367);
  a198=(a015*a571);
  a480=(a480+a198);
  a576=(a576+a480);
  a576=(a576+a491);
  a491=(a046*a485);
  a480=(a022*a510);
  a491=(a491+a480);
  a576=(a576-a491);
  a491=(a162*a576);
  a480=(a050*a564);
  a198=(a036*a282);
  a553=(a480-a198);
  a183=(a042*a553);
  a491=(a491+a183);
  a565=(a565+a491);
  a565=(a471*a565);
  a565=(a163*a565);
  a565=(a149*a565);
  a470=(a470+a565);
  a565=(a159*a470);
  a561=(a165*a561);
  a565=(a565+a561);
  a561=arg[6]? arg[6][104] : 0;
  a491=(a061*a561);
  a183=(a066*a485);
  a555=(a022*a254);
  a183=(a183+a555);
  a614=(a614+a183);
  a183=(a062*a367);
  a555=(a015*a608);
  a183=(a183+a555);
  a614=(a614-a183);
  a614=(a614-a554);
  a614=(a167*a614);
  a491=(a491+a614);
  a565=(a565-a491);
  a491=(a170*a547);
  a614=(a157*a490);
  a554=(a067*a564);
  a197=(a554-a197);
  a183=(a151*a197);
  a614=(a614+a183);
  a614=(a478+a614);
  a183=(a161*a576);
  a480=(a480+a198);
  a555=(a042*a480);
  a183=(a183+a555);
  a614=(a614+a183);
  a614=(a512*a614);
  a614=(a169*a614);
  a614=(a149*a614);
  a491=(a491+a614);
  a614=(a157*a491);
  a197=(a171*a197);
  a614=(a614+a197);
  a565=(a565+a614);
  a614=(a180*a547);
  a197=(a174*a490);
  a183=(a075*a564);
  a555=(a073*a282);
  a175=(a183-a555);
  a546=(a151*a175);
  a197=(a197+a546);
  a197=(a478+a197);
  a546=(a178*a576);
  a168=(a080*a564);
  a548=(a075*a282);
  a501=(a168-a548);
  a524=(a042*a501);
  a546=(a546+a524);
  a197=(a197+a546);
  a197=(a531*a197);
  a197=(a179*a197);
  a197=(a149*a197);
  a614=(a614+a197);
  a197=(a174*a614);
  a175=(a181*a175);
  a197=(a197+a175);
  a565=(a565+a197);
  a197=(a185*a547);
  a175=(a172*a490);
  a546=(a086*a564);
  a555=(a546-a555);
  a524=(a151*a555);
  a175=(a175+a524);
  a175=(a478+a175);
  a524=(a177*a576);
  a168=(a168+a548);
  a534=(a042*a168);
  a524=(a524+a534);
  a175=(a175+a524);
  a175=(a544*a175);
  a175=(a184*a175);
  a175=(a149*a175);
  a197=(a197+a175);
  a175=(a172*a197);
  a555=(a186*a555);
  a175=(a175+a555);
  a565=(a565+a175);
  a175=(a195*a547);
  a555=(a189*a490);
  a524=(a094*a564);
  a534=(a092*a282);
  a570=(a524-a534);
  a147=(a151*a570);
  a555=(a555+a147);
  a555=(a478+a555);
  a147=(a193*a576);
  a508=(a099*a564);
  a106=(a094*a282);
  a493=(a508-a106);
  a139=(a042*a493);
  a147=(a147+a139);
  a555=(a555+a147);
  a555=(a543*a555);
  a555=(a194*a555);
  a555=(a149*a555);
  a175=(a175+a555);
  a555=(a189*a175);
  a570=(a196*a570);
  a555=(a555+a570);
  a565=(a565+a555);
  a555=(a200*a547);
  a570=(a187*a490);
  a147=(a105*a564);
  a534=(a147-a534);
  a139=(a151*a534);
  a570=(a570+a139);
  a570=(a478+a570);
  a139=(a192*a576);
  a508=(a508+a106);
  a469=(a042*a508);
  a139=(a139+a469);
  a570=(a570+a139);
  a570=(a551*a570);
  a570=(a199*a570);
  a570=(a149*a570);
  a555=(a555+a570);
  a570=(a187*a555);
  a534=(a201*a534);
  a570=(a570+a534);
  a565=(a565+a570);
  a570=(a207*a547);
  a534=(a158*a490);
  a139=(a050*a282);
  a217=(a217-a139);
  a469=(a151*a217);
  a534=(a534+a469);
  a534=(a478+a534);
  a469=(a205*a576);
  a039=(a024*a564);
  a087=(a039-a198);
  a541=(a042*a087);
  a469=(a469+a541);
  a534=(a534+a469);
  a534=(a550*a534);
  a534=(a206*a534);
  a534=(a149*a534);
  a570=(a570+a534);
  a534=(a158*a570);
  a217=(a208*a217);
  a534=(a534+a217);
  a565=(a565+a534);
  a534=(a214*a547);
  a217=(a173*a490);
  a469=(a080*a282);
  a183=(a183-a469);
  a541=(a151*a183);
  a217=(a217+a541);
  a217=(a478+a217);
  a541=(a212*a576);
  a068=(a073*a564);
  a538=(a068-a548);
  a126=(a042*a538);
  a541=(a541+a126);
  a217=(a217+a541);
  a217=(a009*a217);
  a217=(a213*a217);
  a217=(a149*a217);
  a534=(a534+a217);
  a217=(a173*a534);
  a183=(a215*a183);
  a217=(a217+a183);
  a565=(a565+a217);
  a217=(a221*a547);
  a183=(a188*a490);
  a541=(a099*a282);
  a524=(a524-a541);
  a126=(a151*a524);
  a183=(a183+a126);
  a183=(a478+a183);
  a126=(a219*a576);
  a535=(a092*a564);
  a119=(a535-a106);
  a542=(a042*a119);
  a126=(a126+a542);
  a183=(a183+a126);
  a183=(a540*a183);
  a183=(a220*a183);
  a183=(a149*a183);
  a217=(a217+a183);
  a183=(a188*a217);
  a524=(a222*a524);
  a183=(a183+a524);
  a565=(a565+a183);
  a183=(a223*a547);
  a524=(a202*a490);
  a554=(a554-a139);
  a139=(a151*a554);
  a524=(a524+a139);
  a524=(a478+a524);
  a139=(a204*a576);
  a039=(a039+a198);
  a198=(a042*a039);
  a139=(a139+a198);
  a524=(a524+a139);
  a524=(a549*a524);
  a524=(a044*a524);
  a524=(a149*a524);
  a183=(a183+a524);
  a524=(a202*a183);
  a554=(a224*a554);
  a524=(a524+a554);
  a565=(a565+a524);
  a524=(a225*a547);
  a554=(a209*a490);
  a546=(a546-a469);
  a469=(a151*a546);
  a554=(a554+a469);
  a554=(a478+a554);
  a469=(a211*a576);
  a068=(a068+a548);
  a548=(a042*a068);
  a469=(a469+a548);
  a554=(a554+a469);
  a554=(a515*a554);
  a554=(a176*a554);
  a554=(a149*a554);
  a524=(a524+a554);
  a554=(a209*a524);
  a546=(a226*a546);
  a554=(a554+a546);
  a565=(a565+a554);
  a554=(a227*a547);
  a546=(a216*a490);
  a147=(a147-a541);
  a541=(a151*a147);
  a546=(a546+a541);
  a546=(a478+a546);
  a541=(a218*a576);
  a535=(a535+a106);
  a106=(a042*a535);
  a541=(a541+a106);
  a546=(a546+a541);
  a546=(a545*a546);
  a546=(a191*a546);
  a546=(a149*a546);
  a554=(a554+a546);
  a546=(a216*a554);
  a147=(a228*a147);
  a546=(a546+a147);
  a565=(a565+a546);
  a546=(a233*a547);
  a490=(a156*a490);
  a147=(a151*a282);
  a490=(a490-a147);
  a147=(a478+a490);
  a576=(a155*a576);
  a541=(a042*a564);
  a576=(a576+a541);
  a147=(a147-a576);
  a147=(a552*a147);
  a147=(a232*a147);
  a541=(a149*a147);
  a546=(a546+a541);
  a546=(a156*a546);
  a541=(a234*a282);
  a546=(a546-a541);
  a565=(a565+a546);
  a517=(a148*a517);
  a556=(a001*a556);
  a517=(a517+a556);
  a556=(a231*a517);
  a478=(a478+a576);
  a478=(a478-a490);
  a478=(a229*a478);
  a478=(a054*a478);
  a490=(a235*a478);
  a556=(a556+a490);
  a556=(a156*a556);
  a282=(a236*a282);
  a556=(a556-a282);
  a565=(a565+a556);
  a556=(a516+a565);
  a282=arg[6]? arg[6][65] : 0;
  a490=(a239*a282);
  a576=(a401*a500);
  a576=(a238*a576);
  a490=(a490+a576);
  a576=(a242*a490);
  a546=(a241*a513);
  a541=(a485-a367);
  a106=(a013*a541);
  a546=(a546+a106);
  a509=(a509+a546);
  a546=(a509-a487);
  a106=arg[6]? arg[6][72] : 0;
  a469=(a245*a106);
  a548=arg[6]? arg[6][73] : 0;
  a139=(a028*a500);
  a548=(a548+a139);
  a139=(a244*a548);
  a139=(a243*a139);
  a469=(a469+a139);
  a546=(a546+a469);
  a546=(a240*a546);
  a576=(a576+a546);
  a556=(a556+a576);
  a576=arg[6]? arg[6][119] : 0;
  a546=(a274*a576);
  a139=arg[5]? arg[5][19] : 0;
  a139=(a248*a139);
  a198=arg[6]? arg[6][113] : 0;
  a126=(a270*a198);
  a139=(a139+a126);
  a139=(a250*a139);
  a126=arg[6]? arg[6][115] : 0;
  a542=(a271*a126);
  a139=(a139+a542);
  a139=(a139/a252);
  a542=arg[6]? arg[6][112] : 0;
  a112=(a272*a542);
  a139=(a139-a112);
  a112=(a257*a254);
  a539=arg[6]? arg[6][71] : 0;
  a107=(a481+a539);
  a107=(a107-a485);
  a536=(a066*a107);
  a112=(a112+a536);
  a592=(a592-a112);
  a592=(a259*a592);
  a112=arg[6]? arg[6][114] : 0;
  a536=(a258*a112);
  a097=(a059*a536);
  a592=(a592+a097);
  a097=(a139+a592);
  a530=arg[5]? arg[5][11] : 0;
  a088=arg[5]? arg[5][12] : 0;
  a532=(a257*a088);
  a078=(a276*a107);
  a532=(a532+a078);
  a532=(a530+a532);
  a532=(a258*a532);
  a112=(a259*a112);
  a078=(a277*a112);
  a532=(a532-a078);
  a097=(a097-a532);
  a097=(a269*a097);
  a546=(a546+a097);
  a097=(-a546);
  a097=(a268?a097:0);
  a078=arg[4]? arg[4][19] : 0;
  a078=(a248*a078);
  a523=(a247*a198);
  a078=(a078+a523);
  a078=(a250*a078);
  a523=(a249*a126);
  a078=(a078+a523);
  a078=(a078/a252);
  a523=(a251*a542);
  a078=(a078-a523);
  a523=arg[6]? arg[6][124] : 0;
  a069=(a078-a523);
  a525=arg[6]? arg[6][120] : 0;
  a069=(a069-a525);
  a472=(a257*a472);
  a506=(a021*a107);
  a472=(a472+a506);
  a499=(a499-a472);
  a499=(a259*a499);
  a472=(a010*a536);
  a499=(a499+a472);
  a069=(a069+a499);
  a472=arg[6]? arg[6][125] : 0;
  a472=(a265*a472);
  a506=arg[6]? arg[6][126] : 0;
  a507=(a026*a542);
  a496=(a252*a500);
  a507=(a507+a496);
  a496=(a028*a507);
  a506=(a506+a496);
  a506=(a262*a506);
  a506=(a261*a506);
  a472=(a472+a506);
  a069=(a069-a472);
  a510=(a257*a510);
  a107=(a046*a107);
  a510=(a510+a107);
  a476=(a476+a510);
  a476=(a258*a476);
  a510=(a040*a112);
  a476=(a476-a510);
  a069=(a069-a476);
  a069=(a573*a069);
  a069=(a331*a069);
  a510=arg[6]? arg[6][116] : 0;
  a107=arg[6]? arg[6][117] : 0;
  a472=(a107-a510);
  a472=(a304*a472);
  a506=arg[6]? arg[6][118] : 0;
  a613=arg[6]? arg[6][122] : 0;
  a506=(a506-a613);
  a489=(a008*a542);
  a489=(a026*a489);
  a482=(a293*a500);
  a489=(a489+a482);
  a489=(a028*a489);
  a489=(a582*a489);
  a506=(a506+a489);
  a506=(a506/a299);
  a507=(a263*a507);
  a507=(a281*a507);
  a507=(a582*a507);
  a507=(a298*a507);
  a507=(a584*a507);
  a482=(a292*a507);
  a482=(a506-a482);
  a482=(a300*a482);
  a482=(a302*a482);
  a612=(2.*a482);
  a609=(a585*a482);
  a618=(a301*a609);
  a477=(a303*a482);
  a618=(a618+a477);
  a612=(a612-a618);
  a612=(a577*a612);
  a489=(a489-a613);
  a489=(a489/a299);
  a613=(a305*a507);
  a613=(a489-a613);
  a613=(a306*a613);
  a613=(a308*a613);
  a618=(2.*a613);
  a477=(a589*a613);
  a574=(a307*a477);
  a621=(a309*a613);
  a574=(a574+a621);
  a618=(a618-a574);
  a618=(a587*a618);
  a574=(a311*a507);
  a574=(a489-a574);
  a574=(a312*a574);
  a574=(a314*a574);
  a621=(2.*a574);
  a622=(a594*a574);
  a623=(a313*a622);
  a624=(a315*a574);
  a623=(a623+a624);
  a621=(a621-a623);
  a621=(a591*a621);
  a618=(a618+a621);
  a621=(a316*a507);
  a489=(a489-a621);
  a489=(a317*a489);
  a489=(a319*a489);
  a621=(2.*a489);
  a623=(a597*a489);
  a624=(a318*a623);
  a625=(a320*a489);
  a624=(a624+a625);
  a621=(a621-a624);
  a621=(a593*a621);
  a618=(a618+a621);
  a612=(a612-a618);
  a618=(a310*a507);
  a618=(a506-a618);
  a618=(a321*a618);
  a618=(a323*a618);
  a621=(2.*a618);
  a624=(a600*a618);
  a625=(a322*a624);
  a626=(a324*a618);
  a625=(a625+a626);
  a621=(a621-a625);
  a621=(a588*a621);
  a612=(a612+a621);
  a507=(a325*a507);
  a506=(a506-a507);
  a506=(a029*a506);
  a506=(a327*a506);
  a507=(2.*a506);
  a621=(a289*a506);
  a625=(a326*a621);
  a626=(a328*a506);
  a625=(a625+a626);
  a507=(a507-a625);
  a507=(a599*a507);
  a612=(a612+a507);
  a612=(a288?a612:0);
  a477=(a025*a477);
  a477=(a307*a477);
  a507=(a330*a613);
  a477=(a477+a507);
  a613=(a613+a574);
  a613=(a613+a489);
  a477=(a477-a613);
  a622=(a025*a622);
  a622=(a313*a622);
  a574=(a332*a574);
  a622=(a622+a574);
  a477=(a477+a622);
  a623=(a025*a623);
  a623=(a318*a623);
  a489=(a333*a489);
  a623=(a623+a489);
  a477=(a477+a623);
  a609=(a008*a609);
  a609=(a301*a609);
  a623=(a334*a482);
  a609=(a609+a623);
  a477=(a477+a609);
  a624=(a008*a624);
  a624=(a322*a624);
  a609=(a335*a618);
  a624=(a624+a609);
  a477=(a477+a624);
  a621=(a008*a621);
  a621=(a326*a621);
  a624=(a336*a506);
  a621=(a621+a624);
  a477=(a477+a621);
  a477=(a477+a482);
  a477=(a477+a618);
  a477=(a477+a506);
  a477=(a329?a477:0);
  a612=(a612+a477);
  a612=(a287*a612);
  a472=(a472+a612);
  a472=(a510+a472);
  a472=(a283?a472:0);
  a107=(a291?a107:0);
  a510=(a290?a510:0);
  a107=(a107+a510);
  a107=(a337?a107:0);
  a472=(a472+a107);
  a107=(a267*a472);
  a069=(a069+a107);
  a097=(a097-a069);
  a107=(a259*a097);
  a510=(a280*a536);
  a107=(a107+a510);
  a576=(a273*a576);
  a592=(a592-a139);
  a592=(a592+a532);
  a592=(a269*a592);
  a576=(a576+a592);
  a592=(a295?a576:0);
  a523=(a523+a525);
  a523=(a523+a078);
  a499=(a499-a523);
  a499=(a499+a476);
  a476=arg[6]? arg[6][127] : 0;
  a476=(a264*a476);
  a523=arg[6]? arg[6][128] : 0;
  a523=(a523+a496);
  a523=(a253*a523);
  a523=(a266*a523);
  a476=(a476+a523);
  a499=(a499-a476);
  a499=(a572*a499);
  a499=(a331*a499);
  a472=(a255*a472);
  a499=(a499+a472);
  a592=(a592+a499);
  a472=(a259*a592);
  a536=(a296*a536);
  a472=(a472+a536);
  a107=(a107-a472);
  a556=(a556+a107);
  a509=(a509+a469);
  a509=(a509-a487);
  a487=(a020*a509);
  a469=arg[6]? arg[6][80] : 0;
  a472=(a012*a469);
  a487=(a487+a472);
  a472=(a347*a487);
  a536=arg[6]? arg[6][74] : 0;
  a476=(a497*a536);
  a523=(a346*a476);
  a496=(a007*a509);
  a106=(a244*a106);
  a548=(a245*a548);
  a548=(a243*a548);
  a106=(a106-a548);
  a548=(a604+a106);
  a078=(a241*a571);
  a541=(a048*a541);
  a078=(a078+a541);
  a548=(a548-a078);
  a541=(a260*a548);
  a496=(a496+a541);
  a541=(a341*a496);
  a523=(a523+a541);
  a523=(a523/a473);
  a541=(a523-a536);
  a541=(a568*a541);
  a525=(a246*a541);
  a472=(a472+a525);
  a472=(a472/a345);
  a525=(a348*a523);
  a472=(a472-a525);
  a525=(a020*a548);
  a469=(a343*a469);
  a525=(a525+a469);
  a469=(a350*a525);
  a532=arg[6]? arg[6][81] : 0;
  a139=(a349*a532);
  a469=(a469+a139);
  a469=(a347*a469);
  a139=(a351*a541);
  a469=(a469+a139);
  a469=(a353*a469);
  a469=(a469/a345);
  a139=(a352*a523);
  a469=(a469-a139);
  a472=(a472+a469);
  a556=(a556-a472);
  a469=arg[6]? arg[6][75] : 0;
  a469=(a284*a469);
  a469=(a356*a469);
  a139=arg[6]? arg[6][76] : 0;
  a139=(a355*a139);
  a469=(a469+a139);
  a469=(a359*a469);
  a139=arg[6]? arg[6][77] : 0;
  a139=(a358*a139);
  a139=(a357*a139);
  a469=(a469+a139);
  a469=(a469/a361);
  a139=arg[6]? arg[6][79] : 0;
  a510=(a360*a139);
  a469=(a469-a510);
  a510=(a560*a469);
  a510=(a387*a510);
  a139=(a139/a339);
  a612=(a364*a536);
  a139=(a139-a612);
  a139=(a294*a139);
  a139=(a139/a370);
  a496=(a496/a340);
  a476=(a586*a476);
  a496=(a496-a476);
  a476=(a366*a496);
  a476=(a476/a369);
  a496=(a583*a496);
  a612=(a598*a496);
  a476=(a476-a612);
  a612=(a601*a476);
  a139=(a139+a612);
  a612=(a139/a372);
  a477=(a476/a371);
  a506=(a595*a477);
  a612=(a612+a506);
  a612=(a386*a612);
  a476=(a375*a476);
  a506=(a374*a477);
  a506=(a581*a506);
  a618=(a368*a506);
  a476=(a476+a618);
  a618=(a602*a476);
  a482=(a476+a618);
  a618=(a376*a618);
  a621=(a377*a476);
  a618=(a618+a621);
  a482=(a482+a618);
  a618=(a376*a618);
  a621=(a379*a476);
  a618=(a618+a621);
  a482=(a482+a618);
  a618=(a376*a618);
  a621=(a380*a476);
  a618=(a618+a621);
  a482=(a482+a618);
  a618=(a376*a618);
  a621=(a381*a476);
  a618=(a618+a621);
  a621=(a482+a618);
  a618=(a376*a618);
  a624=(a382*a476);
  a618=(a618+a624);
  a621=(a621+a618);
  a618=(a376*a618);
  a624=(a384*a476);
  a618=(a618+a624);
  a624=(a621+a618);
  a618=(a376*a618);
  a476=(a385*a476);
  a618=(a618+a476);
  a624=(a624+a618);
  a624=(a362*a624);
  a624=(a373*a624);
  a612=(a612+a624);
  a612=(a363*a612);
  a510=(a510+a612);
  a612=(a391*a510);
  a509=(a389*a509);
  a496=(a496/a390);
  a496=(a606*a496);
  a624=(a012*a496);
  a509=(a509-a624);
  a509=(a509/a339);
  a624=(a603*a536);
  a509=(a509-a624);
  a624=(a388*a509);
  a612=(a612+a624);
  a469=(a579*a469);
  a624=(a383*a469);
  a618=(a395*a139);
  a476=(a506/a372);
  a609=(a610*a477);
  a476=(a476+a609);
  a476=(a365*a476);
  a618=(a618+a476);
  a618=(a393*a618);
  a621=(a362*a621);
  a621=(a396*a621);
  a618=(a618+a621);
  a618=(a394*a618);
  a624=(a624+a618);
  a618=(a399*a624);
  a621=arg[6]? arg[6][78] : 0;
  a621=(2.*a621);
  a476=(a398*a621);
  a609=(a397*a476);
  a618=(a618-a609);
  a609=(a408*a618);
  a623=(2.*a500);
  a623=(a028*a623);
  a623=(2.*a623);
  a489=(a402*a623);
  a622=(a406*a489);
  a548=(a389*a548);
  a574=(a343*a496);
  a548=(a548-a574);
  a548=(a548/a339);
  a536=(a616*a536);
  a548=(a548-a536);
  a536=(a615*a548);
  a574=(a617*a509);
  a536=(a536-a574);
  a574=(a404*a536);
  a613=(a405*a548);
  a574=(a574+a613);
  a613=(a391*a548);
  a507=(a404*a509);
  a613=(a613+a507);
  a613=(2.*a613);
  a507=(a391*a613);
  a625=(a407*a509);
  a507=(a507+a625);
  a574=(a574-a507);
  a507=(a403*a574);
  a622=(a622+a507);
  a536=(a391*a536);
  a507=(a405*a509);
  a536=(a536+a507);
  a613=(a404*a613);
  a507=(a407*a548);
  a613=(a613+a507);
  a536=(a536+a613);
  a613=(a402*a536);
  a623=(a403*a623);
  a507=(a409*a623);
  a613=(a613-a507);
  a622=(a622-a613);
  a613=(a400*a622);
  a609=(a609+a613);
  a612=(a612+a609);
  a624=(a398*a624);
  a621=(a399*a621);
  a609=(a397*a621);
  a624=(a624+a609);
  a609=(a411*a624);
  a613=(a402*a574);
  a507=(a406*a623);
  a613=(a613-a507);
  a507=(a409*a489);
  a625=(a403*a536);
  a507=(a507+a625);
  a613=(a613+a507);
  a507=(a410*a613);
  a609=(a609+a507);
  a612=(a612-a609);
  a469=(a378*a469);
  a139=(a412*a139);
  a506=(a611*a506);
  a506=(a506/a372);
  a477=(a620*a477);
  a506=(a506+a477);
  a506=(a365*a506);
  a139=(a139+a506);
  a139=(a414*a139);
  a482=(a362*a482);
  a482=(a413*a482);
  a139=(a139+a482);
  a139=(a394*a139);
  a469=(a469+a139);
  a139=(a399*a469);
  a476=(a415*a476);
  a139=(a139-a476);
  a476=(a420*a139);
  a482=(a418*a489);
  a506=(a404*a574);
  a477=(a406*a548);
  a506=(a506+a477);
  a477=(a391*a536);
  a609=(a409*a509);
  a477=(a477+a609);
  a506=(a506-a477);
  a477=(a404*a506);
  a609=(a417*a548);
  a477=(a477+a609);
  a574=(a391*a574);
  a609=(a406*a509);
  a574=(a574+a609);
  a536=(a404*a536);
  a609=(a409*a548);
  a536=(a536+a609);
  a574=(a574+a536);
  a536=(a391*a574);
  a609=(a419*a509);
  a536=(a536+a609);
  a477=(a477-a536);
  a536=(a403*a477);
  a482=(a482+a536);
  a506=(a391*a506);
  a509=(a417*a509);
  a506=(a506+a509);
  a574=(a404*a574);
  a509=(a419*a548);
  a574=(a574+a509);
  a506=(a506+a574);
  a574=(a402*a506);
  a509=(a421*a623);
  a574=(a574-a509);
  a482=(a482-a574);
  a574=(a416*a482);
  a476=(a476+a574);
  a612=(a612-a476);
  a469=(a398*a469);
  a621=(a415*a621);
  a469=(a469+a621);
  a621=(a423*a469);
  a477=(a402*a477);
  a623=(a418*a623);
  a477=(a477-a623);
  a489=(a421*a489);
  a506=(a403*a506);
  a489=(a489+a506);
  a477=(a477+a489);
  a489=(a422*a477);
  a621=(a621+a489);
  a612=(a612+a621);
  a612=(a612/a389);
  a621=(a605*a496);
  a612=(a612+a621);
  a556=(a556+a612);
  a556=(a556/a238);
  a621=(a237*a282);
  a556=(a556-a621);
  if (res[1]!=0) res[1][10]=a556;
  a150=(a052*a150);
  a596=(a056*a596);
  a150=(a150+a596);
  a467=(a427*a467);
  a596=arg[5]? arg[5][15] : 0;
  a530=(a530-a596);
  a556=(a064*a511);
  a621=(a043*a297);
  a556=(a556+a621);
  a621=(a530+a556);
  a489=(a023*a088);
  a483=(a276*a483);
  a489=(a489+a483);
  a621=(a621+a489);
  a489=arg[5]? arg[5][16] : 0;
  a483=(a016*a489);
  a479=(a428*a479);
  a483=(a483+a479);
  a621=(a621-a483);
  a621=(a058*a621);
  a467=(a467+a621);
  a150=(a150-a467);
  a567=(a051*a567);
  a566=(a072*a566);
  a567=(a567+a566);
  a150=(a150+a567);
  a619=(a082*a619);
  a557=(a085*a557);
  a619=(a619+a557);
  a150=(a150+a619);
  a505=(a081*a505);
  a502=(a091*a502);
  a505=(a505+a502);
  a150=(a150+a505);
  a563=(a101*a563);
  a065=(a104*a065);
  a563=(a563+a065);
  a150=(a150+a563);
  a569=(a100*a569);
  a182=(a110*a182);
  a569=(a569+a182);
  a150=(a150+a569);
  a468=(a114*a468);
  a210=(a117*a210);
  a468=(a468+a210);
  a150=(a150+a468);
  a230=(a121*a230);
  a562=(a124*a562);
  a230=(a230+a562);
  a150=(a150+a230);
  a578=(a128*a578);
  a190=(a131*a190);
  a578=(a578+a190);
  a150=(a150+a578);
  a590=(a113*a590);
  a558=(a133*a558);
  a590=(a590+a558);
  a150=(a150+a590);
  a504=(a120*a504);
  a203=(a135*a203);
  a504=(a504+a203);
  a150=(a150+a504);
  a503=(a127*a503);
  a559=(a137*a559);
  a503=(a503+a559);
  a150=(a150+a503);
  a533=(a140*a533);
  a475=(a006*a475);
  a533=(a533+a475);
  a533=(a033*a533);
  a475=(a429*a484);
  a533=(a533+a475);
  a150=(a150+a533);
  a492=(a142*a492);
  a160=(a145*a160);
  a492=(a492+a160);
  a492=(a033*a492);
  a484=(a430*a484);
  a492=(a492+a484);
  a150=(a150+a492);
  a470=(a162*a470);
  a553=(a165*a553);
  a470=(a470+a553);
  a561=(a275*a561);
  a553=(a428*a367);
  a492=(a015*a489);
  a553=(a553+a492);
  a530=(a530+a553);
  a530=(a530+a556);
  a556=(a276*a485);
  a553=(a022*a088);
  a556=(a556+a553);
  a530=(a530-a556);
  a530=(a167*a530);
  a561=(a561+a530);
  a470=(a470-a561);
  a491=(a161*a491);
  a480=(a171*a480);
  a491=(a491+a480);
  a470=(a470+a491);
  a614=(a178*a614);
  a501=(a181*a501);
  a614=(a614+a501);
  a470=(a470+a614);
  a197=(a177*a197);
  a168=(a186*a168);
  a197=(a197+a168);
  a470=(a470+a197);
  a175=(a193*a175);
  a493=(a196*a493);
  a175=(a175+a493);
  a470=(a470+a175);
  a555=(a192*a555);
  a508=(a201*a508);
  a555=(a555+a508);
  a470=(a470+a555);
  a570=(a205*a570);
  a087=(a208*a087);
  a570=(a570+a087);
  a470=(a470+a570);
  a534=(a212*a534);
  a538=(a215*a538);
  a534=(a534+a538);
  a470=(a470+a534);
  a217=(a219*a217);
  a119=(a222*a119);
  a217=(a217+a119);
  a470=(a470+a217);
  a183=(a204*a183);
  a039=(a224*a039);
  a183=(a183+a039);
  a470=(a470+a183);
  a524=(a211*a524);
  a068=(a226*a068);
  a524=(a524+a068);
  a470=(a470+a524);
  a554=(a218*a554);
  a535=(a228*a535);
  a554=(a554+a535);
  a470=(a470+a554);
  a547=(a231*a547);
  a478=(a149*a478);
  a547=(a547+a478);
  a547=(a155*a547);
  a478=(a426*a564);
  a547=(a547+a478);
  a470=(a470+a547);
  a517=(a233*a517);
  a147=(a235*a147);
  a517=(a517+a147);
  a517=(a155*a517);
  a564=(a432*a564);
  a517=(a517+a564);
  a470=(a470+a517);
  a517=(a150+a470);
  a490=(a045*a490);
  a604=(a604-a078);
  a604=(a604+a106);
  a604=(a240*a604);
  a490=(a490+a604);
  a517=(a517+a490);
  a592=(a258*a592);
  a490=(a296*a112);
  a592=(a592-a490);
  a097=(a258*a097);
  a112=(a280*a112);
  a097=(a097-a112);
  a592=(a592+a097);
  a517=(a517-a592);
  a487=(a350*a487);
  a532=(a246*a532);
  a487=(a487+a532);
  a487=(a347*a487);
  a532=(a344*a541);
  a487=(a487+a532);
  a487=(a353*a487);
  a487=(a487/a345);
  a532=(a434*a523);
  a487=(a487-a532);
  a525=(a347*a525);
  a541=(a349*a541);
  a525=(a525+a541);
  a525=(a525/a345);
  a523=(a435*a523);
  a525=(a525-a523);
  a487=(a487-a525);
  a517=(a517+a487);
  a510=(a404*a510);
  a548=(a388*a548);
  a510=(a510+a548);
  a618=(a411*a618);
  a613=(a400*a613);
  a618=(a618+a613);
  a510=(a510+a618);
  a624=(a408*a624);
  a622=(a410*a622);
  a624=(a624+a622);
  a510=(a510+a624);
  a139=(a423*a139);
  a477=(a416*a477);
  a139=(a139+a477);
  a510=(a510+a139);
  a469=(a420*a469);
  a482=(a422*a482);
  a469=(a469+a482);
  a510=(a510+a469);
  a510=(a510/a389);
  a496=(a580*a496);
  a510=(a510+a496);
  a517=(a517+a510);
  a496=arg[6]? arg[6][129] : 0;
  a469=(a238*a496);
  a482=(a438*a282);
  a469=(a469+a482);
  a517=(a517-a469);
  a517=(a517/a238);
  a282=(a433*a282);
  a517=(a517-a282);
  if (res[1]!=0) res[1][11]=a517;
  a517=(a014*a150);
  a282=(a424*a481);
  a517=(a517+a282);
  a282=(a342*a481);
  a469=(a014*a592);
  a282=(a282+a469);
  a282=(a517-a282);
  a469=(a256*a592);
  a482=(a342*a539);
  a469=(a469+a482);
  a282=(a282-a469);
  a469=(a022*a150);
  a482=(a424*a485);
  a469=(a469+a482);
  a282=(a282-a469);
  a469=(a022*a470);
  a482=(a431*a485);
  a469=(a469+a482);
  a282=(a282-a469);
  a592=(a022*a592);
  a469=(a342*a485);
  a592=(a592+a469);
  a282=(a282+a592);
  a592=arg[6]? arg[6][66] : 0;
  a469=(a026*a592);
  a482=(a441*a500);
  a469=(a469+a482);
  a469=(a066*a469);
  a254=(a442*a254);
  a469=(a469+a254);
  a282=(a282+a469);
  a282=(a282/a443);
  a469=arg[6]? arg[6][67] : 0;
  a254=(a440*a469);
  a282=(a282-a254);
  if (res[1]!=0) res[1][12]=a282;
  a282=(a022*a516);
  a254=(a057*a485);
  a282=(a282+a254);
  a254=(a022*a565);
  a482=(a166*a485);
  a254=(a254+a482);
  a282=(a282+a254);
  a254=(a022*a107);
  a482=(a285*a485);
  a254=(a254+a482);
  a282=(a282+a254);
  a254=(a014*a516);
  a482=(a057*a481);
  a254=(a254+a482);
  a282=(a282-a254);
  a481=(a285*a481);
  a482=(a014*a107);
  a481=(a481+a482);
  a282=(a282-a481);
  a107=(a256*a107);
  a539=(a285*a539);
  a107=(a107+a539);
  a282=(a282-a107);
  a592=(a276*a592);
  a088=(a441*a088);
  a592=(a592+a088);
  a592=(a026*a592);
  a500=(a446*a500);
  a592=(a592+a500);
  a282=(a282-a592);
  a282=(a282/a443);
  a469=(a444*a469);
  a282=(a282-a469);
  if (res[1]!=0) res[1][13]=a282;
  a607=(a447*a607);
  a282=arg[6]? arg[6][94] : 0;
  a282=(a060*a282);
  a607=(a607+a282);
  a575=(a449*a575);
  a282=arg[6]? arg[6][89] : 0;
  a282=(a011*a282);
  a575=(a575+a282);
  a282=(a565+a516);
  a282=(a282-a472);
  a282=(a612+a282);
  a575=(a575+a282);
  a607=(a607+a575);
  a607=(a607/a450);
  a575=arg[6]? arg[6][82] : 0;
  a282=(a448*a575);
  a607=(a607-a282);
  a607=(-a607);
  if (res[1]!=0) res[1][14]=a607;
  a596=(a451*a596);
  a607=arg[6]? arg[6][95] : 0;
  a607=(a425*a607);
  a596=(a596+a607);
  a498=(a453*a498);
  a607=arg[6]? arg[6][90] : 0;
  a607=(a041*a607);
  a498=(a498+a607);
  a496=(a450*a496);
  a607=(a438*a575);
  a496=(a496+a607);
  a607=(a470+a150);
  a607=(a487+a607);
  a607=(a510+a607);
  a496=(a496+a607);
  a498=(a498+a496);
  a596=(a596+a498);
  a596=(a596/a450);
  a575=(a452*a575);
  a596=(a596-a575);
  a596=(-a596);
  if (res[1]!=0) res[1][15]=a596;
  a596=(a015*a150);
  a575=(a424*a367);
  a596=(a596+a575);
  a575=(a015*a470);
  a498=(a431*a367);
  a575=(a575+a498);
  a596=(a596+a575);
  a575=(a436*a367);
  a498=(a015*a487);
  a575=(a575+a498);
  a596=(a596+a575);
  a575=(a437*a367);
  a498=(a015*a510);
  a575=(a575+a498);
  a596=(a596+a575);
  a596=(a596-a517);
  a571=(a439*a571);
  a517=arg[6]? arg[6][91] : 0;
  a517=(a048*a517);
  a571=(a571+a517);
  a596=(a596-a571);
  a489=(a455*a489);
  a571=arg[6]? arg[6][96] : 0;
  a571=(a428*a571);
  a489=(a489+a571);
  a596=(a596-a489);
  a489=(a436*a485);
  a571=(a022*a487);
  a489=(a489+a571);
  a596=(a596-a489);
  a489=(a437*a485);
  a571=(a022*a510);
  a489=(a489+a571);
  a596=(a596-a489);
  a596=(a596/a456);
  a489=arg[6]? arg[6][83] : 0;
  a489=(a454*a489);
  a596=(a596-a489);
  if (res[1]!=0) res[1][16]=a596;
  a150=(a043*a150);
  a596=(a424*a511);
  a150=(a150+a596);
  a596=arg[6]? arg[6][121] : 0;
  a150=(a150-a596);
  a470=(a043*a470);
  a489=(a431*a511);
  a470=(a470+a489);
  a150=(a150+a470);
  a470=(a436*a511);
  a487=(a043*a487);
  a470=(a470+a487);
  a150=(a150+a470);
  a511=(a437*a511);
  a510=(a043*a510);
  a511=(a511+a510);
  a150=(a150+a511);
  a511=(a018*a516);
  a510=(a057*a486);
  a511=(a511+a510);
  a150=(a150-a511);
  a511=(a018*a565);
  a510=(a166*a486);
  a511=(a511+a510);
  a150=(a150-a511);
  a511=(a354*a486);
  a510=(a018*a472);
  a511=(a511+a510);
  a150=(a150+a511);
  a486=(a392*a486);
  a511=(a018*a612);
  a486=(a486+a511);
  a150=(a150-a486);
  a488=(a459*a488);
  a486=arg[6]? arg[6][92] : 0;
  a486=(a019*a486);
  a488=(a488+a486);
  a150=(a150-a488);
  a297=(a460*a297);
  a488=arg[6]? arg[6][97] : 0;
  a488=(a064*a488);
  a297=(a297+a488);
  a150=(a150-a297);
  a150=(a150/a461);
  a297=arg[6]? arg[6][84] : 0;
  a297=(a457*a297);
  a150=(a150-a297);
  if (res[1]!=0) res[1][17]=a150;
  a150=(a354*a485);
  a297=(a022*a472);
  a150=(a150+a297);
  a254=(a254-a150);
  a485=(a392*a485);
  a150=(a022*a612);
  a485=(a485+a150);
  a254=(a254+a485);
  a516=(a015*a516);
  a485=(a057*a367);
  a516=(a516+a485);
  a254=(a254-a516);
  a565=(a015*a565);
  a516=(a166*a367);
  a565=(a565+a516);
  a254=(a254-a565);
  a565=(a354*a367);
  a472=(a015*a472);
  a565=(a565+a472);
  a254=(a254+a565);
  a367=(a392*a367);
  a612=(a015*a612);
  a367=(a367+a612);
  a254=(a254-a367);
  a513=(a462*a513);
  a367=arg[6]? arg[6][93] : 0;
  a367=(a013*a367);
  a513=(a513+a367);
  a254=(a254-a513);
  a608=(a463*a608);
  a513=arg[6]? arg[6][98] : 0;
  a513=(a062*a513);
  a608=(a608+a513);
  a254=(a254-a608);
  a254=(a254/a464);
  a608=arg[6]? arg[6][85] : 0;
  a608=(a445*a608);
  a254=(a254-a608);
  if (res[1]!=0) res[1][18]=a254;
  a254=(a458*a198);
  a596=(a248*a596);
  a254=(a254+a596);
  a254=(a254/a252);
  a596=(a465*a542);
  a254=(a254-a596);
  a198=(a279*a198);
  a546=(a268?a546:0);
  a546=(a546+a069);
  a576=(-a576);
  a576=(a295?a576:0);
  a546=(a546+a576);
  a546=(a546-a499);
  a546=(a248*a546);
  a198=(a198+a546);
  a198=(a250*a198);
  a126=(a338*a126);
  a198=(a198+a126);
  a198=(a198/a252);
  a542=(a278*a542);
  a198=(a198-a542);
  a254=(a254-a198);
  a254=(a254/a466);
  a198=arg[6]? arg[6][123] : 0;
  a198=(a286*a198);
  a254=(a254-a198);
  if (res[1]!=0) res[1][19]=a254;
  a254=arg[6]? arg[6][176] : 0;
  a198=(a000*a254);
  a542=(a005*a198);
  a126=arg[6]? arg[6][173] : 0;
  a126=(a003*a126);
  a546=(a002*a126);
  a542=(a542+a546);
  a546=(a055*a542);
  a499=arg[6]? arg[6][170] : 0;
  a499=(a008*a499);
  a576=arg[4]? arg[4][20] : 0;
  a069=arg[4]? arg[4][24] : 0;
  a596=(a576-a069);
  a608=arg[4]? arg[4][28] : 0;
  a513=(a016*a608);
  a367=arg[6]? arg[6][134] : 0;
  a612=arg[6]? arg[6][153] : 0;
  a565=(a367-a612);
  a472=(a013*a565);
  a513=(a513+a472);
  a513=(a596+a513);
  a472=arg[6]? arg[6][152] : 0;
  a516=(a019*a472);
  a485=arg[4]? arg[4][27] : 0;
  a150=(a018*a485);
  a516=(a516+a150);
  a513=(a513-a516);
  a150=arg[4]? arg[4][23] : 0;
  a297=(a023*a150);
  a488=arg[6]? arg[6][135] : 0;
  a486=(a367-a488);
  a511=(a021*a486);
  a297=(a297+a511);
  a513=(a513-a297);
  a297=(a038*a513);
  a511=arg[6]? arg[6][133] : 0;
  a510=(a025*a511);
  a510=(a028*a510);
  a470=(a032*a510);
  a487=arg[6]? arg[6][171] : 0;
  a487=(a487/a031);
  a489=arg[6]? arg[6][172] : 0;
  a489=(a030*a489);
  a487=(a487-a489);
  a487=(a027*a487);
  a470=(a470-a487);
  a487=(a034*a470);
  a489=(a036*a487);
  a470=(a033*a470);
  a571=(a024*a470);
  a517=(a489-a571);
  a575=(a017*a517);
  a297=(a297+a575);
  a297=(a499+a297);
  a575=arg[4]? arg[4][21] : 0;
  a498=arg[4]? arg[4][25] : 0;
  a496=(a575-a498);
  a607=arg[6]? arg[6][151] : 0;
  a282=(a019*a607);
  a469=(a043*a485);
  a282=(a282+a469);
  a469=(a496+a282);
  a592=arg[4]? arg[4][22] : 0;
  a500=(a023*a592);
  a088=(a046*a486);
  a500=(a500+a088);
  a500=(a469+a500);
  a088=arg[4]? arg[4][26] : 0;
  a107=(a016*a088);
  a539=(a048*a565);
  a107=(a107+a539);
  a500=(a500-a107);
  a107=(a052*a500);
  a539=(a050*a487);
  a481=(a036*a470);
  a482=(a539-a481);
  a139=(a047*a482);
  a107=(a107+a139);
  a297=(a297+a107);
  a297=(a474*a297);
  a297=(a053*a297);
  a297=(a006*a297);
  a546=(a546+a297);
  a297=(a038*a546);
  a517=(a056*a517);
  a297=(a297+a517);
  a517=arg[6]? arg[6][175] : 0;
  a107=(a063*a517);
  a139=arg[5]? arg[5][20] : 0;
  a477=arg[5]? arg[5][24] : 0;
  a624=(a139-a477);
  a622=arg[5]? arg[5][28] : 0;
  a618=(a016*a622);
  a613=(a062*a565);
  a618=(a618+a613);
  a618=(a624+a618);
  a613=(a064*a472);
  a548=arg[5]? arg[5][27] : 0;
  a525=(a018*a548);
  a613=(a613+a525);
  a618=(a618-a613);
  a525=arg[5]? arg[5][23] : 0;
  a523=(a023*a525);
  a541=(a066*a486);
  a523=(a523+a541);
  a618=(a618-a523);
  a618=(a058*a618);
  a107=(a107+a618);
  a297=(a297-a107);
  a107=(a071*a542);
  a618=(a035*a513);
  a523=(a067*a487);
  a571=(a523-a571);
  a541=(a017*a571);
  a618=(a618+a541);
  a618=(a499+a618);
  a541=(a051*a500);
  a539=(a539+a481);
  a532=(a047*a539);
  a541=(a541+a532);
  a618=(a618+a541);
  a618=(a514*a618);
  a618=(a070*a618);
  a618=(a006*a618);
  a107=(a107+a618);
  a618=(a035*a107);
  a571=(a072*a571);
  a618=(a618+a571);
  a297=(a297+a618);
  a618=(a084*a542);
  a571=(a077*a513);
  a541=(a075*a487);
  a532=(a073*a470);
  a097=(a541-a532);
  a112=(a017*a097);
  a571=(a571+a112);
  a571=(a499+a571);
  a112=(a082*a500);
  a490=(a080*a487);
  a604=(a075*a470);
  a106=(a490-a604);
  a078=(a047*a106);
  a112=(a112+a078);
  a571=(a571+a112);
  a571=(a495*a571);
  a571=(a083*a571);
  a571=(a006*a571);
  a618=(a618+a571);
  a571=(a077*a618);
  a097=(a085*a097);
  a571=(a571+a097);
  a297=(a297+a571);
  a571=(a090*a542);
  a097=(a074*a513);
  a112=(a086*a487);
  a532=(a112-a532);
  a078=(a017*a532);
  a097=(a097+a078);
  a097=(a499+a097);
  a078=(a081*a500);
  a490=(a490+a604);
  a564=(a047*a490);
  a078=(a078+a564);
  a097=(a097+a078);
  a097=(a521*a097);
  a097=(a089*a097);
  a097=(a006*a097);
  a571=(a571+a097);
  a097=(a074*a571);
  a532=(a091*a532);
  a097=(a097+a532);
  a297=(a297+a097);
  a097=(a103*a542);
  a532=(a096*a513);
  a078=(a094*a487);
  a564=(a092*a470);
  a147=(a078-a564);
  a547=(a017*a147);
  a532=(a532+a547);
  a532=(a499+a532);
  a547=(a101*a500);
  a478=(a099*a487);
  a554=(a094*a470);
  a535=(a478-a554);
  a524=(a047*a535);
  a547=(a547+a524);
  a532=(a532+a547);
  a532=(a520*a532);
  a532=(a102*a532);
  a532=(a006*a532);
  a097=(a097+a532);
  a532=(a096*a097);
  a147=(a104*a147);
  a532=(a532+a147);
  a297=(a297+a532);
  a532=(a109*a542);
  a147=(a093*a513);
  a547=(a105*a487);
  a564=(a547-a564);
  a524=(a017*a564);
  a147=(a147+a524);
  a147=(a499+a147);
  a524=(a100*a500);
  a478=(a478+a554);
  a068=(a047*a478);
  a524=(a524+a068);
  a147=(a147+a524);
  a147=(a528*a147);
  a147=(a108*a147);
  a147=(a006*a147);
  a532=(a532+a147);
  a147=(a093*a532);
  a564=(a110*a564);
  a147=(a147+a564);
  a297=(a297+a147);
  a147=(a116*a542);
  a564=(a037*a513);
  a524=(a050*a470);
  a489=(a489-a524);
  a068=(a017*a489);
  a564=(a564+a068);
  a564=(a499+a564);
  a068=(a114*a500);
  a183=(a024*a487);
  a039=(a183-a481);
  a217=(a047*a039);
  a068=(a068+a217);
  a564=(a564+a068);
  a564=(a527*a564);
  a564=(a115*a564);
  a564=(a006*a564);
  a147=(a147+a564);
  a564=(a037*a147);
  a489=(a117*a489);
  a564=(a564+a489);
  a297=(a297+a564);
  a564=(a123*a542);
  a489=(a076*a513);
  a068=(a080*a470);
  a541=(a541-a068);
  a217=(a017*a541);
  a489=(a489+a217);
  a489=(a499+a489);
  a217=(a121*a500);
  a119=(a073*a487);
  a534=(a119-a604);
  a538=(a047*a534);
  a217=(a217+a538);
  a489=(a489+a217);
  a489=(a494*a489);
  a489=(a122*a489);
  a489=(a006*a489);
  a564=(a564+a489);
  a489=(a076*a564);
  a541=(a124*a541);
  a489=(a489+a541);
  a297=(a297+a489);
  a489=(a130*a542);
  a541=(a095*a513);
  a217=(a099*a470);
  a078=(a078-a217);
  a538=(a017*a078);
  a541=(a541+a538);
  a541=(a499+a541);
  a538=(a128*a500);
  a570=(a092*a487);
  a087=(a570-a554);
  a555=(a047*a087);
  a538=(a538+a555);
  a541=(a541+a538);
  a541=(a519*a541);
  a541=(a129*a541);
  a541=(a006*a541);
  a489=(a489+a541);
  a541=(a095*a489);
  a078=(a131*a078);
  a541=(a541+a078);
  a297=(a297+a541);
  a541=(a132*a542);
  a078=(a111*a513);
  a523=(a523-a524);
  a524=(a017*a523);
  a078=(a078+a524);
  a078=(a499+a078);
  a524=(a113*a500);
  a183=(a183+a481);
  a481=(a047*a183);
  a524=(a524+a481);
  a078=(a078+a524);
  a078=(a526*a078);
  a078=(a049*a078);
  a078=(a006*a078);
  a541=(a541+a078);
  a078=(a111*a541);
  a523=(a133*a523);
  a078=(a078+a523);
  a297=(a297+a078);
  a078=(a134*a542);
  a523=(a118*a513);
  a112=(a112-a068);
  a068=(a017*a112);
  a523=(a523+a068);
  a523=(a499+a523);
  a068=(a120*a500);
  a119=(a119+a604);
  a604=(a047*a119);
  a068=(a068+a604);
  a523=(a523+a068);
  a523=(a518*a523);
  a523=(a079*a523);
  a523=(a006*a523);
  a078=(a078+a523);
  a523=(a118*a078);
  a112=(a135*a112);
  a523=(a523+a112);
  a297=(a297+a523);
  a523=(a136*a542);
  a112=(a125*a513);
  a547=(a547-a217);
  a217=(a017*a547);
  a112=(a112+a217);
  a112=(a499+a112);
  a217=(a127*a500);
  a570=(a570+a554);
  a554=(a047*a570);
  a217=(a217+a554);
  a112=(a112+a217);
  a112=(a522*a112);
  a112=(a098*a112);
  a112=(a006*a112);
  a523=(a523+a112);
  a112=(a125*a523);
  a547=(a137*a547);
  a112=(a112+a547);
  a297=(a297+a112);
  a112=(a142*a542);
  a513=(a034*a513);
  a547=(a017*a470);
  a513=(a513-a547);
  a547=(a499+a513);
  a500=(a033*a500);
  a217=(a047*a487);
  a500=(a500+a217);
  a547=(a547-a500);
  a547=(a529*a547);
  a547=(a141*a547);
  a217=(a006*a547);
  a112=(a112+a217);
  a112=(a034*a112);
  a217=(a143*a470);
  a112=(a112-a217);
  a297=(a297+a112);
  a254=(a144*a254);
  a112=(a005*a254);
  a126=(a001*a126);
  a112=(a112+a126);
  a126=(a140*a112);
  a499=(a499+a500);
  a499=(a499-a513);
  a499=(a537*a499);
  a499=(a138*a499);
  a513=(a145*a499);
  a126=(a126+a513);
  a126=(a034*a126);
  a470=(a146*a470);
  a126=(a126-a470);
  a297=(a297+a126);
  a198=(a148*a198);
  a126=arg[6]? arg[6][167] : 0;
  a126=(a004*a126);
  a470=(a002*a126);
  a198=(a198+a470);
  a470=(a164*a198);
  a513=arg[6]? arg[6][164] : 0;
  a513=(a008*a513);
  a500=(a021*a488);
  a217=(a022*a150);
  a500=(a500+a217);
  a500=(a596+a500);
  a217=(a013*a612);
  a554=(a015*a608);
  a217=(a217+a554);
  a500=(a500-a217);
  a500=(a500-a516);
  a217=(a159*a500);
  a510=(a154*a510);
  a554=arg[6]? arg[6][165] : 0;
  a554=(a554/a153);
  a068=arg[6]? arg[6][166] : 0;
  a068=(a152*a068);
  a554=(a554-a068);
  a554=(a027*a554);
  a510=(a510-a554);
  a554=(a156*a510);
  a068=(a036*a554);
  a510=(a155*a510);
  a604=(a024*a510);
  a524=(a068-a604);
  a481=(a151*a524);
  a217=(a217+a481);
  a217=(a513+a217);
  a481=(a048*a612);
  a538=(a015*a088);
  a481=(a481+a538);
  a496=(a496+a481);
  a496=(a496+a282);
  a282=(a046*a488);
  a481=(a022*a592);
  a282=(a282+a481);
  a496=(a496-a282);
  a282=(a162*a496);
  a481=(a050*a554);
  a538=(a036*a510);
  a555=(a481-a538);
  a508=(a042*a555);
  a282=(a282+a508);
  a217=(a217+a282);
  a217=(a471*a217);
  a217=(a163*a217);
  a217=(a149*a217);
  a470=(a470+a217);
  a217=(a159*a470);
  a524=(a165*a524);
  a217=(a217+a524);
  a524=arg[6]? arg[6][169] : 0;
  a282=(a061*a524);
  a508=(a066*a488);
  a175=(a022*a525);
  a508=(a508+a175);
  a624=(a624+a508);
  a508=(a062*a612);
  a175=(a015*a622);
  a508=(a508+a175);
  a624=(a624-a508);
  a624=(a624-a613);
  a624=(a167*a624);
  a282=(a282+a624);
  a217=(a217-a282);
  a282=(a170*a198);
  a624=(a157*a500);
  a613=(a067*a554);
  a604=(a613-a604);
  a508=(a151*a604);
  a624=(a624+a508);
  a624=(a513+a624);
  a508=(a161*a496);
  a481=(a481+a538);
  a175=(a042*a481);
  a508=(a508+a175);
  a624=(a624+a508);
  a624=(a512*a624);
  a624=(a169*a624);
  a624=(a149*a624);
  a282=(a282+a624);
  a624=(a157*a282);
  a604=(a171*a604);
  a624=(a624+a604);
  a217=(a217+a624);
  a624=(a180*a198);
  a604=(a174*a500);
  a508=(a075*a554);
  a175=(a073*a510);
  a493=(a508-a175);
  a197=(a151*a493);
  a604=(a604+a197);
  a604=(a513+a604);
  a197=(a178*a496);
  a168=(a080*a554);
  a614=(a075*a510);
  a501=(a168-a614);
  a491=(a042*a501);
  a197=(a197+a491);
  a604=(a604+a197);
  a604=(a531*a604);
  a604=(a179*a604);
  a604=(a149*a604);
  a624=(a624+a604);
  a604=(a174*a624);
  a493=(a181*a493);
  a604=(a604+a493);
  a217=(a217+a604);
  a604=(a185*a198);
  a493=(a172*a500);
  a197=(a086*a554);
  a175=(a197-a175);
  a491=(a151*a175);
  a493=(a493+a491);
  a493=(a513+a493);
  a491=(a177*a496);
  a168=(a168+a614);
  a480=(a042*a168);
  a491=(a491+a480);
  a493=(a493+a491);
  a493=(a544*a493);
  a493=(a184*a493);
  a493=(a149*a493);
  a604=(a604+a493);
  a493=(a172*a604);
  a175=(a186*a175);
  a493=(a493+a175);
  a217=(a217+a493);
  a493=(a195*a198);
  a175=(a189*a500);
  a491=(a094*a554);
  a480=(a092*a510);
  a561=(a491-a480);
  a530=(a151*a561);
  a175=(a175+a530);
  a175=(a513+a175);
  a530=(a193*a496);
  a556=(a099*a554);
  a553=(a094*a510);
  a492=(a556-a553);
  a484=(a042*a492);
  a530=(a530+a484);
  a175=(a175+a530);
  a175=(a543*a175);
  a175=(a194*a175);
  a175=(a149*a175);
  a493=(a493+a175);
  a175=(a189*a493);
  a561=(a196*a561);
  a175=(a175+a561);
  a217=(a217+a175);
  a175=(a200*a198);
  a561=(a187*a500);
  a530=(a105*a554);
  a480=(a530-a480);
  a484=(a151*a480);
  a561=(a561+a484);
  a561=(a513+a561);
  a484=(a192*a496);
  a556=(a556+a553);
  a160=(a042*a556);
  a484=(a484+a160);
  a561=(a561+a484);
  a561=(a551*a561);
  a561=(a199*a561);
  a561=(a149*a561);
  a175=(a175+a561);
  a561=(a187*a175);
  a480=(a201*a480);
  a561=(a561+a480);
  a217=(a217+a561);
  a561=(a207*a198);
  a480=(a158*a500);
  a484=(a050*a510);
  a068=(a068-a484);
  a160=(a151*a068);
  a480=(a480+a160);
  a480=(a513+a480);
  a160=(a205*a496);
  a533=(a024*a554);
  a475=(a533-a538);
  a503=(a042*a475);
  a160=(a160+a503);
  a480=(a480+a160);
  a480=(a550*a480);
  a480=(a206*a480);
  a480=(a149*a480);
  a561=(a561+a480);
  a480=(a158*a561);
  a068=(a208*a068);
  a480=(a480+a068);
  a217=(a217+a480);
  a480=(a214*a198);
  a068=(a173*a500);
  a160=(a080*a510);
  a508=(a508-a160);
  a503=(a151*a508);
  a068=(a068+a503);
  a068=(a513+a068);
  a503=(a212*a496);
  a559=(a073*a554);
  a504=(a559-a614);
  a203=(a042*a504);
  a503=(a503+a203);
  a068=(a068+a503);
  a068=(a009*a068);
  a068=(a213*a068);
  a068=(a149*a068);
  a480=(a480+a068);
  a068=(a173*a480);
  a508=(a215*a508);
  a068=(a068+a508);
  a217=(a217+a068);
  a068=(a221*a198);
  a508=(a188*a500);
  a503=(a099*a510);
  a491=(a491-a503);
  a203=(a151*a491);
  a508=(a508+a203);
  a508=(a513+a508);
  a203=(a219*a496);
  a590=(a092*a554);
  a558=(a590-a553);
  a578=(a042*a558);
  a203=(a203+a578);
  a508=(a508+a203);
  a508=(a540*a508);
  a508=(a220*a508);
  a508=(a149*a508);
  a068=(a068+a508);
  a508=(a188*a068);
  a491=(a222*a491);
  a508=(a508+a491);
  a217=(a217+a508);
  a508=(a223*a198);
  a491=(a202*a500);
  a613=(a613-a484);
  a484=(a151*a613);
  a491=(a491+a484);
  a491=(a513+a491);
  a484=(a204*a496);
  a533=(a533+a538);
  a538=(a042*a533);
  a484=(a484+a538);
  a491=(a491+a484);
  a491=(a549*a491);
  a491=(a044*a491);
  a491=(a149*a491);
  a508=(a508+a491);
  a491=(a202*a508);
  a613=(a224*a613);
  a491=(a491+a613);
  a217=(a217+a491);
  a491=(a225*a198);
  a613=(a209*a500);
  a197=(a197-a160);
  a160=(a151*a197);
  a613=(a613+a160);
  a613=(a513+a613);
  a160=(a211*a496);
  a559=(a559+a614);
  a614=(a042*a559);
  a160=(a160+a614);
  a613=(a613+a160);
  a613=(a515*a613);
  a613=(a176*a613);
  a613=(a149*a613);
  a491=(a491+a613);
  a613=(a209*a491);
  a197=(a226*a197);
  a613=(a613+a197);
  a217=(a217+a613);
  a613=(a227*a198);
  a197=(a216*a500);
  a530=(a530-a503);
  a503=(a151*a530);
  a197=(a197+a503);
  a197=(a513+a197);
  a503=(a218*a496);
  a590=(a590+a553);
  a553=(a042*a590);
  a503=(a503+a553);
  a197=(a197+a503);
  a197=(a545*a197);
  a197=(a191*a197);
  a197=(a149*a197);
  a613=(a613+a197);
  a197=(a216*a613);
  a530=(a228*a530);
  a197=(a197+a530);
  a217=(a217+a197);
  a197=(a233*a198);
  a500=(a156*a500);
  a530=(a151*a510);
  a500=(a500-a530);
  a530=(a513+a500);
  a496=(a155*a496);
  a503=(a042*a554);
  a496=(a496+a503);
  a530=(a530-a496);
  a530=(a552*a530);
  a530=(a232*a530);
  a503=(a149*a530);
  a197=(a197+a503);
  a197=(a156*a197);
  a503=(a234*a510);
  a197=(a197-a503);
  a217=(a217+a197);
  a254=(a148*a254);
  a126=(a001*a126);
  a254=(a254+a126);
  a126=(a231*a254);
  a513=(a513+a496);
  a513=(a513-a500);
  a513=(a229*a513);
  a513=(a054*a513);
  a500=(a235*a513);
  a126=(a126+a500);
  a126=(a156*a126);
  a510=(a236*a510);
  a126=(a126-a510);
  a217=(a217+a126);
  a126=(a297+a217);
  a510=arg[6]? arg[6][130] : 0;
  a500=(a239*a510);
  a496=(a401*a511);
  a496=(a238*a496);
  a500=(a500+a496);
  a496=(a242*a500);
  a197=(a241*a608);
  a503=(a488-a612);
  a553=(a013*a503);
  a197=(a197+a553);
  a596=(a596+a197);
  a197=(a596-a516);
  a553=arg[6]? arg[6][137] : 0;
  a160=(a245*a553);
  a614=arg[6]? arg[6][138] : 0;
  a484=(a028*a511);
  a614=(a614+a484);
  a484=(a244*a614);
  a484=(a243*a484);
  a160=(a160+a484);
  a197=(a197+a160);
  a197=(a240*a197);
  a496=(a496+a197);
  a126=(a126+a496);
  a496=arg[6]? arg[6][184] : 0;
  a197=(a274*a496);
  a484=arg[5]? arg[5][29] : 0;
  a484=(a248*a484);
  a538=arg[6]? arg[6][178] : 0;
  a203=(a270*a538);
  a484=(a484+a203);
  a484=(a250*a484);
  a203=arg[6]? arg[6][180] : 0;
  a578=(a271*a203);
  a484=(a484+a578);
  a484=(a484/a252);
  a578=arg[6]? arg[6][177] : 0;
  a190=(a272*a578);
  a484=(a484-a190);
  a190=(a257*a525);
  a230=arg[6]? arg[6][136] : 0;
  a562=(a367+a230);
  a562=(a562-a488);
  a468=(a066*a562);
  a190=(a190+a468);
  a139=(a139-a190);
  a139=(a259*a139);
  a190=arg[6]? arg[6][179] : 0;
  a468=(a258*a190);
  a210=(a059*a468);
  a139=(a139+a210);
  a210=(a484+a139);
  a569=arg[5]? arg[5][21] : 0;
  a182=arg[5]? arg[5][22] : 0;
  a563=(a257*a182);
  a065=(a276*a562);
  a563=(a563+a065);
  a563=(a569+a563);
  a563=(a258*a563);
  a190=(a259*a190);
  a065=(a277*a190);
  a563=(a563-a065);
  a210=(a210-a563);
  a210=(a269*a210);
  a197=(a197+a210);
  a210=(-a197);
  a210=(a268?a210:0);
  a065=arg[4]? arg[4][29] : 0;
  a065=(a248*a065);
  a505=(a247*a538);
  a065=(a065+a505);
  a065=(a250*a065);
  a505=(a249*a203);
  a065=(a065+a505);
  a065=(a065/a252);
  a505=(a251*a578);
  a065=(a065-a505);
  a505=arg[6]? arg[6][189] : 0;
  a502=(a065-a505);
  a619=arg[6]? arg[6][185] : 0;
  a502=(a502-a619);
  a150=(a257*a150);
  a557=(a021*a562);
  a150=(a150+a557);
  a576=(a576-a150);
  a576=(a259*a576);
  a150=(a010*a468);
  a576=(a576+a150);
  a502=(a502+a576);
  a150=arg[6]? arg[6][190] : 0;
  a150=(a265*a150);
  a557=arg[6]? arg[6][191] : 0;
  a567=(a026*a578);
  a566=(a252*a511);
  a567=(a567+a566);
  a566=(a028*a567);
  a557=(a557+a566);
  a557=(a262*a557);
  a557=(a261*a557);
  a150=(a150+a557);
  a502=(a502-a150);
  a592=(a257*a592);
  a562=(a046*a562);
  a592=(a592+a562);
  a575=(a575+a592);
  a575=(a258*a575);
  a592=(a040*a190);
  a575=(a575-a592);
  a502=(a502-a575);
  a502=(a573*a502);
  a502=(a331*a502);
  a592=arg[6]? arg[6][181] : 0;
  a562=arg[6]? arg[6][182] : 0;
  a150=(a562-a592);
  a150=(a304*a150);
  a557=arg[6]? arg[6][183] : 0;
  a467=arg[6]? arg[6][187] : 0;
  a557=(a557-a467);
  a621=(a008*a578);
  a621=(a026*a621);
  a483=(a293*a511);
  a621=(a621+a483);
  a621=(a028*a621);
  a621=(a582*a621);
  a557=(a557+a621);
  a557=(a557/a299);
  a567=(a263*a567);
  a567=(a281*a567);
  a567=(a582*a567);
  a567=(a298*a567);
  a567=(a584*a567);
  a483=(a292*a567);
  a483=(a557-a483);
  a483=(a300*a483);
  a483=(a302*a483);
  a479=(2.*a483);
  a506=(a585*a483);
  a623=(a301*a506);
  a476=(a303*a483);
  a623=(a623+a476);
  a479=(a479-a623);
  a479=(a577*a479);
  a621=(a621-a467);
  a621=(a621/a299);
  a467=(a305*a567);
  a467=(a621-a467);
  a467=(a306*a467);
  a467=(a308*a467);
  a623=(2.*a467);
  a476=(a589*a467);
  a574=(a307*a476);
  a509=(a309*a467);
  a574=(a574+a509);
  a623=(a623-a574);
  a623=(a587*a623);
  a574=(a311*a567);
  a574=(a621-a574);
  a574=(a312*a574);
  a574=(a314*a574);
  a509=(2.*a574);
  a536=(a594*a574);
  a609=(a313*a536);
  a507=(a315*a574);
  a609=(a609+a507);
  a509=(a509-a609);
  a509=(a591*a509);
  a623=(a623+a509);
  a509=(a316*a567);
  a621=(a621-a509);
  a621=(a317*a621);
  a621=(a319*a621);
  a509=(2.*a621);
  a609=(a597*a621);
  a507=(a318*a609);
  a625=(a320*a621);
  a507=(a507+a625);
  a509=(a509-a507);
  a509=(a593*a509);
  a623=(a623+a509);
  a479=(a479-a623);
  a623=(a310*a567);
  a623=(a557-a623);
  a623=(a321*a623);
  a623=(a323*a623);
  a509=(2.*a623);
  a507=(a600*a623);
  a625=(a322*a507);
  a626=(a324*a623);
  a625=(a625+a626);
  a509=(a509-a625);
  a509=(a588*a509);
  a479=(a479+a509);
  a567=(a325*a567);
  a557=(a557-a567);
  a557=(a029*a557);
  a557=(a327*a557);
  a567=(2.*a557);
  a509=(a289*a557);
  a625=(a326*a509);
  a626=(a328*a557);
  a625=(a625+a626);
  a567=(a567-a625);
  a567=(a599*a567);
  a479=(a479+a567);
  a479=(a288?a479:0);
  a476=(a025*a476);
  a476=(a307*a476);
  a567=(a330*a467);
  a476=(a476+a567);
  a467=(a467+a574);
  a467=(a467+a621);
  a476=(a476-a467);
  a536=(a025*a536);
  a536=(a313*a536);
  a574=(a332*a574);
  a536=(a536+a574);
  a476=(a476+a536);
  a609=(a025*a609);
  a609=(a318*a609);
  a621=(a333*a621);
  a609=(a609+a621);
  a476=(a476+a609);
  a506=(a008*a506);
  a506=(a301*a506);
  a609=(a334*a483);
  a506=(a506+a609);
  a476=(a476+a506);
  a507=(a008*a507);
  a507=(a322*a507);
  a506=(a335*a623);
  a507=(a507+a506);
  a476=(a476+a507);
  a509=(a008*a509);
  a509=(a326*a509);
  a507=(a336*a557);
  a509=(a509+a507);
  a476=(a476+a509);
  a476=(a476+a483);
  a476=(a476+a623);
  a476=(a476+a557);
  a476=(a329?a476:0);
  a479=(a479+a476);
  a479=(a287*a479);
  a150=(a150+a479);
  a150=(a592+a150);
  a150=(a283?a150:0);
  a562=(a291?a562:0);
  a592=(a290?a592:0);
  a562=(a562+a592);
  a562=(a337?a562:0);
  a150=(a150+a562);
  a562=(a267*a150);
  a502=(a502+a562);
  a210=(a210-a502);
  a562=(a259*a210);
  a592=(a280*a468);
  a562=(a562+a592);
  a496=(a273*a496);
  a139=(a139-a484);
  a139=(a139+a563);
  a139=(a269*a139);
  a496=(a496+a139);
  a139=(a295?a496:0);
  a505=(a505+a619);
  a505=(a505+a065);
  a576=(a576-a505);
  a576=(a576+a575);
  a575=arg[6]? arg[6][192] : 0;
  a575=(a264*a575);
  a505=arg[6]? arg[6][193] : 0;
  a505=(a505+a566);
  a505=(a253*a505);
  a505=(a266*a505);
  a575=(a575+a505);
  a576=(a576-a575);
  a576=(a572*a576);
  a576=(a331*a576);
  a150=(a255*a150);
  a576=(a576+a150);
  a139=(a139+a576);
  a150=(a259*a139);
  a468=(a296*a468);
  a150=(a150+a468);
  a562=(a562-a150);
  a126=(a126+a562);
  a596=(a596+a160);
  a596=(a596-a516);
  a516=(a020*a596);
  a160=arg[6]? arg[6][145] : 0;
  a150=(a012*a160);
  a516=(a516+a150);
  a150=(a347*a516);
  a468=arg[6]? arg[6][139] : 0;
  a575=(a497*a468);
  a505=(a346*a575);
  a566=(a007*a596);
  a553=(a244*a553);
  a614=(a245*a614);
  a614=(a243*a614);
  a553=(a553-a614);
  a614=(a469+a553);
  a065=(a241*a088);
  a503=(a048*a503);
  a065=(a065+a503);
  a614=(a614-a065);
  a503=(a260*a614);
  a566=(a566+a503);
  a503=(a341*a566);
  a505=(a505+a503);
  a505=(a505/a473);
  a503=(a505-a468);
  a503=(a568*a503);
  a619=(a246*a503);
  a150=(a150+a619);
  a150=(a150/a345);
  a619=(a348*a505);
  a150=(a150-a619);
  a619=(a020*a614);
  a160=(a343*a160);
  a619=(a619+a160);
  a160=(a350*a619);
  a563=arg[6]? arg[6][146] : 0;
  a484=(a349*a563);
  a160=(a160+a484);
  a160=(a347*a160);
  a484=(a351*a503);
  a160=(a160+a484);
  a160=(a353*a160);
  a160=(a160/a345);
  a484=(a352*a505);
  a160=(a160-a484);
  a150=(a150+a160);
  a126=(a126-a150);
  a160=arg[6]? arg[6][140] : 0;
  a160=(a284*a160);
  a160=(a356*a160);
  a484=arg[6]? arg[6][141] : 0;
  a484=(a355*a484);
  a160=(a160+a484);
  a160=(a359*a160);
  a484=arg[6]? arg[6][142] : 0;
  a484=(a358*a484);
  a484=(a357*a484);
  a160=(a160+a484);
  a160=(a160/a361);
  a484=arg[6]? arg[6][144] : 0;
  a592=(a360*a484);
  a160=(a160-a592);
  a592=(a560*a160);
  a592=(a387*a592);
  a484=(a484/a339);
  a479=(a364*a468);
  a484=(a484-a479);
  a484=(a294*a484);
  a484=(a484/a370);
  a566=(a566/a340);
  a575=(a586*a575);
  a566=(a566-a575);
  a575=(a366*a566);
  a575=(a575/a369);
  a566=(a583*a566);
  a479=(a598*a566);
  a575=(a575-a479);
  a479=(a601*a575);
  a484=(a484+a479);
  a479=(a484/a372);
  a476=(a575/a371);
  a557=(a595*a476);
  a479=(a479+a557);
  a479=(a386*a479);
  a575=(a375*a575);
  a557=(a374*a476);
  a557=(a581*a557);
  a623=(a368*a557);
  a575=(a575+a623);
  a623=(a602*a575);
  a483=(a575+a623);
  a623=(a376*a623);
  a509=(a377*a575);
  a623=(a623+a509);
  a483=(a483+a623);
  a623=(a376*a623);
  a509=(a379*a575);
  a623=(a623+a509);
  a483=(a483+a623);
  a623=(a376*a623);
  a509=(a380*a575);
  a623=(a623+a509);
  a483=(a483+a623);
  a623=(a376*a623);
  a509=(a381*a575);
  a623=(a623+a509);
  a509=(a483+a623);
  a623=(a376*a623);
  a507=(a382*a575);
  a623=(a623+a507);
  a509=(a509+a623);
  a623=(a376*a623);
  a507=(a384*a575);
  a623=(a623+a507);
  a507=(a509+a623);
  a623=(a376*a623);
  a575=(a385*a575);
  a623=(a623+a575);
  a507=(a507+a623);
  a507=(a362*a507);
  a507=(a373*a507);
  a479=(a479+a507);
  a479=(a363*a479);
  a592=(a592+a479);
  a479=(a391*a592);
  a596=(a389*a596);
  a566=(a566/a390);
  a566=(a606*a566);
  a507=(a012*a566);
  a596=(a596-a507);
  a596=(a596/a339);
  a507=(a603*a468);
  a596=(a596-a507);
  a507=(a388*a596);
  a479=(a479+a507);
  a160=(a579*a160);
  a507=(a383*a160);
  a623=(a395*a484);
  a575=(a557/a372);
  a506=(a610*a476);
  a575=(a575+a506);
  a575=(a365*a575);
  a623=(a623+a575);
  a623=(a393*a623);
  a509=(a362*a509);
  a509=(a396*a509);
  a623=(a623+a509);
  a623=(a394*a623);
  a507=(a507+a623);
  a623=(a399*a507);
  a509=arg[6]? arg[6][143] : 0;
  a509=(2.*a509);
  a575=(a398*a509);
  a506=(a397*a575);
  a623=(a623-a506);
  a506=(a408*a623);
  a609=(2.*a511);
  a609=(a028*a609);
  a609=(2.*a609);
  a621=(a402*a609);
  a536=(a406*a621);
  a614=(a389*a614);
  a574=(a343*a566);
  a614=(a614-a574);
  a614=(a614/a339);
  a468=(a616*a468);
  a614=(a614-a468);
  a468=(a615*a614);
  a574=(a617*a596);
  a468=(a468-a574);
  a574=(a404*a468);
  a467=(a405*a614);
  a574=(a574+a467);
  a467=(a391*a614);
  a567=(a404*a596);
  a467=(a467+a567);
  a467=(2.*a467);
  a567=(a391*a467);
  a625=(a407*a596);
  a567=(a567+a625);
  a574=(a574-a567);
  a567=(a403*a574);
  a536=(a536+a567);
  a468=(a391*a468);
  a567=(a405*a596);
  a468=(a468+a567);
  a467=(a404*a467);
  a567=(a407*a614);
  a467=(a467+a567);
  a468=(a468+a467);
  a467=(a402*a468);
  a609=(a403*a609);
  a567=(a409*a609);
  a467=(a467-a567);
  a536=(a536-a467);
  a467=(a400*a536);
  a506=(a506+a467);
  a479=(a479+a506);
  a507=(a398*a507);
  a509=(a399*a509);
  a506=(a397*a509);
  a507=(a507+a506);
  a506=(a411*a507);
  a467=(a402*a574);
  a567=(a406*a609);
  a467=(a467-a567);
  a567=(a409*a621);
  a625=(a403*a468);
  a567=(a567+a625);
  a467=(a467+a567);
  a567=(a410*a467);
  a506=(a506+a567);
  a479=(a479-a506);
  a160=(a378*a160);
  a484=(a412*a484);
  a557=(a611*a557);
  a557=(a557/a372);
  a476=(a620*a476);
  a557=(a557+a476);
  a557=(a365*a557);
  a484=(a484+a557);
  a484=(a414*a484);
  a483=(a362*a483);
  a483=(a413*a483);
  a484=(a484+a483);
  a484=(a394*a484);
  a160=(a160+a484);
  a484=(a399*a160);
  a575=(a415*a575);
  a484=(a484-a575);
  a575=(a420*a484);
  a483=(a418*a621);
  a557=(a404*a574);
  a476=(a406*a614);
  a557=(a557+a476);
  a476=(a391*a468);
  a506=(a409*a596);
  a476=(a476+a506);
  a557=(a557-a476);
  a476=(a404*a557);
  a506=(a417*a614);
  a476=(a476+a506);
  a574=(a391*a574);
  a506=(a406*a596);
  a574=(a574+a506);
  a468=(a404*a468);
  a506=(a409*a614);
  a468=(a468+a506);
  a574=(a574+a468);
  a468=(a391*a574);
  a506=(a419*a596);
  a468=(a468+a506);
  a476=(a476-a468);
  a468=(a403*a476);
  a483=(a483+a468);
  a557=(a391*a557);
  a596=(a417*a596);
  a557=(a557+a596);
  a574=(a404*a574);
  a596=(a419*a614);
  a574=(a574+a596);
  a557=(a557+a574);
  a574=(a402*a557);
  a596=(a421*a609);
  a574=(a574-a596);
  a483=(a483-a574);
  a574=(a416*a483);
  a575=(a575+a574);
  a479=(a479-a575);
  a160=(a398*a160);
  a509=(a415*a509);
  a160=(a160+a509);
  a509=(a423*a160);
  a476=(a402*a476);
  a609=(a418*a609);
  a476=(a476-a609);
  a621=(a421*a621);
  a557=(a403*a557);
  a621=(a621+a557);
  a476=(a476+a621);
  a621=(a422*a476);
  a509=(a509+a621);
  a479=(a479+a509);
  a479=(a479/a389);
  a509=(a605*a566);
  a479=(a479+a509);
  a126=(a126+a479);
  a126=(a126/a238);
  a509=(a237*a510);
  a126=(a126-a509);
  if (res[1]!=0) res[1][20]=a126;
  a546=(a052*a546);
  a482=(a056*a482);
  a546=(a546+a482);
  a517=(a427*a517);
  a482=arg[5]? arg[5][25] : 0;
  a569=(a569-a482);
  a126=(a064*a607);
  a509=(a043*a548);
  a126=(a126+a509);
  a509=(a569+a126);
  a621=(a023*a182);
  a486=(a276*a486);
  a621=(a621+a486);
  a509=(a509+a621);
  a621=arg[5]? arg[5][26] : 0;
  a486=(a016*a621);
  a565=(a428*a565);
  a486=(a486+a565);
  a509=(a509-a486);
  a509=(a058*a509);
  a517=(a517+a509);
  a546=(a546-a517);
  a107=(a051*a107);
  a539=(a072*a539);
  a107=(a107+a539);
  a546=(a546+a107);
  a618=(a082*a618);
  a106=(a085*a106);
  a618=(a618+a106);
  a546=(a546+a618);
  a571=(a081*a571);
  a490=(a091*a490);
  a571=(a571+a490);
  a546=(a546+a571);
  a097=(a101*a097);
  a535=(a104*a535);
  a097=(a097+a535);
  a546=(a546+a097);
  a532=(a100*a532);
  a478=(a110*a478);
  a532=(a532+a478);
  a546=(a546+a532);
  a147=(a114*a147);
  a039=(a117*a039);
  a147=(a147+a039);
  a546=(a546+a147);
  a564=(a121*a564);
  a534=(a124*a534);
  a564=(a564+a534);
  a546=(a546+a564);
  a489=(a128*a489);
  a087=(a131*a087);
  a489=(a489+a087);
  a546=(a546+a489);
  a541=(a113*a541);
  a183=(a133*a183);
  a541=(a541+a183);
  a546=(a546+a541);
  a078=(a120*a078);
  a119=(a135*a119);
  a078=(a078+a119);
  a546=(a546+a078);
  a523=(a127*a523);
  a570=(a137*a570);
  a523=(a523+a570);
  a546=(a546+a523);
  a542=(a140*a542);
  a499=(a006*a499);
  a542=(a542+a499);
  a542=(a033*a542);
  a499=(a429*a487);
  a542=(a542+a499);
  a546=(a546+a542);
  a112=(a142*a112);
  a547=(a145*a547);
  a112=(a112+a547);
  a112=(a033*a112);
  a487=(a430*a487);
  a112=(a112+a487);
  a546=(a546+a112);
  a470=(a162*a470);
  a555=(a165*a555);
  a470=(a470+a555);
  a524=(a275*a524);
  a555=(a428*a612);
  a112=(a015*a621);
  a555=(a555+a112);
  a569=(a569+a555);
  a569=(a569+a126);
  a126=(a276*a488);
  a555=(a022*a182);
  a126=(a126+a555);
  a569=(a569-a126);
  a569=(a167*a569);
  a524=(a524+a569);
  a470=(a470-a524);
  a282=(a161*a282);
  a481=(a171*a481);
  a282=(a282+a481);
  a470=(a470+a282);
  a624=(a178*a624);
  a501=(a181*a501);
  a624=(a624+a501);
  a470=(a470+a624);
  a604=(a177*a604);
  a168=(a186*a168);
  a604=(a604+a168);
  a470=(a470+a604);
  a493=(a193*a493);
  a492=(a196*a492);
  a493=(a493+a492);
  a470=(a470+a493);
  a175=(a192*a175);
  a556=(a201*a556);
  a175=(a175+a556);
  a470=(a470+a175);
  a561=(a205*a561);
  a475=(a208*a475);
  a561=(a561+a475);
  a470=(a470+a561);
  a480=(a212*a480);
  a504=(a215*a504);
  a480=(a480+a504);
  a470=(a470+a480);
  a068=(a219*a068);
  a558=(a222*a558);
  a068=(a068+a558);
  a470=(a470+a068);
  a508=(a204*a508);
  a533=(a224*a533);
  a508=(a508+a533);
  a470=(a470+a508);
  a491=(a211*a491);
  a559=(a226*a559);
  a491=(a491+a559);
  a470=(a470+a491);
  a613=(a218*a613);
  a590=(a228*a590);
  a613=(a613+a590);
  a470=(a470+a613);
  a198=(a231*a198);
  a513=(a149*a513);
  a198=(a198+a513);
  a198=(a155*a198);
  a513=(a426*a554);
  a198=(a198+a513);
  a470=(a470+a198);
  a254=(a233*a254);
  a530=(a235*a530);
  a254=(a254+a530);
  a254=(a155*a254);
  a554=(a432*a554);
  a254=(a254+a554);
  a470=(a470+a254);
  a254=(a546+a470);
  a500=(a045*a500);
  a469=(a469-a065);
  a469=(a469+a553);
  a469=(a240*a469);
  a500=(a500+a469);
  a254=(a254+a500);
  a139=(a258*a139);
  a500=(a296*a190);
  a139=(a139-a500);
  a210=(a258*a210);
  a190=(a280*a190);
  a210=(a210-a190);
  a139=(a139+a210);
  a254=(a254-a139);
  a516=(a350*a516);
  a563=(a246*a563);
  a516=(a516+a563);
  a516=(a347*a516);
  a563=(a344*a503);
  a516=(a516+a563);
  a516=(a353*a516);
  a516=(a516/a345);
  a563=(a434*a505);
  a516=(a516-a563);
  a619=(a347*a619);
  a503=(a349*a503);
  a619=(a619+a503);
  a619=(a619/a345);
  a505=(a435*a505);
  a619=(a619-a505);
  a516=(a516-a619);
  a254=(a254+a516);
  a592=(a404*a592);
  a614=(a388*a614);
  a592=(a592+a614);
  a623=(a411*a623);
  a467=(a400*a467);
  a623=(a623+a467);
  a592=(a592+a623);
  a507=(a408*a507);
  a536=(a410*a536);
  a507=(a507+a536);
  a592=(a592+a507);
  a484=(a423*a484);
  a476=(a416*a476);
  a484=(a484+a476);
  a592=(a592+a484);
  a160=(a420*a160);
  a483=(a422*a483);
  a160=(a160+a483);
  a592=(a592+a160);
  a592=(a592/a389);
  a566=(a580*a566);
  a592=(a592+a566);
  a254=(a254+a592);
  a566=arg[6]? arg[6][194] : 0;
  a160=(a238*a566);
  a483=(a438*a510);
  a160=(a160+a483);
  a254=(a254-a160);
  a254=(a254/a238);
  a510=(a433*a510);
  a254=(a254-a510);
  if (res[1]!=0) res[1][21]=a254;
  a254=(a014*a546);
  a510=(a424*a367);
  a254=(a254+a510);
  a510=(a342*a367);
  a160=(a014*a139);
  a510=(a510+a160);
  a510=(a254-a510);
  a160=(a256*a139);
  a483=(a342*a230);
  a160=(a160+a483);
  a510=(a510-a160);
  a160=(a022*a546);
  a483=(a424*a488);
  a160=(a160+a483);
  a510=(a510-a160);
  a160=(a022*a470);
  a483=(a431*a488);
  a160=(a160+a483);
  a510=(a510-a160);
  a139=(a022*a139);
  a160=(a342*a488);
  a139=(a139+a160);
  a510=(a510+a139);
  a139=arg[6]? arg[6][131] : 0;
  a160=(a026*a139);
  a483=(a441*a511);
  a160=(a160+a483);
  a160=(a066*a160);
  a525=(a442*a525);
  a160=(a160+a525);
  a510=(a510+a160);
  a510=(a510/a443);
  a160=arg[6]? arg[6][132] : 0;
  a525=(a440*a160);
  a510=(a510-a525);
  if (res[1]!=0) res[1][22]=a510;
  a510=(a022*a297);
  a525=(a057*a488);
  a510=(a510+a525);
  a525=(a022*a217);
  a483=(a166*a488);
  a525=(a525+a483);
  a510=(a510+a525);
  a525=(a022*a562);
  a483=(a285*a488);
  a525=(a525+a483);
  a510=(a510+a525);
  a525=(a014*a297);
  a483=(a057*a367);
  a525=(a525+a483);
  a510=(a510-a525);
  a367=(a285*a367);
  a483=(a014*a562);
  a367=(a367+a483);
  a510=(a510-a367);
  a562=(a256*a562);
  a230=(a285*a230);
  a562=(a562+a230);
  a510=(a510-a562);
  a139=(a276*a139);
  a182=(a441*a182);
  a139=(a139+a182);
  a139=(a026*a139);
  a511=(a446*a511);
  a139=(a139+a511);
  a510=(a510-a139);
  a510=(a510/a443);
  a160=(a444*a160);
  a510=(a510-a160);
  if (res[1]!=0) res[1][23]=a510;
  a477=(a447*a477);
  a510=arg[6]? arg[6][159] : 0;
  a510=(a060*a510);
  a477=(a477+a510);
  a069=(a449*a069);
  a510=arg[6]? arg[6][154] : 0;
  a510=(a011*a510);
  a069=(a069+a510);
  a510=(a217+a297);
  a510=(a510-a150);
  a510=(a479+a510);
  a069=(a069+a510);
  a477=(a477+a069);
  a477=(a477/a450);
  a069=arg[6]? arg[6][147] : 0;
  a510=(a448*a069);
  a477=(a477-a510);
  a477=(-a477);
  if (res[1]!=0) res[1][24]=a477;
  a482=(a451*a482);
  a477=arg[6]? arg[6][160] : 0;
  a477=(a425*a477);
  a482=(a482+a477);
  a498=(a453*a498);
  a477=arg[6]? arg[6][155] : 0;
  a477=(a041*a477);
  a498=(a498+a477);
  a566=(a450*a566);
  a477=(a438*a069);
  a566=(a566+a477);
  a477=(a470+a546);
  a477=(a516+a477);
  a477=(a592+a477);
  a566=(a566+a477);
  a498=(a498+a566);
  a482=(a482+a498);
  a482=(a482/a450);
  a069=(a452*a069);
  a482=(a482-a069);
  a482=(-a482);
  if (res[1]!=0) res[1][25]=a482;
  a482=(a015*a546);
  a069=(a424*a612);
  a482=(a482+a069);
  a069=(a015*a470);
  a498=(a431*a612);
  a069=(a069+a498);
  a482=(a482+a069);
  a069=(a436*a612);
  a498=(a015*a516);
  a069=(a069+a498);
  a482=(a482+a069);
  a069=(a437*a612);
  a498=(a015*a592);
  a069=(a069+a498);
  a482=(a482+a069);
  a482=(a482-a254);
  a088=(a439*a088);
  a254=arg[6]? arg[6][156] : 0;
  a254=(a048*a254);
  a088=(a088+a254);
  a482=(a482-a088);
  a621=(a455*a621);
  a088=arg[6]? arg[6][161] : 0;
  a088=(a428*a088);
  a621=(a621+a088);
  a482=(a482-a621);
  a621=(a436*a488);
  a088=(a022*a516);
  a621=(a621+a088);
  a482=(a482-a621);
  a621=(a437*a488);
  a088=(a022*a592);
  a621=(a621+a088);
  a482=(a482-a621);
  a482=(a482/a456);
  a621=arg[6]? arg[6][148] : 0;
  a621=(a454*a621);
  a482=(a482-a621);
  if (res[1]!=0) res[1][26]=a482;
  a546=(a043*a546);
  a482=(a424*a607);
  a546=(a546+a482);
  a482=arg[6]? arg[6][186] : 0;
  a546=(a546-a482);
  a470=(a043*a470);
  a621=(a431*a607);
  a470=(a470+a621);
  a546=(a546+a470);
  a470=(a436*a607);
  a516=(a043*a516);
  a470=(a470+a516);
  a546=(a546+a470);
  a607=(a437*a607);
  a592=(a043*a592);
  a607=(a607+a592);
  a546=(a546+a607);
  a607=(a018*a297);
  a592=(a057*a472);
  a607=(a607+a592);
  a546=(a546-a607);
  a607=(a018*a217);
  a592=(a166*a472);
  a607=(a607+a592);
  a546=(a546-a607);
  a607=(a354*a472);
  a592=(a018*a150);
  a607=(a607+a592);
  a546=(a546+a607);
  a472=(a392*a472);
  a607=(a018*a479);
  a472=(a472+a607);
  a546=(a546-a472);
  a485=(a459*a485);
  a472=arg[6]? arg[6][157] : 0;
  a472=(a019*a472);
  a485=(a485+a472);
  a546=(a546-a485);
  a548=(a460*a548);
  a485=arg[6]? arg[6][162] : 0;
  a485=(a064*a485);
  a548=(a548+a485);
  a546=(a546-a548);
  a546=(a546/a461);
  a548=arg[6]? arg[6][149] : 0;
  a548=(a457*a548);
  a546=(a546-a548);
  if (res[1]!=0) res[1][27]=a546;
  a546=(a354*a488);
  a548=(a022*a150);
  a546=(a546+a548);
  a525=(a525-a546);
  a488=(a392*a488);
  a546=(a022*a479);
  a488=(a488+a546);
  a525=(a525+a488);
  a297=(a015*a297);
  a488=(a057*a612);
  a297=(a297+a488);
  a525=(a525-a297);
  a217=(a015*a217);
  a297=(a166*a612);
  a217=(a217+a297);
  a525=(a525-a217);
  a217=(a354*a612);
  a150=(a015*a150);
  a217=(a217+a150);
  a525=(a525+a217);
  a612=(a392*a612);
  a479=(a015*a479);
  a612=(a612+a479);
  a525=(a525-a612);
  a608=(a462*a608);
  a612=arg[6]? arg[6][158] : 0;
  a612=(a013*a612);
  a608=(a608+a612);
  a525=(a525-a608);
  a622=(a463*a622);
  a608=arg[6]? arg[6][163] : 0;
  a608=(a062*a608);
  a622=(a622+a608);
  a525=(a525-a622);
  a525=(a525/a464);
  a622=arg[6]? arg[6][150] : 0;
  a622=(a445*a622);
  a525=(a525-a622);
  if (res[1]!=0) res[1][28]=a525;
  a525=(a458*a538);
  a482=(a248*a482);
  a525=(a525+a482);
  a525=(a525/a252);
  a482=(a465*a578);
  a525=(a525-a482);
  a538=(a279*a538);
  a197=(a268?a197:0);
  a197=(a197+a502);
  a496=(-a496);
  a496=(a295?a496:0);
  a197=(a197+a496);
  a197=(a197-a576);
  a197=(a248*a197);
  a538=(a538+a197);
  a538=(a250*a538);
  a203=(a338*a203);
  a538=(a538+a203);
  a538=(a538/a252);
  a578=(a278*a578);
  a538=(a538-a578);
  a525=(a525-a538);
  a525=(a525/a466);
  a538=arg[6]? arg[6][188] : 0;
  a538=(a286*a538);
  a525=(a525-a538);
  if (res[1]!=0) res[1][29]=a525;
  a525=arg[6]? arg[6][241] : 0;
  a000=(a000*a525);
  a538=(a005*a000);
  a578=arg[6]? arg[6][238] : 0;
  a003=(a003*a578);
  a578=(a002*a003);
  a538=(a538+a578);
  a055=(a055*a538);
  a578=arg[6]? arg[6][235] : 0;
  a578=(a008*a578);
  a203=arg[4]? arg[4][30] : 0;
  a197=arg[4]? arg[4][34] : 0;
  a576=(a203-a197);
  a496=arg[4]? arg[4][38] : 0;
  a502=(a016*a496);
  a482=arg[6]? arg[6][199] : 0;
  a622=arg[6]? arg[6][218] : 0;
  a608=(a482-a622);
  a612=(a013*a608);
  a502=(a502+a612);
  a502=(a576+a502);
  a612=arg[6]? arg[6][217] : 0;
  a479=(a019*a612);
  a217=arg[4]? arg[4][37] : 0;
  a150=(a018*a217);
  a479=(a479+a150);
  a502=(a502-a479);
  a150=arg[4]? arg[4][33] : 0;
  a297=(a023*a150);
  a488=arg[6]? arg[6][200] : 0;
  a546=(a482-a488);
  a548=(a021*a546);
  a297=(a297+a548);
  a502=(a502-a297);
  a297=(a038*a502);
  a548=arg[6]? arg[6][198] : 0;
  a485=(a025*a548);
  a485=(a028*a485);
  a032=(a032*a485);
  a472=arg[6]? arg[6][236] : 0;
  a472=(a472/a031);
  a031=arg[6]? arg[6][237] : 0;
  a030=(a030*a031);
  a472=(a472-a030);
  a472=(a027*a472);
  a032=(a032-a472);
  a472=(a034*a032);
  a030=(a036*a472);
  a032=(a033*a032);
  a031=(a024*a032);
  a607=(a030-a031);
  a592=(a017*a607);
  a297=(a297+a592);
  a297=(a578+a297);
  a592=arg[4]? arg[4][31] : 0;
  a470=arg[4]? arg[4][35] : 0;
  a516=(a592-a470);
  a621=arg[6]? arg[6][216] : 0;
  a088=(a019*a621);
  a254=(a043*a217);
  a088=(a088+a254);
  a254=(a516+a088);
  a069=arg[4]? arg[4][32] : 0;
  a498=(a023*a069);
  a566=(a046*a546);
  a498=(a498+a566);
  a498=(a254+a498);
  a566=arg[4]? arg[4][36] : 0;
  a477=(a016*a566);
  a510=(a048*a608);
  a477=(a477+a510);
  a498=(a498-a477);
  a477=(a052*a498);
  a510=(a050*a472);
  a160=(a036*a032);
  a139=(a510-a160);
  a511=(a047*a139);
  a477=(a477+a511);
  a297=(a297+a477);
  a474=(a474*a297);
  a053=(a053*a474);
  a053=(a006*a053);
  a055=(a055+a053);
  a038=(a038*a055);
  a607=(a056*a607);
  a038=(a038+a607);
  a607=arg[6]? arg[6][240] : 0;
  a063=(a063*a607);
  a053=arg[5]? arg[5][30] : 0;
  a474=arg[5]? arg[5][34] : 0;
  a297=(a053-a474);
  a477=arg[5]? arg[5][38] : 0;
  a511=(a016*a477);
  a182=(a062*a608);
  a511=(a511+a182);
  a511=(a297+a511);
  a182=(a064*a612);
  a562=arg[5]? arg[5][37] : 0;
  a230=(a018*a562);
  a182=(a182+a230);
  a511=(a511-a182);
  a230=arg[5]? arg[5][33] : 0;
  a367=(a023*a230);
  a483=(a066*a546);
  a367=(a367+a483);
  a511=(a511-a367);
  a511=(a058*a511);
  a063=(a063+a511);
  a038=(a038-a063);
  a071=(a071*a538);
  a063=(a035*a502);
  a511=(a067*a472);
  a031=(a511-a031);
  a367=(a017*a031);
  a063=(a063+a367);
  a063=(a578+a063);
  a367=(a051*a498);
  a510=(a510+a160);
  a483=(a047*a510);
  a367=(a367+a483);
  a063=(a063+a367);
  a514=(a514*a063);
  a070=(a070*a514);
  a070=(a006*a070);
  a071=(a071+a070);
  a035=(a035*a071);
  a031=(a072*a031);
  a035=(a035+a031);
  a038=(a038+a035);
  a084=(a084*a538);
  a035=(a077*a502);
  a031=(a075*a472);
  a070=(a073*a032);
  a514=(a031-a070);
  a063=(a017*a514);
  a035=(a035+a063);
  a035=(a578+a035);
  a063=(a082*a498);
  a367=(a080*a472);
  a483=(a075*a032);
  a484=(a367-a483);
  a476=(a047*a484);
  a063=(a063+a476);
  a035=(a035+a063);
  a495=(a495*a035);
  a083=(a083*a495);
  a083=(a006*a083);
  a084=(a084+a083);
  a077=(a077*a084);
  a514=(a085*a514);
  a077=(a077+a514);
  a038=(a038+a077);
  a090=(a090*a538);
  a077=(a074*a502);
  a514=(a086*a472);
  a070=(a514-a070);
  a083=(a017*a070);
  a077=(a077+a083);
  a077=(a578+a077);
  a083=(a081*a498);
  a367=(a367+a483);
  a495=(a047*a367);
  a083=(a083+a495);
  a077=(a077+a083);
  a521=(a521*a077);
  a089=(a089*a521);
  a089=(a006*a089);
  a090=(a090+a089);
  a074=(a074*a090);
  a070=(a091*a070);
  a074=(a074+a070);
  a038=(a038+a074);
  a103=(a103*a538);
  a074=(a096*a502);
  a070=(a094*a472);
  a089=(a092*a032);
  a521=(a070-a089);
  a077=(a017*a521);
  a074=(a074+a077);
  a074=(a578+a074);
  a077=(a101*a498);
  a083=(a099*a472);
  a495=(a094*a032);
  a035=(a083-a495);
  a063=(a047*a035);
  a077=(a077+a063);
  a074=(a074+a077);
  a520=(a520*a074);
  a102=(a102*a520);
  a102=(a006*a102);
  a103=(a103+a102);
  a096=(a096*a103);
  a521=(a104*a521);
  a096=(a096+a521);
  a038=(a038+a096);
  a109=(a109*a538);
  a096=(a093*a502);
  a521=(a105*a472);
  a089=(a521-a089);
  a102=(a017*a089);
  a096=(a096+a102);
  a096=(a578+a096);
  a102=(a100*a498);
  a083=(a083+a495);
  a520=(a047*a083);
  a102=(a102+a520);
  a096=(a096+a102);
  a528=(a528*a096);
  a108=(a108*a528);
  a108=(a006*a108);
  a109=(a109+a108);
  a093=(a093*a109);
  a089=(a110*a089);
  a093=(a093+a089);
  a038=(a038+a093);
  a116=(a116*a538);
  a093=(a037*a502);
  a089=(a050*a032);
  a030=(a030-a089);
  a108=(a017*a030);
  a093=(a093+a108);
  a093=(a578+a093);
  a108=(a114*a498);
  a528=(a024*a472);
  a096=(a528-a160);
  a102=(a047*a096);
  a108=(a108+a102);
  a093=(a093+a108);
  a527=(a527*a093);
  a115=(a115*a527);
  a115=(a006*a115);
  a116=(a116+a115);
  a037=(a037*a116);
  a030=(a117*a030);
  a037=(a037+a030);
  a038=(a038+a037);
  a123=(a123*a538);
  a037=(a076*a502);
  a030=(a080*a032);
  a031=(a031-a030);
  a115=(a017*a031);
  a037=(a037+a115);
  a037=(a578+a037);
  a115=(a121*a498);
  a527=(a073*a472);
  a093=(a527-a483);
  a108=(a047*a093);
  a115=(a115+a108);
  a037=(a037+a115);
  a494=(a494*a037);
  a122=(a122*a494);
  a122=(a006*a122);
  a123=(a123+a122);
  a076=(a076*a123);
  a031=(a124*a031);
  a076=(a076+a031);
  a038=(a038+a076);
  a130=(a130*a538);
  a076=(a095*a502);
  a031=(a099*a032);
  a070=(a070-a031);
  a122=(a017*a070);
  a076=(a076+a122);
  a076=(a578+a076);
  a122=(a128*a498);
  a494=(a092*a472);
  a037=(a494-a495);
  a115=(a047*a037);
  a122=(a122+a115);
  a076=(a076+a122);
  a519=(a519*a076);
  a129=(a129*a519);
  a129=(a006*a129);
  a130=(a130+a129);
  a095=(a095*a130);
  a070=(a131*a070);
  a095=(a095+a070);
  a038=(a038+a095);
  a132=(a132*a538);
  a095=(a111*a502);
  a511=(a511-a089);
  a089=(a017*a511);
  a095=(a095+a089);
  a095=(a578+a095);
  a089=(a113*a498);
  a528=(a528+a160);
  a160=(a047*a528);
  a089=(a089+a160);
  a095=(a095+a089);
  a526=(a526*a095);
  a049=(a049*a526);
  a049=(a006*a049);
  a132=(a132+a049);
  a111=(a111*a132);
  a511=(a133*a511);
  a111=(a111+a511);
  a038=(a038+a111);
  a134=(a134*a538);
  a111=(a118*a502);
  a514=(a514-a030);
  a030=(a017*a514);
  a111=(a111+a030);
  a111=(a578+a111);
  a030=(a120*a498);
  a527=(a527+a483);
  a483=(a047*a527);
  a030=(a030+a483);
  a111=(a111+a030);
  a518=(a518*a111);
  a079=(a079*a518);
  a079=(a006*a079);
  a134=(a134+a079);
  a118=(a118*a134);
  a514=(a135*a514);
  a118=(a118+a514);
  a038=(a038+a118);
  a136=(a136*a538);
  a118=(a125*a502);
  a521=(a521-a031);
  a031=(a017*a521);
  a118=(a118+a031);
  a118=(a578+a118);
  a031=(a127*a498);
  a494=(a494+a495);
  a495=(a047*a494);
  a031=(a031+a495);
  a118=(a118+a031);
  a522=(a522*a118);
  a098=(a098*a522);
  a098=(a006*a098);
  a136=(a136+a098);
  a125=(a125*a136);
  a521=(a137*a521);
  a125=(a125+a521);
  a038=(a038+a125);
  a125=(a142*a538);
  a502=(a034*a502);
  a017=(a017*a032);
  a502=(a502-a017);
  a017=(a578+a502);
  a498=(a033*a498);
  a047=(a047*a472);
  a498=(a498+a047);
  a017=(a017-a498);
  a529=(a529*a017);
  a141=(a141*a529);
  a529=(a006*a141);
  a125=(a125+a529);
  a125=(a034*a125);
  a143=(a143*a032);
  a125=(a125-a143);
  a038=(a038+a125);
  a144=(a144*a525);
  a005=(a005*a144);
  a003=(a001*a003);
  a005=(a005+a003);
  a003=(a140*a005);
  a578=(a578+a498);
  a578=(a578-a502);
  a537=(a537*a578);
  a138=(a138*a537);
  a537=(a145*a138);
  a003=(a003+a537);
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
  a002=(a008*a002);
  a034=(a021*a488);
  a146=(a022*a150);
  a034=(a034+a146);
  a034=(a576+a034);
  a146=(a013*a622);
  a032=(a015*a496);
  a146=(a146+a032);
  a034=(a034-a146);
  a034=(a034-a479);
  a146=(a159*a034);
  a154=(a154*a485);
  a485=arg[6]? arg[6][230] : 0;
  a485=(a485/a153);
  a153=arg[6]? arg[6][231] : 0;
  a152=(a152*a153);
  a485=(a485-a152);
  a027=(a027*a485);
  a154=(a154-a027);
  a027=(a156*a154);
  a485=(a036*a027);
  a154=(a155*a154);
  a152=(a024*a154);
  a153=(a485-a152);
  a032=(a151*a153);
  a146=(a146+a032);
  a146=(a002+a146);
  a032=(a048*a622);
  a003=(a015*a566);
  a032=(a032+a003);
  a516=(a516+a032);
  a516=(a516+a088);
  a088=(a046*a488);
  a032=(a022*a069);
  a088=(a088+a032);
  a516=(a516-a088);
  a088=(a162*a516);
  a032=(a050*a027);
  a036=(a036*a154);
  a003=(a032-a036);
  a537=(a042*a003);
  a088=(a088+a537);
  a146=(a146+a088);
  a471=(a471*a146);
  a163=(a163*a471);
  a163=(a149*a163);
  a164=(a164+a163);
  a159=(a159*a164);
  a153=(a165*a153);
  a159=(a159+a153);
  a153=arg[6]? arg[6][234] : 0;
  a061=(a061*a153);
  a163=(a066*a488);
  a471=(a022*a230);
  a163=(a163+a471);
  a297=(a297+a163);
  a163=(a062*a622);
  a471=(a015*a477);
  a163=(a163+a471);
  a297=(a297-a163);
  a297=(a297-a182);
  a297=(a167*a297);
  a061=(a061+a297);
  a159=(a159-a061);
  a170=(a170*a000);
  a061=(a157*a034);
  a067=(a067*a027);
  a152=(a067-a152);
  a297=(a151*a152);
  a061=(a061+a297);
  a061=(a002+a061);
  a297=(a161*a516);
  a032=(a032+a036);
  a182=(a042*a032);
  a297=(a297+a182);
  a061=(a061+a297);
  a512=(a512*a061);
  a169=(a169*a512);
  a169=(a149*a169);
  a170=(a170+a169);
  a157=(a157*a170);
  a152=(a171*a152);
  a157=(a157+a152);
  a159=(a159+a157);
  a180=(a180*a000);
  a157=(a174*a034);
  a152=(a075*a027);
  a169=(a073*a154);
  a512=(a152-a169);
  a061=(a151*a512);
  a157=(a157+a061);
  a157=(a002+a157);
  a061=(a178*a516);
  a297=(a080*a027);
  a075=(a075*a154);
  a182=(a297-a075);
  a163=(a042*a182);
  a061=(a061+a163);
  a157=(a157+a061);
  a531=(a531*a157);
  a179=(a179*a531);
  a179=(a149*a179);
  a180=(a180+a179);
  a174=(a174*a180);
  a512=(a181*a512);
  a174=(a174+a512);
  a159=(a159+a174);
  a185=(a185*a000);
  a174=(a172*a034);
  a086=(a086*a027);
  a169=(a086-a169);
  a512=(a151*a169);
  a174=(a174+a512);
  a174=(a002+a174);
  a512=(a177*a516);
  a297=(a297+a075);
  a179=(a042*a297);
  a512=(a512+a179);
  a174=(a174+a512);
  a544=(a544*a174);
  a184=(a184*a544);
  a184=(a149*a184);
  a185=(a185+a184);
  a172=(a172*a185);
  a169=(a186*a169);
  a172=(a172+a169);
  a159=(a159+a172);
  a195=(a195*a000);
  a172=(a189*a034);
  a169=(a094*a027);
  a184=(a092*a154);
  a544=(a169-a184);
  a174=(a151*a544);
  a172=(a172+a174);
  a172=(a002+a172);
  a174=(a193*a516);
  a512=(a099*a027);
  a094=(a094*a154);
  a179=(a512-a094);
  a531=(a042*a179);
  a174=(a174+a531);
  a172=(a172+a174);
  a543=(a543*a172);
  a194=(a194*a543);
  a194=(a149*a194);
  a195=(a195+a194);
  a189=(a189*a195);
  a544=(a196*a544);
  a189=(a189+a544);
  a159=(a159+a189);
  a200=(a200*a000);
  a189=(a187*a034);
  a105=(a105*a027);
  a184=(a105-a184);
  a544=(a151*a184);
  a189=(a189+a544);
  a189=(a002+a189);
  a544=(a192*a516);
  a512=(a512+a094);
  a194=(a042*a512);
  a544=(a544+a194);
  a189=(a189+a544);
  a551=(a551*a189);
  a199=(a199*a551);
  a199=(a149*a199);
  a200=(a200+a199);
  a187=(a187*a200);
  a184=(a201*a184);
  a187=(a187+a184);
  a159=(a159+a187);
  a207=(a207*a000);
  a187=(a158*a034);
  a050=(a050*a154);
  a485=(a485-a050);
  a184=(a151*a485);
  a187=(a187+a184);
  a187=(a002+a187);
  a184=(a205*a516);
  a024=(a024*a027);
  a199=(a024-a036);
  a551=(a042*a199);
  a184=(a184+a551);
  a187=(a187+a184);
  a550=(a550*a187);
  a206=(a206*a550);
  a206=(a149*a206);
  a207=(a207+a206);
  a158=(a158*a207);
  a485=(a208*a485);
  a158=(a158+a485);
  a159=(a159+a158);
  a214=(a214*a000);
  a158=(a173*a034);
  a080=(a080*a154);
  a152=(a152-a080);
  a485=(a151*a152);
  a158=(a158+a485);
  a158=(a002+a158);
  a485=(a212*a516);
  a073=(a073*a027);
  a206=(a073-a075);
  a550=(a042*a206);
  a485=(a485+a550);
  a158=(a158+a485);
  a009=(a009*a158);
  a213=(a213*a009);
  a213=(a149*a213);
  a214=(a214+a213);
  a173=(a173*a214);
  a152=(a215*a152);
  a173=(a173+a152);
  a159=(a159+a173);
  a221=(a221*a000);
  a173=(a188*a034);
  a099=(a099*a154);
  a169=(a169-a099);
  a152=(a151*a169);
  a173=(a173+a152);
  a173=(a002+a173);
  a152=(a219*a516);
  a092=(a092*a027);
  a213=(a092-a094);
  a009=(a042*a213);
  a152=(a152+a009);
  a173=(a173+a152);
  a540=(a540*a173);
  a220=(a220*a540);
  a220=(a149*a220);
  a221=(a221+a220);
  a188=(a188*a221);
  a169=(a222*a169);
  a188=(a188+a169);
  a159=(a159+a188);
  a223=(a223*a000);
  a188=(a202*a034);
  a067=(a067-a050);
  a050=(a151*a067);
  a188=(a188+a050);
  a188=(a002+a188);
  a050=(a204*a516);
  a024=(a024+a036);
  a036=(a042*a024);
  a050=(a050+a036);
  a188=(a188+a050);
  a549=(a549*a188);
  a044=(a044*a549);
  a044=(a149*a044);
  a223=(a223+a044);
  a202=(a202*a223);
  a067=(a224*a067);
  a202=(a202+a067);
  a159=(a159+a202);
  a225=(a225*a000);
  a202=(a209*a034);
  a086=(a086-a080);
  a080=(a151*a086);
  a202=(a202+a080);
  a202=(a002+a202);
  a080=(a211*a516);
  a073=(a073+a075);
  a075=(a042*a073);
  a080=(a080+a075);
  a202=(a202+a080);
  a515=(a515*a202);
  a176=(a176*a515);
  a176=(a149*a176);
  a225=(a225+a176);
  a209=(a209*a225);
  a086=(a226*a086);
  a209=(a209+a086);
  a159=(a159+a209);
  a227=(a227*a000);
  a209=(a216*a034);
  a105=(a105-a099);
  a099=(a151*a105);
  a209=(a209+a099);
  a209=(a002+a209);
  a099=(a218*a516);
  a092=(a092+a094);
  a094=(a042*a092);
  a099=(a099+a094);
  a209=(a209+a099);
  a545=(a545*a209);
  a191=(a191*a545);
  a191=(a149*a191);
  a227=(a227+a191);
  a216=(a216*a227);
  a105=(a228*a105);
  a216=(a216+a105);
  a159=(a159+a216);
  a216=(a233*a000);
  a034=(a156*a034);
  a151=(a151*a154);
  a034=(a034-a151);
  a151=(a002+a034);
  a516=(a155*a516);
  a042=(a042*a027);
  a516=(a516+a042);
  a151=(a151-a516);
  a552=(a552*a151);
  a232=(a232*a552);
  a552=(a149*a232);
  a216=(a216+a552);
  a216=(a156*a216);
  a234=(a234*a154);
  a216=(a216-a234);
  a159=(a159+a216);
  a148=(a148*a144);
  a001=(a001*a004);
  a148=(a148+a001);
  a001=(a231*a148);
  a002=(a002+a516);
  a002=(a002-a034);
  a229=(a229*a002);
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
  a401=(a401*a548);
  a401=(a238*a401);
  a239=(a239+a401);
  a242=(a242*a239);
  a401=(a241*a496);
  a154=(a488-a622);
  a001=(a013*a154);
  a401=(a401+a001);
  a576=(a576+a401);
  a401=(a576-a479);
  a001=arg[6]? arg[6][202] : 0;
  a229=(a245*a001);
  a002=arg[6]? arg[6][203] : 0;
  a034=(a028*a548);
  a002=(a002+a034);
  a034=(a244*a002);
  a034=(a243*a034);
  a229=(a229+a034);
  a401=(a401+a229);
  a401=(a240*a401);
  a242=(a242+a401);
  a156=(a156+a242);
  a242=arg[6]? arg[6][249] : 0;
  a274=(a274*a242);
  a401=arg[5]? arg[5][39] : 0;
  a401=(a248*a401);
  a034=arg[6]? arg[6][243] : 0;
  a270=(a270*a034);
  a401=(a401+a270);
  a401=(a250*a401);
  a270=arg[6]? arg[6][245] : 0;
  a271=(a271*a270);
  a401=(a401+a271);
  a401=(a401/a252);
  a271=arg[6]? arg[6][242] : 0;
  a272=(a272*a271);
  a401=(a401-a272);
  a272=(a257*a230);
  a516=arg[6]? arg[6][201] : 0;
  a004=(a482+a516);
  a004=(a004-a488);
  a144=(a066*a004);
  a272=(a272+a144);
  a053=(a053-a272);
  a053=(a259*a053);
  a272=arg[6]? arg[6][244] : 0;
  a144=(a258*a272);
  a059=(a059*a144);
  a053=(a053+a059);
  a059=(a401+a053);
  a216=arg[5]? arg[5][31] : 0;
  a234=arg[5]? arg[5][32] : 0;
  a552=(a257*a234);
  a151=(a276*a004);
  a552=(a552+a151);
  a552=(a216+a552);
  a552=(a258*a552);
  a272=(a259*a272);
  a277=(a277*a272);
  a552=(a552-a277);
  a059=(a059-a552);
  a059=(a269*a059);
  a274=(a274+a059);
  a059=(-a274);
  a059=(a268?a059:0);
  a277=arg[4]? arg[4][39] : 0;
  a277=(a248*a277);
  a247=(a247*a034);
  a277=(a277+a247);
  a277=(a250*a277);
  a249=(a249*a270);
  a277=(a277+a249);
  a277=(a277/a252);
  a251=(a251*a271);
  a277=(a277-a251);
  a251=arg[6]? arg[6][254] : 0;
  a249=(a277-a251);
  a247=arg[6]? arg[6][250] : 0;
  a249=(a249-a247);
  a150=(a257*a150);
  a021=(a021*a004);
  a150=(a150+a021);
  a203=(a203-a150);
  a203=(a259*a203);
  a010=(a010*a144);
  a203=(a203+a010);
  a249=(a249+a203);
  a010=arg[6]? arg[6][255] : 0;
  a265=(a265*a010);
  a010=arg[6]? arg[6][256] : 0;
  a150=(a026*a271);
  a021=(a252*a548);
  a150=(a150+a021);
  a021=(a028*a150);
  a010=(a010+a021);
  a262=(a262*a010);
  a261=(a261*a262);
  a265=(a265+a261);
  a249=(a249-a265);
  a257=(a257*a069);
  a046=(a046*a004);
  a257=(a257+a046);
  a592=(a592+a257);
  a592=(a258*a592);
  a040=(a040*a272);
  a592=(a592-a040);
  a249=(a249-a592);
  a573=(a573*a249);
  a573=(a331*a573);
  a249=arg[6]? arg[6][246] : 0;
  a040=arg[6]? arg[6][247] : 0;
  a257=(a040-a249);
  a304=(a304*a257);
  a257=arg[6]? arg[6][248] : 0;
  a046=arg[6]? arg[6][252] : 0;
  a257=(a257-a046);
  a004=(a008*a271);
  a004=(a026*a004);
  a293=(a293*a548);
  a004=(a004+a293);
  a004=(a028*a004);
  a004=(a582*a004);
  a257=(a257+a004);
  a257=(a257/a299);
  a263=(a263*a150);
  a281=(a281*a263);
  a582=(a582*a281);
  a298=(a298*a582);
  a584=(a584*a298);
  a292=(a292*a584);
  a292=(a257-a292);
  a300=(a300*a292);
  a302=(a302*a300);
  a300=(2.*a302);
  a585=(a585*a302);
  a292=(a301*a585);
  a303=(a303*a302);
  a292=(a292+a303);
  a300=(a300-a292);
  a577=(a577*a300);
  a004=(a004-a046);
  a004=(a004/a299);
  a305=(a305*a584);
  a305=(a004-a305);
  a306=(a306*a305);
  a308=(a308*a306);
  a306=(2.*a308);
  a589=(a589*a308);
  a305=(a307*a589);
  a309=(a309*a308);
  a305=(a305+a309);
  a306=(a306-a305);
  a587=(a587*a306);
  a311=(a311*a584);
  a311=(a004-a311);
  a312=(a312*a311);
  a314=(a314*a312);
  a312=(2.*a314);
  a594=(a594*a314);
  a311=(a313*a594);
  a315=(a315*a314);
  a311=(a311+a315);
  a312=(a312-a311);
  a591=(a591*a312);
  a587=(a587+a591);
  a316=(a316*a584);
  a004=(a004-a316);
  a317=(a317*a004);
  a319=(a319*a317);
  a317=(2.*a319);
  a597=(a597*a319);
  a004=(a318*a597);
  a320=(a320*a319);
  a004=(a004+a320);
  a317=(a317-a004);
  a593=(a593*a317);
  a587=(a587+a593);
  a577=(a577-a587);
  a310=(a310*a584);
  a310=(a257-a310);
  a321=(a321*a310);
  a323=(a323*a321);
  a321=(2.*a323);
  a600=(a600*a323);
  a310=(a322*a600);
  a324=(a324*a323);
  a310=(a310+a324);
  a321=(a321-a310);
  a588=(a588*a321);
  a577=(a577+a588);
  a325=(a325*a584);
  a257=(a257-a325);
  a029=(a029*a257);
  a327=(a327*a029);
  a029=(2.*a327);
  a289=(a289*a327);
  a257=(a326*a289);
  a328=(a328*a327);
  a257=(a257+a328);
  a029=(a029-a257);
  a599=(a599*a029);
  a577=(a577+a599);
  a288=(a288?a577:0);
  a589=(a025*a589);
  a307=(a307*a589);
  a330=(a330*a308);
  a307=(a307+a330);
  a308=(a308+a314);
  a308=(a308+a319);
  a307=(a307-a308);
  a594=(a025*a594);
  a313=(a313*a594);
  a332=(a332*a314);
  a313=(a313+a332);
  a307=(a307+a313);
  a025=(a025*a597);
  a318=(a318*a025);
  a333=(a333*a319);
  a318=(a318+a333);
  a307=(a307+a318);
  a585=(a008*a585);
  a301=(a301*a585);
  a334=(a334*a302);
  a301=(a301+a334);
  a307=(a307+a301);
  a600=(a008*a600);
  a322=(a322*a600);
  a335=(a335*a323);
  a322=(a322+a335);
  a307=(a307+a322);
  a008=(a008*a289);
  a326=(a326*a008);
  a336=(a336*a327);
  a326=(a326+a336);
  a307=(a307+a326);
  a307=(a307+a302);
  a307=(a307+a323);
  a307=(a307+a327);
  a329=(a329?a307:0);
  a288=(a288+a329);
  a287=(a287*a288);
  a304=(a304+a287);
  a304=(a249+a304);
  a283=(a283?a304:0);
  a291=(a291?a040:0);
  a290=(a290?a249:0);
  a291=(a291+a290);
  a337=(a337?a291:0);
  a283=(a283+a337);
  a267=(a267*a283);
  a573=(a573+a267);
  a059=(a059-a573);
  a267=(a259*a059);
  a337=(a280*a144);
  a267=(a267+a337);
  a273=(a273*a242);
  a053=(a053-a401);
  a053=(a053+a552);
  a269=(a269*a053);
  a273=(a273+a269);
  a269=(a295?a273:0);
  a251=(a251+a247);
  a251=(a251+a277);
  a203=(a203-a251);
  a203=(a203+a592);
  a592=arg[6]? arg[6][257] : 0;
  a264=(a264*a592);
  a592=arg[6]? arg[6][258] : 0;
  a592=(a592+a021);
  a253=(a253*a592);
  a266=(a266*a253);
  a264=(a264+a266);
  a203=(a203-a264);
  a572=(a572*a203);
  a331=(a331*a572);
  a255=(a255*a283);
  a331=(a331+a255);
  a269=(a269+a331);
  a259=(a259*a269);
  a144=(a296*a144);
  a259=(a259+a144);
  a267=(a267-a259);
  a156=(a156+a267);
  a576=(a576+a229);
  a576=(a576-a479);
  a479=(a020*a576);
  a229=arg[6]? arg[6][210] : 0;
  a259=(a012*a229);
  a479=(a479+a259);
  a259=(a347*a479);
  a144=arg[6]? arg[6][204] : 0;
  a497=(a497*a144);
  a346=(a346*a497);
  a007=(a007*a576);
  a244=(a244*a001);
  a245=(a245*a002);
  a243=(a243*a245);
  a244=(a244-a243);
  a243=(a254+a244);
  a241=(a241*a566);
  a154=(a048*a154);
  a241=(a241+a154);
  a243=(a243-a241);
  a260=(a260*a243);
  a007=(a007+a260);
  a341=(a341*a007);
  a346=(a346+a341);
  a346=(a346/a473);
  a473=(a346-a144);
  a568=(a568*a473);
  a473=(a246*a568);
  a259=(a259+a473);
  a259=(a259/a345);
  a348=(a348*a346);
  a259=(a259-a348);
  a020=(a020*a243);
  a229=(a343*a229);
  a020=(a020+a229);
  a229=(a350*a020);
  a348=arg[6]? arg[6][211] : 0;
  a473=(a349*a348);
  a229=(a229+a473);
  a229=(a347*a229);
  a351=(a351*a568);
  a229=(a229+a351);
  a229=(a353*a229);
  a229=(a229/a345);
  a352=(a352*a346);
  a229=(a229-a352);
  a259=(a259+a229);
  a156=(a156-a259);
  a229=arg[6]? arg[6][205] : 0;
  a284=(a284*a229);
  a356=(a356*a284);
  a284=arg[6]? arg[6][206] : 0;
  a355=(a355*a284);
  a356=(a356+a355);
  a359=(a359*a356);
  a356=arg[6]? arg[6][207] : 0;
  a358=(a358*a356);
  a357=(a357*a358);
  a359=(a359+a357);
  a359=(a359/a361);
  a361=arg[6]? arg[6][209] : 0;
  a360=(a360*a361);
  a359=(a359-a360);
  a560=(a560*a359);
  a387=(a387*a560);
  a361=(a361/a339);
  a364=(a364*a144);
  a361=(a361-a364);
  a294=(a294*a361);
  a294=(a294/a370);
  a007=(a007/a340);
  a586=(a586*a497);
  a007=(a007-a586);
  a366=(a366*a007);
  a366=(a366/a369);
  a583=(a583*a007);
  a598=(a598*a583);
  a366=(a366-a598);
  a601=(a601*a366);
  a294=(a294+a601);
  a601=(a294/a372);
  a371=(a366/a371);
  a595=(a595*a371);
  a601=(a601+a595);
  a386=(a386*a601);
  a375=(a375*a366);
  a374=(a374*a371);
  a581=(a581*a374);
  a368=(a368*a581);
  a375=(a375+a368);
  a602=(a602*a375);
  a368=(a375+a602);
  a602=(a376*a602);
  a377=(a377*a375);
  a602=(a602+a377);
  a368=(a368+a602);
  a602=(a376*a602);
  a379=(a379*a375);
  a602=(a602+a379);
  a368=(a368+a602);
  a602=(a376*a602);
  a380=(a380*a375);
  a602=(a602+a380);
  a368=(a368+a602);
  a602=(a376*a602);
  a381=(a381*a375);
  a602=(a602+a381);
  a381=(a368+a602);
  a602=(a376*a602);
  a382=(a382*a375);
  a602=(a602+a382);
  a381=(a381+a602);
  a602=(a376*a602);
  a384=(a384*a375);
  a602=(a602+a384);
  a384=(a381+a602);
  a376=(a376*a602);
  a385=(a385*a375);
  a376=(a376+a385);
  a384=(a384+a376);
  a384=(a362*a384);
  a373=(a373*a384);
  a386=(a386+a373);
  a363=(a363*a386);
  a387=(a387+a363);
  a363=(a391*a387);
  a576=(a389*a576);
  a583=(a583/a390);
  a606=(a606*a583);
  a012=(a012*a606);
  a576=(a576-a012);
  a576=(a576/a339);
  a603=(a603*a144);
  a576=(a576-a603);
  a603=(a388*a576);
  a363=(a363+a603);
  a579=(a579*a359);
  a383=(a383*a579);
  a395=(a395*a294);
  a359=(a581/a372);
  a610=(a610*a371);
  a359=(a359+a610);
  a359=(a365*a359);
  a395=(a395+a359);
  a393=(a393*a395);
  a381=(a362*a381);
  a396=(a396*a381);
  a393=(a393+a396);
  a393=(a394*a393);
  a383=(a383+a393);
  a393=(a399*a383);
  a396=arg[6]? arg[6][208] : 0;
  a396=(2.*a396);
  a381=(a398*a396);
  a395=(a397*a381);
  a393=(a393-a395);
  a395=(a408*a393);
  a359=(2.*a548);
  a028=(a028*a359);
  a028=(2.*a028);
  a359=(a402*a028);
  a610=(a406*a359);
  a243=(a389*a243);
  a343=(a343*a606);
  a243=(a243-a343);
  a243=(a243/a339);
  a616=(a616*a144);
  a243=(a243-a616);
  a615=(a615*a243);
  a617=(a617*a576);
  a615=(a615-a617);
  a617=(a404*a615);
  a616=(a405*a243);
  a617=(a617+a616);
  a616=(a391*a243);
  a144=(a404*a576);
  a616=(a616+a144);
  a616=(2.*a616);
  a144=(a391*a616);
  a339=(a407*a576);
  a144=(a144+a339);
  a617=(a617-a144);
  a144=(a403*a617);
  a610=(a610+a144);
  a615=(a391*a615);
  a405=(a405*a576);
  a615=(a615+a405);
  a616=(a404*a616);
  a407=(a407*a243);
  a616=(a616+a407);
  a615=(a615+a616);
  a616=(a402*a615);
  a028=(a403*a028);
  a407=(a409*a028);
  a616=(a616-a407);
  a610=(a610-a616);
  a616=(a400*a610);
  a395=(a395+a616);
  a363=(a363+a395);
  a383=(a398*a383);
  a396=(a399*a396);
  a397=(a397*a396);
  a383=(a383+a397);
  a397=(a411*a383);
  a395=(a402*a617);
  a616=(a406*a028);
  a395=(a395-a616);
  a616=(a409*a359);
  a407=(a403*a615);
  a616=(a616+a407);
  a395=(a395+a616);
  a616=(a410*a395);
  a397=(a397+a616);
  a363=(a363-a397);
  a378=(a378*a579);
  a412=(a412*a294);
  a611=(a611*a581);
  a611=(a611/a372);
  a620=(a620*a371);
  a611=(a611+a620);
  a365=(a365*a611);
  a412=(a412+a365);
  a414=(a414*a412);
  a362=(a362*a368);
  a413=(a413*a362);
  a414=(a414+a413);
  a394=(a394*a414);
  a378=(a378+a394);
  a399=(a399*a378);
  a381=(a415*a381);
  a399=(a399-a381);
  a381=(a420*a399);
  a394=(a418*a359);
  a414=(a404*a617);
  a413=(a406*a243);
  a414=(a414+a413);
  a413=(a391*a615);
  a362=(a409*a576);
  a413=(a413+a362);
  a414=(a414-a413);
  a413=(a404*a414);
  a362=(a417*a243);
  a413=(a413+a362);
  a617=(a391*a617);
  a406=(a406*a576);
  a617=(a617+a406);
  a615=(a404*a615);
  a409=(a409*a243);
  a615=(a615+a409);
  a617=(a617+a615);
  a615=(a391*a617);
  a409=(a419*a576);
  a615=(a615+a409);
  a413=(a413-a615);
  a615=(a403*a413);
  a394=(a394+a615);
  a391=(a391*a414);
  a417=(a417*a576);
  a391=(a391+a417);
  a617=(a404*a617);
  a419=(a419*a243);
  a617=(a617+a419);
  a391=(a391+a617);
  a617=(a402*a391);
  a419=(a421*a028);
  a617=(a617-a419);
  a394=(a394-a617);
  a617=(a416*a394);
  a381=(a381+a617);
  a363=(a363-a381);
  a398=(a398*a378);
  a415=(a415*a396);
  a398=(a398+a415);
  a415=(a423*a398);
  a402=(a402*a413);
  a418=(a418*a028);
  a402=(a402-a418);
  a421=(a421*a359);
  a403=(a403*a391);
  a421=(a421+a403);
  a402=(a402+a421);
  a421=(a422*a402);
  a415=(a415+a421);
  a363=(a363+a415);
  a363=(a363/a389);
  a605=(a605*a606);
  a363=(a363+a605);
  a156=(a156+a363);
  a156=(a156/a238);
  a237=(a237*a236);
  a156=(a156-a237);
  if (res[1]!=0) res[1][30]=a156;
  a052=(a052*a055);
  a056=(a056*a139);
  a052=(a052+a056);
  a427=(a427*a607);
  a607=arg[5]? arg[5][35] : 0;
  a216=(a216-a607);
  a056=(a064*a621);
  a139=(a043*a562);
  a056=(a056+a139);
  a139=(a216+a056);
  a023=(a023*a234);
  a546=(a276*a546);
  a023=(a023+a546);
  a139=(a139+a023);
  a023=arg[5]? arg[5][36] : 0;
  a016=(a016*a023);
  a608=(a428*a608);
  a016=(a016+a608);
  a139=(a139-a016);
  a058=(a058*a139);
  a427=(a427+a058);
  a052=(a052-a427);
  a051=(a051*a071);
  a072=(a072*a510);
  a051=(a051+a072);
  a052=(a052+a051);
  a082=(a082*a084);
  a085=(a085*a484);
  a082=(a082+a085);
  a052=(a052+a082);
  a081=(a081*a090);
  a091=(a091*a367);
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
  a133=(a133*a528);
  a113=(a113+a133);
  a052=(a052+a113);
  a120=(a120*a134);
  a135=(a135*a527);
  a120=(a120+a135);
  a052=(a052+a120);
  a127=(a127*a136);
  a137=(a137*a494);
  a127=(a127+a137);
  a052=(a052+a127);
  a140=(a140*a538);
  a006=(a006*a138);
  a140=(a140+a006);
  a140=(a033*a140);
  a429=(a429*a472);
  a140=(a140+a429);
  a052=(a052+a140);
  a142=(a142*a005);
  a145=(a145*a141);
  a142=(a142+a145);
  a033=(a033*a142);
  a430=(a430*a472);
  a033=(a033+a430);
  a052=(a052+a033);
  a162=(a162*a164);
  a165=(a165*a003);
  a162=(a162+a165);
  a275=(a275*a153);
  a153=(a428*a622);
  a165=(a015*a023);
  a153=(a153+a165);
  a216=(a216+a153);
  a216=(a216+a056);
  a056=(a276*a488);
  a153=(a022*a234);
  a056=(a056+a153);
  a216=(a216-a056);
  a167=(a167*a216);
  a275=(a275+a167);
  a162=(a162-a275);
  a161=(a161*a170);
  a171=(a171*a032);
  a161=(a161+a171);
  a162=(a162+a161);
  a178=(a178*a180);
  a181=(a181*a182);
  a178=(a178+a181);
  a162=(a162+a178);
  a177=(a177*a185);
  a186=(a186*a297);
  a177=(a177+a186);
  a162=(a162+a177);
  a193=(a193*a195);
  a196=(a196*a179);
  a193=(a193+a196);
  a162=(a162+a193);
  a192=(a192*a200);
  a201=(a201*a512);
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
  a426=(a426*a027);
  a231=(a231+a426);
  a162=(a162+a231);
  a233=(a233*a148);
  a235=(a235*a232);
  a233=(a233+a235);
  a155=(a155*a233);
  a432=(a432*a027);
  a155=(a155+a432);
  a162=(a162+a155);
  a155=(a052+a162);
  a045=(a045*a239);
  a254=(a254-a241);
  a254=(a254+a244);
  a240=(a240*a254);
  a045=(a045+a240);
  a155=(a155+a045);
  a269=(a258*a269);
  a296=(a296*a272);
  a269=(a269-a296);
  a258=(a258*a059);
  a280=(a280*a272);
  a258=(a258-a280);
  a269=(a269+a258);
  a155=(a155-a269);
  a350=(a350*a479);
  a246=(a246*a348);
  a350=(a350+a246);
  a350=(a347*a350);
  a344=(a344*a568);
  a350=(a350+a344);
  a353=(a353*a350);
  a353=(a353/a345);
  a434=(a434*a346);
  a353=(a353-a434);
  a347=(a347*a020);
  a349=(a349*a568);
  a347=(a347+a349);
  a347=(a347/a345);
  a435=(a435*a346);
  a347=(a347-a435);
  a353=(a353-a347);
  a155=(a155+a353);
  a404=(a404*a387);
  a388=(a388*a243);
  a404=(a404+a388);
  a411=(a411*a393);
  a400=(a400*a395);
  a411=(a411+a400);
  a404=(a404+a411);
  a408=(a408*a383);
  a410=(a410*a610);
  a408=(a408+a410);
  a404=(a404+a408);
  a423=(a423*a399);
  a416=(a416*a402);
  a423=(a423+a416);
  a404=(a404+a423);
  a420=(a420*a398);
  a422=(a422*a394);
  a420=(a420+a422);
  a404=(a404+a420);
  a404=(a404/a389);
  a580=(a580*a606);
  a404=(a404+a580);
  a155=(a155+a404);
  a580=arg[6]? arg[6][259] : 0;
  a606=(a238*a580);
  a389=(a438*a236);
  a606=(a606+a389);
  a155=(a155-a606);
  a155=(a155/a238);
  a433=(a433*a236);
  a155=(a155-a433);
  if (res[1]!=0) res[1][31]=a155;
  a155=(a014*a052);
  a433=(a424*a482);
  a155=(a155+a433);
  a433=(a342*a482);
  a236=(a014*a269);
  a433=(a433+a236);
  a433=(a155-a433);
  a236=(a256*a269);
  a238=(a342*a516);
  a236=(a236+a238);
  a433=(a433-a236);
  a236=(a022*a052);
  a238=(a424*a488);
  a236=(a236+a238);
  a433=(a433-a236);
  a236=(a022*a162);
  a238=(a431*a488);
  a236=(a236+a238);
  a433=(a433-a236);
  a269=(a022*a269);
  a342=(a342*a488);
  a269=(a269+a342);
  a433=(a433+a269);
  a269=arg[6]? arg[6][196] : 0;
  a342=(a026*a269);
  a236=(a441*a548);
  a342=(a342+a236);
  a066=(a066*a342);
  a442=(a442*a230);
  a066=(a066+a442);
  a433=(a433+a066);
  a433=(a433/a443);
  a066=arg[6]? arg[6][197] : 0;
  a440=(a440*a066);
  a433=(a433-a440);
  if (res[1]!=0) res[1][32]=a433;
  a433=(a022*a038);
  a440=(a057*a488);
  a433=(a433+a440);
  a440=(a022*a159);
  a442=(a166*a488);
  a440=(a440+a442);
  a433=(a433+a440);
  a440=(a022*a267);
  a442=(a285*a488);
  a440=(a440+a442);
  a433=(a433+a440);
  a440=(a014*a038);
  a442=(a057*a482);
  a440=(a440+a442);
  a433=(a433-a440);
  a482=(a285*a482);
  a014=(a014*a267);
  a482=(a482+a014);
  a433=(a433-a482);
  a256=(a256*a267);
  a285=(a285*a516);
  a256=(a256+a285);
  a433=(a433-a256);
  a276=(a276*a269);
  a441=(a441*a234);
  a276=(a276+a441);
  a026=(a026*a276);
  a446=(a446*a548);
  a026=(a026+a446);
  a433=(a433-a026);
  a433=(a433/a443);
  a444=(a444*a066);
  a433=(a433-a444);
  if (res[1]!=0) res[1][33]=a433;
  a447=(a447*a474);
  a474=arg[6]? arg[6][224] : 0;
  a060=(a060*a474);
  a447=(a447+a060);
  a449=(a449*a197);
  a197=arg[6]? arg[6][219] : 0;
  a011=(a011*a197);
  a449=(a449+a011);
  a011=(a159+a038);
  a011=(a011-a259);
  a011=(a363+a011);
  a449=(a449+a011);
  a447=(a447+a449);
  a447=(a447/a450);
  a449=arg[6]? arg[6][212] : 0;
  a448=(a448*a449);
  a447=(a447-a448);
  a447=(-a447);
  if (res[1]!=0) res[1][34]=a447;
  a451=(a451*a607);
  a607=arg[6]? arg[6][225] : 0;
  a425=(a425*a607);
  a451=(a451+a425);
  a453=(a453*a470);
  a470=arg[6]? arg[6][220] : 0;
  a041=(a041*a470);
  a453=(a453+a041);
  a580=(a450*a580);
  a438=(a438*a449);
  a580=(a580+a438);
  a438=(a162+a052);
  a438=(a353+a438);
  a438=(a404+a438);
  a580=(a580+a438);
  a453=(a453+a580);
  a451=(a451+a453);
  a451=(a451/a450);
  a452=(a452*a449);
  a451=(a451-a452);
  a451=(-a451);
  if (res[1]!=0) res[1][35]=a451;
  a451=(a015*a052);
  a452=(a424*a622);
  a451=(a451+a452);
  a452=(a015*a162);
  a449=(a431*a622);
  a452=(a452+a449);
  a451=(a451+a452);
  a452=(a436*a622);
  a449=(a015*a353);
  a452=(a452+a449);
  a451=(a451+a452);
  a452=(a437*a622);
  a449=(a015*a404);
  a452=(a452+a449);
  a451=(a451+a452);
  a451=(a451-a155);
  a439=(a439*a566);
  a566=arg[6]? arg[6][221] : 0;
  a048=(a048*a566);
  a439=(a439+a048);
  a451=(a451-a439);
  a455=(a455*a023);
  a023=arg[6]? arg[6][226] : 0;
  a428=(a428*a023);
  a455=(a455+a428);
  a451=(a451-a455);
  a455=(a436*a488);
  a428=(a022*a353);
  a455=(a455+a428);
  a451=(a451-a455);
  a455=(a437*a488);
  a428=(a022*a404);
  a455=(a455+a428);
  a451=(a451-a455);
  a451=(a451/a456);
  a456=arg[6]? arg[6][213] : 0;
  a454=(a454*a456);
  a451=(a451-a454);
  if (res[1]!=0) res[1][36]=a451;
  a052=(a043*a052);
  a424=(a424*a621);
  a052=(a052+a424);
  a424=arg[6]? arg[6][251] : 0;
  a052=(a052-a424);
  a162=(a043*a162);
  a431=(a431*a621);
  a162=(a162+a431);
  a052=(a052+a162);
  a436=(a436*a621);
  a353=(a043*a353);
  a436=(a436+a353);
  a052=(a052+a436);
  a437=(a437*a621);
  a043=(a043*a404);
  a437=(a437+a043);
  a052=(a052+a437);
  a437=(a018*a038);
  a043=(a057*a612);
  a437=(a437+a043);
  a052=(a052-a437);
  a437=(a018*a159);
  a043=(a166*a612);
  a437=(a437+a043);
  a052=(a052-a437);
  a437=(a354*a612);
  a043=(a018*a259);
  a437=(a437+a043);
  a052=(a052+a437);
  a612=(a392*a612);
  a018=(a018*a363);
  a612=(a612+a018);
  a052=(a052-a612);
  a459=(a459*a217);
  a217=arg[6]? arg[6][222] : 0;
  a019=(a019*a217);
  a459=(a459+a019);
  a052=(a052-a459);
  a460=(a460*a562);
  a562=arg[6]? arg[6][227] : 0;
  a064=(a064*a562);
  a460=(a460+a064);
  a052=(a052-a460);
  a052=(a052/a461);
  a461=arg[6]? arg[6][214] : 0;
  a457=(a457*a461);
  a052=(a052-a457);
  if (res[1]!=0) res[1][37]=a052;
  a052=(a354*a488);
  a457=(a022*a259);
  a052=(a052+a457);
  a440=(a440-a052);
  a488=(a392*a488);
  a022=(a022*a363);
  a488=(a488+a022);
  a440=(a440+a488);
  a038=(a015*a038);
  a057=(a057*a622);
  a038=(a038+a057);
  a440=(a440-a038);
  a159=(a015*a159);
  a166=(a166*a622);
  a159=(a159+a166);
  a440=(a440-a159);
  a354=(a354*a622);
  a259=(a015*a259);
  a354=(a354+a259);
  a440=(a440+a354);
  a392=(a392*a622);
  a015=(a015*a363);
  a392=(a392+a015);
  a440=(a440-a392);
  a462=(a462*a496);
  a496=arg[6]? arg[6][223] : 0;
  a013=(a013*a496);
  a462=(a462+a013);
  a440=(a440-a462);
  a463=(a463*a477);
  a477=arg[6]? arg[6][228] : 0;
  a062=(a062*a477);
  a463=(a463+a062);
  a440=(a440-a463);
  a440=(a440/a464);
  a464=arg[6]? arg[6][215] : 0;
  a445=(a445*a464);
  a440=(a440-a445);
  if (res[1]!=0) res[1][38]=a440;
  a458=(a458*a034);
  a424=(a248*a424);
  a458=(a458+a424);
  a458=(a458/a252);
  a465=(a465*a271);
  a458=(a458-a465);
  a279=(a279*a034);
  a268=(a268?a274:0);
  a268=(a268+a573);
  a273=(-a273);
  a295=(a295?a273:0);
  a268=(a268+a295);
  a268=(a268-a331);
  a248=(a248*a268);
  a279=(a279+a248);
  a250=(a250*a279);
  a338=(a338*a270);
  a250=(a250+a338);
  a250=(a250/a252);
  a278=(a278*a271);
  a250=(a250-a278);
  a458=(a458-a250);
  a458=(a458/a466);
  a466=arg[6]? arg[6][253] : 0;
  a286=(a286*a466);
  a458=(a458-a286);
  if (res[1]!=0) res[1][39]=a458;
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

/* outputs_tangent:(q[10],q_dot[10],time,parameters[66],dq[10x4],dq_dot[10x4],dparameters[65x4])->(y[114],dy[114x4]) */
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
  casadi_real a492, a493, a494, a495, a496, a497, a498, a499, a500, a501, a502, a503;
  casadi_real a504, a505, a506, a507, a508, a509, a510, a511, a512, a513, a514, a515;
  casadi_real a516, a517, a518, a519, a520, a521, a522, a523, a524, a525, a526, a527;
  casadi_real a528, a529, a530, a531, a532, a533, a534, a535, a536, a537, a538, a539;
  casadi_real a540, a541, a542, a543, a544, a545, a546, a547, a548, a549, a550, a551;
  casadi_real a552, a553, a554, a555, a556, a557, a558;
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
  a271=(a272*a024);
  a279=(a279+a271);
  a270=sin(a279);
  a269=(a157*a270);
  a152=(a152-a269);
  a269=(a042*a172);
  a036=(a036+a269);
  a154=cos(a154);
  a269=(a036*a154);
  a152=(a152-a269);
  a268=casadi_fmax(a007,a152);
  a267=(a007<a268);
  a266=arg[3]? arg[3][54] : 0;
  a265=arg[1]? arg[1][9] : 0;
  a264=(a265*a273);
  a263=(a264*a051);
  a263=(a263/a149);
  a191=(a055*a172);
  a053=(a053-a191);
  a191=(a053*a155);
  a280=(a263+a191);
  a281=(a145*a172);
  a140=(a140+a281);
  a281=(a140*a154);
  a280=(a280-a281);
  a282=(a266*a280);
  a282=(a267?a282:0);
  a283=arg[3]? arg[3][65] : 0;
  a284=casadi_fabs(a272);
  a285=(a283*a284);
  a285=(a285/a151);
  a285=(a007<a285);
  a286=arg[3]? arg[3][51] : 0;
  a287=arg[3]? arg[3][52] : 0;
  a288=(a287-a286);
  a289=(a007==a024);
  a290=-1.;
  a291=arg[3]? arg[3][53] : 0;
  a292=arg[3]? arg[3][57] : 0;
  a293=(a291-a292);
  a294=(a008*a149);
  a295=(a294*a022);
  a295=(a295*a024);
  a295=(a295/a151);
  a293=(a293+a295);
  a296=(a021*a149);
  a296=(a296*a022);
  a296=(a296*a024);
  a296=(a296/a151);
  a297=(a292+a296);
  a297=floor(a297);
  a293=(a293+a297);
  a298=9.9999999999999998e-201;
  a283=(a021*a283);
  a284=(a283*a284);
  a284=(a284/a151);
  a299=casadi_fmax(a298,a284);
  a300=casadi_fmin(a025,a299);
  a293=(a293/a300);
  a301=casadi_fmax(a290,a293);
  a302=casadi_fmin(a025,a301);
  a303=(2.*a302);
  a304=casadi_fabs(a302);
  a305=(a304*a302);
  a303=(a303-a305);
  a305=casadi_fmax(a007,a303);
  a306=(a295-a292);
  a306=(a306+a297);
  a306=(a306/a300);
  a307=casadi_fmax(a290,a306);
  a308=casadi_fmin(a025,a307);
  a309=(2.*a308);
  a310=casadi_fabs(a308);
  a311=(a310*a308);
  a309=(a309-a311);
  a311=casadi_fmax(a007,a309);
  a312=(a025-a292);
  a312=(a312+a295);
  a312=(a312+a297);
  a312=(a312/a300);
  a313=casadi_fmax(a290,a312);
  a314=casadi_fmin(a025,a313);
  a315=(2.*a314);
  a316=casadi_fabs(a314);
  a317=(a316*a314);
  a315=(a315-a317);
  a317=casadi_fmax(a007,a315);
  a311=(a311+a317);
  a317=(a290-a292);
  a317=(a317+a295);
  a317=(a317+a297);
  a317=(a317/a300);
  a318=casadi_fmax(a290,a317);
  a319=casadi_fmin(a025,a318);
  a320=(2.*a319);
  a321=casadi_fabs(a319);
  a322=(a321*a319);
  a320=(a320-a322);
  a322=casadi_fmax(a007,a320);
  a311=(a311+a322);
  a305=(a305-a311);
  a311=(a290+a291);
  a311=(a311-a292);
  a311=(a311+a295);
  a311=(a311+a297);
  a311=(a311/a300);
  a322=casadi_fmax(a290,a311);
  a323=casadi_fmin(a025,a322);
  a324=(2.*a323);
  a325=casadi_fabs(a323);
  a326=(a325*a323);
  a324=(a324-a326);
  a326=casadi_fmax(a007,a324);
  a305=(a305+a326);
  a326=-2.;
  a326=(a326+a291);
  a326=(a326-a292);
  a326=(a326+a295);
  a326=(a326+a297);
  a326=(a326/a300);
  a295=casadi_fmax(a290,a326);
  a327=casadi_fmin(a025,a295);
  a328=(2.*a327);
  a329=casadi_fabs(a327);
  a330=(a329*a327);
  a328=(a328-a330);
  a330=casadi_fmax(a007,a328);
  a305=(a305+a330);
  a305=(a289?a305:0);
  a330=(!a289);
  a331=(a021*a310);
  a332=(a331*a308);
  a333=(a308+a314);
  a333=(a333+a319);
  a332=(a332-a333);
  a333=(a021*a316);
  a334=(a333*a314);
  a332=(a332+a334);
  a334=(a021*a321);
  a335=(a334*a319);
  a332=(a332+a335);
  a335=(a008*a304);
  a336=(a335*a302);
  a332=(a332+a336);
  a336=(a008*a325);
  a337=(a336*a323);
  a332=(a332+a337);
  a337=(a008*a329);
  a338=(a337*a327);
  a332=(a332+a338);
  a332=(a332+a302);
  a332=(a332+a323);
  a332=(a332+a327);
  a332=(a330?a332:0);
  a305=(a305+a332);
  a332=(a288*a305);
  a332=(a286+a332);
  a332=(a285?a332:0);
  a338=(!a285);
  a292=(a025+a292);
  a292=(a292-a297);
  a292=(a292+a296);
  a292=(a292<a291);
  a287=(a292?a287:0);
  a291=(!a292);
  a286=(a291?a286:0);
  a287=(a287+a286);
  a287=(a338?a287:0);
  a332=(a332+a287);
  a287=(a268*a332);
  a282=(a282+a287);
  a150=(a150+a153);
  a150=(a150+a148);
  a150=(a156-a150);
  a150=(a150+a269);
  a153=arg[3]? arg[3][62] : 0;
  a287=arg[3]? arg[3][63] : 0;
  a287=(a287+a271);
  a271=sin(a287);
  a286=(a153*a271);
  a150=(a150-a286);
  a286=casadi_fmax(a007,a150);
  a296=(a007<a286);
  a191=(a191-a263);
  a191=(a191+a281);
  a281=(a266*a191);
  a281=(-a281);
  a281=(a296?a281:0);
  a282=(a282+a281);
  a281=(a286*a332);
  a282=(a282-a281);
  if (res[0]!=0) res[0][88]=a282;
  if (res[0]!=0) res[0][89]=a332;
  a156=(a148+a156);
  a156=(a156-a269);
  if (res[0]!=0) res[0][90]=a156;
  a156=arg[3]? arg[3][0] : 0;
  a269=(a156*a163);
  a282=(a012-a015);
  a281=(a016*a282);
  a011=(a011+a281);
  a281=(a011-a019);
  a297=arg[3]? arg[3][7] : 0;
  a339=arg[3]? arg[3][8] : 0;
  a340=(a022*a024);
  a339=(a339+a340);
  a340=sin(a339);
  a341=(a297*a340);
  a281=(a281+a341);
  a342=(a269*a281);
  if (res[0]!=0) res[0][91]=a342;
  a342=(a038*a282);
  a343=(a037-a342);
  a339=cos(a339);
  a344=(a297*a339);
  a343=(a343+a344);
  a345=(a269*a343);
  if (res[0]!=0) res[0][92]=a345;
  if (res[0]!=0) res[0][93]=a281;
  if (res[0]!=0) res[0][94]=a343;
  a345=casadi_sq(a281);
  a346=casadi_sq(a343);
  a345=(a345+a346);
  a345=sqrt(a345);
  if (res[0]!=0) res[0][95]=a345;
  a346=arg[3]? arg[3][9] : 0;
  a347=(a346-a345);
  if (res[0]!=0) res[0][96]=a347;
  a347=arg[3]? arg[3][64] : 0;
  a348=(a347*a156);
  a349=(a348*a345);
  a350=(a349*a340);
  if (res[0]!=0) res[0][97]=a350;
  a350=arg[3]? arg[3][10] : 0;
  a350=(a151*a350);
  a351=arg[3]? arg[3][11] : 0;
  a352=(a350*a351);
  a353=arg[3]? arg[3][12] : 0;
  a354=casadi_sq(a353);
  a355=(a352*a354);
  a356=arg[3]? arg[3][14] : 0;
  a355=(a355/a356);
  a357=4.;
  a358=(a355/a357);
  a359=(a356/a346);
  a360=casadi_sq(a359);
  a361=9.0249999999999997e-01;
  a011=(a011+a341);
  a011=(a011-a019);
  a019=casadi_sq(a011);
  a037=(a037+a344);
  a037=(a037-a342);
  a342=casadi_sq(a037);
  a019=(a019+a342);
  a342=casadi_sq(a346);
  a344=(a019/a342);
  a341=(a361*a344);
  a362=casadi_fmax(a361,a344);
  a341=(a341/a362);
  a363=(a025-a341);
  a360=(a360/a363);
  a364=sqrt(a363);
  a365=(a025+a364);
  a366=(a360/a365);
  a367=(1./a365);
  a368=casadi_sq(a367);
  a369=(a341*a368);
  a370=casadi_sq(a369);
  a371=(a369+a370);
  a372=(a370*a369);
  a371=(a371+a372);
  a373=(a372*a369);
  a371=(a371+a373);
  a374=(a373*a369);
  a371=(a371+a374);
  a375=(a374*a369);
  a376=(a371+a375);
  a377=(a375*a369);
  a376=(a376+a377);
  a378=(a377*a369);
  a379=(a376+a378);
  a380=(a378*a369);
  a379=(a379+a380);
  a379=(a357*a379);
  a379=(a357+a379);
  a380=(a366*a379);
  a381=(a358*a380);
  a382=9.4999999999999996e-01;
  a383=sqrt(a362);
  a382=(a382/a383);
  a384=(a382*a011);
  a384=(a384/a346);
  a385=(a381*a384);
  a386=8.;
  a387=(a355/a386);
  a388=(a368/a365);
  a389=(a360*a388);
  a376=(a357*a376);
  a386=(a386+a376);
  a376=(a389*a386);
  a390=(a387*a376);
  a391=arg[3]? arg[3][13] : 0;
  a391=(2.*a391);
  a392=cos(a391);
  a393=(a390*a392);
  a394=(2.*a022);
  a395=(a394*a024);
  a395=(2.*a395);
  a396=sin(a395);
  a397=(a382*a037);
  a397=(a397/a346);
  a398=casadi_sq(a397);
  a399=casadi_sq(a384);
  a398=(a398-a399);
  a399=(a398*a397);
  a400=(a397*a384);
  a400=(2.*a400);
  a401=(a400*a384);
  a399=(a399-a401);
  a401=(a396*a399);
  a395=cos(a395);
  a402=(a398*a384);
  a403=(a400*a397);
  a402=(a402+a403);
  a403=(a395*a402);
  a401=(a401-a403);
  a403=(a393*a401);
  a385=(a385+a403);
  a391=sin(a391);
  a403=(a390*a391);
  a404=(a395*a399);
  a405=(a396*a402);
  a404=(a404+a405);
  a405=(a403*a404);
  a385=(a385-a405);
  a405=casadi_sq(a368);
  a405=(a405/a365);
  a406=(a360*a405);
  a407=12.;
  a371=(a357*a371);
  a407=(a407+a371);
  a371=(a406*a407);
  a408=(a387*a371);
  a409=(a408*a392);
  a410=(a399*a397);
  a411=(a402*a384);
  a410=(a410-a411);
  a411=(a410*a397);
  a412=(a399*a384);
  a413=(a402*a397);
  a412=(a412+a413);
  a413=(a412*a384);
  a411=(a411-a413);
  a413=(a396*a411);
  a414=(a410*a384);
  a415=(a412*a397);
  a414=(a414+a415);
  a415=(a395*a414);
  a413=(a413-a415);
  a415=(a409*a413);
  a385=(a385-a415);
  a415=(a408*a391);
  a416=(a395*a411);
  a417=(a396*a414);
  a416=(a416+a417);
  a417=(a415*a416);
  a385=(a385+a417);
  a385=(a385/a382);
  if (res[0]!=0) res[0][98]=a385;
  a417=(a381*a397);
  a418=(a393*a404);
  a417=(a417+a418);
  a418=(a403*a401);
  a417=(a417+a418);
  a418=(a409*a416);
  a417=(a417+a418);
  a418=(a415*a413);
  a417=(a417+a418);
  a417=(a417/a382);
  if (res[0]!=0) res[0][99]=a417;
  a418=sqrt(a344);
  a419=(a382*a418);
  a420=(a381*a419);
  a420=(a420/a382);
  if (res[0]!=0) res[0][100]=a420;
  a421=casadi_sq(a419);
  a422=(a419*a421);
  a423=(a393*a422);
  a423=(a423/a382);
  if (res[0]!=0) res[0][101]=a423;
  a424=(a403*a422);
  a424=(a424/a382);
  if (res[0]!=0) res[0][102]=a424;
  a425=casadi_sq(a421);
  a426=(a419*a425);
  a427=(a409*a426);
  a427=(a427/a382);
  if (res[0]!=0) res[0][103]=a427;
  a428=(a415*a426);
  a428=(a428/a382);
  if (res[0]!=0) res[0][104]=a428;
  a429=arg[3]? arg[3][15] : 0;
  a430=(a011*a429);
  a431=casadi_fmax(a342,a019);
  a431=sqrt(a431);
  a432=(a431-a346);
  a433=casadi_fmax(a007,a432);
  a434=(a430*a433);
  a434=(a434/a431);
  a435=(a037*a429);
  a436=arg[3]? arg[3][16] : 0;
  a437=(a435*a436);
  a438=(a437*a433);
  a439=casadi_sign(a022);
  a438=(a438*a439);
  a438=(a438/a431);
  a440=(a434+a438);
  a440=(-a440);
  if (res[0]!=0) res[0][105]=a440;
  a440=(a430*a436);
  a441=(a440*a433);
  a441=(a441*a439);
  a441=(a441/a431);
  a442=(a435*a433);
  a442=(a442/a431);
  a443=(a441-a442);
  if (res[0]!=0) res[0][106]=a443;
  a443=(a429*a433);
  if (res[0]!=0) res[0][107]=a443;
  if (res[0]!=0) res[0][108]=a010;
  if (res[0]!=0) res[0][109]=a036;
  if (res[0]!=0) res[0][110]=a014;
  if (res[0]!=0) res[0][111]=a039;
  if (res[0]!=0) res[0][112]=a174;
  if (res[0]!=0) res[0][113]=a041;
  a443=arg[6]? arg[6][46] : 0;
  a444=(a000*a443);
  a445=(a005*a444);
  a446=-1.1111111111111116e-01;
  a003=pow(a003,a446);
  a003=(a004*a003);
  a447=arg[6]? arg[6][37] : 0;
  a447=(a003*a447);
  a448=(a002*a447);
  a445=(a445+a448);
  a448=(a049*a445);
  a449=1.1111111111111116e-01;
  a047=pow(a047,a449);
  a047=(a048*a047);
  a450=(a007<=a035);
  a035=(a035<=a007);
  a035=(a035+a450);
  a450=(a450/a035);
  a035=arg[6]? arg[6][34] : 0;
  a035=(a008*a035);
  a451=arg[4]? arg[4][0] : 0;
  a452=arg[4]? arg[4][4] : 0;
  a452=(a451-a452);
  a453=arg[6]? arg[6][5] : 0;
  a454=(a013*a453);
  a455=arg[4]? arg[4][3] : 0;
  a456=(a012*a455);
  a454=(a454+a456);
  a454=(a452+a454);
  a456=arg[6]? arg[6][23] : 0;
  a457=(a016*a456);
  a458=arg[4]? arg[4][8] : 0;
  a459=(a015*a458);
  a457=(a457+a459);
  a454=(a454-a457);
  a457=arg[6]? arg[6][22] : 0;
  a459=(a018*a457);
  a460=arg[4]? arg[4][7] : 0;
  a461=(a017*a460);
  a459=(a459+a461);
  a454=(a454-a459);
  a461=(a034*a454);
  a462=arg[6]? arg[6][3] : 0;
  a463=(a021*a462);
  a463=(a024*a463);
  a464=(a028*a463);
  a465=arg[6]? arg[6][35] : 0;
  a465=(a465/a027);
  a026=(a026/a027);
  a466=arg[6]? arg[6][36] : 0;
  a467=(a026*a466);
  a465=(a465-a467);
  a467=(a023*a465);
  a464=(a464-a467);
  a467=(a030*a464);
  a468=(a032*a467);
  a464=(a029*a464);
  a469=(a020*a464);
  a470=(a468-a469);
  a471=(a014*a470);
  a461=(a461+a471);
  a461=(a035+a461);
  a471=arg[4]? arg[4][1] : 0;
  a472=arg[4]? arg[4][5] : 0;
  a472=(a471-a472);
  a473=(a038*a456);
  a474=arg[4]? arg[4][6] : 0;
  a475=(a015*a474);
  a473=(a473+a475);
  a473=(a472+a473);
  a475=arg[6]? arg[6][21] : 0;
  a476=(a018*a475);
  a460=(a040*a460);
  a476=(a476+a460);
  a473=(a473+a476);
  a460=(a042*a453);
  a477=arg[4]? arg[4][2] : 0;
  a478=(a012*a477);
  a460=(a460+a478);
  a473=(a473-a460);
  a460=(a046*a473);
  a478=(a044*a467);
  a479=(a032*a464);
  a480=(a478-a479);
  a481=(a039*a480);
  a460=(a460+a481);
  a461=(a461+a460);
  a461=(a450*a461);
  a461=(a047*a461);
  a460=(a006*a461);
  a448=(a448+a460);
  a460=(a034*a448);
  a470=(a050*a470);
  a460=(a460+a470);
  a470=arg[6]? arg[6][39] : 0;
  a481=(a056*a470);
  a482=arg[5]? arg[5][0] : 0;
  a483=arg[5]? arg[5][4] : 0;
  a483=(a482-a483);
  a484=(a055*a453);
  a485=arg[5]? arg[5][3] : 0;
  a486=(a012*a485);
  a484=(a484+a486);
  a484=(a483+a484);
  a486=(a057*a456);
  a487=arg[5]? arg[5][8] : 0;
  a488=(a015*a487);
  a486=(a486+a488);
  a484=(a484-a486);
  a457=(a058*a457);
  a486=arg[5]? arg[5][7] : 0;
  a488=(a017*a486);
  a457=(a457+a488);
  a484=(a484-a457);
  a484=(a052*a484);
  a481=(a481+a484);
  a460=(a460-a481);
  a481=(a064*a445);
  a063=pow(a063,a449);
  a063=(a048*a063);
  a484=(a007<=a062);
  a062=(a062<=a007);
  a062=(a062+a484);
  a484=(a484/a062);
  a062=(a031*a454);
  a488=(a060*a467);
  a469=(a488-a469);
  a489=(a014*a469);
  a062=(a062+a489);
  a062=(a035+a062);
  a489=(a045*a473);
  a478=(a478+a479);
  a490=(a039*a478);
  a489=(a489+a490);
  a062=(a062+a489);
  a062=(a484*a062);
  a062=(a063*a062);
  a489=(a006*a062);
  a481=(a481+a489);
  a489=(a031*a481);
  a469=(a065*a469);
  a489=(a489+a469);
  a460=(a460+a489);
  a489=(a077*a445);
  a076=pow(a076,a449);
  a076=(a048*a076);
  a469=(a007<=a071);
  a071=(a071<=a007);
  a071=(a071+a469);
  a469=(a469/a071);
  a071=(a070*a454);
  a490=(a068*a467);
  a491=(a066*a464);
  a492=(a490-a491);
  a493=(a014*a492);
  a071=(a071+a493);
  a071=(a035+a071);
  a493=(a075*a473);
  a494=(a073*a467);
  a495=(a068*a464);
  a496=(a494-a495);
  a497=(a039*a496);
  a493=(a493+a497);
  a071=(a071+a493);
  a071=(a469*a071);
  a071=(a076*a071);
  a493=(a006*a071);
  a489=(a489+a493);
  a493=(a070*a489);
  a492=(a078*a492);
  a493=(a493+a492);
  a460=(a460+a493);
  a493=(a083*a445);
  a082=pow(a082,a449);
  a082=(a048*a082);
  a492=(a007<=a081);
  a081=(a081<=a007);
  a081=(a081+a492);
  a492=(a492/a081);
  a081=(a067*a454);
  a497=(a079*a467);
  a491=(a497-a491);
  a498=(a014*a491);
  a081=(a081+a498);
  a081=(a035+a081);
  a498=(a074*a473);
  a494=(a494+a495);
  a499=(a039*a494);
  a498=(a498+a499);
  a081=(a081+a498);
  a081=(a492*a081);
  a081=(a082*a081);
  a498=(a006*a081);
  a493=(a493+a498);
  a498=(a067*a493);
  a491=(a084*a491);
  a498=(a498+a491);
  a460=(a460+a498);
  a498=(a096*a445);
  a095=pow(a095,a449);
  a095=(a048*a095);
  a491=(a007<=a090);
  a090=(a090<=a007);
  a090=(a090+a491);
  a491=(a491/a090);
  a090=(a089*a454);
  a499=(a087*a467);
  a500=(a085*a464);
  a501=(a499-a500);
  a502=(a014*a501);
  a090=(a090+a502);
  a090=(a035+a090);
  a502=(a094*a473);
  a503=(a092*a467);
  a504=(a087*a464);
  a505=(a503-a504);
  a506=(a039*a505);
  a502=(a502+a506);
  a090=(a090+a502);
  a090=(a491*a090);
  a090=(a095*a090);
  a502=(a006*a090);
  a498=(a498+a502);
  a502=(a089*a498);
  a501=(a097*a501);
  a502=(a502+a501);
  a460=(a460+a502);
  a502=(a102*a445);
  a101=pow(a101,a449);
  a101=(a048*a101);
  a501=(a007<=a100);
  a100=(a100<=a007);
  a100=(a100+a501);
  a501=(a501/a100);
  a100=(a086*a454);
  a506=(a098*a467);
  a500=(a506-a500);
  a507=(a014*a500);
  a100=(a100+a507);
  a100=(a035+a100);
  a507=(a093*a473);
  a503=(a503+a504);
  a508=(a039*a503);
  a507=(a507+a508);
  a100=(a100+a507);
  a100=(a501*a100);
  a100=(a101*a100);
  a507=(a006*a100);
  a502=(a502+a507);
  a507=(a086*a502);
  a500=(a103*a500);
  a507=(a507+a500);
  a460=(a460+a507);
  a507=(a109*a445);
  a108=pow(a108,a449);
  a108=(a048*a108);
  a500=(a007<=a105);
  a105=(a105<=a007);
  a105=(a105+a500);
  a500=(a500/a105);
  a105=(a033*a454);
  a508=(a044*a464);
  a468=(a468-a508);
  a509=(a014*a468);
  a105=(a105+a509);
  a105=(a035+a105);
  a509=(a107*a473);
  a510=(a020*a467);
  a511=(a510-a479);
  a512=(a039*a511);
  a509=(a509+a512);
  a105=(a105+a509);
  a105=(a500*a105);
  a105=(a108*a105);
  a509=(a006*a105);
  a507=(a507+a509);
  a509=(a033*a507);
  a468=(a110*a468);
  a509=(a509+a468);
  a460=(a460+a509);
  a509=(a116*a445);
  a115=pow(a115,a449);
  a115=(a048*a115);
  a468=(a007<=a112);
  a112=(a112<=a007);
  a112=(a112+a468);
  a468=(a468/a112);
  a112=(a069*a454);
  a512=(a073*a464);
  a490=(a490-a512);
  a513=(a014*a490);
  a112=(a112+a513);
  a112=(a035+a112);
  a513=(a114*a473);
  a514=(a066*a467);
  a515=(a514-a495);
  a516=(a039*a515);
  a513=(a513+a516);
  a112=(a112+a513);
  a112=(a468*a112);
  a112=(a115*a112);
  a513=(a006*a112);
  a509=(a509+a513);
  a513=(a069*a509);
  a490=(a117*a490);
  a513=(a513+a490);
  a460=(a460+a513);
  a513=(a123*a445);
  a122=pow(a122,a449);
  a122=(a048*a122);
  a490=(a007<=a119);
  a119=(a119<=a007);
  a119=(a119+a490);
  a490=(a490/a119);
  a119=(a088*a454);
  a516=(a092*a464);
  a499=(a499-a516);
  a517=(a014*a499);
  a119=(a119+a517);
  a119=(a035+a119);
  a517=(a121*a473);
  a518=(a085*a467);
  a519=(a518-a504);
  a520=(a039*a519);
  a517=(a517+a520);
  a119=(a119+a517);
  a119=(a490*a119);
  a119=(a122*a119);
  a517=(a006*a119);
  a513=(a513+a517);
  a517=(a088*a513);
  a499=(a124*a499);
  a517=(a517+a499);
  a460=(a460+a517);
  a517=(a125*a445);
  a043=pow(a043,a449);
  a043=(a048*a043);
  a499=(a007<=a061);
  a061=(a061<=a007);
  a061=(a061+a499);
  a499=(a499/a061);
  a061=(a104*a454);
  a488=(a488-a508);
  a508=(a014*a488);
  a061=(a061+a508);
  a061=(a035+a061);
  a508=(a106*a473);
  a510=(a510+a479);
  a479=(a039*a510);
  a508=(a508+a479);
  a061=(a061+a508);
  a061=(a499*a061);
  a061=(a043*a061);
  a508=(a006*a061);
  a517=(a517+a508);
  a508=(a104*a517);
  a488=(a126*a488);
  a508=(a508+a488);
  a460=(a460+a508);
  a508=(a127*a445);
  a072=pow(a072,a449);
  a072=(a048*a072);
  a488=(a007<=a080);
  a080=(a080<=a007);
  a080=(a080+a488);
  a488=(a488/a080);
  a080=(a111*a454);
  a497=(a497-a512);
  a512=(a014*a497);
  a080=(a080+a512);
  a080=(a035+a080);
  a512=(a113*a473);
  a514=(a514+a495);
  a495=(a039*a514);
  a512=(a512+a495);
  a080=(a080+a512);
  a080=(a488*a080);
  a080=(a072*a080);
  a512=(a006*a080);
  a508=(a508+a512);
  a512=(a111*a508);
  a497=(a128*a497);
  a512=(a512+a497);
  a460=(a460+a512);
  a512=(a129*a445);
  a091=pow(a091,a449);
  a091=(a048*a091);
  a497=(a007<=a099);
  a099=(a099<=a007);
  a099=(a099+a497);
  a497=(a497/a099);
  a099=(a118*a454);
  a506=(a506-a516);
  a516=(a014*a506);
  a099=(a099+a516);
  a099=(a035+a099);
  a516=(a120*a473);
  a518=(a518+a504);
  a504=(a039*a518);
  a516=(a516+a504);
  a099=(a099+a516);
  a099=(a497*a099);
  a099=(a091*a099);
  a516=(a006*a099);
  a512=(a512+a516);
  a516=(a118*a512);
  a506=(a130*a506);
  a516=(a516+a506);
  a460=(a460+a516);
  a516=(a135*a445);
  a134=pow(a134,a449);
  a134=(a048*a134);
  a506=(a007<=a132);
  a132=(a132<=a007);
  a132=(a132+a506);
  a506=(a506/a132);
  a132=(a030*a454);
  a504=(a014*a464);
  a132=(a132-a504);
  a504=(a035+a132);
  a495=(a029*a473);
  a479=(a039*a467);
  a495=(a495+a479);
  a504=(a504-a495);
  a504=(a506*a504);
  a504=(a134*a504);
  a479=(a006*a504);
  a516=(a516+a479);
  a516=(a030*a516);
  a479=(a136*a464);
  a516=(a516-a479);
  a460=(a460+a516);
  a443=(a137*a443);
  a516=(a005*a443);
  a447=(a001*a447);
  a516=(a516+a447);
  a447=(a133*a516);
  a131=pow(a131,a449);
  a131=(a048*a131);
  a479=(a007<=a009);
  a009=(a009<=a007);
  a009=(a009+a479);
  a479=(a479/a009);
  a035=(a035+a495);
  a035=(a035-a132);
  a035=(a479*a035);
  a035=(a131*a035);
  a132=(a138*a035);
  a447=(a447+a132);
  a132=(a030*a447);
  a464=(a139*a464);
  a132=(a132-a464);
  a460=(a460+a132);
  if (res[1]!=0) res[1][0]=a460;
  a448=(a046*a448);
  a480=(a050*a480);
  a448=(a448+a480);
  a470=(a143*a470);
  a480=arg[5]? arg[5][1] : 0;
  a460=arg[5]? arg[5][5] : 0;
  a460=(a480-a460);
  a132=(a142*a456);
  a464=arg[5]? arg[5][6] : 0;
  a495=(a015*a464);
  a132=(a132+a495);
  a132=(a460+a132);
  a475=(a058*a475);
  a486=(a040*a486);
  a475=(a475+a486);
  a132=(a132+a475);
  a486=(a145*a453);
  a495=arg[5]? arg[5][2] : 0;
  a009=(a012*a495);
  a486=(a486+a009);
  a132=(a132-a486);
  a132=(a052*a132);
  a470=(a470+a132);
  a448=(a448-a470);
  a481=(a045*a481);
  a478=(a065*a478);
  a481=(a481+a478);
  a448=(a448+a481);
  a489=(a075*a489);
  a496=(a078*a496);
  a489=(a489+a496);
  a448=(a448+a489);
  a493=(a074*a493);
  a494=(a084*a494);
  a493=(a493+a494);
  a448=(a448+a493);
  a498=(a094*a498);
  a505=(a097*a505);
  a498=(a498+a505);
  a448=(a448+a498);
  a502=(a093*a502);
  a503=(a103*a503);
  a502=(a502+a503);
  a448=(a448+a502);
  a507=(a107*a507);
  a511=(a110*a511);
  a507=(a507+a511);
  a448=(a448+a507);
  a509=(a114*a509);
  a515=(a117*a515);
  a509=(a509+a515);
  a448=(a448+a509);
  a513=(a121*a513);
  a519=(a124*a519);
  a513=(a513+a519);
  a448=(a448+a513);
  a517=(a106*a517);
  a510=(a126*a510);
  a517=(a517+a510);
  a448=(a448+a517);
  a508=(a113*a508);
  a514=(a128*a514);
  a508=(a508+a514);
  a448=(a448+a508);
  a512=(a120*a512);
  a518=(a130*a518);
  a512=(a512+a518);
  a448=(a448+a512);
  a445=(a133*a445);
  a035=(a006*a035);
  a445=(a445+a035);
  a445=(a029*a445);
  a035=(a146*a467);
  a445=(a445+a035);
  a448=(a448+a445);
  a445=(a135*a516);
  a504=(a138*a504);
  a445=(a445+a504);
  a504=(a029*a445);
  a467=(a147*a467);
  a504=(a504+a467);
  a448=(a448+a504);
  if (res[1]!=0) res[1][1]=a448;
  if (res[1]!=0) res[1][2]=a445;
  a448=(a049*a516);
  a461=(a138*a461);
  a448=(a448+a461);
  if (res[1]!=0) res[1][3]=a448;
  a461=(a077*a516);
  a071=(a138*a071);
  a461=(a461+a071);
  if (res[1]!=0) res[1][4]=a461;
  a071=(a096*a516);
  a090=(a138*a090);
  a071=(a071+a090);
  if (res[1]!=0) res[1][5]=a071;
  a090=(a123*a516);
  a119=(a138*a119);
  a090=(a090+a119);
  if (res[1]!=0) res[1][6]=a090;
  a119=(a116*a516);
  a112=(a138*a112);
  a119=(a119+a112);
  if (res[1]!=0) res[1][7]=a119;
  a112=(a109*a516);
  a105=(a138*a105);
  a112=(a112+a105);
  if (res[1]!=0) res[1][8]=a112;
  if (res[1]!=0) res[1][9]=a447;
  a105=(a125*a516);
  a061=(a138*a061);
  a105=(a105+a061);
  if (res[1]!=0) res[1][10]=a105;
  a061=(a127*a516);
  a080=(a138*a080);
  a061=(a061+a080);
  if (res[1]!=0) res[1][11]=a061;
  a080=(a129*a516);
  a099=(a138*a099);
  a080=(a080+a099);
  if (res[1]!=0) res[1][12]=a080;
  a099=(a102*a516);
  a100=(a138*a100);
  a099=(a099+a100);
  if (res[1]!=0) res[1][13]=a099;
  a100=(a083*a516);
  a081=(a138*a081);
  a100=(a100+a081);
  if (res[1]!=0) res[1][14]=a100;
  a516=(a064*a516);
  a062=(a138*a062);
  a516=(a516+a062);
  if (res[1]!=0) res[1][15]=a516;
  a466=(a159*a466);
  a466=(a161*a466);
  a062=arg[6]? arg[6][38] : 0;
  a062=(a160*a062);
  a466=(a466+a062);
  a466=(a163*a466);
  a062=(a394*a462);
  a081=(a162*a062);
  a466=(a466+a081);
  a466=(a165*a466);
  a081=(2.*a028);
  a504=(a081*a465);
  a504=(a164*a504);
  a466=(a466-a504);
  a445=(a445+a466);
  if (res[1]!=0) res[1][16]=a445;
  a448=(a448+a466);
  if (res[1]!=0) res[1][17]=a448;
  a461=(a461+a466);
  if (res[1]!=0) res[1][18]=a461;
  a071=(a071+a466);
  if (res[1]!=0) res[1][19]=a071;
  a090=(a090+a466);
  if (res[1]!=0) res[1][20]=a090;
  a119=(a119+a466);
  if (res[1]!=0) res[1][21]=a119;
  a112=(a112+a466);
  if (res[1]!=0) res[1][22]=a112;
  a447=(a447+a466);
  if (res[1]!=0) res[1][23]=a447;
  a105=(a105+a466);
  if (res[1]!=0) res[1][24]=a105;
  a061=(a061+a466);
  if (res[1]!=0) res[1][25]=a061;
  a080=(a080+a466);
  if (res[1]!=0) res[1][26]=a080;
  a099=(a099+a466);
  if (res[1]!=0) res[1][27]=a099;
  a100=(a100+a466);
  if (res[1]!=0) res[1][28]=a100;
  a516=(a516+a466);
  if (res[1]!=0) res[1][29]=a516;
  a516=(a008*a462);
  a516=(a024*a516);
  a466=(a028*a516);
  a465=(a158*a465);
  a466=(a466-a465);
  if (res[1]!=0) res[1][30]=a466;
  if (res[1]!=0) res[1][31]=a466;
  if (res[1]!=0) res[1][32]=a466;
  if (res[1]!=0) res[1][33]=a466;
  if (res[1]!=0) res[1][34]=a466;
  if (res[1]!=0) res[1][35]=a466;
  if (res[1]!=0) res[1][36]=a466;
  if (res[1]!=0) res[1][37]=a466;
  if (res[1]!=0) res[1][38]=a466;
  if (res[1]!=0) res[1][39]=a466;
  if (res[1]!=0) res[1][40]=a466;
  if (res[1]!=0) res[1][41]=a466;
  if (res[1]!=0) res[1][42]=a466;
  if (res[1]!=0) res[1][43]=a466;
  a444=(a169*a444);
  a166=pow(a166,a446);
  a004=(a004*a166);
  a166=arg[6]? arg[6][43] : 0;
  a166=(a004*a166);
  a446=(a002*a166);
  a444=(a444+a446);
  a446=(a189*a444);
  a188=pow(a188,a449);
  a188=(a048*a188);
  a466=(a007<=a184);
  a184=(a184<=a007);
  a184=(a184+a466);
  a466=(a466/a184);
  a184=arg[6]? arg[6][40] : 0;
  a184=(a008*a184);
  a465=(a173*a458);
  a100=arg[6]? arg[6][4] : 0;
  a099=(a100-a456);
  a080=(a016*a099);
  a465=(a465+a080);
  a465=(a452+a465);
  a465=(a465-a459);
  a080=(a175*a455);
  a061=(a100-a453);
  a105=(a013*a061);
  a080=(a080+a105);
  a465=(a465-a080);
  a080=(a183*a465);
  a463=(a178*a463);
  a105=arg[6]? arg[6][41] : 0;
  a105=(a105/a177);
  a176=(a176/a177);
  a447=arg[6]? arg[6][42] : 0;
  a112=(a176*a447);
  a105=(a105-a112);
  a112=(a023*a105);
  a463=(a463-a112);
  a112=(a180*a463);
  a119=(a032*a112);
  a463=(a179*a463);
  a090=(a020*a463);
  a071=(a119-a090);
  a461=(a174*a071);
  a080=(a080+a461);
  a080=(a184+a080);
  a472=(a472+a476);
  a476=(a175*a477);
  a461=(a042*a061);
  a476=(a476+a461);
  a476=(a472+a476);
  a461=(a173*a474);
  a448=(a038*a099);
  a461=(a461+a448);
  a476=(a476-a461);
  a461=(a187*a476);
  a448=(a044*a112);
  a445=(a032*a463);
  a504=(a448-a445);
  a467=(a041*a504);
  a461=(a461+a467);
  a080=(a080+a461);
  a080=(a466*a080);
  a080=(a188*a080);
  a461=(a170*a080);
  a446=(a446+a461);
  a461=(a183*a446);
  a071=(a190*a071);
  a461=(a461+a071);
  a071=arg[6]? arg[6][45] : 0;
  a467=(a054*a071);
  a487=(a173*a487);
  a035=(a057*a099);
  a487=(a487+a035);
  a483=(a483+a487);
  a483=(a483-a457);
  a457=(a175*a485);
  a487=(a055*a061);
  a457=(a457+a487);
  a483=(a483-a457);
  a483=(a192*a483);
  a467=(a467+a483);
  a461=(a461-a467);
  a467=(a195*a444);
  a194=pow(a194,a449);
  a194=(a048*a194);
  a483=(a007<=a193);
  a193=(a193<=a007);
  a193=(a193+a483);
  a483=(a483/a193);
  a193=(a181*a465);
  a457=(a060*a112);
  a090=(a457-a090);
  a487=(a174*a090);
  a193=(a193+a487);
  a193=(a184+a193);
  a487=(a186*a476);
  a448=(a448+a445);
  a035=(a041*a448);
  a487=(a487+a035);
  a193=(a193+a487);
  a193=(a483*a193);
  a193=(a194*a193);
  a487=(a170*a193);
  a467=(a467+a487);
  a487=(a181*a467);
  a090=(a196*a090);
  a487=(a487+a090);
  a461=(a461+a487);
  a487=(a205*a444);
  a204=pow(a204,a449);
  a204=(a048*a204);
  a090=(a007<=a200);
  a200=(a200<=a007);
  a200=(a200+a090);
  a090=(a090/a200);
  a200=(a199*a465);
  a035=(a068*a112);
  a512=(a066*a463);
  a518=(a035-a512);
  a508=(a174*a518);
  a200=(a200+a508);
  a200=(a184+a200);
  a508=(a203*a476);
  a514=(a073*a112);
  a517=(a068*a463);
  a510=(a514-a517);
  a513=(a041*a510);
  a508=(a508+a513);
  a200=(a200+a508);
  a200=(a090*a200);
  a200=(a204*a200);
  a508=(a170*a200);
  a487=(a487+a508);
  a508=(a199*a487);
  a518=(a206*a518);
  a508=(a508+a518);
  a461=(a461+a508);
  a508=(a210*a444);
  a209=pow(a209,a449);
  a209=(a048*a209);
  a518=(a007<=a208);
  a208=(a208<=a007);
  a208=(a208+a518);
  a518=(a518/a208);
  a208=(a197*a465);
  a513=(a079*a112);
  a512=(a513-a512);
  a519=(a174*a512);
  a208=(a208+a519);
  a208=(a184+a208);
  a519=(a202*a476);
  a514=(a514+a517);
  a509=(a041*a514);
  a519=(a519+a509);
  a208=(a208+a519);
  a208=(a518*a208);
  a208=(a209*a208);
  a519=(a170*a208);
  a508=(a508+a519);
  a519=(a197*a508);
  a512=(a211*a512);
  a519=(a519+a512);
  a461=(a461+a519);
  a519=(a220*a444);
  a219=pow(a219,a449);
  a219=(a048*a219);
  a512=(a007<=a215);
  a215=(a215<=a007);
  a215=(a215+a512);
  a512=(a512/a215);
  a215=(a214*a465);
  a509=(a087*a112);
  a515=(a085*a463);
  a507=(a509-a515);
  a511=(a174*a507);
  a215=(a215+a511);
  a215=(a184+a215);
  a511=(a218*a476);
  a502=(a092*a112);
  a503=(a087*a463);
  a498=(a502-a503);
  a505=(a041*a498);
  a511=(a511+a505);
  a215=(a215+a511);
  a215=(a512*a215);
  a215=(a219*a215);
  a511=(a170*a215);
  a519=(a519+a511);
  a511=(a214*a519);
  a507=(a221*a507);
  a511=(a511+a507);
  a461=(a461+a511);
  a511=(a225*a444);
  a224=pow(a224,a449);
  a224=(a048*a224);
  a507=(a007<=a223);
  a223=(a223<=a007);
  a223=(a223+a507);
  a507=(a507/a223);
  a223=(a212*a465);
  a505=(a098*a112);
  a515=(a505-a515);
  a493=(a174*a515);
  a223=(a223+a493);
  a223=(a184+a223);
  a493=(a217*a476);
  a502=(a502+a503);
  a494=(a041*a502);
  a493=(a493+a494);
  a223=(a223+a493);
  a223=(a507*a223);
  a223=(a224*a223);
  a493=(a170*a223);
  a511=(a511+a493);
  a493=(a212*a511);
  a515=(a226*a515);
  a493=(a493+a515);
  a461=(a461+a493);
  a493=(a232*a444);
  a231=pow(a231,a449);
  a231=(a048*a231);
  a515=(a007<=a228);
  a228=(a228<=a007);
  a228=(a228+a515);
  a515=(a515/a228);
  a228=(a182*a465);
  a494=(a044*a463);
  a119=(a119-a494);
  a489=(a174*a119);
  a228=(a228+a489);
  a228=(a184+a228);
  a489=(a230*a476);
  a496=(a020*a112);
  a481=(a496-a445);
  a478=(a041*a481);
  a489=(a489+a478);
  a228=(a228+a489);
  a228=(a515*a228);
  a228=(a231*a228);
  a489=(a170*a228);
  a493=(a493+a489);
  a489=(a182*a493);
  a119=(a233*a119);
  a489=(a489+a119);
  a461=(a461+a489);
  a489=(a239*a444);
  a238=pow(a238,a449);
  a238=(a048*a238);
  a119=(a007<=a235);
  a235=(a235<=a007);
  a235=(a235+a119);
  a119=(a119/a235);
  a235=(a198*a465);
  a478=(a073*a463);
  a035=(a035-a478);
  a470=(a174*a035);
  a235=(a235+a470);
  a235=(a184+a235);
  a470=(a237*a476);
  a132=(a066*a112);
  a486=(a132-a517);
  a009=(a041*a486);
  a470=(a470+a009);
  a235=(a235+a470);
  a235=(a119*a235);
  a235=(a238*a235);
  a470=(a170*a235);
  a489=(a489+a470);
  a470=(a198*a489);
  a035=(a240*a035);
  a470=(a470+a035);
  a461=(a461+a470);
  a470=(a246*a444);
  a245=pow(a245,a449);
  a245=(a048*a245);
  a035=(a007<=a242);
  a242=(a242<=a007);
  a242=(a242+a035);
  a035=(a035/a242);
  a242=(a213*a465);
  a009=(a092*a463);
  a509=(a509-a009);
  a520=(a174*a509);
  a242=(a242+a520);
  a242=(a184+a242);
  a520=(a244*a476);
  a521=(a085*a112);
  a522=(a521-a503);
  a523=(a041*a522);
  a520=(a520+a523);
  a242=(a242+a520);
  a242=(a035*a242);
  a242=(a245*a242);
  a520=(a170*a242);
  a470=(a470+a520);
  a520=(a213*a470);
  a509=(a247*a509);
  a520=(a520+a509);
  a461=(a461+a520);
  a520=(a248*a444);
  a185=pow(a185,a449);
  a185=(a048*a185);
  a509=(a007<=a059);
  a059=(a059<=a007);
  a059=(a059+a509);
  a509=(a509/a059);
  a059=(a227*a465);
  a457=(a457-a494);
  a494=(a174*a457);
  a059=(a059+a494);
  a059=(a184+a059);
  a494=(a229*a476);
  a496=(a496+a445);
  a445=(a041*a496);
  a494=(a494+a445);
  a059=(a059+a494);
  a059=(a509*a059);
  a059=(a185*a059);
  a494=(a170*a059);
  a520=(a520+a494);
  a494=(a227*a520);
  a457=(a249*a457);
  a494=(a494+a457);
  a461=(a461+a494);
  a494=(a250*a444);
  a201=pow(a201,a449);
  a201=(a048*a201);
  a457=(a007<=a207);
  a207=(a207<=a007);
  a207=(a207+a457);
  a457=(a457/a207);
  a207=(a234*a465);
  a513=(a513-a478);
  a478=(a174*a513);
  a207=(a207+a478);
  a207=(a184+a207);
  a478=(a236*a476);
  a132=(a132+a517);
  a517=(a041*a132);
  a478=(a478+a517);
  a207=(a207+a478);
  a207=(a457*a207);
  a207=(a201*a207);
  a478=(a170*a207);
  a494=(a494+a478);
  a478=(a234*a494);
  a513=(a251*a513);
  a478=(a478+a513);
  a461=(a461+a478);
  a478=(a252*a444);
  a216=pow(a216,a449);
  a216=(a048*a216);
  a513=(a007<=a222);
  a222=(a222<=a007);
  a222=(a222+a513);
  a513=(a513/a222);
  a222=(a241*a465);
  a505=(a505-a009);
  a009=(a174*a505);
  a222=(a222+a009);
  a222=(a184+a222);
  a009=(a243*a476);
  a521=(a521+a503);
  a503=(a041*a521);
  a009=(a009+a503);
  a222=(a222+a009);
  a222=(a513*a222);
  a222=(a216*a222);
  a009=(a170*a222);
  a478=(a478+a009);
  a009=(a241*a478);
  a505=(a253*a505);
  a009=(a009+a505);
  a461=(a461+a009);
  a009=(a258*a444);
  a257=pow(a257,a449);
  a257=(a048*a257);
  a505=(a007<=a255);
  a255=(a255<=a007);
  a255=(a255+a505);
  a505=(a505/a255);
  a255=(a180*a465);
  a503=(a174*a463);
  a255=(a255-a503);
  a503=(a184+a255);
  a517=(a179*a476);
  a445=(a041*a112);
  a517=(a517+a445);
  a503=(a503-a517);
  a503=(a505*a503);
  a503=(a257*a503);
  a445=(a170*a503);
  a009=(a009+a445);
  a009=(a180*a009);
  a445=(a259*a463);
  a009=(a009-a445);
  a461=(a461+a009);
  a443=(a169*a443);
  a166=(a001*a166);
  a443=(a443+a166);
  a166=(a256*a443);
  a254=pow(a254,a449);
  a048=(a048*a254);
  a254=(a007<=a171);
  a171=(a171<=a007);
  a171=(a171+a254);
  a254=(a254/a171);
  a184=(a184+a517);
  a184=(a184-a255);
  a184=(a254*a184);
  a184=(a048*a184);
  a255=(a260*a184);
  a166=(a166+a255);
  a255=(a180*a166);
  a463=(a261*a463);
  a255=(a255-a463);
  a461=(a461+a255);
  if (res[1]!=0) res[1][44]=a461;
  a446=(a187*a446);
  a504=(a190*a504);
  a446=(a446+a504);
  a071=(a141*a071);
  a460=(a460+a475);
  a475=(a175*a495);
  a061=(a145*a061);
  a475=(a475+a061);
  a460=(a460+a475);
  a464=(a173*a464);
  a099=(a142*a099);
  a464=(a464+a099);
  a460=(a460-a464);
  a460=(a192*a460);
  a071=(a071+a460);
  a446=(a446-a071);
  a467=(a186*a467);
  a448=(a196*a448);
  a467=(a467+a448);
  a446=(a446+a467);
  a487=(a203*a487);
  a510=(a206*a510);
  a487=(a487+a510);
  a446=(a446+a487);
  a508=(a202*a508);
  a514=(a211*a514);
  a508=(a508+a514);
  a446=(a446+a508);
  a519=(a218*a519);
  a498=(a221*a498);
  a519=(a519+a498);
  a446=(a446+a519);
  a511=(a217*a511);
  a502=(a226*a502);
  a511=(a511+a502);
  a446=(a446+a511);
  a493=(a230*a493);
  a481=(a233*a481);
  a493=(a493+a481);
  a446=(a446+a493);
  a489=(a237*a489);
  a486=(a240*a486);
  a489=(a489+a486);
  a446=(a446+a489);
  a470=(a244*a470);
  a522=(a247*a522);
  a470=(a470+a522);
  a446=(a446+a470);
  a520=(a229*a520);
  a496=(a249*a496);
  a520=(a520+a496);
  a446=(a446+a520);
  a494=(a236*a494);
  a132=(a251*a132);
  a494=(a494+a132);
  a446=(a446+a494);
  a478=(a243*a478);
  a521=(a253*a521);
  a478=(a478+a521);
  a446=(a446+a478);
  a444=(a256*a444);
  a184=(a170*a184);
  a444=(a444+a184);
  a444=(a179*a444);
  a184=(a144*a112);
  a444=(a444+a184);
  a446=(a446+a444);
  a444=(a258*a443);
  a503=(a260*a503);
  a444=(a444+a503);
  a503=(a179*a444);
  a112=(a262*a112);
  a503=(a503+a112);
  a446=(a446+a503);
  if (res[1]!=0) res[1][45]=a446;
  if (res[1]!=0) res[1][46]=a444;
  a446=(a189*a443);
  a080=(a260*a080);
  a446=(a446+a080);
  if (res[1]!=0) res[1][47]=a446;
  a080=(a205*a443);
  a200=(a260*a200);
  a080=(a080+a200);
  if (res[1]!=0) res[1][48]=a080;
  a200=(a220*a443);
  a215=(a260*a215);
  a200=(a200+a215);
  if (res[1]!=0) res[1][49]=a200;
  a215=(a246*a443);
  a242=(a260*a242);
  a215=(a215+a242);
  if (res[1]!=0) res[1][50]=a215;
  a242=(a239*a443);
  a235=(a260*a235);
  a242=(a242+a235);
  if (res[1]!=0) res[1][51]=a242;
  a235=(a232*a443);
  a228=(a260*a228);
  a235=(a235+a228);
  if (res[1]!=0) res[1][52]=a235;
  if (res[1]!=0) res[1][53]=a166;
  a228=(a248*a443);
  a059=(a260*a059);
  a228=(a228+a059);
  if (res[1]!=0) res[1][54]=a228;
  a059=(a250*a443);
  a207=(a260*a207);
  a059=(a059+a207);
  if (res[1]!=0) res[1][55]=a059;
  a207=(a252*a443);
  a222=(a260*a222);
  a207=(a207+a222);
  if (res[1]!=0) res[1][56]=a207;
  a222=(a225*a443);
  a223=(a260*a223);
  a222=(a222+a223);
  if (res[1]!=0) res[1][57]=a222;
  a223=(a210*a443);
  a208=(a260*a208);
  a223=(a223+a208);
  if (res[1]!=0) res[1][58]=a223;
  a443=(a195*a443);
  a193=(a260*a193);
  a443=(a443+a193);
  if (res[1]!=0) res[1][59]=a443;
  a447=(a159*a447);
  a447=(a275*a447);
  a193=arg[6]? arg[6][44] : 0;
  a193=(a274*a193);
  a447=(a447+a193);
  a447=(a163*a447);
  a193=(a276*a062);
  a447=(a447+a193);
  a447=(a278*a447);
  a193=(2.*a178);
  a208=(a193*a105);
  a208=(a277*a208);
  a447=(a447-a208);
  a444=(a444+a447);
  if (res[1]!=0) res[1][60]=a444;
  a446=(a446+a447);
  if (res[1]!=0) res[1][61]=a446;
  a080=(a080+a447);
  if (res[1]!=0) res[1][62]=a080;
  a200=(a200+a447);
  if (res[1]!=0) res[1][63]=a200;
  a215=(a215+a447);
  if (res[1]!=0) res[1][64]=a215;
  a242=(a242+a447);
  if (res[1]!=0) res[1][65]=a242;
  a235=(a235+a447);
  if (res[1]!=0) res[1][66]=a235;
  a166=(a166+a447);
  if (res[1]!=0) res[1][67]=a166;
  a228=(a228+a447);
  if (res[1]!=0) res[1][68]=a228;
  a059=(a059+a447);
  if (res[1]!=0) res[1][69]=a059;
  a207=(a207+a447);
  if (res[1]!=0) res[1][70]=a207;
  a222=(a222+a447);
  if (res[1]!=0) res[1][71]=a222;
  a223=(a223+a447);
  if (res[1]!=0) res[1][72]=a223;
  a443=(a443+a447);
  if (res[1]!=0) res[1][73]=a443;
  a516=(a178*a516);
  a105=(a158*a105);
  a516=(a516-a105);
  if (res[1]!=0) res[1][74]=a516;
  if (res[1]!=0) res[1][75]=a516;
  if (res[1]!=0) res[1][76]=a516;
  if (res[1]!=0) res[1][77]=a516;
  if (res[1]!=0) res[1][78]=a516;
  if (res[1]!=0) res[1][79]=a516;
  if (res[1]!=0) res[1][80]=a516;
  if (res[1]!=0) res[1][81]=a516;
  if (res[1]!=0) res[1][82]=a516;
  if (res[1]!=0) res[1][83]=a516;
  if (res[1]!=0) res[1][84]=a516;
  if (res[1]!=0) res[1][85]=a516;
  if (res[1]!=0) res[1][86]=a516;
  if (res[1]!=0) res[1][87]=a516;
  a516=arg[6]? arg[6][54] : 0;
  a105=(a280*a516);
  a443=arg[5]? arg[5][9] : 0;
  a443=(a273*a443);
  a447=arg[6]? arg[6][48] : 0;
  a223=(a265*a447);
  a443=(a443+a223);
  a443=(a051*a443);
  a223=arg[6]? arg[6][50] : 0;
  a222=(a264*a223);
  a443=(a443+a222);
  a443=(a443/a149);
  a263=(a263/a149);
  a222=arg[6]? arg[6][47] : 0;
  a207=(a263*a222);
  a443=(a443-a207);
  a485=(a172*a485);
  a207=arg[6]? arg[6][6] : 0;
  a100=(a100+a207);
  a100=(a100-a453);
  a207=(a055*a100);
  a485=(a485+a207);
  a482=(a482-a485);
  a482=(a155*a482);
  a485=arg[6]? arg[6][49] : 0;
  a207=(a154*a485);
  a059=(a053*a207);
  a482=(a482+a059);
  a059=(a443+a482);
  a495=(a172*a495);
  a228=(a145*a100);
  a495=(a495+a228);
  a480=(a480+a495);
  a480=(a154*a480);
  a485=(a155*a485);
  a495=(a140*a485);
  a480=(a480-a495);
  a059=(a059-a480);
  a059=(a266*a059);
  a105=(a105+a059);
  a105=(a267?a105:0);
  a059=(a007<=a152);
  a152=(a152<=a007);
  a152=(a152+a059);
  a059=(a059/a152);
  a152=arg[4]? arg[4][9] : 0;
  a152=(a273*a152);
  a447=(a168*a447);
  a152=(a152+a447);
  a152=(a051*a152);
  a223=(a167*a223);
  a152=(a152+a223);
  a152=(a152/a149);
  a148=(a148/a149);
  a223=(a148*a222);
  a152=(a152-a223);
  a223=arg[6]? arg[6][59] : 0;
  a447=(a152-a223);
  a495=arg[6]? arg[6][55] : 0;
  a447=(a447-a495);
  a455=(a172*a455);
  a228=(a013*a100);
  a455=(a455+a228);
  a451=(a451-a455);
  a455=(a155*a451);
  a207=(a010*a207);
  a455=(a455+a207);
  a447=(a447+a455);
  a207=arg[6]? arg[6][60] : 0;
  a207=(a270*a207);
  a279=cos(a279);
  a228=arg[6]? arg[6][61] : 0;
  a166=(a022*a222);
  a235=(a149*a462);
  a166=(a166+a235);
  a235=(a024*a166);
  a228=(a228+a235);
  a228=(a279*a228);
  a228=(a157*a228);
  a207=(a207+a228);
  a447=(a447-a207);
  a477=(a172*a477);
  a100=(a042*a100);
  a477=(a477+a100);
  a471=(a471+a477);
  a477=(a154*a471);
  a485=(a036*a485);
  a477=(a477-a485);
  a447=(a447-a477);
  a447=(a059*a447);
  a447=(a332*a447);
  a485=arg[6]? arg[6][51] : 0;
  a100=arg[6]? arg[6][52] : 0;
  a207=(a100-a485);
  a207=(a305*a207);
  a228=(a007<=a303);
  a303=(a303<=a007);
  a303=(a303+a228);
  a228=(a228/a303);
  a303=(a301<=a025);
  a301=(a025<=a301);
  a301=(a301+a303);
  a303=(a303/a301);
  a301=(a290<=a293);
  a242=(a293<=a290);
  a242=(a242+a301);
  a301=(a301/a242);
  a242=arg[6]? arg[6][53] : 0;
  a215=arg[6]? arg[6][57] : 0;
  a242=(a242-a215);
  a200=3.1830988618379069e-01;
  a222=(a008*a222);
  a222=(a022*a222);
  a080=(a294*a462);
  a222=(a222+a080);
  a222=(a024*a222);
  a222=(a200*a222);
  a242=(a242+a222);
  a242=(a242/a300);
  a293=(a293/a300);
  a080=(a299<=a025);
  a299=(a025<=a299);
  a299=(a299+a080);
  a080=(a080/a299);
  a299=(a298<=a284);
  a284=(a284<=a298);
  a284=(a284+a299);
  a299=(a299/a284);
  a272=casadi_sign(a272);
  a166=(a272*a166);
  a166=(a283*a166);
  a166=(a200*a166);
  a166=(a299*a166);
  a166=(a080*a166);
  a284=(a293*a166);
  a284=(a242-a284);
  a284=(a301*a284);
  a284=(a303*a284);
  a298=(2.*a284);
  a446=casadi_sign(a302);
  a444=(a446*a284);
  a208=(a302*a444);
  a503=(a304*a284);
  a208=(a208+a503);
  a298=(a298-a208);
  a298=(a228*a298);
  a208=(a007<=a309);
  a309=(a309<=a007);
  a309=(a309+a208);
  a208=(a208/a309);
  a309=(a307<=a025);
  a307=(a025<=a307);
  a307=(a307+a309);
  a309=(a309/a307);
  a307=(a290<=a306);
  a503=(a306<=a290);
  a503=(a503+a307);
  a307=(a307/a503);
  a222=(a222-a215);
  a222=(a222/a300);
  a306=(a306/a300);
  a215=(a306*a166);
  a215=(a222-a215);
  a215=(a307*a215);
  a215=(a309*a215);
  a503=(2.*a215);
  a112=casadi_sign(a308);
  a184=(a112*a215);
  a478=(a308*a184);
  a521=(a310*a215);
  a478=(a478+a521);
  a503=(a503-a478);
  a503=(a208*a503);
  a478=(a007<=a315);
  a315=(a315<=a007);
  a315=(a315+a478);
  a478=(a478/a315);
  a315=(a313<=a025);
  a313=(a025<=a313);
  a313=(a313+a315);
  a315=(a315/a313);
  a313=(a290<=a312);
  a521=(a312<=a290);
  a521=(a521+a313);
  a313=(a313/a521);
  a312=(a312/a300);
  a521=(a312*a166);
  a521=(a222-a521);
  a521=(a313*a521);
  a521=(a315*a521);
  a494=(2.*a521);
  a132=casadi_sign(a314);
  a520=(a132*a521);
  a496=(a314*a520);
  a470=(a316*a521);
  a496=(a496+a470);
  a494=(a494-a496);
  a494=(a478*a494);
  a503=(a503+a494);
  a494=(a007<=a320);
  a320=(a320<=a007);
  a320=(a320+a494);
  a494=(a494/a320);
  a320=(a318<=a025);
  a318=(a025<=a318);
  a318=(a318+a320);
  a320=(a320/a318);
  a318=(a290<=a317);
  a496=(a317<=a290);
  a496=(a496+a318);
  a318=(a318/a496);
  a317=(a317/a300);
  a496=(a317*a166);
  a222=(a222-a496);
  a222=(a318*a222);
  a222=(a320*a222);
  a496=(2.*a222);
  a470=casadi_sign(a319);
  a522=(a470*a222);
  a489=(a319*a522);
  a486=(a321*a222);
  a489=(a489+a486);
  a496=(a496-a489);
  a496=(a494*a496);
  a503=(a503+a496);
  a298=(a298-a503);
  a503=(a007<=a324);
  a324=(a324<=a007);
  a324=(a324+a503);
  a503=(a503/a324);
  a324=(a322<=a025);
  a322=(a025<=a322);
  a322=(a322+a324);
  a324=(a324/a322);
  a322=(a290<=a311);
  a496=(a311<=a290);
  a496=(a496+a322);
  a322=(a322/a496);
  a311=(a311/a300);
  a496=(a311*a166);
  a496=(a242-a496);
  a496=(a322*a496);
  a496=(a324*a496);
  a489=(2.*a496);
  a486=casadi_sign(a323);
  a493=(a486*a496);
  a481=(a323*a493);
  a511=(a325*a496);
  a481=(a481+a511);
  a489=(a489-a481);
  a489=(a503*a489);
  a298=(a298+a489);
  a489=(a007<=a328);
  a328=(a328<=a007);
  a328=(a328+a489);
  a489=(a489/a328);
  a328=(a295<=a025);
  a025=(a025<=a295);
  a025=(a025+a328);
  a328=(a328/a025);
  a025=(a290<=a326);
  a290=(a326<=a290);
  a290=(a290+a025);
  a025=(a025/a290);
  a326=(a326/a300);
  a166=(a326*a166);
  a242=(a242-a166);
  a242=(a025*a242);
  a242=(a328*a242);
  a166=(2.*a242);
  a290=casadi_sign(a327);
  a295=(a290*a242);
  a481=(a327*a295);
  a511=(a329*a242);
  a481=(a481+a511);
  a166=(a166-a481);
  a166=(a489*a166);
  a298=(a298+a166);
  a298=(a289?a298:0);
  a184=(a021*a184);
  a184=(a308*a184);
  a166=(a331*a215);
  a184=(a184+a166);
  a215=(a215+a521);
  a215=(a215+a222);
  a184=(a184-a215);
  a520=(a021*a520);
  a520=(a314*a520);
  a521=(a333*a521);
  a520=(a520+a521);
  a184=(a184+a520);
  a522=(a021*a522);
  a522=(a319*a522);
  a222=(a334*a222);
  a522=(a522+a222);
  a184=(a184+a522);
  a444=(a008*a444);
  a444=(a302*a444);
  a522=(a335*a284);
  a444=(a444+a522);
  a184=(a184+a444);
  a493=(a008*a493);
  a493=(a323*a493);
  a444=(a336*a496);
  a493=(a493+a444);
  a184=(a184+a493);
  a295=(a008*a295);
  a295=(a327*a295);
  a493=(a337*a242);
  a295=(a295+a493);
  a184=(a184+a295);
  a184=(a184+a284);
  a184=(a184+a496);
  a184=(a184+a242);
  a184=(a330?a184:0);
  a298=(a298+a184);
  a298=(a288*a298);
  a207=(a207+a298);
  a207=(a485+a207);
  a207=(a285?a207:0);
  a100=(a292?a100:0);
  a485=(a291?a485:0);
  a100=(a100+a485);
  a100=(a338?a100:0);
  a207=(a207+a100);
  a100=(a268*a207);
  a447=(a447+a100);
  a105=(a105+a447);
  a516=(a191*a516);
  a482=(a482-a443);
  a482=(a482+a480);
  a482=(a266*a482);
  a516=(a516+a482);
  a516=(-a516);
  a516=(a296?a516:0);
  a105=(a105+a516);
  a516=(a007<=a150);
  a150=(a150<=a007);
  a150=(a150+a516);
  a516=(a516/a150);
  a223=(a223+a495);
  a223=(a223+a152);
  a223=(a455-a223);
  a223=(a223+a477);
  a495=arg[6]? arg[6][62] : 0;
  a495=(a271*a495);
  a287=cos(a287);
  a150=arg[6]? arg[6][63] : 0;
  a150=(a150+a235);
  a150=(a287*a150);
  a150=(a153*a150);
  a495=(a495+a150);
  a223=(a223-a495);
  a223=(a516*a223);
  a223=(a332*a223);
  a495=(a286*a207);
  a223=(a223+a495);
  a105=(a105-a223);
  if (res[1]!=0) res[1][88]=a105;
  if (res[1]!=0) res[1][89]=a207;
  a152=(a152+a455);
  a152=(a152-a477);
  if (res[1]!=0) res[1][90]=a152;
  a152=arg[6]? arg[6][0] : 0;
  a477=(a163*a152);
  a062=(a156*a062);
  a477=(a477+a062);
  a062=(a281*a477);
  a458=(a282*a458);
  a453=(a453-a456);
  a456=(a016*a453);
  a458=(a458+a456);
  a452=(a452+a458);
  a458=(a452-a459);
  a456=arg[6]? arg[6][7] : 0;
  a455=(a340*a456);
  a207=arg[6]? arg[6][8] : 0;
  a105=(a024*a462);
  a207=(a207+a105);
  a105=(a339*a207);
  a223=(a297*a105);
  a455=(a455+a223);
  a458=(a458+a455);
  a223=(a269*a458);
  a062=(a062+a223);
  if (res[1]!=0) res[1][91]=a062;
  a477=(a343*a477);
  a474=(a282*a474);
  a453=(a038*a453);
  a474=(a474+a453);
  a453=(a472-a474);
  a456=(a339*a456);
  a207=(a340*a207);
  a207=(a297*a207);
  a456=(a456-a207);
  a453=(a453+a456);
  a207=(a269*a453);
  a477=(a477+a207);
  if (res[1]!=0) res[1][92]=a477;
  if (res[1]!=0) res[1][93]=a458;
  if (res[1]!=0) res[1][94]=a453;
  a477=(2.*a281);
  a458=(a477*a458);
  a207=(2.*a343);
  a453=(a207*a453);
  a458=(a458+a453);
  a453=(2.*a345);
  a458=(a458/a453);
  if (res[1]!=0) res[1][95]=a458;
  a062=arg[6]? arg[6][9] : 0;
  a223=(a062-a458);
  if (res[1]!=0) res[1][96]=a223;
  a223=arg[6]? arg[6][64] : 0;
  a223=(a156*a223);
  a152=(a347*a152);
  a223=(a223+a152);
  a223=(a345*a223);
  a458=(a348*a458);
  a223=(a223+a458);
  a223=(a340*a223);
  a105=(a349*a105);
  a223=(a223+a105);
  if (res[1]!=0) res[1][97]=a223;
  a223=2.5000000000000000e-01;
  a105=arg[6]? arg[6][10] : 0;
  a105=(a151*a105);
  a105=(a351*a105);
  a458=arg[6]? arg[6][11] : 0;
  a458=(a350*a458);
  a105=(a105+a458);
  a105=(a354*a105);
  a353=(2.*a353);
  a458=arg[6]? arg[6][12] : 0;
  a458=(a353*a458);
  a458=(a352*a458);
  a105=(a105+a458);
  a105=(a105/a356);
  a355=(a355/a356);
  a458=arg[6]? arg[6][14] : 0;
  a152=(a355*a458);
  a105=(a105-a152);
  a152=(a223*a105);
  a152=(a380*a152);
  a495=(2.*a359);
  a458=(a458/a346);
  a359=(a359/a346);
  a150=(a359*a062);
  a458=(a458-a150);
  a458=(a495*a458);
  a458=(a458/a363);
  a150=(a360/a363);
  a235=(2.*a011);
  a452=(a452+a455);
  a452=(a452-a459);
  a459=(a235*a452);
  a455=(2.*a037);
  a472=(a472+a456);
  a472=(a472-a474);
  a474=(a455*a472);
  a459=(a459+a474);
  a474=(a459/a342);
  a456=(a344/a342);
  a482=(2.*a346);
  a480=(a482*a062);
  a443=(a456*a480);
  a474=(a474-a443);
  a443=(a361*a474);
  a443=(a443/a362);
  a447=(a341/a362);
  a100=(a361<=a344);
  a344=(a344<=a361);
  a344=(a344+a100);
  a100=(a100/a344);
  a344=(a100*a474);
  a485=(a447*a344);
  a443=(a443-a485);
  a485=(a150*a443);
  a458=(a458+a485);
  a485=(a458/a365);
  a298=(a366/a365);
  a364=(2.*a364);
  a184=(a443/a364);
  a242=(a298*a184);
  a485=(a485+a242);
  a485=(a379*a485);
  a443=(a368*a443);
  a242=2.;
  a242=(a242/a365);
  a367=(a367/a365);
  a496=(a367*a184);
  a496=(a242*a496);
  a284=(a341*a496);
  a443=(a443+a284);
  a284=(2.*a369);
  a295=(a284*a443);
  a493=(a443+a295);
  a295=(a369*a295);
  a444=(a370*a443);
  a295=(a295+a444);
  a493=(a493+a295);
  a295=(a369*a295);
  a444=(a372*a443);
  a295=(a295+a444);
  a493=(a493+a295);
  a295=(a369*a295);
  a444=(a373*a443);
  a295=(a295+a444);
  a493=(a493+a295);
  a295=(a369*a295);
  a444=(a374*a443);
  a295=(a295+a444);
  a444=(a493+a295);
  a295=(a369*a295);
  a522=(a375*a443);
  a295=(a295+a522);
  a444=(a444+a295);
  a295=(a369*a295);
  a522=(a377*a443);
  a295=(a295+a522);
  a522=(a444+a295);
  a295=(a369*a295);
  a443=(a378*a443);
  a295=(a295+a443);
  a522=(a522+a295);
  a522=(a357*a522);
  a522=(a366*a522);
  a485=(a485+a522);
  a485=(a358*a485);
  a152=(a152+a485);
  a485=(a384*a152);
  a522=(a382*a452);
  a295=(a382/a383);
  a383=(2.*a383);
  a344=(a344/a383);
  a344=(a295*a344);
  a443=(a011*a344);
  a522=(a522-a443);
  a522=(a522/a346);
  a443=(a384/a346);
  a222=(a443*a062);
  a522=(a522-a222);
  a222=(a381*a522);
  a485=(a485+a222);
  a105=(a159*a105);
  a222=(a376*a105);
  a520=(a388*a458);
  a521=(a496/a365);
  a215=(a388/a365);
  a166=(a215*a184);
  a521=(a521+a166);
  a521=(a360*a521);
  a520=(a520+a521);
  a520=(a386*a520);
  a444=(a357*a444);
  a444=(a389*a444);
  a520=(a520+a444);
  a520=(a387*a520);
  a222=(a222+a520);
  a520=(a392*a222);
  a444=arg[6]? arg[6][13] : 0;
  a444=(2.*a444);
  a521=(a391*a444);
  a166=(a390*a521);
  a520=(a520-a166);
  a166=(a401*a520);
  a462=(2.*a462);
  a462=(a024*a462);
  a462=(2.*a462);
  a481=(a395*a462);
  a511=(a399*a481);
  a502=(2.*a397);
  a519=(a382*a472);
  a498=(a037*a344);
  a519=(a519-a498);
  a519=(a519/a346);
  a498=(a397/a346);
  a508=(a498*a062);
  a519=(a519-a508);
  a508=(a502*a519);
  a514=(2.*a384);
  a487=(a514*a522);
  a508=(a508-a487);
  a487=(a397*a508);
  a510=(a398*a519);
  a487=(a487+a510);
  a510=(a384*a519);
  a467=(a397*a522);
  a510=(a510+a467);
  a510=(2.*a510);
  a467=(a384*a510);
  a448=(a400*a522);
  a467=(a467+a448);
  a487=(a487-a467);
  a467=(a396*a487);
  a511=(a511+a467);
  a508=(a384*a508);
  a467=(a398*a522);
  a508=(a508+a467);
  a510=(a397*a510);
  a467=(a400*a519);
  a510=(a510+a467);
  a508=(a508+a510);
  a510=(a395*a508);
  a462=(a396*a462);
  a467=(a402*a462);
  a510=(a510-a467);
  a511=(a511-a510);
  a510=(a393*a511);
  a166=(a166+a510);
  a485=(a485+a166);
  a222=(a391*a222);
  a444=(a392*a444);
  a166=(a390*a444);
  a222=(a222+a166);
  a166=(a404*a222);
  a510=(a395*a487);
  a467=(a399*a462);
  a510=(a510-a467);
  a467=(a402*a481);
  a448=(a396*a508);
  a467=(a467+a448);
  a510=(a510+a467);
  a467=(a403*a510);
  a166=(a166+a467);
  a485=(a485-a166);
  a105=(a371*a105);
  a458=(a405*a458);
  a166=(2.*a368);
  a496=(a166*a496);
  a496=(a496/a365);
  a467=(a405/a365);
  a184=(a467*a184);
  a496=(a496+a184);
  a496=(a360*a496);
  a458=(a458+a496);
  a458=(a407*a458);
  a493=(a357*a493);
  a493=(a406*a493);
  a458=(a458+a493);
  a458=(a387*a458);
  a105=(a105+a458);
  a458=(a392*a105);
  a521=(a408*a521);
  a458=(a458-a521);
  a521=(a413*a458);
  a493=(a411*a481);
  a496=(a397*a487);
  a184=(a399*a519);
  a496=(a496+a184);
  a184=(a384*a508);
  a448=(a402*a522);
  a184=(a184+a448);
  a496=(a496-a184);
  a184=(a397*a496);
  a448=(a410*a519);
  a184=(a184+a448);
  a487=(a384*a487);
  a448=(a399*a522);
  a487=(a487+a448);
  a508=(a397*a508);
  a448=(a402*a519);
  a508=(a508+a448);
  a487=(a487+a508);
  a508=(a384*a487);
  a448=(a412*a522);
  a508=(a508+a448);
  a184=(a184-a508);
  a508=(a396*a184);
  a493=(a493+a508);
  a496=(a384*a496);
  a522=(a410*a522);
  a496=(a496+a522);
  a487=(a397*a487);
  a522=(a412*a519);
  a487=(a487+a522);
  a496=(a496+a487);
  a487=(a395*a496);
  a522=(a414*a462);
  a487=(a487-a522);
  a493=(a493-a487);
  a487=(a409*a493);
  a521=(a521+a487);
  a485=(a485-a521);
  a105=(a391*a105);
  a444=(a408*a444);
  a105=(a105+a444);
  a444=(a416*a105);
  a184=(a395*a184);
  a462=(a411*a462);
  a184=(a184-a462);
  a481=(a414*a481);
  a496=(a396*a496);
  a481=(a481+a496);
  a184=(a184+a481);
  a481=(a415*a184);
  a444=(a444+a481);
  a485=(a485+a444);
  a485=(a485/a382);
  a385=(a385/a382);
  a444=(a385*a344);
  a485=(a485+a444);
  if (res[1]!=0) res[1][98]=a485;
  a485=(a397*a152);
  a519=(a381*a519);
  a485=(a485+a519);
  a519=(a404*a520);
  a510=(a393*a510);
  a519=(a519+a510);
  a485=(a485+a519);
  a519=(a401*a222);
  a511=(a403*a511);
  a519=(a519+a511);
  a485=(a485+a519);
  a519=(a416*a458);
  a184=(a409*a184);
  a519=(a519+a184);
  a485=(a485+a519);
  a519=(a413*a105);
  a493=(a415*a493);
  a519=(a519+a493);
  a485=(a485+a519);
  a485=(a485/a382);
  a417=(a417/a382);
  a519=(a417*a344);
  a485=(a485+a519);
  if (res[1]!=0) res[1][99]=a485;
  a152=(a419*a152);
  a485=(2.*a418);
  a474=(a474/a485);
  a474=(a382*a474);
  a519=(a418*a344);
  a474=(a474-a519);
  a519=(a381*a474);
  a152=(a152+a519);
  a152=(a152/a382);
  a420=(a420/a382);
  a519=(a420*a344);
  a152=(a152+a519);
  if (res[1]!=0) res[1][100]=a152;
  a520=(a422*a520);
  a152=(a421*a474);
  a519=(2.*a419);
  a493=(a519*a474);
  a184=(a419*a493);
  a152=(a152+a184);
  a184=(a393*a152);
  a520=(a520+a184);
  a520=(a520/a382);
  a423=(a423/a382);
  a184=(a423*a344);
  a520=(a520+a184);
  if (res[1]!=0) res[1][101]=a520;
  a222=(a422*a222);
  a152=(a403*a152);
  a222=(a222+a152);
  a222=(a222/a382);
  a424=(a424/a382);
  a152=(a424*a344);
  a222=(a222+a152);
  if (res[1]!=0) res[1][102]=a222;
  a458=(a426*a458);
  a474=(a425*a474);
  a222=(2.*a421);
  a493=(a222*a493);
  a493=(a419*a493);
  a474=(a474+a493);
  a493=(a409*a474);
  a458=(a458+a493);
  a458=(a458/a382);
  a427=(a427/a382);
  a493=(a427*a344);
  a458=(a458+a493);
  if (res[1]!=0) res[1][103]=a458;
  a105=(a426*a105);
  a474=(a415*a474);
  a105=(a105+a474);
  a105=(a105/a382);
  a428=(a428/a382);
  a344=(a428*a344);
  a105=(a105+a344);
  if (res[1]!=0) res[1][104]=a105;
  a452=(a429*a452);
  a105=arg[6]? arg[6][15] : 0;
  a344=(a011*a105);
  a452=(a452+a344);
  a344=(a433*a452);
  a474=(a007<=a432);
  a432=(a432<=a007);
  a432=(a432+a474);
  a474=(a474/a432);
  a432=(a019<=a342);
  a019=(a342<=a019);
  a007=(a432+a019);
  a432=(a432/a007);
  a480=(a432*a480);
  a019=(a019/a007);
  a459=(a019*a459);
  a480=(a480+a459);
  a459=(2.*a431);
  a480=(a480/a459);
  a062=(a480-a062);
  a062=(a474*a062);
  a007=(a430*a062);
  a344=(a344+a007);
  a344=(a344/a431);
  a434=(a434/a431);
  a007=(a434*a480);
  a344=(a344-a007);
  a472=(a429*a472);
  a007=(a037*a105);
  a472=(a472+a007);
  a007=(a436*a472);
  a458=arg[6]? arg[6][16] : 0;
  a493=(a435*a458);
  a007=(a007+a493);
  a007=(a433*a007);
  a493=(a437*a062);
  a007=(a007+a493);
  a007=(a439*a007);
  a007=(a007/a431);
  a438=(a438/a431);
  a493=(a438*a480);
  a007=(a007-a493);
  a344=(a344+a007);
  a344=(-a344);
  if (res[1]!=0) res[1][105]=a344;
  a452=(a436*a452);
  a458=(a430*a458);
  a452=(a452+a458);
  a452=(a433*a452);
  a458=(a440*a062);
  a452=(a452+a458);
  a452=(a439*a452);
  a452=(a452/a431);
  a441=(a441/a431);
  a458=(a441*a480);
  a452=(a452-a458);
  a472=(a433*a472);
  a458=(a435*a062);
  a472=(a472+a458);
  a472=(a472/a431);
  a442=(a442/a431);
  a480=(a442*a480);
  a472=(a472-a480);
  a452=(a452-a472);
  if (res[1]!=0) res[1][106]=a452;
  a105=(a433*a105);
  a062=(a429*a062);
  a105=(a105+a062);
  if (res[1]!=0) res[1][107]=a105;
  if (res[1]!=0) res[1][108]=a451;
  if (res[1]!=0) res[1][109]=a471;
  if (res[1]!=0) res[1][110]=a454;
  if (res[1]!=0) res[1][111]=a473;
  if (res[1]!=0) res[1][112]=a465;
  if (res[1]!=0) res[1][113]=a476;
  a476=arg[6]? arg[6][111] : 0;
  a465=(a000*a476);
  a473=(a005*a465);
  a454=arg[6]? arg[6][102] : 0;
  a454=(a003*a454);
  a471=(a002*a454);
  a473=(a473+a471);
  a471=(a049*a473);
  a451=arg[6]? arg[6][99] : 0;
  a451=(a008*a451);
  a105=arg[4]? arg[4][10] : 0;
  a062=arg[4]? arg[4][14] : 0;
  a062=(a105-a062);
  a452=arg[6]? arg[6][70] : 0;
  a472=(a013*a452);
  a480=arg[4]? arg[4][13] : 0;
  a458=(a012*a480);
  a472=(a472+a458);
  a472=(a062+a472);
  a458=arg[6]? arg[6][88] : 0;
  a344=(a016*a458);
  a007=arg[4]? arg[4][18] : 0;
  a493=(a015*a007);
  a344=(a344+a493);
  a472=(a472-a344);
  a344=arg[6]? arg[6][87] : 0;
  a493=(a018*a344);
  a152=arg[4]? arg[4][17] : 0;
  a520=(a017*a152);
  a493=(a493+a520);
  a472=(a472-a493);
  a520=(a034*a472);
  a184=arg[6]? arg[6][68] : 0;
  a511=(a021*a184);
  a511=(a024*a511);
  a510=(a028*a511);
  a444=arg[6]? arg[6][100] : 0;
  a444=(a444/a027);
  a481=arg[6]? arg[6][101] : 0;
  a496=(a026*a481);
  a444=(a444-a496);
  a496=(a023*a444);
  a510=(a510-a496);
  a496=(a030*a510);
  a462=(a032*a496);
  a510=(a029*a510);
  a521=(a020*a510);
  a487=(a462-a521);
  a522=(a014*a487);
  a520=(a520+a522);
  a520=(a451+a520);
  a522=arg[4]? arg[4][11] : 0;
  a508=arg[4]? arg[4][15] : 0;
  a508=(a522-a508);
  a448=(a038*a458);
  a071=arg[4]? arg[4][16] : 0;
  a460=(a015*a071);
  a448=(a448+a460);
  a448=(a508+a448);
  a460=arg[6]? arg[6][86] : 0;
  a464=(a018*a460);
  a152=(a040*a152);
  a464=(a464+a152);
  a448=(a448+a464);
  a152=(a042*a452);
  a099=arg[4]? arg[4][12] : 0;
  a475=(a012*a099);
  a152=(a152+a475);
  a448=(a448-a152);
  a152=(a046*a448);
  a475=(a044*a496);
  a061=(a032*a510);
  a504=(a475-a061);
  a461=(a039*a504);
  a152=(a152+a461);
  a520=(a520+a152);
  a520=(a450*a520);
  a520=(a047*a520);
  a152=(a006*a520);
  a471=(a471+a152);
  a152=(a034*a471);
  a487=(a050*a487);
  a152=(a152+a487);
  a487=arg[6]? arg[6][104] : 0;
  a461=(a056*a487);
  a255=arg[5]? arg[5][10] : 0;
  a463=arg[5]? arg[5][14] : 0;
  a463=(a255-a463);
  a517=(a055*a452);
  a171=arg[5]? arg[5][13] : 0;
  a449=(a012*a171);
  a517=(a517+a449);
  a517=(a463+a517);
  a449=(a057*a458);
  a009=arg[5]? arg[5][18] : 0;
  a445=(a015*a009);
  a449=(a449+a445);
  a517=(a517-a449);
  a344=(a058*a344);
  a449=arg[5]? arg[5][17] : 0;
  a445=(a017*a449);
  a344=(a344+a445);
  a517=(a517-a344);
  a517=(a052*a517);
  a461=(a461+a517);
  a152=(a152-a461);
  a461=(a064*a473);
  a517=(a031*a472);
  a445=(a060*a496);
  a521=(a445-a521);
  a523=(a014*a521);
  a517=(a517+a523);
  a517=(a451+a517);
  a523=(a045*a448);
  a475=(a475+a061);
  a524=(a039*a475);
  a523=(a523+a524);
  a517=(a517+a523);
  a517=(a484*a517);
  a517=(a063*a517);
  a523=(a006*a517);
  a461=(a461+a523);
  a523=(a031*a461);
  a521=(a065*a521);
  a523=(a523+a521);
  a152=(a152+a523);
  a523=(a077*a473);
  a521=(a070*a472);
  a524=(a068*a496);
  a525=(a066*a510);
  a526=(a524-a525);
  a527=(a014*a526);
  a521=(a521+a527);
  a521=(a451+a521);
  a527=(a075*a448);
  a528=(a073*a496);
  a529=(a068*a510);
  a530=(a528-a529);
  a531=(a039*a530);
  a527=(a527+a531);
  a521=(a521+a527);
  a521=(a469*a521);
  a521=(a076*a521);
  a527=(a006*a521);
  a523=(a523+a527);
  a527=(a070*a523);
  a526=(a078*a526);
  a527=(a527+a526);
  a152=(a152+a527);
  a527=(a083*a473);
  a526=(a067*a472);
  a531=(a079*a496);
  a525=(a531-a525);
  a532=(a014*a525);
  a526=(a526+a532);
  a526=(a451+a526);
  a532=(a074*a448);
  a528=(a528+a529);
  a533=(a039*a528);
  a532=(a532+a533);
  a526=(a526+a532);
  a526=(a492*a526);
  a526=(a082*a526);
  a532=(a006*a526);
  a527=(a527+a532);
  a532=(a067*a527);
  a525=(a084*a525);
  a532=(a532+a525);
  a152=(a152+a532);
  a532=(a096*a473);
  a525=(a089*a472);
  a533=(a087*a496);
  a534=(a085*a510);
  a535=(a533-a534);
  a536=(a014*a535);
  a525=(a525+a536);
  a525=(a451+a525);
  a536=(a094*a448);
  a537=(a092*a496);
  a538=(a087*a510);
  a539=(a537-a538);
  a540=(a039*a539);
  a536=(a536+a540);
  a525=(a525+a536);
  a525=(a491*a525);
  a525=(a095*a525);
  a536=(a006*a525);
  a532=(a532+a536);
  a536=(a089*a532);
  a535=(a097*a535);
  a536=(a536+a535);
  a152=(a152+a536);
  a536=(a102*a473);
  a535=(a086*a472);
  a540=(a098*a496);
  a534=(a540-a534);
  a541=(a014*a534);
  a535=(a535+a541);
  a535=(a451+a535);
  a541=(a093*a448);
  a537=(a537+a538);
  a542=(a039*a537);
  a541=(a541+a542);
  a535=(a535+a541);
  a535=(a501*a535);
  a535=(a101*a535);
  a541=(a006*a535);
  a536=(a536+a541);
  a541=(a086*a536);
  a534=(a103*a534);
  a541=(a541+a534);
  a152=(a152+a541);
  a541=(a109*a473);
  a534=(a033*a472);
  a542=(a044*a510);
  a462=(a462-a542);
  a543=(a014*a462);
  a534=(a534+a543);
  a534=(a451+a534);
  a543=(a107*a448);
  a544=(a020*a496);
  a545=(a544-a061);
  a546=(a039*a545);
  a543=(a543+a546);
  a534=(a534+a543);
  a534=(a500*a534);
  a534=(a108*a534);
  a543=(a006*a534);
  a541=(a541+a543);
  a543=(a033*a541);
  a462=(a110*a462);
  a543=(a543+a462);
  a152=(a152+a543);
  a543=(a116*a473);
  a462=(a069*a472);
  a546=(a073*a510);
  a524=(a524-a546);
  a547=(a014*a524);
  a462=(a462+a547);
  a462=(a451+a462);
  a547=(a114*a448);
  a548=(a066*a496);
  a549=(a548-a529);
  a550=(a039*a549);
  a547=(a547+a550);
  a462=(a462+a547);
  a462=(a468*a462);
  a462=(a115*a462);
  a547=(a006*a462);
  a543=(a543+a547);
  a547=(a069*a543);
  a524=(a117*a524);
  a547=(a547+a524);
  a152=(a152+a547);
  a547=(a123*a473);
  a524=(a088*a472);
  a550=(a092*a510);
  a533=(a533-a550);
  a551=(a014*a533);
  a524=(a524+a551);
  a524=(a451+a524);
  a551=(a121*a448);
  a552=(a085*a496);
  a553=(a552-a538);
  a554=(a039*a553);
  a551=(a551+a554);
  a524=(a524+a551);
  a524=(a490*a524);
  a524=(a122*a524);
  a551=(a006*a524);
  a547=(a547+a551);
  a551=(a088*a547);
  a533=(a124*a533);
  a551=(a551+a533);
  a152=(a152+a551);
  a551=(a125*a473);
  a533=(a104*a472);
  a445=(a445-a542);
  a542=(a014*a445);
  a533=(a533+a542);
  a533=(a451+a533);
  a542=(a106*a448);
  a544=(a544+a061);
  a061=(a039*a544);
  a542=(a542+a061);
  a533=(a533+a542);
  a533=(a499*a533);
  a533=(a043*a533);
  a542=(a006*a533);
  a551=(a551+a542);
  a542=(a104*a551);
  a445=(a126*a445);
  a542=(a542+a445);
  a152=(a152+a542);
  a542=(a127*a473);
  a445=(a111*a472);
  a531=(a531-a546);
  a546=(a014*a531);
  a445=(a445+a546);
  a445=(a451+a445);
  a546=(a113*a448);
  a548=(a548+a529);
  a529=(a039*a548);
  a546=(a546+a529);
  a445=(a445+a546);
  a445=(a488*a445);
  a445=(a072*a445);
  a546=(a006*a445);
  a542=(a542+a546);
  a546=(a111*a542);
  a531=(a128*a531);
  a546=(a546+a531);
  a152=(a152+a546);
  a546=(a129*a473);
  a531=(a118*a472);
  a540=(a540-a550);
  a550=(a014*a540);
  a531=(a531+a550);
  a531=(a451+a531);
  a550=(a120*a448);
  a552=(a552+a538);
  a538=(a039*a552);
  a550=(a550+a538);
  a531=(a531+a550);
  a531=(a497*a531);
  a531=(a091*a531);
  a550=(a006*a531);
  a546=(a546+a550);
  a550=(a118*a546);
  a540=(a130*a540);
  a550=(a550+a540);
  a152=(a152+a550);
  a550=(a135*a473);
  a540=(a030*a472);
  a538=(a014*a510);
  a540=(a540-a538);
  a538=(a451+a540);
  a529=(a029*a448);
  a061=(a039*a496);
  a529=(a529+a061);
  a538=(a538-a529);
  a538=(a506*a538);
  a538=(a134*a538);
  a061=(a006*a538);
  a550=(a550+a061);
  a550=(a030*a550);
  a061=(a136*a510);
  a550=(a550-a061);
  a152=(a152+a550);
  a476=(a137*a476);
  a550=(a005*a476);
  a454=(a001*a454);
  a550=(a550+a454);
  a454=(a133*a550);
  a451=(a451+a529);
  a451=(a451-a540);
  a451=(a479*a451);
  a451=(a131*a451);
  a540=(a138*a451);
  a454=(a454+a540);
  a540=(a030*a454);
  a510=(a139*a510);
  a540=(a540-a510);
  a152=(a152+a540);
  if (res[1]!=0) res[1][114]=a152;
  a471=(a046*a471);
  a504=(a050*a504);
  a471=(a471+a504);
  a487=(a143*a487);
  a504=arg[5]? arg[5][11] : 0;
  a152=arg[5]? arg[5][15] : 0;
  a152=(a504-a152);
  a540=(a142*a458);
  a510=arg[5]? arg[5][16] : 0;
  a529=(a015*a510);
  a540=(a540+a529);
  a540=(a152+a540);
  a460=(a058*a460);
  a449=(a040*a449);
  a460=(a460+a449);
  a540=(a540+a460);
  a449=(a145*a452);
  a529=arg[5]? arg[5][12] : 0;
  a061=(a012*a529);
  a449=(a449+a061);
  a540=(a540-a449);
  a540=(a052*a540);
  a487=(a487+a540);
  a471=(a471-a487);
  a461=(a045*a461);
  a475=(a065*a475);
  a461=(a461+a475);
  a471=(a471+a461);
  a523=(a075*a523);
  a530=(a078*a530);
  a523=(a523+a530);
  a471=(a471+a523);
  a527=(a074*a527);
  a528=(a084*a528);
  a527=(a527+a528);
  a471=(a471+a527);
  a532=(a094*a532);
  a539=(a097*a539);
  a532=(a532+a539);
  a471=(a471+a532);
  a536=(a093*a536);
  a537=(a103*a537);
  a536=(a536+a537);
  a471=(a471+a536);
  a541=(a107*a541);
  a545=(a110*a545);
  a541=(a541+a545);
  a471=(a471+a541);
  a543=(a114*a543);
  a549=(a117*a549);
  a543=(a543+a549);
  a471=(a471+a543);
  a547=(a121*a547);
  a553=(a124*a553);
  a547=(a547+a553);
  a471=(a471+a547);
  a551=(a106*a551);
  a544=(a126*a544);
  a551=(a551+a544);
  a471=(a471+a551);
  a542=(a113*a542);
  a548=(a128*a548);
  a542=(a542+a548);
  a471=(a471+a542);
  a546=(a120*a546);
  a552=(a130*a552);
  a546=(a546+a552);
  a471=(a471+a546);
  a473=(a133*a473);
  a451=(a006*a451);
  a473=(a473+a451);
  a473=(a029*a473);
  a451=(a146*a496);
  a473=(a473+a451);
  a471=(a471+a473);
  a473=(a135*a550);
  a538=(a138*a538);
  a473=(a473+a538);
  a538=(a029*a473);
  a496=(a147*a496);
  a538=(a538+a496);
  a471=(a471+a538);
  if (res[1]!=0) res[1][115]=a471;
  if (res[1]!=0) res[1][116]=a473;
  a471=(a049*a550);
  a520=(a138*a520);
  a471=(a471+a520);
  if (res[1]!=0) res[1][117]=a471;
  a520=(a077*a550);
  a521=(a138*a521);
  a520=(a520+a521);
  if (res[1]!=0) res[1][118]=a520;
  a521=(a096*a550);
  a525=(a138*a525);
  a521=(a521+a525);
  if (res[1]!=0) res[1][119]=a521;
  a525=(a123*a550);
  a524=(a138*a524);
  a525=(a525+a524);
  if (res[1]!=0) res[1][120]=a525;
  a524=(a116*a550);
  a462=(a138*a462);
  a524=(a524+a462);
  if (res[1]!=0) res[1][121]=a524;
  a462=(a109*a550);
  a534=(a138*a534);
  a462=(a462+a534);
  if (res[1]!=0) res[1][122]=a462;
  if (res[1]!=0) res[1][123]=a454;
  a534=(a125*a550);
  a533=(a138*a533);
  a534=(a534+a533);
  if (res[1]!=0) res[1][124]=a534;
  a533=(a127*a550);
  a445=(a138*a445);
  a533=(a533+a445);
  if (res[1]!=0) res[1][125]=a533;
  a445=(a129*a550);
  a531=(a138*a531);
  a445=(a445+a531);
  if (res[1]!=0) res[1][126]=a445;
  a531=(a102*a550);
  a535=(a138*a535);
  a531=(a531+a535);
  if (res[1]!=0) res[1][127]=a531;
  a535=(a083*a550);
  a526=(a138*a526);
  a535=(a535+a526);
  if (res[1]!=0) res[1][128]=a535;
  a550=(a064*a550);
  a517=(a138*a517);
  a550=(a550+a517);
  if (res[1]!=0) res[1][129]=a550;
  a481=(a159*a481);
  a481=(a161*a481);
  a517=arg[6]? arg[6][103] : 0;
  a517=(a160*a517);
  a481=(a481+a517);
  a481=(a163*a481);
  a517=(a394*a184);
  a526=(a162*a517);
  a481=(a481+a526);
  a481=(a165*a481);
  a526=(a081*a444);
  a526=(a164*a526);
  a481=(a481-a526);
  a473=(a473+a481);
  if (res[1]!=0) res[1][130]=a473;
  a471=(a471+a481);
  if (res[1]!=0) res[1][131]=a471;
  a520=(a520+a481);
  if (res[1]!=0) res[1][132]=a520;
  a521=(a521+a481);
  if (res[1]!=0) res[1][133]=a521;
  a525=(a525+a481);
  if (res[1]!=0) res[1][134]=a525;
  a524=(a524+a481);
  if (res[1]!=0) res[1][135]=a524;
  a462=(a462+a481);
  if (res[1]!=0) res[1][136]=a462;
  a454=(a454+a481);
  if (res[1]!=0) res[1][137]=a454;
  a534=(a534+a481);
  if (res[1]!=0) res[1][138]=a534;
  a533=(a533+a481);
  if (res[1]!=0) res[1][139]=a533;
  a445=(a445+a481);
  if (res[1]!=0) res[1][140]=a445;
  a531=(a531+a481);
  if (res[1]!=0) res[1][141]=a531;
  a535=(a535+a481);
  if (res[1]!=0) res[1][142]=a535;
  a550=(a550+a481);
  if (res[1]!=0) res[1][143]=a550;
  a550=(a008*a184);
  a550=(a024*a550);
  a481=(a028*a550);
  a444=(a158*a444);
  a481=(a481-a444);
  if (res[1]!=0) res[1][144]=a481;
  if (res[1]!=0) res[1][145]=a481;
  if (res[1]!=0) res[1][146]=a481;
  if (res[1]!=0) res[1][147]=a481;
  if (res[1]!=0) res[1][148]=a481;
  if (res[1]!=0) res[1][149]=a481;
  if (res[1]!=0) res[1][150]=a481;
  if (res[1]!=0) res[1][151]=a481;
  if (res[1]!=0) res[1][152]=a481;
  if (res[1]!=0) res[1][153]=a481;
  if (res[1]!=0) res[1][154]=a481;
  if (res[1]!=0) res[1][155]=a481;
  if (res[1]!=0) res[1][156]=a481;
  if (res[1]!=0) res[1][157]=a481;
  a465=(a169*a465);
  a481=arg[6]? arg[6][108] : 0;
  a481=(a004*a481);
  a444=(a002*a481);
  a465=(a465+a444);
  a444=(a189*a465);
  a535=arg[6]? arg[6][105] : 0;
  a535=(a008*a535);
  a531=(a173*a007);
  a445=arg[6]? arg[6][69] : 0;
  a533=(a445-a458);
  a534=(a016*a533);
  a531=(a531+a534);
  a531=(a062+a531);
  a531=(a531-a493);
  a534=(a175*a480);
  a454=(a445-a452);
  a462=(a013*a454);
  a534=(a534+a462);
  a531=(a531-a534);
  a534=(a183*a531);
  a511=(a178*a511);
  a462=arg[6]? arg[6][106] : 0;
  a462=(a462/a177);
  a524=arg[6]? arg[6][107] : 0;
  a525=(a176*a524);
  a462=(a462-a525);
  a525=(a023*a462);
  a511=(a511-a525);
  a525=(a180*a511);
  a521=(a032*a525);
  a511=(a179*a511);
  a520=(a020*a511);
  a471=(a521-a520);
  a473=(a174*a471);
  a534=(a534+a473);
  a534=(a535+a534);
  a508=(a508+a464);
  a464=(a175*a099);
  a473=(a042*a454);
  a464=(a464+a473);
  a464=(a508+a464);
  a473=(a173*a071);
  a526=(a038*a533);
  a473=(a473+a526);
  a464=(a464-a473);
  a473=(a187*a464);
  a526=(a044*a525);
  a538=(a032*a511);
  a496=(a526-a538);
  a451=(a041*a496);
  a473=(a473+a451);
  a534=(a534+a473);
  a534=(a466*a534);
  a534=(a188*a534);
  a473=(a170*a534);
  a444=(a444+a473);
  a473=(a183*a444);
  a471=(a190*a471);
  a473=(a473+a471);
  a471=arg[6]? arg[6][110] : 0;
  a451=(a054*a471);
  a009=(a173*a009);
  a546=(a057*a533);
  a009=(a009+a546);
  a463=(a463+a009);
  a463=(a463-a344);
  a344=(a175*a171);
  a009=(a055*a454);
  a344=(a344+a009);
  a463=(a463-a344);
  a463=(a192*a463);
  a451=(a451+a463);
  a473=(a473-a451);
  a451=(a195*a465);
  a463=(a181*a531);
  a344=(a060*a525);
  a520=(a344-a520);
  a009=(a174*a520);
  a463=(a463+a009);
  a463=(a535+a463);
  a009=(a186*a464);
  a526=(a526+a538);
  a546=(a041*a526);
  a009=(a009+a546);
  a463=(a463+a009);
  a463=(a483*a463);
  a463=(a194*a463);
  a009=(a170*a463);
  a451=(a451+a009);
  a009=(a181*a451);
  a520=(a196*a520);
  a009=(a009+a520);
  a473=(a473+a009);
  a009=(a205*a465);
  a520=(a199*a531);
  a546=(a068*a525);
  a552=(a066*a511);
  a542=(a546-a552);
  a548=(a174*a542);
  a520=(a520+a548);
  a520=(a535+a520);
  a548=(a203*a464);
  a551=(a073*a525);
  a544=(a068*a511);
  a547=(a551-a544);
  a553=(a041*a547);
  a548=(a548+a553);
  a520=(a520+a548);
  a520=(a090*a520);
  a520=(a204*a520);
  a548=(a170*a520);
  a009=(a009+a548);
  a548=(a199*a009);
  a542=(a206*a542);
  a548=(a548+a542);
  a473=(a473+a548);
  a548=(a210*a465);
  a542=(a197*a531);
  a553=(a079*a525);
  a552=(a553-a552);
  a543=(a174*a552);
  a542=(a542+a543);
  a542=(a535+a542);
  a543=(a202*a464);
  a551=(a551+a544);
  a549=(a041*a551);
  a543=(a543+a549);
  a542=(a542+a543);
  a542=(a518*a542);
  a542=(a209*a542);
  a543=(a170*a542);
  a548=(a548+a543);
  a543=(a197*a548);
  a552=(a211*a552);
  a543=(a543+a552);
  a473=(a473+a543);
  a543=(a220*a465);
  a552=(a214*a531);
  a549=(a087*a525);
  a541=(a085*a511);
  a545=(a549-a541);
  a536=(a174*a545);
  a552=(a552+a536);
  a552=(a535+a552);
  a536=(a218*a464);
  a537=(a092*a525);
  a532=(a087*a511);
  a539=(a537-a532);
  a527=(a041*a539);
  a536=(a536+a527);
  a552=(a552+a536);
  a552=(a512*a552);
  a552=(a219*a552);
  a536=(a170*a552);
  a543=(a543+a536);
  a536=(a214*a543);
  a545=(a221*a545);
  a536=(a536+a545);
  a473=(a473+a536);
  a536=(a225*a465);
  a545=(a212*a531);
  a527=(a098*a525);
  a541=(a527-a541);
  a528=(a174*a541);
  a545=(a545+a528);
  a545=(a535+a545);
  a528=(a217*a464);
  a537=(a537+a532);
  a523=(a041*a537);
  a528=(a528+a523);
  a545=(a545+a528);
  a545=(a507*a545);
  a545=(a224*a545);
  a528=(a170*a545);
  a536=(a536+a528);
  a528=(a212*a536);
  a541=(a226*a541);
  a528=(a528+a541);
  a473=(a473+a528);
  a528=(a232*a465);
  a541=(a182*a531);
  a523=(a044*a511);
  a521=(a521-a523);
  a530=(a174*a521);
  a541=(a541+a530);
  a541=(a535+a541);
  a530=(a230*a464);
  a461=(a020*a525);
  a475=(a461-a538);
  a487=(a041*a475);
  a530=(a530+a487);
  a541=(a541+a530);
  a541=(a515*a541);
  a541=(a231*a541);
  a530=(a170*a541);
  a528=(a528+a530);
  a530=(a182*a528);
  a521=(a233*a521);
  a530=(a530+a521);
  a473=(a473+a530);
  a530=(a239*a465);
  a521=(a198*a531);
  a487=(a073*a511);
  a546=(a546-a487);
  a540=(a174*a546);
  a521=(a521+a540);
  a521=(a535+a521);
  a540=(a237*a464);
  a449=(a066*a525);
  a061=(a449-a544);
  a554=(a041*a061);
  a540=(a540+a554);
  a521=(a521+a540);
  a521=(a119*a521);
  a521=(a238*a521);
  a540=(a170*a521);
  a530=(a530+a540);
  a540=(a198*a530);
  a546=(a240*a546);
  a540=(a540+a546);
  a473=(a473+a540);
  a540=(a246*a465);
  a546=(a213*a531);
  a554=(a092*a511);
  a549=(a549-a554);
  a555=(a174*a549);
  a546=(a546+a555);
  a546=(a535+a546);
  a555=(a244*a464);
  a556=(a085*a525);
  a557=(a556-a532);
  a558=(a041*a557);
  a555=(a555+a558);
  a546=(a546+a555);
  a546=(a035*a546);
  a546=(a245*a546);
  a555=(a170*a546);
  a540=(a540+a555);
  a555=(a213*a540);
  a549=(a247*a549);
  a555=(a555+a549);
  a473=(a473+a555);
  a555=(a248*a465);
  a549=(a227*a531);
  a344=(a344-a523);
  a523=(a174*a344);
  a549=(a549+a523);
  a549=(a535+a549);
  a523=(a229*a464);
  a461=(a461+a538);
  a538=(a041*a461);
  a523=(a523+a538);
  a549=(a549+a523);
  a549=(a509*a549);
  a549=(a185*a549);
  a523=(a170*a549);
  a555=(a555+a523);
  a523=(a227*a555);
  a344=(a249*a344);
  a523=(a523+a344);
  a473=(a473+a523);
  a523=(a250*a465);
  a344=(a234*a531);
  a553=(a553-a487);
  a487=(a174*a553);
  a344=(a344+a487);
  a344=(a535+a344);
  a487=(a236*a464);
  a449=(a449+a544);
  a544=(a041*a449);
  a487=(a487+a544);
  a344=(a344+a487);
  a344=(a457*a344);
  a344=(a201*a344);
  a487=(a170*a344);
  a523=(a523+a487);
  a487=(a234*a523);
  a553=(a251*a553);
  a487=(a487+a553);
  a473=(a473+a487);
  a487=(a252*a465);
  a553=(a241*a531);
  a527=(a527-a554);
  a554=(a174*a527);
  a553=(a553+a554);
  a553=(a535+a553);
  a554=(a243*a464);
  a556=(a556+a532);
  a532=(a041*a556);
  a554=(a554+a532);
  a553=(a553+a554);
  a553=(a513*a553);
  a553=(a216*a553);
  a554=(a170*a553);
  a487=(a487+a554);
  a554=(a241*a487);
  a527=(a253*a527);
  a554=(a554+a527);
  a473=(a473+a554);
  a554=(a258*a465);
  a527=(a180*a531);
  a532=(a174*a511);
  a527=(a527-a532);
  a532=(a535+a527);
  a544=(a179*a464);
  a538=(a041*a525);
  a544=(a544+a538);
  a532=(a532-a544);
  a532=(a505*a532);
  a532=(a257*a532);
  a538=(a170*a532);
  a554=(a554+a538);
  a554=(a180*a554);
  a538=(a259*a511);
  a554=(a554-a538);
  a473=(a473+a554);
  a476=(a169*a476);
  a481=(a001*a481);
  a476=(a476+a481);
  a481=(a256*a476);
  a535=(a535+a544);
  a535=(a535-a527);
  a535=(a254*a535);
  a535=(a048*a535);
  a527=(a260*a535);
  a481=(a481+a527);
  a527=(a180*a481);
  a511=(a261*a511);
  a527=(a527-a511);
  a473=(a473+a527);
  if (res[1]!=0) res[1][158]=a473;
  a444=(a187*a444);
  a496=(a190*a496);
  a444=(a444+a496);
  a471=(a141*a471);
  a152=(a152+a460);
  a460=(a175*a529);
  a454=(a145*a454);
  a460=(a460+a454);
  a152=(a152+a460);
  a510=(a173*a510);
  a533=(a142*a533);
  a510=(a510+a533);
  a152=(a152-a510);
  a152=(a192*a152);
  a471=(a471+a152);
  a444=(a444-a471);
  a451=(a186*a451);
  a526=(a196*a526);
  a451=(a451+a526);
  a444=(a444+a451);
  a009=(a203*a009);
  a547=(a206*a547);
  a009=(a009+a547);
  a444=(a444+a009);
  a548=(a202*a548);
  a551=(a211*a551);
  a548=(a548+a551);
  a444=(a444+a548);
  a543=(a218*a543);
  a539=(a221*a539);
  a543=(a543+a539);
  a444=(a444+a543);
  a536=(a217*a536);
  a537=(a226*a537);
  a536=(a536+a537);
  a444=(a444+a536);
  a528=(a230*a528);
  a475=(a233*a475);
  a528=(a528+a475);
  a444=(a444+a528);
  a530=(a237*a530);
  a061=(a240*a061);
  a530=(a530+a061);
  a444=(a444+a530);
  a540=(a244*a540);
  a557=(a247*a557);
  a540=(a540+a557);
  a444=(a444+a540);
  a555=(a229*a555);
  a461=(a249*a461);
  a555=(a555+a461);
  a444=(a444+a555);
  a523=(a236*a523);
  a449=(a251*a449);
  a523=(a523+a449);
  a444=(a444+a523);
  a487=(a243*a487);
  a556=(a253*a556);
  a487=(a487+a556);
  a444=(a444+a487);
  a465=(a256*a465);
  a535=(a170*a535);
  a465=(a465+a535);
  a465=(a179*a465);
  a535=(a144*a525);
  a465=(a465+a535);
  a444=(a444+a465);
  a465=(a258*a476);
  a532=(a260*a532);
  a465=(a465+a532);
  a532=(a179*a465);
  a525=(a262*a525);
  a532=(a532+a525);
  a444=(a444+a532);
  if (res[1]!=0) res[1][159]=a444;
  if (res[1]!=0) res[1][160]=a465;
  a444=(a189*a476);
  a534=(a260*a534);
  a444=(a444+a534);
  if (res[1]!=0) res[1][161]=a444;
  a534=(a205*a476);
  a520=(a260*a520);
  a534=(a534+a520);
  if (res[1]!=0) res[1][162]=a534;
  a520=(a220*a476);
  a552=(a260*a552);
  a520=(a520+a552);
  if (res[1]!=0) res[1][163]=a520;
  a552=(a246*a476);
  a546=(a260*a546);
  a552=(a552+a546);
  if (res[1]!=0) res[1][164]=a552;
  a546=(a239*a476);
  a521=(a260*a521);
  a546=(a546+a521);
  if (res[1]!=0) res[1][165]=a546;
  a521=(a232*a476);
  a541=(a260*a541);
  a521=(a521+a541);
  if (res[1]!=0) res[1][166]=a521;
  if (res[1]!=0) res[1][167]=a481;
  a541=(a248*a476);
  a549=(a260*a549);
  a541=(a541+a549);
  if (res[1]!=0) res[1][168]=a541;
  a549=(a250*a476);
  a344=(a260*a344);
  a549=(a549+a344);
  if (res[1]!=0) res[1][169]=a549;
  a344=(a252*a476);
  a553=(a260*a553);
  a344=(a344+a553);
  if (res[1]!=0) res[1][170]=a344;
  a553=(a225*a476);
  a545=(a260*a545);
  a553=(a553+a545);
  if (res[1]!=0) res[1][171]=a553;
  a545=(a210*a476);
  a542=(a260*a542);
  a545=(a545+a542);
  if (res[1]!=0) res[1][172]=a545;
  a476=(a195*a476);
  a463=(a260*a463);
  a476=(a476+a463);
  if (res[1]!=0) res[1][173]=a476;
  a524=(a159*a524);
  a524=(a275*a524);
  a463=arg[6]? arg[6][109] : 0;
  a463=(a274*a463);
  a524=(a524+a463);
  a524=(a163*a524);
  a463=(a276*a517);
  a524=(a524+a463);
  a524=(a278*a524);
  a463=(a193*a462);
  a463=(a277*a463);
  a524=(a524-a463);
  a465=(a465+a524);
  if (res[1]!=0) res[1][174]=a465;
  a444=(a444+a524);
  if (res[1]!=0) res[1][175]=a444;
  a534=(a534+a524);
  if (res[1]!=0) res[1][176]=a534;
  a520=(a520+a524);
  if (res[1]!=0) res[1][177]=a520;
  a552=(a552+a524);
  if (res[1]!=0) res[1][178]=a552;
  a546=(a546+a524);
  if (res[1]!=0) res[1][179]=a546;
  a521=(a521+a524);
  if (res[1]!=0) res[1][180]=a521;
  a481=(a481+a524);
  if (res[1]!=0) res[1][181]=a481;
  a541=(a541+a524);
  if (res[1]!=0) res[1][182]=a541;
  a549=(a549+a524);
  if (res[1]!=0) res[1][183]=a549;
  a344=(a344+a524);
  if (res[1]!=0) res[1][184]=a344;
  a553=(a553+a524);
  if (res[1]!=0) res[1][185]=a553;
  a545=(a545+a524);
  if (res[1]!=0) res[1][186]=a545;
  a476=(a476+a524);
  if (res[1]!=0) res[1][187]=a476;
  a550=(a178*a550);
  a462=(a158*a462);
  a550=(a550-a462);
  if (res[1]!=0) res[1][188]=a550;
  if (res[1]!=0) res[1][189]=a550;
  if (res[1]!=0) res[1][190]=a550;
  if (res[1]!=0) res[1][191]=a550;
  if (res[1]!=0) res[1][192]=a550;
  if (res[1]!=0) res[1][193]=a550;
  if (res[1]!=0) res[1][194]=a550;
  if (res[1]!=0) res[1][195]=a550;
  if (res[1]!=0) res[1][196]=a550;
  if (res[1]!=0) res[1][197]=a550;
  if (res[1]!=0) res[1][198]=a550;
  if (res[1]!=0) res[1][199]=a550;
  if (res[1]!=0) res[1][200]=a550;
  if (res[1]!=0) res[1][201]=a550;
  a550=arg[6]? arg[6][119] : 0;
  a462=(a280*a550);
  a476=arg[5]? arg[5][19] : 0;
  a476=(a273*a476);
  a524=arg[6]? arg[6][113] : 0;
  a545=(a265*a524);
  a476=(a476+a545);
  a476=(a051*a476);
  a545=arg[6]? arg[6][115] : 0;
  a553=(a264*a545);
  a476=(a476+a553);
  a476=(a476/a149);
  a553=arg[6]? arg[6][112] : 0;
  a344=(a263*a553);
  a476=(a476-a344);
  a171=(a172*a171);
  a344=arg[6]? arg[6][71] : 0;
  a445=(a445+a344);
  a445=(a445-a452);
  a344=(a055*a445);
  a171=(a171+a344);
  a255=(a255-a171);
  a255=(a155*a255);
  a171=arg[6]? arg[6][114] : 0;
  a344=(a154*a171);
  a549=(a053*a344);
  a255=(a255+a549);
  a549=(a476+a255);
  a529=(a172*a529);
  a541=(a145*a445);
  a529=(a529+a541);
  a504=(a504+a529);
  a504=(a154*a504);
  a171=(a155*a171);
  a529=(a140*a171);
  a504=(a504-a529);
  a549=(a549-a504);
  a549=(a266*a549);
  a462=(a462+a549);
  a462=(a267?a462:0);
  a549=arg[4]? arg[4][19] : 0;
  a549=(a273*a549);
  a524=(a168*a524);
  a549=(a549+a524);
  a549=(a051*a549);
  a545=(a167*a545);
  a549=(a549+a545);
  a549=(a549/a149);
  a545=(a148*a553);
  a549=(a549-a545);
  a545=arg[6]? arg[6][124] : 0;
  a524=(a549-a545);
  a529=arg[6]? arg[6][120] : 0;
  a524=(a524-a529);
  a480=(a172*a480);
  a541=(a013*a445);
  a480=(a480+a541);
  a105=(a105-a480);
  a480=(a155*a105);
  a344=(a010*a344);
  a480=(a480+a344);
  a524=(a524+a480);
  a344=arg[6]? arg[6][125] : 0;
  a344=(a270*a344);
  a541=arg[6]? arg[6][126] : 0;
  a481=(a022*a553);
  a521=(a149*a184);
  a481=(a481+a521);
  a521=(a024*a481);
  a541=(a541+a521);
  a541=(a279*a541);
  a541=(a157*a541);
  a344=(a344+a541);
  a524=(a524-a344);
  a099=(a172*a099);
  a445=(a042*a445);
  a099=(a099+a445);
  a522=(a522+a099);
  a099=(a154*a522);
  a171=(a036*a171);
  a099=(a099-a171);
  a524=(a524-a099);
  a524=(a059*a524);
  a524=(a332*a524);
  a171=arg[6]? arg[6][116] : 0;
  a445=arg[6]? arg[6][117] : 0;
  a344=(a445-a171);
  a344=(a305*a344);
  a541=arg[6]? arg[6][118] : 0;
  a546=arg[6]? arg[6][122] : 0;
  a541=(a541-a546);
  a553=(a008*a553);
  a553=(a022*a553);
  a552=(a294*a184);
  a553=(a553+a552);
  a553=(a024*a553);
  a553=(a200*a553);
  a541=(a541+a553);
  a541=(a541/a300);
  a481=(a272*a481);
  a481=(a283*a481);
  a481=(a200*a481);
  a481=(a299*a481);
  a481=(a080*a481);
  a552=(a293*a481);
  a552=(a541-a552);
  a552=(a301*a552);
  a552=(a303*a552);
  a520=(2.*a552);
  a534=(a446*a552);
  a444=(a302*a534);
  a465=(a304*a552);
  a444=(a444+a465);
  a520=(a520-a444);
  a520=(a228*a520);
  a553=(a553-a546);
  a553=(a553/a300);
  a546=(a306*a481);
  a546=(a553-a546);
  a546=(a307*a546);
  a546=(a309*a546);
  a444=(2.*a546);
  a465=(a112*a546);
  a463=(a308*a465);
  a542=(a310*a546);
  a463=(a463+a542);
  a444=(a444-a463);
  a444=(a208*a444);
  a463=(a312*a481);
  a463=(a553-a463);
  a463=(a313*a463);
  a463=(a315*a463);
  a542=(2.*a463);
  a532=(a132*a463);
  a525=(a314*a532);
  a535=(a316*a463);
  a525=(a525+a535);
  a542=(a542-a525);
  a542=(a478*a542);
  a444=(a444+a542);
  a542=(a317*a481);
  a553=(a553-a542);
  a553=(a318*a553);
  a553=(a320*a553);
  a542=(2.*a553);
  a525=(a470*a553);
  a535=(a319*a525);
  a487=(a321*a553);
  a535=(a535+a487);
  a542=(a542-a535);
  a542=(a494*a542);
  a444=(a444+a542);
  a520=(a520-a444);
  a444=(a311*a481);
  a444=(a541-a444);
  a444=(a322*a444);
  a444=(a324*a444);
  a542=(2.*a444);
  a535=(a486*a444);
  a487=(a323*a535);
  a556=(a325*a444);
  a487=(a487+a556);
  a542=(a542-a487);
  a542=(a503*a542);
  a520=(a520+a542);
  a481=(a326*a481);
  a541=(a541-a481);
  a541=(a025*a541);
  a541=(a328*a541);
  a481=(2.*a541);
  a542=(a290*a541);
  a487=(a327*a542);
  a556=(a329*a541);
  a487=(a487+a556);
  a481=(a481-a487);
  a481=(a489*a481);
  a520=(a520+a481);
  a520=(a289?a520:0);
  a465=(a021*a465);
  a465=(a308*a465);
  a481=(a331*a546);
  a465=(a465+a481);
  a546=(a546+a463);
  a546=(a546+a553);
  a465=(a465-a546);
  a532=(a021*a532);
  a532=(a314*a532);
  a463=(a333*a463);
  a532=(a532+a463);
  a465=(a465+a532);
  a525=(a021*a525);
  a525=(a319*a525);
  a553=(a334*a553);
  a525=(a525+a553);
  a465=(a465+a525);
  a534=(a008*a534);
  a534=(a302*a534);
  a525=(a335*a552);
  a534=(a534+a525);
  a465=(a465+a534);
  a535=(a008*a535);
  a535=(a323*a535);
  a534=(a336*a444);
  a535=(a535+a534);
  a465=(a465+a535);
  a542=(a008*a542);
  a542=(a327*a542);
  a535=(a337*a541);
  a542=(a542+a535);
  a465=(a465+a542);
  a465=(a465+a552);
  a465=(a465+a444);
  a465=(a465+a541);
  a465=(a330?a465:0);
  a520=(a520+a465);
  a520=(a288*a520);
  a344=(a344+a520);
  a344=(a171+a344);
  a344=(a285?a344:0);
  a445=(a292?a445:0);
  a171=(a291?a171:0);
  a445=(a445+a171);
  a445=(a338?a445:0);
  a344=(a344+a445);
  a445=(a268*a344);
  a524=(a524+a445);
  a462=(a462+a524);
  a550=(a191*a550);
  a255=(a255-a476);
  a255=(a255+a504);
  a255=(a266*a255);
  a550=(a550+a255);
  a550=(-a550);
  a550=(a296?a550:0);
  a462=(a462+a550);
  a545=(a545+a529);
  a545=(a545+a549);
  a545=(a480-a545);
  a545=(a545+a099);
  a529=arg[6]? arg[6][127] : 0;
  a529=(a271*a529);
  a550=arg[6]? arg[6][128] : 0;
  a550=(a550+a521);
  a550=(a287*a550);
  a550=(a153*a550);
  a529=(a529+a550);
  a545=(a545-a529);
  a545=(a516*a545);
  a545=(a332*a545);
  a529=(a286*a344);
  a545=(a545+a529);
  a462=(a462-a545);
  if (res[1]!=0) res[1][202]=a462;
  if (res[1]!=0) res[1][203]=a344;
  a549=(a549+a480);
  a549=(a549-a099);
  if (res[1]!=0) res[1][204]=a549;
  a549=arg[6]? arg[6][65] : 0;
  a099=(a163*a549);
  a517=(a156*a517);
  a099=(a099+a517);
  a517=(a281*a099);
  a007=(a282*a007);
  a452=(a452-a458);
  a458=(a016*a452);
  a007=(a007+a458);
  a062=(a062+a007);
  a007=(a062-a493);
  a458=arg[6]? arg[6][72] : 0;
  a480=(a340*a458);
  a344=arg[6]? arg[6][73] : 0;
  a462=(a024*a184);
  a344=(a344+a462);
  a462=(a339*a344);
  a545=(a297*a462);
  a480=(a480+a545);
  a007=(a007+a480);
  a545=(a269*a007);
  a517=(a517+a545);
  if (res[1]!=0) res[1][205]=a517;
  a099=(a343*a099);
  a071=(a282*a071);
  a452=(a038*a452);
  a071=(a071+a452);
  a452=(a508-a071);
  a458=(a339*a458);
  a344=(a340*a344);
  a344=(a297*a344);
  a458=(a458-a344);
  a452=(a452+a458);
  a344=(a269*a452);
  a099=(a099+a344);
  if (res[1]!=0) res[1][206]=a099;
  if (res[1]!=0) res[1][207]=a007;
  if (res[1]!=0) res[1][208]=a452;
  a007=(a477*a007);
  a452=(a207*a452);
  a007=(a007+a452);
  a007=(a007/a453);
  if (res[1]!=0) res[1][209]=a007;
  a452=arg[6]? arg[6][74] : 0;
  a099=(a452-a007);
  if (res[1]!=0) res[1][210]=a099;
  a099=arg[6]? arg[6][129] : 0;
  a099=(a156*a099);
  a549=(a347*a549);
  a099=(a099+a549);
  a099=(a345*a099);
  a007=(a348*a007);
  a099=(a099+a007);
  a099=(a340*a099);
  a462=(a349*a462);
  a099=(a099+a462);
  if (res[1]!=0) res[1][211]=a099;
  a099=arg[6]? arg[6][75] : 0;
  a099=(a151*a099);
  a099=(a351*a099);
  a462=arg[6]? arg[6][76] : 0;
  a462=(a350*a462);
  a099=(a099+a462);
  a099=(a354*a099);
  a462=arg[6]? arg[6][77] : 0;
  a462=(a353*a462);
  a462=(a352*a462);
  a099=(a099+a462);
  a099=(a099/a356);
  a462=arg[6]? arg[6][79] : 0;
  a007=(a355*a462);
  a099=(a099-a007);
  a007=(a223*a099);
  a007=(a380*a007);
  a462=(a462/a346);
  a549=(a359*a452);
  a462=(a462-a549);
  a462=(a495*a462);
  a462=(a462/a363);
  a062=(a062+a480);
  a062=(a062-a493);
  a493=(a235*a062);
  a508=(a508+a458);
  a508=(a508-a071);
  a071=(a455*a508);
  a493=(a493+a071);
  a071=(a493/a342);
  a458=(a482*a452);
  a480=(a456*a458);
  a071=(a071-a480);
  a480=(a361*a071);
  a480=(a480/a362);
  a549=(a100*a071);
  a344=(a447*a549);
  a480=(a480-a344);
  a344=(a150*a480);
  a462=(a462+a344);
  a344=(a462/a365);
  a517=(a480/a364);
  a545=(a298*a517);
  a344=(a344+a545);
  a344=(a379*a344);
  a480=(a368*a480);
  a545=(a367*a517);
  a545=(a242*a545);
  a529=(a341*a545);
  a480=(a480+a529);
  a529=(a284*a480);
  a550=(a480+a529);
  a529=(a369*a529);
  a521=(a370*a480);
  a529=(a529+a521);
  a550=(a550+a529);
  a529=(a369*a529);
  a521=(a372*a480);
  a529=(a529+a521);
  a550=(a550+a529);
  a529=(a369*a529);
  a521=(a373*a480);
  a529=(a529+a521);
  a550=(a550+a529);
  a529=(a369*a529);
  a521=(a374*a480);
  a529=(a529+a521);
  a521=(a550+a529);
  a529=(a369*a529);
  a255=(a375*a480);
  a529=(a529+a255);
  a521=(a521+a529);
  a529=(a369*a529);
  a255=(a377*a480);
  a529=(a529+a255);
  a255=(a521+a529);
  a529=(a369*a529);
  a480=(a378*a480);
  a529=(a529+a480);
  a255=(a255+a529);
  a255=(a357*a255);
  a255=(a366*a255);
  a344=(a344+a255);
  a344=(a358*a344);
  a007=(a007+a344);
  a344=(a384*a007);
  a255=(a382*a062);
  a549=(a549/a383);
  a549=(a295*a549);
  a529=(a011*a549);
  a255=(a255-a529);
  a255=(a255/a346);
  a529=(a443*a452);
  a255=(a255-a529);
  a529=(a381*a255);
  a344=(a344+a529);
  a099=(a159*a099);
  a529=(a376*a099);
  a480=(a388*a462);
  a504=(a545/a365);
  a476=(a215*a517);
  a504=(a504+a476);
  a504=(a360*a504);
  a480=(a480+a504);
  a480=(a386*a480);
  a521=(a357*a521);
  a521=(a389*a521);
  a480=(a480+a521);
  a480=(a387*a480);
  a529=(a529+a480);
  a480=(a392*a529);
  a521=arg[6]? arg[6][78] : 0;
  a521=(2.*a521);
  a504=(a391*a521);
  a476=(a390*a504);
  a480=(a480-a476);
  a476=(a401*a480);
  a184=(2.*a184);
  a184=(a024*a184);
  a184=(2.*a184);
  a524=(a395*a184);
  a445=(a399*a524);
  a171=(a382*a508);
  a520=(a037*a549);
  a171=(a171-a520);
  a171=(a171/a346);
  a520=(a498*a452);
  a171=(a171-a520);
  a520=(a502*a171);
  a465=(a514*a255);
  a520=(a520-a465);
  a465=(a397*a520);
  a541=(a398*a171);
  a465=(a465+a541);
  a541=(a384*a171);
  a444=(a397*a255);
  a541=(a541+a444);
  a541=(2.*a541);
  a444=(a384*a541);
  a552=(a400*a255);
  a444=(a444+a552);
  a465=(a465-a444);
  a444=(a396*a465);
  a445=(a445+a444);
  a520=(a384*a520);
  a444=(a398*a255);
  a520=(a520+a444);
  a541=(a397*a541);
  a444=(a400*a171);
  a541=(a541+a444);
  a520=(a520+a541);
  a541=(a395*a520);
  a184=(a396*a184);
  a444=(a402*a184);
  a541=(a541-a444);
  a445=(a445-a541);
  a541=(a393*a445);
  a476=(a476+a541);
  a344=(a344+a476);
  a529=(a391*a529);
  a521=(a392*a521);
  a476=(a390*a521);
  a529=(a529+a476);
  a476=(a404*a529);
  a541=(a395*a465);
  a444=(a399*a184);
  a541=(a541-a444);
  a444=(a402*a524);
  a552=(a396*a520);
  a444=(a444+a552);
  a541=(a541+a444);
  a444=(a403*a541);
  a476=(a476+a444);
  a344=(a344-a476);
  a099=(a371*a099);
  a462=(a405*a462);
  a545=(a166*a545);
  a545=(a545/a365);
  a517=(a467*a517);
  a545=(a545+a517);
  a545=(a360*a545);
  a462=(a462+a545);
  a462=(a407*a462);
  a550=(a357*a550);
  a550=(a406*a550);
  a462=(a462+a550);
  a462=(a387*a462);
  a099=(a099+a462);
  a462=(a392*a099);
  a504=(a408*a504);
  a462=(a462-a504);
  a504=(a413*a462);
  a550=(a411*a524);
  a545=(a397*a465);
  a517=(a399*a171);
  a545=(a545+a517);
  a517=(a384*a520);
  a476=(a402*a255);
  a517=(a517+a476);
  a545=(a545-a517);
  a517=(a397*a545);
  a476=(a410*a171);
  a517=(a517+a476);
  a465=(a384*a465);
  a476=(a399*a255);
  a465=(a465+a476);
  a520=(a397*a520);
  a476=(a402*a171);
  a520=(a520+a476);
  a465=(a465+a520);
  a520=(a384*a465);
  a476=(a412*a255);
  a520=(a520+a476);
  a517=(a517-a520);
  a520=(a396*a517);
  a550=(a550+a520);
  a545=(a384*a545);
  a255=(a410*a255);
  a545=(a545+a255);
  a465=(a397*a465);
  a255=(a412*a171);
  a465=(a465+a255);
  a545=(a545+a465);
  a465=(a395*a545);
  a255=(a414*a184);
  a465=(a465-a255);
  a550=(a550-a465);
  a465=(a409*a550);
  a504=(a504+a465);
  a344=(a344-a504);
  a099=(a391*a099);
  a521=(a408*a521);
  a099=(a099+a521);
  a521=(a416*a099);
  a517=(a395*a517);
  a184=(a411*a184);
  a517=(a517-a184);
  a524=(a414*a524);
  a545=(a396*a545);
  a524=(a524+a545);
  a517=(a517+a524);
  a524=(a415*a517);
  a521=(a521+a524);
  a344=(a344+a521);
  a344=(a344/a382);
  a521=(a385*a549);
  a344=(a344+a521);
  if (res[1]!=0) res[1][212]=a344;
  a344=(a397*a007);
  a171=(a381*a171);
  a344=(a344+a171);
  a171=(a404*a480);
  a541=(a393*a541);
  a171=(a171+a541);
  a344=(a344+a171);
  a171=(a401*a529);
  a445=(a403*a445);
  a171=(a171+a445);
  a344=(a344+a171);
  a171=(a416*a462);
  a517=(a409*a517);
  a171=(a171+a517);
  a344=(a344+a171);
  a171=(a413*a099);
  a550=(a415*a550);
  a171=(a171+a550);
  a344=(a344+a171);
  a344=(a344/a382);
  a171=(a417*a549);
  a344=(a344+a171);
  if (res[1]!=0) res[1][213]=a344;
  a007=(a419*a007);
  a071=(a071/a485);
  a071=(a382*a071);
  a344=(a418*a549);
  a071=(a071-a344);
  a344=(a381*a071);
  a007=(a007+a344);
  a007=(a007/a382);
  a344=(a420*a549);
  a007=(a007+a344);
  if (res[1]!=0) res[1][214]=a007;
  a480=(a422*a480);
  a007=(a421*a071);
  a344=(a519*a071);
  a171=(a419*a344);
  a007=(a007+a171);
  a171=(a393*a007);
  a480=(a480+a171);
  a480=(a480/a382);
  a171=(a423*a549);
  a480=(a480+a171);
  if (res[1]!=0) res[1][215]=a480;
  a529=(a422*a529);
  a007=(a403*a007);
  a529=(a529+a007);
  a529=(a529/a382);
  a007=(a424*a549);
  a529=(a529+a007);
  if (res[1]!=0) res[1][216]=a529;
  a462=(a426*a462);
  a071=(a425*a071);
  a344=(a222*a344);
  a344=(a419*a344);
  a071=(a071+a344);
  a344=(a409*a071);
  a462=(a462+a344);
  a462=(a462/a382);
  a344=(a427*a549);
  a462=(a462+a344);
  if (res[1]!=0) res[1][217]=a462;
  a099=(a426*a099);
  a071=(a415*a071);
  a099=(a099+a071);
  a099=(a099/a382);
  a549=(a428*a549);
  a099=(a099+a549);
  if (res[1]!=0) res[1][218]=a099;
  a062=(a429*a062);
  a099=arg[6]? arg[6][80] : 0;
  a549=(a011*a099);
  a062=(a062+a549);
  a549=(a433*a062);
  a458=(a432*a458);
  a493=(a019*a493);
  a458=(a458+a493);
  a458=(a458/a459);
  a452=(a458-a452);
  a452=(a474*a452);
  a493=(a430*a452);
  a549=(a549+a493);
  a549=(a549/a431);
  a493=(a434*a458);
  a549=(a549-a493);
  a508=(a429*a508);
  a493=(a037*a099);
  a508=(a508+a493);
  a493=(a436*a508);
  a071=arg[6]? arg[6][81] : 0;
  a462=(a435*a071);
  a493=(a493+a462);
  a493=(a433*a493);
  a462=(a437*a452);
  a493=(a493+a462);
  a493=(a439*a493);
  a493=(a493/a431);
  a462=(a438*a458);
  a493=(a493-a462);
  a549=(a549+a493);
  a549=(-a549);
  if (res[1]!=0) res[1][219]=a549;
  a062=(a436*a062);
  a071=(a430*a071);
  a062=(a062+a071);
  a062=(a433*a062);
  a071=(a440*a452);
  a062=(a062+a071);
  a062=(a439*a062);
  a062=(a062/a431);
  a071=(a441*a458);
  a062=(a062-a071);
  a508=(a433*a508);
  a071=(a435*a452);
  a508=(a508+a071);
  a508=(a508/a431);
  a458=(a442*a458);
  a508=(a508-a458);
  a062=(a062-a508);
  if (res[1]!=0) res[1][220]=a062;
  a099=(a433*a099);
  a452=(a429*a452);
  a099=(a099+a452);
  if (res[1]!=0) res[1][221]=a099;
  if (res[1]!=0) res[1][222]=a105;
  if (res[1]!=0) res[1][223]=a522;
  if (res[1]!=0) res[1][224]=a472;
  if (res[1]!=0) res[1][225]=a448;
  if (res[1]!=0) res[1][226]=a531;
  if (res[1]!=0) res[1][227]=a464;
  a464=arg[6]? arg[6][176] : 0;
  a531=(a000*a464);
  a448=(a005*a531);
  a472=arg[6]? arg[6][167] : 0;
  a472=(a003*a472);
  a522=(a002*a472);
  a448=(a448+a522);
  a522=(a049*a448);
  a105=arg[6]? arg[6][164] : 0;
  a105=(a008*a105);
  a099=arg[4]? arg[4][20] : 0;
  a452=arg[4]? arg[4][24] : 0;
  a452=(a099-a452);
  a062=arg[6]? arg[6][135] : 0;
  a508=(a013*a062);
  a458=arg[4]? arg[4][23] : 0;
  a071=(a012*a458);
  a508=(a508+a071);
  a508=(a452+a508);
  a071=arg[6]? arg[6][153] : 0;
  a549=(a016*a071);
  a493=arg[4]? arg[4][28] : 0;
  a462=(a015*a493);
  a549=(a549+a462);
  a508=(a508-a549);
  a549=arg[6]? arg[6][152] : 0;
  a462=(a018*a549);
  a344=arg[4]? arg[4][27] : 0;
  a529=(a017*a344);
  a462=(a462+a529);
  a508=(a508-a462);
  a529=(a034*a508);
  a007=arg[6]? arg[6][133] : 0;
  a480=(a021*a007);
  a480=(a024*a480);
  a171=(a028*a480);
  a550=arg[6]? arg[6][165] : 0;
  a550=(a550/a027);
  a517=arg[6]? arg[6][166] : 0;
  a445=(a026*a517);
  a550=(a550-a445);
  a445=(a023*a550);
  a171=(a171-a445);
  a445=(a030*a171);
  a541=(a032*a445);
  a171=(a029*a171);
  a521=(a020*a171);
  a524=(a541-a521);
  a545=(a014*a524);
  a529=(a529+a545);
  a529=(a105+a529);
  a545=arg[4]? arg[4][21] : 0;
  a184=arg[4]? arg[4][25] : 0;
  a184=(a545-a184);
  a504=(a038*a071);
  a465=arg[4]? arg[4][26] : 0;
  a255=(a015*a465);
  a504=(a504+a255);
  a504=(a184+a504);
  a255=arg[6]? arg[6][151] : 0;
  a520=(a018*a255);
  a344=(a040*a344);
  a520=(a520+a344);
  a504=(a504+a520);
  a344=(a042*a062);
  a476=arg[4]? arg[4][22] : 0;
  a444=(a012*a476);
  a344=(a344+a444);
  a504=(a504-a344);
  a344=(a046*a504);
  a444=(a044*a445);
  a552=(a032*a171);
  a542=(a444-a552);
  a535=(a039*a542);
  a344=(a344+a535);
  a529=(a529+a344);
  a529=(a450*a529);
  a529=(a047*a529);
  a344=(a006*a529);
  a522=(a522+a344);
  a344=(a034*a522);
  a524=(a050*a524);
  a344=(a344+a524);
  a524=arg[6]? arg[6][169] : 0;
  a535=(a056*a524);
  a534=arg[5]? arg[5][20] : 0;
  a525=arg[5]? arg[5][24] : 0;
  a525=(a534-a525);
  a553=(a055*a062);
  a532=arg[5]? arg[5][23] : 0;
  a463=(a012*a532);
  a553=(a553+a463);
  a553=(a525+a553);
  a463=(a057*a071);
  a546=arg[5]? arg[5][28] : 0;
  a481=(a015*a546);
  a463=(a463+a481);
  a553=(a553-a463);
  a549=(a058*a549);
  a463=arg[5]? arg[5][27] : 0;
  a481=(a017*a463);
  a549=(a549+a481);
  a553=(a553-a549);
  a553=(a052*a553);
  a535=(a535+a553);
  a344=(a344-a535);
  a535=(a064*a448);
  a553=(a031*a508);
  a481=(a060*a445);
  a521=(a481-a521);
  a487=(a014*a521);
  a553=(a553+a487);
  a553=(a105+a553);
  a487=(a045*a504);
  a444=(a444+a552);
  a556=(a039*a444);
  a487=(a487+a556);
  a553=(a553+a487);
  a553=(a484*a553);
  a553=(a063*a553);
  a487=(a006*a553);
  a535=(a535+a487);
  a487=(a031*a535);
  a521=(a065*a521);
  a487=(a487+a521);
  a344=(a344+a487);
  a487=(a077*a448);
  a521=(a070*a508);
  a556=(a068*a445);
  a523=(a066*a171);
  a449=(a556-a523);
  a555=(a014*a449);
  a521=(a521+a555);
  a521=(a105+a521);
  a555=(a075*a504);
  a461=(a073*a445);
  a540=(a068*a171);
  a557=(a461-a540);
  a530=(a039*a557);
  a555=(a555+a530);
  a521=(a521+a555);
  a521=(a469*a521);
  a521=(a076*a521);
  a555=(a006*a521);
  a487=(a487+a555);
  a555=(a070*a487);
  a449=(a078*a449);
  a555=(a555+a449);
  a344=(a344+a555);
  a555=(a083*a448);
  a449=(a067*a508);
  a530=(a079*a445);
  a523=(a530-a523);
  a061=(a014*a523);
  a449=(a449+a061);
  a449=(a105+a449);
  a061=(a074*a504);
  a461=(a461+a540);
  a528=(a039*a461);
  a061=(a061+a528);
  a449=(a449+a061);
  a449=(a492*a449);
  a449=(a082*a449);
  a061=(a006*a449);
  a555=(a555+a061);
  a061=(a067*a555);
  a523=(a084*a523);
  a061=(a061+a523);
  a344=(a344+a061);
  a061=(a096*a448);
  a523=(a089*a508);
  a528=(a087*a445);
  a475=(a085*a171);
  a536=(a528-a475);
  a537=(a014*a536);
  a523=(a523+a537);
  a523=(a105+a523);
  a537=(a094*a504);
  a543=(a092*a445);
  a539=(a087*a171);
  a548=(a543-a539);
  a551=(a039*a548);
  a537=(a537+a551);
  a523=(a523+a537);
  a523=(a491*a523);
  a523=(a095*a523);
  a537=(a006*a523);
  a061=(a061+a537);
  a537=(a089*a061);
  a536=(a097*a536);
  a537=(a537+a536);
  a344=(a344+a537);
  a537=(a102*a448);
  a536=(a086*a508);
  a551=(a098*a445);
  a475=(a551-a475);
  a009=(a014*a475);
  a536=(a536+a009);
  a536=(a105+a536);
  a009=(a093*a504);
  a543=(a543+a539);
  a547=(a039*a543);
  a009=(a009+a547);
  a536=(a536+a009);
  a536=(a501*a536);
  a536=(a101*a536);
  a009=(a006*a536);
  a537=(a537+a009);
  a009=(a086*a537);
  a475=(a103*a475);
  a009=(a009+a475);
  a344=(a344+a009);
  a009=(a109*a448);
  a475=(a033*a508);
  a547=(a044*a171);
  a541=(a541-a547);
  a451=(a014*a541);
  a475=(a475+a451);
  a475=(a105+a475);
  a451=(a107*a504);
  a526=(a020*a445);
  a471=(a526-a552);
  a152=(a039*a471);
  a451=(a451+a152);
  a475=(a475+a451);
  a475=(a500*a475);
  a475=(a108*a475);
  a451=(a006*a475);
  a009=(a009+a451);
  a451=(a033*a009);
  a541=(a110*a541);
  a451=(a451+a541);
  a344=(a344+a451);
  a451=(a116*a448);
  a541=(a069*a508);
  a152=(a073*a171);
  a556=(a556-a152);
  a510=(a014*a556);
  a541=(a541+a510);
  a541=(a105+a541);
  a510=(a114*a504);
  a533=(a066*a445);
  a460=(a533-a540);
  a454=(a039*a460);
  a510=(a510+a454);
  a541=(a541+a510);
  a541=(a468*a541);
  a541=(a115*a541);
  a510=(a006*a541);
  a451=(a451+a510);
  a510=(a069*a451);
  a556=(a117*a556);
  a510=(a510+a556);
  a344=(a344+a510);
  a510=(a123*a448);
  a556=(a088*a508);
  a454=(a092*a171);
  a528=(a528-a454);
  a496=(a014*a528);
  a556=(a556+a496);
  a556=(a105+a556);
  a496=(a121*a504);
  a473=(a085*a445);
  a527=(a473-a539);
  a511=(a039*a527);
  a496=(a496+a511);
  a556=(a556+a496);
  a556=(a490*a556);
  a556=(a122*a556);
  a496=(a006*a556);
  a510=(a510+a496);
  a496=(a088*a510);
  a528=(a124*a528);
  a496=(a496+a528);
  a344=(a344+a496);
  a496=(a125*a448);
  a528=(a104*a508);
  a481=(a481-a547);
  a547=(a014*a481);
  a528=(a528+a547);
  a528=(a105+a528);
  a547=(a106*a504);
  a526=(a526+a552);
  a552=(a039*a526);
  a547=(a547+a552);
  a528=(a528+a547);
  a528=(a499*a528);
  a528=(a043*a528);
  a547=(a006*a528);
  a496=(a496+a547);
  a547=(a104*a496);
  a481=(a126*a481);
  a547=(a547+a481);
  a344=(a344+a547);
  a547=(a127*a448);
  a481=(a111*a508);
  a530=(a530-a152);
  a152=(a014*a530);
  a481=(a481+a152);
  a481=(a105+a481);
  a152=(a113*a504);
  a533=(a533+a540);
  a540=(a039*a533);
  a152=(a152+a540);
  a481=(a481+a152);
  a481=(a488*a481);
  a481=(a072*a481);
  a152=(a006*a481);
  a547=(a547+a152);
  a152=(a111*a547);
  a530=(a128*a530);
  a152=(a152+a530);
  a344=(a344+a152);
  a152=(a129*a448);
  a530=(a118*a508);
  a551=(a551-a454);
  a454=(a014*a551);
  a530=(a530+a454);
  a530=(a105+a530);
  a454=(a120*a504);
  a473=(a473+a539);
  a539=(a039*a473);
  a454=(a454+a539);
  a530=(a530+a454);
  a530=(a497*a530);
  a530=(a091*a530);
  a454=(a006*a530);
  a152=(a152+a454);
  a454=(a118*a152);
  a551=(a130*a551);
  a454=(a454+a551);
  a344=(a344+a454);
  a454=(a135*a448);
  a551=(a030*a508);
  a539=(a014*a171);
  a551=(a551-a539);
  a539=(a105+a551);
  a540=(a029*a504);
  a552=(a039*a445);
  a540=(a540+a552);
  a539=(a539-a540);
  a539=(a506*a539);
  a539=(a134*a539);
  a552=(a006*a539);
  a454=(a454+a552);
  a454=(a030*a454);
  a552=(a136*a171);
  a454=(a454-a552);
  a344=(a344+a454);
  a464=(a137*a464);
  a454=(a005*a464);
  a472=(a001*a472);
  a454=(a454+a472);
  a472=(a133*a454);
  a105=(a105+a540);
  a105=(a105-a551);
  a105=(a479*a105);
  a105=(a131*a105);
  a551=(a138*a105);
  a472=(a472+a551);
  a551=(a030*a472);
  a171=(a139*a171);
  a551=(a551-a171);
  a344=(a344+a551);
  if (res[1]!=0) res[1][228]=a344;
  a522=(a046*a522);
  a542=(a050*a542);
  a522=(a522+a542);
  a524=(a143*a524);
  a542=arg[5]? arg[5][21] : 0;
  a344=arg[5]? arg[5][25] : 0;
  a344=(a542-a344);
  a551=(a142*a071);
  a171=arg[5]? arg[5][26] : 0;
  a540=(a015*a171);
  a551=(a551+a540);
  a551=(a344+a551);
  a255=(a058*a255);
  a463=(a040*a463);
  a255=(a255+a463);
  a551=(a551+a255);
  a463=(a145*a062);
  a540=arg[5]? arg[5][22] : 0;
  a552=(a012*a540);
  a463=(a463+a552);
  a551=(a551-a463);
  a551=(a052*a551);
  a524=(a524+a551);
  a522=(a522-a524);
  a535=(a045*a535);
  a444=(a065*a444);
  a535=(a535+a444);
  a522=(a522+a535);
  a487=(a075*a487);
  a557=(a078*a557);
  a487=(a487+a557);
  a522=(a522+a487);
  a555=(a074*a555);
  a461=(a084*a461);
  a555=(a555+a461);
  a522=(a522+a555);
  a061=(a094*a061);
  a548=(a097*a548);
  a061=(a061+a548);
  a522=(a522+a061);
  a537=(a093*a537);
  a543=(a103*a543);
  a537=(a537+a543);
  a522=(a522+a537);
  a009=(a107*a009);
  a471=(a110*a471);
  a009=(a009+a471);
  a522=(a522+a009);
  a451=(a114*a451);
  a460=(a117*a460);
  a451=(a451+a460);
  a522=(a522+a451);
  a510=(a121*a510);
  a527=(a124*a527);
  a510=(a510+a527);
  a522=(a522+a510);
  a496=(a106*a496);
  a526=(a126*a526);
  a496=(a496+a526);
  a522=(a522+a496);
  a547=(a113*a547);
  a533=(a128*a533);
  a547=(a547+a533);
  a522=(a522+a547);
  a152=(a120*a152);
  a473=(a130*a473);
  a152=(a152+a473);
  a522=(a522+a152);
  a448=(a133*a448);
  a105=(a006*a105);
  a448=(a448+a105);
  a448=(a029*a448);
  a105=(a146*a445);
  a448=(a448+a105);
  a522=(a522+a448);
  a448=(a135*a454);
  a539=(a138*a539);
  a448=(a448+a539);
  a539=(a029*a448);
  a445=(a147*a445);
  a539=(a539+a445);
  a522=(a522+a539);
  if (res[1]!=0) res[1][229]=a522;
  if (res[1]!=0) res[1][230]=a448;
  a522=(a049*a454);
  a529=(a138*a529);
  a522=(a522+a529);
  if (res[1]!=0) res[1][231]=a522;
  a529=(a077*a454);
  a521=(a138*a521);
  a529=(a529+a521);
  if (res[1]!=0) res[1][232]=a529;
  a521=(a096*a454);
  a523=(a138*a523);
  a521=(a521+a523);
  if (res[1]!=0) res[1][233]=a521;
  a523=(a123*a454);
  a556=(a138*a556);
  a523=(a523+a556);
  if (res[1]!=0) res[1][234]=a523;
  a556=(a116*a454);
  a541=(a138*a541);
  a556=(a556+a541);
  if (res[1]!=0) res[1][235]=a556;
  a541=(a109*a454);
  a475=(a138*a475);
  a541=(a541+a475);
  if (res[1]!=0) res[1][236]=a541;
  if (res[1]!=0) res[1][237]=a472;
  a475=(a125*a454);
  a528=(a138*a528);
  a475=(a475+a528);
  if (res[1]!=0) res[1][238]=a475;
  a528=(a127*a454);
  a481=(a138*a481);
  a528=(a528+a481);
  if (res[1]!=0) res[1][239]=a528;
  a481=(a129*a454);
  a530=(a138*a530);
  a481=(a481+a530);
  if (res[1]!=0) res[1][240]=a481;
  a530=(a102*a454);
  a536=(a138*a536);
  a530=(a530+a536);
  if (res[1]!=0) res[1][241]=a530;
  a536=(a083*a454);
  a449=(a138*a449);
  a536=(a536+a449);
  if (res[1]!=0) res[1][242]=a536;
  a454=(a064*a454);
  a553=(a138*a553);
  a454=(a454+a553);
  if (res[1]!=0) res[1][243]=a454;
  a517=(a159*a517);
  a517=(a161*a517);
  a553=arg[6]? arg[6][168] : 0;
  a553=(a160*a553);
  a517=(a517+a553);
  a517=(a163*a517);
  a553=(a394*a007);
  a449=(a162*a553);
  a517=(a517+a449);
  a517=(a165*a517);
  a449=(a081*a550);
  a449=(a164*a449);
  a517=(a517-a449);
  a448=(a448+a517);
  if (res[1]!=0) res[1][244]=a448;
  a522=(a522+a517);
  if (res[1]!=0) res[1][245]=a522;
  a529=(a529+a517);
  if (res[1]!=0) res[1][246]=a529;
  a521=(a521+a517);
  if (res[1]!=0) res[1][247]=a521;
  a523=(a523+a517);
  if (res[1]!=0) res[1][248]=a523;
  a556=(a556+a517);
  if (res[1]!=0) res[1][249]=a556;
  a541=(a541+a517);
  if (res[1]!=0) res[1][250]=a541;
  a472=(a472+a517);
  if (res[1]!=0) res[1][251]=a472;
  a475=(a475+a517);
  if (res[1]!=0) res[1][252]=a475;
  a528=(a528+a517);
  if (res[1]!=0) res[1][253]=a528;
  a481=(a481+a517);
  if (res[1]!=0) res[1][254]=a481;
  a530=(a530+a517);
  if (res[1]!=0) res[1][255]=a530;
  a536=(a536+a517);
  if (res[1]!=0) res[1][256]=a536;
  a454=(a454+a517);
  if (res[1]!=0) res[1][257]=a454;
  a454=(a008*a007);
  a454=(a024*a454);
  a517=(a028*a454);
  a550=(a158*a550);
  a517=(a517-a550);
  if (res[1]!=0) res[1][258]=a517;
  if (res[1]!=0) res[1][259]=a517;
  if (res[1]!=0) res[1][260]=a517;
  if (res[1]!=0) res[1][261]=a517;
  if (res[1]!=0) res[1][262]=a517;
  if (res[1]!=0) res[1][263]=a517;
  if (res[1]!=0) res[1][264]=a517;
  if (res[1]!=0) res[1][265]=a517;
  if (res[1]!=0) res[1][266]=a517;
  if (res[1]!=0) res[1][267]=a517;
  if (res[1]!=0) res[1][268]=a517;
  if (res[1]!=0) res[1][269]=a517;
  if (res[1]!=0) res[1][270]=a517;
  if (res[1]!=0) res[1][271]=a517;
  a531=(a169*a531);
  a517=arg[6]? arg[6][173] : 0;
  a517=(a004*a517);
  a550=(a002*a517);
  a531=(a531+a550);
  a550=(a189*a531);
  a536=arg[6]? arg[6][170] : 0;
  a536=(a008*a536);
  a530=(a173*a493);
  a481=arg[6]? arg[6][134] : 0;
  a528=(a481-a071);
  a475=(a016*a528);
  a530=(a530+a475);
  a530=(a452+a530);
  a530=(a530-a462);
  a475=(a175*a458);
  a472=(a481-a062);
  a541=(a013*a472);
  a475=(a475+a541);
  a530=(a530-a475);
  a475=(a183*a530);
  a480=(a178*a480);
  a541=arg[6]? arg[6][171] : 0;
  a541=(a541/a177);
  a556=arg[6]? arg[6][172] : 0;
  a523=(a176*a556);
  a541=(a541-a523);
  a523=(a023*a541);
  a480=(a480-a523);
  a523=(a180*a480);
  a521=(a032*a523);
  a480=(a179*a480);
  a529=(a020*a480);
  a522=(a521-a529);
  a448=(a174*a522);
  a475=(a475+a448);
  a475=(a536+a475);
  a184=(a184+a520);
  a520=(a175*a476);
  a448=(a042*a472);
  a520=(a520+a448);
  a520=(a184+a520);
  a448=(a173*a465);
  a449=(a038*a528);
  a448=(a448+a449);
  a520=(a520-a448);
  a448=(a187*a520);
  a449=(a044*a523);
  a539=(a032*a480);
  a445=(a449-a539);
  a105=(a041*a445);
  a448=(a448+a105);
  a475=(a475+a448);
  a475=(a466*a475);
  a475=(a188*a475);
  a448=(a170*a475);
  a550=(a550+a448);
  a448=(a183*a550);
  a522=(a190*a522);
  a448=(a448+a522);
  a522=arg[6]? arg[6][175] : 0;
  a105=(a054*a522);
  a546=(a173*a546);
  a152=(a057*a528);
  a546=(a546+a152);
  a525=(a525+a546);
  a525=(a525-a549);
  a549=(a175*a532);
  a546=(a055*a472);
  a549=(a549+a546);
  a525=(a525-a549);
  a525=(a192*a525);
  a105=(a105+a525);
  a448=(a448-a105);
  a105=(a195*a531);
  a525=(a181*a530);
  a549=(a060*a523);
  a529=(a549-a529);
  a546=(a174*a529);
  a525=(a525+a546);
  a525=(a536+a525);
  a546=(a186*a520);
  a449=(a449+a539);
  a152=(a041*a449);
  a546=(a546+a152);
  a525=(a525+a546);
  a525=(a483*a525);
  a525=(a194*a525);
  a546=(a170*a525);
  a105=(a105+a546);
  a546=(a181*a105);
  a529=(a196*a529);
  a546=(a546+a529);
  a448=(a448+a546);
  a546=(a205*a531);
  a529=(a199*a530);
  a152=(a068*a523);
  a473=(a066*a480);
  a547=(a152-a473);
  a533=(a174*a547);
  a529=(a529+a533);
  a529=(a536+a529);
  a533=(a203*a520);
  a496=(a073*a523);
  a526=(a068*a480);
  a510=(a496-a526);
  a527=(a041*a510);
  a533=(a533+a527);
  a529=(a529+a533);
  a529=(a090*a529);
  a529=(a204*a529);
  a533=(a170*a529);
  a546=(a546+a533);
  a533=(a199*a546);
  a547=(a206*a547);
  a533=(a533+a547);
  a448=(a448+a533);
  a533=(a210*a531);
  a547=(a197*a530);
  a527=(a079*a523);
  a473=(a527-a473);
  a451=(a174*a473);
  a547=(a547+a451);
  a547=(a536+a547);
  a451=(a202*a520);
  a496=(a496+a526);
  a460=(a041*a496);
  a451=(a451+a460);
  a547=(a547+a451);
  a547=(a518*a547);
  a547=(a209*a547);
  a451=(a170*a547);
  a533=(a533+a451);
  a451=(a197*a533);
  a473=(a211*a473);
  a451=(a451+a473);
  a448=(a448+a451);
  a451=(a220*a531);
  a473=(a214*a530);
  a460=(a087*a523);
  a009=(a085*a480);
  a471=(a460-a009);
  a537=(a174*a471);
  a473=(a473+a537);
  a473=(a536+a473);
  a537=(a218*a520);
  a543=(a092*a523);
  a061=(a087*a480);
  a548=(a543-a061);
  a555=(a041*a548);
  a537=(a537+a555);
  a473=(a473+a537);
  a473=(a512*a473);
  a473=(a219*a473);
  a537=(a170*a473);
  a451=(a451+a537);
  a537=(a214*a451);
  a471=(a221*a471);
  a537=(a537+a471);
  a448=(a448+a537);
  a537=(a225*a531);
  a471=(a212*a530);
  a555=(a098*a523);
  a009=(a555-a009);
  a461=(a174*a009);
  a471=(a471+a461);
  a471=(a536+a471);
  a461=(a217*a520);
  a543=(a543+a061);
  a487=(a041*a543);
  a461=(a461+a487);
  a471=(a471+a461);
  a471=(a507*a471);
  a471=(a224*a471);
  a461=(a170*a471);
  a537=(a537+a461);
  a461=(a212*a537);
  a009=(a226*a009);
  a461=(a461+a009);
  a448=(a448+a461);
  a461=(a232*a531);
  a009=(a182*a530);
  a487=(a044*a480);
  a521=(a521-a487);
  a557=(a174*a521);
  a009=(a009+a557);
  a009=(a536+a009);
  a557=(a230*a520);
  a535=(a020*a523);
  a444=(a535-a539);
  a524=(a041*a444);
  a557=(a557+a524);
  a009=(a009+a557);
  a009=(a515*a009);
  a009=(a231*a009);
  a557=(a170*a009);
  a461=(a461+a557);
  a557=(a182*a461);
  a521=(a233*a521);
  a557=(a557+a521);
  a448=(a448+a557);
  a557=(a239*a531);
  a521=(a198*a530);
  a524=(a073*a480);
  a152=(a152-a524);
  a551=(a174*a152);
  a521=(a521+a551);
  a521=(a536+a521);
  a551=(a237*a520);
  a463=(a066*a523);
  a552=(a463-a526);
  a511=(a041*a552);
  a551=(a551+a511);
  a521=(a521+a551);
  a521=(a119*a521);
  a521=(a238*a521);
  a551=(a170*a521);
  a557=(a557+a551);
  a551=(a198*a557);
  a152=(a240*a152);
  a551=(a551+a152);
  a448=(a448+a551);
  a551=(a246*a531);
  a152=(a213*a530);
  a511=(a092*a480);
  a460=(a460-a511);
  a544=(a174*a460);
  a152=(a152+a544);
  a152=(a536+a152);
  a544=(a244*a520);
  a554=(a085*a523);
  a538=(a554-a061);
  a558=(a041*a538);
  a544=(a544+a558);
  a152=(a152+a544);
  a152=(a035*a152);
  a152=(a245*a152);
  a544=(a170*a152);
  a551=(a551+a544);
  a544=(a213*a551);
  a460=(a247*a460);
  a544=(a544+a460);
  a448=(a448+a544);
  a544=(a248*a531);
  a460=(a227*a530);
  a549=(a549-a487);
  a487=(a174*a549);
  a460=(a460+a487);
  a460=(a536+a460);
  a487=(a229*a520);
  a535=(a535+a539);
  a539=(a041*a535);
  a487=(a487+a539);
  a460=(a460+a487);
  a460=(a509*a460);
  a460=(a185*a460);
  a487=(a170*a460);
  a544=(a544+a487);
  a487=(a227*a544);
  a549=(a249*a549);
  a487=(a487+a549);
  a448=(a448+a487);
  a487=(a250*a531);
  a549=(a234*a530);
  a527=(a527-a524);
  a524=(a174*a527);
  a549=(a549+a524);
  a549=(a536+a549);
  a524=(a236*a520);
  a463=(a463+a526);
  a526=(a041*a463);
  a524=(a524+a526);
  a549=(a549+a524);
  a549=(a457*a549);
  a549=(a201*a549);
  a524=(a170*a549);
  a487=(a487+a524);
  a524=(a234*a487);
  a527=(a251*a527);
  a524=(a524+a527);
  a448=(a448+a524);
  a524=(a252*a531);
  a527=(a241*a530);
  a555=(a555-a511);
  a511=(a174*a555);
  a527=(a527+a511);
  a527=(a536+a527);
  a511=(a243*a520);
  a554=(a554+a061);
  a061=(a041*a554);
  a511=(a511+a061);
  a527=(a527+a511);
  a527=(a513*a527);
  a527=(a216*a527);
  a511=(a170*a527);
  a524=(a524+a511);
  a511=(a241*a524);
  a555=(a253*a555);
  a511=(a511+a555);
  a448=(a448+a511);
  a511=(a258*a531);
  a555=(a180*a530);
  a061=(a174*a480);
  a555=(a555-a061);
  a061=(a536+a555);
  a526=(a179*a520);
  a539=(a041*a523);
  a526=(a526+a539);
  a061=(a061-a526);
  a061=(a505*a061);
  a061=(a257*a061);
  a539=(a170*a061);
  a511=(a511+a539);
  a511=(a180*a511);
  a539=(a259*a480);
  a511=(a511-a539);
  a448=(a448+a511);
  a464=(a169*a464);
  a517=(a001*a517);
  a464=(a464+a517);
  a517=(a256*a464);
  a536=(a536+a526);
  a536=(a536-a555);
  a536=(a254*a536);
  a536=(a048*a536);
  a555=(a260*a536);
  a517=(a517+a555);
  a555=(a180*a517);
  a480=(a261*a480);
  a555=(a555-a480);
  a448=(a448+a555);
  if (res[1]!=0) res[1][272]=a448;
  a550=(a187*a550);
  a445=(a190*a445);
  a550=(a550+a445);
  a522=(a141*a522);
  a344=(a344+a255);
  a255=(a175*a540);
  a472=(a145*a472);
  a255=(a255+a472);
  a344=(a344+a255);
  a171=(a173*a171);
  a528=(a142*a528);
  a171=(a171+a528);
  a344=(a344-a171);
  a344=(a192*a344);
  a522=(a522+a344);
  a550=(a550-a522);
  a105=(a186*a105);
  a449=(a196*a449);
  a105=(a105+a449);
  a550=(a550+a105);
  a546=(a203*a546);
  a510=(a206*a510);
  a546=(a546+a510);
  a550=(a550+a546);
  a533=(a202*a533);
  a496=(a211*a496);
  a533=(a533+a496);
  a550=(a550+a533);
  a451=(a218*a451);
  a548=(a221*a548);
  a451=(a451+a548);
  a550=(a550+a451);
  a537=(a217*a537);
  a543=(a226*a543);
  a537=(a537+a543);
  a550=(a550+a537);
  a461=(a230*a461);
  a444=(a233*a444);
  a461=(a461+a444);
  a550=(a550+a461);
  a557=(a237*a557);
  a552=(a240*a552);
  a557=(a557+a552);
  a550=(a550+a557);
  a551=(a244*a551);
  a538=(a247*a538);
  a551=(a551+a538);
  a550=(a550+a551);
  a544=(a229*a544);
  a535=(a249*a535);
  a544=(a544+a535);
  a550=(a550+a544);
  a487=(a236*a487);
  a463=(a251*a463);
  a487=(a487+a463);
  a550=(a550+a487);
  a524=(a243*a524);
  a554=(a253*a554);
  a524=(a524+a554);
  a550=(a550+a524);
  a531=(a256*a531);
  a536=(a170*a536);
  a531=(a531+a536);
  a531=(a179*a531);
  a536=(a144*a523);
  a531=(a531+a536);
  a550=(a550+a531);
  a531=(a258*a464);
  a061=(a260*a061);
  a531=(a531+a061);
  a061=(a179*a531);
  a523=(a262*a523);
  a061=(a061+a523);
  a550=(a550+a061);
  if (res[1]!=0) res[1][273]=a550;
  if (res[1]!=0) res[1][274]=a531;
  a550=(a189*a464);
  a475=(a260*a475);
  a550=(a550+a475);
  if (res[1]!=0) res[1][275]=a550;
  a475=(a205*a464);
  a529=(a260*a529);
  a475=(a475+a529);
  if (res[1]!=0) res[1][276]=a475;
  a529=(a220*a464);
  a473=(a260*a473);
  a529=(a529+a473);
  if (res[1]!=0) res[1][277]=a529;
  a473=(a246*a464);
  a152=(a260*a152);
  a473=(a473+a152);
  if (res[1]!=0) res[1][278]=a473;
  a152=(a239*a464);
  a521=(a260*a521);
  a152=(a152+a521);
  if (res[1]!=0) res[1][279]=a152;
  a521=(a232*a464);
  a009=(a260*a009);
  a521=(a521+a009);
  if (res[1]!=0) res[1][280]=a521;
  if (res[1]!=0) res[1][281]=a517;
  a009=(a248*a464);
  a460=(a260*a460);
  a009=(a009+a460);
  if (res[1]!=0) res[1][282]=a009;
  a460=(a250*a464);
  a549=(a260*a549);
  a460=(a460+a549);
  if (res[1]!=0) res[1][283]=a460;
  a549=(a252*a464);
  a527=(a260*a527);
  a549=(a549+a527);
  if (res[1]!=0) res[1][284]=a549;
  a527=(a225*a464);
  a471=(a260*a471);
  a527=(a527+a471);
  if (res[1]!=0) res[1][285]=a527;
  a471=(a210*a464);
  a547=(a260*a547);
  a471=(a471+a547);
  if (res[1]!=0) res[1][286]=a471;
  a464=(a195*a464);
  a525=(a260*a525);
  a464=(a464+a525);
  if (res[1]!=0) res[1][287]=a464;
  a556=(a159*a556);
  a556=(a275*a556);
  a525=arg[6]? arg[6][174] : 0;
  a525=(a274*a525);
  a556=(a556+a525);
  a556=(a163*a556);
  a525=(a276*a553);
  a556=(a556+a525);
  a556=(a278*a556);
  a525=(a193*a541);
  a525=(a277*a525);
  a556=(a556-a525);
  a531=(a531+a556);
  if (res[1]!=0) res[1][288]=a531;
  a550=(a550+a556);
  if (res[1]!=0) res[1][289]=a550;
  a475=(a475+a556);
  if (res[1]!=0) res[1][290]=a475;
  a529=(a529+a556);
  if (res[1]!=0) res[1][291]=a529;
  a473=(a473+a556);
  if (res[1]!=0) res[1][292]=a473;
  a152=(a152+a556);
  if (res[1]!=0) res[1][293]=a152;
  a521=(a521+a556);
  if (res[1]!=0) res[1][294]=a521;
  a517=(a517+a556);
  if (res[1]!=0) res[1][295]=a517;
  a009=(a009+a556);
  if (res[1]!=0) res[1][296]=a009;
  a460=(a460+a556);
  if (res[1]!=0) res[1][297]=a460;
  a549=(a549+a556);
  if (res[1]!=0) res[1][298]=a549;
  a527=(a527+a556);
  if (res[1]!=0) res[1][299]=a527;
  a471=(a471+a556);
  if (res[1]!=0) res[1][300]=a471;
  a464=(a464+a556);
  if (res[1]!=0) res[1][301]=a464;
  a454=(a178*a454);
  a541=(a158*a541);
  a454=(a454-a541);
  if (res[1]!=0) res[1][302]=a454;
  if (res[1]!=0) res[1][303]=a454;
  if (res[1]!=0) res[1][304]=a454;
  if (res[1]!=0) res[1][305]=a454;
  if (res[1]!=0) res[1][306]=a454;
  if (res[1]!=0) res[1][307]=a454;
  if (res[1]!=0) res[1][308]=a454;
  if (res[1]!=0) res[1][309]=a454;
  if (res[1]!=0) res[1][310]=a454;
  if (res[1]!=0) res[1][311]=a454;
  if (res[1]!=0) res[1][312]=a454;
  if (res[1]!=0) res[1][313]=a454;
  if (res[1]!=0) res[1][314]=a454;
  if (res[1]!=0) res[1][315]=a454;
  a454=arg[6]? arg[6][184] : 0;
  a541=(a280*a454);
  a464=arg[5]? arg[5][29] : 0;
  a464=(a273*a464);
  a556=arg[6]? arg[6][178] : 0;
  a471=(a265*a556);
  a464=(a464+a471);
  a464=(a051*a464);
  a471=arg[6]? arg[6][180] : 0;
  a527=(a264*a471);
  a464=(a464+a527);
  a464=(a464/a149);
  a527=arg[6]? arg[6][177] : 0;
  a549=(a263*a527);
  a464=(a464-a549);
  a532=(a172*a532);
  a549=arg[6]? arg[6][136] : 0;
  a481=(a481+a549);
  a481=(a481-a062);
  a549=(a055*a481);
  a532=(a532+a549);
  a534=(a534-a532);
  a534=(a155*a534);
  a532=arg[6]? arg[6][179] : 0;
  a549=(a154*a532);
  a460=(a053*a549);
  a534=(a534+a460);
  a460=(a464+a534);
  a540=(a172*a540);
  a009=(a145*a481);
  a540=(a540+a009);
  a542=(a542+a540);
  a542=(a154*a542);
  a532=(a155*a532);
  a540=(a140*a532);
  a542=(a542-a540);
  a460=(a460-a542);
  a460=(a266*a460);
  a541=(a541+a460);
  a541=(a267?a541:0);
  a460=arg[4]? arg[4][29] : 0;
  a460=(a273*a460);
  a556=(a168*a556);
  a460=(a460+a556);
  a460=(a051*a460);
  a471=(a167*a471);
  a460=(a460+a471);
  a460=(a460/a149);
  a471=(a148*a527);
  a460=(a460-a471);
  a471=arg[6]? arg[6][189] : 0;
  a556=(a460-a471);
  a540=arg[6]? arg[6][185] : 0;
  a556=(a556-a540);
  a458=(a172*a458);
  a009=(a013*a481);
  a458=(a458+a009);
  a099=(a099-a458);
  a458=(a155*a099);
  a549=(a010*a549);
  a458=(a458+a549);
  a556=(a556+a458);
  a549=arg[6]? arg[6][190] : 0;
  a549=(a270*a549);
  a009=arg[6]? arg[6][191] : 0;
  a517=(a022*a527);
  a521=(a149*a007);
  a517=(a517+a521);
  a521=(a024*a517);
  a009=(a009+a521);
  a009=(a279*a009);
  a009=(a157*a009);
  a549=(a549+a009);
  a556=(a556-a549);
  a476=(a172*a476);
  a481=(a042*a481);
  a476=(a476+a481);
  a545=(a545+a476);
  a476=(a154*a545);
  a532=(a036*a532);
  a476=(a476-a532);
  a556=(a556-a476);
  a556=(a059*a556);
  a556=(a332*a556);
  a532=arg[6]? arg[6][181] : 0;
  a481=arg[6]? arg[6][182] : 0;
  a549=(a481-a532);
  a549=(a305*a549);
  a009=arg[6]? arg[6][183] : 0;
  a152=arg[6]? arg[6][187] : 0;
  a009=(a009-a152);
  a527=(a008*a527);
  a527=(a022*a527);
  a473=(a294*a007);
  a527=(a527+a473);
  a527=(a024*a527);
  a527=(a200*a527);
  a009=(a009+a527);
  a009=(a009/a300);
  a517=(a272*a517);
  a517=(a283*a517);
  a517=(a200*a517);
  a517=(a299*a517);
  a517=(a080*a517);
  a473=(a293*a517);
  a473=(a009-a473);
  a473=(a301*a473);
  a473=(a303*a473);
  a529=(2.*a473);
  a475=(a446*a473);
  a550=(a302*a475);
  a531=(a304*a473);
  a550=(a550+a531);
  a529=(a529-a550);
  a529=(a228*a529);
  a527=(a527-a152);
  a527=(a527/a300);
  a152=(a306*a517);
  a152=(a527-a152);
  a152=(a307*a152);
  a152=(a309*a152);
  a550=(2.*a152);
  a531=(a112*a152);
  a525=(a308*a531);
  a547=(a310*a152);
  a525=(a525+a547);
  a550=(a550-a525);
  a550=(a208*a550);
  a525=(a312*a517);
  a525=(a527-a525);
  a525=(a313*a525);
  a525=(a315*a525);
  a547=(2.*a525);
  a061=(a132*a525);
  a523=(a314*a061);
  a536=(a316*a525);
  a523=(a523+a536);
  a547=(a547-a523);
  a547=(a478*a547);
  a550=(a550+a547);
  a547=(a317*a517);
  a527=(a527-a547);
  a527=(a318*a527);
  a527=(a320*a527);
  a547=(2.*a527);
  a523=(a470*a527);
  a536=(a319*a523);
  a524=(a321*a527);
  a536=(a536+a524);
  a547=(a547-a536);
  a547=(a494*a547);
  a550=(a550+a547);
  a529=(a529-a550);
  a550=(a311*a517);
  a550=(a009-a550);
  a550=(a322*a550);
  a550=(a324*a550);
  a547=(2.*a550);
  a536=(a486*a550);
  a524=(a323*a536);
  a554=(a325*a550);
  a524=(a524+a554);
  a547=(a547-a524);
  a547=(a503*a547);
  a529=(a529+a547);
  a517=(a326*a517);
  a009=(a009-a517);
  a009=(a025*a009);
  a009=(a328*a009);
  a517=(2.*a009);
  a547=(a290*a009);
  a524=(a327*a547);
  a554=(a329*a009);
  a524=(a524+a554);
  a517=(a517-a524);
  a517=(a489*a517);
  a529=(a529+a517);
  a529=(a289?a529:0);
  a531=(a021*a531);
  a531=(a308*a531);
  a517=(a331*a152);
  a531=(a531+a517);
  a152=(a152+a525);
  a152=(a152+a527);
  a531=(a531-a152);
  a061=(a021*a061);
  a061=(a314*a061);
  a525=(a333*a525);
  a061=(a061+a525);
  a531=(a531+a061);
  a523=(a021*a523);
  a523=(a319*a523);
  a527=(a334*a527);
  a523=(a523+a527);
  a531=(a531+a523);
  a475=(a008*a475);
  a475=(a302*a475);
  a523=(a335*a473);
  a475=(a475+a523);
  a531=(a531+a475);
  a536=(a008*a536);
  a536=(a323*a536);
  a475=(a336*a550);
  a536=(a536+a475);
  a531=(a531+a536);
  a547=(a008*a547);
  a547=(a327*a547);
  a536=(a337*a009);
  a547=(a547+a536);
  a531=(a531+a547);
  a531=(a531+a473);
  a531=(a531+a550);
  a531=(a531+a009);
  a531=(a330?a531:0);
  a529=(a529+a531);
  a529=(a288*a529);
  a549=(a549+a529);
  a549=(a532+a549);
  a549=(a285?a549:0);
  a481=(a292?a481:0);
  a532=(a291?a532:0);
  a481=(a481+a532);
  a481=(a338?a481:0);
  a549=(a549+a481);
  a481=(a268*a549);
  a556=(a556+a481);
  a541=(a541+a556);
  a454=(a191*a454);
  a534=(a534-a464);
  a534=(a534+a542);
  a534=(a266*a534);
  a454=(a454+a534);
  a454=(-a454);
  a454=(a296?a454:0);
  a541=(a541+a454);
  a471=(a471+a540);
  a471=(a471+a460);
  a471=(a458-a471);
  a471=(a471+a476);
  a540=arg[6]? arg[6][192] : 0;
  a540=(a271*a540);
  a454=arg[6]? arg[6][193] : 0;
  a454=(a454+a521);
  a454=(a287*a454);
  a454=(a153*a454);
  a540=(a540+a454);
  a471=(a471-a540);
  a471=(a516*a471);
  a471=(a332*a471);
  a540=(a286*a549);
  a471=(a471+a540);
  a541=(a541-a471);
  if (res[1]!=0) res[1][316]=a541;
  if (res[1]!=0) res[1][317]=a549;
  a460=(a460+a458);
  a460=(a460-a476);
  if (res[1]!=0) res[1][318]=a460;
  a460=arg[6]? arg[6][130] : 0;
  a476=(a163*a460);
  a553=(a156*a553);
  a476=(a476+a553);
  a553=(a281*a476);
  a493=(a282*a493);
  a062=(a062-a071);
  a071=(a016*a062);
  a493=(a493+a071);
  a452=(a452+a493);
  a493=(a452-a462);
  a071=arg[6]? arg[6][137] : 0;
  a458=(a340*a071);
  a549=arg[6]? arg[6][138] : 0;
  a541=(a024*a007);
  a549=(a549+a541);
  a541=(a339*a549);
  a471=(a297*a541);
  a458=(a458+a471);
  a493=(a493+a458);
  a471=(a269*a493);
  a553=(a553+a471);
  if (res[1]!=0) res[1][319]=a553;
  a476=(a343*a476);
  a465=(a282*a465);
  a062=(a038*a062);
  a465=(a465+a062);
  a062=(a184-a465);
  a071=(a339*a071);
  a549=(a340*a549);
  a549=(a297*a549);
  a071=(a071-a549);
  a062=(a062+a071);
  a549=(a269*a062);
  a476=(a476+a549);
  if (res[1]!=0) res[1][320]=a476;
  if (res[1]!=0) res[1][321]=a493;
  if (res[1]!=0) res[1][322]=a062;
  a493=(a477*a493);
  a062=(a207*a062);
  a493=(a493+a062);
  a493=(a493/a453);
  if (res[1]!=0) res[1][323]=a493;
  a062=arg[6]? arg[6][139] : 0;
  a476=(a062-a493);
  if (res[1]!=0) res[1][324]=a476;
  a476=arg[6]? arg[6][194] : 0;
  a476=(a156*a476);
  a460=(a347*a460);
  a476=(a476+a460);
  a476=(a345*a476);
  a493=(a348*a493);
  a476=(a476+a493);
  a476=(a340*a476);
  a541=(a349*a541);
  a476=(a476+a541);
  if (res[1]!=0) res[1][325]=a476;
  a476=arg[6]? arg[6][140] : 0;
  a476=(a151*a476);
  a476=(a351*a476);
  a541=arg[6]? arg[6][141] : 0;
  a541=(a350*a541);
  a476=(a476+a541);
  a476=(a354*a476);
  a541=arg[6]? arg[6][142] : 0;
  a541=(a353*a541);
  a541=(a352*a541);
  a476=(a476+a541);
  a476=(a476/a356);
  a541=arg[6]? arg[6][144] : 0;
  a493=(a355*a541);
  a476=(a476-a493);
  a493=(a223*a476);
  a493=(a380*a493);
  a541=(a541/a346);
  a460=(a359*a062);
  a541=(a541-a460);
  a541=(a495*a541);
  a541=(a541/a363);
  a452=(a452+a458);
  a452=(a452-a462);
  a462=(a235*a452);
  a184=(a184+a071);
  a184=(a184-a465);
  a465=(a455*a184);
  a462=(a462+a465);
  a465=(a462/a342);
  a071=(a482*a062);
  a458=(a456*a071);
  a465=(a465-a458);
  a458=(a361*a465);
  a458=(a458/a362);
  a460=(a100*a465);
  a549=(a447*a460);
  a458=(a458-a549);
  a549=(a150*a458);
  a541=(a541+a549);
  a549=(a541/a365);
  a553=(a458/a364);
  a471=(a298*a553);
  a549=(a549+a471);
  a549=(a379*a549);
  a458=(a368*a458);
  a471=(a367*a553);
  a471=(a242*a471);
  a540=(a341*a471);
  a458=(a458+a540);
  a540=(a284*a458);
  a454=(a458+a540);
  a540=(a369*a540);
  a521=(a370*a458);
  a540=(a540+a521);
  a454=(a454+a540);
  a540=(a369*a540);
  a521=(a372*a458);
  a540=(a540+a521);
  a454=(a454+a540);
  a540=(a369*a540);
  a521=(a373*a458);
  a540=(a540+a521);
  a454=(a454+a540);
  a540=(a369*a540);
  a521=(a374*a458);
  a540=(a540+a521);
  a521=(a454+a540);
  a540=(a369*a540);
  a534=(a375*a458);
  a540=(a540+a534);
  a521=(a521+a540);
  a540=(a369*a540);
  a534=(a377*a458);
  a540=(a540+a534);
  a534=(a521+a540);
  a540=(a369*a540);
  a458=(a378*a458);
  a540=(a540+a458);
  a534=(a534+a540);
  a534=(a357*a534);
  a534=(a366*a534);
  a549=(a549+a534);
  a549=(a358*a549);
  a493=(a493+a549);
  a549=(a384*a493);
  a534=(a382*a452);
  a460=(a460/a383);
  a460=(a295*a460);
  a540=(a011*a460);
  a534=(a534-a540);
  a534=(a534/a346);
  a540=(a443*a062);
  a534=(a534-a540);
  a540=(a381*a534);
  a549=(a549+a540);
  a476=(a159*a476);
  a540=(a376*a476);
  a458=(a388*a541);
  a542=(a471/a365);
  a464=(a215*a553);
  a542=(a542+a464);
  a542=(a360*a542);
  a458=(a458+a542);
  a458=(a386*a458);
  a521=(a357*a521);
  a521=(a389*a521);
  a458=(a458+a521);
  a458=(a387*a458);
  a540=(a540+a458);
  a458=(a392*a540);
  a521=arg[6]? arg[6][143] : 0;
  a521=(2.*a521);
  a542=(a391*a521);
  a464=(a390*a542);
  a458=(a458-a464);
  a464=(a401*a458);
  a007=(2.*a007);
  a007=(a024*a007);
  a007=(2.*a007);
  a556=(a395*a007);
  a481=(a399*a556);
  a532=(a382*a184);
  a529=(a037*a460);
  a532=(a532-a529);
  a532=(a532/a346);
  a529=(a498*a062);
  a532=(a532-a529);
  a529=(a502*a532);
  a531=(a514*a534);
  a529=(a529-a531);
  a531=(a397*a529);
  a009=(a398*a532);
  a531=(a531+a009);
  a009=(a384*a532);
  a550=(a397*a534);
  a009=(a009+a550);
  a009=(2.*a009);
  a550=(a384*a009);
  a473=(a400*a534);
  a550=(a550+a473);
  a531=(a531-a550);
  a550=(a396*a531);
  a481=(a481+a550);
  a529=(a384*a529);
  a550=(a398*a534);
  a529=(a529+a550);
  a009=(a397*a009);
  a550=(a400*a532);
  a009=(a009+a550);
  a529=(a529+a009);
  a009=(a395*a529);
  a007=(a396*a007);
  a550=(a402*a007);
  a009=(a009-a550);
  a481=(a481-a009);
  a009=(a393*a481);
  a464=(a464+a009);
  a549=(a549+a464);
  a540=(a391*a540);
  a521=(a392*a521);
  a464=(a390*a521);
  a540=(a540+a464);
  a464=(a404*a540);
  a009=(a395*a531);
  a550=(a399*a007);
  a009=(a009-a550);
  a550=(a402*a556);
  a473=(a396*a529);
  a550=(a550+a473);
  a009=(a009+a550);
  a550=(a403*a009);
  a464=(a464+a550);
  a549=(a549-a464);
  a476=(a371*a476);
  a541=(a405*a541);
  a471=(a166*a471);
  a471=(a471/a365);
  a553=(a467*a553);
  a471=(a471+a553);
  a471=(a360*a471);
  a541=(a541+a471);
  a541=(a407*a541);
  a454=(a357*a454);
  a454=(a406*a454);
  a541=(a541+a454);
  a541=(a387*a541);
  a476=(a476+a541);
  a541=(a392*a476);
  a542=(a408*a542);
  a541=(a541-a542);
  a542=(a413*a541);
  a454=(a411*a556);
  a471=(a397*a531);
  a553=(a399*a532);
  a471=(a471+a553);
  a553=(a384*a529);
  a464=(a402*a534);
  a553=(a553+a464);
  a471=(a471-a553);
  a553=(a397*a471);
  a464=(a410*a532);
  a553=(a553+a464);
  a531=(a384*a531);
  a464=(a399*a534);
  a531=(a531+a464);
  a529=(a397*a529);
  a464=(a402*a532);
  a529=(a529+a464);
  a531=(a531+a529);
  a529=(a384*a531);
  a464=(a412*a534);
  a529=(a529+a464);
  a553=(a553-a529);
  a529=(a396*a553);
  a454=(a454+a529);
  a471=(a384*a471);
  a534=(a410*a534);
  a471=(a471+a534);
  a531=(a397*a531);
  a534=(a412*a532);
  a531=(a531+a534);
  a471=(a471+a531);
  a531=(a395*a471);
  a534=(a414*a007);
  a531=(a531-a534);
  a454=(a454-a531);
  a531=(a409*a454);
  a542=(a542+a531);
  a549=(a549-a542);
  a476=(a391*a476);
  a521=(a408*a521);
  a476=(a476+a521);
  a521=(a416*a476);
  a553=(a395*a553);
  a007=(a411*a007);
  a553=(a553-a007);
  a556=(a414*a556);
  a471=(a396*a471);
  a556=(a556+a471);
  a553=(a553+a556);
  a556=(a415*a553);
  a521=(a521+a556);
  a549=(a549+a521);
  a549=(a549/a382);
  a521=(a385*a460);
  a549=(a549+a521);
  if (res[1]!=0) res[1][326]=a549;
  a549=(a397*a493);
  a532=(a381*a532);
  a549=(a549+a532);
  a532=(a404*a458);
  a009=(a393*a009);
  a532=(a532+a009);
  a549=(a549+a532);
  a532=(a401*a540);
  a481=(a403*a481);
  a532=(a532+a481);
  a549=(a549+a532);
  a532=(a416*a541);
  a553=(a409*a553);
  a532=(a532+a553);
  a549=(a549+a532);
  a532=(a413*a476);
  a454=(a415*a454);
  a532=(a532+a454);
  a549=(a549+a532);
  a549=(a549/a382);
  a532=(a417*a460);
  a549=(a549+a532);
  if (res[1]!=0) res[1][327]=a549;
  a493=(a419*a493);
  a465=(a465/a485);
  a465=(a382*a465);
  a549=(a418*a460);
  a465=(a465-a549);
  a549=(a381*a465);
  a493=(a493+a549);
  a493=(a493/a382);
  a549=(a420*a460);
  a493=(a493+a549);
  if (res[1]!=0) res[1][328]=a493;
  a458=(a422*a458);
  a493=(a421*a465);
  a549=(a519*a465);
  a532=(a419*a549);
  a493=(a493+a532);
  a532=(a393*a493);
  a458=(a458+a532);
  a458=(a458/a382);
  a532=(a423*a460);
  a458=(a458+a532);
  if (res[1]!=0) res[1][329]=a458;
  a540=(a422*a540);
  a493=(a403*a493);
  a540=(a540+a493);
  a540=(a540/a382);
  a493=(a424*a460);
  a540=(a540+a493);
  if (res[1]!=0) res[1][330]=a540;
  a541=(a426*a541);
  a465=(a425*a465);
  a549=(a222*a549);
  a549=(a419*a549);
  a465=(a465+a549);
  a549=(a409*a465);
  a541=(a541+a549);
  a541=(a541/a382);
  a549=(a427*a460);
  a541=(a541+a549);
  if (res[1]!=0) res[1][331]=a541;
  a476=(a426*a476);
  a465=(a415*a465);
  a476=(a476+a465);
  a476=(a476/a382);
  a460=(a428*a460);
  a476=(a476+a460);
  if (res[1]!=0) res[1][332]=a476;
  a452=(a429*a452);
  a476=arg[6]? arg[6][145] : 0;
  a460=(a011*a476);
  a452=(a452+a460);
  a460=(a433*a452);
  a071=(a432*a071);
  a462=(a019*a462);
  a071=(a071+a462);
  a071=(a071/a459);
  a062=(a071-a062);
  a062=(a474*a062);
  a462=(a430*a062);
  a460=(a460+a462);
  a460=(a460/a431);
  a462=(a434*a071);
  a460=(a460-a462);
  a184=(a429*a184);
  a462=(a037*a476);
  a184=(a184+a462);
  a462=(a436*a184);
  a465=arg[6]? arg[6][146] : 0;
  a541=(a435*a465);
  a462=(a462+a541);
  a462=(a433*a462);
  a541=(a437*a062);
  a462=(a462+a541);
  a462=(a439*a462);
  a462=(a462/a431);
  a541=(a438*a071);
  a462=(a462-a541);
  a460=(a460+a462);
  a460=(-a460);
  if (res[1]!=0) res[1][333]=a460;
  a452=(a436*a452);
  a465=(a430*a465);
  a452=(a452+a465);
  a452=(a433*a452);
  a465=(a440*a062);
  a452=(a452+a465);
  a452=(a439*a452);
  a452=(a452/a431);
  a465=(a441*a071);
  a452=(a452-a465);
  a184=(a433*a184);
  a465=(a435*a062);
  a184=(a184+a465);
  a184=(a184/a431);
  a071=(a442*a071);
  a184=(a184-a071);
  a452=(a452-a184);
  if (res[1]!=0) res[1][334]=a452;
  a476=(a433*a476);
  a062=(a429*a062);
  a476=(a476+a062);
  if (res[1]!=0) res[1][335]=a476;
  if (res[1]!=0) res[1][336]=a099;
  if (res[1]!=0) res[1][337]=a545;
  if (res[1]!=0) res[1][338]=a508;
  if (res[1]!=0) res[1][339]=a504;
  if (res[1]!=0) res[1][340]=a530;
  if (res[1]!=0) res[1][341]=a520;
  a520=arg[6]? arg[6][241] : 0;
  a000=(a000*a520);
  a530=(a005*a000);
  a504=arg[6]? arg[6][232] : 0;
  a003=(a003*a504);
  a504=(a002*a003);
  a530=(a530+a504);
  a504=(a049*a530);
  a508=arg[6]? arg[6][229] : 0;
  a508=(a008*a508);
  a545=arg[4]? arg[4][30] : 0;
  a099=arg[4]? arg[4][34] : 0;
  a099=(a545-a099);
  a476=arg[6]? arg[6][200] : 0;
  a062=(a013*a476);
  a452=arg[4]? arg[4][33] : 0;
  a184=(a012*a452);
  a062=(a062+a184);
  a062=(a099+a062);
  a184=arg[6]? arg[6][218] : 0;
  a071=(a016*a184);
  a465=arg[4]? arg[4][38] : 0;
  a460=(a015*a465);
  a071=(a071+a460);
  a062=(a062-a071);
  a071=arg[6]? arg[6][217] : 0;
  a460=(a018*a071);
  a462=arg[4]? arg[4][37] : 0;
  a541=(a017*a462);
  a460=(a460+a541);
  a062=(a062-a460);
  a541=(a034*a062);
  a549=arg[6]? arg[6][198] : 0;
  a540=(a021*a549);
  a540=(a024*a540);
  a493=(a028*a540);
  a458=arg[6]? arg[6][230] : 0;
  a458=(a458/a027);
  a027=arg[6]? arg[6][231] : 0;
  a026=(a026*a027);
  a458=(a458-a026);
  a026=(a023*a458);
  a493=(a493-a026);
  a026=(a030*a493);
  a532=(a032*a026);
  a493=(a029*a493);
  a454=(a020*a493);
  a553=(a532-a454);
  a481=(a014*a553);
  a541=(a541+a481);
  a541=(a508+a541);
  a481=arg[4]? arg[4][31] : 0;
  a009=arg[4]? arg[4][35] : 0;
  a009=(a481-a009);
  a521=(a038*a184);
  a556=arg[4]? arg[4][36] : 0;
  a471=(a015*a556);
  a521=(a521+a471);
  a521=(a009+a521);
  a471=arg[6]? arg[6][216] : 0;
  a018=(a018*a471);
  a462=(a040*a462);
  a018=(a018+a462);
  a521=(a521+a018);
  a462=(a042*a476);
  a007=arg[4]? arg[4][32] : 0;
  a542=(a012*a007);
  a462=(a462+a542);
  a521=(a521-a462);
  a462=(a046*a521);
  a542=(a044*a026);
  a531=(a032*a493);
  a534=(a542-a531);
  a529=(a039*a534);
  a462=(a462+a529);
  a541=(a541+a462);
  a450=(a450*a541);
  a047=(a047*a450);
  a450=(a006*a047);
  a504=(a504+a450);
  a034=(a034*a504);
  a553=(a050*a553);
  a034=(a034+a553);
  a553=arg[6]? arg[6][234] : 0;
  a056=(a056*a553);
  a450=arg[5]? arg[5][30] : 0;
  a541=arg[5]? arg[5][34] : 0;
  a541=(a450-a541);
  a462=(a055*a476);
  a529=arg[5]? arg[5][33] : 0;
  a464=(a012*a529);
  a462=(a462+a464);
  a462=(a541+a462);
  a464=(a057*a184);
  a550=arg[5]? arg[5][38] : 0;
  a473=(a015*a550);
  a464=(a464+a473);
  a462=(a462-a464);
  a071=(a058*a071);
  a464=arg[5]? arg[5][37] : 0;
  a017=(a017*a464);
  a071=(a071+a017);
  a462=(a462-a071);
  a462=(a052*a462);
  a056=(a056+a462);
  a034=(a034-a056);
  a056=(a064*a530);
  a462=(a031*a062);
  a017=(a060*a026);
  a454=(a017-a454);
  a473=(a014*a454);
  a462=(a462+a473);
  a462=(a508+a462);
  a473=(a045*a521);
  a542=(a542+a531);
  a547=(a039*a542);
  a473=(a473+a547);
  a462=(a462+a473);
  a484=(a484*a462);
  a063=(a063*a484);
  a484=(a006*a063);
  a056=(a056+a484);
  a031=(a031*a056);
  a454=(a065*a454);
  a031=(a031+a454);
  a034=(a034+a031);
  a031=(a077*a530);
  a454=(a070*a062);
  a484=(a068*a026);
  a462=(a066*a493);
  a473=(a484-a462);
  a547=(a014*a473);
  a454=(a454+a547);
  a454=(a508+a454);
  a547=(a075*a521);
  a536=(a073*a026);
  a475=(a068*a493);
  a523=(a536-a475);
  a527=(a039*a523);
  a547=(a547+a527);
  a454=(a454+a547);
  a469=(a469*a454);
  a076=(a076*a469);
  a469=(a006*a076);
  a031=(a031+a469);
  a070=(a070*a031);
  a473=(a078*a473);
  a070=(a070+a473);
  a034=(a034+a070);
  a070=(a083*a530);
  a473=(a067*a062);
  a469=(a079*a026);
  a462=(a469-a462);
  a454=(a014*a462);
  a473=(a473+a454);
  a473=(a508+a473);
  a454=(a074*a521);
  a536=(a536+a475);
  a547=(a039*a536);
  a454=(a454+a547);
  a473=(a473+a454);
  a492=(a492*a473);
  a082=(a082*a492);
  a492=(a006*a082);
  a070=(a070+a492);
  a067=(a067*a070);
  a462=(a084*a462);
  a067=(a067+a462);
  a034=(a034+a067);
  a067=(a096*a530);
  a462=(a089*a062);
  a492=(a087*a026);
  a473=(a085*a493);
  a454=(a492-a473);
  a547=(a014*a454);
  a462=(a462+a547);
  a462=(a508+a462);
  a547=(a094*a521);
  a527=(a092*a026);
  a061=(a087*a493);
  a525=(a527-a061);
  a152=(a039*a525);
  a547=(a547+a152);
  a462=(a462+a547);
  a491=(a491*a462);
  a095=(a095*a491);
  a491=(a006*a095);
  a067=(a067+a491);
  a089=(a089*a067);
  a454=(a097*a454);
  a089=(a089+a454);
  a034=(a034+a089);
  a089=(a102*a530);
  a454=(a086*a062);
  a491=(a098*a026);
  a473=(a491-a473);
  a462=(a014*a473);
  a454=(a454+a462);
  a454=(a508+a454);
  a462=(a093*a521);
  a527=(a527+a061);
  a547=(a039*a527);
  a462=(a462+a547);
  a454=(a454+a462);
  a501=(a501*a454);
  a101=(a101*a501);
  a501=(a006*a101);
  a089=(a089+a501);
  a086=(a086*a089);
  a473=(a103*a473);
  a086=(a086+a473);
  a034=(a034+a086);
  a086=(a109*a530);
  a473=(a033*a062);
  a501=(a044*a493);
  a532=(a532-a501);
  a454=(a014*a532);
  a473=(a473+a454);
  a473=(a508+a473);
  a454=(a107*a521);
  a462=(a020*a026);
  a547=(a462-a531);
  a152=(a039*a547);
  a454=(a454+a152);
  a473=(a473+a454);
  a500=(a500*a473);
  a108=(a108*a500);
  a500=(a006*a108);
  a086=(a086+a500);
  a033=(a033*a086);
  a532=(a110*a532);
  a033=(a033+a532);
  a034=(a034+a033);
  a033=(a116*a530);
  a532=(a069*a062);
  a500=(a073*a493);
  a484=(a484-a500);
  a473=(a014*a484);
  a532=(a532+a473);
  a532=(a508+a532);
  a473=(a114*a521);
  a454=(a066*a026);
  a152=(a454-a475);
  a517=(a039*a152);
  a473=(a473+a517);
  a532=(a532+a473);
  a468=(a468*a532);
  a115=(a115*a468);
  a468=(a006*a115);
  a033=(a033+a468);
  a069=(a069*a033);
  a484=(a117*a484);
  a069=(a069+a484);
  a034=(a034+a069);
  a069=(a123*a530);
  a484=(a088*a062);
  a468=(a092*a493);
  a492=(a492-a468);
  a532=(a014*a492);
  a484=(a484+a532);
  a484=(a508+a484);
  a532=(a121*a521);
  a473=(a085*a026);
  a517=(a473-a061);
  a524=(a039*a517);
  a532=(a532+a524);
  a484=(a484+a532);
  a490=(a490*a484);
  a122=(a122*a490);
  a490=(a006*a122);
  a069=(a069+a490);
  a088=(a088*a069);
  a492=(a124*a492);
  a088=(a088+a492);
  a034=(a034+a088);
  a088=(a125*a530);
  a492=(a104*a062);
  a017=(a017-a501);
  a501=(a014*a017);
  a492=(a492+a501);
  a492=(a508+a492);
  a501=(a106*a521);
  a462=(a462+a531);
  a531=(a039*a462);
  a501=(a501+a531);
  a492=(a492+a501);
  a499=(a499*a492);
  a043=(a043*a499);
  a499=(a006*a043);
  a088=(a088+a499);
  a104=(a104*a088);
  a017=(a126*a017);
  a104=(a104+a017);
  a034=(a034+a104);
  a104=(a127*a530);
  a017=(a111*a062);
  a469=(a469-a500);
  a500=(a014*a469);
  a017=(a017+a500);
  a017=(a508+a017);
  a500=(a113*a521);
  a454=(a454+a475);
  a475=(a039*a454);
  a500=(a500+a475);
  a017=(a017+a500);
  a488=(a488*a017);
  a072=(a072*a488);
  a488=(a006*a072);
  a104=(a104+a488);
  a111=(a111*a104);
  a469=(a128*a469);
  a111=(a111+a469);
  a034=(a034+a111);
  a111=(a129*a530);
  a469=(a118*a062);
  a491=(a491-a468);
  a468=(a014*a491);
  a469=(a469+a468);
  a469=(a508+a469);
  a468=(a120*a521);
  a473=(a473+a061);
  a061=(a039*a473);
  a468=(a468+a061);
  a469=(a469+a468);
  a497=(a497*a469);
  a091=(a091*a497);
  a497=(a006*a091);
  a111=(a111+a497);
  a118=(a118*a111);
  a491=(a130*a491);
  a118=(a118+a491);
  a034=(a034+a118);
  a118=(a135*a530);
  a491=(a030*a062);
  a014=(a014*a493);
  a491=(a491-a014);
  a014=(a508+a491);
  a497=(a029*a521);
  a039=(a039*a026);
  a497=(a497+a039);
  a014=(a014-a497);
  a506=(a506*a014);
  a134=(a134*a506);
  a506=(a006*a134);
  a118=(a118+a506);
  a118=(a030*a118);
  a136=(a136*a493);
  a118=(a118-a136);
  a034=(a034+a118);
  a137=(a137*a520);
  a005=(a005*a137);
  a003=(a001*a003);
  a005=(a005+a003);
  a003=(a133*a005);
  a508=(a508+a497);
  a508=(a508-a491);
  a479=(a479*a508);
  a131=(a131*a479);
  a479=(a138*a131);
  a003=(a003+a479);
  a030=(a030*a003);
  a139=(a139*a493);
  a030=(a030-a139);
  a034=(a034+a030);
  if (res[1]!=0) res[1][342]=a034;
  a046=(a046*a504);
  a050=(a050*a534);
  a046=(a046+a050);
  a143=(a143*a553);
  a553=arg[5]? arg[5][31] : 0;
  a050=arg[5]? arg[5][35] : 0;
  a050=(a553-a050);
  a534=(a142*a184);
  a504=arg[5]? arg[5][36] : 0;
  a015=(a015*a504);
  a534=(a534+a015);
  a534=(a050+a534);
  a058=(a058*a471);
  a040=(a040*a464);
  a058=(a058+a040);
  a534=(a534+a058);
  a040=(a145*a476);
  a464=arg[5]? arg[5][32] : 0;
  a012=(a012*a464);
  a040=(a040+a012);
  a534=(a534-a040);
  a052=(a052*a534);
  a143=(a143+a052);
  a046=(a046-a143);
  a045=(a045*a056);
  a065=(a065*a542);
  a045=(a045+a065);
  a046=(a046+a045);
  a075=(a075*a031);
  a078=(a078*a523);
  a075=(a075+a078);
  a046=(a046+a075);
  a074=(a074*a070);
  a084=(a084*a536);
  a074=(a074+a084);
  a046=(a046+a074);
  a094=(a094*a067);
  a097=(a097*a525);
  a094=(a094+a097);
  a046=(a046+a094);
  a093=(a093*a089);
  a103=(a103*a527);
  a093=(a093+a103);
  a046=(a046+a093);
  a107=(a107*a086);
  a110=(a110*a547);
  a107=(a107+a110);
  a046=(a046+a107);
  a114=(a114*a033);
  a117=(a117*a152);
  a114=(a114+a117);
  a046=(a046+a114);
  a121=(a121*a069);
  a124=(a124*a517);
  a121=(a121+a124);
  a046=(a046+a121);
  a106=(a106*a088);
  a126=(a126*a462);
  a106=(a106+a126);
  a046=(a046+a106);
  a113=(a113*a104);
  a128=(a128*a454);
  a113=(a113+a128);
  a046=(a046+a113);
  a120=(a120*a111);
  a130=(a130*a473);
  a120=(a120+a130);
  a046=(a046+a120);
  a133=(a133*a530);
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
  a394=(a394*a549);
  a162=(a162*a394);
  a161=(a161+a162);
  a165=(a165*a161);
  a081=(a081*a458);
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
  a064=(a008*a549);
  a064=(a024*a064);
  a028=(a028*a064);
  a458=(a158*a458);
  a028=(a028-a458);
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
  a028=(a008*a028);
  a458=(a173*a465);
  a165=arg[6]? arg[6][199] : 0;
  a083=(a165-a184);
  a102=(a016*a083);
  a458=(a458+a102);
  a458=(a099+a458);
  a458=(a458-a460);
  a102=(a175*a452);
  a129=(a165-a476);
  a127=(a013*a129);
  a102=(a102+a127);
  a458=(a458-a102);
  a102=(a183*a458);
  a540=(a178*a540);
  a127=arg[6]? arg[6][236] : 0;
  a127=(a127/a177);
  a177=arg[6]? arg[6][237] : 0;
  a176=(a176*a177);
  a127=(a127-a176);
  a023=(a023*a127);
  a540=(a540-a023);
  a023=(a180*a540);
  a176=(a032*a023);
  a540=(a179*a540);
  a125=(a020*a540);
  a003=(a176-a125);
  a109=(a174*a003);
  a102=(a102+a109);
  a102=(a028+a102);
  a009=(a009+a018);
  a018=(a175*a007);
  a109=(a042*a129);
  a018=(a018+a109);
  a018=(a009+a018);
  a109=(a173*a556);
  a116=(a038*a083);
  a109=(a109+a116);
  a018=(a018-a109);
  a109=(a187*a018);
  a116=(a044*a023);
  a032=(a032*a540);
  a123=(a116-a032);
  a096=(a041*a123);
  a109=(a109+a096);
  a102=(a102+a109);
  a466=(a466*a102);
  a188=(a188*a466);
  a466=(a170*a188);
  a002=(a002+a466);
  a183=(a183*a002);
  a003=(a190*a003);
  a183=(a183+a003);
  a003=arg[6]? arg[6][240] : 0;
  a054=(a054*a003);
  a550=(a173*a550);
  a057=(a057*a083);
  a550=(a550+a057);
  a541=(a541+a550);
  a541=(a541-a071);
  a071=(a175*a529);
  a550=(a055*a129);
  a071=(a071+a550);
  a541=(a541-a071);
  a541=(a192*a541);
  a054=(a054+a541);
  a183=(a183-a054);
  a054=(a195*a000);
  a541=(a181*a458);
  a060=(a060*a023);
  a125=(a060-a125);
  a071=(a174*a125);
  a541=(a541+a071);
  a541=(a028+a541);
  a071=(a186*a018);
  a116=(a116+a032);
  a550=(a041*a116);
  a071=(a071+a550);
  a541=(a541+a071);
  a483=(a483*a541);
  a194=(a194*a483);
  a483=(a170*a194);
  a054=(a054+a483);
  a181=(a181*a054);
  a125=(a196*a125);
  a181=(a181+a125);
  a183=(a183+a181);
  a181=(a205*a000);
  a125=(a199*a458);
  a483=(a068*a023);
  a541=(a066*a540);
  a071=(a483-a541);
  a550=(a174*a071);
  a125=(a125+a550);
  a125=(a028+a125);
  a550=(a203*a018);
  a057=(a073*a023);
  a068=(a068*a540);
  a466=(a057-a068);
  a102=(a041*a466);
  a550=(a550+a102);
  a125=(a125+a550);
  a090=(a090*a125);
  a204=(a204*a090);
  a090=(a170*a204);
  a181=(a181+a090);
  a199=(a199*a181);
  a071=(a206*a071);
  a199=(a199+a071);
  a183=(a183+a199);
  a199=(a210*a000);
  a071=(a197*a458);
  a079=(a079*a023);
  a541=(a079-a541);
  a090=(a174*a541);
  a071=(a071+a090);
  a071=(a028+a071);
  a090=(a202*a018);
  a057=(a057+a068);
  a125=(a041*a057);
  a090=(a090+a125);
  a071=(a071+a090);
  a518=(a518*a071);
  a209=(a209*a518);
  a518=(a170*a209);
  a199=(a199+a518);
  a197=(a197*a199);
  a541=(a211*a541);
  a197=(a197+a541);
  a183=(a183+a197);
  a197=(a220*a000);
  a541=(a214*a458);
  a518=(a087*a023);
  a071=(a085*a540);
  a090=(a518-a071);
  a125=(a174*a090);
  a541=(a541+a125);
  a541=(a028+a541);
  a125=(a218*a018);
  a550=(a092*a023);
  a087=(a087*a540);
  a102=(a550-a087);
  a109=(a041*a102);
  a125=(a125+a109);
  a541=(a541+a125);
  a512=(a512*a541);
  a219=(a219*a512);
  a512=(a170*a219);
  a197=(a197+a512);
  a214=(a214*a197);
  a090=(a221*a090);
  a214=(a214+a090);
  a183=(a183+a214);
  a214=(a225*a000);
  a090=(a212*a458);
  a098=(a098*a023);
  a071=(a098-a071);
  a512=(a174*a071);
  a090=(a090+a512);
  a090=(a028+a090);
  a512=(a217*a018);
  a550=(a550+a087);
  a541=(a041*a550);
  a512=(a512+a541);
  a090=(a090+a512);
  a507=(a507*a090);
  a224=(a224*a507);
  a507=(a170*a224);
  a214=(a214+a507);
  a212=(a212*a214);
  a071=(a226*a071);
  a212=(a212+a071);
  a183=(a183+a212);
  a212=(a232*a000);
  a071=(a182*a458);
  a044=(a044*a540);
  a176=(a176-a044);
  a507=(a174*a176);
  a071=(a071+a507);
  a071=(a028+a071);
  a507=(a230*a018);
  a020=(a020*a023);
  a090=(a020-a032);
  a512=(a041*a090);
  a507=(a507+a512);
  a071=(a071+a507);
  a515=(a515*a071);
  a231=(a231*a515);
  a515=(a170*a231);
  a212=(a212+a515);
  a182=(a182*a212);
  a176=(a233*a176);
  a182=(a182+a176);
  a183=(a183+a182);
  a182=(a239*a000);
  a176=(a198*a458);
  a073=(a073*a540);
  a483=(a483-a073);
  a515=(a174*a483);
  a176=(a176+a515);
  a176=(a028+a176);
  a515=(a237*a018);
  a066=(a066*a023);
  a071=(a066-a068);
  a507=(a041*a071);
  a515=(a515+a507);
  a176=(a176+a515);
  a119=(a119*a176);
  a238=(a238*a119);
  a119=(a170*a238);
  a182=(a182+a119);
  a198=(a198*a182);
  a483=(a240*a483);
  a198=(a198+a483);
  a183=(a183+a198);
  a198=(a246*a000);
  a483=(a213*a458);
  a092=(a092*a540);
  a518=(a518-a092);
  a119=(a174*a518);
  a483=(a483+a119);
  a483=(a028+a483);
  a119=(a244*a018);
  a085=(a085*a023);
  a176=(a085-a087);
  a515=(a041*a176);
  a119=(a119+a515);
  a483=(a483+a119);
  a035=(a035*a483);
  a245=(a245*a035);
  a035=(a170*a245);
  a198=(a198+a035);
  a213=(a213*a198);
  a518=(a247*a518);
  a213=(a213+a518);
  a183=(a183+a213);
  a213=(a248*a000);
  a518=(a227*a458);
  a060=(a060-a044);
  a044=(a174*a060);
  a518=(a518+a044);
  a518=(a028+a518);
  a044=(a229*a018);
  a020=(a020+a032);
  a032=(a041*a020);
  a044=(a044+a032);
  a518=(a518+a044);
  a509=(a509*a518);
  a185=(a185*a509);
  a509=(a170*a185);
  a213=(a213+a509);
  a227=(a227*a213);
  a060=(a249*a060);
  a227=(a227+a060);
  a183=(a183+a227);
  a227=(a250*a000);
  a060=(a234*a458);
  a079=(a079-a073);
  a073=(a174*a079);
  a060=(a060+a073);
  a060=(a028+a060);
  a073=(a236*a018);
  a066=(a066+a068);
  a068=(a041*a066);
  a073=(a073+a068);
  a060=(a060+a073);
  a457=(a457*a060);
  a201=(a201*a457);
  a457=(a170*a201);
  a227=(a227+a457);
  a234=(a234*a227);
  a079=(a251*a079);
  a234=(a234+a079);
  a183=(a183+a234);
  a234=(a252*a000);
  a079=(a241*a458);
  a098=(a098-a092);
  a092=(a174*a098);
  a079=(a079+a092);
  a079=(a028+a079);
  a092=(a243*a018);
  a085=(a085+a087);
  a087=(a041*a085);
  a092=(a092+a087);
  a079=(a079+a092);
  a513=(a513*a079);
  a216=(a216*a513);
  a513=(a170*a216);
  a234=(a234+a513);
  a241=(a241*a234);
  a098=(a253*a098);
  a241=(a241+a098);
  a183=(a183+a241);
  a241=(a258*a000);
  a098=(a180*a458);
  a174=(a174*a540);
  a098=(a098-a174);
  a174=(a028+a098);
  a513=(a179*a018);
  a041=(a041*a023);
  a513=(a513+a041);
  a174=(a174-a513);
  a505=(a505*a174);
  a257=(a257*a505);
  a505=(a170*a257);
  a241=(a241+a505);
  a241=(a180*a241);
  a259=(a259*a540);
  a241=(a241-a259);
  a183=(a183+a241);
  a169=(a169*a137);
  a001=(a001*a004);
  a169=(a169+a001);
  a001=(a256*a169);
  a028=(a028+a513);
  a028=(a028-a098);
  a254=(a254*a028);
  a048=(a048*a254);
  a254=(a260*a048);
  a001=(a001+a254);
  a180=(a180*a001);
  a261=(a261*a540);
  a180=(a180-a261);
  a183=(a183+a180);
  if (res[1]!=0) res[1][386]=a183;
  a187=(a187*a002);
  a190=(a190*a123);
  a187=(a187+a190);
  a141=(a141*a003);
  a050=(a050+a058);
  a175=(a175*a464);
  a129=(a145*a129);
  a175=(a175+a129);
  a050=(a050+a175);
  a173=(a173*a504);
  a142=(a142*a083);
  a173=(a173+a142);
  a050=(a050-a173);
  a192=(a192*a050);
  a141=(a141+a192);
  a187=(a187-a141);
  a186=(a186*a054);
  a196=(a196*a116);
  a186=(a186+a196);
  a187=(a187+a186);
  a203=(a203*a181);
  a206=(a206*a466);
  a203=(a203+a206);
  a187=(a187+a203);
  a202=(a202*a199);
  a211=(a211*a057);
  a202=(a202+a211);
  a187=(a187+a202);
  a218=(a218*a197);
  a221=(a221*a102);
  a218=(a218+a221);
  a187=(a187+a218);
  a217=(a217*a214);
  a226=(a226*a550);
  a217=(a217+a226);
  a187=(a187+a217);
  a230=(a230*a212);
  a233=(a233*a090);
  a230=(a230+a233);
  a187=(a187+a230);
  a237=(a237*a182);
  a240=(a240*a071);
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
  a276=(a276*a394);
  a275=(a275+a276);
  a278=(a278*a275);
  a193=(a193*a127);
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
  a158=(a158*a127);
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
  a280=(a280*a178);
  a158=arg[5]? arg[5][39] : 0;
  a158=(a273*a158);
  a127=arg[6]? arg[6][243] : 0;
  a265=(a265*a127);
  a158=(a158+a265);
  a158=(a051*a158);
  a265=arg[6]? arg[6][245] : 0;
  a264=(a264*a265);
  a158=(a158+a264);
  a158=(a158/a149);
  a264=arg[6]? arg[6][242] : 0;
  a263=(a263*a264);
  a158=(a158-a263);
  a529=(a172*a529);
  a263=arg[6]? arg[6][201] : 0;
  a165=(a165+a263);
  a165=(a165-a476);
  a055=(a055*a165);
  a529=(a529+a055);
  a450=(a450-a529);
  a450=(a155*a450);
  a529=arg[6]? arg[6][244] : 0;
  a055=(a154*a529);
  a053=(a053*a055);
  a450=(a450+a053);
  a053=(a158+a450);
  a464=(a172*a464);
  a145=(a145*a165);
  a464=(a464+a145);
  a553=(a553+a464);
  a553=(a154*a553);
  a529=(a155*a529);
  a140=(a140*a529);
  a553=(a553-a140);
  a053=(a053-a553);
  a053=(a266*a053);
  a280=(a280+a053);
  a267=(a267?a280:0);
  a280=arg[4]? arg[4][39] : 0;
  a273=(a273*a280);
  a168=(a168*a127);
  a273=(a273+a168);
  a051=(a051*a273);
  a167=(a167*a265);
  a051=(a051+a167);
  a051=(a051/a149);
  a148=(a148*a264);
  a051=(a051-a148);
  a148=arg[6]? arg[6][254] : 0;
  a167=(a051-a148);
  a265=arg[6]? arg[6][250] : 0;
  a167=(a167-a265);
  a452=(a172*a452);
  a013=(a013*a165);
  a452=(a452+a013);
  a545=(a545-a452);
  a155=(a155*a545);
  a010=(a010*a055);
  a155=(a155+a010);
  a167=(a167+a155);
  a010=arg[6]? arg[6][255] : 0;
  a270=(a270*a010);
  a010=arg[6]? arg[6][256] : 0;
  a055=(a022*a264);
  a149=(a149*a549);
  a055=(a055+a149);
  a149=(a024*a055);
  a010=(a010+a149);
  a279=(a279*a010);
  a157=(a157*a279);
  a270=(a270+a157);
  a167=(a167-a270);
  a172=(a172*a007);
  a042=(a042*a165);
  a172=(a172+a042);
  a481=(a481+a172);
  a154=(a154*a481);
  a036=(a036*a529);
  a154=(a154-a036);
  a167=(a167-a154);
  a059=(a059*a167);
  a059=(a332*a059);
  a167=arg[6]? arg[6][246] : 0;
  a036=arg[6]? arg[6][247] : 0;
  a529=(a036-a167);
  a305=(a305*a529);
  a529=arg[6]? arg[6][248] : 0;
  a172=arg[6]? arg[6][252] : 0;
  a529=(a529-a172);
  a264=(a008*a264);
  a022=(a022*a264);
  a294=(a294*a549);
  a022=(a022+a294);
  a022=(a024*a022);
  a022=(a200*a022);
  a529=(a529+a022);
  a529=(a529/a300);
  a272=(a272*a055);
  a283=(a283*a272);
  a200=(a200*a283);
  a299=(a299*a200);
  a080=(a080*a299);
  a293=(a293*a080);
  a293=(a529-a293);
  a301=(a301*a293);
  a303=(a303*a301);
  a301=(2.*a303);
  a446=(a446*a303);
  a293=(a302*a446);
  a304=(a304*a303);
  a293=(a293+a304);
  a301=(a301-a293);
  a228=(a228*a301);
  a022=(a022-a172);
  a022=(a022/a300);
  a306=(a306*a080);
  a306=(a022-a306);
  a307=(a307*a306);
  a309=(a309*a307);
  a307=(2.*a309);
  a112=(a112*a309);
  a306=(a308*a112);
  a310=(a310*a309);
  a306=(a306+a310);
  a307=(a307-a306);
  a208=(a208*a307);
  a312=(a312*a080);
  a312=(a022-a312);
  a313=(a313*a312);
  a315=(a315*a313);
  a313=(2.*a315);
  a132=(a132*a315);
  a312=(a314*a132);
  a316=(a316*a315);
  a312=(a312+a316);
  a313=(a313-a312);
  a478=(a478*a313);
  a208=(a208+a478);
  a317=(a317*a080);
  a022=(a022-a317);
  a318=(a318*a022);
  a320=(a320*a318);
  a318=(2.*a320);
  a470=(a470*a320);
  a022=(a319*a470);
  a321=(a321*a320);
  a022=(a022+a321);
  a318=(a318-a022);
  a494=(a494*a318);
  a208=(a208+a494);
  a228=(a228-a208);
  a311=(a311*a080);
  a311=(a529-a311);
  a322=(a322*a311);
  a324=(a324*a322);
  a322=(2.*a324);
  a486=(a486*a324);
  a311=(a323*a486);
  a325=(a325*a324);
  a311=(a311+a325);
  a322=(a322-a311);
  a503=(a503*a322);
  a228=(a228+a503);
  a326=(a326*a080);
  a529=(a529-a326);
  a025=(a025*a529);
  a328=(a328*a025);
  a025=(2.*a328);
  a290=(a290*a328);
  a529=(a327*a290);
  a329=(a329*a328);
  a529=(a529+a329);
  a025=(a025-a529);
  a489=(a489*a025);
  a228=(a228+a489);
  a289=(a289?a228:0);
  a112=(a021*a112);
  a308=(a308*a112);
  a331=(a331*a309);
  a308=(a308+a331);
  a309=(a309+a315);
  a309=(a309+a320);
  a308=(a308-a309);
  a132=(a021*a132);
  a314=(a314*a132);
  a333=(a333*a315);
  a314=(a314+a333);
  a308=(a308+a314);
  a021=(a021*a470);
  a319=(a319*a021);
  a334=(a334*a320);
  a319=(a319+a334);
  a308=(a308+a319);
  a446=(a008*a446);
  a302=(a302*a446);
  a335=(a335*a303);
  a302=(a302+a335);
  a308=(a308+a302);
  a486=(a008*a486);
  a323=(a323*a486);
  a336=(a336*a324);
  a323=(a323+a336);
  a308=(a308+a323);
  a008=(a008*a290);
  a327=(a327*a008);
  a337=(a337*a328);
  a327=(a327+a337);
  a308=(a308+a327);
  a308=(a308+a303);
  a308=(a308+a324);
  a308=(a308+a328);
  a330=(a330?a308:0);
  a289=(a289+a330);
  a288=(a288*a289);
  a305=(a305+a288);
  a305=(a167+a305);
  a285=(a285?a305:0);
  a292=(a292?a036:0);
  a291=(a291?a167:0);
  a292=(a292+a291);
  a338=(a338?a292:0);
  a285=(a285+a338);
  a268=(a268*a285);
  a059=(a059+a268);
  a267=(a267+a059);
  a191=(a191*a178);
  a450=(a450-a158);
  a450=(a450+a553);
  a266=(a266*a450);
  a191=(a191+a266);
  a191=(-a191);
  a296=(a296?a191:0);
  a267=(a267+a296);
  a148=(a148+a265);
  a148=(a148+a051);
  a148=(a155-a148);
  a148=(a148+a154);
  a265=arg[6]? arg[6][257] : 0;
  a271=(a271*a265);
  a265=arg[6]? arg[6][258] : 0;
  a265=(a265+a149);
  a287=(a287*a265);
  a153=(a153*a287);
  a271=(a271+a153);
  a148=(a148-a271);
  a516=(a516*a148);
  a332=(a332*a516);
  a286=(a286*a285);
  a332=(a332+a286);
  a267=(a267-a332);
  if (res[1]!=0) res[1][430]=a267;
  if (res[1]!=0) res[1][431]=a285;
  a051=(a051+a155);
  a051=(a051-a154);
  if (res[1]!=0) res[1][432]=a051;
  a051=arg[6]? arg[6][195] : 0;
  a163=(a163*a051);
  a394=(a156*a394);
  a163=(a163+a394);
  a281=(a281*a163);
  a465=(a282*a465);
  a476=(a476-a184);
  a016=(a016*a476);
  a465=(a465+a016);
  a099=(a099+a465);
  a465=(a099-a460);
  a016=arg[6]? arg[6][202] : 0;
  a184=(a340*a016);
  a394=arg[6]? arg[6][203] : 0;
  a154=(a024*a549);
  a394=(a394+a154);
  a154=(a339*a394);
  a155=(a297*a154);
  a184=(a184+a155);
  a465=(a465+a184);
  a155=(a269*a465);
  a281=(a281+a155);
  if (res[1]!=0) res[1][433]=a281;
  a343=(a343*a163);
  a282=(a282*a556);
  a038=(a038*a476);
  a282=(a282+a038);
  a038=(a009-a282);
  a339=(a339*a016);
  a394=(a340*a394);
  a297=(a297*a394);
  a339=(a339-a297);
  a038=(a038+a339);
  a269=(a269*a038);
  a343=(a343+a269);
  if (res[1]!=0) res[1][434]=a343;
  if (res[1]!=0) res[1][435]=a465;
  if (res[1]!=0) res[1][436]=a038;
  a477=(a477*a465);
  a207=(a207*a038);
  a477=(a477+a207);
  a477=(a477/a453);
  if (res[1]!=0) res[1][437]=a477;
  a453=arg[6]? arg[6][204] : 0;
  a207=(a453-a477);
  if (res[1]!=0) res[1][438]=a207;
  a207=arg[6]? arg[6][259] : 0;
  a156=(a156*a207);
  a347=(a347*a051);
  a156=(a156+a347);
  a345=(a345*a156);
  a348=(a348*a477);
  a345=(a345+a348);
  a340=(a340*a345);
  a349=(a349*a154);
  a340=(a340+a349);
  if (res[1]!=0) res[1][439]=a340;
  a340=arg[6]? arg[6][205] : 0;
  a151=(a151*a340);
  a351=(a351*a151);
  a151=arg[6]? arg[6][206] : 0;
  a350=(a350*a151);
  a351=(a351+a350);
  a354=(a354*a351);
  a351=arg[6]? arg[6][207] : 0;
  a353=(a353*a351);
  a352=(a352*a353);
  a354=(a354+a352);
  a354=(a354/a356);
  a356=arg[6]? arg[6][209] : 0;
  a355=(a355*a356);
  a354=(a354-a355);
  a223=(a223*a354);
  a380=(a380*a223);
  a356=(a356/a346);
  a359=(a359*a453);
  a356=(a356-a359);
  a495=(a495*a356);
  a495=(a495/a363);
  a099=(a099+a184);
  a099=(a099-a460);
  a235=(a235*a099);
  a009=(a009+a339);
  a009=(a009-a282);
  a455=(a455*a009);
  a235=(a235+a455);
  a342=(a235/a342);
  a482=(a482*a453);
  a456=(a456*a482);
  a342=(a342-a456);
  a361=(a361*a342);
  a361=(a361/a362);
  a100=(a100*a342);
  a447=(a447*a100);
  a361=(a361-a447);
  a150=(a150*a361);
  a495=(a495+a150);
  a150=(a495/a365);
  a364=(a361/a364);
  a298=(a298*a364);
  a150=(a150+a298);
  a379=(a379*a150);
  a368=(a368*a361);
  a367=(a367*a364);
  a242=(a242*a367);
  a341=(a341*a242);
  a368=(a368+a341);
  a284=(a284*a368);
  a341=(a368+a284);
  a284=(a369*a284);
  a370=(a370*a368);
  a284=(a284+a370);
  a341=(a341+a284);
  a284=(a369*a284);
  a372=(a372*a368);
  a284=(a284+a372);
  a341=(a341+a284);
  a284=(a369*a284);
  a373=(a373*a368);
  a284=(a284+a373);
  a341=(a341+a284);
  a284=(a369*a284);
  a374=(a374*a368);
  a284=(a284+a374);
  a374=(a341+a284);
  a284=(a369*a284);
  a375=(a375*a368);
  a284=(a284+a375);
  a374=(a374+a284);
  a284=(a369*a284);
  a377=(a377*a368);
  a284=(a284+a377);
  a377=(a374+a284);
  a369=(a369*a284);
  a378=(a378*a368);
  a369=(a369+a378);
  a377=(a377+a369);
  a377=(a357*a377);
  a366=(a366*a377);
  a379=(a379+a366);
  a358=(a358*a379);
  a380=(a380+a358);
  a358=(a384*a380);
  a379=(a382*a099);
  a100=(a100/a383);
  a295=(a295*a100);
  a100=(a011*a295);
  a379=(a379-a100);
  a379=(a379/a346);
  a443=(a443*a453);
  a379=(a379-a443);
  a443=(a381*a379);
  a358=(a358+a443);
  a159=(a159*a354);
  a376=(a376*a159);
  a388=(a388*a495);
  a354=(a242/a365);
  a215=(a215*a364);
  a354=(a354+a215);
  a354=(a360*a354);
  a388=(a388+a354);
  a386=(a386*a388);
  a374=(a357*a374);
  a389=(a389*a374);
  a386=(a386+a389);
  a386=(a387*a386);
  a376=(a376+a386);
  a386=(a392*a376);
  a389=arg[6]? arg[6][208] : 0;
  a389=(2.*a389);
  a374=(a391*a389);
  a388=(a390*a374);
  a386=(a386-a388);
  a388=(a401*a386);
  a549=(2.*a549);
  a024=(a024*a549);
  a024=(2.*a024);
  a549=(a395*a024);
  a354=(a399*a549);
  a215=(a382*a009);
  a443=(a037*a295);
  a215=(a215-a443);
  a215=(a215/a346);
  a498=(a498*a453);
  a215=(a215-a498);
  a502=(a502*a215);
  a514=(a514*a379);
  a502=(a502-a514);
  a514=(a397*a502);
  a498=(a398*a215);
  a514=(a514+a498);
  a498=(a384*a215);
  a346=(a397*a379);
  a498=(a498+a346);
  a498=(2.*a498);
  a346=(a384*a498);
  a443=(a400*a379);
  a346=(a346+a443);
  a514=(a514-a346);
  a346=(a396*a514);
  a354=(a354+a346);
  a502=(a384*a502);
  a398=(a398*a379);
  a502=(a502+a398);
  a498=(a397*a498);
  a400=(a400*a215);
  a498=(a498+a400);
  a502=(a502+a498);
  a498=(a395*a502);
  a024=(a396*a024);
  a400=(a402*a024);
  a498=(a498-a400);
  a354=(a354-a498);
  a498=(a393*a354);
  a388=(a388+a498);
  a358=(a358+a388);
  a376=(a391*a376);
  a389=(a392*a389);
  a390=(a390*a389);
  a376=(a376+a390);
  a390=(a404*a376);
  a388=(a395*a514);
  a498=(a399*a024);
  a388=(a388-a498);
  a498=(a402*a549);
  a400=(a396*a502);
  a498=(a498+a400);
  a388=(a388+a498);
  a498=(a403*a388);
  a390=(a390+a498);
  a358=(a358-a390);
  a371=(a371*a159);
  a405=(a405*a495);
  a166=(a166*a242);
  a166=(a166/a365);
  a467=(a467*a364);
  a166=(a166+a467);
  a360=(a360*a166);
  a405=(a405+a360);
  a407=(a407*a405);
  a357=(a357*a341);
  a406=(a406*a357);
  a407=(a407+a406);
  a387=(a387*a407);
  a371=(a371+a387);
  a392=(a392*a371);
  a374=(a408*a374);
  a392=(a392-a374);
  a374=(a413*a392);
  a387=(a411*a549);
  a407=(a397*a514);
  a406=(a399*a215);
  a407=(a407+a406);
  a406=(a384*a502);
  a357=(a402*a379);
  a406=(a406+a357);
  a407=(a407-a406);
  a406=(a397*a407);
  a357=(a410*a215);
  a406=(a406+a357);
  a514=(a384*a514);
  a399=(a399*a379);
  a514=(a514+a399);
  a502=(a397*a502);
  a402=(a402*a215);
  a502=(a502+a402);
  a514=(a514+a502);
  a502=(a384*a514);
  a402=(a412*a379);
  a502=(a502+a402);
  a406=(a406-a502);
  a502=(a396*a406);
  a387=(a387+a502);
  a384=(a384*a407);
  a410=(a410*a379);
  a384=(a384+a410);
  a514=(a397*a514);
  a412=(a412*a215);
  a514=(a514+a412);
  a384=(a384+a514);
  a514=(a395*a384);
  a412=(a414*a024);
  a514=(a514-a412);
  a387=(a387-a514);
  a514=(a409*a387);
  a374=(a374+a514);
  a358=(a358-a374);
  a391=(a391*a371);
  a408=(a408*a389);
  a391=(a391+a408);
  a408=(a416*a391);
  a395=(a395*a406);
  a411=(a411*a024);
  a395=(a395-a411);
  a414=(a414*a549);
  a396=(a396*a384);
  a414=(a414+a396);
  a395=(a395+a414);
  a414=(a415*a395);
  a408=(a408+a414);
  a358=(a358+a408);
  a358=(a358/a382);
  a385=(a385*a295);
  a358=(a358+a385);
  if (res[1]!=0) res[1][440]=a358;
  a397=(a397*a380);
  a215=(a381*a215);
  a397=(a397+a215);
  a404=(a404*a386);
  a388=(a393*a388);
  a404=(a404+a388);
  a397=(a397+a404);
  a401=(a401*a376);
  a354=(a403*a354);
  a401=(a401+a354);
  a397=(a397+a401);
  a416=(a416*a392);
  a395=(a409*a395);
  a416=(a416+a395);
  a397=(a397+a416);
  a413=(a413*a391);
  a387=(a415*a387);
  a413=(a413+a387);
  a397=(a397+a413);
  a397=(a397/a382);
  a417=(a417*a295);
  a397=(a397+a417);
  if (res[1]!=0) res[1][441]=a397;
  a380=(a419*a380);
  a342=(a342/a485);
  a342=(a382*a342);
  a418=(a418*a295);
  a342=(a342-a418);
  a381=(a381*a342);
  a380=(a380+a381);
  a380=(a380/a382);
  a420=(a420*a295);
  a380=(a380+a420);
  if (res[1]!=0) res[1][442]=a380;
  a386=(a422*a386);
  a421=(a421*a342);
  a519=(a519*a342);
  a380=(a419*a519);
  a421=(a421+a380);
  a393=(a393*a421);
  a386=(a386+a393);
  a386=(a386/a382);
  a423=(a423*a295);
  a386=(a386+a423);
  if (res[1]!=0) res[1][443]=a386;
  a422=(a422*a376);
  a403=(a403*a421);
  a422=(a422+a403);
  a422=(a422/a382);
  a424=(a424*a295);
  a422=(a422+a424);
  if (res[1]!=0) res[1][444]=a422;
  a392=(a426*a392);
  a425=(a425*a342);
  a222=(a222*a519);
  a419=(a419*a222);
  a425=(a425+a419);
  a409=(a409*a425);
  a392=(a392+a409);
  a392=(a392/a382);
  a427=(a427*a295);
  a392=(a392+a427);
  if (res[1]!=0) res[1][445]=a392;
  a426=(a426*a391);
  a415=(a415*a425);
  a426=(a426+a415);
  a426=(a426/a382);
  a428=(a428*a295);
  a426=(a426+a428);
  if (res[1]!=0) res[1][446]=a426;
  a099=(a429*a099);
  a426=arg[6]? arg[6][210] : 0;
  a011=(a011*a426);
  a099=(a099+a011);
  a011=(a433*a099);
  a432=(a432*a482);
  a019=(a019*a235);
  a432=(a432+a019);
  a432=(a432/a459);
  a453=(a432-a453);
  a474=(a474*a453);
  a453=(a430*a474);
  a011=(a011+a453);
  a011=(a011/a431);
  a434=(a434*a432);
  a011=(a011-a434);
  a009=(a429*a009);
  a037=(a037*a426);
  a009=(a009+a037);
  a037=(a436*a009);
  a434=arg[6]? arg[6][211] : 0;
  a453=(a435*a434);
  a037=(a037+a453);
  a037=(a433*a037);
  a437=(a437*a474);
  a037=(a037+a437);
  a037=(a439*a037);
  a037=(a037/a431);
  a438=(a438*a432);
  a037=(a037-a438);
  a011=(a011+a037);
  a011=(-a011);
  if (res[1]!=0) res[1][447]=a011;
  a436=(a436*a099);
  a430=(a430*a434);
  a436=(a436+a430);
  a436=(a433*a436);
  a440=(a440*a474);
  a436=(a436+a440);
  a439=(a439*a436);
  a439=(a439/a431);
  a441=(a441*a432);
  a439=(a439-a441);
  a009=(a433*a009);
  a435=(a435*a474);
  a009=(a009+a435);
  a009=(a009/a431);
  a442=(a442*a432);
  a009=(a009-a442);
  a439=(a439-a009);
  if (res[1]!=0) res[1][448]=a439;
  a433=(a433*a426);
  a429=(a429*a474);
  a433=(a433+a429);
  if (res[1]!=0) res[1][449]=a433;
  if (res[1]!=0) res[1][450]=a545;
  if (res[1]!=0) res[1][451]=a481;
  if (res[1]!=0) res[1][452]=a062;
  if (res[1]!=0) res[1][453]=a521;
  if (res[1]!=0) res[1][454]=a458;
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

/* tangent_step_zhai:(carry[31],tangent[30x4],dt,parameters[66],dparameters[65x4])->(carry_next[31],tangent_next[30x4]) */
static int casadi_f2(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i, j;
  casadi_real **res1=res+2, *rr, *w01=w+627, *w02=w+637, w03, *w04=w+647, w05, w06, *w08=w+657, *w09=w+777, *w10=w+817, *w12=w+857;
  casadi_real *w13=w+867, *w14=w+907, *w15=w+917, *w16=w+957, *w17=w+997;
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
  if (sz_w) *sz_w = 1117;
  return 0;
}

CASADI_SYMBOL_EXPORT int tangent_step_zhai_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 12*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 4*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 1117*sizeof(casadi_real);
  return 0;
}


#ifdef __cplusplus
} /* extern "C" */
#endif
/* vector forward mode, 4 lanes (symbolic/lane_tangent.py) */
#include <math.h>
#include <string.h>
typedef double tm_lane __attribute__((vector_size(32)));
static const tm_lane tm_lane_zero = {0};
static inline double tm_sign(double x) { return x < 0 ? -1. : x > 0 ? 1. : x; }
static void tm_step_dual(const double* const* x, const tm_lane* const* dx, double* const* y, tm_lane* const* dy) {
  double w0, w1, w2, w3, w4, w5, w6, w7, w8, w9, w10, w11, w12, w13, w14, w15, w16, w17, w18, w19, w20, w21, w22, w23, w24, w25, w26, w27, w28, w29, w30, w31, w32, w33, w34, w35, w36, w37, w38, w39, w40, w41, w42, w43, w44, w45, w46, w47, w48, w49, w50, w51, w52, w53, w54, w55, w56, w57, w58, w59, w60, w61, w62, w63, w64, w65, w66, w67, w68, w69, w70, w71, w72, w73, w74, w75, w76, w77, w78, w79, w80, w81, w82, w83, w84, w85, w86, w87, w88, w89, w90, w91, w92, w93, w94, w95, w96, w97, w98, w99, w100, w101, w102, w103, w104, w105, w106, w107, w108, w109, w110, w111, w112, w113, w114, w115, w116, w117, w118, w119, w120, w121, w122, w123, w124, w125, w126, w127, w128, w129, w130, w131, w132, w133, w134, w135, w136, w137, w138, w139, w140, w141, w142, w143, w144, w145, w146, w147, w148, w149, w150;
  tm_lane d0, d1, d2, d3, d4, d5, d6, d7, d8, d9, d10, d11, d12, d13, d14, d15, d16, d17, d18, d19, d20, d21, d22, d23, d24, d25, d26, d27, d28, d29, d30, d31, d32, d33, d34, d35, d36, d37, d38, d39, d40, d41, d42, d43, d44, d45, d46, d47, d48, d49, d50, d51, d52, d53, d54, d55, d56, d57, d58, d59, d60, d61, d62, d63, d64, d65, d66, d67, d68, d69, d70, d71, d72, d73, d74, d75, d76, d77, d78, d79, d80, d81, d82, d83, d84, d85, d86, d87, d88, d89, d90, d91, d92, d93, d94, d95, d96, d97, d98, d99, d100, d101, d102, d103, d104, d105, d106, d107, d108, d109, d110, d111, d112, d113, d114, d115, d116, d117, d118, d119, d120, d121, d122, d123, d124, d125, d126, d127, d128, d129, d130, d131, d132, d133, d134, d135, d136, d137, d138, d139, d140, d141, d142, d143, d144, d145, d146, d147, d148, d149, d150;
  w0 = x[0][0];
  d0 = dx[0][0];
  w1 = x[0][10];
  d1 = dx[0][10];
  w2 = x[1][0];
  { double r = (w1*w2); tm_lane t = (w2)*d1; w3 = r; d3 = t; }
  { double r = (w0+w3); tm_lane t = d0 + d3; w3 = r; d3 = t; }
  w4 = -0.46293735614364523;
  w5 = x[2][46];
  d5 = dx[2][46];
  { double r = (w4*w5); tm_lane t = (w4)*d5; w6 = r; d6 = t; }
  w7 = x[2][43];
  d7 = dx[2][43];
  w8 = 0.8888888888888888;
  { double r = pow(w7,w8); tm_lane t = (w7 != 0.0 ? w8*r/w7 : w8*pow(w7,w8-1.0))*d7; w7 = r; d7 = t; }
  { double r = (w6*w7); tm_lane t = (w7)*d6 + (w6)*d7; w6 = r; d6 = t; }
  w9 = 0.0;
  w10 = -0.5;
  w11 = x[2][40];
  d11 = dx[2][40];
  { double r = (w10*w11); tm_lane t = (w10)*d11; w11 = r; d11 = t; }
  w12 = x[0][4];
  d12 = dx[0][4];
  { double r = (w0-w12); tm_lane t = d0 - d12; w13 = r; d13 = t; }
  w14 = x[0][8];
  d14 = dx[0][8];
  w15 = x[2][4];
  d15 = dx[2][4];
  w16 = x[2][23];
  d16 = dx[2][23];
  { double r = (w15-w16); tm_lane t = d15 - d16; w17 = r; d17 = t; }
  { double r = (w14*w17); tm_lane t = (w17)*d14 + (w14)*d17; w18 = r; d18 = t; }
  { double r = (w13+w18); tm_lane t = d13 + d18; w13 = r; d13 = t; }
  w18 = x[2][22];
  d18 = dx[2][22];
  w19 = x[0][7];
  d19 = dx[0][7];
  { double r = (w18*w19); tm_lane t = (w19)*d18 + (w18)*d19; w20 = r; d20 = t; }
  { double r = (w13-w20); tm_lane t = d13 - d20; w13 = r; d13 = t; }
  w21 = x[0][3];
  d21 = dx[0][3];
  w22 = x[2][5];
  d22 = dx[2][5];
  { double r = (w15-w22); tm_lane t = d15 - d22; w23 = r; d23 = t; }
  { double r = (w21*w23); tm_lane t = (w23)*d21 + (w21)*d23; w24 = r; d24 = t; }
  { double r = (w13-w24); tm_lane t = d13 - d24; w13 = r; d13 = t; }
  w24 = 0.9009688679024191;
  w25 = 0.5;
  w26 = x[2][3];
  d26 = dx[2][3];
  { double r = (w25*w26); tm_lane t = (w25)*d26; w27 = r; d27 = t; }
  w28 = x[0][30];
  w29 = (w28*w2);
  { double r = (w27*w29); tm_lane t = (w29)*d27; w27 = r; d27 = t; }
  w30 = 1.0;
  w31 = x[2][41];
  d31 = dx[2][41];
  w32 = x[2][42];
  d32 = dx[2][42];
  { double r = (w31/w32); tm_lane t = (d31 - r*d32)/w32; w31 = r; d31 = t; }
  { double r = (w30-w31); tm_lane t = -d31; w31 = r; d31 = t; }
  { double r = (w27*w31); tm_lane t = (w31)*d27 + (w27)*d31; w27 = r; d27 = t; }
  { double r = cos(w27); tm_lane t = (-sin(w27))*d27; w31 = r; d31 = t; }
  { double r = (w24*w31); tm_lane t = (w24)*d31; w32 = r; d32 = t; }
  w33 = 0.4338837391175581;
  { double r = sin(w27); tm_lane t = cos(w27)*d27; w27 = r; d27 = t; }
  { double r = (w33*w27); tm_lane t = (w33)*d27; w34 = r; d34 = t; }
  { double r = (w32+w34); tm_lane t = d32 + d34; w35 = r; d35 = t; }
  { double r = (w13*w35); tm_lane t = (w35)*d13 + (w13)*d35; w36 = r; d36 = t; }
  { double r = (w11+w36); tm_lane t = d11 + d36; w36 = r; d36 = t; }
  w37 = x[0][1];
  d37 = dx[0][1];
  w38 = x[0][5];
  d38 = dx[0][5];
  { double r = (w37-w38); tm_lane t = d37 - d38; w39 = r; d39 = t; }
  w40 = x[2][21];
  d40 = dx[2][21];
  { double r = (w40*w19); tm_lane t = (w19)*d40 + (w40)*d19; w41 = r; d41 = t; }
  { double r = (w39+w41); tm_lane t = d39 + d41; w39 = r; d39 = t; }
  w42 = x[0][2];
  d42 = dx[0][2];
  { double r = (w42*w23); tm_lane t = (w23)*d42 + (w42)*d23; w43 = r; d43 = t; }
  { double r = (w39+w43); tm_lane t = d39 + d43; w39 = r; d39 = t; }
  w43 = x[0][6];
  d43 = dx[0][6];
  { double r = (w43*w17); tm_lane t = (w17)*d43 + (w43)*d17; w44 = r; d44 = t; }
  { double r = (w39-w44); tm_lane t = d39 - d44; w39 = r; d39 = t; }
  { double r = (w33*w31); tm_lane t = (w33)*d31; w44 = r; d44 = t; }
  w45 = -0.9009688679024191;
  { double r = (w45*w27); tm_lane t = (w45)*d27; w46 = r; d46 = t; }
  { double r = (w44+w46); tm_lane t = d44 + d46; w47 = r; d47 = t; }
  { double r = (w39*w47); tm_lane t = (w47)*d39 + (w39)*d47; w48 = r; d48 = t; }
  { double r = (w36+w48); tm_lane t = d36 + d48; w36 = r; d36 = t; }
  { double r = fmax(w9,w36); tm_lane t = (w9 >= w36 ? tm_lane_zero : d36); w36 = r; d36 = t; }
  w48 = 1.1111111111111112;
  { double r = pow(w36,w48); tm_lane t = (w36 != 0.0 ? w48*r/w36 : w48*pow(w36,w48-1.0))*d36; w36 = r; d36 = t; }
  { double r = (w6*w36); tm_lane t = (w36)*d6 + (w6)*d36; w36 = r; d36 = t; }
  { double r = (w36*w35); tm_lane t = (w35)*d36 + (w36)*d35; w35 = r; d35 = t; }
  w49 = x[2][45];
  d49 = dx[2][45];
  w50 = x[0][14];
  d50 = dx[0][14];
  { double r = (w1-w50); tm_lane t = d1 - d50; w51 = r; d51 = t; }
  w52 = x[0][18];
  d52 = dx[0][18];
  { double r = (w52*w17); tm_lane t = (w17)*d52 + (w52)*d17; w53 = r; d53 = t; }
  { double r = (w51+w53); tm_lane t = d51 + d53; w51 = r; d51 = t; }
  w53 = x[0][17];
  d53 = dx[0][17];
  { double r = (w18*w53); tm_lane t = (w53)*d18 + (w18)*d53; w54 = r; d54 = t; }
  { double r = (w51-w54); tm_lane t = d51 - d54; w51 = r; d51 = t; }
  w55 = x[0][13];
  d55 = dx[0][13];
  { double r = (w55*w23); tm_lane t = (w23)*d55 + (w55)*d23; w56 = r; d56 = t; }
  { double r = (w51-w56); tm_lane t = d51 - d56; w51 = r; d51 = t; }
  { double r = (w49*w51); tm_lane t = (w51)*d49 + (w49)*d51; w51 = r; d51 = t; }
  { double r = (w35-w51); tm_lane t = d35 - d51; w35 = r; d35 = t; }
  w51 = -0.4338837391175581;
  { double r = (w51*w27); tm_lane t = (w51)*d27; w56 = r; d56 = t; }
  { double r = (w32+w56); tm_lane t = d32 + d56; w32 = r; d32 = t; }
  { double r = (w13*w32); tm_lane t = (w32)*d13 + (w13)*d32; w57 = r; d57 = t; }
  { double r = (w11+w57); tm_lane t = d11 + d57; w57 = r; d57 = t; }
  { double r = (w46-w44); tm_lane t = d46 - d44; w46 = r; d46 = t; }
  { double r = (w39*w46); tm_lane t = (w46)*d39 + (w39)*d46; w58 = r; d58 = t; }
  { double r = (w57+w58); tm_lane t = d57 + d58; w57 = r; d57 = t; }
  { double r = fmax(w9,w57); tm_lane t = (w9 >= w57 ? tm_lane_zero : d57); w57 = r; d57 = t; }
  { double r = pow(w57,w48); tm_lane t = (w57 != 0.0 ? w48*r/w57 : w48*pow(w57,w48-1.0))*d57; w57 = r; d57 = t; }
  { double r = (w6*w57); tm_lane t = (w57)*d6 + (w6)*d57; w57 = r; d57 = t; }
  { double r = (w57*w32); tm_lane t = (w32)*d57 + (w57)*d32; w32 = r; d32 = t; }
  { double r = (w35+w32); tm_lane t = d35 + d32; w35 = r; d35 = t; }
  w32 = 0.6234898018587335;
  { double r = (w32*w31); tm_lane t = (w32)*d31; w58 = r; d58 = t; }
  w59 = 0.7818314824680298;
  { double r = (w59*w27); tm_lane t = (w59)*d27; w60 = r; d60 = t; }
  { double r = (w58+w60); tm_lane t = d58 + d60; w61 = r; d61 = t; }
  { double r = (w13*w61); tm_lane t = (w61)*d13 + (w13)*d61; w62 = r; d62 = t; }
  { double r = (w11+w62); tm_lane t = d11 + d62; w62 = r; d62 = t; }
  { double r = (w59*w31); tm_lane t = (w59)*d31; w63 = r; d63 = t; }
  w64 = -0.6234898018587335;
  { double r = (w64*w27); tm_lane t = (w64)*d27; w65 = r; d65 = t; }
  { double r = (w63+w65); tm_lane t = d63 + d65; w66 = r; d66 = t; }
  { double r = (w39*w66); tm_lane t = (w66)*d39 + (w39)*d66; w67 = r; d67 = t; }
  { double r = (w62+w67); tm_lane t = d62 + d67; w62 = r; d62 = t; }
  { double r = fmax(w9,w62); tm_lane t = (w9 >= w62 ? tm_lane_zero : d62); w62 = r; d62 = t; }
  { double r = pow(w62,w48); tm_lane t = (w62 != 0.0 ? w48*r/w62 : w48*pow(w62,w48-1.0))*d62; w62 = r; d62 = t; }
  { double r = (w6*w62); tm_lane t = (w62)*d6 + (w6)*d62; w62 = r; d62 = t; }
  { double r = (w62*w61); tm_lane t = (w61)*d62 + (w62)*d61; w61 = r; d61 = t; }
  { double r = (w35+w61); tm_lane t = d35 + d61; w35 = r; d35 = t; }
  w61 = -0.7818314824680298;
  { double r = (w61*w27); tm_lane t = (w61)*d27; w67 = r; d67 = t; }
  { double r = (w58+w67); tm_lane t = d58 + d67; w58 = r; d58 = t; }
  { double r = (w13*w58); tm_lane t = (w58)*d13 + (w13)*d58; w68 = r; d68 = t; }
  { double r = (w11+w68); tm_lane t = d11 + d68; w68 = r; d68 = t; }
  { double r = (w65-w63); tm_lane t = d65 - d63; w65 = r; d65 = t; }
  { double r = (w39*w65); tm_lane t = (w65)*d39 + (w39)*d65; w69 = r; d69 = t; }
  { double r = (w68+w69); tm_lane t = d68 + d69; w68 = r; d68 = t; }
  { double r = fmax(w9,w68); tm_lane t = (w9 >= w68 ? tm_lane_zero : d68); w68 = r; d68 = t; }
  { double r = pow(w68,w48); tm_lane t = (w68 != 0.0 ? w48*r/w68 : w48*pow(w68,w48-1.0))*d68; w68 = r; d68 = t; }
  { double r = (w6*w68); tm_lane t = (w68)*d6 + (w6)*d68; w68 = r; d68 = t; }
  { double r = (w68*w58); tm_lane t = (w58)*d68 + (w68)*d58; w58 = r; d58 = t; }
  { double r = (w35+w58); tm_lane t = d35 + d58; w35 = r; d35 = t; }
  w58 = 0.2225209339563144;
  { double r = (w58*w31); tm_lane t = (w58)*d31; w69 = r; d69 = t; }
  w70 = 0.9749279121818236;
  { double r = (w70*w27); tm_lane t = (w70)*d27; w71 = r; d71 = t; }
  { double r = (w69+w71); tm_lane t = d69 + d71; w72 = r; d72 = t; }
  { double r = (w13*w72); tm_lane t = (w72)*d13 + (w13)*d72; w73 = r; d73 = t; }
  { double r = (w11+w73); tm_lane t = d11 + d73; w73 = r; d73 = t; }
  { double r = (w70*w31); tm_lane t = (w70)*d31; w74 = r; d74 = t; }
  w75 = -0.2225209339563144;
  { double r = (w75*w27); tm_lane t = (w75)*d27; w76 = r; d76 = t; }
  { double r = (w74+w76); tm_lane t = d74 + d76; w77 = r; d77 = t; }
  { double r = (w39*w77); tm_lane t = (w77)*d39 + (w39)*d77; w78 = r; d78 = t; }
  { double r = (w73+w78); tm_lane t = d73 + d78; w73 = r; d73 = t; }
  { double r = fmax(w9,w73); tm_lane t = (w9 >= w73 ? tm_lane_zero : d73); w73 = r; d73 = t; }
  { double r = pow(w73,w48); tm_lane t = (w73 != 0.0 ? w48*r/w73 : w48*pow(w73,w48-1.0))*d73; w73 = r; d73 = t; }
  { double r = (w6*w73); tm_lane t = (w73)*d6 + (w6)*d73; w73 = r; d73 = t; }
  { double r = (w73*w72); tm_lane t = (w72)*d73 + (w73)*d72; w72 = r; d72 = t; }
  { double r = (w35+w72); tm_lane t = d35 + d72; w35 = r; d35 = t; }
  w72 = -0.9749279121818236;
  { double r = (w72*w27); tm_lane t = (w72)*d27; w78 = r; d78 = t; }
  { double r = (w69+w78); tm_lane t = d69 + d78; w69 = r; d69 = t; }
  { double r = (w13*w69); tm_lane t = (w69)*d13 + (w13)*d69; w79 = r; d79 = t; }
  { double r = (w11+w79); tm_lane t = d11 + d79; w79 = r; d79 = t; }
  { double r = (w76-w74); tm_lane t = d76 - d74; w76 = r; d76 = t; }
  { double r = (w39*w76); tm_lane t = (w76)*d39 + (w39)*d76; w80 = r; d80 = t; }
  { double r = (w79+w80); tm_lane t = d79 + d80; w79 = r; d79 = t; }
  { double r = fmax(w9,w79); tm_lane t = (w9 >= w79 ? tm_lane_zero : d79); w79 = r; d79 = t; }
  { double r = pow(w79,w48); tm_lane t = (w79 != 0.0 ? w48*r/w79 : w48*pow(w79,w48-1.0))*d79; w79 = r; d79 = t; }
  { double r = (w6*w79); tm_lane t = (w79)*d6 + (w6)*d79; w79 = r; d79 = t; }
  { double r = (w79*w69); tm_lane t = (w69)*d79 + (w79)*d69; w69 = r; d69 = t; }
  { double r = (w35+w69); tm_lane t = d35 + d69; w35 = r; d35 = t; }
  { double r = (w45*w31); tm_lane t = (w45)*d31; w69 = r; d69 = t; }
  { double r = (w34+w69); tm_lane t = d34 + d69; w34 = r; d34 = t; }
  { double r = (w13*w34); tm_lane t = (w34)*d13 + (w13)*d34; w80 = r; d80 = t; }
  { double r = (w11+w80); tm_lane t = d11 + d80; w80 = r; d80 = t; }
  { double r = (w24*w27); tm_lane t = (w24)*d27; w81 = r; d81 = t; }
  { double r = (w81+w44); tm_lane t = d81 + d44; w82 = r; d82 = t; }
  { double r = (w39*w82); tm_lane t = (w82)*d39 + (w39)*d82; w83 = r; d83 = t; }
  { double r = (w80+w83); tm_lane t = d80 + d83; w80 = r; d80 = t; }
  { double r = fmax(w9,w80); tm_lane t = (w9 >= w80 ? tm_lane_zero : d80); w80 = r; d80 = t; }
  { double r = pow(w80,w48); tm_lane t = (w80 != 0.0 ? w48*r/w80 : w48*pow(w80,w48-1.0))*d80; w80 = r; d80 = t; }
  { double r = (w6*w80); tm_lane t = (w80)*d6 + (w6)*d80; w80 = r; d80 = t; }
  { double r = (w80*w34); tm_lane t = (w34)*d80 + (w80)*d34; w34 = r; d34 = t; }
  { double r = (w35+w34); tm_lane t = d35 + d34; w35 = r; d35 = t; }
  { double r = (w64*w31); tm_lane t = (w64)*d31; w34 = r; d34 = t; }
  { double r = (w60+w34); tm_lane t = d60 + d34; w60 = r; d60 = t; }
  { double r = (w13*w60); tm_lane t = (w60)*d13 + (w13)*d60; w83 = r; d83 = t; }
  { double r = (w11+w83); tm_lane t = d11 + d83; w83 = r; d83 = t; }
  { double r = (w32*w27); tm_lane t = (w32)*d27; w84 = r; d84 = t; }
  { double r = (w84+w63); tm_lane t = d84 + d63; w85 = r; d85 = t; }
  { double r = (w39*w85); tm_lane t = (w85)*d39 + (w39)*d85; w86 = r; d86 = t; }
  { double r = (w83+w86); tm_lane t = d83 + d86; w83 = r; d83 = t; }
  { double r = fmax(w9,w83); tm_lane t = (w9 >= w83 ? tm_lane_zero : d83); w83 = r; d83 = t; }
  { double r = pow(w83,w48); tm_lane t = (w83 != 0.0 ? w48*r/w83 : w48*pow(w83,w48-1.0))*d83; w83 = r; d83 = t; }
  { double r = (w6*w83); tm_lane t = (w83)*d6 + (w6)*d83; w83 = r; d83 = t; }
  { double r = (w83*w60); tm_lane t = (w60)*d83 + (w83)*d60; w60 = r; d60 = t; }
  { double r = (w35+w60); tm_lane t = d35 + d60; w35 = r; d35 = t; }
  { double r = (w75*w31); tm_lane t = (w75)*d31; w60 = r; d60 = t; }
  { double r = (w71+w60); tm_lane t = d71 + d60; w71 = r; d71 = t; }
  { double r = (w13*w71); tm_lane t = (w71)*d13 + (w13)*d71; w86 = r; d86 = t; }
  { double r = (w11+w86); tm_lane t = d11 + d86; w86 = r; d86 = t; }
  { double r = (w58*w27); tm_lane t = (w58)*d27; w87 = r; d87 = t; }
  { double r = (w87+w74); tm_lane t = d87 + d74; w88 = r; d88 = t; }
  { double r = (w39*w88); tm_lane t = (w88)*d39 + (w39)*d88; w89 = r; d89 = t; }
  { double r = (w86+w89); tm_lane t = d86 + d89; w86 = r; d86 = t; }
  { double r = fmax(w9,w86); tm_lane t = (w9 >= w86 ? tm_lane_zero : d86); w86 = r; d86 = t; }
  { double r = pow(w86,w48); tm_lane t = (w86 != 0.0 ? w48*r/w86 : w48*pow(w86,w48-1.0))*d86; w86 = r; d86 = t; }
  { double r = (w6*w86); tm_lane t = (w86)*d6 + (w6)*d86; w86 = r; d86 = t; }
  { double r = (w86*w71); tm_lane t = (w71)*d86 + (w86)*d71; w71 = r; d71 = t; }
  { double r = (w35+w71); tm_lane t = d35 + d71; w35 = r; d35 = t; }
  { double r = (w69+w56); tm_lane t = d69 + d56; w69 = r; d69 = t; }
  { double r = (w13*w69); tm_lane t = (w69)*d13 + (w13)*d69; w56 = r; d56 = t; }
  { double r = (w11+w56); tm_lane t = d11 + d56; w56 = r; d56 = t; }
  { double r = (w81-w44); tm_lane t = d81 - d44; w81 = r; d81 = t; }
  { double r = (w39*w81); tm_lane t = (w81)*d39 + (w39)*d81; w44 = r; d44 = t; }
  { double r = (w56+w44); tm_lane t = d56 + d44; w56 = r; d56 = t; }
  { double r = fmax(w9,w56); tm_lane t = (w9 >= w56 ? tm_lane_zero : d56); w56 = r; d56 = t; }
  { double r = pow(w56,w48); tm_lane t = (w56 != 0.0 ? w48*r/w56 : w48*pow(w56,w48-1.0))*d56; w56 = r; d56 = t; }
  { double r = (w6*w56); tm_lane t = (w56)*d6 + (w6)*d56; w56 = r; d56 = t; }
  { double r = (w56*w69); tm_lane t = (w69)*d56 + (w56)*d69; w69 = r; d69 = t; }
  { double r = (w35+w69); tm_lane t = d35 + d69; w35 = r; d35 = t; }
  { double r = (w34+w67); tm_lane t = d34 + d67; w34 = r; d34 = t; }
  { double r = (w13*w34); tm_lane t = (w34)*d13 + (w13)*d34; w67 = r; d67 = t; }
  { double r = (w11+w67); tm_lane t = d11 + d67; w67 = r; d67 = t; }
  { double r = (w84-w63); tm_lane t = d84 - d63; w84 = r; d84 = t; }
  { double r = (w39*w84); tm_lane t = (w84)*d39 + (w39)*d84; w63 = r; d63 = t; }
  { double r = (w67+w63); tm_lane t = d67 + d63; w67 = r; d67 = t; }
  { double r = fmax(w9,w67); tm_lane t = (w9 >= w67 ? tm_lane_zero : d67); w67 = r; d67 = t; }
  { double r = pow(w67,w48); tm_lane t = (w67 != 0.0 ? w48*r/w67 : w48*pow(w67,w48-1.0))*d67; w67 = r; d67 = t; }
  { double r = (w6*w67); tm_lane t = (w67)*d6 + (w6)*d67; w67 = r; d67 = t; }
  { double r = (w67*w34); tm_lane t = (w34)*d67 + (w67)*d34; w34 = r; d34 = t; }
  { double r = (w35+w34); tm_lane t = d35 + d34; w35 = r; d35 = t; }
  { double r = (w60+w78); tm_lane t = d60 + d78; w60 = r; d60 = t; }
  { double r = (w13*w60); tm_lane t = (w60)*d13 + (w13)*d60; w78 = r; d78 = t; }
  { double r = (w11+w78); tm_lane t = d11 + d78; w78 = r; d78 = t; }
  { double r = (w87-w74); tm_lane t = d87 - d74; w87 = r; d87 = t; }
  { double r = (w39*w87); tm_lane t = (w87)*d39 + (w39)*d87; w74 = r; d74 = t; }
  { double r = (w78+w74); tm_lane t = d78 + d74; w78 = r; d78 = t; }
  { double r = fmax(w9,w78); tm_lane t = (w9 >= w78 ? tm_lane_zero : d78); w78 = r; d78 = t; }
  { double r = pow(w78,w48); tm_lane t = (w78 != 0.0 ? w48*r/w78 : w48*pow(w78,w48-1.0))*d78; w78 = r; d78 = t; }
  { double r = (w6*w78); tm_lane t = (w78)*d6 + (w6)*d78; w78 = r; d78 = t; }
  { double r = (w78*w60); tm_lane t = (w60)*d78 + (w78)*d60; w60 = r; d60 = t; }
  { double r = (w35+w60); tm_lane t = d35 + d60; w35 = r; d35 = t; }
  { double r = (w13*w31); tm_lane t = (w31)*d13 + (w13)*d31; w13 = r; d13 = t; }
  { double r = (w11+w13); tm_lane t = d11 + d13; w60 = r; d60 = t; }
  { double r = (w39*w27); tm_lane t = (w27)*d39 + (w39)*d27; w39 = r; d39 = t; }
  { double r = (w60-w39); tm_lane t = d60 - d39; w60 = r; d60 = t; }
  { double r = fmax(w9,w60); tm_lane t = (w9 >= w60 ? tm_lane_zero : d60); w60 = r; d60 = t; }
  { double r = pow(w60,w48); tm_lane t = (w60 != 0.0 ? w48*r/w60 : w48*pow(w60,w48-1.0))*d60; w60 = r; d60 = t; }
  { double r = (w6*w60); tm_lane t = (w60)*d6 + (w6)*d60; w74 = r; d74 = t; }
  { double r = (w74*w31); tm_lane t = (w31)*d74 + (w74)*d31; w74 = r; d74 = t; }
  { double r = (w35+w74); tm_lane t = d35 + d74; w35 = r; d35 = t; }
  w74 = 0.46293735614364523;
  { double r = (w74*w5); tm_lane t = (w74)*d5; w34 = r; d34 = t; }
  { double r = (w34*w7); tm_lane t = (w7)*d34 + (w34)*d7; w34 = r; d34 = t; }
  { double r = (w11+w39); tm_lane t = d11 + d39; w11 = r; d11 = t; }
  { double r = (w11-w13); tm_lane t = d11 - d13; w11 = r; d11 = t; }
  { double r = fmax(w9,w11); tm_lane t = (w9 >= w11 ? tm_lane_zero : d11); w11 = r; d11 = t; }
  { double r = pow(w11,w48); tm_lane t = (w11 != 0.0 ? w48*r/w11 : w48*pow(w11,w48-1.0))*d11; w11 = r; d11 = t; }
  { double r = (w34*w11); tm_lane t = (w11)*d34 + (w34)*d11; w13 = r; d13 = t; }
  { double r = (w13*w31); tm_lane t = (w31)*d13 + (w13)*d31; w13 = r; d13 = t; }
  { double r = (w35+w13); tm_lane t = d35 + d13; w35 = r; d35 = t; }
  { double r = (w4*w5); tm_lane t = (w4)*d5; w4 = r; d4 = t; }
  w13 = x[2][37];
  d13 = dx[2][37];
  { double r = pow(w13,w8); tm_lane t = (w13 != 0.0 ? w8*r/w13 : w8*pow(w13,w8-1.0))*d13; w13 = r; d13 = t; }
  { double r = (w4*w13); tm_lane t = (w13)*d4 + (w4)*d13; w4 = r; d4 = t; }
  w8 = x[2][34];
  d8 = dx[2][34];
  { double r = (w10*w8); tm_lane t = (w10)*d8; w8 = r; d8 = t; }
  { double r = (w0-w12); tm_lane t = d0 - d12; w31 = r; d31 = t; }
  { double r = (w22*w21); tm_lane t = (w21)*d22 + (w22)*d21; w39 = r; d39 = t; }
  { double r = (w31+w39); tm_lane t = d31 + d39; w31 = r; d31 = t; }
  { double r = (w16*w14); tm_lane t = (w14)*d16 + (w16)*d14; w39 = r; d39 = t; }
  { double r = (w31-w39); tm_lane t = d31 - d39; w31 = r; d31 = t; }
  { double r = (w31-w20); tm_lane t = d31 - d20; w31 = r; d31 = t; }
  { double r = (w25*w26); tm_lane t = (w25)*d26; w39 = r; d39 = t; }
  { double r = (w39*w29); tm_lane t = (w29)*d39; w39 = r; d39 = t; }
  w7 = x[2][35];
  d7 = dx[2][35];
  w63 = x[2][36];
  d63 = dx[2][36];
  { double r = (w7/w63); tm_lane t = (d7 - r*d63)/w63; w7 = r; d7 = t; }
  { double r = (w30-w7); tm_lane t = -d7; w7 = r; d7 = t; }
  { double r = (w39*w7); tm_lane t = (w7)*d39 + (w39)*d7; w39 = r; d39 = t; }
  { double r = cos(w39); tm_lane t = (-sin(w39))*d39; w7 = r; d7 = t; }
  { double r = (w24*w7); tm_lane t = (w24)*d7; w63 = r; d63 = t; }
  { double r = sin(w39); tm_lane t = cos(w39)*d39; w39 = r; d39 = t; }
  { double r = (w33*w39); tm_lane t = (w33)*d39; w69 = r; d69 = t; }
  { double r = (w63+w69); tm_lane t = d63 + d69; w44 = r; d44 = t; }
  { double r = (w31*w44); tm_lane t = (w44)*d31 + (w31)*d44; w71 = r; d71 = t; }
  { double r = (w8+w71); tm_lane t = d8 + d71; w71 = r; d71 = t; }
  { double r = (w37-w38); tm_lane t = d37 - d38; w89 = r; d89 = t; }
  { double r = (w16*w43); tm_lane t = (w43)*d16 + (w16)*d43; w90 = r; d90 = t; }
  { double r = (w89+w90); tm_lane t = d89 + d90; w89 = r; d89 = t; }
  { double r = (w89+w41); tm_lane t = d89 + d41; w89 = r; d89 = t; }
  { double r = (w22*w42); tm_lane t = (w42)*d22 + (w22)*d42; w90 = r; d90 = t; }
  { double r = (w89-w90); tm_lane t = d89 - d90; w89 = r; d89 = t; }
  { double r = (w33*w7); tm_lane t = (w33)*d7; w33 = r; d33 = t; }
  { double r = (w45*w39); tm_lane t = (w45)*d39; w90 = r; d90 = t; }
  { double r = (w33+w90); tm_lane t = d33 + d90; w91 = r; d91 = t; }
  { double r = (w89*w91); tm_lane t = (w91)*d89 + (w89)*d91; w92 = r; d92 = t; }
  { double r = (w71+w92); tm_lane t = d71 + d92; w71 = r; d71 = t; }
  { double r = fmax(w9,w71); tm_lane t = (w9 >= w71 ? tm_lane_zero : d71); w71 = r; d71 = t; }
  { double r = pow(w71,w48); tm_lane t = (w71 != 0.0 ? w48*r/w71 : w48*pow(w71,w48-1.0))*d71; w71 = r; d71 = t; }
  { double r = (w4*w71); tm_lane t = (w71)*d4 + (w4)*d71; w71 = r; d71 = t; }
  { double r = (w71*w44); tm_lane t = (w44)*d71 + (w71)*d44; w44 = r; d44 = t; }
  w92 = x[2][39];
  d92 = dx[2][39];
  { double r = (w1-w50); tm_lane t = d1 - d50; w93 = r; d93 = t; }
  { double r = (w22*w55); tm_lane t = (w55)*d22 + (w22)*d55; w94 = r; d94 = t; }
  { double r = (w93+w94); tm_lane t = d93 + d94; w93 = r; d93 = t; }
  { double r = (w16*w52); tm_lane t = (w52)*d16 + (w16)*d52; w94 = r; d94 = t; }
  { double r = (w93-w94); tm_lane t = d93 - d94; w93 = r; d93 = t; }
  { double r = (w93-w54); tm_lane t = d93 - d54; w93 = r; d93 = t; }
  { double r = (w92*w93); tm_lane t = (w93)*d92 + (w92)*d93; w93 = r; d93 = t; }
  { double r = (w44-w93); tm_lane t = d44 - d93; w44 = r; d44 = t; }
  { double r = (w51*w39); tm_lane t = (w51)*d39; w51 = r; d51 = t; }
  { double r = (w63+w51); tm_lane t = d63 + d51; w63 = r; d63 = t; }
  { double r = (w31*w63); tm_lane t = (w63)*d31 + (w31)*d63; w93 = r; d93 = t; }
  { double r = (w8+w93); tm_lane t = d8 + d93; w93 = r; d93 = t; }
  { double r = (w90-w33); tm_lane t = d90 - d33; w90 = r; d90 = t; }
  { double r = (w89*w90); tm_lane t = (w90)*d89 + (w89)*d90; w54 = r; d54 = t; }
  { double r = (w93+w54); tm_lane t = d93 + d54; w93 = r; d93 = t; }
  { double r = fmax(w9,w93); tm_lane t = (w9 >= w93 ? tm_lane_zero : d93); w93 = r; d93 = t; }
  { double r = pow(w93,w48); tm_lane t = (w93 != 0.0 ? w48*r/w93 : w48*pow(w93,w48-1.0))*d93; w93 = r; d93 = t; }
  { double r = (w4*w93); tm_lane t = (w93)*d4 + (w4)*d93; w93 = r; d93 = t; }
  { double r = (w93*w63); tm_lane t = (w63)*d93 + (w93)*d63; w63 = r; d63 = t; }
  { double r = (w44+w63); tm_lane t = d44 + d63; w44 = r; d44 = t; }
  { double r = (w32*w7); tm_lane t = (w32)*d7; w63 = r; d63 = t; }
  { double r = (w59*w39); tm_lane t = (w59)*d39; w54 = r; d54 = t; }
  { double r = (w63+w54); tm_lane t = d63 + d54; w94 = r; d94 = t; }
  { double r = (w31*w94); tm_lane t = (w94)*d31 + (w31)*d94; w95 = r; d95 = t; }
  { double r = (w8+w95); tm_lane t = d8 + d95; w95 = r; d95 = t; }
  { double r = (w59*w7); tm_lane t = (w59)*d7; w59 = r; d59 = t; }
  { double r = (w64*w39); tm_lane t = (w64)*d39; w96 = r; d96 = t; }
  { double r = (w59+w96); tm_lane t = d59 + d96; w97 = r; d97 = t; }
  { double r = (w89*w97); tm_lane t = (w97)*d89 + (w89)*d97; w98 = r; d98 = t; }
  { double r = (w95+w98); tm_lane t = d95 + d98; w95 = r; d95 = t; }
  { double r = fmax(w9,w95); tm_lane t = (w9 >= w95 ? tm_lane_zero : d95); w95 = r; d95 = t; }
  { double r = pow(w95,w48); tm_lane t = (w95 != 0.0 ? w48*r/w95 : w48*pow(w95,w48-1.0))*d95; w95 = r; d95 = t; }
  { double r = (w4*w95); tm_lane t = (w95)*d4 + (w4)*d95; w95 = r; d95 = t; }
  { double r = (w95*w94); tm_lane t = (w94)*d95 + (w95)*d94; w94 = r; d94 = t; }
  { double r = (w44+w94); tm_lane t = d44 + d94; w44 = r; d44 = t; }
  { double r = (w61*w39); tm_lane t = (w61)*d39; w61 = r; d61 = t; }
  { double r = (w63+w61); tm_lane t = d63 + d61; w63 = r; d63 = t; }
  { double r = (w31*w63); tm_lane t = (w63)*d31 + (w31)*d63; w94 = r; d94 = t; }
  { double r = (w8+w94); tm_lane t = d8 + d94; w94 = r; d94 = t; }
  { double r = (w96-w59); tm_lane t = d96 - d59; w96 = r; d96 = t; }
  { double r = (w89*w96); tm_lane t = (w96)*d89 + (w89)*d96; w98 = r; d98 = t; }
  { double r = (w94+w98); tm_lane t = d94 + d98; w94 = r; d94 = t; }
  { double r = fmax(w9,w94); tm_lane t = (w9 >= w94 ? tm_lane_zero : d94); w94 = r; d94 = t; }
  { double r = pow(w94,w48); tm_lane t = (w94 != 0.0 ? w48*r/w94 : w48*pow(w94,w48-1.0))*d94; w94 = r; d94 = t; }
  { double r = (w4*w94); tm_lane t = (w94)*d4 + (w4)*d94; w94 = r; d94 = t; }
  { double r = (w94*w63); tm_lane t = (w63)*d94 + (w94)*d63; w63 = r; d63 = t; }
  { double r = (w44+w63); tm_lane t = d44 + d63; w44 = r; d44 = t; }
  { double r = (w58*w7); tm_lane t = (w58)*d7; w63 = r; d63 = t; }
  { double r = (w70*w39); tm_lane t = (w70)*d39; w98 = r; d98 = t; }
  { double r = (w63+w98); tm_lane t = d63 + d98; w99 = r; d99 = t; }
  { double r = (w31*w99); tm_lane t = (w99)*d31 + (w31)*d99; w100 = r; d100 = t; }
  { double r = (w8+w100); tm_lane t = d8 + d100; w100 = r; d100 = t; }
  { double r = (w70*w7); tm_lane t = (w70)*d7; w70 = r; d70 = t; }
  { double r = (w75*w39); tm_lane t = (w75)*d39; w101 = r; d101 = t; }
  { double r = (w70+w101); tm_lane t = d70 + d101; w102 = r; d102 = t; }
  { double r = (w89*w102); tm_lane t = (w102)*d89 + (w89)*d102; w103 = r; d103 = t; }
  { double r = (w100+w103); tm_lane t = d100 + d103; w100 = r; d100 = t; }
  { double r = fmax(w9,w100); tm_lane t = (w9 >= w100 ? tm_lane_zero : d100); w100 = r; d100 = t; }
  { double r = pow(w100,w48); tm_lane t = (w100 != 0.0 ? w48*r/w100 : w48*pow(w100,w48-1.0))*d100; w100 = r; d100 = t; }
  { double r = (w4*w100); tm_lane t = (w100)*d4 + (w4)*d100; w100 = r; d100 = t; }
  { double r = (w100*w99); tm_lane t = (w99)*d100 + (w100)*d99; w99 = r; d99 = t; }
  { double r = (w44+w99); tm_lane t = d44 + d99; w44 = r; d44 = t; }
  { double r = (w72*w39); tm_lane t = (w72)*d39; w72 = r; d72 = t; }
  { double r = (w63+w72); tm_lane t = d63 + d72; w63 = r; d63 = t; }
  { double r = (w31*w63); tm_lane t = (w63)*d31 + (w31)*d63; w99 = r; d99 = t; }
  { double r = (w8+w99); tm_lane t = d8 + d99; w99 = r; d99 = t; }
  { double r = (w101-w70); tm_lane t = d101 - d70; w101 = r; d101 = t; }
  { double r = (w89*w101); tm_lane t = (w101)*d89 + (w89)*d101; w103 = r; d103 = t; }
  { double r = (w99+w103); tm_lane t = d99 + d103; w99 = r; d99 = t; }
  { double r = fmax(w9,w99); tm_lane t = (w9 >= w99 ? tm_lane_zero : d99); w99 = r; d99 = t; }
  { double r = pow(w99,w48); tm_lane t = (w99 != 0.0 ? w48*r/w99 : w48*pow(w99,w48-1.0))*d99; w99 = r; d99 = t; }
  { double r = (w4*w99); tm_lane t = (w99)*d4 + (w4)*d99; w99 = r; d99 = t; }
  { double r = (w99*w63); tm_lane t = (w63)*d99 + (w99)*d63; w63 = r; d63 = t; }
  { double r = (w44+w63); tm_lane t = d44 + d63; w44 = r; d44 = t; }
  { double r = (w45*w7); tm_lane t = (w45)*d7; w45 = r; d45 = t; }
  { double r = (w69+w45); tm_lane t = d69 + d45; w69 = r; d69 = t; }
  { double r = (w31*w69); tm_lane t = (w69)*d31 + (w31)*d69; w63 = r; d63 = t; }
  { double r = (w8+w63); tm_lane t = d8 + d63; w63 = r; d63 = t; }
  { double r = (w24*w39); tm_lane t = (w24)*d39; w24 = r; d24 = t; }
  { double r = (w24+w33); tm_lane t = d24 + d33; w103 = r; d103 = t; }
  { double r = (w89*w103); tm_lane t = (w103)*d89 + (w89)*d103; w104 = r; d104 = t; }
  { double r = (w63+w104); tm_lane t = d63 + d104; w63 = r; d63 = t; }
  { double r = fmax(w9,w63); tm_lane t = (w9 >= w63 ? tm_lane_zero : d63); w63 = r; d63 = t; }
  { double r = pow(w63,w48); tm_lane t = (w63 != 0.0 ? w48*r/w63 : w48*pow(w63,w48-1.0))*d63; w63 = r; d63 = t; }
  { double r = (w4*w63); tm_lane t = (w63)*d4 + (w4)*d63; w63 = r; d63 = t; }
  { double r = (w63*w69); tm_lane t = (w69)*d63 + (w63)*d69; w69 = r; d69 = t; }
  { double r = (w44+w69); tm_lane t = d44 + d69; w44 = r; d44 = t; }
  { double r = (w64*w7); tm_lane t = (w64)*d7; w64 = r; d64 = t; }
  { double r = (w54+w64); tm_lane t = d54 + d64; w54 = r; d54 = t; }
  { double r = (w31*w54); tm_lane t = (w54)*d31 + (w31)*d54; w69 = r; d69 = t; }
  { double r = (w8+w69); tm_lane t = d8 + d69; w69 = r; d69 = t; }
  { double r = (w32*w39); tm_lane t = (w32)*d39; w32 = r; d32 = t; }
  { double r = (w32+w59); tm_lane t = d32 + d59; w104 = r; d104 = t; }
  { double r = (w89*w104); tm_lane t = (w104)*d89 + (w89)*d104; w105 = r; d105 = t; }
  { double r = (w69+w105); tm_lane t = d69 + d105; w69 = r; d69 = t; }
  { double r = fmax(w9,w69); tm_lane t = (w9 >= w69 ? tm_lane_zero : d69); w69 = r; d69 = t; }
  { double r = pow(w69,w48); tm_lane t = (w69 != 0.0 ? w48*r/w69 : w48*pow(w69,w48-1.0))*d69; w69 = r; d69 = t; }
  { double r = (w4*w69); tm_lane t = (w69)*d4 + (w4)*d69; w69 = r; d69 = t; }
  { double r = (w69*w54); tm_lane t = (w54)*d69 + (w69)*d54; w54 = r; d54 = t; }
  { double r = (w44+w54); tm_lane t = d44 + d54; w44 = r; d44 = t; }
  { double r = (w75*w7); tm_lane t = (w75)*d7; w75 = r; d75 = t; }
  { double r = (w98+w75); tm_lane t = d98 + d75; w98 = r; d98 = t; }
  { double r = (w31*w98); tm_lane t = (w98)*d31 + (w31)*d98; w54 = r; d54 = t; }
  { double r = (w8+w54); tm_lane t = d8 + d54; w54 = r; d54 = t; }
  { double r = (w58*w39); tm_lane t = (w58)*d39; w58 = r; d58 = t; }
  { double r = (w58+w70); tm_lane t = d58 + d70; w105 = r; d105 = t; }
  { double r = (w89*w105); tm_lane t = (w105)*d89 + (w89)*d105; w106 = r; d106 = t; }
  { double r = (w54+w106); tm_lane t = d54 + d106; w54 = r; d54 = t; }
  { double r = fmax(w9,w54); tm_lane t = (w9 >= w54 ? tm_lane_zero : d54); w54 = r; d54 = t; }
  { double r = pow(w54,w48); tm_lane t = (w54 != 0.0 ? w48*r/w54 : w48*pow(w54,w48-1.0))*d54; w54 = r; d54 = t; }
  { double r = (w4*w54); tm_lane t = (w54)*d4 + (w4)*d54; w54 = r; d54 = t; }
  { double r = (w54*w98); tm_lane t = (w98)*d54 + (w54)*d98; w98 = r; d98 = t; }
  { double r = (w44+w98); tm_lane t = d44 + d98; w44 = r; d44 = t; }
  { double r = (w45+w51); tm_lane t = d45 + d51; w45 = r; d45 = t; }
  { double r = (w31*w45); tm_lane t = (w45)*d31 + (w31)*d45; w51 = r; d51 = t; }
  { double r = (w8+w51); tm_lane t = d8 + d51; w51 = r; d51 = t; }
  { double r = (w24-w33); tm_lane t = d24 - d33; w24 = r; d24 = t; }
  { double r = (w89*w24); tm_lane t = (w24)*d89 + (w89)*d24; w33 = r; d33 = t; }
  { double r = (w51+w33); tm_lane t = d51 + d33; w51 = r; d51 = t; }
  { double r = fmax(w9,w51); tm_lane t = (w9 >= w51 ? tm_lane_zero : d51); w51 = r; d51 = t; }
  { double r = pow(w51,w48); tm_lane t = (w51 != 0.0 ? w48*r/w51 : w48*pow(w51,w48-1.0))*d51; w51 = r; d51 = t; }
  { double r = (w4*w51); tm_lane t = (w51)*d4 + (w4)*d51; w51 = r; d51 = t; }
  { double r = (w51*w45); tm_lane t = (w45)*d51 + (w51)*d45; w45 = r; d45 = t; }
  { double r = (w44+w45); tm_lane t = d44 + d45; w44 = r; d44 = t; }
  { double r = (w64+w61); tm_lane t = d64 + d61; w64 = r; d64 = t; }
  { double r = (w31*w64); tm_lane t = (w64)*d31 + (w31)*d64; w61 = r; d61 = t; }
  { double r = (w8+w61); tm_lane t = d8 + d61; w61 = r; d61 = t; }
  { double r = (w32-w59); tm_lane t = d32 - d59; w32 = r; d32 = t; }
  { double r = (w89*w32); tm_lane t = (w32)*d89 + (w89)*d32; w59 = r; d59 = t; }
  { double r = (w61+w59); tm_lane t = d61 + d59; w61 = r; d61 = t; }
  { double r = fmax(w9,w61); tm_lane t = (w9 >= w61 ? tm_lane_zero : d61); w61 = r; d61 = t; }
  { double r = pow(w61,w48); tm_lane t = (w61 != 0.0 ? w48*r/w61 : w48*pow(w61,w48-1.0))*d61; w61 = r; d61 = t; }
  { double r = (w4*w61); tm_lane t = (w61)*d4 + (w4)*d61; w61 = r; d61 = t; }
  { double r = (w61*w64); tm_lane t = (w64)*d61 + (w61)*d64; w64 = r; d64 = t; }
  { double r = (w44+w64); tm_lane t = d44 + d64; w44 = r; d44 = t; }
  { double r = (w75+w72); tm_lane t = d75 + d72; w75 = r; d75 = t; }
  { double r = (w31*w75); tm_lane t = (w75)*d31 + (w31)*d75; w72 = r; d72 = t; }
  { double r = (w8+w72); tm_lane t = d8 + d72; w72 = r; d72 = t; }
  { double r = (w58-w70); tm_lane t = d58 - d70; w58 = r; d58 = t; }
  { double r = (w89*w58); tm_lane t = (w58)*d89 + (w89)*d58; w70 = r; d70 = t; }
  { double r = (w72+w70); tm_lane t = d72 + d70; w72 = r; d72 = t; }
  { double r = fmax(w9,w72); tm_lane t = (w9 >= w72 ? tm_lane_zero : d72); w72 = r; d72 = t; }
  { double r = pow(w72,w48); tm_lane t = (w72 != 0.0 ? w48*r/w72 : w48*pow(w72,w48-1.0))*d72; w72 = r; d72 = t; }
  { double r = (w4*w72); tm_lane t = (w72)*d4 + (w4)*d72; w72 = r; d72 = t; }
  { double r = (w72*w75); tm_lane t = (w75)*d72 + (w72)*d75; w75 = r; d75 = t; }
  { double r = (w44+w75); tm_lane t = d44 + d75; w44 = r; d44 = t; }
  { double r = (w31*w7); tm_lane t = (w7)*d31 + (w31)*d7; w31 = r; d31 = t; }
  { double r = (w8+w31); tm_lane t = d8 + d31; w75 = r; d75 = t; }
  { double r = (w89*w39); tm_lane t = (w39)*d89 + (w89)*d39; w89 = r; d89 = t; }
  { double r = (w75-w89); tm_lane t = d75 - d89; w75 = r; d75 = t; }
  { double r = fmax(w9,w75); tm_lane t = (w9 >= w75 ? tm_lane_zero : d75); w75 = r; d75 = t; }
  { double r = pow(w75,w48); tm_lane t = (w75 != 0.0 ? w48*r/w75 : w48*pow(w75,w48-1.0))*d75; w75 = r; d75 = t; }
  { double r = (w4*w75); tm_lane t = (w75)*d4 + (w4)*d75; w70 = r; d70 = t; }
  { double r = (w70*w7); tm_lane t = (w7)*d70 + (w70)*d7; w70 = r; d70 = t; }
  { double r = (w44+w70); tm_lane t = d44 + d70; w44 = r; d44 = t; }
  { double r = (w74*w5); tm_lane t = (w74)*d5; w74 = r; d74 = t; }
  { double r = (w74*w13); tm_lane t = (w13)*d74 + (w74)*d13; w74 = r; d74 = t; }
  { double r = (w8+w89); tm_lane t = d8 + d89; w8 = r; d8 = t; }
  { double r = (w8-w31); tm_lane t = d8 - d31; w8 = r; d8 = t; }
  { double r = fmax(w9,w8); tm_lane t = (w9 >= w8 ? tm_lane_zero : d8); w8 = r; d8 = t; }
  { double r = pow(w8,w48); tm_lane t = (w8 != 0.0 ? w48*r/w8 : w48*pow(w8,w48-1.0))*d8; w8 = r; d8 = t; }
  { double r = (w74*w8); tm_lane t = (w8)*d74 + (w74)*d8; w48 = r; d48 = t; }
  { double r = (w48*w7); tm_lane t = (w7)*d48 + (w48)*d7; w48 = r; d48 = t; }
  { double r = (w44+w48); tm_lane t = d44 + d48; w44 = r; d44 = t; }
  { double r = (w35+w44); tm_lane t = d35 + d44; w48 = r; d48 = t; }
  w7 = x[2][0];
  d7 = dx[2][0];
  { double r = (w26*w26); tm_lane t = (2.*w26)*d26; w31 = r; d31 = t; }
  { double r = (w7*w31); tm_lane t = (w31)*d7 + (w7)*d31; w31 = r; d31 = t; }
  { double r = (w0-w12); tm_lane t = d0 - d12; w89 = r; d89 = t; }
  { double r = (w22-w16); tm_lane t = d22 - d16; w13 = r; d13 = t; }
  { double r = (w14*w13); tm_lane t = (w13)*d14 + (w14)*d13; w5 = r; d5 = t; }
  { double r = (w89+w5); tm_lane t = d89 + d5; w89 = r; d89 = t; }
  { double r = (w89-w20); tm_lane t = d89 - d20; w89 = r; d89 = t; }
  w70 = x[2][7];
  d70 = dx[2][7];
  w64 = x[2][8];
  d64 = dx[2][8];
  { double r = (w26*w29); tm_lane t = (w29)*d26; w59 = r; d59 = t; }
  { double r = (w64+w59); tm_lane t = d64 + d59; w64 = r; d64 = t; }
  { double r = sin(w64); tm_lane t = cos(w64)*d64; w59 = r; d59 = t; }
  { double r = (w70*w59); tm_lane t = (w59)*d70 + (w70)*d59; w59 = r; d59 = t; }
  { double r = (w89+w59); tm_lane t = d89 + d59; w89 = r; d89 = t; }
  { double r = (w31*w89); tm_lane t = (w89)*d31 + (w31)*d89; w89 = r; d89 = t; }
  { double r = (w48+w89); tm_lane t = d48 + d89; w48 = r; d48 = t; }
  w89 = x[0][9];
  d89 = dx[0][9];
  w59 = x[2][48];
  d59 = dx[2][48];
  { double r = (w89*w59); tm_lane t = (w59)*d89 + (w89)*d59; w45 = r; d45 = t; }
  w33 = x[2][50];
  d33 = dx[2][50];
  { double r = (w45*w33); tm_lane t = (w33)*d45 + (w45)*d33; w45 = r; d45 = t; }
  w98 = x[2][47];
  d98 = dx[2][47];
  { double r = (w45/w98); tm_lane t = (d45 - r*d98)/w98; w45 = r; d45 = t; }
  w106 = x[2][59];
  d106 = dx[2][59];
  { double r = (w45-w106); tm_lane t = d45 - d106; w107 = r; d107 = t; }
  w108 = x[2][55];
  d108 = dx[2][55];
  { double r = (w107-w108); tm_lane t = d107 - d108; w107 = r; d107 = t; }
  w109 = x[2][6];
  d109 = dx[2][6];
  { double r = (w15+w109); tm_lane t = d15 + d109; w110 = r; d110 = t; }
  { double r = (w110-w22); tm_lane t = d110 - d22; w110 = r; d110 = t; }
  { double r = (w21*w110); tm_lane t = (w110)*d21 + (w21)*d110; w111 = r; d111 = t; }
  { double r = (w0-w111); tm_lane t = d0 - d111; w111 = r; d111 = t; }
  w112 = x[2][49];
  d112 = dx[2][49];
  { double r = sin(w112); tm_lane t = cos(w112)*d112; w113 = r; d113 = t; }
  { double r = (w111*w113); tm_lane t = (w113)*d111 + (w111)*d113; w111 = r; d111 = t; }
  { double r = (w107+w111); tm_lane t = d107 + d111; w107 = r; d107 = t; }
  w114 = x[2][60];
  d114 = dx[2][60];
  w115 = x[2][61];
  d115 = dx[2][61];
  { double r = (w98*w26); tm_lane t = (w26)*d98 + (w98)*d26; w116 = r; d116 = t; }
  { double r = (w116*w29); tm_lane t = (w29)*d116; w117 = r; d117 = t; }
  { double r = (w115+w117); tm_lane t = d115 + d117; w115 = r; d115 = t; }
  { double r = sin(w115); tm_lane t = cos(w115)*d115; w115 = r; d115 = t; }
  { double r = (w114*w115); tm_lane t = (w115)*d114 + (w114)*d115; w114 = r; d114 = t; }
  { double r = (w107-w114); tm_lane t = d107 - d114; w107 = r; d107 = t; }
  { double r = (w42*w110); tm_lane t = (w110)*d42 + (w42)*d110; w114 = r; d114 = t; }
  { double r = (w37+w114); tm_lane t = d37 + d114; w114 = r; d114 = t; }
  { double r = cos(w112); tm_lane t = (-sin(w112))*d112; w112 = r; d112 = t; }
  { double r = (w114*w112); tm_lane t = (w112)*d114 + (w114)*d112; w114 = r; d114 = t; }
  { double r = (w107-w114); tm_lane t = d107 - d114; w107 = r; d107 = t; }
  { double r = fmax(w9,w107); tm_lane t = (w9 >= w107 ? tm_lane_zero : d107); w107 = r; d107 = t; }
  w115 = (w9<w107);
  w118 = x[2][54];
  d118 = dx[2][54];
  w119 = x[0][19];
  d119 = dx[0][19];
  { double r = (w119*w59); tm_lane t = (w59)*d119 + (w119)*d59; w120 = r; d120 = t; }
  { double r = (w120*w33); tm_lane t = (w33)*d120 + (w120)*d33; w120 = r; d120 = t; }
  { double r = (w120/w98); tm_lane t = (d120 - r*d98)/w98; w120 = r; d120 = t; }
  { double r = (w55*w110); tm_lane t = (w110)*d55 + (w55)*d110; w121 = r; d121 = t; }
  { double r = (w1-w121); tm_lane t = d1 - d121; w121 = r; d121 = t; }
  { double r = (w121*w113); tm_lane t = (w113)*d121 + (w121)*d113; w121 = r; d121 = t; }
  { double r = (w120+w121); tm_lane t = d120 + d121; w122 = r; d122 = t; }
  w123 = x[0][11];
  d123 = dx[0][11];
  w124 = x[0][12];
  d124 = dx[0][12];
  { double r = (w124*w110); tm_lane t = (w110)*d124 + (w124)*d110; w110 = r; d110 = t; }
  { double r = (w123+w110); tm_lane t = d123 + d110; w110 = r; d110 = t; }
  { double r = (w110*w112); tm_lane t = (w112)*d110 + (w110)*d112; w110 = r; d110 = t; }
  { double r = (w122-w110); tm_lane t = d122 - d110; w122 = r; d122 = t; }
  { double r = (w118*w122); tm_lane t = (w122)*d118 + (w118)*d122; w122 = r; d122 = t; }
  { double r = (-w122); tm_lane t = -d122; w125 = r; d125 = t; }
  { double r = (w115?w125:0); tm_lane t = (w115 ? d125 : tm_lane_zero); w125 = r; d125 = t; }
  w126 = x[2][65];
  { double r = fabs(w116); tm_lane t = tm_sign(w116)*d116; w116 = r; d116 = t; }
  { double r = (w126*w116); tm_lane t = (w126)*d116; w127 = r; d127 = t; }
  w128 = 3.141592653589793;
  { double r = (w127/w128); tm_lane t = d127/w128; w127 = r; d127 = t; }
  w127 = (w9<w127);
  w129 = x[2][51];
  d129 = dx[2][51];
  w130 = x[2][52];
  d130 = dx[2][52];
  { double r = (w130-w129); tm_lane t = d130 - d129; w131 = r; d131 = t; }
  w132 = (w29==w9);
  w133 = -1.0;
  w134 = x[2][53];
  d134 = dx[2][53];
  w135 = x[2][57];
  d135 = dx[2][57];
  { double r = (w134-w135); tm_lane t = d134 - d135; w136 = r; d136 = t; }
  { double r = (w10*w98); tm_lane t = (w10)*d98; w137 = r; d137 = t; }
  { double r = (w137*w26); tm_lane t = (w26)*d137 + (w137)*d26; w137 = r; d137 = t; }
  { double r = (w137*w29); tm_lane t = (w29)*d137; w137 = r; d137 = t; }
  { double r = (w137/w128); tm_lane t = d137/w128; w137 = r; d137 = t; }
  { double r = (w136+w137); tm_lane t = d136 + d137; w136 = r; d136 = t; }
  { double r = (w25*w98); tm_lane t = (w25)*d98; w138 = r; d138 = t; }
  { double r = (w138*w26); tm_lane t = (w26)*d138 + (w138)*d26; w138 = r; d138 = t; }
  { double r = (w138*w29); tm_lane t = (w29)*d138; w138 = r; d138 = t; }
  { double r = (w138/w128); tm_lane t = d138/w128; w138 = r; d138 = t; }
  { double r = (w135+w138); tm_lane t = d135 + d138; w139 = r; d139 = t; }
  w139 = floor(w139);
  { double r = (w136+w139); tm_lane t = d136; w136 = r; d136 = t; }
  w140 = 1e-200;
  w126 = (w25*w126);
  { double r = (w126*w116); tm_lane t = (w126)*d116; w126 = r; d126 = t; }
  { double r = (w126/w128); tm_lane t = d126/w128; w126 = r; d126 = t; }
  { double r = fmax(w140,w126); tm_lane t = (w140 >= w126 ? tm_lane_zero : d126); w140 = r; d140 = t; }
  { double r = fmin(w30,w140); tm_lane t = (w30 <= w140 ? tm_lane_zero : d140); w140 = r; d140 = t; }
  { double r = (w136/w140); tm_lane t = (d136 - r*d140)/w140; w136 = r; d136 = t; }
  { double r = fmax(w133,w136); tm_lane t = (w133 >= w136 ? tm_lane_zero : d136); w136 = r; d136 = t; }
  { double r = fmin(w30,w136); tm_lane t = (w30 <= w136 ? tm_lane_zero : d136); w136 = r; d136 = t; }
  { double r = (2.*w136); tm_lane t = 2.*d136; w126 = r; d126 = t; }
  { double r = fabs(w136); tm_lane t = tm_sign(w136)*d136; w116 = r; d116 = t; }
  { double r = (w116*w136); tm_lane t = (w136)*d116 + (w116)*d136; w141 = r; d141 = t; }
  { double r = (w126-w141); tm_lane t = d126 - d141; w126 = r; d126 = t; }
  { double r = fmax(w9,w126); tm_lane t = (w9 >= w126 ? tm_lane_zero : d126); w126 = r; d126 = t; }
  { double r = (w137-w135); tm_lane t = d137 - d135; w141 = r; d141 = t; }
  { double r = (w141+w139); tm_lane t = d141; w141 = r; d141 = t; }
  { double r = (w141/w140); tm_lane t = (d141 - r*d140)/w140; w141 = r; d141 = t; }
  { double r = fmax(w133,w141); tm_lane t = (w133 >= w141 ? tm_lane_zero : d141); w141 = r; d141 = t; }
  { double r = fmin(w30,w141); tm_lane t = (w30 <= w141 ? tm_lane_zero : d141); w141 = r; d141 = t; }
  { double r = (2.*w141); tm_lane t = 2.*d141; w142 = r; d142 = t; }
  { double r = fabs(w141); tm_lane t = tm_sign(w141)*d141; w143 = r; d143 = t; }
  { double r = (w143*w141); tm_lane t = (w141)*d143 + (w143)*d141; w144 = r; d144 = t; }
  { double r = (w142-w144); tm_lane t = d142 - d144; w142 = r; d142 = t; }
  { double r = fmax(w9,w142); tm_lane t = (w9 >= w142 ? tm_lane_zero : d142); w142 = r; d142 = t; }
  { double r = (w30-w135); tm_lane t = -d135; w144 = r; d144 = t; }
  { double r = (w144+w137); tm_lane t = d144 + d137; w144 = r; d144 = t; }
  { double r = (w144+w139); tm_lane t = d144; w144 = r; d144 = t; }
  { double r = (w144/w140); tm_lane t = (d144 - r*d140)/w140; w144 = r; d144 = t; }
  { double r = fmax(w133,w144); tm_lane t = (w133 >= w144 ? tm_lane_zero : d144); w144 = r; d144 = t; }
  { double r = fmin(w30,w144); tm_lane t = (w30 <= w144 ? tm_lane_zero : d144); w144 = r; d144 = t; }
  { double r = (2.*w144); tm_lane t = 2.*d144; w145 = r; d145 = t; }
  { double r = fabs(w144); tm_lane t = tm_sign(w144)*d144; w146 = r; d146 = t; }
  { double r = (w146*w144); tm_lane t = (w144)*d146 + (w146)*d144; w147 = r; d147 = t; }
  { double r = (w145-w147); tm_lane t = d145 - d147; w145 = r; d145 = t; }
  { double r = fmax(w9,w145); tm_lane t = (w9 >= w145 ? tm_lane_zero : d145); w145 = r; d145 = t; }
  { double r = (w142+w145); tm_lane t = d142 + d145; w142 = r; d142 = t; }
  { double r = (w133-w135); tm_lane t = -d135; w145 = r; d145 = t; }
  { double r = (w145+w137); tm_lane t = d145 + d137; w145 = r; d145 = t; }
  { double r = (w145+w139); tm_lane t = d145; w145 = r; d145 = t; }
  { double r = (w145/w140); tm_lane t = (d145 - r*d140)/w140; w145 = r; d145 = t; }
  { double r = fmax(w133,w145); tm_lane t = (w133 >= w145 ? tm_lane_zero : d145); w145 = r; d145 = t; }
  { double r = fmin(w30,w145); tm_lane t = (w30 <= w145 ? tm_lane_zero : d145); w145 = r; d145 = t; }
  { double r = (2.*w145); tm_lane t = 2.*d145; w147 = r; d147 = t; }
  { double r = fabs(w145); tm_lane t = tm_sign(w145)*d145; w148 = r; d148 = t; }
  { double r = (w148*w145); tm_lane t = (w145)*d148 + (w148)*d145; w149 = r; d149 = t; }
  { double r = (w147-w149); tm_lane t = d147 - d149; w147 = r; d147 = t; }
  { double r = fmax(w9,w147); tm_lane t = (w9 >= w147 ? tm_lane_zero : d147); w147 = r; d147 = t; }
  { double r = (w142+w147); tm_lane t = d142 + d147; w142 = r; d142 = t; }
  { double r = (w126-w142); tm_lane t = d126 - d142; w126 = r; d126 = t; }
  { double r = (w133+w134); tm_lane t = d134; w142 = r; d142 = t; }
  { double r = (w142-w135); tm_lane t = d142 - d135; w142 = r; d142 = t; }
  { double r = (w142+w137); tm_lane t = d142 + d137; w142 = r; d142 = t; }
  { double r = (w142+w139); tm_lane t = d142; w142 = r; d142 = t; }
  { double r = (w142/w140); tm_lane t = (d142 - r*d140)/w140; w142 = r; d142 = t; }
  { double r = fmax(w133,w142); tm_lane t = (w133 >= w142 ? tm_lane_zero : d142); w142 = r; d142 = t; }
  { double r = fmin(w30,w142); tm_lane t = (w30 <= w142 ? tm_lane_zero : d142); w142 = r; d142 = t; }
  { double r = (2.*w142); tm_lane t = 2.*d142; w147 = r; d147 = t; }
  { double r = fabs(w142); tm_lane t = tm_sign(w142)*d142; w149 = r; d149 = t; }
  { double r = (w149*w142); tm_lane t = (w142)*d149 + (w149)*d142; w150 = r; d150 = t; }
  { double r = (w147-w150); tm_lane t = d147 - d150; w147 = r; d147 = t; }
  { double r = fmax(w9,w147); tm_lane t = (w9 >= w147 ? tm_lane_zero : d147); w147 = r; d147 = t; }
  { double r = (w126+w147); tm_lane t = d126 + d147; w126 = r; d126 = t; }
  w147 = -2.0;
  { double r = (w147+w134); tm_lane t = d134; w147 = r; d147 = t; }
  { double r = (w147-w135); tm_lane t = d147 - d135; w147 = r; d147 = t; }
  { double r = (w147+w137); tm_lane t = d147 + d137; w147 = r; d147 = t; }
  { double r = (w147+w139); tm_lane t = d147; w147 = r; d147 = t; }
  { double r = (w147/w140); tm_lane t = (d147 - r*d140)/w140; w147 = r; d147 = t; }
  { double r = fmax(w133,w147); tm_lane t = (w133 >= w147 ? tm_lane_zero : d147); w133 = r; d133 = t; }
  { double r = fmin(w30,w133); tm_lane t = (w30 <= w133 ? tm_lane_zero : d133); w133 = r; d133 = t; }
  { double r = (2.*w133); tm_lane t = 2.*d133; w147 = r; d147 = t; }
  { double r = fabs(w133); tm_lane t = tm_sign(w133)*d133; w140 = r; d140 = t; }
  { double r = (w140*w133); tm_lane t = (w133)*d140 + (w140)*d133; w137 = r; d137 = t; }
  { double r = (w147-w137); tm_lane t = d147 - d137; w147 = r; d147 = t; }
  { double r = fmax(w9,w147); tm_lane t = (w9 >= w147 ? tm_lane_zero : d147); w147 = r; d147 = t; }
  { double r = (w126+w147); tm_lane t = d126 + d147; w126 = r; d126 = t; }
  { double r = (w132?w126:0); tm_lane t = (w132 ? d126 : tm_lane_zero); w126 = r; d126 = t; }
  w132 = (!w132);
  { double r = (w25*w143); tm_lane t = (w25)*d143; w143 = r; d143 = t; }
  { double r = (w143*w141); tm_lane t = (w141)*d143 + (w143)*d141; w143 = r; d143 = t; }
  { double r = (w141+w144); tm_lane t = d141 + d144; w141 = r; d141 = t; }
  { double r = (w141+w145); tm_lane t = d141 + d145; w141 = r; d141 = t; }
  { double r = (w143-w141); tm_lane t = d143 - d141; w143 = r; d143 = t; }
  { double r = (w25*w146); tm_lane t = (w25)*d146; w146 = r; d146 = t; }
  { double r = (w146*w144); tm_lane t = (w144)*d146 + (w146)*d144; w146 = r; d146 = t; }
  { double r = (w143+w146); tm_lane t = d143 + d146; w143 = r; d143 = t; }
  { double r = (w25*w148); tm_lane t = (w25)*d148; w148 = r; d148 = t; }
  { double r = (w148*w145); tm_lane t = (w145)*d148 + (w148)*d145; w148 = r; d148 = t; }
  { double r = (w143+w148); tm_lane t = d143 + d148; w143 = r; d143 = t; }
  { double r = (w10*w116); tm_lane t = (w10)*d116; w116 = r; d116 = t; }
  { double r = (w116*w136); tm_lane t = (w136)*d116 + (w116)*d136; w116 = r; d116 = t; }
  { double r = (w143+w116); tm_lane t = d143 + d116; w143 = r; d143 = t; }
  { double r = (w10*w149); tm_lane t = (w10)*d149; w149 = r; d149 = t; }
  { double r = (w149*w142); tm_lane t = (w142)*d149 + (w149)*d142; w149 = r; d149 = t; }
  { double r = (w143+w149); tm_lane t = d143 + d149; w143 = r; d143 = t; }
  { double r = (w10*w140); tm_lane t = (w10)*d140; w10 = r; d10 = t; }
  { double r = (w10*w133); tm_lane t = (w133)*d10 + (w10)*d133; w10 = r; d10 = t; }
  { double r = (w143+w10); tm_lane t = d143 + d10; w143 = r; d143 = t; }
  { double r = (w143+w136); tm_lane t = d143 + d136; w143 = r; d143 = t; }
  { double r = (w143+w142); tm_lane t = d143 + d142; w143 = r; d143 = t; }
  { double r = (w143+w133); tm_lane t = d143 + d133; w143 = r; d143 = t; }
  { double r = (w132?w143:0); tm_lane t = (w132 ? d143 : tm_lane_zero); w132 = r; d132 = t; }
  { double r = (w126+w132); tm_lane t = d126 + d132; w126 = r; d126 = t; }
  { double r = (w131*w126); tm_lane t = (w126)*d131 + (w131)*d126; w131 = r; d131 = t; }
  { double r = (w129+w131); tm_lane t = d129 + d131; w131 = r; d131 = t; }
  { double r = (w127?w131:0); tm_lane t = (w127 ? d131 : tm_lane_zero); w131 = r; d131 = t; }
  w127 = (!w127);
  { double r = (w30+w135); tm_lane t = d135; w135 = r; d135 = t; }
  { double r = (w135-w139); tm_lane t = d135; w135 = r; d135 = t; }
  { double r = (w135+w138); tm_lane t = d135 + d138; w135 = r; d135 = t; }
  w135 = (w135<w134);
  { double r = (w135?w130:0); tm_lane t = (w135 ? d130 : tm_lane_zero); w130 = r; d130 = t; }
  w135 = (!w135);
  { double r = (w135?w129:0); tm_lane t = (w135 ? d129 : tm_lane_zero); w135 = r; d135 = t; }
  { double r = (w130+w135); tm_lane t = d130 + d135; w130 = r; d130 = t; }
  { double r = (w127?w130:0); tm_lane t = (w127 ? d130 : tm_lane_zero); w127 = r; d127 = t; }
  { double r = (w131+w127); tm_lane t = d131 + d127; w131 = r; d131 = t; }
  { double r = (w107*w131); tm_lane t = (w131)*d107 + (w107)*d131; w107 = r; d107 = t; }
  { double r = (w125-w107); tm_lane t = d125 - d107; w125 = r; d125 = t; }
  { double r = (w125*w113); tm_lane t = (w113)*d125 + (w125)*d113; w127 = r; d127 = t; }
  { double r = (w106+w108); tm_lane t = d106 + d108; w106 = r; d106 = t; }
  { double r = (w106+w45); tm_lane t = d106 + d45; w106 = r; d106 = t; }
  { double r = (w111-w106); tm_lane t = d111 - d106; w111 = r; d111 = t; }
  { double r = (w111+w114); tm_lane t = d111 + d114; w111 = r; d111 = t; }
  w114 = x[2][62];
  d114 = dx[2][62];
  w106 = x[2][63];
  d106 = dx[2][63];
  { double r = (w106+w117); tm_lane t = d106 + d117; w106 = r; d106 = t; }
  { double r = sin(w106); tm_lane t = cos(w106)*d106; w106 = r; d106 = t; }
  { double r = (w114*w106); tm_lane t = (w106)*d114 + (w114)*d106; w114 = r; d114 = t; }
  { double r = (w111-w114); tm_lane t = d111 - d114; w111 = r; d111 = t; }
  { double r = fmax(w9,w111); tm_lane t = (w9 >= w111 ? tm_lane_zero : d111); w111 = r; d111 = t; }
  w114 = (w9<w111);
  { double r = (w121-w120); tm_lane t = d121 - d120; w121 = r; d121 = t; }
  { double r = (w121+w110); tm_lane t = d121 + d110; w121 = r; d121 = t; }
  { double r = (w118*w121); tm_lane t = (w121)*d118 + (w118)*d121; w118 = r; d118 = t; }
  { double r = (w114?w118:0); tm_lane t = (w114 ? d118 : tm_lane_zero); w121 = r; d121 = t; }
  { double r = (w111*w131); tm_lane t = (w131)*d111 + (w111)*d131; w111 = r; d111 = t; }
  { double r = (w121+w111); tm_lane t = d121 + d111; w121 = r; d121 = t; }
  { double r = (w121*w113); tm_lane t = (w113)*d121 + (w121)*d113; w113 = r; d113 = t; }
  { double r = (w127-w113); tm_lane t = d127 - d113; w127 = r; d127 = t; }
  { double r = (w48+w127); tm_lane t = d48 + d127; w48 = r; d48 = t; }
  { double r = (w0-w12); tm_lane t = d0 - d12; w0 = r; d0 = t; }
  { double r = (w0+w5); tm_lane t = d0 + d5; w0 = r; d0 = t; }
  { double r = sin(w64); tm_lane t = cos(w64)*d64; w5 = r; d5 = t; }
  { double r = (w70*w5); tm_lane t = (w5)*d70 + (w70)*d5; w5 = r; d5 = t; }
  { double r = (w0+w5); tm_lane t = d0 + d5; w0 = r; d0 = t; }
  { double r = (w0-w20); tm_lane t = d0 - d20; w0 = r; d0 = t; }
  w20 = x[2][15];
  d20 = dx[2][15];
  { double r = (w0*w20); tm_lane t = (w20)*d0 + (w0)*d20; w5 = r; d5 = t; }
  w113 = x[2][9];
  d113 = dx[2][9];
  { double r = (w113*w113); tm_lane t = (2.*w113)*d113; w131 = r; d131 = t; }
  { double r = (w0*w0); tm_lane t = (2.*w0)*d0; w110 = r; d110 = t; }
  { double r = (w37-w38); tm_lane t = d37 - d38; w120 = r; d120 = t; }
  { double r = (w120+w41); tm_lane t = d120 + d41; w120 = r; d120 = t; }
  { double r = cos(w64); tm_lane t = (-sin(w64))*d64; w106 = r; d106 = t; }
  { double r = (w70*w106); tm_lane t = (w106)*d70 + (w70)*d106; w106 = r; d106 = t; }
  { double r = (w120+w106); tm_lane t = d120 + d106; w120 = r; d120 = t; }
  { double r = (w43*w13); tm_lane t = (w13)*d43 + (w43)*d13; w13 = r; d13 = t; }
  { double r = (w120-w13); tm_lane t = d120 - d13; w120 = r; d120 = t; }
  { double r = (w120*w120); tm_lane t = (2.*w120)*d120; w106 = r; d106 = t; }
  { double r = (w110+w106); tm_lane t = d110 + d106; w110 = r; d110 = t; }
  { double r = fmax(w131,w110); tm_lane t = (w131 >= w110 ? d131 : d110); w131 = r; d131 = t; }
  { double r = sqrt(w131); tm_lane t = d131/(2.*r); w131 = r; d131 = t; }
  { double r = (w131-w113); tm_lane t = d131 - d113; w110 = r; d110 = t; }
  { double r = fmax(w9,w110); tm_lane t = (w9 >= w110 ? tm_lane_zero : d110); w9 = r; d9 = t; }
  { double r = (w5*w9); tm_lane t = (w9)*d5 + (w5)*d9; w110 = r; d110 = t; }
  { double r = (w110/w131); tm_lane t = (d110 - r*d131)/w131; w110 = r; d110 = t; }
  { double r = (w120*w20); tm_lane t = (w20)*d120 + (w120)*d20; w20 = r; d20 = t; }
  w106 = x[2][16];
  d106 = dx[2][16];
  { double r = (w20*w106); tm_lane t = (w106)*d20 + (w20)*d106; w117 = r; d117 = t; }
  { double r = (w117*w9); tm_lane t = (w9)*d117 + (w117)*d9; w117 = r; d117 = t; }
  w45 = tm_sign(w26);
  { double r = (w117*w45); tm_lane t = (w45)*d117; w117 = r; d117 = t; }
  { double r = (w117/w131); tm_lane t = (d117 - r*d131)/w131; w117 = r; d117 = t; }
  { double r = (w110+w117); tm_lane t = d110 + d117; w110 = r; d110 = t; }
  { double r = (w48-w110); tm_lane t = d48 - d110; w48 = r; d48 = t; }
  w117 = x[2][10];
  d117 = dx[2][10];
  { double r = (w128*w117); tm_lane t = (w128)*d117; w128 = r; d128 = t; }
  w117 = x[2][11];
  d117 = dx[2][11];
  { double r = (w128*w117); tm_lane t = (w117)*d128 + (w128)*d117; w128 = r; d128 = t; }
  w117 = x[2][12];
  d117 = dx[2][12];
  { double r = (w117*w117); tm_lane t = (2.*w117)*d117; w117 = r; d117 = t; }
  { double r = (w128*w117); tm_lane t = (w117)*d128 + (w128)*d117; w128 = r; d128 = t; }
  w117 = x[2][14];
  d117 = dx[2][14];
  { double r = (w128/w117); tm_lane t = (d128 - r*d117)/w117; w128 = r; d128 = t; }
  w108 = 4.0;
  { double r = (w128/w108); tm_lane t = d128/w108; w130 = r; d130 = t; }
  { double r = (w117/w113); tm_lane t = (d117 - r*d113)/w113; w117 = r; d117 = t; }
  { double r = (w117*w117); tm_lane t = (2.*w117)*d117; w117 = r; d117 = t; }
  w135 = 0.9025;
  { double r = (w0*w0); tm_lane t = (2.*w0)*d0; w129 = r; d129 = t; }
  { double r = (w120*w120); tm_lane t = (2.*w120)*d120; w134 = r; d134 = t; }
  { double r = (w129+w134); tm_lane t = d129 + d134; w129 = r; d129 = t; }
  { double r = (w113*w113); tm_lane t = (2.*w113)*d113; w134 = r; d134 = t; }
  { double r = (w129/w134); tm_lane t = (d129 - r*d134)/w134; w129 = r; d129 = t; }
  { double r = (w135*w129); tm_lane t = (w135)*d129; w134 = r; d134 = t; }
  { double r = fmax(w135,w129); tm_lane t = (w135 >= w129 ? tm_lane_zero : d129); w135 = r; d135 = t; }
  { double r = (w134/w135); tm_lane t = (d134 - r*d135)/w135; w134 = r; d134 = t; }
  { double r = (w30-w134); tm_lane t = -d134; w129 = r; d129 = t; }
  { double r = (w117/w129); tm_lane t = (d117 - r*d129)/w129; w117 = r; d117 = t; }
  { double r = sqrt(w129); tm_lane t = d129/(2.*r); w129 = r; d129 = t; }
  { double r = (w30+w129); tm_lane t = d129; w129 = r; d129 = t; }
  { double r = (w117/w129); tm_lane t = (d117 - r*d129)/w129; w138 = r; d138 = t; }
  { double r = (1./w129); tm_lane t = (-r*r)*d129; w139 = r; d139 = t; }
  { double r = (w139*w139); tm_lane t = (2.*w139)*d139; w139 = r; d139 = t; }
  { double r = (w134*w139); tm_lane t = (w139)*d134 + (w134)*d139; w134 = r; d134 = t; }
  { double r = (w134*w134); tm_lane t = (2.*w134)*d134; w126 = r; d126 = t; }
  { double r = (w134+w126); tm_lane t = d134 + d126; w132 = r; d132 = t; }
  { double r = (w126*w134); tm_lane t = (w134)*d126 + (w126)*d134; w126 = r; d126 = t; }
  { double r = (w132+w126); tm_lane t = d132 + d126; w132 = r; d132 = t; }
  { double r = (w126*w134); tm_lane t = (w134)*d126 + (w126)*d134; w126 = r; d126 = t; }
  { double r = (w132+w126); tm_lane t = d132 + d126; w132 = r; d132 = t; }
  { double r = (w126*w134); tm_lane t = (w134)*d126 + (w126)*d134; w126 = r; d126 = t; }
  { double r = (w132+w126); tm_lane t = d132 + d126; w132 = r; d132 = t; }
  { double r = (w126*w134); tm_lane t = (w134)*d126 + (w126)*d134; w126 = r; d126 = t; }
  { double r = (w132+w126); tm_lane t = d132 + d126; w143 = r; d143 = t; }
  { double r = (w126*w134); tm_lane t = (w134)*d126 + (w126)*d134; w126 = r; d126 = t; }
  { double r = (w143+w126); tm_lane t = d143 + d126; w143 = r; d143 = t; }
  { double r = (w126*w134); tm_lane t = (w134)*d126 + (w126)*d134; w126 = r; d126 = t; }
  { double r = (w143+w126); tm_lane t = d143 + d126; w133 = r; d133 = t; }
  { double r = (w126*w134); tm_lane t = (w134)*d126 + (w126)*d134; w126 = r; d126 = t; }
  { double r = (w133+w126); tm_lane t = d133 + d126; w133 = r; d133 = t; }
  { double r = (w108*w133); tm_lane t = (w108)*d133; w133 = r; d133 = t; }
  { double r = (w108+w133); tm_lane t = d133; w133 = r; d133 = t; }
  { double r = (w138*w133); tm_lane t = (w133)*d138 + (w138)*d133; w138 = r; d138 = t; }
  { double r = (w130*w138); tm_lane t = (w138)*d130 + (w130)*d138; w130 = r; d130 = t; }
  w138 = 0.95;
  { double r = sqrt(w135); tm_lane t = d135/(2.*r); w135 = r; d135 = t; }
  { double r = (w138/w135); tm_lane t = (-r/w135)*d135; w138 = r; d138 = t; }
  { double r = (w138*w0); tm_lane t = (w0)*d138 + (w138)*d0; w0 = r; d0 = t; }
  { double r = (w0/w113); tm_lane t = (d0 - r*d113)/w113; w0 = r; d0 = t; }
  { double r = (w130*w0); tm_lane t = (w0)*d130 + (w130)*d0; w135 = r; d135 = t; }
  w133 = 8.0;
  { double r = (w128/w133); tm_lane t = d128/w133; w128 = r; d128 = t; }
  { double r = (w139/w129); tm_lane t = (d139 - r*d129)/w129; w126 = r; d126 = t; }
  { double r = (w117*w126); tm_lane t = (w126)*d117 + (w117)*d126; w126 = r; d126 = t; }
  { double r = (w108*w143); tm_lane t = (w108)*d143; w143 = r; d143 = t; }
  { double r = (w133+w143); tm_lane t = d143; w133 = r; d133 = t; }
  { double r = (w126*w133); tm_lane t = (w133)*d126 + (w126)*d133; w126 = r; d126 = t; }
  { double r = (w128*w126); tm_lane t = (w126)*d128 + (w128)*d126; w126 = r; d126 = t; }
  w133 = x[2][13];
  d133 = dx[2][13];
  { double r = (2.*w133); tm_lane t = 2.*d133; w133 = r; d133 = t; }
  { double r = cos(w133); tm_lane t = (-sin(w133))*d133; w143 = r; d143 = t; }
  { double r = (w126*w143); tm_lane t = (w143)*d126 + (w126)*d143; w134 = r; d134 = t; }
  { double r = (2.*w26); tm_lane t = 2.*d26; w142 = r; d142 = t; }
  { double r = (w142*w29); tm_lane t = (w29)*d142; w142 = r; d142 = t; }
  { double r = (2.*w142); tm_lane t = 2.*d142; w142 = r; d142 = t; }
  { double r = sin(w142); tm_lane t = cos(w142)*d142; w29 = r; d29 = t; }
  { double r = (w138*w120); tm_lane t = (w120)*d138 + (w138)*d120; w120 = r; d120 = t; }
  { double r = (w120/w113); tm_lane t = (d120 - r*d113)/w113; w120 = r; d120 = t; }
  { double r = (w120*w120); tm_lane t = (2.*w120)*d120; w113 = r; d113 = t; }
  { double r = (w0*w0); tm_lane t = (2.*w0)*d0; w136 = r; d136 = t; }
  { double r = (w113-w136); tm_lane t = d113 - d136; w113 = r; d113 = t; }
  { double r = (w113*w120); tm_lane t = (w120)*d113 + (w113)*d120; w136 = r; d136 = t; }
  { double r = (w120*w0); tm_lane t = (w0)*d120 + (w120)*d0; w10 = r; d10 = t; }
  { double r = (2.*w10); tm_lane t = 2.*d10; w10 = r; d10 = t; }
  { double r = (w10*w0); tm_lane t = (w0)*d10 + (w10)*d0; w140 = r; d140 = t; }
  { double r = (w136-w140); tm_lane t = d136 - d140; w136 = r; d136 = t; }
  { double r = (w29*w136); tm_lane t = (w136)*d29 + (w29)*d136; w140 = r; d140 = t; }
  { double r = cos(w142); tm_lane t = (-sin(w142))*d142; w142 = r; d142 = t; }
  { double r = (w113*w0); tm_lane t = (w0)*d113 + (w113)*d0; w113 = r; d113 = t; }
  { double r = (w10*w120); tm_lane t = (w120)*d10 + (w10)*d120; w10 = r; d10 = t; }
  { double r = (w113+w10); tm_lane t = d113 + d10; w113 = r; d113 = t; }
  { double r = (w142*w113); tm_lane t = (w113)*d142 + (w142)*d113; w10 = r; d10 = t; }
  { double r = (w140-w10); tm_lane t = d140 - d10; w140 = r; d140 = t; }
  { double r = (w134*w140); tm_lane t = (w140)*d134 + (w134)*d140; w10 = r; d10 = t; }
  { double r = (w135+w10); tm_lane t = d135 + d10; w135 = r; d135 = t; }
  { double r = sin(w133); tm_lane t = cos(w133)*d133; w133 = r; d133 = t; }
  { double r = (w126*w133); tm_lane t = (w133)*d126 + (w126)*d133; w126 = r; d126 = t; }
  { double r = (w142*w136); tm_lane t = (w136)*d142 + (w142)*d136; w10 = r; d10 = t; }
  { double r = (w29*w113); tm_lane t = (w113)*d29 + (w29)*d113; w149 = r; d149 = t; }
  { double r = (w10+w149); tm_lane t = d10 + d149; w10 = r; d10 = t; }
  { double r = (w126*w10); tm_lane t = (w10)*d126 + (w126)*d10; w149 = r; d149 = t; }
  { double r = (w135-w149); tm_lane t = d135 - d149; w135 = r; d135 = t; }
  { double r = (w139*w139); tm_lane t = (2.*w139)*d139; w139 = r; d139 = t; }
  { double r = (w139/w129); tm_lane t = (d139 - r*d129)/w129; w139 = r; d139 = t; }
  { double r = (w117*w139); tm_lane t = (w139)*d117 + (w117)*d139; w117 = r; d117 = t; }
  w139 = 12.0;
  { double r = (w108*w132); tm_lane t = (w108)*d132; w108 = r; d108 = t; }
  { double r = (w139+w108); tm_lane t = d108; w139 = r; d139 = t; }
  { double r = (w117*w139); tm_lane t = (w139)*d117 + (w117)*d139; w117 = r; d117 = t; }
  { double r = (w128*w117); tm_lane t = (w117)*d128 + (w128)*d117; w128 = r; d128 = t; }
  { double r = (w128*w143); tm_lane t = (w143)*d128 + (w128)*d143; w143 = r; d143 = t; }
  { double r = (w136*w120); tm_lane t = (w120)*d136 + (w136)*d120; w117 = r; d117 = t; }
  { double r = (w113*w0); tm_lane t = (w0)*d113 + (w113)*d0; w139 = r; d139 = t; }
  { double r = (w117-w139); tm_lane t = d117 - d139; w117 = r; d117 = t; }
  { double r = (w117*w120); tm_lane t = (w120)*d117 + (w117)*d120; w139 = r; d139 = t; }
  { double r = (w136*w0); tm_lane t = (w0)*d136 + (w136)*d0; w136 = r; d136 = t; }
  { double r = (w113*w120); tm_lane t = (w120)*d113 + (w113)*d120; w113 = r; d113 = t; }
  { double r = (w136+w113); tm_lane t = d136 + d113; w136 = r; d136 = t; }
  { double r = (w136*w0); tm_lane t = (w0)*d136 + (w136)*d0; w113 = r; d113 = t; }
  { double r = (w139-w113); tm_lane t = d139 - d113; w139 = r; d139 = t; }
  { double r = (w29*w139); tm_lane t = (w139)*d29 + (w29)*d139; w113 = r; d113 = t; }
  { double r = (w117*w0); tm_lane t = (w0)*d117 + (w117)*d0; w117 = r; d117 = t; }
  { double r = (w136*w120); tm_lane t = (w120)*d136 + (w136)*d120; w136 = r; d136 = t; }
  { double r = (w117+w136); tm_lane t = d117 + d136; w117 = r; d117 = t; }
  { double r = (w142*w117); tm_lane t = (w117)*d142 + (w142)*d117; w136 = r; d136 = t; }
  { double r = (w113-w136); tm_lane t = d113 - d136; w113 = r; d113 = t; }
  { double r = (w143*w113); tm_lane t = (w113)*d143 + (w143)*d113; w136 = r; d136 = t; }
  { double r = (w135-w136); tm_lane t = d135 - d136; w135 = r; d135 = t; }
  { double r = (w128*w133); tm_lane t = (w133)*d128 + (w128)*d133; w128 = r; d128 = t; }
  { double r = (w142*w139); tm_lane t = (w139)*d142 + (w142)*d139; w142 = r; d142 = t; }
  { double r = (w29*w117); tm_lane t = (w117)*d29 + (w29)*d117; w29 = r; d29 = t; }
  { double r = (w142+w29); tm_lane t = d142 + d29; w142 = r; d142 = t; }
  { double r = (w128*w142); tm_lane t = (w142)*d128 + (w128)*d142; w29 = r; d29 = t; }
  { double r = (w135+w29); tm_lane t = d135 + d29; w135 = r; d135 = t; }
  { double r = (w135/w138); tm_lane t = (d135 - r*d138)/w138; w135 = r; d135 = t; }
  { double r = (w48+w135); tm_lane t = d48 + d135; w48 = r; d48 = t; }
  { double r = (w48/w7); tm_lane t = (d48 - r*d7)/w7; w48 = r; d48 = t; }
  w29 = (w2*w2);
  { double r = (w48*w29); tm_lane t = (w29)*d48; w117 = r; d117 = t; }
  { double r = (w3+w117); tm_lane t = d3 + d117; w3 = r; d3 = t; }
  w117 = x[0][20];
  d117 = dx[0][20];
  { double r = (w25*w117); tm_lane t = (w25)*d117; w139 = r; d139 = t; }
  w133 = (w2*w2);
  { double r = (w139*w133); tm_lane t = (w133)*d139; w139 = r; d139 = t; }
  { double r = (w3-w139); tm_lane t = d3 - d139; w3 = r; d3 = t; }
  y[0][0] = w3;
  dy[0][0] = d3;
  { double r = (w123*w2); tm_lane t = (w2)*d123; w3 = r; d3 = t; }
  { double r = (w37+w3); tm_lane t = d37 + d3; w3 = r; d3 = t; }
  { double r = (w36*w47); tm_lane t = (w47)*d36 + (w36)*d47; w36 = r; d36 = t; }
  w47 = x[0][15];
  d47 = dx[0][15];
  { double r = (w123-w47); tm_lane t = d123 - d47; w139 = r; d139 = t; }
  { double r = (w40*w53); tm_lane t = (w53)*d40 + (w40)*d53; w136 = r; d136 = t; }
  { double r = (w139+w136); tm_lane t = d139 + d136; w139 = r; d139 = t; }
  { double r = (w124*w23); tm_lane t = (w23)*d124 + (w124)*d23; w23 = r; d23 = t; }
  { double r = (w139+w23); tm_lane t = d139 + d23; w139 = r; d139 = t; }
  w23 = x[0][16];
  d23 = dx[0][16];
  { double r = (w23*w17); tm_lane t = (w17)*d23 + (w23)*d17; w17 = r; d17 = t; }
  { double r = (w139-w17); tm_lane t = d139 - d17; w139 = r; d139 = t; }
  { double r = (w49*w139); tm_lane t = (w139)*d49 + (w49)*d139; w49 = r; d49 = t; }
  { double r = (w36-w49); tm_lane t = d36 - d49; w36 = r; d36 = t; }
  { double r = (w57*w46); tm_lane t = (w46)*d57 + (w57)*d46; w57 = r; d57 = t; }
  { double r = (w36+w57); tm_lane t = d36 + d57; w36 = r; d36 = t; }
  { double r = (w62*w66); tm_lane t = (w66)*d62 + (w62)*d66; w62 = r; d62 = t; }
  { double r = (w36+w62); tm_lane t = d36 + d62; w36 = r; d36 = t; }
  { double r = (w68*w65); tm_lane t = (w65)*d68 + (w68)*d65; w68 = r; d68 = t; }
  { double r = (w36+w68); tm_lane t = d36 + d68; w36 = r; d36 = t; }
  { double r = (w73*w77); tm_lane t = (w77)*d73 + (w73)*d77; w73 = r; d73 = t; }
  { double r = (w36+w73); tm_lane t = d36 + d73; w36 = r; d36 = t; }
  { double r = (w79*w76); tm_lane t = (w76)*d79 + (w79)*d76; w79 = r; d79 = t; }
  { double r = (w36+w79); tm_lane t = d36 + d79; w36 = r; d36 = t; }
  { double r = (w80*w82); tm_lane t = (w82)*d80 + (w80)*d82; w80 = r; d80 = t; }
  { double r = (w36+w80); tm_lane t = d36 + d80; w36 = r; d36 = t; }
  { double r = (w83*w85); tm_lane t = (w85)*d83 + (w83)*d85; w83 = r; d83 = t; }
  { double r = (w36+w83); tm_lane t = d36 + d83; w36 = r; d36 = t; }
  { double r = (w86*w88); tm_lane t = (w88)*d86 + (w86)*d88; w86 = r; d86 = t; }
  { double r = (w36+w86); tm_lane t = d36 + d86; w36 = r; d36 = t; }
  { double r = (w56*w81); tm_lane t = (w81)*d56 + (w56)*d81; w56 = r; d56 = t; }
  { double r = (w36+w56); tm_lane t = d36 + d56; w36 = r; d36 = t; }
  { double r = (w67*w84); tm_lane t = (w84)*d67 + (w67)*d84; w67 = r; d67 = t; }
  { double r = (w36+w67); tm_lane t = d36 + d67; w36 = r; d36 = t; }
  { double r = (w78*w87); tm_lane t = (w87)*d78 + (w78)*d87; w78 = r; d78 = t; }
  { double r = (w36+w78); tm_lane t = d36 + d78; w36 = r; d36 = t; }
  { double r = (w6*w11); tm_lane t = (w11)*d6 + (w6)*d11; w6 = r; d6 = t; }
  { double r = (w6*w27); tm_lane t = (w27)*d6 + (w6)*d27; w6 = r; d6 = t; }
  { double r = (w36+w6); tm_lane t = d36 + d6; w36 = r; d36 = t; }
  { double r = (w34*w60); tm_lane t = (w60)*d34 + (w34)*d60; w34 = r; d34 = t; }
  { double r = (w34*w27); tm_lane t = (w27)*d34 + (w34)*d27; w34 = r; d34 = t; }
  { double r = (w36+w34); tm_lane t = d36 + d34; w36 = r; d36 = t; }
  { double r = (w71*w91); tm_lane t = (w91)*d71 + (w71)*d91; w71 = r; d71 = t; }
  { double r = (w123-w47); tm_lane t = d123 - d47; w91 = r; d91 = t; }
  { double r = (w16*w23); tm_lane t = (w23)*d16 + (w16)*d23; w34 = r; d34 = t; }
  { double r = (w91+w34); tm_lane t = d91 + d34; w91 = r; d91 = t; }
  { double r = (w91+w136); tm_lane t = d91 + d136; w91 = r; d91 = t; }
  { double r = (w22*w124); tm_lane t = (w124)*d22 + (w22)*d124; w136 = r; d136 = t; }
  { double r = (w91-w136); tm_lane t = d91 - d136; w91 = r; d91 = t; }
  { double r = (w92*w91); tm_lane t = (w91)*d92 + (w92)*d91; w92 = r; d92 = t; }
  { double r = (w71-w92); tm_lane t = d71 - d92; w71 = r; d71 = t; }
  { double r = (w93*w90); tm_lane t = (w90)*d93 + (w93)*d90; w93 = r; d93 = t; }
  { double r = (w71+w93); tm_lane t = d71 + d93; w71 = r; d71 = t; }
  { double r = (w95*w97); tm_lane t = (w97)*d95 + (w95)*d97; w95 = r; d95 = t; }
  { double r = (w71+w95); tm_lane t = d71 + d95; w71 = r; d71 = t; }
  { double r = (w94*w96); tm_lane t = (w96)*d94 + (w94)*d96; w94 = r; d94 = t; }
  { double r = (w71+w94); tm_lane t = d71 + d94; w71 = r; d71 = t; }
  { double r = (w100*w102); tm_lane t = (w102)*d100 + (w100)*d102; w100 = r; d100 = t; }
  { double r = (w71+w100); tm_lane t = d71 + d100; w71 = r; d71 = t; }
  { double r = (w99*w101); tm_lane t = (w101)*d99 + (w99)*d101; w99 = r; d99 = t; }
  { double r = (w71+w99); tm_lane t = d71 + d99; w71 = r; d71 = t; }
  { double r = (w63*w103); tm_lane t = (w103)*d63 + (w63)*d103; w63 = r; d63 = t; }
  { double r = (w71+w63); tm_lane t = d71 + d63; w71 = r; d71 = t; }
  { double r = (w69*w104); tm_lane t = (w104)*d69 + (w69)*d104; w69 = r; d69 = t; }
  { double r = (w71+w69); tm_lane t = d71 + d69; w71 = r; d71 = t; }
  { double r = (w54*w105); tm_lane t = (w105)*d54 + (w54)*d105; w54 = r; d54 = t; }
  { double r = (w71+w54); tm_lane t = d71 + d54; w71 = r; d71 = t; }
  { double r = (w51*w24); tm_lane t = (w24)*d51 + (w51)*d24; w51 = r; d51 = t; }
  { double r = (w71+w51); tm_lane t = d71 + d51; w71 = r; d71 = t; }
  { double r = (w61*w32); tm_lane t = (w32)*d61 + (w61)*d32; w61 = r; d61 = t; }
  { double r = (w71+w61); tm_lane t = d71 + d61; w71 = r; d71 = t; }
  { double r = (w72*w58); tm_lane t = (w58)*d72 + (w72)*d58; w72 = r; d72 = t; }
  { double r = (w71+w72); tm_lane t = d71 + d72; w71 = r; d71 = t; }
  { double r = (w4*w8); tm_lane t = (w8)*d4 + (w4)*d8; w4 = r; d4 = t; }
  { double r = (w4*w39); tm_lane t = (w39)*d4 + (w4)*d39; w4 = r; d4 = t; }
  { double r = (w71+w4); tm_lane t = d71 + d4; w71 = r; d71 = t; }
  { double r = (w74*w75); tm_lane t = (w75)*d74 + (w74)*d75; w74 = r; d74 = t; }
  { double r = (w74*w39); tm_lane t = (w39)*d74 + (w74)*d39; w74 = r; d74 = t; }
  { double r = (w71+w74); tm_lane t = d71 + d74; w71 = r; d71 = t; }
  { double r = (w36+w71); tm_lane t = d36 + d71; w74 = r; d74 = t; }
  { double r = (w37-w38); tm_lane t = d37 - d38; w37 = r; d37 = t; }
  { double r = (w37+w41); tm_lane t = d37 + d41; w37 = r; d37 = t; }
  { double r = (w37-w13); tm_lane t = d37 - d13; w37 = r; d37 = t; }
  { double r = cos(w64); tm_lane t = (-sin(w64))*d64; w64 = r; d64 = t; }
  { double r = (w70*w64); tm_lane t = (w64)*d70 + (w70)*d64; w70 = r; d70 = t; }
  { double r = (w37+w70); tm_lane t = d37 + d70; w37 = r; d37 = t; }
  { double r = (w31*w37); tm_lane t = (w37)*d31 + (w31)*d37; w31 = r; d31 = t; }
  { double r = (w74+w31); tm_lane t = d74 + d31; w74 = r; d74 = t; }
  { double r = (w121*w112); tm_lane t = (w112)*d121 + (w121)*d112; w121 = r; d121 = t; }
  { double r = (w125*w112); tm_lane t = (w112)*d125 + (w125)*d112; w125 = r; d125 = t; }
  { double r = (w121+w125); tm_lane t = d121 + d125; w121 = r; d121 = t; }
  { double r = (w74-w121); tm_lane t = d74 - d121; w74 = r; d74 = t; }
  { double r = (w5*w106); tm_lane t = (w106)*d5 + (w5)*d106; w5 = r; d5 = t; }
  { double r = (w5*w9); tm_lane t = (w9)*d5 + (w5)*d9; w5 = r; d5 = t; }
  { double r = (w5*w45); tm_lane t = (w45)*d5; w5 = r; d5 = t; }
  { double r = (w5/w131); tm_lane t = (d5 - r*d131)/w131; w5 = r; d5 = t; }
  { double r = (w20*w9); tm_lane t = (w9)*d20 + (w20)*d9; w20 = r; d20 = t; }
  { double r = (w20/w131); tm_lane t = (d20 - r*d131)/w131; w20 = r; d20 = t; }
  { double r = (w5-w20); tm_lane t = d5 - d20; w5 = r; d5 = t; }
  { double r = (w74+w5); tm_lane t = d74 + d5; w74 = r; d74 = t; }
  { double r = (w130*w120); tm_lane t = (w120)*d130 + (w130)*d120; w130 = r; d130 = t; }
  { double r = (w134*w10); tm_lane t = (w10)*d134 + (w134)*d10; w134 = r; d134 = t; }
  { double r = (w130+w134); tm_lane t = d130 + d134; w130 = r; d130 = t; }
  { double r = (w126*w140); tm_lane t = (w140)*d126 + (w126)*d140; w126 = r; d126 = t; }
  { double r = (w130+w126); tm_lane t = d130 + d126; w130 = r; d130 = t; }
  { double r = (w143*w142); tm_lane t = (w142)*d143 + (w143)*d142; w143 = r; d143 = t; }
  { double r = (w130+w143); tm_lane t = d130 + d143; w130 = r; d130 = t; }
  { double r = (w128*w113); tm_lane t = (w113)*d128 + (w128)*d113; w128 = r; d128 = t; }
  { double r = (w130+w128); tm_lane t = d130 + d128; w130 = r; d130 = t; }
  { double r = (w130/w138); tm_lane t = (d130 - r*d138)/w138; w130 = r; d130 = t; }
  { double r = (w74+w130); tm_lane t = d74 + d130; w74 = r; d74 = t; }
  w138 = x[2][64];
  d138 = dx[2][64];
  { double r = (w138*w7); tm_lane t = (w7)*d138 + (w138)*d7; w128 = r; d128 = t; }
  { double r = (w74-w128); tm_lane t = d74 - d128; w74 = r; d74 = t; }
  { double r = (w74/w7); tm_lane t = (d74 - r*d7)/w7; w74 = r; d74 = t; }
  { double r = (w74*w29); tm_lane t = (w29)*d74; w7 = r; d7 = t; }
  { double r = (w3+w7); tm_lane t = d3 + d7; w3 = r; d3 = t; }
  w7 = x[0][21];
  d7 = dx[0][21];
  { double r = (w25*w7); tm_lane t = (w25)*d7; w128 = r; d128 = t; }
  { double r = (w128*w133); tm_lane t = (w133)*d128; w128 = r; d128 = t; }
  { double r = (w3-w128); tm_lane t = d3 - d128; w3 = r; d3 = t; }
  y[0][1] = w3;
  dy[0][1] = d3;
  { double r = (w124*w2); tm_lane t = (w2)*d124; w3 = r; d3 = t; }
  { double r = (w42+w3); tm_lane t = d42 + d3; w42 = r; d42 = t; }
  { double r = (w36*w15); tm_lane t = (w15)*d36 + (w36)*d15; w3 = r; d3 = t; }
  { double r = (w15*w121); tm_lane t = (w121)*d15 + (w15)*d121; w128 = r; d128 = t; }
  { double r = (w3-w128); tm_lane t = d3 - d128; w3 = r; d3 = t; }
  { double r = (w121*w109); tm_lane t = (w109)*d121 + (w121)*d109; w128 = r; d128 = t; }
  { double r = (w3-w128); tm_lane t = d3 - d128; w3 = r; d3 = t; }
  { double r = (w36*w22); tm_lane t = (w22)*d36 + (w36)*d22; w128 = r; d128 = t; }
  { double r = (w3-w128); tm_lane t = d3 - d128; w3 = r; d3 = t; }
  { double r = (w71*w22); tm_lane t = (w22)*d71 + (w71)*d22; w128 = r; d128 = t; }
  { double r = (w3-w128); tm_lane t = d3 - d128; w3 = r; d3 = t; }
  { double r = (w121*w22); tm_lane t = (w22)*d121 + (w121)*d22; w121 = r; d121 = t; }
  { double r = (w3+w121); tm_lane t = d3 + d121; w3 = r; d3 = t; }
  w121 = x[2][1];
  d121 = dx[2][1];
  { double r = (w121*w26); tm_lane t = (w26)*d121 + (w121)*d26; w128 = r; d128 = t; }
  { double r = (w128*w55); tm_lane t = (w55)*d128 + (w128)*d55; w128 = r; d128 = t; }
  { double r = (w3+w128); tm_lane t = d3 + d128; w3 = r; d3 = t; }
  w128 = x[2][2];
  d128 = dx[2][2];
  { double r = (w3/w128); tm_lane t = (d3 - r*d128)/w128; w3 = r; d3 = t; }
  { double r = (w3*w29); tm_lane t = (w29)*d3; w113 = r; d113 = t; }
  { double r = (w42+w113); tm_lane t = d42 + d113; w42 = r; d42 = t; }
  w113 = x[0][22];
  d113 = dx[0][22];
  { double r = (w25*w113); tm_lane t = (w25)*d113; w143 = r; d143 = t; }
  { double r = (w143*w133); tm_lane t = (w133)*d143; w143 = r; d143 = t; }
  { double r = (w42-w143); tm_lane t = d42 - d143; w42 = r; d42 = t; }
  y[0][2] = w42;
  dy[0][2] = d42;
  { double r = (w55*w2); tm_lane t = (w2)*d55; w42 = r; d42 = t; }
  { double r = (w21+w42); tm_lane t = d21 + d42; w21 = r; d21 = t; }
  { double r = (w35*w22); tm_lane t = (w22)*d35 + (w35)*d22; w42 = r; d42 = t; }
  { double r = (w44*w22); tm_lane t = (w22)*d44 + (w44)*d22; w143 = r; d143 = t; }
  { double r = (w42+w143); tm_lane t = d42 + d143; w42 = r; d42 = t; }
  { double r = (w127*w22); tm_lane t = (w22)*d127 + (w127)*d22; w143 = r; d143 = t; }
  { double r = (w42+w143); tm_lane t = d42 + d143; w42 = r; d42 = t; }
  { double r = (w35*w15); tm_lane t = (w15)*d35 + (w35)*d15; w143 = r; d143 = t; }
  { double r = (w42-w143); tm_lane t = d42 - d143; w42 = r; d42 = t; }
  { double r = (w15*w127); tm_lane t = (w127)*d15 + (w15)*d127; w143 = r; d143 = t; }
  { double r = (w42-w143); tm_lane t = d42 - d143; w42 = r; d42 = t; }
  { double r = (w127*w109); tm_lane t = (w109)*d127 + (w127)*d109; w127 = r; d127 = t; }
  { double r = (w42-w127); tm_lane t = d42 - d127; w42 = r; d42 = t; }
  { double r = (w121*w124); tm_lane t = (w124)*d121 + (w121)*d124; w121 = r; d121 = t; }
  { double r = (w121*w26); tm_lane t = (w26)*d121 + (w121)*d26; w121 = r; d121 = t; }
  { double r = (w42-w121); tm_lane t = d42 - d121; w42 = r; d42 = t; }
  { double r = (w42/w128); tm_lane t = (d42 - r*d128)/w128; w42 = r; d42 = t; }
  { double r = (w42*w29); tm_lane t = (w29)*d42; w128 = r; d128 = t; }
  { double r = (w21+w128); tm_lane t = d21 + d128; w21 = r; d21 = t; }
  w128 = x[0][23];
  d128 = dx[0][23];
  { double r = (w25*w128); tm_lane t = (w25)*d128; w121 = r; d121 = t; }
  { double r = (w121*w133); tm_lane t = (w133)*d121; w121 = r; d121 = t; }
  { double r = (w21-w121); tm_lane t = d21 - d121; w21 = r; d21 = t; }
  y[0][3] = w21;
  dy[0][3] = d21;
  { double r = (w50*w2); tm_lane t = (w2)*d50; w21 = r; d21 = t; }
  { double r = (w12+w21); tm_lane t = d12 + d21; w21 = r; d21 = t; }
  w121 = x[2][29];
  d121 = dx[2][29];
  { double r = (w50*w121); tm_lane t = (w121)*d50 + (w50)*d121; w121 = r; d121 = t; }
  w26 = x[2][24];
  d26 = dx[2][24];
  { double r = (w12*w26); tm_lane t = (w26)*d12 + (w12)*d26; w12 = r; d12 = t; }
  { double r = (w44+w35); tm_lane t = d44 + d35; w26 = r; d26 = t; }
  { double r = (w26-w110); tm_lane t = d26 - d110; w26 = r; d26 = t; }
  { double r = (w135+w26); tm_lane t = d135 + d26; w26 = r; d26 = t; }
  { double r = (w12+w26); tm_lane t = d12 + d26; w12 = r; d12 = t; }
  { double r = (w121+w12); tm_lane t = d121 + d12; w121 = r; d121 = t; }
  w12 = x[2][17];
  d12 = dx[2][17];
  { double r = (w121/w12); tm_lane t = (d121 - r*d12)/w12; w121 = r; d121 = t; }
  { double r = (w121*w29); tm_lane t = (w29)*d121; w26 = r; d26 = t; }
  { double r = (w21-w26); tm_lane t = d21 - d26; w21 = r; d21 = t; }
  w26 = x[0][24];
  d26 = dx[0][24];
  { double r = (w25*w26); tm_lane t = (w25)*d26; w127 = r; d127 = t; }
  { double r = (w127*w133); tm_lane t = (w133)*d127; w127 = r; d127 = t; }
  { double r = (w21-w127); tm_lane t = d21 - d127; w21 = r; d21 = t; }
  y[0][4] = w21;
  dy[0][4] = d21;
  { double r = (w47*w2); tm_lane t = (w2)*d47; w21 = r; d21 = t; }
  { double r = (w38+w21); tm_lane t = d38 + d21; w21 = r; d21 = t; }
  w127 = x[2][30];
  d127 = dx[2][30];
  { double r = (w47*w127); tm_lane t = (w127)*d47 + (w47)*d127; w127 = r; d127 = t; }
  w109 = x[2][25];
  d109 = dx[2][25];
  { double r = (w38*w109); tm_lane t = (w109)*d38 + (w38)*d109; w38 = r; d38 = t; }
  { double r = (w138*w12); tm_lane t = (w12)*d138 + (w138)*d12; w138 = r; d138 = t; }
  { double r = (w71+w36); tm_lane t = d71 + d36; w109 = r; d109 = t; }
  { double r = (w5+w109); tm_lane t = d5 + d109; w109 = r; d109 = t; }
  { double r = (w130+w109); tm_lane t = d130 + d109; w109 = r; d109 = t; }
  { double r = (w138+w109); tm_lane t = d138 + d109; w138 = r; d138 = t; }
  { double r = (w38+w138); tm_lane t = d38 + d138; w38 = r; d38 = t; }
  { double r = (w127+w38); tm_lane t = d127 + d38; w127 = r; d127 = t; }
  { double r = (w127/w12); tm_lane t = (d127 - r*d12)/w12; w127 = r; d127 = t; }
  { double r = (w127*w29); tm_lane t = (w29)*d127; w12 = r; d12 = t; }
  { double r = (w21-w12); tm_lane t = d21 - d12; w21 = r; d21 = t; }
  w12 = x[0][25];
  d12 = dx[0][25];
  { double r = (w25*w12); tm_lane t = (w25)*d12; w38 = r; d38 = t; }
  { double r = (w38*w133); tm_lane t = (w133)*d38; w38 = r; d38 = t; }
  { double r = (w21-w38); tm_lane t = d21 - d38; w21 = r; d21 = t; }
  y[0][5] = w21;
  dy[0][5] = d21;
  { double r = (w23*w2); tm_lane t = (w2)*d23; w21 = r; d21 = t; }
  { double r = (w43+w21); tm_lane t = d43 + d21; w21 = r; d21 = t; }
  { double r = (w36*w16); tm_lane t = (w16)*d36 + (w36)*d16; w38 = r; d38 = t; }
  { double r = (w71*w16); tm_lane t = (w16)*d71 + (w71)*d16; w138 = r; d138 = t; }
  { double r = (w38+w138); tm_lane t = d38 + d138; w38 = r; d38 = t; }
  { double r = (w16*w5); tm_lane t = (w5)*d16 + (w16)*d5; w138 = r; d138 = t; }
  { double r = (w38+w138); tm_lane t = d38 + d138; w38 = r; d38 = t; }
  { double r = (w16*w130); tm_lane t = (w130)*d16 + (w16)*d130; w138 = r; d138 = t; }
  { double r = (w38+w138); tm_lane t = d38 + d138; w38 = r; d38 = t; }
  { double r = (w36*w15); tm_lane t = (w15)*d36 + (w36)*d15; w138 = r; d138 = t; }
  { double r = (w38-w138); tm_lane t = d38 - d138; w38 = r; d38 = t; }
  w138 = x[2][26];
  d138 = dx[2][26];
  { double r = (w43*w138); tm_lane t = (w138)*d43 + (w43)*d138; w43 = r; d43 = t; }
  { double r = (w38-w43); tm_lane t = d38 - d43; w38 = r; d38 = t; }
  w43 = x[2][31];
  d43 = dx[2][31];
  { double r = (w23*w43); tm_lane t = (w43)*d23 + (w23)*d43; w43 = r; d43 = t; }
  { double r = (w38-w43); tm_lane t = d38 - d43; w38 = r; d38 = t; }
  { double r = (w22*w5); tm_lane t = (w5)*d22 + (w22)*d5; w43 = r; d43 = t; }
  { double r = (w38-w43); tm_lane t = d38 - d43; w38 = r; d38 = t; }
  { double r = (w22*w130); tm_lane t = (w130)*d22 + (w22)*d130; w43 = r; d43 = t; }
  { double r = (w38-w43); tm_lane t = d38 - d43; w38 = r; d38 = t; }
  w43 = x[2][18];
  d43 = dx[2][18];
  { double r = (w38/w43); tm_lane t = (d38 - r*d43)/w43; w38 = r; d38 = t; }
  { double r = (w38*w29); tm_lane t = (w29)*d38; w43 = r; d43 = t; }
  { double r = (w21+w43); tm_lane t = d21 + d43; w21 = r; d21 = t; }
  w43 = x[0][26];
  d43 = dx[0][26];
  { double r = (w25*w43); tm_lane t = (w25)*d43; w138 = r; d138 = t; }
  { double r = (w138*w133); tm_lane t = (w133)*d138; w138 = r; d138 = t; }
  { double r = (w21-w138); tm_lane t = d21 - d138; w21 = r; d21 = t; }
  y[0][6] = w21;
  dy[0][6] = d21;
  { double r = (w53*w2); tm_lane t = (w2)*d53; w21 = r; d21 = t; }
  { double r = (w19+w21); tm_lane t = d19 + d21; w21 = r; d21 = t; }
  { double r = (w36*w40); tm_lane t = (w40)*d36 + (w36)*d40; w36 = r; d36 = t; }
  w138 = x[2][56];
  d138 = dx[2][56];
  { double r = (w36-w138); tm_lane t = d36 - d138; w36 = r; d36 = t; }
  { double r = (w71*w40); tm_lane t = (w40)*d71 + (w71)*d40; w71 = r; d71 = t; }
  { double r = (w36+w71); tm_lane t = d36 + d71; w36 = r; d36 = t; }
  { double r = (w40*w5); tm_lane t = (w5)*d40 + (w40)*d5; w5 = r; d5 = t; }
  { double r = (w36+w5); tm_lane t = d36 + d5; w36 = r; d36 = t; }
  { double r = (w40*w130); tm_lane t = (w130)*d40 + (w40)*d130; w40 = r; d40 = t; }
  { double r = (w36+w40); tm_lane t = d36 + d40; w36 = r; d36 = t; }
  { double r = (w35*w18); tm_lane t = (w18)*d35 + (w35)*d18; w40 = r; d40 = t; }
  { double r = (w36-w40); tm_lane t = d36 - d40; w36 = r; d36 = t; }
  { double r = (w44*w18); tm_lane t = (w18)*d44 + (w44)*d18; w40 = r; d40 = t; }
  { double r = (w36-w40); tm_lane t = d36 - d40; w36 = r; d36 = t; }
  { double r = (w18*w110); tm_lane t = (w110)*d18 + (w18)*d110; w40 = r; d40 = t; }
  { double r = (w36+w40); tm_lane t = d36 + d40; w36 = r; d36 = t; }
  { double r = (w18*w135); tm_lane t = (w135)*d18 + (w18)*d135; w18 = r; d18 = t; }
  { double r = (w36-w18); tm_lane t = d36 - d18; w36 = r; d36 = t; }
  w18 = x[2][27];
  d18 = dx[2][27];
  { double r = (w19*w18); tm_lane t = (w18)*d19 + (w19)*d18; w19 = r; d19 = t; }
  { double r = (w36-w19); tm_lane t = d36 - d19; w36 = r; d36 = t; }
  w19 = x[2][32];
  d19 = dx[2][32];
  { double r = (w53*w19); tm_lane t = (w19)*d53 + (w53)*d19; w19 = r; d19 = t; }
  { double r = (w36-w19); tm_lane t = d36 - d19; w36 = r; d36 = t; }
  w19 = x[2][19];
  d19 = dx[2][19];
  { double r = (w36/w19); tm_lane t = (d36 - r*d19)/w19; w36 = r; d36 = t; }
  { double r = (w36*w29); tm_lane t = (w29)*d36; w19 = r; d19 = t; }
  { double r = (w21+w19); tm_lane t = d21 + d19; w21 = r; d21 = t; }
  w19 = x[0][27];
  d19 = dx[0][27];
  { double r = (w25*w19); tm_lane t = (w25)*d19; w18 = r; d18 = t; }
  { double r = (w18*w133); tm_lane t = (w133)*d18; w18 = r; d18 = t; }
  { double r = (w21-w18); tm_lane t = d21 - d18; w21 = r; d21 = t; }
  y[0][7] = w21;
  dy[0][7] = d21;
  { double r = (w52*w2); tm_lane t = (w2)*d52; w21 = r; d21 = t; }
  { double r = (w14+w21); tm_lane t = d14 + d21; w21 = r; d21 = t; }
  { double r = (w35*w15); tm_lane t = (w15)*d35 + (w35)*d15; w15 = r; d15 = t; }
  { double r = (w22*w110); tm_lane t = (w110)*d22 + (w22)*d110; w18 = r; d18 = t; }
  { double r = (w15-w18); tm_lane t = d15 - d18; w15 = r; d15 = t; }
  { double r = (w22*w135); tm_lane t = (w135)*d22 + (w22)*d135; w22 = r; d22 = t; }
  { double r = (w15+w22); tm_lane t = d15 + d22; w15 = r; d15 = t; }
  { double r = (w35*w16); tm_lane t = (w16)*d35 + (w35)*d16; w35 = r; d35 = t; }
  { double r = (w15-w35); tm_lane t = d15 - d35; w15 = r; d15 = t; }
  { double r = (w44*w16); tm_lane t = (w16)*d44 + (w44)*d16; w44 = r; d44 = t; }
  { double r = (w15-w44); tm_lane t = d15 - d44; w15 = r; d15 = t; }
  { double r = (w16*w110); tm_lane t = (w110)*d16 + (w16)*d110; w110 = r; d110 = t; }
  { double r = (w15+w110); tm_lane t = d15 + d110; w15 = r; d15 = t; }
  { double r = (w16*w135); tm_lane t = (w135)*d16 + (w16)*d135; w16 = r; d16 = t; }
  { double r = (w15-w16); tm_lane t = d15 - d16; w15 = r; d15 = t; }
  w16 = x[2][28];
  d16 = dx[2][28];
  { double r = (w14*w16); tm_lane t = (w16)*d14 + (w14)*d16; w14 = r; d14 = t; }
  { double r = (w15-w14); tm_lane t = d15 - d14; w15 = r; d15 = t; }
  w14 = x[2][33];
  d14 = dx[2][33];
  { double r = (w52*w14); tm_lane t = (w14)*d52 + (w52)*d14; w14 = r; d14 = t; }
  { double r = (w15-w14); tm_lane t = d15 - d14; w15 = r; d15 = t; }
  w14 = x[2][20];
  d14 = dx[2][20];
  { double r = (w15/w14); tm_lane t = (d15 - r*d14)/w14; w15 = r; d15 = t; }
  { double r = (w15*w29); tm_lane t = (w29)*d15; w14 = r; d14 = t; }
  { double r = (w21+w14); tm_lane t = d21 + d14; w21 = r; d21 = t; }
  w14 = x[0][28];
  d14 = dx[0][28];
  { double r = (w25*w14); tm_lane t = (w25)*d14; w16 = r; d16 = t; }
  { double r = (w16*w133); tm_lane t = (w133)*d16; w16 = r; d16 = t; }
  { double r = (w21-w16); tm_lane t = d21 - d16; w21 = r; d21 = t; }
  y[0][8] = w21;
  dy[0][8] = d21;
  { double r = (w119*w2); tm_lane t = (w2)*d119; w21 = r; d21 = t; }
  { double r = (w89+w21); tm_lane t = d89 + d21; w89 = r; d89 = t; }
  { double r = (w59*w138); tm_lane t = (w138)*d59 + (w59)*d138; w138 = r; d138 = t; }
  { double r = (w138/w98); tm_lane t = (d138 - r*d98)/w98; w138 = r; d138 = t; }
  { double r = (w115?w122:0); tm_lane t = (w115 ? d122 : tm_lane_zero); w115 = r; d115 = t; }
  { double r = (w115+w107); tm_lane t = d115 + d107; w115 = r; d115 = t; }
  { double r = (-w118); tm_lane t = -d118; w118 = r; d118 = t; }
  { double r = (w114?w118:0); tm_lane t = (w114 ? d118 : tm_lane_zero); w114 = r; d114 = t; }
  { double r = (w115+w114); tm_lane t = d115 + d114; w115 = r; d115 = t; }
  { double r = (w115-w111); tm_lane t = d115 - d111; w115 = r; d115 = t; }
  { double r = (w59*w115); tm_lane t = (w115)*d59 + (w59)*d115; w59 = r; d59 = t; }
  { double r = (w59*w33); tm_lane t = (w33)*d59 + (w59)*d33; w59 = r; d59 = t; }
  { double r = (w59/w98); tm_lane t = (d59 - r*d98)/w98; w59 = r; d59 = t; }
  { double r = (w138-w59); tm_lane t = d138 - d59; w138 = r; d138 = t; }
  w59 = x[2][58];
  d59 = dx[2][58];
  { double r = (w138/w59); tm_lane t = (d138 - r*d59)/w59; w138 = r; d138 = t; }
  { double r = (w138*w29); tm_lane t = (w29)*d138; w29 = r; d29 = t; }
  { double r = (w89+w29); tm_lane t = d89 + d29; w89 = r; d89 = t; }
  w29 = x[0][29];
  d29 = dx[0][29];
  { double r = (w25*w29); tm_lane t = (w25)*d29; w59 = r; d59 = t; }
  { double r = (w59*w133); tm_lane t = (w133)*d59; w59 = r; d59 = t; }
  { double r = (w89-w59); tm_lane t = d89 - d59; w89 = r; d89 = t; }
  y[0][9] = w89;
  dy[0][9] = d89;
  w89 = 1.5;
  { double r = (w89*w48); tm_lane t = (w89)*d48; w59 = r; d59 = t; }
  { double r = (w59*w2); tm_lane t = (w2)*d59; w59 = r; d59 = t; }
  { double r = (w1+w59); tm_lane t = d1 + d59; w1 = r; d1 = t; }
  { double r = (w25*w117); tm_lane t = (w25)*d117; w117 = r; d117 = t; }
  { double r = (w117*w2); tm_lane t = (w2)*d117; w117 = r; d117 = t; }
  { double r = (w1-w117); tm_lane t = d1 - d117; w1 = r; d1 = t; }
  y[0][10] = w1;
  dy[0][10] = d1;
  { double r = (w89*w74); tm_lane t = (w89)*d74; w1 = r; d1 = t; }
  { double r = (w1*w2); tm_lane t = (w2)*d1; w1 = r; d1 = t; }
  { double r = (w123+w1); tm_lane t = d123 + d1; w123 = r; d123 = t; }
  { double r = (w25*w7); tm_lane t = (w25)*d7; w7 = r; d7 = t; }
  { double r = (w7*w2); tm_lane t = (w2)*d7; w7 = r; d7 = t; }
  { double r = (w123-w7); tm_lane t = d123 - d7; w123 = r; d123 = t; }
  y[0][11] = w123;
  dy[0][11] = d123;
  { double r = (w89*w3); tm_lane t = (w89)*d3; w123 = r; d123 = t; }
  { double r = (w123*w2); tm_lane t = (w2)*d123; w123 = r; d123 = t; }
  { double r = (w124+w123); tm_lane t = d124 + d123; w124 = r; d124 = t; }
  { double r = (w25*w113); tm_lane t = (w25)*d113; w113 = r; d113 = t; }
  { double r = (w113*w2); tm_lane t = (w2)*d113; w113 = r; d113 = t; }
  { double r = (w124-w113); tm_lane t = d124 - d113; w124 = r; d124 = t; }
  y[0][12] = w124;
  dy[0][12] = d124;
  { double r = (w89*w42); tm_lane t = (w89)*d42; w124 = r; d124 = t; }
  { double r = (w124*w2); tm_lane t = (w2)*d124; w124 = r; d124 = t; }
  { double r = (w55+w124); tm_lane t = d55 + d124; w55 = r; d55 = t; }
  { double r = (w25*w128); tm_lane t = (w25)*d128; w128 = r; d128 = t; }
  { double r = (w128*w2); tm_lane t = (w2)*d128; w128 = r; d128 = t; }
  { double r = (w55-w128); tm_lane t = d55 - d128; w55 = r; d55 = t; }
  y[0][13] = w55;
  dy[0][13] = d55;
  { double r = (w89*w121); tm_lane t = (w89)*d121; w55 = r; d55 = t; }
  { double r = (w55*w2); tm_lane t = (w2)*d55; w55 = r; d55 = t; }
  { double r = (w50-w55); tm_lane t = d50 - d55; w50 = r; d50 = t; }
  { double r = (w25*w26); tm_lane t = (w25)*d26; w26 = r; d26 = t; }
  { double r = (w26*w2); tm_lane t = (w2)*d26; w26 = r; d26 = t; }
  { double r = (w50-w26); tm_lane t = d50 - d26; w50 = r; d50 = t; }
  y[0][14] = w50;
  dy[0][14] = d50;
  { double r = (w89*w127); tm_lane t = (w89)*d127; w50 = r; d50 = t; }
  { double r = (w50*w2); tm_lane t = (w2)*d50; w50 = r; d50 = t; }
  { double r = (w47-w50); tm_lane t = d47 - d50; w47 = r; d47 = t; }
  { double r = (w25*w12); tm_lane t = (w25)*d12; w12 = r; d12 = t; }
  { double r = (w12*w2); tm_lane t = (w2)*d12; w12 = r; d12 = t; }
  { double r = (w47-w12); tm_lane t = d47 - d12; w47 = r; d47 = t; }
  y[0][15] = w47;
  dy[0][15] = d47;
  { double r = (w89*w38); tm_lane t = (w89)*d38; w47 = r; d47 = t; }
  { double r = (w47*w2); tm_lane t = (w2)*d47; w47 = r; d47 = t; }
  { double r = (w23+w47); tm_lane t = d23 + d47; w23 = r; d23 = t; }
  { double r = (w25*w43); tm_lane t = (w25)*d43; w43 = r; d43 = t; }
  { double r = (w43*w2); tm_lane t = (w2)*d43; w43 = r; d43 = t; }
  { double r = (w23-w43); tm_lane t = d23 - d43; w23 = r; d23 = t; }
  y[0][16] = w23;
  dy[0][16] = d23;
  { double r = (w89*w36); tm_lane t = (w89)*d36; w23 = r; d23 = t; }
  { double r = (w23*w2); tm_lane t = (w2)*d23; w23 = r; d23 = t; }
  { double r = (w53+w23); tm_lane t = d53 + d23; w53 = r; d53 = t; }
  { double r = (w25*w19); tm_lane t = (w25)*d19; w19 = r; d19 = t; }
  { double r = (w19*w2); tm_lane t = (w2)*d19; w19 = r; d19 = t; }
  { double r = (w53-w19); tm_lane t = d53 - d19; w53 = r; d53 = t; }
  y[0][17] = w53;
  dy[0][17] = d53;
  { double r = (w89*w15); tm_lane t = (w89)*d15; w53 = r; d53 = t; }
  { double r = (w53*w2); tm_lane t = (w2)*d53; w53 = r; d53 = t; }
  { double r = (w52+w53); tm_lane t = d52 + d53; w52 = r; d52 = t; }
  { double r = (w25*w14); tm_lane t = (w25)*d14; w14 = r; d14 = t; }
  { double r = (w14*w2); tm_lane t = (w2)*d14; w14 = r; d14 = t; }
  { double r = (w52-w14); tm_lane t = d52 - d14; w52 = r; d52 = t; }
  y[0][18] = w52;
  dy[0][18] = d52;
  { double r = (w89*w138); tm_lane t = (w89)*d138; w89 = r; d89 = t; }
  { double r = (w89*w2); tm_lane t = (w2)*d89; w89 = r; d89 = t; }
  { double r = (w119+w89); tm_lane t = d119 + d89; w119 = r; d119 = t; }
  { double r = (w25*w29); tm_lane t = (w25)*d29; w25 = r; d25 = t; }
  { double r = (w25*w2); tm_lane t = (w2)*d25; w25 = r; d25 = t; }
  { double r = (w119-w25); tm_lane t = d119 - d25; w119 = r; d119 = t; }
  y[0][19] = w119;
  dy[0][19] = d119;
  y[0][20] = w48;
  dy[0][20] = d48;
  y[0][21] = w74;
  dy[0][21] = d74;
  y[0][22] = w3;
  dy[0][22] = d3;
  y[0][23] = w42;
  dy[0][23] = d42;
  { double r = (-w121); tm_lane t = -d121; w121 = r; d121 = t; }
  y[0][24] = w121;
  dy[0][24] = d121;
  { double r = (-w127); tm_lane t = -d127; w127 = r; d127 = t; }
  y[0][25] = w127;
  dy[0][25] = d127;
  y[0][26] = w38;
  dy[0][26] = d38;
  y[0][27] = w36;
  dy[0][27] = d36;
  y[0][28] = w15;
  dy[0][28] = d15;
  y[0][29] = w138;
  dy[0][29] = d138;
  w30 = (w30+w28);
  y[0][30] = w30;
}
static void tm_outputs_dual(const double* const* x, const tm_lane* const* dx, double* const* y, tm_lane* const* dy) {
  double w0, w1, w2, w3, w4, w5, w6, w7, w8, w9, w10, w11, w12, w13, w14, w15, w16, w17, w18, w19, w20, w21, w22, w23, w24, w25, w26, w27, w28, w29, w30, w31, w32, w33, w34, w35, w36, w37, w38, w39, w40, w41, w42, w43, w44, w45, w46, w47, w48, w49, w50, w51, w52, w53, w54, w55, w56, w57, w58, w59, w60, w61, w62, w63, w64, w65, w66, w67, w68, w69, w70, w71, w72, w73, w74, w75, w76, w77, w78, w79, w80, w81, w82, w83, w84, w85, w86, w87, w88, w89, w90, w91, w92, w93, w94, w95, w96, w97;
  tm_lane d0, d1, d2, d3, d4, d5, d6, d7, d8, d9, d10, d11, d12, d13, d14, d15, d16, d17, d18, d19, d20, d21, d22, d23, d24, d25, d26, d27, d28, d29, d30, d31, d32, d33, d34, d35, d36, d37, d38, d39, d40, d41, d42, d43, d44, d45, d46, d47, d48, d49, d50, d51, d52, d53, d54, d55, d56, d57, d58, d59, d60, d61, d62, d63, d64, d65, d66, d67, d68, d69, d70, d71, d72, d73, d74, d75, d76, d77, d78, d79, d80, d81, d82, d83, d84, d85, d86, d87, d88, d89, d90, d91, d92, d93, d94, d95, d96, d97;
  w0 = -0.46293735614364523;
  w1 = x[3][46];
  d1 = dx[3][46];
  { double r = (w0*w1); tm_lane t = (w0)*d1; w2 = r; d2 = t; }
  w3 = x[3][37];
  d3 = dx[3][37];
  w4 = 0.8888888888888888;
  { double r = pow(w3,w4); tm_lane t = (w3 != 0.0 ? w4*r/w3 : w4*pow(w3,w4-1.0))*d3; w3 = r; d3 = t; }
  { double r = (w2*w3); tm_lane t = (w3)*d2 + (w2)*d3; w2 = r; d2 = t; }
  w5 = 0.0;
  w6 = -0.5;
  w7 = x[3][34];
  d7 = dx[3][34];
  { double r = (w6*w7); tm_lane t = (w6)*d7; w7 = r; d7 = t; }
  w8 = x[0][0];
  d8 = dx[0][0];
  w9 = x[0][4];
  d9 = dx[0][4];
  { double r = (w8-w9); tm_lane t = d8 - d9; w10 = r; d10 = t; }
  w11 = x[3][5];
  d11 = dx[3][5];
  w12 = x[0][3];
  d12 = dx[0][3];
  { double r = (w11*w12); tm_lane t = (w12)*d11 + (w11)*d12; w13 = r; d13 = t; }
  { double r = (w10+w13); tm_lane t = d10 + d13; w10 = r; d10 = t; }
  w13 = x[3][23];
  d13 = dx[3][23];
  w14 = x[0][8];
  d14 = dx[0][8];
  { double r = (w13*w14); tm_lane t = (w14)*d13 + (w13)*d14; w15 = r; d15 = t; }
  { double r = (w10-w15); tm_lane t = d10 - d15; w10 = r; d10 = t; }
  w15 = x[3][22];
  d15 = dx[3][22];
  w16 = x[0][7];
  d16 = dx[0][7];
  { double r = (w15*w16); tm_lane t = (w16)*d15 + (w15)*d16; w17 = r; d17 = t; }
  { double r = (w10-w17); tm_lane t = d10 - d17; w10 = r; d10 = t; }
  w18 = 0.9009688679024191;
  w19 = 0.5;
  w20 = x[3][3];
  d20 = dx[3][3];
  { double r = (w19*w20); tm_lane t = (w19)*d20; w21 = r; d21 = t; }
  w22 = x[2][0];
  { double r = (w21*w22); tm_lane t = (w22)*d21; w21 = r; d21 = t; }
  w23 = 1.0;
  w24 = x[3][35];
  d24 = dx[3][35];
  w25 = x[3][36];
  d25 = dx[3][36];
  { double r = (w24/w25); tm_lane t = (d24 - r*d25)/w25; w24 = r; d24 = t; }
  { double r = (w23-w24); tm_lane t = -d24; w24 = r; d24 = t; }
  { double r = (w21*w24); tm_lane t = (w24)*d21 + (w21)*d24; w21 = r; d21 = t; }
  { double r = cos(w21); tm_lane t = (-sin(w21))*d21; w26 = r; d26 = t; }
  { double r = (w18*w26); tm_lane t = (w18)*d26; w27 = r; d27 = t; }
  w28 = 0.4338837391175581;
  { double r = sin(w21); tm_lane t = cos(w21)*d21; w21 = r; d21 = t; }
  { double r = (w28*w21); tm_lane t = (w28)*d21; w29 = r; d29 = t; }
  { double r = (w27+w29); tm_lane t = d27 + d29; w30 = r; d30 = t; }
  { double r = (w10*w30); tm_lane t = (w30)*d10 + (w10)*d30; w31 = r; d31 = t; }
  { double r = (w7+w31); tm_lane t = d7 + d31; w31 = r; d31 = t; }
  w32 = x[0][1];
  d32 = dx[0][1];
  w33 = x[0][5];
  d33 = dx[0][5];
  { double r = (w32-w33); tm_lane t = d32 - d33; w34 = r; d34 = t; }
  w35 = x[0][6];
  d35 = dx[0][6];
  { double r = (w13*w35); tm_lane t = (w35)*d13 + (w13)*d35; w36 = r; d36 = t; }
  { double r = (w34+w36); tm_lane t = d34 + d36; w34 = r; d34 = t; }
  w36 = x[3][21];
  d36 = dx[3][21];
  { double r = (w36*w16); tm_lane t = (w16)*d36 + (w36)*d16; w16 = r; d16 = t; }
  { double r = (w34+w16); tm_lane t = d34 + d16; w34 = r; d34 = t; }
  w37 = x[0][2];
  d37 = dx[0][2];
  { double r = (w11*w37); tm_lane t = (w37)*d11 + (w11)*d37; w38 = r; d38 = t; }
  { double r = (w34-w38); tm_lane t = d34 - d38; w34 = r; d34 = t; }
  { double r = (w28*w26); tm_lane t = (w28)*d26; w38 = r; d38 = t; }
  w39 = -0.9009688679024191;
  { double r = (w39*w21); tm_lane t = (w39)*d21; w40 = r; d40 = t; }
  { double r = (w38+w40); tm_lane t = d38 + d40; w41 = r; d41 = t; }
  { double r = (w34*w41); tm_lane t = (w41)*d34 + (w34)*d41; w42 = r; d42 = t; }
  { double r = (w31+w42); tm_lane t = d31 + d42; w31 = r; d31 = t; }
  { double r = fmax(w5,w31); tm_lane t = (w5 >= w31 ? tm_lane_zero : d31); w31 = r; d31 = t; }
  w42 = 1.1111111111111112;
  { double r = pow(w31,w42); tm_lane t = (w31 != 0.0 ? w42*r/w31 : w42*pow(w31,w42-1.0))*d31; w31 = r; d31 = t; }
  { double r = (w2*w31); tm_lane t = (w31)*d2 + (w2)*d31; w43 = r; d43 = t; }
  { double r = (w43*w30); tm_lane t = (w30)*d43 + (w43)*d30; w30 = r; d30 = t; }
  w44 = x[3][39];
  d44 = dx[3][39];
  w45 = x[1][0];
  d45 = dx[1][0];
  w46 = x[1][4];
  d46 = dx[1][4];
  { double r = (w45-w46); tm_lane t = d45 - d46; w47 = r; d47 = t; }
  w48 = x[1][3];
  d48 = dx[1][3];
  { double r = (w11*w48); tm_lane t = (w48)*d11 + (w11)*d48; w49 = r; d49 = t; }
  { double r = (w47+w49); tm_lane t = d47 + d49; w47 = r; d47 = t; }
  w49 = x[1][8];
  d49 = dx[1][8];
  { double r = (w13*w49); tm_lane t = (w49)*d13 + (w13)*d49; w50 = r; d50 = t; }
  { double r = (w47-w50); tm_lane t = d47 - d50; w47 = r; d47 = t; }
  w50 = x[1][7];
  d50 = dx[1][7];
  { double r = (w15*w50); tm_lane t = (w50)*d15 + (w15)*d50; w15 = r; d15 = t; }
  { double r = (w47-w15); tm_lane t = d47 - d15; w47 = r; d47 = t; }
  { double r = (w44*w47); tm_lane t = (w47)*d44 + (w44)*d47; w47 = r; d47 = t; }
  { double r = (w30-w47); tm_lane t = d30 - d47; w30 = r; d30 = t; }
  w47 = -0.4338837391175581;
  { double r = (w47*w21); tm_lane t = (w47)*d21; w51 = r; d51 = t; }
  { double r = (w27+w51); tm_lane t = d27 + d51; w27 = r; d27 = t; }
  { double r = (w10*w27); tm_lane t = (w27)*d10 + (w10)*d27; w52 = r; d52 = t; }
  { double r = (w7+w52); tm_lane t = d7 + d52; w52 = r; d52 = t; }
  { double r = (w40-w38); tm_lane t = d40 - d38; w40 = r; d40 = t; }
  { double r = (w34*w40); tm_lane t = (w40)*d34 + (w34)*d40; w53 = r; d53 = t; }
  { double r = (w52+w53); tm_lane t = d52 + d53; w52 = r; d52 = t; }
  { double r = fmax(w5,w52); tm_lane t = (w5 >= w52 ? tm_lane_zero : d52); w52 = r; d52 = t; }
  { double r = pow(w52,w42); tm_lane t = (w52 != 0.0 ? w42*r/w52 : w42*pow(w52,w42-1.0))*d52; w52 = r; d52 = t; }
  { double r = (w2*w52); tm_lane t = (w52)*d2 + (w2)*d52; w53 = r; d53 = t; }
  { double r = (w53*w27); tm_lane t = (w27)*d53 + (w53)*d27; w27 = r; d27 = t; }
  { double r = (w30+w27); tm_lane t = d30 + d27; w30 = r; d30 = t; }
  w27 = 0.6234898018587335;
  { double r = (w27*w26); tm_lane t = (w27)*d26; w54 = r; d54 = t; }
  w55 = 0.7818314824680298;
  { double r = (w55*w21); tm_lane t = (w55)*d21; w56 = r; d56 = t; }
  { double r = (w54+w56); tm_lane t = d54 + d56; w57 = r; d57 = t; }
  { double r = (w10*w57); tm_lane t = (w57)*d10 + (w10)*d57; w58 = r; d58 = t; }
  { double r = (w7+w58); tm_lane t = d7 + d58; w58 = r; d58 = t; }
  { double r = (w55*w26); tm_lane t = (w55)*d26; w59 = r; d59 = t; }
  w60 = -0.6234898018587335;
  { double r = (w60*w21); tm_lane t = (w60)*d21; w61 = r; d61 = t; }
  { double r = (w59+w61); tm_lane t = d59 + d61; w62 = r; d62 = t; }
  { double r = (w34*w62); tm_lane t = (w62)*d34 + (w34)*d62; w63 = r; d63 = t; }
  { double r = (w58+w63); tm_lane t = d58 + d63; w58 = r; d58 = t; }
  { double r = fmax(w5,w58); tm_lane t = (w5 >= w58 ? tm_lane_zero : d58); w58 = r; d58 = t; }
  { double r = pow(w58,w42); tm_lane t = (w58 != 0.0 ? w42*r/w58 : w42*pow(w58,w42-1.0))*d58; w58 = r; d58 = t; }
  { double r = (w2*w58); tm_lane t = (w58)*d2 + (w2)*d58; w63 = r; d63 = t; }
  { double r = (w63*w57); tm_lane t = (w57)*d63 + (w63)*d57; w57 = r; d57 = t; }
  { double r = (w30+w57); tm_lane t = d30 + d57; w30 = r; d30 = t; }
  w57 = -0.7818314824680298;
  { double r = (w57*w21); tm_lane t = (w57)*d21; w64 = r; d64 = t; }
  { double r = (w54+w64); tm_lane t = d54 + d64; w54 = r; d54 = t; }
  { double r = (w10*w54); tm_lane t = (w54)*d10 + (w10)*d54; w65 = r; d65 = t; }
  { double r = (w7+w65); tm_lane t = d7 + d65; w65 = r; d65 = t; }
  { double r = (w61-w59); tm_lane t = d61 - d59; w61 = r; d61 = t; }
  { double r = (w34*w61); tm_lane t = (w61)*d34 + (w34)*d61; w66 = r; d66 = t; }
  { double r = (w65+w66); tm_lane t = d65 + d66; w65 = r; d65 = t; }
  { double r = fmax(w5,w65); tm_lane t = (w5 >= w65 ? tm_lane_zero : d65); w65 = r; d65 = t; }
  { double r = pow(w65,w42); tm_lane t = (w65 != 0.0 ? w42*r/w65 : w42*pow(w65,w42-1.0))*d65; w65 = r; d65 = t; }
  { double r = (w2*w65); tm_lane t = (w65)*d2 + (w2)*d65; w66 = r; d66 = t; }
  { double r = (w66*w54); tm_lane t = (w54)*d66 + (w66)*d54; w54 = r; d54 = t; }
  { double r = (w30+w54); tm_lane t = d30 + d54; w30 = r; d30 = t; }
  w54 = 0.2225209339563144;
  { double r = (w54*w26); tm_lane t = (w54)*d26; w67 = r; d67 = t; }
  w68 = 0.9749279121818236;
  { double r = (w68*w21); tm_lane t = (w68)*d21; w69 = r; d69 = t; }
  { double r = (w67+w69); tm_lane t = d67 + d69; w70 = r; d70 = t; }
  { double r = (w10*w70); tm_lane t = (w70)*d10 + (w10)*d70; w71 = r; d71 = t; }
  { double r = (w7+w71); tm_lane t = d7 + d71; w71 = r; d71 = t; }
  { double r = (w68*w26); tm_lane t = (w68)*d26; w72 = r; d72 = t; }
  w73 = -0.2225209339563144;
  { double r = (w73*w21); tm_lane t = (w73)*d21; w74 = r; d74 = t; }
  { double r = (w72+w74); tm_lane t = d72 + d74; w75 = r; d75 = t; }
  { double r = (w34*w75); tm_lane t = (w75)*d34 + (w34)*d75; w76 = r; d76 = t; }
  { double r = (w71+w76); tm_lane t = d71 + d76; w71 = r; d71 = t; }
  { double r = fmax(w5,w71); tm_lane t = (w5 >= w71 ? tm_lane_zero : d71); w71 = r; d71 = t; }
  { double r = pow(w71,w42); tm_lane t = (w71 != 0.0 ? w42*r/w71 : w42*pow(w71,w42-1.0))*d71; w71 = r; d71 = t; }
  { double r = (w2*w71); tm_lane t = (w71)*d2 + (w2)*d71; w76 = r; d76 = t; }
  { double r = (w76*w70); tm_lane t = (w70)*d76 + (w76)*d70; w70 = r; d70 = t; }
  { double r = (w30+w70); tm_lane t = d30 + d70; w30 = r; d30 = t; }
  w70 = -0.9749279121818236;
  { double r = (w70*w21); tm_lane t = (w70)*d21; w77 = r; d77 = t; }
  { double r = (w67+w77); tm_lane t = d67 + d77; w67 = r; d67 = t; }
  { double r = (w10*w67); tm_lane t = (w67)*d10 + (w10)*d67; w78 = r; d78 = t; }
  { double r = (w7+w78); tm_lane t = d7 + d78; w78 = r; d78 = t; }
  { double r = (w74-w72); tm_lane t = d74 - d72; w74 = r; d74 = t; }
  { double r = (w34*w74); tm_lane t = (w74)*d34 + (w34)*d74; w79 = r; d79 = t; }
  { double r = (w78+w79); tm_lane t = d78 + d79; w78 = r; d78 = t; }
  { double r = fmax(w5,w78); tm_lane t = (w5 >= w78 ? tm_lane_zero : d78); w78 = r; d78 = t; }
  { double r = pow(w78,w42); tm_lane t = (w78 != 0.0 ? w42*r/w78 : w42*pow(w78,w42-1.0))*d78; w78 = r; d78 = t; }
  { double r = (w2*w78); tm_lane t = (w78)*d2 + (w2)*d78; w79 = r; d79 = t; }
  { double r = (w79*w67); tm_lane t = (w67)*d79 + (w79)*d67; w67 = r; d67 = t; }
  { double r = (w30+w67); tm_lane t = d30 + d67; w30 = r; d30 = t; }
  { double r = (w39*w26); tm_lane t = (w39)*d26; w67 = r; d67 = t; }
  { double r = (w29+w67); tm_lane t = d29 + d67; w29 = r; d29 = t; }
  { double r = (w10*w29); tm_lane t = (w29)*d10 + (w10)*d29; w80 = r; d80 = t; }
  { double r = (w7+w80); tm_lane t = d7 + d80; w80 = r; d80 = t; }
  { double r = (w18*w21); tm_lane t = (w18)*d21; w81 = r; d81 = t; }
  { double r = (w81+w38); tm_lane t = d81 + d38; w82 = r; d82 = t; }
  { double r = (w34*w82); tm_lane t = (w82)*d34 + (w34)*d82; w83 = r; d83 = t; }
  { double r = (w80+w83); tm_lane t = d80 + d83; w80 = r; d80 = t; }
  { double r = fmax(w5,w80); tm_lane t = (w5 >= w80 ? tm_lane_zero : d80); w80 = r; d80 = t; }
  { double r = pow(w80,w42); tm_lane t = (w80 != 0.0 ? w42*r/w80 : w42*pow(w80,w42-1.0))*d80; w80 = r; d80 = t; }
  { double r = (w2*w80); tm_lane t = (w80)*d2 + (w2)*d80; w83 = r; d83 = t; }
  { double r = (w83*w29); tm_lane t = (w29)*d83 + (w83)*d29; w29 = r; d29 = t; }
  { double r = (w30+w29); tm_lane t = d30 + d29; w30 = r; d30 = t; }
  { double r = (w60*w26); tm_lane t = (w60)*d26; w29 = r; d29 = t; }
  { double r = (w56+w29); tm_lane t = d56 + d29; w56 = r; d56 = t; }
  { double r = (w10*w56); tm_lane t = (w56)*d10 + (w10)*d56; w84 = r; d84 = t; }
  { double r = (w7+w84); tm_lane t = d7 + d84; w84 = r; d84 = t; }
  { double r = (w27*w21); tm_lane t = (w27)*d21; w85 = r; d85 = t; }
  { double r = (w85+w59); tm_lane t = d85 + d59; w86 = r; d86 = t; }
  { double r = (w34*w86); tm_lane t = (w86)*d34 + (w34)*d86; w87 = r; d87 = t; }
  { double r = (w84+w87); tm_lane t = d84 + d87; w84 = r; d84 = t; }
  { double r = fmax(w5,w84); tm_lane t = (w5 >= w84 ? tm_lane_zero : d84); w84 = r; d84 = t; }
  { double r = pow(w84,w42); tm_lane t = (w84 != 0.0 ? w42*r/w84 : w42*pow(w84,w42-1.0))*d84; w84 = r; d84 = t; }
  { double r = (w2*w84); tm_lane t = (w84)*d2 + (w2)*d84; w87 = r; d87 = t; }
  { double r = (w87*w56); tm_lane t = (w56)*d87 + (w87)*d56; w56 = r; d56 = t; }
  { double r = (w30+w56); tm_lane t = d30 + d56; w30 = r; d30 = t; }
  { double r = (w73*w26); tm_lane t = (w73)*d26; w56 = r; d56 = t; }
  { double r = (w69+w56); tm_lane t = d69 + d56; w69 = r; d69 = t; }
  { double r = (w10*w69); tm_lane t = (w69)*d10 + (w10)*d69; w88 = r; d88 = t; }
  { double r = (w7+w88); tm_lane t = d7 + d88; w88 = r; d88 = t; }
  { double r = (w54*w21); tm_lane t = (w54)*d21; w89 = r; d89 = t; }
  { double r = (w89+w72); tm_lane t = d89 + d72; w90 = r; d90 = t; }
  { double r = (w34*w90); tm_lane t = (w90)*d34 + (w34)*d90; w91 = r; d91 = t; }
  { double r = (w88+w91); tm_lane t = d88 + d91; w88 = r; d88 = t; }
  { double r = fmax(w5,w88); tm_lane t = (w5 >= w88 ? tm_lane_zero : d88); w88 = r; d88 = t; }
  { double r = pow(w88,w42); tm_lane t = (w88 != 0.0 ? w42*r/w88 : w42*pow(w88,w42-1.0))*d88; w88 = r; d88 = t; }
  { double r = (w2*w88); tm_lane t = (w88)*d2 + (w2)*d88; w91 = r; d91 = t; }
  { double r = (w91*w69); tm_lane t = (w69)*d91 + (w91)*d69; w69 = r; d69 = t; }
  { double r = (w30+w69); tm_lane t = d30 + d69; w30 = r; d30 = t; }
  { double r = (w67+w51); tm_lane t = d67 + d51; w67 = r; d67 = t; }
  { double r = (w10*w67); tm_lane t = (w67)*d10 + (w10)*d67; w51 = r; d51 = t; }
  { double r = (w7+w51); tm_lane t = d7 + d51; w51 = r; d51 = t; }
  { double r = (w81-w38); tm_lane t = d81 - d38; w81 = r; d81 = t; }
  { double r = (w34*w81); tm_lane t = (w81)*d34 + (w34)*d81; w38 = r; d38 = t; }
  { double r = (w51+w38); tm_lane t = d51 + d38; w51 = r; d51 = t; }
  { double r = fmax(w5,w51); tm_lane t = (w5 >= w51 ? tm_lane_zero : d51); w51 = r; d51 = t; }
  { double r = pow(w51,w42); tm_lane t = (w51 != 0.0 ? w42*r/w51 : w42*pow(w51,w42-1.0))*d51; w51 = r; d51 = t; }
  { double r = (w2*w51); tm_lane t = (w51)*d2 + (w2)*d51; w38 = r; d38 = t; }
  { double r = (w38*w67); tm_lane t = (w67)*d38 + (w38)*d67; w67 = r; d67 = t; }
  { double r = (w30+w67); tm_lane t = d30 + d67; w30 = r; d30 = t; }
  { double r = (w29+w64); tm_lane t = d29 + d64; w29 = r; d29 = t; }
  { double r = (w10*w29); tm_lane t = (w29)*d10 + (w10)*d29; w64 = r; d64 = t; }
  { double r = (w7+w64); tm_lane t = d7 + d64; w64 = r; d64 = t; }
  { double r = (w85-w59); tm_lane t = d85 - d59; w85 = r; d85 = t; }
  { double r = (w34*w85); tm_lane t = (w85)*d34 + (w34)*d85; w59 = r; d59 = t; }
  { double r = (w64+w59); tm_lane t = d64 + d59; w64 = r; d64 = t; }
  { double r = fmax(w5,w64); tm_lane t = (w5 >= w64 ? tm_lane_zero : d64); w64 = r; d64 = t; }
  { double r = pow(w64,w42); tm_lane t = (w64 != 0.0 ? w42*r/w64 : w42*pow(w64,w42-1.0))*d64; w64 = r; d64 = t; }
  { double r = (w2*w64); tm_lane t = (w64)*d2 + (w2)*d64; w59 = r; d59 = t; }
  { double r = (w59*w29); tm_lane t = (w29)*d59 + (w59)*d29; w29 = r; d29 = t; }
  { double r = (w30+w29); tm_lane t = d30 + d29; w30 = r; d30 = t; }
  { double r = (w56+w77); tm_lane t = d56 + d77; w56 = r; d56 = t; }
  { double r = (w10*w56); tm_lane t = (w56)*d10 + (w10)*d56; w77 = r; d77 = t; }
  { double r = (w7+w77); tm_lane t = d7 + d77; w77 = r; d77 = t; }
  { double r = (w89-w72); tm_lane t = d89 - d72; w89 = r; d89 = t; }
  { double r = (w34*w89); tm_lane t = (w89)*d34 + (w34)*d89; w72 = r; d72 = t; }
  { double r = (w77+w72); tm_lane t = d77 + d72; w77 = r; d77 = t; }
  { double r = fmax(w5,w77); tm_lane t = (w5 >= w77 ? tm_lane_zero : d77); w77 = r; d77 = t; }
  { double r = pow(w77,w42); tm_lane t = (w77 != 0.0 ? w42*r/w77 : w42*pow(w77,w42-1.0))*d77; w77 = r; d77 = t; }
  { double r = (w2*w77); tm_lane t = (w77)*d2 + (w2)*d77; w72 = r; d72 = t; }
  { double r = (w72*w56); tm_lane t = (w56)*d72 + (w72)*d56; w56 = r; d56 = t; }
  { double r = (w30+w56); tm_lane t = d30 + d56; w30 = r; d30 = t; }
  { double r = (w10*w26); tm_lane t = (w26)*d10 + (w10)*d26; w56 = r; d56 = t; }
  { double r = (w7+w56); tm_lane t = d7 + d56; w29 = r; d29 = t; }
  { double r = (w34*w21); tm_lane t = (w21)*d34 + (w34)*d21; w67 = r; d67 = t; }
  { double r = (w29-w67); tm_lane t = d29 - d67; w29 = r; d29 = t; }
  { double r = fmax(w5,w29); tm_lane t = (w5 >= w29 ? tm_lane_zero : d29); w29 = r; d29 = t; }
  { double r = pow(w29,w42); tm_lane t = (w29 != 0.0 ? w42*r/w29 : w42*pow(w29,w42-1.0))*d29; w29 = r; d29 = t; }
  { double r = (w2*w29); tm_lane t = (w29)*d2 + (w2)*d29; w69 = r; d69 = t; }
  { double r = (w69*w26); tm_lane t = (w26)*d69 + (w69)*d26; w69 = r; d69 = t; }
  { double r = (w30+w69); tm_lane t = d30 + d69; w30 = r; d30 = t; }
  w69 = 0.46293735614364523;
  { double r = (w69*w1); tm_lane t = (w69)*d1; w92 = r; d92 = t; }
  { double r = (w92*w3); tm_lane t = (w3)*d92 + (w92)*d3; w92 = r; d92 = t; }
  { double r = (w7+w67); tm_lane t = d7 + d67; w7 = r; d7 = t; }
  { double r = (w7-w56); tm_lane t = d7 - d56; w7 = r; d7 = t; }
  { double r = fmax(w5,w7); tm_lane t = (w5 >= w7 ? tm_lane_zero : d7); w7 = r; d7 = t; }
  { double r = pow(w7,w42); tm_lane t = (w7 != 0.0 ? w42*r/w7 : w42*pow(w7,w42-1.0))*d7; w7 = r; d7 = t; }
  { double r = (w92*w7); tm_lane t = (w7)*d92 + (w92)*d7; w56 = r; d56 = t; }
  { double r = (w56*w26); tm_lane t = (w26)*d56 + (w56)*d26; w26 = r; d26 = t; }
  { double r = (w30+w26); tm_lane t = d30 + d26; w30 = r; d30 = t; }
  y[0][0] = w30;
  dy[0][0] = d30;
  { double r = (w43*w41); tm_lane t = (w41)*d43 + (w43)*d41; w43 = r; d43 = t; }
  w41 = x[1][1];
  d41 = dx[1][1];
  w30 = x[1][5];
  d30 = dx[1][5];
  { double r = (w41-w30); tm_lane t = d41 - d30; w26 = r; d26 = t; }
  w67 = x[1][6];
  d67 = dx[1][6];
  { double r = (w13*w67); tm_lane t = (w67)*d13 + (w13)*d67; w3 = r; d3 = t; }
  { double r = (w26+w3); tm_lane t = d26 + d3; w26 = r; d26 = t; }
  { double r = (w36*w50); tm_lane t = (w50)*d36 + (w36)*d50; w36 = r; d36 = t; }
  { double r = (w26+w36); tm_lane t = d26 + d36; w26 = r; d26 = t; }
  w50 = x[1][2];
  d50 = dx[1][2];
  { double r = (w11*w50); tm_lane t = (w50)*d11 + (w11)*d50; w3 = r; d3 = t; }
  { double r = (w26-w3); tm_lane t = d26 - d3; w26 = r; d26 = t; }
  { double r = (w44*w26); tm_lane t = (w26)*d44 + (w44)*d26; w44 = r; d44 = t; }
  { double r = (w43-w44); tm_lane t = d43 - d44; w43 = r; d43 = t; }
  { double r = (w53*w40); tm_lane t = (w40)*d53 + (w53)*d40; w53 = r; d53 = t; }
  { double r = (w43+w53); tm_lane t = d43 + d53; w43 = r; d43 = t; }
  { double r = (w63*w62); tm_lane t = (w62)*d63 + (w63)*d62; w63 = r; d63 = t; }
  { double r = (w43+w63); tm_lane t = d43 + d63; w43 = r; d43 = t; }
  { double r = (w66*w61); tm_lane t = (w61)*d66 + (w66)*d61; w66 = r; d66 = t; }
  { double r = (w43+w66); tm_lane t = d43 + d66; w43 = r; d43 = t; }
  { double r = (w76*w75); tm_lane t = (w75)*d76 + (w76)*d75; w76 = r; d76 = t; }
  { double r = (w43+w76); tm_lane t = d43 + d76; w43 = r; d43 = t; }
  { double r = (w79*w74); tm_lane t = (w74)*d79 + (w79)*d74; w79 = r; d79 = t; }
  { double r = (w43+w79); tm_lane t = d43 + d79; w43 = r; d43 = t; }
  { double r = (w83*w82); tm_lane t = (w82)*d83 + (w83)*d82; w83 = r; d83 = t; }
  { double r = (w43+w83); tm_lane t = d43 + d83; w43 = r; d43 = t; }
  { double r = (w87*w86); tm_lane t = (w86)*d87 + (w87)*d86; w87 = r; d87 = t; }
  { double r = (w43+w87); tm_lane t = d43 + d87; w43 = r; d43 = t; }
  { double r = (w91*w90); tm_lane t = (w90)*d91 + (w91)*d90; w91 = r; d91 = t; }
  { double r = (w43+w91); tm_lane t = d43 + d91; w43 = r; d43 = t; }
  { double r = (w38*w81); tm_lane t = (w81)*d38 + (w38)*d81; w38 = r; d38 = t; }
  { double r = (w43+w38); tm_lane t = d43 + d38; w43 = r; d43 = t; }
  { double r = (w59*w85); tm_lane t = (w85)*d59 + (w59)*d85; w59 = r; d59 = t; }
  { double r = (w43+w59); tm_lane t = d43 + d59; w43 = r; d43 = t; }
  { double r = (w72*w89); tm_lane t = (w89)*d72 + (w72)*d89; w72 = r; d72 = t; }
  { double r = (w43+w72); tm_lane t = d43 + d72; w43 = r; d43 = t; }
  { double r = (w2*w7); tm_lane t = (w7)*d2 + (w2)*d7; w2 = r; d2 = t; }
  { double r = (w2*w21); tm_lane t = (w21)*d2 + (w2)*d21; w2 = r; d2 = t; }
  { double r = (w43+w2); tm_lane t = d43 + d2; w43 = r; d43 = t; }
  { double r = (w92*w29); tm_lane t = (w29)*d92 + (w92)*d29; w29 = r; d29 = t; }
  { double r = (w29*w21); tm_lane t = (w21)*d29 + (w29)*d21; w21 = r; d21 = t; }
  { double r = (w43+w21); tm_lane t = d43 + d21; w43 = r; d43 = t; }
  y[0][1] = w43;
  dy[0][1] = d43;
  y[0][2] = w29;
  dy[0][2] = d29;
  { double r = (w92*w31); tm_lane t = (w31)*d92 + (w92)*d31; w31 = r; d31 = t; }
  y[0][3] = w31;
  dy[0][3] = d31;
  { double r = (w92*w58); tm_lane t = (w58)*d92 + (w92)*d58; w58 = r; d58 = t; }
  y[0][4] = w58;
  dy[0][4] = d58;
  { double r = (w92*w71); tm_lane t = (w71)*d92 + (w92)*d71; w71 = r; d71 = t; }
  y[0][5] = w71;
  dy[0][5] = d71;
  { double r = (w92*w88); tm_lane t = (w88)*d92 + (w92)*d88; w88 = r; d88 = t; }
  y[0][6] = w88;
  dy[0][6] = d88;
  { double r = (w92*w84); tm_lane t = (w84)*d92 + (w92)*d84; w84 = r; d84 = t; }
  y[0][7] = w84;
  dy[0][7] = d84;
  { double r = (w92*w80); tm_lane t = (w80)*d92 + (w92)*d80; w80 = r; d80 = t; }
  y[0][8] = w80;
  dy[0][8] = d80;
  y[0][9] = w56;
  dy[0][9] = d56;
  { double r = (w92*w51); tm_lane t = (w51)*d92 + (w92)*d51; w51 = r; d51 = t; }
  y[0][10] = w51;
  dy[0][10] = d51;
  { double r = (w92*w64); tm_lane t = (w64)*d92 + (w92)*d64; w64 = r; d64 = t; }
  y[0][11] = w64;
  dy[0][11] = d64;
  { double r = (w92*w77); tm_lane t = (w77)*d92 + (w92)*d77; w77 = r; d77 = t; }
  y[0][12] = w77;
  dy[0][12] = d77;
  { double r = (w92*w78); tm_lane t = (w78)*d92 + (w92)*d78; w78 = r; d78 = t; }
  y[0][13] = w78;
  dy[0][13] = d78;
  { double r = (w92*w65); tm_lane t = (w65)*d92 + (w92)*d65; w65 = r; d65 = t; }
  y[0][14] = w65;
  dy[0][14] = d65;
  { double r = (w92*w52); tm_lane t = (w52)*d92 + (w92)*d52; w92 = r; d92 = t; }
  y[0][15] = w92;
  dy[0][15] = d92;
  w52 = 0.125;
  { double r = (w52*w25); tm_lane t = (w52)*d25; w25 = r; d25 = t; }
  w43 = x[3][38];
  d43 = dx[3][38];
  { double r = (w25*w43); tm_lane t = (w43)*d25 + (w25)*d43; w25 = r; d25 = t; }
  { double r = (w20*w20); tm_lane t = (2.*w20)*d20; w43 = r; d43 = t; }
  { double r = (w25*w43); tm_lane t = (w43)*d25 + (w25)*d43; w25 = r; d25 = t; }
  { double r = (w24*w24); tm_lane t = (2.*w24)*d24; w43 = r; d43 = t; }
  { double r = (w25*w43); tm_lane t = (w43)*d25 + (w25)*d43; w25 = r; d25 = t; }
  { double r = (w29+w25); tm_lane t = d29 + d25; w29 = r; d29 = t; }
  y[0][16] = w29;
  dy[0][16] = d29;
  { double r = (w31+w25); tm_lane t = d31 + d25; w31 = r; d31 = t; }
  y[0][17] = w31;
  dy[0][17] = d31;
  { double r = (w58+w25); tm_lane t = d58 + d25; w58 = r; d58 = t; }
  y[0][18] = w58;
  dy[0][18] = d58;
  { double r = (w71+w25); tm_lane t = d71 + d25; w71 = r; d71 = t; }
  y[0][19] = w71;
  dy[0][19] = d71;
  { double r = (w88+w25); tm_lane t = d88 + d25; w88 = r; d88 = t; }
  y[0][20] = w88;
  dy[0][20] = d88;
  { double r = (w84+w25); tm_lane t = d84 + d25; w84 = r; d84 = t; }
  y[0][21] = w84;
  dy[0][21] = d84;
  { double r = (w80+w25); tm_lane t = d80 + d25; w80 = r; d80 = t; }
  y[0][22] = w80;
  dy[0][22] = d80;
  { double r = (w56+w25); tm_lane t = d56 + d25; w56 = r; d56 = t; }
  y[0][23] = w56;
  dy[0][23] = d56;
  { double r = (w51+w25); tm_lane t = d51 + d25; w51 = r; d51 = t; }
  y[0][24] = w51;
  dy[0][24] = d51;
  { double r = (w64+w25); tm_lane t = d64 + d25; w64 = r; d64 = t; }
  y[0][25] = w64;
  dy[0][25] = d64;
  { double r = (w77+w25); tm_lane t = d77 + d25; w77 = r; d77 = t; }
  y[0][26] = w77;
  dy[0][26] = d77;
  { double r = (w78+w25); tm_lane t = d78 + d25; w78 = r; d78 = t; }
  y[0][27] = w78;
  dy[0][27] = d78;
  { double r = (w65+w25); tm_lane t = d65 + d25; w65 = r; d65 = t; }
  y[0][28] = w65;
  dy[0][28] = d65;
  { double r = (w92+w25); tm_lane t = d92 + d25; w92 = r; d92 = t; }
  y[0][29] = w92;
  dy[0][29] = d92;
  { double r = (w6*w20); tm_lane t = (w6)*d20; w92 = r; d92 = t; }
  { double r = (w92*w22); tm_lane t = (w22)*d92; w92 = r; d92 = t; }
  { double r = (w92*w24); tm_lane t = (w24)*d92 + (w92)*d24; w92 = r; d92 = t; }
  y[0][30] = w92;
  dy[0][30] = d92;
  w24 = 0.4487989505128276;
  { double r = (w24+w92); tm_lane t = d92; w25 = r; d25 = t; }
  y[0][31] = w25;
  dy[0][31] = d25;
  w25 = 0.8975979010256552;
  { double r = (w25+w92); tm_lane t = d92; w65 = r; d65 = t; }
  y[0][32] = w65;
  dy[0][32] = d65;
  w65 = 1.3463968515384828;
  { double r = (w65+w92); tm_lane t = d92; w78 = r; d78 = t; }
  y[0][33] = w78;
  dy[0][33] = d78;
  w78 = 1.7951958020513104;
  { double r = (w78+w92); tm_lane t = d92; w77 = r; d77 = t; }
  y[0][34] = w77;
  dy[0][34] = d77;
  w77 = 2.243994752564138;
  { double r = (w77+w92); tm_lane t = d92; w64 = r; d64 = t; }
  y[0][35] = w64;
  dy[0][35] = d64;
  w64 = 2.6927937030769655;
  { double r = (w64+w92); tm_lane t = d92; w51 = r; d51 = t; }
  y[0][36] = w51;
  dy[0][36] = d51;
  w51 = 3.141592653589793;
  { double r = (w51+w92); tm_lane t = d92; w56 = r; d56 = t; }
  y[0][37] = w56;
  dy[0][37] = d56;
  w56 = 3.5903916041026207;
  { double r = (w56+w92); tm_lane t = d92; w80 = r; d80 = t; }
  y[0][38] = w80;
  dy[0][38] = d80;
  w80 = 4.039190554615448;
  { double r = (w80+w92); tm_lane t = d92; w84 = r; d84 = t; }
  y[0][39] = w84;
  dy[0][39] = d84;
  w84 = 4.487989505128276;
  { double r = (w84+w92); tm_lane t = d92; w88 = r; d88 = t; }
  y[0][40] = w88;
  dy[0][40] = d88;
  w88 = 4.9367884556411035;
  { double r = (w88+w92); tm_lane t = d92; w71 = r; d71 = t; }
  y[0][41] = w71;
  dy[0][41] = d71;
  w71 = 5.385587406153931;
  { double r = (w71+w92); tm_lane t = d92; w58 = r; d58 = t; }
  y[0][42] = w58;
  dy[0][42] = d58;
  w58 = 5.834386356666759;
  { double r = (w58+w92); tm_lane t = d92; w92 = r; d92 = t; }
  y[0][43] = w92;
  dy[0][43] = d92;
  { double r = (w0*w1); tm_lane t = (w0)*d1; w0 = r; d0 = t; }
  w92 = x[3][43];
  d92 = dx[3][43];
  { double r = pow(w92,w4); tm_lane t = (w92 != 0.0 ? w4*r/w92 : w4*pow(w92,w4-1.0))*d92; w92 = r; d92 = t; }
  { double r = (w0*w92); tm_lane t = (w92)*d0 + (w0)*d92; w0 = r; d0 = t; }
  w4 = x[3][40];
  d4 = dx[3][40];
  { double r = (w6*w4); tm_lane t = (w6)*d4; w4 = r; d4 = t; }
  { double r = (w8-w9); tm_lane t = d8 - d9; w31 = r; d31 = t; }
  w29 = x[3][4];
  d29 = dx[3][4];
  { double r = (w29-w13); tm_lane t = d29 - d13; w43 = r; d43 = t; }
  { double r = (w14*w43); tm_lane t = (w43)*d14 + (w14)*d43; w21 = r; d21 = t; }
  { double r = (w31+w21); tm_lane t = d31 + d21; w31 = r; d31 = t; }
  { double r = (w31-w17); tm_lane t = d31 - d17; w31 = r; d31 = t; }
  { double r = (w29-w11); tm_lane t = d29 - d11; w21 = r; d21 = t; }
  { double r = (w12*w21); tm_lane t = (w21)*d12 + (w12)*d21; w2 = r; d2 = t; }
  { double r = (w31-w2); tm_lane t = d31 - d2; w31 = r; d31 = t; }
  { double r = (w19*w20); tm_lane t = (w19)*d20; w2 = r; d2 = t; }
  { double r = (w2*w22); tm_lane t = (w22)*d2; w2 = r; d2 = t; }
  w7 = x[3][41];
  d7 = dx[3][41];
  w72 = x[3][42];
  d72 = dx[3][42];
  { double r = (w7/w72); tm_lane t = (d7 - r*d72)/w72; w7 = r; d7 = t; }
  { double r = (w23-w7); tm_lane t = -d7; w7 = r; d7 = t; }
  { double r = (w2*w7); tm_lane t = (w7)*d2 + (w2)*d7; w2 = r; d2 = t; }
  { double r = cos(w2); tm_lane t = (-sin(w2))*d2; w89 = r; d89 = t; }
  { double r = (w18*w89); tm_lane t = (w18)*d89; w59 = r; d59 = t; }
  { double r = sin(w2); tm_lane t = cos(w2)*d2; w2 = r; d2 = t; }
  { double r = (w28*w2); tm_lane t = (w28)*d2; w85 = r; d85 = t; }
  { double r = (w59+w85); tm_lane t = d59 + d85; w38 = r; d38 = t; }
  { double r = (w31*w38); tm_lane t = (w38)*d31 + (w31)*d38; w81 = r; d81 = t; }
  { double r = (w4+w81); tm_lane t = d4 + d81; w81 = r; d81 = t; }
  { double r = (w32-w33); tm_lane t = d32 - d33; w91 = r; d91 = t; }
  { double r = (w91+w16); tm_lane t = d91 + d16; w91 = r; d91 = t; }
  { double r = (w37*w21); tm_lane t = (w21)*d37 + (w37)*d21; w90 = r; d90 = t; }
  { double r = (w91+w90); tm_lane t = d91 + d90; w91 = r; d91 = t; }
  { double r = (w35*w43); tm_lane t = (w43)*d35 + (w35)*d43; w90 = r; d90 = t; }
  { double r = (w91-w90); tm_lane t = d91 - d90; w91 = r; d91 = t; }
  { double r = (w28*w89); tm_lane t = (w28)*d89; w28 = r; d28 = t; }
  { double r = (w39*w2); tm_lane t = (w39)*d2; w90 = r; d90 = t; }
  { double r = (w28+w90); tm_lane t = d28 + d90; w87 = r; d87 = t; }
  { double r = (w91*w87); tm_lane t = (w87)*d91 + (w91)*d87; w86 = r; d86 = t; }
  { double r = (w81+w86); tm_lane t = d81 + d86; w81 = r; d81 = t; }
  { double r = fmax(w5,w81); tm_lane t = (w5 >= w81 ? tm_lane_zero : d81); w81 = r; d81 = t; }
  { double r = pow(w81,w42); tm_lane t = (w81 != 0.0 ? w42*r/w81 : w42*pow(w81,w42-1.0))*d81; w81 = r; d81 = t; }
  { double r = (w0*w81); tm_lane t = (w81)*d0 + (w0)*d81; w86 = r; d86 = t; }
  { double r = (w86*w38); tm_lane t = (w38)*d86 + (w86)*d38; w38 = r; d38 = t; }
  w83 = x[3][45];
  d83 = dx[3][45];
  { double r = (w45-w46); tm_lane t = d45 - d46; w46 = r; d46 = t; }
  { double r = (w49*w43); tm_lane t = (w43)*d49 + (w49)*d43; w49 = r; d49 = t; }
  { double r = (w46+w49); tm_lane t = d46 + d49; w46 = r; d46 = t; }
  { double r = (w46-w15); tm_lane t = d46 - d15; w46 = r; d46 = t; }
  { double r = (w48*w21); tm_lane t = (w21)*d48 + (w48)*d21; w15 = r; d15 = t; }
  { double r = (w46-w15); tm_lane t = d46 - d15; w46 = r; d46 = t; }
  { double r = (w83*w46); tm_lane t = (w46)*d83 + (w83)*d46; w46 = r; d46 = t; }
  { double r = (w38-w46); tm_lane t = d38 - d46; w38 = r; d38 = t; }
  { double r = (w47*w2); tm_lane t = (w47)*d2; w47 = r; d47 = t; }
  { double r = (w59+w47); tm_lane t = d59 + d47; w59 = r; d59 = t; }
  { double r = (w31*w59); tm_lane t = (w59)*d31 + (w31)*d59; w46 = r; d46 = t; }
  { double r = (w4+w46); tm_lane t = d4 + d46; w46 = r; d46 = t; }
  { double r = (w90-w28); tm_lane t = d90 - d28; w90 = r; d90 = t; }
  { double r = (w91*w90); tm_lane t = (w90)*d91 + (w91)*d90; w15 = r; d15 = t; }
  { double r = (w46+w15); tm_lane t = d46 + d15; w46 = r; d46 = t; }
  { double r = fmax(w5,w46); tm_lane t = (w5 >= w46 ? tm_lane_zero : d46); w46 = r; d46 = t; }
  { double r = pow(w46,w42); tm_lane t = (w46 != 0.0 ? w42*r/w46 : w42*pow(w46,w42-1.0))*d46; w46 = r; d46 = t; }
  { double r = (w0*w46); tm_lane t = (w46)*d0 + (w0)*d46; w15 = r; d15 = t; }
  { double r = (w15*w59); tm_lane t = (w59)*d15 + (w15)*d59; w59 = r; d59 = t; }
  { double r = (w38+w59); tm_lane t = d38 + d59; w38 = r; d38 = t; }
  { double r = (w27*w89); tm_lane t = (w27)*d89; w59 = r; d59 = t; }
  { double r = (w55*w2); tm_lane t = (w55)*d2; w49 = r; d49 = t; }
  { double r = (w59+w49); tm_lane t = d59 + d49; w82 = r; d82 = t; }
  { double r = (w31*w82); tm_lane t = (w82)*d31 + (w31)*d82; w79 = r; d79 = t; }
  { double r = (w4+w79); tm_lane t = d4 + d79; w79 = r; d79 = t; }
  { double r = (w55*w89); tm_lane t = (w55)*d89; w55 = r; d55 = t; }
  { double r = (w60*w2); tm_lane t = (w60)*d2; w74 = r; d74 = t; }
  { double r = (w55+w74); tm_lane t = d55 + d74; w76 = r; d76 = t; }
  { double r = (w91*w76); tm_lane t = (w76)*d91 + (w91)*d76; w75 = r; d75 = t; }
  { double r = (w79+w75); tm_lane t = d79 + d75; w79 = r; d79 = t; }
  { double r = fmax(w5,w79); tm_lane t = (w5 >= w79 ? tm_lane_zero : d79); w79 = r; d79 = t; }
  { double r = pow(w79,w42); tm_lane t = (w79 != 0.0 ? w42*r/w79 : w42*pow(w79,w42-1.0))*d79; w79 = r; d79 = t; }
  { double r = (w0*w79); tm_lane t = (w79)*d0 + (w0)*d79; w75 = r; d75 = t; }
  { double r = (w75*w82); tm_lane t = (w82)*d75 + (w75)*d82; w82 = r; d82 = t; }
  { double r = (w38+w82); tm_lane t = d38 + d82; w38 = r; d38 = t; }
  { double r = (w57*w2); tm_lane t = (w57)*d2; w57 = r; d57 = t; }
  { double r = (w59+w57); tm_lane t = d59 + d57; w59 = r; d59 = t; }
  { double r = (w31*w59); tm_lane t = (w59)*d31 + (w31)*d59; w82 = r; d82 = t; }
  { double r = (w4+w82); tm_lane t = d4 + d82; w82 = r; d82 = t; }
  { double r = (w74-w55); tm_lane t = d74 - d55; w74 = r; d74 = t; }
  { double r = (w91*w74); tm_lane t = (w74)*d91 + (w91)*d74; w66 = r; d66 = t; }
  { double r = (w82+w66); tm_lane t = d82 + d66; w82 = r; d82 = t; }
  { double r = fmax(w5,w82); tm_lane t = (w5 >= w82 ? tm_lane_zero : d82); w82 = r; d82 = t; }
  { double r = pow(w82,w42); tm_lane t = (w82 != 0.0 ? w42*r/w82 : w42*pow(w82,w42-1.0))*d82; w82 = r; d82 = t; }
  { double r = (w0*w82); tm_lane t = (w82)*d0 + (w0)*d82; w66 = r; d66 = t; }
  { double r = (w66*w59); tm_lane t = (w59)*d66 + (w66)*d59; w59 = r; d59 = t; }
  { double r = (w38+w59); tm_lane t = d38 + d59; w38 = r; d38 = t; }
  { double r = (w54*w89); tm_lane t = (w54)*d89; w59 = r; d59 = t; }
  { double r = (w68*w2); tm_lane t = (w68)*d2; w61 = r; d61 = t; }
  { double r = (w59+w61); tm_lane t = d59 + d61; w63 = r; d63 = t; }
  { double r = (w31*w63); tm_lane t = (w63)*d31 + (w31)*d63; w62 = r; d62 = t; }
  { double r = (w4+w62); tm_lane t = d4 + d62; w62 = r; d62 = t; }
  { double r = (w68*w89); tm_lane t = (w68)*d89; w68 = r; d68 = t; }
  { double r = (w73*w2); tm_lane t = (w73)*d2; w53 = r; d53 = t; }
  { double r = (w68+w53); tm_lane t = d68 + d53; w40 = r; d40 = t; }
  { double r = (w91*w40); tm_lane t = (w40)*d91 + (w91)*d40; w44 = r; d44 = t; }
  { double r = (w62+w44); tm_lane t = d62 + d44; w62 = r; d62 = t; }
  { double r = fmax(w5,w62); tm_lane t = (w5 >= w62 ? tm_lane_zero : d62); w62 = r; d62 = t; }
  { double r = pow(w62,w42); tm_lane t = (w62 != 0.0 ? w42*r/w62 : w42*pow(w62,w42-1.0))*d62; w62 = r; d62 = t; }
  { double r = (w0*w62); tm_lane t = (w62)*d0 + (w0)*d62; w44 = r; d44 = t; }
  { double r = (w44*w63); tm_lane t = (w63)*d44 + (w44)*d63; w63 = r; d63 = t; }
  { double r = (w38+w63); tm_lane t = d38 + d63; w38 = r; d38 = t; }
  { double r = (w70*w2); tm_lane t = (w70)*d2; w70 = r; d70 = t; }
  { double r = (w59+w70); tm_lane t = d59 + d70; w59 = r; d59 = t; }
  { double r = (w31*w59); tm_lane t = (w59)*d31 + (w31)*d59; w63 = r; d63 = t; }
  { double r = (w4+w63); tm_lane t = d4 + d63; w63 = r; d63 = t; }
  { double r = (w53-w68); tm_lane t = d53 - d68; w53 = r; d53 = t; }
  { double r = (w91*w53); tm_lane t = (w53)*d91 + (w91)*d53; w26 = r; d26 = t; }
  { double r = (w63+w26); tm_lane t = d63 + d26; w63 = r; d63 = t; }
  { double r = fmax(w5,w63); tm_lane t = (w5 >= w63 ? tm_lane_zero : d63); w63 = r; d63 = t; }
  { double r = pow(w63,w42); tm_lane t = (w63 != 0.0 ? w42*r/w63 : w42*pow(w63,w42-1.0))*d63; w63 = r; d63 = t; }
  { double r = (w0*w63); tm_lane t = (w63)*d0 + (w0)*d63; w26 = r; d26 = t; }
  { double r = (w26*w59); tm_lane t = (w59)*d26 + (w26)*d59; w59 = r; d59 = t; }
  { double r = (w38+w59); tm_lane t = d38 + d59; w38 = r; d38 = t; }
  { double r = (w39*w89); tm_lane t = (w39)*d89; w39 = r; d39 = t; }
  { double r = (w85+w39); tm_lane t = d85 + d39; w85 = r; d85 = t; }
  { double r = (w31*w85); tm_lane t = (w85)*d31 + (w31)*d85; w59 = r; d59 = t; }
  { double r = (w4+w59); tm_lane t = d4 + d59; w59 = r; d59 = t; }
  { double r = (w18*w2); tm_lane t = (w18)*d2; w18 = r; d18 = t; }
  { double r = (w18+w28); tm_lane t = d18 + d28; w3 = r; d3 = t; }
  { double r = (w91*w3); tm_lane t = (w3)*d91 + (w91)*d3; w93 = r; d93 = t; }
  { double r = (w59+w93); tm_lane t = d59 + d93; w59 = r; d59 = t; }
  { double r = fmax(w5,w59); tm_lane t = (w5 >= w59 ? tm_lane_zero : d59); w59 = r; d59 = t; }
  { double r = pow(w59,w42); tm_lane t = (w59 != 0.0 ? w42*r/w59 : w42*pow(w59,w42-1.0))*d59; w59 = r; d59 = t; }
  { double r = (w0*w59); tm_lane t = (w59)*d0 + (w0)*d59; w93 = r; d93 = t; }
  { double r = (w93*w85); tm_lane t = (w85)*d93 + (w93)*d85; w85 = r; d85 = t; }
  { double r = (w38+w85); tm_lane t = d38 + d85; w38 = r; d38 = t; }
  { double r = (w60*w89); tm_lane t = (w60)*d89; w60 = r; d60 = t; }
  { double r = (w49+w60); tm_lane t = d49 + d60; w49 = r; d49 = t; }
  { double r = (w31*w49); tm_lane t = (w49)*d31 + (w31)*d49; w85 = r; d85 = t; }
  { double r = (w4+w85); tm_lane t = d4 + d85; w85 = r; d85 = t; }
  { double r = (w27*w2); tm_lane t = (w27)*d2; w27 = r; d27 = t; }
  { double r = (w27+w55); tm_lane t = d27 + d55; w94 = r; d94 = t; }
  { double r = (w91*w94); tm_lane t = (w94)*d91 + (w91)*d94; w95 = r; d95 = t; }
  { double r = (w85+w95); tm_lane t = d85 + d95; w85 = r; d85 = t; }
  { double r = fmax(w5,w85); tm_lane t = (w5 >= w85 ? tm_lane_zero : d85); w85 = r; d85 = t; }
  { double r = pow(w85,w42); tm_lane t = (w85 != 0.0 ? w42*r/w85 : w42*pow(w85,w42-1.0))*d85; w85 = r; d85 = t; }
  { double r = (w0*w85); tm_lane t = (w85)*d0 + (w0)*d85; w95 = r; d95 = t; }
  { double r = (w95*w49); tm_lane t = (w49)*d95 + (w95)*d49; w49 = r; d49 = t; }
  { double r = (w38+w49); tm_lane t = d38 + d49; w38 = r; d38 = t; }
  { double r = (w73*w89); tm_lane t = (w73)*d89; w73 = r; d73 = t; }
  { double r = (w61+w73); tm_lane t = d61 + d73; w61 = r; d61 = t; }
  { double r = (w31*w61); tm_lane t = (w61)*d31 + (w31)*d61; w49 = r; d49 = t; }
  { double r = (w4+w49); tm_lane t = d4 + d49; w49 = r; d49 = t; }
  { double r = (w54*w2); tm_lane t = (w54)*d2; w54 = r; d54 = t; }
  { double r = (w54+w68); tm_lane t = d54 + d68; w96 = r; d96 = t; }
  { double r = (w91*w96); tm_lane t = (w96)*d91 + (w91)*d96; w97 = r; d97 = t; }
  { double r = (w49+w97); tm_lane t = d49 + d97; w49 = r; d49 = t; }
  { double r = fmax(w5,w49); tm_lane t = (w5 >= w49 ? tm_lane_zero : d49); w49 = r; d49 = t; }
  { double r = pow(w49,w42); tm_lane t = (w49 != 0.0 ? w42*r/w49 : w42*pow(w49,w42-1.0))*d49; w49 = r; d49 = t; }
  { double r = (w0*w49); tm_lane t = (w49)*d0 + (w0)*d49; w97 = r; d97 = t; }
  { double r = (w97*w61); tm_lane t = (w61)*d97 + (w97)*d61; w61 = r; d61 = t; }
  { double r = (w38+w61); tm_lane t = d38 + d61; w38 = r; d38 = t; }
  { double r = (w39+w47); tm_lane t = d39 + d47; w39 = r; d39 = t; }
  { double r = (w31*w39); tm_lane t = (w39)*d31 + (w31)*d39; w47 = r; d47 = t; }
  { double r = (w4+w47); tm_lane t = d4 + d47; w47 = r; d47 = t; }
  { double r = (w18-w28); tm_lane t = d18 - d28; w18 = r; d18 = t; }
  { double r = (w91*w18); tm_lane t = (w18)*d91 + (w91)*d18; w28 = r; d28 = t; }
  { double r = (w47+w28); tm_lane t = d47 + d28; w47 = r; d47 = t; }
  { double r = fmax(w5,w47); tm_lane t = (w5 >= w47 ? tm_lane_zero : d47); w47 = r; d47 = t; }
  { double r = pow(w47,w42); tm_lane t = (w47 != 0.0 ? w42*r/w47 : w42*pow(w47,w42-1.0))*d47; w47 = r; d47 = t; }
  { double r = (w0*w47); tm_lane t = (w47)*d0 + (w0)*d47; w28 = r; d28 = t; }
  { double r = (w28*w39); tm_lane t = (w39)*d28 + (w28)*d39; w39 = r; d39 = t; }
  { double r = (w38+w39); tm_lane t = d38 + d39; w38 = r; d38 = t; }
  { double r = (w60+w57); tm_lane t = d60 + d57; w60 = r; d60 = t; }
  { double r = (w31*w60); tm_lane t = (w60)*d31 + (w31)*d60; w57 = r; d57 = t; }
  { double r = (w4+w57); tm_lane t = d4 + d57; w57 = r; d57 = t; }
  { double r = (w27-w55); tm_lane t = d27 - d55; w27 = r; d27 = t; }
  { double r = (w91*w27); tm_lane t = (w27)*d91 + (w91)*d27; w55 = r; d55 = t; }
  { double r = (w57+w55); tm_lane t = d57 + d55; w57 = r; d57 = t; }
  { double r = fmax(w5,w57); tm_lane t = (w5 >= w57 ? tm_lane_zero : d57); w57 = r; d57 = t; }
  { double r = pow(w57,w42); tm_lane t = (w57 != 0.0 ? w42*r/w57 : w42*pow(w57,w42-1.0))*d57; w57 = r; d57 = t; }
  { double r = (w0*w57); tm_lane t = (w57)*d0 + (w0)*d57; w55 = r; d55 = t; }
  { double r = (w55*w60); tm_lane t = (w60)*d55 + (w55)*d60; w60 = r; d60 = t; }
  { double r = (w38+w60); tm_lane t = d38 + d60; w38 = r; d38 = t; }
  { double r = (w73+w70); tm_lane t = d73 + d70; w73 = r; d73 = t; }
  { double r = (w31*w73); tm_lane t = (w73)*d31 + (w31)*d73; w70 = r; d70 = t; }
  { double r = (w4+w70); tm_lane t = d4 + d70; w70 = r; d70 = t; }
  { double r = (w54-w68); tm_lane t = d54 - d68; w54 = r; d54 = t; }
  { double r = (w91*w54); tm_lane t = (w54)*d91 + (w91)*d54; w68 = r; d68 = t; }
  { double r = (w70+w68); tm_lane t = d70 + d68; w70 = r; d70 = t; }
  { double r = fmax(w5,w70); tm_lane t = (w5 >= w70 ? tm_lane_zero : d70); w70 = r; d70 = t; }
  { double r = pow(w70,w42); tm_lane t = (w70 != 0.0 ? w42*r/w70 : w42*pow(w70,w42-1.0))*d70; w70 = r; d70 = t; }
  { double r = (w0*w70); tm_lane t = (w70)*d0 + (w0)*d70; w68 = r; d68 = t; }
  { double r = (w68*w73); tm_lane t = (w73)*d68 + (w68)*d73; w73 = r; d73 = t; }
  { double r = (w38+w73); tm_lane t = d38 + d73; w38 = r; d38 = t; }
  { double r = (w31*w89); tm_lane t = (w89)*d31 + (w31)*d89; w73 = r; d73 = t; }
  { double r = (w4+w73); tm_lane t = d4 + d73; w60 = r; d60 = t; }
  { double r = (w91*w2); tm_lane t = (w2)*d91 + (w91)*d2; w39 = r; d39 = t; }
  { double r = (w60-w39); tm_lane t = d60 - d39; w60 = r; d60 = t; }
  { double r = fmax(w5,w60); tm_lane t = (w5 >= w60 ? tm_lane_zero : d60); w60 = r; d60 = t; }
  { double r = pow(w60,w42); tm_lane t = (w60 != 0.0 ? w42*r/w60 : w42*pow(w60,w42-1.0))*d60; w60 = r; d60 = t; }
  { double r = (w0*w60); tm_lane t = (w60)*d0 + (w0)*d60; w61 = r; d61 = t; }
  { double r = (w61*w89); tm_lane t = (w89)*d61 + (w61)*d89; w61 = r; d61 = t; }
  { double r = (w38+w61); tm_lane t = d38 + d61; w38 = r; d38 = t; }
  { double r = (w69*w1); tm_lane t = (w69)*d1; w69 = r; d69 = t; }
  { double r = (w69*w92); tm_lane t = (w92)*d69 + (w69)*d92; w69 = r; d69 = t; }
  { double r = (w4+w39); tm_lane t = d4 + d39; w4 = r; d4 = t; }
  { double r = (w4-w73); tm_lane t = d4 - d73; w4 = r; d4 = t; }
  { double r = fmax(w5,w4); tm_lane t = (w5 >= w4 ? tm_lane_zero : d4); w4 = r; d4 = t; }
  { double r = pow(w4,w42); tm_lane t = (w4 != 0.0 ? w42*r/w4 : w42*pow(w4,w42-1.0))*d4; w4 = r; d4 = t; }
  { double r = (w69*w4); tm_lane t = (w4)*d69 + (w69)*d4; w42 = r; d42 = t; }
  { double r = (w42*w89); tm_lane t = (w89)*d42 + (w42)*d89; w89 = r; d89 = t; }
  { double r = (w38+w89); tm_lane t = d38 + d89; w38 = r; d38 = t; }
  y[0][44] = w38;
  dy[0][44] = d38;
  { double r = (w86*w87); tm_lane t = (w87)*d86 + (w86)*d87; w86 = r; d86 = t; }
  { double r = (w41-w30); tm_lane t = d41 - d30; w30 = r; d30 = t; }
  { double r = (w30+w36); tm_lane t = d30 + d36; w30 = r; d30 = t; }
  { double r = (w50*w21); tm_lane t = (w21)*d50 + (w50)*d21; w21 = r; d21 = t; }
  { double r = (w30+w21); tm_lane t = d30 + d21; w30 = r; d30 = t; }
  { double r = (w67*w43); tm_lane t = (w43)*d67 + (w67)*d43; w67 = r; d67 = t; }
  { double r = (w30-w67); tm_lane t = d30 - d67; w30 = r; d30 = t; }
  { double r = (w83*w30); tm_lane t = (w30)*d83 + (w83)*d30; w83 = r; d83 = t; }
  { double r = (w86-w83); tm_lane t = d86 - d83; w86 = r; d86 = t; }
  { double r = (w15*w90); tm_lane t = (w90)*d15 + (w15)*d90; w15 = r; d15 = t; }
  { double r = (w86+w15); tm_lane t = d86 + d15; w86 = r; d86 = t; }
  { double r = (w75*w76); tm_lane t = (w76)*d75 + (w75)*d76; w75 = r; d75 = t; }
  { double r = (w86+w75); tm_lane t = d86 + d75; w86 = r; d86 = t; }
  { double r = (w66*w74); tm_lane t = (w74)*d66 + (w66)*d74; w66 = r; d66 = t; }
  { double r = (w86+w66); tm_lane t = d86 + d66; w86 = r; d86 = t; }
  { double r = (w44*w40); tm_lane t = (w40)*d44 + (w44)*d40; w44 = r; d44 = t; }
  { double r = (w86+w44); tm_lane t = d86 + d44; w86 = r; d86 = t; }
  { double r = (w26*w53); tm_lane t = (w53)*d26 + (w26)*d53; w26 = r; d26 = t; }
  { double r = (w86+w26); tm_lane t = d86 + d26; w86 = r; d86 = t; }
  { double r = (w93*w3); tm_lane t = (w3)*d93 + (w93)*d3; w93 = r; d93 = t; }
  { double r = (w86+w93); tm_lane t = d86 + d93; w86 = r; d86 = t; }
  { double r = (w95*w94); tm_lane t = (w94)*d95 + (w95)*d94; w95 = r; d95 = t; }
  { double r = (w86+w95); tm_lane t = d86 + d95; w86 = r; d86 = t; }
  { double r = (w97*w96); tm_lane t = (w96)*d97 + (w97)*d96; w97 = r; d97 = t; }
  { double r = (w86+w97); tm_lane t = d86 + d97; w86 = r; d86 = t; }
  { double r = (w28*w18); tm_lane t = (w18)*d28 + (w28)*d18; w28 = r; d28 = t; }
  { double r = (w86+w28); tm_lane t = d86 + d28; w86 = r; d86 = t; }
  { double r = (w55*w27); tm_lane t = (w27)*d55 + (w55)*d27; w55 = r; d55 = t; }
  { double r = (w86+w55); tm_lane t = d86 + d55; w86 = r; d86 = t; }
  { double r = (w68*w54); tm_lane t = (w54)*d68 + (w68)*d54; w68 = r; d68 = t; }
  { double r = (w86+w68); tm_lane t = d86 + d68; w86 = r; d86 = t; }
  { double r = (w0*w4); tm_lane t = (w4)*d0 + (w0)*d4; w0 = r; d0 = t; }
  { double r = (w0*w2); tm_lane t = (w2)*d0 + (w0)*d2; w0 = r; d0 = t; }
  { double r = (w86+w0); tm_lane t = d86 + d0; w86 = r; d86 = t; }
  { double r = (w69*w60); tm_lane t = (w60)*d69 + (w69)*d60; w60 = r; d60 = t; }
  { double r = (w60*w2); tm_lane t = (w2)*d60 + (w60)*d2; w2 = r; d2 = t; }
  { double r = (w86+w2); tm_lane t = d86 + d2; w86 = r; d86 = t; }
  y[0][45] = w86;
  dy[0][45] = d86;
  y[0][46] = w60;
  dy[0][46] = d60;
  { double r = (w69*w81); tm_lane t = (w81)*d69 + (w69)*d81; w81 = r; d81 = t; }
  y[0][47] = w81;
  dy[0][47] = d81;
  { double r = (w69*w79); tm_lane t = (w79)*d69 + (w69)*d79; w79 = r; d79 = t; }
  y[0][48] = w79;
  dy[0][48] = d79;
  { double r = (w69*w62); tm_lane t = (w62)*d69 + (w69)*d62; w62 = r; d62 = t; }
  y[0][49] = w62;
  dy[0][49] = d62;
  { double r = (w69*w49); tm_lane t = (w49)*d69 + (w69)*d49; w49 = r; d49 = t; }
  y[0][50] = w49;
  dy[0][50] = d49;
  { double r = (w69*w85); tm_lane t = (w85)*d69 + (w69)*d85; w85 = r; d85 = t; }
  y[0][51] = w85;
  dy[0][51] = d85;
  { double r = (w69*w59); tm_lane t = (w59)*d69 + (w69)*d59; w59 = r; d59 = t; }
  y[0][52] = w59;
  dy[0][52] = d59;
  y[0][53] = w42;
  dy[0][53] = d42;
  { double r = (w69*w47); tm_lane t = (w47)*d69 + (w69)*d47; w47 = r; d47 = t; }
  y[0][54] = w47;
  dy[0][54] = d47;
  { double r = (w69*w57); tm_lane t = (w57)*d69 + (w69)*d57; w57 = r; d57 = t; }
  y[0][55] = w57;
  dy[0][55] = d57;
  { double r = (w69*w70); tm_lane t = (w70)*d69 + (w69)*d70; w70 = r; d70 = t; }
  y[0][56] = w70;
  dy[0][56] = d70;
  { double r = (w69*w63); tm_lane t = (w63)*d69 + (w69)*d63; w63 = r; d63 = t; }
  y[0][57] = w63;
  dy[0][57] = d63;
  { double r = (w69*w82); tm_lane t = (w82)*d69 + (w69)*d82; w82 = r; d82 = t; }
  y[0][58] = w82;
  dy[0][58] = d82;
  { double r = (w69*w46); tm_lane t = (w46)*d69 + (w69)*d46; w69 = r; d69 = t; }
  y[0][59] = w69;
  dy[0][59] = d69;
  { double r = (w52*w72); tm_lane t = (w52)*d72; w52 = r; d52 = t; }
  w72 = x[3][44];
  d72 = dx[3][44];
  { double r = (w52*w72); tm_lane t = (w72)*d52 + (w52)*d72; w52 = r; d52 = t; }
  { double r = (w20*w20); tm_lane t = (2.*w20)*d20; w72 = r; d72 = t; }
  { double r = (w52*w72); tm_lane t = (w72)*d52 + (w52)*d72; w52 = r; d52 = t; }
  { double r = (w7*w7); tm_lane t = (2.*w7)*d7; w72 = r; d72 = t; }
  { double r = (w52*w72); tm_lane t = (w72)*d52 + (w52)*d72; w52 = r; d52 = t; }
  { double r = (w60+w52); tm_lane t = d60 + d52; w60 = r; d60 = t; }
  y[0][60] = w60;
  dy[0][60] = d60;
  { double r = (w81+w52); tm_lane t = d81 + d52; w81 = r; d81 = t; }
  y[0][61] = w81;
  dy[0][61] = d81;
  { double r = (w79+w52); tm_lane t = d79 + d52; w79 = r; d79 = t; }
  y[0][62] = w79;
  dy[0][62] = d79;
  { double r = (w62+w52); tm_lane t = d62 + d52; w62 = r; d62 = t; }
  y[0][63] = w62;
  dy[0][63] = d62;
  { double r = (w49+w52); tm_lane t = d49 + d52; w49 = r; d49 = t; }
  y[0][64] = w49;
  dy[0][64] = d49;
  { double r = (w85+w52); tm_lane t = d85 + d52; w85 = r; d85 = t; }
  y[0][65] = w85;
  dy[0][65] = d85;
  { double r = (w59+w52); tm_lane t = d59 + d52; w59 = r; d59 = t; }
  y[0][66] = w59;
  dy[0][66] = d59;
  { double r = (w42+w52); tm_lane t = d42 + d52; w42 = r; d42 = t; }
  y[0][67] = w42;
  dy[0][67] = d42;
  { double r = (w47+w52); tm_lane t = d47 + d52; w47 = r; d47 = t; }
  y[0][68] = w47;
  dy[0][68] = d47;
  { double r = (w57+w52); tm_lane t = d57 + d52; w57 = r; d57 = t; }
  y[0][69] = w57;
  dy[0][69] = d57;
  { double r = (w70+w52); tm_lane t = d70 + d52; w70 = r; d70 = t; }
  y[0][70] = w70;
  dy[0][70] = d70;
  { double r = (w63+w52); tm_lane t = d63 + d52; w63 = r; d63 = t; }
  y[0][71] = w63;
  dy[0][71] = d63;
  { double r = (w82+w52); tm_lane t = d82 + d52; w82 = r; d82 = t; }
  y[0][72] = w82;
  dy[0][72] = d82;
  { double r = (w69+w52); tm_lane t = d69 + d52; w69 = r; d69 = t; }
  y[0][73] = w69;
  dy[0][73] = d69;
  { double r = (w6*w20); tm_lane t = (w6)*d20; w69 = r; d69 = t; }
  { double r = (w69*w22); tm_lane t = (w22)*d69; w69 = r; d69 = t; }
  { double r = (w69*w7); tm_lane t = (w7)*d69 + (w69)*d7; w69 = r; d69 = t; }
  y[0][74] = w69;
  dy[0][74] = d69;
  { double r = (w24+w69); tm_lane t = d69; w24 = r; d24 = t; }
  y[0][75] = w24;
  dy[0][75] = d24;
  { double r = (w25+w69); tm_lane t = d69; w25 = r; d25 = t; }
  y[0][76] = w25;
  dy[0][76] = d25;
  { double r = (w65+w69); tm_lane t = d69; w65 = r; d65 = t; }
  y[0][77] = w65;
  dy[0][77] = d65;
  { double r = (w78+w69); tm_lane t = d69; w78 = r; d78 = t; }
  y[0][78] = w78;
  dy[0][78] = d78;
  { double r = (w77+w69); tm_lane t = d69; w77 = r; d77 = t; }
  y[0][79] = w77;
  dy[0][79] = d77;
  { double r = (w64+w69); tm_lane t = d69; w64 = r; d64 = t; }
  y[0][80] = w64;
  dy[0][80] = d64;
  { double r = (w51+w69); tm_lane t = d69; w64 = r; d64 = t; }
  y[0][81] = w64;
  dy[0][81] = d64;
  { double r = (w56+w69); tm_lane t = d69; w56 = r; d56 = t; }
  y[0][82] = w56;
  dy[0][82] = d56;
  { double r = (w80+w69); tm_lane t = d69; w80 = r; d80 = t; }
  y[0][83] = w80;
  dy[0][83] = d80;
  { double r = (w84+w69); tm_lane t = d69; w84 = r; d84 = t; }
  y[0][84] = w84;
  dy[0][84] = d84;
  { double r = (w88+w69); tm_lane t = d69; w88 = r; d88 = t; }
  y[0][85] = w88;
  dy[0][85] = d88;
  { double r = (w71+w69); tm_lane t = d69; w71 = r; d71 = t; }
  y[0][86] = w71;
  dy[0][86] = d71;
  { double r = (w58+w69); tm_lane t = d69; w58 = r; d58 = t; }
  y[0][87] = w58;
  dy[0][87] = d58;
  w58 = x[0][9];
  d58 = dx[0][9];
  w69 = x[3][48];
  d69 = dx[3][48];
  { double r = (w58*w69); tm_lane t = (w69)*d58 + (w58)*d69; w58 = r; d58 = t; }
  w71 = x[3][50];
  d71 = dx[3][50];
  { double r = (w58*w71); tm_lane t = (w71)*d58 + (w58)*d71; w58 = r; d58 = t; }
  w88 = x[3][47];
  d88 = dx[3][47];
  { double r = (w58/w88); tm_lane t = (d58 - r*d88)/w88; w58 = r; d58 = t; }
  w84 = x[3][59];
  d84 = dx[3][59];
  { double r = (w58-w84); tm_lane t = d58 - d84; w80 = r; d80 = t; }
  w56 = x[3][55];
  d56 = dx[3][55];
  { double r = (w80-w56); tm_lane t = d80 - d56; w80 = r; d80 = t; }
  w64 = x[3][6];
  d64 = dx[3][6];
  { double r = (w29+w64); tm_lane t = d29 + d64; w29 = r; d29 = t; }
  { double r = (w29-w11); tm_lane t = d29 - d11; w29 = r; d29 = t; }
  { double r = (w12*w29); tm_lane t = (w29)*d12 + (w12)*d29; w12 = r; d12 = t; }
  { double r = (w8-w12); tm_lane t = d8 - d12; w12 = r; d12 = t; }
  w64 = x[3][49];
  d64 = dx[3][49];
  { double r = sin(w64); tm_lane t = cos(w64)*d64; w77 = r; d77 = t; }
  { double r = (w12*w77); tm_lane t = (w77)*d12 + (w12)*d77; w78 = r; d78 = t; }
  { double r = (w80+w78); tm_lane t = d80 + d78; w80 = r; d80 = t; }
  w65 = x[3][60];
  d65 = dx[3][60];
  w25 = x[3][61];
  d25 = dx[3][61];
  { double r = (w88*w20); tm_lane t = (w20)*d88 + (w88)*d20; w24 = r; d24 = t; }
  { double r = (w24*w22); tm_lane t = (w22)*d24; w7 = r; d7 = t; }
  { double r = (w25+w7); tm_lane t = d25 + d7; w25 = r; d25 = t; }
  { double r = sin(w25); tm_lane t = cos(w25)*d25; w25 = r; d25 = t; }
  { double r = (w65*w25); tm_lane t = (w25)*d65 + (w65)*d25; w65 = r; d65 = t; }
  { double r = (w80-w65); tm_lane t = d80 - d65; w80 = r; d80 = t; }
  { double r = (w37*w29); tm_lane t = (w29)*d37 + (w37)*d29; w37 = r; d37 = t; }
  { double r = (w32+w37); tm_lane t = d32 + d37; w37 = r; d37 = t; }
  { double r = cos(w64); tm_lane t = (-sin(w64))*d64; w64 = r; d64 = t; }
  { double r = (w37*w64); tm_lane t = (w64)*d37 + (w37)*d64; w65 = r; d65 = t; }
  { double r = (w80-w65); tm_lane t = d80 - d65; w80 = r; d80 = t; }
  { double r = fmax(w5,w80); tm_lane t = (w5 >= w80 ? tm_lane_zero : d80); w80 = r; d80 = t; }
  w25 = (w5<w80);
  w52 = x[3][54];
  d52 = dx[3][54];
  w82 = x[1][9];
  d82 = dx[1][9];
  { double r = (w82*w69); tm_lane t = (w69)*d82 + (w82)*d69; w82 = r; d82 = t; }
  { double r = (w82*w71); tm_lane t = (w71)*d82 + (w82)*d71; w82 = r; d82 = t; }
  { double r = (w82/w88); tm_lane t = (d82 - r*d88)/w88; w82 = r; d82 = t; }
  { double r = (w48*w29); tm_lane t = (w29)*d48 + (w48)*d29; w48 = r; d48 = t; }
  { double r = (w45-w48); tm_lane t = d45 - d48; w45 = r; d45 = t; }
  { double r = (w45*w77); tm_lane t = (w77)*d45 + (w45)*d77; w45 = r; d45 = t; }
  { double r = (w82+w45); tm_lane t = d82 + d45; w77 = r; d77 = t; }
  { double r = (w50*w29); tm_lane t = (w29)*d50 + (w50)*d29; w50 = r; d50 = t; }
  { double r = (w41+w50); tm_lane t = d41 + d50; w41 = r; d41 = t; }
  { double r = (w41*w64); tm_lane t = (w64)*d41 + (w41)*d64; w41 = r; d41 = t; }
  { double r = (w77-w41); tm_lane t = d77 - d41; w77 = r; d77 = t; }
  { double r = (w52*w77); tm_lane t = (w77)*d52 + (w52)*d77; w77 = r; d77 = t; }
  { double r = (w25?w77:0); tm_lane t = (w25 ? d77 : tm_lane_zero); w25 = r; d25 = t; }
  w77 = x[3][65];
  { double r = fabs(w24); tm_lane t = tm_sign(w24)*d24; w24 = r; d24 = t; }
  { double r = (w77*w24); tm_lane t = (w77)*d24; w64 = r; d64 = t; }
  { double r = (w64/w51); tm_lane t = d64/w51; w64 = r; d64 = t; }
  w64 = (w5<w64);
  w50 = x[3][51];
  d50 = dx[3][51];
  w29 = x[3][52];
  d29 = dx[3][52];
  { double r = (w29-w50); tm_lane t = d29 - d50; w48 = r; d48 = t; }
  w71 = (w22==w5);
  w69 = -1.0;
  w63 = x[3][53];
  d63 = dx[3][53];
  w70 = x[3][57];
  d70 = dx[3][57];
  { double r = (w63-w70); tm_lane t = d63 - d70; w57 = r; d57 = t; }
  { double r = (w6*w88); tm_lane t = (w6)*d88; w47 = r; d47 = t; }
  { double r = (w47*w20); tm_lane t = (w20)*d47 + (w47)*d20; w47 = r; d47 = t; }
  { double r = (w47*w22); tm_lane t = (w22)*d47; w47 = r; d47 = t; }
  { double r = (w47/w51); tm_lane t = d47/w51; w47 = r; d47 = t; }
  { double r = (w57+w47); tm_lane t = d57 + d47; w57 = r; d57 = t; }
  { double r = (w19*w88); tm_lane t = (w19)*d88; w88 = r; d88 = t; }
  { double r = (w88*w20); tm_lane t = (w20)*d88 + (w88)*d20; w88 = r; d88 = t; }
  { double r = (w88*w22); tm_lane t = (w22)*d88; w88 = r; d88 = t; }
  { double r = (w88/w51); tm_lane t = d88/w51; w88 = r; d88 = t; }
  { double r = (w70+w88); tm_lane t = d70 + d88; w42 = r; d42 = t; }
  w42 = floor(w42);
  { double r = (w57+w42); tm_lane t = d57; w57 = r; d57 = t; }
  w59 = 1e-200;
  w77 = (w19*w77);
  { double r = (w77*w24); tm_lane t = (w77)*d24; w77 = r; d77 = t; }
  { double r = (w77/w51); tm_lane t = d77/w51; w77 = r; d77 = t; }
  { double r = fmax(w59,w77); tm_lane t = (w59 >= w77 ? tm_lane_zero : d77); w59 = r; d59 = t; }
  { double r = fmin(w23,w59); tm_lane t = (w23 <= w59 ? tm_lane_zero : d59); w59 = r; d59 = t; }
  { double r = (w57/w59); tm_lane t = (d57 - r*d59)/w59; w57 = r; d57 = t; }
  { double r = fmax(w69,w57); tm_lane t = (w69 >= w57 ? tm_lane_zero : d57); w57 = r; d57 = t; }
  { double r = fmin(w23,w57); tm_lane t = (w23 <= w57 ? tm_lane_zero : d57); w57 = r; d57 = t; }
  { double r = (2.*w57); tm_lane t = 2.*d57; w77 = r; d77 = t; }
  { double r = fabs(w57); tm_lane t = tm_sign(w57)*d57; w24 = r; d24 = t; }
  { double r = (w24*w57); tm_lane t = (w57)*d24 + (w24)*d57; w85 = r; d85 = t; }
  { double r = (w77-w85); tm_lane t = d77 - d85; w77 = r; d77 = t; }
  { double r = fmax(w5,w77); tm_lane t = (w5 >= w77 ? tm_lane_zero : d77); w77 = r; d77 = t; }
  { double r = (w47-w70); tm_lane t = d47 - d70; w85 = r; d85 = t; }
  { double r = (w85+w42); tm_lane t = d85; w85 = r; d85 = t; }
  { double r = (w85/w59); tm_lane t = (d85 - r*d59)/w59; w85 = r; d85 = t; }
  { double r = fmax(w69,w85); tm_lane t = (w69 >= w85 ? tm_lane_zero : d85); w85 = r; d85 = t; }
  { double r = fmin(w23,w85); tm_lane t = (w23 <= w85 ? tm_lane_zero : d85); w85 = r; d85 = t; }
  { double r = (2.*w85); tm_lane t = 2.*d85; w49 = r; d49 = t; }
  { double r = fabs(w85); tm_lane t = tm_sign(w85)*d85; w62 = r; d62 = t; }
  { double r = (w62*w85); tm_lane t = (w85)*d62 + (w62)*d85; w79 = r; d79 = t; }
  { double r = (w49-w79); tm_lane t = d49 - d79; w49 = r; d49 = t; }
  { double r = fmax(w5,w49); tm_lane t = (w5 >= w49 ? tm_lane_zero : d49); w49 = r; d49 = t; }
  { double r = (w23-w70); tm_lane t = -d70; w79 = r; d79 = t; }
  { double r = (w79+w47); tm_lane t = d79 + d47; w79 = r; d79 = t; }
  { double r = (w79+w42); tm_lane t = d79; w79 = r; d79 = t; }
  { double r = (w79/w59); tm_lane t = (d79 - r*d59)/w59; w79 = r; d79 = t; }
  { double r = fmax(w69,w79); tm_lane t = (w69 >= w79 ? tm_lane_zero : d79); w79 = r; d79 = t; }
  { double r = fmin(w23,w79); tm_lane t = (w23 <= w79 ? tm_lane_zero : d79); w79 = r; d79 = t; }
  { double r = (2.*w79); tm_lane t = 2.*d79; w81 = r; d81 = t; }
  { double r = fabs(w79); tm_lane t = tm_sign(w79)*d79; w60 = r; d60 = t; }
  { double r = (w60*w79); tm_lane t = (w79)*d60 + (w60)*d79; w72 = r; d72 = t; }
  { double r = (w81-w72); tm_lane t = d81 - d72; w81 = r; d81 = t; }
  { double r = fmax(w5,w81); tm_lane t = (w5 >= w81 ? tm_lane_zero : d81); w81 = r; d81 = t; }
  { double r = (w49+w81); tm_lane t = d49 + d81; w49 = r; d49 = t; }
  { double r = (w69-w70); tm_lane t = -d70; w81 = r; d81 = t; }
  { double r = (w81+w47); tm_lane t = d81 + d47; w81 = r; d81 = t; }
  { double r = (w81+w42); tm_lane t = d81; w81 = r; d81 = t; }
  { double r = (w81/w59); tm_lane t = (d81 - r*d59)/w59; w81 = r; d81 = t; }
  { double r = fmax(w69,w81); tm_lane t = (w69 >= w81 ? tm_lane_zero : d81); w81 = r; d81 = t; }
  { double r = fmin(w23,w81); tm_lane t = (w23 <= w81 ? tm_lane_zero : d81); w81 = r; d81 = t; }
  { double r = (2.*w81); tm_lane t = 2.*d81; w72 = r; d72 = t; }
  { double r = fabs(w81); tm_lane t = tm_sign(w81)*d81; w46 = r; d46 = t; }
  { double r = (w46*w81); tm_lane t = (w81)*d46 + (w46)*d81; w86 = r; d86 = t; }
  { double r = (w72-w86); tm_lane t = d72 - d86; w72 = r; d72 = t; }
  { double r = fmax(w5,w72); tm_lane t = (w5 >= w72 ? tm_lane_zero : d72); w72 = r; d72 = t; }
  { double r = (w49+w72); tm_lane t = d49 + d72; w49 = r; d49 = t; }
  { double r = (w77-w49); tm_lane t = d77 - d49; w77 = r; d77 = t; }
  { double r = (w69+w63); tm_lane t = d63; w49 = r; d49 = t; }
  { double r = (w49-w70); tm_lane t = d49 - d70; w49 = r; d49 = t; }
  { double r = (w49+w47); tm_lane t = d49 + d47; w49 = r; d49 = t; }
  { double r = (w49+w42); tm_lane t = d49; w49 = r; d49 = t; }
  { double r = (w49/w59); tm_lane t = (d49 - r*d59)/w59; w49 = r; d49 = t; }
  { double r = fmax(w69,w49); tm_lane t = (w69 >= w49 ? tm_lane_zero : d49); w49 = r; d49 = t; }
  { double r = fmin(w23,w49); tm_lane t = (w23 <= w49 ? tm_lane_zero : d49); w49 = r; d49 = t; }
  { double r = (2.*w49); tm_lane t = 2.*d49; w72 = r; d72 = t; }
  { double r = fabs(w49); tm_lane t = tm_sign(w49)*d49; w86 = r; d86 = t; }
  { double r = (w86*w49); tm_lane t = (w49)*d86 + (w86)*d49; w2 = r; d2 = t; }
  { double r = (w72-w2); tm_lane t = d72 - d2; w72 = r; d72 = t; }
  { double r = fmax(w5,w72); tm_lane t = (w5 >= w72 ? tm_lane_zero : d72); w72 = r; d72 = t; }
  { double r = (w77+w72); tm_lane t = d77 + d72; w77 = r; d77 = t; }
  w72 = -2.0;
  { double r = (w72+w63); tm_lane t = d63; w72 = r; d72 = t; }
  { double r = (w72-w70); tm_lane t = d72 - d70; w72 = r; d72 = t; }
  { double r = (w72+w47); tm_lane t = d72 + d47; w72 = r; d72 = t; }
  { double r = (w72+w42); tm_lane t = d72; w72 = r; d72 = t; }
  { double r = (w72/w59); tm_lane t = (d72 - r*d59)/w59; w72 = r; d72 = t; }
  { double r = fmax(w69,w72); tm_lane t = (w69 >= w72 ? tm_lane_zero : d72); w69 = r; d69 = t; }
  { double r = fmin(w23,w69); tm_lane t = (w23 <= w69 ? tm_lane_zero : d69); w69 = r; d69 = t; }
  { double r = (2.*w69); tm_lane t = 2.*d69; w72 = r; d72 = t; }
  { double r = fabs(w69); tm_lane t = tm_sign(w69)*d69; w59 = r; d59 = t; }
  { double r = (w59*w69); tm_lane t = (w69)*d59 + (w59)*d69; w47 = r; d47 = t; }
  { double r = (w72-w47); tm_lane t = d72 - d47; w72 = r; d72 = t; }
  { double r = fmax(w5,w72); tm_lane t = (w5 >= w72 ? tm_lane_zero : d72); w72 = r; d72 = t; }
  { double r = (w77+w72); tm_lane t = d77 + d72; w77 = r; d77 = t; }
  { double r = (w71?w77:0); tm_lane t = (w71 ? d77 : tm_lane_zero); w77 = r; d77 = t; }
  w71 = (!w71);
  { double r = (w19*w62); tm_lane t = (w19)*d62; w62 = r; d62 = t; }
  { double r = (w62*w85); tm_lane t = (w85)*d62 + (w62)*d85; w62 = r; d62 = t; }
  { double r = (w85+w79); tm_lane t = d85 + d79; w85 = r; d85 = t; }
  { double r = (w85+w81); tm_lane t = d85 + d81; w85 = r; d85 = t; }
  { double r = (w62-w85); tm_lane t = d62 - d85; w62 = r; d62 = t; }
  { double r = (w19*w60); tm_lane t = (w19)*d60; w60 = r; d60 = t; }
  { double r = (w60*w79); tm_lane t = (w79)*d60 + (w60)*d79; w60 = r; d60 = t; }
  { double r = (w62+w60); tm_lane t = d62 + d60; w62 = r; d62 = t; }
  { double r = (w19*w46); tm_lane t = (w19)*d46; w19 = r; d19 = t; }
  { double r = (w19*w81); tm_lane t = (w81)*d19 + (w19)*d81; w19 = r; d19 = t; }
  { double r = (w62+w19); tm_lane t = d62 + d19; w62 = r; d62 = t; }
  { double r = (w6*w24); tm_lane t = (w6)*d24; w24 = r; d24 = t; }
  { double r = (w24*w57); tm_lane t = (w57)*d24 + (w24)*d57; w24 = r; d24 = t; }
  { double r = (w62+w24); tm_lane t = d62 + d24; w62 = r; d62 = t; }
  { double r = (w6*w86); tm_lane t = (w6)*d86; w86 = r; d86 = t; }
  { double r = (w86*w49); tm_lane t = (w49)*d86 + (w86)*d49; w86 = r; d86 = t; }
  { double r = (w62+w86); tm_lane t = d62 + d86; w62 = r; d62 = t; }
  { double r = (w6*w59); tm_lane t = (w6)*d59; w6 = r; d6 = t; }
  { double r = (w6*w69); tm_lane t = (w69)*d6 + (w6)*d69; w6 = r; d6 = t; }
  { double r = (w62+w6); tm_lane t = d62 + d6; w62 = r; d62 = t; }
  { double r = (w62+w57); tm_lane t = d62 + d57; w62 = r; d62 = t; }
  { double r = (w62+w49); tm_lane t = d62 + d49; w62 = r; d62 = t; }
  { double r = (w62+w69); tm_lane t = d62 + d69; w62 = r; d62 = t; }
  { double r = (w71?w62:0); tm_lane t = (w71 ? d62 : tm_lane_zero); w71 = r; d71 = t; }
  { double r = (w77+w71); tm_lane t = d77 + d71; w77 = r; d77 = t; }
  { double r = (w48*w77); tm_lane t = (w77)*d48 + (w48)*d77; w48 = r; d48 = t; }
  { double r = (w50+w48); tm_lane t = d50 + d48; w48 = r; d48 = t; }
  { double r = (w64?w48:0); tm_lane t = (w64 ? d48 : tm_lane_zero); w48 = r; d48 = t; }
  w64 = (!w64);
  { double r = (w23+w70); tm_lane t = d70; w70 = r; d70 = t; }
  { double r = (w70-w42); tm_lane t = d70; w70 = r; d70 = t; }
  { double r = (w70+w88); tm_lane t = d70 + d88; w70 = r; d70 = t; }
  w70 = (w70<w63);
  { double r = (w70?w29:0); tm_lane t = (w70 ? d29 : tm_lane_zero); w29 = r; d29 = t; }
  w70 = (!w70);
  { double r = (w70?w50:0); tm_lane t = (w70 ? d50 : tm_lane_zero); w70 = r; d70 = t; }
  { double r = (w29+w70); tm_lane t = d29 + d70; w29 = r; d29 = t; }
  { double r = (w64?w29:0); tm_lane t = (w64 ? d29 : tm_lane_zero); w64 = r; d64 = t; }
  { double r = (w48+w64); tm_lane t = d48 + d64; w48 = r; d48 = t; }
  { double r = (w80*w48); tm_lane t = (w48)*d80 + (w80)*d48; w80 = r; d80 = t; }
  { double r = (w25+w80); tm_lane t = d25 + d80; w25 = r; d25 = t; }
  { double r = (w84+w56); tm_lane t = d84 + d56; w84 = r; d84 = t; }
  { double r = (w84+w58); tm_lane t = d84 + d58; w84 = r; d84 = t; }
  { double r = (w78-w84); tm_lane t = d78 - d84; w84 = r; d84 = t; }
  { double r = (w84+w65); tm_lane t = d84 + d65; w84 = r; d84 = t; }
  w56 = x[3][62];
  d56 = dx[3][62];
  w80 = x[3][63];
  d80 = dx[3][63];
  { double r = (w80+w7); tm_lane t = d80 + d7; w80 = r; d80 = t; }
  { double r = sin(w80); tm_lane t = cos(w80)*d80; w80 = r; d80 = t; }
  { double r = (w56*w80); tm_lane t = (w80)*d56 + (w56)*d80; w56 = r; d56 = t; }
  { double r = (w84-w56); tm_lane t = d84 - d56; w84 = r; d84 = t; }
  { double r = fmax(w5,w84); tm_lane t = (w5 >= w84 ? tm_lane_zero : d84); w84 = r; d84 = t; }
  w56 = (w5<w84);
  { double r = (w45-w82); tm_lane t = d45 - d82; w45 = r; d45 = t; }
  { double r = (w45+w41); tm_lane t = d45 + d41; w45 = r; d45 = t; }
  { double r = (w52*w45); tm_lane t = (w45)*d52 + (w52)*d45; w52 = r; d52 = t; }
  { double r = (-w52); tm_lane t = -d52; w52 = r; d52 = t; }
  { double r = (w56?w52:0); tm_lane t = (w56 ? d52 : tm_lane_zero); w56 = r; d56 = t; }
  { double r = (w25+w56); tm_lane t = d25 + d56; w25 = r; d25 = t; }
  { double r = (w84*w48); tm_lane t = (w48)*d84 + (w84)*d48; w84 = r; d84 = t; }
  { double r = (w25-w84); tm_lane t = d25 - d84; w25 = r; d25 = t; }
  y[0][88] = w25;
  dy[0][88] = d25;
  y[0][89] = w48;
  dy[0][89] = d48;
  { double r = (w58+w78); tm_lane t = d58 + d78; w58 = r; d58 = t; }
  { double r = (w58-w65); tm_lane t = d58 - d65; w58 = r; d58 = t; }
  y[0][90] = w58;
  dy[0][90] = d58;
  w58 = x[3][0];
  d58 = dx[3][0];
  { double r = (w20*w20); tm_lane t = (2.*w20)*d20; w65 = r; d65 = t; }
  { double r = (w58*w65); tm_lane t = (w65)*d58 + (w58)*d65; w65 = r; d65 = t; }
  { double r = (w8-w9); tm_lane t = d8 - d9; w78 = r; d78 = t; }
  { double r = (w11-w13); tm_lane t = d11 - d13; w11 = r; d11 = t; }
  { double r = (w14*w11); tm_lane t = (w11)*d14 + (w14)*d11; w14 = r; d14 = t; }
  { double r = (w78+w14); tm_lane t = d78 + d14; w78 = r; d78 = t; }
  { double r = (w78-w17); tm_lane t = d78 - d17; w78 = r; d78 = t; }
  w13 = x[3][7];
  d13 = dx[3][7];
  w48 = x[3][8];
  d48 = dx[3][8];
  { double r = (w20*w22); tm_lane t = (w22)*d20; w25 = r; d25 = t; }
  { double r = (w48+w25); tm_lane t = d48 + d25; w48 = r; d48 = t; }
  { double r = sin(w48); tm_lane t = cos(w48)*d48; w25 = r; d25 = t; }
  { double r = (w13*w25); tm_lane t = (w25)*d13 + (w13)*d25; w84 = r; d84 = t; }
  { double r = (w78+w84); tm_lane t = d78 + d84; w78 = r; d78 = t; }
  { double r = (w65*w78); tm_lane t = (w78)*d65 + (w65)*d78; w84 = r; d84 = t; }
  y[0][91] = w84;
  dy[0][91] = d84;
  { double r = (w32-w33); tm_lane t = d32 - d33; w84 = r; d84 = t; }
  { double r = (w84+w16); tm_lane t = d84 + d16; w84 = r; d84 = t; }
  { double r = (w35*w11); tm_lane t = (w11)*d35 + (w35)*d11; w35 = r; d35 = t; }
  { double r = (w84-w35); tm_lane t = d84 - d35; w84 = r; d84 = t; }
  { double r = cos(w48); tm_lane t = (-sin(w48))*d48; w11 = r; d11 = t; }
  { double r = (w13*w11); tm_lane t = (w11)*d13 + (w13)*d11; w11 = r; d11 = t; }
  { double r = (w84+w11); tm_lane t = d84 + d11; w84 = r; d84 = t; }
  { double r = (w65*w84); tm_lane t = (w84)*d65 + (w65)*d84; w65 = r; d65 = t; }
  y[0][92] = w65;
  dy[0][92] = d65;
  y[0][93] = w78;
  dy[0][93] = d78;
  y[0][94] = w84;
  dy[0][94] = d84;
  { double r = (w78*w78); tm_lane t = (2.*w78)*d78; w78 = r; d78 = t; }
  { double r = (w84*w84); tm_lane t = (2.*w84)*d84; w84 = r; d84 = t; }
  { double r = (w78+w84); tm_lane t = d78 + d84; w78 = r; d78 = t; }
  { double r = sqrt(w78); tm_lane t = d78/(2.*r); w78 = r; d78 = t; }
  y[0][95] = w78;
  dy[0][95] = d78;
  w84 = x[3][9];
  d84 = dx[3][9];
  { double r = (w84-w78); tm_lane t = d84 - d78; w65 = r; d65 = t; }
  y[0][96] = w65;
  dy[0][96] = d65;
  w65 = x[3][64];
  d65 = dx[3][64];
  { double r = (w65*w58); tm_lane t = (w58)*d65 + (w65)*d58; w65 = r; d65 = t; }
  { double r = (w65*w78); tm_lane t = (w78)*d65 + (w65)*d78; w65 = r; d65 = t; }
  { double r = (w65*w25); tm_lane t = (w25)*d65 + (w65)*d25; w65 = r; d65 = t; }
  y[0][97] = w65;
  dy[0][97] = d65;
  w65 = x[3][10];
  d65 = dx[3][10];
  { double r = (w51*w65); tm_lane t = (w51)*d65; w51 = r; d51 = t; }
  w65 = x[3][11];
  d65 = dx[3][11];
  { double r = (w51*w65); tm_lane t = (w65)*d51 + (w51)*d65; w51 = r; d51 = t; }
  w65 = x[3][12];
  d65 = dx[3][12];
  { double r = (w65*w65); tm_lane t = (2.*w65)*d65; w65 = r; d65 = t; }
  { double r = (w51*w65); tm_lane t = (w65)*d51 + (w51)*d65; w51 = r; d51 = t; }
  w65 = x[3][14];
  d65 = dx[3][14];
  { double r = (w51/w65); tm_lane t = (d51 - r*d65)/w65; w51 = r; d51 = t; }
  w25 = 4.0;
  { double r = (w51/w25); tm_lane t = d51/w25; w78 = r; d78 = t; }
  { double r = (w65/w84); tm_lane t = (d65 - r*d84)/w84; w65 = r; d65 = t; }
  { double r = (w65*w65); tm_lane t = (2.*w65)*d65; w65 = r; d65 = t; }
  w58 = 0.9025;
  { double r = (w8-w9); tm_lane t = d8 - d9; w8 = r; d8 = t; }
  { double r = (w8+w14); tm_lane t = d8 + d14; w8 = r; d8 = t; }
  { double r = sin(w48); tm_lane t = cos(w48)*d48; w14 = r; d14 = t; }
  { double r = (w13*w14); tm_lane t = (w14)*d13 + (w13)*d14; w14 = r; d14 = t; }
  { double r = (w8+w14); tm_lane t = d8 + d14; w8 = r; d8 = t; }
  { double r = (w8-w17); tm_lane t = d8 - d17; w8 = r; d8 = t; }
  { double r = (w8*w8); tm_lane t = (2.*w8)*d8; w17 = r; d17 = t; }
  { double r = (w32-w33); tm_lane t = d32 - d33; w32 = r; d32 = t; }
  { double r = (w32+w16); tm_lane t = d32 + d16; w32 = r; d32 = t; }
  { double r = cos(w48); tm_lane t = (-sin(w48))*d48; w48 = r; d48 = t; }
  { double r = (w13*w48); tm_lane t = (w48)*d13 + (w13)*d48; w13 = r; d13 = t; }
  { double r = (w32+w13); tm_lane t = d32 + d13; w32 = r; d32 = t; }
  { double r = (w32-w35); tm_lane t = d32 - d35; w32 = r; d32 = t; }
  { double r = (w32*w32); tm_lane t = (2.*w32)*d32; w35 = r; d35 = t; }
  { double r = (w17+w35); tm_lane t = d17 + d35; w17 = r; d17 = t; }
  { double r = (w84*w84); tm_lane t = (2.*w84)*d84; w35 = r; d35 = t; }
  { double r = (w17/w35); tm_lane t = (d17 - r*d35)/w35; w17 = r; d17 = t; }
  { double r = (w58*w17); tm_lane t = (w58)*d17; w35 = r; d35 = t; }
  { double r = fmax(w58,w17); tm_lane t = (w58 >= w17 ? tm_lane_zero : d17); w58 = r; d58 = t; }
  { double r = (w35/w58); tm_lane t = (d35 - r*d58)/w58; w35 = r; d35 = t; }
  { double r = (w23-w35); tm_lane t = -d35; w13 = r; d13 = t; }
  { double r = (w65/w13); tm_lane t = (d65 - r*d13)/w13; w65 = r; d65 = t; }
  { double r = sqrt(w13); tm_lane t = d13/(2.*r); w13 = r; d13 = t; }
  { double r = (w23+w13); tm_lane t = d13; w23 = r; d23 = t; }
  { double r = (w65/w23); tm_lane t = (d65 - r*d23)/w23; w13 = r; d13 = t; }
  { double r = (1./w23); tm_lane t = (-r*r)*d23; w48 = r; d48 = t; }
  { double r = (w48*w48); tm_lane t = (2.*w48)*d48; w48 = r; d48 = t; }
  { double r = (w35*w48); tm_lane t = (w48)*d35 + (w35)*d48; w35 = r; d35 = t; }
  { double r = (w35*w35); tm_lane t = (2.*w35)*d35; w16 = r; d16 = t; }
  { double r = (w35+w16); tm_lane t = d35 + d16; w33 = r; d33 = t; }
  { double r = (w16*w35); tm_lane t = (w35)*d16 + (w16)*d35; w16 = r; d16 = t; }
  { double r = (w33+w16); tm_lane t = d33 + d16; w33 = r; d33 = t; }
  { double r = (w16*w35); tm_lane t = (w35)*d16 + (w16)*d35; w16 = r; d16 = t; }
  { double r = (w33+w16); tm_lane t = d33 + d16; w33 = r; d33 = t; }
  { double r = (w16*w35); tm_lane t = (w35)*d16 + (w16)*d35; w16 = r; d16 = t; }
  { double r = (w33+w16); tm_lane t = d33 + d16; w33 = r; d33 = t; }
  { double r = (w16*w35); tm_lane t = (w35)*d16 + (w16)*d35; w16 = r; d16 = t; }
  { double r = (w33+w16); tm_lane t = d33 + d16; w14 = r; d14 = t; }
  { double r = (w16*w35); tm_lane t = (w35)*d16 + (w16)*d35; w16 = r; d16 = t; }
  { double r = (w14+w16); tm_lane t = d14 + d16; w14 = r; d14 = t; }
  { double r = (w16*w35); tm_lane t = (w35)*d16 + (w16)*d35; w16 = r; d16 = t; }
  { double r = (w14+w16); tm_lane t = d14 + d16; w9 = r; d9 = t; }
  { double r = (w16*w35); tm_lane t = (w35)*d16 + (w16)*d35; w16 = r; d16 = t; }
  { double r = (w9+w16); tm_lane t = d9 + d16; w9 = r; d9 = t; }
  { double r = (w25*w9); tm_lane t = (w25)*d9; w9 = r; d9 = t; }
  { double r = (w25+w9); tm_lane t = d9; w9 = r; d9 = t; }
  { double r = (w13*w9); tm_lane t = (w9)*d13 + (w13)*d9; w13 = r; d13 = t; }
  { double r = (w78*w13); tm_lane t = (w13)*d78 + (w78)*d13; w78 = r; d78 = t; }
  w13 = 0.95;
  { double r = sqrt(w58); tm_lane t = d58/(2.*r); w58 = r; d58 = t; }
  { double r = (w13/w58); tm_lane t = (-r/w58)*d58; w13 = r; d13 = t; }
  { double r = (w13*w8); tm_lane t = (w8)*d13 + (w13)*d8; w58 = r; d58 = t; }
  { double r = (w58/w84); tm_lane t = (d58 - r*d84)/w84; w58 = r; d58 = t; }
  { double r = (w78*w58); tm_lane t = (w58)*d78 + (w78)*d58; w9 = r; d9 = t; }
  w16 = 8.0;
  { double r = (w51/w16); tm_lane t = d51/w16; w51 = r; d51 = t; }
  { double r = (w48/w23); tm_lane t = (d48 - r*d23)/w23; w35 = r; d35 = t; }
  { double r = (w65*w35); tm_lane t = (w35)*d65 + (w65)*d35; w35 = r; d35 = t; }
  { double r = (w25*w14); tm_lane t = (w25)*d14; w14 = r; d14 = t; }
  { double r = (w16+w14); tm_lane t = d14; w16 = r; d16 = t; }
  { double r = (w35*w16); tm_lane t = (w16)*d35 + (w35)*d16; w35 = r; d35 = t; }
  { double r = (w51*w35); tm_lane t = (w35)*d51 + (w51)*d35; w35 = r; d35 = t; }
  w16 = x[3][13];
  d16 = dx[3][13];
  { double r = (2.*w16); tm_lane t = 2.*d16; w16 = r; d16 = t; }
  { double r = cos(w16); tm_lane t = (-sin(w16))*d16; w14 = r; d14 = t; }
  { double r = (w35*w14); tm_lane t = (w14)*d35 + (w35)*d14; w11 = r; d11 = t; }
  { double r = (2.*w20); tm_lane t = 2.*d20; w56 = r; d56 = t; }
  { double r = (w56*w22); tm_lane t = (w22)*d56; w56 = r; d56 = t; }
  { double r = (2.*w56); tm_lane t = 2.*d56; w56 = r; d56 = t; }
  { double r = sin(w56); tm_lane t = cos(w56)*d56; w22 = r; d22 = t; }
  { double r = (w13*w32); tm_lane t = (w32)*d13 + (w13)*d32; w52 = r; d52 = t; }
  { double r = (w52/w84); tm_lane t = (d52 - r*d84)/w84; w52 = r; d52 = t; }
  { double r = (w52*w52); tm_lane t = (2.*w52)*d52; w45 = r; d45 = t; }
  { double r = (w58*w58); tm_lane t = (2.*w58)*d58; w41 = r; d41 = t; }
  { double r = (w45-w41); tm_lane t = d45 - d41; w45 = r; d45 = t; }
  { double r = (w45*w52); tm_lane t = (w52)*d45 + (w45)*d52; w41 = r; d41 = t; }
  { double r = (w52*w58); tm_lane t = (w58)*d52 + (w52)*d58; w82 = r; d82 = t; }
  { double r = (2.*w82); tm_lane t = 2.*d82; w82 = r; d82 = t; }
  { double r = (w82*w58); tm_lane t = (w58)*d82 + (w82)*d58; w80 = r; d80 = t; }
  { double r = (w41-w80); tm_lane t = d41 - d80; w41 = r; d41 = t; }
  { double r = (w22*w41); tm_lane t = (w41)*d22 + (w22)*d41; w80 = r; d80 = t; }
  { double r = cos(w56); tm_lane t = (-sin(w56))*d56; w56 = r; d56 = t; }
  { double r = (w45*w58); tm_lane t = (w58)*d45 + (w45)*d58; w45 = r; d45 = t; }
  { double r = (w82*w52); tm_lane t = (w52)*d82 + (w82)*d52; w82 = r; d82 = t; }
  { double r = (w45+w82); tm_lane t = d45 + d82; w45 = r; d45 = t; }
  { double r = (w56*w45); tm_lane t = (w45)*d56 + (w56)*d45; w82 = r; d82 = t; }
  { double r = (w80-w82); tm_lane t = d80 - d82; w80 = r; d80 = t; }
  { double r = (w11*w80); tm_lane t = (w80)*d11 + (w11)*d80; w82 = r; d82 = t; }
  { double r = (w9+w82); tm_lane t = d9 + d82; w9 = r; d9 = t; }
  { double r = sin(w16); tm_lane t = cos(w16)*d16; w16 = r; d16 = t; }
  { double r = (w35*w16); tm_lane t = (w16)*d35 + (w35)*d16; w35 = r; d35 = t; }
  { double r = (w56*w41); tm_lane t = (w41)*d56 + (w56)*d41; w82 = r; d82 = t; }
  { double r = (w22*w45); tm_lane t = (w45)*d22 + (w22)*d45; w7 = r; d7 = t; }
  { double r = (w82+w7); tm_lane t = d82 + d7; w82 = r; d82 = t; }
  { double r = (w35*w82); tm_lane t = (w82)*d35 + (w35)*d82; w7 = r; d7 = t; }
  { double r = (w9-w7); tm_lane t = d9 - d7; w9 = r; d9 = t; }
  { double r = (w48*w48); tm_lane t = (2.*w48)*d48; w48 = r; d48 = t; }
  { double r = (w48/w23); tm_lane t = (d48 - r*d23)/w23; w48 = r; d48 = t; }
  { double r = (w65*w48); tm_lane t = (w48)*d65 + (w65)*d48; w65 = r; d65 = t; }
  w48 = 12.0;
  { double r = (w25*w33); tm_lane t = (w25)*d33; w25 = r; d25 = t; }
  { double r = (w48+w25); tm_lane t = d25; w48 = r; d48 = t; }
  { double r = (w65*w48); tm_lane t = (w48)*d65 + (w65)*d48; w65 = r; d65 = t; }
  { double r = (w51*w65); tm_lane t = (w65)*d51 + (w51)*d65; w51 = r; d51 = t; }
  { double r = (w51*w14); tm_lane t = (w14)*d51 + (w51)*d14; w14 = r; d14 = t; }
  { double r = (w41*w52); tm_lane t = (w52)*d41 + (w41)*d52; w65 = r; d65 = t; }
  { double r = (w45*w58); tm_lane t = (w58)*d45 + (w45)*d58; w48 = r; d48 = t; }
  { double r = (w65-w48); tm_lane t = d65 - d48; w65 = r; d65 = t; }
  { double r = (w65*w52); tm_lane t = (w52)*d65 + (w65)*d52; w48 = r; d48 = t; }
  { double r = (w41*w58); tm_lane t = (w58)*d41 + (w41)*d58; w41 = r; d41 = t; }
  { double r = (w45*w52); tm_lane t = (w52)*d45 + (w45)*d52; w45 = r; d45 = t; }
  { double r = (w41+w45); tm_lane t = d41 + d45; w41 = r; d41 = t; }
  { double r = (w41*w58); tm_lane t = (w58)*d41 + (w41)*d58; w45 = r; d45 = t; }
  { double r = (w48-w45); tm_lane t = d48 - d45; w48 = r; d48 = t; }
  { double r = (w22*w48); tm_lane t = (w48)*d22 + (w22)*d48; w45 = r; d45 = t; }
  { double r = (w65*w58); tm_lane t = (w58)*d65 + (w65)*d58; w65 = r; d65 = t; }
  { double r = (w41*w52); tm_lane t = (w52)*d41 + (w41)*d52; w41 = r; d41 = t; }
  { double r = (w65+w41); tm_lane t = d65 + d41; w65 = r; d65 = t; }
  { double r = (w56*w65); tm_lane t = (w65)*d56 + (w56)*d65; w41 = r; d41 = t; }
  { double r = (w45-w41); tm_lane t = d45 - d41; w45 = r; d45 = t; }
  { double r = (w14*w45); tm_lane t = (w45)*d14 + (w14)*d45; w41 = r; d41 = t; }
  { double r = (w9-w41); tm_lane t = d9 - d41; w9 = r; d9 = t; }
  { double r = (w51*w16); tm_lane t = (w16)*d51 + (w51)*d16; w51 = r; d51 = t; }
  { double r = (w56*w48); tm_lane t = (w48)*d56 + (w56)*d48; w56 = r; d56 = t; }
  { double r = (w22*w65); tm_lane t = (w65)*d22 + (w22)*d65; w22 = r; d22 = t; }
  { double r = (w56+w22); tm_lane t = d56 + d22; w56 = r; d56 = t; }
  { double r = (w51*w56); tm_lane t = (w56)*d51 + (w51)*d56; w22 = r; d22 = t; }
  { double r = (w9+w22); tm_lane t = d9 + d22; w9 = r; d9 = t; }
  { double r = (w9/w13); tm_lane t = (d9 - r*d13)/w13; w9 = r; d9 = t; }
  y[0][98] = w9;
  dy[0][98] = d9;
  { double r = (w78*w52); tm_lane t = (w52)*d78 + (w78)*d52; w52 = r; d52 = t; }
  { double r = (w11*w82); tm_lane t = (w82)*d11 + (w11)*d82; w82 = r; d82 = t; }
  { double r = (w52+w82); tm_lane t = d52 + d82; w52 = r; d52 = t; }
  { double r = (w35*w80); tm_lane t = (w80)*d35 + (w35)*d80; w80 = r; d80 = t; }
  { double r = (w52+w80); tm_lane t = d52 + d80; w52 = r; d52 = t; }
  { double r = (w14*w56); tm_lane t = (w56)*d14 + (w14)*d56; w56 = r; d56 = t; }
  { double r = (w52+w56); tm_lane t = d52 + d56; w52 = r; d52 = t; }
  { double r = (w51*w45); tm_lane t = (w45)*d51 + (w51)*d45; w45 = r; d45 = t; }
  { double r = (w52+w45); tm_lane t = d52 + d45; w52 = r; d52 = t; }
  { double r = (w52/w13); tm_lane t = (d52 - r*d13)/w13; w52 = r; d52 = t; }
  y[0][99] = w52;
  dy[0][99] = d52;
  { double r = sqrt(w17); tm_lane t = d17/(2.*r); w17 = r; d17 = t; }
  { double r = (w13*w17); tm_lane t = (w17)*d13 + (w13)*d17; w17 = r; d17 = t; }
  { double r = (w78*w17); tm_lane t = (w17)*d78 + (w78)*d17; w78 = r; d78 = t; }
  { double r = (w78/w13); tm_lane t = (d78 - r*d13)/w13; w78 = r; d78 = t; }
  y[0][100] = w78;
  dy[0][100] = d78;
  { double r = (w17*w17); tm_lane t = (2.*w17)*d17; w78 = r; d78 = t; }
  { double r = (w17*w78); tm_lane t = (w78)*d17 + (w17)*d78; w52 = r; d52 = t; }
  { double r = (w11*w52); tm_lane t = (w52)*d11 + (w11)*d52; w11 = r; d11 = t; }
  { double r = (w11/w13); tm_lane t = (d11 - r*d13)/w13; w11 = r; d11 = t; }
  y[0][101] = w11;
  dy[0][101] = d11;
  { double r = (w35*w52); tm_lane t = (w52)*d35 + (w35)*d52; w35 = r; d35 = t; }
  { double r = (w35/w13); tm_lane t = (d35 - r*d13)/w13; w35 = r; d35 = t; }
  y[0][102] = w35;
  dy[0][102] = d35;
  { double r = (w78*w78); tm_lane t = (2.*w78)*d78; w78 = r; d78 = t; }
  { double r = (w17*w78); tm_lane t = (w78)*d17 + (w17)*d78; w17 = r; d17 = t; }
  { double r = (w14*w17); tm_lane t = (w17)*d14 + (w14)*d17; w14 = r; d14 = t; }
  { double r = (w14/w13); tm_lane t = (d14 - r*d13)/w13; w14 = r; d14 = t; }
  y[0][103] = w14;
  dy[0][103] = d14;
  { double r = (w51*w17); tm_lane t = (w17)*d51 + (w51)*d17; w51 = r; d51 = t; }
  { double r = (w51/w13); tm_lane t = (d51 - r*d13)/w13; w51 = r; d51 = t; }
  y[0][104] = w51;
  dy[0][104] = d51;
  w51 = x[3][15];
  d51 = dx[3][15];
  { double r = (w8*w51); tm_lane t = (w51)*d8 + (w8)*d51; w13 = r; d13 = t; }
  { double r = (w84*w84); tm_lane t = (2.*w84)*d84; w17 = r; d17 = t; }
  { double r = (w8*w8); tm_lane t = (2.*w8)*d8; w8 = r; d8 = t; }
  { double r = (w32*w32); tm_lane t = (2.*w32)*d32; w14 = r; d14 = t; }
  { double r = (w8+w14); tm_lane t = d8 + d14; w8 = r; d8 = t; }
  { double r = fmax(w17,w8); tm_lane t = (w17 >= w8 ? d17 : d8); w17 = r; d17 = t; }
  { double r = sqrt(w17); tm_lane t = d17/(2.*r); w17 = r; d17 = t; }
  { double r = (w17-w84); tm_lane t = d17 - d84; w84 = r; d84 = t; }
  { double r = fmax(w5,w84); tm_lane t = (w5 >= w84 ? tm_lane_zero : d84); w5 = r; d5 = t; }
  { double r = (w13*w5); tm_lane t = (w5)*d13 + (w13)*d5; w84 = r; d84 = t; }
  { double r = (w84/w17); tm_lane t = (d84 - r*d17)/w17; w84 = r; d84 = t; }
  { double r = (w32*w51); tm_lane t = (w51)*d32 + (w32)*d51; w32 = r; d32 = t; }
  w8 = x[3][16];
  d8 = dx[3][16];
  { double r = (w32*w8); tm_lane t = (w8)*d32 + (w32)*d8; w14 = r; d14 = t; }
  { double r = (w14*w5); tm_lane t = (w5)*d14 + (w14)*d5; w14 = r; d14 = t; }
  w20 = tm_sign(w20);
  { double r = (w14*w20); tm_lane t = (w20)*d14; w14 = r; d14 = t; }
  { double r = (w14/w17); tm_lane t = (d14 - r*d17)/w17; w14 = r; d14 = t; }
  { double r = (w84+w14); tm_lane t = d84 + d14; w84 = r; d84 = t; }
  { double r = (-w84); tm_lane t = -d84; w84 = r; d84 = t; }
  y[0][105] = w84;
  dy[0][105] = d84;
  { double r = (w13*w8); tm_lane t = (w8)*d13 + (w13)*d8; w13 = r; d13 = t; }
  { double r = (w13*w5); tm_lane t = (w5)*d13 + (w13)*d5; w13 = r; d13 = t; }
  { double r = (w13*w20); tm_lane t = (w20)*d13; w13 = r; d13 = t; }
  { double r = (w13/w17); tm_lane t = (d13 - r*d17)/w17; w13 = r; d13 = t; }
  { double r = (w32*w5); tm_lane t = (w5)*d32 + (w32)*d5; w32 = r; d32 = t; }
  { double r = (w32/w17); tm_lane t = (d32 - r*d17)/w17; w32 = r; d32 = t; }
  { double r = (w13-w32); tm_lane t = d13 - d32; w13 = r; d13 = t; }
  y[0][106] = w13;
  dy[0][106] = d13;
  { double r = (w51*w5); tm_lane t = (w5)*d51 + (w51)*d5; w51 = r; d51 = t; }
  y[0][107] = w51;
  dy[0][107] = d51;
  y[0][108] = w12;
  dy[0][108] = d12;
  y[0][109] = w37;
  dy[0][109] = d37;
  y[0][110] = w10;
  dy[0][110] = d10;
  y[0][111] = w34;
  dy[0][111] = d34;
  y[0][112] = w31;
  dy[0][112] = d31;
  y[0][113] = w91;
  dy[0][113] = d91;
}

/* the tangent Zhai loop: S samples of `decimation` dual steps each (symbolic/sensitivity.py) */
static int tm_tangent_chunk(const casadi_real** arg, casadi_real** res, int decimation) {
  enum { N = 10, NC = 31, NB = 65, NY = 114, M = 4, S = 50 };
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
      tm_step_dual(x, dx, y, dy);
      memcpy(c, c_next, sizeof c);
      memcpy(T, T_next, sizeof T);
    }
    t = c[3 * N] * dt;
    {
      const double* x[] = {c, c + N, &t, p};
      const tm_lane* dx[] = {T, T + N, 0, DP};
      double* y[] = {y_row};
      tm_lane* dy[] = {dy_row};
      tm_outputs_dual(x, dx, y, dy);
    }
    if (res[2]) {
      double* row = res[2] + (casadi_int)s * 135;
      row[0] = t;
      for (i = 0; i < 2 * N; ++i) row[1 + i] = c[i];
      for (i = 0; i < NY; ++i) row[1 + 2 * N + i] = y_row[i];
    }
    if (res[3]) for (j = 0; j < M; ++j) {
      double* col = res[3] + ((casadi_int)s * M + j) * 134;
      for (i = 0; i < 2 * N; ++i) col[i] = T[i][j];
      for (i = 0; i < NY; ++i) col[2 * N + i] = dy_row[i][j];
    }
  }
  if (res[0]) for (i = 0; i < NC; ++i) res[0][i] = c[i];
  if (res[1]) for (i = 0; i < 3 * N; ++i) for (j = 0; j < M; ++j) res[1][i + 3 * N * j] = T[i][j];
  return 0;
}
static const casadi_int tm_chunk_sp0[] = {31, 1, 0, 31, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30};
static const casadi_int tm_chunk_sp1[] = {30, 4, 0, 30, 60, 90, 120, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29};
static const casadi_int tm_chunk_sp2[] = {1, 1, 0, 1, 0};
static const casadi_int tm_chunk_sp3[] = {66, 1, 0, 66, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65};
static const casadi_int tm_chunk_sp4[] = {65, 4, 0, 65, 130, 195, 260, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64};
static const casadi_int tm_chunk_sp5[] = {31, 1, 0, 31, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30};
static const casadi_int tm_chunk_sp6[] = {30, 4, 0, 30, 60, 90, 120, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29};
static const casadi_int tm_chunk_sp7[] = {135, 50, 0, 135, 270, 405, 540, 675, 810, 945, 1080, 1215, 1350, 1485, 1620, 1755, 1890, 2025, 2160, 2295, 2430, 2565, 2700, 2835, 2970, 3105, 3240, 3375, 3510, 3645, 3780, 3915, 4050, 4185, 4320, 4455, 4590, 4725, 4860, 4995, 5130, 5265, 5400, 5535, 5670, 5805, 5940, 6075, 6210, 6345, 6480, 6615, 6750, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 134, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 134, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 134, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 134, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 134, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 134, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 134, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 134, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 134, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 134, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 134, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 134, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 134, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 134, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 134, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 134, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 134, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 134, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 134, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 134, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 134, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 134, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 134, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 134, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 134, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 134, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 134, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 134, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 134, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 134, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 134, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 134, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 134, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 134, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 134, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 134, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 134, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 134, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 134, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 134, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 134, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 134, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 134, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 134, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 134, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 134, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 134, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 134, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 134, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 134};
static const casadi_int tm_chunk_sp8[] = {134, 200, 0, 134, 268, 402, 536, 670, 804, 938, 1072, 1206, 1340, 1474, 1608, 1742, 1876, 2010, 2144, 2278, 2412, 2546, 2680, 2814, 2948, 3082, 3216, 3350, 3484, 3618, 3752, 3886, 4020, 4154, 4288, 4422, 4556, 4690, 4824, 4958, 5092, 5226, 5360, 5494, 5628, 5762, 5896, 6030, 6164, 6298, 6432, 6566, 6700, 6834, 6968, 7102, 7236, 7370, 7504, 7638, 7772, 7906, 8040, 8174, 8308, 8442, 8576, 8710, 8844, 8978, 9112, 9246, 9380, 9514, 9648, 9782, 9916, 10050, 10184, 10318, 10452, 10586, 10720, 10854, 10988, 11122, 11256, 11390, 11524, 11658, 11792, 11926, 12060, 12194, 12328, 12462, 12596, 12730, 12864, 12998, 13132, 13266, 13400, 13534, 13668, 13802, 13936, 14070, 14204, 14338, 14472, 14606, 14740, 14874, 15008, 15142, 15276, 15410, 15544, 15678, 15812, 15946, 16080, 16214, 16348, 16482, 16616, 16750, 16884, 17018, 17152, 17286, 17420, 17554, 17688, 17822, 17956, 18090, 18224, 18358, 18492, 18626, 18760, 18894, 19028, 19162, 19296, 19430, 19564, 19698, 19832, 19966, 20100, 20234, 20368, 20502, 20636, 20770, 20904, 21038, 21172, 21306, 21440, 21574, 21708, 21842, 21976, 22110, 22244, 22378, 22512, 22646, 22780, 22914, 23048, 23182, 23316, 23450, 23584, 23718, 23852, 23986, 24120, 24254, 24388, 24522, 24656, 24790, 24924, 25058, 25192, 25326, 25460, 25594, 25728, 25862, 25996, 26130, 26264, 26398, 26532, 26666, 26800, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133};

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
