"""The sim node: carries the ``Hexapod`` core over the freegait topic contract (SPEC §4)."""

from __future__ import annotations

import sys
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import Twist, TwistStamped
from nav_msgs.msg import OccupancyGrid, Odometry
from rclpy.exceptions import ParameterException
from rclpy.node import Node
from sensor_msgs.msg import JointState
from std_msgs.msg import String
from tf2_msgs.msg import TFMessage
from visualization_msgs.msg import MarkerArray

from freegait_msgs import checks
from freegait_msgs.contract import (
    CMD_VEL,
    COMMAND_QOS,
    DIAGNOSTICS,
    EXPERIENCE,
    EXPERIENCE_QOS,
    HISTORY_QOS,
    JOINT_STATES,
    LATCHED_QOS,
    LEG_STATES,
    MARKERS,
    ODOM,
    REWARD,
    ROBOT_DESCRIPTION,
    ROBOT_STATUS,
    STEP_COMMAND,
    STREAM_QOS,
    TERRAIN,
    TF,
    TF_QOS,
)
from freegait_msgs.description import DescriptionError, JointStates, Legs, urdf_path
from freegait_msgs.msg import Experience, LegStates, Reward, StepCommand
from freegait_msgs.node_main import (
    QUIET,
    QUIET_SUBSCRIPTION,
    InputGuard,
    declare_parameters,
    diagnostics,
    run_node,
)
from freegait_msgs.params import param
from freegait_sim import conversions
from freegait_sim.hexapod import Hexapod, HexapodParams
from freegait_sim.terrain import TerrainError


@dataclass(frozen=True)
class RobotConfig:
    """Parameters of a robot node (the sim's, a hardware driver's) besides its robot's."""

    mode: str = param(
        "lockstep",
        "lockstep: a slice runs when its StepCommand arrives (deterministic); realtime: slices at "
        "a fixed rate, a missing command is a missed slice and the robot holds.",
    )
    slice_period: float = param(
        0.1, "Duration of a slice [s]: the realtime rate, and the time base of odom twist."
    )
    cmd_vel_stamped: bool = param(
        False, "Subscribe to cmd_vel as geometry_msgs/TwistStamped instead of Twist."
    )
    odom_frame: str = param("odom", "World frame of odometry, tf and the terrain.")
    base_frame: str = param("base_link", "Body frame (REP 103) of feet and markers.")
    robot_description: str = param(
        "",
        "URDF file of the robot, published on robot_description, whose legs' kinematics give "
        "the joint states; empty: the freegait hexapod's (freegait_msgs' urdf/hexapod.urdf; "
        "under hardware ros2_control: the robot's robot_description topic).",
    )

    def __post_init__(self) -> None:
        if self.mode not in ("lockstep", "realtime"):
            raise ValueError(f"mode must be lockstep or realtime, got {self.mode!r}")
        if not self.slice_period > 0:
            raise ValueError(f"slice_period must be > 0 s, got {self.slice_period}")


@dataclass(frozen=True)
class SimNodeConfig(RobotConfig):
    """The sim node's parameters besides the robot's (``HexapodParams``)."""

    seed: int = param(0, "Seed of the run (initial posture, random terrain, headings).")


