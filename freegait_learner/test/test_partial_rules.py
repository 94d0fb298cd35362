"""The partial-rule learner: a statistics update by hand, creation and elimination invariants,
exploration, rule files."""

import numpy as np
import pytest

from freegait_learner import rulefile
from freegait_learner.partial_rules import (
    ACTIONS,
    CONFIDENCE_TABLE,
    FEATURES,
    PRESETS,
    PartialRuleLearner,
    PartialRuleParams,
    RuleSet,
    confidence,
    confidences,
    describe,
    evaluate,
    features,
    lifted_mask,
    margin_features,
    ranked,
    situation,
    supported,
    up_list,
    valid,
    valid_values,
    winners,
)
from freegait_learner.qlearning import QLearner, QLearningParams
from freegait_msgs.checks import FEATURE_BITS
from freegait_sim.hexapod import Hexapod, HexapodParams


def three_rules() -> RuleSet:
    """R0 empty; R1 "if leg 1 up -> any action"; R2 "always -> leg 2 up"."""
    i = np.array([0, 7, 2])
    return RuleSet(
        view_mask=np.array([0, 1, 0]), view_values=np.array([0, 1, 0]),
        command_mask=np.array([0, 0, 2]), command_values=np.array([0, 0, 2]),
        q=np.array([0.02, 0.04, 0.03]), e=np.array([0.01, 0.005, 0.02]), i=i,
        updates=np.array([0, 10, 3]), ids=np.arange(3), n_initial=3, next_id=3,
    )  # fmt: skip


PAPER = PRESETS["paper"]
"""The paper's one-step target (gamma 0.5, sums), learning throughout: what the tests worked out
by hand on it take."""
HEADINGS = HexapodParams(initial_posture="random", heading_mean_slices=20.0)
"""The paper's scenario (the lab's ``SCENARIOS["headings"]``): random headings, flat ground."""


def test_statistics_update_by_hand():
    params = PartialRuleParams(**PAPER | {"alpha": 0.05, "eta": 7, "tau": 0})
    learner = PartialRuleLearner(params, three_rules())
    action = int(np.flatnonzero(ACTIONS == 0b000010)[0])  # leg 2 up
    learner.observe(situation=0b1, action=action)  # leg 1 lifted: all three rules active
    learner.learn(reward=0.05, next_situation=0, rng=np.random.default_rng(0))
    # In s' = 0, R1 is inactive. Blended errors: R0 0.01 (c = 0); R2: c(2) = 0.8 * smoothstep(2/7)
    # = 0.15860, eps = 0.02 c + 0.01 (1 - c) = 0.011586. R0 wins every action: v(s') = 0.02 and
    # q* = 0.05 + 0.5 * 0.02 = 0.06.
    r = learner.rules
    # Rates: q takes max(0.05, 1/(n+1)), e takes max(0.05, 1/(n+2)) (n updates so far).
    # R0: n = 0: q = 0.06, e = 0.01 + (0.04 - 0.01)/2 = 0.025; 0.04 > 0.02: i stays 0
    # R1: n = 10: q = 0.04 + 0.02/11, e = 0.005 + (0.02 - 0.005)/12;
    #     eps = 0.005 * 0.8 + 0.01 * 0.2 = 0.006, 0.02 > 0.012: i 7 -> 6
    # R2: n = 3: q = 0.03 + 0.03/4 = 0.0375, e = 0.02 + 0.01/5 = 0.022; 0.03 > 0.02317: i 2 -> 1
    assert r.q == pytest.approx([0.06, 0.04 + 0.02 / 11, 0.0375])
    assert r.e == pytest.approx([0.025, 0.005 + 0.015 / 12, 0.022])
    assert r.i.tolist() == [0, 6, 1] and r.updates.tolist() == [1, 11, 4]
    assert confidence(2, 0.8, 7) == pytest.approx(0.8 * (2 / 7) ** 2 * (3 - 4 / 7))


def test_an_n_step_target_by_hand():
    # n_step 2, average_values, gamma 0.5: slice 0 is learned once slice 1's reward is known,
    # toward q* = (1 - 0.5) (r0 + 0.5 r1 + 0.25 v(s2)), s2 = 0 where R0 wins every action.
    params = PartialRuleParams(gamma=0.5, alpha=0.05, beta=0.8, eta=7, tau=0, n_step=2,
                               average_values=True)  # fmt: skip
    learner = PartialRuleLearner(params, three_rules())
    action = int(np.flatnonzero(ACTIONS == 0b000010)[0])  # leg 2 up
    rng = np.random.default_rng(0)
    learner.observe(situation=0b1, action=action)
    learner.learn(reward=0.05, next_situation=0b1, rng=rng)
    assert learner.target is None and learner.updated_ids.size == 0  # waits for slice 1's reward
    assert learner.rules.updates.tolist() == [0, 10, 3]
    learner.observe(situation=0b1, action=0)  # nothing up: R2 (leg 2 up) not in accordance
    learner.learn(reward=0.03, next_situation=0, rng=rng)
    assert learner.target == pytest.approx(0.5 * (0.05 + 0.5 * 0.03 + 0.25 * 0.02))
    assert learner.updated_ids.tolist() == [0, 1, 2]  # slice 0's rules, R2 among them
    assert learner.rules.q[0] == pytest.approx(learner.target)  # R0's first update: rate 1


