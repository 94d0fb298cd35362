"""The driver on ros2_control (``hardware: ros2_control``) and the MuJoCo body behind it
(``ros2_control_body``), as processes over DDS: the stand-in behaves as upstream ros2_control
does (a controller manager with its services and activity, joint_state_broadcaster, the position
controllers, efforts as hardware gives them, NaN until the first read), and the driver takes it
as it is: it refuses a robot it cannot drive with the reason, reads the controller's joints from
the controller, finds one inactive or deactivated, walks on efforts that carry no information,
holds through gaps in the joint states and stops for good on a silence, stops the joints in every
controller mode, takes time from the stamps; their example configurations agree with the
description."""

from __future__ import annotations

import dataclasses
import re
import signal
import time
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest
import yaml
from conftest import CONFIG, Driver, ended, start, start_graph
from controller_manager_msgs.msg import ControllerManagerActivity
from controller_manager_msgs.srv import ListControllers, SwitchController
from rclpy.node import Node
from sensor_msgs.msg import JointState
from std_msgs.msg import Float64MultiArray, String
from trajectory_msgs.msg import JointTrajectory

from freegait_driver.controller_manager import FORWARD, TRAJECTORY, ControllerManager, sample
from freegait_driver.node import DriverConfig
from freegait_driver.ros2_control import (
    ACTIVITY_QOS,
    COMMAND_QOS,
    Ros2ControlJoints,
    Ros2ControlParams,
)
from freegait_driver.ros2_control_body import BodyConfig
from freegait_msgs.contract import LATCHED_QOS, ROBOT_DESCRIPTION
from freegait_msgs.description import JOINT_NAMES, JointStates, Legs, urdf_path
from freegait_msgs.msg import StepCommand
from freegait_msgs.robot import TRIPODS, is_stable
from freegait_sim.hexapod import HexapodParams

DRIVER = Path(__file__).resolve().parent.parent / "freegait_driver"
LEGS = Legs(urdf_path().read_text())
STANDING = LEGS.inverse(LEGS.stance(HexapodParams().nominal_points(), np.zeros(6, bool))).ravel()
"""The joints of the standing hexapod, its feet on their nominal points."""
QUICK = ["-p", "realtime_factor:=2.0"]
"""The stand-in at twice realtime (the tests' slices take half the wall time)."""
PATIENT = ["-p", "state_timeout:=2.0", "-p", "start_timeout:=30.0"]
"""A driver that waits longer than on a robot: a loaded machine's stand-in can fall behind its
rate for a moment, and DDS discovery takes seconds there (the tests of a silence and of a start
set their own)."""


def tripod(k: int) -> list[bool]:
    return [leg in TRIPODS[k % 2] for leg in range(1, 7)]


def body(domain: int, *params: str):
    """The stand-in, at twice realtime, with ``params`` (``-p name:=value`` pairs)."""
    return start("freegait_driver", "ros2_control_body", "--ros-args", *QUICK, *params,
                 domain=domain)  # fmt: skip


def driver(domain: int, *params: str):
    return start("freegait_driver", "driver_node", "--ros-args", "-p", "hardware:=ros2_control",
                 *params, domain=domain)  # fmt: skip


def stop(proc, timeout: float = 30) -> str:
    if proc.poll() is None:
        proc.send_signal(signal.SIGINT)
    return ended(proc, timeout)


def walk(graph, watch: Driver, proc, slices: int) -> None:
    """Command ``slices`` tripod slices through the driver ``proc``, each after the last one's
    leg states (the test fails where the driver stops)."""
    graph.spin_until(watch.ready, timeout=60, progress=lambda: proc.poll() or 0)
    for k in range(slices):
        watch.cmd.publish(StepCommand(slice=k, up=tripod(k)))
        graph.spin_until(lambda k=k: k + 1 in watch.states or proc.poll() is not None,
                         timeout=60)  # fmt: skip
        assert proc.poll() is None, stop(proc)


