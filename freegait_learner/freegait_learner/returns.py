"""n-step learning targets, shared by the partial-rule learner and the Q-learning baseline
(SPEC §3 allows targets that look further than one slice, as documented switches).

The paper's target values a slice by its reward and the value of the next situation, q* = r +
γ v(s'). In this task the situation does not show where the feet are, so v(s') averages over
postures that the 12 features cannot tell apart, and a step out of phase, whose cost comes a few
slices later, looks as good as the tripod's (docs/studies.md, "The gap to the tripod"). With
``n`` > 1 a slice is learned once the rewards of ``n`` slices of its stream are known, toward

    q* = c (r_t + γ r_(t+1) + ... + γ^(n-1) r_(t+n-1) + γ^n v(s_(t+n))),

with c = 1 when ``average`` is off (discounted sums, the paper's; n = 1 is its one-step target)
and c = 1 - γ when it is on. Then values are of a reward's order (m per slice), not of its
discounted sum (r / (1 - γ), 10 r at γ 0.9): a constant reward r gives (1 - γ^n) r /
(1 - (1 - γ) γ^n), 0.29 r at γ 0.9 and n 3, 0.54 r at γ 0.8, so the errors, the redundancy
threshold and the initial error keep their scale; and the bootstrapped value enters damped, with
weight (1 - γ) γ^n (0.10 at γ 0.8, n 3): the target is mostly the rewards that followed the
action, and little the value of a situation that aliases many postures.

Pure Python; a stream is any key (one robot of a fleet). A break in a stream (a held or lost
slice, a new run, an episode's reset) drops its slices not learned yet: their rewards no longer
follow from their actions.
"""

from __future__ import annotations

from collections import deque
from collections.abc import Hashable, Sequence


class Returns:
    """The slices of each stream waiting for their n rewards.

    Args:
        n: rewards in a target before it bootstraps (1: one-step).
        gamma: discount factor.
        average: scale the target by 1 - gamma (values of a reward's order, not its sum).
    """

    def __init__(self, n: int, gamma: float, average: bool) -> None:
        if n < 1:
            raise ValueError(f"n_step must be at least 1, not {n}")
        self.n, self.gamma = n, gamma
        self.scale = 1.0 - gamma if average else 1.0
        self.discount = self.scale * gamma**n
        """The weight of v(s_(t+n)) in a target."""
        self._weights = [gamma**j for j in range(n)]
        """γ^j, the weight of a target's j-th reward."""
        self.pending: dict[Hashable, deque[tuple[int, int, float]]] = {}

    def push(
        self, situation: int, action: int, reward: float, stream: Hashable = 0
    ) -> tuple[int, int, float] | None:
        """Add a slice of ``stream`` (its situation, the action executed, its reward); return the
        oldest waiting slice's (situation, action, the rewards' part of its target) once its
        ``n`` rewards are known, else None. Its target is that part + ``discount`` · v(s), s the
        situation after the slice just added."""
        waiting = self.pending.get(stream)
        if waiting is None:
            waiting = self.pending[stream] = deque()
        waiting.append((situation, action, reward))
        if len(waiting) < self.n:
            return None
        part = self._part([r for _, _, r in waiting])
        situation, action, _ = waiting.popleft()
        return situation, action, part

    def cut(self, stream: Hashable = 0) -> None:
        """The stream breaks here: its waiting slices are dropped."""
        self.pending.pop(stream, None)

    def of_run(self, rewards: Sequence[float]) -> list[float]:
        """What the targets estimate for each slice of a run that earned ``rewards`` [m], the
        value of its action under the policy that ran it: the targets' recursion, q_t =
        c (r_t + ... + γ^(n-1) r_(t+n-1)) + c γ^n q_(t+n), taken backwards, with nothing after
        the run's end (so its last slices are undervalued)."""
        q = [0.0] * (len(rewards) + self.n)
        for t in range(len(rewards) - 1, -1, -1):
            q[t] = self._part(rewards[t : t + self.n]) + self.discount * q[t + self.n]
        return q[: len(rewards)]

    def _part(self, rewards: Sequence[float]) -> float:
        """The rewards' part of a target: c (r_t + γ r_(t+1) + ...), added in order (not with
        ``sum``, whose floats Python 3.12 adds with compensation: other bits than 3.11's)."""
        total = 0.0
        for weight, r in zip(self._weights, rewards, strict=False):  # fewer at a run's end
            total += weight * r
        return self.scale * total