def test_a_break_in_a_stream_drops_its_slices_not_yet_learned():
    learner = PartialRuleLearner(
        PartialRuleParams(**PAPER | {"n_step": 3, "tau": 0}), three_rules()
    )
    rng = np.random.default_rng(0)
    for stream, reward in [("a", 0.01), ("b", 0.02), ("a", 0.01), ("b", 0.02)]:
        learner.observe(situation=0b1, action=0)
        learner.learn(reward, 0, rng, stream)
    learner.cut("a")  # robot a held a slice: its two slices waiting are dropped
    for stream in ["a", "a", "b"]:
        learner.observe(situation=0b1, action=0)
        learner.learn(0.01, 0, rng, stream)
    # a: two slices since the break, not yet three; b: its third slice, its first learned, with
    # v(0) = 0.02 (R0 wins every action there, not updated before)
    assert learner.rules.updates[0] == 1
    assert learner.target == pytest.approx(0.02 + 0.5 * 0.02 + 0.25 * 0.01 + 0.125 * 0.02)


def test_what_the_targets_estimate_along_a_run_by_hand():
    from freegait_learner.returns import Returns

    # one-step, sums: q_t = r_t + 0.5 q_(t+1), nothing after the end
    assert Returns(1, 0.5, False).of_run([0.04, 0.02]) == pytest.approx([0.05, 0.02])
    # n 2, averages: q_t = 0.5 (r_t + 0.5 r_(t+1)) + 0.5 * 0.25 q_(t+2)
    q = Returns(2, 0.5, True).of_run([0.04, 0.02, 0.02])
    assert q == pytest.approx([0.025 + 0.125 * 0.01, 0.015, 0.01])


def test_target_inside_the_interval_raises_the_confidence_index():
    params = PartialRuleParams(**PAPER | {"gamma": 0.0, "tau": 0})
    learner = PartialRuleLearner(params, three_rules())
    action = int(np.flatnonzero(ACTIONS == 0)[0])  # nothing up: R2 (leg 2 up) not in accordance
    learner.observe(situation=0b1, action=action)
    learner.learn(reward=0.042, next_situation=0, rng=np.random.default_rng(0))
    # R1: |0.042 - 0.04| = 0.002 <= 2 * 0.006: i 7 -> 8; R2 not updated
    assert learner.rules.i.tolist()[1:] == [8, 2] and learner.rules.updates.tolist()[2] == 3


def walk(learner, slices, seed=0, mu=None):
    hexapod = Hexapod(HEADINGS)
    state, _ = hexapod.reset(seed=seed)
    act_rng, learn_rng = np.random.default_rng([seed, 1]), np.random.default_rng([seed, 2])
    s = situation(learner.params.features, state.lifted, state.rear_margin)
    for _ in range(slices):
        action = learner.act(s, act_rng)
        state, reward, *_ = hexapod.step(up_list(ACTIONS[action]))
        s = situation(learner.params.features, state.lifted, state.rear_margin)
        learner.learn(reward, s, learn_rng)
        yield learner


def test_creation_and_elimination_invariants():
    params = PartialRuleParams(mu=60, tau=5)
    initial_ids = set(range(37))
    created = removed = 0
    for learner in walk(PartialRuleLearner(params), 400):
        r = learner.rules
        created += len(learner.created_ids)
        removed += len(learner.removed_ids)
        assert len(r) <= params.mu and len(learner.created_ids) <= params.tau
        keys = set(zip(r.view_mask, r.view_values, r.command_mask, r.command_values, strict=True))
        assert len(keys) == len(r)  # no duplicates
        assert initial_ids <= set(r.ids.tolist()) and r.view_mask[0] == r.command_mask[0] == 0
        assert len(set(r.ids.tolist())) == len(r)
        assert np.all((r.view_values & ~r.view_mask) == 0)
    assert created > 100 and removed > 50  # both mechanisms were exercised


def test_elimination_drops_the_rules_its_definition_says_whatever_the_blocks():
    # Against the definition, rule by rule: the non-initial rules from the least relevant up
    # (ties: the lower row), those that a more general rule (view and command subsets) predicts
    # within ``redundancy`` with an error no larger first, then the rest, the first ``extra`` of
    # them; on the rules of a learning run, with a cap that leaves more to drop than the first
    # block of candidates holds.
    learner = next(s for k, s in enumerate(walk(PartialRuleLearner(), 800)) if k == 799)
    r, extra = learner.rules, 60
    params = PartialRuleParams(mu=len(r) - extra)
    eps = r.blended_error(params)
    order = sorted(range(r.n_initial, len(r)), key=lambda w: (1.0 / (1.0 + eps[w]), w))

    def covers(g, w):
        return (
            g != w
            and r.view_mask[g] & ~r.view_mask[w] == 0
            and r.view_values[w] & r.view_mask[g] == r.view_values[g]
            and r.command_mask[g] & ~r.command_mask[w] == 0
            and r.command_values[w] & r.command_mask[g] == r.command_values[g]
            and abs(r.q[g] - r.q[w]) < params.redundancy
            and r.e[g] <= r.e[w]
        )

    redundant = [w for w in order if any(covers(g, w) for g in range(len(r)))]
    expected = (redundant + [w for w in order if w not in redundant])[:extra]
    assert 16 < extra < len(redundant)  # more than the first block can give, and enough to find
    ids = r.ids[expected].tolist()
    eliminating = PartialRuleLearner(params, r)
    eliminating._eliminate()
    assert eliminating.removed_ids == ids and len(r) == params.mu