def status(watch: Driver) -> dict[str, str]:
    """The driver's diagnostics values, by key (the hardware's figures among them)."""
    found = [s for name, s in watch.diagnostics.items() if name.startswith("freegait_driver")]
    return {kv.key: kv.value for kv in found[0].values} if found else {}


# -- the configurations ---------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("config", "fields", "node", "over"),
    [
        ("driver_ros2_control.yaml", [*dataclasses.fields(DriverConfig),
                                      *dataclasses.fields(Ros2ControlParams)],
         "freegait_driver", {"hardware": "ros2_control"}),
        ("ros2_control_body.yaml", dataclasses.fields(BodyConfig), "ros2_control_body", {}),
    ],
)  # fmt: skip
def test_their_yaml_has_every_parameter_with_its_default_and_its_doc(config, fields, node, over):
    text = (DRIVER / "config" / config).read_text()
    params = yaml.safe_load(text)[f"/**/{node}"]["ros__parameters"]
    assert set(params) == {f.name for f in fields}
    for f in fields:
        want = over.get(f.name, f.default)
        assert params[f.name] == want and type(params[f.name]) is type(want), f.name
        assert f.metadata["doc"] in text, f.name


def test_the_example_controllers_and_ros2_control_element_name_the_descriptions_joints():
    controllers = yaml.safe_load((DRIVER / "config" / "controllers.yaml").read_text())
    manager = controllers["controller_manager"]["ros__parameters"]
    assert manager["update_rate"] == round(1.0 / Ros2ControlParams().control_period)
    assert manager[FORWARD]["type"].startswith("forward_command")
    assert manager[TRAJECTORY]["type"].startswith("joint_trajectory")
    assert Ros2ControlParams().controller_name == FORWARD
    for name in (FORWARD, TRAJECTORY):
        assert controllers[name]["ros__parameters"]["joints"] == list(JOINT_NAMES)
    broadcaster = controllers["joint_state_broadcaster"]["ros__parameters"]
    assert broadcaster["update_rate"] == manager["update_rate"]  # the driver's control_period
    element = ET.parse(DRIVER / "config" / "hexapod.ros2_control.xml").getroot()
    assert [j.get("name") for j in element.iter("joint")] == list(JOINT_NAMES)
    for joint, standing in zip(element.iter("joint"), STANDING, strict=True):
        assert [c.get("name") for c in joint.iter("command_interface")] == ["position"]
        states = {s.get("name"): s for s in joint.iter("state_interface")}
        assert list(states) == ["position", "velocity", "effort"]
        # initial values: finite joint states from the start, the robot standing
        initial = {k: float(s.find("param[@name='initial_value']").text) for k, s in states.items()}
        assert initial == {"position": pytest.approx(standing, abs=1e-4), "velocity": 0.0,
                           "effort": 0.0}  # fmt: skip
    topics = {p.get("name"): p.text for p in element.find("hardware").iter("param")}
    assert topics == {"joint_commands_topic": "/robot_joint_commands",
                      "joint_states_topic": "/robot_joint_states"}  # fmt: skip


def test_a_trajectory_is_sampled_from_the_state_it_came_at_point_to_point():
    before = (1.0, np.zeros(2))  # installed at t = 1 s, the joints at 0
    points = [(0.1, np.array([1.0, 2.0])), (0.3, np.array([3.0, 2.0]))]
    assert sample(1.0, before, points, 1.0) == pytest.approx([0.0, 0.0])
    assert sample(1.0, before, points, 1.05) == pytest.approx([0.5, 1.0])
    assert sample(1.0, before, points, 1.2) == pytest.approx([2.0, 2.0])
    assert sample(1.0, before, points, 2.0) == pytest.approx([3.0, 2.0])  # the last point held
    assert sample(0.9, before, points, 1.0) == pytest.approx([1.0, 2.0])  # started before it came


# -- the stand-in as upstream ---------------------------------------------------------------------


