"""policy_search: how far above the tripod the best policy of the paper's 12 features lies.

The tripod is a policy of the 12 features (``diagnose.feature_tripod``, walked as
``diagnose.TablePolicy``), but not necessarily
their best one. This is a direct policy search over a table of situations, started from it: each
round walks the present policy on the random-heading scenario (``--seeds`` robots from
``--first-seed``, ``--slices`` each), takes the ``--situations`` it visits most, and measures
every change of one of them, another valid action there and the policy as before elsewhere, on
the same robots (paired: the change's advance minus the present policy's, seed by seed). The
best change is kept when its mean gain exceeds twice its standard error, and the next round
starts from the policy with it. Where a kept change's gain comes from: at each slice of the
search's robots where the present policy meets the changed situation, the robot is forked
(``Hexapod.copy``: no heading change in a fork) and walks ``FORK_SLICES`` slices with the change,
then the present policy, against a fork that acts as before: the mean difference in advance,
slice by slice after the change, and what it is worth to a learner whose target discounts by γ
(the sum of the differences weighted γ^k); and, given ``--rules`` (a rule file), the values
those rules give the change's action and the one it replaces there. The policy found is then
walked on ``--check-seeds`` other robots against the tripod (robots the search never saw).

It is not a learner: it walks the same robots again and again. It measures what a learner of
the 12 features could reach, and where.
"""

from __future__ import annotations

import argparse
import math
import sys
from collections import Counter
from concurrent.futures import ProcessPoolExecutor

import numpy as np

from freegait_gait.rules import relations
from freegait_gait.strategies import Decision
from freegait_lab.diagnose import TablePolicy, feature_tripod
from freegait_lab.experiment import fork_advance, run, scenario_params
from freegait_learner import rulefile
from freegait_learner.learned import decision
from freegait_learner.partial_rules import (
    ACTIONS,
    evaluate,
    lifted_mask,
    situation,
    winners,
)
from freegait_msgs.robot import clockwise_neighbour
from freegait_sim.hexapod import Hexapod

SCENARIO = "headings"
FORK_SLICES = 30
"""Slices a kept change is followed for in a fork (the scenario changes heading every 20 on
average; a fork never does)."""
GAMMAS = (0.5, 0.8, 0.9, 0.95)
"""Discounts the forks' differences are weighed with (0.5: the paper's)."""


def walk(job: tuple[dict[int, int], int, int]) -> tuple[float, Counter[int]]:
    """One robot (seed) walked by the policy of ``changes``: its advance [mm/slice] and the
    situations it met."""
    changes, seed, slices = job
    policy = TablePolicy(changes)
    result = run(policy, scenario_params(SCENARIO), seed, slices)
    return float(result.advance.mean() * 1000.0), policy.visits


class Forks(TablePolicy):
    """``TablePolicy`` of ``changes`` that, wherever it meets ``situation``, forks the robot it
    walks (``hexapod``) and records the advance difference [m], slice by slice over
    ``FORK_SLICES``, of a fork taking ``action`` there against one acting as the policy does,
    both following the policy after."""

    def __init__(self, changes: dict[int, int], situation_: int, action: int, hexapod) -> None:
        super().__init__(changes)
        self.situation, self.action, self.hexapod = situation_, action, hexapod
        self.differences: list[np.ndarray] = []

    def decide(self, slice_: int, lifted, rear_margin) -> Decision:
        own = super().decide(slice_, lifted, rear_margin)
        if situation("paper", lifted, rear_margin) == self.situation:
            forks = [self._fork(decision(self.action, relations(rear_margin))), self._fork(own)]
            self.differences.append(forks[0] - forks[1])
        return own

    def _fork(self, first: Decision) -> np.ndarray:
        follow = TablePolicy(self.changes)
        return np.array(fork_advance(self.hexapod, first.up, follow, FORK_SLICES - 1))


def forked(job: tuple[dict[int, int], int, int, int, int]) -> list[np.ndarray]:
    """The ``Forks`` differences of one robot (seed) walked by the policy of ``changes``."""
    changes, s, a, seed, slices = job
    hexapod = Hexapod(scenario_params(SCENARIO))
    policy = Forks(changes, s, a, hexapod)
    run(policy, scenario_params(SCENARIO), seed, slices, hexapod=hexapod)
    return policy.differences


def words(s: int) -> str:
    """A situation of the 12 features in words."""
    up = [leg + 1 for leg in range(6) if s >> (2 * leg) & 1]
    nearer = [
        f"{leg + 1}<{clockwise_neighbour(leg + 1)}" for leg in range(6) if s >> (2 * leg + 1) & 1
    ]
    return f"up {','.join(map(str, up)) or '-'}; nearer: {' '.join(nearer) or '-'}"


def legs(action: int) -> str:
    up = [str(leg + 1) for leg in range(6) if ACTIONS[action] >> leg & 1]
    return ",".join(up) or "none"


def standard_error(values: np.ndarray, axis: int = -1) -> np.ndarray:
    """The standard error of the mean of ``values`` along ``axis`` (seeds)."""
    return values.std(axis=axis, ddof=1) / math.sqrt(values.shape[axis])


def best_change(gains: np.ndarray) -> int | None:
    """The change to keep, of ``gains`` (shape (changes, seeds): each change's gain on each
    robot): the one of largest mean gain, if that exceeds twice its standard error; else None."""
    mean = gains.mean(axis=1)
    best = int(np.argmax(mean))
    return best if mean[best] > 2.0 * standard_error(gains[best]) else None


