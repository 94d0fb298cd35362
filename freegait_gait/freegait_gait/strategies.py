"""The hand-coded gait strategies (SPEC §2). Standard library only.

A strategy turns the leg states that open a slice into the up/down command for that slice. Steps
last one slice (SPEC §2: "a lifted leg descends in the next slice"): a leg in the air is always
commanded down, and lands at the start of the slice. So the basic rule's "both neighbours on the
ground" holds for every allowed leg (allowed legs are never neighbours), and every strategy's
command obeys the stability rule by construction. A leg still in the air is never commanded up
again: after a heading change it may be the most urgent leg, and re-commanding it up would keep it
in the air without a new transfer, forever.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from freegait_gait.rules import allowed, apply, ccn, relations, rewrite_towards_ccn3
from freegait_msgs.robot import CIRCUIT, TRIPODS


@dataclass(frozen=True)
class Decision:
    """A strategy's command for one slice and what it was based on.

    Attributes:
        up: shape (6,), legs in the air during the slice, indexed by leg - 1.
        relations: the real gait state.
        virtual: the gait state the rule was applied to ("" when it is the real one).
        allowed: shape (6,), legs the rule allowed to step.
    """

    up: list[bool]
    relations: str
    virtual: str
    allowed: list[bool]


def _steps(legs: Sequence[bool], lifted: Sequence[bool]) -> list[bool]:
    """The allowed legs that are on the ground: those start a step; every other leg is down."""
    return [bool(a and not up) for a, up in zip(legs, lifted, strict=True)]


class Basic:
    """The paper's rule: step the legs preceded by ``<`` and followed by ``>``."""

    name = "basic"

    def __init__(self, seed: int = 0) -> None:
        """Deterministic: ``seed`` is unused (every strategy takes one)."""

    def decide(self, slice_: int, lifted: Sequence[bool], rear_margin: Sequence[float]) -> Decision:
        rels = relations(rear_margin)
        legs = allowed(rels)
        return Decision(up=_steps(legs, lifted), relations=rels, virtual="", allowed=legs)


class Tripod:
    """The reference: {1, 4, 5} on even slices, {2, 3, 6} on odd ones, whatever the state."""

    name = "tripod"

    def __init__(self, seed: int = 0) -> None:
        """Deterministic: ``seed`` is unused (every strategy takes one)."""

    def decide(self, slice_: int, lifted: Sequence[bool], rear_margin: Sequence[float]) -> Decision:
        legs = [leg in TRIPODS[slice_ % 2] for leg in range(1, 7)]
        return Decision(up=legs, relations=relations(rear_margin), virtual="", allowed=legs)


class CcnRecovery:
    """Basic rule applied to a virtual gait state that the CCN recovery rewrites keep at CCN 3.

    The virtual symbols persist across slices (SPEC §2 note: recomputed from scratch they would
    change no decision). Choices, documented in docs/nodes.md:

    * a remembered symbol is dropped when the real relation agrees with it, when a leg next to it
      is in the air (that leg just stepped, so the relation is the step's result), and all of them
      are dropped when the real state has CCN 3;
    * while the virtual CCN is not 3, the first match in circuit order from leg 1 is rewritten,
      repeatedly, until CCN 3 or no match is left.
    """

    name = "ccn"

    def __init__(self, seed: int = 0) -> None:
        """Deterministic: ``seed`` is unused (every strategy takes one)."""
        self.overrides: dict[int, str] = {}

    def decide(self, slice_: int, lifted: Sequence[bool], rear_margin: Sequence[float]) -> Decision:
        rels = relations(rear_margin)
        if ccn(rels) == 3:
            self.overrides = {}
        else:
            stepped = {k for k, leg in enumerate(CIRCUIT) if lifted[leg - 1]}
            self.overrides = {
                k: s
                for k, s in self.overrides.items()
                if s != rels[k] and k not in stepped and (k + 1) % 6 not in stepped
            }
            self.overrides = rewrite_towards_ccn3(rels, self.overrides)
        virtual = apply(rels, self.overrides)
        legs = allowed(virtual)
        return Decision(
            up=_steps(legs, lifted),
            relations=rels,
            virtual=virtual if virtual != rels else "",
            allowed=legs,
        )


STRATEGIES = {cls.name: cls for cls in (Basic, CcnRecovery, Tripod)}
"""The hand-coded strategy classes by name."""

ENTRY_POINTS = "freegait_gait.strategies"
"""Entry-point group through which other packages add strategies (freegait_learner adds
``learned``) without freegait_gait depending on them. A strategy class takes ``seed`` and has
``name`` and ``decide``; optionally ``on_rules(RuleSet msg)``, ``ready(slice)`` (the node waits
until it is true; ``ready(None)``: whether it can act at all) and ``new_run()``, the strategy to
go on with when the slice index goes back (without it, a new instance: what a strategy remembers
belongs to one run)."""


def available_strategies() -> dict[str, type]:
    """The hand-coded strategies and those installed through the entry points."""
    from importlib.metadata import entry_points

    found = {ep.name: ep.load() for ep in entry_points(group=ENTRY_POINTS)}
    return STRATEGIES | found
