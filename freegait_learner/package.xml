<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>freegait_learner</name>
  <version>0.1.0</version>
  <description>The partial-rule learner (SPEC §3), its Q-learning baseline, rule files and the learner node.</description>
  <maintainer email="freegait@example.org">freegait developers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>freegait_msgs</exec_depend>
  <!-- the learned strategy extends the gait's strategies (freegait_gait's pure core); no sim, no
       driver, no lab (tests/test_core_purity.py) -->
  <exec_depend>freegait_gait</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>std_srvs</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>builtin_interfaces</exec_depend>
  <exec_depend>rclpy</exec_depend>
  <!-- the tests walk the learners on the simulator's core -->
  <test_depend>freegait_sim</test_depend>
  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
