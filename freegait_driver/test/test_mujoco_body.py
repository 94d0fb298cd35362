"""The MuJoCo body (issue 18, its first part): the description's inverse kinematics puts its
feet exactly, it stands on six legs and on either tripod, and its floor has the kinematic sim's
holes."""

import math

import mujoco
import numpy as np
import pytest

from freegait_driver.mujoco_body import HOLE_DEPTH, Body
from freegait_msgs.description import STAND_HEIGHT, Legs, urdf_path
from freegait_msgs.robot import TRIPODS
from freegait_sim.hexapod import HexapodParams
from freegait_sim.terrain import Terrain

PARAMS = HexapodParams()
NOMINAL = PARAMS.nominal_points()
TRIANGLE_EDGE = 0.1 * 0.08 / math.hypot(0.1, 0.16)
"""Distance from the body centre to the line through feet 2 (0.1, -0.08) and 3 (0, 0.08) [m]."""


LEGS = Legs(urdf_path().read_text())


@pytest.fixture(scope="module")
def body() -> Body:
    return Body()


def on_floor(body: Body, xy: np.ndarray) -> np.ndarray:
    """Feet at ``xy`` (body frame), their spheres resting on the floor under a standing body."""
    return np.column_stack([xy, np.full(len(xy), -STAND_HEIGHT + body.foot_radius)])


def stand(body: Body, feet: np.ndarray) -> None:
    """The body standing with its feet at ``feet`` (the description's inverse kinematics)."""
    body.stand(LEGS.inverse(feet))


def test_inverse_kinematics_reaches_every_point_of_every_workspace_exactly(body):
    rng = np.random.default_rng(0)
    workspaces = PARAMS.workspaces()
    points = [np.zeros((6, 2))] + [workspaces.sample(rng) for _ in range(50)]
    # and the workspaces' boundaries, in 16 directions
    for angle in np.linspace(0.0, 2.0 * math.pi, 16, endpoint=False):
        w = np.tile([math.cos(angle), math.sin(angle)], (6, 1))
        points.append(workspaces.boundary(w))
    for offsets in points:
        feet = on_floor(body, NOMINAL + offsets)
        stand(body, feet)  # the pose of the joint angles the inverse kinematics gave
        assert np.abs(body.feet() - feet).max() < 1e-9


def test_inverse_kinematics_of_many_poses_at_once_is_each_pose_s(body):
    rng = np.random.default_rng(1)
    workspaces = PARAMS.workspaces()
    poses = np.stack([on_floor(body, NOMINAL + workspaces.sample(rng)) for _ in range(20)])
    poses[:, :, 2] += rng.uniform(0.0, 0.015, (20, 6))  # feet lifted by up to a step's height
    at_once = LEGS.inverse(poses.reshape(4, 5, 6, 3))
    assert at_once.shape == (4, 5, 6, 3)
    one_by_one = np.stack([LEGS.inverse(pose) for pose in poses])
    assert np.array_equal(at_once.reshape(20, 6, 3), one_by_one)
    # one pose out of reach refuses them all, naming its leg
    poses[13, 4, :2] = LEGS.hips[4, :2] + [0.0, -0.2]
    with pytest.raises(ValueError, match=r"out of reach: legs \[5\]"):
        LEGS.inverse(poses)


def test_a_foot_out_of_reach_is_refused(body):
    feet = on_floor(body, NOMINAL)
    feet[2, :2] = LEGS.hips[2, :2] + [0.0, 0.2]  # 0.2 m from the middle left hip
    with pytest.raises(ValueError, match=r"out of reach: legs \[3\]"):
        LEGS.inverse(feet)


def test_it_stands_on_six_legs_and_carries_its_weight_on_them(body):
    stand(body, on_floor(body, NOMINAL))
    body.step(1.0)
    weight = body.model.body_mass.sum() * 9.81
    forces = body.contact_forces()
    assert np.all(forces > 0.1 * weight / 6) and forces.sum() == pytest.approx(weight, rel=0.01)
    assert abs(body.height() - STAND_HEIGHT) < 0.002 and body.tilt() < math.radians(0.5)
    assert not body.body_on_floor()
    assert np.abs(body.feet()[:, :2] - NOMINAL).max() < 0.001  # it stands where it was put


