# The paper's algorithm (partial_rules.PRESETS["paper"]): the one-step target at gamma 0.5,
# learning and exploring throughout, with our other changes to JAIR's algorithm as by default: the
# learner of the README's second row. A layer on top of learner.yaml, e.g.
#   launch_graph --graph <share of freegait_gait>/config/graph_learning.yaml \
#     --params <share of freegait_learner>/config/learner_paper.yaml
#   ros2 launch freegait_gait freegait.launch.py graph:=graph_learning.yaml \
#     extra_params:=$(ros2 pkg prefix freegait_learner)/share/freegait_learner/config/learner_paper.yaml
# (learning_curve and diagnose: --preset paper). Each comment is the parameter's, from learner.yaml.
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
