"""The robot's description: its URDF read as what freegait needs of it, the joint names, each
leg's chain, and the legs' forward and inverse kinematics (robot knowledge: numpy and
``urdf_parser_py``, the ROS URDF parser, no rclpy).

The description is a URDF (the freegait hexapod's: ``urdf/hexapod.urdf`` of this package, on
``robot_description``) in which each leg i = 1..6 is a chain of three revolute joints,
``leg<i>_coxa`` on the body, ``leg<i>_femur`` and ``leg<i>_tibia``, then a fixed joint to the link
``leg<i>_foot``, whose origin is the point the kinematics place (the centre of the foot sphere).
The body is the coxas' common parent (``base_link`` in freegait's), wherever it hangs in the tree
(many robots root theirs at ``base_footprint``, ``world`` or a dummy link); coxas mounted on links
of their own, fixed to a common one, hang from that one, the fixed joints composed. What a chain
may be (any hexapod of the coxa-femur-tibia kind): the coxa's mount, in the body, turned about z
only and its axis along z, either sign; the femur and the tibia joints
offset from the joint before them within the leg's vertical plane (no sideways offset), not
turned, their axes along y, either sign. ``Legs`` refuses any other with the reason.

Arrays: feet are foot centres in the body frame (REP 103) [m], shape (..., 6, 3), index = leg -
1; joint angles are (coxa, femur, tibia) per leg [rad], shape (..., 6, 3), or flat, shape (...,
18), in the order of ``JOINT_NAMES``.
"""

from __future__ import annotations

import io
from contextlib import redirect_stderr
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np
from urdf_parser_py.urdf import URDF, Sphere

from freegait_msgs.robot import LEGS

PARTS = ("coxa", "femur", "tibia")
JOINT_NAMES = tuple(f"leg{leg}_{part}" for leg in LEGS for part in PARTS)
"""The 18 joints of the convention, in the order of every joint array (leg 1's coxa, femur,
tibia, then leg 2's, ...)."""
STAND_HEIGHT = 0.06
"""Height of the body centre above the floor when the robot stands [m] (the MuJoCo body's start
pose; a kinematic robot's feet are on the floor this far below the body)."""
STEP_HEIGHT = 0.015
"""Height a lifted foot is carried at above the floor [m]."""


def urdf_path() -> Path:
    """The freegait hexapod's URDF, as installed (``share/freegait_msgs/urdf/hexapod.urdf``)."""
    from ament_index_python.packages import get_package_share_directory

    return Path(get_package_share_directory("freegait_msgs")) / "urdf" / "hexapod.urdf"


@dataclass(frozen=True)
class JointStates:
    """A robot's joints at one moment, in the order of ``JOINT_NAMES`` (what ros2_control's
    state interfaces give, and sensor_msgs/JointState carries).

    Attributes:
        time: when they were measured, on the robot's clock [s].
        position: shape (18,) [rad].
        velocity: shape (18,) [rad/s], or None where not known (a kinematic robot).
        effort: shape (18,) [N m], or None where not known.
    """

    time: float
    position: np.ndarray
    velocity: np.ndarray | None = None
    effort: np.ndarray | None = None


class DescriptionError(ValueError):
    """A robot description freegait cannot use, with the reason."""


@dataclass(frozen=True)
class Joint:
    """One revolute joint of a leg: where it sits on the link before it, its axis' sign (+1 or
    -1, along the axis the chain requires), its limits."""

    name: str
    xyz: np.ndarray
    yaw: float
    sign: float
    lower: float
    upper: float
    effort: float
    velocity: float


def _parse(text: str) -> URDF:
    """The URDF of ``text``; the parser's complaints about elements it does not know are not
    ours to print."""
    try:
        with redirect_stderr(io.StringIO()):
            return URDF.from_xml_string(text)
    except Exception as exc:  # the parser raises whatever its XML layer raises
        raise DescriptionError(f"not a URDF: {exc}") from exc


