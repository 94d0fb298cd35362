"""``hardware: ros2_control``: the driver drives a robot through ros2_control's standard topics.

The robot's side is what ros2_control gives any robot: ``joint_state_broadcaster`` publishing
``sensor_msgs/JointState`` on ``joint_states``; a position controller, either
``forward_command_controller`` (``std_msgs/Float64MultiArray`` on ``<controller>/commands``, the
joints in the order of its ``joints`` parameter, which ``joints`` here must repeat) or
``joint_trajectory_controller`` (``trajectory_msgs/JointTrajectory`` on
``<controller>/joint_trajectory``: one short trajectory per control step, or one per motion); and
the robot's URDF on ``robot_description`` (latched, as robot_state_publisher publishes it), or in a
file (the driver's ``robot_description`` parameter). The legs' kinematics come from that URDF
(``freegait_msgs.description``), the slices are ``JointHardware``'s; contact is sensed from each
legs' measured efforts (``contact_load``: ``JointHardware``), or from per-foot contact topics
(``contact_topics``: ``std_msgs/Bool``, true when the foot carries load).

What the driver refuses, stopping the robot and saying why (``HardwareError``): no joint states,
or none newer than ``state_timeout`` while it drives (never a step on stale data); joint states
without a joint of the description; a controller joint order naming a joint the description does
not know; no controller subscribed to its command topic; a robot that does not follow its
commands (the joints more than ``tracking_tolerance`` from the last target after a motion).

The driver commands one target per joint state it receives: set ``control_period`` to the
controller manager's update period, the rate joint_state_broadcaster publishes at. The robot's
time is the count of joint states times that period.
"""

from __future__ import annotations

import threading
import time
from collections import deque
from dataclasses import dataclass

import numpy as np
import rclpy
from builtin_interfaces.msg import Duration
from rclpy.executors import (
    ExternalShutdownException,
    ShutdownException,
    SingleThreadedExecutor,
)
from rclpy.node import Node
from rclpy.qos import QoSProfile, ReliabilityPolicy
from sensor_msgs.msg import JointState
from std_msgs.msg import Bool, Float64MultiArray, String
from trajectory_msgs.msg import JointTrajectory, JointTrajectoryPoint

from freegait_driver.hardware import HardwareError
from freegait_driver.joint_hardware import JointHardware, JointHardwareParams, Joints, make_plan
from freegait_msgs.contract import JOINT_STATES, LATCHED_QOS, ROBOT_DESCRIPTION
from freegait_msgs.description import JOINT_NAMES, DescriptionError, JointStates, Legs
from freegait_msgs.params import param
from freegait_msgs.robot import LEGS

CONTROLLERS = ("forward_command_controller", "joint_trajectory_controller")
COMMAND_QOS = QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE)
"""The controllers' command topics and joint_state_broadcaster's topic: rclcpp's default (system
default QoS: reliable, volatile, depth 10)."""


@dataclass(frozen=True)
class Ros2ControlParams(JointHardwareParams):
    """The plan's and the legs' parameters (``JointHardwareParams``) and ros2_control's."""

    controller: str = param(
        "forward_command_controller",
        "The position controller: forward_command_controller (Float64MultiArray on "
        "<controller_name>/commands) or joint_trajectory_controller (JointTrajectory on "
        "<controller_name>/joint_trajectory).",
    )
    controller_name: str = param(
        "position_controller", "The controller's name in the controller manager: its topics."
    )
    trajectory: str = param(
        "step",
        "joint_trajectory_controller: step, one trajectory of one point per control step; "
        "motion, one trajectory of every control step's point per motion (docs/hardware.md "
        "measures which keeps the slice's timing).",
    )
    joints: str = param(
        "",
        "The controller's joint order, comma-separated (forward_command_controller's joints "
        "parameter); empty: leg1_coxa, leg1_femur, leg1_tibia, leg2_coxa, ... (the description's "
        "convention).",
    )
    joint_states_topic: str = param(
        JOINT_STATES, "Where joint_state_broadcaster publishes the joints (sensor_msgs/JointState)."
    )
    contact_topics: str = param(
        "",
        "Per-foot contact sensors (std_msgs/Bool, true: the foot carries load), the topic's name "
        "with {leg} for the leg, e.g. leg{leg}/contact; empty: contact from the tibias' efforts "
        "(contact_load).",
    )
    state_timeout: float = param(
        0.1,
        "Joint states older than this while driving stop the robot [s] (ten control periods).",
    )
    start_timeout: float = param(
        10.0,
        "How long the driver waits at start for the robot description, the joint states and "
        "the controller [s].",
    )
    tracking_tolerance: float = param(
        0.5,
        "After a motion, a joint further than this from its last target means the controller "
        "does not follow its commands: the robot is stopped [rad] (a landing foot pressing on "
        "the floor lags its target by up to 0.22 rad on the MuJoCo body).",
    )

    def __post_init__(self) -> None:
        super().__post_init__()
        if self.controller not in CONTROLLERS:
            raise ValueError(f"controller must be one of {CONTROLLERS}, not {self.controller!r}")
        if self.trajectory not in ("step", "motion"):
            raise ValueError(f"trajectory must be step or motion, not {self.trajectory!r}")