def test_a_consolidating_learner_creates_no_rule_and_averages_its_updates():
    learner = PartialRuleLearner(PartialRuleParams(**PAPER | {"consolidate": 200}))
    created = [len(learner.created_ids) for learner in walk(learner, 400)]
    assert sum(created[:200]) > 50 and sum(created[200:]) == 0
    r = learner.rules
    ids = r.ids.tolist()
    learner.observe(situation=0, action=0)
    before = r.q[0], int(r.updates[0])
    learner.learn(reward=0.05, next_situation=0, rng=np.random.default_rng(0))
    # no floor alpha: the empty rule averages its updates, 1/(n+1) with n in the hundreds
    target = learner.target
    assert r.q[0] == pytest.approx(before[0] + (target - before[0]) / (before[1] + 1))
    assert r.ids.tolist() == ids and learner.created_ids == []


def test_a_consolidating_learner_chooses_what_greedy_chooses():
    learner = PartialRuleLearner(PartialRuleParams(**PAPER | {"consolidate": 150}))
    for _ in walk(learner, 150):  # walk learns in place
        pass
    rng = np.random.default_rng(5)
    for s in range(0, 4096, 7):
        assert learner.act(s, rng) == learner.greedy(s)
    # before it consolidates, exploration departs from greedy somewhere
    young = PartialRuleLearner(PartialRuleParams())
    for _ in walk(young, 150):
        pass
    assert any(young.act(s, rng) != young.greedy(s) for s in range(0, 4096, 7))


def test_a_consolidating_q_learner_stops_exploring_and_averages():
    learner = QLearner(QLearningParams(epsilon=1.0, alpha=0.5, consolidate=3, initial_q=0.0))
    rng = np.random.default_rng(0)
    for reward in (0.01, 0.02, 0.03):  # every action random (epsilon 1), rate 0.5
        learner.act(5, rng)
        learner.learn(reward, 5, rng)
    learner.q[5][:] = 0.0
    learner.q[5][4] = 0.01  # the greedy action
    updates = int(learner.n[5][4])
    assert all(learner.act(5, rng) == 4 for _ in range(20))
    learner.learn(0.04, 5, rng)
    target = 0.04 + learner.params.gamma * 0.01
    assert learner.q[5][4] == pytest.approx(0.01 + (target - 0.01) / (updates + 1))


def test_a_consolidating_q_learner_with_support_keeps_to_the_actions_it_executed():
    # Situation 5: action 2 executed 20 times (Q 0.01), action 7 once (Q 0.03), the others never
    # (their optimistic initial 0.15). Greedy picks an unexecuted action, with support 0.1 the
    # most valued of those executed at least twice (a tenth of 20): action 2.
    for support, greedy in ((0.0, 0), (0.01, 7), (0.1, 2)):
        learner = QLearner(QLearningParams(consolidate=1, support=support))
        learner.q[5], learner.n[5] = np.full(18, 0.15), np.zeros(18)
        learner.q[5][[2, 7]], learner.n[5][[2, 7]] = (0.01, 0.03), (20, 1)
        learner.learned = 21
        assert learner.greedy(5) == greedy, support
        if support:  # (without, act draws among the 16 tied at 0.15)
            assert learner.act(5, np.random.default_rng(0)) == greedy, support
    assert QLearner(QLearningParams(consolidate=1, support=0.1)).greedy(6) == 0  # never met


JAIR = PartialRuleParams(
    eta=7.0, descend=False, fading=False, command_winners=False, tie_break=False,
    create_on_miss=False,
)  # fmt: skip
"""The algorithm as JAIR gives it (every one of our switches off, JAIR's eta)."""


def test_jair_exploration_narrows_as_confidence_grows():
    # In situation 1 (leg 1 lifted) the action "nothing up" is predicted by R0 or R1 (e1 = 0.002,
    # e0 = 0.02). eps1 = e1 c + e0 (1 - c): at i = 0 it equals eps0 = 0.02 (the tie goes to R0, the
    # same interval); at i = 7 it is 0.002 * 0.8 + 0.02 * 0.2 = 0.0056 and R1 wins. Guesses are
    # uniform on q +- 2 eps, so their spread shrinks by 0.28.
    rules = three_rules()
    rules.e[:] = [0.02, 0.002, 0.02]
    nothing = int(np.flatnonzero(ACTIONS == 0)[0])
    spread = {}
    for i in (0, 7):
        rules.i[1] = i
        assert winners(rules, 0b1, JAIR)[nothing] == (1 if i else 0)
        rng = np.random.default_rng(3)
        guesses = [evaluate(rules, 0b1, JAIR, rng).guesses[nothing] for _ in range(4000)]
        spread[i] = np.std(guesses)
    assert spread[0] == pytest.approx(4 * 0.02 / np.sqrt(12), rel=0.05)
    assert spread[7] / spread[0] == pytest.approx(0.28, rel=0.05)


def test_fading_exploration_narrows_with_the_winners_updates():
    # R2 ("always -> leg 2 up") is the only rule in accordance with "leg 2 up" but the empty
    # rule; made confident (i = eta) and precise, it wins. Its interval is q +- 2 eps / sqrt(n + 1):
    # from n = 3 to n = 99 the spread shrinks by sqrt(4 / 100) = 0.2.
    rules = three_rules()
    rules.e[:] = [0.02, 0.002, 0.002]
    rules.i[2] = 50
    params = PartialRuleParams()
    leg2 = int(np.flatnonzero(ACTIONS == 0b000010)[0])
    spread = {}
    for n in (3, 99):
        rules.updates[2] = n
        assert winners(rules, 0, params)[leg2] == 2
        rng = np.random.default_rng(3)
        spread[n] = np.std([evaluate(rules, 0, params, rng).guesses[leg2] for _ in range(4000)])
    assert spread[99] / spread[3] == pytest.approx(0.2, rel=0.05)