class Robot(Node):
    """The test's side of ros2_control: joint states and activity in, commands of each kind
    out, the controller manager's services."""

    def __init__(self, states="joint_states", **kwargs) -> None:
        super().__init__("test_robot", **kwargs)
        self.states: list[JointState] = []
        self.activity: list[ControllerManagerActivity] = []
        self.descriptions: list = []
        self.create_subscription(JointState, states, self.states.append, COMMAND_QOS)
        self.create_subscription(ControllerManagerActivity, "controller_manager/activity",
                                 self.activity.append, ACTIVITY_QOS)  # fmt: skip
        self.create_subscription(String, ROBOT_DESCRIPTION, self.descriptions.append, LATCHED_QOS)
        self.forward = self.create_publisher(Float64MultiArray, f"{FORWARD}/commands",
                                             COMMAND_QOS)  # fmt: skip
        self.trajectory = self.create_publisher(JointTrajectory, f"{TRAJECTORY}/joint_trajectory",
                                                COMMAND_QOS)  # fmt: skip
        self.joints = self.create_publisher(JointState, "robot_joint_commands", COMMAND_QOS)
        self.list = self.create_client(ListControllers, "controller_manager/list_controllers")
        self.switch = self.create_client(SwitchController, "controller_manager/switch_controller")

    def position(self) -> np.ndarray:
        return np.asarray(self.states[-1].position)

    def call(self, graph, client, request):
        graph.spin_until(client.service_is_ready, timeout=30)
        future = client.call_async(request)
        graph.spin_until(future.done, timeout=30)
        return future.result()

    def controllers(self, graph) -> dict[str, str]:
        return {c.name: c.state for c in self.call(graph, self.list, ListControllers.Request())
                .controller}  # fmt: skip

    def switch_to(self, graph, on=(), off=(), strictness=SwitchController.Request.STRICT):
        request = SwitchController.Request(activate_controllers=list(on),
                                           deactivate_controllers=list(off),
                                           strictness=strictness)  # fmt: skip
        return self.call(graph, self.switch, request)


@pytest.mark.parametrize("interface", ["ros2_control", "topic_based"])
def test_the_stand_in_serves_the_body_as_ros2_control_does(graph, interface):
    topic_based = interface == "topic_based"
    proc = start("freegait_driver", "ros2_control_body", "--ros-args",
                 *([] if topic_based else QUICK), "-p", f"interface:={interface}",
                 "-p", "efforts:=absent", domain=graph.domain)  # fmt: skip
    try:
        robot = graph.add(Robot, states="robot_joint_states" if topic_based else "joint_states")
        graph.spin_until(lambda: len(robot.states) > 10, timeout=30)
        msg = robot.states[-1]
        assert list(msg.name) == list(JOINT_NAMES) and len(msg.velocity) == 18
        # efforts absent: joint_state_broadcaster fills NaN; the topic interface sends none
        if topic_based:
            assert len(msg.effort) == 0
        else:
            assert len(msg.effort) == 18 and np.all(np.isnan(msg.effort))
        assert np.abs(robot.position() - STANDING).max() < 0.05  # standing on its nominal feet
        stamps = [s.header.stamp.sec + s.header.stamp.nanosec * 1e-9 for s in robot.states[-6:]]
        assert np.allclose(np.diff(stamps), 0.01)  # simulated time, whatever the wall clock does
        target = STANDING.copy()
        target[[0, 3]] += 0.2  # the coxas of legs 1 and 2 turned
        # the joints named in another order than the convention's: the names say which is which
        pub, msg = robot.forward, Float64MultiArray(data=target.tolist())
        if topic_based:
            pub = robot.joints
            msg = JointState(name=list(JOINT_NAMES)[::-1], position=target[::-1].tolist())
        graph.spin_until(lambda: pub.get_subscription_count() > 0, timeout=30)
        pub.publish(msg)
        graph.spin_until(lambda: np.abs(robot.position() - target).max() < 0.03, timeout=30,
                         progress=lambda: len(robot.states))  # fmt: skip
        if topic_based:  # robot_state_publisher publishes the URDF above real ros2_control
            assert not robot.descriptions
        else:
            assert robot.descriptions  # as robot_state_publisher would
            robot.forward.publish(Float64MultiArray(data=[float("nan")] * 18))  # dropped
            count = len(robot.states)
            graph.spin_until(lambda: len(robot.states) > count + 20, timeout=30)
            assert np.abs(robot.position() - target).max() < 0.03
    finally:
        out = stop(proc)
    assert proc.returncode == 0, out
    assert topic_based or "Non-finite value received. Dropping message" in out


