"""diagnose: where an online learner loses advance against ccn, on the same seeds.

For each agent, learning online from scratch on the random-heading scenario, over the last
quarter of the run (mean ± sd over seeds):

* its advance, and ccn's over the same slices of the same seeds;
* exploring: the share of slices whose executed action is not a greedy one (its value below the
  best action's: winners' q, or Q), and the advance of those slices and of the greedy ones;
* blocked: the share of slices a rear border cut, and the advance they lost (S/n minus the
  advance, per slice of the run);
* held up: the share of slices that command a leg already in the air to stay up (no transfer);
* marginal: the share of slices whose gait state has CCN != 3;
* for partial rules, the winner of each executed action: the share that is the empty rule, that
  has an empty command (in accordance with every action), its order (literals in its view and
  command), its confidence c / beta, and the share of its predictions that missed (the target
  outside its interval q ± 2 eps); and the rules created per slice, with the median age (in
  slices) of the rules eliminated;
* the gap to the tripod, which is a policy of the paper's 12 features (``feature_tripod``: the
  lifted bits alone): the learned gait deployed greedily on an unseen robot (seed + 1000, a
  quarter of the run, as ``learning_curve``) against that tripod on the same robot, how often
  the greedy action departs from the tripod's, how many departures lift a part of the tripod's
  legs, and how much more the rules value the departure than the tripod's action; along the
  tripod's own run, the value the rules give its action against what it gets there (the
  learner's own target's recursion over the rewards that followed, ``Returns.of_run``); what each
  departure costs, by forking the robot (``Hexapod.copy``: no heading change in the fork) and
  walking the departure, then the greedy gait, against the tripod's action, then the same gait,
  for ``FORK_SLICES``; where the departures concentrate (``most_common_departure``); and
  online, how often the learner's greedy action is not the tripod's.

``--greedy-from`` and ``--tripod-until`` change who acts in the learning run: greedily on the
rules from that slice on (no exploration; it still learns), or the tripod of the features until
that slice, the learner learning from its actions; the rows "before" and "after the switch" then
give the advance over the ``SWITCH_WINDOW`` slices on either side.
"""

from __future__ import annotations

import argparse
import sys
from collections import Counter
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, field, replace

import numpy as np

from freegait_gait.rules import ccn, relations
from freegait_gait.strategies import Decision
from freegait_lab.experiment import (
    LEARNERS,
    add_agent_arguments,
    agents_of,
    changed,
    fork_advance,
    learn,
    run,
    scenario_params,
)
from freegait_lab.learning_curve import UNSEEN
from freegait_learner.learned import Greedy, decision
from freegait_learner.partial_rules import (
    ACTIONS,
    PartialRuleLearner,
    confidence,
    lifted_mask,
    ranked,
    situation,
    up_list,
    winners,
)
from freegait_msgs.robot import TRIPODS, up_mask
from freegait_sim.hexapod import Hexapod


def _popcount(x: np.ndarray) -> np.ndarray:
    return np.array([bin(int(v)).count("1") for v in x])


