"""The hardware driver in place of the sim: the hand-coded and the learning graph, from their own
graph files with the robot's one line changed, run with freegait_driver (over its sim-backed
hardware, and on the MuJoCo body) as processes over DDS; a fall of the body turns the driver's
status WARN."""

from __future__ import annotations

import math
import signal

import numpy as np
import pytest
from conftest import CONFIG, Driver, empty_rule_updates, start_graph
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.qos import QoSProfile
from sensor_msgs.msg import JointState
from std_msgs.msg import String

from freegait_driver.node import DriverNode
from freegait_msgs.contract import (
    DIAGNOSTICS,
    JOINT_STATES,
    LATCHED_QOS,
    ROBOT_DESCRIPTION,
    ROBOT_STATUS,
    RULES,
    RULES_QOS,
    STREAM_QOS,
)
from freegait_msgs.description import JOINT_NAMES, Legs, urdf_path
from freegait_msgs.msg import RuleSet
from freegait_msgs.robot import TRIPODS, is_stable
from freegait_sim.node import SimNode

SIM = (
    "  - {package: freegait_sim, executable: sim_node, parameters: config/sim.yaml, required: true}"
)
DRIVER = (
    "  - {package: freegait_driver, executable: driver_node, parameters: config/driver.yaml, "
    "required: true}"
)


@pytest.mark.parametrize("graph_file", ["graph.yaml", "graph_learning.yaml"])
def test_the_driver_runs_the_graph_in_place_of_the_sim(graph, tmp_path, graph_file):
    learning = graph_file == "graph_learning.yaml"
    lines = (CONFIG / graph_file).read_text().splitlines()
    changed = [DRIVER if line == SIM else line for line in lines]
    assert sum(a != b for a, b in zip(lines, changed, strict=True)) == 1  # one line changed
    path = tmp_path / graph_file
    path.write_text("\n".join(changed) + "\n")
    launcher = start_graph(path, CONFIG / "experiment.yaml", domain=graph.domain)
    learned: list[int] = []  # the empty rule's updates (one per slice learned), each increment
    try:
        watch = graph.add(Driver)
        listener = graph.add(Node, node_name="rules_listener")
        listener.create_subscription(
            RuleSet,
            RULES,
            lambda m: learned.extend(empty_rule_updates(m)),
            RULES_QOS,
        )
        # (this listener may discover the learner late: it gets the last 100 increments then)
        graph.spin_until(
            lambda: len(watch.rewards) >= 400 and (max(learned, default=0) >= 300 or not learning),
            timeout=90,
        )
        names = watch.get_node_names()
    finally:
        launcher.send_signal(signal.SIGINT)
        out, _ = launcher.communicate(timeout=60)
    assert launcher.returncode == 0, out
    assert "freegait_driver" in names and "freegait_sim" not in names
    late = [watch.rewards[k] for k in sorted(watch.rewards)[-200:]]
    assert sum(r.advance for r in late) > 0.5  # it walks: 2.5 mm/slice or more
    assert all(is_stable(s.lifted) for s in watch.states.values())
    assert all(is_stable(r.executed) for r in watch.rewards.values())
    assert bool(learned) == learning  # the learner learned the driver's slices


@pytest.mark.parametrize(
    ("graph_file", "of"),
    [("graph_mujoco.yaml", "graph.yaml"), ("graph_learning_mujoco.yaml", "graph_learning.yaml")],
)
def test_the_graphs_run_on_the_mujoco_body(graph, graph_file, of):
    learning = "learning" in graph_file
    mine, theirs = (
        [line for line in (CONFIG / name).read_text().splitlines() if line.lstrip()[:1] != "#"]
        for name in (graph_file, of)
    )
    mujoco = DRIVER.replace("driver.yaml", "driver_mujoco.yaml")
    # the robot's line swapped, the rest as it was (comments aside)
    assert [mujoco if line == SIM else line for line in theirs] == mine
    launcher = start_graph(CONFIG / graph_file, CONFIG / "experiment.yaml", domain=graph.domain)
    learned: list[int] = []
    try:
        watch = graph.add(Driver)
        listener = graph.add(Node, node_name="rules_listener")
        listener.create_subscription(
            RuleSet, RULES, lambda m: learned.extend(empty_rule_updates(m)), RULES_QOS
        )
        # learning from scratch on the body, the gait walks little in its first 100 slices
        slices = 200 if learning else 60
        graph.spin_until(
            lambda: (
                len(watch.rewards) >= slices and (max(learned, default=0) >= 40 or not learning)
            ),
            timeout=60,
            progress=lambda: len(watch.rewards) + len(learned),
        )
    finally:
        launcher.send_signal(signal.SIGINT)
        out, _ = launcher.communicate(timeout=60)
    assert launcher.returncode == 0, out
    # it walks the body: 2.5 mm/slice or more over every slice it saw (at least 60, or 200 while
    # learning, whose advance over 40 slices moves between 1.7 and 19 mm/slice: which 40 came
    # last depended on when the graph stopped, and some fell below)
    advance = [r.advance for r in watch.rewards.values()]
    assert sum(advance) > 0.0025 * len(advance)
    assert all(is_stable(r.executed) for r in watch.rewards.values())
    assert bool(learned) == learning