def test_the_stand_in_refuses_a_topic_interface_faster_than_the_wall_clock(graph):
    proc = start("freegait_driver", "ros2_control_body", "--ros-args", *QUICK,
                 "-p", "interface:=topic_based", domain=graph.domain)  # fmt: skip
    out = ended(proc, 60)
    assert proc.returncode == 1 and "realtime_factor must be 1" in out, out


def test_the_controller_manager_switches_as_upstream_and_reports_its_activity(graph):
    proc = body(graph.domain)
    try:
        robot = graph.add(Robot)
        assert robot.controllers(graph) == {"joint_state_broadcaster": "active", FORWARD: "active",
                                            TRAJECTORY: "inactive"}  # fmt: skip
        strict, best = SwitchController.Request.STRICT, SwitchController.Request.BEST_EFFORT
        answer = robot.switch_to(graph, on=[FORWARD])
        assert (
            not answer.ok
            and answer.message == f"Controller with name '{FORWARD}' is already active."
        )
        answer = robot.switch_to(graph, on=[FORWARD], strictness=best)
        assert answer.ok and answer.message.startswith("After checking the controllers, no")
        answer = robot.switch_to(graph, on=["nothing"], strictness=strict)
        assert not answer.ok and "no controller with this name exists" in answer.message
        answer = robot.switch_to(graph, on=[TRAJECTORY])  # its joints are the forward one's
        assert not answer.ok and "is currently claimed by another controller" in answer.message
        answer = robot.switch_to(graph, on=[TRAJECTORY], off=[FORWARD])
        assert answer.ok and answer.message == "Successfully switched controllers!"
        assert robot.controllers(graph)[TRAJECTORY] == "active"
        graph.spin_until(lambda: robot.activity and {c.name: c.state.label for c in
                         robot.activity[-1].controllers}[FORWARD] == "inactive")  # fmt: skip
        # an inactive forward controller takes commands and applies none
        graph.spin_until(lambda: robot.forward.get_subscription_count() > 0, timeout=30)
        robot.forward.publish(Float64MultiArray(data=(STANDING + 0.2).tolist()))
        count = len(robot.states)
        graph.spin_until(lambda: len(robot.states) > count + 30, timeout=30)
        assert np.abs(robot.position() - STANDING).max() < 0.05
        # a wrong-length command makes the active controller's update fail: deactivated
        assert robot.switch_to(graph, on=[FORWARD], off=[TRAJECTORY]).ok
        assert robot.controllers(graph)[FORWARD] == "active"
        robot.forward.publish(Float64MultiArray(data=STANDING[:17].tolist()))
        graph.spin_until(lambda: robot.controllers(graph)[FORWARD] == "inactive", timeout=30)
    finally:
        out = stop(proc)
    assert "command size (17) does not match number of interfaces (18)" in out, out
    assert (f"Deactivating controllers : [ {FORWARD} ] as their update resulted in an error!"
            in out), out  # fmt: skip


# -- what the driver refuses ----------------------------------------------------------------------


def fake_manager(graph, active=(FORWARD,), joints=JOINT_NAMES) -> ControllerManager:
    """The stand-in's controller manager alone, in the test's process: its services, activity
    and controllers' parameters, for a robot of the test's own whose joint states the test
    publishes (nobody applies what the controllers write)."""
    host = graph.add(Node, node_name="fake_robot")
    manager = ControllerManager(
        host,
        list(joints),
        0.01,
        1,
        list(active),
        JointStates(0.0, STANDING.copy(), np.zeros(18), np.zeros(18)),
    )
    for node in manager.nodes:
        graph.executor.add_node(node)
        graph.nodes.append(node)
    return manager


