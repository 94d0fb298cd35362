"""benchmark: what each learner costs per slice, in time and memory, against the hand-coded ccn
gait measured in the same run.

Time per slice is the time of the slices from ``--warmup`` on (the partial-rule learner holds its
cap of mu = 3000 rules by then) in a run of ``--slices`` slices, timed inside the run, best of
``--repeats``, on the paper's random-heading scenario. It includes the simulated robot, as the loop
does. Memory is what the agent has learned: the rule arrays, or the Q table's rows. Each learner is
measured on each feature set (``features``). The row before the last is the ``learned`` strategy
acting alone (no learning), as the gait node does, on the rules the first learner row ended with
(at the cap), over the same slices. The last row is ccn on the MuJoCo body
(freegait_driver.mujoco_hardware) instead of the kinematic model: its slices after
``--body-warmup`` of ``--body-slices``, best of ``--repeats``, also in slices per second and as a
realtime factor (the body's time per wall-clock time).
"""

from __future__ import annotations

import argparse
import sys
import time
from collections.abc import Callable

from freegait_gait.strategies import STRATEGIES, Decision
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


def per_slice(
    walk: Callable[[int, Callable[[], None]], object], slices: int, warmup: int, repeats: int
):
    """Seconds per slice of the slices from ``warmup`` on in ``walk(slices, lap)``, which calls
    ``lap()`` as each slice begins (timed from the start of slice ``warmup`` to that of the last,
    so that what the walk does after its slices is not counted): the best of ``repeats`` runs
    (the least disturbed), and what the last walk returned. Timed inside one run, not as a long
    run minus a short one: a machine's speed moves from one run to the next, and the difference
    of two runs multiplies that swing by slices / (slices - warmup)."""
    best, result, laps = float("inf"), None, []

    def lap() -> None:
        laps.append(time.perf_counter())

    for _ in range(repeats):
        laps.clear()
        result = walk(slices, lap)
        best = min(best, laps[slices - 1] - laps[warmup])
    return best / (slices - 1 - warmup), result


class Lapped:
    """A gait strategy that calls ``lap()`` as it decides each slice, then decides as
    ``strategy`` does."""

    def __init__(self, strategy, lap: Callable[[], None]) -> None:
        self.strategy, self.lap = strategy, lap

    def decide(self, *args) -> Decision:
        self.lap()
        return self.strategy.decide(*args)


class LappedLearning:
    """A ``learn`` watch that calls ``lap()`` as each slice begins (the first, and after each
    slice learned)."""

    def __init__(self, lap: Callable[[], None]) -> None:
        self.lap = lap
        lap()

    def acted(self, *args) -> None:
        pass

    def learned(self, k: int, learner) -> None:
        self.lap()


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
    seconds, _ = per_slice(
        lambda n, lap: run(Lapped(STRATEGIES["ccn"](), lap), scenario, seed, n),
        slices,
        warmup,
        repeats,
    )
    rows = [{"name": "ccn (hand-coded)", "seconds": seconds, "rules": None, "bytes": None}]
    for agent, kind in ((a, k) for a in LEARNERS for k in FEATURES):
        params = agents.get(agent, {}) | {"features": kind}
        seconds, result = per_slice(
            lambda n, lap, agent=agent, params=params: learn(
                agent, scenario, seed, n, watch=LappedLearning(lap), **params
            ),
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
        lambda n, lap: run(
            Lapped(Learned.fixed(learner.rules, learner.params), lap), scenario, seed, n
        ),
        slices,
        warmup,
        repeats,
    )
    rows.append({"name": "learned strategy, acting on the paper features' partial rules",
                 "seconds": seconds, "rules": len(learner.rules), "bytes": None})  # fmt: skip

    def walk_body(n: int, lap: Callable[[], None]):
        robot = make_robot("mujoco", scenario)
        run(Lapped(STRATEGIES["ccn"](), lap), scenario, seed, n, hexapod=robot)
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
    if not 0 < args.warmup < args.slices - 1:
        parser.error("need 0 < --warmup < --slices - 1")
    if not 0 < args.body_warmup < args.body_slices - 1:
        parser.error("need 0 < --body-warmup < --body-slices - 1")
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
