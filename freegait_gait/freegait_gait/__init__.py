"""The gait of freegait: each slice's step command from the robot's leg states (SPEC §2), and the
tools a user runs around the graph:

* ``rules``: the gait state, the stepping rule, the stability rule and CCN (standard library);
* ``strategies``: the hand-coded strategies (basic, ccn, the tripod), and the entry points
  through which others plug in (freegait_learner's ``learned``);
* ``node``: the gait node (``gait_node``);
* ``launcher``: ``launch_graph``, a graph file's nodes as processes (ros2 launch's job where it
  is missing); ``teleop`` (``heading``), ``status``, ``record`` (a rosbag2 bag) and
  ``bag_summary``: the robot commanded, watched and recorded.
"""
