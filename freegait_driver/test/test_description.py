"""The robot described once: the URDF (freegait_msgs' urdf/hexapod.urdf, parsed by urdf_parser_py)
and the MuJoCo body generated from it agree, its legs' kinematics give the body's feet, and a
description freegait cannot use is refused with the reason."""

import math
import re

import mujoco
import numpy as np
import pytest
from urdf_parser_py.urdf import URDF

from freegait_driver.mjcf import generate
from freegait_driver.mjcf import main as mjcf_main
from freegait_driver.mujoco_body import MODEL, Body
from freegait_msgs.description import JOINT_NAMES, DescriptionError, Legs, urdf_path
from freegait_sim.hexapod import HexapodParams
from freegait_sim.node import RobotConfig

TEXT = urdf_path().read_text()
LEGS = Legs(TEXT)


def test_the_installed_mujoco_model_is_what_mjcf_generates_from_the_urdf(tmp_path, capsys):
    assert generate(TEXT) == MODEL.read_text()
    out = tmp_path / "hexapod.xml"
    assert mjcf_main(["--out", str(out)]) == 0 and out.read_text() == MODEL.read_text()
    assert mjcf_main(["--urdf", str(tmp_path / "none.urdf")]) == 1
    assert "none.urdf" in capsys.readouterr().err


def inertia_about_com(mass, com, tensor, at) -> np.ndarray:
    """shape (3, 3): an inertia ``tensor`` about ``com``, moved to the point ``at``."""
    d = np.asarray(com) - np.asarray(at)
    return tensor + mass * (d @ d * np.eye(3) - np.outer(d, d))


def disagreements(text: str, model: mujoco.MjModel) -> list[str]:
    """Where the URDF ``text`` and the MuJoCo ``model`` disagree: each leg's mount, link lengths,
    joint axes, limits, damping and torque limit, and each link's mass, centre of mass and
    inertia (the tibia with its foot, which the fixed joint joins to it)."""
    robot = URDF.from_xml_string(text)
    joints, links = {j.name: j for j in robot.joints}, {k.name: k for k in robot.links}
    found = []

    def check(what, ours, theirs, tol=1e-9):
        if not np.allclose(ours, theirs, rtol=0.0, atol=tol):
            found.append(f"{what}: URDF {np.round(ours, 12)}, MJCF {np.round(theirs, 12)}")

    for name in JOINT_NAMES:
        joint, j = joints[name], mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, name)
        body = model.jnt_bodyid[j]
        check(f"{name} origin", joint.origin.xyz, model.body_pos[body])
        quat = np.zeros(4)
        mujoco.mju_euler2Quat(quat, np.array(joint.origin.rpy), "XYZ")
        check(f"{name} rotation", abs(quat @ model.body_quat[body]), 1.0, 1e-12)
        check(f"{name} axis", joint.axis, model.jnt_axis[j])
        check(f"{name} limits", [joint.limit.lower, joint.limit.upper], model.jnt_range[j], 1e-6)
        check(f"{name} damping", joint.dynamics.damping, model.dof_damping[model.jnt_dofadr[j]])
        a = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_ACTUATOR, name)
        check(f"{name} effort", [-joint.limit.effort, joint.limit.effort],
              model.actuator_forcerange[a])  # fmt: skip
        parts = [links[joint.child]]
        if name.endswith("tibia"):
            foot = next(j for j in robot.joints if j.parent == joint.child and j.type == "fixed")
            parts.append((links[foot.child], np.array(foot.origin.xyz)))
        mass = sum((p[0] if isinstance(p, tuple) else p).inertial.mass for p in parts)
        com = sum(_com(p) * (p[0] if isinstance(p, tuple) else p).inertial.mass for p in parts)
        com = com / mass
        tensor = sum(inertia_about_com(*_inertial(p), at=com) for p in parts)
        check(f"{joint.child} mass", mass, model.body_mass[body])
        check(f"{joint.child} centre of mass", com, model.body_ipos[body])
        r = np.zeros(9)
        mujoco.mju_quat2Mat(r, model.body_iquat[body])
        r = r.reshape(3, 3)
        check(f"{joint.child} inertia", tensor, r @ np.diag(model.body_inertia[body]) @ r.T, 1e-12)
    base = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, "base_link")
    check("base_link mass", links["base_link"].inertial.mass, model.body_mass[base])
    return found


def _com(part) -> np.ndarray:
    link, at = part if isinstance(part, tuple) else (part, np.zeros(3))
    origin = link.inertial.origin
    return at + (np.array(origin.xyz) if origin is not None else np.zeros(3))


