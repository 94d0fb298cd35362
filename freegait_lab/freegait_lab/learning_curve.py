"""learning_curve: learners trained online from scratch on the random-heading scenario, against
the hand-coded strategies (the paper's Fig. 1, SPEC §5).

For each agent and seed it learns online for ``--slices`` slices, then the learned gait is
deployed on a robot it has not seen (seed + 1000) for a quarter of that: its actions chosen
greedily on what it learned (winners' q, or the largest Q; no exploration, no learning). It
prints a table (mean ± sd over seeds): the advance over the last quarter of the learning run and
its blocked slices, the deployed advance, and the first slice at which the mean curve (moving
window) reaches basic's and ccn's level; then the paired differences, seed by seed: online
against basic over the same last quarter, deployed against ccn and the tripod on the same unseen
robots. It draws the curves (mean and spread over seeds) with basic, ccn, the tripod and the
full-state lookahead reference (over its own, shorter runs) as horizontal lines, to a PNG.
"""

from __future__ import annotations

import argparse
import sys
from concurrent.futures import ProcessPoolExecutor
from itertools import product

import numpy as np

from freegait_lab.compare import measure
from freegait_lab.experiment import (
    LEARNERS,
    ROBOTS,
    add_agent_arguments,
    agents_of,
    changed,
    learn,
    make_robot,
    run,
    scenario_params,
)
from freegait_learner import rulefile
from freegait_learner.learned import Greedy

HAND_CODED = ("basic", "ccn", "tripod")
UNSEEN = 1000
"""Deployed runs are on the robot of seed + UNSEEN."""


def moving(x: np.ndarray, window: int) -> np.ndarray:
    """Moving average over ``window`` slices (valid part only)."""
    return np.convolve(x, np.ones(window) / window, mode="valid")


def first_reach(curve: np.ndarray, level: float) -> int | None:
    """First index where ``curve`` reaches ``level`` (None if never)."""
    hits = np.flatnonzero(curve >= level)
    return int(hits[0]) if hits.size else None


