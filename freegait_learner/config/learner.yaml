# Parameters of the freegait_learner node, with the code's defaults; each comment says what the
# parameter means, its unit and where the default comes from (paper, JAIR, or our choice). The
# defaults are the configuration the README's results are measured with; learner_paper.yaml and
# learner_jair.yaml, layered on top, give the paper's algorithm and JAIR's.
/**/freegait_learner:
  ros__parameters:
    # Seed of rule creation (the gait node's seed drives the acting).
    seed: 0
    # The rule file (.yaml/.json) the learner resumes from at its start (and at a respawn) and keeps its rules in; empty: rules.json in freegait/<the node's namespace>/ under the ROS home directory ($ROS_HOME, else ~/.ros).
    rules_file: ""
    # Save the rules to rules_file every this many slices learned [1] (beside the learning: a crash loses at most these and those learned while the last save was written), and when the learner stops; 0: only when it stops.
    save_every: 50
    # Start from the initial controller: the rule file there is moved aside (renamed <name>.<UTC time>.<suffix>, never deleted) and the new rules kept in its place.
    start_over: false
    # Publish a full snapshot every this many slices [1]; at most 100 (the increments kept for late joiners) for a gait node that rejoins to catch up; 0: only at start, after a reset and at a new run.
    snapshot_every: 100
    # false: run the learned gait without learning: the rules of rules_file (which must exist; empty: the default one) are published and never change; the gait still samples their intervals.
    learn: true
    # Namespaces of the robots to learn from, comma-separated (e.g. robot1,robot2); empty: the one robot in the node's namespace.
    robots: ""
    # Discount factor gamma [1] (our choice, with n_step and average_values: what a departure from the tripod costs comes slices after it; 0.5, the paper preset's, was our first choice, docs/learner.md).
    gamma: 0.9
    # Floor of the learning rate m = max(alpha, 1/(n+1)), n the rule's updates so far: an average until 1/(n+1) reaches alpha (SPEC's Venturini averaging; n rather than the confidence index i, which can drop) [1] (our choice: 0.05 before, docs/learner.md).
    alpha: 0.02
    # Maximum confidence beta < 1 [1] (JAIR's figure).
    beta: 0.8
    # Confidence index at which the confidence reaches beta (our choice: JAIR's figure has 7; a rule must then have predicted well 50 times before it wins on its own error, docs/learner.md).
    eta: 50.0
    # At most tau new rules per slice (our choice; JAIR names the bound).
    tau: 5
    # Cap on the number of rules mu (our choice: 1000 before, docs/learner.md).
    mu: 3000
    # A rule is redundant when a more general rule's value is within this [m] and its error is not larger (our choice of the test JAIR leaves open).
    redundancy: 0.01
    # Error e of a rule before its first update [m] (our choice: about the largest reward, so that the first intervals explore).
    initial_error: 0.05
    # A leg in the air always descends: the actions of a situation are the stable up sets of the legs on the ground (our choice: holding a lifted leg up never carries it anywhere; off: every stable up set, as in JAIR's task).
    descend: true
    # Exploration samples each winner's q from q +- 2 eps / sqrt(n + 1), n its updates, fading as its estimate firms up (our choice; off: q +- 2 eps, JAIR).
    fading: true
    # Only rules with a command (and the empty rule) can win an action: a rule with an empty command would give every action the same value (our choice; off: any rule, JAIR).
    command_winners: true
    # Actions whose guesses tie (one rule wins them all) are ranked by their next most relevant rules (our choice; off: the first action, which favoured fewer legs up).
    tie_break: true
    # Create rules when the target falls outside the winner's interval q +- 2 eps (our choice; off: when the winner's error exceeds the empty rule's e, JAIR).
    create_on_miss: true
    # Rewards in a target before it bootstraps: q* = c (r + gamma r' + ... + gamma^n v), a slice learned n - 1 slices after it ran (our switch, freegait_learner.returns; 1: the paper's one-step target, the paper preset).
    n_step: 3
    # The target scaled by c = 1 - gamma: values of a reward's order [m per slice], not its discounted sum (a constant reward r gives (1 - gamma^n) r / (1 - (1 - gamma) gamma^n), 0.29 r at gamma 0.9 and n_step 3), and the bootstrapped value damped to (1 - gamma) gamma^n (our switch, freegait_learner.returns; off: discounted sums, the paper's and the paper preset's).
    average_values: true
    # Slices learned after which the learner consolidates what it knows: it acts greedily (no exploration), creates no rules, and each rule's q and e average all its updates (no learning-rate floor alpha) (our switch, a quarter of the README's budget of 20000 slices; 0: never, the paper's and the paper preset's; docs/studies.md, "Online learning that stops paying").
    consolidate: 5000
    # Once consolidating, each action is valued by the lowest q among its this many most relevant rules (the empty rule where it has fewer), not by its winner's alone: a rule fitted on a wider view is overruled by one that knows the situation better (our switch; 0 or 1: the winner's, the paper's; docs/studies.md, "Online learning that stops paying").
    pessimism: 0
    # Once consolidating, the greedy choice is among the actions the rules have experience of: an action's support is the most updates of an active rule that singles it out among the situation's actions (its command sets every leg that can move), and an action whose support is below this fraction of the best-supported action's is not a candidate (every action is where no rule singles one out) (our switch, as batch-constrained offline RL keeps to the actions of its data; 0: every action, the paper's and the paper preset's; docs/studies.md, "Keeping to what the rules know").
    support: 0.1
    # The situation's features: paper, the paper's 12 bits; margins, those and two bits per leg on its rear margin, below 10 mm and below 25 mm (24 bits, beyond the paper; docs/studies.md).
    features: paper
