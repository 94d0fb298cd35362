"""The walking graph over DDS: the real sim and gait nodes, a teleop-like test node."""

from __future__ import annotations

import contextlib
import math

import numpy as np
import pytest
import rclpy
from conftest import Driver
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import Twist, Vector3
from rclpy.context import Context
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.qos import QoSProfile, ReliabilityPolicy
from std_msgs.msg import String

from freegait_gait.node import DIAGNOSTIC_NAME, GaitNode
from freegait_msgs.contract import DIAGNOSTICS, LATCHED_QOS, LEG_STATES, RULES, STREAM_QOS
from freegait_msgs.msg import LegStates
from freegait_msgs.robot import is_stable
from freegait_sim.node import SimNode


def heading_twist(deg: float) -> Twist:
    rad = math.radians(deg)
    return Twist(linear=Vector3(x=0.1 * math.cos(rad), y=0.1 * math.sin(rad)))


def test_odometry_follows_teleop_heading_changes(graph):
    graph.add(SimNode, parameter_overrides=[Parameter("initial_posture", value="random")])
    graph.add(GaitNode)
    teleop = graph.add(Driver)
    graph.spin_until(lambda: teleop.vel.get_subscription_count() > 0 and teleop.states)
    for deg in (90.0, -135.0, 10.0):
        teleop.vel.publish(heading_twist(deg))
        target = math.radians(deg)
        graph.spin_until(
            lambda t=target: any(
                s.heading == pytest.approx(t) for s in list(teleop.states.values())[-3:]
            )
        )
        first = min(k for k, s in teleop.states.items() if s.heading == pytest.approx(target))
        graph.spin_until(lambda f=first: teleop.executed(f + 39))
        # from the first slice with the new heading on, the body moves along it, slice by slice
        start = teleop.odom_at(teleop.rewards[first - 1]).pose.pose.position
        end = teleop.odom_at(teleop.rewards[first + 39]).pose.pose.position
        travelled = np.array([end.x - start.x, end.y - start.y])
        advance = sum(teleop.rewards[k].advance for k in range(first, first + 40))
        assert advance > 40 * 0.02  # keeps walking at a tripod-like pace
        assert travelled == pytest.approx(advance * np.array([math.cos(target), math.sin(target)]))
    # the gait node reported every decision it made, each obeying the stability rule
    assert all(is_stable(s.lifted) for s in teleop.states.values())
    assert {g.strategy for g in teleop.gait.values()} == {"ccn"}


def test_strategy_changes_while_running_and_unknown_names_are_refused(graph):
    graph.add(SimNode)
    gait = graph.add(GaitNode)
    watch = graph.add(Driver)
    graph.spin_until(lambda: len(watch.gait) > 5)
    result = gait.set_parameters([Parameter("strategy", value="no_such_gait")])[0]
    assert not result.successful and "unknown strategy" in result.reason
    assert gait.get_parameter("strategy").value == "ccn"
    assert gait.set_parameters([Parameter("strategy", value="tripod")])[0].successful
    switched = max(watch.gait) + 1
    graph.spin_until(lambda: switched + 10 in watch.gait)
    later = [watch.gait[k] for k in range(switched + 1, switched + 10)]
    assert {g.strategy for g in later} == {"tripod"}
    for g in later:  # the tripod: {1, 4, 5} on even slices, {2, 3, 6} on odd ones
        assert list(g.allowed) == [
            leg in ((1, 4, 5), (2, 3, 6))[g.slice % 2] for leg in range(1, 7)
        ]


def test_gait_node_refuses_invalid_leg_states(graph):
    graph.add(GaitNode)
    fake_sim = graph.add(Driver)  # publishes leg states itself and records the commands
    # depth 10 (not the contract's 1): every state must reach the gait node, none overwritten
    qos = QoSProfile(
        depth=10, reliability=LATCHED_QOS.reliability, durability=LATCHED_QOS.durability
    )
    pub = fake_sim.create_publisher(LegStates, LEG_STATES, qos)
    graph.spin_until(lambda: pub.get_subscription_count() > 0)
    margins = [0.01, 0.02, 0.03, 0.04, 0.05, 0.06]
    for slice_, bad in enumerate((math.nan, math.inf, -0.01)):
        pub.publish(LegStates(slice=slice_, rear_margin=[bad, *margins[1:]]))
    pub.publish(LegStates(slice=3, rear_margin=margins))
    graph.spin_until(lambda: fake_sim.commands)
    graph.spin_until(lambda: 3 in fake_sim.gait)
    assert [c.slice for c in fake_sim.commands] == [3]
    assert sorted(fake_sim.gait) == [3]


