"""Simulated hexapod of freegait: pure core (hexapod, terrain), conversions, rclpy node."""
