"""physics: the gaits on the MuJoCo body (freegait_driver.mujoco_hardware) against the kinematic
model they were designed on, over seeds.

    physics [--strategies basic ccn tripod learned] [--rules out/rules.json]
            [--scenarios headings scarce] [--seeds 10] [--slices 300]
            [--slice-duration 1 0.5] [--no-rolling]

Each strategy walks each seed's robot of each scenario on the body (the driver's robot, its
interlock included) for ``--slices`` slices; ``learned`` is the greedy gait of the rules in
``--rules`` (learned on the kinematic model, deployed on the body); ``random`` commands one of the
18 stable up sets at random every slice (seeded), the stability rule's whole range. Per run: the
measured advance [mm/slice]; falls; whether the driver stopped on a reading that broke the
stability rule (the run ends there); the smallest static stability margin (of the feet on the
ground: those that carried load within ``contact_memory``), the control steps on fewer than three
loaded feet (rocks) and the largest foot slip over the run; and the kinematic model's advance
for the same commands (the plan of each slice), its correlation with the measured one slice by
slice and the mean error. The last line times the body against the kinematic model in the same
run (slices per second, in-process, the gait's decision included).
"""

from __future__ import annotations

import argparse
import math
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from itertools import product

import numpy as np

from freegait_driver.mujoco_hardware import MujocoHardwareParams
from freegait_driver.robot import UnstableReadingError
from freegait_gait.rules import relations
from freegait_gait.strategies import STRATEGIES, Decision
from freegait_lab.experiment import SCENARIOS, make_robot, run
from freegait_learner import rulefile
from freegait_learner.learned import Greedy
from freegait_learner.partial_rules import ACTIONS, PartialRuleLearner, up_list


class RandomStable:
    """Every slice one of the 18 stable up sets (``ACTIONS``), drawn uniformly."""

    name = "random"

    def __init__(self, seed: int) -> None:
        self.rng = np.random.default_rng([seed, 3])

    def decide(self, slice_: int, lifted, rear_margin) -> Decision:
        up = up_list(ACTIONS[self.rng.integers(len(ACTIONS))])
        return Decision(up=up, relations=relations(rear_margin), virtual="", allowed=up)


def strategy_of(name: str, rules_file: str | None, seed: int):
    """A gait strategy by name; ``learned``: the greedy gait of the rules of ``rules_file``;
    ``random``: ``RandomStable``."""
    if name == "random":
        return RandomStable(seed)
    if name != "learned":
        return STRATEGIES[name]()
    saved = rulefile.load(rules_file)
    return Greedy(PartialRuleLearner(saved.params, saved.rules))


def walk(
    name: str,
    scenario: str,
    seed: int,
    slices: int,
    rules_file: str | None,
    body: dict,
) -> dict:
    """One run on the body (``body``: its parameters other than the defaults,
    ``MujocoHardwareParams``): per-slice measured and planned advance [m], and its safety."""
    robot = make_robot("mujoco", SCENARIOS[scenario], **body)
    state, _ = robot.reset(seed=seed)
    strategy = strategy_of(name, rules_file, seed)
    measured, planned, stopped = [], [], False
    start, began = time.perf_counter(), robot.hardware.body.data.time
    try:
        for _ in range(slices):
            up = strategy.decide(state.slice, state.lifted, state.rear_margin).up
            state, advance, *_ = robot.step(up)
            measured.append(advance)
            planned.append(robot.hardware.planned)
    except UnstableReadingError:
        stopped = True
    seconds = time.perf_counter() - start
    safety = robot.hardware.safety
    walked = robot.hardware.body.data.time - began  # the body's time over the slices [s]
    return {
        "measured": np.array(measured),
        "planned": np.array(planned),
        "stopped": stopped,
        "falls": safety.falls,
        "margin": safety.min_margin,
        "rocks": safety.rocks,
        "slip": safety.max_slip,
        "seconds": seconds,
        "walked": walked,
    }


def _walk(job) -> dict:
    return walk(*job)


