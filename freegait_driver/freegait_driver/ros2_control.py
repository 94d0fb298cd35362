"""``hardware: ros2_control``: the driver drives a robot through ros2_control, as upstream Jazzy
behaves (ros2_control 4.46.0, ros2_controllers 4.42.1; docs/hardware.md cites the files).

The robot's side is what ros2_control gives any robot: a controller manager; its
``joint_state_broadcaster`` publishing ``sensor_msgs/JointState`` on ``joint_states``; a position
controller, either ``forward_command_controller`` (``std_msgs/Float64MultiArray`` on
``<controller>/commands``, ``data[i]`` the position of the i-th joint of its ``joints``
parameter) or ``joint_trajectory_controller`` (``trajectory_msgs/JointTrajectory`` on
``<controller>/joint_trajectory``: one short trajectory per control step, or one per motion); and
the robot's URDF on ``robot_description`` (latched, as robot_state_publisher publishes it), or in a
file (the driver's ``robot_description`` parameter). The legs' kinematics come from that URDF
(``freegait_msgs.description``), the slices are ``JointHardware``'s; contact is sensed from per-foot
contact topics (``contact_topics``: ``std_msgs/Bool``, true when the foot carries load), else from
the joints' efforts or, where they carry no information, their positions (``contact``).

At the start the driver waits, within ``start_timeout``, for joint states with finite positions
(state interfaces read NaN until the hardware's first read), asks the controller manager
(``<controller_manager>/list_controllers``) for the controller's type and state until it is
active, reads its joints from the controller itself (its ``joints`` parameter: the order of a
forward_command_controller's array) and refuses one that does not command the description's 18
joints' positions, saying why. While it drives it watches the manager's activity
(``<controller_manager>/activity``): a controller deactivated (a ``ros2 control
switch_controllers``, or the manager's reaction to an update that failed) stops the robot with the
reason.

Time is the joint states' stamps (the controller manager's clock). The driver commands one target
per joint state it receives: ``control_period`` is the period joint_state_broadcaster publishes at
(its ``update_rate``, which may be lower than the manager's), and the driver says so when the
stamps show another. A joint state that is late holds the robot (no new target: the controller
holds the last one) until fresh ones come; a gap longer than ten control periods is counted in
the diagnostics, and only a silence of ``state_timeout`` stops the robot for good (never a step on
stale data). A stop (``hold``) commands the positions measured now, in every controller mode (a
joint_trajectory_controller's running trajectory replaced by a one-point one, as its own hold).
"""

from __future__ import annotations

import threading
import time
from collections import deque
from dataclasses import dataclass

import numpy as np
import rclpy
from builtin_interfaces.msg import Duration
from controller_manager_msgs.msg import ControllerManagerActivity
from controller_manager_msgs.srv import ListControllers
from rcl_interfaces.srv import GetParameters
from rclpy.executors import (
    ExternalShutdownException,
    ShutdownException,
    SingleThreadedExecutor,
)
from rclpy.node import Node
from sensor_msgs.msg import JointState
from std_msgs.msg import Bool, Float64MultiArray, String
from trajectory_msgs.msg import JointTrajectory, JointTrajectoryPoint

from freegait_driver.hardware import HardwareError
from freegait_driver.joint_hardware import JointHardware, JointHardwareParams, Joints, make_plan

# COMMAND_QOS (reliable, volatile, depth 10) is rclcpp's system default QoS, which the
# controllers' command topics and joint_state_broadcaster's topic use
from freegait_msgs.contract import COMMAND_QOS, JOINT_STATES, LATCHED_QOS, ROBOT_DESCRIPTION
from freegait_msgs.description import JOINT_NAMES, DescriptionError, JointStates, Legs
from freegait_msgs.params import param
from freegait_msgs.robot import LEGS

