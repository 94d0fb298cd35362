"""Gait state, CCN and allowed legs on hand-worked cases, including the paper's examples."""

import itertools

import pytest

from freegait_gait.rules import allowed, ccn, relations, state_string
from freegait_msgs.robot import is_stable


def legs(mask):
    return [leg for leg in range(1, 7) if mask[leg - 1]]


def margins_for(order):
    """Rear margins that make the legs of ``order`` nearest-first: order[0] nearest its border."""
    m = [0.0] * 6
    for rank, leg in enumerate(order):
        m[leg - 1] = 0.01 * (rank + 1)
    return m


@pytest.mark.parametrize(
    ("rels", "expected_ccn", "expected_legs"),
    [
        ("><<><>", 3, [3, 6]),  # the paper's 1>2<4<6>5<3>1: legs 3 and 6 may step
        ("<><><>", 3, [2, 3, 6]),  # the paper's <><><>: legs 2, 6 and 3 may step
        ("><><><", 3, [1, 4, 5]),  # the other tripod
        (">><<><", 3, [1, 5]),  # 1>2>4<6<5>3<1
        ("<<><>>", 3, [4, 5]),  # 1<2<4>6<5>3>1
        ("<<<>>>", 3, [6]),
        (">>><<<", 3, [1]),
        ("<><>>>", 2, [2, 6]),
        ("<>>>>>", 1, [2]),
    ],
)
def test_ccn_and_allowed_legs(rels, expected_ccn, expected_legs):
    assert ccn(rels) == expected_ccn
    assert legs(allowed(rels)) == expected_legs


def test_relations_from_rear_margins_paper_example():
    # 1>2<4<6>5<3>1: 2 nearer than 1? no (1>2 means 1 nearer), 4 nearer than 2, 6 nearer than 4,
    # 6 nearer than 5, 3 nearer than 5, 3 nearer than 1. Order nearest-first: 6, 3, 4, 1, 2, 5
    # gives 1(4th)>2(5th), 2<4(3rd), 4<6(1st), 6>5(6th), 5<3(2nd), 3>1.
    rels = relations(margins_for([6, 3, 4, 1, 2, 5]))
    assert rels == "><<><>" and state_string(rels) == "1>2<4<6>5<3>1"


def test_equal_margins_break_ties_by_leg_number():
    assert relations([0.03] * 6) == ">>><<<"
    assert legs(allowed(">>><<<")) == [1]


def test_allowed_legs_always_obey_the_stability_rule():
    for symbols in itertools.product("<>", repeat=6):
        assert is_stable(allowed("".join(symbols)))
