"""The topic contract of the freegait graph (SPEC §4): topic names, QoS profiles, type names.

Every node, the tests and a future hardware driver take them from here, so the contract is written
once. Names are relative, so namespaces and remaps work.
"""

from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy


def type_name(cls) -> str:
    """A message or service class -> its ROS name: ``freegait_msgs.msg.LegStates`` ->
    ``freegait_msgs/msg/LegStates`` (as the graph, rosbag2 and ``ros2 topic`` spell it)."""
    package, kind = cls.__module__.split(".")[:2]
    return f"{package}/{kind}/{cls.__name__}"


CMD_VEL = "cmd_vel"
LEG_STATES = "freegait/leg_states"
STEP_COMMAND = "freegait/step_command"
REWARD = "freegait/reward"
EXPERIENCE = "freegait/experience"
GAIT_STATE = "freegait/gait_state"
RULES = "freegait/rules"
RULES_SNAPSHOT = "freegait/rules/snapshot"
ODOM = "odom"
TF = "tf"
TERRAIN = "freegait/terrain"
MARKERS = "freegait/markers"
DIAGNOSTICS = "diagnostics"
ROBOT_DESCRIPTION = "robot_description"
JOINT_STATES = "joint_states"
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
EXPERIENCE_QOS = QoSProfile(
    depth=1000, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.TRANSIENT_LOCAL
)
"""Experience (one message per executed slice, for the learner): reliable, and the last 1000 kept
by the robot and by the learner's subscription, so that a learner that falls up to 1000 slices
behind a robot (100 s of a robot at 10 Hz) still gets every slice; beyond that the oldest are
dropped, and the learner counts each slice it never got as lost."""
RULES_QOS = QoSProfile(
    depth=100, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.TRANSIENT_LOCAL
)
"""Rule-set increments: reliable, and the last 100 kept for late joiners. With a snapshot at most
every 100 slices, a gait node that (re)joins gets the latest snapshot and every increment since,
and rebuilds the rules the learner holds now."""
TF_QOS = QoSProfile(depth=100, reliability=ReliabilityPolicy.RELIABLE)
"""tf, as tf2's broadcasters use it."""

MAY_MISS = frozenset({LEG_STATES, GAIT_STATE, ODOM, TF, MARKERS, DIAGNOSTICS, JOINT_STATES})
"""The topics a reader may miss messages of, so that a check of them is one of consistency (each
message that came is right), never of completeness. The volatile ones (odom, tf, markers, gait
state, diagnostics) give a reader nothing published before the publisher matched it, and a
publisher may skip building them while nobody is matched; leg states keep only the latest, which
replaces one not yet delivered to a slow reader (in lockstep the next state waits for a command,
so a commander gets every one). Every other topic of the robot's and the gait's (rewards, step
commands, rule increments) keeps a history of 100 for transient-local readers, the experience one
of 1000: a reader that matched late or fell behind by fewer than that many slices still gets every
message."""

TYPES = {
    CMD_VEL: "geometry_msgs/msg/Twist",
    LEG_STATES: "freegait_msgs/msg/LegStates",
    STEP_COMMAND: "freegait_msgs/msg/StepCommand",
    REWARD: "freegait_msgs/msg/Reward",
    EXPERIENCE: "freegait_msgs/msg/Experience",
    GAIT_STATE: "freegait_msgs/msg/GaitState",
    RULES: "freegait_msgs/msg/RuleSet",
    RULES_SNAPSHOT: "freegait_msgs/msg/RuleSet",
    ODOM: "nav_msgs/msg/Odometry",
    TF: "tf2_msgs/msg/TFMessage",
    TERRAIN: "nav_msgs/msg/OccupancyGrid",
    MARKERS: "visualization_msgs/msg/MarkerArray",
    DIAGNOSTICS: "diagnostic_msgs/msg/DiagnosticArray",
    ROBOT_DESCRIPTION: "std_msgs/msg/String",
    JOINT_STATES: "sensor_msgs/msg/JointState",
}
"""Each topic's message type (``cmd_vel`` is ``geometry_msgs/msg/TwistStamped`` when the robot's
``cmd_vel_stamped`` is set)."""

