"""Shared fixtures of the graph tests: a fresh rclpy Context per test on its own DDS domain, one
executor, and a spin-until loop with a deadline (never an unbounded spin or a bare sleep)."""

from __future__ import annotations

import itertools
import os
import signal
import subprocess
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pytest
import rclpy
import yaml
from ament_index_python.packages import get_package_share_directory
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from geometry_msgs.msg import Twist
from nav_msgs.msg import OccupancyGrid, Odometry
from rclpy.context import Context
from rclpy.executors import SingleThreadedExecutor
from rclpy.node import Node
from rclpy.qos import QoSProfile

from freegait_learner import rulefile
from freegait_msgs.contract import (
    CMD_VEL,
    COMMAND_QOS,
    DIAGNOSTICS,
    GAIT_STATE,
    HISTORY_QOS,
    LATCHED_QOS,
    LEG_STATES,
    ODOM,
    REWARD,
    STEP_COMMAND,
    STREAM_QOS,
    TERRAIN,
)
from freegait_msgs.msg import Experience, GaitState, LegStates, Reward, RuleSet, StepCommand
from freegait_msgs.node_main import teardown_turn
from freegait_sim.node import DIAGNOSTIC_NAME as SIM_DIAGNOSTICS

TOP = Path(__file__).resolve().parent.parent
CONFIG = Path(get_package_share_directory("freegait_gait")) / "config"
"""freegait_gait's installed config: the graph files and parameter layers."""
_domains = itertools.count(100 + os.getpid() % 50 * 2)


@pytest.fixture(autouse=True)
def ros_home(tmp_path, monkeypatch) -> Path:
    """A ROS home directory of this test alone: the learners it starts, in its process or as
    processes, keep their rules there (by default under ~/.ros), so that no test resumes from
    another's."""
    home = tmp_path / "ros_home"
    monkeypatch.setenv("ROS_HOME", str(home))
    return home


@pytest.fixture
def domain_id() -> int:
    """A DDS domain of this test alone (tests may run in parallel processes)."""
    return next(_domains) % 230


class Graph:
    """Nodes of one test in one executor, on one context."""

    def __init__(self, domain: int) -> None:
        self.domain = domain
        self.context = Context()
        rclpy.init(context=self.context, domain_id=domain)
        self.executor = SingleThreadedExecutor(context=self.context)
        self.nodes = []

    def add(self, node_class, **kwargs):
        node = node_class(context=self.context, **kwargs)
        self.nodes.append(node)
        self.executor.add_node(node)
        return node

    def remove(self, node) -> None:
        """Stop one node of the graph (as if its process ended)."""
        self.nodes.remove(node)
        self.executor.remove_node(node)
        node.destroy_node()

    def spin_until(
        self,
        predicate: Callable[[], bool],
        timeout: float = 10.0,
        progress: Callable[[], int] | None = None,
    ) -> None:
        """Spin until ``predicate()`` holds; fail the test after ``timeout`` seconds. With
        ``progress`` (a count that grows as the graph works, e.g. the slices rewarded), after
        ``timeout`` seconds in which it did not grow: a graph that stalls fails, one on a slow
        machine takes the time it needs."""
        deadline = time.monotonic() + timeout
        count = progress() if progress else 0
        while not predicate():
            if progress and (now := progress()) != count:
                count, deadline = now, time.monotonic() + timeout
            if time.monotonic() > deadline:
                stalled = f" without progress (at {count})" if progress else ""
                raise AssertionError(f"condition not reached within {timeout} s{stalled}")
            self.executor.spin_once(timeout_sec=0.05)

    def close(self) -> None:
        """Its nodes destroyed and its context shut down, in turn with the started processes'
        teardowns (``node_main.teardown_turn``)."""
        with teardown_turn():
            for node in self.nodes:
                self.executor.remove_node(node)
                node.destroy_node()
            self.executor.shutdown()
            rclpy.try_shutdown(context=self.context)


@pytest.fixture
def graph(domain_id):
    g = Graph(domain_id)
    yield g
    g.close()


