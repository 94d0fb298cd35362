"""The driver on ros2_control's topics (``hardware: ros2_control``) and the MuJoCo body behind them
(``ros2_control_body``), as processes over DDS: the stand-in serves the topics of a controller
manager (and of joint_state_topic_hardware_interface), the driver refuses a robot it cannot drive
with the reason, and stops one whose joint states go stale or whose controller does not follow;
their example configurations agree with the description."""

from __future__ import annotations

import dataclasses
import signal
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest
import yaml
from conftest import CONFIG, Driver, ended, start, start_graph
from rclpy.node import Node
from sensor_msgs.msg import JointState
from std_msgs.msg import Float64MultiArray
from trajectory_msgs.msg import JointTrajectory, JointTrajectoryPoint

from freegait_driver.node import DriverConfig
from freegait_driver.ros2_control import COMMAND_QOS, Ros2ControlParams
from freegait_driver.ros2_control_body import BodyConfig, follow
from freegait_msgs.description import JOINT_NAMES, Legs, urdf_path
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
"""A driver that waits longer for joint states than on a robot: a loaded machine's stand-in can
fall behind its rate for a moment (test_stale... measures the staleness it is there to catch)."""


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
    assert manager[Ros2ControlParams().controller_name]["type"].startswith("forward_command")
    for name in ("position_controller", "position_trajectory_controller"):
        assert controllers[name]["ros__parameters"]["joints"] == list(JOINT_NAMES)
    element = ET.parse(DRIVER / "config" / "hexapod.ros2_control.xml").getroot()
    assert [j.get("name") for j in element.iter("joint")] == list(JOINT_NAMES)
    for joint in element.iter("joint"):
        assert [c.get("name") for c in joint.iter("command_interface")] == ["position"]
        assert [s.get("name") for s in joint.iter("state_interface")] == [
            "position", "velocity", "effort"
        ]  # fmt: skip
    topics = {p.get("name"): p.text for p in element.iter("param")}
    assert topics == {"joint_commands_topic": "/robot_joint_commands",
                      "joint_states_topic": "/robot_joint_states"}  # fmt: skip


def test_a_trajectory_is_followed_point_to_point_from_the_target_it_came_with():
    start_ = np.zeros(2)
    points = [(0.1, np.array([1.0, 2.0])), (0.3, np.array([3.0, 2.0]))]
    assert follow(points, start_, 0.0) == pytest.approx([0.0, 0.0])
    assert follow(points, start_, 0.05) == pytest.approx([0.5, 1.0])
    assert follow(points, start_, 0.2) == pytest.approx([2.0, 2.0])
    assert follow(points, start_, 1.0) == pytest.approx([3.0, 2.0])  # the last point held


class Robot(Node):
    """The test's side of ros2_control: joint states in, commands of each kind out."""

    def __init__(self, states="joint_states", **kwargs) -> None:
        super().__init__("test_robot", **kwargs)
        self.states: list[JointState] = []
        self.create_subscription(JointState, states, self.states.append, COMMAND_QOS)
        self.forward = self.create_publisher(Float64MultiArray, "position_controller/commands",
                                             COMMAND_QOS)  # fmt: skip
        self.trajectory = self.create_publisher(JointTrajectory,
                                                "position_controller/joint_trajectory",
                                                COMMAND_QOS)  # fmt: skip
        self.joints = self.create_publisher(JointState, "robot_joint_commands", COMMAND_QOS)

    def position(self) -> np.ndarray:
        return np.asarray(self.states[-1].position)


@pytest.mark.parametrize("interface", ["ros2_control", "topic_based"])
def test_the_stand_in_serves_the_body_behind_the_controllers_topics(graph, interface):
    body = start("freegait_driver", "ros2_control_body", "--ros-args", *QUICK,
                 "-p", f"interface:={interface}", domain=graph.domain)  # fmt: skip
    try:
        topic_based = interface == "topic_based"
        robot = graph.add(Robot, states="robot_joint_states" if topic_based else "joint_states")
        graph.spin_until(lambda: len(robot.states) > 10, timeout=30)
        msg = robot.states[-1]
        assert list(msg.name) == list(JOINT_NAMES) and len(msg.velocity) == len(msg.effort) == 18
        assert np.abs(robot.position() - STANDING).max() < 0.05  # standing on its nominal feet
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
        if not topic_based:  # and a trajectory, from there back to standing in 0.2 s
            point = JointTrajectoryPoint(positions=STANDING.tolist())
            point.time_from_start.nanosec = 200_000_000
            robot.trajectory.publish(JointTrajectory(joint_names=list(JOINT_NAMES),
                                                     points=[point]))  # fmt: skip
            graph.spin_until(lambda: np.abs(robot.position() - STANDING).max() < 0.03,
                             timeout=30, progress=lambda: len(robot.states))  # fmt: skip
        nan = [float("nan")] * 18
        if topic_based:
            pub.publish(JointState(name=list(JOINT_NAMES), position=nan))  # ignored
        else:
            pub.publish(Float64MultiArray(data=nan))
        count = len(robot.states)
        graph.spin_until(lambda: len(robot.states) > count + 20, timeout=30)
        assert np.all(np.isfinite(robot.position()))
    finally:
        body.send_signal(signal.SIGINT)
        out = ended(body, 30)
    assert body.returncode == 0, out
    assert "ignored" in out  # the NaN command said so


