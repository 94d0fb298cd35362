"""Message <-> core conversions of the sim node. Pure functions, no rclpy."""

from __future__ import annotations

import math

import numpy as np
from builtin_interfaces.msg import Time
from geometry_msgs.msg import Point, TransformStamped, Vector3
from nav_msgs.msg import OccupancyGrid, Odometry
from sensor_msgs.msg import JointState
from std_msgs.msg import ColorRGBA, Header
from visualization_msgs.msg import Marker, MarkerArray

from freegait_msgs.description import JOINT_NAMES, JointStates
from freegait_msgs.msg import LegStates as LegStatesMsg
from freegait_msgs.msg import Reward
from freegait_sim.hexapod import LegStates
from freegait_sim.terrain import Terrain


def leg_states_to_msg(state: LegStates, stamp: Time, frame: str) -> LegStatesMsg:
    """Core ``LegStates`` -> ``freegait_msgs/LegStates`` (feet in ``frame``, the body frame)."""
    return LegStatesMsg(
        header=Header(stamp=stamp, frame_id=frame),
        slice=state.slice,
        heading=state.heading,
        turn=state.turn,
        standing=state.standing,
        lifted=[bool(v) for v in state.lifted],
        foot_x=state.feet[:, 0],
        foot_y=state.feet[:, 1],
        rear_margin=state.rear_margin,
    )


def joint_state_msg(joints: JointStates, stamp: Time) -> JointState:
    """The joints as sensor_msgs/JointState, named as ``JOINT_NAMES`` (velocities and efforts
    empty where not known, as the message allows)."""

    def listed(values):
        return [] if values is None else np.asarray(values, dtype=np.float64).tolist()

    return JointState(header=Header(stamp=stamp), name=list(JOINT_NAMES),
                      position=listed(joints.position), velocity=listed(joints.velocity),
                      effort=listed(joints.effort))  # fmt: skip


def reward_to_msg(slice_: int, info: dict, stamp: Time) -> Reward:
    """The info of ``Hexapod.step`` for slice ``slice_`` -> ``freegait_msgs/Reward``."""
    return Reward(
        header=Header(stamp=stamp),
        slice=slice_,
        advance=info["advance"],
        unblocked_advance=info["unblocked_advance"],
        blocked=info["blocked"],
        held=info["held"],
        executed=[bool(u) for u in info["executed"]],
    )


def odometry(
    position: np.ndarray,
    yaw: float,
    twist: tuple[float, float, float],
    slice_period: float,
    stamp: Time,
    odom_frame: str,
    base_frame: str,
) -> tuple[Odometry, TransformStamped]:
    """Body pose in ``odom_frame`` (REP 105) and the matching transform.

    Args:
        position: shape (2,), body position in ``odom_frame`` [m].
        yaw: body yaw in ``odom_frame`` [rad].
        twist: the last slice's motion in the body frame (x [m], y [m], yaw [rad]), divided by
            ``slice_period`` [s] for the odometry's twist [m/s, rad/s].
    """
    odom = Odometry(header=Header(stamp=stamp, frame_id=odom_frame), child_frame_id=base_frame)
    odom.pose.pose.position.x, odom.pose.pose.position.y = float(position[0]), float(position[1])
    odom.pose.pose.orientation.z = math.sin(yaw / 2.0)
    odom.pose.pose.orientation.w = math.cos(yaw / 2.0)
    odom.twist.twist.linear.x = twist[0] / slice_period
    odom.twist.twist.linear.y = twist[1] / slice_period
    odom.twist.twist.angular.z = twist[2] / slice_period
    tf = TransformStamped(header=odom.header, child_frame_id=base_frame)
    tf.transform.translation.x = odom.pose.pose.position.x
    tf.transform.translation.y = odom.pose.pose.position.y
    tf.transform.rotation = odom.pose.pose.orientation
    return odom, tf


def terrain_to_msg(terrain: Terrain, stamp: Time, frame: str) -> OccupancyGrid:
    """Terrain -> ``nav_msgs/OccupancyGrid``: holes 100 (occupied), ground 0. A flat terrain is an
    empty grid."""
    grid = OccupancyGrid(header=Header(stamp=stamp, frame_id=frame))
    rows, cols = terrain.holes.shape
    grid.info.map_load_time = stamp
    grid.info.resolution = float(terrain.resolution)
    grid.info.width, grid.info.height = cols, rows
    grid.info.origin.position.x, grid.info.origin.position.y = map(float, terrain.origin)
    grid.info.origin.orientation.w = 1.0
    grid.data = np.where(terrain.holes, 100, 0).astype(np.int8).ravel()
    return grid


_DOWN = ColorRGBA(r=0.1, g=0.7, b=0.2, a=1.0)
_UP = ColorRGBA(r=0.9, g=0.2, b=0.1, a=1.0)
_WORKSPACE = ColorRGBA(r=0.5, g=0.5, b=0.9, a=0.8)
_HEADING = ColorRGBA(r=1.0, g=0.8, b=0.0, a=1.0)
_LIFT_HEIGHT = 0.02  # m, how high a lifted foot is drawn


def markers(state: LegStates, outlines: np.ndarray, stamp: Time, frame: str) -> MarkerArray:
    """Feet (green down, red up), each leg's workspace outline and the heading arrow, for RViz
    or Foxglove.

    Args:
        outlines: shape (6, K, 2), each workspace's boundary in ``frame`` [m].
    """
    header = Header(stamp=stamp, frame_id=frame)
    out = []
    for i in range(6):
        outline = Marker(
            header=header, ns="workspaces", id=i, type=Marker.LINE_STRIP, color=_WORKSPACE
        )
        outline.pose.orientation.w = 1.0
        outline.scale.x = 0.002  # line width [m]
        outline.points = [Point(x=float(x), y=float(y)) for x, y in outlines[i]]
        foot = Marker(header=header, ns="feet", id=i, type=Marker.SPHERE)
        foot.color = _UP if state.lifted[i] else _DOWN
        foot.pose.position.x, foot.pose.position.y = map(float, state.feet[i])
        foot.pose.position.z = _LIFT_HEIGHT if state.lifted[i] else 0.0
        foot.pose.orientation.w = 1.0
        foot.scale = Vector3(x=0.01, y=0.01, z=0.01)
        out += [outline, foot]
    arrow = Marker(header=header, ns="heading", id=0, type=Marker.ARROW, color=_HEADING)
    length = 0.0 if state.standing else 0.1
    arrow.points = [
        Point(),
        Point(x=length * math.cos(state.heading), y=length * math.sin(state.heading)),
    ]
    arrow.scale = Vector3(x=0.008, y=0.016, z=0.02)
    out.append(arrow)
    return MarkerArray(markers=out)
