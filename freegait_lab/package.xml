<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>freegait_lab</name>
  <version>0.1.0</version>
  <description>The laboratory: the paper's experiment in-process (SPEC §5), its figures, studies and benchmarks.</description>
  <maintainer email="freegait@example.org">freegait developers</maintainer>
  <license>Apache-2.0</license>

  <!-- the lab measures every other package: the robot's cores, the gait, the learner, the body -->
  <exec_depend>freegait_msgs</exec_depend>
  <exec_depend>freegait_sim</exec_depend>
  <exec_depend>freegait_gait</exec_depend>
  <exec_depend>freegait_learner</exec_depend>
  <exec_depend>freegait_driver</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>diagnostic_msgs</exec_depend>
  <exec_depend>nav_msgs</exec_depend>
  <exec_depend>rclpy</exec_depend>
  <exec_depend>ament_index_python</exec_depend>
  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