def test_a_lifted_leg_always_descends():
    # 18 stable up sets; 5 of them have leg 1 up (then 2 and 3 are down; of 4, 5, 6: {}, 4, 5, 6,
    # 4+5). With leg 1 lifted the other 13 are its actions; with 1, 4, 5 lifted, the 8 subsets of
    # {2, 3, 6}.
    assert valid(0b1, PartialRuleParams()).sum() == 13
    tripod = sum(1 << (2 * (leg - 1)) for leg in (1, 4, 5))
    ok = valid(tripod, PartialRuleParams())
    assert ok.sum() == 8 and set(ACTIONS[ok]) == {m for m in ACTIONS if m & 0b011001 == 0}
    assert valid(tripod, JAIR).all()


def test_a_rule_with_an_empty_command_wins_no_action():
    # R1 "if leg 1 up -> any action" is the most precise (e 0.005, confident: eps 0.006), but says
    # nothing about which action: with command_winners the "leg 2 up" actions go to R2 (e 0.002,
    # confident: eps 0.0036), the rest to R0 (eps 0.01).
    rules = three_rules()
    rules.i[1:] = 50
    rules.e[2] = 0.002
    assert 1 in winners(rules, 0b1, PartialRuleParams(eta=7.0, command_winners=False))
    w = winners(rules, 0b1, PartialRuleParams(eta=7.0))
    assert set(w) == {0, 2} and all(w[a] == 2 for a in range(18) if ACTIONS[a] & 0b10)


def test_tied_guesses_go_to_the_action_the_next_rules_prefer():
    # "leg 1 up" (R1, q 0.05) wins every action with leg 1 up; behind it "leg 4 up" predicts
    # 0.04 and "leg 4 down" 0.01 (they win the actions without leg 1, below 0.05). Greedy, the
    # tie goes to an action with leg 4 up; without tie_break, to the first of them: leg 1 alone.
    rows = [(0, 0, 0, 0), (0, 0, 0b1, 0b1), (0, 0, 0b1000, 0b1000), (0, 0, 0b1000, 0)]
    n = len(rows)
    rules = RuleSet(
        view_mask=np.zeros(n, np.int64), view_values=np.zeros(n, np.int64),
        command_mask=np.array([r[2] for r in rows]), command_values=np.array([r[3] for r in rows]),
        q=np.array([0.0, 0.05, 0.04, 0.01]), e=np.array([0.02, 0.001, 0.01, 0.01]),
        i=np.full(n, 60), updates=np.full(n, 100), ids=np.arange(n), n_initial=n, next_id=n,
    )  # fmt: skip
    chosen = ACTIONS[evaluate(rules, 0, PartialRuleParams(), None, explore=False).action]
    assert chosen & 0b1 and chosen & 0b1000
    plain = PartialRuleParams(tie_break=False)
    assert ACTIONS[evaluate(rules, 0, plain, None, explore=False).action] == 0b1


@pytest.mark.parametrize("command_winners", [True, False])
def test_ranked_lists_each_actions_most_relevant_rules_in_order(command_winners):
    # Against the definition, rule by rule: for each action, the active rules in accordance with
    # it, sorted by blended error (ties: the lower row), the first ``depth`` of them, the empty
    # rule where there are fewer; on the rules of a learning run, in the situations it met.
    params = PartialRuleParams(mu=150, command_winners=command_winners)
    learner = PartialRuleLearner(params)
    met = [stepped._last[0] for stepped in walk(learner, 600)]  # each slice's situation
    r = learner.rules
    eps = r.blended_error(params)
    for s in set(met[-40:]):
        top = ranked(r, s, params, 4)
        for a, action in enumerate(ACTIONS):
            rows = [
                row for row in range(len(r))
                if r.active(s)[row] and (action & r.command_mask[row]) == r.command_values[row]
                and (r.command_mask[row] != 0 or row == 0 or not command_winners)
            ]  # fmt: skip
            expected = sorted(rows, key=lambda row: (eps[row], row))[:4]
            assert list(top[:, a]) == expected + [0] * (4 - len(expected))
    assert len(r) > 100


@pytest.mark.parametrize(
    "changes", [{}, {"descend": False}, {"command_winners": False}, {"pessimism": 2}]
)
def test_the_values_and_the_support_of_a_situations_actions_are_their_definitions(changes):
    # valid_values finds the winners of the situation's actions only, supported compares the
    # support of the candidates only: against the definitions on all 18 actions, in each of the
    # 4096 situations, on the rules of a learning run, before and after it consolidates.
    params = PartialRuleParams(mu=150, consolidate=400, **changes)
    learner = PartialRuleLearner(params)
    for slices in (300, 200):
        for _ in walk(learner, slices):
            pass
        r = learner.rules
        for s in range(4096):
            q = np.where(valid(s, params), r.q[winners(r, s, params)], -np.inf)
            assert valid_values(r, s, params).tobytes() == q.tobytes()
            free = 0b111111 & ~lifted_mask(s) if params.descend else 0b111111
            rows, ok = r.situation_rules(s, free)
            support = np.where(ok, r.updates[rows], 0).max(axis=1, initial=0)
            candidates = valid(s, params)
            best = support[candidates].max()
            want = candidates & (support >= params.support * best) if best else candidates
            assert np.array_equal(supported(r, s, params, candidates), want)