def start(package: str, executable: str, *args: str, domain: int) -> subprocess.Popen:
    """Start an installed executable, as `ros2 run` would (through ros2_ws/run)."""
    # faulthandler: a process that hangs prints its threads' Python stacks on SIGABRT (ended)
    env = os.environ | {
        "ROS_DOMAIN_ID": str(domain),
        "PYTHONUNBUFFERED": "1",
        "PYTHONFAULTHANDLER": "1",
    }
    return subprocess.Popen(
        [str(TOP / "ros2_ws" / "run"), package, executable, *args],
        env=env,
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
        # A shell that is not interactive starts background jobs with SIGINT ignored, and the
        # child would inherit that: give it the default so rclpy installs its own handler.
        preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL),
    )


def empty_rule_updates(msg: RuleSet) -> list[int]:
    """The updates of the empty rule (id 0) in a rule message that carries it: one per slice
    learned."""
    return [u for i, u in zip(msg.ids, msg.updates, strict=True) if i == 0]


ARRAYS = ("ids", "view_mask", "view_values", "command_mask", "command_values", "q", "e",
          "confidence_index", "updates")  # fmt: skip
"""A RuleSet message's rule arrays."""


def stamp_of(msg: RuleSet) -> float:
    """A message's stamp [s]."""
    return msg.header.stamp.sec + msg.header.stamp.nanosec * 1e-9


def origin_of(msg: RuleSet) -> dict:
    """Where a snapshot's rules started from (its origin: the file, its rules and slices learned
    then), the learner's parameters left out."""
    return {k: v for k, v in yaml.safe_load(msg.origin).items() if k != "learner"}


def same_rules(msg: RuleSet, saved: rulefile.RuleFile) -> bool:
    """A snapshot holds exactly the rules of a rule file."""
    r = saved.rules
    ours = {"ids": r.ids, "view_mask": r.view_mask, "view_values": r.view_values,
            "command_mask": r.command_mask, "command_values": r.command_values, "q": r.q,
            "e": r.e, "confidence_index": r.i, "updates": r.updates}  # fmt: skip
    return all(np.array_equal(np.asarray(getattr(msg, a)), ours[a]) for a in ARRAYS)


def experience(k: int, held: bool = False, margins=(0.01,) * 6) -> Experience:
    """A robot's slice k from states with these rear margins: held (nothing executed), or
    stepping legs 1, 4 and 5 for 20 mm."""
    executed = [False] * 6 if held else [True, False, False, True, True, False]
    reward = Reward(slice=k, advance=0.0 if held else 0.02, held=held, executed=executed)
    return Experience(slice=k, state=LegStates(slice=k, rear_margin=list(margins)), reward=reward,
                      next_state=LegStates(slice=k + 1, rear_margin=list(margins)))  # fmt: skip


def ended(proc: subprocess.Popen, timeout: float) -> str:
    """Wait for a ``start``-ed process to end; its output. One still running after ``timeout``
    is aborted (its Python stacks, from faulthandler, end the output) and fails the test."""
    try:
        return proc.communicate(timeout=timeout)[0]
    except subprocess.TimeoutExpired:
        proc.send_signal(signal.SIGABRT)
        out = proc.communicate(timeout=30)[0]
        raise AssertionError(f"{proc.args} still ran {timeout} s on; aborted:\n{out}") from None


def start_graph(graph_file: Path, *params: Path, domain: int, extra=()) -> subprocess.Popen:
    """A graph file's nodes as processes, through launch_graph, with the parameter files
    ``params`` layered on top (``extra``: more launch_graph arguments)."""
    args = ["--graph", str(graph_file), *extra]
    for path in params:
        args += ["--params", str(path)]
    return start("freegait_gait", "launch_graph", *args, domain=domain)


