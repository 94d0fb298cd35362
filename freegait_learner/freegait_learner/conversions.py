"""Rule set <-> ``freegait_msgs/RuleSet``, and the mirror of a learner's rules that an acting node
keeps up to date from those messages. No rclpy."""

from __future__ import annotations

import numpy as np

from freegait_learner.partial_rules import PartialRuleParams, RuleSet
from freegait_msgs.msg import Rule
from freegait_msgs.msg import RuleSet as RuleSetMsg


def rule_msgs(rules: RuleSet, rows) -> list[Rule]:
    return [
        Rule(
            id=int(rules.ids[k]),
            view_mask=int(rules.view_mask[k]),
            view_values=int(rules.view_values[k]),
            command_mask=int(rules.command_mask[k]),
            command_values=int(rules.command_values[k]),
            q=float(rules.q[k]),
            e=float(rules.e[k]),
            confidence_index=int(rules.i[k]),
            updates=int(rules.updates[k]),
        )
        for k in rows
    ]


def rule_set_msg(
    rules: RuleSet,
    params: PartialRuleParams,
    slice_: int,
    changed_ids: list[int] | None = None,
    removed_ids: list[int] | None = None,
) -> RuleSetMsg:
    """A snapshot (``changed_ids`` None) or an increment: the rules with ``changed_ids`` and the
    ids removed since the previous message."""
    snapshot = changed_ids is None
    rows = range(len(rules)) if snapshot else np.flatnonzero(np.isin(rules.ids, changed_ids))
    return RuleSetMsg(
        slice=slice_,
        snapshot=snapshot,
        rules=rule_msgs(rules, rows),
        removed_ids=[] if snapshot else list(removed_ids or []),
        empty_rule_error=float(rules.e[0]),
        beta=params.beta,
        eta=params.eta,
    )


class RuleMirror:
    """The learner's rule set rebuilt from RuleSet messages, rows in id order as the learner keeps
    them, so that evaluation (ties go to the lowest row) gives exactly the learner's answer."""

    def __init__(self) -> None:
        self.rules: RuleSet | None = None
        self.params: PartialRuleParams | None = None
        self.slice: int | None = None

    def apply(self, msg: RuleSetMsg) -> bool:
        """Take a snapshot, or an increment that continues the last message; return whether it
        was taken (an increment after a gap is refused until the next snapshot)."""
        if not msg.snapshot and (self.slice is None or msg.slice != self.slice + 1):
            return False
        rows = {r.id: r for r in msg.rules}
        if msg.snapshot:
            table = rows
        else:
            table = {int(i): self._row(k) for k, i in enumerate(self.rules.ids)}
            for i in msg.removed_ids:
                table.pop(int(i), None)
            table.update(rows)
        ids = sorted(table)
        get = [table[i] for i in ids]
        self.rules = RuleSet(
            view_mask=np.array([r.view_mask for r in get], dtype=np.int64),
            view_values=np.array([r.view_values for r in get], dtype=np.int64),
            command_mask=np.array([r.command_mask for r in get], dtype=np.int64),
            command_values=np.array([r.command_values for r in get], dtype=np.int64),
            q=np.array([r.q for r in get]),
            e=np.array([r.e for r in get]),
            i=np.array([r.confidence_index for r in get], dtype=np.int64),
            updates=np.array([r.updates for r in get], dtype=np.int64),
            ids=np.array(ids, dtype=np.int64),
            n_initial=0,
            next_id=ids[-1] + 1,
        )
        self.params = PartialRuleParams(beta=msg.beta, eta=msg.eta)
        self.slice = msg.slice
        return True

    def _row(self, k: int) -> Rule:
        return rule_msgs(self.rules, [k])[0]
