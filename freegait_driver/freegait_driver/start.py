"""The console scripts of freegait_driver's ROS processes: a stop signal while one is still
starting (importing rclpy and its module) ends it quietly, as one while it runs does
(freegait_msgs.startup)."""

from freegait_msgs.startup import quietly

driver_node = quietly("freegait_driver.node")
ros2_control_body = quietly("freegait_driver.ros2_control_body")
calibrate_contact = quietly("freegait_driver.calibrate")
