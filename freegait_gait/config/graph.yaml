# The freegait graph: one process per node. Read by launch/freegait.launch.py (ros2 launch) and by
# the launch_graph executable (machines without ros2 launch), so both start the same graph.
# parameters: a file in the package's share directory; more files can be layered on top.
nodes:
  - package: freegait_sim
    executable: sim_node
    parameters: config/sim.yaml
  - package: freegait_gait
    executable: gait_node
    parameters: config/gait.yaml