class RobotNode(Node):
    """The robot's side of the topic contract (SPEC §4), over a robot core with ``Hexapod``'s
    API (``observe``, ``step``, ``hold``, ``set_velocity``, ``position``, ``yaw``, ``counters``,
    ``nominal``, ``workspaces``): leg states each slice, the step command of the current slice
    executed (lockstep) or taken at the slice rate (realtime), a reward per slice, odometry and
    tf, markers, diagnostics with the interlock's counters. The sim node and the hardware driver
    (``freegait_driver``) are its two kinds; a subclass declares its parameters, builds its robot
    and calls ``start``."""

    def start(
        self,
        robot,
        config: RobotConfig,
        description: str | None,
        joints: Callable[[], JointStates | None] | None,
    ) -> None:
        """Publish and serve the contract for ``robot``; ``description``: the URDF to publish on
        robot_description, and ``joints``: the robot's joints now, for joint_states (returning
        None: nothing to publish now); None for either: the robot's side publishes it."""
        self.robot, self.config, self.joints = robot, config, joints
        self.diagnostic_name = self.get_name() + ROBOT_STATUS
        self.refused = {"wrong_slice": 0, "bad_cmd_vel": 0, "missed_slices": 0}
        self.inputs = InputGuard(self)
        self.pending: StepCommand | None = None
        self.pub_states = self.create_publisher(
            LegStates, LEG_STATES, LATCHED_QOS, event_callbacks=QUIET
        )
        self.pub_reward = self.create_publisher(Reward, REWARD, HISTORY_QOS, event_callbacks=QUIET)
        self.pub_experience = self.create_publisher(
            Experience, EXPERIENCE, EXPERIENCE_QOS, event_callbacks=QUIET
        )
        self.pub_odom = self.create_publisher(Odometry, ODOM, STREAM_QOS, event_callbacks=QUIET)
        self.pub_tf = self.create_publisher(TFMessage, TF, TF_QOS, event_callbacks=QUIET)
        self.pub_markers = self.create_publisher(
            MarkerArray, MARKERS, STREAM_QOS, event_callbacks=QUIET
        )
        self.pub_diag = self.create_publisher(
            DiagnosticArray, DIAGNOSTICS, STREAM_QOS, event_callbacks=QUIET
        )
        if joints is not None:
            self.pub_joints = self.create_publisher(
                JointState, JOINT_STATES, STREAM_QOS, event_callbacks=QUIET
            )
        if description is not None:
            self.pub_description = self.create_publisher(
                String, ROBOT_DESCRIPTION, LATCHED_QOS, event_callbacks=QUIET
            )
            self.pub_description.publish(String(data=description))
        self.create_subscription(
            StepCommand, STEP_COMMAND, self.on_step_command, COMMAND_QOS,
            event_callbacks=QUIET_SUBSCRIPTION,
        )  # fmt: skip
        twist = TwistStamped if config.cmd_vel_stamped else Twist
        self.create_subscription(
            twist, CMD_VEL, self.on_cmd_vel, COMMAND_QOS, event_callbacks=QUIET_SUBSCRIPTION
        )
        if config.mode == "realtime":
            self.create_timer(config.slice_period, self.on_slice_timer)
        self.create_timer(1.0, self.every_second)
        self.slice_a_second_ago: int | None = None
        self.outlines = robot.nominal[:, None, :] + robot.workspaces.outline()
        state, stamp = robot.observe(), self.get_clock().now().to_msg()
        self.states_msg = conversions.leg_states_to_msg(state, stamp, config.base_frame)
        self.publish_slice(state, stamp, (0.0, 0.0, 0.0))

    # -- callbacks --------------------------------------------------------------------------

    def on_step_command(self, msg: StepCommand) -> None:
        if not self.inputs.accept(STEP_COMMAND, checks.step_command(msg)):
            return
        current = self.states_msg.slice
        if msg.slice != current:
            self.refuse("wrong_slice", f"step command for slice {msg.slice}, current {current}")
        elif self.config.mode == "lockstep":
            self.run_slice(msg)
        else:
            self.pending = msg

    def on_slice_timer(self) -> None:
        command, self.pending = self.pending, None
        if command is None:
            self.refused["missed_slices"] += 1
        self.run_slice(command)

    def on_cmd_vel(self, msg: Twist | TwistStamped) -> None:
        twist = msg.twist if isinstance(msg, TwistStamped) else msg
        try:  # linear z and angular x, y are unused (the body walks on the ground)
            self.robot.set_velocity(twist.linear.x, twist.linear.y, twist.angular.z)
        except ValueError as exc:
            self.refuse("bad_cmd_vel", f"cmd_vel refused, last heading kept: {exc}")

    # -- work -------------------------------------------------------------------------------

    def run_slice(self, command: StepCommand | None) -> None:
        """Execute (or hold) the current slice; publish its experience, then the next state and
        the slice's outcome. The experience first: in the learning graph the learner's rules
        learned from it are what the gait's answer to the next state waits for, and in the
        hand-coded graph only a recorder takes it."""
        before = self.states_msg
        executed = before.slice
        if command is None:
            state, _, _, _, info = self.robot.hold("no step command in time")
        else:
            state, _, _, _, info = self.robot.step(command.up)
            if info["rejected"]:
                self.report(f"slice {executed}: {info['rejected']}; robot holds")
        stamp = self.get_clock().now().to_msg()
        self.states_msg = conversions.leg_states_to_msg(state, stamp, self.config.base_frame)
        reward = conversions.reward_to_msg(executed, info, stamp)
        self.pub_experience.publish(
            Experience(header=reward.header, slice=executed, state=before, reward=reward,
                       next_state=self.states_msg)
        )  # fmt: skip
        self.publish_slice(state, stamp, info["twist"])
        self.pub_reward.publish(reward)

    def publish_slice(self, state, stamp, twist: tuple[float, float, float]) -> None:
        """Publish the leg states that open the next slice (``states_msg``: the node's current
        slice), then odometry and tf (the pose after the last slice, whose motion was ``twist``)
        and markers. Odometry, tf and markers are built only when someone subscribes to them (a
        lockstep run needs none of them, and building them takes time every slice)."""
        c = self.config
        self.pub_states.publish(self.states_msg)
        if self.pub_odom.get_subscription_count() or self.pub_tf.get_subscription_count():
            odom, tf = conversions.odometry(
                self.robot.position, self.robot.yaw, twist, c.slice_period, stamp,
                c.odom_frame, c.base_frame,
            )  # fmt: skip
            self.pub_odom.publish(odom)
            self.pub_tf.publish(TFMessage(transforms=[tf]))
        if self.pub_markers.get_subscription_count():
            self.pub_markers.publish(conversions.markers(state, self.outlines, stamp, c.base_frame))
        self.publish_joints(stamp)

    def publish_joints(self, stamp=None) -> None:
        """The robot's joints on joint_states, when someone subscribes and the robot tells them
        (a robot with a control loop calls this at every control step)."""
        if self.joints is not None and self.pub_joints.get_subscription_count():
            joints = self.joints()
            if joints is not None:
                stamp = stamp or self.get_clock().now().to_msg()
                self.pub_joints.publish(conversions.joint_state_msg(joints, stamp))

    def refuse(self, counter: str, message: str) -> None:
        """Count a refused input of the node's own (the core counts rejected commands)."""
        self.refused[counter] += 1
        self.report(message)

    def report(self, message: str) -> None:
        """Warn (throttled: this runs in the control loop) and publish the counters now."""
        self.get_logger().warn(message, throttle_duration_sec=1.0)
        self.publish_diagnostics()

    def every_second(self) -> None:
        """1 Hz: in lockstep, the leg states again when no command came for their slice for a
        second (a state or a command lost on the way, e.g. pushed out by a flood from another
        publisher, would otherwise stop the robot for good); publishers whose messages cannot
        arrive; the diagnostics."""
        current = self.states_msg.slice
        if self.config.mode == "lockstep" and current == self.slice_a_second_ago:
            self.pub_states.publish(self.states_msg)
        self.slice_a_second_ago = current
        self.inputs.check_publishers()
        self.publish_diagnostics()

    def publish_diagnostics(self) -> None:
        """The interlock counters (and a physical robot's own figures), WARN once any input was
        refused or dropped, or the robot fell."""
        counters = self.robot.counters | self.refused | self.inputs.counts
        refused = sum(counters[k] for k in ("rejected_unstable", "wrong_slice", "bad_cmd_vel"))
        refused += sum(self.inputs.counts.values())
        counters["slice"] = self.states_msg.slice
        problems = [f"{refused} inputs refused"] if refused else []
        if counters.get("falls"):
            problems.append(f"{counters['falls']} falls")
        self.pub_diag.publish(diagnostics(self, self.diagnostic_name, counters, problems))