def kinematic_rate(scenario: str, seeds: range, slices: int) -> float:
    """Slices per second of the kinematic model with ccn, in-process."""
    start = time.perf_counter()
    for seed in seeds:
        run("ccn", SCENARIOS[scenario], seed, slices)
    return len(seeds) * slices / (time.perf_counter() - start)


def row(duration: float, scenario: str, name: str, runs: list[dict]) -> str:
    measured = np.array([r["measured"].mean() * 1000 for r in runs])
    planned = np.array([r["planned"].mean() * 1000 for r in runs])
    a = np.concatenate([r["measured"] for r in runs]) * 1000
    b = np.concatenate([r["planned"] for r in runs]) * 1000
    corr = float(np.corrcoef(a, b)[0, 1]) if a.std() > 0 and b.std() > 0 else math.nan
    margin = min(r["margin"] for r in runs)
    per_second = sum(r["measured"].sum() for r in runs) / sum(r["walked"] for r in runs) * 1000
    return (
        f"| {duration:g} | {scenario} | {name} | {measured.mean():.2f} ± {measured.std():.2f} | "
        f"{per_second:.1f} | "
        f"{planned.mean():.2f} ± {planned.std():.2f} | {corr:.3f} | {np.mean(a - b):+.2f} | "
        f"{sum(r['falls'] for r in runs)} | {sum(r['stopped'] for r in runs)} of {len(runs)} | "
        f"{margin * 1000:.1f} | {sum(r['rocks'] for r in runs)} | "
        f"{max(r['slip'] for r in runs) * 1000:.1f} |"
    )


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="physics", description=__doc__.split("\n\n")[0])
    parser.add_argument("--strategies", nargs="+", default=["basic", "ccn", "tripod"])
    parser.add_argument("--rules", help="rule file of the learned strategy")
    parser.add_argument("--scenarios", nargs="+", default=["headings", "scarce"], choices=SCENARIOS)
    parser.add_argument("--seeds", type=int, default=10)
    parser.add_argument("--slices", type=int, default=300)
    parser.add_argument(
        "--slice-duration",
        type=float,
        nargs="+",
        default=[MujocoHardwareParams.slice_duration],
        help="durations of a slice on the body [s], each measured in turn",
    )
    parser.add_argument(
        "--no-rolling",
        action="store_true",
        help="the plan's points are the feet's centres: no carrying them by how far the feet roll",
    )
    parser.add_argument("--jobs", type=int, default=2, help="processes")
    args = parser.parse_args(argv)
    if "learned" in args.strategies and not args.rules:
        parser.error("the learned strategy needs --rules")
    seeds = range(args.seeds)
    jobs = list(product(args.slice_duration, args.scenarios, args.strategies, seeds))
    with ProcessPoolExecutor(args.jobs) as pool:
        off = {"rolling": False} if args.no_rolling else {}
        work = [(n, sc, s, args.slices, args.rules, {"slice_duration": d} | off)
                for d, sc, n, s in jobs]  # fmt: skip
        runs = list(pool.map(_walk, work))
    by = {}
    for (duration, scenario, name, _), one in zip(jobs, runs, strict=True):
        by.setdefault((duration, scenario, name), []).append(one)
    print(
        f"MuJoCo body, {args.seeds} seeds x {args.slices} slices per run (a stopped run ends "
        f"there){', rolling off' if args.no_rolling else ''}\n\n"
        "| slice [s] | scenario | strategy | measured advance [mm/slice] | advance per second of "
        "the body [mm/s] | kinematic model, same commands | correlation by slice | mean error "
        "[mm] | falls | driver stopped | smallest stability margin [mm] | control steps on fewer "
        "than three loaded feet | largest slip [mm] |\n"
        "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"
    )
    for (duration, scenario, name), group in by.items():
        print(row(duration, scenario, name, group))
    body = sum(len(r["measured"]) for r in runs) / sum(r["seconds"] for r in runs)
    kinematic = kinematic_rate(args.scenarios[0], range(min(args.seeds, 3)), args.slices)
    print(
        f"\nspeed, in-process, one process: the body {body:.1f} slices/s, the kinematic model "
        f"{kinematic:.0f} slices/s ({kinematic / body:.0f}x)"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
