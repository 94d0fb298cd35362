"""The partial-rule reinforcement-learning algorithm (SPEC §3; Porta & Celaya, JAIR 23, 2005).

Pure Python + numpy, readable top to bottom: situation features, the rule set (packed bit masks in
numpy arrays), action evaluation, statistics update, rule creation and elimination.

Situation: with the ``paper`` features (the default), 12 binary features, two per leg (bit
``2*(leg-1)``: the leg is lifted; bit ``2*(leg-1)+1``: the leg is nearer to its rear border than
its clockwise neighbour); the ``margins`` set adds two bits per leg on its rear margin
(``margin_features``).
Actions: the 18 sets of legs up with no two neighbours (bit ``leg-1`` set = up).
A rule (view, command) is active when ``situation & view_mask == view_values`` and in accordance
with an action when ``action & command_mask == command_values``.
"""

from __future__ import annotations

import math
from collections.abc import Hashable, Sequence
from dataclasses import dataclass, field
from functools import cache

import numpy as np

from freegait_gait.rules import relations
from freegait_learner.returns import Returns
from freegait_msgs.checks import FEATURE_BITS
from freegait_msgs.params import param
from freegait_msgs.robot import CIRCUIT, STABLE_UP_MASKS, clockwise_neighbour

ACTIONS = np.array(STABLE_UP_MASKS, dtype=np.int64)
"""The 18 valid actions as 6-bit up masks."""
ACTION_INDEX = np.arange(len(ACTIONS))
"""Each action's index into ``ACTIONS`` (an action's row in ``RuleSet.situation_rules``)."""
KEPT_SITUATIONS = 256
"""At most this many situations' active rules are kept between changes of the rule set
(``RuleSet.situation_rules``)."""


@dataclass(frozen=True)
class PartialRuleParams:
    """Parameters of the learner; each ``doc`` says where the default comes from. The defaults
    are the configuration the README's results are measured with. The switches (``descend`` to
    ``support``) are our changes to JAIR's algorithm, each on by default; off, that part is
    JAIR's (docs/learner.md, "The learner, measured"). ``PRESETS`` has the paper's algorithm."""

    gamma: float = param(
        0.9,
        "Discount factor gamma [1] (our choice, with n_step and average_values: what a "
        "departure from the tripod costs comes slices after it; 0.5, the paper preset's, was our "
        "first choice, docs/learner.md).",
    )
    alpha: float = param(
        0.02,
        "Floor of the learning rate m = max(alpha, 1/(n+1)), n the rule's updates so far: an "
        "average until 1/(n+1) reaches alpha (SPEC's Venturini averaging; n rather than the "
        "confidence index i, which can drop) [1] (our choice: 0.05 before, docs/learner.md).",
    )
    beta: float = param(0.8, "Maximum confidence beta < 1 [1] (JAIR's figure).")
    eta: float = param(
        50.0,
        "Confidence index at which the confidence reaches beta (our choice: JAIR's figure has "
        "7; a rule must then have predicted well 50 times before it wins on its own error, "
        "docs/learner.md).",
    )
    tau: int = param(5, "At most tau new rules per slice (our choice; JAIR names the bound).")
    mu: int = param(
        3000, "Cap on the number of rules mu (our choice: 1000 before, docs/learner.md)."
    )
    redundancy: float = param(
        0.01,
        "A rule is redundant when a more general rule's value is within this [m] and its error "
        "is not larger (our choice of the test JAIR leaves open).",
    )
    initial_error: float = param(
        0.05,
        "Error e of a rule before its first update [m] (our choice: about the largest reward, so "
        "that the first intervals explore).",
    )
    descend: bool = param(
        True,
        "A leg in the air always descends: the actions of a situation are the stable up sets of "
        "the legs on the ground (our choice: holding a lifted leg up never carries it anywhere; "
        "off: every stable up set, as in JAIR's task).",
    )
    fading: bool = param(
        True,
        "Exploration samples each winner's q from q +- 2 eps / sqrt(n + 1), n its updates, "
        "fading as its estimate firms up (our choice; off: q +- 2 eps, JAIR).",
    )
    command_winners: bool = param(
        True,
        "Only rules with a command (and the empty rule) can win an action: a rule with an empty "
        "command would give every action the same value (our choice; off: any rule, JAIR).",
    )
    tie_break: bool = param(
        True,
        "Actions whose guesses tie (one rule wins them all) are ranked by their next most "
        "relevant rules (our choice; off: the first action, which favoured fewer legs up).",
    )
    create_on_miss: bool = param(
        True,
        "Create rules when the target falls outside the winner's interval q +- 2 eps (our "
        "choice; off: when the winner's error exceeds the empty rule's e, JAIR).",
    )
    n_step: int = param(
        3,
        "Rewards in a target before it bootstraps: q* = c (r + gamma r' + ... + gamma^n v), a "
        "slice learned n - 1 slices after it ran (our switch, freegait_learner.returns; 1: the "
        "paper's one-step target, the paper preset).",
    )
    average_values: bool = param(
        True,
        "The target scaled by c = 1 - gamma: values of a reward's order [m per slice], not its "
        "discounted sum (a constant reward r gives (1 - gamma^n) r / (1 - (1 - gamma) gamma^n), "
        "0.29 r at gamma 0.9 and n_step 3), and the bootstrapped value damped to (1 - gamma) "
        "gamma^n (our switch, freegait_learner.returns; off: discounted sums, the paper's and the "
        "paper preset's).",
    )
    consolidate: int = param(
        5000,
        "Slices learned after which the learner consolidates what it knows: it acts greedily "
        "(no exploration), creates no rules, and each rule's q and e average all its updates "
        "(no learning-rate floor alpha) (our switch, a quarter of the README's budget of 20000 "
        "slices; 0: never, the paper's and the paper preset's; docs/studies.md, "
        '"Online learning that stops paying").',
    )
    pessimism: int = param(
        0,
        "Once consolidating, each action is valued by the lowest q among its this many most "
        "relevant rules (the empty rule where it has fewer), not by its winner's alone: a rule "
        "fitted on a wider view is overruled by one that knows the situation better (our "
        "switch; 0 or 1: the winner's, the paper's; docs/studies.md, \"Online learning that "
        'stops paying").',
    )
    support: float = param(
        0.1,
        "Once consolidating, the greedy choice is among the actions the rules have experience "
        "of: an action's support is the most updates of an active rule that singles it out "
        "among the situation's actions (its command sets every leg that can move), and an "
        "action whose support is below this fraction of the best-supported action's is not a "
        "candidate (every action is where no rule singles one out) (our switch, as "
        "batch-constrained offline RL keeps to the actions of its data; 0: every action, the "
        "paper's and the paper preset's; docs/studies.md, "
        '"Keeping to what the rules know").',
    )
    features: str = param(
        "paper",
        "The situation's features: paper, the paper's 12 bits; margins, those and two bits per "
        "leg on its rear margin, below 10 mm and below 25 mm (24 bits, beyond the paper; "
        "docs/studies.md).",
    )

    def __post_init__(self) -> None:
        check_features(self.features)
        check_support(self.support)


