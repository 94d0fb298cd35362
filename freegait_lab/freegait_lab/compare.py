"""compare_gaits: the hand-coded strategies on the paper's scenarios, over seeds (SPEC §5), with
the full-state lookahead controller as the upper reference (not a reactive controller).

Prints a Markdown table: advance per slice (mean and standard deviation over seeds, and the
range), the share of slices in marginal states (CCN != 3), of blocked slices, and of the heading
changes that find CCN 3 and leave the strategy in a marginal state within 5 slices; then, per
scenario, the paired difference between two strategies seed by seed.
"""

from __future__ import annotations

import argparse
import sys
from concurrent.futures import ProcessPoolExecutor
from itertools import product

import numpy as np

from freegait_lab.experiment import SCENARIOS, Trace, run, scenario_params
from freegait_sim.hexapod import HexapodParams

WITHIN = 5
"""Slices after a heading change in which a marginal state counts as the change's doing."""


def marginal_after_changes(trace: Trace, within: int = WITHIN) -> tuple[int, int]:
    """Of the heading changes whose previous slice had CCN 3, how many are followed by a marginal
    state (CCN != 3) within ``within`` slices from the change; returns (those, all of them)."""
    changes = np.flatnonzero(np.diff(trace.heading) != 0) + 1
    found = [k for k in changes if trace.ccn[k - 1] == 3]
    hit = sum(bool(np.any(trace.ccn[k : k + within] != 3)) for k in found)
    return hit, len(found)


def _measure_one(job) -> tuple[float, float, float, int, int]:
    strategy, params, seed, slices = job
    trace = run(strategy, params, seed, slices)
    hit, changes = marginal_after_changes(trace)
    return trace.advance.mean(), (trace.ccn != 3).mean(), trace.blocked.mean(), hit, changes


def measure(
    strategy: str, params: HexapodParams, seeds: range, slices: int, jobs: int = 1
) -> dict[str, np.ndarray]:
    """Per-seed metrics: advance [m/slice], marginal share, blocked share, and the heading
    changes after CCN 3 (``changes``) that led to a marginal state (``hit``)."""
    work = [(strategy, params, seed, slices) for seed in seeds]
    if jobs > 1:
        with ProcessPoolExecutor(jobs) as pool:
            rows = np.array(list(pool.map(_measure_one, work)))
    else:
        rows = np.array([_measure_one(job) for job in work])
    names = ("advance", "marginal", "blocked", "hit", "changes")
    return dict(zip(names, rows.T, strict=True))


def table(results: dict[tuple[str, str], dict[str, np.ndarray]]) -> list[str]:
    lines = [
        "| scenario | strategy | advance [mm/slice] mean ± sd | min – max | marginal slices | "
        f"blocked slices | heading changes from CCN 3 that leave it marginal within {WITHIN} |",
        "| --- | --- | --- | --- | --- | --- | --- |",
    ]
    for (scenario, strategy), m in results.items():
        a = m["advance"] * 1000
        changes = m["changes"].sum()
        share = f"{m['hit'].sum() / changes:.1%} of {int(changes)}" if changes else "none"
        lines.append(
            f"| {scenario} | {strategy} | {a.mean():.2f} ± {a.std():.2f} | "
            f"{a.min():.2f} – {a.max():.2f} | {m['marginal'].mean():.1%} | "
            f"{m['blocked'].mean():.1%} | {share} |"
        )
    return lines


def paired(results, scenario: str, better: str, worse: str) -> str:
    diff = (results[scenario, better]["advance"] - results[scenario, worse]["advance"]) * 1000
    return (
        f"{scenario}: {better} - {worse} = {diff.mean():+.2f} ± {diff.std():.2f} mm/slice "
        f"(min {diff.min():+.2f}); {better} >= {worse} on {int((diff >= -1e-9).sum())}/{diff.size} "
        "seeds"
    )


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="compare_gaits", description=__doc__.split("\n\n")[0])
    parser.add_argument("--seeds", type=int, default=10)
    parser.add_argument("--slices", type=int, default=5000)
    parser.add_argument("--strategies", nargs="+", default=["basic", "ccn", "tripod", "lookahead"])
    parser.add_argument(
        "--lookahead-slices",
        type=int,
        help="slices of the lookahead's runs (default --slices): it tries 18 actions with a "
        "rollout each slice, about 200 times the cost of the others",
    )
    parser.add_argument(
        "--scenarios", nargs="+", default=["headings", "scarce", "straight"], choices=SCENARIOS
    )
    parser.add_argument(
        "--workspace-shape",
        choices=["ellipse", "disc"],
        help="workspace model (default: the sim's, ellipse)",
    )
    parser.add_argument(
        "--hole-fraction", type=float, help="share of holes of random terrains (default 0.3)"
    )
    parser.add_argument("--per-seed", action="store_true", help="also print every seed's numbers")
    parser.add_argument("--jobs", type=int, default=2, help="processes")
    args = parser.parse_args(argv)
    seeds = range(args.seeds)
    results = {}
    for scenario, strategy in product(args.scenarios, args.strategies):
        params = scenario_params(scenario, args.workspace_shape, args.hole_fraction)
        slices = args.slices
        if strategy == "lookahead" and args.lookahead_slices:
            slices = args.lookahead_slices
        results[scenario, strategy] = measure(strategy, params, seeds, slices, args.jobs)
    shape = args.workspace_shape or HexapodParams().workspace_shape
    lookahead = ""
    if "lookahead" in args.strategies and args.lookahead_slices:
        lookahead = f" ({args.lookahead_slices} for lookahead)"
    print(f"{shape} workspaces, {args.seeds} seeds x {args.slices} slices per run{lookahead}\n")
    print("\n".join(table(results)))
    if "lookahead" in args.strategies:
        print(
            "\nlookahead: full-state reference, not a reactive controller (each slice it tries "
            "the 18 actions on a copy of the sim, each followed by a ccn rollout)"
        )
    if args.per_seed:
        print()
        for (scenario, strategy), m in results.items():
            cells = ", ".join(
                f"{a * 1000:.1f} ({c:.0%})"
                for a, c in zip(m["advance"], m["marginal"], strict=True)
            )
            print(f"{scenario} {strategy}: mm/slice (marginal) by seed: {cells}")
    pairs = [("ccn", "basic"), ("tripod", "ccn")]
    if args.lookahead_slices in (None, args.slices):  # paired only over runs of one length
        pairs.append(("lookahead", "ccn"))
    print()
    for scenario, (better, worse) in product(args.scenarios, pairs):
        if {better, worse} <= set(args.strategies):
            print(paired(results, scenario, better, worse))
    return 0


if __name__ == "__main__":
    sys.exit(main())
