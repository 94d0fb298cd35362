"""Tabular Q-learning baseline (Watkins & Dayan) on the partial-rule learner's task: the same 12
features (4096 situations), the same 18 actions and the same reward. Pure Python + numpy."""

from __future__ import annotations

from collections.abc import Hashable
from dataclasses import dataclass

import numpy as np

from freegait_learner.partial_rules import ACTIONS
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


class QLearner:
    """Q[situation, action] with epsilon-greedy exploration; same act/learn interface as
    ``PartialRuleLearner``."""

    def __init__(self, params: QLearningParams | None = None) -> None:
        self.params = params or QLearningParams()
        self.q = np.full((4096, len(ACTIONS)), self.params.initial_q)
        self._last: tuple[int, int] | None = None
        self.returns = Returns(self.params.n_step, self.params.gamma, self.params.average_values)

    def act(self, situation: int, rng: np.random.Generator) -> int:
        explore = rng.random() < self.params.epsilon
        row = self.q[situation]
        best = np.flatnonzero(row == row.max())
        action = int(rng.integers(len(ACTIONS))) if explore else int(rng.choice(best))
        self._last = (situation, action)
        return action

    def observe(self, situation: int, action: int) -> None:
        """Record the situation and the action executed (when another component chose it)."""
        self._last = (situation, action)

    def values(self, situation: int) -> np.ndarray:
        """shape (18,): each action's Q in ``situation``."""
        return self.q[situation]

    def greedy(self, situation: int) -> int:
        """The action of largest Q (the first on a tie), without exploration."""
        return int(np.argmax(self.q[situation]))

    def learn(
        self, reward: float, next_situation: int, rng: np.random.Generator, stream: Hashable = 0
    ) -> None:
        ready = self.returns.push(*self._last, reward, stream)
        if ready is None:
            return
        s, a, part = ready
        target = part + self.returns.discount * self.q[next_situation].max()
        self.q[s, a] += self.params.alpha * (target - self.q[s, a])

    def cut(self, stream: Hashable = 0) -> None:
        """The stream of slices breaks: the slices waiting for their target are dropped."""
        self.returns.cut(stream)