def driver(domain: int, *params: str):
    return start("freegait_driver", "driver_node", "--ros-args", "-p", "hardware:=ros2_control",
                 *params, domain=domain)  # fmt: skip


@pytest.mark.parametrize(
    ("states", "params", "reason"),
    [
        (None, [], "no joint states on /joint_states within 3.0 s"),
        (list(JOINT_NAMES), [], "no controller subscribes to /position_controller/commands"),
        (list(JOINT_NAMES)[:-1], [], "joint states lack the description's joints ['leg6_tibia']"),
        (list(JOINT_NAMES), ["-p", "joints:=leg7_coxa"], "['leg7_coxa'] not joints of the"),
    ],
    ids=["no joint states", "no controller", "a joint missing", "an unknown joint"],
)
def test_the_driver_refuses_a_robot_it_cannot_drive_with_the_reason(graph, states, params, reason):
    fake = graph.add(Node, node_name="fake_robot")
    pub = fake.create_publisher(JointState, "joint_states", COMMAND_QOS)
    msg = JointState(name=states or [], position=[0.1] * len(states or []))
    fake.create_timer(0.01, lambda: states and pub.publish(msg))
    # where joint states come, time for DDS discovery on a loaded machine (1 to 3 s) to find them
    timeout = "3.0" if states is None else "6.0"
    proc = driver(graph.domain, "-p", f"robot_description:={urdf_path()}",
                  "-p", f"start_timeout:={timeout}", *params)  # fmt: skip
    graph.spin_until(lambda: proc.poll() is not None, timeout=60)
    out = ended(proc, 10)
    assert proc.returncode == 1 and "cannot start" in out and reason in out, out
    assert "Traceback" not in out and "terminate called" not in out


def test_stale_joint_states_stop_the_robot_with_the_reason(graph):
    body = start("freegait_driver", "ros2_control_body", "--ros-args", domain=graph.domain)
    proc = driver(graph.domain, "-p", "state_timeout:=0.5", "-p", "start_timeout:=30.0")
    try:
        watch = graph.add(Driver)
        graph.spin_until(watch.ready, timeout=60)
        watch.step(graph, 0, [True, False, False, True, True, False])
        body.send_signal(signal.SIGSTOP)  # the robot's joint states stop coming
        watch.cmd.publish(StepCommand(slice=1, up=[False, True, True, False, False, True]))
        graph.spin_until(lambda: proc.poll() is not None, timeout=60)
        out = ended(proc, 10)
    finally:
        body.send_signal(signal.SIGCONT)
        body.send_signal(signal.SIGINT)
        ended(body, 30)
    assert proc.returncode == 1, out
    assert "stopped: no joint state for 0.5 s: stale, the robot is stopped" in out
    # the reason alone: not the executor's report of the callback's exception, with its stack
    assert "Error occurred" not in out and "Exception in" not in out, out
    assert 1 not in watch.rewards  # the slice it was in never ended on stale data


def test_a_controller_that_does_not_follow_stops_the_robot(graph):
    # a robot whose controller takes the commands (it subscribes) and does nothing with them:
    # its joints stay where they stand
    fake = graph.add(Node, node_name="fake_robot")
    pub = fake.create_publisher(JointState, "joint_states", COMMAND_QOS)
    fake.create_subscription(Float64MultiArray, "position_controller/commands", lambda m: None,
                             COMMAND_QOS)  # fmt: skip
    effort = np.tile([0.0, 0.1, 0.0], 6)  # each foot loaded: landings find the ground
    msg = JointState(name=list(JOINT_NAMES), position=STANDING.tolist(), effort=effort.tolist())
    fake.create_timer(0.01, lambda: pub.publish(msg))
    proc = driver(graph.domain, "-p", f"robot_description:={urdf_path()}", *PATIENT)
    watch = graph.add(Driver)
    graph.spin_until(watch.ready, timeout=60, progress=lambda: proc.poll() or 0)
    for k in range(4):
        up = [leg in TRIPODS[k % 2] for leg in range(1, 7)]
        watch.cmd.publish(StepCommand(slice=k, up=up))
        graph.spin_until(lambda k=k: k + 1 in watch.states or proc.poll() is not None,
                         timeout=60)  # fmt: skip
        if proc.poll() is not None:
            break
    out = ended(proc, 30)
    assert proc.returncode == 1, out
    assert "does not follow its commands" in out and "stopped:" in out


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
    body = start("freegait_driver", "ros2_control_body", "--ros-args", *QUICK, domain=graph.domain)
    try:
        launcher = start_graph(CONFIG / graph_file, CONFIG / "experiment.yaml", layer,
                               domain=graph.domain)  # fmt: skip
        try:
            watch = graph.add(Driver)
            graph.spin_until(lambda: len(watch.rewards) >= 30, timeout=60,
                             progress=lambda: len(watch.rewards))  # fmt: skip
        finally:
            launcher.send_signal(signal.SIGINT)
            out = ended(launcher, 60)
    finally:
        body.send_signal(signal.SIGINT)
        ended(body, 30)
    assert launcher.returncode == 0, out
    assert "hardware ros2_control" in out
    assert sum(r.advance for r in watch.rewards.values()) > 0.1  # it walks the body
    assert all(is_stable(r.executed) for r in watch.rewards.values())