PRESETS: dict[str, dict[str, int | float | bool]] = {
    "paper": {"gamma": 0.5, "n_step": 1, "average_values": False, "consolidate": 0,
              "support": 0.0},
    "jair": {"gamma": 0.5, "n_step": 1, "average_values": False, "consolidate": 0,
             "support": 0.0, "alpha": 0.05, "eta": 7.0, "mu": 1000, "descend": False,
             "fading": False, "command_winners": False, "tie_break": False,
             "create_on_miss": False},
}  # fmt: skip
"""The paper's algorithm, as parameters that differ from the defaults (docs/learner.md, "The
learner, measured"). ``paper``: the paper's one-step target at gamma 0.5, learning and exploring
throughout, with our other changes to JAIR's algorithm (``descend`` to ``create_on_miss``, mu,
eta, alpha) as by default: the learner of the README's second row (our defaults until
2026-12-22). ``jair``: every change of ours off, and JAIR's figure's eta with our first mu and
alpha: the learner as it was before the diagnosis. The node's files:
``config/learner_<name>.yaml``, a layer on top of ``config/learner.yaml``."""


def features(lifted: Sequence[bool], rear_margin: Sequence[float], rels: str | None = None) -> int:
    """The 12-bit situation (SPEC §3) of a slice's leg states (``rels``: their relations, if
    known)."""
    rels = relations(rear_margin) if rels is None else rels
    s = 0
    for k, leg in enumerate(CIRCUIT):
        if lifted[leg - 1]:
            s |= 1 << (2 * (leg - 1))
        if rels[k] == ">":  # leg is nearer its border than its clockwise neighbour CIRCUIT[k+1]
            s |= 1 << (2 * (leg - 1) + 1)
    return s


MARGIN_LEVELS = (0.010, 0.025)
"""The ``margins`` set's two rear-margin levels [m]: about a quarter and two thirds of a slice's
advance of the tripod on the default workspaces (40 mm), so a leg below the first blocks the next
slice's advance if it stays down, and one below the second limits it."""


