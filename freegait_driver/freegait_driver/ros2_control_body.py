"""ros2_control_body: the MuJoCo body behind ros2_control's topics, a stand-in for a robot for
the driver's ``hardware: ros2_control`` (tests, and users without a robot), as mujoco_ros2_control
and ros2_control's topic-based systems serve a simulated robot.

Every ``control_period`` of simulated time (``realtime_factor`` times as fast as the wall clock)
it applies the latest position targets to the body's actuators, steps the physics and publishes
the joints (positions, velocities, the actuators' efforts), as a controller manager with
joint_state_broadcaster and a position controller does. ``interface`` chooses which topics:

* ``ros2_control`` (the default): ``joint_states`` (sensor_msgs/JointState) out, and in both the
  commands of a ``forward_command_controller`` (``<controller_name>/commands``,
  std_msgs/Float64MultiArray in the order of ``joints``) and of a ``joint_trajectory_controller``
  (``<controller_name>/joint_trajectory``, trajectory_msgs/JointTrajectory, followed point to
  point, linearly, from the target it had when it came);
* ``topic_based``: joint_state_topic_hardware_interface's convention (sensor_msgs/JointState on
  ``robot_joint_states`` out, on ``robot_joint_commands`` in), so that real ros2_control (a
  controller manager with that hardware interface, its broadcaster and controllers) runs on top
  of it.

It publishes the robot's URDF on ``robot_description`` (latched), the body's true pose on
``ground_truth`` (nav_msgs/Odometry, ``odom`` -> ``base_link``, when someone subscribes) and at 1 Hz
its ``diagnostics``: falls and the smallest stability margin (the body's safety, measured), and
how the commands kept the rate (ticks with a new command, ticks since the last).
The body starts standing on its nominal feet (the kinematic sim's).
"""

from __future__ import annotations

import math
import sys
import threading
from dataclasses import dataclass

import numpy as np
from diagnostic_msgs.msg import DiagnosticArray
from nav_msgs.msg import Odometry
from rclpy.exceptions import ParameterException
from rclpy.node import Node
from sensor_msgs.msg import JointState
from std_msgs.msg import Float64MultiArray, Header, String
from trajectory_msgs.msg import JointTrajectory

from freegait_driver.mujoco_body import Body
from freegait_driver.mujoco_hardware import MujocoHardwareParams, MujocoJoints
from freegait_driver.ros2_control import COMMAND_QOS, joint_order
from freegait_msgs.contract import DIAGNOSTICS, JOINT_STATES, LATCHED_QOS, ROBOT_DESCRIPTION
from freegait_msgs.description import JOINT_NAMES, Legs, urdf_path
from freegait_msgs.node_main import QUIET, declare_parameters, diagnostics, run_node
from freegait_msgs.params import param
from freegait_sim.hexapod import HexapodParams

GROUND_TRUTH = "ground_truth"
STREAM = 5
"""Ticks without a new command after which the commands count as paused (a driver between
slices), not late."""
DIAGNOSTIC_NAME = "ros2_control_body: body"


@dataclass(frozen=True)
class BodyConfig:
    """The stand-in's parameters."""

    control_period: float = param(
        0.01, "Period of its control loop, and of the joint states it publishes [s] (100 Hz)."
    )
    realtime_factor: float = param(
        1.0,
        "Simulated time per wall-clock time [1] (1: realtime, as a robot runs; 4: four times "
        "as fast, for tests).",
    )
    interface: str = param(
        "ros2_control",
        "ros2_control: serve joint_states and the position controllers' commands; topic_based: "
        "robot_joint_states and robot_joint_commands, joint_state_topic_hardware_interface's "
        "convention, for real ros2_control on top.",
    )
    controller_name: str = param(
        "position_controller", "The position controller whose command topics it takes."
    )
    joints: str = param(
        "",
        "The forward_command_controller's joint order, comma-separated; empty: the "
        "description's convention (leg1_coxa, leg1_femur, leg1_tibia, leg2_coxa, ...).",
    )
    contact_force: float = param(
        0.05, "Normal force above which a foot counts as carrying load, for its safety [N]."
    )
    fall_tilt: float = param(0.5, "Tilt beyond which the body counts as fallen [rad].")

    def __post_init__(self) -> None:
        if self.interface not in ("ros2_control", "topic_based"):
            raise ValueError(
                f"interface must be ros2_control or topic_based, not {self.interface!r}"
            )
        if not (self.control_period > 0 and self.realtime_factor > 0):
            raise ValueError("control_period and realtime_factor must be > 0")


