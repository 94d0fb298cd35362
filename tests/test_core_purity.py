"""The core modules are ROS-free (STYLE.md): importing them must not import rclpy."""

import subprocess
import sys

import pytest

CORE_MODULES = [
    "freegait_msgs.robot",
    "freegait_msgs.params",
    "freegait_msgs.checks",
    "freegait_sim.hexapod",
    "freegait_sim.terrain",
    "freegait_msgs.workspace",
    "freegait_gait.rules",
    "freegait_gait.strategies",
    "freegait_learner.experiment",
    "freegait_learner.partial_rules",
    "freegait_learner.qlearning",
    "freegait_learner.rulefile",
    "freegait_driver.mujoco_body",
    "freegait_driver.mujoco_hardware",
]


@pytest.mark.parametrize("module", CORE_MODULES)
def test_core_module_does_not_import_rclpy(module):
    code = f"import sys, {module}; print('rclpy' in sys.modules, 'rosidl_parser' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.split() == ["False", "False"]