def joint_states(graph, names, positions, effort=None) -> None:
    """A robot of the test's: joint states at 100 Hz, stamped."""
    fake = graph.add(Node, node_name="fake_states")
    pub = fake.create_publisher(JointState, "joint_states", COMMAND_QOS)

    def publish():
        msg = JointState(
            name=list(names),
            position=list(positions),
            effort=[] if effort is None else list(effort),
        )
        msg.header.stamp = fake.get_clock().now().to_msg()
        pub.publish(msg)

    fake.create_timer(0.01, publish)


@pytest.mark.parametrize(
    ("states", "manager", "params", "reason"),
    [
        (None, None, [], "no joint states on /joint_states within 3.0 s: none came"),
        (list(JOINT_NAMES)[:-1], None, [],
         "joint states lack the description's joints ['leg6_tibia']"),
        (list(JOINT_NAMES), None, [],
         "no controller manager answers on /controller_manager/list_controllers"),
        (list(JOINT_NAMES), {"active": ()}, [],
         f"{FORWARD} is inactive (waited 6.0 s): activate it"),
        (list(JOINT_NAMES), {}, ["-p", "controller_name:=mine"], "has no controller mine"),
        (list(JOINT_NAMES), {"joints": JOINT_NAMES[:-1]}, [],
         f"{FORWARD} commands the joints ['leg1_coxa'"),
        (list(JOINT_NAMES), {}, ["-p", "contact:=effort"],
         "contact effort: the joint states' efforts are NaN"),
    ],
    ids=["no joint states", "a joint missing", "no controller manager", "inactive",
         "no such controller", "not the 18 joints", "no efforts for contact effort"],
)  # fmt: skip
def test_the_driver_refuses_a_robot_it_cannot_drive_with_the_reason(
    graph, states, manager, params, reason
):
    if states is not None:
        standing = [STANDING[JOINT_NAMES.index(n)] for n in states]
        joint_states(graph, states, standing, [float("nan")] * len(states))
    if manager is not None:
        fake_manager(graph, **manager)
    # where joint states come, time for DDS discovery on a loaded machine (1 to 3 s) to find them
    timeout = "3.0" if states is None else "6.0"
    proc = driver(graph.domain, "-p", f"robot_description:={urdf_path()}",
                  "-p", f"start_timeout:={timeout}", *params)  # fmt: skip
    try:
        graph.spin_until(lambda: proc.poll() is not None, timeout=60)
    finally:
        out = stop(proc)
    assert proc.returncode == 1 and "cannot start" in out and reason in out, out
    assert "Traceback" not in out and "terminate called" not in out


def test_joint_states_whose_positions_stay_nan_are_refused_with_the_reason(graph):
    # a state interface reads NaN until the hardware's first read: waited for, not for ever
    joint_states(graph, JOINT_NAMES, [float("nan")] * 18)
    proc = driver(graph.domain, "-p", f"robot_description:={urdf_path()}",
                  "-p", "start_timeout:=6.0")  # fmt: skip
    try:
        graph.spin_until(lambda: proc.poll() is not None, timeout=60)
    finally:
        out = stop(proc)
    assert proc.returncode == 1, out
    assert ("cannot start: no joint states on /joint_states within 6.0 s: their positions are not "
            "finite: has the hardware read its joints yet?") in out  # fmt: skip


def test_a_controller_that_does_not_follow_stops_the_robot(graph):
    # a robot whose controller is active and takes the commands, and whose joints do not move
    fake_manager(graph)
    joint_states(graph, JOINT_NAMES, STANDING, np.tile([0.0, 0.1, 0.0], 6))  # each foot loaded
    proc = driver(graph.domain, "-p", f"robot_description:={urdf_path()}", *PATIENT)
    try:
        watch = graph.add(Driver)
        graph.spin_until(watch.ready, timeout=60, progress=lambda: proc.poll() or 0)
        for k in range(4):
            watch.cmd.publish(StepCommand(slice=k, up=tripod(k)))
            graph.spin_until(lambda k=k: k + 1 in watch.states or proc.poll() is not None,
                             timeout=60)  # fmt: skip
            if proc.poll() is not None:
                break
    finally:
        out = stop(proc)
    assert proc.returncode == 1, out
    assert "does not follow its commands" in out and "stopped:" in out


