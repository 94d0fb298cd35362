"""The heading teleop's key handling and the status line (no ROS graph needed)."""

import math

import pytest

from freegait_gait.status import status_line
from freegait_gait.teleop import next_heading, twist
from freegait_msgs.msg import GaitState, LegStates


@pytest.mark.parametrize(
    ("heading", "key", "expected"),
    [
        (0.0, "a", 15.0),
        (0.0, "d", -15.0),
        (175.0, "a", -170.0),  # wraps to [-180, 180)
        (None, "a", 15.0),  # turning from stand starts from straight ahead
        (90.0, "w", 0.0),
        (90.0, "s", None),
        (90.0, "x", 90.0),  # other keys change nothing
    ],
)
def test_keys(heading, key, expected):
    assert next_heading(heading, key, 15.0) == expected


def test_twist_direction_and_stand():
    msg = twist(90.0, 0.1)
    assert (msg.linear.x, msg.linear.y) == pytest.approx((0.0, 0.1))
    stand = twist(None, 0.1)
    assert (stand.linear.x, stand.linear.y) == (0.0, 0.0)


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
