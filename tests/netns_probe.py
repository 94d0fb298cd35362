"""A probe of the two-computer test (test_two_computers.py), run inside a computer's network
namespace: it writes every message of the topics it is given to a file, one JSON line each,
with the wall time it came (the test, in the host's namespace, sees none of their traffic).

    netns_probe.py OUT --rewards TOPIC ... --diagnostics

A reward: {"t", "topic", "slice", "advance", "held"}; a diagnostics status: {"t", "name",
"level", "message", "values"}. It ends on SIGINT or SIGTERM.
"""

from __future__ import annotations

import argparse
import json
import signal
import sys
import time

import rclpy
from diagnostic_msgs.msg import DiagnosticArray
from rclpy.executors import SingleThreadedExecutor

from freegait_msgs.contract import DIAGNOSTICS, HISTORY_QOS, STREAM_QOS
from freegait_msgs.msg import Reward


def main() -> int:
    parser = argparse.ArgumentParser()
    parser.add_argument("out")
    parser.add_argument("--rewards", nargs="*", default=[])
    parser.add_argument("--diagnostics", action="store_true")
    args = parser.parse_args()
    stop: list[int] = []
    for sig in (signal.SIGINT, signal.SIGTERM):
        signal.signal(sig, lambda s, _: stop.append(s))
    rclpy.init(signal_handler_options=rclpy.signals.SignalHandlerOptions.NO)
    node = rclpy.create_node("netns_probe")
    with open(args.out, "w") as out:

        def write(record: dict) -> None:
            out.write(json.dumps(record | {"t": time.monotonic()}) + "\n")
            out.flush()

        for topic in args.rewards:
            node.create_subscription(
                Reward, topic, lambda m, topic=topic: write({
                    "topic": topic, "slice": m.slice, "advance": m.advance, "held": m.held}),
                HISTORY_QOS,
            )  # fmt: skip
        if args.diagnostics:
            node.create_subscription(DiagnosticArray, DIAGNOSTICS, lambda m: [write({
                "name": s.name, "level": int.from_bytes(s.level, "little"), "message": s.message,
                "values": {kv.key: kv.value for kv in s.values}}) for s in m.status],
                STREAM_QOS)  # fmt: skip
        executor = SingleThreadedExecutor()
        executor.add_node(node)
        while not stop:
            executor.spin_once(timeout_sec=0.1)
    node.destroy_node()
    rclpy.try_shutdown()
    return 0


if __name__ == "__main__":
    sys.exit(main())
