<!--
  The freegait hexapod as a physical body, for MuJoCo: generated from the robot's URDF
  (freegait_msgs/urdf/hexapod.urdf, whose comment gives its geometry, masses and servos) by
  `ros2_ws/run freegait_driver mjcf --out freegait_driver/freegait_driver/models/hexapod.xml`;
  edit the URDF, or mjcf.py for what follows, and run it again. Body frame REP 103: x forward,
  y left, z up; SI units, angles in degrees (compiler).

  The servos by their data sheet (ROBOTIS AX-12A e-Manual, at 12 V: stall torque 1.5 N m,
  no-load speed 59 rpm = 6.18 rad/s; no gear backlash given, none modelled): each joint is
  driven by a position actuator, the servo's position loop, its torque limited to the URDF's
  effort, the stall torque, and the joint carries the URDF's damping, the stall torque over the
  no-load speed (0.242718 N m s / rad, the motor's back EMF), so that the torque the servo gives
  falls on the data sheet's speed-torque line, from 1.5 N m at rest to none at 6.18 rad/s
  (freegait_driver/test/test_mujoco_hardware.py measures both on the model). MuJoCo's own
  (freegait_driver/freegait_driver/mjcf.py): the servo's reflected rotor inertia (armature
  0.005 kg m^2) and its position loop's gains (our choice): stiffness 20 N m / rad, and a
  derivative 0.39 N m s / rad inside the torque limit, so that with the back EMF the loop is
  critically damped, 2 sqrt(20 * 0.005) = 0.63 (on the back EMF alone the legs ring and, at
  moments, fewer than three feet carry the body; docs/hardware.md). The feet's
  contacts are stiffer than MuJoCo's default (solref time constant 0.004 s, twice the timestep,
  against 0.02 s: a foot of 5 g under a tripod's load sank 2-3 mm into the floor), with a
  sliding friction of 1.0 (rubber foot pads on a floor). Only the feet and the body touch the
  floor (a body touching it is a fall); the legs' links collide with nothing.
