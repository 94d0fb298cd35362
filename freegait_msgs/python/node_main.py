"""The ``main()`` of every freegait node (Jazzy: no ``with rclpy.init()``)."""

from __future__ import annotations

import signal
from collections.abc import Callable

import rclpy
from rclpy.executors import ExternalShutdownException
from rclpy.node import Node


def run_node(
    factory: Callable[[], Node],
    name: str,
    args: list[str] | None = None,
    startup_errors: tuple[type[BaseException], ...] = (),
) -> int:
    """Build the node and spin it until Ctrl-C or SIGTERM; return the process exit code.

    A ``startup_errors`` exception from ``factory`` (a bad parameter, an unreadable file) is logged
    as ``cannot start: <reason>`` and gives exit code 1.
    """
    # SIGTERM (what launchers and process managers send) stops the node like Ctrl-C: rclpy's
    # handler chains to this one, so spin ends with KeyboardInterrupt rather than mid-callback.
    signal.signal(signal.SIGTERM, signal.default_int_handler)
    rclpy.init(args=args)
    try:
        node = factory()
    except startup_errors as exc:
        rclpy.logging.get_logger(name).fatal(f"cannot start: {exc}")
        rclpy.try_shutdown()
        return 1
    try:
        rclpy.spin(node)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        node.destroy_node()
        rclpy.try_shutdown()
    return 0
