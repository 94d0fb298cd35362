"""fleet_learning: one partial-rule learner for n robots, in-process, to tell what costs a fleet
slices (docs/fleet.md, "Why four robots needed more slices").

    fleet_learning --robots 1 2 4 8 --rules-every 1 8 40 --seeds 3

For each robot count and each age of the rules it learns a lockstep fleet from scratch
(``experiment.learn`` with ``robots``: robot j on seed + j, each robot's slices a stream of their
own, the fleet's slices taken in turn) and the gaits act on the rules as they were at the last
multiple of ``--rules-every`` slices of the fleet (1: the newest rules, as in lockstep; n: up to
n - 1 slices old, as a gait acting on rules that have not yet learned the fleet's latest slices).
It prints, over ``--seeds`` runs, the median number of the fleet's slices until the moving mean
(``--window`` slices, in the fleet's order) first reaches ``--level``, and the mean advance over
the last quarter of the run. So the robots' seeds, their interleaving and the rules' age are
measured apart from the transport, whose only other effect is a slice the learner never gets.
"""

from __future__ import annotations

import argparse
import copy
import sys
from concurrent.futures import ProcessPoolExecutor
from itertools import product

import numpy as np

from freegait_lab.experiment import (
    add_agent_arguments,
    agents_of,
    changed,
    learn,
    scenario_params,
)
from freegait_lab.learning_curve import first_reach, moving
from freegait_learner.partial_rules import evaluate


class HeldRules:
    """A ``learn`` behaviour: act on a copy of the learner's rules taken every ``every`` slices of
    the fleet, with the learner's exploration (its ``act``, on the copy)."""

    def __init__(self, every: int) -> None:
        self.every = every
        self.rules = None

    def __call__(self, k: int, learner, situation: int, rng: np.random.Generator) -> int:
        if k % self.every == 0:
            self.rules = copy.deepcopy(learner.rules)
        return evaluate(self.rules, situation, learner.params, rng).action


def _run(job) -> tuple[int | None, float]:
    """Slices until the level (None: never) and the advance over the last quarter [m]."""
    robots, every, seed, slices, window, level, switches = job
    behaviour = None if every == 1 else HeldRules(every)
    rewards = learn(
        "partial_rules", scenario_params("headings"), seed, slices, robots=robots,
        behaviour=behaviour, **switches,
    ).rewards  # fmt: skip
    reached = first_reach(moving(rewards, window), level)
    return (None if reached is None else reached + window), float(rewards[-slices // 4 :].mean())


def table(results: dict[tuple[int, int], list[tuple[int | None, float]]], level: float) -> list:
    """One row per robot count and age: the median slices to the level over the seeds (a seed
    that never reaches it counts as the slowest), each seed's, the last quarter's mean."""
    lines = [
        f"| robots | rules taken every [slices] | slices to {level * 1000:g} mm/slice, median "
        "| each seed | last quarter [mm/slice] |",
        "| --- | --- | --- | --- | --- |",
    ]
    for (robots, every), runs in results.items():
        reached = [r for r, _ in runs]
        median = np.median([np.inf if r is None else r for r in reached])
        each = ", ".join("never" if r is None else str(r) for r in reached)
        last = np.mean([a for _, a in runs]) * 1000
        text = "never" if np.isinf(median) else f"{median:.0f}"
        lines.append(f"| {robots} | {every} | {text} | {each} | {last:.2f} |")
    return lines


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--robots", type=int, nargs="+", default=[1, 2, 4, 8])
    parser.add_argument("--rules-every", type=int, nargs="+", default=[1, 8, 40])
    parser.add_argument("--seeds", type=int, default=3, help="runs, fleets on seeds 100 i + j")
    parser.add_argument("--slices", type=int, default=6000, help="the fleet's slices in all")
    parser.add_argument("--window", type=int, default=1000)
    parser.add_argument("--level", type=float, default=25.0, help="[mm/slice]")
    parser.add_argument("--workers", type=int, default=2)
    add_agent_arguments(parser)
    args = parser.parse_args(argv)
    switches = agents_of(parser, args, ["partial_rules"])["partial_rules"]
    if min(args.robots) < 1 or min(args.rules_every) < 1:
        parser.error("--robots and --rules-every take numbers from 1")
    cases = list(product(args.robots, args.rules_every))
    jobs = [(n, every, 100 * i, args.slices, args.window, args.level / 1000, switches)
            for (n, every), i in product(cases, range(args.seeds))]  # fmt: skip
    with ProcessPoolExecutor(args.workers) as pool:
        runs = list(pool.map(_run, jobs))
    results = {case: runs[k * args.seeds : (k + 1) * args.seeds] for k, case in enumerate(cases)}
    print(f"one learner, n robots in lockstep, random headings, {args.slices} slices of the fleet, "
          f"moving mean over {args.window}, {args.seeds} seeds, the learner's defaults except: "
          f"{changed(args)}\n")  # fmt: skip
    print("\n".join(table(results, args.level / 1000)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