@dataclass
class Watch:
    """Records, slice by slice, what ``diagnose`` reports (``experiment.learn``'s ``watch``)."""

    slices: int
    columns: dict[str, np.ndarray] = field(default_factory=dict)
    born: dict[int, int] = field(default_factory=dict)  # rule id -> slice it was created
    ages: list[int] = field(default_factory=list)  # of eliminated rules [slices]
    created: int = 0
    # slice -> the executed action's winner's q and eps when it acted, until the slice is learned
    _winners: dict[int, tuple[float, float]] = field(default_factory=dict)

    def _set(self, name: str, k: int, value) -> None:
        if name not in self.columns:
            self.columns[name] = np.full(self.slices, np.nan)
        self.columns[name][k] = value

    def acted(self, k, learner, state, situation, action, reward, info) -> None:
        values = learner.values(situation)
        self._set("advance", k, reward)
        self._set("situation", k, situation)
        self._set("action", k, action)
        self._set("exploring", k, values[action] < values.max() - 1e-12)
        self._set("blocked", k, info["blocked"])
        self._set("lost", k, info["unblocked_advance"] - info["advance"])
        held = ACTIONS[action] & sum(1 << i for i in range(6) if state.lifted[i])
        self._set("held_up", k, bool(held))
        self._set("marginal", k, ccn(relations(state.rear_margin)) != 3)
        self._set("departs", k, learner.greedy(situation) != feature_tripod(situation))
        if isinstance(learner, PartialRuleLearner):
            r, p = learner.rules, learner.params
            w = winners(r, situation, p)[action]
            eps = r.blended_error(p)[w]
            self._winners[k] = (r.q[w], eps)  # the prediction, for when slice k is learned
            self._set("empty_rule", k, w == 0)
            self._set("empty_command", k, r.command_mask[w] == 0)
            order = _popcount(r.view_mask[[w]]) + _popcount(r.command_mask[[w]])
            self._set("order", k, order[0])
            self._set("confidence", k, confidence(r.i[w], p.beta, p.eta) / p.beta)

    def learned(self, k, learner) -> None:
        if not isinstance(learner, PartialRuleLearner):
            return
        if learner.target is not None:  # slice j learned (n_step - 1 slices back)
            j = k - learner.params.n_step + 1
            q, eps = self._winners.pop(j)
            self._set("missed", j, abs(learner.target - q) > 2.0 * eps)
        self.created += len(learner.created_ids)
        for rule in learner.created_ids:
            self.born[rule] = k
        self.ages += [k - self.born.pop(rule) for rule in learner.removed_ids if rule in self.born]


TRIPOD_MASKS = [up_mask([leg in tripod for leg in range(1, 7)]) for tripod in TRIPODS]
"""Up masks of the two tripods, {1, 4, 5} and {2, 3, 6}."""


def feature_tripod(situation: int) -> int:
    """The tripod as a policy of the 12 features (an index into ``ACTIONS``): it reads only the
    lifted bits. If a leg of {1, 4, 5} is in the air, lift {2, 3, 6}, else lift {1, 4, 5}; the
    lifted legs come down, as every action of the learner with ``descend`` has them (after a
    step out of phase, a leg of the triple to lift can still be in the air: it comes down)."""
    lifted = lifted_mask(situation)
    first, second = TRIPOD_MASKS
    up = (second if lifted & first else first) & ~lifted
    return int(np.flatnonzero(ACTIONS == up)[0])


class TablePolicy:
    """``feature_tripod`` as a gait strategy (for ``experiment.run``), with the situations of
    ``changes`` ({situation: action index}) acting otherwise; it counts the situations it meets
    (``visits``) and, given a learner, records the value the learner gives each action it takes
    [m] (its situations then of the learner's features)."""

    name = "table_policy"

    def __init__(self, changes: dict[int, int] | None = None, learner=None) -> None:
        self.changes = changes or {}
        self.learner = learner
        self.visits: Counter[int] = Counter()
        self.values: list[float] = []

    def decide(self, slice_: int, lifted, rear_margin) -> Decision:
        kind = "paper" if self.learner is None else self.learner.params.features
        s = situation(kind, lifted, rear_margin)
        self.visits[s] += 1
        action = self.changes.get(s, feature_tripod(s))
        if self.learner is not None:
            self.values.append(float(self.learner.values(s)[action]))
        return decision(action, relations(rear_margin))


FORK_SLICES = 21
"""Slices a departure is followed for in a fork: its own and 20 more, the mean interval between
heading changes of the scenario (a fork has none)."""