def test_the_confidence_looked_up_is_the_formulas_bit_for_bit():
    i = np.concatenate([np.arange(5000), [10**6, 2**31 - 1]])
    for eta in (7.0, 50.0, 0.3, CONFIDENCE_TABLE - 0.5, CONFIDENCE_TABLE, 5000.0, -1.0, np.inf):
        looked_up = confidences(i, 0.8, eta)
        assert looked_up.tobytes() == confidence(i, 0.8, eta).tobytes()
    assert confidences(i, 0.8, 50.0)[-1] == 0.8


def test_pessimism_lets_a_less_relevant_rule_overrule_the_winner_once_consolidating():
    # "always -> leg 1 up" (R1, q 0.05) is the most relevant rule of every action with leg 1 up;
    # behind it "if leg 1 is down -> leg 1 up" (R2, a narrower view) predicts 0.01. With pessimism
    # 2 those actions are worth 0.01 once the rules consolidate (10 slices learned), below the
    # empty rule's 0.02 for the others, so the greedy action no longer lifts leg 1; before, and
    # without pessimism, R1's 0.05 wins.
    rows = [(0, 0, 0, 0), (0, 0, 0b1, 0b1), (0b1, 0, 0b1, 0b1)]
    n = len(rows)
    rules = RuleSet(
        view_mask=np.array([r[0] for r in rows]), view_values=np.array([r[1] for r in rows]),
        command_mask=np.array([r[2] for r in rows]), command_values=np.array([r[3] for r in rows]),
        q=np.array([0.02, 0.05, 0.01]), e=np.array([0.02, 0.001, 0.002]),
        i=np.full(n, 60), updates=np.array([10, 100, 100]), ids=np.arange(n), n_initial=n,
        next_id=n,
    )  # fmt: skip
    leg1 = (ACTIONS & 0b1) != 0
    for params, lifts_leg1 in (
        (PartialRuleParams(consolidate=10), True),
        (PartialRuleParams(consolidate=11, pessimism=2), True),
        (PartialRuleParams(consolidate=10, pessimism=2), False),
    ):
        learner = PartialRuleLearner(params, rules)
        assert bool(ACTIONS[learner.greedy(0)] & 0b1) == lifts_leg1, params
        assert np.all(learner.values(0)[leg1] == (0.05 if lifts_leg1 else 0.01))


def test_support_keeps_the_greedy_choice_to_actions_the_rules_have_experience_of():
    # Every action with leg 1 up is worth R1's 0.05; the tie goes to the next most relevant rule,
    # R3 (0.04, "leg 1 alone", 5 updates) over R2 (0.03, the tripod 1, 4, 5, 100 updates): both
    # set all six legs, so each singles out its action. Once consolidating, support 0.1 leaves
    # only the actions with at least 10 such updates: the tripod's. Without R2 and R3 no rule
    # singles out an action and every action stays a candidate.
    all_legs = 0b111111
    rows = [(0, 0, 0, 0), (0, 0, 0b1, 0b1), (0, 0, all_legs, 0b011001), (0, 0, all_legs, 0b1)]
    n = len(rows)
    rules = RuleSet(
        view_mask=np.array([r[0] for r in rows]), view_values=np.array([r[1] for r in rows]),
        command_mask=np.array([r[2] for r in rows]), command_values=np.array([r[3] for r in rows]),
        q=np.array([0.02, 0.05, 0.03, 0.04]), e=np.array([0.02, 0.001, 0.01, 0.01]),
        i=np.full(n, 60), updates=np.array([10, 100, 100, 5]), ids=np.arange(n), n_initial=n,
        next_id=n,
    )  # fmt: skip
    tripod, leg1 = ACTIONS.tolist().index(0b011001), ACTIONS.tolist().index(0b1)
    for params, executed in (
        (PartialRuleParams(consolidate=10, support=0.0), leg1),
        (PartialRuleParams(consolidate=11, support=0.1), leg1),
        (PartialRuleParams(consolidate=10, support=0.1), tripod),
        (PartialRuleParams(consolidate=10, support=0.01), leg1),
    ):
        assert PartialRuleLearner(params, rules).greedy(0) == executed, params
    every = np.ones(len(ACTIONS), dtype=bool)
    left = supported(rules, 0, PartialRuleParams(support=0.1), every)
    assert left.tolist() == [a == tripod for a in range(len(ACTIONS))]
    no_full = RuleSet(**{a: getattr(rules, a)[:2] for a in RuleSet.ARRAYS}, n_initial=2, next_id=2)
    assert supported(no_full, 0, PartialRuleParams(support=0.1), every).all()
    # the best-supported among the candidates sets the bar: without the tripod, "leg 1 alone"
    assert supported(rules, 0, PartialRuleParams(support=0.1), every & (ACTIONS != 0b011001))[leg1]
    for bad in (float("nan"), 1.5):
        with pytest.raises(ValueError, match=f"support {bad}"):
            PartialRuleParams(support=bad)
        with pytest.raises(ValueError, match=f"support {bad}"):
            QLearningParams(support=bad)


