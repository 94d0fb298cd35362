"""The heading teleop's key handling and the status line (no ROS graph needed)."""

import math

import pytest

from freegait_gait.status import status_line
from freegait_gait.teleop import next_command, twist
from freegait_msgs.msg import GaitState, LegStates


@pytest.mark.parametrize(
    ("command", "key", "expected"),
    [
        ((0.0, 0), "a", (15.0, 0)),
        ((0.0, 0), "d", (-15.0, 0)),
        ((175.0, 0), "a", (-170.0, 0)),  # wraps to [-180, 180)
        ((None, 0), "a", (15.0, 0)),  # a heading from stand starts from straight ahead
        ((90.0, 0), "w", (0.0, 0)),
        ((90.0, 0), "s", (None, 0)),
        ((90.0, 0), "j", (None, 1)),  # turn in place, left
        ((90.0, 0), "l", (None, -1)),
        ((90.0, 0), "u", (90.0, 1)),  # the heading, in an arc to the left
        ((None, 1), "o", (0.0, -1)),  # from a turn in place: straight ahead, arcing right
        ((90.0, 1), "a", (105.0, 0)),  # a new heading walks straight
        ((90.0, -1), "x", (90.0, -1)),  # other keys change nothing
    ],
)
def test_keys(command, key, expected):
    assert next_command(*command, key, 15.0) == expected


def test_twist_direction_turn_and_stand():
    msg = twist(90.0, 0.1)
    assert (msg.linear.x, msg.linear.y, msg.angular.z) == pytest.approx((0.0, 0.1, 0.0))
    in_place = twist(None, 0.1, -0.2)
    assert (in_place.linear.x, in_place.linear.y, in_place.angular.z) == (0.0, 0.0, -0.2)
    stand = twist(None, 0.1)
    assert (stand.linear.x, stand.linear.y, stand.angular.z) == (0.0, 0.0, 0.0)


def test_status_line():
    state = LegStates(
        slice=412, heading=math.pi / 2, lifted=[True, False, False, True, True, False]
    )
    gait = GaitState(ccn=3, strategy="ccn")
    line = status_line(state, gait, 18.3124, 0.054)
    assert line.split() == (
        "slice 412 heading +90 deg CCN 3 ccn up 1,4,5 advance 54.0 mm total 18.312 m".split()
    )
    assert "heading stand" in status_line(LegStates(standing=True), None, 0.0, 0.0)
    turning = status_line(LegStates(heading=0.0, turn=-2.0), None, 0.0, 0.0)
    assert "heading +0 deg turn -2.0 rad/m" in " ".join(turning.split())