def _inertial(part) -> tuple[float, np.ndarray, np.ndarray]:
    link = part[0] if isinstance(part, tuple) else part
    i = link.inertial.inertia
    tensor = np.array([[i.ixx, i.ixy, i.ixz], [i.ixy, i.iyy, i.iyz], [i.ixz, i.iyz, i.izz]])
    return link.inertial.mass, _com(part), tensor


def test_the_urdf_and_the_mujoco_model_agree_and_a_change_to_either_shows():
    model = Body().model
    assert disagreements(TEXT, model) == []
    assert model.body_mass.sum() == pytest.approx(1.82)
    # the same figures made to disagree, one at a time: each is found
    for old, new, where in [
        ('effort="1.5"', 'effort="2.5"', "leg1_coxa effort"),
        ('<origin xyz="0.045 0 0"', '<origin xyz="0.046 0 0"', "leg1_tibia origin"),
        ('<axis xyz="0 1 0"/>', '<axis xyz="0 -1 0"/>', "leg1_femur axis"),
        ('upper="2.792526803190927"', 'upper="2.7"', "leg1_tibia limits"),
        ('<mass value="0.005"/>', '<mass value="0.006"/>', "leg1_tibia_link mass"),
        ('<dynamics damping="0.242718"/>', '<dynamics damping="0.5"/>', "leg1_coxa damping"),
    ]:
        found = disagreements(TEXT.replace(old, new, 1), model)
        assert found and found[0].startswith(where), (old, found)


def test_the_urdfs_forward_kinematics_gives_the_bodys_feet():
    body = Body()
    m, d = body.model, body.data
    rng = np.random.default_rng(0)
    for angles in rng.uniform(LEGS.lower, LEGS.upper, size=(100, 6, 3)):
        mujoco.mj_resetData(m, d)
        d.qpos[3:7] = (math.cos(0.3), 0.0, math.sin(0.3), 0.0)  # the body itself turned
        d.qpos[body.qpos] = angles.ravel()
        mujoco.mj_kinematics(m, d)
        assert np.abs(body.feet() - LEGS.forward(angles)).max() < 1e-6
        assert np.abs(body.feet() - LEGS.forward(angles.ravel())).max() < 1e-6  # flat: the same


def test_the_inverse_kinematics_undoes_the_forward_one_with_the_knee_up():
    rng = np.random.default_rng(1)
    # the knee bent (above the line from the femur joint to the foot), the foot out beyond the
    # femur joint (nearer the coxa's axis its direction would be another)
    angles = rng.uniform(LEGS.lower, LEGS.upper, size=(400, 6, 3))
    angles[..., 2] = rng.uniform(0.2, 2.5, size=(400, 6))
    yaw = LEGS.mount_yaw + angles[..., 0]
    rel = (LEGS.forward(angles) - LEGS.hips)[..., :2]
    out = rel[..., 0] * np.cos(yaw) + rel[..., 1] * np.sin(yaw) > 0.02  # along the leg, outward
    angles = angles[out.all(axis=1)]
    assert len(angles) > 50
    assert np.abs(LEGS.inverse(LEGS.forward(angles)) - angles).max() < 1e-9


def test_each_leg_is_mounted_on_the_line_to_its_nominal_foot():
    # the hip lies between the body centre and the sim's nominal point, the leg points at it
    nominal = HexapodParams().nominal_points()
    u = nominal / np.linalg.norm(nominal, axis=1, keepdims=True)
    assert np.allclose(np.column_stack([np.cos(LEGS.mount_yaw), np.sin(LEGS.mount_yaw)]), u)
    along = np.einsum("ij,ij->i", nominal - LEGS.hips[:, :2], u)
    assert np.allclose(LEGS.hips[:, :2] + along[:, None] * u, nominal, atol=1e-6)
    assert np.allclose(along, 0.045, atol=1e-6)
    assert np.allclose(LEGS.hips[1::2] * [1, -1, 1], LEGS.hips[::2])  # mirror images


def test_the_tf_tree_of_the_urdf_hangs_from_the_drivers_base_link():
    robot = URDF.from_xml_string(TEXT)
    parent = {j.child: j.parent for j in robot.joints}
    assert robot.get_root() == LEGS.base == RobotConfig().base_frame == "base_link"
    for leg in range(1, 7):
        chain, link = [], f"leg{leg}_foot"
        while link in parent:
            chain.append(link)
            link = parent[link]
        assert chain[::-1] == [f"leg{leg}_{p}_link" for p in ("coxa", "femur", "tibia")] + [
            f"leg{leg}_foot"
        ]
    movable = [j.name for j in robot.joints if j.type != "fixed"]
    assert movable == list(JOINT_NAMES)  # what joint_states names, in its order


