"""The hexapod as a MuJoCo body (``models/hexapod.xml``, generated from the robot's URDF by
``freegait_driver.mjcf``): the model and its state, and what a physical implementation of the
hardware interface measures on it. Pure Python + numpy + ``mujoco`` (the ``mujoco-core`` wheel: no
rendering).

Feet are foot-sphere centres in the body frame (``base_link``, REP 103) [m], shape (6, 3), index
= leg - 1; joint angles are (coxa, femur, tibia) per leg [rad], shape (6, 3), in the order of
``freegait_msgs.description.JOINT_NAMES`` when flat. The legs' kinematics are the description's
(``freegait_msgs.description.Legs``), not the model's.
"""

from __future__ import annotations

import math
from importlib.resources import files
from pathlib import Path

import mujoco
import numpy as np

from freegait_msgs.description import PARTS, STAND_HEIGHT
from freegait_msgs.robot import LEGS
from freegait_msgs.workspace import support_margin
from freegait_sim.terrain import Terrain

MODEL = files("freegait_driver") / "models" / "hexapod.xml"
"""The MJCF file of the body, installed with the package."""
HOLE_DEPTH = 0.03
"""Depth of a hole in the body's floor [m]: twice a stepping foot's height, so that a foot
lowered onto a hole to where the floor would be finds nothing under it."""


def floor_with_holes(spec: mujoco.MjSpec, terrain: Terrain) -> mujoco.MjModel:
    """The model of ``spec`` with its ``floor`` made of the terrain's cells (the kinematic sim's
    map, ``freegait_sim.terrain``) and ground at z = 0 around the map (four boxes), as the
    kinematic sim has outside its map. The floor is a height field with a point at each cell's
    corners, edges' middles and centre: a ground cell is flat at z = 0 over the whole of it (the
    points on its edges are ground), a hole is a pit down to ``HOLE_DEPTH`` at its centre, its
    walls sloping from its edges. So a foot whose centre is over ground stands on flat ground,
    and one over a hole slides into the pit (a foot wider than the hole wedges in it)."""
    res, (rows, cols) = terrain.resolution, terrain.holes.shape
    g = np.pad(~terrain.holes, 1, constant_values=True)  # g[r + 1, c + 1]: cell (r, c) is ground
    ground = np.empty((2 * rows + 1, 2 * cols + 1), dtype=bool)
    ground[1::2, 1::2] = ~terrain.holes  # the cells' centres
    ground[0::2, 1::2] = g[:-1, 1:-1] | g[1:, 1:-1]  # the middles of the edges along x
    ground[1::2, 0::2] = g[1:-1, :-1] | g[1:-1, 1:]  # the middles of the edges along y
    ground[0::2, 0::2] = g[:-1, :-1] | g[1:, :-1] | g[:-1, 1:] | g[1:, 1:]  # the corners
    (ex, ey) = half = np.array([cols, rows]) * res / 2.0
    (cx, cy) = np.array(terrain.origin) + half
    spec.add_hfield(
        name="terrain", nrow=ground.shape[0], ncol=ground.shape[1],
        size=[ex, ey, HOLE_DEPTH, 0.01], userdata=ground.astype(np.float32).ravel(),
    )  # fmt: skip
    floor = spec.geom("floor")
    floor.type, floor.hfieldname = mujoco.mjtGeom.mjGEOM_HFIELD, "terrain"
    floor.pos = [cx, cy, -HOLE_DEPTH]
    far, thick = 100.0, 0.05  # the boxes' reach and half thickness [m]
    for x, y, sx, sy in (
        (cx - ex - far, cy, far, ey + 2 * far), (cx + ex + far, cy, far, ey + 2 * far),
        (cx, cy - ey - far, ex, far), (cx, cy + ey + far, ex, far),
    ):  # fmt: skip
        spec.worldbody.add_geom(
            type=mujoco.mjtGeom.mjGEOM_BOX, size=[sx, sy, thick], pos=[x, y, -thick],
            contype=floor.contype, conaffinity=floor.conaffinity, friction=floor.friction,
        )  # fmt: skip
    return spec.compile()


