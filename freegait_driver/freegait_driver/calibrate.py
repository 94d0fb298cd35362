"""calibrate_contact: measure how a ros2_control robot's feet read loaded and lifted, and say which
``contact_load`` (its efforts, in whatever unit its servos report: N m, mA, % of torque) and
``contact_deflection`` (its joints' positions) tell them apart.

    ros2 run freegait_driver calibrate_contact [--ros-args -p controller_name:=... -p hold:=0.5]

It connects as the driver does (``hardware: ros2_control``: the same parameters, the robot's
description, joint states and position controller), stands the robot on its six feet, then lifts
each tripod ``step_height`` where it stands and sets it down (``JointHardware.calibrate``: the
stability rule holds throughout), and prints per foot the smallest value of each signal while on
the ground and the largest while lifted, and the threshold halfway between them, as parameters of
the driver. Run it with the robot standing on the floor it walks on, the driver not running.
"""

from __future__ import annotations

import sys

import rclpy
from rclpy.exceptions import ParameterException
from rclpy.node import Node

from freegait_driver.hardware import HardwareError
from freegait_driver.ros2_control import Ros2ControlHardware, Ros2ControlParams
from freegait_msgs.node_main import declare_parameters, teardown
from freegait_msgs.robot import LEGS

SIGNALS = {"load": "contact_load", "deflection": "contact_deflection"}
"""The signals measured and the driver's parameter each one's threshold is."""


def report(measured: dict, hold: float) -> str:
    """The table of ``JointHardware.calibrate``'s result and the thresholds it gives."""
    lines = [
        f"each foot standing (on the ground) and lifted, {hold} s each:",
        "",
        "| signal | " + " | ".join(f"leg {leg}" for leg in LEGS) + " |",
        "| --- |" + " --- |" * len(LEGS),
    ]
    for name, (loaded, lifted) in measured.items():
        lines.append(f"| {name}, on the ground (smallest) | "
                     + " | ".join(f"{v:.6g}" for v in loaded) + " |")  # fmt: skip
        lines.append(f"| {name}, lifted (largest) | "
                     + " | ".join(f"{v:.6g}" for v in lifted) + " |")  # fmt: skip
    lines.append("")
    for name, (loaded, lifted) in measured.items():
        low, high = float(loaded.min()), float(lifted.max())
        if low > high:
            lines.append(f"{SIGNALS[name]}: {(low + high) / 2:.6g} (halfway between {low:.6g} "
                         f"on the ground and {high:.6g} lifted)")  # fmt: skip
        else:
            lines.append(f"{SIGNALS[name]}: none tells them apart ({low:.6g} on the ground, "
                         f"{high:.6g} lifted): contact cannot be sensed from it")  # fmt: skip
    return "\n".join(lines)


def main(args: list[str] | None = None) -> int:
    rclpy.init(args=args)
    node = Node("freegait_driver_calibration")
    try:
        hold = node.declare_parameter("hold", 0.5).value
        params = declare_parameters(node, Ros2ControlParams)
        hardware = Ros2ControlHardware.connect(params, node, None)
        try:
            print(report(hardware.calibrate(hold), hold), flush=True)
        finally:
            hardware.emergency_stop()
            hardware.close()
    except (HardwareError, ValueError, ParameterException) as exc:
        node.get_logger().fatal(f"cannot calibrate: {exc}")
        return 1
    except KeyboardInterrupt:
        return 0
    finally:
        teardown(node)
    return 0


if __name__ == "__main__":
    sys.exit(main())
