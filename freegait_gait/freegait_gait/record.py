"""record: write the graph's topics to a rosbag2 bag (the `ros2 bag record` of machines without
rosbag2). The bag is a real rosbag2 bag (version 9, MCAP storage, as Jazzy writes them) written
with the rosbags library; ``ros2 bag info`` / ``ros2 bag play`` and rosbags read it.

    record --output run.bag [--slices N]

Messages are stored as they arrive, serialized (CDR), with the custom freegait types' definitions
in the bag. With ``--slices N`` it stops after the reward of slice N - 1 (counted from the first
reward it sees), otherwise on Ctrl-C or SIGTERM.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import rclpy
import yaml
from ament_index_python.packages import get_package_share_directory
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import Twist
from nav_msgs.msg import OccupancyGrid, Odometry
from rclpy.node import Node
from rclpy.qos import QoSProfile
from rclpy.serialization import deserialize_message
from rosbags.rosbag2 import Reader, StoragePlugin, Writer
from rosbags.typesys import Stores, get_types_from_msg, get_typestore
from tf2_msgs.msg import TFMessage

from freegait_msgs import contract
from freegait_msgs.msg import Experience, GaitState, LegStates, Reward, RuleSet, StepCommand
from freegait_msgs.node_main import stop_on_signal, teardown

TOPICS = {
    contract.CMD_VEL: (Twist, contract.COMMAND_QOS),
    contract.LEG_STATES: (LegStates, contract.LATCHED_QOS),
    contract.STEP_COMMAND: (StepCommand, contract.HISTORY_QOS),
    contract.REWARD: (Reward, contract.HISTORY_QOS),
    contract.EXPERIENCE: (Experience, contract.EXPERIENCE_QOS),
    contract.GAIT_STATE: (GaitState, contract.STREAM_QOS),
    contract.RULES: (RuleSet, contract.RULES_QOS),
    contract.RULES_SNAPSHOT: (RuleSet, contract.LATCHED_QOS),
    contract.ODOM: (Odometry, contract.STREAM_QOS),
    contract.TF: (TFMessage, contract.TF_QOS),
    contract.TERRAIN: (OccupancyGrid, contract.LATCHED_QOS),
    contract.DIAGNOSTICS: (DiagnosticArray, contract.STREAM_QOS),
}
"""The recorded topics (the whole contract but markers), their types and contract QoS."""
RECORD_DEPTH = 1000
"""History of every recording subscription: the contract's reliability and durability, but deep
enough that a recorder running behind loses nothing (the contract keeps 1 leg state)."""


def typestore():
    """Jazzy's standard types plus the freegait messages, parsed from the installed .msg files."""
    store = get_typestore(Stores.ROS2_JAZZY)
    msg_dir = Path(get_package_share_directory("freegait_msgs")) / "msg"
    for path in sorted(msg_dir.glob("*.msg")):
        store.register(get_types_from_msg(path.read_text(), f"freegait_msgs/msg/{path.stem}"))
    return store


class Recorder(Node):
    """Subscribes (raw) to ``topics`` and writes every message to the open ``writer``."""

    def __init__(self, writer: Writer, topics: list[str], slices: int, **kwargs) -> None:
        super().__init__("freegait_record", **kwargs)
        self.writer = writer
        self.slices = slices
        self.first_reward: int | None = None
        self.done = False
        store = typestore()
        for topic in topics:
            msg_class, qos = TOPICS[topic]
            name = self.resolve_topic_name(topic)
            connection = writer.add_connection(name, contract.type_name(msg_class), typestore=store)
            qos = QoSProfile(
                depth=RECORD_DEPTH, reliability=qos.reliability, durability=qos.durability
            )
            self.create_subscription(
                msg_class, topic, self._writer_for(connection, topic), qos, raw=True
            )

    def _writer_for(self, connection, topic: str):
        def write(data: bytes) -> None:
            if self.done:
                return
            self.writer.write(connection, self.get_clock().now().nanoseconds, data)
            if topic == contract.REWARD and self.slices:
                reward = deserialize_message(data, Reward)
                if self.first_reward is None:
                    self.first_reward = reward.slice
                self.done = reward.slice - self.first_reward + 1 >= self.slices

        return write


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="record", description=__doc__.split("\n\n")[0])
    parser.add_argument("--output", "-o", required=True, help="bag directory (must not exist)")
    parser.add_argument("--slices", type=int, default=0, help="stop after this many rewards")
    parser.add_argument("--topics", nargs="+", default=list(TOPICS), choices=list(TOPICS))
    args, ros_args = parser.parse_known_args(argv)
    if Path(args.output).exists():
        print(f"record: {args.output} exists; choose a new bag directory", file=sys.stderr)
        return 1
    with stop_on_signal():
        rclpy.init(args=ros_args)
        writer = Writer(args.output, version=9, storage_plugin=StoragePlugin.MCAP)
        writer.open()
        node = Recorder(writer, args.topics, args.slices)
        try:
            while rclpy.ok() and not node.done:
                rclpy.spin_once(node, timeout_sec=0.1)
        finally:
            writer.close()  # first: the bag is complete even if the DDS teardown were to hang
            teardown(node)
    print(f"record: wrote {args.output}")
    return 0