def joint_order(text: str) -> list[str]:
    """The controller's joint order of a ``joints`` parameter; ValueError naming a joint the
    description does not know, or one missing."""
    names = [n.strip() for n in text.split(",") if n.strip()] or list(JOINT_NAMES)
    unknown = [n for n in names if n not in JOINT_NAMES]
    if unknown:
        raise ValueError(f"joints: {unknown} not joints of the description ({JOINT_NAMES[0]}, ...)")
    if sorted(names) != sorted(JOINT_NAMES):
        missing = sorted(set(JOINT_NAMES) - set(names))
        raise ValueError(f"joints: the controller must take all 18 joints once; missing {missing}")
    return names


class Ros2ControlJoints(Joints):
    """The robot's joints behind ros2_control's topics, served by a node of the driver's own
    (``<driver>_joints``, in its namespace and context) that an executor spins in a thread of its
    own, so that a slice, which waits for joint states, runs inside the driver's callback."""

    def __init__(self, driver: Node, params: Ros2ControlParams) -> None:
        self.params, self.period = params, params.control_period
        self.order = joint_order(params.joints)
        self._to_controller = np.array([JOINT_NAMES.index(n) for n in self.order])
        self.node = rclpy.create_node(
            driver.get_name() + "_joints", namespace=driver.get_namespace(), context=driver.context
        )
        self._changed = threading.Condition()
        self._state: JointStates | None = None
        self._count = 0  # joint states received
        self._names: list[str] = []  # the joint states' names, as last received
        self._index: np.ndarray | None = None  # where each of JOINT_NAMES is in the message
        self._error: str | None = None  # what made the joint states unusable
        self._feet: list[bool | None] = [None] * 6
        self.gaps: deque[float] = deque(maxlen=1000)
        """The wall time between the last successive joint states [s]."""
        self.answers: deque[float] = deque(maxlen=1000)
        """The wall time from the last joint states to the commands that answered them [s]."""
        self._last_wall: float | None = None
        self._targets: np.ndarray | None = None
        self.node.create_subscription(
            JointState, params.joint_states_topic, self._on_joint_state, COMMAND_QOS
        )
        if params.contact_topics:
            for leg in LEGS:
                self.node.create_subscription(
                    Bool, params.contact_topics.format(leg=leg),
                    lambda msg, i=leg - 1: self._on_contact(i, msg), COMMAND_QOS,
                )  # fmt: skip
        name = params.controller_name
        if params.controller == "forward_command_controller":
            self.topic = self.node.resolve_topic_name(f"{name}/commands")
            self.pub = self.node.create_publisher(Float64MultiArray, self.topic, COMMAND_QOS)
        else:
            self.topic = self.node.resolve_topic_name(f"{name}/joint_trajectory")
            self.pub = self.node.create_publisher(JointTrajectory, self.topic, COMMAND_QOS)
        self.executor = SingleThreadedExecutor(context=driver.context)
        self.executor.add_node(self.node)
        self._stop = threading.Event()
        self.thread = threading.Thread(target=self._spin, daemon=True)
        self.thread.start()
        try:
            self._wait_for_start()
        except HardwareError:
            self.close()
            raise

    def _spin(self) -> None:
        """The joints' node's callbacks, until ``close`` or the context's shutdown (the driver
        node's teardown)."""
        context = self.node.context
        try:
            while not self._stop.is_set() and context.ok():
                self.executor.spin_once(timeout_sec=0.05)
        except (ExternalShutdownException, ShutdownException):
            pass  # the context went down between the check and the wait
        finally:
            with self._changed:
                self._changed.notify_all()  # a slice waiting for joint states learns of it

    def _wait_for_start(self) -> None:
        deadline = time.monotonic() + self.params.start_timeout
        topic = self.node.resolve_topic_name(self.params.joint_states_topic)
        with self._changed:
            if not self._changed.wait_for(
                lambda: self._state is not None or self._error, self.params.start_timeout
            ):
                raise HardwareError(
                    f"no joint states on {topic} within {self.params.start_timeout} s: is "
                    "joint_state_broadcaster running?"
                )
            if self._error:
                raise HardwareError(f"{topic}: {self._error}")
        if self.params.contact_topics:
            with self._changed:
                if not self._changed.wait_for(lambda: None not in self._feet,
                                              max(deadline - time.monotonic(), 0.0)):  # fmt: skip
                    missing = [i + 1 for i, f in enumerate(self._feet) if f is None]
                    raise HardwareError(f"no contact from the feet of legs {missing}")
        while self.pub.get_subscription_count() == 0:
            if time.monotonic() > deadline:
                raise HardwareError(
                    f"no controller subscribes to {self.topic} within {self.params.start_timeout} "
                    f"s: is {self.params.controller_name} loaded and active?"
                )
            time.sleep(0.01)

    def _on_joint_state(self, msg: JointState) -> None:
        with self._changed:
            if self._index is None or len(msg.name) != len(self._names):
                self._names = list(msg.name)
                missing = [n for n in JOINT_NAMES if n not in self._names]
                if missing:
                    self._error = f"joint states lack the description's joints {missing}"
                    self._changed.notify_all()
                    return
                self._index = np.array([self._names.index(n) for n in JOINT_NAMES])
            position = np.asarray(msg.position, dtype=np.float64)[self._index]
            velocity = (np.asarray(msg.velocity, dtype=np.float64)[self._index]
                        if len(msg.velocity) == len(msg.name) else None)  # fmt: skip
            effort = (np.asarray(msg.effort, dtype=np.float64)[self._index]
                      if len(msg.effort) == len(msg.name) else None)  # fmt: skip
            if not np.all(np.isfinite(position)):
                self._error = "joint states with positions that are not finite"
                self._changed.notify_all()
                return
            self._count += 1
            self._state = JointStates(self._count * self.period, position, velocity, effort)
            now = time.monotonic()
            if self._last_wall is not None:
                self.gaps.append(now - self._last_wall)
            self._last_wall = now
            self._changed.notify_all()

    def _on_contact(self, leg: int, msg: Bool) -> None:
        with self._changed:
            self._feet[leg] = bool(msg.data)

    def read(self) -> JointStates:
        with self._changed:
            if self._error:
                raise HardwareError(self._error)
            return self._state

    def command(self, position: np.ndarray) -> None:
        if self._last_wall is not None:
            self.answers.append(time.monotonic() - self._last_wall)
        self._targets = np.asarray(position, dtype=np.float64)
        values = self._targets[self._to_controller].tolist()
        if self.params.controller == "forward_command_controller":
            self.pub.publish(Float64MultiArray(data=values))
        elif self.params.trajectory == "step":
            self.pub.publish(self._trajectory([values]))

    def motion(self, targets: np.ndarray) -> None:
        """A motion begins: the joints must have followed the last one (a controller that does
        not answer is found within a motion); a joint_trajectory_controller taking one
        trajectory per motion gets its targets, one per control step, shape (n, 18), now."""
        if self._targets is not None:
            off = np.abs(self.read().position - self._targets)
            worst = int(np.argmax(off))
            if off[worst] > self.params.tracking_tolerance:
                raise HardwareError(
                    f"{JOINT_NAMES[worst]} is {off[worst]:.2f} rad from its target after a "
                    f"motion: the controller ({self.topic}) does not follow its commands"
                )
        p = self.params
        if p.controller == "joint_trajectory_controller" and p.trajectory == "motion":
            self.pub.publish(self._trajectory(np.asarray(targets)[:, self._to_controller].tolist()))

    def _trajectory(self, points: list[list[float]]) -> JointTrajectory:
        """Points a control period apart, the first one period from now (a stamp of zero: start
        at once, as joint_trajectory_controller takes it)."""
        out = JointTrajectory(joint_names=self.order)
        for k, positions in enumerate(points, start=1):
            ns = round(k * self.period * 1e9)
            at = Duration(sec=ns // 1_000_000_000, nanosec=ns % 1_000_000_000)
            out.points.append(JointTrajectoryPoint(positions=positions, time_from_start=at))
        return out

    def step(self) -> float:
        """Wait for the next joint state; a stop signal (the context going down) ends the slice
        under way (ExternalShutdownException: the node is stopping, the robot holds its last
        command)."""
        context = self.node.context
        with self._changed:
            seen = self._count
            came = self._changed.wait_for(
                lambda: self._count > seen or self._error or not context.ok(),
                self.params.state_timeout,
            )
            if not context.ok():
                raise ExternalShutdownException()
            if not came:
                raise HardwareError(
                    f"no joint state for {self.params.state_timeout} s: stale, the robot is stopped"
                )
            if self._error:
                raise HardwareError(self._error)
            return self._state.time

    def hold(self) -> None:
        """Command the joints' last measured positions (whatever went wrong since); once the
        context is down (a stop signal) nothing can be sent, and the controller holds the last
        command it had."""
        with self._changed:
            state = self._state
        if state is not None and self.node.context.ok():
            self.command(state.position)

    def contacts(self) -> np.ndarray | None:
        if not self.params.contact_topics:
            return None
        with self._changed:
            return np.array(self._feet, dtype=bool)

    def status(self) -> dict[str, float | int]:
        """The timing of the last 1000 joint states: the wall time between successive ones, and
        from one to the command that answered it (median, 95th percentile, largest) [s]."""
        out: dict[str, float | int] = {"joint_states": self._count}
        for name, values in (("joint_state_gap", self.gaps), ("answer", self.answers)):
            v = np.array(values) if values else np.zeros(1)
            out |= {f"{name}_median_s": float(np.median(v)), f"{name}_p95_s":
                    float(np.percentile(v, 95)), f"{name}_max_s": float(v.max())}  # fmt: skip
        return out

    def close(self) -> None:
        self._stop.set()
        self.thread.join()
        self.executor.remove_node(self.node)
        self.executor.shutdown()
        self.node.destroy_node()


def description_from_topic(node: Node, timeout: float) -> str:
    """The robot's URDF from ``robot_description`` (latched, as robot_state_publisher publishes
    it), waited for at most ``timeout`` [s]."""
    got: list[str] = []
    sub = node.create_subscription(String, ROBOT_DESCRIPTION, lambda m: got.append(m.data),
                                   LATCHED_QOS)  # fmt: skip
    executor = SingleThreadedExecutor(context=node.context)
    executor.add_node(node)
    try:
        deadline = time.monotonic() + timeout
        while not got and time.monotonic() < deadline:
            executor.spin_once(timeout_sec=0.05)
    finally:
        executor.remove_node(node)
        executor.shutdown()
        node.destroy_subscription(sub)
    if not got:
        raise HardwareError(
            f"no robot description on {node.resolve_topic_name(ROBOT_DESCRIPTION)} within "
            f"{timeout} s: is robot_state_publisher running (or give robot_description a file)?"
        )
    return got[0]


class Ros2ControlHardware(JointHardware):
    """The driver's hardware on a ros2_control robot (``JointHardware`` over
    ``Ros2ControlJoints``): leg odometry measures the body's motion, its description is the
    robot's (the robot's side publishes it and the joint states)."""

    Params = Ros2ControlParams
    robot_publishes = True

    @classmethod
    def connect(cls, params, node, description: str | None) -> Ros2ControlHardware:
        urdf = description or description_from_topic(node, params.start_timeout)
        try:
            legs = Legs(urdf)
        except DescriptionError as exc:
            raise HardwareError(f"the robot's description: {exc}") from exc
        return cls(params, make_plan(params), Ros2ControlJoints(node, params), legs, urdf)

    def description(self) -> None:
        """The robot's side publishes it."""

    def joint_states(self) -> None:
        """The robot's side publishes them."""
