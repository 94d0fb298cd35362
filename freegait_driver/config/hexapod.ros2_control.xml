<?xml version="1.0"?>
<!--
  The ros2_control element of the freegait hexapod, to add inside the <robot> of its URDF
  (freegait_msgs/urdf/hexapod.urdf) when real ros2_control runs on top of ros2_control_body
  (interface topic_based): joint_state_topic_hardware_interface's JointStateTopicSystem
  reads the body's joints from robot_joint_states and sends it the commands on
  robot_joint_commands. On a robot of servos, the plugin is the servos' hardware interface
  instead (e.g. dynamixel_hardware_interface), with the same 18 joints and interfaces.
  Each state interface has an initial_value (ros2_control's state interfaces read NaN until the
  hardware's first read otherwise): the joints of the hexapod standing on its nominal feet, at
  rest, unloaded. A velocity state interface only where the hardware measures one; an effort one
  only where it reports efforts (without, the driver senses contact from the joints' positions).
  docs/hardware.md, "Your robot with ros2_control".
-->
<ros2_control name="freegait_hexapod" type="system">
  <hardware>
    <plugin>joint_state_topic_hardware_interface/JointStateTopicSystem</plugin>
    <param name="joint_commands_topic">/robot_joint_commands</param>
    <param name="joint_states_topic">/robot_joint_states</param>
  </hardware>
  <joint name="leg1_coxa">
    <command_interface name="position"/>
    <state_interface name="position"><param name="initial_value">-0.000003</param></state_interface>
    <state_interface name="velocity"><param name="initial_value">0.0</param></state_interface>
    <state_interface name="effort"><param name="initial_value">0.0</param></state_interface>
  </joint>
  <joint name="leg1_femur">
    <command_interface name="position"/>
    <state_interface name="position"><param name="initial_value">-0.212174</param></state_interface>
    <state_interface name="velocity"><param name="initial_value">0.0</param></state_interface>
    <state_interface name="effort"><param name="initial_value">0.0</param></state_interface>
  </joint>
  <joint name="leg1_tibia">
    <command_interface name="position"/>
    <state_interface name="position"><param name="initial_value">1.999917</param></state_interface>
    <state_interface name="velocity"><param name="initial_value">0.0</param></state_interface>
    <state_interface name="effort"><param name="initial_value">0.0</param></state_interface>
  </joint>
  <joint name="leg2_coxa">
    <command_interface name="position"/>
    <state_interface name="position"><param name="initial_value">0.000003</param></state_interface>
    <state_interface name="velocity"><param name="initial_value">0.0</param></state_interface>
    <state_interface name="effort"><param name="initial_value">0.0</param></state_interface>
  </joint>
  <joint name="leg2_femur">
    <command_interface name="position"/>
    <state_interface name="position"><param name="initial_value">-0.212174</param></state_interface>
    <state_interface name="velocity"><param name="initial_value">0.0</param></state_interface>
    <state_interface name="effort"><param name="initial_value">0.0</param></state_interface>
  </joint>
  <joint name="leg2_tibia">
    <command_interface name="position"/>
    <state_interface name="position"><param name="initial_value">1.999917</param></state_interface>
    <state_interface name="velocity"><param name="initial_value">0.0</param></state_interface>
    <state_interface name="effort"><param name="initial_value">0.0</param></state_interface>
  </joint>
  <joint name="leg3_coxa">
    <command_interface name="position"/>
    <state_interface name="position"><param name="initial_value">0.000000</param></state_interface>
    <state_interface name="velocity"><param name="initial_value">0.0</param></state_interface>
    <state_interface name="effort"><param name="initial_value">0.0</param></state_interface>
  </joint>
  <joint name="leg3_femur">
    <command_interface name="position"/>
    <state_interface name="position"><param name="initial_value">-0.212175</param></state_interface>
    <state_interface name="velocity"><param name="initial_value">0.0</param></state_interface>
    <state_interface name="effort"><param name="initial_value">0.0</param></state_interface>
  </joint>
  <joint name="leg3_tibia">
    <command_interface name="position"/>
    <state_interface name="position"><param name="initial_value">1.999914</param></state_interface>
    <state_interface name="velocity"><param name="initial_value">0.0</param></state_interface>
    <state_interface name="effort"><param name="initial_value">0.0</param></state_interface>
  </joint>
  <joint name="leg4_coxa">
    <command_interface name="position"/>
    <state_interface name="position"><param name="initial_value">0.000000</param></state_interface>
    <state_interface name="velocity"><param name="initial_value">0.0</param></state_interface>
    <state_interface name="effort"><param name="initial_value">0.0</param></state_interface>
  </joint>
  <joint name="leg4_femur">
    <command_interface name="position"/>
    <state_interface name="position"><param name="initial_value">-0.212175</param></state_interface>
    <state_interface name="velocity"><param name="initial_value">0.0</param></state_interface>
    <state_interface name="effort"><param name="initial_value">0.0</param></state_interface>
  </joint>
  <joint name="leg4_tibia">
    <command_interface name="position"/>
    <state_interface name="position"><param name="initial_value">1.999914</param></state_interface>
    <state_interface name="velocity"><param name="initial_value">0.0</param></state_interface>
    <state_interface name="effort"><param name="initial_value">0.0</param></state_interface>
  </joint>
  <joint name="leg5_coxa">
    <command_interface name="position"/>
    <state_interface name="position"><param name="initial_value">0.000003</param></state_interface>
    <state_interface name="velocity"><param name="initial_value">0.0</param></state_interface>
    <state_interface name="effort"><param name="initial_value">0.0</param></state_interface>
  </joint>
  <joint name="leg5_femur">
    <command_interface name="position"/>
    <state_interface name="position"><param name="initial_value">-0.212174</param></state_interface>
    <state_interface name="velocity"><param name="initial_value">0.0</param></state_interface>
    <state_interface name="effort"><param name="initial_value">0.0</param></state_interface>
  </joint>
  <joint name="leg5_tibia">
    <command_interface name="position"/>
    <state_interface name="position"><param name="initial_value">1.999917</param></state_interface>
    <state_interface name="velocity"><param name="initial_value">0.0</param></state_interface>
    <state_interface name="effort"><param name="initial_value">0.0</param></state_interface>
  </joint>
  <joint name="leg6_coxa">
    <command_interface name="position"/>
    <state_interface name="position"><param name="initial_value">-0.000003</param></state_interface>
    <state_interface name="velocity"><param name="initial_value">0.0</param></state_interface>
    <state_interface name="effort"><param name="initial_value">0.0</param></state_interface>
  </joint>
  <joint name="leg6_femur">
    <command_interface name="position"/>
    <state_interface name="position"><param name="initial_value">-0.212174</param></state_interface>
    <state_interface name="velocity"><param name="initial_value">0.0</param></state_interface>
    <state_interface name="effort"><param name="initial_value">0.0</param></state_interface>
  </joint>
  <joint name="leg6_tibia">
    <command_interface name="position"/>
    <state_interface name="position"><param name="initial_value">1.999917</param></state_interface>
    <state_interface name="velocity"><param name="initial_value">0.0</param></state_interface>
    <state_interface name="effort"><param name="initial_value">0.0</param></state_interface>
  </joint>
</ros2_control>
