<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>freegait_driver</name>
  <version>0.1.0</version>
  <description>
    The hexapod's hardware driver with the hardware left out: a node that keeps the robot's side
    of the freegait topic contract over a small hardware interface (read the feet, land and lift
    legs, report the body's motion, emergency stop), with the stability interlock in the node;
    one implementation of the interface backed by the simulator core; the hexapod as a MuJoCo
    body (models/hexapod.xml), the start of a physical one.
  </description>
  <maintainer email="freegait@example.org">freegait developers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>rclpy</exec_depend>
  <exec_depend>freegait_msgs</exec_depend>
  <exec_depend>freegait_sim</exec_depend>
  <exec_depend>controller_manager_msgs</exec_depend>
  <exec_depend>lifecycle_msgs</exec_depend>
  <exec_depend>rcl_interfaces</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <!-- MuJoCo's Python bindings (PyPI mujoco-core; no rosdep key) -->

  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
