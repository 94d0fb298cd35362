"""How every freegait process stops: SIGINT or SIGTERM end it quietly, wherever they land."""

from __future__ import annotations

import fcntl
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from conftest import start
from rclpy.node import Node

from freegait_msgs.contract import REWARD, STREAM_QOS
from freegait_msgs.msg import Reward
from freegait_msgs.node_main import TEARDOWN_LOCK, stop_on_signal


def test_a_signal_during_a_message_take_is_a_quiet_stop(graph, monkeypatch):
    # rclpy converts a taken message by calling its Python class; a signal handled meanwhile
    # raises KeyboardInterrupt there, and pybind11 turns it into a RuntimeError. Make the signal
    # arrive exactly then (it arrived there by chance in CI).
    node = graph.add(Node, node_name="listener")
    taken: list[Reward] = []
    node.create_subscription(Reward, REWARD, taken.append, STREAM_QOS)
    pub = node.create_publisher(Reward, REWARD, STREAM_QOS)
    msg = Reward(slice=7)
    construct = Reward.__init__

    def construct_then_signal(self, *args, **kwargs):
        construct(self, *args, **kwargs)
        signal.raise_signal(signal.SIGTERM)

    monkeypatch.setattr(Reward, "__init__", construct_then_signal)
    before = signal.getsignal(signal.SIGTERM)
    raised = []
    with stop_on_signal() as received:
        pub.publish(msg)
        try:
            graph.spin_until(lambda: False, timeout=10)
        except BaseException as exc:
            raised.append(exc)
            raise
    try:
        assert received == [signal.SIGTERM] and taken == []
        assert isinstance(raised[0], RuntimeError) and "Unable to convert" in str(raised[0])
        # the process is stopping: later stop signals are ignored, not raised anywhere
        assert signal.getsignal(signal.SIGTERM) is signal.SIG_IGN
    finally:
        signal.signal(signal.SIGTERM, before)
        signal.signal(signal.SIGINT, signal.default_int_handler)


def test_a_second_signal_during_the_teardown_does_not_interrupt_it():
    # A terminal's Ctrl-C reaches the whole process group and ros2 launch forwards another SIGINT:
    # the second one lands while the first one's teardown runs.
    before = signal.getsignal(signal.SIGTERM), signal.getsignal(signal.SIGINT)
    torn_down = []
    try:
        with stop_on_signal() as received:
            try:
                signal.raise_signal(signal.SIGINT)
            finally:
                signal.raise_signal(signal.SIGTERM)
                signal.raise_signal(signal.SIGINT)
                torn_down.append(True)
        assert received == [signal.SIGINT, signal.SIGTERM, signal.SIGINT] and torn_down
        signal.raise_signal(signal.SIGINT)  # and after it, ignored
    finally:
        signal.signal(signal.SIGTERM, before[0])
        signal.signal(signal.SIGINT, before[1])


def test_an_error_raised_by_what_a_signal_interrupted_is_a_quiet_stop():
    # e.g. RCLError "publisher's context is invalid" from a callback rclpy's handler cut short
    before = signal.getsignal(signal.SIGTERM), signal.getsignal(signal.SIGINT)
    try:
        with stop_on_signal() as received:
            try:
                signal.raise_signal(signal.SIGTERM)
            finally:
                raise ValueError("publisher's context is invalid")
        assert received == [signal.SIGTERM]
    finally:
        signal.signal(signal.SIGTERM, before[0])
        signal.signal(signal.SIGINT, before[1])


def test_a_runtime_error_without_a_signal_is_an_error():
    with pytest.raises(RuntimeError, match="real"), stop_on_signal() as received:
        raise RuntimeError("a real error")
    assert received == []


def test_a_signal_handled_while_the_stop_is_being_handled_does_not_raise(monkeypatch):
    # rclpy's own handler shuts the context down first; a publish fails (RCLError) and our handler
    # runs only while that error is being looked at: it must not raise there.
    from freegait_msgs import node_main

    def shut_down_and_the_signal_lands_now() -> bool:
        signal.raise_signal(signal.SIGINT)
        return True

    monkeypatch.setattr(node_main, "_shut_down_by_signal", shut_down_and_the_signal_lands_now)
    before = signal.getsignal(signal.SIGTERM), signal.getsignal(signal.SIGINT)
    try:
        with stop_on_signal() as received:
            raise ValueError("publisher's context is invalid")
        assert received == [signal.SIGINT]
    finally:
        signal.signal(signal.SIGTERM, before[0])
        signal.signal(signal.SIGINT, before[1])


def test_a_signal_that_lands_in_a_finalizer_is_recorded_not_raised(monkeypatch):
    # rclpy's futures have a __del__; a KeyboardInterrupt raised there is printed as "Exception
    # ignored in ..." with a traceback, and lost. rclpy's own handler stops the spin instead.
    lost = []
    monkeypatch.setattr(sys, "unraisablehook", lost.append)

    class Finalized:
        def __del__(self):
            signal.raise_signal(signal.SIGINT)

    before = signal.getsignal(signal.SIGTERM), signal.getsignal(signal.SIGINT)
    try:
        with stop_on_signal() as received:
            Finalized()  # dropped at once: its __del__ runs here
            assert received == [signal.SIGINT]
        assert lost == []
    finally:
        signal.signal(signal.SIGTERM, before[0])
        signal.signal(signal.SIGINT, before[1])