def search(args, pool: ProcessPoolExecutor, saved: rulefile.RuleFile | None) -> dict[int, int]:
    seeds = range(args.first_seed, args.first_seed + args.seeds)
    changes: dict[int, int] = {}
    for round_ in range(1, args.rounds + 1):
        walked = list(pool.map(walk, [(changes, seed, args.slices) for seed in seeds]))
        base = np.array([advance for advance, _ in walked])
        visits = sum((v for _, v in walked), Counter())
        top = visits.most_common(args.situations)
        cover = sum(n for _, n in top) / sum(visits.values())
        print(
            f"round {round_}: the policy {base.mean():.2f} mm/slice; {len(visits)} situations "
            f"met, the {len(top)} most met {100 * cover:.1f} % of slices"
        )
        candidates = [
            (s, a, n)
            for s, n in top
            for a in range(len(ACTIONS))
            if not ACTIONS[a] & lifted_mask(s) and a != changes.get(s, feature_tripod(s))
        ]
        jobs = [({**changes, s: a}, seed, args.slices) for s, a, _ in candidates for seed in seeds]
        gains = (
            np.array([advance for advance, _ in pool.map(walk, jobs)]).reshape(
                len(candidates), len(seeds)
            )
            - base
        )
        mean, sd, se = gains.mean(axis=1), gains.std(axis=1, ddof=1), standard_error(gains)
        print("| situation | slices | action (up) | instead of | gain [mm/slice] | s.e. |")
        print("| --- | --- | --- | --- | --- | --- |")
        for k in np.argsort(-mean)[:5]:
            s, a, n = candidates[k]
            was = changes.get(s, feature_tripod(s))
            print(
                f"| {words(s)} | {n} | {legs(a)} | {legs(was)} | {mean[k]:+.3f} ± {sd[k]:.3f} "
                f"| {se[k]:.3f} |"
            )
        best = best_change(gains)
        if best is None:
            print("no change gains more than twice its standard error: the search stops")
            break
        s, a, _ = candidates[best]
        jobs = [(changes, s, a, seed, args.slices) for seed in seeds]
        differences = np.array([d for ds in pool.map(forked, jobs) for d in ds]) * 1000.0
        was = changes.get(s, feature_tripod(s))
        changes[s] = a
        print(f"kept: {words(s)}: lift {legs(a)}")
        mean = differences.mean(axis=0)
        worth = ", ".join(f"γ {g}: {np.sum(mean * g ** np.arange(len(mean))):+.1f}" for g in GAMMAS)
        print(
            f"  in forks, at its {len(differences)} slices: the advance with it minus without "
            f"[mm], slice by slice after it: {' '.join(f'{d:+.2f}' for d in mean[:6])} ... "
            f"{mean[-1]:+.2f}; the sum over {FORK_SLICES} slices {mean.sum():+.1f} (sd "
            f"{differences.sum(axis=1).std(ddof=1):.1f}), positive at "
            f"{100 * np.mean(differences.sum(axis=1) > 0):.0f} % of them; weighted γ^k: {worth}"
        )
        if saved is not None:
            rules, params = saved.rules, saved.params
            q = rules.q[winners(rules, s, params)] * 1000.0
            prefer = evaluate(rules, s, params, None, explore=False).action  # ties broken
            print(
                f"  the rules of {args.rules} value lifting {legs(a)} there at {q[a]:.3f} mm, "
                f"lifting {legs(was)} at {q[was]:.3f}; they lift {legs(prefer)}"
            )
    return changes


def check(args, changes: dict[int, int], pool: ProcessPoolExecutor) -> None:
    seeds = list(range(args.check_first_seed, args.check_first_seed + args.check_seeds))
    jobs = [(c, seed, args.check_slices) for c in ({}, changes) for seed in seeds]
    advance = np.array([a for a, _ in pool.map(walk, jobs)]).reshape(2, len(seeds))
    gain = advance[1] - advance[0]
    print(
        f"on {len(seeds)} other robots (seeds {seeds[0]}-{seeds[-1]}, {args.check_slices} slices): "
        f"the tripod {advance[0].mean():.2f} ± {advance[0].std(ddof=1):.2f}, the policy found "
        f"{advance[1].mean():.2f} ± {advance[1].std(ddof=1):.2f} mm/slice; gain "
        f"{gain.mean():+.3f} ± {gain.std(ddof=1):.3f} (s.e. "
        f"{standard_error(gain):.3f}), above the tripod on "
        f"{int((gain > 0).sum())} of {len(seeds)}"
    )


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="policy_search", description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=8)
    parser.add_argument("--first-seed", type=int, default=100)
    parser.add_argument("--slices", type=int, default=3000)
    parser.add_argument("--situations", type=int, default=18, help="most met, per round")
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--check-seeds", type=int, default=16)
    parser.add_argument("--check-first-seed", type=int, default=300)
    parser.add_argument("--check-slices", type=int, default=5000)
    parser.add_argument("--jobs", type=int, default=2, help="processes")
    parser.add_argument(
        "--rules", help="a rule file of the paper's features: its values of each kept change"
    )
    args = parser.parse_args(argv)
    try:
        saved = None if args.rules is None else rulefile.load(args.rules)
    except rulefile.RuleFileError as exc:
        parser.error(str(exc))
    if saved is not None and saved.rules.features != "paper":
        features = saved.rules.features
        parser.error(f"{args.rules}: rules of the {features!r} features, not the paper's")
    with ProcessPoolExecutor(args.jobs) as pool:
        changes = search(args, pool, saved)
        check(args, changes, pool)
    return 0


if __name__ == "__main__":
    sys.exit(main())