class SimNode(RobotNode):
    """Simulated hexapod. See docs/nodes.md, and docs/reference.md for topics and parameters."""

    def __init__(self, **kwargs) -> None:
        super().__init__("freegait_sim", **kwargs)
        config = declare_parameters(self, SimNodeConfig)
        hexapod = Hexapod(declare_parameters(self, HexapodParams))
        hexapod.reset(seed=config.seed)
        terrain = self.create_publisher(OccupancyGrid, TERRAIN, LATCHED_QOS, event_callbacks=QUIET)
        stamp = self.get_clock().now().to_msg()
        terrain.publish(conversions.terrain_to_msg(hexapod.terrain, stamp, config.odom_frame))
        description, legs = read_description(config.robot_description)

        def joints() -> JointStates | None:
            state = hexapod.observe()
            return legs.kinematic(state.feet, state.lifted)

        self.start(hexapod, config, description, joints)
        self.get_logger().info(
            f"up: {config.mode} mode, terrain {hexapod.params.terrain}, seed {config.seed}"
        )


def read_description(path: str) -> tuple[str, Legs]:
    """The URDF text of a robot node's ``robot_description`` parameter (empty: the freegait
    hexapod's) and its legs; ValueError when it cannot be read or used."""
    file = Path(path) if path else urdf_path()
    try:
        text = file.read_text()
        return text, Legs(text)
    except (OSError, DescriptionError) as exc:
        raise ValueError(f"robot_description {file}: {exc}") from exc


DIAGNOSTIC_NAME = "freegait_sim" + ROBOT_STATUS
"""The sim node's diagnostics status name."""


def main(args: list[str] | None = None) -> int:
    return run_node(SimNode, "freegait_sim", args, (TerrainError, ValueError, ParameterException))


if __name__ == "__main__":
    sys.exit(main())