def margin_features(
    lifted: Sequence[bool], rear_margin: Sequence[float], rels: str | None = None
) -> int:
    """The 24-bit situation of the ``margins`` set: the paper's 12 bits, then for each leg (bits
    ``12 + 2*(leg-1) + j``) whether its rear margin is below ``MARGIN_LEVELS[j]``."""
    s = features(lifted, rear_margin, rels)
    for leg in range(6):
        for j, level in enumerate(MARGIN_LEVELS):
            if rear_margin[leg] < level:
                s |= 1 << (12 + 2 * leg + j)
    return s


FEATURES = {"paper": features, "margins": margin_features}
"""The feature sets by name; ``freegait_msgs.checks.FEATURE_BITS`` has their widths."""


def check_features(name: str) -> None:
    """ValueError unless ``name`` is a feature set (a learner's ``features`` parameter)."""
    if name not in FEATURES:
        raise ValueError(f"features must be one of {sorted(FEATURES)}, not {name!r}")


def check_support(support: float) -> None:
    """Raise ``ValueError`` unless ``support`` (a learner's parameter) is a fraction in [0, 1]."""
    if not 0.0 <= support <= 1.0:
        raise ValueError(f"support {support} out of [0, 1]")


def situation(
    feature_set: str, lifted: Sequence[bool], rear_margin: Sequence[float], rels: str | None = None
) -> int:
    """The situation of a slice's leg states in ``feature_set`` (``rels``: their relations, if
    known)."""
    return FEATURES[feature_set](lifted, rear_margin, rels)


def up_list(action: int) -> list[bool]:
    """An action mask -> 6 booleans, index = leg - 1."""
    return [bool(action >> i & 1) for i in range(6)]


def confidence(i: np.ndarray, beta: float, eta: float) -> np.ndarray:
    """c = f(i): smoothstep from 0 at i = 0 to beta at i = eta, then beta (JAIR: sigmoid-like,
    non-decreasing, in [0, beta])."""
    # np.clip's Python wrapper costs more than its arithmetic on these arrays: the same bounds
    x = np.minimum(np.maximum(np.asarray(i, dtype=np.float64) / eta, 0.0), 1.0)
    return beta * x * x * (3.0 - 2.0 * x)


CONFIDENCE_TABLE = 4096
"""The largest eta whose confidences of integer indexes are looked up, not computed
(``confidences``)."""


@cache
def _confidence_table(beta: float, eta: float) -> np.ndarray:
    """``confidence`` of 0, 1, ... up to the first index at or above eta, where it is beta;
    read-only."""
    table = confidence(np.arange(math.ceil(eta) + 1), beta, eta)
    table.flags.writeable = False
    return table


def confidences(i: np.ndarray, beta: float, eta: float) -> np.ndarray:
    """``confidence`` of integer indexes >= 0, bit for bit, looked up in a table (a third of the
    cost of the formula's seven array passes, asked three times a slice): an index beyond eta
    looks up eta's, beta. An eta outside (0, ``CONFIDENCE_TABLE``] is computed."""
    if not 0.0 < eta <= CONFIDENCE_TABLE:
        return confidence(i, beta, eta)
    return _confidence_table(beta, eta).take(i, mode="clip")