class AgainstTripod:
    """A learner's greedy gait (``learned.Greedy``) on ``hexapod`` that records, at each slice
    where its action is not ``feature_tripod``'s, whether it lifts a part of the tripod's legs,
    how much more the learner values it (its value minus the tripod action's [m]), its situation
    and action, and what it costs: the advance of a fork of the robot that takes the tripod's
    action, then the greedy gait, minus that of one that takes the departure, then the same
    gait, over ``FORK_SLICES`` [m]."""

    name = "greedy"

    def __init__(self, learner, hexapod: Hexapod) -> None:
        self.learner = learner
        self.gait = Greedy(learner)  # what follows the first slice in a fork
        self.hexapod = hexapod
        self.departed: list[tuple[int, int]] = []  # (situation, action)
        self.preferred_by: list[float] = []
        self.cost: list[float] = []

    def decide(self, slice_: int, lifted, rear_margin) -> Decision:
        s = situation(self.learner.params.features, lifted, rear_margin)
        action, tripod = self.learner.greedy(s), feature_tripod(s)
        if action != tripod:
            values = self.learner.values(s)
            self.departed.append((s, action))
            self.preferred_by.append(float(values[action] - values[tripod]))
            tried = [
                sum(fork_advance(self.hexapod, up_list(ACTIONS[a]), self.gait, FORK_SLICES - 1))
                for a in (tripod, action)
            ]
            self.cost.append(tried[0] - tried[1])
        return decision(action, relations(rear_margin))

    @property
    def partial(self) -> list[bool]:
        """For each departure, whether it lifts a part of the tripod's legs."""
        return [bool((ACTIONS[a] & ~ACTIONS[feature_tripod(s)]) == 0) for s, a in self.departed]


SHARED_DEPTH = 12
"""Most relevant rules of each action compared in the row "rules the two actions share"."""


def most_common_departure(greedy: AgainstTripod, watch: Watch, learner) -> dict[str, float]:
    """The deployed departures' most common (situation, action): its share of the departures,
    how often the learning run met that situation and executed there that action and the
    tripod's, and, for partial rules, the share of the departure's ``SHARED_DEPTH`` most
    relevant rules that are among the tripod action's (rules that value both alike)."""
    if not greedy.departed:
        return {}
    pairs, counts = np.unique(np.array(greedy.departed), axis=0, return_counts=True)
    (s, action), n = pairs[np.argmax(counts)], counts.max()
    met = watch.columns["situation"] == s
    executed = watch.columns["action"][met]
    tripod = feature_tripod(int(s))
    out = {
        "top_share": n / len(greedy.departed),
        "top_met": met.mean(),
        "top_tried": np.sum(executed == action),
        "top_tripod": np.sum(executed == tripod),
    }
    if isinstance(learner, PartialRuleLearner):  # in order of relevance (pessimism off)
        by_relevance = replace(learner.params, pessimism=0)
        top = ranked(learner.rules, int(s), by_relevance, SHARED_DEPTH)
        out["top_shared"] = np.isin(top[:, action], top[:, tripod]).mean()
    return out


SWITCH_WINDOW = 2000
"""Slices on either side of a change of who acts, for the rows "before" and "after"."""


@dataclass(frozen=True)
class Acting:
    """Who chooses the executed actions of a learning run (``experiment.learn``'s
    ``behaviour``): the tripod of the features before slice ``tripod_until``, the learner's
    greedy action (no exploration) from slice ``greedy_from`` on, else the learner's own."""

    greedy_from: int | None = None
    tripod_until: int = 0

    def __call__(self, k: int, learner, situation: int, rng: np.random.Generator) -> int:
        if k < self.tripod_until:
            return feature_tripod(situation)
        if self.greedy_from is not None and k >= self.greedy_from:
            return learner.greedy(situation)
        return learner.act(situation, rng)

    @property
    def switch(self) -> int | None:
        """The first slice of the last change of who acts (None: the learner acts throughout)."""
        return self.greedy_from if self.greedy_from is not None else (self.tripod_until or None)