def test_rule_file_round_trip_with_the_configuration_the_rules_were_learned_with(tmp_path):
    params = PartialRuleParams(mu=80, **PRESETS["paper"])
    learner = PartialRuleLearner(params)
    for _ in walk(learner, 200):
        pass
    for name in ("rules.yaml", "rules.json"):
        rulefile.save(learner.rules, tmp_path / name, params)
        loaded = rulefile.load(tmp_path / name)
        for field in RuleSet.ARRAYS:
            assert np.array_equal(getattr(loaded.rules, field), getattr(learner.rules, field))
        assert (loaded.rules.n_initial, loaded.rules.next_id) == (37, learner.rules.next_id)
        assert loaded.params == params
    text = (tmp_path / "rules.yaml").read_text()
    assert describe(learner.rules, 40) in text
    assert "n_step: 1" in text and "mu: 80" in text


def test_a_rule_files_configuration_is_checked_and_a_file_before_it_has_the_defaults():
    data = rulefile.to_dict(three_rules(), PartialRuleParams())
    for name, bad, reason in [
        ("gamma", float("nan"), "gamma: nan is not valid"),
        ("n_step", "3", "n_step: '3' is not valid"),
        ("descend", 1, "descend: 1 is not valid"),
        ("speed", 1.0, "speed: 1.0 is not valid"),
        ("support", 1.5, "support 1.5 out of"),
        ("features", "margins", "learner features 'margins', rules 'paper'"),
    ]:
        broken = {**data, "learner": {**data["learner"], name: bad}}
        with pytest.raises(rulefile.RuleFileError, match=reason):
            rulefile.from_dict(broken)
    del data["learner"]
    assert rulefile.from_dict(data).params == PartialRuleParams()


@pytest.mark.parametrize(
    ("content", "reason"),
    [
        ("not: [closed", "cannot read rule file"),
        ("format: other\n", "not a freegait-rules/1 rule set"),
        ("format: freegait-rules/1\nrules: []\nn_initial: 0\nnext_id: 0\n", "empty rule"),
    ],
)
def test_corrupt_rule_files_raise_a_clear_error(tmp_path, content, reason):
    (tmp_path / "bad.yaml").write_text(content)
    with pytest.raises(rulefile.RuleFileError, match=reason):
        rulefile.load(tmp_path / "bad.yaml")


def test_bad_values_in_a_rule_file_are_refused(tmp_path):
    data = rulefile.to_dict(three_rules(), PartialRuleParams())
    data["rules"][1]["q"] = float("nan")
    with pytest.raises(rulefile.RuleFileError, match="rule 1: q nan"):
        rulefile.from_dict(data)
    data = rulefile.to_dict(three_rules(), PartialRuleParams())
    data["rules"][2]["command_mask"] = 64
    with pytest.raises(rulefile.RuleFileError, match="out of range"):
        rulefile.from_dict(data)
    data = rulefile.to_dict(three_rules(), PartialRuleParams())
    data["rules"][1]["id"], data["rules"][2]["id"] = 2, 1
    with pytest.raises(rulefile.RuleFileError, match="rule ids not ascending"):
        rulefile.from_dict(data)


def test_a_failed_save_leaves_the_previous_file(tmp_path, monkeypatch):
    path = tmp_path / "rules.json"
    rulefile.save(three_rules(), path, PartialRuleParams())
    before = path.read_text()

    def broken(*args, **kwargs):
        raise OSError("disk full")

    monkeypatch.setattr(rulefile.json, "dumps", broken)
    with pytest.raises(OSError, match="disk full"):
        rulefile.save(RuleSet.initial(0.05), path, PartialRuleParams())
    assert path.read_text() == before and list(tmp_path.iterdir()) == [path]


def test_a_keeper_records_whatever_makes_a_save_fail_and_saves_on(tmp_path, monkeypatch):
    keeper = rulefile.Keeper(tmp_path / "rules.json")
    real = rulefile.save

    def broken(*args, **kwargs):
        raise ValueError("not an OSError")

    monkeypatch.setattr(rulefile, "save", broken)
    keeper.keep(three_rules(), PartialRuleParams(), 1)
    keeper.flush()  # returns: the thread lives on
    assert keeper.failure.endswith("not an OSError") and keeper.saved is None
    monkeypatch.setattr(rulefile, "save", real)
    keeper.keep(three_rules(), PartialRuleParams(), 2)
    keeper.close()
    assert keeper.failure is None and keeper.saved == 2
    assert len(rulefile.load(tmp_path / "rules.json").rules) == len(three_rules())


def test_moving_a_rule_file_aside_twice_with_one_stamp_keeps_both(tmp_path):
    path = tmp_path / "rules.json"
    path.write_text("first")
    first = rulefile.aside(path, "20261225T000000Z")
    path.write_text("second")
    second = rulefile.aside(path, "20261225T000000Z")
    assert (first.name, second.name) == ("rules.20261225T000000Z.json",
                                         "rules.20261225T000000Z-2.json")  # fmt: skip
    assert (first.read_text(), second.read_text()) == ("first", "second") and not path.exists()