@dataclass
class RuleSet:
    """Rules as parallel arrays (row 0 is the empty rule; rows ``< n_initial`` are initial), in
    the order of their ids (ascending: a new rule gets the next id and goes last)."""

    view_mask: np.ndarray
    view_values: np.ndarray
    command_mask: np.ndarray
    command_values: np.ndarray
    q: np.ndarray
    e: np.ndarray
    i: np.ndarray
    updates: np.ndarray
    ids: np.ndarray
    n_initial: int
    next_id: int
    features: str = "paper"
    """The feature set the views test (``FEATURES``)."""
    _situations: dict = field(default_factory=dict, init=False, repr=False, compare=False)
    """``situation_rules`` of the situations asked about since a rule was last added or removed:
    what each slice asks again (the tripod's two phases are 98 % of its slices)."""

    ARRAYS = ("view_mask", "view_values", "command_mask", "command_values", "q", "e", "i",
              "updates", "ids")  # fmt: skip

    @classmethod
    def initial(cls, initial_error: float, features: str = "paper") -> RuleSet:
        """The empty rule, every one-literal view (2 per feature) and every one-leg command
        (12)."""
        rows = [(0, 0, 0, 0)]
        rows += [(1 << f, v << f, 0, 0) for f in range(FEATURE_BITS[features]) for v in (0, 1)]
        rows += [(0, 0, 1 << leg, v << leg) for leg in range(6) for v in (0, 1)]
        a = np.array(rows, dtype=np.int64)
        n = len(rows)
        return cls(
            view_mask=a[:, 0], view_values=a[:, 1], command_mask=a[:, 2], command_values=a[:, 3],
            q=np.zeros(n), e=np.full(n, initial_error), i=np.zeros(n, dtype=np.int64),
            updates=np.zeros(n, dtype=np.int64), ids=np.arange(n, dtype=np.int64),
            n_initial=n, next_id=n, features=features,
        )  # fmt: skip

    def __len__(self) -> int:
        return len(self.q)

    def active(self, situation: int) -> np.ndarray:
        """shape (N,): rules whose view holds in ``situation``."""
        return (situation & self.view_mask) == self.view_values

    def situation_rules(self, situation: int, which: str | int = "active") -> tuple:
        """Rules active in ``situation``: their rows (ascending) and their ``accordance`` with
        each action, shape (18, rows) (one row an action: numpy reduces along it fastest);
        ``which``: "active", all of them; "winners", those that
        can win an action (a command, or the empty rule: ``command_winners``); an up mask
        ``free``, those whose command sets every leg of it (``supported``). They stay the same
        until a rule is added or removed, and are kept until then (at most ``KEPT_SITUATIONS``
        situations)."""
        kept = self._situations.get(situation)
        if kept is None:
            if len(self._situations) >= KEPT_SITUATIONS:
                self._situations.clear()
            kept = self._situations[situation] = {"rows": np.flatnonzero(self.active(situation))}
        if which not in kept:
            rows = kept["rows"]
            if which == "winners":
                rows = rows[(self.command_mask[rows] != 0) | (rows == 0)]
            elif which != "active":
                rows = rows[(self.command_mask[rows] & which) == which]
            kept[which] = (rows, self.accordance(rows))
        return kept[which]

    def situation_penalty(
        self, situation: int, which: str, descend: bool = False
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``situation_rules(situation, which)``'s rows, the actions asked about (indexes into
        ``ACTIONS``: all of them, or with ``descend`` those of ``valid``) and, shape (actions,
        rows), 0.0 where the rule is in accordance with the action and inf where not: added to
        the rows' blended errors, each action's first minimum is its most relevant rule (an
        addition costs less than ``np.where``). Kept as ``situation_rules`` is."""
        rows, ok = self.situation_rules(situation, which)
        kept = self._situations[situation]
        some = descend and lifted_mask(situation) != 0  # else every action is the situation's
        if ("penalty", which, some) not in kept:
            actions = np.flatnonzero(DESCENDING[situation & 0xFFF]) if some else ACTION_INDEX
            kept["penalty", which, some] = rows, actions, np.where(ok[actions], 0.0, np.inf)
        return kept["penalty", which, some]

    def predicting(
        self, situation: int, action: int, command_winners: bool
    ) -> tuple[np.ndarray, np.ndarray | None]:
        """The rows of the active rules in accordance with ``action`` in ``situation`` (those
        that predicted it, ascending) and, with ``command_winners``, a penalty of -inf for those
        that cannot win (an empty command, but the empty rule's) and 0.0 for the others (None
        without). Kept as ``situation_rules`` is."""
        rows, ok = self.situation_rules(situation)
        kept = self._situations[situation]
        if ("predicting", action) not in kept:
            rows = rows[ok[action]]
            can_win = (self.command_mask[rows] != 0) | (rows == 0)
            kept["predicting", action] = rows, np.where(can_win, 0.0, -np.inf)
        rows, penalty = kept["predicting", action]
        return rows, penalty if command_winners else None

    def accordance(self, rows: np.ndarray, actions: np.ndarray = ACTIONS) -> np.ndarray:
        """shape (len(actions), len(rows)): the command of the rule at ``rows[k]`` is part of
        action a (up masks)."""
        return (actions[:, None] & self.command_mask[rows]) == self.command_values[rows]

    def blended_error(
        self, params: PartialRuleParams, rows: np.ndarray | None = None
    ) -> np.ndarray:
        """epsilon = e c + e_empty (1 - c), shape (N,); of the rules at ``rows`` only, given
        them."""
        e, i = (self.e, self.i) if rows is None else (self.e.take(rows), self.i.take(rows))
        c = confidences(i, params.beta, params.eta)
        blended = e * c
        np.subtract(1.0, c, out=c)  # in place (c is a new array): one pass and no allocation less
        c *= self.e[0]
        blended += c
        return blended

    def find(self, vm: int, vv: int, cm: int, cv: int) -> bool:
        """Whether a rule with this view and command exists."""
        return bool(
            np.any(
                (self.view_mask == vm) & (self.view_values == vv)
                & (self.command_mask == cm) & (self.command_values == cv)
            )
        )  # fmt: skip

    def append(self, rows: list[tuple[int, int, int, int, float, float]]) -> None:
        """Add rules (view mask, view values, command mask, command values, q, e)."""
        a = np.array(rows, dtype=np.float64)
        n = len(rows)
        ints = a[:, :4].astype(np.int64)
        self.view_mask = np.concatenate([self.view_mask, ints[:, 0]])
        self.view_values = np.concatenate([self.view_values, ints[:, 1]])
        self.command_mask = np.concatenate([self.command_mask, ints[:, 2]])
        self.command_values = np.concatenate([self.command_values, ints[:, 3]])
        self.q = np.concatenate([self.q, a[:, 4]])
        self.e = np.concatenate([self.e, a[:, 5]])
        self.i = np.concatenate([self.i, np.zeros(n, dtype=np.int64)])
        self.updates = np.concatenate([self.updates, np.zeros(n, dtype=np.int64)])
        self.ids = np.concatenate([self.ids, np.arange(self.next_id, self.next_id + n)])
        self.next_id += n
        self._situations.clear()

    def remove(self, rows: np.ndarray) -> None:
        """Drop the rules at ``rows`` (never initial ones)."""
        assert np.all(rows >= self.n_initial), "initial rules are never removed"
        keep = np.ones(len(self), dtype=bool)
        keep[rows] = False
        for name in self.ARRAYS:
            setattr(self, name, getattr(self, name)[keep])
        self._situations.clear()


@dataclass(frozen=True)
class Evaluation:
    """What ``evaluate`` saw in one situation.

    Attributes:
        guesses: shape (18,), the sampled guess of each action (-inf for the actions not
            among the candidates).
        action: index into ``ACTIONS`` of the executed action (largest guess).
    """

    guesses: np.ndarray
    action: int


def valid(situation: int, params: PartialRuleParams) -> np.ndarray:
    """shape (18,): the actions of ``situation``: with ``descend``, those that keep no lifted leg
    up (every lifted leg descends)."""
    if not params.descend:
        return ALL_VALID
    return DESCENDING[situation & 0xFFF]


def lifted_mask(situation: int) -> int:
    """The legs in the air in ``situation``, as an up mask (bit ``leg-1``)."""
    return LIFTED[situation & 0xFFF]


LIFTED = [sum(1 << leg for leg in range(6) if s >> (2 * leg) & 1) for s in range(1 << 12)]
"""``lifted_mask`` of each of the paper's 4096 situations (the lifted bits, the even ones of the
first 12, are the same in every feature set)."""
DESCENDING = (ACTIONS[None, :] & np.array(LIFTED)[:, None]) == 0
"""shape (4096, 18): ``valid`` with ``descend`` in each of the paper's situations (read-only)."""
ALL_VALID = np.ones(len(ACTIONS), dtype=bool)
"""``valid`` without ``descend`` (read-only)."""
DESCENDING.flags.writeable = ALL_VALID.flags.writeable = False