# -- the driver on the stand-in -------------------------------------------------------------------


def test_the_driver_reads_the_joint_order_from_the_controller_and_walks(graph):
    reversed_order = ",".join(JOINT_NAMES[::-1])
    robot = body(graph.domain, "-p", f"joints:={reversed_order}")
    proc = driver(graph.domain, *PATIENT)
    try:
        watch = graph.add(Driver)
        walk(graph, watch, proc, 12)
    finally:
        out = stop(proc)
        stop(robot)
    assert "position_controller: a forward controller over leg6_tibia, ..." in out, out
    assert sum(r.advance for r in watch.rewards.values()) > 0.2  # 12 slices: about 0.5 m


@pytest.mark.parametrize("efforts", ["absent", "constant"])
def test_a_robot_whose_efforts_carry_no_information_walks_on_its_joints_positions(graph, efforts):
    robot = body(graph.domain, "-p", f"efforts:={efforts}")
    proc = driver(graph.domain, *PATIENT)
    try:
        watch = graph.add(Driver)
        walk(graph, watch, proc, 12)
        graph.spin_until(lambda: status(watch).get("cancelled_lifts") is not None, timeout=10)
        counters = status(watch)
    finally:
        out = stop(proc)
        stop(robot)
    assert "contact from the joints' positions (the joint states' efforts" in out, out
    assert ("are NaN" if efforts == "absent" else "did not change") in out
    # it walks: before, every landing read as in the air, every lift was cancelled, and the robot
    # stepped in place (0.25 mm a slice)
    assert sum(r.advance for r in watch.rewards.values()) / 12 > 0.03
    assert counters["cancelled_lifts"] == "0"


def test_the_driver_waits_for_the_hardwares_first_read_and_takes_time_from_the_stamps(graph):
    robot = body(graph.domain, "-p", "first_read:=2.0")  # NaN for 2 s of its time: 1 s of wall
    proc = driver(graph.domain, *PATIENT)
    try:
        watch = graph.add(Driver)
        walk(graph, watch, proc, 4)
        graph.spin_until(lambda: "joint_state_period_s" in status(watch), timeout=10)
        period = float(status(watch)["joint_state_period_s"])
    finally:
        out = stop(proc)
        stop(robot)
    assert "cannot start" not in out
    assert period == pytest.approx(0.01, abs=1e-6)  # the stamps', at twice the wall clock's rate
    assert "joint states come every" not in out


def test_a_broadcaster_slower_than_control_period_is_reported(graph):
    robot = body(graph.domain, "-p", "broadcaster_rate:=50.0")
    proc = driver(graph.domain, *PATIENT)
    try:
        watch = graph.add(Driver)
        walk(graph, watch, proc, 2)  # past the first 50 joint states
    finally:
        out = stop(proc)
        stop(robot)
    assert "joint states come every 0.0200 s by their stamps, but control_period is 0.01 s" in out


@pytest.mark.parametrize("how", ["deactivated", "a wrong-length command"])
def test_a_controller_deactivated_while_walking_stops_the_robot_with_the_reason(graph, how):
    robot = body(graph.domain)
    proc = driver(graph.domain, *PATIENT)
    try:
        watch, manager = graph.add(Driver), graph.add(Robot)
        walk(graph, watch, proc, 3)
        if how == "deactivated":
            assert manager.switch_to(graph, off=[FORWARD]).ok
        else:  # another node's command of 17 joints: the controller's update fails
            graph.spin_until(lambda: manager.forward.get_subscription_count() > 0, timeout=30)
            manager.forward.publish(Float64MultiArray(data=STANDING[:17].tolist()))
            # its next update, before the driver's next command takes its place
            graph.spin_until(lambda: manager.controllers(graph)[FORWARD] == "inactive")
        watch.cmd.publish(StepCommand(slice=3, up=tripod(3)))
        graph.spin_until(lambda: proc.poll() is not None, timeout=60)
    finally:
        out, body_out = stop(proc), stop(robot)
    assert proc.returncode == 1, out
    assert (f"stopped: {FORWARD} is inactive (/controller_manager/activity): the controller "
            "manager deactivated it, the robot is stopped") in out, out  # fmt: skip
    if how != "deactivated":
        assert "as their update resulted in an error!" in body_out


