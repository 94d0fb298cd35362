"""learning_curve: learners trained online from scratch on the random-heading scenario, against
the hand-coded strategies (the paper's Fig. 1, SPEC §5).

Prints, per agent, the advance per slice over the last quarter of the run (mean ± sd over seeds)
and the first slice at which the moving average reaches ccn's mean; writes the curves (mean and
spread over seeds, moving window) with basic and ccn as horizontal lines to a PNG.
"""

from __future__ import annotations

import argparse
import sys
from concurrent.futures import ProcessPoolExecutor
from itertools import product

import numpy as np

from freegait_learner.compare import measure
from freegait_learner.experiment import SCENARIOS, learn, learners


def moving(x: np.ndarray, window: int) -> np.ndarray:
    """Moving average over ``window`` slices (valid part only)."""
    return np.convolve(x, np.ones(window) / window, mode="valid")


def first_reach(curve: np.ndarray, level: float) -> int | None:
    """First index where ``curve`` reaches ``level`` (None if never)."""
    hits = np.flatnonzero(curve >= level)
    return int(hits[0]) if hits.size else None


def _learn(job):
    agent, seed, slices, overrides = job
    return learn(agent, SCENARIOS["headings"], seed, slices, **overrides).rewards


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="learning_curve", description=__doc__.split("\n\n")[0])
    parser.add_argument("--seeds", type=int, default=10)
    parser.add_argument("--slices", type=int, default=5000)
    parser.add_argument("--window", type=int, default=500, help="moving window [slices]")
    parser.add_argument("--agents", nargs="+", default=list(learners()), choices=list(learners()))
    parser.add_argument("--jobs", type=int, default=2, help="processes")
    parser.add_argument("--gamma", type=float, help="discount of both agents (default: theirs)")
    parser.add_argument("--out", default="learning_curve.png")
    args = parser.parse_args(argv)
    seeds = range(args.seeds)
    hand = {s: measure(s, "headings", seeds, args.slices)["advance"] for s in ("basic", "ccn")}
    overrides = {} if args.gamma is None else {"gamma": args.gamma}
    jobs = list(product(args.agents, seeds, [args.slices], [overrides]))
    with ProcessPoolExecutor(args.jobs) as pool:
        runs = list(pool.map(_learn, jobs))
    curves = {a: np.array([r for (agent, *_), r in zip(jobs, runs, strict=True) if agent == a])
              for a in args.agents}  # fmt: skip
    gamma = "defaults" if args.gamma is None else f"gamma {args.gamma}"
    print(f"headings scenario, {args.seeds} seeds x {args.slices} slices, window {args.window}, "
          f"agents' {gamma}\n")  # fmt: skip
    print("| strategy | advance, last quarter [mm/slice] | first slice at ccn's level |")
    print("| --- | --- | --- |")
    for name, values in hand.items():
        print(f"| {name} (hand-coded) | {values.mean() * 1000:.2f} ± {values.std() * 1000:.2f} | |")
    for agent, rewards in curves.items():
        last = rewards[:, -args.slices // 4 :].mean(axis=1) * 1000
        reach = first_reach(moving(rewards.mean(axis=0), args.window), hand["ccn"].mean())
        reached = "never" if reach is None else str(reach + args.window)
        print(f"| {agent} | {last.mean():.2f} ± {last.std():.2f} | {reached} |")
    _plot(curves, hand, args.window, args.out)
    print(f"\nlearning_curve: wrote {args.out}")
    return 0


def _plot(curves, hand, window, path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 4))
    for agent, rewards in curves.items():
        per_seed = np.array([moving(r, window) for r in rewards]) * 1000
        x = np.arange(per_seed.shape[1]) + window
        mean, sd = per_seed.mean(axis=0), per_seed.std(axis=0)
        ax.plot(x, mean, label=agent)
        ax.fill_between(x, mean - sd, mean + sd, alpha=0.2)
    for (name, values), style in zip(hand.items(), (":", "--"), strict=True):
        ax.axhline(values.mean() * 1000, ls=style, color="k", label=f"{name} (hand-coded)")
    ax.set_xlabel("slice")
    ax.set_ylabel(f"advance per slice [mm], moving mean over {window}")
    ax.set_title("Learning on the random-heading scenario (mean ± sd over seeds)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


if __name__ == "__main__":
    sys.exit(main())
