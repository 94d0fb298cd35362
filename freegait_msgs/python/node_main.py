"""What every freegait node shares: its ``main()`` (Jazzy: no ``with rclpy.init()``), its
teardown, and the declaration of a parameter dataclass."""

from __future__ import annotations

import contextlib
import dataclasses
import fcntl
import os
import tempfile
import time
from collections.abc import Callable, Iterator

import rclpy
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from rcl_interfaces.msg import ParameterDescriptor
from rclpy.event_handler import PublisherEventCallbacks, SubscriptionEventCallbacks
from rclpy.executors import ExternalShutdownException
from rclpy.experimental import EventsExecutor
from rclpy.node import Node
from rclpy.qos import QoSCompatibility, qos_check_compatible
from rclpy.signals import SignalHandlerOptions, get_current_signal_handlers_options

from freegait_msgs.contract import type_name
from freegait_msgs.startup import StopSignals

QUIET = PublisherEventCallbacks(use_default_callbacks=False)
"""``event_callbacks`` of the graph nodes' publishers: no QoS event handlers. rclpy gives each
publisher two by default (a warning when a subscriber with an incompatible QoS or type appears),
and a ``SingleThreadedExecutor`` (a test's or a tool's that spins a graph node) polls every
handler each time it wakes, once a slice or more: the sim node's seven publishers had fourteen.
The subscriber that is incompatible reports it on its own side (rclpy and rclcpp warn there
too)."""
QUIET_SUBSCRIPTION = SubscriptionEventCallbacks(use_default_callbacks=False)
"""``event_callbacks`` of the graph nodes' subscriptions: no QoS event handlers either (rclpy
gives each subscription two, a warning for a publisher of incompatible QoS or type, polled as the
publishers' are: 25 to 40 us of each wake-up of the sim, gait and learner nodes under a
``SingleThreadedExecutor``, which wakes them once or twice a slice; ``spin``'s executor polls
none). ``InputGuard.check_publishers`` warns of the same, once a second, and counts it."""


SPIN_WAIT = 0.1
"""Longest ``spin`` waits for an event before it looks for a stop signal again [s]."""


def spin(node: Node, stopped: list[int]) -> None:
    """Run ``node``'s callbacks until a stop signal is in ``stopped`` (``stop_on_signal``'s list)
    or its context shuts down; an exception raised by a callback ends it and is raised here, as
    by ``rclpy.spin``.

    With rclpy's ``EventsExecutor`` (Jazzy, ``rclpy.experimental``): the middleware's events queue
    the callbacks in C++, where the ``SingleThreadedExecutor`` builds a wait set of every entity in
    Python at each wake-up: a node takes less CPU a slice with it, up to a third less
    (docs/robot-system.md, "How fast the graph runs in lockstep"). One event at a time: its
    ``spin()`` in rclpy 7.1.6 runs no callback and ignores a shutdown. It logs an exception that
    leaves a callback as a fatal error with its trace before raising it, so the node's
    subscription and timer callbacks (all made in its constructor) hand theirs over instead: a
    robot that had to stop says ``stopped: <reason>`` alone (``run_node``). It ignores callback
    groups; the nodes have one each, the default. A process of several nodes (the stand-in's
    controller manager and controllers) lists the others in its node's ``parts``: they spin with
    it."""
    failed: list[BaseException] = []
    executor = EventsExecutor(context=node.context)
    for each in (node, *getattr(node, "parts", ())):
        for entity in (*each.subscriptions, *each.timers):
            entity.callback = _handing_over(entity.callback, failed)
        executor.add_node(each)
    try:
        while not stopped and not failed and node.context.ok():
            executor.spin_once(timeout_sec=SPIN_WAIT)
        if failed:
            raise failed[0]
    finally:
        executor.shutdown()


def _handing_over(callback: Callable, failed: list[BaseException]) -> Callable:
    """``callback``, with what it raises put in ``failed`` (for ``spin`` to raise)."""

    def call(*args):
        try:
            return callback(*args)
        except BaseException as exc:
            failed.append(exc)

    return call


def declare_parameters(node: Node, cls):
    """Declare every field of the dataclass ``cls`` as a parameter of ``node`` (its default, its
    ``doc`` metadata as the description, read-only unless ``live``); return ``cls`` filled with
    the values."""
    values = {}
    for f in dataclasses.fields(cls):
        descriptor = ParameterDescriptor(
            description=f.metadata["doc"], read_only=not f.metadata["live"]
        )
        values[f.name] = node.declare_parameter(f.name, f.default, descriptor).value
    return cls(**values)


