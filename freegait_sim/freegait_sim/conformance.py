"""conformance: check a running robot node (the sim, a hardware driver) against the topic
contract, from the outside, and print a pass/fail table.

    conformance [--namespace /robot1] [--timeout 20]

It finds the node publishing ``freegait/leg_states`` in the namespace, reads its ``mode``
parameter, and checks every line of the robot's side of the contract (SPEC §4): the QoS of each
topic it publishes and subscribes to; latched leg states (a late joiner gets the current one);
in lockstep one reward per executed slice and the next state after it, and its experience of
the three, a command for another
slice ignored and counted, an unstable command refused and held (counted, nothing lifted), a NaN
``cmd_vel`` refused (counted, the heading kept), odometry and tf in the contract's frames with
the reward's stamp (checked for consistency, not completeness: ``contract.MAY_MISS``); in
realtime mode, slices missed without commands, counted and held; and, published in the robot's
namespace by the robot node or its ros2_control side, the robot's URDF on ``robot_description``
(latched, a description of the joint convention rooted at ``base_link``) and its
``joint_states`` (the description's 18 joints). A restart
seen as a new run (its first leg states are for slice 0) is checked by whoever can restart the
robot: ``restart_starts_at_zero`` (the pytest entry point does). The exit code is 1 when a check
fails.

Commands are driven as the contract's gait would send them; run it against a robot with no other
node commanding it. Every check waits for what it needs with a deadline (``--timeout``, spent only
when the answer never comes), never for a fixed time: the robot discovered and matched, and its
odometry reaching the suite before the slices whose odometry is checked.
"""

from __future__ import annotations

import argparse
import math
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass

import rclpy
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import Twist, Vector3
from nav_msgs.msg import Odometry
from rcl_interfaces.srv import GetParameters
from rclpy.context import Context
from rclpy.executors import SingleThreadedExecutor
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from sensor_msgs.msg import JointState
from std_msgs.msg import String
from tf2_msgs.msg import TFMessage

from freegait_msgs import contract
from freegait_msgs.description import JOINT_NAMES, DescriptionError, Legs
from freegait_msgs.msg import Experience, LegStates, Reward, StepCommand
from freegait_msgs.robot import TRIPODS, is_stable

TOPICS_PUBLISHED = {
    contract.LEG_STATES: contract.LATCHED_QOS,
    contract.REWARD: contract.HISTORY_QOS,
    contract.EXPERIENCE: contract.EXPERIENCE_QOS,
    contract.ODOM: contract.STREAM_QOS,
    contract.TF: contract.TF_QOS,
    contract.MARKERS: contract.STREAM_QOS,
    contract.DIAGNOSTICS: contract.STREAM_QOS,
}
TOPICS_SUBSCRIBED = {
    contract.STEP_COMMAND: contract.COMMAND_QOS,
    contract.CMD_VEL: contract.COMMAND_QOS,
}
KEEP_ALL = QoSProfile(
    depth=1000, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.TRANSIENT_LOCAL
)
"""The suite's subscriptions to latched and history topics: every message, none lost."""
KEEP_STREAM = QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE)
"""... and to the volatile ones (odom, tf, diagnostics)."""


@dataclass
class Result:
    check: str
    passed: bool
    detail: str = ""


