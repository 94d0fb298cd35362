"""Gait state and the hand-coded stepping rule (SPEC §2). Standard library only.

Relations are taken between neighbours in clockwise circuit order 1, 2, 4, 6, 5, 3 (and back to 1):
symbol k relates ``CIRCUIT[k]`` (a) and ``CIRCUIT[k + 1]`` (b); ``<`` means b is nearer its rear
border than a (smaller rear margin) and should step first, ``>`` the opposite.
"""

from __future__ import annotations

from collections.abc import Sequence

from freegait_msgs.robot import CIRCUIT


def _nearer(margins: Sequence[float], a: int, b: int) -> bool:
    """Whether leg b is nearer its rear border than leg a. Equal margins [choice]: the lower leg
    number counts as nearer, so the order is total and a posture with every margin equal (the
    nominal one) still has a gait state with steps to take (``>>><<<``, leg 1 first)."""
    return (margins[b - 1], b) < (margins[a - 1], a)


def relations(rear_margin: Sequence[float]) -> str:
    """The gait state: six relations in circuit order from leg 1.

    Args:
        rear_margin: shape (6,), indexed by leg - 1 [m].

    Returns:
        e.g. ``"<><><>"`` for 1<2>4<6>5<3>1.
    """
    return "".join(
        "<" if _nearer(rear_margin, a, CIRCUIT[(k + 1) % 6]) else ">" for k, a in enumerate(CIRCUIT)
    )


def state_string(rels: str) -> str:
    """Relations with the legs between them: ``"<><><>"`` -> ``"1<2>4<6>5<3>1"``."""
    return "".join(f"{leg}{r}" for leg, r in zip(CIRCUIT, rels, strict=True)) + str(CIRCUIT[0])


def ccn(rels: str) -> int:
    """Clockwise circularity number: the number of ``<`` in the gait state."""
    return rels.count("<")


def allowed(rels: str) -> list[bool]:
    """Legs the basic rule lets step: preceded by ``<`` and followed by ``>`` on the circuit.

    Returns:
        shape (6,), indexed by leg - 1. No two allowed legs are neighbours (they would need one
        symbol to be both ``>`` and ``<``), so the set obeys the stability rule.
    """
    out = [False] * 6
    for k, leg in enumerate(CIRCUIT):
        out[leg - 1] = rels[k - 1] == "<" and rels[k] == ">"
    return out


def rewrite_towards_ccn3(rels: str, overrides: dict[int, str]) -> dict[int, str]:
    """The CCN recovery rewrites (SPEC §2) on the virtual state ``rels`` + ``overrides``.

    While the virtual CCN is below 3, the first ``>><`` (circuit order from leg 1, cyclic) has its
    middle symbol rewritten to ``<`` (giving ``><<``); while above 3, the first ``><<`` has its
    middle rewritten to ``>`` (giving ``>><``). Only middle symbols change, so no ``<>`` around a
    leg about to step is touched.

    Args:
        rels: the real relations.
        overrides: remembered virtual symbols by relation index (not modified).

    Returns:
        The new overrides (the old ones plus the rewrites made).
    """
    out = dict(overrides)
    for _ in range(6):
        virtual = apply(rels, out)
        n = ccn(virtual)
        if n == 3:
            break
        pattern, symbol = (">><", "<") if n < 3 else ("><<", ">")
        matches = [
            k for k in range(6) if "".join(virtual[(k + d) % 6] for d in (-1, 0, 1)) == pattern
        ]
        if not matches:
            break
        out[matches[0]] = symbol
    return out


def apply(rels: str, overrides: dict[int, str]) -> str:
    """Relations with the remembered virtual symbols put in place."""
    return "".join(overrides.get(k, r) for k, r in enumerate(rels))
