<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>freegait_msgs</name>
  <version>0.1.0</version>
  <description>
    Interfaces of the freegait hexapod graph (leg states, step command, reward, gait state, rule
    sets) and the robot knowledge every node shares (freegait_msgs.robot: leg numbering, circuit,
    stability rule; urdf/hexapod.urdf, the robot's description, and freegait_msgs.description,
    its legs' kinematics).
  </description>
  <maintainer email="freegait@example.org">freegait developers</maintainer>
  <license>Apache-2.0</license>

  <buildtool_depend>ament_cmake</buildtool_depend>
  <buildtool_depend>ament_cmake_python</buildtool_depend>
  <buildtool_depend>rosidl_default_generators</buildtool_depend>
  <depend>std_msgs</depend>
  <exec_depend>rosidl_default_runtime</exec_depend>
  <exec_depend>rclpy</exec_depend>
  <!-- freegait_msgs.description: the URDF parser (PyPI urdfdom-py) and the package index -->
  <exec_depend>urdfdom_py</exec_depend>
  <exec_depend>ament_index_python</exec_depend>
  <member_of_group>rosidl_interface_packages</member_of_group>

  <export>
    <build_type>ament_cmake</build_type>
  </export>
</package>
