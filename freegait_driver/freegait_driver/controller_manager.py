"""The stand-in's controller manager: ros2_control's controller manager and the controllers a
hexapod runs (joint_state_broadcaster, forward_command_controller, joint_trajectory_controller), as
upstream Jazzy behaves, over a hardware of 18 position-commanded joints, for ``ros2_control_body``.

Each behaviour copies the upstream source it cites (ros2_control 4.46.0 ``RC``, ros2_controllers
4.42.1 ``RCS``; docs/hardware.md's table lists them): the nodes and their names (each controller
a node of its own name in the manager's namespace, with its parameters, ``RC``
controller_interface/src/controller_interface_base.cpp 77-79), the services ``list_controllers``
and ``switch_controller`` and the latched ``activity`` topic (``RC``
controller_manager/src/controller_manager.cpp), the controllers' topics, what they take, drop and
refuse, with the upstream messages. One update a control period: the broadcaster publishes the
joints as read, the active position controller computes the target the hardware gets.
"""

from __future__ import annotations

import numpy as np
from builtin_interfaces.msg import Time
from controller_manager_msgs.msg import (
    ControllerManagerActivity,
    ControllerState,
    NamedLifecycleState,
)
from controller_manager_msgs.srv import ListControllers, SwitchController
from lifecycle_msgs.msg import State
from rclpy.node import Node
from sensor_msgs.msg import JointState
from std_msgs.msg import Float64MultiArray, Header
from trajectory_msgs.msg import JointTrajectory

from freegait_driver.ros2_control import ACTIVITY_QOS, COMMAND_QOS
from freegait_msgs.description import JOINT_NAMES, JointStates
from freegait_msgs.node_main import QUIET

LIFECYCLE = {
    "unconfigured": State.PRIMARY_STATE_UNCONFIGURED,
    "inactive": State.PRIMARY_STATE_INACTIVE,
    "active": State.PRIMARY_STATE_ACTIVE,
}
"""The controllers' lifecycle states: rcl's labels and lifecycle_msgs' ids."""
HARDWARE_COMPONENT = "freegait_hexapod"
"""The hardware component's name (hexapod.ros2_control.xml's <ros2_control name>)."""
BROADCASTER, FORWARD, TRAJECTORY = (
    "joint_state_broadcaster",
    "position_controller",
    "position_trajectory_controller",
)
"""The controllers the manager loads, by controllers.yaml's names."""


class UpdateError(RuntimeError):
    """A controller's update returned ERROR (``RC`` controller_manager.cpp 3432-3503: the manager
    deactivates it)."""


def seconds(stamp: Time) -> float:
    return stamp.sec + stamp.nanosec * 1e-9