def supported(
    rules: RuleSet, situation: int, params: PartialRuleParams, candidates: np.ndarray
) -> np.ndarray:
    """shape (18,): the ``candidates`` (the situation's actions) that ``params.support`` leaves.
    An action's support is the most updates of an active rule that singles it out among the
    situation's actions, a rule whose command sets every leg that can move (with ``descend``
    the legs on the ground); an action is left when that is at least ``params.support`` times
    the best-supported candidate's. Where no rule singles out any candidate, every one is left."""
    free = 0b111111 & ~lifted_mask(situation) if params.descend else 0b111111
    rows, ok = rules.situation_rules(situation, free)
    asked = candidates.nonzero()[0]
    support = (ok[asked] * rules.updates[rows]).max(axis=1, initial=0)  # updates where ok, else 0
    best = support.max()
    if not best:
        return candidates
    left = np.zeros(len(ACTIONS), dtype=bool)
    left[asked[support >= params.support * best]] = True
    return left


def ranked(rules: RuleSet, situation: int, params: PartialRuleParams, depth: int) -> np.ndarray:
    """shape (depth, 18): for each action, its ``depth`` most relevant active rules in accordance
    with it, most relevant first (ties: the lowest row, the oldest rule); row 0, the empty rule,
    where it has fewer. Row 0 of the result are the winners (SPEC §3); with ``pessimism`` k > 1,
    once ``consolidating``, each action's winner is the rule of lowest q among its k most relevant
    (the first of them on a tie)."""
    rows, actions, penalty = rules.situation_penalty(situation, _which(params))
    # each action's rules by their blended error, the others out of reach: the first minimum
    # of a row is the most relevant rule, the oldest (lowest row) of those tied
    error = penalty + rules.blended_error(params, rows)
    pessimism = params.pessimism if params.pessimism > 1 and consolidating(rules, params) else 0
    first = error.argmin(axis=1)
    out = [rows[first]]  # the empty rule is in accordance with every action: never out of reach
    for _ in range(1, max(depth, pessimism)):  # struck off, each action's next most relevant
        error[actions, first] = np.inf
        first = error.argmin(axis=1)
        out.append(np.where(np.isfinite(error[actions, first]), rows[first], 0))
    out = np.array(out)
    if pessimism:
        out[0] = out[rules.q[out[:pessimism]].argmin(axis=0), actions]
    return out[:depth]