def test_q_learning_update_by_hand():
    learner = QLearner(QLearningParams(gamma=0.5, alpha=0.1, epsilon=0.0, initial_q=0.2))
    action = learner.act(5, np.random.default_rng(0))
    learner.learn(0.04, 9, np.random.default_rng(0))
    # q = 0.2 + 0.1 * (0.04 + 0.5 * 0.2 - 0.2) = 0.194
    assert learner.q[5][action] == pytest.approx(0.194)
    assert learner.greedy(1234) == 0 and set(learner.q) == {5}  # reading adds no row
    table = np.array([learner.values(s) for s in range(4096)])
    assert np.count_nonzero(table != 0.2) == 1


def test_q_learning_n_step_update_by_hand():
    params = QLearningParams(gamma=0.5, alpha=0.1, epsilon=0.0, initial_q=0.2, n_step=2)
    learner = QLearner(params)
    rng = np.random.default_rng(0)
    first = learner.act(5, rng)
    learner.learn(0.04, 9, rng)
    assert all(np.all(row == 0.2) for row in learner.q.values())  # slice 0 waits for slice 1
    learner.act(9, rng)
    learner.learn(0.02, 7, rng)
    # q = 0.2 + 0.1 * (0.04 + 0.5 * 0.02 + 0.25 * 0.2 - 0.2) = 0.19
    assert learner.q[5][first] == pytest.approx(0.19)
    assert sum(np.count_nonzero(row != 0.2) for row in learner.q.values()) == 1


def at(t: int):
    """A header stamp, ``t`` ns after the epoch: the order in which the learner published."""
    from builtin_interfaces.msg import Time

    return Time(sec=0, nanosec=t)


def test_rule_mirror_follows_increments_with_creations_and_removals():
    from freegait_learner.conversions import RuleMirror, rule_set_msg

    # evaluation switches off their defaults (they act only once consolidating: never here)
    params = PartialRuleParams(mu=50, consolidate=10**6, pessimism=3, support=0.2)
    learner = PartialRuleLearner(params)
    mirror = RuleMirror()
    assert mirror.apply(rule_set_msg(learner.rules, params, 0, at(0)))
    assert (mirror.params.consolidate, mirror.params.pessimism, mirror.params.support) == (
        10**6,
        3,
        0.2,
    )
    removed = 0
    for k, lr in enumerate(walk(learner, 300), start=1):
        changed = lr.changed_ids
        removed += len(lr.removed_ids)
        assert mirror.apply(rule_set_msg(lr.rules, params, k, at(k), changed, lr.removed_ids))
    assert removed > 50
    for name in RuleSet.ARRAYS:
        assert np.array_equal(getattr(mirror.rules, name), getattr(learner.rules, name)), name
    # an increment that skips a slice is refused
    assert not mirror.apply(rule_set_msg(learner.rules, params, 302, at(301), [], []))
    # a snapshot of slice 0 arriving late (another topic) is stale: the rules of 300 stay
    first = rule_set_msg(RuleSet.initial(params.initial_error), params, 0, at(0))
    assert mirror.stale(first) and not mirror.apply(first) and mirror.slice == 300
    assert np.array_equal(mirror.rules.q, learner.rules.q)
    # a new run: the learner's newest snapshot is for slice 0, and increments continue it
    assert mirror.apply(rule_set_msg(learner.rules, params, 0, at(302))) and mirror.slice == 0
    assert mirror.apply(rule_set_msg(learner.rules, params, 1, at(303), [], []))
    assert np.array_equal(mirror.rules.q, learner.rules.q)


def test_an_increment_carries_the_rules_asked_for_in_the_rule_sets_order():
    from freegait_learner.conversions import RuleMirror, rule_set_msg

    learner = PartialRuleLearner(PartialRuleParams(mu=200))
    for _ in walk(learner, 400):
        pass
    rules, rng = learner.rules, np.random.default_rng(3)
    assert len(rules) == 200 and rules.next_id > 220  # rules removed: gaps among the ids
    for _ in range(50):
        asked = rng.integers(0, rules.next_id + 5, size=rng.integers(0, 300))  # with repeats
        msg = rule_set_msg(rules, learner.params, 1, at(1), asked, [])
        rows = np.flatnonzero(np.isin(rules.ids, asked))  # the definition
        assert np.array_equal(msg.ids, rules.ids[rows])
        assert np.array_equal(msg.q, rules.q[rows])
        assert np.array_equal(msg.view_mask, rules.view_mask[rows])
    # the mirror takes the evaluation's switches of each message, changed or not
    mirror = RuleMirror()
    assert mirror.apply(rule_set_msg(rules, learner.params, 0, at(0)))
    assert (mirror.params.pessimism, mirror.params.support) == (0, 0.1)
    other = PartialRuleParams(mu=200, pessimism=2, support=0.3)
    assert mirror.apply(rule_set_msg(rules, other, 1, at(1), [], []))
    assert (mirror.params.pessimism, mirror.params.support) == (2, 0.3)
    assert mirror.apply(rule_set_msg(rules, other, 2, at(2), [], []))
    assert mirror.params.pessimism == 2


