"""The laboratory of freegait: the paper's experiment in-process, and every study, figure and
benchmark, apart from the nodes a robot runs. Its tools, each a console script
(``ros2_ws/run freegait_lab <tool>``):

* the harness: ``experiment`` (a strategy or a learner on the cores, seeded; no ROS);
* the paper's figures and tables: ``compare_gaits`` (the hand-coded strategies, Fig. 1's lines),
  ``learning_curve`` (learners online from scratch, deployed on unseen robots: Fig. 1),
  ``step_diagram`` (Fig. 2), ``bag_plot`` (a recorded run, from its bag);
* studies: ``diagnose`` (where a learner loses against ccn), ``policy_search`` (the best policy
  of the paper's 12 features), ``baselines`` (stable-baselines3 on the same task),
  ``fleet_learning`` (one learner, several robots, in-process), ``top_rules`` (a rule file's
  most relevant rules);
* the stability rules: ``stability_rules`` (what the geometric criterion allows on the intact
  robot that the paper's rule forbids, and the reverse);
* the physical body: ``physics`` (the gaits on the MuJoCo body against the kinematic model),
  ``body_picture`` (the body walking, drawn), ``bridge`` (the gaits through ros2_control's topics
  against the in-process body);
* costs: ``benchmark`` (time and memory per slice against ccn), ``graph_bench`` (the graphs over
  DDS against a bare ping-pong, the fleet)."""
