"""Leg numbering, the clockwise circuit and the stability rule of the hexapod (SPEC §1).

Robot knowledge shared by the simulator, the gait node, the learner and any hardware driver, so it
lives with the interfaces that all of them depend on. Standard library only.

Legs are numbered as in Porta & Celaya: left side 1 (front), 3 (middle), 5 (rear); right side
2 (front), 4 (middle), 6 (rear). Arrays over legs are indexed by ``leg - 1`` (the ``LEG_*``
constants of ``LegStates.msg``).
"""

from collections.abc import Sequence

LEGS: tuple[int, ...] = (1, 2, 3, 4, 5, 6)
"""Leg numbers in index order (index = leg - 1)."""

CIRCUIT: tuple[int, ...] = (1, 2, 4, 6, 5, 3)
"""The clockwise circuit around the body, starting at leg 1 (it closes back to 1)."""

TRIPODS: tuple[tuple[int, int, int], tuple[int, int, int]] = ((1, 4, 5), (2, 3, 6))
"""The only two sets of three legs that may be in the air together."""


def clockwise_neighbour(leg: int) -> int:
    """The leg that follows ``leg`` on the clockwise circuit (1 -> 2 -> 4 -> 6 -> 5 -> 3 -> 1)."""
    return CIRCUIT[(CIRCUIT.index(leg) + 1) % 6]


def counter_clockwise_neighbour(leg: int) -> int:
    """The leg that precedes ``leg`` on the clockwise circuit."""
    return CIRCUIT[(CIRCUIT.index(leg) - 1) % 6]


NEIGHBOURS: dict[int, tuple[int, int]] = {
    leg: (counter_clockwise_neighbour(leg), clockwise_neighbour(leg)) for leg in LEGS
}
"""Each leg's two neighbours on the circuit: (counter-clockwise one, clockwise one)."""


def up_mask(up: Sequence[bool]) -> int:
    """Bit mask of the legs in the air: bit ``leg - 1`` set when ``up[leg - 1]``."""
    if len(up) != 6:
        raise ValueError(f"expected 6 leg values, got {len(up)}")
    return sum(1 << i for i, u in enumerate(up) if u)


def unstable_pairs(up: Sequence[bool]) -> list[tuple[int, int]]:
    """Pairs of neighbouring legs that are both in the air, in circuit order."""
    mask = up_mask(up)
    pairs = []
    for k, a in enumerate(CIRCUIT):
        b = CIRCUIT[(k + 1) % 6]
        if mask >> (a - 1) & 1 and mask >> (b - 1) & 1:
            pairs.append((a, b))
    return pairs


STABLE_UP_MASKS: tuple[int, ...] = tuple(
    m for m in range(64) if not unstable_pairs([bool(m >> i & 1) for i in range(6)])
)
"""The 18 sets of legs that may be in the air together, as bit masks (bit leg - 1)."""

_STABLE = frozenset(STABLE_UP_MASKS)


def is_stable(up: Sequence[bool]) -> bool:
    """The stability rule: no two neighbouring legs are in the air at the same time."""
    return up_mask(up) in _STABLE
