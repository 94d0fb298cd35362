<?xml version="1.0"?>
<!--
  The freegait hexapod (SPEC 1, 4): the robot described once. The MuJoCo body
  (freegait_driver/freegait_driver/models/hexapod.xml) is generated from this file by
  `ros2_ws/run freegait_driver mjcf`, the legs' kinematics of the sim, the driver and the MuJoCo
  body are read from it (freegait_msgs.description), and the driver and the sim node publish it on
  robot_description. freegait_driver/test/test_description.py fails where the two models disagree.

  Frames: REP 103 (x forward, y left, z up), SI units, angles in radians. base_link is the body
  centre, 0.06 m above the floor when the robot stands. Legs are numbered as in the paper
  (freegait_msgs.robot): 1 / 2 front left / right, 3 / 4 middle, 5 / 6 rear.

  Joint names, the convention a robot's URDF must follow for freegait (docs/hardware.md, "Your
  robot with ros2_control"): leg<i>_coxa (yaw, about the mount's z), leg<i>_femur and leg<i>_tibia
  (pitch, about the leg's y: positive tips the link down), each leg a chain base_link ->
  leg<i>_coxa_link -> leg<i>_femur_link -> leg<i>_tibia_link -> leg<i>_foot (a fixed joint to the
  centre of the foot sphere, the point the kinematics place).

  Geometry: the nominal feet are the kinematic sim's (freegait_sim HexapodParams: body_length
  0.20 m between front and rear nominal points, body_width 0.16 m between left and right). Each
  hip (the coxa joint) sits 0.045 m before its nominal foot on the line from the body centre
  through it, so that the leg swings along its workspace's tangential axis and reaches along its
  radial one (freegait_msgs.workspace). Links: coxa 0.015 m, femur 0.045 m, tibia 0.065 m to the
  centre of a 0.006 m foot sphere. The mounts' yaws are the directions of those lines.

  Masses (our choice, sized like a small servo-driven research hexapod): a 0.8 kg body (frame,
  battery, electronics: a 0.15 x 0.11 x 0.024 m box) and one servo-class 55 g mass per leg
  segment (a capsule of the link's length and radius: its inertia is the capsule's, as MuJoCo
  computes it), a 5 g foot sphere, 1.82 kg in all. Each joint is driven by a servo of the
  Dynamixel AX-12A class, by its data sheet (ROBOTIS AX-12A e-Manual, at 12 V): effort 1.5 N m,
  its stall torque; velocity 6.18 rad/s, its no-load speed (59 rpm); damping 0.242718 N m s /
  rad, their ratio: a DC motor's torque falls on a line from the stall torque at rest to none at
  the no-load speed, and the motor's back EMF is that damping (the data sheet gives no gear
  backlash: none is modelled).
  The link geometry is drawn as cylinders (URDF has no capsules); collision: the feet (spheres)
  and the body (the box) only.
