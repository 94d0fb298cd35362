"""Core tests of the simulated hexapod; expectations worked out by hand in the comments.

The hand-worked balance tests use the disc model (``workspace_shape: disc``, every workspace a
disc of radius 0.03 m), where the numbers are simplest; the ellipse model (the default) has its
own hand-worked slices below, and the invariant tests run on both shapes."""

import math

import numpy as np
import pytest

from freegait_msgs.robot import STABLE_UP_MASKS, is_stable
from freegait_sim.hexapod import Hexapod, HexapodParams
from freegait_sim.terrain import Terrain

R = 0.030  # default workspace radius [m]
L = 0.9 * R  # default landing point along the heading [m]


def up(*legs):
    return [leg in legs for leg in range(1, 7)]


SHAPES = ["disc", "ellipse"]


def robot(offsets=None, **params):
    """A robot reset with seed 0 (feet at ``offsets`` if given); the disc model unless
    ``workspace_shape`` says otherwise."""
    hexapod = Hexapod(HexapodParams(**({"workspace_shape": "disc"} | params)))
    hexapod.reset(seed=0, options={"feet_offsets": offsets} if offsets is not None else None)
    return hexapod


def x_offsets(*xs):
    """Feet offsets along x only, one value per leg."""
    return [[x, 0.0] for x in xs]


@pytest.mark.parametrize(
    ("offsets", "legs", "advance"),
    [
        # nominal feet, legs 1 and 4 step: S = 2 * 0.027, n = 4 -> 0.0135
        (x_offsets(0, 0, 0, 0, 0, 0), (1, 4), 0.0135),
        # tripod {1, 4, 5} from the nominal posture: S = 3 * 0.027, n = 3 -> 0.027
        (x_offsets(0, 0, 0, 0, 0, 0), (1, 4, 5), 0.027),
        # one leg steps from -0.02: S = 0.047, n = 5 -> 0.0094
        (x_offsets(0, 0, -0.02, 0, 0, 0), (3,), 0.0094),
        # tripod {2, 3, 6} from -0.01, -0.02, -0.03: S = 0.037 + 0.047 + 0.057, n = 3 -> 0.047;
        # supporters 1, 4, 5 at +0.02, +0.025, +0.02 have margins >= 0.05, so no cut
        (x_offsets(0.02, -0.01, -0.02, 0.025, 0.02, -0.03), (2, 3, 6), 0.047),
    ],
)
def test_advance_is_s_over_n(offsets, legs, advance):
    hexapod = robot(offsets)
    before = hexapod.observe().feet.copy()
    state, reward, terminated, truncated, info = hexapod.step(up(*legs))
    assert reward == pytest.approx(advance, abs=1e-12)
    assert not info["blocked"] and not terminated and not truncated
    assert hexapod.position == pytest.approx([advance, 0.0])
    for leg in range(1, 7):
        i = leg - 1
        if leg in legs:  # transferred to the landing point, in the air
            assert state.lifted[i]
            assert state.feet[i] - hexapod.nominal[i] == pytest.approx([L, 0.0])
        else:  # supporting: pushed back by the advance
            assert not state.lifted[i]
            assert state.feet[i] == pytest.approx(before[i] - [advance, 0.0])


def test_partial_blocking_cuts_advance_to_smallest_rear_margin():
    # Leg 6 supports 0.005 m ahead of its rear border (x offset -0.025, heading 0). Tripod
    # {1, 4, 5} asks S/n = 0.027 but the body can only advance 0.005; leg 6 ends on its border.
    hexapod = robot(x_offsets(0, 0, 0, 0, 0, -0.025))
    state, reward, _, _, info = hexapod.step(up(1, 4, 5))
    assert reward == pytest.approx(0.005)
    assert info["blocked"] and info["unblocked_advance"] == pytest.approx(0.027)
    assert state.rear_margin[5] == pytest.approx(0.0, abs=1e-12)


def test_full_blocking_by_a_leg_at_its_border():
    hexapod = robot(x_offsets(0, 0, -R, 0, 0, 0))  # leg 3 at its rear border
    state, reward, _, _, info = hexapod.step(up(1, 4))
    assert reward == 0.0 and info["blocked"]
    assert hexapod.position == pytest.approx([0.0, 0.0])
    # stepping leg 3 itself unblocks: S = 0.057, n = 5
    hexapod.step(up())
    _, reward, _, _, info = hexapod.step(up(3))
    assert reward == pytest.approx(0.057 / 5) and not info["blocked"]


