"""What makes a message usable (freegait_msgs.checks): every kind of bad input named."""

from __future__ import annotations

import math

import pytest

from freegait_msgs import checks
from freegait_msgs.msg import LegStates, Reward, RuleSet, StepCommand

GOOD_STATES = dict(
    slice=3, heading=0.5, turn=0.0, lifted=[True, False, False, True, True, False],
    foot_x=[0.1, 0.1, 0.0, 0.0, -0.1, -0.1], foot_y=[0.08, -0.08] * 3, rear_margin=[0.02] * 6,
)  # fmt: skip


@pytest.mark.parametrize(
    ("change", "reason"),
    [
        ({}, None),
        ({"heading": math.nan}, "not finite"),
        ({"turn": math.inf}, "not finite"),
        ({"foot_x": [math.nan] + [0.0] * 5}, "foot positions"),
        ({"foot_y": [1e6] * 6}, "foot positions"),
        ({"rear_margin": [-0.01] + [0.02] * 5}, "rear margins"),
        ({"rear_margin": [math.inf] * 6}, "rear margins"),
        ({"lifted": [True, True, False, False, False, False]}, "neighbours [(1, 2)] both up"),
    ],
)
def test_leg_states(change, reason):
    got = checks.leg_states(LegStates(**(GOOD_STATES | change)))
    assert got == reason if reason is None else reason in got


@pytest.mark.parametrize(
    ("change", "reason"),
    [
        ({}, None),
        ({"advance": math.nan}, "out of [0"),
        ({"advance": -0.001}, "out of [0"),
        ({"unblocked_advance": 2.0}, "out of [0"),
        ({"held": True}, "held, yet"),
        ({"executed": [False, True, False, True, False, False]}, "neighbours [(2, 4)]"),
    ],
)
def test_reward(change, reason):
    good = dict(slice=3, advance=0.02, unblocked_advance=0.03, executed=[True] + [False] * 5)
    got = checks.reward(Reward(**(good | change)))
    assert got == reason if reason is None else reason in got


def test_a_held_reward_executed_nothing():
    assert checks.reward(Reward(slice=3, held=True)) is None


def test_step_command():
    assert checks.step_command(StepCommand(strategy="ccn")) is None
    assert "characters" in checks.step_command(StepCommand(strategy="x" * 65))


def rule(**change) -> dict:
    return dict(ids=5, view_mask=3, view_values=1, command_mask=2, command_values=2, q=0.04,
                e=0.01, confidence_index=3, updates=4) | change  # fmt: skip


def rule_set(rules, **change) -> RuleSet:
    """A RuleSet of ``rules`` (one dict of fields each), its arrays filled rule by rule."""
    arrays = {field: [r[field] for r in rules] for field in rule()}
    good = dict(slice=9, snapshot=False, removed_ids=[7], empty_rule_error=0.01, beta=0.8,
                eta=7.0, features="paper")  # fmt: skip
    return RuleSet(**(arrays | good | change))


@pytest.mark.parametrize(
    ("msg", "reason"),
    [
        (rule_set([rule()]), None),
        (rule_set([rule(view_mask=1 << 12)]), "beyond its field"),
        (rule_set([rule(view_mask=1 << 12, view_values=0)], features="margins"), None),
        (rule_set([rule(view_mask=1 << 24)], features="margins"), "beyond its field"),
        (rule_set([rule()], features="feet"), "unknown features 'feet'"),
        (rule_set([rule(command_mask=1 << 6)]), "beyond its field"),
        (rule_set([rule(view_values=4)]), "outside its mask"),
        (rule_set([rule(q=math.nan)]), "rule 5: q or e not finite"),
        (rule_set([rule(), rule(ids=6, e=-1.0)]), "rule 6: q or e not finite, or e negative"),
        (rule_set([rule(confidence_index=-1)]), "negative confidence"),
        (rule_set([rule(), rule()]), "rule ids not ascending (or duplicated)"),
        (rule_set([rule(ids=6), rule(ids=5)]), "rule ids not ascending"),
        (rule_set([rule(), rule(ids=6)], q=[0.04]), "different lengths"),
        (rule_set([rule()], robots=["robot1", "robot2"], robots_next=[4, 0]), None),
        (rule_set([rule()], robots=["robot1", "robot2"], robots_next=[4]), "2 robots but 1 next"),
        (rule_set([rule()], beta=1.0), "beta"),
        (rule_set([rule()], empty_rule_error=math.inf), "empty rule error"),
        (rule_set([rule()], support=math.nan), "support nan out of"),
        (rule_set([rule()], support=1.5), "support 1.5 out of"),
        (rule_set([rule()], removed_ids=list(range(checks.MAX_RULES + 1))), "too many"),
        (rule_set([rule()], removed_ids=[0]), "removing the empty rule"),
        (rule_set([rule()], snapshot=True, removed_ids=[]), "without the empty rule"),
        (
            rule_set(
                [rule(ids=0, view_mask=0, view_values=0, command_mask=0, command_values=0)],
                snapshot=True,
                removed_ids=[],
            ),
            None,
        ),  # fmt: skip
        (
            rule_set(
                [rule(ids=0, view_mask=0, view_values=0, command_mask=0, command_values=0)],
                snapshot=True,
            ),
            "snapshot with removed ids",
        ),  # fmt: skip
    ],
)
def test_rule_set(msg, reason):
    got = checks.rule_set(msg)
    assert got == reason if reason is None else reason in got


def test_the_input_guard_warns_for_each_topic_and_counts_every_drop():
    from freegait_msgs.node_main import InputGuard

    class Recorder:  # stands in for a node: InputGuard only asks it for its logger
        def __init__(self) -> None:
            self.lines: list[str] = []

        def get_logger(self):
            return self

        def warn(self, line: str) -> None:
            self.lines.append(line)

    node = Recorder()
    guard = InputGuard(node)
    for _ in range(50):  # a flood on one topic...
        guard.drop("freegait/reward", "not finite")
    guard.drop("freegait/rules", "ids not unique")  # ...does not silence another
    assert guard.counts == {"dropped freegait/reward": 50, "dropped freegait/rules": 1}
    assert node.lines == [
        "dropped a message on freegait/reward: not finite (1 so far)",
        "dropped a message on freegait/rules: ids not unique (1 so far)",
    ]