def processes_with(*parts: str, exclude: int | None = None) -> list[int]:
    """Pids of the processes whose command line holds every one of ``parts`` (but ``exclude``,
    e.g. a launcher whose own command line holds them too)."""
    out = subprocess.run(["pgrep", "-f", "--", parts[0]], capture_output=True, text=True)
    pids = []
    for pid in map(int, out.stdout.split()):
        try:
            cmdline = Path(f"/proc/{pid}/cmdline").read_bytes().replace(b"\0", b" ").decode()
        except OSError:
            continue  # ended meanwhile
        if pid != exclude and all(p in cmdline for p in parts):
            pids.append(pid)
    return pids


WATCH_QOS = QoSProfile(
    depth=1000, reliability=HISTORY_QOS.reliability, durability=HISTORY_QOS.durability
)
"""The test node's rewards: every one, even when the test process runs behind a fast graph (the
STREAM_QOS keeps 10: a loaded test process lost some)."""


class Driver(Node):
    """A test node speaking the graph's contract: records everything, sends what a test says."""

    def __init__(self, twist=Twist, **kwargs) -> None:
        super().__init__("test_driver", **kwargs)
        self.states: dict[int, LegStates] = {}
        self.rewards: dict[int, Reward] = {}
        self.odom: dict[tuple[int, int], Odometry] = {}
        self.counters: dict[str, int] = {}  # the sim's interlock counters
        self.diagnostics: dict[str, DiagnosticStatus] = {}  # each node's latest status, by name
        self.terrain: OccupancyGrid | None = None
        self.gait: dict[int, GaitState] = {}
        self.commands: list[StepCommand] = []
        self.cmd = self.create_publisher(StepCommand, STEP_COMMAND, HISTORY_QOS)
        self.vel = self.create_publisher(twist, CMD_VEL, COMMAND_QOS)
        self.create_subscription(LegStates, LEG_STATES, self.on_states, LATCHED_QOS)
        self.create_subscription(Reward, REWARD, self.on_reward, WATCH_QOS)
        self.create_subscription(Odometry, ODOM, self.on_odom, STREAM_QOS)
        self.create_subscription(DiagnosticArray, DIAGNOSTICS, self.on_diag, STREAM_QOS)
        self.create_subscription(OccupancyGrid, TERRAIN, self.on_terrain, LATCHED_QOS)
        self.create_subscription(GaitState, GAIT_STATE, self.on_gait, STREAM_QOS)
        self.create_subscription(StepCommand, STEP_COMMAND, self.commands.append, COMMAND_QOS)

    def on_states(self, msg):
        self.states[msg.slice] = msg

    def on_reward(self, msg):
        self.rewards[msg.slice] = msg

    def on_odom(self, msg):
        self.odom[(msg.header.stamp.sec, msg.header.stamp.nanosec)] = msg

    def on_diag(self, msg):
        for status in msg.status:
            self.diagnostics[status.name] = status
            if status.name == SIM_DIAGNOSTICS:
                self.counters = {
                    kv.key: int(kv.value) for kv in status.values if kv.value.isdigit()
                }

    def on_terrain(self, msg):
        self.terrain = msg

    def on_gait(self, msg):
        self.gait[msg.slice] = msg

    def ready(self) -> bool:
        return self.cmd.get_subscription_count() > 0 and 0 in self.states

    def step(self, graph, slice_, up) -> LegStates:
        """Command slice ``slice_``; wait for its reward, its odometry and the next state."""
        self.cmd.publish(StepCommand(slice=slice_, up=up, strategy="test"))
        graph.spin_until(
            lambda: (
                slice_ + 1 in self.states
                and slice_ in self.rewards
                and self.odom_at(self.rewards[slice_]) is not None
            )
        )
        return self.states[slice_ + 1]

    def executed(self, slice_: int) -> bool:
        """Whether the reward of ``slice_`` and its odometry arrived."""
        return slice_ in self.rewards and self.odom_at(self.rewards[slice_]) is not None

    def odom_at(self, reward: Reward) -> Odometry | None:
        """The odometry the sim published with ``reward`` (same stamp)."""
        return self.odom.get((reward.header.stamp.sec, reward.header.stamp.nanosec))