class Body:
    """The model and its state.

    Attributes:
        links: shape (6, 3), the ids of each leg's coxa, femur and tibia bodies (their origins are
            the joints).
        qpos, dof: shape (18,), each joint's address in ``qpos`` and in ``qvel``.
        foot_radius: radius of the foot spheres [m].
    """

    def __init__(self, path: Path | None = None, terrain: Terrain | None = None) -> None:
        path = path or MODEL
        if terrain is not None and terrain.has_holes:
            self.model = floor_with_holes(mujoco.MjSpec.from_file(str(path)), terrain)
        else:
            self.model = mujoco.MjModel.from_xml_path(str(path))
        self.data = mujoco.MjData(self.model)
        m = self.model

        def ids(kind, names):
            return np.array([mujoco.mj_name2id(m, kind, name) for name in names])

        parts = [f"leg{g}_{part}" for g in LEGS for part in PARTS]
        self.links = ids(mujoco.mjtObj.mjOBJ_BODY, [f"{p}_link" for p in parts]).reshape(6, 3)
        feet = [f"leg{g}_foot" for g in LEGS]
        self.sites = ids(mujoco.mjtObj.mjOBJ_SITE, feet)
        self.feet_geoms = ids(mujoco.mjtObj.mjOBJ_GEOM, feet)
        self.foot_radius = float(m.geom_size[self.feet_geoms[0], 0])
        self.base = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, "base_link")
        self.body_geom = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, "body")
        joints = ids(mujoco.mjtObj.mjOBJ_JOINT, parts)
        self.qpos, self.dof = m.jnt_qposadr[joints], m.jnt_dofadr[joints]
        self._foot_leg = {int(g): leg for leg, g in enumerate(self.feet_geoms)}

    def stand(self, angles: np.ndarray, height: float = STAND_HEIGHT) -> None:
        """Put the body level at ``height`` above the floor, the joints at ``angles`` (shape
        (6, 3)), at rest, with the actuators told to hold them."""
        mujoco.mj_resetData(self.model, self.data)
        self.data.qpos[:3] = (0.0, 0.0, height)
        self.data.qpos[3:7] = (1.0, 0.0, 0.0, 0.0)
        self.data.qpos[self.qpos] = np.ravel(angles)
        self.data.ctrl[:] = np.ravel(angles)
        mujoco.mj_forward(self.model, self.data)

    def feet(self) -> np.ndarray:
        """shape (6, 3): the foot centres in the body frame, from the present pose."""
        d = self.data
        world = d.site_xpos[self.sites] - d.xpos[self.base]
        return world @ d.xmat[self.base].reshape(3, 3)

    def contact_forces(self) -> np.ndarray:
        """shape (6,): the normal force of the floor on each foot [N]."""
        forces = np.zeros(6)
        wrench = np.zeros(6)
        for k, pair in enumerate(self.data.contact.geom.tolist()):  # the two geoms of each
            legs = [self._foot_leg[g] for g in pair if g in self._foot_leg]
            if legs:
                mujoco.mj_contactForce(self.model, self.data, k, wrench)
                for leg in legs:
                    forces[leg] += wrench[0]
        return forces

    def stability_margin(self, contact: np.ndarray) -> float:
        """The static stability margin [m]: how far the ground projection of the centre of mass
        lies inside the support polygon of the feet in ``contact`` (shape (6,), bool), the
        distance to its nearest edge; negative outside it, -inf on fewer than three feet."""
        feet = self.data.site_xpos[self.sites][np.asarray(contact, dtype=bool), :2]
        return support_margin(feet, self.data.subtree_com[self.base][:2])

    def body_on_floor(self) -> bool:
        """The body itself touches the floor (a fall)."""
        return self.body_geom in self.data.contact.geom.ravel().tolist()

    def tilt(self) -> float:
        """The angle between the body's z axis and the vertical [rad]."""
        return math.acos(max(-1.0, min(1.0, float(self.data.xmat[self.base, 8]))))

    def height(self) -> float:
        """Height of the body centre above the floor [m]."""
        return float(self.data.xpos[self.base][2])

    def step(self, seconds: float) -> None:
        """Simulate ``seconds`` with the actuators' present targets."""
        for _ in range(round(seconds / self.model.opt.timestep)):
            mujoco.mj_step(self.model, self.data)
