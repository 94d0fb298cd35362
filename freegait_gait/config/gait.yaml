# Parameters of the freegait_gait node, with the code's defaults (GaitNodeConfig); each comment
# says what the parameter means.
/**/freegait_gait:
  ros__parameters:
    # Gait strategy: basic, ccn, tripod, or learned (from freegait_learner, when installed); can be changed while running (ros2 param set), an unknown name is refused.
    strategy: ccn
    # Seed of strategies that draw (learned).
    seed: 0
    # A strategy that acts with learned rules (learned) waits for the rules learned from the slice before (lockstep: the run over the graph is the in-process one); false: it acts with the latest rules it has (several robots feed one learner). A robot that goes on to its next slice while one waits (realtime) is answered with the rules held from then on.
    rules_in_step: true
    # rules_in_step false: the most slices this robot may run ahead of the learner (its next slice to learn from this robot, in the rules' robots_next) before the gait waits for it, so that a learner slower than the fleet slows the robots instead of losing their slices (the experience history holds 1000) or acting on rules thousands of slices old; 0: never wait. Only a robot that waits for its gait (lockstep) is held so: see max_lead_realtime.
    max_lead: 50
    # max_lead for a robot that goes on to its next slice without waiting for its gait (realtime) [slices]: 0, never held: a realtime robot that loses its learner (a link cut, a learner restarting) walks on with the rules it holds, and the learner counts what it can no longer take as lost; above 0, held when that far ahead of the learner (its slices then held: no advance), a choice for a fleet whose learner cannot keep up (docs/fleet.md).
    max_lead_realtime: 0
