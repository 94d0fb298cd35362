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
  "msg/Rule.msg"
  "msg/RuleSet.msg"
  DEPENDENCIES std_msgs
)

# Robot knowledge (pure Python) shipped inside the generated Python package as freegait_msgs.robot.
# A module, not a second ament_python_install_package of the same name, which rosidl_generator_py
# on Jazzy refuses (it installs that package itself).
ament_python_install_module(python/robot.py DESTINATION_SUFFIX ${PROJECT_NAME})

ament_export_dependencies(rosidl_default_runtime)
ament_package()