def _which(params: PartialRuleParams) -> str:
    """The rules that can win an action (``RuleSet.situation_rules``)."""
    return "winners" if params.command_winners else "active"


def winners(rules: RuleSet, situation: int, params: PartialRuleParams) -> np.ndarray:
    """shape (18,): the most relevant active rule in accordance with each action (ties: the
    lowest row, i.e. the oldest rule). The empty rule is always a candidate."""
    return ranked(rules, situation, params, 1)[0]


def valid_values(rules: RuleSet, situation: int, params: PartialRuleParams) -> np.ndarray:
    """shape (18,): each action's winner's q, -inf for an action the situation does not have
    (``valid``). Only those actions' winners are found: with ``descend``, a situation with legs
    in the air has a few of the 18."""
    values = np.empty(len(ACTIONS))
    values.fill(-np.inf)  # (np.full's Python wrapper costs more than the array)
    if params.pessimism > 1 and consolidating(rules, params):  # winners from their ranks
        ok = valid(situation, params)
        values[ok] = rules.q[winners(rules, situation, params)[ok]]
        return values
    rows, actions, penalty = rules.situation_penalty(situation, _which(params), params.descend)
    values[actions] = rules.q[rows[(penalty + rules.blended_error(params, rows)).argmin(axis=1)]]
    return values


def consolidating(rules: RuleSet, params: PartialRuleParams) -> bool:
    """Whether ``params.consolidate`` slices have been learned (the empty rule's updates: it
    predicts every slice)."""
    return 0 < params.consolidate <= rules.updates[0]


def evaluate(
    rules: RuleSet,
    situation: int,
    params: PartialRuleParams,
    rng: np.random.Generator | None,
    explore: bool = True,
) -> Evaluation:
    """Winner-take-all evaluation with interval sampling (SPEC §3): each action's guess is drawn
    from its winner's interval, [q - 2 eps, q + 2 eps] (``fading``: divided by sqrt(n + 1)), one
    draw per winning rule; the largest guess among the situation's actions is executed (with
    ``tie_break``, ties go to the action whose next most relevant rules predict more).
    ``explore=False``, or rules that are ``consolidating``, take the winners' q (what the rules
    have learned; ``rng`` is not drawn from); consolidating with ``support``, only the actions
    ``supported`` are candidates."""
    if explore and not consolidating(rules, params):  # one draw for each winner of the 18
        w = winners(rules, situation, params)
        unique, index = np.unique(w, return_inverse=True)
        width = rules.blended_error(params, unique)
        if params.fading:
            width = width / np.sqrt(rules.updates[unique] + 1.0)
        guesses = rules.q[w] + (rng.uniform(-2.0, 2.0, size=len(unique)) * width)[index]
    else:
        guesses = valid_values(rules, situation, params)
    candidates = valid(situation, params)
    if params.support and consolidating(rules, params):
        candidates = supported(rules, situation, params, candidates)
    guesses[~candidates] = -np.inf
    best = (guesses == guesses.max()).nonzero()[0]
    if params.tie_break and len(best) > 1:  # lexsort: the last key is the primary one
        top = ranked(rules, situation, params, 3)
        action = int(np.lexsort([*(rules.q[row] for row in top[:0:-1]), guesses])[-1])
    else:
        action = int(best[0])
    return Evaluation(guesses=guesses, action=action)


NO_IDS = np.zeros(0, dtype=np.int64)
"""No rule ids (read-only)."""
NO_IDS.flags.writeable = False