@pytest.mark.parametrize(
    ("old", "new", "reason"),
    [
        ('name="leg4_femur"', 'name="leg4_thigh"', "no joint leg4_femur"),
        ('<axis xyz="0 0 1"/>', '<axis xyz="1 0 0"/>', r"leg1_coxa: axis \[1.0, 0.0, 0.0\]"),
        ('<origin xyz="0.045 0 0"', '<origin xyz="0.045 0.01 0"', "leg1_tibia: offset within"),
        ('rpy="0 0 0.6747407981625037"', 'rpy="0.1 0 0.67"', "a mount turned about z only"),
        (
            '<geometry><sphere radius="0.006"/></geometry>\n    </collision>',
            '<geometry><box size="0.01 0.01 0.01"/></geometry>\n    </collision>',
            "one collision sphere each",
        ),
        ("<robot", "<robt", "not a URDF"),
    ],
)
def test_a_description_freegait_cannot_use_is_refused_with_the_reason(old, new, reason):
    assert old in TEXT
    with pytest.raises(DescriptionError, match=reason):
        Legs(TEXT.replace(old, new, 1))


def rooted(root: str) -> str:
    """The URDF with the body hung below a link ``root`` (a fixed joint, 6 cm up and turned)."""
    assert TEXT.count('<link name="base_link">') == 1  # what the replacement hangs it on
    return TEXT.replace(
        '<link name="base_link">',
        f'''<link name="{root}"/>
  <joint name="{root}_joint" type="fixed">
    <parent link="{root}"/>
    <child link="base_link"/>
    <origin xyz="0.3 -0.2 0.06" rpy="0 0 1.1"/>
  </joint>
  <link name="base_link">''',
        1,
    )


def on_mounts(rpy: str = "0 0 0") -> str:
    """The URDF with each coxa on a mount link of its own, fixed to the body where the coxa's
    joint was, the coxa's own origin then at the mount's (turned by ``rpy`` on leg 3)."""
    text = TEXT
    for leg in range(1, 7):
        pattern = (
            rf'(<joint name="leg{leg}_coxa" type="revolute">\s*<parent link=)"base_link"'
            r'(/>\s*<child link="[^"]+"/>\s*)<origin xyz="([^"]+)" rpy="([^"]+)"/>'
        )
        match = re.search(pattern, text)
        turn = rpy if leg == 3 else "0 0 0"
        mount = (
            f'<link name="leg{leg}_mount"/>\n  <joint name="leg{leg}_mount_joint" type="fixed">'
            f'<parent link="base_link"/><child link="leg{leg}_mount"/>'
            f'<origin xyz="{match[3]}" rpy="{match[4]}"/></joint>\n  '
        )
        text = text.replace(
            match[0],
            f'{mount}{match[1]}"leg{leg}_mount"{match[2]}<origin xyz="0 0 0" rpy="{turn}"/>',
        )
    return text


@pytest.mark.parametrize("text", [rooted("base_footprint"), rooted("world"), on_mounts()],
                         ids=["base_footprint", "world", "mounts"])  # fmt: skip
def test_the_body_is_the_coxas_common_parent_wherever_the_urdf_is_rooted(text):
    legs = Legs(text)
    assert legs.base == "base_link"
    assert np.allclose(legs.hips, LEGS.hips, atol=1e-12)
    assert np.allclose(legs.mount_yaw, LEGS.mount_yaw, atol=1e-12)
    angles = np.random.default_rng(0).uniform(LEGS.lower, LEGS.upper)
    assert np.allclose(legs.forward(angles), LEGS.forward(angles), atol=1e-12)


def test_coxas_on_links_no_fixed_joint_joins_or_turned_off_the_vertical_are_refused():
    apart = TEXT.replace(
        '<parent link="base_link"/>\n    <child link="leg6_coxa_link"/>',
        '<parent link="leg5_tibia_link"/>\n    <child link="leg6_coxa_link"/>',
    )
    with pytest.raises(DescriptionError, match="which no fixed joints join"):
        Legs(apart)
    with pytest.raises(DescriptionError, match="leg3_coxa: a mount turned about z only in base"):
        Legs(on_mounts(rpy="0 0.2 0"))
