"""ros2_control_body: the MuJoCo body behind ros2_control, a stand-in for a robot for the driver's
``hardware: ros2_control`` (tests, and users without a robot), as mujoco_ros2_control and
ros2_control's topic-based systems serve a simulated robot, behaving as upstream Jazzy does.

Every ``control_period`` of simulated time (``realtime_factor`` times as fast as the wall clock)
it reads the body's joints (what its state interfaces give), runs a controller manager's update
and steps the physics with the targets written. ``interface`` chooses who runs the update:

* ``ros2_control`` (the default): a controller manager of its own (``controller_manager``: its
  ``list_controllers`` and ``switch_controller`` services, its ``activity``), with
  joint_state_broadcaster (``joint_states``), ``position_controller`` (a forward_command_controller,
  ``position_controller/commands``) and ``position_trajectory_controller`` (a
  joint_trajectory_controller, ``position_trajectory_controller/joint_trajectory``), loaded as
  ``freegait_driver/config/controllers.yaml`` loads them, those of ``active_controllers`` active
  (the others inactive, as spawned with ``--inactive``); their stamps the simulated time, the
  manager's clock; it publishes the URDF on ``robot_description`` (latched), as
  robot_state_publisher does;
* ``topic_based``: joint_state_topic_hardware_interface's convention (sensor_msgs/JointState on
  ``robot_joint_states`` out, on ``robot_joint_commands`` in), so that real ros2_control (a
  controller manager with that hardware interface, its broadcaster and controllers) runs on top
  of it, on the wall clock (``realtime_factor`` 1); robot_state_publisher publishes the URDF.

What its state interfaces give is a robot's: positions, velocities, and efforts as ``efforts``
says (the actuators' torques times ``effort_scale``, as a servo's current reads; absent, NaN, as
joint_state_broadcaster fills a joint whose hardware exports no effort; or constant, 0.0, as
mock_components/GenericSystem's effort state), and NaN for the first ``first_read`` seconds,
until the hardware's first read. It publishes the body's true pose on ``ground_truth``
(nav_msgs/Odometry, ``odom`` -> ``base_link``, when someone subscribes) and at 1 Hz its
``diagnostics``: falls and the smallest stability margin (the body's safety, measured), and how
the commands kept the rate (ticks with a new command, ticks since the last). The body starts
standing on its nominal feet (the kinematic sim's).
"""

from __future__ import annotations

import math
import sys
import threading
from dataclasses import dataclass, replace

import numpy as np
from diagnostic_msgs.msg import DiagnosticArray
from nav_msgs.msg import Odometry
from rclpy.exceptions import ParameterException
from rclpy.node import Node
from sensor_msgs.msg import JointState
from std_msgs.msg import Header, String

from freegait_driver.controller_manager import BROADCASTER, FORWARD, ControllerManager, stamp
from freegait_driver.mujoco_body import Body
from freegait_driver.mujoco_hardware import MujocoHardwareParams, MujocoJoints, Safety
from freegait_driver.ros2_control import COMMAND_QOS
from freegait_msgs.contract import DIAGNOSTICS, LATCHED_QOS, ROBOT_DESCRIPTION
from freegait_msgs.description import JOINT_NAMES, JointStates, Legs, urdf_path
from freegait_msgs.node_main import QUIET, declare_parameters, diagnostics, run_node
from freegait_msgs.params import param
from freegait_sim.hexapod import HexapodParams

GROUND_TRUTH = "ground_truth"
STREAM = 5
"""Ticks without a new command after which the commands count as paused (a driver between
slices), not late."""
DIAGNOSTIC_NAME = "ros2_control_body: body"
EFFORTS = ("measured", "absent", "constant")


