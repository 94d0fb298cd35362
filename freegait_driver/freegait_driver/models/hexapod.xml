<!--
  The freegait hexapod as a physical body (issue 18), for MuJoCo. Body frame REP 103: x forward,
  y left, z up; SI units, angles in degrees (compiler). Legs numbered as in the paper (SPEC 1):
  1 / 2 front left / right, 3 / 4 middle, 5 / 6 rear.

  Geometry: the nominal feet are the kinematic sim's (freegait_sim HexapodParams: body_length
  0.20 m between front and rear nominal points, body_width 0.16 m between left and right), on the
  ground under a body whose centre stands 0.06 m high. Each hip (the coxa's yaw joint) sits
  0.045 m before its nominal foot on the line from the body centre through it, so the leg swings
  along its workspace's tangential axis t and reaches along its radial axis u
  (freegait_msgs.workspace). Three joints per leg: coxa yaw about z, femur and tibia pitch about
  the leg's local y (positive: the link tips down). Links: coxa 0.015 m, femur 0.045 m, tibia
  0.065 m to the centre of a 0.006 m foot sphere. freegait_driver/test/test_mujoco_body.py checks
  this file against the sim's parameters.

  Masses (our choice, sized like a small servo-driven research hexapod): a 0.8 kg body (frame,
  battery, electronics) and one servo-class 55 g mass per leg segment, 1.82 kg in all. The joints
  carry a servo's reflected rotor inertia (armature 0.005 kg m^2); each is driven by a position
  actuator, stiffness 20 N m / rad, torque limited to 1.5 N m (the stall torque of a Dynamixel
  AX-12A class servo, 1.5 N m at 12 V, from its data sheet), with the damping of a servo's
  position loop, 0.6 N m s / rad (our choice: about critical, 2 sqrt(20 * 0.005) = 0.63; with a
  bare friction of 0.05 the legs rang at 10 Hz and a landing foot bounced the body off its feet).
  The feet's contacts are stiffer than MuJoCo's default (solref time constant 0.004 s, twice the
  timestep, against 0.02 s: a foot of 5 g under a tripod's load sank 2-3 mm into the floor).
  Only the feet and the body touch the floor (a body touching it is a fall); the legs' links
  collide with nothing.
-->
<mujoco model="freegait_hexapod">
  <compiler angle="degree" autolimits="true"/>
  <option timestep="0.002" integrator="implicitfast"/>

  <default>
    <joint type="hinge" armature="0.005" damping="0.6"/>
    <position kp="20" forcerange="-1.5 1.5" inheritrange="1"/>
    <default class="coxa">
      <joint axis="0 0 1" range="-60 60"/>
    </default>
    <default class="femur">
      <joint axis="0 1 0" range="-80 80"/>
    </default>
    <default class="tibia">
      <joint axis="0 1 0" range="0 160"/>
    </default>
    <default class="link">
      <geom type="capsule" mass="0.055" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1"/>
    </default>
    <default class="foot">
      <!-- sliding friction 1.0 (rubber foot pads on a floor) -->
      <geom type="sphere" size="0.006" mass="0.005" contype="1" conaffinity="0" solref="0.004 1"
            friction="1.0 0.005 0.0001" rgba="0.1 0.1 0.1 1"/>
    </default>
  </default>

  <worldbody>
    <!-- a flat floor; on a terrain with holes mujoco_body.floor_with_holes makes it a height field
         of the terrain's cells -->
    <geom name="floor" type="plane" size="5 5 0.1" contype="1" conaffinity="1"/>
    <body name="base_link" pos="0 0 0.06">
      <freejoint name="root"/>
      <geom name="body" type="box" size="0.075 0.055 0.012" mass="0.8" contype="1" conaffinity="0"
            rgba="0.7 0.5 0.2 1"/>
      <!-- leg 1, front left: nominal foot (0.10, 0.08); hip 0.045 m before it on the line from
           the body centre, local x along that line, outward (yaw 38.6598 deg) -->
      <body name="leg1_coxa" pos="0.064861 0.051889 0" euler="0 0 38.6598">
        <joint name="leg1_coxa" class="coxa"/>
        <geom class="link" fromto="0 0 0 0.015 0 0" size="0.007"/>
        <body name="leg1_femur" pos="0.015 0 0">
          <joint name="leg1_femur" class="femur"/>
          <geom class="link" fromto="0 0 0 0.045 0 0" size="0.006"/>
          <body name="leg1_tibia" pos="0.045 0 0">
            <joint name="leg1_tibia" class="tibia"/>
            <geom class="link" fromto="0 0 0 0.065 0 0" size="0.005"/>
            <geom name="leg1_foot" class="foot" pos="0.065 0 0"/>
            <site name="leg1_foot" pos="0.065 0 0"/>
          </body>
        </body>
      </body>
      <!-- leg 2, front right: nominal foot (0.10, -0.08); hip 0.045 m before it on the line from
           the body centre, local x along that line, outward (yaw -38.6598 deg) -->
      <body name="leg2_coxa" pos="0.064861 -0.051889 0" euler="0 0 -38.6598">
        <joint name="leg2_coxa" class="coxa"/>
        <geom class="link" fromto="0 0 0 0.015 0 0" size="0.007"/>
        <body name="leg2_femur" pos="0.015 0 0">
          <joint name="leg2_femur" class="femur"/>
          <geom class="link" fromto="0 0 0 0.045 0 0" size="0.006"/>
          <body name="leg2_tibia" pos="0.045 0 0">
            <joint name="leg2_tibia" class="tibia"/>
            <geom class="link" fromto="0 0 0 0.065 0 0" size="0.005"/>
            <geom name="leg2_foot" class="foot" pos="0.065 0 0"/>
            <site name="leg2_foot" pos="0.065 0 0"/>
          </body>
        </body>
      </body>
      <!-- leg 3, middle left: nominal foot (0.00, 0.08); hip 0.045 m before it on the line from
           the body centre, local x along that line, outward (yaw 90.0000 deg) -->
      <body name="leg3_coxa" pos="0.000000 0.035000 0" euler="0 0 90.0000">
        <joint name="leg3_coxa" class="coxa"/>
        <geom class="link" fromto="0 0 0 0.015 0 0" size="0.007"/>
        <body name="leg3_femur" pos="0.015 0 0">
          <joint name="leg3_femur" class="femur"/>
          <geom class="link" fromto="0 0 0 0.045 0 0" size="0.006"/>
          <body name="leg3_tibia" pos="0.045 0 0">
            <joint name="leg3_tibia" class="tibia"/>
            <geom class="link" fromto="0 0 0 0.065 0 0" size="0.005"/>
            <geom name="leg3_foot" class="foot" pos="0.065 0 0"/>
            <site name="leg3_foot" pos="0.065 0 0"/>
          </body>
        </body>
      </body>
      <!-- leg 4, middle right: nominal foot (0.00, -0.08); hip 0.045 m before it on the line from
           the body centre, local x along that line, outward (yaw -90.0000 deg) -->
      <body name="leg4_coxa" pos="0.000000 -0.035000 0" euler="0 0 -90.0000">
        <joint name="leg4_coxa" class="coxa"/>
        <geom class="link" fromto="0 0 0 0.015 0 0" size="0.007"/>
        <body name="leg4_femur" pos="0.015 0 0">
          <joint name="leg4_femur" class="femur"/>
          <geom class="link" fromto="0 0 0 0.045 0 0" size="0.006"/>
          <body name="leg4_tibia" pos="0.045 0 0">
            <joint name="leg4_tibia" class="tibia"/>
            <geom class="link" fromto="0 0 0 0.065 0 0" size="0.005"/>
            <geom name="leg4_foot" class="foot" pos="0.065 0 0"/>
            <site name="leg4_foot" pos="0.065 0 0"/>
          </body>
        </body>
      </body>
      <!-- leg 5, rear left: nominal foot (-0.10, 0.08); hip 0.045 m before it on the line from
           the body centre, local x along that line, outward (yaw 141.3402 deg) -->
      <body name="leg5_coxa" pos="-0.064861 0.051889 0" euler="0 0 141.3402">
        <joint name="leg5_coxa" class="coxa"/>
        <geom class="link" fromto="0 0 0 0.015 0 0" size="0.007"/>
        <body name="leg5_femur" pos="0.015 0 0">
          <joint name="leg5_femur" class="femur"/>
          <geom class="link" fromto="0 0 0 0.045 0 0" size="0.006"/>
          <body name="leg5_tibia" pos="0.045 0 0">
            <joint name="leg5_tibia" class="tibia"/>
            <geom class="link" fromto="0 0 0 0.065 0 0" size="0.005"/>
            <geom name="leg5_foot" class="foot" pos="0.065 0 0"/>
            <site name="leg5_foot" pos="0.065 0 0"/>
          </body>
        </body>
      </body>
      <!-- leg 6, rear right: nominal foot (-0.10, -0.08); hip 0.045 m before it on the line from
           the body centre, local x along that line, outward (yaw -141.3402 deg) -->
      <body name="leg6_coxa" pos="-0.064861 -0.051889 0" euler="0 0 -141.3402">
        <joint name="leg6_coxa" class="coxa"/>
        <geom class="link" fromto="0 0 0 0.015 0 0" size="0.007"/>
        <body name="leg6_femur" pos="0.015 0 0">
          <joint name="leg6_femur" class="femur"/>
          <geom class="link" fromto="0 0 0 0.045 0 0" size="0.006"/>
          <body name="leg6_tibia" pos="0.045 0 0">
            <joint name="leg6_tibia" class="tibia"/>
            <geom class="link" fromto="0 0 0 0.065 0 0" size="0.005"/>
            <geom name="leg6_foot" class="foot" pos="0.065 0 0"/>
            <site name="leg6_foot" pos="0.065 0 0"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <actuator>
    <position name="leg1_coxa" joint="leg1_coxa"/>
    <position name="leg1_femur" joint="leg1_femur"/>
    <position name="leg1_tibia" joint="leg1_tibia"/>
    <position name="leg2_coxa" joint="leg2_coxa"/>
    <position name="leg2_femur" joint="leg2_femur"/>
    <position name="leg2_tibia" joint="leg2_tibia"/>
    <position name="leg3_coxa" joint="leg3_coxa"/>
    <position name="leg3_femur" joint="leg3_femur"/>
    <position name="leg3_tibia" joint="leg3_tibia"/>
    <position name="leg4_coxa" joint="leg4_coxa"/>
    <position name="leg4_femur" joint="leg4_femur"/>
    <position name="leg4_tibia" joint="leg4_tibia"/>
    <position name="leg5_coxa" joint="leg5_coxa"/>
    <position name="leg5_femur" joint="leg5_femur"/>
    <position name="leg5_tibia" joint="leg5_tibia"/>
    <position name="leg6_coxa" joint="leg6_coxa"/>
    <position name="leg6_femur" joint="leg6_femur"/>
    <position name="leg6_tibia" joint="leg6_tibia"/>
  </actuator>
</mujoco>