-->
<mujoco model="freegait_hexapod">
  <compiler angle="degree" autolimits="true"/>
  <option timestep="0.002" integrator="implicitfast"/>

  <default>
    <joint type="hinge" armature="0.005"/>
    <position kp="20" kv="0.39" inheritrange="1"/>
    <default class="link">
      <geom type="capsule" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1"/>
    </default>
    <default class="foot">
      <geom type="sphere" contype="1" conaffinity="0" solref="0.004 1"
            friction="1.0 0.005 0.0001" rgba="0.1 0.1 0.1 1"/>
    </default>
  </default>

  <worldbody>
    <!-- a flat floor; on a terrain with holes mujoco_body.floor_with_holes makes it a height field
         of the terrain's cells -->
    <geom name="floor" type="plane" size="5 5 0.1" contype="1" conaffinity="1"/>
    <body name="base_link" pos="0 0 0.06">
      <freejoint name="root"/>
      <geom name="body" type="box" size="0.075 0.055 0.012" mass="0.8"
            contype="1" conaffinity="0" rgba="0.7 0.5 0.2 1"/>
      <!-- leg 1, its hip turned 38.6598 deg -->
      <body name="leg1_coxa_link" pos="0.064861 0.051889 0" euler="0 0 38.6598">
        <joint name="leg1_coxa" axis="0 0 1" range="-60.0000 60.0000" damping="0.242718"/>
        <geom class="link" fromto="0 0 0 0.015 0 0" size="0.007" mass="0.055"/>
        <body name="leg1_femur_link" pos="0.015 0 0">
          <joint name="leg1_femur" axis="0 1 0" range="-80.0000 80.0000" damping="0.242718"/>
          <geom class="link" fromto="0 0 0 0.045 0 0" size="0.006" mass="0.055"/>
          <body name="leg1_tibia_link" pos="0.045 0 0">
            <joint name="leg1_tibia" axis="0 1 0" range="0.0000 160.0000" damping="0.242718"/>
            <geom class="link" fromto="0 0 0 0.065 0 0" size="0.005" mass="0.055"/>
            <geom name="leg1_foot" class="foot" pos="0.065 0 0" size="0.006" mass="0.005"/>
            <site name="leg1_foot" pos="0.065 0 0"/>
          </body>
        </body>
      </body>
      <!-- leg 2, its hip turned -38.6598 deg -->
      <body name="leg2_coxa_link" pos="0.064861 -0.051889 0" euler="0 0 -38.6598">
        <joint name="leg2_coxa" axis="0 0 1" range="-60.0000 60.0000" damping="0.242718"/>
        <geom class="link" fromto="0 0 0 0.015 0 0" size="0.007" mass="0.055"/>
        <body name="leg2_femur_link" pos="0.015 0 0">
          <joint name="leg2_femur" axis="0 1 0" range="-80.0000 80.0000" damping="0.242718"/>
          <geom class="link" fromto="0 0 0 0.045 0 0" size="0.006" mass="0.055"/>
          <body name="leg2_tibia_link" pos="0.045 0 0">
            <joint name="leg2_tibia" axis="0 1 0" range="0.0000 160.0000" damping="0.242718"/>
            <geom class="link" fromto="0 0 0 0.065 0 0" size="0.005" mass="0.055"/>
            <geom name="leg2_foot" class="foot" pos="0.065 0 0" size="0.006" mass="0.005"/>
            <site name="leg2_foot" pos="0.065 0 0"/>
          </body>
        </body>
      </body>
      <!-- leg 3, its hip turned 90.0000 deg -->
      <body name="leg3_coxa_link" pos="0 0.035 0" euler="0 0 90.0000">
        <joint name="leg3_coxa" axis="0 0 1" range="-60.0000 60.0000" damping="0.242718"/>
        <geom class="link" fromto="0 0 0 0.015 0 0" size="0.007" mass="0.055"/>
        <body name="leg3_femur_link" pos="0.015 0 0">
          <joint name="leg3_femur" axis="0 1 0" range="-80.0000 80.0000" damping="0.242718"/>
          <geom class="link" fromto="0 0 0 0.045 0 0" size="0.006" mass="0.055"/>
          <body name="leg3_tibia_link" pos="0.045 0 0">
            <joint name="leg3_tibia" axis="0 1 0" range="0.0000 160.0000" damping="0.242718"/>
            <geom class="link" fromto="0 0 0 0.065 0 0" size="0.005" mass="0.055"/>
            <geom name="leg3_foot" class="foot" pos="0.065 0 0" size="0.006" mass="0.005"/>
            <site name="leg3_foot" pos="0.065 0 0"/>
          </body>
        </body>
      </body>
      <!-- leg 4, its hip turned -90.0000 deg -->
      <body name="leg4_coxa_link" pos="0 -0.035 0" euler="0 0 -90.0000">
        <joint name="leg4_coxa" axis="0 0 1" range="-60.0000 60.0000" damping="0.242718"/>
        <geom class="link" fromto="0 0 0 0.015 0 0" size="0.007" mass="0.055"/>
        <body name="leg4_femur_link" pos="0.015 0 0">
          <joint name="leg4_femur" axis="0 1 0" range="-80.0000 80.0000" damping="0.242718"/>
          <geom class="link" fromto="0 0 0 0.045 0 0" size="0.006" mass="0.055"/>
          <body name="leg4_tibia_link" pos="0.045 0 0">
            <joint name="leg4_tibia" axis="0 1 0" range="0.0000 160.0000" damping="0.242718"/>
            <geom class="link" fromto="0 0 0 0.065 0 0" size="0.005" mass="0.055"/>
            <geom name="leg4_foot" class="foot" pos="0.065 0 0" size="0.006" mass="0.005"/>
            <site name="leg4_foot" pos="0.065 0 0"/>
          </body>
        </body>
      </body>
      <!-- leg 5, its hip turned 141.3402 deg -->
      <body name="leg5_coxa_link" pos="-0.064861 0.051889 0" euler="0 0 141.3402">
        <joint name="leg5_coxa" axis="0 0 1" range="-60.0000 60.0000" damping="0.242718"/>
        <geom class="link" fromto="0 0 0 0.015 0 0" size="0.007" mass="0.055"/>
        <body name="leg5_femur_link" pos="0.015 0 0">
          <joint name="leg5_femur" axis="0 1 0" range="-80.0000 80.0000" damping="0.242718"/>
          <geom class="link" fromto="0 0 0 0.045 0 0" size="0.006" mass="0.055"/>
          <body name="leg5_tibia_link" pos="0.045 0 0">
            <joint name="leg5_tibia" axis="0 1 0" range="0.0000 160.0000" damping="0.242718"/>
            <geom class="link" fromto="0 0 0 0.065 0 0" size="0.005" mass="0.055"/>
            <geom name="leg5_foot" class="foot" pos="0.065 0 0" size="0.006" mass="0.005"/>
            <site name="leg5_foot" pos="0.065 0 0"/>
          </body>
        </body>
      </body>
      <!-- leg 6, its hip turned -141.3402 deg -->
      <body name="leg6_coxa_link" pos="-0.064861 -0.051889 0" euler="0 0 -141.3402">
        <joint name="leg6_coxa" axis="0 0 1" range="-60.0000 60.0000" damping="0.242718"/>
        <geom class="link" fromto="0 0 0 0.015 0 0" size="0.007" mass="0.055"/>
        <body name="leg6_femur_link" pos="0.015 0 0">
          <joint name="leg6_femur" axis="0 1 0" range="-80.0000 80.0000" damping="0.242718"/>
          <geom class="link" fromto="0 0 0 0.045 0 0" size="0.006" mass="0.055"/>
          <body name="leg6_tibia_link" pos="0.045 0 0">
            <joint name="leg6_tibia" axis="0 1 0" range="0.0000 160.0000" damping="0.242718"/>
            <geom class="link" fromto="0 0 0 0.065 0 0" size="0.005" mass="0.055"/>
            <geom name="leg6_foot" class="foot" pos="0.065 0 0" size="0.006" mass="0.005"/>
            <site name="leg6_foot" pos="0.065 0 0"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <actuator>
    <position name="leg1_coxa" joint="leg1_coxa" forcerange="-1.5 1.5"/>
    <position name="leg1_femur" joint="leg1_femur" forcerange="-1.5 1.5"/>
    <position name="leg1_tibia" joint="leg1_tibia" forcerange="-1.5 1.5"/>
    <position name="leg2_coxa" joint="leg2_coxa" forcerange="-1.5 1.5"/>
    <position name="leg2_femur" joint="leg2_femur" forcerange="-1.5 1.5"/>
    <position name="leg2_tibia" joint="leg2_tibia" forcerange="-1.5 1.5"/>
    <position name="leg3_coxa" joint="leg3_coxa" forcerange="-1.5 1.5"/>
    <position name="leg3_femur" joint="leg3_femur" forcerange="-1.5 1.5"/>
    <position name="leg3_tibia" joint="leg3_tibia" forcerange="-1.5 1.5"/>
    <position name="leg4_coxa" joint="leg4_coxa" forcerange="-1.5 1.5"/>
    <position name="leg4_femur" joint="leg4_femur" forcerange="-1.5 1.5"/>
    <position name="leg4_tibia" joint="leg4_tibia" forcerange="-1.5 1.5"/>
    <position name="leg5_coxa" joint="leg5_coxa" forcerange="-1.5 1.5"/>
    <position name="leg5_femur" joint="leg5_femur" forcerange="-1.5 1.5"/>
    <position name="leg5_tibia" joint="leg5_tibia" forcerange="-1.5 1.5"/>
    <position name="leg6_coxa" joint="leg6_coxa" forcerange="-1.5 1.5"/>
    <position name="leg6_femur" joint="leg6_femur" forcerange="-1.5 1.5"/>
    <position name="leg6_tibia" joint="leg6_tibia" forcerange="-1.5 1.5"/>
  </actuator>
</mujoco>