-->
<robot name="freegait_hexapod">
  <link name="base_link">
    <visual>
      <geometry><box size="0.15 0.11 0.024"/></geometry>
      <material name="body"><color rgba="0.7 0.5 0.2 1"/></material>
    </visual>
    <collision>
      <geometry><box size="0.15 0.11 0.024"/></geometry>
    </collision>
    <inertial>
      <mass value="0.8"/>
      <inertia ixx="0.0008450666667" ixy="0" ixz="0" iyy="0.0015384" iyz="0" izz="0.002306666667"/>
    </inertial>
  </link>

  <!-- leg 1, front left: nominal foot (0.10, 0.08); the hip 0.045 m before it on the line
       from the body centre, the coxa's x along that line, outward (yaw 38.6598 deg) -->
  <joint name="leg1_coxa" type="revolute">
    <parent link="base_link"/>
    <child link="leg1_coxa_link"/>
    <origin xyz="0.064861 0.051889 0" rpy="0 0 0.6747407981625037"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.0471975511965976" upper="1.0471975511965976" effort="1.5" velocity="6.18"/>
    <dynamics damping="0.242718"/>
  </joint>
  <link name="leg1_coxa_link">
    <visual>
      <origin xyz="0.0075 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.007" length="0.015"/></geometry>
      <material name="link"><color rgba="0.3 0.3 0.35 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.0075 0 0"/>
      <mass value="0.055"/>
      <inertia ixx="1.244130137e-06" ixy="0" ixz="0" iyy="3.48180137e-06" iyz="0" izz="3.48180137e-06"/>
    </inertial>
  </link>
  <joint name="leg1_femur" type="revolute">
    <parent link="leg1_coxa_link"/>
    <child link="leg1_femur_link"/>
    <origin xyz="0.015 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.3962634015954636" upper="1.3962634015954636" effort="1.5" velocity="6.18"/>
    <dynamics damping="0.242718"/>
  </joint>
  <link name="leg1_femur_link">
    <visual>
      <origin xyz="0.0225 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.006" length="0.045"/></geometry>
      <material name="link"><color rgba="0.3 0.3 0.35 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.0225 0 0"/>
      <mass value="0.055"/>
      <inertia ixx="9.601132075e-07" ixy="0" ixz="0" iyy="1.346353302e-05" iyz="0" izz="1.346353302e-05"/>
    </inertial>
  </link>
  <joint name="leg1_tibia" type="revolute">
    <parent link="leg1_femur_link"/>
    <child link="leg1_tibia_link"/>
    <origin xyz="0.045 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.0" upper="2.792526803190927" effort="1.5" velocity="6.18"/>
    <dynamics damping="0.242718"/>
  </joint>
  <link name="leg1_tibia_link">
    <visual>
      <origin xyz="0.0325 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.005" length="0.065"/></geometry>
      <material name="link"><color rgba="0.3 0.3 0.35 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.0325 0 0"/>
      <mass value="0.055"/>
      <inertia ixx="6.747093023e-07" ixy="0" ixz="0" iyy="2.395377907e-05" iyz="0" izz="2.395377907e-05"/>
    </inertial>
  </link>
  <joint name="leg1_foot" type="fixed">
    <parent link="leg1_tibia_link"/>
    <child link="leg1_foot"/>
    <origin xyz="0.065 0 0" rpy="0 0 0"/>
  </joint>
  <link name="leg1_foot">
    <visual>
      <geometry><sphere radius="0.006"/></geometry>
      <material name="foot"><color rgba="0.1 0.1 0.1 1"/></material>
    </visual>
    <collision>
      <geometry><sphere radius="0.006"/></geometry>
    </collision>
    <inertial>
      <mass value="0.005"/>
      <inertia ixx="7.2e-08" ixy="0" ixz="0" iyy="7.2e-08" iyz="0" izz="7.2e-08"/>
    </inertial>
  </link>

  <!-- leg 2, front right: nominal foot (0.10, -0.08); the hip 0.045 m before it on the line
       from the body centre, the coxa's x along that line, outward (yaw -38.6598 deg) -->
  <joint name="leg2_coxa" type="revolute">
    <parent link="base_link"/>
    <child link="leg2_coxa_link"/>
    <origin xyz="0.064861 -0.051889 0" rpy="0 0 -0.6747407981625037"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.0471975511965976" upper="1.0471975511965976" effort="1.5" velocity="6.18"/>
    <dynamics damping="0.242718"/>
  </joint>
  <link name="leg2_coxa_link">
    <visual>
      <origin xyz="0.0075 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.007" length="0.015"/></geometry>
      <material name="link"><color rgba="0.3 0.3 0.35 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.0075 0 0"/>
      <mass value="0.055"/>
      <inertia ixx="1.244130137e-06" ixy="0" ixz="0" iyy="3.48180137e-06" iyz="0" izz="3.48180137e-06"/>
    </inertial>
  </link>
  <joint name="leg2_femur" type="revolute">
    <parent link="leg2_coxa_link"/>
    <child link="leg2_femur_link"/>
    <origin xyz="0.015 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.3962634015954636" upper="1.3962634015954636" effort="1.5" velocity="6.18"/>
    <dynamics damping="0.242718"/>
  </joint>
  <link name="leg2_femur_link">
    <visual>
      <origin xyz="0.0225 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.006" length="0.045"/></geometry>
      <material name="link"><color rgba="0.3 0.3 0.35 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.0225 0 0"/>
      <mass value="0.055"/>
      <inertia ixx="9.601132075e-07" ixy="0" ixz="0" iyy="1.346353302e-05" iyz="0" izz="1.346353302e-05"/>
    </inertial>
  </link>
  <joint name="leg2_tibia" type="revolute">
    <parent link="leg2_femur_link"/>
    <child link="leg2_tibia_link"/>
    <origin xyz="0.045 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.0" upper="2.792526803190927" effort="1.5" velocity="6.18"/>
    <dynamics damping="0.242718"/>
  </joint>
  <link name="leg2_tibia_link">
    <visual>
      <origin xyz="0.0325 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.005" length="0.065"/></geometry>
      <material name="link"><color rgba="0.3 0.3 0.35 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.0325 0 0"/>
      <mass value="0.055"/>
      <inertia ixx="6.747093023e-07" ixy="0" ixz="0" iyy="2.395377907e-05" iyz="0" izz="2.395377907e-05"/>
    </inertial>
  </link>
  <joint name="leg2_foot" type="fixed">
    <parent link="leg2_tibia_link"/>
    <child link="leg2_foot"/>
    <origin xyz="0.065 0 0" rpy="0 0 0"/>
  </joint>
  <link name="leg2_foot">
    <visual>
      <geometry><sphere radius="0.006"/></geometry>
      <material name="foot"><color rgba="0.1 0.1 0.1 1"/></material>
    </visual>
    <collision>
      <geometry><sphere radius="0.006"/></geometry>
    </collision>
    <inertial>
      <mass value="0.005"/>
      <inertia ixx="7.2e-08" ixy="0" ixz="0" iyy="7.2e-08" iyz="0" izz="7.2e-08"/>
    </inertial>
  </link>

  <!-- leg 3, middle left: nominal foot (0.00, 0.08); the hip 0.045 m before it on the line
       from the body centre, the coxa's x along that line, outward (yaw 90.0000 deg) -->
  <joint name="leg3_coxa" type="revolute">
    <parent link="base_link"/>
    <child link="leg3_coxa_link"/>
    <origin xyz="0.000000 0.035000 0" rpy="0 0 1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.0471975511965976" upper="1.0471975511965976" effort="1.5" velocity="6.18"/>
    <dynamics damping="0.242718"/>
  </joint>
  <link name="leg3_coxa_link">
    <visual>
      <origin xyz="0.0075 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.007" length="0.015"/></geometry>
      <material name="link"><color rgba="0.3 0.3 0.35 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.0075 0 0"/>
      <mass value="0.055"/>
      <inertia ixx="1.244130137e-06" ixy="0" ixz="0" iyy="3.48180137e-06" iyz="0" izz="3.48180137e-06"/>
    </inertial>
  </link>
  <joint name="leg3_femur" type="revolute">
    <parent link="leg3_coxa_link"/>
    <child link="leg3_femur_link"/>
    <origin xyz="0.015 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.3962634015954636" upper="1.3962634015954636" effort="1.5" velocity="6.18"/>
    <dynamics damping="0.242718"/>
  </joint>
  <link name="leg3_femur_link">
    <visual>
      <origin xyz="0.0225 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.006" length="0.045"/></geometry>
      <material name="link"><color rgba="0.3 0.3 0.35 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.0225 0 0"/>
      <mass value="0.055"/>
      <inertia ixx="9.601132075e-07" ixy="0" ixz="0" iyy="1.346353302e-05" iyz="0" izz="1.346353302e-05"/>
    </inertial>
  </link>
  <joint name="leg3_tibia" type="revolute">
    <parent link="leg3_femur_link"/>
    <child link="leg3_tibia_link"/>
    <origin xyz="0.045 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.0" upper="2.792526803190927" effort="1.5" velocity="6.18"/>
    <dynamics damping="0.242718"/>
  </joint>
  <link name="leg3_tibia_link">
    <visual>
      <origin xyz="0.0325 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.005" length="0.065"/></geometry>
      <material name="link"><color rgba="0.3 0.3 0.35 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.0325 0 0"/>
      <mass value="0.055"/>
      <inertia ixx="6.747093023e-07" ixy="0" ixz="0" iyy="2.395377907e-05" iyz="0" izz="2.395377907e-05"/>
    </inertial>
  </link>
  <joint name="leg3_foot" type="fixed">
    <parent link="leg3_tibia_link"/>
    <child link="leg3_foot"/>
    <origin xyz="0.065 0 0" rpy="0 0 0"/>
  </joint>
  <link name="leg3_foot">
    <visual>
      <geometry><sphere radius="0.006"/></geometry>
      <material name="foot"><color rgba="0.1 0.1 0.1 1"/></material>
    </visual>
    <collision>
      <geometry><sphere radius="0.006"/></geometry>
    </collision>
    <inertial>
      <mass value="0.005"/>
      <inertia ixx="7.2e-08" ixy="0" ixz="0" iyy="7.2e-08" iyz="0" izz="7.2e-08"/>
    </inertial>
  </link>

  <!-- leg 4, middle right: nominal foot (0.00, -0.08); the hip 0.045 m before it on the line
       from the body centre, the coxa's x along that line, outward (yaw -90.0000 deg) -->
  <joint name="leg4_coxa" type="revolute">
    <parent link="base_link"/>
    <child link="leg4_coxa_link"/>
    <origin xyz="0.000000 -0.035000 0" rpy="0 0 -1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.0471975511965976" upper="1.0471975511965976" effort="1.5" velocity="6.18"/>
    <dynamics damping="0.242718"/>
  </joint>
  <link name="leg4_coxa_link">
    <visual>
      <origin xyz="0.0075 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.007" length="0.015"/></geometry>
      <material name="link"><color rgba="0.3 0.3 0.35 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.0075 0 0"/>
      <mass value="0.055"/>
      <inertia ixx="1.244130137e-06" ixy="0" ixz="0" iyy="3.48180137e-06" iyz="0" izz="3.48180137e-06"/>
    </inertial>
  </link>
  <joint name="leg4_femur" type="revolute">
    <parent link="leg4_coxa_link"/>
    <child link="leg4_femur_link"/>
    <origin xyz="0.015 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.3962634015954636" upper="1.3962634015954636" effort="1.5" velocity="6.18"/>
    <dynamics damping="0.242718"/>
  </joint>
  <link name="leg4_femur_link">
    <visual>
      <origin xyz="0.0225 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.006" length="0.045"/></geometry>
      <material name="link"><color rgba="0.3 0.3 0.35 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.0225 0 0"/>
      <mass value="0.055"/>
      <inertia ixx="9.601132075e-07" ixy="0" ixz="0" iyy="1.346353302e-05" iyz="0" izz="1.346353302e-05"/>
    </inertial>
  </link>
  <joint name="leg4_tibia" type="revolute">
    <parent link="leg4_femur_link"/>
    <child link="leg4_tibia_link"/>
    <origin xyz="0.045 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.0" upper="2.792526803190927" effort="1.5" velocity="6.18"/>
    <dynamics damping="0.242718"/>
  </joint>
  <link name="leg4_tibia_link">
    <visual>
      <origin xyz="0.0325 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.005" length="0.065"/></geometry>
      <material name="link"><color rgba="0.3 0.3 0.35 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.0325 0 0"/>
      <mass value="0.055"/>
      <inertia ixx="6.747093023e-07" ixy="0" ixz="0" iyy="2.395377907e-05" iyz="0" izz="2.395377907e-05"/>
    </inertial>
  </link>
  <joint name="leg4_foot" type="fixed">
    <parent link="leg4_tibia_link"/>
    <child link="leg4_foot"/>
    <origin xyz="0.065 0 0" rpy="0 0 0"/>
  </joint>
  <link name="leg4_foot">
    <visual>
      <geometry><sphere radius="0.006"/></geometry>
      <material name="foot"><color rgba="0.1 0.1 0.1 1"/></material>
    </visual>
    <collision>
      <geometry><sphere radius="0.006"/></geometry>
    </collision>
    <inertial>
      <mass value="0.005"/>
      <inertia ixx="7.2e-08" ixy="0" ixz="0" iyy="7.2e-08" iyz="0" izz="7.2e-08"/>
    </inertial>
  </link>

  <!-- leg 5, rear left: nominal foot (-0.10, 0.08); the hip 0.045 m before it on the line
       from the body centre, the coxa's x along that line, outward (yaw 141.3402 deg) -->
  <joint name="leg5_coxa" type="revolute">
    <parent link="base_link"/>
    <child link="leg5_coxa_link"/>
    <origin xyz="-0.064861 0.051889 0" rpy="0 0 2.4668518554272896"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.0471975511965976" upper="1.0471975511965976" effort="1.5" velocity="6.18"/>
    <dynamics damping="0.242718"/>
  </joint>
  <link name="leg5_coxa_link">
    <visual>
      <origin xyz="0.0075 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.007" length="0.015"/></geometry>
      <material name="link"><color rgba="0.3 0.3 0.35 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.0075 0 0"/>
      <mass value="0.055"/>
      <inertia ixx="1.244130137e-06" ixy="0" ixz="0" iyy="3.48180137e-06" iyz="0" izz="3.48180137e-06"/>
    </inertial>
  </link>
  <joint name="leg5_femur" type="revolute">
    <parent link="leg5_coxa_link"/>
    <child link="leg5_femur_link"/>
    <origin xyz="0.015 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.3962634015954636" upper="1.3962634015954636" effort="1.5" velocity="6.18"/>
    <dynamics damping="0.242718"/>
  </joint>
  <link name="leg5_femur_link">
    <visual>
      <origin xyz="0.0225 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.006" length="0.045"/></geometry>
      <material name="link"><color rgba="0.3 0.3 0.35 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.0225 0 0"/>
      <mass value="0.055"/>
      <inertia ixx="9.601132075e-07" ixy="0" ixz="0" iyy="1.346353302e-05" iyz="0" izz="1.346353302e-05"/>
    </inertial>
  </link>
  <joint name="leg5_tibia" type="revolute">
    <parent link="leg5_femur_link"/>
    <child link="leg5_tibia_link"/>
    <origin xyz="0.045 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.0" upper="2.792526803190927" effort="1.5" velocity="6.18"/>
    <dynamics damping="0.242718"/>
  </joint>
  <link name="leg5_tibia_link">
    <visual>
      <origin xyz="0.0325 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.005" length="0.065"/></geometry>
      <material name="link"><color rgba="0.3 0.3 0.35 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.0325 0 0"/>
      <mass value="0.055"/>
      <inertia ixx="6.747093023e-07" ixy="0" ixz="0" iyy="2.395377907e-05" iyz="0" izz="2.395377907e-05"/>
    </inertial>
  </link>
  <joint name="leg5_foot" type="fixed">
    <parent link="leg5_tibia_link"/>
    <child link="leg5_foot"/>
    <origin xyz="0.065 0 0" rpy="0 0 0"/>
  </joint>
  <link name="leg5_foot">
    <visual>
      <geometry><sphere radius="0.006"/></geometry>
      <material name="foot"><color rgba="0.1 0.1 0.1 1"/></material>
    </visual>
    <collision>
      <geometry><sphere radius="0.006"/></geometry>
    </collision>
    <inertial>
      <mass value="0.005"/>
      <inertia ixx="7.2e-08" ixy="0" ixz="0" iyy="7.2e-08" iyz="0" izz="7.2e-08"/>
    </inertial>
  </link>

  <!-- leg 6, rear right: nominal foot (-0.10, -0.08); the hip 0.045 m before it on the line
       from the body centre, the coxa's x along that line, outward (yaw -141.3402 deg) -->
  <joint name="leg6_coxa" type="revolute">
    <parent link="base_link"/>
    <child link="leg6_coxa_link"/>
    <origin xyz="-0.064861 -0.051889 0" rpy="0 0 -2.4668518554272896"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.0471975511965976" upper="1.0471975511965976" effort="1.5" velocity="6.18"/>
    <dynamics damping="0.242718"/>
  </joint>
  <link name="leg6_coxa_link">
    <visual>
      <origin xyz="0.0075 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.007" length="0.015"/></geometry>
      <material name="link"><color rgba="0.3 0.3 0.35 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.0075 0 0"/>
      <mass value="0.055"/>
      <inertia ixx="1.244130137e-06" ixy="0" ixz="0" iyy="3.48180137e-06" iyz="0" izz="3.48180137e-06"/>
    </inertial>
  </link>
  <joint name="leg6_femur" type="revolute">
    <parent link="leg6_coxa_link"/>
    <child link="leg6_femur_link"/>
    <origin xyz="0.015 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.3962634015954636" upper="1.3962634015954636" effort="1.5" velocity="6.18"/>
    <dynamics damping="0.242718"/>
  </joint>
  <link name="leg6_femur_link">
    <visual>
      <origin xyz="0.0225 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.006" length="0.045"/></geometry>
      <material name="link"><color rgba="0.3 0.3 0.35 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.0225 0 0"/>
      <mass value="0.055"/>
      <inertia ixx="9.601132075e-07" ixy="0" ixz="0" iyy="1.346353302e-05" iyz="0" izz="1.346353302e-05"/>
    </inertial>
  </link>
  <joint name="leg6_tibia" type="revolute">
    <parent link="leg6_femur_link"/>
    <child link="leg6_tibia_link"/>
    <origin xyz="0.045 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.0" upper="2.792526803190927" effort="1.5" velocity="6.18"/>
    <dynamics damping="0.242718"/>
  </joint>
  <link name="leg6_tibia_link">
    <visual>
      <origin xyz="0.0325 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.005" length="0.065"/></geometry>
      <material name="link"><color rgba="0.3 0.3 0.35 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.0325 0 0"/>
      <mass value="0.055"/>
      <inertia ixx="6.747093023e-07" ixy="0" ixz="0" iyy="2.395377907e-05" iyz="0" izz="2.395377907e-05"/>
    </inertial>
  </link>
  <joint name="leg6_foot" type="fixed">
    <parent link="leg6_tibia_link"/>
    <child link="leg6_foot"/>
    <origin xyz="0.065 0 0" rpy="0 0 0"/>
  </joint>
  <link name="leg6_foot">
    <visual>
      <geometry><sphere radius="0.006"/></geometry>
      <material name="foot"><color rgba="0.1 0.1 0.1 1"/></material>
    </visual>
    <collision>
      <geometry><sphere radius="0.006"/></geometry>
    </collision>
    <inertial>
      <mass value="0.005"/>
      <inertia ixx="7.2e-08" ixy="0" ixz="0" iyy="7.2e-08" iyz="0" izz="7.2e-08"/>
    </inertial>
  </link>
</robot>