def test_gaps_in_the_joint_states_hold_the_robot_and_a_silence_stops_it(graph, tmp_path):
    """The graph of ros2_control walks 300 slices while the robot's process pauses 0.3 s every
    second of wall time (a busy computer; the robot at four times realtime: every 4 s of its
    time): no stop, every gap counted; then a silence past state_timeout stops the robot with its
    message."""
    robot = start("freegait_driver", "ros2_control_body", "--ros-args", "-p",
                  "realtime_factor:=4.0", domain=graph.domain)  # fmt: skip
    layer = tmp_path / "patient.yaml"
    layer.write_text("/**/freegait_driver:\n  ros__parameters:\n    start_timeout: 30.0\n")
    launcher = start_graph(CONFIG / "graph_ros2_control.yaml", CONFIG / "experiment.yaml", layer,
                           domain=graph.domain)  # fmt: skip
    pauses = 0
    try:
        watch = graph.add(Driver)
        graph.spin_until(lambda: len(watch.rewards) >= 1, timeout=60,
                         progress=lambda: len(watch.rewards))  # fmt: skip
        while len(watch.rewards) < 300:
            due = time.monotonic() + 1.0
            graph.spin_until(lambda due=due: len(watch.rewards) >= 300 or time.monotonic() > due,
                             timeout=60, progress=lambda: len(watch.rewards))  # fmt: skip
            if len(watch.rewards) >= 300:
                break
            robot.send_signal(signal.SIGSTOP)
            time.sleep(0.3)  # the robot's process paused: no joint state
            robot.send_signal(signal.SIGCONT)
            pauses += 1
        graph.spin_until(lambda: int(status(watch).get("joint_state_gaps", 0)) >= pauses,
                         timeout=10)  # fmt: skip
        counted = status(watch)
        robot.send_signal(signal.SIGSTOP)  # a silence: past state_timeout (1 s)
        graph.spin_until(lambda: launcher.poll() is not None, timeout=60)
        out = ended(launcher, 60)
    finally:
        robot.send_signal(signal.SIGCONT)
        stop(robot)
        if launcher.poll() is None:
            stop(launcher, 60)
    assert pauses >= 20
    assert float(counted["joint_state_gap_longest_s"]) >= 0.3
    assert float(counted["joint_state_gaps_total_s"]) >= 0.3 * pauses
    assert all(is_stable(r.executed) for r in watch.rewards.values())
    assert "stopped: no fresh joint state for 1.0 s (none came): the robot is stopped" in out, out