class Checker(Node):
    """The suite's node: a commander and a watcher of one robot, in the robot's namespace."""

    def __init__(self, **kwargs) -> None:
        super().__init__("freegait_conformance", **kwargs)
        self.states: dict[int, LegStates] = {}
        self.rewards: dict[int, Reward] = {}
        self.experience: dict[int, Experience] = {}
        self.odom: list[Odometry] = []
        self.tf: list[TFMessage] = []
        self.counters: dict[str, int] = {}
        self.cmd = self.create_publisher(StepCommand, contract.STEP_COMMAND, contract.HISTORY_QOS)
        self.vel = self.create_publisher(Twist, contract.CMD_VEL, contract.COMMAND_QOS)
        self.create_subscription(LegStates, contract.LEG_STATES, self.on_states, KEEP_ALL)
        self.create_subscription(Reward, contract.REWARD, self.on_reward, KEEP_ALL)
        self.create_subscription(
            Experience, contract.EXPERIENCE, lambda m: self.experience.setdefault(m.slice, m),
            KEEP_ALL,
        )  # fmt: skip
        self.create_subscription(Odometry, contract.ODOM, self.odom.append, KEEP_STREAM)
        self.create_subscription(TFMessage, contract.TF, self.tf.append, KEEP_STREAM)
        self.create_subscription(DiagnosticArray, contract.DIAGNOSTICS, self.on_diag, KEEP_STREAM)
        self.description: str | None = None
        self.joints: list[JointState] = []
        self.create_subscription(String, contract.ROBOT_DESCRIPTION, self.on_description,
                                 contract.LATCHED_QOS)  # fmt: skip
        self.create_subscription(JointState, contract.JOINT_STATES, self.joints.append, KEEP_STREAM)

    def on_description(self, msg: String) -> None:
        self.description = msg.data

    def on_states(self, msg: LegStates) -> None:
        self.states.setdefault(msg.slice, msg)

    def on_reward(self, msg: Reward) -> None:
        self.rewards.setdefault(msg.slice, msg)

    def on_diag(self, msg: DiagnosticArray) -> None:
        for status in msg.status:
            if status.name.endswith(contract.ROBOT_STATUS):
                # the interlock's counters; a physical robot adds figures of its own (floats)
                self.counters = {
                    kv.key: int(kv.value) for kv in status.values if kv.value.isdigit()
                }