class PartialRuleLearner:
    """Online learner: ``act`` on a situation, then ``learn`` from the reward and the next one."""

    def __init__(self, params: PartialRuleParams | None = None, rules: RuleSet | None = None):
        self.params = params or PartialRuleParams()
        if rules is None:
            rules = RuleSet.initial(self.params.initial_error, self.params.features)
        if rules.features != self.params.features:
            raise ValueError(
                f"rules learned on the {rules.features!r} features, not on this learner's "
                f"{self.params.features!r}"
            )
        self.rules = rules
        self._last: tuple[int, int] | None = None  # (situation, action index)
        self.returns = Returns(self.params.n_step, self.params.gamma, self.params.average_values)
        self.target: float | None = None  # q* of the last update
        # the rules the last learn() created, removed and updated, by id (the updated ones, most
        # of the active rules, as an array: a list of them cost a twentieth of a slice)
        self.created_ids: list[int] = []
        self.removed_ids: list[int] = []
        self.updated_ids = NO_IDS

    @property
    def changed_ids(self) -> np.ndarray:
        """The ids of the rules the last ``learn`` updated or created: what an increment carries."""
        return np.concatenate([self.updated_ids, np.array(self.created_ids, dtype=np.int64)])

    def act(self, situation: int, rng: np.random.Generator) -> int:
        """Choose the action (index into ``ACTIONS``) for ``situation``; remember it for learn."""
        ev = evaluate(self.rules, situation, self.params, rng)
        self._last = (situation, ev.action)
        return ev.action

    def greedy(self, situation: int) -> int:
        """The action whose winner has the largest q, without exploration: what the rules have
        learned."""
        return evaluate(self.rules, situation, self.params, None, explore=False).action

    def values(self, situation: int) -> np.ndarray:
        """shape (18,): each action's value, its winner's q (-inf for an action the situation
        does not have): what a greedy choice compares."""
        return valid_values(self.rules, situation, self.params)

    def observe(self, situation: int, action: int) -> None:
        """Record the situation and the action executed (when another component chose it)."""
        self._last = (situation, action)

    def learn(
        self, reward: float, next_situation: int, rng: np.random.Generator, stream: Hashable = 0
    ) -> None:
        """Update the statistics of the rules that predicted the executed action, then create
        and eliminate rules (SPEC §3). With ``n_step`` > 1 the slice learned is the one
        ``n_step`` - 1 slices before this one in ``stream`` (none while fewer have run)."""
        if self._last is None:
            raise RuntimeError("learn() before act() or observe()")
        p, r = self.params, self.rules
        self.created_ids, self.removed_ids = [], []
        self.updated_ids = NO_IDS
        settled = consolidating(r, p)
        alpha = 0.0 if settled else p.alpha
        ready = self.returns.push(*self._last, reward, stream)
        if ready is None:
            self.target = None
            return
        situation, action, part = ready
        # target q* = part + discount v(s'), v(s') the best winner value in the new situation:
        # r + gamma v(s') by default (n_step, average_values: freegait_learner.returns)
        target = part + self.returns.discount * float(self.values(next_situation).max())
        self.target = target
        rows, cannot_win = r.predicting(situation, action, p.command_winners)
        eps = r.blended_error(p, rows)
        # the prediction: the executed action's winner, the most relevant of these rows that can
        # win (with command_winners, not a rule with an empty command but the empty rule)
        relevance = 1.0 / (1.0 + eps)
        winner = (relevance if cannot_win is None else relevance + cannot_win).argmax()
        prediction, miss_at = r.q[rows[winner]], 2.0 * eps[winner]
        q_old, e_old, i_old = r.q.take(rows), r.e.take(rows), r.i.take(rows)
        error = np.abs(target - q_old)
        n = r.updates.take(rows)
        # step sizes max(alpha, 1/(n + 1)) and max(alpha, 1/(n + 2)); alpha 0 (consolidating)
        # leaves the averages
        m, k = 1.0 / (n + 1.0), 1.0 / (n + 2.0)
        if alpha:
            m, k = np.maximum(alpha, m), np.maximum(alpha, k)
        r.q[rows] = q_old + m * (target - q_old)
        # The error keeps its value before the first update as one sample (1/(n + 2)): with m = 1
        # the first update would set e = |q* - q| = 0 whenever the first target equals the
        # initial q (a robot that does not move: 0 = 0). e of the empty rule is the floor of
        # every interval, so that would end exploration for good.
        r.e[rows] = e_old + k * (error - e_old)
        inside = error <= 2.0 * eps
        r.i[rows] = np.maximum(i_old + np.where(inside, 1, -1), 0)  # up one, or down one to 0
        r.updates[rows] = n + 1
        self.updated_ids = r.ids[rows]
        if not settled and abs(target - prediction) > (miss_at if p.create_on_miss else r.e[0]):
            self._create(rows, error, target, rng)
        if len(r) > p.mu:
            self._eliminate()

    def cut(self, stream: Hashable = 0) -> None:
        """The stream of slices breaks (a slice held or lost, a new run, a reset): the slices
        still waiting for their n-step target are dropped."""
        self.returns.cut(stream)

    def _create(
        self, rows: np.ndarray, error: np.ndarray, target: float, rng: np.random.Generator
    ) -> None:
        """Up to tau new rules, each joining the view and command of two rules just updated;
        pairs whose prediction was nearest the target are the likeliest."""
        r, p = self.rules, self.params
        if len(rows) < 2:
            return
        weight = 1.0 / (error + 1e-6)
        weight /= weight.sum()
        new: list[tuple[int, int, int, int, float, float]] = []
        for _ in range(4 * p.tau):
            if len(new) == p.tau:
                break
            a, b = rng.choice(rows, size=2, replace=False, p=weight)
            vm, vv = r.view_mask[a] | r.view_mask[b], r.view_values[a] | r.view_values[b]
            cm, cv = (
                r.command_mask[a] | r.command_mask[b],
                r.command_values[a] | r.command_values[b],
            )
            key = (int(vm), int(vv), int(cm), int(cv))
            if r.find(*key) or key in {row[:4] for row in new}:
                continue  # never a duplicate (also covers a pair where one rule contains the other)
            new.append((*key, target, float(max(r.e[a], r.e[b]))))
        if new:
            first = r.next_id
            r.append(new)
            self.created_ids = list(range(first, r.next_id))

    def _eliminate(self) -> None:
        """Back under the cap mu: first rules that a more general rule predicts as well, then the
        least relevant; never the empty rule or the initial ones. Candidates are tested for
        redundancy from the least relevant up, a block at a time, until enough are found (the
        test is N x block): blocks of 16 candidates, then twice as many each time up to 512, as
        the few rules needed (at most tau) are mostly among the first 16 (a block's redundant
        rules are kept in their order, so the rules dropped do not depend on the blocks)."""
        r, p = self.rules, self.params
        extra = len(r) - p.mu
        relevance = 1.0 / (1.0 + r.blended_error(p))
        order = r.n_initial + np.argsort(relevance[r.n_initial :], kind="stable")
        # view and command in one mask and one value word: the feature bits, then 6 leg bits
        width = FEATURE_BITS[r.features]
        mask = r.view_mask | r.command_mask << width
        values = r.view_values | r.command_values << width
        redundant: list[int] = []
        start, size = 0, 16
        while start < len(order):
            block = order[start : start + size]
            start, size = start + size, min(2 * size, 512)
            # general[g, w]: rule g's view and command are subsets of rule w's, and g predicts w's
            # value within the threshold with an error no larger
            general = (mask[:, None] & ~mask[block]) == 0
            general &= (values[block] & mask[:, None]) == values[:, None]
            general &= np.abs(r.q[:, None] - r.q[block]) < p.redundancy
            general &= r.e[:, None] <= r.e[block]
            general[block, np.arange(len(block))] = False
            redundant += block[general.any(axis=0)].tolist()
            if len(redundant) >= extra:
                break
        rest = order[~np.isin(order, redundant)]
        drop = np.array((redundant + rest.tolist())[:extra], dtype=np.int64)
        self.removed_ids = r.ids[drop].tolist()
        r.remove(drop)