def test_rule_mirror_keeps_increments_that_come_before_their_snapshot():
    # At start the latched snapshot can arrive after the first increments (another topic).
    from freegait_learner.conversions import RuleMirror, rule_set_msg

    params = PartialRuleParams(mu=50)
    learner = PartialRuleLearner(params)
    snapshot = rule_set_msg(learner.rules, params, 0, at(0))
    increments = [
        rule_set_msg(lr.rules, params, k, at(k), lr.changed_ids, lr.removed_ids)
        for k, lr in enumerate(walk(learner, 80), start=1)
    ]
    mirror = RuleMirror()
    assert not any(mirror.apply(m) for m in increments[:60])  # nothing to continue yet
    assert mirror.slice is None and len(mirror.pending) == 60
    assert mirror.apply(snapshot) and mirror.slice == 60 and not mirror.pending
    assert all(mirror.apply(m) for m in increments[60:]) and mirror.slice == 80
    for name in RuleSet.ARRAYS:
        assert np.array_equal(getattr(mirror.rules, name), getattr(learner.rules, name)), name
    # a kept increment published before a newer snapshot (an older run) is not chained to it
    mirror = RuleMirror()
    assert not mirror.apply(rule_set_msg(learner.rules, params, 2, at(5), [], []))
    assert mirror.apply(rule_set_msg(learner.rules, params, 1, at(10)))
    assert mirror.slice == 1 and not mirror.pending


def test_learned_strategy_ignores_stale_rules_and_reports_gaps():
    from freegait_learner.conversions import rule_set_msg
    from freegait_learner.learned import Learned

    params = PartialRuleParams()
    rules = RuleSet.initial(params.initial_error)
    strategy = Learned()
    assert strategy.on_rules(rule_set_msg(rules, params, 5, at(1)))  # snapshot of slice 5
    assert strategy.on_rules(rule_set_msg(rules, params, 6, at(2), [], []))  # continues it
    assert strategy.on_rules(rule_set_msg(rules, params, 6, at(3)))  # the snapshot of 6, after it
    # published earlier: ignored, not a problem
    assert strategy.on_rules(rule_set_msg(rules, params, 4, at(0)))
    assert strategy.ready(6) and not strategy.on_rules(
        rule_set_msg(rules, params, 8, at(4), [], [])
    )
    # a new run keeps the rules, and waits for the snapshot of its first slice
    assert strategy.new_run() is strategy and not strategy.ready(0)


def test_margin_features_by_hand():
    lifted = [False, True, False, False, False, False]
    margins = [0.005, 0.02, 0.03, 0.0, 0.01, 0.024]
    s = margin_features(lifted, margins)
    assert s & 0xFFF == features(lifted, margins)  # the paper's 12 bits first
    # per leg: below 10 mm, below 25 mm (10 mm itself is not below 10 mm)
    below = [(1, 1), (0, 1), (0, 0), (1, 1), (0, 1), (0, 1)]
    assert [(s >> (12 + 2 * leg) & 1, s >> (13 + 2 * leg) & 1) for leg in range(6)] == below
    assert s >> 24 == 0
    with pytest.raises(ValueError, match="features must be one of"):
        PartialRuleParams(features="feet")
    with pytest.raises(ValueError, match="features must be one of"):
        QLearningParams(features="feet")
    # the sets the learner computes are those whose widths the messages' checks know
    assert set(FEATURES) == set(FEATURE_BITS)
    for name, observe in FEATURES.items():  # every bit within the width, the top one used
        s = observe([True] * 6, [0.005, 0.004, 0.003, 0.002, 0.001, 0.0])
        assert s >> FEATURE_BITS[name] == 0 and s >> (FEATURE_BITS[name] - 1) == 1


def test_rules_on_the_margins_features_are_kept_with_their_set_and_refused_by_another(tmp_path):
    learner = PartialRuleLearner(PartialRuleParams(mu=200, features="margins"))
    assert learner.rules.n_initial == 1 + 2 * 24 + 12
    for _ in walk(learner, 600):
        pass
    margin_rules = np.flatnonzero(learner.rules.view_mask >> 12)
    assert len(margin_rules) > 48  # more than the initial one-literal views: created on them
    assert "margin" in describe(learner.rules, int(margin_rules[-1]))
    path = tmp_path / "rules.yaml"
    rulefile.save(learner.rules, path, learner.params)
    loaded = rulefile.load(path).rules
    assert loaded.features == "margins"
    assert np.array_equal(loaded.view_mask, learner.rules.view_mask)
    with pytest.raises(ValueError, match="rules learned on the 'margins' features"):
        PartialRuleLearner(PartialRuleParams(), loaded)
    data = rulefile.to_dict(loaded, learner.params)
    data["features"] = "paper"
    del data["learner"]
    with pytest.raises(rulefile.RuleFileError, match="view_mask .* out of range"):
        rulefile.from_dict(data)
    data = rulefile.to_dict(three_rules(), PartialRuleParams())
    del data["features"], data["learner"]  # a file from before the keys: the paper's
    assert rulefile.from_dict(data).rules.features == "paper"


def test_the_learned_strategy_acts_on_the_features_the_rules_were_learned_on():
    from freegait_learner.conversions import rule_set_msg
    from freegait_learner.learned import Learned

    learner = PartialRuleLearner(PartialRuleParams(mu=200, features="margins"))
    for _ in walk(learner, 300):
        pass
    strategy = Learned(seed=3)
    assert strategy.on_rules(rule_set_msg(learner.rules, learner.params, 7, at(1)))
    assert strategy.mirror.params.features == "margins"
    hexapod = Hexapod(HEADINGS)
    state, _ = hexapod.reset(seed=4)
    rng = np.random.default_rng([3, 1])
    for k in range(50):
        up = strategy.decide(k, state.lifted, state.rear_margin).up
        s = margin_features(state.lifted, state.rear_margin)
        assert up == up_list(ACTIONS[evaluate(learner.rules, s, learner.params, rng).action])
        state, *_ = hexapod.step(up)
