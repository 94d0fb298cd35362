"""The topic contract of the freegait graph (SPEC §4): topic names and QoS profiles.

Every node, the tests and a future hardware driver take them from here, so the contract is written
once. Names are relative, so namespaces and remaps work.
"""

from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy

CMD_VEL = "cmd_vel"
LEG_STATES = "freegait/leg_states"
STEP_COMMAND = "freegait/step_command"
REWARD = "freegait/reward"
GAIT_STATE = "freegait/gait_state"
RULES = "freegait/rules"
RULES_SNAPSHOT = "freegait/rules/snapshot"
ODOM = "odom"
TF = "tf"
TERRAIN = "freegait/terrain"
MARKERS = "freegait/markers"
DIAGNOSTICS = "diagnostics"
ROBOT_STATUS = ": interlock"
"""A robot node's status on ``diagnostics`` is named ``<node name>: interlock``; its values are
its interlock counters and ``slice``, the slice it is at."""

COMMAND_QOS = QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE)
"""Commands (step commands, cmd_vel): reliable, small depth."""
LATCHED_QOS = QoSProfile(
    depth=1, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.TRANSIENT_LOCAL
)
"""Latest state for late joiners (leg states, terrain, rule snapshot)."""
TAKE_ALL_QOS = QoSProfile(
    depth=100, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.TRANSIENT_LOCAL
)
"""How the gait and learner nodes subscribe to leg states and rule snapshots: the contract's
reliability and durability, but a history deep enough that a flood from another publisher on the
topic cannot push the robot's (or the learner's) message out before it is taken."""
STREAM_QOS = QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE)
"""Per-slice outputs (reward, odom, gait state, markers, diagnostics)."""
HISTORY_QOS = QoSProfile(
    depth=100, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.TRANSIENT_LOCAL
)
"""Every publisher of step commands and rewards uses this: a learner or recorder discovered a
little late still gets every slice (they subscribe with this profile, which needs a transient-local
publisher); the sim subscribes to commands volatile (COMMAND_QOS), so it never executes a stale
one."""
RULES_QOS = QoSProfile(
    depth=100, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.TRANSIENT_LOCAL
)
"""Rule-set increments: reliable, and the last 100 kept for late joiners. With a snapshot at most
every 100 slices, a gait node that (re)joins gets the latest snapshot and every increment since,
and rebuilds the rules the learner holds now."""
TF_QOS = QoSProfile(depth=100, reliability=ReliabilityPolicy.RELIABLE)
"""tf, as tf2's broadcasters use it."""

MAY_MISS = frozenset({LEG_STATES, GAIT_STATE, ODOM, TF, MARKERS, DIAGNOSTICS})
"""The topics a reader may miss messages of, so that a check of them is one of consistency (each
message that came is right), never of completeness. The volatile ones (odom, tf, markers, gait
state, diagnostics) give a reader nothing published before the publisher matched it, and a
publisher may skip building them while nobody is matched; leg states keep only the latest, which
replaces one not yet delivered to a slow reader (in lockstep the next state waits for a command,
so a commander gets every one). Every other topic of the robot's and the gait's (rewards, step
commands, rule increments) keeps a history of 100 for transient-local readers: a reader that
matched late or fell behind by fewer than 100 slices still gets every message."""