def _diagnose(job) -> dict[str, float]:
    agent, params, seed, slices, overrides, acting = job
    watch = Watch(slices)
    learner = learn(agent, params, seed, slices, watch=watch, behaviour=acting, **overrides).learner
    robot = Hexapod(params)
    greedy = AgainstTripod(learner, robot)
    deployed = run(greedy, params, seed + UNSEEN, slices // 4, hexapod=robot).advance.mean()
    along = TablePolicy(learner=learner)
    walked = run(along, params, seed + UNSEEN, slices // 4).advance
    tripod = walked.mean()
    # what the rules give the tripod's action along its own run, against what it gets there
    # (the learner's own target; the last slices dropped: no run after them)
    tail = 200
    returns = learner.returns.of_run(walked)[:-tail]
    last = slice(-(slices // 4), None)
    cols = {name: col[last] for name, col in watch.columns.items()}
    exploring = cols["exploring"].astype(bool)
    out = {
        "advance": cols["advance"].mean(),
        "ccn": run("ccn", params, seed, slices).advance[last].mean(),
        "exploring": exploring.mean(),
        "advance_exploring": cols["advance"][exploring].mean() if exploring.any() else np.nan,
        "advance_greedy": cols["advance"][~exploring].mean(),
        "blocked": cols["blocked"].mean(),
        "lost": cols["lost"].mean(),
        "held_up": cols["held_up"].mean(),
        "marginal": cols["marginal"].mean(),
        "deployed": deployed,
        "tripod": tripod,
        "departures": len(greedy.partial) / (slices // 4),
        "partial": np.mean(greedy.partial) if greedy.partial else np.nan,
        "preferred_by": np.mean(greedy.preferred_by) if greedy.preferred_by else np.nan,
        "tripod_value": np.mean(along.values[:-tail]),
        "tripod_return": np.mean(returns),
        "cost": np.mean(greedy.cost) if greedy.cost else np.nan,
        "worse": np.mean(np.array(greedy.cost) > 0) if greedy.cost else np.nan,
        "online_departures": cols["departs"].mean(),
    } | most_common_departure(greedy, watch, learner)
    if acting.switch is not None:
        k, w = acting.switch, SWITCH_WINDOW
        out["before"] = watch.columns["advance"][max(k - w, 0) : k].mean()
        out["after"] = watch.columns["advance"][k : k + w].mean()
        out["departs_before"] = watch.columns["departs"][max(k - w, 0) : k].mean()
        out["departs_after"] = watch.columns["departs"][k : k + w].mean()
    if "order" in cols:
        out |= {
            name: np.nanmean(cols[name])  # missed: the last n_step - 1 slices are not learned
            for name in ("empty_rule", "empty_command", "order", "confidence", "missed")
        }
        out["created"] = watch.created / slices
        out["age"] = float(np.median(watch.ages)) if watch.ages else np.nan
    return out


ROWS = [
    ("advance", "advance online [mm/slice]", 1000, ".2f"),
    ("ccn", "ccn, same seeds and slices [mm/slice]", 1000, ".2f"),
    ("exploring", "slices exploring (action not greedy)", 100, ".1f%"),
    ("advance_exploring", "advance of those [mm/slice]", 1000, ".2f"),
    ("advance_greedy", "advance of the greedy slices [mm/slice]", 1000, ".2f"),
    ("blocked", "slices blocked", 100, ".1f%"),
    ("lost", "advance lost to cuts [mm/slice]", 1000, ".2f"),
    ("held_up", "slices holding a lifted leg up", 100, ".1f%"),
    ("marginal", "slices in a marginal state (CCN != 3)", 100, ".1f%"),
    ("empty_rule", "winner is the empty rule", 100, ".1f%"),
    ("empty_command", "winner has an empty command", 100, ".1f%"),
    ("order", "winner's order (literals)", 1, ".2f"),
    ("confidence", "winner's confidence c / beta", 1, ".2f"),
    ("missed", "winner's prediction missed (outside q ± 2 eps)", 100, ".1f%"),
    ("created", "rules created per slice", 1, ".2f"),
    ("age", "median age of eliminated rules [slices]", 1, ".0f"),
    ("deployed", "deployed greedily on the unseen robot [mm/slice]", 1000, ".2f"),
    ("tripod", "the tripod of the 12 features, same robot [mm/slice]", 1000, ".2f"),
    ("departures", "deployed slices whose action is not the tripod's", 100, ".2f%"),
    ("partial", "of those, a part of the tripod's legs", 100, ".1f%"),
    ("preferred_by", "value of the departure over the tripod's action [mm]", 1000, ".2f"),
    ("tripod_value", "value of the tripod's action along its own run [mm]", 1000, ".2f"),
    ("tripod_return", "what the tripod gets there (the learner's target) [mm]", 1000, ".2f"),
    ("cost", f"a departure's cost over {FORK_SLICES} slices, forked [mm]", 1000, ".1f"),
    ("worse", "departures that lose in the fork", 100, ".0f%"),
    ("top_share", "departures in their most common situation and action", 100, ".1f%"),
    ("top_met", "that situation, in the learning run", 100, ".2f%"),
    ("top_tried", "there, the departure executed while learning [slices]", 1, ".0f"),
    ("top_tripod", "there, the tripod's action executed while learning [slices]", 1, ".0f"),
    (
        "top_shared",
        f"there, the departure's {SHARED_DEPTH} most relevant rules among the tripod's",
        100,
        ".0f%",
    ),
    ("online_departures", "online slices whose greedy action is not the tripod's", 100, ".2f%"),
    ("before", f"{SWITCH_WINDOW} slices before the switch [mm/slice]", 1000, ".2f"),
    ("after", f"{SWITCH_WINDOW} slices after it [mm/slice]", 1000, ".2f"),
    ("departs_before", "greedy action not the tripod's, before the switch", 100, ".1f%"),
    ("departs_after", "greedy action not the tripod's, after it", 100, ".1f%"),
]


def table(results: dict[str, list[dict[str, float]]]) -> list[str]:
    """One row per quantity, one column per agent: mean ± sd over seeds."""
    agents = list(results)
    lines = ["| last quarter of the run | " + " | ".join(agents) + " |"]
    lines.append("| --- |" + " --- |" * len(agents))
    for key, label, scale, fmt in ROWS:
        cells = []
        for agent in agents:
            values = np.array([r.get(key, np.nan) for r in results[agent]], dtype=float) * scale
            if np.all(np.isnan(values)):
                cells.append("")
                continue
            pct = fmt.endswith("%")
            f = fmt.rstrip("%")
            mean, sd = np.nanmean(values), np.nanstd(values)
            cells.append(f"{mean:{f}}{'%' if pct else ''} ± {sd:{f}}")
        lines.append(f"| {label} | " + " | ".join(cells) + " |")
    return lines


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="diagnose", description=__doc__.split("\n\n")[0])
    parser.add_argument("--seeds", type=int, default=10)
    parser.add_argument("--first-seed", type=int, default=0)
    parser.add_argument("--slices", type=int, default=20000)
    parser.add_argument("--agents", nargs="+", default=list(LEARNERS), choices=list(LEARNERS))
    add_agent_arguments(parser)
    parser.add_argument("--workspace-shape", choices=["ellipse", "disc"])
    parser.add_argument(
        "--greedy-from", type=int, metavar="SLICE", help="act greedily from this slice on"
    )
    parser.add_argument(
        "--tripod-until",
        type=int,
        default=0,
        metavar="SLICE",
        help="the tripod of the features acts before this slice (then greedy, by default)",
    )
    parser.add_argument("--jobs", type=int, default=2, help="processes")
    args = parser.parse_args(argv)
    agents = agents_of(parser, args, args.agents)
    greedy_from = args.greedy_from
    if greedy_from is None and args.tripod_until:
        greedy_from = args.tripod_until
    acting = Acting(greedy_from, args.tripod_until)
    params = scenario_params("headings", args.workspace_shape)
    seeds = range(args.first_seed, args.first_seed + args.seeds)
    jobs = [
        (agent, params, seed, args.slices, agents[agent], acting)
        for agent in args.agents
        for seed in seeds
    ]
    with ProcessPoolExecutor(args.jobs) as pool:
        rows = list(pool.map(_diagnose, jobs))
    results = {
        agent: rows[i * len(seeds) : (i + 1) * len(seeds)] for i, agent in enumerate(args.agents)
    }
    print(
        f"headings scenario, {params.workspace_shape} workspaces, seeds {seeds.start}-"
        f"{seeds.stop - 1}, {args.slices} slices, agents' defaults except: "
        f"{changed(args)}; acting: {acting}\n"
    )
    print("\n".join(table(results)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
