"""The driver node: the robot's side of the topic contract over a hardware implementation.

It is the sim node's ``RobotNode`` (the same topics, QoS, lockstep and realtime, cmd_vel,
diagnostics) with a ``DriverRobot`` in place of the simulator core: the interlock lives here, in
``DriverRobot``, not in the hardware implementation. The ``hardware`` parameter names the
implementation (entry point group ``freegait_driver.hardware``; ``sim`` ships with the package),
whose own parameters (its ``Params`` dataclass) the node declares too.
"""

from __future__ import annotations

import sys
from dataclasses import dataclass
from importlib.metadata import entry_points

from rclpy.exceptions import ParameterException

from freegait_driver.hardware import HardwareError
from freegait_driver.robot import DriverRobot
from freegait_msgs.node_main import declare_parameters, run_node
from freegait_msgs.params import param
from freegait_sim.node import RobotConfig, RobotNode, read_description
from freegait_sim.terrain import TerrainError

HARDWARE = "freegait_driver.hardware"
"""Entry-point group of the hardware implementations: name -> a ``Hardware`` class with a
``Params`` dataclass of its parameters."""


@dataclass(frozen=True)
class DriverConfig(RobotConfig):
    """The driver node's parameters besides its hardware's."""

    hardware: str = param("sim", f"Hardware implementation, by its name in {HARDWARE}.")


def implementations() -> dict[str, type]:
    """The installed hardware implementations by name."""
    return {ep.name: ep.load() for ep in entry_points(group=HARDWARE)}


class DriverNode(RobotNode):
    """Hexapod driver. See docs/hardware.md, and docs/reference.md for topics and parameters."""

    def __init__(self, **kwargs) -> None:
        super().__init__("freegait_driver", **kwargs)
        config = declare_parameters(self, DriverConfig)
        known = implementations()
        if config.hardware not in known:
            raise ValueError(f"unknown hardware {config.hardware!r}; known: {sorted(known)}")
        hardware_class = known[config.hardware]
        params = declare_parameters(self, hardware_class.Params)
        description = (
            read_description(config.robot_description)[0] if config.robot_description else None
        )
        self.hardware = hardware_class.connect(params, self, description)
        self.hardware.on_joints = self.publish_joints  # a robot with a control loop: each step
        own = not self.hardware.robot_publishes
        try:
            self.start(
                DriverRobot(self.hardware), config, self.hardware.description() if own else None,
                self.hardware.joint_states if own else None,
            )  # fmt: skip
        except Exception:
            self.hardware.close()  # let go of the robot: this node will not run
            raise
        self.get_logger().info(f"up: {config.mode} mode, hardware {config.hardware}")

    def destroy_node(self) -> None:
        try:
            self.robot.stop()  # a driver that goes away leaves its robot stopped
        finally:
            self.hardware.close()
        super().destroy_node()


def main(args: list[str] | None = None) -> int:
    return run_node(
        DriverNode,
        "freegait_driver",
        args,
        (TerrainError, ValueError, ParameterException, HardwareError),
        (HardwareError,),
    )


if __name__ == "__main__":
    sys.exit(main())
