# JAIR's algorithm (partial_rules.PRESETS["jair"]): the paper preset with every change of ours
# off, JAIR's figure's eta, and our first mu and alpha: the learner as it was before the diagnosis
# (docs/learner.md, "The learner, measured"). A layer on top of learner.yaml, as learner_paper.yaml
# (learning_curve and diagnose: --preset jair). Each comment is the parameter's, from learner.yaml.
/**/freegait_learner:
  ros__parameters:
    # Discount factor gamma [1] (our choice, with n_step and average_values: what a departure from the tripod costs comes slices after it; 0.5, the paper preset's, was our first choice, docs/learner.md).
    gamma: 0.5
    # Rewards in a target before it bootstraps: q* = c (r + gamma r' + ... + gamma^n v), a slice learned n - 1 slices after it ran (our switch, freegait_learner.returns; 1: the paper's one-step target, the paper preset).
    n_step: 1
    # The target scaled by c = 1 - gamma: values of a reward's order [m per slice], not its discounted sum (a constant reward r gives (1 - gamma^n) r / (1 - (1 - gamma) gamma^n), 0.29 r at gamma 0.9 and n_step 3), and the bootstrapped value damped to (1 - gamma) gamma^n (our switch, freegait_learner.returns; off: discounted sums, the paper's and the paper preset's).
    average_values: false
    # Slices learned after which the learner consolidates what it knows: it acts greedily (no exploration), creates no rules, and each rule's q and e average all its updates (no learning-rate floor alpha) (our switch, a quarter of the README's budget of 20000 slices; 0: never, the paper's and the paper preset's; docs/studies.md, "Online learning that stops paying").
    consolidate: 0
    # Once consolidating, the greedy choice is among the actions the rules have experience of: an action's support is the most updates of an active rule that singles it out among the situation's actions (its command sets every leg that can move), and an action whose support is below this fraction of the best-supported action's is not a candidate (every action is where no rule singles one out) (our switch, as batch-constrained offline RL keeps to the actions of its data; 0: every action, the paper's and the paper preset's; docs/studies.md, "Keeping to what the rules know").
    support: 0.0
    # Floor of the learning rate m = max(alpha, 1/(n+1)), n the rule's updates so far: an average until 1/(n+1) reaches alpha (SPEC's Venturini averaging; n rather than the confidence index i, which can drop) [1] (our choice: 0.05 before, docs/learner.md).
    alpha: 0.05
    # Confidence index at which the confidence reaches beta (our choice: JAIR's figure has 7; a rule must then have predicted well 50 times before it wins on its own error, docs/learner.md).
    eta: 7.0
    # Cap on the number of rules mu (our choice: 1000 before, docs/learner.md).
    mu: 1000
    # A leg in the air always descends: the actions of a situation are the stable up sets of the legs on the ground (our choice: holding a lifted leg up never carries it anywhere; off: every stable up set, as in JAIR's task).
    descend: false
    # Exploration samples each winner's q from q +- 2 eps / sqrt(n + 1), n its updates, fading as its estimate firms up (our choice; off: q +- 2 eps, JAIR).
    fading: false
    # Only rules with a command (and the empty rule) can win an action: a rule with an empty command would give every action the same value (our choice; off: any rule, JAIR).
    command_winners: false
    # Actions whose guesses tie (one rule wins them all) are ranked by their next most relevant rules (our choice; off: the first action, which favoured fewer legs up).
    tie_break: false
    # Create rules when the target falls outside the winner's interval q +- 2 eps (our choice; off: when the winner's error exceeds the empty rule's e, JAIR).
    create_on_miss: false
