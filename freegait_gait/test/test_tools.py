"""The heading teleop's key handling, the status line and the fleet benchmark's figures (no ROS
graph needed)."""

import math

import pytest

from freegait_gait.graph_bench import fleet_table, rule_age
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


def test_rule_age_counts_the_slices_the_newest_rules_had_not_learned():
    # two robots; the log missed robot 1's slice 0 (a recorder that matched late)
    log = [(0.0, 0, 0.02, False, 0), (1.0, 1, 0.02, False, 1), (2.0, 0, 0.02, False, 1),
           (3.0, 0, 0.02, False, 2), (4.0, 1, 0.02, False, 2)]  # fmt: skip
    rules = [(1.5, 1), (2.5, 3)]  # increments: 1 slice taken by 1.5 s, 3 by 2.5 s
    # slices executed before each: 0, 1, 3 (robot 1 ran its 0 and 1), 4, 5; taken: 0, 0, 1, 3, 3
    assert rule_age(log, rules).tolist() == [0, 1, 2, 1, 2]


def test_fleet_table_gives_each_robot_counts_medians():
    def run(seconds, slices):
        ages = {"rule_age_median": 2.0, "rule_age_p95": 5.0, "slices_lost": 0, "slices_held": 1}
        return {"slices_per_s": 10.0, "curve": {}, "slices_to_level": slices,
                "seconds_to_level": seconds, **ages}  # fmt: skip

    summaries = {1: [run(30.0, 300), run(40.0, 400), run(None, None)],
                 2: [run(10.0, 200), run(20.0, 400), run(12.0, 240)]}  # fmt: skip
    _, _, one, two = fleet_table(summaries, 0.025)
    # one robot: the run that never reached the level counts as the slowest, the median is 40 s
    assert one.split(" | ")[2:4] == ["2 / 5", "1 / 0, 1 / 0, 1 / 0"]  # age; held / lost
    assert one.split(" | ")[4:] == ["400", "40", "1.00", "30, 40, never |"]
    assert two.split(" | ")[4:] == ["240", "12", "3.33", "10, 20, 12 |"]