def _yaw(odom) -> float:
    q = odom.pose.pose.orientation
    return 2.0 * math.atan2(q.z, q.w)


def test_a_yaw_only_cmd_vel_turns_the_robot_in_place(graph):
    """teleop_twist_keyboard's j: angular z only. The robot turns in place: odometry yaw grows by
    each slice's advance times its turn, the body centre stays put, every state is stable."""
    graph.add(SimNode, parameter_overrides=[Parameter("initial_posture", value="random")])
    graph.add(GaitNode)
    teleop = graph.add(Driver)
    graph.spin_until(lambda: teleop.vel.get_subscription_count() > 0 and teleop.states)
    teleop.vel.publish(Twist(angular=Vector3(z=0.5)))
    graph.spin_until(lambda: any(s.turn > 0 for s in list(teleop.states.values())[-3:]))
    first = min(k for k, s in teleop.states.items() if s.turn > 0)
    graph.spin_until(lambda: teleop.executed(first + 40))
    start = teleop.odom_at(teleop.rewards[first - 1])
    yaw, turned = _yaw(start), 0.0
    for k in range(first, first + 41):
        odom = teleop.odom_at(teleop.rewards[k])
        step = (_yaw(odom) - yaw + math.pi) % (2 * math.pi) - math.pi
        assert step == pytest.approx(teleop.rewards[k].advance * teleop.states[k].turn, abs=1e-9)
        assert odom.twist.twist.angular.z == pytest.approx(step / 0.1, abs=1e-6)
        yaw, turned = _yaw(odom), turned + step
        position = odom.pose.pose.position
        assert (position.x, position.y) == pytest.approx(
            (start.pose.pose.position.x, start.pose.pose.position.y), abs=1e-12
        )
    assert turned > 2 * math.pi  # more than a full turn in 41 slices
    assert all(is_stable(s.lifted) for s in teleop.states.values())
    assert not any(r.held for r in teleop.rewards.values())


@contextlib.contextmanager
def own_participant(domain: int, name: str):
    """A node on a context (a DDS participant) of its own in ``domain``."""
    context = Context()
    rclpy.init(context=context, domain_id=domain)
    node = Node(name, context=context)
    try:
        yield node
    finally:
        node.destroy_node()
        rclpy.try_shutdown(context=context)


def test_publishers_whose_messages_cannot_arrive_are_warned_of_once_and_counted(graph):
    """The nodes' subscriptions have no QoS event handlers (node_main.QUIET_SUBSCRIPTION): the
    node's 1 Hz check finds what rclpy's handlers would have warned of."""
    graph.add(GaitNode)
    sim = graph.add(SimNode)
    foreign = graph.add(lambda **kw: Node("foreign", **kw))
    best_effort = QoSProfile(depth=1, reliability=ReliabilityPolicy.BEST_EFFORT)
    foreign.create_publisher(LegStates, LEG_STATES, best_effort)  # the gait takes them reliably
    statuses = []  # the gait node's diagnostics
    foreign.create_subscription(
        DiagnosticArray, DIAGNOSTICS,
        lambda m: statuses.extend(s for s in m.status if s.name == DIAGNOSTIC_NAME), STREAM_QOS,
    )  # fmt: skip
    want = {"incompatible /freegait/leg_states": "1", "incompatible /freegait/rules": "1"}

    def counted(status) -> dict[str, str]:
        return {kv.key: kv.value for kv in status.values if kv.key.startswith("incompatible")}

    # another type: from a participant of its own (DDS refuses two types of a topic in one)
    with own_participant(graph.domain, "stranger") as stranger:
        stranger.create_publisher(String, RULES, STREAM_QOS)
        graph.spin_until(lambda: statuses and counted(statuses[-1]) == want)
        assert "2 inputs dropped" in statuses[-1].message
        # the sim's leg states (LATCHED_QOS, as the contract has them) are not counted
        assert sim.inputs.counts == {}
        # once each: two seconds later the same publishers are not counted again
        seen = len(statuses)
        graph.spin_until(lambda: len(statuses) >= seen + 2)
        assert counted(statuses[-1]) == want
