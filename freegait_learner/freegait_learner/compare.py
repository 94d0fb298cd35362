"""compare_gaits: the hand-coded strategies on the paper's scenarios, over seeds (SPEC §5).

Prints a Markdown table: advance per slice (mean and standard deviation over seeds, and the
range), the share of slices in marginal states (CCN != 3) and of blocked slices; then, per
scenario, the paired difference between two strategies seed by seed.
"""

from __future__ import annotations

import argparse
import sys
from dataclasses import replace

import numpy as np

from freegait_learner.experiment import SCENARIOS, run


def measure(
    strategy: str, scenario: str, seeds: range, slices: int, hole_fraction: float | None = None
) -> dict[str, np.ndarray]:
    """Per-seed metrics: advance [m/slice], marginal share, blocked share."""
    params = SCENARIOS[scenario]
    if hole_fraction is not None:
        params = replace(params, hole_fraction=hole_fraction)
    traces = [run(strategy, params, seed, slices) for seed in seeds]
    return {
        "advance": np.array([t.advance.mean() for t in traces]),
        "marginal": np.array([(t.ccn != 3).mean() for t in traces]),
        "blocked": np.array([t.blocked.mean() for t in traces]),
    }


def table(results: dict[tuple[str, str], dict[str, np.ndarray]]) -> list[str]:
    lines = [
        "| scenario | strategy | advance [mm/slice] mean ± sd | min – max | marginal slices | "
        "blocked slices |",
        "| --- | --- | --- | --- | --- | --- |",
    ]
    for (scenario, strategy), m in results.items():
        a = m["advance"] * 1000
        lines.append(
            f"| {scenario} | {strategy} | {a.mean():.2f} ± {a.std():.2f} | "
            f"{a.min():.2f} – {a.max():.2f} | {m['marginal'].mean():.1%} | "
            f"{m['blocked'].mean():.1%} |"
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
    parser.add_argument("--strategies", nargs="+", default=["basic", "ccn", "tripod"])
    parser.add_argument(
        "--scenarios", nargs="+", default=["headings", "scarce", "straight"], choices=SCENARIOS
    )
    parser.add_argument(
        "--hole-fraction", type=float, help="share of holes of random terrains (default 0.3)"
    )
    parser.add_argument("--per-seed", action="store_true", help="also print every seed's numbers")
    args = parser.parse_args(argv)
    seeds = range(args.seeds)
    results = {
        (scenario, strategy): measure(strategy, scenario, seeds, args.slices, args.hole_fraction)
        for scenario in args.scenarios
        for strategy in args.strategies
    }
    print(f"{args.seeds} seeds x {args.slices} slices per run\n")
    print("\n".join(table(results)))
    if args.per_seed:
        print()
        for (scenario, strategy), m in results.items():
            cells = ", ".join(
                f"{a * 1000:.1f} ({c:.0%})"
                for a, c in zip(m["advance"], m["marginal"], strict=True)
            )
            print(f"{scenario} {strategy}: mm/slice (marginal) by seed: {cells}")
    if {"basic", "ccn"} <= set(args.strategies):
        print()
        for scenario in args.scenarios:
            print(paired(results, scenario, "ccn", "basic"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