class Legs:
    """The legs of a robot description (a URDF's text), their kinematics.

    Attributes:
        base: the body's link, the coxas' common parent through fixed joints (``base_link``).
        joints: shape (6, 3), each leg's coxa, femur and tibia joint.
        hips: shape (6, 3), each coxa joint in the body frame [m].
        mount_yaw: shape (6,), the direction each leg's coxa frame points in [rad].
        lower, upper: shape (6, 3), the joints' limits [rad].
        foot_radius: the radius of the foot spheres [m] (their collision geometry).
    """

    def __init__(self, text: str) -> None:
        robot = _parse(text)
        joints = {j.name: j for j in robot.joints}
        links = {link.name: link for link in robot.links}
        missing = [f"leg{leg}_foot" for leg in LEGS if f"leg{leg}_foot" not in links]
        if missing:
            raise DescriptionError(f"no links {missing} (docs/hardware.md: the joint names)")
        chains = [[self._joint(joints, f"leg{leg}_{part}", part) for part in PARTS]
                  for leg in LEGS]  # fmt: skip
        for leg in LEGS:
            for part, before in zip(PARTS[1:], PARTS[:2], strict=True):
                have, want = joints[f"leg{leg}_{part}"].parent, joints[f"leg{leg}_{before}"].child
                if have != want:
                    raise DescriptionError(
                        f"joint leg{leg}_{part}: its parent is {have}, not {want}"
                    )
        self.base, chains = _mounted(robot, chains)
        feet = [self._foot(joints, leg) for leg in LEGS]
        self.joints = chains
        self.hips = np.array([chain[0].xyz for chain in chains])
        self.mount_yaw = np.array([chain[0].yaw for chain in chains])
        # each leg's offsets: the femur joint on the coxa, the tibia joint on the femur, the foot
        # on the tibia, in the leg's plane (x along the leg, z up)
        offsets = np.array([[c[1].xyz, c[2].xyz, f.xyz] for c, f in zip(chains, feet, strict=True)])
        self._first = offsets[:, 0]
        self._signs = np.array([[j.sign for j in chain] for chain in chains])
        self.lower = np.array([[j.lower for j in chain] for chain in chains])
        self.upper = np.array([[j.upper for j in chain] for chain in chains])
        radii = {_sphere(links[f"leg{leg}_foot"]) for leg in LEGS}
        if len(radii) != 1 or None in radii:
            raise DescriptionError(
                f"the feet need one collision sphere each, of one radius: {radii}"
            )
        self.foot_radius = radii.pop()
        # the femur and the tibia as planar links: lengths, and directions as down-angles (the
        # angle below the leg's x axis, which a positive pitch about y adds to)
        links2 = offsets[:, 1:]
        self._lengths = np.hypot(links2[..., 0], links2[..., 2])
        self._angles = np.arctan2(-links2[..., 2], links2[..., 0])

    @staticmethod
    def _joint(joints: dict, name: str, part: str) -> Joint:
        joint = joints.get(name)
        if joint is None:
            raise DescriptionError(f"no joint {name} (docs/hardware.md: the joint names)")
        if joint.type != "revolute" or joint.limit is None:
            raise DescriptionError(f"joint {name}: must be revolute, with limits")
        xyz, rpy = _origin(joint)
        axis = np.array(joint.axis if joint.axis is not None else (1.0, 0.0, 0.0), dtype=float)
        along = 2 if part == "coxa" else 1  # z for the coxa, y for the femur and the tibia
        if abs(abs(axis[along]) - 1.0) > 1e-9 or np.abs(np.delete(axis, along)).max() > 1e-9:
            raise DescriptionError(f"joint {name}: axis {axis.tolist()}, not along {'xyz'[along]}")
        if part != "coxa" and (np.abs(rpy).max() > 1e-12 or abs(xyz[1]) > 1e-12):
            raise DescriptionError(
                f"joint {name}: offset within the leg's plane, not turned (xyz {xyz}, rpy {rpy})"
            )
        limit = joint.limit
        return Joint(name, xyz, float(rpy[2]), float(np.sign(axis[along])), float(limit.lower),
                     float(limit.upper), float(limit.effort), float(limit.velocity))  # fmt: skip

    @staticmethod
    def _foot(joints: dict, leg: int) -> Joint:
        foot = next((j for j in joints.values() if j.child == f"leg{leg}_foot"), None)
        tibia = joints[f"leg{leg}_tibia"].child
        if foot is None or foot.type != "fixed" or foot.parent != tibia:
            raise DescriptionError(f"leg {leg}: no fixed joint from {tibia} to leg{leg}_foot")
        xyz, _ = _origin(foot)
        if abs(xyz[1]) > 1e-12:
            raise DescriptionError(f"leg {leg}: the foot offset sideways from the tibia ({xyz})")
        return Joint(foot.child, xyz, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0)

    def forward(self, angles: np.ndarray) -> np.ndarray:
        """shape (..., 6, 3): the feet that the joint ``angles`` (shape (..., 6, 3) or (..., 18))
        put them at."""
        q = np.asarray(angles, dtype=np.float64)
        q = (q.reshape(*q.shape[:-1], 6, 3) if q.shape[-1] == 18 else q) * self._signs
        coxa, femur, tibia = q[..., 0], q[..., 1], q[..., 2]
        (a, b), (phi_a, phi_b) = self._lengths.T, self._angles.T
        down = a * np.sin(femur + phi_a) + b * np.sin(femur + tibia + phi_b)
        x = self._first[:, 0] + a * np.cos(femur + phi_a) + b * np.cos(femur + tibia + phi_b)
        yaw = self.mount_yaw + coxa
        z = np.broadcast_to(self.hips[:, 2] + self._first[:, 2], yaw.shape) - down
        return np.stack([self.hips[:, 0] + x * np.cos(yaw), self.hips[:, 1] + x * np.sin(yaw), z],
                        axis=-1)  # fmt: skip

    def rolling(self, before: np.ndarray, after: np.ndarray) -> np.ndarray:
        """shape (..., 6, 2): how far each foot sphere's centre rolls over the floor, in the plane
        (body frame) [m], as its leg goes from the joint angles ``before`` to ``after`` (shapes
        (..., 6, 3) or (..., 18)) with the foot on the ground and not slipping: the sphere turns
        with the tibia, and a turn of its down-angle by d alpha about the leg's horizontal
        cross axis carries its centre r d alpha outward along the leg (turning about the vertical
        rolls nothing)."""
        q0, q1 = (np.asarray(q, dtype=np.float64) for q in (before, after))
        q0, q1 = ((q.reshape(*q.shape[:-1], 6, 3) if q.shape[-1] == 18 else q) * self._signs
                  for q in (q0, q1))  # fmt: skip
        turned = (q1[..., 1] + q1[..., 2]) - (q0[..., 1] + q0[..., 2])
        yaw = self.mount_yaw + 0.5 * (q0[..., 0] + q1[..., 0])
        return self.foot_radius * turned[..., None] * np.stack([np.cos(yaw), np.sin(yaw)], -1)

    def jacobian(self, angles: np.ndarray) -> np.ndarray:
        """shape (6, 3, 3): each foot's motion per joint motion at ``angles`` (shape (6, 3) or
        (18,)), d foot[i] / d angle[j] (numerically)."""
        q = np.asarray(angles, dtype=np.float64).reshape(6, 3)
        h = 1e-7
        steps = q[None] + h * np.eye(3)[:, None, :]  # (3, 6, 3): each joint moved in turn
        return np.stack([(self.forward(s) - self.forward(q)) / h for s in steps], axis=-1)

    def foot_forces(self, angles: np.ndarray, effort: np.ndarray) -> np.ndarray:
        """shape (6, 3): the force the ground puts on each foot [N] (body frame) that the
        joints' measured ``effort`` (shape (6, 3) or (18,), [N m]) holds at rest at ``angles``:
        effort = -J^T force, the leg's own weight and motion neglected."""
        jt = np.transpose(self.jacobian(angles), (0, 2, 1))
        tau = np.asarray(effort, dtype=np.float64).reshape(6, 3, 1)
        return -np.linalg.solve(jt, tau)[..., 0]

    def inverse(self, feet: np.ndarray) -> np.ndarray:
        """shape (..., 6, 3): the joint angles that put each foot at ``feet`` (shape (..., 6, 3);
        the leading axes are poses, e.g. a motion's control steps, solved in one call), the knee
        above the line from the femur joint to the foot. ValueError for a foot out of reach or
        beyond a joint's limits in any of the poses."""
        rel = np.asarray(feet, dtype=np.float64) - self.hips
        x, y, z = rel[..., 0], rel[..., 1], rel[..., 2]
        coxa = np.arctan2(y, x) - self.mount_yaw
        coxa = (coxa + np.pi) % (2.0 * np.pi) - np.pi
        reach = np.hypot(x, y) - self._first[:, 0]  # along the leg, from the femur joint
        down = -(z - self._first[:, 2])
        (a, b), (phi_a, phi_b) = self._lengths.T, self._angles.T
        # in down-angles the foot is the femur joint + a at (femur + phi_a) + b at (femur + tibia
        # + phi_b): its distance fixes the knee's bend = tibia + phi_b - phi_a, the knee above
        # the line to the foot (a positive bend), and its direction then the femur
        cos_knee = (reach**2 + down**2 - a * a - b * b) / (2.0 * a * b)
        if np.any(np.abs(cos_knee) > 1.0):
            raise ValueError(f"feet out of reach: legs {_legs(np.abs(cos_knee) > 1.0)}")
        bend = np.arccos(cos_knee)
        femur = np.arctan2(down, reach) - (
            phi_a + np.arctan2(b * np.sin(bend), a + b * np.cos(bend))
        )
        tibia = bend - phi_b + phi_a
        angles = np.stack([coxa, femur, tibia], axis=-1) * self._signs
        outside = (angles < self.lower) | (angles > self.upper)
        if outside.any():
            raise ValueError(f"joint range exceeded: legs {_legs(outside.any(axis=-1))}")
        return angles

    def kinematic(self, feet: np.ndarray, lifted: np.ndarray) -> JointStates | None:
        """The joints of a kinematic robot (no clock, no velocities or efforts: time 0) whose
        feet are ``feet`` (shape (6, 2)), the ``lifted`` ones in the air (``stance``); None where
        a foot is beyond the description's reach (a sim of another geometry)."""
        try:
            angles = self.inverse(self.stance(feet, lifted))
        except ValueError:
            return None
        return JointStates(time=0.0, position=angles.ravel())

    def stance(self, feet: np.ndarray, lifted: np.ndarray) -> np.ndarray:
        """shape (6, 3): a kinematic robot's feet (``feet``, shape (6, 2), in the body frame) in
        3-D: on the floor ``STAND_HEIGHT`` below the body, the ``lifted`` ones (shape (6,),
        bool) ``STEP_HEIGHT`` above it."""
        floor = -STAND_HEIGHT + self.foot_radius
        z = np.where(np.asarray(lifted, dtype=bool), floor + STEP_HEIGHT, floor)
        return np.column_stack([np.asarray(feet, dtype=np.float64), z])