def diagnostics(node: Node, name: str, values: dict, problems: list[str]) -> DiagnosticArray:
    """A node's status on ``diagnostics``: one ``DiagnosticStatus`` named ``name`` with ``values``
    (each as text), WARN with the ``problems`` as its message when there are any, else OK."""
    status = DiagnosticStatus(
        level=DiagnosticStatus.WARN if problems else DiagnosticStatus.OK,
        name=name,
        message="; ".join(problems) if problems else "ok",
        hardware_id=node.get_name(),
        values=[KeyValue(key=k, value=str(v)) for k, v in values.items()],
    )
    msg = DiagnosticArray(status=[status])
    msg.header.stamp = node.get_clock().now().to_msg()
    return msg


class InputGuard:
    """A node's unusable inputs: each dropped with a warning, at most one a second for each topic,
    and counted by topic, never an exception (the reasons come from ``freegait_msgs.checks`` or
    from the node's own slice bookkeeping). ``counts`` go into the node's diagnostics.

    The throttle is per topic, not rclpy's ``throttle_duration_sec``: that one is kept per call
    site, so a flood on one topic would silence the warnings of every other."""

    WARN_EVERY = 1.0
    """At most one warning per topic in this time [s]."""

    def __init__(self, node: Node) -> None:
        self.node, self.logger = node, node.get_logger()
        self.counts: dict[str, int] = {}
        self._warned: dict[str, float] = {}  # topic -> when its last warning went out
        self._checked: set[tuple[str, bytes]] = set()  # (topic, publisher gid) checked

    def drop(self, topic: str, reason: str) -> None:
        key = f"dropped {topic}"
        self.counts[key] = self.counts.get(key, 0) + 1
        now = time.monotonic()
        if now - self._warned.get(topic, float("-inf")) >= self.WARN_EVERY:
            self._warned[topic] = now
            self.logger.warn(f"dropped a message on {topic}: {reason} ({self.counts[key]} so far)")

    def accept(self, topic: str, reason: str | None) -> bool:
        """True for a usable message (``reason`` None); else drop it and return False."""
        if reason is None:
            return True
        self.drop(topic, reason)
        return False

    def check_publishers(self) -> None:
        """Warn of each publisher, on a topic the node subscribes to, whose messages cannot
        arrive: its QoS incompatible with the subscription's, or another type (what rclpy's
        default QoS event handlers warn of, here from the node's 1 Hz timer: its subscriptions
        have none, ``QUIET_SUBSCRIPTION``); once each, counted as ``incompatible <topic>``."""
        for sub in self.node.subscriptions:
            ours = type_name(sub.msg_type)
            for info in self.node.get_publishers_info_by_topic(sub.topic_name):
                key = (sub.topic_name, bytes(info.endpoint_gid))
                if key in self._checked:
                    continue
                self._checked.add(key)
                if info.topic_type != ours:
                    reason = f"type {info.topic_type}, not {ours}"
                else:
                    compatible, why = qos_check_compatible(info.qos_profile, sub.qos_profile)
                    reason = why if compatible == QoSCompatibility.ERROR else None
                if reason:
                    name = f"incompatible {sub.topic_name}"
                    self.counts[name] = self.counts.get(name, 0) + 1
                    self.logger.warn(
                        f"publisher {info.node_namespace.rstrip('/')}/{info.node_name} on "
                        f"{sub.topic_name}: {reason}; none of its messages will arrive"
                    )


@contextlib.contextmanager
def stop_on_signal(interrupt: bool = True) -> Iterator[list[int]]:
    """Run the body until Ctrl-C or SIGTERM, which end it quietly; yield the signals received.

    Enter it before ``rclpy.init`` so that rclpy's signal handlers chain to this one. SIGTERM (what
    launchers and process managers send) then stops a process like Ctrl-C: KeyboardInterrupt in
    the main thread, between callbacks (``freegait_msgs.startup.StopSignals``: not inside a
    finalizer). Only the first stop signal raises: a terminal's Ctrl-C
    reaches the whole process group and ``ros2 launch`` forwards another one, and a second
    KeyboardInterrupt would land in the middle of the teardown. Once a signal came, or rclpy's own
    handler shut the context down, an error raised by what it interrupted is the stop, not a
    failure: a message being taken (pybind11 reports the interrupt as "Unable to convert call
    argument"), a publish from a callback that was running ("publisher's context is invalid").
    When it ends after a stop signal, more of them are ignored: the process is stopping.
    ``interrupt`` False: the signals are only recorded (``run_node``: its ``spin`` ends at the
    next callback's end).
    """
    stops = StopSignals(interrupt)
    try:
        yield stops.received
    except BaseException as exc:
        stops.armed = False  # first: a signal handled from here on must not raise in this clause
        if isinstance(exc, KeyboardInterrupt | ExternalShutdownException):
            pass
        elif not (isinstance(exc, Exception) and (stops.received or _shut_down_by_signal())):
            raise
    finally:
        stops.restore()