CONTROLLER_TYPES = {
    "forward_command_controller/ForwardCommandController": "forward",
    "position_controllers/JointGroupPositionController": "forward",
    "joint_trajectory_controller/JointTrajectoryController": "trajectory",
}
"""The controllers the driver commands, by their type in the controller manager: a
forward_command_controller (its position variant, JointGroupPositionController, too) or a
joint_trajectory_controller."""
ACTIVITY_QOS = LATCHED_QOS
"""The controller manager's ``~/activity``: reliable, transient local, depth 1."""
GAP_PERIODS = 10
"""A gap: no fresh joint state for more than this many control periods (counted in the
diagnostics; the robot holds meanwhile)."""
RATE_CHECK = 50
"""After this many joint states the driver compares their period, by their stamps, with
``control_period``."""


@dataclass(frozen=True)
class Ros2ControlParams(JointHardwareParams):
    """The plan's and the legs' parameters (``JointHardwareParams``) and ros2_control's."""

    controller_manager: str = param(
        "controller_manager",
        "The controller manager's node (relative: in the driver's namespace), whose "
        "list_controllers and activity tell the controller's type and state.",
    )
    controller_name: str = param(
        "position_controller",
        "The position controller in the controller manager, a forward_command_controller or a "
        "joint_trajectory_controller (its type, from the manager, says which): its node (its "
        "joints parameter) and its topics.",
    )
    trajectory: str = param(
        "step",
        "joint_trajectory_controller: step, one trajectory of one point per control step; "
        "motion, one trajectory of every control step's point per motion (docs/hardware.md "
        "measures which keeps the slice's timing).",
    )
    joint_states_topic: str = param(
        JOINT_STATES, "Where joint_state_broadcaster publishes the joints (sensor_msgs/JointState)."
    )
    contact_topics: str = param(
        "",
        "Per-foot contact sensors (std_msgs/Bool, true: the foot carries load), the topic's name "
        "with {leg} for the leg, e.g. leg{leg}/contact; empty: none (contact from the joints: "
        "contact).",
    )
    state_timeout: float = param(
        1.0,
        "No fresh joint state (finite, newer by its stamp) for this long while driving stops the "
        "robot for good [s]; a shorter gap holds it (no new target) until fresh ones come.",
    )
    start_timeout: float = param(
        10.0,
        "How long the driver waits at start for the robot description, finite joint states and "
        "the controller, active [s].",
    )
    tracking_tolerance: float = param(
        0.5,
        "After a motion, a joint further than this from its last target means the controller "
        "does not follow its commands: the robot is stopped [rad] (a landing foot pressing on "
        "the floor lags its target by up to 0.22 rad on the MuJoCo body).",
    )

    def __post_init__(self) -> None:
        super().__post_init__()
        if self.trajectory not in ("step", "motion"):
            raise ValueError(f"trajectory must be step or motion, not {self.trajectory!r}")
        if not (self.state_timeout > 0 and self.start_timeout > 0):
            raise ValueError("state_timeout and start_timeout must be > 0 s")


def joint_order(names: list[str], controller: str) -> list[str]:
    """The joints a controller commands (its ``joints`` parameter), checked: the description's 18,
    each once; HardwareError naming what is wrong."""
    unknown = [n for n in names if n not in JOINT_NAMES]
    missing = [n for n in JOINT_NAMES if n not in names]
    if unknown or missing or len(names) != len(JOINT_NAMES):
        raise HardwareError(
            f"{controller} commands the joints {names}, not the description's 18 once each "
            f"(unknown {unknown}, missing {missing})"
        )
    return list(names)


