# Parameters of the freegait_gait node, with the code's defaults (GaitNodeConfig); each comment
# says what the parameter means.
/**/freegait_gait:
  ros__parameters:
    # Gait strategy: basic, ccn, tripod, or learned (from freegait_learner, when installed); can be changed while running (ros2 param set), an unknown name is refused.
    strategy: ccn
    # Seed of strategies that draw (learned).
    seed: 0
    # A strategy that acts with learned rules (learned) waits for the rules learned from the slice before (lockstep: the run over the graph is the in-process one); false: it acts with the latest rules it has (several robots feed one learner).
    rules_in_step: true
    # rules_in_step false: the most slices this robot may run ahead of the learner (its next slice to learn from this robot, in the rules' robots_next) before the gait waits for it, so that a learner slower than the fleet slows the robots instead of losing their slices (the experience history holds 1000) or acting on rules thousands of slices old; 0: never wait.
    max_lead: 50
