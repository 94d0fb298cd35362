"""Tabular Q-learning baseline (Watkins & Dayan) on the partial-rule learner's task: the same
features (the paper's 12: 4096 situations; or the ``margins`` set's 24), the same 18 actions and
the same reward. Pure Python + numpy."""

from __future__ import annotations

from collections.abc import Hashable
from dataclasses import dataclass

import numpy as np

from freegait_learner.partial_rules import ACTIONS, check_features, check_support
from freegait_learner.returns import Returns
from freegait_msgs.params import param


@dataclass(frozen=True)
class QLearningParams:
    """Parameters of the baseline; each ``doc`` says where the default comes from."""

    gamma: float = param(
        0.9,
        "Discount factor [1] (our choice: at the partial-rule learner's 0.5 its optimistic start "
        "never settles and it walks at 4 mm/slice, docs/learner.md).",
    )
    alpha: float = param(0.1, "Learning rate [1] (our choice).")
    epsilon: float = param(0.05, "Share of random actions (epsilon-greedy) [1] (our choice).")
    initial_q: float = param(
        0.15,
        "Initial value of every entry [m]: optimistic (above the largest return at gamma 0.5, "
        "0.057 / (1 - 0.5) = 0.114), so that every action is tried (our choice).",
    )
    n_step: int = param(
        1,
        "Rewards in a target before it bootstraps, as the partial-rule learner's n_step "
        "(freegait_learner.returns; 1: Watkins's one-step target).",
    )
    average_values: bool = param(
        False,
        "The target scaled by 1 - gamma, as the partial-rule learner's average_values; "
        "initial_q is then compared with a reward, not a return.",
    )
    consolidate: int = param(
        0,
        "Slices learned after which the learner consolidates, as the partial-rule learner's: "
        "greedy (no epsilon), and each entry's Q the average of all its updates (0: never).",
    )
    support: float = param(
        0.0,
        "Once consolidating, the greedy choice is among the actions executed in the situation "
        "at least this fraction of the times of the most executed one, as the partial-rule "
        "learner's support (0: every action).",
    )
    features: str = param(
        "paper",
        "The situation's features, as the partial-rule learner's: paper (12 bits) or margins (24).",
    )

    def __post_init__(self) -> None:
        check_features(self.features)
        check_support(self.support)


class QLearner:
    """Q[situation, action] with epsilon-greedy exploration; same act/learn interface as
    ``PartialRuleLearner``. The table holds a row for each situation acted in (``q``): 2^24 rows
    of the ``margins`` set would not fit; a situation never acted in reads as ``initial_q``."""

    def __init__(self, params: QLearningParams | None = None) -> None:
        self.params = params or QLearningParams()
        self.q: dict[int, np.ndarray] = {}
        self.n: dict[int, np.ndarray] = {}  # each entry's updates
        self.learned = 0  # slices learned
        self.unmet = np.full(len(ACTIONS), self.params.initial_q)
        self.unmet.flags.writeable = False
        self._last: tuple[int, int] | None = None
        self.returns = Returns(self.params.n_step, self.params.gamma, self.params.average_values)

    def act(self, situation: int, rng: np.random.Generator) -> int:
        explore = rng.random() < self.params.epsilon and not self.consolidating
        row = self.candidates(situation)
        best = np.flatnonzero(row == row.max())
        action = int(rng.integers(len(ACTIONS))) if explore else int(rng.choice(best))
        self._last = (situation, action)
        return action

    @property
    def consolidating(self) -> bool:
        return 0 < self.params.consolidate <= self.learned

    def observe(self, situation: int, action: int) -> None:
        """Record the situation and the action executed (when another component chose it)."""
        self._last = (situation, action)

    def values(self, situation: int) -> np.ndarray:
        """shape (18,): each action's Q in ``situation`` (read only)."""
        return self.q.get(situation, self.unmet)

    def candidates(self, situation: int) -> np.ndarray:
        """shape (18,): the Q of the actions a greedy choice compares, -inf for those that
        ``support`` leaves out once consolidating."""
        row = self.values(situation)
        n = self.n.get(situation)
        if not (self.params.support and self.consolidating and n is not None):
            return row
        return np.where(n >= self.params.support * n.max(), row, -np.inf)

    def greedy(self, situation: int) -> int:
        """The action of largest Q (the first on a tie) among the ``candidates``, without
        exploration."""
        return int(np.argmax(self.candidates(situation)))

    def learn(
        self, reward: float, next_situation: int, rng: np.random.Generator, stream: Hashable = 0
    ) -> None:
        ready = self.returns.push(*self._last, reward, stream)
        if ready is None:
            return
        s, a, part = ready
        target = part + self.returns.discount * self.values(next_situation).max()
        row = self.q.setdefault(s, self.unmet.copy())
        n = self.n.setdefault(s, np.zeros(len(ACTIONS)))
        rate = 1.0 / (n[a] + 1.0) if self.consolidating else self.params.alpha
        row[a] += rate * (target - row[a])
        n[a] += 1
        self.learned += 1

    def cut(self, stream: Hashable = 0) -> None:
        """The stream of slices breaks: the slices waiting for their target are dropped."""
        self.returns.cut(stream)
