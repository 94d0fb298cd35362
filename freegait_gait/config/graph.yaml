# The freegait graph: one process per node. Read by launch/freegait.launch.py (ros2 launch) and by
# the launch_graph executable (machines without ros2 launch), so both start the same graph.
# parameters: a file in the package's share directory; more files can be layered on top.
# Supervision, as ros2 launch has it: respawn (start the node again when it exits, after
# respawn_delay seconds) and required (its exit stops the whole graph). A node with neither that
# exits is left stopped and the others go on. The robot (sim or hardware driver) is required and
# not respawned: a robot that went away needs a person; the gait and learner nodes come back.
nodes:
  # The robot, on one line: the sim, or the hardware driver with this line in its place
  #   - {package: freegait_driver, executable: driver_node, parameters: config/driver.yaml, required: true}
  - {package: freegait_sim, executable: sim_node, parameters: config/sim.yaml, required: true}
  - package: freegait_gait
    executable: gait_node
    parameters: config/gait.yaml
    respawn: true
    respawn_delay: 1.0      # [s]
