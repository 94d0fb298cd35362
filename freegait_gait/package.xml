<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>freegait_gait</name>
  <version>0.1.0</version>
  <description>Gait node: gait state, stepping rule, CCN recovery, tripod reference (SPEC §2).</description>
  <maintainer email="freegait@example.org">freegait developers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>rclpy</exec_depend>
  <exec_depend>freegait_msgs</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>ament_index_python</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <!-- record / bag_summary: the graph's topics, and rosbags (pip: rosbags) for the bag -->
  <exec_depend>nav_msgs</exec_depend>
  <exec_depend>tf2_msgs</exec_depend>
  <exec_depend>diagnostic_msgs</exec_depend>
  <!-- No dependency on freegait_sim: config/graph.yaml names the robot node to launch (the sim,
       or a hardware driver keeping the same topic contract). -->
  <exec_depend>launch</exec_depend>
  <exec_depend>launch_ros</exec_depend>

  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
