"""heading: command the walking direction and turns on ``cmd_vel``, for machines without
teleop_twist_keyboard or ``ros2 topic pub``.

    heading --deg 90            # one shot: walk towards +y (body frame), then exit
    heading --turn 1.0          # one shot: turn in place to the left (angular z 1 rad/s)
    heading --deg 0 --turn 0.5  # one shot: walk an arc to the left
    heading --stop              # one shot: stand
    heading                     # keyboard: a / d change the heading by --step degrees, w walks
                                # straight ahead (0 deg), j / l turn in place left / right,
                                # u / o walk the heading in an arc to the left / right, s stands,
                                # q quits

The direction of the published Twist's linear part sets the heading (its magnitude, --speed,
only has to be non-zero); its angular z turns the body, relative to the linear speed (the radius
of the arc is --speed / --turn-rate), or in place when there is no linear part; a zero Twist means
stand (SPEC §1).
"""

from __future__ import annotations

import argparse
import math
import sys
import termios
import time
import tty

import rclpy
from geometry_msgs.msg import Twist
from rclpy.node import Node

from freegait_msgs.contract import CMD_VEL, COMMAND_QOS
from freegait_msgs.node_main import stop_on_signal, teardown


def twist(heading_deg: float | None, speed: float, yaw_rate: float = 0.0) -> Twist:
    """The Twist for a heading [deg] (None: no linear part) at ``speed`` [m/s], turning at
    ``yaw_rate`` [rad/s]."""
    msg = Twist()
    if heading_deg is not None:
        msg.linear.x = speed * math.cos(math.radians(heading_deg))
        msg.linear.y = speed * math.sin(math.radians(heading_deg))
    msg.angular.z = float(yaw_rate)
    return msg


KEYS = {
    "a": "left", "d": "right", "w": "ahead", "s": "stand", "q": "quit",
    "j": "turn left", "l": "turn right", "u": "arc left", "o": "arc right",
}  # fmt: skip


def next_command(
    heading: float | None, yaw: int, key: str, step: float
) -> tuple[float | None, int]:
    """The command after ``key`` (see KEYS): a heading [deg] (None: no linear part) and the turn
    direction (+1 left, -1 right, 0 straight). Both None and 0 mean stand."""
    action = KEYS.get(key)
    if action == "ahead":
        return 0.0, 0
    if action == "stand":
        return None, 0
    if action in ("turn left", "turn right"):
        return None, 1 if action == "turn left" else -1
    if action in ("arc left", "arc right"):
        return (0.0 if heading is None else heading), 1 if action == "arc left" else -1
    if action in ("left", "right"):
        turn = step if action == "left" else -step
        return ((heading or 0.0) + turn + 180.0) % 360.0 - 180.0, 0
    return heading, yaw


def _wait_for_subscriber(node: Node, pub, timeout: float) -> bool:
    deadline = time.monotonic() + timeout
    while pub.get_subscription_count() == 0 and time.monotonic() < deadline:
        rclpy.spin_once(node, timeout_sec=0.05)
    return pub.get_subscription_count() > 0


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="heading", description=__doc__.split("\n\n")[0])
    parser.add_argument("--deg", type=float, help="publish this heading [deg] once and exit")
    parser.add_argument(
        "--turn", type=float, help="publish this angular z [rad/s] once (with --deg: an arc)"
    )
    parser.add_argument("--stop", action="store_true", help="publish a stand command once and exit")
    parser.add_argument("--speed", type=float, default=0.1, help="Twist linear magnitude [m/s]")
    parser.add_argument("--step", type=float, default=15.0, help="keyboard heading step [deg]")
    parser.add_argument(
        "--turn-rate", type=float, default=0.2, help="keyboard turns' angular z [rad/s]"
    )
    parser.add_argument("--wait", type=float, default=10.0, help="seconds to wait for the robot")
    args, ros_args = parser.parse_known_args(argv)
    if args.stop and (args.deg is not None or args.turn is not None):
        parser.error("--stop takes neither --deg nor --turn")
    with stop_on_signal():
        rclpy.init(args=ros_args)
        node = rclpy.create_node("freegait_heading")
        pub = node.create_publisher(Twist, CMD_VEL, COMMAND_QOS)
        try:
            if not _wait_for_subscriber(node, pub, args.wait):
                print(
                    f"heading: nobody subscribes to {CMD_VEL} after {args.wait} s", file=sys.stderr
                )
                return 1
            if args.deg is not None or args.turn is not None or args.stop:
                pub.publish(twist(args.deg, args.speed, args.turn or 0.0))
                # reliable delivery of the last message before the publisher goes away
                pub.wait_for_all_acked(rclpy.duration.Duration(seconds=args.wait))
                return 0
            return _keyboard(pub, args.speed, args.step, args.turn_rate)
        finally:
            teardown(node)
    return 0


def _keyboard(pub, speed: float, step: float, turn_rate: float) -> int:
    heading: float | None = 0.0
    yaw = 0
    keys = "a/d: heading, w: ahead, j/l: turn in place, u/o: arc, s: stand, q: quit"
    print(keys, file=sys.stderr)
    tty_in = sys.stdin.isatty()
    saved = termios.tcgetattr(sys.stdin) if tty_in else None
    try:
        if tty_in:
            tty.setcbreak(sys.stdin)
        while True:
            key = sys.stdin.read(1)
            if key in ("", "q"):
                return 0
            if key not in KEYS:
                continue
            heading, yaw = next_command(heading, yaw, key, step)
            pub.publish(twist(heading, speed, yaw * turn_rate))
            print(f"\r{_shown(heading, yaw):24}", end="", file=sys.stderr, flush=True)
    finally:
        if saved is not None:
            termios.tcsetattr(sys.stdin, termios.TCSADRAIN, saved)


def _shown(heading: float | None, yaw: int) -> str:
    turn = {1: " turning left", -1: " turning right", 0: ""}[yaw]
    if heading is None:
        return "in place" + turn if yaw else "stand"
    return f"heading {heading:+.0f} deg{turn}"