class Ros2ControlJoints(Joints):
    """The robot's joints behind ros2_control, served by a node of the driver's own
    (``<driver>_joints``, in its namespace and context) that an executor spins in a thread of its
    own, so that a slice, which waits for joint states, runs inside the driver's callback."""

    def __init__(self, driver: Node, params: Ros2ControlParams) -> None:
        self.params, self.period = params, params.control_period
        self.node = rclpy.create_node(
            driver.get_name() + "_joints", namespace=driver.get_namespace(), context=driver.context
        )
        self.log = self.node.get_logger()
        self.manager = self.node.resolve_topic_name(params.controller_manager)
        self.controller = self.node.resolve_topic_name(params.controller_name)
        self._changed = threading.Condition()
        self._state: JointStates | None = None  # the last fresh joint state
        self._count = 0  # fresh joint states received
        self._names: list[str] = []  # the joint states' names, as last received
        self._index: np.ndarray | None = None  # where each of JOINT_NAMES is in the message
        self._error: str | None = None  # what made the robot unusable
        self._stale = "none came"  # why the joint states since the last fresh one are not
        self._fresh_wall: float | None = None  # when the last fresh one came [s, monotonic]
        self._efforts: list[np.ndarray] = []  # the first RATE_CHECK fresh states' efforts
        self._stamp_gaps: deque[float] = deque(maxlen=1000)  # between fresh stamps [s]
        self._active = False  # the controller was found active (the activity is watched)
        self._feet: list[bool | None] = [None] * 6
        self.gaps: deque[float] = deque(maxlen=1000)
        """The wall time between the last successive fresh joint states [s]."""
        self.answers: deque[float] = deque(maxlen=1000)
        """The wall time from the last joint states to the commands that answered them [s]."""
        self.held = {"count": 0, "longest": 0.0, "total": 0.0}
        """The gaps (no fresh joint state for more than GAP_PERIODS control periods): how many,
        the longest and their sum [s]."""
        self._targets: np.ndarray | None = None  # the last command, JOINT_NAMES order
        self._motion: tuple[float, np.ndarray] | None = None  # a motion's trajectory: when sent
        self.node.create_subscription(
            JointState, params.joint_states_topic, self._on_joint_state, COMMAND_QOS
        )
        self.node.create_subscription(ControllerManagerActivity, f"{self.manager}/activity",
                                      self._on_activity, ACTIVITY_QOS)  # fmt: skip
        if params.contact_topics:
            for leg in LEGS:
                self.node.create_subscription(
                    Bool, params.contact_topics.format(leg=leg),
                    lambda msg, i=leg - 1: self._on_contact(i, msg), COMMAND_QOS,
                )  # fmt: skip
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

    # -- the start ----------------------------------------------------------------------------

    def _wait_for_start(self) -> None:
        """Finite joint states, the controller active, its joints, its topic matched: each within
        what is left of ``start_timeout``, or HardwareError saying which is missing."""
        p = self.params
        deadline = time.monotonic() + p.start_timeout
        topic = self.node.resolve_topic_name(p.joint_states_topic)
        with self._changed:
            came = self._changed.wait_for(lambda: self._state is not None or self._error,
                                          p.start_timeout)  # fmt: skip
            if self._error:
                raise HardwareError(f"{topic}: {self._error}")
            if not came:
                why = (
                    f"{self._stale}: has the hardware read its joints yet? (a URDF's "
                    "<ros2_control> initial_value gives states before that)"
                )
                if self._stale == "none came":
                    why = "none came: is joint_state_broadcaster running?"
                raise HardwareError(f"no joint states on {topic} within {p.start_timeout} s: {why}")
        if p.contact_topics:
            with self._changed:
                if not self._changed.wait_for(lambda: None not in self._feet,
                                              max(deadline - time.monotonic(), 0.0)):  # fmt: skip
                    missing = [i + 1 for i, f in enumerate(self._feet) if f is None]
                    raise HardwareError(f"no contact from the feet of legs {missing}")
        kind, joints = self._controller(deadline)
        self.kind, self.order = kind, joint_order(joints, p.controller_name)
        self._to_controller = np.array([JOINT_NAMES.index(n) for n in self.order])
        if kind == "forward":
            self.topic = f"{self.controller}/commands"
            self.pub = self.node.create_publisher(Float64MultiArray, self.topic, COMMAND_QOS)
        else:
            self.topic = f"{self.controller}/joint_trajectory"
            self.pub = self.node.create_publisher(JointTrajectory, self.topic, COMMAND_QOS)
        while self.pub.get_subscription_count() == 0:
            if time.monotonic() > deadline:
                raise HardwareError(
                    f"{p.controller_name} is active but its topic {self.topic} matched no "
                    f"subscription within {p.start_timeout} s (DDS discovery between the "
                    "computers?)"
                )
            time.sleep(0.01)

    def _controller(self, deadline: float) -> tuple[str, list[str]]:
        """The controller's kind (``CONTROLLER_TYPES``) and joints, once the controller manager
        lists it active; HardwareError with what the manager said by ``deadline``."""
        p, name = self.params, self.params.controller_name
        listing = self.node.create_client(ListControllers, f"{self.manager}/list_controllers")
        what, advice = (f"no controller manager answers on {listing.srv_name}",
                        "is ros2_control_node running?")  # fmt: skip
        while True:
            states = self._call(listing, ListControllers.Request(), deadline)
            if states is not None:
                found = {c.name: c for c in states.controller}
                mine = found.get(name)
                if mine is None:
                    what = (
                        f"the controller manager has no controller {name} (it has {sorted(found)})"
                    )
                    advice = f"load it (spawner {name})"
                elif mine.type not in CONTROLLER_TYPES:
                    raise HardwareError(
                        f"{name} is a {mine.type}: the driver commands a "
                        "forward_command_controller or a joint_trajectory_controller"
                    )
                elif mine.state == "active":
                    break
                else:
                    what = f"{name} is {mine.state}"
                    advice = (f"activate it (ros2 control switch_controllers --activate {name}; "
                              "the spawner activates it unless given --inactive)")  # fmt: skip
            if time.monotonic() > deadline:
                raise HardwareError(f"{what} (waited {p.start_timeout} s): {advice}")
            time.sleep(0.1)
        with self._changed:
            self._active = True
        kind = CONTROLLER_TYPES[mine.type]
        asked = ["joints", "interface_name" if kind == "forward" else "command_interfaces"]
        client = self.node.create_client(GetParameters, f"{self.controller}/get_parameters")
        values = self._call(client, GetParameters.Request(names=asked), deadline)
        if values is None or len(values.values) != 2:
            raise HardwareError(f"{name}'s parameters could not be read ({client.srv_name})")
        joints, interface = values.values
        interfaces = (
            [interface.string_value] if kind == "forward" else list(interface.string_array_value)
        )
        if interfaces != ["position"]:
            raise HardwareError(
                f"{name} commands the joints' {interfaces} interfaces, not position alone"
            )
        return kind, list(joints.string_array_value)

    def _call(self, client, request, deadline: float):
        """The response of ``client``'s service to ``request``, or None if none came by
        ``deadline`` (the node's executor answers in its thread)."""
        if not client.wait_for_service(timeout_sec=max(deadline - time.monotonic(), 0.0)):
            return None
        done = threading.Event()
        future = client.call_async(request)
        future.add_done_callback(lambda _: done.set())
        if not done.wait(max(deadline - time.monotonic(), 0.0)):
            future.cancel()
            return None
        return future.result()

    # -- what comes from the robot ------------------------------------------------------------

    def _on_activity(self, msg: ControllerManagerActivity) -> None:
        """The controller manager's activity: once the controller was found active, any other
        state of it stops the robot."""
        name = self.params.controller_name
        state = next((c.state.label for c in msg.controllers if c.name == name), "unloaded")
        with self._changed:
            if self._active and state != "active" and not self._error:
                self._error = (f"{name} is {state} ({self.manager}/activity): the controller "
                               "manager deactivated it, the robot is stopped")  # fmt: skip
                self._changed.notify_all()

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
            stamp = msg.header.stamp.sec + msg.header.stamp.nanosec * 1e-9
            if not np.all(np.isfinite(position)):
                self._stale = "their positions are not finite"
                return
            last = self._state
            if last is not None and stamp <= last.time:
                self._stale = "their stamps do not advance"
                return
            n = len(msg.name)
            velocity = (np.asarray(msg.velocity, dtype=np.float64)[self._index]
                        if len(msg.velocity) == n else None)  # fmt: skip
            effort = (np.asarray(msg.effort, dtype=np.float64)[self._index]
                      if len(msg.effort) == n else None)  # fmt: skip
            self._count += 1
            self._state = JointStates(stamp, position, velocity, effort)
            now = time.monotonic()
            if self._fresh_wall is not None:
                self._note_gap(now - self._fresh_wall)
            if last is not None:
                self._stamp_gaps.append(stamp - last.time)
            self._fresh_wall = now
            if len(self._efforts) < RATE_CHECK:
                self._efforts.append(effort)
            elif self._count == RATE_CHECK + 1:
                self._check_rate()
            self._changed.notify_all()

    def _note_gap(self, gap: float) -> None:
        self.gaps.append(gap)
        if gap > GAP_PERIODS * self.period:
            h = self.held
            h["count"] += 1
            h["longest"], h["total"] = max(h["longest"], gap), h["total"] + gap
            self.log.warn(
                f"joint states paused {gap:.2f} s ({h['count']} gaps so far): the robot held, no "
                "step on stale data", throttle_duration_sec=1.0,
            )  # fmt: skip

    def _check_rate(self) -> None:
        """Say once when the joint states' period (by their stamps) is not ``control_period``."""
        period = float(np.median(self._stamp_gaps))
        if abs(period - self.period) > 0.2 * self.period:
            self.log.warn(
                f"joint states come every {period:.4f} s by their stamps, but control_period is "
                f"{self.period} s: set control_period to joint_state_broadcaster's period (1 / "
                "its update_rate, not the controller manager's): the driver answers each joint "
                "state with one target"
            )

    def _on_contact(self, leg: int, msg: Bool) -> None:
        with self._changed:
            self._feet[leg] = bool(msg.data)

    def effort_flaw(self) -> str | None:
        """From the start's joint states: no efforts, or efforts not finite (joint_state_broadcaster
        fills NaN for a joint whose hardware exports no effort state), or constant (a state
        nothing updates, mock_components/GenericSystem's 0.0)."""
        with self._changed:
            efforts = list(self._efforts)
        if any(e is None for e in efforts):
            return "the joint states carry no efforts"
        values = np.array(efforts)
        if not np.all(np.isfinite(values)):
            return ("the joint states' efforts are NaN: the hardware exports no effort state "
                    "interface")  # fmt: skip
        if np.all(values == values[0]):
            return (f"the joint states' efforts did not change over {len(values)} states: an "
                    "effort state nothing updates")  # fmt: skip
        return None

    # -- the joints ---------------------------------------------------------------------------

    def read(self) -> JointStates:
        with self._changed:
            if self._error:
                raise HardwareError(self._error)
            return self._state

    def command(self, position: np.ndarray) -> None:
        if self._fresh_wall is not None:
            self.answers.append(time.monotonic() - self._fresh_wall)
        self._targets = np.asarray(position, dtype=np.float64)
        if self.kind == "forward" or self.params.trajectory == "step":
            self._send(self._targets, self.period)

    def _send(self, position: np.ndarray, after: float) -> None:
        """Command ``position`` (JOINT_NAMES order): a forward_command_controller's array; a
        joint_trajectory_controller's one point ``after`` seconds from now."""
        values = position[self._to_controller].tolist()
        if self.kind == "forward":
            self.pub.publish(Float64MultiArray(data=values))
        else:
            self.pub.publish(self._trajectory([values], after))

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
        if self.kind == "trajectory" and self.params.trajectory == "motion":
            targets = np.asarray(targets, dtype=np.float64)
            self._motion = (time.monotonic(), targets)
            self.pub.publish(
                self._trajectory(targets[:, self._to_controller].tolist(), self.period)
            )

    def _trajectory(self, points: list[list[float]], first: float) -> JointTrajectory:
        """Points a control period apart, the first ``first`` seconds from now (a stamp of zero:
        start at once, as joint_trajectory_controller takes it)."""
        out = JointTrajectory(joint_names=self.order)
        for k, positions in enumerate(points):
            ns = round((first + k * self.period) * 1e9)
            at = Duration(sec=ns // 1_000_000_000, nanosec=ns % 1_000_000_000)
            out.points.append(JointTrajectoryPoint(positions=positions, time_from_start=at))
        return out

    def step(self) -> float:
        """Wait for the next fresh joint state, holding the robot meanwhile (the controller holds
        the last target); HardwareError after ``state_timeout`` without one. A stop signal (the
        context going down) ends the slice under way (ExternalShutdownException: the node is
        stopping, the robot holds its last command)."""
        context, timeout = self.node.context, self.params.state_timeout
        with self._changed:
            seen = self._count
            came = self._changed.wait_for(
                lambda: self._count > seen or self._error or not context.ok(), timeout
            )
            if not context.ok():
                raise ExternalShutdownException()
            if self._error:
                raise HardwareError(self._error)
            if not came:
                raise HardwareError(
                    f"no fresh joint state for {timeout} s ({self._stale}): the robot is stopped"
                )
            self._stale = "none came"
            return self._state.time

    def hold(self) -> None:
        """Stop the joints where they are, in every controller mode: the positions measured now,
        where the joint states are fresh; where they stopped coming, what the controller follows
        now (the last target, or a motion's trajectory where it is by now). A
        joint_trajectory_controller gets them as a one-point trajectory that starts at once,
        replacing the one it runs (its own hold position). Once the context is down (a stop
        signal) nothing can be sent, and the controller holds the last command it had."""
        with self._changed:
            state, fresh = self._state, self._fresh_wall
        if state is None or self._targets is None or not self.node.context.ok():
            return
        now = time.monotonic()
        if now - fresh <= GAP_PERIODS * self.period:
            position = state.position
        elif self._motion is not None:
            began, targets = self._motion
            position = targets[min(int((now - began) / self.period), len(targets) - 1)]
        else:
            position = self._targets
        self._targets = position
        self._send(position, 0.0)

    def contacts(self) -> np.ndarray | None:
        if not self.params.contact_topics:
            return None
        with self._changed:
            return np.array(self._feet, dtype=bool)

    def status(self) -> dict[str, float | int]:
        """The joint states: how many; the gaps the robot held in (how many, the longest, their
        sum [s]); their period by their stamps (median [s]); the timing of the last 1000: the wall
        time between successive ones, and from one to the command that answered it (median, 95th
        percentile, largest) [s]."""
        h = self.held
        out: dict[str, float | int] = {
            "joint_states": self._count,
            "joint_state_gaps": h["count"],
            "joint_state_gap_longest_s": h["longest"],
            "joint_state_gaps_total_s": h["total"],
            "joint_state_period_s": float(np.median(self._stamp_gaps)) if self._stamp_gaps else 0.0,
        }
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
        joints = Ros2ControlJoints(node, params)
        try:
            hardware = cls(params, make_plan(params), joints, legs, urdf)
        except Exception:
            joints.close()
            raise
        node.get_logger().info(
            f"{params.controller_name}: a {joints.kind} controller over {joints.order[0]}, ...; "
            f"contact from {hardware.sensing_why}"
        )
        return hardware

    def description(self) -> None:
        """The robot's side publishes it."""

    def joint_states(self) -> None:
        """The robot's side publishes them."""
