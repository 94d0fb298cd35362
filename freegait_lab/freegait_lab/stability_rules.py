"""stability_rules: what the geometric stability criterion allows on the intact kinematic robot
that the paper's rule forbids, and the reverse (SPEC §1, "A leg lost").

The paper's rule: no two neighbouring legs in the air. The geometric criterion: the centre of
mass (the body centre of the kinematic model) lies inside the support polygon of the feet on the
ground by at least a margin [m]. Each hand-coded strategy walks the scenario; at the start of
each of its slices, every one of the 64 sets of legs in the air is judged by both, with the feet
where the leg states put them (a set's support: the legs not in it). Printed per strategy and
margin: the sets a slice allows by each rule (mean per slice), the sets only the geometric
criterion allows and only the paper's rule allows, the most frequent of the former, and how often
the set the strategy commanded falls short of the margin."""

from __future__ import annotations

import argparse
from collections import Counter

import numpy as np

from freegait_lab.experiment import SCENARIOS, run
from freegait_msgs.robot import STABLE_UP_MASKS
from freegait_msgs.workspace import support_margin

MASKS = np.arange(64)
"""Every set of legs in the air, as a bit mask (bit leg - 1)."""
UP = (MASKS[:, None] >> np.arange(6)) & 1 == 1
"""UP[m]: the legs in the air of mask m, shape (64, 6)."""
PAPER = np.isin(MASKS, STABLE_UP_MASKS)
"""PAPER[m]: the paper's rule allows mask m (the 18 stable up sets)."""


def margins_of(feet: np.ndarray) -> np.ndarray:
    """The support margin [m] of each of the 64 up sets with the feet ``feet`` (shape (6, 2),
    body frame), the centre of mass at the body centre: shape (64,)."""
    return np.array([support_margin(feet[~UP[m]]) for m in MASKS])


def label(mask: int) -> str:
    """The legs of a mask, e.g. ``{1,2}``; ``{}`` for none."""
    return "{" + ",".join(str(i + 1) for i in range(6) if mask >> i & 1) + "}"


def compare(margins: np.ndarray, commanded: np.ndarray, margin: float) -> dict:
    """Both rules over slices: ``margins`` each slice's ``margins_of``, shape (T, 64),
    ``commanded`` the masks commanded, shape (T,). The mean sets allowed per slice by each rule,
    by the geometric criterion only and by the paper's only, the geometric-only sets counted, and
    the fraction of slices whose commanded set falls short of ``margin``."""
    geometric = margins >= margin
    only = geometric & ~PAPER
    counts = Counter(int(m) for row in only for m in MASKS[row])
    short = ~geometric[np.arange(len(margins)), commanded]
    return {
        "geometric": geometric.sum(axis=1).mean(),
        "paper": float(PAPER.sum()),
        "geometric only": only.sum(axis=1).mean(),
        "paper only": (PAPER & ~geometric).sum(axis=1).mean(),
        "most frequent": [(label(m), n / len(margins)) for m, n in counts.most_common(3)],
        "commanded short": short.mean(),
    }


def report(strategies, scenario: str, seeds: int, slices: int, margins, first_seed: int) -> str:
    """The markdown table of ``compare`` for each strategy and margin, seeds pooled."""
    lines = [
        "| strategy | margin [mm] | sets allowed a slice: geometric | paper's rule | geometric "
        "only | paper's only | most frequent geometric-only sets (share of slices) | commanded "
        "set short of the margin |",
        "| --- | --- | --- | --- | --- | --- | --- | --- |",
    ]
    for name in strategies:
        traces = [run(name, SCENARIOS[scenario], seed, slices)
                  for seed in range(first_seed, first_seed + seeds)]  # fmt: skip
        feet = np.concatenate([t.feet for t in traces])
        commanded = np.concatenate([(t.up.astype(int) << np.arange(6)).sum(axis=1) for t in traces])
        each = np.array([margins_of(f) for f in feet])  # (T, 64), for every margin
        for margin in margins:
            c = compare(each, commanded, margin)
            frequent = ", ".join(f"{s} {share:.1%}" for s, share in c["most frequent"]) or "none"
            lines.append(
                f"| {name} | {margin * 1000:g} | {c['geometric']:.2f} | {c['paper']:.0f} | "
                f"{c['geometric only']:.2f} | {c['paper only']:.2f} | {frequent} | "
                f"{c['commanded short']:.2%} |"
            )
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(prog="stability_rules", description=__doc__.split("\n")[0])
    parser.add_argument("--strategies", nargs="+", default=["basic", "ccn", "tripod"])
    parser.add_argument("--scenario", default="headings", choices=sorted(SCENARIOS))
    parser.add_argument("--seeds", type=int, default=10)
    parser.add_argument("--first-seed", type=int, default=0)
    parser.add_argument("--slices", type=int, default=1000)
    parser.add_argument("--margins", type=float, nargs="+", default=[0.01, 0.02, 0.04],
                        help="the geometric criterion's margins [m]")  # fmt: skip
    args = parser.parse_args(argv)
    print(report(args.strategies, args.scenario, args.seeds, args.slices, args.margins,
                 args.first_seed))  # fmt: skip