def _shut_down_by_signal() -> bool:
    """rclpy's signal handler (installed by ``rclpy.init``) has shut the context down: it runs
    before ours, so an interrupted call can fail before our handler has recorded the signal."""
    return get_current_signal_handlers_options() != SignalHandlerOptions.NO and not rclpy.ok()


TEARDOWN_LOCK = os.path.join(tempfile.gettempdir(), f"freegait-teardown-{os.getuid()}.lock")
"""The file whose lock the ROS teardowns of this user's processes take turns on (``teardown``)."""
TEARDOWN_WAIT = 10.0
"""Longest a process waits for another one's ROS teardown before it does its own [s]."""


@contextlib.contextmanager
def teardown_turn() -> Iterator[None]:
    """Run the body (a ROS teardown: nodes destroyed, a context shut down) in its turn: one
    process of this user at a time.

    Fast DDS (2.14) can deadlock deleting a participant while another process's participant is
    being deleted at the same moment (a node stuck in ``destroy_node`` until SIGKILL; about once
    in a hundred double Ctrl-Cs under load, in ``tests/test_robustness.py``). A terminal's Ctrl-C
    stops every node of a graph at once, so their teardowns take turns on an exclusive lock
    (``flock``, released when its holder ends, even killed): waiting for one costs milliseconds.
    After ``TEARDOWN_WAIT`` a process goes ahead without it; where no lock can be had (the file
    cannot be opened) it goes ahead at once."""
    try:
        lock = open(TEARDOWN_LOCK, "a")
    except OSError:
        lock = None
    try:
        deadline = time.monotonic() + TEARDOWN_WAIT
        while lock and not _my_turn(lock) and time.monotonic() < deadline:
            time.sleep(0.005)
        yield
    finally:
        if lock:
            lock.close()  # releases the lock


def teardown(node: Node) -> None:
    """Destroy ``node`` and shut the default context down, in its turn (``teardown_turn``)."""
    with teardown_turn():
        node.destroy_node()
        rclpy.try_shutdown()


def _my_turn(lock) -> bool:
    """Take the exclusive lock on the open file ``lock`` if it is free: False while another
    process holds it, True once taken (or when it cannot be had for another reason)."""
    try:
        fcntl.flock(lock, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        return False
    except OSError:
        pass
    return True


def run_node(
    factory: Callable[[], Node],
    name: str,
    args: list[str] | None = None,
    startup_errors: tuple[type[BaseException], ...] = (),
    stop_errors: tuple[type[BaseException], ...] = (),
) -> int:
    """Build the node and spin it until Ctrl-C or SIGTERM; return the process exit code.

    A ``startup_errors`` exception from ``factory`` (a bad parameter, an unreadable file) is logged
    as ``cannot start: <reason>`` and gives exit code 1; a ``stop_errors`` one raised while it runs
    (a robot that had to stop) as ``stopped: <reason>``, exit code 1.

    A stop signal raises nothing here and shuts nothing down while a callback runs: it is
    recorded, and ``spin`` ends when the callback under way has ended (within ``SPIN_WAIT`` when
    none is); the teardown follows. So no callback finds its context gone in the middle (rclpy's
    own handler, not installed here, shuts the context down the moment the signal lands: the
    callback's next publish fails, which the ``EventsExecutor`` would log as a fatal error before
    the stop). A KeyboardInterrupt raised wherever the signal lands could leave rclpy's objects
    half built (a ``Task`` interrupted in its ``__init__``, whose ``__del__`` then printed a
    traceback). A signal that came before ``rclpy.init`` ends the node before it is built.
    """
    with stop_on_signal(interrupt=False) as received:
        rclpy.init(args=args, signal_handler_options=SignalHandlerOptions.NO)
        if received:
            rclpy.try_shutdown()
            return 0
        try:
            node = factory()
        except startup_errors as exc:
            rclpy.logging.get_logger(name).fatal(f"cannot start: {exc}")
            rclpy.try_shutdown()
            return 1
        try:
            spin(node, received)
        except stop_errors as exc:
            rclpy.logging.get_logger(name).fatal(f"stopped: {exc}")
            return 1
        finally:
            teardown(node)
    return 0
