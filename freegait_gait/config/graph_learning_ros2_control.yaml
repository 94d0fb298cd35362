# The freegait learning graph on a ros2_control robot: graph_learning.yaml with the robot's line swapped for the
# hardware driver driving it through ros2_control's topics (freegait_driver's hardware
# "ros2_control"). The robot itself runs apart, as a real one does (its controller manager, or the
# stand-in: ros2_ws/run freegait_driver ros2_control_body). Start it with
#   launch_graph --graph <share>/config/graph_learning_ros2_control.yaml
#   ros2 launch freegait_gait freegait.launch.py graph:=graph_learning_ros2_control.yaml
# Supervision as in graph_learning.yaml.
nodes:
  - {package: freegait_driver, executable: driver_node, parameters: config/driver_ros2_control.yaml, required: true}
  - package: freegait_gait
    executable: gait_node
    parameters: config/gait_learned.yaml
    respawn: true
    respawn_delay: 1.0      # [s]
  - package: freegait_learner
    executable: learner_node
    parameters: config/learner.yaml
    respawn: true
    respawn_delay: 1.0      # [s]
