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

import pytest
import rclpy
from rclpy.context import Context
from rclpy.executors import SingleThreadedExecutor

TOP = Path(__file__).resolve().parent.parent
_domains = itertools.count(100 + os.getpid() % 50 * 2)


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

    def spin_until(self, predicate: Callable[[], bool], timeout: float = 10.0) -> None:
        """Spin until ``predicate()`` holds; fail the test after ``timeout`` seconds."""
        deadline = time.monotonic() + timeout
        while not predicate():
            if time.monotonic() > deadline:
                raise AssertionError(f"condition not reached within {timeout} s")
            self.executor.spin_once(timeout_sec=0.05)

    def close(self) -> None:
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
    env = os.environ | {"ROS_DOMAIN_ID": str(domain), "PYTHONUNBUFFERED": "1"}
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
