"""Graph tests in one process: the real sim node and test nodes over DDS (no mocked ROS)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from conftest import Driver
from geometry_msgs.msg import Twist, TwistStamped, Vector3
from rclpy.parameter import Parameter
from visualization_msgs.msg import Marker, MarkerArray

from freegait_msgs.contract import MARKERS, STREAM_QOS
from freegait_msgs.msg import StepCommand
from freegait_sim.hexapod import HexapodParams
from freegait_sim.node import SimNode
from freegait_sim.probe import TripodProbe, tripod_up


def overrides(**params):
    return [Parameter(name, value=value) for name, value in params.items()]


@pytest.fixture
def driven(graph):
    """A sim node with default parameters and a ready test driver."""
    graph.add(SimNode)
    driver = graph.add(Driver)
    graph.spin_until(driver.ready)
    return graph, driver


def test_tripod_in_lockstep_over_dds_odometry_equals_sum_of_rewards(graph):
    graph.add(SimNode)
    probe = graph.add(TripodProbe, parameter_overrides=overrides(slices=20))
    graph.spin_until(lambda: probe.done)
    assert [r.slice for r in probe.rewards] == list(range(20))
    advances = [r.advance for r in probe.rewards]
    # docs/model.md: tripod from the nominal posture, 0.0275920 m, then 1.9 x 0.0279867 m per slice
    assert advances[0] == pytest.approx(0.0275920, abs=1e-7)
    assert advances[1:] == pytest.approx([0.0531747] * 19, abs=1e-7)
    final = probe.final_odom().pose.pose.position
    assert final.x == pytest.approx(sum(advances), abs=1e-12) and final.y == pytest.approx(0.0)


def test_odometry_follows_random_headings_slice_by_slice(graph):
    graph.add(
        SimNode,
        parameter_overrides=overrides(initial_posture="random", heading_mean_slices=4.0, seed=3),
    )
    driver = graph.add(Driver)
    graph.spin_until(driver.ready)
    expected = np.zeros(2)
    for k in range(30):
        heading = driver.states[k].heading
        driver.step(graph, k, tripod_up(k))
        expected += driver.rewards[k].advance * np.array([math.cos(heading), math.sin(heading)])
        odom = driver.odom_at(driver.rewards[k])
        pose, twist = odom.pose.pose.position, odom.twist.twist.linear
        assert [pose.x, pose.y] == pytest.approx(expected, abs=1e-12)
        # twist: this slice's advance over slice_period (0.1 s), along this slice's heading
        speed = driver.rewards[k].advance / 0.1
        assert [twist.x, twist.y] == pytest.approx(
            [speed * math.cos(heading), speed * math.sin(heading)], abs=1e-12
        )
    assert len({round(s.heading, 9) for s in driver.states.values()}) > 2  # headings did change
    assert sum(r.advance for r in driver.rewards.values()) > 0.1


def test_unstable_step_command_is_rejected_counted_and_the_robot_holds(driven):
    graph, driver = driven
    before = driver.states[0]
    after = driver.step(graph, 0, [True, True, False, False, False, False])  # legs 1, 2 neighbours
    assert driver.rewards[0].held and driver.rewards[0].advance == 0.0
    assert not any(after.lifted)
    assert np.array_equal(after.foot_x, before.foot_x)
    assert np.array_equal(after.foot_y, before.foot_y)
    graph.spin_until(lambda: driver.counters.get("rejected_unstable") == 1)
    # the sim goes on: the next (stable) command executes
    assert any(driver.step(graph, 1, tripod_up(1)).lifted)
    assert driver.rewards[1].advance > 0


def test_command_for_another_slice_is_ignored_and_counted(driven):
    graph, driver = driven
    driver.cmd.publish(StepCommand(slice=5, up=tripod_up(5)))
    graph.spin_until(lambda: driver.counters.get("wrong_slice") == 1)
    assert driver.rewards == {} and max(driver.states) == 0
    driver.step(graph, 0, tripod_up(0))
    assert driver.rewards[0].advance == pytest.approx(0.0275920, abs=1e-7)


def test_bad_cmd_vel_is_refused_and_the_last_valid_heading_kept(driven):
    graph, driver = driven
    bad = [(math.nan, 0.0), (0.0, math.inf), (1e6, 0.0)]
    for n, (x, y) in enumerate(bad[:1], start=1):
        driver.vel.publish(Twist(linear=_vec(x, y)))
        graph.spin_until(lambda n=n: driver.counters.get("bad_cmd_vel") == n)
    assert driver.step(graph, 0, tripod_up(0)).heading == 0.0
    driver.vel.publish(Twist(linear=_vec(0.0, 0.5)))
    k = 1
    while driver.states[k].heading != pytest.approx(math.pi / 2):
        assert k < 5, "the valid cmd_vel never took effect"
        driver.step(graph, k, tripod_up(k))
        k += 1
    for n, (x, y) in enumerate(bad, start=2):
        driver.vel.publish(Twist(linear=_vec(x, y)))
        graph.spin_until(lambda n=n: driver.counters.get("bad_cmd_vel") == n)
    for _ in range(2):
        assert driver.step(graph, k, tripod_up(k)).heading == pytest.approx(math.pi / 2)
        k += 1


def test_twist_stamped_behind_a_parameter(graph):
    graph.add(SimNode, parameter_overrides=overrides(cmd_vel_stamped=True))
    driver = graph.add(Driver, twist=TwistStamped)
    graph.spin_until(lambda: driver.ready() and driver.vel.get_subscription_count() > 0)
    msg = TwistStamped()
    msg.twist.linear = _vec(0.0, -1.0)
    driver.vel.publish(msg)
    k = 0
    while driver.states[k].heading != pytest.approx(-math.pi / 2):
        assert k < 5, "TwistStamped cmd_vel never took effect"
        driver.step(graph, k, tripod_up(k))
        k += 1


def test_random_terrain_is_latched_for_late_joiners(graph):
    graph.add(
        SimNode,
        parameter_overrides=overrides(terrain="random", terrain_size=1.0, hole_fraction=0.4),
    )
    driver = graph.add(Driver)  # created after the sim published the terrain
    graph.spin_until(lambda: driver.terrain is not None)
    grid = driver.terrain
    assert (grid.info.width, grid.info.height) == (100, 100)
    assert grid.info.resolution == pytest.approx(0.01)
    assert grid.info.origin.position.x == pytest.approx(-0.5)
    share = np.mean(np.array(grid.data) == 100)
    assert share == pytest.approx(0.4, abs=0.03) and set(np.unique(grid.data)) == {0, 100}


def _vec(x, y):
    return Vector3(x=x, y=y)


def test_realtime_mode_counts_missed_slices_and_holds(graph):
    graph.add(SimNode, parameter_overrides=overrides(mode="realtime", slice_period=0.1))
    driver = graph.add(Driver)
    # matched and a state in: not slice 0's (Driver.ready), which a realtime robot leaves after
    # 0.1 s, sooner than discovery may take
    graph.spin_until(lambda: driver.cmd.get_subscription_count() > 0 and driver.states)
    graph.spin_until(lambda: len(driver.rewards) >= 3)  # no commands sent: every slice missed
    assert all(r.held and r.advance == 0.0 for r in driver.rewards.values())
    graph.spin_until(lambda: driver.counters.get("missed_slices", 0) >= 3)
    # answer each new state with the tripod: slices now execute at the timer's rate
    answered = set()

    def answer_and_check():
        latest = max(driver.states)
        if latest not in answered:
            answered.add(latest)
            driver.cmd.publish(StepCommand(slice=latest, up=tripod_up(latest)))
        return sum(not r.held for r in driver.rewards.values()) >= 3

    graph.spin_until(answer_and_check, timeout=10)
    executed = [r for r in driver.rewards.values() if not r.held]
    assert all(r.advance > 0 for r in executed)


def test_markers_draw_each_legs_own_workspace(driven):
    graph, driver = driven
    seen = []
    driver.create_subscription(MarkerArray, MARKERS, seen.append, STREAM_QOS)
    driver.step(graph, 0, tripod_up(0))
    graph.spin_until(lambda: seen)
    by_ns = {}
    for m in seen[-1].markers:
        by_ns.setdefault(m.ns, []).append(m)
    assert [len(by_ns[ns]) for ns in ("workspaces", "feet", "heading")] == [6, 6, 1]
    workspaces = HexapodParams().workspaces()
    nominal = HexapodParams().nominal_points()
    outlines = {}
    for outline in by_ns["workspaces"]:
        assert outline.type == Marker.LINE_STRIP and outline.header.frame_id == "base_link"
        outlines[outline.id] = np.array([[p.x, p.y] for p in outline.points]) - nominal[outline.id]

    def on_boundary(leg_index, offsets):
        n = workspaces.normalised(np.broadcast_to(offsets, (6, *offsets.shape)))[leg_index]
        return np.einsum("ki,ki->k", n, n) == pytest.approx(np.ones(len(offsets)))

    assert all(on_boundary(i, outlines[i]) for i in range(6))  # each on its own ellipse
    assert on_boundary(1, outlines[0] * [1, -1])  # legs 1 and 2: mirror images
    assert not on_boundary(2, outlines[0])  # legs 1 and 3: another orientation
    lifted = [m for m in by_ns["feet"] if m.pose.position.z > 0]
    assert sorted(m.id + 1 for m in lifted) == [1, 4, 5]
