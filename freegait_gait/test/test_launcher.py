"""launch_graph builds the same command lines `ros2 run` would, from config/graph.yaml."""

import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from ament_index_python.packages import get_package_prefix, get_package_share_directory

from freegait_gait.launcher import nodes, specs


def test_commands_of_the_installed_graph(tmp_path):
    share = Path(get_package_share_directory("freegait_gait"))
    extra = str(tmp_path / "extra.yaml")
    graph = nodes(share / "config" / "graph.yaml", [extra])
    sim_prefix, gait_prefix = (
        get_package_prefix("freegait_sim"),
        get_package_prefix("freegait_gait"),
    )
    sim_share = get_package_share_directory("freegait_sim")
    assert [n.cmd for n in graph] == [
        [f"{sim_prefix}/lib/freegait_sim/sim_node", "--ros-args",
         "--params-file", f"{sim_share}/config/sim.yaml", "--params-file", extra],
        [f"{gait_prefix}/lib/freegait_gait/gait_node", "--ros-args",
         "--params-file", f"{share}/config/gait.yaml", "--params-file", extra],
    ]  # fmt: skip
    assert all(Path(n.cmd[0]).is_file() and Path(n.cmd[3]).is_file() for n in graph)
    # the robot is required, the gait node respawns
    assert [(n.required, n.respawn, n.respawn_delay) for n in graph] == [
        (True, False, 0.0), (False, True, 1.0),
    ]  # fmt: skip
    learning = nodes(share / "config" / "graph_learning.yaml", [])
    assert [n.respawn for n in learning] == [False, True, True]


# A stand-in node for the launcher's process handling: it says it is up, then exits with CODE on
# SIGINT.
CHILD = (
    "import os, signal, sys, time; signal.signal(signal.SIGINT, lambda *a: sys.exit({code})); "
    "os.write(1, b'up\\n'); time.sleep(30)"
)
LAUNCHER = (
    "import sys; from freegait_gait import launcher; "
    "launcher.nodes = lambda *args: [launcher.GraphNode(**n) for n in {nodes}]; "
    "sys.exit(launcher.main(['--grace', '5']))"
)


def launcher_of(child: str, *others: str, **supervision) -> subprocess.Popen:
    """launch_graph supervising stand-in nodes: ``child`` (with ``supervision``), then
    ``others``."""
    graph = [{"cmd": [sys.executable, "-c", child], **supervision}]
    graph += [{"cmd": [sys.executable, "-c", other]} for other in others]
    return subprocess.Popen(
        [sys.executable, "-c", LAUNCHER.format(nodes=graph)], stdout=subprocess.PIPE, text=True
    )


@pytest.mark.parametrize("code", [0, 3])
def test_a_stopped_launcher_returns_the_exit_code_of_a_node_that_failed_to_stop(code):
    proc = launcher_of(CHILD.format(code=code))
    try:
        assert proc.stdout.readline().strip() == "up"
        proc.send_signal(signal.SIGINT)
        assert proc.wait(timeout=20) == code
    finally:
        proc.kill()


# A stand-in node that says it is up and exits with code 5 at once.
QUITTER = "import os; os.write(1, b'up\\n'); raise SystemExit(5)"


def test_a_respawning_node_is_started_again_after_its_delay():
    proc = launcher_of(QUITTER, respawn=True, respawn_delay=0.2)
    try:
        starts = [time.monotonic()]
        for _ in range(3):  # it comes back, again and again, each time after the delay
            assert proc.stdout.readline().strip() == "up"
            starts.append(time.monotonic())
        assert np.diff(starts[1:]).min() >= 0.2
        proc.send_signal(signal.SIGINT)
        assert proc.wait(timeout=20) == 5  # the node's last exit was a failure
    finally:
        proc.kill()


def test_a_required_node_that_exits_ends_the_graph_with_its_code():
    proc = launcher_of(QUITTER, CHILD.format(code=0), required=True)
    try:
        assert {proc.stdout.readline().strip() for _ in range(2)} == {"up"}
        assert proc.wait(timeout=20) == 5
    finally:
        proc.kill()


def test_a_node_that_exits_leaves_the_others_running():
    proc = launcher_of(QUITTER, CHILD.format(code=0))
    try:
        assert {proc.stdout.readline().strip() for _ in range(2)} == {"up"}
        with pytest.raises(subprocess.TimeoutExpired):
            proc.wait(timeout=1.0)  # the other node goes on, and so does the graph
        proc.send_signal(signal.SIGINT)
        assert proc.wait(timeout=20) == 5  # the node that failed, once the graph stopped
    finally:
        proc.kill()


def test_a_fleet_graph_starts_each_robot_in_its_namespace():
    share = Path(get_package_share_directory("freegait_gait"))
    graph = nodes(share / "config" / "graph_fleet.yaml", [], robots=3)
    names = [Path(n.cmd[0]).name for n in graph]
    assert names == ["sim_node"] * 3 + ["gait_node"] * 3 + ["learner_node"]
    for i, node in enumerate(graph[:6]):
        robot = i % 3 + 1
        assert node.cmd[-4:] == ["-r", f"__ns:=/robot{robot}", "-p", f"seed:={robot}"]
    gait = " ".join(graph[3].cmd)
    assert "-r freegait/rules:=/freegait/rules" in gait  # one rule set for the fleet
    assert graph[6].cmd[-2:] == ["-p", "robots:=robot1,robot2,robot3"]
    assert [n.required for n in graph] == [True] * 3 + [False] * 4
    assert len(nodes(share / "config" / "graph_fleet.yaml", [])) == 5  # the file's 2 robots


def test_the_launch_files_nodes_of_a_fleet_of_four():
    # launch/freegait.launch.py makes a launch_ros Node of each spec (ros2 launch is not on this
    # machine): four robots and their gaits, each in its namespace with its seed, one learner told
    # their namespaces, supervised as graph_fleet.yaml says
    share = Path(get_package_share_directory("freegait_gait"))
    got = specs(share / "config" / "graph_fleet.yaml", ["extra.yaml"], robots=4)
    assert [(s.executable, s.namespace) for s in got] == (
        [("sim_node", f"/robot{i}") for i in range(1, 5)]
        + [("gait_node", f"/robot{i}") for i in range(1, 5)]
        + [("learner_node", "")]
    )
    sim_yaml = f"{get_package_share_directory('freegait_sim')}/config/sim.yaml"
    assert got[2].parameters == [sim_yaml, "extra.yaml", {"seed": 3}]
    assert got[8].parameters[1:] == ["extra.yaml", {"robots": "robot1,robot2,robot3,robot4"}]
    assert got[8].parameters[0].endswith("freegait_learner/config/learner.yaml")
    rules = [("freegait/rules", "/freegait/rules"),
             ("freegait/rules/snapshot", "/freegait/rules/snapshot")]  # fmt: skip
    assert all(s.remappings == rules for s in got[4:8]) and got[0].remappings == []
    assert [(s.required, s.respawn, s.respawn_delay) for s in got] == (
        [(True, False, 0.0)] * 4 + [(False, True, 1.0)] * 5
    )
    # launch_graph starts the same nodes as command lines
    assert [n.cmd for n in nodes(share / "config" / "graph_fleet.yaml", ["extra.yaml"], 4)] == [
        s.command() for s in got
    ]