@pytest.mark.parametrize(
    ("offset", "heading", "margin"),
    [
        ((0.0, 0.0), 0.0, R),  # centre: the radius in any direction
        ((0.0, 0.0), 1.0, R),
        ((L, 0.0), 0.0, L + R),  # at the landing point: 0.057
        ((-R, 0.0), 0.0, 0.0),  # on the rear border
        # p = (0.01, 0.02): p.h + sqrt((p.h)^2 - |p|^2 + r^2), |p|^2 = 0.0005, r^2 = 0.0009
        ((0.01, 0.02), 0.0, 0.01 + math.sqrt(0.0005)),  # p.h = 0.01 -> 0.0323607
        ((0.01, 0.02), math.pi / 2, 0.02 + math.sqrt(0.0008)),  # p.h = 0.02 -> 0.0482843
        ((0.01, 0.02), math.pi, -0.01 + math.sqrt(0.0005)),  # p.h = -0.01 -> 0.0123607
    ],
)
def test_rear_margin_on_the_disc(offset, heading, margin):
    hexapod = robot([offset] * 6, heading=heading)
    assert hexapod.observe().rear_margin == pytest.approx([margin] * 6, abs=1e-12)


def test_heading_change_redefines_every_rear_border():
    hexapod = robot(x_offsets(0.01, 0.01, 0.01, 0.01, 0.01, 0.01))
    assert hexapod.observe().rear_margin == pytest.approx([0.04] * 6)
    hexapod.set_velocity(-1.0, 0.0)  # walk backwards: applies from the next slice
    assert hexapod.observe().rear_margin == pytest.approx([0.04] * 6)
    state, *_ = hexapod.step(up())
    assert state.heading == pytest.approx(math.pi)
    assert state.rear_margin == pytest.approx([0.02] * 6)


@pytest.fixture
def one_hole() -> Hexapod:
    """Disc workspaces, body_width 0.168, at seed 0's start on a 1 cm grid at the origin whose
    only hole is cell (row 8, col 13)."""
    holes = np.zeros((20, 20), dtype=bool)
    holes[8, 13] = True
    hexapod = Hexapod(HexapodParams(workspace_shape="disc", body_width=0.168))
    hexapod.terrain = Terrain(holes=holes, resolution=0.01, origin=(0.0, 0.0))
    hexapod.reset(seed=0)
    return hexapod


def test_landing_on_the_nearest_valid_foothold(one_hole):
    # Leg 1: nominal (0.1, 0.084) with body_width 0.168. Slice 0 lifts it: S = 0.027, n = 5, body
    # advances 0.0054, so the foot (held at L in the body frame) is over world (0.1324, 0.084),
    # cell (row 8, col 13) of a 1 cm grid at the origin: a hole. Ground cell centres nearest:
    # (0.125, 0.085) at 0.00747 m; (0.135, 0.075) at 0.00937 m. It lands at (0.125, 0.085):
    # body frame (0.125 - 0.0054, 0.085) = (0.1196, 0.085).
    hexapod = one_hole
    hexapod.step(up(1))
    assert hexapod.position == pytest.approx([0.0054, 0.0])
    state, reward, _, _, info = hexapod.step(up())
    assert not state.lifted[0] and info["stuck"] == []
    assert state.feet[0] == pytest.approx([0.1196, 0.085])
    assert reward == 0.0


def test_relocated_it_plans_from_the_measured_pose_and_relands_a_foot_that_found_no_ground(
    one_hole,
):
    # The body measured 0.0054 m further on and turned by 2 pi + 0.1 (the yaw keeps its turn);
    # leg 1's foot, down in the plan, found no ground: it is lifted where it is and lands on the
    # nearest foothold of the hole map seen from the measured pose.
    hexapod = one_hole
    feet = hexapod.observe().feet.copy()
    hexapod.relocate([0.0054, 0.0], 2.0 * math.pi + 0.1, up(1))
    assert hexapod.position == pytest.approx([0.0054, 0.0]) and hexapod.yaw == pytest.approx(0.1)
    assert hexapod.observe().lifted.tolist() == up(1)
    assert np.array_equal(hexapod.observe().feet, feet)  # nothing moved
    hexapod.relocate([0.0054, 0.0], 0.0, np.zeros(6, dtype=bool))  # a lifted leg stays lifted
    assert hexapod.observe().lifted.tolist() == up(1) and hexapod.yaw == pytest.approx(0.0)
    # leg 1 at its nominal point (0.1, 0.084) is over world (0.1054, 0.084): ground, it lands
    assert hexapod.land([1]) == [] and not hexapod.observe().lifted[0]