def stamp(at: float) -> Time:
    """The message time of ``at`` [s]."""
    ns = round(at * 1e9)
    return Time(sec=ns // 1_000_000_000, nanosec=ns % 1_000_000_000)


class Controller:
    """A controller loaded in the manager: a node of its own (its parameters, its topics), a
    lifecycle state, and an update each control period while active."""

    type: str = ""
    every = 1  # the manager's updates between two of its own (joint_state_broadcaster's rate)

    def __init__(self, manager: Node, name: str, joints: list[str]) -> None:
        self.name, self.state, self.joints = name, "inactive", list(joints)
        self.took = False  # a command taken since the manager last asked (``taken``)
        # its own arguments only, as upstream (its node options: use_global_arguments false)
        self.node = Node(name, namespace=manager.get_namespace(), context=manager.context,
                         use_global_arguments=False)  # fmt: skip
        self.log = self.node.get_logger()

    @property
    def command_interfaces(self) -> list[str]:
        return []

    @property
    def state_interfaces(self) -> list[str]:
        return []

    def activate(self, state: JointStates) -> None:
        """on_activate."""

    def update(self, now: float, state: JointStates) -> np.ndarray | None:
        """The targets it writes, shape (18,), JOINT_NAMES order, NaN for a joint it does not
        command (None: none written); UpdateError."""
        return None


class JointStateBroadcaster(Controller):
    """joint_state_broadcaster (``RCS`` joint_state_broadcaster/src/joint_state_broadcaster.cpp):
    ``joint_states`` in the manager's namespace, system default QoS; position, velocity and effort
    arrays always as long as the joints, an interface the hardware lacks read as NaN
    (kUninitializedValue, lines 36 and 341-343: the state given holds them so); stamped with the
    update's time (the manager's clock, 412-446); at its own ``update_rate`` when lower than the
    manager's (``RC`` controller_manager.cpp 3362-3385: cycles skipped)."""

    type = "joint_state_broadcaster/JointStateBroadcaster"

    def __init__(self, manager: Node, name: str, every: int) -> None:
        super().__init__(manager, name, list(JOINT_NAMES))
        self.every, self._cycle = every, 0
        self.pub = self.node.create_publisher(JointState, "joint_states", COMMAND_QOS,
                                              event_callbacks=QUIET)  # fmt: skip

    @property
    def state_interfaces(self) -> list[str]:
        return [f"{j}/{i}" for j in JOINT_NAMES for i in ("position", "velocity", "effort")]

    def update(self, now: float, state: JointStates) -> None:
        self._cycle += 1
        if (self._cycle - 1) % self.every:
            return None
        self.pub.publish(JointState(
            header=Header(stamp=stamp(now)), name=list(JOINT_NAMES),
            position=state.position.tolist(), velocity=state.velocity.tolist(),
            effort=state.effort.tolist(),
        ))  # fmt: skip
        return None


class ForwardCommandController(Controller):
    """forward_command_controller (``RCS`` forward_command_controller/src/
    forward_controllers_base.cpp): ``~/commands`` (Float64MultiArray, ``data[i]`` the i-th of its
    ``joints``), subscribed from its configuration on, so taken while inactive too, a message with
    a non-finite value dropped with a warning (79-87); on activation the command kept is reset to
    NaN, so that none from before is applied (131-135); an update with no command (empty or all
    NaN) writes nothing, one whose size is not its joints' count fails (169-176: ERROR)."""

    type = "forward_command_controller/ForwardCommandController"

    def __init__(self, manager: Node, name: str, joints: list[str]) -> None:
        super().__init__(manager, name, joints)
        self.node.declare_parameter("joints", list(joints))
        self.node.declare_parameter("interface_name", "position")
        self._kept = np.zeros(0)  # the last command taken
        self._index = np.array([JOINT_NAMES.index(n) for n in joints])  # data[i]'s joint
        self.node.create_subscription(Float64MultiArray, "~/commands", self.on_commands,
                                      COMMAND_QOS)  # fmt: skip

    @property
    def command_interfaces(self) -> list[str]:
        return [f"{j}/position" for j in self.joints]

    def on_commands(self, msg: Float64MultiArray) -> None:
        data = np.asarray(msg.data, dtype=np.float64)
        if not np.all(np.isfinite(data)):
            self.log.warn("Non-finite value received. Dropping message", throttle_duration_sec=1.0)
            return
        self._kept, self.took = data, True

    def activate(self, state: JointStates) -> None:
        self._kept = np.full(len(self.joints), np.nan)

    def update(self, now: float, state: JointStates) -> np.ndarray | None:
        command = self._kept
        if np.all(np.isnan(command)):  # empty too: no command received yet
            return None
        if len(command) != len(self.joints):
            self.log.error(f"command size ({len(command)}) does not match number of interfaces "
                           f"({len(self.joints)})", throttle_duration_sec=1.0)  # fmt: skip
            raise UpdateError(self.name)
        out = np.full(len(JOINT_NAMES), np.nan)
        out[self._index] = command
        return out


class JointTrajectoryController(Controller):
    """joint_trajectory_controller (``RCS`` joint_trajectory_controller/src/
    joint_trajectory_controller.cpp, ``jtc``, and src/trajectory.cpp): ``~/joint_trajectory``,
    subscribed from its configuration on; a message validated (``jtc`` 1671-1816, the upstream
    errors) and, while inactive, dropped without a word (1385-1399); a new trajectory replaces the
    running one at the next update (273-284), sampled from the state measured then (297-315),
    its points relative to that update's time when its stamp is zero (trajectory.cpp 126-134),
    positions only: linear between points, the last one held (trajectory.cpp 315-400), the command
    sampled one update period ahead (326-329); on activation it holds the positions measured
    (1201-1229: a one-point trajectory at them)."""

    type = "joint_trajectory_controller/JointTrajectoryController"

    def __init__(self, manager: Node, name: str, joints: list[str], period: float) -> None:
        super().__init__(manager, name, joints)
        self.node.declare_parameter("joints", list(joints))
        self.node.declare_parameter("command_interfaces", ["position"])
        self.node.declare_parameter("state_interfaces", ["position", "velocity"])
        self.period = period
        self._index = [JOINT_NAMES.index(n) for n in joints]  # its joints among the robot's
        self._new: JointTrajectory | None = None  # taken, not yet installed
        # the running trajectory: its start [s], the point before it (time, positions), its
        # points (time from its start, positions), positions in the order of its joints
        self._running: tuple[float, tuple[float, np.ndarray], list] | None = None
        self.node.create_subscription(JointTrajectory, "~/joint_trajectory", self.on_trajectory,
                                      COMMAND_QOS)  # fmt: skip

    @property
    def command_interfaces(self) -> list[str]:
        return [f"{j}/position" for j in self.joints]

    @property
    def state_interfaces(self) -> list[str]:
        return [f"{j}/{i}" for j in self.joints for i in ("position", "velocity")]

    def _invalid(self, msg: JointTrajectory) -> str | None:
        """``jtc`` validate_trajectory_msg's first failing check, in its order."""
        names = list(msg.joint_names)
        if len(names) != len(self.joints):
            return "Joints on incoming trajectory don't match the controller joints."
        if not msg.points:
            return "Empty trajectory received."
        unknown = [n for n in names if n not in self.joints]
        if unknown:
            return f"Incoming joint {unknown[0]} doesn't match the controller's joints."
        times = [seconds(p.time_from_start) for p in msg.points]
        for i in range(1, len(times)):
            if times[i] <= times[i - 1]:
                return (f"Time between points {i - 1} and {i} is not strictly increasing, it is "
                        f"{times[i - 1]:f} and {times[i]:f} respectively")  # fmt: skip
        for i, point in enumerate(msg.points):
            if len(point.positions) != len(names):
                return (f"Mismatch between joint_names size ({len(names)}) and positions "
                        f"({len(point.positions)}) at point #{i}.")  # fmt: skip
        return None

    def on_trajectory(self, msg: JointTrajectory) -> None:
        why = self._invalid(msg)
        if why:
            self.log.error(why)
        elif self.state == "active":
            self._new, self.took = msg, True

    def activate(self, state: JointStates) -> None:
        self._new = None
        here = state.position[self._index]
        self._running = (0.0, (0.0, here), [(0.0, here)])  # held from any time on

    def update(self, now: float, state: JointStates) -> np.ndarray | None:
        if self._new is not None:
            msg, self._new = self._new, None
            index = [list(msg.joint_names).index(n) for n in self.joints]
            points = [(seconds(p.time_from_start), np.asarray(p.positions, dtype=np.float64)[index])
                      for p in msg.points]  # fmt: skip
            start = seconds(msg.header.stamp) or now
            self._running = (start, (now, state.position[self._index]), points)
        if self._running is None:
            return None
        out = np.full(len(JOINT_NAMES), np.nan)
        out[self._index] = sample(*self._running, now + self.period)
        return out


def sample(start: float, before: tuple[float, np.ndarray], points: list, t: float) -> np.ndarray:
    """Where a trajectory of positions-only ``points`` (time from ``start`` [s], positions) puts
    the joints at ``t`` [s]: linear from ``before`` (time, positions: the state it was installed
    at) to its first point, point to point, then the last point held."""
    at, positions = before
    for offset, target in points:
        end = start + offset
        if t < end:
            w = (t - at) / (end - at) if end > at else 1.0
            return positions + max(w, 0.0) * (target - positions)
        at, positions = end, target
    return positions


class ControllerManager:
    """The controller manager (``RC`` controller_manager/src/controller_manager.cpp, ``cm``): a
    node ``controller_manager`` with ``~/list_controllers``, ``~/switch_controller`` (STRICT and
    BEST_EFFORT, the upstream checks and messages) and ``~/activity`` (reliable, transient local,
    depth 1: every controller's lifecycle state, published at load and at every switch,
    637-643 and 4210-4240); an update each control period over the active controllers; a
    controller whose update fails is deactivated (3447-3503). It loads joint_state_broadcaster
    (publishing every ``every`` updates), a forward_command_controller and a
    joint_trajectory_controller over ``joints`` (their ``joints`` parameter) and activates those
    named ``active`` with the state interfaces' reading ``state``."""

    def __init__(self, node: Node, joints: list[str], period: float, every: int,
                 active: list[str], state: JointStates) -> None:  # fmt: skip
        self.node = Node("controller_manager", namespace=node.get_namespace(),
                         context=node.context, use_global_arguments=False)  # fmt: skip
        self.log = self.node.get_logger()
        self.rate = round(1.0 / period)
        self.controllers: dict[str, Controller] = {
            BROADCASTER: JointStateBroadcaster(self.node, BROADCASTER, every),
            FORWARD: ForwardCommandController(self.node, FORWARD, joints),
            TRAJECTORY: JointTrajectoryController(self.node, TRAJECTORY, joints, period),
        }
        unknown = [a for a in active if a not in self.controllers]
        if unknown:
            raise ValueError(f"active_controllers: no controllers {unknown} (loaded: "
                             f"{list(self.controllers)})")  # fmt: skip
        self.state = state  # the state interfaces as last read
        for name in active:
            self._set(name, "active")
        self.activity = self.node.create_publisher(ControllerManagerActivity, "~/activity",
                                                   ACTIVITY_QOS, event_callbacks=QUIET)  # fmt: skip
        self.node.create_service(ListControllers, "~/list_controllers", self.on_list)
        self.node.create_service(SwitchController, "~/switch_controller", self.on_switch)
        self.publish_activity()

    @property
    def nodes(self) -> list[Node]:
        return [self.node, *(c.node for c in self.controllers.values())]

    def claimed(self, name: str) -> str | None:
        """Another active controller's command interface that ``name``'s would claim."""
        mine = set(self.controllers[name].command_interfaces)
        for other in self.controllers.values():
            if other.name != name and other.state == "active":
                shared = sorted(mine & set(other.command_interfaces))
                if shared:
                    return shared[0]
        return None

    # -- the control loop ---------------------------------------------------------------------

    def update(self, now: float, state: JointStates) -> np.ndarray | None:
        """One cycle over the state interfaces' reading ``state`` at ``now`` (the manager's clock
        [s]): every active controller's update; the target the hardware gets (None: none
        written)."""
        self.state = state
        target, failed = None, []
        for controller in self.controllers.values():
            if controller.state != "active":
                continue
            try:
                out = controller.update(now, state)
            except UpdateError:
                failed.append(controller.name)
                continue
            target = out if out is not None else target
        if failed:
            listed = "".join(f"{n} " for n in failed)
            self.log.error(f"Deactivating controllers : [ {listed}] as their update resulted in an "
                           "error!")  # fmt: skip
            for name in failed:
                self._set(name, "inactive")
            self.publish_activity()
        return target

    def taken(self) -> bool:
        """An active controller took a command since the last call."""
        took = any(c.took and c.state == "active" for c in self.controllers.values())
        for c in self.controllers.values():
            c.took = False
        return took

    def _set(self, name: str, state: str) -> None:
        controller = self.controllers[name]
        controller.state = state
        if state == "active":
            controller.activate(self.state)

    # -- the services and the activity --------------------------------------------------------

    def publish_activity(self) -> None:
        msg = ControllerManagerActivity()
        msg.header.stamp = stamp(self.state.time)  # the manager's clock: simulated time
        msg.controllers = [
            NamedLifecycleState(name=c.name, state=State(id=LIFECYCLE[c.state], label=c.state))
            for c in self.controllers.values()
        ]
        msg.hardware_components = [NamedLifecycleState(name=HARDWARE_COMPONENT, state=State(
            id=State.PRIMARY_STATE_ACTIVE, label="active"))]  # fmt: skip
        self.activity.publish(msg)

    def on_list(self, request, response):
        """``cm`` 2765-2869: name, type, state; claimed interfaces while active; the required
        interfaces while active or inactive."""
        for c in self.controllers.values():
            response.controller.append(ControllerState(
                name=c.name, state=c.state, type=c.type, is_async=False,
                update_rate=self.rate // c.every,
                claimed_interfaces=c.command_interfaces if c.state == "active" else [],
                required_command_interfaces=c.command_interfaces,
                required_state_interfaces=c.state_interfaces,
            ))  # fmt: skip
        return response

    def on_switch(self, request, response):
        """``cm`` switch_controller_cb (1833-2252) and evaluate_switch_result (333-431): the
        deactivations, then the activations, checked; STRICT fails at the first problem and
        switches nothing, BEST_EFFORT (and an unset strictness, AUTO, FORCE_AUTO) drops what
        cannot be switched."""
        strict = request.strictness == SwitchController.Request.STRICT
        if request.strictness == 0:
            self.log.info("Controller Manager: to switch controllers you need to specify a "
                          "strictness level of controller_manager_msgs::SwitchController::STRICT "
                          "(2) or ::BEST_EFFORT (1). When unspecified, the default is "
                          "BEST_EFFORT", once=True)  # fmt: skip
        elif request.strictness in (SwitchController.Request.AUTO,
                                    SwitchController.Request.FORCE_AUTO):  # fmt: skip
            self.log.warn("Controller Manager: AUTO is not currently implemented. Defaulting to "
                          "BEST_EFFORT")  # fmt: skip
        off, on = list(request.deactivate_controllers), list(request.activate_controllers)
        if off:
            self.log.info(f"Deactivating controllers: [ {''.join(f'{n} ' for n in off)}]")
        if on:
            self.log.info(f"Activating controllers: [ {''.join(f'{n} ' for n in on)}]")
        lists = []
        for verb, names in (("deactivate", off), ("activate", on)):
            kept, messages = [], []
            for name in names:
                problem = self._problem(verb, name, off)
                if problem is None:
                    kept.append(name)
                    continue
                self.log.warn(problem)
                if strict:
                    self.log.error("Aborting, no controller is switched! ('STRICT' switch)")
                    response.ok, response.message = False, problem
                    return response
                messages.append(problem + "\n")
            if names and not kept and any(n not in self.controllers for n in names):
                response.ok, response.message = False, "".join(messages)
                return response
            lists.append(kept)
        off, on = lists
        if not off and not on:
            self.log.info("Empty activate and deactivate list, not requesting switch")
            response.ok = True
            response.message = ("After checking the controllers, no controllers need to be "
                                "activated or deactivated.")  # fmt: skip
            return response
        for name in off:
            self._set(name, "inactive")
        for name in on:
            self._set(name, "active")
        self.publish_activity()
        response.ok, response.message = True, "Successfully switched controllers!"
        if not strict:
            if off:
                response.message += f"\nDeactivated controllers: [ {' '.join(off)} ]"
            if on:
                response.message += f"\nActivated controllers: [ {' '.join(on)} ]"
        self.log.info("Successfully switched controllers!")
        return response

    def _problem(self, verb: str, name: str, deactivating: list[str]) -> str | None:
        """Why ``name`` cannot be ``verb``d (the upstream message), or None."""
        controller = self.controllers.get(name)
        if controller is None:
            return (f"Could not {verb} controller with name '{name}' because no controller with "
                    "this name exists")  # fmt: skip
        if verb == "deactivate":
            if controller.state != "active":
                return (
                    f"Controller with name '{name}' can not be deactivated since it is not active."
                )
            return None
        if controller.state == "active" and name not in deactivating:
            return f"Controller with name '{name}' is already active."
        claimed = self.claimed(name)
        if claimed is not None and not any(
            claimed in self.controllers[d].command_interfaces for d in deactivating
        ):
            return (f"Unable to activate controller '{name}' since the command interface "
                    f"'{claimed}' is currently claimed by another controller.")  # fmt: skip
        return None