class Suite:
    """The checks, in order, against the robot in ``namespace``."""

    def __init__(self, namespace: str, domain: int | None, timeout: float) -> None:
        self.timeout = timeout
        self.context = Context()
        rclpy.init(context=self.context, domain_id=domain)
        self.executor = SingleThreadedExecutor(context=self.context)
        self.node = Checker(context=self.context, namespace=namespace)
        self.executor.add_node(self.node)
        self.results: list[Result] = []
        self.robot: tuple[str, str] | None = None
        self.mode = "lockstep"

    def close(self) -> None:
        self.executor.remove_node(self.node)
        self.node.destroy_node()
        self.executor.shutdown()
        rclpy.try_shutdown(context=self.context)

    def spin_until(self, predicate: Callable[[], bool], timeout: float | None = None) -> bool:
        deadline = time.monotonic() + (self.timeout if timeout is None else timeout)
        while not predicate():
            if time.monotonic() > deadline:
                return False
            self.executor.spin_once(timeout_sec=0.02)
        return True

    def record(self, check: str, passed: bool, detail: str = "") -> bool:
        self.results.append(Result(check, bool(passed), detail))
        return bool(passed)

    # -- the checks ---------------------------------------------------------------------------

    def find_robot(self) -> bool:
        n = self.node

        def robots():
            infos = n.get_publishers_info_by_topic(self._name(contract.LEG_STATES))
            return [i for i in infos if i.node_name != "_NODE_NAME_UNKNOWN_"]

        if not self.spin_until(lambda: bool(robots())):
            return self.record("a robot publishes leg states", False, "no publisher")
        info = robots()[0]
        self.robot = (info.node_name, info.node_namespace)
        client = n.create_client(
            GetParameters, f"{info.node_namespace.rstrip('/')}/{info.node_name}/get_parameters"
        )
        if client.wait_for_service(timeout_sec=self.timeout):
            future = client.call_async(GetParameters.Request(names=["mode"]))
            self.spin_until(future.done)
            if future.done() and future.result().values:
                self.mode = future.result().values[0].string_value or "lockstep"
        n.destroy_client(client)
        return self.record("a robot publishes leg states", True, f"{info.node_name}, {self.mode}")

    def qos(self) -> None:
        n = self.node
        for topic, want in TOPICS_PUBLISHED.items():
            self.spin_until(lambda t=topic: self._endpoint(n.get_publishers_info_by_topic, t))
            self._check_qos(
                topic, want, self._endpoint(n.get_publishers_info_by_topic, topic), "published"
            )
        for topic, want in TOPICS_SUBSCRIBED.items():
            self.spin_until(
                lambda t=topic: self._endpoint(n.get_subscriptions_info_by_topic, t),
            )
            self._check_qos(
                topic, want, self._endpoint(n.get_subscriptions_info_by_topic, topic), "subscribed"
            )

    def latched(self) -> None:
        late = Node(
            "freegait_conformance_late", context=self.context, namespace=self.node.get_namespace()
        )
        got: list[LegStates] = []
        late.create_subscription(LegStates, contract.LEG_STATES, got.append, contract.LATCHED_QOS)
        self.executor.add_node(late)
        ok = self.spin_until(lambda: bool(got))
        self.executor.remove_node(late)
        late.destroy_node()
        self.record(
            "leg states are latched for a late joiner", ok, f"slice {got[0].slice}" if got else ""
        )

    def lockstep(self) -> None:
        n = self.node
        if not self.spin_until(
            lambda: n.states and n.cmd.get_subscription_count() > 0 and n.counters
        ):
            self.record(
                "lockstep: the robot answers",
                False,
                "no leg states, command subscriber or diagnostics",
            )
            return
        if not self._streams_reach_us():
            self.record(
                "odometry and tf reach a subscriber", False, "none came for any slice driven"
            )
            return
        start = max(n.states)
        slices = list(range(start, start + 10))
        for k in slices:
            n.cmd.publish(StepCommand(slice=k, up=_tripod(k), strategy="conformance"))
            if not self.spin_until(lambda k=k: k in n.rewards and k + 1 in n.states):
                break
        ok = all(k in n.rewards and k + 1 in n.states for k in slices)
        extra = sorted(set(n.rewards) - set(slices) - set(range(start)))
        self.record(
            "lockstep: one reward per executed slice, then the next state",
            ok and not extra,
            f"slices {start}..{start + 9}" + (f", unasked rewards {extra}" if extra else ""),
        )
        got = self.spin_until(lambda: all(k in n.experience for k in slices))
        same = got and all(
            n.experience[k].state == n.states[k]
            and n.experience[k].reward == n.rewards[k]
            and n.experience[k].next_state == n.states[k + 1]
            for k in slices
        )
        self.record(
            "lockstep: each executed slice's experience is its leg states, reward and next states",
            same,
            f"slices {start}..{start + 9}" + ("" if got else ": not every experience came"),
        )
        self._frames(slices)
        current = max(n.states)
        before = dict(n.counters)
        n.cmd.publish(StepCommand(slice=current + 5, up=_tripod(current), strategy="conformance"))
        counted = self.spin_until(
            lambda: n.counters.get("wrong_slice", 0) > before.get("wrong_slice", 0),
        )
        self.record(
            "a command for another slice is ignored and counted",
            counted and current not in n.rewards and max(n.states) == current,
        )
        before = dict(n.counters)
        lifted = list(n.states[current].lifted)
        n.cmd.publish(
            StepCommand(
                slice=current, up=[True, True, False, False, False, False], strategy="conformance"
            )
        )
        got = self.spin_until(lambda: current in n.rewards and current + 1 in n.states)
        reward = n.rewards.get(current)
        refused = got and reward.held and reward.advance == 0.0 and not any(reward.executed)
        refused = refused and list(n.states[current + 1].lifted) == lifted
        self.spin_until(
            lambda: n.counters.get("rejected_unstable", 0) > before.get("rejected_unstable", 0),
        )
        counted = n.counters.get("rejected_unstable", 0) > before.get("rejected_unstable", 0)
        self.record(
            "an unstable command is refused, counted, and the robot holds", refused and counted
        )
        current += 1
        before = dict(n.counters)
        heading = n.states[current].heading
        n.vel.publish(Twist(linear=Vector3(x=math.nan, y=0.0)))
        counted = self.spin_until(
            lambda: n.counters.get("bad_cmd_vel", 0) > before.get("bad_cmd_vel", 0),
        )
        n.cmd.publish(StepCommand(slice=current, up=_tripod(current), strategy="conformance"))
        self.spin_until(lambda: current + 1 in n.states)
        kept = current + 1 in n.states and n.states[current + 1].heading == heading
        self.record("a NaN cmd_vel is refused, counted, and the heading kept", counted and kept)
        stable = all(is_stable(s.lifted) for s in n.states.values())
        self.record("every state obeys the stability rule", stable, f"{len(n.states)} states")

    def realtime(self) -> None:
        n = self.node
        if not self.spin_until(lambda: len(n.rewards) >= 3 and n.counters):
            self.record("realtime: slices run at the robot's rate", False)
            return
        first = max(n.rewards)
        before = n.counters.get("missed_slices", 0)
        self.spin_until(lambda: max(n.rewards) >= first + 3)
        held = all(
            n.rewards[k].held for k in range(first + 1, max(n.rewards) + 1) if k in n.rewards
        )
        self.spin_until(lambda: n.counters.get("missed_slices", 0) >= before + 3)
        self.record(
            "realtime: slices without a command are missed, counted and held",
            held and n.counters.get("missed_slices", 0) >= before + 3,
        )

    def joints(self) -> None:
        n = self.node
        if not self.spin_until(lambda: n.description is not None):
            self.record("robot_description: the robot's URDF, latched", False, "none came")
        else:
            try:
                legs = Legs(n.description)
                ok, detail = legs.base == "base_link", f"rooted at {legs.base}"
            except DescriptionError as exc:
                ok, detail = False, str(exc)
            self.record("robot_description: a URDF of the joint convention, latched", ok, detail)
        if self.mode == "lockstep" and not n.joints:  # a kinematic robot's come with its slices
            k = max(n.states)
            n.cmd.publish(StepCommand(slice=k, up=_tripod(k), strategy="conformance"))
        if not self.spin_until(lambda: bool(n.joints)):
            self.record("joint_states: the description's 18 joints", False, "none came")
            return
        named = all(list(m.name) == list(JOINT_NAMES) and len(m.position) == 18 for m in n.joints)
        finite = all(math.isfinite(p) for m in n.joints for p in m.position)
        self.record("joint_states: the description's 18 joints", named and finite,
                    f"{len(n.joints)} messages")  # fmt: skip

    def run(self) -> list[Result]:
        if self.find_robot():
            self.qos()
            self.latched()
            self.lockstep() if self.mode == "lockstep" else self.realtime()
            self.joints()
        return self.results

    # -- helpers ------------------------------------------------------------------------------

    def _name(self, topic: str) -> str:
        return self.node.resolve_topic_name(topic)

    def _endpoint(self, query, topic: str):
        """The robot's endpoint on ``topic`` (None if it has none)."""
        return next(
            (i for i in query(self._name(topic)) if (i.node_name, i.node_namespace) == self.robot),
            None,
        )

    def _check_qos(self, topic: str, want: QoSProfile, info, side: str) -> None:
        """Reliability and durability (DDS discovery does not carry the history depth; the
        latched check covers what depth 1 of the leg states is for)."""
        if info is None:
            self.record(f"{side} {topic}", False, "no endpoint")
            return
        got = info.qos_profile
        ok = got.reliability == want.reliability and got.durability == want.durability
        detail = f"{got.reliability.name.lower()}, {got.durability.name.lower()}"
        self.record(f"{side} {topic} with the contract's QoS", ok, detail)

    def _streams_reach_us(self) -> bool:
        """Drive slices until the robot's odometry and tf have reached the suite, proof that the
        robot's publishers have matched its subscriptions: the robot publishes them only to
        subscribers it has matched, and what it published before is not for us (volatile)."""
        n = self.node
        deadline = time.monotonic() + self.timeout
        while not (n.odom and n.tf):
            k = max(n.states)
            n.cmd.publish(StepCommand(slice=k, up=_tripod(k), strategy="conformance"))
            answered = self.spin_until(lambda k=k: k in n.rewards and k + 1 in n.states)
            if not answered or time.monotonic() > deadline:
                return False
            self.spin_until(lambda: bool(n.odom and n.tf), 0.5)
        return True

    def _frames(self, slices: list[int]) -> None:
        """Odometry and tf of the checked slices, for consistency: a reader may miss messages of
        both (``contract.MAY_MISS``), so each that came must be right (frames, the stamp of the
        leg states it went out with, tf at the odometry's pose), and at least one must come."""
        n = self.node
        stamps = {_stamp(r) for k, r in n.rewards.items() if k in slices}
        self.spin_until(lambda: stamps <= {_stamp(o) for o in n.odom})
        # each odometry goes out with the leg states that open a slice, stamped like them: for
        # every slice executed, like its reward; the robot's first one has no reward before it
        opened = {_stamp(s) for s in n.states.values()}
        unmatched = [o for o in n.odom if _stamp(o) not in opened]
        odom = [o for o in n.odom if _stamp(o) in stamps]
        tf = [t for m in n.tf for t in m.transforms]
        frames = all(o.header.frame_id == "odom" and o.child_frame_id == "base_link" for o in odom)
        frames &= all(t.header.frame_id == "odom" and t.child_frame_id == "base_link" for t in tf)
        same = {_stamp(t): t.transform.translation for t in tf}
        pairs = [(o, same[_stamp(o)]) for o in odom if _stamp(o) in same]
        matches = all(
            math.isclose(p.x, o.pose.pose.position.x) and math.isclose(p.y, o.pose.pose.position.y)
            for o, p in pairs
        )
        self.record(
            "odometry and tf: odom -> base_link, stamped like the slice's reward",
            bool(pairs) and frames and matches and not unmatched,
            f"{len(odom)} of {len(slices)} slices (a reader may miss some)"
            + (f", {len(unmatched)} stamped like no leg states" if unmatched else ""),
        )