def test_after_a_stop_a_console_script_ignores_more_stop_signals(tmp_path, monkeypatch):
    # The node's own handling records the stop and ignores the rest; the console script's, around
    # it, must not put the default action back: a second Ctrl-C 2 ms later killed the process.
    from freegait_msgs.startup import quietly

    (tmp_path / "stopped_node.py").write_text(
        "import signal\n"
        "from freegait_msgs.node_main import stop_on_signal\n"
        "def main():\n"
        "    with stop_on_signal():\n"
        "        signal.raise_signal(signal.SIGINT)\n"
        "    return 0\n"
    )
    monkeypatch.syspath_prepend(str(tmp_path))
    before = signal.getsignal(signal.SIGTERM), signal.getsignal(signal.SIGINT)
    try:
        assert quietly("stopped_node")() == 0
        assert signal.getsignal(signal.SIGINT) is signal.SIG_IGN
        assert signal.getsignal(signal.SIGTERM) is signal.SIG_IGN
    finally:
        signal.signal(signal.SIGTERM, before[0])
        signal.signal(signal.SIGINT, before[1])


def _importing_rclpy(pid: int) -> bool:
    """rclpy's extension is loaded into the process: it is importing rclpy, so its own code has
    started (rclpy is imported only by the executable's module), and the node is not up yet."""
    try:
        return "_rclpy_pybind11" in Path(f"/proc/{pid}/maps").read_text()
    except OSError:
        return False


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM])
@pytest.mark.parametrize(
    ("package", "executable"),
    [
        ("freegait_sim", "sim_node"),
        ("freegait_gait", "gait_node"),
        ("freegait_learner", "learner_node"),
        ("freegait_driver", "driver_node"),
    ],
)
def test_a_node_stopped_while_it_starts_exits_quietly(domain_id, package, executable, sig):
    # Ctrl-C pressed while a node starts (it reached a node still importing rclpy on a loaded
    # machine): exit code 0 and no traceback, as for a node stopped while it runs.
    proc = start(package, executable, domain=domain_id)
    try:
        deadline = time.monotonic() + 60
        while not _importing_rclpy(proc.pid):
            assert proc.poll() is None and time.monotonic() < deadline
            time.sleep(0.001)
        proc.send_signal(sig)
        out, _ = proc.communicate(timeout=30)
    finally:
        proc.kill()
    assert proc.returncode == 0, out
    assert "Traceback" not in out and "up:" not in out, out


TEARDOWN_CHILD = (
    "import sys, rclpy\n"
    "from rclpy.node import Node\n"
    "from freegait_msgs import node_main\n"
    "node_main.TEARDOWN_WAIT = float(sys.argv[1])\n"
    "rclpy.init()\n"
    "node = Node('teardown_child')\n"
    "print('ready', flush=True)\n"
    "node_main.teardown(node)\n"
    "print('done', rclpy.ok(), flush=True)\n"
)


def _teardown_child(domain: int, wait: float) -> subprocess.Popen:
    """A process with a node that, once it has printed ``ready``, tears it down
    (``node_main.teardown``, waiting at most ``wait`` for the lock) and prints ``done``."""
    proc = subprocess.Popen(
        [sys.executable, "-c", TEARDOWN_CHILD, str(wait)],
        env=os.environ | {"ROS_DOMAIN_ID": str(domain)},
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
    )
    assert proc.stdout.readline() == "ready\n"
    return proc


def test_a_teardown_waits_for_another_process_s_to_end(domain_id):
    # Fast DDS can deadlock when two processes delete their participants at the same moment:
    # the teardowns of a graph's processes take turns on a lock.
    with open(TEARDOWN_LOCK, "a") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)  # another process is tearing down
        proc = _teardown_child(domain_id, 60.0)
        try:
            with pytest.raises(subprocess.TimeoutExpired):
                proc.wait(timeout=1.0)
        except BaseException:
            proc.kill()
            raise
    out, _ = proc.communicate(timeout=30)  # the other one is done: now it tears down
    assert proc.returncode == 0 and out == "done False\n", out


def test_a_teardown_goes_ahead_after_a_while_when_the_lock_stays_held(domain_id):
    # the lock's holder hangs (the deadlock it guards against, elsewhere): after TEARDOWN_WAIT a
    # process tears down without it, and ends
    with open(TEARDOWN_LOCK, "a") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        proc = _teardown_child(domain_id, 0.2)
        try:
            out, _ = proc.communicate(timeout=30)
        finally:
            proc.kill()
    assert proc.returncode == 0 and out == "done False\n", out