def test_a_fall_of_the_mujoco_body_turns_the_drivers_status_warn(graph):
    driver = graph.add(DriverNode, parameter_overrides=[Parameter("hardware", value="mujoco")])
    statuses: list[DiagnosticStatus] = []
    listener = graph.add(Node, node_name="diagnostics_listener")
    listener.create_subscription(
        DiagnosticArray, DIAGNOSTICS, lambda m: statuses.extend(m.status), STREAM_QOS
    )

    def robot_status() -> DiagnosticStatus | None:
        mine = [s for s in statuses if s.name.endswith(ROBOT_STATUS)]
        return mine[-1] if mine else None

    graph.spin_until(lambda: robot_status() is not None)
    assert robot_status().level == DiagnosticStatus.OK
    assert {kv.key: kv.value for kv in robot_status().values}["falls"] == "0"
    # the body knocked over, 60 deg about its x axis (its control loop goes on)
    hardware = driver.robot.hardware
    data, roll = hardware.body.data, math.radians(60)
    data.qpos[2] += 0.04
    data.qpos[3:7] = (math.cos(roll / 2), math.sin(roll / 2), 0.0, 0.0)
    hardware._move(0.5, hardware.targets)
    graph.spin_until(lambda: robot_status().level == DiagnosticStatus.WARN)
    assert "1 falls" in robot_status().message
    assert {kv.key: kv.value for kv in robot_status().values}["falls"] == "1"


@pytest.mark.parametrize(
    ("node", "params"),
    [(SimNode, []), (DriverNode, []), (DriverNode, [Parameter("hardware", value="mujoco")])],
    ids=["sim", "driver", "driver-mujoco"],
)
def test_the_robot_publishes_its_description_and_joint_states(graph, node, params):
    graph.add(node, parameter_overrides=params)
    watch = graph.add(Driver)
    descriptions: list[String] = []
    joints: list[JointState] = []
    watch.create_subscription(String, ROBOT_DESCRIPTION, descriptions.append, LATCHED_QOS)
    # published in the driver's slice, in this process's executor: kept until it is taken
    keep = QoSProfile(depth=1000, reliability=STREAM_QOS.reliability)
    watch.create_subscription(JointState, JOINT_STATES, joints.append, keep)
    graph.spin_until(lambda: watch.ready() and descriptions)
    assert descriptions[0].data == urdf_path().read_text()
    legs = Legs(descriptions[0].data)
    state = watch.states[0]
    for k in range(4):  # the tripod, its joints published as it walks
        state = watch.step(graph, k, [leg in TRIPODS[k % 2] for leg in range(1, 7)])
    graph.spin_until(lambda: joints and joints[-1].header.stamp == state.header.stamp, timeout=30)
    last = joints[-1]  # published with the leg states that open slice 4
    assert list(last.name) == list(JOINT_NAMES)
    # its forward kinematics puts the feet where the leg states say they are
    feet = legs.forward(np.array(last.position))
    assert np.abs(feet[:, :2] - np.column_stack([state.foot_x, state.foot_y])).max() < 1e-9
    measured = params != []  # the MuJoCo body's are measured: velocities and efforts too
    assert len(last.velocity) == len(last.effort) == (18 if measured else 0)
    if measured:
        assert len(joints) > 100  # every control step of the slices, not once a slice
    else:  # the kinematic robot's: the inverse kinematics of its feet, on the floor or lifted
        lifted = np.array(state.lifted)
        assert np.allclose(feet, legs.stance(feet[:, :2], lifted), atol=1e-9)