def follow(points: list[tuple[float, np.ndarray]], start: np.ndarray, t: float) -> np.ndarray:
    """Where a trajectory that came with the joints' targets at ``start`` puts them ``t`` [s]
    after it came: linear from ``start`` to its first point (time, positions), point to point,
    then the last point held."""
    before_t, before = 0.0, start
    for at, positions in points:
        if t < at:
            w = (t - before_t) / (at - before_t) if at > before_t else 1.0
            return before + w * (positions - before)
        before_t, before = at, positions
    return before


class BodyNode(Node):
    """The MuJoCo body behind ros2_control's topics. See the module's docstring."""

    def __init__(self, **kwargs) -> None:
        super().__init__("ros2_control_body", **kwargs)
        self.config = c = declare_parameters(self, BodyConfig)
        self.order = joint_order(c.joints)
        self._from_controller = np.array([self.order.index(n) for n in JOINT_NAMES])
        text = urdf_path().read_text()
        legs = Legs(text)
        self.body = Body()
        nominal = HexapodParams().nominal_points()
        self.body.stand(legs.inverse(legs.stance(nominal, np.zeros(6, dtype=bool))))
        params = MujocoHardwareParams(
            control_period=c.control_period, contact_force=c.contact_force, fall_tilt=c.fall_tilt
        )
        self.joints = MujocoJoints(self.body, params)
        self.target = self.joints.read().position
        self._trajectory: tuple[float, np.ndarray, list] | None = None  # (came at, from, points)
        self._lock = threading.Lock()
        self.ticks = self.fresh = 0  # ticks, and those with a command new since the tick before
        self.reused = 0  # ticks inside a stream of commands that had no new one: a late command
        self._new = False
        self._since = 0  # ticks since the last command
        topic_based = c.interface == "topic_based"
        states = "robot_joint_states" if topic_based else JOINT_STATES
        self.pub_states = self.create_publisher(
            JointState, states, COMMAND_QOS, event_callbacks=QUIET
        )
        if topic_based:
            self.create_subscription(JointState, "robot_joint_commands", self.on_joint_command,
                                     COMMAND_QOS)  # fmt: skip
        else:
            name = c.controller_name
            self.create_subscription(Float64MultiArray, f"{name}/commands", self.on_commands,
                                     COMMAND_QOS)  # fmt: skip
            self.create_subscription(JointTrajectory, f"{name}/joint_trajectory",
                                     self.on_trajectory, COMMAND_QOS)  # fmt: skip
        latched = self.create_publisher(
            String, ROBOT_DESCRIPTION, LATCHED_QOS, event_callbacks=QUIET
        )
        latched.publish(String(data=text))
        self.pub_truth = self.create_publisher(
            Odometry, GROUND_TRUTH, COMMAND_QOS, event_callbacks=QUIET
        )
        self.pub_diag = self.create_publisher(DiagnosticArray, DIAGNOSTICS, COMMAND_QOS,
                                              event_callbacks=QUIET)  # fmt: skip
        self.create_timer(c.control_period / c.realtime_factor, self.on_tick)
        self.create_timer(1.0, self.publish_diagnostics)
        rate = f"{1 / c.control_period:.0f} Hz x {c.realtime_factor:g}"
        self.get_logger().info(f"up: the MuJoCo body, {c.interface} topics, {rate}")

    # -- commands -----------------------------------------------------------------------------

    def _take(self, target: np.ndarray) -> None:
        if target.shape == (18,) and np.all(np.isfinite(target)):
            with self._lock:
                self.target, self._trajectory, self._new = target, None, True
        else:
            self.get_logger().warn("a command without 18 finite positions: ignored",
                                   throttle_duration_sec=1.0)  # fmt: skip

    def on_commands(self, msg: Float64MultiArray) -> None:
        data = np.asarray(msg.data, dtype=np.float64)
        self._take(data[self._from_controller] if data.shape == (18,) else data)

    def on_joint_command(self, msg: JointState) -> None:
        if sorted(msg.name) != sorted(JOINT_NAMES) or len(msg.position) != 18:
            self.get_logger().warn("joint commands must name the 18 joints with their positions",
                                   throttle_duration_sec=1.0)  # fmt: skip
            return
        self._take(np.asarray(msg.position)[[list(msg.name).index(n) for n in JOINT_NAMES]])

    def on_trajectory(self, msg: JointTrajectory) -> None:
        if sorted(msg.joint_names) != sorted(JOINT_NAMES) or not msg.points:
            self.get_logger().warn("a trajectory must name the 18 joints and have points",
                                   throttle_duration_sec=1.0)  # fmt: skip
            return
        index = [list(msg.joint_names).index(n) for n in JOINT_NAMES]
        points = [
            (p.time_from_start.sec + p.time_from_start.nanosec * 1e-9,
             np.asarray(p.positions, dtype=np.float64)[index])
            for p in msg.points
        ]  # fmt: skip
        with self._lock:
            self._trajectory = (self.body.data.time, self.target.copy(), points)
            self._new = True

    # -- the control loop ---------------------------------------------------------------------

    def on_tick(self) -> None:
        with self._lock:
            if self._trajectory is not None:
                came, start, points = self._trajectory
                # the target for the period this tick steps: where the trajectory is at its end
                ahead = self.body.data.time + self.config.control_period - came
                self.target = follow(points, start, ahead)
            target, new, self._new = self.target, self._new, False
        self.ticks += 1
        self.fresh += int(new)
        if new and 0 < self._since <= STREAM:
            self.reused += self._since  # commands were coming, one per tick, and one came late
        self._since = 0 if new else self._since + 1
        self.joints.command(target)
        self.joints.step()
        stamp = self.get_clock().now().to_msg()
        state = self.joints.read()
        self.pub_states.publish(JointState(
            header=Header(stamp=stamp), name=list(JOINT_NAMES), position=state.position.tolist(),
            velocity=state.velocity.tolist(), effort=state.effort.tolist(),
        ))  # fmt: skip
        if self.pub_truth.get_subscription_count():
            (x, y), yaw = self.joints.pose()
            odom = Odometry()
            odom.header.stamp, odom.header.frame_id, odom.child_frame_id = (
                stamp,
                "odom",
                "base_link",
            )
            odom.pose.pose.position.x, odom.pose.pose.position.y = float(x), float(y)
            odom.pose.pose.orientation.z = math.sin(yaw / 2.0)
            odom.pose.pose.orientation.w = math.cos(yaw / 2.0)
            self.pub_truth.publish(odom)

    def publish_diagnostics(self) -> None:
        s = self.joints.safety
        values = {
            "simulated time [s]": round(self.body.data.time, 3),
            "ticks": self.ticks,
            "ticks with a new command": self.fresh,
            "ticks in a stream of commands without a new one": self.reused,
            "falls": s.falls,
            "smallest stability margin [m]": s.min_margin,
            "largest tilt [rad]": s.max_tilt,
        }
        problems = [f"{s.falls} falls"] if s.falls else []
        self.pub_diag.publish(diagnostics(self, DIAGNOSTIC_NAME, values, problems))


def main(args: list[str] | None = None) -> int:
    return run_node(BodyNode, "ros2_control_body", args, (ValueError, ParameterException))


if __name__ == "__main__":
    sys.exit(main())