def _learn(job):
    """Rewards of the run [m], its share of blocked slices in the last quarter, and the mean
    advance of the deployed gait [m]."""
    agent, scenario, seed, slices, overrides, save, robot = job
    trained = learn(agent, scenario, seed, slices, robot=robot, **overrides)
    if save:
        rulefile.save(trained.learner.rules, save, trained.learner.params)
    body = make_robot(robot, scenario)
    deployed = run(Greedy(trained.learner), scenario, seed + UNSEEN, slices // 4, hexapod=body)
    return trained.rewards, trained.blocked[-slices // 4 :].mean(), deployed.advance.mean()


def _hand(job):
    """A hand-coded strategy on one seed: its rewards over the run [m] and its advance on the
    unseen robot over a quarter of the run [m]."""
    strategy, scenario, seed, slices, robot = job
    rewards = run(strategy, scenario, seed, slices, hexapod=make_robot(robot, scenario)).advance
    unseen = run(
        strategy, scenario, seed + UNSEEN, slices // 4, hexapod=make_robot(robot, scenario)
    )
    return rewards, unseen.advance.mean()


def _by_name(results: list, names) -> dict[str, list]:
    """Results of jobs made name by name, seed by seed -> {name: its results by seed}."""
    n = len(results) // len(names)
    return {name: results[i * n : (i + 1) * n] for i, name in enumerate(names)}


def _sd(values: np.ndarray) -> str:
    """Mean ± sd over seeds, m -> mm."""
    return f"{values.mean() * 1000:.2f} ± {values.std() * 1000:.2f}"


def paired(name: str, diff: np.ndarray) -> str:
    """One paired difference over seeds [m], in words."""
    d = diff * 1000
    return (
        f"{name}: {d.mean():+.2f} ± {d.std():.2f} mm/slice (min {d.min():+.2f}), positive on "
        f"{int((d > 0).sum())} of {d.size} seeds"
    )


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="learning_curve", description=__doc__.split("\n\n")[0])
    parser.add_argument("--seeds", type=int, default=10)
    parser.add_argument("--first-seed", type=int, default=0)
    parser.add_argument("--slices", type=int, default=5000)
    parser.add_argument("--window", type=int, default=500, help="moving window [slices]")
    parser.add_argument("--agents", nargs="+", default=list(LEARNERS), choices=list(LEARNERS))
    parser.add_argument("--jobs", type=int, default=2, help="processes")
    parser.add_argument(
        "--lookahead-slices",
        type=int,
        default=1000,
        help="slices of the lookahead's runs (its line in the figure); 0: no lookahead",
    )
    parser.add_argument(
        "--workspace-shape",
        choices=["ellipse", "disc"],
        help="workspace model (default: the sim's, ellipse)",
    )
    add_agent_arguments(parser)
    parser.add_argument("--out", default="learning_curve.png")
    parser.add_argument(
        "--save-rules",
        metavar="PATH",
        help="write the partial rules learned on the first seed to this rule file (top_rules)",
    )
    parser.add_argument(
        "--robot",
        choices=ROBOTS,
        default="kinematic",
        help="what every run walks: the kinematic model, or the MuJoCo body (learned on it, "
        "deployed on it; no lookahead: it needs the kinematic model)",
    )
    args = parser.parse_args(argv)
    if args.robot != "kinematic" and args.lookahead_slices:
        parser.error("the lookahead runs on the kinematic model only: --lookahead-slices 0")
    seeds = range(args.first_seed, args.first_seed + args.seeds)
    scenario = scenario_params("headings", args.workspace_shape)
    agents = agents_of(parser, args, args.agents)
    jobs = [
        (agent, scenario, seed, args.slices, agents[agent],
         args.save_rules if agent == "partial_rules" and seed == seeds.start else None,
         args.robot)
        for agent, seed in product(args.agents, seeds)
    ]  # fmt: skip
    hand_jobs = [
        (s, scenario, seed, args.slices, args.robot) for s, seed in product(HAND_CODED, seeds)
    ]
    with ProcessPoolExecutor(args.jobs) as pool:
        runs = list(pool.map(_learn, jobs))
        hand_runs = list(pool.map(_hand, hand_jobs))
    learned = _by_name(runs, args.agents)
    curves = {a: np.array([r[0] for r in rs]) for a, rs in learned.items()}
    blocked = {a: np.array([r[1] for r in rs]) for a, rs in learned.items()}
    deployed = {a: np.array([r[2] for r in rs]) for a, rs in learned.items()}
    coded = _by_name(hand_runs, HAND_CODED)
    hand = {s: np.array([r[0] for r in rs]) for s, rs in coded.items()}
    hand_unseen = {s: np.array([r[1] for r in rs]) for s, rs in coded.items()}
    lines = {s: r.mean(axis=1) for s, r in hand.items()}
    if args.lookahead_slices:
        lines["lookahead"] = measure(
            "lookahead", scenario, seeds, args.lookahead_slices, args.jobs
        )["advance"]
    quarter = slice(-(args.slices // 4), None)
    print(f"headings scenario on the {args.robot} robot, {scenario.workspace_shape} workspaces, "
          f"seeds {seeds.start}-"
          f"{seeds.stop - 1} x {args.slices} slices, window {args.window}, agents' defaults "
          f"except: {changed(args)}\n")  # fmt: skip
    print("| strategy | advance, last quarter [mm/slice] | blocked slices, last quarter "
          "| deployed on unseen robots [mm/slice] | first slice at basic's level | "
          "first slice at ccn's level |")  # fmt: skip
    print("| --- | --- | --- | --- | --- | --- |")
    for name, rewards in hand.items():
        print(f"| {name} (hand-coded) | {_sd(rewards[:, quarter].mean(axis=1))} | | "
              f"{_sd(hand_unseen[name])} | | |")  # fmt: skip
    if "lookahead" in lines:
        print(f"| lookahead (full state, not reactive; {args.lookahead_slices} slices) | "
              f"{_sd(lines['lookahead'])} | | | | |")  # fmt: skip
    for agent, rewards in curves.items():
        mean = moving(rewards.mean(axis=0), args.window)
        reach = [first_reach(mean, lines[s].mean()) for s in ("basic", "ccn")]
        reached = ["never" if r is None else str(r + args.window) for r in reach]
        print(f"| {agent} | {_sd(rewards[:, quarter].mean(axis=1))} | {blocked[agent].mean():.1%} "
              f"| {_sd(deployed[agent])} | {reached[0]} | {reached[1]} |")  # fmt: skip
    print()
    basic_quarter = hand["basic"][:, quarter].mean(axis=1)
    for agent, rewards in curves.items():
        print(paired(f"{agent} online - basic, last quarter", rewards[:, quarter].mean(axis=1)
                     - basic_quarter))  # fmt: skip
        for name in ("ccn", "tripod"):
            print(paired(f"{agent} deployed - {name}, unseen robots",
                         deployed[agent] - hand_unseen[name]))  # fmt: skip
    _plot(curves, lines, args.window, args.out)
    print(f"\nlearning_curve: wrote {args.out}" + (f" and {args.save_rules}" if args.save_rules
                                                    else ""))  # fmt: skip
    return 0


def _plot(curves, lines, window, path):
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
    styles = {"basic": (":", "k"), "ccn": ("--", "k"), "tripod": ("-.", "k"),
              "lookahead": ("--", "tab:red")}  # fmt: skip
    for name, values in lines.items():
        label = f"{name} (hand-coded)" if name != "lookahead" else "lookahead (full state)"
        ls, color = styles[name]
        ax.axhline(values.mean() * 1000, ls=ls, color=color, label=label)
    ax.set_xlabel("slice")
    ax.set_ylabel(f"advance per slice [mm], moving mean over {window}")
    ax.set_title("Learning on the random-heading scenario (mean ± sd over seeds)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


if __name__ == "__main__":
    sys.exit(main())
