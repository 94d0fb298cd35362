# The learning graph on the MuJoCo body: graph_learning.yaml with the robot's line swapped for the
# hardware driver on the physical body (freegait_driver's hardware "mujoco"). Start it with
#   launch_graph --graph <share>/config/graph_learning_mujoco.yaml
#   ros2 launch freegait_gait freegait.launch.py graph:=graph_learning_mujoco.yaml
# Supervision as in graph_learning.yaml.
nodes:
  - {package: freegait_driver, executable: driver_node, parameters: config/driver_mujoco.yaml, required: true}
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
