"""The learner of freegait: the partial-rule algorithm (SPEC §3) and its node, with nothing of the
simulator, the driver or the laboratory (freegait_lab):

* ``partial_rules``: rules, their statistics, creation and elimination, acting (the paper's
  algorithm, our switches, ``PRESETS``);
* ``qlearning``: the baseline, a Q table over the same situations and actions;
* ``returns``: the n-step targets both learn from;
* ``rulefile``: a rule set on disk, with the parameters it was learned with;
* ``conversions``: a rule set as the ``RuleSet`` message and back (``RuleMirror``);
* ``learned``: the gait node's ``learned`` strategy, acting with the rules the learner publishes;
* ``node``: the learner node (``learner_node``)."""
