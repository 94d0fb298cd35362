"""benchmark: what each learner costs per slice, in time and memory, against the hand-coded ccn
gait measured in the same run.

Time per slice is the marginal cost of the slices after ``--warmup`` (the partial-rule learner
holds its cap of mu = 3000 rules by then): a run of ``--slices`` slices minus a run of ``--warmup``
slices of the same seed, best of ``--repeats``, on the paper's random-heading scenario. It
includes the simulated robot, as the loop does. Memory is what the agent has learned: the rule
arrays, or the Q table's rows. Each learner is measured on each feature set (``features``). The
row before the last is the ``learned`` strategy acting alone (no learning), as the gait node
does, on the rules the first learner row ended with (at the cap), over the same slices. The
last row is ccn on the MuJoCo body (freegait_driver.mujoco_hardware) instead of the kinematic
model: its slices after ``--body-warmup`` of ``--body-slices``, best of ``--repeats``, also in
slices per second and as a realtime factor (the body's time per wall-clock time).
"""

from __future__ import annotations

import argparse
import sys
import time
from collections.abc import Callable

from freegait_lab.experiment import (
    LEARNERS,
    SCENARIOS,
    add_agent_arguments,
    agents_of,
    changed,
    learn,
    make_robot,
    run,
)
from freegait_learner.learned import Learned
from freegait_learner.partial_rules import FEATURES, PartialRuleLearner, RuleSet


def per_slice(walk: Callable[[int], object], slices: int, warmup: int, repeats: int):
    """Seconds per slice of ``walk(n)`` over the slices after ``warmup``: the best of
    ``repeats`` runs of ``slices`` minus the best of as many runs of ``warmup`` (the best of each
    apart: the least disturbed runs; the best of their differences would pick a run whose
    warm-up was disturbed and come out too small, even negative), and what ``walk(slices)``
    returned."""
    short, long, result = float("inf"), float("inf"), None
    for _ in range(repeats):
        start = time.perf_counter()
        walk(warmup)
        middle = time.perf_counter()
        result = walk(slices)
        end = time.perf_counter()
        short, long = min(short, middle - start), min(long, end - middle)
    return (long - short) / (slices - warmup), result


def learned_bytes(learner) -> tuple[int | None, int]:
    """The rules an agent holds (None for a table) and the bytes of what it has learned."""
    if isinstance(learner, PartialRuleLearner):
        rules = learner.rules
        return len(rules), sum(getattr(rules, name).nbytes for name in RuleSet.ARRAYS)
    return None, sum(row.nbytes for row in learner.q.values())


def measure(
    slices: int,
    warmup: int,
    repeats: int,
    seed: int,
    body: tuple[int, int],
    agents: dict[str, dict] | None = None,
) -> list[dict]:
    """One row per gait (each learner on each feature set): ``name``, ``seconds`` per slice,
    ``rules``, ``bytes`` (None for ccn), a learner's ``learner`` as its run ended; the last, ccn
    on the MuJoCo body over ``body`` = (slices, warm-up), with the body's ``simulated`` seconds
    per slice. ``agents``: each learner's parameters other than its defaults
    (``experiment.agents_of``)."""
    agents = agents or {}
    scenario = SCENARIOS["headings"]
    seconds, _ = per_slice(lambda n: run("ccn", scenario, seed, n), slices, warmup, repeats)
    rows = [{"name": "ccn (hand-coded)", "seconds": seconds, "rules": None, "bytes": None}]
    for agent, kind in ((a, k) for a in LEARNERS for k in FEATURES):
        params = agents.get(agent, {}) | {"features": kind}
        seconds, result = per_slice(
            lambda n, agent=agent, params=params: learn(agent, scenario, seed, n, **params),
            slices,
            warmup,
            repeats,
        )
        rules, size = learned_bytes(result.learner)
        name = f"{agent}, {kind} features"
        rows.append({"name": name, "seconds": seconds, "rules": rules, "bytes": size,
                     "learner": result.learner})  # fmt: skip

    # the learned strategy acting, as the gait node does, on the rules the first learner ended
    # with (at the cap), the robot and the rest as in ccn's row
    learner = rows[1]["learner"]
    seconds, _ = per_slice(
        lambda n: run(Learned.fixed(learner.rules, learner.params), scenario, seed, n),
        slices,
        warmup,
        repeats,
    )
    rows.append({"name": "learned strategy, acting on the paper features' partial rules",
                 "seconds": seconds, "rules": len(learner.rules), "bytes": None})  # fmt: skip

    def walk_body(n: int):
        robot = make_robot("mujoco", scenario)
        run("ccn", scenario, seed, n, hexapod=robot)
        return robot

    seconds, robot = per_slice(walk_body, *body, repeats)
    simulated = robot.hardware.body.data.time / body[0]  # its settling at the start included
    rows.append({"name": "ccn on the MuJoCo body", "seconds": seconds, "rules": None,
                 "bytes": None, "simulated": simulated})  # fmt: skip
    return rows


def table(rows: list[dict], period: float) -> list[str]:
    base = rows[0]["seconds"]
    lines = [
        f"| gait | time per slice [ms] | x ccn | share of a {period * 1000:.0f} ms slice | "
        "rules | learned [KB] |",
        "| --- | --- | --- | --- | --- | --- |",
    ]
    for r in rows:
        rules = "" if r["rules"] is None else str(r["rules"])
        size = "" if r["bytes"] is None else f"{r['bytes'] / 1024:.1f}"
        lines.append(
            f"| {r['name']} | {r['seconds'] * 1000:.3f} | {r['seconds'] / base:.1f} | "
            f"{r['seconds'] / period:.2%} | {rules} | {size} |"
        )
    return lines


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="benchmark", description=__doc__.split("\n\n")[0])
    parser.add_argument("--slices", type=int, default=9000)
    parser.add_argument("--warmup", type=int, default=6000, help="slices before timing")
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--body-slices", type=int, default=60, help="slices on the MuJoCo body")
    parser.add_argument("--body-warmup", type=int, default=20, help="of them, before timing")
    parser.add_argument(
        "--period", type=float, default=0.1, help="realtime slice period (sim slice_period) [s]"
    )
    add_agent_arguments(parser)
    args = parser.parse_args(argv)
    if not 0 < args.warmup < args.slices:
        parser.error("need 0 < --warmup < --slices")
    if not 0 < args.body_warmup < args.body_slices:
        parser.error("need 0 < --body-warmup < --body-slices")
    agents = agents_of(parser, args, list(LEARNERS))
    body = (args.body_slices, args.body_warmup)
    rows = measure(args.slices, args.warmup, args.repeats, args.seed, body, agents)
    print(f"slices {args.warmup}..{args.slices - 1}, seed {args.seed}, best of {args.repeats}, "
          f"the learners' defaults except: {changed(args)}")  # fmt: skip
    print("\n".join(table(rows, args.period)))
    body = rows[-1]
    print(f"\nthe MuJoCo body: {1 / body['seconds']:.1f} slices/s in-process, each "
          f"{body['simulated']:.2f} s of its time: {body['simulated'] / body['seconds']:.1f} x "
          "realtime")  # fmt: skip
    return 0


if __name__ == "__main__":
    sys.exit(main())
