"""The conformance suite (freegait_sim.conformance) over DDS: the sim node and the driver node pass
it, a driver that executes unstable commands fails it, a restarted robot starts a new run.

Also the pytest entry point for any robot already running: ``FREEGAIT_CONFORMANCE_NAMESPACE=/robot1
python -m pytest tests/test_conformance.py -k running_robot`` (with its ROS_DOMAIN_ID)."""

from __future__ import annotations

import os
import signal
import threading
import time
from dataclasses import replace

import numpy as np
import pytest
import rclpy
from conftest import Graph, start
from rclpy.executors import SingleThreadedExecutor

from freegait_msgs.contract import LATCHED_QOS, LEG_STATES
from freegait_msgs.msg import LegStates
from freegait_msgs.robot import is_stable
from freegait_sim import conformance
from freegait_sim.hexapod import Hexapod
from freegait_sim.node import RobotConfig, RobotNode, read_description


def failed(results) -> list[str]:
    return [r.check for r in results if not r.passed]


@pytest.mark.parametrize(
    ("package", "executable", "params"),
    [
        ("freegait_sim", "sim_node", []),
        ("freegait_driver", "driver_node", []),
        ("freegait_driver", "driver_node", ["-p", "hardware:=mujoco"]),  # the physical body
    ],
    ids=["sim", "driver", "driver-mujoco"],
)
def test_the_robot_nodes_pass_the_suite(domain_id, package, executable, params):
    robot = start(
        package, executable, "--ros-args", "-r", "__ns:=/robot1", *params, domain=domain_id
    )
    try:
        results = conformance.run_suite("/robot1", domain_id, timeout=20.0)
    finally:
        robot.send_signal(signal.SIGINT)
        out, _ = robot.communicate(timeout=30)
    assert len(results) == 20 and failed(results) == [], conformance.table(results)
    assert robot.returncode == 0, out


@pytest.mark.parametrize(
    ("robot", "controller"),
    [([], []),
     (["-p", "active_controllers:=joint_state_broadcaster,position_trajectory_controller",
       "-p", "efforts:=absent"],
      ["-p", "controller_name:=position_trajectory_controller", "-p", "trajectory:=motion"])],
    ids=["forward_command_controller", "joint_trajectory_controller, no efforts"],
)  # fmt: skip
def test_the_driver_on_ros2_control_passes_the_suite_against_the_stand_in(domain_id, robot,
                                                                          controller):  # fmt: skip
    # the MuJoCo body behind ros2_control (four times as fast as realtime; its controller
    # manager, with one position controller active), the driver driving it: its description
    # from robot_description, its legs from joint_states, its commands to that controller
    ns = ["-r", "__ns:=/robot1"]
    body = start("freegait_driver", "ros2_control_body", "--ros-args", *ns,
                 "-p", "realtime_factor:=4.0", *robot, domain=domain_id)  # fmt: skip
    try:
        driver = start("freegait_driver", "driver_node", "--ros-args", *ns,
                       "-p", "hardware:=ros2_control", *controller, domain=domain_id)  # fmt: skip
        try:
            results = conformance.run_suite("/robot1", domain_id, timeout=30.0)
        finally:
            driver.send_signal(signal.SIGINT)
            out, _ = driver.communicate(timeout=30)
    finally:
        body.send_signal(signal.SIGINT)
        body_out, _ = body.communicate(timeout=30)
    assert len(results) == 20 and failed(results) == [], conformance.table(results) + out
    assert driver.returncode == 0 and body.returncode == 0, out + body_out
    assert "hardware ros2_control" in out


def test_the_suite_checks_realtime_mode(domain_id):
    robot = start(
        "freegait_sim", "sim_node", "--ros-args", "-p", "mode:=realtime",
        "-p", "slice_period:=0.05", domain=domain_id,
    )  # fmt: skip
    try:
        results = conformance.run_suite("/", domain_id, timeout=20.0)
    finally:
        robot.send_signal(signal.SIGINT)
        robot.communicate(timeout=30)
    assert failed(results) == [], conformance.table(results)
    assert any("realtime" in r.check for r in results)


class Reckless:
    """A robot core with the interlock left out: it 'executes' whatever it is sent (it reports
    an unstable command as executed, and those legs in the air)."""

    def __init__(self) -> None:
        self.hexapod = Hexapod()
        self.hexapod.reset(seed=0)

    def step(self, up):
        if is_stable(up):
            return self.hexapod.step(up)
        state, reward, terminated, truncated, info = self.hexapod.hold("")
        info |= {"held": False, "rejected": None, "executed": list(up)}
        return replace(state, lifted=np.asarray(up, bool)), reward, terminated, truncated, info

    def __getattr__(self, name):
        return getattr(self.hexapod, name)


class RecklessNode(RobotNode):
    def __init__(self, **kwargs) -> None:
        super().__init__("reckless_driver", **kwargs)
        robot, (description, legs) = Reckless(), read_description("")

        def joints():
            state = robot.observe()
            return legs.kinematic(state.feet, state.lifted)

        self.start(robot, RobotConfig(), description, joints)


def test_a_driver_that_executes_unstable_commands_fails_the_suite(domain_id):
    graph = Graph(domain_id)
    graph.add(RecklessNode)
    stop = threading.Event()

    def spin():
        while not stop.is_set():
            graph.executor.spin_once(timeout_sec=0.02)

    spinner = threading.Thread(target=spin)
    spinner.start()
    try:
        results = conformance.run_suite("/", domain_id, timeout=10.0)
    finally:
        stop.set()
        spinner.join()
        graph.close()
    assert set(failed(results)) == {
        "every state obeys the stability rule",
        "an unstable command is refused, counted, and the robot holds",
    }, conformance.table(results)


def test_a_restarted_robot_starts_a_new_run(domain_id):
    context = rclpy.context.Context()
    rclpy.init(context=context, domain_id=domain_id)
    executor = SingleThreadedExecutor(context=context)
    node = rclpy.create_node("restart_watch", context=context)
    executor.add_node(node)
    seen: list[LegStates] = []
    node.create_subscription(LegStates, LEG_STATES, seen.append, LATCHED_QOS)
    try:
        for _ in range(2):
            robot = start("freegait_driver", "driver_node", domain=domain_id)
            try:
                first, deadline = len(seen), time.monotonic() + 30
                while len(seen) == first:
                    assert time.monotonic() < deadline and robot.poll() is None
                    executor.spin_once(timeout_sec=0.1)
            finally:
                robot.send_signal(signal.SIGINT)
                robot.communicate(timeout=30)
            assert conformance.restart_starts_at_zero(seen[first:])
    finally:
        executor.shutdown()
        node.destroy_node()
        rclpy.try_shutdown(context=context)


@pytest.mark.skipif(
    "FREEGAIT_CONFORMANCE_NAMESPACE" not in os.environ,
    reason="set FREEGAIT_CONFORMANCE_NAMESPACE (and ROS_DOMAIN_ID) to check a running robot",
)
def test_a_running_robot():
    results = conformance.run_suite(os.environ["FREEGAIT_CONFORMANCE_NAMESPACE"])
    assert failed(results) == [], conformance.table(results)