def describe(rules: RuleSet, row: int) -> str:
    """A rule in words: "if leg 2 up and leg 4 nearer than 6 -> leg 2 down: q ± e (n updates)";
    a margin feature reads "leg 3 margin < 10 mm" (or ">=")."""
    parts = []
    for f in range(FEATURE_BITS[rules.features]):
        if rules.view_mask[row] >> f & 1:
            leg, kind, value = f % 12 // 2 + 1, f % 2, rules.view_values[row] >> f & 1
            if f >= 12:
                level = MARGIN_LEVELS[kind] * 1000
                parts.append(f"leg {leg} margin {'<' if value else '>='} {level:g} mm")
            elif kind == 0:
                parts.append(f"leg {leg} {'up' if value else 'down'}")
            else:
                cw = clockwise_neighbour(leg)
                parts.append(f"leg {leg} {'nearer' if value else 'not nearer'} than {cw}")
    cmd = [
        f"leg {leg + 1} {'up' if rules.command_values[row] >> leg & 1 else 'down'}"
        for leg in range(6)
        if rules.command_mask[row] >> leg & 1
    ]
    view = " and ".join(parts) if parts else "always"
    command = ", ".join(cmd) if cmd else "any action"
    q, e, n = rules.q[row], rules.e[row], rules.updates[row]
    return f"if {view} -> {command}: {q:.4f} ± {e:.4f} ({n} updates)"