def test_a_step_that_cannot_land_stays_up_and_cancels_neighbour_lifts():
    # Every cell of leg 1's disc is a hole; legs 2 and 3 stand outside the grid (ground).
    hexapod = Hexapod(HexapodParams(workspace_shape="disc"))
    hexapod.terrain = Terrain(
        holes=np.ones((20, 20), dtype=bool), resolution=0.01, origin=(0.05, 0.03)
    )
    hexapod.reset(seed=0)
    hexapod.step(up(1))
    state, _, _, _, info = hexapod.step(up(2))  # 1 down (cannot), 2 up (would be unstable)
    assert state.lifted.tolist() == up(1)
    assert info["stuck"] == [1] and info["cancelled"] == [2]
    assert hexapod.counters["cancelled_lifts"] == 1


def test_unstable_command_is_rejected_and_the_robot_holds():
    hexapod = robot(x_offsets(0, 0, 0, 0, 0, 0))
    before = hexapod.observe()
    state, reward, _, _, info = hexapod.step(up(1, 2))  # neighbours 1-2
    assert info["held"] and "1-2" in info["rejected"] and reward == 0.0
    assert state.slice == before.slice + 1
    assert np.array_equal(state.feet, before.feet) and not state.lifted.any()
    assert hexapod.counters["rejected_unstable"] == 1


@pytest.mark.parametrize("shape", SHAPES)
def test_interlock_over_a_long_random_run(shape):
    """Whatever it is sent, and however it is told to walk or turn, the robot is never in an
    unstable configuration and every foot stays in its workspace."""
    params = HexapodParams(
        workspace_shape=shape,
        initial_posture="random",
        heading_mean_slices=5,
        terrain="random",
        hole_fraction=0.6,
    )
    hexapod = Hexapod(params)
    hexapod.reset(seed=3)
    rng = np.random.default_rng(4)
    reach = 2 * max(params.semi_axes())
    rejected = turned = 0
    for k in range(3000):
        if k % 10 == 5:  # now and then a twist of cmd_vel: arcs, turns in place, stand
            vx, vy, wz = rng.choice([0.0, 0.0, 1.0], 3) * rng.normal(size=3)
            hexapod.set_velocity(vx, vy, wz)
        state, reward, _, _, info = hexapod.step(rng.random(6) < 0.4)
        rejected += info["rejected"] is not None
        turned += state.turn != 0.0
        assert is_stable(state.lifted)
        assert 0.0 <= reward <= reach
        assert hexapod.workspaces.contains(state.feet - hexapod.nominal).all()
        assert np.all(state.rear_margin >= 0.0)
    assert rejected > 100  # the run did send unstable commands
    assert turned > 300  # and did turn


@pytest.mark.parametrize("shape", SHAPES)
def test_seeded_runs_are_bit_for_bit_identical(shape):
    params = HexapodParams(
        workspace_shape=shape,
        initial_posture="random",
        heading_mean_slices=10,
        terrain="random",
        hole_fraction=0.3,
    )

    def run(seed):
        hexapod = Hexapod(params)
        states = [hexapod.reset(seed=seed)[0]]
        rng = np.random.default_rng(seed)
        rewards = []
        for _ in range(300):
            state, reward, *_ = hexapod.step(rng.random(6) < 0.3)
            states.append(state)
            rewards.append(reward)
        return np.stack([s.feet for s in states]), np.array([s.heading for s in states]), rewards

    a, b, c = run(7), run(7), run(8)
    assert np.array_equal(a[0], b[0]) and np.array_equal(a[1], b[1]) and a[2] == b[2]
    assert not np.array_equal(a[0], c[0])


@pytest.mark.parametrize(("vx", "vy"), [(math.nan, 0.0), (0.0, math.inf), (1e6, 0.0)])
def test_bad_velocity_is_refused_and_heading_kept(vx, vy):
    hexapod = robot()
    hexapod.set_velocity(0.0, 0.2)
    hexapod.step(up())
    with pytest.raises(ValueError):
        hexapod.set_velocity(vx, vy)
    state, *_ = hexapod.step(up())
    assert state.heading == pytest.approx(math.pi / 2) and not state.standing


def test_zero_velocity_stands():
    hexapod = robot()
    hexapod.set_velocity(0.0, 0.0)
    hexapod.step(up())
    state, reward, *_ = hexapod.step(up(1, 4, 5))
    assert state.standing and reward == 0.0


def test_tripod_on_a_straight_flat_line_matches_the_hand_computation():
    # From the nominal posture: first slice L = 0.027, then 2L = 0.054 per slice (docs/model.md).
    hexapod = robot()
    rewards = [hexapod.step(up(*((1, 4, 5), (2, 3, 6))[k % 2]))[1] for k in range(20)]
    assert rewards[0] == pytest.approx(L)
    assert rewards[1:] == pytest.approx([2 * L] * 19)