@pytest.mark.parametrize("tripod", TRIPODS)
def test_it_stands_on_either_tripod_with_the_other_legs_lifted(body, tripod):
    feet = on_floor(body, NOMINAL)
    lifted = [leg - 1 for leg in range(1, 7) if leg not in tripod]
    stand(body, feet)
    body.step(0.2)
    feet[lifted, 2] += 0.02  # the other three feet 2 cm up
    body.data.ctrl[:] = LEGS.inverse(feet).ravel()
    body.step(1.0)
    forces = body.contact_forces()
    assert np.all(forces[lifted] == 0.0)
    weight = body.model.body_mass.sum() * 9.81
    assert forces.sum() == pytest.approx(weight, rel=0.01)
    assert body.tilt() < math.radians(2.0) and not body.body_on_floor()
    # the centre of mass, over the body centre, is inside the tripod's triangle by the distance
    # from the centre to the line through a front foot and the opposite middle one (less what
    # the stance sagged and tilted)
    assert body.stability_margin(forces > 0) == pytest.approx(TRIANGLE_EDGE, abs=0.002)


def test_the_stability_margin_on_six_legs_and_on_too_few(body):
    stand(body, on_floor(body, NOMINAL))
    six = np.ones(6, dtype=bool)
    assert body.stability_margin(six) == pytest.approx(0.08)  # the sides of the hexagon
    two = np.array([True, True, False, False, False, False])
    assert body.stability_margin(two) == -math.inf
    # on feet 1, 2 and 3 alone the centre is behind the line through feet 2 and 3: outside
    front = np.array([True, True, True, False, False, False])
    assert body.stability_margin(front) == pytest.approx(-TRIANGLE_EDGE)


def floor_height(body: Body, xy) -> float:
    """Height of the floor under the world point ``xy`` (a ray from above the body) [m]."""
    geom = np.zeros(1, dtype=np.int32)
    start = np.array([*xy, 0.5])
    return 0.5 - mujoco.mj_ray(body.model, body.data, start, np.array([0.0, 0.0, -1.0]), None,
                               1, body.base, geom)  # fmt: skip


def test_the_floor_has_the_terrains_holes_and_ground_around_it():
    rng = np.random.default_rng(1)
    terrain = Terrain(holes=rng.random((40, 30)) < 0.3, resolution=0.01, origin=(0.3, -0.2))
    body = Body(terrain=terrain)  # beside the body: the rays see the floor
    mujoco.mj_forward(body.model, body.data)
    rows, cols = np.nonzero(np.ones_like(terrain.holes))
    centres = np.column_stack([0.3 + (cols + 0.5) * 0.01, -0.2 + (rows + 0.5) * 0.01])
    heights = np.array([floor_height(body, xy) for xy in centres])
    # a hole's centre is HOLE_DEPTH down, a ground cell's at 0, and so is a point near the edge
    # of a ground cell (flat over the whole of it)
    assert np.allclose(heights, np.where(terrain.holes.ravel(), -HOLE_DEPTH, 0.0), atol=1e-9)
    ground = np.flatnonzero(~terrain.holes.ravel())[:20]
    assert all(floor_height(body, centres[k] + 0.0045) == pytest.approx(0.0) for k in ground)
    for xy in [(-3.0, 2.0), (0.25, 0.0), (0.7, 0.0), (0.45, 0.25), (0.45, -0.25)]:  # beyond the map
        assert floor_height(body, xy) == pytest.approx(0.0)


def test_a_foot_set_down_over_a_hole_finds_no_ground():
    # a hole of 3 x 3 cells (3 cm, wider than the 12 mm foot) under leg 1's nominal foot
    holes = np.zeros((20, 20), dtype=bool)
    holes[9:12, 9:12] = True
    origin = (NOMINAL[0, 0] - 0.105, NOMINAL[0, 1] - 0.105)  # the hole's centre at the foot
    body = Body(terrain=Terrain(holes=holes, resolution=0.01, origin=origin))
    stand(body, on_floor(body, NOMINAL))
    body.step(1.0)
    forces = body.contact_forces()
    assert forces[0] == 0.0 and np.all(forces[1:] > 0.1)  # leg 1 hangs in the hole
    flat = Body()
    stand(flat, on_floor(flat, NOMINAL))
    flat.step(1.0)
    assert flat.contact_forces()[0] > 0.1  # on the flat floor the same foot carries load
