"""The hardware interface: what an integrator implements for their hexapod (pure Python + numpy).

The driver node (``freegait_driver.node``) keeps the whole topic contract on top of it: slices,
leg states and rear margins, the stability interlock, rewards, odometry and tf, lockstep and
realtime, cmd_vel, diagnostics. An implementation only moves the legs and measures. One slice,
as the driver runs it (docs/hardware.md, "Writing the hardware implementation", gives units and
timing):

1. ``read()`` at the start of the slice (the leg states the gait answers were read so);
2. ``land(legs)``: the lifted legs the command puts down touch down now, each at the point its
   transfer carried it to, or at the nearest foothold its controller finds; a leg that finds none
   stays up;
3. ``read()`` again: which legs did land;
4. ``lift(legs)``: the grounded legs the command puts up start their step, each transferred to
   its landing point (its workspace's boundary along its support direction, times the landing
   fraction) within the slice, while the legs on the ground propel the body;
5. ``advance()`` at the end of the slice: the body's measured motion in it.

The driver asks ``land`` and ``lift`` only for what the stability rule allows given the latest
reading: no implementation can make the robot unstable by answering a command.

A robot run by its joints (the MuJoCo body, a ros2_control robot) implements the smaller
``freegait_driver.joint_hardware.Joints`` instead, and ``JointHardware`` is this interface on top
of it (the legs' kinematics from the robot's URDF, the foot trajectories, landing until load,
contact sensing).
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from freegait_msgs.description import JointStates
from freegait_msgs.workspace import Workspaces


class HardwareError(RuntimeError):
    """The robot cannot go on (its joint states stopped coming, its controller does not answer,
    its reading breaks the stability rule): the driver stops it and says why."""


@dataclass(frozen=True)
class Reading:
    """The feet, measured.

    Attributes:
        feet: shape (6, 2), foot positions in the body frame (``base_link``: x forward, y left,
            REP 103), index = leg - 1 [m]. A lifted foot: where its transfer put it.
        contact: shape (6,), bool, the foot is on the ground (carries load).
        twist: the twist the robot walks with, (vx [m/s], vy [m/s], wz [rad/s]) in the body frame:
            as last set with ``set_twist`` (a simulated scenario may change it on its own); only
            its direction and the ratio of its parts matter.
    """

    feet: np.ndarray
    contact: np.ndarray
    twist: tuple[float, float, float]


@dataclass(frozen=True)
class Motion:
    """The body's motion in one slice, measured.

    Attributes:
        advance: its advance along the commanded twist [m] (the reward: the body centre's path
            length, or for a turn in place the farthest foot's travel), >= 0.
        unblocked_advance: what the stepping legs asked for before a leg's kinematic limit cut it
            [m]; equal to ``advance`` when the implementation cannot tell.
        twist: the body's motion in the slice as a constant twist over it, (x [m], y [m],
            yaw [rad]) in the body frame at the slice's start (exponential coordinates: a body
            that turned walks an arc, and the driver integrates that arc into odometry).
    """

    advance: float
    unblocked_advance: float
    twist: tuple[float, float, float]

    @property
    def blocked(self) -> bool:
        """A leg's limit cut the advance."""
        return self.advance < self.unblocked_advance - 1e-12


class Hardware(ABC):
    """One hexapod's legs and sensors. Legs are numbered 1 to 6 as in ``freegait_msgs.robot``.

    Attributes:
        nominal: shape (6, 2), each leg's nominal foot point in the body frame [m].
        workspaces: each foot's workspace around its nominal point (rear margins are measured in
            it).
    """

    nominal: np.ndarray
    workspaces: Workspaces
    on_joints: Callable[[], None] | None = None
    """Told at every control step by a robot with a control loop (the driver then publishes its
    ``joint_states``); set by the driver."""
    robot_publishes = False
    """The robot's side publishes ``robot_description`` and ``joint_states`` itself (a ROS robot:
    ros2_control's robot_state_publisher and joint_state_broadcaster), not the driver."""

    @classmethod
    def connect(cls, params, node, description: str | None) -> Hardware:
        """The implementation as the driver ``node`` builds it, from its ``params`` (its
        ``Params`` dataclass) and the URDF text of the driver's ``robot_description`` parameter
        (None: not set). An implementation that speaks ROS itself uses the node (its context);
        the others are ``cls(params)``."""
        return cls(params)

    def description(self) -> str | None:
        """The URDF of the robot, for the driver to publish on robot_description (None, the
        default: it has none)."""
        return None

    def joint_states(self) -> JointStates | None:
        """The joints now, for the driver to publish on joint_states (None, the default: it has
        none to tell)."""
        return None

    @abstractmethod
    def read(self) -> Reading:
        """The feet now."""

    @abstractmethod
    def land(self, legs: list[int]) -> None:
        """Put these lifted legs down, at the start of the slice (return once they touched down
        or gave up: ``read`` tells which landed)."""

    @abstractmethod
    def lift(self, legs: list[int]) -> None:
        """Start the step of these grounded legs: each lifted and carried to its landing point
        within the slice (return at once; ``advance`` waits for the slice's end)."""

    @abstractmethod
    def advance(self) -> Motion:
        """End the slice: wait until its motion is done and return it."""

    @abstractmethod
    def set_twist(self, vx: float, vy: float, wz: float) -> None:
        """The walking command, from the next slice on (already checked: finite and bounded)."""

    def status(self) -> dict[str, float | int]:
        """Figures of the hardware's own for the driver's diagnostics, by name (none by default;
        the MuJoCo body's: falls, stability margin, tilt, slip). A ``falls`` above 0 makes the
        robot's status WARN."""
        return {}

    def close(self) -> None:  # noqa: B027 (an optional hook)
        """Let go of the robot (the driver is going away; after ``emergency_stop``). Nothing by
        default."""

    @abstractmethod
    def emergency_stop(self) -> None:
        """Stop every motion now and hold the posture (the driver calls it when a reading breaks
        the stability rule, and when it stops)."""
