"""The console scripts of freegait_gait's ROS processes: a stop signal while one is still
starting (importing rclpy and its module) ends it quietly, as one while it runs does
(freegait_msgs.startup)."""

from freegait_msgs.startup import quietly

gait_node = quietly("freegait_gait.node")
heading = quietly("freegait_gait.teleop")
status = quietly("freegait_gait.status")
record = quietly("freegait_gait.record")
