# The learning graph: the robot, the gait node acting with the learned rules, the learner node.
# Start it with launch_graph --graph <share>/config/graph_learning.yaml, or
# ros2 launch freegait_gait freegait.launch.py graph:=graph_learning.yaml
# Supervision as in graph.yaml; a respawned learner resumes from its rules_file (learner.yaml).
nodes:
  # The robot, on one line: the sim, or the hardware driver with this line in its place
  #   - {package: freegait_driver, executable: driver_node, parameters: config/driver.yaml, required: true}
  - {package: freegait_sim, executable: sim_node, parameters: config/sim.yaml, required: true}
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
