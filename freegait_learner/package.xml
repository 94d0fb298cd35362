<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>freegait_learner</name>
  <version>0.1.0</version>
  <description>Partial-rule learner (SPEC §3) and the paper's experiment harness (SPEC §5).</description>
  <maintainer email="freegait@example.org">freegait developers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>freegait_msgs</exec_depend>
  <!-- the learner trains against the simulator core and extends the gait strategies -->
  <exec_depend>freegait_sim</exec_depend>
  <exec_depend>freegait_gait</exec_depend>
  <exec_depend>freegait_driver</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>std_srvs</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>builtin_interfaces</exec_depend>
  <exec_depend>rclpy</exec_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