def _transform(joint) -> np.ndarray:
    """shape (4, 4): the homogeneous transform of a joint's origin (its child's frame in its
    parent's), URDF's fixed-axis roll, pitch, yaw."""
    xyz, (roll, pitch, yaw) = _origin(joint)
    cr, sr, cp, sp, cy, sy = (f(a) for a in (roll, pitch, yaw) for f in (np.cos, np.sin))
    out = np.eye(4)
    out[:3, :3] = [[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
                   [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
                   [-sp, cp * sr, cp * cr]]  # fmt: skip
    out[:3, 3] = xyz
    return out


def _mounted(robot: URDF, chains: list[list[Joint]]) -> tuple[str, list[list[Joint]]]:
    """The body (the coxas' common parent, through fixed joints) and the chains with each coxa's
    mount in it: the fixed joints between the body and the coxa's parent composed with the
    coxa's origin, which must be turned about z only."""
    by_child = {j.child: j for j in robot.joints}
    ups = []  # per leg: (link, transform from it to the coxa joint), the coxa's parent upwards
    for chain in chains:
        coxa = robot.joint_map[chain[0].name]
        link, t, up = coxa.parent, _transform(coxa), []
        while True:
            up.append((link, t))
            joint = by_child.get(link)
            if joint is None or joint.type != "fixed":
                break
            link, t = joint.parent, _transform(joint) @ t
        ups.append(up)
    common = [link for link, _ in ups[0] if all(link in dict(up) for up in ups[1:])]
    if not common:
        parents = sorted({up[0][0] for up in ups})
        raise DescriptionError(
            f"the coxas hang from {parents}, which no fixed joints join: the legs need one body"
        )
    body, out = common[0], []
    for chain, up in zip(chains, ups, strict=True):
        mount = dict(up)[body]
        if np.abs(mount[2, :3] - [0.0, 0.0, 1.0]).max() > 1e-9:
            raise DescriptionError(
                f"joint {chain[0].name}: a mount turned about z only in {body} (rotation "
                f"{np.round(mount[:3, :3], 6).tolist()})"
            )
        yaw = float(np.arctan2(mount[1, 0], mount[0, 0]))
        out.append([replace(chain[0], xyz=mount[:3, 3].copy(), yaw=yaw), *chain[1:]])
    return body, out


def _sphere(link) -> float | None:
    """The radius of a link's first collision sphere (None: it has none)."""
    spheres = [c.geometry.radius for c in link.collisions if isinstance(c.geometry, Sphere)]
    return float(spheres[0]) if spheres else None


def _origin(joint) -> tuple[np.ndarray, np.ndarray]:
    origin = joint.origin
    xyz = np.array(origin.xyz if origin is not None else (0.0, 0.0, 0.0), dtype=float)
    rpy = np.array(origin.rpy if origin is not None else (0.0, 0.0, 0.0), dtype=float)
    return xyz, rpy


def _legs(bad: np.ndarray) -> list[int]:
    """The legs (1 to 6) of ``bad``, shape (..., 6), true in any pose."""
    return [int(leg) + 1 for leg in np.flatnonzero(bad.reshape(-1, 6).any(axis=0))]