@pytest.mark.parametrize(
    ("controller", "trajectory"),
    [(FORWARD, "step"), (TRAJECTORY, "step"), (TRAJECTORY, "motion")],
)
def test_a_stop_holds_every_joint_where_it_is_in_every_controller_mode(graph, controller,
                                                                       trajectory):  # fmt: skip
    """Mid-motion (the coxas turning 0.3 rad in 40 control periods), ``hold``: once the stop
    reaches the robot (one control period after the joint state it answers: the manager reads,
    updates, writes, and the period under way was commanded before), no joint moves further than
    one control period's motion. The robot at realtime: a control period of 10 ms for the answer
    to come in."""
    robot = start("freegait_driver", "ros2_control_body", "--ros-args",
                  "-p", f"active_controllers:=joint_state_broadcaster,{controller}",
                  domain=graph.domain)  # fmt: skip
    try:
        host = graph.add(Node, node_name="freegait_driver")
        params = Ros2ControlParams(controller_name=controller, trajectory=trajectory,
                                   start_timeout=30.0, state_timeout=2.0)  # fmt: skip
        joints = Ros2ControlJoints(host, params)
        try:
            start_ = joints.read().position
            turn = np.zeros(18)
            turn[0::3] = 0.3
            tau = np.arange(1, 41)[:, None] / 40
            targets = start_ + (tau**3 * (10 - 15 * tau + 6 * tau**2)) * turn
            per_period = np.abs(np.diff(targets, axis=0)).max()
            joints.motion(targets)
            for target in targets[:20]:
                joints.command(target)
                joints.step()
            joints.hold()
            joints.step()  # the period under way
            at = joints.read().position
            moved = 0.0
            for _ in range(40):
                joints.step()
                moved = max(moved, np.abs(joints.read().position - at).max())
        finally:
            joints.close()
    finally:
        stop(robot)
    assert np.abs(at - start_).max() > 0.05  # it was under way
    assert moved <= per_period, (moved, per_period)


@pytest.mark.parametrize(
    "graph_file", ["graph_ros2_control.yaml", "graph_learning_ros2_control.yaml"]
)
def test_the_graphs_walk_on_the_stand_in_through_ros2_control(graph, tmp_path, graph_file):
    of = graph_file.replace("_ros2_control", "")
    mine, theirs = (
        [line for line in (CONFIG / name).read_text().splitlines() if line.lstrip()[:1] != "#"]
        for name in (graph_file, of)
    )
    assert sum(a != b for a, b in zip(mine, theirs, strict=True)) == 1  # the robot's line
    layer = tmp_path / "patient.yaml"
    layer.write_text("/**/freegait_driver:\n  ros__parameters:\n    state_timeout: 2.0\n"
                     "    start_timeout: 30.0\n")  # fmt: skip
    robot = body(graph.domain)
    try:
        launcher = start_graph(CONFIG / graph_file, CONFIG / "experiment.yaml", layer,
                               domain=graph.domain)  # fmt: skip
        try:
            watch = graph.add(Driver)
            graph.spin_until(lambda: len(watch.rewards) >= 30, timeout=60,
                             progress=lambda: len(watch.rewards))  # fmt: skip
        finally:
            out = stop(launcher, 60)
    finally:
        stop(robot)
    assert launcher.returncode == 0, out
    assert "hardware ros2_control" in out
    assert "contact from the joints' efforts (they vary: measured)" in out
    assert sum(r.advance for r in watch.rewards.values()) > 0.1  # it walks the body
    assert all(is_stable(r.executed) for r in watch.rewards.values())


def test_calibrate_contact_measures_the_feet_loaded_and_lifted_in_the_servos_unit(graph):
    """In the unit of a servo's current (the stand-in's efforts x 600), the threshold it gives
    is 600 times the one in N m, and between the feet loaded and lifted."""
    found = {}
    for scale in (1.0, 600.0):
        robot = body(graph.domain, "-p", f"effort_scale:={scale}")
        try:
            proc = start("freegait_driver", "calibrate_contact", "--ros-args",
                         "-p", "start_timeout:=30.0", domain=graph.domain)  # fmt: skip
            out = ended(proc, 120)
        finally:
            stop(robot)
        assert proc.returncode == 0, out
        load = re.search(r"contact_load: (\S+) \(halfway between (\S+) on the ground and (\S+) "
                         r"lifted\)", out)  # fmt: skip
        deflection = re.search(r"contact_deflection: (\S+) \(halfway", out)
        assert load and deflection, out
        found[scale] = [float(v) for v in load.groups()], float(deflection[1])
    (threshold, loaded, lifted), deflection = found[1.0]
    assert lifted < 0.5 < loaded  # the driver's default contact_load, in N, between them
    assert found[600.0][0][0] == pytest.approx(600.0 * threshold, rel=0.1)
    assert found[600.0][1] == pytest.approx(deflection, rel=0.2)  # positions: no unit to scale