@pytest.mark.parametrize("shape", SHAPES)
def test_mean_foot_position_is_conserved_unless_a_cut_raises_it(shape):
    """The balance mechanism's invariant (docs/learner.md, "The learner, measured"): on a straight
    flat line the mean foot offset along the heading stays the same in a slice whose advance is
    not cut, and only grows when it is cut, whatever is commanded."""
    hexapod = Hexapod(HexapodParams(workspace_shape=shape, initial_posture="random"))
    state, _ = hexapod.reset(seed=11)
    rng = np.random.default_rng(12)
    cuts = 0
    for _ in range(2000):
        before = (state.feet - hexapod.nominal)[:, 0].mean()
        mask = STABLE_UP_MASKS[rng.integers(len(STABLE_UP_MASKS))]
        state, _, _, _, info = hexapod.step([bool(mask >> i & 1) for i in range(6)])
        after = (state.feet - hexapod.nominal)[:, 0].mean()
        if info["blocked"]:
            cuts += 1
            assert after > before - 1e-12
        else:
            assert after == pytest.approx(before, abs=1e-12)
    assert cuts >= 5  # random stable commands rarely cut


# -- the ellipse model (the default) and turning ---------------------------------------------

AHEAD_FRONT = 0.0279867  # front and rear ellipses' boundary straight ahead [m] (test_workspace)
A = 0.036  # tangential semi-axis [m]
RHO = math.sqrt(0.1**2 + 0.08**2)  # front and rear nominal points' distance to the centre [m]


def test_tripod_on_the_ellipses_by_hand():
    """The tripod on a straight flat line, by hand (docs/model.md)."""
    # Heading +x from the nominal posture, legs 1, 4, 5 step to 0.9 x the boundary ahead:
    # S = 2 * 0.9 * 0.0279867 + 0.9 * 0.036 = 0.0827761, n = 3 -> advance 0.0275920 m.
    hexapod = robot(workspace_shape="ellipse")
    state, reward, _, _, info = hexapod.step(up(1, 4, 5))
    assert reward == pytest.approx(0.0275920, abs=1e-7) and not info["blocked"]
    offsets = state.feet - hexapod.nominal
    landing = [0.9 * AHEAD_FRONT, 0.9 * A, 0.9 * AHEAD_FRONT]
    assert offsets[[0, 3, 4], 0] == pytest.approx(landing, abs=1e-6)
    assert offsets[[1, 2, 5], 0] == pytest.approx([-0.0275920] * 3, abs=1e-7)
    assert offsets[:, 1] == pytest.approx([0.0] * 6)
    # Slice 1: legs 2, 3, 6 step from -0.0275920: S = 2 (0.0251880 + 0.0275920) + (0.0324 +
    # 0.0275920) = 0.1655520, S/n = 0.0551840, but legs 1 and 5 (at 0.0251880) can only go back
    # to their border at -0.0279867: cut to 0.0531747 = 1.9 x 0.0279867.
    state, reward, _, _, info = hexapod.step(up(2, 3, 6))
    assert info["unblocked_advance"] == pytest.approx(0.0551840, abs=1e-7)
    assert reward == pytest.approx(1.9 * AHEAD_FRONT, abs=1e-7) and info["blocked"]
    # From then on the steppers come from their borders (the middle one from 0.0324 - 0.0531747 =
    # -0.0207747): S/n = (2 (0.0251880 + 0.0279867) + 0.0531747) / 3 = 0.0531747, no cut.
    for k in range(2, 12):
        state, reward, _, _, info = hexapod.step(up(*((1, 4, 5), (2, 3, 6))[k % 2]))
        assert reward == pytest.approx(1.9 * AHEAD_FRONT, abs=1e-7) and not info["blocked"]


