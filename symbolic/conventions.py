"""Axes, signs and angle conventions shared by every part of the model.

Axes (right-handed, fixed to the ground or to the vehicle at rest):

* ``x`` longitudinal, positive in the running direction;
* ``y`` lateral, positive to the left; the motor shaft, the axle and the
  rotor spin axis are parallel to ``y``;
* ``z`` vertical, positive **upwards** (gravity acts along ``-z``).

Small rotations of a rigid body are ``roll`` about ``x``, ``pitch`` about ``y``
and ``yaw`` about ``z``, positive by the right-hand rule. A body point at
offset ``r = (r_x, r_y, r_z)`` from the body's reference point moves by
``theta x r`` (small-angle kinematics)::

    du_x =  pitch*r_z - yaw*r_y
    du_z =  roll*r_y  - pitch*r_x

Along the shaft, axial positions are measured from the non-drive-end bearing
(NDB, ``y = 0``) towards the drive-end bearing (DB, ``y = L1``) and the
pinion (``y = L1 + c``), as in the paper's Figure 3.

Angular positions in a bearing's radial plane, ``psi``, are measured from
``+x`` towards ``+z`` (paper Eq. 24: ``delta = X cos psi + Z sin psi``). The
rotor angle of the unbalance, ``psi_rot``, is measured from ``+z`` towards
``+x`` (paper Eq. 14: ``X + e sin psi_rot``, ``Z + e cos psi_rot``).

Vehicle and motor frames (``locomotive.py``): the vehicle frame runs with the
unit, x in the running direction; a wheelset's ``pitch`` is its rotation about
+y beyond the nominal rolling V t / R_w. Each traction motor is described in
its own **motor frame**, turned by 180 degrees about z against the vehicle
frame (x_m = -x, y_m = -y, z_m = z), so that its rotor spins about +y_m, as on
the test rig, while the wheels roll forwards; its bodies' coordinates
(``rotor_<i>_*``, ``housing_<i>_*``) are in that frame. Couplings between the
two frames are written as elongations (``linear_elements.py``) or as loads with
``x_sign = -1`` (``system.Load``).

Units are SI everywhere: m, kg, s, N, rad.
"""
