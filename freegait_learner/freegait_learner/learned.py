"""The ``learned`` gait strategy: acts with the latest partial rules received from the learner
node (exploration included: the gait node acts, the learner learns). Registered with the gait node
through the ``freegait_gait.strategies`` entry point, so freegait_gait does not depend on the
learner. ``Greedy`` (in-process only) acts on what a learner has learned, without exploring."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from freegait_gait.rules import relations
from freegait_gait.strategies import Decision
from freegait_learner.conversions import RuleMirror
from freegait_learner.partial_rules import (
    ACTIONS,
    PartialRuleParams,
    RuleSet,
    evaluate,
    situation,
    up_list,
)


def decision(action: int, rels: str) -> Decision:
    """The gait decision for ``action`` (an index into ``ACTIONS``) in the gait state ``rels``."""
    up = up_list(ACTIONS[action])
    return Decision(up=up, relations=rels, virtual="", allowed=up)


class Learned:
    """Evaluate actions with the mirrored rules; the acting generator is seeded like the
    in-process harness's (``experiment.learn``), so a lockstep run over the graph repeats it."""

    name = "learned"

    def __init__(self, seed: int = 0) -> None:
        self.rng = np.random.default_rng([seed, 1])
        self.mirror = RuleMirror()

    @classmethod
    def fixed(cls, rules: RuleSet, params: PartialRuleParams, seed: int = 0) -> Learned:
        """The strategy on rules that no learner changes (in-process, as the gait node acts on
        the learner node's rules when its ``learn`` is false)."""
        strategy = cls(seed)
        strategy.mirror.rules, strategy.mirror.params = rules, params
        return strategy

    def on_rules(self, msg) -> bool:
        """Take a rule-set message; False when one is missing (an increment after a gap)."""
        return self.mirror.stale(msg) or self.mirror.apply(msg)

    def new_run(self) -> Learned:
        """The same strategy: the rules are the learner's, and outlive a run (the learner sends
        the snapshot for the new run's first slice)."""
        return self

    def ready(self, slice_: int | None) -> bool:
        """Whether the rules to act on ``slice_`` (learned from every slice before it) are here;
        ``None``: whether it holds any rules (several robots feed one learner)."""
        if slice_ is None:
            return self.mirror.rules is not None
        return self.mirror.slice == slice_

    def decide(self, slice_: int, lifted: Sequence[bool], rear_margin: Sequence[float]) -> Decision:
        params = self.mirror.params
        rels = relations(rear_margin)
        s = situation(params.features, lifted, rear_margin, rels)
        return decision(evaluate(self.mirror.rules, s, params, self.rng).action, rels)


class Greedy:
    """A gait strategy that asks a learner for its ``greedy`` action (no exploration, no
    learning): what the learner has learned, measured apart from the cost of exploring."""

    name = "greedy"

    def __init__(self, learner) -> None:
        self.learner = learner

    def decide(self, slice_: int, lifted: Sequence[bool], rear_margin: Sequence[float]) -> Decision:
        rels = relations(rear_margin)
        s = situation(self.learner.params.features, lifted, rear_margin, rels)
        return decision(self.learner.greedy(s), rels)
