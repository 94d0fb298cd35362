"""Rule set <-> ``freegait_msgs/RuleSet``, and the mirror of a learner's rules that an acting node
keeps up to date from those messages. No rclpy."""

from __future__ import annotations

import array
from collections.abc import Sequence

import numpy as np
from builtin_interfaces.msg import Time
from std_msgs.msg import Header

from freegait_learner.partial_rules import PartialRuleParams, RuleSet
from freegait_msgs.msg import RuleSet as RuleSetMsg


def _array(column: np.ndarray, typecode: str) -> array.array:
    """A RuleSet field: the column's values as the message's array type, copied in one go."""
    out = array.array(typecode)
    out.frombytes(np.ascontiguousarray(column, dtype=out.typecode).tobytes())
    return out


def rule_set_msg(
    rules: RuleSet,
    params: PartialRuleParams,
    slice_: int,
    stamp: Time,
    changed_ids: Sequence[int] | np.ndarray | None = None,
    removed_ids: list[int] | None = None,
    robots: dict[str, int] | None = None,
    origin: str = "",
) -> RuleSetMsg:
    """A snapshot (``changed_ids`` None) or an increment: the rules with ``changed_ids`` and the
    ids removed since the previous message. ``stamp``: when it is published (it orders the
    messages, see ``RuleMirror.stale``). ``robots``: each robot's next slice to learn from (a
    fleet's learner). ``origin``: a snapshot's, what the rules started from (the message's
    comment)."""
    robots = robots or {}
    snapshot = changed_ids is None
    rows = slice(None) if snapshot else _rows(rules.ids, changed_ids)
    return RuleSetMsg(
        header=Header(stamp=stamp),
        slice=slice_,
        snapshot=snapshot,
        ids=_array(rules.ids[rows], "I"),
        **{f: _array(getattr(rules, a)[rows], code) for f, (a, code) in _FIELDS.items()},
        removed_ids=_array(np.asarray([] if snapshot else removed_ids or [], np.int64), "I"),
        empty_rule_error=float(rules.e[0]),
        beta=params.beta,
        eta=params.eta,
        **{name: getattr(params, name) for name in EVALUATION},
        robots=list(robots),
        robots_next=list(robots.values()),
        origin=origin if snapshot else "",
    )


def _rows(ids: np.ndarray, wanted: Sequence[int] | np.ndarray) -> np.ndarray:
    """The rows, ascending, of the ``ids`` (ascending, as a rule set keeps them) that are among
    ``wanted`` (in any order; ids not held are passed over): ``np.isin``'s answer, at a fraction
    of its cost on a rule set at its cap."""
    wanted = np.asarray(wanted, dtype=np.int64)
    if not len(ids) or not len(wanted):
        return np.zeros(0, dtype=np.int64)
    at = np.minimum(np.searchsorted(ids, wanted), len(ids) - 1)
    held = np.zeros(len(ids), dtype=bool)
    held[at[ids[at] == wanted]] = True
    return held.nonzero()[0]


EVALUATION = (
    "descend", "fading", "command_winners", "tie_break", "consolidate", "pessimism", "support",
    "features",
)  # fmt: skip
"""The learner's parameters that decide how actions are evaluated (and on which features),
carried by every RuleSet (with beta and eta) so that an acting node evaluates exactly as the
learner does."""

# RuleSet message field -> rule set array and the message's array type code.
_FIELDS = {
    "view_mask": ("view_mask", "I"),
    "view_values": ("view_values", "I"),
    "command_mask": ("command_mask", "B"),
    "command_values": ("command_values", "B"),
    "q": ("q", "d"),
    "e": ("e", "d"),
    "confidence_index": ("i", "i"),
    "updates": ("updates", "I"),
}


_ATTRS = tuple(attr for attr, _ in _FIELDS.values())
_MESSAGE_FIELD = {attr: field for field, (attr, _) in _FIELDS.items()}
_VALUES = ("q", "e", "i", "updates")
"""The rule set arrays an update changes (the views and commands stay)."""

PENDING = 100
"""Increments a mirror keeps while it waits for the ones before them (the depth of RULES_QOS)."""