NOTES = {
    CMD_VEL: "Direction of linear x/y = heading, angular z turns the body; zero = stand. The gait "
    "node does not need it: LegStates carries the heading, the turn and the rear margins.",
    LEG_STATES: "One per slice, carries its slice index, the heading, the turn (rad/m), lifted "
    "legs, feet, rear margins. The gait and the learner subscribe with depth 100: no slice is "
    "overwritten while they work.",
    STEP_COMMAND: "Must carry the current slice; an up set that is not one of the 18 stable ones "
    "is refused and the robot holds. The robot subscribes volatile: never a stale command.",
    REWARD: "Advance of the slice [m], unblocked_advance, blocked, held, and executed: the up set "
    "the robot executed (all false when it held). A learner or recorder discovered late loses "
    "no slice.",
    EXPERIENCE: "One per executed slice, after its reward: the leg states it opened with, its "
    "reward (executed included) and the leg states after it. What the learner learns from, "
    "with a history of 1000: it loses no slice unless it falls that far behind (then it counts "
    "them as lost).",
    GAIT_STATE: "Relations, state string, CCN, allowed legs, virtual state when different; built "
    "only when someone subscribes.",
    RULES: "Increment after each learned slice: the changed rules as one array per field, removed "
    "ids, and how actions are evaluated (beta, eta, the learner's switches); slice = the slice "
    "these rules are to act on (in a fleet: the count of slices learned); header stamps order the "
    "two topics.",
    RULES_SNAPSHOT: "The whole set, for late joiners: at start, after a reset, at the start of a "
    "new run, every snapshot_every slices, and once a second when no slice passed.",
    ODOM: "odom -> base_link (position and yaw), REP 105; twist in base_link; same stamp as the "
    "leg states it goes out with, so as the slice's reward (the first one, of the start pose, "
    "has none).",
    TF: "odom -> base_link.",
    TERRAIN: "Holes = 100, ground = 0; an empty grid when flat.",
    MARKERS: "Feet (green down, red up), each leg's workspace outline (a line strip), heading "
    "arrow, in base_link.",
    ROBOT_DESCRIPTION: "The URDF of the robot (freegait_msgs' urdf/hexapod.urdf, or the file of "
    "the robot_description parameter), once, latched, as robot_state_publisher publishes it; "
    "under hardware ros2_control the robot's side publishes it and the driver reads it.",
    JOINT_STATES: "The 18 joints leg<i>_coxa, leg<i>_femur, leg<i>_tibia (the description's), as "
    "joint_state_broadcaster publishes them: measured on the MuJoCo body (positions, velocities, "
    "efforts, every control step), from the legs' inverse kinematics on the kinematic sim and "
    "the sim-backed driver (positions, with each leg states); built only when someone subscribes; "
    "under hardware ros2_control, the robot's.",
    DIAGNOSTICS: "1 Hz, one status per node: the robot's interlock counters and its current slice "
    "in a status named '<node name>: interlock' (also on every refusal), the "
    "gait's strategy, wait and dropped inputs, the learner's rules, slices learned, each robot's "
    "lag (its newest leg states' slice less the next slice to learn), slices lost, last save "
    "and dropped inputs.",
}
"""What each topic carries, for the node reference (docs/reference.md)."""

_ROBOT = {
    LEG_STATES: LATCHED_QOS,
    ROBOT_DESCRIPTION: LATCHED_QOS,
    JOINT_STATES: STREAM_QOS,
    REWARD: HISTORY_QOS,
    EXPERIENCE: EXPERIENCE_QOS,
    ODOM: STREAM_QOS,
    TF: TF_QOS,
    MARKERS: STREAM_QOS,
    DIAGNOSTICS: STREAM_QOS,
}
ENDPOINTS = {
    "driver": {
        "publishes": _ROBOT,
        "subscribes": {STEP_COMMAND: COMMAND_QOS, CMD_VEL: COMMAND_QOS},
        "services": {},
    },
    "sim": {
        "publishes": {**_ROBOT, TERRAIN: LATCHED_QOS},
        "subscribes": {STEP_COMMAND: COMMAND_QOS, CMD_VEL: COMMAND_QOS},
        "services": {},
    },
    "gait": {
        "publishes": {STEP_COMMAND: HISTORY_QOS, GAIT_STATE: STREAM_QOS, DIAGNOSTICS: STREAM_QOS},
        "subscribes": {LEG_STATES: TAKE_ALL_QOS, RULES: RULES_QOS, RULES_SNAPSHOT: TAKE_ALL_QOS},
        "services": {},
    },
    "learner": {
        "publishes": {RULES: RULES_QOS, RULES_SNAPSHOT: LATCHED_QOS, DIAGNOSTICS: STREAM_QOS},
        "subscribes": {EXPERIENCE: EXPERIENCE_QOS, LEG_STATES: TAKE_ALL_QOS},
        "services": {
            "~/save": "std_srvs/srv/Trigger: save the rules to the rule file now.",
            "~/reset": "std_srvs/srv/Trigger: start again from the initial rules (the rule file "
            "moved aside).",
        },
    },
}
"""Each kind of node's side of the contract: the topics it publishes and subscribes with their
QoS, and its services. The robot is the sim node or the hardware driver (which has no terrain
map to publish); a learner of a fleet subscribes to each robot's topics under its namespace.
tests/test_contract.py checks these against the nodes themselves."""

EXECUTABLES = {
    "sim_node": "sim",
    "driver_node": "driver",
    "gait_node": "gait",
    "learner_node": "learner",
}
"""The graph files' executables and the kind of node each one is."""
