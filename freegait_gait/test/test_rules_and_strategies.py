"""Gait state, CCN, allowed legs and the hand-coded strategies on hand-worked cases, including
the paper's examples (pure: no simulator)."""

import itertools

import pytest

from freegait_gait.rules import allowed, apply, ccn, relations, rewrite_towards_ccn3, state_string
from freegait_gait.strategies import STRATEGIES, Basic, CcnRecovery, Tripod
from freegait_msgs.robot import is_stable

DOWN = [False] * 6


def legs(mask):
    return [leg for leg in range(1, 7) if mask[leg - 1]]


def margins_for(order):
    """Rear margins that make the legs of ``order`` nearest-first."""
    m = [0.0] * 6
    for rank, leg in enumerate(order):
        m[leg - 1] = 0.01 * (rank + 1)
    return m


def test_rewrite_raises_ccn_with_the_first_double_greater():
    # ">><><>" (CCN 2): relations 0, 1, 2 read ">><", so relation 1 becomes '<': "><<><>"
    overrides = rewrite_towards_ccn3(">><><>", {})
    assert overrides == {1: "<"} and apply(">><><>", overrides) == "><<><>"


def test_rewrite_lowers_ccn_with_the_first_greater_double_less():
    # "<<<><>" (CCN 4): relations 5, 0, 1 read "><<", so relation 0 becomes '>': ">><><>"
    overrides = rewrite_towards_ccn3("<<<><>", {})
    assert overrides == {0: ">"} and ccn(apply("<<<><>", overrides)) == 3


def test_rewrite_keeps_remembered_symbols_and_stops_at_ccn3():
    assert rewrite_towards_ccn3("<><><>", {}) == {}
    assert rewrite_towards_ccn3(">><><>", {1: "<"}) == {1: "<"}  # already CCN 3 virtually


def test_basic_on_the_papers_example():
    # 1>2<4<6>5<3>1 (nearest-first 6, 3, 4, 1, 2, 5): legs 3 and 6 step
    decision = Basic().decide(0, DOWN, margins_for([6, 3, 4, 1, 2, 5]))
    assert decision.relations == "><<><>" and legs(decision.up) == [3, 6]
    assert decision.virtual == ""


def test_a_lifted_leg_always_descends_even_when_it_is_the_most_urgent():
    lifted = [True, False, False, True, True, False]  # tripod 1, 4, 5 in the air
    margins = margins_for([1, 4, 5, 2, 3, 6])  # after a heading change they are the nearest
    for name, cls in STRATEGIES.items():
        decision = cls().decide(1 if name == "tripod" else 0, lifted, margins)
        assert not any(u and lift for u, lift in zip(decision.up, lifted, strict=True)), name


def test_tripod_alternates_whatever_the_state():
    assert legs(Tripod().decide(0, DOWN, [0.03] * 6).up) == [1, 4, 5]
    assert legs(Tripod().decide(7, DOWN, [0.03] * 6).up) == [2, 3, 6]


def test_ccn_recovery_acts_through_a_remembered_relation():
    # Real 1<2>4<6>5>3>1 ("<><>>>", CCN 2): the rewrite of relation 5 (3-1, '>' -> '<') changes
    # nothing now (legs 2, 6 step in both); remembered, it lets leg 1 step in the next slice, where
    # the basic rule would not.
    ccn_strategy = CcnRecovery()
    first = ccn_strategy.decide(0, DOWN, margins_for([6, 2, 5, 3, 1, 4]))
    assert first.relations == "<><>>>" and first.virtual == "<><>><"
    assert legs(first.up) == legs(Basic().decide(0, DOWN, margins_for([6, 2, 5, 3, 1, 4])).up)
    # next slice: 2 and 6 just stepped (in the air, far from their borders): real "><><>>"
    after = margins_for([5, 3, 1, 4, 2, 6])
    lifted = [False, True, False, False, False, True]
    basic = Basic().decide(1, lifted, after)
    second = ccn_strategy.decide(1, lifted, after)
    assert basic.relations == second.relations == "><><>>"
    assert legs(basic.up) == [4, 5]
    assert second.virtual == "><><><" and legs(second.up) == [1, 4, 5]


def test_ccn_recovery_drops_virtual_relations_once_the_real_state_has_ccn3():
    strategy = CcnRecovery()
    strategy.decide(0, DOWN, margins_for([6, 2, 5, 3, 1, 4]))
    assert strategy.overrides
    decision = strategy.decide(1, DOWN, margins_for([6, 3, 4, 1, 2, 5]))  # "><<><>", CCN 3
    assert strategy.overrides == {} and decision.virtual == ""


@pytest.mark.parametrize("name", sorted(STRATEGIES))
def test_strategies_are_registered_by_name(name):
    assert STRATEGIES[name].name == name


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