@dataclass(frozen=True)
class BodyConfig:
    """The stand-in's parameters."""

    control_period: float = param(
        0.01, "Period of its control loop, the controller manager's update [s] (100 Hz)."
    )
    realtime_factor: float = param(
        1.0,
        "Simulated time per wall-clock time [1] (1: realtime, as a robot runs; 4: four times "
        "as fast, for tests; topic_based: 1 only, the controller manager on top keeps the wall "
        "clock).",
    )
    interface: str = param(
        "ros2_control",
        "ros2_control: a controller manager of its own with joint_state_broadcaster and the "
        "position controllers; topic_based: robot_joint_states and robot_joint_commands, "
        "joint_state_topic_hardware_interface's convention, for real ros2_control on top.",
    )
    joints: str = param(
        "",
        "The position controllers' joints parameter, comma-separated: the order of a "
        "forward_command_controller's array (a robot's joints, any of them once; the others "
        "hold); empty: the description's convention (leg1_coxa, leg1_femur, leg1_tibia, "
        "leg2_coxa, ...).",
    )
    active_controllers: str = param(
        f"{BROADCASTER},{FORWARD}",
        "The controllers active at the start, comma-separated (the others loaded and "
        "inactive, as spawned with --inactive; switch_controller changes them).",
    )
    broadcaster_rate: float = param(
        0.0,
        "joint_state_broadcaster's update_rate [Hz]: the joint states' rate (0: the controller "
        "manager's, 1 / control_period).",
    )
    efforts: str = param(
        "measured",
        "What the effort state interfaces give: measured (the actuators' torques, times "
        "effort_scale); absent (NaN: the hardware exports no effort state); constant (0.0, as "
        "mock_components/GenericSystem's effort state that nothing updates).",
    )
    effort_scale: float = param(
        1.0,
        "measured efforts: the unit a servo reports per N m (1: N m; e.g. 1000 / 1.5 for mA of "
        "a servo of 1.5 N m at 1 A) [1/(N m)].",
    )
    first_read: float = param(
        0.0,
        "The hardware's first read comes this long after the start [s]: until then every state "
        "interface reads NaN (ros2_control's initial value, where the URDF gives no "
        "initial_value).",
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
        if self.interface == "topic_based" and self.realtime_factor != 1.0:
            raise ValueError(
                "interface topic_based: realtime_factor must be 1 (the controller manager on "
                "top runs on the wall clock)"
            )
        if self.efforts not in EFFORTS:
            raise ValueError(f"efforts must be one of {EFFORTS}, not {self.efforts!r}")
        if self.broadcaster_rate < 0 or self.first_read < 0:
            raise ValueError("broadcaster_rate and first_read must be >= 0")
        joints = [n.strip() for n in self.joints.split(",") if n.strip()]
        if len(set(joints)) != len(joints) or not set(joints) <= set(JOINT_NAMES):
            raise ValueError(f"joints: the description's joints, each once, not {joints}")


class BodyNode(Node):
    """The MuJoCo body behind ros2_control. See the module's docstring."""

    def __init__(self, **kwargs) -> None:
        super().__init__("ros2_control_body", **kwargs)
        self.config = c = declare_parameters(self, BodyConfig)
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
        self._lock = threading.Lock()
        self.ticks = self.fresh = 0  # ticks, and those with a command new since the tick before
        self.reused = 0  # ticks inside a stream of commands that had no new one: a late command
        self._new = False
        self._since = 0  # ticks since the last command
        self.parts: list[Node] = []
        if c.interface == "topic_based":
            self.manager = None
            self.pub_states = self.create_publisher(JointState, "robot_joint_states",
                                                    COMMAND_QOS, event_callbacks=QUIET)  # fmt: skip
            self.create_subscription(JointState, "robot_joint_commands", self.on_joint_command,
                                     COMMAND_QOS)  # fmt: skip
        else:
            order = [n.strip() for n in c.joints.split(",") if n.strip()] or list(JOINT_NAMES)
            rate = c.broadcaster_rate or 1.0 / c.control_period
            every = max(1, round(1.0 / (rate * c.control_period)))  # updates a broadcast
            active = [n.strip() for n in c.active_controllers.split(",") if n.strip()]
            self.manager = ControllerManager(self, order, c.control_period, every, active,
                                             self._interfaces())  # fmt: skip
            self.parts = self.manager.nodes
            latched = self.create_publisher(String, ROBOT_DESCRIPTION, LATCHED_QOS,
                                            event_callbacks=QUIET)  # fmt: skip
            latched.publish(String(data=text))
        self.pub_truth = self.create_publisher(
            Odometry, GROUND_TRUTH, COMMAND_QOS, event_callbacks=QUIET
        )
        self.pub_diag = self.create_publisher(DiagnosticArray, DIAGNOSTICS, COMMAND_QOS,
                                              event_callbacks=QUIET)  # fmt: skip
        self.create_timer(c.control_period / c.realtime_factor, self.on_tick)
        self.create_timer(1.0, self.publish_diagnostics)
        rate = f"{1 / c.control_period:.0f} Hz x {c.realtime_factor:g}"
        self.get_logger().info(f"up: the MuJoCo body, {c.interface}, {rate}, efforts {c.efforts}")

    def destroy_node(self) -> None:
        for part in self.parts:
            part.destroy_node()
        super().destroy_node()

    # -- the hardware -------------------------------------------------------------------------

    def _interfaces(self) -> JointStates:
        """What the state interfaces read now: the body's joints (NaN before the first read), the
        efforts as ``efforts`` says."""
        c, state = self.config, self.joints.read()
        if state.time < c.first_read:
            nan = np.full(18, np.nan)
            return JointStates(state.time, nan, nan, nan)
        effort = {"measured": state.effort * c.effort_scale, "absent": np.full(18, np.nan),
                  "constant": np.zeros(18)}[c.efforts]  # fmt: skip
        return replace(state, effort=effort)

    def on_joint_command(self, msg: JointState) -> None:
        """topic_based: the commands of the controller manager on top (its hardware interface's
        write)."""
        if sorted(msg.name) != sorted(JOINT_NAMES) or len(msg.position) != 18:
            self.get_logger().warn("joint commands must name the 18 joints with their positions",
                                   throttle_duration_sec=1.0)  # fmt: skip
            return
        target = np.asarray(msg.position)[[list(msg.name).index(n) for n in JOINT_NAMES]]
        if np.all(np.isfinite(target)):
            with self._lock:
                self.target, self._new = target, True

    # -- the control loop ---------------------------------------------------------------------

    def on_tick(self) -> None:
        """One control period: read, the controller manager's update (or the state published
        for the one on top), write, and the physics over the period."""
        state = self._interfaces()
        if self.manager is None:
            effort = [] if self.config.efforts == "absent" else state.effort.tolist()
            self.pub_states.publish(JointState(
                header=Header(stamp=stamp(state.time)), name=list(JOINT_NAMES),
                position=state.position.tolist(), velocity=state.velocity.tolist(), effort=effort,
            ))  # fmt: skip
            with self._lock:
                target, new, self._new = self.target, self._new, False
        else:
            written = self.manager.update(state.time, state)
            new = self.manager.taken()
            if written is not None:  # the hardware keeps what is not written (NaN)
                self.target = np.where(np.isfinite(written), written, self.target)
            target = self.target
        self.ticks += 1
        self.fresh += int(new)
        if new and 0 < self._since <= STREAM:
            self.reused += self._since  # commands were coming, one per tick, and one came late
        self._since = 0 if new else self._since + 1
        self.joints.command(target)
        self.joints.step()
        if self.pub_truth.get_subscription_count():
            (x, y), yaw = self.joints.pose()
            odom = Odometry()
            odom.header.stamp = stamp(self.body.data.time)
            odom.header.frame_id, odom.child_frame_id = "odom", "base_link"
            odom.pose.pose.position.x, odom.pose.pose.position.y = float(x), float(y)
            odom.pose.pose.orientation.z = math.sin(yaw / 2.0)
            odom.pose.pose.orientation.w = math.cos(yaw / 2.0)
            self.pub_truth.publish(odom)

    def publish_diagnostics(self) -> None:
        s: Safety = self.joints.safety
        values = {
            "simulated time [s]": round(self.body.data.time, 3),
            "ticks": self.ticks,
            "ticks with a new command": self.fresh,
            "ticks in a stream of commands without a new one": self.reused,
            "falls": s.falls,
            "smallest stability margin [m]": s.min_margin,
            "control steps on fewer than three loaded feet": s.rocks,
            "largest tilt [rad]": s.max_tilt,
        }
        problems = [f"{s.falls} falls"] if s.falls else []
        self.pub_diag.publish(diagnostics(self, DIAGNOSTIC_NAME, values, problems))


def main(args: list[str] | None = None) -> int:
    return run_node(BodyNode, "ros2_control_body", args, (ValueError, ParameterException))


if __name__ == "__main__":
    sys.exit(main())