@pytest.mark.parametrize("shape", SHAPES)
def test_a_yaw_only_command_turns_in_place(shape):
    # cmd_vel (0, 0, +1): turn left in place. The twist is scaled so that the farthest foot (the
    # front and rear nominal points, RHO = 0.128062 m from the centre) moves one unit: turn
    # 1 / RHO = 7.80869 rad/m. Each foot's support direction d_i = w x r_i is tangent to its
    # circle: at the nominal points, t_i for the front and rear legs, 0.624695 t_i for the middle
    # ones (0.08 / RHO); with the ellipses every rear margin is then a = 0.036.
    hexapod = robot(workspace_shape=shape)
    semi = hexapod.params.semi_axes()[0]
    hexapod.set_velocity(0.0, 0.0, 1.0)
    state, reward, *_ = hexapod.step(up())  # the twist applies from the next slice
    assert state.turn == pytest.approx(1 / RHO) and not state.standing and reward == 0.0
    assert state.rear_margin == pytest.approx([semi] * 6)
    # Tripod 1, 4, 5: each steps 0.9 a along its direction, in units of advance 0.9 a / |d_i|
    # (a middle leg, moving 0.624695 units when it supports, counts 1 / 0.624695 times):
    # S = 0.9 a (2 + 1 / 0.624695), n = 3: S / n = 1.2003 a. Supporters 2 and 6 (|d| = 1) can
    # only move a, so the advance is cut to a.
    ratio = 0.08 / RHO
    before = state
    state, reward, _, _, info = hexapod.step(up(1, 4, 5))
    assert info["unblocked_advance"] == pytest.approx(0.9 * semi * (2 + 1 / ratio) / 3)
    assert reward == pytest.approx(semi) and info["blocked"]
    advance = reward
    assert hexapod.yaw == pytest.approx(advance / RHO) and hexapod.position == pytest.approx([0, 0])
    # every supporting foot moved back along its own direction by advance * |d_i| ...
    d = np.stack([-before.feet[:, 1], before.feet[:, 0]], axis=1) / RHO  # w x r_i
    assert state.feet[[1, 2, 5]] == pytest.approx(before.feet[[1, 2, 5]] - advance * d[[1, 2, 5]])
    # ... so its rear margin shrank by that much (to first order: d_i is taken at the new foot)
    shrink = advance * np.array([1.0, ratio, 1.0])
    assert state.rear_margin[[1, 2, 5]] == pytest.approx(semi - shrink, abs=2e-4)
    # Keep turning with the tripod: yaw grows every slice by the advance / the farthest foot's
    # distance, the body centre stays put, and nothing blocks after the first slices.
    yaw = hexapod.yaw
    for k in range(1, 60):
        rho = np.linalg.norm(state.feet, axis=1).max()
        state, reward, _, _, info = hexapod.step(up(*((1, 4, 5), (2, 3, 6))[k % 2]))
        assert reward > 0.02 and hexapod.yaw == pytest.approx(yaw + reward / rho)
        yaw = hexapod.yaw
    assert hexapod.position == pytest.approx([0, 0]) and yaw > 2 * math.pi


def test_an_arc_keeps_the_body_on_its_circle():
    # teleop_twist_keyboard's "u": linear x 0.5, angular z 1.0: a left arc of radius 0.5 m, turn
    # 2 rad/m. The body centre stays on the circle around (0, 0.5) and its yaw is 2 x the path
    # length, which is the sum of the rewards.
    hexapod = robot(workspace_shape="ellipse")
    hexapod.set_velocity(0.5, 0.0, 1.0)
    hexapod.step(up())
    path = 0.0
    for k in range(100):
        state, reward, *_ = hexapod.step(up(*((1, 4, 5), (2, 3, 6))[k % 2]))
        path += reward
        assert state.turn == pytest.approx(2.0) and state.heading == 0.0
    assert path > 2.0
    assert hexapod.yaw == pytest.approx(2.0 * path)
    assert np.linalg.norm(hexapod.position - [0.0, 0.5]) == pytest.approx(0.5)
    # the outer (right) feet move faster than the inner (left) ones: their rear margins differ
    assert state.rear_margin[[0, 2, 4]] != pytest.approx(state.rear_margin[[1, 3, 5]], abs=1e-3)


def test_a_bad_yaw_rate_is_refused():
    hexapod = robot()
    for wz in (math.nan, math.inf, 1e6):
        with pytest.raises(ValueError):
            hexapod.set_velocity(0.1, 0.0, wz)
    state, *_ = hexapod.step(up())
    assert state.turn == 0.0 and state.heading == 0.0


def test_a_copy_is_independent_and_walks_the_present_twist():
    hexapod = Hexapod(HexapodParams(initial_posture="random", heading_mean_slices=1.0))
    before, _ = hexapod.reset(seed=5)
    model = hexapod.copy()
    for k in range(10):
        state, *_ = model.step(up(*((1, 4, 5), (2, 3, 6))[k % 2]))
        assert state.heading == before.heading  # no random heading changes in the copy
    now = hexapod.observe()
    assert now.slice == 0 and np.array_equal(now.feet, before.feet)
    assert hexapod.position == pytest.approx([0, 0]) and model.position @ model.position > 0
    state, *_ = hexapod.step(up())
    assert state.heading != before.heading  # the robot itself still draws its headings