class RuleMirror:
    """The learner's rule set rebuilt from RuleSet messages, rows in id order as the learner keeps
    them, so that evaluation (ties go to the lowest row) gives exactly the learner's answer."""

    def __init__(self) -> None:
        self.rules: RuleSet | None = None
        self.params: PartialRuleParams | None = None
        self.slice: int | None = None
        self.stamp: int | None = None  # header stamp of the message taken last [ns]
        self.pending: dict[int, RuleSetMsg] = {}  # increments kept for later, by slice
        self._evaluation: tuple | None = None  # the message fields ``params`` was built from

    def stale(self, msg: RuleSetMsg) -> bool:
        """Whether ``msg`` was published before the message of the rules held (header stamps:
        the learner's clock). Snapshots and increments come on two topics, so a snapshot can
        arrive after the increments that followed it. Slices do not order messages: after a new
        run (the slice index went back) or a learner restart, the newest snapshot is for an
        earlier slice."""
        return self.stamp is not None and _nanoseconds(msg) < self.stamp

    def apply(self, msg: RuleSetMsg) -> bool:
        """Take a snapshot, or an increment that continues the rules held, then the kept
        increments that continue them; return whether ``msg`` was taken. A stale message is not.
        An increment that does not continue the rules held is kept (the last ``PENDING``) until
        the ones before it or a snapshot it follows arrive: at start, the latched snapshot can
        come after the first increments."""
        if self.stale(msg):
            return False
        if not msg.snapshot and (self.slice is None or msg.slice != self.slice + 1):
            self.pending[msg.slice] = msg
            if len(self.pending) > PENDING:
                del self.pending[min(self.pending)]
            return False
        self._take(msg)
        while self.slice + 1 in self.pending:
            following = self.pending.pop(self.slice + 1)
            if self.stale(following):  # published before the rules held: of an older run
                break
            self._take(following)
        self.pending = {k: m for k, m in self.pending.items() if k > self.slice}
        return True

    def _take(self, msg: RuleSetMsg) -> None:
        ids = np.asarray(msg.ids, dtype=np.int64)
        old = self.rules
        if not msg.snapshot and not msg.removed_ids:
            at = np.minimum(np.searchsorted(old.ids, ids), len(old) - 1)
            if np.array_equal(old.ids[at], ids):  # only values changed, of rules held: in
                for attr in _VALUES:  # place, so that their situations' rules stay known
                    getattr(old, attr)[at] = _column(msg, attr)
                self._params(msg)
                return
        cols = {attr: _column(msg, attr) for attr in _ATTRS}
        if not msg.snapshot:  # keep the rules neither changed nor removed, add the changed ones
            keep = ~np.isin(old.ids, np.concatenate([ids, np.array(msg.removed_ids, np.int64)]))
            ids = np.concatenate([old.ids[keep], ids])
            cols = {a: np.concatenate([getattr(old, a)[keep], col]) for a, col in cols.items()}
        order = np.argsort(ids, kind="stable")
        self.rules = RuleSet(
            **{a: col[order] for a, col in cols.items()},
            ids=ids[order],
            n_initial=0,
            next_id=int(ids.max()) + 1,
            features=msg.features,
        )
        self._params(msg)

    def _params(self, msg: RuleSetMsg) -> None:
        """The evaluation's parameters (built again only when they change: a learner's stay),
        the slice and the stamp of the message taken."""
        values = (msg.beta, msg.eta, *(getattr(msg, name) for name in EVALUATION))
        if values != self._evaluation:
            names = ("beta", "eta", *EVALUATION)
            self.params = PartialRuleParams(**dict(zip(names, values, strict=True)))
            self._evaluation = values
        self.slice = msg.slice
        self.stamp = _nanoseconds(msg)


def _nanoseconds(msg: RuleSetMsg) -> int:
    return msg.header.stamp.sec * 1_000_000_000 + msg.header.stamp.nanosec


def _column(msg: RuleSetMsg, attr: str) -> np.ndarray:
    """The message's array of the rule set's ``attr`` as the rule set keeps it."""
    dtype = np.float64 if attr in ("q", "e") else np.int64
    return np.asarray(getattr(msg, _MESSAGE_FIELD[attr]), dtype)
