"""The console scripts of freegait_lab's ROS processes: a stop signal while one is still starting
(importing rclpy and its module) ends it quietly, as one while it runs does
(freegait_msgs.startup)."""

from freegait_msgs.startup import quietly

graph_bench = quietly("freegait_lab.graph_bench")