def summarize(path: str | Path) -> dict:
    """Read a recorded bag back (rosbags): message counts per topic, the slices whose leg states
    it holds and those whose experience it holds, each rewarded slice's advance [m] and whether a
    rear border cut it, the CCN the gait saw in each slice, their total advance, the last
    odometry position, and what the learner's rules started from (its first snapshot's origin,
    parsed: the rule file it resumed from and its parameters; None without a learner)."""
    store = typestore()
    counts: dict[str, int] = {}
    states: set[int] = set()
    experience: set[int] = set()
    rewards: dict[int, float] = {}
    blocked: set[int] = set()
    ccn: dict[int, int] = {}
    last_odom = None
    origin = None
    with Reader(path) as reader:
        for connection, _, data in reader.messages():
            counts[connection.topic] = counts.get(connection.topic, 0) + 1
            if connection.msgtype == "freegait_msgs/msg/LegStates":
                states.add(int(store.deserialize_cdr(data, connection.msgtype).slice))
            elif connection.msgtype == "freegait_msgs/msg/Experience":
                experience.add(int(store.deserialize_cdr(data, connection.msgtype).slice))
            elif connection.msgtype == "freegait_msgs/msg/Reward":
                msg = store.deserialize_cdr(data, connection.msgtype)
                rewards[int(msg.slice)] = float(msg.advance)
                if msg.blocked:
                    blocked.add(int(msg.slice))
            elif connection.msgtype == "freegait_msgs/msg/GaitState":
                msg = store.deserialize_cdr(data, connection.msgtype)
                ccn[int(msg.slice)] = int(msg.ccn)
            elif (
                connection.msgtype == "freegait_msgs/msg/RuleSet"
                and origin is None
                and "string origin" in connection.msgdef.data  # not in a bag from before it
            ):
                msg = store.deserialize_cdr(data, connection.msgtype)
                origin = yaml.safe_load(msg.origin) if msg.snapshot else None
            elif connection.msgtype == "nav_msgs/msg/Odometry":
                last_odom = store.deserialize_cdr(data, connection.msgtype).pose.pose.position
    return {
        "counts": counts,
        "states": sorted(states),
        "experience": sorted(experience),
        "slices": sorted(rewards),
        "rewards": rewards,
        "blocked": sorted(blocked),
        "ccn": ccn,
        "advance": sum(rewards.values()),
        "odom": None if last_odom is None else (last_odom.x, last_odom.y),
        "origin": origin,
    }


def summary_main(argv: list[str] | None = None) -> int:
    """bag_summary BAG: what a recorded bag holds."""
    parser = argparse.ArgumentParser(prog="bag_summary", description=summary_main.__doc__)
    parser.add_argument("bag")
    args = parser.parse_args(argv)
    s = summarize(args.bag)
    for topic, n in sorted(s["counts"].items()):
        print(f"{topic:28} {n:7d} messages")
    if s["slices"]:
        first, last = s["slices"][0], s["slices"][-1]
        mean = s["advance"] / len(s["slices"]) * 1000
        print(f"slices {first}..{last}: advance {s['advance']:.3f} m, {mean:.2f} mm/slice")
    if s["origin"] is not None:
        o = s["origin"]
        start = "the initial controller"
        if "file" in o:
            start = f"{o['file']} ({o['rules']} rules, {o['slices_learned']} slices learned)"
        learner = ", ".join(f"{k} {v}" for k, v in o["learner"].items())
        print(f"the learner started from {start}, with {learner}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