def _stamp(msg) -> tuple[int, int]:
    return msg.header.stamp.sec, msg.header.stamp.nanosec


def _tripod(slice_: int) -> list[bool]:
    return [leg in TRIPODS[slice_ % 2] for leg in range(1, 7)]


def run_suite(
    namespace: str = "/", domain: int | None = None, timeout: float = 20.0
) -> list[Result]:
    """Every check against the robot in ``namespace``."""
    suite = Suite(namespace, domain, timeout)
    try:
        return suite.run()
    finally:
        suite.close()


def restart_starts_at_zero(states: list[LegStates]) -> bool:
    """The check of a restart, for whoever restarted the robot: the leg states seen after it
    start at slice 0 (a new run)."""
    return bool(states) and min(s.slice for s in states) == 0


def table(results: list[Result]) -> str:
    lines = ["| check | result | detail |", "| --- | --- | --- |"]
    lines += [f"| {r.check} | {'pass' if r.passed else 'FAIL'} | {r.detail} |" for r in results]
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="conformance", description=__doc__.split("\n\n")[0])
    parser.add_argument("--namespace", default="/", help="the robot's namespace")
    parser.add_argument(
        "--timeout", type=float, default=20.0, help="seconds to wait for each answer"
    )
    args, _ = parser.parse_known_args(argv)
    results = run_suite(args.namespace, None, args.timeout)
    print(table(results))
    return 0 if results and all(r.passed for r in results) else 1


if __name__ == "__main__":
    sys.exit(main())
