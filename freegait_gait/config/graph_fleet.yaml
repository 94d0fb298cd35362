# A fleet: several robots (sim, or a driver) in namespaces robot1 .. robotN, each with its gait
# node, and one learner that learns from all of their slices and publishes one rule set, on the
# global /freegait/rules, that every gait node acts with. Start it with
#   launch_graph --graph <share>/config/graph_fleet.yaml --robots 4
#   ros2 launch freegait_gait freegait.launch.py graph:=graph_fleet.yaml robots:=4
# per_robot: started once per robot (namespace robot<i>, parameter seed = i); fleet: gets the
# robots' namespaces (parameter robots); remap: topic remappings of the node.
robots: 2
nodes:
  # The robots, on one line: sims, or hardware drivers with this line in its place
  #   - {package: freegait_driver, executable: driver_node, parameters: config/driver.yaml, per_robot: true, required: true}
  - {package: freegait_sim, executable: sim_node, parameters: config/sim.yaml, per_robot: true, required: true}
  - package: freegait_gait
    executable: gait_node
    parameters: config/gait_fleet.yaml
    per_robot: true
    respawn: true
    respawn_delay: 1.0      # [s]
    remap: {freegait/rules: /freegait/rules, freegait/rules/snapshot: /freegait/rules/snapshot}
  - package: freegait_learner
    executable: learner_node
    parameters: config/learner.yaml
    fleet: true
    respawn: true
    respawn_delay: 1.0      # [s]
