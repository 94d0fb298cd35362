cmake_minimum_required(VERSION 3.8)
project(freegait_msgs)

find_package(ament_cmake REQUIRED)
find_package(ament_cmake_python REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(std_msgs REQUIRED)

rosidl_generate_interfaces(${PROJECT_NAME}
  "msg/LegStates.msg"
  "msg/StepCommand.msg"
  "msg/Reward.msg"
  "msg/GaitState.msg"
  "msg/RuleSet.msg"
  "msg/Experience.msg"
  DEPENDENCIES std_msgs
)

# Pure-Python modules shipped inside the generated Python package: freegait_msgs.robot (robot
# knowledge, standard library only), freegait_msgs.params (documented dataclass fields, standard
# library only), freegait_msgs.checks (what makes a message usable: numpy),
# freegait_msgs.workspace (the feet's workspaces and support directions: numpy),
# freegait_msgs.contract (topic names and QoS), freegait_msgs.startup (stop signals from a
# process's first line on, standard library only), freegait_msgs.node_main (the main() of every
# node) and freegait_msgs.description (the robot's URDF read as its legs' kinematics: numpy and
# urdf_parser_py). Plain install(): rosidl_generator_py on Jazzy installs the package itself
# and ament_python_install_* refuse a second install into it.
install(FILES python/robot.py python/params.py python/checks.py python/workspace.py
  python/contract.py python/startup.py python/node_main.py python/description.py
  DESTINATION "${PYTHON_INSTALL_DIR}/${PROJECT_NAME}")
# The robot described once: the freegait hexapod's URDF (published on robot_description).
install(DIRECTORY urdf DESTINATION share/${PROJECT_NAME})

ament_export_dependencies(rosidl_default_runtime)
ament_package()
