# The freegait graph on the MuJoCo body: graph.yaml with the robot's line swapped for the hardware
# driver on the physical body (freegait_driver's hardware "mujoco"). Start it with
#   launch_graph --graph <share>/config/graph_mujoco.yaml
#   ros2 launch freegait_gait freegait.launch.py graph:=graph_mujoco.yaml
# Supervision as in graph.yaml.
nodes:
  - {package: freegait_driver, executable: driver_node, parameters: config/driver_mujoco.yaml, required: true}
  - package: freegait_gait
    executable: gait_node
    parameters: config/gait.yaml
    respawn: true
    respawn_delay: 1.0      # [s]
