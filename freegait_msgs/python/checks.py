"""What makes a freegait message usable (the topic contract, SPEC §4), checked in one place.

Every node runs what it takes from a topic through these checks and drops what fails them, with a
throttled warning and a counter (``InputGuard`` in ``node_main``), never an exception. Each check
returns None for a usable message, else the reason in a few words. They read only message fields
(the standard library, numpy for the rule arrays, and the stability rule): what a node may
additionally require from the order of slices (duplicates, slices far ahead) it checks itself,
against its own state.
"""

from __future__ import annotations

import math
from collections.abc import Iterable

import numpy as np

from freegait_msgs.robot import unstable_pairs

MAX_POSITION = 10.0
"""A foot farther than this from the body centre [m], or a rear margin longer, is not a robot's."""
MAX_ADVANCE = 1.0
"""An advance of more than this in one slice [m] is not a robot's."""
MAX_STRATEGY = 64
"""Longest strategy name in a StepCommand [characters]."""
MAX_RULES = 100_000
"""Most rules (and removed ids) in one RuleSet message."""
SLICE_WINDOW = 1000
"""A message for a slice more than this many slices ahead of the newest leg states is dropped: the
robot publishes its state before anything of the slice."""

FEATURE_BITS = {"paper": 12, "margins": 24}
"""The learner's feature sets by name (RuleSet.features) and how many bits each has."""
LEG_BITS = 6
RULE_FIELDS = (
    "view_mask", "view_values", "command_mask", "command_values", "q", "e", "confidence_index",
    "updates",
)  # fmt: skip
"""The RuleSet arrays that run beside ``ids``, one entry per rule."""


def _finite(values: Iterable[float]) -> bool:
    return all(math.isfinite(v) for v in values)


def _floats(values) -> list[float]:
    """A message's float array (numpy for fixed sizes) as Python floats: a loop over numpy's
    elements makes a numpy scalar of each, several times the cost of the whole check."""
    return np.asarray(values, dtype=np.float64).tolist()


def stable_up_set(up) -> str | None:
    """None when ``up`` (6 booleans) is one of the 18 sets the stability rule allows."""
    if len(up) != 6:
        return f"{len(up)} leg values, not 6"
    pairs = unstable_pairs(up)
    return f"neighbours {pairs} both up" if pairs else None


def leg_states(msg) -> str | None:
    """A ``freegait_msgs/LegStates`` a controller can act on."""
    if not (math.isfinite(msg.heading) and math.isfinite(msg.turn)):
        return f"heading {msg.heading} / turn {msg.turn} not finite"
    feet = _floats(msg.foot_x) + _floats(msg.foot_y)
    if not _finite(feet) or any(abs(v) > MAX_POSITION for v in feet):
        return "foot positions not finite or out of range"
    margins = _floats(msg.rear_margin)
    if not _finite(margins) or any(m < 0.0 or m > MAX_POSITION for m in margins):
        return f"rear margins {margins} not finite, negative or out of range"
    return stable_up_set(msg.lifted)


def step_command(msg) -> str | None:
    """A ``freegait_msgs/StepCommand`` as it may be executed or learned from (a robot refuses an
    unstable one: that is its interlock's job, counted there, not a malformed message)."""
    if len(msg.strategy) > MAX_STRATEGY:
        return f"strategy name of {len(msg.strategy)} characters"
    return None


def reward(msg) -> str | None:
    """A ``freegait_msgs/Reward`` a learner can learn from."""
    values = (msg.advance, msg.unblocked_advance)
    if not _finite(values) or not all(0.0 <= v <= MAX_ADVANCE for v in values):
        return (
            f"advance {msg.advance} / unblocked {msg.unblocked_advance} out of [0, {MAX_ADVANCE}]"
        )
    if msg.held and (msg.advance or any(msg.executed)):
        return "held, yet it advanced or executed legs"
    return stable_up_set(msg.executed)


def experience(msg) -> str | None:
    """A ``freegait_msgs/Experience`` a learner can learn from: its leg states and reward usable,
    and all of the one slice."""
    for part, check in (("state", leg_states), ("reward", reward), ("next state", leg_states)):
        reason = check(getattr(msg, part.replace(" ", "_")))
        if reason is not None:
            return f"{part}: {reason}"
    slices = (msg.slice, msg.state.slice, msg.reward.slice, msg.next_state.slice - 1)
    if len(set(slices)) != 1:
        return f"slices {slices[:3]} and next {msg.next_state.slice} are not of one slice"
    return None


def rule_set(msg) -> str | None:
    """A ``freegait_msgs/RuleSet`` that can be mirrored and evaluated."""
    n = len(msg.ids)
    if n > MAX_RULES or len(msg.removed_ids) > MAX_RULES:
        return f"{n} rules / {len(msg.removed_ids)} removed ids: too many"
    if any(len(getattr(msg, field)) != n for field in RULE_FIELDS):
        return "rule arrays of different lengths"
    if len(msg.robots) != len(msg.robots_next):
        return f"{len(msg.robots)} robots but {len(msg.robots_next)} next slices"
    if not (0.0 < msg.beta < 1.0 and msg.eta > 0.0 and math.isfinite(msg.eta)):
        return f"beta {msg.beta} / eta {msg.eta} out of range"
    if not 0.0 <= msg.support <= 1.0:
        return f"support {msg.support} out of [0, 1]"
    if not (math.isfinite(msg.empty_rule_error) and msg.empty_rule_error >= 0.0):
        return f"empty rule error {msg.empty_rule_error}"
    ids = np.asarray(msg.ids)
    if not (ids[1:] > ids[:-1]).all():  # ascending: unique, and the learner's order of rows
        return "rule ids not ascending (or duplicated)"
    if msg.features not in FEATURE_BITS:
        return f"unknown features {msg.features[:32]!r}"
    width = FEATURE_BITS[msg.features]
    view_mask, view_values = np.asarray(msg.view_mask), np.asarray(msg.view_values)
    command_mask, command_values = np.asarray(msg.command_mask), np.asarray(msg.command_values)
    q, e = np.asarray(msg.q), np.asarray(msg.e)
    for bad, what in (
        ((view_mask >> width) | (command_mask >> LEG_BITS), "mask bits beyond its field"),
        ((view_values & ~view_mask) | (command_values & ~command_mask), "values outside its mask"),
        (~(np.isfinite(q) & np.isfinite(e) & (e >= 0.0)), "q or e not finite, or e negative"),
        (np.asarray(msg.confidence_index) < 0, "negative confidence index"),
    ):
        if bad.any():
            return f"rule {ids[np.flatnonzero(bad)[0]]}: {what}"
    if msg.snapshot:
        empty = np.flatnonzero(ids == 0)
        if not len(empty) or view_mask[empty[0]] or command_mask[empty[0]]:
            return "snapshot without the empty rule (id 0)"
        if msg.removed_ids:
            return "snapshot with removed ids"
    elif 0 in msg.removed_ids:
        return "increment removing the empty rule"
    return None
