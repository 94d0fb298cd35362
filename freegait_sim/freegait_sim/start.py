"""The console scripts of freegait_sim's ROS processes: a stop signal while one is still
starting (importing rclpy and its module) ends it quietly, as one while it runs does
(freegait_msgs.startup)."""

from freegait_msgs.startup import quietly

sim_node = quietly("freegait_sim.node")
tripod_probe = quietly("freegait_sim.probe")
