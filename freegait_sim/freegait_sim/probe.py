"""tripod_probe: drives a sim or hardware driver over the topic contract with the tripod pattern,
in lockstep, and reports the advance per slice (SPEC §4, the tripod reference of SPEC §2).

It checks the contract from the outside: one StepCommand per LegStates slice, one Reward per
executed slice, and odometry stamped like the reward of its slice.
"""

from __future__ import annotations

import math
import sys
import time

import rclpy
from nav_msgs.msg import Odometry
from rcl_interfaces.msg import ParameterDescriptor
from rclpy.node import Node

from freegait_msgs.contract import (
    HISTORY_QOS,
    LATCHED_QOS,
    LEG_STATES,
    ODOM,
    REWARD,
    STEP_COMMAND,
    STREAM_QOS,
)
from freegait_msgs.msg import LegStates, Reward, StepCommand
from freegait_msgs.node_main import stop_on_signal, teardown
from freegait_msgs.robot import TRIPODS


def tripod_up(slice_: int) -> list[bool]:
    """The tripod reference: {1, 4, 5} up on even slices, {2, 3, 6} up on odd ones."""
    legs = TRIPODS[slice_ % 2]
    return [leg in legs for leg in range(1, 7)]


class TripodProbe(Node):
    """Answers each LegStates with the tripod command for its slice, for ``slices`` slices."""

    def __init__(self, **kwargs) -> None:
        super().__init__("freegait_tripod_probe", **kwargs)
        self.slices = self.declare_parameter(
            "slices", 40, ParameterDescriptor(description="Slices to drive [1].")
        ).value
        self.rewards: list[Reward] = []
        self.odom: dict[tuple[int, int], Odometry] = {}
        self.first_slice: int | None = None
        self.latest: LegStates | None = None
        self.sent: set[int] = set()
        self.pub = self.create_publisher(StepCommand, STEP_COMMAND, HISTORY_QOS)
        self.create_subscription(LegStates, LEG_STATES, self.on_states, LATCHED_QOS)
        self.create_subscription(Reward, REWARD, self.rewards.append, STREAM_QOS)
        self.create_subscription(Odometry, ODOM, self.on_odom, STREAM_QOS)
        # Until the sim's command subscription is matched a command would be lost: retry.
        self.create_timer(0.05, self.send)

    def on_states(self, msg: LegStates) -> None:
        self.latest = msg
        if self.first_slice is None:
            self.first_slice = msg.slice
        self.send()

    def on_odom(self, msg: Odometry) -> None:
        self.odom[(msg.header.stamp.sec, msg.header.stamp.nanosec)] = msg

    def send(self) -> None:
        state = self.latest
        if state is None or state.slice in self.sent or self.pub.get_subscription_count() == 0:
            return
        if state.slice - self.first_slice >= self.slices:
            return
        self.sent.add(state.slice)
        self.pub.publish(
            StepCommand(slice=state.slice, up=tripod_up(state.slice), strategy="tripod")
        )

    @property
    def done(self) -> bool:
        return len(self.rewards) >= self.slices and self.final_odom() is not None

    def final_odom(self) -> Odometry | None:
        """The odometry published with the last reward (same stamp)."""
        if not self.rewards:
            return None
        stamp = self.rewards[-1].header.stamp
        return self.odom.get((stamp.sec, stamp.nanosec))


def report(probe: TripodProbe) -> str:
    """Per-slice table and summary of a finished probe run."""
    lines = ["slice  advance[m]  blocked  held"]
    lines += [f"{r.slice:5d}  {r.advance:10.5f}  {r.blocked!s:7}  {r.held}" for r in probe.rewards]
    total = sum(r.advance for r in probe.rewards)
    odom = probe.final_odom().pose.pose.position
    steady = probe.rewards[1:]
    lines.append(f"sum of rewards            {total:.6f} m over {len(probe.rewards)} slices")
    lines.append(f"odometry distance         {math.hypot(odom.x, odom.y):.6f} m")
    if steady:
        mean = sum(r.advance for r in steady) / len(steady)
        lines.append(f"mean advance, slices 1..  {mean:.6f} m/slice")
    return "\n".join(lines)


def main(args: list[str] | None = None) -> int:
    with stop_on_signal() as stopped:
        rclpy.init(args=args)
        node = TripodProbe()
        deadline = time.monotonic() + 30.0 + node.slices
        try:
            while not node.done and time.monotonic() < deadline:
                rclpy.spin_once(node, timeout_sec=0.1)
        finally:
            teardown(node)
    if stopped:
        return 130
    if not node.done:
        print(
            f"tripod_probe: no answer for {len(node.rewards)}/{node.slices} slices", file=sys.stderr
        )
        return 1
    print(report(node))
    return 0


if __name__ == "__main__":
    sys.exit(main())
